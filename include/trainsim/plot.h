/* plot.h - pictures of results: the run profile (speed, ceiling, gradients,
 * curves, energy over position), the time-distance graph of a timetable and
 * the tractive-effort diagram, as SVG, PNG or PDF chosen by the file name. */
#ifndef TRAINSIM_PLOT_H
#define TRAINSIM_PLOT_H

#include <stddef.h>

#include "trainsim/opt.h"
#include "trainsim/output.h"
#include "trainsim/physics.h"
#include "trainsim/route.h"
#include "trainsim/sim.h"
#include "trainsim/status.h"
#include "trainsim/timetable.h"

/** Picture formats, chosen by the file name's extension (any case). */
enum ts_plot_format { TS_PLOT_UNKNOWN = -1, TS_PLOT_SVG, TS_PLOT_PNG, TS_PLOT_PDF };

/** The format of a file named @path: TS_PLOT_UNKNOWN unless it ends in
 * .svg, .png or .pdf. */
enum ts_plot_format ts_plot_format_of(const char *path);

/* Picture sizes: pixels in PNG, the same number of px (SVG) or pt (PDF). */
#define TS_PLOT_PROFILE_W_PX 1200
#define TS_PLOT_PROFILE_H_PX 900
#define TS_PLOT_TIMETABLE_W_PX 1200
#define TS_PLOT_TIMETABLE_H_PX 900
#define TS_PLOT_EFFORT_W_PX 1200
#define TS_PLOT_EFFORT_H_PX 800

/* Data colours (0xRRGGBB), none of them a grey: a colour is drawn only
 * inside its panel's data area (curve and legend), while everything outside
 * (text, frames, ticks) is black or grey, so a test can find each curve. */
#define TS_PLOT_RGB_ACCEL 0xd62728     /* profile: speed while accelerating */
#define TS_PLOT_RGB_HOLD 0x1f5fbf      /* profile: speed held at the ceiling */
#define TS_PLOT_RGB_COAST 0x2ca02c     /* profile: coasting */
#define TS_PLOT_RGB_BRAKE 0xff8c0a     /* profile: braking */
#define TS_PLOT_RGB_CEILING 0x37474f   /* profile: the speed ceiling */
#define TS_PLOT_RGB_ENERGY 0x7b3fa0    /* profile: cumulative input energy */
/* profile: the advice strip, each action in the colour of the regime it
 * asks for (so the strip and the speed under it read alike) */
#define TS_PLOT_RGB_ADVICE_POWER TS_PLOT_RGB_ACCEL
#define TS_PLOT_RGB_ADVICE_HOLD TS_PLOT_RGB_HOLD
#define TS_PLOT_RGB_ADVICE_COAST TS_PLOT_RGB_COAST
#define TS_PLOT_RGB_ADVICE_BRAKE TS_PLOT_RGB_BRAKE
#define TS_PLOT_RGB_SCHEDULE 0x283593  /* timetable: scheduled times */
#define TS_PLOT_RGB_MINIMUM 0xd62728   /* timetable: the minimum-time run */
#define TS_PLOT_RGB_ECO 0x2ca02c       /* timetable: the eco run */
#define TS_PLOT_RGB_INFEASIBLE 0xff8c0a /* timetable: an infeasible section's schedule */
#define TS_PLOT_RGB_LATE 0x8e24aa      /* timetable: late arrivals and passes, the delay bars */
#define TS_PLOT_RGB_BLOCKING 0x1f77b4  /* timetable: the blocking-time stairs (at
					  TS_PLOT_BAND_ALPHA over white) */
#define TS_PLOT_RGB_AVAILABLE 0xd62728 /* effort: the available effort */
#define TS_PLOT_RGB_RESISTANCE 0x1f5fbf /* effort: total resistance curves */

/** A data area in px from the picture's top-left corner, and the data its
 * edges stand for: xmin at x0_px, xmax at x1_px; ymin at the bottom y1_px
 * and ymax at the top y0_px, or with y_down ymin at the top (the
 * timetable's distance). */
struct ts_plot_area {
	double x0_px, y0_px, x1_px, y1_px;
	double xmin, xmax, ymin, ymax;
	int y_down;
};

/**
 * Where a picture put things: its size and the data area of each panel
 * (profile: 0 speed, 1 gradients, 2 curves, 3 energy, and with advice 4
 * the advice strip; timetable: 0 the graph, 1 the delay strip; effort
 * diagram: 0 the graph).
 */
struct ts_plot_layout {
	int width_px, height_px;
	size_t nareas;
	struct ts_plot_area area[5];
};

/*
 * Every ts_plot_* call writes the picture to @path in the format its name
 * gives: drawn in memory, then written by ts_write_file (output.h) with
 * its rules: a regular file or a new name replaced atomically, a symlink
 * written through, a FIFO or character device written directly, a
 * directory refused; a failure leaves no file behind (and an older file
 * of that name intact).  @tmps (may be NULL) notes the temporary file
 * while it exists, for a signal handler.  The same input gives the same
 * bytes (no dates in PDF metadata).  @layout may be NULL.  An unknown
 * extension is TS_ERR_INPUT; a file that cannot be written TS_ERR_IO,
 * "PATH: cannot write: REASON".
 */

/**
 * The run profile of @res (a run with its driving course recorded) of
 * @train over @route: speed over position coloured by regime with the
 * speed ceiling the run used (@res's ceiling: limits under the whole
 * train and the train's maximum), stops; below it the gradients, the
 * curves and the cumulative input energy.  A result with no course or no
 * ceiling is TS_ERR_INPUT.  All arguments are borrowed.
 */
enum ts_status ts_plot_profile(const char *path, const struct ts_route *route,
			       const struct ts_train *train, const struct ts_sim_result *res,
			       struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			       struct ts_err *e);

/** A stretch of the route to mark, from_m to to_m (positions along the
 * route), and what it is (borrowed; equal labels share a colour). */
struct ts_plot_band {
	double from_m, to_m;
	const char *label;
};

/* Band colours, in order of each label's first appearance, drawn with
 * opacity TS_PLOT_BAND_ALPHA over the white of the speed panel (so a band
 * over white is 255 - alpha (255 - c) in each channel). */
#define TS_PLOT_MAX_BAND_LABELS 6
#define TS_PLOT_BAND_ALPHA 0.25
#define TS_PLOT_RGB_BANDS {0x17becf, 0xe377c2, 0xbcbd22, 0x1a9850, 0xfdae61, 0x762a83}

/**
 * The run profile as ts_plot_profile, with @nbands stretches (@bands, e.g.
 * the resonance stretches of ts_dyn_stretches) drawn as translucent bands
 * under the speed curve, one colour and one legend entry per label (at
 * most TS_PLOT_MAX_BAND_LABELS labels; TS_ERR_INPUT beyond).  With no
 * bands the picture is ts_plot_profile's, byte for byte.
 */
enum ts_status ts_plot_profile_bands(const char *path, const struct ts_route *route,
				     const struct ts_train *train, const struct ts_sim_result *res,
				     const struct ts_plot_band *bands, size_t nbands,
				     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				     struct ts_err *e);

/**
 * The run profile as ts_plot_profile_bands, for a run driven by driver
 * advice: the @nadvice stretches @advice (positions along the route;
 * borrowed) drawn as a strip under the speed panel, each in the colour of
 * its action (TS_PLOT_RGB_ADVICE_*), with a legend row "advice" in the
 * speed panel; the strip is the layout's area 4.  A stretch without finite
 * ends in order or without a known action is TS_ERR_INPUT.  With no advice
 * the picture is ts_plot_profile_bands's, byte for byte.
 */
enum ts_status ts_plot_profile_advice(const char *path, const struct ts_route *route,
				      const struct ts_train *train, const struct ts_sim_result *res,
				      const struct ts_plot_band *bands, size_t nbands,
				      const struct ts_advice *advice, size_t nadvice,
				      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				      struct ts_err *e);

/**
 * The time-distance graph of timetable @tt (bound to @route, the route it
 * runs: ts_timetable_route) as checked by ts_timetable_check into @chk
 * (with record, and with eco also record_fastest): distance down the side,
 * time across; a line for each stop served and, lighter and dotted, each
 * of @route's passes ("NAME (pass)"), each named with its chainage; the
 * scheduled times and the passing times (the schedule straight between
 * them), the minimum-time run (@chk->fastest with eco, else @chk->driven)
 * and with eco the driven (eco) run @chk->driven, both leaving each stop
 * at the check's clock departures (on time, or after the stop's least
 * dwell when late).  An infeasible section (scheduled_s < eco.minimum_s)
 * has its scheduled line in TS_PLOT_RGB_INFEASIBLE with the seconds it
 * lacks ("-11.8 s"); a late arrival (late_s of at least 0.05 s, late to
 * the tenth as the text table shows it) a circle in
 * TS_PLOT_RGB_LATE where the driven run arrives with its delay ("+5.6 s
 * late"), and the same where it passes late (@chk->passes[k].late_s); a
 * legend entry for each kind that occurs.  Under the graph, on its time
 * axis, the delay strip: the driven run's late_s at each arrival and each
 * timed pass as bars in TS_PLOT_RGB_LATE over a zero line, or with nothing
 * late the words "on time at every stop".  With @chk->blocking (nblocks >
 * 0) the blocking-time stairs under the runs: each block section's
 * blocking time a box across its time (start_s to end_s) and down its
 * length (from_m to to_m) in TS_PLOT_RGB_BLOCKING at TS_PLOT_BAND_ALPHA,
 * lightly outlined, a block not cleared from its start to the graph's
 * right edge with a dashed outline and no end; a tick at each of their
 * signals inside the graph's right edge, a legend entry "blocking time
 * (block sections)" (and "block not cleared" when one is not); the axes
 * then hold the stairs.  A check of another timetable or route (its passes
 * not @route's) or runs not recorded are TS_ERR_INPUT.  All arguments are borrowed.
 */
enum ts_status ts_plot_timetable(const char *path, const struct ts_timetable *tt,
				 const struct ts_route *route, const struct ts_train *train,
				 const struct ts_tt_check *chk, struct ts_plot_layout *layout,
				 struct ts_tmp_table *tmps, struct ts_err *e);

/**
 * The tractive-effort diagram of @train from @from_mps to @to_mps: the
 * tractive-effort, power and adhesion limits and the available effort
 * (ts_phys_effort), the total resistance on straight track on each of the
 * @ngradients gradients (at most 16), and the balancing speeds where the
 * available effort meets each resistance curve.
 */
enum ts_status ts_plot_effort(const char *path, const struct ts_train *train,
			      const struct ts_phys_opts *o, double from_mps, double to_mps,
			      const double *gradients_permille, size_t ngradients,
			      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			      struct ts_err *e);

/**
 * Free the font and surface caches that cairo and fontconfig keep for the
 * whole process, so that a leak checker sees nothing left at exit.  Call
 * it once when the program has finished drawing, never while another
 * thread draws with cairo; a later picture sets the caches up again.
 */
void ts_plot_cleanup(void);

/* ---- load and gradient tables ---- */

#define TS_PLOT_TABLE_W_PX 1200
#define TS_PLOT_TABLE_H_PX 800
/** The most speeds (curves) a load-table picture draws. */
#define TS_PLOT_TABLE_MAX_CURVES 16
/* One colour per curve in order (solid, then the same dashed from the
 * ninth); a start-limited stretch is a broad band of TS_PLOT_RGB_START
 * under its curve. */
#define TS_PLOT_RGB_TABLE {0x1f5fbf, 0xd62728, 0x2ca02c, 0x7b3fa0, 0x8c564b, 0xe377c2, \
			   0x17a3b8, 0xff7f0e}
#define TS_PLOT_RGB_START 0xffd92f
/** The cells span the graph across with this share of their range as a
 * margin either side (one gradient or speed alone: 1 either side). */
#define TS_PLOT_TABLE_MARGIN 0.04

/**
 * The load table @t as a picture: the maximum trailing mass (t, and fully
 * loaded wagons on the right) against the gradient, one curve through the
 * cells of each speed (at most TS_PLOT_TABLE_MAX_CURVES, else
 * TS_ERR_INPUT), a marker at every cell; the cells limited by starting
 * from rest (limited_by TS_BIND_START) drawn as start-limited stretches
 * (from half-way to the previous gradient to half-way to the next); a
 * cross on the zero line where the locomotives alone cannot hold the speed.
 */
enum ts_status ts_plot_maxload_table(const char *path, const struct ts_maxload_table *t,
				     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				     struct ts_err *e);

/** The gradient table @t as a picture: the steepest gradient against the
 * speed, marked as ts_plot_maxload_table marks its cells. */
enum ts_status ts_plot_maxgrade_table(const char *path, const struct ts_maxgrade_table *t,
				      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				      struct ts_err *e);

#endif
