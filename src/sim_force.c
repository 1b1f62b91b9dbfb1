/* sim_force.c - the simulator's forces at a point: the resistance with the
 * line terms locked between events, the available effort, the forces of
 * each regime and the electric share of braking (sim_private.h).
 *
 * The resistance at head position s and speed v:
 *
 *     W = W_train(s, v) + (w_line(s) + w_gradient(s))/1000 M g
 *     W_train = (A + B v) + f_open(s) (A_w + B_w v) + f_aero(s) C v^2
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
 *     coast        F = F_b = 0; driven by advice in a brake stretch, the
 *                  electric brake at its limit: F_b = min(F_regen,
 *                  P_regen/v, the service braking force), from where
 *                  braking at the deceleration a_e it gives there brings
 *                  the train to the stretch's speed v_t at its end x_t:
 *                  v^2 - v_t^2 >= 2 a_e (x_t - x)
 *
 * The electric share of a braking force F_b is min(F_b, F_regen, P_regen/v). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim_private.h"

/* Lock the line terms to the pieces the head and the rear enter from @x
 * moving in direction @dir (+1 forward, -1 backwards in time): see struct
 * ts_sim.  The pieces are taken a micrometre on, so a head position snapped
 * onto an event (a boundary plus the train length, say) never picks the
 * piece it is leaving. */
void sim_lock_at(struct ts_sim *s, double x, int dir)
{
	const struct ts_profile *p[NLOCK] = {&s->su->tk.gradient, &s->su->tk.line, &s->su->tk.aero,
					     &s->su->tk.open};
	double L = s->su->tk.train_length_m, d = dir * 1e-6;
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

void sim_lock_save(const struct ts_sim *s, struct lock_state *l)
{
	l->x = s->lock_x;
	memcpy(l->val, s->lock_val, sizeof l->val);
	memcpy(l->slope, s->lock_slope, sizeof l->slope);
}

/* Whether the lock taken at an event continues the one before it (the same
 * pieces: equal slopes, values continuous); if so, the earlier one is put
 * back, so that the right-hand side CVODE integrates stays the same. */
int sim_lock_restore_same(struct ts_sim *s, const struct lock_state *l)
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

void sim_km(char *buf, size_t n, double x)
{
	snprintf(buf, n, "%.3f km", x / 1000);
}

/* ---- forces ---- */

static double davis(const struct ts_davis *d, double v)
{
	return d->a_N + (d->b_Ns_per_m + d->c_Ns2_per_m2 * v) * v;
}

double sim_available(const struct ts_sim *s, double v)
{
	struct ts_effort ef;
	ts_phys_effort(s->su->train, &s->su->o.phys, v, &ef);
	return ef.available_N;
}

/* Resistance at head position @x and speed @v, split into its parts. */
double sim_resistance(struct ts_sim *s, double x, double v, struct fstate *f)
{
	double L = s->su->tk.train_length_m, aero, open;
	if (s->locked) {
		double d = x - s->lock_x;
		f->w_grad = s->lock_val[L_GRAD] + s->lock_slope[L_GRAD] * d;
		f->w_line = s->lock_val[L_LINE] + s->lock_slope[L_LINE] * d;
		aero = s->lock_val[L_AERO] + s->lock_slope[L_AERO] * d;
		open = s->lock_val[L_OPEN] + s->lock_slope[L_OPEN] * d;
	} else {
		f->w_grad = ts_profile_mean_hint(&s->su->tk.gradient, x, L, s->hint[L_GRAD]);
		f->w_line = ts_profile_mean_hint(&s->su->tk.line, x, L, s->hint[L_LINE]);
		aero = ts_profile_mean_hint(&s->su->tk.aero, x, L, s->hint[L_AERO]);
		open = ts_profile_mean_hint(&s->su->tk.open, x, L, s->hint[L_OPEN]);
	}
	double wt = davis(&s->su->d_mech, v) + open * davis(&s->su->d_wind, v) +
		    aero * davis(&s->su->d_aero, v);
	f->w_train = 1000.0 * wt / s->su->weight_N;
	f->W = wt + (f->w_grad + f->w_line) / 1000.0 * s->su->weight_N;
	return f->W;
}

void sim_forces(struct ts_sim *s, enum ts_regime reg, double x, double v, struct fstate *f)
{
	if (v < 0)
		v = 0;
	double W = sim_resistance(s, x, v, f);
	f->F = f->Fb = 0;
	switch ((int)reg) {
	case TS_REG_ACCEL:
		f->F = sim_available(s, v);
		f->a = (f->F - W) / s->su->meff_kg;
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
		double need = s->su->meff_kg * s->su->decel_mps2 - W;
		if (s->su->force_brake && (!s->su->cap_decel || need > s->su->brake_force_N)) {
			f->Fb = s->su->brake_force_N;
			f->a = -(s->su->brake_force_N + W) / s->su->meff_kg;
			break;
		}
		if (need >= 0)
			f->Fb = need;
		else
			f->F = -need;
		f->a = -s->su->decel_mps2;
		break;
	}
	case TS_REG_COAST:
		if (s->ebrake) {
			f->Fb = sim_ebrake_force(s, W, v);
			f->a = -(f->Fb + W) / s->su->meff_kg;
			break;
		}
		f->a = -W / s->su->meff_kg;
		break;
	case TS_REG_DWELL:
	default:
		f->a = reg == TS_REG_DWELL ? 0 : -W / s->su->meff_kg;
		break;
	}
}

/* Advice's brake: the electric brake at its limit at speed @v, never more
 * than service braking would ask against the resistance @W. */
double sim_ebrake_force(const struct ts_sim *s, double W, double v)
{
	double fe = sim_electric_brake(s, INFINITY, v);
	double need = s->su->force_brake ? s->su->brake_force_N : s->su->meff_kg * s->su->decel_mps2 - W;
	return fe < need ? fe : need > 0 ? need : 0;
}

/* Braking at that force from head position @x at speed @v, the train
 * comes down to @v_t at @x_t if its deceleration stays as it is there:
 * (v^2 - v_t^2) - 2 a_e (x_t - x), negative while it may still coast. */
double sim_ebrake_due(struct ts_sim *s, double x, double v, double x_t, double v_t)
{
	struct fstate f;
	double W = sim_resistance(s, x, v, &f);
	double a = (sim_ebrake_force(s, W, v) + W) / s->su->meff_kg;
	return v * v - v_t * v_t - 2 * a * (x_t - x);
}

double sim_electric_brake(const struct ts_sim *s, double Fb, double v)
{
	double fe = Fb < s->su->regen_force_N ? Fb : s->su->regen_force_N;
	if (v > 0 && s->su->regen_power_W / v < fe)
		fe = s->su->regen_power_W / v;
	return fe;
}

/* Below the stall speed after a start: the effort left over at the stall
 * speed at head position @x.  Where it is negative the train cannot pass
 * that speed: it creeps towards a balance at a few metres an hour, a stall
 * in all but name, and is reported as one. */
double sim_creep_margin(struct ts_sim *s, double x)
{
	struct fstate f;
	return sim_available(s, STALL_SPEED_MPS) - sim_resistance(s, x, STALL_SPEED_MPS, &f);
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

static void short_at(struct ts_sim *s, double x, double u, double *best, struct shortmax *m)
{
	struct fstate f;
	double W = sim_resistance(s, x, u, &f), F = sim_available(s, u);
	if (W - F > *best + 1e-9) {
		*best = W - F;
		m->u = u;
		m->W = W;
		m->F = F;
		m->w_grad = f.w_grad;
	}
}

double sim_short_max(struct ts_sim *s, double x, double v, struct shortmax *m)
{
	double vmin = s->su->o.min_speed_mps, best = -INFINITY;
	if (v < 0)
		v = 0;
	/* V first, so that a tie keeps V (the speed the rule names) */
	short_at(s, x, vmin, &best, m);
	short_at(s, x, v, &best, m);
	size_t lo = 0, hi = s->su->nkinks;
	while (lo < hi) { /* the first kink above v */
		size_t mid = lo + (hi - lo) / 2;
		if (s->su->kinks[mid] <= v)
			lo = mid + 1;
		else
			hi = mid;
	}
	for (size_t k = lo; k < s->su->nkinks && s->su->kinks[k] < vmin; k++)
		short_at(s, x, s->su->kinks[k], &best, m);
	return best;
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
double sim_start_resistance(struct ts_sim *s, double x, struct fstate *f)
{
	sim_resistance(s, x, 0, f);
	/* start_N is at least the running resistance at rest in the open air
	 * (ts_phys_start_resistance_N), which is the most it can be */
	return s->su->start_N + (f->w_grad + f->w_line) / 1000.0 * s->su->weight_N;
}
