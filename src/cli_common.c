/* cli_common.c - option values, model options and the exit-status rules
 * shared by every subcommand. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_sim.h"

void cli_common_init(struct cli_common *c, const char *cmd)
{
	memset(c, 0, sizeof *c);
	c->cmd = cmd;
	struct ts_phys_opts init = TS_PHYS_OPTS_INIT;
	c->phys = init;
}

int cli_usage(const char *cmd, const char *fmt, ...)
{
	/* the arguments quoted in it with their control characters escaped */
	char raw[1024], msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(raw, sizeof raw, fmt, ap);
	va_end(ap);
	ts_escape_text(msg, sizeof msg, raw);
	fprintf(stderr, "trainsim: %s: %s\nTry 'trainsim %s --help'.\n", cmd, msg, cmd);
	return EXIT_USAGE;
}

int cli_getopt(const char *cmd, int argc, char **argv, const struct option *opts)
{
	opterr = 0;
	int opt = getopt_long(argc, argv, ":", opts, NULL);
	if (opt == '?' || opt == ':') {
		const char *arg = optind > 0 && optind <= argc ? argv[optind - 1] : "?";
		if (opt == ':')
			cli_usage(cmd, "option '%s' needs a value", arg);
		else
			cli_usage(cmd, "unknown option '%s'", arg);
		return CLI_OPT_ERROR;
	}
	return opt;
}

int cli_next_option(struct cli_common *c, int argc, char **argv, const struct option *opts)
{
	for (;;) {
		int opt = cli_getopt(c->cmd, argc, argv, opts);
		if (opt == -1 || opt == CLI_OPT_ERROR)
			return opt;
		if (opt >= OPT_STOCK && opt < CLI_OPT_END)
			c->given[opt - OPT_STOCK] = 1;
		int r = cli_common_option(c, opt, optarg);
		if (r < 0)
			return CLI_OPT_ERROR;
		if (r == 0)
			return opt;
	}
}

int cli_given(const struct cli_common *c, int opt)
{
	return opt >= OPT_STOCK && opt < CLI_OPT_END && c->given[opt - OPT_STOCK];
}

const char *cli_option_name(const struct option *opts, int opt)
{
	for (const struct option *o = opts; o->name; o++)
		if (o->val == opt)
			return o->name;
	return "?";
}

const char *cli_given_other(const struct cli_common *c, const struct option *opts,
			    const int *allowed)
{
	for (const struct option *o = opts; o->name; o++) {
		if (o->val == OPT_HELP || !cli_given(c, o->val))
			continue;
		int ok = 0;
		for (const int *a = allowed; *a && !ok; a++)
			ok = *a == o->val;
		if (!ok)
			return o->name;
	}
	return NULL;
}

/* The stop --@opt names on @r, or an error that says which there are */
static enum ts_status find_stop(const struct ts_route *r, const char *opt, const char *name,
				size_t *k, struct ts_err *e)
{
	if ((*k = ts_route_stop_index(r, name)) < r->nstops)
		return TS_OK;
	const char *names[256];
	size_t n = r->nstops < 256 ? r->nstops : 256;
	for (size_t i = 0; i < n; i++)
		names[i] = r->stops[i].name;
	const char *dym = ts_did_you_mean(name, names, n);
	char list[600] = "";
	for (size_t i = 0, len = 0; i < n && len + 80 < sizeof list; i++)
		len += (size_t)snprintf(list + len, sizeof list - len, "%s'%s'", i ? ", " : "",
					names[i]);
	if (dym)
		return ts_err_set(e, TS_ERR_INPUT, "--%s '%s': route '%s' (%s) has no stop of that "
				  "name (did you mean '%s'?)", opt, name, r->name, r->file, dym);
	return ts_err_set(e, TS_ERR_INPUT, "--%s '%s': route '%s' (%s) has no stop of that name "
			  "(expected one of %s)", opt, name, r->name, r->file, list);
}

/* --from, --to and --stops on @r (in its direction of travel): the run
 * between the two, serving the stops listed */
static enum ts_status route_part(const struct cli_common *c, const struct ts_route *r,
				 struct ts_route **out, struct ts_err *e)
{
	size_t a = 0, b = r->nstops - 1, lo = r->nstops, hi = 0, prev = 0;
	enum ts_status st;
	unsigned char *serve = NULL;
	if (c->stops) {
		if (!(serve = calloc(r->nstops, 1)))
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		size_t nlisted = 0;
		for (const char *p = c->stops; ; p++) {
			const char *q = strchr(p, ',');
			size_t len = q ? (size_t)(q - p) : strlen(p), k;
			char name[64];
			if (len >= sizeof name)
				len = sizeof name - 1;
			memcpy(name, p, len);
			name[len] = '\0';
			if ((st = find_stop(r, "stops", name, &k, e))) {
				free(serve);
				return st;
			}
			if (nlisted && k <= prev) {
				free(serve);
				return ts_err_set(e, TS_ERR_INPUT,
						  "--stops: '%s' comes %s '%s' on route '%s' run %s "
						  "(expected the stops in the order the train meets "
						  "them)", name, k == prev ? "again after" : "before",
						  r->stops[prev].name, r->name,
						  r->reversed ? "the other way (--reverse)" : "its own way");
			}
			serve[k] = 1;
			prev = k;
			lo = nlisted++ ? lo : k;
			hi = k;
			if (!q)
				break;
			p = q;
		}
		if (nlisted < 2 && !c->from && !c->to) {
			free(serve);
			return ts_err_set(e, TS_ERR_INPUT, "--stops '%s' names one stop (expected at "
					  "least two, or --from and --to)", c->stops);
		}
		a = lo;
		b = hi;
	}
	if ((c->from && (st = find_stop(r, "from", c->from, &a, e))) ||
	    (c->to && (st = find_stop(r, "to", c->to, &b, e))))
		goto done;
	if (a == b) {
		st = ts_err_set(e, TS_ERR_INPUT, "--from and --to are both '%s' on route '%s' "
				"(expected two different stops)", r->stops[a].name, r->name);
		goto done;
	}
	if (a > b) {
		st = ts_err_set(e, TS_ERR_INPUT,
				"--from '%s' comes after --to '%s' on route '%s' run %s (%s is "
				"stop %zu, %s stop %zu of %zu; expected %s)", r->stops[a].name,
				r->stops[b].name, r->name, r->reversed ? "the other way (--reverse)"
								       : "its own way",
				r->stops[a].name, a + 1, r->stops[b].name, b + 1, r->nstops,
				r->reversed ? "them the other way round, or no --reverse"
					    : "them the other way round, or --reverse to run from "
					      "its last stop towards its first");
		goto done;
	}
	if (serve && (lo < a || hi > b)) {
		size_t k = lo < a ? lo : hi;
		st = ts_err_set(e, TS_ERR_INPUT, "--stops: '%s' is not between --from '%s' and --to "
				"'%s' (expected the stops served on the way)", r->stops[k].name,
				r->stops[a].name, r->stops[b].name);
		goto done;
	}
	st = ts_route_serve(r, a, b, serve, out, e);
done:
	free(serve);
	return st;
}

enum ts_status cli_route_open(const struct cli_common *c, const char *path,
			      struct ts_route **out, struct ts_err *e)
{
	struct ts_route *r;
	enum ts_status st = ts_route_load(path, &r, e);
	*out = NULL;
	if (st)
		return st;
	if (c->reverse) {
		struct ts_route *rev;
		st = ts_route_reverse(r, &rev, e);
		ts_route_free(r);
		if (st)
			return st;
		r = rev;
	}
	if (!c->from && !c->to && !c->stops) {
		*out = r;
		return TS_OK;
	}
	st = route_part(c, r, out, e);
	ts_route_free(r);
	return st;
}

int cli_fail(const struct ts_err *e)
{
	fprintf(stderr, "trainsim: %s\n", e->msg[0] ? e->msg : "unknown error");
	return EXIT_INPUT;
}

int cli_stdout(const struct ts_buf *b)
{
	if (b->failed) {
		fprintf(stderr, "trainsim: out of memory while formatting the output\n");
		return EXIT_INPUT;
	}
	if ((b->len && fwrite(b->data, 1, b->len, stdout) != b->len) || fflush(stdout)) {
		fprintf(stderr, "trainsim: error writing to standard output: %s\n", strerror(errno));
		return EXIT_INPUT;
	}
	return 0;
}

int cli_quantity(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		 const char *default_unit, double *out)
{
	char why[256];
	if (ts_units_parse(arg, q, default_unit, out, why, sizeof why)) {
		cli_usage(cmd, "--%s %s", opt, why);
		return -1;
	}
	return 0;
}

/* The ranges of the file fields (route.c, vehicle.c veh_ranges): a speed
 * limit more than 0 and at most 600 km/h, a vehicle's max_speed at most 1000
 * km/h, a gradient within 100 permille, a curve's radius and a route's
 * length from the 1 mm resolution to 20000 km; a running time within the
 * simulator's 10^7 s a section. */
const struct cli_range cli_route_speed = {0, 600 / TS_KMH_PER_MPS, 0, TS_RES_SPEED_MPS,
					  "0 to 600 km/h"};
const struct cli_range cli_route_speed_pos = {0, 600 / TS_KMH_PER_MPS, 1, TS_RES_SPEED_MPS,
					      "more than 0 and at most 600 km/h"};
const struct cli_range cli_vehicle_speed = {0, 1000 / TS_KMH_PER_MPS, 0, TS_RES_SPEED_MPS,
					    "0 to 1000 km/h"};
const struct cli_range cli_vehicle_speed_pos = {0, 1000 / TS_KMH_PER_MPS, 1, TS_RES_SPEED_MPS,
						"more than 0 and at most 1000 km/h"};
const struct cli_range cli_gradient = {-100, 100, 0, 0, "-100 to 100 permille"};
const struct cli_range cli_curve_radius = {TS_RES_LENGTH_M, 2e7, 0, 0, "1 mm to 20000 km"};
const struct cli_range cli_route_length = {TS_RES_LENGTH_M, 2e7, 0, 0, "1 mm to 20000 km"};
const struct cli_range cli_route_position = {0, 2e7, 0, TS_RES_LENGTH_M, "0 to 20000 km"};
const struct cli_range cli_effort = {100, 1e7, 0, 0, "100 N to 10 MN"};
/* no file field: sleeper passing at 1000 km/h is 463 Hz, 30 mm corrugation
 * at 300 km/h 2.8 kHz; 10 kHz leaves room above both */
const struct cli_range cli_frequency = {0, 1e4, 1, 0, "more than 0 and at most 10000 Hz"};
const struct cli_range cli_run_time = {0, 1e7, 1, 0, "more than 0 and at most 10000000 s"};

int cli_quantity_in(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		    const char *default_unit, const struct cli_range *r, double *out)
{
	if (cli_quantity(cmd, opt, arg, q, default_unit, out))
		return -1;
	double x = *out;
	if (!ts_units_in_range(x, r->lo, r->hi) || (r->lo_open && !(x > r->lo))) {
		cli_usage(cmd, "--%s '%s' is out of range (expected %s)", opt, arg, r->expect);
		return -1;
	}
	if (r->res > 0 && ts_units_unresolved(x, r->res)) {
		cli_usage(cmd, "--%s '%s' is closer to zero than the resolution of %g %s (expected "
			  "%s)", opt, arg, r->res, q == TS_Q_SPEED ? "m/s" : "m", r->expect);
		return -1;
	}
	return 0;
}

/* dry: Curtius-Kniffler (seed 7.3.2, the default); wet: mu = 0.15, the wet-rail
 * figure of the seed's Assignment 1(c)(iii); chapter (the seed's other curve,
 * which it heads "UIC"; uic stays as an alias), ck; none; or a number. */
static int parse_adhesion(const char *cmd, const char *arg, struct ts_adhesion *a)
{
	memset(a, 0, sizeof *a);
	if (!strcmp(arg, "dry") || !strcmp(arg, "ck") || !strcmp(arg, "curtius-kniffler"))
		a->model = TS_ADH_CK;
	else if (!strcmp(arg, "wet")) {
		a->model = TS_ADH_CONST;
		a->mu = 0.15;
	} else if (!strcmp(arg, "chapter") || !strcmp(arg, "uic"))
		a->model = TS_ADH_CHAPTER;
	else if (!strcmp(arg, "none"))
		a->model = TS_ADH_NONE;
	else {
		char *end;
		double mu = strtod(arg, &end);
		if (end == arg || *end || !(mu > 0 && mu <= 1)) {
			cli_usage(cmd, "--adhesion '%s' is not dry, wet, chapter, ck, none or a "
				       "coefficient between 0 and 1", arg);
			return -1;
		}
		a->model = TS_ADH_CONST;
		a->mu = mu;
	}
	return 0;
}

int cli_common_option(struct cli_common *c, int opt, const char *arg)
{
	switch (opt) {
	case OPT_REVERSE:
		if (c->reverse) {
			cli_usage(c->cmd, "--reverse given twice (it turns the route once)");
			return -1;
		}
		c->reverse = 1;
		return 1;
	case OPT_STOPS:
		if (c->stops) {
			cli_usage(c->cmd, "--stops given twice (list every stop served in one)");
			return -1;
		}
		if (!arg[0] || arg[0] == ',' || arg[strlen(arg) - 1] == ',' || strstr(arg, ",,")) {
			cli_usage(c->cmd, "--stops '%s' has an empty name (expected names such as "
				  "'A,B,C')", arg);
			return -1;
		}
		c->stops = arg;
		return 1;
	case OPT_FROM_STOP:
	case OPT_TO_STOP:
		if (opt == OPT_FROM_STOP ? c->from : c->to) {
			cli_usage(c->cmd, "--%s given twice", opt == OPT_FROM_STOP ? "from" : "to");
			return -1;
		}
		if (!arg[0]) {
			cli_usage(c->cmd, "--%s needs a stop's name (the name is empty)",
				  opt == OPT_FROM_STOP ? "from" : "to");
			return -1;
		}
		*(opt == OPT_FROM_STOP ? &c->from : &c->to) = arg;
		return 1;
	case OPT_STOCK:
		if (!arg[0]) {
			cli_usage(c->cmd, "--stock needs a directory (the name is empty)");
			return -1;
		}
		if (c->nstock == CLI_MAX_STOCK) {
			cli_usage(c->cmd, "--stock may be given at most %d times", CLI_MAX_STOCK);
			return -1;
		}
		c->stock[c->nstock++] = arg;
		return 1;
	case OPT_TRAIN:
		c->train_spec = arg;
		return 1;
	case OPT_GRAVITY:
		if (cli_quantity(c->cmd, "gravity", arg, TS_Q_ACCEL, "m/s2", &c->phys.gravity_mps2))
			return -1;
		if (!(c->phys.gravity_mps2 > 0 && c->phys.gravity_mps2 < 100)) {
			cli_usage(c->cmd, "--gravity %s is out of range", arg);
			return -1;
		}
		return 1;
	case OPT_CURVE_MODEL:
		if (!strcmp(arg, "rockl") || !strcmp(arg, "r\xc3\xb6"
							  "ckl"))
			c->phys.curve = TS_CURVE_ROCKL;
		else if (!strcmp(arg, "800/R") || !strcmp(arg, "800r"))
			c->phys.curve = TS_CURVE_800R;
		else {
			cli_usage(c->cmd, "--curve-model '%s' is not rockl or 800/R", arg);
			return -1;
		}
		return 1;
	case OPT_EXACT_GRADIENT:
		c->phys.exact_gradient = 1;
		return 1;
	case OPT_ADHESION:
		return parse_adhesion(c->cmd, arg, &c->phys.adhesion) ? -1 : 1;
	case OPT_TRACTIVE_EFFORT:
		/* a vehicle's starting_effort: 100 N to 10 MN */
		if (cli_quantity_in(c->cmd, "tractive-effort", arg, TS_Q_FORCE, "kN", &cli_effort,
				    &c->phys.effort_override_N))
			return -1;
		return 1;
	case OPT_JSON:
		c->json = 1;
		return 1;
	case OPT_HELP:
		c->help = 1;
		return 1;
	default:
		return 0;
	}
}

struct ts_stock *cli_stock_open(const struct cli_common *c, struct ts_err *e)
{
	const char *dirs[CLI_MAX_STOCK + 1];
	size_t n = 0;
	for (int i = 0; i < c->nstock; i++) {
		/* a directory that is not there would only be skipped, and its
		 * vehicles quietly taken from the next one */
		struct stat sb;
		if (stat(c->stock[i], &sb)) {
			ts_err_set(e, TS_ERR_INPUT, "--stock %s: cannot open: %s", c->stock[i],
				   strerror(errno));
			return NULL;
		}
		if (!S_ISDIR(sb.st_mode)) {
			ts_err_set(e, TS_ERR_INPUT, "--stock %s: not a directory (expected a directory "
				   "of vehicle files ID.yaml)", c->stock[i]);
			return NULL;
		}
		dirs[n++] = c->stock[i];
	}
	/* the shipped stock last (a --stock rolling_stock keeps its own place) */
	dirs[n++] = CLI_SHIPPED_STOCK;
	struct ts_stock *s = ts_stock_open_path(dirs, n);
	if (!s)
		ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	return s;
}

int cli_add_plot(const char *cmd, const char **plots, int *n, const char *arg)
{
	if (ts_plot_format_of(arg) == TS_PLOT_UNKNOWN)
		return cli_usage(cmd, "--plot '%s' is not a picture name ending in .svg, .png or .pdf",
				 arg);
	if (*n == CLI_MAX_PLOTS)
		return cli_usage(cmd, "--plot may be given at most %d times", CLI_MAX_PLOTS);
	plots[(*n)++] = arg;
	return 0;
}

int cli_mass_model(const char *cmd, const char *arg, struct ts_sim_opts *so)
{
	if (!strcmp(arg, "strip"))
		so->mass_model = TS_MASS_STRIP;
	else if (!strcmp(arg, "point"))
		so->mass_model = TS_MASS_POINT;
	else {
		cli_usage(cmd, "--mass-model '%s' is not strip or point", arg);
		return -1;
	}
	return 0;
}

int cli_rtol(const char *cmd, const char *arg, struct ts_sim_opts *so)
{
	char *end;
	double r = strtod(arg, &end);
	if (end == arg || *end || !(r >= 1e-14 && r <= 1e-3)) {
		cli_usage(cmd, "--rtol '%s' is not a number from 1e-14 to 1e-3", arg);
		return -1;
	}
	so->rtol = r;
	return 0;
}

int cli_min_start_accel(const char *cmd, const char *arg, double *out)
{
	if (cli_quantity(cmd, "min-start-acceleration", arg, TS_Q_ACCEL, "m/s2", out))
		return -1;
	if (!(*out >= 0 && *out <= 2)) {
		cli_usage(cmd, "--min-start-acceleration must be from 0 to 2 m/s2");
		return -1;
	}
	return 0;
}

int cli_sim_option(const char *cmd, int opt, const char *arg, struct ts_sim_opts *so)
{
	switch (opt) {
	case OPT_SIM_MASS_MODEL:
		return cli_mass_model(cmd, arg, so) ? -1 : 1;
	case OPT_SIM_RTOL:
		return cli_rtol(cmd, arg, so) ? -1 : 1;
	case OPT_SIM_MIN_START_ACCEL:
		return cli_min_start_accel(cmd, arg, &so->min_start_accel_mps2) ? -1 : 1;
	default:
		return 0;
	}
}
