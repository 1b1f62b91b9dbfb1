/* test_reverse.c - a route run the other way: ts_route_reverse of the demo
 * line equals its hand-mirrored copy field by field, and a run over each
 * gives the same results bit for bit and the same outputs to the last digit
 * but for the chainage, each in its own file's (c' = L - c); the same for
 * Ostsachsen with its CSV profiles, mirrored here row by row as text; and
 * the outputs' chainage and distance run on the demo line by hand. */
#include "check.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static char tmpdir[64];

static struct ts_route *load(const char *path)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_load(path, &r, &e) == TS_OK, "%s: %s", path, e.msg);
	return r;
}

static struct ts_route *reverse(const struct ts_route *in)
{
	struct ts_route *r = NULL;
	struct ts_err e;
	ts_err_init(&e);
	CHECK(ts_route_reverse(in, &r, &e) == TS_OK, "reverse %s: %s", in->file, e.msg);
	return r;
}

/* Bitwise equality: both sides are the same decimal figures of the file
 * (the hand copy) or L - x of exact integers of metres (the function), so
 * every position and value must be the same double, not merely close. */
static void same_pieces(const char *what, const struct ts_piece *a, size_t na,
			const struct ts_piece *b, size_t nb)
{
	CHECK(na == nb, "%s: %zu pieces, the copy has %zu", what, na, nb);
	for (size_t i = 0; i < na && i < nb; i++)
		CHECK(a[i].from_m == b[i].from_m && a[i].value == b[i].value,
		      "%s %zu: from %.17g value %.17g, the copy from %.17g value %.17g", what, i,
		      a[i].from_m, a[i].value, b[i].from_m, b[i].value);
}

static void same_spans(const char *what, const struct ts_span *a, size_t na,
		       const struct ts_span *b, size_t nb)
{
	CHECK(na == nb, "%s: %zu spans, the copy has %zu", what, na, nb);
	for (size_t i = 0; i < na && i < nb; i++)
		CHECK(a[i].from_m == b[i].from_m && a[i].to_m == b[i].to_m &&
		      a[i].value == b[i].value && a[i].N_per_kg == b[i].N_per_kg,
		      "%s %zu: %.17g-%.17g value %.17g, the copy %.17g-%.17g value %.17g", what, i,
		      a[i].from_m, a[i].to_m, a[i].value, b[i].from_m, b[i].to_m, b[i].value);
}

/* Every field but file and reversed (the copy is a file's own route). */
static void same_route(const struct ts_route *a, const struct ts_route *b)
{
	CHECK_STR(a->name, b->name, "name");
	CHECK(a->length_m == b->length_m, "length %.17g, the copy %.17g", a->length_m,
	      b->length_m);
	same_pieces("gradient", a->gradients, a->ngradients, b->gradients, b->ngradients);
	same_pieces("limit", a->limits, a->nlimits, b->limits, b->nlimits);
	same_pieces("other limit", a->limits_other, a->nlimits_other, b->limits_other,
		    b->nlimits_other);
	same_spans("curve", a->curves, a->ncurves, b->curves, b->ncurves);
	same_spans("tunnel", a->tunnels, a->ntunnels, b->tunnels, b->ntunnels);
	same_spans("switch", a->switches, a->nswitches, b->switches, b->nswitches);
	CHECK(a->nstops == b->nstops, "%zu stops, the copy %zu", a->nstops, b->nstops);
	for (size_t i = 0; i < a->nstops && i < b->nstops; i++) {
		CHECK_STR(a->stops[i].name, b->stops[i].name, "stop name");
		CHECK(a->stops[i].at_m == b->stops[i].at_m &&
		      a->stops[i].dwell_s == b->stops[i].dwell_s,
		      "stop %zu at %.17g dwell %g, the copy at %.17g dwell %g", i, a->stops[i].at_m,
		      a->stops[i].dwell_s, b->stops[i].at_m, b->stops[i].dwell_s);
	}
}

/* The lines of a text, split in place: @n of them in @v (at most @max). */
static size_t split_lines(char *s, char **v, size_t max)
{
	size_t n = 0;
	while (s && *s && n < max) {
		v[n++] = s;
		s = strchr(s, '\n');
		if (s)
			*s++ = '\0';
	}
	return n;
}

/* The outputs of the runs @ra over @a (reversed) and @rb over @b (its
 * hand-mirrored copy, a file's own route): the same text, byte for byte,
 * but for what names the chainage, where each gives its own file's, so
 * that c_a = L - c_b.  What may differ: the reversed run's direction line
 * (text) and key (JSON); the stop table's chainage column, printed to 1 m
 * (%.3f km), so a + b within 1e-3 km of L (two roundings of half a unit
 * each); the JSON's chainage_m of the stops, exactly L (the demo's and
 * Ostsachsen's stops lie at whole metres, so L - c is exact and prints as
 * such); the course's last column,
 * chainage_m to 0.1 mm (%.4f), within 1.5e-4 m (1e-4 and the error of the
 * doubles read back). */
static void same_outputs(const struct ts_route *a, const struct ts_route *b,
			 const struct ts_train *t, const struct ts_sim_opts *o,
			 const struct ts_sim_result *ra, const struct ts_sim_result *rb, const char *spec)
{
	double L = a->length_m;
	enum { MAXL = 400000 };
	static char *va[MAXL], *vb[MAXL];
	struct ts_buf xa = TS_BUF_INIT, xb = TS_BUF_INIT;
	/* the text */
	ts_report_run_text(&xa, a, t, o, ra, NULL, NULL, NULL);
	ts_report_run_text(&xb, b, t, o, rb, NULL, NULL, NULL);
	size_t na = split_lines(xa.data, va, MAXL), nb = split_lines(xb.data, vb, MAXL);
	CHECK(na == nb + 1 && na > 1 && !strncmp(va[1], "direction      reverse (", 24),
	      "%s: text of %zu lines, the copy's %zu, line 2 '%s'", spec, na, nb, na > 1 ? va[1] : "");
	size_t table = 0, rows = 0; /* the stop table's header is line table - 1 */
	for (size_t i = 0; na == nb + 1 && i < nb; i++) {
		size_t k = i ? i + 1 : 0; /* the reversed run's line, past its direction line */
		if (!table && !strncmp(vb[i], "stop ", 5))
			table = i + 1;
		if (!strcmp(va[k], vb[i]))
			continue;
		/* stop row s: the name padded to 20, then " %11.3f" the chainage */
		size_t s = table ? i - table : 0, off = 0;
		if (table && s < ra->nstops)
			off = strlen(ra->stops[s].name) < 20 ? 20 : strlen(ra->stops[s].name);
		double ca = NAN, cb = NAN;
		int row = off && strlen(va[k]) > off + 12 && strlen(vb[i]) > off + 12 &&
			  !strncmp(va[k], vb[i], off) && !strcmp(va[k] + off + 12, vb[i] + off + 12) &&
			  sscanf(va[k] + off, "%lf", &ca) == 1 && sscanf(vb[i] + off, "%lf", &cb) == 1;
		CHECK(row && fabs(ca + cb - L / 1000) <= 1e-3,
		      "%s: text line %zu '%s', the copy's '%s' (L %.17g m)", spec, i + 1, va[k],
		      vb[i], L);
		rows += (size_t)row;
	}
	/* every stop row differs: the two chainages c and L - c are the same
	 * only at L / 2, where neither route has a stop */
	CHECK(rows == ra->nstops, "%s: %zu stop rows differ in chainage, want %zu", spec, rows,
	      ra->nstops);
	ts_buf_release(&xa);
	ts_buf_release(&xb);
	/* the JSON */
	ts_report_run_json(&xa, a, t, o, ra, NULL, NULL, NULL);
	ts_report_run_json(&xb, b, t, o, rb, NULL, NULL, NULL);
	na = split_lines(xa.data, va, MAXL);
	nb = split_lines(xb.data, vb, MAXL);
	CHECK(na == nb, "%s: JSON of %zu lines, the copy's %zu", spec, na, nb);
	size_t nchain = 0;
	for (size_t i = 0; i < na && i < nb; i++) {
		if (!strcmp(va[i], vb[i]))
			continue;
		double ca = NAN, cb = NAN;
		if (!strcmp(va[i], "  \"direction\": \"reverse\",") &&
		    !strcmp(vb[i], "  \"direction\": \"forward\","))
			continue;
		int ok = sscanf(va[i], " \"chainage_m\": %lf", &ca) == 1 &&
			 sscanf(vb[i], " \"chainage_m\": %lf", &cb) == 1;
		CHECK(ok && ca + cb == L, "%s: JSON line %zu '%s', the copy's '%s'", spec,
		      i + 1, va[i], vb[i]);
		nchain += (size_t)ok;
	}
	CHECK(nchain == ra->nstops, "%s: %zu stops' chainage_m differ, want %zu", spec, nchain,
	      ra->nstops);
	ts_buf_release(&xa);
	ts_buf_release(&xb);
	/* the course: every column but the last the same text */
	ts_report_course_csv(&xa, a, ra);
	ts_report_course_csv(&xb, b, rb);
	na = split_lines(xa.data, va, MAXL);
	nb = split_lines(xb.data, vb, MAXL);
	CHECK(na == nb && na == ra->ntrace + 1 && na > 2 && !strcmp(va[0], vb[0]),
	      "%s: course of %zu lines, the copy's %zu, %zu trace rows", spec, na, nb, ra->ntrace);
	size_t bad = 0;
	for (size_t i = 1; i < na && i < nb; i++) {
		char *la = strrchr(va[i], ','), *lb = strrchr(vb[i], ',');
		int ok = la && lb && la - va[i] == lb - vb[i] &&
			 !strncmp(va[i], vb[i], (size_t)(la - va[i])) &&
			 fabs(strtod(la + 1, NULL) + strtod(lb + 1, NULL) - L) <= 1.5e-4;
		if (!ok && bad++ < 3)
			CHECK(0, "%s: course row %zu '%s', the copy's '%s'", spec, i, va[i], vb[i]);
	}
	CHECK(bad == 0, "%s: %zu course rows differ", spec, bad);
	ts_buf_release(&xa);
	ts_buf_release(&xb);
}

/* A run over each route; the simulator sees the same doubles in the same
 * order, so the results are the same bits (==, not a tolerance: a
 * difference would mean the reversal or the run depends on something else
 * than the route's figures). */
static void same_run(const struct ts_route *a, const struct ts_route *b, const char *spec)
{
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *train = NULL;
	struct ts_sim *sa = NULL, *sb = NULL;
	struct ts_sim_result ra, rb;
	memset(&ra, 0, sizeof ra);
	memset(&rb, 0, sizeof rb);
	struct ts_err e;
	ts_err_init(&e);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1; /* the course, for the outputs */
	enum ts_status st = ts_train_build(stock, spec, &train, &e);
	if (!st)
		st = ts_sim_new(a, train, &o, &sa, &e);
	if (!st)
		st = ts_sim_run(sa, &ra, &e);
	if (!st)
		st = ts_sim_new(b, train, &o, &sb, &e);
	if (!st)
		st = ts_sim_run(sb, &rb, &e);
	CHECK(st == TS_OK, "%s over %s: %s", spec, a->name, e.msg);
	if (!st) {
		const struct {
			const char *what;
			double a, b;
		} f[] = {
			{"run time", ra.run_time_s, rb.run_time_s},
			{"running time", ra.running_time_s, rb.running_time_s},
			{"distance", ra.distance_m, rb.distance_m},
			{"max speed", ra.max_speed_mps, rb.max_speed_mps},
			{"energy wheel", ra.energy_wheel_J, rb.energy_wheel_J},
			{"energy braking", ra.energy_braking_J, rb.energy_braking_J},
			{"energy regen", ra.energy_regen_J, rb.energy_regen_J},
			{"energy aux", ra.energy_aux_J, rb.energy_aux_J},
			{"energy input", ra.energy_input_J, rb.energy_input_J},
			{"energy resistance", ra.energy_resistance_J, rb.energy_resistance_J},
			{"energy gradient", ra.energy_gradient_J, rb.energy_gradient_J},
			{"energy potential", ra.energy_potential_J, rb.energy_potential_J},
		};
		for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
			CHECK(f[i].a == f[i].b, "%s, %s: %.17g reversed, %.17g the copy", spec,
			      f[i].what, f[i].a, f[i].b);
		CHECK(ra.nstops == rb.nstops, "%s: stops", spec);
		for (size_t i = 0; i < ra.nstops && i < rb.nstops; i++)
			CHECK(ra.stops[i].arrival_s == rb.stops[i].arrival_s &&
			      ra.stops[i].departure_s == rb.stops[i].departure_s &&
			      ra.stops[i].position_m == rb.stops[i].position_m,
			      "%s: stop %zu arrives %.17g, the copy %.17g", spec, i,
			      ra.stops[i].arrival_s, rb.stops[i].arrival_s);
		same_outputs(a, b, train, &o, &ra, &rb, spec);
	}
	ts_sim_result_release(&ra);
	ts_sim_result_release(&rb);
	ts_sim_free(sa);
	ts_sim_free(sb);
	ts_train_free(train);
	ts_stock_free(stock);
}

static void demo(void)
{
	struct ts_route *fwd = load("routes/demo.yaml");
	struct ts_route *copy = load("tests/data/routes/demo_reversed.yaml");
	struct ts_route *rev = fwd ? reverse(fwd) : NULL;
	if (rev && copy) {
		CHECK(rev->reversed == 1 && copy->reversed == 0, "reversed flags %d %d",
		      rev->reversed, copy->reversed);
		same_route(rev, copy);
		/* two hand-checked figures: the bank 18-26 km at +11.5 is
		 * 16-24 km at -11.5 (piece 7), Charlie at 42 - 27.9 = 14.1 km */
		CHECK(rev->gradients[7].from_m == 16000 && rev->gradients[7].value == -11.5,
		      "the bank reversed: %.17g %.17g", rev->gradients[7].from_m,
		      rev->gradients[7].value);
		CHECK(rev->stops[1].at_m == 14100 && rev->stops[1].dwell_s == 45, "Charlie");
		same_run(rev, copy, "el18 + 10*wagon_4x18t");
		same_run(rev, copy, "db_425");
		/* reversing twice gives the file's route back */
		struct ts_route *back = reverse(rev);
		if (back) {
			same_route(back, fwd);
			CHECK(back->reversed == 0, "twice reversed is forward");
		}
		ts_route_free(back);
	}
	ts_route_free(rev);
	ts_route_free(copy);
	ts_route_free(fwd);
}

/* The demo line run the other way from Charlie to Alpha (ts_route_serve of
 * the reversed route, stops 1 to 3), so that its first stop is not at 0:
 * L = 42 km; the run's positions x = 42 - c of the file's chainage c:
 * Charlie 42 - 27.9 = 14.1 km, Bravo 42 - 14.6 = 27.4, Alpha 42 - 0 = 42.
 * The outputs give back c = 42 - x (27.9, 14.6, 0 km) and the distance
 * run x - 14.1 (0, 27.4 - 14.1 = 13.3, 42 - 14.1 = 27.9 km), in the text,
 * the JSON and every row of the course CSV. */
static void chainage(void)
{
	struct ts_route *fwd = load("routes/demo.yaml");
	struct ts_route *rev = fwd ? reverse(fwd) : NULL, *part = NULL;
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_train *train = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.record = 1;
	struct ts_err e;
	ts_err_init(&e);
	enum ts_status st = rev ? ts_route_serve(rev, 1, 3, NULL, &part, &e) : TS_ERR_INPUT;
	if (!st)
		st = ts_train_build(stock, "db_425", &train, &e);
	if (!st)
		st = ts_sim_new(part, train, &o, &sim, &e);
	if (!st)
		st = ts_sim_run(sim, &res, &e);
	CHECK(st == TS_OK, "db_425 from Charlie to Alpha reversed: %s", e.msg);
	if (!st) {
		CHECK(res.nstops == 3 && res.stops[0].position_m == 14100 &&
		      res.stops[1].position_m == 27400 && res.stops[2].position_m == 42000,
		      "the stops at x = 14.1, 27.4, 42 km");
		CHECK(ts_route_chainage(part, 27400) == 14600 &&
		      ts_route_distance_run(part, 27400) == 13300, "Bravo at c = 14.6 km, 13.3 km run");
		struct ts_buf b = TS_BUF_INIT;
		ts_report_run_text(&b, part, train, &o, &res, NULL, NULL, NULL);
		CHECK(strstr(b.data, "\ndirection      reverse (chainage km: the route file's; other "
				     "positions: 42.000 km - chainage)\n") != NULL,
		      "the direction line in:\n%s", b.data);
		CHECK(strstr(b.data, "\nCharlie                   27.900      0.000 ") &&
		      strstr(b.data, "\nBravo                     14.600     13.300 ") &&
		      strstr(b.data, "\nAlpha                      0.000     27.900 "),
		      "the stop table's chainage and run km in:\n%s", b.data);
		ts_buf_release(&b);
		ts_report_run_json(&b, part, train, &o, &res, NULL, NULL, NULL);
		CHECK(strstr(b.data, "\"position_m\": 14100,\n      \"chainage_m\": 27900,\n"
				     "      \"distance_m\": 0,") &&
		      strstr(b.data, "\"position_m\": 27400,\n      \"chainage_m\": 14600,\n"
				     "      \"distance_m\": 13300,") &&
		      strstr(b.data, "\"position_m\": 42000,\n      \"chainage_m\": 0,\n"
				     "      \"distance_m\": 27900,") &&
		      strstr(b.data, "\"direction\": \"reverse\",\n  \"route_length_m\": 42000,"),
		      "the stops' chainage_m and distance_m in:\n%s", b.data);
		ts_buf_release(&b);
		/* every row: chainage_m = 42000 - s_m to the print's 1e-4 m (two
		 * roundings to %.4f by half a unit each; 1.5e-4 for the error of
		 * the doubles read back, as 13744.2187 + 28255.7812 meets 1e-4
		 * exactly), the first at 42000 - 14100 = 27900, the last at
		 * 42000 - 42000 = 0 */
		ts_report_course_csv(&b, part, &res);
		const char *p = b.data ? strchr(b.data, '\n') : NULL;
		size_t rows = 0, bad = 0;
		double first = NAN, last = NAN;
		while (p && p[1]) {
			p++;
			char *end;
			(void)strtod(p, &end); /* t_s */
			double s = strtod(end + 1, NULL);
			const char *q = strchr(p, '\n'), *c = q;
			if (!q)
				break;
			while (c > p && c[-1] != ',')
				c--;
			double ch = strtod(c, NULL);
			if (!(fabs(ch - (42000 - s)) <= 1.5e-4) && bad++ < 3)
				CHECK(0, "course row %zu: s_m %.4f, chainage_m %.4f", rows + 1, s, ch);
			if (!rows)
				first = ch;
			last = ch;
			rows++;
			p = q;
		}
		CHECK(rows == res.ntrace && rows > 2 && bad == 0, "%zu course rows, %zu bad", rows, bad);
		CHECK(first == 27900 && last == 0, "the course from chainage %.4f to %.4f", first, last);
		ts_buf_release(&b);
	}
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(train);
	ts_stock_free(stock);
	ts_route_free(part);
	ts_route_free(rev);
	ts_route_free(fwd);
}

/* Mirror a CSV profile row by row as text: position_m rows p_0 = 0 < p_1 ...
 * (integers of metres) with values v_i become rows L - p_{i+1} (L for the
 * last) in reverse order, the value negated by its sign character when
 * @negate (a gradient) or kept (a limit); comments are dropped. */
static int mirror_csv(const char *in, const char *out, long L, int negate)
{
	FILE *f = fopen(in, "r");
	if (!f)
		return -1;
	char line[256], header[256] = "";
	long pos[1000];
	char val[1000][32];
	size_t n = 0;
	while (fgets(line, sizeof line, f)) {
		if (line[0] == '#' || line[0] == '\n')
			continue;
		if (!header[0]) {
			snprintf(header, sizeof header, "%s", line);
			continue;
		}
		char *comma = strchr(line, ',');
		if (!comma || n >= 1000)
			break;
		pos[n] = strtol(line, NULL, 10);
		snprintf(val[n], sizeof val[n], "%.*s", (int)strcspn(comma + 1, "\r\n"), comma + 1);
		n++;
	}
	fclose(f);
	FILE *g = fopen(out, "w");
	if (!g)
		return -1;
	fputs(header, g);
	for (size_t j = 0; j < n; j++) {
		size_t i = n - 1 - j;
		long end = i + 1 < n ? pos[i + 1] : L;
		const char *v = val[i];
		if (!negate || !strcmp(v, "0"))
			fprintf(g, "%ld,%s\n", L - end, v);
		else if (v[0] == '-')
			fprintf(g, "%ld,%s\n", L - end, v + 1);
		else
			fprintf(g, "%ld,-%s\n", L - end, v);
	}
	fclose(g);
	return (int)n;
}

static void ostsachsen(void)
{
	struct ts_route *fwd = load("routes/ostsachsen.yaml");
	if (!fwd)
		return;
	/* the route's length, 101800 m, from routes/ostsachsen.yaml */
	char a[128], b[128], y[128];
	snprintf(a, sizeof a, "%s/g.csv", tmpdir);
	snprintf(b, sizeof b, "%s/l.csv", tmpdir);
	snprintf(y, sizeof y, "%s/ost_reversed.yaml", tmpdir);
	int ng = mirror_csv("routes/ostsachsen_gradients.csv", a, 101800, 1);
	int nl = mirror_csv("routes/ostsachsen_limits.csv", b, 101800, 0);
	/* 286 gradient and 69 limit pieces (the route file's header) */
	CHECK(ng == 286 && nl == 69, "mirrored %d gradient and %d limit rows", ng, nl);
	FILE *f = fopen(y, "w");
	if (f) {
		fprintf(f, "name: \"%s\"\nlength: 101800 m\n"
			   "gradients: {csv: g.csv}\nspeed_limits: {csv: l.csv}\n"
			   "stops:\n  - {at: 0 m, name: \"%s\"}\n  - {at: 101800 m, name: \"%s\"}\n",
			fwd->name, fwd->stops[1].name, fwd->stops[0].name);
		fclose(f);
	}
	struct ts_route *copy = load(y);
	struct ts_route *rev = reverse(fwd);
	if (rev && copy) {
		same_route(rev, copy);
		same_run(rev, copy, "el18 + 10*wagon_4x18t");
		same_run(rev, copy, "db_425");
	}
	ts_route_free(rev);
	ts_route_free(copy);
	ts_route_free(fwd);
	unlink(a);
	unlink(b);
	unlink(y);
}

/* Limits per direction (tests/data/routes/limit_direction.yaml): 100 km/h,
 * from 3 to 6 km 60 km/h up and 40 km/h down.  Forward: the up list;
 * reversed (L = 10 km): the down list mirrored, [3, 6) -> [10 - 6, 10 - 3)
 * = [4, 7) km at 40 km/h, and the up list kept as the other direction's. */
static void directions(void)
{
	struct ts_route *r = load("tests/data/routes/limit_direction.yaml");
	if (!r)
		return;
	const struct ts_piece up[] = {{0, 100 / 3.6}, {3000, 60 / 3.6}, {6000, 100 / 3.6}};
	const struct ts_piece down[] = {{0, 100 / 3.6}, {3000, 40 / 3.6}, {6000, 100 / 3.6}};
	const struct ts_piece rdown[] = {{0, 100 / 3.6}, {4000, 40 / 3.6}, {7000, 100 / 3.6}};
	const struct ts_piece rup[] = {{0, 100 / 3.6}, {4000, 60 / 3.6}, {7000, 100 / 3.6}};
	/* 100/3.6 is how the unit table converts km/h: the same double */
	same_pieces("up limits", r->limits, r->nlimits, up, 3);
	same_pieces("down limits", r->limits_other, r->nlimits_other, down, 3);
	struct ts_route *rev = reverse(r);
	if (rev) {
		same_pieces("reversed limits", rev->limits, rev->nlimits, rdown, 3);
		same_pieces("reversed other limits", rev->limits_other, rev->nlimits_other, rup, 3);
	}
	ts_route_free(rev);
	/* no direction anywhere: no other list (the demo line) */
	struct ts_route *demo = load("routes/demo.yaml");
	if (demo)
		CHECK(!demo->limits_other && demo->nlimits_other == 0, "demo: one list of limits");
	ts_route_free(demo);
	ts_route_free(r);
}

int main(void)
{
	check_traps();
	snprintf(tmpdir, sizeof tmpdir, "/tmp/ts_reverse_XXXXXX");
	if (!mkdtemp(tmpdir)) {
		CHECK(0, "mkdtemp");
		return check_done("reverse");
	}
	demo();
	ostsachsen();
	directions();
	chainage();
	rmdir(tmpdir);
	return check_done("reverse");
}
