/* test_physics.c - every formula of physics.c against hand calculations
 * and the seed chapter (sections 7.2, 7.3). */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "trainsim/trainsim.h"

static struct ts_train *train(struct ts_stock *st, const char *spec)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	enum ts_status rc = ts_train_build(st, spec, &t, &e);
	/* a train that does not build fails here, counted (its checks are skipped) */
	CHECK(rc == TS_OK && t, "train %s: %s", spec, e.msg);
	return t;
}

/* The speeds where the effort has a kink, for the integrator's restarts. */
static void kinks(struct ts_stock *st)
{
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_train *t = train(st, "el18");
	if (t) {
		/* el18 (seed 7.3): Curtius-Kniffler adhesion on 82.2 t, (0.161 + 7.5/44)
		 * 9.81 * 82.2 t = 267.3 kN at rest, under the 275 kN starting effort at
		 * every speed; power 5.8333 MW: one kink, where the adhesion limit meets
		 * P/v: (0.161 + 7.5/(3.6 v + 44)) 9.81 * 82200 = 5833333.3 / v, near
		 * 127 km/h (mu 0.2048: 165.2 kN both).  Where P/v meets the starting
		 * effort, 76.4 km/h, adhesion (180 kN) governs: no kink there. */
		double *k = NULL;
		size_t n = ts_phys_effort_kinks(t, &o, 200 / 3.6, &k);
		CHECK(n == 1, "el18: one kink below 200 km/h (%zu)", n);
		if (n == 1) {
			double v = k[0];
			double adh = (0.161 + 7.5 / (3.6 * v + 44)) * 9.81 * 82200;
			CHECK(fabs(adh - 5833333.3 / v) < 1e-9 * adh,
			      "el18 kink: adhesion %.6f N = P/v %.6f N at %.4f km/h", adh,
			      5833333.3 / v, v * 3.6);
			CHECK(v * 3.6 > 126 && v * 3.6 < 128, "el18 kink between 126 and 128 km/h: %.3f",
			      v * 3.6);
		}
		free(k);
		ts_train_free(t);
	}
	t = train(st, "db_642");
	if (t) {
		/* db_642: a 1 km/h effort table from 0 to its last row: every row
		 * inside (0, 100 km/h) is a breakpoint (rows at 1, 2, ... 99 km/h) */
		double *k = NULL;
		size_t n = ts_phys_effort_kinks(t, &o, 100 / 3.6, &k);
		int rows = 0;
		for (size_t i = 0; i < n; i++) {
			double kmh = k[i] * 3.6;
			if (fabs(kmh - floor(kmh + 0.5)) < 1e-9)
				rows++;
			if (i)
				CHECK(k[i] > k[i - 1], "kinks ascending");
		}
		CHECK(rows == 99, "db_642: the 99 table rows between 0 and 100 km/h are kinks (%d)", rows);
		free(k);
		ts_train_free(t);
	}
}

/* Starting resistance: each vehicle's, stated or its kind's default
 * (2.5 permille, AREMA via Open Rails), never below its running resistance
 * at rest; and the default minimum starting acceleration. */
static void starting(void)
{
	struct ts_stock *st = ts_stock_open("rolling_stock");
	struct ts_stock *test = ts_stock_open("tests/data/stock");
	struct ts_train *t = train(st, "el18 + 3*wagon_4x18t");
	if (t) {
		const struct ts_vehicle *loco = t->groups[0].v, *wagon = t->groups[1].v;
		CHECK(!loco->starting_resistance_stated && !wagon->starting_resistance_stated,
		      "neither states one");
		CHECK_NEAR(loco->starting_resistance_permille, 2.5, 0, 0, "the default: 2.5 permille");
		/* the EL 18's 2.5 above its 2.2 at rest; the wagons' running 5 above 2.5:
		 * 9.81/1000 (2.5 * 82.2 + 5 * 216) = 12.61395 kN */
		CHECK_NEAR(ts_phys_start_resistance_N(t, 9.81), 9.81 * (2.5 * 82.2 + 5 * 216), 1e-6, 0,
			   "starting resistance of el18 + 3 wagons");
		CHECK_NEAR(ts_phys_default_start_accel_mps2(t), 0.01, 0, 0, "with wagons: freight");
		ts_train_free(t);
	}
	t = train(st, "db_425");
	if (t) {
		CHECK_NEAR(ts_phys_default_start_accel_mps2(t), 0.02, 0, 0, "a multiple unit: passenger");
		ts_train_free(t);
	}
	t = train(test, "creep_effort + 2*plain_bearing_wagon");
	if (t) {
		/* creep_effort states 0 (its 2000 N at rest stay); the wagons state
		 * 12.5 permille of their 30 t, above their 2 at rest:
		 * 2000 N + 12.5e-3 * 60 t * 9.81 = 2000 + 7357.5 N */
		CHECK(t->groups[1].v->starting_resistance_stated, "the wagon states it");
		CHECK_NEAR(ts_phys_start_resistance_N(t, 9.81), 2000 + 12.5e-3 * 60e3 * 9.81, 1e-6, 0,
			   "stated starting resistances");
		ts_train_free(t);
	}
	t = train(test, "creep_effort + 2*plain_bearing_wagon_dan");
	if (t) {
		/* 12.5 daN/t = 0.125 N/kg of the wagons' 60 t: 7500 N at any gravity,
		 * above their running 2 permille at rest (1177 N) */
		CHECK_NEAR(ts_phys_start_resistance_N(t, 9.81), 2000 + 7500, 1e-6, 0,
			   "daN/t at 9.81 m/s2");
		CHECK_NEAR(ts_phys_start_resistance_N(t, 9.80665), 2000 + 7500, 1e-6, 0,
			   "daN/t at 9.80665 m/s2");
		ts_train_free(t);
	}
	ts_stock_free(test);
	ts_stock_free(st);
}

int main(void)
{
	check_traps();
	/* Röckl (seed eq. curve_resistance) */
	CHECK_NEAR(ts_phys_curve_permille(300, TS_CURVE_ROCKL), 2.5, 1e-12, 0, "Rockl 300 m: 750/300");
	CHECK_NEAR(ts_phys_curve_permille(500, TS_CURVE_ROCKL), 650.0 / 445, 1e-12, 0,
		   "Rockl 500 m: 650/(500-55) = 1.4607");
	CHECK_NEAR(ts_phys_curve_permille(500, TS_CURVE_ROCKL), 1.461, 5e-4, 0, "Rockl 500 m ~ 1.461 (issue)");
	CHECK_NEAR(ts_phys_curve_permille(120, TS_CURVE_ROCKL), 5.0, 1e-12, 0, "Rockl 120 m: 5");
	CHECK_NEAR(ts_phys_curve_permille(400, TS_CURVE_ROCKL), 650.0 / 345, 1e-12, 0, "Rockl 400 m: 650/345");
	CHECK_NEAR(ts_phys_curve_permille(150, TS_CURVE_ROCKL), 5.0, 1e-12, 0, "Rockl 150 m: 5 (= 750/150)");
	CHECK_NEAR(ts_phys_curve_permille(1200, TS_CURVE_ROCKL), 650.0 / 1145, 1e-12, 0, "Rockl 1200 m");
	CHECK_NEAR(ts_phys_curve_permille(INFINITY, TS_CURVE_ROCKL), 0, 0, 0, "straight");
	CHECK_NEAR(ts_phys_curve_permille(400, TS_CURVE_800R), 2.0, 1e-12, 0, "800/R at 400 m");
	/* gradient */
	CHECK_NEAR(ts_phys_gradient_permille(6, 0), 6, 0, 0, "w = s");
	CHECK_NEAR(ts_phys_gradient_permille(-12, 0), -12, 0, 0, "w = s downhill");
	/* 1000 sin(atan(0.04)) = 1000 * 0.04/sqrt(1.0016) = 39.968038 */
	CHECK_NEAR(ts_phys_gradient_permille(40, 1), 40 / sqrt(1.0016), 1e-9, 0, "exact 40 permille");
	/* adhesion, v in km/h */
	struct ts_adhesion ck = {TS_ADH_CK, 0, {0, 0, 0}}, chapter = {TS_ADH_CHAPTER, 0, {0, 0, 0}};
	CHECK_NEAR(ts_phys_adhesion_mu(&ck, 0), 0.161 + 7.5 / 44, 1e-12, 0, "CK at 0: 0.33145");
	CHECK_NEAR(ts_phys_adhesion_mu(&ck, 140 / 3.6), 0.161 + 7.5 / 184, 1e-12, 0, "CK at 140 km/h");
	CHECK_NEAR(ts_phys_adhesion_mu(&chapter, 100 / 3.6), 0.139 + 4.48 / 134.2, 1e-12, 0,
		   "the chapter's curve (7.3.2) at 100 km/h");
	struct ts_adhesion c15 = {TS_ADH_CONST, 0.15, {0, 0, 0}};
	CHECK_NEAR(ts_phys_adhesion_mu(&c15, 30), 0.15, 0, 0, "constant mu");
	double tx[] = {0, 10, 20}, ty[] = {0.3, 0.2, 0.15};
	struct ts_adhesion tab = {TS_ADH_TABLE, 0, {3, tx, ty}};
	CHECK_NEAR(ts_phys_adhesion_mu(&tab, 15), 0.175, 1e-12, 0, "table midpoint");
	CHECK_NEAR(ts_phys_adhesion_mu(&tab, 50), 0.15, 1e-12, 0, "table held beyond its end");
	CHECK_NEAR(ts_phys_adhesion_mu(&tab, -1), 0.3, 1e-12, 0, "table held before its start");

	struct ts_stock *st = ts_stock_open("rolling_stock");
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_forces f;
	struct ts_train *t = train(st, "el18");
	if (t) {
		/* seed 7.3: w = 2.2 + 3 (1.4)^2 = 8.08 permille */
		ts_phys_forces(t, &o, 140 / 3.6, 0, INFINITY, &f);
		CHECK_NEAR(f.w_train_permille, 8.08, 1e-9, 0, "el18 w_train at 140 km/h (seed)");
		CHECK_NEAR(f.resistance_N, 8.08e-3 * 82.2e3 * 9.81, 1e-6, 0, "el18 resistance");
		CHECK_NEAR(f.effort.motor_N, 150e3, 0.1, 0, "el18 effort at 140 km/h: 150 kN (seed)");
		CHECK(f.effort.limit == TS_LIMIT_POWER, "el18 at 140 km/h limited by power");
		CHECK_NEAR(f.effort.adhesion_N, (0.161 + 7.5 / 184) * 82.2e3 * 9.81, 1e-6, 0,
			   "el18 adhesion limit at 140 km/h (CK)");
		/* seed Assignment 1(c)(i): mu = 275 / (82.2 * 9.81) = 0.341 */
		ts_phys_forces(t, &o, 0, 0, INFINITY, &f);
		CHECK_NEAR(f.adhesion_required, 275e3 / (82.2e3 * 9.81), 1e-12, 0, "adhesion needed at start");
		CHECK_NEAR(f.adhesion_required, 0.341, 5e-4, 0, "adhesion needed at start ~ 0.341");
		CHECK(f.effort.limit == TS_LIMIT_ADHESION, "el18 at rest limited by adhesion (0.331 < 0.341)");
		CHECK_NEAR(f.effort.available_N, (0.161 + 7.5 / 44) * 82.2e3 * 9.81, 1e-6, 0,
			   "el18 at rest: CK adhesion 267.28 kN");
		/* gradient and curve add as per mille of the weight */
		ts_phys_forces(t, &o, 100 / 3.6, 6, 300, &f);
		CHECK_NEAR(f.w_total_permille, 2.2 + 3 + 6 + 2.5, 1e-9, 0, "w_total = train + gradient + curve");
		/* override of the effort (seed: "take the available effort as 150 kN") */
		struct ts_phys_opts ov = o;
		ov.effort_override_N = 150e3;
		ts_phys_forces(t, &ov, 50 / 3.6, 0, INFINITY, &f);
		CHECK_NEAR(f.effort.motor_N, 150e3, 1e-9, 0, "effort override");
		ts_train_free(t);
	}
	t = train(st, "2*el18 + 980t*wagon_4x18t");
	if (t) {
		/* seed Assignment 1(c)(iii): two EL 18, 980 t, mu = 0.15:
		 * adhesion 0.15 * 164.4 t * 9.81 = 241.91 kN */
		struct ts_phys_opts wet = o;
		wet.adhesion.model = TS_ADH_CONST;
		wet.adhesion.mu = 0.15;
		ts_phys_forces(t, &wet, 140 / 3.6, 0, INFINITY, &f);
		CHECK_NEAR(t->mass_kg, 1144.4e3, 1e-6, 0, "2*82.2 t + 980 t");
		CHECK_NEAR(f.effort.available_N, 0.15 * 164.4e3 * 9.81, 1e-6, 0, "two el18 wet adhesion");
		CHECK(f.effort.limit == TS_LIMIT_ADHESION, "limited by adhesion (241.9 < 300 kN)");
		/* one EL 18 alone: half of the two (0.15 * 82.2 t * 9.81 = 120.96 kN);
		 * a wagon has no traction */
		struct ts_effort one, wagon;
		ts_phys_unit_effort(t->groups[0].v, &wet, 140 / 3.6, &one);
		CHECK_NEAR(one.available_N, f.effort.available_N / 2, 1e-6, 0, "one el18 of two");
		CHECK_NEAR(one.motor_N, f.effort.motor_N / 2, 1e-6, 0, "one el18: half the motor effort");
		CHECK(one.limit == TS_LIMIT_ADHESION, "one el18 limited by adhesion");
		ts_phys_unit_effort(t->groups[t->ngroups - 1].v, &wet, 140 / 3.6, &wagon);
		CHECK(wagon.available_N == 0 && wagon.motor_N == 0, "a wagon alone has no effort");
		/* w_train mass-weighted: (8.08 * 164.4 + 5 * 980) / 1144.4 */
		CHECK_NEAR(f.w_train_permille, (8.08 * 164.4 + 5 * 980) / 1144.4, 1e-9, 0,
			   "mass-weighted train resistance");
		ts_train_free(t);
	}
	/* Davis from a specific form with headwind: w = a + c((v + dv)/100)^2 */
	struct ts_vehicle v = {0};
	v.mass_kg = 50e3;
	v.res.a_permille = 1.5;
	v.res.c_permille_s2_per_m2 = 4 * 0.036 * 0.036;  /* c = 4 permille per (100 km/h)^2 */
	v.res.headwind_mps = 15 / 3.6;
	struct ts_group gr = {&v, 2};
	struct ts_train tt = {0};
	tt.ngroups = 1;
	tt.groups = &gr;
	struct ts_davis d = ts_phys_train_davis(&tt, 9.81);
	/* at 85 km/h: w = 1.5 + 4 ((85 + 15)/100)^2 = 5.5 permille of 100 t * 9.81 */
	CHECK_NEAR(ts_phys_davis_N(&d, 85 / 3.6), 5.5e-3 * 100e3 * 9.81, 1e-6, 0, "Strahl with headwind");
	struct ts_davis_parts parts = ts_phys_train_davis_parts(&tt, 9.81);
	struct ts_davis open = ts_phys_davis_combine(&parts, 1, 1);
	CHECK_NEAR(ts_phys_davis_N(&open, 85 / 3.6), ts_phys_davis_N(&d, 85 / 3.6), 1e-9, 0,
		   "the parts in the open air add up to the open-air resistance");
	/* in a tunnel of factor 2 the factor takes c v^2 and there is no headwind:
	 * 1.5 + 2 x 4 (85/100)^2 = 1.5 + 5.78 = 7.28 permille */
	struct ts_davis d2 = ts_phys_davis_combine(&parts, 0, 2);
	CHECK_NEAR(ts_phys_davis_N(&d2, 85 / 3.6), 7.28e-3 * 100e3 * 9.81, 1e-6, 0,
		   "tunnel factor 2 on c v^2, no headwind");
	/* half the train in the tunnel (strip mean): open share 0.5, mean factor
	 * (1 + 2)/2 = 1.5; c (v + dv)^2 - c v^2 = 4 - 2.89 = 1.11 is the headwind
	 * share, so 1.5 + 0.5 x 1.11 + 1.5 x 2.89 = 1.5 + 0.555 + 4.335 = 6.39 permille */
	struct ts_davis half = ts_phys_davis_combine(&parts, 0.5, 1.5);
	CHECK_NEAR(ts_phys_davis_N(&half, 85 / 3.6), 6.39e-3 * 100e3 * 9.81, 1e-6, 0,
		   "half in a tunnel of factor 2");
	/* at rest the tunnel leaves only a: 1.5 permille (outside 1.5 + 4 x 0.15^2 = 1.59) */
	CHECK_NEAR(ts_phys_davis_N(&d2, 0), 1.5e-3 * 100e3 * 9.81, 1e-6, 0, "tunnel at rest");
	CHECK_NEAR(ts_phys_davis_N(&d, 0), 1.59e-3 * 100e3 * 9.81, 1e-6, 0, "open air at rest");
	kinks(st);
	ts_stock_free(st);
	starting();
	return check_done("physics");
}
