/* sim.h - the technical minimum running time of a train over a route and
 * the energy it takes: full effort, speed hold at the ceiling, braking
 * curves into every lower limit and every stop, integrated with SUNDIALS
 * CVODE (no SUNDIALS type appears here). */
#ifndef TRAINSIM_SIM_H
#define TRAINSIM_SIM_H

#include <stddef.h>

#include "trainsim/physics.h"
#include "trainsim/route.h"

enum ts_mass_model { TS_MASS_STRIP, TS_MASS_POINT };

enum ts_regime { TS_REG_ACCEL, TS_REG_HOLD, TS_REG_COAST, TS_REG_BRAKE, TS_REG_DWELL };
const char *ts_regime_name(enum ts_regime r);

struct ts_sim_opts {
	struct ts_phys_opts phys;
	enum ts_mass_model mass_model;
	double rtol;              /* CVODE relative tolerance: more than 0 and less
				     than TS_SIM_RTOL_MAX (TS_SIM_OPTS_INIT: 1e-8) */
	int record;               /* keep the driving course (trace) */
	double min_speed_mps;     /* > 0: the minimum-speed rule.  Wherever the ceiling
				     allows this speed and the train runs under full
				     effort, it must run at least this fast, or, below it
				     (after a stop or a lower limit), be able to pass it
				     where it is: its available effort at this speed must
				     cover the resistance at this speed there.  Braking
				     into a stop or a lower limit is exempt. */
	int min_speed_measure;    /* 1: only measure how the rule is kept (the min_speed_*
				     results); 0: fail the run where it is broken */
	double entry_speed_mps;   /* speed at the first stop (0: departs from rest) */
	int open_end;             /* 1: run through the last stop instead of stopping */
	int find_crests;          /* 1: find the lowest speeds at which the train starts to
				     gain again (crest_speed_mps; costs a force evaluation
				     at each root check) */
	int threads;              /* sections between stops run at once on up to this many
				     threads (0: the machine's cores, at most 4; 1: one);
				     the results are the same to the bit */
	double min_start_accel_mps2; /* a start from rest at a stop must leave this
					acceleration over the starting resistance, gradient
					and curve (< 0: the train's default,
					ts_phys_default_start_accel_mps2; 0: the physics alone) */
	/* head positions to time (ts_sim_result.timing), in any order, borrowed:
	 * each is an event of the integration, so the time is the course's own
	 * at that place; the route's passes are timed the same way */
	const double *timing_m;
	size_t ntiming;
};
#define TS_SIM_OPTS_INIT {TS_PHYS_OPTS_INIT, TS_MASS_STRIP, 1e-8, 0, 0, 0, 0, 0, 0, 0, -1, NULL, 0}
/* ts_sim_new refuses an rtol of this or more (the command line's --rtol
 * takes 1e-14 to 1e-3) */
#define TS_SIM_RTOL_MAX 1e-2

/** One row of the driving course: an integrator output point or an event. */
struct ts_trace_row {
	double t_s, s_m, v_mps, a_mps2;
	enum ts_regime regime;
	double effort_N, brake_N;
	double w_train_permille, w_gradient_permille, w_curve_permille;
	double power_W;          /* at the wheel, traction minus braking */
	double energy_J;         /* cumulative input energy (pantograph or fuel) */
};

struct ts_stop_result {
	const char *name;        /* borrowed from the route */
	double position_m, arrival_s, departure_s;
	double stop_error_m;     /* |where the head stopped - the stop| before snapping */
};

/** A stop the run passes without stopping (ts_route.passes): when and how
 * fast the head passes it; NAN for one the run did not reach. */
struct ts_pass_result {
	const char *name;        /* borrowed from the route */
	double position_m, time_s, speed_mps;
};

struct ts_section_result {
	size_t from, to;         /* stop indices */
	double distance_m, running_time_s;
	double energy_wheel_J, energy_braking_J, energy_regen_J, energy_aux_J, energy_input_J;
};

/** One piece of the speed ceiling: from @from_m (head position, m along the
 * route) to the next piece's from_m the head may run at most @speed_mps
 * (the lowest limit under the whole train and the train's own maximum). */
struct ts_ceiling_piece {
	double from_m, speed_mps;
};

#define TS_SIM_MAX_WARNINGS 4
#define TS_SIM_WARNING_LEN 480

struct ts_sim_result {
	double run_time_s;       /* first departure to last arrival, dwells included */
	double running_time_s;   /* moving time only */
	double distance_m, max_speed_mps;
	double energy_wheel_J;   /* traction work at the wheel */
	double energy_braking_J; /* braking work (electric + friction) */
	double energy_electric_brake_J;
	double energy_regen_J;   /* returned to the line */
	double energy_aux_J;
	double energy_input_J;   /* pantograph or fuel */
	double energy_resistance_J; /* work against train, curve and switch resistance */
	double energy_gradient_J;   /* work against gradient resistance (integrated) */
	double energy_potential_J;  /* the same in closed form from the profile */
	double energy_kinetic_J;    /* change of kinetic energy (effective mass) */
	double max_overspeed_mps;   /* highest v - ceiling seen (<= 0 when never above) */
	double min_speed_low_mps;   /* lowest speed under full effort after reaching the
				       minimum speed where the rule is in force, and before
				       braking (INFINITY when never reached) */
	double min_speed_low_at_m;  /* where */
	double min_speed_low_gradient_permille;
	/* Below the minimum speed V where the rule is in force, at speed v: the
	 * largest shortfall W(u) - F(u) of the available effort against the
	 * resistance at any speed u from v to V (-INFINITY when the train never
	 * ran there below V), its place, the train's speed v there, the speed u
	 * and W(u), F(u).  Positive: the train cannot pass u there, so never
	 * reaches V. */
	struct ts_speed_short {
		double short_N, at_m, gradient_permille, v_mps, speed_mps, needs_N, has_N;
	} min_speed_short;
	double min_speed_in_force_m; /* length of the route between its first and last stop
					where the ceiling allows the minimum speed */
	/* service braking held below its deceleration by the braking force (a
	 * descent): the distance braked so, the first place and its gradient,
	 * the lowest deceleration, its place and gradient (brake_capped_m 0:
	 * never) */
	double brake_capped_m, brake_capped_at_m, brake_capped_gradient_permille;
	double brake_capped_decel_mps2, brake_capped_decel_at_m, brake_capped_decel_gradient_permille;
	int nwarnings;              /* criteria that can never come into force, and where the
				       model had to give way (braking), as sentences */
	char warnings[TS_SIM_MAX_WARNINGS][TS_SIM_WARNING_LEN];
	double crest_speed_mps;     /* lowest speed at which the train, losing speed under
				       full effort, starts to gain again (INFINITY: never) */
	double crest_at_m;
	/* why a run failed (TS_ERR_PHYSICS): where, on what, with which forces */
	int stalled, cannot_start, below_min_speed, cannot_brake;
	int cannot_reach_min_speed; /* below_min_speed's other kind: below V, cannot pass it */
	double failed_at_m, failed_gradient_permille, failed_needs_N, failed_has_N;
	double lowest_speed_mps;    /* lowest speed while moving between the first
				       departure and the last braking (open_end: whole run) */
	double lowest_speed_at_m;
	double max_stop_error_m;
	int diesel;
	long steps, rhs_evals, root_evals, reinits;
	size_t nstops, nsections;
	struct ts_stop_result *stops;
	size_t npasses;          /* the route's passes, in order: time_s from the run's
				    start like arrival_s */
	struct ts_pass_result *passes;
	/* when the head passes each of ts_sim_opts.timing_m (in its order; name
	 * NULL): the first time it is there moving on, s from the run's start
	 * (a place at a stop: when the train leaves it; before the first stop:
	 * 0); NAN where the run never gets */
	size_t ntiming;
	struct ts_pass_result *timing;
	struct ts_section_result *sections;
	size_t ntrace;
	struct ts_trace_row *trace;
	/* The speed ceiling the run used, kept with the driving course (record;
	 * else 0 and NULL): pieces in ascending from_m, the first holding from
	 * the start of the route, the last to its end; before a drive's cap or
	 * scale (ts_drive), with the train length and maximum of this run's
	 * train.  Freed by ts_sim_result_release. */
	size_t nceiling;
	struct ts_ceiling_piece *ceiling;
};

/** What a driver does over a stretch of advice (ts_advice). */
enum ts_action {
	TS_ACT_POWER, /* full effort up to the speed given, then hold it */
	TS_ACT_HOLD,  /* hold the speed given (effort or brakes as the line needs) */
	TS_ACT_COAST, /* no effort; brakes only to keep to the ceiling */
	TS_ACT_BRAKE  /* the electric (regenerative) brake at its limit, down to the
			 speed given, then coast; without one, coast */
};
const char *ts_action_name(enum ts_action a);

/**
 * One stretch of driver advice: from head position @from_m to @to_m (m,
 * @from_m < @to_m), @action, with @speed_mps the speed to power up to or
 * hold (power, hold: 0 means the ceiling), or the speed expected at @to_m
 * (coast) or braked to (brake).  Everywhere the train keeps to the ceiling
 * and brakes into lower limits and the stop as the braking curves ask.  A
 * train above the speed of a power or hold stretch holds the speed it has.
 */
struct ts_advice {
	double from_m, to_m;
	enum ts_action action;
	double speed_mps;
};

/**
 * How to drive one section between stops, for timetables with slack: speeds
 * capped at @cruise_mps (0: no cap) and at @ceiling_scale times the ceiling
 * (1: the ceiling itself), and from @coast_from_m on (INFINITY: never) no
 * traction: the train coasts, braking only to hold a limit downhill and into
 * the stop.  With @nadvice > 0 the section is driven by @advice instead
 * (borrowed; stretches in order; where none applies, full effort), and
 * @cruise_mps and @coast_from_m are not used.
 */
struct ts_drive {
	double cruise_mps;
	double ceiling_scale;
	double coast_from_m;
	size_t nadvice;
	const struct ts_advice *advice;
};
#define TS_DRIVE_INIT {0, 1, INFINITY, 0, NULL}

/** Opaque run setup: the route's precomputed data and the integrator's memory. */
struct ts_sim;

/**
 * Prepare runs of @train over @route.  Both are borrowed and must outlive
 * the handle; @opts is copied.  TS_ERR_INPUT for an @opts->rtol that is
 * not more than 0 and less than TS_SIM_RTOL_MAX (0 is no default: start
 * from TS_SIM_OPTS_INIT).  On failure *out is NULL.
 */
enum ts_status ts_sim_new(const struct ts_route *route, const struct ts_train *train,
			  const struct ts_sim_opts *opts, struct ts_sim **out, struct ts_err *e);
void ts_sim_free(struct ts_sim *s);

/**
 * Use @train (borrowed) for the next runs on the same route, keeping the
 * integrator's memory: for searches over many trains.
 */
enum ts_status ts_sim_set_train(struct ts_sim *s, const struct ts_train *train, struct ts_err *e);

/** Starting at the stops: the stop (index) where starting from rest is hardest. */
struct ts_start_check {
	size_t stop;             /* index of the worst stop */
	double resistance_N;     /* at rest there: starting resistance, gradient and curve */
	double accel_mps2;       /* the minimum starting acceleration */
	double accel_N;          /* m_eff times it */
	double needs_N, has_N;   /* resistance_N + accel_N, available effort at rest */
	double gradient_permille;
};
/** Check every stop the train departs from (all but the last): the effort at
 * rest must exceed the starting resistance (ts_phys_start_resistance_N) and
 * the gradient and curve resistance under the train by m_eff times the
 * minimum starting acceleration (ts_sim_opts). */
void ts_sim_start_check(struct ts_sim *s, struct ts_start_check *out);

/**
 * Run from standstill at the first stop to standstill at the last.  Fills
 * @res (release with ts_sim_result_release).  A train that stalls or cannot
 * start is TS_ERR_PHYSICS with the place and cause in @e; @res then holds
 * the run up to that point.
 */
enum ts_status ts_sim_run(struct ts_sim *s, struct ts_sim_result *res, struct ts_err *e);
void ts_sim_result_release(struct ts_sim_result *res);

/** The same run with a way of driving each section (@drives: one per
 * section, or NULL for the minimum-time run). */
enum ts_status ts_sim_run_drive(struct ts_sim *s, const struct ts_drive *drives,
				struct ts_sim_result *res, struct ts_err *e);

/** Only section @i (from stop i to stop i + 1), driven as @d (NULL: minimum
 * time): for searches that change one section at a time. */
enum ts_status ts_sim_run_section(struct ts_sim *s, size_t i, const struct ts_drive *d,
				  struct ts_section_result *out, struct ts_err *e);

/** The same, and each pass of the section (ts_route_section_passes) into
 * @passes (as many; time_s from the section's departure), which may be
 * NULL.  (The timing points of ts_sim_opts are timed only by whole runs.) */
enum ts_status ts_sim_run_section_passing(struct ts_sim *s, size_t i, const struct ts_drive *d,
					  struct ts_section_result *out,
					  struct ts_pass_result *passes, struct ts_err *e);

#endif
