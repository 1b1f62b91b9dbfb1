/* pitch.c - the seed's three-degree-of-freedom wagon with traction
 * (Assignment 2): pitch and wheel-load transfer of a vehicle body under the
 * tractive and braking force of a run, integrated with SUNDIALS CVODE, and
 * the adhesion limit of the most unloaded wheelset.
 *
 * Coordinates, SI, from static equilibrium, in a frame moving with the
 * wheelsets: x forward (the body relative to its wheelsets), z up, chi nose
 * up, so that a body point X ahead of and Z above the centre of mass moves
 * by dx = x - Z chi, dz = z + X chi.  Front wheelset at X = +L1, rear at
 * X = -L2 (stock.h).  The seed's figure takes chi the other way round: its
 * body displacement z - chi L at wheelset 1 (the front) is our z + chi L1,
 * so seed chi = -chi here, seed L = L1 = L2, k = k1 = k2, c = c1 = c2.
 *
 * Forces on the body
 *   springs   P1 = -k1 e1 - c1 e1',  e1 = z + L1 chi - z_w1   (at X = +L1)
 *             P2 = -k2 e2 - c2 e2',  e2 = z - L2 chi - z_w2   (at X = -L2)
 *   rods      R  = -2 k_tr (x + h chi): both at Z = -h, where dx = x + h chi
 *   load      -F(t) at the centre of mass.  F is the force at rail level that
 *             the wheelsets pass to the body through the rods (+ traction,
 *             - braking); what the body passes on (the pull of the vehicles
 *             behind) and its own inertia in the accelerating frame are
 *             taken at the centre of gravity's height.  The wheelsets' own
 *             longitudinal inertia (2 m_w a) is left out: the rods carry F.
 * A force (Fx, Fz) at (X, Z) has the moment X Fz - Z Fx (nose up +): the rods
 * give h R, the springs L1 P1 - L2 P2.
 *
 *   m x''   = R - F
 *   m z''   = P1 + P2
 *   J chi'' = L1 P1 - L2 P2 + h R
 *
 * that is M q'' + C q' + K q = f(t), q = (x, z, chi):
 *   M = diag(m, m, J)
 *   K = [ 2 k_tr     0               2 k_tr h                         ]
 *       [ 0          k1 + k2         k1 L1 - k2 L2                    ]
 *       [ 2 k_tr h   k1 L1 - k2 L2   k1 L1^2 + k2 L2^2 + 2 k_tr h^2   ]
 *   C = [ 0 0 0; 0, c1 + c2, c1 L1 - c2 L2; 0, c1 L1 - c2 L2, c1 L1^2 + c2 L2^2 ]
 *   f = ( -F,
 *         k1 z_w1 + c1 z_w1' + k2 z_w2 + c2 z_w2',
 *         L1 (k1 z_w1 + c1 z_w1') - L2 (k2 z_w2 + c2 z_w2') ).
 *
 * Wheel loads, from each wheelset's vertical balance (seed 7.4.3, with the
 * wheelset acceleration terms; heights measured up, as in dynamics.c: a
 * wheelset accelerating upwards needs more from the rail):
 *   Q1 = (m_w + m L2/(L1 + L2)) g + m_w z_w1'' + P1
 *   Q2 = (m_w + m L1/(L1 + L2)) g + m_w z_w2'' + P2
 * with z_wi = z_t(s_i), z_wi' = z_t' v, z_wi'' = z_t'' v^2 + z_t' a (the speed
 * changes: the seed's v(t) = v0 + a t), the rear wheelset L1 + L2 behind the
 * front.  Load transfer dQ = ((Q2 - Q2s) - (Q1 - Q1s))/2.
 *
 * The quasi-static limit (constant F) and the adhesion limit with load
 * transfer are closed forms: pitch_static.c.
 *
 * Rigid rods (no traction_rod_stiffness: the limit k_tr -> infinity): x =
 * -h chi, the first row gives R = F - m h chi'', and
 *   m z'' = P1 + P2,   (J + m h^2) chi'' = L1 P1 - L2 P2 + F h.
 *
 * The state is integrated piece by piece of the force history (CVODE
 * re-initialised at each piece: the force's slope jumps there).  Extremes
 * are the zeros of chi', dQ', Q1' and Q2' (Q_i' = m_w z_wi''' + P_i', the
 * third derivative of the profile written out here for ts_zt's two shapes):
 * after every CVODE step a sign change is located on CVODE's interpolant of
 * that step (false position), unless the function is at rounding level
 * (CVODE's own root finding stalls on such noise, as a symmetric body's chi'
 * under wheelsets moving in phase); the state is also checked at every step
 * and at both ends of every piece. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "ode.h"
#include "trainsim/pitch.h"

#define ATOL 1e-12                 /* m, rad, m/s, rad/s: far below any response */
#define MAX_STEPS_TOTAL 50000000L  /* the whole history */

enum ts_status ts_pitch_matrices(const struct ts_suspension *s, double M[3][3], double C[3][3],
				 double K[3][3], struct ts_err *e)
{
	enum ts_status st = ts_pitch_need_suspension(s, e);
	if (st)
		return st;
	if (!(s->traction_rod_stiffness_N_per_m > 0))
		return ts_err_set(e, TS_ERR_INPUT, "the suspension gives no traction_rod_stiffness "
						   "(the 3-DOF model needs it)");
	double m = s->body_mass_kg, J = s->pitch_inertia_kgm2, h = s->drawbar_height_m;
	double kt2 = 2 * s->traction_rod_stiffness_N_per_m;
	double k1 = s->k1_N_per_m, k2 = s->k2_N_per_m, c1 = s->c1_Ns_per_m, c2 = s->c2_Ns_per_m;
	double L1 = s->L1_m, L2 = s->L2_m;
	memset(M, 0, 9 * sizeof M[0][0]);
	memset(C, 0, 9 * sizeof C[0][0]);
	memset(K, 0, 9 * sizeof K[0][0]);
	M[0][0] = m;
	M[1][1] = m;
	M[2][2] = J;
	K[0][0] = kt2;
	K[0][2] = K[2][0] = kt2 * h;
	K[1][1] = k1 + k2;
	K[1][2] = K[2][1] = k1 * L1 - k2 * L2;
	K[2][2] = k1 * L1 * L1 + k2 * L2 * L2 + kt2 * h * h;
	C[1][1] = c1 + c2;
	C[1][2] = C[2][1] = c1 * L1 - c2 * L2;
	C[2][2] = c1 * L1 * L1 + c2 * L2 * L2;
	return TS_OK;
}

/* ---- modes ---- */

/* Eigenvalues and eigenvectors (columns of V) of the symmetric n x n A (n
 * <= 3) by cyclic Jacobi rotations; A is destroyed. */
static void jacobi(double A[3][3], int n, double w[3], double V[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			V[i][j] = i == j;
	for (int sweep = 0; sweep < 100; sweep++) {
		double off = 0, diag = 0;
		for (int i = 0; i < n; i++) {
			diag += A[i][i] * A[i][i];
			for (int j = i + 1; j < n; j++)
				off += A[i][j] * A[i][j];
		}
		if (off <= 1e-32 * diag)
			break;
		for (int p = 0; p < n; p++)
			for (int q = p + 1; q < n; q++) {
				if (A[p][q] == 0)
					continue;
				double th = (A[q][q] - A[p][p]) / (2 * A[p][q]);
				double t = (th >= 0 ? 1 : -1) / (fabs(th) + sqrt(th * th + 1));
				double c = 1 / sqrt(t * t + 1), sn = t * c;
				for (int k = 0; k < n; k++) { /* A <- A J */
					double akp = A[k][p], akq = A[k][q];
					A[k][p] = c * akp - sn * akq;
					A[k][q] = sn * akp + c * akq;
				}
				for (int k = 0; k < n; k++) { /* A <- J^T A */
					double apk = A[p][k], aqk = A[q][k];
					A[p][k] = c * apk - sn * aqk;
					A[q][k] = sn * apk + c * aqk;
				}
				for (int k = 0; k < n; k++) {
					double vkp = V[k][p], vkq = V[k][q];
					V[k][p] = c * vkp - sn * vkq;
					V[k][q] = sn * vkp + c * vkq;
				}
			}
	}
	for (int i = 0; i < n; i++)
		w[i] = A[i][i];
}

enum ts_status ts_pitch_modes(const struct ts_suspension *s, struct ts_pitch_mode out[3],
			      size_t *n, struct ts_err *e)
{
	*n = 0;
	enum ts_status st = ts_pitch_need_suspension(s, e);
	if (st)
		return st;
	double m = s->body_mass_kg, J = s->pitch_inertia_kgm2, h = s->drawbar_height_m;
	double Lm = (s->L1_m + s->L2_m) / 2;
	double M[3][3], C[3][3], K[3][3];
	int nd, rigid = !(s->traction_rod_stiffness_N_per_m > 0);
	double mass[3];
	if (rigid) {
		/* q = (z, chi) with x = -h chi */
		nd = 2;
		mass[0] = m;
		mass[1] = J + m * h * h;
		memset(K, 0, sizeof K);
		K[0][0] = s->k1_N_per_m + s->k2_N_per_m;
		K[0][1] = K[1][0] = s->k1_N_per_m * s->L1_m - s->k2_N_per_m * s->L2_m;
		K[1][1] = s->k1_N_per_m * s->L1_m * s->L1_m + s->k2_N_per_m * s->L2_m * s->L2_m;
	} else {
		nd = 3;
		if ((st = ts_pitch_matrices(s, M, C, K, e)))
			return st;
		for (int i = 0; i < 3; i++)
			mass[i] = M[i][i];
	}
	/* A = M^-1/2 K M^-1/2, symmetric; phi = M^-1/2 psi */
	double A[3][3] = {{0}}, V[3][3], w2[3];
	for (int i = 0; i < nd; i++)
		for (int j = 0; j < nd; j++)
			A[i][j] = K[i][j] / sqrt(mass[i] * mass[j]);
	jacobi(A, nd, w2, V);
	int order[3] = {0, 1, 2};
	for (int i = 0; i < nd; i++)
		for (int j = i + 1; j < nd; j++)
			if (w2[order[j]] < w2[order[i]]) {
				int t = order[i];
				order[i] = order[j];
				order[j] = t;
			}
	static const char *const names[] = {"longitudinal", "bounce", "pitch"};
	for (int k = 0; k < nd; k++) {
		int c = order[k];
		double q[3], wgt[3];
		if (rigid) {
			q[1] = V[0][c] / sqrt(mass[0]);
			q[2] = V[1][c] / sqrt(mass[1]);
			q[0] = -h * q[2];
		} else {
			for (int i = 0; i < 3; i++)
				q[i] = V[i][c] / sqrt(mass[i]);
		}
		wgt[0] = m * q[0] * q[0];
		wgt[1] = m * q[1] * q[1];
		wgt[2] = J * q[2] * q[2];
		int big = 0;
		for (int i = 1; i < 3; i++)
			if (wgt[i] > wgt[big])
				big = i;
		double sc[3] = {fabs(q[0]), fabs(q[1]), fabs(q[2]) * Lm};
		int lead = 0;
		for (int i = 1; i < 3; i++)
			if (sc[i] > sc[lead])
				lead = i;
		double norm = sc[lead] > 0 ? sc[lead] : 1;
		if (q[lead] < 0)
			norm = -norm;
		out[k].name = names[big];
		out[k].f_hz = sqrt(w2[c] > 0 ? w2[c] : 0) / (2 * TS_PI);
		for (int i = 0; i < 3; i++)
			out[k].shape[i] = q[i] / norm;
	}
	*n = (size_t)nd;
	return TS_OK;
}

/* ---- force histories ---- */

void ts_pitch_history_init(struct ts_pitch_history *h)
{
	memset(h, 0, sizeof *h);
}

void ts_pitch_history_release(struct ts_pitch_history *h)
{
	free(h->seg);
	memset(h, 0, sizeof *h);
}

enum ts_status ts_pitch_history_add(struct ts_pitch_history *h, const struct ts_pitch_segment *sg,
				    struct ts_err *e)
{
	if (!(sg->t1_s >= sg->t0_s) || (h->n && !(sg->t0_s >= h->seg[h->n - 1].t1_s)))
		return ts_err_set(e, TS_ERR_INPUT, "force history: a piece at %.6g s is out of order",
				  sg->t0_s);
	if (TS_GROW(h->seg, h->cap, h->n + 1, 256))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	h->seg[h->n++] = *sg;
	return TS_OK;
}

/* The available effort of one vehicle of group @g at @v. */
static double unit_available(const struct ts_train *t, size_t g, const struct ts_phys_opts *o,
			     double v)
{
	struct ts_effort ef;
	ts_phys_unit_effort(t->groups[g].v, o, v, &ef);
	return ef.available_N;
}

struct share {
	const struct ts_train *t;
	size_t g;
	const struct ts_phys_opts *o;
	double brake;      /* share of the braking force */
};

/* The force on one vehicle of the group at a course row (+ traction). */
static double row_force(const struct share *sh, const struct ts_trace_row *w)
{
	double f = 0;
	if (w->effort_N > 0 && sh->t->groups[sh->g].v->has_traction) {
		struct ts_effort all;
		ts_phys_effort(sh->t, sh->o, w->v_mps, &all);
		if (all.available_N > 0)
			f = w->effort_N * unit_available(sh->t, sh->g, sh->o, w->v_mps) /
			    all.available_N;
	}
	return f - w->brake_N * sh->brake;
}

enum ts_status ts_pitch_history_from_run(const struct ts_train *t, size_t group,
					 const struct ts_phys_opts *o, const struct ts_sim_result *r,
					 struct ts_pitch_history *h, struct ts_err *e)
{
	if (group >= t->ngroups)
		return ts_err_set(e, TS_ERR_INPUT, "no vehicle group %zu in train '%s'", group,
				  t->spec);
	if (r->ntrace < 2)
		return ts_err_set(e, TS_ERR_INPUT, "the run has no driving course (record it)");
	const struct ts_vehicle *v = t->groups[group].v;
	struct share sh = {t, group, o, 0};
	/* the braking-force model when every vehicle states a force (as sim.c sets it up),
	 * else one deceleration for the whole train: braking by mass */
	int force_brake = t->brake_force_N > 0;
	for (size_t i = 0; i < t->ngroups; i++)
		if (!(t->groups[i].v->brake_force_N > 0))
			force_brake = 0;
	sh.brake = force_brake ? v->brake_force_N / t->brake_force_N : v->mass_kg / t->mass_kg;
	for (size_t i = 0; i + 1 < r->ntrace; i++) {
		const struct ts_trace_row *p = &r->trace[i], *q = &r->trace[i + 1];
		if (!(q->t_s > p->t_s))
			continue;
		struct ts_pitch_segment sg = {p->t_s, q->t_s, p->s_m, q->s_m, p->v_mps, q->v_mps,
					      row_force(&sh, p), 0};
		/* a row written at an event carries the regime that follows it */
		if (q->regime == p->regime)
			sg.f1_N = row_force(&sh, q);
		else if (p->regime == TS_REG_ACCEL && v->has_traction)
			sg.f1_N = unit_available(t, group, o, q->v_mps);
		else
			sg.f1_N = sg.f0_N;
		enum ts_status st = ts_pitch_history_add(h, &sg, e);
		if (st)
			return st;
	}
	return TS_OK;
}

/* ---- the integrator ---- */

struct body {
	const struct ts_suspension *s;
	const struct ts_track_profile *p;
	int rigid;
	double m, J, Jr, h, kt2, g;
	double qs[2];
	const struct ts_pitch_segment *sg;
};

/* State layout: 3-DOF (x, z, chi, x', z', chi'), rigid (z, chi, z', chi'). */
struct eval {
	double F, s, v, a;
	double acc[3];        /* x'', z'', chi'' */
	double q1, q2, dq1, dq2, transfer, dtransfer, rod;
	double x, z, chi, dchi;
};

/* z_t''' of ts_zt's shapes, for the time derivative of the wheel loads */
static double zt3(const struct ts_track_profile *p, double s)
{
	if (p->kind == TS_ZT_SINE) {
		double k = 2 * TS_PI / p->wavelength_m;
		return -p->amplitude_m * k * k * k * cos(k * s);
	}
	double x = s - p->dip_at_m, L = p->dip_length_m;
	if (x < 0 || x > L)
		return 0;
	double k = 2 * TS_PI / L;
	return p->dip_depth_m / 2 * k * k * k * sin(k * x);
}

/* Position, speed, acceleration and jerk of the front wheelset, and F, at t. */
static void kinematics(const struct ts_pitch_segment *sg, double t, double *s, double *v,
		       double *a, double *j, double *F)
{
	double D = sg->t1_s - sg->t0_s;
	if (!(D > 0)) {
		*s = sg->s0_m;
		*v = sg->v0_mps;
		*a = *j = 0;
		*F = sg->f0_N;
		return;
	}
	double u = (t - sg->t0_s) / D;
	double s0 = sg->s0_m, s1 = sg->s1_m, m0 = D * sg->v0_mps, m1 = D * sg->v1_mps;
	*s = (2 * u * u * u - 3 * u * u + 1) * s0 + (u * u * u - 2 * u * u + u) * m0 +
	     (-2 * u * u * u + 3 * u * u) * s1 + (u * u * u - u * u) * m1;
	*v = ((6 * u * u - 6 * u) * s0 + (3 * u * u - 4 * u + 1) * m0 + (-6 * u * u + 6 * u) * s1 +
	      (3 * u * u - 2 * u) * m1) / D;
	*a = ((12 * u - 6) * s0 + (6 * u - 4) * m0 + (-12 * u + 6) * s1 + (6 * u - 2) * m1) / (D * D);
	*j = (12 * s0 + 6 * m0 - 12 * s1 + 6 * m1) / (D * D * D);
	*F = sg->f0_N + (sg->f1_N - sg->f0_N) * u;
}

static void evaluate(const struct body *b, double t, const double *y, struct eval *o)
{
	const struct ts_suspension *s = b->s;
	double jerk;
	kinematics(b->sg, t, &o->s, &o->v, &o->a, &jerk, &o->F);
	double zw[2] = {0, 0}, zw1[2] = {0, 0}, zw2[2] = {0, 0}, zw3[2] = {0, 0};
	if (b->p) {
		double pos[2] = {o->s, o->s - (s->L1_m + s->L2_m)};
		for (int i = 0; i < 2; i++) {
			double d1 = ts_zt(b->p, pos[i], 1), d2 = ts_zt(b->p, pos[i], 2);
			zw[i] = ts_zt(b->p, pos[i], 0);
			zw1[i] = d1 * o->v;
			zw2[i] = d2 * o->v * o->v + d1 * o->a;
			zw3[i] = zt3(b->p, pos[i]) * o->v * o->v * o->v + 3 * d2 * o->v * o->a + d1 * jerk;
		}
	}
	int n = b->rigid ? 2 : 3, iz = b->rigid ? 0 : 1;
	double z = y[iz], chi = y[iz + 1], zd = y[n + iz], chid = y[n + iz + 1];
	double x = b->rigid ? -b->h * chi : y[0];
	double L1 = s->L1_m, L2 = s->L2_m;
	double e1 = z + L1 * chi - zw[0], e1d = zd + L1 * chid - zw1[0];
	double e2 = z - L2 * chi - zw[1], e2d = zd - L2 * chid - zw1[1];
	double p1 = -s->k1_N_per_m * e1 - s->c1_Ns_per_m * e1d;
	double p2 = -s->k2_N_per_m * e2 - s->c2_Ns_per_m * e2d;
	o->acc[1] = (p1 + p2) / b->m;
	if (b->rigid) {
		o->acc[2] = (L1 * p1 - L2 * p2 + o->F * b->h) / b->Jr;
		o->acc[0] = -b->h * o->acc[2];
		o->rod = o->F - b->m * b->h * o->acc[2];
	} else {
		o->rod = -b->kt2 * (x + b->h * chi);
		o->acc[0] = (o->rod - o->F) / b->m;
		o->acc[2] = (L1 * p1 - L2 * p2 + b->h * o->rod) / b->J;
	}
	double e1dd = o->acc[1] + L1 * o->acc[2] - zw2[0];
	double e2dd = o->acc[1] - L2 * o->acc[2] - zw2[1];
	double p1d = -s->k1_N_per_m * e1d - s->c1_Ns_per_m * e1dd;
	double p2d = -s->k2_N_per_m * e2d - s->c2_Ns_per_m * e2dd;
	double mw = s->unsprung_mass_kg;
	o->q1 = b->qs[0] + mw * zw2[0] + p1;
	o->q2 = b->qs[1] + mw * zw2[1] + p2;
	o->dq1 = mw * zw3[0] + p1d;
	o->dq2 = mw * zw3[1] + p2d;
	o->transfer = ((o->q2 - b->qs[1]) - (o->q1 - b->qs[0])) / 2;
	o->dtransfer = (o->dq2 - o->dq1) / 2;
	o->x = x;
	o->z = z;
	o->chi = chi;
	o->dchi = chid;
}

static int body_rhs(double t, const double *y, double *dy, void *data)
{
	const struct body *b = data;
	struct eval ev;
	evaluate(b, t, y, &ev);
	int n = b->rigid ? 2 : 3;
	for (int i = 0; i < n; i++)
		dy[i] = y[n + i];
	if (b->rigid) {
		dy[2] = ev.acc[1];
		dy[3] = ev.acc[2];
	} else {
		for (int i = 0; i < 3; i++)
			dy[3 + i] = ev.acc[i];
	}
	return 0;
}

/* The functions whose zeros are the extremes: chi', dQ', Q1', Q2'. */
enum { R_PITCH, R_TRANSFER, R_Q1, R_Q2, NROOTS };
/* Below these (rad/s, N/s) a function is at rounding level: a sign change
 * there is noise (a symmetric body's chi' under in-phase wheelsets), not an
 * extreme; the same for a change below 1e-9 of the largest value seen. */
static const double root_floor[NROOTS] = {1e-14, 1e-6, 1e-6, 1e-6};
#define ROOT_REL 1e-9

static void root_values(const struct eval *ev, double *g)
{
	g[R_PITCH] = ev->dchi;
	g[R_TRANSFER] = ev->dtransfer;
	g[R_Q1] = ev->dq1;
	g[R_Q2] = ev->dq2;
}

/* The zero of function @i in [ta, tb] (values ga, gb of opposite signs) on
 * CVODE's interpolant of the last step (Illinois false position), and the
 * state there in @ev. */
static void locate(struct body *b, struct ts_ode *ode, int i, double ta, double ga, double tb,
		   double gb, struct eval *ev, double *troot)
{
	double g[NROOTS], y[6];
	int side = 0;
	double t = tb;
	for (int it = 0; it < 100 && tb - ta > 4e-16 * fmax(1, fabs(tb)); it++) {
		t = (ta * gb - tb * ga) / (gb - ga);
		if (!(t > ta && t < tb))
			t = (ta + tb) / 2;
		if (ts_ode_interpolate(ode, t, y, NULL))
			break;
		evaluate(b, t, y, ev);
		root_values(ev, g);
		if (g[i] == 0)
			break;
		if ((g[i] < 0) == (ga < 0)) {
			ta = t;
			ga = g[i];
			if (side == -1)
				gb /= 2;
			side = -1;
		} else {
			tb = t;
			gb = g[i];
			if (side == 1)
				ga /= 2;
			side = 1;
		}
	}
	if (!ts_ode_interpolate(ode, t, y, NULL))
		evaluate(b, t, y, ev);
	*troot = t;
}

static void note(struct ts_pitch_extreme *x, int bigger, double value, int wheelset,
		 const struct eval *ev, double t)
{
	if (x->found && !bigger)
		return;
	x->found = 1;
	x->value = value;
	x->wheelset = wheelset;
	x->t_s = t;
	x->s_m = ev->s;
	x->v_mps = ev->v;
	x->force_N = ev->F;
}

/* Record the state at @t into the phase of the instant and into ALL. */
static void observe(struct ts_pitch_result *r, int *last, const struct eval *ev, double t,
		    double e_lever, struct ts_buf *trace)
{
	if (ev->F > 0)
		*last = TS_PITCH_TRACTION;
	else if (ev->F < 0)
		*last = TS_PITCH_BRAKING;
	int ph[2] = {TS_PITCH_ALL, *last};
	for (int k = 0; k < (*last >= 0 ? 2 : 1); k++) {
		struct ts_pitch_phase *p = &r->phase[ph[k]];
		note(&p->pitch, fabs(ev->chi) > fabs(p->pitch.value), ev->chi, 0, ev, t);
		note(&p->transfer, fabs(ev->transfer) > fabs(p->transfer.value), ev->transfer, 0, ev,
		     t);
		int w = ev->q2 < ev->q1 ? 2 : 1;
		double qmin = w == 2 ? ev->q2 : ev->q1, qmax = w == 2 ? ev->q1 : ev->q2;
		note(&p->min_load, qmin < p->min_load.value, qmin, w, ev, t);
		note(&p->max_load, qmax > p->max_load.value, qmax, 3 - w, ev, t);
		if (fabs(ev->F) > fabs(p->max_force_N)) {
			p->max_force_N = ev->F;
			p->quasi_static_transfer_N = ev->F * e_lever;
		}
	}
	if (trace)
		ts_buf_printf(trace, "%.6f,%.4f,%.4f,%.9g,%.9g,%.9g,%.4f,%.4f\n", t, ev->s, ev->F,
			      ev->x, ev->z, ev->chi, ev->q1, ev->q2);
}

enum ts_status ts_pitch_respond(const struct ts_suspension *s, double g,
				const struct ts_pitch_history *h, const struct ts_track_profile *p,
				double rtol, struct ts_pitch_result *out, struct ts_buf *trace,
				struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	enum ts_status st = ts_pitch_need_suspension(s, e);
	if (st)
		return st;
	if (!h->n)
		return ts_err_set(e, TS_ERR_INPUT, "the force history is empty");
	if (!(rtol > 0))
		rtol = 1e-8;
	struct body b;
	memset(&b, 0, sizeof b);
	b.s = s;
	b.p = p;
	b.rigid = !(s->traction_rod_stiffness_N_per_m > 0);
	b.m = s->body_mass_kg;
	b.J = s->pitch_inertia_kgm2;
	b.h = s->drawbar_height_m;
	b.Jr = b.J + b.m * b.h * b.h;
	b.kt2 = 2 * s->traction_rod_stiffness_N_per_m;
	b.g = g;
	b.sg = &h->seg[0];
	ts_pitch_static_loads(s, g, b.qs);
	out->rigid_rods = b.rigid;
	out->q_static_N[0] = b.qs[0];
	out->q_static_N[1] = b.qs[1];
	double lever = b.h / (s->L1_m + s->L2_m);
	int n = b.rigid ? 2 : 3, ny = 2 * n, iz = b.rigid ? 0 : 1;

	/* at rest on the wheelsets where the history starts (no spring deflected) */
	double y0[6] = {0, 0, 0, 0, 0, 0};
	if (p) {
		double s0 = h->seg[0].s0_m, L = s->L1_m + s->L2_m;
		double z1 = ts_zt(p, s0, 0), z2 = ts_zt(p, s0 - L, 0);
		y0[iz] = (z1 * s->L2_m + z2 * s->L1_m) / L;
		y0[iz + 1] = (z1 - z2) / L;
		if (!b.rigid)
			y0[0] = -b.h * y0[iz + 1];
	}
	struct ts_ode *ode = NULL;
	struct ts_ode_spec sp = {.n = (size_t)ny, .rhs = body_rhs, .data = &b, .t0 = h->seg[0].t0_s,
				 .y0 = y0, .rtol = rtol, .atol = ATOL, .max_steps = 1000000};
	if ((st = ts_ode_new(&sp, &ode, e)))
		goto done;
	const double *yy = ts_ode_y(ode);
	for (int k = 0; k < 3; k++) {
		out->phase[k].min_load.value = INFINITY;
		out->phase[k].max_load.value = -INFINITY;
	}
	if (trace)
		ts_buf_printf(trace, "t_s,s_m,force_n,x_m,z_m,chi_rad,q1_n,q2_n\n");
	int last = -1;
	struct eval ev, er;
	double t = h->seg[0].t0_s, gprev[NROOTS], gnow[NROOTS], gmax[NROOTS] = {0, 0, 0, 0};
	for (size_t k = 0; k < h->n; k++) {
		const struct ts_pitch_segment *sg = &h->seg[k];
		b.sg = sg;
		if (!(sg->t1_s > sg->t0_s))
			continue;
		t = sg->t0_s;
		if ((st = ts_ode_reinit(ode, t, yy, e)) || (st = ts_ode_set_stop_time(ode, sg->t1_s, e)))
			goto done;
		evaluate(&b, t, yy, &ev);
		observe(out, &last, &ev, t, lever, trace);
		root_values(&ev, gprev);
		long ns = 0;
		while (t < sg->t1_s) {
			double tret;
			enum ts_ode_stop stop;
			if ((st = ts_ode_step(ode, sg->t1_s, TS_ODE_ONE_STEP, &tret, &stop, e)))
				goto done;
			ns = ts_ode_steps(ode);
			if (out->steps + ns > MAX_STEPS_TOTAL) {
				st = ts_err_set(e, TS_ERR_SOLVER, "CVODE: more than %ld steps for the body "
								  "(at %.3f s)", MAX_STEPS_TOTAL, tret);
				goto done;
			}
			evaluate(&b, tret, yy, &ev);
			root_values(&ev, gnow);
			/* an extreme inside the step: a sign change above rounding level */
			for (int i = 0; i < NROOTS; i++) {
				double th = fmax(root_floor[i], ROOT_REL * gmax[i]);
				if (gprev[i] * gnow[i] < 0 && fmax(fabs(gprev[i]), fabs(gnow[i])) > th) {
					double tr;
					locate(&b, ode, i, t, gprev[i], tret, gnow[i], &er, &tr);
					observe(out, &last, &er, tr, lever, NULL);
					out->roots++;
				}
				gmax[i] = fmax(gmax[i], fabs(gnow[i]));
				gprev[i] = gnow[i];
			}
			t = tret;
			observe(out, &last, &ev, t, lever, t < sg->t1_s ? NULL : trace);
		}
		out->steps += ns;
		t = sg->t1_s;
	}
	/* the last piece's end */
	evaluate(&b, t, yy, &ev);
	out->final.x_m = ev.x;
	out->final.z_m = ev.z;
	out->final.chi_rad = ev.chi;
	out->final.rod_force_N = ev.rod;
	out->final.q1_N = ev.q1;
	out->final.q2_N = ev.q2;
	out->final.transfer_N = ev.transfer;
	out->final_acc_z_mps2 = ev.acc[1];
done:
	ts_ode_free(ode);
	return st;
}

/* ---- which vehicle ---- */

enum ts_status ts_pitch_pick(const struct ts_train *t, const char *id, size_t *group,
			     struct ts_err *e)
{
	size_t i;
	if (!ts_train_find(t, id, &i, NULL)) {
		if (id)
			return ts_err_set(e, TS_ERR_INPUT, "vehicle '%s' is not in train '%s'", id,
					  t->spec);
		return ts_err_set(e, TS_ERR_INPUT, "no vehicle of train '%s' has a suspension block",
				  t->spec);
	}
	const struct ts_vehicle *v = t->groups[i].v;
	if (!v->suspension.present)
		return ts_err_set(e, TS_ERR_INPUT,
				  "vehicle '%s' has no suspension block (body_mass, "
				  "pitch_inertia, unsprung_mass, front, rear)", v->id);
	*group = i;
	return TS_OK;
}
