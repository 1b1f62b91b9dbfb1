/* report_csv.c - the CSV tables trainsim writes: the driving course of a
 * run (`run --csv`, `timetable --csv`, course.csv of an --out set), the
 * driver advice (advice.csv), a timetable's sections (sections.csv) and
 * the load and gradient tables.  Every column's unit is in its name. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "trainsim/report.h"
#include "internal.h"

void ts_report_course_csv(struct ts_buf *b, const struct ts_route *rt,
			  const struct ts_sim_result *r)
{
	/* chainage_m last: readers take the older columns by their place */
	ts_buf_printf(b, "t_s,s_m,v_kmh,a_mps2,regime,effort_kn,brake_kn,w_train_permille,"
			 "w_gradient_permille,w_curve_permille,power_kw,energy_kwh,chainage_m\n");
	for (size_t i = 0; i < r->ntrace; i++) {
		const struct ts_trace_row *w = &r->trace[i];
		ts_buf_printf(b, "%.4f,%.4f,%.4f,%.6f,%s,%.4f,%.4f,%.5f,%.5f,%.5f,%.3f,%.6f,%.4f\n",
			      w->t_s, w->s_m, ts_kmh(w->v_mps), w->a_mps2, ts_regime_name(w->regime),
			      w->effort_N / 1000, w->brake_N / 1000, w->w_train_permille,
			      w->w_gradient_permille, w->w_curve_permille, w->power_W / 1000,
			      ts_kwh(w->energy_J), ts_route_chainage(rt, w->s_m));
	}
}

void ts_report_advice_csv(struct ts_buf *b, const struct ts_route *rt,
			  const struct ts_drive *drives, size_t ns)
{
	ts_buf_printf(b, "section,from_m,to_m,action,speed_kmh\n");
	for (size_t i = 0; i < ns && i + 1 < rt->nstops; i++) {
		struct ts_advice one;
		const struct ts_advice *a;
		size_t n = ts_advice_of_drive(&drives[i], rt->stops[i].at_m, rt->stops[i + 1].at_m,
					      &one, &a);
		if (!n) {
			char what[256], s0[200], s1[200];
			ts_advice_drive_phrase(what, sizeof what, &drives[i]);
			/* a comment, which the reader skips (the section is then
			 * driven in minimum time); the names escaped so that it
			 * stays one line */
			ts_escape_text(s0, sizeof s0, rt->stops[i].name);
			ts_escape_text(s1, sizeof s1, rt->stops[i + 1].name);
			ts_buf_printf(b, "# section %zu (%s - %s): the drive is no driver advice (%s)\n",
				      i + 1, s0, s1, what);
		}
		for (size_t k = 0; k < n; k++)
			if (!ts_advice_too_short(&a[k]))
				ts_buf_printf(b, "%zu,%.4f,%.4f,%s,%.4f\n", i + 1, a[k].from_m, a[k].to_m,
					      ts_action_name(a[k].action), a[k].speed_mps * 3.6);
	}
}

/* @s as one CSV field: as it is, or in double quotes (each quote doubled)
 * when it holds a comma, a quote or a line break (RFC 4180) */
static void csv_field(struct ts_buf *b, const char *s)
{
	if (!strpbrk(s, ",\"\r\n")) {
		ts_buf_printf(b, "%s", s);
		return;
	}
	ts_buf_printf(b, "\"");
	for (; *s; s++)
		ts_buf_printf(b, *s == '"' ? "\"\"" : "%c", *s);
	ts_buf_printf(b, "\"");
}

void ts_report_sections_csv(struct ts_buf *b, const struct ts_route *rt,
			    const struct ts_tt_check *c)
{
	ts_buf_printf(b, "from,to,scheduled_s,allowed_s,minimum_s,driven_s,late_s,"
			 "energy_minimum_kwh,energy_driven_kwh,feasible,from_chainage_m,"
			 "to_chainage_m\n");
	for (size_t i = 0; i < c->nsections && i + 1 < rt->nstops; i++) {
		const struct ts_tt_section *s = &c->sections[i];
		csv_field(b, rt->stops[i].name);
		ts_buf_printf(b, ",");
		csv_field(b, rt->stops[i + 1].name);
		ts_buf_printf(b, ",%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%s,%.4f,%.4f\n", s->scheduled_s,
			      s->allowed_s, s->eco.minimum_s, s->eco.eco_s, s->late_s,
			      ts_kwh(s->eco.energy_minimum_J), ts_kwh(s->eco.energy_eco_J),
			      s->scheduled_s >= s->eco.minimum_s ? "true" : "false",
			      ts_route_chainage(rt, rt->stops[i].at_m),
			      ts_route_chainage(rt, rt->stops[i + 1].at_m));
	}
}

void ts_report_maxload_table_csv(struct ts_buf *b, const struct ts_maxload_table *t)
{
	ts_buf_printf(b, "gradient_permille,speed_kmh,max_trailing_mass_t,max_wagons,limited_by,"
			 "effort_available_kn,resistance_kn\n");
	for (size_t k = 0; k < t->ngradients * t->nspeeds; k++) {
		const struct ts_maxload_cell *c = &t->cells[k];
		ts_buf_printf(b, "%.10g,%.10g,", c->gradient_permille, ts_kmh(c->speed_mps));
		if (c->hauls)
			ts_buf_printf(b, "%.4f,%ld,%s,", c->res.mass_kg / 1000, c->res.wagons,
				      ts_bind_name(c->res.limited_by));
		else
			ts_buf_printf(b, ",," TS_REPORT_NO_LOAD ",");
		ts_buf_printf(b, "%.4f,%.4f\n", c->res.effort_N / 1000, c->res.resistance_N / 1000);
	}
}

void ts_report_maxgrade_table_csv(struct ts_buf *b, const struct ts_maxgrade_table *t)
{
	ts_buf_printf(b, "speed_kmh,max_gradient_permille,limited_by,effort_available_kn,"
			 "resistance_kn\n");
	for (size_t k = 0; k < t->nspeeds; k++) {
		const struct ts_maxgrade_cell *c = &t->cells[k];
		if (c->found)
			ts_buf_printf(b, "%.10g,%.6f,%s,%.4f,%.4f\n", ts_kmh(c->speed_mps),
				      c->res.gradient_permille, ts_bind_name(c->res.limited_by),
				      c->res.effort_N / 1000, c->res.resistance_N / 1000);
		else
			ts_buf_printf(b, "%.10g,,none,,\n", ts_kmh(c->speed_mps));
	}
}

/* ---- the effort table (`forces --table`) ---- */

/* ",%.4f" of @force_N in kN, or an empty field where the limit is unlimited */
static void csv_kn(struct ts_buf *b, double force_N)
{
	if (isfinite(force_N))
		ts_buf_printf(b, ",%.4f", force_N / 1000);
	else
		ts_buf_printf(b, ",");
}

void ts_report_effort_csv(struct ts_buf *b, const struct ts_train *t, const struct ts_phys_opts *o,
			  double from_mps, double to_mps, double step_mps,
			  const double *grads_permille, int ng)
{
	/* the columns of --json; an unlimited limit is an empty field */
	ts_buf_printf(b, "speed_kmh,effort_tractive_kn,effort_power_kn,effort_motor_kn,"
			 "effort_adhesion_kn,effort_available_kn");
	for (int i = 0; i < ng; i++)
		ts_buf_printf(b, ",resistance_%g_permille_kn", grads_permille[i]);
	ts_buf_printf(b, "\n");
	long n = lround((to_mps - from_mps) / step_mps);
	for (long k = 0; k <= n; k++) {
		double v = from_mps + (double)k * step_mps;
		struct ts_forces f;
		ts_phys_forces(t, o, v, 0, INFINITY, &f);
		ts_buf_printf(b, "%.3f", ts_kmh(v));
		csv_kn(b, f.effort.tractive_N);
		csv_kn(b, f.effort.power_N);
		csv_kn(b, f.effort.motor_N);
		csv_kn(b, f.effort.adhesion_N);
		csv_kn(b, f.effort.available_N);
		for (int i = 0; i < ng; i++) {
			ts_phys_forces(t, o, v, grads_permille[i], INFINITY, &f);
			csv_kn(b, f.resistance_N);
		}
		ts_buf_printf(b, "\n");
	}
}

void ts_report_blocking_csv(struct ts_buf *b, const struct ts_route *rt,
			    const struct ts_blocking *blk)
{
	ts_buf_printf(b, "block,entry,exit,from_m,to_m,from_chainage_m,to_chainage_m,start_s,end_s,"
			 "blocking_s,setup_s,reaction_s,approach_s,running_s,clearing_s,release_s,"
			 "cleared\n");
	for (size_t k = 0; k < blk->nblocks; k++) {
		const struct ts_block *x = &blk->blocks[k];
		const char *a = rt->signals[x->entry].name, *z = rt->signals[x->exit].name;
		char name[160];
		ts_block_name(name, sizeof name, rt, x);
		csv_field(b, name);
		ts_buf_printf(b, ",");
		csv_field(b, a);
		ts_buf_printf(b, ",");
		csv_field(b, z);
		ts_buf_printf(b, ",%.4f,%.4f,%.4f,%.4f,%.4f,", x->from_m, x->to_m,
			      ts_route_chainage(rt, x->from_m), ts_route_chainage(rt, x->to_m),
			      x->start_s);
		if (x->cleared)
			ts_buf_printf(b, "%.4f,%.4f,", x->end_s, x->blocking_s);
		else
			ts_buf_printf(b, ",,");
		ts_buf_printf(b, "%.4f,%.4f,%.4f,%.4f,", x->setup_s, x->reaction_s, x->approach_s,
			      x->running_s);
		if (x->cleared)
			ts_buf_printf(b, "%.4f", x->clearing_s);
		ts_buf_printf(b, ",%.4f,%s\n", x->release_s, x->cleared ? "true" : "false");
	}
}
