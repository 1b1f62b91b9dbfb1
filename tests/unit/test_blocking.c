/* test_blocking.c - blocking times (src/blocking.c) against the closed form
 * of a run at constant speed, headways from hand-made blocking times, a run
 * that stalls inside a block, the reversed demo line against its
 * hand-mirrored copy, and the timing of places at and beyond the stops. */
#include "check.h"

#include <stdlib.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static char tmpdir[64];

/* One run timed for the blocking times of its route. */
struct brun {
	struct ts_route *route;
	struct ts_stock *stock;
	struct ts_train *train;
	struct ts_sim *sim;
	double *pts;
	struct ts_sim_result res;
	struct ts_blocking blk;
	enum ts_status st;        /* of the run */
	enum ts_status bst;       /* of ts_blocking_times */
	struct ts_err e;
};

static void brun_done(struct brun *u)
{
	ts_blocking_release(&u->blk);
	ts_sim_result_release(&u->res);
	ts_sim_free(u->sim);
	free(u->pts);
	ts_train_free(u->train);
	ts_stock_free(u->stock);
	ts_route_free(u->route);
	memset(u, 0, sizeof *u);
}

/* Runs @spec over @route (taken over: freed by brun_done) timed at the
 * places of ts_blocking_points, then the blocking times, also of a run
 * that failed (its partial result); returns the run's status. */
static enum ts_status brun_start(struct brun *u, struct ts_route *route, const char *stock,
				 const char *spec, struct ts_sim_opts o)
{
	memset(u, 0, sizeof *u);
	ts_err_init(&u->e);
	u->route = route;
	u->bst = TS_ERR_INPUT;
	if (!route) {
		CHECK(0, "no route for %s", spec);
		return u->st = TS_ERR_INPUT;
	}
	u->stock = ts_stock_open(stock);
	if ((u->st = ts_train_build(u->stock, spec, &u->train, &u->e))) {
		CHECK(0, "%s: %s", spec, u->e.msg);
		return u->st;
	}
	size_t n = ts_blocking_points(route, u->train->length_m, NULL);
	u->pts = malloc((n ? n : 1) * sizeof *u->pts);
	ts_blocking_points(route, u->train->length_m, u->pts);
	o.timing_m = u->pts;
	o.ntiming = n;
	if ((u->st = ts_sim_new(route, u->train, &o, &u->sim, &u->e))) {
		CHECK(0, "%s: %s", spec, u->e.msg);
		return u->st;
	}
	u->st = ts_sim_run(u->sim, &u->res, &u->e);
	struct ts_err be;
	ts_err_init(&be);
	u->bst = ts_blocking_times(route, u->train->length_m, &u->res, &u->blk, &be);
	CHECK(u->bst == TS_OK, "%s: blocking times: %s", spec, be.msg);
	return u->st;
}

static struct ts_route *load(const char *path)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_load(path, &r, &e) == TS_OK, "%s: %s", path, e.msg);
	return r;
}

static struct ts_route *load_text(const char *name, const char *text)
{
	char path[128];
	snprintf(path, sizeof path, "%s/%s", tmpdir, name);
	FILE *f = fopen(path, "wb");
	CHECK(f != NULL, "cannot write %s", path);
	if (!f)
		return NULL;
	fputs(text, f);
	fclose(f);
	struct ts_route *r = load(path);
	unlink(path);
	return r;
}

/* The block of @b whose entry signal is @entry, or NULL. */
static const struct ts_block *block_at(const struct ts_blocking *b, size_t entry)
{
	for (size_t i = 0; i < b->nblocks; i++)
		if (b->blocks[i].entry == entry)
			return &b->blocks[i];
	return NULL;
}

/* 1. A level route at one limit of 100 km/h, entered at 100 km/h and run
 * through the last stop (entry_speed_mps, open_end): the train holds
 * v = 100/3.6 m/s the whole way, so the head is at x at t = x/v (the first
 * stop at 0 at t = 0), and each block's times are closed forms. */
static const char *const level_route =
	"name: Level 10 km\n"
	"length: 10 km\n"
	"gradients:\n"
	"  - {from: 0 km, gradient: 0 permille}\n"
	"speed_limits:\n"
	"  - {from: 0 km, limit: 100 km/h}\n"
	"stops:\n"
	"  - {at: 0 km, name: West}\n"
	"  - {at: 10 km, name: East}\n"
	"signals:\n"
	"  - {at: 3.0 km, name: A, distant: 1.0 km}\n"
	"  - {at: 4.5 km, name: B, distant: 1.0 km}\n"
	"  - {at: 6.0 km, name: C, distant: 1.0 km}\n"
	"blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}\n";

static void check_block(const struct ts_block *b, double from_m, double to_m, double v,
			double L, const char *what)
{
	char tag[160];
	/* sight = entry - distant - sighting = from - 1150 m; clear = exit +
	 * overlap + L = to + 50 + L */
	double sight = from_m - 1000 - 150, clear = to_m + 50 + L;
	snprintf(tag, sizeof tag, "%s: sight_m = from - 1000 - 150", what);
	CHECK_NEAR(b->sight_m, sight, 1e-9, 0, tag);
	snprintf(tag, sizeof tag, "%s: clear_m = to + 50 + L", what);
	CHECK_NEAR(b->clear_m, clear, 1e-9, 0, tag);
	/* start = sight/v - reaction 9 - setup 6 */
	snprintf(tag, sizeof tag, "%s: start = (from - 1150)/v - 9 - 6", what);
	CHECK_NEAR(b->start_s, sight / v - 9 - 6, 1e-6, 0, tag);
	/* end = clear/v + release 3 */
	snprintf(tag, sizeof tag, "%s: end = (to + 50 + L)/v + 3", what);
	CHECK_NEAR(b->end_s, clear / v + 3, 1e-6, 0, tag);
	/* blocking = 6 + 9 + 3 + (1000 + 150 + (to - from) + 50 + L)/v */
	snprintf(tag, sizeof tag, "%s: blocking = 18 + (1000 + 150 + 1500 + 50 + L)/v", what);
	CHECK_NEAR(b->blocking_s, 18 + (1000 + 150 + (to_m - from_m) + 50 + L) / v, 1e-6, 0, tag);
	snprintf(tag, sizeof tag, "%s: approach = (1000 + 150)/v", what);
	CHECK_NEAR(b->approach_s, 1150 / v, 1e-6, 0, tag);
	snprintf(tag, sizeof tag, "%s: running = 1500/v", what);
	CHECK_NEAR(b->running_s, (to_m - from_m) / v, 1e-6, 0, tag);
	snprintf(tag, sizeof tag, "%s: clearing = (50 + L)/v", what);
	CHECK_NEAR(b->clearing_s, (50 + L) / v, 1e-6, 0, tag);
	CHECK(b->setup_s == 6 && b->reaction_s == 9 && b->release_s == 3 && b->cleared,
	      "%s: setup 6, reaction 9, release 3, cleared", what);
	/* the parts add up */
	snprintf(tag, sizeof tag, "%s: the parts add up to the blocking time", what);
	CHECK_NEAR(b->setup_s + b->reaction_s + b->approach_s + b->running_s + b->clearing_s +
		   b->release_s, b->blocking_s, 1e-9, 0, tag);
}

static void closed_form(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	o.entry_speed_mps = 100 / 3.6;
	o.open_end = 1;
	struct brun u;
	if (brun_start(&u, load_text("level.yaml", level_route), "rolling_stock", "db_425", o)) {
		CHECK(0, "level run: %s", u.e.msg);
		brun_done(&u);
		return;
	}
	const double v = 100 / 3.6;
	/* rolling_stock/db_425.yaml: length 67.5 m */
	const double L = u.train->length_m;
	CHECK_NEAR(L, 67.5, 0, 0, "db_425 is 67.5 m long (its vehicle file)");
	/* the course: v = 100/3.6 m/s under hold from before the first sight
	 * point (1850 m) to beyond the last clearing point (6117.5 m) */
	size_t in = 0, off = 0;
	for (size_t i = 0; i < u.res.ntrace; i++) {
		const struct ts_trace_row *w = &u.res.trace[i];
		if (w->s_m < 1800 || w->s_m > 6200)
			continue;
		in++;
		if (fabs(w->v_mps - v) > 1e-9 || w->regime != TS_REG_HOLD)
			off++;
	}
	CHECK(in >= 2 && off == 0, "constant 100 km/h in hold through the signals: %zu of %zu "
	      "rows off", off, in);
	CHECK_NEAR(u.res.run_time_s, 10000 / v, 1e-6, 0, "10 km at 100 km/h: 360 s");
	/* 4 points for each of the 2 blocks, in their order: sight, entry,
	 * exit, clear = 1850, 3000, 4500, 4617.5 and 3350, 4500, 6000, 6117.5 m */
	const double want_pts[8] = {1850, 3000, 4500, 4617.5, 3350, 4500, 6000, 6117.5};
	CHECK(ts_blocking_points(u.route, L, NULL) == 8, "8 timing points");
	for (size_t k = 0; k < 8; k++)
		CHECK_NEAR(u.pts[k], want_pts[k], 1e-9, 0, "timing point");
	CHECK(u.blk.nblocks == 2, "two blocks, A-B and B-C: %zu", u.blk.nblocks);
	if (u.blk.nblocks == 2) {
		const struct ts_block *ab = &u.blk.blocks[0], *bc = &u.blk.blocks[1];
		CHECK(ab->entry == 0 && ab->exit == 1 && bc->entry == 1 && bc->exit == 2,
		      "blocks in running order");
		/* A-B: start = 1850/v - 15 = 66.6 - 15 = 51.6 s; end = 4617.5/v + 3
		 * = 166.23 + 3 = 169.23 s; blocking = 18 + 2767.5/v = 117.63 s;
		 * approach 1150/v = 41.4 s, running 1500/v = 54 s, clearing 117.5/v
		 * = 4.23 s (1/v = 0.036 s/m) */
		check_block(ab, 3000, 4500, v, L, "A-B");
		CHECK_NEAR(ab->start_s, 51.6, 1e-6, 0, "A-B start 51.6 s");
		CHECK_NEAR(ab->end_s, 169.23, 1e-6, 0, "A-B end 169.23 s");
		CHECK_NEAR(ab->blocking_s, 117.63, 1e-6, 0, "A-B blocking 117.63 s");
		/* B-C: start = 3350/v - 15 = 120.6 - 15 = 105.6 s; end = 6117.5/v
		 * + 3 = 220.23 + 3 = 223.23 s; blocking 117.63 s as A-B */
		check_block(bc, 4500, 6000, v, L, "B-C");
		CHECK_NEAR(bc->start_s, 105.6, 1e-6, 0, "B-C start 105.6 s");
		CHECK_NEAR(bc->end_s, 223.23, 1e-6, 0, "B-C end 223.23 s");
	}
	brun_done(&u);
}

/* 2. Headways.  Two identical runs: h = max_k (end_k - start_k), the
 * largest blocking time; on the demo line for db_425 that is the block
 * from Bravo exit (its distant signal before the stop at Bravo, so the
 * approach holds the dwell). */
static void headway_same(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	struct brun a, b;
	brun_start(&a, load("routes/demo.yaml"), "rolling_stock", "db_425", o);
	brun_start(&b, load("routes/demo.yaml"), "rolling_stock", "db_425", o);
	CHECK(a.st == TS_OK && b.st == TS_OK, "two demo runs: %s %s", a.e.msg, b.e.msg);
	if (!a.st && !b.st && a.blk.nblocks && a.blk.nblocks == b.blk.nblocks) {
		double most = -INFINITY;
		size_t at = 0;
		for (size_t i = 0; i < a.blk.nblocks; i++)
			if (a.blk.blocks[i].blocking_s > most) {
				most = a.blk.blocks[i].blocking_s;
				at = i;
			}
		struct ts_headway h;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_headway(&a.blk, &b.blk, &h, &e) == TS_OK, "headway: %s", e.msg);
		CHECK_NEAR(h.headway_s, most, 1e-9, 0, "identical runs: the largest blocking time");
		CHECK(h.critical == at && h.nshared == a.blk.nblocks, "critical block %zu of %zu, "
		      "want %zu of %zu", h.critical, h.nshared, at, a.blk.nblocks);
		/* the demo's 18 up blocks (19 signals, all used from Alpha to Delta) */
		CHECK(a.blk.nblocks == 18, "18 blocks on the demo line: %zu", a.blk.nblocks);
		CHECK_STR(a.route->signals[a.blk.blocks[h.critical].entry].name, "Bravo exit",
			  "the critical block begins at Bravo exit");
	}
	brun_done(&a);
	brun_done(&b);
}

static struct ts_block hand_block(size_t entry, double start, double end)
{
	struct ts_block b;
	memset(&b, 0, sizeof b);
	b.entry = entry;
	b.exit = entry + 1;
	b.start_s = start;
	b.cleared = isfinite(end);
	b.end_s = end;
	b.blocking_s = end - start;
	return b;
}

static void headway_hand(void)
{
	/* A slow, B fast, each from its own departure: h = max_k (end_A,k -
	 * start_B,k) over the blocks both clear:
	 *   block 0: 100 - 0  = 100
	 *   block 1: 200 - 40 = 160
	 *   block 2: 320 - 90 = 230   <- the largest: critical, A's index 2
	 *   block 3: A does not clear it (end NaN): left out
	 *   block 4: only B has it: left out
	 * so h = 230 s, 3 shared blocks. */
	struct ts_block ablk[4] = {hand_block(0, 0, 100), hand_block(1, 60, 200),
				   hand_block(2, 150, 320), hand_block(3, 260, NAN)};
	struct ts_block bblk[5] = {hand_block(0, 0, 70), hand_block(1, 40, 120),
				   hand_block(2, 90, 160), hand_block(3, 130, 200),
				   hand_block(4, 170, 240)};
	struct ts_blocking A = {4, ablk}, B = {5, bblk};
	struct ts_headway h;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_headway(&A, &B, &h, &e) == TS_OK, "hand-made headway: %s", e.msg);
	CHECK_NEAR(h.headway_s, 230, 0, 0, "h = 320 - 90 = 230 s");
	CHECK(h.critical == 2 && h.nshared == 3, "critical %zu (want 2), shared %zu (want 3)",
	      h.critical, h.nshared);

	/* B does not clear block 2 either: it drops out, and the largest of the
	 * rest is block 1's 160 s */
	bblk[2] = hand_block(2, 90, NAN);
	CHECK(ts_headway(&A, &B, &h, &e) == TS_OK, "without block 2: %s", e.msg);
	CHECK_NEAR(h.headway_s, 160, 0, 0, "h = 200 - 40 = 160 s");
	CHECK(h.critical == 1 && h.nshared == 2, "critical %zu (want 1), shared %zu (want 2)",
	      h.critical, h.nshared);

	/* B's blocks given in another order (its block 1 first): matched by
	 * the entry signal, critical still A's index */
	struct ts_block bswap[2] = {hand_block(1, 40, 120), hand_block(0, 0, 70)};
	struct ts_blocking B2 = {2, bswap};
	CHECK(ts_headway(&A, &B2, &h, &e) == TS_OK && h.headway_s == 160 && h.critical == 1,
	      "matched by entry: h %.17g critical %zu", h.headway_s, h.critical);

	/* no block both clear: A's 2 and 3 against B's 3 and 4 (A does not
	 * clear 3) */
	struct ts_blocking A3 = {2, ablk + 2}, B3 = {2, bblk + 3};
	ts_err_init(&e);
	CHECK(ts_headway(&A3, &B3, &h, &e) == TS_ERR_INPUT, "no shared block is an input error");
	CHECK_STR(e.msg, "the two runs share no block section that both clear, so no headway "
		  "follows from their blocking times", "no shared block: the message");
	struct ts_blocking none = {0, NULL};
	ts_err_init(&e);
	CHECK(ts_headway(&A, &none, &h, &e) == TS_ERR_INPUT, "no blocks at all: input error");
}

/* 3. The bank (tests/data/routes/bank.yaml: 2 km level, then 25 permille)
 * with signals: el18 + 30*wagon_4x18t, 18.5 + 30 x 15 = 468.5 m, stalls
 * at 2736.165 m (tests/unit/test_sim.c).  No distant signals, sighting
 * 150 m, overlap 50 m; the clearing point of a block is its exit + 50 +
 * 468.5 m:
 *   S1 0.2 - S2 1.0 km: clear 1518.5 m, before the stall: cleared
 *   S2 1.0 - S3 2.1 km: clear 2618.5 m, before the stall: cleared
 *   S3 2.1 - S4 3.0 km: the stall at 2736 m inside: sight 1950 m and the
 *     entry 2100 m passed, the exit 3000 m never: not cleared
 *   S4 3.0 - S5 4.0 km: sight 2850 m never reached: not cleared, no start */
static const char *const bank_signals =
	"  - {at: 0.2 km, name: S1}\n"
	"  - {at: 1.0 km, name: S2}\n"
	"  - {at: 2.1 km, name: S3}\n"
	"  - {at: 3.0 km, name: S4}\n"
	"  - {at: 4.0 km, name: S5}\n"
	"blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}\n";

static void stall(void)
{
	char text[2048];
	snprintf(text, sizeof text,
		 "name: Bank test line with signals\n"
		 "gradients:\n"
		 "  - {from: 0 km, gradient: 0 permille}\n"
		 "  - {from: 2 km, gradient: %s permille}\n"
		 "  - {from: 8 km, gradient: 0 permille}\n"
		 "speed_limits:\n"
		 "  - {from: 0 km, limit: 100 km/h}\n"
		 "stops:\n"
		 "  - {at: 0 km, name: Foot}\n"
		 "  - {at: 10 km, name: Top}\n"
		 "signals:\n%s", "25", bank_signals);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	struct brun u;
	enum ts_status st = brun_start(&u, load_text("bank.yaml", text), "rolling_stock",
				       "el18 + 30*wagon_4x18t", o);
	CHECK(st == TS_ERR_PHYSICS, "the train stalls on the bank (status %d): %s", st, u.e.msg);
	CHECK_NEAR(u.res.failed_at_m, 2736.165, 1e-3, 0, "the stall at 2736.165 m");
	CHECK_NEAR(u.train ? u.train->length_m : 0, 468.5, 1e-9, 0, "18.5 + 30 x 15 m");
	/* the same track without the bank (level throughout): the head is on
	 * the level up to 2 km, and the rear clears S2 + 50 m with the head at
	 * 1518.5 m, so block S1-S2 is the same on both; S2-S3 is not (the head
	 * is on the bank from 2000 m to 2618.5 m) */
	snprintf(text, sizeof text,
		 "name: Level test line with signals\n"
		 "gradients:\n"
		 "  - {from: 0 km, gradient: 0 permille}\n"
		 "  - {from: 2 km, gradient: %s permille}\n"
		 "  - {from: 8 km, gradient: 0 permille}\n"
		 "speed_limits:\n"
		 "  - {from: 0 km, limit: 100 km/h}\n"
		 "stops:\n"
		 "  - {at: 0 km, name: Foot}\n"
		 "  - {at: 10 km, name: Top}\n"
		 "signals:\n%s", "0", bank_signals);
	struct brun lv;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(brun_start(&lv, load_text("level.yaml", text), "rolling_stock",
			 "el18 + 30*wagon_4x18t", o) == TS_OK, "level: %s", lv.e.msg);

	/* the failed run's result has no stop beyond the failure filled in
	 * (src/sim.c fills a stop when the section before it ends); the
	 * blocks it uses follow from the route's stops */
	CHECK(u.blk.nblocks == 4, "the failed run uses all 4 blocks: %zu", u.blk.nblocks);
	const struct ts_block *b1 = block_at(&u.blk, 0), *b2 = block_at(&u.blk, 1),
			      *b3 = block_at(&u.blk, 2), *b4 = block_at(&u.blk, 3);
	const struct ts_block *l1 = block_at(&lv.blk, 0);
	if (b1 && l1) {
		CHECK(b1->cleared && isfinite(b1->end_s), "S1-S2 cleared");
		CHECK_NEAR(b1->start_s, l1->start_s, 1e-6, 0, "S1-S2 start as on the level");
		CHECK_NEAR(b1->end_s, l1->end_s, 1e-6, 0, "S1-S2 end as on the level");
		/* sight 200 - 150 = 50 m after the start: start > -15 s */
		CHECK(b1->start_s > -15 && b1->clear_m == 1518.5, "S1-S2 start %.6f, clear %.3f",
		      b1->start_s, b1->clear_m);
	}
	if (b2) {
		CHECK(b2->cleared && isfinite(b2->end_s) && b2->clear_m == 2618.5,
		      "S2-S3 cleared (clear point 2618.5 m)");
		if (l1)
			CHECK(b2->start_s > b1->start_s && b2->end_s > b1->end_s,
			      "S2-S3 after S1-S2");
	}
	if (b3) {
		CHECK(!b3->cleared && isnan(b3->end_s) && isnan(b3->blocking_s),
		      "S3-S4 (the stall inside) not cleared, end NaN");
		CHECK(isfinite(b3->start_s) && isfinite(b3->approach_s) && isnan(b3->running_s),
		      "S3-S4: start and approach timed, the exit 3000 m never reached");
	}
	if (b4)
		CHECK(!b4->cleared && isnan(b4->end_s) && isnan(b4->start_s),
		      "S4-S5 (sight 2850 m beyond the stall) not cleared, no start");
	/* the headway behind the failed run: the two cleared blocks alone */
	struct ts_headway h;
	if (b1 && b2 && !lv.st) {
		CHECK(ts_headway(&u.blk, &lv.blk, &h, &e) == TS_OK && h.nshared == 2,
		      "headway over the 2 cleared blocks: %s (%zu)", e.msg, h.nshared);
	}
	brun_done(&u);
	brun_done(&lv);
}

/* 4. The demo line reversed: the run meets the down signals of
 * routes/demo.yaml, Delta exit (41.9 km) first, at 42 km - at; the same
 * as a run over the hand-mirrored copy tests/data/routes/demo_reversed.yaml,
 * whose up signals are those down signals at 42 - at. */
static void reversed(void)
{
	struct ts_route *fwd = load("routes/demo.yaml"), *rev = NULL;
	struct ts_err e;
	ts_err_init(&e);
	if (fwd)
		CHECK(ts_route_reverse(fwd, &rev, &e) == TS_OK, "reverse: %s", e.msg);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	struct brun a, b;
	brun_start(&a, rev, "rolling_stock", "db_425", o);
	brun_start(&b, load("tests/data/routes/demo_reversed.yaml"), "rolling_stock", "db_425", o);
	CHECK(a.st == TS_OK && b.st == TS_OK, "reversed and copy: %s %s", a.e.msg, b.e.msg);
	if (fwd && rev && b.route) {
		/* the copy's signals are the reversed route's, field by field */
		CHECK(rev->nsignals == 19 && b.route->nsignals == 19 &&
		      rev->nsignals_other == 19 && b.route->nsignals_other == 19,
		      "19 signals each way: %zu %zu", rev->nsignals, b.route->nsignals);
		for (int side = 0; side < 2; side++) {
			const struct ts_signal *p = side ? rev->signals_other : rev->signals;
			const struct ts_signal *q = side ? b.route->signals_other : b.route->signals;
			size_t n = side ? rev->nsignals_other : rev->nsignals;
			for (size_t i = 0; i < n && i < 19; i++)
				CHECK(!strcmp(p[i].name, q[i].name) && p[i].at_m == q[i].at_m &&
				      p[i].distant_m == q[i].distant_m &&
				      p[i].sighting_m == q[i].sighting_m &&
				      p[i].overlap_m == q[i].overlap_m &&
				      p[i].setup_s == q[i].setup_s &&
				      p[i].reaction_s == q[i].reaction_s &&
				      p[i].release_s == q[i].release_s,
				      "signal %d/%zu: '%s' at %.17g, the copy '%s' at %.17g", side, i,
				      p[i].name, p[i].at_m, q[i].name, q[i].at_m);
		}
		/* the blocks are the down signals in running order: block k from
		 * down signal 18 - k to 17 - k (ascending in the file's chainage),
		 * at 42000 - at */
		size_t n = fwd->nsignals_other;
		CHECK(a.blk.nblocks == 18, "18 down blocks: %zu", a.blk.nblocks);
		for (size_t k = 0; k < a.blk.nblocks && k + 1 < n; k++) {
			const struct ts_block *x = &a.blk.blocks[k];
			const struct ts_signal *s0 = &fwd->signals_other[n - 1 - k],
					       *s1 = &fwd->signals_other[n - 2 - k];
			CHECK(!strcmp(rev->signals[x->entry].name, s0->name) &&
			      !strcmp(rev->signals[x->exit].name, s1->name) &&
			      x->from_m == 42000 - s0->at_m && x->to_m == 42000 - s1->at_m,
			      "block %zu: %s-%s from %.3f, want %s-%s from %.3f", k,
			      rev->signals[x->entry].name, rev->signals[x->exit].name, x->from_m,
			      s0->name, s1->name, 42000 - s0->at_m);
		}
		CHECK_STR(rev->signals[0].name, "Delta exit", "the first is Delta exit");
	}
	CHECK(a.blk.nblocks == b.blk.nblocks, "as many blocks as the copy: %zu %zu",
	      a.blk.nblocks, b.blk.nblocks);
	for (size_t k = 0; k < a.blk.nblocks && k < b.blk.nblocks; k++) {
		const struct ts_block *x = &a.blk.blocks[k], *y = &b.blk.blocks[k];
		CHECK(x->entry == y->entry && x->cleared && y->cleared, "block %zu the same", k);
		CHECK_NEAR(x->start_s, y->start_s, 1e-9, 0, "reversed vs copy: start");
		CHECK_NEAR(x->end_s, y->end_s, 1e-9, 0, "reversed vs copy: end");
		CHECK_NEAR(x->blocking_s, y->blocking_s, 1e-9, 0, "reversed vs copy: blocking");
		CHECK_NEAR(x->approach_s, y->approach_s, 1e-9, 0, "reversed vs copy: approach");
		CHECK_NEAR(x->running_s, y->running_s, 1e-9, 0, "reversed vs copy: running");
		CHECK_NEAR(x->clearing_s, y->clearing_s, 1e-9, 0, "reversed vs copy: clearing");
	}
	brun_done(&a);
	brun_done(&b);
	ts_route_free(fwd);
}

/* 5. Places at and beyond the stops: a level 12 km route with stops at 1 km
 * (the start), 5 km (30 s dwell) and 10 km (the end).  Signals P 1.1 km,
 * Q 5.15 km, R 8 km, T 11 km, no distant signals, sighting 150 m:
 *   P-Q: sight 950 m, behind the start: t = 0, start = 0 - 9 - 6 = -15 s
 *   Q-R: sight 5150 - 150 = 5000 m, the stop at Mid: its departure,
 *        start = departure - 15 s
 *   R-T: clear 11000 + 50 + L, beyond the last stop: never reached,
 *        not cleared (end NaN) */
static const char *const stops_route =
	"name: Level 12 km with three stops\n"
	"length: 12 km\n"
	"gradients:\n"
	"  - {from: 0 km, gradient: 0 permille}\n"
	"speed_limits:\n"
	"  - {from: 0 km, limit: 100 km/h}\n"
	"stops:\n"
	"  - {at: 1 km, name: First}\n"
	"  - {at: 5 km, name: Mid, dwell: 30 s}\n"
	"  - {at: 10 km, name: Last}\n"
	"signals:\n"
	"  - {at: 1.1 km, name: P}\n"
	"  - {at: 5.15 km, name: Q}\n"
	"  - {at: 8 km, name: R}\n"
	"  - {at: 11 km, name: T}\n"
	"blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}\n";

static void at_stops(void)
{
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	struct brun u;
	if (brun_start(&u, load_text("stops.yaml", stops_route), "rolling_stock", "db_425", o)) {
		CHECK(0, "three stops: %s", u.e.msg);
		brun_done(&u);
		return;
	}
	double dep = u.res.stops[1].departure_s;
	/* Mid's departure is its arrival + 30 s */
	CHECK_NEAR(dep - u.res.stops[1].arrival_s, 30, 1e-9, 0, "the dwell at Mid");
	CHECK(u.blk.nblocks == 3, "P-Q, Q-R, R-T: %zu", u.blk.nblocks);
	const struct ts_block *pq = block_at(&u.blk, 0), *qr = block_at(&u.blk, 1),
			      *rt = block_at(&u.blk, 2);
	if (pq) {
		CHECK_NEAR(pq->sight_m, 950, 1e-9, 0, "P-Q sight 1100 - 150 m");
		CHECK_NEAR(pq->start_s, -15, 0, 0, "P-Q: sight behind the start, 0 - 9 - 6 s");
		CHECK(pq->cleared, "P-Q cleared");
	}
	if (qr) {
		CHECK_NEAR(qr->sight_m, 5000, 1e-9, 0, "Q-R sight 5150 - 150 m, at Mid");
		CHECK_NEAR(qr->start_s, dep - 15, 1e-9, 0, "Q-R: sight at Mid, its departure - 15 s");
		CHECK(qr->cleared, "Q-R cleared");
	}
	if (rt)
		CHECK(!rt->cleared && isnan(rt->end_s) && isfinite(rt->start_s),
		      "R-T: the clearing point beyond the last stop is never reached");

	/* the timing points themselves, as the simulator gives them */
	ts_sim_result_release(&u.res);
	ts_sim_free(u.sim);
	u.sim = NULL;
	const double x[5] = {500, 1000, 5000, 7000, 11000};
	o.timing_m = x;
	o.ntiming = 5;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_sim_new(u.route, u.train, &o, &u.sim, &e) == TS_OK &&
	      ts_sim_run(u.sim, &u.res, &e) == TS_OK, "timed run: %s", e.msg);
	if (u.res.ntiming == 5) {
		const struct ts_pass_result *t = u.res.timing;
		/* behind the first stop: passed at once, t = 0 */
		CHECK(t[0].position_m == 500 && t[0].time_s == 0, "500 m, behind the start: %.17g",
		      t[0].time_s);
		/* at the first stop: its departure, 0 */
		CHECK(t[1].time_s == 0, "1000 m, the first stop: %.17g", t[1].time_s);
		/* at Mid: its departure, not its arrival */
		CHECK_NEAR(t[2].time_s, dep, 1e-9, 0, "5000 m, Mid: the departure");
		/* between Mid and Last: after the departure */
		CHECK(t[3].time_s > dep && t[3].time_s < u.res.stops[2].arrival_s,
		      "7000 m between Mid's departure and Last's arrival");
		/* beyond the last stop: never */
		CHECK(isnan(t[4].time_s), "11000 m, beyond the last stop: NaN (%g)", t[4].time_s);
	}
	brun_done(&u);
}

/* Conflicts and compression on hand-made blocking times (s from each
 * train's departure) of two blocks, entries 0 and 1:
 *   A: [0, 100], [50, 150];  B: [-10, 60], [20, 90]
 * Conflicts with B departing 80 s after A: B's [70, 140] against A's
 * [0, 100] overlaps on [70, 100], 30 s; B's [100, 170] against A's [50, 150]
 * on [100, 150], 50 s.  B departing 160 s after A: [150, 220] and
 * [180, 250] after A's ends, none.
 * Headways (ts_headway, max_k end_X - start_Y): h(A,A) = max(100 - 0,
 * 150 - 50) = 100; h(A,B) = max(100 + 10, 150 - 20) = 130; h(B,A) =
 * max(60 - 0, 90 - 50) = 60; h(B,B) = max(60 + 10, 90 - 20) = 70.
 * Compressed, A B A: t = 0, 0 + 130 = 130, max(130, 0 + 100, 130 + 60) =
 * 190; occupation 190 + h(A, A) = 290.  A A A: 0, 100, 200; 300. */
static void conflicts_compression(void)
{
	struct ts_block ab[2] = {hand_block(0, 0, 100), hand_block(1, 50, 150)};
	struct ts_block bb[2] = {hand_block(0, -10, 60), hand_block(1, 20, 90)};
	struct ts_blocking A = {2, ab}, B = {2, bb};
	const struct ts_blocking *set[3] = {&A, &B, &A};
	struct ts_conflict *c = NULL;
	size_t nc = 0;
	struct ts_err e;
	ts_err_init(&e);
	double t0[2] = {0, 80};
	CHECK(ts_blocking_conflicts(set, t0, 2, &c, &nc, &e) == TS_OK && nc == 2,
	      "B 80 s behind A: %zu conflicts (want 2) %s", nc, e.msg);
	if (nc == 2) {
		CHECK(c[0].a == 0 && c[0].b == 1 && c[0].entry == 0, "the first on block 0");
		CHECK_NEAR(c[0].from_s, 70, 0, 0, "block 0 from B's start, 80 - 10");
		CHECK_NEAR(c[0].to_s, 100, 0, 0, "block 0 to A's end");
		CHECK_NEAR(c[0].overlap_s, 30, 0, 0, "block 0: 30 s");
		CHECK_NEAR(c[1].overlap_s, 50, 0, 0, "block 1: 150 - 100 = 50 s");
	}
	free(c);
	t0[1] = 160;
	CHECK(ts_blocking_conflicts(set, t0, 2, &c, &nc, &e) == TS_OK && nc == 0,
	      "B 160 s behind A: %zu conflicts (want 0)", nc);
	free(c);
	/* a block A does not clear is blocked from its start on */
	ab[1] = hand_block(1, 50, NAN);
	t0[1] = 1000;
	CHECK(ts_blocking_conflicts(set, t0, 2, &c, &nc, &e) == TS_OK && nc == 1 &&
		      c[0].entry == 1 && c[0].from_s == 1020 && c[0].to_s == 1090,
	      "A never clears block 1: B's whole [1020, 1090] conflicts (%zu)", nc);
	free(c);
	ab[1] = hand_block(1, 50, 150);

	double t[3], occ;
	CHECK(ts_blocking_compress(set, 3, t, &occ, &e) == TS_OK, "compress A B A: %s", e.msg);
	CHECK_NEAR(t[1], 130, 0, 0, "B at h(A,B) = 130 s");
	CHECK_NEAR(t[2], 190, 0, 0, "A again at B's 130 + h(B,A) 60 = 190 s");
	CHECK_NEAR(occ, 290, 0, 0, "A B A occupies 190 + h(A,A) = 290 s");
	const struct ts_blocking *same[3] = {&A, &A, &A};
	CHECK(ts_blocking_compress(same, 3, t, &occ, &e) == TS_OK && t[1] == 100 && t[2] == 200 &&
		      occ == 300,
	      "A A A: %g %g, occupation %g (want 100 200 300)", t[1], t[2], occ);
}

int main(void)
{
	check_traps();
	snprintf(tmpdir, sizeof tmpdir, "/tmp/trainsim_test_blocking_XXXXXX");
	if (!mkdtemp(tmpdir)) {
		CHECK(0, "mkdtemp failed");
		return check_done("test_blocking");
	}
	closed_form();
	headway_same();
	headway_hand();
	conflicts_compression();
	stall();
	reversed();
	at_stops();
	rmdir(tmpdir);
	return check_done("test_blocking");
}
