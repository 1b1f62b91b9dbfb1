/* report_text.c - the text summaries trainsim prints on stdout: aligned
 * columns for a reader, the same figures as the JSON objects of
 * report_json.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "trainsim/report.h"
#include "internal.h"

/* @s seconds as h:mm:ss, rounded to the second */
static void hms(char *buf, size_t n, double s)
{
	long t = lround(s);
	snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

void ts_report_text_warnings(struct ts_buf *b, int width, int n,
			     const char (*w)[TS_SIM_WARNING_LEN])
{
	for (int i = 0; i < n; i++)
		ts_buf_printf(b, "%-*s%s\n", width, "warning", w[i]);
}

/* ---- driver advice (a run driven by it, a timetable with eco) ---- */

/* The speed of advice stretch @a as the table shows it: "ceiling" for a
 * power or hold stretch at the ceiling (0), "-" for a coast that gives
 * none, else km/h */
static const char *advice_speed(char *buf, size_t n, const struct ts_advice *a)
{
	if (a->speed_mps == 0 && (a->action == TS_ACT_POWER || a->action == TS_ACT_HOLD))
		snprintf(buf, n, "ceiling");
	else if (a->speed_mps == 0 && a->action == TS_ACT_COAST)
		snprintf(buf, n, "-");
	else
		snprintf(buf, n, "%.1f", a->speed_mps * 3.6);
	return buf;
}

/* The driver advice of every section driven as @drives: its stretches,
 * the section's stops on its first, or what the drive does where it is no
 * advice */
static void text_advice(struct ts_buf *b, const struct ts_route *rt, const struct ts_drive *drives,
			size_t ns)
{
	ts_buf_printf(b, "\ndriver advice\n%-10s %-10s %9s %9s  %-6s %10s\n", "from", "to",
		      "from km", "to km", "action", "km/h");
	for (size_t i = 0; i < ns && i + 1 < rt->nstops; i++) {
		struct ts_advice one;
		const struct ts_advice *a;
		size_t n = ts_advice_of_drive(&drives[i], rt->stops[i].at_m, rt->stops[i + 1].at_m,
					      &one, &a);
		int first = 1;
		for (size_t k = 0; k < n; k++) {
			char v[32];
			if (ts_advice_too_short(&a[k]))
				continue;
			ts_buf_printf(b, "%-10.10s %-10.10s %9.3f %9.3f  %-6s %10s\n",
				      first ? rt->stops[i].name : "", first ? rt->stops[i + 1].name : "",
				      a[k].from_m / 1000, a[k].to_m / 1000, ts_action_name(a[k].action),
				      advice_speed(v, sizeof v, &a[k]));
			first = 0;
		}
		if (first) {
			char what[256];
			ts_advice_drive_phrase(what, sizeof what, &drives[i]);
			ts_buf_printf(b, "%-10.10s %-10.10s no advice: %s\n", rt->stops[i].name,
				      rt->stops[i + 1].name, what);
		}
	}
}

/* ---- a run ---- */

static const char *wheelset_name(int w)
{
	return w == 1 ? "front" : w == 2 ? "rear" : "";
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

static void text_pitch(struct ts_buf *b, const struct ts_run_dynamics *d)
{
	const struct ts_pitch_result *p = d->pitch;
	const struct ts_suspension *s = d->susp;
	ts_buf_printf(b, "\npitch and load transfer (%s, %s, drawbar %.2f m below the centre of mass, "
			 "wheelbase %.2f m;\n  static wheel loads front %.2f kN, rear %.2f kN):\n",
		      d->vehicle, p->rigid_rods ? "2-DOF, rigid traction rods" : "3-DOF",
		      s->drawbar_height_m, s->L1_m + s->L2_m, p->q_static_N[0] / 1000,
		      p->q_static_N[1] / 1000);
	text_phase(b, "traction", &p->phase[TS_PITCH_TRACTION]);
	text_phase(b, "braking", &p->phase[TS_PITCH_BRAKING]);
}

static void text_dynamics(struct ts_buf *b, const struct ts_run_dynamics *d)
{
	ts_buf_printf(b, "\nresonance stretches%s%s:\n", d->vehicle ? " (modes of " : "",
		      d->vehicle ? d->vehicle : "");
	if (d->vehicle)
		ts_buf_printf(b, "  %s %.2f Hz, %s %.2f Hz)\n", d->modes[0].name, d->modes[0].f_hz,
			      d->modes[1].name, d->modes[1].f_hz);
	for (size_t k = 0; k < d->nstretches; k++)
		ts_buf_printf(b, "  %-28s %-26s %9.3f to %9.3f km, %7.1f s\n",
			      d->stretches[k].excitation, d->stretches[k].target,
			      d->stretches[k].from_m / 1000, d->stretches[k].to_m / 1000,
			      d->stretches[k].duration_s);
	if (!d->nstretches)
		ts_buf_printf(b, "  none\n");
	if (d->susp)
		text_pitch(b, d);
	else
		ts_buf_printf(b, "\npitch and load transfer: no vehicle of the train has "
				 "a suspension block\n");
}

static void text_load_transfer(struct ts_buf *b, const struct ts_train *t,
			       const struct ts_phys_opts *o)
{
	ts_buf_printf(b, "\nload transfer (adhesion of the most unloaded wheelset):\n");
	for (size_t g = 0; g < t->ngroups; g++) {
		const struct ts_vehicle *v = t->groups[g].v;
		double mu, f;
		if (!ts_report_start_transfer(v, o, &mu, &f))
			continue;
		ts_buf_printf(b, "  %-20s drawbar %.2f m, wheelbase %.2f m: at the start mu %.4f, "
				 "limit x %.4f = %.2f kN\n",
			      v->id, v->suspension.drawbar_height_m,
			      v->suspension.L1_m + v->suspension.L2_m, mu, f,
			      f * mu * o->gravity_mps2 * v->adhesive_mass_kg / 1000);
	}
}

/* the stops with the section that ends at each: where each is, as the
 * route file's chainage and as the distance run from the first stop */
static void text_stops(struct ts_buf *b, const struct ts_route *rt, const struct ts_sim_result *r)
{
	char a[32], d[32];
	ts_buf_printf(b, "\n%-20s %11s %10s %10s %10s %12s %12s\n", "stop", "chainage km",
		      "run km", "arrival", "departure", "section s", "section kWh");
	for (size_t i = 0; i < r->nstops; i++) {
		const struct ts_stop_result *s = &r->stops[i];
		double c_km = ts_route_chainage(rt, s->position_m) / 1000;
		double run_km = ts_route_distance_run(rt, s->position_m) / 1000;
		hms(a, sizeof a, s->arrival_s);
		hms(d, sizeof d, s->departure_s);
		if (i == 0)
			ts_buf_printf(b, "%-20s %11.3f %10.3f %10s %10s\n", s->name, c_km, run_km, "",
				      d);
		else
			ts_buf_printf(b, "%-20s %11.3f %10.3f %10s %10s %12.1f %12.1f\n", s->name,
				      c_km, run_km, a, i + 1 < r->nstops ? d : "",
				      r->sections[i - 1].running_time_s,
				      ts_kwh(r->sections[i - 1].energy_input_J));
		/* the stops passed before the next one: the time in both columns */
		for (size_t k = 0; i + 1 < r->nstops && k < r->npasses; k++) {
			const struct ts_pass_result *p = &r->passes[k];
			if (!(p->position_m > s->position_m && p->position_m < r->stops[i + 1].position_m))
				continue;
			hms(a, sizeof a, p->time_s);
			ts_buf_printf(b, "%-20s %11.3f %10.3f %10s %10s  passed at %.1f km/h\n", p->name,
				      ts_route_chainage(rt, p->position_m) / 1000,
				      ts_route_distance_run(rt, p->position_m) / 1000,
				      isnan(p->time_s) ? "" : a, isnan(p->time_s) ? "" : a,
				      ts_kmh(p->speed_mps));
		}
	}
}

/* the blocking time of each block section the run uses, with its parts;
 * a block the run does not clear shows its start only */
static void text_blocking(struct ts_buf *b, const struct ts_route *rt, const struct ts_blocking *blk,
			  int clock)
{
	ts_buf_printf(b, "\nblocking times (%s; parts: setup + reaction + approach + running + "
			 "clearing + release, s)\n", clock ? "on the clock" : "s from the first departure");
	ts_buf_printf(b, "%-21s %9s %9s %9s %9s %9s  %s\n", "block", "from km", "to km", "start",
		      "end", "blocking", "parts");
	for (size_t k = 0; k < blk->nblocks; k++) {
		const struct ts_block *x = &blk->blocks[k];
		char name[64];
		snprintf(name, sizeof name, "%.10s-%.10s", rt->signals[x->entry].name,
			 rt->signals[x->exit].name);
		char t0[16], t1[16];
		if (clock) {
			ts_clock(t0, sizeof t0, x->start_s);
			ts_clock(t1, sizeof t1, x->end_s);
		} else {
			snprintf(t0, sizeof t0, "%.1f", x->start_s);
			snprintf(t1, sizeof t1, "%.1f", x->end_s);
		}
		ts_buf_printf(b, "%-21s %9.3f %9.3f %9s", name, ts_route_chainage(rt, x->from_m) / 1000,
			      ts_route_chainage(rt, x->to_m) / 1000, t0);
		if (x->cleared)
			ts_buf_printf(b, " %9s %9.1f  %.0f + %.0f + %.1f + %.1f + %.1f + %.0f\n", t1,
				      x->blocking_s, x->setup_s, x->reaction_s, x->approach_s,
				      x->running_s, x->clearing_s, x->release_s);
		else
			ts_buf_printf(b, " %9s %9s  not cleared: the run ends before the rear clears "
				      "its exit\n", "-", "-");
	}
	if (!blk->nblocks)
		ts_buf_printf(b, "(no block section: the route has %zu signal%s in this direction)\n",
			      rt->nsignals, rt->nsignals == 1 ? "" : "s");
}

void ts_report_run_text(struct ts_buf *b, const struct ts_route *rt, const struct ts_train *t,
			const struct ts_sim_opts *o, const struct ts_sim_result *r,
			const struct ts_run_dynamics *dyn, const struct ts_advice_plan *adv,
			const struct ts_blocking *blk)
{
	char a[32];
	hms(a, sizeof a, r->run_time_s);
	ts_buf_printf(b, "route          %s\n", rt->name);
	/* a run the route's own way from chainage 0 says nothing: its run km
	 * are its chainage km, and every position is both */
	if (rt->reversed)
		ts_buf_printf(b, "direction      reverse (chainage km: the route file's; other "
				 "positions: %.3f km - chainage)\n", rt->length_m / 1000);
	else if (rt->nstops && rt->stops[0].at_m != 0)
		ts_buf_printf(b, "direction      forward (run km: from the first stop, at chainage "
				 "%.3f km)\n", rt->stops[0].at_m / 1000);
	ts_buf_printf(b, "train          %s (%.1f t, %.1f m)\n", t->spec, t->mass_kg / 1000,
		      t->length_m);
	ts_buf_printf(b, "run time       %s (%.1f s), moving %.1f s\n", a, r->run_time_s,
		      r->running_time_s);
	ts_buf_printf(b, "distance       %.3f km\n", r->distance_m / 1000);
	ts_buf_printf(b, "speed          average %.1f km/h (moving), maximum %.1f km/h\n",
		      r->running_time_s > 0 ? ts_kmh(r->distance_m / r->running_time_s) : 0,
		      ts_kmh(r->max_speed_mps));
	ts_buf_printf(b, "energy         at the wheel %.1f kWh, braking %.1f kWh "
			 "(electric %.1f, friction %.1f)\n",
		      ts_kwh(r->energy_wheel_J), ts_kwh(r->energy_braking_J),
		      ts_kwh(r->energy_electric_brake_J),
		      ts_kwh(r->energy_braking_J - r->energy_electric_brake_J));
	ts_buf_printf(b, "               regenerated %.1f kWh, auxiliaries %.1f kWh\n",
		      ts_kwh(r->energy_regen_J), ts_kwh(r->energy_aux_J));
	ts_buf_printf(b, "               %s %.1f kWh, %.2f kWh per train-km\n",
		      r->diesel ? "fuel" : "at the pantograph", ts_kwh(r->energy_input_J),
		      r->distance_m >= TS_RES_LENGTH_M ? ts_kwh(r->energy_input_J) / (r->distance_m / 1000)
							 : 0);
	if (adv)
		ts_buf_printf(b, "advice         %s: %zu stretch%s in %zu of %zu sections%s\n",
			      adv->file, adv->nstretches, adv->nstretches == 1 ? "" : "es",
			      adv->nadvised, adv->nsections,
			      adv->nadvised < adv->nsections ? " (the others at full effort)" : "");
	ts_report_text_warnings(b, 15, r->nwarnings, r->warnings);
	text_stops(b, rt, r);
	if (dyn)
		text_dynamics(b, dyn);
	if (o->phys.load_transfer)
		text_load_transfer(b, t, &o->phys);
	if (adv)
		text_advice(b, rt, adv->drives, adv->nsections);
	if (blk)
		text_blocking(b, rt, blk, 0);
}

/* ---- a timetable ---- */

/* 100 @num / @den right-aligned in @w columns, or "-" where it is no
 * number (a section that takes no energy saves no share of it) */
static const char *pct(char *buf, size_t n, int w, double num, double den)
{
	double p = 100 * num / den;
	if (den != 0 && isfinite(p))
		snprintf(buf, n, "%*.1f", w, p);
	else
		snprintf(buf, n, "%*s", w, "-");
	return buf;
}

/* @x with one decimal right-aligned in @w columns, or "-" where it is no
 * number (a baseline that found no drive on time) */
static const char *num1(char *buf, size_t n, int w, double x)
{
	if (isfinite(x))
		snprintf(buf, n, "%*.1f", w, x);
	else
		snprintf(buf, n, "%*s", w, "-");
	return buf;
}

static void text_tt_section(struct ts_buf *b, const struct ts_timetable *tt,
			    const struct ts_route *rt, const struct ts_tt_check *c, size_t i)
{
	const struct ts_tt_section *s = &c->sections[i];
	double slack = s->scheduled_s - s->eco.minimum_s;
	char p1[32], p2[32], lin[32], mar[32];
	ts_buf_printf(b, "%-10.10s %-10.10s %9.1f %9.1f %8.1f %s %10.1f", rt->stops[i].name,
		      rt->stops[i + 1].name, s->scheduled_s, s->eco.minimum_s, slack,
		      pct(p1, sizeof p1, 7, slack, s->eco.minimum_s), ts_kwh(s->eco.energy_minimum_J));
	if (c->eco)
		ts_buf_printf(b, " %9.1f %9.1f %s %s %s %-7s", s->eco.eco_s,
			      ts_kwh(s->eco.energy_eco_J),
			      num1(lin, sizeof lin, 9, ts_kwh(s->eco.energy_linear_J)),
			      num1(mar, sizeof mar, 9, ts_kwh(s->eco.energy_mareco_J)),
			      pct(p2, sizeof p2, 7, s->eco.energy_minimum_J - s->eco.energy_eco_J,
				  s->eco.energy_minimum_J),
			      s->eco.eco_method ? s->eco.eco_method : "");
	if (slack < 0)
		ts_buf_printf(b, "  INFEASIBLE: lacks %.1f s", -slack);
	else if (tt->has_supplement && slack < s->required_s)
		ts_buf_printf(b, "  supplement short by %.1f s", s->required_s - slack);
	/* late as the table's times show it, to the tenth of a second (an
	 * eco drive arrives within its search's tolerance of on time) */
	if (s->late_s >= 0.05)
		ts_buf_printf(b, "%s late %.1f s", slack < 0 ? "," : " ", s->late_s);
	ts_buf_printf(b, "\n");
}

/* Why a baseline or the optimal drive has no figure ("-" in the table),
 * one note a line under the totals */
static void text_tt_notes(struct ts_buf *b, const struct ts_route *rt, const struct ts_tt_check *c)
{
	for (size_t i = 0; i < c->nsections; i++) {
		const struct ts_eco_section *x = &c->sections[i].eco;
		const struct {
			const char *name;
			double s;
			const char *why;
		} way[3] = {{"optimal", x->optimal_s, x->optimal_why},
			    {"linear", x->linear_s, x->linear_why},
			    {"mareco", x->mareco_s, x->mareco_why}};
		for (int k = 0; k < 3; k++)
			if (isnan(way[k].s))
				ts_buf_printf(b, "\nnote       %s - %s, %s: %s", rt->stops[i].name,
					      rt->stops[i + 1].name, way[k].name,
					      way[k].why ? way[k].why : "no drive on time");
	}
}

/* a stop passed: its passing time (if the timetable gives one) in the
 * arrival and departure columns, both runs' times and speeds there */
static void text_tt_pass(struct ts_buf *b, const struct ts_tt_pass_check *p)
{
	char sch[16], m[16], d[16], late[48] = "";
	ts_clock(sch, sizeof sch, p->scheduled_s);
	ts_clock(m, sizeof m, p->minimum_s);
	ts_clock(d, sizeof d, p->driven_s);
	if (p->late_s >= 0.05)
		snprintf(late, sizeof late, ", late %.1f s", p->late_s);
	ts_buf_printf(b, "%-12.12s %10s %10s %10s %10s %10s %10s  passed at %.1f / %.1f km/h%s\n",
		      p->name, sch, sch, m, m, d, d, ts_kmh(p->minimum_speed_mps),
		      ts_kmh(p->driven_speed_mps), late);
}

/* the scheduled, minimum-time and driven clock times at every stop, and
 * at every stop passed */
static void text_tt_stops(struct ts_buf *b, const struct ts_timetable *tt,
			  const struct ts_tt_check *c)
{
	char a[16], d[16], ma[16], md[16], da[16], dd[16];
	ts_buf_printf(b, "\n\n%-12s %10s %10s %10s %10s %10s %10s\n", "stop", "sched arr",
		      "sched dep", "min arr", "min dep", "drv arr", "drv dep");
	for (size_t k = 0; k < tt->nstops; k++) {
		const struct ts_tt_stop *s = &tt->stops[k];
		ts_clock(a, sizeof a, s->arrive_s);
		ts_clock(d, sizeof d, s->depart_s);
		ts_clock(ma, sizeof ma, c->minimum_arrival_s[k]);
		ts_clock(md, sizeof md, c->minimum_departure_s[k]);
		ts_clock(da, sizeof da, c->driven_arrival_s[k]);
		ts_clock(dd, sizeof dd, c->driven_departure_s[k]);
		ts_buf_printf(b, "%-12.12s %10s %10s %10s %10s %10s %10s\n", s->name, k ? a : "",
			      isnan(s->depart_s) ? "" : d, k ? ma : "",
			      isnan(c->minimum_departure_s[k]) ? "" : md, k ? da : "",
			      isnan(c->driven_departure_s[k]) ? "" : dd);
		for (size_t q = 0; q < c->npasses; q++)
			if (c->passes[q].section == k)
				text_tt_pass(b, &c->passes[q]);
	}
}

void ts_report_timetable_text(struct ts_buf *b, const struct ts_timetable *tt,
			      const struct ts_route *rt, const struct ts_train *t,
			      const struct ts_tt_check *c)
{
	ts_buf_printf(b, "timetable  %s\nroute      %s\n", tt->name, rt->name);
	if (rt->reversed)
		ts_buf_printf(b, "direction  reverse%s (positions: the reversed chainage, %.3f km - "
			      "the route's)\n", tt->reverse_from_order ? ", from the order of its stops" : "",
			      rt->length_m / 1000);
	ts_buf_printf(b, "train      %s\n\n", t->spec);
	ts_buf_printf(b, "%-10s %-10s %9s %9s %8s %7s %10s", "from", "to", "sched s", "min s",
		      "slack s", "slack%", "min kWh");
	if (c->eco)
		ts_buf_printf(b, " %9s %9s %9s %9s %7s %-7s", "eco s", "eco kWh", "lin kWh",
			      "mar kWh", "save%", "method");
	ts_buf_printf(b, "\n");
	for (size_t i = 0; i < c->nsections; i++)
		text_tt_section(b, tt, rt, c, i);
	double T_sch = c->totals.scheduled_s, T_min = c->totals.minimum_s;
	double E_min = c->totals.energy_minimum_J, E_eco = c->totals.energy_eco_J;
	char p1[32], p2[32], lin[32], mar[32];
	ts_buf_printf(b, "%-10s %-10s %9.1f %9.1f %8.1f %s %10.1f", "total", "", T_sch, T_min,
		      T_sch - T_min, pct(p1, sizeof p1, 7, T_sch - T_min, T_min), ts_kwh(E_min));
	if (c->eco) {
		ts_buf_printf(b, " %9.1f %9.1f %s %s %s", c->totals.eco_s, ts_kwh(E_eco),
			      num1(lin, sizeof lin, 9, ts_kwh(c->totals.energy_linear_J)),
			      num1(mar, sizeof mar, 9, ts_kwh(c->totals.energy_mareco_J)),
			      pct(p2, sizeof p2, 7, E_min - E_eco, E_min));
		text_tt_notes(b, rt, c);
	}
	text_tt_stops(b, tt, c);
	if (c->eco)
		text_advice(b, rt, c->drives, c->nsections);
	if (c->blocking.blocks)
		text_blocking(b, rt, &c->blocking, 1);
}

/* ---- one answer of maxload and maxgrade ---- */

void ts_report_maxload_check(char *buf, size_t n, const char *locos, const char *wagon,
			     double mass_kg)
{
	double t = mass_kg / 1000;
	int dec = t >= 1 ? 5 - (int)floor(log10(t)) : 5;
	if (dec < 0)
		dec = 0;
	double p = pow(10, dec);
	char mass[64];
	snprintf(mass, sizeof mass, "%.*f", dec, floor(t * p) / p);
	char *dot = strchr(mass, '.');
	if (dot) {
		char *end = mass + strlen(mass);
		while (end > dot + 1 && end[-1] == '0')
			*--end = '\0';
		if (end == dot + 1)
			*dot = '\0';
	}
	snprintf(buf, n, "%s + %st*%s", locos, mass, wagon);
}

void ts_report_maxload_text(struct ts_buf *b, const struct ts_maxload_query *q,
			    const struct ts_maxload_result *r)
{
	ts_buf_printf(b, "max trailing mass  %.1f t of %s behind %s\n", r->mass_kg / 1000, q->wagon,
		      q->locos);
	ts_buf_printf(b, "fully loaded       %ld wagons of %.1f t\n", r->wagons,
		      r->wagon_gross_kg / 1000);
	ts_buf_printf(b, "limited by         %s, %s\n", ts_bind_name(r->limited_by), r->where);
	char at[32];
	snprintf(at, sizeof at, "%g km/h", ts_kmh(q->speed_mps));
	if (q->steady && r->limited_by == TS_BIND_START)
		ts_buf_printf(b, "running at %-7s effort %.2f kN, resistance %.2f kN (the "
				 "start binds)\n", at, r->effort_N / 1000, r->resistance_N / 1000);
	else if (q->steady)
		ts_buf_printf(b, "at the answer      effort %.2f kN, resistance %.2f kN\n",
			      r->effort_N / 1000, r->resistance_N / 1000);
	else
		ts_buf_printf(b, "at the answer      running time %.1f s\n", r->running_time_s);
	if (q->steady && q->start)
		ts_buf_printf(b, "starting           effort %.2f kN, resistance %.2f kN, "
				 "%.3g m/s2 needs %.2f kN\n", r->start_effort_N / 1000,
			      r->start_resistance_N / 1000, r->start_accel_mps2,
			      r->start_accel_N / 1000);
	ts_buf_printf(b, "evaluations        %d\n", r->evaluations);
	ts_buf_printf(b, "check with         --train '%s'\n", q->check);
	ts_report_text_warnings(b, 19, r->nwarnings, (const char(*)[TS_SIM_WARNING_LEN])r->warnings);
}

void ts_report_maxgrade_text(struct ts_buf *b, const struct ts_maxgrade_query *q,
			     const struct ts_maxgrade_result *r)
{
	ts_buf_printf(b, "max gradient       %.3f permille for %s\n", r->gradient_permille, q->spec);
	ts_buf_printf(b, "limited by         %s, %s\n", ts_bind_name(r->limited_by), r->where);
	if (q->start)
		ts_buf_printf(b, "at the answer      effort %.2f kN, resistance %.2f kN, "
				 "%.3g m/s2 needs %.2f kN\n", r->effort_N / 1000,
			      r->resistance_N / 1000, r->start_accel_mps2, r->start_accel_N / 1000);
	else if (!q->bank)
		ts_buf_printf(b, "at the answer      effort %.2f kN, resistance %.2f kN\n",
			      r->effort_N / 1000, r->resistance_N / 1000);
	ts_buf_printf(b, "evaluations        %d\n", r->evaluations);
}

/* ---- the load and gradient tables ---- */

/* The letter of a binding limit in a text table (its legend names it). */
static char bind_letter(enum ts_bind b)
{
	static const char letters[] = "PAMCSR";
	return (unsigned)b < sizeof letters - 1 ? letters[b] : '?';
}

static void place_text(char *buf, size_t n, double radius_m)
{
	if (isinf(radius_m))
		snprintf(buf, n, "straight track");
	else
		snprintf(buf, n, "a curve of radius %.0f m", radius_m);
}

void ts_report_maxload_table_text(struct ts_buf *b, const struct ts_maxload_table *t)
{
	char place[64];
	place_text(place, sizeof place, t->radius_m);
	ts_buf_printf(b, "load table         %s behind %s on %s\n", t->wagon, t->locos, place);
	ts_buf_printf(b, "each cell          max trailing mass in t, whole wagons of %.1f t, the "
			 "binding limit\n", t->wagon_gross_kg / 1000);
	if (t->start)
		ts_buf_printf(b, "starting           every cell also started from rest on its "
				 "gradient\n");
	ts_buf_printf(b, "permille");
	for (size_t j = 0; j < t->nspeeds; j++) {
		char h[32];
		snprintf(h, sizeof h, "%g km/h", ts_kmh(t->speeds_mps[j]));
		ts_buf_printf(b, "%15s", h);
	}
	ts_buf_printf(b, "\n");
	int used[8] = {0}, none = 0;
	for (size_t i = 0; i < t->ngradients; i++) {
		ts_buf_printf(b, "%8g", t->gradients_permille[i]);
		int pad = 0; /* after a "-": the rest of its column, unless the line ends */
		for (size_t j = 0; j < t->nspeeds; j++) {
			const struct ts_maxload_cell *c = &t->cells[i * t->nspeeds + j];
			ts_buf_printf(b, "%*s", pad, "");
			if (!c->hauls) {
				ts_buf_printf(b, "%8s", "-");
				pad = 7;
				none |= c->res.limited_by == TS_BIND_START ? 2 : 1;
				continue;
			}
			pad = 0;
			ts_buf_printf(b, " %7.1f %4ld %c", c->res.mass_kg / 1000, c->res.wagons,
				      bind_letter(c->res.limited_by));
			used[(unsigned)c->res.limited_by < 8 ? c->res.limited_by : 7] = 1;
		}
		ts_buf_printf(b, "\n");
	}
	ts_buf_printf(b, "limits            ");
	const char *sep = " ";
	for (int k = 0; k < 8; k++)
		if (used[k]) {
			ts_buf_printf(b, "%s%c %s", sep, bind_letter((enum ts_bind)k),
				      ts_bind_name((enum ts_bind)k));
			sep = ", ";
		}
	if (none)
		ts_buf_printf(b, "%s- the locomotives alone cannot %s", sep,
			      none == 1 ? "hold the speed" : none == 2 ? "start from rest"
							: "hold the speed or start from rest");
	ts_buf_printf(b, "\n");
}

void ts_report_maxgrade_table_text(struct ts_buf *b, const struct ts_maxgrade_table *t)
{
	char place[64];
	place_text(place, sizeof place, t->radius_m);
	ts_buf_printf(b, "steepest gradient  %s (%.1f t) on %s\n", t->train, t->mass_kg / 1000, place);
	ts_buf_printf(b, "     km/h     permille  limited by\n");
	for (size_t j = 0; j < t->nspeeds; j++) {
		const struct ts_maxgrade_cell *c = &t->cells[j];
		if (c->found)
			ts_buf_printf(b, "%9g %12.3f  %s\n", ts_kmh(c->speed_mps), c->res.gradient_permille,
				      ts_bind_name(c->res.limited_by));
		else
			ts_buf_printf(b, "%9g %12s  %s\n", ts_kmh(c->speed_mps), "-", c->res.where);
	}
}

/* ---- the forces at one speed ---- */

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

void ts_report_forces_text(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			   double radius_m, const struct ts_phys_opts *o)
{
	char te[32], pw[32], ad[32];
	ts_buf_printf(b, "train            %s: %.1f t, %zu traction unit%s, adhesive mass %.1f t\n",
		      t->spec, t->mass_kg / 1000, t->traction_units,
		      t->traction_units == 1 ? "" : "s", t->adhesive_mass_kg / 1000);
	ts_buf_printf(b, "speed            %.2f km/h\n", ts_kmh(f->speed_mps));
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
		struct ts_report_unit u;
		ts_report_unit_transfer(t, g, o, f->speed_mps, &u);
		ts_buf_printf(b, "load transfer    %s: adhesion limit x %.4f; under %.2f kN wheel loads "
				 "front %.2f kN, rear %.2f kN;\n"
				 "                 the front wheelset needs adhesion %.4f to transmit "
				 "the tractive-effort/power limit\n",
			      u.v->id, u.factor, u.effort_N / 1000, u.q_front_N / 1000,
			      u.q_rear_N / 1000, u.mu_needed);
	}
}
