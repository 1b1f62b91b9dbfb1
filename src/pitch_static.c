/* pitch_static.c - the closed-form statics of a vehicle body on its two
 * wheelsets (the seed's Assignment 2 without the integrator): static wheel
 * loads, the equilibrium under a constant force, and adhesion with load
 * transfer.  Below the physics: physics.c takes the adhesion factor from
 * here, and nothing here needs a solver (pitch.c integrates the body).
 *
 * Coordinates and forces as in pitch.c: q = (x, z, chi) from static
 * equilibrium, front wheelset at L1 ahead of the centre of mass, rear at
 * L2 behind, F the force at rail level through the rods at drawbar_height
 * h below it (+ traction, - braking), Kv the vertical and pitch rows of K:
 *   Kv = [k1 + k2,        k1 L1 - k2 L2    ]
 *        [k1 L1 - k2 L2,  k1 L1^2 + k2 L2^2]
 *
 * Static wheel loads (seed 7.4.3)
 *   Q1s = (m_w + m L2/(L1 + L2)) g,   Q2s = (m_w + m L1/(L1 + L2)) g
 *
 * Quasi-static (constant F, level track): the first row of pitch.c's K
 * gives 2 k_tr (x + h chi) = -F, so the rods carry R = F; the other two
 * become Kv (z, chi) = (0, F h): the couple F h rests on the springs
 * alone, whatever k_tr, and the moment balance of the wheel loads gives
 *   Q1 - Q1s = -F h / (L1 + L2),  Q2 - Q2s = +F h / (L1 + L2),
 * F h / (2L) for the seed's wheelbase 2L: traction unloads the front
 * wheelset, braking the rear; Q1 + Q2 stays the weight.
 *
 * The rods stretch by F / (2 k_tr) (rigid rods: not at all), so x =
 * -F/(2 k_tr) - h chi, and with P1 = -k1 (z + L1 chi), P2 = -k2 (z - L2 chi)
 * the loads are Q_i = Q_is + P_i.
 *
 * Adhesion with load transfer, quasi-static: both supports driven with equal
 * effort F/2, each carrying its static share r_i = Q_is / (Q1s + Q2s) of the
 * adhesive weight Q = g M_adh, its driven axles the share phi = M_adh / M
 * of its load and so of its transfer:
 *   front  F/2 <= mu (r1 Q - phi e F),   rear  F/2 <= mu (r2 Q + phi e F),
 *   e = h / (L1 + L2), so
 *   F_max = mu Q min( 2 r1 / (1 + 2 mu phi e), 2 r2 / (1 - 2 mu phi e) )
 * (the rear bound only while 2 mu phi e < 1); symmetric and all axles
 * driven: F_max = mu Q / (1 + mu h / L), L = (L1 + L2)/2. */
#include <math.h>
#include <string.h>

#include "internal.h"
#include "trainsim/pitch_static.h"

enum ts_status ts_pitch_need_suspension(const struct ts_suspension *s, struct ts_err *e)
{
	if (!s->present)
		return ts_err_set(e, TS_ERR_INPUT, "the vehicle has no suspension data");
	if (!(s->body_mass_kg > 0 && s->pitch_inertia_kgm2 > 0 && s->L1_m + s->L2_m > 0 &&
	      s->k1_N_per_m > 0 && s->k2_N_per_m > 0))
		return ts_err_set(e, TS_ERR_INPUT, "the suspension data are incomplete");
	return TS_OK;
}

/* ---- static equilibrium ---- */

void ts_pitch_static_loads(const struct ts_suspension *s, double g, double q[2])
{
	double L = s->L1_m + s->L2_m, m = s->body_mass_kg, mw = s->unsprung_mass_kg;
	q[0] = (mw + m * s->L2_m / L) * g;
	q[1] = (mw + m * s->L1_m / L) * g;
}

enum ts_status ts_pitch_static(const struct ts_suspension *s, double g, double F,
			       struct ts_pitch_state *out, struct ts_err *e)
{
	memset(out, 0, sizeof *out);
	enum ts_status st = ts_pitch_need_suspension(s, e);
	if (st)
		return st;
	/* the springs carry the couple F h: Kv (z, chi) = (0, F h) */
	double h = s->drawbar_height_m;
	double a = s->k1_N_per_m + s->k2_N_per_m;
	double b = s->k1_N_per_m * s->L1_m - s->k2_N_per_m * s->L2_m;
	double d = s->k1_N_per_m * s->L1_m * s->L1_m + s->k2_N_per_m * s->L2_m * s->L2_m;
	double det = a * d - b * b;
	out->z_m = -b * F * h / det;
	out->chi_rad = a * F * h / det;
	/* the rods stretch by F / (2 k_tr) (rigid: not at all) */
	double stretch = s->traction_rod_stiffness_N_per_m > 0
				 ? F / (2 * s->traction_rod_stiffness_N_per_m) : 0;
	out->x_m = -stretch - h * out->chi_rad;
	out->rod_force_N = F;
	double qs[2];
	ts_pitch_static_loads(s, g, qs);
	double p1 = -s->k1_N_per_m * (out->z_m + s->L1_m * out->chi_rad);
	double p2 = -s->k2_N_per_m * (out->z_m - s->L2_m * out->chi_rad);
	out->q1_N = qs[0] + p1;
	out->q2_N = qs[1] + p2;
	out->transfer_N = (p2 - p1) / 2;
	return TS_OK;
}

/* ---- adhesion with load transfer ---- */

/* the static shares r1, r2 of the wheel loads and the lever e = h/(L1 + L2) */
static void shares(const struct ts_suspension *s, double *r1, double *r2, double *lever)
{
	double q[2];
	ts_pitch_static_loads(s, 1, q);
	*r1 = q[0] / (q[0] + q[1]);
	*r2 = q[1] / (q[0] + q[1]);
	*lever = s->drawbar_height_m / (s->L1_m + s->L2_m);
}

double ts_pitch_adhesion_factor(const struct ts_suspension *s, double phi, double mu)
{
	if (!s->present || !(mu > 0) || isinf(mu))
		return 1;
	double r1, r2, lev;
	shares(s, &r1, &r2, &lev);
	double k = 2 * mu * phi * lev;
	double f = 2 * r1 / (1 + k);
	if (k < 1 && 2 * r2 / (1 - k) < f)
		f = 2 * r2 / (1 - k);
	return f;
}

double ts_pitch_adhesion_required(const struct ts_suspension *s, double phi, double Q, double F)
{
	double r1, r2, lev;
	shares(s, &r1, &r2, &lev);
	double front = r1 * Q - phi * lev * F, rear = r2 * Q + phi * lev * F;
	if (!(front > 0) || !(rear > 0))
		return INFINITY;
	double a = F / 2 / front, b = F / 2 / rear;
	return a > b ? a : b;
}

enum ts_status ts_pitch_check_load_transfer(const struct ts_train *t, struct ts_err *e)
{
	for (size_t i = 0; i < t->ngroups; i++)
		if (t->groups[i].v->has_traction && t->groups[i].v->suspension.present)
			return TS_OK;
	return ts_err_set(e, TS_ERR_INPUT,
			  "--load-transfer: no traction unit of train '%s' has a suspension block "
			  "(body_mass, pitch_inertia, unsprung_mass, front, rear, drawbar_height)",
			  t->spec);
}
