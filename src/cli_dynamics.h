/* cli_dynamics.h - what the vertical-dynamics commands share: `trainsim
 * modes`, `excite` and `response` (cli_modes.c, cli_excite.c,
 * cli_response.c) read one family of options (cli_dynamics.c). */
#ifndef TRAINSIM_CLI_DYNAMICS_H
#define TRAINSIM_CLI_DYNAMICS_H

#include "cli.h"

enum { OPT_VEHICLE = OPT_CMD_BASE, OPT_SPEED, OPT_SLEEPER, OPT_WAVELENGTH, OPT_MODE_F, OPT_BAND,
       OPT_SINE, OPT_DIP, OPT_MODEL, OPT_DISTANCE, OPT_CSV, OPT_PROFILE, OPT_RANDOM, OPT_SEED,
       OPT_WAVEBAND, OPT_ROUTE, OPT_FROM, OPT_TO, OPT_BIN, OPT_MASS_MODEL, OPT_RTOL,
       OPT_MIN_START_ACCEL };

/* Every command of the family takes every option of the table, so that one
 * given to a command it does not apply to is read as any other (a bad value
 * is a usage error first) and then refused by name ("--speed does not
 * apply to modes ..."), never taken for an unknown option. */
extern const struct option cli_dyn_options[];

/* The family's command line, read (cli_dyn_parse) */
struct cli_dyn {
	struct cli_common c;
	const char *vehicle, *csv;
	struct ts_track_profile zt;
	int nzt, dof2, dip_at_given, distance_given;
	double distance;
	double speed, sleeper, modef, band;
	double wl[16];
	size_t nwl;
	/* response: a CSV or random profile, along a run */
	const char *profile, *route;
	const struct ts_zt_psd *psd;
	unsigned long long seed;
	int seed_given, band_given;
	double lambda_min, lambda_max;
	double from, to, bin;
	struct ts_sim_opts so;
};

/** The command line of @cmd into *@a; a usage error, or with --help @usage,
 * printed here.  Returns 0 or EXIT_USAGE; a->c.help says the help was
 * printed. */
int cli_dyn_parse(const char *cmd, const char *usage, int argc, char **argv, struct cli_dyn *a);
/** Every option given that is not in @allowed (ending in 0) is refused:
 * "--NAME does not apply to @mode@why"; a usage error printed, EXIT_USAGE. */
int cli_dyn_refuse_others(const struct cli_dyn *a, const int *allowed, const char *mode,
			  const char *why);
/** The bounce-pitch modes of --vehicle into @m; a message printed and
 * EXIT_INPUT when the vehicle is not found or has no suspension block. */
int cli_dyn_load_modes(struct cli_dyn *a, struct ts_mode m[2], struct ts_err *e);

#endif
