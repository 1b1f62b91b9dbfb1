/* plot_timetable.c - the time-distance graph of a checked timetable:
 * distance down the side, time across, the stops served and passed, the
 * scheduled and passing times and the recorded runs on the check's clock,
 * the blocking-time stairs under them, infeasible sections and late
 * arrivals and passes marked; under it the driven run's delay at each
 * arrival and timed pass on the same time axis. */
#include <math.h>
#include <stdio.h>

#include "internal.h"
#include "plot_kit.h"

/* Layout in px from the top-left corner: the graph, and under it the
 * delay strip on the same time axis, the times and the axis title below */
#define LEFT_PX 170             /* the graph's left edge: the station names left of it */
#define RIGHT_MARGIN_PX 72      /* right of it the distance axis */
#define TOP_PX 84               /* room above for the title */
#define BOTTOM_PX 680           /* the graph's bottom edge */
#define STRIP_GAP_PX 18         /* between the graph and the delay strip */
#define STRIP_H_PX 110          /* the delay strip's height (its bottom 808 px: 92 px
				   left for the times and the axis title) */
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
/* a stop passed: its line lighter and dotted, its name "NAME (pass)"
 * smaller and grey; labelled when clear of the station labelled above it
 * and of the served stop below it (which keeps its label) */
static const double pass_dots[2] = {2, 3}; /* on, off in px */
/* the schedule: dashed, a circle at each time, the minute beside it */
#define SCHEDULE_LINE_PX 1.6
#define SCHEDULE_MARKER_PX 4    /* the circle's radius */
#define TIME_LABEL_DX_PX 7      /* the minute right of a departure, left of an arrival */
#define TIME_LABEL_DY_PX 5      /* below a departure, above an arrival */
#define PASS_MARKER_PX 3        /* a passing time's circle (its minute right above it,
				   left below when the pass is late) */
/* an infeasible section: its scheduled line in the warning colour instead,
 * the seconds it lacks left of its middle; a late arrival: a circle where
 * the driven run arrives, the seconds late right above it (left below where
 * that would leave the graph) */
#define INFEASIBLE_LINE_PX 2.6
#define MARK_LABEL_DX_PX 8
#define MARK_LABEL_DY_PX 5
#define LATE_SHOWN_S 0.05       /* late as the text table says it: to the tenth of a
				   second (an eco run on time may overrun by a rounding) */
#define LATE_MARKER_PX 5        /* the circle's radius */
#define LATE_MARKER_LINE_PX 2
/* the delay strip: 0 to a round step above the largest delay (at most
 * DELAY_TICKS steps; DELAY_EMPTY_S with nothing late), a share of that
 * below zero so the zero line stands clear of the frame; a bar for each
 * late arrival or timed pass, a grey tick on the zero line for each on
 * time */
#define DELAY_TICKS 3
#define DELAY_EMPTY_S 10
#define DELAY_UNDER_ZERO 0.1
#define DELAY_BAR_W_PX 10
#define DELAY_TICK_H_PX 10      /* the on-time tick's height, centred on zero */
#define DELAY_YLABEL_DX_PX 52   /* the upright axis title left of the strip */
/* the blocking-time stairs: each block section's box filled in
 * TS_PLOT_RGB_BLOCKING at TS_PLOT_BAND_ALPHA (the legend's band swatch)
 * on whole pixels, so that boxes meeting at a signal do not overlap, and
 * outlined by a hairline at STAIRS_EDGE_ALPHA; a block not cleared dashed
 * (ts_pk_dash) on its three known sides; each signal a tick of
 * SIGNAL_TICK_PX inside the graph's right edge, by the distance axis */
#define STAIRS_EDGE_ALPHA 0.55
#define SIGNAL_TICK_PX 7

/* round time steps, in minutes */
static const double steps_min[] = {1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 360, 720};

struct tt_ctx {
	const struct ts_timetable *tt;
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_tt_check *chk;
	const struct ts_sim_result *runs[2];   /* minimum, eco (or NULL) */
	const double *departs[2];              /* their clock departures (the check's) */
};

static double tt_pos(const struct tt_ctx *c, size_t k)
{
	return c->rt->stops[c->tt->stops[k].route_stop].at_m;
}

/* The route's pass @k has a passing time in the timetable. */
static int timed(const struct tt_ctx *c, size_t k)
{
	return !isnan(c->chk->passes[k].scheduled_s);
}

/* The driven run passes the route's pass @k after its passing time. */
static int late_pass(const struct tt_ctx *c, size_t k)
{
	return timed(c, k) && c->chk->passes[k].late_s >= LATE_SHOWN_S;
}

/* Walk run @i on the clock: it leaves each stop at the check's departure
 * (on time, or after the least dwell when late) and each section takes as
 * long as in the run.  With @cr, adds the run (clock s across, position m
 * down) to the path; returns the clock time of the last arrival. */
static double run_clock(const struct tt_ctx *c, int i, cairo_t *cr, const struct ts_pk_axes *a)
{
	const struct ts_timetable *tt = c->tt;
	const struct ts_sim_result *r = c->runs[i];
	double leave = c->departs[i][0];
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
			leave = fmax(arrive, c->departs[i][k + 1]);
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

/* Block @b can be drawn: it has a start, and an end after it when
 * cleared. */
static int drawn(const struct ts_block *b)
{
	return isfinite(b->start_s) && isfinite(b->from_m) && isfinite(b->to_m) &&
	       (!b->cleared || (isfinite(b->end_s) && b->end_s >= b->start_s));
}

/* The graph's axes: from the first departure to the last arrival,
 * scheduled or run, across, the stops' positions down, each widened to
 * hold the blocking-time stairs; the time step. */
static struct ts_pk_axes tt_axes(const struct tt_ctx *c, double *tstep)
{
	const struct ts_timetable *tt = c->tt;
	const struct ts_blocking *b = &c->chk->blocking;
	double t0 = tt->stops[0].depart_s, t1 = tt->stops[tt->nstops - 1].arrive_s;
	double p0 = tt_pos(c, 0), p1 = tt_pos(c, tt->nstops - 1);
	for (int i = 0; i < 2; i++)
		if (c->runs[i])
			t1 = fmax(t1, run_clock(c, i, NULL, NULL));
	/* the stairs: the first box begins before the departure (setup and
	 * reaction), a block may reach past the first or the last stop */
	for (size_t k = 0; k < b->nblocks; k++) {
		if (!drawn(&b->blocks[k]))
			continue;
		t0 = fmin(t0, b->blocks[k].start_s);
		if (b->blocks[k].cleared)
			t1 = fmax(t1, b->blocks[k].end_s);
		p0 = fmin(p0, b->blocks[k].from_m);
		p1 = fmax(p1, b->blocks[k].to_m);
	}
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

/* A station's line across the graph @a at height @y with its tick at the
 * left: a stop served in the station grey, a stop passed lighter and
 * dotted. */
static void station_line(cairo_t *cr, const struct ts_pk_axes *a, double y, int pass)
{
	ts_pk_rgb(cr, pass ? PK_RGB_PASS : RGB_STATION);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	if (pass)
		cairo_set_dash(cr, pass_dots, 2, 0);
	cairo_move_to(cr, a->x0, y);
	cairo_line_to(cr, a->x1, y);
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	ts_pk_tick_left(cr, a, y);
}

/* A station's name above its line at @y left of the graph, its chainage
 * below: a stop served in bold, a stop passed as "NAME (pass)" smaller and
 * grey. */
static void station_label(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c,
			  double y, const char *name, double at_m, int pass)
{
	char label[96], km[32];
	snprintf(label, sizeof label, pass ? "%s (pass)" : "%s", name);
	snprintf(km, sizeof km, "%.1f km", ts_route_chainage(c->rt, at_m) / 1000);
	double x = a->x0 - STATION_LABEL_DX_PX;
	ts_pk_rgb(cr, pass ? PK_RGB_SUBTLE : PK_RGB_TEXT);
	ts_pk_fit_font(cr, label, pass ? PK_FONT_NOTE_PX : STATION_FONT_PX, STATION_FONT_MIN_PX,
		       !pass, LEFT_PX - STATION_NAME_MARGIN_PX);
	ts_pk_text(cr, x, y - STATION_NAME_DY_PX, 1, 1, label);
	ts_pk_rgb(cr, PK_RGB_SUBTLE);
	ts_pk_font(cr, PK_FONT_NOTE_PX, 0);
	ts_pk_text(cr, x, y + STATION_KM_DY_PX, 1, 0, km);
}

/* The stations: the stops served and, between them, the route's stops
 * passed, each a line across with its name and chainage at the left.  A
 * stop served this near the one served labelled above it is not labelled
 * (the last always is); a stop passed is labelled when as far from the
 * station labelled above it and from the next stop served, if that is. */
static void stations(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
{
	const struct ts_timetable *tt = c->tt;
	const struct ts_route *rt = c->rt;
	double last_y = -1e9, last_any_y = -1e9;
	for (size_t k = 0; k < tt->nstops; k++) {
		double y = ts_pk_crisp(ts_pk_ax_y(a, tt_pos(c, k)));
		station_line(cr, a, y, 0);
		if (y - last_y >= STATION_LABEL_GAP_PX || k + 1 == tt->nstops) {
			station_label(cr, a, c, y, tt->stops[k].name, tt_pos(c, k), 0);
			last_y = last_any_y = y;
		}
		if (k + 1 == tt->nstops)
			break;
		double y_next = ts_pk_crisp(ts_pk_ax_y(a, tt_pos(c, k + 1)));
		int next_labelled = y_next - last_y >= STATION_LABEL_GAP_PX || k + 2 == tt->nstops;
		size_t first, np = ts_route_section_passes(rt, k, &first);
		for (size_t j = first; j < first + np; j++) {
			double yp = ts_pk_crisp(ts_pk_ax_y(a, rt->passes[j].at_m));
			station_line(cr, a, yp, 1);
			if (yp - last_any_y < STATION_LABEL_GAP_PX ||
			    (next_labelled && y_next - yp < STATION_LABEL_GAP_PX))
				continue;
			station_label(cr, a, c, yp, rt->passes[j].name, rt->passes[j].at_m, 1);
			last_any_y = yp;
		}
	}
}

/* The blocking-time stairs of the driven run, under the runs: each block
 * a box from its start to its end across and from its entry to its exit
 * signal down, a block not cleared open to the graph's right edge with a
 * dashed outline; a tick for each signal at the right edge.  Returns the
 * blocks drawn, the ones not cleared into *@nopen. */
static size_t stairs(cairo_t *cr, const struct ts_pk_axes *a, const struct ts_blocking *b,
		     size_t *nopen)
{
	size_t n = 0;
	*nopen = 0;
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	for (size_t k = 0; k < b->nblocks; k++) {
		const struct ts_block *bl = &b->blocks[k];
		if (!drawn(bl))
			continue;
		n++;
		double xa = floor(ts_pk_ax_x(a, bl->start_s)), ya = floor(ts_pk_ax_y(a, bl->from_m));
		double yb = floor(ts_pk_ax_y(a, bl->to_m));
		double xb = bl->cleared ? floor(ts_pk_ax_x(a, bl->end_s)) : ceil(a->x1);
		ts_pk_rgba(cr, TS_PLOT_RGB_BLOCKING, TS_PLOT_BAND_ALPHA);
		cairo_rectangle(cr, xa, ya, xb - xa, yb - ya);
		cairo_fill(cr);
		/* the hairlines on the pixels just inside the box */
		double h = PK_HAIRLINE_PX / 2.0;
		ts_pk_rgba(cr, TS_PLOT_RGB_BLOCKING, STAIRS_EDGE_ALPHA);
		if (bl->cleared) {
			cairo_rectangle(cr, xa + h, ya + h, xb - xa - 2 * h, yb - ya - 2 * h);
		} else {
			(*nopen)++;
			cairo_set_dash(cr, ts_pk_dash, 2, 0);
			cairo_move_to(cr, xb, ya + h);
			cairo_line_to(cr, xa + h, ya + h);
			cairo_line_to(cr, xa + h, yb - h);
			cairo_line_to(cr, xb, yb - h);
		}
		cairo_stroke(cr);
		cairo_set_dash(cr, NULL, 0, 0);
	}
	ts_pk_rgb(cr, TS_PLOT_RGB_BLOCKING);
	for (size_t k = 0; k < b->nblocks; k++) {
		const struct ts_block *bl = &b->blocks[k];
		if (!drawn(bl))
			continue;
		for (int end = 0; end < 2; end++) {
			double y = ts_pk_crisp(ts_pk_ax_y(a, end ? bl->to_m : bl->from_m));
			cairo_move_to(cr, a->x1 - SIGNAL_TICK_PX, y);
			cairo_line_to(cr, a->x1, y);
		}
	}
	cairo_stroke(cr);
	return n;
}

/* Section @i of the check is scheduled faster than the train can run it. */
static int infeasible(const struct tt_ctx *c, size_t i)
{
	return c->chk->sections[i].scheduled_s < c->chk->sections[i].eco.minimum_s;
}

/* The driven run arrives late at the end of section @i. */
static int late(const struct tt_ctx *c, size_t i)
{
	return c->chk->sections[i].late_s >= LATE_SHOWN_S;
}

/* Section @i on the schedule: to each of its passing times, in running
 * order, on the path (the arrival is the caller's). */
static void pass_points(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c,
			size_t i)
{
	size_t first, np = ts_route_section_passes(c->rt, i, &first);
	for (size_t j = first; j < first + np; j++)
		if (timed(c, j))
			cairo_line_to(cr, ts_pk_ax_x(a, c->chk->passes[j].scheduled_s),
				      ts_pk_ax_y(a, c->chk->passes[j].position_m));
}

/* The scheduled clock time at position @x_m of section @i: straight
 * between its departure, its passing times and its arrival. */
static double scheduled_at(const struct tt_ctx *c, size_t i, double x_m)
{
	const struct ts_timetable *tt = c->tt;
	double t0 = tt->stops[i].depart_s, p0 = tt_pos(c, i);
	size_t first, np = ts_route_section_passes(c->rt, i, &first);
	for (size_t j = first; j <= first + np; j++) {
		double t1 = tt->stops[i + 1].arrive_s, p1 = tt_pos(c, i + 1);
		if (j < first + np) {
			if (!timed(c, j))
				continue;
			t1 = c->chk->passes[j].scheduled_s;
			p1 = c->chk->passes[j].position_m;
		}
		if (x_m <= p1 || j == first + np)
			return p1 > p0 ? t0 + (t1 - t0) * (x_m - p0) / (p1 - p0) : t1;
		t0 = t1;
		p0 = p1;
	}
	return t0;
}

/* The schedule: straight between the scheduled and passing times, dashed,
 * but for the infeasible sections, drawn by infeasible_lines. */
static void schedule_line(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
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
		if (infeasible(c, k - 1)) {
			cairo_move_to(cr, ts_pk_ax_x(a, tt->stops[k].arrive_s), y);
		} else {
			pass_points(cr, a, c, k - 1);
			cairo_line_to(cr, ts_pk_ax_x(a, tt->stops[k].arrive_s), y);
		}
		if (!isnan(tt->stops[k].depart_s))
			cairo_line_to(cr, ts_pk_ax_x(a, tt->stops[k].depart_s), y);
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

/* The scheduled line of each infeasible section in the warning colour;
 * returns how many there are. */
static size_t infeasible_lines(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
{
	const struct ts_timetable *tt = c->tt;
	size_t n = 0;
	ts_pk_rgb(cr, TS_PLOT_RGB_INFEASIBLE);
	cairo_set_line_width(cr, INFEASIBLE_LINE_PX);
	cairo_set_dash(cr, ts_pk_dash, 2, 0);
	for (size_t i = 0; i < c->chk->nsections; i++) {
		if (!infeasible(c, i))
			continue;
		cairo_move_to(cr, ts_pk_ax_x(a, tt->stops[i].depart_s), ts_pk_ax_y(a, tt_pos(c, i)));
		pass_points(cr, a, c, i);
		cairo_line_to(cr, ts_pk_ax_x(a, tt->stops[i + 1].arrive_s),
			      ts_pk_ax_y(a, tt_pos(c, i + 1)));
		cairo_stroke(cr);
		n++;
	}
	cairo_set_dash(cr, NULL, 0, 0);
	return n;
}

/* A circle at each scheduled time with its minute (arrivals left above,
 * departures right below), a smaller one at each passing time (right above
 * it, left below when the pass is late: delay_marks labels right above). */
static void schedule_times(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c)
{
	const struct ts_timetable *tt = c->tt;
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
	for (size_t k = 0; k < c->chk->npasses; k++) {
		if (!timed(c, k))
			continue;
		const struct ts_tt_pass_check *p = &c->chk->passes[k];
		double x = ts_pk_ax_x(a, p->scheduled_s), y = ts_pk_ax_y(a, p->position_m);
		ts_pk_circle(cr, x, y, PASS_MARKER_PX, TS_PLOT_RGB_SCHEDULE, SCHEDULE_LINE_PX);
		char buf[16];
		ts_clock(buf, sizeof buf, p->scheduled_s);
		ts_pk_rgb(cr, PK_RGB_TEXT);
		if (late_pass(c, k))
			ts_pk_text_boxed(cr, x - TIME_LABEL_DX_PX, y + TIME_LABEL_DY_PX, 1, 0, buf);
		else
			ts_pk_text_boxed(cr, x + TIME_LABEL_DX_PX, y - TIME_LABEL_DY_PX, 0, 1, buf);
	}
}

/* A late mark: a circle where the driven run is at @x, @y, and @late_s
 * right above it (left below where that would leave the graph). */
static void late_mark(cairo_t *cr, const struct ts_pk_axes *a, double x, double y, double late_s)
{
	char buf[48];
	ts_pk_circle(cr, x, y, LATE_MARKER_PX, TS_PLOT_RGB_LATE, LATE_MARKER_LINE_PX);
	snprintf(buf, sizeof buf, "+%.1f s late", late_s);
	ts_pk_rgb(cr, TS_PLOT_RGB_LATE);
	if (x + MARK_LABEL_DX_PX + ts_pk_text_width(cr, buf) <= a->x1)
		ts_pk_text_boxed(cr, x + MARK_LABEL_DX_PX, y - MARK_LABEL_DY_PX, 0, 1, buf);
	else
		ts_pk_text_boxed(cr, x - MARK_LABEL_DX_PX, y + MARK_LABEL_DY_PX, 1, 0, buf);
}

/* The marks of delay: the seconds each infeasible section lacks left of
 * the middle of its scheduled line, and where the driven run arrives or
 * passes late a circle with the seconds late.  Counts the late arrivals
 * into *@nlate and the late passes into *@nlate_pass. */
static void delay_marks(cairo_t *cr, const struct ts_pk_axes *a, const struct tt_ctx *c,
			size_t *nlate, size_t *nlate_pass)
{
	const struct ts_tt_check *k = c->chk;
	*nlate = *nlate_pass = 0;
	ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
	for (size_t i = 0; i < k->nsections; i++) {
		if (infeasible(c, i)) {
			/* the middle in distance, on the line through the passing times */
			double pm = (tt_pos(c, i) + tt_pos(c, i + 1)) / 2;
			double xm = ts_pk_ax_x(a, scheduled_at(c, i, pm)), ym = ts_pk_ax_y(a, pm);
			char buf[48];
			snprintf(buf, sizeof buf, "-%.1f s",
				 k->sections[i].eco.minimum_s - k->sections[i].scheduled_s);
			ts_pk_rgb(cr, TS_PLOT_RGB_INFEASIBLE);
			ts_pk_text_boxed(cr, xm - MARK_LABEL_DX_PX, ym, 1, 0.5, buf);
		}
		if (!late(c, i))
			continue;
		(*nlate)++;
		late_mark(cr, a, ts_pk_ax_x(a, k->driven_arrival_s[i + 1]),
			  ts_pk_ax_y(a, tt_pos(c, i + 1)), k->sections[i].late_s);
	}
	for (size_t j = 0; j < k->npasses; j++) {
		if (!late_pass(c, j))
			continue;
		(*nlate_pass)++;
		late_mark(cr, a, ts_pk_ax_x(a, k->passes[j].driven_s),
			  ts_pk_ax_y(a, k->passes[j].position_m), k->passes[j].late_s);
	}
}

/* The delay strip's axes under the graph @g: the same time across, the
 * delay in s up from a little below zero; its step in s. */
static struct ts_pk_axes strip_axes(const struct ts_pk_axes *g, const struct tt_ctx *c,
				    double *dstep)
{
	double most = 0;
	for (size_t i = 0; i < c->chk->nsections; i++)
		if (late(c, i))
			most = fmax(most, c->chk->sections[i].late_s);
	for (size_t j = 0; j < c->chk->npasses; j++)
		if (late_pass(c, j))
			most = fmax(most, c->chk->passes[j].late_s);
	double top = most > 0 ? most : DELAY_EMPTY_S;
	*dstep = ts_pk_nice_step(top, DELAY_TICKS);
	top = (double)ts_pk_tick_first(top, *dstep) * *dstep;
	double y0 = g->y1 + STRIP_GAP_PX;
	struct ts_pk_axes s = {g->x0, y0, g->x1, y0 + STRIP_H_PX, g->xmin, g->xmax,
			       -DELAY_UNDER_ZERO * top, top, 0};
	return s;
}

/* A bar up to @late_s at clock time @t_s when at least LATE_SHOWN_S, else
 * a grey tick on the zero line at @y0. */
static void delay_bar(cairo_t *cr, const struct ts_pk_axes *s, double y0, double t_s,
		      double late_s)
{
	double x = ts_pk_ax_x(s, t_s);
	if (late_s >= LATE_SHOWN_S) {
		double top = ts_pk_ax_y(s, late_s);
		ts_pk_rgb(cr, TS_PLOT_RGB_LATE);
		cairo_rectangle(cr, x - DELAY_BAR_W_PX / 2.0, top, DELAY_BAR_W_PX, y0 - top);
		cairo_fill(cr);
	} else {
		double xc = ts_pk_crisp(x);
		ts_pk_rgb(cr, PK_RGB_STOP);
		cairo_move_to(cr, xc, y0 - DELAY_TICK_H_PX / 2.0);
		cairo_line_to(cr, xc, y0 + DELAY_TICK_H_PX / 2.0);
		cairo_stroke(cr);
	}
}

/* The delay strip: the driven run's delay at each arrival and each pass
 * with a passing time, a bar when late and a grey tick on the zero line
 * when on time; with nothing late, says so.  The times and the time axis's
 * title under it. */
static void delay_strip(cairo_t *cr, const struct ts_pk_axes *s, double tstep, double dstep,
			const struct tt_ctx *c, size_t nlate)
{
	const struct ts_tt_check *k = c->chk;
	ts_pk_grid_x(cr, s, tstep, clock_hm);
	ts_pk_grid_y(cr, s, dstep);
	ts_pk_xlabel(cr, s, "time (hh:mm)");
	ts_pk_ylabel(cr, s, DELAY_YLABEL_DX_PX, "delay (s)");
	ts_pk_clip_to(cr, s);
	double y0 = ts_pk_crisp(ts_pk_ax_y(s, 0));
	ts_pk_rgb(cr, PK_RGB_FRAME);
	cairo_set_line_width(cr, PK_HAIRLINE_PX);
	cairo_move_to(cr, s->x0, y0);
	cairo_line_to(cr, s->x1, y0);
	cairo_stroke(cr);
	for (size_t i = 0; i < k->nsections; i++)
		delay_bar(cr, s, y0, k->driven_arrival_s[i + 1], k->sections[i].late_s);
	for (size_t j = 0; j < k->npasses; j++)
		if (timed(c, j))
			delay_bar(cr, s, y0, k->passes[j].driven_s, k->passes[j].late_s);
	if (!nlate) {
		ts_pk_font(cr, PK_FONT_LABEL_PX, 0);
		ts_pk_rgb(cr, PK_RGB_SUBTLE);
		ts_pk_text_boxed(cr, (s->x0 + s->x1) / 2, (s->y0 + y0) / 2, 0.5, 0.5,
				 "on time at every stop");
	}
	cairo_restore(cr);
	ts_pk_frame(cr, s);
}

static void draw_timetable(cairo_t *cr, const void *vctx, struct ts_plot_layout *lay)
{
	const struct tt_ctx *c = vctx;
	tt_title(cr, c);
	double tstep, dstep;
	struct ts_pk_axes a = tt_axes(c, &tstep);
	struct ts_pk_axes s = strip_axes(&a, c, &dstep);
	ts_pk_grid_x(cr, &a, tstep, NULL);
	distance_axis(cr, &a);
	stations(cr, &a, c);

	ts_pk_clip_to(cr, &a);
	size_t nopen, nblocks = stairs(cr, &a, &c->chk->blocking, &nopen);
	static const unsigned col[2] = {TS_PLOT_RGB_MINIMUM, TS_PLOT_RGB_ECO};
	for (int i = 0; i < 2; i++) {
		if (!c->runs[i])
			continue;
		ts_pk_rgb(cr, col[i]);
		cairo_set_line_width(cr, PK_DATA_LINE_PX);
		run_clock(c, i, cr, &a);
		cairo_stroke(cr);
	}
	schedule_line(cr, &a, c);
	size_t ninfeasible = infeasible_lines(cr, &a, c);
	schedule_times(cr, &a, c);
	size_t nlate, nlate_pass, ntimed = 0;
	delay_marks(cr, &a, c, &nlate, &nlate_pass);
	for (size_t j = 0; j < c->chk->npasses; j++)
		ntimed += (size_t)timed(c, j);
	struct ts_pk_legend_entry le[8] = {
		{"scheduled", TS_PLOT_RGB_SCHEDULE, SCHEDULE_LINE_PX, PK_SWATCH_DASHED},
		{"minimum-time run", TS_PLOT_RGB_MINIMUM, PK_DATA_LINE_PX, PK_SWATCH_LINE}};
	size_t n = 2;
	if (c->runs[1])
		le[n++] = (struct ts_pk_legend_entry){"eco run (driven)", TS_PLOT_RGB_ECO,
						      PK_DATA_LINE_PX, PK_SWATCH_LINE};
	if (ntimed)
		le[n++] = (struct ts_pk_legend_entry){"passing time", TS_PLOT_RGB_SCHEDULE,
						      SCHEDULE_LINE_PX, PK_SWATCH_CIRCLE};
	if (ninfeasible)
		le[n++] = (struct ts_pk_legend_entry){"infeasible section (s lacking)",
						      TS_PLOT_RGB_INFEASIBLE, INFEASIBLE_LINE_PX,
						      PK_SWATCH_DASHED};
	if (nlate || nlate_pass)
		le[n++] = (struct ts_pk_legend_entry){
			!nlate_pass ? "late arrival (s late)"
			: !nlate    ? "late pass (s late)"
				    : "late arrival or pass (s late)",
			TS_PLOT_RGB_LATE, LATE_MARKER_LINE_PX, PK_SWATCH_CIRCLE};
	if (nblocks)
		le[n++] = (struct ts_pk_legend_entry){"blocking time (block sections)",
						      TS_PLOT_RGB_BLOCKING, PK_HAIRLINE_PX,
						      PK_SWATCH_BAND};
	if (nopen)
		le[n++] = (struct ts_pk_legend_entry){"block not cleared (no end)",
						      TS_PLOT_RGB_BLOCKING, PK_HAIRLINE_PX,
						      PK_SWATCH_DASHED};
	ts_pk_legend(cr, &a, le, n, 0, 1);
	cairo_restore(cr);
	ts_pk_frame(cr, &a);
	delay_strip(cr, &s, tstep, dstep, c, nlate + nlate_pass);
	lay->nareas = 2;
	ts_pk_area_of(&a, &lay->area[0]);
	ts_pk_area_of(&s, &lay->area[1]);
}

enum ts_status ts_plot_timetable(const char *path, const struct ts_timetable *tt,
				 const struct ts_route *route, const struct ts_train *train,
				 const struct ts_tt_check *chk, struct ts_plot_layout *layout,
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
	if (chk->nsections + 1 != tt->nstops || !chk->sections || !chk->driven_arrival_s ||
	    chk->npasses != route->npasses || (chk->npasses && !chk->passes))
		return ts_err_set(e, TS_ERR_INPUT, "%s: the check is not of this timetable", path);
	/* without eco the driven run is the minimum-time run */
	const struct ts_sim_result *runs[2] = {chk->eco ? &chk->fastest : &chk->driven,
					       chk->eco ? &chk->driven : NULL};
	for (int i = 0; i < 2; i++)
		if (runs[i] && (runs[i]->nstops != tt->nstops || runs[i]->ntrace < 2))
			return ts_err_set(e, TS_ERR_INPUT, "%s: the %s run does not match the timetable "
							   "or has no driving course", path,
					  i || !chk->eco ? "driven" : "minimum-time");
	struct tt_ctx c = {tt, route, train, chk, {runs[0], runs[1]},
			   {chk->minimum_departure_s, chk->driven_departure_s}};
	return ts_pk_render(path, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX, draw_timetable,
			    &c, layout, tmps, e);
}
