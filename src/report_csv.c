/* report_csv.c - the CSV tables trainsim writes: the driving course of a
 * run (`run --csv`, `timetable --csv`, course.csv of an --out set). Every
 * column's unit is in its name. */
#include "trainsim/report.h"

void ts_report_course_csv(struct ts_buf *b, const struct ts_sim_result *r)
{
	ts_buf_printf(b, "t_s,s_m,v_kmh,a_mps2,regime,effort_kn,brake_kn,w_train_permille,"
			 "w_gradient_permille,w_curve_permille,power_kw,energy_kwh\n");
	for (size_t i = 0; i < r->ntrace; i++) {
		const struct ts_trace_row *w = &r->trace[i];
		ts_buf_printf(b, "%.4f,%.4f,%.4f,%.6f,%s,%.4f,%.4f,%.5f,%.5f,%.5f,%.3f,%.6f\n",
			      w->t_s, w->s_m, w->v_mps * 3.6, w->a_mps2, ts_regime_name(w->regime),
			      w->effort_N / 1000, w->brake_N / 1000, w->w_train_permille,
			      w->w_gradient_permille, w->w_curve_permille, w->power_W / 1000,
			      w->energy_J / 3.6e6);
	}
}
