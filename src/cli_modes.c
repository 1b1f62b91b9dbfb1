/* cli_modes.c - `trainsim modes`: the natural frequencies, damping ratios
 * and shapes of the bounce-pitch modes of a vehicle's body. */
#include "cli_dynamics.h"

static const char modes_usage[] =
	"Usage: trainsim modes --vehicle ID [--stock DIR] [--json]\n"
	"The natural frequencies and mode shapes of the vehicle's bounce-pitch body\n"
	"(its `suspension` block), undamped and damped with damping ratios.  They\n"
	"depend on the body alone (not on gravity: the motion about the static\n"
	"equilibrium), so every other option is refused (exit 2).\n";

int cmd_modes(int argc, char **argv)
{
	struct cli_dyn a;
	int rc = cli_dyn_parse("modes", modes_usage, argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	if (!a.vehicle)
		return cli_usage("modes", "missing --vehicle ID");
	static const int allowed[] = {OPT_VEHICLE, OPT_STOCK, OPT_JSON, 0};
	if ((rc = cli_dyn_refuse_others(&a, allowed, "modes", " (it takes --vehicle, --stock and --json)")))
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_mode m[2];
	if ((rc = cli_dyn_load_modes(&a, m, &e)))
		return rc;
	struct ts_buf b = TS_BUF_INIT;
	if (a.c.json) {
		struct ts_json j;
		ts_json_init(&j, &b);
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "vehicle", a.vehicle);
		ts_json_open(&j, "modes", '[');
		for (int k = 0; k < 2; k++) {
			ts_json_open(&j, NULL, '{');
			ts_json_str(&j, "name", m[k].name);
			ts_json_num(&j, "frequency_hz", m[k].f_hz);
			ts_json_num(&j, "damped_frequency_hz", m[k].fd_hz);
			ts_json_num(&j, "damping_ratio", m[k].damping_ratio);
			ts_json_num(&j, "shape_z", m[k].shape_z_m);
			ts_json_num(&j, "shape_chi_rad_per_m", m[k].shape_chi_rad);
			ts_json_close(&j, '}');
		}
		ts_json_close(&j, ']');
		ts_json_close(&j, '}');
	} else {
		ts_buf_printf(&b, "%-8s %12s %12s %10s %10s %14s\n", "mode", "f Hz", "damped Hz",
			      "zeta", "shape z", "shape chi/m");
		for (int k = 0; k < 2; k++)
			ts_buf_printf(&b, "%-8s %12.4f %12.4f %10.4f %10.4f %14.5f\n", m[k].name,
				      m[k].f_hz, m[k].fd_hz, m[k].damping_ratio, m[k].shape_z_m,
				      m[k].shape_chi_rad);
	}
	rc = cli_stdout(&b);
	ts_buf_release(&b);
	return rc;
}
