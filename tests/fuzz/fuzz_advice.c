/* fuzz_advice.c - libFuzzer target: advice files (the advice CSV or JSON)
 * through ts_advice_load against the demo route; a plan that loads keeps
 * every promise of advice.h, and its stretches written as the advice CSV
 * (ts_report_advice_csv) read back as the same stretches, a section
 * without advice as one power stretch over it (the minimum-time drive). */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The promises of struct ts_advice_plan for @rt. */
static void check_plan(const struct ts_advice_plan *p, const struct ts_route *rt)
{
	FUZZ_ASSERT(p->nsections == rt->nstops - 1 && p->drives && p->file);
	FUZZ_ASSERT(p->nstretches >= 1 && p->nstretches <= TS_ADVICE_MAX_STRETCHES);
	size_t k = 0, advised = 0;
	double last = -INFINITY;
	for (size_t i = 0; i < p->nsections; i++) {
		const struct ts_drive *d = &p->drives[i];
		FUZZ_ASSERT(d->nadvice == 0 ? d->advice == NULL : d->advice == p->stretches + k);
		FUZZ_ASSERT(d->ceiling_scale == 1 && d->cruise_mps == 0 && isinf(d->coast_from_m));
		advised += d->nadvice > 0;
		for (size_t j = 0; j < d->nadvice; j++, k++) {
			const struct ts_advice *a = &p->stretches[k];
			FUZZ_ASSERT(a->from_m >= rt->stops[i].at_m && a->to_m <= rt->stops[i + 1].at_m);
			FUZZ_ASSERT(a->from_m < a->to_m && a->from_m >= last);
			FUZZ_ASSERT((unsigned)a->action <= TS_ACT_BRAKE);
			FUZZ_ASSERT(a->speed_mps >= 0 && a->speed_mps <= 600 / 3.6 * (1 + 1e-12));
			last = a->to_m;
		}
	}
	FUZZ_ASSERT(k == p->nstretches && advised == p->nadvised);
}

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
	fuzz_write("advice", data, size, path, sizeof path);
	ts_err_init(&e);
	struct ts_advice_plan *p = (struct ts_advice_plan *)1;
	enum ts_status st = ts_advice_load(path, demo, &p, &e);
	fuzz_check_status(st, p, &e);
	if (st)
		return 0;
	check_plan(p, demo);
	/* written and read back: every stretch of 1 mm or more, and one for
	 * each section without advice */
	struct ts_buf b = TS_BUF_INIT;
	ts_report_advice_csv(&b, demo, p->drives, p->nsections);
	FUZZ_ASSERT(!b.failed && b.data);
	size_t shown = p->nsections - p->nadvised;
	for (size_t k = 0; k < p->nstretches; k++)
		shown += !ts_advice_too_short(&p->stretches[k]);
	char again[512];
	fuzz_write("again.csv", (const uint8_t *)b.data, b.len, again, sizeof again);
	ts_err_init(&e);
	struct ts_advice_plan *q = NULL;
	st = ts_advice_load(again, demo, &q, &e);
	if (shown) {
		if (st)
			fprintf(stderr, "fuzz: read back: %s\n", e.msg);
		FUZZ_ASSERT(st == TS_OK && q->nstretches == shown);
		check_plan(q, demo);
	}
	ts_advice_free(q);
	ts_buf_release(&b);
	ts_advice_free(p);
	return 0;
}
