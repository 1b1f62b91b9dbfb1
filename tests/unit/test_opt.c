/* test_opt.c - maxload and maxgrade: the seed's worked example and
 * Assignment 1(c) by hand, route answers checked by simulation (the
 * answer + 1 % fails, - 1 % passes) and against a reference integration
 * written here, and load and gradient tables cell by cell against hand
 * calculations. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/trainsim.h"

/* Run @locos + @mass_t of @wagon over @route; 0 when it passes every check. */
static enum ts_status run_with(struct ts_stock *st, const struct ts_route *r, const char *locos,
			       const char *wagon, double mass_t, const struct ts_sim_opts *o,
			       double max_time_s, char *msg, size_t n)
{
	char spec[256];
	snprintf(spec, sizeof spec, "%s + %.9gt*%s", locos, mass_t, wagon);
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	enum ts_status s = ts_train_build(st, spec, &t, &e);
	if (!s)
		s = ts_sim_new(r, t, o, &sim, &e);
	if (!s)
		s = ts_sim_run(sim, &res, &e);
	snprintf(msg, n, "%s", e.msg);
	if (!s && max_time_s > 0 && res.running_time_s > max_time_s) {
		snprintf(msg, n, "running time %.1f s > %.1f s", res.running_time_s, max_time_s);
		s = TS_ERR_PHYSICS;
	}
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	return s;
}

#include "ref_el18.h"

/* The reference's heaviest trailing mass (t) in [lo_t, hi_t], bisected to
 * 1e-4 t (7e-8 of it) in steps of @h: with no stall in section @i of @route
 * (@max_time_s 0), or with the whole run within @max_time_s.  The answer
 * moves by 1.2e-3 t from the step 1 m to 1/4 m and by 5e-5 t (4e-8 of it)
 * from 1/4 m to 1/16 m on the demo line, by less than 1e-6 t from 1 m to
 * 1/16 m on the long climb. */
static double ref_maxload(const struct ts_route *r, size_t i, double max_time_s, double lo_t,
			  double hi_t, double h)
{
	for (int it = 0; it < 60 && hi_t - lo_t > 1e-4; it++) {
		double mid = (lo_t + hi_t) / 2, T = 0;
		int ok = 1;
		for (size_t k = max_time_s > 0 ? 0 : i; ok && k + 1 < r->nstops; k++) {
			struct ref_run q;
			ref_setup(&q, r, mid * 1e3);
			q.h_m = h;
			ref_section(&q, k);
			ok = !q.stalled;
			T += q.time_s;
			if (!(max_time_s > 0))
				break;
		}
		if (ok && max_time_s > 0)
			ok = T <= max_time_s;
		if (ok)
			lo_t = mid;
		else
			hi_t = mid;
	}
	return (lo_t + hi_t) / 2;
}

static void seed_examples(struct ts_stock *st)
{
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_err e;
	ts_err_init(&e);
	/* seed 7.3: (150 000/9.81 - (8.08 + 6) 82.2) / (5 + 6) = 1284.83 t; floor(1284.83/72) = 17 */
	struct ts_maxload_result r;
	enum ts_status s = ts_opt_maxload_steady(st, "el18", "wagon_4x18t", &o, 140 / 3.6, 6,
						 INFINITY, &oo, &r, &e);
	CHECK(s == TS_OK, "maxload steady: %s", e.msg);
	double want = (150e3 / 9.81 - (8.08 + 6) * 82.2) / (5 + 6);
	CHECK_NEAR(r.mass_kg / 1000, want, 0, 1e-6, "seed 7.3 maximum wagon mass");
	CHECK_NEAR(r.mass_kg / 1000, 1285, 1, 0, "seed 7.3: about 1285 t");
	CHECK(r.wagons == 17, "seed 7.3: 17 fully loaded wagons, got %ld", r.wagons);
	CHECK_NEAR(r.wagon_gross_kg, 72e3, 1e-9, 0, "gross wagon 4 x 18 t");
	CHECK(r.limited_by == TS_BIND_POWER, "limited by power");
	CHECK(r.evaluations > 1 && r.evaluations < 100, "evaluations %d", r.evaluations);
	/* with the seed's "take the available effort as 150 kN" override: the same */
	struct ts_phys_opts ov = o;
	ov.effort_override_N = 150e3;
	s = ts_opt_maxload_steady(st, "el18", "wagon_4x18t", &ov, 140 / 3.6, 6, INFINITY, &oo, &r, &e);
	CHECK_NEAR(r.mass_kg / 1000, want, 0, 1e-6, "seed 7.3 with --tractive-effort 150 kN");

	/* Assignment 1(c)(iii): two EL 18, 980 t, mu = 0.15, 140 km/h:
	 * 0.15 * 164.4 * 9.81 = 241.9146 kN available; level resistance
	 * 9.81/1000 (8.08 * 164.4 + 5 * 980) = 61.1001 kN; the rest over the
	 * weight 1144.4 t * 9.81: s = 1000 (241.9146 - 61.1001) / 11226.564 = 16.106 */
	struct ts_train *t = NULL;
	s = ts_train_build(st, "2*el18 + 980t*wagon_4x18t", &t, &e);
	CHECK(s == TS_OK, "train: %s", e.msg);
	struct ts_phys_opts wet = o;
	wet.adhesion.model = TS_ADH_CONST;
	wet.adhesion.mu = 0.15;
	struct ts_maxgrade_result g;
	s = ts_opt_maxgrade_steady(t, &wet, 140 / 3.6, INFINITY, &oo, &g, &e);
	CHECK(s == TS_OK, "maxgrade: %s", e.msg);
	double fa = 0.15 * 164.4 * 9.81, w0 = 9.81e-3 * (8.08 * 164.4 + 5 * 980);
	CHECK_NEAR(g.gradient_permille, 1000 * (fa - w0) / (1144.4 * 9.81), 0, 1e-6,
		   "Assignment 1(c)(iii) steepest gradient");
	CHECK_NEAR(g.gradient_permille, 16.1, 0.01, 0, "about 16.1 permille");
	CHECK(g.limited_by == TS_BIND_ADHESION, "limited by adhesion");
	/* starting: Curtius-Kniffler at rest, (0.161 + 7.5/44) 164.4 * 9.81 = 534.56 kN,
	 * against the starting resistance 9.81/1000 (2.5 * 164.4 + 5 * 980) (the
	 * locomotives' default 2.5 permille above their 2.2 at rest, the wagons'
	 * running 5 permille above the default 2.5) and a freight train's
	 * 0.01 m/s2 of the effective mass 164.4 * 1.09 + 980/72 (72 + 0.0982 * 22) t
	 * (the wagon's factor 1.0982 on its 22 t tare) */
	s = ts_opt_maxgrade_start(t, &o, INFINITY, &oo, &g, &e);
	CHECK(s == TS_OK, "maxgrade --start: %s", e.msg);
	double f0 = (0.161 + 7.5 / 44) * 164.4 * 9.81, r0 = 9.81e-3 * (2.5 * 164.4 + 5 * 980);
	double a0 = 0.01 * (164.4 * 1.09 + 980.0 / 72 * (72 + 0.0982 * 22));
	CHECK_NEAR(g.gradient_permille, 1000 * (f0 - r0 - a0) / (1144.4 * 9.81), 0, 1e-6,
		   "start gradient");
	CHECK(g.limited_by == TS_BIND_START, "limited by the start");
	CHECK_NEAR(g.start_accel_mps2, 0.01, 0, 0, "a freight train's default");
	/* the physics alone: no minimum acceleration */
	struct ts_opt_opts o0 = oo;
	o0.min_start_accel_mps2 = 0;
	s = ts_opt_maxgrade_start(t, &o, INFINITY, &o0, &g, &e);
	CHECK_NEAR(g.gradient_permille, 1000 * (f0 - r0) / (1144.4 * 9.81), 0, 1e-6,
		   "start gradient without acceleration");
	/* on a 300 m curve Röckl gives 750/300 = 2.5 permille more to overcome */
	s = ts_opt_maxgrade_start(t, &o, 300, &o0, &g, &e);
	CHECK_NEAR(g.gradient_permille, 1000 * (f0 - r0) / (1144.4 * 9.81) - 2.5, 0, 1e-6,
		   "start gradient on a 300 m curve");
	ts_train_free(t);

	/* infeasible: with 50 kN an EL 18 alone needs (8.08 + 60) 82.2 * 9.81/1000
	 * = 54.90 kN at 140 km/h on 60 permille */
	struct ts_phys_opts weak = o;
	weak.effort_override_N = 50e3;
	ts_err_init(&e);
	s = ts_opt_maxload_steady(st, "el18", "wagon_4x18t", &weak, 140 / 3.6, 60, INFINITY, &oo, &r, &e);
	CHECK(s == TS_ERR_PHYSICS, "no load at all is an answer with a reason");
	CHECK_STR(e.msg, "the locomotives alone cannot hold 140.0 km/h on 60.0 permille: need 54.9 "
		  "kN, have 50.0 kN; no load can be hauled", "reason");
}

static void route_case(struct ts_stock *st, const char *file, const char *adhesion_mu,
		       double min_speed_kmh, double max_time_s, enum ts_bind want_bind, double lo_t,
		       double hi_t, const char *what)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r;
	if (ts_route_load(file, &r, &e)) {
		CHECK(0, "%s: %s", file, e.msg);
		return;
	}
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	if (adhesion_mu) {
		so.phys.adhesion.model = TS_ADH_CONST;
		so.phys.adhesion.mu = atof(adhesion_mu);
	}
	so.min_speed_mps = min_speed_kmh / 3.6;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_maxload_result res;
	enum ts_status s = ts_opt_maxload_route(st, "el18", "wagon_4x18t", r, &so, max_time_s, &oo,
						&res, &e);
	CHECK(s == TS_OK, "%s: %s", what, e.msg);
	CHECK(res.limited_by == want_bind, "%s: limited by %s (%s)", what,
	      ts_bind_name(res.limited_by), res.where);
	double m = res.mass_kg / 1000;
	CHECK(m >= lo_t && m <= hi_t, "%s: %.3f t in [%.3f, %.3f]", what, m, lo_t, hi_t);
	char msg[1024];
	CHECK(run_with(st, r, "el18", "wagon_4x18t", m * 0.99, &so, max_time_s, msg, sizeof msg) ==
		      TS_OK, "%s: answer - 1 %% passes (%s)", what, msg);
	CHECK(run_with(st, r, "el18", "wagon_4x18t", m * 1.01, &so, max_time_s, msg, sizeof msg) ==
		      TS_ERR_PHYSICS, "%s: answer + 1 %% fails", what);
	if (max_time_s > 0)
		CHECK_NEAR(res.running_time_s, max_time_s, 0, 1e-4, "the running time binds");
	CHECK(res.evaluations < 200, "%s: %d evaluations", what, res.evaluations);
	ts_route_free(r);
}

static void bank(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	ts_train_build(st, "el18 + 10*wagon_4x18t", &t, &e);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_maxgrade_result g, hold;
	enum ts_status s = ts_opt_maxgrade_bank(t, &so, 5000, INFINITY, 100 / 3.6, 60 / 3.6, &oo,
						&g, &e);
	CHECK(s == TS_OK, "bank: %s", e.msg);
	/* the bank takes more than the gradient held at 60 km/h (momentum helps), and
	 * less than that plus all the kinetic energy from 100 down to 60 km/h spent
	 * over 5 km: 1000 m_eff (v0^2 - v1^2) / (2 g M L) */
	ts_opt_maxgrade_steady(t, &so.phys, 60 / 3.6, INFINITY, &oo, &hold, &e);
	double ke = 1000 * t->eff_mass_kg * ((100 / 3.6) * (100 / 3.6) - (60 / 3.6) * (60 / 3.6)) /
		    (2 * 9.81 * t->mass_kg * 5000);
	CHECK(g.gradient_permille > hold.gradient_permille, "bank steeper than the held gradient");
	CHECK(g.gradient_permille < hold.gradient_permille + ke, "bank within the energy bound");
	CHECK_NEAR(g.lowest_speed_mps * 3.6, 60, 0.01, 0, "the lowest speed is the minimum");
	/* on a curve of 150 m radius over the whole bank Röckl adds 750/150 = 5
	 * permille to the line resistance there: to the train the same force as
	 * 5 permille more gradient, so the answer is 5 permille less */
	struct ts_maxgrade_result gc;
	s = ts_opt_maxgrade_bank(t, &so, 5000, 150, 100 / 3.6, 60 / 3.6, &oo, &gc, &e);
	CHECK(s == TS_OK, "bank on a curve: %s", e.msg);
	CHECK_NEAR(gc.gradient_permille, g.gradient_permille - 5, 1e-4, 0,
		   "bank on a 150 m curve: 5 permille less");
	ts_train_free(t);
}

/* ---- load and gradient tables ---- */

static void table_cells(struct ts_stock *st)
{
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_err e;
	ts_err_init(&e);
	static const double g[] = {0, 6, 10};
	static const double v[] = {40 / 3.6, 140 / 3.6};
	struct ts_maxload_table t;
	enum ts_status s = ts_opt_maxload_table(st, "el18", "wagon_4x18t", &o, g, 3, v, 2, INFINITY,
						&oo, &t, &e);
	CHECK(s == TS_OK, "load table: %s", e.msg);
	if (s)
		return;
	CHECK(t.ngradients == 3 && t.nspeeds == 2, "3 x 2 cells, got %zu x %zu", t.ngradients,
	      t.nspeeds);
	CHECK_STR(t.locos, "el18", "table locomotives");
	CHECK_STR(t.wagon, "wagon_4x18t", "table wagon");
	CHECK_NEAR(t.wagon_gross_kg, 72e3, 1e-9, 0, "table: gross wagon 4 x 18 t");
	/* cells by gradient, then speed, each the steady answer */
	int evals = 0;
	for (size_t i = 0; i < 3; i++)
		for (size_t j = 0; j < 2; j++) {
			const struct ts_maxload_cell *c = &t.cells[i * 2 + j];
			CHECK(c->gradient_permille == g[i] && c->speed_mps == v[j],
			      "cell %zu,%zu in order: %g permille, %g m/s", i, j, c->gradient_permille,
			      c->speed_mps);
			CHECK(c->hauls, "cell %zu,%zu hauls", i, j);
			struct ts_maxload_result one;
			ts_opt_maxload_steady(st, "el18", "wagon_4x18t", &o, v[j], g[i], INFINITY, &oo,
					      &one, &e);
			CHECK(one.mass_kg == c->res.mass_kg && one.wagons == c->res.wagons,
			      "cell %zu,%zu is ts_opt_maxload_steady's answer", i, j);
			evals += c->res.evaluations;
		}
	CHECK(t.evaluations == evals, "table evaluations %d, the cells' sum %d", t.evaluations, evals);
	/* the seed's cell, 6 permille at 140 km/h (section 7.3):
	 * (150 000/9.81 - (8.08 + 6) 82.2) / (5 + 6) = 1284.83 t, floor(1284.83/72) = 17 */
	const struct ts_maxload_cell *c = &t.cells[1 * 2 + 1];
	CHECK_NEAR(c->res.mass_kg / 1000, (150e3 / 9.81 - (8.08 + 6) * 82.2) / (5 + 6), 0, 1e-6,
		   "cell 6 permille, 140 km/h");
	CHECK(c->res.wagons == 17, "cell 6 permille, 140 km/h: 17 wagons, got %ld", c->res.wagons);
	CHECK(c->res.limited_by == TS_BIND_POWER, "cell 6 permille, 140 km/h: power");
	/* P/v = 5.8333333 MW / (140/3.6 m/s) = 150 kN, balanced by the resistance */
	CHECK_NEAR(c->res.effort_N, 150e3, 0, 1e-6, "cell 6 permille, 140 km/h: effort");
	CHECK_NEAR(c->res.resistance_N, c->res.effort_N, 0, 1e-6, "cell 6 permille, 140 km/h: W = F");
	/* adhesion-limited at 40 km/h on 10 permille: Curtius-Kniffler
	 * mu = 0.161 + 7.5/(40 + 44) = 0.2502857 is below TE 275 kN and
	 * P/v = 525 kN, so F/g = mu 82 200 kg = 20 573.49; the EL 18 runs at
	 * 2.2 + 3 (0.4)^2 = 2.68 permille: M = (20 573.49 - (2.68 + 10) 82.2) / (5 + 10)
	 * = 1302.08 t, 18 wagons */
	c = &t.cells[2 * 2 + 0];
	double mu = 0.161 + 7.5 / 84;
	CHECK_NEAR(c->res.mass_kg / 1000, (mu * 82200 - (2.68 + 10) * 82.2) / (5 + 10), 0, 1e-6,
		   "cell 10 permille, 40 km/h");
	CHECK(c->res.wagons == 18, "cell 10 permille, 40 km/h: 18 wagons, got %ld", c->res.wagons);
	CHECK(c->res.limited_by == TS_BIND_ADHESION, "cell 10 permille, 40 km/h: adhesion");
	CHECK_NEAR(c->res.effort_N, mu * 82.2e3 * 9.81, 0, 1e-9, "cell 10 permille, 40 km/h: effort");
	ts_opt_maxload_table_release(&t);
	CHECK(t.cells == NULL && t.ngradients == 0, "released table is empty");
	ts_opt_maxload_table_release(&t);

	/* a curve of 600 m: Röckl 650/(600 - 55) = 1.192661 permille on every
	 * vehicle; 10 permille at 140 km/h, power 150 kN:
	 * M = (150 000/9.81 - (8.08 + 10 + 1.192661) 82.2) / (5 + 10 + 1.192661) = 846.45 t */
	static const double g10[] = {10}, v140[] = {140 / 3.6};
	s = ts_opt_maxload_table(st, "el18", "wagon_4x18t", &o, g10, 1, v140, 1, 600, &oo, &t, &e);
	CHECK(s == TS_OK, "curve table: %s", e.msg);
	if (!s) {
		double wc = 650.0 / (600 - 55);
		CHECK_NEAR(t.cells[0].res.mass_kg / 1000,
			   (150e3 / 9.81 - (8.08 + 10 + wc) * 82.2) / (5 + 10 + wc), 0, 1e-6,
			   "cell 10 permille, 140 km/h, R 600 m");
		CHECK(t.cells[0].res.wagons == 11, "R 600 m: floor(846.45/72) = 11 wagons, got %ld",
		      t.cells[0].res.wagons);
		CHECK(t.radius_m == 600, "table radius");
	}
	ts_opt_maxload_table_release(&t);

	/* a cell the locomotives alone cannot run is an answer: with 50 kN the
	 * EL 18 alone needs (8.08 + 60) 82.2 * 9.81/1000 = 54.90 kN at 140 km/h on
	 * 60 permille; on the level it takes (50 000/9.81 - 8.08 * 82.2) / 5 = 886.53 t */
	struct ts_phys_opts weak = o;
	weak.effort_override_N = 50e3;
	static const double g060[] = {0, 60};
	s = ts_opt_maxload_table(st, "el18", "wagon_4x18t", &weak, g060, 2, v140, 1, INFINITY, &oo,
				 &t, &e);
	CHECK(s == TS_OK, "table with a cell of no load: %s", e.msg);
	if (!s) {
		CHECK(t.cells[0].hauls, "level cell hauls");
		CHECK_NEAR(t.cells[0].res.mass_kg / 1000, (50e3 / 9.81 - 8.08 * 82.2) / 5, 0, 1e-6,
			   "50 kN on the level at 140 km/h");
		const struct ts_maxload_cell *n = &t.cells[1];
		CHECK(!n->hauls && n->res.mass_kg == 0 && n->res.wagons == 0, "60 permille: no load");
		CHECK_NEAR(n->res.resistance_N, (8.08 + 60) * 82.2 * 9.81, 0, 1e-9,
			   "60 permille: the locomotive's own resistance");
		CHECK_NEAR(n->res.effort_N, 50e3, 0, 1e-12, "60 permille: the locomotive's effort");
		CHECK_STR(n->res.where, "the locomotives alone cannot hold 140.0 km/h on 60.0 permille: "
			  "need 54.9 kN, have 50.0 kN; no load can be hauled", "60 permille: reason");
	}
	ts_opt_maxload_table_release(&t);

	/* bad lists: refused, nothing held */
	const struct {
		const double *g, *v;
		size_t ng, nv;
		const char *wagon, *msg;
	} bad[] = {
		{g, v, 0, 2, "wagon_4x18t", "a table needs 1 to 64 gradients, not 0"},
		{g, v, 3, 0, "wagon_4x18t", "a table needs 1 to 64 speeds, not 0"},
		{g, v, 65, 2, "wagon_4x18t", "a table needs 1 to 64 gradients, not 65"},
		{g, (const double[]){40 / 3.6, 0}, 3, 2, "wagon_4x18t",
		 "speed 2 of the table (0 km/h) is out of range"},
		{(const double[]){0, 1001}, v, 2, 2, "wagon_4x18t",
		 "gradient 2 of the table (1001 permille) is out of range"},
		{(const double[]){5, 0, 5}, v, 3, 2, "wagon_4x18t",
		 "gradient 5 permille is in the table twice"},
		{g, v, 3, 2, "el18", "--wagon 'el18' is a locomotive; the trailing load must be coaches "
				     "or wagons"},
	};
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		ts_err_init(&e);
		s = ts_opt_maxload_table(st, "el18", bad[k].wagon, &o, bad[k].g, bad[k].ng, bad[k].v,
					 bad[k].nv, INFINITY, &oo, &t, &e);
		CHECK(s == TS_ERR_INPUT, "bad table %zu: TS_ERR_INPUT, got %d", k, (int)s);
		CHECK_STR(e.msg, bad[k].msg, "bad table message");
		CHECK(t.cells == NULL && t.ngradients == 0 && t.locos == NULL, "bad table %zu: empty", k);
		ts_opt_maxload_table_release(&t);
	}

	/* the steepest gradient at each speed, two EL 18 and 980 t on wet rail
	 * (mu = 0.15, 241.9146 kN): at 140 km/h Assignment 1(c)(iii), 16.106
	 * permille; at 60 km/h the EL 18 runs at 2.2 + 3 (0.6)^2 = 3.28 permille:
	 * s = 1000 (241.9146 - 9.81/1000 (3.28 * 164.4 + 5 * 980)) / (1144.4 * 9.81) = 16.796 */
	struct ts_train *tr = NULL;
	s = ts_train_build(st, "2*el18 + 980t*wagon_4x18t", &tr, &e);
	CHECK(s == TS_OK, "train: %s", e.msg);
	struct ts_phys_opts wet = o;
	wet.adhesion.model = TS_ADH_CONST;
	wet.adhesion.mu = 0.15;
	static const double vg[] = {140 / 3.6, 60 / 3.6};
	struct ts_maxgrade_table gt;
	s = ts_opt_maxgrade_table(tr, &wet, vg, 2, INFINITY, &oo, &gt, &e);
	CHECK(s == TS_OK, "gradient table: %s", e.msg);
	if (!s) {
		double fa = 0.15 * 164.4 * 9.81;
		CHECK(gt.nspeeds == 2 && gt.cells[0].speed_mps == vg[0] && gt.cells[1].speed_mps == vg[1],
		      "gradient table in order");
		CHECK(gt.cells[0].found && gt.cells[1].found, "both speeds found");
		CHECK_NEAR(gt.cells[0].res.gradient_permille,
			   1000 * (fa - 9.81e-3 * (8.08 * 164.4 + 5 * 980)) / (1144.4 * 9.81), 0, 1e-6,
			   "140 km/h: Assignment 1(c)(iii)");
		CHECK_NEAR(gt.cells[1].res.gradient_permille,
			   1000 * (fa - 9.81e-3 * (3.28 * 164.4 + 5 * 980)) / (1144.4 * 9.81), 0, 1e-6,
			   "60 km/h");
		CHECK(gt.cells[0].res.limited_by == TS_BIND_ADHESION, "limited by adhesion");
		CHECK_NEAR(gt.mass_kg, 1144.4e3, 1e-6, 0, "gradient table: the train's mass");
		CHECK_STR(gt.train, "2*el18 + 980t*wagon_4x18t", "gradient table: train");
		CHECK(gt.evaluations == gt.cells[0].res.evaluations + gt.cells[1].res.evaluations,
		      "gradient table evaluations");
	}
	ts_opt_maxgrade_table_release(&gt);
	static const double vdup[] = {60 / 3.6, 60 / 3.6};
	ts_err_init(&e);
	s = ts_opt_maxgrade_table(tr, &wet, vdup, 2, INFINITY, &oo, &gt, &e);
	CHECK(s == TS_ERR_INPUT && gt.cells == NULL, "a speed twice: TS_ERR_INPUT");
	CHECK_STR(e.msg, "speed 60 km/h is in the table twice", "a speed twice: message");
	ts_opt_maxgrade_table_release(&gt);
	ts_train_free(tr);
}


int main(void)
{
	check_traps();
	struct ts_stock *st = ts_stock_open("rolling_stock");
	seed_examples(st);
	/* a start on a bank binds: constant mu = 0.25, 0.25 * 82.2 * 9.81 = 201.5955 kN
	 * at rest against the starting resistance on 15 permille, 9.81/1000 ((2.5 +
	 * 15) 82.2 + (5 + 15) M) (the EL 18's default 2.5 permille above its 2.2 at
	 * rest, the wagons' running 5 above the default 2.5), and a freight train's
	 * 0.01 m/s2 of 1.09 * 82.2 + M (72 + 0.0982 * 22)/72 t (the wagon's factor
	 * 1.0982 on its 22 t tare), that is 10 N per t:
	 * M = (201.5955 - 14.111685 - 0.89598) / (0.1962 + 0.0103000556) = 903.5728 t */
	double m_start = (0.25 * 82.2 * 9.81 - 9.81e-3 * 17.5 * 82.2 - 0.01 * 1.09 * 82.2) /
			 (9.81e-3 * 20 + 0.01 * 74.1604 / 72);
	route_case(st, "tests/data/routes/stop_on_bank.yaml", "0.25", 0, 0, TS_BIND_START,
		   m_start * (1 - 1e-6), m_start * (1 + 1e-6), "start on a bank");
	/* the minimum speed on a long climb binds: at 50 km/h on 8 permille,
	 * Curtius-Kniffler (0.161 + 7.5/94) 82.2 * 9.81 = 194.168 kN against
	 * 9.81/1000 ((2.2 + 0.75 + 8) 82.2 + (5 + 8) M): M = 1453.28 t held for
	 * ever; a climb of 60 km entered faster allows a little more */
	route_case(st, "tests/data/routes/long_climb.yaml", NULL, 50, 0, TS_BIND_MIN_SPEED, 1453.28,
		   1453.28 * 1.005, "minimum speed on a long climb");
	/* the demo line: the bank at 11.5 permille between Bravo and Charlie
	 * stops the heaviest trains.  By hand the answer lies between 1431.98 t,
	 * the heaviest load that can stand anywhere on the line (the adhesion
	 * limit at rest (0.161 + 7.5/44) 9.81 x 82.2 t = 267.279 kN against
	 * 9.81/1000 ((2.2 + w) 82.2 + (5 + w) M) on w = 11.5 + 650/395 =
	 * 13.1456 permille in the 450 m curves), and 1583.00 t, the heaviest that
	 * can stand on the bank outside them (w = 11.5): the train carries speed
	 * into the curves.  The reference (above, section Bravo to Charlie; the
	 * other two sections, on 4 permille at most, stall at no load near it)
	 * bisects the heaviest load that does not stall: 1450.5797 t, the train
	 * only just over the crest where the second curve's share under the
	 * train falls.  Tolerance 1e-6: the reference's step moves it by 4e-8,
	 * maxload's bisection tolerance is 4e-7 (xtol_rel 1e-7, four times). */
	double m_demo = 0, m_climb = 0;
	struct ts_err re;
	ts_err_init(&re);
	struct ts_route *rr = NULL;
	if (ts_route_load("routes/demo.yaml", &rr, &re) == TS_OK) {
		m_demo = ref_maxload(rr, 1, 0, 1431.98, 1583.00, 0.25);
		for (size_t i = 0; i < 3; i += 2) {
			struct ref_run q;
			ref_setup(&q, rr, 1.01 * m_demo * 1e3);
			ref_section(&q, i);
			CHECK(!q.stalled, "the reference: no stall in section %zu with 1 %% more", i);
		}
		ts_route_free(rr);
	}
	CHECK(m_demo > 1431.99 && m_demo < 1582.99, "the reference inside the hand bounds: %.4f t",
	      m_demo);
	route_case(st, "routes/demo.yaml", NULL, 0, 0, TS_BIND_STALL, m_demo * (1 - 1e-6),
		   m_demo * (1 + 1e-6), "demo line");
	/* a running time of 4000 s on the long climb binds before the minimum
	 * speed does (the locomotive alone takes 2734 s).  The bracket by hand:
	 * at 1000 t the train balances at about 75 km/h on the 8 permille, 60 km
	 * in 2900 s, 3450 s with the 15 km of level at 100 km/h; at 1453.28 t (held
	 * at 50 km/h) the climb alone takes 4320 s.  The reference (above, the
	 * whole run with its braking into the summit stop) bisects the heaviest
	 * load within 4000 s: 1423.792 t (its balancing speed on the climb is 55.6
	 * km/h; it enters at 100 km/h and loses speed over several km).
	 * Tolerance 1e-6: the reference's step (1 m) moves it by less than
	 * 1e-9, maxload's tolerance is 4e-7. */
	if (ts_route_load("tests/data/routes/long_climb.yaml", &rr, &re) == TS_OK) {
		m_climb = ref_maxload(rr, 0, 4000, 1000, 1453.28, 1);
		ts_route_free(rr);
	}
	route_case(st, "tests/data/routes/long_climb.yaml", NULL, 0, 4000, TS_BIND_RUNNING_TIME,
		   m_climb * (1 - 1e-6), m_climb * (1 + 1e-6), "running time on the long climb");
	printf("# reference maxload: demo line %.6f t, long climb within 4000 s %.6f t\n", m_demo,
	       m_climb);
	bank(st);
	table_cells(st);
	ts_stock_free(st);
	return check_done("opt");
}
