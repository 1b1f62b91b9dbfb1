/* sim_private.h - what the simulator's files share (sim_force.c, sim_brake.c,
 * sim_drive.c, sim.c): the simulator's state, the layout of the state vector
 * and the root functions, and each layer's entry points. Library-internal. */
#ifndef TRAINSIM_SIM_PRIVATE_H
#define TRAINSIM_SIM_PRIVATE_H

#include "internal.h"
#include "ode.h"
#include "track.h"

enum { Y_S, Y_V, Y_TRAC, Y_BRAKE, Y_ELEC, Y_RES, Y_GRAD, NY };
/* CVODE integrates (s, v) only; the work integrals are quadratures of its
 * dense output over each stretch between two returns (Gauss-Legendre, three
 * points), so their error scales with each stretch's own work, not with the
 * total so far as it would as states under a relative tolerance. */
#define NYC 2
enum { G_EVENT, G_1, G_2, G_3, G_MIN, G_ACC, G_CREEP, G_KINK, G_MINF, NG };

#define STALL_SPEED_MPS 0.01      /* below this while decelerating: stalled */
#define NO_CURVE_Q 1e12           /* v^2 where no braking curve applies (m^2/s^2) */
#define MAX_STEPS_PER_RUN 5000000L
#define MAX_SEGMENT_TIME_S 1e7
#define TS_MAX_THREADS 4
/* Tolerances the simulator's files share, each in its unit: within one, a
 * state that reached a boundary by root-finding or by rounding is on it,
 * not a hair before it (scaled by 1 + |value| where the value may be large) */
/* m: at an event, a braking target, the coasting point or a stretch's start */
#define EPS_POS_M 1e-9
/* m/s: at a ceiling, the minimum speed or a kink of the effort */
#define EPS_SPEED_MPS 1e-9
/* N: a shortfall under the minimum-speed rule larger by no more than this
 * is a tie (the earlier place stays) */
#define EPS_SHORT_N 1e-6
/* the line terms locked between events: gradient, line (curves, switches),
 * aero (the factor on c v^2), open (the open-air share of the headwind terms) */
enum { L_GRAD, L_LINE, L_AERO, L_OPEN, NLOCK };

/* What the runs of a simulator only read: the route and the train, the
 * options, the track as the train meets it, the train's figures, the braking
 * targets and curves, the kinks of the effort.  Built once by ts_sim_new
 * (again by ts_sim_set_train), owned by the simulator, shared by its workers. */
struct sim_setup {
	const struct ts_route *route;
	const struct ts_train *train;
	struct ts_sim_opts o;
	struct ts_track tk;
	/* W_train = d_mech(v) + f_open d_wind(v) + f_aero d_aero(v) (ts_davis_parts) */
	struct ts_davis d_mech, d_wind, d_aero;
	double mass_kg, meff_kg, weight_N, decel_mps2;
	double start_N;       /* basic resistance at rest, starting (ts_phys_start_resistance_N) */
	double start_accel_mps2; /* the minimum starting acceleration (ts_sim_opts) */
	double efficiency, regen_force_N, regen_power_W, regen_eff;
	/* ceiling drops as braking targets: their positions (the suffix minima of
	 * v^2 + 2 b x are each state's, target_kmin) */
	size_t ntargets;
	double *target_x;
	/* braking-force model: the relevant braking curves of every section,
	 * integrated backwards from their targets, in order of position */
	int force_brake;
	double brake_force_N;
	/* the service deceleration capped by the braking force (force_brake
	 * is then set too: the curves are traced, not parabolas) */
	int cap_decel;
	size_t ncurves;
	struct bcurve *curves;
	/* speeds where the available effort has a kink (ts_phys_effort_kinks):
	 * accelerating, CVODE restarts at each, as at a section boundary */
	double *kinks;
	size_t nkinks;
	double f_min_N;       /* the available effort at the minimum speed */
	/* the places timed as the head passes them, in ascending position, each
	 * an event of the integration: the route's passes (kind 0) and the
	 * options' timing points (kind 1), index into either */
	size_t ntp;
	struct sim_tpoint {
		double x;
		int kind;
		size_t index;
	} *tp;
};

/* A simulator's state as one thread runs it: the phase, the locked line
 * terms, the integrator; the simulator itself is the first of them. */
struct ts_sim {
	const struct sim_setup *su; /* read only: the owner's */
	struct sim_setup *own;      /* the owner's setup (NULL in a worker) */
	/* the suffix minimum of v^2 + 2 b x over the braking targets (scale_targets) */
	double *target_kmin;
	const struct bcurve *cur;   /* the curve of the envelope ahead of the head */
	size_t curve_hint;
	double back_vmax, back_smin, back_next;

	/* the current phase */
	enum ts_regime reg;
	double ceiling_mps;   /* C at the head, constant until the next event */
	double brake_k;       /* K of the braking envelope */
	double next_x;        /* next event position (or the segment's end) */
	double seg_end;

	size_t hint[NLOCK][2]; /* profile cursors: gradient, line, aero, open (head, rear) */
	/* The line terms change their law at every event: under the point-mass
	 * model they jump, under the strip model their means over the train turn
	 * a kink.  Between two events the right-hand side keeps the pieces the
	 * phase began in (values, and the means' slopes), so a CVODE step that
	 * reaches past an event before the root is found still integrates the
	 * smooth continuation, the root lands exactly, and no profile lookup is
	 * made on the way. */
	int locked;
	double lock_x;        /* where the lock was taken */
	double lock_val[NLOCK];   /* gradient, line, aero, open values there (strip means
				     or point values) */
	double lock_slope[NLOCK]; /* their slopes in x up to the next event (0 for a point mass) */
	/* the acceleration at the end of CVODE's last step, which the next step's
	 * quadrature starts from (valid while the lock and the regime stay) */
	int end_valid;
	enum ts_regime end_reg;
	double end_x, end_v, end_a;
	/* the minimum-speed rule (ts_sim_opts.min_speed_mps): in force in the
	 * current phase where the ceiling allows the minimum speed V; armed
	 * once the train runs at V or more there (falling below V is then the
	 * rule broken); below V, at v, it must be able to pass every speed up to
	 * V where it is, F(u) >= W(x, u) for u in [v, V] (short_max) */
	int mforce;
	int armed;
	int creep;            /* accelerating below the stall speed: G_CREEP is armed */
	/* CVODE's position state is measured from x0, the head position at the
	 * last (re-)initialisation, so its relative tolerance applies to the
	 * distance run since then, not to the distance from the line's origin
	 * (which loosened it to millimetres tens of kilometres out) */
	double x0;
	double kink_lo, kink_hi; /* the smooth piece of the current phase */
	const struct ts_drive *drive; /* how the current section is driven (NULL: fastest) */
	double coast_x;       /* coasting from here on (INFINITY: never) */
	/* driven by advice (drive->nadvice): the stretch at the head, where it
	 * ends (an event), and in a brake stretch the electric brake at its
	 * limit (ebrake, a coast with that braking force) down to ebrake_floor;
	 * floor_hit is 1 + the stretch whose floor was reached */
	size_t adv_k;
	double adv_end;
	int ebrake;
	double ebrake_floor_mps;
	size_t floor_hit;
	int brake_wait;       /* in a brake stretch, coasting until braking is due
				 (sim_ebrake_due: the root G_KINK) */
	double brake_to_m;    /* that stretch's end */
	double brake_vt_mps;  /* the speed braking aims at there (0 into the stop) */
	double kmin_scale;    /* the ceiling scale target_kmin was made for */
	int end_open;         /* the current section runs through its end */

	struct ts_ode *ode;   /* CVODE on (s - x0, v) */
	long rhs_evals;

	/* Sections between stops are independent (each starts and ends at
	 * standstill): a run may hand some to workers, states of their own
	 * (integrator, phase, braking-target minima) over the owner's setup.
	 * Made on first use, dropped when the train changes. */
	int nworkers;
	struct ts_sim *workers[TS_MAX_THREADS - 1];
};

/* A braking curve v^2 = q(s) into target (x_t, v_t), as points with the
 * slope dq/ds = -2 a_b for cubic Hermite interpolation; s ascending, the
 * curve holds on [s[0], x_t]. */
struct bcurve {
	double x_t, v_t;
	size_t n, cap;
	double *s, *q, *dq;
};

#define TS_REG_BACK ((enum ts_regime)10) /* internal: a braking curve, backwards in time */

struct lock_state {
	double x, val[NLOCK], slope[NLOCK];
};

struct fstate {
	double F, Fb, W, w_train, w_grad, w_line, a;
};

struct shortmax {
	double u, W, F, w_grad;
};

struct run {
	struct ts_sim *s;
	struct ts_sim_result *r;
	double t;
	double y[NY];
	size_t trace_cap;
	int failed_alloc;
	int moved;            /* the train has left its start (entry at speed counts) */
	/* the timed places of the section run (su->tp[pass_k .. pass_end)),
	 * each timed where the head crosses it between the state at the last
	 * row (prev_*) and the next: at the event that stops the integration
	 * there */
	size_t pass_k, pass_end;
	double prev_t, prev_x, prev_v;
};

/* ---- sim_force.c: forces and the locked line terms at a point ---- */

/** Lock the line terms at head position @x, moving in direction @dir. */
void sim_lock_at(struct ts_sim *s, double x, int dir);
/** The lock now in force into *@l. */
void sim_lock_save(const struct ts_sim *s, struct lock_state *l);
/** Put @l back if the lock now in force continues it; returns whether it did. */
int sim_lock_restore_same(struct ts_sim *s, const struct lock_state *l);
/** Position @x (m) as "N.NNN km" into @buf of @n bytes. */
void sim_km(char *buf, size_t n, double x);
/** The available effort at speed @v (N). */
double sim_available(const struct ts_sim *s, double v);
/** The resistance at head position @x and speed @v (N), its parts into *@f. */
double sim_resistance(struct ts_sim *s, double x, double v, struct fstate *f);
/** The forces and the acceleration of regime @reg at (@x, @v) into *@f. */
void sim_forces(struct ts_sim *s, enum ts_regime reg, double x, double v, struct fstate *f);
/** The electric share of braking force @Fb at speed @v (N). */
double sim_electric_brake(const struct ts_sim *s, double Fb, double v);
double sim_ebrake_force(const struct ts_sim *s, double W, double v);
double sim_ebrake_due(struct ts_sim *s, double x, double v, double x_t, double v_t);
/** The effort left over at the stall speed at head position @x (N). */
double sim_creep_margin(struct ts_sim *s, double x);
/** The largest shortfall W - F over [@v, V] at @x (N), where into *@m. */
double sim_short_max(struct ts_sim *s, double x, double v, struct shortmax *m);
/** The resistance at rest of a start at head position @x (N). */
double sim_start_resistance(struct ts_sim *s, double x, struct fstate *f);

/* ---- sim_brake.c: the braking envelope and targets ---- */

/** v^2 of braking curve @c at @x (m^2/s^2; NO_CURVE_Q before it). */
double sim_curve_q(struct ts_sim *s, const struct bcurve *c, double x);
/** v^2 of the braking envelope at @x (m^2/s^2). */
double sim_envelope(struct ts_sim *s, double x);
/** Restart CVODE at time @t from head position and speed @y. */
enum ts_status sim_cv_load(struct ts_sim *s, double t, const double *y, struct ts_err *e);
/** CVODE's head position and speed into @y. */
void sim_cv_fetch(const struct ts_sim *s, double *y);
/** Trace the relevant braking curves of every section (s->curves). */
enum ts_status sim_build_curves(struct ts_sim *s, struct ts_err *e);
/** The targets' K for ceilings scaled by @scale (s->target_kmin). */
void sim_scale_targets(struct ts_sim *s, double scale);
/** The braking targets of the ceiling (s->target_x, s->target_kmin). */
enum ts_status sim_build_targets(struct ts_sim *s, struct ts_err *e);
/** K of the braking envelope ahead of @x. */
double sim_brake_k_at(const struct ts_sim *s, double x);
/** The first braking curve whose target lies ahead of @x (NULL: none). */
const struct bcurve *sim_curve_ahead(const struct ts_sim *s, double x);

/* ---- sim_drive.c: the CVODE section driver ---- */

/** The right-hand side for CVODE (ts_ode_rhs_fn); @data is the ts_sim. */
int sim_rhs(double t, const double *y, double *dy, void *data);
/** The root functions for CVODE (ts_ode_roots_fn); @data is the ts_sim. */
int sim_roots(double t, const double *y, double *g, void *data);
/** A stretch's input energy from its wheel, auxiliary and regenerated energy (J). */
double sim_input_energy(const struct ts_sim *s, double wheel_J, double aux_J, double regen_J);
/** A row of the driving course at the run's state, in regime @reg. */
void sim_record(struct run *u, enum ts_regime reg, double t_aux);
/** Section @i, from standstill at stop @i to standstill at stop @i + 1. */
enum ts_status sim_run_section(struct run *u, size_t i, double t_run0, struct ts_err *e);

#endif
