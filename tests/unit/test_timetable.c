/* test_timetable.c - timetable files, and energy-efficient driving: on
 * every shipped timetable the eco run uses no more energy than the two
 * heuristics and is never late; with a 10 % supplement on the level it
 * saves what the optimum of a reference integration written here saves. */
#include "check.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/trainsim.h"

struct tt_run {
	struct ts_timetable *tt;
	struct ts_route *rt;
	struct ts_stock *st;
	struct ts_train *t;
	struct ts_sim *sim;
};

static enum ts_status open_tt(const char *file, struct tt_run *u, struct ts_err *e)
{
	memset(u, 0, sizeof *u);
	u->st = ts_stock_open("rolling_stock");
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	enum ts_status s;
	struct ts_route *file_rt = NULL;
	/* the route the timetable runs: its stops served, the others passed */
	if ((s = ts_timetable_load(file, &u->tt, e)) || (s = ts_route_load(u->tt->route, &file_rt, e)) ||
	    (s = ts_timetable_route(u->tt, file_rt, 0, &u->rt, e)) ||
	    (s = ts_train_build(u->st, u->tt->train, &u->t, e))) {
		ts_route_free(file_rt);
		return s;
	}
	ts_route_free(file_rt);
	return ts_sim_new(u->rt, u->t, &so, &u->sim, e);
}

static void close_tt(struct tt_run *u)
{
	ts_sim_free(u->sim);
	ts_train_free(u->t);
	ts_stock_free(u->st);
	ts_route_free(u->rt);
	ts_timetable_free(u->tt);
}

static void eco_checks(const char *file, int *infeasible_seen)
{
	struct ts_err e;
	ts_err_init(&e);
	struct tt_run u;
	if (open_tt(file, &u, &e)) {
		CHECK(0, "%s: %s", file, e.msg);
		close_tt(&u);
		return;
	}
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	for (size_t i = 0; i + 1 < u.tt->nstops; i++) {
		double sched = u.tt->stops[i + 1].arrive_s - u.tt->stops[i].depart_s;
		struct ts_eco_section r;
		enum ts_status s = ts_opt_eco_section(u.sim, u.rt, u.t, i, sched, &oo, &r, &e);
		CHECK(s == TS_OK, "%s section %zu: %s", file, i, e.msg);
		if (s)
			continue;
		if (sched < r.minimum_s) {
			/* infeasible: driven in minimum time, lacking minimum - scheduled */
			*infeasible_seen = 1;
			CHECK_NEAR(r.eco_s, r.minimum_s, 1e-9, 0, "infeasible section driven in minimum time");
			CHECK(!strcmp(r.eco_method, "minimum"), "infeasible: method %s", r.eco_method);
			ts_eco_section_release(&r);
			continue;
		}
		/* a baseline that found no drive on time says so (NAN and why) */
		CHECK(isnan(r.energy_linear_J) == (r.linear_why != NULL) &&
			      isnan(r.energy_mareco_J) == (r.mareco_why != NULL),
		      "%s section %zu: a baseline without an answer says why", file, i);
		CHECK(isnan(r.energy_linear_J) || r.energy_eco_J <= r.energy_linear_J * (1 + 1e-12),
		      "%s section %zu: eco %.3f kWh <= linear %.3f kWh", file, i,
		      r.energy_eco_J / 3.6e6, r.energy_linear_J / 3.6e6);
		CHECK(isnan(r.energy_mareco_J) || r.energy_eco_J <= r.energy_mareco_J * (1 + 1e-12),
		      "%s section %zu: eco %.3f kWh <= mareco %.3f kWh", file, i,
		      r.energy_eco_J / 3.6e6, r.energy_mareco_J / 3.6e6);
		CHECK(r.energy_eco_J <= r.energy_minimum_J, "eco no worse than minimum time");
		CHECK(r.eco_s <= sched + 1e-9, "%s section %zu: never late (%.3f > %.3f s)", file, i,
		      r.eco_s, sched);
		CHECK(r.eco_s >= sched - 0.01,
		      "%s section %zu: within 0.01 s of the schedule (%.3f of %.3f s)", file, i, r.eco_s,
		      sched);
		CHECK(!isgreater(r.linear_s, sched + 1e-9) && !isgreater(r.mareco_s, sched + 1e-9),
		      "heuristics on time");
		/* the regional service has 5 to 10 % of slack in every section: the
		 * optimizer, started from the better heuristic, must end below both
		 * (it once ended a few milliseconds late on the constraint's
		 * boundary, was rejected, and the heuristic stood) */
		if (strstr(file, "regional_demo"))
			CHECK(!strcmp(r.eco_method, "optimal") &&
				      !isgreaterequal(r.energy_eco_J, r.energy_linear_J) &&
				      !isgreaterequal(r.energy_eco_J, r.energy_mareco_J),
			      "%s section %zu: COBYLA improves on both heuristics (%s: %.3f kWh, "
			      "linear %.3f, mareco %.3f)", file, i, r.eco_method, r.energy_eco_J / 3.6e6,
			      r.energy_linear_J / 3.6e6, r.energy_mareco_J / 3.6e6);
		ts_eco_section_release(&r);
	}
	close_tt(&u);
}

static void parse_errors(void)
{
	static const struct {
		const char *file, *msg;
	} cases[] = {
		{"tests/fixtures/timetables/out_of_order.yaml",
		 "tests/fixtures/timetables/out_of_order.yaml:8:29: arrival 08:05:00 at 'Charlie' is not "
		 "after the time before it, 08:09:30; times must increase along the timetable (a "
		 "time after midnight is written as 24:10:00 or 00:10:00+1)"},
		{"tests/fixtures/timetables/unknown_stop.yaml",
		 "tests/fixtures/timetables/unknown_stop.yaml:7:12: unknown stop 'Bravoo' on route 'Demo "
		 "line (invented profile, not a real line)' (did you mean 'Bravo'?)"},
		{"tests/fixtures/timetables/negative_dwell.yaml",
		 "tests/fixtures/timetables/negative_dwell.yaml:7:46: dwell '-30 s' is negative (expected "
		 "zero or more)"},
	};
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		struct ts_err e;
		ts_err_init(&e);
		struct tt_run u;
		enum ts_status s = open_tt(cases[k].file, &u, &e);
		CHECK(s == TS_ERR_INPUT, "%s: status %d", cases[k].file, s);
		CHECK_STR(e.msg, cases[k].msg, cases[k].file);
		close_tt(&u);
	}
}

/* ---- the reference: the DB 425 on the flat line, driven apart from the
 * simulator ----
 *
 * For tests/data/timetables/flat_10pct.yaml (rolling_stock/db_425.yaml on
 * tests/data/routes/flat.yaml: 20 km level, 108 km/h = 30 m/s), from the
 * model's equations alone (no ts_sim_* or ts_phys_*):
 *   effort      F(v) = min(the effort table (linear in v, capped at 150 kN),
 *               2350 kW / v, (0.161 + 7.5/(3.6 v + 44)) g 91.2 t) (adhesive
 *               mass 114 t x 8/10 driven axles)
 *   resistance  W(v) = 2617 + 22.21 (3.6 v) + 0.4886 (3.6 v)^2 N
 *   mass        m_eff = 1.0484 x 114 t = 119.5176 t
 *   braking     0.9 m/s2 into the stop: F_b = m_eff 0.9 - W, of which the
 *               electric brake takes min(F_b, 140 kN, 2350 kW / v), 0.6 of it
 *               returned
 *   energy      input = wheel work / 0.85 - 0.6 x electric braking work
 * A drive (vc, xc): full effort up to vc (at most 30 m/s), holding vc, no
 * traction from xc on (coasting, W/m_eff), braking on v^2 = 2 x 0.9 (20 km
 * - s).  e = v^2/2 is integrated in distance (RK4, step h, the grid holding
 * xc); where a step meets the cruise speed or the braking curve, the place
 * is interpolated and the step split there.  Wheel work: m_eff de plus the
 * trapezoid of W while under traction, W(vc) ds holding; time 2 ds/(v0 + v1)
 * per piece, exact under a constant acceleration. */
static double r425_effort(double v)
{
	static const double kn[17] = {150, 150, 150, 150, 150, 150, 140, 120, 105,
				      93,  84,  75,  70,  56,  52,  46,  40};
	double x = 3.6 * v / 10, F;
	if (x >= 16)
		F = kn[16];
	else {
		int k = (int)x;
		F = kn[k] + (x - k) * (kn[k + 1] - kn[k]);
	}
	F *= 1e3;
	if (v > 0 && 2350e3 / v < F)
		F = 2350e3 / v;
	double adh = (0.161 + 7.5 / (3.6 * v + 44)) * 9.81 * 91.2e3;
	return adh < F ? adh : F;
}

static double r425_W(double v)
{
	double k = 3.6 * v;
	return 2617 + 22.21 * k + 0.4886 * k * k;
}

#define R425_M 119517.6
#define R425_END 20000.0

static double r425_elec(double v)
{
	double Fb = R425_M * 0.9 - r425_W(v), fe = Fb < 140e3 ? Fb : 140e3;
	if (v > 0 && 2350e3 / v < fe)
		fe = 2350e3 / v;
	return fe;
}

static double r425_v(double e)
{
	return e > 0 ? sqrt(2 * e) : 0;
}

/* The drive (vc, xc) at the step @h: its time and input energy. */
static void r425_drive(double vc, double xc, double h, double *T, double *E)
{
	if (vc > 30)
		vc = 30;
	double ec = vc * vc / 2, e = 0, s = 0, t = 0, wheel = 0, elec = 0;
	enum { TRACTION, HOLD, COAST, BRAKE } ph = TRACTION;
	double ends[2] = {xc < R425_END ? xc : R425_END, R425_END};
	for (int seg = 0; seg < 2; seg++) {
		double a = s, z = ends[seg];
		if (z - a < 1e-12)
			continue;
		long n = (long)ceil((z - a) / h);
		double hh = (z - a) / (double)n;
		if (seg == 1 && ph != BRAKE)
			ph = COAST;
		for (long m = 0; m < n; m++) {
			double s1 = m + 1 == n ? z : a + hh * (double)(m + 1), d = s1 - s;
			double env1 = 0.9 * (R425_END - s1), v0 = r425_v(e);
			if (ph == BRAKE) {
				double v1 = r425_v(env1);
				elec += d * (r425_elec(v0) + r425_elec(v1)) / 2;
				t += 2 * d / (v0 + v1);
				e = env1;
				s = s1;
				continue;
			}
			double e1;
			if (ph == HOLD) {
				e1 = ec;
			} else {
				double k1, k2, k3, k4;
				int tr = ph == TRACTION;
#define R425_DE(ee) (((tr ? r425_effort(r425_v(ee)) : 0) - r425_W(r425_v(ee))) / R425_M)
				k1 = R425_DE(e);
				k2 = R425_DE(e + d / 2 * k1);
				k3 = R425_DE(e + d / 2 * k2);
				k4 = R425_DE(e + d * k3);
#undef R425_DE
				e1 = e + d / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
				if (ph == COAST && e1 < 1e-6) {
					/* coasting to a standstill short of the braking curve:
					 * this drive never arrives */
					*T = *E = INFINITY;
					return;
				}
			}
			/* the first of the cruise speed and the braking curve met in
			 * the step: the share f of it run before */
			double f = 1;
			int to = -1;
			if (ph == TRACTION && e1 > ec) {
				f = (ec - e) / (e1 - e);
				to = HOLD;
			}
			double env0 = 0.9 * (R425_END - s);
			if (e1 > env1) {
				double fb = (env0 - e) / ((e1 - env1) - (e - env0));
				if (fb < f) {
					f = fb;
					to = BRAKE;
				}
			}
			double sm = s + f * d, em = to == HOLD ? ec : to == BRAKE ? 0.9 * (R425_END - sm)
							    : e1;
			double vm = r425_v(em);
			/* the piece [s, sm] in the phase the step began in */
			if (ph == TRACTION)
				wheel += R425_M * (em - e) + (sm - s) * (r425_W(v0) + r425_W(vm)) / 2;
			else if (ph == HOLD)
				wheel += r425_W(vc) * (sm - s);
			if (sm > s)
				t += 2 * (sm - s) / (v0 + vm);
			if (to >= 0) {
				/* the rest of the step in the new phase */
				double v1;
				if (to == HOLD) {
					wheel += r425_W(vc) * (s1 - sm);
					v1 = vc;
					e1 = ec;
				} else {
					e1 = env1;
					v1 = r425_v(e1);
					elec += (s1 - sm) * (r425_elec(vm) + r425_elec(v1)) / 2;
				}
				if (s1 > sm)
					t += 2 * (s1 - sm) / (vm + v1);
				ph = to;
			}
			e = e1;
			s = s1;
		}
	}
	*T = t;
	*E = wheel / 0.85 - 0.6 * elec;
}

/* The drive at cruise speed @vc coasting so late that it takes @T_s: the
 * coasting point bisected to 1 mm; *E its energy (INFINITY: @vc cannot
 * keep @T_s even without coasting). */
static double r425_on_time(double vc, double T_s, double h, double *E)
{
	double lo = 0, hi = R425_END, T;
	r425_drive(vc, hi, h, &T, E);
	if (T > T_s) {
		*E = INFINITY;
		return hi;
	}
	for (int it = 0; it < 60 && hi - lo > 1e-3; it++) {
		double mid = (lo + hi) / 2;
		r425_drive(vc, mid, h, &T, E);
		if (T > T_s)
			lo = mid;
		else
			hi = mid;
	}
	r425_drive(vc, hi, h, &T, E);
	return hi;
}

/* The reference optimum of the drives (vc, xc) within @T_s: the cruise
 * speed by golden section on [25, 30] m/s to 3e-6 m/s, each with the latest
 * coasting point on time (r425_on_time), steps of 1 m; *@vc_out, *@xc_out
 * where it lies.  Along the schedule the energy is flat at the optimum:
 * 0.1 km/h of cruise speed either side costs 7e-6 of it, 0.2 km/h 2.8e-5. */
static double r425_optimum(double T_s, double *vc_out, double *xc_out)
{
	const double gr = (sqrt(5) - 1) / 2, h = 1;
	double a = 25, b = 30, c = b - gr * (b - a), d = a + gr * (b - a), Ec, Ed, E;
	r425_on_time(c, T_s, h, &Ec);
	r425_on_time(d, T_s, h, &Ed);
	for (int it = 0; it < 30; it++) {
		if (Ec < Ed) {
			b = d;
			d = c;
			Ed = Ec;
			c = b - gr * (b - a);
			r425_on_time(c, T_s, h, &Ec);
		} else {
			a = c;
			c = d;
			Ec = Ed;
			d = a + gr * (b - a);
			r425_on_time(d, T_s, h, &Ed);
		}
	}
	*vc_out = (a + b) / 2;
	/* the answer's energy at the step 1/4 m: 1.1e-7 below that at 1 m */
	*xc_out = r425_on_time(*vc_out, T_s, 0.25, &E);
	return E;
}

static void flat_saving(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct tt_run u;
	if (open_tt("tests/data/timetables/flat_10pct.yaml", &u, &e)) {
		CHECK(0, "flat: %s", e.msg);
		close_tt(&u);
		return;
	}
	/* 767 s scheduled against the minimum of 696.64 s: 1.10 x 696.64 =
	 * 766.31 s, so at least a 10 % supplement */
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_eco_section r;
	CHECK(ts_opt_eco_section(u.sim, u.rt, u.t, 0, 767, &oo, &r, &e) == TS_OK, "flat eco: %s", e.msg);
	CHECK(767 >= 1.10 * r.minimum_s, "the schedule holds a 10 %% supplement (minimum %.1f s)",
	      r.minimum_s);
	/* the minimum-time run, by the reference at the step 1/8 m (its time
	 * moves by 7e-5 s from 1/2 m to 1/8 m, its energy by 4e-6 kWh): full
	 * effort to 30 m/s, W(30) = 2617 + 22.21 x 108 + 0.4886 x 108^2 =
	 * 10714.7 N held, braking the last 30^2/(2 x 0.9) = 500 m.  The braking's
	 * electric work in closed form, v = 30 m/s down to 0 at 0.9 m/s2 (ds =
	 * v dv/b): the 2350 kW limit down to v_k = 23.6107 m/s, where it meets
	 * F_b = m_eff 0.9 - W(v_k) = 99.53 kN, then F_b:
	 *   (1/0.9) [2350 kW (30 - v_k) + int_0^v_k F_b v dv] = 13.4027017 kWh.
	 * The simulator cuts its braking curves where the electric share changes
	 * branch and integrates each piece exactly, so it agrees with that; the
	 * tolerance is the reference's own step error, 4e-6 kWh of 77.3 kWh
	 * (5e-8), rounded up to 1e-7.  (Its earlier 16 fixed Gauss pieces gave
	 * 13.40281682 kWh, 8.6e-6 high, and needed 2e-6 here.) */
	double T_min, E_min;
	r425_drive(30, R425_END, 0.125, &T_min, &E_min);
	CHECK_NEAR(r.minimum_s, T_min, 0, 1e-7, "minimum running time (reference)");
	CHECK_NEAR(r.energy_minimum_J, E_min, 0, 1e-7, "minimum-time energy (reference)");
	/* On level track the optimal control is full effort, holding a speed,
	 * coasting and braking; the best drive of that shape, cruising and then
	 * coasting, is the reference optimum within the schedule less 0.01 s:
	 * cruising at 101.154 km/h, coasting from 16.329 km, 64.51373 kWh, a
	 * saving of 1 - 64.51373/77.27707 = 16.516 %.  The eco drive (the
	 * dynamic programme on its 0.1 m/s by 15 m grid, its advice replayed,
	 * its speeds, coasting and braking points polished) lands 9e-6 below
	 * it, holding 101.147 km/h and coasting from 16.332 km (its braking
	 * into the stop begins with the electric brake at its limit, which
	 * regenerates a little more than braking at the service rate):
	 * tolerance 1e-4 of the energy and of the saving, the speed held within
	 * 0.1 km/h and the coasting point within 20 m (the energy is flat in
	 * both near the optimum: 0.8 km/h and 260 m off cost 3e-4). */
	double vc, xc, E_opt = r425_optimum(767 - 0.01, &vc, &xc);
	double hold_mps = 0, hold_m = 0, coast_m = NAN;
	for (size_t k = 0; k < r.nadvice; k++) {
		const struct ts_advice *a = &r.advice[k];
		if (a->action == TS_ACT_HOLD && a->to_m - a->from_m > hold_m) {
			hold_m = a->to_m - a->from_m;
			hold_mps = a->speed_mps;
			coast_m = k + 1 < r.nadvice && r.advice[k + 1].action == TS_ACT_COAST ? a->to_m
											     : NAN;
		}
	}
	printf("# flat eco: reference optimum %.4f km/h, coasting from %.2f m, %.6f kWh; "
	       "eco holds %.4f km/h, coasts from %.2f m, %.6f kWh; minimum %.6f kWh (reference %.6f)\n",
	       vc * 3.6, xc, E_opt / 3.6e6, hold_mps * 3.6, coast_m, r.energy_eco_J / 3.6e6,
	       r.energy_minimum_J / 3.6e6, E_min / 3.6e6);
	CHECK(!strcmp(r.eco_method, "optimal"), "the optimal drive is the best (%s)", r.eco_method);
	CHECK_NEAR(r.energy_eco_J, E_opt, 0, 1e-4, "eco energy: the reference optimum");
	CHECK_NEAR(1 - r.energy_eco_J / r.energy_minimum_J, 1 - E_opt / E_min, 1e-4, 0,
		   "the saving: the reference's 16.516 %");
	CHECK_NEAR(hold_mps, vc, 0.1 / 3.6, 0, "holding within 0.1 km/h of the optimum");
	CHECK_NEAR(coast_m, xc, 20, 0, "coasting from within 20 m of the optimum's point");
	CHECK(r.eco_s <= 767 && r.eco_s >= 767 - 0.01, "arrives within 0.01 s of the schedule: %.3f s",
	      r.eco_s);
	ts_eco_section_release(&r);
	close_tt(&u);
}

/* The eco drive of one section against its allowed time: with no slack
 * (the minimum running time itself, and 0.3 s more, within the 0.5 s that
 * counts as none) it is the minimum-time drive; with more slack it never
 * costs more.  The optimum E(T) falls with T; the eco drive's own error
 * against it (1e-4 on the level, test_eco_ref on the demo line) is the
 * tolerance: 2e-4 of the energy from one allowed time to the next, which
 * lie 2 to 20 s apart and differ by 1 % or more. */
static void slack_monotone(const char *file, size_t i)
{
	struct ts_err e;
	ts_err_init(&e);
	struct tt_run u;
	if (open_tt(file, &u, &e)) {
		CHECK(0, "%s: %s", file, e.msg);
		close_tt(&u);
		return;
	}
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_section_result fast;
	if (ts_sim_run_section(u.sim, i, NULL, &fast, &e)) {
		CHECK(0, "%s section %zu: %s", file, i, e.msg);
		close_tt(&u);
		return;
	}
	static const double extra_s[] = {0, 0.3, 2, 5, 10, 20, 40, 60};
	double last_J = INFINITY;
	for (size_t k = 0; k < sizeof extra_s / sizeof *extra_s; k++) {
		double allowed = fast.running_time_s + extra_s[k];
		struct ts_eco_section r;
		if (ts_opt_eco_section(u.sim, u.rt, u.t, i, allowed, &oo, &r, &e)) {
			CHECK(0, "%s section %zu, %+.1f s: %s", file, i, extra_s[k], e.msg);
			break;
		}
		if (extra_s[k] < 0.5) {
			CHECK(!strcmp(r.eco_method, "minimum") && r.eco_s == fast.running_time_s &&
				      r.energy_eco_J == fast.energy_input_J,
			      "%s section %zu, %+.1f s of slack: the minimum-time drive (%s)", file, i,
			      extra_s[k], r.eco_method);
		} else {
			CHECK(r.eco_s <= allowed && r.eco_s >= allowed - 0.01,
			      "%s section %zu, %+.1f s: within 0.01 s of the allowed time (%.3f of %.3f s)",
			      file, i, extra_s[k], r.eco_s, allowed);
			CHECK(r.energy_eco_J <= last_J * (1 + 2e-4),
			      "%s section %zu, %+.1f s: more slack costs no more (%.4f after %.4f kWh)",
			      file, i, extra_s[k], r.energy_eco_J / 3.6e6, last_J / 3.6e6);
		}
		printf("# %s section %zu: allowed %.2f s, eco %.3f s, %.4f kWh (%s)\n", file, i,
		       allowed, r.eco_s, r.energy_eco_J / 3.6e6, r.eco_method);
		last_J = r.energy_eco_J;
		ts_eco_section_release(&r);
	}
	close_tt(&u);
}

int main(void)
{
	check_traps();
	parse_errors();
	flat_saving();
	slack_monotone("timetables/regional_demo.yaml", 2);
	slack_monotone("timetables/freight_demo.yaml", 0);
	int infeasible = 0, n = 0;
	DIR *d = opendir("timetables");
	struct dirent *de;
	while (d && (de = readdir(d))) {
		size_t l = strlen(de->d_name);
		if (l < 6 || strcmp(de->d_name + l - 5, ".yaml"))
			continue;
		char path[600];
		snprintf(path, sizeof path, "timetables/%s", de->d_name);
		/* the timetables built over Ostsachsen (README) are checked on
		 * time and feasible by tests/golden/timetable_build_check and
		 * tests/unit/test_serve.c; their eco drives take 5 s here (13 s
		 * under ASan) and add no path the demo's do not take */
		if (!strncmp(de->d_name, "ostsachsen_", 11))
			continue;
		eco_checks(path, &infeasible);
		n++;
	}
	if (d)
		closedir(d);
	CHECK(n >= 2, "at least two shipped timetables (%d)", n);
	CHECK(infeasible, "an infeasible section is among the shipped timetables");
	return check_done("timetable");
}
