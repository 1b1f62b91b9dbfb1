/* sim.c - the technical minimum running time, integrated with SUNDIALS CVODE.
 *
 * State y = (s, v, W_trac, W_brake, W_elec, W_res, W_grad): head
 * position (m), speed (m/s) and the work integrals (J) of the forces.  Time
 * is the independent variable:
 *
 *     ds/dt = v
 *     m_eff dv/dt = F - F_b - W(s, v)
 *     W = W_train(s, v) + (w_line(s) + w_gradient(s))/1000 M g
 *     W_train = (A + B v) + f_open(s) (A_w + B_w v) + f_aero(s) C v^2
 *     d(W_x)/dt = F_x v           for each force F_x
 *
 * where C v^2 is the drag of the train's own speed and A_w + B_w v the
 * headwind allowance's share of c (v + dv)^2 (c dv^2 + 2 c dv v): in the
 * open f_open = f_aero = 1, the whole c (v + dv)^2; in a tunnel of factor f
 * f_open = 0 (no wind) and f_aero = f, so f c v^2.  The line terms and f_open,
 * f_aero are averaged over the train length (strip: the share of the train
 * in the open, the mean factor) or taken at the head (point).  The regime
 * fixes F and F_b:
 *
 *     accelerate   F = min(TE(v), P/v, mu(v) g M_adh), F_b = 0
 *     hold         dv/dt = 0: F = max(W, 0), F_b = max(-W, 0)
 *     brake        dv/dt = -b (service deceleration): F_b - F = m_eff b - W;
 *                  where every vehicle states its braking force F_B and m_eff b
 *                  - W would ask more, F_b = F_B and dv/dt = -(F_B + W)/m_eff
 *                  (a lower deceleration on a descent: the train brakes
 *                  earlier, and the run reports where)
 *
 * Braking curves: with a constant deceleration b every curve into a target
 * (x_t, v_t) is v^2 = v_t^2 + 2 b (x_t - s); in (s, v^2) they are parallel,
 * so the envelope is v^2 = K(s) - 2 b s with K(s) the least v_t^2 + 2 b x_t
 * over the targets ahead (a suffix minimum).  Targets are the drops of the
 * ceiling and the next stop.
 *
 * Events are root functions: the head reaching the next position where the
 * right-hand side changes (head or rear at a section boundary, a ceiling
 * change), the ceiling reached, the braking curve met, the effort falling
 * short of the resistance while holding, and the speed falling to a stall.
 * At each event the state is set exactly onto the event and CVODE is
 * re-initialised (ts_ode_reinit) with the new regime. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"
#include "ode.h"
#include "track.h"

enum { Y_S, Y_V, Y_TRAC, Y_BRAKE, Y_ELEC, Y_RES, Y_GRAD, NY };
/* CVODE integrates (s, v) only; the work integrals are quadratures of its
 * dense output over each stretch between two returns (Gauss-Legendre, three
 * points), so their error scales with each stretch's own work, not with the
 * total so far as it would as states under a relative tolerance. */
#define NYC 2
enum { G_EVENT, G_1, G_2, G_3, G_MIN, G_ACC, G_CREEP, G_KINK, G_MINF, NG };

#define STALL_SPEED_MPS 0.01      /* below this while decelerating: stalled */
#define NO_CURVE_Q 1e12           /* v^2 where no braking curve applies (m^2/s^2) */
#define MAX_STEPS_PER_RUN 5000000L
#define MAX_SEGMENT_TIME_S 1e7
#define TS_MAX_THREADS 4
/* the line terms locked between events: gradient, line (curves, switches),
 * aero (the factor on c v^2), open (the open-air share of the headwind terms) */
enum { L_GRAD, L_LINE, L_AERO, L_OPEN, NLOCK };

const char *ts_regime_name(enum ts_regime r)
{
	static const char *const n[] = {"accelerate", "hold", "coast", "brake", "dwell"};
	return (unsigned)r < 5 ? n[r] : "?";
}

struct ts_sim {
	const struct ts_route *route;
	const struct ts_train *train;
	struct ts_sim_opts o;
	struct ts_track tk;
	/* W_train = d_mech(v) + f_open d_wind(v) + f_aero d_aero(v) (ts_davis_parts) */
	struct ts_davis d_mech, d_wind, d_aero;
	double mass_kg, meff_kg, weight_N, decel_mps2;
	double start_N;       /* basic resistance at rest, starting (ts_phys_start_resistance_N) */
	double start_accel_mps2; /* the minimum starting acceleration (ts_sim_opts) */
	double efficiency, regen_force_N, regen_power_W, regen_eff;
	/* ceiling drops as braking targets: position and suffix minimum of v^2 + 2 b x */
	size_t ntargets;
	double *target_x, *target_kmin;
	/* braking-force model: the relevant braking curves of every section,
	 * integrated backwards from their targets, in order of position */
	int force_brake;
	double brake_force_N;
	/* the service deceleration capped by the braking force (force_brake
	 * is then set too: the curves are traced, not parabolas) */
	int cap_decel;
	size_t ncurves;
	struct bcurve *curves;
	const struct bcurve *cur;   /* the curve of the envelope ahead of the head */
	size_t curve_hint;
	double back_vmax, back_smin, back_next;

	/* the current phase */
	enum ts_regime reg;
	double ceiling_mps;   /* C at the head, constant until the next event */
	double brake_k;       /* K of the braking envelope */
	double next_x;        /* next event position (or the segment's end) */
	double seg_end;

	size_t hint[NLOCK][2]; /* profile cursors: gradient, line, aero, open (head, rear) */
	/* The line terms change their law at every event: under the point-mass
	 * model they jump, under the strip model their means over the train turn
	 * a kink.  Between two events the right-hand side keeps the pieces the
	 * phase began in (values, and the means' slopes), so a CVODE step that
	 * reaches past an event before the root is found still integrates the
	 * smooth continuation, the root lands exactly, and no profile lookup is
	 * made on the way. */
	int locked;
	double lock_x;        /* where the lock was taken */
	double lock_val[NLOCK];   /* gradient, line, aero, open values there (strip means
				     or point values) */
	double lock_slope[NLOCK]; /* their slopes in x up to the next event (0 for a point mass) */
	/* the acceleration at the end of CVODE's last step, which the next step's
	 * quadrature starts from (valid while the lock and the regime stay) */
	int end_valid;
	enum ts_regime end_reg;
	double end_x, end_v, end_a;
	/* the minimum-speed rule (ts_sim_opts.min_speed_mps): in force in the
	 * current phase where the ceiling allows the minimum speed V; armed
	 * once the train runs at V or more there (falling below V is then the
	 * rule broken); below V, at v, it must be able to pass every speed up to
	 * V where it is, F(u) >= W(x, u) for u in [v, V] (short_max) */
	int mforce;
	int armed;
	double f_min_N;
	int creep;            /* accelerating below the stall speed: G_CREEP is armed */
	/* CVODE's position state is measured from x0, the head position at the
	 * last (re-)initialisation, so its relative tolerance applies to the
	 * distance run since then, not to the distance from the line's origin
	 * (which loosened it to millimetres tens of kilometres out) */
	double x0;
	/* speeds where the available effort has a kink (ts_phys_effort_kinks):
	 * accelerating, CVODE restarts at each, as at a section boundary */
	double *kinks;
	size_t nkinks;
	double kink_lo, kink_hi; /* the smooth piece of the current phase */
	const struct ts_drive *drive; /* how the current section is driven (NULL: fastest) */
	double coast_x;       /* coasting from here on (INFINITY: never) */
	double kmin_scale;    /* the ceiling scale target_kmin was made for */
	int end_open;         /* the current section runs through its end */

	struct ts_ode *ode;   /* CVODE on (s - x0, v) */
	long rhs_evals;

	/* Sections between stops are independent (each starts and ends at
	 * standstill): a run may hand some to workers, copies of this setup
	 * that share its read-only data (route, track, curves, targets, kinks)
	 * and have their own integrator and phase state.  Made on first use,
	 * dropped when the train changes. */
	int nworkers;
	struct ts_sim *workers[TS_MAX_THREADS - 1];
};

/* A braking curve v^2 = q(s) into target (x_t, v_t), as points with the
 * slope dq/ds = -2 a_b for cubic Hermite interpolation; s ascending, the
 * curve holds on [s[0], x_t]. */
struct bcurve {
	double x_t, v_t;
	size_t n, cap;
	double *s, *q, *dq;
};

#define TS_REG_BACK ((enum ts_regime)10) /* internal: a braking curve, backwards in time */

/* Lock the line terms to the pieces the head and the rear enter from @x
 * moving in direction @dir (+1 forward, -1 backwards in time): see struct
 * ts_sim.  The pieces are taken a micrometre on, so a head position snapped
 * onto an event (a boundary plus the train length, say) never picks the
 * piece it is leaving. */
static void lock_at(struct ts_sim *s, double x, int dir)
{
	const struct ts_profile *p[NLOCK] = {&s->tk.gradient, &s->tk.line, &s->tk.aero,
					     &s->tk.open};
	double L = s->tk.train_length_m, d = dir * 1e-6;
	s->lock_x = x;
	s->end_valid = 0;
	for (int k = 0; k < NLOCK; k++) {
		if (L > 0) {
			s->lock_val[k] = ts_profile_mean(p[k], x, L);
			s->lock_slope[k] =
				(ts_profile_at(p[k], x + d) - ts_profile_at(p[k], x - L + d)) / L;
		} else {
			s->lock_val[k] = ts_profile_at(p[k], x + d);
			s->lock_slope[k] = 0;
		}
	}
	s->locked = 1;
}

struct lock_state {
	double x, val[NLOCK], slope[NLOCK];
};

static void lock_save(const struct ts_sim *s, struct lock_state *l)
{
	l->x = s->lock_x;
	memcpy(l->val, s->lock_val, sizeof l->val);
	memcpy(l->slope, s->lock_slope, sizeof l->slope);
}

/* Whether the lock taken at an event continues the one before it (the same
 * pieces: equal slopes, values continuous); if so, the earlier one is put
 * back, so that the right-hand side CVODE integrates stays the same. */
static int lock_restore_same(struct ts_sim *s, const struct lock_state *l)
{
	if (!s->locked)
		return 0;
	for (int k = 0; k < NLOCK; k++) {
		double cont = l->val[k] + l->slope[k] * (s->lock_x - l->x);
		if (s->lock_slope[k] != l->slope[k] ||
		    fabs(s->lock_val[k] - cont) > 1e-12 * (1 + fabs(cont)))
			return 0;
	}
	s->lock_x = l->x;
	memcpy(s->lock_val, l->val, sizeof l->val);
	return 1;
}

static void km(char *buf, size_t n, double x)
{
	snprintf(buf, n, "%.3f km", x / 1000);
}

/* ---- forces ---- */

struct fstate {
	double F, Fb, W, w_train, w_grad, w_line, a;
};

static double davis(const struct ts_davis *d, double v)
{
	return d->a_N + (d->b_Ns_per_m + d->c_Ns2_per_m2 * v) * v;
}

static double available(const struct ts_sim *s, double v)
{
	struct ts_effort ef;
	ts_phys_effort(s->train, &s->o.phys, v, &ef);
	return ef.available_N;
}

/* Resistance at head position @x and speed @v, split into its parts. */
static double resistance(struct ts_sim *s, double x, double v, struct fstate *f)
{
	double L = s->tk.train_length_m, aero, open;
	if (s->locked) {
		double d = x - s->lock_x;
		f->w_grad = s->lock_val[L_GRAD] + s->lock_slope[L_GRAD] * d;
		f->w_line = s->lock_val[L_LINE] + s->lock_slope[L_LINE] * d;
		aero = s->lock_val[L_AERO] + s->lock_slope[L_AERO] * d;
		open = s->lock_val[L_OPEN] + s->lock_slope[L_OPEN] * d;
	} else {
		f->w_grad = ts_profile_mean_hint(&s->tk.gradient, x, L, s->hint[L_GRAD]);
		f->w_line = ts_profile_mean_hint(&s->tk.line, x, L, s->hint[L_LINE]);
		aero = ts_profile_mean_hint(&s->tk.aero, x, L, s->hint[L_AERO]);
		open = ts_profile_mean_hint(&s->tk.open, x, L, s->hint[L_OPEN]);
	}
	double wt = davis(&s->d_mech, v) + open * davis(&s->d_wind, v) + aero * davis(&s->d_aero, v);
	f->w_train = 1000.0 * wt / s->weight_N;
	f->W = wt + (f->w_grad + f->w_line) / 1000.0 * s->weight_N;
	return f->W;
}

static void forces(struct ts_sim *s, enum ts_regime reg, double x, double v,
		   struct fstate *f)
{
	if (v < 0)
		v = 0;
	double W = resistance(s, x, v, f);
	f->F = f->Fb = 0;
	switch ((int)reg) {
	case TS_REG_ACCEL:
		f->F = available(s, v);
		f->a = (f->F - W) / s->meff_kg;
		break;
	case TS_REG_HOLD:
		if (W >= 0)
			f->F = W;
		else
			f->Fb = -W;
		f->a = 0;
		break;
	case TS_REG_BACK:
	case TS_REG_BRAKE: {
		double need = s->meff_kg * s->decel_mps2 - W;
		if (s->force_brake && (!s->cap_decel || need > s->brake_force_N)) {
			f->Fb = s->brake_force_N;
			f->a = -(s->brake_force_N + W) / s->meff_kg;
			break;
		}
		if (need >= 0)
			f->Fb = need;
		else
			f->F = -need;
		f->a = -s->decel_mps2;
		break;
	}
	case TS_REG_COAST:
	case TS_REG_DWELL:
	default:
		f->a = reg == TS_REG_DWELL ? 0 : -W / s->meff_kg;
		break;
	}
}

static double electric_brake(const struct ts_sim *s, double Fb, double v)
{
	double fe = Fb < s->regen_force_N ? Fb : s->regen_force_N;
	if (v > 0 && s->regen_power_W / v < fe)
		fe = s->regen_power_W / v;
	return fe;
}

static int rhs(double t, const double *y, double *dy, void *data)
{
	(void)t;
	struct ts_sim *s = data;
	double v = y[Y_V] > 0 ? y[Y_V] : 0;
	struct fstate f;
	forces(s, s->reg, s->x0 + y[Y_S], v, &f);
	s->rhs_evals++;
	if (s->reg == TS_REG_BACK) {
		/* reversed time: the curve is traced from its target backwards */
		dy[Y_S] = -v;
		dy[Y_V] = -f.a;
		return 0;
	}
	dy[Y_S] = v;
	dy[Y_V] = f.a;
	return 0;
}

/* v^2 of the braking curve at @x under which the train must stay. */
static double curve_q(struct ts_sim *s, const struct bcurve *c, double x)
{
	/* before the curve's start the train may go as fast as anything: a huge
	 * but finite value, as CVODE's root finding needs finite functions */
	if (!c || x < c->s[0])
		return NO_CURVE_Q;
	if (x >= c->s[c->n - 1])
		return c->q[c->n - 1];
	size_t j = s->curve_hint;
	if (!(j + 1 < c->n && c->s[j] <= x && x < c->s[j + 1])) {
		size_t lo = 0, hi = c->n - 1;
		while (hi - lo > 1) {
			size_t mid = (lo + hi) / 2;
			if (c->s[mid] <= x)
				lo = mid;
			else
				hi = mid;
		}
		j = s->curve_hint = lo;
	}
	double h = c->s[j + 1] - c->s[j], t = (x - c->s[j]) / h;
	double t2 = t * t, t3 = t2 * t;
	return (2 * t3 - 3 * t2 + 1) * c->q[j] + (t3 - 2 * t2 + t) * h * c->dq[j] +
	       (-2 * t3 + 3 * t2) * c->q[j + 1] + (t3 - t2) * h * c->dq[j + 1];
}

static double envelope(struct ts_sim *s, double x)
{
	if (s->force_brake)
		return curve_q(s, s->cur, x);
	return s->brake_k - 2 * s->decel_mps2 * x;
}

/* Below the stall speed after a start: the effort left over at the stall
 * speed at head position @x.  Where it is negative the train cannot pass
 * that speed: it creeps towards a balance at a few metres an hour, a stall
 * in all but name, and is reported as one. */
static double creep_margin(struct ts_sim *s, double x)
{
	struct fstate f;
	return available(s, STALL_SPEED_MPS) - resistance(s, x, STALL_SPEED_MPS, &f);
}

/* The largest shortfall W(x, u) - F(u) over the speeds u in [v, V] (V the
 * minimum speed) at head position @x: a train below V must be able to pass
 * every speed up to V where it is, or it settles short of V (an effort that
 * dips or rises with speed balances below V though F(V) >= W(x, V)).
 * Between two kinks of the available effort (ts_phys_effort_kinks) F is one
 * smooth limit: a tractive-effort or adhesion table, linear in u, or a
 * constant, the power P/u or an adhesion curve, which fall with u; W is
 * A + B u + C u^2 with B, C >= 0.  So W - F is convex or rising on each
 * piece, and its largest value lies at v, at V or at a kink between. */
struct shortmax {
	double u, W, F, w_grad;
};

static void short_at(struct ts_sim *s, double x, double u, double *best, struct shortmax *m)
{
	struct fstate f;
	double W = resistance(s, x, u, &f), F = available(s, u);
	if (W - F > *best + 1e-9) {
		*best = W - F;
		m->u = u;
		m->W = W;
		m->F = F;
		m->w_grad = f.w_grad;
	}
}

static double short_max(struct ts_sim *s, double x, double v, struct shortmax *m)
{
	double vmin = s->o.min_speed_mps, best = -INFINITY;
	if (v < 0)
		v = 0;
	/* V first, so that a tie keeps V (the speed the rule names) */
	short_at(s, x, vmin, &best, m);
	short_at(s, x, v, &best, m);
	size_t lo = 0, hi = s->nkinks;
	while (lo < hi) { /* the first kink above v */
		size_t mid = lo + (hi - lo) / 2;
		if (s->kinks[mid] <= v)
			lo = mid + 1;
		else
			hi = mid;
	}
	for (size_t k = lo; k < s->nkinks && s->kinks[k] < vmin; k++)
		short_at(s, x, s->kinks[k], &best, m);
	return best;
}

static int roots(double t, const double *y, double *g, void *data)
{
	(void)t;
	struct ts_sim *s = data;
	double x = s->x0 + y[Y_S], v = y[Y_V];
	g[G_EVENT] = x - s->next_x;
	for (int k = G_1; k < NG; k++)
		g[k] = 1;
	switch ((int)s->reg) {
	case TS_REG_ACCEL: {
		g[G_1] = v - s->ceiling_mps;
		g[G_2] = v * v - envelope(s, x);
		g[G_3] = v - STALL_SPEED_MPS;
		if (s->creep)
			g[G_CREEP] = creep_margin(s, x);
		if (s->nkinks)
			g[G_KINK] = (v - s->kink_lo) * (s->kink_hi - v);
		/* offsets keep these from being identically zero at a balancing
		 * speed, which stops CVODE ("root found at and very near t") */
		if (s->o.min_speed_mps > 0)
			g[G_MIN] = v - s->o.min_speed_mps + 1e-9;
		if (s->mforce) {
			/* min over u in [v, V] of F(u) - W(x, u) (above V: at V),
			 * continuous in x and v; offset so that it is never
			 * identically zero.  Above V a root is only momentum. */
			struct shortmax m;
			double vmin = s->o.min_speed_mps;
			g[G_MINF] = -short_max(s, x, v < vmin ? v : vmin, &m) + 1e-6;
		}
		if (s->o.find_crests || s->o.min_speed_mps > 0) {
			struct fstate f;
			forces(s, TS_REG_ACCEL, x, v, &f);
			/* offset: at a balancing speed a may be exactly 0 for a while,
			 * and a root function that is identically zero stops CVODE */
			g[G_ACC] = f.a - 1e-12;
		}
		break;
	}
	case TS_REG_COAST:
		g[G_1] = v - s->ceiling_mps;
		g[G_2] = v * v - envelope(s, x);
		g[G_3] = v - STALL_SPEED_MPS;
		break;
	case TS_REG_HOLD: {
		struct fstate f;
		g[G_1] = available(s, v) - resistance(s, x, v, &f);
		g[G_2] = v * v - envelope(s, x);
		break;
	}
	case TS_REG_BACK: {
		struct fstate f;
		g[G_EVENT] = x - s->back_next;
		g[G_1] = v - s->back_vmax;
		double W = resistance(s, x, v, &f);
		g[G_2] = s->brake_force_N + W;
		g[G_3] = x - s->back_smin;
		if (s->cap_decel) /* where the cap starts or stops binding: a kink */
			g[G_KINK] = s->meff_kg * s->decel_mps2 - W - s->brake_force_N;
		break;
	}
	case TS_REG_BRAKE:
		g[G_1] = v;
		if (s->cap_decel) {
			struct fstate f;
			g[G_KINK] = s->meff_kg * s->decel_mps2 - resistance(s, x, v, &f) -
				    s->brake_force_N;
		}
		break;
	default:
		break;
	}
	return 0;
}

/* Restart CVODE at time @t from @y (head position and speed), its
 * position counted from there. */
static enum ts_status cv_load(struct ts_sim *s, double t, const double *y, struct ts_err *e)
{
	double z[NYC] = {0, y[Y_V]};
	s->x0 = y[Y_S];
	return ts_ode_reinit(s->ode, t, z, e);
}

/* CVODE's state as head position and speed into @y. */
static void cv_fetch(const struct ts_sim *s, double *y)
{
	const double *z = ts_ode_y(s->ode);
	y[Y_S] = s->x0 + z[Y_S];
	y[Y_V] = z[Y_V];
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
	free(s);
}

static int curve_push(struct bcurve *c, double x, double v, double a)
{
	if (c->n == c->cap) {
		size_t nc = c->cap ? 2 * c->cap : 64;
		double *ns = realloc(c->s, nc * sizeof *ns);
		if (ns)
			c->s = ns;
		double *nq = realloc(c->q, nc * sizeof *nq);
		if (nq)
			c->q = nq;
		double *nd = realloc(c->dq, nc * sizeof *nd);
		if (nd)
			c->dq = nd;
		if (!ns || !nq || !nd)
			return -1;
		c->cap = nc;
	}
	c->s[c->n] = x;
	c->q[c->n] = v * v;
	c->dq[c->n] = -2 * a; /* d(v^2)/ds = 2 v dv/ds = 2 dv/dt */
	c->n++;
	return 0;
}

static double event_before(const struct ts_track *tk, double x)
{
	size_t k = ts_track_next_event(tk, x - 1e-9);
	while (k > 0 && tk->events[k - 1] >= x - 1e-9)
		k--;
	return k > 0 ? tk->events[k - 1] : -INFINITY;
}

static enum ts_status cannot_brake(const struct ts_sim *s, const struct fstate *f, double x,
				   struct ts_err *e)
{
	char where[32], needs[200];
	km(where, sizeof where, x);
	ts_force_phrase(needs, sizeof needs, "needs more than", " of braking", "has", -f->W,
			s->brake_force_N);
	return ts_err_set(e, TS_ERR_PHYSICS, "train cannot brake at %s on %.1f permille: %s",
			  where, f->w_grad, needs);
}

/* Trace the braking curve into (x_t, v_t) backwards in time with CVODE,
 * down to @s0 or up to @vmax.  A descent on which the brakes cannot hold the
 * train is a result (TS_ERR_PHYSICS). */
static enum ts_status trace_curve(struct ts_sim *s, struct bcurve *c, double s0, double vmax,
				  struct ts_err *e)
{
	double y[NY] = {0};
	y[Y_S] = c->x_t;
	y[Y_V] = c->v_t;
	s->reg = TS_REG_BACK;
	s->back_vmax = vmax;
	s->back_smin = s0;
	s->back_next = event_before(&s->tk, c->x_t);
	struct fstate f;
	double t = 0;
	lock_at(s, y[Y_S], -1);
	for (;;) {
		forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
		if (curve_push(c, y[Y_S], y[Y_V], -f.a))
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		if (!(f.a < 0))
			return cannot_brake(s, &f, y[Y_S], e);
		if (y[Y_S] <= s0 + 1e-9 || y[Y_V] >= vmax)
			break;
		lock_at(s, y[Y_S], -1); /* going backwards: the piece behind */
		/* the piece behind an event may be a descent the brakes cannot hold:
		 * a root of G_2 cannot find what is already negative at the start */
		forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
		if (!(f.a < 0))
			return cannot_brake(s, &f, y[Y_S], e);
		int dir[NG] = {-1, 1, -1, -1, 0, 0, 0, 0, 0};
		enum ts_status st = cv_load(s, t, y, e);
		if (st || (st = ts_ode_set_root_direction(s->ode, dir, e)))
			return st;
		enum ts_ode_stop stop;
		do {
			double tr;
			st = ts_ode_step(s->ode, t + MAX_SEGMENT_TIME_S, TS_ODE_ONE_STEP, &tr, &stop, NULL);
			if (!st && stop == TS_ODE_CLOSE_ROOTS)
				st = TS_ERR_SOLVER;
			if (st)
				return ts_err_set(e, st, "CVODE failed on a braking curve: %s",
						  ts_ode_why(s->ode));
			t = tr;
			cv_fetch(s, y);
			if (stop != TS_ODE_AT_ROOT) {
				forces(s, TS_REG_BACK, y[Y_S], y[Y_V], &f);
				if (!(y[Y_V] > 0)) /* a missed G_2 root: never trace on */
					return cannot_brake(s, &f, y[Y_S], e);
				if (curve_push(c, y[Y_S], y[Y_V], -f.a))
					return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
			}
		} while (stop != TS_ODE_AT_ROOT);
		int info[NG] = {0};
		ts_ode_roots_found(s->ode, info);
		if (info[G_EVENT]) {
			y[Y_S] = s->back_next;
			s->back_next = event_before(&s->tk, y[Y_S]);
		}
		if (info[G_3])
			y[Y_S] = s0;
		if (info[G_1])
			y[Y_V] = vmax;
		/* info[G_2]: the brakes no longer decelerate; reported above */
	}
	/* ascending positions */
	for (size_t i = 0, j = c->n - 1; i < j; i++, j--) {
		double ts = c->s[i], tq = c->q[i], td = c->dq[i];
		c->s[i] = c->s[j], c->q[i] = c->q[j], c->dq[i] = c->dq[j];
		c->s[j] = ts, c->q[j] = tq, c->dq[j] = td;
	}
	/* drop duplicate positions (an event point recorded twice) */
	size_t m = 0;
	for (size_t i = 0; i < c->n; i++) {
		if (m && c->s[i] <= c->s[m - 1] + 1e-12) {
			c->s[m - 1] = c->s[i], c->q[m - 1] = c->q[i], c->dq[m - 1] = c->dq[i];
			continue;
		}
		c->s[m] = c->s[i], c->q[m] = c->q[i], c->dq[m] = c->dq[i];
		m++;
	}
	c->n = m;
	return TS_OK;
}

/* The relevant braking curves of every section, backwards from the stop:
 * curves of one equation of motion cannot cross, so a target whose speed
 * lies under the envelope of the later ones owns the envelope before it,
 * and one above it is never binding. */
static enum ts_status build_curves(struct ts_sim *s, struct ts_err *e)
{
	const struct ts_route *rt = s->route;
	const struct ts_profile *c = &s->tk.ceiling;
	double vmax = 0;
	for (size_t k = 0; k < c->n; k++)
		if (c->val[k] > vmax)
			vmax = c->val[k];
	vmax += 1;
	size_t cap = 0;
	enum ts_status st = TS_OK;
	for (size_t i = 0; i + 1 < rt->nstops && !st; i++) {
		double s0 = rt->stops[i].at_m, s1 = rt->stops[i + 1].at_m;
		size_t first = s->ncurves;
		/* candidates from the stop backwards: the stop, then every ceiling drop */
		size_t k = c->n;
		int stop_done = s->o.open_end && i + 2 == rt->nstops; /* no stop to brake for */
		while (!st) {
			double xt, vt;
			if (!stop_done) {
				xt = s1, vt = 0;
				stop_done = 1;
			} else {
				while (k > 1 && !(c->x[k - 1] < s1 && c->x[k - 1] > s0 &&
						  c->val[k - 1] < c->val[k - 2]))
					k--;
				if (k <= 1)
					break;
				k--;
				xt = c->x[k], vt = c->val[k];
			}
			if (s->ncurves > first) {
				const struct bcurve *later = &s->curves[s->ncurves - 1];
				s->curve_hint = 0;
				if (!(vt * vt < curve_q(s, later, xt)))
					continue;
			}
			if (s->ncurves == cap) {
				size_t nc = cap ? 2 * cap : 16;
				struct bcurve *n = realloc(s->curves, nc * sizeof *n);
				if (!n)
					return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
				s->curves = n;
				cap = nc;
			}
			struct bcurve *bc = &s->curves[s->ncurves++];
			memset(bc, 0, sizeof *bc);
			bc->x_t = xt;
			bc->v_t = vt;
			st = trace_curve(s, bc, s0, vmax, e);
		}
		/* this section's curves were made from the stop backwards: put them in order */
		for (size_t a = first, b = s->ncurves - 1; a < b && s->ncurves > first; a++, b--) {
			struct bcurve tmp = s->curves[a];
			s->curves[a] = s->curves[b];
			s->curves[b] = tmp;
		}
	}
	return st;
}

/* K = (scale v_t)^2 + 2 b x_t of every target and their suffix minimum. */
static void scale_targets(struct ts_sim *s, double scale)
{
	if (scale == s->kmin_scale)
		return;
	const struct ts_profile *c = &s->tk.ceiling;
	size_t n = 0;
	for (size_t k = 1; k < c->n; k++)
		if (c->val[k] < c->val[k - 1]) {
			double v = scale * c->val[k];
			s->target_kmin[n++] = v * v + 2 * s->decel_mps2 * c->x[k];
		}
	for (size_t k = n; k-- > 1;)
		if (s->target_kmin[k] < s->target_kmin[k - 1])
			s->target_kmin[k - 1] = s->target_kmin[k];
	s->kmin_scale = scale;
}

static enum ts_status build_targets(struct ts_sim *s, struct ts_err *e)
{
	const struct ts_profile *c = &s->tk.ceiling;
	size_t n = 0;
	for (size_t k = 1; k < c->n; k++)
		n += c->val[k] < c->val[k - 1];
	s->target_x = malloc((n ? n : 1) * sizeof *s->target_x);
	s->target_kmin = malloc((n ? n : 1) * sizeof *s->target_kmin);
	if (!s->target_x || !s->target_kmin)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	n = 0;
	for (size_t k = 1; k < c->n; k++)
		if (c->val[k] < c->val[k - 1]) {
			s->target_x[n] = c->x[k];
			n++;
		}
	s->ntargets = n;
	s->kmin_scale = 0;
	scale_targets(s, 1);
	return TS_OK;
}

/* Everything that depends on the train: masses, resistance, the track as
 * this train meets it, braking targets and curves.  Called again for a new
 * train on the same route, keeping the integrator. */
static void release_train_data(struct ts_sim *s)
{
	ts_track_release(&s->tk);
	free(s->target_x);
	free(s->target_kmin);
	s->target_x = s->target_kmin = NULL;
	s->ntargets = 0;
	for (size_t i = 0; i < s->ncurves; i++) {
		free(s->curves[i].s);
		free(s->curves[i].q);
		free(s->curves[i].dq);
	}
	free(s->curves);
	s->curves = NULL;
	s->ncurves = 0;
	s->cur = NULL;
	free(s->kinks);
	s->kinks = NULL;
	s->nkinks = 0;
}

static enum ts_status prepare(struct ts_sim *s, const struct ts_train *train, struct ts_err *e)
{
	workers_release(s);
	release_train_data(s);
	s->train = train;
	s->regen_force_N = s->regen_power_W = 0;
	double g = s->o.phys.gravity_mps2;
	s->mass_kg = train->mass_kg;
	s->meff_kg = train->eff_mass_kg;
	s->weight_N = train->mass_kg * g;
	s->decel_mps2 = train->brake_decel_mps2;
	struct ts_davis_parts parts = ts_phys_train_davis_parts(train, g);
	s->d_mech = parts.mech;
	s->d_wind = parts.wind;
	s->d_aero = parts.aero;

	double units = 0, eff = 0, regen_eff_w = 0;
	for (size_t i = 0; i < train->ngroups; i++) {
		const struct ts_vehicle *v = train->groups[i].v;
		double n = train->groups[i].count;
		if (!v->has_traction)
			continue;
		units += n;
		eff += n * v->efficiency;
		s->regen_force_N += n * v->regen_force_N;
		s->regen_power_W += n * v->regen_power_W;
		regen_eff_w += n * v->regen_force_N * v->regen_efficiency;
	}
	s->efficiency = units > 0 ? eff / units : 1;
	size_t nk = ts_phys_effort_kinks(train, &s->o.phys, 1.5 * train->max_speed_mps + 1, &s->kinks);
	if (nk == (size_t)-1)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	s->nkinks = nk;
	s->regen_eff = s->regen_force_N > 0 ? regen_eff_w / s->regen_force_N : 0;

	/* the braking-force model when every vehicle states its braking force */
	s->force_brake = train->brake_force_N > 0;
	for (size_t i = 0; i < train->ngroups; i++)
		if (!(train->groups[i].v->brake_force_N > 0))
			s->force_brake = 0;
	/* with a service deceleration as well, that deceleration is the law and
	 * the braking force its cap */
	s->cap_decel = s->force_brake && s->decel_mps2 > 0;
	s->brake_force_N = train->brake_force_N;
	if (!s->force_brake && !(s->decel_mps2 > 0))
		return ts_err_set(e, TS_ERR_INPUT,
				  "train '%s' has no service deceleration (braking: deceleration)",
				  train->spec);
	s->f_min_N = s->o.min_speed_mps > 0 ? available(s, s->o.min_speed_mps) : 0;
	s->start_N = ts_phys_start_resistance_N(train, g);
	s->start_accel_mps2 = s->o.min_start_accel_mps2 >= 0 ? s->o.min_start_accel_mps2
							     : ts_phys_default_start_accel_mps2(train);
	enum ts_status st = ts_track_build(&s->tk, s->route, train, &s->o.phys,
					   s->o.mass_model == TS_MASS_POINT, e);
	if (!st)
		st = build_targets(s, e);
	if (!st && s->force_brake && s->ode)
		st = build_curves(s, e);
	return st;

}

/* ", has F kN" after a need of @W N printed with @k decimals, @has the
 * verb: when the two print alike, what tells them apart, the difference in N
 * or, within 1 mN, that there is none to speak of. */
static void has_tail(char *buf, size_t n, const char *has, int k, double W, double F)
{
	char a[64], b[64];
	snprintf(a, sizeof a, "%.*f", k, W / 1000);
	snprintf(b, sizeof b, "%.*f", k, F / 1000);
	const char *they = strcmp(has, "have") ? "it" : "they";
	if (strcmp(a, b))
		snprintf(buf, n, ", %s %s kN", has, b);
	else if (fabs(W - F) >= 1e-3)
		snprintf(buf, n, ", %s %s kN, %.2g N %s", has, b, fabs(W - F),
			 W > F ? "short" : "to spare");
	else
		snprintf(buf, n, ", as much as %s %s (to within 1 mN), and no margin", they, has);
}

void ts_force_phrase(char *buf, size_t n, const char *needs, const char *what, const char *has,
		     double W, double F)
{
	int k = ts_kn_digits(W, F);
	char tail[128];
	has_tail(tail, sizeof tail, has, k, W, F);
	snprintf(buf, n, "%s %.*f kN%s%s", needs, k, W / 1000, what, tail);
}

void ts_start_phrase(char *buf, size_t n, const char *needs, const char *has, double W,
		     double a_mps2, double A, double F)
{
	int k = ts_kn_digits(W + A, F);
	char tail[128];
	has_tail(tail, sizeof tail, has, k, W + A, F);
	if (A == 0)
		snprintf(buf, n, "%s %.*f kN (starting resistance, gradient and curve)%s",
			 needs, k, W / 1000, tail);
	else
		snprintf(buf, n, "%s %.*f kN (starting resistance, gradient and curve %.*f kN, "
			 "%.3g m/s2 of acceleration %.*f kN)%s", needs, k, (W + A) / 1000, k,
			 W / 1000, a_mps2, k, A / 1000, tail);
}

/* The resistance of the train at rest at head position @x when it starts:
 * its starting (breakaway) resistance, or the running resistance at rest
 * where that is more, and the line terms under it. */
static double start_resistance(struct ts_sim *s, double x, struct fstate *f)
{
	resistance(s, x, 0, f);
	/* start_N is at least the running resistance at rest in the open air
	 * (ts_phys_start_resistance_N), which is the most it can be */
	return s->start_N + (f->w_grad + f->w_line) / 1000.0 * s->weight_N;
}

void ts_sim_start_check(struct ts_sim *s, struct ts_start_check *out)
{
	const struct ts_route *rt = s->route;
	s->locked = 0;
	memset(out, 0, sizeof *out);
	double worst = INFINITY, accel = s->meff_kg * s->start_accel_mps2;
	for (size_t i = 0; i + 1 < rt->nstops; i++) {
		struct fstate f;
		double W = start_resistance(s, rt->stops[i].at_m, &f);
		double F = available(s, 0);
		if (F - W - accel < worst) {
			worst = F - W - accel;
			out->stop = i;
			out->resistance_N = W;
			out->accel_N = accel;
			out->accel_mps2 = s->start_accel_mps2;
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
	double atol[NYC] = {s->o.rtol * 1e3, s->o.rtol * 1.0};
	struct ts_ode_spec sp = {.n = NYC, .rhs = rhs, .nroots = NG, .roots = roots, .data = s,
				 .t0 = 0, .rtol = s->o.rtol, .atolv = atol, .max_steps = 100000};
	return ts_ode_new(&sp, &s->ode, e);
}

/* A worker for parallel sections: @s's read-only data, its own integrator,
 * phase state and braking-target buffer. */
static struct ts_sim *worker_new(const struct ts_sim *s, struct ts_err *e)
{
	struct ts_sim *w = malloc(sizeof *w);
	if (!w)
		return NULL;
	*w = *s;
	w->ode = NULL;
	w->nworkers = 0;
	memset(w->workers, 0, sizeof w->workers);
	w->target_kmin = malloc((s->ntargets ? s->ntargets : 1) * sizeof *w->target_kmin);
	if (w->target_kmin && s->ntargets)
		memcpy(w->target_kmin, s->target_kmin, s->ntargets * sizeof *w->target_kmin);
	if (!w->target_kmin || cv_setup(w, e)) {
		cv_release(w);
		free(w->target_kmin);
		free(w);
		return NULL;
	}
	return w;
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
	struct ts_sim *s = calloc(1, sizeof *s);
	if (!s)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	s->route = route;
	s->train = train;
	s->o = *opts;
	if (!(s->o.rtol > 0 && s->o.rtol < 1e-2))
		s->o.rtol = 1e-8;
	enum ts_status st = prepare(s, train, e);
	if (st)
		goto fail;

	if ((st = cv_setup(s, e)))
		goto fail;
	if (s->force_brake && (st = build_curves(s, e)))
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
	free(r->sections);
	free(r->trace);
	free(r->ceiling);
	memset(r, 0, sizeof *r);
}

struct run {
	struct ts_sim *s;
	struct ts_sim_result *r;
	double t;
	double y[NY];
	size_t trace_cap;
	int failed_alloc;
	int moved;            /* the train has left its start (entry at speed counts) */
};

static double input_energy(const struct run *u, const double *y, double t_aux)
{
	const struct ts_sim *s = u->s;
	return y[Y_TRAC] / s->efficiency + s->train->aux_power_W * t_aux -
	       s->regen_eff * y[Y_ELEC];
}

static void record(struct run *u, enum ts_regime reg, double t_aux)
{
	struct ts_sim *s = u->s;
	struct ts_sim_result *r = u->r;
	double v = u->y[Y_V] > 0 ? u->y[Y_V] : 0;
	double c = ts_profile_at(&s->tk.ceiling, u->y[Y_S]);
	if (reg != TS_REG_DWELL && v - c > r->max_overspeed_mps)
		r->max_overspeed_mps = v - c;
	if (v > r->max_speed_mps)
		r->max_speed_mps = v;
	if ((reg == TS_REG_ACCEL || reg == TS_REG_HOLD) && u->moved && v < r->lowest_speed_mps) {
		r->lowest_speed_mps = v;
		r->lowest_speed_at_m = u->y[Y_S];
	}

	if (!s->o.record || u->failed_alloc)
		return;
	if (r->ntrace == u->trace_cap) {
		size_t nc = u->trace_cap ? 2 * u->trace_cap : 1024;
		struct ts_trace_row *nt = realloc(r->trace, nc * sizeof *nt);
		if (!nt) {
			u->failed_alloc = 1;
			return;
		}
		r->trace = nt;
		u->trace_cap = nc;
	}
	struct fstate f;
	forces(s, reg, u->y[Y_S], v, &f);
	struct ts_trace_row *row = &r->trace[r->ntrace++];
	row->t_s = u->t;
	row->s_m = u->y[Y_S];
	row->v_mps = v;
	row->a_mps2 = f.a;
	row->regime = reg;
	row->effort_N = f.F;
	row->brake_N = f.Fb;
	row->w_train_permille = f.w_train;
	row->w_gradient_permille = f.w_grad;
	row->w_curve_permille = f.w_line;
	row->power_W = (f.F - f.Fb) * v;
	row->energy_J = input_energy(u, u->y, t_aux);
}

/* A lowest point of the speed while the minimum-speed rule is armed: a
 * local minimum, or the speed where braking begins. */
static void note_low(struct run *u)
{
	struct ts_sim *s = u->s;
	double v = u->y[Y_V];
	if (!s->armed || !(v < u->r->min_speed_low_mps))
		return;
	struct fstate f;
	resistance(s, u->y[Y_S], v, &f);
	u->r->min_speed_low_mps = v;
	u->r->min_speed_low_at_m = u->y[Y_S];
	u->r->min_speed_low_gradient_permille = f.w_grad;
}

/* Service braking capped by the braking force over CVODE's last step, from
 * @x0 to the current place: judged at the step's end. */
static void note_capped(struct run *u, double x0)
{
	struct ts_sim *s = u->s;
	struct fstate f;
	double W = resistance(s, u->y[Y_S], u->y[Y_V], &f);
	if (!(s->meff_kg * s->decel_mps2 - W > s->brake_force_N))
		return;
	struct ts_sim_result *r = u->r;
	double a = (s->brake_force_N + W) / s->meff_kg;
	if (!(r->brake_capped_m > 0) || a < r->brake_capped_decel_mps2) {
		r->brake_capped_decel_mps2 = a;
		r->brake_capped_decel_at_m = u->y[Y_S];
		r->brake_capped_decel_gradient_permille = f.w_grad;
	}
	if (!(r->brake_capped_m > 0) || x0 < r->brake_capped_at_m) {
		struct fstate f0;
		resistance(s, x0, u->y[Y_V], &f0);
		r->brake_capped_at_m = x0;
		r->brake_capped_gradient_permille = f0.w_grad;
	}
	r->brake_capped_m += u->y[Y_S] - x0;
}

/* Below the minimum speed V under full effort where the rule is in force:
 * the shortfall W(x, u) - F(u) at the current place, the largest over u
 * in [v, V] (note_short), kept when it is the largest so far.  Returns it
 * (-INFINITY when the rule does not apply here). */
static double note_short(struct run *u)
{
	struct ts_sim *s = u->s;
	double vmin = s->o.min_speed_mps, v = u->y[Y_V];
	if (!s->mforce || s->reg != TS_REG_ACCEL || !(v < vmin))
		return -INFINITY;
	struct shortmax m;
	double d = short_max(s, u->y[Y_S], v, &m);
	struct ts_sim_result *r = u->r;
	/* the first place of the largest shortfall: a tie (the whole train on
	 * one gradient) keeps the earlier place */
	if (d > r->min_speed_short.short_N + 1e-6) {
		r->min_speed_short.short_N = d;
		r->min_speed_short.at_m = u->y[Y_S];
		r->min_speed_short.gradient_permille = m.w_grad;
		r->min_speed_short.v_mps = v;
		r->min_speed_short.speed_mps = m.u;
		r->min_speed_short.needs_N = m.W;
		r->min_speed_short.has_N = m.F;
	}
	return d;
}

static double brake_k_at(const struct ts_sim *s, double x)
{
	double k = s->end_open ? NO_CURVE_Q : 2 * s->decel_mps2 * s->seg_end;
	size_t lo = 0, hi = s->ntargets;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (s->target_x[mid] <= x + 1e-9)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo < s->ntargets && s->target_kmin[lo] < k)
		k = s->target_kmin[lo];
	return k;
}

/* Choose the regime at the current state; may snap v onto the ceiling. */
/* The first braking curve whose target lies ahead of @x. */
static const struct bcurve *curve_ahead(const struct ts_sim *s, double x)
{
	size_t lo = 0, hi = s->ncurves;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (s->curves[mid].x_t <= x + 1e-9)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < s->ncurves ? &s->curves[lo] : NULL;
}

static enum ts_status choose(struct run *u, const char *stop, int hint, int braking,
			     struct ts_err *e);

static void note_failure(struct run *u, int *flag, double x, double grad, double needs, double has)
{
	*flag = 1;
	u->r->failed_at_m = x;
	u->r->failed_gradient_permille = grad;
	u->r->failed_needs_N = needs;
	u->r->failed_has_N = has;
}

/* Choose the regime at the current state; may snap v onto the ceiling.
 * @hint forces the regime a closed-form phase ended into (-1: none). */
static enum ts_status decide(struct run *u, const char *stop, int hint, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	double x = u->y[Y_S], v = u->y[Y_V];
	lock_at(s, x, 1);
	s->ceiling_mps = ts_profile_at(&s->tk.ceiling, x);
	if (s->drive) {
		s->ceiling_mps *= s->drive->ceiling_scale;
		if (s->drive->cruise_mps > 0 && s->drive->cruise_mps < s->ceiling_mps)
			s->ceiling_mps = s->drive->cruise_mps;
	}
	/* braking on a curve goes on until its target is passed */
	int braking = s->reg == TS_REG_BRAKE && v > 0;
	if (s->force_brake) {
		const struct bcurve *c = curve_ahead(s, x);
		braking = braking && c == s->cur;
		s->cur = c;
		s->curve_hint = 0;
	} else {
		double k = brake_k_at(s, x);
		braking = braking && k == s->brake_k;
		s->brake_k = k;
	}
	enum ts_regime before = s->reg;
	enum ts_status st = choose(u, stop, hint, braking, e);
	double vmin = s->o.min_speed_mps;
	s->mforce = vmin > 0 && s->reg == TS_REG_ACCEL && s->ceiling_mps >= vmin - 1e-9;
	if (s->reg == TS_REG_BRAKE) {
		/* losing speed under full effort until braking: a lowest point
		 * (holding a ceiling is not) */
		if (before == TS_REG_ACCEL)
			note_low(u);
		s->armed = 0;
	} else if (vmin > 0 && s->ceiling_mps < vmin - 1e-9) {
		s->armed = 0; /* the rule is out of force under a lower ceiling */
	} else if (vmin > 0 && u->y[Y_V] >= vmin) {
		s->armed = 1;
	}
	return st;
}

static enum ts_status choose(struct run *u, const char *stop, int hint, int braking,
			     struct ts_err *e)
{
	struct ts_sim *s = u->s;
	double x = u->y[Y_S], v = u->y[Y_V];
	size_t k = ts_track_next_event(&s->tk, x + 1e-9);
	s->next_x = k < s->tk.nevents && s->tk.events[k] < s->seg_end ? s->tk.events[k] : s->seg_end;
	double vb2 = envelope(s, x);
	if (hint == TS_REG_ACCEL) {
		s->reg = x >= s->coast_x - 1e-9 ? TS_REG_COAST : TS_REG_ACCEL;
		return TS_OK;
	}
	if (hint == TS_REG_BRAKE || braking ||
	    (v > 0 && isfinite(vb2) && v * v >= vb2 - 1e-9 * (fabs(vb2) + 1))) {
		s->reg = TS_REG_BRAKE;
		/* Into the stop the speed root ends the phase: near standstill the
		 * position creeps up quadratically, so a root on it would place the
		 * arrival time poorly (a position error e is a time error sqrt(2e/b)). */
		if (s->next_x >= s->seg_end && !s->end_open)
			s->next_x = INFINITY;
		return TS_OK;
	}
	struct fstate f;
	char where[32];
	int coasting = x >= s->coast_x - 1e-9;
	if (s->coast_x > x + 1e-9 && s->coast_x < s->next_x)
		s->next_x = s->coast_x;
	if (coasting) {
		/* no traction: hold a limit downhill with the brakes, else coast */
		if (v >= s->ceiling_mps - 1e-9 && hint != TS_REG_ACCEL &&
		    resistance(s, x, s->ceiling_mps, &f) <= 0) {
			u->y[Y_V] = s->ceiling_mps;
			s->reg = TS_REG_HOLD;
		} else {
			s->reg = TS_REG_COAST;
		}
		return TS_OK;
	}
	if (v >= s->ceiling_mps - 1e-9) {
		u->y[Y_V] = v = s->ceiling_mps;
		double W = resistance(s, x, v, &f);
		s->reg = available(s, v) >= W ? TS_REG_HOLD : TS_REG_ACCEL;
		if (s->reg == TS_REG_HOLD && s->force_brake) {
			/* holding on a descent needs braking; W is linear up to next_x */
			double W1 = resistance(s, s->next_x, v, &f);
			double worst = W < W1 ? W : W1;
			if (-worst > s->brake_force_N) {
				char needs[200];
				km(where, sizeof where, W < W1 ? x : s->next_x);
				ts_force_phrase(needs, sizeof needs, "needs", " of braking", "has", -worst,
						s->brake_force_N);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train cannot hold %.1f km/h at %s on %.1f permille: %s",
						  v * 3.6, where, f.w_grad, needs);
			}
		}
		return TS_OK;
	}
	s->reg = TS_REG_ACCEL;
	if (v <= STALL_SPEED_MPS) {
		/* at a stop the train starts against its starting resistance,
		 * with the minimum starting acceleration on top */
		double F = available(s, v), W = stop ? start_resistance(s, x, &f)
						    : resistance(s, x, v, &f);
		double A = stop ? s->meff_kg * s->start_accel_mps2 : 0;
		if (F <= W + A) {
			km(where, sizeof where, x);
			note_failure(u, stop ? &u->r->cannot_start : &u->r->stalled, x, f.w_grad,
				     W + A, F);
			if (stop) {
				char needs[240];
				ts_start_phrase(needs, sizeof needs, "needs", "has", W,
						s->start_accel_mps2, A, F);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train cannot start at stop '%s' (%s) on %.1f permille: %s",
						  stop, where, f.w_grad, needs);
			}
			char needs[200];
			ts_force_phrase(needs, sizeof needs, "needs", "", "has", W, F);
			return ts_err_set(e, TS_ERR_PHYSICS, "train stalls at %s on %.1f permille: %s",
					  where, f.w_grad, needs);
		}
	}
	return TS_OK;
}

/* The smooth piece of the effort around speed @v at head position @x: at a
 * kink itself, the one the train is moving into. */
static void kink_piece(struct ts_sim *s, double x, double v)
{
	const double *k = s->kinks;
	size_t n = s->nkinks, j = 0;
	while (j < n && k[j] <= v)
		j++;
	/* k[j - 1] <= v < k[j] */
	double lo = j ? k[j - 1] : -INFINITY, hi = j < n ? k[j] : INFINITY;
	const double eps = 1e-9 * (1 + v);
	if (j && v - lo < eps) {
		struct fstate f;
		forces(s, TS_REG_ACCEL, x, v, &f);
		if (f.a < 0) { /* slowing through the kink: the piece below */
			hi = lo + eps;
			lo = j > 1 ? k[j - 2] : -INFINITY;
		} else {
			lo -= eps;
		}
	} else if (j < n && hi - v < eps) {
		struct fstate f;
		forces(s, TS_REG_ACCEL, x, v, &f);
		if (f.a > 0) {
			lo = hi - eps;
			hi = j + 1 < n ? k[j + 1] : INFINITY;
		} else {
			hi += eps;
		}
	}
	/* finite bounds keep the root function finite */
	s->kink_lo = isfinite(lo) ? lo : -1e6;
	s->kink_hi = isfinite(hi) ? hi : 1e6;
}

static enum ts_status reinit(struct run *u, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	enum ts_status st = cv_load(s, u->t, u->y, e);
	s->creep = s->reg == TS_REG_ACCEL && u->y[Y_V] < STALL_SPEED_MPS;
	if (s->reg == TS_REG_ACCEL && s->nkinks)
		kink_piece(s, u->y[Y_S], u->y[Y_V]);
	if (!st && (s->reg == TS_REG_ACCEL || s->reg == TS_REG_COAST)) {
		/* creeping: G_3 also upwards, where G_CREEP is disarmed again */
		int dir[NG] = {1, 1, 1, s->creep ? 0 : -1, 0, 1, -1, -1, -1};
		st = ts_ode_set_root_direction(s->ode, dir, e);
	} else if (!st) {
		int dir[NG] = {1, -1, 1, 0, 0, 0, 0, 0, 0};
		if (s->reg == TS_REG_BRAKE)
			dir[G_1] = -1;
		st = ts_ode_set_root_direction(s->ode, dir, e);
	}
	u->r->reinits++;
	return st;
}

/* ---- closed-form phases: hold and constant-deceleration braking ---- */

/* int_0^L max(f, 0) dx for f linear from @a to @b. */
static double pos_int(double a, double b, double L)
{
	if (a >= 0 && b >= 0)
		return (a + b) / 2 * L;
	if (a <= 0 && b <= 0)
		return 0;
	return a > 0 ? L * a * a / (2 * (a - b)) : L * b * b / (2 * (b - a));
}

enum phase_end { END_POSITION, END_CURVE, END_SHORT, END_STOP };

/* Hold v from x0 to the next of: the event position, the braking curve, the
 * point where the effort no longer covers the resistance.  Between events
 * every line term is linear in s (strip) or constant (point), so W(s) is
 * linear and the work integrals are exact. */
static enum phase_end hold_phase(struct run *u)
{
	struct ts_sim *s = u->s;
	double v = u->y[Y_V], x0 = u->y[Y_S], x1 = s->next_x;
	enum phase_end end = END_POSITION;
	double xb = INFINITY;
	if (!s->force_brake) {
		xb = (s->brake_k - v * v) / (2 * s->decel_mps2);
	} else if (curve_q(s, s->cur, x1) <= v * v) {
		/* q falls along the curve: bisect for q(xb) = v^2 on [x0, x1] */
		double lo = x0, hi = x1;
		for (int it = 0; it < 100 && hi - lo > 1e-10 * (1 + fabs(hi)); it++) {
			double mid = (lo + hi) / 2;
			if (curve_q(s, s->cur, mid) > v * v)
				lo = mid;
			else
				hi = mid;
		}
		xb = lo;
	}
	if (xb < x1) {
		x1 = xb > x0 ? xb : x0;
		end = END_CURVE;
	}
	struct fstate f;
	int point = s->tk.train_length_m <= 0;
	double F = x0 >= s->coast_x - 1e-9 ? 0 : available(s, v);
	double W0 = resistance(s, x0, v, &f);
	double W1 = point ? W0 : resistance(s, x1, v, &f);
	if (W1 > F && W1 > W0) {
		double xs = x0 + (F - W0) / (W1 - W0) * (x1 - x0);
		if (xs < x0)
			xs = x0;
		x1 = xs;
		end = END_SHORT;
		W1 = point ? W0 : resistance(s, x1, v, &f);
	}
	double dx = x1 - x0, L = s->tk.train_length_m;
	double cap = s->regen_force_N;
	if (s->regen_power_W / v < cap)
		cap = s->regen_power_W / v;
	double grad = s->weight_N / 1000.0 * ts_profile_mean_integral(&s->tk.gradient, x0, x1, L);
	u->y[Y_TRAC] += pos_int(W0, W1, dx);
	u->y[Y_BRAKE] += pos_int(-W0, -W1, dx);
	u->y[Y_ELEC] += pos_int(-W0, -W1, dx) - pos_int(-W0 - cap, -W1 - cap, dx);
	u->y[Y_RES] += (W0 + W1) / 2 * dx - grad;
	u->y[Y_GRAD] += grad;
	u->y[Y_S] = x1;
	u->t += dx / v;
	return end;
}

/* Along a braking curve from (x0, v0) at b, at time t: the signs that pick
 * the branch of each work integrand.  g[0] = m_eff b - W (braking force
 * asked; below 0 the train needs traction), g[1] = g[0] - F_regen,
 * g[2] = F_regen v - P_regen, g[3] = g[0] v - P_regen: between two of their
 * roots min(F_b, F_regen, P_regen/v) keeps one branch. */
static int brake_signs(struct ts_sim *s, double x0, double v0, double t, double *g)
{
	double b = s->decel_mps2, v = v0 - b * t, x = x0 + v0 * t - b * t * t / 2;
	struct fstate f;
	g[0] = s->meff_kg * b - resistance(s, x, v, &f);
	if (!(s->regen_force_N > 0 && s->regen_power_W > 0))
		return 1;
	g[1] = g[0] - s->regen_force_N;
	g[2] = s->regen_force_N * v - s->regen_power_W;
	g[3] = g[0] * v - s->regen_power_W;
	return 4;
}

/* The root of sign function @j in [lo, hi], where it changes sign: bisection
 * to the last representable time (60 halvings at most). */
static double brake_root(struct ts_sim *s, double x0, double v0, int j, double lo, double hi)
{
	double g[4];
	brake_signs(s, x0, v0, lo, g);
	int neg = g[j] < 0;
	for (int i = 0; i < 60; i++) {
		double mid = lo + (hi - lo) / 2;
		if (mid <= lo || mid >= hi)
			break;
		brake_signs(s, x0, v0, mid, g);
		if ((g[j] < 0) == neg)
			lo = mid;
		else
			hi = mid;
	}
	return lo + (hi - lo) / 2;
}

#define BRAKE_SCAN 16 /* samples of the sign functions along one braking curve */

/* Increments of the work integrals over tau of braking at b from (x0, v0):
 * v = v0 - b t, x = x0 + v0 t - b t^2/2.  W v is a polynomial of degree 5
 * in t (the aerodynamic factor and the open-air share are linear in x), so
 * 3-point Gauss-Legendre is exact on every piece where each integrand keeps
 * one branch: F_b = max(m_eff b - W, 0), its traction counterpart, and the
 * electric share min(F_b, F_regen, P_regen/v) (P_regen/v times v is
 * constant).  The curve is cut at the roots of the sign functions
 * (brake_signs), found from BRAKE_SCAN samples and bisection; a pair of
 * roots closer together than a sample's spacing (a tangency) can be missed,
 * at an error of the order of the sliver between them. */
static void brake_work(struct ts_sim *s, double x0, double v0, double tau, double *dy)
{
	static const double gx[3] = {-0.7745966692414834, 0, 0.7745966692414834};
	static const double gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
	double b = s->decel_mps2;
	double cut[2 + 4 * BRAKE_SCAN];
	int nc = 0;
	double g0[4], g1[4];
	int ng = brake_signs(s, x0, v0, 0, g0);
	cut[nc++] = 0;
	for (int k = 1; k <= BRAKE_SCAN; k++) {
		double ta = tau * (k - 1) / BRAKE_SCAN, tb = tau * k / BRAKE_SCAN;
		brake_signs(s, x0, v0, tb, g1);
		int first = nc;
		for (int j = 0; j < ng; j++)
			if ((g0[j] < 0) != (g1[j] < 0)) {
				double r = brake_root(s, x0, v0, j, ta, tb);
				int i = nc++;
				for (; i > first && cut[i - 1] > r; i--)
					cut[i] = cut[i - 1];
				cut[i] = r;
			}
		memcpy(g0, g1, sizeof g0);
	}
	cut[nc++] = tau;
	double trac = 0, brake = 0, elec = 0, res = 0;
	for (int k = 0; k + 1 < nc; k++) {
		double h = cut[k + 1] - cut[k];
		if (h <= 0)
			continue;
		for (int q = 0; q < 3; q++) {
			double t = cut[k] + h / 2 * (1 + gx[q]);
			double v = v0 - b * t, x = x0 + v0 * t - b * t * t / 2;
			struct fstate f;
			double W = resistance(s, x, v, &f);
			double need = s->meff_kg * b - W;
			double wq = gw[q] * h / 2 * v;
			double Fb = need > 0 ? need : 0;
			trac += (need < 0 ? -need : 0) * wq;
			brake += Fb * wq;
			elec += electric_brake(s, Fb, v) * wq;
			res += (W - f.w_grad / 1000.0 * s->weight_N) * wq;
		}
	}
	dy[Y_TRAC] = trac;
	dy[Y_BRAKE] = brake;
	dy[Y_ELEC] = elec;
	dy[Y_RES] = res;
	double x1 = x0 + v0 * tau - b * tau * tau / 2;
	dy[Y_GRAD] = s->weight_N / 1000.0 *
		     ts_profile_mean_integral(&s->tk.gradient, x0, x1, s->tk.train_length_m);
}

static enum phase_end brake_phase(struct run *u, double t_run0)
{
	struct ts_sim *s = u->s;
	double v0 = u->y[Y_V], x0 = u->y[Y_S], b = s->decel_mps2;
	double tau, x1;
	enum phase_end end;
	double disc = v0 * v0 - 2 * b * (s->next_x - x0);
	if (isinf(s->next_x) || disc <= 0) {
		tau = v0 / b;
		x1 = x0 + v0 * v0 / (2 * b);
		end = END_STOP;
	} else {
		tau = (v0 - sqrt(disc)) / b;
		x1 = s->next_x;
		end = END_POSITION;
	}
	double dy[NY] = {0}, y0[NY], t0 = u->t;
	memcpy(y0, u->y, sizeof y0);
	if (s->o.record) {
		/* points along the curve for the driving course */
		for (int k = 1; k < 8; k++) {
			double tk = tau * k / 8;
			brake_work(s, x0, v0, tk, dy);
			for (int j = Y_TRAC; j < NY; j++)
				u->y[j] = y0[j] + dy[j];
			u->y[Y_S] = x0 + v0 * tk - b * tk * tk / 2;
			u->y[Y_V] = v0 - b * tk;
			u->t = t0 + tk;
			record(u, TS_REG_BRAKE, u->t - t_run0);
		}
	}
	brake_work(s, x0, v0, tau, dy);
	for (int j = Y_TRAC; j < NY; j++)
		u->y[j] = y0[j] + dy[j];
	u->y[Y_S] = x1;
	u->y[Y_V] = end == END_STOP ? 0 : v0 - b * tau;
	u->t = t0 + tau;
	return end;
}

/* The work integrals over CVODE's last step [a, b], from state @y0 to @y,
 * added to @y: three-point Gauss-Legendre on the cubic Hermite interpolant
 * of (s, v) through both ends with their derivatives (v, a).  Its error,
 * h^4/384 times the fourth derivative, lies far under CVODE's own: at the
 * first orders after a restart its dense output is the coarser of the two
 * (and costs a Nordsieck sum per point). */
/* Where CVODE integrates braking (every vehicle states its braking force),
 * the signs whose changes are kinks of the work integrands inside a step:
 * braking against traction, the cap of service braking by the braking
 * force, and the branch of the electric share min(F_b, F_regen, P_regen/v).
 * They are not roots of the run (the motion is smooth across them), so
 * quadrature() cuts its Gauss sum there. */
static int quad_signs(struct ts_sim *s, double x, double v, double *g)
{
	struct fstate f;
	forces(s, s->reg, x, v, &f);
	int n = 0;
	g[n++] = f.Fb - f.F;
	if (s->cap_decel)
		g[n++] = s->meff_kg * s->decel_mps2 - f.W - s->brake_force_N;
	if (s->regen_force_N > 0 && s->regen_power_W > 0) {
		g[n++] = f.Fb - s->regen_force_N;
		g[n++] = s->regen_force_N * v - s->regen_power_W;
		g[n++] = f.Fb * v - s->regen_power_W;
	}
	return n;
}

/* The cubic Hermite interpolant of (s, v) over a step of length H at the
 * fraction r of it. */
struct hermite {
	double x0, x1, v0, v1, a0, a1, H;
};

static void hermite_at(const struct hermite *c, double r, double *x, double *v)
{
	double r2 = r * r, r3 = r2 * r;
	double h00 = 2 * r3 - 3 * r2 + 1, h10 = r3 - 2 * r2 + r;
	double h01 = -2 * r3 + 3 * r2, h11 = r3 - r2;
	*x = h00 * c->x0 + h10 * c->H * c->v0 + h01 * c->x1 + h11 * c->H * c->v1;
	*v = h00 * c->v0 + h10 * c->H * c->a0 + h01 * c->v1 + h11 * c->H * c->a1;
	if (*v < 0)
		*v = 0;
}

#define QUAD_SCAN 8    /* samples of quad_signs along one braking step */
#define QUAD_SIGNS 5   /* at most that many sign functions */

/* The fractions of a braking step where a sign of quad_signs changes, in
 * (0, 1), ascending, after cut[0] = 0 and before the closing 1; returns
 * their count with both ends. */
static int quad_cuts(struct ts_sim *s, const struct hermite *c, double *cut)
{
	int nc = 0;
	double g0[QUAD_SIGNS], g1[QUAD_SIGNS], gm[QUAD_SIGNS], x, v;
	cut[nc++] = 0;
	hermite_at(c, 0, &x, &v);
	int ng = quad_signs(s, x, v, g0);
	for (int k = 1; k <= QUAD_SCAN; k++) {
		double ra = (double)(k - 1) / QUAD_SCAN, rb = (double)k / QUAD_SCAN;
		hermite_at(c, rb, &x, &v);
		quad_signs(s, x, v, g1);
		int first = nc;
		for (int j = 0; j < ng; j++) {
			if ((g0[j] < 0) == (g1[j] < 0))
				continue;
			double lo = ra, hi = rb;
			int neg = g0[j] < 0;
			for (int i = 0; i < 60; i++) {
				double mid = lo + (hi - lo) / 2;
				if (mid <= lo || mid >= hi)
					break;
				hermite_at(c, mid, &x, &v);
				quad_signs(s, x, v, gm);
				if ((gm[j] < 0) == neg)
					lo = mid;
				else
					hi = mid;
			}
			double r = lo + (hi - lo) / 2;
			int i = nc++;
			for (; i > first && cut[i - 1] > r; i--)
				cut[i] = cut[i - 1];
			cut[i] = r;
		}
		memcpy(g0, g1, sizeof g0);
	}
	cut[nc++] = 1;
	return nc;
}

static void quadrature(struct ts_sim *s, double a, double b, const double *y0, double *y)
{
	static const double gx[3] = {-0.7745966692414834, 0, 0.7745966692414834};
	static const double gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
	double H = b - a;
	struct fstate f;
	double v0 = y0[Y_V] > 0 ? y0[Y_V] : 0, v1 = y[Y_V] > 0 ? y[Y_V] : 0;
	double a0;
	if (s->end_valid && s->end_reg == s->reg && s->end_x == y0[Y_S] && s->end_v == v0) {
		a0 = s->end_a; /* where the last step ended */
	} else {
		forces(s, s->reg, y0[Y_S], v0, &f);
		a0 = f.a;
	}
	forces(s, s->reg, y[Y_S], v1, &f);
	double a1 = f.a;
	s->end_valid = 1;
	s->end_reg = s->reg;
	s->end_x = y[Y_S];
	s->end_v = v1;
	s->end_a = a1;
	struct hermite c = {y0[Y_S], y[Y_S], v0, v1, a0, a1, H};
	double cut[2 + QUAD_SIGNS * QUAD_SCAN] = {0, 1};
	int nc = 2;
	if (s->reg == TS_REG_BRAKE || s->reg == TS_REG_BACK)
		nc = quad_cuts(s, &c, cut);
	for (int p = 0; p + 1 < nc; p++) {
		double r0 = cut[p], hr = cut[p + 1] - cut[p];
		if (hr <= 0)
			continue;
		for (int k = 0; k < 3; k++) {
			double x, v;
			hermite_at(&c, r0 + hr * (1 + gx[k]) / 2, &x, &v);
			forces(s, s->reg, x, v, &f);
			double w = gw[k] * H * hr / 2 * v;
			y[Y_TRAC] += w * f.F;
			y[Y_BRAKE] += w * f.Fb;
			y[Y_ELEC] += w * electric_brake(s, f.Fb, v);
			y[Y_RES] += w * (f.W - f.w_grad / 1000.0 * s->weight_N);
			y[Y_GRAD] += w * f.w_grad / 1000.0 * s->weight_N;
		}
	}
}

/* What a run that fails where it is reports: the resistance W and the
 * available effort F at the speed judged, the gradient and the place. */
struct shortfall {
	double W, F, w_grad;
	char where[32];
};

/* The run fails at its current place, judged at speed @v: the course is
 * recorded up to here, the result's failure fields set (*@flag says how it
 * failed) and *@sf filled for the message. */
static void fail_here(struct run *u, int *flag, double v, double t_run0, struct shortfall *sf)
{
	struct ts_sim *s = u->s;
	struct fstate f;
	sf->W = resistance(s, u->y[Y_S], v, &f);
	sf->F = available(s, v);
	sf->w_grad = f.w_grad;
	km(sf->where, sizeof sf->where, u->y[Y_S]);
	record(u, s->reg, u->t - t_run0);
	note_failure(u, flag, u->y[Y_S], f.w_grad, sf->W, sf->F);
}

/* A train that cannot pass the stall speed after a start (creep_margin). */
static enum ts_status creep_stall(struct run *u, double t_run0, struct ts_err *e)
{
	struct shortfall sf;
	fail_here(u, &u->r->stalled, STALL_SPEED_MPS, t_run0, &sf);
	char needs[200];
	ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
	return ts_err_set(e, TS_ERR_PHYSICS,
			  "train stalls at %s on %.1f permille: at %.2f km/h, which it cannot pass, "
			  "it %s", sf.where, sf.w_grad, STALL_SPEED_MPS * 3.6, needs);
}

/* Below the minimum speed where the rule is in force, and unable to pass
 * it here: the rule broken (unless only measured).  @crossing: the root
 * where the resistance at V grows past the effort at V (the two are equal
 * there), rather than a place where it is already short. */
static enum ts_status check_short(struct run *u, int crossing, double t_run0, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	double d = note_short(u);
	if (!(crossing ? d > -1e-3 : d > 0) || s->o.min_speed_measure ||
	    !(u->y[Y_V] < s->o.min_speed_mps))
		return TS_OK;
	struct shortfall sf;
	struct shortmax m;
	double v = u->y[Y_V], vmin = s->o.min_speed_mps;
	short_max(s, u->y[Y_S], v, &m);
	fail_here(u, &u->r->cannot_reach_min_speed, m.u, t_run0, &sf);
	u->r->below_min_speed = 1;
	if (crossing)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "train cannot reach the minimum speed of %.1f km/h beyond %s (%.1f "
				  "permille there): from there on the resistance at %.1f km/h exceeds "
				  "its effort at %.1f km/h, %.1f kN (it runs at %.1f km/h)", vmin * 3.6,
				  sf.where, sf.w_grad, m.u * 3.6, m.u * 3.6, sf.F / 1000, v * 3.6);
	char needs[200];
	ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
	return ts_err_set(e, TS_ERR_PHYSICS,
			  "train cannot reach the minimum speed of %.1f km/h at %s on %.1f permille: "
			  "at %.1f km/h it %s (it runs at %.1f km/h there)", vmin * 3.6, sf.where,
			  sf.w_grad, m.u * 3.6, needs, v * 3.6);
}

/* One section from standstill at stop @i to standstill at stop @i + 1. */
static enum ts_status run_section(struct run *u, size_t i, double t_run0, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	const struct ts_route *rt = s->route;
	s->seg_end = rt->stops[i + 1].at_m;
	s->coast_x = s->drive ? s->drive->coast_from_m : INFINITY;
	if (!s->force_brake)
		scale_targets(s, s->drive ? s->drive->ceiling_scale : 1);
	s->armed = 0;
	s->end_open = s->o.open_end && i + 2 == rt->nstops;
	double t0 = u->t;
	enum ts_status st = decide(u, rt->stops[i].name, -1, e);
	if (st || (st = check_short(u, 0, t_run0, e)))
		return st;
	record(u, s->reg, u->t - t_run0);
	int fresh = 1; /* CVODE must be re-initialised before its next step */
	int plain = 0; /* the last return was an event alone */
	int recoveries = 0;
	for (;;) {
		int at_end = 0, hint = -1;
		if (s->reg == TS_REG_HOLD || (s->reg == TS_REG_BRAKE && !s->force_brake)) {
			enum phase_end pe = s->reg == TS_REG_HOLD ? hold_phase(u) : brake_phase(u, t_run0);
			if (u->t - t0 > MAX_SEGMENT_TIME_S) {
				char where[32];
				km(where, sizeof where, u->y[Y_S]);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train makes no progress at %s (%.3f km/h after %.0f s)",
						  where, u->y[Y_V] * 3.6, u->t - t0);
			}
			if (pe == END_CURVE)
				hint = TS_REG_BRAKE;
			else if (pe == END_SHORT)
				hint = TS_REG_ACCEL;
			if (pe == END_STOP)
				at_end = 1;
			else if (pe == END_POSITION) {
				u->y[Y_S] = s->next_x;
				at_end = s->next_x >= s->seg_end;
			}
			fresh = 1;
		} else {
			if (fresh && (st = reinit(u, e)))
				return st;
			fresh = 0;
			if (s->creep && creep_margin(s, u->y[Y_S]) <= 0)
				return creep_stall(u, t_run0, e);
			double tret;
			enum ts_ode_stop stop;
			st = ts_ode_step(s->ode, u->t + MAX_SEGMENT_TIME_S, TS_ODE_ONE_STEP, &tret, &stop,
					 NULL);
			if (!st && stop == TS_ODE_CLOSE_ROOTS) {
				if (recoveries++ < 100) {
					/* a root function that stays at zero: restart here, where
					 * CVODE leaves a function that starts at zero inactive */
					fresh = 1;
					continue;
				}
				st = TS_ERR_SOLVER;
			}
			if (st) {
				char where[32];
				km(where, sizeof where, u->y[Y_S]);
				return ts_err_set(e, st, "CVODE failed at %s: %s", where,
						  ts_ode_why(s->ode));
			}
			double t_last = u->t, y_last[NYC] = {u->y[Y_S], u->y[Y_V]};
			u->t = tret;
			cv_fetch(s, u->y);
			if (tret > t_last)
				quadrature(s, t_last, tret, y_last, u->y);
			if (s->reg == TS_REG_BRAKE && s->cap_decel)
				note_capped(u, y_last[Y_S]);
			u->r->steps++;
			if (u->t - t0 > MAX_SEGMENT_TIME_S || u->r->steps > MAX_STEPS_PER_RUN) {
				char where[32];
				km(where, sizeof where, u->y[Y_S]);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train makes no progress at %s (%.3f km/h after %.0f s)",
						  where, u->y[Y_V] * 3.6, u->t - t0);
			}
			if (stop != TS_ODE_AT_ROOT && u->y[Y_S] > s->next_x + 1e-9 * (1 + fabs(s->next_x))) {
				/* the event root missed (a root function too small for
				 * CVODE's sign test): the course would leave its section */
				char where[32], at[32];
				km(where, sizeof where, u->y[Y_S]);
				km(at, sizeof at, s->next_x);
				return ts_err_set(e, TS_ERR_SOLVER, "CVODE stepped past the event at %s "
						  "without finding it (to %s)", at, where);
			}
			if (stop != TS_ODE_AT_ROOT) {
				if ((st = check_short(u, 0, t_run0, e)))
					return st;
				record(u, s->reg, u->t - t_run0);
				continue;
			}
			int info[NG] = {0};
			ts_ode_roots_found(s->ode, info);
			if (s->reg == TS_REG_BRAKE && info[G_1])
				at_end = 1; /* speed 0: at the stop */
			if (s->reg == TS_REG_ACCEL && (info[G_MIN] || info[G_ACC] || info[G_MINF]) &&
			    !info[G_EVENT] && !info[G_1] && !info[G_2] && !info[G_3] &&
			    !info[G_CREEP] && !info[G_KINK]) {
				/* the minimum speed crossed, or a lowest point of the speed:
				 * the right-hand side is unchanged, so CVODE goes on */
				if (info[G_ACC] > 0 && u->y[Y_V] < u->r->crest_speed_mps) {
					u->r->crest_speed_mps = u->y[Y_V];
					u->r->crest_at_m = u->y[Y_S];
				}
				if (info[G_ACC] > 0 || info[G_MIN] < 0)
					note_low(u);
				if (info[G_MIN] && info[G_MIN] > 0) {
					s->armed = s->mforce;
				} else if (info[G_MIN] && s->armed && !s->o.min_speed_measure) {
					struct shortfall sf;
					fail_here(u, &u->r->below_min_speed, u->y[Y_V], t_run0, &sf);
					char needs[200];
					ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
					return ts_err_set(e, TS_ERR_PHYSICS,
							  "train falls below the minimum speed of %.1f km/h at "
							  "%s on %.1f permille: %s", s->o.min_speed_mps * 3.6,
							  sf.where, sf.w_grad, needs);
				}
				/* below V (a fall through it, or F(V) falling short of
				 * W(x, V) on the way up): the rule's other half */
				if ((st = check_short(u, info[G_MINF] != 0, t_run0, e)))
					return st;
				record(u, s->reg, u->t - t_run0);
				continue;
			}
			if (info[G_CREEP] && s->creep)
				return creep_stall(u, t_run0, e);
			if (info[G_3] > 0 && s->reg == TS_REG_ACCEL) {
				/* past the stall speed after a start: G_CREEP off, by the
				 * restart below or here */
				info[G_3] = 0;
				if (!info[G_EVENT] && !info[G_1] && !info[G_2]) {
					fresh = 1;
					record(u, s->reg, u->t - t_run0);
					continue;
				}
			}
			if (info[G_3] && s->reg == TS_REG_COAST) {
				char where[32], stopname[80];
				km(where, sizeof where, u->y[Y_S]);
				snprintf(stopname, sizeof stopname, "%s", rt->stops[i + 1].name);
				note_failure(u, &u->r->stalled, u->y[Y_S], 0, 0, 0);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "coasting from %.3f km, the train stops at %s, short of "
						  "stop '%s'", s->coast_x / 1000, where, stopname);
			}
			if (info[G_3]) {
				struct shortfall sf;
				char needs[200];
				fail_here(u, &u->r->stalled, u->y[Y_V], t_run0, &sf);
				ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
				return ts_err_set(e, TS_ERR_PHYSICS, "train stalls at %s on %.1f permille: %s",
						  sf.where, sf.w_grad, needs);
			}
			if (info[G_EVENT] && !at_end) {
				at_end = s->next_x >= s->seg_end;
				u->y[Y_S] = s->next_x;
			}
			/* a restart at every event that changes the right-hand side,
			 * kinks of the strip model included: carried across a kink, the
			 * multistep history misjudges the local error (the energy balance
			 * of long runs drifts to 1e-5).  An event that changes only a
			 * root function (a speed limit) keeps CVODE going: see below. */
			fresh = 1;
			if (info[G_EVENT] && !info[G_1] && !info[G_2] && !info[G_3] &&
			    !info[G_CREEP] && !info[G_KINK] && !at_end)
				plain = 1;
		}
		if (at_end) {
			double rest = u->y[Y_V] > 0 && !s->force_brake
					      ? u->y[Y_V] * u->y[Y_V] / (2 * s->decel_mps2) : 0;
			double err = s->end_open ? 0 : fabs(u->y[Y_S] + rest - s->seg_end);
			struct ts_stop_result *sr = &u->r->stops[i + 1];
			sr->stop_error_m = err;
			if (err > u->r->max_stop_error_m)
				u->r->max_stop_error_m = err;
			u->y[Y_S] = s->seg_end;
			if (s->end_open) {
				sr->stop_error_m = 0;
				record(u, s->reg, u->t - t_run0);
				return TS_OK;
			}
			u->y[Y_V] = 0;
			record(u, TS_REG_BRAKE, u->t - t_run0);
			return TS_OK;
		}
		struct lock_state before;
		enum ts_regime reg_before = s->reg;
		double v_before = u->y[Y_V];
		if (plain)
			lock_save(s, &before);
		if ((st = decide(u, NULL, hint, e)) || (st = check_short(u, 0, t_run0, e)))
			return st;
		if (plain && s->reg == reg_before && u->y[Y_V] == v_before &&
		    lock_restore_same(s, &before))
			fresh = 0; /* the same equations on: only the roots moved on */
		plain = 0;
		record(u, s->reg, u->t - t_run0);
	}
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
	const struct ts_route *rt = s->route;
	ts_err_init(&out->e);
	out->r.stops = calloc(rt->nstops, sizeof *out->r.stops);
	if (!out->r.stops) {
		out->st = ts_err_set(&out->e, TS_ERR_NOMEM, "out of memory");
		return;
	}
	out->r.min_speed_low_mps = out->r.lowest_speed_mps = out->r.crest_speed_mps = INFINITY;
	out->r.min_speed_short.short_N = -INFINITY;
	struct run u = {s, &out->r, 0, {0}, 0, 0, moved};
	s->reg = TS_REG_DWELL;
	u.y[Y_S] = rt->stops[i].at_m;
	u.y[Y_V] = v0;
	s->drive = d;
	out->st = run_section(&u, i, 0, &out->e);
	s->drive = NULL;
	out->t = u.t;
	memcpy(out->y, u.y, sizeof out->y);
	out->failed_alloc = u.failed_alloc;
}

enum ts_status ts_sim_run_section(struct ts_sim *s, size_t i, const struct ts_drive *d,
				  struct ts_section_result *out, struct ts_err *e)
{
	const struct ts_route *rt = s->route;
	memset(out, 0, sizeof *out);
	if (i + 1 >= rt->nstops)
		return ts_err_set(e, TS_ERR_INPUT, "no section %zu on route '%s'", i, rt->name);
	if (d && s->force_brake && d->ceiling_scale != 1)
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
	out->energy_regen_J = s->regen_eff * sr.y[Y_ELEC];
	out->energy_aux_J = s->train->aux_power_W * sr.t;
	out->energy_input_J = out->energy_wheel_J / s->efficiency + out->energy_aux_J -
			      out->energy_regen_J;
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
	size_t nsec = s->route->nstops - 1;
	long n = s->o.threads > 0 ? s->o.threads : sysconf(_SC_NPROCESSORS_ONLN);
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
	if (r->ntrace + loc->ntrace > g->trace_cap) {
		size_t nc = g->trace_cap ? g->trace_cap : 1024;
		while (nc < r->ntrace + loc->ntrace)
			nc *= 2;
		struct ts_trace_row *nt = realloc(r->trace, nc * sizeof *nt);
		if (!nt) {
			g->failed_alloc = 1;
			return;
		}
		r->trace = nt;
		g->trace_cap = nc;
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
	if (l->min_speed_short.short_N > r->min_speed_short.short_N + 1e-6)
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
	const struct ts_profile *c = &s->tk.ceiling;
	const struct ts_route *rt = s->route;
	double vmin = s->o.min_speed_mps, a = rt->stops[0].at_m, b = rt->stops[rt->nstops - 1].at_m;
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
		if (x1 > x0 && c->val[k] >= vmin - 1e-9)
			len += x1 - x0;
	}
	return len;
}

enum ts_status ts_sim_run_drive(struct ts_sim *s, const struct ts_drive *drives,
				struct ts_sim_result *r, struct ts_err *e)
{
	memset(r, 0, sizeof *r);
	const struct ts_route *rt = s->route;
	r->diesel = 0;
	for (size_t i = 0; i < s->train->ngroups; i++)
		if (s->train->groups[i].v->has_traction && s->train->groups[i].v->diesel)
			r->diesel = 1;
	if (rt->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "route '%s' has no section between two stops",
				  rt->name);
	size_t nsec = rt->nstops - 1;
	r->nstops = rt->nstops;
	r->nsections = nsec;
	r->stops = calloc(rt->nstops, sizeof *r->stops);
	r->sections = calloc(rt->nstops, sizeof *r->sections);
	struct section_run *runs = calloc(nsec, sizeof *runs);
	if (!r->stops || !r->sections || !runs) {
		free(runs);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	r->min_speed_low_mps = r->lowest_speed_mps = r->crest_speed_mps = INFINITY;
	r->min_speed_short.short_N = -INFINITY;
	double cmax;
	r->min_speed_in_force_m = in_force_length(s, &cmax);
	if (s->o.min_speed_mps > 0 && !(r->min_speed_in_force_m > 0))
		snprintf(r->warnings[r->nwarnings++], sizeof r->warnings[0],
			 "the minimum speed of %.1f km/h never comes into force: between the first "
			 "and the last stop the ceiling (the speed limits under the train, and its "
			 "maximum of %.1f km/h) is at most %.1f km/h", s->o.min_speed_mps * 3.6,
			 s->train->max_speed_mps * 3.6, cmax * 3.6);
	double v0 = s->o.entry_speed_mps > 0 ? s->o.entry_speed_mps : 0;
	int moved = v0 > 0;

	/* the sections in contiguous chunks of about equal length, one a thread */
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

	/* the sections in order, up to the first that fails */
	struct run g = {s, r, 0, {0}, 0, 0, moved};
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
		append_rows(&g, &sr->r, g.t, input_energy(&g, g.y, g.t));
		if (sr->failed_alloc)
			g.failed_alloc = 1;
		merge_stats(r, &sr->r, i);
		struct ts_section_result *sec = &r->sections[i];
		sec->from = i;
		sec->to = i + 1;
		sec->distance_m = sr->y[Y_S] - rt->stops[i].at_m;
		sec->running_time_s = sr->t;
		sec->energy_wheel_J = sr->y[Y_TRAC];
		sec->energy_braking_J = sr->y[Y_BRAKE];
		sec->energy_regen_J = s->regen_eff * sr->y[Y_ELEC];
		pot += s->weight_N / 1000.0 *
		       ts_profile_mean_integral(&s->tk.gradient, rt->stops[i].at_m, sr->y[Y_S],
						s->tk.train_length_m);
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
		sec->energy_aux_J = s->train->aux_power_W * (sec->running_time_s + dwell);
		sec->energy_input_J = sec->energy_wheel_J / s->efficiency + sec->energy_aux_J -
				      sec->energy_regen_J;
		if (dwell > 0) {
			lock_at(s, g.y[Y_S], 1);
			record(&g, TS_REG_DWELL, g.t);
			g.t += dwell;
			b->departure_s = g.t;
			record(&g, TS_REG_DWELL, g.t);
		}
	}
	for (size_t i = 0; i < nsec; i++)
		ts_sim_result_release(&runs[i].r);
	free(runs);
	r->run_time_s = r->stops[rt->nstops - 1].arrival_s;
	if (st)
		r->run_time_s = g.t;
	r->distance_m = g.y[Y_S] - rt->stops[0].at_m;
	r->energy_wheel_J = g.y[Y_TRAC];
	r->energy_braking_J = g.y[Y_BRAKE];
	r->energy_electric_brake_J = g.y[Y_ELEC];
	r->energy_regen_J = s->regen_eff * g.y[Y_ELEC];
	r->energy_aux_J = s->train->aux_power_W * r->run_time_s;
	r->energy_input_J = r->energy_wheel_J / s->efficiency + r->energy_aux_J - r->energy_regen_J;
	r->energy_resistance_J = g.y[Y_RES];
	r->energy_gradient_J = g.y[Y_GRAD];
	r->energy_potential_J = pot;
	r->energy_kinetic_J = 0.5 * s->meff_kg * g.y[Y_V] * g.y[Y_V];
	if (r->brake_capped_m > 0 && r->nwarnings < TS_SIM_MAX_WARNINGS)
		snprintf(r->warnings[r->nwarnings++], sizeof r->warnings[0],
			 "service braking at %.3g m/s2 needs more than the braking force of %.0f kN "
			 "on descents, first from %.3f km on %.1f permille, over %.0f m in all: "
			 "the train braked there with the force alone, down to %.3f m/s2 (at %.3f "
			 "km on %.1f permille), and so began braking earlier",
			 s->decel_mps2, s->brake_force_N / 1000, r->brake_capped_at_m / 1000,
			 r->brake_capped_gradient_permille, r->brake_capped_m,
			 r->brake_capped_decel_mps2, r->brake_capped_decel_at_m / 1000,
			 r->brake_capped_decel_gradient_permille);
	if (s->o.record && s->tk.ceiling.n) {
		/* the ceiling with the course, so a picture draws what this run obeyed */
		const struct ts_profile *c = &s->tk.ceiling;
		r->ceiling = malloc(c->n * sizeof *r->ceiling);
		if (!r->ceiling)
			g.failed_alloc = 1;
		for (size_t k = 0; r->ceiling && k < c->n; k++)
			r->ceiling[k] = (struct ts_ceiling_piece){c->x[k], c->val[k]};
		r->nceiling = r->ceiling ? c->n : 0;
	}
	if (g.failed_alloc && !st)
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory while recording the driving course");
	return st;
}
