/* blocking.c - blocking times of block sections and headways.
 *
 * A block section runs from main signal S_k (entry) to S_{k+1} (exit), in
 * the direction of travel.  After Pachl (Railway Operation and Control,
 * ch. 2.3) and UIC 406 it is blocked for one train from
 *   start = t(x_sight) - t_reaction - t_setup,
 *   x_sight = x_k - d_distant,k - d_sighting,k
 * (the driver must see a clear aspect at the entry signal's distant signal,
 * or at the entry signal itself without one, so the route is set before
 * that) until
 *   end = t(x_{k+1} + d_overlap,k+1 + L) + t_release,k+1,
 * when the rear of the train, L long, has cleared the exit signal's
 * overlap; t(x) is when the head first passes x, moving on (0 behind the
 * start; a stop's departure there), from the run's timed events.  The
 * parts add up: blocking = setup + reaction + approach + running +
 * clearing + release.
 *
 * Train B may follow train A on block k when B's blocking begins after A's
 * ends; with both times from each train's own departure, the least
 * headway is
 *   h = max_k (end_A,k - start_B,k)
 * over the blocks both clear, and for two trains alike the largest
 * blocking time.
 *
 * Two trains conflict on block k where their blocking times overlap,
 * max(start_A, start_B) < min(end_A, end_B).  Compressed after UIC 406,
 * trains 0 .. n-1 in order depart at
 *   t_0 = 0,  t_i = max(t_{i-1}, max_{j<i} (t_j + h(j, i))),
 * and the pattern occupies the line for t_{n-1} + h(n-1, 0): until the
 * first train of the next period could follow the last. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/blocking.h"

/* The four places of block k (signals k and k + 1) */
static void block_places(const struct ts_route *r, size_t k, double L, double *x)
{
	const struct ts_signal *a = &r->signals[k], *b = &r->signals[k + 1];
	x[0] = a->at_m - a->distant_m - a->sighting_m;
	x[1] = a->at_m;
	x[2] = b->at_m;
	x[3] = b->at_m + b->overlap_m + L;
}

size_t ts_blocking_points(const struct ts_route *route, double train_length_m, double *out)
{
	if (route->nsignals < 2)
		return 0;
	size_t n = route->nsignals - 1;
	for (size_t k = 0; out && k < n; k++)
		block_places(route, k, train_length_m, out + 4 * k);
	return 4 * n;
}

void ts_block_name(char *buf, size_t n, const struct ts_route *route, const struct ts_block *b)
{
	snprintf(buf, n, "%s-%s", route->signals[b->entry].name, route->signals[b->exit].name);
}

void ts_blocking_release(struct ts_blocking *b)
{
	free(b->blocks);
	memset(b, 0, sizeof *b);
}

enum ts_status ts_blocking_times(const struct ts_route *route, double train_length_m,
				 const struct ts_sim_result *res, struct ts_blocking *out,
				 struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	size_t np = ts_blocking_points(route, train_length_m, NULL);
	if (res->ntiming != np)
		return ts_err_set(e, TS_ERR_INPUT, "the run was timed at %zu places, not at the %zu "
				  "of the blocking times of route '%s' (expected a simulator made "
				  "with ts_blocking_points)", res->ntiming, np, route->name);
	if (!np || route->nstops < 2)
		return TS_OK;
	size_t nb = np / 4;
	out->blocks = calloc(nb, sizeof *out->blocks);
	if (!out->blocks)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	/* the run's first and last stop (the route's: a failed run has not
	 * reached its last) */
	double first = route->stops[0].at_m, last = route->stops[route->nstops - 1].at_m;
	for (size_t k = 0; k < nb; k++) {
		const struct ts_signal *a = &route->signals[k], *b = &route->signals[k + 1];
		double x[4], t[4];
		block_places(route, k, train_length_m, x);
		for (int j = 0; j < 4; j++) {
			const struct ts_pass_result *p = &res->timing[4 * k + j];
			if (p->position_m != x[j])
				return ts_err_set(e, TS_ERR_INPUT, "timing point %zu is at %.3f m, "
						  "not at %.3f m as the blocking times need", 4 * k + j,
						  p->position_m, x[j]);
			t[j] = p->time_s;
		}
		/* the blocks the run uses: the train is in them, or on their way */
		if (!(b->at_m > first && a->at_m < last))
			continue;
		struct ts_block *o = &out->blocks[out->nblocks++];
		o->entry = k;
		o->exit = k + 1;
		o->from_m = a->at_m;
		o->to_m = b->at_m;
		o->sight_m = x[0];
		o->clear_m = x[3];
		o->setup_s = a->setup_s;
		o->reaction_s = a->reaction_s;
		o->release_s = b->release_s;
		o->start_s = t[0] - a->reaction_s - a->setup_s;
		o->approach_s = t[1] - t[0];
		o->running_s = t[2] - t[1];
		o->clearing_s = t[3] - t[2];
		o->cleared = isfinite(t[3]);
		o->end_s = o->cleared ? t[3] + b->release_s : NAN;
		o->blocking_s = o->end_s - o->start_s;
	}
	return TS_OK;
}

enum ts_status ts_blocking_run(const struct ts_route *route, const struct ts_train *train,
			       const struct ts_sim_opts *opts, struct ts_blocking *out,
			       struct ts_sim_result *res, struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	struct ts_sim_result own;
	struct ts_sim_result *r = res ? res : &own;
	memset(r, 0, sizeof *r);
	size_t n = ts_blocking_points(route, train->length_m, NULL);
	double *x = n ? malloc(n * sizeof *x) : NULL;
	if (n && !x)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	ts_blocking_points(route, train->length_m, x);
	struct ts_sim_opts o = *opts;
	o.timing_m = x;
	o.ntiming = n;
	struct ts_sim *sim = NULL;
	enum ts_status st = ts_sim_new(route, train, &o, &sim, e);
	if (!st) {
		st = ts_sim_run(sim, r, e);
		/* a failed run leaves its course up to the failure: the blocks it
		 * cleared, and the others not cleared */
		struct ts_err e2;
		ts_err_init(&e2);
		enum ts_status sb = ts_blocking_times(route, train->length_m, r, out, st ? &e2 : e);
		if (!st)
			st = sb;
	}
	ts_sim_free(sim);
	free(x);
	if (!res)
		ts_sim_result_release(&own);
	return st;
}

enum ts_status ts_headway(const struct ts_blocking *a, const struct ts_blocking *b,
			  struct ts_headway *out, struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	out->headway_s = -INFINITY;
	for (size_t i = 0; i < a->nblocks; i++) {
		const struct ts_block *x = &a->blocks[i];
		for (size_t j = 0; j < b->nblocks; j++) {
			const struct ts_block *y = &b->blocks[j];
			if (y->entry != x->entry || !x->cleared || !y->cleared)
				continue;
			out->nshared++;
			double h = x->end_s - y->start_s;
			if (h > out->headway_s) {
				out->headway_s = h;
				out->critical = i;
			}
		}
	}
	if (!out->nshared)
		return ts_err_set(e, TS_ERR_INPUT, "the two runs share no block section that both "
				  "clear, so no headway follows from their blocking times");
	return TS_OK;
}

/* the end of a block's blocking time: never, when the train does not clear it */
static double end_of(const struct ts_block *b)
{
	return b->cleared ? b->end_s : INFINITY;
}

enum ts_status ts_blocking_conflicts(const struct ts_blocking *const *sets, const double *t0_s,
				     size_t n, struct ts_conflict **out, size_t *nout,
				     struct ts_err *e)
{
	*out = NULL;
	*nout = 0;
	size_t cap = 0;
	for (size_t a = 0; a < n; a++)
		for (size_t b = a + 1; b < n; b++) {
			double da = t0_s ? t0_s[a] : 0, db = t0_s ? t0_s[b] : 0;
			for (size_t i = 0; i < sets[a]->nblocks; i++) {
				const struct ts_block *x = &sets[a]->blocks[i];
				for (size_t j = 0; j < sets[b]->nblocks; j++) {
					const struct ts_block *y = &sets[b]->blocks[j];
					if (y->entry != x->entry)
						continue;
					double from = fmax(x->start_s + da, y->start_s + db);
					double to = fmin(end_of(x) + da, end_of(y) + db);
					if (!(to > from))
						continue;
					if (*nout == cap) {
						size_t nc = cap ? 2 * cap : 16;
						struct ts_conflict *p = realloc(*out, nc * sizeof *p);
						if (!p) {
							free(*out);
							*out = NULL;
							*nout = 0;
							return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
						}
						*out = p;
						cap = nc;
					}
					(*out)[(*nout)++] = (struct ts_conflict){a, b, x->entry, from, to,
										 to - from};
				}
			}
		}
	return TS_OK;
}

enum ts_status ts_blocking_compress(const struct ts_blocking *const *sets, size_t n,
				    double *t_s, double *occupation_s, struct ts_err *e)
{
	*occupation_s = 0;
	if (!n)
		return ts_err_set(e, TS_ERR_INPUT, "no train to compress");
	struct ts_err quiet;
	for (size_t i = 0; i < n; i++) {
		/* in the order given: never before the train ahead */
		t_s[i] = i ? t_s[i - 1] : 0;
		for (size_t j = 0; j < i; j++) {
			struct ts_headway h;
			ts_err_init(&quiet);
			if (ts_headway(sets[j], sets[i], &h, &quiet) == TS_OK &&
			    t_s[j] + h.headway_s > t_s[i])
				t_s[i] = t_s[j] + h.headway_s;
		}
	}
	struct ts_headway back;
	ts_err_init(&quiet);
	double h0 = ts_headway(sets[n - 1], sets[0], &back, &quiet) == TS_OK ? back.headway_s : 0;
	*occupation_s = t_s[n - 1] + (h0 > 0 ? h0 : 0);
	return TS_OK;
}
