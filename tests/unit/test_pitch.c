/* test_pitch.c - the three-degree-of-freedom body with traction (seed
 * Assignment 2, src/pitch.c): its matrices and static load transfer against
 * hand solutions, its modes against the 2-DOF ones (ts_dyn_modes) when the
 * rods decouple and against closed forms, the CVODE response against the
 * closed-form step responses and modal superposition, the wheel loads over
 * a track profile against ts_dyn_respond, the adhesion limit with load
 * transfer against hand calculations, and `run --load-transfer`. */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/trainsim.h"

#define PI 3.14159265358979323846
#define G 9.81

static struct ts_suspension body(double m, double J, double mw, double k1, double c1, double L1,
				 double k2, double c2, double L2, double h, double ktr)
{
	struct ts_suspension s;
	memset(&s, 0, sizeof s);
	s.present = 1;
	s.body_mass_kg = m;
	s.pitch_inertia_kgm2 = J;
	s.unsprung_mass_kg = mw;
	s.k1_N_per_m = k1;
	s.c1_Ns_per_m = c1;
	s.L1_m = L1;
	s.k2_N_per_m = k2;
	s.c2_Ns_per_m = c2;
	s.L2_m = L2;
	s.drawbar_height_m = h;
	s.traction_rod_stiffness_N_per_m = ktr;
	return s;
}

/* The symmetric body of tests/data/stock/pitch_loco.yaml: m = 60 t, J =
 * 1200 t m2, m_w = 10 t, k = 2 MN/m at L = 5 m, h = 1 m, k_tr = 10 MN/m. */
static struct ts_suspension sym(double c, double ktr)
{
	return body(60e3, 1.2e6, 10e3, 2e6, c, 5, 2e6, c, 5, 1, ktr);
}

/* A history of one piece: force @F from t = 0 to @T at rest (s = 0). */
static void step(struct ts_pitch_history *h, double F, double T)
{
	struct ts_err e;
	ts_err_init(&e);
	ts_pitch_history_init(h);
	struct ts_pitch_segment sg = {0, T, 0, 0, 0, 0, F, F};
	ts_pitch_history_add(h, &sg, &e);
}

static void matrices(void)
{
	struct ts_err e;
	ts_err_init(&e);
	double M[3][3], C[3][3], K[3][3];
	struct ts_suspension s = sym(60e3, 1e7);
	CHECK(ts_pitch_matrices(&s, M, C, K, &e) == TS_OK, "matrices: %s", e.msg);
	/* by hand: 2 k_tr = 2e7, 2 k_tr h = 2e7, k1 + k2 = 4e6, k1 L1 - k2 L2 = 0,
	 * k1 L1^2 + k2 L2^2 + 2 k_tr h^2 = 1e8 + 2e7; c: 1.2e5, 0, 2 * 6e4 * 25 = 3e6 */
	static const double Kw[3][3] = {{2e7, 0, 2e7}, {0, 4e6, 0}, {2e7, 0, 1.2e8}};
	static const double Cw[3][3] = {{0, 0, 0}, {0, 1.2e5, 0}, {0, 0, 3e6}};
	static const double Mw[3] = {60e3, 60e3, 1.2e6};
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			CHECK_NEAR(K[i][j], Kw[i][j], 1e-6, 0, "K by hand");
			CHECK_NEAR(C[i][j], Cw[i][j], 1e-6, 0, "C by hand");
			CHECK_NEAR(M[i][j], i == j ? Mw[i] : 0, 0, 0, "M by hand");
		}
	/* asymmetric: k1 L1 - k2 L2 = 6e6 - 4e6, k1 L1^2 + k2 L2^2 = 36e6 + 16e6 */
	s = body(60e3, 1.2e6, 10e3, 1e6, 0, 6, 1e6, 0, 4, 1, 1e7);
	ts_pitch_matrices(&s, M, C, K, &e);
	CHECK_NEAR(K[1][2], 2e6, 0, 0, "K_z,chi asymmetric");
	CHECK_NEAR(K[2][1], 2e6, 0, 0, "K symmetric");
	CHECK_NEAR(K[2][2], 52e6 + 2e7, 1e-6, 0, "K_chi,chi asymmetric");
	/* no rod stiffness: no 3-DOF matrices */
	s.traction_rod_stiffness_N_per_m = 0;
	ts_err_init(&e);
	CHECK(ts_pitch_matrices(&s, M, C, K, &e) == TS_ERR_INPUT, "no k_tr: TS_ERR_INPUT");
	CHECK(strstr(e.msg, "traction_rod_stiffness") != NULL, "no k_tr: message names it: %s",
	      e.msg);
}

/* K q = f at a static state q = (x, z, chi) under F (f = (-F, 0, 0)) */
static void residual(const struct ts_suspension *s, const struct ts_pitch_state *q, double F)
{
	double M[3][3], C[3][3], K[3][3];
	struct ts_err e;
	ts_err_init(&e);
	if (ts_pitch_matrices(s, M, C, K, &e))
		return;
	double v[3] = {q->x_m, q->z_m, q->chi_rad}, f[3] = {-F, 0, 0};
	for (int i = 0; i < 3; i++) {
		double r = K[i][0] * v[0] + K[i][1] * v[1] + K[i][2] * v[2];
		CHECK_NEAR(r, f[i], 1e-6 * fabs(F), 0, "K q = f");
	}
}

static void statics(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_pitch_state q;
	/* symmetric, F = 100 kN: chi = F h / (2 k L^2) = 1e5 / 1e8 = 1e-3 rad, z = 0,
	 * x = -F/(2 k_tr) - h chi = -0.005 - 0.001 m, the rods carry F; the front
	 * wheelset loses F h / (2L) = 10 kN of its (10 + 30) t * 9.81 = 392.4 kN */
	struct ts_suspension s = sym(60e3, 1e7);
	CHECK(ts_pitch_static(&s, G, 1e5, &q, &e) == TS_OK, "static: %s", e.msg);
	CHECK_NEAR(q.chi_rad, 1e-3, 1e-15, 1e-12, "symmetric chi");
	CHECK_NEAR(q.z_m, 0, 1e-15, 0, "symmetric z");
	CHECK_NEAR(q.x_m, -0.006, 1e-15, 1e-12, "symmetric x");
	CHECK_NEAR(q.rod_force_N, 1e5, 0, 1e-12, "rods carry F");
	CHECK_NEAR(q.q1_N, 392400 - 10000, 1e-6, 1e-12, "front wheel load");
	CHECK_NEAR(q.q2_N, 392400 + 10000, 1e-6, 1e-12, "rear wheel load");
	CHECK_NEAR(q.transfer_N, 10000, 1e-6, 1e-12, "transfer F h / (2L)");
	CHECK_NEAR(q.q1_N + q.q2_N, 80e3 * G, 1e-6, 1e-12, "Q1 + Q2 = (m + 2 m_w) g under F");
	residual(&s, &q, 1e5);
	/* braking (F < 0) unloads the rear */
	ts_pitch_static(&s, G, -4e4, &q, &e);
	CHECK_NEAR(q.transfer_N, -4000, 1e-6, 1e-12, "braking: transfer -F h/(2L)");
	CHECK(q.q2_N < q.q1_N, "braking unloads the rear wheelset");
	/* at rest: the static loads, summing to the weight */
	ts_pitch_static(&s, G, 0, &q, &e);
	CHECK_NEAR(q.q1_N, 392400, 1e-6, 1e-12, "rest: Q1");
	CHECK_NEAR(q.q1_N + q.q2_N, 784800, 1e-6, 1e-12, "rest: Q1 + Q2 = (60 + 2 * 10) t g");
	CHECK_NEAR(q.chi_rad, 0, 0, 0, "rest: no pitch");

	/* asymmetric, by hand: k1 = k2 = 1 MN/m, L1 = 6 m, L2 = 4 m, F = 100 kN:
	 * Kv = [2e6 2e6; 2e6 52e6], det = 1e14; (z, chi) = Kv^-1 (0, 1e5) =
	 * (-2e-3, 2e-3); x = -1e5/2e7 - 2e-3; Q1s = (10 + 60 * 0.4) t g = 333.54 kN,
	 * Q2s = (10 + 36) t g = 451.26 kN; P1 = -1e6 (-2e-3 + 12e-3) = -10 kN,
	 * P2 = -1e6 (-2e-3 - 8e-3) = +10 kN = F h / (L1 + L2) */
	s = body(60e3, 1.2e6, 10e3, 1e6, 0, 6, 1e6, 0, 4, 1, 1e7);
	ts_pitch_static(&s, G, 1e5, &q, &e);
	CHECK_NEAR(q.z_m, -2e-3, 1e-15, 1e-12, "asymmetric z");
	CHECK_NEAR(q.chi_rad, 2e-3, 1e-15, 1e-12, "asymmetric chi");
	CHECK_NEAR(q.x_m, -0.007, 1e-15, 1e-12, "asymmetric x");
	CHECK_NEAR(q.q1_N, 333540 - 10000, 1e-6, 1e-12, "asymmetric Q1");
	CHECK_NEAR(q.q2_N, 451260 + 10000, 1e-6, 1e-12, "asymmetric Q2");
	CHECK_NEAR(q.transfer_N, 10000, 1e-6, 1e-12, "asymmetric transfer F h/(L1 + L2)");
	residual(&s, &q, 1e5);
	/* rigid rods: the same loads, x = -h chi */
	s.traction_rod_stiffness_N_per_m = 0;
	ts_pitch_static(&s, G, 1e5, &q, &e);
	CHECK_NEAR(q.x_m, -2e-3, 1e-15, 1e-12, "rigid rods x = -h chi");
	CHECK_NEAR(q.transfer_N, 10000, 1e-6, 1e-12, "rigid rods: the same transfer");
}

static void modes(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_pitch_mode pm[3];
	struct ts_mode dm[2];
	size_t n;
	/* h = 0: the rods act at the centre of mass, x decouples; the other two are
	 * the 2-DOF modes, and x swings at sqrt(2 k_tr / m) = sqrt(2e7 / 6e4) */
	struct ts_suspension s = sym(60e3, 1e7);
	s.drawbar_height_m = 0;
	CHECK(ts_pitch_modes(&s, pm, &n, &e) == TS_OK && n == 3, "3-DOF modes: %s", e.msg);
	CHECK(ts_dyn_modes(&s, dm, &e) == TS_OK, "2-DOF modes: %s", e.msg);
	/* bounce sqrt(4e6/6e4)/(2 pi) = 1.29949 Hz, pitch sqrt(1e8/1.2e6)/(2 pi) =
	 * 1.45288 Hz, longitudinal 2.90576 Hz */
	CHECK_NEAR(pm[0].f_hz, dm[0].f_hz, 0, 1e-12, "h = 0: bounce as 2-DOF");
	CHECK_NEAR(pm[1].f_hz, dm[1].f_hz, 0, 1e-12, "h = 0: pitch as 2-DOF");
	CHECK_NEAR(pm[0].f_hz, 1.29949, 1e-5, 0, "bounce 1.2995 Hz");
	CHECK_NEAR(pm[1].f_hz, 1.45288, 1e-5, 0, "pitch 1.4529 Hz");
	CHECK_NEAR(pm[2].f_hz, sqrt(2e7 / 6e4) / (2 * PI), 0, 1e-12, "h = 0: longitudinal");
	CHECK_STR(pm[0].name, "bounce", "mode 1");
	CHECK_STR(pm[1].name, "pitch", "mode 2");
	CHECK_STR(pm[2].name, "longitudinal", "mode 3");
	CHECK_NEAR(pm[1].shape[2] * 5, 1, 1e-12, 0, "pitch shape: chi L = 1");
	CHECK_NEAR(pm[1].shape[0], 0, 1e-12, 0, "pitch shape: no x at h = 0");
	/* the seed's example (7.4.4), rods at the centre of mass: 1.16 and 1.75 Hz */
	struct ts_suspension seed = body(32e3, 900e3, 1.5e3, 850e3, 0, 8, 850e3, 0, 8, 0, 5e6);
	ts_pitch_modes(&seed, pm, &n, &e);
	CHECK_NEAR(pm[0].f_hz, 1.16, 0.005, 0, "seed bounce 1.16 Hz");
	CHECK_NEAR(pm[1].f_hz, 1.75, 0.005, 0, "seed pitch 1.75 Hz");
	/* k_tr -> 0: the rods no longer couple; x at 0 Hz, the others the 2-DOF ones */
	s = sym(0, 1e-6);
	ts_pitch_modes(&s, pm, &n, &e);
	ts_dyn_modes(&s, dm, &e);
	CHECK_NEAR(pm[1].f_hz, dm[0].f_hz, 0, 1e-9, "k_tr -> 0: bounce as 2-DOF");
	CHECK_NEAR(pm[2].f_hz, dm[1].f_hz, 0, 1e-9, "k_tr -> 0: pitch as 2-DOF");
	CHECK(pm[0].f_hz < 1e-3, "k_tr -> 0: x free (%g Hz)", pm[0].f_hz);
	/* rigid rods: pitch inertia J + m h^2 = 1.26e6: sqrt(1e8/1.26e6)/(2 pi) */
	s = sym(0, 0);
	ts_pitch_modes(&s, pm, &n, &e);
	CHECK(n == 2, "rigid rods: two modes, got %zu", n);
	CHECK_NEAR(pm[0].f_hz, sqrt(4e6 / 6e4) / (2 * PI), 0, 1e-12, "rigid: bounce");
	CHECK_NEAR(pm[1].f_hz, sqrt(1e8 / 1.26e6) / (2 * PI), 0, 1e-12, "rigid: pitch");
	CHECK_NEAR(pm[1].shape[0], -1 * pm[1].shape[2], 1e-15, 0, "rigid: x = -h chi");
	/* and the 3-DOF with very stiff rods tends to it (error ~ w^2 / w_x^2) */
	double rigid_pitch = pm[1].f_hz;
	s = sym(0, 1e12);
	ts_pitch_modes(&s, pm, &n, &e);
	CHECK_NEAR(pm[1].f_hz, rigid_pitch, 0, 1e-5, "k_tr -> infinity: rigid pitch");
}

/* q(t) = sum_k phi_k (phi_k . f) / w_k^2 (1 - cos w_k t), phi_k mass-normalized:
 * the undamped step response from rest */
static void modal(const struct ts_suspension *s, double F, double t, double q[3])
{
	struct ts_pitch_mode pm[3];
	size_t n;
	struct ts_err e;
	ts_err_init(&e);
	ts_pitch_modes(s, pm, &n, &e);
	double mass[3] = {s->body_mass_kg, s->body_mass_kg, s->pitch_inertia_kgm2};
	q[0] = q[1] = q[2] = 0;
	for (size_t k = 0; k < n; k++) {
		double nn = 0;
		for (int i = 0; i < 3; i++)
			nn += mass[i] * pm[k].shape[i] * pm[k].shape[i];
		double w = 2 * PI * pm[k].f_hz, proj = -F * pm[k].shape[0] / nn;
		for (int i = 0; i < 3; i++)
			q[i] += pm[k].shape[i] * proj / (w * w) * (t < 0 ? 1 : 1 - cos(w * t));
	}
}

static void responses(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_pitch_history h;
	struct ts_pitch_result r;

	/* rigid rods, undamped, a step of F = 100 kN: a single pitch oscillator
	 * (J + m h^2) chi'' + 2 k L^2 chi = F h, chi = chi_s (1 - cos w t) with
	 * chi_s = F h / (2 k L^2) = 1e-3 rad, w = sqrt(1e8 / 1.26e6): the largest
	 * pitch 2 chi_s at t = pi / w, the transfer k L chi up to 2 F h / (2L) */
	struct ts_suspension s = sym(0, 0);
	double w = sqrt(1e8 / 1.26e6), T = 0.5;
	step(&h, 1e5, T);
	CHECK(ts_pitch_respond(&s, G, &h, NULL, 0, &r, NULL, &e) == TS_OK, "rigid step: %s", e.msg);
	CHECK(r.rigid_rods, "no k_tr: rigid rods");
	const struct ts_pitch_phase *p = &r.phase[TS_PITCH_TRACTION];
	CHECK_NEAR(p->pitch.value, 2e-3, 0, 1e-7, "undamped step: largest pitch 2 chi_s");
	CHECK_NEAR(p->pitch.t_s, PI / w, 1e-6, 0, "undamped step: at pi / w");
	CHECK_NEAR(p->transfer.value, 2e4, 0, 1e-7, "undamped step: transfer 2 F h / (2L)");
	CHECK_NEAR(p->min_load.value, 392400 - 2e4, 0, 1e-9, "undamped step: front load");
	CHECK(p->min_load.wheelset == 1, "traction unloads the front wheelset");
	CHECK_NEAR(p->quasi_static_transfer_N, 1e4, 0, 1e-12, "quasi-static F h / (2L)");
	CHECK_NEAR(r.final.chi_rad, 1e-3 * (1 - cos(w * T)), 1e-12, 1e-7, "chi(T) closed form");
	CHECK_NEAR(r.final.q1_N + r.final.q2_N + 60e3 * r.final_acc_z_mps2, 784800, 1e-6, 1e-12,
		   "Q1 + Q2 + m z'' = weight");
	CHECK(!r.phase[TS_PITCH_BRAKING].pitch.found, "no braking phase");
	ts_pitch_history_release(&h);

	/* damped (c = 60 kN s/m): c_chi = 2 c L^2 = 3e6, zeta = 3e6 / (2 sqrt(1e8 *
	 * 1.26e6)), w_d = w sqrt(1 - zeta^2): chi_max = chi_s (1 + exp(-zeta pi /
	 * sqrt(1 - zeta^2))) at pi / w_d; the transfer L (c chi' + k chi) =
	 * k L chi_s (1 - exp(-s t) (cos w_d t - s/w_d sin w_d t)), s = zeta w, is
	 * largest where tan(w_d t) = 2 s w_d / (s^2 - w_d^2), w_d t in (pi/2, pi) */
	s = sym(60e3, 0);
	double zeta = 3e6 / (2 * sqrt(1e8 * 1.26e6)), wd = w * sqrt(1 - zeta * zeta), sg = zeta * w;
	step(&h, 1e5, 2);
	ts_pitch_respond(&s, G, &h, NULL, 0, &r, NULL, &e);
	p = &r.phase[TS_PITCH_TRACTION];
	CHECK_NEAR(p->pitch.value, 1e-3 * (1 + exp(-zeta * PI / sqrt(1 - zeta * zeta))), 0, 1e-7,
		   "damped step: overshoot");
	CHECK_NEAR(p->pitch.t_s, PI / wd, 1e-6, 0, "damped step: at pi / w_d");
	double ts = (PI + atan(2 * sg * wd / (sg * sg - wd * wd))) / wd;
	double dq = 1e4 * (1 - exp(-sg * ts) * (cos(wd * ts) - sg / wd * sin(wd * ts)));
	CHECK_NEAR(p->transfer.value, dq, 0, 1e-7, "damped step: largest transfer");
	CHECK_NEAR(p->transfer.t_s, ts, 1e-6, 0, "damped step: transfer peak time");
	ts_pitch_history_release(&h);
	/* settled after 60 s (exp(-zeta w 60) ~ 1e-31): the static solution */
	step(&h, 1e5, 60);
	ts_pitch_respond(&s, G, &h, NULL, 0, &r, NULL, &e);
	struct ts_pitch_state q;
	ts_pitch_static(&s, G, 1e5, &q, &e);
	CHECK_NEAR(r.final.chi_rad, q.chi_rad, 1e-12, 1e-8, "settled: static chi");
	CHECK_NEAR(r.final.transfer_N, 1e4, 1e-4, 1e-8, "settled: transfer F h / (2L)");
	CHECK_NEAR(r.final.q1_N + r.final.q2_N, 784800, 1e-4, 1e-12, "settled: Q1 + Q2 = weight");
	ts_pitch_history_release(&h);

	/* 3-DOF, undamped, the same step: the modal superposition at two times
	 * (modes checked above), and its mean (t -> static) is the static solution */
	s = sym(0, 1e7);
	double qm[3];
	modal(&s, 1e5, -1, qm);
	ts_pitch_static(&s, G, 1e5, &q, &e);
	CHECK_NEAR(qm[0], q.x_m, 1e-15, 1e-9, "modal static x = K^-1 f");
	CHECK_NEAR(qm[2], q.chi_rad, 1e-15, 1e-9, "modal static chi = K^-1 f");
	static const double times[] = {0.37, 1.23};
	for (int k = 0; k < 2; k++) {
		step(&h, 1e5, times[k]);
		CHECK(ts_pitch_respond(&s, G, &h, NULL, 0, &r, NULL, &e) == TS_OK, "3-DOF: %s", e.msg);
		CHECK(!r.rigid_rods, "k_tr given: 3-DOF");
		modal(&s, 1e5, times[k], qm);
		CHECK_NEAR(r.final.x_m, qm[0], 1e-11, 1e-6, "3-DOF step: x(t) modal");
		CHECK_NEAR(r.final.z_m, qm[1], 1e-11, 0, "3-DOF step: z(t) = 0 (symmetric)");
		CHECK_NEAR(r.final.chi_rad, qm[2], 1e-11, 1e-6, "3-DOF step: chi(t) modal");
		CHECK_NEAR(r.final.rod_force_N, -2e7 * (qm[0] + qm[2]), 1e-3, 1e-6,
			   "3-DOF step: rod force -2 k_tr (x + h chi)");
		ts_pitch_history_release(&h);
	}

	/* h = 0: the rods act at the centre of mass, so a step of F moves the body
	 * only along the track, x = -F/(2 k_tr) (1 - cos w_x t), w_x = sqrt(2 k_tr / m),
	 * and it neither pitches nor shifts load: the 2-DOF body at rest */
	s = sym(60e3, 1e7);
	s.drawbar_height_m = 0;
	double wx = sqrt(2e7 / 6e4);
	step(&h, 1e5, 0.8);
	ts_pitch_respond(&s, G, &h, NULL, 1e-10, &r, NULL, &e); /* undamped: 1e-8 leaves 2e-7 */
	CHECK_NEAR(r.final.x_m, -1e5 / 2e7 * (1 - cos(wx * 0.8)), 1e-12, 1e-7, "h = 0: x(t)");
	CHECK_NEAR(r.phase[TS_PITCH_TRACTION].pitch.value, 0, 0, 0, "h = 0: no pitch");
	CHECK_NEAR(r.phase[TS_PITCH_TRACTION].transfer.value, 0, 0, 0, "h = 0: no transfer");
	CHECK_NEAR(r.final.rod_force_N, 1e5 * (1 - cos(wx * 0.8)), 1e-4, 1e-7, "h = 0: rod force");
	ts_pitch_history_release(&h);

	/* no force at all: the body stays at rest on its static loads */
	step(&h, 0, 10);
	ts_pitch_respond(&s, G, &h, NULL, 0, &r, NULL, &e);
	CHECK_NEAR(r.phase[TS_PITCH_ALL].min_load.value, 392400, 0, 1e-12, "rest: static load");
	CHECK_NEAR(r.phase[TS_PITCH_ALL].pitch.value, 0, 0, 0, "rest: no pitch");
	CHECK(!r.phase[TS_PITCH_TRACTION].pitch.found, "rest: no traction phase");
	ts_pitch_history_release(&h);

	/* history pieces out of order are refused */
	ts_pitch_history_init(&h);
	struct ts_pitch_segment a = {0, 1, 0, 0, 0, 0, 0, 0}, b = {0.5, 2, 0, 0, 0, 0, 0, 0};
	ts_err_init(&e);
	CHECK(ts_pitch_history_add(&h, &a, &e) == TS_OK, "first piece");
	CHECK(ts_pitch_history_add(&h, &b, &e) == TS_ERR_INPUT, "overlapping piece refused");
	ts_pitch_history_release(&h);
}

/* Over a sine with the rods at the centre of mass and no force, the 3-DOF
 * body is ts_dyn_respond's 2-DOF model: the same wheel loads, wheelset acceleration
 * terms included (its extremes sampled 64 times a period: within 2e-3 of the
 * dynamic part).  The wavelength 16 m puts both wheelsets (16 m apart) at
 * z_t = 0 at the start, where both start at rest, and moves them in phase:
 * bounce at 80/3.6/16 = 1.39 Hz, above the 1.16 Hz mode. */
static void profile(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_suspension s = body(32e3, 900e3, 1.5e3, 850e3, 20e3, 8, 850e3, 20e3, 8, 0, 5e6);
	struct ts_track_profile p = {TS_ZT_SINE, 2e-3, 16, 0, 0, 0, NULL};
	double v = 80 / 3.6, D = 400;
	struct ts_response dr;
	CHECK(ts_dyn_respond(&s, TS_DOF_2, G, v, 0, D, &p, &dr, NULL, &e) == TS_OK, "2-DOF: %s", e.msg);
	struct ts_pitch_history h;
	ts_pitch_history_init(&h);
	struct ts_pitch_segment sg = {0, D / v, 0, D, v, v, 0, 0};
	ts_pitch_history_add(&h, &sg, &e);
	struct ts_pitch_result r;
	CHECK(ts_pitch_respond(&s, G, &h, &p, 0, &r, NULL, &e) == TS_OK, "profile: %s", e.msg);
	double qmax = fmax(dr.q_max_N[0], dr.q_max_N[1]), qmin = fmin(dr.q_min_N[0], dr.q_min_N[1]);
	double amp = qmax - dr.q_static_N[0];
	CHECK_NEAR(r.q_static_N[0], dr.q_static_N[0], 0, 1e-12, "static load as 2-DOF");
	CHECK_NEAR(r.phase[TS_PITCH_ALL].max_load.value, qmax, 1 + 2e-3 * amp, 0,
		   "largest wheel load as 2-DOF");
	CHECK_NEAR(r.phase[TS_PITCH_ALL].min_load.value, qmin, 1 + 2e-3 * amp, 0,
		   "smallest wheel load as 2-DOF");
	CHECK(amp > 5e3, "the sine excites the body (%g N)", amp);
	CHECK(!r.rigid_rods && r.final.x_m == 0, "3-DOF, x at rest (%g m)", r.final.x_m);
	ts_pitch_history_release(&h);
}

static void adhesion(void)
{
	/* symmetric, all axles driven: 1 / (1 + mu h / L) = 1 / (1 + 0.25 * 1/5) */
	struct ts_suspension s = sym(60e3, 1e7);
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 1, 0.25), 1 / 1.05, 0, 1e-12, "symmetric factor");
	CHECK_NEAR(ts_pitch_adhesion_required(&s, 1, 784800, 0.25 * 784800 / 1.05), 0.25, 0, 1e-12,
		   "the limit needs mu at the front wheelset");
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 1, INFINITY), 1, 0, 0, "no adhesion limit");
	s.drawbar_height_m = 0;
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 1, 0.3), 1, 0, 1e-12, "h = 0: no transfer");
	/* asymmetric, L1 = 6 m, L2 = 4 m: r1 = (10 + 60 * 0.4)/80 = 0.425, e = 0.1,
	 * 2 mu e = 0.05: front 0.85 / 1.05, rear 1.15 / 0.95: the front governs */
	s = body(60e3, 1.2e6, 10e3, 1e6, 0, 6, 1e6, 0, 4, 1, 0);
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 1, 0.25), 0.85 / 1.05, 0, 1e-12, "front governs");
	/* half the axles driven (phi = 0.5): 0.85 / 1.025 */
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 0.5, 0.25), 0.85 / 1.025, 0, 1e-12, "phi = 0.5");
	/* L1 = 4 m, L2 = 6 m: r1 = 0.575, r2 = 0.425: front 1.15/1.05, rear 0.85/0.95 */
	s = body(60e3, 1.2e6, 10e3, 1e6, 0, 4, 1e6, 0, 6, 1, 0);
	CHECK_NEAR(ts_pitch_adhesion_factor(&s, 1, 0.25), 0.85 / 0.95, 0, 1e-12, "rear governs");
}

struct run {
	struct ts_route *rt;
	struct ts_stock *st;
	struct ts_train *t;
	struct ts_sim *sim;
	struct ts_sim_result r;
};

static enum ts_status run(struct run *u, const char *spec, int load_transfer, struct ts_err *e)
{
	memset(u, 0, sizeof *u);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.record = 1;
	so.phys.load_transfer = load_transfer;
	u->st = ts_stock_open("tests/data/stock");
	enum ts_status st;
	if ((st = ts_route_load("tests/data/routes/flat.yaml", &u->rt, e)) ||
	    (st = ts_train_build(u->st, spec, &u->t, e)) ||
	    (st = ts_sim_new(u->rt, u->t, &so, &u->sim, e)))
		return st;
	return ts_sim_run(u->sim, &u->r, e);
}

static void run_done(struct run *u)
{
	ts_sim_result_release(&u->r);
	ts_sim_free(u->sim);
	ts_train_free(u->t);
	ts_stock_free(u->st);
	ts_route_free(u->rt);
}

static void runs(void)
{
	struct ts_err e;
	ts_err_init(&e);
	/* the file's figures */
	struct ts_vehicle *v = NULL;
	CHECK(ts_vehicle_load("tests/data/stock/pitch_loco.yaml", &v, &e) == TS_OK, "%s", e.msg);
	if (v) {
		CHECK_NEAR(v->suspension.traction_rod_stiffness_N_per_m, 1e7, 0, 0, "10 MN/m");
		CHECK_NEAR(v->suspension.drawbar_height_m, 1, 0, 0, "1 m");
		ts_vehicle_free(v);
	}
	/* pitch_loco alone on the level: adhesion governs the start, mu Q =
	 * 0.25 * 80 t * 9.81 = 196.2 kN < 300 kN; with load transfer the front
	 * bogie governs: 196.2 kN / (1 + 0.25 * 1 m / 5 m) = 186.857142857 kN */
	struct run a, b;
	CHECK(run(&a, "pitch_loco", 0, &e) == TS_OK, "run: %s", e.msg);
	CHECK(run(&b, "pitch_loco", 1, &e) == TS_OK, "run --load-transfer: %s", e.msg);
	if (a.r.ntrace > 1 && b.r.ntrace > 1) {
		CHECK(a.r.trace[0].regime == TS_REG_ACCEL, "starts accelerating");
		CHECK_NEAR(a.r.trace[0].effort_N, 196200, 1e-6, 1e-12, "start effort mu Q");
		CHECK_NEAR(b.r.trace[0].effort_N, 196200 / 1.05, 1e-6, 1e-12,
			   "start effort mu Q / (1 + mu h / L)");
		CHECK(b.r.run_time_s > a.r.run_time_s + 0.1, "load transfer lengthens the run: %.4f s "
		      "against %.4f s", b.r.run_time_s, a.r.run_time_s);
		struct ts_effort ef;
		struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
		o.load_transfer = 1;
		ts_phys_effort(b.t, &o, 0, &ef);
		CHECK(ef.limit == TS_LIMIT_ADHESION, "adhesion limits the start");
		CHECK_NEAR(ef.adhesion_N, 196200 / 1.05, 1e-6, 1e-12, "reduced adhesion limit");

		/* the force history of the run and the body's response: the largest
		 * traction force is the start's; braking at 0.5 m/s2 needs at most
		 * m_eff b - A = 84 t * 0.5 - 2000 N = 40 kN (at rest, no air) */
		struct ts_pitch_history h;
		ts_pitch_history_init(&h);
		CHECK(ts_pitch_history_from_run(b.t, 0, &o, &b.r, &h, &e) == TS_OK, "history: %s",
		      e.msg);
		CHECK(h.n > 10, "history pieces: %zu", h.n);
		if (h.n) {
			CHECK_NEAR(h.seg[0].f0_N, 196200 / 1.05, 1e-6, 1e-12, "history starts at the "
				   "start effort");
		}
		struct ts_pitch_result r;
		CHECK(ts_pitch_respond(&b.t->groups[0].v->suspension, G, &h, NULL, 0, &r, NULL, &e) ==
			      TS_OK, "respond: %s", e.msg);
		const struct ts_pitch_phase *tr = &r.phase[TS_PITCH_TRACTION];
		const struct ts_pitch_phase *br = &r.phase[TS_PITCH_BRAKING];
		CHECK_NEAR(tr->max_force_N, 196200 / 1.05, 1e-6, 1e-12, "largest traction force");
		CHECK_NEAR(tr->quasi_static_transfer_N, 19620 / 1.05, 1e-6, 1e-12, "its F h/(2L)");
		CHECK_NEAR(br->max_force_N, -40000, 1e-3, 1e-9, "largest braking force");
		CHECK_NEAR(br->quasi_static_transfer_N, -4000, 1e-3, 1e-9, "its F h/(2L)");
		/* a step of F on a body that can only overshoot it: more than the
		 * quasi-static transfer, less than three times it */
		CHECK(tr->transfer.value > tr->quasi_static_transfer_N &&
			      tr->transfer.value < 3 * tr->quasi_static_transfer_N,
		      "traction transfer %g N", tr->transfer.value);
		CHECK(tr->min_load.wheelset == 1 && br->min_load.wheelset == 2,
		      "traction unloads the front wheelset, braking the rear");
		CHECK(br->pitch.value < 0 && tr->pitch.value > 0, "nose up in traction, down braking");
		CHECK(br->pitch.s_m > 15000, "braking pitch near the end (%g m)", br->pitch.s_m);
		ts_pitch_history_release(&h);
	}
	run_done(&a);
	run_done(&b);

	/* two traction units: the pitch locomotive gets its own available effort
	 * (196.2 kN of 396.2 kN at the start) and, braking by deceleration, its
	 * share of the mass 80 t / 180 t of the braking force */
	struct run c;
	CHECK(run(&c, "pitch_loco + const_effort", 0, &e) == TS_OK, "two units: %s", e.msg);
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_pitch_history h;
	ts_pitch_history_init(&h);
	if (c.r.ntrace > 1 && ts_pitch_history_from_run(c.t, 0, &o, &c.r, &h, &e) == TS_OK &&
	    h.n) {
		CHECK_NEAR(c.r.trace[0].effort_N, 396200, 1e-6, 1e-12, "two units: 396.2 kN");
		CHECK_NEAR(h.seg[0].f0_N, 196200, 1e-6, 1e-12, "pitch_loco's share");
		size_t k = 0;
		for (size_t i = 0; i < c.r.ntrace; i++)
			if (c.r.trace[i].regime == TS_REG_BRAKE && c.r.trace[i].brake_N > 0) {
				k = i;
				break;
			}
		for (size_t j = 0; j < h.n; j++)
			if (h.seg[j].t0_s == c.r.trace[k].t_s) {
				CHECK_NEAR(h.seg[j].f0_N, -c.r.trace[k].brake_N * 80.0 / 180.0, 1e-6,
					   1e-12, "braking share by mass");
				break;
			}
	}
	ts_pitch_history_release(&h);
	/* which vehicle */
	size_t g = 99;
	ts_err_init(&e);
	CHECK(ts_pitch_pick(c.t, NULL, &g, &e) == TS_OK && g == 0, "first with a suspension");
	ts_err_init(&e);
	CHECK(ts_pitch_pick(c.t, "const_effort", &g, &e) == TS_ERR_INPUT, "const_effort has none");
	CHECK_STR(e.msg, "vehicle 'const_effort' has no suspension block (body_mass, pitch_inertia, "
			 "unsprung_mass, front, rear)", "no suspension message");
	ts_err_init(&e);
	CHECK(ts_pitch_pick(c.t, "el18", &g, &e) == TS_ERR_INPUT, "el18 not in the train");
	CHECK_STR(e.msg, "vehicle 'el18' is not in train 'pitch_loco + const_effort'", "not in train");
	/* the first with a suspension, in a train with none */
	struct ts_train *bare = NULL;
	ts_err_init(&e);
	CHECK(ts_train_build(c.st, "const_effort", &bare, &e) == TS_OK, "const_effort: %s", e.msg);
	if (bare) {
		CHECK(ts_pitch_pick(bare, NULL, &g, &e) == TS_ERR_INPUT, "none with a suspension");
		CHECK_STR(e.msg, "no vehicle of train 'const_effort' has a suspension block",
			  "none with a suspension: message");
	}
	ts_train_free(bare);
	ts_err_init(&e);
	CHECK(ts_pitch_check_load_transfer(c.t, &e) == TS_OK, "a unit with a suspension");
	run_done(&c);
}

int main(void)
{
	check_traps();
	matrices();
	statics();
	modes();
	responses();
	profile();
	adhesion();
	runs();
	return check_done("test_pitch");
}
