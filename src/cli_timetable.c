/* cli_timetable.c - `trainsim timetable`: every section of a timetable
 * against the technical minimum running time, and with --eco the driving
 * that keeps the schedule with the least energy; the time-distance graph. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim timetable FILE [--eco] [--json] [--csv FILE] [--out DIR]\n"
	"                          [--plot FILE]...\n"
	"Check a timetable (timetables/*.yaml) section by section against the\n"
	"technical minimum running time of its train on its route: scheduled and\n"
	"minimum time, slack, energy; a section scheduled faster than the train can\n"
	"run is flagged with the seconds it lacks.  Every option acts with and\n"
	"without --eco (--curve-model and --exact-gradient on the route's curves and\n"
	"gradients); the train is the timetable's, so --train is refused.\n"
	"\n"
	"  --eco                 drive each section with slack for the least energy while\n"
	"                        arriving on time (cruise and coasting found by NLopt), and\n"
	"                        show two simpler ways beside it: all speeds scaled down\n"
	"                        (linear) and cruise-then-coast (mareco)\n"
	"  --stock DIR, --adhesion A, --tractive-effort F, --gravity G, --curve-model M,\n"
	"  --exact-gradient, --mass-model M, --rtol R, --min-start-acceleration A\n"
	"                        as for `trainsim run` (every start from rest at a stop\n"
	"                        must leave that acceleration; default 0.01 m/s2 for a\n"
	"                        train with a wagon, else 0.02; 0: the physics alone)\n"
	"  --json                one JSON object on stdout\n"
	"  --csv FILE            the driven course (columns as `trainsim run --csv`)\n"
	"  --out DIR             write summary.json, course.csv and the pictures with\n"
	"                        relative names into DIR as one set, which replaces what\n"
	"                        DIR held only when it is whole\n"
	"  --plot FILE           draw the time-distance graph (distance down the side, time\n"
	"                        across): the scheduled times, the minimum-time run and\n"
	"                        with --eco the eco run, as FILE.svg, FILE.png or FILE.pdf\n"
	"                        (the name's ending chooses); may be repeated; with --out\n"
	"                        a relative FILE goes into DIR\n";

enum { OPT_ECO = OPT_CMD_BASE, OPT_CSV, OPT_OUT, OPT_MASS_MODEL, OPT_RTOL, OPT_PLOT,
       OPT_MIN_START_ACCEL };

/* 100 @num / @den right-aligned in @w columns, or "-" where it is no
 * number (a section that takes no energy saves no share of it) */
static const char *pct(char *buf, size_t n, int w, double num, double den)
{
	double p = 100 * num / den;
	if (den != 0 && isfinite(p))
		snprintf(buf, n, "%*.1f", w, p);
	else
		snprintf(buf, n, "%*s", w, "-");
	return buf;
}

static double kwh(double j)
{
	return j / 3.6e6;
}

struct section {
	double scheduled_s;    /* scheduled arrival - scheduled departure */
	double allowed_s;      /* scheduled arrival - actual departure */
	double required_s;     /* the required supplement */
	struct ts_eco_section eco;
};

/* Arrival and departure clock times of a run whose section times are @run_s:
 * it departs on time, and never before the scheduled departure. */
static void clock_times(const struct ts_timetable *tt, const double *run_s, double *arr,
			double *dep)
{
	dep[0] = tt->stops[0].depart_s;
	arr[0] = NAN;
	for (size_t k = 1; k < tt->nstops; k++) {
		arr[k] = dep[k - 1] + run_s[k - 1];
		double dwell = isnan(tt->stops[k].depart_s) ? NAN
							    : tt->stops[k].depart_s - tt->stops[k].arrive_s;
		dep[k] = isnan(dwell) ? NAN
				      : fmax(tt->stops[k].depart_s, arr[k] + dwell);
	}
}

int cmd_timetable(int argc, char **argv)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"eco", no_argument, NULL, OPT_ECO},
		{"csv", required_argument, NULL, OPT_CSV},
		{"out", required_argument, NULL, OPT_OUT},
		{"mass-model", required_argument, NULL, OPT_MASS_MODEL},
		{"rtol", required_argument, NULL, OPT_RTOL},
		{"min-start-acceleration", required_argument, NULL, OPT_MIN_START_ACCEL},
		{"plot", required_argument, NULL, OPT_PLOT},
		{NULL, 0, NULL, 0}};
	struct cli_common c;
	cli_common_init(&c, "timetable");
	const char *plots[CLI_MAX_PLOTS];
	int nplots = 0;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	const char *csv = NULL, *outdir = NULL;
	int eco = 0, opt;
	optind = 1;
	while ((opt = cli_next_option(&c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ECO:
			eco = 1;
			break;
		case OPT_CSV:
			csv = optarg;
			break;
		case OPT_OUT:
			outdir = optarg;
			break;
		case OPT_MIN_START_ACCEL:
			if (cli_min_start_accel("timetable", optarg, &so.min_start_accel_mps2))
				return EXIT_USAGE;
			break;
		case OPT_MASS_MODEL:
			if (cli_mass_model("timetable", optarg, &so))
				return EXIT_USAGE;
			break;
		case OPT_RTOL:
			if (cli_rtol("timetable", optarg, &so))
				return EXIT_USAGE;
			break;
		case OPT_PLOT:
			if (cli_add_plot("timetable", plots, &nplots, optarg))
				return EXIT_USAGE;
			break;
		default:
			return EXIT_USAGE;
		}
	}
	if (c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind >= argc)
		return cli_usage("timetable", "missing the timetable FILE");
	if (optind + 1 < argc)
		return cli_usage("timetable", "unexpected argument '%s'", argv[optind + 1]);
	if (c.train_spec)
		return cli_usage("timetable", "the train comes from the timetable file, not --train");
	const char *file = argv[optind];
	so.phys = c.phys;

	struct ts_err e;
	ts_err_init(&e);
	struct ts_timetable *tt = NULL;
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct section *sec = NULL;
	struct ts_drive *drives = NULL;
	struct ts_sim_result res, resmin;
	memset(&res, 0, sizeof res);
	memset(&resmin, 0, sizeof resmin);
	struct ts_buf out = TS_BUF_INIT, js = TS_BUF_INIT, course = TS_BUF_INIT;
	double *arr = NULL;
	struct ts_outdir *od = NULL;
	int rc = 0;
	if (ts_timetable_load(file, &tt, &e) || ts_route_load(tt->route, &rt, &e) ||
	    ts_timetable_bind(tt, rt, &e) || !(stock = cli_stock_open(&c, &e)) ||
	    ts_train_build_at(stock, tt->train, tt->file, tt->train_line, tt->train_col, &t, &e) || ts_sim_new(rt, t, &so, &sim, &e)) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	/* --out waits here for another run writing DIR, and stages the set */
	if (outdir && ts_outdir_begin(outdir, cli_tmps(), &od, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	/* the timetable's dwells are the run's */
	for (size_t k = 1; k + 1 < tt->nstops; k++)
		rt->stops[k].dwell_s = tt->stops[k].depart_s - tt->stops[k].arrive_s;
	size_t ns = tt->nstops - 1;
	sec = calloc(ns, sizeof *sec);
	drives = calloc(ns, sizeof *drives);
	arr = calloc(4 * tt->nstops + 2 * ns, sizeof *arr);
	if (!sec || !drives || !arr) {
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	double *dep = arr + tt->nstops, *arr2 = dep + tt->nstops, *dep2 = arr2 + tt->nstops;
	double *tmin = dep2 + tt->nstops, *tdrv = tmin + ns;
	/* driven: each section may take until its scheduled arrival, counted
	 * from when the train really left (later after an infeasible section) */
	double leave = tt->stops[0].depart_s;
	for (size_t i = 0; i < ns; i++) {
		struct section *s = &sec[i];
		s->scheduled_s = tt->stops[i + 1].arrive_s - tt->stops[i].depart_s;
		s->allowed_s = tt->stops[i + 1].arrive_s - leave;
		if (eco) {
			if (ts_opt_eco_section(sim, rt, t, i, s->allowed_s, &oo, &s->eco, &e)) {
				rc = cli_fail(&e);
				goto done;
			}
		} else {
			struct ts_section_result r;
			if (ts_sim_run_section(sim, i, NULL, &r, &e)) {
				rc = cli_fail(&e);
				goto done;
			}
			s->eco.minimum_s = s->eco.eco_s = r.running_time_s;
			s->eco.energy_minimum_J = s->eco.energy_eco_J = r.energy_input_J;
			struct ts_drive fastest = TS_DRIVE_INIT;
			s->eco.eco = fastest;
		}
		double dist_m = rt->stops[i + 1].at_m - rt->stops[i].at_m;
		s->required_s = tt->supplement == TS_SUPP_PERCENT
					? s->eco.minimum_s * tt->supplement_value / 100
				: tt->supplement == TS_SUPP_MIN_PER_100KM
					? tt->supplement_value * dist_m / 100e3
					: 0;
		drives[i] = s->eco.eco;
		tmin[i] = s->eco.minimum_s;
		tdrv[i] = s->eco.eco_s;
		if (i + 1 < ns) {
			double arrive = leave + s->eco.eco_s;
			double dwell = tt->stops[i + 1].depart_s - tt->stops[i + 1].arrive_s;
			leave = fmax(tt->stops[i + 1].depart_s, arrive + dwell);
		}
	}
	clock_times(tt, tmin, arr, dep);
	clock_times(tt, tdrv, arr2, dep2);
	if (csv || outdir || nplots) {
		so.record = 1;
		struct ts_sim *rec = NULL;
		/* the driven course; for pictures also the minimum-time one */
		if (ts_sim_new(rt, t, &so, &rec, &e) || ts_sim_run_drive(rec, drives, &res, &e) ||
		    (nplots && eco && ts_sim_run_drive(rec, NULL, &resmin, &e))) {
			ts_sim_free(rec);
			rc = cli_fail(&e);
			goto done;
		}
		ts_sim_free(rec);
		ts_report_course_csv(&course, &res);
	}

	/* totals */
	double T_sch = 0, T_min = 0, T_eco = 0, E_min = 0, E_eco = 0, E_lin = 0, E_mar = 0;
	int all_feasible = 1;
	for (size_t i = 0; i < ns; i++) {
		T_sch += sec[i].scheduled_s;
		T_min += sec[i].eco.minimum_s;
		T_eco += sec[i].eco.eco_s;
		E_min += sec[i].eco.energy_minimum_J;
		E_eco += sec[i].eco.energy_eco_J;
		E_lin += sec[i].eco.energy_linear_J;
		E_mar += sec[i].eco.energy_mareco_J;
		all_feasible &= sec[i].scheduled_s >= sec[i].eco.minimum_s;
	}
	char a[16], b[16], c1[16], d1[16], e1[16], f1[16];
	{
		struct ts_json j;
		ts_json_init(&j, &js);
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "timetable", tt->name);
		ts_json_str(&j, "route", rt->name);
		ts_json_str(&j, "train", t->spec);
		ts_report_vehicle_files(&j, t);
		ts_json_open(&j, "sections", '[');
		for (size_t i = 0; i < ns; i++) {
			const struct section *s = &sec[i];
			double slack = s->scheduled_s - s->eco.minimum_s;
			ts_json_open(&j, NULL, '{');
			ts_json_str(&j, "from", rt->stops[i].name);
			ts_json_str(&j, "to", rt->stops[i + 1].name);
			ts_json_num(&j, "scheduled_s", s->scheduled_s);
			ts_json_num(&j, "minimum_s", s->eco.minimum_s);
			ts_json_num(&j, "slack_s", slack);
			ts_json_num(&j, "slack_percent", 100 * slack / s->eco.minimum_s);
			ts_json_bool(&j, "feasible", slack >= 0);
			ts_json_num(&j, "missing_s", slack < 0 ? -slack : 0);
			if (tt->supplement != TS_SUPP_NONE) {
				ts_json_num(&j, "supplement_required_s", s->required_s);
				ts_json_bool(&j, "supplement_met", slack >= s->required_s);
			}
			ts_json_num(&j, "energy_minimum_kwh", kwh(s->eco.energy_minimum_J));
			if (eco) {
				ts_json_num(&j, "eco_s", s->eco.eco_s);
				ts_json_num(&j, "energy_eco_kwh", kwh(s->eco.energy_eco_J));
				ts_json_str(&j, "eco_method", s->eco.eco_method);
				ts_json_num(&j, "eco_cruise_kmh", s->eco.eco.cruise_mps * 3.6);
				ts_json_num(&j, "eco_coast_from_m", s->eco.eco.coast_from_m);
				ts_json_num(&j, "allowed_s", s->allowed_s);
				ts_json_num(&j, "arrival_error_s", s->eco.eco_s - s->allowed_s);
				ts_json_num(&j, "linear_s", s->eco.linear_s);
				ts_json_num(&j, "energy_linear_kwh", kwh(s->eco.energy_linear_J));
				ts_json_num(&j, "mareco_s", s->eco.mareco_s);
				ts_json_num(&j, "energy_mareco_kwh", kwh(s->eco.energy_mareco_J));
				ts_json_num(&j, "saving_percent",
					    100 * (1 - s->eco.energy_eco_J / s->eco.energy_minimum_J));
				ts_json_int(&j, "simulations", s->eco.evaluations);
			}
			ts_json_close(&j, '}');
		}
		ts_json_close(&j, ']');
		ts_json_open(&j, "totals", '{');
		ts_json_num(&j, "scheduled_s", T_sch);
		ts_json_num(&j, "minimum_s", T_min);
		ts_json_num(&j, "slack_s", T_sch - T_min);
		ts_json_bool(&j, "feasible", all_feasible);
		ts_json_num(&j, "energy_minimum_kwh", kwh(E_min));
		if (eco) {
			ts_json_num(&j, "eco_s", T_eco);
			ts_json_num(&j, "energy_eco_kwh", kwh(E_eco));
			ts_json_num(&j, "energy_linear_kwh", kwh(E_lin));
			ts_json_num(&j, "energy_mareco_kwh", kwh(E_mar));
			ts_json_num(&j, "saving_percent", 100 * (1 - E_eco / E_min));
		}
		ts_json_close(&j, '}');
		ts_json_open(&j, "stops", '[');
		for (size_t k = 0; k < tt->nstops; k++) {
			ts_json_open(&j, NULL, '{');
			ts_json_str(&j, "name", tt->stops[k].name);
			ts_json_num(&j, "scheduled_arrival_s", tt->stops[k].arrive_s);
			ts_json_num(&j, "scheduled_departure_s", tt->stops[k].depart_s);
			ts_json_num(&j, "minimum_arrival_s", arr[k]);
			ts_json_num(&j, "minimum_departure_s", dep[k]);
			ts_json_num(&j, "driven_arrival_s", arr2[k]);
			ts_json_num(&j, "driven_departure_s", dep2[k]);
			ts_json_close(&j, '}');
		}
		ts_json_close(&j, ']');
		ts_json_close(&j, '}');
	}
	if (!c.json) {
		ts_buf_printf(&out, "timetable  %s\nroute      %s\ntrain      %s\n\n", tt->name, rt->name,
			      t->spec);
		ts_buf_printf(&out, "%-10s %-10s %9s %9s %8s %7s %10s", "from", "to", "sched s", "min s",
			      "slack s", "slack%", "min kWh");
		if (eco)
			ts_buf_printf(&out, " %9s %9s %9s %9s %7s %-7s", "eco s", "eco kWh",
				      "lin kWh", "mar kWh", "save%", "method");
		ts_buf_printf(&out, "\n");
		for (size_t i = 0; i < ns; i++) {
			const struct section *s = &sec[i];
			double slack = s->scheduled_s - s->eco.minimum_s;
			char p1[32], p2[32];
			ts_buf_printf(&out, "%-10.10s %-10.10s %9.1f %9.1f %8.1f %s %10.1f",
				      rt->stops[i].name, rt->stops[i + 1].name, s->scheduled_s,
				      s->eco.minimum_s, slack,
				      pct(p1, sizeof p1, 7, slack, s->eco.minimum_s),
				      kwh(s->eco.energy_minimum_J));
			if (eco)
				ts_buf_printf(&out, " %9.1f %9.1f %9.1f %9.1f %s %-7s", s->eco.eco_s,
					      kwh(s->eco.energy_eco_J), kwh(s->eco.energy_linear_J),
					      kwh(s->eco.energy_mareco_J),
					      pct(p2, sizeof p2, 7,
						  s->eco.energy_minimum_J - s->eco.energy_eco_J,
						  s->eco.energy_minimum_J),
					      s->eco.eco_method);
			if (slack < 0)
				ts_buf_printf(&out, "  INFEASIBLE: lacks %.1f s", -slack);
			else if (tt->supplement != TS_SUPP_NONE && slack < s->required_s)
				ts_buf_printf(&out, "  supplement short by %.1f s",
					      s->required_s - slack);
			ts_buf_printf(&out, "\n");
		}
		char p1[32], p2[32];
		ts_buf_printf(&out, "%-10s %-10s %9.1f %9.1f %8.1f %s %10.1f", "total", "",
			      T_sch, T_min, T_sch - T_min, pct(p1, sizeof p1, 7, T_sch - T_min, T_min),
			      kwh(E_min));
		if (eco)
			ts_buf_printf(&out, " %9.1f %9.1f %9.1f %9.1f %s", T_eco, kwh(E_eco),
				      kwh(E_lin), kwh(E_mar), pct(p2, sizeof p2, 7, E_min - E_eco, E_min));
		ts_buf_printf(&out, "\n\n%-12s %10s %10s %10s %10s %10s %10s\n", "stop", "sched arr",
			      "sched dep", "min arr", "min dep", "drv arr", "drv dep");
		for (size_t k = 0; k < tt->nstops; k++) {
			const struct ts_tt_stop *s = &tt->stops[k];
			ts_clock(a, sizeof a, s->arrive_s);
			ts_clock(b, sizeof b, s->depart_s);
			ts_clock(c1, sizeof c1, arr[k]);
			ts_clock(d1, sizeof d1, dep[k]);
			ts_clock(e1, sizeof e1, arr2[k]);
			ts_clock(f1, sizeof f1, dep2[k]);
			ts_buf_printf(&out, "%-12.12s %10s %10s %10s %10s %10s %10s\n", s->name,
				      k ? a : "", isnan(s->depart_s) ? "" : b, k ? c1 : "",
				      isnan(dep[k]) ? "" : d1, k ? e1 : "", isnan(dep2[k]) ? "" : f1);
		}
	}
	/* the set of --out, swapped in whole; then the files named alone;
	 * without --eco the driven run is the minimum-time run */
	const struct ts_sim_result *fastest = eco ? &resmin : &res, *driven = eco ? &res : NULL;
	char path[4096];
	if (od && (ts_outdir_path(od, "course.csv", path, sizeof path, &e) ||
		   cli_write(&course, path, &e) ||
		   ts_outdir_path(od, "summary.json", path, sizeof path, &e) ||
		   cli_write(&js, path, &e))) {
		rc = cli_fail(&e);
		goto done;
	}
	for (int i = 0; od && i < nplots; i++) {
		if (!cli_in_set(outdir, plots[i]))
			continue;
		if (ts_outdir_path(od, plots[i], path, sizeof path, &e) ||
		    ts_plot_timetable(path, tt, rt, t, fastest, driven, NULL, cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (od) {
		enum ts_status st = ts_outdir_commit(od, &e);
		od = NULL;
		if (st) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (csv && cli_write(&course, csv, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	for (int i = 0; i < nplots; i++) {
		if (cli_in_set(outdir, plots[i]))
			continue;
		if (ts_plot_timetable(plots[i], tt, rt, t, fastest, driven, NULL, cli_tmps(), &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	rc = cli_stdout(c.json ? &js : &out);
done:
	ts_outdir_abort(od);
	if (nplots)
		ts_plot_cleanup();
	ts_buf_release(&out);
	ts_buf_release(&js);
	ts_buf_release(&course);
	ts_sim_result_release(&res);
	ts_sim_result_release(&resmin);
	free(arr);
	free(sec);
	free(drives);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	ts_timetable_free(tt);
	return rc;
}
