/* timetable_check.c - a timetable against the technical minimum running
 * time, section by section: slack, the required supplement, clock times,
 * totals, and with eco the driving that keeps the schedule on least energy.
 *
 * Section i (stop i to stop i + 1) is scheduled for
 *   T_sch,i = arrive_{i+1} - depart_i
 * and may take, counted from when the train really left stop i,
 *   T_allowed,i = arrive_{i+1} - leave_i,
 *   leave_0 = depart_0,  leave_{i+1} = max(depart_{i+1}, leave_i + T_i + dwell_min,{i+1}),
 * T_i the time the section is driven in (eco or minimum), dwell_min,k the
 * least the train dwells at stop k (ts_tt_stop.min_dwell_s, at most its
 * scheduled dwell depart_k - arrive_k): a late train shortens its dwell
 * to that and leaves as soon as it may.  It arrives late by
 *   late_i = max(0, leave_i + T_i - arrive_{i+1}),
 * whether the delay is this section's or carried in.  The supplement it must
 * hold over its minimum time T_min,i is
 *   T_req,i = p / 100 T_min,i + q d_i / 100 km
 * (p %, q s per 100 km, d_i its length; UIC 451-1 gives either or both).
 * The clock times of a run follow the same rule from its section times.
 * A stop passed in section i at time tau after the departure (the section's
 * run timing it, ts_sim_run_section_passing) is passed at leave_i + tau;
 * its passing time p is possible when p >= depart_i + tau_min. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/timetable.h"

void ts_timetable_check_release(struct ts_tt_check *c)
{
	for (size_t i = 0; c->sections && i < c->nsections; i++)
		ts_eco_section_release(&c->sections[i].eco);
	free(c->sections);
	free(c->drives);
	free(c->minimum_arrival_s);
	free(c->passes);
	ts_blocking_release(&c->blocking);
	ts_sim_result_release(&c->driven);
	ts_sim_result_release(&c->fastest);
	memset(c, 0, sizeof *c);
}

/* The least a train dwells at stop @s: its min_dwell (bound), else the
 * scheduled dwell */
static double min_dwell(const struct ts_tt_stop *s)
{
	return isnan(s->min_dwell_s) ? s->depart_s - s->arrive_s : s->min_dwell_s;
}

/* Arrival and departure clock times of a run whose section times are @run_s:
 * it departs on time, and never before the scheduled departure. */
static void clock_times(const struct ts_timetable *tt, const double *run_s, double *arr,
			double *dep)
{
	dep[0] = tt->stops[0].depart_s;
	arr[0] = NAN;
	for (size_t k = 1; k < tt->nstops; k++) {
		arr[k] = dep[k - 1] + run_s[k - 1];
		dep[k] = isnan(tt->stops[k].depart_s)
				 ? NAN
				 : fmax(tt->stops[k].depart_s, arr[k] + min_dwell(&tt->stops[k]));
	}
}

/* Section @i in minimum time, reported as an eco section without eco, its
 * passes into @passes */
static enum ts_status fastest_section(struct ts_sim *sim, size_t i, struct ts_eco_section *out,
				      struct ts_pass_result *passes, struct ts_err *e)
{
	struct ts_section_result r;
	enum ts_status st = ts_sim_run_section_passing(sim, i, NULL, &r, passes, e);
	if (st)
		return st;
	out->minimum_s = out->eco_s = r.running_time_s;
	out->energy_minimum_J = out->energy_eco_J = r.energy_input_J;
	struct ts_drive fastest = TS_DRIVE_INIT;
	out->eco = fastest;
	return TS_OK;
}

/* The passes of section @i (departed at @leave): when the minimum-time run
 * and the driven one pass each, from the departure (the minimum's clock
 * times follow in ts_timetable_check); @pm has room for twice its passes,
 * the first half the minimum-time run's times when not eco */
static enum ts_status time_passes(struct ts_sim *sim, const struct ts_timetable *tt,
				  const struct ts_route *rt, struct ts_tt_check *c, size_t i,
				  double leave, struct ts_pass_result *pm, struct ts_err *e)
{
	size_t first, np = ts_route_section_passes(rt, i, &first);
	struct ts_pass_result *pd = pm + np;
	struct ts_eco_section x;
	struct ts_section_result r;
	enum ts_status st = TS_OK;
	/* without eco the section's minimum-time run has timed them already */
	if (c->eco && !(st = fastest_section(sim, i, &x, pm, e)))
		st = ts_sim_run_section_passing(sim, i, &c->drives[i], &r, pd, e);
	for (size_t k = 0; !st && k < np; k++) {
		struct ts_tt_pass_check *p = &c->passes[first + k];
		const struct ts_pass_result *d = c->eco ? &pd[k] : &pm[k];
		p->name = rt->passes[first + k].name;
		p->section = i;
		p->position_m = rt->passes[first + k].at_m;
		p->earliest_s = tt->stops[i].depart_s + pm[k].time_s;
		p->minimum_s = pm[k].time_s; /* from the departure, until the clock is known */
		p->minimum_speed_mps = pm[k].speed_mps;
		p->driven_s = leave + d->time_s;
		p->driven_speed_mps = d->speed_mps;
		p->scheduled_s = NAN;
		for (size_t q = 0; q < tt->npasses; q++)
			if (tt->passes[q].route_pass == first + k)
				p->scheduled_s = tt->passes[q].pass_s;
		p->late_s = isnan(p->scheduled_s) ? 0 : fmax(0, p->driven_s - p->scheduled_s);
	}
	return st;
}

/* The sections one after the other, each allowed until its scheduled
 * arrival from when the train really left (later after an infeasible one) */
static enum ts_status check_sections(struct ts_sim *sim, const struct ts_timetable *tt,
				     const struct ts_route *rt, const struct ts_train *t,
				     const struct ts_tt_check_opts *o, struct ts_tt_check *c,
				     struct ts_err *e)
{
	double leave = tt->stops[0].depart_s;
	for (size_t i = 0; i < c->nsections; i++) {
		struct ts_tt_section *s = &c->sections[i];
		s->scheduled_s = tt->stops[i + 1].arrive_s - tt->stops[i].depart_s;
		s->allowed_s = tt->stops[i + 1].arrive_s - leave;
		size_t first, np = ts_route_section_passes(rt, i, &first);
		struct ts_pass_result *pm = np ? calloc(2 * np, sizeof *pm) : NULL;
		if (np && !pm)
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		enum ts_status st = o->eco ? ts_opt_eco_section(sim, rt, t, i, s->allowed_s, &o->opt,
								 &s->eco, e)
					   : fastest_section(sim, i, &s->eco, pm, e);
		c->drives[i] = s->eco.eco;
		if (!st && np)
			st = time_passes(sim, tt, rt, c, i, leave, pm, e);
		free(pm);
		if (st)
			return st;
		double dist_m = rt->stops[i + 1].at_m - rt->stops[i].at_m;
		s->required_s = s->eco.minimum_s * tt->supplement_percent / 100 +
				tt->supplement_s_per_100km * dist_m / 100e3;
		double arrive = leave + s->eco.eco_s;
		s->late_s = fmax(0, arrive - tt->stops[i + 1].arrive_s);
		if (i + 1 < c->nsections)
			leave = fmax(tt->stops[i + 1].depart_s, arrive + min_dwell(&tt->stops[i + 1]));
	}
	return TS_OK;
}

/* The recorded runs over a copy of @rt whose stops dwell as each run's
 * clock times say (a late train its shorter dwell); the results' stop
 * names then point into @rt itself. */
static enum ts_status record_runs(const struct ts_timetable *tt, const struct ts_route *rt,
				  const struct ts_train *t, const struct ts_tt_check_opts *o,
				  struct ts_tt_check *c, struct ts_err *e)
{
	struct ts_route dwelt = *rt;
	dwelt.stops = malloc(rt->nstops * sizeof *dwelt.stops);
	if (!dwelt.stops)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	memcpy(dwelt.stops, rt->stops, rt->nstops * sizeof *dwelt.stops);
	for (size_t k = 1; k + 1 < tt->nstops; k++)
		dwelt.stops[k].dwell_s = c->driven_departure_s[k] - c->driven_arrival_s[k];
	struct ts_sim_opts so = o->sim;
	so.record = o->record;
	/* with blocking, the driven run timed at the places of its blocks */
	size_t np = o->blocking ? ts_blocking_points(rt, t->length_m, NULL) : 0;
	double *x = np ? malloc(np * sizeof *x) : NULL;
	if (np && !x) {
		free(dwelt.stops);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	ts_blocking_points(rt, t->length_m, x);
	so.timing_m = x;
	so.ntiming = np;
	struct ts_sim *rec = NULL;
	enum ts_status st = ts_sim_new(&dwelt, t, &so, &rec, e);
	if (!st)
		st = ts_sim_run_drive(rec, c->drives, &c->driven, e);
	if (!st && o->blocking) {
		/* on the clock: the run leaves its first stop on time */
		st = ts_blocking_times(rt, t->length_m, &c->driven, &c->blocking, e);
		for (size_t k = 0; !st && k < c->blocking.nblocks; k++) {
			c->blocking.blocks[k].start_s += tt->stops[0].depart_s;
			c->blocking.blocks[k].end_s += tt->stops[0].depart_s;
		}
	}
	free(x);
	/* the simulator reads the dwells as it runs */
	for (size_t k = 1; k + 1 < tt->nstops; k++)
		dwelt.stops[k].dwell_s = c->minimum_departure_s[k] - c->minimum_arrival_s[k];
	if (!st && o->record_fastest && o->eco)
		st = ts_sim_run_drive(rec, NULL, &c->fastest, e);
	ts_sim_free(rec);
	for (size_t k = 0; k < c->driven.nstops; k++)
		if (c->driven.stops[k].name)
			c->driven.stops[k].name = rt->stops[k].name;
	for (size_t k = 0; k < c->fastest.nstops; k++)
		if (c->fastest.stops[k].name)
			c->fastest.stops[k].name = rt->stops[k].name;
	free(dwelt.stops);
	return st;
}

/* A passing time before the earliest the train can pass is impossible:
 * an error at its place in the file */
static enum ts_status check_pass_times(const struct ts_timetable *tt,
				       const struct ts_tt_check *c, struct ts_err *e)
{
	for (size_t q = 0; q < tt->npasses; q++) {
		const struct ts_tt_pass *p = &tt->passes[q];
		const struct ts_tt_pass_check *x = &c->passes[p->route_pass];
		if (!(p->pass_s < x->earliest_s))
			continue;
		char pass[16], dep[16], earliest[16];
		ts_clock(pass, sizeof pass, p->pass_s);
		ts_clock(dep, sizeof dep, tt->stops[x->section].depart_s);
		/* the earliest whole second at which it can be passed */
		ts_clock(earliest, sizeof earliest, ceil(x->earliest_s));
		return ts_err_at(e, TS_ERR_INPUT, tt->file, p->pass_line, p->pass_col,
				 "passing time %s at '%s' is earlier than possible: leaving '%s' at "
				 "%s, the fastest run passes '%s' %.1f s later, at %s (expected %s "
				 "or later)", pass, p->name, tt->stops[x->section].name, dep, p->name,
				 x->earliest_s - tt->stops[x->section].depart_s, earliest, earliest);
	}
	return TS_OK;
}

enum ts_status ts_timetable_check(struct ts_sim *sim, const struct ts_timetable *tt,
				  const struct ts_route *rt, const struct ts_train *t,
				  const struct ts_tt_check_opts *o, struct ts_tt_check *c,
				  struct ts_err *e)
{
	memset(c, 0, sizeof *c);
	c->eco = o->eco;
	size_t ns = c->nsections = tt->nstops - 1;
	c->sections = calloc(ns, sizeof *c->sections);
	c->drives = calloc(ns, sizeof *c->drives);
	/* the four columns of clock times in one block, then two of section times */
	double *times = c->minimum_arrival_s = calloc(4 * tt->nstops + 2 * ns, sizeof *times);
	c->npasses = rt->npasses;
	c->passes = rt->npasses ? calloc(rt->npasses, sizeof *c->passes) : NULL;
	if (!c->sections || !c->drives || !times || (rt->npasses && !c->passes))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	c->minimum_departure_s = times + tt->nstops;
	c->driven_arrival_s = c->minimum_departure_s + tt->nstops;
	c->driven_departure_s = c->driven_arrival_s + tt->nstops;
	double *tmin = c->driven_departure_s + tt->nstops, *tdrv = tmin + ns;
	enum ts_status st = check_sections(sim, tt, rt, t, o, c, e);
	if (st)
		return st;
	for (size_t i = 0; i < ns; i++) {
		const struct ts_eco_section *x = &c->sections[i].eco;
		tmin[i] = x->minimum_s;
		tdrv[i] = x->eco_s;
		c->totals.scheduled_s += c->sections[i].scheduled_s;
		c->totals.minimum_s += x->minimum_s;
		c->totals.eco_s += x->eco_s;
		c->totals.energy_minimum_J += x->energy_minimum_J;
		c->totals.energy_eco_J += x->energy_eco_J;
		c->totals.energy_linear_J += x->energy_linear_J;
		c->totals.energy_mareco_J += x->energy_mareco_J;
	}
	c->totals.feasible = 1;
	for (size_t i = 0; i < ns; i++)
		c->totals.feasible &= c->sections[i].scheduled_s >= c->sections[i].eco.minimum_s;
	clock_times(tt, tmin, c->minimum_arrival_s, c->minimum_departure_s);
	clock_times(tt, tdrv, c->driven_arrival_s, c->driven_departure_s);
	for (size_t k = 0; k < c->npasses; k++)
		c->passes[k].minimum_s += c->minimum_departure_s[c->passes[k].section];
	if ((st = check_pass_times(tt, c, e)))
		return st;
	return o->record || o->blocking ? record_runs(tt, rt, t, o, c, e) : TS_OK;
}
