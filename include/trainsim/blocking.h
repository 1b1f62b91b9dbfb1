/* blocking.h - blocking times of block sections from a run (Pachl, UIC
 * 406), and the least headway between two trains that follows from them:
 * the capacity questions of a line with signals (ts_route.signals). */
#ifndef TRAINSIM_BLOCKING_H
#define TRAINSIM_BLOCKING_H

#include <stddef.h>

#include "trainsim/route.h"
#include "trainsim/sim.h"

/**
 * The blocking time of one block section, from main signal `entry` to the
 * next, `exit` (indices into route->signals), as one train's run uses it.
 * Times in s from the run's first departure; positions in the run's axis.
 */
struct ts_block {
	size_t entry, exit;
	double from_m, to_m;        /* the entry and the exit signal */
	double sight_m;             /* where the approach begins: the entry signal's distant
				       signal (or the entry signal itself without one) less
				       the sighting distance */
	double clear_m;             /* where the head is when the rear has cleared the
				       exit signal's overlap: exit + overlap + train length */
	/* the parts: setup and sight-and-reaction of the entry signal, the
	 * approach (head from sight_m to the entry signal), the running time
	 * (entry to exit signal), the clearing time (exit signal to clear_m),
	 * the exit signal's release time */
	double setup_s, reaction_s, approach_s, running_s, clearing_s, release_s;
	double start_s;             /* the head at sight_m less reaction and setup */
	double end_s;               /* the head at clear_m plus release; NAN: not cleared */
	double blocking_s;          /* end_s - start_s; NAN: not cleared */
	int cleared;                /* 0: the run ends or fails before the rear clears it */
};

/** The blocking times of a run: caller-owned, released by
 * ts_blocking_release (a zeroed struct is allowed). */
struct ts_blocking {
	size_t nblocks;
	struct ts_block *blocks;    /* the blocks the run uses, in running order */
};

/**
 * The head positions a run over @route must time (ts_sim_opts.timing_m) for
 * the blocking times of a train @train_length_m long: four per block
 * section (sight, entry, exit, clear), into @out (4 * (route->nsignals - 1)
 * room, or NULL to count); returns how many.
 */
size_t ts_blocking_points(const struct ts_route *route, double train_length_m, double *out);

/**
 * The blocking time of every block section the run @res uses (those whose
 * exit signal lies beyond its first stop and whose entry signal lies
 * before its last): @res comes from a simulator over @route made with
 * timing_m = the points of ts_blocking_points for @train_length_m, in that
 * order.  A place the head never reached (the run ends in the block, or
 * failed before it) leaves the block not cleared.  Fills @out;
 * TS_ERR_INPUT when @res was not timed so.
 */
enum ts_status ts_blocking_times(const struct ts_route *route, double train_length_m,
				 const struct ts_sim_result *res, struct ts_blocking *out,
				 struct ts_err *e);
void ts_blocking_release(struct ts_blocking *b);

/** The name of block @b over @route, "ENTRY-EXIT" (its signals' names),
 * into @buf of @n bytes. */
void ts_block_name(char *buf, size_t n, const struct ts_route *route, const struct ts_block *b);

/**
 * Run @train over @route (the simulator made with @opts, its timing points
 * those of ts_blocking_points) and fill @out with its blocking times; the
 * run into @res (NULL: not kept).  A run that fails is its error (the
 * simulator's, with the place and cause), @out then holding the blocks of
 * the run up to there: those it cleared, and not cleared the rest.
 */
enum ts_status ts_blocking_run(const struct ts_route *route, const struct ts_train *train,
			       const struct ts_sim_opts *opts, struct ts_blocking *out,
			       struct ts_sim_result *res, struct ts_err *e);

/** The least headway between a train A and a train B after it on the same
 * blocks: the least time between their departures such that no block's
 * blocking time of B begins before A's ends. */
struct ts_headway {
	double headway_s;           /* max over the blocks both clear of end_A - start_B */
	size_t critical;            /* index into @a's blocks of the block that sets it */
	size_t nshared;             /* the blocks both runs clear */
};

/** The headway of B (@b) behind A (@a), both timed over the same route from
 * their own departures; TS_ERR_INPUT when they share no block both clear. */
enum ts_status ts_headway(const struct ts_blocking *a, const struct ts_blocking *b,
			  struct ts_headway *out, struct ts_err *e);

/** Two trains' blocking times overlapping on one block section: trains
 * @a < @b (indices of the set), the block (its entry signal), and the
 * overlap on the clock, from @from_s to @to_s. */
struct ts_conflict {
	size_t a, b;
	size_t entry;               /* the block's entry signal (route->signals) */
	double from_s, to_s;        /* the later start, the earlier end */
	double overlap_s;           /* to_s - from_s, more than 0 */
};

/**
 * The conflicts among the @n blocking-time sets @sets (all over the same
 * route and direction, each shifted by @t0_s[i], e.g. its departure on the
 * clock; @t0_s NULL: as they are): every block two trains both use where
 * their blocking times overlap by more than 0 (a block one does not clear
 * is blocked from its start on).  *@out is the caller's (free), in order of
 * the first train, the second, the block; *@nout how many.
 */
enum ts_status ts_blocking_conflicts(const struct ts_blocking *const *sets, const double *t0_s,
				     size_t n, struct ts_conflict **out, size_t *nout,
				     struct ts_err *e);

/**
 * Compression after UIC 406: the @n trains of @sets (each timed from its
 * own departure) in the order given, each departing as early as its
 * blocking times allow behind all the trains before it,
 *   t_0 = 0,  t_i = max(t_{i-1}, max over j < i of (t_j + h(j, i)))
 * (h the least headway, ts_headway; a pair that shares no block: 0), into
 * @t_s[i]; *@occupation_s the time the compressed pattern takes, until the
 * first train could follow the last again: t_{n-1} + h(n-1, 0).  The
 * capacity consumption of a period T is occupation / T.
 */
enum ts_status ts_blocking_compress(const struct ts_blocking *const *sets, size_t n,
				    double *t_s, double *occupation_s, struct ts_err *e);

#endif
