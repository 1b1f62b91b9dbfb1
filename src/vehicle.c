/* vehicle.c - a vehicle file (or a vehicle of a train file) -> struct
 * ts_vehicle, each figure checked against the range of a real vehicle; the
 * first stage of the rolling stock (stock.c finds the files, train.c joins).
 *
 * Every resistance form of the file reduces to one vehicle resistance
 *   W(v) = g/1000 M [a + b v + c (v + dv)^2] + A + B v + C (v + dv)^2
 * (per mille terms on the running weight M g, absolute Davis terms in SI),
 * with v_kmh/100 = 0.036 v for v in m/s.  The c terms are aerodynamic; in a
 * tunnel the factor multiplies c v^2 and C v^2 and the headwind dv is dropped
 * (physics.h, ts_davis_parts).  A specific term written as a force per
 * mass x (daN/t, kN/t, kg/t; N/kg inside) is a force x M at any gravity, so
 * it joins the absolute terms: A += x_a M, B += 0.036 x_b M,
 * C += 0.036^2 x_c M, the headwind dv applying to C as to c. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "stock_private.h"

#define KMH100_PER_MPS 0.036 /* (v in km/h)/100 per (v in m/s) */

const char *ts_kind_name(enum ts_kind k)
{
	static const char *const names[] = {"locomotive", "multiple_unit", "coach", "wagon"};
	return (unsigned)k < 4 ? names[k] : "?";
}

static void table_release(struct ts_table *t)
{
	free(t->x);
	free(t->y);
	t->x = t->y = NULL;
	t->n = 0;
}

void ts_vehicle_free(struct ts_vehicle *v)
{
	if (!v)
		return;
	table_release(&v->effort);
	table_release(&v->adhesion.table);
	free(v);
}


/* Plausible ranges of a vehicle's figures, in SI: a value outside is a typing
 * or unit slip (1e-30 W, 1e30 permille), not a vehicle, and would only make
 * the simulator crawl or overflow.  Generous: from a draisine to a 10,000 t
 * multiple unit, from a shunter to a record train. */
static const struct veh_range {
	const char *key;
	enum ts_quantity q;
	double lo, hi;
	const char *expect;
} veh_ranges[] = {
	{"mass", TS_Q_MASS, 100, 1e7, "0.1 t to 10000 t"},
	{"loaded_mass", TS_Q_MASS, 100, 1e7, "0.1 t to 10000 t"},
	{"load", TS_Q_MASS, 0, 1e7, "0 t to 10000 t"},
	{"adhesive_mass", TS_Q_MASS, 100, 1e7, "0.1 t to 10000 t"},
	{"max_axle_load", TS_Q_MASS, 100, 1e5, "0.1 t to 100 t"},
	{"length", TS_Q_LENGTH, 0.5, 1000, "0.5 m to 1000 m"},
	{"max_speed", TS_Q_SPEED, 1 / TS_KMH_PER_MPS, 1000 / TS_KMH_PER_MPS, "1 km/h to 1000 km/h"},
	{"power", TS_Q_POWER, 1e3, 1e9, "1 kW to 1 GW"},
	{"auxiliary_power", TS_Q_POWER, 0, 1e8, "0 W to 100 MW"},
	{"starting_effort", TS_Q_FORCE, 100, 1e7, "100 N to 10 MN"},
	{"force", TS_Q_FORCE, 100, 1e7, "100 N to 10 MN"},
	{"deceleration", TS_Q_ACCEL, 0.01, 5, "0.01 m/s2 to 5 m/s2"},
	{"a", TS_Q_FORCE, 0, 1e6, "0 N to 1 MN"},
	{"b", TS_Q_DAVIS_B, 0, 1e5, "0 to 100000 N/(m/s)"},
	{"c", TS_Q_DAVIS_C, 0, 1e4, "0 to 10000 N/(m/s)^2"},
	/* specific terms: per mille, or the same figures in daN/t for a force
	 * per mass (1 daN/t is 1.02 permille at g = 9.81) */
	{"a", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
	{"a_driven", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
	{"a_carrying", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
	{"b_per_100kmh", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
	{"c_per_100kmh2", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
	{"headwind", TS_Q_SPEED, 0, 100, "0 m/s to 100 m/s"},
	{"starting_resistance", TS_Q_SPECIFIC, 0, 100, "0 to 100 permille"},
};

static enum ts_status veh_q_min(const struct ts_ydoc *d, const struct ts_ynode *n,
				const char *key, enum ts_quantity q, int positive, double *si,
				struct ts_err *e)
{
	enum ts_status st = ts_y_quantity_min(d, n, key, q, positive, si, e);
	if (st)
		return st;
	for (size_t i = 0; i < sizeof veh_ranges / sizeof veh_ranges[0]; i++) {
		const struct veh_range *r = &veh_ranges[i];
		if (r->q == q && !strcmp(r->key, key) && !(*si >= r->lo && *si <= r->hi))
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "%s '%s' is out of range for a vehicle (expected %s)", key,
					 n->str, r->expect);
	}
	return TS_OK;
}

static enum ts_status veh_opt_q(const struct ts_ydoc *d, const struct ts_ynode *map,
				const char *key, enum ts_quantity q, int positive, double *si,
				struct ts_err *e)
{
	const struct ts_ynode *n = ts_y_get(map, key);
	return n ? veh_q_min(d, n, key, q, positive, si, e) : TS_OK;
}

static enum ts_status veh_req_q(const struct ts_ydoc *d, const struct ts_ynode *map,
				const char *what, const char *key, enum ts_quantity q, int positive,
				double *si, struct ts_err *e)
{
	const struct ts_ynode *n;
	enum ts_status st = ts_y_need(d, map, what, key, &n, e);
	return st ? st : veh_q_min(d, n, key, q, positive, si, e);
}

/* A specific resistance term @key of @map (0 when absent, or an error when
 * @what names it required): zero or more, within its range. */
static enum ts_status veh_specific(const struct ts_ydoc *d, const struct ts_ynode *map,
				   const char *what, const char *key, struct ts_specific *out,
				   struct ts_err *e)
{
	const struct ts_ynode *n = ts_y_get(map, key);
	*out = (struct ts_specific){0, 0};
	if (!n)
		return what ? ts_y_need(d, map, what, key, &n, e) : TS_OK;
	enum ts_status st = ts_y_specific(d, n, key, out, e);
	if (st)
		return st;
	if (!(out->value >= 0))
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s '%s' must be zero or more", key, n->str);
	/* a force per mass against the same bounds in daN/t (N/kg x 100) */
	double x = out->per_mass ? out->value * 100 : out->value;
	for (size_t i = 0; i < sizeof veh_ranges / sizeof veh_ranges[0]; i++) {
		const struct veh_range *r = &veh_ranges[i];
		if (r->q != TS_Q_SPECIFIC || strcmp(r->key, key) || (x >= r->lo && x <= r->hi))
			continue;
		if (out->per_mass)
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "%s '%s' is out of range for a vehicle (expected %g to %g "
					 "daN/t)", key, n->str, r->lo, r->hi);
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "%s '%s' is out of range for a vehicle (expected %s)", key, n->str,
				 r->expect);
	}
	return TS_OK;
}

/* A table [[x, y], ...] with x strictly increasing and y >= 0. */
static enum ts_status read_table(const struct ts_ydoc *d, const struct ts_ynode *n,
				 const char *key, enum ts_quantity qx, enum ts_quantity qy,
				 struct ts_table *t, struct ts_err *e)
{
	enum ts_status st = ts_y_expect(d, n, key, TS_Y_SEQ, e);
	if (st)
		return st;
	if (n->n < 1)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col, "%s is empty", key);
	t->x = malloc(n->n * sizeof *t->x);
	t->y = malloc(n->n * sizeof *t->y);
	if (!t->x || !t->y)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t i = 0; i < n->n; i++) {
		const struct ts_ynode *row = n->items[i];
		if (row->kind != TS_Y_SEQ || row->n != 2)
			return ts_err_at(e, TS_ERR_INPUT, d->file, row->line, row->col,
					 "%s row must be a pair [%s, %s]", key,
					 ts_units_quantity_name(qx), ts_units_quantity_name(qy));
		double x, y;
		if ((st = veh_q_min(d, row->items[0], key, qx, 0, &x, e)) ||
		    (st = veh_q_min(d, row->items[1], key, qy, 0, &y, e)))
			return st;
		if (i > 0 && !(x > t->x[i - 1]))
			return ts_err_at(e, TS_ERR_INPUT, d->file, row->items[0]->line,
					 row->items[0]->col,
					 "%s row at '%s' does not follow the previous row at '%s' "
					 "(rows must be in increasing order of %s)", key,
					 row->items[0]->str, n->items[i - 1]->items[0]->str,
					 ts_units_quantity_name(qx));
		t->x[i] = x;
		t->y[i] = y;
		t->n = i + 1;
	}
	return TS_OK;
}

static const char *const resistance_forms[] = {"specific", "strahl", "sauthoff", "wende",
					       "davis", NULL};

static enum ts_status read_resistance(const struct ts_ydoc *d, const struct ts_ynode *n,
				      struct ts_vehicle *v, struct ts_err *e)
{
	static const char *const k_any[] = {"form", "a", "b", "c", "b_per_100kmh",
					    "c_per_100kmh2", "headwind", "a_driven",
					    "a_carrying", "weight", NULL};
	enum ts_status st = ts_y_keys(d, n, "resistance", k_any, e);
	if (st)
		return st;
	const struct ts_ynode *fn;
	if ((st = ts_y_need(d, n, "resistance", "form", &fn, e)))
		return st;
	char form[32];
	if ((st = ts_y_string(d, fn, "form", form, sizeof form, e)))
		return st;
	int f = -1;
	for (int i = 0; resistance_forms[i]; i++)
		if (strcmp(form, resistance_forms[i]) == 0)
			f = i;
	if (f < 0) {
		const char *dym = ts_did_you_mean(form, resistance_forms, 5);
		return ts_err_at(e, TS_ERR_INPUT, d->file, fn->line, fn->col,
				 "unknown resistance form '%s'%s%s%s (expected specific, strahl, "
				 "sauthoff, wende or davis)", form, dym ? " (did you mean '" : "",
				 dym ? dym : "", dym ? "'?)" : "");
	}
	/* keys each form takes */
	static const char *const k_spec[] = {"form", "a", "b_per_100kmh", "c_per_100kmh2",
					     "headwind", "weight", NULL};
	static const char *const k_strahl[] = {"form", "a", "c_per_100kmh2", "headwind", "weight",
					       NULL};
	static const char *const k_wende[] = {"form", "a_driven", "a_carrying", "c_per_100kmh2",
					      "headwind", "weight", NULL};
	static const char *const k_davis[] = {"form", "a", "b", "c", NULL};
	const char *const *keys = f == 0 || f == 2 ? k_spec : f == 1 ? k_strahl
				  : f == 3 ? k_wende : k_davis;
	char what[64];
	snprintf(what, sizeof what, "resistance of form '%s'", form);
	/* every key is known (k_any above), so one not taken here belongs to
	 * another form: a did-you-mean among this form's keys would mislead */
	for (size_t i = 0; i < n->n; i += 2) {
		const struct ts_ynode *k = n->items[i];
		int ok = 0;
		for (size_t j = 0; keys[j] && !ok; j++)
			ok = !strcmp(k->str, keys[j]);
		if (!ok) {
			char list[128] = "";
			for (size_t j = 0; keys[j]; j++) {
				size_t l = strlen(list);
				snprintf(list + l, sizeof list - l, "%s%s", j ? ", " : "", keys[j]);
			}
			return ts_err_at(e, TS_ERR_INPUT, d->file, k->line, k->col,
					 "%s takes no '%s' (expected one of: %s)", what, k->str,
					 list);
		}
	}
	if ((st = ts_y_keys(d, n, what, keys, e)))
		return st;

	struct ts_resistance *r = &v->res;
	if (f == 4) {
		if ((st = veh_req_q(d, n, what, "a", TS_Q_FORCE, 0, &r->a_N, e)) ||
		    (st = veh_opt_q(d, n, "b", TS_Q_DAVIS_B, 0, &r->b_Ns_per_m, e)) ||
		    (st = veh_opt_q(d, n, "c", TS_Q_DAVIS_C, 0, &r->c_Ns2_per_m2, e)))
			return st;
		return TS_OK;
	}
	/* weight: the per mille terms act on the running weight (default) or on
	 * the empty weight (TrainRuns takes a traction unit's own resistance so) */
	const struct ts_ynode *wn = ts_y_get(n, "weight");
	if (wn) {
		if (wn->kind == TS_Y_SCALAR && !strcmp(wn->str, "empty"))
			r->on_empty_mass = 1;
		else if (!(wn->kind == TS_Y_SCALAR && !strcmp(wn->str, "running")))
			return ts_err_at(e, TS_ERR_INPUT, d->file, wn->line, wn->col,
					 "weight '%s' is not running or empty",
					 wn->kind == TS_Y_SCALAR ? wn->str : "?");
	}
	/* each term per mille of the weight of M, or a force per mass times M
	 * into the absolute terms (wende: the driven and the carrying term each
	 * on its share of M) */
	double m = r->on_empty_mass ? v->tare_mass_kg : v->mass_kg;
	double share[2] = {1, 0}, dv = 0;
	struct ts_specific a[2] = {{0, 0}, {0, 0}}, b, c;
	if (f == 3) {
		if ((st = veh_specific(d, n, what, "a_driven", &a[0], e)) ||
		    (st = veh_specific(d, n, what, "a_carrying", &a[1], e)))
			return st;
		share[0] = v->adhesive_mass_kg / m;
		if (share[0] > 1)
			share[0] = 1;
		share[1] = 1 - share[0];
	} else if ((st = veh_specific(d, n, what, "a", &a[0], e))) {
		return st;
	}
	if ((st = veh_specific(d, n, NULL, "b_per_100kmh", &b, e)) ||
	    (st = veh_specific(d, n, NULL, "c_per_100kmh2", &c, e)) ||
	    (st = veh_opt_q(d, n, "headwind", TS_Q_SPEED, 0, &dv, e)))
		return st;
	for (int i = 0; i < 2; i++) {
		if (a[i].per_mass)
			r->a_N += a[i].value * share[i] * m;
		else
			r->a_permille += a[i].value * share[i];
	}
	if (b.per_mass)
		r->b_Ns_per_m = b.value * KMH100_PER_MPS * m;
	else
		r->b_permille_s_per_m = b.value * KMH100_PER_MPS;
	if (c.per_mass)
		r->c_Ns2_per_m2 = c.value * KMH100_PER_MPS * KMH100_PER_MPS * m;
	else
		r->c_permille_s2_per_m2 = c.value * KMH100_PER_MPS * KMH100_PER_MPS;
	r->headwind_mps = dv;
	return TS_OK;
}

static enum ts_status read_adhesion(const struct ts_ydoc *d, const struct ts_ynode *n,
				    struct ts_adhesion *a, struct ts_err *e)
{
	if (n->kind == TS_Y_SEQ) {
		a->model = TS_ADH_TABLE;
		enum ts_status st = read_table(d, n, "adhesion", TS_Q_SPEED, TS_Q_RATIO, &a->table, e);
		/* each row's mu in the range of a constant one */
		for (size_t i = 0; !st && i < a->table.n; i++)
			if (!(a->table.y[i] > 0 && a->table.y[i] <= 1)) {
				const struct ts_ynode *mu = n->items[i]->items[1];
				st = ts_err_at(e, TS_ERR_INPUT, d->file, mu->line, mu->col,
					       "adhesion coefficient %s is out of range (expected "
					       "0 < mu <= 1)", mu->str);
			}
		return st;
	}
	if (n->kind != TS_Y_SCALAR)
		return ts_y_expect(d, n, "adhesion", TS_Y_SCALAR, e);
	if (!strcmp(n->str, "curtius-kniffler") || !strcmp(n->str, "ck")) {
		a->model = TS_ADH_CK;
		return TS_OK;
	}
	if (!strcmp(n->str, "chapter") || !strcmp(n->str, "uic")) { /* uic: the old name */
		a->model = TS_ADH_CHAPTER;
		return TS_OK;
	}
	if (!strcmp(n->str, "none")) {
		a->model = TS_ADH_NONE;
		return TS_OK;
	}
	char why[256];
	double mu;
	if (ts_units_parse(n->str, TS_Q_RATIO, NULL, &mu, why, sizeof why) == 0) {
		if (!(mu > 0 && mu <= 1))
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "adhesion coefficient %s is out of range (expected "
					 "0 < mu <= 1)", n->str);
		a->model = TS_ADH_CONST;
		a->mu = mu;
		return TS_OK;
	}
	return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
			 "unknown adhesion model '%s' (expected curtius-kniffler, chapter, none, "
			 "a coefficient such as 0.3, or a table [[speed, mu], ...])", n->str);
}

static enum ts_status read_traction(const struct ts_ydoc *d, const struct ts_ynode *n,
				    struct ts_vehicle *v, struct ts_err *e)
{
	static const char *const keys[] = {"power", "starting_effort", "tractive_effort",
					   "efficiency", "energy", NULL};
	enum ts_status st = ts_y_keys(d, n, "traction", keys, e);
	if (st)
		return st;
	v->has_traction = 1;
	v->power_W = INFINITY;
	v->efficiency = 1.0;
	if ((st = veh_opt_q(d, n, "power", TS_Q_POWER, 1, &v->power_W, e)) ||
	    (st = veh_req_q(d, n, "traction", "starting_effort", TS_Q_FORCE, 1,
				    &v->starting_effort_N, e)))
		return st;
	const struct ts_ynode *te = ts_y_get(n, "tractive_effort");
	if (te && (st = read_table(d, te, "tractive_effort", TS_Q_SPEED, TS_Q_FORCE, &v->effort, e)))
		return st;
	/* without either the effort would be the starting effort at every speed */
	if (!te && !ts_y_get(n, "power"))
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "traction has neither 'power' nor 'tractive_effort' (expected "
				 "at least one of them)");
	const struct ts_ynode *ef = ts_y_get(n, "efficiency");
	if (ef) {
		if ((st = ts_y_quantity(d, ef, "efficiency", TS_Q_RATIO, &v->efficiency, e)))
			return st;
		if (!(v->efficiency > 0 && v->efficiency <= 1))
			return ts_err_at(e, TS_ERR_INPUT, d->file, ef->line, ef->col,
					 "efficiency %s is out of range (expected 0 < efficiency <= 1)",
					 ef->str);
	}
	const struct ts_ynode *en;
	if ((st = ts_y_need(d, n, "traction", "energy", &en, e)))
		return st;
	char buf[32];
	if ((st = ts_y_string(d, en, "energy", buf, sizeof buf, e)))
		return st;
	if (!strcmp(buf, "diesel"))
		v->diesel = 1;
	else if (strcmp(buf, "electric"))
		return ts_err_at(e, TS_ERR_INPUT, d->file, en->line, en->col,
				 "unknown energy '%s' (expected electric or diesel)", buf);
	return TS_OK;
}

static enum ts_status read_braking(const struct ts_ydoc *d, const struct ts_ynode *n,
				   struct ts_vehicle *v, struct ts_err *e)
{
	static const char *const keys[] = {"deceleration", "force", NULL};
	enum ts_status st = ts_y_keys(d, n, "braking", keys, e);
	if (st)
		return st;
	if ((st = veh_opt_q(d, n, "deceleration", TS_Q_ACCEL, 1, &v->brake_decel_mps2, e)) ||
	    (st = veh_opt_q(d, n, "force", TS_Q_FORCE, 1, &v->brake_force_N, e)))
		return st;
	if (v->brake_decel_mps2 == 0 && v->brake_force_N == 0)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "braking needs a deceleration or a force");
	return TS_OK;
}

static enum ts_status read_regen(const struct ts_ydoc *d, const struct ts_ynode *n,
				 struct ts_vehicle *v, struct ts_err *e)
{
	static const char *const keys[] = {"force", "power", "efficiency", NULL};
	enum ts_status st = ts_y_keys(d, n, "regenerative_braking", keys, e);
	if (st)
		return st;
	const struct ts_ynode *ef;
	if ((st = veh_req_q(d, n, "regenerative_braking", "force", TS_Q_FORCE, 1,
				    &v->regen_force_N, e)) ||
	    (st = veh_req_q(d, n, "regenerative_braking", "power", TS_Q_POWER, 1,
				    &v->regen_power_W, e)) ||
	    (st = ts_y_need(d, n, "regenerative_braking", "efficiency", &ef, e)) ||
	    (st = ts_y_quantity(d, ef, "efficiency", TS_Q_RATIO, &v->regen_efficiency, e)))
		return st;
	if (!(v->regen_efficiency > 0 && v->regen_efficiency <= 1))
		return ts_err_at(e, TS_ERR_INPUT, d->file, ef->line, ef->col,
				 "efficiency %s is out of range (expected 0 < efficiency <= 1)",
				 ef->str);
	return TS_OK;
}

static enum ts_status read_support(const struct ts_ydoc *d, const struct ts_ynode *n,
				   const char *what, double *k, double *c, double *L,
				   struct ts_err *e)
{
	static const char *const keys[] = {"stiffness", "damping", "distance", NULL};
	enum ts_status st = ts_y_keys(d, n, what, keys, e);
	if (st || (st = ts_y_req_quantity(d, n, what, "stiffness", TS_Q_STIFFNESS, 1, k, e)) ||
	    (st = ts_y_opt_quantity(d, n, "damping", TS_Q_DAMPING, 0, c, e)) ||
	    (st = ts_y_req_quantity(d, n, what, "distance", TS_Q_LENGTH, 1, L, e)))
		return st;
	return TS_OK;
}

/* suspension: body mass, pitch inertia, unsprung mass per wheelset, front
 * and rear supports {stiffness, damping, distance from the centre of mass},
 * optional drawbar height and traction-rod stiffness (each rod, > 0). */
static enum ts_status read_suspension(const struct ts_ydoc *d, const struct ts_ynode *n,
				      struct ts_suspension *s, struct ts_err *e)
{
	static const char *const keys[] = {"body_mass", "pitch_inertia", "unsprung_mass", "front",
					   "rear", "drawbar_height", "traction_rod_stiffness", NULL};
	const char *what = "suspension";
	const struct ts_ynode *f, *r;
	enum ts_status st = ts_y_keys(d, n, what, keys, e);
	if (st || (st = ts_y_req_quantity(d, n, what, "body_mass", TS_Q_MASS, 1, &s->body_mass_kg, e)) ||
	    (st = ts_y_req_quantity(d, n, what, "pitch_inertia", TS_Q_INERTIA, 1,
				    &s->pitch_inertia_kgm2, e)) ||
	    (st = ts_y_req_quantity(d, n, what, "unsprung_mass", TS_Q_MASS, 1,
				    &s->unsprung_mass_kg, e)) ||
	    (st = ts_y_opt_quantity(d, n, "drawbar_height", TS_Q_LENGTH, 0, &s->drawbar_height_m, e)) ||
	    (st = ts_y_opt_quantity(d, n, "traction_rod_stiffness", TS_Q_STIFFNESS, 1,
				    &s->traction_rod_stiffness_N_per_m, e)) ||
	    (st = ts_y_need(d, n, what, "front", &f, e)) ||
	    (st = read_support(d, f, "front", &s->k1_N_per_m, &s->c1_Ns_per_m, &s->L1_m, e)) ||
	    (st = ts_y_need(d, n, what, "rear", &r, e)) ||
	    (st = read_support(d, r, "rear", &s->k2_N_per_m, &s->c2_Ns_per_m, &s->L2_m, e)))
		return st;
	s->present = 1;
	return TS_OK;
}

static const char *base_name(const char *path, char *buf, size_t len)
{
	const char *b = strrchr(path, '/');
	b = b ? b + 1 : path;
	snprintf(buf, len, "%s", b);
	char *dot = strrchr(buf, '.');
	if (dot)
		*dot = '\0';
	return buf;
}

static const char *const kind_names[] = {"locomotive", "multiple_unit", "coach", "wagon", NULL};

/* id, name, source and kind of vehicle @r; @id_is_file as for ts_vehicle_read */
static enum ts_status read_identity(const struct ts_ydoc *d, const struct ts_ynode *r,
				    int id_is_file, struct ts_vehicle *v, struct ts_err *e)
{
	const struct ts_ynode *n;
	const char *what = "vehicle";
	enum ts_status st;
	if ((st = ts_y_need(d, r, what, "id", &n, e)) ||
	    (st = ts_y_string(d, n, "id", v->id, sizeof v->id, e)))
		return st;
	for (const char *c = v->id; *c; c++)
		if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-')
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "id '%s' may hold only letters, digits, '_' and '-'", v->id);
	char stem[256];
	if (id_is_file && strcmp(base_name(d->file, stem, sizeof stem), v->id))
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "id '%s' does not match the file name (expected '%s')", v->id, stem);
	if ((st = ts_y_need(d, r, what, "name", &n, e)) ||
	    (st = ts_y_string(d, n, "name", v->name, sizeof v->name, e)))
		return st;
	if ((n = ts_y_get(r, "source")) && (st = ts_y_expect(d, n, "source", TS_Y_SCALAR, e)))
		return st;

	char kind[32];
	if ((st = ts_y_need(d, r, what, "kind", &n, e)) ||
	    (st = ts_y_string(d, n, "kind", kind, sizeof kind, e)))
		return st;
	int k = -1;
	for (int i = 0; kind_names[i]; i++)
		if (!strcmp(kind, kind_names[i]))
			k = i;
	if (k < 0) {
		const char *dym = ts_did_you_mean(kind, kind_names, 4);
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "unknown kind '%s'%s%s%s (expected locomotive, multiple_unit, coach "
				 "or wagon)", kind, dym ? " (did you mean '" : "", dym ? dym : "",
				 dym ? "'?)" : "");
	}
	v->kind = (enum ts_kind)k;
	return TS_OK;
}

/* a locomotive or a multiple unit */
static int traction_unit(const struct ts_vehicle *v)
{
	return v->kind == TS_KIND_LOCOMOTIVE || v->kind == TS_KIND_MULTIPLE_UNIT;
}

/* the masses and axles of vehicle @r, its kind known */
static enum ts_status read_masses(const struct ts_ydoc *d, const struct ts_ynode *r,
				  struct ts_vehicle *v, struct ts_err *e)
{
	const struct ts_ynode *n;
	const char *what = "vehicle", *kind = ts_kind_name(v->kind);
	int powered = traction_unit(v);
	enum ts_status st;
	if ((st = veh_req_q(d, r, what, "mass", TS_Q_MASS, 1, &v->tare_mass_kg, e)))
		return st;
	v->mass_kg = v->tare_mass_kg;
	const struct ts_ynode *ln = ts_y_get(r, "load"), *lm = ts_y_get(r, "loaded_mass");
	if (ln && lm)
		return ts_err_at(e, TS_ERR_INPUT, d->file, lm->line, lm->col,
				 "give either load or loaded_mass, not both");
	if (ln) {
		double load;
		if ((st = veh_q_min(d, ln, "load", TS_Q_MASS, 0, &load, e)))
			return st;
		v->mass_kg += load;
	}
	if (lm) {
		if ((st = veh_q_min(d, lm, "loaded_mass", TS_Q_MASS, 1, &v->mass_kg, e)))
			return st;
		if (v->mass_kg < v->tare_mass_kg)
			return ts_err_at(e, TS_ERR_INPUT, d->file, lm->line, lm->col,
					 "loaded_mass '%s' is less than the empty mass", lm->str);
	}
	if ((st = ts_y_need(d, r, what, "axles", &n, e)) ||
	    (st = ts_y_int(d, n, "axles", 1, 64, &v->axles, e)))
		return st;
	n = ts_y_get(r, "driven_axles");
	if (powered) {
		if (!n)
			return ts_err_at(e, TS_ERR_INPUT, d->file, r->line, r->col,
					 "a %s needs driven_axles", kind);
		if ((st = ts_y_int(d, n, "driven_axles", 1, v->axles, &v->driven_axles, e)))
			return st;
	} else if (n) {
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "a %s has no driven axles (driven_axles applies to locomotives "
				 "and multiple units)", kind);
	}
	v->adhesive_mass_kg = v->mass_kg * (double)v->driven_axles / (double)v->axles;
	if ((n = ts_y_get(r, "adhesive_mass"))) {
		if (!powered)
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "adhesive_mass applies to locomotives and multiple units");
		if ((st = veh_q_min(d, n, "adhesive_mass", TS_Q_MASS, 1,
					    &v->adhesive_mass_kg, e)))
			return st;
		if (v->adhesive_mass_kg > v->mass_kg * (1 + 1e-12))
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "adhesive_mass '%s' exceeds the vehicle's mass", n->str);
	}
	if ((n = ts_y_get(r, "max_axle_load"))) {
		if ((st = veh_q_min(d, n, "max_axle_load", TS_Q_MASS, 1,
					    &v->max_axle_load_kg, e)))
			return st;
		double gross = v->max_axle_load_kg * (double)v->axles;
		if (v->mass_kg > gross * (1 + 1e-12))
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "running mass %.1f t exceeds %ld axles x %s = %.1f t",
					 v->mass_kg / 1000, v->axles, n->str, gross / 1000);
	}
	return TS_OK;
}

enum ts_status ts_vehicle_read(const struct ts_ydoc *d, const struct ts_ynode *r, int id_is_file,
				struct ts_vehicle *v, struct ts_err *e)
{
	static const char *const keys[] = {
		"id", "name", "kind", "source", "mass", "load", "loaded_mass", "axles",
		"driven_axles", "adhesive_mass", "max_axle_load", "length", "max_speed",
		"rotating_mass_factor", "resistance", "starting_resistance", "traction", "adhesion",
		"auxiliary_power", "braking", "regenerative_braking", "suspension", NULL};
	const struct ts_ynode *n;
	const char *what = "vehicle";
	if (!r)
		return ts_err_at(e, TS_ERR_INPUT, d->file, 1, 1,
				 "file is empty (expected a vehicle: id, name, kind, mass, ...)");
	enum ts_status st = ts_y_keys(d, r, what, keys, e);
	if (st || (st = read_identity(d, r, id_is_file, v, e)) || (st = read_masses(d, r, v, e)))
		return st;
	int powered = traction_unit(v);
	const char *kind = ts_kind_name(v->kind);
	if ((st = veh_req_q(d, r, what, "length", TS_Q_LENGTH, 1, &v->length_m, e)) ||
	    (st = veh_req_q(d, r, what, "max_speed", TS_Q_SPEED, 1, &v->max_speed_mps, e)))
		return st;
	if ((st = ts_y_need(d, r, what, "rotating_mass_factor", &n, e)) ||
	    (st = ts_y_quantity(d, n, "rotating_mass_factor", TS_Q_RATIO,
				&v->rotating_mass_factor, e)))
		return st;
	if (!(v->rotating_mass_factor >= 1.0 && v->rotating_mass_factor <= 1.5))
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "rotating_mass_factor %s is out of range (expected 1.0 to 1.5)",
				 n->str);

	if ((st = ts_y_need(d, r, what, "resistance", &n, e)) ||
	    (st = read_resistance(d, n, v, e)))
		return st;
	v->starting_resistance_permille = ts_phys_default_starting_permille(v->kind);
	if ((n = ts_y_get(r, "starting_resistance"))) {
		struct ts_specific sr;
		if ((st = veh_specific(d, r, NULL, "starting_resistance", &sr, e)))
			return st;
		/* a force per mass stays one, exact at any gravity */
		v->starting_resistance_permille = sr.per_mass ? 0 : sr.value;
		v->starting_resistance_N_per_kg = sr.per_mass ? sr.value : 0;
		v->starting_resistance_stated = 1;
	}

	n = ts_y_get(r, "traction");
	if (powered && !n)
		return ts_err_at(e, TS_ERR_INPUT, d->file, r->line, r->col,
				 "a %s needs traction (power, starting_effort, ...)", kind);
	if (!powered && n)
		return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
				 "a %s has no traction; traction applies to locomotives and "
				 "multiple units", kind);
	if (n && (st = read_traction(d, n, v, e)))
		return st;

	v->adhesion.model = TS_ADH_CK;
	if ((n = ts_y_get(r, "adhesion"))) {
		if (!powered)
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "adhesion applies to locomotives and multiple units");
		if ((st = read_adhesion(d, n, &v->adhesion, e)))
			return st;
	}
	if ((st = veh_opt_q(d, r, "auxiliary_power", TS_Q_POWER, 0, &v->aux_power_W, e)))
		return st;
	n = ts_y_get(r, "braking");
	if (powered && !n)
		return ts_err_at(e, TS_ERR_INPUT, d->file, r->line, r->col,
				 "a %s needs braking (deceleration or force)", kind);
	if (n && (st = read_braking(d, n, v, e)))
		return st;
	if ((n = ts_y_get(r, "suspension")) && (st = read_suspension(d, n, &v->suspension, e)))
		return st;
	if ((n = ts_y_get(r, "regenerative_braking"))) {
		if (!powered || v->diesel)
			return ts_err_at(e, TS_ERR_INPUT, d->file, n->line, n->col,
					 "regenerative_braking applies to electric traction units");
		if ((st = read_regen(d, n, v, e)))
			return st;
	}
	return TS_OK;
}

enum ts_status ts_vehicle_load(const char *path, struct ts_vehicle **out, struct ts_err *e)
{
	*out = NULL;
	struct ts_ydoc *d;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	struct ts_vehicle *v = calloc(1, sizeof *v);
	if (!v) {
		ts_ydoc_free(d);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	snprintf(v->file, sizeof v->file, "%s", path);
	st = ts_vehicle_read(d, d->root, 1, v, e);
	ts_ydoc_free(d);
	if (st) {
		ts_vehicle_free(v);
		return st;
	}
	*out = v;
	return TS_OK;
}
