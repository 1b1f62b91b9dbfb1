/* opt_eco.c - energy-efficient driving of one section with slack: two
 * heuristics, then COBYLA from the better of them, each drive a simulation.
 *
 * A drive of the section [s0, s1] is the optimal-control structure: full
 * effort, cruise at v_c under the ceiling, coast from s_c, brake.  Its
 * running time T and input energy E come from the simulator
 * (ts_sim_run_section); without slack (T_sched <= T_min + 0.5 s) the
 * section is driven in minimum time.  Otherwise, with v_hi the section's
 * highest speed (the train's and the limits') and v_lo = 0.2 v_hi:
 *
 *   linear   every speed ceiling scaled by k: the smallest k in [0.05, 1]
 *            with T <= T_sched (bisection)
 *   mareco   cruise at v_c, coast to v_c/2 and brake at b to the stop:
 *            s_c = s1 - (x_coast(v_c -> v_c/2) + v_c^2 / (8 b)), with the
 *            level-track coasting distance
 *              x_coast(v -> u) = int_u^v m_eff w dw / W(w)
 *            (3-point Gauss-Legendre on 8 pieces); the lowest v_c in
 *            [v_lo, v_hi] with T <= T_sched (bisection)
 *   COBYLA   over p in [0, 1]^2, v_c = v_lo + p_0 (v_hi - v_lo),
 *            s_c = s0 + p_1 (s1 - s0):
 *              minimise E(p) / E_min
 *              subject to (T(p) - (T_sched - 0.01 s)) / T_sched <= 0
 *            from the better heuristic; a drive the simulator cannot run
 *            scores 1 on both.  An answer late by a hair is mended by
 *            bisecting the cruise speed up.
 *
 * The answer is the drive of least energy on time among the three, where
 * it takes less than the minimum-time drive, which it is otherwise. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "opt_cobyla.h"
#include "trainsim/opt.h"

struct eco {
	struct ts_sim *sim;
	size_t i;
	double scheduled_s, e_min_J;
	double v_lo, v_hi, s0, s1;
	int evals;
	struct ts_err *e;
	enum ts_status st;
	/* the last evaluation */
	int have;
	double p[2], T, E;
	int ok;
	char why[sizeof ((struct ts_err *)0)->msg]; /* why the last failed run failed */
	struct ts_advice adv[2]; /* the advice of the last drive_from */
};

static enum ts_status drive_once(struct eco *q, const struct ts_drive *d, double *T, double *E,
				 int *ok)
{
	struct ts_section_result r;
	struct ts_err sub;
	ts_err_init(&sub);
	q->evals++;
	enum ts_status st = ts_sim_run_section(q->sim, q->i, d, &r, &sub);
	*ok = st == TS_OK;
	*T = r.running_time_s;
	*E = r.energy_input_J;
	if (st)
		snprintf(q->why, sizeof q->why, "%s", sub.msg);
	if (st && st != TS_ERR_PHYSICS)
		return ts_err_set(q->e, st, "%s", sub.msg);
	return TS_OK;
}

/* Level-track coasting distance from v down to u: int_u^v m_eff w dw / W(w). */
static double coast_distance(const struct ts_train *t, double g, double v, double u)
{
	const double *gx = ts_gl3_x, *gw = ts_gl3_w; /* internal.h */
	struct ts_davis d = ts_phys_train_davis(t, g);
	double sum = 0;
	for (int k = 0; k < 8; k++) {
		double a = u + (v - u) * k / 8, h = (v - u) / 8;
		for (int j = 0; j < 3; j++) {
			double w = a + h / 2 * (1 + gx[j]);
			double W = ts_phys_davis_N(&d, w);
			sum += gw[j] * h / 2 * t->eff_mass_kg * w / (W > 1 ? W : 1);
		}
	}
	return sum;
}

/* The drive of @p as advice: power up to v_c and hold it until s_c, then
 * coast (the speed free to rise to the ceiling downhill) and brake. */
static void drive_from(struct eco *q, const double *p, struct ts_drive *d)
{
	*d = (struct ts_drive)TS_DRIVE_INIT;
	double vc = q->v_lo + p[0] * (q->v_hi - q->v_lo), sc = q->s0 + p[1] * (q->s1 - q->s0);
	q->adv[0] = (struct ts_advice){q->s0, sc, TS_ACT_POWER, vc};
	q->adv[1] = (struct ts_advice){sc, q->s1, TS_ACT_COAST, 0};
	d->nadvice = 0;
	if (sc > q->s0)
		q->adv[d->nadvice++] = q->adv[0];
	if (sc < q->s1)
		q->adv[d->nadvice++] = q->adv[1];
	d->advice = q->adv;
	d->cruise_mps = vc;
	d->coast_from_m = sc;
}

static int eco_eval(struct eco *q, const double *p)
{
	if (q->have && p[0] == q->p[0] && p[1] == q->p[1])
		return 0;
	struct ts_drive d;
	drive_from(q, p, &d);
	enum ts_status st = drive_once(q, &d, &q->T, &q->E, &q->ok);
	if (st) {
		q->st = st;
		q->have = 0;
		return -1;
	}
	q->have = 1;
	q->p[0] = p[0];
	q->p[1] = p[1];
	return 0;
}

static int eco_objective(const double *p, double *value, void *data)
{
	struct eco *q = data;
	if (eco_eval(q, p))
		return -1;
	*value = q->ok ? q->E / q->e_min_J : 1;
	return 0;
}

#define ECO_MARGIN_S 0.01

static int eco_constraint(const double *p, double *value, void *data)
{
	struct eco *q = data;
	if (eco_eval(q, p))
		return -1;
	/* a hundredth of a second inside the schedule: COBYLA ends on the
	 * constraint's boundary, a few milliseconds either side of it */
	*value = q->ok ? (q->T - (q->scheduled_s - ECO_MARGIN_S)) / q->scheduled_s : 1;
	return 0;
}

/* The two heuristics: one parameter x, bisected for the smallest x whose
 * drive keeps the schedule. */
struct heuristic {
	struct eco *q;
	const struct ts_train *train;
	double decel_mps2;
};

static void linear_drive(const struct heuristic *h, double k, struct ts_drive *d)
{
	(void)h;
	*d = (struct ts_drive)TS_DRIVE_INIT;
	d->ceiling_scale = k;
}

static void mareco_drive(const struct heuristic *h, double vc, struct ts_drive *d)
{
	*d = (struct ts_drive)TS_DRIVE_INIT;
	d->cruise_mps = vc;
	/* 9.81 m/s2: the heuristic's own estimate of where to coast, on level track */
	double dist = coast_distance(h->train, 9.81, vc, vc / 2) + vc * vc / 8 / h->decel_mps2;
	d->coast_from_m = h->q->s1 - dist > h->q->s0 ? h->q->s1 - dist : h->q->s0;
}

static enum ts_status bisect_on_time(const struct heuristic *h,
				     void (*make)(const struct heuristic *, double, struct ts_drive *),
				     double lo, double hi, double tol, struct ts_drive *best,
				     double *best_s, double *best_J)
{
	struct eco *q = h->q;
	for (int it = 0; it < 40 && hi - lo > tol; it++) {
		struct ts_drive d;
		double x = (lo + hi) / 2, T, E;
		int ok;
		make(h, x, &d);
		enum ts_status st = drive_once(q, &d, &T, &E, &ok);
		if (st)
			return st;
		if (ok && T <= q->scheduled_s) {
			hi = x;
			*best = d;
			*best_s = T;
			*best_J = E;
			if (q->scheduled_s - T < 0.05)
				break;
		} else {
			lo = x;
		}
	}
	return TS_OK;
}

/* (3) of ts_opt_eco_section: COBYLA over p = (cruise speed, coasting
 * point) from the better heuristic of @out; the answer into @p, simulated
 * again, so that @q holds its run. */
static enum ts_status cobyla_drive(struct eco *q, const struct ts_eco_section *out,
				   const struct ts_opt_opts *oo, double p[2])
{
	struct ts_err *e = q->e;
	double scheduled_s = q->scheduled_s;
	/* (quiet comparisons: a baseline without an answer is NAN) */
	const struct ts_drive *start = !isnan(out->energy_mareco_J) &&
						       !(isgreater(out->energy_mareco_J,
								   out->energy_linear_J)) &&
						       out->mareco.cruise_mps > 0
					       ? &out->mareco
					       : NULL;
	p[0] = p[1] = 1;
	if (start) {
		p[0] = (start->cruise_mps - q->v_lo) / (q->v_hi - q->v_lo);
		p[1] = (start->coast_from_m - q->s0) / (q->s1 - q->s0);
	} else if (out->linear.ceiling_scale < 1) {
		/* no coasting, cruise at the scaled top speed */
		p[0] = (out->linear.ceiling_scale * q->v_hi - q->v_lo) / (q->v_hi - q->v_lo);
		p[1] = 1;
	}
	for (int k = 0; k < 2; k++)
		p[k] = p[k] < 0 ? 0 : p[k] > 1 ? 1 : p[k];
	struct ts_cobyla cp = {.n = 2, .lo = 0, .hi = 1, .objective = eco_objective,
			       .objective_data = q, .ncons = 1, .cons = {eco_constraint},
			       .cons_data = {q}, .rules = TS_COBYLA_XTOL_ABS | TS_COBYLA_FTOL_REL,
			       .xtol_abs = 1e-5, .ftol_rel = 1e-6,
			       .max_evals = oo->max_evals < 200 ? oo->max_evals : 200,
			       .initial_step = 0.05};
	double f;
	int rc;
	enum ts_cobyla_end end = ts_cobyla_run(&cp, p, &f, &rc);
	if (end == TS_COBYLA_NOMEM)
		return ts_err_set(e, TS_ERR_NOMEM, "NLopt: cannot create the optimizer");
	if (end == TS_COBYLA_SETUP)
		return ts_err_set(e, TS_ERR_SOLVER,
				  "NLopt: COBYLA rejected the eco-driving problem (code %d)", rc);
	if (end == TS_COBYLA_STOPPED && q->st)
		return q->st;
	if (end != TS_COBYLA_DONE)
		return ts_err_set(e, TS_ERR_SOLVER, "NLopt: COBYLA failed on eco driving (code %d)",
				  rc);
	/* the answer, simulated again and checked: on time, and better */
	q->have = 0;
	if (eco_eval(q, p))
		return q->st;
	if (q->ok && q->T > scheduled_s && p[0] < 1) {
		/* still late by a hair: the lowest faster cruise on time (bisection) */
		double lo = p[0], hi = 1, pk[2] = {1, p[1]};
		for (int it = 0; it < 40 && hi - lo > 1e-7; it++) {
			pk[0] = (lo + hi) / 2;
			if (eco_eval(q, pk))
				return q->st;
			if (q->ok && q->T <= scheduled_s)
				hi = pk[0];
			else
				lo = pk[0];
		}
		p[0] = hi;
		q->have = 0;
		if (eco_eval(q, p))
			return q->st;
	}
	return TS_OK;
}

void ts_eco_section_release(struct ts_eco_section *s)
{
	free(s->advice);
	memset(s, 0, sizeof *s);
}

/* The advice of @d copied into @out, its eco drive pointing at the copy. */
static enum ts_status keep_advice(struct ts_eco_section *out, const struct ts_drive *d,
				  struct ts_err *e)
{
	free(out->advice);
	out->advice = NULL;
	out->nadvice = 0;
	out->eco = *d;
	if (!d->nadvice)
		return TS_OK;
	out->advice = malloc(d->nadvice * sizeof *out->advice);
	if (!out->advice)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory for the driver advice");
	memcpy(out->advice, d->advice, d->nadvice * sizeof *out->advice);
	out->nadvice = d->nadvice;
	out->eco.advice = out->advice;
	return TS_OK;
}

enum ts_status ts_opt_eco_section(struct ts_sim *sim, const struct ts_route *route,
				  const struct ts_train *train, size_t i, double scheduled_s,
				  const struct ts_opt_opts *oo, struct ts_eco_section *out,
				  struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	struct eco q;
	memset(&q, 0, sizeof q);
	q.sim = sim;
	q.i = i;
	q.scheduled_s = scheduled_s;
	q.e = e;
	q.s0 = route->stops[i].at_m;
	q.s1 = route->stops[i + 1].at_m;
	out->scheduled_s = scheduled_s;
	int ok;
	enum ts_status st = drive_once(&q, NULL, &out->minimum_s, &out->energy_minimum_J, &ok);
	if (st)
		return st;
	if (!ok)
		return ts_err_set(e, TS_ERR_PHYSICS, "%s", q.why);
	q.e_min_J = out->energy_minimum_J;
	struct ts_drive fastest = TS_DRIVE_INIT;
	out->eco = out->linear = out->mareco = fastest;
	out->eco_s = out->minimum_s;
	out->energy_eco_J = out->energy_minimum_J;
	out->eco_method = "minimum";
	if (!(scheduled_s > out->minimum_s + 0.5)) {
		/* no slack: every way is the minimum-time drive */
		out->linear_s = out->mareco_s = out->optimal_s = out->minimum_s;
		out->energy_linear_J = out->energy_mareco_J = out->energy_optimal_J =
			out->energy_minimum_J;
		out->evaluations = q.evals;
		return TS_OK;
	}
	/* the section's highest speed */
	q.v_hi = train->max_speed_mps;
	double vtop = 0;
	for (size_t k = 0; k < route->nlimits; k++) {
		double a = route->limits[k].from_m;
		double b = k + 1 < route->nlimits ? route->limits[k + 1].from_m : INFINITY;
		if (b > q.s0 && a < q.s1 && route->limits[k].value > vtop)
			vtop = route->limits[k].value;
	}
	if (vtop < q.v_hi)
		q.v_hi = vtop;
	q.v_lo = 0.2 * q.v_hi;

	/* the baselines, NAN where none of its kind is on time */
	out->linear_s = out->energy_linear_J = NAN;
	out->mareco_s = out->energy_mareco_J = NAN;
	out->optimal_s = out->energy_optimal_J = NAN;
	/* (1) linear margin: speeds scaled by k, the smallest k on time */
	struct heuristic h = {&q, train, 0};
	if ((st = bisect_on_time(&h, linear_drive, 0.05, 1, 1e-6, &out->linear, &out->linear_s,
				 &out->energy_linear_J)))
		return st;
	if (isnan(out->linear_s))
		out->linear_why = "no scaling of the speeds arrives on time";
	/* (2) cruise, then coast to half the cruise speed before the final
	 * braking (distance from the level-track coasting curve); the lowest
	 * cruise speed on time */
	h.decel_mps2 = train->brake_decel_mps2 > 0 ? train->brake_decel_mps2
						   : train->brake_force_N / train->eff_mass_kg;
	if ((st = bisect_on_time(&h, mareco_drive, q.v_lo, q.v_hi, 1e-4, &out->mareco,
				 &out->mareco_s, &out->energy_mareco_J)))
		return st;
	if (isnan(out->mareco_s))
		out->mareco_why = "no cruise speed with its coasting point arrives on time";
	/* (3) the optimal drive */
	double p[2];
	if ((st = cobyla_drive(&q, out, oo, p)))
		return st;
	struct ts_drive nd;
	drive_from(&q, p, &nd);
	if (q.ok && q.T <= scheduled_s) {
		out->optimal_s = q.T;
		out->energy_optimal_J = q.E;
	} else {
		out->optimal_why = "no drive found on time";
	}
	struct {
		const char *name;
		double T, E;
		const struct ts_drive *d;
	} cand[3] = {{"optimal", out->optimal_s, out->energy_optimal_J, &nd},
		     {"linear", out->linear_s, out->energy_linear_J, &out->linear},
		     {"mareco", out->mareco_s, out->energy_mareco_J, &out->mareco}};
	for (int k = 0; k < 3; k++)
		if (!isnan(cand[k].T) && cand[k].T <= scheduled_s && cand[k].E < out->energy_eco_J) {
			out->eco_method = cand[k].name;
			out->energy_eco_J = cand[k].E;
			out->eco_s = cand[k].T;
			if ((st = keep_advice(out, cand[k].d, e)))
				return st;
		}
	out->evaluations = q.evals;
	return TS_OK;
}
