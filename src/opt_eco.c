/* opt_eco.c - energy-efficient driving of one section with slack: the
 * optimal drive of the model (opt_dp.c) replayed as driver advice, beside
 * two reported baselines, each drive a simulation.
 *
 * The section [s0, s1] is driven from rest to rest; its running time T and
 * input energy E (traction work / eta + P_aux T - eta_regen W_elec) come
 * from the simulator (ts_sim_run_section); without slack (T_sched <= T_min
 * + 0.5 s) it is driven in minimum time.  Otherwise, with v_hi the
 * section's highest speed (the train's and the limits') and v_lo = 0.2 v_hi:
 *
 *   optimal  minimise E subject to T <= T_sched: the optimal control is
 *            full effort, holding a speed, coasting and braking (partial,
 *            with the electric brake, where its limit makes it pay), found
 *            by dynamic programming over distance and speed with a
 *            multiplier on time (opt_dp.c).  Its advice (stretches of
 *            power, hold, coast, brake) is driven by the simulator, and the
 *            one continuous knob left, the last point where traction ends
 *            (or, without one, the speeds held, scaled), is bisected until
 *            the simulated drive arrives within ECO_WINDOW_S before the
 *            schedule; the programme is aimed again (at most three times)
 *            where no knob setting is on time.  A drive with no cost of time
 *            left (multiplier 0) arrives early, as the optimum does.
 *   linear   every speed ceiling scaled by k: the smallest k in [0.05, 1]
 *            with T <= T_sched (bisection)
 *   mareco   cruise at v_c, coast to v_c/2 and brake at b to the stop:
 *            s_c = s1 - (x_coast(v_c -> v_c/2) + v_c^2 / (8 b)), with the
 *            level-track coasting distance
 *              x_coast(v -> u) = int_u^v m_eff w dw / W(w)
 *            (3-point Gauss-Legendre on 8 pieces); the lowest v_c in
 *            [v_lo, v_hi] with T <= T_sched (bisection); its coasting is
 *            capped at v_c (the heuristic's own rule)
 *
 * A baseline with no drive on time is NAN with the reason.  The answer is
 * the drive of least energy on time among the three, where it takes less
 * than the minimum-time drive, which it is otherwise. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "trainsim/opt.h"

struct eco {
	struct ts_sim *sim;
	size_t i;
	double scheduled_s;
	double v_lo, v_hi, s0, s1;
	int evals;
	struct ts_err *e;
	char why[sizeof ((struct ts_err *)0)->msg]; /* why the last failed run failed */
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

/* ---- (3) the optimal drive ---- */

/* The advice of the dynamic programme, tuned to the schedule and polished
 * by continuous knobs the grid does not have: k, every power and hold
 * speed scaled by 1 + k (the ceiling still caps them), which runs the train
 * faster the larger it is; and two moves (m), of the last point where
 * traction gives way to coasting or braking, and of the last point after
 * it where coasting gives way to braking (the coasting and braking points
 * before the stop, free of the grid's steps). */
struct tune {
	struct eco *q;
	const struct ts_advice *base;
	size_t n;
	struct ts_advice *adv; /* [n]: the tuned copy */
	size_t bnd[2];         /* boundaries: between base[b] and base[b + 1]; n: none */
	double mv[2];          /* their moves (m) */
	double k;              /* the speed knob of the last drive */
	double T_start;        /* tune_to_schedule: the time at its first knob (NAN: failed) */
	double T, E;
	int ok;
};

#define ECO_KNOB_MAX 0.1 /* k in [-0.1, 0.1] */

static int traction(enum ts_action a)
{
	return a == TS_ACT_POWER || a == TS_ACT_HOLD;
}

static void tune_setup(struct tune *t)
{
	t->bnd[0] = t->bnd[1] = t->n;
	t->mv[0] = t->mv[1] = 0;
	for (size_t k = 0; k + 1 < t->n; k++)
		if (traction(t->base[k].action) && !traction(t->base[k + 1].action))
			t->bnd[0] = k;
	for (size_t k = t->bnd[0] + 1; k + 1 < t->n; k++)
		if (t->base[k].action == TS_ACT_COAST && t->base[k + 1].action == TS_ACT_BRAKE)
			t->bnd[1] = k;
}

/* The drive at knob @k with the moves t->mv, simulated: t->T, t->E, t->ok.
 * A move keeps a metre of each stretch beside it. */
static enum ts_status tune_at(struct tune *t, double k)
{
	memcpy(t->adv, t->base, t->n * sizeof *t->adv);
	t->k = k;
	for (size_t j = 0; j < t->n; j++)
		if (traction(t->adv[j].action))
			t->adv[j].speed_mps *= 1 + k;
	for (int j = 0; j < 2; j++) {
		size_t b = t->bnd[j];
		if (b >= t->n)
			continue;
		double x = t->adv[b].to_m + t->mv[j];
		x = fmax(x, t->adv[b].from_m + 1);
		x = fmin(x, t->adv[b + 1].to_m - 1);
		if (x > t->adv[b].from_m && x < t->adv[b + 1].to_m)
			t->adv[b].to_m = t->adv[b + 1].from_m = x;
	}
	struct ts_drive d = TS_DRIVE_INIT;
	d.nadvice = t->n;
	d.advice = t->adv;
	return drive_once(t->q, &d, &t->T, &t->E, &t->ok);
}

/* Is the tuned drive on time: within [T_sched - ECO_WINDOW_S, T_sched]? */
#define ECO_WINDOW_S 0.01
#define ECO_ROUNDS 4

/* The knob k that puts the drive on time, from @k0, by bisection (T falls
 * as k grows; a failed drive, stopping short of the stop, counts as late);
 * @early_ok: a drive on time at k0 is taken as it is. */
static enum ts_status tune_to_schedule(struct tune *t, double k0, int early_ok)
{
	double sched = t->q->scheduled_s;
	enum ts_status st = tune_at(t, k0);
	if (st)
		return st;
	t->T_start = t->ok ? t->T : NAN;
	int late = !t->ok || t->T > sched;
	if (!late && (early_ok || t->T >= sched - ECO_WINDOW_S))
		return TS_OK;
	double lo = late ? k0 : -ECO_KNOB_MAX, hi = late ? ECO_KNOB_MAX : k0;
	if (late && (st = tune_at(t, hi)))
		return st;
	if (late && (!t->ok || t->T > sched))
		return TS_OK; /* no setting is on time: the caller's fallback */
	double best = hi;
	for (int it = 0; it < 50 && hi - lo > 1e-9; it++) {
		double mid = (lo + hi) / 2;
		if ((st = tune_at(t, mid)))
			return st;
		if (t->ok && t->T <= sched) {
			hi = mid;
			best = mid;
			if (t->T >= sched - ECO_WINDOW_S)
				return TS_OK;
		} else {
			lo = mid;
		}
	}
	return tune_at(t, best);
}

/* The knob that puts the drive with the moves t->mv on time, from @k0:
 * regula falsi on T(k) - (T_sched - ECO_WINDOW_S / 2), T smooth in k, then
 * bisection where it does not settle. */
static enum ts_status retime(struct tune *t, double k0)
{
	double sched = t->q->scheduled_s, aim = sched - ECO_WINDOW_S / 2;
	enum ts_status st = tune_at(t, k0);
	if (st || (t->ok && t->T <= sched && t->T >= sched - ECO_WINDOW_S))
		return st;
	if (t->ok) {
		double ka = k0, fa = t->T - aim, kb = k0 + (fa > 0 ? 0.002 : -0.002);
		for (int it = 0; it < 8; it++) {
			if ((st = tune_at(t, kb)))
				return st;
			if (!t->ok || fabs(kb) > ECO_KNOB_MAX)
				break;
			double fb = t->T - aim;
			if (t->T <= sched && t->T >= sched - ECO_WINDOW_S)
				return TS_OK;
			if (fb == fa)
				break;
			double kc = kb - fb * (kb - ka) / (fb - fa);
			ka = kb;
			fa = fb;
			kb = kc;
		}
	}
	return tune_to_schedule(t, k0, 0);
}

/* The polish: each move in turn, twice, the braking point first (a
 * braking stretch begun too early for the coasting point leaves the train
 * crawling to the stop, which no coasting point mends), by golden-section
 * search over ECO_POLISH_M either side, ECO_POLISH_STEPS steps, each drive
 * retimed to the schedule; the best drive on time kept, simulated again
 * into t. */
#define ECO_POLISH_M 400.0
#define ECO_POLISH_STEPS 12

struct best {
	double E, mv[2], k;
};

/* The energy at move @x of boundary @j, retimed (INFINITY where none is on
 * time), into *@E_J; the best so far in @b. */
static enum ts_status polish_at(struct tune *t, int j, double x, struct best *b, double *E_J)
{
	t->mv[j] = x;
	enum ts_status st = retime(t, b->k);
	if (st)
		return st;
	*E_J = t->ok && t->T <= t->q->scheduled_s ? t->E : INFINITY;
	if (*E_J < b->E) {
		b->E = *E_J;
		b->mv[0] = t->mv[0];
		b->mv[1] = t->mv[1];
		b->k = t->k;
	}
	return TS_OK;
}

static enum ts_status golden(struct tune *t, int j, struct best *b)
{
	const double r = 0.6180339887498949; /* (sqrt 5 - 1) / 2 */
	double lo = b->mv[j] - ECO_POLISH_M, hi = b->mv[j] + ECO_POLISH_M;
	double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), E1, E2;
	t->mv[0] = b->mv[0];
	t->mv[1] = b->mv[1];
	enum ts_status st;
	if ((st = polish_at(t, j, x1, b, &E1)) || (st = polish_at(t, j, x2, b, &E2)))
		return st;
	for (int it = 0; it < ECO_POLISH_STEPS && !st; it++) {
		if (E1 <= E2) {
			hi = x2;
			x2 = x1;
			E2 = E1;
			x1 = hi - r * (hi - lo);
			st = polish_at(t, j, x1, b, &E1);
		} else {
			lo = x1;
			x1 = x2;
			E1 = E2;
			x2 = lo + r * (hi - lo);
			st = polish_at(t, j, x2, b, &E2);
		}
	}
	return st;
}

static enum ts_status polish(struct tune *t)
{
	struct best b = {t->E, {t->mv[0], t->mv[1]}, t->k};
	static const int order[4] = {1, 0, 1, 0};
	enum ts_status st;
	for (int o = 0; o < 4; o++)
		if (t->bnd[order[o]] < t->n && (st = golden(t, order[o], &b)))
			return st;
	t->mv[0] = b.mv[0];
	t->mv[1] = b.mv[1];
	return retime(t, b.k);
}

/* The dynamic programme's drive for section q->i, replayed by the
 * simulator and tuned to the schedule: into @out's optimal figures and
 * advice (@adv, owned by the caller on success). */
static enum ts_status optimal_drive(struct eco *q, const struct ts_route *route,
				    struct ts_eco_section *out, struct ts_advice **adv, size_t *nadv)
{
	struct ts_err *e = q->e;
	*adv = NULL;
	*nadv = 0;
	struct ts_eco_dp_grid *g = NULL;
	enum ts_status st = ts_eco_dp_new(q->sim, route, q->i, NULL, &g, e);
	if (st)
		return st;
	struct ts_eco_dp dp;
	memset(&dp, 0, sizeof dp);
	struct tune t = {.q = q};
	/* the programme's own running time differs from the simulator's by its
	 * grid: where no knob puts its drive on time, aim it again at the
	 * schedule less what its drive took more than it, at most
	 * ECO_ROUNDS times */
	double target = q->scheduled_s;
	for (int round = 0; round < ECO_ROUNDS; round++) {
		if ((st = ts_eco_dp_search(g, target, &dp, e)))
			break;
		free(t.adv);
		t.adv = malloc((dp.nadvice ? dp.nadvice : 1) * sizeof *t.adv);
		if (!t.adv) {
			st = ts_err_set(e, TS_ERR_NOMEM, "out of memory for the driver advice");
			break;
		}
		t.base = dp.advice;
		t.n = dp.nadvice;
		tune_setup(&t);
		/* a drive that has all the time it wants (no cost of time left)
		 * may arrive early, as the optimum then does */
		int early_ok = !(dp.lambda_J_per_s > 0);
		if ((st = tune_to_schedule(&t, 0, early_ok)))
			break;
		if (t.ok && t.T <= q->scheduled_s) {
			/* both knobs polished, and the speeds tuned to the
			 * schedule again at the coasting point found */
			if (!early_ok)
				st = polish(&t);
			break;
		}
		if (!dp.met || isnan(t.T_start))
			break;
		/* aim the programme earlier by what the drive of its advice
		 * took more than it, and a little more each round */
		target = q->scheduled_s - (t.T_start - dp.time_s) - ECO_WINDOW_S -
			 0.05 * (round + 1);
	}
	ts_eco_dp_free(g);
	if (!st && t.ok && t.T <= q->scheduled_s) {
		out->optimal_s = t.T;
		out->energy_optimal_J = t.E;
		*adv = t.adv;
		*nadv = t.n;
		t.adv = NULL;
	} else if (!st) {
		out->optimal_why = dp.met ? "the optimal drive's advice is not on time when driven"
					  : "no drive on the optimizer's grid arrives on time";
	}
	free(t.adv);
	ts_eco_dp_release(&dp);
	if (st == TS_ERR_PHYSICS) {
		/* the grid holds no drive: the baselines stand */
		out->optimal_why = "the optimizer found no drive of the section";
		return TS_OK;
	}
	return st;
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
	(void)oo; /* no setting of the searches left to the caller */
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
	/* (1) linear margin: speeds scaled by k, the smallest k on time (the
	 * simulator scales braking targets only under the service deceleration) */
	struct heuristic h = {&q, train, 0};
	struct ts_sim_figures fig;
	ts_sim_figures(sim, &fig);
	if (fig.force_brake) {
		out->linear_why = "scaled speeds need the service-deceleration braking model";
	} else {
		if ((st = bisect_on_time(&h, linear_drive, 0.05, 1, 1e-6, &out->linear,
					 &out->linear_s, &out->energy_linear_J)))
			return st;
		if (isnan(out->linear_s))
			out->linear_why = "no scaling of the speeds arrives on time";
	}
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
	/* (3) the optimal drive: the dynamic programme, replayed and tuned */
	struct ts_advice *adv;
	size_t nadv;
	if ((st = optimal_drive(&q, route, out, &adv, &nadv)))
		return st;
	struct ts_drive nd = TS_DRIVE_INIT;
	nd.nadvice = nadv;
	nd.advice = adv;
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
				break;
		}
	free(adv);
	out->evaluations = q.evals;
	return st;
}
