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

/* --load-transfer at one speed: one traction unit of group @g under its own
 * available effort, quasi-static (pitch.h) */
struct unit_transfer {
	const struct ts_vehicle *v;
	double factor, effort_N, q_front_N, q_rear_N, mu_needed;
};

static void unit_transfer(const struct ts_train *t, size_t g, const struct ts_phys_opts *o,
			  double speed, struct unit_transfer *u)
{
	const struct ts_vehicle *v = t->groups[g].v;
	const struct ts_suspension *s = &v->suspension;
	struct ts_effort ef;
	ts_phys_unit_effort(v, o, speed, &ef);
	const struct ts_adhesion *ad =
		o->adhesion.model == TS_ADH_VEHICLE ? &v->adhesion : &o->adhesion;
	double phi = v->adhesive_mass_kg / v->mass_kg, q[2];
	ts_pitch_static_loads(s, 1, q);
	double W = v->mass_kg * o->gravity_mps2, dq = ef.available_N * s->drawbar_height_m /
						      (s->L1_m + s->L2_m);
	u->v = v;
	u->factor = ts_pitch_adhesion_factor(s, phi, ts_phys_adhesion_mu(ad, speed));
	u->effort_N = ef.available_N;
	u->q_front_N = W * q[0] / (q[0] + q[1]) - dq;
	u->q_rear_N = W * q[1] / (q[0] + q[1]) + dq;
	u->mu_needed = ef.motor_N > 0 ? ts_pitch_adhesion_required(s, phi, o->gravity_mps2 *
								     v->adhesive_mass_kg, ef.motor_N)
				      : 0;
}

static void json_forces(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			double radius_m, const struct ts_phys_opts *o)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "train", t->spec);
	ts_report_vehicle_files(&j, t);
	ts_json_num(&j, "speed_kmh", f->speed_mps * 3.6);
	ts_json_num(&j, "mass_t", f->mass_kg / 1000);
	ts_json_num(&j, "adhesive_mass_t", t->adhesive_mass_kg / 1000);
	ts_json_num(&j, "radius_m", isinf(radius_m) ? 0 : radius_m);
	ts_json_num(&j, "w_train_permille", f->w_train_permille);
	ts_json_num(&j, "w_curve_permille", f->w_curve_permille);
	ts_json_num(&j, "w_gradient_permille", f->w_gradient_permille);
	ts_json_num(&j, "w_total_permille", f->w_total_permille);
	ts_json_num(&j, "resistance_kn", f->resistance_N / 1000);
	/* an unlimited power (at rest, or a unit with only an effort table) or
	 * adhesion (none) limit is null */
	ts_json_num(&j, "effort_tractive_kn", f->effort.tractive_N / 1000);
	ts_json_num(&j, "effort_power_kn", f->effort.power_N / 1000);
	ts_json_num(&j, "effort_motor_kn", f->effort.motor_N / 1000);
	ts_json_num(&j, "effort_adhesion_kn", f->effort.adhesion_N / 1000);
	ts_json_num(&j, "effort_available_kn", f->effort.available_N / 1000);
	ts_json_str(&j, "limited_by", ts_limit_name(f->effort.limit));
	ts_json_num(&j, "adhesion_required", f->adhesion_required);
	ts_json_num(&j, "surplus_kn", (f->effort.available_N - f->resistance_N) / 1000);
	if (o->load_transfer) {
		ts_json_open(&j, "load_transfer", '[');
		for (size_t g = 0; g < t->ngroups; g++) {
			if (!t->groups[g].v->has_traction || !t->groups[g].v->suspension.present)
				continue;
			struct unit_transfer u;
			unit_transfer(t, g, o, f->speed_mps, &u);
			ts_json_open(&j, NULL, '{');
			ts_json_str(&j, "vehicle", u.v->id);
			ts_json_num(&j, "adhesion_factor", u.factor);
			ts_json_num(&j, "unit_effort_kn", u.effort_N / 1000);
			ts_json_num(&j, "wheel_load_front_kn", u.q_front_N / 1000);
			ts_json_num(&j, "wheel_load_rear_kn", u.q_rear_N / 1000);
			ts_json_num(&j, "adhesion_required_unloaded", u.mu_needed);
			ts_json_close(&j, '}');
		}
		ts_json_close(&j, ']');
	}
	ts_json_close(&j, '}');
}

/* @force_N in kN as text, or "unlimited" (a power limit at rest, an adhesion
 * limit under adhesion none) */
static const char *kn_text(char *buf, size_t n, double force_N)
{
	if (isfinite(force_N))
		snprintf(buf, n, "%.2f kN", force_N / 1000);
	else
		snprintf(buf, n, "unlimited");
	return buf;
}

static void text_forces(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			double radius_m, const struct ts_phys_opts *o)
{
	char te[32], pw[32], ad[32];
	ts_buf_printf(b, "train            %s: %.1f t, %zu traction unit%s, adhesive mass %.1f t\n",
		      t->spec, t->mass_kg / 1000, t->traction_units,
		      t->traction_units == 1 ? "" : "s", t->adhesive_mass_kg / 1000);
	ts_buf_printf(b, "speed            %.2f km/h\n", f->speed_mps * 3.6);
	if (isinf(radius_m))
		ts_buf_printf(b, "place            gradient %.2f permille, straight track\n",
			      f->w_gradient_permille);
	else
		ts_buf_printf(b, "place            gradient %.2f permille, curve radius %.*f m\n",
			      f->w_gradient_permille, radius_m < 10 ? 3 : 0, radius_m);
	ts_buf_printf(b, "resistance       train %.3f + curve %.3f + gradient %.3f = %.3f permille\n",
		      f->w_train_permille, f->w_curve_permille, f->w_gradient_permille,
		      f->w_total_permille);
	ts_buf_printf(b, "                 = %.2f kN\n", f->resistance_N / 1000);
	ts_buf_printf(b, "effort limits    tractive effort %s, power %s, adhesion %s\n",
		      kn_text(te, sizeof te, f->effort.tractive_N),
		      kn_text(pw, sizeof pw, f->effort.power_N),
		      kn_text(ad, sizeof ad, f->effort.adhesion_N));
	ts_buf_printf(b, "available        %.2f kN, limited by %s\n", f->effort.available_N / 1000,
		      ts_limit_name(f->effort.limit));
	ts_buf_printf(b, "adhesion needed  %.4f to transmit %.2f kN\n", f->adhesion_required,
		      f->effort.motor_N / 1000);
	ts_buf_printf(b, "surplus          %.2f kN (%s)\n",
		      (f->effort.available_N - f->resistance_N) / 1000,
		      f->effort.available_N >= f->resistance_N ? "can accelerate or hold"
							       : "decelerates");
	for (size_t g = 0; o->load_transfer && g < t->ngroups; g++) {
		if (!t->groups[g].v->has_traction || !t->groups[g].v->suspension.present)
			continue;
		struct unit_transfer u;
		unit_transfer(t, g, o, f->speed_mps, &u);
		ts_buf_printf(b, "load transfer    %s: adhesion limit x %.4f; under %.2f kN wheel loads "
				 "front %.2f kN, rear %.2f kN;\n"
				 "                 the front wheelset needs adhesion %.4f to transmit "
				 "the tractive-effort/power limit\n",
			      u.v->id, u.factor, u.effort_N / 1000, u.q_front_N / 1000,
			      u.q_rear_N / 1000, u.mu_needed);
	}
}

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

/* ",%.4f" of @force_N in kN, or an empty field where the limit is unlimited */
static void csv_kn(struct ts_buf *b, double force_N)
{
	if (isfinite(force_N))
		ts_buf_printf(b, ",%.4f", force_N / 1000);
	else
		ts_buf_printf(b, ",");
}

static void table_csv(struct ts_buf *b, const struct ts_train *t, const struct ts_phys_opts *o,
		      double from, double to, double step, const double *grads, int ng)
{
	/* the columns of --json; an unlimited limit is an empty field */
	ts_buf_printf(b, "speed_kmh,effort_tractive_kn,effort_power_kn,effort_motor_kn,"
			 "effort_adhesion_kn,effort_available_kn");
	for (int i = 0; i < ng; i++)
		ts_buf_printf(b, ",resistance_%g_permille_kn", grads[i]);
	ts_buf_printf(b, "\n");
	long n = lround((to - from) / step);
	for (long k = 0; k <= n; k++) {
		double v = from + (double)k * step;
		struct ts_forces f;
		ts_phys_forces(t, o, v, 0, INFINITY, &f);
		ts_buf_printf(b, "%.3f", v * 3.6);
		csv_kn(b, f.effort.tractive_N);
		csv_kn(b, f.effort.power_N);
		csv_kn(b, f.effort.motor_N);
		csv_kn(b, f.effort.adhesion_N);
		csv_kn(b, f.effort.available_N);
		for (int i = 0; i < ng; i++) {
			ts_phys_forces(t, o, v, grads[i], INFINITY, &f);
			csv_kn(b, f.resistance_N);
		}
		ts_buf_printf(b, "\n");
	}
}

int cmd_forces(int argc, char **argv)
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
	const char *plots[CLI_MAX_PLOTS];
	int nplots = 0;
	struct cli_common c;
	cli_common_init(&c, "forces");
	double speed = NAN, gradient = 0, radius = INFINITY;
	double from = 0, to = NAN, step = 10 / 3.6;
	double grads[16] = {0, 5, 10, 15, 20, 25};
	int ng = 6, table = 0;
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_SPEED:
			if (cli_quantity_in("forces", "speed", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &speed))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENT:
			if (cli_quantity_in("forces", "gradient", optarg, TS_Q_PERMILLE, "permille",
					    &cli_gradient, &gradient))
				return EXIT_USAGE;
			break;
		case OPT_RADIUS:
			if (cli_quantity_in("forces", "radius", optarg, TS_Q_LENGTH, "m",
					    &cli_curve_radius, &radius))
				return EXIT_USAGE;
			break;
		case OPT_TABLE:
			table = 1;
			break;
		case OPT_FROM:
			if (cli_quantity_in("forces", "from", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &from))
				return EXIT_USAGE;
			break;
		case OPT_TO:
			if (cli_quantity_in("forces", "to", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed, &to))
				return EXIT_USAGE;
			break;
		case OPT_STEP:
			if (cli_quantity_in("forces", "step", optarg, TS_Q_SPEED, "km/h",
					    &cli_vehicle_speed_pos, &step))
				return EXIT_USAGE;
			break;
		case OPT_GRADIENTS:
			if ((ng = parse_gradients(optarg, grads, 16)) < 0)
				return EXIT_USAGE;
			break;
		case OPT_PLOT:
			if (cli_add_plot("forces", plots, &nplots, optarg))
				return EXIT_USAGE;
			break;
		case OPT_LOAD_TRANSFER:
			c.phys.load_transfer = 1;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage("forces", "unexpected argument '%s'", argv[optind]);
	if (!c.train_spec)
		return cli_usage("forces", "missing --train SPEC");
	if (!table && !nplots && isnan(speed))
		return cli_usage("forces", "missing --speed V (or --table or --plot)");
	/* every option acts on what is asked for, or is refused by name */
	int one = !isnan(speed);
	if (one && table)
		return cli_usage("forces", "--speed does not apply to --table, whose speeds are "
					   "--from, --to and --step");
	if (!one && cli_given(&c, OPT_GRADIENT))
		return cli_usage("forces", "--gradient does not apply to --table or --plot, which "
					   "take --gradients; it applies to one speed (--speed)");
	if (!one && cli_given(&c, OPT_RADIUS))
		return cli_usage("forces", "--radius does not apply to --table or --plot, which are "
					   "on straight track; it applies to one speed (--speed)");
	if (!one && c.json)
		return cli_usage("forces", "--json does not apply to --table or --plot; it applies "
					   "to one speed (--speed)");
	static const int diagram[] = {OPT_FROM, OPT_TO, OPT_GRADIENTS};
	for (size_t i = 0; i < sizeof diagram / sizeof diagram[0]; i++)
		if (!table && !nplots && cli_given(&c, diagram[i]))
			return cli_usage("forces", "--%s does not apply to one speed (--speed); it "
						   "applies to --table and --plot",
					 cli_option_name(opts, diagram[i]));
	if (!table && cli_given(&c, OPT_STEP))
		return cli_usage("forces", "--step does not apply to %s; it applies to --table",
				 nplots ? "--plot" : "one speed (--speed)");
	if (cli_given(&c, OPT_CURVE_MODEL) && !cli_given(&c, OPT_RADIUS))
		return cli_usage("forces", one ? "--curve-model does not apply to straight track; it "
						 "applies to a curve (--radius)"
					       : "--curve-model does not apply to --table or --plot, "
						 "which are on straight track; it applies to a curve "
						 "(--speed with --radius)");
	if (!table && !nplots && c.phys.exact_gradient && !cli_given(&c, OPT_GRADIENT))
		return cli_usage("forces", "--exact-gradient does not apply to level track; it "
					   "applies to a gradient (--gradient)");

	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = cli_stock_open(&c, &e);
	struct ts_train *t = NULL;
	int rc = 0;
	if (!stock) {
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (ts_train_build(stock, c.train_spec, &t, &e) ||
	    (c.phys.load_transfer && ts_pitch_check_load_transfer(t, &e))) {
		rc = cli_fail(&e);
		goto done;
	}
	struct ts_buf b = TS_BUF_INIT;
	if (isnan(to))
		to = t->max_speed_mps;
	if (nplots && !(to > from && from >= 0 && isfinite(to))) {
		rc = cli_usage("forces", "--from and --to must give 0 <= from < to for --plot");
		goto done;
	}
	for (int i = 0; i < nplots; i++) {
		if (ts_plot_effort(plots[i], t, &c.phys, from, to, grads, (size_t)ng, NULL,
				   cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (table) {
		if (!(step > 0) || !(to >= from) || from < 0 || (to - from) / step > 100000) {
			rc = cli_usage("forces", "--from, --to and --step must give 0 <= from <= to "
						 "and at most 100000 steps");
			goto done;
		}
		table_csv(&b, t, &c.phys, from, to, step, grads, ng);
	} else if (nplots && isnan(speed)) {
		/* only pictures: nothing on stdout */
	} else {
		struct ts_forces f;
		ts_phys_forces(t, &c.phys, speed, gradient, radius, &f);
		if (c.json)
			json_forces(&b, t, &f, radius, &c.phys);
		else
			text_forces(&b, t, &f, radius, &c.phys);
	}
	rc = cli_stdout(&b);
	ts_buf_release(&b);
done:
	if (nplots)
		ts_plot_cleanup();
	ts_train_free(t);
	ts_stock_free(stock);
	return rc;
}
