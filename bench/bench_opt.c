/* bench_opt.c - speed of the NLopt searches: maxload along routes/demo.yaml
 * (el18 pulling wagon_4x18t, without and with a 60 km/h minimum speed) and
 * along routes/ostsachsen.yaml (50 km/h), a 6 x 6 steady load table,
 * timetable --eco on the regional timetable and on the 101.8 km section of
 * routes/ostsachsen.yaml, and a timetable built and checked for the ten
 * stops of routes/ostsachsen_stations.yaml in both directions, blocking
 * times over 100 km with 60 signals, and the headways of 10 trains (45
 * pairs and each behind itself) on the demo line.  Prints the
 * median wall time per search, the evaluations used and, for the long
 * section, the peak resident memory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "trainsim/trainsim.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static void bench(const char *label, struct ts_stock *st, const struct ts_route *r, double vmin)
{
	enum { RUNS = 21 };
	double dt[RUNS];
	struct ts_maxload_result res;
	struct ts_err e;
	for (int i = 0; i < RUNS; i++) {
		ts_err_init(&e);
		struct ts_sim_opts so = TS_SIM_OPTS_INIT;
		so.min_speed_mps = vmin;
		struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
		double t0 = now();
		if (ts_opt_maxload_route(st, "el18", "wagon_4x18t", r, &so, 0, &oo, &res, &e)) {
			printf("%s: %s\n", label, e.msg);
			return;
		}
		dt[i] = now() - t0;
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms per search, %3d evaluations, %.1f t, limited by %s\n", label,
	       dt[RUNS / 2] * 1e3, res.evaluations, res.mass_kg / 1000, ts_bind_name(res.limited_by));
}

/* A load book's page: 0 to 25 permille by 40 to 140 km/h, 36 steady
 * searches (target: under 50 ms) */
static void bench_table(struct ts_stock *st)
{
	enum { RUNS = 21 };
	static const double g[] = {0, 5, 10, 15, 20, 25};
	static const double v[] = {40 / 3.6, 60 / 3.6, 80 / 3.6, 100 / 3.6, 120 / 3.6, 140 / 3.6};
	double dt[RUNS];
	int evals = 0;
	for (int i = 0; i < RUNS; i++) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
		struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
		struct ts_maxload_table t;
		double t0 = now();
		if (ts_opt_maxload_table(st, "el18", "wagon_4x18t", &o, g, 6, v, 6, INFINITY, &oo, &t,
					 &e)) {
			printf("6 x 6 load table: %s\n", e.msg);
			return;
		}
		dt[i] = now() - t0;
		evals = t.evaluations;
		ts_opt_maxload_table_release(&t);
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms per table, %d evaluations\n", "6 x 6 load table", dt[RUNS / 2] * 1e3,
	       evals);
}

/* --eco on the regional timetable: every section searched */
static void bench_eco(const char *file)
{
	enum { RUNS = 11 };
	double dt[RUNS];
	int sims = 0;
	for (int k = 0; k < RUNS; k++) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_timetable *tt;
		struct ts_route *rt;
		struct ts_stock *st = ts_stock_open("rolling_stock");
		struct ts_train *t;
		struct ts_sim *sim;
		struct ts_sim_opts so = TS_SIM_OPTS_INIT;
		struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
		double t0 = now();
		if (ts_timetable_load(file, &tt, &e) || ts_route_load(tt->route, &rt, &e) ||
		    ts_timetable_bind(tt, rt, &e) || ts_train_build(st, tt->train, &t, &e) ||
		    ts_sim_new(rt, t, &so, &sim, &e)) {
			printf("%s: %s\n", file, e.msg);
			return;
		}
		sims = 0;
		for (size_t i = 0; i + 1 < tt->nstops; i++) {
			struct ts_eco_section r;
			double sched = tt->stops[i + 1].arrive_s - tt->stops[i].depart_s;
			if (ts_opt_eco_section(sim, rt, t, i, sched, &oo, &r, &e)) {
				printf("%s: %s\n", file, e.msg);
				return;
			}
			sims += r.evaluations;
			ts_eco_section_release(&r);
		}
		dt[k] = now() - t0;
		ts_sim_free(sim);
		ts_train_free(t);
		ts_stock_free(st);
		ts_route_free(rt);
		ts_timetable_free(tt);
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms, %d section simulations (target: under 1 s)\n",
	       "timetable --eco regional_demo", dt[RUNS / 2] * 1e3, sims);
}

static long peak_rss_kib(void)
{
	struct rusage u;
	getrusage(RUSAGE_SELF, &u);
	return u.ru_maxrss;
}

/* --eco on one long section: Ostsachsen's 101.8 km with db_425, allowed
 * its minimum running time plus 10 % */
static void bench_eco_long(struct ts_stock *st, const struct ts_route *r)
{
	enum { RUNS = 3 };
	double dt[RUNS];
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t;
	struct ts_sim *sim;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_section_result fast;
	if (ts_train_build(st, "db_425", &t, &e) || ts_sim_new(r, t, &so, &sim, &e) ||
	    ts_sim_run_section(sim, 0, NULL, &fast, &e)) {
		printf("bench: %s\n", e.msg);
		return;
	}
	long rss0 = peak_rss_kib();
	struct ts_eco_section res;
	int sims = 0;
	for (int k = 0; k < RUNS; k++) {
		double t0 = now();
		if (ts_opt_eco_section(sim, r, t, 0, 1.1 * fast.running_time_s, &oo, &res, &e)) {
			printf("bench: %s\n", e.msg);
			break;
		}
		dt[k] = now() - t0;
		sims = res.evaluations;
		if (k + 1 < RUNS)
			ts_eco_section_release(&res);
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms, %d section simulations, %.2f of %.2f kWh, peak RSS %ld KiB "
	       "(+%ld KiB; target: under 3 s)\n", "timetable --eco 101.8 km section (db_425)",
	       dt[RUNS / 2] * 1e3, sims, res.energy_eco_J / 3.6e6, res.energy_minimum_J / 3.6e6,
	       peak_rss_kib(), peak_rss_kib() - rss0);
	ts_eco_section_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
}

/* A timetable built from the minimum running time (5 %, 30 s) for all ten
 * stops of @file and checked against it, once each way: the route read,
 * reversed, the train made, both timetables built and checked (target:
 * under 100 ms for the two) */
static void bench_build(const char *file)
{
	enum { RUNS = 11 };
	double dt[RUNS];
	int feasible = 1;
	for (int k = 0; k < RUNS; k++) {
		struct ts_err e;
		ts_err_init(&e);
		double t0 = now();
		struct ts_route *file_rt, *rev = NULL;
		struct ts_stock *st = ts_stock_open("rolling_stock");
		struct ts_train *t = NULL;
		if (ts_route_load(file, &file_rt, &e) || ts_route_reverse(file_rt, &rev, &e) ||
		    ts_train_build(st, "db_425", &t, &e)) {
			printf("%s: %s\n", file, e.msg);
			return;
		}
		const struct ts_route *way[2] = {file_rt, rev};
		for (int w = 0; w < 2; w++) {
			struct ts_sim *sim = NULL;
			struct ts_sim_opts so = TS_SIM_OPTS_INIT;
			struct ts_tt_build_opts bo = TS_TT_BUILD_OPTS_INIT;
			struct ts_tt_check_opts co = TS_TT_CHECK_OPTS_INIT;
			struct ts_timetable *tt = NULL;
			struct ts_tt_check c = {0};
			bo.depart_s = 7 * 3600;
			bo.supplement_percent = 5;
			bo.round_s = 30;
			if (ts_sim_new(way[w], t, &so, &sim, &e) ||
			    ts_timetable_build(sim, way[w], &bo, &tt, NULL, &e) ||
			    ts_timetable_check(sim, tt, way[w], t, &co, &c, &e)) {
				printf("%s: %s\n", file, e.msg);
				return;
			}
			feasible &= c.totals.feasible;
			ts_timetable_check_release(&c);
			ts_timetable_free(tt);
			ts_sim_free(sim);
		}
		dt[k] = now() - t0;
		ts_train_free(t);
		ts_stock_free(st);
		ts_route_free(rev);
		ts_route_free(file_rt);
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms for both ways, %s (target: under 100 ms)\n",
	       "timetable build + check, Ostsachsen 10 stops", dt[RUNS / 2] * 1e3,
	       feasible ? "feasible" : "NOT FEASIBLE");
}

/* Blocking times of a run over the 101.8 km Ostsachsen line with 60 main
 * signals every 1.7 km (distant signals 1000 m before, as routes/demo.yaml
 * assumes): the run alone, and the run timed at their 236 places with the
 * blocking times (target: under 10 % more) */
static void bench_blocking(struct ts_stock *st)
{
	enum { RUNS = 21, NSIG = 60 };
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r;
	struct ts_train *t;
	if (ts_route_load("routes/ostsachsen.yaml", &r, &e) || ts_train_build(st, "db_425", &t, &e)) {
		printf("bench: %s\n", e.msg);
		return;
	}
	struct ts_signal sig[NSIG];
	for (int k = 0; k < NSIG; k++)
		sig[k] = (struct ts_signal){"", 1200.0 + 1700.0 * k, 1000, 150, 50, 6, 9, 3, 0, 0};
	r->signals = sig;
	r->nsignals = NSIG;
	double plain[RUNS], timed[RUNS];
	size_t nb = 0;
	for (int k = 0; k < RUNS; k++) {
		struct ts_sim_opts so = TS_SIM_OPTS_INIT;
		struct ts_sim *sim;
		struct ts_sim_result res;
		double t0 = now();
		if (ts_sim_new(r, t, &so, &sim, &e) || ts_sim_run(sim, &res, &e)) {
			printf("bench: %s\n", e.msg);
			break;
		}
		plain[k] = now() - t0;
		ts_sim_result_release(&res);
		ts_sim_free(sim);
		struct ts_blocking b;
		t0 = now();
		if (ts_blocking_run(r, t, &so, &b, NULL, &e)) {
			printf("bench: %s\n", e.msg);
			break;
		}
		timed[k] = now() - t0;
		nb = b.nblocks;
		ts_blocking_release(&b);
	}
	r->signals = NULL;
	r->nsignals = 0;
	qsort(plain, RUNS, sizeof *plain, cmp);
	qsort(timed, RUNS, sizeof *timed, cmp);
	printf("%-44s median %7.2f ms, with %zu blocking times %7.2f ms (+%.1f %%; target: under "
	       "10 %%)\n", "run 101.8 km, 60 signals", plain[RUNS / 2] * 1e3, nb,
	       timed[RUNS / 2] * 1e3, 100 * (timed[RUNS / 2] / plain[RUNS / 2] - 1));
	ts_train_free(t);
	ts_route_free(r);
}

/* The headways of 10 trains behind one another on the demo line with its
 * signals: each run with its blocking times, then every pair (target:
 * under 0.5 s in all) */
static void bench_headways(struct ts_stock *st)
{
	enum { RUNS = 5, N = 10 };
	static const char *const specs[N] = {
		"db_425", "el18", "el18 + 5*wagon_4x18t", "el18 + 10*wagon_4x18t",
		"el18 + 15*wagon_4x18t", "db_642", "db_v90 + 5*facs_124", "class_66 + 10*facs_124",
		"el18 + 6*db_bpmz", "2*el18 + 20*wagon_4x18t"};
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r;
	if (ts_route_load("routes/demo.yaml", &r, &e)) {
		printf("bench: %s\n", e.msg);
		return;
	}
	double dt[RUNS];
	double hmax = 0;
	for (int k = 0; k < RUNS; k++) {
		double t0 = now();
		struct ts_train *t[N] = {0};
		struct ts_blocking b[N];
		memset(b, 0, sizeof b);
		struct ts_sim_opts so = TS_SIM_OPTS_INIT;
		for (int i = 0; i < N; i++)
			if (ts_train_build(st, specs[i], &t[i], &e) ||
			    ts_blocking_run(r, t[i], &so, &b[i], NULL, &e)) {
				printf("bench: %s: %s\n", specs[i], e.msg);
				return;
			}
		for (int i = 0; i < N; i++)
			for (int j = 0; j < N; j++) {
				struct ts_headway h;
				if (ts_headway(&b[i], &b[j], &h, &e)) {
					printf("bench: %s\n", e.msg);
					return;
				}
				if (h.headway_s > hmax)
					hmax = h.headway_s;
			}
		dt[k] = now() - t0;
		for (int i = 0; i < N; i++) {
			ts_blocking_release(&b[i]);
			ts_train_free(t[i]);
		}
	}
	qsort(dt, RUNS, sizeof *dt, cmp);
	printf("%-44s median %7.1f ms for 10 runs and 100 pairs, largest %.1f s (target: under "
	       "0.5 s)\n", "headways of 10 trains, demo line", dt[RUNS / 2] * 1e3, hmax);
	ts_route_free(r);
}

int main(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *demo;
	if (ts_route_load("routes/demo.yaml", &demo, &e)) {
		printf("bench: %s\n", e.msg);
		return 1;
	}
	struct ts_stock *st = ts_stock_open("rolling_stock");
	bench("maxload along the demo line", st, demo, 0);
	bench("maxload along the demo line, min 60 km/h", st, demo, 60 / 3.6);
	bench_table(st);
	bench_eco("timetables/regional_demo.yaml");
	bench_build("routes/ostsachsen_stations.yaml");
	bench_blocking(st);
	bench_headways(st);
	/* the real East Saxony line, 101.8 km, 286 gradient pieces (target: under
	 * 0.5 s a search) */
	struct ts_route *ost;
	if (ts_route_load("routes/ostsachsen.yaml", &ost, &e)) {
		printf("bench: %s\n", e.msg);
	} else {
		bench("maxload along Ostsachsen, min 50 km/h", st, ost, 50 / 3.6);
		bench_eco_long(st, ost);
		ts_route_free(ost);
	}
	ts_stock_free(st);
	ts_route_free(demo);
	return 0;
}
