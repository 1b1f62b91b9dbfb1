/* main.c - the trainsim command: argv -> subcommand -> exit status.
 * 0 done, 1 bad input or no solution, 2 bad usage. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
	"Usage: trainsim COMMAND [OPTIONS]\n"
	"Train run-time, energy and traction calculations.\n"
	"\n"
	"Commands:\n"
	"  forces     resistance, effort and adhesion of a train at one speed and place\n"
	"  run        running time and energy of a train over a route\n"
	"  maxload    the heaviest trailing load behind given locomotives\n"
	"  maxgrade   the steepest gradient a train can take\n"
	"  timetable  a timetable against the minimum running time; energy-efficient driving\n"
	"  headway    the least headway between trains on a line with signals\n"
	"  convert    a railtoolkit or OSRD file as the equivalent trainsim file\n"
	"  modes      bounce and pitch modes of a vehicle body\n"
	"  excite     excitation frequencies of a speed against track and vehicle modes\n"
	"  response   dynamic wheel loads of a vehicle body over a track profile\n"
	"  version    print the version\n"
	"\n"
	"'trainsim COMMAND --help' describes each command.\n";

struct command {
	const char *name;
	int (*fn)(int, char **);
};

static const struct command commands[] = {
	{"forces", cmd_forces},
	{"run", cmd_run},
	{"maxload", cmd_maxload},
	{"maxgrade", cmd_maxgrade},
	{"timetable", cmd_timetable},
	{"headway", cmd_headway},
	{"convert", cmd_convert},
	{"modes", cmd_modes},
	{"excite", cmd_excite},
	{"response", cmd_response},
};

int main(int argc, char **argv)
{
	if (argc < 2) {
		fputs(usage, stderr);
		return EXIT_USAGE;
	}
	cli_signals_init();
	const char *cmd = argv[1];
	if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
		fputs(usage, stdout);
		return 0;
	}
	if (!strcmp(cmd, "--version") || !strcmp(cmd, "version")) {
		printf("trainsim %s\n", TS_VERSION);
		return 0;
	}
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (!strcmp(cmd, commands[i].name))
			return commands[i].fn(argc - 1, argv + 1);
	const char *names[sizeof commands / sizeof commands[0]];
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		names[i] = commands[i].name;
	const char *best = ts_did_you_mean(cmd, names, sizeof names / sizeof names[0]);
	if (best)
		fprintf(stderr, "trainsim: unknown command '%s' (did you mean '%s'?)\n", cmd, best);
	else
		fprintf(stderr, "trainsim: unknown command '%s'\n", cmd);
	fprintf(stderr, "Try 'trainsim --help'.\n");
	return EXIT_USAGE;
}
