/* test_advice.c - driver advice as a file (advice.c): the advice CSV and
 * the JSON read back on a route made by hand, units and the stops'
 * tolerance, each rule's error placed at its field, the stretches that
 * describe a drive, what the writers write read back as written, and the
 * eco drives of the regional timetable replayed from their JSON. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static char dir[64];

/* A route of two sections made by hand: A at 0, B at 1000 m, C at 2500 m. */
static void hand_route(struct ts_route *rt, struct ts_stop st[3])
{
	memset(rt, 0, sizeof *rt);
	snprintf(rt->name, sizeof rt->name, "Hand line");
	memset(st, 0, 3 * sizeof *st);
	static const char *const names[3] = {"A", "B", "C"};
	static const double at[3] = {0, 1000, 2500};
	for (int k = 0; k < 3; k++) {
		snprintf(st[k].name, sizeof st[k].name, "%s", names[k]);
		st[k].at_m = at[k];
	}
	rt->length_m = 2500;
	rt->nstops = 3;
	rt->stops = st;
}

/* @text written to NAME in the scratch directory, its path into @path */
static int put(const char *name, const char *text, char *path, size_t n)
{
	snprintf(path, n, "%s/%s", dir, name);
	FILE *f = fopen(path, "w");
	int ok = f && fputs(text, f) >= 0;
	if (f && fclose(f))
		ok = 0;
	CHECK(ok, "cannot write %s", path);
	return ok;
}

static void check_stretch(const struct ts_advice *a, double from, double to, enum ts_action act,
			  double speed_mps, const char *what)
{
	CHECK_NEAR(a->from_m, from, 1e-9, 0, what);
	CHECK_NEAR(a->to_m, to, 1e-9, 0, what);
	CHECK(a->action == act, "%s: action %s, want %s", what, ts_action_name(a->action),
	      ts_action_name(act));
	CHECK_NEAR(a->speed_mps, speed_mps, 1e-12, 1e-12, what);
}

static void read_csv(const struct ts_route *rt)
{
	/* km and m/s in the header; a blank line and comments skipped; the
	 * first stretch starts half a millimetre before A and the last ends
	 * 0.9 mm past C: both within the millimetre put on the stop; section
	 * 2 has a gap from 1500 to 2000 m */
	static const char csv[] = "# advice\n"
				  "section,from_km,to_km,action,speed_mps\n"
				  "1,-0.0000005,0.4,power,10\n"
				  "\n"
				  "1,0.4,1,coast,0\n"
				  "2,1,1.5,hold,12.5\n"
				  "2,2,2.5000009,brake,5\n";
	char path[256];
	if (!put("good.csv", csv, path, sizeof path))
		return;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_advice_plan *p = NULL;
	CHECK(ts_advice_load(path, rt, &p, &e) == TS_OK, "good.csv: %s", e.msg);
	if (!p)
		return;
	CHECK_STR(p->file, path, "the file read");
	CHECK(p->nsections == 2 && p->nstretches == 4 && p->nadvised == 2,
	      "%zu sections, %zu stretches, %zu advised", p->nsections, p->nstretches, p->nadvised);
	if (p->nstretches == 4) {
		/* 0.4 km = 400 m; 10 m/s as given; -0.5 mm and 2500.0009 m onto the stops */
		check_stretch(&p->stretches[0], 0, 400, TS_ACT_POWER, 10, "stretch 1");
		check_stretch(&p->stretches[1], 400, 1000, TS_ACT_COAST, 0, "stretch 2");
		check_stretch(&p->stretches[2], 1000, 1500, TS_ACT_HOLD, 12.5, "stretch 3");
		check_stretch(&p->stretches[3], 2000, 2500, TS_ACT_BRAKE, 5, "stretch 4");
	}
	CHECK(p->drives[0].nadvice == 2 && p->drives[0].advice == p->stretches,
	      "section 1: the first two stretches");
	CHECK(p->drives[1].nadvice == 2 && p->drives[1].advice == p->stretches + 2,
	      "section 2: the last two");
	CHECK(p->drives[1].ceiling_scale == 1 && p->drives[1].cruise_mps == 0 &&
		      isinf(p->drives[1].coast_from_m), "otherwise TS_DRIVE_INIT");
	ts_advice_free(p);
	ts_advice_free(NULL);
}

static void read_json(const struct ts_route *rt)
{
	/* m and km/h; section 2 without advice, section 1 with an empty list
	 * would be none as well; other keys of a section are left alone */
	static const char json[] =
		"{\"route\": \"Hand line\", \"sections\": [\n"
		"  {\"from\": \"A\", \"to\": \"B\", \"scheduled_s\": 100, \"advice\": [\n"
		"    {\"from_m\": 0, \"to_m\": 600, \"action\": \"power\", \"speed_kmh\": 72},\n"
		"    {\"from_km\": 0.6, \"to_m\": 1000, \"action\": \"coast\", \"speed_mps\": 0}]},\n"
		"  {\"from\": \"B\", \"to\": \"C\", \"advice_why\": null}]}\n";
	char path[256];
	if (!put("good.json", json, path, sizeof path))
		return;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_advice_plan *p = NULL;
	CHECK(ts_advice_load(path, rt, &p, &e) == TS_OK, "good.json: %s", e.msg);
	if (!p)
		return;
	CHECK(p->nstretches == 2 && p->nadvised == 1 && p->drives[1].nadvice == 0 &&
		      !p->drives[1].advice, "two stretches in section 1, none in section 2");
	if (p->nstretches == 2) {
		/* 72 km/h = 20 m/s; 0.6 km = 600 m */
		check_stretch(&p->stretches[0], 0, 600, TS_ACT_POWER, 20, "JSON stretch 1");
		check_stretch(&p->stretches[1], 600, 1000, TS_ACT_COAST, 0, "JSON stretch 2");
	}
	ts_advice_free(p);
}

/* Each rule, its message at its place (file:line:col) */
static void read_errors(const struct ts_route *rt)
{
	static const char H[] = "section,from_m,to_m,action,speed_kmh\n";
	static const struct {
		const char *name, *body, *want;
	} cases[] = {
		/* the tolerance at a stop is a millimetre: 1.1 mm before A is out */
		{"tol.csv", "1,-0.0011,1000,power,0\n",
		 ":2:3: from_m '-0.0011' is outside section 1, A to B (0.000 to 1.000 km;"},
		{"tol2.csv", "1,0,1000.0011,power,0\n", ":2:5: to_m '1000.0011' is outside section 1"},
		/* a stretch ending at its section's start is not inside it */
		{"start.csv", "2,999,1000,power,0\n", ":2:3: from_m '999' is outside section 2"},
		/* section 2's stretch after section 1's that ends later: out of order */
		{"order.csv", "2,1000,1200,power,0\n1,100,200,power,0\n",
		 ":3:3: from_m '100' is before the end of the previous stretch at 1.200 km"},
		{"zero.csv", "1,500,500,coast,0\n", ":2:7: to_m '500' is not after from_m '500'"},
		{"nan.csv", "1,nan,500,coast,0\n", ":2:3: from_m 'nan' is not a number"},
		{"hex.csv", "1,0x10,500,coast,0\n", ":2:3: from_m '0x10' is not a number"},
		{"sec0.csv", "0,0,500,coast,0\n", ":2:1: section '0' is not a section of the route "
						  "(expected a whole number from 1 to 2)"},
		{"brk.csv", "1,0,500,break,0\n", ":2:9: unknown action 'break' (did you mean 'brake'?)"},
		/* 600 km/h is the bound, 600.001 beyond it */
		{"v600.csv", "1,0,500,hold,600.001\n", ":2:14: speed_kmh '600.001' is out of range"},
	};
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		char text[256], path[256], want[512];
		snprintf(text, sizeof text, "%s%s", H, cases[k].body);
		if (!put(cases[k].name, text, path, sizeof path))
			continue;
		struct ts_err e;
		ts_err_init(&e);
		struct ts_advice_plan *p = (struct ts_advice_plan *)1;
		enum ts_status st = ts_advice_load(path, rt, &p, &e);
		snprintf(want, sizeof want, "%s%s", path, cases[k].want);
		CHECK(st == TS_ERR_INPUT && !p && !strncmp(e.msg, want, strlen(want)),
		      "%s: status %d, '%s', want '%s...'", cases[k].name, (int)st, e.msg, want);
	}
	/* 600 km/h itself is in range */
	char path[256];
	if (put("v600ok.csv", "section,from_m,to_m,action,speed_kmh\n1,0,500,hold,600\n", path,
		sizeof path)) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_advice_plan *p = NULL;
		CHECK(ts_advice_load(path, rt, &p, &e) == TS_OK, "600 km/h: %s", e.msg);
		if (p)
			CHECK_NEAR(p->stretches[0].speed_mps, 600 / 3.6, 0, 1e-15, "600 km/h in m/s");
		ts_advice_free(p);
	}
}

static void of_drive(void)
{
	struct ts_advice one, adv[2] = {{0, 400, TS_ACT_POWER, 10}, {400, 1000, TS_ACT_COAST, 0}};
	const struct ts_advice *a;
	/* the minimum-time drive: one power stretch at the ceiling */
	CHECK(ts_advice_of_drive(NULL, 1000, 2500, &one, &a) == 1 && a == &one, "NULL: one stretch");
	check_stretch(&one, 1000, 2500, TS_ACT_POWER, 0, "NULL drive");
	struct ts_drive d = TS_DRIVE_INIT;
	CHECK(ts_advice_of_drive(&d, 0, 1000, &one, &a) == 1 && a == &one, "TS_DRIVE_INIT: one");
	char buf[128];
	ts_advice_drive_phrase(buf, sizeof buf, &d);
	CHECK_STR(buf, "full effort", "the minimum-time drive");
	/* advice: its own stretches */
	d.nadvice = 2;
	d.advice = adv;
	CHECK(ts_advice_of_drive(&d, 0, 1000, &one, &a) == 2 && a == adv, "advice: its own");
	/* no advice: a scaled ceiling, a cap with a coasting point */
	struct ts_drive lin = TS_DRIVE_INIT, mar = TS_DRIVE_INIT;
	lin.ceiling_scale = 0.875;
	mar.cruise_mps = 25;
	mar.coast_from_m = 12345;
	CHECK(ts_advice_of_drive(&lin, 0, 1000, &one, &a) == 0 && !a, "a scaled ceiling: none");
	CHECK(ts_advice_of_drive(&mar, 0, 1000, &one, &a) == 0 && !a, "a cruise cap: none");
	ts_advice_drive_phrase(buf, sizeof buf, &lin);
	CHECK_STR(buf, "every speed ceiling scaled by 0.875", "linear's phrase");
	/* 25 m/s = 90 km/h; 12345 m = 12.345 km */
	ts_advice_drive_phrase(buf, sizeof buf, &mar);
	CHECK_STR(buf, "speeds capped at 90.0 km/h, coasting from 12.345 km", "mareco's phrase");
	/* 0.9 mm is below the resolution of positions, 1 mm is not */
	struct ts_advice s1 = {0, 0.0009, TS_ACT_POWER, 0}, s2 = {0, 0.001, TS_ACT_POWER, 0};
	CHECK(ts_advice_too_short(&s1) && !ts_advice_too_short(&s2), "the 1 mm resolution");
}

/* The advice CSV of three drives (advice, none, minimum time) read back:
 * the stretches as written (0.1 mm, 1e-4 km/h), the one that is no advice
 * a comment, a stretch below 1 mm left out */
static void csv_round_trip(void)
{
	struct ts_route rt;
	struct ts_stop st[4];
	memset(&rt, 0, sizeof rt);
	snprintf(rt.name, sizeof rt.name, "Three");
	memset(st, 0, sizeof st);
	for (int k = 0; k < 4; k++) {
		snprintf(st[k].name, sizeof st[k].name, "S%d", k);
		st[k].at_m = 1000.0 * k;
	}
	rt.length_m = 3000;
	rt.nstops = 4;
	rt.stops = st;
	struct ts_advice adv[3] = {{0, 0.0005, TS_ACT_POWER, 5},
				   {0.0005, 612.34567, TS_ACT_POWER, 61.0 / 3.6},
				   {612.34567, 1000, TS_ACT_COAST, 0}};
	struct ts_drive d[3] = {TS_DRIVE_INIT, TS_DRIVE_INIT, TS_DRIVE_INIT};
	d[0].nadvice = 3;
	d[0].advice = adv;
	d[1].ceiling_scale = 0.5;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_advice_csv(&b, &rt, d, 3);
	/* 612.34567 m to 0.1 mm: 612.3457; 61 km/h; the minimum-time section
	 * from 2000 to 3000 m at the ceiling */
	CHECK_STR(b.data,
		  "section,from_m,to_m,action,speed_kmh\n"
		  "1,0.0005,612.3457,power,61.0000\n"
		  "1,612.3457,1000.0000,coast,0.0000\n"
		  "# section 2 (S1 - S2): the drive is no driver advice (every speed ceiling "
		  "scaled by 0.500)\n"
		  "3,2000.0000,3000.0000,power,0.0000\n",
		  "the advice CSV");
	char path[256];
	if (!b.failed && b.data && put("trip.csv", b.data, path, sizeof path)) {
		struct ts_err e;
		ts_err_init(&e);
		struct ts_advice_plan *p = NULL;
		CHECK(ts_advice_load(path, &rt, &p, &e) == TS_OK, "trip.csv: %s", e.msg);
		if (p && p->nstretches == 3) {
			check_stretch(&p->stretches[0], 0.0005, 612.3457, TS_ACT_POWER, 61 / 3.6,
				      "read back 1");
			check_stretch(&p->stretches[1], 612.3457, 1000, TS_ACT_COAST, 0, "read back 2");
			check_stretch(&p->stretches[2], 2000, 3000, TS_ACT_POWER, 0, "read back 3");
			CHECK(p->drives[1].nadvice == 0 && p->nadvised == 2,
			      "the commented section has none");
		} else {
			CHECK(0, "trip.csv: %zu stretches, want 3", p ? p->nstretches : 0);
		}
		ts_advice_free(p);
	}
	ts_buf_release(&b);
}

static int aux_free(const struct ts_train *t)
{
	return t && t->aux_power_W == 0;
}

/* The eco drives of timetables/regional_demo.yaml replayed from the
 * timetable's JSON by ts_sim_run_drive: every section within 0.5 s and
 * 0.5 % of its eco time and energy (db_425 has no auxiliaries, so a run's
 * section, which takes in its end stop's dwell, is the eco section's run) */
static void replay_regional(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_timetable *tt = NULL;
	struct ts_route *rt = NULL;
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_advice_plan *p = NULL;
	struct ts_tt_check c;
	memset(&c, 0, sizeof c);
	struct ts_sim_result r;
	memset(&r, 0, sizeof r);
	struct ts_tt_check_opts o = TS_TT_CHECK_OPTS_INIT;
	o.eco = 1;
	struct ts_buf b = TS_BUF_INIT;
	char path[256];
	enum ts_status st = ts_timetable_load("timetables/regional_demo.yaml", &tt, &e);
	if (!st && !(st = ts_route_load(tt->route, &rt, &e)) && !(st = ts_timetable_bind(tt, rt, &e)) &&
	    !(st = ts_train_build(stock, tt->train, &t, &e)) &&
	    !(st = ts_sim_new(rt, t, &o.sim, &sim, &e)) &&
	    !(st = ts_timetable_check(sim, tt, rt, t, &o, &c, &e))) {
		ts_report_timetable_json(&b, tt, rt, t, &c);
		if (!put("regional.json", b.data ? b.data : "", path, sizeof path))
			st = TS_ERR_IO;
		else if (!(st = ts_advice_load(path, rt, &p, &e)))
			st = ts_sim_run_drive(sim, p->drives, &r, &e);
	}
	CHECK(st == TS_OK, "regional replay: %s", e.msg);
	CHECK(aux_free(t), "db_425 has no auxiliaries");
	for (size_t i = 0; !st && i < c.nsections && i < r.nsections; i++) {
		const struct ts_eco_section *x = &c.sections[i].eco;
		CHECK(p->drives[i].nadvice == x->nadvice && x->nadvice > 0,
		      "section %zu: %zu stretches read, %zu written", i, p->drives[i].nadvice,
		      x->nadvice);
		CHECK_NEAR(r.sections[i].running_time_s, x->eco_s, 0.5, 0, "replayed running time");
		CHECK_NEAR(r.sections[i].energy_input_J, x->energy_eco_J, 0, 0.005, "replayed energy");
	}
	ts_buf_release(&b);
	ts_sim_result_release(&r);
	ts_advice_free(p);
	ts_timetable_check_release(&c);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	ts_timetable_free(tt);
}

/* How the simulator follows advice, on the level test line with db_425
 * (m_eff = 114 t x 1.0484 = 119.5 t, service deceleration 0.9 m/s2, so
 * service braking asks m_eff 0.9 - W = 107.6 kN - W; the electric brake
 * gives min(140 kN, 2350 kW / v), more than that below v_k = 23.61 m/s,
 * where 2350 kW / v_k = 99.53 kN = 107.6 kN - W(v_k), test_timetable):
 *   [0, 8 km)       power up to 100 km/h
 *   [8 km, 12 km)   hold 80 km/h: a train above a hold's speed holds the
 *                   speed it has (sim.h), 100 km/h, never snapped down
 *   [12 km, 14 km)  brake to 60 km/h: the electric brake at its limit, never
 *                   more than service braking asks, so never beyond 0.9 m/s2,
 *                   and exactly 0.9 m/s2 below v_k (85 km/h)
 *   [14 km, 20 km)  power up to 100 km/h, and brake into the stop */
static void follows(void)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result r;
	memset(&r, 0, sizeof r);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.record = 1;
	const struct ts_advice adv[4] = {{0, 8000, TS_ACT_POWER, 100 / 3.6},
					 {8000, 12000, TS_ACT_HOLD, 80 / 3.6},
					 {12000, 14000, TS_ACT_BRAKE, 60 / 3.6},
					 {14000, 20000, TS_ACT_POWER, 100 / 3.6}};
	struct ts_drive d = TS_DRIVE_INIT;
	d.nadvice = 4;
	d.advice = adv;
	enum ts_status st = ts_route_load("tests/data/routes/flat.yaml", &rt, &e);
	if (!st && !(st = ts_train_build(stock, "db_425", &t, &e)) &&
	    !(st = ts_sim_new(rt, t, &so, &sim, &e)))
		st = ts_sim_run_drive(sim, &d, &r, &e);
	CHECK(st == TS_OK, "advice over the level line: %s", e.msg);
	int held = 0, braked = 0, at_service = 0;
	double lowest_hold = INFINITY, steepest = 0;
	for (size_t k = 0; !st && k < r.ntrace; k++) {
		const struct ts_trace_row *w = &r.trace[k];
		if (w->s_m >= 8000 && w->s_m <= 12000) {
			held++;
			lowest_hold = fmin(lowest_hold, w->v_mps);
		}
		if (w->s_m > 12000 && w->s_m < 14000 && w->regime == TS_REG_BRAKE) {
			braked++;
			steepest = fmin(steepest, w->a_mps2);
			at_service += w->v_mps < 23.61 && fabs(w->a_mps2 + 0.9) < 1e-9;
		}
	}
	CHECK(held > 0 && fabs(lowest_hold - 100 / 3.6) < 1e-6,
	      "above a hold's speed the train holds the speed it has: %.6f km/h (%d rows)",
	      lowest_hold * 3.6, held);
	CHECK(braked > 0 && steepest >= -0.9 - 1e-9,
	      "the electric brake never beyond service braking: %.9f m/s2 (%d rows)", steepest,
	      braked);
	CHECK(at_service > 0, "below 23.61 m/s the electric brake is capped at 0.9 m/s2 (%d rows)",
	      at_service);
	ts_sim_result_release(&r);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
}

int main(void)
{
	check_traps();
	snprintf(dir, sizeof dir, "/tmp/trainsim_test_advice_XXXXXX");
	if (!mkdtemp(dir)) {
		CHECK(0, "no scratch directory");
		return check_done("test_advice");
	}
	struct ts_route rt;
	struct ts_stop st[3];
	hand_route(&rt, st);
	read_csv(&rt);
	read_json(&rt);
	read_errors(&rt);
	of_drive();
	csv_round_trip();
	replay_regional();
	follows();
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd))
		CHECK(0, "cannot remove %s", dir);
	return check_done("test_advice");
}
