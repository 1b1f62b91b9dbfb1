/* cli_timetable.c - `trainsim timetable`: every section of a timetable
 * against the technical minimum running time, and with --eco the driving
 * that keeps the schedule with the least energy; the time-distance graph. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim timetable FILE [--reverse] [--eco [--advice-csv FILE]] [--json]\n"
	"       trainsim timetable build ... (a timetable from the minimum running time;\n"
	"                        see `trainsim timetable build --help`)\n"
	"                          [--csv FILE] [--sections-csv FILE] [--out DIR] [--plot FILE]...\n"
	"Check a timetable (timetables/*.yaml) section by section against the\n"
	"technical minimum running time of its train on its route: scheduled and\n"
	"minimum time, slack, energy; a section scheduled faster than the train can\n"
	"run is flagged with the seconds it lacks.  Every option acts with and\n"
	"without --eco (--curve-model and --exact-gradient on the route's curves and\n"
	"gradients); the train is the timetable's, so --train is refused.\n"
	"\n"
	"  --reverse             run the timetable's route the other way (as `trainsim run\n"
	"                        --reverse`); its stops are then in the reversed order\n"
	"  --eco                 drive each section with slack for the least energy while\n"
	"                        arriving on time (the optimal drive, as driver advice), and\n"
	"                        show two simpler ways beside it: all speeds scaled down\n"
	"                        (linear) and cruise-then-coast (mareco); the text ends\n"
	"                        with each section's driver advice (stretches of power,\n"
	"                        hold, coast or brake), the JSON gives it as \"advice\"\n"
	"  --advice-csv FILE     with --eco, the driver advice as CSV (section, from_m,\n"
	"                        to_m, action, speed_kmh), for `trainsim run --advice`\n"
	"  --stock DIR, --adhesion A, --tractive-effort F, --gravity G, --curve-model M,\n"
	"  --exact-gradient, --mass-model M, --rtol R, --min-start-acceleration A\n"
	"                        as for `trainsim run` (every start from rest at a stop\n"
	"                        must leave that acceleration; default 0.01 m/s2 for a\n"
	"                        train with a wagon, else 0.02; 0: the physics alone)\n"
	"  --blocking            the blocking time of every block section of the route's\n"
	"                        signals the driven run uses, on the clock (as `trainsim\n"
	"                        run --blocking`), in the text, the JSON (\"blocking\") and\n"
	"                        blocking.csv of --out; the picture draws them as stairs\n"
	"  --json                one JSON object on stdout\n"
	"  --csv FILE            the driven course (columns as `trainsim run --csv`)\n"
	"  --sections-csv FILE   the section table as CSV: from, to, scheduled_s,\n"
	"                        allowed_s, minimum_s, driven_s, late_s,\n"
	"                        energy_minimum_kwh, energy_driven_kwh, feasible\n"
	"  --out DIR             write summary.json, course.csv, sections.csv (with --eco\n"
	"                        advice.csv)\n"
	"                        and the pictures with relative names into DIR as one set,\n"
	"                        which replaces what DIR held only when it is whole\n"
	"  --plot FILE           draw the time-distance graph (distance down the side, time\n"
	"                        across): the stops served and passed, the scheduled and\n"
	"                        passing times, the minimum-time run and with --eco the\n"
	"                        eco run; infeasible sections in orange with the seconds\n"
	"                        they lack, late arrivals and passes circled with the\n"
	"                        seconds late, and underneath a strip of the delay at\n"
	"                        each; with --blocking the blocking-time stairs under the\n"
	"                        runs, a box for each block section's blocking time\n"
	"                        (start to end across, its signals down); as FILE.svg,\n"
	"                        FILE.png or FILE.pdf (the name's ending chooses); may be\n"
	"                        repeated; with --out a relative FILE goes into DIR\n";

enum { OPT_ECO = OPT_CMD_BASE, OPT_CSV, OPT_OUT, OPT_MASS_MODEL, OPT_RTOL, OPT_PLOT,
       OPT_MIN_START_ACCEL, OPT_ADVICE_CSV, OPT_SECTIONS_CSV, OPT_BLOCKING };

struct args {
	struct cli_common c;
	struct ts_tt_check_opts co;
	const char *file, *csv, *outdir, *advice_csv, *sections_csv;
	const char *plots[CLI_MAX_PLOTS];
	int nplots;
};

/* The command line into *@a: 0 (a->c.help: the help was printed) or
 * EXIT_USAGE after a usage error, printed. */
static int parse(int argc, char **argv, struct args *a)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"reverse", no_argument, NULL, OPT_REVERSE},
		{"eco", no_argument, NULL, OPT_ECO},
		{"csv", required_argument, NULL, OPT_CSV},
		{"out", required_argument, NULL, OPT_OUT},
		{"mass-model", required_argument, NULL, OPT_MASS_MODEL},
		{"rtol", required_argument, NULL, OPT_RTOL},
		{"min-start-acceleration", required_argument, NULL, OPT_MIN_START_ACCEL},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"advice-csv", required_argument, NULL, OPT_ADVICE_CSV},
		{"sections-csv", required_argument, NULL, OPT_SECTIONS_CSV},
		{"blocking", no_argument, NULL, OPT_BLOCKING},
		{NULL, 0, NULL, 0}};
	struct ts_tt_check_opts co = TS_TT_CHECK_OPTS_INIT;
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, "timetable");
	a->co = co;
	struct ts_sim_opts *so = &a->co.sim;
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ECO:
			a->co.eco = 1;
			break;
		case OPT_CSV:
			a->csv = optarg;
			break;
		case OPT_OUT:
			a->outdir = optarg;
			break;
		case OPT_ADVICE_CSV:
			a->advice_csv = optarg;
			break;
		case OPT_SECTIONS_CSV:
			a->sections_csv = optarg;
			break;
		case OPT_BLOCKING:
			a->co.blocking = 1;
			break;
		case OPT_MIN_START_ACCEL:
			if (cli_min_start_accel("timetable", optarg, &so->min_start_accel_mps2))
				return EXIT_USAGE;
			break;
		case OPT_MASS_MODEL:
			if (cli_mass_model("timetable", optarg, so))
				return EXIT_USAGE;
			break;
		case OPT_RTOL:
			if (cli_rtol("timetable", optarg, so))
				return EXIT_USAGE;
			break;
		case OPT_PLOT:
			if (cli_add_plot("timetable", a->plots, &a->nplots, optarg))
				return EXIT_USAGE;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (a->c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind >= argc)
		return cli_usage("timetable", "missing the timetable FILE");
	if (optind + 1 < argc)
		return cli_usage("timetable", "unexpected argument '%s'", argv[optind + 1]);
	if (a->c.train_spec)
		return cli_usage("timetable", "the train comes from the timetable file, not --train");
	if (a->advice_csv && !a->co.eco)
		return cli_usage("timetable", "--advice-csv needs --eco");
	a->file = argv[optind];
	so->phys = a->c.phys;
	/* the driven course for the files; for pictures with --eco also the
	 * minimum-time one */
	a->co.record = a->csv || a->outdir || a->nplots;
	a->co.record_fastest = a->nplots && a->co.eco;
	return 0;
}

/* the time-distance graph: without --eco the driven run is the
 * minimum-time run */
struct graph {
	const struct ts_timetable *tt;
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_tt_check *chk;
};

static enum ts_status draw_graph(const char *path, const void *arg, struct ts_err *e)
{
	const struct graph *g = arg;
	return ts_plot_timetable(path, g->tt, g->rt, g->t, g->chk, NULL, cli_tmps(), e);
}

/* The files of a check: course.csv, summary.json, sections.csv and with
 * --eco advice.csv in the set of --out, --csv, --sections-csv,
 * --advice-csv, and the pictures */
static int write_files(const struct args *a, struct ts_outdir **od, const struct ts_buf *course,
		       const struct ts_buf *js, const struct ts_buf *advice,
		       const struct ts_buf *sections, const struct ts_buf *blocking,
		       const struct graph *g)
{
	struct cli_output outs[CLI_MAX_OUTPUTS];
	size_t n = 0;
	if (*od) {
		outs[n++] = (struct cli_output){"course.csv", 1, course};
		outs[n++] = (struct cli_output){"summary.json", 1, js};
		outs[n++] = (struct cli_output){"sections.csv", 1, sections};
		if (a->co.eco)
			outs[n++] = (struct cli_output){"advice.csv", 1, advice};
		if (a->co.blocking)
			outs[n++] = (struct cli_output){"blocking.csv", 1, blocking};
	}
	if (a->csv)
		outs[n++] = (struct cli_output){a->csv, 0, course};
	if (a->advice_csv)
		outs[n++] = (struct cli_output){a->advice_csv, 0, advice};
	if (a->sections_csv)
		outs[n++] = (struct cli_output){a->sections_csv, 0, sections};
	cli_add_plot_outputs(outs, &n, a->outdir, a->plots, a->nplots);
	return cli_write_outputs(od, outs, n, draw_graph, g);
}

/* The route the timetable runs (ts_timetable_route: the other way with
 * --reverse, the file's `direction: reverse` or its stops' order; over the
 * stops it lists, passing the others), its stops bound */
static enum ts_status open_route(const struct args *a, struct ts_timetable *tt,
				 struct ts_route **rt, struct ts_err *e)
{
	struct ts_route *file;
	enum ts_status st = ts_route_load(tt->route, &file, e);
	if (st)
		return st;
	st = ts_timetable_route(tt, file, a->c.reverse, rt, e);
	ts_route_free(file);
	return st;
}

int cmd_timetable(int argc, char **argv)
{
	if (argc > 1 && !strcmp(argv[1], "build"))
		return cmd_timetable_build(argc - 1, argv + 1);
	struct args a;
	int rc = parse(argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_timetable *tt = NULL;
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_tt_check chk;
	memset(&chk, 0, sizeof chk);
	struct ts_buf out = TS_BUF_INIT, js = TS_BUF_INIT, course = TS_BUF_INIT, advice = TS_BUF_INIT,
		      sections = TS_BUF_INIT, blocking = TS_BUF_INIT;
	struct ts_outdir *od = NULL;
	if (ts_timetable_load(a.file, &tt, &e) || open_route(&a, tt, &rt, &e) ||
	    !(stock = cli_stock_open(&a.c, &e)) ||
	    ts_train_build_at(stock, tt->train, tt->file, tt->train_line, tt->train_col, &t, &e) ||
	    (a.co.blocking && rt->nsignals < 2 &&
	     ts_err_set(&e, TS_ERR_INPUT, "--blocking: route '%s' (%s) has %zu signal%s facing "
			"the direction of travel, so no block section (expected `signals:` in "
			"the route file; docs/FORMATS.md)", rt->name, rt->file, rt->nsignals,
			rt->nsignals == 1 ? "" : "s")) ||
	    ts_sim_new(rt, t, &a.co.sim, &sim, &e) ||
	    /* --out waits here for another run writing DIR, and stages the set */
	    (a.outdir && ts_outdir_begin(a.outdir, cli_tmps(), &od, &e)) ||
	    ts_timetable_check(sim, tt, rt, t, &a.co, &chk, &e)) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (a.co.record)
		ts_report_course_csv(&course, rt, &chk.driven);
	if (a.co.eco)
		ts_report_advice_csv(&advice, rt, chk.drives, chk.nsections);
	ts_report_sections_csv(&sections, rt, &chk);
	if (a.co.blocking)
		ts_report_blocking_csv(&blocking, rt, &chk.blocking);
	ts_report_timetable_json(&js, tt, rt, t, &chk);
	if (!a.c.json)
		ts_report_timetable_text(&out, tt, rt, t, &chk);
	struct graph g = {tt, rt, t, &chk};
	rc = write_files(&a, &od, &course, &js, &advice, &sections, &blocking, &g);
	if (!rc)
		rc = cli_stdout(a.c.json ? &js : &out);
done:
	ts_outdir_abort(od);
	if (a.nplots)
		ts_plot_cleanup();
	ts_buf_release(&out);
	ts_buf_release(&js);
	ts_buf_release(&course);
	ts_buf_release(&advice);
	ts_buf_release(&sections);
	ts_buf_release(&blocking);
	ts_timetable_check_release(&chk);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	ts_timetable_free(tt);
	return rc;
}
