/* ref_stock.h - the vehicle and train figures of the reference run
 * (ref_course.h), read without the library: a reader of the little YAML the
 * vehicle files use, its own unit table, and its own reading of a spec.
 *
 * The text read is what test_random.c's generator wrote for its random
 * vehicles (the numbers as written, %g), or a shipped rolling_stock/ file.
 * Only what a run uses is taken; a key, form or unit this reader does not
 * know makes the vehicle unsupported (ok 0), and the case is not compared,
 * rather than compared against a model that lacks the feature.
 *
 * The subset: "key: value" lines nested by indentation, a flow mapping
 * "{k: v, k: v}" on one line, a sequence of pairs written as block items
 * "- [a, b]" or as one flow sequence "[[a, b], [c, d]]", "#" comments,
 * double-quoted scalars on one line.
 *
 * Resistance forms (docs/FORMATS.md, "Resistance forms"), v in m/s, per
 * mille terms on the running weight M g, 0.036 = (km/h / 100) per m/s:
 *   specific, sauthoff  w = a + 0.036 b v + 0.036^2 c (v + dv)^2
 *   strahl              w = a + 0.036^2 c (v + dv)^2
 *   wende               a = a_driven q + a_carrying (1 - q), q = M_adh / M (at most 1)
 *   davis               W = A + B v + C v^2 (absolute, whole vehicle)
 * Effective mass m + (xi - 1) tare; adhesive mass M driven/axles unless
 * stated; starting resistance 2.5 permille unless stated. */
#ifndef TRAINSIM_REF_STOCK_H
#define TRAINSIM_REF_STOCK_H

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define REF_TAB_MAX 256
#define REF_KEYS_MAX 400

enum ref_adh { REF_ADH_CK, REF_ADH_CHAPTER, REF_ADH_CONST, REF_ADH_NONE };

struct ref_vehicle {
	char id[64];
	int ok;                     /* read in full, every feature modelled */
	char why[96];               /* what was not (ok 0) */
	int traction, wagon;        /* a traction unit; kind wagon (a freight train) */
	double tare_kg, mass_kg, rot, length_m, vmax_mps, adh_mass_kg;
	/* W = g/1000 M (w_a + w_b v + w_c (v + dv)^2) + A + B v + C v^2 */
	double w_a, w_b, w_c, dv_mps, A, B, C;
	double start_permille;
	double start_effort_N, power_W, eff, aux_W, decel_mps2, brake_force_N;
	size_t ntab;
	double tab_v[REF_TAB_MAX], tab_F[REF_TAB_MAX];
	enum ref_adh adh;
	double mu;
	double regen_F, regen_P, regen_eff;
};

/* ---- the YAML subset, flattened to "path" = "value" ---- */

struct ref_kv {
	char key[80], val[160];
};

struct ref_doc {
	size_t n;
	int bad;
	struct ref_kv kv[REF_KEYS_MAX];
};

static void ref_trim(char *s)
{
	size_t n = strlen(s), i = 0;
	while (n && isspace((unsigned char)s[n - 1]))
		s[--n] = '\0';
	while (isspace((unsigned char)s[i]))
		i++;
	memmove(s, s + i, n - i + 1);
}

static void ref_doc_put(struct ref_doc *d, const char *key, const char *val)
{
	if (!strcmp(key, "name") || !strcmp(key, "source")) /* free text, not used */
		return;
	if (d->n >= REF_KEYS_MAX || strlen(key) >= sizeof d->kv[0].key ||
	    strlen(val) >= sizeof d->kv[0].val) {
		d->bad = 1;
		return;
	}
	snprintf(d->kv[d->n].key, sizeof d->kv[0].key, "%s", key);
	snprintf(d->kv[d->n].val, sizeof d->kv[0].val, "%s", val);
	ref_trim(d->kv[d->n].val);
	size_t l = strlen(d->kv[d->n].val);
	if (l >= 2 && d->kv[d->n].val[0] == '"' && d->kv[d->n].val[l - 1] == '"') {
		memmove(d->kv[d->n].val, d->kv[d->n].val + 1, l - 2);
		d->kv[d->n].val[l - 2] = '\0';
	}
	d->n++;
}

/* Split @s at the commas outside brackets and braces into @out (at most @max). */
static size_t ref_split(char *s, char **out, size_t max)
{
	size_t n = 0;
	int depth = 0;
	char *start = s;
	for (char *p = s;; p++) {
		if (*p == '[' || *p == '{')
			depth++;
		else if (*p == ']' || *p == '}')
			depth--;
		if (*p == '\0' || (*p == ',' && depth == 0)) {
			int end = *p == '\0';
			*p = '\0';
			if (n < max)
				out[n++] = start;
			start = p + 1;
			if (end)
				break;
		}
	}
	for (size_t i = 0; i < n; i++)
		ref_trim(out[i]);
	return n;
}

/* "[a, b]" -> "a, b" */
static int ref_unbracket(char *s)
{
	size_t l = strlen(s);
	if (l < 2 || s[0] != '[' || s[l - 1] != ']')
		return -1;
	memmove(s, s + 1, l - 2);
	s[l - 2] = '\0';
	ref_trim(s);
	return 0;
}

static void ref_doc_value(struct ref_doc *d, const char *path, char *val)
{
	char key[80];
	size_t l = strlen(val);
	if (val[0] == '{') {
		if (val[l - 1] != '}') {
			d->bad = 1;
			return;
		}
		val[l - 1] = '\0';
		char *items[32];
		size_t n = ref_split(val + 1, items, 32);
		for (size_t i = 0; i < n; i++) {
			char *c = strchr(items[i], ':');
			if (!c) {
				d->bad = 1;
				return;
			}
			*c = '\0';
			ref_trim(items[i]);
			snprintf(key, sizeof key, "%s.%s", path, items[i]);
			ref_doc_put(d, key, c + 1);
		}
		return;
	}
	if (val[0] == '[' && val[1] == '[') {
		if (ref_unbracket(val)) {
			d->bad = 1;
			return;
		}
		char *items[REF_TAB_MAX];
		size_t n = ref_split(val, items, REF_TAB_MAX);
		snprintf(key, sizeof key, "%s#", path);
		for (size_t i = 0; i < n; i++) {
			if (ref_unbracket(items[i])) {
				d->bad = 1;
				return;
			}
			ref_doc_put(d, key, items[i]);
		}
		return;
	}
	ref_doc_put(d, path, val);
}

static void ref_doc_parse(struct ref_doc *d, const char *text)
{
	struct {
		int indent;
		char key[40];
	} st[8];
	int nst = 0;
	d->n = 0;
	d->bad = 0;
	const char *p = text;
	while (*p) {
		char line[4096];
		size_t l = 0;
		while (*p && *p != '\n') {
			if (l + 1 < sizeof line)
				line[l++] = *p;
			p++;
		}
		if (*p)
			p++;
		line[l] = '\0';
		int q = 0; /* the comment, outside quotes */
		for (size_t i = 0; line[i]; i++) {
			if (line[i] == '"')
				q = !q;
			if (!q && line[i] == '#' && (i == 0 || line[i - 1] == ' ')) {
				line[i] = '\0';
				break;
			}
		}
		size_t n = strlen(line);
		while (n && isspace((unsigned char)line[n - 1]))
			line[--n] = '\0';
		int ind = 0;
		while (line[ind] == ' ')
			ind++;
		char *c = line + ind;
		if (!*c)
			continue;
		char path[80] = "";
		if (c[0] == '-' && c[1] == ' ') {
			while (nst && st[nst - 1].indent >= ind)
				nst--;
			for (int i = 0; i < nst; i++)
				snprintf(path + strlen(path), sizeof path - strlen(path), "%s%s", i ? "." : "",
					 st[i].key);
			char item[4096];
			snprintf(item, sizeof item, "%s", c + 2);
			ref_trim(item);
			if (!nst || ref_unbracket(item)) {
				d->bad = 1;
				continue;
			}
			snprintf(path + strlen(path), sizeof path - strlen(path), "#");
			ref_doc_put(d, path, item);
			continue;
		}
		char *colon = strchr(c, ':');
		if (!colon || (colon[1] && colon[1] != ' ')) {
			d->bad = 1;
			continue;
		}
		*colon = '\0';
		while (nst && st[nst - 1].indent >= ind)
			nst--;
		for (int i = 0; i < nst; i++)
			snprintf(path + strlen(path), sizeof path - strlen(path), "%s.", st[i].key);
		snprintf(path + strlen(path), sizeof path - strlen(path), "%s", c);
		char *val = colon + 1;
		ref_trim(val);
		if (!*val) {
			if (nst == 8) {
				d->bad = 1;
				continue;
			}
			st[nst].indent = ind;
			snprintf(st[nst].key, sizeof st[nst].key, "%s", c);
			nst++;
			continue;
		}
		ref_doc_value(d, path, val);
	}
}

static const char *ref_get(const struct ref_doc *d, const char *key)
{
	for (size_t i = 0; i < d->n; i++)
		if (!strcmp(d->kv[i].key, key))
			return d->kv[i].val;
	return NULL;
}

/* ---- units: this reader's own table (docs/FORMATS.md, Units) ---- */

struct ref_unit {
	const char *name;
	double si;
};

static const struct ref_unit ref_u_mass[] = {{"t", 1000}, {"kg", 1}, {NULL, 0}};
static const struct ref_unit ref_u_length[] = {{"m", 1}, {"km", 1000}, {NULL, 0}};
static const struct ref_unit ref_u_speed[] = {{"km/h", 1 / 3.6}, {"m/s", 1}, {NULL, 0}};
static const struct ref_unit ref_u_force[] = {{"N", 1}, {"kN", 1e3}, {"MN", 1e6}, {NULL, 0}};
static const struct ref_unit ref_u_power[] = {{"W", 1}, {"kW", 1e3}, {"MW", 1e6}, {NULL, 0}};
static const struct ref_unit ref_u_accel[] = {{"m/s2", 1}, {NULL, 0}};
static const struct ref_unit ref_u_permille[] = {{"permille", 1}, {NULL, 0}};
/* Davis B: 1 N/(km/h) is 3.6 N/(m/s); C: 1 N/(km/h)^2 is 3.6^2 = 12.96 N/(m/s)^2 */
static const struct ref_unit ref_u_davis_b[] = {{"N/(m/s)", 1}, {"N/(km/h)", 3.6}, {NULL, 0}};
static const struct ref_unit ref_u_davis_c[] = {{"N/(m/s)^2", 1}, {"N/(km/h)^2", 12.96},
						{NULL, 0}};
static const struct ref_unit ref_u_none[] = {{"", 1}, {NULL, 0}};

/* "82.2 t" in @u to SI; NAN for another form or unit */
static double ref_qty(const char *s, const struct ref_unit *u)
{
	if (!s)
		return NAN;
	char *end;
	double x = strtod(s, &end);
	if (end == s)
		return NAN;
	while (*end == ' ')
		end++;
	for (; u->name; u++)
		if (!strcmp(end, u->name))
			return x * u->si;
	return NAN;
}

/* ---- a vehicle ---- */

static int ref_bad(struct ref_vehicle *v, const char *why, const char *what)
{
	v->ok = 0;
	snprintf(v->why, sizeof v->why, "%s %s", why, what ? what : "");
	return -1;
}

/* Quantity @key of @d in @u into *@out: required, or optional with @def (NAN: required). */
static int ref_take(struct ref_vehicle *v, const struct ref_doc *d, const char *key,
		    const struct ref_unit *u, double def, double *out)
{
	const char *s = ref_get(d, key);
	if (!s) {
		if (isnan(def))
			return ref_bad(v, "no", key);
		*out = def;
		return 0;
	}
	*out = ref_qty(s, u);
	return isnan(*out) ? ref_bad(v, "cannot read", key) : 0;
}

/* The keys a run uses, and those it does not need (names, sources, the
 * axle-load check, the suspension of the dynamics); anything else is a
 * feature this reference does not know. */
static int ref_known_key(const char *k)
{
	static const char *const top[] = {
		"id", "name", "kind", "source", "mass", "load", "loaded_mass", "axles",
		"driven_axles", "adhesive_mass", "max_axle_load", "length", "max_speed",
		"rotating_mass_factor", "starting_resistance", "adhesion", "auxiliary_power", NULL};
	static const char *const pre[] = {"resistance.", "traction.", "braking.",
					  "regenerative_braking.", "suspension.", NULL};
	for (size_t i = 0; top[i]; i++)
		if (!strcmp(k, top[i]))
			return 1;
	for (size_t i = 0; pre[i]; i++)
		if (!strncmp(k, pre[i], strlen(pre[i])))
			return 1;
	return 0;
}

static int ref_vehicle_read(const char *text, struct ref_vehicle *v)
{
	static struct ref_doc d; /* large: kept off the stack */
	memset(v, 0, sizeof *v);
	v->ok = 1;
	ref_doc_parse(&d, text);
	if (d.bad)
		return ref_bad(v, "cannot read", "the YAML");
	for (size_t i = 0; i < d.n; i++)
		if (!ref_known_key(d.kv[i].key))
			return ref_bad(v, "unknown key", d.kv[i].key);
	const char *id = ref_get(&d, "id"), *kind = ref_get(&d, "kind");
	if (!id || !kind)
		return ref_bad(v, "no", "id or kind");
	snprintf(v->id, sizeof v->id, "%s", id);
	v->traction = !strcmp(kind, "locomotive") || !strcmp(kind, "multiple_unit");
	v->wagon = !strcmp(kind, "wagon");
	if (!v->traction && !v->wagon && strcmp(kind, "coach"))
		return ref_bad(v, "unknown kind", kind);
	double load, loaded, axles, driven;
	if (ref_take(v, &d, "mass", ref_u_mass, NAN, &v->tare_kg) ||
	    ref_take(v, &d, "load", ref_u_mass, 0, &load) ||
	    ref_take(v, &d, "loaded_mass", ref_u_mass, 0, &loaded) ||
	    ref_take(v, &d, "axles", ref_u_none, NAN, &axles) ||
	    ref_take(v, &d, "driven_axles", ref_u_none, 0, &driven) ||
	    ref_take(v, &d, "length", ref_u_length, NAN, &v->length_m) ||
	    ref_take(v, &d, "max_speed", ref_u_speed, NAN, &v->vmax_mps) ||
	    ref_take(v, &d, "rotating_mass_factor", ref_u_none, NAN, &v->rot) ||
	    ref_take(v, &d, "starting_resistance", ref_u_permille, 2.5, &v->start_permille) ||
	    ref_take(v, &d, "auxiliary_power", ref_u_power, 0, &v->aux_W))
		return -1;
	v->mass_kg = loaded > 0 ? loaded : v->tare_kg + load;
	if (ref_take(v, &d, "adhesive_mass", ref_u_mass, v->mass_kg * driven / axles,
		     &v->adh_mass_kg))
		return -1;
	/* resistance */
	const char *form = ref_get(&d, "resistance.form");
	if (!form)
		return ref_bad(v, "no", "resistance.form");
	if (ref_get(&d, "resistance.weight"))
		return ref_bad(v, "not modelled:", "resistance.weight");
	if (!strcmp(form, "davis")) {
		if (ref_take(v, &d, "resistance.a", ref_u_force, NAN, &v->A) ||
		    ref_take(v, &d, "resistance.b", ref_u_davis_b, 0, &v->B) ||
		    ref_take(v, &d, "resistance.c", ref_u_davis_c, 0, &v->C))
			return -1;
	} else {
		double a = 0, ad = 0, ac = 0, b = 0, c = 0;
		int wende = !strcmp(form, "wende");
		if (!wende && strcmp(form, "specific") && strcmp(form, "strahl") &&
		    strcmp(form, "sauthoff"))
			return ref_bad(v, "unknown form", form);
		if ((wende ? ref_take(v, &d, "resistance.a_driven", ref_u_permille, NAN, &ad) ||
				     ref_take(v, &d, "resistance.a_carrying", ref_u_permille, NAN, &ac)
			   : ref_take(v, &d, "resistance.a", ref_u_permille, NAN, &a)) ||
		    ref_take(v, &d, "resistance.b_per_100kmh", ref_u_permille, 0, &b) ||
		    ref_take(v, &d, "resistance.c_per_100kmh2", ref_u_permille, 0, &c) ||
		    ref_take(v, &d, "resistance.headwind", ref_u_speed, 0, &v->dv_mps))
			return -1;
		if (wende) {
			double q = v->adh_mass_kg / v->mass_kg;
			if (q > 1)
				q = 1;
			a = ad * q + ac * (1 - q);
		}
		v->w_a = a;
		v->w_b = 0.036 * b;
		v->w_c = 0.036 * 0.036 * c;
	}
	/* traction */
	v->power_W = INFINITY;
	v->eff = 1;
	if (v->traction) {
		const char *energy = ref_get(&d, "traction.energy");
		if (ref_take(v, &d, "traction.starting_effort", ref_u_force, NAN,
			     &v->start_effort_N) ||
		    ref_take(v, &d, "traction.power", ref_u_power, INFINITY, &v->power_W) ||
		    ref_take(v, &d, "traction.efficiency", ref_u_none, 1, &v->eff))
			return -1;
		if (!energy || (strcmp(energy, "electric") && strcmp(energy, "diesel")))
			return ref_bad(v, "unknown", "traction.energy");
		for (size_t i = 0; i < d.n; i++) {
			if (strcmp(d.kv[i].key, "traction.tractive_effort#"))
				continue;
			char row[160];
			snprintf(row, sizeof row, "%s", d.kv[i].val);
			char *it[2];
			if (v->ntab == REF_TAB_MAX || ref_split(row, it, 2) != 2)
				return ref_bad(v, "cannot read", "traction.tractive_effort");
			v->tab_v[v->ntab] = ref_qty(it[0], ref_u_speed);
			v->tab_F[v->ntab] = ref_qty(it[1], ref_u_force);
			if (isnan(v->tab_v[v->ntab]) || isnan(v->tab_F[v->ntab]))
				return ref_bad(v, "cannot read", "traction.tractive_effort");
			v->ntab++;
		}
		if (ref_get(&d, "traction.tractive_effort"))
			return ref_bad(v, "cannot read", "traction.tractive_effort");
		const char *adh = ref_get(&d, "adhesion");
		v->adh = REF_ADH_CK;
		if (adh && strcmp(adh, "curtius-kniffler") && strcmp(adh, "ck")) {
			if (!strcmp(adh, "chapter") || !strcmp(adh, "uic")) {
				v->adh = REF_ADH_CHAPTER;
			} else if (!strcmp(adh, "none")) {
				v->adh = REF_ADH_NONE;
			} else {
				v->adh = REF_ADH_CONST;
				v->mu = ref_qty(adh, ref_u_none);
				if (isnan(v->mu))
					return ref_bad(v, "not modelled: adhesion", adh);
			}
		}
	}
	if (ref_take(v, &d, "braking.deceleration", ref_u_accel, 0, &v->decel_mps2) ||
	    ref_take(v, &d, "braking.force", ref_u_force, 0, &v->brake_force_N) ||
	    ref_take(v, &d, "regenerative_braking.force", ref_u_force, 0, &v->regen_F) ||
	    ref_take(v, &d, "regenerative_braking.power", ref_u_power, 0, &v->regen_P) ||
	    ref_take(v, &d, "regenerative_braking.efficiency", ref_u_none, 0, &v->regen_eff))
		return -1;
	return 0;
}

/* ---- a train: "N*id + Mt*id + id", each id's text from @text_of ---- */

#define REF_GROUPS_MAX 8

struct ref_train {
	size_t n;
	struct ref_vehicle v[REF_GROUPS_MAX];
	double count[REF_GROUPS_MAX];
	int ok;
	char why[128];
};

/* @text_of(id, ctx) gives the YAML text of vehicle @id (NULL: unknown). */
static int ref_train_read(const char *spec, const char *(*text_of)(const char *, void *),
			  void *ctx, struct ref_train *t)
{
	char buf[512];
	snprintf(buf, sizeof buf, "%s", spec);
	t->n = 0;
	t->ok = 0;
	t->why[0] = '\0';
	for (char *term = strtok(buf, "+"); term; term = strtok(NULL, "+")) {
		ref_trim(term);
		double count = 1, mass_t = 0;
		char *star = strchr(term, '*'), *id = term;
		if (star) {
			*star = '\0';
			id = star + 1;
			size_t l = strlen(term);
			if (l && term[l - 1] == 't') {
				term[l - 1] = '\0';
				mass_t = strtod(term, NULL);
			} else {
				count = strtod(term, NULL);
			}
		}
		ref_trim(id);
		if (t->n == REF_GROUPS_MAX) {
			snprintf(t->why, sizeof t->why, "more than %d terms", REF_GROUPS_MAX);
			return -1;
		}
		const char *text = text_of(id, ctx);
		struct ref_vehicle *v = &t->v[t->n];
		if (!text) {
			snprintf(t->why, sizeof t->why, "no text for vehicle '%s'", id);
			return -1;
		}
		if (ref_vehicle_read(text, v)) {
			snprintf(t->why, sizeof t->why, "%s: %s", id, v->why);
			return -1;
		}
		/* a trailing mass is that mass of the vehicle type, in fractional vehicles */
		t->count[t->n] = mass_t > 0 ? mass_t * 1000 / v->mass_kg : count;
		t->n++;
	}
	t->ok = t->n > 0;
	return t->ok ? 0 : -1;
}

#endif
