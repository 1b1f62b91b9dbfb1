/* test_serve.c - runs that serve some stops and pass the others: the served
 * route's stops and passes by hand, mirrored when reversed; section runs the
 * same bits as the full route's; pass times against the recorded course;
 * timetables built from the minimum times and checked; clock, day offset
 * and supplement forms; the direction a timetable's stops give. */
#include "check.h"

#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static char tmpdir[64];
static char cwd[PATH_MAX];

static struct ts_route *load(const char *path)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_load(path, &r, &e) == TS_OK, "%s: %s", path, e.msg);
	return r;
}

static struct ts_route *reverse(const struct ts_route *in)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(in && ts_route_reverse(in, &r, &e) == TS_OK, "reverse: %s", e.msg);
	return r;
}

/* ts_route_serve of @in from @first to @last, @serve flags (or NULL) */
static struct ts_route *serve(const struct ts_route *in, size_t first, size_t last,
			      const unsigned char *flags)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(in && ts_route_serve(in, first, last, flags, &r, &e) == TS_OK,
	      "serve %zu to %zu: %s", first, last, e.msg);
	return r;
}

/* @text into the file @name in the scratch directory; its path into @path */
static int write_file(const char *name, const char *text, char *path, size_t n)
{
	snprintf(path, n, "%s/%s", tmpdir, name);
	FILE *f = fopen(path, "w");
	if (!f) {
		CHECK(0, "cannot write %s", path);
		return -1;
	}
	fputs(text, f);
	fclose(f);
	return 0;
}

/* The demo line with three more stops, each to be passed: at 1.5 km (the
 * train accelerating from 60 to 130 km/h once its rear, 67.5 m behind,
 * has left the 60 km/h piece that ends at 1.0 km), at 14.4 km (200 m
 * before Bravo at 14.6 km, braking into it on the level) and at 30 km
 * (after Charlie at 27.9 km: at most 130 km/h = 36.1 m/s from 27.0 to
 * 32.0 km; below it db_425 has at least 2350 kW / 36.1 m/s = 65 kN, less
 * its Davis resistance at 130 km/h, 2617 + 22.21 * 130 + 0.4886 * 130^2 =
 * 13.8 kN (rolling_stock/db_425.yaml): 51 kN over 114 t * 1.0484 =
 * 119.5 t, 0.43 m/s2 on the level, more on the -6 permille from 28.6 km,
 * so it is at 130 km/h within 36.1^2 / (2 * 0.43) = 1.5 km, by 29.4 km,
 * and holds it at 30 km).  The rest is
 * routes/demo.yaml as it is, so served at its own four stops it is the
 * demo line. */
static struct ts_route *demo_extra(char *path, size_t n)
{
	FILE *f = fopen("routes/demo.yaml", "r");
	static char text[16384], out[17000];
	size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
	if (f)
		fclose(f);
	text[len] = '\0';
	const char *alpha = "  - {at: 0 km,    name: Alpha}\n";
	const char *charlie = "  - {at: 27.9 km, name: Charlie, dwell: 45 s}\n";
	char *a = strstr(text, alpha), *c = strstr(text, charlie);
	if (!a || !c || c < a) {
		CHECK(0, "routes/demo.yaml: the stop lines of Alpha and Charlie not found");
		return NULL;
	}
	a += strlen(alpha);
	c += strlen(charlie);
	snprintf(out, sizeof out, "%.*s  - {at: 1.5 km, name: P1}\n  - {at: 14.4 km, name: P2}\n"
		 "%.*s  - {at: 30 km, name: P3}\n%s", (int)(a - text), text, (int)(c - a), a, c);
	if (write_file("demo_extra.yaml", out, path, n))
		return NULL;
	return load(path);
}

/* ---- 1. the served route ---- */

static void same_profiles(const struct ts_route *a, const struct ts_route *b, const char *what)
{
	CHECK(a->length_m == b->length_m && a->ngradients == b->ngradients &&
		      a->nlimits == b->nlimits && a->ncurves == b->ncurves &&
		      a->ntunnels == b->ntunnels && a->nswitches == b->nswitches &&
		      a->nlimits_other == b->nlimits_other && a->reversed == b->reversed,
	      "%s: length, counts and direction of the route it serves", what);
	for (size_t i = 0; i < a->ngradients && i < b->ngradients; i++)
		CHECK(a->gradients[i].from_m == b->gradients[i].from_m &&
			      a->gradients[i].value == b->gradients[i].value,
		      "%s: gradient %zu", what, i);
	for (size_t i = 0; i < a->nlimits && i < b->nlimits; i++)
		CHECK(a->limits[i].from_m == b->limits[i].from_m &&
			      a->limits[i].value == b->limits[i].value, "%s: limit %zu", what, i);
	for (size_t i = 0; i < a->ncurves && i < b->ncurves; i++)
		CHECK(a->curves[i].from_m == b->curves[i].from_m &&
			      a->curves[i].to_m == b->curves[i].to_m &&
			      a->curves[i].value == b->curves[i].value, "%s: curve %zu", what, i);
	for (size_t i = 0; i < a->ntunnels && i < b->ntunnels; i++)
		CHECK(a->tunnels[i].from_m == b->tunnels[i].from_m &&
			      a->tunnels[i].to_m == b->tunnels[i].to_m &&
			      a->tunnels[i].value == b->tunnels[i].value, "%s: tunnel %zu", what, i);
	CHECK_STR(a->name, b->name, what);
}

/* @r's stops (names, positions in m, dwells in s) and passes (names,
 * positions; dwell 0 each) as listed */
struct want_stop {
	const char *name;
	double at_m, dwell_s;
};

static void stops_are(const struct ts_route *r, const struct want_stop *ws, size_t nw,
		      const struct want_stop *wp, size_t np, const char *what)
{
	if (!r)
		return;
	CHECK(r->nstops == nw, "%s: %zu stops, want %zu", what, r->nstops, nw);
	for (size_t i = 0; i < r->nstops && i < nw; i++)
		CHECK(!strcmp(r->stops[i].name, ws[i].name) && r->stops[i].at_m == ws[i].at_m &&
			      r->stops[i].dwell_s == ws[i].dwell_s,
		      "%s: stop %zu '%s' at %.17g dwell %g, want '%s' at %g dwell %g", what, i,
		      r->stops[i].name, r->stops[i].at_m, r->stops[i].dwell_s, ws[i].name,
		      ws[i].at_m, ws[i].dwell_s);
	CHECK(r->npasses == np && (np > 0) == (r->passes != NULL), "%s: %zu passes, want %zu",
	      what, r->npasses, np);
	for (size_t i = 0; i < r->npasses && i < np; i++)
		CHECK(!strcmp(r->passes[i].name, wp[i].name) && r->passes[i].at_m == wp[i].at_m &&
			      r->passes[i].dwell_s == 0,
		      "%s: pass %zu '%s' at %.17g dwell %g, want '%s' at %g dwell 0", what, i,
		      r->passes[i].name, r->passes[i].at_m, r->passes[i].dwell_s, wp[i].name,
		      wp[i].at_m);
}

/* The demo line's stops (routes/demo.yaml): Alpha 0 km, Bravo 14.6 km
 * dwell 60 s, Charlie 27.9 km dwell 45 s, Delta 42 km; length 42 km. */
static void serve_demo(void)
{
	struct ts_route *demo = load("routes/demo.yaml");
	if (!demo)
		return;
	struct ts_err e;
	ts_err_init(&e);

	/* Alpha to Delta passing Bravo: Bravo's 60 s of dwell becomes 0 */
	unsigned char fl[4] = {1, 0, 1, 1};
	struct ts_route *a = serve(demo, 0, 3, fl);
	static const struct want_stop sa[] = {{"Alpha", 0, 0}, {"Charlie", 27900, 45},
					      {"Delta", 42000, 0}};
	static const struct want_stop pa[] = {{"Bravo", 14600, 0}};
	stops_are(a, sa, 3, pa, 1, "Alpha-Delta passing Bravo");
	if (a) {
		same_profiles(a, demo, "Alpha-Delta passing Bravo");
		size_t first = 99;
		/* Bravo (14.6 km) lies between Alpha and Charlie: section 0 */
		CHECK(ts_route_section_passes(a, 0, &first) == 1 && first == 0,
		      "section Alpha-Charlie has the one pass, the first (first %zu)", first);
		CHECK(ts_route_section_passes(a, 1, &first) == 0 && first == 1,
		      "section Charlie-Delta has none, after the first (first %zu)", first);
		/* Bravo is a pass, not a stop: no index among the three stops */
		CHECK(ts_route_stop_index(a, "Charlie") == 1 && ts_route_stop_index(a, "Bravo") == 3,
		      "stop index of Charlie 1, of the passed Bravo none (3)");
		/* a route run its own way: chainage = x; distance run x - 0 */
		CHECK(ts_route_chainage(a, 14600) == 14600 && ts_route_distance_run(a, 14600) == 14600,
		      "Bravo at chainage 14.6 km, 14.6 km run");
	}

	/* NULL flags: every stop between served; Bravo to Delta has no pass */
	struct ts_route *b = serve(demo, 1, 3, NULL);
	static const struct want_stop sb[] = {{"Bravo", 14600, 60}, {"Charlie", 27900, 45},
					      {"Delta", 42000, 0}};
	stops_are(b, sb, 3, NULL, 0, "Bravo-Delta, every stop");
	if (b) {
		same_profiles(b, demo, "Bravo-Delta");
		/* distance run from Bravo: 27.9 - 14.6 = 13.3 km to Charlie */
		CHECK(ts_route_distance_run(b, 27900) == 13300, "Charlie 13.3 km from Bravo");
	}

	/* flags of the ends do not matter: the first and last are served */
	unsigned char none[4] = {0, 0, 0, 0};
	struct ts_route *c = serve(demo, 0, 3, none);
	static const struct want_stop sc[] = {{"Alpha", 0, 0}, {"Delta", 42000, 0}};
	static const struct want_stop pc[] = {{"Bravo", 14600, 0}, {"Charlie", 27900, 0}};
	stops_are(c, sc, 2, pc, 2, "Alpha-Delta non-stop");
	size_t first = 99;
	CHECK(c && ts_route_section_passes(c, 0, &first) == 2 && first == 0,
	      "the one section of Alpha-Delta non-stop has both passes");

	/* errors: first = last, first > last, last beyond the four stops */
	static const size_t bad[][2] = {{1, 1}, {2, 1}, {0, 4}, {3, 3}};
	for (size_t k = 0; k < 4; k++) {
		struct ts_route *x = (struct ts_route *)1;
		ts_err_init(&e);
		enum ts_status st = ts_route_serve(demo, bad[k][0], bad[k][1], NULL, &x, &e);
		CHECK(st == TS_ERR_INPUT && x == NULL && e.msg[0],
		      "serve %zu to %zu: TS_ERR_INPUT and no route (status %d, '%s')", bad[k][0],
		      bad[k][1], st, e.msg);
	}

	/* serving a served route merges its passes by position: Alpha, Bravo,
	 * Delta (Charlie passed) served again from Alpha to Delta passing Bravo
	 * gives both passes in running order; from Alpha to Bravo none (Charlie
	 * lies beyond Bravo); from Bravo to Delta Charlie again */
	unsigned char fd[4] = {1, 1, 0, 1};
	struct ts_route *d = serve(demo, 0, 3, fd);
	unsigned char fd2[3] = {1, 0, 1};
	struct ts_route *d2 = d ? serve(d, 0, 2, fd2) : NULL;
	stops_are(d2, sc, 2, pc, 2, "passes of a served route merged");
	struct ts_route *d3 = d ? serve(d, 0, 1, NULL) : NULL;
	static const struct want_stop s3[] = {{"Alpha", 0, 0}, {"Bravo", 14600, 60}};
	stops_are(d3, s3, 2, NULL, 0, "a served route cut before its pass");
	struct ts_route *d4 = d ? serve(d, 1, 2, NULL) : NULL;
	static const struct want_stop s4[] = {{"Bravo", 14600, 60}, {"Delta", 42000, 0}};
	static const struct want_stop p4[] = {{"Charlie", 27900, 0}};
	stops_are(d4, s4, 2, p4, 1, "a served route from its second stop keeps its pass");

	/* Reversed: x' = 42000 - x, so Delta 0, Charlie 42000 - 27900 = 14100,
	 * Bravo 42000 - 14600 = 27400, Alpha 42000; serving it from Delta to
	 * Alpha passing Charlie */
	struct ts_route *rev = reverse(demo);
	unsigned char fr[4] = {1, 0, 1, 1};
	struct ts_route *rs = rev ? serve(rev, 0, 3, fr) : NULL;
	static const struct want_stop srs[] = {{"Delta", 0, 0}, {"Bravo", 27400, 60},
					       {"Alpha", 42000, 0}};
	static const struct want_stop prs[] = {{"Charlie", 14100, 0}};
	stops_are(rs, srs, 3, prs, 1, "reversed, served passing Charlie");
	if (rs) {
		same_profiles(rs, rev, "reversed, served");
		CHECK(rs->reversed == 1, "serving a reversed route keeps it reversed");
		/* chainage back in the file's: 42000 - 14100 = 27900 (Charlie) */
		CHECK(ts_route_chainage(rs, 14100) == 27900, "Charlie at chainage 27.9 km");
	}

	/* Reversing a served one: Alpha-Delta non-stop (passes Bravo 14600,
	 * Charlie 27900) reversed has the stops Delta 0 and Alpha 42000 and the
	 * passes mirrored and in reverse order: Charlie 14100, Bravo 27400 */
	struct ts_route *cr = c ? reverse(c) : NULL;
	static const struct want_stop scr[] = {{"Delta", 0, 0}, {"Alpha", 42000, 0}};
	static const struct want_stop pcr[] = {{"Charlie", 14100, 0}, {"Bravo", 27400, 0}};
	stops_are(cr, scr, 2, pcr, 2, "served non-stop, reversed");
	/* ... and is what serving the reversed route non-stop gives */
	struct ts_route *rc = rev ? serve(rev, 0, 3, none) : NULL;
	stops_are(rc, scr, 2, pcr, 2, "reversed, served non-stop");
	if (cr && rc) {
		same_profiles(cr, rc, "reverse(serve) against serve(reverse)");
		/* reversing twice gives the served route back */
		struct ts_route *crr = reverse(cr);
		stops_are(crr, sc, 2, pc, 2, "served non-stop, reversed twice");
		if (crr)
			same_profiles(crr, c, "served non-stop, reversed twice");
		ts_route_free(crr);
	}

	ts_route_free(rc);
	ts_route_free(cr);
	ts_route_free(rs);
	ts_route_free(rev);
	ts_route_free(d4);
	ts_route_free(d3);
	ts_route_free(d2);
	ts_route_free(d);
	ts_route_free(c);
	ts_route_free(b);
	ts_route_free(a);
	ts_route_free(demo);
}

/* ---- 2. and 3. runs over a served route ---- */

struct setup {
	struct ts_stock *stock;
	struct ts_train *train;
};

static struct ts_sim *sim_on(const struct ts_route *r, const struct ts_train *t, int record)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = record;
	struct ts_sim *s = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(r && t && ts_sim_new(r, t, &o, &s, &e) == TS_OK, "ts_sim_new: %s", e.msg);
	return s;
}

/* Sections start and end at standstill: section k of a served run is
 * section m of the full run, bit for bit (@rel 0); a pass is an event of the
 * run, where the work quadrature is cut in two (sim_drive.c quadrature), so
 * with passes the energies agree to @rel and the times to 1e-9 s */
static void same_section(const struct ts_section_result *a, const struct ts_section_result *b,
			 double rel, const char *what)
{
	double tt = rel > 0 ? 1e-9 : 0;
#define SAME(x, y, tol) (fabs((x) - (y)) <= (tol) * (1 + fabs(y)))
	CHECK(SAME(a->running_time_s, b->running_time_s, tt) && a->distance_m == b->distance_m &&
		      SAME(a->energy_wheel_J, b->energy_wheel_J, rel) &&
		      SAME(a->energy_braking_J, b->energy_braking_J, rel) &&
		      SAME(a->energy_regen_J, b->energy_regen_J, rel) &&
		      SAME(a->energy_aux_J, b->energy_aux_J, rel) &&
		      SAME(a->energy_input_J, b->energy_input_J, rel),
	      "%s: %.17g s %.17g J against %.17g s %.17g J", what, a->running_time_s,
	      a->energy_input_J, b->running_time_s, b->energy_input_J);
#undef SAME
}

static void same_sections(const struct ts_train *train)
{
	struct ts_route *demo = load("routes/demo.yaml");
	char path[256];
	struct ts_route *extra = demo_extra(path, sizeof path);
	struct ts_route *bd = demo ? serve(demo, 1, 3, NULL) : NULL;
	/* the extra stops' route served at the demo's four: Alpha 0, P1 1,
	 * P2 2, Bravo 3, Charlie 4, P3 5, Delta 6 */
	unsigned char fl[7] = {1, 0, 0, 1, 1, 0, 1};
	struct ts_route *ex = extra ? serve(extra, 0, 6, fl) : NULL;
	struct ts_sim *sf = sim_on(demo, train, 0), *sb = sim_on(bd, train, 0),
		      *se = sim_on(ex, train, 0);
	struct ts_sim_result rf, rb, re;
	memset(&rf, 0, sizeof rf);
	memset(&rb, 0, sizeof rb);
	memset(&re, 0, sizeof re);
	struct ts_err e;
	ts_err_init(&e);
	if (!sf || !sb || !se || ts_sim_run(sf, &rf, &e) || ts_sim_run(sb, &rb, &e) ||
	    ts_sim_run(se, &re, &e)) {
		CHECK(0, "runs of the demo line, Bravo-Delta and the extra stops: %s", e.msg);
		goto out;
	}
	CHECK(rb.nsections == 2 && re.nsections == 3 && re.npasses == 3,
	      "2 sections Bravo-Delta, 3 passing P1, P2, P3 (%zu, %zu, %zu)", rb.nsections,
	      re.nsections, re.npasses);
	/* Bravo-Delta's sections 0 and 1 are the full run's 1 and 2 (the
	 * brief's "sections 2 and 3" counted from 1) */
	for (size_t k = 0; k < 2 && rb.nsections == 2; k++)
		same_section(&rb.sections[k], &rf.sections[k + 1], 0, "Bravo-Delta section");
	for (size_t k = 0; k < 3 && re.nsections == 3; k++)
		same_section(&re.sections[k], &rf.sections[k], 1e-10, "passing P1, P2, P3");
	/* whole runs alike too: same run time, sections in the same order */
	CHECK(fabs(re.run_time_s - rf.run_time_s) <= 1e-9 * rf.run_time_s &&
		      fabs(re.energy_input_J - rf.energy_input_J) <= 1e-10 * rf.energy_input_J,
	      "passes change no total: %.17g s against %.17g s", re.run_time_s, rf.run_time_s);
	/* a section run alone is the same section */
	for (size_t k = 0; k < 2; k++) {
		struct ts_section_result one;
		if (ts_sim_run_section(sb, k, NULL, &one, &e)) {
			CHECK(0, "Bravo-Delta section %zu alone: %s", k, e.msg);
			continue;
		}
		/* alone its auxiliaries exclude the dwell at its end; db_425 states
		 * no auxiliary power, so they are 0 both ways */
		same_section(&one, &rf.sections[k + 1], 0, "Bravo-Delta section alone");
	}
out:
	ts_sim_result_release(&re);
	ts_sim_result_release(&rb);
	ts_sim_result_release(&rf);
	ts_sim_free(se);
	ts_sim_free(sb);
	ts_sim_free(sf);
	ts_route_free(ex);
	ts_route_free(bd);
	ts_route_free(extra);
	ts_route_free(demo);
}

/* The two course rows around position @p (the last before it, the first
 * at or past it) in the rows from @t_from on: their index into *@k (the
 * later one); 0 when not found */
static int rows_around(const struct ts_sim_result *r, double p, double t_from, size_t *k)
{
	for (size_t i = 1; i < r->ntrace; i++)
		if (r->trace[i - 1].t_s >= t_from && r->trace[i - 1].s_m < p && r->trace[i].s_m >= p) {
			*k = i;
			return 1;
		}
	return 0;
}

/* t(x) on the cubic Hermite in x through the two rows, slopes dt/dx = 1/v
 * at each, and its speed 1/(dt/dx): written here from the rows alone, a
 * different interpolant (in x, not t) from the simulator's */
static void hermite_tx(const struct ts_trace_row *a, const struct ts_trace_row *b, double p,
		       double *t, double *v)
{
	double D = b->s_m - a->s_m, s = (p - a->s_m) / D, s2 = s * s, s3 = s2 * s;
	double m0 = D / a->v_mps, m1 = D / b->v_mps;
	*t = (2 * s3 - 3 * s2 + 1) * a->t_s + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * b->t_s +
	     (s3 - s2) * m1;
	double dtds = (6 * s2 - 6 * s) * a->t_s + (3 * s2 - 4 * s + 1) * m0 +
		      (-6 * s2 + 6 * s) * b->t_s + (3 * s2 - 2 * s) * m1;
	*v = D / dtds;
}

static void pass_times(const struct ts_train *train)
{
	struct ts_err e;
	ts_err_init(&e);
	/* 3a: Alpha to Charlie passing Bravo (14.6 km).  The limit is 100 km/h
	 * from 12.8 km until the rear of db_425 (67.5 m) has passed 16.0 km,
	 * and the line is level from 14.0 to 15.2 km: the train holds 100/3.6
	 * = 27.777... m/s at Bravo, x linear in t, so the pass is at
	 * t0 + (14600 - x0)/v from the rows around it. */
	struct ts_route *demo = load("routes/demo.yaml");
	unsigned char fl[4] = {1, 0, 1, 1};
	struct ts_route *ac = demo ? serve(demo, 0, 2, fl) : NULL;
	struct ts_sim *s1 = sim_on(ac, train, 1), *s0 = sim_on(ac, train, 0);
	struct ts_sim_result r1, r0;
	memset(&r1, 0, sizeof r1);
	memset(&r0, 0, sizeof r0);
	size_t k;
	if (s1 && s0 && !ts_sim_run(s1, &r1, &e) && !ts_sim_run(s0, &r0, &e) &&
	    r1.npasses == 1 && rows_around(&r1, 14600, 0, &k)) {
		const struct ts_trace_row *a = &r1.trace[k - 1], *b = &r1.trace[k];
		CHECK(a->regime == TS_REG_HOLD && b->regime == TS_REG_HOLD && a->v_mps == b->v_mps,
		      "the rows around Bravo hold one speed (%s %.17g, %s %.17g m/s)",
		      ts_regime_name(a->regime), a->v_mps, ts_regime_name(b->regime), b->v_mps);
		CHECK_NEAR(a->v_mps, 100 / 3.6, 1e-6, 0, "holding 100 km/h at Bravo");
		double want = a->t_s + (14600 - a->s_m) / a->v_mps;
		CHECK_STR(r1.passes[0].name, "Bravo", "the pass");
		CHECK(r1.passes[0].position_m == 14600, "passed at 14.6 km");
		CHECK_NEAR(r1.passes[0].time_s, want, 1e-6, 0, "Bravo passed at t0 + (p - x0)/v");
		CHECK_NEAR(r1.passes[0].speed_mps, a->v_mps, 1e-9, 0, "Bravo passed at the held speed");
		/* the run without a course times it alike (its rows are the same
		 * CVODE steps; a hold is linear either way) */
		CHECK_NEAR(r0.passes[0].time_s, r1.passes[0].time_s, 1e-9, 0,
			   "Bravo's time with the course recorded or not");
		/* the section alone times it from its departure (0 here) */
		struct ts_section_result sec;
		struct ts_pass_result p = {NULL, NAN, NAN, NAN};
		CHECK(!ts_sim_run_section_passing(s0, 0, NULL, &sec, &p, &e) &&
			      p.time_s == r0.passes[0].time_s && p.speed_mps == r0.passes[0].speed_mps,
		      "the section alone passes Bravo at the same time: %.17g against %.17g s",
		      p.time_s, r0.passes[0].time_s);
	} else {
		CHECK(0, "Alpha-Charlie passing Bravo: %s (%zu passes, %zu rows)", e.msg, r1.npasses,
		      r1.ntrace);
	}
	ts_sim_result_release(&r1);
	ts_sim_result_release(&r0);
	ts_sim_free(s1);
	ts_sim_free(s0);
	ts_route_free(ac);

	/* 3b: the extra stops passed: P1 at 1.5 km accelerating, P2 at 14.4 km
	 * braking into Bravo, P3 at 30 km accelerating from Charlie; each
	 * against the Hermite t(x) of the two rows around it */
	char path[256];
	struct ts_route *extra = demo_extra(path, sizeof path);
	unsigned char fx[7] = {1, 0, 0, 1, 1, 0, 1};
	struct ts_route *ex = extra ? serve(extra, 0, 6, fx) : NULL;
	struct ts_sim *sx = sim_on(ex, train, 1);
	struct ts_sim_result rx;
	memset(&rx, 0, sizeof rx);
	static const struct {
		const char *name;
		double at_m;
		enum ts_regime regime;
		size_t section;
	} px[] = {{"P1", 1500, TS_REG_ACCEL, 0}, {"P2", 14400, TS_REG_BRAKE, 0},
		  {"P3", 30000, TS_REG_HOLD, 2}};
	/* the reference: the demo line without the extra stops, recorded; a
	 * timed place is an event of the run that passes it (a course row lies
	 * on it), so its time is checked against the rows of a run that has no
	 * event there */
	struct ts_route *demo_ref = load("routes/demo.yaml");
	struct ts_sim *sd = sim_on(demo_ref, train, 1);
	struct ts_sim_result rd;
	memset(&rd, 0, sizeof rd);
	if (sx && sd && !ts_sim_run(sx, &rx, &e) && rx.npasses == 3 && !ts_sim_run(sd, &rd, &e)) {
		for (size_t q = 0; q < 3; q++) {
			const struct ts_pass_result *p = &rx.passes[q];
			CHECK(!strcmp(p->name, px[q].name) && p->position_m == px[q].at_m,
			      "pass %zu is %s at %g m", q, px[q].name, px[q].at_m);
			int on_row = 0;
			for (size_t j = 0; j < rx.ntrace; j++)
				on_row |= fabs(rx.trace[j].s_m - px[q].at_m) < 1e-6 &&
					  fabs(rx.trace[j].t_s - p->time_s) < 1e-9;
			CHECK(on_row, "%s: a course row lies on it (an event)", px[q].name);
			double from = rd.stops[px[q].section].departure_s;
			if (!rows_around(&rd, px[q].at_m, from, &k)) {
				CHECK(0, "%s: no course rows around it", px[q].name);
				continue;
			}
			const struct ts_trace_row *a = &rd.trace[k - 1], *b = &rd.trace[k];
			CHECK(b->regime == px[q].regime && a->v_mps > 0,
			      "%s: the row past it is %s (want %s), speed %.3f m/s before", px[q].name,
			      ts_regime_name(b->regime), ts_regime_name(px[q].regime), a->v_mps);
			double t, v;
			if (b->regime == TS_REG_BRAKE) {
				/* braking at one deceleration between the rows (the
				 * closed-form phase, sim_drive.c brake_phase): bk =
				 * (v0 - v1) / (t1 - t0), x = x0 + v0 tau - bk tau^2 / 2,
				 * so tau = (v0 - sqrt(v0^2 - 2 bk (p - x0))) / bk and
				 * v = sqrt(v0^2 - 2 bk (p - x0)); t(x) is no cubic here,
				 * so the Hermite in x would be 1e-3 s off */
				double bk = (a->v_mps - b->v_mps) / (b->t_s - a->t_s);
				double vv = sqrt(a->v_mps * a->v_mps - 2 * bk * (px[q].at_m - a->s_m));
				t = a->t_s + (a->v_mps - vv) / bk;
				v = vv;
			} else {
				hermite_tx(a, b, px[q].at_m, &t, &v);
			}
			CHECK(p->time_s > a->t_s && p->time_s < b->t_s,
			      "%s at %.9f s, between the reference rows' %.9f and %.9f s", px[q].name,
			      p->time_s, a->t_s, b->t_s);
			CHECK_NEAR(p->time_s, t, 1e-3, 0, px[q].name);
			CHECK_NEAR(p->speed_mps, v, 1e-3, 0, px[q].name);
			/* the speed lies between the rows' too (monotone here) */
			CHECK(p->speed_mps >= fmin(a->v_mps, b->v_mps) - 1e-9 &&
				      p->speed_mps <= fmax(a->v_mps, b->v_mps) + 1e-9,
			      "%s speed %.6f between %.6f and %.6f m/s", px[q].name, p->speed_mps,
			      a->v_mps, b->v_mps);
			printf("# %s: rows %.3f s apart; pass %.9f s, Hermite t(x) %.9f s (%.2g s); "
			       "%.6f m/s, %.6f (%.2g)\n", px[q].name, b->t_s - a->t_s, p->time_s, t,
			       p->time_s - t, p->speed_mps, v, p->speed_mps - v);
		}
		/* P2, 200 m before Bravo on the level, braked at db_425's 0.9 m/s2
		 * (rolling_stock/db_425.yaml) to a stop there: v = sqrt(2 * 0.9 *
		 * 200) = sqrt(360) = 18.974 m/s, and it stops v / 0.9 = 21.082 s
		 * later, at Bravo's arrival */
		CHECK_NEAR(rx.passes[1].speed_mps, sqrt(2 * 0.9 * 200), 1e-6, 0,
			   "P2: sqrt(2 b d) 200 m before the stop");
		CHECK_NEAR(rx.stops[1].arrival_s - rx.passes[1].time_s, sqrt(2 * 200 / 0.9), 1e-6, 0,
			   "P2: sqrt(2 d / b) before Bravo's arrival");
		/* P3 lies in section 2 (Charlie-Delta): the run's time is that
		 * section's own time from its departure plus the departure */
		struct ts_section_result sec;
		struct ts_pass_result p3 = {NULL, NAN, NAN, NAN};
		struct ts_sim *sx0 = sim_on(ex, train, 0);
		CHECK(sx0 && !ts_sim_run_section_passing(sx0, 2, NULL, &sec, &p3, &e) &&
			      !isnan(p3.time_s),
		      "section Charlie-Delta alone: %s", e.msg);
		if (!isnan(p3.time_s))
			CHECK_NEAR(rx.passes[2].time_s, rx.stops[2].departure_s + p3.time_s, 1e-9, 1e-12,
				   "P3 from the run's start = Charlie's departure + the section's");
		ts_sim_free(sx0);
	} else {
		CHECK(0, "the extra stops passed: %s (%zu passes)", e.msg, rx.npasses);
	}
	ts_sim_result_release(&rx);
	ts_sim_result_release(&rd);
	ts_sim_free(sx);
	ts_sim_free(sd);
	ts_route_free(ex);
	ts_route_free(extra);
	ts_route_free(demo_ref);
	ts_route_free(demo);
}

/* 3c: a section that does not run to its end.  tests/data/routes/bank.yaml
 * (level 2 km, 25 permille from 2 to 8 km, stops at 0 and 10 km) with two
 * stops more, at 1 km and at 5 km: el18 + 30*wagon_4x18t stalls at
 * 2736 m (tests/unit/test_sim.c, stalls), so it passes 1 km and never
 * reaches 5 km: the first pass timed, the second NaN in both the run and
 * the section run alone. */
static void failed_passes(struct ts_stock *stock)
{
	char path[256];
	static const char text[] =
		"name: Bank test line with passes\n"
		"gradients:\n"
		"  - {from: 0 km, gradient: 0 permille}\n"
		"  - {from: 2 km, gradient: 25 permille}\n"
		"  - {from: 8 km, gradient: 0 permille}\n"
		"speed_limits:\n"
		"  - {from: 0 km, limit: 100 km/h}\n"
		"stops:\n"
		"  - {at: 0 km, name: Foot}\n"
		"  - {at: 1 km, name: Near}\n"
		"  - {at: 5 km, name: Far}\n"
		"  - {at: 10 km, name: Top}\n";
	if (write_file("bank_passes.yaml", text, path, sizeof path))
		return;
	struct ts_route *r = load(path);
	unsigned char fl[4] = {1, 0, 0, 1};
	struct ts_route *sv = r ? serve(r, 0, 3, fl) : NULL;
	struct ts_train *t = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(!ts_train_build(stock, "el18 + 30*wagon_4x18t", &t, &e), "train: %s", e.msg);
	struct ts_sim *s = sim_on(sv, t, 0);
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	if (s) {
		enum ts_status st = ts_sim_run(s, &res, &e);
		CHECK(st == TS_ERR_PHYSICS && res.stalled, "the stall (status %d: %s)", st, e.msg);
		CHECK(res.npasses == 2 && res.passes, "two passes in the failed run");
		if (res.npasses == 2 && res.passes) {
			CHECK(!isnan(res.passes[0].time_s) && res.passes[0].time_s > 0 &&
				      !isnan(res.passes[0].speed_mps) && res.passes[0].speed_mps > 0,
			      "Near (1 km, before the stall) is timed");
			CHECK(isnan(res.passes[1].time_s) && isnan(res.passes[1].speed_mps) &&
				      res.passes[1].name && !strcmp(res.passes[1].name, "Far") &&
				      res.passes[1].position_m == 5000,
			      "Far (5 km, past the stall) is NaN with its name and place");
		}
		struct ts_section_result sec;
		struct ts_pass_result p[2] = {{NULL, 0, 0, 0}, {NULL, 0, 0, 0}};
		ts_err_init(&e);
		st = ts_sim_run_section_passing(s, 0, NULL, &sec, p, &e);
		CHECK(st == TS_ERR_PHYSICS, "the section alone stalls too (%d)", st);
		CHECK(!isnan(p[0].time_s) && isnan(p[1].time_s) && isnan(p[1].speed_mps) &&
			      p[1].name && !strcmp(p[1].name, "Far"),
		      "the section alone: Near timed, Far NaN");
	}
	ts_sim_result_release(&res);
	ts_sim_free(s);
	ts_train_free(t);
	ts_route_free(sv);
	ts_route_free(r);
	unlink(path);
}

/* ---- 4. a built timetable ---- */

/* @got is h ceil(x / h), where x within 1e-6 s of the grid may go either way */
static int is_ceil(double got, double x, double h)
{
	double up = h * ceil(x / h), near = h * round(x / h);
	return got == up || (fabs(x - near) < 1e-6 && got == near);
}

static int on_grid(double t, double h)
{
	return fmod(t, h) == 0;
}

/* Ostsachsen with ten placed stops (routes/ostsachsen_stations.yaml),
 * served at five of them (@idx into the route as run, reversed or not),
 * built with p = 5 %, q = 1 min/100 km = 60 s per 100 km, step h = 30 s,
 * leaving at 07:59:50 = 28790 s, which rounds up to 28800 s (08:00:00, as
 * 28790 / 30 = 959.67 -> 960 * 30): every time from ts_sim_run_section's
 * minimum T and ts_sim_run's pass times by the equations of
 * timetable_build.c, then checked. */
static void build_one(const struct ts_route *file_route, int rev, const size_t idx[5],
		      const char *const names[5], const char *const pass_names[5],
		      const struct ts_train *train)
{
	const char *way = rev ? "reversed" : "forward";
	struct ts_route *r = rev ? reverse(file_route) : NULL;
	const struct ts_route *run = rev ? r : file_route;
	if (!run)
		return;
	unsigned char fl[10] = {0};
	for (size_t k = 0; k < 5; k++)
		fl[idx[k]] = 1;
	struct ts_route *sv = serve(run, idx[0], idx[4], fl);
	struct ts_sim *sim = sim_on(sv, train, 0);
	struct ts_timetable *tt = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_tt_check c;
	memset(&c, 0, sizeof c);
	struct ts_err e;
	ts_err_init(&e);
	if (!sim)
		goto out;
	CHECK(sv->nstops == 5 && sv->npasses == 5, "%s: 5 stops served, 5 passed", way);
	for (size_t k = 0; k < 5 && sv->nstops == 5 && sv->npasses == 5; k++) {
		CHECK_STR(sv->stops[k].name, names[k], way);
		CHECK_STR(sv->passes[k].name, pass_names[k], way);
	}
	struct ts_tt_build_opts o = TS_TT_BUILD_OPTS_INIT;
	o.depart_s = 28790;
	o.supplement_percent = 5;
	o.supplement_s_per_100km = 60;
	o.round_s = 30;
	double min_s[4] = {0};
	if (ts_timetable_build(sim, sv, &o, &tt, min_s, &e) || ts_sim_run(sim, &res, &e)) {
		CHECK(0, "%s: build: %s", way, e.msg);
		goto out;
	}
	CHECK(tt->nstops == 5 && tt->reverse == rev && tt->has_supplement &&
		      tt->supplement_percent == 5 && tt->supplement_s_per_100km == 60,
	      "%s: 5 stops, direction, supplement 5 %% + 60 s/100 km", way);
	if (tt->nstops != 5)
		goto out;
	const double h = 30;
	double dep = 28800;
	CHECK(tt->stops[0].depart_s == dep && isnan(tt->stops[0].arrive_s),
	      "%s: leaves at 08:00:00 (07:59:50 rounded up to 30 s), got %.17g", way,
	      tt->stops[0].depart_s);
	size_t timed = 0;
	for (size_t i = 0; i < 4; i++) {
		struct ts_section_result sec;
		if (ts_sim_run_section(sim, i, NULL, &sec, &e)) {
			CHECK(0, "%s section %zu: %s", way, i, e.msg);
			goto out;
		}
		double T_min = sec.running_time_s;
		double d = sv->stops[i + 1].at_m - sv->stops[i].at_m;
		CHECK(min_s[i] == T_min, "%s section %zu: the build's minimum %.17g, the run's %.17g",
		      way, i, min_s[i], T_min);
		/* T = T_min (1 + 5/100) + 60 s * d / 100 km (UIC 451-1) */
		double T = T_min * 1.05 + 60 * d / 100e3;
		double arr = tt->stops[i + 1].arrive_s;
		CHECK(is_ceil(arr, dep + T, h) && on_grid(arr, h),
		      "%s: arrival at %s %.17g s, want ceil_30(%.6f + %.6f)", way, names[i + 1], arr,
		      dep, T);
		CHECK(arr - dep >= T_min && arr - dep - T_min >= 0.05 * T_min + 60 * d / 100e3 - 1e-9,
		      "%s section %zu: scheduled %.3f s, minimum %.3f s, supplement held", way, i,
		      arr - dep, T_min);
		/* the passes of the section: tau from the departure in the full
		 * minimum-time run (its clock from the first departure) */
		size_t first, np = ts_route_section_passes(sv, i, &first);
		for (size_t k = first; k < first + np; k++) {
			double tau = res.passes[k].time_s - res.stops[i].departure_s;
			double x = dep + tau * T / T_min, want = h * ceil(x / h);
			const struct ts_tt_pass *p = NULL;
			for (size_t q = 0; q < tt->npasses; q++)
				if (tt->passes[q].route_pass == k)
					p = &tt->passes[q];
			if (!(want > dep && want < arr)) {
				CHECK(!p, "%s: %s has no room on the grid, so no time", way,
				      sv->passes[k].name);
				continue;
			}
			timed++;
			if (!p) {
				CHECK(0, "%s: %s has no passing time (want %.1f s)", way,
				      sv->passes[k].name, want);
				continue;
			}
			CHECK_STR(p->name, sv->passes[k].name, way);
			CHECK(p->after == i, "%s: %s after stop %zu, want %zu", way, p->name, p->after, i);
			CHECK(is_ceil(p->pass_s, x, h) && on_grid(p->pass_s, h) && p->pass_s > dep &&
				      p->pass_s < arr && p->pass_s >= dep + tau,
			      "%s: %s at %.17g s, want ceil_30(%.6f) strictly between %.0f and %.0f "
			      "and not before %.6f", way, p->name, p->pass_s, x, dep, arr, dep + tau);
		}
		if (i + 1 < 4) {
			/* the route's dwell of 30 s at every placed stop, rounded up:
			 * arrival + 30 is on the grid already */
			double dd = tt->stops[i + 1].depart_s;
			CHECK(is_ceil(dd, arr + 30, h) && on_grid(dd, h) && dd == arr + 30,
			      "%s: departure from %s %.17g, want %.17g", way, names[i + 1], dd,
			      arr + 30);
			dep = dd;
		} else {
			CHECK(isnan(tt->stops[i + 1].depart_s), "%s: no departure from the last", way);
		}
	}
	CHECK(tt->npasses == timed && timed == 5,
	      "%s: %zu passing times, want %zu (all five have room)", way, tt->npasses, timed);

	/* the check of what was built */
	struct ts_tt_check_opts co = TS_TT_CHECK_OPTS_INIT;
	co.record = 1;
	if (ts_timetable_check(sim, tt, sv, train, &co, &c, &e)) {
		CHECK(0, "%s: check: %s", way, e.msg);
		goto out;
	}
	CHECK(c.totals.feasible, "%s: the built timetable is feasible", way);
	for (size_t i = 0; i < c.nsections; i++) {
		const struct ts_tt_section *s = &c.sections[i];
		double d = sv->stops[i + 1].at_m - sv->stops[i].at_m;
		CHECK(s->eco.minimum_s == min_s[i], "%s section %zu: the check's minimum is the build's",
		      way, i);
		/* required: 5 % of the minimum + 60 s per 100 km */
		CHECK_NEAR(s->required_s, 0.05 * min_s[i] + 60 * d / 100e3, 1e-9, 1e-12,
			   "required supplement");
		CHECK(s->scheduled_s - s->eco.minimum_s >= s->required_s,
		      "%s section %zu: slack %.3f s holds the required %.3f s", way, i,
		      s->scheduled_s - s->eco.minimum_s, s->required_s);
		CHECK(s->late_s == 0, "%s section %zu: late %.17g s", way, i, s->late_s);
	}
	CHECK(c.npasses == 5, "%s: five passes checked", way);
	for (size_t k = 0; k < c.npasses; k++) {
		const struct ts_tt_pass_check *p = &c.passes[k];
		CHECK(!isnan(p->scheduled_s) && p->scheduled_s >= p->earliest_s && p->late_s == 0,
		      "%s: %s scheduled %.3f, earliest %.3f, late %.3f", way, p->name, p->scheduled_s,
		      p->earliest_s, p->late_s);
		/* earliest = scheduled departure + the minimum-time run's tau */
		double tau = res.passes[k].time_s - res.stops[p->section].departure_s;
		CHECK_NEAR(p->earliest_s, tt->stops[p->section].depart_s + tau, 1e-6, 0,
			   "earliest pass = departure + tau");
	}
	/* the recorded course dwells as the clock times say: its times from
	 * the start at 28800 s are the check's clock times, stops and passes */
	CHECK(c.driven.nstops == 5 && c.driven.npasses == 5, "%s: the recorded course", way);
	for (size_t k = 1; k < 5 && c.driven.nstops == 5; k++) {
		CHECK_NEAR(28800 + c.driven.stops[k].arrival_s, c.driven_arrival_s[k], 1e-6, 0,
			   "recorded arrival on the clock");
		if (k < 4)
			CHECK_NEAR(28800 + c.driven.stops[k].departure_s, c.driven_departure_s[k], 1e-6,
				   0, "recorded departure on the clock");
	}
	for (size_t k = 0; k < 5 && c.driven.npasses == 5 && c.npasses == 5; k++)
		CHECK_NEAR(28800 + c.driven.passes[k].time_s, c.passes[k].driven_s, 1e-6, 0,
			   "recorded pass on the clock");
	/* driven for the least energy: no drive is faster anywhere than the
	 * minimum-time run (its speed is the highest the limits, the effort
	 * and the braking curves allow at every place), so each pass comes no
	 * earlier than the earliest and no faster; the eco drive leaves on time
	 * and is never late at a stop */
	if (!rev) {
		ts_timetable_check_release(&c);
		co.eco = 1;
		co.record = 0;
		if (ts_timetable_check(sim, tt, sv, train, &co, &c, &e)) {
			CHECK(0, "%s: eco check: %s", way, e.msg);
			goto out;
		}
		for (size_t i = 0; i < c.nsections; i++)
			CHECK(c.sections[i].late_s == 0 && c.sections[i].eco.eco_s <=
					c.sections[i].allowed_s + 1e-9,
			      "%s eco section %zu: %.3f s of %.3f allowed", way, i,
			      c.sections[i].eco.eco_s, c.sections[i].allowed_s);
		for (size_t k = 0; k < c.npasses; k++) {
			const struct ts_tt_pass_check *p = &c.passes[k];
			CHECK(p->driven_s >= p->earliest_s - 1e-6 &&
				      p->driven_speed_mps <= p->minimum_speed_mps + 1e-6,
			      "%s eco: %s at %.3f s, %.3f m/s; the minimum-time run at %.3f s, %.3f m/s",
			      way, p->name, p->driven_s, p->driven_speed_mps, p->earliest_s,
			      p->minimum_speed_mps);
			printf("# eco %s: driven %.1f s, %.2f m/s; scheduled %.0f s, earliest %.1f s\n",
			       p->name, p->driven_s, p->driven_speed_mps, p->scheduled_s, p->earliest_s);
		}
	}
out:
	ts_timetable_check_release(&c);
	ts_sim_result_release(&res);
	ts_timetable_free(tt);
	ts_sim_free(sim);
	ts_route_free(sv);
	ts_route_free(r);
}

static void build_ostsachsen(const struct ts_train *train)
{
	struct ts_route *r = load("routes/ostsachsen_stations.yaml");
	if (!r)
		return;
	/* the ten stops of the file: km 0.0, 11.4, 21.5, 37.4, 50.3, 60.0, 67.2,
	 * 80.1, 92.5, 101.8 (indices 0 to 9); forward serve 0, 2, 4, 6, 9 */
	static const size_t fi[5] = {0, 2, 4, 6, 9};
	static const char *const fn[5] = {"km 0.0", "km 21.5", "km 50.3", "km 67.2", "km 101.8"};
	static const char *const fp[5] = {"km 11.4", "km 37.4", "km 60.0", "km 80.1", "km 92.5"};
	build_one(r, 0, fi, fn, fp, train);
	/* reversed the stops run km 101.8 (0), 92.5, 80.1, 67.2 (3), 60.0,
	 * 50.3 (5), 37.4, 21.5 (7), 11.4, 0.0 (9): serve 0, 3, 5, 7, 9 */
	static const size_t ri[5] = {0, 3, 5, 7, 9};
	static const char *const rn[5] = {"km 101.8", "km 67.2", "km 50.3", "km 21.5", "km 0.0"};
	static const char *const rp[5] = {"km 92.5", "km 80.1", "km 60.0", "km 37.4", "km 11.4"};
	build_one(r, 1, ri, rn, rp, train);
	ts_route_free(r);
}

/* ---- 5. clock times and supplements ---- */

static void clocks(void)
{
	static const struct {
		const char *s;
		double want;
	} cases[] = {
		{"24:10:00", 87000},     /* 24 * 3600 + 10 * 60 = 86400 + 600 */
		{"00:10:00+1", 87000},   /* 1 * 86400 + 600 */
		{"08:15", 29700},        /* 8 * 3600 + 15 * 60 = 28800 + 900 */
		{"08:15:30", 29730},     /* 29700 + 30 */
		{"00:00:00", 0},
		{"47:59:59", 172799},    /* 47 * 3600 + 59 * 60 + 59 = 169200 + 3540 + 59 */
		{"08:15+1", 116100},     /* 86400 + 29700 */
		{"23:59:59+6", 604799},  /* 6 * 86400 + 86399: the last day offset allowed */
		{"12:00:00+0", 43200},   /* 12 * 3600, +0 the same day */
		{"8h00", -1},            /* not hh:mm */
		{"00:10:00+", -1},       /* a day offset without its digit */
		{"00:10:00+12", -1},     /* two digits: days 0 to 6 only */
		{"00:10:00+7", -1},      /* 7 > 6 */
		{"48:00:00", -1},        /* hours to 47 */
		{"07:60", -1},           /* minutes to 59 */
		{"07:30:60", -1},        /* seconds to 59 */
		{"", -1},
		{"-1:00", -1},
		{"08:15:30:00", -1},
		{"08:15x", -1},
		/* sscanf's %d takes a sign or blanks: these once read as 08:15:01
		 * (a misplaced day offset taken for seconds), 08:01 and 08:15;
		 * fixed in src/timetable.c ts_clock_parse (fields digits alone) */
		{"08:15:+1", -1},
		{"08:+1", -1},
		{"08: 15", -1},
	};
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		double got = ts_clock_parse(cases[k].s);
		CHECK(got == cases[k].want, "ts_clock_parse(\"%s\") = %.17g, want %g", cases[k].s, got,
		      cases[k].want);
	}
	static const struct {
		double s;
		const char *want;
	} days[] = {
		{87000, "00:10:00+1"},      /* 87000 - 86400 = 600 s into day 1 */
		{29700, "08:15:00"},
		{0, "00:00:00"},
		{86399, "23:59:59"},
		{86399.6, "00:00:00+1"},    /* rounded to the second: 86400 */
		{176523, "01:02:03+2"},     /* 2 * 86400 + 3723, 3723 = 3600 + 120 + 3 */
		{NAN, ""},
	};
	for (size_t k = 0; k < sizeof days / sizeof days[0]; k++) {
		char buf[32] = "x";
		ts_clock_day(buf, sizeof buf, days[k].s);
		CHECK_STR(buf, days[k].want, "ts_clock_day");
		/* what it writes reads back (to the second) */
		if (!isnan(days[k].s))
			CHECK(ts_clock_parse(buf) == round(days[k].s), "ts_clock_day(%g) = '%s' reads back",
			      days[k].s, buf);
	}
	static const struct {
		const char *s;
		int st;
		double p, q; /* %, s per 100 km */
	} sup[] = {
		{"5 %", 0, 5, 0},
		{"5%", 0, 5, 0},
		{"3 min/100km", 0, 0, 180},            /* 3 * 60 */
		{"3 min/100 km", 0, 0, 180},
		{"5 % + 1 min/100km", 0, 5, 60},
		{"1 min/100km + 5 %", 0, 5, 60},
		{"5%+3min/100km", 0, 5, 180},          /* as the build's --help writes it */
		{"0 %", 0, 0, 0},
		{"2.5 %", 0, 2.5, 0},
		{"5 s", -1, 0, 0},
		{"5 % + 5 %", -1, 0, 0},
		{"1 min/100km + 2 min/100km", -1, 0, 0},
		{"", -1, 0, 0},
		{"-5 %", -1, 0, 0},
		{"5 % +", -1, 0, 0},
		{"+ 5 %", -1, 0, 0},
		{"5 % + 1 min/100km + 2 %", -1, 0, 0},
	};
	for (size_t k = 0; k < sizeof sup / sizeof sup[0]; k++) {
		double p = -7, q = -7;
		int st = ts_supplement_parse(sup[k].s, &p, &q);
		CHECK(st == sup[k].st, "ts_supplement_parse(\"%s\") = %d, want %d", sup[k].s, st,
		      sup[k].st);
		if (!st && !sup[k].st)
			CHECK(p == sup[k].p && q == sup[k].q, "\"%s\": %g %% and %g s/100km, want %g, %g",
			      sup[k].s, p, q, sup[k].p, sup[k].q);
	}
}

/* ---- 6. the route a timetable runs ---- */

/* A timetable over the demo line (absolute route path) with @body after
 * the header into the scratch file @name; loaded into *@t */
static int tt_file(const char *name, const char *header, const char *body, char *path,
		   size_t n, struct ts_timetable **t)
{
	static char text[PATH_MAX + 2048];
	snprintf(text, sizeof text, "name: test\ntrain: db_425\nroute: %s/routes/demo.yaml\n%s%s",
		 cwd, header, body);
	*t = NULL;
	if (write_file(name, text, path, n))
		return -1;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_timetable_load(path, t, &e) == TS_OK, "%s: %s", path, e.msg);
	return *t ? 0 : -1;
}

static void tt_routes(void)
{
	struct ts_route *demo = load("routes/demo.yaml");
	if (!demo)
		return;
	char path[256], want[512];
	struct ts_timetable *t;
	struct ts_route *out;
	struct ts_err e;
	/* from Delta to Alpha without a direction, passing Charlie: the stops
	 * in the route's reverse order (lines 5 to 8 of the file) */
	static const char rev_body[] =
		"stops:\n"
		"  - {name: Delta, depart: \"08:00:00\"}\n"
		"  - {name: Charlie, pass: \"08:09:00\"}\n"
		"  - {name: Bravo, arrive: \"08:20:00\", depart: \"08:21:00\"}\n"
		"  - {name: Alpha, arrive: \"08:32:00\"}\n";
	if (!tt_file("rev.yaml", "", rev_body, path, sizeof path, &t)) {
		ts_err_init(&e);
		enum ts_status st = ts_timetable_route(t, demo, 0, &out, &e);
		CHECK(st == TS_OK, "reverse order: %s", e.msg);
		CHECK(t->reverse_from_order == 1, "the order of the stops runs it reversed");
		/* reversed: Delta 0, Bravo 42000 - 14600 = 27400, Alpha 42000;
		 * Charlie passed at 42000 - 27900 = 14100 */
		static const struct want_stop s[] = {{"Delta", 0, 0}, {"Bravo", 27400, 60},
						     {"Alpha", 42000, 0}};
		static const struct want_stop p[] = {{"Charlie", 14100, 0}};
		if (!st) {
			CHECK(out->reversed == 1, "the route run reversed");
			stops_are(out, s, 3, p, 1, "timetable in reverse order");
			CHECK(t->npasses == 1 && t->passes[0].route_pass == 0 && t->passes[0].after == 0,
			      "its pass is the served route's pass 0, after stop 0");
			CHECK(t->stops[1].route_stop == 1 && t->stops[2].route_stop == 2,
			      "the timetable's stops bound in order");
			/* 08:09:00 = 8 * 3600 + 9 * 60 = 29340 */
			CHECK(t->passes[0].pass_s == 29340, "the passing time 08:09:00 = 29340 s");
		}
		ts_route_free(out);
		ts_timetable_free(t);
	}
	/* the same with --reverse (the argument): reversed, not from the order */
	if (!tt_file("rev2.yaml", "", rev_body, path, sizeof path, &t)) {
		ts_err_init(&e);
		CHECK(ts_timetable_route(t, demo, 1, &out, &e) == TS_OK && out->reversed == 1 &&
			      t->reverse_from_order == 0,
		      "--reverse runs it reversed, not by the order (%s)", e.msg);
		ts_route_free(out);
		ts_timetable_free(t);
	}
	/* direction: forward with the stops reversed: an error at Charlie,
	 * line 7 (the header's four lines, stops:, Delta), column 12 (after
	 * "  - {name: ") */
	if (!tt_file("fwd.yaml", "direction: forward\n", rev_body, path, sizeof path, &t)) {
		ts_err_init(&e);
		out = (struct ts_route *)1;
		enum ts_status st = ts_timetable_route(t, demo, 0, &out, &e);
		snprintf(want, sizeof want, "%s:7:12: stop 'Charlie' is out of order", path);
		CHECK(st == TS_ERR_INPUT && out == NULL && !strncmp(e.msg, want, strlen(want)),
		      "direction forward, stops reversed: '%s', want it to begin '%s'", e.msg, want);
		CHECK(t->reverse_from_order == 0, "a given direction is not overridden");
		ts_timetable_free(t);
	}
	/* a stop the route has not: its file, line 6 (header three lines,
	 * stops:, Alpha) and column 12 */
	static const char unk_body[] =
		"stops:\n"
		"  - {name: Alpha, depart: \"08:00:00\"}\n"
		"  - {name: Echo, arrive: \"08:10:00\", depart: \"08:11:00\"}\n"
		"  - {name: Delta, arrive: \"08:32:00\"}\n";
	if (!tt_file("unknown.yaml", "", unk_body, path, sizeof path, &t)) {
		ts_err_init(&e);
		out = (struct ts_route *)1;
		enum ts_status st = ts_timetable_route(t, demo, 0, &out, &e);
		snprintf(want, sizeof want, "%s:6:12: unknown stop 'Echo' on route", path);
		CHECK(st == TS_ERR_INPUT && out == NULL && !strncmp(e.msg, want, strlen(want)),
		      "unknown stop: '%s', want it to begin '%s'", e.msg, want);
		ts_timetable_free(t);
	}
	/* a passed stop misspelt: line 6, column 12, with the near name */
	static const char unk_pass[] =
		"stops:\n"
		"  - {name: Alpha, depart: \"08:00:00\"}\n"
		"  - {name: Bravoo, pass: \"08:09:00\"}\n"
		"  - {name: Delta, arrive: \"08:32:00\"}\n";
	if (!tt_file("unknown_pass.yaml", "", unk_pass, path, sizeof path, &t)) {
		ts_err_init(&e);
		out = (struct ts_route *)1;
		enum ts_status st = ts_timetable_route(t, demo, 0, &out, &e);
		snprintf(want, sizeof want, "%s:6:12: unknown stop 'Bravoo' on route", path);
		CHECK(st == TS_ERR_INPUT && out == NULL && !strncmp(e.msg, want, strlen(want)) &&
			      strstr(e.msg, "did you mean 'Bravo'"),
		      "unknown pass: '%s', want it to begin '%s'", e.msg, want);
		ts_timetable_free(t);
	}
	/* forward, serving Charlie and passing Bravo (the route's own order):
	 * stops Alpha, Charlie, Delta; the pass the served route's 0 */
	static const char fwd_body[] =
		"stops:\n"
		"  - {name: Alpha, depart: \"08:00:00\"}\n"
		"  - {name: Bravo, pass: \"08:09:00\"}\n"
		"  - {name: Charlie, arrive: \"08:18:00\", dwell: 45 s}\n"
		"  - {name: Delta, arrive: \"08:27:00\"}\n";
	if (!tt_file("fwd_pass.yaml", "", fwd_body, path, sizeof path, &t)) {
		ts_err_init(&e);
		enum ts_status st = ts_timetable_route(t, demo, 0, &out, &e);
		static const struct want_stop s[] = {{"Alpha", 0, 0}, {"Charlie", 27900, 45},
						     {"Delta", 42000, 0}};
		static const struct want_stop p[] = {{"Bravo", 14600, 0}};
		CHECK(st == TS_OK && t->reverse_from_order == 0, "forward with a pass: %s", e.msg);
		if (!st) {
			CHECK(out->reversed == 0, "run its own way");
			stops_are(out, s, 3, p, 1, "forward timetable passing Bravo");
			CHECK(t->passes[0].route_pass == 0, "Bravo the served route's pass 0");
			/* 08:18:00 + 45 s = 29880 + 45 = 29925 */
			CHECK(t->stops[1].depart_s == 29925, "Charlie left at 08:18:45 = 29925 s");
		}
		ts_route_free(out);
		ts_timetable_free(t);
	}
	ts_route_free(demo);
}

int main(void)
{
	check_traps();
	snprintf(tmpdir, sizeof tmpdir, "/tmp/ts_serve_XXXXXX");
	if (!mkdtemp(tmpdir) || !getcwd(cwd, sizeof cwd)) {
		CHECK(0, "mkdtemp or getcwd");
		return check_done("serve");
	}
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *train = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(stock && !ts_train_build(stock, "db_425", &train, &e), "db_425: %s", e.msg);
	serve_demo();
	clocks();
	tt_routes();
	if (train) {
		same_sections(train);
		pass_times(train);
		build_ostsachsen(train);
	}
	if (stock)
		failed_passes(stock);
	ts_train_free(train);
	ts_stock_free(stock);
	static const char *const files[] = {"demo_extra.yaml", "rev.yaml", "rev2.yaml", "fwd.yaml",
					    "unknown.yaml", "unknown_pass.yaml", "fwd_pass.yaml"};
	for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
		char p[256];
		snprintf(p, sizeof p, "%s/%s", tmpdir, files[k]);
		unlink(p);
	}
	rmdir(tmpdir);
	return check_done("serve");
}
