/* plot_timetable.c - the time-distance graph of a timetable: distance
 * down the side, time across, the scheduled times and the recorded runs on
 * the clock, each departing no earlier than scheduled. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "plot_kit.h"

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
				cairo_line_to(cr, ts_pk_ax_x(a, leave + w->t_s - t_dep), ts_pk_ax_y(a, w->s_m));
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
	ts_pk_title(cr, 24, TS_PLOT_TIMETABLE_W_PX - 48, head, sub);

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
	struct ts_pk_axes a = {L, 84, R, 716, t0 - 0.03 * span, t1 + 0.03 * span, p0 - pp, p1 + pp, 1};

	/* time grid, labelled at the bottom */
	ts_pk_font(cr, 12, 0);
	for (long k = ts_pk_tick_first(a.xmin, tstep); k <= ts_pk_tick_last(a.xmax, tstep); k++) {
		double x = floor(ts_pk_ax_x(&a, (double)k * tstep)) + 0.5;
		ts_pk_rgb(cr, PK_RGB_GRID);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, x, a.y0);
		cairo_line_to(cr, x, a.y1);
		cairo_stroke(cr);
		ts_pk_rgb(cr, PK_RGB_FRAME);
		cairo_move_to(cr, x, a.y1);
		cairo_line_to(cr, x, a.y1 + 4);
		cairo_stroke(cr);
		char buf[16];
		clock_hm(buf, sizeof buf, (double)k * tstep);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, x, a.y1 + 8, 0.5, 0, buf);
	}
	ts_pk_font(cr, 13, 0);
	ts_pk_text(cr, (a.x0 + a.x1) / 2, a.y1 + 34, 0.5, 0, "time (hh:mm)");

	/* distance ticks at the right */
	double dstep = ts_pk_nice_step((a.ymax - a.ymin) / 1000, 10);
	struct ts_pk_axes km = a;
	km.ymin /= 1000;
	km.ymax /= 1000;
	ts_pk_font(cr, 12, 0);
	for (long k = ts_pk_tick_first(km.ymin, dstep); k <= ts_pk_tick_last(km.ymax, dstep); k++) {
		double y = floor(ts_pk_ax_y(&km, (double)k * dstep)) + 0.5;
		ts_pk_rgb(cr, PK_RGB_FRAME);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, a.x1, y);
		cairo_line_to(cr, a.x1 + 4, y);
		cairo_stroke(cr);
		char buf[32];
		ts_pk_number(buf, sizeof buf, (double)k * dstep, ts_pk_step_decimals(dstep));
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_text(cr, a.x1 + 7, y, 0, 0.5, buf);
	}
	ts_pk_font(cr, 13, 0);
	cairo_save(cr);
	cairo_translate(cr, a.x1 + 56, (a.y0 + a.y1) / 2);
	cairo_rotate(cr, PK_PI / 2);
	ts_pk_text(cr, 0, 0, 0.5, 0.5, "distance (km)");
	cairo_restore(cr);

	/* stations: a line across with the name and km at the left */
	double last_y = -1e9;
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = floor(ts_pk_ax_y(&a, tt_pos(c, k))) + 0.5;
		ts_pk_rgb(cr, 0xb4b4b4);
		cairo_set_line_width(cr, 1);
		cairo_move_to(cr, a.x0, y);
		cairo_line_to(cr, a.x1, y);
		cairo_stroke(cr);
		ts_pk_rgb(cr, PK_RGB_FRAME);
		cairo_move_to(cr, a.x0 - 4, y);
		cairo_line_to(cr, a.x0, y);
		cairo_stroke(cr);
		if (y - last_y < 26 && k + 1 < tt->nstops)
			continue;
		char buf[32];
		snprintf(buf, sizeof buf, "%.1f km", tt_pos(c, k) / 1000);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		ts_pk_fit_font(cr, tt->stops[k].name, 13, 8, 1, L - 24);
		ts_pk_text(cr, a.x0 - 8, y - 1, 1, 1, tt->stops[k].name);
		ts_pk_rgb(cr, PK_RGB_SUBTLE);
		ts_pk_font(cr, 11, 0);
		ts_pk_text(cr, a.x0 - 8, y + 3, 1, 0, buf);
		last_y = y;
	}

	ts_pk_clip_to(cr, &a);
	static const unsigned col[2] = {TS_PLOT_RGB_MINIMUM, TS_PLOT_RGB_ECO};
	for (int i = 0; i < 2; i++) {
		if (!c->runs[i])
			continue;
		ts_pk_rgb(cr, col[i]);
		cairo_set_line_width(cr, 2.6);
		run_clock(c, c->runs[i], cr, &a);
		cairo_stroke(cr);
	}
	/* the schedule: straight between the scheduled times, a circle at each */
	ts_pk_rgb(cr, TS_PLOT_RGB_SCHEDULE);
	cairo_set_line_width(cr, 1.6);
	cairo_set_dash(cr, ts_pk_dash, 2, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_ax_y(&a, tt_pos(c, k));
		if (k == 0) {
			cairo_move_to(cr, ts_pk_ax_x(&a, tt->stops[k].depart_s), y);
			continue;
		}
		cairo_line_to(cr, ts_pk_ax_x(&a, tt->stops[k].arrive_s), y);
		if (!isnan(tt->stops[k].depart_s))
			cairo_line_to(cr, ts_pk_ax_x(&a, tt->stops[k].depart_s), y);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	ts_pk_font(cr, 11, 0);
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_ax_y(&a, tt_pos(c, k));
		for (int dep = 0; dep < 2; dep++) {
			double ts = dep ? tt->stops[k].depart_s : tt->stops[k].arrive_s;
			if (isnan(ts))
				continue;
			double x = ts_pk_ax_x(&a, ts);
			cairo_arc(cr, x, y, 4, 0, 2 * PK_PI);
			ts_pk_rgb(cr, PK_RGB_WHITE);
			cairo_fill_preserve(cr);
			ts_pk_rgb(cr, TS_PLOT_RGB_SCHEDULE);
			cairo_set_line_width(cr, 1.6);
			cairo_stroke(cr);
			/* scheduled minute: arrivals left above, departures right below */
			char buf[16];
			ts_clock(buf, sizeof buf, ts);
			ts_pk_rgb(cr, PK_RGB_TEXT);
			if (dep)
				ts_pk_text_boxed(cr, x + 7, y + 5, 0, 0, buf);
			else
				ts_pk_text_boxed(cr, x - 7, y - 5, 1, 1, buf);
		}
	}
	struct ts_pk_legend_entry le[3] = {
		{"scheduled", TS_PLOT_RGB_SCHEDULE, 1.6, 1},
		{"minimum-time run", TS_PLOT_RGB_MINIMUM, 2.6, 0},
		{"eco run (driven)", TS_PLOT_RGB_ECO, 2.6, 0}};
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
	return ts_pk_render(path, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX, draw_timetable, &c,
		      layout, tmps, e);
}
