/* opt_dp.c - eco driving of one section by dynamic programming over
 * distance and speed: the least input energy for a running time, and the
 * driver advice (struct ts_advice) that drives it.
 *
 * The train runs from stop s0 at rest to stop s1 at rest and minimises
 *
 *     J + lambda T,     J = W_wheel / eta + P_aux T - eta_regen W_elec
 *
 * under  m_eff dE/dx = F - F_b - W(x, v),  E = v^2 / 2,
 *        0 <= F <= F_max(v),  0 <= F_b <= F_sb(x, v) (service braking),
 *        v <= ceiling(x),     W_elec = int min(F_b, F_e(v)) dx
 *
 * (F_e the electric brake's most, ts_sim_ebrake_N).  The multiplier lambda
 * (J/s) prices running time: T(lambda) falls as lambda grows; lambda = 0 is
 * the least energy whatever the time (finite with P_aux > 0), a large
 * lambda the minimum time.
 *
 * Grid.  Nodes x_0 = s0 < ... < x_N = s1.  The ceiling (ts_sim_point) is
 * sampled every 5 m and each change bisected to 5 um; a change is a node,
 * placed so that the step on either side keeps to the lower ceiling (a
 * piece shorter than 5 m may go unseen).  Changes in the last 2 dx before
 * s1, where the train is nearly at rest, count as one piece at the lowest
 * ceiling among them.  Each piece has steps of at most dx.  Automatically
 *
 *     dv = max(0.1 m/s, v_max / 600)        (v_max: the highest ceiling)
 *     dx = max(15 m, L n_v 5 / B)           (L: the section, n_v = v_max/dv + 1
 *                                            speeds, 5 controls, B = 4e6)
 *
 * and dx at most L / 2: 10 to 15 km at 160 km/h take dx = 15 m, dv = 0.1
 * m/s and 1.3 to 1.8 million transitions, 100 km about 57 m.  A transition
 * takes 12 bytes and a state's value 8, so the grid stays under about 50 MB.
 * Speeds v_j = j dv at node k up to its top u_k, the lowest of
 *   - the ceiling of the steps on either side,
 *   - the braking envelope: the highest speed from which service braking
 *     over the steps ahead (by the steps' own dynamics) keeps to every
 *     top ahead and stops at s1 (bisection, node by node backwards),
 *   - the speed full effort reaches from rest (node by node forwards).
 * The tops are exact speeds, off the grid: were they left to the grid, the
 * feasible set would shrink by up to a speed step at each step of a braking
 * curve, and braking would begin far too early.
 *
 * Step k has the resistance W = a + b v + c v^2 with the step's means of
 * a, b, c (Simpson's rule on ts_sim_point at its ends and middle).  The
 * controls from (x_k, v0), u1 = u_{k+1}:
 *
 *   power    F = F_max(v); where it would pass u1, up to u1 and hold it
 *            for the rest of the step
 *   hold     v1 = v0, dt = dx / v0: F = W(v0) <= F_max(v0), or on a
 *            descent F_b = -W(v0) (at most F_B under the braking-force law);
 *            from above u1 (a lower top at the next node), hold, then
 *            service braking over the distance it needs to reach u1 at the
 *            node, d = (E0 - E_u1) / b at the speed of the mean energy
 *   coast    F = F_b = 0; where it would pass u1, up to u1 and hold it
 *   ebrake   F_b = min(F_e(v), F_sb(v)), where positive
 *   sbrake   service braking as sim_force.c's TS_REG_BRAKE:
 *            need = m_eff b - W; with the braking-force law (and, where the
 *            deceleration is the law, need > F_B) F_b = F_B; else F_b = need
 *            (need < 0: traction -need); only where F_sb(v0) > F_e(v0)
 *            (else it is ebrake)
 *   arrive   the last step only: the constant deceleration E0 / dx that
 *            stops the train at s1, by traction or braking as it needs at
 *            v_m = sqrt(E0) (the speed half way), within F_max and F_sb;
 *            dt = 2 dx / v0
 *
 * each a midpoint (RK2) step in E with f = (F - F_b - W) / m_eff:
 *
 *     E_h = E0 + f(v0) dx / 2,   E1 = E0 + f(v_h) dx,   dt = 2 dx / (v0 + v1)
 *
 * (dt exact for E linear in x), the wheel work F(v_h) dx and the electric
 * braking work min(F_b, F_e)(v_h) dx; the start from rest in 16 such steps
 * (there the acceleration falls fastest, with adhesion, and dt = 2 dx / v1
 * over one step is late by a few tenths of a second); a part held, W dx.
 * Infeasible where E_h or E1 <= 0 or v1 is above u1.  A step costs
 *
 *     c = F dx / eta - eta_regen W_e + (lambda + P_aux) dt.
 *
 * Backward pass: J_{N-1}(v) = the arrival's cost, then
 * J_k(v_j) = min over the controls of c + J_{k+1}(v1), J_{k+1} linear
 * between the two grid speeds around v1 (infeasible unless both are), and
 * from the highest grid speed of node k + 1 up to its top the line through
 * the two highest extended.  The transitions (next speed index and weight,
 * dt, energy) depend on nothing but the grid, so they are computed once,
 * as floats, and a pass for one lambda is only the minima.  F_max and F_e
 * come from tables at dv / 4 (linear between).  Forward pass from (s0, 0):
 * at the actual, off-grid speed each step takes the control of least
 * c + J_{k+1}(v1); where none is feasible (a speed just above the feasible
 * set) the speed drops to the grid speed below (counted in snaps).
 *
 * Search.  A first guess from the fastest drive (the envelope's time T_f
 * and energy J_f): with J ~ 1/T^2, lambda_0 = -dJ/dT = 2 J_f T_f^2 / T^3
 * at the target T (1e6 J/s where J_f <= 0).  Then steps of a factor 4 down
 * (past 1e-2 J/s: lambda = 0, the least energy whatever the time; on time,
 * it is the answer, arriving early as the optimum does) or up (up to 1e9
 * J/s: still late, the fastest drive on the grid, with met 0) until the
 * target lies between two multipliers; then regula falsi (Illinois) on
 * T(e^u) - target over u = ln lambda, a bisection step where it stalls,
 * until the drive on time is within 0.05 s of the target or the bracket
 * within 1e-3 in u (T(lambda) moves in small jumps as the path moves by a
 * step or a speed step); the answer is the drive of the bracket's on-time
 * end.  About 10 passes.
 *
 * Advice: steps of one control make a stretch (ebrake and sbrake both
 * TS_ACT_BRAKE; arrive by its force: braking, traction or neither);
 * POWER, COAST and BRAKE carry the speed at their end, HOLD the speed held.
 * Then, while a stretch is shorter than 3 nominal steps (3 dx) and there
 * are two or more, the shortest (the first of equals) is merged:
 *   1. between two stretches of one action (holds within 2 dv of each
 *      other), the three become one;
 *   2. else, its speed changing by at most 2 dv, into a neighbouring hold
 *      within 2 dv of its speed;
 *   3. else into the neighbour whose speed moves the same way (rising,
 *      falling; a hold counts as neither), else the longer neighbour.
 * A merged hold keeps its speed; a merged power, coast or brake takes the
 * speed at its new end.  Before that, chattering (unchatter: two or more
 * power and coast stretches in a row, each shorter than 3 dx, all within
 * 4 dv of speed) is the grid's hold of a speed it cannot hold exactly, and
 * becomes one hold at the middle of its speeds. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define NCTL 5                 /* power, hold, coast, ebrake, sbrake */
#define DV_MIN_MPS 0.1
#define NV_TARGET 600.0
#define DX_MIN_M 15.0
#define BUDGET 4000000.0       /* transitions */
#define SCAN_M 5.0             /* ceiling samples */
#define NONE 0xFFFFu           /* no transition */
#define W_SCALE 32768.0        /* the stored weight: w in [0, 2) */
#define LAMBDA_LO 1e-2
#define LAMBDA_HI 1e9
#define SEARCH_TOL_S 0.05
#define SEARCH_TOL_U 1e-3     /* ln lambda */
#define BRACKET 4.0
#define START_SUB 16
#define REACH_MAX 16           /* grid speeds tried within one power or coast step */
#define ADVICE_MIN_STEPS 3.0

struct dp_step {
	double x0, dx;         /* start, length */
	double a, b, c;        /* W = a + b v + c v^2 (N, N s/m, N s2/m2) */
	double ceil_mps;
};

/* one precomputed transition: next speed index (NONE: infeasible) and its
 * weight towards the next index up (/W_SCALE), energy without aux, dt */
struct dp_move {
	float e_J, dt_s;
	uint16_t j, w;
};

struct ts_eco_dp_grid {
	double s0, s1, dv, dx;
	size_t n;              /* steps */
	struct dp_step *st;    /* [n] */
	double *u;             /* [n + 1] node ceilings */
	uint32_t *nv;          /* [n + 1] grid speeds at each node */
	size_t *joff, *toff;   /* [n] offsets into J and tr */
	struct dp_move *tr;
	double *J;
	size_t ntr, nj;
	double th;             /* table step */
	size_t nt;
	double *fmax, *fe;     /* [nt] */
	struct ts_sim_figures fig;
	double fast_s, fast_J;  /* the envelope's running time and input energy */
	size_t bytes;
	char name[160];        /* "section Alpha - Bravo", for messages */
};

/* ---- forces ---- */

static double table(const double *t, size_t n, double h, double v)
{
	double q = v / h;
	if (!(q > 0))
		return t[0];
	if (q >= (double)(n - 1))
		return t[n - 1];
	size_t i = (size_t)q;
	return t[i] + (q - (double)i) * (t[i + 1] - t[i]);
}

static double resist(const struct dp_step *s, double v)
{
	return s->a + (s->b + s->c * v) * v;
}

/* service braking at @v (sim_force.c, TS_REG_BRAKE): traction *F, braking
 * *Fb, acceleration (returned) */
static double service(const struct ts_eco_dp_grid *g, double W, double *F, double *Fb)
{
	const struct ts_sim_figures *f = &g->fig;
	double need = f->meff_kg * f->decel_mps2 - W;
	*F = *Fb = 0;
	if (f->force_brake && (!f->cap_decel || need > f->brake_force_N)) {
		*Fb = f->brake_force_N;
		return -(f->brake_force_N + W) / f->meff_kg;
	}
	if (need >= 0)
		*Fb = need;
	else
		*F = -need;
	return -f->decel_mps2;
}

struct frc {
	double F, Fb, Fe, acc; /* traction, braking, its electric share, dv/dt */
};

static void forces(const struct ts_eco_dp_grid *g, const struct dp_step *s, int c, double v,
		   struct frc *r)
{
	double W = resist(s, v), fe = table(g->fe, g->nt, g->th, v);
	r->F = r->Fb = 0;
	switch (c) {
	case TS_DP_POWER:
		r->F = table(g->fmax, g->nt, g->th, v);
		break;
	case TS_DP_EBRAKE: {
		double F, Fb;
		service(g, W, &F, &Fb);
		r->Fb = fe < Fb ? fe : Fb;
		break;
	}
	case TS_DP_SBRAKE:
		r->acc = service(g, W, &r->F, &r->Fb);
		r->Fe = r->Fb < fe ? r->Fb : fe;
		return;
	default: /* coast */
		break;
	}
	r->Fe = r->Fb < fe ? r->Fb : fe;
	r->acc = (r->F - r->Fb - W) / g->fig.meff_kg;
}

/* One step's outcome; @ctl what the path shows for it. */
struct mv {
	double v1, dt, wheel_J, elec_J, F, Fb;
	double E1;             /* power, coast: E at the step's end without a hold */
	int ctl;
};

/* Holding @v on step @s: traction *F or braking *Fb, its electric share
 * *Fe; 0 where the effort or the braking force cannot. */
static int hold_forces(const struct ts_eco_dp_grid *g, const struct dp_step *s, double v,
		       double *F, double *Fb, double *Fe)
{
	double W = resist(s, v), fe = table(g->fe, g->nt, g->th, v);
	*F = *Fb = *Fe = 0;
	if (W >= 0) {
		if (W > table(g->fmax, g->nt, g->th, v))
			return 0;
		*F = W;
	} else {
		if (g->fig.force_brake && -W > g->fig.brake_force_N)
			return 0;
		*Fb = -W;
		*Fe = *Fb < fe ? *Fb : fe;
	}
	return 1;
}

/* The last step: the constant deceleration E0 / dx that stops the train at
 * the stop, the forces at the speed half way. */
static int arrive(const struct ts_eco_dp_grid *g, const struct dp_step *s, double v0,
		  struct mv *m)
{
	const struct ts_sim_figures *f = &g->fig;
	double dx = s->dx, E0 = v0 * v0 / 2;
	if (!(v0 > 0))
		return 0;
	double vm = sqrt(E0), W = resist(s, vm);
	double net = -f->meff_kg * E0 / dx + W; /* F - F_b */
	m->F = m->Fb = 0;
	if (net >= 0) {
		if (net > table(g->fmax, g->nt, g->th, vm))
			return 0;
		m->F = net;
	} else {
		double F, Fb;
		service(g, W, &F, &Fb);
		if (-net > Fb * (1 + 1e-12))
			return 0;
		m->Fb = -net;
	}
	double fe = table(g->fe, g->nt, g->th, vm);
	m->v1 = 0;
	m->dt = 2 * dx / v0;
	m->wheel_J = m->F * dx;
	m->elec_J = (m->Fb < fe ? m->Fb : fe) * dx;
	m->ctl = m->Fb > 0 ? TS_DP_ARRIVE : m->F > 0 ? TS_DP_POWER : TS_DP_COAST;
	return 1;
}

/* Hold @v0 over step @k, or, above the next node's ceiling u1, hold and
 * then brake as service braking does to reach u1 at the node. */
static int hold(const struct ts_eco_dp_grid *g, size_t k, double v0, struct mv *m)
{
	const struct dp_step *s = &g->st[k];
	double dx = s->dx, u1 = g->u[k + 1], F, Fb, Fe;
	if (!(v0 > 0))
		return 0;
	double db = 0, Fs = 0, Fbs = 0, Fes = 0;
	if (v0 > u1) {
		double E0 = v0 * v0 / 2, Eu = u1 * u1 / 2, vm = sqrt(E0 + Eu);
		double acc = service(g, resist(s, vm), &Fs, &Fbs);
		if (!(acc < 0))
			return 0;
		db = (E0 - Eu) / -acc;
		if (db > dx)
			return 0;
		double fe = table(g->fe, g->nt, g->th, vm);
		Fes = Fbs < fe ? Fbs : fe;
	}
	if (!hold_forces(g, s, v0, &F, &Fb, &Fe))
		return 0;
	m->v1 = v0 > u1 ? u1 : v0;
	m->dt = (dx - db) / v0 + 2 * db / (v0 + m->v1);
	m->F = F;
	m->Fb = db > 0 ? Fbs : Fb;
	m->wheel_J = F * (dx - db) + Fs * db;
	m->elec_J = Fe * (dx - db) + Fes * db;
	m->ctl = db > 0 ? TS_DP_SBRAKE : TS_DP_HOLD;
	return 1;
}

/* Full effort from rest over step @k in START_SUB midpoint steps: the
 * acceleration falls fastest just after the start (adhesion, resistance),
 * where one step's dt = 2 dx / v1 would be late by a few tenths of a
 * second. */
static int start(const struct ts_eco_dp_grid *g, size_t k, struct mv *m)
{
	const struct dp_step *s = &g->st[k];
	double h = s->dx / START_SUB, E = 0, v = 0, u1 = g->u[k + 1], Eu = u1 * u1 / 2;
	struct frc r;
	m->dt = m->wheel_J = m->elec_J = 0;
	m->F = m->Fb = 0;
	m->ctl = TS_DP_POWER;
	for (int q = 0; q < START_SUB; q++) {
		forces(g, s, TS_DP_POWER, v, &r);
		double Eh = E + r.acc * h / 2;
		if (!(Eh > 0))
			return 0;
		forces(g, s, TS_DP_POWER, sqrt(2 * Eh), &r);
		double E1 = E + r.acc * h;
		if (!(E1 > 0))
			return 0;
		m->F = r.F;
		if (E1 > Eu) {
			/* the ceiling within this sub-step: hold it for the rest */
			double d = h * (Eu - E) / (E1 - E), F, Fb, Fe;
			if (!hold_forces(g, s, u1, &F, &Fb, &Fe))
				return 0;
			double rest = s->dx - h * q - d;
			m->dt += 2 * d / (v + u1) + rest / u1;
			m->wheel_J += r.F * d + F * rest;
			m->elec_J += Fe * rest;
			m->v1 = u1;
			return 1;
		}
		double v1 = sqrt(2 * E1);
		m->dt += 2 * h / (v + v1);
		m->wheel_J += r.F * h;
		E = E1;
		v = v1;
	}
	m->v1 = v;
	return 1;
}

/* Power or coast (@c) over step @s from @v0 until speed @w, E1 the energy
 * the whole step under @c would end with (E linear in x between): over d =
 * dx (E_w - E0) / (E1 - E0), then @w held for the rest. */
static int reach(const struct ts_eco_dp_grid *g, const struct dp_step *s, int c, double v0,
		 double E1, double w, struct mv *m)
{
	double dx = s->dx, E0 = v0 * v0 / 2, Ew = w * w / 2, F, Fb, Fe;
	struct frc r;
	if (E1 == E0)
		return 0;
	double d = dx * (Ew - E0) / (E1 - E0);
	if (!(d >= 0 && d <= dx) || !(w > 0) || !hold_forces(g, s, w, &F, &Fb, &Fe))
		return 0;
	forces(g, s, c, sqrt(E0 + Ew), &r);
	m->ctl = c;
	m->F = r.F;
	m->Fb = r.Fb;
	m->E1 = E1;
	m->v1 = w;
	m->dt = 2 * d / (v0 + w) + (dx - d) / w;
	m->wheel_J = r.F * d + F * (dx - d);
	m->elec_J = r.Fe * d + Fe * (dx - d);
	return 1;
}

/* Control @c over step @k from @v0 (the arrival on the last step, whatever
 * @c); 0 where it is infeasible.  Power and coast that would pass the next
 * node's ceiling u1 reach it within the step and hold it from there. */
static int move(const struct ts_eco_dp_grid *g, size_t k, int c, double v0, struct mv *m)
{
	const struct dp_step *s = &g->st[k];
	double dx = s->dx, E0 = v0 * v0 / 2;
	struct frc r;
	if (k + 1 == g->n)
		return c == TS_DP_ARRIVE && arrive(g, s, v0, m);
	if (c == TS_DP_HOLD)
		return hold(g, k, v0, m);
	if (c == TS_DP_ARRIVE)
		return 0;
	if (v0 == 0)
		return c == TS_DP_POWER && start(g, k, m);
	forces(g, s, c, v0, &r);
	if (c == TS_DP_EBRAKE && !(r.Fb > 0))
		return 0;
	if (c == TS_DP_SBRAKE && !(r.Fb > table(g->fe, g->nt, g->th, v0)))
		return 0;
	double Eh = E0 + r.acc * dx / 2;
	if (!(Eh > 0))
		return 0;
	double vh = sqrt(2 * Eh);
	forces(g, s, c, vh, &r);
	double E1 = E0 + r.acc * dx;
	if (!(E1 > 0))
		return 0;
	double u1 = g->u[k + 1];
	m->ctl = c;
	m->F = r.F;
	m->Fb = r.Fb;
	m->E1 = E1;
	if (E1 > u1 * u1 / 2 && (c == TS_DP_POWER || c == TS_DP_COAST) && v0 < u1)
		return reach(g, s, c, v0, E1, u1, m);
	m->v1 = sqrt(2 * E1);
	m->dt = 2 * dx / (v0 + m->v1);
	m->wheel_J = r.F * dx;
	m->elec_J = r.Fe * dx;
	return 1;
}

static double move_energy(const struct ts_eco_dp_grid *g, const struct mv *m)
{
	return m->wheel_J / g->fig.efficiency - g->fig.regen_eff * m->elec_J;
}

/* Where speed @v1 lands at node @k: J there is J[*j] + *w (J[*j + 1] -
 * J[*j]), the grid speeds around it, or above the node's highest grid
 * speed (up to the top u_k) the line through the two highest, extended
 * (w in [1, 2)); 0 above u_k. */
static int land(const struct ts_eco_dp_grid *g, size_t k, double v1, size_t *j, double *w)
{
	if (v1 > g->u[k] * (1 + 1e-12))
		return 0;
	size_t top = g->nv[k] - 1;
	double q = v1 / g->dv;
	size_t jj = (size_t)q;
	double fr = q - (double)jj;
	if (fr > 1 - 1e-9) { /* on a grid speed but for rounding */
		jj++;
		fr = 0;
	}
	if (jj >= top) {
		*j = top > 0 ? top - 1 : 0;
		*w = top > 0 ? 1 + (v1 - g->dv * (double)top) / g->dv : 0;
		if (*w < 1 && top > 0)
			*w = 1;
	} else {
		*j = jj;
		*w = fr;
	}
	return 1;
}

/* ---- the grid ---- */

void ts_eco_dp_free(struct ts_eco_dp_grid *g)
{
	if (!g)
		return;
	free(g->st);
	free(g->u);
	free(g->nv);
	free(g->joff);
	free(g->toff);
	free(g->tr);
	free(g->J);
	free(g->fmax);
	free(g->fe);
	free(g);
}

static double ceiling_at(struct ts_sim *sim, double x)
{
	struct ts_sim_point p;
	ts_sim_point(sim, x, &p);
	return p.ceiling_mps;
}

struct piece {
	double from_m, ceil_mps;
};

struct pieces {
	struct piece *p;
	size_t n, cap;
};

static int piece_add(struct pieces *ps, double from, double c)
{
	if (ps->n == ps->cap) {
		size_t cap = ps->cap ? 2 * ps->cap : 16;
		struct piece *q = realloc(ps->p, cap * sizeof *q);
		if (!q)
			return -1;
		ps->p = q;
		ps->cap = cap;
	}
	ps->p[ps->n++] = (struct piece){from, c};
	return 0;
}

/* The ceiling over [s0, s1] as pieces (header: Grid). */
static int scan_ceiling(struct ts_sim *sim, double s0, double s1, struct pieces *ps)
{
	double L = s1 - s0;
	size_t m = (size_t)ceil(L / SCAN_M);
	if (m < 1)
		m = 1;
	double cur = ceiling_at(sim, s0), xprev = s0;
	if (piece_add(ps, s0, cur))
		return -1;
	for (size_t i = 1; i <= m; i++) {
		/* the last sample just before s1: the ceiling the train arrives under */
		double x = i == m ? s1 - 1e-4 : s0 + L * (double)i / (double)m;
		double c = ceiling_at(sim, x);
		while (c != cur) {
			double lo = xprev, hi = x;
			for (int it = 0; it < 60 && hi - lo > 5e-6; it++) {
				double mid = (lo + hi) / 2;
				if (ceiling_at(sim, mid) == cur)
					lo = mid;
				else
					hi = mid;
			}
			double chi = ceiling_at(sim, hi);
			double at = chi < cur ? lo : hi; /* the lower ceiling over the boundary */
			struct piece *last = &ps->p[ps->n - 1];
			if (at > last->from_m) {
				if (piece_add(ps, at, chi))
					return -1;
			} else if (chi < last->ceil_mps) {
				last->ceil_mps = chi;
			}
			cur = chi;
			xprev = hi;
		}
		xprev = x;
	}
	return 0;
}

/* The last 2 dx before s1 as one piece at its lowest ceiling. */
static void merge_tail(struct pieces *ps, double s1, double dx)
{
	double z = s1 - 2 * dx;
	if (ps->p[ps->n - 1].from_m <= z)
		return;
	double low = INFINITY;
	size_t k = ps->n;
	while (k > 0 && ps->p[k - 1].from_m > z) {
		k--;
		if (ps->p[k].ceil_mps < low)
			low = ps->p[k].ceil_mps;
	}
	/* the piece holding z (k - 1) also reaches into the tail */
	if (k > 0 && ps->p[k - 1].ceil_mps < low)
		low = ps->p[k - 1].ceil_mps;
	if (k == 0) {
		ps->p[0].ceil_mps = low;
		ps->n = 1;
		return;
	}
	ps->p[k] = (struct piece){z, low};
	ps->n = k + 1;
}

static enum ts_status grid_alloc(struct ts_eco_dp_grid *g, struct ts_err *e)
{
	size_t n = g->n;
	g->st = calloc(n, sizeof *g->st);
	g->u = calloc(n + 1, sizeof *g->u);
	g->nv = calloc(n + 1, sizeof *g->nv);
	g->joff = calloc(n, sizeof *g->joff);
	g->toff = calloc(n, sizeof *g->toff);
	if (!g->st || !g->u || !g->nv || !g->joff || !g->toff)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory (eco driving grid of %zu steps)", n);
	return TS_OK;
}

/* Steps of at most dx in each piece; the resistance of each by Simpson. */
static enum ts_status build_steps(struct ts_eco_dp_grid *g, struct ts_sim *sim,
				  const struct pieces *ps, struct ts_err *e)
{
	size_t n = 0;
	for (size_t k = 0; k < ps->n; k++) {
		double to = k + 1 < ps->n ? ps->p[k + 1].from_m : g->s1;
		n += (size_t)ceil((to - ps->p[k].from_m) / g->dx - 1e-9);
	}
	g->n = n;
	enum ts_status st = grid_alloc(g, e);
	if (st)
		return st;
	size_t i = 0;
	struct ts_sim_point pa, pm, pb;
	ts_sim_point(sim, g->s0, &pa);
	for (size_t k = 0; k < ps->n; k++) {
		double from = ps->p[k].from_m, to = k + 1 < ps->n ? ps->p[k + 1].from_m : g->s1;
		size_t m = (size_t)ceil((to - from) / g->dx - 1e-9);
		for (size_t q = 0; q < m; q++, i++) {
			double x0 = from + (to - from) * (double)q / (double)m;
			double x1 = q + 1 == m ? to : from + (to - from) * (double)(q + 1) / (double)m;
			struct dp_step *s = &g->st[i];
			ts_sim_point(sim, (x0 + x1) / 2, &pm);
			ts_sim_point(sim, x1, &pb);
			s->x0 = x0;
			s->dx = x1 - x0;
			s->a = (pa.w_a_N + 4 * pm.w_a_N + pb.w_a_N) / 6;
			s->b = (pa.w_b_Ns_per_m + 4 * pm.w_b_Ns_per_m + pb.w_b_Ns_per_m) / 6;
			s->c = (pa.w_c_Ns2_per_m2 + 4 * pm.w_c_Ns2_per_m2 + pb.w_c_Ns2_per_m2) / 6;
			s->ceil_mps = ps->p[k].ceil_mps;
			pa = pb;
		}
	}
	return TS_OK;
}

static enum ts_status build_tables(struct ts_eco_dp_grid *g, struct ts_sim *sim, double vmax,
				   struct ts_err *e)
{
	g->th = g->dv / 4;
	g->nt = (size_t)ceil(1.2 * vmax / g->th) + 2;
	g->fmax = malloc(g->nt * sizeof *g->fmax);
	g->fe = malloc(g->nt * sizeof *g->fe);
	if (!g->fmax || !g->fe)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory (eco driving tables)");
	for (size_t t = 0; t < g->nt; t++) {
		double v = g->th * (double)t;
		g->fmax[t] = ts_sim_effort_N(sim, v);
		g->fe[t] = ts_sim_ebrake_N(sim, v);
	}
	return TS_OK;
}

/* Service braking over the whole of step @k from @v0: E at its end (<= 0:
 * stopped within it). */
static double brake_end(const struct ts_eco_dp_grid *g, size_t k, double v0)
{
	const struct dp_step *s = &g->st[k];
	double E0 = v0 * v0 / 2, F, Fb;
	double Eh = E0 + service(g, resist(s, v0), &F, &Fb) * s->dx / 2;
	if (!(Eh > 0))
		return Eh;
	return E0 + service(g, resist(s, sqrt(2 * Eh)), &F, &Fb) * s->dx;
}

/* The speeds a drive can have at each node, into u: at most the ceiling,
 * at most the braking curve into the stop and the lower ceilings ahead
 * (service braking, by the steps' own dynamics), at most the speed full
 * effort reaches from the start.  With the node's top given exactly, no
 * grid error narrows the set step by step. */
static void envelope(struct ts_eco_dp_grid *g)
{
	size_t n = g->n;
	struct mv m;
	/* the last step: the arrival is feasible up to a speed (bisection) */
	double lo = 0, hi = g->u[n - 1];
	if (!arrive(g, &g->st[n - 1], hi, &m)) {
		for (int it = 0; it < 60; it++) {
			double mid = (lo + hi) / 2;
			if (arrive(g, &g->st[n - 1], mid, &m))
				lo = mid;
			else
				hi = mid;
		}
		g->u[n - 1] = lo;
	}
	for (size_t k = n - 1; k-- > 0;) {
		double top = g->u[k + 1], Et = top * top / 2;
		hi = g->u[k];
		if (brake_end(g, k, hi) <= Et)
			continue;
		lo = top < hi ? top : 0;
		for (int it = 0; it < 60; it++) {
			double mid = (lo + hi) / 2;
			if (brake_end(g, k, mid) <= Et)
				lo = mid;
			else
				hi = mid;
		}
		g->u[k] = lo;
	}
	/* from the start: full effort from the fastest speed is the fastest;
	 * the drive along the envelope is about the fastest drive */
	g->u[0] = 0;
	g->fast_s = g->fast_J = 0;
	for (size_t k = 0; k + 1 < n; k++) {
		struct mv b;
		double best = -1;
		memset(&b, 0, sizeof b);
		for (int c = 0; c < NCTL; c++)
			if (move(g, k, c, g->u[k], &m) && m.v1 > best) {
				best = m.v1;
				b = m;
			}
		if (best >= 0 && best < g->u[k + 1])
			g->u[k + 1] = best;
		if (best >= 0) {
			g->fast_s += b.dt;
			g->fast_J += move_energy(g, &b) + g->fig.aux_power_W * b.dt;
		}
	}
	if (arrive(g, &g->st[n - 1], g->u[n - 1], &m)) {
		g->fast_s += m.dt;
		g->fast_J += move_energy(g, &m) + g->fig.aux_power_W * m.dt;
	}
}

/* Every step's transitions from every grid speed. */
static enum ts_status build_transitions(struct ts_eco_dp_grid *g, struct ts_err *e)
{
	size_t n = g->n;
	for (size_t k = 0; k <= n; k++) {
		double u = g->u[k];
		double q = floor(u / g->dv + 1e-9);
		g->nv[k] = k == n ? 1 : (uint32_t)q + 1;
	}
	g->ntr = g->nj = 0;
	for (size_t k = 0; k < n; k++) {
		g->joff[k] = g->nj;
		g->toff[k] = g->ntr;
		g->nj += g->nv[k];
		g->ntr += (size_t)g->nv[k] * NCTL;
	}
	g->tr = malloc(g->ntr * sizeof *g->tr);
	g->J = malloc(g->nj * sizeof *g->J);
	if (!g->tr || !g->J)
		return ts_err_set(e, TS_ERR_NOMEM,
				  "out of memory (eco driving: %zu transitions of %zu bytes)", g->ntr,
				  sizeof *g->tr);
	for (size_t k = 0; k < n; k++) {
		struct dp_move *tr = g->tr + g->toff[k];
		for (size_t j = 0; j < g->nv[k]; j++) {
			double v0 = g->dv * (double)j;
			for (int c = 0; c < NCTL; c++) {
				struct dp_move *t = &tr[j * NCTL + (size_t)c];
				struct mv m;
				size_t jn = 0;
				double w = 0;
				int cc = k + 1 == n ? (c == 0 ? TS_DP_ARRIVE : -1) : c;
				t->j = NONE;
				t->w = 0;
				t->e_J = t->dt_s = 0;
				if (cc < 0 || !move(g, k, cc, v0, &m))
					continue;
				if (k + 1 < n && !land(g, k + 1, m.v1, &jn, &w))
					continue;
				t->j = (uint16_t)jn;
				t->w = (uint16_t)(w * W_SCALE < 65535 ? w * W_SCALE : 65535);
				t->e_J = (float)move_energy(g, &m);
				t->dt_s = (float)m.dt;
			}
		}
	}
	return TS_OK;
}

enum ts_status ts_eco_dp_new(struct ts_sim *sim, const struct ts_route *route, size_t i,
			     const struct ts_eco_dp_opts *o, struct ts_eco_dp_grid **out,
			     struct ts_err *e)
{
	*out = NULL;
	struct ts_eco_dp_opts def = TS_ECO_DP_OPTS_INIT;
	if (!o)
		o = &def;
	if (!route || i + 1 >= route->nstops)
		return ts_err_set(e, TS_ERR_INPUT,
				  "eco driving: no section %zu (the route has %zu stops)", i,
				  route ? route->nstops : 0);
	double s0 = route->stops[i].at_m, s1 = route->stops[i + 1].at_m, L = s1 - s0;
	if (!(L > 0.1))
		return ts_err_set(e, TS_ERR_INPUT,
				  "eco driving: section %s - %s is %.3f m long (expected more than "
				  "0.1 m)",
				  route->stops[i].name, route->stops[i + 1].name, L);
	if (!(o->dx_m >= 0) || !(o->dv_mps >= 0) || !isfinite(o->dx_m) || !isfinite(o->dv_mps))
		return ts_err_set(e, TS_ERR_INPUT,
				  "eco driving: grid steps dx %g m, dv %g m/s (expected positive, or "
				  "0 for automatic)",
				  o->dx_m, o->dv_mps);
	struct ts_eco_dp_grid *g = calloc(1, sizeof *g);
	if (!g)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	snprintf(g->name, sizeof g->name, "section %s - %s", route->stops[i].name,
		 route->stops[i + 1].name);
	g->s0 = s0;
	g->s1 = s1;
	ts_sim_figures(sim, &g->fig);
	enum ts_status st = TS_OK;
	struct pieces ps = {NULL, 0, 0};
	if (scan_ceiling(sim, s0, s1, &ps)) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		goto done;
	}
	double vmax = 0;
	for (size_t k = 0; k < ps.n; k++)
		if (ps.p[k].ceil_mps > vmax)
			vmax = ps.p[k].ceil_mps;
	if (!(vmax > 0) || !isfinite(vmax)) {
		st = ts_err_set(e, TS_ERR_INPUT, "eco driving: %s has no finite speed ceiling",
				g->name);
		goto done;
	}
	g->dv = o->dv_mps > 0 ? o->dv_mps : fmax(DV_MIN_MPS, vmax / NV_TARGET);
	double nspeeds = floor(vmax / g->dv + 1e-9) + 1;
	if (nspeeds > 65000) {
		st = ts_err_set(e, TS_ERR_INPUT,
				"eco driving: %.0f grid speeds up to %.1f km/h (expected at most 65000: "
				"a larger speed step)",
				nspeeds, vmax * 3.6);
		goto done;
	}
	double budget = o->max_transitions > 0 ? (double)o->max_transitions : BUDGET;
	g->dx = o->dx_m > 0 ? o->dx_m : fmax(DX_MIN_M, L * nspeeds * NCTL / budget);
	if (g->dx > L / 2)
		g->dx = L / 2;
	merge_tail(&ps, s1, g->dx);
	if ((st = build_steps(g, sim, &ps, e)))
		goto done;
	g->u[0] = g->st[0].ceil_mps;
	g->u[g->n] = 0;
	for (size_t k = 1; k < g->n; k++)
		g->u[k] = fmin(g->st[k - 1].ceil_mps, g->st[k].ceil_mps);
	if ((st = build_tables(g, sim, vmax, e)))
		goto done;
	envelope(g);
	if ((st = build_transitions(g, e)))
		goto done;
	g->bytes = sizeof *g + g->n * (sizeof *g->st + sizeof *g->u + sizeof *g->nv +
				       sizeof *g->joff + sizeof *g->toff) +
		   g->ntr * sizeof *g->tr + g->nj * sizeof *g->J +
		   2 * g->nt * sizeof *g->fmax;
done:
	free(ps.p);
	if (st) {
		ts_eco_dp_free(g);
		return st;
	}
	*out = g;
	return TS_OK;
}

/* ---- the passes ---- */

static void backward(struct ts_eco_dp_grid *g, double lambda)
{
	size_t n = g->n;
	double Ld = lambda + g->fig.aux_power_W;
	/* the last step: the arrival alone */
	{
		double *Jc = g->J + g->joff[n - 1];
		const struct dp_move *tr = g->tr + g->toff[n - 1];
		for (size_t j = 0; j < g->nv[n - 1]; j++) {
			const struct dp_move *t = &tr[j * NCTL];
			Jc[j] = t->j == NONE ? INFINITY : (double)t->e_J + Ld * (double)t->dt_s;
		}
	}
	for (size_t k = n - 1; k-- > 0;) {
		double *Jc = g->J + g->joff[k];
		const double *Jn = g->J + g->joff[k + 1];
		const struct dp_move *t = g->tr + g->toff[k];
		size_t nv = g->nv[k];
		for (size_t j = 0; j < nv; j++) {
			double best = INFINITY;
			for (int c = 0; c < NCTL; c++, t++) {
				if (t->j == NONE)
					continue;
				double a = Jn[t->j];
				if (a == INFINITY)
					continue;
				if (t->w) {
					double b = Jn[t->j + 1];
					if (b == INFINITY)
						continue;
					a += (b - a) * (double)t->w * (1.0 / W_SCALE);
				}
				double val = (double)t->e_J + Ld * (double)t->dt_s + a;
				if (val < best)
					best = val;
			}
			Jc[j] = best;
		}
	}
}

/* J at node @k (k < n) and speed @v: INFINITY where infeasible. */
static double value_at(const struct ts_eco_dp_grid *g, size_t k, double v)
{
	size_t j;
	double w;
	if (!land(g, k, v, &j, &w))
		return INFINITY;
	const double *J = g->J + g->joff[k];
	if (J[j] == INFINITY)
		return INFINITY;
	if (w == 0)
		return J[j];
	if (J[j + 1] == INFINITY)
		return INFINITY;
	return J[j] + w * (J[j + 1] - J[j]);
}

/* The cost-to-go of move @t from step @k: INFINITY where it lands outside
 * the feasible set. */
static double score(const struct ts_eco_dp_grid *g, size_t k, double Ld, const struct mv *t)
{
	double jn = k + 1 == g->n ? 0 : value_at(g, k + 1, t->v1);
	return jn == INFINITY ? INFINITY : move_energy(g, t) + Ld * t->dt + jn;
}

/* The best control at the actual speed @v over step @k: its move in *@m,
 * -1 when none is feasible.  Besides the grid's controls, power and coast
 * to each grid speed they pass within the step, then hold it: so the path
 * can end a power or a coast at the speed the grid holds, not only at a
 * node. */
static int best_control(const struct ts_eco_dp_grid *g, size_t k, double v, double Ld,
			struct mv *m)
{
	int best = -1;
	double bv = INFINITY;
	int c0 = k + 1 == g->n ? TS_DP_ARRIVE : 0, c1 = k + 1 == g->n ? TS_DP_ARRIVE + 1 : NCTL;
	for (int c = c0; c < c1; c++) {
		struct mv t;
		if (!move(g, k, c, v, &t))
			continue;
		double val = score(g, k, Ld, &t);
		if (val < bv) {
			bv = val;
			best = c;
			*m = t;
		}
		if ((c != TS_DP_POWER && c != TS_DP_COAST) || v == 0)
			continue;
		/* the grid speeds strictly between v and the end, at most REACH_MAX */
		double end = sqrt(2 * t.E1);
		double lo = fmin(v, end), hi = fmin(fmax(v, end), g->u[k + 1]);
		double j0 = floor(lo / g->dv) + 1, j1 = ceil(hi / g->dv) - 1;
		if (j1 - j0 >= REACH_MAX) { /* those nearest the end */
			if (end > v)
				j0 = j1 - REACH_MAX + 1;
			else
				j1 = j0 + REACH_MAX - 1;
		}
		for (double j = j0; j <= j1; j++) {
			struct mv q;
			if (!reach(g, &g->st[k], c, v, t.E1, j * g->dv, &q))
				continue;
			val = score(g, k, Ld, &q);
			if (val < bv) {
				bv = val;
				best = c;
				*m = q;
			}
		}
	}
	return best;
}

void ts_eco_dp_release(struct ts_eco_dp *d)
{
	if (!d)
		return;
	free(d->advice);
	free(d->path_x_m);
	free(d->path_v_mps);
	free(d->path_t_s);
	free(d->path_e_J);
	free(d->path_control);
	memset(d, 0, sizeof *d);
}

static enum ts_status build_advice(const struct ts_eco_dp_grid *g, struct ts_eco_dp *d,
				   struct ts_err *e);

static enum ts_status forward(struct ts_eco_dp_grid *g, double lambda, struct ts_eco_dp *d,
			      struct ts_err *e)
{
	size_t n = g->n;
	double Ld = lambda + g->fig.aux_power_W;
	if (!(g->J[0] < INFINITY))
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "eco driving: no drive of %s on the grid (dx %.3g m, dv %.3g m/s): "
				  "the train cannot start or stalls",
				  g->name, g->dx, g->dv);
	d->npath = n + 1;
	d->path_x_m = malloc((n + 1) * sizeof *d->path_x_m);
	d->path_v_mps = malloc((n + 1) * sizeof *d->path_v_mps);
	d->path_t_s = malloc((n + 1) * sizeof *d->path_t_s);
	d->path_e_J = malloc((n + 1) * sizeof *d->path_e_J);
	d->path_control = malloc(n);
	if (!d->path_x_m || !d->path_v_mps || !d->path_t_s || !d->path_e_J || !d->path_control)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory (eco driving path)");
	double v = 0, t = 0, wheel = 0, regen = 0, input = 0;
	for (size_t k = 0; k < n; k++) {
		d->path_x_m[k] = g->st[k].x0;
		d->path_v_mps[k] = v;
		d->path_t_s[k] = t;
		d->path_e_J[k] = input + g->fig.aux_power_W * t;
		struct mv m;
		int c = best_control(g, k, v, Ld, &m);
		if (c < 0 && v > 0) {
			/* just above the feasible set: the grid speed below */
			double q = floor(v / g->dv * (1 + 1e-12));
			double vs = q * g->dv >= v ? (q - 1) * g->dv : q * g->dv;
			if (vs < 0)
				vs = 0;
			c = best_control(g, k, vs, Ld, &m);
			if (c >= 0) {
				d->snaps++;
				v = vs;
				d->path_v_mps[k] = v;
			}
		}
		if (c < 0)
			return ts_err_set(e, TS_ERR_SOLVER,
					  "eco driving: the forward pass of %s found no control at "
					  "%.3f km, %.2f km/h",
					  g->name, g->st[k].x0 / 1000, v * 3.6);
		d->path_control[k] = (unsigned char)m.ctl;
		t += m.dt;
		wheel += m.wheel_J;
		regen += g->fig.regen_eff * m.elec_J;
		input += move_energy(g, &m);
		v = m.v1;
	}
	d->path_x_m[n] = g->s1;
	d->path_v_mps[n] = 0;
	d->path_t_s[n] = t;
	d->path_e_J[n] = input + g->fig.aux_power_W * t;
	d->time_s = t;
	d->energy_aux_J = g->fig.aux_power_W * t;
	d->energy_J = input + d->energy_aux_J;
	d->energy_wheel_J = wheel;
	d->energy_regen_J = regen;
	return build_advice(g, d, e);
}

static void fill_grid_info(const struct ts_eco_dp_grid *g, struct ts_eco_dp *d)
{
	d->dx_m = g->dx;
	d->dv_mps = g->dv;
	d->nsteps = g->n;
	d->nspeeds = 0;
	for (size_t k = 0; k < g->n; k++)
		if ((size_t)g->nv[k] > d->nspeeds)
			d->nspeeds = g->nv[k];
	d->ntransitions = g->ntr;
	d->bytes = g->bytes;
}

enum ts_status ts_eco_dp_run(struct ts_eco_dp_grid *g, double lambda_J_per_s,
			     struct ts_eco_dp *out, struct ts_err *e)
{
	ts_eco_dp_release(out);
	if (!(lambda_J_per_s >= 0) || !isfinite(lambda_J_per_s))
		return ts_err_set(e, TS_ERR_INPUT,
				  "eco driving: multiplier %g J/s (expected a finite value >= 0)",
				  lambda_J_per_s);
	backward(g, lambda_J_per_s);
	out->lambda_J_per_s = lambda_J_per_s;
	out->passes = 1;
	fill_grid_info(g, out);
	enum ts_status st = forward(g, lambda_J_per_s, out, e);
	if (st) {
		ts_eco_dp_release(out);
		return st;
	}
	return TS_OK;
}

enum ts_status ts_eco_dp_search(struct ts_eco_dp_grid *g, double target_s,
				struct ts_eco_dp *out, struct ts_err *e)
{
	ts_eco_dp_release(out);
	if (!(target_s > 0) || !isfinite(target_s))
		return ts_err_set(e, TS_ERR_INPUT,
				  "eco driving: running time %g s (expected a positive number)",
				  target_s);
	int passes = 0, at_hi;
	enum ts_status st;
	struct ts_eco_dp r;
	memset(&r, 0, sizeof r);
#define PASS(lam)                                                    \
	do {                                                         \
		if ((st = ts_eco_dp_run(g, (lam), &r, e)))           \
			goto fail;                                   \
		passes++;                                            \
	} while (0)
	/* the first guess: J ~ 1/T^2 from the fastest drive's figures,
	 * lambda = -dJ/dT = 2 J_f T_f^2 / T^3 */
	double lam = g->fast_J > 0 ? 2 * g->fast_J * g->fast_s * g->fast_s / pow(target_s, 3)
				   : 1e6;
	lam = fmin(fmax(lam, LAMBDA_LO), LAMBDA_HI);
	double lo, hi, f_lo, f_hi;
	PASS(lam);
	if (r.time_s <= target_s) {
		hi = lam;
		f_hi = r.time_s - target_s;
		for (;;) {
			lam /= BRACKET;
			if (lam < LAMBDA_LO) {
				PASS(0); /* the least energy, whatever the time */
				if (r.time_s <= target_s)
					goto answer;
				lo = LAMBDA_LO;
				break;
			}
			PASS(lam);
			if (r.time_s > target_s) {
				lo = lam;
				break;
			}
			hi = lam;
			f_hi = r.time_s - target_s;
		}
		f_lo = r.time_s - target_s;
		at_hi = 0;
	} else {
		lo = lam;
		for (;;) {
			f_lo = r.time_s - target_s;
			lam = fmin(lam * BRACKET, LAMBDA_HI);
			PASS(lam);
			if (r.time_s <= target_s) {
				hi = lam;
				break;
			}
			if (lam >= LAMBDA_HI)
				goto answer; /* late even so: the fastest on the grid */
			lo = lam;
		}
		f_hi = r.time_s - target_s;
		at_hi = 1;
	}
	/* regula falsi (Illinois) in u = ln lambda */
	double u_lo = log(lo), u_hi = log(hi), g_hi = f_hi;
	int side = 0; /* the end kept the last time (1 the on-time end) */
	for (int it = 0; it < 40 && g_hi < -SEARCH_TOL_S && u_hi - u_lo > SEARCH_TOL_U; it++) {
		double u = u_hi - f_hi * (u_hi - u_lo) / (f_hi - f_lo);
		double span = u_hi - u_lo;
		if (!(u > u_lo + 0.05 * span && u < u_hi - 0.05 * span))
			u = (u_lo + u_hi) / 2;
		PASS(exp(u));
		double gu = r.time_s - target_s;
		if (gu <= 0) {
			u_hi = u;
			g_hi = f_hi = gu;
			at_hi = 1;
			if (side == 1)
				f_lo /= 2;
			side = 1;
		} else {
			u_lo = u;
			f_lo = gu;
			at_hi = 0;
			if (side == -1)
				f_hi /= 2;
			side = -1;
		}
	}
	if (!at_hi)
		PASS(exp(u_hi));
#undef PASS
answer:
	r.target_s = target_s;
	r.met = r.time_s <= target_s;
	r.passes = passes;
	*out = r;
	return TS_OK;
fail:
	ts_eco_dp_release(&r);
	return st;
}

enum ts_status ts_eco_dp_solve(struct ts_sim *sim, const struct ts_route *route, size_t i,
			       double target_s, const struct ts_eco_dp_opts *o,
			       struct ts_eco_dp *out, struct ts_err *e)
{
	struct ts_eco_dp_grid *g;
	ts_eco_dp_release(out);
	enum ts_status st = ts_eco_dp_new(sim, route, i, o, &g, e);
	if (!st)
		st = ts_eco_dp_search(g, target_s, out, e);
	ts_eco_dp_free(g);
	return st;
}

enum ts_status ts_eco_dp_at(struct ts_sim *sim, const struct ts_route *route, size_t i,
			    double lambda_J_per_s, const struct ts_eco_dp_opts *o,
			    struct ts_eco_dp *out, struct ts_err *e)
{
	struct ts_eco_dp_grid *g;
	ts_eco_dp_release(out);
	enum ts_status st = ts_eco_dp_new(sim, route, i, o, &g, e);
	if (!st)
		st = ts_eco_dp_run(g, lambda_J_per_s, out, e);
	ts_eco_dp_free(g);
	return st;
}

/* ---- the advice ---- */

struct stretch {
	double from, to;       /* m */
	int action;            /* enum ts_action */
	double v0, v1;         /* speed at from, at to */
	double speed;          /* what the advice says */
};

static int action_of(int c)
{
	switch (c) {
	case TS_DP_POWER:
		return TS_ACT_POWER;
	case TS_DP_HOLD:
		return TS_ACT_HOLD;
	case TS_DP_COAST:
		return TS_ACT_COAST;
	default:
		return TS_ACT_BRAKE;
	}
}

/* Stretches @a and @b (b = a + 1) as one with @action. */
static void merge2(struct stretch *s, size_t *n, size_t a, int action)
{
	struct stretch m = s[a];
	m.to = s[a + 1].to;
	m.v1 = s[a + 1].v1;
	m.action = action;
	if (action == TS_ACT_HOLD)
		m.speed = s[a].action == TS_ACT_HOLD ? s[a].speed : s[a + 1].speed;
	else
		m.speed = m.v1;
	s[a] = m;
	memmove(&s[a + 1], &s[a + 2], (*n - a - 2) * sizeof *s);
	(*n)--;
}

static int trend(const struct stretch *s, double tol)
{
	if (s->action == TS_ACT_HOLD)
		return 0;
	return s->v1 > s->v0 + tol ? 1 : s->v1 < s->v0 - tol ? -1 : 0;
}

static void smooth(struct stretch *s, size_t *n, double min_len, double tol)
{
	while (*n > 1) {
		size_t k = *n;
		for (size_t q = 0; q < *n; q++)
			if (s[q].to - s[q].from < min_len - 1e-9 &&
			    (k == *n || s[q].to - s[q].from < s[k].to - s[k].from))
				k = q;
		if (k == *n)
			return;
		struct stretch *p = k > 0 ? &s[k - 1] : NULL, *x = k + 1 < *n ? &s[k + 1] : NULL;
		/* 1. between two of one action */
		if (p && x && p->action == x->action &&
		    (p->action != TS_ACT_HOLD || fabs(p->speed - x->speed) <= tol)) {
			int a = p->action;
			merge2(s, n, k - 1, a);
			merge2(s, n, k - 1, a);
			continue;
		}
		/* 2. nearly constant speed beside a hold at that speed */
		if (fabs(s[k].v1 - s[k].v0) <= tol) {
			if (p && p->action == TS_ACT_HOLD && fabs(p->speed - s[k].v0) <= tol) {
				merge2(s, n, k - 1, TS_ACT_HOLD);
				continue;
			}
			if (x && x->action == TS_ACT_HOLD && fabs(x->speed - s[k].v1) <= tol) {
				merge2(s, n, k, TS_ACT_HOLD);
				continue;
			}
		}
		/* 3. the neighbour moving the same way, else the longer */
		int tk = trend(&s[k], tol);
		int into_prev;
		if (!p)
			into_prev = 0;
		else if (!x)
			into_prev = 1;
		else if (tk != 0 && trend(p, tol) == tk && trend(x, tol) != tk)
			into_prev = 1;
		else if (tk != 0 && trend(x, tol) == tk && trend(p, tol) != tk)
			into_prev = 0;
		else
			into_prev = p->to - p->from >= x->to - x->from;
		if (into_prev)
			merge2(s, n, k - 1, p->action);
		else
			merge2(s, n, k, x->action);
	}
}

/* Chattering: the grid's way of holding a speed it cannot hold exactly (a
 * climb or a descent the hold control misses between grid speeds) is a
 * run of short power and coast stretches, each shorter than @min_len, whose
 * speeds all stay within @band.  Each such run of two or more becomes one
 * hold at the middle of its speeds. */
static void unchatter(struct stretch *s, size_t *n, double min_len, double band)
{
	size_t out = 0;
	for (size_t i = 0; i < *n;) {
		size_t j = i;
		double lo = INFINITY, hi = -INFINITY;
		while (j < *n && (s[j].action == TS_ACT_POWER || s[j].action == TS_ACT_COAST) &&
		       s[j].to - s[j].from < min_len) {
			double l = fmin(lo, fmin(s[j].v0, s[j].v1)), h = fmax(hi, fmax(s[j].v0, s[j].v1));
			if (h - l > band)
				break;
			lo = l;
			hi = h;
			j++;
		}
		if (j - i >= 2) {
			struct stretch m = {s[i].from, s[j - 1].to, TS_ACT_HOLD, s[i].v0, s[j - 1].v1,
					    (lo + hi) / 2};
			s[out++] = m;
			i = j;
		} else {
			s[out++] = s[i++];
		}
	}
	*n = out;
}

static enum ts_status build_advice(const struct ts_eco_dp_grid *g, struct ts_eco_dp *d,
				   struct ts_err *e)
{
	size_t n = d->npath - 1, ns = 0;
	struct stretch *s = malloc(n * sizeof *s);
	if (!s)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory (eco driving advice)");
	for (size_t k = 0; k < n; k++) {
		int a = action_of(d->path_control[k]);
		double v0 = d->path_v_mps[k], v1 = d->path_v_mps[k + 1];
		if (ns > 0 && s[ns - 1].action == a &&
		    (a != TS_ACT_HOLD || fabs(s[ns - 1].speed - v0) <= 1e-9)) {
			s[ns - 1].to = d->path_x_m[k + 1];
			s[ns - 1].v1 = v1;
			if (a != TS_ACT_HOLD)
				s[ns - 1].speed = v1;
			continue;
		}
		s[ns++] = (struct stretch){d->path_x_m[k], d->path_x_m[k + 1], a, v0, v1,
					   a == TS_ACT_HOLD ? v0 : v1};
	}
	unchatter(s, &ns, ADVICE_MIN_STEPS * g->dx, 4 * g->dv);
	smooth(s, &ns, ADVICE_MIN_STEPS * g->dx, 2 * g->dv);
	d->advice = malloc(ns * sizeof *d->advice);
	if (!d->advice) {
		free(s);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory (eco driving advice)");
	}
	for (size_t k = 0; k < ns; k++)
		d->advice[k] = (struct ts_advice){s[k].from, s[k].to, (enum ts_action)s[k].action,
						  s[k].speed};
	d->nadvice = ns;
	/* power up to the speed then held: the path's power may end a grid
	 * speed above it (its forward pass ends a power at any speed), and a
	 * train that follows the advice would hold that higher speed */
	for (size_t k = 0; k + 1 < ns; k++)
		if (d->advice[k].action == TS_ACT_POWER && d->advice[k + 1].action == TS_ACT_HOLD)
			d->advice[k].speed_mps = d->advice[k + 1].speed_mps;
	/* braking into the stop: the electric brake down to the speed where
	 * the programme's last step (the arrival) begins, not to rest, so that
	 * a train that follows it a little early coasts the last metres into
	 * the stop's own braking curve instead of stopping short */
	struct ts_advice *last = &d->advice[ns - 1];
	if (last->action == TS_ACT_BRAKE && last->speed_mps == 0 && d->npath >= 2)
		last->speed_mps = d->path_v_mps[d->npath - 2];
	free(s);
	return TS_OK;
}
