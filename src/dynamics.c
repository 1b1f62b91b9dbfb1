/* dynamics.c - bounce-pitch modes, excitation frequencies and resonance
 * stretches, and the time-domain response of the 1-DOF and 2-DOF body to a
 * vertical track profile at a constant speed or along a run (CVODE; the
 * equations of the response open its section below).
 *
 *   M q'' + C q' + K q = 0,  q = (z, chi),  M = diag(m, J)
 *   K = [k1 + k2,        k1 L1 - k2 L2    ]   C likewise with c1, c2
 *       [k1 L1 - k2 L2,  k1 L1^2 + k2 L2^2]
 * undamped: with A = M^-1/2 K M^-1/2 (symmetric), w^2 are its eigenvalues
 *   (a + d)/2 -+ sqrt(((a - d)/2)^2 + b^2), a = K11/m, b = K12/sqrt(mJ), d = K22/J,
 *   and phi = M^-1/2 psi for its eigenvectors psi;
 * damped: the four roots l of det(l^2 M + l C + K) = 0, a quartic, by
 *   Durand-Kerner; f_d = |Im l|/(2 pi), zeta = -Re l/|l|.
 * Excitation (seed 7.5.1, 7.6.1): f = v / lambda; track ranges 7.5.2. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "ode.h"
#include "trainsim/dynamics.h"

const struct ts_range ts_track_ranges[3] = {
	{"ballast resonance", 40, 140},
	{"railpad resonance", 100, 500},
	{"pinned-pinned resonance", 850, 1200},
};

/* roots of c[0] x^4 + c[1] x^3 + c[2] x^2 + c[3] x + c[4] */
static void quartic_roots(const double *c, double complex *r)
{
	double complex a[4];
	for (int i = 0; i < 4; i++)
		a[i] = c[i + 1] / c[0];
	double complex z0 = 0.4 + 0.9 * I;
	double scale = 1;
	for (int i = 0; i < 4; i++)
		if (cabs(a[i]) > 0)
			scale = fmax(scale, pow(cabs(a[i]), 1.0 / (i + 1)));
	for (int i = 0; i < 4; i++)
		r[i] = scale * cpow(z0, i);
	for (int it = 0; it < 500; it++) {
		double moved = 0;
		for (int i = 0; i < 4; i++) {
			double complex x = r[i];
			double complex p = (((x + a[0]) * x + a[1]) * x + a[2]) * x + a[3];
			double complex q = 1;
			for (int j = 0; j < 4; j++)
				if (j != i)
					q *= x - r[j];
			double complex dx = p / q;
			r[i] = x - dx;
			moved = fmax(moved, cabs(dx) / (cabs(r[i]) + 1e-300));
		}
		if (moved < 1e-15)
			break;
	}
}

enum ts_status ts_dyn_modes(const struct ts_suspension *s, struct ts_mode out[2], struct ts_err *e)
{
	if (!s->present)
		return ts_err_set(e, TS_ERR_INPUT, "the vehicle has no suspension data");
	double m = s->body_mass_kg, J = s->pitch_inertia_kgm2;
	double K11 = s->k1_N_per_m + s->k2_N_per_m;
	double K12 = s->k1_N_per_m * s->L1_m - s->k2_N_per_m * s->L2_m;
	double K22 = s->k1_N_per_m * s->L1_m * s->L1_m + s->k2_N_per_m * s->L2_m * s->L2_m;
	double C11 = s->c1_Ns_per_m + s->c2_Ns_per_m;
	double C12 = s->c1_Ns_per_m * s->L1_m - s->c2_Ns_per_m * s->L2_m;
	double C22 = s->c1_Ns_per_m * s->L1_m * s->L1_m + s->c2_Ns_per_m * s->L2_m * s->L2_m;
	double a = K11 / m, b = K12 / sqrt(m * J), d = K22 / J;
	double mid = (a + d) / 2, rad = sqrt((a - d) * (a - d) / 4 + b * b);
	double w2[2] = {mid - rad, mid + rad};
	double Lm = (s->L1_m + s->L2_m) / 2;
	for (int k = 0; k < 2; k++) {
		/* eigenvector of [[a, b], [b, d]] for w2[k] */
		double pz, pc;
		if (fabs(b) < 1e-14 * (fabs(a) + fabs(d))) {
			int bounce_first = a <= d;
			int is_z = (k == 0) == bounce_first;
			pz = is_z ? 1 : 0;
			pc = is_z ? 0 : 1;
		} else if (fabs(w2[k] - a) > fabs(w2[k] - d)) {
			pz = b, pc = w2[k] - a;
		} else {
			pz = w2[k] - d, pc = b;
		}
		struct ts_mode *o = &out[k];
		o->name = fabs(pz) >= fabs(pc) ? "bounce" : "pitch";
		double z = pz / sqrt(m), chi = pc / sqrt(J);
		double big = fmax(fabs(z), fabs(chi * Lm));
		if (z < 0 || (z == 0 && chi < 0))
			big = -big;
		o->shape_z_m = z / big;
		o->shape_chi_rad = chi / big;
		o->f_hz = w2[k] > 0 ? sqrt(w2[k]) / (2 * TS_PI) : 0;
		o->fd_hz = o->f_hz;
		o->damping_ratio = 0;
	}
	if (C11 > 0 || C22 > 0) {
		/* (m l^2 + C11 l + K11)(J l^2 + C22 l + K22) - (C12 l + K12)^2 */
		double c[5] = {m * J, m * C22 + C11 * J, m * K22 + C11 * C22 + K11 * J - C12 * C12,
			       C11 * K22 + K11 * C22 - 2 * C12 * K12, K11 * K22 - K12 * K12};
		double complex r[4];
		quartic_roots(c, r);
		for (int k = 0; k < 2; k++) {
			double wn = 2 * TS_PI * out[k].f_hz, best = INFINITY;
			for (int i = 0; i < 4; i++) {
				double dist = fabs(cabs(r[i]) - wn);
				if (cimag(r[i]) >= 0 && dist < best) {
					best = dist;
					out[k].fd_hz = fabs(cimag(r[i])) / (2 * TS_PI);
					out[k].damping_ratio = cabs(r[i]) > 0 ? -creal(r[i]) / cabs(r[i]) : 1;
				}
			}
		}
	}
	return TS_OK;
}

/* Append "in NAME (LO-HI Hz)" or "approaches ..." to @buf. */
static void add_range(char *buf, size_t n, int inside, const struct ts_range *g)
{
	size_t l = strlen(buf);
	snprintf(buf + l, n - l, "%s%s %s (%.0f-%.0f Hz)", l ? "; " : "",
		 inside ? "in" : "approaches", g->name, g->lo_hz, g->hi_hz);
}

size_t ts_dyn_excite(double v, const double *wl, const char *const *names, size_t nwl,
		     const struct ts_mode *modes, size_t nmodes, double band,
		     struct ts_excitation *out, size_t max)
{
	size_t n = 0;
	for (size_t i = 0; i < nwl; i++)
		for (int h = 1; h <= 2 && n < max; h++) {
			struct ts_excitation *x = &out[n++];
			memset(x, 0, sizeof *x);
			snprintf(x->source, sizeof x->source, "%s", names[i]);
			x->wavelength_m = wl[i];
			x->harmonic = h;
			x->f_hz = h * v / wl[i];
			double f = x->f_hz;
			for (int r = 0; r < 3; r++) {
				const struct ts_range *g = &ts_track_ranges[r];
				if (f >= g->lo_hz && f <= g->hi_hz)
					add_range(x->meets, sizeof x->meets, 1, g);
				else if ((f < g->lo_hz && f >= g->lo_hz * (1 - band)) ||
					 (f > g->hi_hz && f <= g->hi_hz * (1 + band))) {
					add_range(x->meets, sizeof x->meets, 0, g);
					/* the speed at which it would reach the range */
					double fb = f < g->lo_hz ? g->lo_hz : g->hi_hz;
					size_t l = strlen(x->meets);
					snprintf(x->meets + l, sizeof x->meets - l, ", %s it at %.1f km/h",
						 f < g->lo_hz ? "enters" : "leaves", ts_kmh(fb * wl[i] / h));
				}
			}
			for (size_t k = 0; k < nmodes; k++)
				if (fabs(f - modes[k].f_hz) <= band * modes[k].f_hz) {
					size_t l = strlen(x->meets);
					snprintf(x->meets + l, sizeof x->meets - l,
						 "%snear body %s %.2f Hz (coincides at %.1f km/h)",
						 l ? "; " : "", modes[k].name, modes[k].f_hz,
						 ts_kmh(modes[k].f_hz * wl[i] / h));
				}
		}
	return n;
}

/* ---- resonance stretches along a run ---- */

size_t ts_dyn_stretches(const struct ts_trace_row *tr, size_t nrows, const double *wl,
			const char *const *names, size_t nwl, const struct ts_mode *modes,
			size_t nmodes, double band, struct ts_stretch *out, size_t max)
{
	size_t n = 0;
	for (size_t i = 0; i < nwl; i++)
		for (int h = 1; h <= 2; h++)
			for (size_t k = 0; k < nmodes + 3; k++) {
				double lo, hi;
				char target[64];
				if (k < nmodes) {
					lo = modes[k].f_hz * (1 - band);
					hi = modes[k].f_hz * (1 + band);
					snprintf(target, sizeof target, "body %s %.2f Hz", modes[k].name,
						 modes[k].f_hz);
				} else {
					const struct ts_range *g = &ts_track_ranges[k - nmodes];
					lo = g->lo_hz;
					hi = g->hi_hz;
					snprintf(target, sizeof target, "%s", g->name);
				}
				/* speeds that put this excitation in the band */
				double vlo = lo * wl[i] / h, vhi = hi * wl[i] / h;
				int in = 0;
				double s0 = 0, t0 = 0;
				for (size_t r = 0; r < nrows; r++) {
					double v = tr[r].v_mps;
					int now = tr[r].regime != TS_REG_DWELL && v >= vlo && v <= vhi;
					if (r > 0 && now != in) {
						/* the crossing between rows r-1 and r, with the acceleration
						 * uniform between them (exact for braking at a constant rate) */
						double va = tr[r - 1].v_mps, vb = v;
						double ta = tr[r - 1].t_s, tb = tr[r].t_s, sa = tr[r - 1].s_m;
						double bound = (now ? (va < vlo ? vlo : vhi) : (vb < vlo ? vlo : vhi));
						double sx = now ? tr[r].s_m : sa, tx = now ? tb : ta;
						if (vb != va && tb > ta && tr[r].regime != TS_REG_DWELL &&
						    tr[r - 1].regime != TS_REG_DWELL) {
							double acc = (vb - va) / (tb - ta), tau = (bound - va) / acc;
							if (tau >= 0 && tau <= tb - ta) {
								tx = ta + tau;
								sx = sa + va * tau + acc * tau * tau / 2;
							}
						}
						if (now) {
							s0 = sx;
							t0 = tx;
						} else if (n < max && sx > s0) {
							struct ts_stretch *o = &out[n++];
							snprintf(o->excitation, sizeof o->excitation, "%s x%d",
								 names[i], h);
							snprintf(o->target, sizeof o->target, "%s", target);
							o->from_m = s0;
							o->to_m = sx;
							o->duration_s = tx - t0;
						}
					} else if (r == 0 && now) {
						s0 = tr[0].s_m;
						t0 = tr[0].t_s;
					}
					in = now;
				}
				if (in && n < max && nrows && tr[nrows - 1].s_m > s0) {
					struct ts_stretch *o = &out[n++];
					snprintf(o->excitation, sizeof o->excitation, "%s x%d", names[i], h);
					snprintf(o->target, sizeof o->target, "%s", target);
					o->from_m = s0;
					o->to_m = tr[nrows - 1].s_m;
					o->duration_s = tr[nrows - 1].t_s - t0;
				}
			}
	return n;
}

/* ---- time-domain response (CVODE) ----
 *
 * Heights are measured up here (z, z_w, z_t); the seed (7.4.2, 7.4.3)
 * measures them down: its wheelset equation m_w z_w'' = F_k + F_c - Q_d has
 * the rail's push on the wheel against +z.  With e the body's displacement
 * over a wheelset less the wheelset's, f = k e + c e' the suspension's pull
 * on the body (down) and on the wheelset (up):
 * 1-DOF, q = (z, z'):   m z'' = -k (z - z_w) - c (z' - z_w')
 * 2-DOF, q = (z, z', chi, chi'), e1 = z + chi L1 - z_w1, e2 = z - chi L2 - z_w2:
 *   m z''   = -f1 - f2,  J chi'' = -L1 f1 + L2 f2
 * and the wheelsets' equations give the contact forces
 *   Q_i = Q_i,0 + m_w z_wi'' - f_i        (1-DOF: Q = (m + m_w) g + m z'' + m_w z_w''),
 * the seed's (7.22) with z measured up.  (The seed prints its 2-DOF Q_1,
 * Q_2 with the spring and damper terms' sign opposite to its own wheelset
 * equations; with those equations the loads of a body that follows its
 * wheelsets sum to the weight plus (m + 2 m_w) z'', as they must.)
 * z_wi = z_t(s_i(t)), z_wi' = z_t' v, z_wi'' = z_t'' v^2 + z_t' a;
 * z and chi are measured from static equilibrium.  The wheelsets' vertical
 * acceleration enters only the contact forces, so the right-hand side needs
 * z_t and z_t' only.
 *
 * Along a course the head moves from each row (t_k, s_k, v_k, a_k) with that
 * row's acceleration, changing at the rate j that meets the next row's
 * speed (h = t_{k+1} - t_k, u = t - t_k):
 *   j = 2 (v_{k+1} - v_k - a_k h) / h^2,
 *   a = a_k + j u,  v = v_k + a_k u + j u^2/2,  s = s_k + v_k u + a_k u^2/2 + j u^3/6:
 * exact for cruising, dwelling and braking at a constant rate, v continuous
 * at the rows, a taken from the row after an event (not from the event's
 * other side), and the next row's position met to O(h^4 a'').  (A curve
 * through the positions, such as a cubic Hermite one, would take its
 * acceleration from differences of positions known to the simulator's
 * tolerance, which the short steps at an event amplify beyond any use.)
 * The integrator is restarted at every row. */

struct dyn {
	const struct ts_suspension *s;
	enum ts_dof_model model;
	const struct ts_track_profile *p;
	double m1;     /* 1-DOF: the body's share */
	double v, s0;  /* constant speed: the front wheelset at s0 + v t */
	const struct ts_trace_row *rows; /* or a course (head positions) */
	size_t nrows, k;                 /* k: the current interval, a hint */
	double behind;                   /* front wheelset behind the head */
};

/* The head (or front wheelset) position, speed and acceleration at t. */
static void motion(struct dyn *q, double t, double *s, double *v, double *a)
{
	if (!q->rows) {
		*s = q->s0 + q->v * t;
		*v = q->v;
		*a = 0;
		return;
	}
	const struct ts_trace_row *r = q->rows;
	size_t n = q->nrows, k = q->k;
	while (k + 1 < n && t >= r[k + 1].t_s)
		k++;
	while (k > 0 && t < r[k].t_s)
		k--;
	q->k = k;
	double dt = t - r[k].t_s, v0 = r[k].v_mps, a0 = r[k].a_mps2, j = 0;
	if (k + 1 == n || dt < 0) {
		a0 = 0; /* beyond the course: moving on as it ends or begins */
	} else {
		double h = r[k + 1].t_s - r[k].t_s;
		if (h > 0)
			j = 2 * (r[k + 1].v_mps - v0 - a0 * h) / (h * h);
	}
	*s = r[k].s_m + v0 * dt + a0 * dt * dt / 2 + j * dt * dt * dt / 6;
	*v = v0 + a0 * dt + j * dt * dt / 2;
	*a = a0 + j * dt;
	if (*v < 0) {
		/* not before a stop, but a speed is never negative */
		*v = 0;
		*a = 0;
	}
}

/* Wheelset positions, heights, vertical speeds and accelerations at t;
 * returns the number of wheelsets.  @head (may be NULL) gets s, v, a. */
static int wheels(struct dyn *q, double t, double *pos, double *zw, double *zwd, double *zwdd,
		  double *head)
{
	double s, v, a;
	motion(q, t, &s, &v, &a);
	if (head) {
		head[0] = s;
		head[1] = v;
		head[2] = a;
	}
	int n = q->model == TS_DOF_1 ? 1 : 2;
	pos[0] = s - q->behind;
	pos[1] = pos[0] - (q->s->L1_m + q->s->L2_m);
	for (int i = 0; i < n; i++) {
		double d1 = ts_zt(q->p, pos[i], 1);
		zw[i] = ts_zt(q->p, pos[i], 0);
		zwd[i] = d1 * v;
		zwdd[i] = ts_zt(q->p, pos[i], 2) * v * v + d1 * a;
	}
	return n;
}

/* Accelerations and contact forces at state y, time t (@gravity 0: the
 * right-hand side only needs the accelerations). */
static void dyn_eval(struct dyn *q, double t, const double *y, double *acc, double *Q,
		     double gravity, double *pos, double *head)
{
	const struct ts_suspension *s = q->s;
	double zw[2], zwd[2], zwdd[2], p[2];
	if (!pos)
		pos = p;
	wheels(q, t, pos, zw, zwd, zwdd, head);
	double mw = s->unsprung_mass_kg;
	if (q->model == TS_DOF_1) {
		double f = s->k1_N_per_m * (y[0] - zw[0]) + s->c1_Ns_per_m * (y[1] - zwd[0]);
		acc[0] = -f / q->m1;
		Q[0] = (q->m1 + mw) * gravity - f + mw * zwdd[0];
		return;
	}
	double L1 = s->L1_m, L2 = s->L2_m, m = s->body_mass_kg, J = s->pitch_inertia_kgm2;
	double e1 = y[0] + y[2] * L1 - zw[0], e1d = y[1] + y[3] * L1 - zwd[0];
	double e2 = y[0] - y[2] * L2 - zw[1], e2d = y[1] - y[3] * L2 - zwd[1];
	double f1 = s->k1_N_per_m * e1 + s->c1_Ns_per_m * e1d;
	double f2 = s->k2_N_per_m * e2 + s->c2_Ns_per_m * e2d;
	acc[0] = (-f1 - f2) / m;
	acc[1] = (-L1 * f1 + L2 * f2) / J;
	Q[0] = (mw + m * L2 / (L1 + L2)) * gravity + mw * zwdd[0] - f1;
	Q[1] = (mw + m * L1 / (L1 + L2)) * gravity + mw * zwdd[1] - f2;
}

static int dyn_rhs(double t, const double *y, double *dy, void *data)
{
	struct dyn *q = data;
	double acc[2], Q[2];
	dyn_eval(q, t, y, acc, Q, 0, NULL, NULL);
	dy[0] = y[1];
	dy[1] = acc[0];
	if (q->model == TS_DOF_2) {
		dy[2] = y[3];
		dy[3] = acc[1];
	}
	return 0;
}

static void static_loads(const struct ts_suspension *s, enum ts_dof_model model, double m1,
			 double g, double *q)
{
	double L = s->L1_m + s->L2_m;
	if (model == TS_DOF_1) {
		q[0] = (m1 + s->unsprung_mass_kg) * g;
		return;
	}
	q[0] = (s->unsprung_mass_kg + s->body_mass_kg * s->L2_m / L) * g;
	q[1] = (s->unsprung_mass_kg + s->body_mass_kg * s->L1_m / L) * g;
}

/* The integrator (ode.c: Adams with fixed-point iteration, as the body's
 * equations are not stiff) for @q with the state @y0 at @t0. */
static enum ts_status solver_new(struct ts_ode **ode, struct dyn *q, int ny, double t0,
				 const double *y0, struct ts_err *e)
{
	/* z is a few mm: 1e-10 relative, 1e-14 m absolute */
	struct ts_ode_spec sp = {.n = (size_t)ny, .rhs = dyn_rhs, .data = q, .t0 = t0, .y0 = y0,
				 .rtol = 1e-10, .atol = 1e-14, .max_steps = 1000000};
	return ts_ode_new(&sp, ode, e);
}

enum ts_status ts_dyn_respond(const struct ts_suspension *s, enum ts_dof_model model, double g,
			      double v, double from_m, double distance_m,
			      const struct ts_track_profile *p, struct ts_response *out,
			      struct ts_buf *trace, struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	if (!s->present)
		return ts_err_set(e, TS_ERR_INPUT, "the vehicle has no suspension data");
	if (!(v > 0) || !(distance_m > 0))
		return ts_err_set(e, TS_ERR_INPUT, "the speed and the distance must be positive");
	struct dyn q = {s, model, p, s->body_mass_kg * s->L2_m / (s->L1_m + s->L2_m), v, from_m,
			NULL, 0, 0, 0};
	int nw = model == TS_DOF_1 ? 1 : 2;
	/* start on the profile: body displaced with the wheel, no velocity */
	double y0[4] = {0, 0, 0, 0}, pos[2], zw[2], zwd[2], zwdd[2];
	wheels(&q, 0, pos, zw, zwd, zwdd, NULL);
	y0[0] = model == TS_DOF_1 ? zw[0]
				  : (zw[0] * s->L2_m + zw[1] * s->L1_m) / (s->L1_m + s->L2_m);
	struct ts_ode *ode = NULL;
	enum ts_status st = solver_new(&ode, &q, model == TS_DOF_1 ? 2 : 4, 0, y0, e);
	if (st)
		goto done;
	/* a short wavelength at speed: steps must see every period */
	double period = ts_zt_feature_m(p) / v;
	if ((st = ts_ode_set_max_step(ode, period / 20, e)))
		goto done;
	double T = distance_m / v;
	/* sample 64 points a period (or a dip), for the extremes and the amplitude */
	double dt = period / 64;
	long nsamp = (long)ceil(T / dt);
	if (!(T / dt <= 1e7)) {
		st = ts_err_set(e, TS_ERR_INPUT, "too many periods (%.0f samples); shorten the distance",
				ceil(T / dt));
		goto done;
	}
	static_loads(s, model, q.m1, g, out->q_static_N);
	for (int i = 0; i < nw; i++) {
		out->q_max_N[i] = -INFINITY;
		out->q_min_N[i] = INFINITY;
	}
	/* the steady amplitude from the last ten periods (sine) */
	long nlast = p->kind == TS_ZT_SINE && T > 20 * period ? 640 : 0;
	double fa = 0, fb = 0;
	if (trace)
		ts_buf_printf(trace, "t_s,s_m,z_m,q1_kn,q2_kn\n");
	double t = 0;
	for (long k = 1; k <= nsamp; k++) {
		double tout = (double)k * dt;
		enum ts_ode_stop stop;
		if ((st = ts_ode_step(ode, tout, TS_ODE_TO_TIME, &t, &stop, e)))
			goto done;
		const double *yy = ts_ode_y(ode);
		double acc[2], Q[2];
		dyn_eval(&q, t, yy, acc, Q, g, NULL, NULL);
		for (int i = 0; i < nw; i++) {
			if (Q[i] > out->q_max_N[i])
				out->q_max_N[i] = Q[i];
			if (Q[i] < out->q_min_N[i])
				out->q_min_N[i] = Q[i];
			if (Q[i] <= 0 && !out->contact_lost) {
				out->contact_lost = 1;
				out->contact_lost_at_m = from_m + v * t;
			}
		}
		if (fabs(acc[0]) > out->body_acc_max_mps2)
			out->body_acc_max_mps2 = fabs(acc[0]);
		if (k > nsamp - nlast) {
			double ph = 2 * TS_PI * (from_m + v * t) / p->wavelength_m;
			fa += yy[0] * sin(ph);
			fb += yy[0] * cos(ph);
		}
		if (trace && (k % 4 == 0 || k == nsamp))
			ts_buf_printf(trace, "%.6f,%.4f,%.9f,%.6f,%.6f\n", t, from_m + v * t, yy[0],
				      Q[0] / 1000, nw > 1 ? Q[1] / 1000 : 0.0);
	}
	if (nlast)
		out->body_amplitude_m = 2 * sqrt(fa * fa + fb * fb) / (double)nlast;
	for (int i = 0; i < nw; i++)
		if (out->q_max_N[i] / out->q_static_N[i] > out->dynamic_factor)
			out->dynamic_factor = out->q_max_N[i] / out->q_static_N[i];
	out->steps = ts_ode_steps(ode);
done:
	ts_ode_free(ode);
	return st;
}

/* ---- along a course ---- */

/* at most this many samples: some minutes of work */
#define MAX_SAMPLES 5e7
#define MAX_BINS 100000

void ts_dyn_course_release(struct ts_dyn_course_result *r)
{
	free(r->bins);
	r->bins = NULL;
	r->nbins = 0;
}

static void loads_init(struct ts_dyn_loads *l, double from, double to)
{
	memset(l, 0, sizeof *l);
	l->from_m = from;
	l->to_m = to;
	l->v_min_mps = INFINITY;
	l->v_max_mps = -INFINITY;
	l->q_max_N = -INFINITY;
	l->q_min_N = INFINITY;
}

struct tally {
	const struct ts_dyn_course_opts *o;
	struct ts_dyn_course_result *r;
	double first_bin;   /* floor(from / bin) */
};

/* The bin holding position @x, or NULL outside [from, to]. */
static struct ts_dyn_loads *bin_at(const struct tally *ty, double x)
{
	if (!(x >= ty->o->from_m && x <= ty->o->to_m))
		return NULL;
	double f = floor(x / ty->o->bin_m) - ty->first_bin;
	size_t b = f > 0 ? (size_t)f : 0;
	if (b >= ty->r->nbins)
		b = ty->r->nbins - 1;
	return &ty->r->bins[b];
}

enum { T_QMAX, T_QMIN, T_ACC };

static void note(const struct tally *ty, int what, double val, double x, int ws)
{
	struct ts_dyn_loads *b = bin_at(ty, x);
	if (!b)
		return;
	struct ts_dyn_loads *l[2] = {b, &ty->r->all};
	for (int i = 0; i < 2; i++) {
		if (what == T_QMAX) {
			/* per wheelset: the static loads differ on an asymmetric body */
			double f = val / ty->r->q_static_N[ws - 1];
			if (f > l[i]->dynamic_factor)
				l[i]->dynamic_factor = f;
		}
		if (what == T_QMAX && val > l[i]->q_max_N) {
			l[i]->q_max_N = val;
			l[i]->q_max_at_m = x;
			l[i]->q_max_wheelset = ws;
		} else if (what == T_QMIN && val < l[i]->q_min_N) {
			l[i]->q_min_N = val;
			l[i]->q_min_at_m = x;
			l[i]->q_min_wheelset = ws;
		} else if (what == T_ACC && fabs(val) > l[i]->acc_max_mps2) {
			l[i]->acc_max_mps2 = fabs(val);
			l[i]->acc_max_at_m = x;
		}
	}
}

/* The last two samples of one quantity, for the parabola through three. */
struct series {
	int n;
	double t[2], y[2], x[2];
};

/* The vertex of the parabola through (t0, y0), (t1, y1), (t2, y2) where the
 * middle sample is an extreme: its value and, interpolating the positions
 * linearly in time, its place. */
static void vertex(const double *t, const double *y, const double *x, double *yv, double *xv)
{
	double d0 = t[1] - t[0], d1 = t[2] - t[1];
	double f01 = (y[1] - y[0]) / d0, f12 = (y[2] - y[1]) / d1;
	double f012 = (f12 - f01) / (t[2] - t[0]);
	*yv = y[1];
	*xv = x[1];
	/* only where the samples are about evenly spaced (not across the short
	 * steps at a row of the course, where Q may jump) and the vertex is
	 * nearer the middle sample than the others, as at a smooth peak */
	if (f012 == 0 || d1 > 2 * d0 || d0 > 2 * d1)
		return;
	double ts = (t[0] + t[1]) / 2 - f01 / (2 * f012);
	if (!(ts >= t[1] - d0 / 2 && ts <= t[1] + d1 / 2))
		return;
	*yv = y[0] + f01 * (ts - t[0]) + f012 * (ts - t[0]) * (ts - t[1]);
	int j = ts <= t[1] ? 0 : 1;
	*xv = x[j] + (x[j + 1] - x[j]) * (ts - t[j]) / (t[j + 1] - t[j]);
}

/* Add one sample (t, y at x) of a series: raw extremes, and the refined
 * extreme when the previous sample was one.  @hi, @lo: what to note for a
 * maximum and a minimum. */
static void series_add(const struct tally *ty, struct series *s, double t, double y, double x,
		       int hi, int lo, int ws)
{
	note(ty, hi, y, x, ws);
	note(ty, lo, y, x, ws);
	if (s->n == 2 && t > s->t[1] && s->t[1] > s->t[0]) {
		double tt[3] = {s->t[0], s->t[1], t}, yy[3] = {s->y[0], s->y[1], y};
		double xx[3] = {s->x[0], s->x[1], x}, yv, xv;
		int is_max = yy[1] >= yy[0] && yy[1] >= yy[2] && (yy[1] > yy[0] || yy[1] > yy[2]);
		int is_min = yy[1] <= yy[0] && yy[1] <= yy[2] && (yy[1] < yy[0] || yy[1] < yy[2]);
		if (is_max || is_min) {
			vertex(tt, yy, xx, &yv, &xv);
			note(ty, is_max ? hi : lo, yv, xv, ws);
		}
	}
	if (s->n == 2) {
		s->t[0] = s->t[1];
		s->y[0] = s->y[1];
		s->x[0] = s->x[1];
	}
	int i = s->n == 2 ? 1 : s->n++;
	s->t[i] = t;
	s->y[i] = y;
	s->x[i] = x;
}

/* A contact force at or below zero: the first place of each stretch, where
 * Q crosses zero between the previous sample (@yp at @xp, if any) and this. */
static void contact(const struct tally *ty, const struct series *s, double y, double x, int ws)
{
	if (y > 0)
		return;
	double at = x;
	if (s->n > 0) {
		double yp = s->y[s->n - 1], xp = s->x[s->n - 1];
		if (yp > 0)
			at = xp + (x - xp) * yp / (yp - y);
	}
	struct ts_dyn_loads *b = bin_at(ty, at);
	if (!b)
		b = bin_at(ty, x);
	if (!b)
		return;
	struct ts_dyn_loads *l[2] = {b, &ty->r->all};
	for (int i = 0; i < 2; i++)
		if (!l[i]->contact_lost) {
			l[i]->contact_lost = 1;
			l[i]->contact_lost_wheelset = ws;
			l[i]->contact_lost_at_m = bin_at(ty, at) ? at : x;
		}
}

/* The highest undamped natural frequency of the model, Hz. */
static double highest_mode_hz(const struct ts_suspension *s, enum ts_dof_model model, double m1)
{
	if (model == TS_DOF_1)
		return sqrt(s->k1_N_per_m / m1) / (2 * TS_PI);
	struct ts_mode md[2];
	struct ts_err e;
	ts_err_init(&e);
	if (ts_dyn_modes(s, md, &e))
		return 0;
	return md[1].f_hz;
}

enum ts_status ts_dyn_course(const struct ts_suspension *s, const struct ts_dyn_course_opts *o,
			     const struct ts_trace_row *rows, size_t nrows,
			     const struct ts_track_profile *p, struct ts_dyn_course_result *out,
			     struct ts_buf *trace, struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	if (!s->present)
		return ts_err_set(e, TS_ERR_INPUT, "the vehicle has no suspension data");
	if (nrows < 2)
		return ts_err_set(e, TS_ERR_INPUT, "a driving course needs at least two rows");
	for (size_t i = 0; i < nrows; i++)
		if (!isfinite(rows[i].t_s) || !isfinite(rows[i].s_m) || !isfinite(rows[i].v_mps) ||
		    (i > 0 && rows[i].t_s < rows[i - 1].t_s))
			return ts_err_set(e, TS_ERR_INPUT, "the driving course is not in order of time "
							   "at row %zu", i + 1);
	if (!(o->to_m > o->from_m) || !(o->bin_m > 0) || !isfinite(o->to_m) || !isfinite(o->from_m))
		return ts_err_set(e, TS_ERR_INPUT, "the stretch %g m to %g m in bins of %g m is empty",
				  o->from_m, o->to_m, o->bin_m);
	double first_bin = floor(o->from_m / o->bin_m), nb = ceil(o->to_m / o->bin_m) - first_bin;
	if (!(nb <= MAX_BINS))
		return ts_err_set(e, TS_ERR_INPUT, "%.0f stretches of %g m (expected at most %d); "
						   "take longer ones", nb, o->bin_m, MAX_BINS);
	size_t nbins = nb >= 1 ? (size_t)nb : 1;
	out->bins = calloc(nbins, sizeof *out->bins);
	if (!out->bins)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	out->nbins = nbins;
	for (size_t b = 0; b < nbins; b++)
		loads_init(&out->bins[b], fmax(o->from_m, (first_bin + (double)b) * o->bin_m),
			   fmin(o->to_m, (first_bin + (double)b + 1) * o->bin_m));
	loads_init(&out->all, o->from_m, o->to_m);

	struct dyn q = {s, o->model, p, s->body_mass_kg * s->L2_m / (s->L1_m + s->L2_m), 0, 0,
			rows, nrows, 0, o->behind_m};
	double L = s->L1_m + s->L2_m;
	static_loads(s, o->model, q.m1, o->g, out->q_static_N);
	int nw = o->model == TS_DOF_1 ? 1 : 2;
	double ds = ts_zt_feature_m(p) / 32, f_hi = highest_mode_hz(s, o->model, q.m1);
	double dt_cap = f_hi > 0 ? 1 / (32 * f_hi) : 0.01;
	double t0 = rows[0].t_s, t_end = rows[nrows - 1].t_s;
	double travel = fabs(rows[nrows - 1].s_m - rows[0].s_m);
	double est = travel / ds + (t_end - t0) / dt_cap;
	if (!(ds > 0) || !(est <= MAX_SAMPLES))
		return ts_err_set(e, TS_ERR_INPUT,
				  "the response over %.3f km in steps of %.3g m would take %.3g samples "
				  "(at most %.0e); shorten the run or the stretch", travel / 1000, ds,
				  est, MAX_SAMPLES);

	/* in static equilibrium on the wheelsets, moving with them */
	double pos[2], zw[2], zwd[2], zwdd[2], y0[4] = {0, 0, 0, 0}, head[3];
	wheels(&q, t0, pos, zw, zwd, zwdd, NULL);
	if (nw == 1) {
		y0[0] = zw[0];
		y0[1] = zwd[0];
	} else {
		y0[0] = (zw[0] * s->L2_m + zw[1] * s->L1_m) / L;
		y0[1] = (zwd[0] * s->L2_m + zwd[1] * s->L1_m) / L;
		y0[2] = (zw[0] - zw[1]) / L;
		y0[3] = (zwd[0] - zwd[1]) / L;
	}
	struct ts_ode *ode = NULL;
	enum ts_status st = solver_new(&ode, &q, 2 * nw, t0, y0, e);
	if (st)
		goto done;
	struct tally ty = {o, out, first_bin};
	struct series sq[2] = {{0, {0, 0}, {0, 0}, {0, 0}}, {0, {0, 0}, {0, 0}, {0, 0}}};
	struct series sa = {0, {0, 0}, {0, 0}, {0, 0}};
	if (trace)
		ts_buf_printf(trace, "t_s,s_m,v_kmh,a_mps2,s1_m,zt1_m,zt2_m,z_m,chi_rad,q1_kn,q2_kn,"
				     "body_acc_mps2\n");
	long nsamp = 0;
	int done = 0;
	for (size_t k = 0; k + 1 < nrows && !done; k++) {
		double ta = rows[k].t_s, tb = rows[k + 1].t_s;
		if (!(tb > ta))
			continue;
		out->steps += ts_ode_steps(ode);
		if ((st = ts_ode_reinit(ode, ta, ts_ode_y(ode), e)) ||
		    (st = ts_ode_set_stop_time(ode, tb, e)))
			goto done;
		double t = ta;
		while (t < tb && !done) {
			double s_, v, a;
			motion(&q, t, &s_, &v, &a);
			double dt = v > 0 ? fmin(dt_cap, ds / v) : dt_cap;
			double tout = t + dt;
			if (tout > tb - 1e-9 * dt)
				tout = tb;
			enum ts_ode_stop stop;
			st = ts_ode_set_max_step(ode, tout - t, NULL);
			if (!st)
				st = ts_ode_step(ode, tout, TS_ODE_TO_TIME, &t, &stop, NULL);
			if (st) {
				st = ts_err_set(e, st, "CVODE failed at %.3f s, the head at %.1f m: %s", t,
						s_, ts_ode_why(ode));
				goto done;
			}
			const double *yy = ts_ode_y(ode);
			double acc[2], Q[2];
			dyn_eval(&q, t, yy, acc, Q, o->g, pos, head);
			nsamp++;
			int inside = 0;
			for (int i = 0; i < nw; i++) {
				struct ts_dyn_loads *b = bin_at(&ty, pos[i]);
				if (b) {
					struct ts_dyn_loads *l[2] = {b, &out->all};
					for (int j = 0; j < 2; j++) {
						l[j]->samples++;
						l[j]->v_min_mps = fmin(l[j]->v_min_mps, head[1]);
						l[j]->v_max_mps = fmax(l[j]->v_max_mps, head[1]);
					}
					inside = 1;
				}
				contact(&ty, &sq[i], Q[i], pos[i], i + 1);
				series_add(&ty, &sq[i], t, Q[i], pos[i], T_QMAX, T_QMIN, i + 1);
			}
			/* the body's centre: L1 behind the front wheelset (1-DOF: above it) */
			series_add(&ty, &sa, t, acc[0], nw == 1 ? pos[0] : pos[0] - s->L1_m, T_ACC,
				   T_ACC, 0);
			if (trace && inside && nsamp % 4 == 0) {
				double zt2 = nw > 1 ? ts_zt(p, pos[1], 0) : 0;
				ts_buf_printf(trace, "%.6f,%.4f,%.4f,%.6f,%.4f,%.9f,%.9f,%.9f,%.9f,%.6f,"
						     "%.6f,%.6f\n",
					      t, head[0], ts_kmh(head[1]), head[2], pos[0],
					      ts_zt(p, pos[0], 0), zt2, yy[0], nw > 1 ? yy[2] : 0.0,
					      Q[0] / 1000, nw > 1 ? Q[1] / 1000 : 0.0, acc[0]);
			}
			/* done once the rear wheelset has left the stretch */
			if (pos[nw - 1] > o->to_m)
				done = 1;
		}
	}
	out->steps += ts_ode_steps(ode);
	out->samples = nsamp;
done:
	ts_ode_free(ode);
	return st;
}
