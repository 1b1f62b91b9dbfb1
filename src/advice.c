/* advice.c - driver advice read back from a file (the advice CSV, or the
 * JSON of a timetable or a run), every stretch checked against the route
 * and every error placed at its field; the stretches that describe a drive. */
#include <errno.h>
#include <fenv.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "trainsim/advice.h"

/* the highest speed a route allows (its limits: at most 600 km/h) */
#define MAX_SPEED_MPS (600 / 3.6)
#define ACTIONS "power, hold, coast or brake"
#define COLUMNS "section, from_m or from_km, to_m or to_km, action, speed_kmh or speed_mps"

static const char *const action_names[] = {"power", "hold", "coast", "brake"};

/* One field as written, where it is, and its factor to SI */
struct field {
	const char *key;   /* its column or key: "from_km" */
	const char *text;
	int line, col;
	double scale;
};

struct reader {
	const char *file;
	const struct ts_route *rt;
	struct ts_err *e;
	struct ts_advice *a;      /* the stretches so far */
	size_t n, cap;
	size_t *count;            /* [nsections]: stretches of each section */
	double last_to_m;         /* where the previous stretch ends (-INFINITY: none) */
};

static enum ts_status at(const struct reader *r, const struct field *f, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static enum ts_status at(const struct reader *r, const struct field *f, const char *fmt, ...)
{
	char msg[sizeof r->e->msg];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return ts_err_at(r->e, TS_ERR_INPUT, r->file, f->line, f->col, "%s", msg);
}

/* A plain decimal number of magnitude at most 1e12, times its factor. */
static enum ts_status number(const struct reader *r, const struct field *f, double *x)
{
	char *end;
	/* no overflow trap under the caller's FP traps (see units.c) */
	fenv_t env;
	feholdexcept(&env);
	double v = strtod(f->text, &end);
	fesetenv(&env);
	if (end == f->text || *end || !isfinite(v) || strpbrk(f->text, "nNiIxX"))
		return at(r, f, "%s '%s' is not a number (expected a plain decimal number)", f->key,
			  f->text);
	if (!(fabs(v) <= 1e12))
		return at(r, f, "%s '%s' is out of range (expected a magnitude below 1e12)", f->key,
			  f->text);
	*x = v * f->scale;
	return TS_OK;
}

static enum ts_status action_of(const struct reader *r, const struct field *f,
				enum ts_action *out)
{
	for (size_t k = 0; k < 4; k++)
		if (!strcmp(f->text, action_names[k])) {
			*out = (enum ts_action)k;
			return TS_OK;
		}
	const char *dym = ts_did_you_mean(f->text, action_names, 4);
	if (dym)
		return at(r, f, "unknown action '%s' (did you mean '%s'?)", f->text, dym);
	return at(r, f, "unknown action '%s' (expected " ACTIONS ")", f->text);
}

static enum ts_status outside(const struct reader *r, const struct field *f, size_t sec)
{
	const struct ts_stop *s0 = &r->rt->stops[sec], *s1 = &r->rt->stops[sec + 1];
	return at(r, f, "%s '%s' is outside section %zu, %s to %s (%.3f to %.3f km; expected "
			"each stretch between two consecutive stops)", f->key, f->text, sec + 1,
		  s0->name, s1->name, s0->at_m / 1000, s1->at_m / 1000);
}

/* One stretch of section @sec (from 0) from its fields, checked and kept.
 * Its ends may lie within a millimetre (and the rounding of ten
 * significant digits) outside the section, where a stop's position written
 * out and read back lands; they are then put on the stop. */
static enum ts_status add(struct reader *r, size_t sec, const struct field *ff,
			  const struct field *ft, const struct field *fa, const struct field *fs)
{
	double from, to, speed;
	enum ts_action act = TS_ACT_POWER;
	enum ts_status st;
	if ((st = number(r, ff, &from)) || (st = number(r, ft, &to)) ||
	    (st = action_of(r, fa, &act)) || (st = number(r, fs, &speed)))
		return st;
	if (!ts_units_in_range(speed, 0, MAX_SPEED_MPS))
		return at(r, fs, "%s '%s' is out of range (expected 0 to 600 km/h)", fs->key,
			  fs->text);
	if (ts_units_unresolved(speed, TS_RES_SPEED_MPS))
		return at(r, fs, "%s '%s' is less than the resolution of speeds, 1e-6 m/s (expected "
				 "0, or at least 0.0000036 km/h)", fs->key, fs->text);
	if (!(from < to))
		return at(r, ft, "%s '%s' is not after %s '%s' (expected a stretch from a place to "
				 "a later one)", ft->key, ft->text, ff->key, ff->text);
	double s0 = r->rt->stops[sec].at_m, s1 = r->rt->stops[sec + 1].at_m;
	double tol0 = TS_RES_LENGTH_M + 1e-9 * fabs(s0), tol1 = TS_RES_LENGTH_M + 1e-9 * fabs(s1);
	if (from < s0 - tol0 || from >= s1)
		return outside(r, ff, sec);
	if (to <= s0 || to > s1 + tol1)
		return outside(r, ft, sec);
	from = fmax(from, s0);
	to = fmin(to, s1);
	if (from < r->last_to_m)
		return at(r, ff, "%s '%s' is before the end of the previous stretch at %.3f km "
				 "(expected stretches in order of position, not overlapping)", ff->key,
			  ff->text, r->last_to_m / 1000);
	if (r->n == TS_ADVICE_MAX_STRETCHES)
		return at(r, ff, "more than %d stretches (expected at most %d)",
			  TS_ADVICE_MAX_STRETCHES, TS_ADVICE_MAX_STRETCHES);
	if (r->n == r->cap) {
		size_t nc = r->cap ? 2 * r->cap : 64;
		struct ts_advice *na = realloc(r->a, nc * sizeof *na);
		if (!na)
			return ts_err_set(r->e, TS_ERR_NOMEM, "out of memory for the advice");
		r->a = na;
		r->cap = nc;
	}
	r->a[r->n++] = (struct ts_advice){from, to, act, speed};
	r->count[sec]++;
	r->last_to_m = to;
	return TS_OK;
}

/* ---- the advice CSV ---- */

/* Header column @k (from 0) named @name: its factor to SI, 0 if not one of
 * @names (NULL-ended) with @scales */
static double column_scale(const char *name, const char *const *names, const double *scales)
{
	for (size_t k = 0; names[k]; k++)
		if (!strcmp(name, names[k]))
			return scales[k];
	return 0;
}

static enum ts_status read_csv(struct reader *r, char *buf)
{
	static const char *const sec_names[] = {"section", NULL};
	static const char *const from_names[] = {"from_m", "from_km", NULL};
	static const char *const to_names[] = {"to_m", "to_km", NULL};
	static const char *const act_names[] = {"action", NULL};
	static const char *const speed_names[] = {"speed_kmh", "speed_mps", NULL};
	static const char *const *const names[5] = {sec_names, from_names, to_names, act_names,
						   speed_names};
	static const double one[] = {1}, pos[] = {1, 1000}, speed[] = {1 / 3.6, 1};
	static const double *const scales[5] = {one, pos, pos, one, speed};
	static const char *const expect[5] = {"section", "from_m or from_km", "to_m or to_km",
					      "action", "speed_kmh or speed_mps"};
	double scale[5] = {0};
	char head[5][32];
	int header = 0, lineno = 0;
	char *cursor = buf, *line;
	while ((line = ts_csv_next_line(&cursor, &lineno))) {
		char *f[5] = {NULL, NULL, NULL, NULL, NULL};
		size_t nf = ts_csv_split(line, f, 5);
		if (!header) {
			if (nf != 5)
				return ts_err_at(r->e, TS_ERR_SYNTAX, r->file, lineno, 1,
						 "header must name five columns, found %zu (expected "
						 COLUMNS ")", nf);
			for (int k = 0; k < 5; k++) {
				scale[k] = column_scale(f[k], names[k], scales[k]);
				if (scale[k] == 0)
					return ts_err_at(r->e, TS_ERR_INPUT, r->file, lineno,
							 (int)(f[k] - line) + 1,
							 "column %d '%s' is not %s (the first line "
							 "names the columns: " COLUMNS ")", k + 1, f[k],
							 expect[k]);
				snprintf(head[k], sizeof head[k], "%s", f[k]);
			}
			header = 1;
			continue;
		}
		if (nf != 5)
			return ts_err_at(r->e, TS_ERR_SYNTAX, r->file, lineno, 1,
					 "expected 5 fields, found %zu", nf);
		struct field fd[5];
		for (int k = 0; k < 5; k++)
			fd[k] = (struct field){head[k], f[k], lineno, (int)(f[k] - line) + 1, scale[k]};
		char *end;
		errno = 0;
		long sec = strtol(f[0], &end, 10);
		size_t ns = r->rt->nstops - 1;
		if (end == f[0] || *end || errno || sec < 1 || (unsigned long)sec > ns)
			return at(r, &fd[0], "section '%s' is not a section of the route (expected a "
					     "whole number from 1 to %zu)", f[0], ns);
		enum ts_status st = add(r, (size_t)sec - 1, &fd[1], &fd[2], &fd[3], &fd[4]);
		if (st)
			return st;
	}
	if (!r->n)
		return ts_err_at(r->e, TS_ERR_INPUT, r->file, lineno ? lineno : 1, 1,
				 "no advice rows (expected a header and at least one row: " COLUMNS
				 ")");
	return TS_OK;
}

/* ---- the JSON of a timetable or a run (a file whose first character is
 * '{' or '[') ---- */

static const char *kind_name(enum ts_ykind k)
{
	return k == TS_Y_SCALAR ? "a value" : k == TS_Y_SEQ ? "a list" : "a mapping";
}

/* The field of @map under @key (or its other unit @alt, factor @alt_scale),
 * exactly one of them, a value */
static enum ts_status pick(const struct reader *r, const struct ts_ydoc *d,
			   const struct ts_ynode *map, const char *key, double scale,
			   const char *alt, double alt_scale, struct field *f)
{
	const struct ts_ynode *n = ts_y_get(map, key), *m = alt ? ts_y_get(map, alt) : NULL;
	if (n && m)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, m->line, m->col,
				 "both %s and %s given (expected one of them)", key, alt);
	if (!n && !m) {
		if (alt)
			return ts_err_at(r->e, TS_ERR_INPUT, d->file, map->line, map->col,
					 "an advice stretch has no '%s' (required; or '%s')", key, alt);
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, map->line, map->col,
				 "an advice stretch has no '%s' (required)", key);
	}
	if (m) {
		n = m;
		key = alt;
		scale = alt_scale;
	}
	if (n->kind != TS_Y_SCALAR)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s is %s (expected a value)", key, kind_name(n->kind));
	*f = (struct field){key, n->str, n->line, n->col, scale};
	return TS_OK;
}

static enum ts_status read_stretches(struct reader *r, const struct ts_ydoc *d, size_t sec,
				     const struct ts_ynode *adv)
{
	static const char *const keys[] = {"from_m", "from_km", "to_m", "to_km", "action",
					   "speed_kmh", "speed_mps", NULL};
	enum ts_status st = ts_y_expect(d, adv, "advice", TS_Y_SEQ, r->e);
	for (size_t k = 0; !st && k < adv->n; k++) {
		const struct ts_ynode *s = adv->items[k];
		struct field ff, ft, fa, fs;
		if (!(st = ts_y_keys(d, s, "an advice stretch", keys, r->e)) &&
		    !(st = pick(r, d, s, "from_m", 1, "from_km", 1000, &ff)) &&
		    !(st = pick(r, d, s, "to_m", 1, "to_km", 1000, &ft)) &&
		    !(st = pick(r, d, s, "action", 1, NULL, 0, &fa)) &&
		    !(st = pick(r, d, s, "speed_kmh", 1 / 3.6, "speed_mps", 1, &fs)))
			st = add(r, sec, &ff, &ft, &fa, &fs);
	}
	return st;
}

/* A section's "from" or "to" (when given) names the route's stop @stop */
static enum ts_status same_stop(const struct reader *r, const struct ts_ydoc *d,
				const struct ts_ynode *sec, const char *key, size_t i, size_t stop)
{
	const struct ts_ynode *n = ts_y_get(sec, key);
	const char *want = r->rt->stops[stop].name;
	if (!n || (n->kind == TS_Y_SCALAR && !strcmp(n->str, want)))
		return TS_OK;
	if (n->kind != TS_Y_SCALAR)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "section %zu's %s is %s (expected the stop name '%s')", i + 1, key,
				 kind_name(n->kind), want);
	return ts_err_at(r->e, TS_ERR_INPUT, d->file, n->line, n->col,
			 "section %zu runs %s '%s', but the route's runs %s '%s' (expected the "
			 "sections of the route, in order)", i + 1, key, n->str, key, want);
}

static enum ts_status read_json(struct reader *r, const struct ts_ydoc *d)
{
	const struct ts_ynode *root = d->root, *secs;
	if (!root)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, 1, 1, "empty document (expected a "
								    "JSON object with 'sections')");
	enum ts_status st = ts_y_expect(d, root, "the advice", TS_Y_MAP, r->e);
	if (st)
		return st;
	const struct ts_ynode *rn = ts_y_get(root, "route");
	if (rn && (rn->kind != TS_Y_SCALAR || strcmp(rn->str, r->rt->name)))
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, rn->line, rn->col,
				 "the advice is for route '%s', not '%s' (expected the route it "
				 "was made for)", rn->kind == TS_Y_SCALAR ? rn->str : "?",
				 r->rt->name);
	if ((st = ts_y_need(d, root, "the advice", "sections", &secs, r->e)) ||
	    (st = ts_y_expect(d, secs, "sections", TS_Y_SEQ, r->e)))
		return st;
	size_t ns = r->rt->nstops - 1;
	if (secs->n != ns)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, secs->line, secs->col,
				 "%zu sections, but the route has %zu (expected one section per "
				 "pair of consecutive stops)", secs->n, ns);
	int any = 0;
	for (size_t i = 0; i < ns; i++) {
		const struct ts_ynode *s = secs->items[i], *adv;
		if ((st = ts_y_expect(d, s, "a section", TS_Y_MAP, r->e)) ||
		    (st = same_stop(r, d, s, "from", i, i)) ||
		    (st = same_stop(r, d, s, "to", i, i + 1)))
			return st;
		if (!(adv = ts_y_get(s, "advice")))
			continue;
		any = 1;
		if ((st = read_stretches(r, d, i, adv)))
			return st;
	}
	if (!any)
		return ts_err_at(r->e, TS_ERR_INPUT, d->file, secs->line, secs->col,
				 "no section has 'advice' (expected the JSON of `trainsim "
				 "timetable --eco --json` or of `trainsim run --advice --json`)");
	return TS_OK;
}

/* ---- the plan ---- */

void ts_advice_free(struct ts_advice_plan *p)
{
	if (!p)
		return;
	free(p->file);
	free(p->drives);
	free(p->stretches);
	free(p);
}

/* The plan of the stretches @r read, which it takes */
static enum ts_status make_plan(struct reader *r, const char *path, struct ts_advice_plan **out)
{
	size_t ns = r->rt->nstops - 1;
	struct ts_advice_plan *p = calloc(1, sizeof *p);
	if (!p || !(p->drives = calloc(ns, sizeof *p->drives)) || !(p->file = strdup(path))) {
		ts_advice_free(p);
		return ts_err_set(r->e, TS_ERR_NOMEM, "out of memory for the advice");
	}
	p->nsections = ns;
	p->stretches = r->a;
	p->nstretches = r->n;
	r->a = NULL;
	size_t k = 0;
	for (size_t i = 0; i < ns; i++) {
		p->drives[i] = (struct ts_drive)TS_DRIVE_INIT;
		p->drives[i].nadvice = r->count[i];
		p->drives[i].advice = r->count[i] ? p->stretches + k : NULL;
		p->nadvised += r->count[i] > 0;
		k += r->count[i];
	}
	*out = p;
	return TS_OK;
}

enum ts_status ts_advice_load(const char *path, const struct ts_route *route,
			      struct ts_advice_plan **out, struct ts_err *e)
{
	*out = NULL;
	if (route->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the route has fewer than two stops, so no "
						   "section to advise", path);
	char *buf;
	size_t len;
	enum ts_status st = ts_read_file(path, &buf, &len, e);
	if (st)
		return st;
	struct reader r = {path, route, e, NULL, 0, 0, NULL, -INFINITY};
	r.count = calloc(route->nstops - 1, sizeof *r.count);
	const char *c = buf;
	if (len >= 3 && !memcmp(c, "\xEF\xBB\xBF", 3))
		c += 3;
	while (*c == ' ' || *c == '\t' || *c == '\r' || *c == '\n')
		c++;
	if (!r.count) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory for the advice");
	} else if (*c == '{' || *c == '[') {
		struct ts_ydoc *d = NULL;
		if (!(st = ts_ydoc_parse(path, buf, len, &d, e)))
			st = read_json(&r, d);
		ts_ydoc_free(d);
	} else if (!(st = ts_csv_text(path, buf, &len, e))) {
		st = read_csv(&r, buf);
	}
	free(buf);
	if (!st)
		st = make_plan(&r, path, out);
	free(r.a);
	free(r.count);
	return st;
}

/* ---- the stretches of a drive ---- */

static int minimum_time(const struct ts_drive *d)
{
	return !d || (!d->nadvice && !(d->cruise_mps > 0) && d->ceiling_scale == 1 &&
		      !isfinite(d->coast_from_m));
}

size_t ts_advice_of_drive(const struct ts_drive *d, double from_m, double to_m,
			  struct ts_advice *one, const struct ts_advice **out)
{
	*out = NULL;
	if (d && d->nadvice) {
		*out = d->advice;
		return d->nadvice;
	}
	if (!minimum_time(d))
		return 0;
	*one = (struct ts_advice){from_m, to_m, TS_ACT_POWER, 0};
	*out = one;
	return 1;
}

int ts_advice_too_short(const struct ts_advice *a)
{
	return !(a->to_m - a->from_m >= TS_RES_LENGTH_M);
}

void ts_advice_drive_phrase(char *buf, size_t n, const struct ts_drive *d)
{
	if (minimum_time(d)) {
		snprintf(buf, n, "full effort");
		return;
	}
	size_t k = 0;
	buf[0] = '\0';
#define PART(...)                                                               \
	do {                                                                    \
		if (k < n)                                                      \
			k += (size_t)snprintf(buf + k, n - k, "%s", k ? ", " : ""); \
		if (k < n)                                                      \
			k += (size_t)snprintf(buf + k, n - k, __VA_ARGS__);     \
	} while (0)
	if (d->ceiling_scale != 1)
		PART("every speed ceiling scaled by %.3f", d->ceiling_scale);
	if (d->cruise_mps > 0)
		PART("speeds capped at %.1f km/h", d->cruise_mps * 3.6);
	if (isfinite(d->coast_from_m))
		PART("coasting from %.3f km", d->coast_from_m / 1000);
	if (d->nadvice)
		PART("%zu stretches of advice", d->nadvice);
#undef PART
}
