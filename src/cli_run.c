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

static double kwh(double j)
{
	return j / 3.6e6;
}

static void hms(char *buf, size_t n, double s)
{
	long t = lround(s);
	snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

static const char *wheelset_name(int w)
{
	return w == 1 ? "front" : w == 2 ? "rear" : "";
}

/* one phase of the pitch response as flat keys PREFIX_... */
static void json_phase(struct ts_json *j, const char *pre, const struct ts_pitch_phase *p)
{
	char k[96];
#define KEY(name) (snprintf(k, sizeof k, "%s_%s", pre, name), k)
	ts_json_num(j, KEY("max_force_kn"), p->max_force_N / 1000);
	ts_json_num(j, KEY("quasi_static_transfer_kn"), p->quasi_static_transfer_N / 1000);
	ts_json_num(j, KEY("max_pitch_mrad"), p->pitch.found ? p->pitch.value * 1000 : NAN);
	ts_json_num(j, KEY("max_pitch_at_m"), p->pitch.found ? p->pitch.s_m : NAN);
	ts_json_num(j, KEY("max_pitch_at_s"), p->pitch.found ? p->pitch.t_s : NAN);
	ts_json_num(j, KEY("max_transfer_kn"), p->transfer.found ? p->transfer.value / 1000 : NAN);
	ts_json_num(j, KEY("max_transfer_at_m"), p->transfer.found ? p->transfer.s_m : NAN);
	ts_json_num(j, KEY("max_transfer_at_s"), p->transfer.found ? p->transfer.t_s : NAN);
	ts_json_num(j, KEY("min_wheel_load_kn"), p->min_load.found ? p->min_load.value / 1000 : NAN);
	ts_json_str(j, KEY("min_wheel_load_wheelset"), wheelset_name(p->min_load.wheelset));
	ts_json_num(j, KEY("min_wheel_load_at_m"), p->min_load.found ? p->min_load.s_m : NAN);
	ts_json_num(j, KEY("min_wheel_load_at_s"), p->min_load.found ? p->min_load.t_s : NAN);
#undef KEY
}

static void json_pitch(struct ts_json *j, const struct dyn_report *d)
{
	const struct ts_pitch_result *p = &d->pitch;
	const struct ts_suspension *s = d->susp;
	ts_json_open(j, "pitch", '{');
	ts_json_str(j, "pitch_vehicle", d->vehicle);
	ts_json_str(j, "pitch_model", p->rigid_rods ? "2-DOF z, chi (rigid traction rods)"
						    : "3-DOF x, z, chi");
	ts_json_num(j, "drawbar_height_m", s->drawbar_height_m);
	ts_json_num(j, "wheelbase_m", s->L1_m + s->L2_m);
	ts_json_num(j, "static_load_front_kn", p->q_static_N[0] / 1000);
	ts_json_num(j, "static_load_rear_kn", p->q_static_N[1] / 1000);
	json_phase(j, "traction", &p->phase[TS_PITCH_TRACTION]);
	json_phase(j, "braking", &p->phase[TS_PITCH_BRAKING]);
	ts_json_int(j, "pitch_integrator_steps", p->steps);
	ts_json_close(j, '}');
}

static void text_phase(struct ts_buf *b, const char *name, const struct ts_pitch_phase *p)
{
	if (!p->pitch.found) {
		ts_buf_printf(b, "  %-9s none\n", name);
		return;
	}
	ts_buf_printf(b, "  %-9s largest force %.2f kN (quasi-static transfer %.2f kN)\n", name,
		      p->max_force_N / 1000, p->quasi_static_transfer_N / 1000);
	ts_buf_printf(b, "            pitch %+.4f mrad at %.3f km (%.1f s)\n", p->pitch.value * 1000,
		      p->pitch.s_m / 1000, p->pitch.t_s);
	ts_buf_printf(b, "            load transfer %+.2f kN at %.3f km (%.1f s)\n",
		      p->transfer.value / 1000, p->transfer.s_m / 1000, p->transfer.t_s);
	ts_buf_printf(b, "            smallest wheel load %.2f kN (%s) at %.3f km (%.1f s)\n",
		      p->min_load.value / 1000, wheelset_name(p->min_load.wheelset),
		      p->min_load.s_m / 1000, p->min_load.t_s);
}

static void text_pitch(struct ts_buf *b, const struct dyn_report *d)
{
	const struct ts_pitch_result *p = &d->pitch;
	const struct ts_suspension *s = d->susp;
	ts_buf_printf(b, "\npitch and load transfer (%s, %s, drawbar %.2f m below the centre of mass, "
			 "wheelbase %.2f m;\n  static wheel loads front %.2f kN, rear %.2f kN):\n",
		      d->vehicle, p->rigid_rods ? "2-DOF, rigid traction rods" : "3-DOF",
		      s->drawbar_height_m, s->L1_m + s->L2_m, p->q_static_N[0] / 1000,
		      p->q_static_N[1] / 1000);
	text_phase(b, "traction", &p->phase[TS_PITCH_TRACTION]);
	text_phase(b, "braking", &p->phase[TS_PITCH_BRAKING]);
}

static void json_dynamics(struct ts_json *j, const struct dyn_report *d)
{
	ts_json_open(j, "dynamics", '{');
	if (d->vehicle)
		ts_json_str(j, "vehicle", d->vehicle);
	ts_json_open(j, "modes", '[');
	for (size_t k = 0; k < d->nmodes; k++) {
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "name", d->modes[k].name);
		ts_json_num(j, "frequency_hz", d->modes[k].f_hz);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
	ts_json_open(j, "stretches", '[');
	for (size_t k = 0; k < d->nstretch; k++) {
		const struct ts_stretch *x = &d->stretch[k];
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "excitation", x->excitation);
		ts_json_str(j, "target", x->target);
		ts_json_num(j, "from_m", x->from_m);
		ts_json_num(j, "to_m", x->to_m);
		ts_json_num(j, "duration_s", x->duration_s);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
	if (d->susp)
		json_pitch(j, d);
	ts_json_close(j, '}');
}

/* --load-transfer at the start: the adhesion coefficient *@mu of traction
 * unit @v at rest and the factor *@f its most unloaded wheelset puts on it;
 * 0 for a vehicle the option leaves alone (no traction or no suspension). */
static int start_transfer(const struct ts_vehicle *v, const struct ts_phys_opts *o, double *mu,
			  double *f)
{
	if (!v->has_traction || !v->suspension.present)
		return 0;
	const struct ts_adhesion *ad =
		o->adhesion.model == TS_ADH_VEHICLE ? &v->adhesion : &o->adhesion;
	*mu = ts_phys_adhesion_mu(ad, 0);
	*f = ts_pitch_adhesion_factor(&v->suspension, v->adhesive_mass_kg / v->mass_kg, *mu);
	return 1;
}

/* --load-transfer: the adhesion limit at the start of each unit it reduces */
static void json_load_transfer(struct ts_json *j, const struct ts_train *t,
			       const struct ts_phys_opts *o)
{
	ts_json_open(j, "load_transfer", '[');
	for (size_t g = 0; g < t->ngroups; g++) {
		const struct ts_vehicle *v = t->groups[g].v;
		double mu, f;
		if (!start_transfer(v, o, &mu, &f))
			continue;
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "vehicle", v->id);
		ts_json_num(j, "drawbar_height_m", v->suspension.drawbar_height_m);
		ts_json_num(j, "wheelbase_m", v->suspension.L1_m + v->suspension.L2_m);
		ts_json_num(j, "adhesion_at_start", mu);
		ts_json_num(j, "adhesion_factor_at_start", f);
		ts_json_num(j, "adhesion_limit_at_start_kn",
			    isinf(mu) ? INFINITY : f * mu * o->gravity_mps2 * v->adhesive_mass_kg / 1000);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
}

static void json_summary(struct ts_buf *b, const struct ts_route *rt, const struct ts_train *t,
			 const struct ts_sim_result *r, const struct dyn_report *d,
			 const struct ts_phys_opts *o, double so_min_speed_mps)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "route", rt->name);
	ts_json_str(&j, "train", t->spec);
	ts_report_vehicle_files(&j, t);
	ts_json_num(&j, "mass_t", t->mass_kg / 1000);
	ts_json_num(&j, "length_m", t->length_m);
	ts_json_num(&j, "run_time_s", r->run_time_s);
	ts_json_num(&j, "running_time_s", r->running_time_s);
	ts_json_num(&j, "distance_m", r->distance_m);
	ts_json_num(&j, "average_speed_kmh",
		    r->running_time_s > 0 ? r->distance_m / r->running_time_s * 3.6 : 0);
	ts_json_num(&j, "max_speed_kmh", r->max_speed_mps * 3.6);
	ts_json_num(&j, "energy_wheel_kwh", kwh(r->energy_wheel_J));
	ts_json_num(&j, "energy_braking_kwh", kwh(r->energy_braking_J));
	ts_json_num(&j, "energy_electric_braking_kwh", kwh(r->energy_electric_brake_J));
	ts_json_num(&j, "energy_friction_braking_kwh",
		    kwh(r->energy_braking_J - r->energy_electric_brake_J));
	ts_json_num(&j, "energy_regen_kwh", kwh(r->energy_regen_J));
	ts_json_num(&j, "energy_aux_kwh", kwh(r->energy_aux_J));
	ts_json_num(&j, "energy_input_kwh", kwh(r->energy_input_J));
	ts_json_str(&j, "energy_input_is", r->diesel ? "fuel" : "pantograph");
	ts_json_num(&j, "energy_input_kwh_per_train_km",
		    r->distance_m > 0 ? kwh(r->energy_input_J) / (r->distance_m / 1000) : 0);
	ts_json_num(&j, "energy_resistance_kwh", kwh(r->energy_resistance_J));
	ts_json_num(&j, "energy_potential_kwh", kwh(r->energy_potential_J));
	ts_json_num(&j, "max_stop_error_m", r->max_stop_error_m);
	if (so_min_speed_mps > 0) {
		ts_json_num(&j, "min_speed_kmh", so_min_speed_mps * 3.6);
		ts_json_num(&j, "min_speed_in_force_km", r->min_speed_in_force_m / 1000);
	}
	ts_report_warnings(&j, r->nwarnings, r->warnings);
	ts_json_int(&j, "integrator_steps", r->steps);
	ts_json_int(&j, "rhs_evaluations", r->rhs_evals);
	ts_json_open(&j, "stops", '[');
	for (size_t i = 0; i < r->nstops; i++) {
		const struct ts_stop_result *s = &r->stops[i];
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "name", s->name);
		ts_json_num(&j, "position_m", s->position_m);
		ts_json_num(&j, "arrival_s", s->arrival_s);
		ts_json_num(&j, "departure_s", s->departure_s);
		ts_json_num(&j, "stop_error_m", s->stop_error_m);
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	ts_json_open(&j, "sections", '[');
	for (size_t i = 0; i < r->nsections; i++) {
		const struct ts_section_result *s = &r->sections[i];
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "from", rt->stops[s->from].name);
		ts_json_str(&j, "to", rt->stops[s->to].name);
		ts_json_num(&j, "distance_m", s->distance_m);
		ts_json_num(&j, "running_time_s", s->running_time_s);
		ts_json_num(&j, "energy_wheel_kwh", kwh(s->energy_wheel_J));
		ts_json_num(&j, "energy_braking_kwh", kwh(s->energy_braking_J));
		ts_json_num(&j, "energy_regen_kwh", kwh(s->energy_regen_J));
		ts_json_num(&j, "energy_aux_kwh", kwh(s->energy_aux_J));
		ts_json_num(&j, "energy_input_kwh", kwh(s->energy_input_J));
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	if (o->load_transfer)
		json_load_transfer(&j, t, o);
	if (d->on)
		json_dynamics(&j, d);
	ts_json_close(&j, '}');
}

static void text_summary(struct ts_buf *b, const struct ts_route *rt, const struct ts_train *t,
			 const struct ts_sim_result *r)
{
	char a[32], d[32];
	hms(a, sizeof a, r->run_time_s);
	ts_buf_printf(b, "route          %s\n", rt->name);
	ts_buf_printf(b, "train          %s (%.1f t, %.1f m)\n", t->spec, t->mass_kg / 1000,
		      t->length_m);
	ts_buf_printf(b, "run time       %s (%.1f s), moving %.1f s\n", a, r->run_time_s,
		      r->running_time_s);
	ts_buf_printf(b, "distance       %.3f km\n", r->distance_m / 1000);
	ts_buf_printf(b, "speed          average %.1f km/h (moving), maximum %.1f km/h\n",
		      r->running_time_s > 0 ? r->distance_m / r->running_time_s * 3.6 : 0,
		      r->max_speed_mps * 3.6);
	ts_buf_printf(b, "energy         at the wheel %.1f kWh, braking %.1f kWh "
			 "(electric %.1f, friction %.1f)\n",
		      kwh(r->energy_wheel_J), kwh(r->energy_braking_J),
		      kwh(r->energy_electric_brake_J),
		      kwh(r->energy_braking_J - r->energy_electric_brake_J));
	ts_buf_printf(b, "               regenerated %.1f kWh, auxiliaries %.1f kWh\n",
		      kwh(r->energy_regen_J), kwh(r->energy_aux_J));
	ts_buf_printf(b, "               %s %.1f kWh, %.2f kWh per train-km\n",
		      r->diesel ? "fuel" : "at the pantograph", kwh(r->energy_input_J),
		      r->distance_m >= TS_RES_LENGTH_M ? kwh(r->energy_input_J) / (r->distance_m / 1000)
							 : 0);
	ts_report_text_warnings(b, 15, r->nwarnings, r->warnings);
	ts_buf_printf(b, "\n%-20s %10s %10s %10s %12s %12s\n", "stop", "km", "arrival",
		      "departure", "section s", "section kWh");
	for (size_t i = 0; i < r->nstops; i++) {
		const struct ts_stop_result *s = &r->stops[i];
		hms(a, sizeof a, s->arrival_s);
		hms(d, sizeof d, s->departure_s);
		if (i == 0)
			ts_buf_printf(b, "%-20s %10.3f %10s %10s\n", s->name, s->position_m / 1000,
				      "", d);
		else
			ts_buf_printf(b, "%-20s %10.3f %10s %10s %12.1f %12.1f\n", s->name,
				      s->position_m / 1000, a, i + 1 < r->nstops ? d : "",
				      r->sections[i - 1].running_time_s,
				      kwh(r->sections[i - 1].energy_input_J));
	}
}

static void text_load_transfer(struct ts_buf *b, const struct ts_train *t,
			       const struct ts_phys_opts *o)
{
	ts_buf_printf(b, "\nload transfer (adhesion of the most unloaded wheelset):\n");
	for (size_t g = 0; g < t->ngroups; g++) {
		const struct ts_vehicle *v = t->groups[g].v;
		double mu, f;
		if (!start_transfer(v, o, &mu, &f))
			continue;
		ts_buf_printf(b, "  %-20s drawbar %.2f m, wheelbase %.2f m: at the start mu %.4f, "
				 "limit x %.4f = %.2f kN\n",
			      v->id, v->suspension.drawbar_height_m,
			      v->suspension.L1_m + v->suspension.L2_m, mu, f,
			      f * mu * o->gravity_mps2 * v->adhesive_mass_kg / 1000);
	}
}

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
	json_summary(&sum, rt, t, &res, &dyn, &so.phys, so.min_speed_mps);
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
		text_summary(&text, rt, t, &res);
		if (dyn.on) {
			ts_buf_printf(&text, "\nresonance stretches%s%s:\n", dyn.vehicle ? " (modes of " : "",
				      dyn.vehicle ? dyn.vehicle : "");
			if (dyn.vehicle)
				ts_buf_printf(&text, "  %s %.2f Hz, %s %.2f Hz)\n", dyn.modes[0].name,
					      dyn.modes[0].f_hz, dyn.modes[1].name, dyn.modes[1].f_hz);
			for (size_t k = 0; k < dyn.nstretch; k++)
				ts_buf_printf(&text, "  %-28s %-26s %9.3f to %9.3f km, %7.1f s\n",
					      dyn.stretch[k].excitation, dyn.stretch[k].target,
					      dyn.stretch[k].from_m / 1000, dyn.stretch[k].to_m / 1000,
					      dyn.stretch[k].duration_s);
			if (!dyn.nstretch)
				ts_buf_printf(&text, "  none\n");
			if (dyn.susp)
				text_pitch(&text, &dyn);
			else
				ts_buf_printf(&text, "\npitch and load transfer: no vehicle of the train has "
						     "a suspension block\n");
		}
		if (load_transfer)
			text_load_transfer(&text, t, &so.phys);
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
