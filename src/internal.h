/* internal.h - declarations shared inside the library only.
 * The YAML tree (yaml.c), the steps of reading CSV text (csv.c) and the
 * helpers that read typed, unit-carrying fields from YAML with their file
 * positions (schema.c). */
#ifndef TRAINSIM_INTERNAL_H
#define TRAINSIM_INTERNAL_H

#include <stddef.h>

#include "grow.h"
#include "trainsim/trainsim.h"
#include "trainsim/output.h"

/* Limits that keep hostile input bounded. */
#define TS_MAX_FILE_BYTES (64L * 1024 * 1024)
#define TS_MAX_DEPTH 32
#define TS_MAX_SCALAR 4096
/* YAML nodes in one document: a node takes about 100 bytes, so 10^6 keep a
 * hostile file near 100 MB; a longer profile belongs in a CSV file */
#define TS_MAX_NODES 1000000

/* pi to more digits than a double holds (C11 has no M_PI) */
#define TS_PI 3.14159265358979323846

/* Three-point Gauss-Legendre on [-1, 1], exact for polynomials of degree
 * up to 5: nodes -sqrt(3/5), 0, sqrt(3/5), weights 5/9, 8/9, 5/9
 * (Abramowitz and Stegun, table 25.4); on [a, b] the node is
 * a + (b - a) (1 + x) / 2 and the weight (b - a) w / 2 */
static const double ts_gl3_x[3] = {-0.7745966692414834, 0, 0.7745966692414834};
static const double ts_gl3_w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};

enum ts_ykind { TS_Y_SCALAR, TS_Y_SEQ, TS_Y_MAP };

/** One node of a parsed YAML document; positions count from 1. */
struct ts_ynode {
	enum ts_ykind kind;
	int line, col;
	char *str;                 /* scalar text (TS_Y_SCALAR) */
	int quoted;                /* a quoted scalar: its text starts one column later */
	size_t n;                  /* items; a map holds key, value, key, value ... */
	size_t cap;                /* room for items */
	struct ts_ynode **items;
};

struct ts_ydoc {
	char *file;                /* name used in messages */
	struct ts_ynode *root;     /* NULL for an empty document */
};

/** Parse the YAML file @path into *@out (caller frees with ts_ydoc_free). */
enum ts_status ts_ydoc_load(const char *path, struct ts_ydoc **out, struct ts_err *e);
/** Parse YAML held in memory; @name is used in messages. */
enum ts_status ts_ydoc_parse(const char *name, const char *data, size_t len,
			     struct ts_ydoc **out, struct ts_err *e);
void ts_ydoc_free(struct ts_ydoc *d);

/** Read a whole file (at most TS_MAX_FILE_BYTES) into a NUL-terminated
 * buffer (caller frees).  "-" is standard input; otherwise only a regular
 * file or a pipe without a name (/dev/stdin, /dev/fd/N) is read, and
 * anything else (a named pipe, a device, a directory) is refused without
 * being waited for. */
enum ts_status ts_read_file(const char *path, char **out, size_t *len, struct ts_err *e);

/** What a file of mode @mode (st_mode) is, as a phrase: "a directory",
 * "a FIFO", "a character device" ... */
const char *ts_file_kind(unsigned mode);

/* --- CSV text (csv.c): the steps the CSV readers share --- */

/** Read @path as CSV text into a NUL-terminated buffer (caller frees); a
 * UTF-8 byte-order mark at its start is dropped; a file holding a NUL byte
 * is refused with that byte's line and column. */
enum ts_status ts_csv_load(const char *path, char **out, struct ts_err *e);
/** The same checks on text already read (@buf, NUL-terminated, *@len bytes):
 * a byte-order mark dropped in place (*@len shortened), a NUL byte refused. */
enum ts_status ts_csv_text(const char *path, char *buf, size_t *len, struct ts_err *e);
/** The next line with content from *@cursor, cut off in place at its
 * newline; blank lines and # comments are skipped.  *@lineno counts every
 * line taken, so it is the returned line's number (or, at the end, the
 * file's count of lines, the empty one after a final newline included:
 * 2 for "a\n").  NULL at the end. */
char *ts_csv_next_line(char **cursor, int *lineno);
/** Split @line at commas in place into at most @max fields @f, blanks and
 * a carriage return trimmed; returns the number of fields found (which may
 * be more than @max). */
size_t ts_csv_split(char *line, char **f, size_t max);
/** The fields @f[0 .. @n) of @line (its number @lineno, for messages) as
 * plain decimal numbers of magnitude at most 1e12 into @x; the error names
 * the field's column. */
enum ts_status ts_csv_numbers(const char *path, int lineno, const char *line, char *const *f,
			      size_t n, double *x, struct ts_err *e);

/* --- schema helpers (schema.c): each reports FILE:LINE:COL on failure --- */

/** Check that @map is a mapping whose keys are all in @allowed (NULL-ended);
 * an unknown key is named with a did-you-mean. */
enum ts_status ts_y_keys(const struct ts_ydoc *d, const struct ts_ynode *map,
			 const char *what, const char *const *allowed, struct ts_err *e);
/** Value of @key in @map, or NULL. */
const struct ts_ynode *ts_y_get(const struct ts_ynode *map, const char *key);
/** Value of a required @key; error naming the key when absent. */
enum ts_status ts_y_need(const struct ts_ydoc *d, const struct ts_ynode *map, const char *what,
			 const char *key, const struct ts_ynode **out, struct ts_err *e);

/** A scalar that is a quantity @q; stored in SI. */
enum ts_status ts_y_quantity(const struct ts_ydoc *d, const struct ts_ynode *n,
			     const char *key, enum ts_quantity q, double *si, struct ts_err *e);
/** Same, and the value must be > 0 (positive) or >= 0 (!positive). */
enum ts_status ts_y_quantity_min(const struct ts_ydoc *d, const struct ts_ynode *n,
				 const char *key, enum ts_quantity q, int positive,
				 double *si, struct ts_err *e);
/** Optional field: leaves *si unchanged when @key is absent. */
enum ts_status ts_y_opt_quantity(const struct ts_ydoc *d, const struct ts_ynode *map,
				 const char *key, enum ts_quantity q, int positive,
				 double *si, struct ts_err *e);
/** Required field. */
enum ts_status ts_y_req_quantity(const struct ts_ydoc *d, const struct ts_ynode *map,
				 const char *what, const char *key, enum ts_quantity q,
				 int positive, double *si, struct ts_err *e);
/** A scalar that is a specific resistance (TS_Q_SPECIFIC): per mille, or a
 * force per mass in N/kg (struct ts_specific); the caller checks the range. */
enum ts_status ts_y_specific(const struct ts_ydoc *d, const struct ts_ynode *n,
			     const char *key, struct ts_specific *out, struct ts_err *e);
/** A whole number in [lo, hi]. */
enum ts_status ts_y_int(const struct ts_ydoc *d, const struct ts_ynode *n, const char *key,
			long lo, long hi, long *out, struct ts_err *e);
/** A scalar string copied into @buf (at most @len - 1 bytes). */
enum ts_status ts_y_string(const struct ts_ydoc *d, const struct ts_ynode *n, const char *key,
			   char *buf, size_t len, struct ts_err *e);
/** @n must be a sequence (or a mapping) — error naming @key otherwise. */
enum ts_status ts_y_expect(const struct ts_ydoc *d, const struct ts_ynode *n, const char *key,
			   enum ts_ykind kind, struct ts_err *e);


/* --- the pitch model (pitch_static.c, pitch.c) --- */

/** TS_ERR_INPUT unless @s gives the body's mass and pitch inertia, a
 * wheelbase and both spring stiffnesses. */
enum ts_status ts_pitch_need_suspension(const struct ts_suspension *s, struct ts_err *e);

/* --- other tools' formats (import.c) --- */

enum ts_format {
	TS_FMT_TRAINSIM,       /* ours */
	TS_FMT_RTK_STOCK,      /* railtoolkit rolling stock, schema 2022.05 (TrainRuns.jl) */
	TS_FMT_RTK_PATH,       /* railtoolkit running path */
	TS_FMT_OSRD_STOCK      /* OSRD railjson rolling stock */
};
/** What format @d is in, from its content. */
enum ts_format ts_import_detect(const struct ts_ydoc *d);
const char *ts_format_name(enum ts_format f);
/** The trainsim YAML equivalent of foreign document @d (checked, errors
 * placed in @d's file). */
enum ts_status ts_import_convert(const struct ts_ydoc *d, enum ts_format f, struct ts_buf *out,
				 struct ts_err *e);
/** The same, parsed again as a trainsim document whose every node is
 * placed at the node of @d it was converted from, so that errors found in
 * it are placed in @d's file. */
enum ts_status ts_import_reparse(const struct ts_ydoc *d, enum ts_format f, struct ts_ydoc **out,
				 struct ts_err *e);

/** The route of trainsim document @d (route.c); *@out NULL on failure. */
enum ts_status ts_route_read_doc(const struct ts_ydoc *d, struct ts_route **out,
				 struct ts_err *e);
/** The train of train file document @d, trainsim or railtoolkit or OSRD
 * rolling stock, its ids looked up in @stock (train.c); *@out NULL on
 * failure. */
enum ts_status ts_train_read_doc(struct ts_stock *stock, const struct ts_ydoc *d,
				 struct ts_train **out, struct ts_err *e);

/** @text into @buf (at most @n - 1 bytes), its middle cut out with "..."
 * when it is longer: for quoting input in a message whose reason must stay
 * (err.c); returns @buf. */
const char *ts_err_clip(const char *text, char *buf, size_t n);

/** What a start from rest needs, as a phrase into @buf: "needs N kN
 * (starting resistance, gradient and curve W kN, a m/s2 of acceleration
 * A kN), has F kN" (@needs, @has: the verbs, "needs"/"has" or
 * "need"/"have"); without an acceleration (@A 0) the shorter form.  The
 * forces in N; their decimals tell @W + @A and @F apart (sim_force.c). */
void ts_start_phrase(char *buf, size_t n, const char *needs, const char *has, double W_N,
		     double a_mps2, double A_N, double F_N);

/** A need against what is had, as a phrase into @buf: "needs W kN[WHAT],
 * has F kN" (@needs, @has: the verbs; @what: "" or " of braking"), in as
 * many decimals as tell them apart (ts_kn_digits); where even 1 N does
 * not, the difference follows ("..., 0.083 N short"), and within 1 mN the
 * phrase says there is no margin instead of two equal figures (sim_force.c). */
void ts_force_phrase(char *buf, size_t n, const char *needs, const char *what, const char *has,
		     double W_N, double F_N);

/** Decimals (0 to 3) that show two forces in kN as different numbers, so a
 * failure never reads "needs 267 kN, has 267 kN". */
static inline int ts_kn_digits(double a_N, double b_N)
{
	double d = a_N > b_N ? a_N - b_N : b_N - a_N;
	int k = 0;
	for (double step = 500; k < 3 && d < step; step /= 10)
		k++;
	return k;
}

/* --- the reports (report_*.c) --- */

/* limited_by of a load-table cell where the locomotives alone cannot hold
 * the speed or start (JSON and CSV) */
#define TS_REPORT_NO_LOAD "locomotives alone"

/** Load transfer at the start (`--load-transfer`): for vehicle @v under
 * @o, the adhesion coefficient *@mu at rest and the factor *@factor that
 * its most unloaded wheelset puts on mu Q (ts_pitch_adhesion_factor).
 * Returns 0, setting nothing, for a vehicle load transfer leaves alone (no
 * traction or no suspension block); report_json.c. */
int ts_report_start_transfer(const struct ts_vehicle *v, const struct ts_phys_opts *o, double *mu,
			     double *factor);

/** Whether the input energy of a run of @t is fuel (a traction unit is a
 * diesel), as the simulator decides it for ts_sim_result.diesel
 * (report_json.c). */
int ts_report_diesel(const struct ts_train *t);

/* --load-transfer at one speed: one traction unit of a group under its own
 * available effort, quasi-static (pitch.h) */
struct ts_report_unit {
	const struct ts_vehicle *v;
	double factor, effort_N, q_front_N, q_rear_N, mu_needed;
};
/** Load transfer of the traction unit of group @g of @t at @speed under @o
 * into *@u (report_json.c). */
void ts_report_unit_transfer(const struct ts_train *t, size_t g, const struct ts_phys_opts *o,
			     double speed, struct ts_report_unit *u);

/* --- the simulator's model at a point, for the optimizers (sim.c) --- */

struct ts_sim;
/** The line at head position @x as a run meets it: the resistance
 * W(v) = a + b v + c v^2 with every line term (means over the train under
 * the strip model), its gradient term, and the speed ceiling there. */
struct ts_sim_point {
	double w_a_N, w_b_Ns_per_m, w_c_Ns2_per_m2;
	double gradient_permille;
	double ceiling_mps;
};
void ts_sim_point(struct ts_sim *s, double x, struct ts_sim_point *p);
/** The available effort min(TE, P/v, mu Q) at speed @v (N). */
double ts_sim_effort_N(const struct ts_sim *s, double v);
/** The electric brake's most at speed @v: min(F_regen, P_regen / v) (N). */
double ts_sim_ebrake_N(const struct ts_sim *s, double v);
/** The train's figures a run uses.  Service braking: deceleration
 * @decel_mps2, the braking force m_eff b - W it takes; with @force_brake
 * the braking force @brake_force_N instead (deceleration (F_B + W)/m_eff),
 * where @cap_decel, only where m_eff b - W would ask more.  Input energy:
 * wheel work / @efficiency + @aux_power_W t - @regen_eff times the
 * electric braking work. */
struct ts_sim_figures {
	double meff_kg, efficiency, regen_eff, aux_power_W;
	int force_brake, cap_decel;
	double decel_mps2, brake_force_N;
};
void ts_sim_figures(const struct ts_sim *s, struct ts_sim_figures *f);

/* --- eco driving by dynamic programming (opt_dp.c) --- */

/** Grid of the dynamic programme (init with TS_ECO_DP_OPTS_INIT); 0 for
 * the automatic choice of each (opt_dp.c's header states the rules). */
struct ts_eco_dp_opts {
	double dx_m;            /* distance step (m) */
	double dv_mps;          /* speed step (m/s) */
	size_t max_transitions; /* budget that coarsens dx on long sections */
};
#define TS_ECO_DP_OPTS_INIT {0, 0, 0}

/** What the drive does over one distance step of the path. */
enum ts_eco_dp_control {
	TS_DP_POWER,  /* full effort */
	TS_DP_HOLD,   /* the speed held: effort or brakes as the line needs */
	TS_DP_COAST,  /* no effort, no brakes */
	TS_DP_EBRAKE, /* the electric brake at its limit (within service braking) */
	TS_DP_SBRAKE, /* service braking (its electric share regenerates) */
	TS_DP_ARRIVE  /* the last step: the effort or braking that stops the train at the stop */
};

/** An eco drive of one section found by the dynamic programme:
 * caller-owned, filled by ts_eco_dp_run / ts_eco_dp_search (which release
 * what it held first; zero it before the first use), freed by
 * ts_eco_dp_release.  Times in s, energies in J, positions in m along the
 * route, speeds in m/s. */
struct ts_eco_dp {
	double lambda_J_per_s;  /* the multiplier on running time */
	double time_s;          /* the path's own running time */
	double energy_J;        /* its input energy: wheel / efficiency + aux - regen */
	double energy_wheel_J, energy_regen_J, energy_aux_J; /* its parts (regen returned) */
	double target_s;        /* the running time searched for (ts_eco_dp_search; else 0) */
	int met;                /* ts_eco_dp_search: time_s <= target_s */
	int passes;             /* backward passes this answer took */
	int snaps;              /* times the forward pass fell back to a grid speed below
				   the one it had (should be 0 or a few) */
	size_t nadvice;
	struct ts_advice *advice; /* [nadvice], covering the section in order (owned);
				     a brake stretch may be service braking into a lower
				     limit or the stop, which the simulator does itself */
	size_t npath;           /* nodes: steps + 1 */
	double *path_x_m, *path_v_mps, *path_t_s; /* [npath] (owned) */
	double *path_e_J;       /* [npath]: input energy from the start (owned) */
	unsigned char *path_control; /* [npath - 1]: enum ts_eco_dp_control of each step */
	/* the grid */
	double dx_m, dv_mps;    /* nominal distance step, speed step */
	size_t nsteps, nspeeds, ntransitions, bytes; /* bytes: the grid handle's memory */
};
void ts_eco_dp_release(struct ts_eco_dp *d);

/** The grid of one section with its transitions precomputed, for passes at
 * several multipliers (opaque; not for two threads at once). */
struct ts_eco_dp_grid;
/**
 * The grid of section @i (stop i at rest to stop i + 1 at rest) of
 * @route for the train of @sim, under @o (NULL: automatic).  Reads the
 * model from @sim (ts_sim_point and friends) once; the grid keeps no
 * pointer to @sim or @route.  TS_ERR_INPUT for a bad section or grid,
 * TS_ERR_NOMEM; *@out NULL on failure.  Free with ts_eco_dp_free.
 */
enum ts_status ts_eco_dp_new(struct ts_sim *sim, const struct ts_route *route, size_t i,
			     const struct ts_eco_dp_opts *o, struct ts_eco_dp_grid **out,
			     struct ts_err *e);
void ts_eco_dp_free(struct ts_eco_dp_grid *g);
/**
 * The drive of least J + @lambda_J_per_s T (J input energy, T running
 * time) on grid @g into @out (released first): one backward pass and the
 * forward pass with the advice.  TS_ERR_INPUT for a multiplier < 0;
 * TS_ERR_PHYSICS when the grid holds no drive (the train cannot start or
 * stalls); TS_ERR_NOMEM.  On failure @out is released.
 */
enum ts_status ts_eco_dp_run(struct ts_eco_dp_grid *g, double lambda_J_per_s,
			     struct ts_eco_dp *out, struct ts_err *e);
/**
 * The drive of least input energy on grid @g that takes at most
 * @target_s: the multiplier searched (bisection and secant steps in log
 * lambda) for the largest running time within @target_s.  Where even the
 * fastest drive on the grid is late, that drive with met 0 (TS_OK).
 * TS_ERR_INPUT for a running time not > 0; else as ts_eco_dp_run.
 */
enum ts_status ts_eco_dp_search(struct ts_eco_dp_grid *g, double target_s,
				struct ts_eco_dp *out, struct ts_err *e);
/** ts_eco_dp_new, ts_eco_dp_search and ts_eco_dp_free in one call. */
enum ts_status ts_eco_dp_solve(struct ts_sim *sim, const struct ts_route *route, size_t i,
			       double target_s, const struct ts_eco_dp_opts *o,
			       struct ts_eco_dp *out, struct ts_err *e);
/** The same for one multiplier (ts_eco_dp_run). */
enum ts_status ts_eco_dp_at(struct ts_sim *sim, const struct ts_route *route, size_t i,
			    double lambda_J_per_s, const struct ts_eco_dp_opts *o,
			    struct ts_eco_dp *out, struct ts_err *e);

#endif
