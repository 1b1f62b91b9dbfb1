/* ztrack.c - vertical track profiles: sine, cosine dip, natural cubic
 * spline tables (CSV), and random profiles from the ORE B176 spectrum.
 *
 * Sine:  z = a sin(k s), k = 2 pi / lambda.
 * Dip:   z = -D/2 (1 - cos(2 pi (s - s0)/L)) on [s0, s0 + L], 0 elsewhere.
 * Table: a natural cubic spline (ztrack.h gives the formulas), extended
 *        linearly beyond its ends.
 * Random: a sum of harmonics with amplitudes from the spectrum and phases
 *        from splitmix64, evaluated on a grid by one inverse FFT
 *          x_j = sum_k X_k exp(+2 pi i j k / M),  X_k = a_k exp(i (Omega_k s_0 + phi_k)),
 *        z_j = Re x_j at s_j = s_0 + j h, P = M h.
 *
 * Sources: ORE B176 / ERRI B176 (the spectrum and its two levels), as
 * quoted by Claus & Schiehlen, "Modeling and simulation of railway bogie
 * structural vibrations", Vehicle System Dynamics 29 (suppl.), 1998; the
 * harmonic-superposition method with random phases after Shinozuka & Jan,
 * J. Sound Vib. 25 (1972) 111-128; splitmix64 after Steele, Lea & Flood,
 * OOPSLA 2014, as published by Vigna (prng.di.unimi.it). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "trainsim/ztrack.h"

/* knots beyond the asked-for span of a random profile, so that the natural
 * end conditions (z'' = 0) do not reach it: the spline's response to an end
 * falls by 2 - sqrt(3) = 0.27 a knot, to 1e-36 over 64 */
#define RANDOM_MARGIN 64
#define GRID_PER_LAMBDA 32
/* knots closer than this would make the spline's second derivatives
 * (height differences over spacings squared) overflow */
#define MIN_SPACING_M 1e-6

struct ts_zt_table {
	size_t n;
	double *x;          /* knots; NULL on a uniform grid x0 + i h */
	double x0, h;
	double *y, *m;      /* heights and second derivatives */
	double feature_m;
};

/* ---- sine and dip ---- */

double ts_zt(const struct ts_track_profile *p, double s, int d)
{
	if (p->kind == TS_ZT_TABLE)
		return ts_zt_table_eval(p->table, s, d);
	if (p->kind == TS_ZT_SINE) {
		double k = 2 * TS_PI / p->wavelength_m, a = p->amplitude_m;
		return d == 0 ? a * sin(k * s) : d == 1 ? a * k * cos(k * s) : -a * k * k * sin(k * s);
	}
	double x = s - p->dip_at_m, L = p->dip_length_m, D = p->dip_depth_m;
	if (x < 0 || x > L)
		return 0;
	double k = 2 * TS_PI / L;
	return d == 0 ? -D / 2 * (1 - cos(k * x)) : d == 1 ? -D / 2 * k * sin(k * x)
							   : -D / 2 * k * k * cos(k * x);
}

double ts_zt_feature_m(const struct ts_track_profile *p)
{
	switch (p->kind) {
	case TS_ZT_SINE:
		return p->wavelength_m;
	case TS_ZT_DIP:
		return p->dip_length_m;
	default:
		return ts_zt_table_feature_m(p->table);
	}
}

/* ---- tables ---- */

void ts_zt_table_free(struct ts_zt_table *t)
{
	if (!t)
		return;
	free(t->x);
	free(t->y);
	free(t->m);
	free(t);
}

static double knot(const struct ts_zt_table *t, size_t i)
{
	return t->x ? t->x[i] : t->x0 + (double)i * t->h;
}

size_t ts_zt_table_size(const struct ts_zt_table *t)
{
	return t->n;
}

void ts_zt_table_knot(const struct ts_zt_table *t, size_t i, double *s_m, double *z_m)
{
	*s_m = knot(t, i);
	*z_m = t->y[i];
}

void ts_zt_table_range(const struct ts_zt_table *t, double *from_m, double *to_m)
{
	*from_m = knot(t, 0);
	*to_m = knot(t, t->n - 1);
}

double ts_zt_table_feature_m(const struct ts_zt_table *t)
{
	return t->feature_m;
}

/* The second derivatives of the natural spline (Thomas algorithm; the
 * system is diagonally dominant).  @w: n scratch doubles. */
static void spline_solve(struct ts_zt_table *t, double *w)
{
	size_t n = t->n;
	t->m[0] = t->m[n - 1] = 0;
	if (n < 3)
		return;
	/* forward sweep over the unknowns M_1 .. M_{n-2}: w holds the reduced
	 * upper coefficients, m the reduced right-hand sides */
	for (size_t i = 1; i + 1 < n; i++) {
		double h0 = knot(t, i) - knot(t, i - 1), h1 = knot(t, i + 1) - knot(t, i);
		double r = 6 * ((t->y[i + 1] - t->y[i]) / h1 - (t->y[i] - t->y[i - 1]) / h0);
		double diag = 2 * (h0 + h1);
		if (i > 1) {
			diag -= h0 * w[i - 1];
			r -= h0 * t->m[i - 1];
		}
		w[i] = h1 / diag;
		t->m[i] = r / diag;
	}
	w[n - 2] = 0; /* M_{n-1} = 0 */
	for (size_t i = n - 2; i > 0; i--)
		t->m[i] -= w[i] * t->m[i + 1];
}

/* The interval [x_i, x_{i+1}] holding s (the first or last one outside). */
static size_t interval(const struct ts_zt_table *t, double s)
{
	if (!t->x) {
		double f = floor((s - t->x0) / t->h);
		if (!(f > 0))
			return 0;
		size_t i = f < (double)(t->n - 2) ? (size_t)f : t->n - 2;
		return i;
	}
	size_t lo = 0, hi = t->n - 1;
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (t->x[mid] <= s)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

double ts_zt_table_eval(const struct ts_zt_table *t, double s, int d)
{
	size_t i = interval(t, s);
	double xa = knot(t, i), xb = knot(t, i + 1), h = xb - xa;
	double ya = t->y[i], yb = t->y[i + 1], ma = t->m[i], mb = t->m[i + 1];
	if (s < xa || s > xb) {
		/* beyond an end: the line the spline ends on (M = 0 there) */
		double xe = s < xa ? xa : xb, ye = s < xa ? ya : yb;
		double slope = s < xa ? (yb - ya) / h - h * (2 * ma + mb) / 6
				      : (yb - ya) / h + h * (ma + 2 * mb) / 6;
		return d == 0 ? ye + slope * (s - xe) : d == 1 ? slope : 0;
	}
	double A = (xb - s) / h, B = 1 - A;
	if (d == 0)
		return A * ya + B * yb + ((A * A * A - A) * ma + (B * B * B - B) * mb) * h * h / 6;
	if (d == 1)
		return (yb - ya) / h - (3 * A * A - 1) / 6 * h * ma + (3 * B * B - 1) / 6 * h * mb;
	return A * ma + B * mb;
}

static enum ts_status table_alloc(size_t n, int uniform, struct ts_zt_table **out,
				  struct ts_err *e)
{
	struct ts_zt_table *t = calloc(1, sizeof *t);
	if (!t)
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	t->n = n;
	t->y = malloc(n * sizeof *t->y);
	t->m = malloc(n * sizeof *t->m);
	if (!uniform)
		t->x = malloc(n * sizeof *t->x);
	if (!t->y || !t->m || (!uniform && !t->x)) {
		ts_zt_table_free(t);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	*out = t;
	return TS_OK;
}

/* Solve the spline of a filled table; frees it on failure. */
static enum ts_status table_finish(struct ts_zt_table *t, struct ts_zt_table **out,
				   struct ts_err *e)
{
	double *w = malloc(t->n * sizeof *w);
	if (!w) {
		ts_zt_table_free(t);
		return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	}
	spline_solve(t, w);
	free(w);
	if (t->feature_m == 0)
		t->feature_m = 2 * (knot(t, t->n - 1) - knot(t, 0)) / (double)(t->n - 1);
	*out = t;
	return TS_OK;
}

enum ts_status ts_zt_table_new(const double *s, const double *z, size_t n,
			       struct ts_zt_table **out, struct ts_err *e)
{
	*out = NULL;
	if (n < 2)
		return ts_err_set(e, TS_ERR_INPUT, "a profile table needs at least two points, has %zu",
				  n);
	if (n > TS_ZT_MAX_ROWS)
		return ts_err_set(e, TS_ERR_INPUT, "a profile table has at most %d points, not %zu",
				  TS_ZT_MAX_ROWS, n);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(s[i]) || !isfinite(z[i]))
			return ts_err_set(e, TS_ERR_INPUT, "profile point %zu is not finite", i + 1);
		if (i > 0 && !(s[i] - s[i - 1] >= MIN_SPACING_M))
			return ts_err_set(e, TS_ERR_INPUT, "profile point %zu at %g m is not after "
							   "the previous one at %g m (at least a micrometre "
							   "apart)", i + 1, s[i], s[i - 1]);
		if (!(fabs(z[i]) <= 1))
			return ts_err_set(e, TS_ERR_INPUT, "profile point %zu: height %g m is out of "
							   "range (expected at most 1 m up or down)", i + 1, z[i]);
	}
	struct ts_zt_table *t;
	enum ts_status st = table_alloc(n, 0, &t, e);
	if (st)
		return st;
	memcpy(t->x, s, n * sizeof *s);
	memcpy(t->y, z, n * sizeof *z);
	return table_finish(t, out, e);
}

/* ---- the CSV reader ---- */

/* A header column "PREFIX_UNIT" with a unit of length: its factor to m, or
 * 0 when it is not one. */
static double column_scale(const char *col, const char *prefix)
{
	size_t l = strlen(prefix);
	if (strncmp(col, prefix, l) || col[l] != '_' || !col[l + 1] || strlen(col) > 32)
		return 0;
	char text[48], why[128];
	snprintf(text, sizeof text, "1 %s", col + l + 1);
	double scale;
	if (ts_units_parse(text, TS_Q_LENGTH, NULL, &scale, why, sizeof why))
		return 0;
	return scale;
}

struct knots {
	size_t n, cap;
	double *s, *z;
};

static enum ts_status push_knot(struct knots *k, double s, double z, struct ts_err *e)
{
	if (k->n == k->cap) {
		/* two arrays of one capacity: it changes once both have grown */
		size_t cs = k->cap, cz = k->cap;
		if (TS_GROW(k->s, cs, k->n + 1, 256) || TS_GROW(k->z, cz, k->n + 1, 256))
			return ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		k->cap = cs;
	}
	k->s[k->n] = s;
	k->z[k->n] = z;
	k->n++;
	return TS_OK;
}

static enum ts_status read_rows(const char *path, char *buf, struct knots *k, struct ts_err *e)
{
	double pos_scale = 0, z_scale = 0, prev_raw = 0;
	int lineno = 0, last = 1; /* the last line with content */
	enum ts_status st = TS_OK;
	char *cursor = buf, *line;
	while (!st && (line = ts_csv_next_line(&cursor, &lineno))) {
		last = lineno;
		char *f[2] = {NULL, NULL};
		size_t nf = ts_csv_split(line, f, 2);
		int col2 = (int)(f[1] ? (size_t)(f[1] - line) : 0) + 1;
		if (pos_scale == 0) {
			if (nf != 2)
				return ts_err_at(e, TS_ERR_SYNTAX, path, lineno, 1,
						 "header must name two columns, position_m or position_km "
						 "and z_mm or z_m");
			if ((pos_scale = column_scale(f[0], "position")) == 0)
				return ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
						 "first column '%s' is not position_m or position_km (the "
						 "first line names the columns with their units)", f[0]);
			if ((z_scale = column_scale(f[1], "z")) == 0)
				return ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
						 "second column '%s' is not z_mm or z_m (the height with "
						 "its unit of length)", f[1]);
		} else {
			if (nf != 2)
				return ts_err_at(e, TS_ERR_SYNTAX, path, lineno, 1,
						 "expected 2 fields, found %zu", nf);
			double x[2];
			if ((st = ts_csv_numbers(path, lineno, line, f, 2, x, e)))
				return st;
			double pos = x[0] * pos_scale, z = x[1] * z_scale;
			if (k->n > 0 && !(pos - k->s[k->n - 1] >= MIN_SPACING_M))
				return ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
						 "position '%s' is not after the previous row's %g (rows must "
						 "be in increasing order of position, at least a micrometre "
						 "apart)", f[0], prev_raw);
			if (!(fabs(z) <= 1))
				return ts_err_at(e, TS_ERR_INPUT, path, lineno, col2,
						 "height '%s' is out of range (expected at most 1 m up or "
						 "down: a profile is the deviation from the design level)",
						 f[1]);
			if (k->n >= TS_ZT_MAX_ROWS)
				return ts_err_at(e, TS_ERR_INPUT, path, lineno, 1,
						 "more than %d profile rows (expected at most %d)",
						 TS_ZT_MAX_ROWS, TS_ZT_MAX_ROWS);
			if ((st = push_knot(k, pos, z, e)))
				return st;
			prev_raw = x[0];
		}
	}
	if (pos_scale == 0)
		return ts_err_at(e, TS_ERR_INPUT, path, last, 1,
				 "empty profile (expected a header such as position_m,z_mm and at "
				 "least two rows)");
	if (k->n < 2)
		return ts_err_at(e, TS_ERR_INPUT, path, last, 1,
				 "%s (expected a header and at least two rows)",
				 k->n ? "only one profile row" : "no profile rows");
	return TS_OK;
}

enum ts_status ts_zt_table_load(const char *path, struct ts_zt_table **out, struct ts_err *e)
{
	*out = NULL;
	char *buf;
	enum ts_status st = ts_csv_load(path, &buf, e);
	if (st)
		return st;
	struct knots k = {0, 0, NULL, NULL};
	st = read_rows(path, buf, &k, e);
	free(buf);
	if (!st)
		st = ts_zt_table_new(k.s, k.z, k.n, out, e);
	free(k.s);
	free(k.z);
	return st;
}

/* ---- the spectrum ---- */

const struct ts_zt_psd ts_zt_psd_low = {"ORE B176 low disturbance", 4.032e-7, 0.8246, 0.0206};
const struct ts_zt_psd ts_zt_psd_high = {"ORE B176 high disturbance", 1.080e-6, 0.8246, 0.0206};

double ts_zt_psd(const struct ts_zt_psd *p, double w)
{
	double b = p->omega_c_rad_per_m, r = p->omega_r_rad_per_m;
	return p->A_m_rad * b * b / ((w * w + r * r) * (w * w + b * b));
}

/* atan(w2/c) - atan(w1/c) for 0 <= w1 <= w2, as one atan: no cancellation
 * between two nearly equal angles in a narrow bin */
static double atan_diff(double w1, double w2, double c)
{
	return atan(c * (w2 - w1) / (c * c + w1 * w2));
}

double ts_zt_psd_variance(const struct ts_zt_psd *p, double w1, double w2)
{
	double b = p->omega_c_rad_per_m, r = p->omega_r_rad_per_m;
	return p->A_m_rad * b * b / (b * b - r * r) * (atan_diff(w1, w2, r) / r - atan_diff(w1, w2, b) / b);
}

uint64_t ts_zt_splitmix64(uint64_t *state)
{
	uint64_t z = (*state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

/* In-place radix-2 FFT of @x (@n a power of two) with the sign +1 in the
 * exponent (an unnormalized inverse transform); @w holds exp(2 pi i j/n)
 * for j < n/2. */
static void fft_inverse(double complex *x, size_t n, const double complex *w)
{
	for (size_t i = 1, j = 0; i < n; i++) {
		size_t bit = n >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j ^= bit;
		if (i < j) {
			double complex t = x[i];
			x[i] = x[j];
			x[j] = t;
		}
	}
	for (size_t len = 2; len <= n; len <<= 1) {
		size_t half = len / 2, stride = n / len;
		for (size_t i = 0; i < n; i += len)
			for (size_t k = 0; k < half; k++) {
				double complex u = x[i + k], v = x[i + k + half] * w[k * stride];
				x[i + k] = u + v;
				x[i + k + half] = u - v;
			}
	}
}

enum ts_status ts_zt_random(const struct ts_zt_random_opts *o, struct ts_zt_table **out,
			    struct ts_zt_random_info *info, struct ts_err *e)
{
	*out = NULL;
	double lmin = o->lambda_min_m, lmax = o->lambda_max_m;
	if (!(lmin > 0 && lmax > lmin && isfinite(lmax)))
		return ts_err_set(e, TS_ERR_INPUT, "the wavelength band %g m to %g m is not a band "
						   "(expected 0 < shortest < longest)", lmin, lmax);
	if (!(isfinite(o->from_m) && isfinite(o->to_m) && o->to_m >= o->from_m))
		return ts_err_set(e, TS_ERR_INPUT, "a random profile needs a stretch from..to, "
						   "not %g m to %g m", o->from_m, o->to_m);
	double h = lmin / GRID_PER_LAMBDA;
	double need = (o->to_m - o->from_m) / h + 1 + 2 * RANDOM_MARGIN;
	double least = fmax(need, 16 * lmax / h);
	size_t M = 1;
	while ((double)M < least && M <= TS_ZT_RANDOM_MAX_KNOTS)
		M <<= 1;
	if (M > TS_ZT_RANDOM_MAX_KNOTS)
		return ts_err_set(e, TS_ERR_INPUT,
				  "a random profile of %.3f km with wavelengths from %g m needs more than "
				  "%u knots (%g m apart); shorten the stretch or raise the shortest "
				  "wavelength", (o->to_m - o->from_m) / 1000, lmin,
				  TS_ZT_RANDOM_MAX_KNOTS, h);
	double P = (double)M * h, dw = 2 * TS_PI / P, x0 = o->from_m - RANDOM_MARGIN * h;
	double w1 = 2 * TS_PI / lmax, w2 = 2 * TS_PI / lmin;
	/* the bins [(k - 1/2) dw, (k + 1/2) dw] that meet [w1, w2] */
	double f_lo = fmax(floor(w1 / dw - 0.5) + 1, 1);
	size_t k_lo = (size_t)f_lo, k_hi = (size_t)(ceil(w2 / dw + 0.5) - 1);
	struct ts_zt_table *t = NULL;
	double complex *x = calloc(M, sizeof *x), *w = malloc(M / 2 * sizeof *w);
	enum ts_status st = TS_OK;
	if (!x || !w) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
		goto done;
	}
	uint64_t state = o->seed;
	double var = 0;
	for (size_t k = k_lo; k <= k_hi; k++) {
		double lo = fmax(((double)k - 0.5) * dw, w1), hi = fmin(((double)k + 0.5) * dw, w2);
		double power = ts_zt_psd_variance(o->psd, lo, hi);
		double a = sqrt(2 * power);
		double u = (double)(ts_zt_splitmix64(&state) >> 11) * 0x1p-53;
		/* Omega_k x0 = 2 pi k x0 / P, reduced to a turn before the angle is formed */
		double turns = fmod((double)k * (x0 / P), 1.0);
		x[k] = a * cexp(I * (2 * TS_PI * turns + 2 * TS_PI * u));
		var += a * a / 2;
	}
	for (size_t j = 0; j < M / 2; j++)
		w[j] = cexp(I * (2 * TS_PI * (double)j / (double)M));
	fft_inverse(x, M, w);
	if ((st = table_alloc(M, 1, &t, e)))
		goto done;
	t->x0 = x0;
	t->h = h;
	t->feature_m = lmin;
	for (size_t j = 0; j < M; j++)
		t->y[j] = creal(x[j]);
	free(w);
	w = NULL;
	/* the FFT buffer is the spline's scratch space */
	spline_solve(t, (double *)x);
	*out = t;
	if (info) {
		info->spacing_m = h;
		info->period_m = P;
		info->first_knot_m = x0;
		info->knots = M;
		info->first_harmonic = k_lo;
		info->nharmonics = k_hi - k_lo + 1;
		info->variance_m2 = var;
	}
done:
	free(x);
	free(w);
	return st;
}
