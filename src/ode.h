/* ode.h - the library's one ODE integrator (ode.c): CVODE behind plain
 * arrays and function pointers, for the simulator, the vertical dynamics
 * and the pitch model; no SUNDIALS type is seen outside ode.c. */
#ifndef TRAINSIM_ODE_H
#define TRAINSIM_ODE_H

#include <stddef.h>

#include "trainsim/status.h"

/**
 * The right-hand side dy/dt = f(t, y): @ydot (n values) from @y (n values)
 * at @t.  Returns 0 on success, < 0 for a failure that ends the
 * integration, > 0 for one CVODE may recover from with a smaller step.
 * @data is ts_ode_spec.data.
 */
typedef int (*ts_ode_rhs_fn)(double t, const double *y, double *ydot, void *data);

/**
 * The root functions g(t, y) into @g (nroots values), whose sign changes
 * (and zeros) ts_ode_step stops at.  Returns 0 on success, < 0 for a
 * failure that ends the integration.
 */
typedef int (*ts_ode_roots_fn)(double t, const double *y, double *g, void *data);

/** What an integrator solves and how closely.  The independent variable t
 * is the caller's (time in s in every caller); y in the caller's units. */
struct ts_ode_spec {
	size_t n;                  /* equations, >= 1 */
	ts_ode_rhs_fn rhs;
	size_t nroots;             /* root functions, 0 for none */
	ts_ode_roots_fn roots;     /* NULL when nroots is 0 */
	void *data;                /* passed to rhs and roots; borrowed, must outlive the
				      integrator */
	double t0;                 /* the initial time */
	const double *y0;          /* n initial values, copied; NULL for zeros */
	double rtol;               /* relative tolerance (> 0) */
	double atol;               /* absolute tolerance of every component (> 0), unless
				      atolv is given */
	const double *atolv;       /* n absolute tolerances, copied; or NULL */
	long max_steps;            /* internal steps one ts_ode_step may take at most */
};

/** An integrator: CVODE's variable-order Adams method with fixed-point
 * iteration (the equations of every caller are not stiff). */
struct ts_ode;

/**
 * A new integrator for @spec at (t0, y0) into *@out (free with ts_ode_free).
 * SUNDIALS never prints: its errors and warnings are caught (SUNDIALS 6
 * and 7 alike) and a failure becomes TS_ERR_SOLVER with CVODE's reason in
 * @e; TS_ERR_NOMEM when memory runs out.  On failure *@out is NULL.
 */
enum ts_status ts_ode_new(const struct ts_ode_spec *spec, struct ts_ode **out, struct ts_err *e);

/** Free @o and everything it owns; NULL is allowed. */
void ts_ode_free(struct ts_ode *o);

/** The state at the time ts_ode_step returned last (or of the last
 * restart): n values owned by @o, valid until ts_ode_free, rewritten by
 * every step. */
const double *ts_ode_y(const struct ts_ode *o);

/**
 * Restart at time @t from state @y (n values, copied; may be ts_ode_y(@o)):
 * a new initial value problem, the method back at first order, the step
 * counter at 0 (after an event that changes the right-hand side).  The
 * root directions and the maximum step stay.  TS_ERR_SOLVER with
 * CVODE's reason in @e on failure.
 */
enum ts_status ts_ode_reinit(struct ts_ode *o, double t, const double *y, struct ts_err *e);

/** The direction of the sign changes each root function stops at (nroots
 * values, copied): +1 rising only, -1 falling only, 0 both (the default).
 * TS_ERR_SOLVER in @e on failure. */
enum ts_status ts_ode_set_root_direction(struct ts_ode *o, const int *dir, struct ts_err *e);

/** Never step past time @t_stop: the step that reaches it returns
 * TS_ODE_AT_STOP, and the stop then lapses.  TS_ERR_SOLVER in @e on
 * failure (a stop behind the current time). */
enum ts_status ts_ode_set_stop_time(struct ts_ode *o, double t_stop, struct ts_err *e);

/** The largest internal step, in units of t (> 0; INFINITY for no limit).
 * TS_ERR_SOLVER in @e on failure. */
enum ts_status ts_ode_set_max_step(struct ts_ode *o, double h_max, struct ts_err *e);

/** How ts_ode_step advances: to @tout (the state there interpolated from
 * CVODE's steps), or by one internal step towards @tout. */
enum ts_ode_mode { TS_ODE_TO_TIME, TS_ODE_ONE_STEP };

/** Where ts_ode_step stopped. */
enum ts_ode_stop {
	TS_ODE_STEPPED,     /* at @tout (TS_ODE_TO_TIME) or after one step (TS_ODE_ONE_STEP) */
	TS_ODE_AT_STOP,     /* at the stop time (ts_ode_set_stop_time) */
	TS_ODE_AT_ROOT,     /* at a root of the root functions: which, ts_ode_roots_found */
	/* CVODE cannot go on from the root it returned last: a root function
	 * that was zero there is zero still just after it ("root found at and
	 * very near t").  Nothing moved: the time and state are the root's.
	 * Recoverable: ts_ode_reinit there goes on, as CVODE leaves a function
	 * that starts at zero inactive; the reason is in ts_ode_why for a
	 * caller that gives up. */
	TS_ODE_CLOSE_ROOTS
};

/**
 * Integrate towards @tout in @mode: the time reached in *@t, the state in
 * ts_ode_y(@o), where it stopped in *@stop.  On failure (too many steps,
 * the error test or the iteration failing, a callback failing)
 * TS_ERR_SOLVER, *@t the time CVODE reached, and @e holds "CVODE failed at
 * T s: REASON (flag N)"; @e may be NULL for a caller that words the
 * failure itself with ts_ode_why.
 */
enum ts_status ts_ode_step(struct ts_ode *o, double tout, enum ts_ode_mode mode, double *t,
			   enum ts_ode_stop *stop, struct ts_err *e);

/** After TS_ODE_AT_ROOT: which root functions have a root there, into
 * @found (nroots values): 0 none, +1 rising, -1 falling. */
void ts_ode_roots_found(const struct ts_ode *o, int *found);

/** The state at time @t inside the last step, from CVODE's interpolating
 * polynomial (dense output), into @y (n values, caller-owned).
 * TS_ERR_SOLVER in @e for a @t outside the last step. */
enum ts_status ts_ode_interpolate(struct ts_ode *o, double t, double *y, struct ts_err *e);

/** Internal steps taken since the last (re)initialisation. */
long ts_ode_steps(const struct ts_ode *o);

/** The reason for the last failure, in CVODE's words with its flag:
 * "FUNCTION: MESSAGE (flag N)" ("integration error (flag N)" when CVODE
 * gave none); "" when nothing failed.  Owned by @o, valid until its next
 * call. */
const char *ts_ode_why(const struct ts_ode *o);

#endif
