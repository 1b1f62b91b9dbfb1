/* test_sim.c - the CVODE simulator against closed forms (each written out
 * beside its check; the equations of motion are those at the head of
 * src/sim_force.c) and against a reference integration in distance written here,
 * the energy balance, the speed ceiling with the train-length rule, stopping
 * accuracy, convergence in the tolerance, stalls and curve resistance. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/trainsim.h"
#include "track.h"

struct setup {
	struct ts_route *route;
	struct ts_stock *stock;
	struct ts_train *train;
	struct ts_sim *sim;
	struct ts_sim_result res;
	enum ts_status st;
	struct ts_err e;
};

static enum ts_status run(struct setup *u, const char *route, const char *stock,
			  const char *spec, const struct ts_sim_opts *o)
{
	memset(u, 0, sizeof *u);
	ts_err_init(&u->e);
	u->stock = ts_stock_open(stock);
	if ((u->st = ts_route_load(route, &u->route, &u->e)) ||
	    (u->st = ts_train_build(u->stock, spec, &u->train, &u->e)) ||
	    (u->st = ts_sim_new(u->route, u->train, o, &u->sim, &u->e)))
		return u->st;
	return u->st = ts_sim_run(u->sim, &u->res, &u->e);
}

static void done(struct setup *u)
{
	ts_sim_result_release(&u->res);
	ts_sim_free(u->sim);
	ts_train_free(u->train);
	ts_stock_free(u->stock);
	ts_route_free(u->route);
}

static const struct ts_trace_row *first_row(const struct ts_sim_result *r, enum ts_regime reg)
{
	for (size_t i = 0; i < r->ntrace; i++)
		if (r->trace[i].regime == reg)
			return &r->trace[i];
	return NULL;
}

#include "ref_el18.h"

/* Where the reference puts the stall (@vcross 0) or the fall below @vcross
 * in stop @i's section, at the step @h; NAN: nowhere. */
static double ref_place(const struct ts_route *r, double M_kg, double vcross, size_t i, double h,
			struct ref_run *q)
{
	ref_setup(q, r, M_kg);
	q->h_m = h;
	q->vcross_mps = vcross;
	ref_section(q, i);
	return vcross > 0 ? q->cross_at_m : q->stalled ? q->stall_at_m : NAN;
}

/* The simulator's place @got_m against the reference's at the step 1/16 m.
 * On the three cases here the reference moves by 1.2, 0.6 and 0.006 mm
 * from the step 1 m to 1/4 m, by 0.17, 1.4 and 0.001 mm from 1/4 m to
 * 1/16 m and by 0.02, 0.09 and 0.000 mm from 1/16 m to 1/64 m, so at 1/16 m
 * it is within 0.1 mm of the converged place; the simulator (CVODE at rtol
 * 1e-8, its events placed by root finding) is within 0.3 mm of it: 1 mm. */
static void check_ref_place(double got_m, const struct ts_route *r, double M_kg, double vcross,
			    size_t i, const char *what)
{
	struct ref_run q, qc;
	double want = ref_place(r, M_kg, vcross, i, 1.0 / 16, &q);
	double coarse = ref_place(r, M_kg, vcross, i, 0.25, &qc);
	CHECK(!isnan(want) && !isnan(coarse), "%s: the reference finds the place", what);
	if (isnan(want) || isnan(coarse))
		return;
	CHECK(fabs(want - coarse) < 2e-3, "%s: the reference converged (%.6f m at 1/16 m, %.6f m "
	      "at 1/4 m)", what, want, coarse);
	CHECK_NEAR(got_m, want, 1e-3, 0, what);
	printf("# %s: simulator %.6f m, reference %.6f m\n", what, got_m, want);
}

/* Acceleration from rest under a constant 200 kN against Davis resistance,
 * then cruise at 30 m/s, then braking at 0.5 m/s2 into the stop at 20 km. */
static void closed_form_effort(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	o.mass_model = TS_MASS_POINT;
	struct setup u;
	if (run(&u, "tests/data/routes/flat.yaml", "tests/data/stock", "const_effort", &o)) {
		CHECK(0, "const_effort run: %s", u.e.msg);
		done(&u);
		return;
	}
	const double m = 100e3 * 1.05, A = 2000, B = 40, C = 8, F = 200e3, V = 30;
	/* roots p > 0 > q of C v^2 + B v + (A - F) = 0 */
	double disc = sqrt(B * B - 4 * C * (A - F));
	double p = (-B + disc) / (2 * C), q = (-B - disc) / (2 * C);
	double k = m / (C * (p - q));
	double t_v = k * log(p * (V - q) / (-q * (p - V)));
	double s_v = k * (-p * log((p - V) / p) + q * log((V - q) / (-q)));
	const struct ts_trace_row *h = first_row(&u.res, TS_REG_HOLD);
	const struct ts_trace_row *b = first_row(&u.res, TS_REG_BRAKE);
	CHECK(h && b, "hold and brake phases present");
	if (h && b) {
		CHECK_NEAR(h->t_s, t_v, 0, 1e-6, "time to 30 m/s under constant effort (closed form)");
		CHECK_NEAR(h->s_m, s_v, 0, 1e-6, "distance to 30 m/s under constant effort (closed form)");
		/* braking at b = 0.5 m/s2 from 30 m/s: s = v^2/(2b) = 900 m, t = v/b = 60 s */
		CHECK_NEAR(b->s_m, 20000 - 900, 0.01, 0, "braking starts v^2/(2b) before the stop");
		CHECK_NEAR(u.res.run_time_s - b->t_s, 60, 0, 1e-6, "braking time v/b");
		/* cruising: time = distance / speed */
		CHECK_NEAR(b->t_s - h->t_s, (b->s_m - h->s_m) / V, 0, 1e-6, "cruise time = distance/speed");
		CHECK_NEAR(u.res.run_time_s, t_v + (20000 - 900 - s_v) / V + 60, 0, 1e-6,
			   "whole run from the closed forms");
	}
	CHECK(u.res.max_stop_error_m < 0.01, "stops within 1 cm (%.3g m)", u.res.max_stop_error_m);
	done(&u);
}

/* 500 kN up to v1 = P/F = 4 m/s, then constant power 2 MW, no resistance:
 * t1 = m v1/F, s1 = m v1^2/(2F); t2 = m (V^2 - v1^2)/(2P), s2 = m (V^3 - v1^3)/(3P). */
static void closed_form_power(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	struct setup u;
	if (run(&u, "tests/data/routes/flat.yaml", "tests/data/stock", "const_power", &o)) {
		CHECK(0, "const_power run: %s", u.e.msg);
		done(&u);
		return;
	}
	const double m = 100e3, F = 500e3, P = 2e6, v1 = 4, V = 30;
	double t = m * v1 / F + m * (V * V - v1 * v1) / (2 * P);
	double s = m * v1 * v1 / (2 * F) + m * (V * V * V - v1 * v1 * v1) / (3 * P);
	const struct ts_trace_row *h = first_row(&u.res, TS_REG_HOLD);
	CHECK(h != NULL, "hold phase present");
	if (h) {
		CHECK_NEAR(h->t_s, t, 0, 1e-6, "time to 30 m/s at constant power (closed form)");
		CHECK_NEAR(h->s_m, s, 0, 1e-6, "distance to 30 m/s at constant power (closed form)");
	}
	/* no resistance: the wheel work is the kinetic energy 0.5 m V^2, all braked away */
	CHECK_NEAR(u.res.energy_wheel_J, 0.5 * m * V * V, 0, 1e-6, "traction work = kinetic energy");
	CHECK_NEAR(u.res.energy_braking_J, 0.5 * m * V * V, 0, 1e-6, "braking work = kinetic energy");
	done(&u);
}

/* The lowest limit over [s - L, s]: the train-length rule, computed here by brute force. */
static double ceiling_brute(const struct ts_route *r, double s, double L, double vmax)
{
	double c = vmax;
	for (size_t k = 0; k < r->nlimits; k++) {
		double a = r->limits[k].from_m;
		double b = k + 1 < r->nlimits ? r->limits[k + 1].from_m : INFINITY;
		if (a <= s && b > s - L && r->limits[k].value < c)
			c = r->limits[k].value;
	}
	return c;
}

static void demo_invariants(const char *spec, double rtol)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	o.rtol = rtol;
	struct setup u;
	const char *stock = strchr(spec, '_') && !strchr(spec, '*') && !strncmp(spec, "brake", 5)
				    ? "tests/data/stock" : "rolling_stock";
	if (run(&u, "routes/demo.yaml", stock, spec, &o)) {
		CHECK(0, "demo run %s: %s", spec, u.e.msg);
		done(&u);
		return;
	}
	const struct ts_sim_result *r = &u.res;
	/* energy balance: traction - braking = resistance + potential + kinetic */
	double lhs = r->energy_wheel_J - r->energy_braking_J;
	double rhs = r->energy_resistance_J + r->energy_potential_J + r->energy_kinetic_J;
	CHECK_NEAR(lhs, rhs, 0, 1e-6 * r->energy_wheel_J / fabs(rhs), "energy balance");
	CHECK_NEAR(r->energy_gradient_J, r->energy_potential_J, 1e-6 * r->energy_wheel_J, 0,
		   "integrated gradient work = closed-form potential energy");
	/* the ceiling with the train-length rule, checked independently */
	double worst = -INFINITY, L = u.train->length_m;
	int monotonic = 1, finite = 1;
	for (size_t i = 0; i < r->ntrace; i++) {
		const struct ts_trace_row *w = &r->trace[i];
		double c = ceiling_brute(u.route, w->s_m, L, u.train->max_speed_mps);
		if (w->v_mps - c > worst)
			worst = w->v_mps - c;
		if (i && w->t_s < r->trace[i - 1].t_s)
			monotonic = 0;
		if (!isfinite(w->t_s) || !isfinite(w->s_m) || !isfinite(w->v_mps) ||
		    !isfinite(w->energy_J) || !isfinite(w->effort_N))
			finite = 0;
	}
	CHECK(worst * 3.6 <= 0.01, "%s: ceiling exceeded by %.4g km/h", spec, worst * 3.6);
	CHECK(r->max_overspeed_mps * 3.6 <= 0.01, "%s: ceiling (own check) %.4g km/h", spec,
	      r->max_overspeed_mps * 3.6);
	CHECK(monotonic, "time increases monotonically");
	CHECK(finite, "no NaN or infinity in the course");
	CHECK(r->max_stop_error_m < 0.01, "%s: stops within 1 cm (%.3g m)", spec, r->max_stop_error_m);
	for (size_t i = 0; i < r->nstops; i++)
		CHECK_NEAR(r->stops[i].position_m, u.route->stops[i].at_m, 0, 0, "stop position");
	CHECK_NEAR(r->distance_m, 42000, 1e-9, 0, "demo distance");
	/* the rise from 60 to 130 km/h at 1.0 km applies once the rear has passed it */
	int early = 0;
	for (size_t i = 0; i < r->ntrace; i++)
		if (r->trace[i].s_m < 1000 + L - 1e-6 && r->trace[i].v_mps > 60 / 3.6 + 0.01 / 3.6)
			early = 1;
	CHECK(!early, "no acceleration above 60 km/h before the rear clears 1.0 km");
	/* dwells: departure = arrival + dwell */
	CHECK_NEAR(r->stops[1].departure_s - r->stops[1].arrival_s, 60, 1e-9, 0, "dwell at Bravo");
	CHECK_NEAR(r->run_time_s, r->running_time_s + 60 + 45, 1e-6, 0, "run time = moving + dwells");
	double sum = 0;
	for (size_t i = 0; i < r->nsections; i++)
		sum += r->sections[i].energy_input_J;
	CHECK_NEAR(sum, r->energy_input_J, 1e-3, 1e-9, "section energies add up to the total");
	done(&u);
}

static void convergence(void)
{
	double t[2];
	double tol[2] = {1e-8, 1e-10};
	for (int i = 0; i < 2; i++) {
		struct ts_sim_opts o = TS_SIM_OPTS_INIT;
		o.rtol = tol[i];
		struct setup u;
		if (run(&u, "routes/demo.yaml", "rolling_stock", "el18 + 10*wagon_4x18t", &o))
			CHECK(0, "demo at rtol %g: %s", tol[i], u.e.msg);
		t[i] = u.res.run_time_s;
		done(&u);
	}
	CHECK_NEAR(t[0], t[1], 0, 1e-6, "run time at rtol 1e-8 vs 1e-10");
}

static void stalls(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	struct setup u;
	enum ts_status st = run(&u, "tests/data/routes/bank.yaml", "rolling_stock",
				"el18 + 30*wagon_4x18t", &o);
	CHECK(st == TS_ERR_PHYSICS, "stall is a physics result (status %d)", st);
	double at = 0;
	CHECK(sscanf(u.e.msg, "train stalls at %lf km", &at) == 1, "stall message: %s", u.e.msg);
	/* the reference: 2 km of level track from rest, 13.27 m/s (47.8 km/h) at
	 * the foot of the bank, 10.06 m/s once the whole train (468.5 m) is on
	 * it, then 267.7 m more to the stall speed: 2736.165 m
	 * (tests/golden/run_stall/why) */
	check_ref_place(u.res.failed_at_m, u.route, 30 * 72e3, 0, 0, "bank: the stall");
	CHECK_NEAR(at, 2.736, 1e-9, 0, "bank: the stall printed to the metre (2736.165 m)");
	/* at standstill on 25 permille: 9.81/1000 (2.2*82.2 + 5*2160 + 25*2242.2) = 657.6 kN needed,
	 * the CK adhesion limit (0.161 + 7.5/44) 82.2 t 9.81 = 267.3 kN available */
	CHECK(strstr(u.e.msg, "on 25.0 permille: needs 658 kN, has 267 kN") != NULL, "stall: %s", u.e.msg);
	done(&u);

	st = run(&u, "tests/data/routes/start_on_bank.yaml", "rolling_stock", "el18 + 20*wagon_4x18t", &o);
	CHECK(st == TS_ERR_PHYSICS, "start on a bank is a physics result");
	/* starting resistance: the EL 18's default 2.5 permille (above its 2.2 at rest),
	 * the wagons' running 5 permille (above the default 2.5): 9.81/1000 (2.5*82.2
	 * + 5*1440 + 40*1522.2) = 669.96 kN; a freight train's 0.01 m/s2 of the
	 * effective mass 82.2*1.09 + 20 (72 + 0.0982*22) = 1572.8 t (the wagon's factor
	 * 1.0982 on its 22 t tare): 15.73 kN; 685.7 kN needed,
	 * 267.3 kN available */
	CHECK_STR(u.e.msg, "train cannot start at stop 'Steep' (0.000 km) on 40.0 permille: needs "
		  "686 kN (starting resistance, gradient and curve 670 kN, 0.01 m/s2 of "
		  "acceleration 16 kN), has 267 kN", "cannot start");
	done(&u);

	/* the physics alone (no minimum starting acceleration): on 40 permille
	 * the train above does not start either, and one EL 18 with 5 wagons
	 * needs 9.81/1000 (2.5*82.2 + 5*360 + 40*442.2) = 193.19 kN of its 267.3 */
	o.min_start_accel_mps2 = 0;
	st = run(&u, "tests/data/routes/start_on_bank.yaml", "rolling_stock", "el18 + 20*wagon_4x18t", &o);
	CHECK_STR(u.e.msg, "train cannot start at stop 'Steep' (0.000 km) on 40.0 permille: needs "
		  "670 kN (starting resistance, gradient and curve), has 267 kN",
		  "cannot start, physics alone");
	done(&u);
	st = run(&u, "tests/data/routes/start_on_bank.yaml", "rolling_stock", "el18 + 5*wagon_4x18t", &o);
	CHECK(st == TS_OK, "5 wagons start: %s", u.e.msg);
	done(&u);
}

/* The strip mean: a 10 m train half on 0 and half on 20 permille sees 10. */
static void strip_mean(void)
{
	double x[] = {0, 100}, val[] = {0, 20}, p1[2], p2[2];
	struct ts_profile p = {2, x, val, p1, p2};
	p1[0] = p2[0] = 0;
	p1[1] = 0;
	p2[1] = 0;
	CHECK_NEAR(ts_profile_mean(&p, 105, 10), 10, 1e-12, 0, "half on, half off");
	CHECK_NEAR(ts_profile_mean(&p, 100, 10), 0, 1e-12, 0, "head at the boundary");
	CHECK_NEAR(ts_profile_mean(&p, 110, 10), 20, 1e-12, 0, "all on");
	/* int_100^110 of the ramp 0 -> 20 = 100 (per mille m) */
	CHECK_NEAR(ts_profile_mean_integral(&p, 100, 110, 10), 100, 1e-9, 0, "ramp integral");
	CHECK_NEAR(ts_profile_mean_integral(&p, 0, 120, 10), 20 * 10 + 100, 1e-9, 0,
		   "integral = level part + ramp");
}

/* Tunnels of factor 2 from 8 to 12 km and of factor 1 from 14 to 15 km
 * (tests/data/routes/tunnel.yaml) and a vehicle with Strahl's
 * w = 1.5 + 4 ((v + 15)/100)^2 permille holding 85 km/h
 * (tests/data/stock/headwind_loco.yaml, 200 m long).  By hand, at 85 km/h:
 *   c (v + dv)^2 = 4 x 1^2 = 4, c v^2 = 4 x 0.85^2 = 2.89, headwind share 1.11;
 *   open air     1.5 + 4 = 5.5 permille;
 *   in the first tunnel 1.5 + 2 x 2.89 = 7.28 (the factor on c v^2 only, no
 *   headwind); in the second 1.5 + 2.89 = 4.39 (no headwind, factor 1);
 *   shares q1, q2 of the train inside: 1.5 + (1 - q1 - q2) 1.11 + (1 + q1) 2.89,
 *   so half in the first (q1 = 0.5) 1.5 + 0.555 + 4.335 = 6.39. */
static double share_in(double s_m, double L, double from_m, double to_m)
{
	if (!(L > 0))
		return s_m >= from_m && s_m < to_m; /* the piece the head enters */
	double in0 = (s_m - from_m) / L, in1 = (s_m - to_m) / L;
	return (in0 < 0 ? 0 : in0 > 1 ? 1 : in0) - (in1 < 0 ? 0 : in1 > 1 ? 1 : in1);
}

static double tunnel_w(double s_m, double L)
{
	double q1 = share_in(s_m, L, 8000, 12000), q2 = share_in(s_m, L, 14000, 15000);
	return 1.5 + (1 - q1 - q2) * 1.11 + (1 + q1) * 2.89;
}

static void tunnel_hold(void)
{
	for (int point = 0; point <= 1; point++) {
		struct ts_sim_opts o = TS_SIM_OPTS_INIT;
		o.record = 1;
		o.mass_model = point ? TS_MASS_POINT : TS_MASS_STRIP;
		struct setup u;
		run(&u, "tests/data/routes/tunnel.yaml", "tests/data/stock", "headwind_loco", &o);
		CHECK(u.st == TS_OK, "tunnel run: %s", u.e.msg);
		int inside = 0, inside1 = 0, outside = 0;
		for (size_t i = 0; u.st == TS_OK && i < u.res.ntrace; i++) {
			const struct ts_trace_row *r = &u.res.trace[i];
			if (r->regime != TS_REG_HOLD)
				continue;
			double want = tunnel_w(r->s_m, point ? 0 : 200);
			char what[64];
			snprintf(what, sizeof what, "%s model, hold at %.1f m",
				 point ? "point" : "strip", r->s_m);
			CHECK_NEAR(r->w_train_permille, want, 1e-9, 0, what);
			inside += fabs(want - 7.28) < 1e-12;
			inside1 += fabs(want - 4.39) < 1e-12;
			outside += fabs(want - 5.5) < 1e-12;
		}
		CHECK(inside > 0 && inside1 > 0 && outside > 1,
		      "hold rows inside the tunnels (%d, %d) and outside (%d)", inside, inside1,
		      outside);
		/* the energy balance through the tunnels, to the integrator's rtol
		 * 1e-8: the residual, 1.0e-9 of it (0.11 J), is the accelerating
		 * phase's and the same on this line without its tunnels */
		const struct ts_sim_result *r = &u.res;
		double lhs = r->energy_wheel_J - r->energy_braking_J;
		double rhs = r->energy_resistance_J + r->energy_potential_J + r->energy_kinetic_J;
		CHECK_NEAR(lhs, rhs, 0, 1e-8, "energy balance through the tunnels");
		if (!point && u.train) {
			/* the strip means the simulator locks, with the portal under
			 * the middle of the train: half of it in the open */
			struct ts_track tk;
			struct ts_phys_opts po = TS_PHYS_OPTS_INIT;
			CHECK(ts_track_build(&tk, u.route, u.train, &po, 0, &u.e) == TS_OK, "track");
			double open = ts_profile_mean(&tk.open, 8100, 200);
			double aero = ts_profile_mean(&tk.aero, 8100, 200);
			CHECK_NEAR(open, 0.5, 1e-12, 0, "half the train in the open");
			CHECK_NEAR(aero, 1.5, 1e-12, 0, "mean factor (1 + 2)/2");
			struct ts_davis_parts parts = ts_phys_train_davis_parts(u.train, 9.81);
			struct ts_davis d = ts_phys_davis_combine(&parts, open, aero);
			CHECK_NEAR(1000 * ts_phys_davis_N(&d, 85 / 3.6) / (100e3 * 9.81), 6.39, 1e-9, 0,
				   "half in the tunnel: 6.39 permille");
			ts_track_release(&tk);
		}
		done(&u);
	}
}

/* The braking-force model: 80 kN with a constant 2000 N resistance. */
static void brake_force(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	struct setup u;
	/* level: a = 82 kN / 100 t = 0.82 m/s2; from 30 m/s: 900/1.64 = 548.780 m in 36.585 s */
	if (run(&u, "tests/data/routes/flat.yaml", "tests/data/stock", "brake_force", &o)) {
		CHECK(0, "brake_force flat: %s", u.e.msg);
	} else {
		const struct ts_trace_row *b = first_row(&u.res, TS_REG_BRAKE);
		CHECK(b != NULL, "braking phase present");
		if (b) {
			CHECK_NEAR(b->s_m, 20000 - 900 / 1.64, 0.01, 0, "braking distance with 80 kN + 2 kN");
			CHECK_NEAR(u.res.run_time_s - b->t_s, 30 / 0.82, 0, 1e-6, "braking time v/a");
			CHECK_NEAR(b->brake_N, 80e3, 1e-9, 0, "the whole braking force acts");
		}
		CHECK(u.res.max_stop_error_m < 0.01, "stop within 1 cm (%.3g m)", u.res.max_stop_error_m);
	}
	done(&u);
	/* -10 permille: a = (82 000 - 0.010 * 100 t * 9.81) / 100 t = 0.7219 m/s2: 900/1.4438 m */
	if (run(&u, "tests/data/routes/descent.yaml", "tests/data/stock", "brake_force", &o)) {
		CHECK(0, "brake_force descent: %s", u.e.msg);
	} else {
		const struct ts_trace_row *b = first_row(&u.res, TS_REG_BRAKE);
		if (b)
			CHECK_NEAR(b->s_m, 20000 - 900 / 1.4438, 0.01, 0, "braking distance on -10 permille");
		CHECK_NEAR(u.res.run_time_s - (b ? b->t_s : 0), 30 / 0.7219, 0, 1e-6, "braking time on -10 permille");
		double lhs = u.res.energy_wheel_J - u.res.energy_braking_J;
		double rhs = u.res.energy_resistance_J + u.res.energy_potential_J + u.res.energy_kinetic_J;
		CHECK_NEAR(lhs, rhs, 0, 1e-6 * u.res.energy_wheel_J / fabs(rhs), "energy balance, force braking");
		/* holding 30 m/s on the descent takes 0.010 * 981 kN - 2 kN = 7.81 kN of braking */
		int held = 0;
		for (size_t i = 0; i < u.res.ntrace; i++)
			if (u.res.trace[i].regime == TS_REG_HOLD && u.res.trace[i].s_m > 10020 - 1e-6 &&
			    u.res.trace[i].s_m < 19000) {
				CHECK_NEAR(u.res.trace[i].brake_N, 0.010 * 100e3 * 9.81 - 2000, 1e-6, 0,
					   "hold on the descent");
				held = 1;
				break;
			}
		CHECK(held, "holds on the descent");
	}
	done(&u);
	/* -90 permille: 0.090 * 981 kN - 2 kN = 86.29 kN pull against 80 kN of brakes */
	enum ts_status st = run(&u, "tests/data/routes/steep_descent.yaml", "tests/data/stock",
				"brake_force", &o);
	CHECK(st == TS_ERR_PHYSICS, "a stop the train cannot brake for is a result");
	CHECK_STR(u.e.msg, "train cannot brake at 6.000 km on -90.0 permille: needs more than 86 kN "
		  "of braking, has 80 kN", "cannot brake");
	done(&u);
}

/* Regressions of the randomized sweep (issue 8): a descent met behind an
 * event while tracing a braking curve, a train creeping below the stall
 * speed, and stopping accuracy far from the line's origin. */
static void sweep_regressions(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.mass_model = TS_MASS_POINT;
	struct setup u;
	/* 0.090 * 100 t * 9.81 - 2000 N = 86.29 kN down the descent, 80 kN of brakes:
	 * the curve from the stop meets the descent at its end, 5.980 km */
	enum ts_status st = run(&u, "tests/data/routes/descent_behind_stop.yaml", "tests/data/stock",
				"brake_force", &o);
	CHECK(st == TS_ERR_PHYSICS, "a descent behind the stop's last piece is a result (%d: %s)",
	      st, u.e.msg);
	CHECK_STR(u.e.msg, "train cannot brake at 5.980 km on -90.0 permille: needs more than 86 kN "
		  "of braking, has 80 kN", "cannot brake behind an event");
	done(&u);

	/* creep_bank.yaml: it starts (0.32 N to spare at rest) but balances at
	 * 0.0079 m/s: a stall at the start, at once, not a crawl of days; at
	 * 0.01 m/s it is 2000 + 0.4 + 0.0008 + 17999.6823 - 20000 = 0.0831 N short */
	o = (struct ts_sim_opts)TS_SIM_OPTS_INIT;
	o.min_start_accel_mps2 = 0; /* the physics alone: it just starts */
	st = run(&u, "tests/data/routes/creep_bank.yaml", "tests/data/stock", "creep_effort", &o);
	CHECK(st == TS_ERR_PHYSICS, "creeping below the stall speed is a stall (%d: %s)", st,
	      u.e.msg);
	/* the forces print alike in kN: the shortfall tells them apart */
	CHECK_STR(u.e.msg, "train stalls at 0.000 km on 18.3 permille: at 0.04 km/h, which it "
		  "cannot pass, it needs 20.000 kN, has 20.000 kN, 0.083 N short", "creep stall");
	CHECK(u.res.stalled && fabs(u.res.failed_at_m) < 1e-9, "stall flagged at 0 m (%g m)",
	      u.res.failed_at_m);
	done(&u);
}

/* Service braking capped by the braking force on a descent: the hand
 * calculation of tests/golden/run_brake_capped (3 km of -25 permille). */
static void brake_capped(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.mass_model = TS_MASS_POINT;
	struct setup u;
	enum ts_status st = run(&u, "tests/data/routes/descent_3km.yaml", "tests/data/stock",
				"brake_capped", &o);
	CHECK(st == TS_OK, "capped braking runs: %s", u.e.msg);
	double v = 80 / 3.6, aa = 122525.0 / 105000, ab = 37475.0 / 105000;
	double s1 = v * v / (2 * aa), s3 = v * v / (2 * ab);
	CHECK_NEAR(u.res.running_time_s, v / aa + (3000 - s1 - s3) / v + v / ab, 1e-6, 0,
		   "accelerate, hold, brake at the capped deceleration");
	CHECK_NEAR(u.res.brake_capped_at_m, 3000 - s3, 1e-3, 0, "braking begins 691.82 m before");
	CHECK_NEAR(u.res.brake_capped_decel_mps2, ab, 1e-9, 0, "at 0.356905 m/s2");
	CHECK_NEAR(u.res.brake_capped_m, s3, 1e-3, 0, "capped over the whole braking");
	CHECK(u.res.max_stop_error_m < 1e-4, "stops at the stop (%g m)", u.res.max_stop_error_m);
	/* the energy balance: traction = resistance + braking + kinetic + potential */
	double bal = u.res.energy_wheel_J - u.res.energy_resistance_J - u.res.energy_braking_J -
		     u.res.energy_kinetic_J - u.res.energy_potential_J;
	CHECK(fabs(bal) < 1e-6 * u.res.energy_braking_J, "energy balance %g J", bal);
	CHECK(u.res.nwarnings == 1, "one warning (%d)", u.res.nwarnings);
	done(&u);

	/* two descents: the first capped braking on -25 permille, the lowest
	 * deceleration on -30 permille, (60000 - 29430 + 2000) / 105000 */
	st = run(&u, "tests/data/routes/two_descents.yaml", "tests/data/stock", "brake_capped", &o);
	CHECK(st == TS_OK, "two descents: %s", u.e.msg);
	CHECK_NEAR(u.res.brake_capped_gradient_permille, -25, 1e-9, 0, "first capped on -25");
	CHECK_NEAR(u.res.brake_capped_decel_mps2, 32570.0 / 105000, 1e-9, 0, "lowest at -30");
	CHECK_NEAR(u.res.brake_capped_decel_gradient_permille, -30, 1e-9, 0, "its gradient");
	CHECK(u.res.brake_capped_decel_at_m > 5500 && u.res.brake_capped_decel_at_m < 8000,
	      "on the -30 permille descent (%.1f m)", u.res.brake_capped_decel_at_m);
	done(&u);
}

/* Sections between stops run on several threads give the very bits of one
 * thread: each starts at standstill with its own clock and work integrals
 * from 0, and the run adds them up in order. */
static void threads_same_bits(const char *spec, const char *stock)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	struct setup u[2];
	for (int k = 0; k < 2; k++) {
		o.threads = k ? 3 : 1;
		if (run(&u[k], "routes/demo.yaml", stock, spec, &o))
			CHECK(0, "%s on %d threads: %s", spec, o.threads, u[k].e.msg);
	}
	const struct ts_sim_result *a = &u[0].res, *b = &u[1].res;
	CHECK(a->run_time_s == b->run_time_s && a->energy_input_J == b->energy_input_J &&
		      a->energy_wheel_J == b->energy_wheel_J && a->steps == b->steps &&
		      a->max_stop_error_m == b->max_stop_error_m,
	      "%s: 1 and 3 threads give the same run (%.17g s, %.17g J vs %.17g s, %.17g J)", spec,
	      a->run_time_s, a->energy_input_J, b->run_time_s, b->energy_input_J);
	size_t same = 0;
	for (size_t i = 0; i < a->ntrace && i < b->ntrace; i++) {
		const struct ts_trace_row *p = &a->trace[i], *q = &b->trace[i];
		same += p->t_s == q->t_s && p->s_m == q->s_m && p->v_mps == q->v_mps &&
			p->a_mps2 == q->a_mps2 && p->regime == q->regime &&
			p->effort_N == q->effort_N && p->brake_N == q->brake_N &&
			p->w_train_permille == q->w_train_permille &&
			p->w_gradient_permille == q->w_gradient_permille &&
			p->w_curve_permille == q->w_curve_permille && p->power_W == q->power_W &&
			p->energy_J == q->energy_J;
	}
	CHECK(a->ntrace == b->ntrace && a->ntrace > 0 && same == a->ntrace,
	      "%s: the same driving course to the bit (%zu and %zu rows, %zu the same)", spec,
	      a->ntrace, b->ntrace, same);
	for (size_t i = 0; i < a->nstops && i < b->nstops; i++)
		CHECK(a->stops[i].arrival_s == b->stops[i].arrival_s &&
			      a->stops[i].departure_s == b->stops[i].departure_s,
		      "%s: stop %zu at the same times", spec, i);
	done(&u[0]);
	done(&u[1]);
}

/* A failure in a middle section ends the run there, whichever thread ran the
 * later sections: 22 wagons stall on the demo line's 11.5 permille between
 * Bravo and Charlie (about 276 kN needed against the 267 kN adhesion limit). */
static void threads_failure(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	struct setup u[2];
	for (int k = 0; k < 2; k++) {
		o.threads = k ? 3 : 1;
		enum ts_status st = run(&u[k], "routes/demo.yaml", "rolling_stock",
					"el18 + 22*wagon_4x18t", &o);
		CHECK(st == TS_ERR_PHYSICS && strstr(u[k].e.msg, "train stalls at 21.242 km"),
		      "stall on %d threads: %s", o.threads, u[k].e.msg);
	}
	/* the reference from Bravo (14.6 km, at rest): 54.4 km/h at most, then
	 * the speed runs out on the bank, in the rear half of the train still in
	 * the 450 m curve of 20.2 to 21.0 km: 21241.680 m */
	if (u[0].route)
		check_ref_place(u[0].res.failed_at_m, u[0].route, 22 * 72e3, 0, 1,
				"demo line, 22 wagons: the stall");
	CHECK(u[0].res.ntrace == u[1].res.ntrace && u[0].res.run_time_s == u[1].res.run_time_s,
	      "the stalled run's course is the same on 1 and 2 threads");
	done(&u[0]);
	done(&u[1]);
}

/* The minimum speed of 80 km/h broken on the demo line by 15 wagons
 * (tests/golden/run_min_speed_fail): from Bravo the train reaches 80 km/h on
 * the 5 permille and 81.9 km/h at most (18.21 km), never the ceiling (100
 * km/h to 16.2435 km, then 120, 100 from 19.0 km), and the bank of 11.5
 * permille from 18.0 km takes it below 80 km/h at 19759.627 m by the
 * reference.  Below 80 km/h after the stop it could
 * pass 80 km/h everywhere on the way (the reference's largest W(80) - F(80)
 * there is -65.3 kN), so the rule is broken by the fall, not by the climb
 * out of the stop.  At 80 km/h = 22.222 m/s on 11.5 permille, wholly on the
 * bank (18.0 + 0.2435 km < 19.76 km) and in no curve:
 *   needs 9.81/1000 (2.2 x 82.2 + 3 x 0.8^2 x 82.2 + 5 x 1080 + 11.5 x 1162.2)
 *       = 9.81/1000 x 19103.964 = 187.4099 kN,
 *   has   (0.161 + 7.5/(80 + 44)) 9.81 x 82.2 = 178.6162 kN (adhesion; P/v is
 *         262.5 kN). */
static void min_speed_fall(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.min_speed_mps = 80 / 3.6;
	struct setup u;
	enum ts_status st = run(&u, "routes/demo.yaml", "rolling_stock", "el18 + 15*wagon_4x18t", &o);
	CHECK(st == TS_ERR_PHYSICS && u.res.below_min_speed && !u.res.cannot_reach_min_speed,
	      "15 wagons fall below 80 km/h (%d: %s)", st, u.e.msg);
	const char *want = "train falls below the minimum speed of 80.0 km/h at 19.760 km on "
			   "11.5 permille: needs 187 kN, has 179 kN";
	CHECK_STR(u.e.msg, want, "message");
	if (u.route) {
		check_ref_place(u.res.failed_at_m, u.route, 15 * 72e3, 80 / 3.6, 1,
				"demo line, 15 wagons: below 80 km/h");
		struct ref_run q;
		ref_place(u.route, 15 * 72e3, 80 / 3.6, 1, 1.0 / 16, &q);
		CHECK(q.worst_short_N < 0 && q.vmax_mps < 100 / 3.6,
		      "the reference: 80 km/h can be passed after the stop (%.1f kN short at worst), "
		      "the ceiling never reached in the section (%.2f km/h)", q.worst_short_N / 1000,
		      q.vmax_mps * 3.6);
	}
	CHECK_NEAR(u.res.failed_needs_N, 9.81 * 19103.964, 0, 1e-6, "needs 187.41 kN at 80 km/h");
	CHECK_NEAR(u.res.failed_has_N, (0.161 + 7.5 / 124) * 9.81 * 82.2e3, 0, 1e-6,
		   "has 178.62 kN at 80 km/h");
	CHECK_NEAR(u.res.failed_gradient_permille, 11.5, 1e-9, 0, "on the bank");
	done(&u);
}

/* Curve resistance by hand: the const_effort train (100 t, 20 m, a constant
 * 200 kN against W = 2000 + 40 v + 8 v^2 N, m_eff 105 t, braking 0.5 m/s2)
 * on tests/data/routes/curve_hold.yaml, level and limited to 30 m/s as the
 * flat line, holds 30 m/s through a curve in each of Röckl's ranges:
 * 650/(500 - 55) = 1.460674 permille over 2000 m, 750/300 = 2.5 over 1000 m,
 * 5 (R <= 150 m) over 500 m; at M g = 981 kN their work is
 *   981 kN (1.460674 x 2 + 2.5 x 1 + 5 x 0.5) km = 7.770843 MJ (2.158567 kWh)
 * and with 800/R (1.6, 2.666667, 6.666667 permille) 9.0252 MJ (2.507 kWh).
 * Holding on the level the effort is F = W(30) + w_c M g, so the wheel work
 *   E_wheel = F s_v + W(30) (19100 - s_v) + the curve work,
 * s_v the closed-form distance to 30 m/s (closed_form_effort), braking from
 * 19100 m traction-free (m_eff b = 52.5 kN is more than W); the work against
 * resistance adds the accelerating phase's F s_v - m_eff V^2/2 and the
 * braking phase's int W dx = 900 A + (2/3) 900^1.5 B + 900^2/2 C = 5.76 MJ
 * (v^2 = 900 - x).  The running time is the flat line's: the curves never
 * slow the train.  Under the strip model the mean over the train integrates
 * to the same work, each curve being wholly passed while holding. */
static void curve_hold(void)
{
	const double m = 100e3 * 1.05, A = 2000, B = 40, C = 8, F = 200e3, V = 30, Mg = 100e3 * 9.81;
	double disc = sqrt(B * B - 4 * C * (A - F));
	double p = (-B + disc) / (2 * C), q = (-B - disc) / (2 * C);
	double k = m / (C * (p - q));
	double t_v = k * log(p * (V - q) / (-q * (p - V)));
	double s_v = k * (-p * log((p - V) / p) + q * log((V - q) / (-q)));
	double W_V = A + B * V + C * V * V, s_b = 20000 - V * V / (2 * 0.5);
	double I_b = 900 * A + 2.0 / 3 * pow(900, 1.5) * B + 900.0 * 900 / 2 * C;
	static const double from[3] = {6000, 10000, 13000}, len[3] = {2000, 1000, 500};
	for (int model = 0; model < 3; model++) {
		int r800 = model == 2;
		double wc[3] = {650.0 / 445, 750.0 / 300, 5};
		if (r800) {
			wc[0] = 800.0 / 500;
			wc[1] = 800.0 / 300;
			wc[2] = 800.0 / 120;
		}
		double curve_J = Mg / 1000 * (wc[0] * len[0] + wc[1] * len[1] + wc[2] * len[2]);
		struct ts_sim_opts o = TS_SIM_OPTS_INIT;
		o.record = 1;
		o.mass_model = model == 1 ? TS_MASS_POINT : TS_MASS_STRIP;
		o.phys.curve = r800 ? TS_CURVE_800R : TS_CURVE_ROCKL;
		const char *what = model == 0 ? "Röckl, strip" : model == 1 ? "Röckl, point" : "800/R, strip";
		char w[128];
		struct setup u;
		if (run(&u, "tests/data/routes/curve_hold.yaml", "tests/data/stock", "const_effort", &o)) {
			CHECK(0, "curve run (%s): %s", what, u.e.msg);
			done(&u);
			continue;
		}
		snprintf(w, sizeof w, "%s: wheel work with the curves (closed form)", what);
		CHECK_NEAR(u.res.energy_wheel_J, F * s_v + W_V * (s_b - s_v) + curve_J, 0, 1e-7, w);
		snprintf(w, sizeof w, "%s: work against resistance (closed form)", what);
		CHECK_NEAR(u.res.energy_resistance_J,
			   F * s_v - m * V * V / 2 + W_V * (s_b - s_v) + curve_J + I_b, 0, 1e-7, w);
		snprintf(w, sizeof w, "%s: running time as on the flat line", what);
		CHECK_NEAR(u.res.running_time_s, t_v + (s_b - s_v) / V + V / 0.5, 0, 1e-7, w);
		/* the point model's rows where the head enters each curve (an event
		 * row holds the piece entered): holding, with the curve's own value */
		int seen[3] = {0, 0, 0};
		for (size_t i = 0; model == 1 && i < u.res.ntrace; i++) {
			const struct ts_trace_row *r = &u.res.trace[i];
			for (int c = 0; c < 3; c++)
				if (fabs(r->s_m - from[c]) < 1e-6) {
					CHECK(r->regime == TS_REG_HOLD, "holding into curve %d", c);
					CHECK_NEAR(r->w_curve_permille, wc[c], 1e-12, 0, "the curve's permille");
					CHECK_NEAR(r->effort_N, W_V + wc[c] * Mg / 1000, 1e-6, 0,
						   "holding effort W(30) + w_c M g");
					seen[c] = 1;
				}
		}
		CHECK(model != 1 || (seen[0] && seen[1] && seen[2]), "a trace row at every curve");
		done(&u);
	}
}

/* A route built in memory with stops closer than the 1 mm resolution is
 * refused by ts_sim_new (route.c refuses it in a file); at 1 mm the run
 * stays on the route and stops where it should.  Before, a stop 4.9e-324 m
 * on gave a run of 1108 m: the event root g = x - 4.9e-324 changed sign
 * unseen, as CVODE's test g_lo g_hi < 0 underflowed to 0. */
static void resolution(void)
{
	struct setup u;
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	enum ts_status st = run(&u, "tests/data/routes/flat.yaml", "rolling_stock", "el18", &o);
	CHECK(st == TS_OK, "flat: %s", u.e.msg);
	ts_sim_free(u.sim);
	u.sim = NULL;
	double near[2] = {4.9e-324, 0.9999e-3}, ok[2] = {1e-3, 0.01};
	for (int k = 0; k < 2; k++) {
		u.route->stops[1].at_m = near[k];
		ts_err_init(&u.e);
		st = ts_sim_new(u.route, u.train, &o, &u.sim, &u.e);
		CHECK(st == TS_ERR_INPUT && !u.sim && strstr(u.e.msg, "less than the resolution of 1 mm"),
		      "stops %g m apart: %d %s", near[k], st, u.e.msg);
		ts_sim_free(u.sim);
		u.sim = NULL;
	}
	for (int k = 0; k < 2; k++) {
		u.route->stops[1].at_m = ok[k];
		ts_err_init(&u.e);
		ts_sim_result_release(&u.res);
		st = ts_sim_new(u.route, u.train, &o, &u.sim, &u.e);
		if (!st)
			st = ts_sim_run(u.sim, &u.res, &u.e);
		CHECK(st == TS_OK, "stops %g m apart: %s", ok[k], u.e.msg);
		double far = 0;
		for (size_t i = 0; i < u.res.ntrace; i++)
			if (u.res.trace[i].s_m > far)
				far = u.res.trace[i].s_m;
		/* on the route to the stop tolerance of 1 cm, and met within it */
		CHECK(far <= ok[k] + 0.01 && u.res.max_stop_error_m < 0.01,
		      "stops %g m apart: the course reaches %g m, stop error %g m", ok[k], far,
		      u.res.max_stop_error_m);
		ts_sim_free(u.sim);
		u.sim = NULL;
	}
	done(&u);
}

/* An rtol outside (0, TS_SIM_RTOL_MAX = 1e-2) is refused by ts_sim_new
 * with TS_ERR_INPUT and no handle (before, it became 1e-8 unseen); the
 * ends inside are taken. */
static void rtol_range(void)
{
	struct setup u;
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	enum ts_status st = run(&u, "tests/data/routes/flat.yaml", "rolling_stock", "el18", &o);
	CHECK(st == TS_OK, "flat: %s", u.e.msg);
	ts_sim_free(u.sim);
	u.sim = NULL;
	const double bad[] = {0, -1e-8, 1e-2, 0.5, INFINITY, NAN};
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		o.rtol = bad[k];
		ts_err_init(&u.e);
		/* NaN fails the range test by comparison, which raises the
		 * invalid flag: the trap off for it alone */
		if (isnan(bad[k]))
			fedisableexcept(FE_INVALID);
		st = ts_sim_new(u.route, u.train, &o, &u.sim, &u.e);
		if (isnan(bad[k])) {
			feclearexcept(FE_INVALID);
			check_traps();
		}
		CHECK(st == TS_ERR_INPUT && !u.sim && strstr(u.e.msg, "is out of range (expected more "
								   "than 0 and less than 0.01)"),
		      "rtol %g: status %d, '%s'", bad[k], (int)st, u.e.msg);
		ts_sim_free(u.sim);
		u.sim = NULL;
	}
	o.rtol = 0;
	ts_err_init(&u.e);
	ts_sim_new(u.route, u.train, &o, &u.sim, &u.e);
	CHECK_STR(u.e.msg,
		  "the relative tolerance rtol 0 is out of range (expected more than 0 and less "
		  "than 0.01)",
		  "rtol 0");
	const double good[] = {1e-14, 1e-3, 0.0099};
	for (size_t k = 0; k < sizeof good / sizeof good[0]; k++) {
		o.rtol = good[k];
		ts_err_init(&u.e);
		st = ts_sim_new(u.route, u.train, &o, &u.sim, &u.e);
		CHECK(st == TS_OK && u.sim, "rtol %g: status %d, '%s'", good[k], (int)st, u.e.msg);
		ts_sim_free(u.sim);
		u.sim = NULL;
	}
	done(&u);
}

int main(void)
{
	check_traps();
	strip_mean();
	closed_form_effort();
	closed_form_power();
	demo_invariants("el18 + 10*wagon_4x18t", 1e-9);
	demo_invariants("db_425", 1e-9);
	demo_invariants("2*db_642", 1e-9);
	demo_invariants("class_66 + 12*facs_124", 1e-9);
	demo_invariants("brake_force", 1e-8);
	tunnel_hold();
	convergence();
	stalls();
	brake_force();
	sweep_regressions();
	brake_capped();
	threads_same_bits("el18 + 10*wagon_4x18t", "rolling_stock");
	threads_same_bits("db_642", "rolling_stock");
	threads_same_bits("brake_force", "tests/data/stock");
	threads_failure();
	min_speed_fall();
	curve_hold();
	resolution();
	rtol_range();
	return check_done("sim");
}
