/* plot_profile.c - the run profile: speed over position coloured by
 * regime under the speed ceiling the run used, the stops, translucent bands
 * (resonance stretches), the driver advice as a strip under it, and below
 * it the gradients, curves and energy. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "plot_kit.h"

/* data colours of the lower panels, not searched for by the tests */
#define RGB_GRADIENT_FILL 0xdcc9a3
#define RGB_GRADIENT_LINE 0x8c6d3f
#define RGB_CURVE 0x9467bd

/* Layout in px from the top-left corner: four panels over the same
 * position axis, one above the other. */
#define LEFT_PX 80              /* the panels' left edge: tick labels and titles left of it */
#define RIGHT_MARGIN_PX 24      /* from the panels' right edge to the picture's */
#define SPEED_TOP_PX 92         /* room above for the title and the stop names */
#define SPEED_BOTTOM_PX 472
#define ADVICE_TOP_PX 479       /* the advice strip, in the gap below the speed's ticks */
#define ADVICE_BOTTOM_PX 489
#define GRADIENT_TOP_PX 492
#define GRADIENT_BOTTOM_PX 612
#define CURVE_TOP_PX 620
#define CURVE_BOTTOM_PX 660
#define ENERGY_TOP_PX 680
#define ENERGY_BOTTOM_PX 830    /* room below for the tick labels and the axis title */
#define YLABEL_DX_PX 52         /* the upright axis titles left of the panels */
/* ticks: about this many along each axis */
#define POSITION_TICKS 14
#define SPEED_TICKS 8
#define GRADIENT_TICKS 5
#define ENERGY_TICKS 5
/* the speed panel: headroom above the highest speed for the legend (a
 * second legend row with bands), and its height without any speed */
#define SPEED_HEADROOM 1.22
#define SPEED_HEADROOM_BANDS 1.38
#define SPEED_HEADROOM_THREE 1.54 /* three legend rows: regimes, bands, advice */
#define SPEED_NONE_KMH 100
#define CEILING_LINE_PX 1.6
#define BAND_MIN_PX 1           /* a band at least this wide */
#define BAND_LEGEND_DY_PX 35    /* the bands' legend row below the regimes', the
				   advice's below the last */
/* stops: dashed lines through the panels, a mark above the speed panel
 * and the name above it, on a second row where names would touch */
#define STOP_MARK_HALF_PX 4     /* half the mark's width */
#define STOP_MARK_TOP_PX 7      /* its top above the panel */
#define STOP_MARK_TIP_PX 1      /* its tip above the panel */
#define STOP_NAME_DY_PX 11      /* a name's baseline above the panel, first row */
#define STOP_NAME2_DY_PX 25     /* the same, second row */
#define STOP_NAME_GAP_PX 6      /* the least room between names in a row */
#define STOP_NAME_OVERHANG_PX 30 /* how far a centred name may reach left of the panels */
#define STOP_NAME_EDGE_PX 4     /* how near the picture's right edge */
/* the gradient panel: headroom of 0.12 of the range either side of at
 * least GRADIENT_MIN_SPAN permille, values beside the zero line */
#define GRADIENT_PAD 0.12
#define GRADIENT_MIN_SPAN 2
#define GRADIENT_LINE_PX 1.4
#define GRADIENT_LABEL_DY_PX 4  /* a value from the zero line */
#define GRADIENT_LABEL_ROOM_PX 6 /* a value drawn where its stretch is this much wider */
/* the curve panel: a bar over each curve, its radius above it */
#define CURVE_MIN_PX 1.5        /* a bar at least this wide */
#define CURVE_BAR_DY_PX 23      /* the bar's top below the panel's */
#define CURVE_BAR_H_PX 11
#define CURVE_LABEL_DY_PX 19    /* a radius's baseline below the panel's top */
#define CURVE_LABEL_GAP_PX 4    /* the least room between radii */
#define CURVE_TITLE_UP_PX 7     /* "curves" above the panel's middle */
#define CURVE_TITLE_DOWN_PX 8   /* "R (m)" below it */
/* the energy panel: room for the ticks over the range, headroom at the top */
#define ENERGY_STEP_ROOM 1.1
#define ENERGY_HEADROOM 1.08

static const double stop_dash[] = {3, 3};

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
	const struct ts_advice *advice;
	size_t nadvice;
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
		ts_pk_rgba(cr, pal[k], TS_PLOT_BAND_ALPHA);
		cairo_new_path(cr);
		for (size_t i = 0; i < c->nbands; i++) {
			const struct ts_plot_band *b = &c->bands[i];
			if (band_label(c, b->label) != k)
				continue;
			double xa = ts_pk_ax_x(a, fmin(b->from_m, b->to_m) / 1000);
			double xb = ts_pk_ax_x(a, fmax(b->from_m, b->to_m) / 1000);
			if (xb - xa < BAND_MIN_PX) {
				double m = (xa + xb) / 2;
				xa = m - BAND_MIN_PX / 2.0;
				xb = m + BAND_MIN_PX / 2.0;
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
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	cairo_set_dash(cr, stop_dash, 2, 0);
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = ts_pk_crisp(ts_pk_ax_x(a, rt->stops[i].at_m / 1000));
		cairo_move_to(cr, x, a->y0);
		cairo_line_to(cr, x, a->y1);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

static void profile_title(cairo_t *cr, const struct profile_ctx *c, double left, double right)
{
	const struct ts_sim_result *r = c->r;
	char head[256], sub[768], rtime[32];
	snprintf(head, sizeof head, "Run profile: %s", c->rt->name);
	hms(rtime, sizeof rtime, r->run_time_s);
	snprintf(sub, sizeof sub, "train %s (%.1f t, %.1f m); run time %s (%.1f s), moving %.1f s; "
				  "%.1f kWh %s",
		 c->t->spec, c->t->mass_kg / 1000, c->t->length_m, rtime, r->run_time_s,
		 r->running_time_s, ts_kwh(r->energy_input_J),
		 r->diesel ? "in fuel" : "at the pantograph");
	ts_pk_title(cr, left, right - left, head, sub);
}

/* The top of the speed axis (km/h) and its tick step: the highest ceiling
 * or speed with headroom for the legends. */
static void speed_scale(const struct profile_ctx *c, struct ts_pk_axes *sp, double *step)
{
	const struct ts_sim_result *r = c->r;
	double vtop = 0;
	for (size_t k = 0; k < r->nceiling; k++)
		if (isfinite(r->ceiling[k].speed_mps) && r->ceiling[k].speed_mps > vtop)
			vtop = r->ceiling[k].speed_mps;
	if (r->max_speed_mps > vtop)
		vtop = r->max_speed_mps;
	vtop = ts_kmh(vtop);
	if (!(vtop > 0))
		vtop = SPEED_NONE_KMH;
	int rows = 1 + (c->nlabels > 0) + (c->nadvice > 0);
	double room = rows == 1 ? SPEED_HEADROOM : rows == 2 ? SPEED_HEADROOM_BANDS
							     : SPEED_HEADROOM_THREE;
	*step = ts_pk_nice_step(vtop * room, SPEED_TICKS);
	sp->ymax = ceil(vtop * room / *step) * *step;
}

/* The ceiling: steps over the whole route. */
static void draw_ceiling(cairo_t *cr, const struct ts_pk_axes *sp, const struct ts_sim_result *r,
			 double length_m)
{
	const struct ts_ceiling_piece *ce = r->ceiling;
	ts_pk_rgb(cr, TS_PLOT_RGB_CEILING);
	cairo_set_line_width(cr, CEILING_LINE_PX);
	double x = 0, v = ceiling_at(r, 0);
	cairo_move_to(cr, ts_pk_ax_x(sp, 0), ts_pk_ax_y(sp, ts_kmh(v)));
	for (size_t k = 0; k < r->nceiling; k++) {
		if (ce[k].from_m <= x)
			continue;
		if (ce[k].from_m >= length_m)
			break;
		cairo_line_to(cr, ts_pk_ax_x(sp, ce[k].from_m / 1000), ts_pk_ax_y(sp, ts_kmh(v)));
		x = ce[k].from_m;
		v = ce[k].speed_mps;
		cairo_line_to(cr, ts_pk_ax_x(sp, x / 1000), ts_pk_ax_y(sp, ts_kmh(v)));
	}
	cairo_line_to(cr, ts_pk_ax_x(sp, length_m / 1000), ts_pk_ax_y(sp, ts_kmh(v)));
	cairo_stroke(cr);
}

/* The speed: each step in the colour of the regime at its start (a row
 * written at an event already carries the regime that follows it). */
static void draw_speed(cairo_t *cr, const struct ts_pk_axes *sp, const struct ts_sim_result *r)
{
	cairo_set_line_width(cr, PK_DATA_LINE_PX);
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
			cairo_move_to(cr, ts_pk_ax_x(sp, p->s_m / 1000), ts_pk_ax_y(sp, ts_kmh(p->v_mps)));
		}
		cairo_line_to(cr, ts_pk_ax_x(sp, q->s_m / 1000), ts_pk_ax_y(sp, ts_kmh(q->v_mps)));
	}
	if (open)
		cairo_stroke(cr);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

/* The regimes' legend, and the bands' in a row under it. */
static void speed_legends(cairo_t *cr, const struct ts_pk_axes *sp, const struct profile_ctx *c)
{
	static const struct ts_pk_legend_entry sl[] = {
		{"accelerate", TS_PLOT_RGB_ACCEL, PK_DATA_LINE_PX, PK_SWATCH_LINE},
		{"hold", TS_PLOT_RGB_HOLD, PK_DATA_LINE_PX, PK_SWATCH_LINE},
		{"coast", TS_PLOT_RGB_COAST, PK_DATA_LINE_PX, PK_SWATCH_LINE},
		{"brake", TS_PLOT_RGB_BRAKE, PK_DATA_LINE_PX, PK_SWATCH_LINE},
		{"speed ceiling (limits under the whole train, train maximum)", TS_PLOT_RGB_CEILING,
		 CEILING_LINE_PX, PK_SWATCH_LINE}};
	ts_pk_legend(cr, sp, sl, sizeof sl / sizeof sl[0], 1, 0);
	struct ts_pk_axes below = *sp;
	if (c->nlabels) {
		static const unsigned pal[TS_PLOT_MAX_BAND_LABELS] = TS_PLOT_RGB_BANDS;
		struct ts_pk_legend_entry bl[TS_PLOT_MAX_BAND_LABELS];
		for (size_t k = 0; k < c->nlabels; k++)
			bl[k] = (struct ts_pk_legend_entry){c->labels[k], pal[k], 0, PK_SWATCH_BAND};
		below.y0 += BAND_LEGEND_DY_PX;
		ts_pk_legend(cr, &below, bl, c->nlabels, 1, 0);
	}
	if (c->nadvice) {
		static const struct ts_pk_legend_entry al[] = {
			{"advice (strip below): power", TS_PLOT_RGB_ADVICE_POWER, 0, PK_SWATCH_BOX},
			{"hold", TS_PLOT_RGB_ADVICE_HOLD, 0, PK_SWATCH_BOX},
			{"coast", TS_PLOT_RGB_ADVICE_COAST, 0, PK_SWATCH_BOX},
			{"brake", TS_PLOT_RGB_ADVICE_BRAKE, 0, PK_SWATCH_BOX}};
		below.y0 += BAND_LEGEND_DY_PX;
		ts_pk_legend(cr, &below, al, sizeof al / sizeof al[0], 1, 0);
	}
}

static unsigned action_colour(enum ts_action a)
{
	switch (a) {
	case TS_ACT_POWER:
		return TS_PLOT_RGB_ADVICE_POWER;
	case TS_ACT_HOLD:
		return TS_PLOT_RGB_ADVICE_HOLD;
	case TS_ACT_COAST:
		return TS_PLOT_RGB_ADVICE_COAST;
	default:
		return TS_PLOT_RGB_ADVICE_BRAKE;
	}
}

/* The advice strip: each stretch a box in its action's colour (at least
 * BAND_MIN_PX wide), nothing where no advice is given, the stops' lines
 * through it and a frame. */
static void advice_strip(cairo_t *cr, const struct ts_pk_axes *st, const struct profile_ctx *c)
{
	ts_pk_clip_to(cr, st);
	for (size_t k = 0; k < c->nadvice; k++) {
		const struct ts_advice *a = &c->advice[k];
		double xa = ts_pk_ax_x(st, a->from_m / 1000), xb = ts_pk_ax_x(st, a->to_m / 1000);
		if (xb - xa < BAND_MIN_PX) {
			double m = (xa + xb) / 2;
			xa = m - BAND_MIN_PX / 2.0;
			xb = m + BAND_MIN_PX / 2.0;
		}
		ts_pk_rgb(cr, action_colour(a->action));
		cairo_rectangle(cr, xa, st->y0, xb - xa, st->y1 - st->y0);
		cairo_fill(cr);
	}
	cairo_restore(cr);
	stop_lines(cr, st, c->rt);
	ts_pk_frame(cr, st);
}

/* Stop marks and names above the speed panel, the names on a second row
 * where they would touch, left out where neither row has room. */
static void stop_names(cairo_t *cr, const struct ts_pk_axes *sp, const struct ts_route *rt)
{
	ts_pk_font(cr, PK_FONT_LABEL_PX, 1);
	double last_right[2] = {-1e9, -1e9};
	for (size_t i = 0; i < rt->nstops; i++) {
		double x = ts_pk_ax_x(sp, rt->stops[i].at_m / 1000);
		double w = ts_pk_text_width(cr, rt->stops[i].name);
		double ha = 0.5;
		if (x - w / 2 < LEFT_PX - STOP_NAME_OVERHANG_PX)
			ha = 0;
		else if (x + w / 2 > TS_PLOT_PROFILE_W_PX - STOP_NAME_EDGE_PX)
			ha = 1;
		double left = x - ha * w;
		int row = left > last_right[0] + STOP_NAME_GAP_PX   ? 0
			  : left > last_right[1] + STOP_NAME_GAP_PX ? 1
								    : -1;
		ts_pk_rgb(cr, PK_RGB_STOP);
		cairo_set_line_width(cr, PK_HAIRLINE_PX);
		cairo_move_to(cr, x - STOP_MARK_HALF_PX, sp->y0 - STOP_MARK_TOP_PX);
		cairo_line_to(cr, x + STOP_MARK_HALF_PX, sp->y0 - STOP_MARK_TOP_PX);
		cairo_line_to(cr, x, sp->y0 - STOP_MARK_TIP_PX);
		cairo_close_path(cr);
		cairo_fill(cr);
		if (row < 0)
			continue;
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, x, row ? sp->y0 - STOP_NAME2_DY_PX : sp->y0 - STOP_NAME_DY_PX, ha, 1,
			   rt->stops[i].name);
		last_right[row] = left + w;
	}
}

static void speed_panel(cairo_t *cr, struct ts_pk_axes *sp, const struct profile_ctx *c,
			double xstep)
{
	double vstep;
	speed_scale(c, sp, &vstep);
	ts_pk_grid_x(cr, sp, xstep, NULL);
	ts_pk_grid_y(cr, sp, vstep);
	stop_lines(cr, sp, c->rt);
	ts_pk_clip_to(cr, sp);
	if (c->nlabels)
		draw_bands(cr, sp, c);
	draw_ceiling(cr, sp, c->r, c->rt->length_m);
	draw_speed(cr, sp, c->r);
	speed_legends(cr, sp, c);
	cairo_restore(cr);
	ts_pk_frame(cr, sp);
	ts_pk_ylabel(cr, sp, YLABEL_DX_PX, "speed (km/h)");
	stop_names(cr, sp, c->rt);
}

/* Each gradient a bar from the zero line (@pass 0), or its value on the
 * other side of the zero line at @y0 where it fits (@pass 1). */
static void gradient_bars(cairo_t *cr, const struct ts_pk_axes *gr, const struct ts_route *rt,
			  double y0, int pass)
{
	for (size_t k = 0; k < rt->ngradients; k++) {
		double a = rt->gradients[k].from_m / 1000;
		double b = k + 1 < rt->ngradients ? rt->gradients[k + 1].from_m / 1000
						  : rt->length_m / 1000;
		double g = rt->gradients[k].value;
		double xa = ts_pk_ax_x(gr, a), xb = ts_pk_ax_x(gr, b), yg = ts_pk_ax_y(gr, g);
		if (pass == 0) {
			cairo_rectangle(cr, xa, fmin(y0, yg), xb - xa, fabs(yg - y0));
			ts_pk_rgb(cr, RGB_GRADIENT_FILL);
			cairo_fill(cr);
			ts_pk_rgb(cr, RGB_GRADIENT_LINE);
			cairo_set_line_width(cr, GRADIENT_LINE_PX);
			cairo_move_to(cr, xa, yg);
			cairo_line_to(cr, xb, yg);
			cairo_stroke(cr);
			continue;
		}
		char buf[32];
		ts_pk_number(buf, sizeof buf, g, fabs(g - round(g)) > 1e-9 ? 1 : 0);
		ts_pk_font(cr, PK_FONT_NOTE_PX, 0);
		if (ts_pk_text_width(cr, buf) + GRADIENT_LABEL_ROOM_PX > xb - xa)
			continue;
		ts_pk_rgb(cr, PK_RGB_TEXT);
		double y = g > 0 ? y0 + GRADIENT_LABEL_DY_PX : y0 - GRADIENT_LABEL_DY_PX;
		ts_pk_text(cr, (xa + xb) / 2, y, 0.5, g > 0 ? 0 : 1, buf);
	}
}

static void gradient_panel(cairo_t *cr, struct ts_pk_axes *gr, const struct ts_route *rt,
			   double xstep)
{
	double gmin = 0, gmax = 0;
	for (size_t k = 0; k < rt->ngradients; k++) {
		if (rt->gradients[k].value < gmin)
			gmin = rt->gradients[k].value;
		if (rt->gradients[k].value > gmax)
			gmax = rt->gradients[k].value;
	}
	if (gmax - gmin < GRADIENT_MIN_SPAN) {
		gmax += GRADIENT_MIN_SPAN / 2;
		gmin -= GRADIENT_MIN_SPAN / 2;
	}
	double pad = GRADIENT_PAD * (gmax - gmin);
	double gstep = ts_pk_nice_step(gmax - gmin + 2 * pad, GRADIENT_TICKS);
	gr->ymin = floor((gmin - pad) / gstep) * gstep;
	gr->ymax = ceil((gmax + pad) / gstep) * gstep;
	ts_pk_grid_x(cr, gr, xstep, NULL);
	ts_pk_grid_y(cr, gr, gstep);
	stop_lines(cr, gr, rt);
	ts_pk_clip_to(cr, gr);
	double y0 = ts_pk_ax_y(gr, 0);
	gradient_bars(cr, gr, rt, y0, 0);
	gradient_bars(cr, gr, rt, y0, 1);
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	cairo_move_to(cr, gr->x0, ts_pk_crisp(y0));
	cairo_line_to(cr, gr->x1, ts_pk_crisp(y0));
	cairo_stroke(cr);
	cairo_restore(cr);
	ts_pk_frame(cr, gr);
	ts_pk_ylabel(cr, gr, YLABEL_DX_PX, "gradient (" PK_PERMILLE ")");
}

/* The curves: a bar over each, its radius above where it fits. */
static void curve_panel(cairo_t *cr, const struct ts_pk_axes *cu, const struct ts_route *rt,
			double xstep)
{
	ts_pk_grid_x(cr, cu, xstep, NULL);
	stop_lines(cr, cu, rt);
	ts_pk_clip_to(cr, cu);
	double label_right = -1e9;
	for (size_t k = 0; k < rt->ncurves; k++) {
		double xa = ts_pk_ax_x(cu, rt->curves[k].from_m / 1000);
		double xb = ts_pk_ax_x(cu, rt->curves[k].to_m / 1000);
		if (xb - xa < CURVE_MIN_PX) {
			double m = (xa + xb) / 2;
			xa = m - CURVE_MIN_PX / 2;
			xb = m + CURVE_MIN_PX / 2;
		}
		ts_pk_rgb(cr, RGB_CURVE);
		cairo_rectangle(cr, xa, cu->y0 + CURVE_BAR_DY_PX, xb - xa, CURVE_BAR_H_PX);
		cairo_fill(cr);
		char buf[32];
		snprintf(buf, sizeof buf, "%.0f", rt->curves[k].value);
		ts_pk_font(cr, PK_FONT_NOTE_PX, 0);
		double w = ts_pk_text_width(cr, buf), xm = (xa + xb) / 2;
		if (xm - w / 2 < label_right + CURVE_LABEL_GAP_PX)
			continue;
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, xm, cu->y0 + CURVE_LABEL_DY_PX, 0.5, 1, buf);
		label_right = xm + w / 2;
	}
	cairo_restore(cr);
	ts_pk_frame(cr, cu);
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	ts_pk_rgb(cr, PK_RGB_TEXT);
	double mid = (cu->y0 + cu->y1) / 2, x = cu->x0 - PK_TICK_LABEL_DX_PX;
	ts_pk_text(cr, x, mid - CURVE_TITLE_UP_PX, 1, 0.5, "curves");
	ts_pk_text(cr, x, mid + CURVE_TITLE_DOWN_PX, 1, 0.5, "R (m)");
}

/* The cumulative input energy, with the position axis's labels and title. */
static void energy_panel(cairo_t *cr, struct ts_pk_axes *en, const struct profile_ctx *c,
			 double xstep)
{
	const struct ts_sim_result *r = c->r;
	double emin = 0, emax = 0;
	for (size_t i = 0; i < r->ntrace; i++) {
		double x = ts_kwh(r->trace[i].energy_J);
		if (x < emin)
			emin = x;
		if (x > emax)
			emax = x;
	}
	if (emax - emin < 1e-9)
		emax = emin + 1;
	double estep = ts_pk_nice_step((emax - emin) * ENERGY_STEP_ROOM, ENERGY_TICKS);
	en->ymin = floor(emin / estep) * estep;
	en->ymax = ceil(emax * ENERGY_HEADROOM / estep) * estep;
	if (en->ymax <= emax)
		en->ymax += estep;
	ts_pk_grid_x(cr, en, xstep, ts_pk_label_number);
	ts_pk_grid_y(cr, en, estep);
	stop_lines(cr, en, c->rt);
	ts_pk_clip_to(cr, en);
	ts_pk_rgb(cr, TS_PLOT_RGB_ENERGY);
	cairo_set_line_width(cr, PK_DATA_LINE_PX);
	for (size_t i = 0; i < r->ntrace; i++) {
		double x = ts_pk_ax_x(en, r->trace[i].s_m / 1000);
		double y = ts_pk_ax_y(en, ts_kwh(r->trace[i].energy_J));
		if (i == 0)
			cairo_move_to(cr, x, y);
		else
			cairo_line_to(cr, x, y);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
	ts_pk_frame(cr, en);
	ts_pk_ylabel(cr, en, YLABEL_DX_PX, r->diesel ? "fuel energy (kWh)" : "input energy (kWh)");
	ts_pk_xlabel(cr, en, "position (km)");
}

static void draw_profile(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct profile_ctx *c = vctx;
	const double L = LEFT_PX, R = TS_PLOT_PROFILE_W_PX - RIGHT_MARGIN_PX;
	const double len_km = c->rt->length_m / 1000;
	profile_title(cr, c, L, R);
	struct ts_pk_axes sp = {L, SPEED_TOP_PX, R, SPEED_BOTTOM_PX, 0, len_km, 0, 0, 0};
	struct ts_pk_axes gr = {L, GRADIENT_TOP_PX, R, GRADIENT_BOTTOM_PX, 0, len_km, 0, 0, 0};
	struct ts_pk_axes cu = {L, CURVE_TOP_PX, R, CURVE_BOTTOM_PX, 0, len_km, 0, 1, 0};
	struct ts_pk_axes en = {L, ENERGY_TOP_PX, R, ENERGY_BOTTOM_PX, 0, len_km, 0, 1, 0};
	double xstep = ts_pk_nice_step(len_km, POSITION_TICKS);
	speed_panel(cr, &sp, c, xstep);
	gradient_panel(cr, &gr, c->rt, xstep);
	curve_panel(cr, &cu, c->rt, xstep);
	energy_panel(cr, &en, c, xstep);
	lay->nareas = 4;
	ts_pk_area_of(&sp, &lay->area[0]);
	ts_pk_area_of(&gr, &lay->area[1]);
	ts_pk_area_of(&cu, &lay->area[2]);
	ts_pk_area_of(&en, &lay->area[3]);
	if (c->nadvice) {
		struct ts_pk_axes st = {L, ADVICE_TOP_PX, R, ADVICE_BOTTOM_PX, 0, len_km, 0, 1, 0};
		advice_strip(cr, &st, c);
		lay->nareas = 5;
		ts_pk_area_of(&st, &lay->area[4]);
	}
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
	return ts_plot_profile_advice(path, route, train, res, bands, nbands, NULL, 0, layout, tmps,
				      e);
}

enum ts_status ts_plot_profile_advice(const char *path, const struct ts_route *route,
				      const struct ts_train *train, const struct ts_sim_result *res,
				      const struct ts_plot_band *bands, size_t nbands,
				      const struct ts_advice *advice, size_t nadvice,
				      struct ts_plot_layout *layout, struct ts_tmp_table *tmps,
				      struct ts_err *e)
{
	struct profile_ctx c;
	memset(&c, 0, sizeof c);
	c.bands = bands;
	c.nbands = nbands;
	c.advice = advice;
	c.nadvice = nadvice;
	for (size_t i = 0; i < nadvice; i++)
		if (!isfinite(advice[i].from_m) || !isfinite(advice[i].to_m) ||
		    !(advice[i].from_m <= advice[i].to_m) || (unsigned)advice[i].action > TS_ACT_BRAKE)
			return ts_err_set(e, TS_ERR_INPUT, "%s: advice stretch %zu has no finite ends "
							   "in order or no known action", path, i);
	for (size_t i = 0; i < nbands; i++) {
		if (!bands[i].label || !isfinite(bands[i].from_m) || !isfinite(bands[i].to_m))
			return ts_err_set(e, TS_ERR_INPUT,
					  "%s: band %zu has no label or no finite ends", path, i);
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
	return ts_pk_render(path, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX, draw_profile, &c,
			    layout, tmps, e);
}
