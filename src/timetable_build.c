/* timetable_build.c - a timetable from the minimum running time: each
 * section's minimum plus the supplement, rounded up on the clock as planners
 * round, so that it is feasible by construction.
 *
 * Section i (stop i to i + 1, d_i long, minimum running time T_min,i) is
 * scheduled for at least
 *   T_i = T_min,i (1 + p / 100) + q d_i / 100 km       (UIC 451-1)
 * (p %, q s per 100 km): with the step h,
 *   arr_{i+1} = ceil_h(dep_i + T_i),  dep_{i+1} = ceil_h(arr_{i+1} + dwell_{i+1}),
 * ceil_h(t) = h ceil(t / h) on the clock (s since midnight).  A stop passed
 * tau after the departure in the minimum-time run is scheduled at
 *   pass = ceil_h(dep_i + tau T_i / T_min,i),
 * the supplement spread over the section as over its running time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/timetable.h"

/* rounding up to the step, without a hair of arithmetic carrying a time
 * that is on the grid to the next step */
static double ceil_step(double t, double h)
{
	double k = ceil(t / h - 1e-9);
	return k * h;
}

void ts_clock_day(char *buf, size_t n, double s)
{
	if (!isfinite(s)) {
		snprintf(buf, n, "%s", "");
		return;
	}
	long t = lround(s), day = t / 86400;
	t -= day * 86400;
	if (day)
		snprintf(buf, n, "%02ld:%02ld:%02ld+%ld", t / 3600, t / 60 % 60, t % 60, day);
	else
		snprintf(buf, n, "%02ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

enum ts_status ts_timetable_build(struct ts_sim *sim, const struct ts_route *rt,
				  const struct ts_tt_build_opts *o, struct ts_timetable **out,
				  double *min_s, struct ts_err *e)
{
	*out = NULL;
	if (!(o->round_s > 0) || !isfinite(o->depart_s) || o->depart_s < 0 ||
	    !(o->supplement_percent >= 0) || !(o->supplement_s_per_100km >= 0) ||
	    !(isnan(o->dwell_s) || o->dwell_s >= 0) || rt->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "no timetable can be built: a rounding step "
				  "more than 0, a departure, supplements and a dwell of 0 or more, "
				  "and two stops are needed");
	struct ts_timetable *t = calloc(1, sizeof *t);
	struct ts_pass_result *pr = rt->npasses ? calloc(rt->npasses, sizeof *pr) : NULL;
	if (!t || (rt->npasses && !pr) ||
	    !(t->stops = calloc(rt->nstops, sizeof *t->stops)) ||
	    (rt->npasses && !(t->passes = calloc(rt->npasses, sizeof *t->passes)))) {
		free(pr);
		ts_timetable_free(t);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	t->nstops = rt->nstops;
	t->reverse = rt->reversed;
	t->min_dwell_s = NAN;
	t->has_supplement = o->supplement_percent > 0 || o->supplement_s_per_100km > 0;
	t->supplement_percent = o->supplement_percent;
	t->supplement_s_per_100km = o->supplement_s_per_100km;
	snprintf(t->name, sizeof t->name, "%.60s - %.60s", rt->stops[0].name,
		 rt->stops[rt->nstops - 1].name);
	double dep = ceil_step(o->depart_s, o->round_s);
	enum ts_status st = TS_OK;
	for (size_t i = 0; i < rt->nstops; i++) {
		struct ts_tt_stop *s = &t->stops[i];
		snprintf(s->name, sizeof s->name, "%s", rt->stops[i].name);
		s->route_stop = i;
		s->arrive_s = s->depart_s = s->min_dwell_s = NAN;
	}
	t->stops[0].depart_s = dep;
	for (size_t i = 0; i + 1 < rt->nstops; i++) {
		struct ts_section_result r;
		size_t first, np = ts_route_section_passes(rt, i, &first);
		if ((st = ts_sim_run_section_passing(sim, i, NULL, &r, pr ? pr + first : NULL, e)))
			break;
		double tmin = r.running_time_s;
		double T = tmin * (1 + o->supplement_percent / 100) +
			   o->supplement_s_per_100km * r.distance_m / 100e3;
		double arr = ceil_step(dep + T, o->round_s);
		for (size_t k = first; k < first + np; k++) {
			double pass = ceil_step(dep + pr[k].time_s * T / tmin, o->round_s);
			if (!(pass < arr) || !(pass > dep))
				continue; /* no room for a time on the grid: passed untimed */
			struct ts_tt_pass *p = &t->passes[t->npasses++];
			snprintf(p->name, sizeof p->name, "%s", rt->passes[k].name);
			p->pass_s = pass;
			p->after = i;
			p->route_pass = k;
		}
		struct ts_tt_stop *s = &t->stops[i + 1];
		s->arrive_s = arr;
		if (min_s)
			min_s[i] = tmin;
		if (i + 2 < rt->nstops) {
			double dwell = isnan(o->dwell_s) ? rt->stops[i + 1].dwell_s : o->dwell_s;
			dep = ceil_step(arr + dwell, o->round_s);
			s->depart_s = dep;
			s->min_dwell_s = dep - arr;
		}
	}
	free(pr);
	if (st) {
		ts_timetable_free(t);
		return st;
	}
	*out = t;
	return TS_OK;
}
