/* sim_drive.c - one section of the technical minimum running time,
 * integrated with CVODE (ts_ode): the right-hand side, the root functions,
 * the choice of regime, the closed-form phases and the work quadratures.
 *
 * State y = (s, v, W_trac, W_brake, W_elec, W_res, W_grad): head
 * position (m), speed (m/s) and the work integrals (J) of the forces.  Time
 * is the independent variable:
 *
 *     ds/dt = v
 *     m_eff dv/dt = F - F_b - W(s, v)
 *     d(W_x)/dt = F_x v           for each force F_x
 *
 * with the resistance W and the forces F, F_b of each regime as in
 * sim_force.c, and the braking envelope as in sim_brake.c.
 *
 * Events are root functions: the head reaching the next position where the
 * right-hand side changes (head or rear at a section boundary, a ceiling
 * change), the ceiling reached, the braking curve met, the effort falling
 * short of the resistance while holding, and the speed falling to a stall.
 * At each event the state is set exactly onto the event and CVODE is
 * re-initialised (ts_ode_reinit) with the new regime. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

int sim_rhs(double t, const double *y, double *dy, void *data)
{
	(void)t;
	struct ts_sim *s = data;
	double v = y[Y_V] > 0 ? y[Y_V] : 0;
	struct fstate f;
	sim_forces(s, s->reg, s->x0 + y[Y_S], v, &f);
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

int sim_roots(double t, const double *y, double *g, void *data)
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
		g[G_2] = v * v - sim_envelope(s, x);
		g[G_3] = v - STALL_SPEED_MPS;
		if (s->creep)
			g[G_CREEP] = sim_creep_margin(s, x);
		if (s->su->nkinks)
			g[G_KINK] = (v - s->kink_lo) * (s->kink_hi - v);
		/* offsets keep these from being identically zero at a balancing
		 * speed, which stops CVODE ("root found at and very near t") */
		if (s->su->o.min_speed_mps > 0)
			g[G_MIN] = v - s->su->o.min_speed_mps + 1e-9;
		if (s->mforce) {
			/* min over u in [v, V] of F(u) - W(x, u) (above V: at V),
			 * continuous in x and v; offset so that it is never
			 * identically zero.  Above V a root is only momentum. */
			struct shortmax m;
			double vmin = s->su->o.min_speed_mps;
			g[G_MINF] = -sim_short_max(s, x, v < vmin ? v : vmin, &m) + 1e-6;
		}
		if (s->su->o.find_crests || s->su->o.min_speed_mps > 0) {
			struct fstate f;
			sim_forces(s, TS_REG_ACCEL, x, v, &f);
			/* offset: at a balancing speed a may be exactly 0 for a while,
			 * and a root function that is identically zero stops CVODE */
			g[G_ACC] = f.a - 1e-12;
		}
		break;
	}
	case TS_REG_COAST:
		g[G_1] = v - s->ceiling_mps;
		g[G_2] = v * v - sim_envelope(s, x);
		g[G_3] = v - STALL_SPEED_MPS;
		if (s->ebrake) /* the brake stretch's speed reached */
			g[G_KINK] = v - s->ebrake_floor_mps;
		else if (s->brake_wait) /* braking due */
			g[G_KINK] = sim_ebrake_due(s, x, v, s->brake_to_m, s->brake_vt_mps);
		break;
	case TS_REG_HOLD: {
		struct fstate f;
		g[G_1] = sim_available(s, v) - sim_resistance(s, x, v, &f);
		g[G_2] = v * v - sim_envelope(s, x);
		break;
	}
	case TS_REG_BACK: {
		struct fstate f;
		g[G_EVENT] = x - s->back_next;
		g[G_1] = v - s->back_vmax;
		double W = sim_resistance(s, x, v, &f);
		g[G_2] = s->su->brake_force_N + W;
		g[G_3] = x - s->back_smin;
		if (s->su->cap_decel) /* where the cap starts or stops binding: a kink */
			g[G_KINK] = s->su->meff_kg * s->su->decel_mps2 - W - s->su->brake_force_N;
		break;
	}
	case TS_REG_BRAKE:
		g[G_1] = v;
		if (s->su->cap_decel) {
			struct fstate f;
			g[G_KINK] = s->su->meff_kg * s->su->decel_mps2 - sim_resistance(s, x, v, &f) -
				    s->su->brake_force_N;
		}
		break;
	default:
		break;
	}
	return 0;
}

/* A stretch's input energy: its wheel energy @wheel_J through the traction
 * efficiency, plus its auxiliaries' @aux_J, less the @regen_J fed back (J). */
double sim_input_energy(const struct ts_sim *s, double wheel_J, double aux_J, double regen_J)
{
	return wheel_J / s->su->efficiency + aux_J - regen_J;
}

/* The timed places the head reached since the last row.  Each is an event
 * (choose), so a row lies on it and its time is the course's own; the
 * cubic Hermite interpolant of position over the stretch from (t0, x0, v0)
 * to (t1, x1, v1),
 *   x(r) = h00 x0 + h10 H v0 + h01 x1 + h11 H v1,  H = t1 - t0, r in [0, 1],
 * with r by bisection on x(r) = p, stands in only where a place lies inside
 * a stretch (exact there for a hold and a closed-form braking). */
static void note_passes(struct run *u)
{
	const struct sim_setup *su = u->s->su;
	double x1 = u->y[Y_S], v1 = u->y[Y_V] > 0 ? u->y[Y_V] : 0;
	double x0 = u->prev_x, v0 = u->prev_v, H = u->t - u->prev_t;
	for (; u->pass_k < u->pass_end && su->tp[u->pass_k].x <= x1; u->pass_k++) {
		const struct sim_tpoint *tp = &su->tp[u->pass_k];
		double p = tp->x, lo = 0, hi = 1, r = 1;
		int inside = H > 0 && x1 > x0 && p < x1;
		for (int it = 0; it < 60 && inside; it++) {
			r = (lo + hi) / 2;
			double r2 = r * r, r3 = r2 * r;
			double x = (2 * r3 - 3 * r2 + 1) * x0 + (r3 - 2 * r2 + r) * H * v0 +
				   (-2 * r3 + 3 * r2) * x1 + (r3 - r2) * H * v1;
			if (x < p)
				lo = r;
			else
				hi = r;
		}
		r = inside ? (lo + hi) / 2 : 1;
		double r2 = r * r;
		double v = inside ? ((6 * r2 - 6 * r) * x0 + (3 * r2 - 4 * r + 1) * H * v0 +
				     (-6 * r2 + 6 * r) * x1 + (3 * r2 - 2 * r) * H * v1) / H
				  : v1;
		struct ts_pass_result *pr = tp->kind ? &u->r->timing[tp->index]
						     : &u->r->passes[tp->index];
		pr->name = tp->kind ? NULL : su->route->passes[tp->index].name;
		pr->position_m = p;
		pr->time_s = u->prev_t + r * H;
		pr->speed_mps = v > 0 ? v : 0;
	}
	u->prev_t = u->t;
	u->prev_x = x1;
	u->prev_v = v1;
}

/* The first timed place after @x (INFINITY: none) */
static double next_timed(const struct sim_setup *su, double x)
{
	size_t lo = 0, hi = su->ntp;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (su->tp[mid].x <= x)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < su->ntp ? su->tp[lo].x : INFINITY;
}

void sim_record(struct run *u, enum ts_regime reg, double t_aux)
{
	struct ts_sim *s = u->s;
	struct ts_sim_result *r = u->r;
	double v = u->y[Y_V] > 0 ? u->y[Y_V] : 0;
	if (u->pass_k < u->pass_end)
		note_passes(u);
	double c = ts_profile_at(&s->su->tk.ceiling, u->y[Y_S]);
	if (reg != TS_REG_DWELL && v - c > r->max_overspeed_mps)
		r->max_overspeed_mps = v - c;
	if (v > r->max_speed_mps)
		r->max_speed_mps = v;
	if ((reg == TS_REG_ACCEL || reg == TS_REG_HOLD) && u->moved && v < r->lowest_speed_mps) {
		r->lowest_speed_mps = v;
		r->lowest_speed_at_m = u->y[Y_S];
	}

	if (!s->su->o.record || u->failed_alloc)
		return;
	if (TS_GROW(r->trace, u->trace_cap, r->ntrace + 1, 1024)) {
		u->failed_alloc = 1;
		return;
	}
	struct fstate f;
	sim_forces(s, reg, u->y[Y_S], v, &f);
	struct ts_trace_row *row = &r->trace[r->ntrace++];
	row->t_s = u->t;
	row->s_m = u->y[Y_S];
	row->v_mps = v;
	row->a_mps2 = f.a;
	row->regime = reg == TS_REG_COAST && s->ebrake ? TS_REG_BRAKE : reg;
	row->effort_N = f.F;
	row->brake_N = f.Fb;
	row->w_train_permille = f.w_train;
	row->w_gradient_permille = f.w_grad;
	row->w_curve_permille = f.w_line;
	row->power_W = (f.F - f.Fb) * v;
	row->energy_J = sim_input_energy(s, u->y[Y_TRAC], s->su->train->aux_power_W * t_aux,
					 s->su->regen_eff * u->y[Y_ELEC]);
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
	sim_resistance(s, u->y[Y_S], v, &f);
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
	double W = sim_resistance(s, u->y[Y_S], u->y[Y_V], &f);
	if (!(s->su->meff_kg * s->su->decel_mps2 - W > s->su->brake_force_N))
		return;
	struct ts_sim_result *r = u->r;
	double a = (s->su->brake_force_N + W) / s->su->meff_kg;
	if (!(r->brake_capped_m > 0) || a < r->brake_capped_decel_mps2) {
		r->brake_capped_decel_mps2 = a;
		r->brake_capped_decel_at_m = u->y[Y_S];
		r->brake_capped_decel_gradient_permille = f.w_grad;
	}
	if (!(r->brake_capped_m > 0) || x0 < r->brake_capped_at_m) {
		struct fstate f0;
		sim_resistance(s, x0, u->y[Y_V], &f0);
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
	double vmin = s->su->o.min_speed_mps, v = u->y[Y_V];
	if (!s->mforce || s->reg != TS_REG_ACCEL || !(v < vmin))
		return -INFINITY;
	struct shortmax m;
	double d = sim_short_max(s, u->y[Y_S], v, &m);
	struct ts_sim_result *r = u->r;
	/* the first place of the largest shortfall: a tie (the whole train on
	 * one gradient) keeps the earlier place */
	if (d > r->min_speed_short.short_N + EPS_SHORT_N) {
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

/* Driven by advice: the stretch at the head sets where traction is
 * allowed (coast_x), a cap on the speed (a power or hold stretch: its
 * speed, or the speed the train has if that is higher), the electric brake
 * in a brake stretch above its speed, and an event where it ends. */
static void advise(struct ts_sim *s, double x, double v)
{
	const struct ts_drive *d = s->drive;
	while (s->adv_k < d->nadvice && d->advice[s->adv_k].to_m <= x + EPS_POS_M)
		s->adv_k++;
	const struct ts_advice *a = s->adv_k < d->nadvice && d->advice[s->adv_k].from_m <= x + EPS_POS_M
					    ? &d->advice[s->adv_k] : NULL;
	s->coast_x = INFINITY;
	s->adv_end = a ? a->to_m : s->adv_k < d->nadvice ? d->advice[s->adv_k].from_m : INFINITY;
	int eb = 0, wait = 0;
	if (a && (a->action == TS_ACT_POWER || a->action == TS_ACT_HOLD)) {
		double cap = a->speed_mps > 0 ? a->speed_mps : INFINITY;
		if (v > cap)
			cap = v;
		if (cap < s->ceiling_mps)
			s->ceiling_mps = cap;
	} else if (a) {
		s->coast_x = a->from_m < x ? a->from_m : x;
		eb = a->action == TS_ACT_BRAKE && s->floor_hit != s->adv_k + 1 &&
		     v > a->speed_mps && sim_electric_brake(s, INFINITY, v) > 0;
		s->ebrake_floor_mps = a->speed_mps;
		s->brake_to_m = a->to_m;
		/* due where braking at that rate comes down to the stretch's
		 * speed at its end, or, into the stop, to rest at the stop */
		s->brake_vt_mps = fabs(a->to_m - s->seg_end) <= EPS_POS_M ? 0 : a->speed_mps;
		if (eb && !s->ebrake) {
			/* not before it is due (a root a hair short of zero counts) */
			double due = sim_ebrake_due(s, x, v, a->to_m, s->brake_vt_mps);
			if (due < -1e-9 * (v * v + 1)) {
				eb = 0;
				wait = 1;
			}
		}
	}
	s->brake_wait = wait;
	if (eb != s->ebrake)
		s->end_valid = 0;
	s->ebrake = eb;
}

/* Choose the regime at the current state; may snap v onto the ceiling.
 * @hint forces the regime a closed-form phase ended into (-1: none). */
static enum ts_status decide(struct run *u, const char *stop, int hint, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	double x = u->y[Y_S], v = u->y[Y_V];
	sim_lock_at(s, x, 1);
	s->ceiling_mps = ts_profile_at(&s->su->tk.ceiling, x);
	if (s->drive) {
		s->ceiling_mps *= s->drive->ceiling_scale;
		if (s->drive->nadvice)
			advise(s, x, v);
		else if (s->drive->cruise_mps > 0 && s->drive->cruise_mps < s->ceiling_mps)
			s->ceiling_mps = s->drive->cruise_mps;
	}
	/* braking on a curve goes on until its target is passed */
	int braking = s->reg == TS_REG_BRAKE && v > 0;
	if (s->su->force_brake) {
		const struct bcurve *c = sim_curve_ahead(s, x);
		braking = braking && c == s->cur;
		s->cur = c;
		s->curve_hint = 0;
	} else {
		double k = sim_brake_k_at(s, x);
		braking = braking && k == s->brake_k;
		s->brake_k = k;
	}
	enum ts_regime before = s->reg;
	enum ts_status st = choose(u, stop, hint, braking, e);
	double vmin = s->su->o.min_speed_mps;
	s->mforce = vmin > 0 && s->reg == TS_REG_ACCEL && s->ceiling_mps >= vmin - EPS_SPEED_MPS;
	if (s->reg == TS_REG_BRAKE) {
		/* losing speed under full effort until braking: a lowest point
		 * (holding a ceiling is not) */
		if (before == TS_REG_ACCEL)
			note_low(u);
		s->armed = 0;
	} else if (vmin > 0 && s->ceiling_mps < vmin - EPS_SPEED_MPS) {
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
	size_t k = ts_track_next_event(&s->su->tk, x + EPS_POS_M);
	s->next_x = k < s->su->tk.nevents && s->su->tk.events[k] < s->seg_end ? s->su->tk.events[k]
									      : s->seg_end;
	if (s->adv_end > x + EPS_POS_M && s->adv_end < s->next_x)
		s->next_x = s->adv_end;
	/* a timed place is an event: the course stops on it */
	double tp = s->su->ntp ? next_timed(s->su, x + EPS_POS_M) : INFINITY;
	if (tp < s->next_x)
		s->next_x = tp;
	double vb2 = sim_envelope(s, x);
	if (hint == TS_REG_ACCEL) {
		s->reg = x >= s->coast_x - EPS_POS_M ? TS_REG_COAST : TS_REG_ACCEL;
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
	int coasting = x >= s->coast_x - EPS_POS_M;
	if (s->coast_x > x + EPS_POS_M && s->coast_x < s->next_x)
		s->next_x = s->coast_x;
	if (coasting) {
		/* no traction: hold a limit downhill with the brakes, else coast */
		if (v >= s->ceiling_mps - EPS_SPEED_MPS && hint != TS_REG_ACCEL &&
		    sim_resistance(s, x, s->ceiling_mps, &f) <= 0) {
			u->y[Y_V] = s->ceiling_mps;
			s->reg = TS_REG_HOLD;
		} else {
			s->reg = TS_REG_COAST;
		}
		return TS_OK;
	}
	if (v >= s->ceiling_mps - EPS_SPEED_MPS) {
		u->y[Y_V] = v = s->ceiling_mps;
		double W = sim_resistance(s, x, v, &f);
		s->reg = sim_available(s, v) >= W ? TS_REG_HOLD : TS_REG_ACCEL;
		if (s->reg == TS_REG_HOLD && s->su->force_brake) {
			/* holding on a descent needs braking; W is linear up to next_x */
			double W1 = sim_resistance(s, s->next_x, v, &f);
			double worst = W < W1 ? W : W1;
			if (-worst > s->su->brake_force_N) {
				char needs[200];
				sim_km(where, sizeof where, W < W1 ? x : s->next_x);
				ts_force_phrase(needs, sizeof needs, "needs", " of braking", "has", -worst,
						s->su->brake_force_N);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train cannot hold %.1f km/h at %s on %.1f permille: %s",
						  ts_kmh(v), where, f.w_grad, needs);
			}
		}
		return TS_OK;
	}
	s->reg = TS_REG_ACCEL;
	if (v <= STALL_SPEED_MPS) {
		/* at a stop the train starts against its starting resistance,
		 * with the minimum starting acceleration on top */
		double F = sim_available(s, v), W = stop ? sim_start_resistance(s, x, &f)
							: sim_resistance(s, x, v, &f);
		double A = stop ? s->su->meff_kg * s->su->start_accel_mps2 : 0;
		if (F <= W + A) {
			sim_km(where, sizeof where, x);
			note_failure(u, stop ? &u->r->cannot_start : &u->r->stalled, x, f.w_grad,
				     W + A, F);
			if (stop) {
				char needs[240];
				ts_start_phrase(needs, sizeof needs, "needs", "has", W,
						s->su->start_accel_mps2, A, F);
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
	const double *k = s->su->kinks;
	size_t n = s->su->nkinks, j = 0;
	while (j < n && k[j] <= v)
		j++;
	/* k[j - 1] <= v < k[j] */
	double lo = j ? k[j - 1] : -INFINITY, hi = j < n ? k[j] : INFINITY;
	const double eps = EPS_SPEED_MPS * (1 + v);
	if (j && v - lo < eps) {
		struct fstate f;
		sim_forces(s, TS_REG_ACCEL, x, v, &f);
		if (f.a < 0) { /* slowing through the kink: the piece below */
			hi = lo + eps;
			lo = j > 1 ? k[j - 2] : -INFINITY;
		} else {
			lo -= eps;
		}
	} else if (j < n && hi - v < eps) {
		struct fstate f;
		sim_forces(s, TS_REG_ACCEL, x, v, &f);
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
	enum ts_status st = sim_cv_load(s, u->t, u->y, e);
	s->creep = s->reg == TS_REG_ACCEL && u->y[Y_V] < STALL_SPEED_MPS;
	if (s->reg == TS_REG_ACCEL && s->su->nkinks)
		kink_piece(s, u->y[Y_S], u->y[Y_V]);
	if (!st && (s->reg == TS_REG_ACCEL || s->reg == TS_REG_COAST)) {
		/* creeping: G_3 also upwards, where G_CREEP is disarmed again */
		int dir[NG] = {1, 1, 1, s->creep ? 0 : -1, 0, 1, -1, -1, -1};
		if (s->reg == TS_REG_COAST && s->brake_wait)
			dir[G_KINK] = 1; /* braking falls due */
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
	if (!s->su->force_brake) {
		xb = (s->brake_k - v * v) / (2 * s->su->decel_mps2);
	} else if (sim_curve_q(s, s->cur, x1) <= v * v) {
		/* q falls along the curve: bisect for q(xb) = v^2 on [x0, x1] */
		double lo = x0, hi = x1;
		for (int it = 0; it < 100 && hi - lo > 1e-10 * (1 + fabs(hi)); it++) {
			double mid = (lo + hi) / 2;
			if (sim_curve_q(s, s->cur, mid) > v * v)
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
	int point = s->su->tk.train_length_m <= 0;
	double F = x0 >= s->coast_x - EPS_POS_M ? 0 : sim_available(s, v);
	double W0 = sim_resistance(s, x0, v, &f);
	double W1 = point ? W0 : sim_resistance(s, x1, v, &f);
	if (W1 > F && W1 > W0) {
		double xs = x0 + (F - W0) / (W1 - W0) * (x1 - x0);
		if (xs < x0)
			xs = x0;
		x1 = xs;
		end = END_SHORT;
		W1 = point ? W0 : sim_resistance(s, x1, v, &f);
	}
	double dx = x1 - x0, L = s->su->tk.train_length_m;
	double cap = s->su->regen_force_N;
	if (s->su->regen_power_W / v < cap)
		cap = s->su->regen_power_W / v;
	double grad = s->su->weight_N / 1000.0 * ts_profile_mean_integral(&s->su->tk.gradient, x0, x1, L);
	u->y[Y_TRAC] += pos_int(W0, W1, dx);
	u->y[Y_BRAKE] += pos_int(-W0, -W1, dx);
	u->y[Y_ELEC] += pos_int(-W0, -W1, dx) - pos_int(-W0 - cap, -W1 - cap, dx);
	u->y[Y_RES] += (W0 + W1) / 2 * dx - grad;
	u->y[Y_GRAD] += grad;
	u->y[Y_S] = x1;
	u->t += dx / v;
	return end;
}

/* The cuts of [0, end] where a sign of @signs changes: 0, the roots in
 * ascending order (from @nscan samples, each placed by bisection to the
 * last representable point, 60 halvings at most) and @end; returns their
 * count.  @cut holds 2 + nscan * SIGNS_MAX.  A pair of roots closer
 * together than a sample's spacing (a tangency) can be missed, at an error
 * of the order of the sliver between them. */
#define SIGNS_MAX 5
typedef int (*sign_fn)(void *ctx, double r, double *g);

static int sign_cuts(sign_fn signs, void *ctx, double end, int nscan, double *cut)
{
	int nc = 0;
	double g0[SIGNS_MAX], g1[SIGNS_MAX], gm[SIGNS_MAX];
	cut[nc++] = 0;
	int ng = signs(ctx, 0, g0);
	for (int k = 1; k <= nscan; k++) {
		double ra = end * (k - 1) / nscan, rb = end * k / nscan;
		signs(ctx, rb, g1);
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
				signs(ctx, mid, gm);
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
	cut[nc++] = end;
	return nc;
}

/* Along a braking curve from (x0, v0) at b, at time t: the signs that pick
 * the branch of each work integrand.  g[0] = m_eff b - W (braking force
 * asked; below 0 the train needs traction), g[1] = g[0] - F_regen,
 * g[2] = F_regen v - P_regen, g[3] = g[0] v - P_regen: between two of their
 * roots min(F_b, F_regen, P_regen/v) keeps one branch. */
struct brake_curve {
	struct ts_sim *s;
	double x0, v0;
};

static int brake_signs(void *ctx, double t, double *g)
{
	const struct brake_curve *c = ctx;
	struct ts_sim *s = c->s;
	double b = s->su->decel_mps2, v = c->v0 - b * t, x = c->x0 + c->v0 * t - b * t * t / 2;
	struct fstate f;
	g[0] = s->su->meff_kg * b - sim_resistance(s, x, v, &f);
	if (!(s->su->regen_force_N > 0 && s->su->regen_power_W > 0))
		return 1;
	g[1] = g[0] - s->su->regen_force_N;
	g[2] = s->su->regen_force_N * v - s->su->regen_power_W;
	g[3] = g[0] * v - s->su->regen_power_W;
	return 4;
}

#define BRAKE_SCAN 16 /* samples of the sign functions along one braking curve */

/* Increments of the work integrals over tau of braking at b from (x0, v0):
 * v = v0 - b t, x = x0 + v0 t - b t^2/2.  W v is a polynomial of degree 5
 * in t (the aerodynamic factor and the open-air share are linear in x), so
 * 3-point Gauss-Legendre is exact on every piece where each integrand keeps
 * one branch: F_b = max(m_eff b - W, 0), its traction counterpart, and the
 * electric share min(F_b, F_regen, P_regen/v) (P_regen/v times v is
 * constant).  The curve is cut at the roots of the sign functions
 * (brake_signs, sign_cuts). */
static void brake_work(struct ts_sim *s, double x0, double v0, double tau, double *dy)
{
	double b = s->su->decel_mps2;
	double cut[2 + SIGNS_MAX * BRAKE_SCAN];
	struct brake_curve bc = {s, x0, v0};
	int nc = sign_cuts(brake_signs, &bc, tau, BRAKE_SCAN, cut);
	double trac = 0, brake = 0, elec = 0, res = 0;
	for (int k = 0; k + 1 < nc; k++) {
		double h = cut[k + 1] - cut[k];
		if (h <= 0)
			continue;
		for (int q = 0; q < 3; q++) {
			double t = cut[k] + h / 2 * (1 + ts_gl3_x[q]);
			double v = v0 - b * t, x = x0 + v0 * t - b * t * t / 2;
			struct fstate f;
			double W = sim_resistance(s, x, v, &f);
			double need = s->su->meff_kg * b - W;
			double wq = ts_gl3_w[q] * h / 2 * v;
			double Fb = need > 0 ? need : 0;
			trac += (need < 0 ? -need : 0) * wq;
			brake += Fb * wq;
			elec += sim_electric_brake(s, Fb, v) * wq;
			res += (W - f.w_grad / 1000.0 * s->su->weight_N) * wq;
		}
	}
	dy[Y_TRAC] = trac;
	dy[Y_BRAKE] = brake;
	dy[Y_ELEC] = elec;
	dy[Y_RES] = res;
	double x1 = x0 + v0 * tau - b * tau * tau / 2;
	dy[Y_GRAD] = s->su->weight_N / 1000.0 *
		     ts_profile_mean_integral(&s->su->tk.gradient, x0, x1, s->su->tk.train_length_m);
}

static enum phase_end brake_phase(struct run *u, double t_run0)
{
	struct ts_sim *s = u->s;
	double v0 = u->y[Y_V], x0 = u->y[Y_S], b = s->su->decel_mps2;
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
	if (s->su->o.record) {
		/* points along the curve for the driving course */
		for (int k = 1; k < 8; k++) {
			double tk = tau * k / 8;
			brake_work(s, x0, v0, tk, dy);
			for (int j = Y_TRAC; j < NY; j++)
				u->y[j] = y0[j] + dy[j];
			u->y[Y_S] = x0 + v0 * tk - b * tk * tk / 2;
			u->y[Y_V] = v0 - b * tk;
			u->t = t0 + tk;
			sim_record(u, TS_REG_BRAKE, u->t - t_run0);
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
	sim_forces(s, s->reg, x, v, &f);
	int n = 0;
	g[n++] = f.Fb - f.F;
	if (s->su->cap_decel)
		g[n++] = s->su->meff_kg * s->su->decel_mps2 - f.W - s->su->brake_force_N;
	if (s->su->regen_force_N > 0 && s->su->regen_power_W > 0) {
		g[n++] = f.Fb - s->su->regen_force_N;
		g[n++] = s->su->regen_force_N * v - s->su->regen_power_W;
		g[n++] = f.Fb * v - s->su->regen_power_W;
	}
	return n;
}

/* The cubic Hermite interpolant of (s, v) over a step of length H at the
 * fraction r of it. */
struct hermite {
	double x0, x1, v0, v1, a0, a1, H;
};

static inline void hermite_at(const struct hermite *c, double r, double *x, double *v)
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

struct quad_step {
	struct ts_sim *s;
	const struct hermite *c;
};

static int quad_step_signs(void *ctx, double r, double *g)
{
	const struct quad_step *q = ctx;
	double x, v;
	hermite_at(q->c, r, &x, &v);
	return quad_signs(q->s, x, v, g);
}

static void quadrature(struct ts_sim *s, double a, double b, const double *y0, double *y)
{
	double H = b - a;
	struct fstate f;
	double v0 = y0[Y_V] > 0 ? y0[Y_V] : 0, v1 = y[Y_V] > 0 ? y[Y_V] : 0;
	double a0;
	if (s->end_valid && s->end_reg == s->reg && s->end_x == y0[Y_S] && s->end_v == v0) {
		a0 = s->end_a; /* where the last step ended */
	} else {
		sim_forces(s, s->reg, y0[Y_S], v0, &f);
		a0 = f.a;
	}
	sim_forces(s, s->reg, y[Y_S], v1, &f);
	double a1 = f.a;
	s->end_valid = 1;
	s->end_reg = s->reg;
	s->end_x = y[Y_S];
	s->end_v = v1;
	s->end_a = a1;
	struct hermite c = {y0[Y_S], y[Y_S], v0, v1, a0, a1, H};
	double cut[2 + SIGNS_MAX * QUAD_SCAN] = {0, 1};
	int nc = 2;
	if (s->reg == TS_REG_BRAKE || s->reg == TS_REG_BACK) {
		struct quad_step q = {s, &c};
		nc = sign_cuts(quad_step_signs, &q, 1, QUAD_SCAN, cut);
	}
	for (int p = 0; p + 1 < nc; p++) {
		double r0 = cut[p], hr = cut[p + 1] - cut[p];
		if (hr <= 0)
			continue;
		for (int k = 0; k < 3; k++) {
			double x, v;
			hermite_at(&c, r0 + hr * (1 + ts_gl3_x[k]) / 2, &x, &v);
			sim_forces(s, s->reg, x, v, &f);
			double w = ts_gl3_w[k] * H * hr / 2 * v;
			y[Y_TRAC] += w * f.F;
			y[Y_BRAKE] += w * f.Fb;
			y[Y_ELEC] += w * sim_electric_brake(s, f.Fb, v);
			y[Y_RES] += w * (f.W - f.w_grad / 1000.0 * s->su->weight_N);
			y[Y_GRAD] += w * f.w_grad / 1000.0 * s->su->weight_N;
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
	sf->W = sim_resistance(s, u->y[Y_S], v, &f);
	sf->F = sim_available(s, v);
	sf->w_grad = f.w_grad;
	sim_km(sf->where, sizeof sf->where, u->y[Y_S]);
	sim_record(u, s->reg, u->t - t_run0);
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
			  "it %s", sf.where, sf.w_grad, ts_kmh(STALL_SPEED_MPS), needs);
}

/* Below the minimum speed where the rule is in force, and unable to pass
 * it here: the rule broken (unless only measured).  @crossing: the root
 * where the resistance at V grows past the effort at V (the two are equal
 * there), rather than a place where it is already short. */
static enum ts_status check_short(struct run *u, int crossing, double t_run0, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	double d = note_short(u);
	if (!(crossing ? d > -1e-3 : d > 0) || s->su->o.min_speed_measure ||
	    !(u->y[Y_V] < s->su->o.min_speed_mps))
		return TS_OK;
	struct shortfall sf;
	struct shortmax m;
	double v = u->y[Y_V], vmin = s->su->o.min_speed_mps;
	sim_short_max(s, u->y[Y_S], v, &m);
	fail_here(u, &u->r->cannot_reach_min_speed, m.u, t_run0, &sf);
	u->r->below_min_speed = 1;
	if (crossing)
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "train cannot reach the minimum speed of %.1f km/h beyond %s (%.1f "
				  "permille there): from there on the resistance at %.1f km/h exceeds "
				  "its effort at %.1f km/h, %.1f kN (it runs at %.1f km/h)", ts_kmh(vmin),
				  sf.where, sf.w_grad, ts_kmh(m.u), ts_kmh(m.u), sf.F / 1000, ts_kmh(v));
	char needs[200];
	ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
	return ts_err_set(e, TS_ERR_PHYSICS,
			  "train cannot reach the minimum speed of %.1f km/h at %s on %.1f permille: "
			  "at %.1f km/h it %s (it runs at %.1f km/h there)", ts_kmh(vmin), sf.where,
			  sf.w_grad, ts_kmh(m.u), needs, ts_kmh(v));
}

/* The section loop's state across CVODE's returns. */
struct loop {
	int fresh;      /* CVODE must be re-initialised before its next step */
	int plain;      /* the last return was an event alone */
	int recoveries; /* restarts after roots that stay at zero */
};

/* One return of CVODE in section @i (begun at time @t0): the step, its work
 * integrals, and what its roots say.  *@again: the loop steps on at once;
 * *@at_end: the section's end is reached; else the regime is chosen anew. */
static enum ts_status cvode_return(struct run *u, size_t i, double t0, double t_run0,
				   struct loop *lp, int *again, int *at_end, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	const struct ts_route *rt = s->su->route;
	enum ts_status st;
	if (lp->fresh && (st = reinit(u, e)))
		return st;
	lp->fresh = 0;
	if (s->creep && sim_creep_margin(s, u->y[Y_S]) <= 0)
		return creep_stall(u, t_run0, e);
	double tret;
	enum ts_ode_stop stop;
	st = ts_ode_step(s->ode, u->t + MAX_SEGMENT_TIME_S, TS_ODE_ONE_STEP, &tret, &stop, NULL);
	if (!st && stop == TS_ODE_CLOSE_ROOTS) {
		if (lp->recoveries++ < 100) {
			/* a root function that stays at zero: restart here, where
			 * CVODE leaves a function that starts at zero inactive */
			lp->fresh = 1;
			*again = 1;
			return TS_OK;
		}
		st = TS_ERR_SOLVER;
	}
	if (st) {
		char where[32];
		sim_km(where, sizeof where, u->y[Y_S]);
		return ts_err_set(e, st, "CVODE failed at %s: %s", where, ts_ode_why(s->ode));
	}
	double t_last = u->t, y_last[NYC] = {u->y[Y_S], u->y[Y_V]};
	u->t = tret;
	sim_cv_fetch(s, u->y);
	if (tret > t_last)
		quadrature(s, t_last, tret, y_last, u->y);
	if (s->reg == TS_REG_BRAKE && s->su->cap_decel)
		note_capped(u, y_last[Y_S]);
	u->r->steps++;
	if (u->t - t0 > MAX_SEGMENT_TIME_S || u->r->steps > MAX_STEPS_PER_RUN) {
		char where[32];
		sim_km(where, sizeof where, u->y[Y_S]);
		return ts_err_set(e, TS_ERR_PHYSICS,
				  "train makes no progress at %s (%.3f km/h after %.0f s)",
				  where, ts_kmh(u->y[Y_V]), u->t - t0);
	}
	if (stop != TS_ODE_AT_ROOT && u->y[Y_S] > s->next_x + EPS_POS_M * (1 + fabs(s->next_x))) {
		/* the event root missed (a root function too small for
		 * CVODE's sign test): the course would leave its section */
		char where[32], at[32];
		sim_km(where, sizeof where, u->y[Y_S]);
		sim_km(at, sizeof at, s->next_x);
		return ts_err_set(e, TS_ERR_SOLVER, "CVODE stepped past the event at %s "
				  "without finding it (to %s)", at, where);
	}
	if (stop != TS_ODE_AT_ROOT) {
		if ((st = check_short(u, 0, t_run0, e)))
			return st;
		sim_record(u, s->reg, u->t - t_run0);
		*again = 1;
		return TS_OK;
	}
	int info[NG] = {0};
	ts_ode_roots_found(s->ode, info);
	if (s->reg == TS_REG_BRAKE && info[G_1])
		*at_end = 1; /* speed 0: at the stop */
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
		} else if (info[G_MIN] && s->armed && !s->su->o.min_speed_measure) {
			struct shortfall sf;
			fail_here(u, &u->r->below_min_speed, u->y[Y_V], t_run0, &sf);
			char needs[200];
			ts_force_phrase(needs, sizeof needs, "needs", "", "has", sf.W, sf.F);
			return ts_err_set(e, TS_ERR_PHYSICS,
					  "train falls below the minimum speed of %.1f km/h at "
					  "%s on %.1f permille: %s", ts_kmh(s->su->o.min_speed_mps),
					  sf.where, sf.w_grad, needs);
		}
		/* below V (a fall through it, or F(V) falling short of
		 * W(x, V) on the way up): the rule's other half */
		if ((st = check_short(u, info[G_MINF] != 0, t_run0, e)))
			return st;
		sim_record(u, s->reg, u->t - t_run0);
		*again = 1;
		return TS_OK;
	}
	if (info[G_CREEP] && s->creep)
		return creep_stall(u, t_run0, e);
	if (info[G_3] > 0 && s->reg == TS_REG_ACCEL) {
		/* past the stall speed after a start: G_CREEP off, by the
		 * restart below or here */
		info[G_3] = 0;
		if (!info[G_EVENT] && !info[G_1] && !info[G_2]) {
			lp->fresh = 1;
			sim_record(u, s->reg, u->t - t_run0);
			*again = 1;
			return TS_OK;
		}
	}
	if (info[G_3] && s->reg == TS_REG_COAST) {
		char where[32], stopname[80];
		sim_km(where, sizeof where, u->y[Y_S]);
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
	if (info[G_KINK] && s->reg == TS_REG_COAST && s->ebrake)
		s->floor_hit = s->adv_k + 1; /* coast on for the rest of the stretch */
	if (info[G_EVENT] && !*at_end) {
		*at_end = s->next_x >= s->seg_end;
		u->y[Y_S] = s->next_x;
	}
	/* a restart at every event that changes the right-hand side,
	 * kinks of the strip model included: carried across a kink, the
	 * multistep history misjudges the local error (the energy balance
	 * of long runs drifts to 1e-5).  An event that changes only a
	 * root function (a speed limit) keeps CVODE going (sim_run_section). */
	lp->fresh = 1;
	if (info[G_EVENT] && !info[G_1] && !info[G_2] && !info[G_3] &&
	    !info[G_CREEP] && !info[G_KINK] && !*at_end)
		lp->plain = 1;
	return TS_OK;
}

/* One section from standstill at stop @i to standstill at stop @i + 1. */
enum ts_status sim_run_section(struct run *u, size_t i, double t_run0, struct ts_err *e)
{
	struct ts_sim *s = u->s;
	const struct ts_route *rt = s->su->route;
	s->seg_end = rt->stops[i + 1].at_m;
	s->coast_x = s->drive ? s->drive->coast_from_m : INFINITY;
	s->adv_k = 0;
	s->adv_end = INFINITY;
	s->ebrake = 0;
	s->brake_wait = 0;
	s->floor_hit = 0;
	if (!s->su->force_brake)
		sim_scale_targets(s, s->drive ? s->drive->ceiling_scale : 1);
	s->armed = 0;
	s->end_open = s->su->o.open_end && i + 2 == rt->nstops;
	double t0 = u->t;
	enum ts_status st = decide(u, rt->stops[i].name, -1, e);
	if (st || (st = check_short(u, 0, t_run0, e)))
		return st;
	sim_record(u, s->reg, u->t - t_run0);
	struct loop lp = {1, 0, 0};
	for (;;) {
		int at_end = 0, hint = -1;
		if (s->reg == TS_REG_HOLD || (s->reg == TS_REG_BRAKE && !s->su->force_brake)) {
			enum phase_end pe = s->reg == TS_REG_HOLD ? hold_phase(u) : brake_phase(u, t_run0);
			if (u->t - t0 > MAX_SEGMENT_TIME_S) {
				char where[32];
				sim_km(where, sizeof where, u->y[Y_S]);
				return ts_err_set(e, TS_ERR_PHYSICS,
						  "train makes no progress at %s (%.3f km/h after %.0f s)",
						  where, ts_kmh(u->y[Y_V]), u->t - t0);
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
			lp.fresh = 1;
		} else {
			int again = 0;
			if ((st = cvode_return(u, i, t0, t_run0, &lp, &again, &at_end, e)))
				return st;
			if (again)
				continue;
		}
		if (at_end) {
			double rest = u->y[Y_V] > 0 && !s->su->force_brake
					      ? u->y[Y_V] * u->y[Y_V] / (2 * s->su->decel_mps2) : 0;
			double err = s->end_open ? 0 : fabs(u->y[Y_S] + rest - s->seg_end);
			struct ts_stop_result *sr = &u->r->stops[i + 1];
			sr->stop_error_m = err;
			if (err > u->r->max_stop_error_m)
				u->r->max_stop_error_m = err;
			u->y[Y_S] = s->seg_end;
			if (s->end_open) {
				sr->stop_error_m = 0;
				sim_record(u, s->reg, u->t - t_run0);
				return TS_OK;
			}
			u->y[Y_V] = 0;
			sim_record(u, TS_REG_BRAKE, u->t - t_run0);
			return TS_OK;
		}
		struct lock_state before;
		enum ts_regime reg_before = s->reg;
		int ebrake_before = s->ebrake, wait_before = s->brake_wait;
		double v_before = u->y[Y_V];
		if (lp.plain)
			sim_lock_save(s, &before);
		if ((st = decide(u, NULL, hint, e)) || (st = check_short(u, 0, t_run0, e)))
			return st;
		if (lp.plain && s->reg == reg_before && s->ebrake == ebrake_before &&
		    s->brake_wait == wait_before &&
		    u->y[Y_V] == v_before && sim_lock_restore_same(s, &before))
			lp.fresh = 0; /* the same equations on: only the roots moved on */
		lp.plain = 0;
		sim_record(u, s->reg, u->t - t_run0);
	}
}
