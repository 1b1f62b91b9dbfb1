/* route_reverse.c - a route run the other way, in its own mirrored
 * chainage x' = L - x: profiles flip piece by piece, spans and stops mirror
 * and reverse their order, gradients change sign. */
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
	    (st = mirror_spans(in->switches, in->nswitches, L, &r->switches, e)))
		goto fail;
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
	*out = r;
	return TS_OK;
fail:
	ts_route_free(r);
	return st;
}
