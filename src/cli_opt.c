/* cli_opt.c - `trainsim maxload` and `trainsim maxgrade`: the heaviest
 * trailing load and the steepest gradient, steady state or simulated. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char maxload_usage[] =
	"Usage: trainsim maxload --train LOCOS --wagon ID --speed V --gradient G [--radius R]\n"
	"                        [--start]\n"
	"       trainsim maxload --train LOCOS --wagon ID --route FILE [--reverse]\n"
	"                        [--min-speed V] [--max-time T]\n"
	"       trainsim maxload --train LOCOS --wagon ID --gradients G,G,...\n"
	"                        --speeds V,V,... [--radius R] [--csv FILE]\n"
	"                        [--plot FILE]...\n"
	"The largest trailing mass of wagon type ID behind the traction units LOCOS\n"
	"(a train spec or a train file, as for `trainsim forces`; ID may be a file):\n"
	"in steady state, where the available effort at V covers the resistance of\n"
	"locomotives and load on gradient G (with --start the train must also start\n"
	"from rest there); or along a route, where the run completes, keeps the\n"
	"minimum speed V as `trainsim run --min-speed` does, takes at most T (s unless\n"
	"a unit is given), and the train can start at every stop.  With --gradients\n"
	"and --speeds: a load table, the steady answer for every gradient and speed\n"
	"of the lists (with --start, each also started on its gradient).\n"
	"\n"
	"Which options apply: --stock, --adhesion, --tractive-effort, --gravity,\n"
	"--exact-gradient, --xtol, --max-evals and --json to every mode; --radius,\n"
	"--curve-model with it, and --start to the steady state and a load table;\n"
	"--min-start-acceleration with --start or along a route; --min-speed,\n"
	"--max-time, --mass-model and --rtol along a route, where --curve-model acts\n"
	"on the route's curves; --csv and --plot to a load table.  An option that\n"
	"does not apply is refused (exit 2).\n"
	"\n"
	"  --min-start-acceleration A   a start from rest must leave this acceleration over\n"
	"                        the starting resistance, gradient and curve (m/s2 unless\n"
	"                        a unit is given; default 0.01 m/s2 for a freight train,\n"
	"                        one with a wagon, 0.02 m/s2 otherwise)\n"
	"  --adhesion A, --tractive-effort F, --gravity G, --curve-model M, --stock DIR\n"
	"                        as for `trainsim forces`\n"
	"  --mass-model M, --rtol R   as for `trainsim run`\n"
	"  --xtol X              relative tolerance of the answer (default 1e-7)\n"
	"  --max-evals N         evaluation budget of the search (default 400)\n"
	"  --json                one JSON object on stdout\n"
	"  --gradients G,G,...   the gradients of a load table (permille unless a unit\n"
	"                        is given, each from -100 to 100; at most 64, no two\n"
	"                        equal)\n"
	"  --speeds V,V,...      its speeds (km/h unless a unit is given, each > 0)\n"
	"  --csv FILE            the table, one row per cell\n"
	"  --plot FILE           draw the table (load against gradient, one curve per\n"
	"                        speed, at most 16) as FILE.svg, FILE.png or FILE.pdf;\n"
	"                        may be repeated\n";

static const char maxgrade_usage[] =
	"Usage: trainsim maxgrade --train SPEC --speed V [--radius R]\n"
	"       trainsim maxgrade --train SPEC --length L --entry-speed V0 --min-speed V1\n"
	"                         [--radius R]\n"
	"       trainsim maxgrade --train SPEC --start [--radius R]\n"
	"       trainsim maxgrade --train SPEC --speeds V,V,... [--radius R] [--csv FILE]\n"
	"                         [--plot FILE]...\n"
	"The steepest gradient (per mille) on which train SPEC holds speed V; that it\n"
	"climbs over a bank of length L entered at V0 without falling below V1\n"
	"(simulated until the rear is over the top); or on which it can start from rest.\n"
	"With --speeds: the steepest gradient held at each speed of the list.\n"
	"\n"
	"Which options apply: --stock, --adhesion, --tractive-effort, --gravity,\n"
	"--exact-gradient, --radius, --curve-model with it, --xtol, --max-evals and\n"
	"--json to every mode; --mass-model and --rtol to a bank, the one mode that\n"
	"simulates; --min-start-acceleration to --start; --csv and --plot to\n"
	"--speeds.  An option that does not apply is refused (exit 2).\n"
	"\n"
	"  --adhesion A, --tractive-effort F, --gravity G, --curve-model M,\n"
	"  --exact-gradient, --stock DIR, --mass-model M, --rtol R, --xtol X,\n"
	"  --max-evals N, --json, --speeds, --csv, --plot  as for `trainsim maxload`\n"
	"  --min-start-acceleration A   with --start, as for `trainsim maxload`\n";

enum { OPT_WAGON = OPT_CMD_BASE, OPT_SPEED, OPT_GRADIENT, OPT_RADIUS, OPT_ROUTE, OPT_MIN_SPEED,
       OPT_MAX_TIME, OPT_XTOL, OPT_MAX_EVALS, OPT_MASS_MODEL, OPT_RTOL, OPT_LENGTH,
       OPT_ENTRY_SPEED, OPT_START, OPT_MIN_START_ACCEL, OPT_GRADIENTS, OPT_SPEEDS, OPT_CSV,
       OPT_PLOT };

static const struct option opts[] = {
	CLI_COMMON_OPTIONS,
	{"wagon", required_argument, NULL, OPT_WAGON},
	{"speed", required_argument, NULL, OPT_SPEED},
	{"gradient", required_argument, NULL, OPT_GRADIENT},
	{"radius", required_argument, NULL, OPT_RADIUS},
	{"route", required_argument, NULL, OPT_ROUTE},
	{"reverse", no_argument, NULL, OPT_REVERSE},
	{"min-speed", required_argument, NULL, OPT_MIN_SPEED},
	{"max-time", required_argument, NULL, OPT_MAX_TIME},
	{"xtol", required_argument, NULL, OPT_XTOL},
	{"max-evals", required_argument, NULL, OPT_MAX_EVALS},
	{"mass-model", required_argument, NULL, OPT_MASS_MODEL},
	{"rtol", required_argument, NULL, OPT_RTOL},
	{"length", required_argument, NULL, OPT_LENGTH},
	{"entry-speed", required_argument, NULL, OPT_ENTRY_SPEED},
	{"start", no_argument, NULL, OPT_START},
	{"min-start-acceleration", required_argument, NULL, OPT_MIN_START_ACCEL},
	{"gradients", required_argument, NULL, OPT_GRADIENTS},
	{"speeds", required_argument, NULL, OPT_SPEEDS},
	{"csv", required_argument, NULL, OPT_CSV},
	{"plot", required_argument, NULL, OPT_PLOT},
	{NULL, 0, NULL, 0}};

struct args {
	struct cli_common c;
	struct ts_sim_opts so;
	struct ts_opt_opts oo;
	const char *wagon, *route;
	double speed, gradient, radius, min_speed, max_time, length, entry;
	int start, have_gradient, have_start_accel;
	/* a table */
	double grads[TS_OPT_TABLE_MAX], speeds[TS_OPT_TABLE_MAX];
	size_t ngrads, nspeeds;      /* 0: not given */
	const char *csv;
	const char *plots[CLI_MAX_PLOTS];
	int nplots;
};

static int parse_list(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		      const char *unit, double *out, size_t *n);

/* --mass-model and --rtol act where a train is simulated, never on @mode
 * (steady state or a start); the message says where they apply, @where
 * ("along a route (--route)"); a usage error printed, EXIT_USAGE. */
static int refuse_sim_opts(const struct args *a, const char *mode, const char *where)
{
	static const int sim[] = {OPT_MASS_MODEL, OPT_RTOL};
	for (size_t i = 0; i < sizeof sim / sizeof sim[0]; i++)
		if (cli_given(&a->c, sim[i]))
			return cli_usage(a->c.cmd, "--%s does not apply to %s; it applies %s",
					 cli_option_name(opts, sim[i]), mode, where);
	return 0;
}

/* --curve-model acts on the curve of --radius; without one the track of
 * the steady state, a start, a bank or a table is straight */
static int refuse_straight(const struct args *a)
{
	if (cli_given(&a->c, OPT_CURVE_MODEL) && !cli_given(&a->c, OPT_RADIUS))
		return cli_usage(a->c.cmd, "--curve-model does not apply to straight track; it "
					   "applies to a curve (--radius)");
	return 0;
}

static int maxload_table(const struct args *a);
static int maxgrade_table(const struct args *a);

/* The command line of @cmd into *@a; a usage error, or with --help @usage,
 * printed here.  Returns 0 or EXIT_USAGE; a->c.help says the help was
 * printed. */
static int parse(const char *cmd, const char *usage, int argc, char **argv, struct args *a)
{
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, cmd);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	a->so = so;
	a->oo = oo;
	a->speed = a->length = a->entry = NAN;
	a->radius = INFINITY;
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		char *end;
		switch (opt) {
		case OPT_WAGON:
			a->wagon = optarg;
			break;
		case OPT_ROUTE:
			a->route = optarg;
			break;
		case OPT_START:
			a->start = 1;
			break;
		case OPT_MIN_START_ACCEL:
			if (cli_min_start_accel(cmd, optarg, &a->oo.min_start_accel_mps2))
				return EXIT_USAGE;
			a->have_start_accel = 1;
			break;
		case OPT_SPEED:
			if (cli_quantity_in(cmd, "speed", optarg, TS_Q_SPEED, "km/h", &cli_route_speed,
					    &a->speed))
				return EXIT_USAGE;
			break;
		case OPT_ENTRY_SPEED:
			if (cli_quantity_in(cmd, "entry-speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_route_speed_pos, &a->entry))
				return EXIT_USAGE;
			break;
		case OPT_MIN_SPEED:
			if (cli_quantity_in(cmd, "min-speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_route_speed_pos, &a->min_speed))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENT:
			if (cli_quantity_in(cmd, "gradient", optarg, TS_Q_PERMILLE, "permille",
					    &cli_gradient, &a->gradient))
				return EXIT_USAGE;
			a->have_gradient = 1;
			break;
		case OPT_RADIUS:
			if (cli_quantity_in(cmd, "radius", optarg, TS_Q_LENGTH, "m", &cli_curve_radius,
					    &a->radius))
				return EXIT_USAGE;
			break;
		case OPT_LENGTH:
			if (cli_quantity_in(cmd, "length", optarg, TS_Q_LENGTH, "m", &cli_route_length,
					    &a->length))
				return EXIT_USAGE;
			break;
		case OPT_MAX_TIME:
			if (cli_quantity_in(cmd, "max-time", optarg, TS_Q_TIME, "s", &cli_run_time,
					    &a->max_time))
				return EXIT_USAGE;
			break;
		case OPT_XTOL:
			a->oo.xtol_rel = strtod(optarg, &end);
			if (end == optarg || *end || !(a->oo.xtol_rel >= 1e-12 && a->oo.xtol_rel <= 1e-2))
				return cli_usage(cmd, "--xtol '%s' is not a number from 1e-12 to 1e-2", optarg);
			break;
		case OPT_MAX_EVALS: {
			long n = strtol(optarg, &end, 10);
			if (end == optarg || *end || n < 10 || n > 100000)
				return cli_usage(cmd, "--max-evals '%s' is not a whole number from 10 to 100000",
						 optarg);
			a->oo.max_evals = (int)n;
			break;
		}
		case OPT_MASS_MODEL:
			if (cli_mass_model(cmd, optarg, &a->so))
				return EXIT_USAGE;
			break;
		case OPT_RTOL:
			if (cli_rtol(cmd, optarg, &a->so))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENTS:
			if (parse_list(cmd, "gradients", optarg, TS_Q_PERMILLE, "permille", a->grads,
				       &a->ngrads))
				return EXIT_USAGE;
			break;
		case OPT_SPEEDS:
			if (parse_list(cmd, "speeds", optarg, TS_Q_SPEED, "km/h", a->speeds, &a->nspeeds))
				return EXIT_USAGE;
			break;
		case OPT_CSV:
			a->csv = optarg;
			break;
		case OPT_PLOT:
			if (cli_add_plot(cmd, a->plots, &a->nplots, optarg))
				return EXIT_USAGE;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (optind < argc)
		return cli_usage(cmd, "unexpected argument '%s'", argv[optind]);
	if (a->c.help)
		fputs(usage, stdout);
	a->so.phys = a->c.phys;
	return 0;
}

int cmd_maxload(int argc, char **argv)
{
	struct args a;
	int rc = parse("maxload", maxload_usage, argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	if (!a.c.train_spec)
		return cli_usage("maxload", "missing --train LOCOS");
	if (!a.wagon)
		return cli_usage("maxload", "missing --wagon ID");
	static const int bank[] = {OPT_LENGTH, OPT_ENTRY_SPEED};
	for (size_t i = 0; i < sizeof bank / sizeof bank[0]; i++)
		if (cli_given(&a.c, bank[i]))
			return cli_usage("maxload", "--%s does not apply to maxload; it applies to a "
						    "bank in `trainsim maxgrade`",
					 cli_option_name(opts, bank[i]));
	if (a.c.reverse && !a.route)
		return cli_usage("maxload", "--reverse needs --route (it runs the route the other way)");
	if (a.ngrads || a.nspeeds)
		return maxload_table(&a);
	if (a.csv || a.nplots)
		return cli_usage("maxload", "--csv and --plot need a load table (--gradients and "
					    "--speeds)");
	int steady = !isnan(a.speed) || a.have_gradient;
	if (steady == !!a.route)
		return cli_usage("maxload", "give either --speed and --gradient (steady state) or "
					    "--route (along a route)");
	if (steady && (isnan(a.speed) || !a.have_gradient))
		return cli_usage("maxload", "the steady state needs both --speed and --gradient");
	if (steady && (a.min_speed > 0 || a.max_time > 0))
		return cli_usage("maxload", "--min-speed and --max-time apply to --route");
	if (!steady && a.start)
		return cli_usage("maxload", "--start applies to the steady state (--speed, --gradient); "
					    "along a route every stop is a start");
	if (steady && a.have_start_accel && !a.start)
		return cli_usage("maxload", "--min-start-acceleration applies with --start or --route");
	if (steady && ((rc = refuse_sim_opts(&a, "the steady state (--speed, --gradient)",
					     "along a route (--route)")) ||
		       (rc = refuse_straight(&a))))
		return rc;
	if (!steady && cli_given(&a.c, OPT_RADIUS))
		return cli_usage("maxload", "--radius does not apply along a route (--route), whose "
					    "curves are the route's; it applies to the steady state and "
					    "a load table");
	a.oo.start = a.start;

	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&a.c, &e);
	struct ts_route *route = NULL;
	struct ts_train *checked = NULL;
	struct ts_maxload_result r;
	enum ts_status st;
	if (!stock) {
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (steady) {
		st = ts_opt_maxload_steady(stock, a.c.train_spec, a.wagon, &a.c.phys, a.speed,
					   a.gradient, a.radius, &a.oo, &r, &e);
	} else {
		st = cli_route_open(&a.c, a.route, &route, &e);
		a.so.min_speed_mps = a.min_speed;
		if (!st)
			st = ts_opt_maxload_route(stock, a.c.train_spec, a.wagon, route, &a.so,
						  a.max_time, &a.oo, &r, &e);
	}
	if (st) {
		rc = cli_fail(&e);
		goto done;
	}
	char check[700];
	ts_report_maxload_check(check, sizeof check, a.c.train_spec, a.wagon, r.mass_kg);
	/* the train to check with, as `trainsim run` builds it: its vehicles' files */
	if (a.c.json && ts_train_build(stock, check, &checked, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	struct ts_maxload_query q = {a.c.train_spec, a.wagon, steady, a.start, a.speed,
				     a.min_speed, check, checked, route};
	struct ts_buf b = TS_BUF_INIT;
	if (a.c.json)
		ts_report_maxload_json(&b, &q, &r);
	else
		ts_report_maxload_text(&b, &q, &r);
	/* the text's last line: the run to check it with runs the same way */
	if (!a.c.json && route && route->reversed)
		ts_buf_printf(&b, "direction          reverse: the route run the other way (check "
				  "with `trainsim run --reverse`)\n");
	rc = cli_stdout(&b);
	ts_buf_release(&b);
done:
	ts_train_free(checked);
	ts_route_free(route);
	ts_stock_free(stock);
	return rc;
}

int cmd_maxgrade(int argc, char **argv)
{
	struct args a;
	int rc = parse("maxgrade", maxgrade_usage, argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	if (!a.c.train_spec)
		return cli_usage("maxgrade", "missing --train SPEC");
	if (cli_given(&a.c, OPT_WAGON))
		return cli_usage("maxgrade", "--wagon does not apply to maxgrade, whose train is all "
					     "of --train; it applies to `trainsim maxload`");
	if (a.have_gradient)
		return cli_usage("maxgrade", "--gradient does not apply to maxgrade, which finds the "
					     "gradient; it applies to `trainsim maxload` and `trainsim "
					     "forces`");
	if (a.c.reverse)
		return cli_usage("maxgrade", "--reverse does not apply to maxgrade, which climbs a "
					     "bank of its own; it applies along a route (`trainsim "
					     "maxload --route`, `trainsim run`)");
	if (a.route)
		return cli_usage("maxgrade", "--route does not apply to maxgrade, which climbs a bank "
					     "of its own (--length); it applies to `trainsim maxload` "
					     "and `trainsim run`");
	if (cli_given(&a.c, OPT_MAX_TIME))
		return cli_usage("maxgrade", "--max-time does not apply to maxgrade; it applies to "
					     "`trainsim maxload --route`");
	if (a.ngrads)
		return cli_usage("maxgrade", "--gradients is for `trainsim maxload`; maxgrade takes "
					     "--speeds");
	if (a.nspeeds)
		return maxgrade_table(&a);
	if (a.csv || a.nplots)
		return cli_usage("maxgrade", "--csv and --plot need a table (--speeds)");
	int bank = !isnan(a.length) || !isnan(a.entry);
	int modes = !isnan(a.speed) + bank + a.start;
	if (modes != 1)
		return cli_usage("maxgrade", "give one of --speed V, --length L with --entry-speed V0 "
					     "and --min-speed V1, or --start");
	if (bank && (isnan(a.length) || isnan(a.entry) || !(a.min_speed > 0)))
		return cli_usage("maxgrade", "a bank needs --length, --entry-speed and --min-speed");
	if (!bank && a.min_speed > 0)
		return cli_usage("maxgrade", "--min-speed applies to a bank (--length)");
	if (a.have_start_accel && !a.start)
		return cli_usage("maxgrade", "--min-start-acceleration applies to --start");
	if ((!bank && (rc = refuse_sim_opts(&a, a.start ? "a start (--start)"
							: "the steady state (--speed)",
					     "to a bank (--length)"))) ||
	    (rc = refuse_straight(&a)))
		return rc;

	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&a.c, &e);
	struct ts_train *t = NULL;
	struct ts_maxgrade_result r;
	enum ts_status st = stock ? ts_train_build(stock, a.c.train_spec, &t, &e)
				  : ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
	if (!st) {
		if (bank)
			st = ts_opt_maxgrade_bank(t, &a.so, a.length, a.radius, a.entry, a.min_speed,
						  &a.oo, &r, &e);
		else if (a.start)
			st = ts_opt_maxgrade_start(t, &a.c.phys, a.radius, &a.oo, &r, &e);
		else
			st = ts_opt_maxgrade_steady(t, &a.c.phys, a.speed, a.radius, &a.oo, &r, &e);
	}
	if (st) {
		rc = cli_fail(&e);
		goto done;
	}
	struct ts_maxgrade_query q = {a.c.train_spec, t, bank, a.start};
	struct ts_buf b = TS_BUF_INIT;
	if (a.c.json)
		ts_report_maxgrade_json(&b, &q, &r);
	else
		ts_report_maxgrade_text(&b, &q, &r);
	rc = cli_stdout(&b);
	ts_buf_release(&b);
done:
	ts_train_free(t);
	ts_stock_free(stock);
	return rc;
}

/* ---- tables: lists of gradients and speeds ---- */

/* A comma-separated list given to --@opt, each value with an optional unit
 * (cli_quantity, default @unit) into @out and its length into *@n; a usage
 * error printed, EXIT_USAGE. */
static int parse_list(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		      const char *unit, double *out, size_t *n)
{
	const int grade = q == TS_Q_PERMILLE;
	size_t k = 0;
	for (const char *s = arg;;) {
		const char *end = strchr(s, ',');
		size_t len = end ? (size_t)(end - s) : strlen(s);
		if (k == TS_OPT_TABLE_MAX)
			return cli_usage(cmd, "--%s has more than %d values", opt, TS_OPT_TABLE_MAX);
		size_t b = strspn(s, " \t");
		if (b >= len)
			return cli_usage(cmd, "--%s '%s': value %zu is empty", opt, arg, k + 1);
		char elem[128];
		if (len >= sizeof elem)
			return cli_usage(cmd, "--%s: value %zu is too long", opt, k + 1);
		memcpy(elem, s, len);
		elem[len] = 0;
		char name[64];
		snprintf(name, sizeof name, "%s: value %zu", opt, k + 1);
		if (cli_quantity_in(cmd, name, elem, q, unit, grade ? &cli_gradient : &cli_route_speed_pos,
				    &out[k]))
			return EXIT_USAGE;
		for (size_t i = 0; i < k; i++)
			if (out[i] == out[k])
				return cli_usage(cmd, "--%s gives %g %s twice (values %zu and %zu)", opt,
						 grade ? out[k] : ts_kmh(out[k]),
						 grade ? "permille" : "km/h", i + 1, k + 1);
		k++;
		if (!end)
			break;
		s = end + 1;
	}
	*n = k;
	return 0;
}

/* the picture of a load table (@lt) or of a gradient table (@gt) */
struct table {
	const struct ts_maxload_table *lt;
	const struct ts_maxgrade_table *gt;
};

static enum ts_status draw_table(const char *path, const void *arg, struct ts_err *e)
{
	const struct table *tb = arg;
	return tb->lt ? ts_plot_maxload_table(path, tb->lt, NULL, cli_tmps(), e)
		      : ts_plot_maxgrade_table(path, tb->gt, NULL, cli_tmps(), e);
}

/* The files a table asks for (CSV, pictures), then the table on stdout. */
static int write_table(const struct args *a, const struct ts_buf *csv, const struct ts_buf *out,
		       const struct ts_maxload_table *lt, const struct ts_maxgrade_table *gt)
{
	struct cli_output outs[CLI_MAX_OUTPUTS];
	size_t n = 0;
	if (a->csv)
		outs[n++] = (struct cli_output){a->csv, 0, csv};
	cli_add_plot_outputs(outs, &n, NULL, a->plots, a->nplots);
	struct ts_outdir *od = NULL;
	struct table tb = {lt, gt};
	int rc = cli_write_outputs(&od, outs, n, draw_table, &tb);
	if (a->nplots)
		ts_plot_cleanup();
	return rc ? rc : cli_stdout(out);
}

static int maxload_table(const struct args *a)
{
	if (!a->ngrads || !a->nspeeds)
		return cli_usage("maxload", "a load table needs both --gradients and --speeds");
	if (!isnan(a->speed) || a->have_gradient)
		return cli_usage("maxload", "--speed and --gradient give one answer; a load table "
					    "takes --gradients and --speeds");
	if (a->route)
		return cli_usage("maxload", "a load table (--gradients and --speeds) is steady state; "
					    "it does not take --route");
	if (a->min_speed > 0 || a->max_time > 0)
		return cli_usage("maxload", "--min-speed and --max-time apply to --route");
	if (a->nplots && a->nspeeds > TS_PLOT_TABLE_MAX_CURVES)
		return cli_usage("maxload", "--plot draws at most %d speeds, not %zu",
				 TS_PLOT_TABLE_MAX_CURVES, a->nspeeds);
	if (a->have_start_accel && !a->start)
		return cli_usage("maxload", "--min-start-acceleration applies with --start or --route");
	int rc = refuse_sim_opts(a, "a load table (--gradients, --speeds), which is steady state",
				 "along a route (--route)");
	if (rc || (rc = refuse_straight(a)))
		return rc;
	struct ts_opt_opts oo = a->oo;
	oo.start = a->start; /* every cell also started from rest on its gradient */
	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&a->c, &e);
	if (!stock)
		return cli_fail(&e);
	struct ts_maxload_table t;
	if (ts_opt_maxload_table(stock, a->c.train_spec, a->wagon, &a->c.phys, a->grads, a->ngrads,
				 a->speeds, a->nspeeds, a->radius, &oo, &t, &e)) {
		rc = cli_fail(&e);
	} else {
		struct ts_buf csv = TS_BUF_INIT, out = TS_BUF_INIT;
		if (a->csv)
			ts_report_maxload_table_csv(&csv, &t);
		if (a->c.json) {
			/* the files of the locomotives and the wagon: one of each */
			char spec[700];
			struct ts_train *one = NULL;
			snprintf(spec, sizeof spec, "%s + 1*%s", a->c.train_spec, a->wagon);
			struct ts_err sub;
			ts_err_init(&sub);
			ts_train_build(stock, spec, &one, &sub);
			ts_report_maxload_table_json(&out, &t, one);
			ts_train_free(one);
		} else
			ts_report_maxload_table_text(&out, &t);
		rc = write_table(a, &csv, &out, &t, NULL);
		ts_buf_release(&csv);
		ts_buf_release(&out);
	}
	ts_opt_maxload_table_release(&t);
	ts_stock_free(stock);
	return rc;
}

static int maxgrade_table(const struct args *a)
{
	if (!isnan(a->speed) || !isnan(a->length) || !isnan(a->entry) || a->start ||
	    a->min_speed > 0)
		return cli_usage("maxgrade", "--speeds makes a table of its own; it does not take "
					     "--speed, --length, --entry-speed, --min-speed or --start");
	if (a->have_start_accel)
		return cli_usage("maxgrade", "--min-start-acceleration does not apply to a table "
					     "(--speeds); it applies to --start");
	int rc = refuse_sim_opts(a, "a table (--speeds)", "to a bank (--length)");
	if (rc || (rc = refuse_straight(a)))
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&a->c, &e);
	struct ts_train *train = NULL;
	struct ts_maxgrade_table t;
	memset(&t, 0, sizeof t);
	enum ts_status st = stock ? ts_train_build(stock, a->c.train_spec, &train, &e) : e.status;
	if (!st)
		st = ts_opt_maxgrade_table(train, &a->c.phys, a->speeds, a->nspeeds, a->radius, &a->oo,
					   &t, &e);
	if (st) {
		rc = cli_fail(&e);
	} else {
		struct ts_buf csv = TS_BUF_INIT, out = TS_BUF_INIT;
		if (a->csv)
			ts_report_maxgrade_table_csv(&csv, &t);
		if (a->c.json)
			ts_report_maxgrade_table_json(&out, &t, train);
		else
			ts_report_maxgrade_table_text(&out, &t);
		rc = write_table(a, &csv, &out, NULL, &t);
		ts_buf_release(&csv);
		ts_buf_release(&out);
	}
	ts_opt_maxgrade_table_release(&t);
	ts_train_free(train);
	ts_stock_free(stock);
	return rc;
}
