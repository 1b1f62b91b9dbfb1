/* cli.h - shared pieces of the command-line front end: option values with
 * units, model options, the error and usage conventions (exit 1 for bad
 * input or no solution, 2 for bad usage). */
#ifndef TRAINSIM_CLI_H
#define TRAINSIM_CLI_H

#include <getopt.h>

#include "trainsim/trainsim.h"

#define EXIT_INPUT 1
#define EXIT_USAGE 2

/* long-option values shared by the subcommands (above the ASCII range) */
enum {
	OPT_STOCK = 256, OPT_GRAVITY, OPT_CURVE_MODEL, OPT_EXACT_GRADIENT, OPT_ADHESION,
	OPT_TRACTIVE_EFFORT, OPT_JSON, OPT_HELP, OPT_TRAIN,
	OPT_REVERSE,            /* --reverse: in the options of the commands that run a route */
	OPT_SIM_MASS_MODEL, OPT_SIM_RTOL, OPT_SIM_MIN_START_ACCEL, /* cli_sim.h */
	OPT_FROM_STOP, OPT_TO_STOP, OPT_STOPS, /* --from STOP, --to STOP: of those that run part of one */
	OPT_CMD_BASE = 300,
	CLI_OPT_END = 384       /* above every option value */
};

#define CLI_COMMON_OPTIONS                                                    \
	{"stock", required_argument, NULL, OPT_STOCK},                        \
	{"gravity", required_argument, NULL, OPT_GRAVITY},                    \
	{"curve-model", required_argument, NULL, OPT_CURVE_MODEL},            \
	{"exact-gradient", no_argument, NULL, OPT_EXACT_GRADIENT},            \
	{"adhesion", required_argument, NULL, OPT_ADHESION},                  \
	{"tractive-effort", required_argument, NULL, OPT_TRACTIVE_EFFORT},    \
	{"json", no_argument, NULL, OPT_JSON},                                \
	{"train", required_argument, NULL, OPT_TRAIN},                        \
	{"help", no_argument, NULL, OPT_HELP}

/* --stock DIR may be repeated; the shipped directory comes after them */
#define CLI_MAX_STOCK 16
#define CLI_SHIPPED_STOCK "rolling_stock"

struct cli_common {
	const char *cmd;              /* subcommand name, for messages */
	const char *stock[CLI_MAX_STOCK];  /* --stock DIR, in the order given */
	int nstock;
	const char *train_spec;
	struct ts_phys_opts phys;
	int json;
	int help;
	int reverse;                  /* --reverse: the route run the other way */
	const char *from, *to;        /* --from STOP, --to STOP: the run between two of
					 its stops (NULL: the first, the last) */
	const char *stops;            /* --stops A,B,C: the stops served, the others
					 between passed (NULL: every one) */
	/* given[OPT - OPT_STOCK]: option OPT was on the command line */
	unsigned char given[CLI_OPT_END - OPT_STOCK];
};

void cli_common_init(struct cli_common *c, const char *cmd);
/** Handle a common option; returns 1 if handled, 0 if not common, -1 on a usage error. */
int cli_common_option(struct cli_common *c, int opt, const char *arg);

/** Parse a command-line value with optional unit; prints a usage error and returns -1. */
int cli_quantity(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		 const char *default_unit, double *out);

/** The plausible range of a command-line quantity: the range of the file
 * field it stands for (docs/FORMATS.md), checked with ts_units_in_range so
 * that its ends are exact in the unit the user wrote. */
struct cli_range {
	double lo, hi;       /* SI */
	int lo_open;         /* more than @lo, rather than at least */
	double res;          /* a value closer to 0 than this, not 0, is refused (0: none) */
	const char *expect;  /* the range as the message gives it: "0 to 600 km/h" */
};
/* speeds along a route (a speed limit: at most 600 km/h), zero allowed or not */
extern const struct cli_range cli_route_speed, cli_route_speed_pos;
/* speeds of a vehicle (its max_speed: at most 1000 km/h) */
extern const struct cli_range cli_vehicle_speed, cli_vehicle_speed_pos;
extern const struct cli_range cli_gradient;     /* -100 to 100 permille */
extern const struct cli_range cli_curve_radius; /* a curve's radius: 1 mm to 20000 km */
extern const struct cli_range cli_route_length; /* a route's length: 1 mm to 20000 km */
extern const struct cli_range cli_route_position; /* a place on a route: 0 to 20000 km */
extern const struct cli_range cli_run_time;     /* a running time: up to 10^7 s */
extern const struct cli_range cli_effort;       /* a starting_effort: 100 N to 10 MN */
extern const struct cli_range cli_frequency;    /* an excitation: more than 0, at most 10 kHz */
/** cli_quantity, and the value within @r: a usage error naming the range
 * otherwise; returns -1 on either error. */
int cli_quantity_in(const char *cmd, const char *opt, const char *arg, enum ts_quantity q,
		    const char *default_unit, const struct cli_range *r, double *out);
/** Print "trainsim: CMD: message" and the help hint; returns EXIT_USAGE. */
int cli_usage(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/** Print "trainsim: message" for a library error; returns EXIT_INPUT. */
int cli_fail(const struct ts_err *e);
#define CLI_OPT_ERROR (-2)
/** getopt_long without getopt's own messages: an unknown option or a missing
 * value is reported here ("trainsim: CMD: unknown option '--x'") and returns
 * CLI_OPT_ERROR; -1 at the end of the options. */
int cli_getopt(const char *cmd, int argc, char **argv, const struct option *opts);
/** The next option of @c's subcommand that is not a common one: cli_getopt
 * with the common options handled (cli_common_option) on the way; -1 at the
 * end, CLI_OPT_ERROR after a usage error (printed).  Set optind = 1 before
 * the first call. */
int cli_next_option(struct cli_common *c, int argc, char **argv, const struct option *opts);
/** Whether option @opt (an OPT_ value) was on the command line, as
 * cli_next_option saw it: an option that does not apply to the mode asked
 * for is refused by name, never ignored. */
int cli_given(const struct cli_common *c, int opt);
/** The long name of option value @opt in @opts ("rtol"); "?" if none. */
const char *cli_option_name(const struct option *opts, int opt);
/** The long name of the first option of @opts on the command line that is
 * not in @allowed (OPT_ values ending in 0; --help is always allowed), or
 * NULL when every option given is allowed. */
const char *cli_given_other(const struct cli_common *c, const struct option *opts,
			    const int *allowed);
/** Write @b to stdout, reporting a write error; returns 0 or EXIT_INPUT. */
int cli_stdout(const struct ts_buf *b);

/** The stock over the search path: every --stock DIR in the order given,
 * then CLI_SHIPPED_STOCK.  NULL with @e set when a --stock DIR is not a
 * directory, or out of memory.  Free with ts_stock_free. */
struct ts_stock *cli_stock_open(const struct cli_common *c, struct ts_err *e);

/** The route file @path, run the other way (ts_route_reverse) with
 * --reverse, from --from to --to (ts_route_serve; default the first and the
 * last of --stops, or of the route), stopping at the stops of --stops (or
 * at every one) and passing the others; the stops named in the direction
 * of travel; *@out is the caller's (ts_route_free), NULL on failure with
 * @e set. */
enum ts_status cli_route_open(const struct cli_common *c, const char *path,
			      struct ts_route **out, struct ts_err *e);


/** --mass-model strip|point and --rtol R into @so; a usage error printed, -1. */
int cli_mass_model(const char *cmd, const char *arg, struct ts_sim_opts *so);
int cli_rtol(const char *cmd, const char *arg, struct ts_sim_opts *so);
/** --min-start-acceleration A (m/s2 unless a unit is given, 0 to 2) into
 * *@out; a usage error printed, -1. */
int cli_min_start_accel(const char *cmd, const char *arg, double *out);

#define CLI_MAX_PLOTS 8
/** --plot FILE: the format comes from the name, so a bad one is bad usage
 * (printed, EXIT_USAGE); at most CLI_MAX_PLOTS. */
int cli_add_plot(const char *cmd, const char **plots, int *n, const char *arg);
/* ---- outputs and signals (cli_out.c) ---- */

/** The program's table of temporary files and directories (for every
 * ts_write_file, ts_plot_* and ts_outdir_* call), which the signal
 * handler empties. */
struct ts_tmp_table *cli_tmps(void);
/** Catch SIGINT, SIGTERM and SIGHUP (those not ignored from the start,
 * as under nohup): the handler removes what the table notes, then the
 * signal ends the process with its default action (status 128+N).  Once,
 * from main(). */
void cli_signals_init(void);
/** ts_write_file of @b's text to @path with the table; TS_ERR_NOMEM when
 * @b is incomplete. */
enum ts_status cli_write(const struct ts_buf *b, const char *path, struct ts_err *e);
/** Whether output @name belongs to the set of --out @outdir (NULL: no
 * --out): a relative name goes into DIR, beside summary.json; an absolute
 * one is written alone. */
int cli_in_set(const char *outdir, const char *name);

/** One file a command writes: a text (@text) or a picture (@text NULL,
 * drawn by the command's cli_draw), into the --out set or alone. */
struct cli_output {
	const char *name;          /* the name in the set, or the path given */
	int in_set;                /* 1: a member of the --out set */
	const struct ts_buf *text;
};
/** Draw the command's picture at @path (ts_plot_*, with cli_tmps()). */
typedef enum ts_status (*cli_draw)(const char *path, const void *arg, struct ts_err *e);
/** The most outputs of one command: summary.json, course.csv, advice.csv,
 * --csv, --advice-csv and the pictures. */
#define CLI_MAX_OUTPUTS (7 + CLI_MAX_PLOTS)
/** Add @plots (@n --plot names) to @outs (*@n_outs of them): those
 * cli_in_set puts in the set of @outdir as members, the others alone. */
void cli_add_plot_outputs(struct cli_output *outs, size_t *n_outs, const char *outdir,
			  const char *const *plots, int n);
/**
 * The one way a command's files are written: the members of the set, in
 * the order of @outs, into *@od (begun by ts_outdir_begin; NULL without
 * --out), which is then committed, swapping the whole set in; then the
 * outputs named alone, in order.  The first failure is printed (cli_fail)
 * and ends the writing, the set dropped.  *@od is NULL on return.
 * Returns 0 or EXIT_INPUT.
 */
int cli_write_outputs(struct ts_outdir **od, const struct cli_output *outs, size_t n,
		      cli_draw draw, const void *arg);

int cmd_forces(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_timetable_build(int argc, char **argv);
int cmd_headway(int argc, char **argv);
int cmd_maxload(int argc, char **argv);
int cmd_maxgrade(int argc, char **argv);
int cmd_timetable(int argc, char **argv);
int cmd_convert(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_excite(int argc, char **argv);
int cmd_response(int argc, char **argv);

#endif
