/* plot_table.c - the load table (maximum trailing mass against the
 * gradient, one curve per speed) and the gradient table (steepest gradient
 * against the speed) as pictures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "internal.h"
#include "plot_kit.h"

/* Layout in px from the top-left corner: one graph */
#define LEFT_PX 84              /* the graph's left edge: tick labels and title left of it */
#define RIGHT_MARGIN_PX 30
#define RIGHT_AXIS_PX 84        /* the right margin with the wagons' axis in it */
#define TOP_PX 72               /* room above for the title */
#define BOTTOM_PX 720           /* room below for the tick labels and the axis title */
#define YLABEL_DX_PX 62         /* the upright axis titles either side of the graph */
#define X_TICKS 12              /* about this many ticks across ... */
#define Y_TICKS 8               /* ... and up (either side) */
/* the y scale over the cells: room for the ticks, headroom above (the
 * legend's corner), a little room below for negative cells */
#define Y_STEP_ROOM 1.1
#define Y_HEADROOM 0.1
#define Y_FOOTROOM 0.04
#define SERIES_LINE_PX 2.4
#define MARKER_PX 4             /* a cell's circle: radius ... */
#define MARKER_LINE_PX 1.8      /* ... and line */
#define NONE_HALF_PX 5          /* a cell without an answer: a cross this half-wide ... */
#define NONE_LINE_PX 2
#define NONE_DY_PX 6            /* ... this far above the zero line */
#define START_BAND_PX 11        /* a start-limited stretch: a band this broad ... */
#define START_DISC_PX 7         /* ... and a disc of this radius at each cell */

/* one colour per curve, solid, then the same dashed */
static const unsigned pal[] = TS_PLOT_RGB_TABLE;
#define NPAL (sizeof pal / sizeof pal[0])

/* One curve of a table picture: its cells in ascending x. */
struct table_series {
	char label[48];
	size_t n;
	double x[TS_OPT_TABLE_MAX], y[TS_OPT_TABLE_MAX];
	int ok[TS_OPT_TABLE_MAX], start[TS_OPT_TABLE_MAX];
};

struct table_ctx {
	char head[700], sub[400];
	const char *xlabel, *ylabel, *none_label;
	double right_per_y;             /* > 0: a right axis of y * right_per_y (wagons) */
	char rlabel[64];
	size_t ns;
	struct table_series s[TS_PLOT_TABLE_MAX_CURVES];
};

/* The order of @x[0..n) ascending (insertion sort: at most 64 values). */
static void ascending(const double *x, size_t n, size_t *idx)
{
	for (size_t i = 0; i < n; i++) {
		size_t k = i;
		while (k > 0 && x[idx[k - 1]] > x[i]) {
			idx[k] = idx[k - 1];
			k--;
		}
		idx[k] = i;
	}
}

/* The point of series @s at @x on its polyline between cells @a and @a + 1. */
static double series_y(const struct table_series *s, size_t a, double x)
{
	double f = (x - s->x[a]) / (s->x[a + 1] - s->x[a]);
	return s->y[a] + f * (s->y[a + 1] - s->y[a]);
}

/* The start-limited stretches of @s: each run of start-limited cells from
 * half-way to its neighbour on each side (where that neighbour has an
 * answer), as a broad band under the curve, and a disc at each cell so an
 * isolated one shows too. */
static void start_stretches(cairo_t *cr, const struct ts_pk_axes *a,
			    const struct table_series *s)
{
	ts_pk_rgb(cr, TS_PLOT_RGB_START);
	cairo_set_line_width(cr, START_BAND_PX);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	for (size_t i = 0; i < s->n;) {
		if (!(s->ok[i] && s->start[i])) {
			i++;
			continue;
		}
		size_t b = i;
		while (b + 1 < s->n && s->ok[b + 1] && s->start[b + 1])
			b++;
		if (i > 0 && s->ok[i - 1]) {
			double xm = (s->x[i - 1] + s->x[i]) / 2;
			cairo_move_to(cr, ts_pk_ax_x(a, xm), ts_pk_ax_y(a, series_y(s, i - 1, xm)));
			cairo_line_to(cr, ts_pk_ax_x(a, s->x[i]), ts_pk_ax_y(a, s->y[i]));
		} else {
			cairo_move_to(cr, ts_pk_ax_x(a, s->x[i]), ts_pk_ax_y(a, s->y[i]));
		}
		for (size_t k = i + 1; k <= b; k++)
			cairo_line_to(cr, ts_pk_ax_x(a, s->x[k]), ts_pk_ax_y(a, s->y[k]));
		if (b + 1 < s->n && s->ok[b + 1]) {
			double xm = (s->x[b] + s->x[b + 1]) / 2;
			cairo_line_to(cr, ts_pk_ax_x(a, xm), ts_pk_ax_y(a, series_y(s, b, xm)));
		}
		cairo_stroke(cr);
		for (size_t k = i; k <= b; k++) {
			cairo_arc(cr, ts_pk_ax_x(a, s->x[k]), ts_pk_ax_y(a, s->y[k]), START_DISC_PX, 0,
				  2 * TS_PI);
			cairo_fill(cr);
		}
		i = b + 1;
	}
}

/* The axes of the table's cells: x over their range with a margin either
 * side, y from 0 (or below, for negative cells) with headroom; the y step. */
static struct ts_pk_axes table_axes(const struct table_ctx *c, double left, double right,
				    double *ystep, int *any_start, int *any_none)
{
	double xlo = INFINITY, xhi = -INFINITY, ylo = 0, yhi = 0;
	*any_start = *any_none = 0;
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		for (size_t i = 0; i < s->n; i++) {
			xlo = fmin(xlo, s->x[i]);
			xhi = fmax(xhi, s->x[i]);
			if (!s->ok[i]) {
				*any_none = 1;
				continue;
			}
			ylo = fmin(ylo, s->y[i]);
			yhi = fmax(yhi, s->y[i]);
			*any_start |= s->start[i];
		}
	}
	double xspan = xhi - xlo, yspan = yhi - ylo;
	if (!(xspan > 0))
		xspan = 2;
	if (!(yspan > 0))
		yspan = 1;
	/* a little headroom: the legend sits at the top right, where the
	 * curves (falling with gradient or speed) are low */
	*ystep = ts_pk_nice_step(yspan * Y_STEP_ROOM, Y_TICKS);
	struct ts_pk_axes a = {left, TOP_PX, right, BOTTOM_PX, xlo - TS_PLOT_TABLE_MARGIN * xspan,
			       xhi + TS_PLOT_TABLE_MARGIN * xspan, 0, 0, 0};
	if (!(xhi > xlo)) {
		a.xmin = xlo - 1;
		a.xmax = xlo + 1;
	}
	a.ymin = ylo < 0 ? floor((ylo - Y_FOOTROOM * yspan) / *ystep) * *ystep : 0;
	a.ymax = ceil((yhi + Y_HEADROOM * yspan) / *ystep) * *ystep;
	return a;
}

/* The same scale in whole wagons at the right. */
static void right_axis(cairo_t *cr, const struct ts_pk_axes *a, const struct table_ctx *c)
{
	double rstep = ts_pk_nice_step((a->ymax - a->ymin) * c->right_per_y, Y_TICKS);
	if (rstep < 1)
		rstep = 1;
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	for (long k = ts_pk_tick_first(a->ymin * c->right_per_y, rstep);
	     k <= ts_pk_tick_last(a->ymax * c->right_per_y, rstep); k++) {
		double y = ts_pk_crisp(ts_pk_ax_y(a, (double)k * rstep / c->right_per_y));
		char buf[32];
		ts_pk_number(buf, sizeof buf, (double)k * rstep, 0);
		ts_pk_tick_right(cr, a, y, buf);
	}
	ts_pk_ylabel_right(cr, a, YLABEL_DX_PX, c->rlabel);
}

/* Each series as a line through its cells with an answer, solid, then
 * dashed from the palette's second round. */
static void series_lines(cairo_t *cr, const struct ts_pk_axes *a, const struct table_ctx *c)
{
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		ts_pk_rgb(cr, pal[k % NPAL]);
		cairo_set_line_width(cr, SERIES_LINE_PX);
		if (k >= NPAL)
			cairo_set_dash(cr, ts_pk_dash, 2, 0);
		for (size_t i = 0; i < s->n; i++) {
			if (!s->ok[i])
				continue;
			if (i > 0 && s->ok[i - 1])
				cairo_line_to(cr, ts_pk_ax_x(a, s->x[i]), ts_pk_ax_y(a, s->y[i]));
			else
				cairo_move_to(cr, ts_pk_ax_x(a, s->x[i]), ts_pk_ax_y(a, s->y[i]));
		}
		cairo_stroke(cr);
		cairo_set_dash(cr, NULL, 0, 0);
	}
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

/* Markers over all curves: a circle at each answer, a cross on the zero
 * line where there is none. */
static void series_markers(cairo_t *cr, const struct ts_pk_axes *a, const struct table_ctx *c)
{
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		for (size_t i = 0; i < s->n; i++) {
			double x = ts_pk_ax_x(a, s->x[i]);
			if (!s->ok[i]) {
				/* just above the zero line, so the frame does not cut it */
				ts_pk_rgb(cr, pal[k % NPAL]);
				ts_pk_cross(cr, x, ts_pk_ax_y(a, 0) - NONE_DY_PX, NONE_HALF_PX,
					    NONE_LINE_PX);
				continue;
			}
			ts_pk_circle(cr, x, ts_pk_ax_y(a, s->y[i]), MARKER_PX, pal[k % NPAL],
				     MARKER_LINE_PX);
		}
	}
}

static void draw_table(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct table_ctx *c = vctx;
	const double L = LEFT_PX;
	const double R = TS_PLOT_TABLE_W_PX - (c->right_per_y > 0 ? RIGHT_AXIS_PX : RIGHT_MARGIN_PX);
	ts_pk_title(cr, L, R - L, c->head, c->sub);
	double ystep;
	int any_start, any_none;
	struct ts_pk_axes a = table_axes(c, L, R, &ystep, &any_start, &any_none);
	ts_pk_grid_x(cr, &a, ts_pk_nice_step(a.xmax - a.xmin, X_TICKS), ts_pk_label_number);
	ts_pk_grid_y(cr, &a, ystep);
	ts_pk_xlabel(cr, &a, c->xlabel);
	ts_pk_ylabel(cr, &a, YLABEL_DX_PX, c->ylabel);
	if (c->right_per_y > 0)
		right_axis(cr, &a, c);

	ts_pk_clip_to(cr, &a);
	for (size_t k = 0; k < c->ns; k++)
		start_stretches(cr, &a, &c->s[k]);
	series_lines(cr, &a, c);
	series_markers(cr, &a, c);
	struct ts_pk_legend_entry le[TS_PLOT_TABLE_MAX_CURVES + 2];
	size_t n = 0;
	for (size_t k = 0; k < c->ns; k++)
		le[n++] = (struct ts_pk_legend_entry){c->s[k].label, pal[k % NPAL], SERIES_LINE_PX,
						      k >= NPAL ? PK_SWATCH_DASHED : PK_SWATCH_LINE};
	if (any_start)
		le[n++] = (struct ts_pk_legend_entry){"start-limited (starting from rest binds)",
						      TS_PLOT_RGB_START, START_BAND_PX,
						      PK_SWATCH_LINE};
	if (any_none)
		le[n++] = (struct ts_pk_legend_entry){c->none_label, PK_RGB_TEXT, NONE_LINE_PX,
						      PK_SWATCH_CROSS};
	ts_pk_legend(cr, &a, le, n, 0, 0);
	cairo_restore(cr);
	ts_pk_frame(cr, &a);
	lay->nareas = 1;
	ts_pk_area_of(&a, &lay->area[0]);
}

static void place_phrase(char *buf, size_t n, double radius_m)
{
	if (isinf(radius_m) || radius_m <= 0)
		snprintf(buf, n, "straight track");
	else
		snprintf(buf, n, "a curve of radius %.0f m", radius_m);
}

enum ts_status ts_plot_maxload_table(const char *path, const struct ts_maxload_table *t,
				     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				     struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return ts_pk_unknown_format(path, e);
	if (t->nspeeds < 1 || t->ngradients < 1 || t->ngradients > TS_OPT_TABLE_MAX || !t->cells)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the load table is empty", path);
	if (t->nspeeds > TS_PLOT_TABLE_MAX_CURVES)
		return ts_err_set(e, TS_ERR_INPUT, "%s: %zu speeds, at most %d can be drawn", path,
				  t->nspeeds, TS_PLOT_TABLE_MAX_CURVES);
	struct table_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	char place[64];
	place_phrase(place, sizeof place, t->radius_m);
	snprintf(c->head, sizeof c->head, "Load table: %s behind %s", t->wagon, t->locos);
	snprintf(c->sub, sizeof c->sub, "maximum trailing mass held at each speed in steady state%s; "
					"wagons of %.1f t fully loaded; %s",
		 t->start ? " and started from rest" : "", t->wagon_gross_kg / 1000, place);
	c->xlabel = "gradient (" PK_PERMILLE ", + uphill)";
	c->ylabel = "maximum trailing mass (t)";
	int none = 0;
	for (size_t k = 0; k < t->ngradients * t->nspeeds; k++)
		if (!t->cells[k].hauls)
			none |= t->cells[k].res.limited_by == TS_BIND_START ? 2 : 1;
	c->none_label = none == 2   ? "the locomotives alone cannot start from rest"
			: none == 3 ? "the locomotives alone cannot hold the speed or start"
				    : "the locomotives alone cannot hold the speed";
	c->right_per_y = t->wagon_gross_kg > 0 ? 1000 / t->wagon_gross_kg : 0;
	snprintf(c->rlabel, sizeof c->rlabel, "fully loaded wagons (%.1f t)",
		 t->wagon_gross_kg / 1000);
	c->ns = t->nspeeds;
	size_t idx[TS_OPT_TABLE_MAX];
	ascending(t->gradients_permille, t->ngradients, idx);
	for (size_t j = 0; j < t->nspeeds; j++) {
		struct table_series *s = &c->s[j];
		snprintf(s->label, sizeof s->label, "%g km/h", ts_kmh(t->speeds_mps[j]));
		s->n = t->ngradients;
		for (size_t k = 0; k < t->ngradients; k++) {
			const struct ts_maxload_cell *cell = &t->cells[idx[k] * t->nspeeds + j];
			s->x[k] = cell->gradient_permille;
			s->y[k] = cell->hauls ? cell->res.mass_kg / 1000 : 0;
			s->ok[k] = cell->hauls;
			s->start[k] = cell->hauls && cell->res.limited_by == TS_BIND_START;
		}
	}
	enum ts_status st = ts_pk_render(path, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX, draw_table,
					 c, layout, tmps, e);
	free(c);
	return st;
}

enum ts_status ts_plot_maxgrade_table(const char *path, const struct ts_maxgrade_table *t,
				      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				      struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return ts_pk_unknown_format(path, e);
	if (t->nspeeds < 1 || t->nspeeds > TS_OPT_TABLE_MAX || !t->cells)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the gradient table is empty", path);
	struct table_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	char place[64];
	place_phrase(place, sizeof place, t->radius_m);
	snprintf(c->head, sizeof c->head, "Steepest gradient: %s", t->train);
	snprintf(c->sub, sizeof c->sub, "%.1f t; the steepest gradient on which the speed is held "
					"in steady state; %s", t->mass_kg / 1000, place);
	c->xlabel = "speed (km/h)";
	c->ylabel = "steepest gradient (" PK_PERMILLE ")";
	c->none_label = "no steepest gradient within 1000 " PK_PERMILLE;
	c->ns = 1;
	struct table_series *s = &c->s[0];
	snprintf(s->label, sizeof s->label, "steepest gradient held");
	s->n = t->nspeeds;
	double v[TS_OPT_TABLE_MAX] = {0};
	size_t idx[TS_OPT_TABLE_MAX];
	for (size_t j = 0; j < t->nspeeds; j++)
		v[j] = t->cells[j].speed_mps;
	ascending(v, t->nspeeds, idx);
	for (size_t k = 0; k < t->nspeeds; k++) {
		const struct ts_maxgrade_cell *cell = &t->cells[idx[k]];
		s->x[k] = ts_kmh(cell->speed_mps);
		s->y[k] = cell->found ? cell->res.gradient_permille : 0;
		s->ok[k] = cell->found;
		s->start[k] = cell->found && cell->res.limited_by == TS_BIND_START;
	}
	enum ts_status st = ts_pk_render(path, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX, draw_table,
					 c, layout, tmps, e);
	free(c);
	return st;
}
