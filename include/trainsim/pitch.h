/* pitch.h - the seed's three-degree-of-freedom body with traction
 * (Assignment 2): longitudinal x, vertical z and pitch chi of a vehicle body
 * on its suspension and traction rods, under the tractive and braking force
 * of a run; the wheel-load transfer between its two wheelsets, and the
 * adhesion limit of the most unloaded one (`run --load-transfer`; the
 * closed-form statics, which need no solver, in pitch_static.h). */
#ifndef TRAINSIM_PITCH_H
#define TRAINSIM_PITCH_H

#include <stddef.h>

#include "trainsim/dynamics.h"
#include "trainsim/output.h"
#include "trainsim/physics.h"
#include "trainsim/pitch_static.h"
#include "trainsim/sim.h"
#include "trainsim/stock.h"

/*
 * Conventions (derivation in src/pitch.c and docs/FORMATS.md): q = (x, z,
 * chi) measured from static equilibrium in a frame moving with the
 * wheelsets; x forward (body relative to its wheelsets), z up, chi nose up;
 * front wheelset at L1 ahead of the centre of mass (body displacement there
 * z + chi L1), rear at L2 behind (z - chi L2).  The seed's figure measures
 * chi the other way round (z - chi L at its wheelset 1): its chi is minus
 * ours.  F is the force at rail level the wheelsets pass to the body
 * through the rods at drawbar_height h below the centre of mass: + traction
 * (forward), - braking.  Quasi-statically the front wheelset loses and the
 * rear gains F h / (L1 + L2).
 */

/**
 * The matrices of M q'' + C q' + K q = f(t) for suspension @s, which must
 * give a traction_rod_stiffness (k_tr of each of the two rods):
 *   M = diag(m, m, J)
 *   K = [2 k_tr, 0, 2 k_tr h; 0, k1 + k2, k1 L1 - k2 L2;
 *        2 k_tr h, k1 L1 - k2 L2, k1 L1^2 + k2 L2^2 + 2 k_tr h^2]
 *   C = the same with c1, c2 (the rods undamped)
 * (f = (-F, vertical track terms, pitch track terms): see src/pitch.c).
 */
enum ts_status ts_pitch_matrices(const struct ts_suspension *s, double M[3][3], double C[3][3],
				 double K[3][3], struct ts_err *e);

/** One undamped mode of the body with its rods. */
struct ts_pitch_mode {
	const char *name;     /* "longitudinal", "bounce" or "pitch": its largest
				 mass-weighted part (m x^2, m z^2, J chi^2) */
	double f_hz;
	double shape[3];      /* x (m), z (m), chi (rad), scaled so the largest of
				 |x|, |z|, |chi L| is 1 (L = (L1 + L2)/2), that one + */
};

/**
 * The undamped modes of @s, lowest first: three (K phi = w^2 M phi) with
 * a traction_rod_stiffness, two with rigid rods (x = -h chi, pitch inertia
 * J + m h^2; shape[0] = -h shape[2]).  *@n receives 3 or 2.
 */
enum ts_status ts_pitch_modes(const struct ts_suspension *s, struct ts_pitch_mode out[3],
			      size_t *n, struct ts_err *e);

/**
 * One piece of a force history, [t0, t1]: the front wheelset's position
 * (m) and speed (m/s) at both ends, joined by a cubic in time (so the
 * acceleration is linear), and the force through the rods at both ends,
 * linear in time.  Pieces follow each other (t1 of one is t0 of the next);
 * a jump of the force is a new piece.
 */
struct ts_pitch_segment {
	double t0_s, t1_s;
	double s0_m, s1_m, v0_mps, v1_mps;
	double f0_N, f1_N;
};

/** A force history; init with ts_pitch_history_init, release with
 * ts_pitch_history_release. */
struct ts_pitch_history {
	size_t n, cap;
	struct ts_pitch_segment *seg;
};
void ts_pitch_history_init(struct ts_pitch_history *h);
void ts_pitch_history_release(struct ts_pitch_history *h);
/** Append a piece (copied); TS_ERR_NOMEM or TS_ERR_INPUT (t1 < t0, not after the last). */
enum ts_status ts_pitch_history_add(struct ts_pitch_history *h, const struct ts_pitch_segment *sg,
				    struct ts_err *e);

/**
 * The force on vehicle group @group of @train over run @r (recorded with
 * record on; @o the run's model options) into @h: the group's share of the
 * effort (its own available effort over the train's, at each speed) less
 * its share of the braking force (its braking force over the train's when
 * every vehicle states one, else its share of the mass); one vehicle of the
 * group.  Each course step keeps the regime it starts in.
 */
enum ts_status ts_pitch_history_from_run(const struct ts_train *train, size_t group,
					 const struct ts_phys_opts *o, const struct ts_sim_result *r,
					 struct ts_pitch_history *h, struct ts_err *e);

/** An extreme of a response and where it happened. */
struct ts_pitch_extreme {
	int found;
	double value;             /* chi (rad), transfer or wheel load (N) */
	int wheelset;             /* wheel loads: 1 front, 2 rear */
	double t_s, s_m, v_mps, force_N;
};

enum { TS_PITCH_ALL, TS_PITCH_TRACTION, TS_PITCH_BRAKING };

/** Extremes over a phase.  An instant belongs to traction when F > 0, to
 * braking when F < 0; at F = 0 to the last of the two before it (the body
 * still swinging), and only to TS_PITCH_ALL before any force. */
struct ts_pitch_phase {
	struct ts_pitch_extreme pitch;     /* largest |chi| (signed value) */
	struct ts_pitch_extreme transfer;  /* largest |transfer| (signed value) */
	struct ts_pitch_extreme min_load, max_load;
	double max_force_N;                /* largest |F| (signed value) */
	double quasi_static_transfer_N;    /* max_force_N h / (L1 + L2) */
};

struct ts_pitch_result {
	int rigid_rods;                    /* no traction_rod_stiffness: 2-DOF */
	double q_static_N[2];
	struct ts_pitch_phase phase[3];    /* TS_PITCH_ALL, _TRACTION, _BRAKING */
	struct ts_pitch_state final;       /* at the end of the history */
	double final_acc_z_mps2;           /* z'' there (Q1 + Q2 = weight - m z'' on level track) */
	long steps, roots;
};

/**
 * Integrate the body of @s (3-DOF, or 2-DOF with rigid rods) with SUNDIALS
 * CVODE over history @h, from rest in static equilibrium at its start
 * (a force there is a step), the wheelsets on track profile @p (NULL: level;
 * the rear wheelset L1 + L2 behind the front), relative tolerance @rtol
 * (0: 1e-8).  Extremes are the zeros of the time derivatives of chi, the
 * transfer and the wheel loads, located on CVODE's interpolant of each
 * step, and the values at every step and at both ends of every piece.
 * @trace (may be NULL) receives CSV rows t, s, F, x, z, chi, Q1, Q2 at the
 * pieces' ends.
 */
enum ts_status ts_pitch_respond(const struct ts_suspension *s, double g,
				const struct ts_pitch_history *h, const struct ts_track_profile *p,
				double rtol, struct ts_pitch_result *out, struct ts_buf *trace,
				struct ts_err *e);

/** The group of @train to follow: the one with id @id (NULL: the first
 * with a suspension block).  TS_ERR_INPUT, with a message naming the
 * vehicle or the train, when there is none or it has no suspension. */
enum ts_status ts_pitch_pick(const struct ts_train *train, const char *id, size_t *group,
			     struct ts_err *e);

#endif
