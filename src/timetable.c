/* timetable.c - timetable files -> struct ts_timetable, and the route a
 * timetable runs.  Times are hh:mm:ss or hh:mm since midnight, hours to 47
 * past it, or with a day offset (+1: the next day); each stop it serves has
 * an arrival (but the first), a departure or a dwell (but the last;
 * neither: the route's dwell there); a stop it passes may have a passing
 * time; times never go backwards; the stops come in running order. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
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
	free(t->passes);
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

#define MAX_DAY_OFFSET 6

double ts_clock_parse(const char *s)
{
	int h, m, sec = 0, n = 0, day = 0;
	if (sscanf(s, "%2d:%2d:%2d%n", &h, &m, &sec, &n) == 3 && (!s[n] || s[n] == '+')) {
	} else if (n = 0, sscanf(s, "%2d:%2d%n", &h, &m, &n) == 2 && (!s[n] || s[n] == '+')) {
		sec = 0;
	} else {
		return -1;
	}
	/* %d also takes a sign and leading blanks ("08:15:+1" would read as
	 * 08:15:01): the fields are digits alone */
	for (int i = 0; i < n; i++)
		if (!isdigit((unsigned char)s[i]) && s[i] != ':')
			return -1;
	if (s[n] == '+') {
		if (!isdigit((unsigned char)s[n + 1]) || s[n + 2])
			return -1;
		day = s[n + 1] - '0';
	}
	if (h < 0 || h > 47 || m < 0 || m > 59 || sec < 0 || sec > 59 || day > MAX_DAY_OFFSET ||
	    !isdigit((unsigned char)s[0]))
		return -1;
	return day * 86400.0 + h * 3600.0 + m * 60.0 + sec;
}

static enum ts_status read_time(const struct ts_ydoc *d, const struct ts_ynode *n, const char *key,
				double *out, struct ts_err *e)
{
	if (n->kind != TS_Y_SCALAR || (*out = ts_clock_parse(n->str)) < 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s '%s' is not a time of day (expected hh:mm:ss or hh:mm, such as "
				 "\"08:15:30\"; after midnight \"24:10:00\" or \"00:10:00+1\")",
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

/* One term of a supplement ("7 %" or "3 min/100km") into *@pct or *@q
 * (each given once); 0 when it is neither */
static int supplement_term(const char *str, double *pct, double *q)
{
	char *end;
	double x = strtod(str, &end);
	while (*end == ' ')
		end++;
	if (end == str || !isfinite(x) || x < 0 || x > 1e6)
		return 0;
	if (!strcmp(end, "%") && isnan(*pct)) {
		*pct = x;
		return 1;
	}
	if ((!strcmp(end, "min/100km") || !strcmp(end, "min/100 km")) && isnan(*q)) {
		*q = x * 60;
		return 1;
	}
	return 0;
}

int ts_supplement_parse(const char *str, double *percent, double *s_per_100km)
{
	char buf[128];
	double p = NAN, q = NAN;
	if (strlen(str) >= sizeof buf)
		return -1;
	snprintf(buf, sizeof buf, "%s", str);
	char *plus = strchr(buf, '+');
	if (plus) {
		*plus = '\0';
		for (char *c = plus - 1; c >= buf && *c == ' '; c--)
			*c = '\0';
	}
	if (!supplement_term(buf + strspn(buf, " "), &p, &q) ||
	    (plus && !supplement_term(plus + 1 + strspn(plus + 1, " "), &p, &q)))
		return -1;
	*percent = isnan(p) ? 0 : p;
	*s_per_100km = isnan(q) ? 0 : q;
	return 0;
}

/* "7 %", "3 min/100km" or the two summed, "5 % + 1 min/100km" */
static enum ts_status read_supplement(const struct ts_ydoc *d, const struct ts_ynode *n,
				      struct ts_timetable *t, struct ts_err *e)
{
	if (n->kind != TS_Y_SCALAR)
		return ts_y_expect(d, n, "supplement", TS_Y_SCALAR, e);
	if (!ts_supplement_parse(n->str, &t->supplement_percent, &t->supplement_s_per_100km)) {
		t->has_supplement = 1;
		return TS_OK;
	}
	return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
			 "supplement '%s' is not a percentage, minutes per 100 km or the two "
			 "summed (expected such as '7 %%', '3 min/100km' or '5 %% + 1 min/100km', "
			 "zero or more)", n->str);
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

/* The last time read, for the rule that times increase */
struct order {
	double s;             /* -1 before the first */
	char str[40];         /* as written */
};

/* the day offset of a time as written ("00:10:00+1": 1) */
static int day_of(const char *str)
{
	const char *p = strchr(str, '+');
	return p ? p[1] - '0' : 0;
}

/* @x (written @str at @n) after the last time, or an error that says how a
 * time after midnight is written */
static enum ts_status after_last(const struct ts_ydoc *d, const struct ts_ynode *n,
				 const char *what, const char *name, double x, int equal_ok,
				 struct order *o, struct ts_err *e)
{
	if (x < o->s || (!equal_ok && x == o->s)) {
		int dp = day_of(o->str), dq = day_of(n->str);
		/* a day offset left out or lower: the time a day or more back */
		if (dq < dp && x + 86400.0 * (dp - dq) > o->s)
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "%s %s at '%s' goes back a day: its day offset +%d is less "
					 "than the +%d of the time before it, %s (expected +%d or more)",
					 what, n->str, name, dq, dp, o->str, dp);
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s %s at '%s' is not after the time before it, %s; times must "
				 "increase along the timetable (a time after midnight is written "
				 "as 24:10:00 or 00:10:00+1)", what, n->str, name, o->str);
	}
	o->s = x;
	snprintf(o->str, sizeof o->str, "%s", n->str);
	return TS_OK;
}

/* A stop the timetable passes: its name and passing time, nothing else */
static enum ts_status read_pass(const struct ts_ydoc *d, const struct ts_ynode *it, int end,
				struct ts_timetable *t, struct order *o, struct ts_err *e)
{
	static const char *const keys[] = {"name", "pass", NULL};
	struct ts_tt_pass *p = &t->passes[t->npasses];
	const struct ts_ynode *nn, *pn = ts_y_get(it, "pass");
	enum ts_status st;
	if ((st = ts_y_need(d, it, "stop", "name", &nn, e)) ||
	    (st = ts_y_string(d, nn, "name", p->name, sizeof p->name, e)))
		return st;
	if (end)
		return ts_err_at(e, TS_ERR_INPUT, d->file, pn->line, pn->col,
				 "stop '%s' is passed, but a timetable begins and ends at stops it "
				 "serves (expected 'depart' at the first, 'arrive' at the last)",
				 p->name);
	for (size_t k = 0; k + 1 < it->n; k += 2) {
		const struct ts_ynode *key = it->items[k];
		if (key->kind == TS_Y_SCALAR && strcmp(key->str, "name") && strcmp(key->str, "pass"))
			return ts_err_at(e, TS_ERR_INPUT, d->file, key->line, key->col,
					 "stop '%s' is passed, so it has no '%s' (a passing stop has "
					 "its 'pass' time only)", p->name, key->str);
	}
	if ((st = ts_y_keys(d, it, "stop", keys, e)) ||
	    (st = read_time(d, pn, "pass", &p->pass_s, e)) ||
	    (st = after_last(d, pn, "passing time", p->name, p->pass_s, 0, o, e)))
		return st;
	p->line = nn->line;
	p->col = nn->col;
	p->pass_line = pn->line;
	p->pass_col = pn->col;
	p->after = t->nstops - 1;
	t->npasses++;
	return TS_OK;
}

/* A stop the timetable serves */
static enum ts_status read_stop(const struct ts_ydoc *d, const struct ts_ynode *it, int first,
				int lastst, struct ts_timetable *t, struct order *o,
				struct ts_err *e)
{
	static const char *const skeys[] = {"name", "arrive", "depart", "dwell", "min_dwell",
					    NULL};
	const struct ts_ynode *nn, *a, *dp, *dw;
	struct ts_tt_stop *s = &t->stops[t->nstops];
	enum ts_status st;
	if ((st = ts_y_keys(d, it, "stop", skeys, e)) ||
	    (st = ts_y_need(d, it, "stop", "name", &nn, e)) ||
	    (st = ts_y_string(d, nn, "name", s->name, sizeof s->name, e)))
		return st;
	s->line = nn->line;
	s->col = nn->col;
	t->nstops++;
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
		if ((st = after_last(d, a, "arrival", s->name, s->arrive_s, 0, o, e)))
			return st;
	}
	if (dp) {
		if ((st = read_time(d, dp, "depart", &s->depart_s, e)))
			return st;
		if (s->depart_s < o->s && day_of(dp->str) >= day_of(o->str))
			return ts_err_at(e, TS_ERR_INPUT, d->file, dp->line, dp->col,
					 "departure %s from '%s' is before the arrival there",
					 dp->str, s->name);
		if ((st = after_last(d, dp, "departure", s->name, s->depart_s, 1, o, e)))
			return st;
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
		o->s = s->depart_s;
		ts_clock(o->str, sizeof o->str, o->s);
	}
	return TS_OK;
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
	t->direction_given = n != NULL;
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
	t->passes = calloc(sn->n, sizeof *t->passes);
	if (!t->stops || !t->passes)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	struct order o = {-1, ""};
	for (size_t i = 0; i < sn->n; i++) {
		const struct ts_ynode *it = sn->items[i];
		if (it->kind == TS_Y_MAP && ts_y_get(it, "pass")) {
			if ((st = read_pass(d, it, i == 0 || i + 1 == sn->n, t, &o, e)))
				return st;
		} else if ((st = read_stop(d, it, i == 0, i + 1 == sn->n, t, &o, e))) {
			return st;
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
		for (size_t q = 0; s->dwell_from_route && q < t->npasses; q++) {
			const struct ts_tt_pass *p = &t->passes[q];
			if (p->after == i && !(p->pass_s > s->depart_s)) {
				char dep[16];
				ts_clock(dep, sizeof dep, s->depart_s);
				return ts_err_at(e, TS_ERR_INPUT, t->file, p->pass_line, p->pass_col,
						 "passing time at '%s' is not after the departure "
						 "from '%s' at %s (its arrival and the route's dwell "
						 "of %g s there; expected a later passing time, or a "
						 "'depart' or 'dwell' at '%s')", p->name, s->name, dep,
						 dwell, s->name);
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

/* The index of entry @name (at @line:@col of @t) on @r, after index @prev
 * (SIZE_MAX for the first), or an error: unknown, or out of running order */
static enum ts_status find_entry(const struct ts_timetable *t, const struct ts_route *r,
				 const char *name, int line, int col, size_t prev, size_t *k,
				 struct ts_err *e)
{
	*k = ts_route_stop_index(r, name);
	const char *way = r->reversed ? "run the other way" : "run its own way";
	if (*k < r->nstops && (prev == SIZE_MAX || *k > prev))
		return TS_OK;
	if (*k < r->nstops)
		return ts_err_at(e, TS_ERR_INPUT, t->file, line, col,
				 "stop '%s' is out of order: on route '%s' %s it comes %s '%s' "
				 "(expected the stops in the order the train meets them)", name,
				 r->name, way, *k == prev ? "again after" : "before",
				 r->stops[prev].name);
	const char *names[256];
	size_t n = r->nstops < 256 ? r->nstops : 256;
	for (size_t i = 0; i < n; i++)
		names[i] = r->stops[i].name;
	const char *dym = ts_did_you_mean(name, names, n);
	if (dym)
		return ts_err_at(e, TS_ERR_INPUT, t->file, line, col,
				 "unknown stop '%s' on route '%s' (did you mean '%s'?)", name,
				 r->name, dym);
	return ts_err_at(e, TS_ERR_INPUT, t->file, line, col,
			 "unknown stop '%s' on route '%s' (expected one of its %zu stops, '%s' "
			 "to '%s')", name, r->name, r->nstops, r->stops[0].name,
			 r->stops[r->nstops - 1].name);
}

/* Without a direction, the stops say it: the first two in the route's
 * reverse order (both known) run it the other way */
static int stops_reversed(const struct ts_timetable *t, const struct ts_route *r)
{
	const char *second = t->npasses && t->passes[0].after == 0 ? t->passes[0].name
								  : t->stops[1].name;
	size_t a = ts_route_stop_index(r, t->stops[0].name), b = ts_route_stop_index(r, second);
	return a < r->nstops && b < r->nstops && a > b;
}

/* Each entry of @t on @r in running order: the served stops flagged in
 * @serve, the first and last into *@first and *@last, each pass's index on
 * @r into route_pass (an index on @r until ts_timetable_route maps it) */
static enum ts_status find_entries(struct ts_timetable *t, const struct ts_route *r,
				   unsigned char *serve, size_t *first, size_t *last,
				   struct ts_err *e)
{
	size_t prev = SIZE_MAX, q = 0, k;
	enum ts_status st;
	for (size_t i = 0; i < t->nstops; i++) {
		const struct ts_tt_stop *s = &t->stops[i];
		if ((st = find_entry(t, r, s->name, s->line, s->col, prev, &k, e)))
			return st;
		serve[k] = 1;
		prev = k;
		if (i == 0)
			*first = k;
		*last = k;
		for (; q < t->npasses && t->passes[q].after == i; q++) {
			struct ts_tt_pass *p = &t->passes[q];
			if ((st = find_entry(t, r, p->name, p->line, p->col, prev, &k, e)))
				return st;
			p->route_pass = k;
			prev = k;
		}
	}
	return TS_OK;
}

enum ts_status ts_timetable_route(struct ts_timetable *t, const struct ts_route *route,
				  int reverse, struct ts_route **out, struct ts_err *e)
{
	*out = NULL;
	struct ts_route *rev = NULL, *served = NULL;
	enum ts_status st;
	t->reverse_from_order = !reverse && !t->reverse && !t->direction_given &&
				stops_reversed(t, route);
	if ((reverse || t->reverse || t->reverse_from_order) &&
	    (st = ts_route_reverse(route, &rev, e)))
		return st;
	const struct ts_route *r = rev ? rev : route;
	unsigned char *serve = calloc(r->nstops, 1);
	size_t first = 0, last = 0;
	if (!serve) {
		ts_route_free(rev);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	if (!(st = find_entries(t, r, serve, &first, &last, e)) &&
	    !(st = ts_route_serve(r, first, last, serve, &served, e))) {
		/* each pass by its place among the served route's passes */
		for (size_t q = 0; q < t->npasses; q++) {
			double at = r->stops[t->passes[q].route_pass].at_m;
			size_t j = 0;
			while (j + 1 < served->npasses && served->passes[j].at_m != at)
				j++;
			t->passes[q].route_pass = j;
		}
		st = ts_timetable_bind(t, served, e);
	}
	free(serve);
	ts_route_free(rev);
	if (st) {
		ts_route_free(served);
		return st;
	}
	*out = served;
	return TS_OK;
}
