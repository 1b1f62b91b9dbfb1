/* fuzz_timetable.c - libFuzzer target: timetable files through
 * ts_timetable_load, then ts_timetable_route over the demo route (stops
 * served and passed, either direction) and the clock format of every time. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static struct ts_route *demo;
	struct ts_err e;
	if (!demo) {
		ts_err_init(&e);
		if (ts_route_load(FUZZ_TOP "/routes/demo.yaml", &demo, &e)) {
			fprintf(stderr, "fuzz: %s\n", e.msg);
			abort();
		}
	}
	char path[512];
	fuzz_write("tt.yaml", data, size, path, sizeof path);
	ts_err_init(&e);
	struct ts_timetable *t = (struct ts_timetable *)1;
	enum ts_status st = ts_timetable_load(path, &t, &e);
	fuzz_check_status(st, t, &e);
	if (st)
		return 0;
	FUZZ_ASSERT(t->nstops >= 2 && t->name[0] && t->train[0] && t->route[0]);
	double last = -1;
	for (size_t i = 0; i < t->nstops; i++) {
		const struct ts_tt_stop *s = &t->stops[i];
		char clk[32];
		FUZZ_ASSERT(i == 0 ? isnan(s->arrive_s) : isfinite(s->arrive_s));
		/* a stop between without depart or dwell departs as the route says,
		 * known once bound */
		FUZZ_ASSERT(i + 1 == t->nstops || s->dwell_from_route ? isnan(s->depart_s)
								      : isfinite(s->depart_s));
		if (i) {
			FUZZ_ASSERT(s->arrive_s > last);
			last = s->arrive_s;
			ts_clock(clk, sizeof clk, s->arrive_s);
		}
		if (i + 1 < t->nstops && !s->dwell_from_route) {
			FUZZ_ASSERT(s->depart_s >= last);
			last = s->depart_s;
			ts_clock(clk, sizeof clk, s->depart_s);
			FUZZ_ASSERT(strlen(clk) >= 8);
		}
	}
	FUZZ_ASSERT(isfinite(t->supplement_percent) && t->supplement_percent >= 0);
	FUZZ_ASSERT(isfinite(t->supplement_s_per_100km) && t->supplement_s_per_100km >= 0);
	for (size_t q = 0; q < t->npasses; q++) {
		FUZZ_ASSERT(isfinite(t->passes[q].pass_s) && t->passes[q].after + 1 < t->nstops);
		FUZZ_ASSERT(q == 0 || t->passes[q].after >= t->passes[q - 1].after);
	}
	ts_err_init(&e);
	struct ts_route *run = (struct ts_route *)1;
	st = ts_timetable_route(t, demo, 0, &run, &e);
	FUZZ_ASSERT(st == TS_OK || (e.status == st && e.msg[0]));
	FUZZ_ASSERT(st ? run == NULL : run != NULL);
	if (!st) {
		/* the run's route serves exactly the timetable's stops, in order,
		 * and passes the others between */
		FUZZ_ASSERT(run->nstops == t->nstops && run->npasses + run->nstops <= demo->nstops);
		for (size_t i = 0; i < t->nstops; i++) {
			FUZZ_ASSERT(!strcmp(run->stops[i].name, t->stops[i].name));
			FUZZ_ASSERT(i + 1 == t->nstops || isfinite(t->stops[i].depart_s));
		}
		for (size_t q = 0; q < t->npasses; q++)
			FUZZ_ASSERT(t->passes[q].route_pass < run->npasses &&
				    !strcmp(run->passes[t->passes[q].route_pass].name,
					    t->passes[q].name));
		ts_route_free(run);
	}
	ts_timetable_free(t);
	return 0;
}
