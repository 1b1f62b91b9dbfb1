/* test_stock.c - vehicle files and consist specs: every shipped vehicle
 * loads, each resistance form reduces to the hand-calculated per mille,
 * specs give the right groups and totals, and every error names its place.
 * Tolerances: conversions are exact up to rounding (rtol 1e-12); per mille
 * values through the Davis form atol 1e-9 permille. */
#include "check.h"

#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "internal.h"

#define G 9.81 /* m/s2, the seed's gravity (TS_PHYS_OPTS_INIT) */

static char tmpdir[64];

/* Write @text to tmpdir/@id.yaml. */
static void put(const char *id, const char *text)
{
	char path[256];
	snprintf(path, sizeof path, "%s/%s.yaml", tmpdir, id);
	FILE *f = fopen(path, "wb");
	CHECK(f != NULL, "cannot write %s", path);
	if (!f)
		return;
	fputs(text, f);
	fclose(f);
}

static void cleanup(void)
{
	DIR *d = opendir(tmpdir);
	if (!d)
		return;
	struct dirent *de;
	char path[512];
	while ((de = readdir(d)))
		if (de->d_name[0] != '.') {
			snprintf(path, sizeof path, "%s/%s", tmpdir, de->d_name);
			remove(path);
		}
	closedir(d);
	rmdir(tmpdir);
}

static struct ts_vehicle *load_tmp(const char *id)
{
	char path[256];
	snprintf(path, sizeof path, "%s/%s.yaml", tmpdir, id);
	struct ts_vehicle *v = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_vehicle_load(path, &v, &e) == TS_OK, "%s: %s", id, e.msg);
	return v;
}

/* Basic resistance of one vehicle at @v_kmh in per mille of its weight,
 * through ts_phys_train_davis_parts: in the open air (@tunnel 1) or inside a
 * tunnel of factor @tunnel > 1 (no headwind there). */
static double w_permille(const struct ts_vehicle *v, double v_kmh, double tunnel)
{
	struct ts_group g = {v, 1};
	struct ts_train t;
	memset(&t, 0, sizeof t);
	t.ngroups = 1;
	t.groups = &g;
	t.mass_kg = v->mass_kg;
	struct ts_davis_parts p = ts_phys_train_davis_parts(&t, G);
	struct ts_davis d = tunnel > 1 ? ts_phys_davis_combine(&p, 0, tunnel)
				       : ts_phys_davis_combine(&p, 1, 1);
	return 1000 * ts_phys_davis_N(&d, v_kmh / 3.6) / (v->mass_kg * G);
}

static double w_newton(const struct ts_vehicle *v, double v_kmh)
{
	return w_permille(v, v_kmh, 1) / 1000 * v->mass_kg * G;
}

/* Basic resistance of one vehicle at @v_kmh in N at gravity @g, aerodynamic
 * part times @aero. */
static double force_N(const struct ts_vehicle *v, double v_kmh, double g, double aero)
{
	struct ts_group grp = {v, 1};
	struct ts_train t;
	memset(&t, 0, sizeof t);
	t.ngroups = 1;
	t.groups = &grp;
	t.mass_kg = v->mass_kg;
	/* in a tunnel of factor aero: no headwind, aero times the own-speed drag */
	struct ts_davis_parts p = ts_phys_train_davis_parts(&t, g);
	struct ts_davis d = aero > 1 ? ts_phys_davis_combine(&p, 0, aero)
				     : ts_phys_davis_combine(&p, 1, 1);
	return ts_phys_davis_N(&d, v_kmh / 3.6);
}

/* --- every shipped vehicle --- */

static void test_shipped(void)
{
	DIR *d = opendir("rolling_stock");
	CHECK(d != NULL, "cannot open rolling_stock/");
	if (!d)
		return;
	int files = 0;
	struct dirent *de;
	while ((de = readdir(d))) {
		size_t l = strlen(de->d_name);
		if (l <= 5 || strcmp(de->d_name + l - 5, ".yaml"))
			continue;
		files++;
		char path[512], stem[256];
		snprintf(path, sizeof path, "rolling_stock/%s", de->d_name);
		snprintf(stem, sizeof stem, "%.*s", (int)(l - 5), de->d_name);
		struct ts_vehicle *v = NULL;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_vehicle_load(path, &v, &e) == TS_OK, "%s: %s", path, e.msg);
		if (!v)
			continue;
		CHECK_STR(v->id, stem, path);
		CHECK(v->mass_kg >= v->tare_mass_kg && v->tare_mass_kg > 0, "%s: masses", path);
		CHECK(v->length_m > 0 && v->max_speed_mps > 0, "%s: length, max speed", path);
		CHECK(v->rotating_mass_factor >= 1 && v->rotating_mass_factor <= 1.5, "%s: rmf", path);
		int powered = v->kind == TS_KIND_LOCOMOTIVE || v->kind == TS_KIND_MULTIPLE_UNIT;
		CHECK(v->has_traction == powered, "%s: traction iff powered", path);
		if (powered)
			CHECK(v->starting_effort_N > 0 && v->adhesive_mass_kg > 0 &&
				      v->adhesive_mass_kg <= v->mass_kg,
			      "%s: effort and adhesive mass", path);
		/* resistance is positive from standstill to the vehicle's top speed */
		CHECK(w_permille(v, 0, 1) > 0 && w_permille(v, v->max_speed_mps * 3.6, 1) > 0,
		      "%s: resistance not positive", path);
		ts_vehicle_free(v);
	}
	closedir(d);
	CHECK(files >= 2, "rolling_stock/ holds %d vehicle files", files);

	/* the stock lists the same ids, sorted */
	struct ts_stock *s = ts_stock_open("rolling_stock");
	char **ids;
	size_t n = ts_stock_ids(s, &ids);
	CHECK((int)n == files, "ts_stock_ids found %zu of %d", n, files);
	for (size_t i = 1; i < n; i++)
		CHECK(strcmp(ids[i - 1], ids[i]) < 0, "ids not sorted: %s, %s", ids[i - 1], ids[i]);
	for (size_t i = 0; i < n; i++)
		free(ids[i]);
	free(ids);
	/* a vehicle is loaded once and kept */
	const struct ts_vehicle *a = NULL, *b = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_stock_find(s, "el18", &a, &e) == TS_OK && ts_stock_find(s, "el18", &b, &e) == TS_OK,
	      "%s", e.msg);
	CHECK(a && a == b, "el18 found twice as the same vehicle");
	ts_stock_free(s);
	ts_stock_free(NULL);
	ts_vehicle_free(NULL);
	ts_train_free(NULL);
}

/* tests/fixtures/stock_ok: every field as converted by hand */
static void test_fixture_ok(void)
{
	struct ts_vehicle *v = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_vehicle_load("tests/fixtures/stock_ok/loco.yaml", &v, &e) == TS_OK, "%s", e.msg);
	if (!v)
		return;
	CHECK_STR(v->id, "loco", "id");
	CHECK_STR(v->name, "Test locomotive", "name");
	CHECK(v->kind == TS_KIND_LOCOMOTIVE, "kind");
	CHECK_NEAR(v->mass_kg, 80000, 0, 1e-12, "80 t");
	CHECK_NEAR(v->adhesive_mass_kg, 80000, 0, 1e-12, "default adhesive mass 80 t x 4/4");
	CHECK(v->axles == 4 && v->driven_axles == 4, "axles");
	CHECK_NEAR(v->length_m, 18, 0, 1e-12, "18 m");
	CHECK_NEAR(v->max_speed_mps, 140 / 3.6, 0, 1e-12, "140 km/h = 140/3.6 m/s");
	CHECK_NEAR(v->rotating_mass_factor, 1.1, 0, 1e-12, "1.1");
	CHECK_NEAR(v->res.a_permille, 2, 0, 1e-12, "a 2 permille");
	CHECK_NEAR(v->res.c_permille_s2_per_m2, 3 * 0.036 * 0.036, 0, 1e-12,
		   "c 3 permille per (100 km/h)^2 = 3 x 0.036^2 per (m/s)^2 (1 m/s = 0.036 x 100 km/h)");
	CHECK_NEAR(v->starting_effort_N, 250e3, 0, 1e-12, "250 kN");
	CHECK_NEAR(v->power_W, 5e6, 0, 1e-12, "5 MW");
	CHECK(v->effort.n == 2, "two tractive-effort rows");
	if (v->effort.n == 2) {
		CHECK_NEAR(v->effort.x[1], 100 / 3.6, 0, 1e-12, "100 km/h = 100/3.6 m/s");
		CHECK_NEAR(v->effort.y[1], 180e3, 0, 1e-12, "180 kN");
	}
	CHECK_NEAR(v->efficiency, 1, 0, 0, "efficiency defaults to 1");
	CHECK(v->adhesion.model == TS_ADH_CK, "adhesion defaults to Curtius-Kniffler");
	CHECK(!v->diesel, "electric");
	CHECK_NEAR(v->brake_decel_mps2, 0.5, 0, 1e-12, "0.5 m/s2");
	/* 2 + 3 (140/100)^2 = 7.88 permille */
	CHECK_NEAR(w_permille(v, 140, 1), 7.88, 1e-9, 0, "w at 140 km/h = 2 + 3 x 1.4^2");
	ts_vehicle_free(v);
}

/* Every bad stock fixture fails with its file named first (the exact
 * messages are pinned by tests/golden/stock_*). */
static void test_fixtures_bad(void)
{
	DIR *d = opendir("tests/fixtures");
	CHECK(d != NULL, "cannot open tests/fixtures/");
	if (!d)
		return;
	int n = 0;
	struct dirent *de;
	while ((de = readdir(d))) {
		if (strncmp(de->d_name, "stock_", 6) || !strcmp(de->d_name, "stock_ok"))
			continue;
		n++;
		char path[512];
		snprintf(path, sizeof path, "tests/fixtures/%s/loco.yaml", de->d_name);
		struct ts_vehicle *v = (struct ts_vehicle *)1;
		struct ts_err e;
		ts_err_init(&e);
		enum ts_status st = ts_vehicle_load(path, &v, &e);
		int syntax = !strcmp(de->d_name, "stock_yaml_syntax") ||
			     !strcmp(de->d_name, "stock_binary");
		CHECK(st == (syntax ? TS_ERR_SYNTAX : TS_ERR_INPUT), "%s: status %d", path, st);
		CHECK(v == NULL, "%s: *out not NULL", path);
		CHECK(strncmp(e.msg, path, strlen(path)) == 0 && e.msg[strlen(path)] == ':',
		      "%s: message does not start with the file: %s", path, e.msg);
	}
	closedir(d);
	CHECK(n >= 16, "only %d bad stock fixtures", n); /* 16 when this was written */
}

/* --- resistance forms, each against a hand calculation --- */

#define WAGON_HEAD(id)                                                                   \
	"id: " id "\nname: Test " id "\nkind: wagon\naxles: 4\nlength: 15 m\n"             \
	"max_speed: 120 km/h\nrotating_mass_factor: 1.04\n"
#define TRACTION_TAIL                                                                    \
	"traction:\n  starting_effort: 100 kN\n  power: 1 MW\n  energy: diesel\n"          \
	"braking:\n  deceleration: 0.6 m/s2\n"

static void test_forms(void)
{
	struct ts_vehicle *v;

	/* el18 (seed 7.3): w = 2.2 + 3 (v/100)^2 = 2.2 + 3 x 1.4^2 = 8.08 permille at 140 km/h */
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_vehicle_load("rolling_stock/el18.yaml", &v, &e) == TS_OK, "%s", e.msg);
	if (v) {
		CHECK_NEAR(w_permille(v, 140, 1), 8.08, 1e-9, 0, "el18 at 140 km/h (seed 7.3)");
		CHECK_NEAR(w_permille(v, 0, 1), 2.2, 1e-9, 0, "el18 at rest: a = 2.2 (seed 7.3)");
		ts_vehicle_free(v);
	}

	/* specific with b, on a running mass of tare + load = 20 + 30 = 50 t:
	 * 2 + 1 (50/100) + 3 (50/100)^2 = 2 + 0.5 + 0.75 = 3.25 permille at 50 km/h */
	put("w_spec", WAGON_HEAD("w_spec") "mass: 20 t\nload: 30 t\n"
		      "resistance:\n  form: specific\n  a: 2 permille\n  b_per_100kmh: 1 permille\n"
		      "  c_per_100kmh2: 3 permille\n");
	if ((v = load_tmp("w_spec"))) {
		CHECK_NEAR(v->tare_mass_kg, 20000, 0, 1e-12, "tare 20 t");
		CHECK_NEAR(v->mass_kg, 50000, 0, 1e-12, "running 20 t + 30 t load");
		CHECK_NEAR(v->res.b_permille_s_per_m, 0.036, 0, 1e-12, "b 1 per 100 km/h = 0.036 per m/s");
		CHECK_NEAR(w_permille(v, 50, 1), 3.25, 1e-9, 0, "specific at 50 km/h");
		ts_vehicle_free(v);
	}

	/* strahl with a 15 km/h headwind, loaded_mass 90 t = 4 axles x 22.5 t (the limit
	 * exactly): 1.4 + 3.9 ((85 + 15)/100)^2 = 5.3 permille at 85 km/h;
	 * at rest 1.4 + 3.9 x 0.15^2 = 1.48775; in a tunnel of factor 2 at 85 km/h
	 * 1.4 + 2 x 3.9 (85/100)^2 = 1.4 + 5.6355 = 7.0355 (the factor takes the
	 * train's own speed, and there is no headwind in a tunnel) */
	put("w_strahl", WAGON_HEAD("w_strahl") "mass: 25 t\nloaded_mass: 90 t\nmax_axle_load: 22.5 t\n"
			"resistance:\n  form: strahl\n  a: 1.4 permille\n  c_per_100kmh2: 3.9 permille\n"
			"  headwind: 15 km/h\n");
	if ((v = load_tmp("w_strahl"))) {
		CHECK_NEAR(v->mass_kg, 90000, 0, 1e-12, "loaded_mass 90 t");
		CHECK_NEAR(v->res.headwind_mps, 15 / 3.6, 0, 1e-12, "headwind 15/3.6 m/s");
		CHECK_NEAR(w_permille(v, 85, 1), 5.3, 1e-9, 0, "strahl at 85 km/h, headwind 15");
		CHECK_NEAR(w_permille(v, 0, 1), 1.48775, 1e-9, 0, "strahl at rest, headwind 15");
		CHECK_NEAR(w_permille(v, 85, 2), 7.0355, 1e-9, 0, "strahl at 85 km/h, tunnel factor 2");
		ts_vehicle_free(v);
	}

	/* sauthoff: 1.9 + 0.25 (185/100) + 2.2 ((185 + 15)/100)^2
	 *         = 1.9 + 0.4625 + 8.8 = 11.1625 permille at 185 km/h (b takes v, not v + dv) */
	put("c_sauthoff", "id: c_sauthoff\nname: Test coach\nkind: coach\nmass: 40 t\naxles: 4\n"
			  "length: 26.4 m\nmax_speed: 200 km/h\nrotating_mass_factor: 1.06\n"
			  "resistance:\n  form: sauthoff\n  a: 1.9 permille\n  b_per_100kmh: 0.25 permille\n"
			  "  c_per_100kmh2: 2.2 permille\n  headwind: 15 km/h\n");
	if ((v = load_tmp("c_sauthoff"))) {
		CHECK_NEAR(w_permille(v, 185, 1), 11.1625, 1e-9, 0, "sauthoff at 185 km/h");
		ts_vehicle_free(v);
	}

	/* wende, mass-weighted: running 70 + 20 = 90 t on 6 axles, 4 driven, so the
	 * adhesive mass is 90 x 4/6 = 60 t and a = (3 x 60 + 1.5 x 30)/90 = 2.5;
	 * at 85 km/h with headwind 15: 2.5 + 2.6 x 1^2 = 5.1 permille */
	put("l_wende", "id: l_wende\nname: Test unit\nkind: multiple_unit\nmass: 70 t\nload: 20 t\n"
		       "axles: 6\ndriven_axles: 4\nlength: 40 m\nmax_speed: 120 km/h\n"
		       "rotating_mass_factor: 1.08\nresistance:\n  form: wende\n"
		       "  a_driven: 3 permille\n  a_carrying: 1.5 permille\n"
		       "  c_per_100kmh2: 2.6 permille\n  headwind: 15 km/h\n" TRACTION_TAIL);
	if ((v = load_tmp("l_wende"))) {
		CHECK_NEAR(v->adhesive_mass_kg, 60000, 0, 1e-12, "adhesive 90 t x 4/6");
		CHECK_NEAR(v->res.a_permille, 2.5, 0, 1e-12, "a = (3 x 60 + 1.5 x 30)/90");
		CHECK_NEAR(w_permille(v, 85, 1), 5.1, 1e-9, 0, "wende at 85 km/h");
		CHECK(v->diesel, "diesel");
		ts_vehicle_free(v);
	}
	/* the same with adhesive_mass 45 t of 90 t: a = (3 x 45 + 1.5 x 45)/90 = 2.25 */
	put("l_wende2", "id: l_wende2\nname: Test unit\nkind: locomotive\nmass: 90 t\n"
			"axles: 6\ndriven_axles: 4\nadhesive_mass: 45 t\nlength: 40 m\n"
			"max_speed: 120 km/h\nrotating_mass_factor: 1.08\nresistance:\n  form: wende\n"
			"  a_driven: 3 permille\n  a_carrying: 1.5 permille\n" TRACTION_TAIL);
	if ((v = load_tmp("l_wende2"))) {
		CHECK_NEAR(v->res.a_permille, 2.25, 0, 1e-12, "a = (3 x 45 + 1.5 x 45)/90");
		CHECK_NEAR(w_permille(v, 100, 1), 2.25, 1e-9, 0, "wende without c at 100 km/h");
		ts_vehicle_free(v);
	}

	/* davis, absolute: 2000 N + 20 N/(km/h) x 100 km/h + 0.5 N/(km/h)^2 x (100 km/h)^2
	 * = 2000 + 2000 + 5000 = 9000 N at 100 km/h, written in three unit sets;
	 * in SI b = 20 x 3.6 = 72 N s/m, c = 0.5 x 12.96 = 6.48 N s^2/m^2 */
	static const char *const davis[][2] = {
		{"w_davis", "  a: 2000 N\n  b: 20 N/(km/h)\n  c: 0.5 N/(km/h)^2\n"},
		{"w_davis_kn", "  a: 2 kN\n  b: 0.02 kN/(km/h)\n  c: 0.0005 kN/(km/h)^2\n"},
		{"w_davis_si", "  a: 2000 N\n  b: 72 N s/m\n  c: 6.48 N s2/m2\n"},
	};
	for (int i = 0; i < 3; i++) {
		char text[1024];
		snprintf(text, sizeof text,
			 "id: %s\nname: Test\nkind: wagon\naxles: 4\nlength: 15 m\n"
			 "max_speed: 120 km/h\nrotating_mass_factor: 1.04\nmass: 60 t\n"
			 "resistance:\n  form: davis\n%s",
			 davis[i][0], davis[i][1]);
		put(davis[i][0], text);
		if (!(v = load_tmp(davis[i][0])))
			continue;
		CHECK_NEAR(v->res.a_N, 2000, 0, 1e-12, davis[i][0]);
		CHECK_NEAR(v->res.b_Ns_per_m, 72, 0, 1e-12, davis[i][0]);
		CHECK_NEAR(v->res.c_Ns2_per_m2, 6.48, 0, 1e-12, davis[i][0]);
		CHECK_NEAR(w_newton(v, 100), 9000, 1e-6, 0, davis[i][0]);
		CHECK(v->res.a_permille == 0 && v->res.c_permille_s2_per_m2 == 0,
		      "%s: no per mille part", davis[i][0]);
		ts_vehicle_free(v);
	}
}

/* --- specific resistance as a force per mass (daN/t, kN/t, kg/t) and N/kN --- */

#define G_STD 9.80665 /* m/s2, standard gravity: trainsim --gravity 9.80665 */

static void test_per_mass(void)
{
	struct ts_vehicle *v;
	/* the w_spec wagon of test_forms in daN/t, on a running mass of 20 + 30 = 50 t:
	 * (2 + 1 (50/100) + 3 (50/100)^2) daN/t = 3.25 daN/t = 0.0325 N/kg, times
	 * 50 000 kg = 1625 N at 50 km/h, the same at any gravity (1 daN/t = 10 N per
	 * 1000 kg); in SI A = 0.02 x 50 000 = 1000 N, B = 0.01 x 0.036 x 50 000 =
	 * 18 N s/m, C = 0.03 x 0.036^2 x 50 000 = 1.944 N s^2/m^2 */
	put("w_dan", WAGON_HEAD("w_dan") "mass: 20 t\nload: 30 t\n"
		     "resistance:\n  form: specific\n  a: 2 daN/t\n  b_per_100kmh: 1 daN/t\n"
		     "  c_per_100kmh2: 3 daN/t\n");
	if ((v = load_tmp("w_dan"))) {
		CHECK_NEAR(v->res.a_N, 1000, 0, 1e-12, "A = 0.02 N/kg x 50 t");
		CHECK_NEAR(v->res.b_Ns_per_m, 18, 0, 1e-12, "B = 0.01 x 0.036 x 50 t");
		CHECK_NEAR(v->res.c_Ns2_per_m2, 1.944, 0, 1e-12, "C = 0.03 x 0.036^2 x 50 t");
		CHECK(v->res.a_permille == 0 && v->res.b_permille_s_per_m == 0 &&
			      v->res.c_permille_s2_per_m2 == 0,
		      "w_dan: no per mille part");
		CHECK_NEAR(force_N(v, 50, G, 1), 1625, 0, 1e-12, "3.25 daN/t x 50 t at g = 9.81");
		CHECK_NEAR(force_N(v, 50, G_STD, 1), 1625, 0, 1e-12,
			   "3.25 daN/t x 50 t at g = 9.80665");
		/* as per mille of the weight at g = 9.81: 1000 x 1625 / (50 000 x 9.81) */
		CHECK_NEAR(w_permille(v, 50, 1), 3.3129459735, 1e-9, 0,
			   "3.25 daN/t = 3.25 x 10/9.81 permille at g = 9.81");
		ts_vehicle_free(v);
	}
	/* N/kN is per mille: the same wagon in N/kN reads exactly as w_spec in
	 * permille, 3.25/1000 x 50 000 kg x 9.81 = 1594.125 N at 50 km/h */
	put("w_nkn", WAGON_HEAD("w_nkn") "mass: 20 t\nload: 30 t\n"
		     "resistance:\n  form: specific\n  a: 2 N/kN\n  b_per_100kmh: 1 N/kN\n"
		     "  c_per_100kmh2: 3 N/kN\n");
	if ((v = load_tmp("w_nkn"))) {
		CHECK_NEAR(v->res.a_permille, 2, 0, 0, "2 N/kN = 2 permille");
		CHECK_NEAR(v->res.b_permille_s_per_m, 0.036, 0, 1e-12, "1 N/kN per 100 km/h");
		CHECK_NEAR(v->res.c_permille_s2_per_m2, 3 * 0.036 * 0.036, 0, 1e-12,
			   "3 N/kN per (100 km/h)^2");
		CHECK(v->res.a_N == 0 && v->res.b_Ns_per_m == 0 && v->res.c_Ns2_per_m2 == 0,
		      "w_nkn: no absolute part");
		CHECK_NEAR(force_N(v, 50, G, 1), 1594.125, 0, 1e-12, "3.25 N/kN of 50 t x 9.81");
		ts_vehicle_free(v);
	}
	/* kilogram-force per tonne: 2 kg/t x 50 t = 2 x 9.80665 N x 50 = 980.665 N, which
	 * is 2 permille of the weight at standard gravity, 2/1000 x 50 000 x 9.80665 */
	put("w_kgt", WAGON_HEAD("w_kgt") "mass: 50 t\nresistance: {form: specific, a: 2 kg/t}\n");
	if ((v = load_tmp("w_kgt"))) {
		CHECK_NEAR(force_N(v, 80, G, 1), 980.665, 0, 1e-12, "2 kgf/t x 50 t");
		CHECK_NEAR(1000 * force_N(v, 80, G_STD, 1) / (50000 * G_STD), 2, 0, 1e-12,
			   "2 kg/t is 2 permille at standard gravity");
		ts_vehicle_free(v);
	}
	/* the w_strahl wagon in kN/t, loaded_mass 90 t, headwind 15 km/h:
	 * (0.014 + 0.039 ((85 + 15)/100)^2) kN/t = 0.053 kN/t x 90 t = 4770 N at 85 km/h;
	 * at rest (0.014 + 0.039 x 0.15^2) x 90 000 = 0.01487750 x 90 000 = 1338.975 N; in a
	 * tunnel of factor 2 at 85 km/h, no headwind and the factor on the own-speed drag,
	 * (0.014 + 2 x 0.039 x 0.85^2) x 90 000 = 0.070355 x 90 000 = 6331.95 N, as in per
	 * mille */
	put("w_knt", WAGON_HEAD("w_knt") "mass: 25 t\nloaded_mass: 90 t\n"
		     "resistance:\n  form: strahl\n  a: 0.014 kN/t\n  c_per_100kmh2: 0.039 kN/t\n"
		     "  headwind: 15 km/h\n");
	if ((v = load_tmp("w_knt"))) {
		for (int k = 0; k < 2; k++) {
			double g = k ? G_STD : G;
			CHECK_NEAR(force_N(v, 85, g, 1), 4770, 1e-9, 0, "strahl kN/t at 85 km/h");
			CHECK_NEAR(force_N(v, 0, g, 1), 1338.975, 1e-9, 0, "strahl kN/t at rest");
			CHECK_NEAR(force_N(v, 85, g, 2), 6331.95, 1e-9, 0, "strahl kN/t, tunnel 2");
		}
		ts_vehicle_free(v);
	}
	/* weight: empty: 2 daN/t on the tare of 20 t, not on the running 50 t:
	 * 0.02 N/kg x 20 000 kg = 400 N */
	put("w_empty", WAGON_HEAD("w_empty") "mass: 20 t\nload: 30 t\n"
		       "resistance: {form: specific, a: 2 daN/t, weight: empty}\n");
	if ((v = load_tmp("w_empty"))) {
		CHECK_NEAR(force_N(v, 60, G, 1), 400, 0, 1e-12, "2 daN/t on the empty 20 t");
		ts_vehicle_free(v);
	}
	/* wende with a_driven in daN/t and the rest in per mille (the l_wende unit):
	 * running 90 t, adhesive 60 t, carrying 30 t; at 85 km/h, headwind 15:
	 * 0.03 N/kg x 60 000 kg = 1800 N, plus g/1000 x 90 000 x (1.5 x 30/90 + 2.6 x 1^2)
	 * = 279 g: 1800 + 2736.99 = 4536.99 N at 9.81, 1800 + 2736.05535 at 9.80665 */
	put("l_wende_dan", "id: l_wende_dan\nname: Test unit\nkind: multiple_unit\nmass: 70 t\n"
			   "load: 20 t\naxles: 6\ndriven_axles: 4\nlength: 40 m\n"
			   "max_speed: 120 km/h\nrotating_mass_factor: 1.08\nresistance:\n"
			   "  form: wende\n  a_driven: 3 daN/t\n  a_carrying: 1.5 permille\n"
			   "  c_per_100kmh2: 2.6 permille\n  headwind: 15 km/h\n" TRACTION_TAIL);
	if ((v = load_tmp("l_wende_dan"))) {
		CHECK_NEAR(v->res.a_N, 1800, 0, 1e-12, "a_driven 0.03 N/kg x 60 t");
		CHECK_NEAR(v->res.a_permille, 0.5, 0, 1e-12, "a_carrying 1.5 x 30/90");
		CHECK_NEAR(force_N(v, 85, G, 1), 4536.99, 1e-9, 0, "wende mixed at 9.81");
		CHECK_NEAR(force_N(v, 85, G_STD, 1), 4536.05535, 1e-9, 0, "wende mixed at 9.80665");
		ts_vehicle_free(v);
	}
	/* a specific resistance is not a gradient or a ratio, and has its range */
	static const char *const bad[][3] = {
		{"r_pct", "resistance: {form: specific, a: 0.2 %}\n",
		 "9:33: a '0.2 %' is a ratio or a gradient, not a specific resistance (expected "
		 "permille, \xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"r_rise", "resistance: {form: specific, a: 1:500}\n",
		 "9:33: a '1:500' is a gradient, not a specific resistance (expected permille, "
		 "\xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"r_neg", "resistance: {form: strahl, a: 1 daN/t, c_per_100kmh2: -2 daN/t}\n",
		 "9:55: c_per_100kmh2 '-2 daN/t' must be zero or more"},
		{"r_big", "resistance: {form: wende, a_driven: 101 daN/t, a_carrying: 1 permille}\n",
		 "9:37: a_driven '101 daN/t' is out of range for a vehicle (expected 0 to 100 daN/t)"},
		{"r_list", "resistance: {form: specific, a: [2 daN/t]}\n",
		 "9:33: a is a list; expected a specific resistance (permille, \xe2\x80\xb0, N/kN, "
		 "daN/t, kN/t or kg/t)"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		char text[512], path[256], want[512];
		snprintf(text, sizeof text, WAGON_HEAD("%s") "mass: 20 t\n%s", bad[i][0], bad[i][0],
			 bad[i][1]);
		put(bad[i][0], text);
		snprintf(path, sizeof path, "%s/%s.yaml", tmpdir, bad[i][0]);
		snprintf(want, sizeof want, "%s:%s", path, bad[i][2]);
		struct ts_vehicle *w = (struct ts_vehicle *)1;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_vehicle_load(path, &w, &e) == TS_ERR_INPUT, "%s: status", bad[i][0]);
		CHECK(w == NULL, "%s: *out not NULL", bad[i][0]);
		CHECK_STR(e.msg, want, bad[i][0]);
		remove(path);
	}
	/* the stock directory as test_spec_errors lists it */
	static const char *const written[] = {"w_dan", "w_nkn", "w_kgt", "w_knt", "w_empty",
					      "l_wende_dan"};
	for (size_t i = 0; i < sizeof written / sizeof written[0]; i++) {
		char path[256];
		snprintf(path, sizeof path, "%s/%s.yaml", tmpdir, written[i]);
		remove(path);
	}
}

/* Vehicle rules beyond the golden cases, in files written here. */
static void test_rules(void)
{
	static const char *const cases[][3] = {
		{"r_both", WAGON_HEAD("r_both") "mass: 20 t\nload: 10 t\nloaded_mass: 30 t\n"
			   "resistance: {form: specific, a: 1 permille}\n",
		 "10:14: give either load or loaded_mass, not both"},
		{"r_axle", WAGON_HEAD("r_axle") "mass: 20 t\nloaded_mass: 80 t\nmax_axle_load: 18 t\n"
			   "resistance: {form: specific, a: 1 permille}\n",
		 "10:16: running mass 80.0 t exceeds 4 axles x 18 t = 72.0 t"},
		{"r_light", WAGON_HEAD("r_light") "mass: 20 t\nloaded_mass: 10 t\n"
			    "resistance: {form: specific, a: 1 permille}\n",
		 "9:14: loaded_mass '10 t' is less than the empty mass"},
		{"r_driven", WAGON_HEAD("r_driven") "mass: 20 t\ndriven_axles: 2\n"
			     "resistance: {form: specific, a: 1 permille}\n",
		 "9:15: a wagon has no driven axles (driven_axles applies to locomotives and "
		 "multiple units)"},
		{"r_traction", WAGON_HEAD("r_traction") "mass: 20 t\n"
			       "resistance: {form: specific, a: 1 permille}\n"
			       "traction: {starting_effort: 1 kN, power: 1 kW, energy: electric}\n",
		 "10:11: a wagon has no traction; traction applies to locomotives and multiple units"},
		{"r_form", WAGON_HEAD("r_form") "mass: 20 t\n"
			   "resistance: {form: strahl, a: 1 permille, b_per_100kmh: 1 permille}\n",
		 "9:43: resistance of form 'strahl' takes no 'b_per_100kmh' (expected one of: "
		 "form, a, c_per_100kmh2, headwind, weight)"},
		{"r_rmf", "id: r_rmf\nname: x\nkind: wagon\naxles: 4\nlength: 15 m\n"
			  "max_speed: 120 km/h\nrotating_mass_factor: 2\nmass: 20 t\n"
			  "resistance: {form: specific, a: 1 permille}\n",
		 "7:23: rotating_mass_factor 2 is out of range (expected 1.0 to 1.5)"},
		{"r_adh", "id: r_adh\nname: x\nkind: locomotive\nmass: 80 t\naxles: 4\ndriven_axles: 4\n"
			  "adhesive_mass: 90 t\nlength: 18 m\nmax_speed: 140 km/h\n"
			  "rotating_mass_factor: 1.1\nresistance: {form: specific, a: 2 permille}\n"
			  "traction: {starting_effort: 250 kN, power: 5 MW, energy: electric}\n"
			  "braking: {deceleration: 0.5 m/s2}\n",
		 "7:16: adhesive_mass '90 t' exceeds the vehicle's mass"},
		{"r_regen", "id: r_regen\nname: x\nkind: locomotive\nmass: 80 t\naxles: 4\n"
			    "driven_axles: 4\nlength: 18 m\nmax_speed: 140 km/h\n"
			    "rotating_mass_factor: 1.1\nresistance: {form: specific, a: 2 permille}\n"
			    "traction: {starting_effort: 250 kN, power: 5 MW, energy: diesel}\n"
			    "braking: {deceleration: 0.5 m/s2}\n"
			    "regenerative_braking: {force: 100 kN, power: 2 MW, efficiency: 0.8}\n",
		 "13:23: regenerative_braking applies to electric traction units"},
		{"r_nobrake", "id: r_nobrake\nname: x\nkind: locomotive\nmass: 80 t\naxles: 4\n"
			      "driven_axles: 4\nlength: 18 m\nmax_speed: 140 km/h\n"
			      "rotating_mass_factor: 1.1\nresistance: {form: specific, a: 2 permille}\n"
			      "traction: {starting_effort: 250 kN, power: 5 MW, energy: electric}\n",
		 "1:1: a locomotive needs braking (deceleration or force)"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		put(cases[i][0], cases[i][1]);
		char path[256], want[512];
		snprintf(path, sizeof path, "%s/%s.yaml", tmpdir, cases[i][0]);
		snprintf(want, sizeof want, "%s:%s", path, cases[i][2]);
		struct ts_vehicle *v = (struct ts_vehicle *)1;
		struct ts_err e;
		ts_err_init(&e);
		CHECK(ts_vehicle_load(path, &v, &e) == TS_ERR_INPUT, "%s: status", cases[i][0]);
		CHECK(v == NULL, "%s: *out not NULL", cases[i][0]);
		CHECK_STR(e.msg, want, cases[i][0]);
	}
}

/* --- consists --- */

static struct ts_train *build(struct ts_stock *s, const char *spec)
{
	struct ts_train *t = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_train_build(s, spec, &t, &e) == TS_OK, "'%s': %s", spec, e.msg);
	return t;
}

static void test_consists(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	struct ts_train *t;
	/* masses from rolling_stock/: el18 82.2 t (seed 7.3), wagon_4x18t 72 t
	 * loaded (seed 7.3: 4 axles x 18 t) */
	if ((t = build(s, "el18"))) {
		CHECK(t->ngroups == 1 && t->traction_units == 1, "el18: one group, one unit");
		CHECK_NEAR(t->mass_kg, 82200, 0, 1e-12, "el18 82.2 t");
		CHECK_NEAR(t->starting_effort_N, 275e3, 0, 1e-12, "el18 275 kN (seed 7.3)");
		struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
		struct ts_forces f;
		ts_phys_forces(t, &o, 140 / 3.6, 0, INFINITY, &f);
		CHECK_NEAR(f.w_train_permille, 8.08, 1e-9, 0, "el18 at 140 km/h: 2.2 + 3 x 1.4^2 (seed 7.3)");
		ts_train_free(t);
	}
	if ((t = build(s, "2*el18 + 17*wagon_4x18t"))) {
		CHECK(t->ngroups == 2, "two groups");
		if (t->ngroups == 2) {
			CHECK_STR(t->groups[0].v->id, "el18", "front group");
			CHECK(t->groups[0].count == 2 && t->groups[1].count == 17, "counts 2 and 17");
		}
		CHECK_STR(t->spec, "2*el18 + 17*wagon_4x18t", "spec kept");
		CHECK_NEAR(t->mass_kg, 1388.4e3, 0, 1e-12, "2 x 82.2 + 17 x 72 = 1388.4 t");
		CHECK_NEAR(t->adhesive_mass_kg, 164.4e3, 0, 1e-12, "2 x 82.2 t on driven axles");
		CHECK_NEAR(t->starting_effort_N, 550e3, 0, 1e-12, "2 x 275 kN");
		CHECK(t->traction_units == 2, "two traction units");
		/* el18.yaml 18.5 m, 1.09, 200 km/h; wagon_4x18t.yaml 15 m, 22 t tare,
		 * 1.0982 on the tare, 120 km/h.  The factor is on the tare: a wagon is
		 * 72 + 0.0982 x 22 = 74.1604 t (1.03 on the loaded 72 t, as before) */
		CHECK_NEAR(t->length_m, 292, 0, 1e-12, "2 x 18.5 + 17 x 15 = 292 m");
		CHECK_NEAR(t->eff_mass_kg, 1439.9228e3, 0, 1e-12,
			   "2 x 82.2 x 1.09 + 17 x (72 + 0.0982 x 22) = 179.196 + 1260.7268 t");
		CHECK_NEAR(t->max_speed_mps, 120 / 3.6, 0, 1e-12, "the slowest vehicle: 120 km/h");
		CHECK_NEAR(t->brake_decel_mps2, 0.5, 0, 1e-12, "el18 0.5 m/s2; the wagon states none");
		ts_train_free(t);
	}
	/* the rotating-mass factor on the tare (tests/data/trains/loaded_wagons.yaml):
	 * el18 82.2 x 1.09 = 89.598 t, each wagon 20 t + 60 t load with 1.1 on its
	 * tare 80 + 0.1 x 20 = 82 t (not 1.1 x 80 = 88 t): 89.598 + 2 x 82 = 253.598 t */
	if ((t = build(s, "tests/data/trains/loaded_wagons.yaml"))) {
		CHECK_NEAR(t->mass_kg, 242.2e3, 0, 1e-12, "82.2 + 2 x 80 t");
		CHECK_NEAR(t->eff_mass_kg, 253.598e3, 0, 1e-12,
			   "82.2 x 1.09 + 2 x (80 + 0.1 x 20) t: the factor on the tare");
		ts_train_free(t);
	}
	/* a trailing mass: 980 t of 72 t wagons is 980/72 = 13.6111 wagons */
	if ((t = build(s, "el18 + 980t*wagon_4x18t"))) {
		CHECK(t->ngroups == 2, "two groups");
		if (t->ngroups == 2)
			CHECK_NEAR(t->groups[1].count, 980.0 / 72, 0, 1e-12, "980/72 wagons");
		CHECK_NEAR(t->mass_kg, 1062.2e3, 0, 1e-12, "82.2 + 980 t");
		ts_train_free(t);
	}
	/* spaces anywhere between the parts (seed 1(c)(iii): two EL 18 and 980 t) */
	if ((t = build(s, "  2 * el18 +980 t*  wagon_4x18t  "))) {
		CHECK(t->ngroups == 2, "two groups");
		CHECK_NEAR(t->mass_kg, 1144.4e3, 0, 1e-12, "2 x 82.2 + 980 t");
		ts_train_free(t);
	}
	if ((t = build(s, "el18+wagon_4x18t"))) {
		CHECK_NEAR(t->mass_kg, 154.2e3, 0, 1e-12, "no spaces: 82.2 + 72 t");
		ts_train_free(t);
	}
	/* seed 7.3 worked example: M_wag,max = (150000/9.81 - (8.08 + 6) x 82.2)/(5 + 6)
	 * = (15290.5199 - 1157.376)/11 = 1284.83126 t; at 140 km/h on 6 permille the
	 * train's resistance is then the 150 kN available (1e-5 t of rounding: 1 N) */
	if ((t = build(s, "el18 + 1284.83126t*wagon_4x18t"))) {
		struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
		struct ts_forces f;
		ts_phys_forces(t, &o, 140 / 3.6, 6, INFINITY, &f);
		CHECK_NEAR(f.resistance_N, 150e3, 2, 0, "seed 7.3: resistance = F_avail = 150 kN");
		ts_train_free(t);
	}
	ts_stock_free(s);
}

struct spec_err {
	const char *spec;
	const char *msg;
};

static const struct spec_err spec_errors[] = {
	{"el81", "--train:1:1: unknown vehicle 'el81' (did you mean 'el18'?)"},
	{"2*el18 + 17*wagon_4x81t",
	 "--train:1:13: unknown vehicle 'wagon_4x81t' (did you mean 'wagon_4x18t'?)"},
	{"", "--train:1:1: train spec is empty (expected vehicle ids joined by '+', such as "
	     "'el18 + 17*wagon_4x18t')"},
	{"   ", "--train:1:1: train spec is empty (expected vehicle ids joined by '+', such as "
		"'el18 + 17*wagon_4x18t')"},
	{"el18 +", "--train:1:7: expected a vehicle id at the end of the spec"},
	{"+el18", "--train:1:1: expected a vehicle id before '+'"},
	{"el18 ++ el18", "--train:1:7: expected a vehicle id before '+'"},
	{"el18 el18", "--train:1:6: expected '+' or the end after 'el18'"},
	{"0*el18", "--train:1:1: count '0' is out of range (expected 1 to 100000)"},
	{"el18 + 100001*wagon_4x18t",
	 "--train:1:8: count '100001' is out of range (expected 1 to 100000)"},
	{"*el18", "--train:1:1: expected a count or a mass before '*'"},
	{"2*", "--train:1:3: expected a vehicle id at the end of the spec"},
	{"x*el18", "--train:1:1: 'x' before '*' is neither a whole count nor a mass such as 980t"},
	{"el18 + 1.5*wagon_4x18t",
	 "--train:1:8: '1.5' before '*' is neither a whole count nor a mass such as 980t"},
	{"el18 + 980kN*wagon_4x18t",
	 "--train:1:8: '980kN' before '*' is neither a whole count nor a mass such as 980t"},
	{"el18 + 0t*wagon_4x18t", "--train:1:8: mass '0t' must be greater than zero"},
	{"el18 + -5t*wagon_4x18t", "--train:1:8: mass '-5t' must be greater than zero"},
	{"wagon_4x18t", "--train:1:1: the train has no locomotive or multiple unit"},
	/* a term with a '/' is a path, never an id looked up in the stock */
	{"el18 + ../el18", "--train:1:8: cannot open '../el18': No such file or directory"},
};

static void test_spec_errors(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	for (size_t i = 0; i < sizeof spec_errors / sizeof spec_errors[0]; i++) {
		struct ts_train *t = (struct ts_train *)1;
		struct ts_err e;
		ts_err_init(&e);
		enum ts_status st = ts_train_build(s, spec_errors[i].spec, &t, &e);
		CHECK(st == TS_ERR_INPUT, "'%s': status %d", spec_errors[i].spec, st);
		CHECK(t == NULL, "'%s': *out not NULL", spec_errors[i].spec);
		CHECK_STR(e.msg, spec_errors[i].msg, spec_errors[i].spec);
	}
	ts_stock_free(s);

	/* nothing close: the message lists what there is (the temporary stock) */
	s = ts_stock_open(tmpdir);
	struct ts_train *t;
	struct ts_err e;
	char want[1024];
	ts_err_init(&e);
	CHECK(ts_train_build(s, "zzzzzz", &t, &e) == TS_ERR_INPUT, "zzzzzz found");
	snprintf(want, sizeof want,
		 "--train:1:1: unknown vehicle 'zzzzzz': no %s/zzzzzz.yaml (expected one of: "
		 "c_sauthoff, l_wende, l_wende2, r_adh, r_axle, r_both, r_driven, r_form, r_light, "
		 "r_nobrake, r_regen, r_rmf, r_traction, w_davis, w_davis_kn, w_davis_si, w_spec, "
		 "w_strahl)", tmpdir);
	CHECK_STR(e.msg, want, "unknown vehicle, no candidate");
	ts_stock_free(s);

	s = ts_stock_open("tests/fixtures/no_such_dir");
	ts_err_init(&e);
	CHECK(ts_train_build(s, "el18", &t, &e) == TS_ERR_INPUT, "el18 found");
	CHECK_STR(e.msg, "--train:1:1: unknown vehicle 'el18': no tests/fixtures/no_such_dir/el18.yaml "
			 "(tests/fixtures/no_such_dir holds no vehicle files ID.yaml)", "no stock");
	ts_stock_free(s);

	/* a bad vehicle file keeps its own place, not the spec's */
	s = ts_stock_open("tests/fixtures/stock_no_unit");
	ts_err_init(&e);
	CHECK(ts_train_build(s, "loco", &t, &e) == TS_ERR_INPUT, "bad loco accepted");
	CHECK_STR(e.msg, "tests/fixtures/stock_no_unit/loco.yaml:6:7: mass '80' has no unit "
			 "(expected t or kg)", "vehicle error through a spec");
	ts_stock_free(s);

	/* a spec longer than the train's copy of it (511 characters) */
	char lng[600];
	memset(lng, 'a', 599);
	lng[599] = '\0';
	s = ts_stock_open("rolling_stock");
	ts_err_init(&e);
	CHECK(ts_train_build(s, lng, &t, &e) == TS_ERR_INPUT, "long spec accepted");
	CHECK_STR(e.msg, "--train:1:1: train spec is longer than 511 characters", "long spec");
	ts_stock_free(s);
}

/* --- the search path, file terms, a train on a base train --- */

#define SP "tests/fixtures/search_path"

static const struct ts_vehicle *find(struct ts_stock *s, const char *id)
{
	const struct ts_vehicle *v = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_stock_find(s, id, &v, &e) == TS_OK && v, "find '%s': %s", id, e.msg);
	return v;
}

static void want_find_error(struct ts_stock *s, const char *id, const char *msg)
{
	const struct ts_vehicle *v = (const struct ts_vehicle *)1;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_stock_find(s, id, &v, &e) == TS_ERR_INPUT && v == NULL, "'%s' found", id);
	CHECK_STR(e.msg, msg, id);
}

static void test_search_path(void)
{
	/* first/ and second/ both hold wagon_4x18t, loaded to 60 t and to 50 t
	 * (their files); the first directory that holds it wins */
	const char *order[] = {SP "/first", SP "/second", "rolling_stock"};
	struct ts_stock *s = ts_stock_open_path(order, 3);
	const struct ts_vehicle *v;
	if ((v = find(s, "wagon_4x18t"))) {
		CHECK_NEAR(v->mass_kg, 60e3, 0, 1e-12, "first/wagon_4x18t.yaml: loaded_mass 60 t");
		CHECK_STR(v->file, SP "/first/wagon_4x18t.yaml", "the file of the first directory");
	}
	/* only second/ holds heavy_wagon, only rolling_stock/ el18 */
	if ((v = find(s, "heavy_wagon")))
		CHECK_STR(v->file, SP "/second/heavy_wagon.yaml", "heavy_wagon from second/");
	if ((v = find(s, "el18")))
		CHECK_STR(v->file, "rolling_stock/el18.yaml", "el18 from rolling_stock/");
	struct ts_train *t;
	if ((t = build(s, "el18 + heavy_wagon + 2*wagon_4x18t"))) {
		CHECK_NEAR(t->mass_kg, 292.2e3, 0, 1e-12, "82.2 + 90 + 2 x 60 = 292.2 t");
		ts_train_free(t);
	}
	ts_stock_free(s);

	const char *reverse[] = {SP "/second", SP "/first"};
	s = ts_stock_open_path(reverse, 2);
	if ((v = find(s, "wagon_4x18t")))
		CHECK_NEAR(v->mass_kg, 50e3, 0, 1e-12, "second/ first: loaded_mass 50 t");
	/* every id once over both directories, sorted */
	char **ids;
	size_t n = ts_stock_ids(s, &ids);
	CHECK(n == 2 && !strcmp(ids[0], "heavy_wagon") && !strcmp(ids[1], "wagon_4x18t"),
	      "ids over two directories: %zu", n);
	for (size_t i = 0; i < n; i++)
		free(ids[i]);
	free(ids);
	/* did-you-mean and the list over every directory, naming them */
	want_find_error(s, "heavy_wagn",
			"unknown vehicle 'heavy_wagn': no heavy_wagn.yaml in " SP "/second or " SP
			"/first (did you mean 'heavy_wagon'?)");
	want_find_error(s, "zzzzzz",
			"unknown vehicle 'zzzzzz': no zzzzzz.yaml in " SP "/second or " SP
			"/first (expected one of: heavy_wagon, wagon_4x18t)");
	ts_stock_free(s);

	/* a trailing '/' and a directory named twice: two directories */
	const char *twice[] = {SP "/first/", SP "/first", SP "/second"};
	s = ts_stock_open_path(twice, 3);
	const char *const *dirs;
	n = ts_stock_dirs(s, &dirs);
	CHECK(n == 2 && !strcmp(dirs[0], SP "/first") && !strcmp(dirs[1], SP "/second"),
	      "search path of %zu", n);
	if ((v = find(s, "wagon_4x18t")))
		CHECK_STR(v->file, SP "/first/wagon_4x18t.yaml", "no doubled '/'");
	ts_stock_free(s);

	const char *none[] = {"tests/fixtures/no_such_dir", "tests/fixtures/no_such_dir_2"};
	s = ts_stock_open_path(none, 2);
	want_find_error(s, "el18",
			"unknown vehicle 'el18': no el18.yaml in tests/fixtures/no_such_dir or "
			"tests/fixtures/no_such_dir_2 (none of them holds vehicle files ID.yaml)");
	ts_stock_free(s);
	s = ts_stock_open_path(NULL, 0);
	want_find_error(s, "el18", "unknown vehicle 'el18' (the stock has no directory to look "
				   "in; expected the path of a vehicle file)");
	/* with no directory, a path still finds its file */
	if ((v = find(s, "rolling_stock/el18.yaml")))
		CHECK_NEAR(v->mass_kg, 82.2e3, 0, 1e-12, "el18 by its path: 82.2 t");
	want_find_error(s, "trains/demo_freight.yaml",
			"'trains/demo_freight.yaml' is a train file, not a vehicle");
	ts_stock_free(s);
}

static void test_file_terms(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	struct ts_train *t, *t2;
	/* stock_ok/loco.yaml: 80 t, 18 m; ten wagon_4x18t 72 t, 15 m */
	if ((t = build(s, "./tests/fixtures/stock_ok/loco.yaml + 10*wagon_4x18t"))) {
		CHECK(t->ngroups == 2 && t->traction_units == 1, "two groups, one unit");
		CHECK_NEAR(t->mass_kg, 800e3, 0, 1e-12, "80 + 10 x 72 = 800 t");
		CHECK_NEAR(t->length_m, 168, 0, 1e-12, "18 + 10 x 15 = 168 m");
		CHECK_STR(t->groups[0].v->file, "./tests/fixtures/stock_ok/loco.yaml", "the loco's file");
		CHECK_STR(t->groups[0].v->id, "loco", "its id");
		/* the file is read once: another spelling of its path, another
		 * spec, a lookup: the same vehicle, owned by the stock */
		if ((t2 = build(s, "2*tests/fixtures/stock_ok/loco.yaml"))) {
			CHECK(t2->groups[0].v == t->groups[0].v, "one vehicle for one file");
			CHECK_NEAR(t2->mass_kg, 160e3, 0, 1e-12, "2 x 80 t");
			ts_train_free(t2);
		}
		CHECK(find(s, "tests/fixtures/stock_ok/../stock_ok/loco.yaml") == t->groups[0].v,
		      "ts_stock_find by path: the same vehicle");
		ts_train_free(t);
	}
	/* a file that the stock also finds by its id is one vehicle */
	if ((t = build(s, "el18 + rolling_stock/el18.yaml"))) {
		CHECK(t->groups[0].v == t->groups[1].v, "el18 by id and by path");
		CHECK(t->traction_units == 2, "two EL 18");
		ts_train_free(t);
	}
	/* a trailing mass before a file: 980 t of 72 t wagons, 980/72 of them */
	if ((t = build(s, "el18 + 980t*./rolling_stock/wagon_4x18t.yaml"))) {
		CHECK(t->ngroups == 2, "two groups");
		if (t->ngroups == 2)
			CHECK_NEAR(t->groups[1].count, 980.0 / 72, 0, 1e-12, "980/72 wagons");
		ts_train_free(t);
	}
	/* the whole spec one vehicle file: a train of one vehicle */
	if ((t = build(s, "tests/fixtures/stock_ok/loco.yaml"))) {
		CHECK(t->ngroups == 1 && t->groups[0].count == 1, "one vehicle");
		CHECK_NEAR(t->mass_kg, 80e3, 0, 1e-12, "80 t");
		CHECK_STR(t->spec, "tests/fixtures/stock_ok/loco.yaml", "the path as the spec");
		ts_train_free(t);
	}
	/* a train file as a term: its consist (el18 + 10 wagons) stands there */
	if ((t = build(s, "trains/demo_freight.yaml + 5*wagon_4x18t"))) {
		CHECK(t->ngroups == 3, "el18, 10 wagons, 5 wagons: %zu groups", t->ngroups);
		if (t->ngroups == 3)
			CHECK(t->groups[0].count == 1 && t->groups[1].count == 10 &&
				      t->groups[2].count == 5, "counts 1, 10, 5");
		CHECK_NEAR(t->mass_kg, 1162.2e3, 0, 1e-12, "82.2 + 15 x 72 = 1162.2 t");
		ts_train_free(t);
	}
	/* a train file with its own vehicle (el18_suspension, 82.2 t), as a term */
	if ((t = build(s, "trains/el18_suspension.yaml + 2*wagon_4x18t"))) {
		CHECK_STR(t->groups[0].v->id, "el18_suspension", "the train file's own vehicle");
		CHECK_STR(t->groups[0].v->file, "trains/el18_suspension.yaml", "defined there");
		CHECK(t->nown == 0, "owned by the stock, not by this train");
		CHECK_NEAR(t->mass_kg, 946.2e3, 0, 1e-12, "82.2 + 12 x 72 = 946.2 t");
		ts_train_free(t);
	}
	/* paths in a train file's consist are relative to the train file:
	 * el18 + 2 x the 60 t wagon of search_path/first */
	if ((t = build(s, SP "/trains/relative.yaml"))) {
		CHECK_NEAR(t->mass_kg, 202.2e3, 0, 1e-12, "82.2 + 2 x 60 = 202.2 t");
		if (t->ngroups == 2)
			CHECK_STR(t->groups[1].v->file, SP "/trains/../first/wagon_4x18t.yaml",
				  "joined to the train file's directory");
		ts_train_free(t);
	}
	ts_stock_free(s);
}

static const struct spec_err file_term_errors[] = {
	{"el18 + ./tests/fixtures/no_such.yaml",
	 "--train:1:8: cannot open './tests/fixtures/no_such.yaml': No such file or directory"},
	{"2*trains/demo_freight.yaml",
	 "--train:1:1: '2' before the train file 'trains/demo_freight.yaml': a train file takes no "
	 "count or mass (expected the file alone; its consist stands there as it is)"},
	{"el18 + 100 t * trains/demo_freight.yaml",
	 "--train:1:8: '100 t' before the train file 'trains/demo_freight.yaml': a train file takes "
	 "no count or mass (expected the file alone; its consist stands there as it is)"},
	/* a vehicle file's own error keeps its place */
	{"el18 + tests/fixtures/stock_no_unit/loco.yaml",
	 "tests/fixtures/stock_no_unit/loco.yaml:6:7: mass '80' has no unit (expected t or kg)"},
	{"el18 + " SP "/trains/self.yaml",
	 SP "/trains/self.yaml:3:18: train files are named within one another more than 8 deep at '"
	 SP "/trains/self.yaml' (does a train file name itself?)"},
	{"el18 + rolling_stock/wagon_4x18t.yaml + " SP "/first/wagon_4x18t.yaml",
	 "--train:1:41: vehicle 'wagon_4x18t' from " SP "/first/wagon_4x18t.yaml is not the "
	 "'wagon_4x18t' from rolling_stock/wagon_4x18t.yaml earlier in the train (expected each "
	 "id to name one vehicle in a train)"},
	{"rolling_stock/wagon_4x18t.yaml", "--train:1:1: the train has no locomotive or multiple unit"},
	{"el18 + rolling_stock/", "--train:1:8: 'rolling_stock/' is not a regular file (a directory; "
				  "expected a vehicle or train file)"},
	{"tests/data/railtoolkit/simple_path.yaml + el18",
	 "tests/data/railtoolkit/simple_path.yaml:1:1: this is a railtoolkit running path, not a "
	 "train or a vehicle (expected a trainsim vehicle or train file, or railtoolkit or OSRD "
	 "rolling stock)"},
};

static void test_file_term_errors(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	for (size_t i = 0; i < sizeof file_term_errors / sizeof file_term_errors[0]; i++) {
		const struct spec_err *c = &file_term_errors[i];
		struct ts_train *t = (struct ts_train *)1;
		struct ts_err e;
		ts_err_init(&e);
		enum ts_status st = ts_train_build(s, c->spec, &t, &e);
		CHECK(st == TS_ERR_INPUT && t == NULL, "'%s': status %d", c->spec, st);
		CHECK_STR(e.msg, c->msg, c->spec);
	}
	ts_stock_free(s);
}

/* ts_train_with_load against the same train built from a spec */
static void test_with_load(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	struct ts_train *base = build(s, "el18"), *spec = build(s, "el18 + 980t*wagon_4x18t"), *t = NULL;
	const struct ts_vehicle *w = find(s, "wagon_4x18t");
	struct ts_err e;
	ts_err_init(&e);
	if (!base || !spec || !w)
		goto done;
	/* 980 t of 72 t wagons: 980/72 = 13.6111 of them */
	CHECK(ts_train_with_load(base, w, 980.0 / 72, &t, &e) == TS_OK, "%s", e.msg);
	if (t) {
		CHECK_NEAR(t->mass_kg, 1062.2e3, 0, 1e-12, "82.2 + 980 = 1062.2 t");
		/* the wagon's factor 1.0982 on its 22 t tare: 72 + 0.0982 x 22 = 74.1604 t */
		CHECK_NEAR(t->eff_mass_kg, (89.598 + 980.0 / 72 * 74.1604) * 1e3, 0, 1e-12,
			   "82.2 x 1.09 + 13.611 x 74.1604 = 89.598 + 1009.4055 t");
		CHECK_NEAR(t->length_m, 18.5 + 980.0 / 72 * 15, 0, 1e-12, "18.5 + 13.611 x 15 m");
		CHECK_NEAR(t->mass_kg, spec->mass_kg, 0, 1e-12, "mass as the spec's");
		CHECK_NEAR(t->eff_mass_kg, spec->eff_mass_kg, 0, 1e-12, "effective mass as the spec's");
		CHECK_NEAR(t->length_m, spec->length_m, 0, 1e-12, "length as the spec's");
		CHECK_NEAR(t->adhesive_mass_kg, 82.2e3, 0, 1e-12, "adhesive mass: the EL 18's");
		CHECK(t->traction_units == 1 && t->ngroups == 2, "one unit, two groups");
		CHECK(t->groups[0].v == base->groups[0].v && t->nown == 0, "borrows the base's vehicle");
		CHECK_STR(t->spec, "el18 + 980t*wagon_4x18t", "a spec that builds it");
		ts_train_free(t);
		t = NULL;
	}
	/* no load: a copy of the base */
	CHECK(ts_train_with_load(base, w, 0, &t, &e) == TS_OK && t && t->ngroups == 1, "%s", e.msg);
	if (t)
		CHECK_NEAR(t->mass_kg, 82.2e3, 0, 1e-12, "the EL 18 alone");
	ts_train_free(t);
	t = NULL;
	/* a base with its own vehicles: el18_suspension (82.2 t, 1.09) and 10
	 * wagons, and 5 wagons more */
	struct ts_train *own = build(s, "trains/el18_suspension.yaml");
	if (own) {
		CHECK(ts_train_with_load(own, w, 5, &t, &e) == TS_OK, "%s", e.msg);
		if (t) {
			CHECK(t->groups[0].v == own->own[0], "the base's own vehicle, borrowed");
			CHECK_NEAR(t->mass_kg, 1162.2e3, 0, 1e-12, "82.2 + 15 x 72 = 1162.2 t");
			CHECK_NEAR(t->eff_mass_kg, (89.598 + 15 * 74.1604) * 1e3, 0, 1e-12,
				   "89.598 + 15 x (72 + 0.0982 x 22) = 89.598 + 1112.406 t");
		}
		ts_train_free(t);
		t = NULL;
		ts_train_free(own);
	}
	/* refused: a count out of range, another vehicle with the wagon's id */
	ts_err_init(&e);
	CHECK(ts_train_with_load(base, w, -1, &t, &e) == TS_ERR_INPUT && !t, "-1 wagons");
	CHECK_STR(e.msg, "a load of -1 vehicles of 'wagon_4x18t' is out of range (expected 0 to "
			 "1000000)", "negative count");
	ts_err_init(&e);
	CHECK(ts_train_with_load(base, w, NAN, &t, &e) == TS_ERR_INPUT && !t, "NaN wagons");
	const char *first[] = {SP "/first"};
	struct ts_stock *s1 = ts_stock_open_path(first, 1);
	const struct ts_vehicle *w1 = find(s1, "wagon_4x18t");
	struct ts_train *spec10 = build(s, "el18 + 10*wagon_4x18t");
	if (w1 && spec10) {
		ts_err_init(&e);
		CHECK(ts_train_with_load(spec10, w1, 1, &t, &e) == TS_ERR_INPUT && !t, "two ids");
		CHECK_STR(e.msg, "vehicle 'wagon_4x18t' from " SP "/first/wagon_4x18t.yaml is not the "
				 "'wagon_4x18t' from rolling_stock/wagon_4x18t.yaml in train 'el18 + "
				 "10*wagon_4x18t' (expected each id to name one vehicle in a train)",
			  "one id, two vehicles");
	}
	ts_train_free(spec10);
	ts_stock_free(s1);
	/* a base spec of 505 characters (el18 and spaces) leaves no room */
	char lng[506];
	memset(lng, ' ', 505);
	memcpy(lng, "el18", 4);
	lng[505] = '\0';
	struct ts_train *lb = build(s, lng);
	if (lb) {
		ts_err_init(&e);
		CHECK(ts_train_with_load(lb, w, 1, &t, &e) == TS_ERR_INPUT && !t, "long spec");
		CHECK(strstr(e.msg, "would have a spec longer than 511 characters") != NULL, "%s", e.msg);
		ts_train_free(lb);
	}
done:
	ts_train_free(base);
	ts_train_free(spec);
	ts_stock_free(s);
}

/* Inputs that are not regular files, and the places of errors in specs
 * written in files */
static void test_inputs(void)
{
	struct ts_err e;
	const struct ts_vehicle *v;
	/* an adhesion table row takes the range of a constant mu, 0 < mu <= 1 */
	struct ts_vehicle *tv = (struct ts_vehicle *)1;
	ts_err_init(&e);
	CHECK(ts_vehicle_load("tests/fixtures/stock_adhesion_table_range/loco.yaml", &tv, &e) ==
		      TS_ERR_INPUT && tv == NULL, "mu = 5 in a table accepted");
	CHECK_STR(e.msg, "tests/fixtures/stock_adhesion_table_range/loco.yaml:27:16: adhesion "
			 "coefficient 5 is out of range (expected 0 < mu <= 1)", "table mu range");

	/* a FIFO in a stock directory: another id and the list of ids never open
	 * it (open(2) would wait for a writer); its own id is refused */
	char dir[128], fifo[160];
	snprintf(dir, sizeof dir, "%s/fifo_stock", tmpdir);
	snprintf(fifo, sizeof fifo, "%s/ghost.yaml", dir);
	CHECK(mkdir(dir, 0700) == 0 && mkfifo(fifo, 0600) == 0, "mkfifo %s", fifo);
	const char *dirs[] = {dir, "rolling_stock"};
	struct ts_stock *s = ts_stock_open_path(dirs, 2);
	ts_err_init(&e);
	CHECK(s && ts_stock_find(s, "el18", &v, &e) == TS_OK, "el18 beside a FIFO: %s", e.msg);
	char **ids = NULL;
	size_t n = s ? ts_stock_ids(s, &ids) : 0;
	int ghost = 0;
	for (size_t i = 0; i < n; i++) {
		ghost |= !strcmp(ids[i], "ghost");
		free(ids[i]);
	}
	CHECK(ghost, "the FIFO's id listed by its name");
	free(ids);
	char want[512];
	ts_err_init(&e);
	CHECK(s && ts_stock_find(s, "ghost", &v, &e) == TS_ERR_INPUT && v == NULL, "a FIFO read");
	snprintf(want, sizeof want, "'%s' is not a regular file (a FIFO; expected a vehicle or "
		 "train file)", fifo);
	CHECK_STR(e.msg, want, "a FIFO by its id");
	struct ts_train *t;
	ts_err_init(&e);
	CHECK(s && ts_train_build(s, "el18 + ghost", &t, &e) == TS_ERR_INPUT, "ghost in a spec");
	snprintf(want, sizeof want, "--train:1:8: '%s' is not a regular file (a FIFO; expected a "
		 "vehicle or train file)", fifo);
	CHECK_STR(e.msg, want, "a FIFO in a spec, placed at its term");
	ts_stock_free(s);
	remove(fifo);
	rmdir(dir);

	/* an empty directory name is the working directory, not the root */
	const char *empty = "";
	s = ts_stock_open_path(&empty, 1);
	const char *const *got;
	CHECK(s && ts_stock_dirs(s, &got) == 1 && !strcmp(got[0], "."), "'' is '.'");
	ts_stock_free(s);

	/* a spec written in a file is placed there: column 9 + offset 11 */
	s = ts_stock_open("rolling_stock");
	ts_err_init(&e);
	CHECK(ts_train_build_at(s, "db_425 + 2*", "tt.yaml", 3, 9, &t, &e) == TS_ERR_INPUT &&
		      t == NULL, "a bad spec built");
	CHECK_STR(e.msg, "tt.yaml:3:20: expected a vehicle id at the end of the spec",
		  "a spec placed in its file");
	ts_err_init(&e);
	CHECK(ts_train_build_at(s, "el18 + elx8", "tt.yaml", 2, 8, &t, &e) == TS_ERR_INPUT,
	      "elx8 found");
	CHECK_STR(e.msg, "tt.yaml:2:15: unknown vehicle 'elx8' (did you mean 'el18'?)",
		  "an unknown id placed in its file");
	ts_stock_free(s);
}

/* ts_train_find: the group of a vehicle and the length ahead of it.  The
 * lengths are the shipped files': el18 18.5 m, seed_coach 26.4 m. */
static void test_find(void)
{
	struct ts_stock *s = ts_stock_open("rolling_stock");
	struct ts_train *t = s ? build(s, "el18 + 2*seed_coach + wagon_4x18t") : NULL;
	if (!t) {
		CHECK(0, "no train to look in");
		ts_stock_free(s);
		return;
	}
	size_t g = 99;
	double ahead = -1;
	CHECK(ts_train_find(t, "seed_coach", &g, &ahead) == 1 && g == 1, "seed_coach: group %zu", g);
	CHECK_NEAR(ahead, 18.5, 0, 0, "ahead of seed_coach: the el18 alone");
	CHECK(ts_train_find(t, "wagon_4x18t", &g, &ahead) == 1 && g == 2, "wagon: group %zu", g);
	CHECK_NEAR(ahead, 18.5 + 2 * 26.4, 1e-12, 0, "ahead of the wagon: el18 + 2 x 26.4 m");
	CHECK(ts_train_find(t, NULL, &g, NULL) == 1 && g == 1,
	      "the first with a suspension block is seed_coach: group %zu", g);
	CHECK(ts_train_find(t, "el18", &g, &ahead) == 1 && g == 0 && ahead == 0,
	      "el18: group %zu, %g m ahead", g, ahead);
	g = 99;
	CHECK(ts_train_find(t, "db_425", &g, &ahead) == 0 && g == 99, "db_425 is not in the train");
	ts_train_free(t);
	t = build(s, "el18");
	CHECK(t && ts_train_find(t, NULL, &g, NULL) == 0, "el18 alone has no suspension block");
	ts_train_free(t);
	ts_stock_free(s);
}

int main(void)
{
	check_traps();
	snprintf(tmpdir, sizeof tmpdir, "/tmp/trainsim_test_stock_XXXXXX");
	if (!mkdtemp(tmpdir)) {
		CHECK(0, "mkdtemp failed");
		return check_done("test_stock");
	}
	test_shipped();
	test_fixture_ok();
	test_fixtures_bad();
	test_forms();
	test_per_mass();
	test_rules();
	test_consists();
	test_spec_errors();
	test_search_path();
	test_file_terms();
	test_file_term_errors();
	test_with_load();
	test_inputs();
	test_find();
	cleanup();
	return check_done("test_stock");
}
