/* plot_kit.h - the drawing kit the pictures share (plot_kit.c): the greys
 * and font of everything that is not data, text, axes, grids, titles and
 * legends, and the writer that puts a drawing into a file.  Library-internal. */
#ifndef TRAINSIM_PLOT_KIT_H
#define TRAINSIM_PLOT_KIT_H

#include <cairo.h>
#include <stddef.h>

#include "trainsim/plot.h"

/* Greys for everything that is not data (text, frames, grid, stops): no
 * data colour is a grey, which is what lets a test find the data. */
#define PK_RGB_TEXT 0x000000
#define PK_RGB_SUBTLE 0x555555
#define PK_RGB_FRAME 0x6e6e6e
#define PK_RGB_GRID 0xe4e4e4
#define PK_RGB_STOP 0x9a9a9a
#define PK_RGB_WHITE 0xffffff

#define PK_FONT "DejaVu Sans"
#define PK_PERMILLE "\xe2\x80\xb0" /* U+2030 in UTF-8 */
#define PK_PI 3.14159265358979323846

static inline void ts_pk_rgb(cairo_t *cr, unsigned c)
{
	cairo_set_source_rgb(cr, (double)((c >> 16) & 255) / 255.0, (double)((c >> 8) & 255) / 255.0,
			     (double)(c & 255) / 255.0);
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
/* Vertical grid lines every @step; tick labels below when @labels. */
void ts_pk_grid_x(cairo_t *cr, const struct ts_pk_axes *a, double step, int labels);
/* Horizontal grid lines every @step with tick labels at the left. */
void ts_pk_grid_y(cairo_t *cr, const struct ts_pk_axes *a, double step);
/* An axis title turned upright, centred on the box's height, @dx px left of it. */
void ts_pk_ylabel(cairo_t *cr, const struct ts_pk_axes *a, double dx, const char *s);
void ts_pk_title(cairo_t *cr, double x, double w, const char *head, const char *sub);

/* A legend: entries in a row (@row) or a column, with a line swatch (or a
 * circle when @dash is "o") in each entry's colour, inside @a at its
 * top-right (@bottom_left: at the bottom-left) corner on a white box. */
struct ts_pk_legend_entry {
	const char *label;
	unsigned colour;
	double width;
	int dashed;      /* 0 solid, 1 dashed, 2 a circle marker, 3 a translucent box,
			    4 a cross marker */
};

extern const double ts_pk_dash[2];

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
