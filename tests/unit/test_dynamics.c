/* test_dynamics.c - bounce-pitch modes against the seed's symmetric example
 * (7.4.4) and a hand-solved asymmetric 2x2 eigenproblem, damping, and the
 * excitation frequencies of Assignments 5 and 6; the time-domain response
 * at a constant speed and along a run against closed forms: the steady
 * sine response (1-DOF and 2-DOF) on a run's cruise, the quasi-static limit
 * under a uniform acceleration (the wheelset term z_t' a included), and a
 * sampled sine read back through the spline. */
#include "check.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

#define PI 3.14159265358979323846

static struct ts_suspension body(double m, double J, double k1, double L1, double k2, double L2,
				 double c)
{
	struct ts_suspension s;
	memset(&s, 0, sizeof s);
	s.present = 1;
	s.body_mass_kg = m;
	s.pitch_inertia_kgm2 = J;
	s.k1_N_per_m = k1;
	s.L1_m = L1;
	s.k2_N_per_m = k2;
	s.L2_m = L2;
	s.c1_Ns_per_m = s.c2_Ns_per_m = c;
	s.unsprung_mass_kg = 1500;
	return s;
}


/* ---- the response along a course ---- */

static struct ts_trace_row row(double t, double s, double v, double a)
{
	struct ts_trace_row r;
	memset(&r, 0, sizeof r);
	r.t_s = t;
	r.s_m = s;
	r.v_mps = v;
	r.a_mps2 = a;
	r.regime = a > 0 ? TS_REG_ACCEL : TS_REG_HOLD;
	return r;
}

/* Steady response to z_t = A sin(K s) at speed v (w = K v), closed form:
 * the complex amplitudes Z, X of z and chi solve
 *   [d1 + d2 - w^2 m,      d1 L1 - d2 L2              ] [Z]   [   d1 W1 +    d2 W2]
 *   [d1 L1 - d2 L2,        d1 L1^2 + d2 L2^2 - w^2 J  ] [X] = [L1 d1 W1 - L2 d2 W2]
 * with d_i = k_i + i w c_i and the wheel inputs W1 = A, W2 = A e^{-i K L}
 * (the rear wheelset meets the profile L later); the contact force's
 * dynamic part is m_w z_wi'' - f_i = -m_w w^2 W_i - d_i (Z +- L_i X - W_i).
 * 1-DOF: Z = d1 A / (d1 - w^2 m1) and Q_d = m1 z'' + m_w z_w'' =
 * -w^2 (m1 Z + m_w A). */
struct steady {
	double q_amp[2], acc_amp;
};

static struct steady steady_sine(const struct ts_suspension *s, enum ts_dof_model model,
				 double A, double lam, double v)
{
	struct steady r;
	memset(&r, 0, sizeof r);
	double K = 2 * PI / lam, w = K * v, mw = s->unsprung_mass_kg;
	double complex d1 = s->k1_N_per_m + I * w * s->c1_Ns_per_m;
	double complex d2 = s->k2_N_per_m + I * w * s->c2_Ns_per_m;
	if (model == TS_DOF_1) {
		double m1 = s->body_mass_kg * s->L2_m / (s->L1_m + s->L2_m);
		double complex Z = d1 * A / (d1 - w * w * m1);
		r.q_amp[0] = cabs(w * w * (m1 * Z + mw * A));
		r.acc_amp = w * w * cabs(Z);
		return r;
	}
	double L1 = s->L1_m, L2 = s->L2_m, L = L1 + L2;
	double complex W1 = A, W2 = A * cexp(-I * K * L);
	double complex a11 = d1 + d2 - w * w * s->body_mass_kg, a12 = d1 * L1 - d2 * L2;
	double complex a22 = d1 * L1 * L1 + d2 * L2 * L2 - w * w * s->pitch_inertia_kgm2;
	double complex b1 = d1 * W1 + d2 * W2, b2 = L1 * d1 * W1 - L2 * d2 * W2;
	double complex det = a11 * a22 - a12 * a12;
	double complex Z = (b1 * a22 - a12 * b2) / det, X = (a11 * b2 - a12 * b1) / det;
	r.q_amp[0] = cabs(-mw * w * w * W1 - d1 * (Z + L1 * X - W1));
	r.q_amp[1] = cabs(-mw * w * w * W2 - d2 * (Z - L2 * X - W2));
	r.acc_amp = w * w * cabs(Z);
	return r;
}

/* The seed's body (7.4.4) with the damping of tests/data/stock/damped_coach.yaml. */
static struct ts_suspension damped(void)
{
	return body(32e3, 900e3, 850e3, 8, 850e3, 8, 40e3);
}

/* One stretch's loads against the steady closed form: Q_0 +- the amplitude
 * and the body's acceleration amplitude, within 1e-4 of the amplitude (the
 * parabola through three samples 2 pi/32 apart misses a sine's peak by at
 * most 3.5e-5 of its amplitude, whatever the offset of the peak between
 * them; the integrator adds < 1e-6). */
static void check_steady(const struct ts_dyn_loads *l, const double *q0, const struct steady *c,
			 int nw, const char *what)
{
	double amp = nw == 2 ? fmax(c->q_amp[0], c->q_amp[1]) : c->q_amp[0];
	char buf[96];
	snprintf(buf, sizeof buf, "%s %.0f-%.0f m: Q max", what, l->from_m, l->to_m);
	CHECK_NEAR(l->q_max_N, q0[0] + amp, 1e-4 * amp, 0, buf);
	snprintf(buf, sizeof buf, "%s %.0f-%.0f m: Q min", what, l->from_m, l->to_m);
	CHECK_NEAR(l->q_min_N, q0[0] - amp, 1e-4 * amp, 0, buf);
	snprintf(buf, sizeof buf, "%s %.0f-%.0f m: dynamic factor", what, l->from_m, l->to_m);
	CHECK_NEAR(l->dynamic_factor, 1 + amp / q0[0], 1e-4 * amp / q0[0], 0, buf);
	snprintf(buf, sizeof buf, "%s %.0f-%.0f m: body acceleration", what, l->from_m, l->to_m);
	CHECK_NEAR(l->acc_max_mps2, c->acc_amp, 1e-4 * c->acc_amp, 0, buf);
	CHECK(!l->contact_lost, "%s: contact kept", what);
}

static void test_course_constant(void)
{
	/* a course at 30 m/s for 3 km: two rows; a sine of 2 mm, 20 m (w =
	 * 9.42 rad/s, above the 1-DOF body's 7.29); steady after the first
	 * kilometre (damping ratio 0.17: e^-(0.17 7.29 33) < 1e-17) */
	struct ts_suspension s = damped();
	struct ts_trace_row c[2] = {row(0, 0, 30, 0), row(100, 3000, 30, 0)};
	struct ts_track_profile zt = {.kind = TS_ZT_SINE, .amplitude_m = 0.002, .wavelength_m = 20};
	for (int dof = 0; dof < 2; dof++) {
		enum ts_dof_model m = dof ? TS_DOF_2 : TS_DOF_1;
		struct ts_dyn_course_opts o = {m, 9.81, 0, 1000, 2900, 500};
		struct ts_dyn_course_result r;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_dyn_course(&s, &o, c, 2, &zt, &r, NULL, &e) == TS_OK, "course: %s", e.msg);
		struct steady cf = steady_sine(&s, m, 0.002, 20, 30);
		CHECK(r.nbins == 4, "bins 1000-1500 ... 2500-2900: %zu", r.nbins);
		for (size_t b = 0; b < r.nbins; b++)
			check_steady(&r.bins[b], r.q_static_N, &cf, dof + 1, dof ? "2-DOF" : "1-DOF");
		check_steady(&r.all, r.q_static_N, &cf, dof + 1, "all");
		CHECK_NEAR(r.bins[3].to_m, 2900, 0, 0, "the last bin ends at --to");
		CHECK_NEAR(r.bins[0].v_min_mps, 30, 1e-12, 0, "speed on the stretch");
		ts_dyn_course_release(&r);
	}
	/* 1-DOF by hand (m1 = 16 t, k = 850 kN/m, c = 40 kN s/m, w = 3 pi):
	 *   H = (k + i w c)/(k - m1 w^2 + i w c) = -0.73314 - 1.14382 i, |H| = 1.35861,
	 *   body acceleration w^2 |H| A = 0.24136 m/s2,
	 *   Q amplitude w^2 A |m1 H + m_w| = 88.826 * 0.002 * 20966 = 3724.7 N */
	struct steady cf = steady_sine(&s, TS_DOF_1, 0.002, 20, 30);
	CHECK_NEAR(cf.acc_amp, 0.24136, 1e-5, 0, "1-DOF acceleration amplitude by hand");
	CHECK_NEAR(cf.q_amp[0], 3724.7, 0.5, 0, "1-DOF Q amplitude by hand");
}

static void test_course_run(void)
{
	/* a real run: const_effort + damped_coach on the flat 20 km line holds
	 * 30 m/s (108 km/h) from within the first kilometre to the braking point
	 * 900 m before B; on every 2 km stretch of the cruise from 2 to 18 km the
	 * loads are the steady closed form's */
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stk = ts_stock_open("tests/data/stock");
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.record = 1;
	if (ts_route_load("tests/data/routes/flat.yaml", &rt, &e) ||
	    ts_train_build(stk, "const_effort + damped_coach", &t, &e) ||
	    ts_sim_new(rt, t, &so, &sim, &e) || ts_sim_run(sim, &res, &e)) {
		CHECK(0, "run: %s", e.msg);
		goto done;
	}
	struct ts_suspension s = t->groups[1].v->suspension;
	/* the coach's front wheelset: behind the 20 m loco and half the 26.4 m
	 * coach less L1 = 8 m: 25.2 m behind the head */
	struct ts_track_profile zt = {.kind = TS_ZT_SINE, .amplitude_m = 0.002, .wavelength_m = 20};
	for (int dof = 0; dof < 2; dof++) {
		enum ts_dof_model m = dof ? TS_DOF_2 : TS_DOF_1;
		struct ts_dyn_course_opts o = {m, 9.81, 25.2, 0, 20000, 2000};
		struct ts_dyn_course_result r;
		CHECK(ts_dyn_course(&s, &o, res.trace, res.ntrace, &zt, &r, NULL, &e) == TS_OK,
		      "course: %s", e.msg);
		struct steady cf = steady_sine(&s, m, 0.002, 20, 30);
		CHECK(r.nbins == 10, "ten bins of 2 km: %zu", r.nbins);
		for (size_t b = 1; b + 1 < r.nbins; b++)
			check_steady(&r.bins[b], r.q_static_N, &cf, dof + 1, dof ? "run 2-DOF" : "run 1-DOF");
		/* the first sample on the line: the front wheelset at 0, the head at
		 * 25.2 m, reached under 200 kN against 2500 + 50 v + 10 v^2 N (loco and
		 * coach, tests/data/stock) with m_eff = 100 t 1.05 + 36 t 1.04 =
		 * 142.44 t: s(v) in closed form, inverted by bisection.  With p > 0 > q
		 * the roots of C v^2 + B v + A - F = 0, m_eff v dv/ds = F - A - B v -
		 * C v^2 = C (p - v)(v - q) and v/((p - v)(v - q)) = (p/(p - v) +
		 * q/(v - q))/(p - q) give
		 *   s(v) = m_eff/(C (p - q)) (-p ln((p - v)/p) + q ln((v - q)/(-q)));
		 * sampled within a step of 1/(32 f) s at about 1.4 m/s2 */
		double mef = 142.44e3, Ad = 2500, Bd = 50, Cd = 10, F = 200e3;
		double disc = sqrt(Bd * Bd - 4 * Cd * (Ad - F));
		double pp = (-Bd + disc) / (2 * Cd), qq = (-Bd - disc) / (2 * Cd), lo = 0, hi = 29;
		for (int it = 0; it < 100; it++) {
			double vm = (lo + hi) / 2;
			double sv = mef / (Cd * (pp - qq)) *
				    (-pp * log((pp - vm) / pp) + qq * log((vm - qq) / (-qq)));
			if (sv < 25.2)
				lo = vm;
			else
				hi = vm;
		}
		CHECK_NEAR(r.bins[0].v_min_mps, lo, 1.4 / (32 * 1.16), 0,
			   "the speed where the coach enters the line");
		CHECK_NEAR(r.bins[4].v_max_mps, 30, 1e-9, 0, "cruise at 30 m/s");
		ts_dyn_course_release(&r);
	}
done:
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stk);
	ts_route_free(rt);
}

/* The course trace (columns of ts_dyn_course) against the quasi-static limit
 * along a uniform acceleration from rest, s = a t^2/2: for a wavelength far
 * above v/f of the body's modes the body follows its wheelsets,
 * z = (z_w1 L2 + z_w2 L1)/L, chi = (z_w1 - z_w2)/L (1-DOF: z = z_w), so with
 * the wheelset accelerations z_wi'' = z_t'' v^2 + z_t' a
 *   1-DOF:  Q = Q_0 + (m1 + m_w) z_w''
 *   2-DOF:  Q_1 = Q_1,0 + m_w z_w1'' - f_1,  f_1 = -(m L2 z'' + J chi'')/L,
 *           Q_2 = Q_2,0 + m_w z_w2'' - f_2,  f_2 = -(m L1 z'' - J chi'')/L
 * (from m z'' = -f_1 - f_2, J chi'' = -L1 f_1 + L2 f_2): the loads sum to
 * the weight plus (m + 2 m_w) z'' when the wheelsets move together.  The
 * remainder is
 * the body's lag: a mode's relative deflection e obeys
 * e'' + 2 zeta w_n e' + w_n^2 e = -(its z''), so e = -z''/w_n^2 + ... and
 * the force misses by m e'' = -m z''''/w_n^2; for z_w = A sin(phi),
 * phi = K s: |z''''| <= A (phi'^4 + 6 phi'^2 phi'' + 3 phi''^2) (phi' = K v,
 * phi'' = K a).  Tolerance: twice that with the whole body's mass and the
 * lowest mode (bounce, 1.16 Hz). */
static void test_course_ramp(void)
{
	struct ts_suspension s = damped();
	double acc = 0.5, T = 60, A = 0.05, lam = 1000, K = 2 * PI / lam;
	/* rows every 5 s of s = a t^2/2 (exact in the course's motion) */
	struct ts_trace_row c[13];
	for (int i = 0; i <= 12; i++) {
		double t = 5.0 * i;
		c[i] = row(t, acc * t * t / 2, acc * t, i < 12 ? acc : 0);
	}
	struct ts_track_profile zt = {.kind = TS_ZT_SINE, .amplitude_m = A, .wavelength_m = lam};
	double vmax = acc * T, p1 = K * vmax, p2 = K * acc;
	double z4 = A * (pow(p1, 4) + 6 * p1 * p1 * p2 + 3 * p2 * p2);
	double wn = 2 * PI * 1.16;
	double tol = 2 * s.body_mass_kg * z4 / (wn * wn);
	/* here 0.118 N; what it tells apart: the z_t' a term alone is
	 * (m1 + m_w) A K a = 17.5e3 * 0.05 * 0.006283 * 0.5 = 2.75 N (1-DOF) */
	CHECK(tol < 0.2 && (16e3 + 1500) * A * K * acc > 10 * tol, "tolerance %.3f N", tol);
	for (int dof = 0; dof < 2; dof++) {
		enum ts_dof_model m = dof ? TS_DOF_2 : TS_DOF_1;
		struct ts_dyn_course_opts o = {m, 9.81, 0, 0, 900, 100};
		struct ts_dyn_course_result r;
		struct ts_buf b = TS_BUF_INIT;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_dyn_course(&s, &o, c, 13, &zt, &r, &b, &e) == TS_OK, "ramp: %s", e.msg);
		double L1 = s.L1_m, L2 = s.L2_m, L = L1 + L2, mw = s.unsprung_mass_kg;
		double m1 = s.body_mass_kg * L2 / L, worst = 0, worst_no_a = 0, newton = 0;
		int n = 0;
		char *line = b.data ? strchr(b.data, '\n') : NULL;
		while (line && *++line) {
			double f[12];
			if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &f[0], &f[1],
				   &f[2], &f[3], &f[4], &f[5], &f[6], &f[7], &f[8], &f[9], &f[10],
				   &f[11]) != 12)
				break;
			line = strchr(line, '\n');
			double t = f[0];
			/* after the start's transient (decayed by e^-(0.17 7.3 10)), before
			 * the last row, where the acceleration ends */
			if (t < 10 || t >= T)
				continue;
			double v = acc * t, sw[2] = {acc * t * t / 2, acc * t * t / 2 - L};
			double zdd[2][2]; /* [with z_t' a][wheelset] */
			for (int i = 0; i < 2; i++) {
				double d1 = A * K * cos(K * sw[i]), d2 = -A * K * K * sin(K * sw[i]);
				zdd[1][i] = d2 * v * v + d1 * acc;
				zdd[0][i] = d2 * v * v;
			}
			/* Newton for the whole vehicle, at every instant and whatever the
			 * model's formulas: the loads above the static ones accelerate the
			 * body and the wheelsets, sum Q_d = m_b z'' + m_w sum z_wi''
			 * (m_b = m1 for the 1-DOF body share) */
			double sum_qd = f[9] * 1000 - r.q_static_N[0], mb = dof ? s.body_mass_kg : m1;
			double inertia = mb * f[11] + mw * zdd[1][0];
			if (dof) {
				sum_qd += f[10] * 1000 - r.q_static_N[1];
				inertia += mw * zdd[1][1];
			}
			newton = fmax(newton, fabs(sum_qd - inertia));
			for (int with_a = 0; with_a < 2; with_a++) {
				const double *w = zdd[with_a];
				double q[2];
				if (m == TS_DOF_1) {
					q[0] = r.q_static_N[0] + (m1 + mw) * w[0];
				} else {
					double zc = (w[0] * L2 + w[1] * L1) / L, ch = (w[0] - w[1]) / L;
					double f1 = -(s.body_mass_kg * L2 * zc + s.pitch_inertia_kgm2 * ch) / L;
					double f2 = -(s.body_mass_kg * L1 * zc - s.pitch_inertia_kgm2 * ch) / L;
					q[0] = r.q_static_N[0] + mw * w[0] - f1;
					q[1] = r.q_static_N[1] + mw * w[1] - f2;
				}
				for (int i = 0; i <= dof; i++) {
					double d = fabs(f[9 + i] * 1000 - q[i]);
					if (with_a)
						worst = fmax(worst, d);
					else
						worst_no_a = fmax(worst_no_a, d);
				}
			}
			n++;
		}
		CHECK(n > 400, "%d samples after 10 s", n);
		/* the trace prints Q to 1e-3 N and z'' to 1e-6 m/s2 (0.032 N of body) */
		CHECK(newton <= 0.05, "%s ramp: sum of Q_d = the vehicle's inertia (worst %.4f N)",
		      dof ? "2-DOF" : "1-DOF", newton);
		CHECK(worst <= tol, "%s ramp: Q within %.3f N of the quasi-static limit (worst %.4f N)",
		      dof ? "2-DOF" : "1-DOF", tol, worst);
		CHECK(worst_no_a > 10 * tol, "%s ramp: without z_t' a it would miss by %.3f N",
		      dof ? "2-DOF" : "1-DOF", worst_no_a);
		ts_buf_release(&b);
		ts_dyn_course_release(&r);
	}
}

/* A sine sampled every lambda/40 and read back as a natural cubic spline
 * (from arrays and through a CSV file) against the sine itself, at a
 * constant speed.  The spline errs in z by (5/384) theta^4 a and in z' by
 * theta^3/24 a k (theta = 2 pi/40), which move the body by less than 2e-4 of
 * its response; in z'' by theta^2/12 at the knots and up to theta^2/8 more
 * between them (z'' is piecewise linear), which enters Q through
 * m_w z'' v^2: tolerance 5 theta^2/24 m_w w^2 a + 2e-4 of the Q swing. */
static void test_sampled_sine(void)
{
	struct ts_suspension s = damped();
	double a = 0.002, lam = 20, v = 30, h = lam / 40, th = 2 * PI / 40, w = 2 * PI * v / lam;
	size_t n = (size_t)(900 / h) + 1;
	double *xs = malloc(n * sizeof *xs), *zs = malloc(n * sizeof *zs);
	for (size_t i = 0; i < n; i++) {
		xs[i] = -100 + (double)i * h;
		zs[i] = a * sin(2 * PI * xs[i] / lam);
	}
	char path[] = "/tmp/trainsim_sine_XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	if (f) {
		fprintf(f, "position_m,z_mm\n");
		for (size_t i = 0; i < n; i++)
			fprintf(f, "%.17g,%.17g\n", xs[i], zs[i] * 1000);
		fclose(f);
	}
	struct ts_err e;
	ts_err_init(&e);
	struct ts_zt_table *tab = NULL, *tab2 = NULL;
	CHECK(ts_zt_table_new(xs, zs, n, &tab, &e) == TS_OK, "table: %s", e.msg);
	CHECK(ts_zt_table_load(path, &tab2, &e) == TS_OK, "csv: %s", e.msg);
	remove(path);
	free(xs);
	free(zs);
	if (!tab || !tab2) {
		ts_zt_table_free(tab);
		ts_zt_table_free(tab2);
		return;
	}
	struct ts_track_profile sine = {.kind = TS_ZT_SINE, .amplitude_m = a, .wavelength_m = lam};
	struct ts_track_profile p1 = {.kind = TS_ZT_TABLE, .table = tab};
	struct ts_track_profile p2 = {.kind = TS_ZT_TABLE, .table = tab2};
	struct ts_trace_row c[2] = {row(0, 0, v, 0), row(20, 20 * v, v, 0)};
	for (int dof = 0; dof < 2; dof++) {
		enum ts_dof_model m = dof ? TS_DOF_2 : TS_DOF_1;
		/* along a course (extremes refined between samples, so that the
		 * sine's coarser sampling does not count) */
		struct ts_dyn_course_opts o = {m, 9.81, 0, 0, 580, 580};
		struct ts_dyn_course_result r0, r1;
		CHECK(ts_dyn_course(&s, &o, c, 2, &sine, &r0, NULL, &e) == TS_OK, "%s", e.msg);
		CHECK(ts_dyn_course(&s, &o, c, 2, &p1, &r1, NULL, &e) == TS_OK, "%s", e.msg);
		double swing = r0.all.q_max_N - r0.all.q_min_N;
		double tq = 5 * th * th / 24 * s.unsprung_mass_kg * w * w * a + 2e-4 * swing;
		CHECK_NEAR(r1.all.q_max_N, r0.all.q_max_N, tq, 0, "sampled sine: Q max");
		CHECK_NEAR(r1.all.q_min_N, r0.all.q_min_N, tq, 0, "sampled sine: Q min");
		CHECK_NEAR(r1.all.acc_max_mps2, r0.all.acc_max_mps2, 2e-4 * r0.all.acc_max_mps2, 0,
			   "sampled sine: body acceleration");
		ts_dyn_course_release(&r0);
		ts_dyn_course_release(&r1);
		/* at a constant speed: the CSV file reads as the arrays */
		struct ts_response q0, q1, q2;
		ts_dyn_respond(&s, m, 9.81, v, 0, 600, &sine, &q0, NULL, &e);
		CHECK(ts_dyn_respond(&s, m, 9.81, v, 0, 600, &p1, &q1, NULL, &e) == TS_OK, "%s", e.msg);
		CHECK(ts_dyn_respond(&s, m, 9.81, v, 0, 600, &p2, &q2, NULL, &e) == TS_OK, "%s", e.msg);
		for (int i = 0; i <= dof; i++)
			CHECK_NEAR(q2.q_max_N[i], q1.q_max_N[i], 1e-9 * q1.q_max_N[i], 0,
				   "the CSV file reads as the arrays");
		/* and the sine's steady amplitude is the closed form's |Z| */
		struct steady cf = steady_sine(&s, m, a, lam, v);
		CHECK_NEAR(q0.body_amplitude_m, cf.acc_amp / (w * w), 0, 1e-4,
			   "steady body amplitude = |Z|");
	}
	ts_zt_table_free(tab);
	ts_zt_table_free(tab2);
}

static void test_course_errors(void)
{
	struct ts_suspension s = damped();
	struct ts_trace_row c[2] = {row(0, 0, 30, 0), row(100, 3000, 30, 0)};
	struct ts_track_profile zt = {.kind = TS_ZT_SINE, .amplitude_m = 0.002, .wavelength_m = 20};
	struct ts_dyn_course_opts o = {TS_DOF_1, 9.81, 0, 1000, 1000, 500};
	struct ts_dyn_course_result r;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_dyn_course(&s, &o, c, 2, &zt, &r, NULL, &e) == TS_ERR_INPUT, "empty stretch");
	ts_dyn_course_release(&r);
	struct ts_trace_row back[2] = {row(5, 0, 30, 0), row(1, 3000, 30, 0)};
	o.to_m = 2000;
	ts_err_init(&e);
	CHECK(ts_dyn_course(&s, &o, back, 2, &zt, &r, NULL, &e) == TS_ERR_INPUT, "time goes back");
	ts_dyn_course_release(&r);
	/* a dip deep enough to lift the wheel: 30 mm over 2 m at 30 m/s; the
	 * loss is placed inside the dip */
	struct ts_track_profile dip = {.kind = TS_ZT_DIP, .dip_at_m = 1500, .dip_length_m = 2,
				       .dip_depth_m = 0.03};
	ts_err_init(&e);
	CHECK(ts_dyn_course(&s, &o, c, 2, &dip, &r, NULL, &e) == TS_OK, "dip: %s", e.msg);
	CHECK(r.all.contact_lost && r.all.contact_lost_at_m >= 1500 &&
	      r.all.contact_lost_at_m <= 1502, "contact lost in the dip at %.3f m",
	      r.all.contact_lost_at_m);
	CHECK(r.nbins == 2 && r.bins[1].contact_lost && !r.bins[0].contact_lost,
	      "in the bin of the dip");
	ts_dyn_course_release(&r);
	/* the limits: 2000 km of a 1 m sine at 1/32 m a sample is 6.4e7 samples,
	 * and 4e4 s at 32 a period of the 1.16 Hz body 1.48e6 more: 6.55e7 (at
	 * most 5e7); 200 km in stretches of 1 m is 2e5 (at most 1e5) */
	struct ts_trace_row far[2] = {row(0, 0, 50, 0), row(4e4, 2e6, 50, 0)};
	struct ts_track_profile fine = {.kind = TS_ZT_SINE, .amplitude_m = 0.001, .wavelength_m = 1};
	struct ts_dyn_course_opts lo = {TS_DOF_1, 9.81, 0, 0, 2e6, 1e4};
	ts_err_init(&e);
	CHECK(ts_dyn_course(&s, &lo, far, 2, &fine, &r, NULL, &e) == TS_ERR_INPUT &&
	      strstr(e.msg, "would take 6.55e+07 samples (at most 5e+07)"), "samples: %s", e.msg);
	ts_dyn_course_release(&r);
	struct ts_dyn_course_opts many = {TS_DOF_1, 9.81, 0, 0, 2e5, 1};
	ts_err_init(&e);
	CHECK(ts_dyn_course(&s, &many, far, 2, &zt, &r, NULL, &e) == TS_ERR_INPUT &&
	      strstr(e.msg, "200000 stretches of 1 m (expected at most 100000)"), "bins: %s", e.msg);
	ts_dyn_course_release(&r);
	/* no suspension data */
	struct ts_suspension none;
	memset(&none, 0, sizeof none);
	ts_err_init(&e);
	CHECK(ts_dyn_course(&none, &o, c, 2, &zt, &r, NULL, &e) == TS_ERR_INPUT, "no suspension");
	ts_dyn_course_release(&r);
}

int main(void)
{
	check_traps();
	struct ts_err e;
	ts_err_init(&e);
	struct ts_mode md[2];
	/* seed 7.4.4: sqrt(2 * 850e3 / 32e3)/(2 pi) = 1.16 Hz, sqrt(2 * 850e3 * 64 / 900e3)/(2 pi) = 1.75 Hz */
	struct ts_suspension s = body(32e3, 900e3, 850e3, 8, 850e3, 8, 0);
	CHECK(ts_dyn_modes(&s, md, &e) == TS_OK, "modes: %s", e.msg);
	CHECK_NEAR(md[0].f_hz, sqrt(2 * 850e3 / 32e3) / (2 * PI), 1e-12, 0, "bounce");
	CHECK_NEAR(md[0].f_hz, 1.16, 0.005, 0, "seed: 1.16 Hz bounce");
	CHECK_NEAR(md[1].f_hz, sqrt(2 * 850e3 * 64 / 900e3) / (2 * PI), 1e-12, 0, "pitch");
	CHECK_NEAR(md[1].f_hz, 1.75, 0.005, 0, "seed: 1.75 Hz pitch");
	CHECK_STR(md[0].name, "bounce", "first mode");
	CHECK_STR(md[1].name, "pitch", "second mode");
	CHECK_NEAR(md[0].shape_chi_rad, 0, 1e-12, 0, "symmetric: bounce has no pitch");
	CHECK_NEAR(md[1].shape_z_m, 0, 1e-12, 0, "symmetric: pitch has no bounce");

	/* asymmetric, by hand: m = 30 t, J = 1e6 kg m2, k1 = 1 MN/m at L1 = 9 m,
	 * k2 = 0.8 MN/m at L2 = 7 m: K11 = 1.8e6, K12 = 9e6 - 5.6e6 = 3.4e6,
	 * K22 = 81e6 + 39.2e6 = 120.2e6; a = 60, d = 120.2, b = 3.4e6/sqrt(3e10);
	 * w^2 = 90.1 -+ sqrt(30.1^2 + b^2) = 54.1650, 126.0350 -> 1.17133, 1.78676 Hz */
	s = body(30e3, 1e6, 1e6, 9, 0.8e6, 7, 0);
	ts_dyn_modes(&s, md, &e);
	double b = 3.4e6 / sqrt(3e10), rad = sqrt(30.1 * 30.1 + b * b);
	CHECK_NEAR(md[0].f_hz, sqrt(90.1 - rad) / (2 * PI), 1e-12, 1e-12, "asymmetric mode 1");
	CHECK_NEAR(md[1].f_hz, sqrt(90.1 + rad) / (2 * PI), 1e-12, 1e-12, "asymmetric mode 2");
	CHECK_NEAR(md[0].f_hz, 1.17133, 1e-5, 0, "asymmetric mode 1 ~ 1.1713 Hz");
	CHECK_NEAR(md[1].f_hz, 1.78676, 1e-5, 0, "asymmetric mode 2 ~ 1.7868 Hz");
	/* both satisfy det(K - w^2 M) = m J w^4 - (m K22 + J K11) w^2 + K11 K22 - K12^2 = 0 */
	for (int k = 0; k < 2; k++) {
		double w2 = pow(2 * PI * md[k].f_hz, 2);
		double det = 30e3 * 1e6 * w2 * w2 - (30e3 * 120.2e6 + 1e6 * 1.8e6) * w2 +
			     1.8e6 * 120.2e6 - 3.4e6 * 3.4e6;
		CHECK_NEAR(det / (1.8e6 * 120.2e6), 0, 1e-9, 0, "characteristic polynomial");
		/* the shape solves (K - w^2 M) phi = 0: first row */
		double r = (1.8e6 - w2 * 30e3) * md[k].shape_z_m + 3.4e6 * md[k].shape_chi_rad;
		CHECK_NEAR(r / 1.8e6, 0, 1e-9, 0, "mode shape");
	}
	CHECK(md[0].shape_chi_rad != 0 && md[0].shape_z_m != 0, "asymmetry couples bounce and pitch");

	/* damping: symmetric, bounce uncoupled: zeta = 2c / (2 sqrt(2k m)), f_d = f sqrt(1 - zeta^2) */
	double c = 20e3;
	s = body(32e3, 900e3, 850e3, 8, 850e3, 8, c);
	ts_dyn_modes(&s, md, &e);
	double zeta = 2 * c / (2 * sqrt(2 * 850e3 * 32e3));
	CHECK_NEAR(md[0].damping_ratio, zeta, 1e-9, 0, "bounce damping ratio");
	CHECK_NEAR(md[0].fd_hz, md[0].f_hz * sqrt(1 - zeta * zeta), 1e-9, 0, "damped bounce frequency");
	/* pitch: zeta = 2 c L^2 / (2 sqrt(2 k L^2 J)) */
	double zp = 2 * c * 64 / (2 * sqrt(2 * 850e3 * 64 * 900e3));
	CHECK_NEAR(md[1].damping_ratio, zp, 1e-9, 0, "pitch damping ratio");

	/* Assignment 5: 160 km/h, sleepers 0.60 m: 44.444/0.6 = 74.07 Hz (ballast 40-140 Hz);
	 * corrugation 0.18 m: 246.9 Hz (railpad 100-500 Hz); at 80 km/h: 37.04 Hz (just below
	 * the ballast range) and 123.5 Hz (ballast and railpad) */
	double wl[2] = {0.6, 0.18};
	const char *nm[2] = {"sleeper passing", "corrugation"};
	struct ts_excitation x[4];
	size_t n = ts_dyn_excite(160 / 3.6, wl, nm, 2, NULL, 0, 0.1, x, 4);
	CHECK(n == 4, "two wavelengths, two harmonics");
	CHECK_NEAR(x[0].f_hz, 160 / 3.6 / 0.6, 1e-9, 0, "sleeper passing at 160 km/h");
	CHECK_NEAR(x[0].f_hz, 74.07, 0.005, 0, "74.07 Hz");
	CHECK(strstr(x[0].meets, "in ballast resonance") != NULL, "74 Hz in ballast: %s", x[0].meets);
	CHECK_NEAR(x[2].f_hz, 246.91, 0.005, 0, "corrugation at 160 km/h");
	CHECK(strstr(x[2].meets, "in railpad resonance") != NULL, "247 Hz in railpad: %s", x[2].meets);
	n = ts_dyn_excite(80 / 3.6, wl, nm, 2, NULL, 0, 0.1, x, 4);
	CHECK_NEAR(x[0].f_hz, 37.04, 0.005, 0, "sleeper passing at 80 km/h");
	CHECK(strstr(x[0].meets, "approaches ballast resonance") != NULL &&
	      strstr(x[0].meets, "enters it at 86.4 km/h") != NULL, "37 Hz below ballast: %s", x[0].meets);
	CHECK_NEAR(x[2].f_hz, 123.46, 0.005, 0, "corrugation at 80 km/h");
	CHECK(strstr(x[2].meets, "in ballast") && strstr(x[2].meets, "in railpad"),
	      "123 Hz in both: %s", x[2].meets);
	/* a vehicle mode: 0.6 m at 2.5 km/h gives 1.157 Hz, near the 1.16 Hz bounce */
	s = body(32e3, 900e3, 850e3, 8, 850e3, 8, 0);
	ts_dyn_modes(&s, md, &e);
	n = ts_dyn_excite(2.5 / 3.6, wl, nm, 1, md, 2, 0.1, x, 4);
	CHECK(strstr(x[0].meets, "near body bounce 1.16 Hz") != NULL, "mode: %s", x[0].meets);
	/* Assignment 6: at 100 km/h, 1.1 Hz: 27.78/1.1 = 25.25 m; 4.5 Hz: 6.17 m */
	CHECK_NEAR(100 / 3.6 / 1.1, 25.25, 0.005, 0, "Assignment 6: 25.25 m");
	CHECK_NEAR(100 / 3.6 / 4.5, 6.17, 0.005, 0, "Assignment 6: 6.17 m");
	/* the 1-DOF response to a sine reaches the steady amplitude of base excitation:
	 * |Z/A| = sqrt((k^2 + (c w)^2) / ((k - m w^2)^2 + (c w)^2)); here m = 32 t * 8/16 = 16 t,
	 * k = 850 kN/m, c = 20 kN s/m, lambda = 20 m at 20 m/s: w = 2 pi */
	s = body(32e3, 900e3, 850e3, 8, 850e3, 8, 20e3);
	struct ts_track_profile zt = {.kind = TS_ZT_SINE, .amplitude_m = 0.002, .wavelength_m = 20};
	struct ts_response rs;
	CHECK(ts_dyn_respond(&s, TS_DOF_1, 9.81, 20, 0, 800, &zt, &rs, NULL, &e) == TS_OK, "1-DOF: %s",
	      e.msg);
	double w = 2 * PI, m1 = 16e3, k = 850e3, cc = 20e3;
	double tr = sqrt((k * k + cc * w * cc * w) / ((k - m1 * w * w) * (k - m1 * w * w) + cc * w * cc * w));
	CHECK_NEAR(rs.body_amplitude_m, 0.002 * tr, 0, 1e-4, "steady amplitude = transmissibility x a");
	/* at rest (a flat track): the static contact force (m + m_w) g, and nothing moves */
	struct ts_track_profile flat = {.kind = TS_ZT_SINE, .amplitude_m = 0, .wavelength_m = 20};
	ts_dyn_respond(&s, TS_DOF_1, 9.81, 20, 0, 100, &flat, &rs, NULL, &e);
	CHECK_NEAR(rs.q_static_N[0], (16e3 + 1500) * 9.81, 1e-9, 0, "1-DOF static load (m + m_w) g");
	CHECK_NEAR(rs.q_max_N[0], rs.q_static_N[0], 1e-6, 0, "flat track: Q stays static (max)");
	CHECK_NEAR(rs.q_min_N[0], rs.q_static_N[0], 1e-6, 0, "flat track: Q stays static (min)");
	/* 2-DOF at rest: the two wheel loads sum to the static weight (m + 2 m_w) g */
	s = body(30e3, 1e6, 1e6, 9, 0.8e6, 7, 15e3);
	ts_dyn_respond(&s, TS_DOF_2, 9.81, 20, 0, 100, &flat, &rs, NULL, &e);
	CHECK_NEAR(rs.q_static_N[0] + rs.q_static_N[1], (30e3 + 2 * 1500) * 9.81, 1e-9, 0,
		   "2-DOF static loads sum to the weight");
	CHECK_NEAR(rs.q_static_N[0], (1500 + 30e3 * 7 / 16) * 9.81, 1e-9, 0, "front share m L2/(L1+L2)");
	CHECK_NEAR(rs.q_max_N[0] + rs.q_max_N[1], (30e3 + 2 * 1500) * 9.81, 1e-6, 0,
		   "2-DOF at rest: loads stay static");
	/* a dip raises the dynamic factor above 1 */
	struct ts_track_profile dip = {.kind = TS_ZT_DIP, .dip_at_m = 50, .dip_length_m = 2,
					.dip_depth_m = 0.005};
	ts_dyn_respond(&s, TS_DOF_2, 9.81, 40, 0, 150, &dip, &rs, NULL, &e);
	CHECK(rs.dynamic_factor > 1, "a 5 mm dip loads the wheels (factor %.3f)", rs.dynamic_factor);
	/* resonance stretches along a run: the constant-effort test train on the level
	 * 20 km line (see test_sim.c) holds 30 m/s; sleeper passing at 0.6 m is in the
	 * ballast range (40-140 Hz) above 24 m/s: from where it reaches 24 m/s under
	 * 200 kN against 2000 + 40 v + 8 v^2 N (m_eff = 105 t, closed form) to where,
	 * braking at 0.5 m/s2, it falls below: 20 000 - 24^2/(2 * 0.5) = 19 424 m */
	{
		struct ts_route *rt = NULL;
		struct ts_stock *stk = ts_stock_open("tests/data/stock");
		struct ts_train *t = NULL;
		struct ts_sim *sim = NULL;
		struct ts_sim_result res;
		memset(&res, 0, sizeof res);
		struct ts_sim_opts so = TS_SIM_OPTS_INIT;
		so.record = 1;
		so.mass_model = TS_MASS_POINT;
		ts_err_init(&e);
		if (ts_route_load("tests/data/routes/flat.yaml", &rt, &e) ||
		    ts_train_build(stk, "const_effort", &t, &e) || ts_sim_new(rt, t, &so, &sim, &e) ||
		    ts_sim_run(sim, &res, &e)) {
			CHECK(0, "run: %s", e.msg);
		} else {
			double sl = 0.6;
			const char *nm1[1] = {"sleeper passing 0.6 m"};
			struct ts_stretch st[16];
			size_t ns = ts_dyn_stretches(res.trace, res.ntrace, &sl, nm1, 1, NULL, 0, 0.1, st, 16);
			const struct ts_stretch *b1 = NULL;
			for (size_t i = 0; i < ns; i++)
				if (strstr(st[i].excitation, "x1") && !strcmp(st[i].target, "ballast resonance"))
					b1 = &st[i];
			CHECK(b1 != NULL, "a ballast stretch");
			if (b1) {
				double m = 105e3, A = 2000, B = 40, C = 8, F = 200e3, V = 24;
				double disc = sqrt(B * B - 4 * C * (A - F));
				double p = (-B + disc) / (2 * C), q = (-B - disc) / (2 * C);
				double sv = m / (C * (p - q)) * (-p * log((p - V) / p) + q * log((V - q) / (-q)));
				CHECK_NEAR(b1->from_m, sv, 0.5, 0, "stretch starts where v reaches 24 m/s");
				CHECK_NEAR(b1->to_m, 20000 - 24.0 * 24 / (2 * 0.5), 0.01, 0,
					   "stretch ends where braking passes 24 m/s");
			}
			ts_sim_result_release(&res);
			ts_sim_free(sim);
		}
		ts_train_free(t);
		ts_stock_free(stk);
		ts_route_free(rt);
	}
	test_course_constant();
	test_course_run();
	test_course_ramp();
	test_sampled_sine();
	test_course_errors();
	return check_done("dynamics");
}
