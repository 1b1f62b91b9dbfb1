/* ode.c - the one file that talks to SUNDIALS CVODE: the integrator of
 * the simulator (sim_drive.c, sim_brake.c), the vertical dynamics (dynamics.c) and the pitch
 * model (pitch.c), behind ode.h's plain arrays and function pointers.
 *
 *     dy/dt = f(t, y),  y(t0) = y0,  y in R^n
 *
 * integrated by CVODE's variable-order, variable-step Adams-Moulton
 * method (orders 1 to 12), the corrector solved by fixed-point iteration
 * (no Jacobian: none of the callers' equations is stiff).  A step is
 * accepted when its local error estimate d satisfies
 *
 *     sqrt(1/n sum_i (d_i w_i)^2) <= 1,   w_i = 1 / (rtol |y_i| + atol_i)
 *
 * and CVODE stops at the zeros and sign changes of the root functions
 * g_j(t, y), located on its interpolating polynomial of the step.
 *
 * SUNDIALS 6 (Debian 12 ships 6.4.1) and 7 differ in the context and in
 * error reporting: 6 passes every error and warning of a CVODE memory to
 * the handler set with CVodeSetErrHandlerFn (without one it prints to
 * stderr); 7 calls a stack of handlers on the context (by default one that
 * prints to stderr) and writes warnings through the context's logger (by
 * default to stdout).  Here the messages go to the integrator's own
 * buffer under both, so the library never prints, and a failure becomes
 * TS_ERR_SOLVER with CVODE's own reason. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_version.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#if SUNDIALS_VERSION_MAJOR >= 7
#include <sundials/sundials_logger.h>
#endif

#include "ode.h"

/* ode.h hands CVODE's arrays to the callers as double */
_Static_assert(sizeof(sunrealtype) == sizeof(double), "SUNDIALS must be built in double precision");

struct ts_ode {
	SUNContext ctx;
	void *cv;                 /* CVODE's memory */
	N_Vector y;               /* the state CVODE returns */
	N_Vector tmp;             /* dense output */
	SUNNonlinearSolver nls;
	size_t n, nroots;
	ts_ode_rhs_fn rhs;
	ts_ode_roots_fn roots;
	void *data;
	double t;                 /* the time of the last return or restart */
	/* the last return was a root and nothing happened since: the state in
	 * which CVODE checks the root functions again first (see ts_ode_step) */
	int at_root;
	double *root_y;           /* the state at that root */
	char msg[512];            /* CVODE's last error message, "FUNCTION: MESSAGE" */
	char why[600];            /* ts_ode_why */
};

/* ---- CVODE's callbacks ---- */

static int call_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
	struct ts_ode *o = data;
	return o->rhs(t, NV_DATA_S(y), NV_DATA_S(ydot), o->data);
}

static int call_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *data)
{
	struct ts_ode *o = data;
	return o->roots(t, NV_DATA_S(y), g, o->data);
}

/* An error message of CVODE or of SUNDIALS, kept for the failure that
 * follows it.  Warnings are dropped (SUNDIALS 7 never passes them here):
 * the reason for a failure is the failure's own message. */
#if SUNDIALS_VERSION_MAJOR >= 7
static void on_error(int line, const char *func, const char *file, const char *msg,
		     SUNErrCode code, void *data, SUNContext ctx)
{
	(void)line;
	(void)file;
	(void)code;
	(void)ctx;
	struct ts_ode *o = data;
	snprintf(o->msg, sizeof o->msg, "%s: %s", func, msg);
}
#else
static void on_error(int code, const char *module, const char *function, char *msg, void *data)
{
	(void)module;
	struct ts_ode *o = data;
	if (code == CV_WARNING)
		return;
	snprintf(o->msg, sizeof o->msg, "%s: %s", function, msg);
}
#endif

/* ---- failures ---- */

/* ts_ode_why for CVODE's @flag; returns it. */
static const char *fail(struct ts_ode *o, int flag)
{
	snprintf(o->why, sizeof o->why, "%s (flag %d)", o->msg[0] ? o->msg : "integration error",
		 flag);
	return o->why;
}

const char *ts_ode_why(const struct ts_ode *o)
{
	return o->why;
}

/* ---- setup ---- */

/* The context, its messages caught before anything can report one. */
static int context_new(struct ts_ode *o)
{
#if SUNDIALS_VERSION_MAJOR >= 7
	if (SUNContext_Create(SUN_COMM_NULL, &o->ctx))
		return -1;
	/* the handler a context starts with prints errors to stderr */
	if (SUNContext_ClearErrHandlers(o->ctx) || SUNContext_PushErrHandler(o->ctx, on_error, o))
		return -1;
	/* and its logger, in a build that logs warnings (SUNDIALS_LOGGING_LEVEL
	 * 2, the default), writes them to stdout; it takes no empty name to
	 * turn a stream off (it keeps the stream it has), so its error and
	 * warning streams go to the null device.  Best effort: without one,
	 * a warning would print, nothing else changes. */
	SUNLogger log = NULL;
	if (!SUNContext_GetLogger(o->ctx, &log) && log) {
		(void)SUNLogger_SetErrorFilename(log, "/dev/null");
		(void)SUNLogger_SetWarningFilename(log, "/dev/null");
	}
	return 0;
#else
	return SUNContext_Create(NULL, &o->ctx);
#endif
}

/* The tolerances of @sp: one absolute tolerance or one a component. */
static int tolerances(struct ts_ode *o, const struct ts_ode_spec *sp)
{
	if (!sp->atolv)
		return CVodeSStolerances(o->cv, sp->rtol, sp->atol);
	N_Vector av = N_VNew_Serial((sunindextype)o->n, o->ctx);
	if (!av)
		return CV_MEM_FAIL;
	memcpy(NV_DATA_S(av), sp->atolv, o->n * sizeof(double));
	int flag = CVodeSVtolerances(o->cv, sp->rtol, av);
	N_VDestroy(av); /* CVODE keeps a copy */
	return flag;
}

enum ts_status ts_ode_new(const struct ts_ode_spec *sp, struct ts_ode **out, struct ts_err *e)
{
	*out = NULL;
	struct ts_ode *o = calloc(1, sizeof *o);
	if (!o || !(o->root_y = calloc(sp->n, sizeof *o->root_y))) {
		free(o);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	o->n = sp->n;
	o->nroots = sp->nroots;
	o->rhs = sp->rhs;
	o->roots = sp->roots;
	o->data = sp->data;
	o->t = sp->t0;
	enum ts_status st = TS_OK;
	if (context_new(o) || !(o->y = N_VNew_Serial((sunindextype)o->n, o->ctx)) ||
	    !(o->tmp = N_VNew_Serial((sunindextype)o->n, o->ctx)) ||
	    !(o->cv = CVodeCreate(CV_ADAMS, o->ctx))) {
		st = ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot create the integrator");
		goto done;
	}
	if (sp->y0)
		memcpy(NV_DATA_S(o->y), sp->y0, o->n * sizeof(double));
	else
		N_VConst(0, o->y);
	int flag = 0;
#if SUNDIALS_VERSION_MAJOR < 7
	flag = CVodeSetErrHandlerFn(o->cv, on_error, o);
#endif
	if (!flag)
		flag = CVodeInit(o->cv, call_rhs, sp->t0, o->y);
	if (!flag)
		flag = tolerances(o, sp);
	if (!flag)
		flag = CVodeSetUserData(o->cv, o);
	if (!flag && o->nroots)
		flag = CVodeRootInit(o->cv, (int)o->nroots, call_roots);
	if (!flag && !(o->nls = SUNNonlinSol_FixedPoint(o->y, 0, o->ctx)))
		flag = CV_MEM_FAIL;
	if (!flag)
		flag = CVodeSetNonlinearSolver(o->cv, o->nls);
	if (!flag)
		flag = CVodeSetMaxNumSteps(o->cv, sp->max_steps);
	if (flag)
		st = ts_err_set(e, TS_ERR_SOLVER, "CVODE: setup failed: %s", fail(o, flag));
done:
	if (st) {
		ts_ode_free(o);
		return st;
	}
	*out = o;
	return TS_OK;
}

void ts_ode_free(struct ts_ode *o)
{
	if (!o)
		return;
	if (o->cv)
		CVodeFree(&o->cv);
	if (o->nls)
		SUNNonlinSolFree(o->nls);
	if (o->y)
		N_VDestroy(o->y);
	if (o->tmp)
		N_VDestroy(o->tmp);
	if (o->ctx)
		SUNContext_Free(&o->ctx);
	free(o->root_y);
	free(o);
}

const double *ts_ode_y(const struct ts_ode *o)
{
	return NV_DATA_S(o->y);
}

/* ---- between steps ---- */

enum ts_status ts_ode_reinit(struct ts_ode *o, double t, const double *y, struct ts_err *e)
{
	double *z = NV_DATA_S(o->y);
	if (y != z)
		memcpy(z, y, o->n * sizeof(double));
	o->msg[0] = '\0';
	o->at_root = 0;
	o->t = t;
	int flag = CVodeReInit(o->cv, t, o->y);
	if (flag)
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot restart at %.3f s: %s", t,
				  fail(o, flag));
	return TS_OK;
}

enum ts_status ts_ode_set_root_direction(struct ts_ode *o, const int *dir, struct ts_err *e)
{
	o->msg[0] = '\0';
	/* CVODE copies the directions; it only takes them as non-const */
	int flag = CVodeSetRootDirection(o->cv, (int *)dir);
	if (flag)
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot set the root directions: %s",
				  fail(o, flag));
	return TS_OK;
}

enum ts_status ts_ode_set_stop_time(struct ts_ode *o, double t_stop, struct ts_err *e)
{
	o->msg[0] = '\0';
	int flag = CVodeSetStopTime(o->cv, t_stop);
	if (flag)
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot stop at %.3f s: %s", t_stop,
				  fail(o, flag));
	return TS_OK;
}

enum ts_status ts_ode_set_max_step(struct ts_ode *o, double h_max, struct ts_err *e)
{
	o->msg[0] = '\0';
	int flag = CVodeSetMaxStep(o->cv, h_max);
	if (flag)
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot limit the step to %g s: %s",
				  h_max, fail(o, flag));
	return TS_OK;
}

/* ---- steps ---- */

enum ts_status ts_ode_step(struct ts_ode *o, double tout, enum ts_ode_mode mode, double *t,
			   enum ts_ode_stop *stop, struct ts_err *e)
{
	sunrealtype tret = o->t; /* not every failure sets it */
	o->msg[0] = '\0';
	int flag = CVode(o->cv, tout, o->y, &tret, mode == TS_ODE_ONE_STEP ? CV_ONE_STEP : CV_NORMAL);
	if (flag == CV_ILL_INPUT && o->at_root) {
		/* Right after a root return CVODE first checks the root functions
		 * where it stopped (cvRcheck2): one that was zero there and is
		 * zero still a rounding step later is CV_ILL_INPUT ("root found at
		 * and very near t"), before any step is taken.  Its other
		 * CV_ILL_INPUT returns are for arguments this file never gives
		 * (a null vector, a bad task, a tout or stop time outside the
		 * steps taken, a non-positive error weight: the tolerances are
		 * positive), so the flag in this state is that check.  It
		 * interpolated into the state vector: the root's state again. */
		memcpy(NV_DATA_S(o->y), o->root_y, o->n * sizeof(double));
		fail(o, flag);
		*t = o->t;
		*stop = TS_ODE_CLOSE_ROOTS;
		return TS_OK;
	}
	*t = tret;
	if (flag < 0) {
		o->at_root = 0;
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE failed at %.3f s: %s", tret,
				  fail(o, flag));
	}
	o->t = tret;
	o->at_root = flag == CV_ROOT_RETURN;
	if (o->at_root) {
		memcpy(o->root_y, NV_DATA_S(o->y), o->n * sizeof(double));
		*stop = TS_ODE_AT_ROOT;
	} else {
		*stop = flag == CV_TSTOP_RETURN ? TS_ODE_AT_STOP : TS_ODE_STEPPED;
	}
	return TS_OK;
}

void ts_ode_roots_found(const struct ts_ode *o, int *found)
{
	if (CVodeGetRootInfo(o->cv, found))
		memset(found, 0, o->nroots * sizeof *found);
}

enum ts_status ts_ode_interpolate(struct ts_ode *o, double t, double *y, struct ts_err *e)
{
	o->msg[0] = '\0';
	int flag = CVodeGetDky(o->cv, t, 0, o->tmp);
	if (flag)
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE: cannot interpolate at %.3f s: %s", t,
				  fail(o, flag));
	memcpy(y, NV_DATA_S(o->tmp), o->n * sizeof(double));
	return TS_OK;
}

long ts_ode_steps(const struct ts_ode *o)
{
	long n = 0;
	if (CVodeGetNumSteps(o->cv, &n))
		return 0;
	return n;
}
