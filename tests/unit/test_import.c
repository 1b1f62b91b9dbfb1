/* test_import.c - railtoolkit (TrainRuns.jl) and OSRD files read directly:
 * on TrainRuns' model the running times agree with a converged integration
 * of that model written here to 1e-6, and with TrainRuns' published
 * tutorial results as far as its 20 m steps explain them; a converted file
 * runs exactly as its original. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static int cmp_dbl(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* ---- the reference: TrainRuns.jl's model integrated apart from trainsim ----
 *
 * TrainRuns' equations (railtoolkit/TrainRuns.jl, src/formulary.jl and
 * src/constructors.jl, https://github.com/railtoolkit/TrainRuns.jl; ISC),
 * for one traction unit and its wagons, with the files' fields as
 * src/import.c's head comment reads them, written here apart (no ts_* call;
 * the railtoolkit files are read for their rows only):
 *   traction unit  R_t = g/1000 (f_Rtd0 m_td + f_Rtc0 m_tc)
 *                        + F_Rt2 ((v + 15 km/h)/(100 km/h))^2,
 *                  F_Rt2 = g/1000 f_Rt2 m_loco (m_td = mass_traction,
 *                  m_tc = mass - m_td, m_loco = mass: the empty masses)
 *   freight wagons R_w = g/1000 m_w (f_Rw0 + f_Rw2 (v/(100 km/h))^2),
 *                  m_w = sum (mass + load_limit), the coefficients' means
 *   path           R_p = g/1000 f_Rp m_train (f_Rp of the section)
 *   motion         m_train xi_train dv/dt = F_T(v) - R_t - R_w - R_p, F_T the
 *                  tractive-effort table (linear between its points), xi_train
 *                  the empty-mass mean of the vehicles' rotation_mass, on the
 *                  loaded mass m_train
 *   course         the fastest run: full effort up to the ceiling (the lowest
 *                  limit under the whole train and the train's speed_limit),
 *                  braking at the constant a_braking (0.225 m/s2 for freight
 *                  when none is given) into every lower limit and the end.
 * The point-mass model (TrainRuns' default), g = 9.80665 m/s2 as the runs
 * here are given.  e = v^2/2 is integrated in distance with RK4 in fixed
 * steps, the grid holding every section boundary and boundary + train
 * length, capped by the ceiling and the braking envelope v^2 <= v_t^2 +
 * 2 b (x_t - s); the time of a step is 2 h/(v_i + v_i+1), exact under a
 * constant acceleration.  The first piece, from rest, is integrated in time
 * (rtk_start).  Order 1: the first-order scheme of TrainRuns itself, the
 * acceleration at the start of each step held over it (20 m by default). */
#define RTK_ROWS 512

struct rtk_ref {
	double m_train_kg, meff_kg, length_m, vmax_mps, b_mps2, g;
	double Rt0_N, Rt2_N, mw_kg, fw0, fw2;
	size_t nte, np;
	double te_v[RTK_ROWS], te_F[RTK_ROWS];        /* m/s, N */
	double ps[RTK_ROWS], pv[RTK_ROWS], pr[RTK_ROWS]; /* m, m/s, permille */
};

/* The rows "- [a, b]" (@want 2) or "- [a, b, c]" (3) of a railtoolkit file. */
static size_t rtk_rows(const char *file, int want, double (*out)[3], size_t max)
{
	FILE *f = fopen(file, "r");
	char line[512];
	size_t n = 0;
	while (f && n < max && fgets(line, sizeof line, f)) {
		char *p = line;
		while (*p == ' ')
			p++;
		if (strncmp(p, "- [", 3))
			continue;
		p += 3;
		double x[3];
		int k = 0;
		for (; k < 4; k++) {
			char *end;
			double y = strtod(p, &end);
			if (end == p)
				break;
			if (k < 3)
				x[k] = y;
			p = end;
			while (*p == ' ')
				p++;
			if (*p != ',')
				break;
			p++;
		}
		if (k + 1 == want && *p == ']') {
			for (int j = 0; j < want; j++)
				out[n][j] = x[j];
			n++;
		}
	}
	if (f)
		fclose(f);
	return n;
}

static double rtk_effort(const struct rtk_ref *q, double v)
{
	size_t n = q->nte;
	if (v <= q->te_v[0])
		return q->te_F[0];
	if (v >= q->te_v[n - 1])
		return q->te_F[n - 1];
	size_t lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		size_t mid = (lo + hi) / 2;
		if (q->te_v[mid] <= v)
			lo = mid;
		else
			hi = mid;
	}
	return q->te_F[lo] + (v - q->te_v[lo]) / (q->te_v[hi] - q->te_v[lo]) *
				     (q->te_F[hi] - q->te_F[lo]);
}

static double rtk_accel(const struct rtk_ref *q, double e, double f_Rp)
{
	double v = e > 0 ? sqrt(2 * e) : 0, v00 = 100 / 3.6;
	double x = (v + 15 / 3.6) / v00, y = v / v00;
	double R = q->Rt0_N + q->Rt2_N * x * x + q->g / 1000 * q->mw_kg * (q->fw0 + q->fw2 * y * y) +
		   q->g / 1000 * f_Rp * q->m_train_kg;
	return (rtk_effort(q, v) - R) / q->meff_kg;
}

/* The first @d metres from rest, on path resistance @f: the speed grows as
 * the root of the distance there, which fixed steps of distance meet with
 * an error of the step's own order, so they are integrated in time (RK4 on
 * (s, v), steps of 1 ms, the last one cut by halving to end at @d).  The
 * time taken; *@e the kinetic energy per mass at @d. */
static double rtk_start(const struct rtk_ref *q, double f, double d, double *e)
{
	double s = 0, v = 0, t = 0;
	for (;;) {
		double dt = 1e-3, s1 = 0, v1 = 0;
		for (int it = 0; it < 60; it++) {
			double a1 = rtk_accel(q, v * v / 2, f), w2 = v + dt / 2 * a1;
			double a2 = rtk_accel(q, w2 * w2 / 2, f), w3 = v + dt / 2 * a2;
			double a3 = rtk_accel(q, w3 * w3 / 2, f), w4 = v + dt * a3;
			double a4 = rtk_accel(q, w4 * w4 / 2, f);
			s1 = s + dt / 6 * (v + 2 * w2 + 2 * w3 + w4);
			v1 = v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
			if (s1 <= d * (1 + 1e-15))
				break;
			dt /= 2; /* past the end: bisect the step down onto it */
		}
		t += dt;
		s = s1;
		v = v1;
		if (s >= d * (1 - 1e-13))
			break;
	}
	*e = v * v / 2;
	return t;
}

/* The running time over the whole path, at the step @h; @order 4 (RK4) or 1. */
static double rtk_run(const struct rtk_ref *q, double h, int order)
{
	static double pts[2 * RTK_ROWS], ceil_j[2 * RTK_ROWS], kmin_j[2 * RTK_ROWS],
		fr_j[2 * RTK_ROWS];
	size_t n = 0, last = q->np - 1;
	double L = q->length_m, b = q->b_mps2, x_end = q->ps[last];
	for (size_t k = 0; k <= last; k++) {
		pts[n++] = q->ps[k];
		if (q->ps[k] + L < x_end)
			pts[n++] = q->ps[k] + L;
	}
	qsort(pts, n, sizeof *pts, cmp_dbl);
	size_t m = 0;
	for (size_t j = 0; j < n; j++)
		if (!m || pts[j] > pts[m - 1] + 1e-9)
			pts[m++] = pts[j];
	n = m;
	/* on each piece [pts[j], pts[j+1]): the ceiling (the lowest limit over
	 * [s - L, s], right-continuous), the path resistance */
	for (size_t j = 0; j < n; j++) {
		double s = pts[j], c = q->vmax_mps;
		for (size_t k = 0; k < last; k++)
			if (q->ps[k] <= s && q->ps[k + 1] > s - L && q->pv[k] < c)
				c = q->pv[k];
		ceil_j[j] = c;
		double mid = j + 1 < n ? (s + pts[j + 1]) / 2 : s;
		fr_j[j] = 0;
		for (size_t k = 0; k < last; k++)
			if (q->ps[k] <= mid)
				fr_j[j] = q->pr[k];
	}
	/* the braking targets: each drop of the ceiling, and the end at rest;
	 * kmin_j the least v_t^2 + 2 b x_t over the targets at pts[j] or beyond */
	kmin_j[n - 1] = 2 * b * x_end;
	for (size_t j = n - 1; j-- > 0;) {
		double k = kmin_j[j + 1];
		if (j > 0 && ceil_j[j] < ceil_j[j - 1]) {
			double t = ceil_j[j] * ceil_j[j] + 2 * b * pts[j];
			k = t < k ? t : k;
		}
		kmin_j[j] = k;
	}
	double e = 0, t = 0, s = pts[0];
	for (size_t j = 0; j + 1 < n; j++) {
		double a = pts[j], z = pts[j + 1];
		long ns = (long)ceil((z - a) / h);
		double hh = (z - a) / (double)ns, f = fr_j[j];
		if (j == 0 && order == 4) {
			/* the first piece from rest in time: below its ceiling, which
			 * the speed, rising all along, must not reach there */
			t = rtk_start(q, f, z - a, &e);
			if (!(sqrt(2 * e) < ceil_j[0]))
				return INFINITY;
			s = z;
			continue;
		}
		for (long i = 0; i < ns; i++) {
			double s1 = i + 1 == ns ? z : a + hh * (double)(i + 1);
			double d = s1 - s, e1;
			if (order == 1) {
				e1 = e + d * rtk_accel(q, e, f);
			} else {
				double k1 = rtk_accel(q, e, f), k2 = rtk_accel(q, e + d / 2 * k1, f);
				double k3 = rtk_accel(q, e + d / 2 * k2, f), k4 = rtk_accel(q, e + d * k3, f);
				e1 = e + d / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
			}
			/* the cap at s1: the ceiling of the piece, or of the next one
			 * where the step ends on a drop (a rise counts only beyond),
			 * and the envelope */
			double c = ceil_j[j];
			if (i + 1 == ns && ceil_j[j + 1] < c)
				c = ceil_j[j + 1];
			double cap = c * c, env = kmin_j[j + 1] - 2 * b * s1;
			cap = env < cap ? env : cap;
			if (e1 > cap / 2)
				e1 = cap / 2;
			if (!(e1 > 0) && s1 < x_end - 1e-9)
				return INFINITY; /* stalled */
			double v0 = sqrt(2 * e), v1 = e1 > 0 ? sqrt(2 * e1) : 0;
			t += 2 * d / (v0 + v1);
			e = e1;
			s = s1;
		}
	}
	return t;
}

/* The train of tests/data/railtoolkit/@train.yaml on @path.yaml; 0 when a
 * file gave no rows. */
static int rtk_setup(struct rtk_ref *q, const char *train, const char *path)
{
	static double rows[RTK_ROWS][3];
	char file[256];
	memset(q, 0, sizeof *q);
	q->g = 9.80665;
	if (!strcmp(train, "local_train")) {
		/* DB_BR_642 alone: mass 68.0 t, load_limit 20.0 t, mass_traction
		 * 45.333 t, base 3.0, rolling 1.4, air 3.9 permille, rotation_mass
		 * 1.08, speed_limit 120 km/h, a_braking -0.4253 m/s2, length 41.7 m */
		q->m_train_kg = 88e3;
		q->meff_kg = 1.08 * 88e3;
		q->Rt0_N = q->g / 1000 * (3.0 * 45.333e3 + 1.4 * (68e3 - 45.333e3));
		q->Rt2_N = q->g / 1000 * 3.9 * 68e3;
		q->vmax_mps = 120 / 3.6;
		q->b_mps2 = 0.4253;
		q->length_m = 41.7;
	} else {
		/* DB_V90 (80 t, all on its driven axles, base 2.2, air 0.01 permille,
		 * rotation_mass 1.09, 80 km/h, 14.32 m) and 10 Facs124 (25 t + 59 t
		 * load, base 1.4, air 3.9 permille, rotation_mass 1.03, 100 km/h,
		 * 19.04 m); no a_braking: the freight default 0.225 m/s2 */
		q->m_train_kg = 80e3 + 10 * (25e3 + 59e3);
		q->meff_kg = (1.09 * 80 + 10 * 1.03 * 25) / (80 + 10 * 25) * q->m_train_kg;
		q->Rt0_N = q->g / 1000 * 2.2 * 80e3;
		q->Rt2_N = q->g / 1000 * 0.01 * 80e3;
		q->mw_kg = 10 * (25e3 + 59e3);
		q->fw0 = 1.4;
		q->fw2 = 3.9;
		q->vmax_mps = 80 / 3.6;
		q->b_mps2 = 0.225;
		q->length_m = 14.32 + 10 * 19.04;
	}
	snprintf(file, sizeof file, "tests/data/railtoolkit/%s.yaml", train);
	q->nte = rtk_rows(file, 2, rows, RTK_ROWS);
	for (size_t k = 0; k < q->nte; k++) {
		q->te_v[k] = rows[k][0] / 3.6;
		q->te_F[k] = rows[k][1];
	}
	snprintf(file, sizeof file, "tests/data/railtoolkit/%s.yaml", path);
	q->np = rtk_rows(file, 3, rows, RTK_ROWS);
	for (size_t k = 0; k < q->np; k++) {
		q->ps[k] = rows[k][0];
		q->pv[k] = rows[k][1] / 3.6;
		q->pr[k] = rows[k][2];
	}
	return q->nte > 2 && q->np > 1;
}

static double run_time(const char *route, const char *train, double rtol, int trainruns_model)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *r = NULL;
	struct ts_stock *st = ts_stock_open("rolling_stock");
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.rtol = rtol;
	if (trainruns_model) {
		o.phys.gravity_mps2 = 9.80665;  /* TrainRuns' standard gravity */
		o.mass_model = TS_MASS_POINT;   /* TrainRuns' default mass model */
	}
	double T = NAN;
	int ok = !(ts_route_load(route, &r, &e) || ts_train_build(st, train, &t, &e) ||
		   ts_sim_new(r, t, &o, &sim, &e) || ts_sim_run(sim, &res, &e));
	CHECK(ok, "%s on %s: %s", train, route, e.msg);
	if (ok)
		T = res.running_time_s;
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(st);
	ts_route_free(r);
	return T;
}

int main(void)
{
	check_traps();
	/* TrainRuns.jl's published running times: the tutorial
	 * railtoolkit/TrainRuns.jl-Tutorials @ e4eba50 (basic notebook,
	 * trainrun() on the files of its data folder, copied to
	 * tests/data/railtoolkit/ with that origin) with TrainRuns' default settings: the mass point, steps
	 * of 20 m of distance */
	static const struct {
		const char *train, *path;
		double published_s;
	} cases[] = {
		{"local_train", "simple_path", 395.512},
		{"local_train", "realworld_path", 3437.53},
		{"freight_train", "simple_path", 814.104},
		{"freight_train", "realworld_path", 8555.84},
	};
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		char tr[256], pa[256];
		snprintf(tr, sizeof tr, "tests/data/railtoolkit/%s.yaml", cases[k].train);
		snprintf(pa, sizeof pa, "tests/data/railtoolkit/%s.yaml", cases[k].path);
		static struct rtk_ref q;
		CHECK(rtk_setup(&q, cases[k].train, cases[k].path), "%s, %s: rows read", tr, pa);
		/* the reference, converged: from the step 1 m to 1/4 m its time moves
		 * by 4e-5 s at most (1e-7), from 1/4 m to 1/16 m by 1e-6 s */
		double ref = rtk_run(&q, 0.25, 4), ref1 = rtk_run(&q, 1, 4);
		CHECK_NEAR(ref1, ref, 0, 2e-7, "the reference converged in its step");
		/* trainsim at its default rtol 1e-8: 3.1e-7 from the reference at
		 * most (the freight train; 1e-8 for the DMU), and at 1e-10 within
		 * 1.3e-8 of it (at 1e-12 within 1e-9) */
		double T = run_time(pa, tr, 1e-8, 1), T2 = run_time(pa, tr, 1e-10, 1);
		CHECK_NEAR(T, ref, 0, 1e-6, "trainsim on TrainRuns' model: the converged reference");
		CHECK_NEAR(T2, ref, 0, 1e-7, "trainsim at rtol 1e-10: the converged reference");
		/* the published figure is the same model in TrainRuns' own first-order
		 * steps: the reference in steps of 20 m with the acceleration at each
		 * step's start held over it (order 1) moves the time by -0.460,
		 * -0.045, -0.389, +0.122 % from the converged one, and the published
		 * figures lie -0.577, -0.054, -0.411, +0.127 % from it: within 0.117,
		 * 0.009, 0.022, 0.005 % of the 20 m steps (TrainRuns places its steps
		 * and the ends of its accelerating and braking sections in its own
		 * way), checked to 0.15 %.  The converged model is 0.05 to 0.58 % from
		 * the published figures, so they alone could not tell a wrong
		 * rotating mass or resistance from the discretisation. */
		double T20 = rtk_run(&q, 20, 1);
		CHECK_NEAR(cases[k].published_s, T20, 0, 1.5e-3,
			   "TrainRuns.jl's figure: the same model in 20 m first-order steps");
		printf("# %s on %s: trainsim %.6f s, reference %.6f s (%+.2e); in 20 m steps %.3f s "
		       "(%+.3f %%); TrainRuns.jl %.3f s (%+.3f %%)\n", cases[k].train, cases[k].path,
		       T, ref, (T - ref) / ref, T20, 100 * (T20 - ref) / ref, cases[k].published_s,
		       100 * (cases[k].published_s - ref) / ref);
	}
	/* TrainRuns' effective mass, xi_train m_full (xi_train the empty-mass mean
	 * of the vehicles' rotation_mass: TrainRuns.jl src/constructors.jl, Train()),
	 * kept with each vehicle's factor on its tare (src/import.c, the head
	 * comment): freight_train.yaml xi = (1.09 x 80 + 10 x 1.03 x 25)
	 * / (80 + 250) = 344.7/330, m_full = 80 + 10 x (25 + 59) = 920 t, so
	 * m_eff = 344.7/330 x 920 = 960.98182 t; local_train.yaml 1.08 x (68 + 20) =
	 * 95.04 t */
	static const struct {
		const char *file;
		double mass_kg, eff_mass_kg;
	} meff[] = {{"tests/data/railtoolkit/freight_train.yaml", 920e3, 344.7 / 330 * 920e3},
		    {"tests/data/railtoolkit/local_train.yaml", 88e3, 1.08 * 88e3}};
	for (size_t k = 0; k < sizeof meff / sizeof meff[0]; k++) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_stock *st = ts_stock_open("rolling_stock");
		struct ts_train *t = NULL;
		CHECK(ts_train_build(st, meff[k].file, &t, &e) == TS_OK, "%s: %s", meff[k].file, e.msg);
		if (t) {
			CHECK_NEAR(t->mass_kg, meff[k].mass_kg, 0, 1e-12, "loaded mass");
			CHECK_NEAR(t->eff_mass_kg, meff[k].eff_mass_kg, 0, 1e-12,
				   "TrainRuns' effective mass, xi on the loaded mass");
		}
		ts_train_free(t);
		ts_stock_free(st);
	}
	/* the same train as JSON (tests/data/railtoolkit/local_train.json, the YAML's content) */
	CHECK_NEAR(run_time("tests/data/railtoolkit/realworld_path.yaml",
			    "tests/data/railtoolkit/local_train.json", 1e-8, 1),
		   run_time("tests/data/railtoolkit/realworld_path.yaml",
			    "tests/data/railtoolkit/local_train.yaml", 1e-8, 1), 0, 1e-12,
		   "railtoolkit JSON reads as its YAML");
	/* round trip: the converted file runs as the original, to 1e-9 */
	const char *files[][2] = {{"tests/data/railtoolkit/local_train.yaml", "train"},
				  {"tests/data/railtoolkit/freight_train.yaml", "train"},
				  {"tests/data/railtoolkit/realworld_path.yaml", "route"},
				  {"tests/data/osrd/electric_rolling_stock.json", "train"},
				  {"tests/data/osrd/fast_rolling_stock.json", "train"},
				  {"tests/data/osrd/example_rolling_stock_2_energy_sources.json", "train"}};
	char dir[] = "/tmp/ts_import_XXXXXX";
	CHECK(mkdtemp(dir) != NULL, "temporary directory");
	for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_buf b = TS_BUF_INIT;
		char out[600];
		snprintf(out, sizeof out, "%s/converted_%zu.yaml", dir, k);
		CHECK(ts_convert_file(files[k][0], &b, &e) == TS_OK, "convert %s: %s", files[k][0], e.msg);
		CHECK(ts_buf_write_file(&b, out, &e) == TS_OK, "write %s", out);
		ts_buf_release(&b);
		int is_route = !strcmp(files[k][1], "route");
		const char *route_a = is_route ? files[k][0] : "routes/demo.yaml";
		const char *route_b = is_route ? out : "routes/demo.yaml";
		const char *train_a = is_route ? "tests/data/railtoolkit/local_train.yaml" : files[k][0];
		const char *train_b = is_route ? train_a : out;
		double a = run_time(route_a, train_a, 1e-8, 0), c = run_time(route_b, train_b, 1e-8, 0);
		CHECK(isfinite(a), "%s runs on %s", train_a, route_a);
		CHECK_NEAR(c, a, 0, 1e-9, "converted file runs as the original");
		remove(out);
	}
	rmdir(dir);

	/* a range error the trainsim reader finds in the converted text is placed
	 * at the field of the foreign file it came from, and convert gives out
	 * nothing: OSRD gamma 50 m/s2 (osrd_range.json line 2, column 67), a
	 * railtoolkit path resistance of 200 permille (rtk_path_range.yaml 9:21) */
	static const struct {
		const char *file, *msg;
		int route;
	} bad[] = {
		{"tests/fixtures/interop/osrd_range.json",
		 "tests/fixtures/interop/osrd_range.json:2:67: deceleration '50 m/s2' is out of range "
		 "for a vehicle (expected 0.01 m/s2 to 5 m/s2)", 0},
		{"tests/fixtures/interop/rtk_path_range.yaml",
		 "tests/fixtures/interop/rtk_path_range.yaml:9:21: gradient '200 permille' is out of "
		 "range (expected -100 to 100 permille)", 1},
	};
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		struct ts_err e;
		ts_err_init(&e);
		if (bad[k].route) {
			struct ts_route *r;
			CHECK(ts_route_load(bad[k].file, &r, &e) == TS_ERR_INPUT && r == NULL,
			      "%s loaded", bad[k].file);
		} else {
			struct ts_stock *st = ts_stock_open("rolling_stock");
			struct ts_train *t;
			CHECK(ts_train_build(st, bad[k].file, &t, &e) == TS_ERR_INPUT && t == NULL,
			      "%s built", bad[k].file);
			ts_stock_free(st);
		}
		CHECK_STR(e.msg, bad[k].msg, "read: placed in the foreign file");
		struct ts_buf b = TS_BUF_INIT;
		ts_err_init(&e);
		CHECK(ts_convert_file(bad[k].file, &b, &e) == TS_ERR_INPUT && b.len == 0,
		      "%s converted", bad[k].file);
		CHECK_STR(e.msg, bad[k].msg, "convert: placed in the foreign file");
		ts_buf_release(&b);
	}
	return check_done("import");
}
