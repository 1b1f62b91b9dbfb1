/* route.c - route files -> struct ts_route.
 * Profiles are piecewise constant ("from" holds until the next "from"),
 * curves, tunnels and switches are spans with both ends; all are checked to
 * be sorted, inside the route and non-overlapping, so later stages may
 * search them by bisection. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define MAX_SECTIONS 10000000
/* Bounds that keep a run meaningful: every position is checked against the
 * length, and the integrator's time stays far from losing its digits
 * (20 000 km is longer than any railway line; a day is longer than any
 * stop). */
#define MAX_ROUTE_M 2e7
#define MAX_DWELL_S 86400.0
/* the most a limit may be: no line is built for more (ts_units_in_range
 * makes "600 km/h" itself meet it) */
#define MAX_LIMIT_MPS (600 / TS_KMH_PER_MPS)
/* what a message says of the resolution (TS_RES_LENGTH_M) */
#define RES_WHY "(positions and lengths are resolved to 1 mm)"

/* Whether @x lies after @prev by less than the resolution: too close to
 * tell apart, though not the same place. */
static int too_close(double x, double prev)
{
	return x > prev && x - prev < TS_RES_LENGTH_M;
}

void ts_route_free(struct ts_route *r)
{
	if (!r)
		return;
	free(r->gradients);
	free(r->limits);
	free(r->limits_other);
	free(r->curves);
	free(r->tunnels);
	free(r->switches);
	free(r->stops);
	free(r->passes);
	free(r->signals);
	free(r->signals_other);
	free(r);
}

size_t ts_route_piece_at(const struct ts_piece *p, size_t n, double s_m)
{
	size_t lo = 0, hi = n;
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (p[mid].from_m <= s_m)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

static void fmt_km(char *buf, size_t len, double m)
{
	snprintf(buf, len, "%.3f km", m / 1000);
}

/* --- CSV profiles --- */

struct csvprof {
	const char *what;       /* "gradient" */
	const char *vcols[3];   /* accepted value columns */
	double vscale[3];       /* to SI */
	enum ts_quantity vq;
};

static const struct csvprof csv_gradient = {"gradient", {"gradient_permille", NULL, NULL},
					    {1, 0, 0}, TS_Q_PERMILLE};
static const struct csvprof csv_limit = {"speed limit", {"limit_kmh", "limit_mps", NULL},
					 {1 / TS_KMH_PER_MPS, 1, 0}, TS_Q_SPEED};

static enum ts_status push_piece(struct ts_piece **p, size_t *n, size_t *cap, double from,
				 double v, struct ts_err *e)
{
	if (TS_GROW(*p, *cap, *n + 1, 64))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	(*p)[*n].from_m = from;
	(*p)[*n].value = v;
	(*n)++;
	return TS_OK;
}

static enum ts_status read_csv(const char *path, const struct csvprof *cp, struct ts_piece **out,
			       size_t *nout, struct ts_err *e)
{
	char *buf;
	*out = NULL;
	*nout = 0;
	enum ts_status st = ts_csv_load(path, &buf, e);
	if (st)
		return st;
	size_t cap = 0, n = 0;
	double pos_scale = 0, vscale = 0;
	int lineno = 0;
	char *cursor = buf, *line;
	struct ts_piece *p = NULL;
	while (!st && (line = ts_csv_next_line(&cursor, &lineno))) {
		char *f[3] = {NULL, NULL, NULL};
		size_t nf = ts_csv_split(line, f, 3);
		int col2 = (int)(f[1] ? (size_t)(f[1] - line) : 0) + 1;
		if (pos_scale == 0) {
			if (nf != 2) {
				st = ts_err_at(e, TS_ERR_SYNTAX, path, lineno, 1,
					       "header must name two columns, position_m or "
					       "position_km and %s", cp->vcols[0]);
				break;
			}
			if (!strcmp(f[0], "position_m"))
				pos_scale = 1;
			else if (!strcmp(f[0], "position_km"))
				pos_scale = 1000;
			else {
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "first column '%s' is not position_m or position_km "
					       "(the first line names the columns)", f[0]);
				break;
			}
			for (int i = 0; i < 3 && cp->vcols[i]; i++)
				if (!strcmp(f[1], cp->vcols[i]))
					vscale = cp->vscale[i];
			if (vscale == 0) {
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
					       "second column '%s' is not %s%s%s", f[1], cp->vcols[0],
					       cp->vcols[1] ? " or " : "", cp->vcols[1] ? cp->vcols[1] : "");
				break;
			}
		} else {
			if (nf != 2) {
				st = ts_err_at(e, TS_ERR_SYNTAX, path, lineno, 1,
					       "expected 2 fields, found %zu", nf);
				break;
			}
			double x[2];
			if ((st = ts_csv_numbers(path, lineno, line, f, 2, x, e)))
				break;
			double from = x[0] * pos_scale, v = x[1] * vscale;
			if (from < 0)
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "position '%s' is negative", f[0]);
			else if (n > 0 && !(from > p[n - 1].from_m))
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "position '%s' is not after the previous row's %g (rows "
					       "must be in increasing order of position)", f[0],
					       p[n - 1].from_m / pos_scale);
			else if (n > 0 && too_close(from, p[n - 1].from_m))
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "position '%s' is less than 1 mm after the previous row's "
					       "%g " RES_WHY, f[0], p[n - 1].from_m / pos_scale);
			else if (n == 0 && from != 0)
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "the first %s row must start at 0", cp->what);
			else if (cp->vq == TS_Q_PERMILLE && !(fabs(v) <= 100))
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
					       "gradient %s permille is out of range (expected -100 to 100)",
					       f[1]);
			else if (cp->vq == TS_Q_SPEED &&
				 !(v > 0 && ts_units_in_range(v, 0, MAX_LIMIT_MPS)))
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
					       "speed limit '%s' is out of range (expected more than 0 "
					       "and at most 600 km/h)", f[1]);
			else if (cp->vq == TS_Q_SPEED && v < TS_RES_SPEED_MPS)
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
					       "speed limit '%s' is less than the resolution of "
					       "speeds, 1e-6 m/s (expected at least 0.0000036 km/h)", f[1]);
			else if (n >= MAX_SECTIONS)
				st = ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
					       "more than %d %s rows (expected at most %d)",
					       MAX_SECTIONS, cp->what, MAX_SECTIONS);
			else
				st = push_piece(&p, &n, &cap, from, v, e);
		}
	}
	free(buf);
	if (!st && n == 0)
		st = ts_err_at(e, TS_ERR_INPUT, path, lineno ? lineno : 1, 1,
			       "no %s rows (expected a header and at least one row)", cp->what);
	if (st) {
		free(p);
		return st;
	}
	*out = p;
	*nout = n;
	return TS_OK;
}

/* --- YAML sections --- */

static enum ts_status alloc_n(void **p, size_t n, size_t size, struct ts_err *e)
{
	*p = calloc(n ? n : 1, size);
	return *p ? TS_OK : ts_err_set(e, TS_ERR_NOMEM, "out of memory");
}

static void dir_of(const char *path, char *buf, size_t len)
{
	snprintf(buf, len, "%s", path);
	char *sl = strrchr(buf, '/');
	if (sl)
		sl[1] = '\0';
	else
		buf[0] = '\0';
}

/* The direction of an entry: @dflt without the key, or a placed error for
 * a value that is not up, down or (when @both) both.  A limit may hold in
 * both directions (DIR_BOTH by default); a signal faces one (DIR_UP). */
enum { DIR_ANY, DIR_UP, DIR_DOWN, DIR_BOTH };
static enum ts_status direction_of(const struct ts_ydoc *d, const struct ts_ynode *it,
				   int both, int dflt, int *dir, struct ts_err *e)
{
	static const char *const names[] = {"up", "down", "both"};
	const size_t nnames = both ? 3 : 2;
	const char *const which = both ? "up, down or both" : "up or down";
	const struct ts_ynode *dn = ts_y_get(it, "direction");
	*dir = dflt;
	if (!dn)
		return TS_OK;
	char v[32];
	enum ts_status st = ts_y_string(d, dn, "direction", v, sizeof v, e);
	if (st)
		return st;
	for (size_t k = 0; k < nnames; k++)
		if (!strcmp(v, names[k])) {
			*dir = DIR_UP + (int)k;
			return TS_OK;
		}
	const char *dym = ts_did_you_mean(v, names, nnames);
	if (dym)
		return ts_err_at(e, TS_ERR_INPUT, d->file, dn->line, dn->col,
				 "direction '%s' is not %s (did you mean '%s'?)", v, which, dym);
	return ts_err_at(e, TS_ERR_INPUT, d->file, dn->line, dn->col,
			 "direction '%s' is not %s (up: the route's own direction of chainage, "
			 "down: the reverse%s)", v, which,
			 both ? "" : "; a signal faces one direction of travel");
}

/* Whether any entry of the list @n names a direction. */
static int has_direction(const struct ts_ynode *n)
{
	if (n->kind != TS_Y_SEQ)
		return 0;
	for (size_t i = 0; i < n->n; i++)
		if (n->items[i]->kind == TS_Y_MAP && ts_y_get(n->items[i], "direction"))
			return 1;
	return 0;
}

/* A piecewise profile: a list of {from, KEY} or {csv: FILE}.  @dir is
 * DIR_ANY (gradients: no direction key), or DIR_UP / DIR_DOWN (limits:
 * the entries of that direction and of both, checked as one profile). */
static enum ts_status read_profile(const struct ts_ydoc *d, const struct ts_ynode *n,
				   const char *what, const char *vkey, enum ts_quantity q,
				   const struct csvprof *cp, int dir, struct ts_piece **out,
				   size_t *nout, struct ts_err *e)
{
	enum ts_status st;
	if (n->kind == TS_Y_MAP) {
		static const char *const keys[] = {"csv", NULL};
		const struct ts_ynode *c;
		char file[512], fdir[512], path[1100];
		if ((st = ts_y_keys(d, n, what, keys, e)) ||
		    (st = ts_y_need(d, n, what, "csv", &c, e)) ||
		    (st = ts_y_string(d, c, "csv", file, sizeof file, e)))
			return st;
		dir_of(d->file, fdir, sizeof fdir);
		snprintf(path, sizeof path, "%s%s", file[0] == '/' ? "" : fdir, file);
		struct ts_err sub;
		ts_err_init(&sub);
		st = read_csv(path, cp, out, nout, &sub);
		if (st == TS_ERR_IO)
			return ts_err_at(e, st, d->file, c->line, c->col, "%s", sub.msg);
		if (st)
			return ts_err_set(e, st, "%s", sub.msg);
		return TS_OK;
	}
	if ((st = ts_y_expect(d, n, what, TS_Y_SEQ, e)))
		return st;
	if (n->n == 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s is empty (expected at least one section from 0 km)", what);
	if ((st = alloc_n((void **)out, n->n, sizeof **out, e)))
		return st;
	const char *keys[] = {"from", vkey, dir == DIR_ANY ? NULL : "direction", NULL};
	const char *dname = dir == DIR_DOWN ? " (direction down)" : "";
	size_t i = 0;                        /* entries kept */
	const struct ts_ynode *prev = NULL;  /* the last kept */
	for (size_t k = 0; k < n->n; k++) {
		const struct ts_ynode *it = n->items[k];
		struct ts_piece *p = &(*out)[i];
		int idir = DIR_BOTH;
		if ((st = ts_y_keys(d, it, what, keys, e)) ||
		    (dir != DIR_ANY && (st = direction_of(d, it, 1, DIR_BOTH, &idir, e))))
			return st;
		if (dir != DIR_ANY && idir != DIR_BOTH && idir != dir)
			continue;
		if ((st = ts_y_req_quantity(d, it, what, "from", TS_Q_LENGTH, 0, &p->from_m, e)))
			return st;
		const struct ts_ynode *vn;
		if ((st = ts_y_need(d, it, what, vkey, &vn, e)) ||
		    (st = ts_y_quantity(d, vn, vkey, q, &p->value, e)))
			return st;
		const struct ts_ynode *fn = ts_y_get(it, "from");
		if (i == 0 && p->from_m != 0)
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "the first %s section%s must start at 0 km, not %s", what,
					 dname, fn->str);
		if (i > 0 && !(p->from_m > (*out)[i - 1].from_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "%s section from %s does not start after the previous one "
					 "from %s%s (sections must be sorted and not overlap)", what,
					 fn->str, ts_y_get(prev, "from")->str, dname);
		if (i > 0 && too_close(p->from_m, (*out)[i - 1].from_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "%s section from %s starts less than 1 mm after the previous "
					 "one from %s " RES_WHY, what, fn->str,
					 ts_y_get(prev, "from")->str);
		if (q == TS_Q_PERMILLE && !ts_units_in_range(p->value, -100, 100))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "gradient '%s' is out of range (expected -100 to 100 permille)",
					 vn->str);
		if (q == TS_Q_SPEED && !(p->value > 0 && ts_units_in_range(p->value, 0, MAX_LIMIT_MPS)))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "limit '%s' is out of range (expected more than 0 and at most "
					 "600 km/h)", vn->str);
		if (q == TS_Q_SPEED && p->value < TS_RES_SPEED_MPS)
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "limit '%s' is less than the resolution of speeds, 1e-6 m/s "
					 "(expected at least 0.0000036 km/h)", vn->str);
		*nout = ++i;
		prev = it;
	}
	if (i == 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s has no section%s (expected at least one from 0 km)", what, dname);
	return TS_OK;
}

/* Spans {from, to, KEY}: sorted, non-overlapping. */
static enum ts_status read_spans(const struct ts_ydoc *d, const struct ts_ynode *n,
				 const char *what, const char *vkey, enum ts_quantity q,
				 struct ts_span **out, size_t *nout, struct ts_err *e)
{
	enum ts_status st = ts_y_expect(d, n, what, TS_Y_SEQ, e);
	if (st || (st = alloc_n((void **)out, n->n, sizeof **out, e)))
		return st;
	const char *keys[] = {"from", "to", vkey, NULL};
	for (size_t i = 0; i < n->n; i++) {
		const struct ts_ynode *it = n->items[i];
		struct ts_span *sp = &(*out)[i];
		if ((st = ts_y_keys(d, it, what, keys, e)) ||
		    (st = ts_y_req_quantity(d, it, what, "from", TS_Q_LENGTH, 0, &sp->from_m, e)) ||
		    (st = ts_y_req_quantity(d, it, what, "to", TS_Q_LENGTH, 0, &sp->to_m, e)))
			return st;
		const struct ts_ynode *vn, *fn = ts_y_get(it, "from"), *tn = ts_y_get(it, "to");
		struct ts_specific spec = {0, 0};
		if ((st = ts_y_need(d, it, what, vkey, &vn, e)))
			return st;
		if (q != TS_Q_SPECIFIC) {
			if ((st = ts_y_quantity(d, vn, vkey, q, &sp->value, e)))
				return st;
		} else if ((st = ts_y_specific(d, vn, vkey, &spec, e))) {
			return st;
		} else {
			sp->value = spec.per_mass ? 0 : spec.value;
			sp->N_per_kg = spec.per_mass ? spec.value : 0;
		}
		if (!(sp->to_m > sp->from_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, tn->line, tn->col,
					 "%s ends at %s, not after its start %s", what, tn->str, fn->str);
		if (ts_units_unresolved(sp->from_m, TS_RES_LENGTH_M))
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "%s from %s starts less than 1 mm from 0 but not at 0 " RES_WHY,
					 what, fn->str);
		if (too_close(sp->to_m, sp->from_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, tn->line, tn->col,
					 "%s ends at %s, less than 1 mm after its start %s " RES_WHY,
					 what, tn->str, fn->str);
		if (i > 0 && sp->from_m < (*out)[i - 1].to_m)
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "%s from %s overlaps or precedes the previous one, from %s "
					 "to %s (sections must be sorted and not overlap)", what,
					 fn->str, ts_y_get(n->items[i - 1], "from")->str,
					 ts_y_get(n->items[i - 1], "to")->str);
		if (i > 0 && too_close(sp->from_m, (*out)[i - 1].to_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
					 "%s from %s starts less than 1 mm after the previous one ends "
					 "at %s (positions and lengths are resolved to 1 mm: spans that "
					 "touch share one position)", what, fn->str,
					 ts_y_get(n->items[i - 1], "to")->str);
		if (q == TS_Q_LENGTH && !(sp->value > 0))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "%s '%s' must be greater than zero", vkey, vn->str);
		if (q == TS_Q_LENGTH && !(sp->value >= TS_RES_LENGTH_M))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "%s '%s' is shorter than 1 mm " RES_WHY, vkey, vn->str);
		if (q == TS_Q_LENGTH && !ts_units_in_range(sp->value, 0, MAX_ROUTE_M))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "%s '%s' is out of range (expected at most 20000 km)", vkey,
					 vn->str);
		if (q == TS_Q_RATIO && !ts_units_in_range(sp->value, 1, 10))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "%s %s is out of range (expected 1 to 10)", vkey, vn->str);
		/* a force per mass within the same figures in daN/t (N/kg x 100) */
		if (q == TS_Q_SPECIFIC &&
		    !(spec.value >= 0 && spec.value * (spec.per_mass ? 100 : 1) <= 100))
			return ts_err_at(e, TS_ERR_INPUT, d->file, vn->line, vn->col,
					 "%s '%s' is out of range (expected 0 to 100 %s)", vkey,
					 vn->str, spec.per_mass ? "daN/t" : "permille");
		*nout = i + 1;
	}
	return TS_OK;
}

static enum ts_status read_stops(const struct ts_ydoc *d, const struct ts_ynode *n,
				 struct ts_route *r, struct ts_err *e)
{
	enum ts_status st = ts_y_expect(d, n, "stops", TS_Y_SEQ, e);
	if (st)
		return st;
	if (n->n < 2)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "stops needs at least two stops (the first and the last)");
	if ((st = alloc_n((void **)&r->stops, n->n, sizeof *r->stops, e)))
		return st;
	static const char *const keys[] = {"at", "name", "dwell", NULL};
	for (size_t i = 0; i < n->n; i++) {
		const struct ts_ynode *it = n->items[i], *an, *nn;
		struct ts_stop *sp = &r->stops[i];
		if ((st = ts_y_keys(d, it, "stop", keys, e)) ||
		    (st = ts_y_req_quantity(d, it, "stop", "at", TS_Q_LENGTH, 0, &sp->at_m, e)) ||
		    (st = ts_y_need(d, it, "stop", "name", &nn, e)) ||
		    (st = ts_y_string(d, nn, "name", sp->name, sizeof sp->name, e)) ||
		    (st = ts_y_opt_quantity(d, it, "dwell", TS_Q_TIME, 0, &sp->dwell_s, e)))
			return st;
		const struct ts_ynode *dn = ts_y_get(it, "dwell");
		if (dn && sp->dwell_s > MAX_DWELL_S)
			return ts_err_at(e, TS_ERR_INPUT, d->file, dn->line, dn->col,
					 "dwell '%s' is out of range (expected at most 24 h)", dn->str);
		an = ts_y_get(it, "at");
		if (i > 0 && !(sp->at_m > r->stops[i - 1].at_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
					 "stop '%s' at %s is not after the previous stop '%s' (stops "
					 "must be in order along the route)", sp->name, an->str,
					 r->stops[i - 1].name);
		if (i > 0 && too_close(sp->at_m, r->stops[i - 1].at_m))
			return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
					 "stop '%s' at %s is less than 1 mm after the previous stop "
					 "'%s' " RES_WHY, sp->name, an->str, r->stops[i - 1].name);
		if (i == 0 && ts_units_unresolved(sp->at_m, TS_RES_LENGTH_M))
			return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
					 "stop '%s' at %s is less than 1 mm from 0 but not at 0 " RES_WHY,
					 sp->name, an->str);
		r->nstops = i + 1;
	}
	return TS_OK;
}

static enum ts_status check_inside(const struct ts_ydoc *d, const struct ts_ynode *list,
				   const char *what, double first_m, double last_m,
				   double length_m, struct ts_err *e)
{
	char a[32], b[32];
	if (last_m > length_m * (1 + 1e-12) || first_m < 0) {
		/* the spans are sorted: the last one reaches furthest */
		const struct ts_ynode *at = list;
		if (list->kind == TS_Y_SEQ && list->n && ts_y_get(list->items[list->n - 1], "to"))
			at = ts_y_get(list->items[list->n - 1], "to");
		fmt_km(a, sizeof a, first_m > length_m ? first_m : last_m);
		fmt_km(b, sizeof b, length_m);
		return ts_err_at(e, TS_ERR_INPUT, d->file, at->line, at->col,
				 "%s reach %s, beyond the end of the route at %s", what, a, b);
	}
	return TS_OK;
}

/* Every piece must start before the end of the route. */
static enum ts_status check_pieces(const struct ts_ydoc *d, const struct ts_ynode *list,
				   const char *what, const struct ts_piece *p, size_t n,
				   double length_m, struct ts_err *e)
{
	if (p[n - 1].from_m < length_m && !too_close(length_m, p[n - 1].from_m))
		return TS_OK;
	const struct ts_ynode *at = list;
	/* the entry of the last piece (of its direction, for limits): the
	 * last one from there */
	for (size_t k = list->kind == TS_Y_SEQ ? list->n : 0; k-- > 0;) {
		const struct ts_ynode *fn = ts_y_get(list->items[k], "from");
		double x;
		struct ts_err ig;
		ts_err_init(&ig);
		if (fn && !ts_y_quantity(d, fn, "from", TS_Q_LENGTH, &x, &ig) &&
		    x == p[n - 1].from_m) {
			at = list->items[k];
			break;
		}
	}
	char a[32], b[32];
	fmt_km(a, sizeof a, p[n - 1].from_m);
	fmt_km(b, sizeof b, length_m);
	if (p[n - 1].from_m < length_m)
		return ts_err_at(e, TS_ERR_INPUT, d->file, at->line, at->col,
				 "%s section from %s starts less than 1 mm before the end of the "
				 "route at %s " RES_WHY, what, a, b);
	return ts_err_at(e, TS_ERR_INPUT, d->file, at->line, at->col,
			 "%s section from %s starts at or beyond the end of the route at %s", what,
			 a, b);
}

/* --- main signals and their blocking-time figures (Pachl; UIC 406) --- */

/* The most a route setting, a sight-and-reaction or a release time may be:
 * each takes seconds to a minute or two; an hour is a typing error. */
#define MAX_BLOCK_S 3600.0

/* The five figures of `blocking:` that a signal may override, in the order
 * of block_value(). */
static const char *const block_keys[] = {"sighting", "overlap", "setup", "reaction", "release",
					 NULL};

static double *block_value(struct ts_signal *s, int k)
{
	double *const v[5] = {&s->sighting_m, &s->overlap_m, &s->setup_s, &s->reaction_s,
			      &s->release_s};
	return v[k];
}

/* The blocking-time figures @map gives, into @s (the others left as they
 * are): sighting and overlap lengths of 0 to 20000 km, times of 0 to 1 h. */
static enum ts_status read_block_values(const struct ts_ydoc *d, const struct ts_ynode *map,
					struct ts_signal *s, struct ts_err *e)
{
	for (int k = 0; block_keys[k]; k++) {
		const struct ts_ynode *n = ts_y_get(map, block_keys[k]);
		double *v = block_value(s, k);
		enum ts_status st;
		if (!n)
			continue;
		if (k < 2) {
			if ((st = ts_y_quantity_min(d, n, block_keys[k], TS_Q_LENGTH, 0, v, e)))
				return st;
			if (!ts_units_in_range(*v, 0, MAX_ROUTE_M))
				return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
						 "%s '%s' is out of range (expected at most 20000 km)",
						 block_keys[k], n->str);
		} else {
			if ((st = ts_y_quantity(d, n, block_keys[k], TS_Q_TIME, v, e)))
				return st;
			if (!ts_units_in_range(*v, 0, MAX_BLOCK_S))
				return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
						 "%s '%s' is out of range (expected 0 to 1 h)",
						 block_keys[k], n->str);
		}
	}
	return TS_OK;
}

/* A signal as read, before the signals are split by direction. */
struct sig_in {
	struct ts_signal s;
	int dir;                          /* DIR_UP or DIR_DOWN */
	size_t idx;                       /* its place in the list */
	size_t first;                     /* the first signal of its direction with its
					     name, when that is not itself; else SIZE_MAX */
	const struct ts_ynode *at, *name;
};

/* Signals by direction, then name, then place in the file. */
static int cmp_sig_name(const void *a, const void *b)
{
	const struct sig_in *p = *(const struct sig_in *const *)a,
			    *q = *(const struct sig_in *const *)b;
	if (p->dir != q->dir)
		return p->dir < q->dir ? -1 : 1;
	int c = strcmp(p->s.name, q->s.name);
	if (c)
		return c;
	return p->idx < q->idx ? -1 : p->idx > q->idx;
}

/* Each signal of @in (n of them) whose name an earlier one of its direction
 * has: its `first` set to that one's index.  Sorting keeps this
 * O(n log n) for a list of any length. */
static enum ts_status find_duplicates(struct sig_in *in, size_t n, struct ts_err *e)
{
	struct sig_in **by = malloc(n * sizeof *by);
	if (!by)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t i = 0; i < n; i++)
		by[i] = &in[i];
	qsort(by, n, sizeof *by, cmp_sig_name);
	for (size_t i = 1; i < n; i++)
		if (by[i]->dir == by[i - 1]->dir && !strcmp(by[i]->s.name, by[i - 1]->s.name))
			by[i]->first = by[i - 1]->first != SIZE_MAX ? by[i - 1]->first
								    : by[i - 1]->idx;
	free(by);
	return TS_OK;
}

/* One signal of the list: its keys, `at` and `name` (required), direction
 * (up by default), distant signal and the blocking figures over @dflt; at
 * and its distant signal inside the route of length @length_m. */
static enum ts_status read_signal(const struct ts_ydoc *d, const struct ts_ynode *it,
				  const struct ts_signal *dflt, double length_m,
				  struct sig_in *p, struct ts_err *e)
{
	static const char *const keys[] = {"at",       "name",    "direction", "distant",
					   "sighting", "overlap", "setup",     "reaction",
					   "release",  NULL};
	enum ts_status st;
	p->s = *dflt;
	p->first = SIZE_MAX;
	if ((st = ts_y_keys(d, it, "signal", keys, e)) ||
	    (st = ts_y_need(d, it, "signal", "at", &p->at, e)) ||
	    (st = ts_y_quantity_min(d, p->at, "at", TS_Q_LENGTH, 0, &p->s.at_m, e)) ||
	    (st = ts_y_need(d, it, "signal", "name", &p->name, e)) ||
	    (st = ts_y_string(d, p->name, "name", p->s.name, sizeof p->s.name, e)) ||
	    (st = direction_of(d, it, 0, DIR_UP, &p->dir, e)) ||
	    (st = ts_y_opt_quantity(d, it, "distant", TS_Q_LENGTH, 0, &p->s.distant_m, e)) ||
	    (st = read_block_values(d, it, &p->s, e)))
		return st;
	p->s.line = p->at->line;
	p->s.col = p->at->col;
	const struct ts_ynode *an = p->at, *dn = ts_y_get(it, "distant");
	const char *dname = p->dir == DIR_DOWN ? " (direction down)" : "";
	char a[32], b[32];
	if (p->s.at_m > length_m * (1 + 1e-12)) {
		fmt_km(b, sizeof b, length_m);
		return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
				 "signal '%s' at %s is beyond the end of the route at %s (expected "
				 "0 to the route's length)", p->s.name, an->str, b);
	}
	if (ts_units_unresolved(p->s.at_m, TS_RES_LENGTH_M))
		return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
				 "signal '%s' at %s is less than 1 mm from 0 but not at 0 " RES_WHY,
				 p->s.name, an->str);
	/* the distant signal stands the braking distance before its main
	 * signal in the direction of travel: lower chainage for an up signal,
	 * higher for a down one */
	if (p->dir == DIR_UP && p->s.distant_m > p->s.at_m * (1 + 1e-12)) {
		fmt_km(a, sizeof a, p->s.at_m - p->s.distant_m);
		fmt_km(b, sizeof b, p->s.at_m);
		return ts_err_at(e, TS_ERR_INPUT, d->file, dn->line, dn->col,
				 "the distant signal of '%s' at %s would stand at %s, before the "
				 "start of the route (expected a distant of at most %s)", p->s.name,
				 an->str, a, b);
	}
	if (p->dir == DIR_DOWN && p->s.at_m + p->s.distant_m > length_m * (1 + 1e-12)) {
		fmt_km(a, sizeof a, p->s.at_m + p->s.distant_m);
		fmt_km(b, sizeof b, length_m - p->s.at_m);
		return ts_err_at(e, TS_ERR_INPUT, d->file, dn->line, dn->col,
				 "the distant signal of '%s'%s at %s would stand at %s, beyond the "
				 "end of the route (a down signal's distant stands at 'at' + "
				 "distant; expected a distant of at most %s)", p->s.name, dname,
				 an->str, a, b);
	}
	return TS_OK;
}

/* `blocking:` (the route's defaults, each 0 unless given) and `signals:`,
 * split into those of the direction of travel (up) and the others, each
 * checked to be in ascending order of position with unique names. */
static enum ts_status read_signals(const struct ts_ydoc *d, const struct ts_ynode *root,
				   struct ts_route *r, struct ts_err *e)
{
	const struct ts_ynode *bn = ts_y_get(root, "blocking"), *sn = ts_y_get(root, "signals");
	struct ts_signal dflt;
	memset(&dflt, 0, sizeof dflt);
	enum ts_status st;
	if (bn && ((st = ts_y_keys(d, bn, "blocking", block_keys, e)) ||
		   (st = read_block_values(d, bn, &dflt, e))))
		return st;
	if (!sn)
		return TS_OK;
	if ((st = ts_y_expect(d, sn, "signals", TS_Y_SEQ, e)) || sn->n == 0)
		return st;
	size_t n = sn->n, nup = 0;
	struct sig_in *in = calloc(n, sizeof *in);
	if (!in)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	/* each signal on its own first, then how they stand to each other, in
	 * the order of the file */
	for (size_t i = 0; i < n && !st; i++) {
		in[i].idx = i;
		st = read_signal(d, sn->items[i], &dflt, r->length_m, &in[i], e);
		nup += in[i].dir == DIR_UP;
	}
	if (st || (st = find_duplicates(in, n, e)))
		goto done;
	size_t prev[2] = {SIZE_MAX, SIZE_MAX}; /* the last up and down signal */
	for (size_t i = 0; i < n; i++) {
		const struct sig_in *p = &in[i];
		const char *dname = p->dir == DIR_DOWN ? "down" : "up";
		size_t *pv = &prev[p->dir == DIR_DOWN];
		if (p->first != SIZE_MAX) {
			st = ts_err_at(e, TS_ERR_INPUT, d->file, p->name->line, p->name->col,
				       "signal name '%s' is given twice for direction %s (first at "
				       "line %d; expected each signal of a direction to have its own "
				       "name)", p->s.name, dname, in[p->first].name->line);
			goto done;
		}
		if (*pv != SIZE_MAX) {
			const struct sig_in *q = &in[*pv];
			if (p->s.at_m < q->s.at_m)
				st = ts_err_at(e, TS_ERR_INPUT, d->file, p->at->line, p->at->col,
					       "signal '%s' at %s comes before the previous signal "
					       "'%s' at %s of direction %s (expected the signals of a "
					       "direction in ascending order of 'at')", p->s.name,
					       p->at->str, q->s.name, q->at->str, dname);
			else if (p->s.at_m == q->s.at_m)
				st = ts_err_at(e, TS_ERR_INPUT, d->file, p->at->line, p->at->col,
					       "signal '%s' at %s stands at the same place as signal "
					       "'%s' of direction %s (expected one main signal per "
					       "place and direction)", p->s.name, p->at->str, q->s.name,
					       dname);
			else if (too_close(p->s.at_m, q->s.at_m))
				st = ts_err_at(e, TS_ERR_INPUT, d->file, p->at->line, p->at->col,
					       "signal '%s' at %s is less than 1 mm after the previous "
					       "signal '%s' of direction %s " RES_WHY, p->s.name,
					       p->at->str, q->s.name, dname);
			if (st)
				goto done;
		}
		*pv = i;
	}
	if (nup && !(r->signals = calloc(nup, sizeof *r->signals)))
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	else if (n > nup && !(r->signals_other = calloc(n - nup, sizeof *r->signals_other)))
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	if (st)
		goto done;
	for (size_t i = 0; i < n; i++) {
		if (in[i].dir == DIR_UP)
			r->signals[r->nsignals++] = in[i].s;
		else
			r->signals_other[r->nsignals_other++] = in[i].s;
	}
done:
	free(in);
	return st;
}

static enum ts_status read_route(const struct ts_ydoc *d, struct ts_route *r, struct ts_err *e)
{
	static const char *const keys[] = {"name", "source", "length", "gradients", "curves",
					   "speed_limits", "stops", "tunnels", "switches",
					   "signals", "blocking", NULL};
	const struct ts_ynode *root = d->root, *n;
	if (!root)
		return ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
				 "file is empty (expected a route: name, gradients, speed_limits, stops)");
	enum ts_status st = ts_y_keys(d, root, "route", keys, e);
	if (st)
		return st;
	if ((st = ts_y_need(d, root, "route", "name", &n, e)) ||
	    (st = ts_y_string(d, n, "name", r->name, sizeof r->name, e)))
		return st;
	if ((n = ts_y_get(root, "source")) && (st = ts_y_expect(d, n, "source", TS_Y_SCALAR, e)))
		return st;

	const struct ts_ynode *gn, *ln, *sn;
	if ((st = ts_y_need(d, root, "route", "gradients", &gn, e)) ||
	    (st = read_profile(d, gn, "gradients", "gradient", TS_Q_PERMILLE, &csv_gradient,
			       DIR_ANY, &r->gradients, &r->ngradients, e)) ||
	    (st = ts_y_need(d, root, "route", "speed_limits", &ln, e)) ||
	    (st = read_profile(d, ln, "speed_limits", "limit", TS_Q_SPEED, &csv_limit, DIR_UP,
			       &r->limits, &r->nlimits, e)) ||
	    (has_direction(ln) &&
	     (st = read_profile(d, ln, "speed_limits", "limit", TS_Q_SPEED, &csv_limit, DIR_DOWN,
				&r->limits_other, &r->nlimits_other, e))) ||
	    (st = ts_y_need(d, root, "route", "stops", &sn, e)) ||
	    (st = read_stops(d, sn, r, e)))
		return st;
	const struct ts_ynode *cn = ts_y_get(root, "curves"), *tn = ts_y_get(root, "tunnels"),
			      *wn = ts_y_get(root, "switches");
	if ((cn && (st = read_spans(d, cn, "curve", "radius", TS_Q_LENGTH, &r->curves,
				    &r->ncurves, e))) ||
	    (tn && (st = read_spans(d, tn, "tunnel", "factor", TS_Q_RATIO, &r->tunnels,
				    &r->ntunnels, e))) ||
	    (wn && (st = read_spans(d, wn, "switch", "resistance", TS_Q_SPECIFIC, &r->switches,
				    &r->nswitches, e))))
		return st;

	r->length_m = r->stops[r->nstops - 1].at_m;
	const struct ts_ynode *len = ts_y_get(root, "length");
	if (len) {
		if ((st = ts_y_quantity_min(d, len, "length", TS_Q_LENGTH, 1, &r->length_m, e)))
			return st;
		const struct ts_stop *last = &r->stops[r->nstops - 1];
		if (last->at_m > r->length_m * (1 + 1e-12)) {
			char a[32];
			fmt_km(a, sizeof a, last->at_m);
			const struct ts_ynode *it = sn->items[r->nstops - 1];
			const struct ts_ynode *an = ts_y_get(it, "at");
			return ts_err_at(e, TS_ERR_INPUT, d->file, an->line, an->col,
					 "stop '%s' at %s is outside the route (length %s)",
					 last->name, a, len->str);
		}
	}
	if (!(r->length_m > 0))
		return ts_err_at(e, TS_ERR_INPUT, d->file, sn->line, sn->col,
				 "the route has no length (the last stop is at 0 km)");
	if (r->length_m > MAX_ROUTE_M) {
		const struct ts_ynode *at = ts_y_get(sn->items[r->nstops - 1], "at");
		if (len)
			return ts_err_at(e, TS_ERR_INPUT, d->file, len->line, len->col,
					 "length '%s' is out of range (expected at most 20000 km)",
					 len->str);
		return ts_err_at(e, TS_ERR_INPUT, d->file, at->line, at->col,
				 "stop '%s' at %s is beyond 20000 km (expected a route of at most "
				 "20000 km)", r->stops[r->nstops - 1].name, at->str);
	}
	if ((st = check_pieces(d, gn, "gradient", r->gradients, r->ngradients, r->length_m, e)) ||
	    (st = check_pieces(d, ln, "speed limit", r->limits, r->nlimits, r->length_m, e)) ||
	    (r->limits_other && (st = check_pieces(d, ln, "speed limit (direction down)",
						   r->limits_other, r->nlimits_other,
						   r->length_m, e))))
		return st;
	if (r->ncurves && (st = check_inside(d, cn, "curves", r->curves[0].from_m,
					     r->curves[r->ncurves - 1].to_m, r->length_m, e)))
		return st;
	if (r->ntunnels && (st = check_inside(d, tn, "tunnels", r->tunnels[0].from_m,
					      r->tunnels[r->ntunnels - 1].to_m, r->length_m, e)))
		return st;
	if (r->nswitches && (st = check_inside(d, wn, "switches", r->switches[0].from_m,
					       r->switches[r->nswitches - 1].to_m, r->length_m, e)))
		return st;
	return read_signals(d, root, r, e);
}

enum ts_status ts_route_read_doc(const struct ts_ydoc *d, struct ts_route **out,
				 struct ts_err *e)
{
	*out = NULL;
	struct ts_route *r = calloc(1, sizeof *r);
	if (!r)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	snprintf(r->file, sizeof r->file, "%s", d->file);
	enum ts_status st = read_route(d, r, e);
	if (st) {
		ts_route_free(r);
		return st;
	}
	*out = r;
	return TS_OK;
}

enum ts_status ts_route_load(const char *path, struct ts_route **out, struct ts_err *e)
{
	*out = NULL;
	struct ts_ydoc *d;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	/* a railtoolkit running path: read as its trainsim equivalent */
	struct ts_ydoc *conv = NULL;
	enum ts_format f = ts_import_detect(d);
	if (f == TS_FMT_RTK_PATH)
		st = ts_import_reparse(d, f, &conv, e);
	else if (f != TS_FMT_TRAINSIM)
		st = ts_err_at(e, TS_ERR_INPUT, path, 1, 1,
			       "this is %s, not a route (expected a trainsim route or a railtoolkit "
			       "running path)", ts_format_name(f));
	if (!st)
		st = ts_route_read_doc(conv ? conv : d, out, e);
	ts_ydoc_free(conv);
	ts_ydoc_free(d);
	return st;
}
