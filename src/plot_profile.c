/* plot_profile.c - the run profile: speed over position coloured by
 * regime under the speed ceiling the run used, the stops, translucent bands
 * (resonance stretches), and below it the gradients, curves and energy. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "plot_kit.h"

/* data colours of the lower panels, not searched for by the tests */
#define RGB_GRADIENT_FILL 0xdcc9a3
#define RGB_GRADIENT_LINE 0x8c6d3f
#define RGB_CURVE 0x9467bd

static void hms(char *buf, size_t n, double s)
{
	long t = lround(s);
	snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
}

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
static void draw_bands(cairo_t *cr, const struct ts_pk_axes *a, const struct profile_ctx *c)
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
			double xa = ts_pk_ax_x(a, fmin(b->from_m, b->to_m) / 1000);
			double xb = ts_pk_ax_x(a, fmax(b->from_m, b->to_m) / 1000);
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
static void stop_lines(cairo_t *cr, const struct ts_pk_axes *a, const struct ts_route *rt)
{
	ts_pk_rgb(cr, PK_RGB_STOP);
	cairo_set_line_width(cr, 1);
	static const double d[] = {3, 3};
	cairo_set_dash(cr, d, 2, 0);
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = floor(ts_pk_ax_x(a, rt->stops[i].at_m / 1000)) + 0.5;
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
	ts_pk_title(cr, L, R - L, head, sub);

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
	double vstep = ts_pk_nice_step(vtop * room, 8);
	struct ts_pk_axes sp = {L, 92, R, 472, 0, len_km, 0, 0, 0};
	sp.ymax = ceil(vtop * room / vstep) * vstep;
	struct ts_pk_axes gr = {L, 492, R, 612, 0, len_km, 0, 0, 0};
	struct ts_pk_axes cu = {L, 620, R, 660, 0, len_km, 0, 1, 0};
	struct ts_pk_axes en = {L, 680, R, 830, 0, len_km, 0, 1, 0};
	double xstep = ts_pk_nice_step(len_km, 14);

	ts_pk_grid_x(cr, &sp, xstep, NULL);
	ts_pk_grid_y(cr, &sp, vstep);
	stop_lines(cr, &sp, rt);

	ts_pk_clip_to(cr, &sp);
	if (c->nlabels)
		draw_bands(cr, &sp, c);
	/* ceiling: steps over the whole route */
	ts_pk_rgb(cr, TS_PLOT_RGB_CEILING);
	cairo_set_line_width(cr, 1.6);
	{
		double x = 0, v = ceiling_at(r, 0);
		cairo_move_to(cr, ts_pk_ax_x(&sp, 0), ts_pk_ax_y(&sp, v * 3.6));
		for (size_t k = 0; k < r->nceiling; k++) {
			if (ce[k].from_m <= x)
				continue;
			if (ce[k].from_m >= rt->length_m)
				break;
			cairo_line_to(cr, ts_pk_ax_x(&sp, ce[k].from_m / 1000), ts_pk_ax_y(&sp, v * 3.6));
			x = ce[k].from_m;
			v = ce[k].speed_mps;
			cairo_line_to(cr, ts_pk_ax_x(&sp, x / 1000), ts_pk_ax_y(&sp, v * 3.6));
		}
		cairo_line_to(cr, ts_pk_ax_x(&sp, len_km), ts_pk_ax_y(&sp, v * 3.6));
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
			ts_pk_rgb(cr, col);
			cur = col;
			open = 1;
			cairo_move_to(cr, ts_pk_ax_x(&sp, p->s_m / 1000), ts_pk_ax_y(&sp, p->v_mps * 3.6));
		}
		cairo_line_to(cr, ts_pk_ax_x(&sp, q->s_m / 1000), ts_pk_ax_y(&sp, q->v_mps * 3.6));
	}
	if (open)
		cairo_stroke(cr);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	static const struct ts_pk_legend_entry sl[] = {
		{"accelerate", TS_PLOT_RGB_ACCEL, 2.6, 0},
		{"hold", TS_PLOT_RGB_HOLD, 2.6, 0},
		{"coast", TS_PLOT_RGB_COAST, 2.6, 0},
		{"brake", TS_PLOT_RGB_BRAKE, 2.6, 0},
		{"speed ceiling (limits under the whole train, train maximum)", TS_PLOT_RGB_CEILING,
		 1.6, 0}};
	ts_pk_legend(cr, &sp, sl, sizeof sl / sizeof sl[0], 1, 0);
	if (c->nlabels) {
		/* one entry per band label, in a row under the first legend */
		static const unsigned pal[TS_PLOT_MAX_BAND_LABELS] = TS_PLOT_RGB_BANDS;
		struct ts_pk_legend_entry bl[TS_PLOT_MAX_BAND_LABELS];
		for (size_t k = 0; k < c->nlabels; k++) {
			bl[k].label = c->labels[k];
			bl[k].colour = pal[k];
			bl[k].width = 0;
			bl[k].swatch = PK_SWATCH_BAND;
		}
		struct ts_pk_axes below = sp;
		below.y0 += 35;
		ts_pk_legend(cr, &below, bl, c->nlabels, 1, 0);
	}
	cairo_restore(cr);
	ts_pk_frame(cr, &sp);
	ts_pk_ylabel(cr, &sp, 52, "speed (km/h)");

	/* stop names above the speed panel, on a second row where they would touch */
	ts_pk_font(cr, 12, 1);
	double last_right[2] = {-1e9, -1e9};
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = ts_pk_ax_x(&sp, rt->stops[i].at_m / 1000);
		double w = ts_pk_text_width(cr, rt->stops[i].name);
		double ha = 0.5;
		if (x - w / 2 < L - 30)
			ha = 0;
		else if (x + w / 2 > TS_PLOT_PROFILE_W_PX - 4)
			ha = 1;
		double left = x - ha * w;
		int row = left > last_right[0] + 6 ? 0 : left > last_right[1] + 6 ? 1 : -1;
		ts_pk_rgb(cr, PK_RGB_STOP);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, x - 4, sp.y0 - 7);
		cairo_line_to(cr, x + 4, sp.y0 - 7);
		cairo_line_to(cr, x, sp.y0 - 1);
		cairo_close_path(cr);
		cairo_fill(cr);
		if (row < 0)
			continue;
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, x, row ? sp.y0 - 25 : sp.y0 - 11, ha, 1, rt->stops[i].name);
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
	double gstep = ts_pk_nice_step(gmax - gmin + 2 * pad, 5);
	gr.ymin = floor((gmin - pad) / gstep) * gstep;
	gr.ymax = ceil((gmax + pad) / gstep) * gstep;
	ts_pk_grid_x(cr, &gr, xstep, NULL);
	ts_pk_grid_y(cr, &gr, gstep);
	stop_lines(cr, &gr, rt);
	ts_pk_clip_to(cr, &gr);
	double y0 = ts_pk_ax_y(&gr, 0);
	for (int pass = 0; pass < 2; pass++) {
		for (size_t k = 0; k < rt->ngradients; k++) {
			double a = rt->gradients[k].from_m / 1000;
			double b = k + 1 < rt->ngradients ? rt->gradients[k + 1].from_m / 1000 : len_km;
			double g = rt->gradients[k].value;
			double xa = ts_pk_ax_x(&gr, a), xb = ts_pk_ax_x(&gr, b), yg = ts_pk_ax_y(&gr, g);
			if (pass == 0) {
				cairo_rectangle(cr, xa, fmin(y0, yg), xb - xa, fabs(yg - y0));
				ts_pk_rgb(cr, RGB_GRADIENT_FILL);
				cairo_fill(cr);
				ts_pk_rgb(cr, RGB_GRADIENT_LINE);
				cairo_set_line_width(cr, 1.4);
				cairo_move_to(cr, xa, yg);
				cairo_line_to(cr, xb, yg);
				cairo_stroke(cr);
				continue;
			}
			/* the value on the other side of the zero line, where it fits */
			char buf[32];
			ts_pk_number(buf, sizeof buf, g, fabs(g - round(g)) > 1e-9 ? 1 : 0);
			ts_pk_font(cr, 11, 0);
			if (ts_pk_text_width(cr, buf) + 6 > xb - xa)
				continue;
			ts_pk_rgb(cr, PK_RGB_TEXT);
			ts_pk_text(cr, (xa + xb) / 2, g > 0 ? y0 + 4 : y0 - 4, 0.5, g > 0 ? 0 : 1, buf);
		}
	}
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_set_line_width(cr, 1);
	cairo_move_to(cr, gr.x0, floor(y0) + 0.5);
	cairo_line_to(cr, gr.x1, floor(y0) + 0.5);
	cairo_stroke(cr);
	cairo_restore(cr);
	ts_pk_frame(cr, &gr);
	ts_pk_ylabel(cr, &gr, 52, "gradient (" PK_PERMILLE ")");

	/* curves: a bar over each, its radius above where it fits */
	ts_pk_grid_x(cr, &cu, xstep, NULL);
	stop_lines(cr, &cu, rt);
	ts_pk_clip_to(cr, &cu);
	double label_right = -1e9;
	for (size_t k = 0; k < rt->ncurves; k++) {
		double xa = ts_pk_ax_x(&cu, rt->curves[k].from_m / 1000);
		double xb = ts_pk_ax_x(&cu, rt->curves[k].to_m / 1000);
		if (xb - xa < 1.5) {
			double m = (xa + xb) / 2;
			xa = m - 0.75;
			xb = m + 0.75;
		}
		ts_pk_rgb(cr, RGB_CURVE);
		cairo_rectangle(cr, xa, cu.y0 + 23, xb - xa, 11);
		cairo_fill(cr);
		char buf[32];
		snprintf(buf, sizeof buf, "%.0f", rt->curves[k].value);
		ts_pk_font(cr, 11, 0);
		double w = ts_pk_text_width(cr, buf), xm = (xa + xb) / 2;
		if (xm - w / 2 < label_right + 4)
			continue;
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, xm, cu.y0 + 19, 0.5, 1, buf);
		label_right = xm + w / 2;
	}
	cairo_restore(cr);
	ts_pk_frame(cr, &cu);
	ts_pk_font(cr, 12, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_text(cr, cu.x0 - 7, (cu.y0 + cu.y1) / 2 - 7, 1, 0.5, "curves");
	ts_pk_text(cr, cu.x0 - 7, (cu.y0 + cu.y1) / 2 + 8, 1, 0.5, "R (m)");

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
	double estep = ts_pk_nice_step((emax - emin) * 1.1, 5);
	en.ymin = floor(emin / estep) * estep;
	en.ymax = ceil(emax * 1.08 / estep) * estep;
	if (en.ymax <= emax)
		en.ymax += estep;
	ts_pk_grid_x(cr, &en, xstep, ts_pk_label_number);
	ts_pk_grid_y(cr, &en, estep);
	stop_lines(cr, &en, rt);
	ts_pk_clip_to(cr, &en);
	ts_pk_rgb(cr, TS_PLOT_RGB_ENERGY);
	cairo_set_line_width(cr, 2.6);
	for (size_t i = 0; i < r->ntrace; i++) {
		double x = ts_pk_ax_x(&en, r->trace[i].s_m / 1000);
		double y = ts_pk_ax_y(&en, r->trace[i].energy_J / 3.6e6);
		if (i == 0)
			cairo_move_to(cr, x, y);
		else
			cairo_line_to(cr, x, y);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
	ts_pk_frame(cr, &en);
	ts_pk_ylabel(cr, &en, 52, r->diesel ? "fuel energy (kWh)" : "input energy (kWh)");
	ts_pk_font(cr, 13, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	ts_pk_text(cr, (L + R) / 2, en.y1 + 34, 0.5, 0, "position (km)");

	lay->nareas = 4;
	ts_pk_area_of(&sp, &lay->area[0]);
	ts_pk_area_of(&gr, &lay->area[1]);
	ts_pk_area_of(&cu, &lay->area[2]);
	ts_pk_area_of(&en, &lay->area[3]);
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
		return ts_pk_unknown_format(path, e);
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
	return ts_pk_render(path, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX, draw_profile, &c, layout,
		      tmps, e);
}
