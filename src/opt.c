/* opt.c - maximum trailing load and steepest gradient with NLopt.
 *
 * Every question is one variable x (trailing mass in t, or gradient in per
 * mille) to maximise subject to constraints c_k(x) <= 0, each a margin made
 * dimensionless by its own scale:
 *
 *   effort       (W(x) - F) / F           steady state at a speed, or at rest
 *   completion   stalled: 1 + the share of the route not run
 *                else -v_crest / 10 m/s   (v_crest: lowest speed at which the
 *                                          train starts to gain speed again)
 *   min speed    the larger of (V - v_low) / V  v_low: lowest speed under full
 *                                          effort once V was reached where the
 *                                          ceiling allows V, before braking
 *                and (W(V) - F(V)) / F(V)  the largest shortfall at V where the
 *                                          train ran below V there (it must be
 *                                          able to pass V: sim.h)
 *   running time (T - T_max) / T_max
 *   start        (W_0 + m_eff a_0 - F_0) / F_0
 *                                          at rest: W_0 the starting resistance
 *                                          (breakaway, at least the running
 *                                          resistance at rest) with gradient and
 *                                          curve, a_0 the minimum starting
 *                                          acceleration; on a route at the
 *                                          hardest stop
 *
 * solved by COBYLA (derivative-free, takes inequality constraints).  The
 * search starts from an infeasible bound above the answer, so it ends on the
 * largest feasible boundary.  Every NLopt return code is checked, and the
 * answer is checked against every constraint again: an algorithm that
 * dropped the constraints would be caught here.  A simulation that fails for
 * a reason other than the physics (the solver, memory) stops the search
 * (opt_cobyla.c) and its message is kept. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "opt_cobyla.h"
#include "trainsim/opt.h"

#define MAXC TS_COBYLA_MAXC
#define V_REF_MPS 10.0

const char *ts_bind_name(enum ts_bind b)
{
	static const char *const n[] = {"power", "adhesion", "minimum speed", "stall", "start",
					"running time"};
	return (unsigned)b < 6 ? n[b] : "?";
}

/* ---- a one-variable constrained maximisation ---- */

struct search {
	void *ctx;
	enum ts_status (*eval)(void *ctx, double x, double *m, struct ts_err *e);
	int nm;
	int have;
	double last_x, m[MAXC];
	int evals;
	struct ts_err *e;
	enum ts_status st;     /* a failure inside an evaluation */
	/* the bracket the evaluations have shown: the largest feasible x and the
	 * smallest infeasible x above it */
	double feas, infeas;
};

struct cons {
	struct search *s;
	int k;
};

static int ensure(struct search *s, double x)
{
	if (s->have && x == s->last_x)
		return 0;
	s->evals++;
	enum ts_status st = s->eval(s->ctx, x, s->m, s->e);
	if (st) {
		s->st = st;
		s->have = 0;
		return -1;
	}
	s->have = 1;
	s->last_x = x;
	int ok = 1;
	for (int k = 0; k < s->nm; k++)
		ok &= s->m[k] <= 0;
	if (ok && x > s->feas)
		s->feas = x;
	if (!ok && x < s->infeas && x > s->feas)
		s->infeas = x;
	return 0;
}

static int objective(const double *x, double *value, void *data)
{
	(void)data;
	*value = x[0];
	return 0;
}

static int constraint(const double *x, double *value, void *data)
{
	struct cons *c = data;
	if (ensure(c->s, x[0]))
		return -1;
	*value = c->s->m[c->k];
	return 0;
}

static int feasible(const double *m, int nm)
{
	for (int k = 0; k < nm; k++)
		if (!(m[k] <= 0))
			return 0;
	return 1;
}

/* Maximise x on [lo, hi] from x0 (above the answer) subject to every margin <= 0. */
static enum ts_status maximize(struct search *s, double lo, double hi, double x0,
			       const struct ts_opt_opts *oo, double *xbest, struct ts_err *e)
{
	struct cons c[MAXC];
	struct ts_cobyla p = {.n = 1, .lo = lo, .hi = hi, .maximize = 1, .objective = objective,
			      .ncons = s->nm, .rules = TS_COBYLA_XTOL_REL | TS_COBYLA_XTOL_ABS,
			      .xtol_rel = oo->xtol_rel, .xtol_abs = 1e-12,
			      .max_evals = oo->max_evals, .initial_step = (hi - lo) / 4};
	for (int k = 0; k < s->nm; k++) {
		c[k].s = s;
		c[k].k = k;
		p.cons[k] = constraint;
		p.cons_data[k] = &c[k];
	}
	double x = x0 < lo ? lo : x0 > hi ? hi : x0, f;
	int rc;
	enum ts_cobyla_end end = ts_cobyla_run(&p, &x, &f, &rc);
	if (end == TS_COBYLA_NOMEM)
		return ts_err_set(e, TS_ERR_NOMEM, "NLopt: cannot create the optimizer");
	if (end == TS_COBYLA_SETUP)
		return ts_err_set(e, TS_ERR_SOLVER,
				  "NLopt: COBYLA rejected the problem's setup (code %d)", rc);
	if (end == TS_COBYLA_STOPPED && s->st)
		return s->st; /* the evaluation's own message is in @e */
	if (end != TS_COBYLA_DONE)
		return ts_err_set(e, TS_ERR_SOLVER, "NLopt: COBYLA failed (code %d)", rc);
	/* Check the answer against every constraint.  Where the margins are
	 * not monotone (a failure moving from one stop to another) COBYLA may end
	 * outside, or short of the boundary: then the bracket its evaluations
	 * have shown is closed by bisection on feasibility itself. */
	if (ensure(s, x))
		return s->st;
	if (!feasible(s->m, s->nm) || s->infeas - x > 4 * oo->xtol_rel * (fabs(x) + 1e-9)) {
		if (!(s->feas >= lo) || !(s->infeas <= hi))
			return ts_err_set(e, TS_ERR_SOLVER,
					  "NLopt: COBYLA ended on an infeasible point (code %d) and no "
					  "feasible point is known", rc);
		double a = s->feas, b = s->infeas;
		for (int i = 0; i < 200 && b - a > oo->xtol_rel * (fabs(a) + 1e-9); i++) {
			double mid = (a + b) / 2;
			if (ensure(s, mid))
				return s->st;
			if (feasible(s->m, s->nm))
				a = mid;
			else
				b = mid;
		}
		x = a;
	}
	if (ensure(s, x))
		return s->st;
	if (!feasible(s->m, s->nm))
		return ts_err_set(e, TS_ERR_SOLVER,
				  "NLopt: COBYLA ended on an infeasible point (code %d)", rc);
	*xbest = x;
	return TS_OK;
}

/* The constraint nearest to binding at the answer (largest margin). */
static int binding(const struct search *s)
{
	int best = 0;
	for (int k = 1; k < s->nm; k++)
		if (s->m[k] > s->m[best])
			best = k;
	return best;
}

/* ---- trains with a trailing load ---- */

/* @base (the locomotives, built once) with @mass_kg of wagon @w behind
 * them (0: none); the result borrows from @base. */
static enum ts_status loaded_train(const struct ts_train *base, const struct ts_vehicle *w,
				   double mass_kg, struct ts_train **out, struct ts_err *e)
{
	return ts_train_with_load(base, w, mass_kg > 0 ? mass_kg / w->mass_kg : 0, out, e);
}

static double gross_mass(const struct ts_vehicle *w)
{
	return w->max_axle_load_kg > 0 ? w->max_axle_load_kg * (double)w->axles : w->mass_kg;
}

/* The wagon type (not a traction unit) and the locomotives' train *@base
 * (the caller frees it, after every train built on it). */
static enum ts_status check_wagon(struct ts_stock *stock, const char *locos, const char *wagon,
				  struct ts_train **base, const struct ts_vehicle **w,
				  struct ts_err *e)
{
	*base = NULL;
	enum ts_status st = ts_stock_find(stock, wagon, w, e);
	if (st)
		return st;
	if ((*w)->has_traction)
		return ts_err_set(e, TS_ERR_INPUT,
				  "--wagon '%s' is a %s; the trailing load must be coaches or wagons",
				  wagon, ts_kind_name((*w)->kind));
	return ts_train_build(stock, locos, base, e);
}

/* The minimum starting acceleration of a rated train: @oo's, else @so's
 * (route), else the default of the train with its load, which the kind of
 * the load decides at every load, none included (a wagon makes a freight
 * train), so that the criterion does not jump at zero load. */
static double load_start_accel(const struct ts_opt_opts *oo, const struct ts_sim_opts *so,
			       const struct ts_train *base, const struct ts_vehicle *w)
{
	if (oo->min_start_accel_mps2 >= 0)
		return oo->min_start_accel_mps2;
	if (so && so->min_start_accel_mps2 >= 0)
		return so->min_start_accel_mps2;
	return w->kind == TS_KIND_WAGON ? 0.01 : ts_phys_default_start_accel_mps2(base);
}

static void km_phrase(char *buf, size_t n, const char *what, double x, double grad)
{
	snprintf(buf, n, "%s at %.3f km on %.1f permille", what, x / 1000, grad);
}

/* ---- steady state ---- */

/* Starting from rest on a gradient and a curve (see the file's head). */
struct start_terms {
	double effort_N, resistance_N, accel_N, accel_mps2;
};

static double start_margin(const struct ts_train *t, const struct ts_phys_opts *phys,
			   double gradient_permille, double radius_m, double accel_mps2,
			   struct start_terms *out)
{
	if (accel_mps2 < 0)
		accel_mps2 = ts_phys_default_start_accel_mps2(t);
	out->accel_mps2 = accel_mps2;
	struct ts_effort ef;
	ts_phys_effort(t, phys, 0, &ef);
	double line = ts_phys_gradient_permille(gradient_permille, phys->exact_gradient) +
		      ts_phys_curve_permille(radius_m, phys->curve);
	out->effort_N = ef.available_N;
	out->resistance_N = ts_phys_start_resistance_N(t, phys->gravity_mps2) +
			    line / 1000.0 * t->mass_kg * phys->gravity_mps2;
	out->accel_N = t->eff_mass_kg * accel_mps2;
	return (out->resistance_N + out->accel_N - out->effort_N) / out->effort_N;
}

struct steady {
	const struct ts_train *base;  /* maxload: the locomotives */
	const struct ts_vehicle *wagon;
	const struct ts_train *train; /* maxgrade: fixed train */
	const struct ts_phys_opts *phys;
	double speed_mps, gradient_permille, radius_m;
	struct ts_forces f;
	/* the starting criterion: at rest on the same gradient and curve */
	int start;
	double accel_mps2;
	struct start_terms st0;
};

static enum ts_status eval_load_steady(void *ctx, double x_t, double *m, struct ts_err *e)
{
	struct steady *q = ctx;
	struct ts_train *t;
	enum ts_status st = loaded_train(q->base, q->wagon, x_t * 1000, &t, e);
	if (st)
		return st;
	ts_phys_forces(t, q->phys, q->speed_mps, q->gradient_permille, q->radius_m, &q->f);
	m[0] = (q->f.resistance_N - q->f.effort.available_N) / q->f.effort.available_N;
	if (q->start)
		m[1] = start_margin(t, q->phys, q->gradient_permille, q->radius_m, q->accel_mps2,
				    &q->st0);
	ts_train_free(t);
	return TS_OK;
}

/* The answer's figures at load @x_t in t: the locomotives alone at 0, also
 * for a failure (q as evaluated there). */
static void steady_fill(struct steady *q, const struct ts_opt_opts *oo, double x_t,
			struct ts_maxload_result *res, struct ts_err *e)
{
	double m[MAXC];
	eval_load_steady(q, x_t, m, e);
	res->effort_N = q->f.effort.available_N;
	res->resistance_N = q->f.resistance_N;
	res->limited_by = q->f.effort.limit == TS_LIMIT_ADHESION ? TS_BIND_ADHESION : TS_BIND_POWER;
	if (oo->start) {
		res->start_effort_N = q->st0.effort_N;
		res->start_resistance_N = q->st0.resistance_N;
		res->start_accel_N = q->st0.accel_N;
		res->start_accel_mps2 = q->st0.accel_mps2;
		if (m[1] > m[0])
			res->limited_by = TS_BIND_START;
	}
}

/* ts_opt_maxload_steady on the locomotives @base (built) and wagon @w. */
static enum ts_status steady_answer(const struct ts_train *base, const struct ts_vehicle *w,
				    const struct ts_phys_opts *phys, double speed_mps,
				    double gradient_permille, double radius_m,
				    const struct ts_opt_opts *oo, struct ts_maxload_result *res,
				    struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	struct steady q = {.base = base, .wagon = w, .phys = phys,
			   .speed_mps = speed_mps, .gradient_permille = gradient_permille,
			   .radius_m = radius_m, .start = oo->start,
			   .accel_mps2 = load_start_accel(oo, NULL, base, w)};
	int nm = oo->start ? 2 : 1;
	struct search s = {&q, eval_load_steady, nm, 0, 0, {0}, 0, e, TS_OK, -INFINITY, INFINITY};
	double m0[MAXC];
	enum ts_status st = eval_load_steady(&q, 0, m0, e);
	if (st)
		return st;
	steady_fill(&q, oo, 0, res, e);
	if (!(m0[0] <= 0)) {
		char needs[200], wt[32], ft[32];
		snprintf(wt, sizeof wt, "%.1f", q.f.resistance_N / 1000);
		snprintf(ft, sizeof ft, "%.1f", q.f.effort.available_N / 1000);
		if (strcmp(wt, ft))
			snprintf(needs, sizeof needs, "need %s kN, have %s kN", wt, ft);
		else
			ts_force_phrase(needs, sizeof needs, "need", "", "have", q.f.resistance_N,
					q.f.effort.available_N);
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the locomotives alone cannot hold %.1f km/h on %.1f permille: "
				  "%s; no load can be hauled", ts_kmh(speed_mps), gradient_permille, needs);
	}
	if (oo->start && !(m0[1] <= 0)) {
		res->limited_by = TS_BIND_START;
		char needs[240];
		ts_start_phrase(needs, sizeof needs, "need", "have", q.st0.resistance_N,
				q.st0.accel_mps2, q.st0.accel_N, q.st0.effort_N);
		return ts_err_set(e, TS_ERR_PHYSICS, "the locomotives alone cannot start on %.1f "
				  "permille: %s; no load can be hauled", gradient_permille, needs);
	}
	/* an infeasible upper bound: the load whose resistance alone takes
	 * the whole effort at 1 permille of specific resistance */
	double hi = q.f.effort.available_N / (phys->gravity_mps2 * 1e-3) / 1000;
	double x;
	s.feas = 0;
	s.infeas = hi;
	if ((st = maximize(&s, 0, hi, hi, oo, &x, e)))
		return st;
	res->mass_kg = x * 1000;
	res->wagon_gross_kg = gross_mass(w);
	res->wagons = (long)floor(res->mass_kg / res->wagon_gross_kg + 1e-9);
	res->evaluations = s.evals + 1;
	steady_fill(&q, oo, x, res, e);
	if (res->limited_by == TS_BIND_START)
		snprintf(res->where, sizeof res->where,
			 "starting from rest on %.1f permille with %.3g m/s2", gradient_permille,
			 q.st0.accel_mps2);
	else
		snprintf(res->where, sizeof res->where, "at %.1f km/h on %.1f permille",
			 ts_kmh(speed_mps), gradient_permille);
	return TS_OK;
}

enum ts_status ts_opt_maxload_steady(struct ts_stock *stock, const char *locos, const char *wagon,
				     const struct ts_phys_opts *phys, double speed_mps,
				     double gradient_permille, double radius_m,
				     const struct ts_opt_opts *oo, struct ts_maxload_result *res,
				     struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	const struct ts_vehicle *w;
	struct ts_train *base;
	enum ts_status st = check_wagon(stock, locos, wagon, &base, &w, e);
	if (!st)
		st = steady_answer(base, w, phys, speed_mps, gradient_permille, radius_m, oo, res, e);
	ts_train_free(base);
	return st;
}

static enum ts_status eval_grade_steady(void *ctx, double g, double *m, struct ts_err *e)
{
	(void)e;
	struct steady *q = ctx;
	ts_phys_forces(q->train, q->phys, q->speed_mps, g, q->radius_m, &q->f);
	m[0] = (q->f.resistance_N - q->f.effort.available_N) / q->f.effort.available_N;
	return TS_OK;
}

#define GRADE_MAX_PERMILLE 1000.0

/* The steepest gradient within +-GRADE_MAX_PERMILLE that keeps the one
 * margin @eval of @q feasible, into *@g.  *@bound says why there is none:
 * -1 even the steepest descent fails, +1 even the steepest climb holds. */
static enum ts_status grade_search(struct steady *q,
				   enum ts_status (*eval)(void *, double, double *, struct ts_err *),
				   const struct ts_opt_opts *oo, double *g, int *evals, int *bound,
				   struct ts_err *e)
{
	struct search s = {q, eval, 1, 0, 0, {0}, 0, e, TS_OK, -INFINITY, INFINITY};
	double m;
	*bound = 0;
	eval(q, -GRADE_MAX_PERMILLE, &m, e);
	if (!(m <= 0))
		*bound = -1;
	else if (eval(q, GRADE_MAX_PERMILLE, &m, e), m <= 0)
		*bound = 1;
	if (*bound)
		return TS_ERR_PHYSICS;
	s.feas = -GRADE_MAX_PERMILLE;
	s.infeas = GRADE_MAX_PERMILLE;
	enum ts_status st = maximize(&s, -GRADE_MAX_PERMILLE, GRADE_MAX_PERMILLE,
				     GRADE_MAX_PERMILLE, oo, g, e);
	*evals = s.evals + 2;
	if (!st)
		eval(q, *g, &m, e); /* @q as at the answer */
	return st;
}

static enum ts_status grade_steady(const struct ts_train *train, const struct ts_phys_opts *phys,
				   double speed_mps, double radius_m, const struct ts_opt_opts *oo,
				   struct ts_maxgrade_result *res, struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	struct steady q = {.train = train, .phys = phys, .speed_mps = speed_mps, .radius_m = radius_m};
	double g;
	int bound;
	enum ts_status st = grade_search(&q, eval_grade_steady, oo, &g, &res->evaluations, &bound, e);
	if (bound < 0)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the train cannot hold %.1f km/h even on %.0f permille downhill",
				  ts_kmh(speed_mps), GRADE_MAX_PERMILLE);
	if (bound > 0)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the train holds %.1f km/h even on %.0f permille: no gradient limit "
				  "below that", ts_kmh(speed_mps), GRADE_MAX_PERMILLE);
	if (st)
		return st;
	res->gradient_permille = g;
	res->effort_N = q.f.effort.available_N;
	res->resistance_N = q.f.resistance_N;
	res->limited_by = q.f.effort.limit == TS_LIMIT_ADHESION ? TS_BIND_ADHESION : TS_BIND_POWER;
	snprintf(res->where, sizeof res->where, "at %.1f km/h", ts_kmh(speed_mps));
	return TS_OK;
}

enum ts_status ts_opt_maxgrade_steady(const struct ts_train *train, const struct ts_phys_opts *phys,
				      double speed_mps, double radius_m,
				      const struct ts_opt_opts *oo, struct ts_maxgrade_result *res,
				      struct ts_err *e)
{
	return grade_steady(train, phys, speed_mps, radius_m, oo, res, e);
}

static enum ts_status eval_grade_start(void *ctx, double g, double *m, struct ts_err *e)
{
	(void)e;
	struct steady *q = ctx;
	m[0] = start_margin(q->train, q->phys, g, q->radius_m, q->accel_mps2, &q->st0);
	return TS_OK;
}

enum ts_status ts_opt_maxgrade_start(const struct ts_train *train, const struct ts_phys_opts *phys,
				     double radius_m, const struct ts_opt_opts *oo,
				     struct ts_maxgrade_result *res, struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	struct steady q = {.train = train, .phys = phys, .radius_m = radius_m, .start = 1,
			   .accel_mps2 = oo->min_start_accel_mps2};
	double g;
	int bound;
	enum ts_status st = grade_search(&q, eval_grade_start, oo, &g, &res->evaluations, &bound, e);
	if (bound < 0)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the train cannot start even on %.0f permille downhill",
				  GRADE_MAX_PERMILLE);
	if (bound > 0)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the train starts even on %.0f permille: no gradient limit below that",
				  GRADE_MAX_PERMILLE);
	if (st)
		return st;
	res->gradient_permille = g;
	res->effort_N = q.st0.effort_N;
	res->resistance_N = q.st0.resistance_N;
	res->start_accel_N = q.st0.accel_N;
	res->start_accel_mps2 = q.st0.accel_mps2;
	res->limited_by = TS_BIND_START;
	struct ts_effort ef;
	ts_phys_effort(train, phys, 0, &ef);
	snprintf(res->where, sizeof res->where,
		 "starting from rest with %.3g m/s2 (effort at rest limited by %s)",
		 q.st0.accel_mps2, ts_limit_name(ef.limit));
	return TS_OK;
}

/* ---- along a route ---- */

struct routeq {
	struct ts_train *base;         /* the locomotives */
	const struct ts_vehicle *wagon;
	const struct ts_route *route;
	struct ts_sim_opts so;
	double max_time_s;
	struct ts_sim *sim;
	struct ts_train *train;        /* the train the sim holds */
	struct ts_sim_result res;
	struct ts_start_check start;
	int ncons, k_run, k_min, k_time, k_start;
};

/* Margin of completing the run (see the file's head).  A failed run gives
 * the share of the route left, which grows as heavier trains fail earlier;
 * a failed start adds its deficit, which grows with the mass, so that no
 * stretch of masses has one flat margin. */
static double run_margin(const struct ts_sim_result *r, double start_m, double end_m)
{
	double left = (end_m - r->failed_at_m) / (end_m - start_m);
	if (r->cannot_start)
		return left + (r->failed_needs_N - r->failed_has_N) / r->failed_has_N;
	if (r->stalled)
		return left > 1e-9 ? left : 1e-9;
	if (isfinite(r->crest_speed_mps))
		return -r->crest_speed_mps / V_REF_MPS;
	return -1;
}

/* The margin of the minimum-speed rule (see the file's head): its two
 * halves meet at 0 where the train just holds V at its lowest point, so
 * the margin is continuous in the load. */
static double min_speed_margin(const struct ts_sim_result *r, const struct ts_sim_opts *so)
{
	double V = so->min_speed_mps, low = r->min_speed_low_mps, m = -1;
	if (isfinite(low))
		m = (V - low) / V;
	if (isfinite(r->min_speed_short.short_N) && r->min_speed_short.has_N > 0) {
		double ms = r->min_speed_short.short_N / r->min_speed_short.has_N;
		if (ms > m)
			m = ms;
	}
	return m;
}

/* Which half of the minimum-speed rule binds: 1 the shortfall below V. */
static int min_speed_short_binds(const struct ts_sim_result *r, const struct ts_sim_opts *so)
{
	if (!isfinite(r->min_speed_short.short_N) || !(r->min_speed_short.has_N > 0))
		return 0;
	double V = so->min_speed_mps, low = r->min_speed_low_mps;
	return !isfinite(low) || r->min_speed_short.short_N / r->min_speed_short.has_N >= (V - low) / V;
}

static enum ts_status eval_load_route(void *ctx, double x_t, double *m, struct ts_err *e)
{
	struct routeq *q = ctx;
	struct ts_train *t;
	enum ts_status st = loaded_train(q->base, q->wagon, x_t * 1000, &t, e);
	if (st)
		return st;
	if (!q->sim)
		st = ts_sim_new(q->route, t, &q->so, &q->sim, e);
	else
		st = ts_sim_set_train(q->sim, t, e);
	ts_train_free(q->train);
	q->train = t;
	if (st)
		return st;
	ts_sim_result_release(&q->res);
	struct ts_err sub;
	ts_err_init(&sub);
	st = ts_sim_run(q->sim, &q->res, &sub);
	if (st && st != TS_ERR_PHYSICS)
		return ts_err_set(e, st, "%s", sub.msg);
	const struct ts_route *rt = q->route;
	m[q->k_run] = run_margin(&q->res, rt->stops[0].at_m, rt->stops[rt->nstops - 1].at_m);
	if (q->k_min >= 0)
		m[q->k_min] = q->res.stalled || q->res.cannot_start ? 1 + m[q->k_run]
							     : min_speed_margin(&q->res, &q->so);
	if (q->k_time >= 0)
		m[q->k_time] = st ? 1 + m[q->k_run]
				   : (q->res.running_time_s - q->max_time_s) / q->max_time_s;
	ts_sim_start_check(q->sim, &q->start);
	m[q->k_start] = (q->start.needs_N - q->start.has_N) / q->start.has_N;
	return TS_OK;
}

static void route_where(const struct routeq *q, int k, char *buf, size_t n)
{
	const struct ts_sim_result *r = &q->res;
	if (k == q->k_start) {
		const struct ts_stop *sp = &q->route->stops[q->start.stop];
		char needs[240];
		ts_start_phrase(needs, sizeof needs, "needs", "has", q->start.resistance_N,
				q->start.accel_mps2, q->start.accel_N, q->start.has_N);
		snprintf(buf, n, "at stop '%s' (%.3f km) on %.1f permille: %s", sp->name,
			 sp->at_m / 1000, q->start.gradient_permille, needs);
	} else if (k == q->k_min && min_speed_short_binds(r, &q->so)) {
		double V = q->so.min_speed_mps;
		char needs[200];
		ts_force_phrase(needs, sizeof needs, "needs", "", "has", r->min_speed_short.needs_N,
				r->min_speed_short.has_N);
		snprintf(buf, n, "below %.1f km/h at %.3f km on %.1f permille (at %.2f km/h): at %.1f "
			 "km/h %s", ts_kmh(V), r->min_speed_short.at_m / 1000,
			 r->min_speed_short.gradient_permille, ts_kmh(r->min_speed_short.v_mps),
			 ts_kmh(r->min_speed_short.speed_mps), needs);
	} else if (k == q->k_min) {
		km_phrase(buf, n, "lowest speed", r->min_speed_low_at_m,
			  r->min_speed_low_gradient_permille);
		size_t l = strlen(buf);
		snprintf(buf + l, n - l, ": %.2f km/h", ts_kmh(r->min_speed_low_mps));
	} else if (k == q->k_time) {
		snprintf(buf, n, "running time %.1f s of at most %.1f s", r->running_time_s,
			 q->max_time_s);
	} else if (isfinite(r->crest_speed_mps)) {
		snprintf(buf, n, "over the crest at %.3f km at %.2f km/h", r->crest_at_m / 1000,
			 ts_kmh(r->crest_speed_mps));
	} else {
		snprintf(buf, n, "over the route");
	}
}

static enum ts_status first_failure(struct routeq *q, struct ts_err *e)
{
	/* the locomotives alone: say why they fail */
	const struct ts_sim_result *r = &q->res;
	if (q->k_start >= 0 && q->start.needs_N > q->start.has_N) {
		const struct ts_stop *sp = &q->route->stops[q->start.stop];
		char needs[240];
		ts_start_phrase(needs, sizeof needs, "need", "have", q->start.resistance_N,
				q->start.accel_mps2, q->start.accel_N, q->start.has_N);
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the locomotives alone cannot start at stop '%s' (%.3f km) on %.1f "
				  "permille: %s; no load can be hauled", sp->name, sp->at_m / 1000,
				  q->start.gradient_permille, needs);
	}
	char needs[200];
	if (r->stalled) {
		ts_force_phrase(needs, sizeof needs, "need", "", "have", r->failed_needs_N,
				r->failed_has_N);
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the locomotives alone stall at %.3f km on %.1f permille: %s; no "
				  "load can be hauled", r->failed_at_m / 1000,
				  r->failed_gradient_permille, needs);
	}
	if (q->k_min >= 0 && min_speed_margin(r, &q->so) > 0 && min_speed_short_binds(r, &q->so)) {
		ts_force_phrase(needs, sizeof needs, "need", "", "have", r->min_speed_short.needs_N,
				r->min_speed_short.has_N);
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the locomotives alone cannot reach the minimum speed of %.1f km/h at "
				  "%.3f km on %.1f permille: at %.1f km/h they %s; no load can be "
				  "hauled", ts_kmh(q->so.min_speed_mps), r->min_speed_short.at_m / 1000,
				  r->min_speed_short.gradient_permille,
				  ts_kmh(r->min_speed_short.speed_mps), needs);
	}
	if (q->k_min >= 0 && r->min_speed_low_mps < q->so.min_speed_mps)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "the locomotives alone fall to %.2f km/h at %.3f km, below the "
				  "minimum speed of %.1f km/h; no load can be hauled",
				  ts_kmh(r->min_speed_low_mps), r->min_speed_low_at_m / 1000,
				  ts_kmh(q->so.min_speed_mps));
	return ts_err_set(e, TS_ERR_PHYSICS,
			  "the locomotives alone need %.1f s, more than the %.1f s allowed; no load "
			  "can be hauled", r->running_time_s, q->max_time_s);
}

#define LOAD_MAX_T 1e6

enum ts_status ts_opt_maxload_route(struct ts_stock *stock, const char *locos, const char *wagon,
				    const struct ts_route *route, const struct ts_sim_opts *so,
				    double max_time_s, const struct ts_opt_opts *oo,
				    struct ts_maxload_result *res, struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	const struct ts_vehicle *w;
	struct ts_train *base;
	enum ts_status st = check_wagon(stock, locos, wagon, &base, &w, e);
	if (st)
		return st;
	struct routeq q;
	memset(&q, 0, sizeof q);
	q.base = base;
	q.wagon = w;
	q.route = route;
	q.so = *so;
	q.so.record = 0;
	q.so.min_speed_measure = 1;
	q.so.find_crests = 1;
	q.max_time_s = max_time_s;
	q.so.min_start_accel_mps2 = load_start_accel(oo, so, base, w);
	q.k_run = q.ncons++;
	q.k_min = so->min_speed_mps > 0 ? q.ncons++ : -1;
	q.k_time = max_time_s > 0 ? q.ncons++ : -1;
	q.k_start = q.ncons++;
	struct search s = {&q, eval_load_route, q.ncons, 0, 0, {0}, 0, e, TS_OK, -INFINITY, INFINITY};

	double m[MAXC];
	double hi = 0, x = 0;
	if ((st = eval_load_route(&q, 0, m, e)))
		goto done;
	s.evals++;
	if (!feasible(m, q.ncons)) {
		st = first_failure(&q, e);
		goto done;
	}
	/* an infeasible upper bound: from what the locomotives could start on
	 * 1 permille, doubled until the run fails */
	hi = q.start.has_N / (so->phys.gravity_mps2 * 1e-3) / 1000 / 8;
	if (hi < 100)
		hi = 100;
	for (;;) {
		if ((st = eval_load_route(&q, hi, m, e)))
			goto done;
		s.evals++;
		if (!feasible(m, q.ncons))
			break;
		if (hi >= LOAD_MAX_T) {
			st = ts_err_set(e, TS_ERR_PHYSICS, "no load limit found up to %.0f t", LOAD_MAX_T);
			goto done;
		}
		hi *= 2;
	}
	s.feas = 0;
	s.infeas = hi;
	if ((st = maximize(&s, 0, hi, hi, oo, &x, e)))
		goto done;
	/* the state of the sim is that of the last evaluation: re-run the answer */
	s.have = 0;
	if (ensure(&s, x)) {
		st = s.st;
		goto done;
	}
	res->mass_kg = x * 1000;
	res->wagon_gross_kg = gross_mass(w);
	res->wagons = (long)floor(res->mass_kg / res->wagon_gross_kg + 1e-9);
	res->evaluations = s.evals;
	int k = binding(&s);
	res->limited_by = k == q.k_start ? TS_BIND_START : k == q.k_min ? TS_BIND_MIN_SPEED
			  : k == q.k_time ? TS_BIND_RUNNING_TIME : TS_BIND_STALL;
	route_where(&q, k, res->where, sizeof res->where);
	res->running_time_s = q.res.running_time_s;
	res->start_effort_N = q.start.has_N;
	res->start_resistance_N = q.start.resistance_N;
	res->start_accel_N = q.start.accel_N;
	res->start_accel_mps2 = q.start.accel_mps2;
	res->min_speed_in_force_m = q.res.min_speed_in_force_m;
	res->nwarnings = q.res.nwarnings;
	memcpy(res->warnings, q.res.warnings, sizeof res->warnings);
	if (res->limited_by == TS_BIND_STALL && isfinite(q.res.crest_speed_mps) &&
	    res->nwarnings < TS_SIM_MAX_WARNINGS)
		snprintf(res->warnings[res->nwarnings++], sizeof res->warnings[0],
			 "at this load the train only just gets over the crest at %.3f km, at %.2f "
			 "km/h%s", q.res.crest_at_m / 1000, ts_kmh(q.res.crest_speed_mps),
			 so->min_speed_mps > 0 ? ", where the minimum-speed rule is not in force"
					       : "; give --min-speed for a load that keeps a speed");
done:
	ts_sim_result_release(&q.res);
	ts_sim_free(q.sim);
	ts_train_free(q.train);
	ts_train_free(q.base); /* after the trains built on it */
	return st;
}

/* ---- a bank ---- */

struct bankq {
	const struct ts_train *train;
	struct ts_sim_opts so;
	double length_m, min_mps;
	struct ts_route route;
	struct ts_piece grad[3], lim[1];
	struct ts_span curve[1];
	struct ts_stop stops[2];
	struct ts_sim_result res;
};

static enum ts_status eval_bank(void *ctx, double g, double *m, struct ts_err *e)
{
	struct bankq *q = ctx;
	double L = q->train->length_m;
	q->grad[1].value = g;
	struct ts_sim *sim;
	enum ts_status st = ts_sim_new(&q->route, q->train, &q->so, &sim, e);
	if (st)
		return st;
	ts_sim_result_release(&q->res);
	struct ts_err sub;
	ts_err_init(&sub);
	st = ts_sim_run(sim, &q->res, &sub);
	ts_sim_free(sim);
	if (st && st != TS_ERR_PHYSICS)
		return ts_err_set(e, st, "%s", sub.msg);
	if (q->res.stalled)
		m[0] = 1 + run_margin(&q->res, L, q->stops[1].at_m);
	else
		m[0] = (q->min_mps - q->res.lowest_speed_mps) / q->min_mps;
	return TS_OK;
}

enum ts_status ts_opt_maxgrade_bank(const struct ts_train *train, const struct ts_sim_opts *so,
				    double length_m, double radius_m, double entry_mps,
				    double min_mps, const struct ts_opt_opts *oo,
				    struct ts_maxgrade_result *res, struct ts_err *e)
{
	memset(res, 0, sizeof *res);
	if (!(entry_mps >= min_mps))
		return ts_err_set(e, TS_ERR_INPUT,
				  "the entry speed %.1f km/h is below the minimum speed %.1f km/h",
				  ts_kmh(entry_mps), ts_kmh(min_mps));
	if (entry_mps > train->max_speed_mps * (1 + 1e-12))
		return ts_err_set(e, TS_ERR_INPUT,
				  "the entry speed %.1f km/h is above the train's maximum %.1f km/h",
				  ts_kmh(entry_mps), ts_kmh(train->max_speed_mps));
	struct bankq q;
	memset(&q, 0, sizeof q);
	q.train = train;
	q.so = *so;
	q.so.record = 0;
	q.so.entry_speed_mps = entry_mps;
	q.so.open_end = 1;
	q.so.min_speed_mps = 0;
	q.so.find_crests = 1;
	q.length_m = length_m;
	q.min_mps = min_mps;
	/* level track under the train, the bank, level again until the rear is over the top */
	double L = train->length_m;
	q.grad[0] = (struct ts_piece){0, 0};
	q.grad[1] = (struct ts_piece){L, 0};
	q.grad[2] = (struct ts_piece){L + length_m, 0};
	q.lim[0] = (struct ts_piece){0, ts_mps(600)};
	q.stops[0] = (struct ts_stop){L, 0, "foot"};
	q.stops[1] = (struct ts_stop){L + length_m + L, 0, "top"};
	snprintf(q.route.name, sizeof q.route.name, "bank of %.0f m", length_m);
	q.route.length_m = q.stops[1].at_m;
	q.route.ngradients = 3;
	q.route.gradients = q.grad;
	q.route.nlimits = 1;
	q.route.limits = q.lim;
	q.route.nstops = 2;
	q.route.stops = q.stops;
	if (isfinite(radius_m) && radius_m > 0) {
		/* the curve lies on the bank, from its foot to its top */
		q.curve[0] = (struct ts_span){L, L + length_m, radius_m, 0};
		q.route.ncurves = 1;
		q.route.curves = q.curve;
	}
	struct search s = {&q, eval_bank, 1, 0, 0, {0}, 0, e, TS_OK, -INFINITY, INFINITY};

	/* bounds: what the train holds at the minimum speed (feasible for any
	 * length) up to that plus the kinetic energy spent over the bank */
	struct ts_maxgrade_result hold;
	struct ts_opt_opts quick = *oo;
	enum ts_status st = grade_steady(train, &so->phys, min_mps, radius_m, &quick, &hold, e);
	if (st)
		return st;
	double g = so->phys.gravity_mps2;
	double lo = hold.gradient_permille;
	double hi = lo + 1000 * train->eff_mass_kg * (entry_mps * entry_mps - min_mps * min_mps) /
				 (2 * g * train->mass_kg * length_m) + 1;
	double m[MAXC];
	for (;;) {
		if ((st = eval_bank(&q, hi, m, e)))
			goto done;
		s.evals++;
		if (!(m[0] <= 0) || hi >= GRADE_MAX_PERMILLE)
			break;
		hi = hi * 2 > GRADE_MAX_PERMILLE ? GRADE_MAX_PERMILLE : hi * 2;
	}
	if (m[0] <= 0) {
		st = ts_err_set(e, TS_ERR_PHYSICS, "the train climbs even %.0f permille",
				GRADE_MAX_PERMILLE);
		goto done;
	}
	double gmax;
	s.infeas = hi;
	if ((st = maximize(&s, lo - 1, hi, hi, oo, &gmax, e)))
		goto done;
	s.have = 0;
	if (ensure(&s, gmax)) {
		st = s.st;
		goto done;
	}
	res->gradient_permille = gmax;
	res->evaluations = s.evals;
	res->lowest_speed_mps = q.res.lowest_speed_mps;
	res->limited_by = TS_BIND_MIN_SPEED;
	snprintf(res->where, sizeof res->where,
		 "lowest speed %.2f km/h with the head %.0f m past the foot of the %.0f m bank",
		 ts_kmh(q.res.lowest_speed_mps),
		 q.res.lowest_speed_at_m - L, length_m);
done:
	ts_sim_result_release(&q.res);
	return st;
}

/* ---- load tables ---- */

/* A list of @n values, each finite and within [@lo, @hi] (@lo excluded
 * when @open_lo), no two equal. */
static enum ts_status check_list(const char *what, const double *x, size_t n, double lo, double hi,
				 int open_lo, double shown, const char *unit, struct ts_err *e)
{
	if (n < 1 || n > TS_OPT_TABLE_MAX)
		return ts_err_set(e, TS_ERR_INPUT, "a table needs 1 to %d %ss, not %zu",
				  TS_OPT_TABLE_MAX, what, n);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(x[i]) || x[i] > hi || x[i] < lo || (open_lo && x[i] == lo))
			return ts_err_set(e, TS_ERR_INPUT, "%s %zu of the table (%g %s) is out of range",
					  what, i + 1, x[i] * shown, unit);
		for (size_t k = 0; k < i; k++)
			if (x[k] == x[i])
				return ts_err_set(e, TS_ERR_INPUT, "%s %g %s is in the table twice", what,
						  x[i] * shown, unit);
	}
	return TS_OK;
}

/* A sentence into a fixed buffer, cut to fit. */
static void copy_phrase(char *dst, size_t n, const char *src)
{
	size_t l = strlen(src);
	if (l >= n)
		l = n - 1;
	memcpy(dst, src, l);
	dst[l] = 0;
}

static double *copy_list(const double *x, size_t n)
{
	double *c = malloc(n * sizeof *c);
	if (c)
		memcpy(c, x, n * sizeof *c);
	return c;
}

void ts_opt_maxload_table_release(struct ts_maxload_table *t)
{
	free(t->locos);
	free(t->wagon);
	free(t->gradients_permille);
	free(t->speeds_mps);
	free(t->cells);
	memset(t, 0, sizeof *t);
	t->radius_m = INFINITY;
}

/* A cell the locomotives alone cannot run: their own forces and the reason. */
/* A cell where the locomotives alone cannot hold the speed, or cannot start
 * (limited_by TS_BIND_START): ts_opt_maxload_steady left their effort,
 * resistance and limit in the cell; the reason goes into where. */
static void no_load_cell(const char *reason, struct ts_maxload_cell *c)
{
	c->hauls = 0;
	c->res.mass_kg = c->res.wagon_gross_kg = 0;
	c->res.wagons = 0;
	copy_phrase(c->res.where, sizeof c->res.where, reason);
}

enum ts_status ts_opt_maxload_table(struct ts_stock *stock, const char *locos, const char *wagon,
				    const struct ts_phys_opts *phys,
				    const double *gradients_permille, size_t ngradients,
				    const double *speeds_mps, size_t nspeeds, double radius_m,
				    const struct ts_opt_opts *oo, struct ts_maxload_table *t,
				    struct ts_err *e)
{
	memset(t, 0, sizeof *t);
	t->radius_m = radius_m;
	t->start = oo->start;
	enum ts_status st = check_list("gradient", gradients_permille, ngradients,
				       -GRADE_MAX_PERMILLE, GRADE_MAX_PERMILLE, 0, 1, "permille", e);
	if (!st)
		st = check_list("speed", speeds_mps, nspeeds, 0, INFINITY, 1, TS_KMH_PER_MPS, "km/h", e);
	const struct ts_vehicle *w;
	struct ts_train *base = NULL;
	if (!st)
		st = check_wagon(stock, locos, wagon, &base, &w, e);
	if (st) {
		ts_train_free(base);
		return st;
	}
	t->locos = strdup(locos);
	t->wagon = strdup(wagon);
	t->gradients_permille = copy_list(gradients_permille, ngradients);
	t->speeds_mps = copy_list(speeds_mps, nspeeds);
	t->cells = calloc(ngradients * nspeeds, sizeof *t->cells);
	if (!t->locos || !t->wagon || !t->gradients_permille || !t->speeds_mps || !t->cells) {
		ts_opt_maxload_table_release(t);
		ts_train_free(base);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	t->ngradients = ngradients;
	t->nspeeds = nspeeds;
	t->wagon_gross_kg = gross_mass(w);
	for (size_t i = 0; i < ngradients; i++) {
		for (size_t j = 0; j < nspeeds; j++) {
			struct ts_maxload_cell *c = &t->cells[i * nspeeds + j];
			c->gradient_permille = gradients_permille[i];
			c->speed_mps = speeds_mps[j];
			struct ts_err sub;
			ts_err_init(&sub);
			st = steady_answer(base, w, phys, c->speed_mps, c->gradient_permille,
					   radius_m, oo, &c->res, &sub);
			if (!st)
				c->hauls = 1;
			else if (st == TS_ERR_PHYSICS)
				no_load_cell(sub.msg, c), st = TS_OK;
			else
				ts_err_set(e, st, "%s", sub.msg);
			if (st) {
				ts_opt_maxload_table_release(t);
				ts_train_free(base);
				return st;
			}
			t->evaluations += c->res.evaluations;
		}
	}
	ts_train_free(base);
	return TS_OK;
}

void ts_opt_maxgrade_table_release(struct ts_maxgrade_table *t)
{
	free(t->train);
	free(t->cells);
	memset(t, 0, sizeof *t);
	t->radius_m = INFINITY;
}

enum ts_status ts_opt_maxgrade_table(const struct ts_train *train, const struct ts_phys_opts *phys,
				     const double *speeds_mps, size_t nspeeds, double radius_m,
				     const struct ts_opt_opts *oo, struct ts_maxgrade_table *t,
				     struct ts_err *e)
{
	memset(t, 0, sizeof *t);
	t->radius_m = radius_m;
	enum ts_status st =
		check_list("speed", speeds_mps, nspeeds, 0, INFINITY, 1, TS_KMH_PER_MPS, "km/h", e);
	if (st)
		return st;
	t->train = strdup(train->spec);
	t->cells = calloc(nspeeds, sizeof *t->cells);
	if (!t->train || !t->cells) {
		ts_opt_maxgrade_table_release(t);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	t->nspeeds = nspeeds;
	t->mass_kg = train->mass_kg;
	for (size_t j = 0; j < nspeeds; j++) {
		struct ts_maxgrade_cell *c = &t->cells[j];
		c->speed_mps = speeds_mps[j];
		struct ts_err sub;
		ts_err_init(&sub);
		st = ts_opt_maxgrade_steady(train, phys, c->speed_mps, radius_m, oo, &c->res, &sub);
		if (st == TS_ERR_PHYSICS) {
			memset(&c->res, 0, sizeof c->res);
			copy_phrase(c->res.where, sizeof c->res.where, sub.msg);
		} else if (st) {
			ts_err_set(e, st, "%s", sub.msg);
			ts_opt_maxgrade_table_release(t);
			return st;
		} else {
			c->found = 1;
		}
		t->evaluations += c->res.evaluations;
	}
	return TS_OK;
}
