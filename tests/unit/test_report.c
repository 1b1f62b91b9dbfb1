/* test_report.c - the library's report writers (report_*.c) on results
 * made by hand, so every figure is a hand calculation, and the timetable
 * check (timetable_check.c) with dwells of its own on the demo line. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

/* Whether the text of @b holds @want (a whole JSON member, a CSV line). */
static int holds(const struct ts_buf *b, const char *want)
{
	return !b->failed && b->data && strstr(b->data, want) != NULL;
}

#define CHECK_HOLDS(b, want) CHECK(holds((b), (want)), "no '%s' in:\n%s", (want), \
				   (b)->data ? (b)->data : "(empty)")
#define CHECK_LACKS(b, what) CHECK(!holds((b), (what)), "'%s' should not be in:\n%s", (what), \
				   (b)->data ? (b)->data : "(empty)")

/* A run of 1 km from A to B made up by hand: 100 s moving, 130 s in all,
 * round energies in J so that each kWh is exact (1 kWh = 3.6e6 J). */
static void hand_run(struct ts_route *rt, struct ts_stop stops[2], struct ts_sim_result *r,
		     struct ts_stop_result sr[2], struct ts_section_result *sec)
{
	memset(rt, 0, sizeof *rt);
	/* a quote, a backslash and a newline, which JSON must escape */
	snprintf(rt->name, sizeof rt->name, "line \"A\\B\"\n2");
	memset(stops, 0, 2 * sizeof *stops);
	snprintf(stops[0].name, sizeof stops[0].name, "A");
	snprintf(stops[1].name, sizeof stops[1].name, "B");
	stops[1].at_m = 1000;
	rt->length_m = 1000;
	rt->nstops = 2;
	rt->stops = stops;
	memset(r, 0, sizeof *r);
	r->run_time_s = 130;
	r->running_time_s = 100;
	r->distance_m = 1000;
	r->max_speed_mps = 20;
	r->energy_wheel_J = 7.2e6;          /* 2 kWh */
	r->energy_braking_J = 3.6e6;        /* 1 kWh */
	r->energy_electric_brake_J = 0.9e6; /* 0.25 kWh, so friction 0.75 kWh */
	r->energy_input_J = 1.8e7;          /* 5 kWh */
	r->max_stop_error_m = NAN;          /* printed as null */
	r->nwarnings = 1;
	snprintf(r->warnings[0], sizeof r->warnings[0], "held\tthere");
	r->steps = 42;
	memset(sr, 0, 2 * sizeof *sr);
	sr[0].name = "A";
	sr[1].name = "B";
	sr[1].position_m = 1000;
	sr[1].arrival_s = sr[1].departure_s = 130;
	r->nstops = 2;
	r->stops = sr;
	memset(sec, 0, sizeof *sec);
	sec->to = 1;
	sec->distance_m = 1000;
	sec->running_time_s = 100;
	sec->energy_input_J = 1.8e7;
	r->nsections = 1;
	r->sections = sec;
}

static void test_run_json(const struct ts_train *t)
{
	struct ts_route rt;
	struct ts_stop stops[2];
	struct ts_sim_result r;
	struct ts_stop_result sr[2];
	struct ts_section_result sec;
	hand_run(&rt, stops, &r, sr, &sec);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_run_json(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	/* escaping: \" and \\ as such, a control character as \u00XX */
	CHECK_HOLDS(&b, "\"route\": \"line \\\"A\\\\B\\\"\\u000a2\",");
	CHECK_HOLDS(&b, "\"train\": \"el18\",");
	CHECK_HOLDS(&b, "\"vehicle_files\": {\n    \"el18\": \"rolling_stock/el18.yaml\"\n  },");
	/* 1000 m in 100 s: 10 m/s = 36 km/h; 20 m/s = 72 km/h */
	CHECK_HOLDS(&b, "\"average_speed_kmh\": 36,");
	CHECK_HOLDS(&b, "\"max_speed_kmh\": 72,");
	/* 7.2e6 J / 3.6e6 = 2 kWh; friction = (3.6e6 - 0.9e6) / 3.6e6 = 0.75 kWh */
	CHECK_HOLDS(&b, "\"energy_wheel_kwh\": 2,");
	CHECK_HOLDS(&b, "\"energy_electric_braking_kwh\": 0.25,");
	CHECK_HOLDS(&b, "\"energy_friction_braking_kwh\": 0.75,");
	CHECK_HOLDS(&b, "\"energy_input_is\": \"pantograph\",");
	/* 5 kWh over 1 km */
	CHECK_HOLDS(&b, "\"energy_input_kwh_per_train_km\": 5,");
	CHECK_HOLDS(&b, "\"max_stop_error_m\": null,");
	CHECK_HOLDS(&b, "\"warnings\": [\n    \"held\\u0009there\"\n  ],");
	CHECK_HOLDS(&b, "\"integrator_steps\": 42,");
	CHECK_HOLDS(&b, "\"from\": \"A\",\n      \"to\": \"B\",");
	/* run its own way from chainage 0: B's chainage and distance run are
	 * its position, 1000 m */
	CHECK_HOLDS(&b, "\"route\": \"line \\\"A\\\\B\\\"\\u000a2\",\n  \"direction\": \"forward\",\n"
			"  \"route_length_m\": 1000,\n  \"train\"");
	CHECK_HOLDS(&b, "\"name\": \"B\",\n      \"position_m\": 1000,\n      \"chainage_m\": 1000,\n"
			"      \"distance_m\": 1000,\n      \"arrival_s\": 130,");
	CHECK_LACKS(&b, "min_speed_kmh");
	CHECK_LACKS(&b, "load_transfer");
	CHECK_LACKS(&b, "dynamics");
	CHECK(b.len > 0 && b.data[0] == '{' && !strcmp(b.data + b.len - 2, "}\n"),
	      "one object, ending in a newline");
	ts_buf_release(&b);

	/* the minimum-speed rule adds its keys: 25 m/s = 90 km/h */
	so.min_speed_mps = 25;
	r.min_speed_in_force_m = 500;
	ts_report_run_json(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	CHECK_HOLDS(&b, "\"min_speed_kmh\": 90,");
	CHECK_HOLDS(&b, "\"min_speed_in_force_km\": 0.5,");
	ts_buf_release(&b);

	/* --dynamics without a suspended vehicle: modes and stretches, no pitch */
	struct ts_stretch x = {"sleeper passing 0.60 m x1", "ballast resonance", 100, 300, 12.5};
	struct ts_run_dynamics dyn = {NULL, NULL, NULL, 0, NULL, 1, &x};
	ts_report_run_json(&b, &rt, t, &so, &r, &dyn, NULL, NULL);
	CHECK_HOLDS(&b, "\"dynamics\": {\n    \"modes\": [],");
	CHECK_HOLDS(&b, "\"target\": \"ballast resonance\",\n        \"from_m\": 100,");
	CHECK_HOLDS(&b, "\"duration_s\": 12.5");
	CHECK_LACKS(&b, "\"pitch\"");
	ts_buf_release(&b);
}

static void test_run_text(const struct ts_train *t)
{
	struct ts_route rt;
	struct ts_stop stops[2];
	struct ts_sim_result r;
	struct ts_stop_result sr[2];
	struct ts_section_result sec;
	hand_run(&rt, stops, &r, sr, &sec);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_run_text(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	/* 130 s = 0:02:10 */
	CHECK_HOLDS(&b, "run time       0:02:10 (130.0 s), moving 100.0 s\n");
	CHECK_HOLDS(&b, "distance       1.000 km\n");
	CHECK_HOLDS(&b, "(electric 0.2, friction 0.8)\n");
	CHECK_HOLDS(&b, "at the pantograph 5.0 kWh, 5.00 kWh per train-km\n");
	CHECK_HOLDS(&b, "warning        held\tthere\n");
	/* its own way from chainage 0: no direction line, both columns the
	 * position; B arrives at 0:02:10, its section 100.0 s and 5.0 kWh */
	CHECK_LACKS(&b, "direction");
	CHECK_HOLDS(&b, "\nstop                 chainage km     run km    arrival  departure    section s  "
			"section kWh\n"
			"A                          0.000      0.000               0:00:00\n"
			"B                          1.000      1.000    0:02:10                   100.0"
			"          5.0\n");
	ts_buf_release(&b);
}

/* hand_run on a route of 1.5 km run the other way and from a first stop
 * at 200 m of the run: A at x = 200 m, B at x = 1000 m.  Chainage (the
 * route file's, L - x): A 1500 - 200 = 1300 m, B 1500 - 1000 = 500 m;
 * distance run (x - 200): A 0, B 800 m. */
static void test_run_reverse(const struct ts_train *t)
{
	struct ts_route rt;
	struct ts_stop stops[2];
	struct ts_sim_result r;
	struct ts_stop_result sr[2];
	struct ts_section_result sec;
	hand_run(&rt, stops, &r, sr, &sec);
	rt.reversed = 1;
	rt.length_m = 1500;
	stops[0].at_m = sr[0].position_m = 200;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_run_text(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	CHECK_HOLDS(&b, "\ndirection      reverse (chainage km: the route file's; other positions: "
			"1.500 km - chainage)\ntrain ");
	CHECK_HOLDS(&b, "\nA                          1.300      0.000               0:00:00\n"
			"B                          0.500      0.800    0:02:10 ");
	ts_buf_release(&b);
	ts_report_run_json(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	CHECK_HOLDS(&b, "\"direction\": \"reverse\",\n  \"route_length_m\": 1500,");
	CHECK_HOLDS(&b, "\"name\": \"A\",\n      \"position_m\": 200,\n      \"chainage_m\": 1300,\n"
			"      \"distance_m\": 0,");
	CHECK_HOLDS(&b, "\"name\": \"B\",\n      \"position_m\": 1000,\n      \"chainage_m\": 500,\n"
			"      \"distance_m\": 800,");
	ts_buf_release(&b);
	/* the same the route's own way: chainage = x, the distance run still
	 * from the first stop, which the header names (0.200 km) */
	rt.reversed = 0;
	ts_report_run_text(&b, &rt, t, &so, &r, NULL, NULL, NULL);
	CHECK_HOLDS(&b, "\ndirection      forward (run km: from the first stop, at chainage 0.200 "
			"km)\ntrain ");
	CHECK_HOLDS(&b, "\nA                          0.200      0.000               0:00:00\n"
			"B                          1.000      0.800    0:02:10 ");
	ts_buf_release(&b);
}

/* maxload's JSON names the direction of a route it ran over, not of the
 * steady state */
static void test_maxload_json(const struct ts_train *t)
{
	struct ts_route rt;
	struct ts_stop stops[2];
	struct ts_sim_result r;
	struct ts_stop_result sr[2];
	struct ts_section_result sec;
	hand_run(&rt, stops, &r, sr, &sec);
	rt.reversed = 1;
	static struct ts_maxload_result m;
	memset(&m, 0, sizeof m);
	struct ts_maxload_query q = {"el18", "wagon_4x18t", 0, 0, 0, 0, "el18", t, &rt};
	struct ts_buf b = TS_BUF_INIT;
	ts_report_maxload_json(&b, &q, &m);
	CHECK_HOLDS(&b, "\"wagon\": \"wagon_4x18t\",\n  \"direction\": \"reverse\",\n"
			"  \"route_length_m\": 1000,\n  \"max_trailing_mass_t\"");
	ts_buf_release(&b);
	q.steady = 1;
	q.route = NULL;
	ts_report_maxload_json(&b, &q, &m);
	CHECK_LACKS(&b, "direction");
	ts_buf_release(&b);
}

static void test_course_csv(void)
{
	/* 10 m/s = 36 km/h, 2000 N = 2 kN, 20000 W = 20 kW, 3.6e6 J = 1 kWh */
	struct ts_trace_row row = {1.5, 10, 10, 0.5, TS_REG_ACCEL, 2000, 0, 1, 2, 3, 20000, 3.6e6};
	struct ts_sim_result r;
	memset(&r, 0, sizeof r);
	r.ntrace = 1;
	r.trace = &row;
	struct ts_route rt;
	memset(&rt, 0, sizeof rt);
	rt.length_m = 42000;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_course_csv(&b, &rt, &r);
	/* the route's own way: chainage_m = s_m = 10 */
	CHECK_STR(b.data,
		  "t_s,s_m,v_kmh,a_mps2,regime,effort_kn,brake_kn,w_train_permille,"
		  "w_gradient_permille,w_curve_permille,power_kw,energy_kwh,chainage_m\n"
		  "1.5000,10.0000,36.0000,0.500000,accelerate,2.0000,0.0000,1.00000,2.00000,"
		  "3.00000,20.000,1.000000,10.0000\n",
		  "the course CSV");
	ts_buf_release(&b);
	/* reversed: chainage_m = 42000 - 10 = 41990, s_m unchanged */
	rt.reversed = 1;
	ts_report_course_csv(&b, &rt, &r);
	CHECK_HOLDS(&b, "\n1.5000,10.0000,36.0000,0.500000,accelerate,2.0000,0.0000,1.00000,2.00000,"
			"3.00000,20.000,1.000000,41990.0000\n");
	ts_buf_release(&b);
}

/* The section table of a check made by hand: one section whose stop
 * names need quoting (RFC 4180: a comma, a quote doubled) */
static void test_sections_csv(void)
{
	struct ts_stop stops[2] = {{0, 0, "Alpha, west"}, {1000, 0, "Bravo \"B\""}};
	struct ts_route rt;
	memset(&rt, 0, sizeof rt);
	rt.nstops = 2;
	rt.stops = stops;
	struct ts_tt_section sec;
	memset(&sec, 0, sizeof sec);
	sec.scheduled_s = 100;
	sec.allowed_s = 90;          /* left 10 s late */
	sec.eco.minimum_s = 95;
	sec.eco.eco_s = 95;
	sec.late_s = 5;              /* 10 s late - 100 + 95 */
	sec.eco.energy_minimum_J = 3.6e6;  /* 1 kWh */
	sec.eco.energy_eco_J = 3.6e6;
	struct ts_tt_check c;
	memset(&c, 0, sizeof c);
	c.nsections = 1;
	c.sections = &sec;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_sections_csv(&b, &rt, &c);
	CHECK_STR(b.data,
		  "from,to,scheduled_s,allowed_s,minimum_s,driven_s,late_s,energy_minimum_kwh,"
		  "energy_driven_kwh,feasible,from_chainage_m,to_chainage_m\n"
		  "\"Alpha, west\",\"Bravo \"\"B\"\"\",100.0000,90.0000,95.0000,95.0000,5.0000,"
		  "1.000000,1.000000,true,0.0000,1000.0000\n",
		  "the sections CSV");
	ts_buf_release(&b);
	/* a reversed route of 1.5 km: the stops at 1500 - 0 and 1500 - 1000 m */
	rt.reversed = 1;
	rt.length_m = 1500;
	ts_report_sections_csv(&b, &rt, &c);
	CHECK_HOLDS(&b, ",true,1500.0000,500.0000\n");
	ts_buf_release(&b);
}

static void test_maxload_check(void)
{
	char spec[128];
	/* 1234.56789 t: six significant digits, rounded down: 1234.56 */
	ts_report_maxload_check(spec, sizeof spec, "el18", "wagon_4x18t", 1234567.89);
	CHECK_STR(spec, "el18 + 1234.56t*wagon_4x18t", "1234.56789 t rounded down");
	/* 80 t: 80.0000, its zeros and point cut */
	ts_report_maxload_check(spec, sizeof spec, "2*el18", "w", 80000);
	CHECK_STR(spec, "2*el18 + 80t*w", "80 t");
}

/* The demo line (Alpha 0, Bravo 14.6 km dwell 60 s, Charlie 27.9 km dwell
 * 45 s, Delta 42 km) under a timetable of its own: Bravo - Charlie in 60 s,
 * which no train runs (13.3 km at 160 km/h take 299 s), and 120 s at
 * Charlie instead of the route's 45 s. */
static const char timetable[] =
	"name: Test \"quoted\"\n"
	"train: el18\n"
	"route: %s/routes/demo.yaml\n"
	"supplement: 3 min/100km\n"
	"stops:\n"
	"  - {name: Alpha, depart: \"10:00:00\"}\n"
	"  - {name: Bravo, arrive: \"10:10:00\", depart: \"10:11:00\"}\n"
	"  - {name: Charlie, arrive: \"10:12:00\", dwell: 120 s}\n"
	"  - {name: Delta, arrive: \"10:30:00\"}\n";

static void check_tt(const struct ts_tt_check *c, const struct ts_route *rt)
{
	const struct ts_tt_section *s = c->sections;
	CHECK(c->nsections == 3, "%zu sections", c->nsections);
	/* 10:10:00 - 10:00:00, 10:12:00 - 10:11:00, 10:30:00 - 10:14:00 */
	CHECK_NEAR(s[0].scheduled_s, 600, 0, 0, "Alpha - Bravo scheduled");
	CHECK_NEAR(s[1].scheduled_s, 60, 0, 0, "Bravo - Charlie scheduled");
	CHECK_NEAR(s[2].scheduled_s, 960, 0, 0, "Charlie - Delta scheduled");
	/* 3 min per 100 km: 180 s x 14.6 / 100, x 13.3 / 100, x 14.1 / 100 */
	CHECK_NEAR(s[0].required_s, 26.28, 1e-12, 0, "supplement Alpha - Bravo");
	CHECK_NEAR(s[1].required_s, 23.94, 1e-12, 0, "supplement Bravo - Charlie");
	CHECK_NEAR(s[2].required_s, 25.38, 1e-12, 0, "supplement Charlie - Delta");
	CHECK(s[0].eco.minimum_s < 600 && s[1].eco.minimum_s > 299, "minimum %.1f s, %.1f s",
	      s[0].eco.minimum_s, s[1].eco.minimum_s);
	CHECK(!c->totals.feasible, "an infeasible section makes the timetable infeasible");
	CHECK_NEAR(c->totals.scheduled_s, 1620, 0, 0, "600 + 60 + 960 s scheduled");
	/* on time at Bravo, it leaves at 10:11:00 (36660 s) and may take until
	 * 10:12:00; late at Charlie by T1 - 60, it dwells only its minimum,
	 * the route's 45 s (under the scheduled 120 s), and leaves at
	 * 36660 + T1 + 45 (after 10:14:00 = 36840 s, as T1 > 299 s), so
	 * Charlie - Delta may take 37800 - (36660 + T1 + 45) = 1095 - T1 */
	double t0 = s[0].eco.minimum_s, t1 = s[1].eco.minimum_s, t2 = s[2].eco.minimum_s;
	CHECK_NEAR(s[1].allowed_s, 60, 0, 0, "Bravo - Charlie allowed");
	CHECK_NEAR(s[2].allowed_s, 1095 - t1, 1e-9, 0, "Charlie - Delta allowed");
	CHECK_NEAR(s[0].late_s, 0, 0, 0, "on time at Bravo (T0 < 600 s)");
	CHECK_NEAR(s[1].late_s, t1 - 60, 1e-9, 0, "late at Charlie: 36660 + T1 - 36720");
	/* 36660 + T1 + 45 + T2 is before 37800 while T1 + T2 < 1095 s */
	CHECK(t1 + t2 < 1095, "T1 + T2 = %.1f s", t1 + t2);
	CHECK_NEAR(s[2].late_s, 0, 0, 0, "on time at Delta");
	CHECK(isnan(c->driven_arrival_s[0]) && isnan(c->driven_departure_s[3]),
	      "no arrival at the first stop, no departure from the last");
	CHECK_NEAR(c->driven_arrival_s[1], 36000 + t0, 1e-9, 0, "arrival at Bravo");
	CHECK_NEAR(c->driven_departure_s[1], 36660, 0, 0, "departure from Bravo, on time");
	CHECK_NEAR(c->driven_departure_s[2], 36660 + t1 + 45, 1e-9, 0, "departure from Charlie");
	CHECK_NEAR(c->driven_arrival_s[3], 36660 + t1 + 45 + t2, 1e-9, 0, "arrival at Delta");
	/* the recorded run dwells as its clock times say: early at Bravo it
	 * waits from 36000 + T0 to 36660, late at Charlie it dwells its 45 s
	 * minimum; the route is as read */
	const struct ts_stop_result *st = c->driven.stops;
	CHECK(c->driven.nstops == 4, "%zu stops recorded", c->driven.nstops);
	CHECK_NEAR(st[1].departure_s - st[1].arrival_s, 660 - t0, 1e-9, 0, "dwell at Bravo");
	CHECK_NEAR(st[2].departure_s - st[2].arrival_s, 45, 1e-9, 0, "dwell at Charlie");
	CHECK_NEAR(rt->stops[2].dwell_s, 45, 0, 0, "the route's own dwell at Charlie");
	CHECK(st[2].name == rt->stops[2].name, "the stop names are the route's");
}

static void test_timetable(const struct ts_train *t)
{
	char dir[64], file[128], cwd[512], text[1024];
	snprintf(dir, sizeof dir, "/tmp/trainsim_test_report_XXXXXX");
	snprintf(file, sizeof file, "%s/tt.yaml", mkdtemp(dir) ? dir : "/nonexistent");
	FILE *f = getcwd(cwd, sizeof cwd) ? fopen(file, "w") : NULL;
	snprintf(text, sizeof text, timetable, cwd);
	if (!f || fputs(text, f) < 0 || fclose(f)) {
		CHECK(0, "cannot write %s", file);
		return;
	}
	struct ts_err e;
	ts_err_init(&e);
	struct ts_timetable *tt = NULL;
	struct ts_route *rt = NULL;
	struct ts_sim *sim = NULL;
	struct ts_tt_check c;
	memset(&c, 0, sizeof c);
	struct ts_tt_check_opts o = TS_TT_CHECK_OPTS_INIT;
	o.record = 1;
	enum ts_status st = ts_timetable_load(file, &tt, &e);
	if (!st && !(st = ts_route_load(tt->route, &rt, &e)) && !(st = ts_timetable_bind(tt, rt, &e)) &&
	    !(st = ts_sim_new(rt, t, &o.sim, &sim, &e)))
		st = ts_timetable_check(sim, tt, rt, t, &o, &c, &e);
	CHECK(st == TS_OK, "the check: %s", e.msg);
	if (!st) {
		check_tt(&c, rt);
		struct ts_buf b = TS_BUF_INIT;
		ts_report_timetable_json(&b, tt, rt, t, &c);
		CHECK_HOLDS(&b, "\"timetable\": \"Test \\\"quoted\\\"\",");
		CHECK_HOLDS(&b, "\"supplement_required_s\": 26.28,");
		CHECK_HOLDS(&b, "\"scheduled_s\": 60,");
		CHECK_HOLDS(&b, "\"feasible\": false,");
		CHECK_HOLDS(&b, "\"minimum_arrival_s\": null,");
		CHECK_HOLDS(&b, "\"scheduled_departure_s\": 36840,");
		CHECK_LACKS(&b, "eco_s");
		ts_buf_release(&b);
	}
	ts_timetable_check_release(&c);
	CHECK(!c.sections && !c.driven.stops, "released and zeroed");
	ts_timetable_check_release(&c);
	ts_sim_free(sim);
	ts_route_free(rt);
	ts_timetable_free(tt);
	unlink(file);
	rmdir(dir);
}

/* A check with eco made by hand over hand_run's route (A at 0, B at 1 km),
 * one section: the optimal drive wins with two stretches of advice, the
 * mareco baseline found none on time (NAN and its reason); energies in
 * round J (1 kWh = 3.6e6 J) */
static void test_timetable_eco_hand(const struct ts_train *t)
{
	struct ts_route rt;
	struct ts_stop stops[2];
	struct ts_sim_result r;
	struct ts_stop_result sr[2];
	struct ts_section_result sec;
	hand_run(&rt, stops, &r, sr, &sec);
	struct ts_timetable tt;
	struct ts_tt_stop ts[2];
	memset(&tt, 0, sizeof tt);
	memset(ts, 0, sizeof ts);
	snprintf(tt.name, sizeof tt.name, "Hand");
	snprintf(ts[0].name, sizeof ts[0].name, "A");
	snprintf(ts[1].name, sizeof ts[1].name, "B");
	ts[0].arrive_s = NAN;
	ts[0].depart_s = 36000;
	ts[1].arrive_s = 36100;
	ts[1].depart_s = NAN;
	ts[1].route_stop = 1;
	tt.nstops = 2;
	tt.stops = ts;
	/* power to 20 m/s (72 km/h) to 600 m, then coast */
	struct ts_advice adv[2] = {{0, 600, TS_ACT_POWER, 20}, {600, 1000, TS_ACT_COAST, 0}};
	struct ts_tt_section s;
	memset(&s, 0, sizeof s);
	s.scheduled_s = s.allowed_s = 100;
	struct ts_eco_section *x = &s.eco;
	x->scheduled_s = 100;
	x->minimum_s = 80;
	x->energy_minimum_J = 3.6e6;
	x->eco_s = x->optimal_s = 99.5;
	x->energy_eco_J = x->energy_optimal_J = 2.7e6;
	x->eco_method = "optimal";
	x->linear_s = 99;
	x->energy_linear_J = 3.24e6;
	x->mareco_s = x->energy_mareco_J = NAN;
	x->mareco_why = "no cruise speed with its coasting point arrives on time";
	x->linear = x->mareco = (struct ts_drive)TS_DRIVE_INIT;
	x->eco = (struct ts_drive)TS_DRIVE_INIT;
	x->eco.nadvice = x->nadvice = 2;
	x->eco.advice = x->advice = adv;
	struct ts_drive drv = x->eco;
	double times[8] = {NAN, 36080, 36000, NAN, NAN, 36099.5, 36000, NAN};
	struct ts_tt_check c;
	memset(&c, 0, sizeof c);
	c.eco = 1;
	c.nsections = 1;
	c.sections = &s;
	c.drives = &drv;
	c.minimum_arrival_s = times;
	c.minimum_departure_s = times + 2;
	c.driven_arrival_s = times + 4;
	c.driven_departure_s = times + 6;
	c.totals.scheduled_s = 100;
	c.totals.minimum_s = 80;
	c.totals.eco_s = 99.5;
	c.totals.energy_minimum_J = 3.6e6;
	c.totals.energy_eco_J = 2.7e6;
	c.totals.energy_linear_J = 3.24e6;
	c.totals.energy_mareco_J = NAN;
	c.totals.feasible = 1;
	struct ts_buf b = TS_BUF_INIT;
	ts_report_timetable_json(&b, &tt, &rt, t, &c);
	/* the EL 18 is electric */
	CHECK_HOLDS(&b, "\"energy_input_is\": \"pantograph\",");
	CHECK_HOLDS(&b, "\"optimal_why\": null,");
	/* 3.24e6 J = 0.9 kWh */
	CHECK_HOLDS(&b, "\"energy_linear_kwh\": 0.9,\n      \"linear_why\": null,");
	CHECK_HOLDS(&b, "\"mareco_s\": null,\n      \"energy_mareco_kwh\": null,\n"
			"      \"mareco_why\": \"no cruise speed with its coasting point arrives on time\",");
	CHECK_HOLDS(&b, "\"advice\": [\n        {\n          \"from_m\": 0,\n          \"to_m\": 600,\n"
			"          \"action\": \"power\",\n          \"speed_kmh\": 72\n        },");
	CHECK_HOLDS(&b, "\"action\": \"coast\",\n          \"speed_kmh\": 0\n        }\n      ],\n"
			"      \"advice_why\": null");
	/* the totals: linear's 0.9 kWh, mareco's none */
	CHECK_HOLDS(&b, "\"energy_linear_kwh\": 0.9,\n    \"energy_mareco_kwh\": null,");
	/* where the stops are: B at 1000 m of a route run its own way */
	CHECK_HOLDS(&b, "\"direction\": \"forward\",\n  \"route_length_m\": 1000,");
	CHECK_HOLDS(&b, "\"name\": \"B\",\n      \"position_m\": 1000,\n      \"chainage_m\": 1000,\n"
			"      \"distance_m\": 1000,\n      \"scheduled_arrival_s\": 36100,");
	ts_buf_release(&b);
	/* run the other way, from A at x = 0 m: B's chainage 1000 - 1000 = 0 */
	rt.reversed = 1;
	ts_report_timetable_json(&b, &tt, &rt, t, &c);
	CHECK_HOLDS(&b, "\"direction\": \"reverse\",\n  \"route_length_m\": 1000,");
	CHECK_HOLDS(&b, "\"name\": \"A\",\n      \"position_m\": 0,\n      \"chainage_m\": 1000,\n"
			"      \"distance_m\": 0,");
	CHECK_HOLDS(&b, "\"name\": \"B\",\n      \"position_m\": 1000,\n      \"chainage_m\": 0,\n"
			"      \"distance_m\": 1000,");
	rt.reversed = 0;
	ts_buf_release(&b);
	ts_report_timetable_text(&b, &tt, &rt, t, &c);
	/* 2.7e6 J = 0.75 kWh, shown 0.8 (printf rounds the binary 0.75 to even) */
	CHECK_HOLDS(&b, "      0.9         -    25.0 optimal\n");
	CHECK_HOLDS(&b, "\nnote       A - B, mareco: no cruise speed with its coasting point arrives "
			"on time\n");
	CHECK_HOLDS(&b, "driver advice\nfrom       to           from km     to km  action       km/h\n"
			"A          B              0.000     0.600  power        72.0\n"
			"                          0.600     1.000  coast           -\n");
	CHECK_LACKS(&b, "nan");
	ts_buf_release(&b);
	/* the linear drive instead, a scaled ceiling: no advice, and why */
	x->eco = drv = (struct ts_drive)TS_DRIVE_INIT;
	x->eco.ceiling_scale = drv.ceiling_scale = 0.9;
	x->eco_method = "linear";
	ts_report_timetable_json(&b, &tt, &rt, t, &c);
	CHECK_HOLDS(&b, "\"advice\": [],\n      \"advice_why\": \"the drive is no driver advice: "
			"every speed ceiling scaled by 0.900\"");
	ts_buf_release(&b);
	ts_report_timetable_text(&b, &tt, &rt, t, &c);
	CHECK_HOLDS(&b, "A          B          no advice: every speed ceiling scaled by 0.900\n");
	ts_buf_release(&b);
	ts_report_advice_csv(&b, &rt, &drv, 1);
	CHECK_STR(b.data, "section,from_m,to_m,action,speed_kmh\n# section 1 (A - B): the drive is "
			  "no driver advice (every speed ceiling scaled by 0.900)\n",
		  "the advice CSV of a drive that is no advice");
	ts_buf_release(&b);
}

int main(void)
{
	check_traps();
	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *t = NULL;
	CHECK(stock && ts_train_build(stock, "el18", &t, &e) == TS_OK, "el18: %s", e.msg);
	if (t) {
		test_run_json(t);
		test_run_text(t);
		test_run_reverse(t);
		test_maxload_json(t);
		test_timetable(t);
		test_timetable_eco_hand(t);
	}
	test_course_csv();
	test_sections_csv();
	test_maxload_check();
	ts_train_free(t);
	ts_stock_free(stock);
	return check_done("test_report");
}
