/* plot_effort.c - the tractive-effort diagram: the effort limits and the
 * available effort over speed, the resistance on each gradient, and the
 * balancing speeds where they meet. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "plot_kit.h"

/* the limits dashed over the available effort, not searched for by the tests */
#define RGB_TRACTIVE 0x8c564b
#define RGB_POWER 0x9467bd
#define RGB_ADHESION 0x17a3b8

#define EFFORT_SAMPLES 600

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

/* One effort curve (0 tractive, 1 power, 2 motor, 3 adhesion, 4 available). */
static double effort_of(const struct ts_effort *f, int which)
{
	switch (which) {
	case 0:
		return f->tractive_N;
	case 1:
		return f->power_N;
	case 2:
		return f->motor_N;
	case 3:
		return f->adhesion_N;
	default:
		return f->available_N;
	}
}

static void effort_curve(cairo_t *cr, const struct ts_pk_axes *a, const struct effort_ctx *c,
			 int which)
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
		y = fmin(y, a->ymax * 4);
		if (open)
			cairo_line_to(cr, ts_pk_ax_x(a, v * 3.6), ts_pk_ax_y(a, y));
		else
			cairo_move_to(cr, ts_pk_ax_x(a, v * 3.6), ts_pk_ax_y(a, y));
		open = 1;
	}
	cairo_stroke(cr);
}

static void draw_effort(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct effort_ctx *c = vctx;
	const struct ts_train *t = c->t;
	const double L = 84, R = TS_PLOT_EFFORT_W_PX - 30;
	char head[600], sub[256];
	snprintf(head, sizeof head, "Tractive-effort diagram: %s", t->spec);
	snprintf(sub, sizeof sub, "%.1f t, %.1f m, %zu traction unit%s, adhesive mass %.1f t; "
				  "resistance on straight track",
		 t->mass_kg / 1000, t->length_m, t->traction_units, t->traction_units == 1 ? "" : "s",
		 t->adhesive_mass_kg / 1000);
	ts_pk_title(cr, L, R - L, head, sub);

	double fmax_kN = 0, rmax_kN = 0;
	for (int k = 0; k <= EFFORT_SAMPLES; k++) {
		double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
		struct ts_effort f;
		ts_phys_effort(t, c->o, v, &f);
		double cand[3] = {f.available_N, f.motor_N, f.adhesion_N};
		for (int i = 0; i < 3; i++)
			if (isfinite(cand[i]) && cand[i] / 1000 > fmax_kN)
				fmax_kN = cand[i] / 1000;
		for (size_t i = 0; i < c->ng; i++) {
			struct ts_forces fr;
			ts_phys_forces(t, c->o, v, c->g[i], INFINITY, &fr);
			if (fr.resistance_N / 1000 > rmax_kN)
				rmax_kN = fr.resistance_N / 1000;
		}
	}
	/* the effort sets the scale; resistance above twice the effort is cut off */
	double top = fmax(fmax_kN, fmin(rmax_kN, 2 * fmax_kN)) * 1.1;
	if (!(top > 0))
		top = 10;
	double ystep = ts_pk_nice_step(top, 8);
	struct ts_pk_axes a = {L, 72, R, 720, c->from_mps * 3.6, c->to_mps * 3.6, 0, 0, 0};
	a.ymax = ceil(top / ystep) * ystep;
	ts_pk_grid_x(cr, &a, ts_pk_nice_step(a.xmax - a.xmin, 12), ts_pk_label_number);
	ts_pk_grid_y(cr, &a, ystep);
	ts_pk_font(cr, 13, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_text(cr, (a.x0 + a.x1) / 2, a.y1 + 34, 0.5, 0, "speed (km/h)");
	ts_pk_ylabel(cr, &a, 56, "tractive effort, resistance (kN)");

	ts_pk_clip_to(cr, &a);
	/* resistance curves, then each labelled with its gradient where it
	 * leaves the box (unless that would cover a label already placed) */
	double end_x[16], end_y[16];
	for (size_t i = 0; i < c->ng; i++) {
		ts_pk_rgb(cr, TS_PLOT_RGB_RESISTANCE);
		cairo_set_line_width(cr, 1.8);
		end_x[i] = -1;
		end_y[i] = 0;
		for (int k = 0; k <= EFFORT_SAMPLES; k++) {
			double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
			struct ts_forces f;
			ts_phys_forces(t, c->o, v, c->g[i], INFINITY, &f);
			double y = fmax(fmin(f.resistance_N / 1000, a.ymax * 4), a.ymin - a.ymax * 4);
			double px = ts_pk_ax_x(&a, v * 3.6), py = ts_pk_ax_y(&a, y);
			if (k == 0)
				cairo_move_to(cr, px, py);
			else
				cairo_line_to(cr, px, py);
			if (y <= a.ymax && y >= a.ymin) {
				end_x[i] = px;
				end_y[i] = py;
			}
		}
		cairo_stroke(cr);
	}
	double label_y[16];
	size_t nlabels = 0;
	ts_pk_font(cr, 12, 1);
	for (size_t i = 0; i < c->ng; i++) {
		if (end_x[i] < 0)
			continue;
		double ly = fmax(end_y[i] - 5, a.y0 + 14);
		int clash = 0;
		for (size_t j = 0; j < nlabels; j++)
			clash |= fabs(label_y[j] - ly) < 15;
		if (clash)
			continue;
		label_y[nlabels++] = ly;
		char buf[48];
		snprintf(buf, sizeof buf, "%g " PK_PERMILLE, c->g[i]);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text_boxed(cr, fmin(end_x[i], a.x1 - 6), ly, 1, 1, buf);
	}
	/* the available effort, and the limits dashed over it (the one that
	 * governs shows on the red line) */
	ts_pk_rgb(cr, TS_PLOT_RGB_AVAILABLE);
	cairo_set_line_width(cr, 3.4);
	effort_curve(cr, &a, c, 4);
	static const double dashes[] = {7, 4};
	static const struct {
		int which;
		unsigned colour;
	} limits[] = {{0, RGB_TRACTIVE}, {1, RGB_POWER}, {3, RGB_ADHESION}};
	for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
		ts_pk_rgb(cr, limits[i].colour);
		cairo_set_line_width(cr, 1.8);
		cairo_set_dash(cr, dashes, 2, 0);
		effort_curve(cr, &a, c, limits[i].which);
		cairo_set_dash(cr, NULL, 0, 0);
	}
	/* balancing speeds: available effort falls below the resistance */
	for (size_t i = 0; i < c->ng; i++) {
		double vp = c->from_mps, sp = surplus(c, vp, c->g[i]);
		for (int k = 1; k <= EFFORT_SAMPLES; k++) {
			double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
			double s = surplus(c, v, c->g[i]);
			if (sp >= 0 && s < 0) {
				double lo = vp, hi = v;
				for (int it = 0; it < 60; it++) {
					double m = (lo + hi) / 2;
					if (surplus(c, m, c->g[i]) >= 0)
						lo = m;
					else
						hi = m;
				}
				struct ts_forces f;
				ts_phys_forces(t, c->o, lo, c->g[i], INFINITY, &f);
				double x = ts_pk_ax_x(&a, lo * 3.6), y = ts_pk_ax_y(&a, f.effort.available_N / 1000);
				cairo_arc(cr, x, y, 5, 0, 2 * PK_PI);
				ts_pk_rgb(cr, PK_RGB_WHITE);
				cairo_fill_preserve(cr);
				ts_pk_rgb(cr, PK_RGB_TEXT);
				cairo_set_line_width(cr, 1.6);
				cairo_stroke(cr);
				char buf[32];
				snprintf(buf, sizeof buf, "%.0f km/h", lo * 3.6);
				ts_pk_font(cr, 12, 0);
				ts_pk_text_boxed(cr, x + 8, y - 6, 0, 1, buf);
			}
			vp = v;
			sp = s;
		}
	}
	static const struct ts_pk_legend_entry le[] = {
		{"available effort min(TE, P/v, adhesion)", TS_PLOT_RGB_AVAILABLE, 3.4, 0},
		{"tractive-effort limit", RGB_TRACTIVE, 1.8, 1},
		{"power limit P/v", RGB_POWER, 1.8, 1},
		{"adhesion limit", RGB_ADHESION, 1.8, 1},
		{"resistance on gradient (" PK_PERMILLE ")", TS_PLOT_RGB_RESISTANCE, 1.8, 0},
		{"balancing speed", PK_RGB_TEXT, 1.6, 2}};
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
				  path, from_mps * 3.6, to_mps * 3.6);
	if (ngradients > 16)
		return ts_err_set(e, TS_ERR_INPUT, "%s: %zu gradients, at most 16 can be drawn", path,
				  ngradients);
	struct effort_ctx c = {train, o, from_mps, to_mps, gradients_permille, ngradients};
	return ts_pk_render(path, TS_PLOT_EFFORT_W_PX, TS_PLOT_EFFORT_H_PX, draw_effort, &c, layout, tmps,
		      e);
}
