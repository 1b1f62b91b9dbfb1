/* report_json.c - the JSON objects trainsim prints and writes (--json,
 * summary.json of an --out set): one writer per command's result, built
 * on the JSON writer of output.c, so the number format is defined once. */
#include <math.h>
#include <stdio.h>

#include "trainsim/report.h"
#include "internal.h"

void ts_report_vehicle_files(struct ts_json *j, const struct ts_train *t)
{
	ts_json_open(j, "vehicle_files", '{');
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *v = t->groups[i].v;
		int seen = 0;
		for (size_t k = 0; k < i && !seen; k++)
			seen = t->groups[k].v == v;
		if (!seen)
			ts_json_str(j, v->id, v->file);
	}
	ts_json_close(j, '}');
}

void ts_report_warnings(struct ts_json *j, int n, const char (*w)[TS_SIM_WARNING_LEN])
{
	ts_json_open(j, "warnings", '[');
	for (int i = 0; i < n; i++)
		ts_json_str(j, NULL, w[i]);
	ts_json_close(j, ']');
}

/* "advice": [...] of section @i of @rt driven as @d (NULL: minimum time),
 * the stretches of ts_advice_of_drive less those too short to read back,
 * and "advice_why": why there is none (null with advice) */
static void json_advice(struct ts_json *j, const struct ts_route *rt, size_t i,
			const struct ts_drive *d)
{
	struct ts_advice one;
	const struct ts_advice *a;
	size_t n = ts_advice_of_drive(d, rt->stops[i].at_m, rt->stops[i + 1].at_m, &one, &a);
	ts_json_open(j, "advice", '[');
	for (size_t k = 0; k < n; k++) {
		if (ts_advice_too_short(&a[k]))
			continue;
		ts_json_open(j, NULL, '{');
		ts_json_num(j, "from_m", a[k].from_m);
		ts_json_num(j, "to_m", a[k].to_m);
		ts_json_str(j, "action", ts_action_name(a[k].action));
		ts_json_num(j, "speed_kmh", a[k].speed_mps * 3.6);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
	if (n) {
		ts_json_num(j, "advice_why", NAN);
	} else {
		char what[256], why[320];
		ts_advice_drive_phrase(what, sizeof what, d);
		snprintf(why, sizeof why, "the drive is no driver advice: %s", what);
		ts_json_str(j, "advice_why", why);
	}
}

/* @key: the sentence @why, or null without one */
static void json_why(struct ts_json *j, const char *key, const char *why)
{
	if (why)
		ts_json_str(j, key, why);
	else
		ts_json_num(j, key, NAN);
}

/* ---- a run ---- */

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

static void json_pitch(struct ts_json *j, const struct ts_run_dynamics *d)
{
	const struct ts_pitch_result *p = d->pitch;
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

static void json_dynamics(struct ts_json *j, const struct ts_run_dynamics *d)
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
	for (size_t k = 0; k < d->nstretches; k++) {
		const struct ts_stretch *x = &d->stretches[k];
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

int ts_report_start_transfer(const struct ts_vehicle *v, const struct ts_phys_opts *o, double *mu,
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
		if (!ts_report_start_transfer(v, o, &mu, &f))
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

/* the stops and the sections of a run, two lists; each section with its
 * advice when the run was driven by @adv */
static void json_stops_sections(struct ts_json *j, const struct ts_route *rt,
				const struct ts_sim_result *r, const struct ts_advice_plan *adv)
{
	ts_json_open(j, "stops", '[');
	for (size_t i = 0; i < r->nstops; i++) {
		const struct ts_stop_result *s = &r->stops[i];
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "name", s->name);
		ts_json_num(j, "position_m", s->position_m);
		ts_json_num(j, "chainage_m", ts_route_chainage(rt, s->position_m));
		ts_json_num(j, "distance_m", ts_route_distance_run(rt, s->position_m));
		ts_json_num(j, "arrival_s", s->arrival_s);
		ts_json_num(j, "departure_s", s->departure_s);
		ts_json_num(j, "stop_error_m", s->stop_error_m);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
	ts_json_open(j, "passes", '[');
	for (size_t k = 0; k < r->npasses; k++) {
		const struct ts_pass_result *p = &r->passes[k];
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "name", p->name);
		ts_json_num(j, "position_m", p->position_m);
		ts_json_num(j, "chainage_m", ts_route_chainage(rt, p->position_m));
		ts_json_num(j, "distance_m", ts_route_distance_run(rt, p->position_m));
		ts_json_num(j, "time_s", p->time_s);
		ts_json_num(j, "speed_kmh", ts_kmh(p->speed_mps));
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
	ts_json_open(j, "sections", '[');
	for (size_t i = 0; i < r->nsections; i++) {
		const struct ts_section_result *s = &r->sections[i];
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "from", rt->stops[s->from].name);
		ts_json_str(j, "to", rt->stops[s->to].name);
		ts_json_num(j, "distance_m", s->distance_m);
		ts_json_num(j, "running_time_s", s->running_time_s);
		ts_json_num(j, "energy_wheel_kwh", ts_kwh(s->energy_wheel_J));
		ts_json_num(j, "energy_braking_kwh", ts_kwh(s->energy_braking_J));
		ts_json_num(j, "energy_regen_kwh", ts_kwh(s->energy_regen_J));
		ts_json_num(j, "energy_aux_kwh", ts_kwh(s->energy_aux_J));
		ts_json_num(j, "energy_input_kwh", ts_kwh(s->energy_input_J));
		if (adv && s->from < adv->nsections && s->to == s->from + 1)
			json_advice(j, rt, s->from, &adv->drives[s->from]);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
}

/* Which way the run went, and the length that turns a reversed run's
 * positions (the reversed chainage) back into the route's: chainage_m =
 * route_length_m - x. */
void ts_report_direction(struct ts_json *j, const struct ts_route *rt)
{
	ts_json_str(j, "direction", rt->reversed ? "reverse" : "forward");
	ts_json_num(j, "route_length_m", rt->length_m);
}

/* the blocking times: one object per block section the run uses */
static void json_blocking(struct ts_json *j, const struct ts_route *rt, const struct ts_blocking *blk)
{
	ts_json_open(j, "blocking", '[');
	for (size_t k = 0; k < blk->nblocks; k++) {
		const struct ts_block *x = &blk->blocks[k];
		char name[160];
		ts_block_name(name, sizeof name, rt, x);
		ts_json_open(j, NULL, '{');
		ts_json_str(j, "block", name);
		ts_json_str(j, "entry", rt->signals[x->entry].name);
		ts_json_str(j, "exit", rt->signals[x->exit].name);
		ts_json_num(j, "from_m", x->from_m);
		ts_json_num(j, "to_m", x->to_m);
		ts_json_num(j, "from_chainage_m", ts_route_chainage(rt, x->from_m));
		ts_json_num(j, "to_chainage_m", ts_route_chainage(rt, x->to_m));
		ts_json_num(j, "sight_m", x->sight_m);
		ts_json_num(j, "clear_m", x->clear_m);
		ts_json_num(j, "start_s", x->start_s);
		ts_json_num(j, "end_s", x->end_s);
		ts_json_num(j, "blocking_s", x->blocking_s);
		ts_json_num(j, "setup_s", x->setup_s);
		ts_json_num(j, "reaction_s", x->reaction_s);
		ts_json_num(j, "approach_s", x->approach_s);
		ts_json_num(j, "running_s", x->running_s);
		ts_json_num(j, "clearing_s", x->cleared ? x->clearing_s : NAN);
		ts_json_num(j, "release_s", x->release_s);
		ts_json_bool(j, "cleared", x->cleared);
		ts_json_close(j, '}');
	}
	ts_json_close(j, ']');
}

void ts_report_run_json(struct ts_buf *b, const struct ts_route *rt, const struct ts_train *t,
			const struct ts_sim_opts *o, const struct ts_sim_result *r,
			const struct ts_run_dynamics *d, const struct ts_advice_plan *adv,
			const struct ts_blocking *blk)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "route", rt->name);
	ts_report_direction(&j, rt);
	ts_json_str(&j, "train", t->spec);
	ts_report_vehicle_files(&j, t);
	if (adv)
		ts_json_str(&j, "advice_file", adv->file);
	ts_json_num(&j, "mass_t", t->mass_kg / 1000);
	ts_json_num(&j, "length_m", t->length_m);
	ts_json_num(&j, "run_time_s", r->run_time_s);
	ts_json_num(&j, "running_time_s", r->running_time_s);
	ts_json_num(&j, "distance_m", r->distance_m);
	ts_json_num(&j, "average_speed_kmh",
		    r->running_time_s > 0 ? ts_kmh(r->distance_m / r->running_time_s) : 0);
	ts_json_num(&j, "max_speed_kmh", ts_kmh(r->max_speed_mps));
	ts_json_num(&j, "energy_wheel_kwh", ts_kwh(r->energy_wheel_J));
	ts_json_num(&j, "energy_braking_kwh", ts_kwh(r->energy_braking_J));
	ts_json_num(&j, "energy_electric_braking_kwh", ts_kwh(r->energy_electric_brake_J));
	ts_json_num(&j, "energy_friction_braking_kwh",
		    ts_kwh(r->energy_braking_J - r->energy_electric_brake_J));
	ts_json_num(&j, "energy_regen_kwh", ts_kwh(r->energy_regen_J));
	ts_json_num(&j, "energy_aux_kwh", ts_kwh(r->energy_aux_J));
	ts_json_num(&j, "energy_input_kwh", ts_kwh(r->energy_input_J));
	ts_json_str(&j, "energy_input_is", r->diesel ? "fuel" : "pantograph");
	ts_json_num(&j, "energy_input_kwh_per_train_km",
		    r->distance_m > 0 ? ts_kwh(r->energy_input_J) / (r->distance_m / 1000) : 0);
	ts_json_num(&j, "energy_resistance_kwh", ts_kwh(r->energy_resistance_J));
	ts_json_num(&j, "energy_potential_kwh", ts_kwh(r->energy_potential_J));
	ts_json_num(&j, "max_stop_error_m", r->max_stop_error_m);
	if (o->min_speed_mps > 0) {
		ts_json_num(&j, "min_speed_kmh", ts_kmh(o->min_speed_mps));
		ts_json_num(&j, "min_speed_in_force_km", r->min_speed_in_force_m / 1000);
	}
	ts_report_warnings(&j, r->nwarnings, r->warnings);
	ts_json_int(&j, "integrator_steps", r->steps);
	ts_json_int(&j, "rhs_evaluations", r->rhs_evals);
	json_stops_sections(&j, rt, r, adv);
	if (o->phys.load_transfer)
		json_load_transfer(&j, t, &o->phys);
	if (d)
		json_dynamics(&j, d);
	if (blk)
		json_blocking(&j, rt, blk);
	ts_json_close(&j, '}');
}

/* ---- a timetable ---- */

int ts_report_diesel(const struct ts_train *t)
{
	/* as the simulator decides it for a run (sim.c): a diesel traction unit
	 * makes the input energy fuel */
	for (size_t i = 0; i < t->ngroups; i++)
		if (t->groups[i].v->has_traction && t->groups[i].v->diesel)
			return 1;
	return 0;
}

static void json_tt_section(struct ts_json *j, const struct ts_timetable *tt,
			    const struct ts_route *rt, const struct ts_tt_check *c, size_t i)
{
	const struct ts_tt_section *s = &c->sections[i];
	double slack = s->scheduled_s - s->eco.minimum_s;
	ts_json_open(j, NULL, '{');
	ts_json_str(j, "from", rt->stops[i].name);
	ts_json_str(j, "to", rt->stops[i + 1].name);
	ts_json_num(j, "scheduled_s", s->scheduled_s);
	ts_json_num(j, "minimum_s", s->eco.minimum_s);
	ts_json_num(j, "slack_s", slack);
	ts_json_num(j, "slack_percent", 100 * slack / s->eco.minimum_s);
	ts_json_bool(j, "feasible", slack >= 0);
	ts_json_num(j, "missing_s", slack < 0 ? -slack : 0);
	ts_json_num(j, "late_s", s->late_s);
	if (tt->has_supplement) {
		ts_json_num(j, "supplement_required_s", s->required_s);
		ts_json_bool(j, "supplement_met", slack >= s->required_s);
	}
	ts_json_num(j, "energy_minimum_kwh", ts_kwh(s->eco.energy_minimum_J));
	if (c->eco) {
		ts_json_num(j, "eco_s", s->eco.eco_s);
		ts_json_num(j, "energy_eco_kwh", ts_kwh(s->eco.energy_eco_J));
		ts_json_str(j, "eco_method", s->eco.eco_method);
		ts_json_num(j, "eco_cruise_kmh", ts_kmh(s->eco.eco.cruise_mps));
		ts_json_num(j, "eco_coast_from_m", s->eco.eco.coast_from_m);
		ts_json_num(j, "allowed_s", s->allowed_s);
		ts_json_num(j, "arrival_error_s", s->eco.eco_s - s->allowed_s);
		ts_json_num(j, "optimal_s", s->eco.optimal_s);
		ts_json_num(j, "energy_optimal_kwh", ts_kwh(s->eco.energy_optimal_J));
		json_why(j, "optimal_why", isnan(s->eco.optimal_s) ? s->eco.optimal_why : NULL);
		ts_json_num(j, "linear_s", s->eco.linear_s);
		ts_json_num(j, "energy_linear_kwh", ts_kwh(s->eco.energy_linear_J));
		json_why(j, "linear_why", isnan(s->eco.linear_s) ? s->eco.linear_why : NULL);
		ts_json_num(j, "mareco_s", s->eco.mareco_s);
		ts_json_num(j, "energy_mareco_kwh", ts_kwh(s->eco.energy_mareco_J));
		json_why(j, "mareco_why", isnan(s->eco.mareco_s) ? s->eco.mareco_why : NULL);
		ts_json_num(j, "saving_percent",
			    100 * (1 - s->eco.energy_eco_J / s->eco.energy_minimum_J));
		ts_json_int(j, "simulations", s->eco.evaluations);
		json_advice(j, rt, i, &s->eco.eco);
	}
	ts_json_close(j, '}');
}

/* A clock time as @key_s (seconds since midnight) and beside it @key as
 * hh:mm:ss (ts_clock: hours past 23 after midnight); both null without a
 * time */
static void json_clock(struct ts_json *j, const char *key, double s)
{
	char k[64], clock[32];
	snprintf(k, sizeof k, "%s_s", key);
	ts_json_num(j, k, s);
	ts_clock(clock, sizeof clock, s);
	json_why(j, key, isfinite(s) ? clock : NULL);
}

void ts_report_timetable_json(struct ts_buf *b, const struct ts_timetable *tt,
			      const struct ts_route *rt, const struct ts_train *t,
			      const struct ts_tt_check *c)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "timetable", tt->name);
	ts_json_str(&j, "route", rt->name);
	ts_report_direction(&j, rt);
	ts_json_bool(&j, "direction_from_stops", tt->reverse_from_order);
	ts_json_str(&j, "train", t->spec);
	ts_report_vehicle_files(&j, t);
	ts_json_str(&j, "energy_input_is", ts_report_diesel(t) ? "fuel" : "pantograph");
	ts_json_open(&j, "sections", '[');
	for (size_t i = 0; i < c->nsections; i++)
		json_tt_section(&j, tt, rt, c, i);
	ts_json_close(&j, ']');
	ts_json_open(&j, "totals", '{');
	ts_json_num(&j, "scheduled_s", c->totals.scheduled_s);
	ts_json_num(&j, "minimum_s", c->totals.minimum_s);
	ts_json_num(&j, "slack_s", c->totals.scheduled_s - c->totals.minimum_s);
	ts_json_bool(&j, "feasible", c->totals.feasible);
	ts_json_num(&j, "energy_minimum_kwh", ts_kwh(c->totals.energy_minimum_J));
	if (c->eco) {
		ts_json_num(&j, "eco_s", c->totals.eco_s);
		ts_json_num(&j, "energy_eco_kwh", ts_kwh(c->totals.energy_eco_J));
		ts_json_num(&j, "energy_linear_kwh", ts_kwh(c->totals.energy_linear_J));
		ts_json_num(&j, "energy_mareco_kwh", ts_kwh(c->totals.energy_mareco_J));
		ts_json_num(&j, "saving_percent",
			    100 * (1 - c->totals.energy_eco_J / c->totals.energy_minimum_J));
	}
	ts_json_close(&j, '}');
	ts_json_open(&j, "stops", '[');
	for (size_t k = 0; k < tt->nstops; k++) {
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "name", tt->stops[k].name);
		/* where the stop is, as in the run JSON (bound: every route stop) */
		double x = rt->stops[tt->stops[k].route_stop].at_m;
		ts_json_num(&j, "position_m", x);
		ts_json_num(&j, "chainage_m", ts_route_chainage(rt, x));
		ts_json_num(&j, "distance_m", ts_route_distance_run(rt, x));
		json_clock(&j, "scheduled_arrival", tt->stops[k].arrive_s);
		json_clock(&j, "scheduled_departure", tt->stops[k].depart_s);
		json_clock(&j, "minimum_arrival", c->minimum_arrival_s[k]);
		json_clock(&j, "minimum_departure", c->minimum_departure_s[k]);
		json_clock(&j, "driven_arrival", c->driven_arrival_s[k]);
		json_clock(&j, "driven_departure", c->driven_departure_s[k]);
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	ts_json_open(&j, "passes", '[');
	for (size_t k = 0; k < c->npasses; k++) {
		const struct ts_tt_pass_check *p = &c->passes[k];
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "name", p->name);
		ts_json_str(&j, "section_from", rt->stops[p->section].name);
		ts_json_num(&j, "position_m", p->position_m);
		json_clock(&j, "scheduled_pass", p->scheduled_s);
		json_clock(&j, "earliest_pass", p->earliest_s);
		json_clock(&j, "minimum_pass", p->minimum_s);
		json_clock(&j, "driven_pass", p->driven_s);
		ts_json_num(&j, "minimum_speed_kmh", ts_kmh(p->minimum_speed_mps));
		ts_json_num(&j, "driven_speed_kmh", ts_kmh(p->driven_speed_mps));
		ts_json_num(&j, "late_s", p->late_s);
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	if (c->blocking.blocks)
		json_blocking(&j, rt, &c->blocking);
	ts_json_close(&j, '}');
}

/* ---- one answer of maxload and maxgrade ---- */

void ts_report_maxload_json(struct ts_buf *b, const struct ts_maxload_query *q,
			    const struct ts_maxload_result *r)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "locomotives", q->locos);
	ts_json_str(&j, "wagon", q->wagon);
	if (!q->steady && q->route)
		ts_report_direction(&j, q->route);
	ts_json_num(&j, "max_trailing_mass_t", r->mass_kg / 1000);
	ts_json_int(&j, "max_wagons", r->wagons);
	ts_json_num(&j, "wagon_gross_mass_t", r->wagon_gross_kg / 1000);
	ts_json_str(&j, "limited_by", ts_bind_name(r->limited_by));
	ts_json_str(&j, "where", r->where);
	ts_json_int(&j, "evaluations", r->evaluations);
	if (q->steady) {
		ts_json_num(&j, "effort_available_kn", r->effort_N / 1000);
		ts_json_num(&j, "resistance_kn", r->resistance_N / 1000);
	}
	if (!q->steady || q->start) {
		ts_json_num(&j, "min_start_acceleration_mps2", r->start_accel_mps2);
		ts_json_num(&j, "start_effort_kn", r->start_effort_N / 1000);
		ts_json_num(&j, "start_resistance_kn", r->start_resistance_N / 1000);
		ts_json_num(&j, "start_acceleration_kn", r->start_accel_N / 1000);
	}
	if (!q->steady) {
		ts_json_num(&j, "running_time_s", r->running_time_s);
		if (q->min_speed_mps > 0) {
			ts_json_num(&j, "min_speed_kmh", ts_kmh(q->min_speed_mps));
			ts_json_num(&j, "min_speed_in_force_km", r->min_speed_in_force_m / 1000);
		}
		ts_report_warnings(&j, r->nwarnings, (const char(*)[TS_SIM_WARNING_LEN])r->warnings);
	}
	ts_json_str(&j, "train", q->check);
	ts_report_vehicle_files(&j, q->checked);
	ts_json_close(&j, '}');
}

void ts_report_maxgrade_json(struct ts_buf *b, const struct ts_maxgrade_query *q,
			     const struct ts_maxgrade_result *r)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "train", q->spec);
	ts_report_vehicle_files(&j, q->train);
	ts_json_num(&j, "max_gradient_permille", r->gradient_permille);
	ts_json_str(&j, "limited_by", ts_bind_name(r->limited_by));
	ts_json_str(&j, "where", r->where);
	ts_json_int(&j, "evaluations", r->evaluations);
	if (q->bank)
		ts_json_num(&j, "lowest_speed_kmh", ts_kmh(r->lowest_speed_mps));
	else {
		ts_json_num(&j, "effort_available_kn", r->effort_N / 1000);
		ts_json_num(&j, "resistance_kn", r->resistance_N / 1000);
	}
	if (q->start) {
		/* the same keys as maxload's start figures */
		ts_json_num(&j, "min_start_acceleration_mps2", r->start_accel_mps2);
		ts_json_num(&j, "start_effort_kn", r->effort_N / 1000);
		ts_json_num(&j, "start_resistance_kn", r->resistance_N / 1000);
		ts_json_num(&j, "start_acceleration_kn", r->start_accel_N / 1000);
	}
	ts_json_close(&j, '}');
}

/* ---- the load and gradient tables ---- */

void ts_report_maxload_table_json(struct ts_buf *b, const struct ts_maxload_table *t,
				  const struct ts_train *files)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "locomotives", t->locos);
	ts_json_str(&j, "wagon", t->wagon);
	ts_json_num(&j, "wagon_gross_mass_t", t->wagon_gross_kg / 1000);
	ts_json_num(&j, "radius_m", isinf(t->radius_m) ? 0 : t->radius_m);
	ts_json_bool(&j, "start", t->start);
	ts_json_int(&j, "evaluations", t->evaluations);
	ts_json_open(&j, "table", '[');
	for (size_t k = 0; k < t->ngradients * t->nspeeds; k++) {
		const struct ts_maxload_cell *c = &t->cells[k];
		ts_json_open(&j, NULL, '{');
		ts_json_num(&j, "gradient_permille", c->gradient_permille);
		ts_json_num(&j, "speed_kmh", ts_kmh(c->speed_mps));
		ts_json_num(&j, "max_trailing_mass_t", c->hauls ? c->res.mass_kg / 1000 : NAN);
		if (c->hauls)
			ts_json_int(&j, "max_wagons", c->res.wagons);
		else
			ts_json_num(&j, "max_wagons", NAN);
		ts_json_str(&j, "limited_by",
			    c->hauls ? ts_bind_name(c->res.limited_by) : TS_REPORT_NO_LOAD);
		ts_json_str(&j, "where", c->res.where);
		ts_json_num(&j, "effort_available_kn", c->res.effort_N / 1000);
		ts_json_num(&j, "resistance_kn", c->res.resistance_N / 1000);
		if (t->start) {
			ts_json_num(&j, "min_start_acceleration_mps2", c->res.start_accel_mps2);
			ts_json_num(&j, "start_effort_kn", c->res.start_effort_N / 1000);
			ts_json_num(&j, "start_resistance_kn", c->res.start_resistance_N / 1000);
			ts_json_num(&j, "start_acceleration_kn", c->res.start_accel_N / 1000);
		}
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	if (files)
		ts_report_vehicle_files(&j, files);
	ts_json_close(&j, '}');
}

void ts_report_maxgrade_table_json(struct ts_buf *b, const struct ts_maxgrade_table *t,
				   const struct ts_train *files)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "train", t->train);
	ts_json_num(&j, "mass_t", t->mass_kg / 1000);
	ts_json_num(&j, "radius_m", isinf(t->radius_m) ? 0 : t->radius_m);
	ts_json_int(&j, "evaluations", t->evaluations);
	ts_json_open(&j, "table", '[');
	for (size_t k = 0; k < t->nspeeds; k++) {
		const struct ts_maxgrade_cell *c = &t->cells[k];
		ts_json_open(&j, NULL, '{');
		ts_json_num(&j, "speed_kmh", ts_kmh(c->speed_mps));
		ts_json_num(&j, "max_gradient_permille", c->found ? c->res.gradient_permille : NAN);
		ts_json_str(&j, "limited_by", c->found ? ts_bind_name(c->res.limited_by) : "none");
		ts_json_str(&j, "where", c->res.where);
		ts_json_num(&j, "effort_available_kn", c->found ? c->res.effort_N / 1000 : NAN);
		ts_json_num(&j, "resistance_kn", c->found ? c->res.resistance_N / 1000 : NAN);
		ts_json_close(&j, '}');
	}
	ts_json_close(&j, ']');
	if (files)
		ts_report_vehicle_files(&j, files);
	ts_json_close(&j, '}');
}

/* ---- the forces at one speed ---- */

void ts_report_unit_transfer(const struct ts_train *t, size_t g, const struct ts_phys_opts *o,
			     double speed, struct ts_report_unit *u)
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

void ts_report_forces_json(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			   double radius_m, const struct ts_phys_opts *o)
{
	struct ts_json j;
	ts_json_init(&j, b);
	ts_json_open(&j, NULL, '{');
	ts_json_str(&j, "train", t->spec);
	ts_report_vehicle_files(&j, t);
	ts_json_num(&j, "speed_kmh", ts_kmh(f->speed_mps));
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
			struct ts_report_unit u;
			ts_report_unit_transfer(t, g, o, f->speed_mps, &u);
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
