/* train.c - trains: a consist spec ("2*el18 + 980t*wagon_4x18t") or a
 * train file -> struct ts_train, its vehicles found in the stock (stock.c),
 * and the train's totals; the last stage of the rolling stock. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "stock_private.h"

/* where a spec's characters are: "--train" (column = offset + 1), or a
 * `consist:` value in a train file, whose paths are relative to @base (the
 * train file; NULL: the working directory) */
struct spec_place {
	const char *file;
	int line, col;
	const char *base;
};

#define SPEC_ERR(off, ...) \
	ts_err_at(e, TS_ERR_INPUT, pl->file, pl->line, pl->col + (int)(off), __VA_ARGS__)

static enum ts_status build_spec(struct ts_stock *stock, const char *spec,
				 const struct spec_place *pl, struct ts_vehicle **local,
				 size_t nlocal, struct ts_train **out, struct ts_err *e);

/* A train file: name, optional source, the consist as a spec string, and
 * optionally its own vehicles (looked up before the stock directory). */
static enum ts_status train_doc(struct ts_stock *stock, const struct ts_ydoc *d,
				struct ts_train **out, struct ts_err *e)
{
	static const char *const keys[] = {"name", "source", "consist", "vehicles", NULL};
	const struct ts_ynode *r = d->root, *n, *c, *vs;
	char name[128], consist[512];
	enum ts_status st;
	if (!r)
		return ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
				 "file is empty (expected a train: name and consist)");
	if ((st = ts_y_keys(d, r, "train", keys, e)) ||
	    (st = ts_y_need(d, r, "train", "name", &n, e)) ||
	    (st = ts_y_string(d, n, "name", name, sizeof name, e)) ||
	    (st = ts_y_need(d, r, "train", "consist", &c, e)) ||
	    (st = ts_y_string(d, c, "consist", consist, sizeof consist, e)))
		return st;
	struct ts_vehicle **local = NULL;
	size_t nlocal = 0;
	if ((vs = ts_y_get(r, "vehicles"))) {
		if ((st = ts_y_expect(d, vs, "vehicles", TS_Y_SEQ, e)))
			return st;
		if (!(local = calloc(vs->n ? vs->n : 1, sizeof *local)))
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		for (size_t i = 0; i < vs->n && !st; i++) {
			struct ts_vehicle *v = calloc(1, sizeof *v);
			if (!v) {
				st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
				break;
			}
			snprintf(v->file, sizeof v->file, "%s", d->file);
			local[nlocal++] = v;
			st = ts_vehicle_read(d, vs->items[i], 0, v, e);
			for (size_t k = 0; !st && k + 1 < nlocal; k++)
				if (!strcmp(local[k]->id, v->id)) {
					const struct ts_ynode *idn = ts_y_get(vs->items[i], "id");
					st = ts_err_at(e, TS_ERR_INPUT, d->file, idn->line, idn->col,
						       "vehicle id '%s' given twice", v->id);
				}
		}
	}
	if (!st) {
		struct spec_place pl = {d->file, c->line, c->col + c->quoted, d->file};
		st = build_spec(stock, consist, &pl, local, nlocal, out, e);
	}
	if (st) {
		for (size_t i = 0; i < nlocal; i++)
			ts_vehicle_free(local[i]);
		free(local);
		return st;
	}
	(*out)->own = local;
	(*out)->nown = nlocal;
	return TS_OK;
}

/* A train file's document; railtoolkit and OSRD rolling stock are read as
 * their trainsim equivalent. */
static enum ts_status train_of_doc(struct ts_stock *stock, const struct ts_ydoc *d,
				   struct ts_train **out, struct ts_err *e)
{
	enum ts_status st = TS_OK;
	struct ts_ydoc *conv = NULL;
	enum ts_format f = ts_import_detect(d);
	if (f == TS_FMT_RTK_STOCK || f == TS_FMT_OSRD_STOCK) {
		st = ts_import_reparse(d, f, &conv, e);
	} else if (f != TS_FMT_TRAINSIM) {
		st = ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
			       "this is %s, not a train (expected a trainsim train file, or railtoolkit "
			       "or OSRD rolling stock)", ts_format_name(f));
	}
	if (!st)
		st = train_doc(stock, conv ? conv : d, out, e);
	ts_ydoc_free(conv);
	return st;
}

enum ts_status ts_train_read_doc(struct ts_stock *stock, const struct ts_ydoc *d,
				 struct ts_train **out, struct ts_err *e)
{
	*out = NULL;
	return train_of_doc(stock, d, out, e);
}

static enum ts_status add_group(struct ts_train *t, const struct ts_vehicle *v, double count,
				struct ts_err *e);
static void train_totals(struct ts_train *t);

/* The group of @count vehicles @v, whose id must name no other vehicle in
 * @t (outputs and --vehicle tell vehicles apart by id); @off places an
 * error in the spec. */
static enum ts_status add_vehicle(struct ts_train *t, const struct ts_vehicle *v, double count,
				  const struct spec_place *pl, size_t off, struct ts_err *e)
{
	for (size_t k = 0; k < t->ngroups; k++) {
		const struct ts_vehicle *o = t->groups[k].v;
		if (o != v && !strcmp(o->id, v->id))
			return SPEC_ERR(off, "vehicle '%s' from %s is not the '%s' from %s earlier in "
					"the train (expected each id to name one vehicle in a train)",
					v->id, v->file, o->id, o->file);
	}
	return add_group(t, v, count, e);
}

/* A spec that is one path: a train file as such (today's form, its own
 * vehicles owned by the train), or a vehicle file, a train of one. */
static enum ts_status whole_file(struct ts_stock *stock, const char *spec,
				 const struct spec_place *pl, struct ts_train **out,
				 struct ts_err *e)
{
	char path[512];
	size_t b = strspn(spec, " "), l = strlen(spec);
	while (l > b && spec[l - 1] == ' ')
		l--;
	if (l - b >= sizeof path)
		return SPEC_ERR(0, "train spec is longer than %zu characters", sizeof path - 1);
	memcpy(path, spec + b, l - b);
	path[l - b] = '\0';
	struct ts_ydoc *d;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	const struct ts_ynode *r = d->root;
	int vehicle = ts_import_detect(d) == TS_FMT_TRAINSIM && r && r->kind == TS_Y_MAP &&
		      ts_y_get(r, "id") && !ts_y_get(r, "consist");
	if (!vehicle)
		st = train_of_doc(stock, d, out, e);
	ts_ydoc_free(d);
	if (!vehicle)
		return st;
	struct ts_vehicle *v;
	struct ts_train *ft, *t;
	int at_path;
	struct ts_err sub;
	ts_err_init(&sub);
	if ((st = ts_stock_file(stock, path, 0, 0, &v, &ft, &at_path, &sub)))
		return at_path ? SPEC_ERR(b, "%s", sub.msg) : ts_err_set(e, sub.status, "%s", sub.msg);
	if (!(t = calloc(1, sizeof *t)))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	snprintf(t->spec, sizeof t->spec, "%s", path);
	if ((st = add_group(t, v, 1, e))) {
		ts_train_free(t);
		return st;
	}
	train_totals(t);
	if (t->traction_units == 0) {
		ts_train_free(t);
		return SPEC_ERR(b, "the train has no locomotive or multiple unit");
	}
	*out = t;
	return TS_OK;
}

enum ts_status ts_train_build_at(struct ts_stock *stock, const char *spec, const char *file,
				 int line, int col, struct ts_train **out, struct ts_err *e)
{
	*out = NULL;
	struct spec_place pl = {file, line, col, NULL};
	if (!strpbrk(spec, "+*") && ts_stock_is_path(spec))
		return whole_file(stock, spec, &pl, out, e);
	return build_spec(stock, spec, &pl, NULL, 0, out, e);
}

enum ts_status ts_train_build(struct ts_stock *stock, const char *spec, struct ts_train **out,
			      struct ts_err *e)
{
	return ts_train_build_at(stock, spec, "--train", 1, 1, out, e);
}

void ts_train_free(struct ts_train *t)
{
	if (!t)
		return;
	for (size_t i = 0; i < t->nown; i++)
		ts_vehicle_free(t->own[i]);
	free(t->own);
	free(t->groups);
	free(t);
}

static enum ts_status add_group(struct ts_train *t, const struct ts_vehicle *v, double count,
				struct ts_err *e)
{
	struct ts_group *g = realloc(t->groups, (t->ngroups + 1) * sizeof *g);
	if (!g)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	t->groups = g;
	t->groups[t->ngroups].v = v;
	t->groups[t->ngroups].count = count;
	t->ngroups++;
	return TS_OK;
}

static void train_totals(struct ts_train *t)
{
	t->max_speed_mps = INFINITY;
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_group *g = &t->groups[i];
		const struct ts_vehicle *v = g->v;
		t->mass_kg += g->count * v->mass_kg;
		/* the rotating masses (wheelsets, motors, gears) do not grow with
		 * the load: the factor is on the tare */
		double rot_kg = (v->rotating_mass_factor - 1) * v->tare_mass_kg;
		t->eff_mass_kg += g->count * (v->mass_kg + rot_kg);
		t->length_m += g->count * v->length_m;
		if (v->max_speed_mps < t->max_speed_mps)
			t->max_speed_mps = v->max_speed_mps;
		if (v->has_traction) {
			t->adhesive_mass_kg += g->count * v->adhesive_mass_kg;
			t->starting_effort_N += g->count * v->starting_effort_N;
			t->traction_units += (size_t)lround(g->count);
		}
		if (v->brake_decel_mps2 > 0 &&
		    (t->brake_decel_mps2 == 0 || v->brake_decel_mps2 < t->brake_decel_mps2))
			t->brake_decel_mps2 = v->brake_decel_mps2;
		t->brake_force_N += g->count * v->brake_force_N;
		t->aux_power_W += g->count * v->aux_power_W;
	}
}

/* Join @rel to the directory of @base (NULL: as it is). */
static void rel_path(char *out, size_t n, const char *base, const char *rel)
{
	const char *sl = base ? strrchr(base, '/') : NULL;
	if (rel[0] == '/' || !sl)
		snprintf(out, n, "%s", rel);
	else
		snprintf(out, n, "%.*s/%s", (int)(sl - base), base, rel);
}

/* The term at @off of a spec that names a file (@term, relative to the
 * spec's base): a vehicle file into *@v, or a train file, whose groups are
 * added to @t here.  @count: the term's count or mass was given (a train
 * file takes none), as the text @count_text at @count_off. */
static enum ts_status file_term(struct ts_stock *stock, const char *term, const char *count_text,
				size_t count_off, const struct spec_place *pl, size_t off,
				struct ts_train *t, const struct ts_vehicle **v, struct ts_err *e)
{
	char path[1024];
	rel_path(path, sizeof path, pl->base, term);
	struct ts_vehicle *fv;
	struct ts_train *ft;
	int at_path;
	struct ts_err sub;
	ts_err_init(&sub);
	*v = NULL;
	if (ts_stock_file(stock, path, 1, 0, &fv, &ft, &at_path, &sub))
		return at_path ? SPEC_ERR(off, "%s", sub.msg) : ts_err_set(e, sub.status, "%s", sub.msg);
	if (fv) {
		*v = fv;
		return TS_OK;
	}
	/* a count would multiply a whole consist, which a spec cannot write
	 * back for its groups: refused rather than guessed */
	if (count_text)
		return SPEC_ERR(count_off, "'%s' before the train file '%s': a train file takes no "
				"count or mass (expected the file alone; its consist stands there "
				"as it is)", count_text, term);
	enum ts_status st = TS_OK;
	for (size_t k = 0; k < ft->ngroups && !st; k++)
		st = add_vehicle(t, ft->groups[k].v, ft->groups[k].count, pl, off, e);
	return st;
}

static enum ts_status build_spec(struct ts_stock *stock, const char *spec,
				 const struct spec_place *pl, struct ts_vehicle **local,
				 size_t nlocal, struct ts_train **out, struct ts_err *e)
{
	*out = NULL;
	size_t len = strlen(spec);
	if (len >= sizeof((struct ts_train *)0)->spec)
		return SPEC_ERR(0, "train spec is longer than %zu characters",
				sizeof((struct ts_train *)0)->spec - 1);
	struct ts_train *t = calloc(1, sizeof *t);
	if (!t)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	memcpy(t->spec, spec, len + 1);
	enum ts_status st = TS_OK;
	size_t i = 0;
	if (spec[strspn(spec, " ")] == '\0') {
		ts_train_free(t);
		return SPEC_ERR(0, "train spec is empty (expected vehicle ids joined by '+', "
				"such as 'el18 + 17*wagon_4x18t')");
	}
	for (;;) {
		while (spec[i] == ' ')
			i++;
		/* optional count: "17*" or "980t*" / "980 t*" */
		double count = 1;
		size_t termstart = i;
		const char *star = strchr(spec + i, '*');
		const char *plus = strchr(spec + i, '+');
		int has_count = star && (!plus || star < plus);
		char buf[128], term[512];
		if (has_count) {
			size_t cl = (size_t)(star - (spec + i));
			if (cl == 0 || cl >= sizeof buf) {
				st = SPEC_ERR(i, "expected a count or a mass before '*'");
				break;
			}
			memcpy(buf, spec + i, cl);
			buf[cl] = '\0';
			while (cl && buf[cl - 1] == ' ')
				buf[--cl] = '\0';
			char *end;
			long c = strtol(buf, &end, 10);
			double mass_kg = 0;
			char why[256];
			if (*end == '\0') {
				if (c < 1 || c > 100000) {
					st = SPEC_ERR(i, "count '%s' is out of range (expected 1 to 100000)", buf);
					break;
				}
				count = (double)c;
			} else if (ts_units_parse(buf, TS_Q_MASS, NULL, &mass_kg, why, sizeof why) == 0) {
				if (!(mass_kg > 0)) {
					st = SPEC_ERR(i, "mass '%s' must be greater than zero", buf);
					break;
				}
				count = -mass_kg; /* resolved once the vehicle is known */
			} else {
				st = SPEC_ERR(i, "'%s' before '*' is neither a whole count nor a mass "
					      "such as 980t", buf);
				break;
			}
			i = (size_t)(star - spec) + 1;
			while (spec[i] == ' ')
				i++;
		}
		size_t idstart = i;
		while (spec[i] && spec[i] != '+' && spec[i] != ' ')
			i++;
		size_t idl = i - idstart;
		if (idl == 0) {
			if (spec[idstart])
				st = SPEC_ERR(idstart, "expected a vehicle id before '%c'", spec[idstart]);
			else
				st = SPEC_ERR(idstart, "expected a vehicle id at the end of the spec");
			break;
		}
		memcpy(term, spec + idstart, idl);
		term[idl] = '\0';
		const struct ts_vehicle *v = NULL;
		if (ts_stock_is_path(term)) {
			if ((st = file_term(stock, term, has_count ? buf : NULL, termstart, pl, idstart,
					    t, &v, e)))
				break;
		} else if (idl >= 64) {
			st = SPEC_ERR(idstart, "vehicle id is longer than 63 characters");
			break;
		} else {
			struct ts_err sub;
			ts_err_init(&sub);
			int at_path;
			for (size_t k = 0; k < nlocal && !v; k++)
				if (!strcmp(local[k]->id, term))
					v = local[k];
			if (!v && ts_stock_lookup(stock, term, &v, &at_path, &sub)) {
				/* a vehicle file's own error already names its place */
				st = at_path ? SPEC_ERR(idstart, "%s", sub.msg)
					     : ts_err_set(e, sub.status, "%s", sub.msg);
				break;
			}
		}
		/* v is NULL after a train file, whose groups are in already */
		if (v && count < 0)
			count = -count / v->mass_kg;
		if (v && (st = add_vehicle(t, v, count, pl, idstart, e)))
			break;
		while (spec[i] == ' ')
			i++;
		if (spec[i] == '\0')
			break;
		if (spec[i] != '+') {
			st = SPEC_ERR(i, "expected '+' or the end after '%s'", term);
			break;
		}
		i++;
	}
	if (!st && t->ngroups > 0) {
		train_totals(t);
		if (t->traction_units == 0)
			st = SPEC_ERR(0, "the train has no locomotive or multiple unit");
	}
	if (st) {
		ts_train_free(t);
		return st;
	}
	*out = t;
	return TS_OK;
}

enum ts_status ts_train_with_load(const struct ts_train *base, const struct ts_vehicle *wagon,
				  double count, struct ts_train **out, struct ts_err *e)
{
	*out = NULL;
	if (!isfinite(count) || count < 0 || count > 1e6)
		return ts_err_set(e, TS_ERR_INPUT, "a load of %g vehicles of '%s' is out of range "
				  "(expected 0 to 1000000)", count, wagon->id);
	for (size_t k = 0; k < base->ngroups; k++) {
		const struct ts_vehicle *o = base->groups[k].v;
		if (count > 0 && o != wagon && !strcmp(o->id, wagon->id))
			return ts_err_set(e, TS_ERR_INPUT, "vehicle '%s' from %s is not the '%s' from %s "
					  "in train '%s' (expected each id to name one vehicle in a "
					  "train)", wagon->id, wagon->file, o->id, o->file, base->spec);
	}
	struct ts_train *t = calloc(1, sizeof *t);
	if (!t)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	/* the load as a trailing mass: a spec that builds the same train */
	int len = count > 0 ? snprintf(t->spec, sizeof t->spec, "%s + %.12gt*%s", base->spec,
				       count * wagon->mass_kg / 1000, wagon->id)
			    : snprintf(t->spec, sizeof t->spec, "%s", base->spec);
	enum ts_status st = TS_OK;
	if (len < 0 || (size_t)len >= sizeof t->spec)
		st = ts_err_set(e, TS_ERR_INPUT, "train '%s' with its load would have a spec longer "
				"than %zu characters", base->spec, sizeof t->spec - 1);
	for (size_t k = 0; !st && k < base->ngroups; k++)
		st = add_group(t, base->groups[k].v, base->groups[k].count, e);
	if (!st && count > 0)
		st = add_group(t, wagon, count, e);
	if (st) {
		ts_train_free(t);
		return st;
	}
	train_totals(t);
	*out = t;
	return TS_OK;
}
