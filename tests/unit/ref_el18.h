/* ref_el18.h - the fastest run of an EL 18 hauling wagon_4x18t, integrated
 * apart from the simulator, for test_sim.c (stalls, falls below a minimum
 * speed) and test_opt.c (the heaviest load); included by each. */
#ifndef TRAINSIM_REF_EL18_H
#define TRAINSIM_REF_EL18_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/trainsim.h"

/* ---- the reference: the fastest run integrated apart from the simulator ----
 *
 * Written from the model's equations alone (no ts_sim_*, ts_phys_* or
 * track code; the route file is read for its data only), for an EL 18
 * hauling a trailing mass M of wagon_4x18t (rolling_stock/el18.yaml,
 * wagon_4x18t.yaml; the equations of src/physics.c and src/sim_force.c):
 *   effort      F(v) = min(275 kN, P/v, mu(v) g 82.2 t), P = 5.8333333 MW,
 *               mu = 0.161 + 7.5/(3.6 v + 44) (Curtius-Kniffler, v in m/s)
 *   resistance  W = g/1000 [2.2 x 82.2 t + f_aero 3 (3.6 v/100)^2 82.2 t
 *               + 5 M + (w_g + w_c) (82.2 t + M)], the line terms w_g, w_c
 *               and the tunnel factor f_aero averaged over the train
 *               [s - L, s] (strip model; before the line's start its first
 *               piece), Röckl w_c = 650/(R - 55) (R >= 400 m), 750/R
 *               (150 < R < 400 m), 5 (R <= 150 m)
 *   mass        m_eff = 1.09 x 82.2 t + M (72 + 0.0982 x 22)/72 (each
 *               vehicle's factor on its tare), L = 18.5 m + 15 m M/72 t
 * The kinetic energy per effective mass e = v^2/2 obeys de/ds = (F - W)/m_eff;
 * it is integrated with classical RK4 in fixed steps of distance, the grid
 * holding every point where a line term has a kink (each breakpoint b, and
 * b + L), and capped at every step by the ceiling (the lowest limit over
 * [s - L, s] and the train's 120 km/h) and by the braking envelope
 * v^2 <= v_t^2 + 2 b (x_t - s), b = 0.5 m/s2, of every drop (x_t, v_t) of
 * the ceiling ahead and of the next stop.  The time of a step is
 * 2 h/(v_i + v_i+1), exact under a constant acceleration; the first piece
 * from rest is integrated in time (ref_start).  A stall is where the speed
 * falls to the simulator's stall speed, 0.01 m/s (src/sim_private.h). */
struct ref_prof {
	size_t n;
	double x[64], val[64]; /* val[k] from x[k] to x[k + 1]; val[0] before x[0] */
};

struct ref_run {
	const struct ts_route *r;
	double M_kg, meff_kg, L_m, g;
	struct ref_prof grad, curve, aero;
	double h_m;           /* the step */
	double vcross_mps;    /* > 0: report where the speed first falls below this
				 after having reached it */
	/* results */
	int stalled;
	double stall_at_m, time_s, vmax_mps;
	double cross_at_m;    /* NAN: never */
	double worst_short_N; /* largest W(s, vcross) - F(vcross) while below vcross */
};

static void prof_add(struct ref_prof *p, double x, double val)
{
	if (p->n && p->x[p->n - 1] == x)
		p->n--; /* a later piece at the same place replaces it */
	p->x[p->n] = x;
	p->val[p->n] = val;
	p->n++;
}

static double rockl_permille(double R)
{
	return R >= 400 ? 650 / (R - 55) : R > 150 ? 750 / R : 5;
}

/* The mean over [s - L, s] (L = 0: the value of the piece holding @mid,
 * a point inside the step, so that a step never reads the piece beyond it). */
static double prof_mean(const struct ref_prof *p, double s, double L, double mid)
{
	if (!(L > 0)) {
		double v = p->val[0];
		for (size_t k = 0; k < p->n; k++)
			if (p->x[k] <= mid)
				v = p->val[k];
		return v;
	}
	double sum = 0;
	for (size_t k = 0; k < p->n; k++) {
		double a = k ? p->x[k] : -INFINITY, b = k + 1 < p->n ? p->x[k + 1] : INFINITY;
		if (a >= s)
			break; /* the pieces are in order: none further is under the train */
		double lo = a > s - L ? a : s - L, hi = b < s ? b : s;
		if (hi > lo)
			sum += p->val[k] * (hi - lo);
	}
	return sum / L;
}

static void ref_setup(struct ref_run *q, const struct ts_route *r, double M_kg)
{
	memset(q, 0, sizeof *q);
	q->r = r;
	q->M_kg = M_kg;
	q->g = 9.81;
	q->meff_kg = 1.09 * 82.2e3 + M_kg * (72 + 0.0982 * 22) / 72;
	q->L_m = 18.5 + 15 * M_kg / 72e3;
	q->h_m = 1.0 / 16;
	for (size_t k = 0; k < r->ngradients; k++)
		prof_add(&q->grad, r->gradients[k].from_m, r->gradients[k].value);
	prof_add(&q->curve, 0, 0);
	for (size_t k = 0; k < r->ncurves; k++) {
		prof_add(&q->curve, r->curves[k].from_m, rockl_permille(r->curves[k].value));
		prof_add(&q->curve, r->curves[k].to_m, 0);
	}
	prof_add(&q->aero, 0, 1);
	for (size_t k = 0; k < r->ntunnels; k++) {
		prof_add(&q->aero, r->tunnels[k].from_m, r->tunnels[k].value);
		prof_add(&q->aero, r->tunnels[k].to_m, 1);
	}
}

static double ref_effort(const struct ref_run *q, double v)
{
	double F = 275e3, adh = (0.161 + 7.5 / (3.6 * v + 44)) * q->g * 82.2e3;
	if (v > 0 && 5.8333333e6 / v < F)
		F = 5.8333333e6 / v;
	return adh < F ? adh : F;
}

static double ref_resistance(const struct ref_run *q, double s, double v, double mid)
{
	double w_line = prof_mean(&q->grad, s, q->L_m, mid) + prof_mean(&q->curve, s, q->L_m, mid);
	double aero = prof_mean(&q->aero, s, q->L_m, mid), vk = 3.6 * v / 100;
	return q->g / 1000 *
	       (2.2 * 82.2e3 + aero * 3 * vk * vk * 82.2e3 + 5 * q->M_kg +
		w_line * (82.2e3 + q->M_kg));
}

static double ref_dedx(const struct ref_run *q, double s, double e, double mid)
{
	double v = e > 0 ? sqrt(2 * e) : 0;
	return (ref_effort(q, v) - ref_resistance(q, s, v, mid)) / q->meff_kg;
}

/* The ceiling at head position @s: the lowest limit over [s - L, s]. */
static double ref_ceiling(const struct ref_run *q, double s)
{
	double c = 120 / 3.6;
	for (size_t k = 0; k < q->r->nlimits; k++) {
		double a = q->r->limits[k].from_m;
		double b = k + 1 < q->r->nlimits ? q->r->limits[k + 1].from_m : INFINITY;
		if (a <= s && b > s - q->L_m && q->r->limits[k].value < c)
			c = q->r->limits[k].value;
	}
	return c;
}

static int cmp_dbl(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The first piece of a section, from rest at @x0 to @x1: the speed grows as
 * the root of the distance there, which fixed steps of distance meet with
 * an error of the step's own order, so it is integrated in time (RK4 on
 * (s, v), steps of 1 ms, the last one cut by halving to end at @x1).  The
 * time taken; *@e the kinetic energy per mass at @x1. @q's worst_short_N
 * is kept along the way. */
static double ref_start(struct ref_run *q, double x0, double x1, double *e)
{
	double s = x0, v = 0, t = 0, mid = (x0 + x1) / 2;
	for (;;) {
		double dt = 1e-3, s1 = 0, v1 = 0;
		for (int it = 0; it < 60; it++) {
			double a1 = (ref_effort(q, v) - ref_resistance(q, s, v, mid)) / q->meff_kg;
			double p2 = s + dt / 2 * v, w2 = v + dt / 2 * a1;
			double a2 = (ref_effort(q, w2) - ref_resistance(q, p2, w2, mid)) / q->meff_kg;
			double p3 = s + dt / 2 * w2, w3 = v + dt / 2 * a2;
			double a3 = (ref_effort(q, w3) - ref_resistance(q, p3, w3, mid)) / q->meff_kg;
			double p4 = s + dt * w3, w4 = v + dt * a3;
			double a4 = (ref_effort(q, w4) - ref_resistance(q, p4, w4, mid)) / q->meff_kg;
			s1 = s + dt / 6 * (v + 2 * w2 + 2 * w3 + w4);
			v1 = v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
			if (s1 <= x1 + 1e-12 * (1 + fabs(x1)))
				break;
			dt /= 2; /* past the end: halve the step down onto it */
		}
		t += dt;
		s = s1;
		v = v1;
		if (q->vcross_mps > 0 && v < q->vcross_mps) {
			double sh = ref_resistance(q, s, q->vcross_mps, mid) - ref_effort(q, q->vcross_mps);
			if (sh > q->worst_short_N)
				q->worst_short_N = sh;
		}
		if (s >= x1 - 1e-11 * (1 + fabs(x1)))
			break;
	}
	*e = v * v / 2;
	return t;
}

/* Run the section from stop @i (at rest) to stop i + 1. */
static void ref_section(struct ref_run *q, size_t i)
{
	const struct ts_route *r = q->r;
	double x0 = r->stops[i].at_m, x1 = r->stops[i + 1].at_m, L = q->L_m, b = 0.5;
	/* the grid's fixed points and the braking targets */
	double pts[512], tx[64], tv[64];
	size_t np = 0, nt = 0;
	pts[np++] = x0;
	pts[np++] = x1;
	const struct ref_prof *ps[3] = {&q->grad, &q->curve, &q->aero};
	for (int j = 0; j < 3; j++)
		for (size_t k = 0; k < ps[j]->n; k++) {
			pts[np++] = ps[j]->x[k];
			pts[np++] = ps[j]->x[k] + L;
		}
	for (size_t k = 0; k < r->nlimits; k++) {
		double a = r->limits[k].from_m;
		pts[np++] = a;
		pts[np++] = a + L;
		if (a > x0 && a < x1 && ref_ceiling(q, a) < ref_ceiling(q, a - 1e-6)) {
			tx[nt] = a;
			tv[nt++] = ref_ceiling(q, a);
		}
	}
	tx[nt] = x1;
	tv[nt++] = 0;
	qsort(pts, np, sizeof *pts, cmp_dbl);
	double e = 0, t = 0, s = x0;
	int armed = 0;
	q->stalled = 0;
	q->time_s = 0;
	q->vmax_mps = 0;
	q->cross_at_m = NAN;
	q->worst_short_N = -INFINITY;
	const double e_stall = 0.5 * 0.01 * 0.01; /* the stall speed, 0.01 m/s */
	for (size_t k = 0; k + 1 < np; k++) {
		double a = pts[k], z = pts[k + 1];
		if (z <= x0 || a >= x1 || z - a < 1e-9)
			continue;
		a = a < x0 ? x0 : a;
		z = z > x1 ? x1 : z;
		if (a == x0) {
			/* the first piece from rest in time: below its ceiling, which
			 * the speed, rising all along, must not reach there */
			t = ref_start(q, x0, z, &e);
			double c = ref_ceiling(q, (x0 + z) / 2);
			if (!(sqrt(2 * e) < c)) {
				q->stalled = 1; /* not this reference's case: fail loudly */
				q->stall_at_m = NAN;
				return;
			}
			s = z;
			q->vmax_mps = sqrt(2 * e);
			continue;
		}
		long n = (long)ceil((z - a) / q->h_m);
		double h = (z - a) / (double)n;
		for (long m = 0; m < n; m++) {
			double s1 = a + h * (double)(m + 1), mid = s + h / 2;
			double k1 = ref_dedx(q, s, e, mid);
			double k2 = ref_dedx(q, mid, e + h / 2 * k1, mid);
			double k3 = ref_dedx(q, mid, e + h / 2 * k2, mid);
			double k4 = ref_dedx(q, s1, e + h * k3, mid);
			double e1 = e + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
			/* the cap: the ceiling within the step (a drop at its end
			 * counts, a rise only beyond it) and the braking envelope */
			double c = ref_ceiling(q, mid), c1 = ref_ceiling(q, s1);
			c = c1 < c ? c1 : c;
			double cap = c * c;
			for (size_t j = 0; j < nt; j++)
				if (tx[j] >= s1 && tv[j] * tv[j] + 2 * b * (tx[j] - s1) < cap)
					cap = tv[j] * tv[j] + 2 * b * (tx[j] - s1);
			if (e1 > cap / 2)
				e1 = cap / 2;
			double v0 = sqrt(2 * e), v1 = e1 > 0 ? sqrt(2 * e1) : 0;
			if (e1 <= e_stall && s1 < x1 - 1e-9 && e1 < e) {
				/* stalled within the step: where e falls to the stall speed */
				q->stalled = 1;
				q->stall_at_m = s + h * (e - e_stall) / (e - e1);
				return;
			}
			if (q->vcross_mps > 0) {
				double vc = q->vcross_mps;
				if (v0 >= vc)
					armed = 1;
				if (armed && v1 < vc && v0 >= vc && isnan(q->cross_at_m) &&
				    e1 < cap / 2 * (1 - 1e-12))
					q->cross_at_m = s + h * (e - vc * vc / 2) / (e - e1);
				if (!armed && v1 < vc) {
					double sh = ref_resistance(q, s1, vc, mid) - ref_effort(q, vc);
					if (sh > q->worst_short_N)
						q->worst_short_N = sh;
				}
			}
			t += 2 * h / (v0 + v1);
			if (v1 > q->vmax_mps)
				q->vmax_mps = v1;
			e = e1;
			s = s1;
		}
	}
	q->time_s = t;
}

#endif
