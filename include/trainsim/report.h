/* report.h - the results as trainsim prints and writes them: the text
 * summaries, JSON objects and CSV tables of a run, a timetable check and
 * the load and gradient tables, appended to a caller's struct ts_buf. */
#ifndef TRAINSIM_REPORT_H
#define TRAINSIM_REPORT_H

#include <stddef.h>

#include "trainsim/output.h"
#include "trainsim/sim.h"
#include "trainsim/stock.h"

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

/** "warnings": [...]: the @n sentences @w (a JSON list, empty when @n is
 * 0), into the open object @j. */
void ts_report_warnings(struct ts_json *j, int n, const char (*w)[TS_SIM_WARNING_LEN]);

/* ---- text (report_text.c) ---- */

/** One line "warning" padded to @width columns, then the sentence, for
 * each of the @n warnings @w. */
void ts_report_text_warnings(struct ts_buf *b, int width, int n,
			     const char (*w)[TS_SIM_WARNING_LEN]);

/* ---- CSV (report_csv.c) ---- */

/**
 * The driving course of @r (a run with record on; no rows without) as CSV,
 * the columns of `trainsim run --csv`: a header line, then one line per
 * trace row: t_s, s_m, v_kmh, a_mps2, regime, effort_kn, brake_kn,
 * w_train_permille, w_gradient_permille, w_curve_permille, power_kw,
 * energy_kwh (cumulative input energy).
 */
void ts_report_course_csv(struct ts_buf *b, const struct ts_sim_result *r);

#endif
