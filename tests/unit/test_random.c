/* test_random.c - randomized invariants of the simulator: random but valid
 * routes (built in memory) and trains (shipped and random vehicles), each
 * run checked against what every run must satisfy, and for some cases the
 * maxload answer checked by simulation.
 *
 * Every run: the speed never exceeds the ceiling with the train-length rule
 * (recomputed here by brute force from the route's limits, the train length
 * and its maximum speed) by more than 0.01 km/h; the train stops within
 * 1 cm of every stop; time never goes backwards; no NaN or infinity in the
 * course; the energy balance W_wheel - W_brake = W_res + W_pot + W_kin
 * closes within 1e-6 of the energy turned over; a stall is TS_ERR_PHYSICS
 * with a place on the route; no run takes more than 2 s (wall clock; 6 s
 * under the sanitizers); the course stays between the first and the last
 * stop (the head never more than the 1 cm stop tolerance beyond the last,
 * never before the first); the moving time lies within the bounds of
 * run_bounds.h (at least the distance over the highest speed allowed; at
 * most the time of the profile of the weakest acceleration and braking
 * under the lowest limit).  maxload cases: the answer + 1 % fails and - 1 %
 * passes.
 *
 * Every run is also compared with a reference that computes it another way
 * (ref_course.h: RK4 integration in distance of the model as the
 * documentation states it, with no call into the library's physics,
 * profiles or solver; the vehicles read by ref_stock.h from the YAML text
 * the generator wrote, or from the shipped files).  Where both complete,
 * the moving time, the run time, and the wheel, braking, regenerated and
 * input energy, in total and per section, agree to 1e-4 (REF_RTOL) of the
 * reference's figure (a figure near zero to 1e-6 of the work turned over
 * and 1 J, the input energy, a difference, to 1e-4 of its terms); a run
 * that cannot start, stalls or is refused for braking curves it cannot
 * follow must fail alike in the reference, in the same section, and the
 * sections before agree; a run that fails for what the reference does not
 * model (the minimum-speed rule of maxload's runs) is compared up to the
 * section that fails.  Vehicles or forms the reader does not know are not
 * compared, and counted (none now: every case is compared).
 *
 * Environment: TS_RANDOM_CASES (default 500), TS_RANDOM_CASE=N (that case
 * only), TS_RANDOM_SEED (base seed), TS_RANDOM_HUGE=1 (the 10^6-section
 * routes; make sweep), TS_RANDOM_STRICT=1 (known failures count),
 * TS_RANDOM_PRINT=1 (print every case), TS_RANDOM_REF_DEBUG=1 (every
 * difference from the reference above 1e-6, and why a run is not compared),
 * TS_RANDOM_REF_DUMP=1 (the reference's figures, to compare builds of it
 * with finer steps: -DREF_HMAX=0.25 -DREF_HCURVE=0.25 -DREF_HMIN=1e-4
 * -DREF_GRADE=0.02).  A failing case is printed compactly and written as
 * files to run again with the command printed beside it. */
#include "check.h"

#include <dirent.h>
#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "trainsim/trainsim.h"
#include "ref_course.h"
#include "run_bounds.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
#define RUN_LIMIT_S 6.0 /* the sanitizers make a run about three times slower */
#else
#define RUN_LIMIT_S 2.0
#endif
#define ALARM_S 30      /* a run still going after this long hangs: print the case, abort */

/* ---- xorshift64* (Vigna 2016): small, fast, the same on every platform ---- */

static uint64_t rng;

static uint64_t rnd64(void)
{
	rng ^= rng >> 12;
	rng ^= rng << 25;
	rng ^= rng >> 27;
	return rng * 0x2545F4914F6CDD1DULL;
}

static double urand(void) /* [0, 1) */
{
	return (double)(rnd64() >> 11) * 0x1.0p-53;
}

static double uni(double a, double b)
{
	return a + (b - a) * urand();
}

static double loguni(double a, double b)
{
	return a * exp(log(b / a) * urand());
}

static int irand(int n) /* 0 .. n-1 */
{
	return (int)(rnd64() % (uint64_t)n);
}

static double round_to(double x, double q)
{
	return q * floor(x / q + 0.5);
}

/* ---- one case ---- */

struct gcase {
	unsigned idx;
	uint64_t seed;
	struct ts_route *route;
	char spec[256];
	char loco[2048], wagon[2048];  /* YAML of the random vehicles ("" when unused) */
	enum ts_mass_model mass_model;
	int maxload;                   /* check maxload on this case */
	char ml_locos[64], ml_wagon[64];
	double min_speed_kmh;          /* maxload: the minimum-speed rule (0: none) */
	int force_brake;               /* every vehicle states a braking force */
};

static char tmpdir[128];
static const struct gcase *current; /* for the signal handlers */
static int huge_mode, seed_is_default;
/* Each case runs twice: at CVODE's default tolerance (trainsim run's), with
 * the energy balance to 1e-5, and at rtol 1e-9 (as test_sim.c checks its
 * invariants) with the balance to 1e-6; TS_RANDOM_RTOL replaces the first. */
static double rtol = 1e-8;
#define RTOL_TIGHT 1e-9
#define DEFAULT_SEED 0x7472616E6573696DULL /* "trainsim" */

static void print_case(const struct gcase *c);

static sigjmp_buf case_jmp;
static volatile sig_atomic_t case_jmp_armed;

/* A NaN born in the simulator (the traps are on) fails its case, and the
 * sweep goes on with the next (what that case allocated is lost); a crash
 * or a hang ends the program. */
static void on_signal(int sig)
{
	if (sig == SIGFPE && case_jmp_armed) {
		case_jmp_armed = 0;
		siglongjmp(case_jmp, 1);
	}
	printf("FAIL %s in case %u\n", sig == SIGALRM ? "hang (alarm)" : "crash (signal)",
	       current ? current->idx : 0);
	if (current)
		print_case(current);
	fflush(stdout);
	signal(SIGABRT, SIG_DFL);
	abort();
}

/* positions: @n sorted values in (lo, hi), at least @gap apart and from the ends */
static int sorted_positions(double *x, int n, double lo, double hi, double gap)
{
	for (int tries = 0; tries < 100; tries++) {
		for (int i = 0; i < n; i++)
			x[i] = round_to(uni(lo, hi), 0.001);
		for (int i = 1; i < n; i++)
			for (int j = i; j > 0 && x[j] < x[j - 1]; j--) {
				double t = x[j];
				x[j] = x[j - 1];
				x[j - 1] = t;
			}
		int ok = 1;
		for (int i = 0; i < n; i++) {
			double prev = i ? x[i - 1] : lo;
			if (x[i] - prev < gap)
				ok = 0;
		}
		if (n && hi - x[n - 1] < gap)
			ok = 0;
		if (ok)
			return 1;
	}
	return 0;
}

static struct ts_route *gen_route(void)
{
	struct ts_route *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	snprintf(r->name, sizeof r->name, "random");
	snprintf(r->file, sizeof r->file, "random.yaml");
	/* gradients: 1 to 12 sections of 1 m to 20 km, -40 .. +40 permille */
	size_t ng = 1 + (size_t)irand(12);
	r->gradients = calloc(ng, sizeof *r->gradients);
	double s = 0;
	for (size_t i = 0; i < ng; i++) {
		r->gradients[i].from_m = s;
		r->gradients[i].value = irand(5) == 0 ? 0 : round_to(uni(-40, 40), 0.1);
		s += round_to(loguni(1, 20000), 0.001);
	}
	r->ngradients = ng;
	r->length_m = s;
	double L = s;
	/* speed limits 20 .. 300 km/h */
	int nl = 1 + irand(8);
	double x[16];
	if (L < 4 * nl || !sorted_positions(x, nl - 1, 0, L, 1))
		nl = 1;
	r->limits = calloc((size_t)nl, sizeof *r->limits);
	for (int i = 0; i < nl; i++) {
		r->limits[i].from_m = i ? x[i - 1] : 0;
		r->limits[i].value = round_to(uni(20, 300), 5) / 3.6;
	}
	r->nlimits = (size_t)nl;
	/* curves from 150 m up, tunnels, sometimes a switch */
	int nc = irand(6);
	if (L < 10 * nc || !sorted_positions(x, 2 * nc, 0, L, 1))
		nc = 0;
	r->curves = calloc((size_t)nc + 1, sizeof *r->curves);
	for (int i = 0; i < nc; i++)
		r->curves[i] = (struct ts_span){x[2 * i], x[2 * i + 1], round_to(loguni(150, 5000), 1), 0};
	r->ncurves = (size_t)nc;
	int nt = irand(3);
	if (L < 10 * nt || !sorted_positions(x, 2 * nt, 0, L, 1))
		nt = 0;
	r->tunnels = calloc((size_t)nt + 1, sizeof *r->tunnels);
	for (int i = 0; i < nt; i++)
		r->tunnels[i] = (struct ts_span){x[2 * i], x[2 * i + 1], round_to(uni(1, 2.5), 0.1), 0};
	r->ntunnels = (size_t)nt;
	int nw = irand(5) == 0 && L > 20 && sorted_positions(x, 2, 0, L, 1);
	r->switches = calloc(2, sizeof *r->switches);
	if (nw)
		r->switches[0] = (struct ts_span){x[0], x[1], round_to(uni(0.2, 2), 0.1), 0};
	r->nswitches = (size_t)nw;
	/* stops: the ends and up to 4 between, 1 m apart at least */
	int ns = 2 + irand(5);
	if (L < 4 * ns || !sorted_positions(x, ns - 2, 0, L, 1))
		ns = 2;
	r->stops = calloc((size_t)ns, sizeof *r->stops);
	for (int i = 0; i < ns; i++) {
		r->stops[i].at_m = i == 0 ? 0 : i == ns - 1 ? L : x[i - 1];
		r->stops[i].dwell_s = i && i < ns - 1 && irand(2) ? round_to(uni(20, 120), 1) : 0;
		snprintf(r->stops[i].name, sizeof r->stops[i].name, "S%d", i);
	}
	r->nstops = (size_t)ns;
	return r;
}

/* ---- random vehicles, as files (the same parser as every vehicle) ---- */

static int put(char *buf, size_t n, size_t *len, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));
static int put(char *buf, size_t n, size_t *len, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int k = vsnprintf(buf + *len, n - *len, fmt, ap);
	va_end(ap);
	if (k > 0 && (size_t)k < n - *len)
		*len += (size_t)k;
	return k;
}

/* A traction unit within physical ranges; @force_brake gives it a braking force. */
static void gen_loco(char *b, size_t n, int force_brake)
{
	size_t l = 0;
	int mu = irand(4) == 0;
	double mass = round_to(uni(40, 130), 0.1);
	int axles = irand(3) == 0 ? 6 : 4;
	put(b, n, &l, "id: rloco\nname: random traction unit\nkind: %s\n",
	    mu ? "multiple_unit" : "locomotive");
	put(b, n, &l, "mass: %g t\naxles: %d\ndriven_axles: %d\n", mass, axles,
	    mu ? axles / 2 : axles);
	put(b, n, &l, "length: %g m\nmax_speed: %g km/h\nrotating_mass_factor: %g\n",
	    round_to(uni(12, mu ? 70 : 25), 0.1), round_to(uni(80, 250), 5),
	    round_to(uni(1.04, 1.25), 0.01));
	switch (irand(3)) {
	case 0:
		put(b, n, &l, "resistance: {form: specific, a: %g permille, c_per_100kmh2: %g permille}\n",
		    round_to(uni(1, 3), 0.1), round_to(uni(1, 6), 0.1));
		break;
	case 1:
		put(b, n, &l, "resistance: {form: wende, a_driven: %g permille, a_carrying: %g "
		    "permille, c_per_100kmh2: %g permille}\n", round_to(uni(2, 4), 0.1),
		    round_to(uni(1, 2), 0.1), round_to(uni(1, 6), 0.1));
		break;
	default:
		put(b, n, &l, "resistance: {form: davis, a: %g N, b: %g N/(m/s), c: %g N/(m/s)^2}\n",
		    round_to(uni(500, 3000), 1), round_to(uni(5, 60), 1), round_to(uni(2, 12), 0.1));
	}
	double se = round_to(uni(80, 450), 1);
	int diesel = irand(3) == 0;
	put(b, n, &l, "traction:\n  starting_effort: %g kN\n  power: %g MW\n", se,
	    round_to(uni(0.4, 8), 0.01));
	if (irand(2))
		put(b, n, &l, "  tractive_effort: [[0 km/h, %g kN], [%g km/h, %g kN]]\n", se,
		    round_to(uni(30, 150), 1), round_to(se * uni(0.3, 0.9), 1));
	put(b, n, &l, "  efficiency: %g\n  energy: %s\n", round_to(uni(0.3, 0.95), 0.01),
	    diesel ? "diesel" : "electric");
	switch (irand(4)) {
	case 0:
		put(b, n, &l, "adhesion: chapter\n");
		break;
	case 1:
		put(b, n, &l, "adhesion: %g\n", round_to(uni(0.15, 0.4), 0.01));
		break;
	default:
		put(b, n, &l, "adhesion: curtius-kniffler\n");
	}
	put(b, n, &l, "auxiliary_power: %g kW\n", round_to(uni(0, 300), 1));
	if (force_brake)
		put(b, n, &l, "braking: {deceleration: %g m/s2, force: %g kN}\n",
		    round_to(uni(0.3, 1.2), 0.01), round_to(mass * uni(0.5, 1.2), 1));
	else
		put(b, n, &l, "braking: {deceleration: %g m/s2}\n", round_to(uni(0.3, 1.2), 0.01));
	if (!diesel && irand(2))
		put(b, n, &l, "regenerative_braking: {force: %g kN, power: %g MW, efficiency: %g}\n",
		    round_to(uni(50, 300), 1), round_to(uni(1, 6), 0.1), round_to(uni(0.6, 0.9), 0.01));
}

static void gen_wagon(char *b, size_t n, int force_brake)
{
	size_t l = 0;
	int coach = irand(3) == 0;
	double tare = round_to(uni(10, 45), 0.1);
	int axles = 2 * (1 + irand(3));
	put(b, n, &l, "id: rwagon\nname: random trailer\nkind: %s\nmass: %g t\n",
	    coach ? "coach" : "wagon", tare);
	if (irand(2))
		put(b, n, &l, "load: %g t\n", round_to(uni(0, 15 * axles), 0.1));
	put(b, n, &l, "axles: %d\nlength: %g m\nmax_speed: %g km/h\nrotating_mass_factor: %g\n",
	    axles, round_to(uni(8, 28), 0.1), round_to(uni(80, 200), 5),
	    round_to(uni(1.02, 1.12), 0.01));
	switch (irand(3)) {
	case 0:
		put(b, n, &l, "resistance: {form: strahl, a: %g permille, c_per_100kmh2: %g permille}\n",
		    round_to(uni(1, 6), 0.1), round_to(uni(0.5, 8), 0.1));
		break;
	case 1:
		put(b, n, &l, "resistance: {form: sauthoff, a: %g permille, b_per_100kmh: %g permille, "
		    "c_per_100kmh2: %g permille}\n", round_to(uni(1, 2), 0.1),
		    round_to(uni(0, 1), 0.1), round_to(uni(0.5, 3), 0.1));
		break;
	default:
		put(b, n, &l, "resistance: {form: davis, a: %g N, b: %g N/(m/s), c: %g N/(m/s)^2}\n",
		    round_to(uni(200, 1500), 1), round_to(uni(2, 20), 1), round_to(uni(0.5, 6), 0.1));
	}
	if (force_brake)
		put(b, n, &l, "braking: {force: %g kN}\n", round_to(tare * uni(0.6, 1.5), 1));
	else if (irand(2))
		put(b, n, &l, "braking: {deceleration: %g m/s2}\n", round_to(uni(0.3, 1.0), 0.01));
}

static void gen_train(struct gcase *c)
{
	/* shipped trains: locomotives, then a count (or a mass) of one trailer */
	static const char *const shipped[][3] = {
		{"el18", "*wagon_4x18t", ""}, {"db_425", "", ""}, {"2*db_642", "", ""},
		{"class_66", "*facs_124", ""}, {"db_v90", "*db_bpmz", ""},
		{"el18", "*db_bpmz", " + db_dbpza_682"}, {"2*el18", "t*wagon_4x18t", ""},
		{"db_642 + db_425", "", ""}};
	c->loco[0] = c->wagon[0] = '\0';
	int kind = irand(10);
	if (kind < 4) {
		int k = irand(8);
		int count = k == 6 ? 100 * (1 + irand(20)) : 1 + irand(k == 0 || k == 3 ? 30 : 8);
		if (shipped[k][1][0])
			snprintf(c->spec, sizeof c->spec, "%s + %d%s%s", shipped[k][0], count,
				 shipped[k][1], shipped[k][2]);
		else
			snprintf(c->spec, sizeof c->spec, "%s", shipped[k][0]);
		return;
	}
	int force = irand(3) == 0;
	c->force_brake = force;
	gen_loco(c->loco, sizeof c->loco, force);
	int nloco = 1 + irand(3);
	switch (irand(4)) {
	case 0:
		snprintf(c->spec, sizeof c->spec, "%d*rloco", nloco);
		break;
	case 1:
		gen_wagon(c->wagon, sizeof c->wagon, force);
		snprintf(c->spec, sizeof c->spec, "%d*rloco + %gt*rwagon", nloco,
			 round_to(loguni(20, 3000), 0.1));
		break;
	default:
		gen_wagon(c->wagon, sizeof c->wagon, force);
		snprintf(c->spec, sizeof c->spec, "%d*rloco + %d*rwagon", nloco, 1 + irand(30));
	}
}

/* ---- writing a case out, to run it again with trainsim ---- */

static void write_route_yaml(FILE *f, const struct ts_route *r)
{
	fprintf(f, "name: %s\nlength: %.17g m\ngradients:\n", r->name, r->length_m);
	for (size_t i = 0; i < r->ngradients; i++)
		fprintf(f, "  - {from: %.17g m, gradient: %.17g permille}\n", r->gradients[i].from_m,
			r->gradients[i].value);
	fprintf(f, "speed_limits:\n");
	for (size_t i = 0; i < r->nlimits; i++)
		fprintf(f, "  - {from: %.17g m, limit: %.17g m/s}\n", r->limits[i].from_m,
			r->limits[i].value);
	const struct ts_span *sp[3] = {r->curves, r->tunnels, r->switches};
	size_t nsp[3] = {r->ncurves, r->ntunnels, r->nswitches};
	const char *key[3] = {"curves", "tunnels", "switches"};
	const char *vk[3] = {"radius", "factor", "resistance"};
	const char *vu[3] = {" m", "", " permille"};
	for (int k = 0; k < 3; k++) {
		if (!nsp[k])
			continue;
		fprintf(f, "%s:\n", key[k]);
		for (size_t i = 0; i < nsp[k]; i++)
			fprintf(f, "  - {from: %.17g m, to: %.17g m, %s: %.17g%s}\n", sp[k][i].from_m,
				sp[k][i].to_m, vk[k], sp[k][i].value, vu[k]);
	}
	fprintf(f, "stops:\n");
	for (size_t i = 0; i < r->nstops; i++)
		fprintf(f, "  - {at: %.17g m, name: %s, dwell: %g s}\n", r->stops[i].at_m,
			r->stops[i].name, r->stops[i].dwell_s);
}

static void write_text(const char *dir, const char *name, const char *text)
{
	char path[512];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

static void print_case(const struct gcase *c)
{
	const struct ts_route *r = c->route;
	printf("  case %u (seed 0x%016llx): train '%s', %s mass, %s, route %.3f km\n",
	       c->idx, (unsigned long long)c->seed, c->spec,
	       c->mass_model == TS_MASS_POINT ? "point" : "strip",
	       c->force_brake ? "braking forces" : "service deceleration", r->length_m / 1000);
	printf("  gradients (m:permille)");
	for (size_t i = 0; i < r->ngradients; i++)
		printf(" %g:%g", r->gradients[i].from_m, r->gradients[i].value);
	printf("\n  limits (m:km/h)");
	for (size_t i = 0; i < r->nlimits; i++)
		printf(" %g:%g", r->limits[i].from_m, r->limits[i].value * 3.6);
	printf("\n  curves (m-m:R)");
	for (size_t i = 0; i < r->ncurves; i++)
		printf(" %g-%g:%g", r->curves[i].from_m, r->curves[i].to_m, r->curves[i].value);
	printf("  tunnels");
	for (size_t i = 0; i < r->ntunnels; i++)
		printf(" %g-%g:%g", r->tunnels[i].from_m, r->tunnels[i].to_m, r->tunnels[i].value);
	printf("  switches");
	for (size_t i = 0; i < r->nswitches; i++)
		printf(" %g-%g:%g", r->switches[i].from_m, r->switches[i].to_m, r->switches[i].value);
	printf("\n  stops (m/dwell s)");
	for (size_t i = 0; i < r->nstops; i++)
		printf(" %g/%g", r->stops[i].at_m, r->stops[i].dwell_s);
	printf("\n");
	const char *veh[2] = {c->loco, c->wagon}, *vname[2] = {"rloco", "rwagon"};
	for (int k = 0; k < 2; k++) {
		if (!veh[k][0])
			continue;
		printf("  %s.yaml:", vname[k]);
		for (const char *p = veh[k]; *p; p++)
			if (*p == '\n')
				printf(p[1] ? " | " : "");
			else
				putchar(*p);
		printf("\n");
	}
	/* the files, to run it again (kept: not under the test's scratch directory) */
	char dir[256];
	snprintf(dir, sizeof dir, "%s/trainsim_random_case_%u", getenv("TMPDIR") ? getenv("TMPDIR")
		 : "/tmp", c->idx);
	if (mkdir(dir, 0777) && errno != EEXIST)
		return;
	char path[512];
	snprintf(path, sizeof path, "%s/route.yaml", dir);
	FILE *f = fopen(path, "w");
	if (!f)
		return;
	write_route_yaml(f, r);
	fclose(f);
	if (c->loco[0])
		write_text(dir, "rloco.yaml", c->loco);
	if (c->wagon[0])
		write_text(dir, "rwagon.yaml", c->wagon);
	char cmd[1024];
	snprintf(cmd, sizeof cmd, "cp rolling_stock/*.yaml '%s'/ 2>/dev/null", dir);
	if (system(cmd) != 0)
		printf("  (could not copy rolling_stock/ to %s)\n", dir);
	printf("  again: TS_RANDOM_CASE=%u build/tests/test_random\n"
	       "     or: build/trainsim run --stock %s --route %s/route.yaml --train '%s'%s\n",
	       c->idx, dir, dir, c->spec, c->mass_model == TS_MASS_POINT ? " --mass-model point" : "");
}

/* ---- the invariants ---- */

/* The lowest limit over [s - L, s] and the train's own maximum: the
 * train-length rule by brute force, as tests/unit/test_sim.c does. */
static double ceiling_brute(const struct ts_route *r, double s, double L, double vmax)
{
	double c = vmax;
	for (size_t k = 0; k < r->nlimits; k++) {
		double a = r->limits[k].from_m;
		double b = k + 1 < r->nlimits ? r->limits[k + 1].from_m : INFINITY;
		if (a <= s && b > s - L && r->limits[k].value < c)
			c = r->limits[k].value;
	}
	return c;
}

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int case_failed;
static char last_msg[1024];  /* of the last run, for messages about it */
static double slowest_s;
static unsigned slowest_case;
static int nstalls, nruns_ok, nmaxload, nbounded;

/* Cases that fail for a simulator or optimizer bug already reported (with
 * the default seed): their failures print as KNOWN and do not count, unless
 * TS_RANDOM_STRICT=1.  A letter names the bug in test_random_known.h:
 * (none now: the braking work under the braking-force model, W, off by up
 * to 1.4e-2 of a section where a CVODE step crossed a kink of its
 * integrands, was fixed by cutting each braking step's Gauss sum there,
 * quad_cuts() in src/sim_drive.c; its cases 73, 268, 392 and 500 are in the
 * default set, and 574, 678, 722 and 823 below).
 * The cases that once failed run in every `make test` (below,
 * past the first TS_RANDOM_CASES): a start-limited maxload answer whose
 * train crept off at walking pace and stalled a few metres on (365, 821,
 * 905, 1073, 2309, 2549), "no progress" at 0.001 km/h instead of a stall
 * (1949), braking-force trains stopping 1 to 2 cm off far from the origin
 * (2524, 2965), a NaN from a braking curve traced into a descent the brakes
 * cannot hold (2745), an energy balance off by 1.6e-5 over a step across a
 * kink of an effort table (2675), and an uninitialised root function (1209,
 * 1525, 2204), braking work under the braking-force model across kinks of
 * its integrands inside one CVODE step (574, 678, 722, 823). */
static const unsigned regression_cases[] = {365,  574,  678,  722,  821,  823,  905,  1073,
					    1209, 1525, 1949, 2204, 2309, 2524, 2549, 2675,
					    2745, 2965};
struct known {
	unsigned idx;
	char bug;
};
static const struct known known_cases[] = {
#include "test_random_known.h"
	{(unsigned)-1, 0} /* the end */
};
static int strict, known_hits;
static char current_known;

static void case_fail(int line, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void case_fail(int line, const char *fmt, ...)
{
	case_failed = 1;
	if (current_known && !strict) {
		known_hits++;
		printf("KNOWN (%c) ", current_known);
	} else {
		check_failed++;
		printf("FAIL %s:%d: ", __FILE__, line);
	}
	va_list ap;
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
}

#define CASE_CHECK(cond, ...)                                                   \
	do {                                                                    \
		if (cond)                                                       \
			check_passed++;                                         \
		else                                                            \
			case_fail(__LINE__, __VA_ARGS__);                       \
	} while (0)

static int row_finite(const struct ts_trace_row *w)
{
	return isfinite(w->t_s) && isfinite(w->s_m) && isfinite(w->v_mps) && isfinite(w->a_mps2) &&
	       isfinite(w->effort_N) && isfinite(w->brake_N) && isfinite(w->w_train_permille) &&
	       isfinite(w->w_gradient_permille) && isfinite(w->w_curve_permille) &&
	       isfinite(w->power_W) && isfinite(w->energy_J);
}

/* ---- the reference run (ref_course.h) ---- */

/* the shipped vehicles' files as text, for ref_stock.h */
#define NSHIPPED_MAX 32
static char *shipped_text[NSHIPPED_MAX];
static char shipped_id[NSHIPPED_MAX][64];
static size_t nshipped;

static const char *vehicle_text(const char *id, void *ctx)
{
	const struct gcase *c = ctx;
	if (!strcmp(id, "rloco"))
		return c->loco[0] ? c->loco : NULL;
	if (!strcmp(id, "rwagon"))
		return c->wagon[0] ? c->wagon : NULL;
	for (size_t i = 0; i < nshipped; i++)
		if (!strcmp(shipped_id[i], id))
			return shipped_text[i];
	return NULL;
}

/* the reference of the last (case, spec): both tolerances of a case's run share it */
static struct {
	int valid;
	unsigned idx;
	char spec[256];
	struct ref_result r;
} refc;
static struct ref_train ref_train_buf;
static double ref_time_s;
static int nref_runs, nref_fails, nref_partial, nref_skipped, nref_cases, nref_case_done;

static const struct ref_result *reference_of(const struct gcase *c, const char *spec)
{
	if (refc.valid && refc.idx == c->idx && !strcmp(refc.spec, spec))
		return &refc.r;
	ref_result_release(&refc.r);
	double t0 = now_s();
	refc.valid = 1;
	refc.idx = c->idx;
	snprintf(refc.spec, sizeof refc.spec, "%s", spec);
	if (ref_train_read(spec, vehicle_text, (void *)c, &ref_train_buf)) {
		memset(&refc.r, 0, sizeof refc.r);
		refc.r.status = REF_UNMODELLED;
		snprintf(refc.r.why, sizeof refc.r.why, "%s", ref_train_buf.why);
	} else {
		ref_course_run(c->route, &ref_train_buf, c->mass_model == TS_MASS_POINT, &refc.r);
	}
	ref_time_s += now_s() - t0;
	if (getenv("TS_RANDOM_REF_DUMP")) {
		printf("REFDUMP %u %d %.12g %.12g %.12g %.12g %.12g\n", c->idx, refc.r.status,
		       refc.r.running_s, refc.r.wheel_J, refc.r.brake_J, refc.r.elec_J,
		       refc.r.input_J);
		for (size_t i = 0; i < refc.r.nsec; i++)
			printf("REFDUMP %u sec %zu %.12g %.12g %.12g %.12g\n", c->idx, i,
			       refc.r.sec[i].t_s, refc.r.sec[i].wheel_J, refc.r.sec[i].brake_J,
			       refc.r.sec[i].elec_J);
	}
	return &refc.r;
}

/* The agreement asked of the simulator: the two integrations agree to
 * 1e-6 and better where the model is the same (the reference with itself at
 * a tenth of its steps to 3e-6), while a wrong constant, term or factor of
 * the model moves these figures by 1e-3 and more. */
#define REF_RTOL 1e-4
static double ref_worst[8];
static unsigned ref_worst_case[8];
static void ref_near(const struct gcase *c, int line, double got, double want, double floor,
		     const char *what, long sec, int slot)
{
	double tol = REF_RTOL * fabs(want) + floor, d = fabs(got - want);
	double rel = d / (fabs(want) + floor / REF_RTOL);
	if (rel > ref_worst[slot] && !current_known) {
		ref_worst[slot] = rel;
		ref_worst_case[slot] = c->idx;
	}
	if (getenv("TS_RANDOM_REF_DEBUG") && d > 1e-6 * fabs(want) + floor / 100)
		printf("# ref case %u: %s %ld: sim %.9g ref %.9g (%.3g rel)\n", c->idx, what, sec, got,
		       want, d / fabs(want));
	if (d <= tol) {
		check_passed++;
		return;
	}
	if (sec >= 0)
		case_fail(line, "case %u: %s of section %ld: simulator %.9g, reference %.9g (off by "
			  "%.3g, %.2g relative)", c->idx, what, sec, got, want, got - want,
			  (got - want) / fabs(want));
	else
		case_fail(line, "case %u: %s: simulator %.9g, reference %.9g (off by %.3g, %.2g "
			  "relative)", c->idx, what, got, want, got - want, (got - want) / fabs(want));
}

/* A train whose braking curves cannot be traced (ts_sim_new refuses it):
 * the reference must find a descent the brakes cannot hold too. */
static void compare_reference_setup(struct gcase *c, const char *spec, const char *msg)
{
	const struct ref_result *rf = reference_of(c, spec);
	if (rf->status == REF_UNMODELLED) {
		nref_skipped++;
		return;
	}
	CASE_CHECK(rf->status == REF_CANNOT_BRAKE, "case %u: the run is refused (%s), the "
		   "reference %s (status %d, section %zu)", c->idx, msg,
		   rf->status == REF_OK ? "completes" : "fails otherwise", rf->status, rf->failed);
	nref_fails++;
	nref_case_done = 1;
}

/* The run against the reference: times and energies where both complete,
 * the kind and place of a failure the reference models, the sections
 * before one it does not. */
static void compare_reference(struct gcase *c, const char *spec, enum ts_status st,
			      const struct ts_sim_result *res)
{
	const struct ref_result *rf = reference_of(c, spec);
	const struct ts_route *r = c->route;
	if (rf->status == REF_UNMODELLED) {
		if (getenv("TS_RANDOM_REF_DEBUG"))
			printf("# ref case %u: not compared: %s\n", c->idx, rf->why);
		nref_skipped++;
		return;
	}
	size_t nsec = r->nstops - 1, failed = nsec;
	if (st == TS_ERR_PHYSICS)
		for (size_t i = 0; i < nsec && failed == nsec; i++)
			if (!res->stops || !res->stops[i + 1].name)
				failed = i;
	/* A figure near zero (the braking work of a section that hardly brakes)
	 * is held to 1e-6 of the work the run turns over, the energy balance's
	 * own tolerance above, and 1 J; a time to 1 us. */
	double scale = 0;
	for (size_t i = 0; i < rf->nsec; i++)
		scale += rf->sec[i].wheel_J + rf->sec[i].brake_J;
	double efloor = 1e-6 * scale + 1.0, tfloor = 1e-6;
	if (st == TS_OK) {
		CASE_CHECK(rf->status == REF_OK, "case %u: the run completes, the reference %s in "
			   "section %zu (start margin %.4g N, lowest speed %.4g m/s)", c->idx,
			   rf->status == REF_CANNOT_START ? "cannot start" : rf->status == REF_STALLED
			   ? "stalls" : rf->status == REF_CANNOT_HOLD ? "cannot hold" : "cannot brake",
			   rf->failed, rf->start_margin_N, rf->v_low_mps);
		if (rf->status != REF_OK)
			return;
		nref_runs++;
	} else if (res->cannot_start || res->stalled) {
		enum ref_status want = res->cannot_start ? REF_CANNOT_START : REF_STALLED;
		CASE_CHECK(rf->status == want && rf->failed == failed,
			   "case %u: the run %s in section %zu, the reference %s in section %zu "
			   "(start margin %.4g N, lowest speed %.4g m/s)", c->idx,
			   res->cannot_start ? "cannot start" : "stalls", failed,
			   rf->status == REF_OK ? "completes" : rf->status == REF_CANNOT_START
			   ? "cannot start" : rf->status == REF_STALLED ? "stalls" : "fails",
			   rf->status == REF_OK ? nsec : rf->failed, rf->start_margin_N, rf->v_low_mps);
		nref_fails++;
	} else {
		nref_partial++; /* a failure the reference does not model: the sections before it */
	}
	nref_case_done = 1;
	size_t n = failed < rf->nsec ? failed : rf->nsec;
	for (size_t i = 0; i < n; i++) {
		const struct ts_section_result *s = &res->sections[i];
		const struct ref_section *q = &rf->sec[i];
		ref_near(c, __LINE__, s->running_time_s, q->t_s, tfloor, "moving time", (long)i, 0);
		ref_near(c, __LINE__, s->energy_wheel_J, q->wheel_J, efloor, "wheel energy", (long)i, 1);
		ref_near(c, __LINE__, s->energy_braking_J, q->brake_J, efloor, "braking energy",
			 (long)i, 2);
		ref_near(c, __LINE__, s->energy_regen_J, q->elec_J * rf->regen_eff, efloor,
			 "regenerated energy", (long)i, 3);
	}
	if (st != TS_OK)
		return;
	ref_near(c, __LINE__, res->running_time_s, rf->running_s, tfloor, "moving time", -1, 0);
	ref_near(c, __LINE__, res->run_time_s, rf->run_s, tfloor, "run time", -1, 4);
	ref_near(c, __LINE__, res->energy_wheel_J, rf->wheel_J, efloor, "wheel energy", -1, 1);
	ref_near(c, __LINE__, res->energy_braking_J, rf->brake_J, efloor, "braking energy", -1, 2);
	ref_near(c, __LINE__, res->energy_regen_J, rf->regen_J, efloor, "regenerated energy", -1, 3);
	/* the input energy is a difference, W_wheel/eta + W_aux - W_regen, that may
	 * nearly cancel: its tolerance is that of its terms */
	double terms = rf->wheel_J / rf->eff + rf->aux_J + rf->regen_J;
	ref_near(c, __LINE__, res->energy_input_J, rf->input_J,
		 efloor + REF_RTOL * (terms - fabs(rf->input_J)), "input energy", -1, 5);
}

/* One run of @spec over the case's route at CVODE tolerance @rt with every
 * invariant checked, the energy balance to @erel; returns the status.
 * @min_speed_mps as trainsim run --min-speed. */
static enum ts_status checked_run(struct gcase *c, struct ts_stock *stock, const char *spec,
				  double min_speed_mps, int record, double rt, double erel)
{
	const struct ts_route *r = c->route;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	enum ts_status st = ts_train_build(stock, spec, &t, &e);
	CASE_CHECK(st == TS_OK, "case %u: train '%s': %s", c->idx, spec, e.msg);
	if (st)
		return st;
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	o.rtol = rt;
	o.record = record;
	o.mass_model = c->mass_model;
	o.min_speed_mps = min_speed_mps;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	st = ts_sim_new(r, t, &o, &sim, &e);
	snprintf(last_msg, sizeof last_msg, "%s", e.msg);
	if (st == TS_ERR_PHYSICS) {
		/* braking curves the train cannot follow down a descent: a result */
		CASE_CHECK(strstr(e.msg, " km") != NULL, "case %u: a physics result names no place: %s",
			   c->idx, e.msg);
		nstalls++;
		compare_reference_setup(c, spec, e.msg);
	} else {
		CASE_CHECK(st == TS_OK, "case %u: ts_sim_new: %s", c->idx, e.msg);
	}
	if (st) {
		ts_train_free(t);
		return st;
	}
	double t0 = now_s();
	alarm(ALARM_S);
	st = ts_sim_run(sim, &res, &e);
	alarm(0);
	double dt = now_s() - t0;
	snprintf(last_msg, sizeof last_msg, "%s", e.msg);
	if (dt > slowest_s) {
		slowest_s = dt;
		slowest_case = c->idx;
	}
	CASE_CHECK(dt <= RUN_LIMIT_S, "case %u: the run took %.2f s (more than %.0f s)", c->idx, dt,
		   RUN_LIMIT_S);
	double L = t->length_m;
	if (st == TS_ERR_PHYSICS) {
		/* a result with its place: where, on what */
		int flagged = res.stalled || res.cannot_start || res.cannot_brake || res.below_min_speed;
		CASE_CHECK(e.msg[0] && strstr(e.msg, " km"), "case %u: a physics result names no place: %s",
			   c->idx, e.msg);
		CASE_CHECK(!strstr(e.msg, "makes no progress"), "case %u: %s", c->idx, e.msg);
		if (flagged)
			CASE_CHECK(isfinite(res.failed_at_m) && res.failed_at_m >= -L - 1e-9 &&
					   res.failed_at_m <= r->length_m + 1e-9,
				   "case %u: failure at %g m, outside the route (%s)", c->idx,
				   res.failed_at_m, e.msg);
		nstalls++;
	} else {
		CASE_CHECK(st == TS_OK, "case %u: status %d: %s", c->idx, st, e.msg);
	}
	/* the course, complete or up to the failure */
	double worst = -INFINITY, worst_at = 0;
	int monotonic = 1, finite = 1;
	double first = r->stops[0].at_m, last = r->stops[r->nstops - 1].at_m;
	double off_route = 0, off_at = 0;
	for (size_t i = 0; i < res.ntrace; i++) {
		const struct ts_trace_row *w = &res.trace[i];
		double off = w->s_m < first ? first - w->s_m : w->s_m > last ? w->s_m - last : 0;
		if (off > off_route) {
			off_route = off;
			off_at = w->s_m;
		}
		double cl = ceiling_brute(r, w->s_m, t->length_m, t->max_speed_mps);
		if (w->v_mps - cl > worst) {
			worst = w->v_mps - cl;
			worst_at = w->s_m;
		}
		if (i && w->t_s < res.trace[i - 1].t_s)
			monotonic = 0;
		if (!row_finite(w))
			finite = 0;
	}
	CASE_CHECK(worst * 3.6 <= 0.01, "case %u: ceiling exceeded by %.4g km/h at %.3f m", c->idx,
		   worst * 3.6, worst_at);
	CASE_CHECK(monotonic, "case %u: time goes backwards in the course", c->idx);
	/* the stop tolerance beyond the last stop (braking may end up to it
	 * past), none before the first */
	CASE_CHECK(off_route <= 0.01 && !(off_at < first), "case %u: the course leaves the route "
		   "(%.3f m to %.3f m) at %.6f m", c->idx, first, last, off_at);
	CASE_CHECK(finite, "case %u: NaN or infinity in the course", c->idx);
	if (st == TS_OK) {
		nruns_ok++;
		CASE_CHECK(res.max_overspeed_mps * 3.6 <= 0.01, "case %u: the run's own overspeed %.4g km/h",
			   c->idx, res.max_overspeed_mps * 3.6);
		CASE_CHECK(res.max_stop_error_m < 0.01, "case %u: stop error %.3g m", c->idx,
			   res.max_stop_error_m);
		CASE_CHECK(res.nstops == r->nstops, "case %u: %zu stops, want %zu", c->idx, res.nstops,
			   r->nstops);
		for (size_t i = 0; i < res.nstops && i < r->nstops; i++) {
			CASE_CHECK(res.stops[i].position_m == r->stops[i].at_m,
				   "case %u: stop %zu at %.6f m, want %.6f m", c->idx, i,
				   res.stops[i].position_m, r->stops[i].at_m);
			if (i)
				CASE_CHECK(res.stops[i].arrival_s >= res.stops[i - 1].departure_s,
					   "case %u: arrival before the departure", c->idx);
		}
		/* @erel of the energy turned over, and CVODE's absolute tolerance on
		 * the energy integrals (1 J) once per step */
		double scale = fabs(res.energy_wheel_J) + fabs(res.energy_braking_J);
		double tol = erel * scale + 1.0 * (double)res.steps;
		double lhs = res.energy_wheel_J - res.energy_braking_J;
		double rhs = res.energy_resistance_J + res.energy_potential_J + res.energy_kinetic_J;
		CASE_CHECK(fabs(lhs - rhs) <= tol,
			   "case %u: energy balance at rtol %g: %.9g J vs %.9g J: off by %.3g J, %.3g "
			   "of %.3g J (%ld steps)", c->idx, rt, lhs, rhs, lhs - rhs,
			   (lhs - rhs) / scale, scale, res.steps);
		CASE_CHECK(fabs(res.energy_gradient_J - res.energy_potential_J) <= tol,
			   "case %u: gradient work at rtol %g: %.9g J vs potential %.9g J", c->idx,
			   rt, res.energy_gradient_J, res.energy_potential_J);
		CASE_CHECK(isfinite(res.energy_input_J) && isfinite(res.run_time_s) &&
				   res.run_time_s > 0,
			   "case %u: run time %g s, input energy %g J", c->idx, res.run_time_s,
			   res.energy_input_J);
		/* the moving time within the physical bounds (run_bounds.h); 1e-6
		 * relative for the speeds the ceiling check allows above it */
		struct run_bounds rb;
		run_bounds_of(r, t, &o.phys, &rb);
		CASE_CHECK(res.running_time_s >= rb.lo_s * (1 - 1e-6),
			   "case %u: moving time %.3f s under the least possible, %.3f s (%.3f km "
			   "at %.2f km/h)", c->idx, res.running_time_s, rb.lo_s,
			   (last - first) / 1000, rb.v_hi * 3.6);
		if (rb.have_hi) {
			nbounded++;
			CASE_CHECK(res.running_time_s <= rb.hi_s * (1 + 1e-6),
				   "case %u: moving time %.3f s over the bound %.3f s (a_min %.4f m/s2, "
				   "b_min %.3f m/s2, %.2f km/h)", c->idx, res.running_time_s, rb.hi_s,
				   rb.a_min, rb.b_min, rb.v_lo * 3.6);
		}
	}
	compare_reference(c, spec, st, &res);
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	return st;
}

/* maxload on the case's route: the answer + 1 % fails, - 1 % passes. */
static void maxload_case(struct gcase *c, struct ts_stock *stock)
{
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.mass_model = c->mass_model;
	so.min_speed_mps = c->min_speed_kmh / 3.6;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	struct ts_maxload_result res;
	struct ts_err e;
	ts_err_init(&e);
	double t0 = now_s();
	alarm(10 * ALARM_S);
	enum ts_status st = ts_opt_maxload_route(stock, c->ml_locos, c->ml_wagon, c->route, &so, 0,
						 &oo, &res, &e);
	alarm(0);
	double dt = now_s() - t0;
	if (st == TS_ERR_PHYSICS) /* no load at all, or none that fails: an answer */
		return;
	CASE_CHECK(st == TS_OK, "case %u: maxload %s behind %s: %s", c->idx, c->ml_wagon,
		   c->ml_locos, e.msg);
	if (st)
		return;
	nmaxload++;
	char spec[256];
	double m = res.mass_kg / 1000;
	snprintf(spec, sizeof spec, "%s + %.9gt*%s", c->ml_locos, m * 0.99, c->ml_wagon);
	snprintf(c->spec, sizeof c->spec, "%s", spec);
	enum ts_status lo = checked_run(c, stock, spec, so.min_speed_mps, 0, so.rtol, 1e-5);
	CASE_CHECK(lo == TS_OK, "case %u: maxload %.3f t (%s, %s): - 1 %% fails: %s", c->idx, m,
		   ts_bind_name(res.limited_by), res.where, last_msg);
	snprintf(spec, sizeof spec, "%s + %.9gt*%s", c->ml_locos, m * 1.01, c->ml_wagon);
	snprintf(c->spec, sizeof c->spec, "%s", spec);
	enum ts_status hi = checked_run(c, stock, spec, so.min_speed_mps, 0, so.rtol, 1e-5);
	CASE_CHECK(hi == TS_ERR_PHYSICS, "case %u: maxload %.3f t (%s, %s): + 1 %% passes", c->idx, m,
		   ts_bind_name(res.limited_by), res.where);
	CASE_CHECK(dt < 100 * RUN_LIMIT_S, "case %u: maxload took %.1f s", c->idx, dt);
}

static void one_case(unsigned idx, uint64_t base)
{
	struct gcase c;
	memset(&c, 0, sizeof c);
	c.idx = idx;
	c.seed = base ^ (0x9E3779B97F4A7C15ULL * (idx + 1));
	rng = c.seed ? c.seed : 1;
	for (int i = 0; i < 4; i++)
		rnd64();
	c.route = gen_route();
	if (!c.route) {
		CHECK(0, "out of memory");
		return;
	}
	gen_train(&c);
	c.mass_model = irand(5) == 0 ? TS_MASS_POINT : TS_MASS_STRIP;
	/* the random vehicles of this case, beside copies of the shipped ones */
	if (c.loco[0])
		write_text(tmpdir, "rloco.yaml", c.loco);
	if (c.wagon[0])
		write_text(tmpdir, "rwagon.yaml", c.wagon);
	c.maxload = idx % 12 == 5;
	if (c.maxload) {
		if (c.loco[0] && c.wagon[0] && irand(2)) {
			snprintf(c.ml_locos, sizeof c.ml_locos, "%d*rloco", 1 + irand(2));
			snprintf(c.ml_wagon, sizeof c.ml_wagon, "rwagon");
		} else {
			snprintf(c.ml_locos, sizeof c.ml_locos, irand(2) ? "el18" : "2*el18");
			snprintf(c.ml_wagon, sizeof c.ml_wagon, irand(3) ? "wagon_4x18t" : "facs_124");
		}
		c.min_speed_kmh = irand(3) == 0 ? 30 : 0;
	}
	current = &c;
	case_failed = 0;
	nref_case_done = 0;
	current_known = 0;
	for (size_t i = 0; seed_is_default && i < sizeof known_cases / sizeof known_cases[0]; i++)
		if (known_cases[i].idx == idx)
			current_known = known_cases[i].bug;
	struct ts_stock *stock = ts_stock_open(tmpdir);
	int traps_off = current_known == 'N' && !strict;
	if (traps_off)
		fedisableexcept(FE_INVALID | FE_DIVBYZERO);
	case_jmp_armed = 1;
	if (sigsetjmp(case_jmp, 1) == 0) {
		checked_run(&c, stock, c.spec, 0, 1, rtol, 1e-5);
		checked_run(&c, stock, c.spec, 0, 1, RTOL_TIGHT, 1e-6);
		if (c.maxload && !case_failed)
			maxload_case(&c, stock);
	} else {
		alarm(0);
		check_traps();
		CASE_CHECK(0, "case %u: a floating-point exception (SIGFPE: a NaN or a division "
			   "by zero is born in the run)", idx);
	}
	case_jmp_armed = 0;
	nref_cases += nref_case_done;
	if (!nref_case_done && getenv("TS_RANDOM_REF_DEBUG"))
		printf("# ref case %u: no run compared\n", idx);
	if (traps_off)
		check_traps();
	if ((case_failed && !(current_known && !strict)) || getenv("TS_RANDOM_PRINT"))
		print_case(&c);
	else if (current_known && !case_failed)
		printf("# case %u, known to fail (%c), passes: the bug may be fixed\n", idx,
		       current_known);
	current = NULL;
	ts_stock_free(stock);
	ts_route_free(c.route);
	char path[256];
	snprintf(path, sizeof path, "%s/rloco.yaml", tmpdir);
	remove(path);
	snprintf(path, sizeof path, "%s/rwagon.yaml", tmpdir);
	remove(path);
}

/* ---- 10^6 sections: bounded time and memory, or refused with a message ---- */

static long max_rss_kb(void)
{
	struct rusage ru;
	return getrusage(RUSAGE_SELF, &ru) ? -1 : ru.ru_maxrss;
}

/* Run el18 + 10 wagons over @r without a course; report the figures. */
static void huge_run(const char *what, const struct ts_route *r, double limit_s)
{
	struct ts_stock *stock = ts_stock_open("rolling_stock");
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_sim_opts o = TS_SIM_OPTS_INIT;
	double t0 = now_s();
	alarm(10 * ALARM_S);
	enum ts_status st = ts_train_build(stock, "el18 + 10*wagon_4x18t", &t, &e);
	if (!st)
		st = ts_sim_new(r, t, &o, &sim, &e);
	double t1 = now_s();
	if (!st)
		st = ts_sim_run(sim, &res, &e);
	alarm(0);
	double t2 = now_s();
	CHECK(st == TS_OK, "%s: %s", what, e.msg);
	CHECK(t2 - t0 < limit_s, "%s: %.1f s (more than %.0f s)", what, t2 - t0, limit_s);
	if (!st)
		CHECK(res.max_stop_error_m < 0.01, "%s: stop error %g m", what, res.max_stop_error_m);
	printf("# %s: %zu gradient sections, %.0f km: setup %.2f s, run %.2f s, %ld steps, "
	       "run time %.1f s; peak RSS %ld MB\n", what, r->ngradients, r->length_m / 1000,
	       t1 - t0, t2 - t1, res.steps, res.run_time_s, max_rss_kb() / 1024);
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
}

/* @n gradient sections of 1 m, +-5 permille, one limit, two stops. */
static struct ts_route *sections_route(size_t n)
{
	struct ts_route *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	snprintf(r->name, sizeof r->name, "%zu sections", n);
	r->gradients = calloc(n, sizeof *r->gradients);
	r->limits = calloc(1, sizeof *r->limits);
	r->stops = calloc(2, sizeof *r->stops);
	if (!r->gradients || !r->limits || !r->stops) {
		ts_route_free(r);
		return NULL;
	}
	rng = 12345;
	for (size_t i = 0; i < n; i++)
		r->gradients[i] = (struct ts_piece){(double)i, round_to(uni(-5, 5), 0.1)};
	r->ngradients = n;
	r->limits[0] = (struct ts_piece){0, 120 / 3.6};
	r->nlimits = 1;
	r->length_m = (double)n;
	r->stops[0] = (struct ts_stop){0, 0, "A"};
	r->stops[1] = (struct ts_stop){(double)n, 0, "B"};
	r->nstops = 2;
	return r;
}

static void huge_sections(size_t n, int files)
{
	char what[64];
	snprintf(what, sizeof what, "%zu sections in memory", n);
	struct ts_route *r = sections_route(n);
	CHECK(r != NULL, "out of memory");
	if (!r)
		return;
	huge_run(what, r, 60);
	if (!files) {
		ts_route_free(r);
		return;
	}
	/* the same as a CSV profile, through the reader */
	char csv[256], yaml[256];
	snprintf(csv, sizeof csv, "%s/huge.csv", tmpdir);
	snprintf(yaml, sizeof yaml, "%s/huge.yaml", tmpdir);
	FILE *f = fopen(csv, "w");
	if (f) {
		fprintf(f, "position_m,gradient_permille\n");
		for (size_t i = 0; i < n; i++)
			fprintf(f, "%.0f,%g\n", r->gradients[i].from_m, r->gradients[i].value);
		fclose(f);
	}
	f = fopen(yaml, "w");
	if (f) {
		fprintf(f, "name: huge\ngradients: {csv: huge.csv}\nspeed_limits: [{from: 0 km, "
			"limit: 120 km/h}]\nstops: [{at: 0 km, name: A}, {at: %zu m, name: B}]\n", n);
		fclose(f);
	}
	struct ts_route *rc = NULL;
	struct ts_err e;
	ts_err_init(&e);
	double t0 = now_s();
	enum ts_status st = ts_route_load(yaml, &rc, &e);
	double dt = now_s() - t0;
	CHECK(st == TS_OK, "the %zu-row CSV route: %s", n, e.msg);
	if (rc) {
		printf("# %zu-row CSV profile read in %.2f s\n", n, dt);
		huge_run("the CSV route", rc, 60);
	}
	ts_route_free(rc);
	/* in YAML the same profile is more YAML nodes than the reader takes */
	f = fopen(yaml, "w");
	if (f) {
		fprintf(f, "name: huge\ngradients:\n");
		for (size_t i = 0; i < n; i++)
			fprintf(f, "  - {from: %.0f m, gradient: %g permille}\n", r->gradients[i].from_m,
				r->gradients[i].value);
		fprintf(f, "speed_limits: [{from: 0 km, limit: 120 km/h}]\nstops: [{at: 0 km, name: "
			"A}, {at: %zu m, name: B}]\n", n);
		fclose(f);
	}
	ts_err_init(&e);
	t0 = now_s();
	st = ts_route_load(yaml, &rc, &e);
	dt = now_s() - t0;
	CHECK(st == TS_ERR_INPUT && strstr(e.msg, "more than 1000000 YAML nodes"),
	      "the %zu-section YAML route: status %d: %s", n, st, e.msg);
	printf("# %zu-section YAML route refused in %.2f s: %s\n", n, dt,
	       strstr(e.msg, ": more") ? strstr(e.msg, ": more") + 2 : e.msg);
	ts_route_free(rc);
	remove(csv);
	remove(yaml);
	ts_route_free(r);
}

/* ---- setup ---- */

static int copy_file(const char *from, const char *to)
{
	FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
	char buf[8192];
	size_t n;
	int ok = a && b;
	while (ok && (n = fread(buf, 1, sizeof buf, a)) > 0)
		ok = fwrite(buf, 1, n, b) == n;
	if (a)
		fclose(a);
	if (b && fclose(b))
		ok = 0;
	return ok;
}

static void remove_dir(const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return;
	struct dirent *de;
	char path[512];
	while ((de = readdir(d)))
		if (de->d_name[0] != '.') {
			snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
			remove(path);
		}
	closedir(d);
	rmdir(dir);
}

static unsigned long env_ul(const char *name, unsigned long def)
{
	const char *s = getenv(name);
	return s && *s ? strtoul(s, NULL, 0) : def;
}

int main(void)
{
	check_traps();
	signal(SIGFPE, on_signal);
	signal(SIGALRM, on_signal);
	signal(SIGSEGV, on_signal);
	const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	snprintf(tmpdir, sizeof tmpdir, "%s/trainsim_test_random_XXXXXX", base);
	if (!mkdtemp(tmpdir)) {
		CHECK(0, "mkdtemp failed");
		return check_done("random");
	}
	/* the shipped vehicles beside each case's random ones */
	DIR *d = opendir("rolling_stock");
	struct dirent *de;
	while (d && (de = readdir(d))) {
		size_t l = strlen(de->d_name);
		if (l > 5 && !strcmp(de->d_name + l - 5, ".yaml")) {
			char from[512], to[512];
			snprintf(from, sizeof from, "rolling_stock/%s", de->d_name);
			snprintf(to, sizeof to, "%s/%s", tmpdir, de->d_name);
			CHECK(copy_file(from, to), "cannot copy %s", from);
			FILE *f = fopen(from, "rb");
			if (f && nshipped < NSHIPPED_MAX) {
				char *text = calloc(1, 1 << 16);
				size_t got = text ? fread(text, 1, (1 << 16) - 1, f) : 0;
				if (text && got) {
					shipped_text[nshipped] = text;
					snprintf(shipped_id[nshipped++], sizeof shipped_id[0], "%.*s",
						 (int)(l - 5), de->d_name);
				} else {
					free(text);
				}
			}
			if (f)
				fclose(f);
		}
	}
	if (d)
		closedir(d);

	uint64_t seed = env_ul("TS_RANDOM_SEED", DEFAULT_SEED);
	seed_is_default = seed == DEFAULT_SEED;
	strict = (int)env_ul("TS_RANDOM_STRICT", 0);
	unsigned long ncases = env_ul("TS_RANDOM_CASES", 500);
	const char *one = getenv("TS_RANDOM_CASE");
	huge_mode = (int)env_ul("TS_RANDOM_HUGE", 0);
	if (getenv("TS_RANDOM_RTOL"))
		rtol = strtod(getenv("TS_RANDOM_RTOL"), NULL);
	double t0 = now_s();
	unsigned long nrun = 1;
	if (one && *one) {
		one_case((unsigned)strtoul(one, NULL, 0), seed);
	} else {
		for (unsigned long i = 0; i < ncases; i++)
			one_case((unsigned)i, seed);
		for (size_t i = 0; seed_is_default && i < sizeof regression_cases /
							      sizeof regression_cases[0]; i++)
			if (regression_cases[i] >= ncases) {
				one_case(regression_cases[i], seed);
				nrun++;
			}
		nrun += ncases - 1;
	}
	printf("# %lu cases in %.1f s: %d runs complete (%d with an upper time bound), %d physics "
	       "results (stall, cannot start, ...), %d maxload answers checked +-1 %%; slowest run "
	       "%.3f s (case %u); %d known failures\n", nrun, now_s() - t0, nruns_ok, nbounded,
	       nstalls, nmaxload, slowest_s, slowest_case, known_hits);
	printf("# reference (ref_course.h): %d of %lu cases compared; %d complete runs compared in "
	       "full, %d failures (cannot start, stall, cannot brake) matched, %d runs with a "
	       "failure it does not model compared up to it, %d runs not compared (a feature it "
	       "does not model); worst relative differences (case): time %.2g (%u), run time %.2g (%u), "
	       "wheel %.2g (%u), braking %.2g (%u), regenerated %.2g (%u), input %.2g (%u); the "
	       "reference took %.2f s\n", nref_cases, nrun, nref_runs, nref_fails, nref_partial,
	       nref_skipped, ref_worst[0], ref_worst_case[0], ref_worst[4], ref_worst_case[4],
	       ref_worst[1], ref_worst_case[1], ref_worst[2], ref_worst_case[2], ref_worst[3],
	       ref_worst_case[3], ref_worst[5], ref_worst_case[5], ref_time_s);
	ref_result_release(&refc.r);
	for (size_t i = 0; i < nshipped; i++)
		free(shipped_text[i]);
	if (!one)
		huge_sections(huge_mode ? 1000000 : 100000, huge_mode);
	remove_dir(tmpdir);
	return check_done("random");
}
