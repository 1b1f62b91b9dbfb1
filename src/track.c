/* track.c - profiles, train-length means and the speed ceiling.
 *
 * For a piecewise-constant profile p with P1(x) = int_0^x p, the mean over
 * the train (homogeneous mass band of length L, head at s) is
 *     mean(s) = (P1(s) - P1(s - L)) / L,
 * piecewise linear in s with kinks where the head or the rear crosses a
 * breakpoint; its integral is (P2(s1) - P2(s1-L) - P2(s0) + P2(s0-L)) / L
 * with P2(x) = int_0^x P1.  Before 0 the profile holds its first value.
 *
 * The ceiling at head position s is the lowest limit on [s - L, s]: a lower
 * limit applies when the head enters it, a higher one only once the rear
 * has left the lower one. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "track.h"

static void profile_release(struct ts_profile *p)
{
	free(p->x);
	free(p->val);
	free(p->p1);
	free(p->p2);
	memset(p, 0, sizeof *p);
}

void ts_track_release(struct ts_track *t)
{
	profile_release(&t->gradient);
	profile_release(&t->line);
	profile_release(&t->aero);
	profile_release(&t->open);
	profile_release(&t->ceiling);
	free(t->events);
	memset(t, 0, sizeof *t);
}

static enum ts_status profile_alloc(struct ts_profile *p, size_t n, struct ts_err *e)
{
	p->n = n;
	p->x = malloc(n * sizeof *p->x);
	p->val = malloc(n * sizeof *p->val);
	p->p1 = malloc(n * sizeof *p->p1);
	p->p2 = malloc(n * sizeof *p->p2);
	if (!p->x || !p->val || !p->p1 || !p->p2)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	return TS_OK;
}

/* Fill the prefix integrals and merge equal neighbours. */
static void profile_finish(struct ts_profile *p)
{
	size_t m = 0;
	for (size_t k = 0; k < p->n; k++) {
		if (m > 0 && p->val[k] == p->val[m - 1])
			continue;
		p->x[m] = p->x[k];
		p->val[m] = p->val[k];
		m++;
	}
	p->n = m;
	p->p1[0] = 0;
	p->p2[0] = 0;
	for (size_t k = 1; k < m; k++) {
		double h = p->x[k] - p->x[k - 1];
		p->p1[k] = p->p1[k - 1] + p->val[k - 1] * h;
		p->p2[k] = p->p2[k - 1] + p->p1[k - 1] * h + p->val[k - 1] * h * h / 2;
	}
}

static size_t piece(const struct ts_profile *p, double x)
{
	size_t lo = 0, hi = p->n;
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (p->x[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

double ts_profile_at(const struct ts_profile *p, double x)
{
	return p->val[piece(p, x)];
}

/* The piece holding x, starting from the guess *hint (positions move
 * forward along a run, so the guess or its neighbour is nearly always it). */
static size_t piece_hint(const struct ts_profile *p, double x, size_t *hint)
{
	size_t k = *hint;
	if (k < p->n && p->x[k] <= x) {
		if (k + 1 == p->n || x < p->x[k + 1])
			return k;
		if (k + 2 == p->n || x < p->x[k + 2])
			return *hint = k + 1;
	}
	return *hint = piece(p, x);
}

static double P1h(const struct ts_profile *p, double x, size_t *hint)
{
	if (x <= 0)
		return p->val[0] * x;
	size_t k = piece_hint(p, x, hint);
	return p->p1[k] + p->val[k] * (x - p->x[k]);
}

static double P1(const struct ts_profile *p, double x)
{
	size_t h = 0;
	return P1h(p, x, &h);
}

static double P2(const struct ts_profile *p, double x)
{
	if (x <= 0)
		return p->val[0] * x * x / 2;
	size_t k = piece(p, x);
	double h = x - p->x[k];
	return p->p2[k] + p->p1[k] * h + p->val[k] * h * h / 2;
}

double ts_profile_mean(const struct ts_profile *p, double s, double L)
{
	if (L <= 0)
		return ts_profile_at(p, s);
	return (P1(p, s) - P1(p, s - L)) / L;
}

double ts_profile_mean_hint(const struct ts_profile *p, double s, double L, size_t hint[2])
{
	if (L <= 0)
		return p->val[piece_hint(p, s, &hint[0])];
	return (P1h(p, s, &hint[0]) - P1h(p, s - L, &hint[1])) / L;
}

double ts_profile_mean_integral(const struct ts_profile *p, double s0, double s1, double L)
{
	if (L <= 0)
		return P1(p, s1) - P1(p, s0);
	return (P2(p, s1) - P2(p, s1 - L) - P2(p, s0) + P2(p, s0 - L)) / L;
}

/* A profile from spans: @base outside, base + value (or value itself when
 * !additive) inside; spans of @na and @nb may overlap each other. */
static enum ts_status span_profile(struct ts_profile *p, const struct ts_span *a, size_t na,
				   double (*fa)(double, const void *), const void *ca,
				   const struct ts_span *b, size_t nb, double base,
				   struct ts_err *e)
{
	size_t nx = 1 + 2 * (na + nb);
	double *xs = malloc(nx * sizeof *xs);
	if (!xs)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	size_t m = 0;
	xs[m++] = 0;
	for (size_t i = 0; i < na; i++)
		xs[m++] = a[i].from_m, xs[m++] = a[i].to_m;
	for (size_t i = 0; i < nb; i++)
		xs[m++] = b[i].from_m, xs[m++] = b[i].to_m;
	/* sort (insertion: spans arrive sorted per list) */
	for (size_t i = 1; i < m; i++) {
		double v = xs[i];
		size_t j = i;
		while (j > 0 && xs[j - 1] > v) {
			xs[j] = xs[j - 1];
			j--;
		}
		xs[j] = v;
	}
	enum ts_status st = profile_alloc(p, m, e);
	if (st) {
		free(xs);
		return st;
	}
	size_t n = 0, ia = 0, ib = 0;
	for (size_t i = 0; i < m; i++) {
		if (n > 0 && xs[i] == p->x[n - 1])
			continue;
		double x = xs[i];
		double v = base;
		while (ia < na && a[ia].to_m <= x)
			ia++;
		while (ib < nb && b[ib].to_m <= x)
			ib++;
		if (ia < na && a[ia].from_m <= x)
			v = fa ? v + fa(a[ia].value, ca) : a[ia].value;
		if (ib < nb && b[ib].from_m <= x)
			v += b[ib].value;
		p->x[n] = x;
		p->val[n] = v;
		n++;
	}
	p->n = n;
	free(xs);
	profile_finish(p);
	return TS_OK;
}

static double curve_of(double radius, const void *model)
{
	return ts_phys_curve_permille(radius, *(const enum ts_curve_model *)model);
}

/* The open-air share: 1 outside, 1 + (-1) = 0 inside a tunnel, whatever its factor. */
static double not_open(double factor, const void *unused)
{
	(void)factor;
	(void)unused;
	return -1;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* Ceiling pieces: min of the limits over [s - L, s], and the train's own maximum. */
static enum ts_status ceiling_build(struct ts_profile *c, const struct ts_route *r, double L,
				    double vmax, struct ts_err *e)
{
	size_t n = r->nlimits;
	double *xs = malloc(2 * n * sizeof *xs);
	if (!xs)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	size_t m = 0;
	for (size_t k = 0; k < n; k++) {
		xs[m++] = r->limits[k].from_m;
		if (L > 0 && k > 0)
			xs[m++] = r->limits[k].from_m + L;
	}
	qsort(xs, m, sizeof *xs, cmp_double);
	enum ts_status st = profile_alloc(c, m, e);
	if (st) {
		free(xs);
		return st;
	}
	size_t out = 0;
	for (size_t i = 0; i < m; i++) {
		if (out > 0 && xs[i] <= c->x[out - 1])
			continue;
		/* the window of a head inside [xs[i], next): sample at its middle */
		size_t j = i + 1;
		while (j < m && xs[j] <= xs[i])
			j++;
		double h = j < m ? (xs[i] + xs[j]) / 2 : xs[i] + 1.0;
		double lo = h - L;
		size_t k0 = lo <= 0 ? 0 : ts_route_piece_at(r->limits, n, lo);
		size_t k1 = ts_route_piece_at(r->limits, n, h);
		double v = vmax;
		for (size_t k = k0; k <= k1; k++)
			if (r->limits[k].value < v)
				v = r->limits[k].value;
		c->x[out] = xs[i];
		c->val[out] = v;
		out++;
	}
	c->n = out;
	free(xs);
	profile_finish(c);
	return TS_OK;
}

static enum ts_status add_events(double **ev, size_t *n, size_t *cap, const struct ts_profile *p,
				 double L, double length, struct ts_err *e)
{
	for (size_t k = 1; k < p->n; k++)
		for (int rear = 0; rear <= (L > 0); rear++) {
			double x = p->x[k] + (rear ? L : 0);
			if (x >= length)
				continue;
			if (TS_GROW(*ev, *cap, *n + 1, 256))
				return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
			(*ev)[(*n)++] = x;
		}
	return TS_OK;
}

enum ts_status ts_track_build(struct ts_track *t, const struct ts_route *r,
			      const struct ts_train *train, const struct ts_phys_opts *o,
			      int point_mass, struct ts_err *e)
{
	memset(t, 0, sizeof *t);
	double L = point_mass ? 0 : train->length_m;
	t->train_length_m = L;
	enum ts_status st = profile_alloc(&t->gradient, r->ngradients, e);
	if (st)
		goto fail;
	for (size_t k = 0; k < r->ngradients; k++) {
		t->gradient.x[k] = r->gradients[k].from_m;
		t->gradient.val[k] = ts_phys_gradient_permille(r->gradients[k].value,
								o->exact_gradient);
	}
	profile_finish(&t->gradient);
	enum ts_curve_model cm = o->curve;
	/* a switch resistance written as a force per mass x (daN/t) is x m at any
	 * gravity: 1000 x / g per mille of this run's weight m g */
	struct ts_span *sw = r->nswitches ? malloc(r->nswitches * sizeof *sw) : NULL;
	if (r->nswitches && !sw) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		goto fail;
	}
	for (size_t k = 0; k < r->nswitches; k++) {
		sw[k] = r->switches[k];
		sw[k].value += 1000 * sw[k].N_per_kg / o->gravity_mps2;
	}
	st = span_profile(&t->line, r->curves, r->ncurves, curve_of, &cm, sw, r->nswitches, 0, e);
	free(sw);
	if (st || (st = span_profile(&t->aero, r->tunnels, r->ntunnels, NULL, NULL, NULL, 0, 1, e)) ||
	    (st = span_profile(&t->open, r->tunnels, r->ntunnels, not_open, NULL, NULL, 0, 1, e)))
		goto fail;
	/* the ceiling always applies over the train's real length */
	if ((st = ceiling_build(&t->ceiling, r, train->length_m, train->max_speed_mps, e)))
		goto fail;

	size_t cap = 0;
	/* a tunnel of factor 1 leaves no break in the aero profile, but one in
	 * the open-air share */
	const struct ts_profile *profs[] = {&t->gradient, &t->line, &t->aero, &t->open};
	for (int i = 0; i < 4; i++)
		if ((st = add_events(&t->events, &t->nevents, &cap, profs[i], L, r->length_m, e)))
			goto fail;
	if ((st = add_events(&t->events, &t->nevents, &cap, &t->ceiling, 0, r->length_m, e)))
		goto fail;
	if (t->nevents)
		qsort(t->events, t->nevents, sizeof *t->events, cmp_double);
	size_t m = 0;
	for (size_t k = 0; k < t->nevents; k++)
		if (m == 0 || t->events[k] > t->events[m - 1] + 1e-9)
			t->events[m++] = t->events[k];
	t->nevents = m;
	return TS_OK;
fail:
	ts_track_release(t);
	return st;
}

size_t ts_track_next_event(const struct ts_track *t, double s)
{
	size_t lo = 0, hi = t->nevents;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (t->events[mid] <= s)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo;
}
