/* test_eco_ref.c - energy-efficient driving against an independent optimum:
 * the dynamic programme of ref_eco.h (on the model of ref_course.h, none of
 * the library's physics or solver), checked on its own, then beside
 * ts_opt_eco_section on sections of the shipped timetables and test lines.
 *
 * The reference's own checks: its fastest drive is ref_course.h's minimum-
 * time run; on level track with constant effort and W = A + C v^2 it finds
 * the closed-form optimum (full effort, hold V, coast to U, brake); more
 * time never costs more energy; its two grids agree, and on the closed form
 * the error falls as the grid is refined.
 *
 * The comparison: the production solver must never be below the reference
 * by more than the reference's grid tolerance (|fine - coarse| +
 * ECO_REF_FLOOR of it: the reference is the optimum up to its grid), and
 * the table prints the gap; and it must be within ECO_GAP_MAX above it
 * (the goal is 1 %, ECO_GAP_GOAL, which the table reports section by
 * section).
 *
 * As a tool, with arguments, it prints the reference of one section:
 *   build/tests/test_eco_ref ROUTE TRAIN SECTION SECONDS|xFACTOR [DX H]
 * (xFACTOR: that many times the minimum running time; DX in m, H in J/kg,
 * default the fine grid; vehicles from rolling_stock/ and tests/data/stock/). */
#include "check.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "trainsim/trainsim.h"
#include "ref_eco.h"

/* The grids (ref_eco.h): the reference is the fine one, 10 m steps and E
 * every 1 J/kg (0.033 m/s at 30 m/s); the coarse one, twice as coarse in
 * both, estimates its error.  On the sections below they agree to 0.36 %
 * at worst (the freight's Charlie - Delta) and elsewhere to 0.03 %, while
 * the fine grid agrees with one twice as fine again (5 m, 0.5 J/kg) to
 * 0.05 % at worst (the same section) and elsewhere to 0.03 %. */
static const struct ref_eco_grid grid_fine = {10.0, 1.0, 0}, grid_coarse = {20.0, 2.0, 0};

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
/* Under the sanitizers the sections run on the coarse grid alone (the
 * reference is then the coarse grid, its tolerance ECO_COARSE_RTOL; the
 * fine grid only for the closed form): the fine grid is three quarters of
 * the plain run's 15 s, the sanitizers slow the programme by half again,
 * and the coarse grid runs the same code (9 s so). */
#define ECO_SANITIZED 1
#else
#define ECO_SANITIZED 0
#endif

/* The upper bound on the production solver: within this share above the
 * reference (2 %); the goal, reported, is 1 %. */
#define ECO_GAP_MAX 0.02
#define ECO_GAP_GOAL 0.01
/* the two grids must agree to this share (0.36 % measured at worst) */
#define ECO_GRID_RTOL 0.005
/* added to |fine - coarse| for the reference's tolerance: twice the share
 * by which the fine grid's answer still moved when refined further
 * (0.047 % at worst) */
#define ECO_REF_FLOOR 0.001
/* the coarse grid's tolerance where it stands alone (sanitizers): its
 * largest difference from the fine grid, 0.36 %, and a tenth of a per cent */
#define ECO_COARSE_RTOL 0.0046
/* the fastest drive of a grid against ref_course.h's minimum-time run:
 * 3e-5 in time at worst (the first metres from rest), 2e-5 in energy */
#define ECO_TMIN_RTOL 2e-4
#define ECO_JMIN_RTOL 2e-4

/* ---- the train and the line as data ---- */

static char *vehicle_texts[REF_GROUPS_MAX];
static char vehicle_ids[REF_GROUPS_MAX][64];
static size_t nvehicle_texts;

static char *read_text(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	char *buf = NULL;
	size_t n = 0, cap = 0;
	for (;;) {
		if (n + 4096 + 1 > cap) {
			cap = cap ? 2 * cap : 16384;
			char *nb = realloc(buf, cap);
			if (!nb) {
				free(buf);
				fclose(f);
				return NULL;
			}
			buf = nb;
		}
		size_t got = fread(buf + n, 1, 4096, f);
		n += got;
		if (got < 4096)
			break;
	}
	fclose(f);
	buf[n] = '\0';
	return buf;
}

/* ref_train_read's vehicle texts: rolling_stock/ID.yaml, or the test
 * vehicles' tests/data/stock/ID.yaml */
static const char *vehicle_text(const char *id, void *ctx)
{
	(void)ctx;
	for (size_t i = 0; i < nvehicle_texts; i++)
		if (!strcmp(vehicle_ids[i], id))
			return vehicle_texts[i];
	if (nvehicle_texts == REF_GROUPS_MAX)
		return NULL;
	char path[256];
	snprintf(path, sizeof path, "rolling_stock/%s.yaml", id);
	char *t = read_text(path);
	if (!t) {
		snprintf(path, sizeof path, "tests/data/stock/%s.yaml", id);
		t = read_text(path);
	}
	if (!t)
		return NULL;
	snprintf(vehicle_ids[nvehicle_texts], sizeof vehicle_ids[0], "%s", id);
	vehicle_texts[nvehicle_texts++] = t;
	return t;
}

static void vehicle_texts_free(void)
{
	for (size_t i = 0; i < nvehicle_texts; i++)
		free(vehicle_texts[i]);
	nvehicle_texts = 0;
}

/* The consist of @spec: the spec itself, or the "consist:" of a train file. */
static void consist_of(const char *spec, char *out, size_t n)
{
	size_t l = strlen(spec);
	snprintf(out, n, "%s", spec);
	if (l < 5 || strcmp(spec + l - 5, ".yaml"))
		return;
	char *text = read_text(spec), *c = text ? strstr(text, "\nconsist:") : NULL;
	if (c) {
		c += strlen("\nconsist:");
		c += strspn(c, " \t\"");
		size_t k = strcspn(c, "\"\n#");
		while (k && (c[k - 1] == ' ' || c[k - 1] == '\t'))
			k--;
		snprintf(out, n, "%.*s", (int)k, c);
	}
	free(text);
}

static double cpu_s(void)
{
	return (double)clock() / CLOCKS_PER_SEC;
}

/* The minimum-time run of ref_course.h over all of @r: section times and
 * input energies into @T, @J (each nstops - 1); 0, or -1. */
static int course_minimum(const struct ts_route *r, const struct ref_train *t, double *T,
			  double *J)
{
	struct ref_result rr;
	ref_course_run(r, t, 0, &rr);
	struct ref_model m;
	ref_model_of(t, 0, &m);
	int ok = rr.status == REF_OK && rr.nsec + 1 == r->nstops;
	for (size_t i = 0; ok && i < rr.nsec; i++) {
		T[i] = rr.sec[i].t_s;
		J[i] = rr.sec[i].wheel_J / rr.eff + m.aux_W * rr.sec[i].t_s -
		       rr.regen_eff * rr.sec[i].elec_J;
	}
	if (!ok)
		CHECK(0, "the reference course failed on route '%s': status %d, %s", r->name,
		      rr.status, rr.why);
	ref_result_release(&rr);
	return ok ? 0 : -1;
}

/* ---- the closed form ---- */

/* tests/data/stock/eco_davis.yaml on tests/data/routes/flat.yaml (20 km,
 * level, 108 km/h): F = 100 kN, W = A + C v^2 with A = 2000 N, C = 5
 * N s2/m2, m = m_eff = 100 t, b = 0.5 m/s2, efficiency 1, no auxiliaries,
 * no regeneration.  Pontryagin on J + lambda T in distance (E = v^2/2,
 * costate m mu):  H = F + lambda/v + mu (F - F_b - W);  traction at the
 * most where mu < -1, a held speed where mu = -1, coasting for
 * -1 < mu < 0, braking at the most for mu > 0.  Holding needs
 * dH/dE = 0 at mu = -1: lambda = V^2 W'(V) = 2 C V^3; coasting from V,
 * d(mu W)/dv = -lambda / v^2 gives mu = 0 at U with
 * 1/U = 1/V + W(V)/lambda.  For V = 25 m/s:
 *   lambda = 2 x 5 x 25^3 = 156250 W,  W(V) = 2000 + 5 x 625 = 5125 N,
 *   1/U = 0.04 + 5125/156250 = 0.0728,  U = 13.7363 m/s;
 * full effort to V (a constant F against A + C v^2):
 *   x_a = m/(2C) ln((F - A)/(F - A - C V^2)) = 1e4 ln(98000/94875) = 324.07 m
 *   t_a = m/sqrt(C (F - A)) atanh(V sqrt(C/(F - A))) = 142.857 atanh(0.178571)
 *       = 25.787 s
 * coasting V -> U:
 *   x_c = m/(2C) ln((A + C V^2)/(A + C U^2)) = 1e4 ln(5125/2943.43) = 5545.57 m
 *   t_c = m/sqrt(A C) (atan(V sqrt(C/A)) - atan(U sqrt(C/A))) = 294.235 s
 * braking U -> 0 at b (its force m b - W >= 50 - 5.1 kN > 0):
 *   x_b = U^2/(2b) = 188.68 m,  t_b = U/b = 27.473 s
 * holding V over x_h = 20000 - 324.07 - 5545.57 - 188.68 = 13941.68 m,
 *   t_h = x_h / V = 557.667 s:
 *   T = 25.787 + 557.667 + 294.235 + 27.473 = 905.161 s,
 *   J = F x_a + W(V) x_h = 32.407 + 71.451 MJ = 103.858 MJ = 28.8495 kWh. */
static void closed_form(void)
{
	const double F = 100e3, A = 2000, C = 5, m = 100e3, b = 0.5, D = 20000, V = 25;
	double lam = 2 * C * V * V * V, WV = A + C * V * V, U = 1 / (1 / V + WV / lam);
	double xa = m / (2 * C) * log((F - A) / (F - A - C * V * V));
	double ta = m / sqrt(C * (F - A)) * atanh(V * sqrt(C / (F - A)));
	double xc = m / (2 * C) * log((A + C * V * V) / (A + C * U * U));
	double tc = m / sqrt(A * C) * (atan(V * sqrt(C / A)) - atan(U * sqrt(C / A)));
	double xb = U * U / (2 * b), tb = U / b, xh = D - xa - xc - xb, th = xh / V;
	double T = ta + th + tc + tb, J = F * xa + WV * xh;
	/* the arithmetic of the comment, to its digits */
	CHECK_NEAR(T, 905.161, 1e-3, 0, "closed form: T");
	CHECK_NEAR(J / 3.6e6, 28.8495, 1e-4, 0, "closed form: J, kWh");
	CHECK_NEAR(U, 13.7363, 1e-4, 0, "closed form: U");

	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r = NULL;
	struct ref_train t;
	if (ts_route_load("tests/data/routes/flat.yaml", &r, &e) ||
	    ref_train_read("eco_davis", vehicle_text, NULL, &t)) {
		CHECK(0, "closed form: %s %s", e.msg, t.why);
		ts_route_free(r);
		return;
	}
	/* three grids, each twice as fine, the lambda search closed to 2e-6
	 * of the energy scale (its default 2e-5 is the size of the finer grids'
	 * error here) */
	static const struct ref_eco_grid grids[3] = {{40, 4, 2e-6}, {20, 2, 2e-6}, {10, 1, 2e-6}};
	double err[3] = {0, 0, 0};
	struct ref_eco_hint hint = {{0, 0, 0, 0}, {0, 0}};
	for (int k = 0; k < 3; k++) {
		struct ref_eco_result res;
		struct ref_eco_path drive;
		if (ref_eco_section(r, &t, 0, 0, T, &grids[k], &hint, &res, &drive)) {
			CHECK(0, "closed form, grid %g m %g J/kg: %s", grids[k].dx_m, grids[k].h_Jkg,
			      res.why);
			break;
		}
		hint.lam[0] = res.a.lambda_W;
		hint.lam[1] = res.b.lambda_W;
		err[k] = res.J_J - J;
		printf("# closed form, grid %4.0f m %3.0f J/kg: J %.5f kWh (closed form %.5f, %+.4f %%), "
		       "lambda %.0f W (%.0f), %zu nodes, %d evaluations, %.2f s\n", grids[k].dx_m,
		       grids[k].h_Jkg, res.J_J / 3.6e6, J / 3.6e6, 100 * err[k] / J, res.lambda_W, lam,
		       res.nnodes, res.evals, res.cpu_s);
		/* within 0.05 % on the two finer grids (0.010 % and 0.003 % measured),
		 * lambda within 3 % (its bracket is a step of the hull) */
		if (k > 0) {
			CHECK_NEAR(res.J_J, J, 0, 5e-4, "closed form: the least energy");
			CHECK_NEAR(res.lambda_W, lam, 0, 0.03, "closed form: lambda");
		}
		if (k == 2 && drive.n > 2) {
			/* the drive: V held in the middle, braking from U */
			size_t mid = 0, nb = drive.n - 1;
			while (mid + 1 < drive.n && drive.x[mid] < D / 2)
				mid++;
			CHECK_NEAR(drive.v[mid], V, 0.1, 0, "closed form: the speed held at 10 km");
			/* braking: from the end back while the train slows at more
			 * than half the service deceleration */
			while (nb > 0 && (drive.E[nb - 1] - drive.E[nb]) /
						 (drive.x[nb] - drive.x[nb - 1]) > 0.5 * b)
				nb--;
			CHECK_NEAR(drive.v[nb], U, 0.3, 0, "closed form: the speed braking starts at");
			printf("# closed form: held %.3f m/s at 10 km (V %.3f), braking from %.3f m/s "
			       "at %.1f m (U %.3f at %.1f m)\n", drive.v[mid], V, drive.v[nb],
			       drive.x[nb], U, D - xb);
		}
		ref_eco_path_free(&drive);
	}
	/* refined, the error at least halves until it is below 1e-4 of J
	 * (measured +0.028 %, then +0.003 % and +0.005 %: the finer two are at
	 * the level of the drives the grid can hold, switching at layers) */
	for (int k = 1; k < 3; k++)
		CHECK(fabs(err[k]) <= fabs(err[k - 1]) / 2 || fabs(err[k]) < 1e-4 * J,
		      "closed form: the error falls with the grid (%.4g, then %.4g kWh)",
		      err[k - 1] / 3.6e6, err[k] / 3.6e6);
	ts_route_free(r);
}

/* ---- more time never costs more energy ---- */

/* db_425 on the 5 km level section of tests/data/routes/energy_level.yaml
 * at T_min times 1 (the fastest drive, whose energy is ref_course.h's
 * minimum-time energy), 1.02, 1.05, 1.10, 1.20 and 1.40. */
static void monotone(void)
{
	static const double factor[] = {1.0, 1.02, 1.05, 1.10, 1.20, 1.40};
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r = NULL;
	struct ref_train t;
	double Tmin[2], Jmin[2];
	if (ts_route_load("tests/data/routes/energy_level.yaml", &r, &e) ||
	    ref_train_read("db_425", vehicle_text, NULL, &t) || course_minimum(r, &t, Tmin, Jmin)) {
		CHECK(0, "monotone: %s", e.msg);
		ts_route_free(r);
		return;
	}
	const struct ref_eco_grid *g = ECO_SANITIZED ? &grid_coarse : &grid_fine;
	double prev = INFINITY;
	struct ref_eco_hint hint = {{0, 0, 0, 0}, {0, 0}};
	for (size_t k = 0; k < sizeof factor / sizeof factor[0]; k++) {
		struct ref_eco_result res;
		double sched = factor[k] * Tmin[0];
		if (ref_eco_section(r, &t, 0, 0, sched, g, &hint, &res, NULL)) {
			CHECK(0, "monotone: %s", res.why);
			break;
		}
		printf("# more time: %.4f s (%.2f T_min): %.4f kWh%s\n", sched, factor[k],
		       res.J_J / 3.6e6, res.at_min ? " (the fastest drive of the grid)" : "");
		if (k == 0)
			CHECK_NEAR(res.J_J, Jmin[0], 0, ECO_JMIN_RTOL,
				   "monotone: at T_min the minimum-time energy");
		else
			CHECK(res.J_J < prev, "monotone: %.2f T_min takes %.6f kWh, no less than %.6f",
			      factor[k], res.J_J / 3.6e6, prev / 3.6e6);
		prev = res.J_J;
		hint.lam[0] = res.a.lambda_W;
		hint.lam[1] = res.b.lambda_W;
	}
	ts_route_free(r);
}

/* ---- the comparison ---- */

struct eco_case {
	const char *what;       /* what the section covers */
	const char *timetable;  /* a timetable's section (its route and train), or NULL */
	const char *route;      /* without a timetable: the route, */
	const char *train;      /* the train */
	size_t section;
	double supplement;      /* and the time allowed: (1 + this) T_min */
};

static const struct eco_case cases[] = {
	{"limits 60-130-160-100 km/h, EMU", "timetables/regional_demo.yaml", NULL, NULL, 0, 0},
	{"climb 11.5 permille, tunnel, EMU", "timetables/regional_demo.yaml", NULL, NULL, 1, 0},
	{"descent -12 permille, EMU", "timetables/regional_demo.yaml", NULL, NULL, 2, 0},
	{"freight, regen 150 kN < 416 kN", "timetables/freight_demo.yaml", NULL, NULL, 0, 0},
	{"freight, descent -12 permille", "timetables/freight_demo.yaml", NULL, NULL, 2, 0},
	{"level 20 km, diesel", NULL, "tests/data/routes/flat.yaml", "2*db_642", 0, 0.10},
	{"level, tunnel 4 km x2, EMU", NULL, "tests/data/routes/tunnel.yaml", "db_425", 0, 0.10},
	{"limit drop 100-60-100, diesel", NULL, "tests/data/routes/eco_limits.yaml", "2*db_642", 0,
	 0.10},
	{"descent -25 permille, brake force cap", NULL, "tests/data/routes/descent_3km.yaml",
	 "eco_capped", 0, 0.10},
};

struct eco_row {
	char name[160];
	double allowed_s, min_J, prod_J, prod_s, ref_J, coarse_J, tol_J, cpu_s;
	double fast_dT, fast_dJ;  /* the fine grid's fastest drive against ref_course.h, relative */
	int ok, prod_ok;
	char prod_why[160];
};

/* The production solver on section @i, as the timetable check runs it;
 * where it refuses the section, its reason into @why.  Every train it can
 * build it must drive. */
static int production(const struct ts_route *rt, const char *train_spec, size_t i,
		      double allowed_s, struct ts_eco_section *out, char *why, size_t nwhy)
{
	struct ts_err e;
	ts_err_init(&e);
	static const char *const dirs[2] = {"rolling_stock", "tests/data/stock"};
	struct ts_stock *stock = ts_stock_open_path(dirs, 2);
	struct ts_train *train = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	enum ts_status st = ts_train_build(stock, train_spec, &train, &e);
	if (!st)
		st = ts_sim_new(rt, train, &so, &sim, &e);
	CHECK(st == TS_OK, "production on '%s': %s", rt->name, e.msg);
	if (!st) {
		st = ts_opt_eco_section(sim, rt, train, i, allowed_s, &oo, out, &e);
		CHECK(st == TS_OK, "production on section %zu of '%s': %s", i, rt->name, e.msg);
	}
	snprintf(why, nwhy, "%.150s", st ? e.msg : "");
	ts_sim_free(sim);
	ts_train_free(train);
	ts_stock_free(stock);
	return st ? -1 : 0;
}

/* The allowed time of every section of timetable @tt on @r, as
 * timetable_check.c reckons it, the section times those of the eco drive
 * (on time) or, where the section is planned too fast, the minimum @Tmin;
 * a late train dwells its stop's minimum dwell d_min (ts_timetable_bind):
 *   leave_0 = depart_0,  allowed_i = arrive_{i+1} - leave_i,
 *   leave_{i+1} = max(depart_{i+1}, leave_i + max(allowed_i, Tmin_i) + d_min). */
static void allowed_times(const struct ts_timetable *tt, const double *Tmin, double *allowed)
{
	double leave = tt->stops[0].depart_s;
	for (size_t i = 0; i + 1 < tt->nstops; i++) {
		const struct ts_tt_stop *nx = &tt->stops[i + 1];
		allowed[i] = nx->arrive_s - leave;
		double run = allowed[i] > Tmin[i] ? allowed[i] : Tmin[i];
		if (i + 2 < tt->nstops) {
			double l = leave + run + nx->min_dwell_s;
			leave = nx->depart_s > l ? nx->depart_s : l;
		}
	}
}

static void compare_case(const struct eco_case *c, struct eco_row *row)
{
	struct ts_err e;
	ts_err_init(&e);
	memset(row, 0, sizeof *row);
	struct ts_timetable *tt = NULL;
	struct ts_route *rt = NULL;
	char spec[256];
	const char *route = c->route;
	if (c->timetable) {
		if (ts_timetable_load(c->timetable, &tt, &e)) {
			CHECK(0, "%s: %s", c->timetable, e.msg);
			return;
		}
		route = tt->route;
		consist_of(tt->train, spec, sizeof spec);
	} else {
		snprintf(spec, sizeof spec, "%s", c->train);
	}
	struct ref_train t;
	if (ts_route_load(route, &rt, &e) || (tt && ts_timetable_bind(tt, rt, &e))) {
		CHECK(0, "%s: %s", route, e.msg);
		goto done;
	}
	if (ref_train_read(spec, vehicle_text, NULL, &t)) {
		CHECK(0, "%s: %s", spec, t.why);
		goto done;
	}
	size_t ns = rt->nstops - 1, i = c->section;
	double *Tmin = calloc(ns, sizeof *Tmin), *Jmin = calloc(ns, sizeof *Jmin);
	double *allowed = calloc(ns, sizeof *allowed);
	if (!Tmin || !Jmin || !allowed || course_minimum(rt, &t, Tmin, Jmin)) {
		CHECK(Tmin && Jmin && allowed, "out of memory");
		free(Tmin);
		free(Jmin);
		free(allowed);
		goto done;
	}
	if (tt)
		allowed_times(tt, Tmin, allowed);
	else
		allowed[i] = (1 + c->supplement) * Tmin[i];
	snprintf(row->name, sizeof row->name, "%s %s-%s", tt ? (strstr(c->timetable, "freight")
								   ? "freight" : "regional")
							      : strrchr(route, '/') + 1,
		 rt->stops[i].name, rt->stops[i + 1].name);
	row->allowed_s = allowed[i];
	row->min_J = Jmin[i];

	/* the reference, coarse then fine */
	double t0 = cpu_s();
	struct ref_eco_result rc, rf;
	struct ref_eco_hint hint = {{0, 0, 0, 0}, {0, 0}};
	int bad = ref_eco_section(rt, &t, 0, i, allowed[i], &grid_coarse, &hint, &rc, NULL);
	CHECK(!bad, "%s: the reference (coarse): %s", row->name, rc.why);
	if (!bad && !ECO_SANITIZED) {
		hint.lam[0] = rc.a.lambda_W;
		hint.lam[1] = rc.b.lambda_W;
		bad = ref_eco_section(rt, &t, 0, i, allowed[i], &grid_fine, &hint, &rf, NULL);
		CHECK(!bad, "%s: the reference (fine): %s", row->name, rf.why);
	} else {
		rf = rc;
	}
	row->cpu_s = cpu_s() - t0;
	if (!bad) {
		/* the reference's fastest drives are ref_course.h's minimum-time run */
		const struct ref_eco_result *rr[2] = {&rc, &rf};
		for (int k = 0; k < 2; k++) {
			CHECK_NEAR(rr[k]->fast.T_s, Tmin[i], 0, ECO_TMIN_RTOL, "fastest drive: time");
			CHECK_NEAR(rr[k]->fast.J_J, Jmin[i], 0, ECO_JMIN_RTOL, "fastest drive: energy");
		}
		row->fast_dT = rf.fast.T_s / Tmin[i] - 1;
		row->fast_dJ = rf.fast.J_J / Jmin[i] - 1;
		row->ref_J = rf.J_J;
		row->coarse_J = rc.J_J;
		if (ECO_SANITIZED) {
			row->tol_J = ECO_COARSE_RTOL * fabs(rf.J_J);
		} else {
			row->tol_J = fabs(rf.J_J - rc.J_J) + ECO_REF_FLOOR * fabs(rf.J_J);
			CHECK_NEAR(rc.J_J, rf.J_J, 0, ECO_GRID_RTOL, "the two grids agree");
		}
		row->ok = 1;
	}

	/* the production solver */
	struct ts_eco_section es;
	if (!production(rt, tt ? tt->train : spec, i, allowed[i], &es, row->prod_why,
			sizeof row->prod_why)) {
		row->prod_ok = 1;
		row->prod_J = es.energy_eco_J;
		row->prod_s = es.eco_s;
		CHECK(es.eco_s <= allowed[i] + 1e-9, "%s: the production drive is late (%.3f s of %.3f)",
		      row->name, es.eco_s, allowed[i]);
		if (row->ok) {
			CHECK(es.energy_eco_J >= row->ref_J - row->tol_J,
			      "%s: the production drive takes %.4f kWh, below the optimum %.4f kWh by "
			      "more than its tolerance %.4f kWh", row->name, es.energy_eco_J / 3.6e6,
			      row->ref_J / 3.6e6, row->tol_J / 3.6e6);
			CHECK(es.energy_eco_J <= row->ref_J + ECO_GAP_MAX * fabs(row->ref_J),
			      "%s: the production drive takes %.4f kWh, %.2f %% above the optimum "
			      "%.4f kWh (ECO_GAP_MAX %.0f %%)", row->name, es.energy_eco_J / 3.6e6,
			      100 * (es.energy_eco_J - row->ref_J) / fabs(row->ref_J), row->ref_J / 3.6e6,
			      100 * ECO_GAP_MAX);
		}
		ts_eco_section_release(&es);
	}
	free(Tmin);
	free(Jmin);
	free(allowed);
done:
	ts_route_free(rt);
	ts_timetable_free(tt);
}

static void comparison(void)
{
	size_t n = sizeof cases / sizeof cases[0];
	struct eco_row rows[sizeof cases / sizeof cases[0]];
	for (size_t k = 0; k < n; k++)
		compare_case(&cases[k], &rows[k]);
	printf("# the production solver (ts_opt_eco_section) against the reference%s\n",
	       ECO_SANITIZED ? " (coarse grid alone: sanitizers)" : "");
	printf("# %-30s %-38s %9s %9s %9s %9s %9s %8s %7s %6s\n", "section", "covers", "allowed s",
	       "min kWh", "prod kWh", "ref kWh", "coarse", "tol kWh", "gap %", "ref s");
	for (size_t k = 0; k < n; k++) {
		const struct eco_row *w = &rows[k];
		char prod[16] = "refused", gap[16] = "-";
		if (w->prod_ok)
			snprintf(prod, sizeof prod, "%9.3f", w->prod_J / 3.6e6);
		if (w->prod_ok && w->ok)
			snprintf(gap, sizeof gap, "%7.2f", 100 * (w->prod_J - w->ref_J) / fabs(w->ref_J));
		printf("# %-30s %-38s %9.2f %9.3f %9s %9.3f %9.3f %8.3f %7s %6.2f\n", w->name,
		       cases[k].what, w->allowed_s, w->min_J / 3.6e6, prod, w->ref_J / 3.6e6,
		       w->coarse_J / 3.6e6, w->tol_J / 3.6e6, gap, w->cpu_s);
	}
	int within_goal = 0, compared = 0;
	for (size_t k = 0; k < n; k++)
		if (rows[k].prod_ok && rows[k].ok) {
			compared++;
			within_goal += rows[k].prod_J <= rows[k].ref_J + ECO_GAP_GOAL * fabs(rows[k].ref_J);
		}
	printf("# within the goal of %.0f %% of the reference: %d of %d sections\n", 100 * ECO_GAP_GOAL,
	       within_goal, compared);
	double wT = 0, wJ = 0;
	for (size_t k = 0; k < n; k++) {
		wT = fabs(rows[k].fast_dT) > fabs(wT) ? rows[k].fast_dT : wT;
		wJ = fabs(rows[k].fast_dJ) > fabs(wJ) ? rows[k].fast_dJ : wJ;
	}
	printf("# the reference's fastest drives against ref_course.h's minimum-time runs: "
	       "time %+.2g, energy %+.2g at worst (relative)\n", wT, wJ);
	for (size_t k = 0; k < n; k++)
		if (!rows[k].prod_ok && rows[k].prod_why[0])
			printf("# %s: the production solver refused it: %s\n", rows[k].name,
			       rows[k].prod_why);
}

/* ---- the tool ---- */

static int tool(int argc, char **argv)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ref_train t;
	char spec[256];
	consist_of(argv[2], spec, sizeof spec);
	size_t i = (size_t)strtoul(argv[3], NULL, 10);
	if (ts_route_load(argv[1], &rt, &e)) {
		fprintf(stderr, "test_eco_ref: %s\n", e.msg);
		return 1;
	}
	if (ref_train_read(spec, vehicle_text, NULL, &t) || i + 1 >= rt->nstops) {
		fprintf(stderr, "test_eco_ref: %s\n", i + 1 >= rt->nstops ? "no such section" : t.why);
		ts_route_free(rt);
		return 1;
	}
	double *Tmin = calloc(rt->nstops, sizeof *Tmin), *Jmin = calloc(rt->nstops, sizeof *Jmin);
	if (!Tmin || !Jmin || course_minimum(rt, &t, Tmin, Jmin)) {
		free(Tmin);
		free(Jmin);
		ts_route_free(rt);
		return 1;
	}
	double sched = argv[4][0] == 'x' ? strtod(argv[4] + 1, NULL) * Tmin[i] : strtod(argv[4], NULL);
	struct ref_eco_grid g = grid_fine;
	if (argc >= 7) {
		g.dx_m = strtod(argv[5], NULL);
		g.h_Jkg = strtod(argv[6], NULL);
	}
	printf("section %s - %s of %s, train %s\n", rt->stops[i].name, rt->stops[i + 1].name,
	       rt->name, spec);
	printf("minimum (ref_course.h)  %.3f s  %.4f kWh\n", Tmin[i], Jmin[i] / 3.6e6);
	struct ref_eco_result res;
	double t0 = cpu_s();
	int rc = ref_eco_section(rt, &t, 0, i, sched, &g, NULL, &res, NULL);
	if (rc) {
		fprintf(stderr, "test_eco_ref: %s\n", res.why);
	} else {
		printf("grid %g m, %g J/kg: %zu layers, %zu nodes, %d evaluations, %.2f s\n", g.dx_m,
		       g.h_Jkg, res.nlayers, res.nnodes, res.evals, cpu_s() - t0);
		printf("fastest drive           %.3f s  %.4f kWh\n", res.fast.T_s, res.fast.J_J / 3.6e6);
		printf("allowed %.3f s: %.4f kWh (dual bound %.4f), lambda %.5g W%s\n", sched,
		       res.J_J / 3.6e6, res.J_lo_J / 3.6e6, res.lambda_W,
		       res.at_min ? ", the fastest drive" : res.at_free ? ", the least energy" : "");
		printf("between the drives      %.3f s  %.4f kWh  and  %.3f s  %.4f kWh\n", res.a.T_s,
		       res.a.J_J / 3.6e6, res.b.T_s, res.b.J_J / 3.6e6);
	}
	free(Tmin);
	free(Jmin);
	ts_route_free(rt);
	vehicle_texts_free();
	return rc ? 1 : 0;
}

int main(int argc, char **argv)
{
	check_traps();
	if (argc >= 5)
		return tool(argc, argv);
	if (argc > 1) {
		fprintf(stderr, "usage: test_eco_ref [ROUTE TRAIN SECTION SECONDS|xFACTOR [DX H]]\n");
		return 2;
	}
	double t0 = cpu_s();
	closed_form();
	monotone();
	comparison();
	printf("# test_eco_ref: %.1f s of processor time\n", cpu_s() - t0);
	vehicle_texts_free();
	return check_done("test_eco_ref");
}
