/* route.h - a line as the train meets it: gradient, curve, speed-limit,
 * stop, tunnel and switch sections, positions in m from the route's start,
 * read from routes/NAME.yaml (optionally with CSV profiles). */
#ifndef TRAINSIM_ROUTE_H
#define TRAINSIM_ROUTE_H

#include <stddef.h>

#include "trainsim/status.h"

/** A piece of a piecewise-constant profile: holds from @from_m to the next piece. */
struct ts_piece {
	double from_m;
	double value;      /* gradient_permille, or limit_mps */
};

/** A section with both ends given. */
struct ts_span {
	double from_m, to_m;
	double value;      /* radius_m (curves), factor (tunnels), permille (switches) */
	/* switches only: a resistance written as a force per mass (daN/t, kN/t,
	 * kg/t), in N per kg of the train, with value 0; it becomes per mille
	 * (1000 N_per_kg / g) with the gravity of the run that meets it */
	double N_per_kg;
};

struct ts_stop {
	double at_m;
	double dwell_s;
	char name[64];
};

/** A main signal, facing one direction of travel, with what a blocking
 * time needs (Pachl, UIC 406): the route's `blocking:` defaults with the
 * signal's own overrides, resolved when the route is read. */
struct ts_signal {
	char name[64];
	double at_m;          /* where it stands, in the route's positions */
	double distant_m;     /* its distant signal this far before it in the direction
				 of travel (0: none; the signal itself is sighted) */
	double sighting_m;    /* the driver sees the distant signal (or the signal)
				 from this far before it */
	double overlap_m;     /* beyond the signal, to be cleared by the rear */
	double setup_s;       /* route setting before the approach begins */
	double reaction_s;    /* sight and reaction */
	double release_s;     /* releasing the block after the rear has cleared */
	int line, col;        /* of the signal in the route file, for messages */
};

struct ts_route {
	char name[128];
	char file[512];
	double length_m;
	size_t ngradients, nlimits, ncurves, nstops, ntunnels, nswitches;
	struct ts_piece *gradients;   /* gradient_permille, + uphill */
	struct ts_piece *limits;      /* limit_mps in the direction of travel: the
					 limits marked both or up (down when reversed) */
	/* the limits of the opposite direction (both + down, or both + up when
	 * reversed), in this route's chainage; NULL (0) when no limit names a
	 * direction, so both directions share limits */
	struct ts_piece *limits_other;
	size_t nlimits_other;
	int reversed;                 /* 1: ts_route_reverse made this from the file's
					 route; positions run from its last stop */
	struct ts_span *curves;       /* radius_m */
	struct ts_span *tunnels;      /* factor on the drag of the train's own speed
					 (no headwind allowance inside) */
	struct ts_span *switches;     /* extra resistance_permille (or N_per_kg) */
	struct ts_stop *stops;
	/* stops of the file's route that this run passes without stopping
	 * (ts_route_serve), strictly between its first and last stop, in
	 * running order, dwell 0; none (0, NULL) for a route as read */
	size_t npasses;
	struct ts_stop *passes;
	/* the main signals for the direction of travel (`signals:` marked up, or
	 * without a direction; down when reversed), in ascending position; a
	 * block section runs from one to the next; and those of the other
	 * direction, in this route's positions (ts_route_reverse swaps the two
	 * and mirrors them) */
	size_t nsignals, nsignals_other;
	struct ts_signal *signals, *signals_other;
};

/** Read a route file; on failure *out is NULL and @e names file:line:col. */
enum ts_status ts_route_load(const char *path, struct ts_route **out, struct ts_err *e);
void ts_route_free(struct ts_route *r);

/**
 * The route run the other way: every position x becomes length - x, a
 * gradient piece [a, b) becomes [L - b, L - a) with the opposite sign,
 * curves, tunnels and switches mirror with their values, the limits become
 * the other direction's (limits_other, or the same limits) mirrored, the
 * stops run backwards with their dwells, the signals become signals_other
 * and signals_other the signals, each mirrored (at -> L - at, ascending
 * again; distant, sighting and overlap kept: they are distances in the
 * direction of travel), and `reversed` flips (reversing
 * twice gives the file's route).  name and file are kept.  *out is the
 * caller's (ts_route_free); on failure it is NULL and @e says why
 * (TS_ERR_NOMEM, or TS_ERR_INPUT for a route that cannot be mirrored).
 */
enum ts_status ts_route_reverse(const struct ts_route *in, struct ts_route **out,
				struct ts_err *e);

/**
 * The route as a train runs it that serves only some of its stops: from stop
 * @first to stop @last of @in (indices into in->stops, first < last), stopping
 * at stop k where @serve[k] is non-zero (@serve: in->nstops flags, first and
 * last always served; NULL: every stop between), and passing the others,
 * which become passes (with the passes of @in between the two).  Profiles,
 * length, chainage and direction are @in's, whole.  *out is the caller's
 * (ts_route_free); on failure it is NULL and @e says why.
 */
enum ts_status ts_route_serve(const struct ts_route *in, size_t first, size_t last,
			      const unsigned char *serve, struct ts_route **out, struct ts_err *e);

/** The passes of section @i (between stops i and i + 1): how many, and the
 * first's index into r->passes into *@first. */
size_t ts_route_section_passes(const struct ts_route *r, size_t i, size_t *first);

/**
 * The route file's own chainage of position @x_m of a run over @r, in m:
 * the position itself on a route run its own way, length_m - x on a
 * reversed one (ts_route_reverse), so that a stop prints at the milepost
 * its route file gives it whichever way the train runs.
 */
double ts_route_chainage(const struct ts_route *r, double x_m);

/** The distance run from @r's first stop to position @x_m of a run over @r,
 * in m: x - stops[0].at_m (0 at the first stop; @r has a stop). */
double ts_route_distance_run(const struct ts_route *r, double x_m);

/** Index of @name among @r's stops (exact), or r->nstops when it has none. */
size_t ts_route_stop_index(const struct ts_route *r, const char *name);

/** Index of the piece holding position @s_m (binary search; 0 before the first). */
size_t ts_route_piece_at(const struct ts_piece *p, size_t n, double s_m);

#endif
