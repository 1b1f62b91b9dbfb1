/* plot_timetable.c - the time-distance graph of a timetable: distance
 * down the side, time across, the scheduled times and the recorded runs on
 * the clock, each departing no earlier than scheduled. */
#include <math.h>
#include <stdio.h>

#include "internal.h"
#include "plot_kit.h"

/* Layout in px from the top-left corner: one graph */
#define LEFT_PX 170             /* the graph's left edge: the station names left of it */
#define RIGHT_MARGIN_PX 72      /* right of it the distance axis */
#define TOP_PX 84               /* room above for the title */
#define BOTTOM_PX 716           /* room below for the times and the axis title */
#define TITLE_X_PX 24           /* the title from either side of the picture */
#define DISTANCE_TITLE_DX_PX 56 /* the upright distance title right of the graph */
/* the axes: at most TIME_TICKS times of a round step in minutes across,
 * about DISTANCE_TICKS down; margins of a share of each span, the time's
 * span at least a minute */
#define TIME_TICKS 12
#define DISTANCE_TICKS 10
#define TIME_MARGIN 0.03
#define DISTANCE_MARGIN 0.04
#define TIME_MIN_SPAN_S 60
/* stations: a line across, the name above its end and the km below it,
 * at the left; a station this near the one labelled above it is not
 * labelled (the last always is) */
#define RGB_STATION 0xb4b4b4
#define STATION_LABEL_GAP_PX 26
#define STATION_LABEL_DX_PX 8   /* the labels' right end left of the graph */
#define STATION_NAME_DY_PX 1    /* the name's baseline above the line */
#define STATION_KM_DY_PX 3      /* the km's top below it */
#define STATION_FONT_PX 13      /* the name, shrunk to fit left of the graph ... */
#define STATION_FONT_MIN_PX 8   /* ... down to this size */
#define STATION_NAME_MARGIN_PX 24 /* left of the names */
/* the schedule: dashed, a circle at each time, the minute beside it */
#define SCHEDULE_LINE_PX 1.6
#define SCHEDULE_MARKER_PX 4    /* the circle's radius */
#define TIME_LABEL_DX_PX 7      /* the minute right of a departure, left of an arrival */
#define TIME_LABEL_DY_PX 5      /* below a departure, above an arrival */

/* round time steps, in minutes */
static const double steps_min[] = {1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 360, 720};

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
			const struct ts_pk_axes *a)
{
	const struct ts_timetable *tt = c->tt;
	double leave = tt->stops[0].depart_s;
	size_t row = 0;
	if (cr)
		cairo_move_to(cr, ts_pk_ax_x(a, leave), ts_pk_ax_y(a, tt_pos(c, 0)));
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
				cairo_line_to(cr, ts_pk_ax_x(a, leave + w->t_s - t_dep),
					      ts_pk_ax_y(a, w->s_m));
		}
		arrive = leave + (t_arr - t_dep);
		if (cr)
			cairo_line_to(cr, ts_pk_ax_x(a, arrive), ts_pk_ax_y(a, tt_pos(c, k + 1)));
		if (k + 2 < tt->nstops) {
			double dwell = r->stops[k + 1].departure_s - r->stops[k + 1].arrival_s;
			leave = fmax(tt->stops[k + 1].depart_s, arrive + dwell);
			if (cr)
				cairo_line_to(cr, ts_pk_ax_x(a, leave), ts_pk_ax_y(a, tt_pos(c, k + 1)));
		}
	}
	return arrive;
}

/* A time of day hh:mm as a tick label. */
static void clock_hm(char *buf, size_t n, double s, double step)
{
	(void)step;
	long m = lround(s / 60);
	snprintf(buf, n, "%02ld:%02ld", (m / 60) % 24, m % 60);
}

static void tt_title(cairo_t *cr, const struct tt_ctx *c)
{
	char head[256], sub[1024];
	snprintf(head, sizeof head, "Timetable: %s", c->tt->name);
	snprintf(sub, sizeof sub, "%s; train %s (%.1f t)", c->rt->name, c->t->spec,
		 c->t->mass_kg / 1000);
	ts_pk_title(cr, TITLE_X_PX, TS_PLOT_TIMETABLE_W_PX - 2 * TITLE_X_PX, head, sub);
}

/* The graph's axes: from the first departure to the last arrival,
 * scheduled or run, across, the stops' positions down; the time step. */
static struct ts_pk_axes tt_axes(const struct tt_ctx *c, double *tstep)
{
	const struct ts_timetable *tt = c->tt;
	double t0 = tt->stops[0].depart_s, t1 = tt->stops[tt->nstops - 1].arrive_s;
	for (int i = 0; i < 2; i++)
		if (c->runs[i])
			t1 = fmax(t1, run_clock(c, c->runs[i], NULL, NULL));
	double span = t1 - t0;
	if (!(span > 0))
		span = TIME_MIN_SPAN_S;
	const size_t nsteps = sizeof steps_min / sizeof steps_min[0];
	*tstep = steps_min[nsteps - 1] * 60;
	for (size_t i = 0; i < nsteps; i++)
		if (span / (steps_min[i] * 60) <= TIME_TICKS) {
			*tstep = steps_min[i] * 60;
			break;
		}
	double p0 = tt_pos(c, 0), p1 = tt_pos(c, tt->nstops - 1);
	double pp = DISTANCE_MARGIN * fmax(p1 - p0, 1);
	struct ts_pk_axes a = {LEFT_PX, TOP_PX, TS_PLOT_TIMETABLE_W_PX - RIGHT_MARGIN_PX, BOTTOM_PX,
			       t0 - TIME_MARGIN * span, t1 + TIME_MARGIN * span, p0 - pp, p1 + pp, 1};
	return a;
}

/* Distance ticks in km at the right, and the axis title. */
static void distance_axis(cairo_t *cr, const struct ts_pk_axes *a)
{
	double dstep = ts_pk_nice_step((a->ymax - a->ymin) / 1000, DISTANCE_TICKS);
	struct ts_pk_axes km = *a;
	km.ymin /= 1000;
	km.ymax /= 1000;
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	for (long k = ts_pk_tick_first(km.ymin, dstep); k <= ts_pk_tick_last(km.ymax, dstep); k++) {
		char buf[32];
		ts_pk_label_number(buf, sizeof buf, (double)k * dstep, dstep);
		ts_pk_tick_right(cr, a, ts_pk_crisp(ts_pk_ax_y(&km, (double)k * dstep)), buf);
	}
	ts_pk_ylabel_right(cr, a, DISTANCE_TITLE_DX_PX, "distance (km)");
}

/* The stations: a line across with the name and km at the left. */
static void stations(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
{
	const struct ts_timetable *tt = c->tt;
	double last_y = -1e9;
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_crisp(ts_pk_ax_y(a, tt_pos(c, k)));
		ts_pk_rgb(cr, RGB_STATION);
		cairo_set_line_width(cr, PK_HAIRLINE_PX);
		cairo_move_to(cr, a->x0, y);
		cairo_line_to(cr, a->x1, y);
		cairo_stroke(cr);
		ts_pk_tick_left(cr, a, y);
		if (y - last_y < STATION_LABEL_GAP_PX && k + 1 < tt->nstops)
			continue;
		char buf[32];
		snprintf(buf, sizeof buf, "%.1f km", tt_pos(c, k) / 1000);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_fit_font(cr, tt->stops[k].name, STATION_FONT_PX, STATION_FONT_MIN_PX, 1,
			       LEFT_PX - STATION_NAME_MARGIN_PX);
		double x = a->x0 - STATION_LABEL_DX_PX;
		ts_pk_text(cr, x, y - STATION_NAME_DY_PX, 1, 1, tt->stops[k].name);
		ts_pk_rgb(cr, PK_RGB_SUBTLE);
		ts_pk_font(cr, PK_FONT_NOTE_PX, 0);
		ts_pk_text(cr, x, y + STATION_KM_DY_PX, 1, 0, buf);
		last_y = y;
	}
}

/* The schedule: straight between the scheduled times, a circle at each
 * with its minute (arrivals left above, departures right below). */
static void schedule(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
{
	const struct ts_timetable *tt = c->tt;
	ts_pk_rgb(cr, TS_PLOT_RGB_SCHEDULE);
	cairo_set_line_width(cr, SCHEDULE_LINE_PX);
	cairo_set_dash(cr, ts_pk_dash, 2, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_ax_y(a, tt_pos(c, k));
		if (k == 0) {
			cairo_move_to(cr, ts_pk_ax_x(a, tt->stops[k].depart_s), y);
			continue;
		}
		cairo_line_to(cr, ts_pk_ax_x(a, tt->stops[k].arrive_s), y);
		if (!isnan(tt->stops[k].depart_s))
			cairo_line_to(cr, ts_pk_ax_x(a, tt->stops[k].depart_s), y);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	ts_pk_font(cr, PK_FONT_NOTE_PX, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_ax_y(a, tt_pos(c, k));
		for (int dep = 0; dep < 2; dep++) {
			double ts = dep ? tt->stops[k].depart_s : tt->stops[k].arrive_s;
			if (isnan(ts))
				continue;
			double x = ts_pk_ax_x(a, ts);
			ts_pk_circle(cr, x, y, SCHEDULE_MARKER_PX, TS_PLOT_RGB_SCHEDULE,
				     SCHEDULE_LINE_PX);
			char buf[16];
			ts_clock(buf, sizeof buf, ts);
			ts_pk_rgb(cr, PK_RGB_TEXT);
			double dx = TIME_LABEL_DX_PX, dy = TIME_LABEL_DY_PX;
			if (dep)
				ts_pk_text_boxed(cr, x + dx, y + dy, 0, 0, buf);
			else
				ts_pk_text_boxed(cr, x - dx, y - dy, 1, 1, buf);
		}
	}
}

static void draw_timetable(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct tt_ctx *c = vctx;
	tt_title(cr, c);
	double tstep;
	struct ts_pk_axes a = tt_axes(c, &tstep);
	ts_pk_grid_x(cr, &a, tstep, clock_hm);
	ts_pk_xlabel(cr, &a, "time (hh:mm)");
	distance_axis(cr, &a);
	stations(cr, &a, c);

	ts_pk_clip_to(cr, &a);
	static const unsigned col[2] = {TS_PLOT_RGB_MINIMUM, TS_PLOT_RGB_ECO};
	for (int i = 0; i < 2; i++) {
		if (!c->runs[i])
			continue;
		ts_pk_rgb(cr, col[i]);
		cairo_set_line_width(cr, PK_DATA_LINE_PX);
		run_clock(c, c->runs[i], cr, &a);
		cairo_stroke(cr);
	}
	schedule(cr, &a, c);
	static const struct ts_pk_legend_entry le[3] = {
		{"scheduled", TS_PLOT_RGB_SCHEDULE, SCHEDULE_LINE_PX, PK_SWATCH_DASHED},
		{"minimum-time run", TS_PLOT_RGB_MINIMUM, PK_DATA_LINE_PX, PK_SWATCH_LINE},
		{"eco run (driven)", TS_PLOT_RGB_ECO, PK_DATA_LINE_PX, PK_SWATCH_LINE}};
	ts_pk_legend(cr, &a, le, c->runs[1] ? 3 : 2, 0, 1);
	cairo_restore(cr);
	ts_pk_frame(cr, &a);
	lay->nareas = 1;
	ts_pk_area_of(&a, &lay->area[0]);
}

enum ts_status ts_plot_timetable(const char *path, const struct ts_timetable *tt,
				 const struct ts_route *route, const struct ts_train *train,
				 const struct ts_sim_result *minimum,
				 const struct ts_sim_result *eco, struct ts_plot_layout *layout,
				 struct ts_tmp_table *tmps, struct ts_err *e)
{
	if (ts_plot_format_of(path) == TS_PLOT_UNKNOWN)
		return ts_pk_unknown_format(path, e);
	if (tt->nstops < 2)
		return ts_err_set(e, TS_ERR_INPUT, "%s: the timetable has fewer than two stops",
				  path);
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
	return ts_pk_render(path, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX, draw_timetable,
			    &c, layout, tmps, e);
}
