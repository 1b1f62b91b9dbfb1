/* timetable.c - timetable files -> struct ts_timetable.
 * Times are hh:mm:ss (or hh:mm) since midnight, hours to 47 past it; each
 * stop has an arrival (but the first), a departure or a dwell (but the last;
 * neither: the route's dwell there); times never go backwards, and the stops
 * are the route's stops in order. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "trainsim/timetable.h"

void ts_timetable_free(struct ts_timetable *t)
{
	if (!t)
		return;
	free(t->stops);
	free(t);
}

void ts_clock(char *buf, size_t n, double s)
{
	/* no time (the arrival at the first stop, the departure from the
	 * last): an empty text, without rounding NaN (an invalid operation) */
	if (!isfinite(s)) {
		snprintf(buf, n, "%s", "");
		return;
	}
	long t = lround(s);
	snprintf(buf, n, "%02ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

/* "hh:mm:ss" or "hh:mm" -> seconds; -1 when malformed. */
static double parse_clock(const char *s)
{
	int h, m, sec = 0, n = 0;
	if (sscanf(s, "%2d:%2d:%2d%n", &h, &m, &sec, &n) == 3 && s[n] == '\0') {
	} else if (n = 0, sscanf(s, "%2d:%2d%n", &h, &m, &n) == 2 && s[n] == '\0') {
		sec = 0;
	} else {
		return -1;
	}
	if (h < 0 || h > 47 || m < 0 || m > 59 || sec < 0 || sec > 59 || !isdigit((unsigned char)s[0]))
		return -1;
	return h * 3600.0 + m * 60.0 + sec;
}

static enum ts_status read_time(const struct ts_ydoc *d, const struct ts_ynode *n, const char *key,
				double *out, struct ts_err *e)
{
	if (n->kind != TS_Y_SCALAR || (*out = parse_clock(n->str)) < 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s '%s' is not a time of day (expected hh:mm:ss, such as \"08:15:30\")",
				 key, n->kind == TS_Y_SCALAR ? n->str : "?");
	return TS_OK;
}

static void join(char *out, size_t n, const char *file, const char *rel)
{
	const char *sl = strrchr(file, '/');
	if (rel[0] == '/' || !sl)
		snprintf(out, n, "%s", rel);
	else
		snprintf(out, n, "%.*s/%s", (int)(sl - file), file, rel);
}

static enum ts_status read_supplement(const struct ts_ydoc *d, const struct ts_ynode *n,
				      struct ts_timetable *t, struct ts_err *e)
{
	if (n->kind != TS_Y_SCALAR)
		return ts_y_expect(d, n, "supplement", TS_Y_SCALAR, e);
	char *end;
	double x = strtod(n->str, &end);
	while (*end == ' ')
		end++;
	if (end != n->str && isfinite(x) && x >= 0) {
		if (!strcmp(end, "%")) {
			t->supplement = TS_SUPP_PERCENT;
			t->supplement_value = x;
			return TS_OK;
		}
		if (!strcmp(end, "min/100km") || !strcmp(end, "min/100 km")) {
			t->supplement = TS_SUPP_MIN_PER_100KM;
			t->supplement_value = x * 60;
			return TS_OK;
		}
	}
	return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
			 "supplement '%s' is not a percentage or minutes per 100 km (expected "
			 "such as '7 %%' or '3 min/100km', zero or more)", n->str);
}

/* a minimum dwell (timetable or stop): a time, 0 to 24 h */
static enum ts_status read_min_dwell(const struct ts_ydoc *d, const struct ts_ynode *n,
				     double *out, struct ts_err *e)
{
	enum ts_status st = ts_y_quantity(d, n, "min_dwell", TS_Q_TIME, out, e);
	if (st)
		return st;
	if (*out < 0 || *out > 86400)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "min_dwell '%s' is out of range (expected 0 to 24 h)", n->str);
	return TS_OK;
}

/* direction: forward (the route's own way, the default) or reverse (the
 * route run the other way, as --reverse) */
static enum ts_status read_direction(const struct ts_ydoc *d, const struct ts_ynode *n,
				     struct ts_timetable *t, struct ts_err *e)
{
	static const char *const names[] = {"forward", "reverse"};
	char v[32];
	enum ts_status st = ts_y_string(d, n, "direction", v, sizeof v, e);
	if (st)
		return st;
	for (int k = 0; k < 2; k++)
		if (!strcmp(v, names[k])) {
			t->reverse = k;
			return TS_OK;
		}
	const char *dym = ts_did_you_mean(v, names, 2);
	return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
			 "direction '%s' is not forward or reverse%s%s%s", v,
			 dym ? " (did you mean '" : "", dym ? dym : "", dym ? "'?)" : "");
}

static enum ts_status read_tt(const struct ts_ydoc *d, struct ts_timetable *t, struct ts_err *e)
{
	static const char *const keys[] = {"name", "source", "train", "route", "direction",
					   "supplement", "min_dwell", "stops", NULL};
	const struct ts_ynode *r = d->root, *n;
	if (!r)
		return ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
				 "file is empty (expected a timetable: name, train, route, stops)");
	enum ts_status st = ts_y_keys(d, r, "timetable", keys, e);
	char buf[512];
	if (st || (st = ts_y_need(d, r, "timetable", "name", &n, e)) ||
	    (st = ts_y_string(d, n, "name", t->name, sizeof t->name, e)) ||
	    (st = ts_y_need(d, r, "timetable", "train", &n, e)) ||
	    (st = ts_y_string(d, n, "train", buf, sizeof buf, e)))
		return st;
	t->train_line = n->line;
	t->train_col = n->col + n->quoted;
	size_t bl = strlen(buf);
	if (bl > 5 && !strcmp(buf + bl - 5, ".yaml"))
		join(t->train, sizeof t->train, d->file, buf);
	else
		snprintf(t->train, sizeof t->train, "%s", buf);
	if ((st = ts_y_need(d, r, "timetable", "route", &n, e)) ||
	    (st = ts_y_string(d, n, "route", buf, sizeof buf, e)))
		return st;
	join(t->route, sizeof t->route, d->file, buf);
	if ((n = ts_y_get(r, "direction")) && (st = read_direction(d, n, t, e)))
		return st;
	if ((n = ts_y_get(r, "supplement")) && (st = read_supplement(d, n, t, e)))
		return st;
	t->min_dwell_s = NAN;
	if ((n = ts_y_get(r, "min_dwell")) && (st = read_min_dwell(d, n, &t->min_dwell_s, e)))
		return st;
	const struct ts_ynode *sn;
	if ((st = ts_y_need(d, r, "timetable", "stops", &sn, e)) ||
	    (st = ts_y_expect(d, sn, "stops", TS_Y_SEQ, e)))
		return st;
	if (sn->n < 2)
		return ts_err_at(e, TS_ERR_INPUT, d->file, sn->line, sn->col,
				 "stops needs at least two stops");
	t->stops = calloc(sn->n, sizeof *t->stops);
	if (!t->stops)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	static const char *const skeys[] = {"name", "arrive", "depart", "dwell", "min_dwell",
					    NULL};
	double last = -1;
	for (size_t i = 0; i < sn->n; i++) {
		const struct ts_ynode *it = sn->items[i], *nn, *a, *dp, *dw;
		struct ts_tt_stop *s = &t->stops[i];
		if ((st = ts_y_keys(d, it, "stop", skeys, e)) ||
		    (st = ts_y_need(d, it, "stop", "name", &nn, e)) ||
		    (st = ts_y_string(d, nn, "name", s->name, sizeof s->name, e)))
			return st;
		s->line = nn->line;
		s->col = nn->col;
		t->nstops = i + 1;
		int first = i == 0, lastst = i + 1 == sn->n;
		a = ts_y_get(it, "arrive");
		dp = ts_y_get(it, "depart");
		dw = ts_y_get(it, "dwell");
		s->arrive_s = s->depart_s = s->min_dwell_s = NAN;
		const struct ts_ynode *md = ts_y_get(it, "min_dwell");
		if (md && (first || lastst))
			return ts_err_at(e, TS_ERR_INPUT, d->file, md->line, md->col,
					 "the %s stop '%s' has no dwell, so no min_dwell (expected it "
					 "at a stop between)", first ? "first" : "last", s->name);
		if (md && (st = read_min_dwell(d, md, &s->min_dwell_s, e)))
			return st;
		if (first && a)
			return ts_err_at(e, TS_ERR_INPUT, d->file, a->line, a->col,
					 "the first stop '%s' has a departure, not an arrival", s->name);
		if (!first && !a)
			return ts_err_at(e, TS_ERR_INPUT, d->file, it->line, it->col,
					 "stop '%s' has no 'arrive' time (required except at the first stop)",
					 s->name);
		if (lastst && (dp || dw))
			return ts_err_at(e, TS_ERR_INPUT, d->file, (dp ? dp : dw)->line,
					 (dp ? dp : dw)->col,
					 "the last stop '%s' has an arrival only", s->name);
		/* neither: the route's dwell there, known at ts_timetable_bind */
		s->dwell_from_route = !first && !lastst && !dp && !dw;
		if (first && !dp && !dw)
			return ts_err_at(e, TS_ERR_INPUT, d->file, it->line, it->col,
					 "the first stop '%s' has no 'depart' time", s->name);
		if (dp && dw)
			return ts_err_at(e, TS_ERR_INPUT, d->file, dw->line, dw->col,
					 "stop '%s' has both 'depart' and 'dwell'; give one", s->name);
		/* a dwell counts from the arrival, which the first stop has not */
		if (first && dw)
			return ts_err_at(e, TS_ERR_INPUT, d->file, dw->line, dw->col,
					 "the first stop '%s' has a dwell but no arrival (expected "
					 "its 'depart' time)", s->name);
		if (a) {
			if ((st = read_time(d, a, "arrive", &s->arrive_s, e)))
				return st;
			s->arrive_line = a->line;
			s->arrive_col = a->col;
			if (s->arrive_s <= last)
				return ts_err_at(e, TS_ERR_INPUT, d->file, a->line, a->col,
						 "arrival %s at '%s' is not after the previous time; "
						 "times must increase along the timetable", a->str, s->name);
			last = s->arrive_s;
		}
		if (dp) {
			if ((st = read_time(d, dp, "depart", &s->depart_s, e)))
				return st;
			if (s->depart_s < last)
				return ts_err_at(e, TS_ERR_INPUT, d->file, dp->line, dp->col,
						 "departure %s from '%s' is before the arrival there",
						 dp->str, s->name);
			last = s->depart_s;
		}
		if (dw) {
			double dwell;
			if ((st = ts_y_quantity(d, dw, "dwell", TS_Q_TIME, &dwell, e)))
				return st;
			if (dwell < 0)
				return ts_err_at(e, TS_ERR_INPUT, d->file, dw->line, dw->col,
						 "dwell '%s' is negative (expected zero or more)", dw->str);
			if (dwell > 86400)
				return ts_err_at(e, TS_ERR_INPUT, d->file, dw->line, dw->col,
						 "dwell '%s' is out of range (expected at most 24 h)",
						 dw->str);
			s->depart_s = s->arrive_s + dwell;
			last = s->depart_s;
		}
	}
	return TS_OK;
}

enum ts_status ts_timetable_load(const char *path, struct ts_timetable **out, struct ts_err *e)
{
	*out = NULL;
	struct ts_ydoc *d;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	struct ts_timetable *t = calloc(1, sizeof *t);
	if (!t) {
		ts_ydoc_free(d);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	snprintf(t->file, sizeof t->file, "%s", path);
	st = read_tt(d, t, e);
	ts_ydoc_free(d);
	if (st) {
		ts_timetable_free(t);
		return st;
	}
	*out = t;
	return TS_OK;
}

/* A stop without 'depart' or 'dwell' dwells as the route says there; the
 * next arrival must then still be after that departure.  The least a late
 * train dwells: the stop's min_dwell, the timetable's or the route's dwell,
 * and never more than the scheduled dwell (a train on time keeps its
 * schedule). */
static enum ts_status route_dwells(struct ts_timetable *t, const struct ts_route *route,
				  struct ts_err *e)
{
	for (size_t i = 1; i + 1 < t->nstops; i++) {
		struct ts_tt_stop *s = &t->stops[i], *n = &t->stops[i + 1];
		double dwell = route->stops[s->route_stop].dwell_s;
		if (s->dwell_from_route) {
			s->depart_s = s->arrive_s + dwell;
			if (n->arrive_s <= s->depart_s) {
				char dep[16];
				ts_clock(dep, sizeof dep, s->depart_s);
				return ts_err_at(e, TS_ERR_INPUT, t->file, n->arrive_line,
						 n->arrive_col,
						 "arrival at '%s' is not after the departure from '%s' "
						 "at %s (its arrival and the route's dwell of %g s "
						 "there; expected a later arrival, or a 'depart' or "
						 "'dwell' at '%s')", n->name, s->name, dep, dwell,
						 s->name);
			}
		}
		if (isnan(s->min_dwell_s))
			s->min_dwell_s = isnan(t->min_dwell_s) ? dwell : t->min_dwell_s;
		s->min_dwell_s = fmin(s->min_dwell_s, s->depart_s - s->arrive_s);
	}
	return TS_OK;
}

enum ts_status ts_timetable_bind(struct ts_timetable *t, const struct ts_route *route,
				 struct ts_err *e)
{
	for (size_t i = 0; i < t->nstops; i++) {
		struct ts_tt_stop *s = &t->stops[i];
		if (i < route->nstops && !strcmp(s->name, route->stops[i].name)) {
			s->route_stop = i;
			continue;
		}
		const char *names[256];
		size_t n = route->nstops < 256 ? route->nstops : 256;
		for (size_t k = 0; k < n; k++)
			names[k] = route->stops[k].name;
		const char *dym = ts_did_you_mean(s->name, names, n);
		if (i >= route->nstops)
			return ts_err_at(e, TS_ERR_INPUT, t->file, s->line, s->col,
					 "stop '%s' is beyond the route's last stop '%s'", s->name,
					 route->stops[route->nstops - 1].name);
		int known = 0;
		for (size_t k = 0; k < route->nstops; k++)
			known |= !strcmp(route->stops[k].name, s->name);
		if (known)
			return ts_err_at(e, TS_ERR_INPUT, t->file, s->line, s->col,
					 "stop '%s' is out of order: the route's stop %zu is '%s'",
					 s->name, i + 1, route->stops[i].name);
		if (dym)
			return ts_err_at(e, TS_ERR_INPUT, t->file, s->line, s->col,
					 "unknown stop '%s' on route '%s' (did you mean '%s'?)", s->name,
					 route->name, dym);
		return ts_err_at(e, TS_ERR_INPUT, t->file, s->line, s->col,
				 "unknown stop '%s' on route '%s' (expected '%s')", s->name,
				 route->name, route->stops[i].name);
	}
	if (t->nstops != route->nstops)
		return ts_err_at(e, TS_ERR_INPUT, t->file, t->stops[t->nstops - 1].line,
				 t->stops[t->nstops - 1].col,
				 "the timetable ends at '%s' but the route goes on to '%s' (list every "
				 "stop of the route)", t->stops[t->nstops - 1].name,
				 route->stops[route->nstops - 1].name);
	return route_dwells(t, route, e);
}
