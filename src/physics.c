/* physics.c - the resistance and traction model (seed sections 7.2, 7.3).
 *
 *   specific resistance  w_i = 1000 W_i / (M g)             [per mille]
 *   train                W_train = g/1000 sum_i M_i w_i(v) (+ absolute Davis),
 *                        w_i = a + b v + c (v + dv)^2 in the open air, absolute
 *                        A + B v + C (v + dv)^2 (dv the vehicle's headwind; 0
 *                        for a Davis form)
 *   in a tunnel          w_i = a + b v + f c v^2, A + B v + f C v^2 (f the tunnel
 *                        factor; no wind, so no headwind allowance dv)
 *   curve (Röckl)        w_c = 650/(R - 55)   R >= 400 m
 *                             750/R          150 < R < 400 m
 *                             5              R <= 150 m
 *                        or 800/R (SNCF/OSRD)
 *   gradient             w_g = s   (or 1000 sin(atan(s/1000)))
 *   total                W = (w_train + w_c + w_g)/1000 M g
 *   traction, per unit   F_max = min(TE(v), P/v, mu(v) g M_adh)
 *                        (load transfer on: mu g M_adh times
 *                        ts_pitch_adhesion_factor, pitch_static.c)
 *   adhesion (v km/h)    Curtius-Kniffler 0.161 + 7.5/(v + 44)
 *                        the chapter's    0.139 + 4.48/(v + 34.2)
 *                        (section 7.3.2 heads it "UIC" but cites no UIC leaflet)
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "trainsim/physics.h"
#include "trainsim/pitch_static.h"
#include "trainsim/units.h"

double ts_phys_curve_permille(double radius_m, enum ts_curve_model m)
{
	if (!(radius_m > 0) || isinf(radius_m))
		return 0;
	if (m == TS_CURVE_800R)
		return 800.0 / radius_m;
	if (radius_m >= 400)
		return 650.0 / (radius_m - 55.0);
	if (radius_m > 150)
		return 750.0 / radius_m;
	return 5.0;
}

double ts_phys_gradient_permille(double s_permille, int exact)
{
	return exact ? 1000.0 * sin(atan(s_permille / 1000.0)) : s_permille;
}

double ts_table_eval(const struct ts_table *t, double x)
{
	if (t->n == 0)
		return 0;
	if (x <= t->x[0])
		return t->y[0];
	if (x >= t->x[t->n - 1])
		return t->y[t->n - 1];
	size_t lo = 0, hi = t->n - 1;
	while (hi - lo > 1) {
		size_t mid = (lo + hi) / 2;
		if (t->x[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	double f = (x - t->x[lo]) / (t->x[hi] - t->x[lo]);
	return t->y[lo] + f * (t->y[hi] - t->y[lo]);
}

double ts_phys_adhesion_mu(const struct ts_adhesion *a, double v_mps)
{
	double v_kmh = ts_kmh(v_mps);
	switch (a->model) {
	case TS_ADH_CHAPTER:
		return 0.139 + 4.48 / (v_kmh + 34.2);
	case TS_ADH_CONST:
		return a->mu;
	case TS_ADH_TABLE:
		return ts_table_eval(&a->table, v_mps);
	case TS_ADH_NONE:
		return INFINITY;
	case TS_ADH_CK:
	case TS_ADH_VEHICLE:
	default:
		return 0.161 + 7.5 / (v_kmh + 44.0);
	}
}

struct ts_davis_parts ts_phys_train_davis_parts(const struct ts_train *t, double g)
{
	struct ts_davis_parts p;
	memset(&p, 0, sizeof p);
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *v = t->groups[i].v;
		const struct ts_resistance *r = &v->res;
		double n = t->groups[i].count;
		double wt = g / 1000.0 * (r->on_empty_mass ? v->tare_mass_kg : v->mass_kg) * n;
		double c = r->c_permille_s2_per_m2, C = r->c_Ns2_per_m2, dv = r->headwind_mps;
		p.mech.a_N += wt * r->a_permille + n * r->a_N;
		p.mech.b_Ns_per_m += wt * r->b_permille_s_per_m + n * r->b_Ns_per_m;
		/* c (v + dv)^2 = c v^2 + (c dv^2 + 2 c dv v): the train's own speed,
		 * and the headwind allowance; the same for an absolute C with a
		 * headwind (a c written as a force per mass) */
		p.wind.a_N += (wt * c + n * C) * dv * dv;
		p.wind.b_Ns_per_m += (wt * c + n * C) * 2 * dv;
		p.aero.c_Ns2_per_m2 += wt * c + n * C;
	}
	return p;
}

struct ts_davis ts_phys_davis_combine(const struct ts_davis_parts *p, double open_share,
				      double aero_factor)
{
	struct ts_davis d;
	d.a_N = p->mech.a_N + open_share * p->wind.a_N + aero_factor * p->aero.a_N;
	d.b_Ns_per_m = p->mech.b_Ns_per_m + open_share * p->wind.b_Ns_per_m +
		       aero_factor * p->aero.b_Ns_per_m;
	d.c_Ns2_per_m2 = p->mech.c_Ns2_per_m2 + open_share * p->wind.c_Ns2_per_m2 +
			 aero_factor * p->aero.c_Ns2_per_m2;
	return d;
}

struct ts_davis ts_phys_train_davis(const struct ts_train *t, double g)
{
	struct ts_davis_parts p = ts_phys_train_davis_parts(t, g);
	return ts_phys_davis_combine(&p, 1, 1);
}

double ts_phys_davis_N(const struct ts_davis *d, double v)
{
	return d->a_N + (d->b_Ns_per_m + d->c_Ns2_per_m2 * v) * v;
}

const char *ts_limit_name(enum ts_limit l)
{
	return l == TS_LIMIT_ADHESION ? "adhesion" : l == TS_LIMIT_POWER ? "power"
						     : "tractive_effort";
}

/* The limits of one traction unit at @v: the table (INFINITY without one),
 * tractive effort (the starting effort capping the table), power (P/v),
 * adhesion (mu(v) g M_adh, that of the most unloaded wheelset under load
 * transfer). */
static void unit_limits(const struct ts_vehicle *u, const struct ts_phys_opts *o, double v,
			double *table, double *te, double *p, double *adh)
{
	*table = u->effort.n ? ts_table_eval(&u->effort, v) : INFINITY;
	if (o->effort_override_N > 0) {
		*table = INFINITY;
		*te = o->effort_override_N;
		*p = INFINITY;
	} else {
		*te = *table < u->starting_effort_N ? *table : u->starting_effort_N;
		*p = v > 0 ? u->power_W / v : INFINITY;
	}
	const struct ts_adhesion *ad =
		o->adhesion.model == TS_ADH_VEHICLE ? &u->adhesion : &o->adhesion;
	double mu = ts_phys_adhesion_mu(ad, v);
	*adh = mu * o->gravity_mps2 * u->adhesive_mass_kg;
	if (o->load_transfer && u->suspension.present)
		*adh *= ts_pitch_adhesion_factor(&u->suspension, u->adhesive_mass_kg / u->mass_kg,
						 mu);
}

void ts_phys_effort(const struct ts_train *t, const struct ts_phys_opts *o, double v,
		    struct ts_effort *out)
{
	*out = (struct ts_effort){0, 0, 0, 0, 0, TS_LIMIT_TRACTIVE_EFFORT};
	double best = -1;
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *u = t->groups[i].v;
		if (!u->has_traction)
			continue;
		double n = t->groups[i].count;
		double table, te, p, adh;
		unit_limits(u, o, v, &table, &te, &p, &adh);
		double motor = te < p ? te : p;
		double avail = motor < adh ? motor : adh;
		out->tractive_N += n * te;
		out->power_N += n * p;
		out->motor_N += n * motor;
		out->adhesion_N += n * adh;
		out->available_N += n * avail;
		if (n * avail > best) { /* the unit group giving most effort names the limit */
			best = n * avail;
			out->limit = adh < motor ? TS_LIMIT_ADHESION
				     : te <= p   ? TS_LIMIT_TRACTIVE_EFFORT
						 : TS_LIMIT_POWER;
		}
	}
}

void ts_phys_unit_effort(const struct ts_vehicle *u, const struct ts_phys_opts *o, double v,
			 struct ts_effort *out)
{
	struct ts_group one = {u, 1};
	struct ts_train t;
	memset(&t, 0, sizeof t);
	t.ngroups = 1;
	t.groups = &one;
	ts_phys_effort(&t, o, v, out);
}

/* The differences whose sign changes are kinks of min(te, p, adh). */
static void unit_switches(const struct ts_vehicle *u, const struct ts_phys_opts *o, double v,
			  double d[3])
{
	double table, te, p, adh;
	unit_limits(u, o, v, &table, &te, &p, &adh);
	double motor = te < p ? te : p;
	d[0] = isfinite(table) ? table - u->starting_effort_N : 1;
	d[1] = isfinite(p) ? te - p : -1;
	d[2] = isfinite(adh) ? motor - adh : -1;
}

/* Whether a kink of kind @c (0: the table, 1: tractive effort against
 * power, 2: against adhesion) at @v shows in the available effort: one under
 * a lower limit does not. */
static int kink_shows(const struct ts_vehicle *u, const struct ts_phys_opts *o, double v, int c)
{
	double table, te, p, adh;
	unit_limits(u, o, v, &table, &te, &p, &adh);
	double motor = te < p ? te : p;
	double tol = 1e-9 * (motor + 1);
	if (c == 0)
		return te <= p + tol && te <= adh + tol;
	if (c == 1)
		return motor <= adh + tol;
	return 1;
}

static int push_speed(double **a, size_t *n, size_t *cap, double v)
{
	if (TS_GROW(*a, *cap, *n + 1, 32))
		return -1;
	(*a)[(*n)++] = v;
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

size_t ts_phys_effort_kinks(const struct ts_train *t, const struct ts_phys_opts *o,
			    double vmax_mps, double **out)
{
	double *k = NULL;
	size_t n = 0, cap = 0;
	*out = NULL;
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *u = t->groups[i].v;
		if (!u->has_traction)
			continue;
		/* the breakpoints, then every piece between two of them sampled for
		 * a change of the governing limit, each placed by bisection */
		size_t first = n;
		if (push_speed(&k, &n, &cap, 0) || push_speed(&k, &n, &cap, vmax_mps))
			goto nomem;
		const struct ts_table *tabs[2] = {
			o->effort_override_N > 0 ? NULL : &u->effort,
			o->adhesion.model == TS_ADH_VEHICLE
				? (u->adhesion.model == TS_ADH_TABLE ? &u->adhesion.table : NULL)
				: (o->adhesion.model == TS_ADH_TABLE ? &o->adhesion.table : NULL)};
		for (int j = 0; j < 2; j++)
			for (size_t m = 0; tabs[j] && m < tabs[j]->n; m++)
				if (tabs[j]->x[m] > 0 && tabs[j]->x[m] < vmax_mps &&
				    kink_shows(u, o, tabs[j]->x[m], j ? 2 : 0) &&
				    push_speed(&k, &n, &cap, tabs[j]->x[m]))
					goto nomem;
		qsort(k + first, n - first, sizeof *k, cmp_double);
		size_t nb = n;
		for (size_t b = first; b + 1 < nb; b++) {
			enum { SAMPLES = 32 };
			double a = k[b], z = k[b + 1];
			if (!(z > a))
				continue;
			double prev[3], va = a;
			unit_switches(u, o, a + (z - a) * 1e-12, prev);
			for (int q = 1; q <= SAMPLES; q++) {
				double vb = q == SAMPLES ? z - (z - a) * 1e-12 : a + (z - a) * q / SAMPLES;
				double cur[3];
				unit_switches(u, o, vb, cur);
				for (int c = 0; c < 3; c++) {
					if ((prev[c] > 0) == (cur[c] > 0))
						continue;
					double lo = va, hi = vb;
					for (int it = 0; it < 200 && hi - lo > 1e-12 * (1 + hi); it++) {
						double mid = (lo + hi) / 2, dm[3];
						unit_switches(u, o, mid, dm);
						if ((dm[c] > 0) == (prev[c] > 0))
							lo = mid;
						else
							hi = mid;
					}
					double vk = (lo + hi) / 2;
					if (kink_shows(u, o, vk, c) && push_speed(&k, &n, &cap, vk))
						goto nomem;
				}
				memcpy(prev, cur, sizeof prev);
				va = vb;
			}
		}
	}
	qsort(k, n, sizeof *k, cmp_double);
	size_t m = 0;
	for (size_t i = 0; i < n; i++) /* drop 0, vmax and near-duplicates */
		if (k[i] > 1e-9 && k[i] < vmax_mps - 1e-9 && (!m || k[i] > k[m - 1] + 1e-9))
			k[m++] = k[i];
	if (!m) {
		free(k);
		return 0;
	}
	*out = k;
	return m;
nomem:
	free(k);
	return (size_t)-1;
}

void ts_phys_forces(const struct ts_train *t, const struct ts_phys_opts *o, double v,
		    double gradient_permille, double radius_m, struct ts_forces *f)
{
	double g = o->gravity_mps2;
	double weight_N = t->mass_kg * g;
	struct ts_davis d = ts_phys_train_davis(t, g);
	f->speed_mps = v;
	f->mass_kg = t->mass_kg;
	f->w_train_permille = 1000.0 * ts_phys_davis_N(&d, v) / weight_N;
	f->w_curve_permille = ts_phys_curve_permille(radius_m, o->curve);
	f->w_gradient_permille = ts_phys_gradient_permille(gradient_permille, o->exact_gradient);
	f->w_total_permille = f->w_train_permille + f->w_curve_permille + f->w_gradient_permille;
	f->resistance_N = f->w_total_permille / 1000.0 * weight_N;
	ts_phys_effort(t, o, v, &f->effort);
	f->adhesion_required = t->adhesive_mass_kg > 0
				       ? f->effort.motor_N / (g * t->adhesive_mass_kg)
				       : INFINITY;
}

/* Starting (breakaway) resistance at rest, per mille, by kind.  A train at
 * rest needs more than its running resistance at v = 0 to start: the
 * friction of bearings at rest.  AREMA gives 5 lb per short ton for roller
 * bearings above freezing (15 below; plain journal bearings 25 and 35), as
 * quoted in Open Rails (Source/Orts.Simulation/Simulation/RollingStocks/
 * MSTSWagon.cs, after AREMA's Practical Guide to Railway Engineering) and
 * JMRI (TrainPhysics.getStartingResistance).  1 lbf per short ton is
 * 4.448222 N / 907.18474 kg = g / 2000, so 5 lb/ton is 2.5 per mille.
 * Modern wagons, coaches and traction units run on roller bearings, so the
 * default is that figure for every kind; stock on plain bearings, or a
 * cold start, states its own (12.5 per mille, 7.5 per mille). */
double ts_phys_default_starting_permille(enum ts_kind k)
{
	(void)k;
	return 2.5;
}

/* The minimum acceleration a start from rest must leave over the starting
 * resistance: 0.01 m/s2 for freight and 0.02 m/s2 for passenger trains,
 * the free residual acceleration the timetabling program FBS calls usual
 * for load limits (iRFP FBS help, "Register Grenzlast"; no rule book that
 * publishes a minimum starting acceleration was found).  A train with a
 * wagon is a freight train. */
double ts_phys_default_start_accel_mps2(const struct ts_train *t)
{
	for (size_t i = 0; i < t->ngroups; i++)
		if (t->groups[i].v->kind == TS_KIND_WAGON)
			return 0.01;
	return 0.02;
}

double ts_phys_start_resistance_N(const struct ts_train *t, double g)
{
	double W = 0;
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *v = t->groups[i].v;
		double n = t->groups[i].count;
		struct ts_train one = {.ngroups = 1, .groups = &t->groups[i]};
		struct ts_davis d = ts_phys_train_davis(&one, g); /* in the open air */
		double run0 = d.a_N;
		double start = v->mass_kg * n *
			       (g / 1000.0 * v->starting_resistance_permille +
				v->starting_resistance_N_per_kg);
		W += start > run0 ? start : run0;
	}
	return W;
}
