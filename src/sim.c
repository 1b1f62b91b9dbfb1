/* sim.c - the simulator's setup and its runs: the train-dependent data, the
 * sections of a run on threads, their results merged in order, driven runs
 * and the public entry points ts_sim_* (sim_drive.c runs each section). */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim_private.h"

const char *ts_regime_name(enum ts_regime r)
{
	static const char *const n[] = {"accelerate", "hold", "coast", "brake", "dwell"};
	return (unsigned)r < 5 ? n[r] : "?";
}

const char *ts_action_name(enum ts_action a)
{
	static const char *const n[] = {"power", "hold", "coast", "brake"};
	return (unsigned)a < 4 ? n[a] : "?";
}

/* ---- the model at a point, for the optimizers (internal.h) ---- */

void ts_sim_point(struct ts_sim *s, double x, struct ts_sim_point *p)
{
	struct fstate f;
	int locked = s->locked;
	s->locked = 0;
	/* W is a quadratic in v at a fixed x: three speeds give it exactly */
	double w0 = sim_resistance(s, x, 0, &f), w1 = sim_resistance(s, x, 1, &f);
	double w2 = sim_resistance(s, x, 2, &f);
	s->locked = locked;
	p->w_a_N = w0;
	p->w_c_Ns2_per_m2 = (w2 - 2 * w1 + w0) / 2;
	p->w_b_Ns_per_m = w1 - w0 - p->w_c_Ns2_per_m2;
	p->gradient_permille = f.w_grad;
	p->ceiling_mps = ts_profile_at(&s->su->tk.ceiling, x);
}

double ts_sim_effort_N(const struct ts_sim *s, double v)
{
	return sim_available(s, v);
}

double ts_sim_ebrake_N(const struct ts_sim *s, double v)
{
	return sim_electric_brake(s, INFINITY, v);
}

void ts_sim_figures(const struct ts_sim *s, struct ts_sim_figures *f)
{
	const struct sim_setup *su = s->su;
	f->meff_kg = su->meff_kg;
	f->efficiency = su->efficiency;
	f->regen_eff = su->regen_eff;
	f->aux_power_W = su->train->aux_power_W;
	f->force_brake = su->force_brake;
	f->cap_decel = su->cap_decel;
	f->decel_mps2 = su->decel_mps2;
	f->brake_force_N = su->brake_force_N;
}

/* ---- setup ---- */

static void release_train_data(struct ts_sim *s);

static void cv_release(struct ts_sim *s)
{
	ts_ode_free(s->ode);
	s->ode = NULL;
}

static void workers_release(struct ts_sim *s)
{
	for (int k = 0; k < s->nworkers; k++) {
		struct ts_sim *w = s->workers[k];
		cv_release(w);
		free(w->target_kmin); /* its own: scale_targets writes it */
		free(w);
		s->workers[k] = NULL;
	}
	s->nworkers = 0;
}

void ts_sim_free(struct ts_sim *s)
{
	if (!s)
		return;
	workers_release(s);
	cv_release(s);
	release_train_data(s);
	if (s->own)
		free(s->own->tp);
	free(s->own);
	free(s);
}

/* Everything that depends on the train: masses, resistance, the track as
 * this train meets it, braking targets and curves.  Called again for a new
 * train on the same route, keeping the integrator. */
static void release_train_data(struct ts_sim *s)
{
	ts_track_release(&s->own->tk);
	free(s->own->target_x);
	free(s->target_kmin);
	s->own->target_x = s->target_kmin = NULL;
	s->own->ntargets = 0;
	for (size_t i = 0; i < s->own->ncurves; i++) {
		free(s->own->curves[i].s);
		free(s->own->curves[i].q);
		free(s->own->curves[i].dq);
	}
	free(s->own->curves);
	s->own->curves = NULL;
	s->own->ncurves = 0;
	s->cur = NULL;
	free(s->own->kinks);
	s->own->kinks = NULL;
	s->own->nkinks = 0;
}

static enum ts_status prepare(struct ts_sim *s, const struct ts_train *train, struct ts_err *e)
{
	workers_release(s);
	release_train_data(s);
	s->own->train = train;
	s->own->regen_force_N = s->own->regen_power_W = 0;
	double g = s->own->o.phys.gravity_mps2;
	s->own->mass_kg = train->mass_kg;
	s->own->meff_kg = train->eff_mass_kg;
	s->own->weight_N = train->mass_kg * g;
	s->own->decel_mps2 = train->brake_decel_mps2;
	struct ts_davis_parts parts = ts_phys_train_davis_parts(train, g);
	s->own->d_mech = parts.mech;
	s->own->d_wind = parts.wind;
	s->own->d_aero = parts.aero;

	double units = 0, eff = 0, regen_eff_w = 0;
	for (size_t i = 0; i < train->ngroups; i++) {
		const struct ts_vehicle *v = train->groups[i].v;
		double n = train->groups[i].count;
		if (!v->has_traction)
			continue;
		units += n;
		eff += n * v->efficiency;
		s->own->regen_force_N += n * v->regen_force_N;
		s->own->regen_power_W += n * v->regen_power_W;
		regen_eff_w += n * v->regen_force_N * v->regen_efficiency;
	}
	s->own->efficiency = units > 0 ? eff / units : 1;
	size_t nk = ts_phys_effort_kinks(train, &s->own->o.phys, 1.5 * train->max_speed_mps + 1,
					   &s->own->kinks);
	if (nk == (size_t)-1)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	s->own->nkinks = nk;
	s->own->regen_eff = s->own->regen_force_N > 0 ? regen_eff_w / s->own->regen_force_N : 0;

	/* the braking-force model when every vehicle states its braking force */
	s->own->force_brake = train->brake_force_N > 0;
	for (size_t i = 0; i < train->ngroups; i++)
		if (!(train->groups[i].v->brake_force_N > 0))
			s->own->force_brake = 0;
	/* with a service deceleration as well, that deceleration is the law and
	 * the braking force its cap */
	s->own->cap_decel = s->own->force_brake && s->own->decel_mps2 > 0;
	s->own->brake_force_N = train->brake_force_N;
	if (!s->own->force_brake && !(s->own->decel_mps2 > 0))
		return ts_err_set(e, TS_ERR_INPUT,
				  "train '%s' has no service deceleration (braking: deceleration)",
				  train->spec);
	s->own->f_min_N = s->own->o.min_speed_mps > 0 ? sim_available(s, s->own->o.min_speed_mps) : 0;
	s->own->start_N = ts_phys_start_resistance_N(train, g);
	s->own->start_accel_mps2 = s->own->o.min_start_accel_mps2 >= 0 ? s->own->o.min_start_accel_mps2
							     : ts_phys_default_start_accel_mps2(train);
	enum ts_status st = ts_track_build(&s->own->tk, s->own->route, train, &s->own->o.phys,
					   s->own->o.mass_model == TS_MASS_POINT, e);
	if (!st)
		st = sim_build_targets(s, e);
	if (!st && s->own->force_brake && s->ode)
		st = sim_build_curves(s, e);
	return st;

}

void ts_sim_start_check(struct ts_sim *s, struct ts_start_check *out)
{
	const struct ts_route *rt = s->su->route;
	s->locked = 0;
	memset(out, 0, sizeof *out);
	double worst = INFINITY, accel = s->su->meff_kg * s->su->start_accel_mps2;
	for (size_t i = 0; i + 1 < rt->nstops; i++) {
		struct fstate f;
		double W = sim_start_resistance(s, rt->stops[i].at_m, &f);
		double F = sim_available(s, 0);
		if (F - W - accel < worst) {
			worst = F - W - accel;
			out->stop = i;
			out->resistance_N = W;
			out->accel_N = accel;
			out->accel_mps2 = s->su->start_accel_mps2;
			out->needs_N = W + accel;
			out->has_N = F;
			out->gradient_permille = f.w_grad;
		}
	}
}

/* The integrator of @s: CVODE (Adams, fixed-point iteration) on (s, v) with
 * the root functions, its own context. */
static enum ts_status cv_setup(struct ts_sim *s, struct ts_err *e)
{
	/* absolute floors scaled with rtol: the position (counted from the last
	 * restart, so its relative part starts from 0 there) to rtol of a
	 * kilometre, the speed to rtol of 1 m/s; fixed floors of 1e-6 m and
	 * 1e-9 m/s held the first, first-order steps after each restart to
	 * milliseconds for no accuracy the run time or the energy balance shows
	 * (demo: run time within 5e-10 of rtol 1e-10, balance 1e-10) */
	double atol[NYC] = {s->su->o.rtol * 1e3, s->su->o.rtol * 1.0};
	struct ts_ode_spec sp = {.n = NYC, .rhs = sim_rhs, .nroots = NG, .roots = sim_roots, .data = s,
				 .t0 = 0, .rtol = s->su->o.rtol, .atolv = atol, .max_steps = 100000};
	return ts_ode_new(&sp, &s->ode, e);
}

/* A zeroed block of @n bytes on cache lines of its own: the states of two
 * threads and the setup they both read never share a line, or every write
 * of one thread's state would evict the other's copy of the setup (the
 * runs on two threads took 12 % more processor time so).  Freed with free. */
#define CACHE_LINE 64
static void *calloc_lines(size_t n)
{
	size_t size = (n + CACHE_LINE - 1) / CACHE_LINE * CACHE_LINE;
	void *p = aligned_alloc(CACHE_LINE, size);
	if (p)
		memset(p, 0, size);
	return p;
}

/* A worker for parallel sections: a state of its own over @s's setup, with
 * its own integrator and braking-target minima (the phase state is set up
 * by each section it runs). */
static struct ts_sim *worker_new(const struct ts_sim *s, struct ts_err *e)
{
	struct ts_sim *w = calloc_lines(sizeof *w);
	if (!w)
		return NULL;
	w->su = s->su;
	w->kmin_scale = s->kmin_scale;
	w->target_kmin = malloc((s->su->ntargets ? s->su->ntargets : 1) * sizeof *w->target_kmin);
	if (w->target_kmin && s->su->ntargets)
		memcpy(w->target_kmin, s->target_kmin, s->su->ntargets * sizeof *w->target_kmin);
	if (!w->target_kmin || cv_setup(w, e)) {
		cv_release(w);
		free(w->target_kmin);
		free(w);
		return NULL;
	}
	return w;
}

static int tpoint_cmp(const void *a, const void *b)
{
	const struct sim_tpoint *p = a, *q = b;
	if (p->x != q->x)
		return p->x < q->x ? -1 : 1;
	if (p->kind != q->kind)
		return p->kind - q->kind;
	return p->index < q->index ? -1 : p->index > q->index;
}

/* The places timed as the head passes them: the route's passes and the
 * options' timing points, in ascending position */
static enum ts_status timed_places(struct sim_setup *su, struct ts_err *e)
{
	size_t n = su->route->npasses + su->o.ntiming;
	if (!n)
		return TS_OK;
	for (size_t k = 0; k < su->o.ntiming; k++)
		if (!isfinite(su->o.timing_m[k]))
			return ts_err_set(e, TS_ERR_INPUT, "timing point %zu is not a finite "
					  "position", k + 1);
	if (!(su->tp = malloc(n * sizeof *su->tp)))
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	for (size_t k = 0; k < su->route->npasses; k++)
		su->tp[k] = (struct sim_tpoint){su->route->passes[k].at_m, 0, k};
	for (size_t k = 0; k < su->o.ntiming; k++)
		su->tp[su->route->npasses + k] = (struct sim_tpoint){su->o.timing_m[k], 1, k};
	qsort(su->tp, n, sizeof *su->tp, tpoint_cmp);
	su->ntp = n;
	return TS_OK;
}

/* The timed places of section @i, [stop i, stop i + 1): the first's index
 * into su->tp in *@first, one past the last's returned */
static size_t section_tpoints(const struct sim_setup *su, size_t i, size_t *first)
{
	double a = su->route->stops[i].at_m, b = su->route->stops[i + 1].at_m;
	size_t k = 0;
	while (k < su->ntp && su->tp[k].x < a)
		k++;
	*first = k;
	while (k < su->ntp && su->tp[k].x < b)
		k++;
	return k;
}

enum ts_status ts_sim_set_train(struct ts_sim *s, const struct ts_train *train, struct ts_err *e)
{
	return prepare(s, train, e);
}

enum ts_status ts_sim_new(const struct ts_route *route, const struct ts_train *train,
			  const struct ts_sim_opts *opts, struct ts_sim **out, struct ts_err *e)
{
	*out = NULL;
	/* a route built in memory has not met route.c's checks: sections the
	 * root functions cannot resolve (a stop 4.9e-324 m after the last:
	 * CVODE tests a sign change as g_lo g_hi < 0, which underflows to 0,
	 * so the head would run on past the stop) are refused here too */
	for (size_t i = 0; i + 1 < route->nstops; i++)
		if (!(route->stops[i + 1].at_m - route->stops[i].at_m >= TS_RES_LENGTH_M))
			return ts_err_set(e, TS_ERR_INPUT,
					  "stops '%s' and '%s' are %.3g m apart, less than the "
					  "resolution of 1 mm", route->stops[i].name,
					  route->stops[i + 1].name,
					  route->stops[i + 1].at_m - route->stops[i].at_m);
	if (!(opts->rtol > 0 && opts->rtol < TS_SIM_RTOL_MAX))
		return ts_err_set(e, TS_ERR_INPUT,
				  "the relative tolerance rtol %g is out of range (expected more "
				  "than 0 and less than %g)", opts->rtol, TS_SIM_RTOL_MAX);
	struct ts_sim *s = calloc_lines(sizeof *s);
	struct sim_setup *su = calloc_lines(sizeof *su);
	if (!s || !su) {
		free(s);
		free(su);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	s->su = s->own = su;
	s->own->route = route;
	s->own->train = train;
	s->own->o = *opts;
	enum ts_status st = prepare(s, train, e);
	if (st)
		goto fail;

	if ((st = cv_setup(s, e)) || (st = timed_places(s->own, e)))
		goto fail;
	if (s->own->force_brake && (st = sim_build_curves(s, e)))
		goto fail;
	*out = s;
	return TS_OK;
fail:
	ts_sim_free(s);
	return st;
}

/* ---- the run ---- */

void ts_sim_result_release(struct ts_sim_result *r)
{
	free(r->stops);
	free(r->passes);
	free(r->timing);
	free(r->sections);
	free(r->trace);
	free(r->ceiling);
	memset(r, 0, sizeof *r);
}

enum ts_status ts_sim_run(struct ts_sim *s, struct ts_sim_result *r, struct ts_err *e)
{
	return ts_sim_run_drive(s, NULL, r, e);
}

/* One section, run from standstill (or the entry speed) at its stop with
 * time and the work integrals counted from 0 there, so that a section gives
 * the same bits whichever thread runs it and whatever ran before. */
struct section_run {
	struct ts_sim_result r;  /* statistics, failure, stop error, course rows */
	double t, y[NY];         /* at its end */
	int failed_alloc;
	enum ts_status st;
	struct ts_err e;
};

static void run_one(struct ts_sim *s, size_t i, const struct ts_drive *d, double v0, int moved,
		    struct section_run *out)
{
	const struct ts_route *rt = s->su->route;
	ts_err_init(&out->e);
	out->r.stops = calloc(rt->nstops, sizeof *out->r.stops);
	out->r.passes = rt->npasses ? calloc(rt->npasses, sizeof *out->r.passes) : NULL;
	size_t nt = s->su->o.ntiming;
	out->r.timing = nt ? calloc(nt, sizeof *out->r.timing) : NULL;
	if (!out->r.stops || (rt->npasses && !out->r.passes) || (nt && !out->r.timing)) {
		out->st = ts_err_set(&out->e, TS_ERR_NOMEM, "out of memory");
		return;
	}
	out->r.min_speed_low_mps = out->r.lowest_speed_mps = out->r.crest_speed_mps = INFINITY;
	out->r.min_speed_short.short_N = -INFINITY;
	struct run u = {.s = s, .r = &out->r, .moved = moved};
	s->reg = TS_REG_DWELL;
	u.y[Y_S] = rt->stops[i].at_m;
	u.y[Y_V] = v0;
	u.pass_end = section_tpoints(s->su, i, &u.pass_k);
	u.prev_x = u.y[Y_S];
	u.prev_v = v0;
	s->drive = d;
	out->st = sim_run_section(&u, i, 0, &out->e);
	s->drive = NULL;
	out->t = u.t;
	memcpy(out->y, u.y, sizeof out->y);
	out->failed_alloc = u.failed_alloc;
}

/* A timing point at @x as a section's run timed it, from @t0 on; NAN
 * where it did not get */
static struct ts_pass_result timed_or_nan(const struct ts_pass_result *p, double x, double t0)
{
	if (!(p->position_m == x && isfinite(p->time_s)))
		return (struct ts_pass_result){NULL, x, NAN, NAN};
	struct ts_pass_result q = *p;
	q.time_s += t0;
	return q;
}

/* A pass as a section's run timed it, its time from @t0 on; NAN for one
 * it did not reach (a failed run) */
static struct ts_pass_result pass_or_nan(const struct ts_pass_result *p, const struct ts_stop *at,
					 double t0)
{
	if (!p->name)
		return (struct ts_pass_result){at->name, at->at_m, NAN, NAN};
	struct ts_pass_result q = *p;
	q.time_s += t0;
	return q;
}

enum ts_status ts_sim_run_section(struct ts_sim *s, size_t i, const struct ts_drive *d,
				  struct ts_section_result *out, struct ts_err *e)
{
	return ts_sim_run_section_passing(s, i, d, out, NULL, e);
}

enum ts_status ts_sim_run_section_passing(struct ts_sim *s, size_t i, const struct ts_drive *d,
					  struct ts_section_result *out,
					  struct ts_pass_result *passes, struct ts_err *e)
{
	const struct ts_route *rt = s->su->route;
	memset(out, 0, sizeof *out);
	if (i + 1 >= rt->nstops)
		return ts_err_set(e, TS_ERR_INPUT, "no section %zu on route '%s'", i, rt->name);
	if (d && s->su->force_brake && d->ceiling_scale != 1)
		return ts_err_set(e, TS_ERR_INPUT, "scaled speeds need the service-deceleration "
				  "braking model");
	struct section_run sr;
	memset(&sr, 0, sizeof sr);
	run_one(s, i, d, 0, 0, &sr);
	out->from = i;
	out->to = i + 1;
	out->distance_m = sr.y[Y_S] - rt->stops[i].at_m;
	out->running_time_s = sr.t;
	out->energy_wheel_J = sr.y[Y_TRAC];
	out->energy_braking_J = sr.y[Y_BRAKE];
	out->energy_regen_J = s->su->regen_eff * sr.y[Y_ELEC];
	out->energy_aux_J = s->su->train->aux_power_W * sr.t;
	out->energy_input_J = sim_input_energy(s, out->energy_wheel_J, out->energy_aux_J,
					       out->energy_regen_J);
	size_t first, np = ts_route_section_passes(rt, i, &first);
	for (size_t k = 0; passes && sr.r.passes && k < np; k++)
		passes[k] = pass_or_nan(&sr.r.passes[first + k], &rt->passes[first + k], 0);
	ts_sim_result_release(&sr.r);
	if (sr.st)
		*e = sr.e;
	return sr.st;
}

/* A run of sections first..last - 1 (of @n), stopping at the first that fails. */
struct chunk {
	struct ts_sim *s;
	const struct ts_drive *drives;
	struct section_run *runs;
	size_t first, last;
	double v0;
	int moved;
};

static void *run_chunk(void *arg)
{
	struct chunk *c = arg;
	c->s->rhs_evals = 0;
	for (size_t i = c->first; i < c->last; i++) {
		run_one(c->s, i, c->drives ? &c->drives[i] : NULL, i == 0 ? c->v0 : 0, c->moved,
			&c->runs[i]);
		if (c->runs[i].st)
			break;
	}
	return NULL;
}

/* How many threads a run of @s takes: one a section at most, the machine's
 * cores (at most TS_MAX_THREADS) or the option's number. */
static int run_threads(const struct ts_sim *s)
{
	size_t nsec = s->su->route->nstops - 1;
	long n = s->su->o.threads > 0 ? s->su->o.threads : sysconf(_SC_NPROCESSORS_ONLN);
	if (n > TS_MAX_THREADS)
		n = TS_MAX_THREADS;
	if ((size_t)n > nsec)
		n = (long)nsec;
	return n > 1 ? (int)n : 1;
}

/* The rows of a section's course after those of the run so far: times from
 * @t0 on and energies from @e0. */
static void append_rows(struct run *g, const struct ts_sim_result *loc, double t0, double e0)
{
	struct ts_sim_result *r = g->r;
	if (!loc->ntrace || g->failed_alloc)
		return;
	if (TS_GROW(r->trace, g->trace_cap, r->ntrace + loc->ntrace, 1024)) {
		g->failed_alloc = 1;
		return;
	}
	for (size_t k = 0; k < loc->ntrace; k++) {
		struct ts_trace_row *row = &r->trace[r->ntrace++];
		*row = loc->trace[k];
		row->t_s += t0;
		row->energy_J += e0;
	}
}

/* The statistics of a section's run into the whole run's. */
static void merge_stats(struct ts_sim_result *r, const struct ts_sim_result *l, size_t i)
{
	if (l->max_overspeed_mps > r->max_overspeed_mps)
		r->max_overspeed_mps = l->max_overspeed_mps;
	if (l->max_speed_mps > r->max_speed_mps)
		r->max_speed_mps = l->max_speed_mps;
	if (l->lowest_speed_mps < r->lowest_speed_mps) {
		r->lowest_speed_mps = l->lowest_speed_mps;
		r->lowest_speed_at_m = l->lowest_speed_at_m;
	}
	if (l->min_speed_low_mps < r->min_speed_low_mps) {
		r->min_speed_low_mps = l->min_speed_low_mps;
		r->min_speed_low_at_m = l->min_speed_low_at_m;
		r->min_speed_low_gradient_permille = l->min_speed_low_gradient_permille;
	}
	if (l->min_speed_short.short_N > r->min_speed_short.short_N + EPS_SHORT_N)
		r->min_speed_short = l->min_speed_short;
	if (l->brake_capped_m > 0) {
		if (!(r->brake_capped_m > 0) ||
		    l->brake_capped_decel_mps2 < r->brake_capped_decel_mps2) {
			r->brake_capped_decel_mps2 = l->brake_capped_decel_mps2;
			r->brake_capped_decel_at_m = l->brake_capped_decel_at_m;
			r->brake_capped_decel_gradient_permille = l->brake_capped_decel_gradient_permille;
		}
		if (!(r->brake_capped_m > 0)) {
			r->brake_capped_at_m = l->brake_capped_at_m;
			r->brake_capped_gradient_permille = l->brake_capped_gradient_permille;
		}
		r->brake_capped_m += l->brake_capped_m;
	}
	if (l->crest_speed_mps < r->crest_speed_mps) {
		r->crest_speed_mps = l->crest_speed_mps;
		r->crest_at_m = l->crest_at_m;
	}
	if (l->max_stop_error_m > r->max_stop_error_m)
		r->max_stop_error_m = l->max_stop_error_m;
	r->stops[i + 1].stop_error_m = l->stops[i + 1].stop_error_m;
	r->steps += l->steps;
	r->root_evals += l->root_evals;
	r->reinits += l->reinits;
	r->stalled = l->stalled;
	r->cannot_start = l->cannot_start;
	r->below_min_speed = l->below_min_speed;
	r->cannot_reach_min_speed = l->cannot_reach_min_speed;
	r->cannot_brake = l->cannot_brake;
	r->failed_at_m = l->failed_at_m;
	r->failed_gradient_permille = l->failed_gradient_permille;
	r->failed_needs_N = l->failed_needs_N;
	r->failed_has_N = l->failed_has_N;
}

/* The length between the first and the last stop where the ceiling allows
 * the minimum speed (0 without the rule), and the highest ceiling there. */
static double in_force_length(const struct ts_sim *s, double *cmax)
{
	const struct ts_profile *c = &s->su->tk.ceiling;
	const struct ts_route *rt = s->su->route;
	double vmin = s->su->o.min_speed_mps, a = rt->stops[0].at_m, b = rt->stops[rt->nstops - 1].at_m;
	*cmax = 0;
	if (!(vmin > 0) || !c->n)
		return 0;
	double len = 0;
	for (size_t k = 0; k < c->n; k++) {
		double x0 = k ? c->x[k] : -INFINITY, x1 = k + 1 < c->n ? c->x[k + 1] : INFINITY;
		if (x0 < a)
			x0 = a;
		if (x1 > b)
			x1 = b;
		if (x1 > x0 && c->val[k] > *cmax)
			*cmax = c->val[k];
		if (x1 > x0 && c->val[k] >= vmin - EPS_SPEED_MPS)
			len += x1 - x0;
	}
	return len;
}

/* The sections of a run into @runs, in contiguous chunks of about equal
 * length, one a thread; their right-hand side evaluations into @r. */
static void run_sections(struct ts_sim *s, const struct ts_drive *drives, struct section_run *runs,
			 double v0, int moved, struct ts_sim_result *r)
{
	const struct ts_route *rt = s->su->route;
	size_t nsec = rt->nstops - 1;
	int nt = run_threads(s);
	while (s->nworkers < nt - 1) {
		struct ts_err we;
		ts_err_init(&we);
		struct ts_sim *w = worker_new(s, &we);
		if (!w)
			break; /* fewer threads, the same results */
		s->workers[s->nworkers++] = w;
	}
	if (nt > s->nworkers + 1)
		nt = s->nworkers + 1;
	struct chunk ch[TS_MAX_THREADS];
	double len = rt->stops[nsec].at_m - rt->stops[0].at_m;
	size_t at = 0;
	for (int k = 0; k < nt; k++) {
		ch[k] = (struct chunk){k ? s->workers[k - 1] : s, drives, runs, at, nsec, v0, moved};
		if (k + 1 < nt) {
			double goal = rt->stops[0].at_m + len * (k + 1) / nt;
			size_t end = at + 1;
			while (end < nsec - (size_t)(nt - 1 - k) && rt->stops[end].at_m < goal)
				end++;
			ch[k].last = end;
			at = end;
		}
	}
	pthread_t th[TS_MAX_THREADS];
	int started[TS_MAX_THREADS] = {0};
	for (int k = 1; k < nt; k++)
		started[k] = pthread_create(&th[k], NULL, run_chunk, &ch[k]) == 0;
	run_chunk(&ch[0]);
	for (int k = 1; k < nt; k++) {
		if (started[k])
			pthread_join(th[k], NULL);
		else
			run_chunk(&ch[k]); /* no thread to be had: here, in turn */
	}
	r->rhs_evals = 0;
	for (int k = 0; k < nt; k++)
		r->rhs_evals += ch[k].s->rhs_evals;
}

/* The whole run's figures from the merged sections (@g: the run at its end,
 * @pot: the potential energy, @st: how it ended), its warnings and ceiling. */
static void run_totals(const struct ts_sim *s, struct ts_sim_result *r, struct run *g, double pot,
		       enum ts_status st)
{
	const struct ts_route *rt = s->su->route;
	r->run_time_s = r->stops[rt->nstops - 1].arrival_s;
	if (st)
		r->run_time_s = g->t;
	r->distance_m = g->y[Y_S] - rt->stops[0].at_m;
	r->energy_wheel_J = g->y[Y_TRAC];
	r->energy_braking_J = g->y[Y_BRAKE];
	r->energy_electric_brake_J = g->y[Y_ELEC];
	r->energy_regen_J = s->su->regen_eff * g->y[Y_ELEC];
	r->energy_aux_J = s->su->train->aux_power_W * r->run_time_s;
	r->energy_input_J = sim_input_energy(s, r->energy_wheel_J, r->energy_aux_J, r->energy_regen_J);
	r->energy_resistance_J = g->y[Y_RES];
	r->energy_gradient_J = g->y[Y_GRAD];
	r->energy_potential_J = pot;
	r->energy_kinetic_J = 0.5 * s->su->meff_kg * g->y[Y_V] * g->y[Y_V];
	if (r->brake_capped_m > 0 && r->nwarnings < TS_SIM_MAX_WARNINGS)
		snprintf(r->warnings[r->nwarnings++], sizeof r->warnings[0],
			 "service braking at %.3g m/s2 needs more than the braking force of %.0f kN "
			 "on descents, first from %.3f km on %.1f permille, over %.0f m in all: "
			 "the train braked there with the force alone, down to %.3f m/s2 (at %.3f "
			 "km on %.1f permille), and so began braking earlier",
			 s->su->decel_mps2, s->su->brake_force_N / 1000, r->brake_capped_at_m / 1000,
			 r->brake_capped_gradient_permille, r->brake_capped_m,
			 r->brake_capped_decel_mps2, r->brake_capped_decel_at_m / 1000,
			 r->brake_capped_decel_gradient_permille);
	if (s->su->o.record && s->su->tk.ceiling.n) {
		/* the ceiling with the course, so a picture draws what this run obeyed */
		const struct ts_profile *c = &s->su->tk.ceiling;
		r->ceiling = malloc(c->n * sizeof *r->ceiling);
		if (!r->ceiling)
			g->failed_alloc = 1;
		for (size_t k = 0; r->ceiling && k < c->n; k++)
			r->ceiling[k] = (struct ts_ceiling_piece){c->x[k], c->val[k]};
		r->nceiling = r->ceiling ? c->n : 0;
	}
}

enum ts_status ts_sim_run_drive(struct ts_sim *s, const struct ts_drive *drives,
				struct ts_sim_result *r, struct ts_err *e)
{
	memset(r, 0, sizeof *r);
	const struct ts_route *rt = s->su->route;
	r->diesel = 0;
	for (size_t i = 0; i < s->su->train->ngroups; i++)
		if (s->su->train->groups[i].v->has_traction && s->su->train->groups[i].v->diesel)
			r->diesel = 1;
	if (rt->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "route '%s' has no section between two stops",
				  rt->name);
	size_t nsec = rt->nstops - 1;
	r->nstops = rt->nstops;
	r->nsections = nsec;
	r->stops = calloc(rt->nstops, sizeof *r->stops);
	r->sections = calloc(rt->nstops, sizeof *r->sections);
	r->npasses = rt->npasses;
	r->passes = rt->npasses ? calloc(rt->npasses, sizeof *r->passes) : NULL;
	r->ntiming = s->su->o.ntiming;
	r->timing = r->ntiming ? calloc(r->ntiming, sizeof *r->timing) : NULL;
	struct section_run *runs = calloc(nsec, sizeof *runs);
	if (!r->stops || !r->sections || !runs || (rt->npasses && !r->passes) ||
	    (r->ntiming && !r->timing)) {
		free(runs);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	r->min_speed_low_mps = r->lowest_speed_mps = r->crest_speed_mps = INFINITY;
	r->min_speed_short.short_N = -INFINITY;
	double cmax;
	r->min_speed_in_force_m = in_force_length(s, &cmax);
	if (s->su->o.min_speed_mps > 0 && !(r->min_speed_in_force_m > 0))
		snprintf(r->warnings[r->nwarnings++], sizeof r->warnings[0],
			 "the minimum speed of %.1f km/h never comes into force: between the first "
			 "and the last stop the ceiling (the speed limits under the train, and its "
			 "maximum of %.1f km/h) is at most %.1f km/h", ts_kmh(s->su->o.min_speed_mps),
			 ts_kmh(s->su->train->max_speed_mps), ts_kmh(cmax));
	double v0 = s->su->o.entry_speed_mps > 0 ? s->su->o.entry_speed_mps : 0;
	int moved = v0 > 0;

	run_sections(s, drives, runs, v0, moved, r);

	/* the sections in order, up to the first that fails */
	struct run g = {.s = s, .r = r, .moved = moved};
	g.y[Y_S] = rt->stops[0].at_m;
	g.y[Y_V] = v0;
	double pot = 0;
	enum ts_status st = TS_OK;
	for (size_t i = 0; i < nsec; i++) {
		struct section_run *sr = &runs[i];
		struct ts_stop_result *a = &r->stops[i];
		a->name = rt->stops[i].name;
		a->position_m = rt->stops[i].at_m;
		a->departure_s = g.t;
		if (i == 0)
			a->arrival_s = 0;
		append_rows(&g, &sr->r, g.t,
			    sim_input_energy(s, g.y[Y_TRAC], s->su->train->aux_power_W * g.t,
					     s->su->regen_eff * g.y[Y_ELEC]));
		if (sr->failed_alloc)
			g.failed_alloc = 1;
		merge_stats(r, &sr->r, i);
		size_t first, end = section_tpoints(s->su, i, &first);
		for (size_t k = first; k < end; k++) {
			const struct sim_tpoint *tp = &s->su->tp[k];
			if (tp->kind)
				r->timing[tp->index] = timed_or_nan(&sr->r.timing[tp->index], tp->x,
								    g.t);
			else
				r->passes[tp->index] = pass_or_nan(&sr->r.passes[tp->index],
								   &rt->passes[tp->index], g.t);
		}
		struct ts_section_result *sec = &r->sections[i];
		sec->from = i;
		sec->to = i + 1;
		sec->distance_m = sr->y[Y_S] - rt->stops[i].at_m;
		sec->running_time_s = sr->t;
		sec->energy_wheel_J = sr->y[Y_TRAC];
		sec->energy_braking_J = sr->y[Y_BRAKE];
		sec->energy_regen_J = s->su->regen_eff * sr->y[Y_ELEC];
		pot += s->su->weight_N / 1000.0 *
		       ts_profile_mean_integral(&s->su->tk.gradient, rt->stops[i].at_m, sr->y[Y_S],
						s->su->tk.train_length_m);
		r->running_time_s += sr->t;
		g.t += sr->t;
		for (int j = Y_TRAC; j < NY; j++)
			g.y[j] += sr->y[j];
		g.y[Y_S] = sr->y[Y_S];
		g.y[Y_V] = sr->y[Y_V];
		if ((st = sr->st)) {
			*e = sr->e;
			break;
		}
		struct ts_stop_result *b = &r->stops[i + 1];
		b->name = rt->stops[i + 1].name;
		b->position_m = rt->stops[i + 1].at_m;
		b->arrival_s = g.t;
		b->departure_s = g.t;
		double dwell = i + 2 < rt->nstops ? rt->stops[i + 1].dwell_s : 0;
		sec->energy_aux_J = s->su->train->aux_power_W * (sec->running_time_s + dwell);
		sec->energy_input_J = sim_input_energy(s, sec->energy_wheel_J, sec->energy_aux_J,
						       sec->energy_regen_J);
		if (dwell > 0) {
			sim_lock_at(s, g.y[Y_S], 1);
			sim_record(&g, TS_REG_DWELL, g.t);
			g.t += dwell;
			b->departure_s = g.t;
			sim_record(&g, TS_REG_DWELL, g.t);
		}
	}
	for (size_t k = 0; k < r->npasses; k++)
		if (!r->passes[k].name) /* beyond a failed section */
			r->passes[k] = pass_or_nan(&r->passes[k], &rt->passes[k], 0);
	for (size_t k = 0; k < r->ntiming; k++) {
		double x = s->su->o.timing_m[k];
		if (x < rt->stops[0].at_m)       /* behind the start: passed at once */
			r->timing[k] = (struct ts_pass_result){NULL, x, 0, v0};
		else if (!(r->timing[k].position_m == x && isfinite(r->timing[k].time_s)))
			r->timing[k] = (struct ts_pass_result){NULL, x, NAN, NAN};
	}
	for (size_t i = 0; i < nsec; i++)
		ts_sim_result_release(&runs[i].r);
	free(runs);
	run_totals(s, r, &g, pot, st);
	if (g.failed_alloc && !st)
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory while recording the driving course");
	return st;
}
