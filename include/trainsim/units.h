/* units.h - values as engineers write them ("82.2 t", "140 km/h") to SI.
 * Conversion happens once, when a file or the command line is read; inside
 * the library every value is SI, with the unit in the variable's name. */
#ifndef TRAINSIM_UNITS_H
#define TRAINSIM_UNITS_H

#include <stddef.h>

/** Kinds of quantity a value may be; each has its own accepted units. */
enum ts_quantity {
	TS_Q_MASS,      /* kg */
	TS_Q_FORCE,     /* N */
	TS_Q_POWER,     /* W */
	TS_Q_SPEED,     /* m/s */
	TS_Q_LENGTH,    /* m */
	TS_Q_TIME,      /* s */
	TS_Q_ACCEL,     /* m/s^2 */
	TS_Q_PERMILLE,  /* gradient, kept as per mille: permille, %, 1:N */
	TS_Q_RATIO,     /* dimensionless 0..1; bare number or % */
	TS_Q_DAVIS_B,   /* N s/m */
	TS_Q_DAVIS_C,   /* N s^2/m^2 */
	TS_Q_ENERGY,    /* J */
	TS_Q_STIFFNESS, /* N/m */
	TS_Q_DAMPING,   /* N s/m (the Davis B units too) */
	TS_Q_INERTIA,   /* kg m^2 */
	TS_Q_FREQUENCY, /* Hz */
	TS_Q_SPECIFIC,  /* specific resistance: per mille of weight, or N/kg (ts_units_parse_specific) */
	TS_Q_COUNT
};

/** Human name of a quantity ("mass"). */
const char *ts_units_quantity_name(enum ts_quantity q);

/** The accepted units of @q as a list for messages ("t or kg"). */
const char *ts_units_accepted(enum ts_quantity q);

/**
 * Parse @text ("82.2 t", "140km/h") as a value of quantity @q and store it in
 * SI units in *@si.  A bare number is accepted only for TS_Q_RATIO, or when
 * @default_unit is not NULL (command-line values: "--speed 140" with
 * default "km/h").  A gradient (TS_Q_PERMILLE) may also be a rise of 1 in N,
 * "1:N" (1000/N per mille; "-1:N" falling), or a percentage ("2.5 %", 25
 * per mille); "%" is a unit of both TS_Q_RATIO and TS_Q_PERMILLE, each with
 * its own factor.  Returns 0 on success; otherwise -1 with a finished
 * phrase in @why ("'82.2' has no unit (expected t or kg)") that the caller
 * places after the file position and the field name.  NaN, infinity and
 * malformed numbers are rejected.
 */
int ts_units_parse(const char *text, enum ts_quantity q, const char *default_unit,
		   double *si, char *why, size_t why_len);

/**
 * A specific resistance as written.  Per mille of the weight it acts on
 * (permille, ‰, N/kN) gives the force value/1000 m g; a force per unit mass
 * (daN/t, kN/t, kg/t) gives value m, whatever the gravity, so it becomes per
 * mille only once a gravity is chosen (1 daN/t = 1000 x 0.01/g permille,
 * 1.01937 at g = 9.81).  Readers keep the two apart to keep the force exact.
 */
struct ts_specific {
	double value;   /* per mille, or N/kg when per_mass */
	int per_mass;   /* 0: per mille of weight; 1: a force per mass in N/kg */
};

/**
 * Parse @text ("2.2 permille", "2 daN/t") as a specific resistance
 * (TS_Q_SPECIFIC) into *@out.  Returns 0 on success; otherwise -1 with a
 * finished phrase in @why, as ts_units_parse.  ts_units_parse itself takes
 * TS_Q_SPECIFIC only in per mille and refuses a force per mass, which
 * needs a gravity to become one number.
 */
int ts_units_parse_specific(const char *text, struct ts_specific *out, char *why,
			    size_t why_len);

/* The resolution of positions, lengths and speeds.  Two positions closer
 * than TS_RES_LENGTH_M to each other (a stop 4.9e-324 m after another), or
 * a length or position closer to zero than that without being zero, are
 * refused when read: the integrator's event functions cannot tell them
 * apart, and no railway measures below a millimetre.  A speed closer to
 * zero than TS_RES_SPEED_MPS (3.6 mm/h) without being zero is refused
 * likewise.  docs/FORMATS.md states both. */
#define TS_RES_LENGTH_M 1e-3
#define TS_RES_SPEED_MPS 1e-6

/* The units results are shown in: a km/h is 1/3.6 m/s (1000 m in 3600 s),
 * a kWh is 3.6e6 J (1000 W for 3600 s).  The constants serve where a
 * constant expression is needed (a table, a bound); elsewhere the
 * functions below. */
#define TS_KMH_PER_MPS 3.6
#define TS_J_PER_KWH 3.6e6

/** @speed_mps in km/h: @speed_mps x 3.6, rounded as that product. */
static inline double ts_kmh(double speed_mps)
{
	return speed_mps * TS_KMH_PER_MPS;
}

/** @speed_kmh in m/s: @speed_kmh / 3.6, rounded as that quotient (which
 * need not be the double of @speed_kmh x (1/3.6)). */
static inline double ts_mps(double speed_kmh)
{
	return speed_kmh / TS_KMH_PER_MPS;
}

/** @energy_J in kWh: @energy_J / 3.6e6, rounded as that quotient. */
static inline double ts_kwh(double energy_J)
{
	return energy_J / TS_J_PER_KWH;
}

/**
 * Whether @x lies in [@lo, @hi], each end widened by four units in the last
 * place of its own magnitude: a bound written in another unit than SI
 * ("600 km/h" is 600 x (1/3.6) m/s, which rounds above 600/3.6) meets the
 * bound it names, while anything a decimal digit beyond it (600.0001 km/h)
 * stays outside.  NaN is never in range.
 */
int ts_units_in_range(double x, double lo, double hi);

/** Whether @x is non-zero but closer to zero than @res (a resolution,
 * TS_RES_LENGTH_M or TS_RES_SPEED_MPS). */
int ts_units_unresolved(double x, double res);

#endif
