/* test_units.c - ts_units_parse and ts_units_parse_specific: every unit of
 * every quantity against a conversion done by hand, and the exact message of
 * every rejection.  Tolerances: factors are exact or one rounding away, so
 * rtol 1e-12. */
#include "check.h"

#include "trainsim/units.h"

#define RTOL 1e-12

struct ok_case {
	const char *text;
	enum ts_quantity q;
	double want_si;
	const char *why;   /* where the number comes from */
};

/* Every entry of the unit table in src/units.c, each at least once. */
static const struct ok_case every_unit[] = {
	/* mass -> kg */
	{"82.2 t", TS_Q_MASS, 82200, "82.2 x 1000 (seed 7.3: M_loc = 82.2 t)"},
	{"72 kg", TS_Q_MASS, 72, "72 x 1"},
	/* force -> N */
	{"150 N", TS_Q_FORCE, 150, "150 x 1"},
	{"275 kN", TS_Q_FORCE, 275000, "275 x 1000 (seed 7.3: starting effort 275 kN)"},
	{"1.2 MN", TS_Q_FORCE, 1.2e6, "1.2 x 1e6"},
	/* power -> W */
	{"750 W", TS_Q_POWER, 750, "750 x 1"},
	{"100 kW", TS_Q_POWER, 1e5, "100 x 1000"},
	{"5.4 MW", TS_Q_POWER, 5.4e6, "5.4 x 1e6"},
	/* speed -> m/s */
	{"140 km/h", TS_Q_SPEED, 38.888888888888889, "140/3.6 (seed 7.3: v = 140 km/h)"},
	{"20 m/s", TS_Q_SPEED, 20, "20 x 1"},
	{"90 kph", TS_Q_SPEED, 25, "kph is km/h: 90/3.6 = 25"},
	{"60 mph", TS_Q_SPEED, 26.8224,
	 "60 x 1609.344 m (the international mile) / 3600 s = 26.8224 (96.56064 km/h)"},
	/* length -> m */
	{"18.5 m", TS_Q_LENGTH, 18.5, "18.5 x 1"},
	{"14.6 km", TS_Q_LENGTH, 14600, "14.6 x 1000"},
	{"10 mm", TS_Q_LENGTH, 0.01, "10 x 0.001"},
	/* time -> s */
	{"60 s", TS_Q_TIME, 60, "60 x 1"},
	{"2.5 min", TS_Q_TIME, 150, "2.5 x 60"},
	{"1.5 h", TS_Q_TIME, 5400, "1.5 x 3600"},
	/* acceleration -> m/s^2 */
	{"0.5 m/s2", TS_Q_ACCEL, 0.5, "0.5 x 1"},
	{"0.7 m/s^2", TS_Q_ACCEL, 0.7, "0.7 x 1"},
	/* a gradient stays per mille; 1 % is 10 permille */
	{"6 permille", TS_Q_PERMILLE, 6, "6 x 1 (seed 7.3: gradient s = 6 permille)"},
	{"6 \xe2\x80\xb0", TS_Q_PERMILLE, 6, "'6 ‰' (U+2030) is the same 6 permille"},
	{"2.5 %", TS_Q_PERMILLE, 25, "2.5 x 10 (a 2.5 % gradient rises 25 m in 1000 m)"},
	/* a specific resistance in per mille; N per kN of weight is per mille */
	{"2.2 permille", TS_Q_SPECIFIC, 2.2, "2.2 x 1 (seed 7.3: a = 2.2 permille)"},
	{"2.2 \xe2\x80\xb0", TS_Q_SPECIFIC, 2.2, "2.2 x 1"},
	{"2.2 N/kN", TS_Q_SPECIFIC, 2.2, "2.2 N per 1000 N = 2.2 per mille"},
	/* ratio: bare number or % */
	{"0.85", TS_Q_RATIO, 0.85, "a bare ratio is taken as it is"},
	{"85 %", TS_Q_RATIO, 0.85, "85/100"},
	/* Davis B -> N s/m */
	{"10 N/(m/s)", TS_Q_DAVIS_B, 10, "10 x 1"},
	{"10 N s/m", TS_Q_DAVIS_B, 10, "10 x 1"},
	{"22.21 N/(km/h)", TS_Q_DAVIS_B, 79.956, "22.21 N per km/h = 22.21 x 3.6 N per m/s"},
	{"0.5 kN/(km/h)", TS_Q_DAVIS_B, 1800, "0.5 x 1000 x 3.6"},
	/* Davis C -> N s^2/m^2 */
	{"2 N/(m/s)^2", TS_Q_DAVIS_C, 2, "2 x 1"},
	{"2 N s2/m2", TS_Q_DAVIS_C, 2, "2 x 1"},
	{"0.4886 N/(km/h)^2", TS_Q_DAVIS_C, 6.332256, "0.4886 x 3.6^2 = 0.4886 x 12.96"},
	{"0.01 kN/(km/h)^2", TS_Q_DAVIS_C, 129.6, "0.01 x 1000 x 12.96"},
	/* energy -> J */
	{"5 J", TS_Q_ENERGY, 5, "5 x 1"},
	{"2 kJ", TS_Q_ENERGY, 2000, "2 x 1000"},
	{"3 MJ", TS_Q_ENERGY, 3e6, "3 x 1e6"},
	{"1.5 kWh", TS_Q_ENERGY, 5.4e6, "1.5 x 3.6e6 (1 kWh = 1000 W x 3600 s)"},
	{"0.2 MWh", TS_Q_ENERGY, 7.2e8, "0.2 x 3.6e9"},
};

/* How a number and its unit may be written. */
static const struct ok_case spellings[] = {
	{"140km/h", TS_Q_SPEED, 38.888888888888889, "no space: 140/3.6"},
	{"  140 km/h  ", TS_Q_SPEED, 38.888888888888889, "blanks around: 140/3.6"},
	{"140\tkm/h", TS_Q_SPEED, 38.888888888888889, "a tab between: 140/3.6"},
	{"85%", TS_Q_RATIO, 0.85, "no space: 85/100"},
	{"+5 t", TS_Q_MASS, 5000, "explicit sign: 5 x 1000"},
	{"-3.5 permille", TS_Q_PERMILLE, -3.5, "a downhill gradient"},
	{"2.5%", TS_Q_PERMILLE, 25, "no space: 2.5 x 10"},
	{".5 t", TS_Q_MASS, 500, "no leading digit: 0.5 x 1000"},
	{"5. t", TS_Q_MASS, 5000, "no trailing digit: 5 x 1000"},
	{"1e3 kg", TS_Q_MASS, 1000, "exponent: 1e3"},
	{"1.5E2 kg", TS_Q_MASS, 150, "capital exponent: 1.5 x 100"},
	{"2.5e-1 MW", TS_Q_POWER, 2.5e5, "negative exponent: 0.25 x 1e6"},
	{"0 km/h", TS_Q_SPEED, 0, "zero is a number (ranges are the caller's)"},
	{"1e-999 t", TS_Q_MASS, 0, "underflows to 0, which is finite"},
};

static void test_table(const struct ok_case *c, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		double si = -12345;
		char why[256] = "";
		int r = ts_units_parse(c[i].text, c[i].q, NULL, &si, why, sizeof why);
		CHECK(r == 0, "'%s' rejected: %s", c[i].text, why);
		char what[128];
		snprintf(what, sizeof what, "'%s' (%s)", c[i].text, c[i].why);
		CHECK_NEAR(si, c[i].want_si, 0, RTOL, what);
	}
}

struct bad_case {
	const char *text;
	enum ts_quantity q;
	const char *want_why;
};

static const struct bad_case rejected[] = {
	/* no unit where one is needed (the STYLE.md example) */
	{"82.2", TS_Q_MASS, "'82.2' has no unit (expected t or kg)"},
	{"140", TS_Q_SPEED, "'140' has no unit (expected km/h, m/s, kph or mph)"},
	{"6", TS_Q_PERMILLE, "'6' has no unit (expected permille, \xe2\x80\xb0, % or 1:N)"},
	{"2.2", TS_Q_SPECIFIC,
	 "'2.2' has no unit (expected permille, \xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
	/* a unit of the wrong kind; articles follow the noun */
	{"275 t", TS_Q_FORCE, "'275 t' is a mass, not a force (expected N, kN or MN)"},
	{"0.5 kN", TS_Q_ACCEL,
	 "'0.5 kN' is a force, not an acceleration (expected m/s2 or m/s^2)"},
	{"5 kWh", TS_Q_POWER, "'5 kWh' is an energy, not a power (expected W, kW or MW)"},
	/* % is a ratio's and a gradient's, never a specific resistance's */
	{"1 %", TS_Q_SPECIFIC,
	 "'1 %' is a ratio or a gradient, not a specific resistance (expected permille, "
	 "\xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
	{"1:200", TS_Q_SPECIFIC,
	 "'1:200' is a gradient, not a specific resistance (expected permille, \xe2\x80\xb0, "
	 "N/kN, daN/t, kN/t or kg/t)"},
	/* and a force per mass is no gradient */
	{"2 daN/t", TS_Q_PERMILLE,
	 "'2 daN/t' is a specific resistance, not a gradient (expected permille, \xe2\x80\xb0, % "
	 "or 1:N)"},
	{"2 N/kN", TS_Q_PERMILLE,
	 "'2 N/kN' is a specific resistance, not a gradient (expected permille, \xe2\x80\xb0, % "
	 "or 1:N)"},
	{"6 permille", TS_Q_SPEED,
	 "'6 permille' is a gradient or a specific resistance, not a speed (expected km/h, "
	 "m/s, kph or mph)"},
	{"5 kg/t", TS_Q_MASS, "'5 kg/t' is a specific resistance, not a mass (expected t or kg)"},
	{"60 mph", TS_Q_LENGTH, "'60 mph' is a speed, not a length (expected mm, m or km)"},
	/* ts_units_parse has no gravity to make a force per mass per mille */
	{"2 daN/t", TS_Q_SPECIFIC,
	 "'2 daN/t' is a force per mass, which is per mille only at a chosen gravity "
	 "(expected permille, \xe2\x80\xb0 or N/kN here)"},
	{"0.5 t", TS_Q_RATIO, "'0.5 t' is a mass, not a ratio (expected a plain number or %)"},
	{"10 N/(km/h)^2", TS_Q_DAVIS_B,
	 "'10 N/(km/h)^2' is a Davis C coefficient, not a Davis B coefficient (expected "
	 "N/(m/s), N s/m, N/(km/h) or kN/(km/h))"},
	/* unknown units, case matters */
	{"5 tons", TS_Q_MASS, "'5 tons' has an unknown unit 'tons' (expected t or kg)"},
	{"140 kmh", TS_Q_SPEED,
	 "'140 kmh' has an unknown unit 'kmh' (expected km/h, m/s, kph or mph)"},
	{"60 MPH", TS_Q_SPEED, "'60 MPH' has an unknown unit 'MPH' (expected km/h, m/s, kph or mph)"},
	{"2 dan/t", TS_Q_SPECIFIC,
	 "'2 dan/t' has an unknown unit 'dan/t' (expected permille, \xe2\x80\xb0, N/kN, daN/t, "
	 "kN/t or kg/t)"},
	/* a colon is a gradient's only */
	{"1:30", TS_Q_TIME, "'1:30' has an unknown unit ':30' (expected s, min or h)"},
	{"5 KN", TS_Q_FORCE, "'5 KN' has an unknown unit 'KN' (expected N, kN or MN)"},
	{"0.85 x", TS_Q_RATIO, "'0.85 x' has an unknown unit 'x' (expected a plain number or %)"},
	/* not a finite decimal number */
	{"nan t", TS_Q_MASS, "'nan t' is not a finite number (expected a number and t or kg)"},
	{"NaN", TS_Q_RATIO,
	 "'NaN' is not a finite number (expected a plain number or a number and %)"},
	{"inf kN", TS_Q_FORCE,
	 "'inf kN' is not a finite number (expected a number and N, kN or MN)"},
	{"-Infinity km/h", TS_Q_SPEED,
	 "'-Infinity km/h' is not a finite number (expected a number and km/h, m/s, kph or mph)"},
	{"nan", TS_Q_PERMILLE,
	 "'nan' is not a finite number (expected a number and permille, \xe2\x80\xb0 or %, or 1:N)"},
	{"1e999 kN", TS_Q_FORCE,
	 "'1e999 kN' is too large a number (expected a number and N, kN or MN)"},
	{"-1e400 t", TS_Q_MASS, "'-1e400 t' is too large a number (expected a number and t or kg)"},
	/* finite, but not once converted: 1e307 t = 1e310 kg > DBL_MAX (1.8e308) */
	{"1e307 t", TS_Q_MASS, "'1e307 t' is too large a number (expected a number and t or kg)"},
	{"0x50 t", TS_Q_MASS,
	 "'0x50 t' is a hexadecimal number (expected a decimal number and t or kg)"},
	{"-0X1p3 kN", TS_Q_FORCE,
	 "'-0X1p3 kN' is a hexadecimal number (expected a decimal number and N, kN or MN)"},
	{"", TS_Q_MASS, "is empty (expected a number and t or kg)"},
	{"   ", TS_Q_SPEED, "is empty (expected a number and km/h, m/s, kph or mph)"},
	{"t", TS_Q_MASS, "'t' is not a number with a unit (expected a number and t or kg)"},
	{"abc", TS_Q_LENGTH, "'abc' is not a number with a unit (expected a number and mm, m or km)"},
	{"- 5 t", TS_Q_MASS, "'- 5 t' is not a number with a unit (expected a number and t or kg)"},
	{"1,5 t", TS_Q_MASS, "'1,5 t' has an unknown unit ',5 t' (expected t or kg)"},
	{"1.5.3 t", TS_Q_MASS, "'1.5.3 t' has an unknown unit '.3 t' (expected t or kg)"},
};

static void test_rejected(void)
{
	for (size_t i = 0; i < sizeof rejected / sizeof rejected[0]; i++) {
		double si = -12345;
		char why[256] = "";
		int r = ts_units_parse(rejected[i].text, rejected[i].q, NULL, &si, why, sizeof why);
		CHECK(r == -1, "'%s' accepted as %g", rejected[i].text, si);
		CHECK(si == -12345, "'%s': *si written on failure", rejected[i].text);
		CHECK_STR(why, rejected[i].want_why, rejected[i].text);
	}
	/* a 64-character number does not fit the parser's buffer */
	char lng[80];
	memset(lng, '1', 64);
	strcpy(lng + 64, " t");
	double si;
	char why[256];
	CHECK(ts_units_parse(lng, TS_Q_MASS, NULL, &si, why, sizeof why) == -1, "long number");
	/* quoted cut in the middle to 47 bytes (units.c QUOTE_MAX - 1): 22 of
	 * its 66, "...", and the last 22 */
	CHECK_STR(why, "'1111111111111111111111...11111111111111111111 t' is too long a number "
		       "(expected at most 63 characters)", "64-digit number");
	/* a long unit: the reason stays after the quoted text, in 256 bytes */
	char lu[400];
	memset(lu, 'k', sizeof lu - 1);
	lu[0] = '1';
	lu[1] = ' ';
	lu[sizeof lu - 1] = '\0';
	CHECK(ts_units_parse(lu, TS_Q_MASS, NULL, &si, why, sizeof why) == -1, "long unit");
	CHECK(strstr(why, "...") && strstr(why, "' has an unknown unit (expected t or kg)"),
	      "long unit keeps its reason: %s", why);
}

/* Range ends exact in the unit written: 600 km/h is 600 x (1/3.6) =
 * 166.66666666666669 m/s, one ulp (2.8e-14) above 600/3.6 =
 * 166.66666666666666; 600.0001 km/h is 2.8e-5 m/s above, far beyond four
 * ulps (1.3e-13). */
static void test_in_range(void)
{
	double v600;
	char why[256];
	CHECK(ts_units_parse("600 km/h", TS_Q_SPEED, NULL, &v600, why, sizeof why) == 0, "%s", why);
	CHECK(v600 > 600 / 3.6, "600 km/h rounds above 600/3.6 (%.17g)", v600);
	CHECK(ts_units_in_range(v600, 0, 600 / 3.6), "600 km/h within at most 600 km/h");
	double above;
	CHECK(ts_units_parse("600.0001 km/h", TS_Q_SPEED, NULL, &above, why, sizeof why) == 0, "%s",
	      why);
	CHECK(!ts_units_in_range(above, 0, 600 / 3.6), "600.0001 km/h out of range");
	/* the lower end likewise, and a negative one: -100 permille written as -10 % */
	CHECK(ts_units_in_range(-100, -100, 100) && !ts_units_in_range(-100.0001, -100, 100),
	      "-100 in, -100.0001 out");
	CHECK(!ts_units_in_range(NAN, 0, 1) && !ts_units_in_range(INFINITY, 0, 1e308),
	      "NaN and infinity out");
	/* the resolution: zero is resolved, 1e-9 m is not, 1 mm is */
	CHECK(!ts_units_unresolved(0, TS_RES_LENGTH_M) && ts_units_unresolved(1e-9, TS_RES_LENGTH_M) &&
		      ts_units_unresolved(-4.9e-324, TS_RES_LENGTH_M) &&
		      !ts_units_unresolved(1e-3, TS_RES_LENGTH_M),
	      "unresolved lengths");
}

/* A gradient as a rise of 1 in N: 1000/N per mille, falling with a minus. */
static const struct ok_case rises[] = {
	{"1:200", TS_Q_PERMILLE, 5, "1000/200 = 5 permille"},
	{"-1:40", TS_Q_PERMILLE, -25, "-1000/40 = -25 permille (falling)"},
	{"+1:400", TS_Q_PERMILLE, 2.5, "1000/400 = 2.5 permille"},
	{"1 : 250", TS_Q_PERMILLE, 4, "blanks around the colon: 1000/250 = 4"},
	{" 1:2.5e3 ", TS_Q_PERMILLE, 0.4, "an exponent in N: 1000/2500 = 0.4"},
	{"1:80.5", TS_Q_PERMILLE, 12.422360248447205, "1000/80.5 = 12.4223602484..."},
	{"1:3", TS_Q_PERMILLE, 333.33333333333333, "1000/3 (ranges are the caller's)"},
};

#define RISE "(expected 1:N with N a number greater than 0, such as 1:200, or -1:N falling)"

static const struct bad_case bad_rises[] = {
	{"1:0", TS_Q_PERMILLE, "'1:0' has N = 0, not greater than 0 " RISE},
	{"1:-0", TS_Q_PERMILLE, "'1:-0' has N = -0, not greater than 0 " RISE},
	{"1:0.000", TS_Q_PERMILLE, "'1:0.000' has N = 0.000, not greater than 0 " RISE},
	{"-1:-40", TS_Q_PERMILLE, "'-1:-40' has N = -40, not greater than 0 " RISE},
	{"1:", TS_Q_PERMILLE, "'1:' has no N after the colon " RISE},
	{"1: ", TS_Q_PERMILLE, "'1: ' has no N after the colon " RISE},
	{"1:abc", TS_Q_PERMILLE, "'1:abc' has 'abc' for N, which is not a decimal number " RISE},
	{"1:200 permille", TS_Q_PERMILLE,
	 "'1:200 permille' has '200 permille' for N, which is not a decimal number " RISE},
	{"1:0x10", TS_Q_PERMILLE, "'1:0x10' has '0x10' for N, which is not a decimal number " RISE},
	{"1:inf", TS_Q_PERMILLE, "'1:inf' has 'inf' for N, which is not a decimal number " RISE},
	{"1:1e400", TS_Q_PERMILLE, "'1:1e400' is too large a number " RISE},
	/* 1e-400 underflows to 0 and 1e-310 leaves 1000/N beyond DBL_MAX (1.8e308) */
	{"1:1e-400", TS_Q_PERMILLE,
	 "'1:1e-400' is too steep a gradient (1000/N per mille is not a finite number; expected "
	 "1:N with N a number greater than 0, such as 1:200, or -1:N falling)"},
	{"1:1e-310", TS_Q_PERMILLE,
	 "'1:1e-310' is too steep a gradient (1000/N per mille is not a finite number; expected "
	 "1:N with N a number greater than 0, such as 1:200, or -1:N falling)"},
	{"2:100", TS_Q_PERMILLE, "'2:100' is not a rise of 1 in N " RISE},
	{"1.0:100", TS_Q_PERMILLE, "'1.0:100' is not a rise of 1 in N " RISE},
	{":100", TS_Q_PERMILLE,
	 "':100' is not a number with a unit (expected a number and permille, \xe2\x80\xb0 or %, "
	 "or 1:N)"},
};

static void test_rises(void)
{
	test_table(rises, sizeof rises / sizeof rises[0]);
	for (size_t i = 0; i < sizeof bad_rises / sizeof bad_rises[0]; i++) {
		double si = -12345;
		char why[256] = "";
		int r = ts_units_parse(bad_rises[i].text, bad_rises[i].q, "permille", &si, why,
				       sizeof why);
		CHECK(r == -1, "'%s' accepted as %g", bad_rises[i].text, si);
		CHECK(si == -12345, "'%s': *si written on failure", bad_rises[i].text);
		CHECK_STR(why, bad_rises[i].want_why, bad_rises[i].text);
	}
}

/* ts_units_parse_specific: per mille as per mille, a force per mass in N/kg. */
static void test_specific(void)
{
	static const struct {
		const char *text;
		double value;
		int per_mass;
		const char *why;
	} ok[] = {
		{"2.2 permille", 2.2, 0, "per mille as it is"},
		{"2.2 \xe2\x80\xb0", 2.2, 0, "the sign U+2030"},
		{"2.2 N/kN", 2.2, 0, "N per kN of weight: 2.2 per mille"},
		{"2 daN/t", 0.02, 1, "2 x 10 N / 1000 kg = 0.02 N/kg"},
		{"0.5 kN/t", 0.5, 1, "0.5 x 1000 N / 1000 kg = 0.5 N/kg"},
		{"5 kg/t", 0.04903325, 1, "5 kgf per tonne: 5 x 9.80665 N / 1000 kg = 0.04903325 N/kg"},
		{"0 daN/t", 0, 1, "zero (ranges are the caller's)"},
	};
	for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
		struct ts_specific sp = {-1, -1};
		char why[256] = "";
		CHECK(ts_units_parse_specific(ok[i].text, &sp, why, sizeof why) == 0, "'%s': %s",
		      ok[i].text, why);
		CHECK(sp.per_mass == ok[i].per_mass, "'%s': per_mass %d", ok[i].text, sp.per_mass);
		CHECK_NEAR(sp.value, ok[i].value, 0, RTOL, ok[i].why);
	}
	/* 1 daN/t at g = 9.81 is 1000 x 0.01 / 9.81 = 1.01937 permille: what
	 * docs/FORMATS.md says, and why the two are kept apart */
	struct ts_specific sp;
	char why[256] = "";
	CHECK(ts_units_parse_specific("1 daN/t", &sp, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(1000 * sp.value / 9.81, 1.0193679918, 1e-10, 0, "1 daN/t at g = 9.81");
	/* refusals name the accepted units; *out is left alone */
	static const struct {
		const char *text, *want;
	} bad[] = {
		{"2.5 %", "'2.5 %' is a ratio or a gradient, not a specific resistance (expected "
			  "permille, \xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"-1:40", "'-1:40' is a gradient, not a specific resistance (expected permille, "
			  "\xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"2 N", "'2 N' is a force, not a specific resistance (expected permille, "
			"\xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"2", "'2' has no unit (expected permille, \xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
		{"nan daN/t", "'nan daN/t' is not a finite number (expected a number and permille, "
			      "\xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t)"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		struct ts_specific out = {-1, -1};
		CHECK(ts_units_parse_specific(bad[i].text, &out, why, sizeof why) == -1,
		      "'%s' accepted", bad[i].text);
		CHECK(out.value == -1 && out.per_mass == -1, "'%s': *out written", bad[i].text);
		CHECK_STR(why, bad[i].want, bad[i].text);
	}
}

/* The command-line path: a bare number takes the default unit. */
static void test_default_unit(void)
{
	double si = 0;
	char why[256] = "";
	CHECK(ts_units_parse("140", TS_Q_SPEED, "km/h", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 140 / 3.6, 0, RTOL, "--speed 140 with default km/h: 140/3.6 m/s");
	CHECK(ts_units_parse("140 m/s", TS_Q_SPEED, "km/h", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 140, 0, RTOL, "an explicit unit wins over the default: 140 m/s");
	CHECK(ts_units_parse("980", TS_Q_MASS, "t", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 980e3, 0, RTOL, "980 with default t: 980 x 1000 kg (seed 1(c)(iii))");
	CHECK(ts_units_parse("6", TS_Q_PERMILLE, "permille", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 6, 0, RTOL, "6 with default permille");
	/* --speed 60mph, --min-speed 30 mph, --gradient 1:200 / 2.5% */
	CHECK(ts_units_parse("60mph", TS_Q_SPEED, "km/h", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 26.8224, 0, RTOL, "60mph: 60 x 1609.344/3600 m/s");
	CHECK(ts_units_parse("30 mph", TS_Q_SPEED, "km/h", &si, why, sizeof why) == 0, "%s", why);
	CHECK_NEAR(si, 13.4112, 0, RTOL, "30 mph: 30 x 0.44704 m/s");
	CHECK(ts_units_parse("1:200", TS_Q_PERMILLE, "permille", &si, why, sizeof why) == 0, "%s",
	      why);
	CHECK_NEAR(si, 5, 0, RTOL, "1:200 with default permille: 1000/200");
	CHECK(ts_units_parse("2.5%", TS_Q_PERMILLE, "permille", &si, why, sizeof why) == 0, "%s",
	      why);
	CHECK_NEAR(si, 25, 0, RTOL, "2.5% with default permille: 2.5 x 10");
	/* the default does not excuse a unit of the wrong kind */
	si = -1;
	CHECK(ts_units_parse("140 t", TS_Q_SPEED, "km/h", &si, why, sizeof why) == -1,
	      "'140 t' as a speed accepted");
	CHECK_STR(why, "'140 t' is a mass, not a speed (expected km/h, m/s, kph or mph)",
		  "140 t as speed");
	CHECK(si == -1, "*si written on failure");
	/* and a default would overflow like a written unit: 1e306 kN = 1e309 N */
	CHECK(ts_units_parse("1e306", TS_Q_FORCE, "kN", &si, why, sizeof why) == -1,
	      "1e306 kN accepted");
	CHECK_STR(why, "'1e306' is too large a number (expected a number and N, kN or MN)",
		  "1e306 with default kN");
}

static void test_names(void)
{
	CHECK_STR(ts_units_quantity_name(TS_Q_MASS), "mass", "name of TS_Q_MASS");
	CHECK_STR(ts_units_quantity_name(TS_Q_DAVIS_C), "Davis C coefficient", "TS_Q_DAVIS_C");
	CHECK_STR(ts_units_quantity_name(TS_Q_COUNT), "?", "out of range quantity");
	CHECK_STR(ts_units_accepted(TS_Q_TIME), "s, min or h", "units of TS_Q_TIME");
	CHECK_STR(ts_units_accepted(TS_Q_ENERGY), "J, kJ, MJ, kWh or MWh", "units of TS_Q_ENERGY");
	CHECK_STR(ts_units_accepted(TS_Q_COUNT), "?", "out of range quantity");
	CHECK_STR(ts_units_quantity_name(TS_Q_PERMILLE), "gradient", "TS_Q_PERMILLE");
	CHECK_STR(ts_units_quantity_name(TS_Q_SPECIFIC), "specific resistance", "TS_Q_SPECIFIC");
	CHECK_STR(ts_units_accepted(TS_Q_SPEED), "km/h, m/s, kph or mph", "units of TS_Q_SPEED");
	CHECK_STR(ts_units_accepted(TS_Q_PERMILLE), "permille, \xe2\x80\xb0, % or 1:N",
		  "units of TS_Q_PERMILLE");
	CHECK_STR(ts_units_accepted(TS_Q_SPECIFIC),
		  "permille, \xe2\x80\xb0, N/kN, daN/t, kN/t or kg/t", "units of TS_Q_SPECIFIC");
	/* a short message buffer truncates, never overflows */
	char why[12];
	double si;
	CHECK(ts_units_parse("82.2", TS_Q_MASS, NULL, &si, why, sizeof why) == -1, "no unit");
	CHECK_STR(why, "'82.2' has ", "truncated to 11 bytes");
}

/* The conversions of results (ts_kmh, ts_mps, ts_kwh), exact where the
 * hand calculation is: 25 m/s x 3.6 = 90 km/h and back; 1 kWh = 3.6e6 J,
 * 1.8e9 J = 1.8e9 / 3.6e6 = 500 kWh. */
static void test_result_units(void)
{
	CHECK(ts_kmh(25) == 90, "25 m/s: %.17g km/h, want 90", ts_kmh(25));
	CHECK(ts_mps(90) == 25, "90 km/h: %.17g m/s, want 25", ts_mps(90));
	CHECK(ts_kwh(3.6e6) == 1, "3.6e6 J: %.17g kWh, want 1", ts_kwh(3.6e6));
	CHECK(ts_kwh(1.8e9) == 500, "1.8e9 J: %.17g kWh, want 500", ts_kwh(1.8e9));
	CHECK(ts_kmh(0) == 0 && ts_kwh(0) == 0, "zero stays zero");
	/* km/h to m/s divides by 3.6: 600 / 3.6 rounds to 166.66666666666666,
	 * while 600 x (1/3.6), the product with the rounded reciprocal, rounds
	 * one unit in the last place above it (units.h, ts_units_in_range) */
	CHECK(ts_mps(600) == 600 / 3.6 && ts_mps(600) < 600 * (1 / 3.6),
	      "600 km/h: %.17g m/s, want 600 / 3.6 = 166.66666666666666", ts_mps(600));
	CHECK(600 / TS_KMH_PER_MPS == ts_mps(600) && TS_J_PER_KWH == 3.6e6,
	      "the constants are the functions' factors");
}

int main(void)
{
	check_traps();
	test_table(every_unit, sizeof every_unit / sizeof every_unit[0]);
	test_table(spellings, sizeof spellings / sizeof spellings[0]);
	test_rejected();
	test_rises();
	test_specific();
	test_default_unit();
	test_names();
	test_in_range();
	test_result_units();
	return check_done("test_units");
}
