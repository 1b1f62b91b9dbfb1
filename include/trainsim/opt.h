/* opt.h - the questions asked of many simulations, answered with NLopt:
 * the heaviest trailing load behind given locomotives and the steepest
 * gradient a train can take, each in its steady-state textbook form and in
 * its real form over a route or a bank.  No NLopt type appears here. */
#ifndef TRAINSIM_OPT_H
#define TRAINSIM_OPT_H

#include "trainsim/sim.h"
#include "trainsim/stock.h"

/** Search settings: NLopt's relative tolerance on the answer and an
 * evaluation budget (results are reproducible: a deterministic algorithm),
 * and the starting criterion: a start from rest succeeds when the effort at
 * rest exceeds the starting resistance (ts_phys_start_resistance_N) and the
 * gradient and curve resistance by m_eff times min_start_accel_mps2. */
struct ts_opt_opts {
	double xtol_rel;
	int max_evals;
	double min_start_accel_mps2; /* < 0: the train's default (ts_phys_default_start_accel_mps2) */
	int start;               /* steady maxload: the train must also start on the gradient */
};
#define TS_OPT_OPTS_INIT {1e-7, 400, -1, 0}

/** Which constraint binds at the answer. */
enum ts_bind {
	TS_BIND_POWER,           /* the tractive-effort/power limit */
	TS_BIND_ADHESION,
	TS_BIND_MIN_SPEED,       /* the speed falls to the minimum */
	TS_BIND_STALL,           /* the train only just gets over a crest */
	TS_BIND_START,           /* starting from rest at a stop */
	TS_BIND_RUNNING_TIME
};
const char *ts_bind_name(enum ts_bind b);

struct ts_maxload_result {
	double mass_kg;             /* largest trailing mass */
	double wagon_gross_kg;      /* fully loaded wagon: axles x max axle load (or its mass) */
	long wagons;                /* whole fully loaded wagons within mass_kg */
	enum ts_bind limited_by;
	char where[400];            /* the binding place, as a phrase ("at 19.760 km on ...") */
	int evaluations;            /* objective and constraint evaluations (one simulation each on a route) */
	double effort_N, resistance_N; /* steady state: at the answer */
	/* starting (steady --start and route): at the answer, where starting is hardest */
	double start_effort_N, start_resistance_N, start_accel_N;
	double start_accel_mps2;    /* the minimum starting acceleration used */
	double running_time_s;      /* route: of the run at the answer */
	double min_speed_in_force_m; /* route: where the minimum-speed rule applies */
	int nwarnings;              /* criteria that can never come into force, as sentences */
	char warnings[TS_SIM_MAX_WARNINGS][TS_SIM_WARNING_LEN];
};

/**
 * Steady state (seed 7.3): the largest mass of wagon @wagon behind @locos
 * (a train spec) for which the available effort at @speed_mps covers the
 * resistance of locomotives and load on @gradient_permille and a curve of
 * @radius_m (INFINITY: straight).  TS_ERR_PHYSICS when the locomotives
 * alone cannot hold the speed.
 */
enum ts_status ts_opt_maxload_steady(struct ts_stock *stock, const char *locos, const char *wagon,
				     const struct ts_phys_opts *phys, double speed_mps,
				     double gradient_permille, double radius_m,
				     const struct ts_opt_opts *oo, struct ts_maxload_result *res,
				     struct ts_err *e);

/**
 * Along @route: the largest mass for which the run completes, keeps the
 * minimum-speed rule of @so->min_speed_mps (0: none; see ts_sim_opts), the
 * running time is at most @max_time_s (0: none), and the train can start
 * from rest at every stop with the minimum starting acceleration of @oo
 * (when >= 0), else of @so (when >= 0), else the default of the kind of
 * load (0.01 m/s2 behind a wagon, ts_phys_default_start_accel_mps2).  Every
 * evaluation is a simulation on one integrator and one precomputed route.
 */
enum ts_status ts_opt_maxload_route(struct ts_stock *stock, const char *locos, const char *wagon,
				    const struct ts_route *route, const struct ts_sim_opts *so,
				    double max_time_s, const struct ts_opt_opts *oo,
				    struct ts_maxload_result *res, struct ts_err *e);

struct ts_maxgrade_result {
	double gradient_permille;
	enum ts_bind limited_by;
	char where[400];
	int evaluations;
	double effort_N, resistance_N;  /* steady state and start: at the answer */
	double start_accel_N;           /* start: m_eff times the minimum starting acceleration */
	double start_accel_mps2;        /* start: that acceleration */
	double lowest_speed_mps;        /* bank: the lowest speed on the bank at the answer */
};

/** Steady state: the steepest gradient on which @train holds @speed_mps. */
enum ts_status ts_opt_maxgrade_steady(const struct ts_train *train, const struct ts_phys_opts *phys,
				      double speed_mps, double radius_m,
				      const struct ts_opt_opts *oo, struct ts_maxgrade_result *res,
				      struct ts_err *e);

/** Start: the steepest gradient on which @train can start from rest (the
 * starting criterion of @oo), on a curve of @radius_m. */
enum ts_status ts_opt_maxgrade_start(const struct ts_train *train, const struct ts_phys_opts *phys,
				     double radius_m, const struct ts_opt_opts *oo,
				     struct ts_maxgrade_result *res, struct ts_err *e);

/**
 * A bank of @length_m, on a curve of @radius_m over its whole length
 * (INFINITY: straight), entered (head at its foot, the train on level
 * straight track behind) at @entry_mps: the steepest gradient that the train
 * climbs without falling below @min_mps until its rear has passed the top.
 */
enum ts_status ts_opt_maxgrade_bank(const struct ts_train *train, const struct ts_sim_opts *so,
				    double length_m, double radius_m, double entry_mps,
				    double min_mps, const struct ts_opt_opts *oo,
				    struct ts_maxgrade_result *res, struct ts_err *e);

/** Energy-efficient driving of one section with slack.  Caller-owned;
 * release with ts_eco_section_release. */
struct ts_eco_section {
	double scheduled_s;
	double minimum_s, energy_minimum_J;
	double eco_s, energy_eco_J;         /* the best of the ways below */
	struct ts_drive eco;                /* with optimal: eco.advice is @advice */
	const char *eco_method;             /* "optimal", "linear", "mareco" or "minimum" */
	/* The baselines: NAN, with @*_why saying why, where no drive of the kind
	 * arrives on time */
	double linear_s, energy_linear_J;   /* all speeds scaled down until the slack is used */
	struct ts_drive linear;
	const char *linear_why;
	double mareco_s, energy_mareco_J;   /* cruise, then coast; cruise speed bisected */
	struct ts_drive mareco;
	const char *mareco_why;
	/* the optimal drive (optimal control of the model) as driver advice, and
	 * its own figures (NAN where it found none on time, @optimal_why) */
	double optimal_s, energy_optimal_J;
	const char *optimal_why;
	size_t nadvice;
	struct ts_advice *advice;           /* owned */
	int evaluations;                    /* section simulations in all */
};
/** Free what @s holds (its advice) and zero it; a zeroed struct is allowed. */
void ts_eco_section_release(struct ts_eco_section *s);

/**
 * Drive section @i of @sim's route so that it takes at most @scheduled_s
 * with the least input energy: the optimal drive of the model (full
 * effort, holding, coasting, braking with the electric brake where it
 * pays), found by dynamic programming over distance and speed and handed
 * out as driver advice (@out->advice), which the simulator drives and
 * which is tuned until it arrives within 0.01 s before @scheduled_s (or
 * earlier, where the optimum does); beside it two baselines, reported too.
 * Without slack the section is driven in minimum time.  @oo is not used.
 * Release @out with ts_eco_section_release, also after a failure.
 */
enum ts_status ts_opt_eco_section(struct ts_sim *sim, const struct ts_route *route,
				  const struct ts_train *train, size_t i, double scheduled_s,
				  const struct ts_opt_opts *oo, struct ts_eco_section *out,
				  struct ts_err *e);

/* ---- load tables: the steady answers over lists of gradients and speeds ---- */

/** The most gradients or speeds a table takes. */
#define TS_OPT_TABLE_MAX 64

/** One cell of a load table: the steady answer at one gradient and speed. */
struct ts_maxload_cell {
	double gradient_permille, speed_mps;
	int hauls;                    /* 0: the locomotives alone cannot hold the speed here */
	struct ts_maxload_result res; /* hauls: ts_opt_maxload_steady's answer; else mass 0,
					 wagons 0, effort_N and resistance_N of the
					 locomotives alone, limited_by their governing effort
					 limit and where the reason, a sentence */
};

/** A load table, caller-owned: filled by ts_opt_maxload_table, freed by
 * ts_opt_maxload_table_release. */
struct ts_maxload_table {
	char *locos, *wagon;          /* copies of the train spec and the wagon id */
	double radius_m;              /* INFINITY: straight track */
	double wagon_gross_kg;        /* fully loaded wagon, as in ts_maxload_result */
	size_t ngradients, nspeeds;
	double *gradients_permille;   /* [ngradients], in the order given */
	double *speeds_mps;           /* [nspeeds], in the order given */
	struct ts_maxload_cell *cells; /* [ngradients * nspeeds], by gradient then speed:
					  gradient i, speed j at cells[i * nspeeds + j] */
	int evaluations;              /* of all cells */
	int start;                    /* every cell also started from rest (ts_opt_opts.start) */
};

/**
 * The load table of wagon @wagon behind @locos: for each of the
 * @ngradients gradients (per mille, + uphill) and each of the @nspeeds
 * speeds (m/s, > 0), the steady answer of ts_opt_maxload_steady on a curve
 * of @radius_m (INFINITY: straight).  Lists hold 1 to TS_OPT_TABLE_MAX
 * finite values without duplicates, gradients within +-1000 per mille;
 * else TS_ERR_INPUT.  A cell where the locomotives alone cannot hold the
 * speed is an answer (hauls 0), not a failure.  Fills *@t (its old content
 * is overwritten, not freed); on failure *@t holds nothing.  The arrays
 * are copied.
 */
enum ts_status ts_opt_maxload_table(struct ts_stock *stock, const char *locos, const char *wagon,
				    const struct ts_phys_opts *phys,
				    const double *gradients_permille, size_t ngradients,
				    const double *speeds_mps, size_t nspeeds, double radius_m,
				    const struct ts_opt_opts *oo, struct ts_maxload_table *t,
				    struct ts_err *e);
/** Free what @t holds and leave it empty; a zeroed or empty table is fine. */
void ts_opt_maxload_table_release(struct ts_maxload_table *t);

/** One cell of a gradient table: the steepest gradient held at one speed. */
struct ts_maxgrade_cell {
	double speed_mps;
	int found;                      /* 0: no steepest gradient within +-1000 per mille */
	struct ts_maxgrade_result res;  /* found: ts_opt_maxgrade_steady's answer; else
					   where: the reason, a sentence */
};

/** A gradient table, caller-owned: filled by ts_opt_maxgrade_table, freed
 * by ts_opt_maxgrade_table_release. */
struct ts_maxgrade_table {
	char *train;                  /* a copy of the train's spec */
	double mass_kg;               /* of the train */
	double radius_m;
	size_t nspeeds;
	struct ts_maxgrade_cell *cells; /* [nspeeds], in the order given */
	int evaluations;
};

/**
 * The steepest gradient on which @train holds each of the @nspeeds speeds
 * (m/s, > 0; 1 to TS_OPT_TABLE_MAX, no duplicates, else TS_ERR_INPUT) on a
 * curve of @radius_m: ts_opt_maxgrade_steady per speed.  Fills *@t as
 * ts_opt_maxload_table does.
 */
enum ts_status ts_opt_maxgrade_table(const struct ts_train *train, const struct ts_phys_opts *phys,
				     const double *speeds_mps, size_t nspeeds, double radius_m,
				     const struct ts_opt_opts *oo, struct ts_maxgrade_table *t,
				     struct ts_err *e);
/** Free what @t holds and leave it empty. */
void ts_opt_maxgrade_table_release(struct ts_maxgrade_table *t);

#endif
