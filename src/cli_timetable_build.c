/* cli_timetable_build.c - `trainsim timetable build`: a timetable file from
 * the minimum running time of a train over a route, with a supplement and
 * times rounded as planners round, which `trainsim timetable` then checks. */
/* realpath() is X/Open's */
#define _XOPEN_SOURCE 700
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_sim.h"

static const char usage[] =
	"Usage: trainsim timetable build --route FILE --train SPEC --depart HH:MM:SS\n"
	"                    [--from STOP] [--to STOP] [--stops A,B,C] [--reverse]\n"
	"                    [--supplement 5%|3min/100km|5%+3min/100km] [--round STEP]\n"
	"                    [--dwell D] [--name NAME] [-o FILE]\n"
	"Build a timetable from the technical minimum running time: each section's\n"
	"minimum plus the supplement (UIC 451-1: a share of the running time, minutes\n"
	"per 100 km, or both summed), the arrival rounded up to STEP on the clock, the\n"
	"departure after the dwell rounded up, and each stop passed at its share of\n"
	"the section's scheduled time, rounded up.  Every time is at least the\n"
	"minimum, so the timetable is feasible; `trainsim timetable FILE` checks it.\n"
	"\n"
	"  --route FILE          route file (routes/*.yaml)\n"
	"  --train SPEC          the train, as for `trainsim run` (written into the file)\n"
	"  --depart HH:MM:SS     departure from the first stop (hh:mm also; rounded up\n"
	"                        to STEP)\n"
	"  --from STOP, --to STOP, --stops A,B,C, --reverse\n"
	"                        as for `trainsim run`: the stops served, the others\n"
	"                        between passed (the file lists them with 'pass' times)\n"
	"  --supplement S        '5%', '3min/100km' or '5%+3min/100km' (default none);\n"
	"                        the file says it, so the check holds it as required\n"
	"  --round STEP          rounding step of every time (default 1 s; such as 30s or\n"
	"                        1min; more than 0, at most 1 h)\n"
	"  --dwell D             the dwell at every stop between (default: the route's)\n"
	"  --name NAME           the timetable's name (default 'FIRST - LAST')\n"
	"  -o FILE               write the timetable to FILE (default: stdout); its route\n"
	"                        and train paths are written relative to FILE's directory\n"
	"  --stock DIR, --adhesion A, --tractive-effort F, --gravity G, --curve-model M,\n"
	"  --exact-gradient, --mass-model M, --rtol R, --min-start-acceleration A\n"
	"                        as for `trainsim run` (give the same to the check)\n";

enum { OPT_ROUTE = OPT_CMD_BASE, OPT_DEPART, OPT_SUPPLEMENT, OPT_ROUND, OPT_DWELL, OPT_NAME,
       OPT_OUTFILE };

struct args {
	struct cli_common c;
	struct ts_sim_opts so;
	struct ts_tt_build_opts bo;
	const char *route, *name, *outfile;
	int depart_given;
};

static int parse(int argc, char **argv, struct args *a)
{
	static const struct option opts[] = {
		CLI_COMMON_OPTIONS,
		{"route", required_argument, NULL, OPT_ROUTE},
		{"reverse", no_argument, NULL, OPT_REVERSE},
		{"from", required_argument, NULL, OPT_FROM_STOP},
		{"to", required_argument, NULL, OPT_TO_STOP},
		{"stops", required_argument, NULL, OPT_STOPS},
		{"depart", required_argument, NULL, OPT_DEPART},
		{"supplement", required_argument, NULL, OPT_SUPPLEMENT},
		{"round", required_argument, NULL, OPT_ROUND},
		{"dwell", required_argument, NULL, OPT_DWELL},
		{"name", required_argument, NULL, OPT_NAME},
		{"output", required_argument, NULL, OPT_OUTFILE},
		CLI_SIM_OPTIONS,
		{NULL, 0, NULL, 0}};
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	struct ts_tt_build_opts bo = TS_TT_BUILD_OPTS_INIT;
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, "timetable build");
	a->so = so;
	a->bo = bo;
	/* -o FILE as the short form of --output */
	for (int i = 1; i < argc; i++)
		if (!strcmp(argv[i], "-o"))
			argv[i] = (char *)"--output";
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ROUTE:
			a->route = optarg;
			break;
		case OPT_DEPART:
			a->bo.depart_s = ts_clock_parse(optarg);
			if (a->bo.depart_s < 0)
				return cli_usage(a->c.cmd, "--depart '%s' is not a time of day "
						 "(expected hh:mm:ss or hh:mm, such as 08:15:00)", optarg);
			a->depart_given = 1;
			break;
		case OPT_SUPPLEMENT:
			if (ts_supplement_parse(optarg, &a->bo.supplement_percent,
						&a->bo.supplement_s_per_100km))
				return cli_usage(a->c.cmd, "--supplement '%s' is not a percentage, "
						 "minutes per 100 km or the two summed (expected such "
						 "as 5%%, 3min/100km or 5%%+3min/100km)", optarg);
			break;
		case OPT_ROUND:
			if (cli_quantity(a->c.cmd, "round", optarg, TS_Q_TIME, "s", &a->bo.round_s))
				return EXIT_USAGE;
			if (!(a->bo.round_s > 0) || a->bo.round_s > 3600)
				return cli_usage(a->c.cmd, "--round %s is not a rounding step (expected "
						 "more than 0 and at most 1 h, such as 30s or 1min)",
						 optarg);
			break;
		case OPT_DWELL:
			if (cli_quantity_in(a->c.cmd, "dwell", optarg, TS_Q_TIME, "s", &cli_run_time,
					    &a->bo.dwell_s))
				return EXIT_USAGE;
			break;
		case OPT_NAME:
			a->name = optarg;
			break;
		case OPT_OUTFILE:
			a->outfile = optarg;
			break;
		default:
			if (cli_sim_option(a->c.cmd, opt, optarg, &a->so) != 1)
				return EXIT_USAGE;
		}
	}
	if (a->c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage(a->c.cmd, "unexpected argument '%s'", argv[optind]);
	if (!a->route)
		return cli_usage(a->c.cmd, "missing --route FILE");
	if (!a->c.train_spec)
		return cli_usage(a->c.cmd, "missing --train SPEC");
	if (!a->depart_given)
		return cli_usage(a->c.cmd, "missing --depart HH:MM:SS (the departure from the "
				 "first stop)");
	a->so.phys = a->c.phys;
	return 0;
}

/* @path as seen from directory @dir (both resolved): "../x/y.yaml";
 * @path itself when either cannot be resolved */
static void relative_to(char *out, size_t n, const char *dir, const char *path)
{
	char d[PATH_MAX], p[PATH_MAX];
	if (!realpath(dir, d) || !realpath(path, p)) {
		snprintf(out, n, "%s", path);
		return;
	}
	if (!strcmp(d, "/"))
		d[0] = '\0';
	/* the longest directory both lie in ends at p[k] == '/' */
	size_t i = 0, k = 0;
	while (d[i] && d[i] == p[i])
		i++;
	for (k = i; k > 0 && !(p[k] == '/' && (d[k] == '/' || !d[k])); k--)
		;
	size_t len = 0;
	out[0] = '\0';
	for (const char *c = d + k; *c && len + 4 < n; c++)
		if (*c == '/')
			len += (size_t)snprintf(out + len, n - len, "../");
	snprintf(out + len, n - len, "%s", p + k + 1);
}

/* @s as a YAML double-quoted scalar */
static void yaml_quoted(struct ts_buf *b, const char *s)
{
	ts_buf_printf(b, "\"");
	for (; *s; s++)
		if (*s == '"' || *s == '\\')
			ts_buf_printf(b, "\\%c", *s);
		else
			ts_buf_printf(b, "%c", *s);
	ts_buf_printf(b, "\"");
}

/* the supplement as the file writes it: "5 %", "3 min/100km" or both */
static void supplement_text(char *buf, size_t n, const struct ts_timetable *tt)
{
	double p = tt->supplement_percent, q = tt->supplement_s_per_100km / 60;
	if (p > 0 && q > 0)
		snprintf(buf, n, "%g %% + %g min/100km", p, q);
	else if (q > 0)
		snprintf(buf, n, "%g min/100km", q);
	else
		snprintf(buf, n, "%g %%", p);
}

static void write_timetable(struct ts_buf *b, const struct args *a, const struct ts_route *rt,
			    const struct ts_timetable *tt, const double *min_s)
{
	char dir[PATH_MAX], route[PATH_MAX], train[PATH_MAX], c1[32], c2[32];
	snprintf(dir, sizeof dir, "%s", a->outfile ? a->outfile : "./x");
	char *sl = strrchr(dir, '/');
	if (sl)
		*(sl == dir ? sl + 1 : sl) = '\0';
	else
		snprintf(dir, sizeof dir, ".");
	relative_to(route, sizeof route, dir, a->route);
	size_t tl = strlen(a->c.train_spec);
	if (tl > 5 && !strcmp(a->c.train_spec + tl - 5, ".yaml"))
		relative_to(train, sizeof train, dir, a->c.train_spec);
	else
		snprintf(train, sizeof train, "%s", a->c.train_spec);
	char supp[96];
	supplement_text(supp, sizeof supp, tt);
	ts_buf_printf(b, "# Built by `trainsim timetable build` from the technical minimum\n"
			 "# running time of %s over\n#   %s%s.\n", a->c.train_spec, rt->name,
		      rt->reversed ? ",\n#   run the other way" : "");
	ts_buf_printf(b, "# Each section: its minimum + %s (UIC 451-1), the arrival rounded\n"
			 "# up to %g s, the departure after %s rounded up; a stop passed at\n"
			 "# its share of the section's time, rounded up.  Feasible by\n"
			 "# construction: `trainsim timetable` checks it.\n",
		      tt->has_supplement ? supp : "no supplement", a->bo.round_s,
		      isnan(a->bo.dwell_s) ? "the route's dwell" : "the dwell given");
	ts_buf_printf(b, "name: ");
	yaml_quoted(b, a->name ? a->name : tt->name);
	ts_buf_printf(b, "\ntrain: ");
	yaml_quoted(b, train);
	ts_buf_printf(b, "\nroute: ");
	yaml_quoted(b, route);
	ts_buf_printf(b, "\ndirection: %s\n", rt->reversed ? "reverse" : "forward");
	if (tt->has_supplement)
		ts_buf_printf(b, "supplement: \"%s\"\n", supp);
	ts_buf_printf(b, "stops:\n");
	size_t q = 0;
	for (size_t i = 0; i < tt->nstops; i++) {
		const struct ts_tt_stop *s = &tt->stops[i];
		ts_buf_printf(b, "  - {name: ");
		yaml_quoted(b, s->name);
		ts_clock_day(c1, sizeof c1, s->arrive_s);
		ts_clock_day(c2, sizeof c2, s->depart_s);
		if (i)
			ts_buf_printf(b, ", arrive: \"%s\"", c1);
		if (i + 1 < tt->nstops)
			ts_buf_printf(b, ", depart: \"%s\"", c2);
		ts_buf_printf(b, "}");
		if (i)
			ts_buf_printf(b, "  # minimum %.1f s, scheduled %.0f s",
				      min_s[i - 1], s->arrive_s - tt->stops[i - 1].depart_s);
		ts_buf_printf(b, "\n");
		for (; q < tt->npasses && tt->passes[q].after == i; q++) {
			ts_clock_day(c1, sizeof c1, tt->passes[q].pass_s);
			ts_buf_printf(b, "  - {name: ");
			yaml_quoted(b, tt->passes[q].name);
			ts_buf_printf(b, ", pass: \"%s\"}\n", c1);
		}
	}
}

int cmd_timetable_build(int argc, char **argv)
{
	struct args a;
	int rc = parse(argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_timetable *tt = NULL;
	struct ts_buf out = TS_BUF_INIT;
	double *min_s = NULL;
	if (cli_route_open(&a.c, a.route, &rt, &e) || !(stock = cli_stock_open(&a.c, &e)) ||
	    ts_train_build(stock, a.c.train_spec, &t, &e) ||
	    ts_sim_new(rt, t, &a.so, &sim, &e) ||
	    !(min_s = calloc(rt->nstops, sizeof *min_s)) ||
	    ts_timetable_build(sim, rt, &a.bo, &tt, min_s, &e)) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	write_timetable(&out, &a, rt, tt, min_s);
	if (a.outfile) {
		struct ts_outdir *od = NULL;
		struct cli_output o = {a.outfile, 0, &out};
		rc = cli_write_outputs(&od, &o, 1, NULL, NULL);
	} else {
		rc = cli_stdout(&out);
	}
done:
	free(min_s);
	ts_buf_release(&out);
	ts_timetable_free(tt);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	return rc;
}
