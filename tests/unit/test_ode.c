/* test_ode.c - the ODE wrapper (src/ode.c) against closed forms: decay to
 * a time, one step at a time with dense output, a root, a stop time, the
 * recoverable close-roots case told by its flag and state, and failures
 * turned into messages while SUNDIALS prints nothing. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ode.h"

/* y' = -y: y = y0 e^-(t - t0) */
static int decay(double t, const double *y, double *dy, void *data)
{
	(void)t;
	(void)data;
	dy[0] = -y[0];
	return 0;
}

/* g = y - 1/2: y0 = 1 reaches it at t = ln 2 */
static int half(double t, const double *y, double *g, void *data)
{
	(void)t;
	(void)data;
	g[0] = y[0] - 0.5;
	return 0;
}

/* y' = 1: y = y0 + (t - t0), which Adams integrates exactly */
static int unit_rate(double t, const double *y, double *dy, void *data)
{
	(void)t;
	(void)y;
	(void)data;
	dy[0] = 1;
	return 0;
}

/* g = 1 - y below y = 1, exactly 0 from there on: it reaches zero and stays */
static int stays_zero(double t, const double *y, double *g, void *data)
{
	(void)t;
	(void)data;
	g[0] = y[0] < 1 ? 1 - y[0] : 0;
	return 0;
}

static int fails(double t, const double *y, double *dy, void *data)
{
	(void)t;
	(void)y;
	(void)dy;
	(void)data;
	return -1;
}

static int still(double t, const double *y, double *dy, void *data)
{
	(void)t;
	(void)y;
	(void)data;
	dy[0] = 0;
	return 0;
}

static struct ts_ode *make(ts_ode_rhs_fn f, size_t nroots, ts_ode_roots_fn g, double t0,
			   double y0, double rtol, long max_steps, struct ts_err *e)
{
	struct ts_ode_spec sp = {.n = 1, .rhs = f, .nroots = nroots, .roots = g, .t0 = t0, .y0 = &y0,
				 .rtol = rtol, .atol = 1e-12, .max_steps = max_steps};
	struct ts_ode *o = NULL;
	ts_err_init(e);
	if (ts_ode_new(&sp, &o, e))
		return NULL;
	return o;
}

/* stdout and stderr into scratch files while SUNDIALS works, to show it
 * prints nothing (SUNDIALS 7 writes warnings to stdout by default) */
struct capture {
	int saved[2];
	FILE *f[2];
};

static void capture_start(struct capture *c)
{
	fflush(stdout);
	fflush(stderr);
	for (int k = 0; k < 2; k++) {
		c->f[k] = tmpfile();
		c->saved[k] = dup(k + 1);
		if (c->f[k])
			dup2(fileno(c->f[k]), k + 1);
	}
}

/* bytes written to stdout and stderr since capture_start */
static long capture_end(struct capture *c)
{
	long n = 0;
	fflush(stdout);
	fflush(stderr);
	for (int k = 0; k < 2; k++) {
		dup2(c->saved[k], k + 1);
		close(c->saved[k]);
		if (!c->f[k]) {
			n += 1000000; /* no scratch file: the check fails */
			continue;
		}
		fseek(c->f[k], 0, SEEK_END);
		n += ftell(c->f[k]);
		fclose(c->f[k]);
	}
	return n;
}

static void to_time(void)
{
	struct ts_err e;
	struct ts_ode *o = make(decay, 0, NULL, 0, 1, 1e-10, 10000, &e);
	CHECK(o, "decay: %s", e.msg);
	if (!o)
		return;
	double t = -1;
	enum ts_ode_stop stop = TS_ODE_AT_ROOT;
	CHECK(ts_ode_step(o, 1, TS_ODE_TO_TIME, &t, &stop, &e) == TS_OK, "decay: %s", e.msg);
	/* y(1) = e^-1 = 0.36787944117144233; rtol 1e-10 a step, some hundred steps */
	CHECK(t == 1 && stop == TS_ODE_STEPPED, "decay: at t = %.17g, stop %d", t, (int)stop);
	CHECK_NEAR(ts_ode_y(o)[0], exp(-1.0), 0, 1e-8, "decay: y(1) = e^-1");
	CHECK(ts_ode_steps(o) > 0, "decay: steps taken (%ld)", ts_ode_steps(o));
	CHECK_STR(ts_ode_why(o), "", "decay: nothing failed");

	/* a stop time: it returns there exactly, y(0.25) = e^-0.25 = 0.77880078307140487 */
	double y1 = 1;
	CHECK(ts_ode_reinit(o, 0, &y1, &e) == TS_OK && ts_ode_steps(o) == 0,
	      "reinit: %s, steps %ld", e.msg, ts_ode_steps(o));
	CHECK(ts_ode_set_stop_time(o, 0.25, &e) == TS_OK, "stop time: %s", e.msg);
	CHECK(ts_ode_step(o, 1, TS_ODE_TO_TIME, &t, &stop, &e) == TS_OK, "stop: %s", e.msg);
	CHECK(t == 0.25 && stop == TS_ODE_AT_STOP, "stop: at t = %.17g, stop %d", t, (int)stop);
	CHECK_NEAR(ts_ode_y(o)[0], exp(-0.25), 0, 1e-8, "stop: y(0.25) = e^-0.25");
	ts_ode_free(o);
	ts_ode_free(NULL);
}

static void one_step(void)
{
	struct ts_err e;
	struct ts_ode *o = make(decay, 0, NULL, 0, 1, 1e-10, 10000, &e);
	if (!o) {
		CHECK(0, "one step: %s", e.msg);
		return;
	}
	double t = 0, t_prev = 0;
	enum ts_ode_stop stop = TS_ODE_AT_ROOT;
	int ok = 1;
	/* 30 steps: the order has risen and the steps are long enough that the
	 * interpolant is tested inside one, not at rounding level */
	for (int k = 0; k < 30 && ok; k++) {
		t_prev = t;
		ok = ts_ode_step(o, 10, TS_ODE_ONE_STEP, &t, &stop, &e) == TS_OK &&
		     stop == TS_ODE_STEPPED && t > t_prev && t < 10;
	}
	CHECK(ok, "one step: every step moves on, short of tout (t = %.17g): %s", t, e.msg);
	CHECK(ts_ode_steps(o) == 30, "one step: 30 steps counted (%ld)", ts_ode_steps(o));
	CHECK_NEAR(ts_ode_y(o)[0], exp(-t), 0, 1e-8, "one step: y(t) = e^-t");
	/* dense output at the middle of the last step: e^-t there */
	double tm = (t_prev + t) / 2, ym = -1, yt = -1;
	CHECK(ts_ode_interpolate(o, tm, &ym, &e) == TS_OK, "interpolate: %s", e.msg);
	CHECK_NEAR(ym, exp(-tm), 0, 1e-8, "interpolate: y at the step's middle = e^-t");
	/* at the step's end the interpolant is the state itself */
	CHECK(ts_ode_interpolate(o, t, &yt, &e) == TS_OK && yt == ts_ode_y(o)[0],
	      "interpolate at the step's end: %.17g, state %.17g", yt, ts_ode_y(o)[0]);
	/* outside the last step: a message, nothing printed */
	struct capture c;
	ts_err_init(&e);
	capture_start(&c);
	enum ts_status st = ts_ode_interpolate(o, t + 1, &ym, &e);
	long printed = capture_end(&c);
	CHECK(st == TS_ERR_SOLVER && strncmp(e.msg, "CVODE: cannot interpolate at ", 29) == 0,
	      "interpolate outside: status %d, '%s'", (int)st, e.msg);
	CHECK(printed == 0, "interpolate outside: %ld bytes printed", printed);
	ts_ode_free(o);
}

static void root(void)
{
	struct ts_err e;
	struct ts_ode *o = make(decay, 1, half, 0, 1, 1e-10, 10000, &e);
	if (!o) {
		CHECK(0, "root: %s", e.msg);
		return;
	}
	int down = -1, up = 1, found = 0;
	CHECK(ts_ode_set_root_direction(o, &down, &e) == TS_OK, "root direction: %s", e.msg);
	double t = 0;
	enum ts_ode_stop stop = TS_ODE_STEPPED;
	CHECK(ts_ode_step(o, 2, TS_ODE_TO_TIME, &t, &stop, &e) == TS_OK, "root: %s", e.msg);
	/* e^-t = 1/2 at t = ln 2 = 0.69314718055994531, falling */
	CHECK(stop == TS_ODE_AT_ROOT, "root: stop %d", (int)stop);
	CHECK_NEAR(t, log(2.0), 0, 1e-8, "root: t = ln 2");
	CHECK_NEAR(ts_ode_y(o)[0], 0.5, 0, 1e-8, "root: y = 1/2");
	ts_ode_roots_found(o, &found);
	CHECK(found == -1, "root: found falling (%d)", found);
	/* rising only: the falling crossing is passed by */
	double y0 = 1;
	CHECK(ts_ode_reinit(o, 0, &y0, &e) == TS_OK &&
	      ts_ode_set_root_direction(o, &up, &e) == TS_OK, "reinit: %s", e.msg);
	CHECK(ts_ode_step(o, 2, TS_ODE_TO_TIME, &t, &stop, &e) == TS_OK && t == 2 &&
	      stop == TS_ODE_STEPPED, "rising only: at t = %.17g, stop %d: %s", t, (int)stop, e.msg);
	ts_ode_free(o);
}

/* A root function that reaches zero and stays there: CVODE returns the
 * root, then cannot go on from it (its "root found at and very near t",
 * CV_ILL_INPUT = -22); the wrapper tells it by the flag and the state,
 * leaves time and state at the root, and a restart there goes on. */
static void close_roots(void)
{
	struct ts_err e;
	struct ts_ode *o = make(unit_rate, 1, stays_zero, 0, 0, 1e-8, 10000, &e);
	if (!o) {
		CHECK(0, "close roots: %s", e.msg);
		return;
	}
	double t = 0;
	enum ts_ode_stop stop = TS_ODE_STEPPED;
	int n = 0;
	while (n++ < 1000 && ts_ode_step(o, 3, TS_ODE_ONE_STEP, &t, &stop, &e) == TS_OK &&
	       stop == TS_ODE_STEPPED)
		;
	/* g reaches 0 where y = t reaches 1: at the end of the step that gets
	 * there, so t >= 1 and y = t (exact for y' = 1) */
	CHECK(stop == TS_ODE_AT_ROOT && t >= 1 && t < 3, "close roots: a root at t = %.17g (stop %d)",
	      t, (int)stop);
	CHECK_NEAR(ts_ode_y(o)[0], t, 1e-12, 0, "close roots: y = t at the root");
	double t_root = t, y_root = ts_ode_y(o)[0];
	struct capture c;
	capture_start(&c);
	enum ts_status st = ts_ode_step(o, 3, TS_ODE_ONE_STEP, &t, &stop, &e);
	double t_close = t, y_close = ts_ode_y(o)[0];
	enum ts_ode_stop stop_close = stop;
	char why[600];
	snprintf(why, sizeof why, "%s", ts_ode_why(o));
	/* restarted there, the function that starts at zero is left inactive
	 * (with a warning from CVODE, which must not print either) */
	enum ts_status st_re = ts_ode_reinit(o, t, ts_ode_y(o), &e);
	if (!st_re)
		st_re = ts_ode_step(o, 3, TS_ODE_TO_TIME, &t, &stop, &e);
	long printed = capture_end(&c);
	CHECK(st == TS_OK && stop_close == TS_ODE_CLOSE_ROOTS, "close roots: status %d, stop %d: %s",
	      (int)st, (int)stop_close, e.msg);
	CHECK(t_close == t_root && y_close == y_root,
	      "close roots: still at the root (t %.17g, y %.17g)", t_close, y_close);
	CHECK(strstr(why, "(flag -22)") != NULL, "close roots: why '%s'", why);
	CHECK(st_re == TS_OK && t == 3 && stop == TS_ODE_STEPPED,
	      "close roots: on to t = %.17g, stop %d: %s", t, (int)stop, e.msg);
	CHECK(printed == 0, "close roots: %ld bytes printed", printed);
	CHECK_NEAR(ts_ode_y(o)[0], 3, 1e-12, 0, "close roots: y(3) = 3");
	ts_ode_free(o);
}

static void failures(void)
{
	struct ts_err e;
	struct capture c;

	/* a right-hand side that fails: CV_RHSFUNC_FAIL = -8 at the first call */
	struct ts_ode *o = make(fails, 0, NULL, 0, 1, 1e-8, 10000, &e);
	CHECK(o, "failing rhs: %s", e.msg);
	if (o) {
		double t = -1;
		enum ts_ode_stop stop;
		ts_err_init(&e);
		capture_start(&c);
		enum ts_status st = ts_ode_step(o, 1, TS_ODE_TO_TIME, &t, &stop, &e);
		long printed = capture_end(&c);
		CHECK(st == TS_ERR_SOLVER && e.status == TS_ERR_SOLVER, "failing rhs: status %d",
		      (int)st);
		CHECK(strncmp(e.msg, "CVODE failed at 0.000 s: ", 25) == 0 &&
		      strstr(e.msg, "right-hand side") && strstr(e.msg, "(flag -8)") &&
		      strstr(e.msg, ts_ode_why(o)), "failing rhs: '%s'", e.msg);
		CHECK(t == 0, "failing rhs: t = %.17g", t);
		CHECK(printed == 0, "failing rhs: %ld bytes printed", printed);
		ts_ode_free(o);
	}

	/* warnings: at t = 1e18 the doubles are 128 apart, so a step of at most
	 * 1 leaves t where it is ("t + h = t", a warning each step, ten of
	 * them), until the 50 steps allowed are spent (CV_TOO_MUCH_WORK = -1):
	 * the warnings print nothing and the reason is the failure's */
	o = make(still, 0, NULL, 1e18, 1, 1e-6, 50, &e);
	CHECK(o, "warnings: %s", e.msg);
	if (o) {
		double t = -1;
		enum ts_ode_stop stop;
		ts_err_init(&e);
		capture_start(&c);
		enum ts_status st = ts_ode_set_max_step(o, 1, &e);
		if (!st)
			st = ts_ode_step(o, 1e18 + 1e4, TS_ODE_TO_TIME, &t, &stop, NULL);
		long printed = capture_end(&c);
		CHECK(st == TS_ERR_SOLVER && e.status == TS_OK, "warnings: status %d, e '%s'", (int)st,
		      e.msg);
		CHECK(strstr(ts_ode_why(o), "mxstep") && strstr(ts_ode_why(o), "(flag -1)"),
		      "warnings: why '%s'", ts_ode_why(o));
		CHECK(printed == 0, "warnings: %ld bytes printed", printed);
		ts_ode_free(o);
	}

	/* a setup that CVODE refuses: a negative relative tolerance
	 * (CV_ILL_INPUT = -22); nothing is left to free */
	struct ts_ode_spec sp = {.n = 1, .rhs = decay, .rtol = -1, .atol = 1e-12, .max_steps = 100};
	o = NULL;
	ts_err_init(&e);
	capture_start(&c);
	enum ts_status st = ts_ode_new(&sp, &o, &e);
	long printed = capture_end(&c);
	CHECK(st == TS_ERR_SOLVER && !o && strncmp(e.msg, "CVODE: setup failed: ", 21) == 0 &&
	      strstr(e.msg, "(flag -22)"), "bad rtol: status %d, '%s'", (int)st, e.msg);
	CHECK(printed == 0, "bad rtol: %ld bytes printed", printed);
}

int main(void)
{
	check_traps();
	to_time();
	one_step();
	root();
	close_roots();
	failures();
	return check_done("ode");
}
