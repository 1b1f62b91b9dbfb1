/* plot_kit.h - the drawing kit the pictures share (plot_kit.c): the greys,
 * font and sizes of everything that is not data, text, axes, grids, ticks,
 * titles, markers and legends, and the writer of a drawing.  Library-internal. */
#ifndef TRAINSIM_PLOT_KIT_H
#define TRAINSIM_PLOT_KIT_H

#include <cairo.h>
#include <math.h>
#include <stddef.h>

#include "trainsim/plot.h"

/* Greys for everything that is not data (text, frames, grid, stops): no
 * data colour is a grey, which is what lets a test find the data. */
#define PK_RGB_TEXT 0x000000
#define PK_RGB_SUBTLE 0x555555
#define PK_RGB_FRAME 0x6e6e6e
#define PK_RGB_GRID 0xe4e4e4
#define PK_RGB_STOP 0x9a9a9a
#define PK_RGB_PASS 0xc3c3c3   /* a stop passed: lighter than the stops served */
#define PK_RGB_WHITE 0xffffff

#define PK_FONT "DejaVu Sans"
#define PK_PERMILLE "\xe2\x80\xb0" /* U+2030 in UTF-8 */

/* Sizes every picture uses, in px (pt in PDF) */
#define PK_FONT_LABEL_PX 12     /* tick labels, legends, names and labels on the data */
#define PK_FONT_AXIS_PX 13      /* axis titles */
#define PK_FONT_NOTE_PX 11      /* small values on the data (gradients, radii, times) */
#define PK_HAIRLINE_PX 1        /* frames, grid lines, ticks */
#define PK_TICK_PX 4            /* a tick's length outside the frame */
#define PK_TICK_LABEL_DX_PX 7   /* a tick label's edge from a side of the frame */
#define PK_TICK_LABEL_DY_PX 8   /* a tick label's top below the frame */
#define PK_XLABEL_DY_PX 34      /* the x-axis title's top below the frame */
#define PK_DATA_LINE_PX 2.6     /* the main curve of a picture (speed, runs) */

static inline void ts_pk_rgb(cairo_t *cr, unsigned c)
{
	cairo_set_source_rgb(cr, (double)((c >> 16) & 255) / 255.0, (double)((c >> 8) & 255) / 255.0,
			     (double)(c & 255) / 255.0);
}

/* Colour @c at opacity @alpha. */
void ts_pk_rgba(cairo_t *cr, unsigned c, double alpha);

/* The centre of the pixel holding @x: a hairline there covers exactly one
 * row or column. */
static inline double ts_pk_crisp(double x)
{
	return floor(x) + PK_HAIRLINE_PX / 2.0;
}

void ts_pk_font(cairo_t *cr, double size_px, int bold);
double ts_pk_text_width(cairo_t *cr, const char *s);
/* Text with its box placed by fractions: @ha 0 left, 0.5 centre, 1 right
 * of @x; @va 0 top, 0.5 middle, 1 bottom (the baseline) of capitals at @y.
 * Returns the width. */
double ts_pk_text(cairo_t *cr, double x, double y, double ha, double va, const char *s);
/* The same on a white box, to stay readable over lines. */
double ts_pk_text_boxed(cairo_t *cr, double x, double y, double ha, double va, const char *s);
/* Shrink the font until @s fits in @maxw px (not below @min_px). */
void ts_pk_fit_font(cairo_t *cr, const char *s, double size_px, double min_px, int bold,
		    double maxw);

/* An axis box: data (xmin..xmax, ymin..ymax) onto px (x0..x1, y0..y1). */
struct ts_pk_axes {
	double x0, y0, x1, y1;
	double xmin, xmax, ymin, ymax;
	int y_down;    /* ymin at the top (the timetable's distance) */
};

static inline double ts_pk_ax_x(const struct ts_pk_axes *a, double x)
{
	return a->x0 + (x - a->xmin) / (a->xmax - a->xmin) * (a->x1 - a->x0);
}

static inline double ts_pk_ax_y(const struct ts_pk_axes *a, double y)
{
	double f = (y - a->ymin) / (a->ymax - a->ymin);
	return a->y_down ? a->y0 + f * (a->y1 - a->y0) : a->y1 - f * (a->y1 - a->y0);
}

/* cairo_save, then clip to the box (the caller restores). */
void ts_pk_clip_to(cairo_t *cr, const struct ts_pk_axes *a);
void ts_pk_area_of(const struct ts_pk_axes *a, struct ts_plot_area *out);
/* A round tick step near span/target: 1, 2 or 5 times a power of ten. */
double ts_pk_nice_step(double span, double target);
int ts_pk_step_decimals(double step);
/* @x with @decimals, never "-0". */
void ts_pk_number(char *buf, size_t n, double x, int decimals);
/* The multiples k step in [lo, hi]. */
long ts_pk_tick_first(double lo, double step);
long ts_pk_tick_last(double hi, double step);
void ts_pk_frame(cairo_t *cr, const struct ts_pk_axes *a);

/* A tick label for @value on an axis ticked every @step. */
typedef void (*ts_pk_label_fn)(char *buf, size_t n, double value, double step);
/* The value with the step's decimals. */
void ts_pk_label_number(char *buf, size_t n, double value, double step);
/* Vertical grid lines every @step, each with a tick below and, unless
 * @label is NULL, its label. */
void ts_pk_grid_x(cairo_t *cr, const struct ts_pk_axes *a, double step, ts_pk_label_fn label);
/* Horizontal grid lines every @step with ticks and labels at the left. */
void ts_pk_grid_y(cairo_t *cr, const struct ts_pk_axes *a, double step);
/* A tick at height @y left of the box (in the current line width). */
void ts_pk_tick_left(cairo_t *cr, const struct ts_pk_axes *a, double y);
/* A tick at height @y right of the box, labelled @label. */
void ts_pk_tick_right(cairo_t *cr, const struct ts_pk_axes *a, double y, const char *label);
/* The x-axis title, centred under the box. */
void ts_pk_xlabel(cairo_t *cr, const struct ts_pk_axes *a, const char *s);
/* An axis title turned upright, centred on the box's height, @dx px left of it. */
void ts_pk_ylabel(cairo_t *cr, const struct ts_pk_axes *a, double dx, const char *s);
/* The same turned the other way, @dx px right of the box. */
void ts_pk_ylabel_right(cairo_t *cr, const struct ts_pk_axes *a, double dx, const char *s);
/* The picture's heading and, below it in grey, its subtitle, from @x on,
 * each shrunk to fit @w px. */
void ts_pk_title(cairo_t *cr, double x, double w, const char *head, const char *sub);

/* Markers: a circle of radius @r_px filled white and outlined in @colour;
 * a cross of half-width @half_px in the current colour. */
void ts_pk_circle(cairo_t *cr, double x, double y, double r_px, unsigned colour, double width_px);
void ts_pk_cross(cairo_t *cr, double x, double y, double half_px, double width_px);

/* The dash of a dashed data line: on, off in px. */
extern const double ts_pk_dash[2];

/* What a legend entry shows before its label. */
enum ts_pk_swatch {
	PK_SWATCH_LINE,     /* a line of the entry's width */
	PK_SWATCH_DASHED,   /* the same dashed */
	PK_SWATCH_CIRCLE,   /* a circle marker */
	PK_SWATCH_BAND,     /* a translucent box (TS_PLOT_BAND_ALPHA) */
	PK_SWATCH_BOX,      /* a box in the entry's colour */
	PK_SWATCH_CROSS     /* a cross marker */
};

struct ts_pk_legend_entry {
	const char *label;
	unsigned colour;
	double width;   /* the line's width in px */
	enum ts_pk_swatch swatch;
};

/* A legend: entries in a row (@row) or a column, each with its swatch in
 * its colour, inside @a at its top-right (@bottom_left: its bottom-left)
 * corner on a white box. */
void ts_pk_legend(cairo_t *cr, const struct ts_pk_axes *a, const struct ts_pk_legend_entry *en,
		  size_t n, int row, int bottom_left);

/* Draw a picture into @cr, noting its panels in @lay. */
typedef void (*ts_pk_draw_fn)(cairo_t *cr, const void *ctx, struct ts_plot_layout *lay);

enum ts_status ts_pk_unknown_format(const char *path, struct ts_err *e);
/* Draw a @w x @h picture with @draw onto the surface of @path's format, in
 * memory, and write it by ts_write_file (see ts_plot_* in plot.h). */
enum ts_status ts_pk_render(const char *path, int w, int h, ts_pk_draw_fn draw, const void *ctx,
			    struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			    struct ts_err *e);

#endif
