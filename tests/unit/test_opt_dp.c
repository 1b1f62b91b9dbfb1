/* test_opt_dp.c - eco driving by dynamic programming (opt_dp.c): a toy
 * train whose least-energy drive has a closed form, the fastest drive
 * against the simulator's minimum time, the multiplier's trade of time for
 * energy, and the drives and advice of the demo line's two timetables. */
#include "check.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "internal.h"
#include "trainsim/trainsim.h"

static char dir[64];

/* processor time (the machine may be shared: wall-clock time says less) */
static double now_s(void)
{
	return (double)clock() / CLOCKS_PER_SEC;
}

static int put(const char *name, const char *text)
{
	char p[256];
	snprintf(p, sizeof p, "%s/%s", dir, name);
	FILE *f = fopen(p, "w");
	if (!f)
		return -1;
	fputs(text, f);
	return fclose(f);
}

static void cleanup(void)
{
	DIR *d = opendir(dir);
	struct dirent *de;
	char p[512];
	while (d && (de = readdir(d))) {
		if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
			continue;
		snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
		remove(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

/* The advice of @d covers [s0, s1] in order, every stretch at least the
 * smoothing's 3 nominal steps long (opt_dp.c: Advice), speeds within
 * [0, @vmax]; the path's figures add up (@eta the train's efficiency). */
static void advice_checks(const struct ts_eco_dp *d, double s0, double s1, double vmax,
			  double eta, const char *what)
{
	CHECK(d->nadvice > 0 && d->advice, "%s: no advice", what);
	if (!d->nadvice)
		return;
	CHECK_NEAR(d->advice[0].from_m, s0, 1e-9, 0, "advice starts at the stop");
	CHECK_NEAR(d->advice[d->nadvice - 1].to_m, s1, 1e-9, 0, "advice ends at the next stop");
	int order = 1, shortest = 1, speeds = 1, acts = 1;
	for (size_t k = 0; k < d->nadvice; k++) {
		const struct ts_advice *a = &d->advice[k];
		if (!(a->from_m < a->to_m) || (k + 1 < d->nadvice && a->to_m != a[1].from_m))
			order = 0;
		if (d->nadvice > 1 && a->to_m - a->from_m < 3 * d->dx_m - 1e-6)
			shortest = 0;
		if (!(a->speed_mps >= 0 && a->speed_mps <= vmax + 1e-9))
			speeds = 0;
		if ((unsigned)a->action > TS_ACT_BRAKE)
			acts = 0;
	}
	CHECK(order, "%s: advice stretches in order, each after the last", what);
	CHECK(shortest, "%s: no stretch shorter than 3 dx = %.1f m", what, 3 * d->dx_m);
	CHECK(speeds, "%s: advice speeds within 0 .. %.2f m/s", what, vmax);
	CHECK(acts, "%s: advice actions are power, hold, coast or brake", what);
	/* the path: from rest to rest, time and energy as reported */
	CHECK(d->npath == d->nsteps + 1 && d->path_v_mps[0] == 0 && d->path_v_mps[d->npath - 1] == 0,
	      "%s: the path runs from rest to rest", what);
	CHECK_NEAR(d->path_t_s[d->npath - 1], d->time_s, 1e-9, 0, "path time");
	CHECK_NEAR(d->path_e_J[d->npath - 1], d->energy_J, 1e-6, 0, "path energy");
	CHECK_NEAR(d->energy_J, d->energy_wheel_J / eta + d->energy_aux_J - d->energy_regen_J, 1e-3,
		   1e-12, "input energy = wheel / efficiency + aux - regen");
}

/* ---- a toy: constant force, no resistance, no regeneration ---- */

/* A 100 t train (m_eff = 100 t) with 100 kN at every speed, no resistance,
 * 80 % efficient, braking at 0.5 m/s2, no electric brake, on 5 km of level
 * line under 108 km/h = 30 m/s.  Accelerating at a = 100 kN / 100 t =
 * 1 m/s2 to V, running at V (coasting and holding are one here) and
 * braking at b = 0.5 m/s2 take
 *     T(V) = D / V + V / (2 a) + V / (2 b) = 5000 / V + 1.5 V
 * and V only costs energy: J(V) = m V^2 / 2 / eta (no braking energy comes
 * back).  The least energy in T is the lowest V with T(V) <= T, the
 * smaller root of 1.5 V^2 - T V + 5000 = 0:
 *     V(T) = (T - sqrt(T^2 - 30000)) / 3.
 * T = 250 s: V = (250 - sqrt(32500)) / 3 = (250 - 180.2776) / 3 = 23.2408
 * m/s, J = 1e5 23.2408^2 / 1.6 = 33.758 MJ.  The fastest: V = 30 m/s,
 * T = 5000/30 + 45 = 211.667 s, J = 1e5 900 / 1.6 = 56.25 MJ. */
static const char toy_vehicle[] =
	"id: toy\nname: Toy train\nkind: locomotive\nmass: 100 t\naxles: 4\ndriven_axles: 4\n"
	"length: 20 m\nmax_speed: 300 km/h\nrotating_mass_factor: 1.0\n"
	"resistance: {form: davis, a: 0 N, b: 0 N s/m, c: 0 N/(m/s)^2}\n"
	"starting_resistance: 0 permille\n"
	"traction: {starting_effort: 100 kN, tractive_effort: [[0 km/h, 100 kN], [300 km/h, "
	"100 kN]], efficiency: 0.8, energy: electric}\n"
	"adhesion: none\nbraking: {deceleration: 0.5 m/s2}\n";
static const char toy_route[] =
	"name: Toy line\ngradients:\n  - {from: 0 km, gradient: 0 permille}\n"
	"speed_limits:\n  - {from: 0 km, limit: 108 km/h}\n"
	"stops:\n  - {at: 0 km, name: A}\n  - {at: 5 km, name: B}\n";

static double toy_V(double T)
{
	return (T - sqrt(T * T - 30000)) / 3;
}

static void toy_checks(void)
{
	struct ts_err e;
	ts_err_init(&e);
	char rp[128];
	snprintf(rp, sizeof rp, "%s/toy_route.yaml", dir);
	struct ts_stock *st = NULL;
	struct ts_route *rt = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_eco_dp_grid *g = NULL;
	struct ts_eco_dp d;
	memset(&d, 0, sizeof d);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	if (put("toy.yaml", toy_vehicle) || put("toy_route.yaml", toy_route) ||
	    !(st = ts_stock_open(dir)) || ts_route_load(rp, &rt, &e) ||
	    ts_train_build(st, "toy", &t, &e) || ts_sim_new(rt, t, &so, &sim, &e) ||
	    ts_eco_dp_new(sim, rt, 0, NULL, &g, &e)) {
		CHECK(0, "toy: %s", e.msg);
		goto done;
	}
	/* the fastest drive: 211.667 s, 56.25 MJ (above); the grid tops are the
	 * exact ceiling and braking curve, every step exact for constant forces */
	CHECK(ts_eco_dp_run(g, 1e9, &d, &e) == TS_OK, "toy fastest: %s", e.msg);
	CHECK_NEAR(d.time_s, 5000.0 / 30 + 45, 0.01, 0, "toy: fastest time 211.667 s");
	CHECK_NEAR(d.energy_J, 1e5 * 900 / 1.6, 0, 1e-6, "toy: fastest energy 56.25 MJ");
	CHECK(d.energy_regen_J == 0 && d.energy_aux_J == 0, "toy: no regeneration, no aux");

	/* T = 250 s.  The drive on the grid cannot beat the closed form at its
	 * own time; it is within 1 % of it (the peak speed ends at a grid speed,
	 * dv = 0.1 m/s of 23.2: 2 dv / V = 0.9 % in V^2), and within 1.5 s of the
	 * target (a grid speed more at V changes T by 5000 dv / V^2 = 0.93 s) */
	CHECK(ts_eco_dp_search(g, 250, &d, &e) == TS_OK, "toy search: %s", e.msg);
	double V = toy_V(d.time_s), best = 1e5 * V * V / 1.6;
	CHECK(d.met && d.time_s <= 250 && d.time_s >= 248.5, "toy: 250 s target, got %.3f s",
	      d.time_s);
	CHECK(d.energy_J >= best * (1 - 1e-9), "toy: %.6g J beats the closed form %.6g J",
	      d.energy_J, best);
	CHECK_NEAR(d.energy_J, best, 0, 0.01, "toy: energy at the DP's time against the closed form");
	CHECK_NEAR(d.energy_J, 1e5 * toy_V(250) * toy_V(250) / 1.6, 0, 0.02,
		   "toy: energy against 33.758 MJ at 250 s");
	/* the advice: power to V, run at V, brake */
	advice_checks(&d, 0, 5000, 30, 0.8, "toy");
	CHECK(d.nadvice == 3 && d.advice[0].action == TS_ACT_POWER &&
		      (d.advice[1].action == TS_ACT_HOLD || d.advice[1].action == TS_ACT_COAST) &&
		      d.advice[2].action == TS_ACT_BRAKE,
	      "toy: power, run, brake (%zu stretches)", d.nadvice);
	if (d.nadvice == 3) {
		CHECK_NEAR(d.advice[0].speed_mps, V, 0.2, 0, "toy: the peak speed V(T) of the closed form");
		/* power to V at 1 m/s2: V^2 / 2 = 270 m; brake from V at 0.5 m/s2: V^2 = 540 m */
		CHECK_NEAR(d.advice[0].to_m, V * V / 2, 3 * d.dx_m, 0, "toy: power for V^2 / (2 a)");
		CHECK_NEAR(d.advice[2].from_m, 5000 - V * V, 3 * d.dx_m, 0,
			   "toy: brake for V^2 / (2 b)");
	}
	/* a target below the minimum time: the fastest drive, not met */
	CHECK(ts_eco_dp_search(g, 200, &d, &e) == TS_OK && !d.met, "toy: 200 s cannot be met");
	CHECK_NEAR(d.time_s, 5000.0 / 30 + 45, 0.01, 0, "toy: late, the fastest drive");
done:
	ts_eco_dp_release(&d);
	ts_eco_dp_free(g);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_route_free(rt);
	ts_stock_free(st);
}

/* ---- the demo line ---- */

struct line {
	struct ts_timetable *tt;
	struct ts_route *rt;
	struct ts_train *t;
	struct ts_sim *sim;
};

static int line_open(struct ts_stock *st, const char *file, struct line *l, struct ts_err *e)
{
	memset(l, 0, sizeof *l);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.threads = 1;
	return ts_timetable_load(file, &l->tt, e) || ts_route_load(l->tt->route, &l->rt, e) ||
	       ts_timetable_bind(l->tt, l->rt, e) ||
	       ts_train_build_at(st, l->tt->train, l->tt->file, l->tt->train_line,
				 l->tt->train_col, &l->t, e) ||
	       ts_sim_new(l->rt, l->t, &so, &l->sim, e);
}

static void line_close(struct line *l)
{
	ts_sim_free(l->sim);
	ts_train_free(l->t);
	ts_route_free(l->rt);
	ts_timetable_free(l->tt);
}

/* the scheduled running time of section i: arrival less the departure before */
static double scheduled(const struct line *l, size_t i)
{
	return l->tt->stops[i + 1].arrive_s - l->tt->stops[i].depart_s;
}

/* An independent reference solution of the same problem (least input
 * energy within the scheduled running time, the same model), kWh:
 * regional Alpha - Bravo 62.14, Bravo - Charlie 88.87, Charlie - Delta
 * 32.55; freight Alpha - Bravo 235.18, Charlie - Delta 35.88.  The grid's
 * drive is within 1 % above it.  It may be lower (the freight's electric
 * brake at its limit, braking earlier and softer than service braking, gives
 * back more than service braking does), not by 10 %. */
static void reference_check(double got_J, double ref_kwh, const char *what)
{
	CHECK(got_J / 3.6e6 <= ref_kwh * 1.01 && got_J / 3.6e6 >= ref_kwh * 0.9,
	      "%s: %.3f kWh against the reference %.2f kWh", what, got_J / 3.6e6, ref_kwh);
}

static void regional_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct line l;
	struct ts_eco_dp d, f;
	memset(&d, 0, sizeof d);
	memset(&f, 0, sizeof f);
	if (line_open(st, "timetables/regional_demo.yaml", &l, &e)) {
		CHECK(0, "regional: %s", e.msg);
		line_close(&l);
		return;
	}
	static const double ref_kwh[3] = {62.14, 88.87, 32.55};
	for (size_t i = 0; i < 3; i++) {
		char what[64];
		snprintf(what, sizeof what, "regional section %zu", i);
		struct ts_eco_dp_grid *g = NULL;
		double sched = scheduled(&l, i), t0 = now_s();
		if (ts_eco_dp_new(l.sim, l.rt, i, NULL, &g, &e) ||
		    ts_eco_dp_search(g, sched, &d, &e)) {
			CHECK(0, "%s: %s", what, e.msg);
			ts_eco_dp_free(g);
			break;
		}
		double t1 = now_s();
		printf("# %s %s - %s: solved in %.3f s of processor time (%zu steps of %.1f m, %zu speeds of %.2f m/s, "
		       "%zu transitions, %.1f MB, %d passes): T %.2f s of %.0f, J %.3f kWh\n",
		       what, l.rt->stops[i].name, l.rt->stops[i + 1].name, t1 - t0, d.nsteps,
		       d.dx_m, d.nspeeds, d.dv_mps, d.ntransitions, (double)d.bytes / 1e6,
		       d.passes, d.time_s, sched, d.energy_J / 3.6e6);
		/* the schedule: 510, 510 and 495 s, all above the minimum times */
		CHECK(d.met && d.time_s <= sched && d.time_s >= sched - 1.5,
		      "%s: on time within the grid's jumps of time (1.5 s), got %.2f of %.0f s",
		      what, d.time_s, sched);
		reference_check(d.energy_J, ref_kwh[i], what);
		CHECK(d.snaps == 0, "%s: %d snaps", what, d.snaps);
		double vmax = l.t->max_speed_mps;
		advice_checks(&d, l.rt->stops[i].at_m, l.rt->stops[i + 1].at_m, vmax, 0.85, what);

		/* lambda 1e9 J/s: the fastest drive is the simulator's minimum-time
		 * run: the grid's tops are the ceiling and the braking curves, its
		 * steps RK2 over 15 m (the difference measured is 0.05 s, 0.1 %);
		 * within 0.1 % in time and 0.5 % in energy */
		struct ts_section_result sr;
		CHECK(ts_sim_run_section(l.sim, i, NULL, &sr, &e) == TS_OK, "%s: %s", what, e.msg);
		CHECK(ts_eco_dp_run(g, 1e9, &f, &e) == TS_OK, "%s fastest: %s", what, e.msg);
		CHECK_NEAR(f.time_s, sr.running_time_s, 0, 1e-3, "fastest drive's time: the minimum");
		CHECK_NEAR(f.energy_J, sr.energy_input_J, 0, 5e-3, "fastest drive's energy");

		if (i == 0) {
			/* T(lambda) falls, J(lambda) rises: for exact minimisers of J +
			 * lambda T, with lambda_1 < lambda_2, J_1 + l_1 T_1 <= J_2 + l_1 T_2
			 * and J_2 + l_2 T_2 <= J_1 + l_2 T_1, so (l_2 - l_1)(T_2 - T_1) <= 0.
			 * The forward pass chooses at off-grid speeds, not exactly the
			 * grid's minimiser: 0.01 s and 1e-4 J of slack. */
			static const double lam[] = {1e4, 1e5, 3e5, 1e6, 3e6, 1e7, 1e8};
			double T0 = 0, J0 = 0, Tfirst = 0;
			int mono_T = 1, mono_J = 1;
			for (size_t k = 0; k < sizeof lam / sizeof *lam; k++) {
				if (ts_eco_dp_run(g, lam[k], &f, &e)) {
					CHECK(0, "lambda %g: %s", lam[k], e.msg);
					break;
				}
				if (k == 0)
					Tfirst = f.time_s;
				if (k > 0 && f.time_s > T0 + 0.01)
					mono_T = 0;
				if (k > 0 && f.energy_J < J0 * (1 - 1e-4))
					mono_J = 0;
				T0 = f.time_s;
				J0 = f.energy_J;
			}
			CHECK(mono_T, "T(lambda) does not rise");
			CHECK(mono_J, "J(lambda) does not fall");
			/* and it moves: the minimum time 462 s at 1e8, far more at 1e4 */
			CHECK(Tfirst > T0 + 100, "T from %.1f s at 1e4 J/s to %.1f s at 1e8", Tfirst, T0);
		}
		ts_eco_dp_free(g);
	}
	ts_eco_dp_release(&d);
	ts_eco_dp_release(&f);
	line_close(&l);
}

static void freight_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct line l;
	struct ts_eco_dp d;
	memset(&d, 0, sizeof d);
	if (line_open(st, "timetables/freight_demo.yaml", &l, &e)) {
		CHECK(0, "freight: %s", e.msg);
		line_close(&l);
		return;
	}
	double vmax = l.t->max_speed_mps;
	/* Alpha - Bravo, 630 s */
	if (ts_eco_dp_solve(l.sim, l.rt, 0, scheduled(&l, 0), NULL, &d, &e) == TS_OK) {
		CHECK(d.met && d.time_s <= 630 && d.time_s >= 628.5, "freight A-B: %.2f s", d.time_s);
		reference_check(d.energy_J, 235.18, "freight Alpha - Bravo");
		advice_checks(&d, 0, 14600, vmax, 0.85, "freight Alpha - Bravo");
	} else {
		CHECK(0, "freight Alpha - Bravo: %s", e.msg);
	}
	/* Bravo - Charlie is planned 570 s, 3.5 s under the minimum (the
	 * timetable says so): not met, the fastest drive within 0.1 % of it */
	struct ts_section_result sr;
	CHECK(ts_sim_run_section(l.sim, 1, NULL, &sr, &e) == TS_OK, "freight B-C: %s", e.msg);
	if (ts_eco_dp_solve(l.sim, l.rt, 1, scheduled(&l, 1), NULL, &d, &e) == TS_OK) {
		CHECK(!d.met, "freight B-C: 570 s cannot be met");
		CHECK_NEAR(d.time_s, sr.running_time_s, 0, 1e-3, "freight B-C: the minimum time");
	} else {
		CHECK(0, "freight Bravo - Charlie: %s", e.msg);
	}
	/* Charlie - Delta, 660 s: the descent from 28.6 km (-6 permille to 31
	 * km, -12 to 35, -4 to 38) is coasted: the reference solution powers to
	 * about 75 km/h and coasts down the 8.7 km, rising to about 110 km/h */
	if (ts_eco_dp_solve(l.sim, l.rt, 2, scheduled(&l, 2), NULL, &d, &e) == TS_OK) {
		CHECK(d.met && d.time_s <= 660 && d.time_s >= 658.5, "freight C-D: %.2f s", d.time_s);
		reference_check(d.energy_J, 35.88, "freight Charlie - Delta");
		advice_checks(&d, 27900, 42000, vmax, 0.85, "freight Charlie - Delta");
		size_t c = d.nadvice;
		for (size_t k = 1; k < d.nadvice; k++)
			if (d.advice[k].action == TS_ACT_COAST && d.advice[k].from_m <= 31000 &&
			    d.advice[k].to_m >= 35000)
				c = k;
		CHECK(c < d.nadvice, "freight C-D: a coast over the -12 permille from 31 to 35 km");
		if (c < d.nadvice) {
			double before = d.advice[c - 1].speed_mps * 3.6, after = d.advice[c].speed_mps * 3.6;
			CHECK(d.advice[c - 1].action == TS_ACT_POWER || d.advice[c - 1].action == TS_ACT_HOLD,
			      "freight C-D: power or hold before the coast");
			CHECK_NEAR(before, 75, 10, 0, "freight C-D: powers to about 75 km/h");
			CHECK_NEAR(after, 110, 10, 0, "freight C-D: coasts down to about 110 km/h");
			CHECK(after > before + 20, "freight C-D: the speed rises on the descent");
			CHECK(d.advice[c].to_m - d.advice[c].from_m > 7000,
			      "freight C-D: the coast is the descent's 8.7 km, got %.0f m",
			      d.advice[c].to_m - d.advice[c].from_m);
		}
	} else {
		CHECK(0, "freight Charlie - Delta: %s", e.msg);
	}
	ts_eco_dp_release(&d);
	line_close(&l);
}

/* ---- errors ---- */

static void error_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct line l;
	struct ts_eco_dp d;
	memset(&d, 0, sizeof d);
	ts_eco_dp_free(NULL);
	ts_eco_dp_release(&d);
	if (line_open(st, "timetables/regional_demo.yaml", &l, &e)) {
		CHECK(0, "regional: %s", e.msg);
		line_close(&l);
		return;
	}
	static char dummy;
	struct ts_eco_dp_grid *g = (struct ts_eco_dp_grid *)(void *)&dummy;
	CHECK(ts_eco_dp_new(l.sim, l.rt, 3, NULL, &g, &e) == TS_ERR_INPUT && g == NULL,
	      "no section 3 of 4 stops");
	CHECK_STR(e.msg, "eco driving: no section 3 (the route has 4 stops)", "section message");
	ts_err_init(&e);
	struct ts_eco_dp_opts o = TS_ECO_DP_OPTS_INIT;
	o.dx_m = -1;
	CHECK(ts_eco_dp_new(l.sim, l.rt, 0, &o, &g, &e) == TS_ERR_INPUT, "negative dx");
	CHECK_STR(e.msg,
		  "eco driving: grid steps dx -1 m, dv 0 m/s (expected positive, or 0 for automatic)",
		  "dx message");
	ts_err_init(&e);
	/* a coarse grid is enough for the rest */
	o.dx_m = 50;
	o.dv_mps = 0.5;
	if (ts_eco_dp_new(l.sim, l.rt, 0, &o, &g, &e)) {
		CHECK(0, "coarse grid: %s", e.msg);
	} else {
		CHECK(d.nsteps == 0, "release zeroes");
		CHECK(ts_eco_dp_run(g, -1, &d, &e) == TS_ERR_INPUT, "negative multiplier");
		CHECK_STR(e.msg, "eco driving: multiplier -1 J/s (expected a finite value >= 0)",
			  "multiplier message");
		ts_err_init(&e);
		CHECK(ts_eco_dp_search(g, 0, &d, &e) == TS_ERR_INPUT, "zero running time");
		CHECK_STR(e.msg, "eco driving: running time 0 s (expected a positive number)",
			  "time message");
		ts_err_init(&e);
		/* the grid as asked: 14.6 km in steps of at most 50 m, 0.5 m/s */
		CHECK(ts_eco_dp_run(g, 1e6, &d, &e) == TS_OK, "coarse run: %s", e.msg);
		CHECK(d.dx_m == 50 && d.dv_mps == 0.5 && d.nsteps >= 14600 / 50,
		      "coarse grid: dx %g, dv %g, %zu steps", d.dx_m, d.dv_mps, d.nsteps);
		ts_eco_dp_free(g);
	}
	ts_eco_dp_release(&d);
	line_close(&l);
}

int main(void)
{
	check_traps();
	snprintf(dir, sizeof dir, "/tmp/trainsim_dp_XXXXXX");
	if (!mkdtemp(dir)) {
		CHECK(0, "cannot make a scratch directory");
		return check_done("opt_dp");
	}
	struct ts_stock *st = ts_stock_open("rolling_stock");
	toy_checks();
	regional_checks(st);
	freight_checks(st);
	error_checks(st);
	ts_stock_free(st);
	cleanup();
	return check_done("opt_dp");
}
