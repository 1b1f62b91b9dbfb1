/* plot_kit.c - the drawing kit of the pictures (plot_profile.c,
 * plot_timetable.c, plot_effort.c, plot_table.c) with cairo, which only
 * the plot_*.c files include (and fontconfig, only to free its caches at exit).
 *
 * Every picture is drawn in px from the top-left corner onto a cairo
 * surface of the format the file name asks for, streamed into memory and
 * written by ts_write_file (write.c) as every output is.  Output is
 * deterministic: PDF gets no creation date, and the ids cairo gives SVG
 * elements from a process-wide counter ("surface6") are renumbered in order
 * of appearance, so two renders in one process give the same bytes too. */
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "internal.h"
#include "plot_kit.h"

enum ts_plot_format ts_plot_format_of(const char *path)
{
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	const char *dot = strrchr(base, '.');
	if (!dot || dot == base)
		return TS_PLOT_UNKNOWN;
	if (!strcasecmp(dot, ".svg"))
		return TS_PLOT_SVG;
	if (!strcasecmp(dot, ".png"))
		return TS_PLOT_PNG;
	if (!strcasecmp(dot, ".pdf"))
		return TS_PLOT_PDF;
	return TS_PLOT_UNKNOWN;
}

void ts_plot_cleanup(void)
{
	/* cairo's font faces hold fontconfig patterns: cairo first */
	cairo_debug_reset_static_data();
	FcFini();
}

/* Text metrics of DejaVu Sans, in em */
#define CAP_EM 0.73             /* the height of its capitals */
#define SPAN_EM 1.164           /* from ascent to descent */
/* the white box under boxed text */
#define BOX_ALPHA 0.85
#define BOX_MARGIN_PX 2         /* either side of the text */
#define BOX_ABOVE_EM 0.22       /* above the capitals */
#define BOX_HEIGHT_EM 1.16
/* the heading and the subtitle under it: baselines of capitals' tops,
 * sizes and the least they are shrunk to */
#define TITLE_Y_PX 22
#define TITLE_FONT_PX 18
#define TITLE_MIN_PX 10
#define SUB_Y_PX 48
#define SUB_FONT_PX 13
#define SUB_MIN_PX 8
/* legends */
#define LEGEND_INSET_PX 10      /* the box from the data area's corner */
#define LEGEND_PAD_PX 8         /* inside the box, less LEGEND_TRIM_PX above and below */
#define LEGEND_TRIM_PX 2
#define LEGEND_LINE_PX 19       /* one entry's height */
#define LEGEND_SWATCH_PX 26     /* a swatch's width */
#define LEGEND_LABEL_GAP_PX 6   /* from the swatch to its label */
#define LEGEND_GAP_PX 8         /* twice this between entries in a row */
#define LEGEND_BAND_HALF_PX 6   /* half the height of a band's swatch */
#define LEGEND_MARKER_PX 4.5    /* a marker's radius or half-width */
#define LEGEND_CIRCLE_LINE_PX 1.5
#define LEGEND_CROSS_LINE_PX 2
#define LEGEND_ALPHA 0.9
#define RGB_LEGEND_BORDER 0xc0c0c0

void ts_pk_rgba(cairo_t *cr, unsigned c, double alpha)
{
	cairo_set_source_rgba(cr, (double)((c >> 16) & 255) / 255.0, (double)((c >> 8) & 255) / 255.0,
			      (double)(c & 255) / 255.0, alpha);
}

void ts_pk_font(cairo_t *cr, double size_px, int bold)
{
	cairo_select_font_face(cr, PK_FONT, CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size_px);
}

double ts_pk_text_width(cairo_t *cr, const char *s)
{
	cairo_text_extents_t te;
	cairo_text_extents(cr, s, &te);
	return te.x_advance;
}

double ts_pk_text(cairo_t *cr, double x, double y, double ha, double va, const char *s)
{
	cairo_font_extents_t fe;
	cairo_font_extents(cr, &fe);
	double w = ts_pk_text_width(cr, s);
	double cap = CAP_EM * (fe.ascent + fe.descent) / SPAN_EM;
	cairo_move_to(cr, x - ha * w, y + (1 - va) * cap);
	cairo_show_text(cr, s);
	/* no current point left behind for the next path to start from */
	cairo_new_path(cr);
	return w;
}

double ts_pk_text_boxed(cairo_t *cr, double x, double y, double ha, double va, const char *s)
{
	cairo_font_extents_t fe;
	cairo_font_extents(cr, &fe);
	/* the font size, from the span of the font's extents */
	double w = ts_pk_text_width(cr, s), h = (fe.ascent + fe.descent) / SPAN_EM;
	double left = x - ha * w, top = y - va * CAP_EM * h;
	cairo_save(cr);
	ts_pk_rgba(cr, PK_RGB_WHITE, BOX_ALPHA);
	cairo_rectangle(cr, left - BOX_MARGIN_PX, top - BOX_ABOVE_EM * h, w + 2 * BOX_MARGIN_PX,
			BOX_HEIGHT_EM * h);
	cairo_fill(cr);
	cairo_restore(cr);
	return ts_pk_text(cr, x, y, ha, va, s);
}

void ts_pk_fit_font(cairo_t *cr, const char *s, double size_px, double min_px, int bold,
		    double maxw)
{
	ts_pk_font(cr, size_px, bold);
	double w = ts_pk_text_width(cr, s);
	if (w > maxw && w > 0) {
		double sz = size_px * maxw / w;
		ts_pk_font(cr, sz < min_px ? min_px : sz, bold);
	}
}

void ts_pk_clip_to(cairo_t *cr, const struct ts_pk_axes *a)
{
	cairo_save(cr);
	cairo_rectangle(cr, a->x0, a->y0, a->x1 - a->x0, a->y1 - a->y0);
	cairo_clip(cr);
}

void ts_pk_area_of(const struct ts_pk_axes *a, struct ts_plot_area *out)
{
	out->x0_px = a->x0;
	out->y0_px = a->y0;
	out->x1_px = a->x1;
	out->y1_px = a->y1;
	out->xmin = a->xmin;
	out->xmax = a->xmax;
	out->ymin = a->ymin;
	out->ymax = a->ymax;
	out->y_down = a->y_down;
}

double ts_pk_nice_step(double span, double target)
{
	if (!(span > 0) || !isfinite(span))
		return 1;
	double raw = span / target, mag = pow(10, floor(log10(raw))), n = raw / mag;
	return (n <= 1 ? 1 : n <= 2 ? 2 : n <= 5 ? 5 : 10) * mag;
}

int ts_pk_step_decimals(double step)
{
	double d = -floor(log10(step) + 1e-9);
	return d > 0 ? (int)d : 0;
}

void ts_pk_number(char *buf, size_t n, double x, int decimals)
{
	snprintf(buf, n, "%.*f", decimals, x);
	if (!strcmp(buf, "-0") || !strncmp(buf, "-0.", 3)) {
		/* no "-0" or "-0.0" for a value that rounds to zero */
		int zero = 1;
		for (const char *c = buf + 1; *c; c++)
			zero &= *c == '0' || *c == '.';
		if (zero)
			memmove(buf, buf + 1, strlen(buf));
	}
}

long ts_pk_tick_first(double lo, double step)
{
	return (long)ceil(lo / step - 1e-9);
}

long ts_pk_tick_last(double hi, double step)
{
	return (long)floor(hi / step + 1e-9);
}

void ts_pk_frame(cairo_t *cr, const struct ts_pk_axes *a)
{
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	/* the hairline inside the box, on its outermost pixels */
	cairo_rectangle(cr, a->x0 + PK_HAIRLINE_PX / 2.0, a->y0 + PK_HAIRLINE_PX / 2.0,
			a->x1 - a->x0 - PK_HAIRLINE_PX, a->y1 - a->y0 - PK_HAIRLINE_PX);
	cairo_stroke(cr);
}

void ts_pk_label_number(char *buf, size_t n, double value, double step)
{
	ts_pk_number(buf, n, value, ts_pk_step_decimals(step));
}

void ts_pk_grid_x(cairo_t *cr, const struct ts_pk_axes *a, double step, ts_pk_label_fn label)
{
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	for (long k = ts_pk_tick_first(a->xmin, step); k <= ts_pk_tick_last(a->xmax, step); k++) {
		double x = ts_pk_crisp(ts_pk_ax_x(a, (double)k * step));
		ts_pk_rgb(cr, PK_RGB_GRID);
		cairo_set_line_width(cr, PK_HAIRLINE_PX);
		cairo_move_to(cr, x, a->y0);
		cairo_line_to(cr, x, a->y1);
		cairo_stroke(cr);
		ts_pk_rgb(cr, PK_RGB_FRAME);
		cairo_move_to(cr, x, a->y1);
		cairo_line_to(cr, x, a->y1 + PK_TICK_PX);
		cairo_stroke(cr);
		if (label) {
			char buf[32];
			label(buf, sizeof buf, (double)k * step, step);
			ts_pk_rgb(cr, PK_RGB_TEXT);
			ts_pk_text(cr, x, a->y1 + PK_TICK_LABEL_DY_PX, 0.5, 0, buf);
		}
	}
}

void ts_pk_grid_y(cairo_t *cr, const struct ts_pk_axes *a, double step)
{
	int dec = ts_pk_step_decimals(step);
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	for (long k = ts_pk_tick_first(a->ymin, step); k <= ts_pk_tick_last(a->ymax, step); k++) {
		double y = ts_pk_crisp(ts_pk_ax_y(a, (double)k * step));
		ts_pk_rgb(cr, PK_RGB_GRID);
		cairo_set_line_width(cr, PK_HAIRLINE_PX);
		cairo_move_to(cr, a->x0, y);
		cairo_line_to(cr, a->x1, y);
		cairo_stroke(cr);
		ts_pk_tick_left(cr, a, y);
		char buf[32];
		ts_pk_number(buf, sizeof buf, (double)k * step, dec);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, a->x0 - PK_TICK_LABEL_DX_PX, y, 1, 0.5, buf);
	}
}

void ts_pk_tick_left(cairo_t *cr, const struct ts_pk_axes *a, double y)
{
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_move_to(cr, a->x0 - PK_TICK_PX, y);
	cairo_line_to(cr, a->x0, y);
	cairo_stroke(cr);
}

void ts_pk_tick_right(cairo_t *cr, const struct ts_pk_axes *a, double y, const char *label)
{
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	cairo_move_to(cr, a->x1, y);
	cairo_line_to(cr, a->x1 + PK_TICK_PX, y);
	cairo_stroke(cr);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_text(cr, a->x1 + PK_TICK_LABEL_DX_PX, y, 0, 0.5, label);
}

void ts_pk_xlabel(cairo_t *cr, const struct ts_pk_axes *a, const char *s)
{
	ts_pk_font(cr, PK_FONT_AXIS_PX, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_text(cr, (a->x0 + a->x1) / 2, a->y1 + PK_XLABEL_DY_PX, 0.5, 0, s);
}

void ts_pk_ylabel(cairo_t *cr, const struct ts_pk_axes *a, double dx, const char *s)
{
	ts_pk_font(cr, PK_FONT_AXIS_PX, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	cairo_save(cr);
	cairo_translate(cr, a->x0 - dx, (a->y0 + a->y1) / 2);
	cairo_rotate(cr, -TS_PI / 2);
	ts_pk_text(cr, 0, 0, 0.5, 0.5, s);
	cairo_restore(cr);
}

void ts_pk_ylabel_right(cairo_t *cr, const struct ts_pk_axes *a, double dx, const char *s)
{
	ts_pk_font(cr, PK_FONT_AXIS_PX, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	cairo_save(cr);
	cairo_translate(cr, a->x1 + dx, (a->y0 + a->y1) / 2);
	cairo_rotate(cr, TS_PI / 2);
	ts_pk_text(cr, 0, 0, 0.5, 0.5, s);
	cairo_restore(cr);
}

void ts_pk_title(cairo_t *cr, double x, double w, const char *head, const char *sub)
{
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_fit_font(cr, head, TITLE_FONT_PX, TITLE_MIN_PX, 1, w);
	ts_pk_text(cr, x, TITLE_Y_PX, 0, 0, head);
	ts_pk_rgb(cr, PK_RGB_SUBTLE);
	ts_pk_fit_font(cr, sub, SUB_FONT_PX, SUB_MIN_PX, 0, w);
	ts_pk_text(cr, x, SUB_Y_PX, 0, 0, sub);
}

void ts_pk_circle(cairo_t *cr, double x, double y, double r_px, unsigned colour, double width_px)
{
	cairo_arc(cr, x, y, r_px, 0, 2 * TS_PI);
	ts_pk_rgb(cr, PK_RGB_WHITE);
	cairo_fill_preserve(cr);
	ts_pk_rgb(cr, colour);
	cairo_set_line_width(cr, width_px);
	cairo_stroke(cr);
}

void ts_pk_cross(cairo_t *cr, double x, double y, double half_px, double width_px)
{
	cairo_set_line_width(cr, width_px);
	cairo_move_to(cr, x - half_px, y - half_px);
	cairo_line_to(cr, x + half_px, y + half_px);
	cairo_move_to(cr, x - half_px, y + half_px);
	cairo_line_to(cr, x + half_px, y - half_px);
	cairo_stroke(cr);
}

const double ts_pk_dash[2] = {7, 4};

/* The swatch of @en with its left end at @x, centred on height @y. */
static void swatch(cairo_t *cr, const struct ts_pk_legend_entry *en, double x, double y)
{
	const double sw = LEGEND_SWATCH_PX, half = LEGEND_BAND_HALF_PX;
	switch (en->swatch) {
	case PK_SWATCH_BAND:
		/* the band's own colour over white */
		ts_pk_rgb(cr, PK_RGB_WHITE);
		cairo_rectangle(cr, x, y - half, sw, 2 * half);
		cairo_fill(cr);
		ts_pk_rgba(cr, en->colour, TS_PLOT_BAND_ALPHA);
		cairo_rectangle(cr, x, y - half, sw, 2 * half);
		cairo_fill(cr);
		break;
	case PK_SWATCH_BOX:
		cairo_rectangle(cr, x, y - half, sw, 2 * half);
		cairo_fill(cr);
		break;
	case PK_SWATCH_CROSS:
		ts_pk_cross(cr, x + sw / 2, y, LEGEND_MARKER_PX, LEGEND_CROSS_LINE_PX);
		break;
	case PK_SWATCH_CIRCLE:
		ts_pk_circle(cr, x + sw / 2, y, LEGEND_MARKER_PX, en->colour, LEGEND_CIRCLE_LINE_PX);
		break;
	case PK_SWATCH_LINE:
	case PK_SWATCH_DASHED:
		if (en->swatch == PK_SWATCH_DASHED)
			cairo_set_dash(cr, ts_pk_dash, 2, 0);
		cairo_move_to(cr, x, y);
		cairo_line_to(cr, x + sw, y);
		cairo_stroke(cr);
		cairo_set_dash(cr, NULL, 0, 0);
		break;
	}
}

void ts_pk_legend(cairo_t *cr, const struct ts_pk_axes *a, const struct ts_pk_legend_entry *en,
		  size_t n, int row, int bottom_left)
{
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	const double sw = LEGEND_SWATCH_PX, gap = LEGEND_GAP_PX, pad = LEGEND_PAD_PX;
	const double lh = LEGEND_LINE_PX, inset = LEGEND_INSET_PX, to_label = LEGEND_LABEL_GAP_PX;
	double w = 0, h;
	if (row) {
		for (size_t i = 0; i < n; i++)
			w += sw + to_label + ts_pk_text_width(cr, en[i].label) +
			     (i + 1 < n ? 2 * gap : 0);
		h = lh;
	} else {
		for (size_t i = 0; i < n; i++) {
			double wi = sw + to_label + ts_pk_text_width(cr, en[i].label);
			if (wi > w)
				w = wi;
		}
		h = lh * (double)n;
	}
	w += 2 * pad;
	h += 2 * pad - 2 * LEGEND_TRIM_PX;
	double bx = bottom_left ? a->x0 + inset : a->x1 - inset - w;
	double by = bottom_left ? a->y1 - inset - h : a->y0 + inset;
	bx = ts_pk_crisp(bx);
	by = ts_pk_crisp(by);
	ts_pk_rgba(cr, PK_RGB_WHITE, LEGEND_ALPHA);
	cairo_rectangle(cr, bx, by, floor(w), floor(h));
	cairo_fill_preserve(cr);
	ts_pk_rgb(cr, RGB_LEGEND_BORDER);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	cairo_stroke(cr);
	double x = bx + pad, y = by + pad - LEGEND_TRIM_PX + lh / 2;
	for (size_t i = 0; i < n; i++) {
		ts_pk_rgb(cr, en[i].colour);
		cairo_set_line_width(cr, en[i].width);
		swatch(cr, &en[i], x, y);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		double tw = ts_pk_text(cr, x + sw + to_label, y, 0, 0.5, en[i].label);
		if (row)
			x += sw + to_label + tw + 2 * gap;
		else
			y += lh;
	}
}

/* The bytes of a picture as cairo streams them, kept whole in memory: the
 * SVG ids are renumbered in the document, and every format is then put in
 * place by ts_write_file as every other output is. */
struct sink {
	unsigned char *buf;
	size_t len, cap;
	int nomem;
};

static int sink_put(struct sink *k, const void *data, size_t len)
{
	if (k->nomem)
		return -1;
	if (TS_GROW(k->buf, k->cap, k->len + len, 65536)) {
		k->nomem = 1;
		return -1;
	}
	memcpy(k->buf + k->len, data, len);
	k->len += len;
	return 0;
}

static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int len)
{
	return sink_put(closure, data, len) ? CAIRO_STATUS_NO_MEMORY : CAIRO_STATUS_SUCCESS;
}

/* The SVG held in @k into @out with every "surfaceN" (cairo's
 * process-wide surface ids) renumbered from 1 in order of first
 * appearance; -1 when out of memory. */
static int svg_renumbered(const struct sink *k, struct sink *out)
{
	static const char key[] = "surface";
	const size_t kl = sizeof key - 1;
	unsigned long *seen = NULL;
	size_t nseen = 0, capseen = 0;
	size_t i = 0, from = 0;
	while (!out->nomem && i + kl < k->len) {
		if (memcmp(k->buf + i, key, kl) || (i > 0 && k->buf[i - 1] != '"' && k->buf[i - 1] != '#') ||
		    !(k->buf[i + kl] >= '0' && k->buf[i + kl] <= '9')) {
			i++;
			continue;
		}
		size_t j = i + kl;
		unsigned long id = 0;
		while (j < k->len && k->buf[j] >= '0' && k->buf[j] <= '9' && id < 100000000UL)
			id = id * 10 + (unsigned long)(k->buf[j++] - '0');
		size_t m = 0;
		while (m < nseen && seen[m] != id)
			m++;
		if (m == nseen) {
			if (TS_GROW(seen, capseen, nseen + 1, 16)) {
				out->nomem = 1;
				break;
			}
			seen[nseen++] = id;
		}
		char num[32];
		int nl = snprintf(num, sizeof num, "%zu", m + 1);
		sink_put(out, k->buf + from, i + kl - from);
		sink_put(out, num, (size_t)nl);
		from = i = j;
	}
	sink_put(out, k->buf + from, k->len - from);
	free(seen);
	return out->nomem ? -1 : 0;
}

enum ts_status ts_pk_unknown_format(const char *path, struct ts_err *e)
{
	return ts_err_set(e, TS_ERR_INPUT, "%s: unknown picture format (expected a name ending in "
					   ".svg, .png or .pdf)", path);
}

enum ts_status ts_pk_render(const char *path, int w, int h, ts_pk_draw_fn draw, const void *ctx,
			     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			     struct ts_err *e)
{
	enum ts_plot_format fmt = ts_plot_format_of(path);
	if (fmt == TS_PLOT_UNKNOWN)
		return ts_pk_unknown_format(path, e);
	struct sink k, svg;
	memset(&k, 0, sizeof k);
	memset(&svg, 0, sizeof svg);
	cairo_surface_t *s;
	if (fmt == TS_PLOT_SVG) {
		s = cairo_svg_surface_create_for_stream(sink_write, &k, w, h);
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
		cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
#endif
	} else if (fmt == TS_PLOT_PDF) {
		s = cairo_pdf_surface_create_for_stream(sink_write, &k, w, h);
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
		/* an empty date leaves it out: cairo would write the time of day */
		cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "");
		cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, "");
		cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "trainsim");
#endif
	} else {
		s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	}
	cairo_t *cr = cairo_create(s);
	struct ts_plot_layout lay;
	memset(&lay, 0, sizeof lay);
	lay.width_px = w;
	lay.height_px = h;
	ts_pk_rgb(cr, PK_RGB_WHITE);
	cairo_paint(cr);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	draw(cr, ctx, &lay);
	cairo_status_t cs = cairo_status(cr);
	cairo_destroy(cr);
	if (!cs && fmt == TS_PLOT_PNG)
		cs = cairo_surface_write_to_png_stream(s, sink_write, &k);
	cairo_surface_finish(s);
	if (!cs)
		cs = cairo_surface_status(s);
	cairo_surface_destroy(s);
	const struct sink *bytes = &k;
	if (!cs && fmt == TS_PLOT_SVG) {
		svg_renumbered(&k, &svg);
		bytes = &svg;
	}
	enum ts_status st;
	if (k.nomem || svg.nomem || cs == CAIRO_STATUS_NO_MEMORY)
		st = ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory while drawing", path);
	else if (cs)
		st = ts_err_set(e, TS_ERR_IO, "%s: cannot draw: %s", path, cairo_status_to_string(cs));
	else
		st = ts_write_file(path, bytes->buf, bytes->len, tmps, e);
	free(k.buf);
	free(svg.buf);
	if (!st && layout)
		*layout = lay;
	return st;
}

