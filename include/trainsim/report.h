/* report.h - the results as trainsim prints and writes them: the text
 * summaries, JSON objects and CSV tables of a run, a timetable check and
 * the load and gradient tables, appended to a caller's struct ts_buf. */
#ifndef TRAINSIM_REPORT_H
#define TRAINSIM_REPORT_H

#include <stddef.h>

#include "trainsim/advice.h"
#include "trainsim/opt.h"
#include "trainsim/output.h"
#include "trainsim/pitch.h"
#include "trainsim/sim.h"
#include "trainsim/blocking.h"
#include "trainsim/stock.h"
#include "trainsim/timetable.h"

/* Every writer here appends to @b (init with TS_BUF_INIT, release with
 * ts_buf_release) and borrows its other arguments for the call only; an
 * allocation that fails sets b->failed and the text is incomplete, so a
 * caller checks that before using it.  Numbers leave SI here: km/h, kWh,
 * kN, t, km, as each key or column names them; a JSON number that is not
 * finite is null (ts_json_num). */

/* ---- pieces shared by the JSON objects (report_json.c) ---- */

/** "vehicle_files": {"ID": "FILE", ...}: the file each vehicle of @t was
 * read from, in train order, each vehicle once, into the open object @j. */
void ts_report_vehicle_files(struct ts_json *j, const struct ts_train *t);
/** The keys "direction": "forward", or "reverse" on a reversed route
 * (ts_route_reverse), and "route_length_m" (m; a position x of a reversed
 * run is the route's own chainage route_length_m - x, ts_route_chainage). */
void ts_report_direction(struct ts_json *j, const struct ts_route *rt);

/** "warnings": [...]: the @n sentences @w (a JSON list, empty when @n is
 * 0), into the open object @j. */
void ts_report_warnings(struct ts_json *j, int n, const char (*w)[TS_SIM_WARNING_LEN]);

/* ---- a run (`trainsim run`) ---- */

/**
 * What `trainsim run --dynamics` found, all borrowed: the stretches of the
 * run where an excitation meets a track resonance range or a mode of the
 * followed vehicle, and that vehicle's modes and pitch response.  A train
 * without a suspension block has @vehicle, @susp and @pitch NULL and no
 * modes.
 */
struct ts_run_dynamics {
	const char *vehicle;                 /* id of the followed vehicle */
	const struct ts_suspension *susp;    /* its suspension block */
	const struct ts_pitch_result *pitch; /* its pitch under the run's forces */
	size_t nmodes;
	const struct ts_mode *modes;         /* [nmodes]: its bounce and pitch modes */
	size_t nstretches;
	const struct ts_stretch *stretches;  /* [nstretches], along the run */
};

/**
 * The JSON object of `trainsim run --json` (and its summary.json) for the
 * run @r of @train over @route made with @opts (its phys.load_transfer adds
 * "load_transfer", a min_speed_mps > 0 the minimum-speed keys), with the
 * "dynamics" object of @dyn (NULL: none); a run driven by the advice @adv
 * (NULL: none) names its "advice_file" and gives each section its
 * "advice" (as the timetable's); with @blk (NULL: none) the "blocking"
 * times of its block sections.  Keys and units: docs/FORMATS.md.
 */
void ts_report_run_json(struct ts_buf *b, const struct ts_route *route,
			const struct ts_train *train, const struct ts_sim_opts *opts,
			const struct ts_sim_result *r, const struct ts_run_dynamics *dyn,
			const struct ts_advice_plan *adv, const struct ts_blocking *blk);

/** The text summary of `trainsim run` for the same run: totals, warnings,
 * the stops with their sections, then with @dyn the resonance stretches
 * and the pitch, with load transfer the adhesion limits at the start, and
 * with @adv the advice file and the table of its stretches, with @blk the
 * table of blocking times. */
void ts_report_run_text(struct ts_buf *b, const struct ts_route *route,
			const struct ts_train *train, const struct ts_sim_opts *opts,
			const struct ts_sim_result *r, const struct ts_run_dynamics *dyn,
			const struct ts_advice_plan *adv, const struct ts_blocking *blk);

/** The blocking times of @blk over @route as CSV: block, entry, exit,
 * from_m, to_m, start_s, end_s, blocking_s and the parts (s), cleared. */
void ts_report_blocking_csv(struct ts_buf *b, const struct ts_route *route,
			    const struct ts_blocking *blk);

/* ---- a timetable (`trainsim timetable`) ---- */

/** The JSON object of `trainsim timetable --json` (and its summary.json)
 * for check @c of timetable @tt over @route by @train: "energy_input_is",
 * "sections" (with the eco keys when @c was checked with eco: the figures
 * of the eco drive and its baselines, null with a "..._why" sentence where
 * a baseline found no drive on time, and the eco drive's "advice"; the
 * supplement keys when @tt requires one), "totals" (a baseline's energy
 * null where a section's is) and "stops" with their clock times, each in
 * s since midnight ("..._s") and beside it as "hh:mm:ss"; each section's
 * "late_s".  Keys and units: docs/FORMATS.md. */
void ts_report_timetable_json(struct ts_buf *b, const struct ts_timetable *tt,
			      const struct ts_route *route, const struct ts_train *train,
			      const struct ts_tt_check *c);

/** The text of `trainsim timetable`: one line per section (flagged
 * INFEASIBLE with the seconds it lacks, or short of its supplement, and
 * "late N s" when it arrives late by 0.05 s or more; a
 * baseline without a drive on time "-", with a note saying why), the
 * totals, the clock times at every stop, and with eco the table of the
 * driver advice of every section. */
void ts_report_timetable_text(struct ts_buf *b, const struct ts_timetable *tt,
			      const struct ts_route *route, const struct ts_train *train,
			      const struct ts_tt_check *c);

/* ---- one answer of `trainsim maxload` and `trainsim maxgrade` ---- */

/** What a maxload answer was asked, for its report (all borrowed). */
struct ts_maxload_query {
	const char *locos;            /* the traction units' spec (--train) */
	const char *wagon;            /* the wagon's id (--wagon) */
	int steady;                   /* 1: steady state at a speed on a gradient; 0: a route */
	int start;                    /* steady: the train must also start there (--start) */
	double speed_mps;             /* steady: the speed */
	double min_speed_mps;         /* route: the minimum-speed rule (0: none) */
	const char *check;            /* the spec of the train to check the answer with
					 (ts_report_maxload_check) */
	const struct ts_train *checked;  /* that train, for the JSON's vehicle files */
	const struct ts_route *route;    /* route: the route run (its direction in the
					    JSON); NULL for the steady state */
};

/** The spec "@locos + MASSt*@wagon" that checks a maxload answer of
 * @mass_kg, into @buf of @n bytes: the mass in t rounded down to six
 * significant digits, trailing zeros cut, so that the train is never
 * heavier than the answer (which lies on the feasible side of a sharp
 * boundary); report_text.c. */
void ts_report_maxload_check(char *buf, size_t n, const char *locos, const char *wagon,
			     double mass_kg);
/** The JSON object of `trainsim maxload --json` for answer @r to @q. */
void ts_report_maxload_json(struct ts_buf *b, const struct ts_maxload_query *q,
			    const struct ts_maxload_result *r);
/** The text of `trainsim maxload` for answer @r to @q. */
void ts_report_maxload_text(struct ts_buf *b, const struct ts_maxload_query *q,
			    const struct ts_maxload_result *r);

/** What a maxgrade answer was asked (borrowed): the train's spec as given
 * and the train; bank: over a bank (--length), start: from rest
 * (--start), neither: steady state at a speed. */
struct ts_maxgrade_query {
	const char *spec;
	const struct ts_train *train;
	int bank, start;
};
/** The JSON object of `trainsim maxgrade --json` for answer @r to @q. */
void ts_report_maxgrade_json(struct ts_buf *b, const struct ts_maxgrade_query *q,
			     const struct ts_maxgrade_result *r);
/** The text of `trainsim maxgrade` for answer @r to @q. */
void ts_report_maxgrade_text(struct ts_buf *b, const struct ts_maxgrade_query *q,
			     const struct ts_maxgrade_result *r);

/* ---- the load and gradient tables (`maxload --gradients --speeds`,
 * `maxgrade --speeds`) ---- */

/** The JSON object of a load table @t: its train, wagon, place and every
 * cell (a cell whose locomotives cannot haul: null mass and wagons,
 * limited_by "locomotives alone"), then the "vehicle_files" of @files
 * when not NULL (a train of the locomotives and one wagon). */
void ts_report_maxload_table_json(struct ts_buf *b, const struct ts_maxload_table *t,
				  const struct ts_train *files);
/** A load table as CSV, one row per cell (gradient, then speed). */
void ts_report_maxload_table_csv(struct ts_buf *b, const struct ts_maxload_table *t);
/** A load table as text: one row per gradient, one column per speed, each
 * cell mass, whole wagons and the letter of its limit, then the legend. */
void ts_report_maxload_table_text(struct ts_buf *b, const struct ts_maxload_table *t);

/** The JSON object of a gradient table @t (a speed without an answer:
 * null gradient and forces, limited_by "none"), with the "vehicle_files"
 * of @files when not NULL. */
void ts_report_maxgrade_table_json(struct ts_buf *b, const struct ts_maxgrade_table *t,
				   const struct ts_train *files);
/** A gradient table as CSV, one row per speed. */
void ts_report_maxgrade_table_csv(struct ts_buf *b, const struct ts_maxgrade_table *t);
/** A gradient table as text, one row per speed. */
void ts_report_maxgrade_table_text(struct ts_buf *b, const struct ts_maxgrade_table *t);

/* ---- the forces (`trainsim forces`) ---- */

/** The JSON object of `trainsim forces --json`: the forces @f of @t (from
 * ts_phys_forces under @o) at one speed on a curve of @radius_m (INFINITY:
 * straight, written as 0), an unlimited effort limit as null, and with
 * o->load_transfer each traction unit's load transfer. */
void ts_report_forces_json(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			   double radius_m, const struct ts_phys_opts *o);
/** The same as the text of `trainsim forces`. */
void ts_report_forces_text(struct ts_buf *b, const struct ts_train *t, const struct ts_forces *f,
			   double radius_m, const struct ts_phys_opts *o);
/** The tractive-effort diagram of @t under @o as CSV (`forces --table`):
 * one row per speed from @from_mps to @to_mps in steps of @step_mps, its
 * effort limits and available effort, and the resistance on each of the
 * @ng gradients @grads_permille on straight track; an unlimited limit is
 * an empty field. */
void ts_report_effort_csv(struct ts_buf *b, const struct ts_train *t, const struct ts_phys_opts *o,
			  double from_mps, double to_mps, double step_mps,
			  const double *grads_permille, int ng);

/* ---- text (report_text.c) ---- */

/** One line "warning" padded to @width columns, then the sentence, for
 * each of the @n warnings @w. */
void ts_report_text_warnings(struct ts_buf *b, int width, int n,
			     const char (*w)[TS_SIM_WARNING_LEN]);

/* ---- CSV (report_csv.c) ---- */

/**
 * The driving course of @r over @route (a run with record on; no rows
 * without) as CSV, the columns of `trainsim run --csv`: a header line, then
 * one line per trace row: t_s, s_m (the run's position), v_kmh, a_mps2,
 * regime, effort_kn, brake_kn, w_train_permille, w_gradient_permille,
 * w_curve_permille, power_kw, energy_kwh (cumulative input energy),
 * chainage_m (s_m in the route file's chainage, ts_route_chainage).
 */
void ts_report_course_csv(struct ts_buf *b, const struct ts_route *route,
			  const struct ts_sim_result *r);

/**
 * The driver advice of the @nsections sections of @route driven as
 * @drives (one per section; e.g. a timetable check's eco drives) as CSV
 * (`timetable --eco --advice-csv`, advice.csv of an --out set): the header
 * section,from_m,to_m,action,speed_kmh, then one row per stretch
 * (ts_advice_of_drive; section from 1; speed 0: the ceiling of a power or
 * hold stretch, none given for a coast); a section whose drive is no
 * advice has a # comment line instead, which says so.  ts_advice_load
 * reads it back.
 */
void ts_report_advice_csv(struct ts_buf *b, const struct ts_route *route,
			  const struct ts_drive *drives, size_t nsections);

/**
 * The sections of timetable check @c over @route as CSV (`timetable
 * --sections-csv FILE`, sections.csv of an --out set): the header
 * from,to,scheduled_s,allowed_s,minimum_s,driven_s,late_s,
 * energy_minimum_kwh,energy_driven_kwh,feasible,from_chainage_m,
 * to_chainage_m, then one row per section: its stops' names (quoted as
 * RFC 4180 where they hold a comma or a quote), the times in s (driven:
 * the eco drive with eco, else the minimum-time one), the input energies
 * in kWh, true or false, and its stops' chainage in the route file, m.
 */
void ts_report_sections_csv(struct ts_buf *b, const struct ts_route *route,
			    const struct ts_tt_check *c);

#endif
