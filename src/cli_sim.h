/* cli_sim.h - the simulator's options that the newer commands share
 * (--mass-model, --rtol, --min-start-acceleration), as one table entry and
 * one handler (cli_common.c): `headway` and `timetable build`. */
#ifndef TRAINSIM_CLI_SIM_H
#define TRAINSIM_CLI_SIM_H

#include "cli.h"

/* the simulator's options of the commands that run a train (cli_sim_option) */
#define CLI_SIM_OPTIONS                                                            \
	{"mass-model", required_argument, NULL, OPT_SIM_MASS_MODEL},               \
	{"rtol", required_argument, NULL, OPT_SIM_RTOL},                           \
	{"min-start-acceleration", required_argument, NULL, OPT_SIM_MIN_START_ACCEL}
/** Handle one of CLI_SIM_OPTIONS into @so: 1 if handled, 0 if not one of
 * them, -1 after a usage error (printed). */
int cli_sim_option(const char *cmd, int opt, const char *arg, struct ts_sim_opts *so);

#endif
