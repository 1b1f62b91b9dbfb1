/* import.c - other tools' files as trainsim files: railtoolkit rolling
 * stock and running paths (schema 2022.05, the format TrainRuns.jl reads)
 * and OSRD railjson rolling stock.  Each is checked where it stands (every
 * error placed in the foreign file) and written out as the equivalent
 * trainsim YAML, which the ordinary readers then read: `trainsim convert`
 * prints the same text, so a converted file runs exactly as the original.
 *
 * The TrainRuns model, as the railtoolkit files imply it (the railtoolkit
 * schema and TrainRuns.jl's formulas): a traction unit's resistance
 *   g/1000 [f_Rtd0 m_td + f_Rtc0 m_tc + f_Rt2 m_empty ((v + 15)/100)^2]
 * on its empty masses (the `wende` form on the empty weight); freight wagons
 *   g/1000 m_full [f_Rw0 + f_Rw2 (v/100)^2]              (Strahl, no headwind)
 * passenger cars
 *   g/1000 m_full [f_Rw0 + f_Rw1 v/100 + f_Rw2 ((v + 15)/100)^2]
 * with the wagons' coefficients the plain means over the formation; loaded
 * masses (mass + load_limit); one rotating-mass factor xi for the train, the
 * empty-mass mean of the vehicles' (defaults 1.09 traction unit, 1.06 car),
 * on the loaded mass: m_eff = xi sum m_full.  trainsim's factor is on the
 * tare (m_eff = m_full + (xi_i - 1) m_empty per vehicle), so each vehicle
 * gets xi_i = 1 + (xi - 1) m_full/m_empty, which keeps TrainRuns' m_eff;
 * the tractive-effort table, no power or adhesion limit; a constant braking
 * deceleration (a_braking, else 0.375 m/s2 passenger, 0.225 m/s2 freight). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

const char *ts_format_name(enum ts_format f)
{
	static const char *const n[] = {"a trainsim file", "railtoolkit rolling stock",
					"a railtoolkit running path", "OSRD rolling stock"};
	return (unsigned)f < 4 ? n[f] : "?";
}

enum ts_format ts_import_detect(const struct ts_ydoc *d)
{
	const struct ts_ynode *r = d->root;
	if (!r || r->kind != TS_Y_MAP)
		return TS_FMT_TRAINSIM;
	const struct ts_ynode *sc = ts_y_get(r, "schema");
	if (sc && sc->kind == TS_Y_SCALAR && strstr(sc->str, "railtoolkit")) {
		if (strstr(sc->str, "running-path") || ts_y_get(r, "paths"))
			return TS_FMT_RTK_PATH;
		return TS_FMT_RTK_STOCK;
	}
	if (ts_y_get(r, "railjson_version") || (ts_y_get(r, "effort_curves") &&
						ts_y_get(r, "rolling_resistance")))
		return TS_FMT_OSRD_STOCK;
	return TS_FMT_TRAINSIM;
}

/* ---- typed fields of foreign files: plain numbers in the schema's units ---- */

static enum ts_status num(const struct ts_ydoc *d, const struct ts_ynode *n, const char *what,
			  double *x, struct ts_err *e)
{
	char *end;
	if (n->kind == TS_Y_SCALAR) {
		*x = strtod(n->str, &end);
		if (end != n->str && *end == '\0' && isfinite(*x) && !strpbrk(n->str, "xXnNiI"))
			return TS_OK;
	}
	return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col, "%s '%s' is not a number", what,
			 n->kind == TS_Y_SCALAR ? n->str : "(a list or mapping)");
}

static enum ts_status need_num(const struct ts_ydoc *d, const struct ts_ynode *map,
			       const char *what, const char *key, double lo, double *x,
			       struct ts_err *e)
{
	const struct ts_ynode *n;
	enum ts_status st = ts_y_need(d, map, what, key, &n, e);
	if (st || (st = num(d, n, key, x, e)))
		return st;
	if (!(*x >= lo))
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col, "%s %s is below %g", key,
				 n->str, lo);
	return TS_OK;
}

static enum ts_status opt_num(const struct ts_ydoc *d, const struct ts_ynode *map, const char *key,
			      double lo, double *x, struct ts_err *e)
{
	const struct ts_ynode *n = ts_y_get(map, key);
	if (!n)
		return TS_OK;
	enum ts_status st = num(d, n, key, x, e);
	if (!st && !(*x >= lo))
		st = ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col, "%s %s is below %g", key,
			       n->str, lo);
	return st;
}

static void yaml_str(struct ts_buf *b, const char *s)
{
	ts_buf_printf(b, "\"");
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			ts_buf_printf(b, "\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			ts_buf_printf(b, " ");
		else
			ts_buf_printf(b, "%c", *s);
	}
	ts_buf_printf(b, "\"");
}

/* @in for a comment: control characters (a newline would end the comment
 * and inject YAML) become spaces. */
static const char *comment_text(char *out, size_t n, const char *in)
{
	size_t k = 0;
	for (; *in && k + 1 < n; in++)
		out[k++] = (unsigned char)*in < 0x20 || *in == 0x7f ? ' ' : *in;
	out[k] = '\0';
	return out;
}

static void safe_id(char *out, size_t n, const char *in)
{
	size_t k = 0;
	for (; *in && k + 1 < n && k < 63; in++)
		out[k++] = isalnum((unsigned char)*in) || *in == '_' || *in == '-' ? *in : '_';
	out[k] = '\0';
	if (!k)
		snprintf(out, n, "vehicle");
}

/* Where each line of a converted text comes from: the lines from @line on
 * (until the next mark) stand for the foreign node at @src_line:@src_col,
 * so that an error the trainsim readers find in the converted text is
 * placed in the user's file. */
struct lmark {
	size_t line;
	int src_line, src_col;
};

struct lmap {
	struct lmark *m;
	size_t n, cap;
	size_t counted, line;   /* bytes of the text counted, and its line there */
	int failed;
};

#define LMAP_INIT {NULL, 0, 0, 0, 1, 0}

/* The text written to @b from here on comes from @n (@lm NULL: no map). */
static void mark(struct lmap *lm, const struct ts_buf *b, const struct ts_ynode *n)
{
	if (!lm || !n)
		return;
	for (; lm->counted < b->len; lm->counted++)
		lm->line += b->data[lm->counted] == '\n';
	if (lm->n && lm->m[lm->n - 1].line == lm->line)
		lm->n--;
	if (TS_GROW(lm->m, lm->cap, lm->n + 1, 64)) {
		lm->failed = 1;
		return;
	}
	lm->m[lm->n++] = (struct lmark){lm->line, n->line, n->col};
}

/* @map's @key, or @map itself when it has none. */
static const struct ts_ynode *key_or(const struct ts_ynode *map, const char *key)
{
	const struct ts_ynode *n = ts_y_get(map, key);
	return n ? n : map;
}

/* Every node of the converted tree @n placed where its line came from. */
static void remap(struct ts_ynode *n, const struct lmap *lm)
{
	size_t lo = 0, hi = lm->n;
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (lm->m[mid].line <= (size_t)n->line)
			lo = mid;
		else
			hi = mid;
	}
	if (lm->n) {
		n->line = lm->m[lo].src_line;
		n->col = lm->m[lo].src_col;
		n->quoted = 0;
	}
	for (size_t i = 0; i < n->n; i++)
		remap(n->items[i], lm);
}

static enum ts_status check_version(const struct ts_ydoc *d, const struct ts_ynode *r,
				    struct ts_err *e)
{
	const struct ts_ynode *v;
	enum ts_status st = ts_y_need(d, r, "railtoolkit file", "schema_version", &v, e);
	if (st)
		return st;
	if (v->kind != TS_Y_SCALAR || strcmp(v->str, "2022.05"))
		return ts_err_at(e, TS_ERR_INPUT, d->file, v->line, v->col,
				 "railtoolkit schema_version '%s' is not supported (expected 2022.05)",
				 v->kind == TS_Y_SCALAR ? v->str : "?");
	return TS_OK;
}

/* ---- railtoolkit rolling stock ---- */

enum rtk_type { RTK_TRACTION, RTK_MU, RTK_FREIGHT, RTK_PASSENGER };

struct rtk_vehicle {
	const struct ts_ynode *n;
	char id[64], name[128];
	enum rtk_type type;
	double mass_t, load_t, traction_t, length_m, speed_kmh, rot, base, roll, air, a_braking;
	int has_speed, has_rot, has_braking, diesel;
	const struct ts_ynode *te;
};

static enum ts_status rtk_vehicle(const struct ts_ydoc *d, const struct ts_ynode *n,
				  struct rtk_vehicle *v, struct ts_err *e)
{
	static const char *const keys[] = {
		"air_resistance", "base_resistance", "id", "length", "load_limit", "mass_traction",
		"mass", "name", "picture", "power_type", "rolling_resistance", "rotation_mass",
		"speed_limit", "tractive_effort", "UUID", "vehicle_type", "a_braking", NULL};
	const char *what = "railtoolkit vehicle";
	const struct ts_ynode *x;
	enum ts_status st = ts_y_keys(d, n, what, keys, e);
	char type[32];
	if (st || (st = ts_y_need(d, n, what, "id", &x, e)) ||
	    (st = ts_y_string(d, x, "id", v->id, sizeof v->id, e)) ||
	    (st = ts_y_need(d, n, what, "name", &x, e)) ||
	    (st = ts_y_string(d, x, "name", v->name, sizeof v->name, e)) ||
	    (st = ts_y_need(d, n, what, "vehicle_type", &x, e)) ||
	    (st = ts_y_string(d, x, "vehicle_type", type, sizeof type, e)))
		return st;
	v->n = n;
	if (!strcmp(type, "traction unit"))
		v->type = RTK_TRACTION;
	else if (!strcmp(type, "multiple unit"))
		v->type = RTK_MU;
	else if (!strcmp(type, "freight"))
		v->type = RTK_FREIGHT;
	else if (!strcmp(type, "passenger"))
		v->type = RTK_PASSENGER;
	else
		return ts_err_at(e, TS_ERR_INPUT, d->file, x->line, x->col,
				 "vehicle_type '%s' is not 'traction unit', 'multiple unit', "
				 "'freight' or 'passenger'", type);
	if ((st = need_num(d, n, what, "mass", 1e-3, &v->mass_t, e)) ||
	    (st = need_num(d, n, what, "length", 1e-3, &v->length_m, e)) ||
	    (st = opt_num(d, n, "load_limit", 0, &v->load_t, e)) ||
	    (st = opt_num(d, n, "base_resistance", 0, &v->base, e)) ||
	    (st = opt_num(d, n, "rolling_resistance", 0, &v->roll, e)) ||
	    (st = opt_num(d, n, "air_resistance", 0, &v->air, e)))
		return st;
	v->traction_t = v->mass_t;
	if ((st = opt_num(d, n, "mass_traction", 1e-3, &v->traction_t, e)))
		return st;
	v->has_speed = ts_y_get(n, "speed_limit") != NULL;
	v->has_rot = ts_y_get(n, "rotation_mass") != NULL;
	v->has_braking = ts_y_get(n, "a_braking") != NULL;
	if ((st = opt_num(d, n, "speed_limit", 1e-3, &v->speed_kmh, e)) ||
	    (st = opt_num(d, n, "rotation_mass", 1, &v->rot, e)) ||
	    (st = opt_num(d, n, "a_braking", -100, &v->a_braking, e)))
		return st;
	if (v->has_braking && !(v->a_braking < 0))
		return ts_err_at(e, TS_ERR_INPUT, d->file, ts_y_get(n, "a_braking")->line,
				 ts_y_get(n, "a_braking")->col,
				 "a_braking %g must be negative (a deceleration in m/s^2)", v->a_braking);
	if ((x = ts_y_get(n, "power_type"))) {
		if (x->kind != TS_Y_SCALAR ||
		    (strcmp(x->str, "diesel") && strcmp(x->str, "electric") && strcmp(x->str, "steam")))
			return ts_err_at(e, TS_ERR_INPUT, d->file, x->line, x->col,
					 "power_type is not diesel, electric or steam");
		v->diesel = strcmp(x->str, "electric") != 0;
	}
	int powered = v->type == RTK_TRACTION || v->type == RTK_MU;
	v->te = ts_y_get(n, "tractive_effort");
	if (powered && !v->te)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s '%s' has no tractive_effort (required to run it)", type, v->id);
	if (v->te) {
		if ((st = ts_y_expect(d, v->te, "tractive_effort", TS_Y_SEQ, e)))
			return st;
		if (v->te->n < 1)
			return ts_err_at(e, TS_ERR_INPUT, d->file, v->te->line, v->te->col,
					 "tractive_effort is empty");
		double last = -1;
		for (size_t i = 0; i < v->te->n; i++) {
			const struct ts_ynode *row = v->te->items[i];
			double sp, f;
			if (row->kind != TS_Y_SEQ || row->n != 2)
				return ts_err_at(e, TS_ERR_INPUT, d->file, row->line, row->col,
						 "tractive_effort rows are [speed km/h, force N]");
			if ((st = num(d, row->items[0], "speed", &sp, e)) ||
			    (st = num(d, row->items[1], "force", &f, e)))
				return st;
			if (!(sp > last) || f < 0)
				return ts_err_at(e, TS_ERR_INPUT, d->file, row->line, row->col,
						 "tractive_effort rows must have increasing speeds and "
						 "forces of zero or more");
			last = sp;
		}
	}
	return TS_OK;
}

/* TrainRuns' train factor @xi on the loaded mass, as vehicle @w's factor on
 * its tare: m_full + (xi_tare - 1) m_empty = xi m_full. */
static double rtk_xi_tare(double xi, const struct rtk_vehicle *w)
{
	return 1 + (xi - 1) * (w->mass_t + w->load_t) / w->mass_t;
}

static const struct ts_ynode *first_item(const struct ts_ydoc *d, const struct ts_ynode *r,
					 const char *key, struct ts_err *e)
{
	const struct ts_ynode *l;
	if (ts_y_need(d, r, "railtoolkit file", key, &l, e) ||
	    ts_y_expect(d, l, key, TS_Y_SEQ, e))
		return NULL;
	if (l->n == 0) {
		ts_err_at(e, TS_ERR_INPUT, d->file, l->line, l->col, "%s is empty", key);
		return NULL;
	}
	return l;
}

/* The means TrainRuns takes over a formation (tests/data/railtoolkit): the
 * type of the train, the rotating-mass factor, the lowest speed limit and
 * the wagons' resistance coefficients; *@pick the vehicle at each place. */
struct rtk_form {
	int passenger;
	double xi, vmin, wb, wr, wa;
};

static enum ts_status rtk_formation(const struct ts_ydoc *d, const struct ts_ynode *fm,
				    const struct ts_ynode *vl, const struct rtk_vehicle *v,
				    size_t *pick, struct rtk_form *f, struct ts_err *e)
{
	enum ts_status st = TS_OK;
	/* the formation's vehicles, the train's type and its means */
	int passenger = 0, units = 0;
	double m_empty = 0, xi_m = 0, vmin = INFINITY, wb = 0, wr = 0, wa = 0;
	double b0 = 0, r0 = 0, a0 = 0;
	int nw = 0, same = 1;
	for (size_t k = 0; k < fm->n && !st; k++) {
		const struct ts_ynode *id = fm->items[k];
		size_t j = vl->n;
		for (size_t i = 0; id->kind == TS_Y_SCALAR && i < vl->n; i++)
			if (!strcmp(v[i].id, id->str))
				j = i;
		if (j == vl->n) {
			st = ts_err_at(e, TS_ERR_INPUT, d->file, id->line, id->col,
				       "formation names '%s', which is not among the vehicles",
				       id->kind == TS_Y_SCALAR ? id->str : "?");
			break;
		}
		pick[k] = j;
		const struct rtk_vehicle *w = &v[j];
		int powered = w->type == RTK_TRACTION || w->type == RTK_MU;
		passenger |= w->type == RTK_PASSENGER || w->type == RTK_MU;
		units += powered;
		m_empty += w->mass_t;
		xi_m += w->mass_t * (w->has_rot ? w->rot : powered ? 1.09 : 1.06);
		if (w->has_speed && w->speed_kmh < vmin)
			vmin = w->speed_kmh;
		if (!powered) {
			if (nw == 0) {
				b0 = w->base, r0 = w->roll, a0 = w->air;
			}
			same &= w->base == b0 && w->roll == r0 && w->air == a0;
			wb += w->base;
			wr += w->roll;
			wa += w->air;
			nw++;
		}
	}
	if (!st && units == 0)
		st = ts_err_at(e, TS_ERR_INPUT, d->file, fm->line, fm->col,
			       "the formation has no traction unit or multiple unit");
	if (!st && !isfinite(vmin))
		st = ts_err_at(e, TS_ERR_INPUT, d->file, fm->line, fm->col,
			       "no vehicle of the formation has a speed_limit");
	if (st)
		return st;
	/* a lone unit without a value: 1.08 */
	double xi = fm->n == 1 && !v[pick[0]].has_rot ? 1.08 : xi_m / m_empty;
	/* TrainRuns' factor on the loaded mass as each vehicle's on its tare */
	for (size_t k = 0; k < fm->n && !st; k++) {
		const struct rtk_vehicle *w = &v[pick[k]];
		double xi_tare = rtk_xi_tare(xi, w);
		if (xi_tare > 1.5) {
			const struct ts_ynode *at = ts_y_get(w->n, "load_limit");
			if (!at)
				at = w->n;
			st = ts_err_at(e, TS_ERR_INPUT, d->file, at->line, at->col,
				       "vehicle '%s': the train's rotating-mass factor %.4g on its "
				       "loaded mass of %g t is %.4g on its empty mass of %g t "
				       "(expected at most 1.5)", w->id, xi, w->mass_t + w->load_t,
				       xi_tare, w->mass_t);
		}
	}
	if (st)
		return st;
	if (nw && same) {
		/* one kind of wagon: its own figures, free of rounding */
		wb = b0, wr = r0, wa = a0;
	} else if (nw) {
		wb /= nw;
		wr /= nw;
		wa /= nw;
	}
	f->passenger = passenger;
	f->xi = xi;
	f->vmin = vmin;
	f->wb = wb;
	f->wr = wr;
	f->wa = wa;
	return TS_OK;
}

/* One vehicle of a railtoolkit train as a trainsim vehicle entry, on the
 * train's factor and means (rtk_formation). */
static void rtk_write_vehicle(const struct ts_ydoc *d, struct ts_buf *b, struct lmap *lm,
			      const struct rtk_vehicle *w, const struct rtk_form *fo, struct ts_err *e)
{
	double xi = fo->xi, vmin = fo->vmin, wb = fo->wb, wr = fo->wr, wa = fo->wa;
	int passenger = fo->passenger;
	int powered = w->type == RTK_TRACTION || w->type == RTK_MU;
	char sid[64];
	safe_id(sid, sizeof sid, w->id);
	const struct ts_ynode *wn = w->n;
	mark(lm, b, key_or(wn, "id"));
	ts_buf_printf(b, "  - id: %s\n", sid);
	mark(lm, b, key_or(wn, "name"));
	ts_buf_printf(b, "    name: ");
	yaml_str(b, w->name);
	ts_buf_printf(b, "\n");
	mark(lm, b, key_or(wn, "vehicle_type"));
	ts_buf_printf(b, "    kind: %s\n",
		      w->type == RTK_TRACTION ? "locomotive"
		      : w->type == RTK_MU     ? "multiple_unit"
		      : w->type == RTK_FREIGHT ? "wagon"
					       : "coach");
	mark(lm, b, key_or(wn, "mass"));
	ts_buf_printf(b, "    mass: %.17g t\n", w->mass_t);
	mark(lm, b, key_or(wn, "load_limit"));
	if (w->load_t > 0)
		ts_buf_printf(b, "    load: %.17g t             # load_limit: run fully loaded\n",
			      w->load_t);
	mark(lm, b, wn);
	ts_buf_printf(b, "    axles: 4                  # assumed: the schema has no axles\n");
	if (powered) {
		ts_buf_printf(b, "    driven_axles: 4\n");
		double adh = w->traction_t < w->mass_t + w->load_t ? w->traction_t
								   : w->mass_t + w->load_t;
		mark(lm, b, key_or(wn, ts_y_get(wn, "mass_traction") ? "mass_traction" : "mass"));
		ts_buf_printf(b, "    adhesive_mass: %.17g t\n", adh);
	}
	mark(lm, b, key_or(wn, "length"));
	ts_buf_printf(b, "    length: %.17g m\n", w->length_m);
	mark(lm, b, key_or(wn, "speed_limit"));
	ts_buf_printf(b, "    max_speed: %.17g km/h\n", w->has_speed ? w->speed_kmh : vmin);
	mark(lm, b, key_or(wn, "rotation_mass"));
	if (w->load_t > 0)
		ts_buf_printf(b, "    rotating_mass_factor: %.17g   # the train's %.6g on the "
				 "loaded mass, as a factor on the tare\n", rtk_xi_tare(xi, w), xi);
	else
		ts_buf_printf(b, "    rotating_mass_factor: %.17g   # the train's: "
				 "empty-mass mean\n", xi);
	mark(lm, b, wn);
	ts_buf_printf(b, "    starting_resistance: 0 permille   # the source has no "
			 "breakaway: the running resistance at rest\n");
	mark(lm, b, key_or(wn, "base_resistance"));
	if (powered)
		ts_buf_printf(b, "    resistance: {form: wende, a_driven: %.17g permille, "
				 "a_carrying: %.17g permille, c_per_100kmh2: %.17g permille, "
				 "headwind: 15 km/h, weight: empty}\n",
			      w->base, w->roll, w->air);
	else if (w->type == RTK_FREIGHT)
		ts_buf_printf(b, "    resistance: {form: strahl, a: %.17g permille, "
				 "c_per_100kmh2: %.17g permille, headwind: 0 km/h}"
				 "   # the formation's means\n", wb, wa);
	else
		ts_buf_printf(b, "    resistance: {form: sauthoff, a: %.17g permille, "
				 "b_per_100kmh: %.17g permille, c_per_100kmh2: %.17g permille, "
				 "headwind: 15 km/h}   # the formation's means\n", wb, wr, wa);
	if (powered) {
		double f0;
		num(d, w->te->items[0]->items[1], "force", &f0, e);
		mark(lm, b, w->te->items[0]);
		ts_buf_printf(b, "    traction:\n      starting_effort: %.17g N\n", f0);
		mark(lm, b, key_or(wn, "power_type"));
		ts_buf_printf(b, "      energy: %s\n", w->diesel ? "diesel" : "electric");
		mark(lm, b, w->te);
		ts_buf_printf(b, "      tractive_effort:\n");
		for (size_t k = 0; k < w->te->n; k++) {
			double sp, f;
			num(d, w->te->items[k]->items[0], "speed", &sp, e);
			num(d, w->te->items[k]->items[1], "force", &f, e);
			mark(lm, b, w->te->items[k]);
			ts_buf_printf(b, "        - [%.17g km/h, %.17g N]\n", sp, f);
		}
		mark(lm, b, wn);
		ts_buf_printf(b, "    adhesion: none            # TrainRuns has no adhesion limit\n");
		mark(lm, b, key_or(wn, "a_braking"));
		double dec = w->has_braking ? -w->a_braking : passenger ? 0.375 : 0.225;
		ts_buf_printf(b, "    braking: {deceleration: %.17g m/s2}%s\n", dec,
			      w->has_braking ? "" : "   # TrainRuns' default for the train's type");
	}
}

static enum ts_status rtk_stock(const struct ts_ydoc *d, struct ts_buf *b, struct lmap *lm,
			       struct ts_err *e)
{
	const struct ts_ynode *r = d->root;
	static const char *const keys[] = {"schema", "schema_version", "trains", "vehicles", NULL};
	enum ts_status st = ts_y_keys(d, r, "railtoolkit rolling stock", keys, e);
	if (st || (st = check_version(d, r, e)))
		return st;
	const struct ts_ynode *trains = first_item(d, r, "trains", e);
	const struct ts_ynode *vl = trains ? first_item(d, r, "vehicles", e) : NULL;
	if (!trains || !vl)
		return e->status;
	const struct ts_ynode *tr = trains->items[0], *fm, *x;
	static const char *const tkeys[] = {"id", "name", "UUID", "formation", NULL};
	char tname[128], tid[64];
	if ((st = ts_y_keys(d, tr, "railtoolkit train", tkeys, e)) ||
	    (st = ts_y_need(d, tr, "railtoolkit train", "name", &x, e)) ||
	    (st = ts_y_string(d, x, "name", tname, sizeof tname, e)) ||
	    (st = ts_y_need(d, tr, "railtoolkit train", "id", &x, e)) ||
	    (st = ts_y_string(d, x, "id", tid, sizeof tid, e)) ||
	    (st = ts_y_need(d, tr, "railtoolkit train", "formation", &fm, e)) ||
	    (st = ts_y_expect(d, fm, "formation", TS_Y_SEQ, e)))
		return st;
	if (fm->n == 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, fm->line, fm->col, "formation is empty");
	struct rtk_vehicle *v = calloc(vl->n, sizeof *v);
	size_t *pick = calloc(fm->n, sizeof *pick);
	if (!v || !pick) {
		free(v);
		free(pick);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	for (size_t i = 0; i < vl->n && !st; i++)
		st = rtk_vehicle(d, vl->items[i], &v[i], e);
	struct rtk_form f;
	if (!st)
		st = rtk_formation(d, fm, vl, v, pick, &f, e);
	if (st) {
		free(v);
		free(pick);
		return st;
	}
	char c1[600], c2[600];
	mark(lm, b, r);
	ts_buf_printf(b, "# Converted by trainsim from %s (railtoolkit rolling stock, schema 2022.05),\n"
			 "# train '%s', on the model TrainRuns.jl applies to it.\n",
		      comment_text(c1, sizeof c1, d->file), comment_text(c2, sizeof c2, tid));
	mark(lm, b, key_or(tr, "name"));
	ts_buf_printf(b, "name: ");
	yaml_str(b, tname);
	ts_buf_printf(b, "\n");
	mark(lm, b, tr);
	ts_buf_printf(b, "source: ");
	char src[700];
	snprintf(src, sizeof src, "railtoolkit rolling stock %s, train %s", d->file, tid);
	yaml_str(b, src);
	/* the consist: runs of the same vehicle as counts */
	ts_buf_printf(b, "\n");
	mark(lm, b, fm);
	ts_buf_printf(b, "consist: \"");
	for (size_t k = 0; k < fm->n;) {
		size_t run = 1;
		while (k + run < fm->n && pick[k + run] == pick[k])
			run++;
		char sid[64];
		safe_id(sid, sizeof sid, v[pick[k]].id);
		if (run > 1)
			ts_buf_printf(b, "%s%zu*%s", k ? " + " : "", run, sid);
		else
			ts_buf_printf(b, "%s%s", k ? " + " : "", sid);
		k += run;
	}
	ts_buf_printf(b, "\"\n");
	mark(lm, b, vl);
	ts_buf_printf(b, "vehicles:\n");
	for (size_t i = 0; i < vl->n; i++) {
		const struct rtk_vehicle *w = &v[i];
		int used = 0;
		for (size_t k = 0; k < fm->n; k++)
			used |= pick[k] == i;
		if (!used)
			continue;
		rtk_write_vehicle(d, b, lm, w, &f, e);
	}
	free(v);
	free(pick);
	return TS_OK;
}

/* ---- railtoolkit running path ---- */

static enum ts_status rtk_path(const struct ts_ydoc *d, struct ts_buf *b, struct lmap *lm,
			      struct ts_err *e)
{
	const struct ts_ynode *r = d->root;
	static const char *const keys[] = {"schema", "schema_version", "paths", NULL};
	enum ts_status st = ts_y_keys(d, r, "railtoolkit running path", keys, e);
	if (st || (st = check_version(d, r, e)))
		return st;
	const struct ts_ynode *paths = first_item(d, r, "paths", e), *p, *cs, *x;
	if (!paths)
		return e->status;
	p = paths->items[0];
	static const char *const pkeys[] = {"name", "id", "UUID", "characteristic_sections",
					    "points_of_interest", NULL};
	char name[256], id[64];
	if ((st = ts_y_keys(d, p, "railtoolkit path", pkeys, e)) ||
	    (st = ts_y_need(d, p, "railtoolkit path", "name", &x, e)) ||
	    (st = ts_y_string(d, x, "name", name, sizeof name, e)) ||
	    (st = ts_y_need(d, p, "railtoolkit path", "id", &x, e)) ||
	    (st = ts_y_string(d, x, "id", id, sizeof id, e)) ||
	    (st = ts_y_need(d, p, "railtoolkit path", "characteristic_sections", &cs, e)) ||
	    (st = ts_y_expect(d, cs, "characteristic_sections", TS_Y_SEQ, e)))
		return st;
	if (cs->n < 2)
		return ts_err_at(e, TS_ERR_INPUT, d->file, cs->line, cs->col,
				 "characteristic_sections needs at least two rows (the last marks "
				 "the end)");
	double *row = malloc(3 * cs->n * sizeof *row);
	if (!row)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t i = 0; i < cs->n && !st; i++) {
		const struct ts_ynode *it = cs->items[i];
		if (it->kind != TS_Y_SEQ || it->n != 3) {
			st = ts_err_at(e, TS_ERR_INPUT, d->file, it->line, it->col,
				       "characteristic_sections rows are [position m, speed limit "
				       "km/h, path resistance permille]");
			break;
		}
		for (int k = 0; k < 3 && !st; k++)
			st = num(d, it->items[k], k == 0 ? "position" : k == 1 ? "speed limit"
								       : "path resistance",
				 &row[3 * i + k], e);
		if (!st && i > 0 && !(row[3 * i] > row[3 * (i - 1)]))
			st = ts_err_at(e, TS_ERR_INPUT, d->file, it->line, it->col,
				       "characteristic_sections positions must increase");
		if (!st && i + 1 < cs->n && !(row[3 * i + 1] > 0))
			st = ts_err_at(e, TS_ERR_INPUT, d->file, it->items[1]->line,
				       it->items[1]->col, "speed limit must be greater than zero");
	}
	if (st) {
		free(row);
		return st;
	}
	double s0 = row[0], s1 = row[3 * (cs->n - 1)];
	char c1[600], c2[600];
	/* points of interest [position m, label, front|rear]: checked, and kept as
	 * comments (trainsim reports a run at its stops and events) */
	const struct ts_ynode *poi = ts_y_get(p, "points_of_interest");
	if (poi && (st = ts_y_expect(d, poi, "points_of_interest", TS_Y_SEQ, e))) {
		free(row);
		return st;
	}
	for (size_t i = 0; poi && i < poi->n && !st; i++) {
		const struct ts_ynode *it = poi->items[i];
		double at;
		if (it->kind != TS_Y_SEQ || it->n != 3 || it->items[1]->kind != TS_Y_SCALAR ||
		    it->items[2]->kind != TS_Y_SCALAR ||
		    (strcmp(it->items[2]->str, "front") && strcmp(it->items[2]->str, "rear")))
			st = ts_err_at(e, TS_ERR_INPUT, d->file, it->line, it->col,
				       "points_of_interest rows are [position m, name, front or rear]");
		else if (!(st = num(d, it->items[0], "position", &at, e)) && (at < s0 || at > s1))
			st = ts_err_at(e, TS_ERR_INPUT, d->file, it->items[0]->line, it->items[0]->col,
				       "point of interest at %g m lies outside the path (%g to %g m)",
				       at, s0, s1);
	}
	if (st) {
		free(row);
		return st;
	}
	mark(lm, b, r);
	ts_buf_printf(b, "# Converted by trainsim from %s (railtoolkit running path, schema 2022.05),\n"
			 "# path '%s'. The path resistance lumps gradient and curve resistance, so it\n"
			 "# stands here as the gradient; the last row marks the end.%s\n",
		      comment_text(c1, sizeof c1, d->file), comment_text(c2, sizeof c2, id),
		      s0 != 0 ? " Positions start at the first row." : "");
	for (size_t i = 0; poi && i < poi->n; i++) {
		double at;
		num(d, poi->items[i]->items[0], "position", &at, e);
		ts_buf_printf(b, "# point of interest: %s at %.17g m (%s of the train)\n",
			      comment_text(c1, sizeof c1, poi->items[i]->items[1]->str), at - s0,
			      poi->items[i]->items[2]->str);
	}
	const struct ts_ynode *last = cs->items[cs->n - 1];
	mark(lm, b, key_or(p, "name"));
	ts_buf_printf(b, "name: ");
	yaml_str(b, name);
	char src[700];
	snprintf(src, sizeof src, "railtoolkit running path %s, path %s", d->file, id);
	ts_buf_printf(b, "\n");
	mark(lm, b, p);
	ts_buf_printf(b, "source: ");
	yaml_str(b, src);
	ts_buf_printf(b, "\n");
	mark(lm, b, last);
	ts_buf_printf(b, "length: %.17g m\n", s1 - s0);
	mark(lm, b, cs);
	ts_buf_printf(b, "gradients:\n");
	for (size_t i = 0; i + 1 < cs->n; i++)
		if (i == 0 || row[3 * i + 2] != row[3 * (i - 1) + 2]) {
			mark(lm, b, cs->items[i]->items[2]);
			ts_buf_printf(b, "  - {from: %.17g m, gradient: %.17g permille}\n",
				      row[3 * i] - s0, row[3 * i + 2]);
		}
	mark(lm, b, cs);
	ts_buf_printf(b, "speed_limits:\n");
	for (size_t i = 0; i + 1 < cs->n; i++)
		if (i == 0 || row[3 * i + 1] != row[3 * (i - 1) + 1]) {
			mark(lm, b, cs->items[i]->items[1]);
			ts_buf_printf(b, "  - {from: %.17g m, limit: %.17g km/h}\n", row[3 * i] - s0,
				      row[3 * i + 1]);
		}
	mark(lm, b, cs);
	ts_buf_printf(b, "stops:\n");
	mark(lm, b, cs->items[0]);
	ts_buf_printf(b, "  - {at: 0 m, name: start}\n");
	mark(lm, b, last);
	ts_buf_printf(b, "  - {at: %.17g m, name: end}\n", s1 - s0);
	free(row);
	return TS_OK;
}

/* ---- OSRD railjson rolling stock ---- */

static enum ts_status osrd_curve(const struct ts_ydoc *d, const struct ts_ynode *c,
				 const struct ts_ynode **sp, const struct ts_ynode **ef,
				 struct ts_err *e)
{
	enum ts_status st;
	if ((st = ts_y_need(d, c, "OSRD effort curve", "speeds", sp, e)) ||
	    (st = ts_y_need(d, c, "OSRD effort curve", "max_efforts", ef, e)) ||
	    (st = ts_y_expect(d, *sp, "speeds", TS_Y_SEQ, e)) ||
	    (st = ts_y_expect(d, *ef, "max_efforts", TS_Y_SEQ, e)))
		return st;
	if ((*sp)->n != (*ef)->n || (*sp)->n < 1)
		return ts_err_at(e, TS_ERR_INPUT, d->file, (*ef)->line, (*ef)->col,
				 "max_efforts has %zu values for %zu speeds (expected as many, at "
				 "least one)", (*ef)->n, (*sp)->n);
	double last = -1;
	for (size_t i = 0; i < (*sp)->n; i++) {
		double v, f;
		if ((st = num(d, (*sp)->items[i], "speed", &v, e)) ||
		    (st = num(d, (*ef)->items[i], "effort", &f, e)))
			return st;
		if (!(v > last) || f < 0)
			return ts_err_at(e, TS_ERR_INPUT, d->file, (*sp)->items[i]->line,
					 (*sp)->items[i]->col,
					 "effort curve speeds must increase and efforts be zero or more");
		last = v;
	}
	return TS_OK;
}

static enum ts_status osrd_stock(const struct ts_ydoc *d, struct ts_buf *b, struct lmap *lm,
				struct ts_err *e)
{
	const struct ts_ynode *r = d->root, *x, *rr, *gm, *ec, *modes, *mode = NULL;
	const char *what = "OSRD rolling stock";
	char name[128], ver[32] = "?", dmode[64];
	double mass, length, vmax, inertia, A, B, C, gamma;
	enum ts_status st;
	if ((x = ts_y_get(r, "railjson_version")) && x->kind == TS_Y_SCALAR) {
		snprintf(ver, sizeof ver, "%s", x->str);
		if (strncmp(ver, "3.", 2))
			return ts_err_at(e, TS_ERR_INPUT, d->file, x->line, x->col,
					 "railjson_version '%s' is not supported (expected 3.x)", ver);
	}
	if ((st = ts_y_need(d, r, what, "name", &x, e)) ||
	    (st = ts_y_string(d, x, "name", name, sizeof name, e)) ||
	    (st = need_num(d, r, what, "mass", 1, &mass, e)) ||
	    (st = need_num(d, r, what, "length", 0.1, &length, e)) ||
	    (st = need_num(d, r, what, "max_speed", 0.1, &vmax, e)) ||
	    (st = need_num(d, r, what, "inertia_coefficient", 1, &inertia, e)) ||
	    (st = ts_y_need(d, r, what, "rolling_resistance", &rr, e)) ||
	    (st = need_num(d, rr, "rolling_resistance", "A", 0, &A, e)) ||
	    (st = need_num(d, rr, "rolling_resistance", "B", 0, &B, e)) ||
	    (st = need_num(d, rr, "rolling_resistance", "C", 0, &C, e)) ||
	    (st = ts_y_need(d, r, what, "gamma", &gm, e)) ||
	    (st = need_num(d, gm, "gamma", "value", 1e-3, &gamma, e)) ||
	    (st = ts_y_need(d, r, what, "effort_curves", &ec, e)) ||
	    (st = ts_y_need(d, ec, "effort_curves", "default_mode", &x, e)) ||
	    (st = ts_y_string(d, x, "default_mode", dmode, sizeof dmode, e)) ||
	    (st = ts_y_need(d, ec, "effort_curves", "modes", &modes, e)) ||
	    (st = ts_y_expect(d, modes, "modes", TS_Y_MAP, e)))
		return st;
	if (inertia > 1.5)
		return ts_err_at(e, TS_ERR_INPUT, d->file, ts_y_get(r, "inertia_coefficient")->line,
				 ts_y_get(r, "inertia_coefficient")->col,
				 "inertia_coefficient %g is out of range (expected 1 to 1.5)", inertia);
	if (!(mode = ts_y_get(modes, dmode)))
		return ts_err_at(e, TS_ERR_INPUT, d->file, x->line, x->col,
				 "default_mode '%s' is not among the modes", dmode);
	const struct ts_ynode *dc, *sp, *ef, *ie;
	if ((st = ts_y_need(d, mode, "effort curve mode", "default_curve", &dc, e)) ||
	    (st = osrd_curve(d, dc, &sp, &ef, e)))
		return st;
	int electric = (ie = ts_y_get(mode, "is_electric")) && ie->kind == TS_Y_SCALAR &&
		       !strcmp(ie->str, "true");
	char id[64];
	safe_id(id, sizeof id, name);
	/* how heavy the rolling resistance is: daN per tonne at 100 km/h */
	double v100 = ts_mps(100), per_t = (A + B * v100 + C * v100 * v100) / 10 / (mass / 1000);
	char c1[600], c2[600];
	mark(lm, b, r);
	ts_buf_printf(b, "# Converted by trainsim from %s (OSRD railjson rolling stock %s).\n",
		      comment_text(c1, sizeof c1, d->file), comment_text(c2, sizeof c2, ver));
	ts_buf_printf(b, "# Effort curve: mode '%s', its default curve (%zu points).",
		      comment_text(c1, sizeof c1, dmode), sp->n);
	if (modes->n > 2) {
		ts_buf_printf(b, " Other modes:");
		for (size_t i = 0; i < modes->n; i += 2)
			if (strcmp(modes->items[i]->str, dmode))
				ts_buf_printf(b, " %s", comment_text(c1, sizeof c1, modes->items[i]->str));
	}
	ts_buf_printf(b, "\n# Davis resistance at 100 km/h: %.2f daN/t%s\n", per_t,
		      per_t > 10 || per_t < 0.5 ? " -- far outside the 1 to 4 daN/t of real trains; "
						 "check the coefficients' units" : "");
	static const char *const read_only[] = {"startup_time", "startup_acceleration",
						"comfort_acceleration", NULL};
	for (int i = 0; read_only[i]; i++)
		if ((x = ts_y_get(r, read_only[i])) && x->kind == TS_Y_SCALAR)
			ts_buf_printf(b, "# %s: %s (read, not used by trainsim)\n", read_only[i],
				      comment_text(c1, sizeof c1, x->str));
	const struct ts_ynode *nn = key_or(r, "name");
	mark(lm, b, nn);
	ts_buf_printf(b, "name: ");
	yaml_str(b, name);
	char src[700];
	snprintf(src, sizeof src, "OSRD railjson rolling stock %s", d->file);
	ts_buf_printf(b, "\nsource: ");
	yaml_str(b, src);
	ts_buf_printf(b, "\nconsist: \"%s\"\nvehicles:\n  - id: %s\n    name: ", id, id);
	yaml_str(b, name);
	ts_buf_printf(b, "\n");
	mark(lm, b, r);
	ts_buf_printf(b, "    kind: multiple_unit         # an OSRD rolling stock is the whole train\n");
	mark(lm, b, key_or(r, "mass"));
	ts_buf_printf(b, "    mass: %.17g kg\n", mass);
	mark(lm, b, r);
	ts_buf_printf(b, "    axles: 4                   # assumed: not in the file\n"
			 "    driven_axles: 4\n");
	mark(lm, b, key_or(r, "length"));
	ts_buf_printf(b, "    length: %.17g m\n", length);
	mark(lm, b, key_or(r, "max_speed"));
	ts_buf_printf(b, "    max_speed: %.17g m/s\n", vmax);
	mark(lm, b, key_or(r, "inertia_coefficient"));
	ts_buf_printf(b, "    rotating_mass_factor: %.17g\n", inertia);
	mark(lm, b, rr);
	ts_buf_printf(b, "    starting_resistance: 0 permille   # the source has no breakaway: "
			 "the running resistance at rest\n");
	ts_buf_printf(b, "    resistance: {form: davis, a: %.17g N, b: %.17g N/(m/s), c: %.17g "
			 "N/(m/s)^2}\n", A, B, C);
	double f0;
	num(d, ef->items[0], "effort", &f0, e);
	mark(lm, b, ef->items[0]);
	ts_buf_printf(b, "    traction:\n      starting_effort: %.17g N\n", f0 > 0 ? f0 : 1);
	mark(lm, b, ie ? ie : mode);
	ts_buf_printf(b, "      energy: %s\n", electric ? "electric" : "diesel");
	mark(lm, b, dc);
	ts_buf_printf(b, "      tractive_effort:\n");
	for (size_t i = 0; i < sp->n; i++) {
		double v, f;
		num(d, sp->items[i], "speed", &v, e);
		num(d, ef->items[i], "effort", &f, e);
		mark(lm, b, ef->items[i]);
		ts_buf_printf(b, "        - [%.17g m/s, %.17g N]\n", v, f);
	}
	mark(lm, b, r);
	ts_buf_printf(b, "    adhesion: none              # OSRD's effort curves are at the rail\n");
	mark(lm, b, key_or(gm, "value"));
	ts_buf_printf(b, "    braking: {deceleration: %.17g m/s2}   # gamma\n", gamma);
	return TS_OK;
}

/* Numbers are written with 17 significant digits, which read back exactly;
 * rewrite each as the shortest form that reads back to the same double
 * (19.039999999999999 -> 19.04), so the file reads as a person wrote it. */
static void shorten_numbers(struct ts_buf *b)
{
	if (b->failed || !b->data)
		return;
	size_t w = 0;
	for (size_t r = 0; r < b->len;) {
		char *p = b->data + r;
		int start = (isdigit((unsigned char)*p) || *p == '-') &&
			    (r == 0 || !isalnum((unsigned char)p[-1]));
		char *end = NULL;
		double x = start ? strtod(p, &end) : 0;
		size_t n = end ? (size_t)(end - p) : 0;
		if (n >= 17 && isfinite(x)) {
			char tmp[40];
			for (int prec = 1; prec <= 17; prec++) {
				snprintf(tmp, sizeof tmp, "%.*g", prec, x);
				if (strtod(tmp, NULL) == x)
					break;
			}
			size_t tl = strlen(tmp);
			if (tl <= n) {
				memmove(b->data + w, tmp, tl);
				w += tl;
				r += n;
				continue;
			}
		}
		b->data[w++] = b->data[r++];
	}
	b->len = w;
	b->data[w] = '\0';
}

/* The converted text of @d into @out, its lines' places into @lm (NULL:
 * none kept). */
static enum ts_status convert(const struct ts_ydoc *d, enum ts_format f, struct ts_buf *out,
			      struct lmap *lm, struct ts_err *e)
{
	struct ts_buf part = TS_BUF_INIT;
	enum ts_status st;
	switch (f) {
	case TS_FMT_RTK_STOCK:
		st = rtk_stock(d, &part, lm, e);
		break;
	case TS_FMT_RTK_PATH:
		st = rtk_path(d, &part, lm, e);
		break;
	case TS_FMT_OSRD_STOCK:
		st = osrd_stock(d, &part, lm, e);
		break;
	default:
		st = ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
			       "already a trainsim file; nothing to convert");
	}
	if (!st) {
		/* shortening numbers keeps every line where it is */
		shorten_numbers(&part);
		if (part.failed || (lm && lm->failed))
			st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		else if (part.len)
			ts_buf_printf(out, "%s", part.data);
	}
	ts_buf_release(&part);
	return st;
}

enum ts_status ts_import_convert(const struct ts_ydoc *d, enum ts_format f, struct ts_buf *out,
				 struct ts_err *e)
{
	return convert(d, f, out, NULL, e);
}

/* The converted text of @d into @text (which must start empty) and that
 * text parsed, each node placed where it came from in @d's file. */
static enum ts_status convert_doc(const struct ts_ydoc *d, enum ts_format f, struct ts_buf *text,
				  struct ts_ydoc **out, struct ts_err *e)
{
	*out = NULL;
	struct lmap lm = LMAP_INIT;
	enum ts_status st = convert(d, f, text, &lm, e);
	if (!st && text->failed)
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	if (!st)
		st = ts_ydoc_parse(d->file, text->data, text->len, out, e);
	if (!st && (*out)->root)
		remap((*out)->root, &lm);
	free(lm.m);
	return st;
}

enum ts_status ts_import_reparse(const struct ts_ydoc *d, enum ts_format f, struct ts_ydoc **out,
				 struct ts_err *e)
{
	struct ts_buf b = TS_BUF_INIT;
	enum ts_status st = convert_doc(d, f, &b, out, e);
	ts_buf_release(&b);
	return st;
}

/* Read the converted document @conv as trainsim reads its own files: a
 * route, or a train (whose vehicles are all its own). */
static enum ts_status check_converted(const struct ts_ydoc *conv, enum ts_format f,
				      struct ts_err *e)
{
	if (f == TS_FMT_RTK_PATH) {
		struct ts_route *r;
		enum ts_status st = ts_route_read_doc(conv, &r, e);
		ts_route_free(r);
		return st;
	}
	struct ts_stock *s = ts_stock_open_path(NULL, 0);
	if (!s)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	struct ts_train *t;
	enum ts_status st = ts_train_read_doc(s, conv, &t, e);
	ts_train_free(t);
	ts_stock_free(s);
	return st;
}

enum ts_status ts_convert_file(const char *path, struct ts_buf *out, struct ts_err *e)
{
	struct ts_ydoc *d, *conv = NULL;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	enum ts_format f = ts_import_detect(d);
	struct ts_buf text = TS_BUF_INIT;
	/* the text is given out only when it reads back as the original does */
	st = convert_doc(d, f, &text, &conv, e);
	if (!st)
		st = check_converted(conv, f, e);
	if (!st && text.len)
		ts_buf_printf(out, "%s", text.data);
	ts_buf_release(&text);
	ts_ydoc_free(conv);
	ts_ydoc_free(d);
	return st;
}
