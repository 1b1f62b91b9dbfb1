/* plot_effort.c - the tractive-effort diagram: the effort limits and the
 * available effort over speed, the resistance on each gradient, and the
 * balancing speeds where they meet. */
#include <math.h>
#include <stdio.h>

#include "internal.h"
#include "plot_kit.h"

/* the limits dashed over the available effort, not searched for by the tests */
#define RGB_TRACTIVE 0x8c564b
#define RGB_POWER 0x9467bd
#define RGB_ADHESION 0x17a3b8

/* Layout in px from the top-left corner: one graph */
#define LEFT_PX 84              /* the graph's left edge: tick labels and title left of it */
#define RIGHT_MARGIN_PX 30
#define TOP_PX 72               /* room above for the title */
#define BOTTOM_PX 720           /* room below for the tick labels and the axis title */
#define YLABEL_DX_PX 56         /* the upright axis title left of the graph */
#define SPEED_TICKS 12          /* about this many ticks across ... */
#define EFFORT_TICKS 8          /* ... and up */
/* the scale: the effort with headroom, the resistance up to twice the
 * effort (cut off above), 10 kN with neither; a path's points kept within
 * this many times the top (far above is as good as the top) */
#define HEADROOM 1.1
#define RESISTANCE_CUT 2
#define EFFORT_NONE_KN 10
#define PATH_LIMIT 4
#define AVAILABLE_LINE_PX 3.4
#define LIMIT_LINE_PX 1.8       /* the limits, dashed over the available effort */
#define RESISTANCE_LINE_PX 1.8
/* a resistance curve's gradient at its end in the graph, clear of the top
 * and of the labels placed before it */
#define GRADIENT_LABEL_DY_PX 5  /* the label's baseline above the curve's end */
#define GRADIENT_LABEL_TOP_PX 14 /* the baseline at least this far below the top */
#define GRADIENT_LABEL_GAP_PX 15 /* the least height between two labels */
#define GRADIENT_LABEL_EDGE_PX 6 /* the label's right end from the graph's */
/* balancing speeds: a circle on the available effort and the speed */
#define BALANCE_MARKER_PX 5     /* the circle's radius */
#define BALANCE_LINE_PX 1.6
#define BALANCE_LABEL_DX_PX 8   /* the speed right of the circle's centre ... */
#define BALANCE_LABEL_DY_PX 6   /* ... and its baseline above it */
#define BISECTIONS 60           /* halvings of a sample step to a balancing speed */
#define MAX_GRADIENTS 16        /* the most resistance curves (plot.h) */

#define EFFORT_SAMPLES 600      /* steps across the speed range, each curve drawn through them */

struct effort_ctx {
	const struct ts_train *t;
	const struct ts_phys_opts *o;
	double from_mps, to_mps;
	const double *g;
	size_t ng;
};

static double surplus(const struct effort_ctx *c, double v, double g)
{
	struct ts_forces f;
	ts_phys_forces(c->t, c->o, v, g, INFINITY, &f);
	return f.effort.available_N - f.resistance_N;
}

/* The effort limits drawn, and the available effort under them. */
enum effort_limit { LIM_TRACTIVE, LIM_POWER, LIM_MOTOR, LIM_ADHESION, LIM_AVAILABLE };

static double effort_of(const struct ts_effort *f, enum effort_limit which)
{
	switch (which) {
	case LIM_TRACTIVE:
		return f->tractive_N;
	case LIM_POWER:
		return f->power_N;
	case LIM_MOTOR:
		return f->motor_N;
	case LIM_ADHESION:
		return f->adhesion_N;
	case LIM_AVAILABLE:
		break;
	}
	return f->available_N;
}

static void effort_curve(cairo_t *cr, const struct ts_pk_axes *a, const struct effort_ctx *c,
			 enum effort_limit which)
{
	int open = 0;
	for (int k = 0; k <= EFFORT_SAMPLES; k++) {
		double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
		struct ts_effort f;
		ts_phys_effort(c->t, c->o, v, &f);
		double y = effort_of(&f, which) / 1000;
		if (!isfinite(y)) {
			open = 0;
			continue;
		}
		/* keep the path finite: far above the box is as good as the top */
		y = fmin(y, a->ymax * PATH_LIMIT);
		if (open)
			cairo_line_to(cr, ts_pk_ax_x(a, ts_kmh(v)), ts_pk_ax_y(a, y));
		else
			cairo_move_to(cr, ts_pk_ax_x(a, ts_kmh(v)), ts_pk_ax_y(a, y));
		open = 1;
	}
	cairo_stroke(cr);
}

static void effort_title(cairo_t *cr, const struct ts_train *t, double left, double right)
{
	char head[600], sub[256];
	snprintf(head, sizeof head, "Tractive-effort diagram: %s", t->spec);
	snprintf(sub, sizeof sub, "%.1f t, %.1f m, %zu traction unit%s, adhesive mass %.1f t; "
				  "resistance on straight track",
		 t->mass_kg / 1000, t->length_m, t->traction_units,
		 t->traction_units == 1 ? "" : "s", t->adhesive_mass_kg / 1000);
	ts_pk_title(cr, left, right - left, head, sub);
}

/* The top of the force axis (kN): the highest effort and resistance over
 * the speeds drawn, with headroom. */
static double effort_top(const struct effort_ctx *c)
{
	double fmax_kN = 0, rmax_kN = 0;
	for (int k = 0; k <= EFFORT_SAMPLES; k++) {
		double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
		struct ts_effort f;
		ts_phys_effort(c->t, c->o, v, &f);
		double cand[3] = {f.available_N, f.motor_N, f.adhesion_N};
		for (int i = 0; i < 3; i++)
			if (isfinite(cand[i]) && cand[i] / 1000 > fmax_kN)
				fmax_kN = cand[i] / 1000;
		for (size_t i = 0; i < c->ng; i++) {
			struct ts_forces fr;
			ts_phys_forces(c->t, c->o, v, c->g[i], INFINITY, &fr);
			if (fr.resistance_N / 1000 > rmax_kN)
				rmax_kN = fr.resistance_N / 1000;
		}
	}
	/* the effort sets the scale; resistance above twice the effort is cut off */
	double top = fmax(fmax_kN, fmin(rmax_kN, RESISTANCE_CUT * fmax_kN)) * HEADROOM;
	if (!(top > 0))
		top = EFFORT_NONE_KN;
	return top;
}

/* The resistance curves, then each labelled with its gradient where it
 * leaves the box (unless that would cover a label already placed). */
static void resistance_curves(cairo_t *cr, const struct ts_pk_axes *a, const struct effort_ctx *c)
{
	double end_x[MAX_GRADIENTS], end_y[MAX_GRADIENTS];
	for (size_t i = 0; i < c->ng; i++) {
		ts_pk_rgb(cr, TS_PLOT_RGB_RESISTANCE);
		cairo_set_line_width(cr, RESISTANCE_LINE_PX);
		end_x[i] = -1;
		end_y[i] = 0;
		for (int k = 0; k <= EFFORT_SAMPLES; k++) {
			double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
			struct ts_forces f;
			ts_phys_forces(c->t, c->o, v, c->g[i], INFINITY, &f);
			double y = fmax(fmin(f.resistance_N / 1000, a->ymax * PATH_LIMIT),
					a->ymin - a->ymax * PATH_LIMIT);
			double px = ts_pk_ax_x(a, ts_kmh(v)), py = ts_pk_ax_y(a, y);
			if (k == 0)
				cairo_move_to(cr, px, py);
			else
				cairo_line_to(cr, px, py);
			if (y <= a->ymax && y >= a->ymin) {
				end_x[i] = px;
				end_y[i] = py;
			}
		}
		cairo_stroke(cr);
	}
	double label_y[MAX_GRADIENTS];
	size_t nlabels = 0;
	ts_pk_font(cr, PK_FONT_LABEL_PX, 1);
	for (size_t i = 0; i < c->ng; i++) {
		if (end_x[i] < 0)
			continue;
		double ly = fmax(end_y[i] - GRADIENT_LABEL_DY_PX, a->y0 + GRADIENT_LABEL_TOP_PX);
		int clash = 0;
		for (size_t j = 0; j < nlabels; j++)
			clash |= fabs(label_y[j] - ly) < GRADIENT_LABEL_GAP_PX;
		if (clash)
			continue;
		label_y[nlabels++] = ly;
		char buf[48];
		snprintf(buf, sizeof buf, "%g " PK_PERMILLE, c->g[i]);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text_boxed(cr, fmin(end_x[i], a->x1 - GRADIENT_LABEL_EDGE_PX), ly, 1, 1, buf);
	}
}

/* The available effort, and the limits dashed over it (the one that
 * governs shows on the red line). */
static void effort_curves(cairo_t *cr, const struct ts_pk_axes *a, const struct effort_ctx *c)
{
	ts_pk_rgb(cr, TS_PLOT_RGB_AVAILABLE);
	cairo_set_line_width(cr, AVAILABLE_LINE_PX);
	effort_curve(cr, a, c, LIM_AVAILABLE);
	static const struct {
		enum effort_limit which;
		unsigned colour;
	} limits[] = {
		{LIM_TRACTIVE, RGB_TRACTIVE}, {LIM_POWER, RGB_POWER}, {LIM_ADHESION, RGB_ADHESION}};
	for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
		ts_pk_rgb(cr, limits[i].colour);
		cairo_set_line_width(cr, LIMIT_LINE_PX);
		cairo_set_dash(cr, ts_pk_dash, 2, 0);
		effort_curve(cr, a, c, limits[i].which);
		cairo_set_dash(cr, NULL, 0, 0);
	}
}

/* The balancing speeds: where the available effort falls below the
 * resistance on each gradient, found by bisection between samples. */
static void balancing_speeds(cairo_t *cr, const struct ts_pk_axes *a, const struct effort_ctx *c)
{
	for (size_t i = 0; i < c->ng; i++) {
		double vp = c->from_mps, sp = surplus(c, vp, c->g[i]);
		for (int k = 1; k <= EFFORT_SAMPLES; k++) {
			double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
			double s = surplus(c, v, c->g[i]);
			if (sp >= 0 && s < 0) {
				double lo = vp, hi = v;
				for (int it = 0; it < BISECTIONS; it++) {
					double m = (lo + hi) / 2;
					if (surplus(c, m, c->g[i]) >= 0)
						lo = m;
					else
						hi = m;
				}
				struct ts_forces f;
				ts_phys_forces(c->t, c->o, lo, c->g[i], INFINITY, &f);
				double x = ts_pk_ax_x(a, ts_kmh(lo));
				double y = ts_pk_ax_y(a, f.effort.available_N / 1000);
				ts_pk_circle(cr, x, y, BALANCE_MARKER_PX, PK_RGB_TEXT,
					     BALANCE_LINE_PX);
				char buf[32];
				snprintf(buf, sizeof buf, "%.0f km/h", ts_kmh(lo));
				ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
				double lx = x + BALANCE_LABEL_DX_PX, ly = y - BALANCE_LABEL_DY_PX;
				ts_pk_text_boxed(cr, lx, ly, 0, 1, buf);
			}
			vp = v;
			sp = s;
		}
	}
}

static void draw_effort(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct effort_ctx *c = vctx;
	const double L = LEFT_PX, R = TS_PLOT_EFFORT_W_PX - RIGHT_MARGIN_PX;
	effort_title(cr, c->t, L, R);
	double top = effort_top(c);
	double ystep = ts_pk_nice_step(top, EFFORT_TICKS);
	struct ts_pk_axes a = {L, TOP_PX, R, BOTTOM_PX, ts_kmh(c->from_mps), ts_kmh(c->to_mps), 0, 0, 0};
	a.ymax = ceil(top / ystep) * ystep;
	ts_pk_grid_x(cr, &a, ts_pk_nice_step(a.xmax - a.xmin, SPEED_TICKS), ts_pk_label_number);
	ts_pk_grid_y(cr, &a, ystep);
	ts_pk_xlabel(cr, &a, "speed (km/h)");
	ts_pk_ylabel(cr, &a, YLABEL_DX_PX, "tractive effort, resistance (kN)");

	ts_pk_clip_to(cr, &a);
	resistance_curves(cr, &a, c);
	effort_curves(cr, &a, c);
	balancing_speeds(cr, &a, c);
	static const struct ts_pk_legend_entry le[] = {
		{"available effort min(TE, P/v, adhesion)", TS_PLOT_RGB_AVAILABLE, AVAILABLE_LINE_PX,
		 PK_SWATCH_LINE},
		{"tractive-effort limit", RGB_TRACTIVE, LIMIT_LINE_PX, PK_SWATCH_DASHED},
		{"power limit P/v", RGB_POWER, LIMIT_LINE_PX, PK_SWATCH_DASHED},
		{"adhesion limit", RGB_ADHESION, LIMIT_LINE_PX, PK_SWATCH_DASHED},
		{"resistance on gradient (" PK_PERMILLE ")", TS_PLOT_RGB_RESISTANCE,
		 RESISTANCE_LINE_PX, PK_SWATCH_LINE},
		{"balancing speed", PK_RGB_TEXT, BALANCE_LINE_PX, PK_SWATCH_CIRCLE}};
	ts_pk_legend(cr, &a, le, sizeof le / sizeof le[0], 0, 0);
	cairo_restore(cr);
	ts_pk_frame(cr, &a);
	lay->nareas = 1;
	ts_pk_area_of(&a, &lay->area[0]);
}

enum ts_status ts_plot_effort(const char *path, const struct ts_train *train,
			      const struct ts_phys_opts *o, double from_mps, double to_mps,
			      const double *gradients_permille, size_t ngradients,
			      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			      struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return ts_pk_unknown_format(path, e);
	if (!(from_mps >= 0 && to_mps > from_mps && isfinite(to_mps)))
		return ts_err_set(e, TS_ERR_INPUT, "%s: the speed range %.1f to %.1f km/h is empty",
				  path, ts_kmh(from_mps), ts_kmh(to_mps));
	if (ngradients > MAX_GRADIENTS)
		return ts_err_set(e, TS_ERR_INPUT, "%s: %zu gradients, at most %d can be drawn", path,
				  ngradients, MAX_GRADIENTS);
	struct effort_ctx c = {train, o, from_mps, to_mps, gradients_permille, ngradients};
	return ts_pk_render(path, TS_PLOT_EFFORT_W_PX, TS_PLOT_EFFORT_H_PX, draw_effort, &c, layout,
			    tmps, e);
}
