/* ref_course.h - an independent reference for the randomized runs of
 * test_random.c: the running time and the energies of a run by integration
 * in distance (RK4, steps of metres and less), without the library's physics,
 * profiles or solver.
 *
 * It is written from the model as README.md, docs/FORMATS.md and the file
 * headers of src/sim.c, src/physics.c and src/track.c describe it, and calls
 * nothing of the library (the route is the generator's struct, read as data;
 * the train comes from ref_stock.h).  SI throughout, v in m/s, E = v^2/2.
 *
 * Train (groups of n vehicles, running mass m, tare m0, factor xi):
 *   M = sum n m,  m_eff = sum n (m + (xi - 1) m0),  L = sum n length
 *   W_train(v) = Am + Bm v + f_open (Aw + Bw v) + f_aero C v^2, where
 *     Am = sum g/1000 n m w_a + n A,  Bm = sum g/1000 n m w_b + n B,
 *     C  = sum c_i,  c_i = g/1000 n m w_c + n C_abs,
 *     Aw = sum c_i dv_i^2,  Bw = sum c_i 2 dv_i   (c (v + dv)^2 expanded)
 * Line, at head position x, as means over the train [x - L, x] (strip model;
 * the point model takes the value at the head), profiles held before 0 and
 * beyond the end at their first and last values:
 *   W(x, v) = W_train(v) + (w_g(x) + w_c(x) + w_s(x))/1000 M g
 *   w_g the gradient, w_c Roeckl (650/(R - 55) for R >= 400 m, 750/R for
 *   150 < R < 400 m, 5 below), w_s a switch's resistance; f_aero the mean
 *   tunnel factor (1 in the open), f_open the share of the train in the open.
 * Effort, per traction unit, summed:
 *   F(v) = min(TE(v), P/v, mu(v) g M_adh),  TE = min(table(v), starting effort)
 *   (table linear, held beyond its ends), mu Curtius-Kniffler 0.161 +
 *   7.5/(V + 44), the chapter's 0.139 + 4.48/(V + 34.2) (V in km/h), or constant.
 * Ceiling: the lowest limit over [x - L, x] (the train's real length under
 * either mass model) and the train's maximum speed; a drop of the ceiling
 * is a braking target (x_t, v_t), and so is the next stop (x_t, 0).
 * Driving, between two stops, from rest to rest:
 *   accelerate  dE/dx = (F(v) - W(x, v)) / m_eff            (RK4)
 *   hold        v = ceiling where F >= W: traction max(W, 0), braking max(-W, 0)
 *   brake       from where the speed meets the braking curve of the first
 *               relevant target ahead, along it to the target:
 *               service deceleration b: E = v_t^2/2 + b (x_t - x), the
 *               braking force F_b - F = m_eff b - W;
 *               every vehicle with a braking force F_B: where m_eff b - W > F_B
 *               (or without b) dE/dx = -(F_B + W)/m_eff, F_b = F_B; the curves
 *               integrated backwards from their targets (RK4), a target
 *               relevant where it lies below the curves of the later ones.
 *   A start at a stop needs F(0) > sum max(2.5 permille (or stated) m g, A_i at
 *   rest) + (w_g + w_c + w_s)/1000 M g + m_eff a_0 (a_0 = 0.01 m/s2 with a
 *   wagon, 0.02 without), and F - W > 0 at 0.01 m/s; below 0.01 m/s under
 *   full effort after that, the train has stalled.
 * Work:  dt/dx = 1/v,  W_wheel = int F dx,  W_brake = int F_b dx,
 *   W_elec = int min(F_b, F_regen, P_regen/v) dx; input energy
 *   W_wheel / eta + P_aux T - eta_regen W_elec, T the run time with the
 *   dwells, eta the mean of the traction units' efficiencies (one per unit)
 *   and eta_regen the mean of theirs weighted by regenerative force, as
 *   src/sim.c (prepare) takes them.
 * Steps: the pieces between the positions where a line term, a mean or the
 * ceiling changes law (a profile break under the head or the rear, a limit
 * under the head or the rear) are integrated apart; inside a piece every
 * mean is linear in x.  Under full effort, RK4 steps of at most REF_HMAX,
 * at most REF_GRADE E/|dE/dx| (from REF_HMIN, the first step from rest) by
 * the steepest slope the step meets, and at most half the length
 * 1/|d(dE/dx)/dE| over which E settles to a balance; the time by RK4's
 * quadrature of 1/v, near rest (where the step is REF_HMIN) as int dv/a by
 * the trapezoidal rule in 1/a; every event (the ceiling, the braking curve,
 * the stall speed, a kink of the effort, found by sampling which limit
 * governs and by the table's rows) placed by bisection on the step length.
 * Holding is exact (W linear in x).  Braking at b is integrated in v
 * (x = x_t + (v_t^2 - v^2)/(2b), dx = v dv/b) with five-point
 * Gauss-Legendre between the kinks of max(.) and min(.), placed by
 * bisection, and takes (v - v_t)/b; the braking-force model's curves are
 * RK4 backwards from the target in steps of at most REF_HCURVE, carrying the
 * time and the work to the target, and read between their nodes by cubic
 * Hermite interpolation with one-sided slopes (the point model's terms jump
 * at a break).  With these steps the reference agrees with itself at a
 * tenth of them to 3e-7 in time and 3e-6 in energy over test_random's
 * cases. */
#ifndef TRAINSIM_REF_COURSE_H
#define TRAINSIM_REF_COURSE_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/route.h"
#include "ref_stock.h"

#ifndef REF_HMAX
#define REF_HMAX 5.0      /* m: the longest step under full effort */
#endif
#ifndef REF_HCURVE
#define REF_HCURVE 2.0    /* m: the longest step of a braking curve (braking-force model) */
#endif
#ifndef REF_HMIN
#define REF_HMIN 1e-3     /* m: the first step from rest, the shortest near it */
#endif
#ifndef REF_GRADE
/* a step is at most this share of E/|dE/dx| (near rest about the distance
 * from rest), so that RK4's quadrature of 1/v holds on it */
#define REF_GRADE 0.05
#endif
#define REF_STALL 0.01    /* m/s: below this under full effort the train has stalled */
#define REF_GRAVITY 9.81  /* m/s2: a run's own (TS_PHYS_OPTS_INIT, the chapter's value) */

enum ref_status { REF_OK, REF_CANNOT_START, REF_STALLED, REF_CANNOT_HOLD, REF_CANNOT_BRAKE,
		  REF_UNMODELLED };

struct ref_section {
	double t_s, wheel_J, brake_J, elec_J;
};

struct ref_result {
	enum ref_status status;
	size_t failed;             /* the section that failed (status not REF_OK) */
	size_t nsec;               /* sections run, the failed one excluded */
	struct ref_section *sec;
	double running_s, run_s, wheel_J, brake_J, elec_J, regen_J, aux_J, input_J;
	double regen_eff;          /* regenerated energy per electric braking work */
	double eff;                /* the traction units' mean efficiency */
	double start_margin_N;     /* the least F(0) - start resistance - m_eff a_0 */
	double v_low_mps;          /* the lowest speed while losing speed under full effort */
	char why[160];
};

struct ref_model {
	double g, M, meff, L, Ls, vmax, b, FB;
	int force_brake, cap;
	double Am, Bm, Aw, Bw, C;
	double start_N, a0, eff, aux_W, Fr, Pr, regen_eff;
	size_t nu;
	const struct ref_vehicle *u[REF_GROUPS_MAX];
	double un[REF_GROUPS_MAX];
	/* the speeds where the effort has a kink (a change of the governing
	 * limit or of the table's row), ascending, as E = v^2/2 */
	size_t nk;
	double kE[4 * REF_TAB_MAX];
};

static void ref_model_of(const struct ref_train *t, int point, struct ref_model *m)
{
	memset(m, 0, sizeof *m);
	m->g = REF_GRAVITY;
	m->vmax = INFINITY;
	m->a0 = 0.02;
	double units = 0, effs = 0, regen_w = 0;
	int all_force = 1;
	for (size_t i = 0; i < t->n; i++) {
		const struct ref_vehicle *v = &t->v[i];
		double n = t->count[i], wt = m->g / 1000 * v->mass_kg * n;
		m->M += n * v->mass_kg;
		m->meff += n * (v->mass_kg + (v->rot - 1) * v->tare_kg);
		m->L += n * v->length_m;
		if (v->vmax_mps < m->vmax)
			m->vmax = v->vmax_mps;
		m->Am += wt * v->w_a + n * v->A;
		m->Bm += wt * v->w_b + n * v->B;
		double c = wt * v->w_c + n * v->C;
		m->C += c;
		m->Aw += c * v->dv_mps * v->dv_mps;
		m->Bw += c * 2 * v->dv_mps;
		double run0 = wt * v->w_a + n * v->A + c * v->dv_mps * v->dv_mps;
		double start = n * v->mass_kg * m->g / 1000 * v->start_permille;
		m->start_N += start > run0 ? start : run0;
		if (v->wagon)
			m->a0 = 0.01;
		if (v->decel_mps2 > 0 && (m->b == 0 || v->decel_mps2 < m->b))
			m->b = v->decel_mps2;
		m->FB += n * v->brake_force_N;
		if (!(v->brake_force_N > 0))
			all_force = 0;
		m->aux_W += n * v->aux_W;
		if (v->traction) {
			m->u[m->nu] = v;
			m->un[m->nu++] = n;
			units += n;
			effs += n * v->eff;
			m->Fr += n * v->regen_F;
			m->Pr += n * v->regen_P;
			regen_w += n * v->regen_F * v->regen_eff;
		}
	}
	m->Ls = point ? 0 : m->L;
	m->force_brake = all_force && m->FB > 0;
	m->cap = m->force_brake && m->b > 0;
	m->eff = units > 0 ? effs / units : 1;
	m->regen_eff = m->Fr > 0 ? regen_w / m->Fr : 0;
}

static double ref_interp(const double *x, const double *y, size_t n, double v)
{
	if (v <= x[0])
		return y[0];
	if (v >= x[n - 1])
		return y[n - 1];
	size_t lo = 0, hi = n - 1; /* x[lo] <= v < x[hi] */
	while (hi - lo > 1) {
		size_t mid = (lo + hi) / 2;
		if (x[mid] <= v)
			lo = mid;
		else
			hi = mid;
	}
	return y[lo] + (y[hi] - y[lo]) * (v - x[lo]) / (x[hi] - x[lo]);
}

static double ref_effort(const struct ref_model *m, double v)
{
	double F = 0;
	for (size_t i = 0; i < m->nu; i++) {
		const struct ref_vehicle *u = m->u[i];
		double te = u->start_effort_N;
		if (u->ntab) {
			double tab = ref_interp(u->tab_v, u->tab_F, u->ntab, v);
			if (tab < te)
				te = tab;
		}
		double p = v > 0 ? u->power_W / v : INFINITY, V = 3.6 * v, mu;
		switch (u->adh) {
		case REF_ADH_CHAPTER:
			mu = 0.139 + 4.48 / (V + 34.2);
			break;
		case REF_ADH_CONST:
			mu = u->mu;
			break;
		case REF_ADH_NONE:
			mu = INFINITY;
			break;
		default:
			mu = 0.161 + 7.5 / (V + 44.0);
		}
		double adh = mu * m->g * u->adh_mass_kg, f = te < p ? te : p;
		F += m->un[i] * (f < adh ? f : adh);
	}
	return F;
}

/* Which limit governs unit i at v (the table, the starting effort, the
 * power, adhesion): a change of it between two speeds is a kink of the
 * effort between them; so is each row of a table that governs there. */
static int ref_branch(const struct ref_model *m, size_t i, double v)
{
	const struct ref_vehicle *u = m->u[i];
	double te = u->start_effort_N;
	int which = 0;
	if (u->ntab) {
		double tab = ref_interp(u->tab_v, u->tab_F, u->ntab, v);
		if (tab < te) {
			te = tab;
			which = 1;
		}
	}
	double p = v > 0 ? u->power_W / v : INFINITY, V = 3.6 * v;
	double mu = u->adh == REF_ADH_CHAPTER ? 0.139 + 4.48 / (V + 34.2)
		    : u->adh == REF_ADH_CONST ? u->mu : u->adh == REF_ADH_NONE ? INFINITY
		    : 0.161 + 7.5 / (V + 44.0);
	double adh = mu * m->g * u->adh_mass_kg, f = te;
	if (p < f) {
		f = p;
		which = 2;
	}
	if (adh < f)
		which = 3;
	return which;
}

static void ref_kinks(struct ref_model *m, double vmax)
{
	enum { NSAMP = 1000 };
	size_t cap = sizeof m->kE / sizeof m->kE[0];
	m->nk = 0;
	for (size_t i = 0; i < m->nu; i++) {
		const struct ref_vehicle *u = m->u[i];
		for (size_t r = 0; r < u->ntab && m->nk < cap; r++)
			if (u->tab_v[r] > 0 && u->tab_v[r] < vmax && ref_branch(m, i, u->tab_v[r]) == 1)
				m->kE[m->nk++] = u->tab_v[r] * u->tab_v[r] / 2;
		double vprev = 0;
		int bprev = ref_branch(m, i, 1e-9);
		for (int k = 1; k <= NSAMP; k++) {
			double v = vmax * k / NSAMP;
			int b = ref_branch(m, i, v);
			if (b != bprev && m->nk < cap) {
				double lo = vprev, hi = v;
				for (int it = 0; it < 100 && hi - lo > 1e-13 * (1 + hi); it++) {
					double mid = (lo + hi) / 2;
					if (ref_branch(m, i, mid) == bprev)
						lo = mid;
					else
						hi = mid;
				}
				double vk = (lo + hi) / 2;
				m->kE[m->nk++] = vk * vk / 2;
			}
			bprev = b;
			vprev = v;
		}
	}
	/* ascending (a row where two limits meet counts once or twice: harmless) */
	for (size_t a = 1; a < m->nk; a++)
		for (size_t b = a; b > 0 && m->kE[b] < m->kE[b - 1]; b--) {
			double t = m->kE[b];
			m->kE[b] = m->kE[b - 1];
			m->kE[b - 1] = t;
		}
}

/* The kink of the effort nearest E0 strictly between E0 and E1 (NAN: none). */
static double ref_kink_between(const struct ref_model *m, double E0, double E1)
{
	size_t lo = 0, hi = m->nk; /* the first kink above E0 */
	while (lo < hi) {
		size_t mid = (lo + hi) / 2;
		if (m->kE[mid] <= E0)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (E1 > E0)
		return lo < m->nk && m->kE[lo] < E1 ? m->kE[lo] : NAN;
	/* falling: the last kink below E0 */
	while (lo > 0 && !(m->kE[lo - 1] < E0))
		lo--;
	return lo > 0 && m->kE[lo - 1] > E1 ? m->kE[lo - 1] : NAN;
}

/* ---- the line as the train meets it ---- */

/* Between two breaks every mean is linear: its values at both ends
 * (strip), or the one value (point). */
struct ref_piece {
	double x0, x1, gr[2], ln[2], op[2], ae[2], ceil;
};

struct ref_track {
	size_t n;
	struct ref_piece *p;
	double vmax_c;        /* the highest ceiling, plus 1 m/s (where curves end) */
};

static double ref_rockl(double R)
{
	if (R >= 400)
		return 650.0 / (R - 55.0);
	if (R > 150)
		return 750.0 / R;
	return 5.0;
}

static double ref_overlap(double a, double b, double lo, double hi)
{
	double l = (b < hi ? b : hi) - (a > lo ? a : lo);
	return l > 0 ? l : 0;
}

/* int_a^b of the line terms over the route's pieces; a point value at a
 * when b == a */
enum { REF_GRAD, REF_LINE, REF_OPEN, REF_AERO };

static double ref_line_int(const struct ts_route *r, int what, double a, double b, double g)
{
	int point = b <= a;
	double s = 0, len = point ? 1 : b - a;
	if (what == REF_GRAD) {
		for (size_t k = 0; k < r->ngradients; k++) {
			double lo = k ? r->gradients[k].from_m : -INFINITY;
			double hi = k + 1 < r->ngradients ? r->gradients[k + 1].from_m : INFINITY;
			if (point)
				s += a >= lo && a < hi ? r->gradients[k].value : 0;
			else
				s += r->gradients[k].value * ref_overlap(a, b, lo, hi);
		}
		return s;
	}
	const struct ts_span *sp = what == REF_LINE ? r->curves : r->tunnels;
	size_t n = what == REF_LINE ? r->ncurves : r->ntunnels;
	if (what != REF_LINE)
		s = len;
	for (int pass = 0; pass < (what == REF_LINE ? 2 : 1); pass++) {
		if (pass) {
			sp = r->switches;
			n = r->nswitches;
		}
		for (size_t k = 0; k < n; k++) {
			double w;
			if (what == REF_LINE)
				w = pass ? sp[k].value + 1000 * sp[k].N_per_kg / g : ref_rockl(sp[k].value);
			else
				w = what == REF_AERO ? sp[k].value - 1 : -1;
			if (point)
				s += a >= sp[k].from_m && a < sp[k].to_m ? w : 0;
			else
				s += w * ref_overlap(a, b, sp[k].from_m, sp[k].to_m);
		}
	}
	return s;
}

static double ref_mean(const struct ts_route *r, int what, double x, double L, double g)
{
	return L > 0 ? ref_line_int(r, what, x - L, x, g) / L : ref_line_int(r, what, x, x, g);
}

static int ref_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static int ref_track_build(const struct ts_route *r, const struct ref_model *m,
			   struct ref_track *tk)
{
	size_t cap = 4 + r->nstops + 2 * r->ngradients + 4 * (r->ncurves + r->ntunnels +
							      r->nswitches) + 2 * r->nlimits;
	double *x = malloc(cap * sizeof *x), Ls = m->Ls, Lc = m->L;
	if (!x)
		return -1;
	size_t n = 0;
	x[n++] = 0;
	x[n++] = r->length_m;
	for (size_t k = 0; k < r->nstops; k++)
		x[n++] = r->stops[k].at_m;
	for (size_t k = 1; k < r->ngradients; k++) {
		x[n++] = r->gradients[k].from_m;
		x[n++] = r->gradients[k].from_m + Ls;
	}
	const struct ts_span *sp[3] = {r->curves, r->tunnels, r->switches};
	size_t nsp[3] = {r->ncurves, r->ntunnels, r->nswitches};
	for (int q = 0; q < 3; q++)
		for (size_t k = 0; k < nsp[q]; k++) {
			x[n++] = sp[q][k].from_m;
			x[n++] = sp[q][k].from_m + Ls;
			x[n++] = sp[q][k].to_m;
			x[n++] = sp[q][k].to_m + Ls;
		}
	for (size_t k = 1; k < r->nlimits; k++) {
		x[n++] = r->limits[k].from_m;
		x[n++] = r->limits[k].from_m + Lc;
	}
	qsort(x, n, sizeof *x, ref_cmp);
	size_t u = 0;
	for (size_t k = 0; k < n; k++)
		if (x[k] >= 0 && x[k] <= r->length_m && (!u || x[k] > x[u - 1] + 1e-9))
			x[u++] = x[k];
	/* the stops exactly */
	for (size_t k = 0; k < r->nstops; k++) {
		size_t best = 0;
		for (size_t i = 1; i < u; i++)
			if (fabs(x[i] - r->stops[k].at_m) < fabs(x[best] - r->stops[k].at_m))
				best = i;
		x[best] = r->stops[k].at_m;
	}
	tk->n = u - 1;
	tk->p = calloc(u, sizeof *tk->p);
	if (!tk->p) {
		free(x);
		return -1;
	}
	double vc = 0;
	for (size_t k = 0; k + 1 < u; k++) {
		struct ref_piece *p = &tk->p[k];
		p->x0 = x[k];
		p->x1 = x[k + 1];
		double *dst[4] = {p->gr, p->ln, p->op, p->ae};
		for (int w = 0; w < 4; w++) {
			if (Ls > 0) {
				dst[w][0] = ref_mean(r, w, p->x0, Ls, m->g);
				dst[w][1] = ref_mean(r, w, p->x1, Ls, m->g);
			} else {
				dst[w][0] = dst[w][1] = ref_mean(r, w, (p->x0 + p->x1) / 2, 0, m->g);
			}
		}
		/* the lowest limit under the train, its head at the middle */
		double h = (p->x0 + p->x1) / 2, c = m->vmax;
		for (size_t i = 0; i < r->nlimits; i++) {
			double lo = r->limits[i].from_m;
			double hi = i + 1 < r->nlimits ? r->limits[i + 1].from_m : INFINITY;
			if ((i == 0 || lo <= h) && hi > h - Lc && r->limits[i].value < c)
				c = r->limits[i].value;
		}
		p->ceil = c;
		if (c > vc)
			vc = c;
	}
	tk->vmax_c = vc + 1;
	free(x);
	return 0;
}

static double ref_lin(const struct ref_piece *p, const double *y, double x)
{
	return p->x1 > p->x0 ? y[0] + (y[1] - y[0]) * (x - p->x0) / (p->x1 - p->x0) : y[0];
}

static double ref_W(const struct ref_model *m, const struct ref_piece *p, double x, double v)
{
	return m->Am + m->Bm * v + ref_lin(p, p->op, x) * (m->Aw + m->Bw * v) +
	       ref_lin(p, p->ae, x) * m->C * v * v +
	       (ref_lin(p, p->gr, x) + ref_lin(p, p->ln, x)) / 1000 * m->M * m->g;
}

/* int_0^L max(f, 0) for f linear from a to b */
static double ref_posint(double a, double b, double L)
{
	if (a >= 0 && b >= 0)
		return (a + b) / 2 * L;
	if (a <= 0 && b <= 0)
		return 0;
	return a > 0 ? L * a * a / (2 * (a - b)) : L * b * b / (2 * (b - a));
}

/* ---- braking curves of the braking-force model ---- */

struct ref_curve {
	double xt, vt;
	size_t n, cap;
	/* nodes in ascending x: E, and from the node to the target the time and
	 * the work (wheel, braking, electric); the derivatives in x of each (E,
	 * then the integrands 1/v, F, F_b, F_e) on either side of the node, dn
	 * for the cell below it and up for the one above (they differ where
	 * the point model's line terms jump) */
	double *x, *y[5], *dn[5], *up[5];
};

static void ref_curve_free(struct ref_curve *c)
{
	free(c->x);
	for (int k = 0; k < 5; k++) {
		free(c->y[k]);
		free(c->dn[k]);
		free(c->up[k]);
	}
	memset(c, 0, sizeof *c);
}

static int ref_curve_push(struct ref_curve *c, double x, const double *y, const double *dn,
			  const double *up)
{
	if (c->n == c->cap) {
		size_t nc = c->cap ? 2 * c->cap : 256;
		double **arr[16] = {&c->x};
		for (int k = 0; k < 5; k++) {
			arr[1 + k] = &c->y[k];
			arr[6 + k] = &c->dn[k];
			arr[11 + k] = &c->up[k];
		}
		for (int k = 0; k < 16; k++) {
			double *na = realloc(*arr[k], nc * sizeof *na);
			if (!na)
				return -1;
			*arr[k] = na;
		}
		c->cap = nc;
	}
	c->x[c->n] = x;
	for (int k = 0; k < 5; k++) {
		c->y[k][c->n] = y[k];
		c->dn[k][c->n] = dn[k];
		c->up[k][c->n] = up[k];
	}
	c->n++;
	return 0;
}

/* the braking-force model at (x, E): the deceleration dE/d(-x) and the
 * integrands 1/v, wheel, braking and electric force */
static double ref_fb_decel(const struct ref_model *m, const struct ref_piece *p, double x,
			   double E, double *f)
{
	double v = E > 0 ? sqrt(2 * E) : 0;
	double W = ref_W(m, p, x, v), need = m->meff * m->b - W, d, Fb, Ft = 0;
	if (!m->cap || need > m->FB) {
		d = (m->FB + W) / m->meff;
		Fb = m->FB;
	} else {
		d = m->b;
		Fb = need > 0 ? need : 0;
		Ft = need < 0 ? -need : 0;
	}
	if (f) {
		double fe = Fb < m->Fr ? Fb : m->Fr;
		if (v > 0 && m->Pr / v < fe)
			fe = m->Pr / v;
		f[0] = v > 0 ? 1 / v : INFINITY;
		f[1] = Ft;
		f[2] = Fb;
		f[3] = fe;
	}
	return d;
}

/* Hermite cubic on [x0, x1] through (y0, d0), (y1, d1) at x */
static double ref_hermite(double x0, double x1, double y0, double d0, double y1, double d1,
			  double x)
{
	double h = x1 - x0, t = (x - x0) / h, t2 = t * t, t3 = t2 * t;
	return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * y1 +
	       (t3 - t2) * h * d1;
}

static size_t ref_curve_cell(const struct ref_curve *c, double x)
{
	size_t lo = 0, hi = c->n - 1;
	while (hi - lo > 1) {
		size_t mid = (lo + hi) / 2;
		if (c->x[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

/* the curve's quantity q (0: E, 1..4: the time and work to the target) at x */
static double ref_curve_at(const struct ref_curve *c, int q, double x)
{
	if (x >= c->x[c->n - 1])
		return c->y[q][c->n - 1];
	size_t k = ref_curve_cell(c, x);
	double d0 = c->up[q][k], d1 = c->dn[q][k + 1];
	if (!isfinite(d0) || !isfinite(d1)) /* the cell at rest (1/v): linear */
		return c->y[q][k] + (c->y[q][k + 1] - c->y[q][k]) * (x - c->x[k]) /
					    (c->x[k + 1] - c->x[k]);
	return ref_hermite(c->x[k], c->x[k + 1], c->y[q][k], d0, c->y[q][k + 1], d1, x);
}

static double ref_curve_E(const struct ref_curve *c, double x)
{
	return x < c->x[0] ? INFINITY : ref_curve_at(c, 0, x);
}

/* ---- one section ---- */

enum ref_reg { REF_ACCEL, REF_HOLD, REF_BRAKE };

struct ref_run {
	const struct ts_route *r;
	const struct ref_model *m;
	const struct ref_track *tk;
	double s0, s1, x, E;
	size_t j;                  /* the piece holding x (x0 <= x < x1) */
	struct ref_section acc;
	/* braking targets of the section, ascending, the stop last */
	size_t nt;
	double *tx, *tv;
	int *rel;
	struct ref_curve *cv;      /* the braking-force model's curves (NULL: service) */
	enum ref_status status;
	double v_low;
};

static double ref_env_E(const struct ref_run *u, size_t k, double x)
{
	if (u->cv)
		return ref_curve_E(&u->cv[k], x);
	return u->tv[k] * u->tv[k] / 2 + u->m->b * (u->tx[k] - x);
}

static size_t ref_env_target(const struct ref_run *u, double x)
{
	for (size_t k = 0; k < u->nt; k++)
		if (u->rel[k] && u->tx[k] > x + 1e-9)
			return k;
	return u->nt - 1;
}

/* the braking-force curve into target k, backwards to the section's start */
static int ref_curve_build(struct ref_run *u, size_t k)
{
	const struct ref_model *m = u->m;
	struct ref_curve *c = &u->cv[k];
	c->xt = u->tx[k];
	c->vt = u->tv[k];
	size_t j = 0;
	while (j + 1 < u->tk->n && u->tk->p[j].x1 < c->xt) /* the piece ending at the target */
		j++;
	double x = c->xt, E = c->vt * c->vt / 2, cum[4] = {0, 0, 0, 0}, f[4];
	double y[5], dn[5], up[5];
	int first = 1;
	/* built descending, reversed at the end; the cumulative terms count
	 * from the target, so their derivatives in x are minus the integrands */
	for (;;) {
		const struct ref_piece *p = &u->tk->p[j];
		double d = ref_fb_decel(m, p, x, E, f);
		if (!(d > 0))
			return (u->status = REF_CANNOT_BRAKE), -1;
		y[0] = E;
		dn[0] = -d;
		for (int q = 0; q < 4; q++) {
			y[1 + q] = cum[q];
			dn[1 + q] = -f[q];
		}
		if (first)
			memcpy(up, dn, sizeof up);
		first = 0;
		if (ref_curve_push(c, x, y, dn, up))
			return -1;
		if (x <= u->s0 || sqrt(2 * E) >= u->tk->vmax_c)
			break;
		double grade = REF_GRADE * E / d;
		double h = grade < REF_HMIN ? REF_HMIN : grade > REF_HCURVE ? REF_HCURVE : grade;
		if (h > x - p->x0)
			h = x - p->x0;
		/* RK4 backwards in x: dE/d(-x) = d, and the integrals */
		double k1[5], k2[5], k3[5], k4[5], fs[4];
		k1[0] = d;
		memcpy(k1 + 1, f, sizeof f);
		k2[0] = ref_fb_decel(m, p, x - h / 2, E + h / 2 * k1[0], fs);
		memcpy(k2 + 1, fs, sizeof fs);
		k3[0] = ref_fb_decel(m, p, x - h / 2, E + h / 2 * k2[0], fs);
		memcpy(k3 + 1, fs, sizeof fs);
		k4[0] = ref_fb_decel(m, p, x - h, E + h * k3[0], fs);
		memcpy(k4 + 1, fs, sizeof fs);
		double E1 = E + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
		for (int q = 1; q < 4; q++)
			cum[q] += h / 6 * (k1[q + 1] + 2 * k2[q + 1] + 2 * k3[q + 1] + k4[q + 1]);
		double xn = x - h <= p->x0 + 1e-12 ? p->x0 : x - h;
		/* the derivatives at the new node from this piece: the cell above it */
		up[0] = -ref_fb_decel(m, p, xn, E1, fs);
		if (E > 0 && grade >= REF_HMIN)
			cum[0] += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
		else /* near rest (ref_accel_step): int dv/d by the trapezoidal rule */
			cum[0] += (sqrt(2 * E1) - sqrt(2 * E)) / 2 * (1 / d - 1 / up[0]);
		E = E1;
		x = xn;
		for (int q = 0; q < 4; q++)
			up[1 + q] = -fs[q];
		if (x == p->x0 && j > 0 && x > u->s0)
			j--;
	}
	/* ascending */
	for (size_t a = 0, b = c->n - 1; a < b; a++, b--) {
		double t = c->x[a];
		c->x[a] = c->x[b];
		c->x[b] = t;
		for (int q = 0; q < 5; q++) {
			t = c->y[q][a];
			c->y[q][a] = c->y[q][b];
			c->y[q][b] = t;
			t = c->dn[q][a];
			c->dn[q][a] = c->dn[q][b];
			c->dn[q][b] = t;
			t = c->up[q][a];
			c->up[q][a] = c->up[q][b];
			c->up[q][b] = t;
		}
	}
	return 0;
}

static void ref_advance_piece(struct ref_run *u)
{
	while (u->j + 1 < u->tk->n && u->x >= u->tk->p[u->j].x1)
		u->j++;
}

/* Holding the ceiling from x to the end of the piece, the braking curve or
 * where the effort falls short; returns the regime next (or -1: at the
 * piece's end). */
static int ref_hold(struct ref_run *u, size_t k)
{
	const struct ref_model *m = u->m;
	const struct ref_piece *p = &u->tk->p[u->j];
	double c = p->ceil, x = u->x, x1 = p->x1, E = c * c / 2;
	int next = -1;
	/* where the braking curve of target k falls to E */
	double xb = INFINITY;
	if (!u->cv) {
		xb = u->tx[k] - (E - u->tv[k] * u->tv[k] / 2) / m->b;
	} else if (ref_curve_E(&u->cv[k], x1) <= E) {
		double lo = x, hi = x1;
		for (int it = 0; it < 200 && hi - lo > 1e-11 * (1 + fabs(hi)); it++) {
			double mid = (lo + hi) / 2;
			if (ref_curve_E(&u->cv[k], mid) > E)
				lo = mid;
			else
				hi = mid;
		}
		xb = lo;
	}
	if (xb < x1) {
		x1 = xb > x ? xb : x;
		next = REF_BRAKE;
	}
	double F = ref_effort(m, c), W0 = ref_W(m, p, x, c), W1 = ref_W(m, p, x1, c);
	if (W1 > F && W1 > W0) {
		double xs = x + (F - W0) / (W1 - W0) * (x1 - x);
		x1 = xs > x ? xs : x;
		W1 = ref_W(m, p, x1, c);
		next = REF_ACCEL;
	}
	if (u->cv && (-W0 > m->FB || -W1 > m->FB)) {
		u->status = REF_CANNOT_HOLD;
		return -2;
	}
	double L = x1 - x, cap = m->Fr < m->Pr / c ? m->Fr : m->Pr / c;
	u->acc.t_s += L / c;
	u->acc.wheel_J += ref_posint(W0, W1, L);
	u->acc.brake_J += ref_posint(-W0, -W1, L);
	u->acc.elec_J += ref_posint(-W0, -W1, L) - ref_posint(-W0 - cap, -W1 - cap, L);
	u->x = x1;
	u->E = E;
	ref_advance_piece(u);
	return next;
}

/* Braking at the service deceleration in piece p from va down to vb on the
 * curve v^2 = K - 2 b x: the work, integrated in v. */
static void ref_brake_service_work(struct ref_run *u, const struct ref_piece *p, double K,
				   double va, double vb)
{
	static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0,
				     0.5384693101056831, 0.9061798459386640};
	static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
				     0.4786286704993665, 0.2369268850561891};
	const struct ref_model *m = u->m;
	double b = m->b;
	if (!(va > vb))
		return;
	/* the kinks of max(need, 0), min(F_b, F_regen, P_regen/v) */
	enum { NS = 16 };
	double kinks[4 * NS + 2];
	size_t nk = 0;
	kinks[nk++] = vb;
	int nsw = m->Fr > 0 ? 4 : 1;
	for (int sw = 0; sw < nsw; sw++) {
		double prev = 0, vprev = 0;
		for (int i = 0; i <= NS; i++) {
			double v = vb + (va - vb) * i / NS;
			double need = m->meff * b - ref_W(m, p, (K - v * v) / (2 * b), v);
			double s = sw == 0 ? need : sw == 1 ? need - m->Fr : sw == 2 ? need * v - m->Pr
								  : m->Fr * v - m->Pr;
			if (i && (s > 0) != (prev > 0)) {
				double lo = vprev, hi = v, slo = prev;
				for (int it = 0; it < 100 && hi - lo > 1e-14 * (1 + hi); it++) {
					double mid = (lo + hi) / 2;
					double nm = m->meff * b - ref_W(m, p, (K - mid * mid) / (2 * b), mid);
					double sm = sw == 0 ? nm : sw == 1 ? nm - m->Fr
								: sw == 2 ? nm * mid - m->Pr
									  : m->Fr * mid - m->Pr;
					if ((sm > 0) == (slo > 0))
						lo = mid;
					else
						hi = mid;
				}
				kinks[nk++] = (lo + hi) / 2;
			}
			prev = s;
			vprev = v;
		}
	}
	kinks[nk++] = va;
	qsort(kinks, nk, sizeof *kinks, ref_cmp);
	for (size_t i = 0; i + 1 < nk; i++) {
		double a = kinks[i], z = kinks[i + 1], h = (z - a) / 2;
		for (int q = 0; q < 5; q++) {
			double v = a + h * (1 + gx[q]), x = (K - v * v) / (2 * b);
			double need = m->meff * b - ref_W(m, p, x, v), w = gw[q] * h * v / b;
			double Fb = need > 0 ? need : 0, fe = Fb < m->Fr ? Fb : m->Fr;
			if (v > 0 && m->Pr / v < fe)
				fe = m->Pr / v;
			u->acc.wheel_J += w * (need < 0 ? -need : 0);
			u->acc.brake_J += w * Fb;
			u->acc.elec_J += w * fe;
		}
	}
}

/* Braking along the curve of target k from x to the target. */
static void ref_brake(struct ref_run *u, size_t k)
{
	const struct ref_model *m = u->m;
	double xt = u->tx[k], vt = u->tv[k];
	if (u->cv) {
		const struct ref_curve *c = &u->cv[k];
		u->acc.t_s += ref_curve_at(c, 1, u->x);
		u->acc.wheel_J += ref_curve_at(c, 2, u->x);
		u->acc.brake_J += ref_curve_at(c, 3, u->x);
		u->acc.elec_J += ref_curve_at(c, 4, u->x);
	} else {
		double K = vt * vt + 2 * m->b * xt, v = sqrt(2 * u->E);
		while (u->x < xt) {
			const struct ref_piece *p = &u->tk->p[u->j];
			double xe = p->x1 < xt ? p->x1 : xt, q = K - 2 * m->b * xe;
			double ve = xe >= xt ? vt : sqrt(q > 0 ? q : 0);
			ref_brake_service_work(u, p, K, v, ve);
			u->acc.t_s += (v - ve) / m->b;
			v = ve;
			u->x = xe;
			ref_advance_piece(u);
			if (xe >= u->tk->p[u->tk->n - 1].x1)
				break;
		}
	}
	u->x = xt;
	u->E = vt * vt / 2;
	ref_advance_piece(u);
}

/* dE/dx under full effort, and the effort */
static double ref_accel_rhs(const struct ref_model *m, const struct ref_piece *p, double x,
			    double E, double *F)
{
	double v = E > 0 ? sqrt(2 * E) : 0;
	*F = ref_effort(m, v);
	return (*F - ref_W(m, p, x, v)) / m->meff;
}

/* One RK4 step of h from (x, E): E, time and wheel work at its end, and the
 * largest |dE/dx| of its stages (returned).  @rest:
 * a step near rest, long against E/|dE/dx|, where Simpson's rule on 1/v
 * would fail; the time is then int dv/a (a = dE/dx = dv/dt, finite and
 * positive after a start) by the trapezoidal rule in 1/a, or where a is not
 * positive at both ends that of a constant acceleration, 2 h / (v0 + v1). */
static double ref_accel_step(const struct ref_model *m, const struct ref_piece *p, double x,
			     double E, double h, int rest, double *E1, double *dt, double *dw)
{
	double F1, F2, F3, F4;
	double k1 = ref_accel_rhs(m, p, x, E, &F1);
	double e2 = E + h / 2 * k1, k2 = ref_accel_rhs(m, p, x + h / 2, e2, &F2);
	double e3 = E + h / 2 * k2, k3 = ref_accel_rhs(m, p, x + h / 2, e3, &F3);
	double e4 = E + h * k3, k4 = ref_accel_rhs(m, p, x + h, e4, &F4);
	*E1 = E + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
	*dw = h / 6 * (F1 + 2 * F2 + 2 * F3 + F4);
	double v0 = sqrt(2 * (E > 0 ? E : 0)), v1 = sqrt(2 * (*E1 > 0 ? *E1 : 0)), a1;
	if (!rest && E > 0 && e2 > 0 && e3 > 0 && e4 > 0)
		*dt = h / 6 * (1 / sqrt(2 * E) + 2 / sqrt(2 * e2) + 2 / sqrt(2 * e3) + 1 / sqrt(2 * e4));
	else if (k1 > 0 && (a1 = ref_accel_rhs(m, p, x + h, *E1, &F4)) > 0)
		*dt = (v1 - v0) / 2 * (1 / k1 + 1 / a1);
	else
		*dt = 2 * h / (v0 + v1);
	/* the steepest slope of E the stages met, for the step's grading */
	double km = fabs(k1) > fabs(k2) ? fabs(k1) : fabs(k2);
	km = km > fabs(k3) ? km : fabs(k3);
	return km > fabs(k4) ? km : fabs(k4);
}

/* Full effort from x in the current piece: up to its end (-1), the ceiling
 * (REF_HOLD: decide again), the braking curve of target k (REF_BRAKE), or a
 * stall (-2). */
static int ref_accel(struct ref_run *u, size_t k)
{
	const struct ref_model *m = u->m;
	const struct ref_piece *p = &u->tk->p[u->j];
	double c = p->ceil, Ec = c * c / 2, Es = REF_STALL * REF_STALL / 2;
	int creep = u->E < Es;
	double Eprev = NAN, aprev = NAN;
	while (u->x < p->x1) {
		double F, a = ref_accel_rhs(m, p, u->x, u->E, &F);
		double grade = fabs(a) > 0 ? REF_GRADE * u->E / fabs(a) : REF_HMAX;
		double h = grade < REF_HMIN ? REF_HMIN : grade > REF_HMAX ? REF_HMAX : grade;
		int rest = grade < REF_HMIN;
		/* at most half the length over which E relaxes to a balance,
		 * 1/|d(dE/dx)/dE|, as the last step saw it */
		if (!isnan(Eprev) && fabs(u->E - Eprev) > 1e-12 * (u->E + 1e-300)) {
			double J = fabs((a - aprev) / (u->E - Eprev));
			if (J * h > 0.5 && 0.5 / J > REF_HMIN)
				h = 0.5 / J;
		}
		Eprev = u->E;
		aprev = a;
		if (h > p->x1 - u->x)
			h = p->x1 - u->x;
		double E1, dt, dw;
		double km = ref_accel_step(m, p, u->x, u->E, h, rest, &E1, &dt, &dw);
		/* graded by the slope at the start alone, a step out of a balance
		 * (a = 0) may still see E change many times over: once more,
		 * graded by the steepest slope the step met */
		double g2 = km > 0 ? REF_GRADE * (E1 < u->E ? E1 : u->E) / km : h;
		if (!rest && g2 < h / 2) {
			h = g2 > REF_HMIN ? g2 : REF_HMIN;
			rest = g2 < REF_HMIN;
			ref_accel_step(m, p, u->x, u->E, h, rest, &E1, &dt, &dw);
		}
		/* events at the step's end: the first root of each, by bisection */
		int ev = 0;
		double hev = h;
		/* a kink of the effort between the step's ends: land on it */
		double Ek = ref_kink_between(m, u->E, E1);
		double sk = E1 > u->E ? 1 : -1;
		for (int e = 1; e <= 4; e++) {
			double g1;
			if (e == 1)
				g1 = u->E < Ec ? E1 - Ec : -1;
			else if (e == 2)
				g1 = E1 - ref_env_E(u, k, u->x + h);
			else if (e == 3)
				g1 = !creep && a < 0 ? Es - E1 : -1;
			else
				g1 = isnan(Ek) ? -1 : sk * (E1 - Ek);
			if (!(g1 >= 0))
				continue;
			double lo = 0, hi = h;
			for (int it = 0; it < 200 && hi - lo > 1e-12 * (1 + fabs(u->x)); it++) {
				double mid = (lo + hi) / 2, Em, tdt, tdw;
				ref_accel_step(m, p, u->x, u->E, mid, rest, &Em, &tdt, &tdw);
				double gm = e == 1 ? Em - Ec : e == 2 ? Em - ref_env_E(u, k, u->x + mid)
					    : e == 3 ? Es - Em : sk * (Em - Ek);
				if (gm >= 0)
					hi = mid;
				else
					lo = mid;
			}
			if (hi < hev || !ev) {
				hev = hi;
				ev = e;
			}
		}
		if (ev) {
			h = hev;
			ref_accel_step(m, p, u->x, u->E, h, rest, &E1, &dt, &dw);
			if (ev == 1)
				E1 = Ec;
			else if (ev == 2)
				E1 = ref_env_E(u, k, u->x + h);
			else if (ev == 4)
				E1 = Ek;
		}
		u->acc.t_s += dt;
		u->acc.wheel_J += dw;
		u->x += h;
		if (u->x >= p->x1 - 1e-12 * (1 + fabs(p->x1)))
			u->x = p->x1;
		u->E = E1;
		if (a < 0 && sqrt(2 * E1) < u->v_low)
			u->v_low = sqrt(2 * E1);
		if (creep) {
			/* below the stall speed after the start: it must be able to pass it */
			double Fs = ref_effort(m, REF_STALL);
			if (Fs - ref_W(m, p, u->x, REF_STALL) <= 0 && E1 < Es)
				return (u->status = REF_STALLED), -2;
			if (E1 >= Es)
				creep = 0;
		}
		if (ev == 3)
			return (u->status = REF_STALLED), -2;
		if (ev == 4)
			continue;
		if (ev) {
			/* at the ceiling the regimes are chosen again (hold, or full
			 * effort on where the effort falls short) */
			ref_advance_piece(u);
			return ev == 1 ? -1 : REF_BRAKE;
		}
	}
	ref_advance_piece(u);
	return -1;
}

/* The braking targets of section i, which of them are relevant, and under
 * the braking-force model their curves; -1 where one cannot be traced. */
static int ref_section_targets(struct ref_run *u, size_t i)
{
	const struct ref_track *tk = u->tk;
	u->s0 = u->r->stops[i].at_m;
	u->s1 = u->r->stops[i + 1].at_m;
	u->j = 0;
	while (u->j + 1 < tk->n && tk->p[u->j].x1 <= u->s0)
		u->j++;
	/* targets: the drops of the ceiling inside the section, and the stop */
	u->nt = 0;
	for (size_t k = u->j + 1; k < tk->n && tk->p[k].x0 < u->s1; k++)
		if (tk->p[k].ceil < tk->p[k - 1].ceil) {
			u->tx[u->nt] = tk->p[k].x0;
			u->tv[u->nt++] = tk->p[k].ceil;
		}
	u->tx[u->nt] = u->s1;
	u->tv[u->nt++] = 0;
	/* relevant: below the braking curves of the later ones, at its own place */
	size_t later = u->nt - 1;
	u->rel[later] = 1;
	if (u->cv && ref_curve_build(u, later))
		return -1;
	for (size_t k = u->nt - 1; k-- > 0;) {
		u->rel[k] = u->tv[k] * u->tv[k] / 2 < ref_env_E(u, later, u->tx[k]);
		if (!u->rel[k])
			continue;
		if (u->cv && ref_curve_build(u, k))
			return -1;
		later = k;
	}
	return 0;
}

static void ref_curves_free(struct ref_run *u)
{
	for (size_t k = 0; u->cv && k < u->tk->n + 2; k++)
		ref_curve_free(&u->cv[k]);
}

/* One section from rest at stop i to rest at stop i + 1. */
static void ref_section_run(struct ref_run *u, size_t i, struct ref_result *res)
{
	const struct ref_model *m = u->m;
	const struct ref_track *tk = u->tk;
	if (ref_section_targets(u, i))
		return;
	u->x = u->s0;
	u->E = 0;
	memset(&u->acc, 0, sizeof u->acc);
	/* the start */
	const struct ref_piece *p = &tk->p[u->j];
	double F0 = ref_effort(m, 0);
	double need = m->start_N + (ref_lin(p, p->gr, u->x) + ref_lin(p, p->ln, u->x)) / 1000 * m->M *
					   m->g + m->meff * m->a0;
	if (F0 - need < res->start_margin_N)
		res->start_margin_N = F0 - need;
	if (F0 <= need) {
		u->status = REF_CANNOT_START;
		return;
	}
	if (ref_effort(m, REF_STALL) - ref_W(m, p, u->x, REF_STALL) <= 0) {
		u->status = REF_STALLED;
		return;
	}
	int reg = REF_ACCEL, forced = 1;
	for (int guard = 0; guard < 1000000; guard++) {
		p = &tk->p[u->j];
		size_t k = ref_env_target(u, u->x);
		if (!forced) {
			/* the regime here: on a braking curve, at the ceiling
			 * (hold it where the effort covers the resistance), or
			 * below it (full effort); a braking phase runs to its
			 * target at once */
			double v = sqrt(2 * u->E), Ee = ref_env_E(u, k, u->x);
			if (v > 0 && isfinite(Ee) && 2 * u->E >= 2 * Ee - 1e-9 * (fabs(2 * Ee) + 1)) {
				reg = REF_BRAKE;
			} else if (v >= p->ceil - 1e-9) {
				u->E = p->ceil * p->ceil / 2;
				reg = ref_effort(m, p->ceil) >= ref_W(m, p, u->x, p->ceil) ? REF_HOLD
											 : REF_ACCEL;
			} else {
				reg = REF_ACCEL;
				if (v <= REF_STALL && ref_effort(m, v) <= ref_W(m, p, u->x, v)) {
					u->status = REF_STALLED;
					return;
				}
			}
		}
		forced = 0;
		int next;
		if (reg == REF_BRAKE) {
			ref_brake(u, k);
			if (k == u->nt - 1) {
				res->sec[i] = u->acc;
				return;
			}
			continue;
		} else if (reg == REF_HOLD) {
			next = ref_hold(u, k);
		} else {
			next = ref_accel(u, k);
		}
		if (next == -2)
			return;
		if (next >= 0) {
			reg = next;
			forced = 1;
		}
	}
	u->status = REF_UNMODELLED;
	snprintf(res->why, sizeof res->why, "no end to section %zu", i);
}

static void ref_result_release(struct ref_result *res)
{
	free(res->sec);
	memset(res, 0, sizeof *res);
}

/* The run of @t over @r under the strip (point 0) or point mass model. */
static void ref_course_run(const struct ts_route *r, const struct ref_train *t, int point,
			   struct ref_result *res)
{
	memset(res, 0, sizeof *res);
	res->start_margin_N = INFINITY;
	res->v_low_mps = INFINITY;
	size_t nsec = r->nstops - 1;
	res->sec = calloc(nsec, sizeof *res->sec);
	struct ref_model m;
	ref_model_of(t, point, &m);
	struct ref_track tk;
	memset(&tk, 0, sizeof tk);
	if (!res->sec || ref_track_build(r, &m, &tk)) {
		res->status = REF_UNMODELLED;
		snprintf(res->why, sizeof res->why, "out of memory");
		free(tk.p);
		return;
	}
	if (!m.force_brake && !(m.b > 0)) {
		res->status = REF_UNMODELLED;
		snprintf(res->why, sizeof res->why, "no service deceleration");
		free(tk.p);
		return;
	}
	ref_kinks(&m, tk.vmax_c);
	struct ref_run u;
	memset(&u, 0, sizeof u);
	u.r = r;
	u.m = &m;
	u.tk = &tk;
	u.tx = malloc((tk.n + 2) * sizeof *u.tx);
	u.tv = malloc((tk.n + 2) * sizeof *u.tv);
	u.rel = calloc(tk.n + 2, sizeof *u.rel);
	if (m.force_brake)
		u.cv = calloc(tk.n + 2, sizeof *u.cv);
	u.v_low = INFINITY;
	if (!u.tx || !u.tv || !u.rel || (m.force_brake && !u.cv)) {
		res->status = REF_UNMODELLED;
		snprintf(res->why, sizeof res->why, "out of memory");
	}
	/* as the simulator does, every section's braking curves first: a
	 * descent the brakes cannot hold refuses the run before it starts */
	for (size_t i = 0; u.cv && i < nsec && res->status == REF_OK; i++) {
		u.status = REF_OK;
		if (ref_section_targets(&u, i)) {
			res->status = u.status == REF_OK ? REF_UNMODELLED : u.status;
			res->failed = i;
		}
		ref_curves_free(&u);
	}
	for (size_t i = 0; i < nsec && res->status == REF_OK; i++) {
		u.status = REF_OK;
		ref_section_run(&u, i, res);
		ref_curves_free(&u);
		if (u.status != REF_OK) {
			res->status = u.status;
			res->failed = i;
			break;
		}
		res->nsec = i + 1;
		double dwell = i + 2 < r->nstops ? r->stops[i + 1].dwell_s : 0;
		res->running_s += res->sec[i].t_s;
		res->run_s += res->sec[i].t_s + dwell;
		res->wheel_J += res->sec[i].wheel_J;
		res->brake_J += res->sec[i].brake_J;
		res->elec_J += res->sec[i].elec_J;
	}
	res->v_low_mps = u.v_low;
	res->regen_eff = m.regen_eff;
	res->eff = m.eff;
	res->regen_J = m.regen_eff * res->elec_J;
	res->aux_J = m.aux_W * res->run_s;
	res->input_J = res->wheel_J / m.eff + res->aux_J - res->regen_J;
	free(u.tx);
	free(u.tv);
	free(u.rel);
	free(u.cv);
	free(tk.p);
}

#endif
