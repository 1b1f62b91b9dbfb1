/* test_energy.c - every term of the energy accounting against closed forms:
 * an electric unit (constant effort, then constant power, regenerative
 * braking bound by its force and then its power) and a diesel locomotive
 * (constant effort against a quadratic Davis resistance), each over two 5 km
 * level sections with a dwell, run at rtol 1e-12 and pinned to 1e-9.
 *
 * The model (src/sim.c, README "Energy"): wheel energy E_w = integral of the
 * tractive effort over distance; braking E_b = integral of the braking force;
 * its electric share E_e = integral of min(F_b, F_regen, P_regen/v); returned
 * E_r = eta_regen E_e; auxiliaries E_a = P_aux times the run time, dwells
 * included; input E_in = E_w / eta + E_a - E_r; friction braking E_b - E_e.
 *
 * Electric unit (tests/data/stock/energy_emu.yaml): m_eff = 1.05 x 100 t =
 * 105 t, W = A = 2000 N, F = 150 kN to v_c = P/F = 2 MW/150 kN = 40/3 m/s,
 * then P = 2 MW, up to V = 30 m/s, b = 0.5 m/s2, eta = 0.85, P_aux = 100 kW,
 * F_regen = 40 kN, P_regen = 1 MW, eta_regen = 0.8.
 *   constant effort: a1 = (F - A)/m, t1 = v_c/a1, d1 = v_c^2/(2 a1), E = F d1
 *   constant power:  m v dv/dt = P - A v, so
 *     t2 = m [(v_c - V)/A + P/A^2 ln((P - A v_c)/(P - A V))],  E = P t2,
 *     d2 = m [(v_c^2 - V^2)/(2A) + P (v_c - V)/A^2 + P^2/A^3 ln((P - A v_c)/(P - A V))]
 *   hold at V:       F = A over d3 = 5000 - d1 - d2 - d4
 *   brake:           d4 = V^2/(2b) = 900 m, t4 = V/b = 60 s,
 *                    F_b = m b - A = 50.5 kN, E_b = F_b d4 = 45.45 MJ;
 *                    P_regen/v < F_regen above v_r = 25 m/s, so
 *                    E_e = P_regen (V - v_r)/b + F_regen v_r^2/(2b) = 10 + 25 MJ.
 *
 * Diesel locomotive (tests/data/stock/energy_diesel.yaml): m_eff = 1.1 x 80 t
 * = 88 t, W = A + C v^2 with A = 1500 N, C = 6 N s2/m2, F = 120 kN, K = F - A,
 * b = 0.4 m/s2, eta = 0.35, P_aux = 30 kW, no regeneration.
 *   accelerate: m v dv/dx = K - C v^2, so v^2(x) = K/C (1 - exp(-2 C x/m)),
 *     d1 = m/(2C) ln(K/(K - C V^2)), t1 = m/sqrt(C K) artanh(V sqrt(C/K)),
 *     E = F d1; resistance work A d1 + C (K/C)(d1 - m/(2C)(1 - exp(-2 C d1/m)))
 *   hold: F = A + C V^2 over d3
 *   brake: dx = v dv/b, E_b = (m b - A) V^2/(2b) - C V^4/(4b), all friction;
 *     resistance work A V^2/(2b) + C V^4/(4b). */
#include "check.h"

#include <stdlib.h>

#include "trainsim/trainsim.h"

#define ROUTE "tests/data/routes/energy_level.yaml"
#define SECTION_M 5000.0
#define DWELL_S 60.0
#define RTOL 1e-9

/* What a run over ROUTE must give, from the closed forms above. */
struct want {
	double section_s;          /* one section's running time */
	double wheel_J, brake_J, elec_J, res_J; /* one section's */
	double eta, aux_W, regen_eta;
};

static struct want electric(void)
{
	const double m = 105e3, A = 2000, F = 150e3, P = 2e6, V = 30, b = 0.5;
	const double Fr = 40e3, Pr = 1e6;
	double vc = P / F, a1 = (F - A) / m;
	double t1 = vc / a1, d1 = vc * vc / (2 * a1);
	double ln = log((P - A * vc) / (P - A * V));
	double t2 = m * ((vc - V) / A + P / (A * A) * ln);
	double d2 = m * ((vc * vc - V * V) / (2 * A) + P * (vc - V) / (A * A) + P * P / (A * A * A) * ln);
	double d4 = V * V / (2 * b), t4 = V / b, d3 = SECTION_M - d1 - d2 - d4;
	double vr = Pr / Fr;
	struct want w = {
		.section_s = t1 + t2 + d3 / V + t4,
		.wheel_J = F * d1 + P * t2 + A * d3,
		.brake_J = (m * b - A) * d4,
		.elec_J = Pr * (V - vr) / b + Fr * vr * vr / (2 * b),
		.res_J = A * SECTION_M,
		.eta = 0.85,
		.aux_W = 100e3,
		.regen_eta = 0.8,
	};
	return w;
}

static struct want diesel(void)
{
	const double m = 88e3, A = 1500, C = 6, F = 120e3, V = 30, b = 0.4;
	double K = F - A;
	double d1 = m / (2 * C) * log(K / (K - C * V * V));
	double t1 = m / sqrt(C * K) * atanh(V * sqrt(C / K));
	double d4 = V * V / (2 * b), t4 = V / b, d3 = SECTION_M - d1 - d4;
	double W = A + C * V * V;
	double res1 = A * d1 + C * (K / C) * (d1 - m / (2 * C) * (1 - exp(-2 * C * d1 / m)));
	double res4 = A * V * V / (2 * b) + C * V * V * V * V / (4 * b);
	struct want w = {
		.section_s = t1 + d3 / V + t4,
		.wheel_J = F * d1 + W * d3,
		.brake_J = (m * b - A) * V * V / (2 * b) - C * V * V * V * V / (4 * b),
		.elec_J = 0,
		.res_J = res1 + W * d3 + res4,
		.eta = 0.35,
		.aux_W = 30e3,
		.regen_eta = 0,
	};
	return w;
}

static void near(double got, double want, const char *what, const char *train)
{
	char msg[160];
	snprintf(msg, sizeof msg, "%s: %s", train, what);
	CHECK_NEAR(got, want, 1e-6, RTOL, msg);
}

/* One run at rtol 1e-12, recorded, from @entry_mps at the first stop; 0 when
 * it ran (release with run_done), else a failed check. */
struct energy_run {
	struct ts_stock *stock;
	struct ts_route *route;
	struct ts_train *tr;
	struct ts_sim *sim;
	struct ts_sim_result r;
};

static int run_case(struct energy_run *u, const char *route, const char *train, double entry_mps)
{
	struct ts_err e;
	ts_err_init(&e);
	memset(u, 0, sizeof *u);
	u->stock = ts_stock_open("tests/data/stock");
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.rtol = 1e-12;
	o.record = 1;
	o.entry_speed_mps = entry_mps;
	if (ts_route_load(route, &u->route, &e) || ts_train_build(u->stock, train, &u->tr, &e) ||
	    ts_sim_new(u->route, u->tr, &o, &u->sim, &e) || ts_sim_run(u->sim, &u->r, &e)) {
		CHECK(0, "%s: the run failed: %s", train, e.msg);
		return 1;
	}
	return 0;
}

static void run_done(struct energy_run *u)
{
	ts_sim_result_release(&u->r);
	ts_sim_free(u->sim);
	ts_train_free(u->tr);
	ts_route_free(u->route);
	ts_stock_free(u->stock);
}

static void energy_case(const char *train, struct want w, int diesel_fuel)
{
	struct energy_run u;
	if (run_case(&u, ROUTE, train, 0)) {
		run_done(&u);
		return;
	}
	const struct ts_sim_result r = u.r;
	double T = 2 * w.section_s + DWELL_S;
	double wheel = 2 * w.wheel_J, elec = 2 * w.elec_J, regen = w.regen_eta * elec;
	double aux = w.aux_W * T; /* the dwell at B included */
	double input = wheel / w.eta + aux - regen;
	near(r.run_time_s, T, "run time (dwell included)", train);
	near(r.running_time_s, 2 * w.section_s, "running time", train);
	near(r.energy_wheel_J, wheel, "energy at the wheel", train);
	near(r.energy_braking_J, 2 * w.brake_J, "braking energy", train);
	near(r.energy_electric_brake_J, elec, "electric braking", train);
	near(r.energy_braking_J - r.energy_electric_brake_J, 2 * w.brake_J - elec,
	     "friction braking", train);
	near(r.energy_regen_J, regen, "regenerated energy", train);
	near(r.energy_aux_J, aux, "auxiliary energy", train);
	near(r.energy_input_J, input, "input energy", train);
	near(r.energy_resistance_J, 2 * w.res_J, "work against resistance", train);
	CHECK(r.diesel == diesel_fuel, "%s: input is %s", train, r.diesel ? "fuel" : "electric");
	/* the driving course's cumulative input energy ends at the total */
	CHECK(r.ntrace > 0, "%s: a driving course", train);
	if (r.ntrace > 0)
		near(r.trace[r.ntrace - 1].energy_J, input, "driving course's last energy", train);
	CHECK(r.nsections == 2, "%s: two sections, got %zu", train, r.nsections);
	for (size_t i = 0; i < r.nsections && i < 2; i++) {
		const struct ts_section_result *sec = &r.sections[i];
		/* a section's auxiliaries run over its dwell at its end stop (B),
		 * not over the last stop's */
		double saux = w.aux_W * (w.section_s + (i == 0 ? DWELL_S : 0));
		double sregen = w.regen_eta * w.elec_J;
		char what[64];
		snprintf(what, sizeof what, "section %zu running time", i + 1);
		near(sec->running_time_s, w.section_s, what, train);
		snprintf(what, sizeof what, "section %zu wheel", i + 1);
		near(sec->energy_wheel_J, w.wheel_J, what, train);
		snprintf(what, sizeof what, "section %zu braking", i + 1);
		near(sec->energy_braking_J, w.brake_J, what, train);
		snprintf(what, sizeof what, "section %zu regenerated", i + 1);
		near(sec->energy_regen_J, sregen, what, train);
		snprintf(what, sizeof what, "section %zu auxiliaries", i + 1);
		near(sec->energy_aux_J, saux, what, train);
		snprintf(what, sizeof what, "section %zu input", i + 1);
		near(sec->energy_input_J, w.wheel_J / w.eta + saux - sregen, what, train);
	}
	run_done(&u);
}

/* One braking curve through all three branches of the electric share
 * (tests/data/stock/energy_regen.yaml on tests/data/routes/energy_brake.yaml,
 * entered at V = 40 m/s): m_eff = 105 t, W = A + C v^2 (A = 2000 N,
 * C = 20 N s2/m2), b = 0.5 m/s2, F_regen = 40 kN, P_regen = 0.9 MW.  Hold 400 m
 * at V (F = A + C V^2 = 34 kN, 10 s), then brake 1600 m in 80 s with
 * F_b(v) = m b - A - C v^2.  With dx = v dv/b, every work is an integral
 * over v of force times v/b:
 *   E_b   = [(m b - A) v^2/2 - C v^4/4] from 0 to V, over b
 *   E_e:  F_b v < P_regen above v1, the root of (m b - A) v - C v^3 = P_regen
 *         in (29, 40) m/s (the cubic's maximum is at sqrt((m b - A)/(3C)) =
 *         29.0 m/s; found here by bisection), so F_b binds above v1; P_regen/v
 *         from v1 down to v2 = P_regen/F_regen = 22.5 m/s (where F_b = 40.375 kN
 *         > F_regen), and F_regen below:
 *         E_e = {[(m b - A) v^2/2 - C v^4/4] from v1 to V + P_regen (v1 - v2)
 *                + F_regen v2^2/2} / b
 *   work against resistance: 34 kN x 400 m + [A v^2/2 + C v^4/4] from 0 to V, over b */
static void braking_branches(void)
{
	const double m = 105e3, A = 2000, C = 20, b = 0.5, V = 40, Fr = 40e3, Pr = 0.9e6;
	double K = m * b - A;
	double lo = 29, hi = 40; /* K v - C v^3 - Pr: positive at 29, negative at 40 */
	for (int i = 0; i < 200; i++) {
		double mid = (lo + hi) / 2;
		if (K * mid - C * mid * mid * mid > Pr)
			lo = mid;
		else
			hi = mid;
	}
	double v1 = (lo + hi) / 2, v2 = Pr / Fr;
	CHECK(v1 > 35 && v1 < 35.5, "v1 = %.6f m/s: K v - C v^3 = Pr between 35 and 35.5", v1);
#define PB(v) (K * (v) * (v) / 2 - C * (v) * (v) * (v) * (v) / 4)
	double Eb = PB(V) / b;
	double Ee = (PB(V) - PB(v1) + Pr * (v1 - v2) + Fr * v2 * v2 / 2) / b;
#undef PB
	double Ew = (A + C * V * V) * 400;
	double Er = Ew + (A * V * V / 2 + C * V * V * V * V / 4) / b;
	double T = 400 / V + V / b;

	struct energy_run u;
	if (!run_case(&u, "tests/data/routes/energy_brake.yaml", "energy_regen", V)) {
		const struct ts_sim_result r = u.r;
		const char *n = "energy_regen";
		near(r.running_time_s, T, "hold 10 s, brake 80 s", n);
		near(r.energy_wheel_J, Ew, "wheel: 34 kN over 400 m", n);
		near(r.energy_braking_J, Eb, "braking", n);
		near(r.energy_electric_brake_J, Ee, "electric braking over three branches", n);
		near(r.energy_braking_J - r.energy_electric_brake_J, Eb - Ee, "friction braking", n);
		near(r.energy_regen_J, 0.8 * Ee, "regenerated", n);
		near(r.energy_aux_J, 100e3 * T, "auxiliaries", n);
		near(r.energy_input_J, Ew / 0.85 + 100e3 * T - 0.8 * Ee, "input", n);
		near(r.energy_resistance_J, Er, "work against resistance", n);
	}
	run_done(&u);
}

/* The closed forms' own figures, against the arithmetic by hand. */
static void figures_sane(void)
{
	struct want w = electric();
	/* the closed forms' own arithmetic, by hand: d4 = 900 m, E_b = 45.45 MJ,
	 * E_e = 1e6 x 5/0.5 + 4e4 x 625/1 = 35 MJ */
	CHECK_NEAR(w.brake_J, 45.45e6, 1e-3, 0, "electric: braking 50.5 kN x 900 m");
	CHECK_NEAR(w.elec_J, 35e6, 1e-3, 0, "electric: electric braking 10 + 25 MJ");
	struct want d = diesel();
	/* E_b = 33.7 kN x 1125 m - 6 x 810000/1.6 = 37.9125 - 3.0375 MJ */
	CHECK_NEAR(d.brake_J, 34.875e6, 1e-3, 0, "diesel: braking 34.875 MJ");
}

int main(void)
{
	check_traps();
	figures_sane();
	energy_case("energy_emu", electric(), 0);
	energy_case("energy_diesel", diesel(), 1);
	braking_branches();
	return check_done("test_energy");
}
