/* cli_forces.c - `trainsim forces`: every resistance and effort term of a
 * train at one speed and place, or the tractive-effort diagram as CSV or
 * as a picture. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim forces --train SPEC --speed V [--gradient G] [--radius R]\n"
	"                       [--adhesion A] [--load-transfer] [--json] [--plot FILE]\n"
	"       trainsim forces --train SPEC --table [--from V] [--to V] [--step V]\n"
	"                       [--gradients G,G,...] [--plot FILE]\n"
	"       trainsim forces --train SPEC --plot FILE [--from V] [--to V]\n"
	"                       [--gradients G,G,...]\n"
	"Every term of the resistance and traction model for train SPEC at speed V\n"
	"(km/h unless a unit is given, such as 60mph) on a gradient G (permille\n"
	"unless a unit is given, such as 2.5%; or a rise of 1 in N, 1:200; + uphill)\n"
	"and a curve of radius R (m).  With --table: the tractive-effort diagram as\n"
	"CSV; with --plot: as a picture (beside the other two).\n"
	"\n"
	"Which options apply: --stock, --adhesion, --tractive-effort, --gravity and\n"
	"--load-transfer to every mode; --gradient, --radius and --json to one speed\n"
	"(--speed); --from, --to and --gradients to --table and --plot, which are on\n"
	"straight track; --step to --table.  --curve-model needs a curve (--speed with\n"
	"--radius), --exact-gradient a gradient (--gradient, or the gradients of\n"
	"--table and --plot).  An option that does not apply is refused (exit 2).\n"
	"\n"
	"  --train SPEC          vehicles from the stock: 'el18', '2*el18 + 17*wagon_4x18t',\n"
	"                        'el18 + 980t*wagon_4x18t'; a term may be a vehicle or\n"
	"                        train file: './my/loco.yaml + 10*wagon_4x18t'\n"
	"  --stock DIR           a directory of vehicle files ID.yaml, searched before\n"
	"                        rolling_stock/ (repeat it for more, first found wins)\n"
	"  --adhesion A          dry (Curtius-Kniffler, default), wet (mu = 0.15), chapter\n"
	"                        (the source chapter's 0.139 + 4.48/(v + 34.2), v km/h;\n"
	"                        also 'uic'), ck, none, or a coefficient such as 0.15\n"
	"  --tractive-effort F   effort per traction unit at every speed (kN)\n"
	"  --load-transfer       the adhesion limit of each traction unit with a suspension\n"
	"                        block is that of its most unloaded wheelset (as run\n"
	"                        --load-transfer); with --speed, its wheel loads under its\n"
	"                        available effort and the adhesion that wheelset needs\n"
	"  --gravity G           m/s2 (default 9.81)\n"
	"  --curve-model M       rockl (default) or 800/R\n"
	"  --exact-gradient      1000 sin(atan(s/1000)) instead of w = s\n"
	"  --json                one JSON object on stdout\n"
	"  --table               the diagram as CSV: effort limits (the columns of --json;\n"
	"                        an unlimited one is an empty field) and the resistance on\n"
	"                        each gradient, from --from to --to (default 0 to the\n"
	"                        train's maximum speed) every --step (default 10 km/h)\n"
	"  --gradients G,G,...   the gradients of --table and --plot, each as --gradient\n"
	"                        takes it (default 0,5,10,15,20,25 permille)\n"
	"  --plot FILE           draw the diagram (tractive-effort, power and adhesion\n"
	"                        limits, available effort, resistance on each gradient on\n"
	"                        straight track, balancing speeds) as FILE.svg, FILE.png\n"
	"                        or FILE.pdf (the name's ending chooses); may be repeated\n";

enum { OPT_SPEED = OPT_CMD_BASE, OPT_GRADIENT, OPT_RADIUS, OPT_TABLE, OPT_FROM, OPT_TO,
       OPT_STEP, OPT_GRADIENTS, OPT_PLOT, OPT_LOAD_TRANSFER };

/* --gradients 0,5,10: up to @max gradients, each as --gradient takes it (per
 * mille unless a unit is given, 2.5%, 1:200); the count, or -1 after a usage
 * message. */
static int parse_gradients(const char *arg, double *g, int max)
{
	int n = 0;
	for (const char *s = arg;;) {
		const char *comma = strchr(s, ',');
		size_t len = comma ? (size_t)(comma - s) : strlen(s);
		char item[64];
		if (n == max || len >= sizeof item || len == strspn(s, " \t")) {
			cli_usage("forces", "--gradients '%s' is not a list of up to %d gradients "
				  "such as 0,5,10", arg, max);
			return -1;
		}
		memcpy(item, s, len);
		item[len] = '\0';
		if (cli_quantity_in("forces", "gradients", item, TS_Q_PERMILLE, "permille",
				    &cli_gradient, &g[n]))
			return -1;
		n++;
		if (!comma)
			return n;
		s = comma + 1;
	}
}

struct args {
	struct cli_common c;
	const char *plots[CLI_MAX_PLOTS];
	int nplots;
	double speed, gradient, radius;       /* one speed (NAN: none), SI */
	double from, to, step;                /* the diagram's speeds (to NAN: the train's top) */
	double grads[16];                     /* its gradients, per mille */
	int ng, table;
};

/* Whether the options given fit what is asked for: one speed, or --table
 * and --plot; a usage error printed, EXIT_USAGE. */
static int check_modes(const struct args *a, const struct option *opts);

/* The command line into *@a: 0 (a->c.help: the help was printed) or
 * EXIT_USAGE after a usage error, printed. */
static int parse(int argc, char **argv, struct args *a)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"speed", required_argument, NULL, OPT_SPEED},
		{"gradient", required_argument, NULL, OPT_GRADIENT},
		{"radius", required_argument, NULL, OPT_RADIUS},
		{"table", no_argument, NULL, OPT_TABLE},
		{"from", required_argument, NULL, OPT_FROM},
		{"to", required_argument, NULL, OPT_TO},
		{"step", required_argument, NULL, OPT_STEP},
		{"gradients", required_argument, NULL, OPT_GRADIENTS},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"load-transfer", no_argument, NULL, OPT_LOAD_TRANSFER},
		{NULL, 0, NULL, 0}};
	static const double grads[] = {0, 5, 10, 15, 20, 25};
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, "forces");
	a->speed = NAN;
	a->radius = INFINITY;
	a->to = NAN;
	a->step = ts_mps(10);
	memcpy(a->grads, grads, sizeof grads);
	a->ng = 6;
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_SPEED:
			if (cli_quantity_in("forces", "speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &a->speed))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENT:
			if (cli_quantity_in("forces", "gradient", optarg, TS_Q_PERMILLE, "permille",
					    &cli_gradient, &a->gradient))
				return EXIT_USAGE;
			break;
		case OPT_RADIUS:
			if (cli_quantity_in("forces", "radius", optarg, TS_Q_LENGTH, "m",
					    &cli_curve_radius, &a->radius))
				return EXIT_USAGE;
			break;
		case OPT_TABLE:
			a->table = 1;
			break;
		case OPT_FROM:
			if (cli_quantity_in("forces", "from", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &a->from))
				return EXIT_USAGE;
			break;
		case OPT_TO:
			if (cli_quantity_in("forces", "to", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &a->to))
				return EXIT_USAGE;
			break;
		case OPT_STEP:
			if (cli_quantity_in("forces", "step", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed_pos, &a->step))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENTS:
			if ((a->ng = parse_gradients(optarg, a->grads, 16)) < 0)
				return EXIT_USAGE;
			break;
		case OPT_PLOT:
			if (cli_add_plot("forces", a->plots, &a->nplots, optarg))
				return EXIT_USAGE;
			break;
		case OPT_LOAD_TRANSFER:
			a->c.phys.load_transfer = 1;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (a->c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage("forces", "unexpected argument '%s'", argv[optind]);
	return check_modes(a, opts);
}

static int check_modes(const struct args *a, const struct option *opts)
{
	const struct cli_common *c = &a->c;
	if (!c->train_spec)
		return cli_usage("forces", "missing --train SPEC");
	if (!a->table && !a->nplots && isnan(a->speed))
		return cli_usage("forces", "missing --speed V (or --table or --plot)");
	/* every option acts on what is asked for, or is refused by name */
	int one = !isnan(a->speed);
	if (one && a->table)
		return cli_usage("forces", "--speed does not apply to --table, whose speeds are "
					   "--from, --to and --step");
	if (!one && cli_given(c, OPT_GRADIENT))
		return cli_usage("forces", "--gradient does not apply to --table or --plot, which "
					   "take --gradients; it applies to one speed (--speed)");
	if (!one && cli_given(c, OPT_RADIUS))
		return cli_usage("forces", "--radius does not apply to --table or --plot, which are "
					   "on straight track; it applies to one speed (--speed)");
	if (!one && c->json)
		return cli_usage("forces", "--json does not apply to --table or --plot; it applies "
					   "to one speed (--speed)");
	static const int diagram[] = {OPT_FROM, OPT_TO, OPT_GRADIENTS};
	for (size_t i = 0; i < sizeof diagram / sizeof diagram[0]; i++)
		if (!a->table && !a->nplots && cli_given(c, diagram[i]))
			return cli_usage("forces", "--%s does not apply to one speed (--speed); it "
						   "applies to --table and --plot",
					 cli_option_name(opts, diagram[i]));
	if (!a->table && cli_given(c, OPT_STEP))
		return cli_usage("forces", "--step does not apply to %s; it applies to --table",
				 a->nplots ? "--plot" : "one speed (--speed)");
	if (cli_given(c, OPT_CURVE_MODEL) && !cli_given(c, OPT_RADIUS))
		return cli_usage("forces", one ? "--curve-model does not apply to straight track; it "
						 "applies to a curve (--radius)"
					       : "--curve-model does not apply to --table or --plot, "
						 "which are on straight track; it applies to a curve "
						 "(--speed with --radius)");
	if (!a->table && !a->nplots && c->phys.exact_gradient && !cli_given(c, OPT_GRADIENT))
		return cli_usage("forces", "--exact-gradient does not apply to level track; it "
					   "applies to a gradient (--gradient)");
	return 0;
}

int cmd_forces(int argc, char **argv)
{
	struct args a;
	int rc = parse(argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&a.c, &e);
	struct ts_train *t = NULL;
	if (!stock) {
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (ts_train_build(stock, a.c.train_spec, &t, &e) ||
	    (a.c.phys.load_transfer && ts_pitch_check_load_transfer(t, &e))) {
		rc = cli_fail(&e);
		goto done;
	}
	struct ts_buf b = TS_BUF_INIT;
	if (isnan(a.to))
		a.to = t->max_speed_mps;
	if (a.nplots && !(a.to > a.from && a.from >= 0 && isfinite(a.to))) {
		rc = cli_usage("forces", "--from and --to must give 0 <= from < to for --plot");
		goto done;
	}
	for (int i = 0; i < a.nplots; i++) {
		if (ts_plot_effort(a.plots[i], t, &a.c.phys, a.from, a.to, a.grads, (size_t)a.ng,
				   NULL, cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (a.table) {
		if (!(a.step > 0) || !(a.to >= a.from) || a.from < 0 ||
		    (a.to - a.from) / a.step > 100000) {
			rc = cli_usage("forces", "--from, --to and --step must give 0 <= from <= to "
						 "and at most 100000 steps");
			goto done;
		}
		ts_report_effort_csv(&b, t, &a.c.phys, a.from, a.to, a.step, a.grads, a.ng);
	} else if (a.nplots && isnan(a.speed)) {
		/* only pictures: nothing on stdout */
	} else {
		struct ts_forces f;
		ts_phys_forces(t, &a.c.phys, a.speed, a.gradient, a.radius, &f);
		if (a.c.json)
			ts_report_forces_json(&b, t, &f, a.radius, &a.c.phys);
		else
			ts_report_forces_text(&b, t, &f, a.radius, &a.c.phys);
	}
	rc = cli_stdout(&b);
	ts_buf_release(&b);
done:
	if (a.nplots)
		ts_plot_cleanup();
	ts_train_free(t);
	ts_stock_free(stock);
	return rc;
}
