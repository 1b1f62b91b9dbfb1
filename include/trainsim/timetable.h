/* timetable.h - a train's schedule over a route (timetables/NAME.yaml):
 * scheduled times at every stop, an optional required running-time
 * supplement, and the check of every section against the technical minimum
 * running time, with energy-efficient driving where there is slack. */
#ifndef TRAINSIM_TIMETABLE_H
#define TRAINSIM_TIMETABLE_H

#include <stddef.h>

#include "trainsim/blocking.h"
#include "trainsim/opt.h"
#include "trainsim/sim.h"

struct ts_tt_stop {
	char name[64];
	int line, col;         /* of the name in the file, for messages */
	size_t route_stop;     /* index in the route (after ts_timetable_bind) */
	double arrive_s;       /* seconds since midnight; NAN at the first stop */
	double depart_s;       /* NAN at the last stop */
	int arrive_line, arrive_col;  /* of the arrival time, for messages */
	double min_dwell_s;    /* the least a late train dwells here: after
				  ts_timetable_bind the stop's 'min_dwell', else the
				  timetable's, else the route's dwell, at most the
				  scheduled dwell; NAN at the first and last stop */
	int dwell_from_route;  /* neither 'depart' nor 'dwell' given: depart_s is NAN
				  until ts_timetable_bind sets it to the arrival plus
				  the route's dwell there */
};

/** A stop the timetable passes without stopping, with a passing time to
 * check (a 'pass' entry). */
struct ts_tt_pass {
	char name[64];
	int line, col;         /* of the name, for messages */
	double pass_s;         /* scheduled passing time, s since midnight */
	int pass_line, pass_col;  /* of the time */
	size_t after;          /* the index in stops[] of the stop before it */
	size_t route_pass;     /* index in the run's route's passes (ts_timetable_route) */
};

struct ts_timetable {
	char name[128];
	char file[512];
	char train[512];       /* a spec, or the path of a train file */
	int train_line, train_col;  /* of the spec's first character, for messages */
	char route[1024];      /* path of the route file */
	int reverse;           /* direction: reverse, the route run the other way
				  (ts_route_reverse before ts_timetable_bind) */
	int direction_given;   /* the file said 'direction'; without, the order of the
				  stops says it (ts_timetable_route) */
	int reverse_from_order; /* ts_timetable_route found the stops in the route's
				   reverse order, and ran it the other way */
	/* the required running-time supplement (UIC 451-1): a share of the
	 * minimum running time, a time per distance, or both summed */
	int has_supplement;
	double supplement_percent;       /* % of the minimum running time */
	double supplement_s_per_100km;   /* s per 100 km of the section */
	double min_dwell_s;    /* the timetable's 'min_dwell', NAN without one */
	size_t nstops;
	struct ts_tt_stop *stops;  /* the stops it serves, in running order */
	size_t npasses;
	struct ts_tt_pass *passes; /* the passing times it checks, in running order */
};

/** Read a timetable; its route and train paths are made relative to the
 * file's directory.  The stops are checked against @route by
 * ts_timetable_bind. */
enum ts_status ts_timetable_load(const char *path, struct ts_timetable **out, struct ts_err *e);
void ts_timetable_free(struct ts_timetable *t);

/**
 * The route timetable @t runs and its stops bound to it: @route (as read)
 * run the other way when @reverse is set, the file says direction:
 * reverse, or, without a direction, its stops come in the route's reverse
 * order; from its first stop to its last, stopping at the stops it lists
 * and passing the route's others (ts_route_serve); then ts_timetable_bind.
 * *@out is the caller's (ts_route_free); on failure NULL, and @e names the
 * timetable's file, line and column (an unknown stop, one out of order).
 */
enum ts_status ts_timetable_route(struct ts_timetable *t, const struct ts_route *route,
				  int reverse, struct ts_route **out, struct ts_err *e);

/** Match the timetable's stops to @route's (every route stop, in order),
 * and give a stop without 'depart' or 'dwell' the route's dwell there
 * (an error when the next arrival is then not after its departure). */
enum ts_status ts_timetable_bind(struct ts_timetable *t, const struct ts_route *route,
				 struct ts_err *e);

/** A time of day as a timetable writes it, "hh:mm:ss" or "hh:mm" (hours 0
 * to 47), optionally "+d" (d days later, 0 to 6), in s since the first
 * midnight; -1 when it is not one. */
double ts_clock_parse(const char *s);

/** A supplement as a timetable writes it: "7 %", "3 min/100km" or both
 * summed, "5 % + 1 min/100km" (each 0 or more) into *@percent and
 * *@s_per_100km (0 for the one not given); 0, or -1 when it is not one. */
int ts_supplement_parse(const char *s, double *percent, double *s_per_100km);

/** Format seconds since midnight as hh:mm:ss (rounded to the second); no
 * time (NaN) as the empty text. */
void ts_clock(char *buf, size_t n, double s);

/* ---- the check (timetable_check.c) ---- */

/** One section of a checked timetable, from stop i to stop i + 1. */
struct ts_tt_section {
	double scheduled_s;    /* scheduled arrival - scheduled departure */
	double allowed_s;      /* scheduled arrival - when the train really left (later than
				  scheduled after an infeasible section): what it may take */
	double required_s;     /* the required running-time supplement (0 without one) */
	double late_s;         /* the driven run's arrival after the scheduled one, from
				  this section or carried in from an earlier one; 0 when
				  on time or early */
	struct ts_eco_section eco;  /* minimum_s and energy_minimum_J; with eco the eco
				       driving and its two simpler ways beside it; without,
				       eco_s and energy_eco_J are the minimum's, eco is
				       TS_DRIVE_INIT and the rest 0 (eco_method NULL) */
};

/** A stop the run passes (the route's passes, ts_route_serve): when the
 * minimum-time and the driven run pass it, on the clock, and how fast. */
struct ts_tt_pass_check {
	const char *name;      /* borrowed from the route */
	size_t section;        /* the section it lies in */
	double position_m;
	double scheduled_s;    /* the timetable's passing time; NAN without one */
	double earliest_s;     /* the scheduled departure before it plus the minimum-time
				  run's time to it: the earliest it can be passed */
	double minimum_s, driven_s;          /* the two runs' clock times there */
	double minimum_speed_mps, driven_speed_mps;
	double late_s;         /* driven_s after scheduled_s (0 when on time, early or
				  without a passing time) */
};

/** What to check (init with TS_TT_CHECK_OPTS_INIT). */
struct ts_tt_check_opts {
	struct ts_sim_opts sim;  /* the options the section simulator was made with; the
				    recorded runs use them with record on */
	struct ts_opt_opts opt;  /* the eco search's settings */
	int eco;                 /* drive each section with slack for the least energy
				    while arriving on time (ts_opt_eco_section) */
	int record;              /* also run the whole driven course with record on */
	int record_fastest;      /* with record and eco, also the minimum-time course */
	int blocking;            /* the blocking times of the driven run over the route's
				    block sections (ts_blocking_times; on the clock) */
};
#define TS_TT_CHECK_OPTS_INIT {TS_SIM_OPTS_INIT, TS_OPT_OPTS_INIT, 0, 0, 0, 0}

/** A checked timetable: caller-owned, filled by ts_timetable_check, freed by
 * ts_timetable_check_release.  Times in s, clock times in s since midnight,
 * energies in J (input energy: pantograph or fuel). */
struct ts_tt_check {
	int eco;                        /* the sections were driven for the least energy */
	size_t nsections;               /* the timetable's stops less one */
	struct ts_tt_section *sections; /* [nsections] */
	struct ts_drive *drives;        /* [nsections]: each section's eco drive, or
					   TS_DRIVE_INIT without eco */
	/* The clock times at each of the nsections + 1 stops of the
	 * minimum-time run and of the driven run: each departs on time, and
	 * from each stop at the later of its scheduled departure and its
	 * arrival plus the stop's min_dwell_s.
	 * The arrival at the first stop and the departure from the last are
	 * NAN. */
	double *minimum_arrival_s, *minimum_departure_s;
	double *driven_arrival_s, *driven_departure_s;
	size_t npasses;                  /* the route's passes */
	struct ts_tt_pass_check *passes; /* [npasses] */
	struct {
		double scheduled_s, minimum_s, eco_s;
		double energy_minimum_J, energy_eco_J, energy_linear_J, energy_mareco_J;
		int feasible;           /* every section's scheduled time is at least its
					   minimum */
	} totals;
	/* with record: the course driven as @drives, and with record_fastest
	 * and eco the minimum-time course, both over the route with the
	 * timetable's dwells at its stops (whose names they borrow from the
	 * route); zeroed otherwise */
	struct ts_sim_result driven, fastest;
	/* with blocking: the driven run's blocking times, start_s and end_s on
	 * the clock (s since midnight); zeroed otherwise */
	struct ts_blocking blocking;
};

/**
 * Check timetable @tt (bound to @route by ts_timetable_bind) for @train:
 * every section against the technical minimum running time of @sim (made
 * by ts_sim_new for @route and @train with @o->sim), each section allowed
 * until its scheduled arrival counted from when the train really left,
 * the required supplement of @tt (a share of the minimum time, or minutes
 * per 100 km of the section), the clock times of both runs and the
 * totals; with @o->eco each section with slack driven for the least
 * energy.  A late train dwells at least each stop's min_dwell_s (set by
 * ts_timetable_bind) and leaves at the later of that and its scheduled
 * departure; the recorded courses dwell as their clock times say; every
 * pass of @route is timed in both runs, and a passing time of @tt earlier
 * than possible (before earliest_s) is TS_ERR_INPUT at its place in the
 * file; @route is not changed.  Fills @out (release with
 * ts_timetable_check_release, also after a failure, which leaves what was
 * done); a section the train cannot run is the simulator's error.
 */
enum ts_status ts_timetable_check(struct ts_sim *sim, const struct ts_timetable *tt,
				  const struct ts_route *route, const struct ts_train *train,
				  const struct ts_tt_check_opts *o, struct ts_tt_check *out,
				  struct ts_err *e);
/** Free what @c holds and zero it; a zeroed struct is allowed. */
void ts_timetable_check_release(struct ts_tt_check *c);

/* ---- building one (timetable_build.c) ---- */

/** How to build a timetable (init with TS_TT_BUILD_OPTS_INIT). */
struct ts_tt_build_opts {
	double depart_s;              /* from the first stop, s since midnight */
	double supplement_percent;    /* of each section's minimum running time */
	double supplement_s_per_100km; /* per 100 km of the section */
	double round_s;               /* arrivals, departures and passing times rounded up
					 to a multiple of this on the clock (> 0) */
	double dwell_s;               /* at every stop between; NAN: the route's dwell */
};
#define TS_TT_BUILD_OPTS_INIT {0, 0, 0, 1, NAN}

/**
 * A timetable for the train of @sim over its route @rt (the route it runs:
 * ts_route_serve's stops and passes) from the minimum running time: section
 * i is scheduled for
 *   T_i = T_min,i (1 + p / 100) + q d_i / 100 km    (UIC 451-1)
 * from the departure, the arrival rounded up to the step, the departure
 * after the dwell rounded up; a pass at tau from the departure in the
 * minimum-time run is scheduled at the departure plus tau T_i / T_min,i,
 * rounded up (left without a time when that is not before the arrival).
 * Every scheduled time is at least the minimum, so the timetable is
 * feasible by construction.  Fills *@out (name, stops, passes with
 * route_stop and route_pass set, the supplement; file, train and route
 * empty: the caller's to set); the caller frees it (ts_timetable_free).
 * @min_s, when not NULL, gets each section's minimum running time.
 */
enum ts_status ts_timetable_build(struct ts_sim *sim, const struct ts_route *rt,
				  const struct ts_tt_build_opts *o, struct ts_timetable **out,
				  double *min_s, struct ts_err *e);

/** A clock time as a timetable file writes it: hh:mm:ss, and from 24 h on
 * hh:mm:ss+d (d days later); rounded to the second. */
void ts_clock_day(char *buf, size_t n, double s);

#endif
