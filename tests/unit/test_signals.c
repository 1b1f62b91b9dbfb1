/* test_signals.c - main signals and blocking-time figures in route files:
 * read per direction with the route's defaults and each signal's overrides,
 * mirrored by ts_route_reverse, kept by ts_route_serve, and every bad input
 * refused with its exact file:line:col message.  Values are exact: rtol 0. */
#include "check.h"

#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "trainsim/route.h"

static char tmpdir[64];

static struct ts_route *load(const char *path)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_load(path, &r, &e) == TS_OK, "%s: %s", path, e.msg);
	return r;
}

/* What a signal should hold; positions in m, times in s. */
struct want_sig {
	const char *name;
	double at_m, distant_m, sighting_m, overlap_m, setup_s, reaction_s, release_s;
	int line, col;
};

static void check_sigs(const struct ts_signal *got, size_t n, const struct want_sig *want,
		       size_t nwant, const char *what)
{
	CHECK(n == nwant, "%s: %zu signals, want %zu", what, n, nwant);
	CHECK((n == 0) == (got == NULL), "%s: array NULL exactly when there are none", what);
	for (size_t i = 0; i < n && i < nwant; i++) {
		const struct ts_signal *s = &got[i];
		const struct want_sig *w = &want[i];
		char tag[128];
		snprintf(tag, sizeof tag, "%s [%zu] %s", what, i, w->name);
		CHECK_STR(s->name, w->name, tag);
		/* every figure is a whole number of m or s (or 0.5 min = 30 s), so
		 * the reading and L - (L - x) are exact */
		CHECK_NEAR(s->at_m, w->at_m, 0, 0, tag);
		CHECK_NEAR(s->distant_m, w->distant_m, 0, 0, tag);
		CHECK_NEAR(s->sighting_m, w->sighting_m, 0, 0, tag);
		CHECK_NEAR(s->overlap_m, w->overlap_m, 0, 0, tag);
		CHECK_NEAR(s->setup_s, w->setup_s, 0, 0, tag);
		CHECK_NEAR(s->reaction_s, w->reaction_s, 0, 0, tag);
		CHECK_NEAR(s->release_s, w->release_s, 0, 0, tag);
		CHECK(s->line == w->line && s->col == w->col, "%s: at line %d col %d, want %d:%d",
		      tag, s->line, s->col, w->line, w->col);
	}
	for (size_t i = 1; i < n; i++)
		CHECK(got[i].at_m > got[i - 1].at_m, "%s: ascending at [%zu]", what, i);
}

/* tests/fixtures/route_signal_ok.yaml, read off its lines 19 to 24: the
 * route's blocking (sighting 150 m, overlap 50 m, setup 6 s, reaction 9 s,
 * release 3 s) for what a signal does not give; `at` values in column 10. */
static const struct want_sig ok_up[] = {
	{"A", 3000, 1000, 150, 50, 6, 9, 3, 19, 10},
	{"B", 4500, 1000, 150, 100, 6, 9, 3, 21, 10},  /* overlap: 100 m, its own */
	{"D", 9000, 0, 150, 50, 6, 9, 3, 23, 10},      /* no distant: 0 */
};
static const struct want_sig ok_down[] = {
	{"C", 4000, 1000, 150, 50, 6, 9, 3, 20, 10},
	/* its own sighting 200 m, setup 0.5 min = 30 s, reaction 12 s, release 0 s */
	{"A", 7500, 2000, 200, 50, 30, 12, 0, 22, 10},
};
/* The same reversed, L = 10 km: at -> 10000 - at, in reverse order; the
 * down signals are the ones met, distances and times kept. */
static const struct want_sig rev_up[] = {
	{"A", 2500, 2000, 200, 50, 30, 12, 0, 22, 10}, /* 10000 - 7500 */
	{"C", 6000, 1000, 150, 50, 6, 9, 3, 20, 10},   /* 10000 - 4000 */
};
static const struct want_sig rev_down[] = {
	{"D", 1000, 0, 150, 50, 6, 9, 3, 23, 10},      /* 10000 - 9000 */
	{"B", 5500, 1000, 150, 100, 6, 9, 3, 21, 10},  /* 10000 - 4500 */
	{"A", 7000, 1000, 150, 50, 6, 9, 3, 19, 10},   /* 10000 - 3000 */
};

#define N(a) (sizeof(a) / sizeof(a)[0])

static void test_read_reverse_serve(void)
{
	struct ts_route *r = load("tests/fixtures/route_signal_ok.yaml");
	if (!r)
		return;
	check_sigs(r->signals, r->nsignals, ok_up, N(ok_up), "read, up");
	check_sigs(r->signals_other, r->nsignals_other, ok_down, N(ok_down), "read, down");

	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rev = NULL, *back = NULL, *part = NULL, *rpart = NULL;
	CHECK(ts_route_reverse(r, &rev, &e) == TS_OK, "reverse: %s", e.msg);
	if (rev) {
		check_sigs(rev->signals, rev->nsignals, rev_up, N(rev_up), "reversed, up");
		check_sigs(rev->signals_other, rev->nsignals_other, rev_down, N(rev_down),
			   "reversed, down");
		CHECK(ts_route_reverse(rev, &back, &e) == TS_OK, "reverse twice: %s", e.msg);
	}
	if (back) {
		check_sigs(back->signals, back->nsignals, ok_up, N(ok_up), "reversed twice, up");
		check_sigs(back->signals_other, back->nsignals_other, ok_down, N(ok_down),
			   "reversed twice, down");
	}

	/* route_ok's stops A 0, B 5, C 10 km: from A to C passing B, and the
	 * reversed route from C to B */
	const unsigned char serve[3] = {1, 0, 1};
	CHECK(ts_route_serve(r, 0, 2, serve, &part, &e) == TS_OK, "serve: %s", e.msg);
	if (part) {
		CHECK(part->npasses == 1, "serve passes B: %zu passes", part->npasses);
		CHECK(part->signals != r->signals && part->signals_other != r->signals_other,
		      "served route owns copies of the signals");
		check_sigs(part->signals, part->nsignals, ok_up, N(ok_up), "served, up");
		check_sigs(part->signals_other, part->nsignals_other, ok_down, N(ok_down),
			   "served, down");
	}
	if (rev)
		CHECK(ts_route_serve(rev, 0, 1, NULL, &rpart, &e) == TS_OK, "serve reversed: %s",
		      e.msg);
	if (rpart) {
		check_sigs(rpart->signals, rpart->nsignals, rev_up, N(rev_up), "reversed served, up");
		check_sigs(rpart->signals_other, rpart->nsignals_other, rev_down, N(rev_down),
			   "reversed served, down");
	}
	ts_route_free(rpart);
	ts_route_free(part);
	ts_route_free(back);
	ts_route_free(rev);
	ts_route_free(r);
}

static int write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "wb");
	CHECK(f != NULL, "cannot write %s", path);
	if (!f)
		return 0;
	fputs(text, f);
	fclose(f);
	return 1;
}

static const char head[] = "name: T\n"
			   "gradients: [{from: 0 km, gradient: 0 permille}]\n"
			   "speed_limits: [{from: 0 km, limit: 100 km/h}]\n"
			   "stops: [{at: 0 km, name: A}, {at: 10 km, name: B}]\n";

/* No signals, blocking without signals, signals without blocking (every
 * figure 0), only down signals, the route's ends, an empty list. */
static void test_optional(void)
{
	struct ts_route *r = load("tests/fixtures/route_ok.yaml");
	if (r)
		CHECK(r->nsignals == 0 && !r->signals && r->nsignals_other == 0 &&
		      !r->signals_other, "a route without signals has none");
	ts_route_free(r);

	char path[128], text[2048];
	snprintf(path, sizeof path, "%s/sig.yaml", tmpdir);
	snprintf(text, sizeof text, "%sblocking: {sighting: 150 m, release: 3 s}\n", head);
	if (write_file(path, text) && (r = load(path)))
		CHECK(r->nsignals == 0 && !r->signals && r->nsignals_other == 0 &&
		      !r->signals_other, "blocking without signals: none");
	ts_route_free(r);

	/* lines 5 and 6; at in column 10; no blocking: every figure 0.  At 0 km
	 * with no distant, and at 10 km (the length) facing down with a
	 * distant of 0: both ends are inside. */
	snprintf(text, sizeof text, "%ssignals:\n  - {at: 0 km, name: S}\n"
		 "  - {at: 10 km, name: T, direction: down, distant: 0 m}\n", head);
	static const struct want_sig up0[] = {{"S", 0, 0, 0, 0, 0, 0, 0, 6, 10}};
	static const struct want_sig down0[] = {{"T", 10000, 0, 0, 0, 0, 0, 0, 7, 10}};
	if (write_file(path, text) && (r = load(path))) {
		check_sigs(r->signals, r->nsignals, up0, 1, "no blocking, up");
		check_sigs(r->signals_other, r->nsignals_other, down0, 1, "no blocking, down");
	}
	ts_route_free(r);

	/* an up signal at 1 km with its distant 1 km before it stands at 0 km,
	 * a down one at 9 km with 1 km at 10 km: both allowed */
	snprintf(text, sizeof text, "%ssignals:\n  - {at: 1 km, name: S, distant: 1 km}\n"
		 "  - {at: 9 km, name: S, direction: down, distant: 1000 m}\n", head);
	if (write_file(path, text) && (r = load(path)))
		CHECK(r->nsignals == 1 && r->nsignals_other == 1, "distant signals at the ends");
	ts_route_free(r);

	snprintf(text, sizeof text, "%ssignals: []\n", head);
	if (write_file(path, text) && (r = load(path)))
		CHECK(r->nsignals == 0 && !r->signals && r->nsignals_other == 0,
		      "an empty list: none");
	ts_route_free(r);
	remove(path);
}

/* 20000 signals every 0.5 m from 0.5 m (20000 x 0.5 m = 10 km, the
 * route's length; written in mm to stay exact), the last repeating the
 * first's name: found without comparing every pair (tests/run.sh bounds the
 * time) and named at the repeat. */
static void test_many(void)
{
	enum { NSIG = 20000 };
	size_t cap = sizeof head + (size_t)NSIG * 48 + 64;
	char *text = malloc(cap);
	CHECK(text != NULL, "malloc");
	if (!text)
		return;
	size_t len = (size_t)snprintf(text, cap, "%ssignals:\n", head);
	for (int i = 0; i < NSIG; i++)
		len += (size_t)snprintf(text + len, cap - len, "  - {at: %d mm, name: s%d}\n",
					(i + 1) * 500, i == NSIG - 1 ? 0 : i);
	char path[128];
	snprintf(path, sizeof path, "%s/many.yaml", tmpdir);
	int ok = write_file(path, text);
	free(text);
	if (!ok)
		return;
	struct ts_route *r = (struct ts_route *)1;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_load(path, &r, &e) == TS_ERR_INPUT && r == NULL, "20000 signals, a repeat");
	/* line 4 + 1 + 20000: the last; "  - {at: 10000000 mm, name: " is 28
	 * characters, so the name starts in column 29 */
	char want[512];
	snprintf(want, sizeof want, "%s:%d:29: signal name 's0' is given twice for direction up "
		 "(first at line 6; expected each signal of a direction to have its own name)",
		 path, 4 + 1 + NSIG);
	CHECK_STR(e.msg, want, "20000 signals, a repeat");
	remove(path);
}

/* routes/demo.yaml: the layout its comment states, read off its lines:
 * 19 up and 19 down signals, an exit signal 0.1 km beyond each stop the
 * direction leaves, an entry signal 0.5 km before each it arrives at, the
 * route's blocking figures for all; reversed, the down ones lead. */
static void test_demo(void)
{
	struct ts_route *r = load("routes/demo.yaml"), *rev = NULL;
	if (!r)
		return;
	CHECK(r->nsignals == 19 && r->nsignals_other == 19, "demo: 19 + 19 signals, got %zu + %zu",
	      r->nsignals, r->nsignals_other);
	if (r->nsignals == 19 && r->nsignals_other == 19) {
		static const struct want_sig up[] = {
			/* the first: 0.1 km beyond Alpha (0 km), no distant */
			{"Alpha exit", 100, 0, 150, 50, 6, 9, 3, 0, 0},
			/* 14.6 - 0.5 km, 14.6 + 0.1 km */
			{"Bravo entry", 14100, 1000, 150, 50, 6, 9, 3, 0, 0},
			{"Bravo exit", 14700, 1000, 150, 50, 6, 9, 3, 0, 0},
			/* 42 - 0.5 km, the last */
			{"Delta entry", 41500, 1000, 150, 50, 6, 9, 3, 0, 0},
		};
		const struct ts_signal *u = r->signals, *d = r->signals_other;
		const struct ts_signal got_up[] = {u[0], u[6], u[7], u[18]};
		struct want_sig w[4];
		for (int k = 0; k < 4; k++) {
			w[k] = up[k];
			w[k].line = got_up[k].line; /* placed: checked below */
			w[k].col = got_up[k].col;
		}
		check_sigs(got_up, 4, w, 4, "demo, up");
		for (size_t i = 0; i < 19; i++)
			CHECK(u[i].line > 50 && u[i].col == 10, "demo up [%zu] placed at its at: %d:%d",
			      i, u[i].line, u[i].col);
		/* down: the first at 0.5 km (Alpha entry, 0 + 0.5), the last at
		 * 41.9 km (Delta exit, 42 - 0.1, no distant: 41.9 + 1 > 42) */
		CHECK_STR(d[0].name, "Alpha entry", "demo down first");
		CHECK_NEAR(d[0].at_m, 500, 0, 0, "Alpha entry (down) at 0.5 km");
		CHECK_NEAR(d[0].distant_m, 1000, 0, 0, "its distant 1000 m");
		CHECK_STR(d[18].name, "Delta exit", "demo down last");
		CHECK_NEAR(d[18].at_m, 41900, 0, 0, "Delta exit (down) at 41.9 km");
		CHECK_NEAR(d[18].distant_m, 0, 0, 0, "Delta exit (down): no distant");
		for (size_t i = 1; i < 19; i++) {
			/* the stated spacing: 0.6 km through a station (exit - entry),
			 * 2.1 to 2.9 km between; 1e-9 m covers the decimal km */
			double gu = u[i].at_m - u[i - 1].at_m, gd = d[i].at_m - d[i - 1].at_m;
			CHECK((fabs(gu - 600) < 1e-9 || (gu > 2100 - 1e-9 && gu < 2900 + 1e-9)),
			      "demo up gap %zu: %g m", i, gu);
			CHECK((fabs(gd - 600) < 1e-9 || (gd > 2100 - 1e-9 && gd < 2900 + 1e-9)),
			      "demo down gap %zu: %g m", i, gd);
		}
	}
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_reverse(r, &rev, &e) == TS_OK, "reverse the demo: %s", e.msg);
	if (rev && rev->nsignals == 19) {
		/* Delta exit (down) at 41.9 km is 42 - 41.9 = 0.1 km from the
		 * reversed start; "41.9 km" is read as a rounded double, so the
		 * mirror is within 1e-9 m of 100 m */
		CHECK_STR(rev->signals[0].name, "Delta exit", "reversed demo: the first signal");
		CHECK_NEAR(rev->signals[0].at_m, 100, 1e-9, 0, "reversed demo: at 0.1 km");
		CHECK_STR(rev->signals_other[18].name, "Alpha exit", "reversed demo: the other's last");
		CHECK_NEAR(rev->signals_other[18].at_m, 41900, 1e-9, 0, "42 - 0.1 km");
	}
	ts_route_free(rev);
	ts_route_free(r);
}

/* Each bad fixture (the golden cases route_signal_* run the same files
 * through the CLI): status, *out NULL, the exact message. */
static const struct {
	const char *path, *msg;
} bad[] = {
	{"tests/fixtures/route_signal_order.yaml",
	 "tests/fixtures/route_signal_order.yaml:20:10: signal 'B' at 3.0 km comes before the "
	 "previous signal 'A' at 4.5 km of direction up (expected the signals of a direction in "
	 "ascending order of 'at')"},
	{"tests/fixtures/route_signal_order_down.yaml",
	 "tests/fixtures/route_signal_order_down.yaml:21:10: signal 'Y' at 5 km comes before the "
	 "previous signal 'X' at 6 km of direction down (expected the signals of a direction in "
	 "ascending order of 'at')"},
	{"tests/fixtures/route_signal_same_place.yaml",
	 "tests/fixtures/route_signal_same_place.yaml:20:10: signal 'B' at 3000 m stands at the "
	 "same place as signal 'A' of direction up (expected one main signal per place and "
	 "direction)"},
	/* 0.5 km - 1 km = -0.5 km */
	{"tests/fixtures/route_signal_distant_start.yaml",
	 "tests/fixtures/route_signal_distant_start.yaml:19:36: the distant signal of 'A' at "
	 "0.5 km would stand at -0.500 km, before the start of the route (expected a distant of "
	 "at most 0.500 km)"},
	/* 9.5 km + 1 km = 10.5 km; at most 10 - 9.5 = 0.5 km */
	{"tests/fixtures/route_signal_distant_end.yaml",
	 "tests/fixtures/route_signal_distant_end.yaml:19:53: the distant signal of 'A' "
	 "(direction down) at 9.5 km would stand at 10.500 km, beyond the end of the route (a "
	 "down signal's distant stands at 'at' + distant; expected a distant of at most "
	 "0.500 km)"},
	{"tests/fixtures/route_signal_beyond_end.yaml",
	 "tests/fixtures/route_signal_beyond_end.yaml:19:10: signal 'A' at 10.5 km is beyond the "
	 "end of the route at 10.000 km (expected 0 to the route's length)"},
	{"tests/fixtures/route_signal_negative_at.yaml",
	 "tests/fixtures/route_signal_negative_at.yaml:19:10: at '-1 km' must be zero or more"},
	{"tests/fixtures/route_signal_negative_overlap.yaml",
	 "tests/fixtures/route_signal_negative_overlap.yaml:19:34: overlap '-10 m' must be zero "
	 "or more"},
	{"tests/fixtures/route_signal_negative_sighting.yaml",
	 "tests/fixtures/route_signal_negative_sighting.yaml:20:22: sighting '-150 m' must be "
	 "zero or more"},
	{"tests/fixtures/route_signal_negative_distant.yaml",
	 "tests/fixtures/route_signal_negative_distant.yaml:19:34: distant '-1 km' must be zero "
	 "or more"},
	{"tests/fixtures/route_signal_time_range.yaml",
	 "tests/fixtures/route_signal_time_range.yaml:19:35: reaction '2 h' is out of range "
	 "(expected 0 to 1 h)"},
	{"tests/fixtures/route_signal_time_negative.yaml",
	 "tests/fixtures/route_signal_time_negative.yaml:20:19: setup '-6 s' is out of range "
	 "(expected 0 to 1 h)"},
	{"tests/fixtures/route_signal_time_unit.yaml",
	 "tests/fixtures/route_signal_time_unit.yaml:19:34: release '3 m' is a length, not a "
	 "time (expected s, min or h)"},
	{"tests/fixtures/route_signal_duplicate_name.yaml",
	 "tests/fixtures/route_signal_duplicate_name.yaml:21:22: signal name 'A' is given twice "
	 "for direction up (first at line 19; expected each signal of a direction to have its "
	 "own name)"},
	{"tests/fixtures/route_signal_no_at.yaml",
	 "tests/fixtures/route_signal_no_at.yaml:19:5: signal has no 'at' (required)"},
	{"tests/fixtures/route_signal_no_name.yaml",
	 "tests/fixtures/route_signal_no_name.yaml:19:5: signal has no 'name' (required)"},
	{"tests/fixtures/route_signal_long_name.yaml",
	 "tests/fixtures/route_signal_long_name.yaml:19:22: name is longer than 63 characters"},
	{"tests/fixtures/route_signal_unknown_key.yaml",
	 "tests/fixtures/route_signal_unknown_key.yaml:19:25: unknown key 'distnat' in signal "
	 "(did you mean 'distant'?)"},
	{"tests/fixtures/route_signal_direction_typo.yaml",
	 "tests/fixtures/route_signal_direction_typo.yaml:19:36: direction 'dwn' is not up or "
	 "down (did you mean 'down'?)"},
	{"tests/fixtures/route_signal_direction_both.yaml",
	 "tests/fixtures/route_signal_direction_both.yaml:19:36: direction 'both' is not up or "
	 "down (up: the route's own direction of chainage, down: the reverse; a signal faces one "
	 "direction of travel)"},
	{"tests/fixtures/route_signal_not_list.yaml",
	 "tests/fixtures/route_signal_not_list.yaml:18:10: signals is a mapping; expected a list"},
	{"tests/fixtures/route_signal_blocking_not_map.yaml",
	 "tests/fixtures/route_signal_blocking_not_map.yaml:18:11: blocking is a list; expected "
	 "a mapping"},
	{"tests/fixtures/route_signal_blocking_unknown_key.yaml",
	 "tests/fixtures/route_signal_blocking_unknown_key.yaml:18:29: unknown key 'overlapp' in "
	 "blocking (did you mean 'overlap'?)"},
};

static void test_bad(void)
{
	for (size_t i = 0; i < N(bad); i++) {
		struct ts_route *r = (struct ts_route *)1;
		struct ts_err e;
		ts_err_init(&e);
		enum ts_status st = ts_route_load(bad[i].path, &r, &e);
		CHECK(st == TS_ERR_INPUT, "%s: status %d, want TS_ERR_INPUT", bad[i].path, st);
		CHECK(r == NULL, "%s: *out not NULL on failure", bad[i].path);
		CHECK_STR(e.msg, bad[i].msg, bad[i].path);
	}
}

int main(void)
{
	check_traps();
	snprintf(tmpdir, sizeof tmpdir, "/tmp/trainsim_test_signals_XXXXXX");
	if (!mkdtemp(tmpdir)) {
		CHECK(0, "mkdtemp failed");
		return check_done("test_signals");
	}
	test_read_reverse_serve();
	test_optional();
	test_many();
	test_demo();
	test_bad();
	rmdir(tmpdir);
	return check_done("test_signals");
}
