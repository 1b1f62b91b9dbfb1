/* advice.h - driver advice as a file: the advice of every section of a
 * route read back from the advice CSV or from the JSON of a timetable or a
 * run, each stretch checked against the route; and the stretches that
 * tell a driver how to drive a section as a drive (struct ts_drive) does. */
#ifndef TRAINSIM_ADVICE_H
#define TRAINSIM_ADVICE_H

#include <stddef.h>

#include "trainsim/route.h"
#include "trainsim/sim.h"
#include "trainsim/status.h"

/** The most stretches one advice file gives. */
#define TS_ADVICE_MAX_STRETCHES 10000000

/**
 * Advice read from a file for the sections of one route (section i runs
 * from stop i to stop i + 1): made by ts_advice_load, freed by
 * ts_advice_free.  Every stretch lies inside its section, from_m < to_m,
 * in order of position without overlapping, with a known action and a
 * speed of 0 to 600 km/h (in m/s).
 */
struct ts_advice_plan {
	char *file;                  /* the path read (a copy) */
	size_t nsections;            /* the route's stops less one */
	struct ts_drive *drives;     /* [nsections]: section i's advice, ready for
					ts_sim_run_drive (nadvice 0: none given, so it is
					driven in minimum time); the advice points into
					@stretches */
	size_t nstretches;
	struct ts_advice *stretches; /* [nstretches], every section's in order */
	size_t nadvised;             /* the sections with at least one stretch */
};

/**
 * Read the advice of @path for @route (borrowed for the call): either the
 * advice CSV (`timetable --eco --advice-csv`; header
 * `section,from_m,to_m,action,speed_kmh`, from_km, to_km and speed_mps
 * also taken) or a JSON object with "sections", each with its "advice"
 * list of {from_m, to_m, action, speed_kmh} (the JSON of `timetable --eco
 * --json` and of `run --advice --json`), chosen by the file's first
 * character other than a blank ('{' or '[': JSON).  docs/FORMATS.md gives both.  A file that breaks
 * a rule is TS_ERR_SYNTAX or TS_ERR_INPUT with "FILE:LINE:COL: what is
 * wrong (expected ...)" in @e; *@out is then NULL.
 */
enum ts_status ts_advice_load(const char *path, const struct ts_route *route,
			      struct ts_advice_plan **out, struct ts_err *e);
/** Free @p and what it holds; NULL is allowed. */
void ts_advice_free(struct ts_advice_plan *p);

/**
 * The stretches that tell a driver how to drive the section from @from_m
 * to @to_m as @d does: its advice (borrowed from @d); for the minimum-time
 * drive (NULL, or TS_DRIVE_INIT's cruise, scale and coasting point), one
 * power stretch over the section at the ceiling (speed 0), written into
 * *@one; for a drive that is no advice (a speed cap, a scaled ceiling or
 * a coasting point of its own), none.  Returns how many, *@out pointing at
 * them (NULL with none).
 */
size_t ts_advice_of_drive(const struct ts_drive *d, double from_m, double to_m,
			  struct ts_advice *one, const struct ts_advice **out);

/** Whether stretch @a is shorter than TS_RES_LENGTH_M, the resolution of
 * positions: the reports leave such a stretch out (the train drives it at
 * full effort on a replay), so that what they write reads back. */
int ts_advice_too_short(const struct ts_advice *a);

/**
 * What drive @d does where it gives no advice, as a phrase into @buf (@n
 * bytes): "every speed ceiling scaled by 0.873", "speeds capped at 95.0
 * km/h, coasting from 12.345 km", or "full effort" for the minimum-time
 * drive.
 */
void ts_advice_drive_phrase(char *buf, size_t n, const struct ts_drive *d);

#endif
