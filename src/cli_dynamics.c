/* cli_dynamics.c - the options of the vertical-dynamics commands
 * (`trainsim modes`, `excite` and `response`: cli_modes.c, cli_excite.c,
 * cli_response.c), one family that each of them reads whole. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_dynamics.h"

const struct option cli_dyn_options[] = {
	CLI_COMMON_OPTIONS,
	{"vehicle", required_argument, NULL, OPT_VEHICLE},
	{"speed", required_argument, NULL, OPT_SPEED},
	{"sleeper-spacing", required_argument, NULL, OPT_SLEEPER},
	{"wavelength", required_argument, NULL, OPT_WAVELENGTH},
	{"mode-frequency", required_argument, NULL, OPT_MODE_F},
	{"band", required_argument, NULL, OPT_BAND},
	{"sine", required_argument, NULL, OPT_SINE},
	{"dip", required_argument, NULL, OPT_DIP},
	{"model", required_argument, NULL, OPT_MODEL},
	{"distance", required_argument, NULL, OPT_DISTANCE},
	{"csv", required_argument, NULL, OPT_CSV},
	{"profile", required_argument, NULL, OPT_PROFILE},
	{"random", required_argument, NULL, OPT_RANDOM},
	{"seed", required_argument, NULL, OPT_SEED},
	{"wavelengths", required_argument, NULL, OPT_WAVEBAND},
	{"route", required_argument, NULL, OPT_ROUTE},
	{"reverse", no_argument, NULL, OPT_REVERSE},
	{"from", required_argument, NULL, OPT_FROM},
	{"to", required_argument, NULL, OPT_TO},
	{"bin", required_argument, NULL, OPT_BIN},
	{"mass-model", required_argument, NULL, OPT_MASS_MODEL},
	{"rtol", required_argument, NULL, OPT_RTOL},
	{"min-start-acceleration", required_argument, NULL, OPT_MIN_START_ACCEL},
	{NULL, 0, NULL, 0}};

/* Two lengths "X,Y" (and a third when @third is not NULL: "X,Y[,Z]");
 * returns 0 or a usage error already printed. */
static int two_lengths(const char *cmd, const char *opt, const char *arg, const char *example,
		       double *x1, double *x2, double *third, int *have_third)
{
	char buf[128], *comma, *comma2 = NULL;
	snprintf(buf, sizeof buf, "%s", arg);
	if (!(comma = strchr(buf, ',')))
		return cli_usage(cmd, "--%s takes %s separated by a comma, such as %s", opt,
				 third ? "two or three lengths" : "two lengths", example);
	*comma = '\0';
	if (third && (comma2 = strchr(comma + 1, ',')))
		*comma2 = '\0';
	if (cli_quantity(cmd, opt, buf, TS_Q_LENGTH, "m", x1) ||
	    cli_quantity(cmd, opt, comma + 1, TS_Q_LENGTH, "m", x2) ||
	    (comma2 && cli_quantity(cmd, opt, comma2 + 1, TS_Q_LENGTH, "m", third)))
		return EXIT_USAGE;
	if (have_third)
		*have_third = comma2 != NULL;
	return 0;
}

/* Option @opt (its value in optarg) into @a when it is the vehicle, the
 * speed or one of the excitation's: 0, or a usage error printed
 * (EXIT_USAGE); -1 for another option. */
static int excite_option(const char *cmd, int opt, struct cli_dyn *a)
{
	char *end;
	switch (opt) {
	case OPT_VEHICLE:
		a->vehicle = optarg;
		break;
	case OPT_SPEED:
		if (cli_quantity_in(cmd, "speed", optarg, TS_Q_SPEED, "km/h",
				    &cli_vehicle_speed_pos, &a->speed))
			return EXIT_USAGE;
		break;
	case OPT_SLEEPER:
		if (cli_quantity_in(cmd, "sleeper-spacing", optarg, TS_Q_LENGTH, "m",
				    &cli_route_length, &a->sleeper))
			return EXIT_USAGE;
		break;
	case OPT_WAVELENGTH:
		if (a->nwl == 15)
			return cli_usage(cmd, "at most 15 --wavelength values");
		if (cli_quantity_in(cmd, "wavelength", optarg, TS_Q_LENGTH, "m", &cli_route_length,
				    &a->wl[a->nwl]))
			return EXIT_USAGE;
		a->nwl++;
		break;
	case OPT_MODE_F:
		if (cli_quantity_in(cmd, "mode-frequency", optarg, TS_Q_FREQUENCY, "Hz",
				    &cli_frequency, &a->modef))
			return EXIT_USAGE;
		break;
	case OPT_BAND:
		a->band = strtod(optarg, &end);
		if (end == optarg || *end || !(a->band > 0 && a->band < 1))
			return cli_usage(cmd, "--band '%s' is not a fraction between 0 and 1", optarg);
		break;
	default:
		return -1;
	}
	return 0;
}

/* The same for the options of the track profile. */
static int profile_option(const char *cmd, int opt, struct cli_dyn *a)
{
	char *end;
	switch (opt) {
	case OPT_SINE: {
		double x1, x2;
		if (two_lengths(cmd, "sine", optarg, "2mm,20m", &x1, &x2, NULL, NULL))
			return EXIT_USAGE;
		if (!(ts_units_in_range(x1, 0, 1) && x2 >= TS_RES_LENGTH_M &&
		      ts_units_in_range(x2, 0, 2e7)))
			return cli_usage(cmd, "--sine needs an amplitude from 0 to 1 m and a "
					      "wavelength from 1 mm to 20000 km");
		a->nzt++;
		a->zt = (struct ts_track_profile){.kind = TS_ZT_SINE, .amplitude_m = x1,
						  .wavelength_m = x2};
		break;
	}
	case OPT_DIP: {
		double x1, x2, at = 20;
		if (two_lengths(cmd, "dip", optarg, "2m,5mm or 2m,5mm,1.2km", &x1, &x2, &at,
				&a->dip_at_given))
			return EXIT_USAGE;
		if (!(x1 >= TS_RES_LENGTH_M && ts_units_in_range(x1, 0, 2e7) && x2 > 0 &&
		      ts_units_in_range(x2, 0, 1) && ts_units_in_range(at, 0, 2e7)))
			return cli_usage(cmd, "--dip needs a length from 1 mm to 20000 km, a depth "
					      "greater than zero and at most 1 m, and a place from "
					      "0 to 20000 km");
		a->nzt++;
		a->zt = (struct ts_track_profile){.kind = TS_ZT_DIP, .dip_at_m = at,
						  .dip_length_m = x1, .dip_depth_m = x2};
		break;
	}
	case OPT_PROFILE:
		a->profile = optarg;
		a->nzt++;
		a->zt = (struct ts_track_profile){.kind = TS_ZT_TABLE};
		break;
	case OPT_RANDOM:
		if (!strcmp(optarg, "low"))
			a->psd = &ts_zt_psd_low;
		else if (!strcmp(optarg, "high"))
			a->psd = &ts_zt_psd_high;
		else
			return cli_usage(cmd, "--random '%s' is not low or high (the ORE B176 "
					      "disturbance levels)", optarg);
		a->nzt++;
		a->zt = (struct ts_track_profile){.kind = TS_ZT_TABLE};
		break;
	case OPT_SEED:
		/* up to LONG_MAX, so that the JSON prints it exactly */
		errno = 0;
		a->seed = strtoull(optarg, &end, 10);
		if (end == optarg || *end || errno || !isdigit((unsigned char)optarg[0]) ||
		    a->seed > (unsigned long long)LONG_MAX)
			return cli_usage(cmd, "--seed '%s' is not a whole number from 0 to %ld",
					 optarg, LONG_MAX);
		a->seed_given = 1;
		break;
	case OPT_WAVEBAND:
		if (two_lengths(cmd, "wavelengths", optarg, "1m,120m", &a->lambda_min,
				&a->lambda_max, NULL, NULL))
			return EXIT_USAGE;
		if (!(a->lambda_min >= 0.5 && a->lambda_max > a->lambda_min &&
		      a->lambda_max <= 1000))
			return cli_usage(cmd, "--wavelengths needs the shortest at least 0.5 m and "
					      "the longest above it and at most 1000 m");
		a->band_given = 1;
		break;
	default:
		return -1;
	}
	return 0;
}

/* The same for the options of the response, at a speed or along a run. */
static int run_option(const char *cmd, int opt, struct cli_dyn *a)
{
	switch (opt) {
	case OPT_ROUTE:
		a->route = optarg;
		break;
	case OPT_FROM:
	case OPT_TO: {
		double *x = opt == OPT_FROM ? &a->from : &a->to;
		if (cli_quantity_in(cmd, opt == OPT_FROM ? "from" : "to", optarg, TS_Q_LENGTH,
				    "km", &cli_route_position, x))
			return EXIT_USAGE;
		break;
	}
	case OPT_BIN:
		if (cli_quantity(cmd, "bin", optarg, TS_Q_LENGTH, "m", &a->bin))
			return EXIT_USAGE;
		if (!(a->bin >= 1 && a->bin <= 1e6))
			return cli_usage(cmd, "--bin must be from 1 m to 1000 km");
		break;
	case OPT_MASS_MODEL:
		if (cli_mass_model(cmd, optarg, &a->so))
			return EXIT_USAGE;
		break;
	case OPT_RTOL:
		if (cli_rtol(cmd, optarg, &a->so))
			return EXIT_USAGE;
		break;
	case OPT_MIN_START_ACCEL:
		if (cli_min_start_accel(cmd, optarg, &a->so.min_start_accel_mps2))
			return EXIT_USAGE;
		break;
	case OPT_MODEL:
		if (!strcmp(optarg, "1dof"))
			a->dof2 = 0;
		else if (!strcmp(optarg, "2dof"))
			a->dof2 = 1;
		else
			return cli_usage(cmd, "--model '%s' is not 1dof or 2dof", optarg);
		break;
	case OPT_DISTANCE:
		if (cli_quantity(cmd, "distance", optarg, TS_Q_LENGTH, "m", &a->distance))
			return EXIT_USAGE;
		if (!(a->distance > 0 && a->distance <= 1e5))
			return cli_usage(cmd, "--distance must be more than 0 and at most 100 km");
		a->distance_given = 1;
		break;
	case OPT_CSV:
		a->csv = optarg;
		break;
	default:
		return -1;
	}
	return 0;
}

int cli_dyn_parse(const char *cmd, const char *usage, int argc, char **argv, struct cli_dyn *a)
{
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, cmd);
	a->speed = a->modef = NAN;
	a->sleeper = 0.6;
	a->band = 0.1;
	a->seed = 1;
	a->lambda_min = 1;
	a->lambda_max = 120;
	a->from = a->to = NAN;
	a->bin = 1000;
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	a->so = so;
	int opt;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, cli_dyn_options)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		int r = excite_option(cmd, opt, a);
		if (r < 0)
			r = profile_option(cmd, opt, a);
		if (r < 0)
			r = run_option(cmd, opt, a);
		if (r)
			return EXIT_USAGE;
	}
	if (optind < argc)
		return cli_usage(cmd, "unexpected argument '%s'", argv[optind]);
	if (a->c.reverse && !a->route && !a->c.help)
		return cli_usage(cmd, "--reverse needs a run along a route (--route FILE), which it "
				      "runs the other way");
	if (a->c.help)
		fputs(usage, stdout);
	return 0;
}

int cli_dyn_refuse_others(const struct cli_dyn *a, const int *allowed, const char *mode,
			  const char *why)
{
	const char *name = cli_given_other(&a->c, cli_dyn_options, allowed);
	return name ? cli_usage(a->c.cmd, "--%s does not apply to %s%s", name, mode, why) : 0;
}

int cli_dyn_load_modes(struct cli_dyn *a, struct ts_mode m[2], struct ts_err *e)
{
	struct ts_stock *st = cli_stock_open(&a->c, e);
	const struct ts_vehicle *v;
	int rc = 0;
	if (!st || ts_stock_find(st, a->vehicle, &v, e) ||
	    (!v->suspension.present &&
	     ts_err_set(e, TS_ERR_INPUT, "%s: vehicle '%s' has no suspension block (body_mass, "
					 "pitch_inertia, unsprung_mass, front, rear)", v->file, a->vehicle)) ||
	    ts_dyn_modes(&v->suspension, m, e))
		rc = cli_fail(e);
	ts_stock_free(st);
	return rc;
}
