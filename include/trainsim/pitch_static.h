/* pitch_static.h - the closed-form statics of the body on its wheelsets
 * (pitch_static.c): static wheel loads, the equilibrium under a constant
 * force, and the adhesion limit of the most unloaded wheelset; no solver. */
#ifndef TRAINSIM_PITCH_STATIC_H
#define TRAINSIM_PITCH_STATIC_H

#include "trainsim/status.h"
#include "trainsim/stock.h"

/* Conventions as in pitch.h: q = (x, z, chi) from static equilibrium, x
 * forward, z up, chi nose up; front wheelset L1 ahead of the centre of
 * mass, rear L2 behind; F the force at rail level through the rods at
 * drawbar_height h below the centre of mass, + traction, - braking. */

/** A state of the body and what it puts on the rails. */
struct ts_pitch_state {
	double x_m, z_m, chi_rad;
	double rod_force_N;       /* both rods together, + pushing the body forward */
	double q1_N, q2_N;        /* front and rear wheel loads */
	double transfer_N;        /* ((Q2 - Q2s) - (Q1 - Q1s)) / 2: + from front to rear */
};

/** Static wheel loads (seed 7.4.3): (m_w + m L2/(L1+L2)) g, (m_w + m L1/(L1+L2)) g. */
void ts_pitch_static_loads(const struct ts_suspension *s, double g, double q_N[2]);

/** The equilibrium under a constant force @force_N on level track. */
enum ts_status ts_pitch_static(const struct ts_suspension *s, double g, double force_N,
			       struct ts_pitch_state *out, struct ts_err *e);

/**
 * Adhesion with load transfer: the factor on mu Q of a traction unit with
 * suspension @s whose driven axles carry a share @phi (M_adh / M) of each
 * support's load, both supports driven with equal effort, quasi-static:
 *   F_max = mu Q min(2 r1 / (1 + 2 mu phi e), 2 r2 / (1 - 2 mu phi e)),
 * e = h / (L1 + L2), r1, r2 the static shares of the wheel loads (the rear
 * term only while 2 mu phi e < 1); symmetric: 1 / (1 + mu h / L).  1 for an
 * infinite mu (no adhesion limit).
 */
double ts_pitch_adhesion_factor(const struct ts_suspension *s, double phi, double mu);

/** The adhesion coefficient the most unloaded support needs to transmit
 * @force_N (> 0) with adhesive weight @adhesive_weight_N (INFINITY when a
 * support would be lifted off). */
double ts_pitch_adhesion_required(const struct ts_suspension *s, double phi,
				  double adhesive_weight_N, double force_N);

/** With load transfer on, every traction unit with a suspension block has
 * its adhesion reduced; TS_ERR_INPUT naming the train when none has one. */
enum ts_status ts_pitch_check_load_transfer(const struct ts_train *train, struct ts_err *e);

#endif
