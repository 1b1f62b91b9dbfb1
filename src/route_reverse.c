/* route_reverse.c - a route as a train runs it: the other way, in its own
 * mirrored chainage x' = L - x (profiles flip piece by piece, spans, stops
 * and signals mirror and reverse their order, gradients change sign), or
 * over part of it, serving some of its stops and passing the others; and a
 * run's positions back in the route file's chainage. */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* A piecewise-constant profile [from_i, from_{i+1}) (the last piece to
 * @length_m) mirrored: piece i becomes [L - from_{i+1}, L - from_i), so the
 * last piece comes first and starts at L - L = 0.  @sign is -1 for
 * gradients (uphill one way is downhill the other), 1 for limits. */
static enum ts_status mirror_pieces(const struct ts_piece *in, size_t n, double length_m,
				    double sign, struct ts_piece **out, struct ts_err *e)
{
	*out = NULL;
	if (!n)
		return TS_OK;
	struct ts_piece *p = calloc(n, sizeof *p);
	if (!p)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t j = 0; j < n; j++) {
		size_t i = n - 1 - j;
		double end_m = i + 1 < n ? in[i + 1].from_m : length_m;
		p[j].from_m = length_m - end_m;
		/* -0.0 would print as "-0": a level piece stays 0 */
		p[j].value = in[i].value == 0 ? 0 : sign * in[i].value;
	}
	*out = p;
	return TS_OK;
}

/* Spans [from, to) mirrored to [L - to, L - from), in reverse order so they
 * stay sorted; radius, factor and resistance do not depend on direction. */
static enum ts_status mirror_spans(const struct ts_span *in, size_t n, double length_m,
				   struct ts_span **out, struct ts_err *e)
{
	*out = NULL;
	if (!n)
		return TS_OK;
	struct ts_span *p = calloc(n, sizeof *p);
	if (!p)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t j = 0; j < n; j++) {
		const struct ts_span *s = &in[n - 1 - j];
		p[j] = *s;
		p[j].from_m = length_m - s->to_m;
		p[j].to_m = length_m - s->from_m;
	}
	*out = p;
	return TS_OK;
}

/* Signals mirrored to L - at, in reverse order so they stay ascending; the
 * distant signal, sighting point and overlap are distances in the
 * direction of travel, which turns with the chainage, so they are kept. */
static enum ts_status mirror_signals(const struct ts_signal *in, size_t n, double length_m,
				     struct ts_signal **out, struct ts_err *e)
{
	*out = NULL;
	if (!n)
		return TS_OK;
	struct ts_signal *p = calloc(n, sizeof *p);
	if (!p)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t j = 0; j < n; j++) {
		p[j] = in[n - 1 - j];
		p[j].at_m = length_m - p[j].at_m;
	}
	*out = p;
	return TS_OK;
}

enum ts_status ts_route_reverse(const struct ts_route *in, struct ts_route **out,
				struct ts_err *e)
{
	*out = NULL;
	if (!in->ngradients || !in->nlimits || in->nstops < 2 || !(in->length_m > 0))
		return ts_err_set(e, TS_ERR_INPUT,
				  "route '%s' cannot be reversed: it has no gradients, limits, "
				  "length or two stops (expected a route as ts_route_load gives it)",
				  in->name);
	struct ts_route *r = calloc(1, sizeof *r);
	if (!r)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	memcpy(r->name, in->name, sizeof r->name);
	memcpy(r->file, in->file, sizeof r->file);
	r->length_m = in->length_m;
	r->reversed = !in->reversed;
	double L = in->length_m;
	/* the limits of travel the other way are the other direction's, when
	 * the file gave any; the ones of this way become the other's */
	const struct ts_piece *lim = in->limits_other ? in->limits_other : in->limits;
	size_t nlim = in->limits_other ? in->nlimits_other : in->nlimits;
	enum ts_status st;
	if ((st = mirror_pieces(in->gradients, in->ngradients, L, -1, &r->gradients, e)) ||
	    (st = mirror_pieces(lim, nlim, L, 1, &r->limits, e)) ||
	    (in->limits_other &&
	     (st = mirror_pieces(in->limits, in->nlimits, L, 1, &r->limits_other, e))) ||
	    (st = mirror_spans(in->curves, in->ncurves, L, &r->curves, e)) ||
	    (st = mirror_spans(in->tunnels, in->ntunnels, L, &r->tunnels, e)) ||
	    (st = mirror_spans(in->switches, in->nswitches, L, &r->switches, e)) ||
	    /* the signals facing the other way are those the reversed run meets */
	    (st = mirror_signals(in->signals_other, in->nsignals_other, L, &r->signals, e)) ||
	    (st = mirror_signals(in->signals, in->nsignals, L, &r->signals_other, e)))
		goto fail;
	r->nsignals = in->nsignals_other;
	r->nsignals_other = in->nsignals;
	r->ngradients = in->ngradients;
	r->nlimits = nlim;
	r->nlimits_other = in->limits_other ? in->nlimits : 0;
	r->ncurves = in->ncurves;
	r->ntunnels = in->ntunnels;
	r->nswitches = in->nswitches;
	r->stops = calloc(in->nstops, sizeof *r->stops);
	if (!r->stops) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		goto fail;
	}
	/* a stop keeps its dwell and name: the train stops there either way */
	for (size_t j = 0; j < in->nstops; j++) {
		r->stops[j] = in->stops[in->nstops - 1 - j];
		r->stops[j].at_m = L - r->stops[j].at_m;
	}
	r->nstops = in->nstops;
	if (in->npasses) {
		r->passes = calloc(in->npasses, sizeof *r->passes);
		if (!r->passes) {
			st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
			goto fail;
		}
		for (size_t j = 0; j < in->npasses; j++) {
			r->passes[j] = in->passes[in->npasses - 1 - j];
			r->passes[j].at_m = L - r->passes[j].at_m;
		}
		r->npasses = in->npasses;
	}
	*out = r;
	return TS_OK;
fail:
	ts_route_free(r);
	return st;
}

size_t ts_route_section_passes(const struct ts_route *r, size_t i, size_t *first)
{
	size_t k = 0, n = 0;
	double a = r->stops[i].at_m, b = r->stops[i + 1].at_m;
	while (k < r->npasses && r->passes[k].at_m <= a)
		k++;
	*first = k;
	while (k + n < r->npasses && r->passes[k + n].at_m < b)
		n++;
	return n;
}

/* A run's positions are in its own axis: the file's chainage c when run
 * forward, the mirrored x = L - c when reversed, whose inverse is again
 * c = L - x (exact where both are whole metres, as the demo's stops). */
double ts_route_chainage(const struct ts_route *r, double x_m)
{
	return r->reversed ? r->length_m - x_m : x_m;
}

double ts_route_distance_run(const struct ts_route *r, double x_m)
{
	return x_m - r->stops[0].at_m;
}

size_t ts_route_stop_index(const struct ts_route *r, const char *name)
{
	size_t k = 0;
	while (k < r->nstops && strcmp(r->stops[k].name, name))
		k++;
	return k;
}

/* @n elements of @size bytes from @in in a new array (NULL for none);
 * *@failed set when out of memory */
static void *dup_array(const void *in, size_t n, size_t size, int *failed)
{
	if (!n)
		return NULL;
	void *p = malloc(n * size);
	if (p)
		memcpy(p, in, n * size);
	else
		*failed = 1;
	return p;
}

enum ts_status ts_route_serve(const struct ts_route *in, size_t first, size_t last,
			      const unsigned char *serve, struct ts_route **out, struct ts_err *e)
{
	*out = NULL;
	if (!(first < last && last < in->nstops))
		return ts_err_set(e, TS_ERR_INPUT,
				  "route '%s' has no stops %zu to %zu to run between (expected "
				  "a first stop before a last one of its %zu)", in->name, first + 1,
				  last + 1, in->nstops);
	struct ts_route *r = calloc(1, sizeof *r);
	if (!r)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	*r = *in;
	int failed = 0;
	r->gradients = dup_array(in->gradients, in->ngradients, sizeof *in->gradients, &failed);
	r->limits = dup_array(in->limits, in->nlimits, sizeof *in->limits, &failed);
	r->limits_other = dup_array(in->limits_other, in->nlimits_other, sizeof *in->limits,
				    &failed);
	r->curves = dup_array(in->curves, in->ncurves, sizeof *in->curves, &failed);
	r->tunnels = dup_array(in->tunnels, in->ntunnels, sizeof *in->tunnels, &failed);
	r->switches = dup_array(in->switches, in->nswitches, sizeof *in->switches, &failed);
	r->signals = dup_array(in->signals, in->nsignals, sizeof *in->signals, &failed);
	r->signals_other = dup_array(in->signals_other, in->nsignals_other, sizeof *in->signals,
				     &failed);
	size_t n = last - first + 1;
	r->nstops = r->npasses = 0;
	r->stops = calloc(n, sizeof *r->stops);
	r->passes = calloc(n + in->npasses, sizeof *r->passes);
	if (failed || !r->stops || !r->passes) {
		ts_route_free(r);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	/* the stops between in order, each served or passed; the passes of
	 * @in that lie between them merged in by position */
	double a = in->stops[first].at_m, b = in->stops[last].at_m;
	size_t q = 0;
	while (q < in->npasses && in->passes[q].at_m <= a)
		q++;
	for (size_t k = first; k <= last; k++) {
		const struct ts_stop *s = &in->stops[k];
		for (; q < in->npasses && in->passes[q].at_m < s->at_m && in->passes[q].at_m < b; q++)
			r->passes[r->npasses++] = in->passes[q];
		if (k == first || k == last || !serve || serve[k]) {
			r->stops[r->nstops++] = *s;
		} else {
			r->passes[r->npasses] = *s;
			r->passes[r->npasses++].dwell_s = 0;
		}
	}
	if (!r->npasses) {
		free(r->passes);
		r->passes = NULL;
	}
	*out = r;
	return TS_OK;
}
