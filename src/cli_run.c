/* cli_run.c - `trainsim run`: the technical minimum running time and the
 * energy of a train over a route, or its run driven by driver advice;
 * text summary, JSON, driving-course CSV, run-profile pictures. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim run --route FILE [--reverse] [--from STOP] [--to STOP] [--stops A,B]\n"
	"                    --train SPEC [--adhesion A]\n"
	"                    [--mass-model strip|point] [--rtol R] [--load-transfer]\n"
	"                    [--dynamics [--vehicle ID] [--wavelength L]...] [--json]\n"
	"                    [--csv FILE] [--out DIR] [--plot FILE]... [--advice FILE]\n"
	"The technical minimum running time of train SPEC from the first stop of\n"
	"route FILE to its last, stopping at every stop, and the energy it takes;\n"
	"with --advice, the run driven as a driver told so drives it.\n"
	"Every option acts on the run; --vehicle and --wavelength need --dynamics.\n"
	"--curve-model and --exact-gradient act on the route's curves and gradients\n"
	"(on a straight or level route they change nothing); --min-speed and\n"
	"--min-start-acceleration are checks: a run that meets them is the same run.\n"
	"\n";

/* the options, apart and in two: one string would be longer than C99
 * compilers must take */
static const char usage_options[] =
	"  --route FILE          route file (routes/*.yaml)\n"
	"  --reverse             run the route the other way, from its last stop to its\n"
	"                        first (gradients change sign, the limits marked down);\n"
	"                        positions are then the reversed chainage, length - x\n"
	"                        (the stops also in the route file's chainage)\n"
	"  --from STOP, --to STOP   run from stop STOP, or to it (default: the first, the\n"
	"                        last), stopping at every stop between; named as the\n"
	"                        train meets them (with --reverse, from the far end)\n"
	"  --stops A,B,C         stop only at these (in running order; --from and --to\n"
	"                        default to the first and the last), passing the route's\n"
	"                        other stops between at line speed; the stop table gives\n"
	"                        each passing time and speed\n"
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
	"                        physics alone)\n";

static const char usage_outputs[] =
	"  --advice FILE         drive each section by the driver advice of FILE (the CSV\n"
	"                        of `trainsim timetable --eco --advice-csv`, or the JSON\n"
	"                        of `timetable --eco --json` or `run --advice --json`):\n"
	"                        power up to a speed and hold it, hold, coast, or brake\n"
	"                        electrically down to a speed, always within the ceiling\n"
	"                        and braking for lower limits and stops; a section\n"
	"                        without advice at full effort; every section's time and\n"
	"                        energy as for the minimum-time run, and the advice with\n"
	"                        them; with --plot a strip under the speed shows it\n"
	"  --blocking            the blocking time of every block section of the route's\n"
	"                        signals the run uses (Pachl, UIC 406: from setup and\n"
	"                        sight-and-reaction before the head passes the sighting\n"
	"                        point of the entry signal's distant signal, until the\n"
	"                        rear has cleared the exit signal's overlap, plus release;\n"
	"                        the route's `blocking:` values), each part, in the text\n"
	"                        and in the JSON as \"blocking\"\n"
	"  --blocking-csv FILE   with --blocking, the blocking times as CSV (blocking.csv\n"
	"                        in the set of --out)\n"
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
       OPT_MIN_START_ACCEL, OPT_ADVICE, OPT_BLOCKING, OPT_BLOCKING_CSV };

#define MAX_STRETCHES 512

struct args {
	struct cli_common c;
	struct ts_sim_opts so;
	const char *route, *csv, *outdir, *vehicle, *advice, *blocking_csv;
	int blocking;            /* --blocking: the blocking times of the route's blocks */
	double *timing;          /* the places they need timed (ts_blocking_points) */
	const char *plots[CLI_MAX_PLOTS];
	int nplots, dynamics;
	size_t nwl;
	double wl[9];            /* sleeper passing (0.6 m), then each --wavelength */
};

/* --dynamics: the stretches where excitations meet the first suspended
 * vehicle's modes or the track's resonance ranges, and that vehicle's
 * pitch under the run's forces; @view shows them to the reports */
struct dyn_report {
	int has_pitch;           /* a vehicle to follow was found */
	size_t group;            /* its group in the train */
	char names[9][48];
	struct ts_mode modes[2];
	struct ts_pitch_result pitch;
	struct ts_stretch stretch[MAX_STRETCHES];
	struct ts_run_dynamics view;
};

/* The command line into *@a: 0 (a->c.help: the help was printed) or
 * EXIT_USAGE after a usage error, printed. */
static int parse(int argc, char **argv, struct args *a)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"route", required_argument, NULL, OPT_ROUTE},
		{"reverse", no_argument, NULL, OPT_REVERSE},
		{"from", required_argument, NULL, OPT_FROM_STOP},
		{"to", required_argument, NULL, OPT_TO_STOP},
		{"stops", required_argument, NULL, OPT_STOPS},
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
		{"advice", required_argument, NULL, OPT_ADVICE},
		{"blocking", no_argument, NULL, OPT_BLOCKING},
		{"blocking-csv", required_argument, NULL, OPT_BLOCKING_CSV},
		{NULL, 0, NULL, 0}};
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, "run");
	a->so = so;
	int opt, load_transfer = 0;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ROUTE:
			a->route = optarg;
			break;
		case OPT_MASS_MODEL:
			if (cli_mass_model("run", optarg, &a->so))
				return EXIT_USAGE;
			break;
		case OPT_RTOL:
			if (cli_rtol("run", optarg, &a->so))
				return EXIT_USAGE;
			break;
		case OPT_CSV:
			a->csv = optarg;
			break;
		case OPT_OUT:
			a->outdir = optarg;
			break;
		case OPT_MIN_START_ACCEL:
			if (cli_min_start_accel("run", optarg, &a->so.min_start_accel_mps2))
				return EXIT_USAGE;
			break;
		case OPT_MIN_SPEED:
			if (cli_quantity_in("run", "min-speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_route_speed_pos, &a->so.min_speed_mps))
				return EXIT_USAGE;
			break;
		case OPT_DYNAMICS:
			a->dynamics = 1;
			break;
		case OPT_LOAD_TRANSFER:
			load_transfer = 1;
			break;
		case OPT_VEHICLE:
			a->vehicle = optarg;
			break;
		case OPT_ADVICE:
			a->advice = optarg;
			break;
		case OPT_BLOCKING:
			a->blocking = 1;
			break;
		case OPT_BLOCKING_CSV:
			a->blocking_csv = optarg;
			break;
		case OPT_WAVELENGTH:
			if (a->nwl == 8)
				return cli_usage("run", "at most 8 --wavelength values");
			if (cli_quantity_in("run", "wavelength", optarg, TS_Q_LENGTH, "m",
					    &cli_route_length, &a->wl[a->nwl + 1]))
				return EXIT_USAGE;
			a->nwl++;
			break;
		case OPT_PLOT:
			if (cli_add_plot("run", a->plots, &a->nplots, optarg))
				return EXIT_USAGE;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (a->c.help) {
		fputs(usage, stdout);
		fputs(usage_options, stdout);
		fputs(usage_outputs, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage("run", "unexpected argument '%s'", argv[optind]);
	if (!a->route)
		return cli_usage("run", "missing --route FILE");
	if (!a->c.train_spec)
		return cli_usage("run", "missing --train SPEC");
	if (a->vehicle && !a->dynamics)
		return cli_usage("run", "--vehicle needs --dynamics");
	if (a->nwl && !a->dynamics)
		return cli_usage("run", "--wavelength needs --dynamics");
	if (a->blocking_csv && !a->blocking)
		return cli_usage("run", "--blocking-csv needs --blocking");
	a->so.phys = a->c.phys;
	a->so.phys.load_transfer = load_transfer;
	a->so.record = a->csv || a->outdir || a->nplots || a->dynamics;
	return 0;
}

/* The vehicle --dynamics follows: named (--vehicle: an error when there
 * is none), or the first with a suspension (none: no pitch). */
static enum ts_status pick_vehicle(const struct args *a, const struct ts_train *t,
				   struct dyn_report *d, struct ts_err *e)
{
	struct ts_err pe;
	ts_err_init(&pe);
	enum ts_status st = ts_pitch_pick(t, a->vehicle, &d->group, a->vehicle ? e : &pe);
	d->has_pitch = !st;
	return a->vehicle ? st : TS_OK;
}

/* --dynamics after the run @res: the modes and pitch of the vehicle
 * followed, and the stretches where sleeper passing (0.6 m) and the
 * --wavelength values excite a mode or a track resonance range */
static enum ts_status dynamics(struct args *a, const struct ts_train *t,
			       const struct ts_sim_result *res, struct dyn_report *d,
			       struct ts_err *e)
{
	a->wl[0] = 0.6;
	const char *names[9];
	for (size_t i = 0; i <= a->nwl; i++) {
		snprintf(d->names[i], sizeof d->names[i], i ? "wavelength %.3g m"
							    : "sleeper passing %.2f m", a->wl[i]);
		names[i] = d->names[i];
	}
	struct ts_run_dynamics *v = &d->view;
	if (d->has_pitch) {
		const struct ts_vehicle *pv = t->groups[d->group].v;
		struct ts_pitch_history ph;
		ts_pitch_history_init(&ph);
		enum ts_status st = ts_dyn_modes(&pv->suspension, d->modes, e);
		if (!st)
			st = ts_pitch_history_from_run(t, d->group, &a->so.phys, res, &ph, e);
		if (!st)
			st = ts_pitch_respond(&pv->suspension, a->so.phys.gravity_mps2, &ph, NULL, 0,
					      &d->pitch, NULL, e);
		ts_pitch_history_release(&ph);
		if (st)
			return st;
		v->vehicle = pv->id;
		v->susp = &pv->suspension;
		v->pitch = &d->pitch;
		v->nmodes = 2;
	}
	v->modes = d->modes;
	v->stretches = d->stretch;
	v->nstretches = ts_dyn_stretches(res->trace, res->ntrace, a->wl, names, a->nwl + 1,
					 d->modes, v->nmodes, 0.1, d->stretch, MAX_STRETCHES);
	return TS_OK;
}

/* the run profile with the resonance stretches as bands under the speed,
 * and the advice the run was driven by as a strip under it */
struct profile {
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_sim_result *res;
	size_t nbands;
	struct ts_plot_band bands[MAX_STRETCHES];
	size_t nadvice;
	struct ts_advice *advice;
};

static enum ts_status draw_profile(const char *path, const void *arg, struct ts_err *e)
{
	const struct profile *p = arg;
	return ts_plot_profile_advice(path, p->rt, p->t, p->res, p->bands, p->nbands, p->advice,
				      p->nadvice, NULL, cli_tmps(), e);
}

/* The stretches of every section of @adv as the reports show them (a
 * section without advice as one power stretch) into p->advice; 0 or
 * EXIT_INPUT out of memory */
static int flat_advice(const struct ts_advice_plan *adv, const struct ts_route *rt,
		       struct profile *p)
{
	p->advice = malloc((adv->nstretches + adv->nsections) * sizeof *p->advice);
	if (!p->advice) {
		struct ts_err e;
		ts_err_init(&e);
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory for the advice to draw");
		return cli_fail(&e);
	}
	for (size_t i = 0; i < adv->nsections; i++) {
		struct ts_advice one;
		const struct ts_advice *s;
		size_t n = ts_advice_of_drive(&adv->drives[i], rt->stops[i].at_m,
					      rt->stops[i + 1].at_m, &one, &s);
		for (size_t k = 0; k < n; k++)
			p->advice[p->nadvice++] = s[k];
	}
	return 0;
}

/* The files of a run: summary.json and course.csv in the set of --out,
 * --csv, and the pictures */
static int write_files(struct args *a, struct ts_outdir **od, const struct ts_buf *sum,
		       const struct ts_buf *course, const struct ts_buf *blocking,
		       const struct ts_route *rt, const struct ts_train *t,
		       const struct ts_sim_result *res, const struct dyn_report *d,
		       const struct ts_advice_plan *adv)
{
	struct profile p;
	p.rt = rt;
	p.t = t;
	p.res = res;
	p.nbands = 0;
	p.nadvice = 0;
	p.advice = NULL;
	if (adv && a->nplots && flat_advice(adv, rt, &p))
		return EXIT_INPUT;
	for (size_t k = 0; k < d->view.nstretches; k++) {
		p.bands[p.nbands].from_m = d->stretch[k].from_m;
		p.bands[p.nbands].to_m = d->stretch[k].to_m;
		p.bands[p.nbands++].label = d->stretch[k].target;
	}
	struct cli_output outs[CLI_MAX_OUTPUTS];
	size_t n = 0;
	if (*od) {
		outs[n++] = (struct cli_output){"summary.json", 1, sum};
		outs[n++] = (struct cli_output){"course.csv", 1, course};
		if (a->blocking)
			outs[n++] = (struct cli_output){"blocking.csv", 1, blocking};
	}
	if (a->csv)
		outs[n++] = (struct cli_output){a->csv, 0, course};
	if (a->blocking_csv)
		outs[n++] = (struct cli_output){a->blocking_csv, 0, blocking};
	cli_add_plot_outputs(outs, &n, a->outdir, a->plots, a->nplots);
	int rc = cli_write_outputs(od, outs, n, draw_profile, &p);
	free(p.advice);
	p.advice = NULL;
	return rc;
}

/* --blocking: the places the run must time for the blocking times of the
 * route's blocks, into the simulator's options; a route without two
 * signals in the direction of travel has no block section */
static enum ts_status blocking_points(struct args *a, const struct ts_route *rt,
				      const struct ts_train *t, struct ts_err *e)
{
	if (rt->nsignals < 2)
		return ts_err_set(e, TS_ERR_INPUT, "--blocking: route '%s' (%s) has %zu signal%s %s, "
				  "so no block section (expected `signals:` in the route file, two "
				  "or more facing the direction of travel; docs/FORMATS.md)",
				  rt->name, rt->file, rt->nsignals, rt->nsignals == 1 ? "" : "s",
				  rt->reversed ? "facing down (--reverse)" : "facing up");
	size_t n = ts_blocking_points(rt, t->length_m, NULL);
	if (!(a->timing = malloc(n * sizeof *a->timing)))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	ts_blocking_points(rt, t->length_m, a->timing);
	a->so.timing_m = a->timing;
	a->so.ntiming = n;
	return TS_OK;
}

/* A run that failed with --blocking: what its blocking times are up to the
 * failure, appended to the message (the blocks it never cleared have none) */
static void blocking_failed(const struct ts_route *rt, const struct ts_train *t,
			    const struct ts_sim_result *res, struct ts_err *e)
{
	struct ts_blocking blk;
	struct ts_err e2;
	ts_err_init(&e2);
	if (ts_blocking_times(rt, t->length_m, res, &blk, &e2))
		return;
	size_t cleared = 0;
	while (cleared < blk.nblocks && blk.blocks[cleared].cleared)
		cleared++;
	char msg[sizeof e->msg];
	memcpy(msg, e->msg, sizeof msg);
	ts_err_init(e);
	if (cleared < blk.nblocks)
		ts_err_set(e, TS_ERR_PHYSICS, "%.700s; its blocking times: %zu of the %zu block "
			   "sections cleared, none from %.60s-%.60s on (the train never clears it)",
			   msg, cleared, blk.nblocks, rt->signals[blk.blocks[cleared].entry].name,
			   rt->signals[blk.blocks[cleared].exit].name);
	else
		ts_err_set(e, TS_ERR_PHYSICS, "%.700s; its blocking times: all %zu block sections "
			   "cleared", msg, blk.nblocks);
	ts_blocking_release(&blk);
}

int cmd_run(int argc, char **argv)
{
	static struct args a;
	int rc = parse(argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_advice_plan *adv = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_buf sum = TS_BUF_INIT, course = TS_BUF_INIT, text = TS_BUF_INIT,
		      bcsv = TS_BUF_INIT;
	struct ts_blocking blk;
	memset(&blk, 0, sizeof blk);
	struct ts_outdir *od = NULL;
	static struct dyn_report dyn;
	memset(&dyn, 0, sizeof dyn);
	if (cli_route_open(&a.c, a.route, &rt, &e) || (a.advice && ts_advice_load(a.advice, rt, &adv, &e)) ||
	    !(stock = cli_stock_open(&a.c, &e)) ||
	    ts_train_build(stock, a.c.train_spec, &t, &e) ||
	    (a.so.phys.load_transfer && ts_pitch_check_load_transfer(t, &e)) ||
	    (a.dynamics && pick_vehicle(&a, t, &dyn, &e)) ||
	    /* --out waits here for another run writing DIR, and stages the set */
	    (a.outdir && ts_outdir_begin(a.outdir, cli_tmps(), &od, &e)) ||
	    (a.blocking && blocking_points(&a, rt, t, &e)) ||
	    ts_sim_new(rt, t, &a.so, &sim, &e) ||
	    (adv ? ts_sim_run_drive(sim, adv->drives, &res, &e) : ts_sim_run(sim, &res, &e)) ||
	    (a.blocking && ts_blocking_times(rt, t->length_m, &res, &blk, &e)) ||
	    (a.dynamics && dynamics(&a, t, &res, &dyn, &e))) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		if (e.status == TS_ERR_PHYSICS && a.blocking && sim)
			blocking_failed(rt, t, &res, &e);
		rc = cli_fail(&e);
		goto done;
	}
	const struct ts_run_dynamics *view = a.dynamics ? &dyn.view : NULL;
	const struct ts_blocking *bview = a.blocking ? &blk : NULL;
	ts_report_run_json(&sum, rt, t, &a.so, &res, view, adv, bview);
	if (a.so.record)
		ts_report_course_csv(&course, rt, &res);
	if (a.blocking)
		ts_report_blocking_csv(&bcsv, rt, &blk);
	rc = write_files(&a, &od, &sum, &course, &bcsv, rt, t, &res, &dyn, adv);
	if (!rc && a.c.json) {
		rc = cli_stdout(&sum);
	} else if (!rc) {
		ts_report_run_text(&text, rt, t, &a.so, &res, view, adv, bview);
		rc = cli_stdout(&text);
	}
done:
	ts_outdir_abort(od);
	if (a.nplots)
		ts_plot_cleanup();
	ts_buf_release(&sum);
	ts_buf_release(&course);
	ts_buf_release(&text);
	ts_buf_release(&bcsv);
	ts_blocking_release(&blk);
	free(a.timing);
	a.timing = NULL;
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_advice_free(adv);
	ts_route_free(rt);
	return rc;
}
