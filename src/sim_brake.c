/* sim_brake.c - the braking envelope the simulator keeps under: targets of
 * the ceiling and the stops, and the braking curves traced backwards with
 * the forces of sim_force.c where every vehicle states its braking force.
 *
 * Braking curves: with a constant deceleration b every curve into a target
 * (x_t, v_t) is v^2 = v_t^2 + 2 b (x_t - s); in (s, v^2) they are parallel,
 * so the envelope is v^2 = K(s) - 2 b s with K(s) the least v_t^2 + 2 b x_t
 * over the targets ahead (a suffix minimum).  Targets are the drops of the
 * ceiling and the next stop.
 *
 * With braking forces the curves are traced: the equation of motion of the
 * brake regime, integrated backwards in time from each target (x_t, v_t),
 * kept as points (s, v^2, d(v^2)/ds) for cubic Hermite interpolation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

/* v^2 of the braking curve at @x under which the train must stay. */
double sim_curve_q(struct ts_sim *s, const struct bcurve *c, double x)
{
	/* before the curve's start the train may go as fast as anything: a huge
	 * but finite value, as CVODE's root finding needs finite functions */
	if (!c || x < c->s[0])
		return NO_CURVE_Q;
	if (x >= c->s[c->n - 1])
		return c->q[c->n - 1];
	size_t j = s->curve_hint;
	if (!(j + 1 < c->n && c->s[j] <= x && x < c->s[j + 1])) {
		size_t lo = 0, hi = c->n - 1;
		while (hi - lo > 1) {
			size_t mid = (lo + hi) / 2;
			if (c->s[mid] <= x)
				lo = mid;
			else
				hi = mid;
		}
		j = s->curve_hint = lo;
	}
	double h = c->s[j + 1] - c->s[j], t = (x - c->s[j]) / h;
	double t2 = t * t, t3 = t2 * t;
	return (2 * t3 - 3 * t2 + 1) * c->q[j] + (t3 - 2 * t2 + t) * h * c->dq[j] +
	       (-2 * t3 + 3 * t2) * c->q[j + 1] + (t3 - t2) * h * c->dq[j + 1];
}

double sim_envelope(struct ts_sim *s, double x)
{
	if (s->su->force_brake)
		return sim_curve_q(s, s->cur, x);
	return s->brake_k - 2 * s->su->decel_mps2 * x;
}

/* Restart CVODE at time @t from @y (head position and speed), its
 * position counted from there. */
enum ts_status sim_cv_load(struct ts_sim *s, double t, const double *y, struct ts_err *e)
{
	double z[NYC] = {0, y[Y_V]};
	s->x0 = y[Y_S];
	return ts_ode_reinit(s->ode, t, z, e);
}

/* CVODE's state as head position and speed into @y. */
void sim_cv_fetch(const struct ts_sim *s, double *y)
{
	const double *z = ts_ode_y(s->ode);
	y[Y_S] = s->x0 + z[Y_S];
	y[Y_V] = z[Y_V];
}

static int curve_push(struct bcurve *c, double x, double v, double a)
{
	if (c->n == c->cap) {
		/* three arrays of one capacity: it changes once all three have grown */
		size_t cs = c->cap, cq = c->cap, cd = c->cap;
		if (TS_GROW(c->s, cs, c->n + 1, 64) || TS_GROW(c->q, cq, c->n + 1, 64) ||
		    TS_GROW(c->dq, cd, c->n + 1, 64))
			return -1;
		c->cap = cs;
	}
	c->s[c->n] = x;
	c->q[c->n] = v * v;
	c->dq[c->n] = -2 * a; /* d(v^2)/ds = 2 v dv/ds = 2 dv/dt */
	c->n++;
	return 0;
}

static double event_before(const struct ts_track *tk, double x)
{
	size_t k = ts_track_next_event(tk, x - EPS_POS_M);
	while (k > 0 && tk->events[k - 1] >= x - EPS_POS_M)
		k--;
	return k > 0 ? tk->events[k - 1] : -INFINITY;
}

static enum ts_status cannot_brake(const struct ts_sim *s, const struct fstate *f, double x,
				   struct ts_err *e)
{
	char where[32], needs[200];
	sim_km(where, sizeof where, x);
	ts_force_phrase(needs, sizeof needs, "needs more than", " of braking", "has", -f->W,
			s->su->brake_force_N);
	return ts_err_set(e, TS_ERR_PHYSICS, "train cannot brake at %s on %.1f permille: %s",
			  where, f->w_grad, needs);
}

/* Trace the braking curve into (x_t, v_t) backwards in time with CVODE,
 * down to @s0 or up to @vmax.  A descent on which the brakes cannot hold the
 * train is a result (TS_ERR_PHYSICS). */
static enum ts_status trace_curve(struct ts_sim *s, struct bcurve *c, double s0, double vmax,
				  struct ts_err *e)
{
	double y[NY] = {0};
	y[Y_S] = c->x_t;
	y[Y_V] = c->v_t;
	s->reg = TS_REG_BACK;
	s->back_vmax = vmax;
	s->back_smin = s0;
	s->back_next = event_before(&s->su->tk, c->x_t);
	struct fstate f;
	double t = 0;
	sim_lock_at(s, y[Y_S], -1);
	for (;;) {
		sim_forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
		if (curve_push(c, y[Y_S], y[Y_V], -f.a))
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		if (!(f.a < 0))
			return cannot_brake(s, &f, y[Y_S], e);
		if (y[Y_S] <= s0 + EPS_POS_M || y[Y_V] >= vmax)
			break;
		sim_lock_at(s, y[Y_S], -1); /* going backwards: the piece behind */
		/* the piece behind an event may be a descent the brakes cannot hold:
		 * a root of G_2 cannot find what is already negative at the start */
		sim_forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
		if (!(f.a < 0))
			return cannot_brake(s, &f, y[Y_S], e);
		int dir[NG] = {-1, 1, -1, -1, 0, 0, 0, 0, 0};
		enum ts_status st = sim_cv_load(s, t, y, e);
		if (st || (st = ts_ode_set_root_direction(s->ode, dir, e)))
			return st;
		enum ts_ode_stop stop;
		do {
			double tr;
			st = ts_ode_step(s->ode, t + MAX_SEGMENT_TIME_S, TS_ODE_ONE_STEP, &tr, &stop, NULL);
			if (!st && stop == TS_ODE_CLOSE_ROOTS)
				st = TS_ERR_SOLVER;
			if (st)
				return ts_err_set(e, st, "CVODE failed on a braking curve: %s",
						  ts_ode_why(s->ode));
			t = tr;
			sim_cv_fetch(s, y);
			if (stop != TS_ODE_AT_ROOT) {
				sim_forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
				if (!(y[Y_V] > 0)) /* a missed G_2 root: never trace on */
					return cannot_brake(s, &f, y[Y_S], e);
				if (curve_push(c, y[Y_S], y[Y_V], -f.a))
					return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
			}
		} while (stop != TS_ODE_AT_ROOT);
		int info[NG] = {0};
		ts_ode_roots_found(s->ode, info);
		if (info[G_EVENT]) {
			y[Y_S] = s->back_next;
			s->back_next = event_before(&s->su->tk, y[Y_S]);
		}
		if (info[G_3])
			y[Y_S] = s0;
		if (info[G_1])
			y[Y_V] = vmax;
		/* info[G_2]: the brakes no longer decelerate; reported above */
	}
	/* ascending positions */
	for (size_t i = 0, j = c->n - 1; i < j; i++, j--) {
		double ts = c->s[i], tq = c->q[i], td = c->dq[i];
		c->s[i] = c->s[j], c->q[i] = c->q[j], c->dq[i] = c->dq[j];
		c->s[j] = ts, c->q[j] = tq, c->dq[j] = td;
	}
	/* drop duplicate positions (an event point recorded twice) */
	size_t m = 0;
	for (size_t i = 0; i < c->n; i++) {
		if (m && c->s[i] <= c->s[m - 1] + 1e-12) {
			c->s[m - 1] = c->s[i], c->q[m - 1] = c->q[i], c->dq[m - 1] = c->dq[i];
			continue;
		}
		c->s[m] = c->s[i], c->q[m] = c->q[i], c->dq[m] = c->dq[i];
		m++;
	}
	c->n = m;
	return TS_OK;
}

/* The relevant braking curves of every section, backwards from the stop:
 * curves of one equation of motion cannot cross, so a target whose speed
 * lies under the envelope of the later ones owns the envelope before it,
 * and one above it is never binding. */
enum ts_status sim_build_curves(struct ts_sim *s, struct ts_err *e)
{
	const struct ts_route *rt = s->own->route;
	const struct ts_profile *c = &s->own->tk.ceiling;
	double vmax = 0;
	for (size_t k = 0; k < c->n; k++)
		if (c->val[k] > vmax)
			vmax = c->val[k];
	vmax += 1;
	size_t cap = 0;
	enum ts_status st = TS_OK;
	for (size_t i = 0; i + 1 < rt->nstops && !st; i++) {
		double s0 = rt->stops[i].at_m, s1 = rt->stops[i + 1].at_m;
		size_t first = s->own->ncurves;
		/* candidates from the stop backwards: the stop, then every ceiling drop */
		size_t k = c->n;
		int stop_done = s->own->o.open_end && i + 2 == rt->nstops; /* no stop to brake for */
		while (!st) {
			double xt, vt;
			if (!stop_done) {
				xt = s1, vt = 0;
				stop_done = 1;
			} else {
				while (k > 1 && !(c->x[k - 1] < s1 && c->x[k - 1] > s0 &&
						  c->val[k - 1] < c->val[k - 2]))
					k--;
				if (k <= 1)
					break;
				k--;
				xt = c->x[k], vt = c->val[k];
			}
			if (s->own->ncurves > first) {
				const struct bcurve *later = &s->own->curves[s->own->ncurves - 1];
				s->curve_hint = 0;
				if (!(vt * vt < sim_curve_q(s, later, xt)))
					continue;
			}
			if (TS_GROW(s->own->curves, cap, s->own->ncurves + 1, 16))
				return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
			struct bcurve *bc = &s->own->curves[s->own->ncurves++];
			memset(bc, 0, sizeof *bc);
			bc->x_t = xt;
			bc->v_t = vt;
			st = trace_curve(s, bc, s0, vmax, e);
		}
		/* this section's curves were made from the stop backwards: put them in order */
		for (size_t a = first, b = s->own->ncurves - 1; a < b && s->own->ncurves > first; a++, b--) {
			struct bcurve tmp = s->own->curves[a];
			s->own->curves[a] = s->own->curves[b];
			s->own->curves[b] = tmp;
		}
	}
	return st;
}

/* K = (scale v_t)^2 + 2 b x_t of every target and their suffix minimum. */
void sim_scale_targets(struct ts_sim *s, double scale)
{
	if (scale == s->kmin_scale)
		return;
	const struct ts_profile *c = &s->su->tk.ceiling;
	size_t n = 0;
	for (size_t k = 1; k < c->n; k++)
		if (c->val[k] < c->val[k - 1]) {
			double v = scale * c->val[k];
			s->target_kmin[n++] = v * v + 2 * s->su->decel_mps2 * c->x[k];
		}
	for (size_t k = n; k-- > 1;)
		if (s->target_kmin[k] < s->target_kmin[k - 1])
			s->target_kmin[k - 1] = s->target_kmin[k];
	s->kmin_scale = scale;
}

enum ts_status sim_build_targets(struct ts_sim *s, struct ts_err *e)
{
	const struct ts_profile *c = &s->own->tk.ceiling;
	size_t n = 0;
	for (size_t k = 1; k < c->n; k++)
		n += c->val[k] < c->val[k - 1];
	s->own->target_x = malloc((n ? n : 1) * sizeof *s->own->target_x);
	s->target_kmin = malloc((n ? n : 1) * sizeof *s->target_kmin);
	if (!s->own->target_x || !s->target_kmin)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	n = 0;
	for (size_t k = 1; k < c->n; k++)
		if (c->val[k] < c->val[k - 1]) {
			s->own->target_x[n] = c->x[k];
			n++;
		}
	s->own->ntargets = n;
	s->kmin_scale = 0;
	sim_scale_targets(s, 1);
	return TS_OK;
}

double sim_brake_k_at(const struct ts_sim *s, double x)
{
	double k = s->end_open ? NO_CURVE_Q : 2 * s->su->decel_mps2 * s->seg_end;
	size_t lo = 0, hi = s->su->ntargets;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (s->su->target_x[mid] <= x + EPS_POS_M)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo < s->su->ntargets && s->target_kmin[lo] < k)
		k = s->target_kmin[lo];
	return k;
}

/* The first braking curve whose target lies ahead of @x. */
const struct bcurve *sim_curve_ahead(const struct ts_sim *s, double x)
{
	size_t lo = 0, hi = s->su->ncurves;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (s->su->curves[mid].x_t <= x + EPS_POS_M)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < s->su->ncurves ? &s->su->curves[lo] : NULL;
}
