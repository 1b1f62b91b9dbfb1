/* ref_eco.h - an independent reference for energy-efficient driving of one
 * section, stop to stop: a dynamic programme over distance on a fine grid,
 * on the model of ref_course.h, without the library's physics or solver.
 *
 * The problem (section [s0, s1], from rest to rest; SI, E = v^2/2 in J/kg;
 * the train and line of ref_course.h: ref_model_of, ref_track_build, ref_W,
 * ref_effort, the locked ceiling of its pieces):
 *   minimise  J = W_wheel / eta + P_aux T - eta_regen W_elec
 *   subject to T <= T_sched,  v(x) <= ceiling(x),
 *   m_eff dE/dx = F - F_b - W(x, v),  0 <= F <= F_max(v),
 *   0 <= F_b <= F_bmax(x, v),  W_wheel = int F dx,
 *   W_elec = int min(F_b, F_regen, P_regen/v) dx  (the electric brake first),
 * F_bmax = max(m_eff b - W, 0) at a service deceleration b; under the
 * braking-force model F_B, capped at max(m_eff b - W, 0) where a
 * deceleration is given too (ref_course.h's ref_fb_decel).
 *
 * Lagrangian.  For a price of time lambda (W) the drive of least
 * J + lambda T is found without the time constraint.  Its time falls as
 * lambda grows; lambda is searched (bracketing by factors, then the secant
 * in log lambda on T, every third step a bisection) for two drives a, b
 * with T_a >= T_sched >= T_b, and the answer is the chord of the lower
 * convex hull of the (T, J) points between them,
 *   J_up = J_a + (J_b - J_a) (T_a - T_sched) / (T_a - T_b),
 * above the hull there, while every lambda tried bounds it below by
 * duality, J_lo = max (min (J + lambda T) - lambda T_sched).  The search
 * ends when J_up - J_lo is below rtol (REF_ECO_DUAL_RTOL) of the section's
 * energy scale; the price reported is the chord's slope.  A T_sched below
 * the grid's fastest drive gets that drive (at_min).
 *
 * Layers x_0 = s0 < ... < x_N = s1: every break of ref_track's pieces (a
 * profile, a mean over the train or the ceiling changes law), each piece
 * cut into equal steps of at most dx; the first step from rest cut again
 * at 2^-1 ... 2^-REF_ECO_GRADE of its length (from rest the acceleration
 * changes most in the longest time: a step of dx there put first-order
 * errors in the time); and where the fastest drive starts braking inside
 * a step (from holding the ceiling, or from full effort), a layer there, so
 * that its switch is not netted into one force.  In a step the line terms
 * are those at its middle (linear in x inside a piece: the step's mean),
 * W(v) = c0 + c1 v + c2 v^2 from ref_W at 0, 1 and 2 m/s.
 *
 * States per layer: E = k h, k >= 1 inside the section (the train does not
 * stand between the stops; k = 0 at both ends), below the layer's top U_i,
 * the most the train can reach there and still stop:
 *   B_N = 0,  B_i = min(ceiling_i, the E whence braking at F_bmax over step
 *             i ends at B_{i+1})                    (the braking envelope)
 *   U_0 = 0,  U_{i+1} = min(full effort over step i from U_i, B_{i+1}),
 * so that the fastest drive runs on the tops; and fitted nodes: the curves
 * of braking at the regenerative limit into every drop of the ceiling and
 * into the stop (kinks of the value, which a uniform grid cuts across:
 * first-order errors in h where the regenerative force is small), and,
 * once a first solve has found the bracketing drives, every state of both.
 *
 * A step (dx) under a constant force, E0 -> E1, E_m = (E0 + E1)/2,
 * v_m = sqrt(2 E_m):  m_eff (E1 - E0) = (F - F_b - W(v_m)) dx,
 * time dt = 2 dx / (v0 + v1) (exact under a constant acceleration, and
 * finite from and to rest), traction work F dx, electric braking work
 * min(F_b, F_regen, P_regen/v_m) dx.  The moves from a state:
 *   pushes under a law: full effort F_max(v), coasting, braking at the
 *     regenerative limit F_b = min(F_regen, P_regen/v, F_bmax): one
 *     midpoint step (the law at the predicted mid-step E; full effort in
 *     REF_ECO_TSUB of them where the effort has a kink, a row of its table
 *     or a change of its limit, between the ends), ending off the grid,
 *     where the values are interpolated linearly in E between the layer's
 *     nodes; where E passes the ceiling the step ends holding it;
 *   holding, E1 = E0 (F = W, or braking F_b = -W downhill);
 *   to nodes of the next layer under the force the end asks for, kept
 *     where 0 <= F <= F_max(E_m) or 0 <= F_b <= F_bmax(v_m): its top, its
 *     fitted nodes, and, evenly spaced with both ends, REF_ECO_LEVELS of
 *     its uniform nodes from full service braking up to the coasting end
 *     (partial braking) and REF_ECO_TLEVELS from there up to full effort
 *     (partial effort).
 * The value to go V = J + lambda T, and the time and energy to go under
 * the chosen moves (interpolated as V is), are carried backward from
 * V_N(0) = 0; a lambda's point is (T, J) at the start.  F_max is read from
 * a table of ref_effort every REF_ECO_HF in E.
 *
 * The replay (forward pass) drives from rest choosing at each layer the
 * move of least cost to go from the state it is in, off the grid or not:
 * a real drive of the grid's steps.  The values of a grid with
 * interpolation are those of a drive that spreads over nearby states
 * (each interpolation a random step between two nodes), dearer than the
 * best real drive by a first-order amount in h; fitted to its own
 * replayed drives, the grid holds them node to node, and the solve again
 * reports real drives (ref_eco_section: REF_ECO_REFITS times).
 *
 * Errors are estimated by solving at two grids (the tests state what they
 * accept).  Memory per node: its value in three arrays (the last lambda and
 * the bracketing two, for the replay) and its pushes (48 bytes), 72 bytes
 * in all: 70 MB for a million nodes (15 km of a 160 km/h train at 10 m and
 * 1 J/kg). */
#ifndef TRAINSIM_REF_ECO_H
#define TRAINSIM_REF_ECO_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ref_course.h"

#define REF_ECO_BIG 1e300      /* the cost of an infeasible state (no INF: traps are on) */
#ifndef REF_ECO_LEVELS
#define REF_ECO_LEVELS 3       /* partial braking levels a state tries */
#endif
#ifndef REF_ECO_TLEVELS
#define REF_ECO_TLEVELS 2      /* partial effort levels a state tries */
#endif
#define REF_ECO_HF 0.015625    /* J/kg: the spacing of the effort table (2^-6: exact) */
#define REF_ECO_LAMBDA_FAST 1e12 /* W: a price of time at which the drive is the fastest */
#define REF_ECO_DUAL_RTOL 2e-5 /* the lambda search ends when J_up - J_lo < this J_up */
#ifndef REF_ECO_REFITS
#define REF_ECO_REFITS 1       /* solves again on the grid fitted to the last drives */
#endif
#define REF_ECO_MERGE 1e-4     /* a fitted node this share of h from another is not kept */
#ifndef REF_ECO_TSUB
#define REF_ECO_TSUB 4         /* full effort over a step in this many midpoint steps */
#endif
#define REF_ECO_GRADE 8        /* the first step from rest cut at 2^-1 ... 2^-8 of its length */

struct ref_eco_grid {
	double dx_m;   /* the longest step */
	double h_Jkg;  /* the spacing of E */
	double rtol;   /* the lambda search's J_up - J_lo, a share of J_up (0: REF_ECO_DUAL_RTOL) */
};

struct ref_eco_step {
	double dx, xm, m_dx;  /* length, middle, m_eff / dx */
	double c0, c1, c2;  /* W(v) = c0 + c1 v + c2 v^2 at the middle of the step, N */
	double ceilE;       /* the ceiling of the step's piece, J/kg */
};

/* one point of the Lagrangian: lambda and its drive's time, energy and cost */
struct ref_eco_point {
	double lambda_W, T_s, J_J, V_J;
};

struct ref_eco {
	/* the train */
	double meff, b, FB, eff, aux_W, reg_eff, Fr, Pr;
	int force, cap;
	/* the grid */
	size_t N;
	struct ref_eco_step *st;  /* [N] */
	double *x, *U, *vU;       /* [N + 1] layer positions, tops and the tops' speeds */
	size_t *nu, *off;         /* [N + 1] uniform nodes below the top, offset in Vall */
	size_t *nx, *xoff;        /* [N + 1] fitted nodes between them and the top, in EX */
	double *EX;               /* the fitted nodes, ascending in each layer */
	size_t width, total;
	double h, rtol;
	double *vk;               /* [width] the speeds of the nodes k h */
	size_t nF;
	double *Ftab;             /* F_max at E = k REF_ECO_HF */
	struct ref_model km;      /* the train, for its effort's kinks (ref_kinks) */
	struct eco_pc *pc;        /* [ECO_NPUSH per uniform node] the pushes, once computed */
	size_t *uoff;             /* [N + 1] offset of each layer's uniform nodes in pc */
	int pc_ready;
	double *V[2], *T[2], *J[2];
	double *Vall;             /* every layer's V of the last lambda (keep) */
	double *Vlo, *Vhi;        /* those of the bracketing points of ref_eco_solve */
	int vlo_ok, vhi_ok;       /* ... where they hold them */
	int keep, evals;
	char why[160];
};

/* ---- the model, from ref_course.h's functions ---- */

static double eco_W(const struct ref_eco_step *st, double v)
{
	return st->c0 + v * (st->c1 + st->c2 * v);
}

static double eco_fmax(const struct ref_eco *q, double E)
{
	double t = E / REF_ECO_HF;
	if (!(t > 0))
		return q->Ftab[0];
	size_t k = (size_t)t;
	if (k + 1 >= q->nF)
		return q->Ftab[q->nF - 1];
	double w = t - (double)k;
	return q->Ftab[k] + w * (q->Ftab[k + 1] - q->Ftab[k]);
}

/* the most braking force at resistance W */
static double eco_fbmax(const struct ref_eco *q, double W)
{
	double need = q->meff * q->b - W;
	if (need < 0)
		need = 0;
	if (!q->force)
		return need;
	return q->cap && need < q->FB ? need : q->FB;
}

/* the electric share of a braking force Fb at v */
static double eco_elec(const struct ref_eco *q, double Fb, double v)
{
	if (!(q->Fr > 0) || !(Fb > 0))
		return 0;
	double e = Fb < q->Fr ? Fb : q->Fr;
	if (v > 0 && q->Pr / v < e)
		e = q->Pr / v;
	return e;
}

/* ---- the moves ---- */

enum { ECO_TRAC, ECO_COAST, ECO_REGEN, ECO_NPUSH, ECO_HOLD = ECO_NPUSH, ECO_NODE };

/* the signed force of push law @kind at E (traction +, braking -) */
static double eco_law(const struct ref_eco *q, int kind, double E, double v, double W)
{
	switch (kind) {
	case ECO_TRAC:
		return eco_fmax(q, E);
	case ECO_REGEN: {
		double fb = eco_fbmax(q, W), fr = q->Fr;
		if (v > 0 && q->Pr / v < fr)
			fr = q->Pr / v;
		return -(fr < fb ? fr : fb);
	}
	default:
		return 0;
	}
}

/* A step under push law @kind from E0 (speed v0, resistance W0 and the
 * law's force F0 there): its end, energy and time;
 * -1 where the train would stop in it or cannot hold the ceiling it reaches. */
static int eco_push(const struct ref_eco *q, const struct ref_eco_step *st, int kind, double E0,
		    double v0, double W0, double F0, double *E1, double *dJ, double *dt)
{
	double m = q->meff, ce = st->ceilE, wheel = 0, elec = 0, t = 0;
	/* full effort across a kink of the effort: in REF_ECO_TSUB steps */
	int n = 1;
	if (kind == ECO_TRAC) {
		double Ep = E0 + (F0 - W0) / st->m_dx;
		if (!isnan(ref_kink_between(&q->km, E0, Ep > 0 ? Ep : 0)))
			n = REF_ECO_TSUB;
	}
	double h = st->dx / n, rest = 0, Ea = E0, va = v0, Wa = W0, Fa = F0;
	for (int k = 0; k < n; k++) {
		if (k) {
			Wa = eco_W(st, va);
			Fa = eco_law(q, kind, Ea, va, Wa);
		}
		double Ep = Ea + h * (Fa - Wa) / m;
		double Em = 0.5 * (Ea + (Ep > 0 ? Ep : 0));
		double vm = sqrt(2 * Em), Wm = eco_W(st, vm);
		double Fm = eco_law(q, kind, Em, vm, Wm);
		double e1 = Ea + h * (Fm - Wm) / m, s = 1;
		if (!(e1 > 0))
			return -1;
		if (e1 > ce) {
			s = Ea < ce ? (ce - Ea) / (e1 - Ea) : 0;
			e1 = ce;
		}
		double vb = sqrt(2 * e1);
		if (Fm > 0)
			wheel += Fm * s * h;
		else if (Fm < 0)
			elec += eco_elec(q, -Fm, vm) * s * h;
		t += s > 0 ? 2 * s * h / (va + vb) : 0;
		Ea = e1;
		va = vb;
		if (s < 1) {
			rest = (1 - s) * h + (double)(n - 1 - k) * h;
			break;
		}
	}
	if (rest > 0) {
		/* the rest of the step holding the ceiling */
		double Wc = eco_W(st, va);
		if (Wc > 0) {
			if (Wc > eco_fmax(q, Ea))
				return -1;
			wheel += Wc * rest;
		} else {
			if (-Wc > eco_fbmax(q, Wc))
				return -1;
			elec += eco_elec(q, -Wc, va) * rest;
		}
		t += rest / va;
	}
	*E1 = Ea;
	*dt = t;
	*dJ = wheel / q->eff + q->aux_W * t - q->reg_eff * elec;
	return 0;
}

/* A step under the constant force that takes E0 to E1 (speeds v0, v1);
 * -1 where that force is more than the train has. */
static int eco_to(const struct ref_eco *q, const struct ref_eco_step *st, double E0, double v0,
		  double E1, double v1, double *dJ, double *dt)
{
	double Em = 0.5 * (E0 + E1), vm = sqrt(2 * Em), Wm = eco_W(st, vm);
	double F = st->m_dx * (E1 - E0) + Wm;
	if (!(v0 + v1 > 0))
		return -1;
	double wheel = 0, elec = 0;
	if (F >= 0) {
		if (F > eco_fmax(q, Em) * (1 + 1e-9))
			return -1;
		wheel = F * st->dx;
	} else {
		if (-F > eco_fbmax(q, Wm) * (1 + 1e-9) + 1e-6)
			return -1;
		elec = eco_elec(q, -F, vm) * st->dx;
	}
	*dt = 2 * st->dx / (v0 + v1);
	*dJ = wheel / q->eff + q->aux_W * *dt - q->reg_eff * elec;
	return 0;
}

/* E of node k of layer i */
static double eco_node(const struct ref_eco *q, size_t i, size_t k)
{
	if (k < q->nu[i])
		return (double)k * q->h;
	return k < q->nu[i] + q->nx[i] ? q->EX[q->xoff[i] + k - q->nu[i]] : q->U[i];
}

/* The values of layer i at E, interpolated between its nodes: 0, or -1
 * where E lies above the layer's top or next to an infeasible node. */
static int eco_interp(const struct ref_eco *q, size_t i, double E, const double *V,
		      const double *T, const double *J, double *v, double *t, double *j)
{
	double U = q->U[i];
	size_t nu = q->nu[i], nx = q->nx[i], top = nu + nx, lo, hi;
	double w;
	if (E > U + 1e-9 * (1 + U))
		return -1;
	if (E >= U - 1e-12 * (1 + U) || nu == 0) {
		lo = hi = top;
		w = 0;
	} else {
		size_t k = (size_t)(E / q->h);
		lo = k < nu ? k : nu - 1;
		hi = lo + 1 < nu ? lo + 1 : top;
		double elo = (double)lo * q->h, ehi = hi < nu ? (double)hi * q->h : U;
		/* a fitted node nearer on either side */
		const double *ex = q->EX + q->xoff[i];
		for (size_t x = 0; x < nx; x++) {
			if (ex[x] <= E) {
				if (ex[x] > elo) {
					elo = ex[x];
					lo = nu + x;
				}
			} else {
				if (ex[x] < ehi) {
					ehi = ex[x];
					hi = nu + x;
				}
				break;
			}
		}
		w = (E - elo) / (ehi - elo);
		if (w < 1e-12)
			hi = lo;
		else if (w > 1 - 1e-12)
			lo = hi;
	}
	if (V[lo] >= REF_ECO_BIG || V[hi] >= REF_ECO_BIG)
		return -1;
	*v = V[lo] + w * (V[hi] - V[lo]);
	if (T) {
		*t = T[lo] + w * (T[hi] - T[lo]);
		*j = J[lo] + w * (J[hi] - J[lo]);
	}
	return 0;
}

/* a push from a uniform node, kept from the first evaluation (the same
 * for every lambda): its end (E1 < 0: not feasible), energy and time */
struct eco_pc {
	double E1;
	float dJ, dt;
};

/* a drive of the grid: the forward pass of one lambda */
struct ref_eco_path {
	size_t n;
	double *x, *v, *E; /* [n] layer positions, speeds and E */
	int *kind;         /* [n - 1] the move of each step (ECO_*) */
	double T_s, J_J;
};

/* what a move chose (the forward pass) */
struct ref_eco_move {
	int kind;
	double E1, dJ, dt;
};

/* The best move from E0 at layer i (its uniform node @k0 there, or
 * SIZE_MAX) to layer i + 1, whose values are Vn (Tn, Jn: the time and
 * energy to go, or NULL); its cost to go (REF_ECO_BIG: none is feasible),
 * with *T, *J the time and energy to go. */
static double eco_best(const struct ref_eco *q, size_t i, double E0, size_t k0, double lam,
		       const double *Vn, const double *Tn, const double *Jn, double *T, double *J,
		       struct ref_eco_move *mv, struct eco_pc *pc, int fill)
{
	const struct ref_eco_step *st = &q->st[i];
	double v0 = k0 < q->width ? q->vk[k0] : sqrt(2 * E0);
	double best = REF_ECO_BIG, bT = 0, bJ = 0, bE1 = 0, bdJ = 0, bdt = 0;
	double h = q->h, Un = q->U[i + 1], Ecoast = 0, Etrac = E0, dJ, dt;
	size_t nun = q->nu[i + 1];
	int bk = -1;
	/* a move to E1_ off the grid: the values there interpolated */
#define ECO_TRY(KIND, E1_)                                                                 \
	do {                                                                               \
		double vv_, tt_ = 0, jj_ = 0;                                              \
		if (!eco_interp(q, i + 1, (E1_), Vn, Tn, Jn, &vv_, &tt_, &jj_)) {          \
			double c_ = dJ + lam * dt + vv_;                                   \
			if (c_ < best) {                                                   \
				best = c_;                                                 \
				bT = dt + tt_;                                             \
				bJ = dJ + jj_;                                             \
				bk = (KIND);                                               \
				bE1 = (E1_);                                               \
				bdJ = dJ;                                                  \
				bdt = dt;                                                  \
			}                                                                  \
		}                                                                          \
	} while (0)
	/* a move to node K_ (at E1_) of the next layer */
#define ECO_NODE_TRY(KIND, K_, E1_)                                                        \
	do {                                                                               \
		double vv_ = Vn[K_];                                                       \
		if (vv_ < REF_ECO_BIG) {                                                   \
			double c_ = dJ + lam * dt + vv_;                                   \
			if (c_ < best) {                                                   \
				best = c_;                                                 \
				bT = dt + (Tn ? Tn[K_] : 0);                               \
				bJ = dJ + (Jn ? Jn[K_] : 0);                               \
				bk = (KIND);                                               \
				bE1 = (E1_);                                               \
				bdJ = dJ;                                                  \
				bdt = dt;                                                  \
			}                                                                  \
		}                                                                          \
	} while (0)
	double W0 = eco_W(st, v0);
	for (int kind = 0; kind < ECO_NPUSH; kind++) {
		double E1;
		if (kind == ECO_REGEN && !(q->Fr > 0))
			continue;
		if (pc && !fill) {
			if (!(pc[kind].E1 >= 0))
				continue;
			E1 = pc[kind].E1;
			dJ = pc[kind].dJ;
			dt = pc[kind].dt;
		} else {
			int bad = eco_push(q, st, kind, E0, v0, W0, eco_law(q, kind, E0, v0, W0), &E1,
					   &dJ, &dt);
			if (pc) {
				pc[kind].E1 = bad ? -1 : E1;
				pc[kind].dJ = (float)dJ;
				pc[kind].dt = (float)dt;
				/* the values used now are those kept */
				dJ = pc[kind].dJ;
				dt = pc[kind].dt;
			}
			if (bad)
				continue;
		}
		if (kind == ECO_TRAC)
			Etrac = E1;
		else if (kind == ECO_COAST)
			Ecoast = E1;
		ECO_TRY(kind, E1);
	}
	if (E0 > 0 && !eco_to(q, st, E0, v0, E0, v0, &dJ, &dt)) {
		if (k0 < nun)
			ECO_NODE_TRY(ECO_HOLD, k0, E0);
		else
			ECO_TRY(ECO_HOLD, E0);
	}
	/* the next layer's top node, and its fitted nodes */
	if (Un <= Etrac + 1e-9 * (1 + Un) && !eco_to(q, st, E0, v0, Un, q->vU[i + 1], &dJ, &dt))
		ECO_NODE_TRY(ECO_NODE, nun + q->nx[i + 1], Un);
	for (size_t j = 0; j < q->nx[i + 1]; j++) {
		double E1 = q->EX[q->xoff[i + 1] + j];
		if (E1 <= Etrac + 1e-9 * (1 + E1) && !eco_to(q, st, E0, v0, E1, sqrt(2 * E1), &dJ, &dt))
			ECO_NODE_TRY(ECO_NODE, nun + j, E1);
	}
	if (nun > 1) {
		/* partial braking: nodes from full service braking up to the
		 * coasting end, the lowest feasible one first (the estimate of
		 * full braking may lie a node below it) */
		double Ebrk = E0 - (eco_fbmax(q, W0) + W0) / st->m_dx - h;
		size_t klo = Ebrk > h ? (size_t)ceil(Ebrk / h) : 1;
		size_t khi = Ecoast > 0 ? (size_t)ceil(Ecoast / h) : 0;
		khi = khi > 0 ? khi - 1 : 0;
		if (khi > nun - 1)
			khi = nun - 1;
		while (klo <= khi &&
		       eco_to(q, st, E0, v0, (double)klo * h, q->vk[klo], &dJ, &dt))
			klo++;
		if (klo <= khi) {
			size_t n = khi - klo + 1, nl = n < REF_ECO_LEVELS ? n : REF_ECO_LEVELS;
			for (size_t r = 0; r < nl; r++) {
				size_t k = n <= REF_ECO_LEVELS
						   ? klo + r
						   : klo + (size_t)((double)r * (double)(n - 1) /
								    (REF_ECO_LEVELS - 1) + 0.5);
				double E1 = (double)k * h;
				if (k != k0 && !eco_to(q, st, E0, v0, E1, q->vk[k], &dJ, &dt))
					ECO_NODE_TRY(ECO_NODE, k, E1);
			}
		}
		/* partial effort: nodes above the coasting end up to full effort */
		size_t tlo = (size_t)floor(Ecoast / h) + 1, thi = (size_t)floor(Etrac / h);
		if (thi > nun - 1)
			thi = nun - 1;
		if (tlo <= thi) {
			size_t n = thi - tlo + 1, nl = n < REF_ECO_TLEVELS ? n : REF_ECO_TLEVELS;
			for (size_t r = 0; r < nl; r++) {
				size_t k = n <= REF_ECO_TLEVELS
						   ? tlo + r
						   : tlo + (size_t)((double)r * (double)(n - 1) /
								    (REF_ECO_TLEVELS - 1) + 0.5);
				double E1 = (double)k * h;
				if (k != k0 && !eco_to(q, st, E0, v0, E1, q->vk[k], &dJ, &dt))
					ECO_NODE_TRY(ECO_NODE, k, E1);
			}
		}
	}
#undef ECO_TRY
#undef ECO_NODE_TRY
	*T = bT;
	*J = bJ;
	if (mv) {
		mv->kind = bk;
		mv->E1 = bE1;
		mv->dJ = bdJ;
		mv->dt = bdt;
	}
	return best;
}

/* ---- the grid ---- */

static void ref_eco_free(struct ref_eco *q)
{
	free(q->st);
	free(q->x);
	free(q->U);
	free(q->vU);
	free(q->vk);
	free(q->nu);
	free(q->nx);
	free(q->xoff);
	free(q->EX);
	free(q->off);
	free(q->Ftab);
	for (int k = 0; k < 2; k++) {
		free(q->V[k]);
		free(q->T[k]);
		free(q->J[k]);
	}
	free(q->Vall);
	free(q->Vlo);
	free(q->Vhi);
	free(q->pc);
	free(q->uoff);
	memset(q, 0, sizeof *q);
}

/* The E from which braking at F_bmax over step @st ends at E1. */
static int eco_brake_back(const struct ref_eco *q, const struct ref_eco_step *st, double E1,
			  double *E0)
{
	double e0 = E1 + st->dx * q->b;
	for (int it = 0; it < 60; it++) {
		double Em = 0.5 * (e0 + E1), vm = sqrt(2 * Em), Wm = eco_W(st, vm);
		double d = (eco_fbmax(q, Wm) + Wm) / q->meff;
		if (!(d > 0))
			return -1;
		double en = E1 + st->dx * d;
		int done = fabs(en - e0) <= 1e-14 * (1 + en);
		e0 = en;
		if (done)
			break;
	}
	*E0 = e0;
	return 0;
}

/* The E from which braking at the regenerative limit over step @st ends
 * at E1; -1 where that braking does not slow the train. */
static int eco_regen_back(const struct ref_eco *q, const struct ref_eco_step *st, double E1,
			  double *E0)
{
	double e0 = E1;
	for (int it = 0; it < 60; it++) {
		double Em = 0.5 * (e0 + E1), vm = sqrt(2 * Em), Wm = eco_W(st, vm);
		double d = (-eco_law(q, ECO_REGEN, Em, vm, Wm) + Wm) / q->meff;
		if (!(d > 0))
			return -1;
		double en = E1 + st->dx * d;
		int done = fabs(en - e0) <= 1e-14 * (1 + en);
		e0 = en;
		if (done)
			break;
	}
	*E0 = e0;
	return 0;
}

static int eco_cmp_node(const void *a, const void *b)
{
	const double *x = a, *y = b;
	int c = (x[0] > y[0]) - (x[0] < y[0]);
	return c ? c : (x[1] > y[1]) - (x[1] < y[1]);
}

static int eco_pair(double **pairs, size_t *n, size_t *cap, size_t i, double E)
{
	if (*n == *cap) {
		size_t nc = *cap ? 2 * *cap : 4096;
		double *np = realloc(*pairs, 2 * nc * sizeof *np);
		if (!np)
			return -1;
		*pairs = np;
		*cap = nc;
	}
	(*pairs)[2 * *n] = (double)i;
	(*pairs)[2 * *n + 1] = E;
	(*n)++;
	return 0;
}

/* The fitted nodes: the curves of braking at the regenerative limit into
 * every drop of the ceiling and into the stop, traced backward from them
 * while they stay below the top, and the states of the @npath drives
 * @path; a node within REF_ECO_MERGE h of another or of a uniform node is
 * dropped (the kink or the drive is at a node then, as near as matters). */
static int eco_fit(struct ref_eco *q, size_t npath, const struct ref_eco_path *path)
{
	size_t N = q->N, n = 0, cap = 0;
	double *pairs = NULL; /* (layer, E) */
	q->nx = calloc(N + 1, sizeof *q->nx);
	q->xoff = calloc(N + 2, sizeof *q->xoff);
	if (!q->nx || !q->xoff)
		return -1;
	for (size_t k = 0; k < npath; k++)
		for (size_t i = 1; i < N && path[k].n == N + 1; i++)
			if (path[k].E[i] < q->U[i] - REF_ECO_MERGE * q->h &&
			    eco_pair(&pairs, &n, &cap, i, path[k].E[i])) {
				free(pairs);
				return -1;
			}
	for (size_t t = 1; t <= N && q->Fr > 0; t++) {
		double Et;
		if (t == N)
			Et = 0;
		else if (q->st[t].ceilE < q->st[t - 1].ceilE && q->U[t] >= q->st[t].ceilE * (1 - 1e-12))
			Et = q->U[t];
		else
			continue;
		for (size_t i = t; i-- > 0;) {
			double e0;
			if (eco_regen_back(q, &q->st[i], Et, &e0) || e0 >= q->U[i] - REF_ECO_MERGE * q->h)
				break;
			Et = e0;
			if (eco_pair(&pairs, &n, &cap, i, e0)) {
				free(pairs);
				return -1;
			}
		}
	}
	if (n)
		qsort(pairs, n, 2 * sizeof *pairs, eco_cmp_node);
	q->EX = malloc((n ? n : 1) * sizeof *q->EX);
	if (!q->EX) {
		free(pairs);
		return -1;
	}
	size_t m = 0;
	for (size_t k = 0; k < n; k++) {
		size_t i = (size_t)pairs[2 * k];
		double e = pairs[2 * k + 1], r = e / q->h - floor(e / q->h + 0.5);
		if (e < REF_ECO_MERGE * q->h || fabs(r) < REF_ECO_MERGE ||
		    (q->nx[i] && e - q->EX[m - 1] < REF_ECO_MERGE * q->h))
			continue;
		q->EX[m++] = e;
		q->nx[i]++;
	}
	free(pairs);
	for (size_t i = 0; i <= N; i++)
		q->xoff[i + 1] = q->xoff[i] + q->nx[i];
	return 0;
}

/* The nodes of every layer: k h below the top (at least a quarter of h
 * below it), the fitted nodes, and the top; and the arrays over them. */
static int eco_nodes(struct ref_eco *q, size_t npath, const struct ref_eco_path *path)
{
	size_t N = q->N;
	for (size_t k = 0; k <= N; k++) {
		double u = q->U[k] / q->h - 0.25;
		q->nu[k] = q->U[k] > 0 ? (u > 1 ? (size_t)ceil(u) : 1) : 0;
	}
	if (eco_fit(q, npath, path)) {
		snprintf(q->why, sizeof q->why, "out of memory");
		return -1;
	}
	q->width = 0;
	q->total = 0;
	for (size_t k = 0; k <= N; k++) {
		size_t c = q->nu[k] + q->nx[k] + 1;
		q->off[k] = q->total;
		q->total += c;
		if (c > q->width)
			q->width = c;
	}
	q->off[N + 1] = q->total;
	if (!q->pc) {
		/* the uniform nodes stay as they are when the grid is fitted again */
		q->uoff = malloc((N + 2) * sizeof *q->uoff);
		if (!q->uoff) {
			snprintf(q->why, sizeof q->why, "out of memory");
			return -1;
		}
		q->uoff[0] = 0;
		for (size_t k = 0; k <= N; k++)
			q->uoff[k + 1] = q->uoff[k] + q->nu[k];
		q->pc = malloc((ECO_NPUSH * q->uoff[N + 1] + 1) * sizeof *q->pc);
		if (!q->pc) {
			snprintf(q->why, sizeof q->why, "out of memory");
			return -1;
		}
		q->pc_ready = 0;
	}
	q->vk = malloc(q->width * sizeof *q->vk);
	if (!q->vk) {
		snprintf(q->why, sizeof q->why, "out of memory");
		return -1;
	}
	for (size_t k = 0; k < q->width; k++)
		q->vk[k] = sqrt(2 * q->h * (double)k);
	for (int k = 0; k < 2; k++) {
		q->V[k] = malloc(q->width * sizeof *q->V[k]);
		q->T[k] = malloc(q->width * sizeof *q->T[k]);
		q->J[k] = malloc(q->width * sizeof *q->J[k]);
		if (!q->V[k] || !q->T[k] || !q->J[k]) {
			snprintf(q->why, sizeof q->why, "out of memory");
			return -1;
		}
	}
	if (q->keep && (!(q->Vall = malloc(q->total * sizeof *q->Vall)) ||
			!(q->Vlo = malloc(q->total * sizeof *q->Vlo)) ||
			!(q->Vhi = malloc(q->total * sizeof *q->Vhi)))) {
		snprintf(q->why, sizeof q->why, "out of memory (%zu nodes)", q->total);
		return -1;
	}
	return 0;
}

/* The steps between the layers @xs[0 .. n-1] (ascending): each in the
 * piece of @tk holding its middle. */
static int eco_steps(struct ref_eco *q, const struct ref_model *m, const struct ref_track *tk,
		     const double *xs, size_t n)
{
	size_t N = n - 1;
	free(q->st);
	free(q->x);
	free(q->U);
	free(q->vU);
	free(q->nu);
	free(q->off);
	q->N = N;
	q->st = calloc(N, sizeof *q->st);
	q->x = malloc((N + 1) * sizeof *q->x);
	q->U = calloc(N + 1, sizeof *q->U);
	q->vU = calloc(N + 1, sizeof *q->vU);
	q->nu = calloc(N + 1, sizeof *q->nu);
	q->off = calloc(N + 2, sizeof *q->off);
	if (!q->st || !q->x || !q->U || !q->vU || !q->nu || !q->off)
		return -1;
	memcpy(q->x, xs, n * sizeof *xs);
	size_t k = 0;
	for (size_t i = 0; i < N; i++) {
		struct ref_eco_step *st = &q->st[i];
		st->dx = xs[i + 1] - xs[i];
		st->m_dx = m->meff / st->dx;
		st->xm = 0.5 * (xs[i] + xs[i + 1]);
		while (k + 1 < tk->n && tk->p[k].x1 <= st->xm)
			k++;
		const struct ref_piece *p = &tk->p[k];
		/* W is quadratic in v: its three coefficients from ref_W at 0, 1, 2 m/s */
		double w0 = ref_W(m, p, st->xm, 0), w1 = ref_W(m, p, st->xm, 1);
		double w2 = ref_W(m, p, st->xm, 2);
		st->c0 = w0;
		st->c2 = 0.5 * (w2 - 2 * w1 + w0);
		st->c1 = w1 - w0 - st->c2;
		st->ceilE = 0.5 * p->ceil * p->ceil;
	}
	return 0;
}

/* The braking envelope B (into @B) backward and the reachable top U
 * (q->U) forward; -1 with q->why where the train cannot go on. */
static int eco_envelope(struct ref_eco *q, double *B)
{
	size_t N = q->N;
	B[N] = 0;
	for (size_t k = N; k-- > 0;) {
		double c = q->st[k].ceilE, e0;
		if (k > 0 && q->st[k - 1].ceilE < c)
			c = q->st[k - 1].ceilE;
		if (eco_brake_back(q, &q->st[k], B[k + 1], &e0)) {
			snprintf(q->why, sizeof q->why, "the brakes cannot hold the train at %.1f m",
				 q->st[k].xm);
			return -1;
		}
		B[k] = e0 < c ? e0 : c;
	}
	q->U[0] = 0;
	for (size_t k = 0; k < N; k++) {
		double v0 = sqrt(2 * q->U[k]), best = -1;
		for (int kind = ECO_TRAC; kind <= ECO_COAST; kind++) {
			double E1, dJ, dt;
			double W0 = eco_W(&q->st[k], v0), F0 = eco_law(q, kind, q->U[k], v0, W0);
			if (!eco_push(q, &q->st[k], kind, q->U[k], v0, W0, F0, &E1, &dJ, &dt) && E1 > best)
				best = E1;
		}
		if (!(best > 0)) {
			snprintf(q->why, sizeof q->why, "the train cannot go on at %.1f m (%.2f m/s)",
				 q->x[k], v0);
			return -1;
		}
		q->U[k + 1] = best < B[k + 1] ? best : B[k + 1];
	}
	q->U[N] = 0;
	return 0;
}

/* Where the fastest drive changes from holding the ceiling or from full
 * effort to braking inside a step: the crossings of the braking envelope
 * with the ceiling and with the full-effort curve (each curve taken as
 * linear over the step), into @out (at most q->N); their number. */
static size_t eco_crossings(const struct ref_eco *q, const double *B, double *out)
{
	size_t n = 0;
	for (size_t i = 0; i + 1 < q->N; i++) {
		const struct ref_eco_step *st = &q->st[i];
		double eb, ce = st->ceilE, U0 = q->U[i], t = -1;
		if (eco_brake_back(q, st, B[i + 1], &eb) || !(B[i + 1] < ce * (1 - 1e-9)))
			continue;
		if (U0 >= ce * (1 - 1e-9)) {
			/* holding the ceiling, then braking */
			if (eb > ce * (1 + 1e-9))
				t = 1 - (ce - B[i + 1]) / (eb - B[i + 1]);
		} else if (U0 < B[i] * (1 - 1e-9)) {
			/* full effort, then braking */
			double v0 = sqrt(2 * U0), W0 = eco_W(st, v0), E1, dJ, dt;
			if (!eco_push(q, st, ECO_TRAC, U0, v0, W0, eco_fmax(q, U0), &E1, &dJ, &dt) &&
			    E1 > B[i + 1] * (1 + 1e-9) && eb > U0)
				t = (eb - U0) / ((E1 - U0) + (eb - B[i + 1]));
		}
		if (t > 1e-3 && t < 1 - 1e-3)
			out[n++] = q->x[i] + t * st->dx;
	}
	return n;
}

/* Build the grid of section [s0, s1] for the train @m (a model of
 * ref_model_of) on the line @tk (ref_track_build); 0, or -1 with q->why. */
static int ref_eco_setup(struct ref_eco *q, const struct ref_model *m, const struct ref_track *tk,
			 double s0, double s1, const struct ref_eco_grid *g, int keep)
{
	memset(q, 0, sizeof *q);
	q->meff = m->meff;
	q->b = m->b;
	q->FB = m->FB;
	q->force = m->force_brake;
	q->cap = m->cap;
	q->eff = m->eff;
	q->aux_W = m->aux_W;
	q->reg_eff = m->regen_eff;
	q->Fr = m->Fr;
	q->Pr = m->Pr;
	q->h = g->h_Jkg;
	q->rtol = g->rtol > 0 ? g->rtol : REF_ECO_DUAL_RTOL;
	q->keep = keep;
	if (!q->force && !(q->b > 0)) {
		snprintf(q->why, sizeof q->why, "no service deceleration");
		return -1;
	}
	/* layers: every piece inside [s0, s1] cut into equal steps of at most
	 * dx; the first step from rest cut again at 2^-j of its length, j = 1
	 * .. REF_ECO_GRADE (see the header) */
	size_t n = 1, cap = REF_ECO_GRADE + 2;
	double Emax = 0;
	for (size_t k = 0; k < tk->n; k++) {
		double a = tk->p[k].x0 > s0 ? tk->p[k].x0 : s0, z = tk->p[k].x1 < s1 ? tk->p[k].x1 : s1;
		if (z > a + 1e-9) {
			cap += (size_t)ceil((z - a) / g->dx_m - 1e-9);
			if (0.5 * tk->p[k].ceil * tk->p[k].ceil > Emax)
				Emax = 0.5 * tk->p[k].ceil * tk->p[k].ceil;
		}
	}
	double *xs = malloc(cap * sizeof *xs), *B = NULL;
	if (!xs) {
		snprintf(q->why, sizeof q->why, "out of memory");
		return -1;
	}
	xs[0] = s0;
	for (size_t k = 0; k < tk->n; k++) {
		double a = tk->p[k].x0 > s0 ? tk->p[k].x0 : s0, z = tk->p[k].x1 < s1 ? tk->p[k].x1 : s1;
		if (!(z > a + 1e-9))
			continue;
		size_t ns = (size_t)ceil((z - a) / g->dx_m - 1e-9);
		for (size_t j = 0; j < ns; j++) {
			double xb = j + 1 == ns ? z : a + (z - a) * (double)(j + 1) / (double)ns;
			if (n == 1)
				for (int c = REF_ECO_GRADE; c > 0; c--)
					xs[n++] = s0 + ldexp(xb - s0, -c);
			xs[n++] = xb;
		}
	}
	if (n < 2) {
		free(xs);
		snprintf(q->why, sizeof q->why, "an empty section");
		return -1;
	}
	/* the effort table */
	q->nF = (size_t)(Emax / REF_ECO_HF) + 3;
	q->Ftab = malloc(q->nF * sizeof *q->Ftab);
	if (!q->Ftab) {
		free(xs);
		snprintf(q->why, sizeof q->why, "out of memory");
		return -1;
	}
	for (size_t k = 0; k < q->nF; k++)
		q->Ftab[k] = ref_effort(m, sqrt(2 * REF_ECO_HF * (double)k));
	q->km = *m;
	ref_kinks(&q->km, sqrt(2 * Emax) + 1);
	/* the envelopes; a layer where the fastest drive starts to brake inside
	 * a step, and the envelopes again (a few times: each crossing found
	 * on the new layers lies within a thousandth of a step of the last) */
	for (int pass = 0;; pass++) {
		free(B);
		B = malloc(n * sizeof *B);
		if (!B || eco_steps(q, m, tk, xs, n)) {
			free(xs);
			free(B);
			snprintf(q->why, sizeof q->why, "out of memory");
			return -1;
		}
		if (eco_envelope(q, B)) {
			free(xs);
			free(B);
			return -1;
		}
		if (pass == 4)
			break;
		double *nxs = realloc(xs, (2 * n) * sizeof *nxs);
		if (!nxs) {
			free(xs);
			free(B);
			snprintf(q->why, sizeof q->why, "out of memory");
			return -1;
		}
		xs = nxs;
		size_t nc = eco_crossings(q, B, xs + n);
		if (!nc)
			break;
		n += nc;
		qsort(xs, n, sizeof *xs, ref_cmp);
	}
	free(xs);
	free(B);
	for (size_t k = 0; k <= q->N; k++)
		q->vU[k] = sqrt(2 * q->U[k]);
	return eco_nodes(q, 0, NULL);
}

/* Fit the grid of @q again to the drives @path (from ref_eco_forward on
 * it); the values of every lambda are to be computed again. */
static int ref_eco_refit(struct ref_eco *q, size_t npath, const struct ref_eco_path *path)
{
	free(q->nx);
	free(q->xoff);
	free(q->EX);
	free(q->vk);
	free(q->Vall);
	free(q->Vlo);
	free(q->Vhi);
	for (int k = 0; k < 2; k++) {
		free(q->V[k]);
		free(q->T[k]);
		free(q->J[k]);
		q->V[k] = q->T[k] = q->J[k] = NULL;
	}
	q->nx = q->xoff = NULL;
	q->EX = q->vk = q->Vall = q->Vlo = q->Vhi = NULL;
	return eco_nodes(q, npath, path);
}

/* The drive of least J + lambda T from rest at s0 to rest at s1: its point. */
static struct ref_eco_point ref_eco_eval(struct ref_eco *q, double lam)
{
	size_t N = q->N;
	int cur = 0;
	q->V[cur][0] = 0;
	q->T[cur][0] = 0;
	q->J[cur][0] = 0;
	if (q->keep)
		q->Vall[q->off[N]] = 0;
	for (size_t i = N; i-- > 0;) {
		int nxt = cur;
		cur ^= 1;
		const double *Vn = q->V[nxt], *Tn = q->T[nxt], *Jn = q->J[nxt];
		double *V = q->V[cur], *T = q->T[cur], *J = q->J[cur];
		for (size_t k = 0; k <= q->nu[i] + q->nx[i]; k++) {
			double E0 = eco_node(q, i, k);
			if (i > 0 && !(E0 > 0)) {
				V[k] = REF_ECO_BIG;
				T[k] = J[k] = 0;
				continue;
			}
			int u = k < q->nu[i];
			V[k] = eco_best(q, i, E0, u ? k : SIZE_MAX, lam, Vn, Tn, Jn, &T[k], &J[k], NULL,
					u && q->pc ? q->pc + ECO_NPUSH * (q->uoff[i] + k) : NULL,
					!q->pc_ready);
		}
		if (q->keep)
			memcpy(q->Vall + q->off[i], V, (q->nu[i] + q->nx[i] + 1) * sizeof *V);
	}
	q->evals++;
	q->pc_ready = q->pc != NULL;
	struct ref_eco_point p = {lam, q->T[cur][0], q->J[cur][0], q->V[cur][0]};
	return p;
}

/* ---- the search on lambda ---- */

struct ref_eco_result {
	int ok;
	char why[160];
	double sched_s;
	double J_J;            /* the optimum at sched_s: the hull's chord (J_up) */
	double J_lo_J;         /* the dual lower bound */
	double lambda_W;       /* the price of time between them: -(J_b - J_a)/(T_b - T_a) */
	struct ref_eco_point a, b;  /* the bracketing points, T_a >= sched_s >= T_b */
	struct ref_eco_point fast;  /* the fastest drive of the grid */
	struct ref_eco_point fa, fb; /* a and b replayed forward (ref_eco_section) */
	int at_min;            /* sched_s below the grid's fastest: J_J is the fastest's */
	int at_free;           /* the drive of least energy is on time: J_J is its */
	size_t nlayers, nnodes;
	int evals;
	double cpu_s;
};

/* Where a search starts: the grid's fastest drive when known (T_s > 0), and
 * lambdas to try first (0: none; then a guess of the train's). */
struct ref_eco_hint {
	struct ref_eco_point fast;
	double lam[2];
};

static void eco_swap(double **a, double **b)
{
	double *t = *a;
	*a = *b;
	*b = t;
}

/* Search lambda for T_sched on grid @q from @hint (NULL: none); the result
 * into @r.  With q->keep, q->Vlo and q->Vhi hold the values of the
 * bracketing points r->a and r->b. */
static void ref_eco_solve(struct ref_eco *q, double sched_s, const struct ref_eco_hint *hint,
			  struct ref_eco_result *r)
{
	memset(r, 0, sizeof *r);
	r->ok = 1;
	r->sched_s = sched_s;
	r->nlayers = q->N + 1;
	r->nnodes = q->total;
	q->vlo_ok = q->vhi_ok = 0;
	struct ref_eco_point fast;
	if (hint && hint->fast.T_s > 0) {
		fast = hint->fast;
	} else {
		fast = ref_eco_eval(q, REF_ECO_LAMBDA_FAST);
		if (q->keep)
			eco_swap(&q->Vall, &q->Vhi);
		q->vhi_ok = q->keep;
	}
	r->fast = fast;
	if (!(fast.V_J < REF_ECO_BIG)) {
		r->ok = 0;
		snprintf(r->why, sizeof r->why, "no feasible drive on the grid");
		return;
	}
	if (sched_s <= fast.T_s) {
		r->at_min = 1;
		r->a = r->b = fast;
		r->J_J = r->J_lo_J = fast.J_J;
		r->lambda_W = REF_ECO_LAMBDA_FAST;
		r->evals = q->evals;
		return;
	}
	int nseed = hint && hint->lam[0] > 0 ? (hint->lam[1] > 0 ? 2 : 1) : 0;
	/* the scale of the section's energy: its fastest drive's, or the
	 * train's kinetic energy at its top speed (a drive may regenerate
	 * more than it takes); lambda first that over the fastest time */
	double Jscale = 0;
	for (size_t k = 0; k <= q->N; k++)
		if (q->U[k] > Jscale)
			Jscale = q->U[k];
	Jscale *= q->meff;
	if (fabs(fast.J_J) > Jscale)
		Jscale = fabs(fast.J_J);
	double lam = nseed ? hint->lam[0] : Jscale / fast.T_s, fac = nseed ? 1.5 : 4;
	struct ref_eco_point lo = {0, 0, 0, 0}, hi = fast;
	int have_lo = 0;
	double lb = fast.V_J - fast.lambda_W * sched_s;
	for (int it = 0; it < 80; it++) {
		struct ref_eco_point p = ref_eco_eval(q, lam);
		double d = p.V_J - p.lambda_W * sched_s;
		if (d > lb)
			lb = d;
		/* T falls as lambda grows: lo the slow point of the largest
		 * lambda, hi the fast one of the smallest */
		if (p.T_s > sched_s) {
			if (!have_lo || p.lambda_W > lo.lambda_W) {
				lo = p;
				if (q->keep)
					eco_swap(&q->Vall, &q->Vlo);
				q->vlo_ok = q->keep;
			}
			have_lo = 1;
		} else if (p.lambda_W < hi.lambda_W) {
			hi = p;
			if (q->keep)
				eco_swap(&q->Vall, &q->Vhi);
			q->vhi_ok = q->keep;
		}
		if (it + 1 < nseed) {
			lam = hint->lam[it + 1];
			continue;
		}
		if (!have_lo) {
			if (!(lam > 0)) {
				/* the drive of least energy is on time */
				r->at_free = 1;
				r->a = r->b = p;
				r->J_J = r->J_lo_J = p.J_J;
				r->lambda_W = 0;
				r->evals = q->evals;
				return;
			}
			lam = lam / fac < 1e-2 ? 0 : lam / fac;
			continue;
		}
		if (hi.lambda_W >= REF_ECO_LAMBDA_FAST && lo.lambda_W * fac < REF_ECO_LAMBDA_FAST) {
			lam = lo.lambda_W * fac;
			continue;
		}
		double up = lo.J_J + (hi.J_J - lo.J_J) * (lo.T_s - sched_s) / (lo.T_s - hi.T_s);
		if (up - lb <= q->rtol * Jscale || hi.lambda_W <= lo.lambda_W * (1 + 1e-9))
			break;
		/* the next lambda: the secant in log lambda on T, kept inside the
		 * bracket's middle eight tenths; a bisection every third step */
		double uh = log(hi.lambda_W);
		double ul = lo.lambda_W > 0 ? log(lo.lambda_W) : uh - 14;
		double f = (lo.T_s - sched_s) / (lo.T_s - hi.T_s);
		if (it % 3 == 2)
			f = 0.5;
		f = f < 0.1 ? 0.1 : f > 0.9 ? 0.9 : f;
		lam = exp(ul + f * (uh - ul));
	}
	r->a = lo;
	r->b = hi;
	r->J_J = lo.J_J + (hi.J_J - lo.J_J) * (lo.T_s - sched_s) / (lo.T_s - hi.T_s);
	r->J_lo_J = lb;
	r->lambda_W = (hi.J_J - lo.J_J) / (lo.T_s - hi.T_s);
	r->evals = q->evals;
}

/* ---- the forward pass: the drive of one lambda, replayed (q->keep) ---- */

static void ref_eco_path_free(struct ref_eco_path *p)
{
	free(p->x);
	free(p->v);
	free(p->E);
	free(p->kind);
	memset(p, 0, sizeof *p);
}

/* The drive of @lam on grid @q replayed from the values @Vall of that
 * lambda (q->Vall after ref_eco_eval, or q->Vlo, q->Vhi after a solve). */
static int ref_eco_replay(const struct ref_eco *q, double lam, const double *Vall,
			  struct ref_eco_path *p)
{
	memset(p, 0, sizeof *p);
	if (!Vall)
		return -1;
	p->n = q->N + 1;
	p->x = malloc(p->n * sizeof *p->x);
	p->v = malloc(p->n * sizeof *p->v);
	p->E = malloc(p->n * sizeof *p->E);
	p->kind = malloc(p->n * sizeof *p->kind);
	if (!p->x || !p->v || !p->E || !p->kind)
		return -1;
	double E = 0;
	for (size_t i = 0; i < q->N; i++) {
		struct ref_eco_move mv;
		double t, j;
		p->x[i] = q->x[i];
		p->v[i] = sqrt(2 * E);
		p->E[i] = E;
		double c = eco_best(q, i, E, SIZE_MAX, lam, Vall + q->off[i + 1], NULL, NULL, &t, &j,
				    &mv, NULL, 0);
		if (!(c < REF_ECO_BIG))
			return -1;
		p->kind[i] = mv.kind;
		p->T_s += mv.dt;
		p->J_J += mv.dJ;
		E = mv.E1;
	}
	p->x[q->N] = q->x[q->N];
	p->v[q->N] = sqrt(2 * E);
	p->E[q->N] = E;
	return 0;
}

/* The drive of @lam on grid @q (q->keep), evaluated and replayed. */
static int ref_eco_forward(struct ref_eco *q, double lam, struct ref_eco_path *p)
{
	memset(p, 0, sizeof *p);
	if (!q->keep)
		return -1;
	ref_eco_eval(q, lam);
	return ref_eco_replay(q, lam, q->Vall, p);
}

/* ---- one section of a route ---- */

/* Section @i of @r for @t (strip model unless @point) on grid @g, allowed
 * @sched_s, from @hint (NULL: none; its fast point is not used, being of
 * another grid): solved, fitted to its bracketing drives REF_ECO_REFITS
 * times and solved again; with @drive (NULL: not wanted) the faster
 * bracketing drive b (release with ref_eco_path_free).  0, or -1 with
 * res->why. */
static int ref_eco_section(const struct ts_route *r, const struct ref_train *t, int point,
			   size_t i, double sched_s, const struct ref_eco_grid *g,
			   const struct ref_eco_hint *hint, struct ref_eco_result *res,
			   struct ref_eco_path *drive)
{
	clock_t c0 = clock();
	if (drive)
		memset(drive, 0, sizeof *drive);
	struct ref_model m;
	struct ref_track tk;
	struct ref_eco q;
	memset(res, 0, sizeof *res);
	memset(&tk, 0, sizeof tk);
	ref_model_of(t, point, &m);
	if (ref_track_build(r, &m, &tk)) {
		snprintf(res->why, sizeof res->why, "out of memory");
		return -1;
	}
	int rc = 0;
	struct ref_eco_hint h = {{0, 0, 0, 0}, {hint ? hint->lam[0] : 0, hint ? hint->lam[1] : 0}};
	if (ref_eco_setup(&q, &m, &tk, r->stops[i].at_m, r->stops[i + 1].at_m, g, 1)) {
		snprintf(res->why, sizeof res->why, "%s", q.why);
		rc = -1;
	} else {
		ref_eco_solve(&q, sched_s, &h, res);
		rc = res->ok ? 0 : -1;
		for (int fit = 0; fit < REF_ECO_REFITS && !rc && !res->at_min && !res->at_free;
		     fit++) {
			struct ref_eco_path pp[2];
			memset(pp, 0, sizeof pp);
			int bad = q.vlo_ok ? ref_eco_replay(&q, res->a.lambda_W, q.Vlo, &pp[0])
					   : ref_eco_forward(&q, res->a.lambda_W, &pp[0]);
			if (!bad)
				bad = q.vhi_ok ? ref_eco_replay(&q, res->b.lambda_W, q.Vhi, &pp[1])
					       : ref_eco_forward(&q, res->b.lambda_W, &pp[1]);
			if (bad || ref_eco_refit(&q, 2, pp)) {
				snprintf(res->why, sizeof res->why, "cannot fit the grid: %.100s",
					 q.why[0] ? q.why : "no drive");
				rc = -1;
			} else {
				h.fast = res->fast;
				h.lam[0] = res->b.lambda_W;
				h.lam[1] = res->a.lambda_W;
				ref_eco_solve(&q, sched_s, &h, res);
				rc = res->ok ? 0 : -1;
			}
			ref_eco_path_free(&pp[0]);
			ref_eco_path_free(&pp[1]);
		}
		/* the bracketing drives replayed: real drives of the grid */
		struct ref_eco_path pa, pb;
		memset(&pa, 0, sizeof pa);
		memset(&pb, 0, sizeof pb);
		if (!rc && !res->at_min && !res->at_free && q.vlo_ok && q.vhi_ok &&
		    !ref_eco_replay(&q, res->a.lambda_W, q.Vlo, &pa) &&
		    !ref_eco_replay(&q, res->b.lambda_W, q.Vhi, &pb)) {
			res->fa = (struct ref_eco_point){res->a.lambda_W, pa.T_s, pa.J_J, 0};
			res->fb = (struct ref_eco_point){res->b.lambda_W, pb.T_s, pb.J_J, 0};
		}
		/* the drive nearer to the time allowed */
		if (drive && fabs(res->a.T_s - sched_s) < fabs(res->b.T_s - sched_s)) {
			*drive = pa;
			pa = (struct ref_eco_path){0, NULL, NULL, NULL, NULL, 0, 0};
		} else if (drive) {
			*drive = pb;
			pb = (struct ref_eco_path){0, NULL, NULL, NULL, NULL, 0, 0};
		}
		ref_eco_path_free(&pa);
		ref_eco_path_free(&pb);
	}
	ref_eco_free(&q);
	free(tk.p);
	res->cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
	return rc;
}

#endif
