/* plot.c - pictures of results with cairo, the only file that includes it:
 * the run profile, the time-distance graph of a timetable and the
 * tractive-effort diagram, as SVG, PNG or PDF from the same drawing code
 * (and fontconfig, only to free its caches at exit).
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
#include "trainsim/plot.h"

/* Greys for everything that is not data (text, frames, grid, stops): no
 * data colour is a grey, which is what lets a test find the data. */
#define RGB_TEXT 0x000000
#define RGB_SUBTLE 0x555555
#define RGB_FRAME 0x6e6e6e
#define RGB_GRID 0xe4e4e4
#define RGB_STOP 0x9a9a9a
#define RGB_WHITE 0xffffff
/* further data colours, not searched for by the tests */
#define RGB_GRADIENT_FILL 0xdcc9a3
#define RGB_GRADIENT_LINE 0x8c6d3f
#define RGB_CURVE 0x9467bd
#define RGB_TRACTIVE 0x8c564b
#define RGB_POWER 0x9467bd
#define RGB_ADHESION 0x17a3b8

#define FONT "DejaVu Sans"
#define PERMILLE "\xe2\x80\xb0" /* U+2030 in UTF-8 */
#define PI 3.14159265358979323846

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

/* ------------------------------------------------------------------ */
/* drawing helpers                                                     */

static void rgb(cairo_t *cr, unsigned c)
{
	cairo_set_source_rgb(cr, (double)((c >> 16) & 255) / 255.0, (double)((c >> 8) & 255) / 255.0,
			     (double)(c & 255) / 255.0);
}

static void font(cairo_t *cr, double size_px, int bold)
{
	cairo_select_font_face(cr, FONT, CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size_px);
}

static double text_width(cairo_t *cr, const char *s)
{
	cairo_text_extents_t te;
	cairo_text_extents(cr, s, &te);
	return te.x_advance;
}

/* Text with its box placed by fractions: @ha 0 left, 0.5 centre, 1 right
 * of @x; @va 0 top, 0.5 middle, 1 bottom (the baseline) of capitals at @y.
 * Returns the width. */
static double text(cairo_t *cr, double x, double y, double ha, double va, const char *s)
{
	cairo_font_extents_t fe;
	cairo_font_extents(cr, &fe);
	double w = text_width(cr, s);
	/* capital height of DejaVu Sans: 0.73 em */
	double cap = 0.73 * (fe.ascent + fe.descent) / 1.164;
	cairo_move_to(cr, x - ha * w, y + (1 - va) * cap);
	cairo_show_text(cr, s);
	/* no current point left behind for the next path to start from */
	cairo_new_path(cr);
	return w;
}

/* The same on a white box, to stay readable over lines. */
static double text_boxed(cairo_t *cr, double x, double y, double ha, double va, const char *s)
{
	cairo_font_extents_t fe;
	cairo_font_extents(cr, &fe);
	/* the font size: DejaVu Sans spans 1.164 em from ascent to descent */
	double w = text_width(cr, s), h = (fe.ascent + fe.descent) / 1.164;
	double left = x - ha * w, top = y - va * 0.73 * h;
	cairo_save(cr);
	cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
	cairo_rectangle(cr, left - 2, top - 0.22 * h, w + 4, 1.16 * h);
	cairo_fill(cr);
	cairo_restore(cr);
	return text(cr, x, y, ha, va, s);
}

/* Shrink the font until @s fits in @maxw px (not below @min_px). */
static void fit_font(cairo_t *cr, const char *s, double size_px, double min_px, int bold,
		     double maxw)
{
	font(cr, size_px, bold);
	double w = text_width(cr, s);
	if (w > maxw && w > 0) {
		double sz = size_px * maxw / w;
		font(cr, sz < min_px ? min_px : sz, bold);
	}
}

/* An axis box: data (xmin..xmax, ymin..ymax) onto px (x0..x1, y0..y1). */
struct axes {
	double x0, y0, x1, y1;
	double xmin, xmax, ymin, ymax;
	int y_down;    /* ymin at the top (the timetable's distance) */
};

static double ax_x(const struct axes *a, double x)
{
	return a->x0 + (x - a->xmin) / (a->xmax - a->xmin) * (a->x1 - a->x0);
}

static double ax_y(const struct axes *a, double y)
{
	double f = (y - a->ymin) / (a->ymax - a->ymin);
	return a->y_down ? a->y0 + f * (a->y1 - a->y0) : a->y1 - f * (a->y1 - a->y0);
}

static void clip_to(cairo_t *cr, const struct axes *a)
{
	cairo_save(cr);
	cairo_rectangle(cr, a->x0, a->y0, a->x1 - a->x0, a->y1 - a->y0);
	cairo_clip(cr);
}

static void area_of(const struct axes *a, struct ts_plot_area *out)
{
	out->x0_px = a->x0;
	out->y0_px = a->y0;
	out->x1_px = a->x1;
	out->y1_px = a->y1;
}

/* A round tick step near span/target: 1, 2 or 5 times a power of ten. */
static double nice_step(double span, double target)
{
	if (!(span > 0) || !isfinite(span))
		return 1;
	double raw = span / target, mag = pow(10, floor(log10(raw))), n = raw / mag;
	return (n <= 1 ? 1 : n <= 2 ? 2 : n <= 5 ? 5 : 10) * mag;
}

static int step_decimals(double step)
{
	double d = -floor(log10(step) + 1e-9);
	return d > 0 ? (int)d : 0;
}

static void number(char *buf, size_t n, double x, int decimals)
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

/* The multiples k step in [lo, hi]. */
static long tick_first(double lo, double step)
{
	return (long)ceil(lo / step - 1e-9);
}

static long tick_last(double hi, double step)
{
	return (long)floor(hi / step + 1e-9);
}

static void frame(cairo_t *cr, const struct axes *a)
{
	rgb(cr, RGB_FRAME);
	cairo_set_line_width(cr, 1);
	cairo_rectangle(cr, a->x0 + 0.5, a->y0 + 0.5, a->x1 - a->x0 - 1, a->y1 - a->y0 - 1);
	cairo_stroke(cr);
}

/* Vertical grid lines every @step; tick labels below when @labels. */
static void grid_x(cairo_t *cr, const struct axes *a, double step, int labels)
{
	int dec = step_decimals(step);
	font(cr, 12, 0);
	for (long k = tick_first(a->xmin, step); k <= tick_last(a->xmax, step); k++) {
		double x = floor(ax_x(a, (double)k * step)) + 0.5;
		rgb(cr, RGB_GRID);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, x, a->y0);
		cairo_line_to(cr, x, a->y1);
		cairo_stroke(cr);
		rgb(cr, RGB_FRAME);
		cairo_move_to(cr, x, a->y1);
		cairo_line_to(cr, x, a->y1 + 4);
		cairo_stroke(cr);
		if (labels) {
			char buf[32];
			number(buf, sizeof buf, (double)k * step, dec);
			rgb(cr, RGB_TEXT);
			text(cr, x, a->y1 + 8, 0.5, 0, buf);
		}
	}
}

/* Horizontal grid lines every @step with tick labels at the left. */
static void grid_y(cairo_t *cr, const struct axes *a, double step)
{
	int dec = step_decimals(step);
	font(cr, 12, 0);
	for (long k = tick_first(a->ymin, step); k <= tick_last(a->ymax, step); k++) {
		double y = floor(ax_y(a, (double)k * step)) + 0.5;
		rgb(cr, RGB_GRID);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, a->x0, y);
		cairo_line_to(cr, a->x1, y);
		cairo_stroke(cr);
		rgb(cr, RGB_FRAME);
		cairo_move_to(cr, a->x0 - 4, y);
		cairo_line_to(cr, a->x0, y);
		cairo_stroke(cr);
		char buf[32];
		number(buf, sizeof buf, (double)k * step, dec);
		rgb(cr, RGB_TEXT);
		text(cr, a->x0 - 7, y, 1, 0.5, buf);
	}
}

/* An axis title turned upright, centred on the box's height, @dx px left of it. */
static void ylabel(cairo_t *cr, const struct axes *a, double dx, const char *s)
{
	font(cr, 13, 0);
	rgb(cr, RGB_TEXT);
	cairo_save(cr);
	cairo_translate(cr, a->x0 - dx, (a->y0 + a->y1) / 2);
	cairo_rotate(cr, -PI / 2);
	text(cr, 0, 0, 0.5, 0.5, s);
	cairo_restore(cr);
}

static void title(cairo_t *cr, double x, double w, const char *head, const char *sub)
{
	rgb(cr, RGB_TEXT);
	fit_font(cr, head, 18, 10, 1, w);
	text(cr, x, 22, 0, 0, head);
	rgb(cr, RGB_SUBTLE);
	fit_font(cr, sub, 13, 8, 0, w);
	text(cr, x, 48, 0, 0, sub);
}

/* A legend: entries in a row (@row) or a column, with a line swatch (or a
 * circle when @dash is "o") in each entry's colour, inside @a at its
 * top-right (@bottom_left: at the bottom-left) corner on a white box. */
struct legend_entry {
	const char *label;
	unsigned colour;
	double width;
	int dashed;      /* 0 solid, 1 dashed, 2 a circle marker, 3 a translucent box,
			    4 a cross marker */
};

static const double dash_pattern[] = {7, 4};

static void legend(cairo_t *cr, const struct axes *a, const struct legend_entry *en, size_t n,
		   int row, int bottom_left)
{
	font(cr, 12, 0);
	const double sw = 26, gap = 8, pad = 8, lh = 19;
	double w = 0, h;
	if (row) {
		for (size_t i = 0; i < n; i++)
			w += sw + 6 + text_width(cr, en[i].label) + (i + 1 < n ? 2 * gap : 0);
		h = lh;
	} else {
		for (size_t i = 0; i < n; i++) {
			double wi = sw + 6 + text_width(cr, en[i].label);
			if (wi > w)
				w = wi;
		}
		h = lh * (double)n;
	}
	w += 2 * pad;
	h += 2 * pad - 4;
	double bx = bottom_left ? a->x0 + 10 : a->x1 - 10 - w;
	double by = bottom_left ? a->y1 - 10 - h : a->y0 + 10;
	bx = floor(bx) + 0.5;
	by = floor(by) + 0.5;
	cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
	cairo_rectangle(cr, bx, by, floor(w), floor(h));
	cairo_fill_preserve(cr);
	rgb(cr, 0xc0c0c0);
	cairo_set_line_width(cr, 1);
	cairo_stroke(cr);
	double x = bx + pad, y = by + pad - 2 + lh / 2;
	for (size_t i = 0; i < n; i++) {
		rgb(cr, en[i].colour);
		cairo_set_line_width(cr, en[i].width);
		if (en[i].dashed == 3) {
			/* a band's swatch: the band's own colour over white */
			rgb(cr, RGB_WHITE);
			cairo_rectangle(cr, x, y - 6, sw, 12);
			cairo_fill(cr);
			cairo_set_source_rgba(cr, (double)((en[i].colour >> 16) & 255) / 255.0,
					      (double)((en[i].colour >> 8) & 255) / 255.0,
					      (double)(en[i].colour & 255) / 255.0, TS_PLOT_BAND_ALPHA);
			cairo_rectangle(cr, x, y - 6, sw, 12);
			cairo_fill(cr);
		} else if (en[i].dashed == 4) {
			cairo_set_line_width(cr, 2);
			cairo_move_to(cr, x + sw / 2 - 4.5, y - 4.5);
			cairo_line_to(cr, x + sw / 2 + 4.5, y + 4.5);
			cairo_move_to(cr, x + sw / 2 - 4.5, y + 4.5);
			cairo_line_to(cr, x + sw / 2 + 4.5, y - 4.5);
			cairo_stroke(cr);
		} else if (en[i].dashed == 2) {
			cairo_arc(cr, x + sw / 2, y, 4.5, 0, 2 * PI);
			rgb(cr, RGB_WHITE);
			cairo_fill_preserve(cr);
			rgb(cr, en[i].colour);
			cairo_set_line_width(cr, 1.5);
			cairo_stroke(cr);
		} else {
			if (en[i].dashed)
				cairo_set_dash(cr, dash_pattern, 2, 0);
			cairo_move_to(cr, x, y);
			cairo_line_to(cr, x + sw, y);
			cairo_stroke(cr);
			cairo_set_dash(cr, NULL, 0, 0);
		}
		rgb(cr, RGB_TEXT);
		double tw = text(cr, x + sw + 6, y, 0, 0.5, en[i].label);
		if (row)
			x += sw + 6 + tw + 2 * gap;
		else
			y += lh;
	}
}

static void hms(char *buf, size_t n, double s)
{
	long t = lround(s);
	snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

/* ------------------------------------------------------------------ */
/* output                                                              */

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
	if (k->len + len > k->cap) {
		size_t nc = k->cap ? 2 * k->cap : 65536;
		while (nc < k->len + len)
			nc *= 2;
		unsigned char *nb = realloc(k->buf, nc);
		if (!nb) {
			k->nomem = 1;
			return -1;
		}
		k->buf = nb;
		k->cap = nc;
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
			if (nseen == capseen) {
				size_t nc = capseen ? 2 * capseen : 16;
				unsigned long *ns = realloc(seen, nc * sizeof *ns);
				if (!ns) {
					out->nomem = 1;
					break;
				}
				seen = ns;
				capseen = nc;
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

typedef void (*draw_fn)(cairo_t *cr, const void *ctx, struct ts_plot_layout *lay);

static enum ts_status unknown_format(const char *path, struct ts_err *e)
{
	return ts_err_set(e, TS_ERR_INPUT, "%s: unknown picture format (expected a name ending in "
					   ".svg, .png or .pdf)", path);
}

static enum ts_status render(const char *path, int w, int h, draw_fn draw, const void *ctx,
			     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			     struct ts_err *e)
{
	enum ts_plot_format fmt = ts_plot_format_of(path);
	if (fmt == TS_PLOT_UNKNOWN)
		return unknown_format(path, e);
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
	rgb(cr, RGB_WHITE);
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

/* ------------------------------------------------------------------ */
/* run profile                                                         */

struct profile_ctx {
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_sim_result *r;
	const struct ts_plot_band *bands;
	size_t nbands;
	size_t nlabels;                 /* distinct labels, in order of first appearance */
	const char *labels[TS_PLOT_MAX_BAND_LABELS];
};

static size_t band_label(const struct profile_ctx *c, const char *label)
{
	for (size_t k = 0; k < c->nlabels; k++)
		if (!strcmp(c->labels[k], label))
			return k;
	return c->nlabels;
}

/* Translucent bands over the whole height of the speed panel, under the
 * curves: per label the union of its stretches, so overlapping stretches
 * of one label keep one shade. */
static void draw_bands(cairo_t *cr, const struct axes *a, const struct profile_ctx *c)
{
	static const unsigned pal[TS_PLOT_MAX_BAND_LABELS] = TS_PLOT_RGB_BANDS;
	for (size_t k = 0; k < c->nlabels; k++) {
		unsigned col = pal[k];
		cairo_set_source_rgba(cr, (double)((col >> 16) & 255) / 255.0,
				      (double)((col >> 8) & 255) / 255.0, (double)(col & 255) / 255.0,
				      TS_PLOT_BAND_ALPHA);
		cairo_new_path(cr);
		for (size_t i = 0; i < c->nbands; i++) {
			const struct ts_plot_band *b = &c->bands[i];
			if (band_label(c, b->label) != k)
				continue;
			double xa = ax_x(a, fmin(b->from_m, b->to_m) / 1000);
			double xb = ax_x(a, fmax(b->from_m, b->to_m) / 1000);
			if (xb - xa < 1) { /* at least a pixel wide */
				double m = (xa + xb) / 2;
				xa = m - 0.5;
				xb = m + 0.5;
			}
			cairo_rectangle(cr, xa, a->y0, xb - xa, a->y1 - a->y0);
		}
		/* the union: nonzero winding fills overlaps once */
		cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
		cairo_fill(cr);
	}
}

static unsigned regime_colour(enum ts_regime g)
{
	switch (g) {
	case TS_REG_ACCEL:
		return TS_PLOT_RGB_ACCEL;
	case TS_REG_HOLD:
		return TS_PLOT_RGB_HOLD;
	case TS_REG_COAST:
		return TS_PLOT_RGB_COAST;
	default:
		return TS_PLOT_RGB_BRAKE;
	}
}

/* The ceiling of run @r at @x: the last piece from at or before @x (the
 * first before its start). */
static double ceiling_at(const struct ts_sim_result *r, double x)
{
	size_t k = 0;
	while (k + 1 < r->nceiling && r->ceiling[k + 1].from_m <= x)
		k++;
	return r->ceiling[k].speed_mps;
}

/* Dashed vertical lines at the stops through one panel. */
static void stop_lines(cairo_t *cr, const struct axes *a, const struct ts_route *rt)
{
	rgb(cr, RGB_STOP);
	cairo_set_line_width(cr, 1);
	static const double d[] = {3, 3};
	cairo_set_dash(cr, d, 2, 0);
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = floor(ax_x(a, rt->stops[i].at_m / 1000)) + 0.5;
		cairo_move_to(cr, x, a->y0);
		cairo_line_to(cr, x, a->y1);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

static void draw_profile(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct profile_ctx *c = vctx;
	const struct ts_route *rt = c->rt;
	const struct ts_sim_result *r = c->r;
	const struct ts_ceiling_piece *ce = r->ceiling;
	const double L = 80, R = TS_PLOT_PROFILE_W_PX - 24;
	const double len_km = rt->length_m / 1000;
	char head[256], sub[768], rtime[32];
	snprintf(head, sizeof head, "Run profile: %s", rt->name);
	hms(rtime, sizeof rtime, r->run_time_s);
	snprintf(sub, sizeof sub, "train %s (%.1f t, %.1f m); run time %s (%.1f s), moving %.1f s; "
				  "%.1f kWh %s",
		 c->t->spec, c->t->mass_kg / 1000, c->t->length_m, rtime, r->run_time_s,
		 r->running_time_s, r->energy_input_J / 3.6e6,
		 r->diesel ? "in fuel" : "at the pantograph");
	title(cr, L, R - L, head, sub);

	/* speed panel */
	double vtop = 0;
	for (size_t k = 0; k < r->nceiling; k++)
		if (isfinite(ce[k].speed_mps) && ce[k].speed_mps > vtop)
			vtop = ce[k].speed_mps;
	if (r->max_speed_mps > vtop)
		vtop = r->max_speed_mps;
	vtop *= 3.6;
	if (!(vtop > 0))
		vtop = 100;
	/* headroom above the ceiling for the legend (a second row with bands) */
	double room = c->nlabels ? 1.38 : 1.22;
	double vstep = nice_step(vtop * room, 8);
	struct axes sp = {L, 92, R, 472, 0, len_km, 0, 0, 0};
	sp.ymax = ceil(vtop * room / vstep) * vstep;
	struct axes gr = {L, 492, R, 612, 0, len_km, 0, 0, 0};
	struct axes cu = {L, 620, R, 660, 0, len_km, 0, 1, 0};
	struct axes en = {L, 680, R, 830, 0, len_km, 0, 1, 0};
	double xstep = nice_step(len_km, 14);

	grid_x(cr, &sp, xstep, 0);
	grid_y(cr, &sp, vstep);
	stop_lines(cr, &sp, rt);

	clip_to(cr, &sp);
	if (c->nlabels)
		draw_bands(cr, &sp, c);
	/* ceiling: steps over the whole route */
	rgb(cr, TS_PLOT_RGB_CEILING);
	cairo_set_line_width(cr, 1.6);
	{
		double x = 0, v = ceiling_at(r, 0);
		cairo_move_to(cr, ax_x(&sp, 0), ax_y(&sp, v * 3.6));
		for (size_t k = 0; k < r->nceiling; k++) {
			if (ce[k].from_m <= x)
				continue;
			if (ce[k].from_m >= rt->length_m)
				break;
			cairo_line_to(cr, ax_x(&sp, ce[k].from_m / 1000), ax_y(&sp, v * 3.6));
			x = ce[k].from_m;
			v = ce[k].speed_mps;
			cairo_line_to(cr, ax_x(&sp, x / 1000), ax_y(&sp, v * 3.6));
		}
		cairo_line_to(cr, ax_x(&sp, len_km), ax_y(&sp, v * 3.6));
		cairo_stroke(cr);
	}
	/* speed: each step in the colour of the regime at its start (a row
	 * written at an event already carries the regime that follows it) */
	cairo_set_line_width(cr, 2.6);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	unsigned cur = 0;
	int open = 0;
	for (size_t i = 1; i < r->ntrace; i++) {
		const struct ts_trace_row *p = &r->trace[i - 1], *q = &r->trace[i];
		if (q->s_m == p->s_m)
			continue;
		unsigned col = regime_colour(p->regime == TS_REG_DWELL ? q->regime : p->regime);
		if (!open || col != cur) {
			if (open)
				cairo_stroke(cr);
			rgb(cr, col);
			cur = col;
			open = 1;
			cairo_move_to(cr, ax_x(&sp, p->s_m / 1000), ax_y(&sp, p->v_mps * 3.6));
		}
		cairo_line_to(cr, ax_x(&sp, q->s_m / 1000), ax_y(&sp, q->v_mps * 3.6));
	}
	if (open)
		cairo_stroke(cr);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	static const struct legend_entry sl[] = {
		{"accelerate", TS_PLOT_RGB_ACCEL, 2.6, 0},
		{"hold", TS_PLOT_RGB_HOLD, 2.6, 0},
		{"coast", TS_PLOT_RGB_COAST, 2.6, 0},
		{"brake", TS_PLOT_RGB_BRAKE, 2.6, 0},
		{"speed ceiling (limits under the whole train, train maximum)", TS_PLOT_RGB_CEILING,
		 1.6, 0}};
	legend(cr, &sp, sl, sizeof sl / sizeof sl[0], 1, 0);
	if (c->nlabels) {
		/* one entry per band label, in a row under the first legend */
		static const unsigned pal[TS_PLOT_MAX_BAND_LABELS] = TS_PLOT_RGB_BANDS;
		struct legend_entry bl[TS_PLOT_MAX_BAND_LABELS];
		for (size_t k = 0; k < c->nlabels; k++) {
			bl[k].label = c->labels[k];
			bl[k].colour = pal[k];
			bl[k].width = 0;
			bl[k].dashed = 3;
		}
		struct axes below = sp;
		below.y0 += 35;
		legend(cr, &below, bl, c->nlabels, 1, 0);
	}
	cairo_restore(cr);
	frame(cr, &sp);
	ylabel(cr, &sp, 52, "speed (km/h)");

	/* stop names above the speed panel, on a second row where they would touch */
	font(cr, 12, 1);
	double last_right[2] = {-1e9, -1e9};
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = ax_x(&sp, rt->stops[i].at_m / 1000);
		double w = text_width(cr, rt->stops[i].name);
		double ha = 0.5;
		if (x - w / 2 < L - 30)
			ha = 0;
		else if (x + w / 2 > TS_PLOT_PROFILE_W_PX - 4)
			ha = 1;
		double left = x - ha * w;
		int row = left > last_right[0] + 6 ? 0 : left > last_right[1] + 6 ? 1 : -1;
		rgb(cr, RGB_STOP);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, x - 4, sp.y0 - 7);
		cairo_line_to(cr, x + 4, sp.y0 - 7);
		cairo_line_to(cr, x, sp.y0 - 1);
		cairo_close_path(cr);
		cairo_fill(cr);
		if (row < 0)
			continue;
		rgb(cr, RGB_TEXT);
		text(cr, x, row ? sp.y0 - 25 : sp.y0 - 11, ha, 1, rt->stops[i].name);
		last_right[row] = left + w;
	}

	/* gradient panel */
	double gmin = 0, gmax = 0;
	for (size_t k = 0; k < rt->ngradients; k++) {
		if (rt->gradients[k].value < gmin)
			gmin = rt->gradients[k].value;
		if (rt->gradients[k].value > gmax)
			gmax = rt->gradients[k].value;
	}
	if (gmax - gmin < 2) {
		gmax += 1;
		gmin -= 1;
	}
	double pad = 0.12 * (gmax - gmin);
	double gstep = nice_step(gmax - gmin + 2 * pad, 5);
	gr.ymin = floor((gmin - pad) / gstep) * gstep;
	gr.ymax = ceil((gmax + pad) / gstep) * gstep;
	grid_x(cr, &gr, xstep, 0);
	grid_y(cr, &gr, gstep);
	stop_lines(cr, &gr, rt);
	clip_to(cr, &gr);
	double y0 = ax_y(&gr, 0);
	for (int pass = 0; pass < 2; pass++) {
		for (size_t k = 0; k < rt->ngradients; k++) {
			double a = rt->gradients[k].from_m / 1000;
			double b = k + 1 < rt->ngradients ? rt->gradients[k + 1].from_m / 1000 : len_km;
			double g = rt->gradients[k].value;
			double xa = ax_x(&gr, a), xb = ax_x(&gr, b), yg = ax_y(&gr, g);
			if (pass == 0) {
				cairo_rectangle(cr, xa, fmin(y0, yg), xb - xa, fabs(yg - y0));
				rgb(cr, RGB_GRADIENT_FILL);
				cairo_fill(cr);
				rgb(cr, RGB_GRADIENT_LINE);
				cairo_set_line_width(cr, 1.4);
				cairo_move_to(cr, xa, yg);
				cairo_line_to(cr, xb, yg);
				cairo_stroke(cr);
				continue;
			}
			/* the value on the other side of the zero line, where it fits */
			char buf[32];
			number(buf, sizeof buf, g, fabs(g - round(g)) > 1e-9 ? 1 : 0);
			font(cr, 11, 0);
			if (text_width(cr, buf) + 6 > xb - xa)
				continue;
			rgb(cr, RGB_TEXT);
			text(cr, (xa + xb) / 2, g > 0 ? y0 + 4 : y0 - 4, 0.5, g > 0 ? 0 : 1, buf);
		}
	}
	rgb(cr, RGB_FRAME);
	cairo_set_line_width(cr, 1);
	cairo_move_to(cr, gr.x0, floor(y0) + 0.5);
	cairo_line_to(cr, gr.x1, floor(y0) + 0.5);
	cairo_stroke(cr);
	cairo_restore(cr);
	frame(cr, &gr);
	ylabel(cr, &gr, 52, "gradient (" PERMILLE ")");

	/* curves: a bar over each, its radius above where it fits */
	grid_x(cr, &cu, xstep, 0);
	stop_lines(cr, &cu, rt);
	clip_to(cr, &cu);
	double label_right = -1e9;
	for (size_t k = 0; k < rt->ncurves; k++) {
		double xa = ax_x(&cu, rt->curves[k].from_m / 1000);
		double xb = ax_x(&cu, rt->curves[k].to_m / 1000);
		if (xb - xa < 1.5) {
			double m = (xa + xb) / 2;
			xa = m - 0.75;
			xb = m + 0.75;
		}
		rgb(cr, RGB_CURVE);
		cairo_rectangle(cr, xa, cu.y0 + 23, xb - xa, 11);
		cairo_fill(cr);
		char buf[32];
		snprintf(buf, sizeof buf, "%.0f", rt->curves[k].value);
		font(cr, 11, 0);
		double w = text_width(cr, buf), xm = (xa + xb) / 2;
		if (xm - w / 2 < label_right + 4)
			continue;
		rgb(cr, RGB_TEXT);
		text(cr, xm, cu.y0 + 19, 0.5, 1, buf);
		label_right = xm + w / 2;
	}
	cairo_restore(cr);
	frame(cr, &cu);
	font(cr, 12, 0);
	rgb(cr, RGB_TEXT);
	text(cr, cu.x0 - 7, (cu.y0 + cu.y1) / 2 - 7, 1, 0.5, "curves");
	text(cr, cu.x0 - 7, (cu.y0 + cu.y1) / 2 + 8, 1, 0.5, "R (m)");

	/* cumulative input energy */
	double emin = 0, emax = 0;
	for (size_t i = 0; i < r->ntrace; i++) {
		double x = r->trace[i].energy_J / 3.6e6;
		if (x < emin)
			emin = x;
		if (x > emax)
			emax = x;
	}
	if (emax - emin < 1e-9)
		emax = emin + 1;
	double estep = nice_step((emax - emin) * 1.1, 5);
	en.ymin = floor(emin / estep) * estep;
	en.ymax = ceil(emax * 1.08 / estep) * estep;
	if (en.ymax <= emax)
		en.ymax += estep;
	grid_x(cr, &en, xstep, 1);
	grid_y(cr, &en, estep);
	stop_lines(cr, &en, rt);
	clip_to(cr, &en);
	rgb(cr, TS_PLOT_RGB_ENERGY);
	cairo_set_line_width(cr, 2.6);
	for (size_t i = 0; i < r->ntrace; i++) {
		double x = ax_x(&en, r->trace[i].s_m / 1000), y = ax_y(&en, r->trace[i].energy_J / 3.6e6);
		if (i == 0)
			cairo_move_to(cr, x, y);
		else
			cairo_line_to(cr, x, y);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
	frame(cr, &en);
	ylabel(cr, &en, 52, r->diesel ? "fuel energy (kWh)" : "input energy (kWh)");
	font(cr, 13, 0);
	rgb(cr, RGB_TEXT);
	text(cr, (L + R) / 2, en.y1 + 34, 0.5, 0, "position (km)");

	lay->nareas = 4;
	area_of(&sp, &lay->area[0]);
	area_of(&gr, &lay->area[1]);
	area_of(&cu, &lay->area[2]);
	area_of(&en, &lay->area[3]);
}

enum ts_status ts_plot_profile(const char *path, const struct ts_route *route,
			       const struct ts_train *train, const struct ts_sim_result *res,
			       struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			       struct ts_err *e)
{
	return ts_plot_profile_bands(path, route, train, res, NULL, 0, layout, tmps, e);
}

enum ts_status ts_plot_profile_bands(const char *path, const struct ts_route *route,
				     const struct ts_train *train, const struct ts_sim_result *res,
				     const struct ts_plot_band *bands, size_t nbands,
				     struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				     struct ts_err *e)
{
	struct profile_ctx c;
	memset(&c, 0, sizeof c);
	c.bands = bands;
	c.nbands = nbands;
	for (size_t i = 0; i < nbands; i++) {
		if (!bands[i].label || !isfinite(bands[i].from_m) || !isfinite(bands[i].to_m))
			return ts_err_set(e, TS_ERR_INPUT, "%s: band %zu has no label or no finite ends",
					  path, i);
		if (band_label(&c, bands[i].label) < c.nlabels)
			continue;
		if (c.nlabels == TS_PLOT_MAX_BAND_LABELS)
			return ts_err_set(e, TS_ERR_INPUT, "%s: more than %d kinds of band to draw",
					  path, TS_PLOT_MAX_BAND_LABELS);
		c.labels[c.nlabels++] = bands[i].label;
	}
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return unknown_format(path, e);
	if (res->ntrace < 2)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the run has no driving course to draw "
						   "(record it)", path);
	if (!res->nceiling)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the run carries no speed ceiling to draw "
						   "(record it)", path);
	if (!(route->length_m > 0))
		return ts_err_set(e, TS_ERR_INPUT, "%s: the route has no length", path);
	c.rt = route;
	c.t = train;
	c.r = res;
	return render(path, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX, draw_profile, &c, layout,
		      tmps, e);
}

/* ------------------------------------------------------------------ */
/* time-distance graph                                                 */

struct tt_ctx {
	const struct ts_timetable *tt;
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_sim_result *runs[2];   /* minimum, eco (or NULL) */
};

static double tt_pos(const struct tt_ctx *c, size_t k)
{
	return c->rt->stops[c->tt->stops[k].route_stop].at_m;
}

/* Walk run @r on the clock: it departs the first stop on time, each
 * section takes as long as in the run, and it leaves a stop after its
 * dwell but never before the scheduled departure.  With @cr, adds the
 * run (clock s across, position m down) to the path; returns the clock
 * time of the last arrival. */
static double run_clock(const struct tt_ctx *c, const struct ts_sim_result *r, cairo_t *cr,
			const struct axes *a)
{
	const struct ts_timetable *tt = c->tt;
	double leave = tt->stops[0].depart_s;
	size_t row = 0;
	if (cr)
		cairo_move_to(cr, ax_x(a, leave), ax_y(a, tt_pos(c, 0)));
	double arrive = leave;
	for (size_t k = 0; k + 1 < tt->nstops; k++) {
		double t_dep = r->stops[k].departure_s, t_arr = r->stops[k + 1].arrival_s;
		for (; row < r->ntrace; row++) {
			const struct ts_trace_row *w = &r->trace[row];
			if (w->t_s < t_dep - 1e-9)
				continue;
			if (w->t_s > t_arr + 1e-9)
				break;
			if (cr)
				cairo_line_to(cr, ax_x(a, leave + w->t_s - t_dep), ax_y(a, w->s_m));
		}
		arrive = leave + (t_arr - t_dep);
		if (cr)
			cairo_line_to(cr, ax_x(a, arrive), ax_y(a, tt_pos(c, k + 1)));
		if (k + 2 < tt->nstops) {
			double dwell = r->stops[k + 1].departure_s - r->stops[k + 1].arrival_s;
			leave = fmax(tt->stops[k + 1].depart_s, arrive + dwell);
			if (cr)
				cairo_line_to(cr, ax_x(a, leave), ax_y(a, tt_pos(c, k + 1)));
		}
	}
	return arrive;
}

static void clock_hm(char *buf, size_t n, double s)
{
	long m = lround(s / 60);
	snprintf(buf, n, "%02ld:%02ld", (m / 60) % 24, m % 60);
}

static void draw_timetable(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct tt_ctx *c = vctx;
	const struct ts_timetable *tt = c->tt;
	const double L = 170, R = TS_PLOT_TIMETABLE_W_PX - 72;
	char head[256], sub[1024];
	snprintf(head, sizeof head, "Timetable: %s", tt->name);
	snprintf(sub, sizeof sub, "%s; train %s (%.1f t)", c->rt->name, c->t->spec,
		 c->t->mass_kg / 1000);
	title(cr, 24, TS_PLOT_TIMETABLE_W_PX - 48, head, sub);

	double t0 = tt->stops[0].depart_s, t1 = tt->stops[tt->nstops - 1].arrive_s;
	for (int i = 0; i < 2; i++)
		if (c->runs[i])
			t1 = fmax(t1, run_clock(c, c->runs[i], NULL, NULL));
	double span = t1 - t0;
	if (!(span > 0))
		span = 60;
	static const double steps_min[] = {1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 360, 720};
	double tstep = 720 * 60;
	for (size_t i = 0; i < sizeof steps_min / sizeof steps_min[0]; i++)
		if (span / (steps_min[i] * 60) <= 12) {
			tstep = steps_min[i] * 60;
			break;
		}
	double p0 = tt_pos(c, 0), p1 = tt_pos(c, tt->nstops - 1), pp = 0.04 * fmax(p1 - p0, 1);
	struct axes a = {L, 84, R, 716, t0 - 0.03 * span, t1 + 0.03 * span, p0 - pp, p1 + pp, 1};

	/* time grid, labelled at the bottom */
	font(cr, 12, 0);
	for (long k = tick_first(a.xmin, tstep); k <= tick_last(a.xmax, tstep); k++) {
		double x = floor(ax_x(&a, (double)k * tstep)) + 0.5;
		rgb(cr, RGB_GRID);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, x, a.y0);
		cairo_line_to(cr, x, a.y1);
		cairo_stroke(cr);
		rgb(cr, RGB_FRAME);
		cairo_move_to(cr, x, a.y1);
		cairo_line_to(cr, x, a.y1 + 4);
		cairo_stroke(cr);
		char buf[16];
		clock_hm(buf, sizeof buf, (double)k * tstep);
		rgb(cr, RGB_TEXT);
		text(cr, x, a.y1 + 8, 0.5, 0, buf);
	}
	font(cr, 13, 0);
	text(cr, (a.x0 + a.x1) / 2, a.y1 + 34, 0.5, 0, "time (hh:mm)");

	/* distance ticks at the right */
	double dstep = nice_step((a.ymax - a.ymin) / 1000, 10);
	struct axes km = a;
	km.ymin /= 1000;
	km.ymax /= 1000;
	font(cr, 12, 0);
	for (long k = tick_first(km.ymin, dstep); k <= tick_last(km.ymax, dstep); k++) {
		double y = floor(ax_y(&km, (double)k * dstep)) + 0.5;
		rgb(cr, RGB_FRAME);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, a.x1, y);
		cairo_line_to(cr, a.x1 + 4, y);
		cairo_stroke(cr);
		char buf[32];
		number(buf, sizeof buf, (double)k * dstep, step_decimals(dstep));
		rgb(cr, RGB_TEXT);
		text(cr, a.x1 + 7, y, 0, 0.5, buf);
	}
	font(cr, 13, 0);
	cairo_save(cr);
	cairo_translate(cr, a.x1 + 56, (a.y0 + a.y1) / 2);
	cairo_rotate(cr, PI / 2);
	text(cr, 0, 0, 0.5, 0.5, "distance (km)");
	cairo_restore(cr);

	/* stations: a line across with the name and km at the left */
	double last_y = -1e9;
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = floor(ax_y(&a, tt_pos(c, k))) + 0.5;
		rgb(cr, 0xb4b4b4);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, a.x0, y);
		cairo_line_to(cr, a.x1, y);
		cairo_stroke(cr);
		rgb(cr, RGB_FRAME);
		cairo_move_to(cr, a.x0 - 4, y);
		cairo_line_to(cr, a.x0, y);
		cairo_stroke(cr);
		if (y - last_y < 26 && k + 1 < tt->nstops)
			continue;
		char buf[32];
		snprintf(buf, sizeof buf, "%.1f km", tt_pos(c, k) / 1000);
		rgb(cr, RGB_TEXT);
		fit_font(cr, tt->stops[k].name, 13, 8, 1, L - 24);
		text(cr, a.x0 - 8, y - 1, 1, 1, tt->stops[k].name);
		rgb(cr, RGB_SUBTLE);
		font(cr, 11, 0);
		text(cr, a.x0 - 8, y + 3, 1, 0, buf);
		last_y = y;
	}

	clip_to(cr, &a);
	static const unsigned col[2] = {TS_PLOT_RGB_MINIMUM, TS_PLOT_RGB_ECO};
	for (int i = 0; i < 2; i++) {
		if (!c->runs[i])
			continue;
		rgb(cr, col[i]);
		cairo_set_line_width(cr, 2.6);
		run_clock(c, c->runs[i], cr, &a);
		cairo_stroke(cr);
	}
	/* the schedule: straight between the scheduled times, a circle at each */
	rgb(cr, TS_PLOT_RGB_SCHEDULE);
	cairo_set_line_width(cr, 1.6);
	cairo_set_dash(cr, dash_pattern, 2, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ax_y(&a, tt_pos(c, k));
		if (k == 0) {
			cairo_move_to(cr, ax_x(&a, tt->stops[k].depart_s), y);
			continue;
		}
		cairo_line_to(cr, ax_x(&a, tt->stops[k].arrive_s), y);
		if (!isnan(tt->stops[k].depart_s))
			cairo_line_to(cr, ax_x(&a, tt->stops[k].depart_s), y);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	font(cr, 11, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ax_y(&a, tt_pos(c, k));
		for (int dep = 0; dep < 2; dep++) {
			double ts = dep ? tt->stops[k].depart_s : tt->stops[k].arrive_s;
			if (isnan(ts))
				continue;
			double x = ax_x(&a, ts);
			cairo_arc(cr, x, y, 4, 0, 2 * PI);
			rgb(cr, RGB_WHITE);
			cairo_fill_preserve(cr);
			rgb(cr, TS_PLOT_RGB_SCHEDULE);
			cairo_set_line_width(cr, 1.6);
			cairo_stroke(cr);
			/* scheduled minute: arrivals left above, departures right below */
			char buf[16];
			ts_clock(buf, sizeof buf, ts);
			rgb(cr, RGB_TEXT);
			if (dep)
				text_boxed(cr, x + 7, y + 5, 0, 0, buf);
			else
				text_boxed(cr, x - 7, y - 5, 1, 1, buf);
		}
	}
	struct legend_entry le[3] = {
		{"scheduled", TS_PLOT_RGB_SCHEDULE, 1.6, 1},
		{"minimum-time run", TS_PLOT_RGB_MINIMUM, 2.6, 0},
		{"eco run (driven)", TS_PLOT_RGB_ECO, 2.6, 0}};
	legend(cr, &a, le, c->runs[1] ? 3 : 2, 0, 1);
	cairo_restore(cr);
	frame(cr, &a);
	lay->nareas = 1;
	area_of(&a, &lay->area[0]);
}

enum ts_status ts_plot_timetable(const char *path, const struct ts_timetable *tt,
				 const struct ts_route *route, const struct ts_train *train,
				 const struct ts_sim_result *minimum,
				 const struct ts_sim_result *eco, struct ts_plot_layout *layout,
				 struct ts_tmp_table *tmps, struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return unknown_format(path, e);
	if (tt->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the timetable has fewer than two stops", path);
	for (size_t k = 0; k < tt->nstops; k++)
		if (tt->stops[k].route_stop >= route->nstops)
			return ts_err_set(e, TS_ERR_INPUT, "%s: the timetable is not bound to the route",
					  path);
	const struct ts_sim_result *runs[2] = {minimum, eco};
	for (int i = 0; i < 2; i++)
		if (runs[i] && (runs[i]->nstops != tt->nstops || runs[i]->ntrace < 2))
			return ts_err_set(e, TS_ERR_INPUT, "%s: the %s run does not match the timetable "
							   "or has no driving course", path,
					  i ? "eco" : "minimum-time");
	struct tt_ctx c = {tt, route, train, {minimum, eco}};
	return render(path, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX, draw_timetable, &c,
		      layout, tmps, e);
}

/* ------------------------------------------------------------------ */
/* tractive-effort diagram                                             */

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

static void effort_curve(cairo_t *cr, const struct axes *a, const struct effort_ctx *c, int which)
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
			cairo_line_to(cr, ax_x(a, v * 3.6), ax_y(a, y));
		else
			cairo_move_to(cr, ax_x(a, v * 3.6), ax_y(a, y));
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
	title(cr, L, R - L, head, sub);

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
	double ystep = nice_step(top, 8);
	struct axes a = {L, 72, R, 720, c->from_mps * 3.6, c->to_mps * 3.6, 0, 0, 0};
	a.ymax = ceil(top / ystep) * ystep;
	grid_x(cr, &a, nice_step(a.xmax - a.xmin, 12), 1);
	grid_y(cr, &a, ystep);
	font(cr, 13, 0);
	rgb(cr, RGB_TEXT);
	text(cr, (a.x0 + a.x1) / 2, a.y1 + 34, 0.5, 0, "speed (km/h)");
	ylabel(cr, &a, 56, "tractive effort, resistance (kN)");

	clip_to(cr, &a);
	/* resistance curves, then each labelled with its gradient where it
	 * leaves the box (unless that would cover a label already placed) */
	double end_x[16], end_y[16];
	for (size_t i = 0; i < c->ng; i++) {
		rgb(cr, TS_PLOT_RGB_RESISTANCE);
		cairo_set_line_width(cr, 1.8);
		end_x[i] = -1;
		end_y[i] = 0;
		for (int k = 0; k <= EFFORT_SAMPLES; k++) {
			double v = c->from_mps + (c->to_mps - c->from_mps) * k / EFFORT_SAMPLES;
			struct ts_forces f;
			ts_phys_forces(t, c->o, v, c->g[i], INFINITY, &f);
			double y = fmax(fmin(f.resistance_N / 1000, a.ymax * 4), a.ymin - a.ymax * 4);
			double px = ax_x(&a, v * 3.6), py = ax_y(&a, y);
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
	font(cr, 12, 1);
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
		snprintf(buf, sizeof buf, "%g " PERMILLE, c->g[i]);
		rgb(cr, RGB_TEXT);
		text_boxed(cr, fmin(end_x[i], a.x1 - 6), ly, 1, 1, buf);
	}
	/* the available effort, and the limits dashed over it (the one that
	 * governs shows on the red line) */
	rgb(cr, TS_PLOT_RGB_AVAILABLE);
	cairo_set_line_width(cr, 3.4);
	effort_curve(cr, &a, c, 4);
	static const double dashes[] = {7, 4};
	static const struct {
		int which;
		unsigned colour;
	} limits[] = {{0, RGB_TRACTIVE}, {1, RGB_POWER}, {3, RGB_ADHESION}};
	for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
		rgb(cr, limits[i].colour);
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
				double x = ax_x(&a, lo * 3.6), y = ax_y(&a, f.effort.available_N / 1000);
				cairo_arc(cr, x, y, 5, 0, 2 * PI);
				rgb(cr, RGB_WHITE);
				cairo_fill_preserve(cr);
				rgb(cr, RGB_TEXT);
				cairo_set_line_width(cr, 1.6);
				cairo_stroke(cr);
				char buf[32];
				snprintf(buf, sizeof buf, "%.0f km/h", lo * 3.6);
				font(cr, 12, 0);
				text_boxed(cr, x + 8, y - 6, 0, 1, buf);
			}
			vp = v;
			sp = s;
		}
	}
	static const struct legend_entry le[] = {
		{"available effort min(TE, P/v, adhesion)", TS_PLOT_RGB_AVAILABLE, 3.4, 0},
		{"tractive-effort limit", RGB_TRACTIVE, 1.8, 1},
		{"power limit P/v", RGB_POWER, 1.8, 1},
		{"adhesion limit", RGB_ADHESION, 1.8, 1},
		{"resistance on gradient (" PERMILLE ")", TS_PLOT_RGB_RESISTANCE, 1.8, 0},
		{"balancing speed", RGB_TEXT, 1.6, 2}};
	legend(cr, &a, le, sizeof le / sizeof le[0], 0, 0);
	cairo_restore(cr);
	frame(cr, &a);
	lay->nareas = 1;
	area_of(&a, &lay->area[0]);
}

enum ts_status ts_plot_effort(const char *path, const struct ts_train *train,
			      const struct ts_phys_opts *o, double from_mps, double to_mps,
			      const double *gradients_permille, size_t ngradients,
			      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
			      struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return unknown_format(path, e);
	if (!(from_mps >= 0 && to_mps > from_mps && isfinite(to_mps)))
		return ts_err_set(e, TS_ERR_INPUT, "%s: the speed range %.1f to %.1f km/h is empty",
				  path, from_mps * 3.6, to_mps * 3.6);
	if (ngradients > 16)
		return ts_err_set(e, TS_ERR_INPUT, "%s: %zu gradients, at most 16 can be drawn", path,
				  ngradients);
	struct effort_ctx c = {train, o, from_mps, to_mps, gradients_permille, ngradients};
	return render(path, TS_PLOT_EFFORT_W_PX, TS_PLOT_EFFORT_H_PX, draw_effort, &c, layout, tmps,
		      e);
}

/* ------------------------------------------------------------------ */
/* load and gradient tables                                            */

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
static void start_stretches(cairo_t *cr, const struct axes *a, const struct table_series *s)
{
	rgb(cr, TS_PLOT_RGB_START);
	cairo_set_line_width(cr, 11);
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
			cairo_move_to(cr, ax_x(a, xm), ax_y(a, series_y(s, i - 1, xm)));
			cairo_line_to(cr, ax_x(a, s->x[i]), ax_y(a, s->y[i]));
		} else {
			cairo_move_to(cr, ax_x(a, s->x[i]), ax_y(a, s->y[i]));
		}
		for (size_t k = i + 1; k <= b; k++)
			cairo_line_to(cr, ax_x(a, s->x[k]), ax_y(a, s->y[k]));
		if (b + 1 < s->n && s->ok[b + 1]) {
			double xm = (s->x[b] + s->x[b + 1]) / 2;
			cairo_line_to(cr, ax_x(a, xm), ax_y(a, series_y(s, b, xm)));
		}
		cairo_stroke(cr);
		for (size_t k = i; k <= b; k++) {
			cairo_arc(cr, ax_x(a, s->x[k]), ax_y(a, s->y[k]), 7, 0, 2 * PI);
			cairo_fill(cr);
		}
		i = b + 1;
	}
}

static void draw_table(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct table_ctx *c = vctx;
	static const unsigned pal[8] = TS_PLOT_RGB_TABLE;
	const double L = 84, R = TS_PLOT_TABLE_W_PX - (c->right_per_y > 0 ? 84 : 30);
	title(cr, L, R - L, c->head, c->sub);

	double xlo = INFINITY, xhi = -INFINITY, ylo = 0, yhi = 0;
	int any_start = 0, any_none = 0;
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		for (size_t i = 0; i < s->n; i++) {
			xlo = fmin(xlo, s->x[i]);
			xhi = fmax(xhi, s->x[i]);
			if (!s->ok[i]) {
				any_none = 1;
				continue;
			}
			ylo = fmin(ylo, s->y[i]);
			yhi = fmax(yhi, s->y[i]);
			any_start |= s->start[i];
		}
	}
	double xspan = xhi - xlo, yspan = yhi - ylo;
	if (!(xspan > 0))
		xspan = 2;
	if (!(yspan > 0))
		yspan = 1;
	/* a little headroom: the legend sits at the top right, where the
	 * curves (falling with gradient or speed) are low */
	double ystep = nice_step(yspan * 1.1, 8);
	struct axes a = {L, 72, R, 720, xlo - TS_PLOT_TABLE_MARGIN * xspan,
			 xhi + TS_PLOT_TABLE_MARGIN * xspan, 0, 0, 0};
	if (!(xhi > xlo)) {
		a.xmin = xlo - 1;
		a.xmax = xlo + 1;
	}
	a.ymin = ylo < 0 ? floor((ylo - 0.04 * yspan) / ystep) * ystep : 0;
	a.ymax = ceil((yhi + 0.1 * yspan) / ystep) * ystep;
	grid_x(cr, &a, nice_step(a.xmax - a.xmin, 12), 1);
	grid_y(cr, &a, ystep);
	font(cr, 13, 0);
	rgb(cr, RGB_TEXT);
	text(cr, (a.x0 + a.x1) / 2, a.y1 + 34, 0.5, 0, c->xlabel);
	ylabel(cr, &a, 62, c->ylabel);
	if (c->right_per_y > 0) {
		/* the same scale in whole wagons at the right */
		double rstep = nice_step((a.ymax - a.ymin) * c->right_per_y, 8);
		if (rstep < 1)
			rstep = 1;
		font(cr, 12, 0);
		for (long k = tick_first(a.ymin * c->right_per_y, rstep);
		     k <= tick_last(a.ymax * c->right_per_y, rstep); k++) {
			double y = floor(ax_y(&a, (double)k * rstep / c->right_per_y)) + 0.5;
			rgb(cr, RGB_FRAME);
			cairo_set_line_width(cr, 1);
			cairo_move_to(cr, a.x1, y);
			cairo_line_to(cr, a.x1 + 4, y);
			cairo_stroke(cr);
			char buf[32];
			number(buf, sizeof buf, (double)k * rstep, 0);
			rgb(cr, RGB_TEXT);
			text(cr, a.x1 + 7, y, 0, 0.5, buf);
		}
		font(cr, 13, 0);
		cairo_save(cr);
		cairo_translate(cr, a.x1 + 62, (a.y0 + a.y1) / 2);
		cairo_rotate(cr, PI / 2);
		text(cr, 0, 0, 0.5, 0.5, c->rlabel);
		cairo_restore(cr);
	}

	clip_to(cr, &a);
	for (size_t k = 0; k < c->ns; k++)
		start_stretches(cr, &a, &c->s[k]);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		rgb(cr, pal[k % 8]);
		cairo_set_line_width(cr, 2.4);
		if (k >= 8)
			cairo_set_dash(cr, dash_pattern, 2, 0);
		for (size_t i = 0; i < s->n; i++) {
			if (!s->ok[i])
				continue;
			if (i > 0 && s->ok[i - 1])
				cairo_line_to(cr, ax_x(&a, s->x[i]), ax_y(&a, s->y[i]));
			else
				cairo_move_to(cr, ax_x(&a, s->x[i]), ax_y(&a, s->y[i]));
		}
		cairo_stroke(cr);
		cairo_set_dash(cr, NULL, 0, 0);
	}
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	/* markers over all curves: a circle at each answer, a cross on the
	 * zero line where there is none */
	for (size_t k = 0; k < c->ns; k++) {
		const struct table_series *s = &c->s[k];
		for (size_t i = 0; i < s->n; i++) {
			double x = ax_x(&a, s->x[i]);
			if (!s->ok[i]) {
				/* just above the zero line, so the frame does not cut it */
				double y = ax_y(&a, 0) - 6;
				rgb(cr, pal[k % 8]);
				cairo_set_line_width(cr, 2);
				cairo_move_to(cr, x - 5, y - 5);
				cairo_line_to(cr, x + 5, y + 5);
				cairo_move_to(cr, x - 5, y + 5);
				cairo_line_to(cr, x + 5, y - 5);
				cairo_stroke(cr);
				continue;
			}
			cairo_arc(cr, x, ax_y(&a, s->y[i]), 4, 0, 2 * PI);
			rgb(cr, RGB_WHITE);
			cairo_fill_preserve(cr);
			rgb(cr, pal[k % 8]);
			cairo_set_line_width(cr, 1.8);
			cairo_stroke(cr);
		}
	}
	struct legend_entry le[TS_PLOT_TABLE_MAX_CURVES + 2];
	size_t n = 0;
	for (size_t k = 0; k < c->ns; k++)
		le[n++] = (struct legend_entry){c->s[k].label, pal[k % 8], 2.4, k >= 8};
	if (any_start)
		le[n++] = (struct legend_entry){"start-limited (starting from rest binds)",
						TS_PLOT_RGB_START, 11, 0};
	if (any_none)
		le[n++] = (struct legend_entry){c->none_label, RGB_TEXT, 2, 4};
	legend(cr, &a, le, n, 0, 0);
	cairo_restore(cr);
	frame(cr, &a);
	lay->nareas = 1;
	area_of(&a, &lay->area[0]);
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
		return unknown_format(path, e);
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
	c->xlabel = "gradient (" PERMILLE ", + uphill)";
	c->ylabel = "maximum trailing mass (t)";
	int none = 0;
	for (size_t k = 0; k < t->ngradients * t->nspeeds; k++)
		if (!t->cells[k].hauls)
			none |= t->cells[k].res.limited_by == TS_BIND_START ? 2 : 1;
	c->none_label = none == 2   ? "the locomotives alone cannot start from rest"
			: none == 3 ? "the locomotives alone cannot hold the speed or start"
				    : "the locomotives alone cannot hold the speed";
	c->right_per_y = t->wagon_gross_kg > 0 ? 1000 / t->wagon_gross_kg : 0;
	snprintf(c->rlabel, sizeof c->rlabel, "fully loaded wagons (%.1f t)", t->wagon_gross_kg / 1000);
	c->ns = t->nspeeds;
	size_t idx[TS_OPT_TABLE_MAX];
	ascending(t->gradients_permille, t->ngradients, idx);
	for (size_t j = 0; j < t->nspeeds; j++) {
		struct table_series *s = &c->s[j];
		snprintf(s->label, sizeof s->label, "%g km/h", t->speeds_mps[j] * 3.6);
		s->n = t->ngradients;
		for (size_t k = 0; k < t->ngradients; k++) {
			const struct ts_maxload_cell *cell = &t->cells[idx[k] * t->nspeeds + j];
			s->x[k] = cell->gradient_permille;
			s->y[k] = cell->hauls ? cell->res.mass_kg / 1000 : 0;
			s->ok[k] = cell->hauls;
			s->start[k] = cell->hauls && cell->res.limited_by == TS_BIND_START;
		}
	}
	enum ts_status st = render(path, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX, draw_table, c,
				   layout, tmps, e);
	free(c);
	return st;
}

enum ts_status ts_plot_maxgrade_table(const char *path, const struct ts_maxgrade_table *t,
				      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				      struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return unknown_format(path, e);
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
	c->ylabel = "steepest gradient (" PERMILLE ")";
	c->none_label = "no steepest gradient within 1000 " PERMILLE;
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
		s->x[k] = cell->speed_mps * 3.6;
		s->y[k] = cell->found ? cell->res.gradient_permille : 0;
		s->ok[k] = cell->found;
		s->start[k] = cell->found && cell->res.limited_by == TS_BIND_START;
	}
	enum ts_status st = render(path, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX, draw_table, c,
				   layout, tmps, e);
	free(c);
	return st;
}
