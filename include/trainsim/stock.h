/* stock.h - rolling stock: vehicle types read from a search path of
 * directories (DIR/ID.yaml) or from files named by path, and trains
 * (consists) built from them with a spec string such as
 * "2*el18 + 980t*wagon_4x18t".  All values SI. */
#ifndef TRAINSIM_STOCK_H
#define TRAINSIM_STOCK_H

#include <stddef.h>

#include "trainsim/status.h"

enum ts_kind { TS_KIND_LOCOMOTIVE, TS_KIND_MULTIPLE_UNIT, TS_KIND_COACH, TS_KIND_WAGON };

/** A piecewise-linear table y(x), x strictly increasing, held flat beyond its ends. */
struct ts_table {
	size_t n;
	double *x, *y;
};

enum ts_adh_model {
	TS_ADH_VEHICLE = 0, /* as a run option: keep each vehicle's own model */
	TS_ADH_CK,          /* Curtius-Kniffler 0.161 + 7.5/(v + 44), v in km/h */
	TS_ADH_CHAPTER,     /* the source chapter's 0.139 + 4.48/(v + 34.2), v in km/h
			       (7.3.2, headed "UIC" there; no UIC leaflet found for it) */
	TS_ADH_CONST,       /* constant mu */
	TS_ADH_TABLE,       /* mu over speed */
	TS_ADH_NONE         /* no adhesion limit (as tools that model none) */
};

struct ts_adhesion {
	enum ts_adh_model model;
	double mu;              /* TS_ADH_CONST */
	struct ts_table table;  /* TS_ADH_TABLE: speed_mps -> mu (owned by the vehicle) */
};

/**
 * Basic resistance of one vehicle: a part proportional to its running weight
 * (w = a + b v + c (v + headwind)^2 per mille, v in m/s) plus an absolute
 * Davis part for the whole vehicle, A + B v + C (v + headwind)^2 (N, N s/m,
 * N s^2/m^2).  Every file form reduces to this; a specific term written as a
 * force per mass (daN/t) is in the absolute part, so that its force does not
 * depend on the gravity of a run.
 */
struct ts_resistance {
	/* mechanical, per mille of running weight: a + b v */
	double a_permille, b_permille_s_per_m;
	/* aerodynamic, per mille of running weight: c (v + headwind)^2 */
	double c_permille_s2_per_m2, headwind_mps;
	/* absolute for the whole vehicle; the C term is aerodynamic and takes
	 * the headwind too (0 in the davis form, which has none) */
	double a_N, b_Ns_per_m, c_Ns2_per_m2;
	int on_empty_mass;   /* specific terms on the empty (tare) mass: the per mille ones here, those per mass when read */
};

/** Vertical suspension of a vehicle body on two wheelsets or bogies (seed
 * 7.4.3): front at L1 ahead of the body's centre of mass, rear at L2 behind;
 * body displacement at the front z + chi L1, at the rear z - chi L2.  The
 * longitudinal forces reach the body through traction rods at
 * drawbar_height_m below its centre of mass, each of stiffness
 * traction_rod_stiffness_N_per_m (seed Assignment 2; 0 when not given:
 * rigid rods, see pitch.h). */
struct ts_suspension {
	int present;
	double body_mass_kg, pitch_inertia_kgm2, unsprung_mass_kg; /* unsprung: per wheelset */
	double k1_N_per_m, c1_Ns_per_m, L1_m;   /* front */
	double k2_N_per_m, c2_Ns_per_m, L2_m;   /* rear */
	double drawbar_height_m;                /* traction rods below the centre of mass */
	double traction_rod_stiffness_N_per_m;  /* k_tr of each of the two rods; 0: rigid */
};

struct ts_vehicle {
	char id[64];
	char name[128];
	char file[512];             /* read from: its vehicle file, or the train file that defines it */
	enum ts_kind kind;
	double tare_mass_kg;        /* empty mass */
	double mass_kg;             /* running mass (tare + load, or loaded mass) */
	double adhesive_mass_kg;    /* mass on driven axles (0 for trailers) */
	double max_axle_load_kg;    /* 0 when not stated */
	double length_m;
	double max_speed_mps;
	double rotating_mass_factor; /* on the tare: m_eff = mass_kg + (factor - 1) tare_mass_kg */
	long axles, driven_axles;
	struct ts_resistance res;
	/* starting (breakaway) resistance at rest, per mille of the running
	 * weight: stated, or the default of the vehicle's kind; or, stated as a
	 * force per mass (daN/t), in N per kg of the running mass */
	double starting_resistance_permille;
	double starting_resistance_N_per_kg;
	int starting_resistance_stated;

	int has_traction;
	double power_W;             /* at the wheel; INFINITY when only a table is given */
	double starting_effort_N;
	struct ts_table effort;     /* speed_mps -> force_N; n == 0 when absent */
	double efficiency;          /* wheel power / input power */
	int diesel;                 /* 1 diesel (fuel), 0 electric */
	struct ts_adhesion adhesion;
	double aux_power_W;

	struct ts_suspension suspension;
	double brake_decel_mps2;    /* service deceleration; 0 when not stated */
	double brake_force_N;       /* braking force; 0 when not stated */
	double regen_force_N, regen_power_W, regen_efficiency;
};

/** Load one vehicle file (its id must equal the file name without the
 * ending).  @v->file keeps @path.  On failure *out is NULL and @e says why. */
enum ts_status ts_vehicle_load(const char *path, struct ts_vehicle **out, struct ts_err *e);
void ts_vehicle_free(struct ts_vehicle *v);

/**
 * A library of vehicle types read lazily from a search path of directories:
 * vehicle ID is DIR/ID.yaml of the first directory that holds that file.
 * The stock also keeps every vehicle file and train file that a spec or a
 * lookup names by its path, read once (one file is one entry, however its
 * path is written), so that they live as long as the stock.
 */
struct ts_stock;
/** One directory; NULL only when out of memory.  Free with ts_stock_free. */
struct ts_stock *ts_stock_open(const char *dir);
/** The directories @dirs[0 .. @ndirs - 1], searched in that order (the
 * strings are copied, trailing '/' dropped; a directory named twice keeps
 * its first place; @ndirs may be 0, then only paths are found; an empty
 * name is ".", never the root).  A directory that does not exist holds
 * nothing.  NULL only when out of memory. */
struct ts_stock *ts_stock_open_path(const char *const *dirs, size_t ndirs);
void ts_stock_free(struct ts_stock *s);
/** The search path: sets *@dirs to the stock's directories (borrowed, alive
 * as long as @s) and returns how many. */
size_t ts_stock_dirs(const struct ts_stock *s, const char *const **dirs);
/**
 * Find (loading on first use) vehicle @id in the first directory that holds
 * ID.yaml; or, when @id is a path (it holds a '/' or ends in .yaml, .yml or
 * .json), the vehicle file it names, relative to the working directory.
 * The pointer lives as long as @s.  An unknown id gets a did-you-mean or
 * the ids the directories hold, and the directories searched (a stock of
 * one directory names it only when nothing is close); a bad file gives its
 * own FILE:LINE:COL.
 */
enum ts_status ts_stock_find(struct ts_stock *s, const char *id, const struct ts_vehicle **out,
		  struct ts_err *e);
/** List the ids in the stock's directories (for did-you-mean), each once,
 * sorted; caller frees each and the array with free(). */
size_t ts_stock_ids(const struct ts_stock *s, char ***ids);

/** One group of identical vehicles in a train. */
struct ts_group {
	const struct ts_vehicle *v;   /* borrowed from the stock */
	double count;                 /* may be fractional for a mass given in t */
};

/** A train: groups in order from the front, with derived totals. */
struct ts_train {
	char spec[512];
	size_t ngroups;
	struct ts_group *groups;
	double mass_kg;               /* sum of running masses */
	double eff_mass_kg;           /* sum of mass + (rotating_mass_factor - 1) tare */
	double length_m;
	double max_speed_mps;         /* lowest vehicle max speed */
	double adhesive_mass_kg;      /* over the traction units */
	double starting_effort_N;     /* over the traction units */
	double brake_decel_mps2;      /* lowest stated service deceleration */
	double brake_force_N;         /* sum of stated braking forces */
	double aux_power_W;
	size_t traction_units;
	size_t nown;
	struct ts_vehicle **own;      /* vehicles defined in a train file, owned */
};

/**
 * Parse @spec and look its vehicles up in @stock.  A spec joins terms with
 * '+', each an optional count "N*" or a trailing mass "980t*" and then a
 * vehicle id ("2*el18 + 980t*wagon_4x18t"), or a path (a term that holds a
 * '/' or ends in .yaml, .yml or .json, relative to the working directory):
 * a vehicle file, or a train file (one with `consist:`, or railtoolkit or
 * OSRD rolling stock) whose whole consist stands there (it takes no count
 * or mass).  Vehicle ids must name one vehicle in a train.  A spec that is
 * one path alone is a train file as such (its consist as the spec, its own
 * vehicles owned by the train) or a vehicle file (a train of one vehicle).
 * Errors are placed as "--train:1:COL"; a file's own errors keep its
 * FILE:LINE:COL.  The train borrows the vehicles from @stock, which must
 * outlive it.
 */
enum ts_status ts_train_build(struct ts_stock *stock, const char *spec, struct ts_train **out,
		   struct ts_err *e);
/** The same for a spec written in a file: its character at offset k is
 * placed as "@file:@line:(@col + k)" (the spec's first character at @col),
 * and its paths stay relative to the working directory. */
enum ts_status ts_train_build_at(struct ts_stock *stock, const char *spec, const char *file,
				 int line, int col, struct ts_train **out, struct ts_err *e);

/**
 * A train of @base followed by @count vehicles of type @wagon (count >= 0,
 * may be fractional: a trailing mass of count x @wagon->mass_kg; 0 gives a
 * copy of @base).  Its spec is @base's with " + MASSt*ID" added.  The new
 * train borrows every vehicle from @base (also @base's own ones) and
 * @wagon: @base, @wagon and the stock they come from must outlive it; free
 * it with ts_train_free before @base.  TS_ERR_INPUT for a bad count, a
 * wagon that has another vehicle's id, or a spec that would be longer than
 * 511 characters.
 */
enum ts_status ts_train_with_load(const struct ts_train *base, const struct ts_vehicle *wagon,
				  double count, struct ts_train **out, struct ts_err *e);
void ts_train_free(struct ts_train *t);

/** The first group of @t whose vehicle is @id, or with @id NULL the first
 * whose vehicle has a suspension block: its index into *@group and the
 * length of the vehicles ahead of it (counts times lengths, m) into
 * *@ahead_m (may be NULL).  Returns 1, or 0 with nothing set when there
 * is none (train_find.c). */
int ts_train_find(const struct ts_train *t, const char *id, size_t *group, double *ahead_m);

/** Name of a vehicle kind ("locomotive"). */
const char *ts_kind_name(enum ts_kind k);

#endif
