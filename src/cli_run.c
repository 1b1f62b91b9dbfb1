/* cli_run.c - `trainsim run`: the technical minimum running time and the
 * energy of a train over a route; text summary, JSON, driving-course CSV,
 * run-profile pictures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim run --route FILE --train SPEC [--adhesion A]\n"
	"                    [--mass-model strip|point] [--rtol R] [--load-transfer]\n"
	"                    [--dynamics [--vehicle ID] [--wavelength L]...] [--json]\n"
	"                    [--csv FILE] [--out DIR] [--plot FILE]...\n"
	"The technical minimum running time of train SPEC from the first stop of\n"
	"route FILE to its last, stopping at every stop, and the energy it takes.\n"
	"Every option acts on the run; --vehicle and --wavelength need --dynamics.\n"
	"--curve-model and --exact-gradient act on the route's curves and gradients\n"
	"(on a straight or level route they change nothing); --min-speed and\n"
	"--min-start-acceleration are checks: a run that meets them is the same run.\n"
	"\n";

/* the options, apart: one string would be longer than C99 compilers must take */
static const char usage_options[] =
	"  --route FILE          route file (routes/*.yaml)\n"
	"  --train SPEC          vehicles from the stock: 'el18 + 10*wagon_4x18t' (a term\n"
	"                        may be a vehicle or train file, as for `trainsim forces`)\n"
	"  --stock DIR           a directory of vehicle files searched before rolling_stock/\n"
	"                        (may be repeated)\n"
	"  --adhesion A          dry (Curtius-Kniffler, default), wet (mu = 0.15), chapter\n"
	"                        (the source chapter's 0.139 + 4.48/(v + 34.2), v km/h;\n"
	"                        also 'uic'), ck, none, or a coefficient such as 0.2\n"
	"  --mass-model M        strip: line resistance averaged over the train (default);\n"
	"                        point: taken at the head\n"
	"  --rtol R              integrator relative tolerance (default 1e-8)\n"
	"  --gravity G           m/s2 (default 9.81)\n"
	"  --curve-model M       rockl (default) or 800/R\n"
	"  --exact-gradient      1000 sin(atan(s/1000)) instead of w = s\n"
	"  --tractive-effort F   effort per traction unit at every speed (kN)\n"
	"  --load-transfer       the adhesion limit of each traction unit with a suspension\n"
	"                        block is that of its most unloaded wheelset: under effort F\n"
	"                        the front one loses F h/(L1 + L2) (h: drawbar_height); a\n"
	"                        symmetric unit gives mu Q / (1 + mu h / L)\n"
	"  --dynamics            the stretches where sleeper passing (0.6 m) and each\n"
	"                        --wavelength excite a track resonance range or, for the\n"
	"                        first vehicle with a suspension block, a body mode (+-10 %);\n"
	"                        and that vehicle's pitch under the run's tractive and\n"
	"                        braking forces (3-DOF x, z, chi with traction rods):\n"
	"                        largest pitch, load transfer and smallest wheel load in\n"
	"                        traction and in braking, and where; with --plot the\n"
	"                        stretches are drawn as bands under the speed\n"
	"  --vehicle ID          with --dynamics, its vehicle (default: the first with a\n"
	"                        suspension block)\n"
	"  --wavelength L        with --dynamics, a further excitation wavelength\n"
	"                        (repeatable)\n"
	"  --min-speed V         the minimum-speed rule: wherever the ceiling allows V and\n"
	"                        the train runs under full effort, it must run at V or\n"
	"                        more, or, below V after a stop or a lower limit, be able\n"
	"                        to pass V where it is (its effort at V covers the\n"
	"                        resistance at V there); braking into a stop or a lower\n"
	"                        limit is exempt; a run that breaks it fails (exit 1)\n"
	"  --min-start-acceleration A   every start from rest must leave this acceleration\n"
	"                        over the starting resistance, gradient and curve (m/s2;\n"
	"                        default 0.01 for a train with a wagon, else 0.02; 0: the\n"
	"                        physics alone)\n"
	"  --json                the summary as one JSON object on stdout\n"
	"  --csv FILE            the driving course, one row per integrator point and event\n"
	"  --out DIR             write summary.json, course.csv and the pictures with\n"
	"                        relative names into DIR as one set, which replaces what\n"
	"                        DIR held only when it is whole\n"
	"  --plot FILE           draw the run profile (speed by regime under the speed\n"
	"                        ceiling, stops, gradients, curves, energy over position)\n"
	"                        as FILE.svg, FILE.png or FILE.pdf (the name's ending\n"
	"                        chooses); may be repeated; with --out a relative FILE\n"
	"                        goes into DIR\n";

enum { OPT_ROUTE = OPT_CMD_BASE, OPT_MASS_MODEL, OPT_RTOL, OPT_CSV, OPT_OUT, OPT_MIN_SPEED,
       OPT_PLOT, OPT_DYNAMICS, OPT_WAVELENGTH, OPT_LOAD_TRANSFER, OPT_VEHICLE,
       OPT_MIN_START_ACCEL };

#define MAX_STRETCHES 512

/* --dynamics: the stretches where excitations meet the first suspended
 * vehicle's modes or the track's resonance ranges, and that vehicle's
 * pitch under the run's forces */
struct dyn_report {
	int on;
	size_t nwl, nstretch, nmodes;
	double wl[9];
	char names[9][48];
	struct ts_mode modes[2];
	const char *vehicle;
	const struct ts_suspension *susp;
	struct ts_pitch_result pitch;
	struct ts_stretch stretch[MAX_STRETCHES];
};

int cmd_run(int argc, char **argv)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"route", required_argument, NULL, OPT_ROUTE},
		{"mass-model", required_argument, NULL, OPT_MASS_MODEL},
		{"rtol", required_argument, NULL, OPT_RTOL},
		{"csv", required_argument, NULL, OPT_CSV},
		{"out", required_argument, NULL, OPT_OUT},
		{"min-speed", required_argument, NULL, OPT_MIN_SPEED},
		{"min-start-acceleration", required_argument, NULL, OPT_MIN_START_ACCEL},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"dynamics", no_argument, NULL, OPT_DYNAMICS},
		{"wavelength", required_argument, NULL, OPT_WAVELENGTH},
		{"load-transfer", no_argument, NULL, OPT_LOAD_TRANSFER},
		{"vehicle", required_argument, NULL, OPT_VEHICLE},
		{NULL, 0, NULL, 0}};
	struct cli_common c;
	cli_common_init(&c, "run");
	const char *plots[CLI_MAX_PLOTS];
	int nplots = 0;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	static struct dyn_report dyn;
	memset(&dyn, 0, sizeof dyn);
	const char *route_file = NULL, *csv = NULL, *outdir = NULL, *dyn_vehicle = NULL;
	int opt, load_transfer = 0;
	optind = 1;
	while ((opt = cli_next_option(&c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ROUTE:
			route_file = optarg;
			break;
		case OPT_MASS_MODEL:
			if (cli_mass_model("run", optarg, &so))
				return EXIT_USAGE;
			break;
		case OPT_RTOL:
			if (cli_rtol("run", optarg, &so))
				return EXIT_USAGE;
			break;
		case OPT_CSV:
			csv = optarg;
			break;
		case OPT_OUT:
			outdir = optarg;
			break;
		case OPT_MIN_START_ACCEL:
			if (cli_min_start_accel("run", optarg, &so.min_start_accel_mps2))
				return EXIT_USAGE;
			break;
		case OPT_MIN_SPEED:
			if (cli_quantity_in("run", "min-speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_route_speed_pos, &so.min_speed_mps))
				return EXIT_USAGE;
			break;
		case OPT_DYNAMICS:
			dyn.on = 1;
			break;
		case OPT_LOAD_TRANSFER:
			load_transfer = 1;
			break;
		case OPT_VEHICLE:
			dyn_vehicle = optarg;
			break;
		case OPT_WAVELENGTH:
			if (dyn.nwl == 8)
				return cli_usage("run", "at most 8 --wavelength values");
			if (cli_quantity_in("run", "wavelength", optarg, TS_Q_LENGTH, "m",
					    &cli_route_length, &dyn.wl[dyn.nwl + 1]))
				return EXIT_USAGE;
			dyn.nwl++;
			break;
		case OPT_PLOT:
			if (cli_add_plot("run", plots, &nplots, optarg))
				return EXIT_USAGE;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (c.help) {
		fputs(usage, stdout);
		fputs(usage_options, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage("run", "unexpected argument '%s'", argv[optind]);
	if (!route_file)
		return cli_usage("run", "missing --route FILE");
	if (!c.train_spec)
		return cli_usage("run", "missing --train SPEC");
	if (dyn_vehicle && !dyn.on)
		return cli_usage("run", "--vehicle needs --dynamics");
	if (dyn.nwl && !dyn.on)
		return cli_usage("run", "--wavelength needs --dynamics");
	so.phys = c.phys;
	so.phys.load_transfer = load_transfer;
	so.record = csv || outdir || nplots || dyn.on;

	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_buf sum = TS_BUF_INIT, course = TS_BUF_INIT, text = TS_BUF_INIT;
	struct ts_outdir *od = NULL;
	int rc = 0;
	size_t pitch_group = 0;
	int has_pitch = 0;
	if (ts_route_load(route_file, &rt, &e) || !(stock = cli_stock_open(&c, &e)) ||
	    ts_train_build(stock, c.train_spec, &t, &e) ||
	    (load_transfer && ts_pitch_check_load_transfer(t, &e))) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (dyn.on) {
		/* the vehicle to follow: named, or the first with a suspension (none: no pitch) */
		struct ts_err pe;
		ts_err_init(&pe);
		if (ts_pitch_pick(t, dyn_vehicle, &pitch_group, dyn_vehicle ? &e : &pe) == TS_OK)
			has_pitch = 1;
		else if (dyn_vehicle) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	/* --out waits here for another run writing DIR, and stages the set */
	if (outdir && ts_outdir_begin(outdir, cli_tmps(), &od, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	if (ts_sim_new(rt, t, &so, &sim, &e)) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (ts_sim_run(sim, &res, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	if (dyn.on) {
		/* sleeper passing (0.6 m) and the --wavelength values */
		dyn.wl[0] = 0.6;
		const char *names[9];
		for (size_t i = 0; i <= dyn.nwl; i++) {
			snprintf(dyn.names[i], sizeof dyn.names[i], i ? "wavelength %.3g m"
								       : "sleeper passing %.2f m", dyn.wl[i]);
			names[i] = dyn.names[i];
		}
		if (has_pitch) {
			const struct ts_vehicle *pv = t->groups[pitch_group].v;
			struct ts_pitch_history ph;
			ts_pitch_history_init(&ph);
			enum ts_status pst = ts_dyn_modes(&pv->suspension, dyn.modes, &e);
			if (!pst)
				pst = ts_pitch_history_from_run(t, pitch_group, &so.phys, &res, &ph, &e);
			if (!pst)
				pst = ts_pitch_respond(&pv->suspension, so.phys.gravity_mps2, &ph, NULL,
						       0, &dyn.pitch, NULL, &e);
			ts_pitch_history_release(&ph);
			if (pst) {
				rc = cli_fail(&e);
				goto done;
			}
			dyn.vehicle = pv->id;
			dyn.susp = &pv->suspension;
			dyn.nmodes = 2;
		}
		dyn.nstretch = ts_dyn_stretches(res.trace, res.ntrace, dyn.wl, names, dyn.nwl + 1,
						dyn.modes, dyn.nmodes, 0.1, dyn.stretch, MAX_STRETCHES);
	}
	struct ts_run_dynamics view = {dyn.vehicle, dyn.susp, dyn.susp ? &dyn.pitch : NULL,
				       dyn.nmodes, dyn.modes, dyn.nstretch, dyn.stretch};
	ts_report_run_json(&sum, rt, t, &so, &res, dyn.on ? &view : NULL);
	if (so.record)
		ts_report_course_csv(&course, &res);
	struct ts_plot_band bands[MAX_STRETCHES];
	size_t nbands = 0;
	for (size_t k = 0; k < dyn.nstretch; k++) {
		bands[nbands].from_m = dyn.stretch[k].from_m;
		bands[nbands].to_m = dyn.stretch[k].to_m;
		bands[nbands++].label = dyn.stretch[k].target;
	}
	/* the set of --out, swapped in whole; then the files named alone */
	char path[4096];
	if (od && (ts_outdir_path(od, "summary.json", path, sizeof path, &e) ||
		   cli_write(&sum, path, &e) ||
		   ts_outdir_path(od, "course.csv", path, sizeof path, &e) ||
		   cli_write(&course, path, &e))) {
		rc = cli_fail(&e);
		goto done;
	}
	for (int i = 0; od && i < nplots; i++) {
		if (!cli_in_set(outdir, plots[i]))
			continue;
		if (ts_outdir_path(od, plots[i], path, sizeof path, &e) ||
		    ts_plot_profile_bands(path, rt, t, &res, bands, nbands, NULL, cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (od) {
		enum ts_status st = ts_outdir_commit(od, &e);
		od = NULL;
		if (st) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (csv && cli_write(&course, csv, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	for (int i = 0; i < nplots; i++) {
		if (cli_in_set(outdir, plots[i]))
			continue;
		if (ts_plot_profile_bands(plots[i], rt, t, &res, bands, nbands, NULL, cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (c.json) {
		rc = cli_stdout(&sum);
	} else {
		ts_report_run_text(&text, rt, t, &so, &res, dyn.on ? &view : NULL);
		rc = cli_stdout(&text);
	}
done:
	ts_outdir_abort(od);
	if (nplots)
		ts_plot_cleanup();
	ts_buf_release(&sum);
	ts_buf_release(&course);
	ts_buf_release(&text);
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	return rc;
}
