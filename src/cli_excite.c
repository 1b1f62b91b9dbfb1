/* cli_excite.c - `trainsim excite`: the excitation frequencies of a speed
 * (sleeper passing, given wavelengths) against the track's resonance ranges
 * and a vehicle's modes, or the wavelength that excites a frequency. */
#include <math.h>
#include <stdio.h>

#include "cli_dynamics.h"

static const char excite_usage[] =
	"Usage: trainsim excite --speed V [--vehicle ID] [--sleeper-spacing L]\n"
	"                       [--wavelength L ...] [--band B] [--json]\n"
	"       trainsim excite --mode-frequency F --speed V\n"
	"The excitation frequencies f = v / wavelength of sleeper passing (0.6 m unless\n"
	"given) and of each --wavelength (corrugation, joints, a wheel's circumference)\n"
	"with their first harmonics, and which track resonance range (ballast 40-140 Hz,\n"
	"railpad 100-500 Hz, pinned-pinned 850-1200 Hz) or vehicle mode each falls in or\n"
	"approaches (within --band, default 0.1 = 10 %), and the speed at which it would\n"
	"coincide with a mode.  With --mode-frequency: the wavelength that excites that\n"
	"frequency at speed V.\n"
	"\n"
	"Which options apply: at a speed --vehicle, --stock (with --vehicle),\n"
	"--sleeper-spacing, --wavelength, --band and --json; with --mode-frequency\n"
	"only --speed and --json.  Any other option is refused (exit 2).\n";

int cmd_excite(int argc, char **argv)
{
	struct cli_dyn a;
	int rc = cli_dyn_parse("excite", excite_usage, argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	if (isnan(a.speed))
		return cli_usage("excite", "missing --speed V");
	static const int to_mode[] = {OPT_SPEED, OPT_MODE_F, OPT_JSON, 0};
	static const int to_speed[] = {OPT_SPEED, OPT_VEHICLE, OPT_STOCK, OPT_SLEEPER,
				       OPT_WAVELENGTH, OPT_BAND, OPT_JSON, 0};
	if (!isnan(a.modef))
		rc = cli_dyn_refuse_others(&a, to_mode, "--mode-frequency", " (it takes --speed and --json)");
	else
		rc = cli_dyn_refuse_others(&a, to_speed, "excite", " (it takes --speed, --vehicle, --stock, "
				   "--sleeper-spacing, --wavelength, --band and --json)");
	if (rc)
		return rc;
	if (a.c.nstock && !a.vehicle)
		return cli_usage("excite", "--stock does not apply without a vehicle; it applies "
					   "with --vehicle");
	struct ts_buf b = TS_BUF_INIT;
	if (!isnan(a.modef)) {
		/* the wavelength that excites a mode at this speed: lambda = v / f */
		double lam = a.speed / a.modef;
		if (a.c.json) {
			struct ts_json j;
			ts_json_init(&j, &b);
			ts_json_open(&j, NULL, '{');
			ts_json_num(&j, "speed_kmh", ts_kmh(a.speed));
			ts_json_num(&j, "frequency_hz", a.modef);
			ts_json_num(&j, "wavelength_m", lam);
			ts_json_close(&j, '}');
		} else {
			ts_buf_printf(&b, "%.2f Hz at %.1f km/h is excited by a wavelength of %.2f m\n",
				      a.modef, ts_kmh(a.speed), lam);
		}
		rc = cli_stdout(&b);
		ts_buf_release(&b);
		return rc;
	}
	struct ts_err e;
	ts_err_init(&e);
	struct ts_mode m[2];
	size_t nm = 0;
	if (a.vehicle) {
		if ((rc = cli_dyn_load_modes(&a, m, &e)))
			return rc;
		nm = 2;
	}
	double wl[17];
	char namebuf[17][48];
	const char *names[17];
	wl[0] = a.sleeper;
	snprintf(namebuf[0], sizeof namebuf[0], "sleeper passing %.2f m", a.sleeper);
	for (size_t i = 0; i < a.nwl; i++) {
		wl[i + 1] = a.wl[i];
		snprintf(namebuf[i + 1], sizeof namebuf[i + 1], "wavelength %.3g m", a.wl[i]);
	}
	for (size_t i = 0; i <= a.nwl; i++)
		names[i] = namebuf[i];
	struct ts_excitation x[34];
	size_t n = ts_dyn_excite(a.speed, wl, names, a.nwl + 1, m, nm, a.band, x, 34);
	if (a.c.json) {
		struct ts_json j;
		ts_json_init(&j, &b);
		ts_json_open(&j, NULL, '{');
		ts_json_num(&j, "speed_kmh", ts_kmh(a.speed));
		ts_json_open(&j, "excitations", '[');
		for (size_t i = 0; i < n; i++) {
			ts_json_open(&j, NULL, '{');
			ts_json_str(&j, "source", x[i].source);
			ts_json_num(&j, "wavelength_m", x[i].wavelength_m);
			ts_json_int(&j, "harmonic", x[i].harmonic);
			ts_json_num(&j, "frequency_hz", x[i].f_hz);
			ts_json_str(&j, "meets", x[i].meets);
			ts_json_close(&j, '}');
		}
		ts_json_close(&j, ']');
		ts_json_close(&j, '}');
	} else {
		ts_buf_printf(&b, "at %.1f km/h:\n", ts_kmh(a.speed));
		for (size_t i = 0; i < n; i++)
			ts_buf_printf(&b, "  %-26s x%d %10.2f Hz  %s\n", x[i].source, x[i].harmonic,
				      x[i].f_hz, x[i].meets[0] ? x[i].meets : "no resonance range");
	}
	rc = cli_stdout(&b);
	ts_buf_release(&b);
	return rc;
}
