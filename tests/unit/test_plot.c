/* test_plot.c - pictures: each plot rendered to PNG and read back (its
 * size; every data colour covers a plausible number of pixels inside its
 * panel and none outside; the run profile's bands, its advice strip and a
 * load table's start-limited stretches where they belong, the timetable's
 * delay strip and marks of delay), the marks' texts found in the SVG,
 * SVG well-formed, two renders byte-identical in every format, and bad
 * names and paths rejected with no file left behind. */
#include "check.h"

#include <cairo.h>
#include <cairo-svg.h>
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

/* the pictures' font (ts_pk_font) and sizes, to find their text in an SVG */
#include "plot_kit.h"

static char dir[64];

static void path_in(char *buf, size_t n, const char *name)
{
	snprintf(buf, n, "%s/%s", dir, name);
}

static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0;
	char *b = malloc(cap + 1);
	size_t got;
	while (b && (got = fread(b + n, 1, cap - n, f)) > 0) {
		n += got;
		if (n == cap) {
			char *nb = realloc(b, 2 * cap + 1);
			if (!nb) {
				free(b);
				b = NULL;
				break;
			}
			b = nb;
			cap *= 2;
		}
	}
	fclose(f);
	if (b)
		b[n] = 0;
	*len = n;
	return b;
}

static int same_bytes(const char *a, const char *b)
{
	size_t la, lb;
	char *x = slurp(a, &la), *y = slurp(b, &lb);
	int same = x && y && la == lb && la > 0 && !memcmp(x, y, la);
	free(x);
	free(y);
	return same;
}

/* Entries of the scratch directory other than . and .. */
static int dir_entries(void)
{
	DIR *d = opendir(dir);
	int n = 0;
	struct dirent *de;
	while (d && (de = readdir(d)))
		n += strcmp(de->d_name, ".") && strcmp(de->d_name, "..");
	if (d)
		closedir(d);
	return n;
}

/* --- a small XML well-formedness check: one root, tags balanced and
 * matched, attributes name="value", comments, PIs and CDATA skipped --- */

static int name_char(char c, int first)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
	       (!first && ((c >= '0' && c <= '9') || c == '-' || c == '.'));
}

static size_t read_name(const char *s, size_t i, size_t n)
{
	size_t j = i;
	while (j < n && name_char(s[j], j == i))
		j++;
	return j;
}

static int skip_past(const char *s, size_t n, size_t *i, const char *end)
{
	const char *p = strstr(s + *i, end);
	if (!p || (size_t)(p - s) >= n)
		return -1;
	*i = (size_t)(p - s) + strlen(end);
	return 0;
}

static int xml_well_formed(const char *s, size_t n, char *why, size_t wl)
{
	enum { DEPTH = 256 };
	static char stack[DEPTH][64];
	int depth = 0, roots = 0;
	if (n < 5 || strncmp(s, "<?xml", 5)) {
		snprintf(why, wl, "does not start with <?xml");
		return 0;
	}
	size_t i = 0;
	while (i < n) {
		if (s[i] != '<') {
			if (depth == 0 && !(s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t')) {
				snprintf(why, wl, "text outside the root at byte %zu", i);
				return 0;
			}
			i++;
			continue;
		}
		const char *end = !strncmp(s + i, "<?", 2)          ? "?>"
				  : !strncmp(s + i, "<!--", 4)      ? "-->"
				  : !strncmp(s + i, "<![CDATA[", 9) ? "]]>"
				  : !strncmp(s + i, "<!", 2)        ? ">"
								    : NULL;
		if (end) {
			if (skip_past(s, n, &i, end)) {
				snprintf(why, wl, "unterminated markup at byte %zu", i);
				return 0;
			}
			continue;
		}
		int closing = s[i + 1] == '/';
		size_t a = i + 1 + (size_t)closing, b = read_name(s, a, n);
		if (b == a || b - a >= sizeof stack[0]) {
			snprintf(why, wl, "bad tag name at byte %zu", i);
			return 0;
		}
		if (closing) {
			size_t ne = b;
			while (b < n && s[b] == ' ')
				b++;
			if (b >= n || s[b] != '>' || depth == 0 || strlen(stack[depth - 1]) != ne - a ||
			    strncmp(stack[depth - 1], s + a, ne - a)) {
				snprintf(why, wl, "unmatched </%.*s> at byte %zu", (int)(ne - a), s + a, i);
				return 0;
			}
			depth--;
			i = b + 1;
			continue;
		}
		if (depth == 0 && roots++) {
			snprintf(why, wl, "a second root element at byte %zu", i);
			return 0;
		}
		if (depth == DEPTH) {
			snprintf(why, wl, "nested too deeply");
			return 0;
		}
		memcpy(stack[depth], s + a, b - a);
		stack[depth][b - a] = 0;
		/* attributes */
		size_t j = b;
		int self = 0;
		for (;;) {
			while (j < n && (s[j] == ' ' || s[j] == '\n' || s[j] == '\t' || s[j] == '\r'))
				j++;
			if (j < n && s[j] == '>') {
				j++;
				break;
			}
			if (j + 1 < n && s[j] == '/' && s[j + 1] == '>') {
				self = 1;
				j += 2;
				break;
			}
			size_t an = read_name(s, j, n);
			if (an == j || an >= n || s[an] != '=' || an + 1 >= n ||
			    (s[an + 1] != '"' && s[an + 1] != '\'')) {
				snprintf(why, wl, "bad attribute in <%s> at byte %zu", stack[depth], j);
				return 0;
			}
			const char *q = memchr(s + an + 2, s[an + 1], n - an - 2);
			if (!q) {
				snprintf(why, wl, "unterminated attribute value at byte %zu", j);
				return 0;
			}
			j = (size_t)(q - s) + 1;
		}
		if (!self)
			depth++;
		i = j;
	}
	if (depth || roots != 1) {
		snprintf(why, wl, depth ? "<%s> not closed" : "no root element",
			 depth ? stack[depth - 1] : "");
		return 0;
	}
	return 1;
}

static void xml_checker_checks(void)
{
	static const struct {
		const char *doc;
		int ok;
	} cases[] = {
		{"<?xml version=\"1.0\"?>\n<svg a=\"1\"><g><path d=\"M 0 0\"/></g></svg>\n", 1},
		{"<?xml version=\"1.0\"?><!-- c --><a><![CDATA[<b>]]></a>", 1},
		{"<svg></svg>", 0},
		{"<?xml version=\"1.0\"?><a><b></a></b>", 0},
		{"<?xml version=\"1.0\"?><a><b></a>", 0},
		{"<?xml version=\"1.0\"?><a></a><a></a>", 0},
		{"<?xml version=\"1.0\"?><a x=1></a>", 0},
		{"<?xml version=\"1.0\"?><a x=\"1></a>", 0},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char why[128] = "";
		CHECK(xml_well_formed(cases[i].doc, strlen(cases[i].doc), why, sizeof why) ==
			      cases[i].ok,
		      "xml checker on case %zu (%s)", i, why);
	}
}

static void svg_checks(const char *path)
{
	size_t n;
	char *s = slurp(path, &n);
	CHECK(s != NULL, "%s readable", path);
	if (!s)
		return;
	char why[256] = "";
	CHECK(xml_well_formed(s, n, why, sizeof why), "%s well-formed XML: %s", path, why);
	CHECK(strstr(s, "<svg") != NULL, "%s has an <svg> element", path);
	free(s);
}

/* --- PNG read back: pixels of colour @rgb inside @a and outside it --- */

struct count {
	int w, h;
	long inside, outside;
};

static int read_png(const char *path, unsigned rgb, const struct ts_plot_area *a, struct count *c)
{
	memset(c, 0, sizeof *c);
	cairo_surface_t *s = cairo_image_surface_create_from_png(path);
	if (cairo_surface_status(s)) {
		cairo_surface_destroy(s);
		return -1;
	}
	c->w = cairo_image_surface_get_width(s);
	c->h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s);
	const unsigned char *data = cairo_image_surface_get_data(s);
	int ax0 = (int)floor(a->x0_px), ax1 = (int)ceil(a->x1_px);
	int ay0 = (int)floor(a->y0_px), ay1 = (int)ceil(a->y1_px);
	for (int y = 0; y < c->h; y++) {
		const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
		for (int x = 0; x < c->w; x++) {
			if ((row[x] & 0xffffffu) != rgb)
				continue;
			if (x >= ax0 && x < ax1 && y >= ay0 && y < ay1)
				c->inside++;
			else
				c->outside++;
		}
	}
	cairo_surface_destroy(s);
	return 0;
}

/* Colour @rgb in picture @png: at least @min pixels inside area @a, at
 * most a tenth of the area, and none anywhere else. */
static void colour_check(const char *png, const char *what, unsigned rgb,
			 const struct ts_plot_area *a, long min)
{
	struct count c;
	if (read_png(png, rgb, a, &c)) {
		CHECK(0, "%s: cannot read %s back", what, png);
		return;
	}
	long area = (long)((a->x1_px - a->x0_px) * (a->y1_px - a->y0_px));
	CHECK(c.inside >= min && c.inside <= area / 10,
	      "%s (#%06x): %ld pixels inside its panel, want %ld to %ld", what, rgb, c.inside, min,
	      area / 10);
	CHECK(c.outside == 0, "%s (#%06x): %ld pixels outside its panel, want none", what, rgb,
	      c.outside);
}

static void size_check(const char *png, const struct ts_plot_layout *lay, int w, int h)
{
	struct count c;
	struct ts_plot_area none = {.x0_px = 0};
	CHECK(read_png(png, 0x123456, &none, &c) == 0, "%s reads back as PNG", png);
	CHECK(c.w == w && c.h == h, "%s is %dx%d, want %dx%d", png, c.w, c.h, w, h);
	CHECK(lay->width_px == w && lay->height_px == h, "layout %dx%d, want %dx%d", lay->width_px,
	      lay->height_px, w, h);
	for (size_t i = 0; i < lay->nareas; i++) {
		const struct ts_plot_area *a = &lay->area[i];
		CHECK(a->x0_px >= 0 && a->x1_px <= w && a->y0_px >= 0 && a->y1_px <= h &&
			      a->x1_px - a->x0_px > 100 && a->y1_px - a->y0_px > 20,
		      "%s area %zu inside the picture", png, i);
	}
}

/* Render with @render to NAME.png, .svg, .pdf twice each: same bytes,
 * SVG well-formed, the PNG's layout returned. */
typedef enum ts_status (*render_fn)(const char *path, const void *ctx,
				    struct ts_plot_layout *lay, struct ts_err *e);

static void render_all(const char *name, render_fn render, const void *ctx,
		       struct ts_plot_layout *lay, char *png, size_t pnglen)
{
	static const char *const ext[] = {"png", "svg", "pdf"};
	for (int k = 0; k < 3; k++) {
		char a[256], b[256], na[64], nb[64];
		snprintf(na, sizeof na, "%s.%s", name, ext[k]);
		snprintf(nb, sizeof nb, "%s_again.%s", name, ext[k]);
		path_in(a, sizeof a, na);
		path_in(b, sizeof b, nb);
		struct ts_err e;
		ts_err_init(&e);
		struct ts_plot_layout l2;
		enum ts_status s1 = render(a, ctx, k == 0 ? lay : &l2, &e);
		CHECK(s1 == TS_OK, "%s: %s", a, e.msg);
		enum ts_status s2 = render(b, ctx, &l2, &e);
		CHECK(s2 == TS_OK, "%s: %s", b, e.msg);
		CHECK(same_bytes(a, b), "%s and %s: the same bytes", na, nb);
		if (k == 0)
			snprintf(png, pnglen, "%s", a);
		if (k == 1)
			svg_checks(a);
		if (k == 2) {
			size_t n;
			char *pdf = slurp(a, &n);
			CHECK(pdf && n > 5 && !memcmp(pdf, "%PDF-", 5), "%s starts with %%PDF-", a);
			CHECK(pdf && !strstr(pdf, "/CreationDate") && !strstr(pdf, "/ModDate"),
			      "%s has no dates", a);
			free(pdf);
		}
	}
}

/* --- the three pictures --- */

struct run_ctx {
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_sim_result *r;
};

static enum ts_status render_profile(const char *path, const void *ctx, struct ts_plot_layout *lay,
				     struct ts_err *e)
{
	const struct run_ctx *c = ctx;
	return ts_plot_profile(path, c->rt, c->t, c->r, lay, NULL, e);
}

/* The main job's run (demo line, el18 + 10 wagons) with its course. */
static enum ts_status demo_run(struct ts_stock *st, struct ts_route **rt, struct ts_train **t,
			       struct ts_sim **sim, struct ts_sim_result *r, struct ts_err *e)
{
	memset(r, 0, sizeof *r);
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	so.record = 1;
	enum ts_status st_ = ts_route_load("routes/demo.yaml", rt, e);
	if (!st_)
		st_ = ts_train_build(st, "el18 + 10*wagon_4x18t", t, e);
	if (!st_)
		st_ = ts_sim_new(*rt, *t, &so, sim, e);
	if (!st_)
		st_ = ts_sim_run(*sim, r, e);
	return st_;
}

static void demo_free(struct ts_route *rt, struct ts_train *t, struct ts_sim *sim,
		      struct ts_sim_result *r)
{
	ts_sim_result_release(r);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_route_free(rt);
}

/* Per row of the picture, inside area @a less a 2 px rim (the frame), the
 * pixels that are colour @c laid over white at an opacity of 0.5 or more:
 * the same share of 255 - c in every channel (within 0.04; the greys of the
 * grid and the stop lines are off that line or fainter).  Returns the
 * number of rows, -1 when the PNG cannot be read. */
static int blend_rows(const char *png, unsigned c, const struct ts_plot_area *a, long *rows,
		      int maxrows)
{
	cairo_surface_t *s = cairo_image_surface_create_from_png(png);
	if (cairo_surface_status(s)) {
		cairo_surface_destroy(s);
		return -1;
	}
	int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s);
	const unsigned char *data = cairo_image_surface_get_data(s);
	int n = h < maxrows ? h : maxrows;
	for (int y = 0; y < n; y++) {
		rows[y] = 0;
		if (y < a->y0_px + 2 || y >= a->y1_px - 2)
			continue;
		const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
		for (int x = (int)a->x0_px + 2; x < (int)a->x1_px - 2 && x < w; x++) {
			double lo = 2, hi = -1;
			for (int sh = 16; sh >= 0; sh -= 8) {
				double share = (255.0 - (double)((row[x] >> sh) & 255)) /
					       (255.0 - (double)((c >> sh) & 255));
				lo = fmin(lo, share);
				hi = fmax(hi, share);
			}
			rows[y] += lo >= 0.5 && hi <= 1.0 + 1e-9 && hi - lo <= 0.04;
		}
	}
	cairo_surface_destroy(s);
	return n;
}

/* The most pixels of @rows in 5 rows running (a 1.6 px line antialiased
 * over at most 3 rows, with a row to spare either side), and its first row. */
static long best_band(const long *rows, int n, int *at)
{
	long best = -1;
	for (int y = 0; y + 5 <= n; y++) {
		long sum = rows[y] + rows[y + 1] + rows[y + 2] + rows[y + 3] + rows[y + 4];
		if (sum > best) {
			best = sum;
			*at = y;
		}
	}
	return best;
}

/* The run carries its speed ceiling, and the profile draws that ceiling,
 * not one of its own. */
static void ceiling_checks(const struct ts_route *rt, const struct ts_train *t,
			   const struct ts_sim_result *r)
{
	/* routes/demo.yaml's limits (km/h from km) 60 from 0, 130 from 1.0, 160
	 * from 7.5, 100 from 12.8, 130 from 16.0, 100 from 19.0, 130 from 27.0,
	 * 160 from 32.0, 100 from 38.2, 60 from 41.0, under the whole train of
	 * L = 18.5 + 10 x 15 = 168.5 m (el18.yaml, wagon_4x18t.yaml): a rise
	 * takes effect L after its start, a drop at once; and never above the
	 * wagons' 120 km/h, so 130 and 160 are both 120 and merge */
	const double L = 168.5;
	const struct ts_ceiling_piece want[] = {
		{0, 60},         {1000 + L, 120},  {12800, 100}, {16000 + L, 120},
		{19000, 100},    {27000 + L, 120}, {38200, 100}, {41000, 60}};
	const size_t nw = sizeof want / sizeof want[0];
	CHECK_NEAR(t->length_m, L, 1e-9, 0, "train length");
	CHECK(r->nceiling == nw && r->ceiling, "ceiling: %zu pieces, want %zu", r->nceiling, nw);
	for (size_t k = 0; k < nw && k < r->nceiling; k++) {
		CHECK_NEAR(r->ceiling[k].from_m, want[k].from_m, 1e-9, 0, "ceiling piece from");
		CHECK_NEAR(r->ceiling[k].speed_mps, want[k].speed_mps / 3.6, 1e-12, 0,
			   "ceiling piece speed");
	}

	/* the same run with a ceiling of 110 km/h throughout, a speed the run's
	 * own ceiling never has (the scale stays: the run's 120 km/h is the top
	 * either way): a line of that colour across the speed panel, where the
	 * run's own picture has only the steps crossing that height */
	struct ts_sim_result flat = *r;
	struct ts_ceiling_piece one = {0, 110 / 3.6};
	flat.nceiling = 1;
	flat.ceiling = &one;
	char own[256], p[256];
	path_in(own, sizeof own, "ceiling_own.png");
	path_in(p, sizeof p, "ceiling_flat.png");
	struct ts_err e;
	ts_err_init(&e);
	struct ts_plot_layout lay;
	CHECK(ts_plot_profile(own, rt, t, r, &lay, NULL, &e) == TS_OK, "%s", e.msg);
	CHECK(ts_plot_profile(p, rt, t, &flat, &lay, NULL, &e) == TS_OK, "%s", e.msg);
	enum { ROWS = TS_PLOT_PROFILE_H_PX };
	static long rows_flat[ROWS], rows_own[ROWS];
	int n1 = blend_rows(p, TS_PLOT_RGB_CEILING, &lay.area[0], rows_flat, ROWS);
	int n2 = blend_rows(own, TS_PLOT_RGB_CEILING, &lay.area[0], rows_own, ROWS);
	CHECK(n1 == ROWS && n2 == ROWS, "ceiling pictures read back");
	if (n1 == ROWS && n2 == ROWS) {
		int at = 0;
		long line = best_band(rows_flat, ROWS, &at);
		long there = rows_own[at] + rows_own[at + 1] + rows_own[at + 2] + rows_own[at + 3] +
			     rows_own[at + 4];
		/* the panel is 1096 px wide (less the rim), a 1.6 px line covers
		 * one or two of its rows at half opacity or more, and the speed
		 * line crosses 110 km/h a dozen times, hiding a few px each */
		CHECK(line > 900, "a 110 km/h ceiling: %ld px of it in rows %d to %d", line, at, at + 4);
		/* the run's own ceiling: 10 vertical steps through those rows */
		CHECK(there < 100, "the run's own ceiling: %ld px in rows %d to %d", there, at, at + 4);
	}

	/* a result with a course but no ceiling: refused, no file */
	struct ts_sim_result none = *r;
	none.nceiling = 0;
	none.ceiling = NULL;
	path_in(p, sizeof p, "noceiling.svg");
	ts_err_init(&e);
	CHECK(ts_plot_profile(p, rt, t, &none, NULL, NULL, &e) == TS_ERR_INPUT,
	      "no ceiling: TS_ERR_INPUT");
	CHECK(access(p, F_OK) != 0, "no ceiling: no file");
}

static void profile_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result r;
	if (demo_run(st, &rt, &t, &sim, &r, &e)) {
		CHECK(0, "demo run: %s", e.msg);
		goto done;
	}
	struct run_ctx c = {rt, t, &r};
	struct ts_plot_layout lay;
	char png[256];
	render_all("profile", render_profile, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX);
	CHECK(lay.nareas == 4, "profile: %zu panels, want 4", lay.nareas);
	/* the speed line runs 42 km across some 1100 px and up and down six
	 * times: well over a thousand exact pixels while accelerating or holding */
	colour_check(png, "accelerate", TS_PLOT_RGB_ACCEL, &lay.area[0], 1000);
	colour_check(png, "hold", TS_PLOT_RGB_HOLD, &lay.area[0], 1000);
	colour_check(png, "brake", TS_PLOT_RGB_BRAKE, &lay.area[0], 300);
	/* the demo run never coasts: only the legend's swatch */
	colour_check(png, "coast (legend)", TS_PLOT_RGB_COAST, &lay.area[0], 20);
	/* thin lines between pixel rows: fewer exact pixels */
	colour_check(png, "ceiling", TS_PLOT_RGB_CEILING, &lay.area[0], 100);
	colour_check(png, "energy", TS_PLOT_RGB_ENERGY, &lay.area[3], 1000);

	/* no recorded course: refused */
	struct ts_sim_result bare = r;
	bare.ntrace = 0;
	char p[256];
	path_in(p, sizeof p, "norecord.svg");
	ts_err_init(&e);
	CHECK(ts_plot_profile(p, rt, t, &bare, NULL, NULL, &e) == TS_ERR_INPUT, "no trace: TS_ERR_INPUT");
	CHECK(access(p, F_OK) != 0, "no trace: no file");
	ceiling_checks(rt, t, &r);
done:
	demo_free(rt, t, sim, &r);
}

/* --- the run profile with bands (run --dynamics --plot) --- */

struct band_ctx {
	struct run_ctx run;
	const struct ts_plot_band *b;
	size_t n;
};

static enum ts_status render_bands(const char *path, const void *ctx, struct ts_plot_layout *lay,
				   struct ts_err *e)
{
	const struct band_ctx *c = ctx;
	return ts_plot_profile_bands(path, c->run.rt, c->run.t, c->run.r, c->b, c->n, lay, NULL, e);
}

/* A band of colour @c over white: 255 - alpha (255 - c) per channel. */
static unsigned over_white(unsigned c)
{
	unsigned out = 0;
	for (int sh = 16; sh >= 0; sh -= 8) {
		double ch = (double)((c >> sh) & 255);
		out |= (unsigned)lround(255 - TS_PLOT_BAND_ALPHA * (255 - ch)) << sh;
	}
	return out;
}

static int near_colour(uint32_t px, unsigned want)
{
	for (int sh = 16; sh >= 0; sh -= 8) {
		int d = (int)((px >> sh) & 255) - (int)((want >> sh) & 255);
		if (d > 2 || d < -2)
			return 0;
	}
	return 1;
}

/* Pixels near colour @want in column @x from row @y0 to @y1 (@x < 0: the
 * whole picture outside area @a). */
static long column_count(const char *png, unsigned want, int x, int y0, int y1,
			 const struct ts_plot_area *a)
{
	cairo_surface_t *s = cairo_image_surface_create_from_png(png);
	if (cairo_surface_status(s)) {
		cairo_surface_destroy(s);
		return -1;
	}
	int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s);
	const unsigned char *data = cairo_image_surface_get_data(s);
	long n = 0;
	for (int y = 0; y < h; y++) {
		const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
		for (int xx = 0; xx < w; xx++) {
			int inside = xx >= a->x0_px && xx < a->x1_px && y >= a->y0_px && y < a->y1_px;
			if (x >= 0 ? (xx != x || y < y0 || y >= y1) : inside)
				continue;
			n += near_colour(row[xx], want);
		}
	}
	cairo_surface_destroy(s);
	return n;
}

/* Data @x, @y of area @a in px, as the picture mapped them. */
static double area_x(const struct ts_plot_area *a, double x)
{
	return a->x0_px + (x - a->xmin) / (a->xmax - a->xmin) * (a->x1_px - a->x0_px);
}

static double area_y(const struct ts_plot_area *a, double y)
{
	double f = (y - a->ymin) / (a->ymax - a->ymin);
	return a->y_down ? a->y0_px + f * (a->y1_px - a->y0_px) : a->y1_px - f * (a->y1_px - a->y0_px);
}

/* Pixels of @png near colour @want (near_colour) in columns [@xa, @xb)
 * and rows [@ya, @yb), or with @out everywhere outside that box. */
static long near_in(const char *png, unsigned want, double xa, double xb, double ya, double yb,
		    int out)
{
	cairo_surface_t *s = cairo_image_surface_create_from_png(png);
	if (cairo_surface_status(s)) {
		cairo_surface_destroy(s);
		return -1;
	}
	int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s);
	const unsigned char *data = cairo_image_surface_get_data(s);
	long n = 0;
	for (int y = 0; y < h; y++) {
		const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
		for (int x = 0; x < w; x++) {
			int in = x >= xa && x < xb && y >= ya && y < yb;
			if (in != !out)
				continue;
			n += near_colour(row[x], want);
		}
	}
	cairo_surface_destroy(s);
	return n;
}

static void band_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result r;
	if (demo_run(st, &rt, &t, &sim, &r, &e)) {
		CHECK(0, "demo run: %s", e.msg);
		goto done;
	}
	/* two labels; the first twice, overlapping from 6 to 8 km */
	static const struct ts_plot_band b[] = {
		{2000, 8000, "ballast resonance"},
		{20000, 25000, "railpad resonance"},
		{6000, 12000, "ballast resonance"},
	};
	struct band_ctx c = {{rt, t, &r}, b, 3};
	struct ts_plot_layout lay;
	char png[256];
	render_all("bands", render_bands, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX);
	static const unsigned pal[TS_PLOT_MAX_BAND_LABELS] = TS_PLOT_RGB_BANDS;
	unsigned ca = over_white(pal[0]), cb = over_white(pal[1]);
	const struct ts_plot_area *a = &lay.area[0];
	double km = rt->length_m / 1000;
	/* below the two legend rows, down to the panel's foot */
	int y0 = (int)a->y0_px + 90, y1 = (int)a->y1_px;
#define COL(x_km) ((int)floor(a->x0_px + (x_km) / km * (a->x1_px - a->x0_px)))
	long in_a = column_count(png, ca, COL(4.0), y0, y1, a);
	long overlap = column_count(png, ca, COL(7.0), y0, y1, a);
	long in_b = column_count(png, cb, COL(22.0), y0, y1, a);
	long gap_a = column_count(png, ca, COL(15.0), y0, y1, a);
	long gap_b = column_count(png, cb, COL(15.0), y0, y1, a);
	/* the panel is some 290 px high there; curves and grid lines take a few */
	CHECK(in_a > 200, "band 1 at 4 km: %ld px of its shade", in_a);
	CHECK(overlap > 200, "overlapping stretches of one label: one shade (%ld px)", overlap);
	CHECK(in_b > 200, "band 2 at 22 km: %ld px of its shade", in_b);
	CHECK(gap_a == 0 && gap_b == 0, "no band at 15 km: %ld, %ld px", gap_a, gap_b);
	CHECK(column_count(png, ca, -1, 0, 0, a) == 0, "band 1's shade only in the speed panel");
	CHECK(column_count(png, cb, -1, 0, 0, a) == 0, "band 2's shade only in the speed panel");
	/* the legend: a swatch of each shade above the bands' rows, right of 15 km */
	long sw = 0;
	for (int x = COL(15.0); x < (int)a->x1_px; x++)
		sw += column_count(png, cb, x, (int)a->y0_px, y0, a);
	CHECK(sw > 100, "a legend swatch of band 2 (%ld px)", sw);
#undef COL
	/* the curves still drawn over the bands */
	colour_check(png, "accelerate over bands", TS_PLOT_RGB_ACCEL, &lay.area[0], 1000);
	/* without bands: ts_plot_profile's bytes */
	char p1[256], p2[256];
	path_in(p1, sizeof p1, "nobands.png");
	path_in(p2, sizeof p2, "plain.png");
	CHECK(ts_plot_profile_bands(p1, rt, t, &r, NULL, 0, NULL, NULL, &e) == TS_OK, "%s", e.msg);
	CHECK(ts_plot_profile(p2, rt, t, &r, NULL, NULL, &e) == TS_OK, "%s", e.msg);
	CHECK(same_bytes(p1, p2), "no bands: the plain profile's bytes");
	/* more labels than colours: refused, no file */
	struct ts_plot_band many[TS_PLOT_MAX_BAND_LABELS + 1];
	static const char *const names[] = {"a", "b", "c", "d", "e", "f", "g"};
	for (int k = 0; k <= TS_PLOT_MAX_BAND_LABELS; k++) {
		many[k].from_m = 1000.0 * k;
		many[k].to_m = 1000.0 * k + 500;
		many[k].label = names[k];
	}
	path_in(p1, sizeof p1, "many.png");
	ts_err_init(&e);
	CHECK(ts_plot_profile_bands(p1, rt, t, &r, many, TS_PLOT_MAX_BAND_LABELS + 1, NULL, NULL, &e) ==
		      TS_ERR_INPUT, "too many labels: TS_ERR_INPUT");
	CHECK(access(p1, F_OK) != 0, "too many labels: no file");
done:
	demo_free(rt, t, sim, &r);
}

/* --- the run profile with driver advice (run --advice --plot) --- */

struct advice_ctx {
	struct run_ctx run;
	const struct ts_advice *a;
	size_t n;
};

static enum ts_status render_advice(const char *path, const void *ctx, struct ts_plot_layout *lay,
				    struct ts_err *e)
{
	const struct advice_ctx *c = ctx;
	return ts_plot_profile_advice(path, c->run.rt, c->run.t, c->run.r, NULL, 0, c->a, c->n, lay,
				      NULL, e);
}

static long inside(const char *png, unsigned rgb, const struct ts_plot_area *a)
{
	struct count c;
	return read_png(png, rgb, a, &c) ? -1 : c.inside;
}

static void advice_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result r;
	if (demo_run(st, &rt, &t, &sim, &r, &e)) {
		CHECK(0, "demo run: %s", e.msg);
		goto done;
	}
	/* each action once, nothing from 20 to 30 km */
	static const struct ts_advice adv[] = {{0, 10000, TS_ACT_POWER, 0},
					       {10000, 14600, TS_ACT_HOLD, 25},
					       {14600, 20000, TS_ACT_COAST, 0},
					       {30000, 35000, TS_ACT_BRAKE, 20}};
	struct advice_ctx c = {{rt, t, &r}, adv, 4};
	struct ts_plot_layout lay;
	char png[256];
	render_all("advice", render_advice, &c, &lay, png, sizeof png);
	CHECK(lay.nareas == 5, "with advice: %zu areas, want 5", lay.nareas);
	struct ts_plot_layout four = lay;
	four.nareas = 4;
	size_check(png, &four, TS_PLOT_PROFILE_W_PX, TS_PLOT_PROFILE_H_PX);
	const struct ts_plot_area *s = &lay.area[4], *sp = &lay.area[0], *gr = &lay.area[1];
	/* the strip under the speed panel's ticks, above the gradients, as wide */
	CHECK(s->y0_px > sp->y1_px && s->y1_px < gr->y0_px && s->y1_px - s->y0_px >= 8 &&
		      s->x0_px == sp->x0_px && s->x1_px == sp->x1_px,
	      "the strip at %g to %g px between %g and %g", s->y0_px, s->y1_px, sp->y1_px, gr->y0_px);
	/* a stretch of d km of the 42 km over the strip's w px is d/42 w px wide,
	 * by the strip's height less its frame's two rows: power 10 km (261 px of
	 * 1096 by 8 rows: 2088), hold 4.6 km (960), coast 5.4 km (1127; a stop's
	 * dashed line at 14.6 km takes a few), brake 5 km (1044); within 2 % of
	 * each (an edge pixel antialiased either side) */
	double w = s->x1_px - s->x0_px, h = s->y1_px - s->y0_px - 2;
	static const struct {
		const char *what;
		unsigned rgb;
		double km;
	} want[] = {{"power", TS_PLOT_RGB_ADVICE_POWER, 10},
		    {"hold", TS_PLOT_RGB_ADVICE_HOLD, 4.6},
		    {"coast", TS_PLOT_RGB_ADVICE_COAST, 5.4},
		    {"brake", TS_PLOT_RGB_ADVICE_BRAKE, 5}};
	double km = rt->length_m / 1000;
	for (size_t k = 0; k < 4; k++) {
		long n = inside(png, want[k].rgb, s);
		double area = want[k].km / km * w * h;
		CHECK(n >= 0.98 * area && n <= 1.02 * area, "%s: %ld px in the strip, want %.0f",
		      want[k].what, n, area);
	}
#define COL(x_km) ((int)floor(s->x0_px + (x_km) / km * w))
	/* no advice from 20 to 30 km: none of the four at 25 km; above and
	 * below the strip, down to the gradients, none at 5 km (power) */
	for (size_t k = 0; k < 4; k++)
		CHECK(column_count(png, want[k].rgb, COL(25.0), (int)s->y0_px, (int)s->y1_px, s) == 0,
		      "%s at 25 km, where there is no advice", want[k].what);
	CHECK(column_count(png, TS_PLOT_RGB_ADVICE_POWER, COL(5.0), (int)sp->y1_px + 1,
			   (int)s->y0_px, s) == 0 &&
		      column_count(png, TS_PLOT_RGB_ADVICE_POWER, COL(5.0), (int)s->y1_px + 1,
				   (int)gr->y0_px, s) == 0,
	      "the strip's colour stays in the strip");
#undef COL
	/* the legend row: the demo run never coasts, so the speed panel's coast
	 * colour is the regimes' swatch and, with advice, a 26 x 12 px box */
	char plain[256];
	path_in(plain, sizeof plain, "advice_none.png");
	CHECK(ts_plot_profile_advice(plain, rt, t, &r, NULL, 0, NULL, 0, NULL, NULL, &e) == TS_OK,
	      "%s", e.msg);
	long with = inside(png, TS_PLOT_RGB_COAST, sp), without = inside(plain, TS_PLOT_RGB_COAST, sp);
	CHECK(with >= without + 250, "the advice legend's coast box: %ld px, %ld without", with,
	      without);
	/* without advice: ts_plot_profile's bytes */
	char p2[256];
	path_in(p2, sizeof p2, "advice_plain.png");
	CHECK(ts_plot_profile(p2, rt, t, &r, NULL, NULL, &e) == TS_OK, "%s", e.msg);
	CHECK(same_bytes(plain, p2), "no advice: the plain profile's bytes");
	/* stretches backwards or of no action: refused, no file */
	struct ts_advice bad[2] = {{5000, 4000, TS_ACT_POWER, 0}, {0, 1000, (enum ts_action)7, 0}};
	for (int k = 0; k < 2; k++) {
		char p[256];
		path_in(p, sizeof p, k ? "advice_bad_action.svg" : "advice_backwards.svg");
		ts_err_init(&e);
		CHECK(ts_plot_profile_advice(p, rt, t, &r, NULL, 0, &bad[k], 1, NULL, NULL, &e) ==
			      TS_ERR_INPUT, "bad advice %d: TS_ERR_INPUT", k);
		CHECK(access(p, F_OK) != 0, "bad advice %d: no file", k);
	}
done:
	demo_free(rt, t, sim, &r);
}

/* --- text in an SVG: cairo writes each glyph as a <symbol> outline used
 * where it stands, so a text is found as the run of <use>s whose outlines
 * and offsets are those of the same text drawn alone in the pictures' font */

struct glyph_use {
	const char *outline;   /* the symbol's body, in the document */
	size_t len;
	double x, y;
};

/* The glyph <use>s of @svg in order (at most @max), each with its outline. */
static size_t glyph_uses(const char *svg, struct glyph_use *out, size_t max)
{
	static const char use[] = "<use xlink:href=\"#glyph";
	size_t n = 0;
	for (const char *u = strstr(svg, use); u && n < max; u = strstr(u + 1, use)) {
		const char *id = u + strlen("<use xlink:href=\"#"), *q = strchr(id, '"');
		char needle[96];
		if (!q || q - id > 64)
			continue;
		snprintf(needle, sizeof needle, "<symbol overflow=\"visible\" id=\"%.*s\">",
			 (int)(q - id), id);
		const char *sym = strstr(svg, needle), *x = strstr(q, " x=\""), *y = strstr(q, " y=\"");
		const char *close = strchr(q, '>');
		if (!sym || !x || !y || !close || x > close || y > close)
			continue;
		const char *body = sym + strlen(needle), *body_end = strstr(body, "</symbol>");
		if (!body_end)
			continue;
		out[n].outline = body;
		out[n].len = (size_t)(body_end - body);
		out[n].x = strtod(x + 4, NULL);
		out[n].y = strtod(y + 4, NULL);
		n++;
	}
	return n;
}

static cairo_status_t to_sink(void *closure, const unsigned char *data, unsigned int len)
{
	FILE *f = closure;
	return fwrite(data, 1, len, f) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

enum { MAX_USES = 4096 };

/* SVG file @path holds @text drawn in the pictures' font at @size_px
 * (ts_pk_font, regular): -1 when a file cannot be read. */
static int svg_has_text(const char *path, const char *text, double size_px)
{
	char *ref = NULL;
	size_t rlen = 0, n;
	FILE *f = open_memstream(&ref, &rlen);
	if (!f)
		return -1;
	cairo_surface_t *s = cairo_svg_surface_create_for_stream(to_sink, f, 400, 100);
	cairo_t *cr = cairo_create(s);
	ts_pk_font(cr, size_px, 0);
	cairo_move_to(cr, 10, 50);
	cairo_show_text(cr, text);
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	fclose(f);
	char *doc = slurp(path, &n);
	static struct glyph_use want[MAX_USES], got[MAX_USES];
	size_t nw = ref ? glyph_uses(ref, want, MAX_USES) : 0;
	size_t ng = doc ? glyph_uses(doc, got, MAX_USES) : 0;
	int found = doc && ref ? 0 : -1;
	for (size_t i = 0; found == 0 && nw > 0 && i + nw <= ng; i++) {
		size_t j = 0;
		for (; j < nw; j++) {
			const struct glyph_use *g = &got[i + j], *w = &want[j];
			if (g->len != w->len || memcmp(g->outline, w->outline, g->len) ||
			    fabs((g->x - got[i].x) - (w->x - want[0].x)) > 0.01 ||
			    fabs((g->y - got[i].y) - (w->y - want[0].y)) > 0.01)
				break;
		}
		found = j == nw;
	}
	free(ref);
	free(doc);
	return found;
}

static void svg_text_checks(const char *svg, const char *text, int want)
{
	int has = svg_has_text(svg, text, PK_FONT_LABEL_PX);
	CHECK(has == want, "%s %s the text '%s'", svg, want ? "holds" : "does not hold", text);
}

struct tt_ctx {
	const struct ts_timetable *tt;
	const struct ts_route *rt;
	const struct ts_train *t;
	const struct ts_tt_check *chk;
};

static enum ts_status render_tt(const char *path, const void *ctx, struct ts_plot_layout *lay,
				struct ts_err *e)
{
	const struct tt_ctx *c = ctx;
	return ts_plot_timetable(path, c->tt, c->rt, c->t, c->chk, lay, NULL, e);
}

/* A timetable of @file for the train of @st over the route it runs
 * (ts_timetable_route: its stops served, the others between passed),
 * checked with @eco, the courses recorded unless @norecord, with
 * @blocking the driven run's blocking times; 0 when all went well. */
struct tt_case {
	struct ts_timetable *tt;
	struct ts_route *rt;
	struct ts_train *t;
	struct ts_sim *sim;
	struct ts_tt_check chk;
};

static int tt_case_open(struct tt_case *k, struct ts_stock *st, const char *file, int eco,
			int norecord, int blocking)
{
	struct ts_err e;
	ts_err_init(&e);
	memset(k, 0, sizeof *k);
	struct ts_tt_check_opts o = TS_TT_CHECK_OPTS_INIT;
	o.eco = eco;
	o.record = !norecord;
	o.record_fastest = !norecord && eco;
	o.blocking = blocking;
	struct ts_route *whole = NULL;
	if (ts_timetable_load(file, &k->tt, &e) || ts_route_load(k->tt->route, &whole, &e) ||
	    ts_timetable_route(k->tt, whole, 0, &k->rt, &e) ||
	    ts_train_build(st, k->tt->train, &k->t, &e) ||
	    ts_sim_new(k->rt, k->t, &o.sim, &k->sim, &e) ||
	    ts_timetable_check(k->sim, k->tt, k->rt, k->t, &o, &k->chk, &e)) {
		CHECK(0, "%s: %s", file, e.msg);
		ts_route_free(whole);
		return -1;
	}
	ts_route_free(whole);
	return 0;
}

static void tt_case_close(struct tt_case *k)
{
	ts_timetable_check_release(&k->chk);
	ts_sim_free(k->sim);
	ts_train_free(k->t);
	ts_route_free(k->rt);
	ts_timetable_free(k->tt);
}

/* The delay strip is the layout's second area, under the graph and as wide. */
static void strip_checks(const char *what, const struct ts_plot_layout *lay)
{
	CHECK(lay->nareas == 2, "%s: %zu areas, want the graph and the delay strip", what,
	      lay->nareas);
	const struct ts_plot_area *g = &lay->area[0], *s = &lay->area[1];
	CHECK(s->x0_px == g->x0_px && s->x1_px == g->x1_px && s->y0_px > g->y1_px,
	      "%s: the delay strip under the graph on its time axis", what);
}

/* Pixels of colour @rgb in @png outside areas @a and @b. */
static long outside_both(const char *png, unsigned rgb, const struct ts_plot_area *a,
			 const struct ts_plot_area *b)
{
	struct count ca, cb;
	if (read_png(png, rgb, a, &ca) || read_png(png, rgb, b, &cb))
		return -1;
	/* all = inside a + outside a = inside b + outside b; the areas do not overlap */
	return ca.outside - cb.inside;
}

/* The regional service on time: the minimum-time and eco runs, no mark of
 * delay, and the strip says so. */
static void timetable_on_time_checks(struct ts_stock *st)
{
	struct tt_case k;
	if (tt_case_open(&k, st, "timetables/regional_demo.yaml", 1, 0, 0))
		goto done;
	/* every section has slack (48.2, 26.2 and 46.4 s, the README's table):
	 * the eco run arrives on time everywhere */
	for (size_t i = 0; i < k.chk.nsections; i++)
		CHECK(k.chk.sections[i].scheduled_s > k.chk.sections[i].eco.minimum_s &&
			      k.chk.sections[i].late_s < 0.05,
		      "regional section %zu feasible and on time", i);
	struct tt_ctx c = {k.tt, k.rt, k.t, &k.chk};
	struct ts_plot_layout lay;
	char png[256], svg[256];
	render_all("timetable", render_tt, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX);
	strip_checks("on time", &lay);
	/* each run crosses the 596 px high graph diagonally: a few thousand px */
	colour_check(png, "minimum-time run", TS_PLOT_RGB_MINIMUM, &lay.area[0], 500);
	colour_check(png, "eco run", TS_PLOT_RGB_ECO, &lay.area[0], 500);
	/* thin and dashed, with circles at the times */
	colour_check(png, "schedule", TS_PLOT_RGB_SCHEDULE, &lay.area[0], 100);
	struct count n;
	CHECK(read_png(png, TS_PLOT_RGB_INFEASIBLE, &lay.area[0], &n) == 0 &&
		      n.inside + n.outside == 0, "on time: no infeasible colour");
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[0], &n) == 0 && n.inside + n.outside == 0,
	      "on time: no late colour");
	/* without blocking times no stairs: neither their shade nor their ticks */
	CHECK(k.chk.blocking.nblocks == 0 &&
		      near_in(png, over_white(TS_PLOT_RGB_BLOCKING), 0, 0, 0, 0, 1) == 0,
	      "no blocking: no stairs' shade");
	CHECK(read_png(png, TS_PLOT_RGB_BLOCKING, &lay.area[0], &n) == 0 &&
		      n.inside + n.outside == 0, "no blocking: no signal ticks");
	path_in(svg, sizeof svg, "timetable.svg");
	svg_text_checks(svg, "on time at every stop", 1);
	svg_text_checks(svg, "late arrival (s late)", 0);
	svg_text_checks(svg, "infeasible section (s lacking)", 0);
done:
	tt_case_close(&k);
}

/* A knock-on delay: the regional service over the same route with its first
 * section scheduled 450 s (the DB 425 needs 461.8 s there, README) and the
 * second 490 s (483.8 s needed: 6.2 s slack), 30 s to dwell at Bravo (also
 * the least a late train dwells there: the route's 60 s, at most the
 * scheduled dwell); the third 540 s (448.6 s needed: 91.4 s slack). */
static const char knock_yaml[] =
	"name: Knock-on delay\n"
	"train: db_425\n"
	"route: %s\n"
	"stops:\n"
	"  - {name: Alpha, depart: \"08:00:00\"}\n"
	"  - {name: Bravo, arrive: \"08:07:30\", depart: \"08:08:00\"}\n"
	"  - {name: Charlie, arrive: \"08:16:10\", depart: \"08:17:00\"}\n"
	"  - {name: Delta, arrive: \"08:26:00\"}\n";

static void timetable_late_checks(struct ts_stock *st)
{
	char route[4096], file[256];
	if (!realpath("routes/demo.yaml", route)) {
		CHECK(0, "routes/demo.yaml: %s", strerror(errno));
		return;
	}
	path_in(file, sizeof file, "knock.yaml");
	FILE *f = fopen(file, "w");
	CHECK(f != NULL, "write %s", file);
	if (!f)
		return;
	fprintf(f, knock_yaml, route);
	fclose(f);
	struct tt_case k;
	if (tt_case_open(&k, st, file, 0, 0, 0))
		goto done;
	const struct ts_tt_section *sc = k.chk.sections;
	CHECK(k.chk.nsections == 3, "knock-on: %zu sections, want 3", k.chk.nsections);
	if (k.chk.nsections != 3)
		goto done;
	/* section 0 lacks d0 = T0 - 450 s and arrives d0 late; the train then
	 * leaves Bravo d0 late (arrival 08:07:30 + d0, 30 s dwell: 08:08:00 +
	 * d0) and section 1 with 490 - T1 of slack arrives
	 * d1 = d0 - (490 - T1) late, a knock-on delay; section 2 on time */
	double d0 = sc[0].eco.minimum_s - 450, d1 = d0 - (490 - sc[1].eco.minimum_s);
	CHECK(sc[0].scheduled_s < sc[0].eco.minimum_s, "knock-on: section 0 infeasible");
	CHECK(sc[1].scheduled_s >= sc[1].eco.minimum_s, "knock-on: section 1 feasible");
	CHECK_NEAR(sc[0].late_s, d0, 1e-6, 0, "knock-on: section 0 late by what it lacks");
	CHECK_NEAR(sc[1].late_s, d1, 1e-6, 0, "knock-on: section 1 late, carried in");
	CHECK(d1 >= 0.05 && sc[2].late_s < 0.05, "knock-on: late at Charlie, on time at Delta");
	struct tt_ctx c = {k.tt, k.rt, k.t, &k.chk};
	struct ts_plot_layout lay;
	char png[256], svg[256], text[64];
	render_all("knock", render_tt, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX);
	strip_checks("knock-on", &lay);
	/* without eco: the minimum-time run alone, no eco colour */
	struct count n;
	CHECK(read_png(png, TS_PLOT_RGB_ECO, &lay.area[0], &n) == 0 && n.inside + n.outside == 0,
	      "no eco run, no eco colour");
	colour_check(png, "minimum-time run alone", TS_PLOT_RGB_MINIMUM, &lay.area[0], 500);
	/* the infeasible section's scheduled line: 14.6 km of the 42 km down
	 * the 596 px graph, about 200 px, dashed 2.6 px wide, and its legend */
	colour_check(png, "infeasible section", TS_PLOT_RGB_INFEASIBLE, &lay.area[0], 150);
	/* the delay bars: two of 10 px (9 whole columns), the smaller d1 =
	 * 5.6 s high in a strip of 110 px from a tenth of its top below zero
	 * to its top, at most twice d0 = 11.8 s (a round step up): at least
	 * 110 x 5.6 / (1.1 x 23.6) = 23 px, so 2 x 9 x 23 = 414 px */
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[1], &n) == 0 && n.inside >= 414,
	      "the delay bars: %ld px in the strip, want at least 414", n.inside);
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[0], &n) == 0 && n.inside >= 20,
	      "the late arrivals marked in the graph: %ld px, want at least 20", n.inside);
	CHECK(outside_both(png, TS_PLOT_RGB_LATE, &lay.area[0], &lay.area[1]) == 0,
	      "the late colour only in the graph and the strip");
	path_in(svg, sizeof svg, "knock.svg");
	snprintf(text, sizeof text, "-%.1f s", sc[0].eco.minimum_s - sc[0].scheduled_s);
	svg_text_checks(svg, text, 1);
	for (int i = 0; i < 2; i++) {
		snprintf(text, sizeof text, "+%.1f s late", sc[i].late_s);
		svg_text_checks(svg, text, 1);
	}
	svg_text_checks(svg, "infeasible section (s lacking)", 1);
	svg_text_checks(svg, "late arrival (s late)", 1);
	svg_text_checks(svg, "on time at every stop", 0);
	/* the feasible sections lack nothing */
	snprintf(text, sizeof text, "-%.1f s", sc[1].eco.minimum_s - sc[1].scheduled_s);
	svg_text_checks(svg, text, 0);

	/* a check not of this timetable, and one without its courses: refused, no file */
	char p[256];
	struct ts_err e;
	struct ts_tt_check none;
	memset(&none, 0, sizeof none);
	path_in(p, sizeof p, "knock_bad.svg");
	ts_err_init(&e);
	CHECK(ts_plot_timetable(p, k.tt, k.rt, k.t, &none, NULL, NULL, &e) == TS_ERR_INPUT,
	      "an empty check: TS_ERR_INPUT");
	CHECK(access(p, F_OK) != 0, "an empty check: no file");
	tt_case_close(&k);
	if (tt_case_open(&k, st, file, 0, 1, 0))
		goto done;
	ts_err_init(&e);
	CHECK(ts_plot_timetable(p, k.tt, k.rt, k.t, &k.chk, NULL, NULL, &e) == TS_ERR_INPUT,
	      "a check without its courses: TS_ERR_INPUT");
	CHECK(strstr(e.msg, "has no driving course") != NULL, "no courses: message '%s'", e.msg);
	CHECK(access(p, F_OK) != 0, "a check without its courses: no file");
done:
	tt_case_close(&k);
}

/* Rows of @png inside area @a with at least @min pixels of exactly @rgb. */
static int rows_of(const char *png, unsigned rgb, const struct ts_plot_area *a, long min)
{
	cairo_surface_t *s = cairo_image_surface_create_from_png(png);
	if (cairo_surface_status(s)) {
		cairo_surface_destroy(s);
		return -1;
	}
	int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
	int stride = cairo_image_surface_get_stride(s), nrows = 0;
	const unsigned char *data = cairo_image_surface_get_data(s);
	for (int y = (int)a->y0_px; y < (int)a->y1_px && y < h; y++) {
		const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
		long n = 0;
		for (int x = (int)a->x0_px; x < (int)a->x1_px && x < w; x++)
			n += (row[x] & 0xffffffu) == rgb;
		nrows += n >= min;
	}
	cairo_surface_destroy(s);
	return nrows;
}

/* Passing Bravo (14.6 km) between Alpha and Charlie on the demo line at
 * 08:07:30, 450 s after leaving Alpha: the DB 425 can pass it 446.4 s
 * after leaving (the minimum-time run; the golden case
 * timetable_pass_too_early), so the passing time is possible; Alpha to
 * Charlie in 930 s, then Delta. */
static const char pass_yaml[] =
	"name: Passing Bravo\n"
	"train: db_425\n"
	"route: %s\n"
	"stops:\n"
	"  - {name: Alpha, depart: \"08:00:00\"}\n"
	"  - {name: Bravo, pass: \"08:07:30\"}\n"
	"  - {name: Charlie, arrive: \"08:15:30\", depart: \"08:16:30\"}\n"
	"  - {name: Delta, arrive: \"08:24:00\"}\n";

static void timetable_pass_checks(struct ts_stock *st)
{
	char route[4096], file[256];
	if (!realpath("routes/demo.yaml", route)) {
		CHECK(0, "routes/demo.yaml: %s", strerror(errno));
		return;
	}
	path_in(file, sizeof file, "pass.yaml");
	FILE *f = fopen(file, "w");
	CHECK(f != NULL, "write %s", file);
	if (!f)
		return;
	fprintf(f, pass_yaml, route);
	fclose(f);
	struct tt_case k;
	/* without eco the driven run is the minimum-time run: it passes Bravo
	 * at the earliest time, before the passing time, so on time */
	if (tt_case_open(&k, st, file, 0, 0, 0))
		goto done;
	CHECK(k.rt->npasses == 1 && k.chk.npasses == 1, "pass: %zu passes in the route, %zu checked, "
	      "want Bravo", k.rt->npasses, k.chk.npasses);
	if (k.chk.npasses != 1)
		goto done;
	const struct ts_tt_pass_check *p = &k.chk.passes[0];
	/* 08:07:30 = 8 x 3600 + 7 x 60 + 30 = 29250 s; Bravo at 14.6 km */
	CHECK(p->scheduled_s == 29250 && p->position_m == 14600 && p->late_s == 0,
	      "pass: Bravo at %.1f m, scheduled %.1f s, late %.1f s", p->position_m, p->scheduled_s,
	      p->late_s);
	struct tt_ctx c = {k.tt, k.rt, k.t, &k.chk};
	struct ts_plot_layout lay;
	char png[256], svg[256];
	render_all("pass", render_tt, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX);
	strip_checks("pass", &lay);
	/* the passed stop's line: dotted 2 px on, 3 off across the graph (958
	 * px: 2/5 x 958 = 383 px), less what the runs and the schedule cross;
	 * one row of it (the lines of the stops served are another grey) */
	CHECK(rows_of(png, PK_RGB_PASS, &lay.area[0], 300) == 1,
	      "pass: one dotted line for Bravo, %d rows", rows_of(png, PK_RGB_PASS, &lay.area[0], 300));
	struct count n;
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[0], &n) == 0 && n.inside + n.outside == 0,
	      "pass on time: no late colour");
	path_in(svg, sizeof svg, "pass.svg");
	CHECK(svg_has_text(svg, "Bravo (pass)", PK_FONT_NOTE_PX) == 1, "pass: its name labelled");
	CHECK(svg_has_text(svg, "14.6 km", PK_FONT_NOTE_PX) == 1, "pass: its chainage labelled");
	/* no other time of the timetable is 08:07:30 */
	CHECK(svg_has_text(svg, "08:07:30", PK_FONT_NOTE_PX) == 1, "pass: its passing time labelled");
	svg_text_checks(svg, "passing time", 1);
	svg_text_checks(svg, "late pass (s late)", 0);
	svg_text_checks(svg, "on time at every stop", 1);
	/* with eco the driven run spends the section's slack (930 s scheduled,
	 * the minimum less: 11.9 s, `trainsim timetable`) slower from the
	 * start, and passes Bravo after 08:07:30 while arriving on time */
	tt_case_close(&k);
	if (tt_case_open(&k, st, file, 1, 0, 0))
		goto done;
	p = &k.chk.passes[0];
	CHECK(p->late_s >= 0.05 && k.chk.sections[0].late_s < 0.05 && k.chk.sections[1].late_s < 0.05,
	      "eco: Bravo passed %.2f s late, Charlie and Delta on time", p->late_s);
	c = (struct tt_ctx){k.tt, k.rt, k.t, &k.chk};
	render_all("pass_late", render_tt, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX);
	/* the one late bar: 10 px wide (9 whole columns), late_s of a strip
	 * from a tenth of its top below zero to its top, at most twice late_s
	 * (a round step up): at least 110 x 1 / (1.1 x 2) = 50 px high */
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[1], &n) == 0 && n.inside >= 9 * 50,
	      "late pass: its delay bar, %ld px in the strip, want at least 450", n.inside);
	CHECK(read_png(png, TS_PLOT_RGB_LATE, &lay.area[0], &n) == 0 && n.inside >= 20,
	      "late pass: marked in the graph, %ld px, want at least 20", n.inside);
	path_in(svg, sizeof svg, "pass_late.svg");
	char text[64];
	snprintf(text, sizeof text, "+%.1f s late", p->late_s);
	svg_text_checks(svg, text, 1);
	svg_text_checks(svg, "late pass (s late)", 1);
	svg_text_checks(svg, "late arrival (s late)", 0);
	svg_text_checks(svg, "on time at every stop", 0);
	CHECK(svg_has_text(svg, "Bravo (pass)", PK_FONT_NOTE_PX) == 1, "late pass: its name labelled");
done:
	tt_case_close(&k);
}

/* --- the blocking-time stairs (timetable --blocking --plot) --- */

/* The regional service to Charlie only: the block from Charlie entry
 * (27.4 km) to Charlie exit (28.0 km) is entered but never cleared, as
 * the head stops at 27.9 km, short of the exit signal. */
static const char to_charlie_yaml[] =
	"name: To Charlie\n"
	"train: db_425\n"
	"route: %s\n"
	"stops:\n"
	"  - {name: Alpha, depart: \"08:00:00\"}\n"
	"  - {name: Bravo, arrive: \"08:08:30\", depart: \"08:09:30\"}\n"
	"  - {name: Charlie, arrive: \"08:18:00\"}\n";

/* The stairs' shade: TS_PLOT_RGB_BLOCKING at TS_PLOT_BAND_ALPHA over the
 * graph's white; an inset of 2 px keeps the hairline outlines out of a
 * box counted. */
#define STAIRS_INSET_PX 2

static void timetable_blocking_checks(struct ts_stock *st)
{
	const unsigned shade = over_white(TS_PLOT_RGB_BLOCKING);
	struct tt_case k;
	if (tt_case_open(&k, st, "timetables/regional_demo.yaml", 0, 0, 1))
		goto done;
	const struct ts_blocking *b = &k.chk.blocking;
	/* routes/demo.yaml: 19 main signals up, Alpha exit at 0.1 km to Delta
	 * entry at 41.5 km, all between Alpha (0 km) and Delta (42 km): 18
	 * block sections; the last cleared when the head reaches 41.5 km +
	 * overlap 50 m + the DB 425's 67.5 m = 41.6175 km, short of Delta */
	CHECK(b->nblocks == 18, "stairs: %zu blocks, want 18", b->nblocks);
	if (b->nblocks != 18)
		goto done;
	for (size_t i = 0; i < b->nblocks; i++)
		CHECK(b->blocks[i].cleared, "stairs: block %zu cleared", i);
	const struct ts_block *first = &b->blocks[0], *last = &b->blocks[b->nblocks - 1];
	CHECK(first->from_m == 100 && first->to_m == 2500 && last->from_m == 38800 &&
		      last->to_m == 41500, "stairs: the first block 0.1 - 2.5 km, the last "
	      "38.8 - 41.5 km");
	/* Alpha exit has no distant signal: its sight point 0.1 km - 150 m
	 * lies behind the train at rest, so the approach begins at the
	 * departure, 08:00:00 = 28800 s, and the block 6 s (setup) + 9 s
	 * (reaction) before it (the route's blocking defaults) */
	CHECK_NEAR(first->start_s, 28800 - 6 - 9, 1e-6, 0, "stairs: the first block's start");
	struct tt_ctx c = {k.tt, k.rt, k.t, &k.chk};
	struct ts_plot_layout lay;
	char png[256], svg[256];
	render_all("stairs", render_tt, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TIMETABLE_W_PX, TS_PLOT_TIMETABLE_H_PX);
	strip_checks("stairs", &lay);
	const struct ts_plot_area *g = &lay.area[0];
	CHECK(g->xmin <= first->start_s && g->xmax >= last->end_s,
	      "stairs: the time axis %.1f - %.1f s holds the stairs %.1f - %.1f s", g->xmin,
	      g->xmax, first->start_s, last->end_s);
	/* the first box, its outline left out: its blocking time (138.8 s,
	 * the text table) of the axis's some 1600 s across 958 px, 2.4 km of
	 * 42 km down 596 px: about 80 x 34 px, 72 x 28 px inside.  The
	 * departure's time on its white box (some 60 x 14 px), its circle, the
	 * run and the schedule cross it: they cover less than three quarters */
	double xa = area_x(g, first->start_s) + STAIRS_INSET_PX;
	double xb = area_x(g, first->end_s) - STAIRS_INSET_PX;
	double ya = area_y(g, first->from_m) + STAIRS_INSET_PX;
	double yb = area_y(g, first->to_m) - STAIRS_INSET_PX;
	double box = (xb - xa) * (yb - ya);
	long in = near_in(png, shade, xa, xb, ya, yb, 0);
	CHECK(box > 1000 && in >= box / 4, "stairs: %ld px of the shade in the first box of %.0f px",
	      in, box);
	/* beyond the last block's end, at its position, to the graph's right
	 * edge: no block there */
	long beyond = near_in(png, shade, area_x(g, last->end_s) + STAIRS_INSET_PX, g->x1_px,
			      area_y(g, last->from_m) + STAIRS_INSET_PX,
			      area_y(g, last->to_m) - STAIRS_INSET_PX, 0);
	CHECK(beyond == 0, "stairs: %ld px of the shade after the last block ends", beyond);
	/* and none before the first block starts at its position */
	long before = near_in(png, shade, g->x0_px, area_x(g, first->start_s) - STAIRS_INSET_PX, ya,
			      yb, 0);
	CHECK(before == 0, "stairs: %ld px of the shade before the first block starts", before);
	/* the shade only in the graph */
	long out = near_in(png, shade, g->x0_px, g->x1_px, g->y0_px, g->y1_px, 1);
	CHECK(out == 0, "stairs: %ld px of the shade outside the graph", out);
	/* the runs still drawn over the stairs */
	colour_check(png, "minimum-time run over the stairs", TS_PLOT_RGB_MINIMUM, g, 500);
	path_in(svg, sizeof svg, "stairs.svg");
	svg_text_checks(svg, "blocking time (block sections)", 1);
	svg_text_checks(svg, "block not cleared (no end)", 0);
	tt_case_close(&k);

	/* a block not cleared: open to the graph's right edge */
	char route[4096], file[256];
	if (!realpath("routes/demo.yaml", route)) {
		CHECK(0, "routes/demo.yaml: %s", strerror(errno));
		return;
	}
	path_in(file, sizeof file, "to_charlie.yaml");
	FILE *f = fopen(file, "w");
	CHECK(f != NULL, "write %s", file);
	if (!f)
		return;
	fprintf(f, to_charlie_yaml, route);
	fclose(f);
	if (tt_case_open(&k, st, file, 0, 0, 1))
		goto done;
	b = &k.chk.blocking;
	/* the 13 blocks from Alpha exit to Charlie exit (signals 0.1 ... 28.0
	 * km), the last not cleared */
	CHECK(b->nblocks == 13, "to Charlie: %zu blocks, want 13", b->nblocks);
	if (b->nblocks != 13)
		goto done;
	last = &b->blocks[12];
	CHECK(!last->cleared && b->blocks[11].cleared && last->from_m == 27400 && last->to_m == 28000,
	      "to Charlie: 27.4 - 28.0 km not cleared, the one before cleared");
	c = (struct tt_ctx){k.tt, k.rt, k.t, &k.chk};
	render_all("stairs_open", render_tt, &c, &lay, png, sizeof png);
	g = &lay.area[0];
	/* 0.6 km of some 29 km down 596 px: 12 px high, 8 px inside; the last
	 * 8 columns before the right edge (the arrival's circle at 08:18:00
	 * lies some 30 px left of it) */
	long open = near_in(png, shade, g->x1_px - 10, g->x1_px - STAIRS_INSET_PX,
			    area_y(g, last->from_m) + STAIRS_INSET_PX,
			    area_y(g, last->to_m) - STAIRS_INSET_PX, 0);
	CHECK(open >= 8 * 4, "to Charlie: the open block reaches the right edge (%ld px)", open);
	path_in(svg, sizeof svg, "stairs_open.svg");
	svg_text_checks(svg, "blocking time (block sections)", 1);
	svg_text_checks(svg, "block not cleared (no end)", 1);
done:
	tt_case_close(&k);
}

struct effort_ctx {
	const struct ts_train *t;
	const double *g;
	size_t ng;
};

static enum ts_status render_effort(const char *path, const void *ctx, struct ts_plot_layout *lay,
				    struct ts_err *e)
{
	const struct effort_ctx *c = ctx;
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	return ts_plot_effort(path, c->t, &o, 0, c->t->max_speed_mps, c->g, c->ng, lay, NULL, e);
}

static void effort_checks(struct ts_stock *st)
{
	struct ts_err e;
	ts_err_init(&e);
	struct ts_train *t = NULL;
	if (ts_train_build(st, "el18 + 10*wagon_4x18t", &t, &e)) {
		CHECK(0, "train: %s", e.msg);
		return;
	}
	static const double g[] = {0, 5, 10, 15, 20, 25};
	struct effort_ctx c = {t, g, 6};
	struct ts_plot_layout lay;
	char png[256];
	render_all("effort", render_effort, &c, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_EFFORT_W_PX, TS_PLOT_EFFORT_H_PX);
	/* the governing limit is dashed over it */
	colour_check(png, "available effort", TS_PLOT_RGB_AVAILABLE, &lay.area[0], 400);
	/* six resistance lines across the graph */
	colour_check(png, "resistance", TS_PLOT_RGB_RESISTANCE, &lay.area[0], 3000);

	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	char p[256];
	path_in(p, sizeof p, "empty_range.png");
	ts_err_init(&e);
	CHECK(ts_plot_effort(p, t, &o, 10, 10, g, 6, NULL, NULL, &e) == TS_ERR_INPUT,
	      "empty speed range: TS_ERR_INPUT");
	CHECK(access(p, F_OK) != 0, "empty speed range: no file");
	ts_train_free(t);
}

/* --- load and gradient tables --- */

static enum ts_status render_loadtable(const char *path, const void *ctx,
				       struct ts_plot_layout *lay, struct ts_err *e)
{
	return ts_plot_maxload_table(path, ctx, lay, NULL, e);
}

static enum ts_status render_gradetable(const char *path, const void *ctx,
					struct ts_plot_layout *lay, struct ts_err *e)
{
	return ts_plot_maxgrade_table(path, ctx, lay, NULL, e);
}

/* Pixels of exactly @rgb in columns [@xa, @xb) and rows [@ya, @yb). */
static long box_count(const char *png, unsigned rgb, double xa, double xb, double ya, double yb)
{
	struct ts_plot_area box = {.x0_px = xa, .y0_px = ya, .x1_px = xb, .y1_px = yb};
	struct count c;
	if (read_png(png, rgb, &box, &c))
		return -1;
	return c.inside;
}

/* The first row from @ya to @yb with a pixel of exactly @rgb in columns
 * [@xa, @xb]; -1 if none. */
static int first_row(const char *png, unsigned rgb, int xa, int xb, int ya, int yb)
{
	cairo_surface_t *s = cairo_image_surface_create_from_png(png);
	int found = -1;
	if (!cairo_surface_status(s)) {
		int stride = cairo_image_surface_get_stride(s);
		const unsigned char *data = cairo_image_surface_get_data(s);
		int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
		for (int y = ya < 0 ? 0 : ya; y < yb && y < h && found < 0; y++) {
			const uint32_t *row =
				(const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
			for (int x = xa < 0 ? 0 : xa; x <= xb && x < w; x++)
				if ((row[x] & 0xffffffu) == rgb)
					found = y;
		}
	}
	cairo_surface_destroy(s);
	return found;
}

static void loadtable_checks(struct ts_stock *st)
{
	/* A table made by hand, as a start criterion will give it: gradients in
	 * the order 10, 0, 20, 5, 15; at 40 km/h M = 2000 - 80 g t with the cells
	 * on 15 and 20 permille limited by the start; at 100 km/h
	 * M = 1500 - 70 g t, and on 20 permille no load. */
	static double g[5] = {10, 0, 20, 5, 15};
	static double v[2] = {40 / 3.6, 100 / 3.6};
	struct ts_maxload_cell cells[10];
	memset(cells, 0, sizeof cells);
	for (size_t i = 0; i < 5; i++)
		for (size_t j = 0; j < 2; j++) {
			struct ts_maxload_cell *c = &cells[i * 2 + j];
			c->gradient_permille = g[i];
			c->speed_mps = v[j];
			c->hauls = !(j == 1 && g[i] == 20);
			c->res.mass_kg = c->hauls ? 1000 * (j ? 1500 - 70 * g[i] : 2000 - 80 * g[i]) : 0;
			c->res.wagon_gross_kg = 72e3;
			c->res.wagons = (long)(c->res.mass_kg / 72e3);
			c->res.limited_by = j == 0 && g[i] >= 15 ? TS_BIND_START : TS_BIND_ADHESION;
		}
	char locos[] = "el18", wagon[] = "wagon_4x18t";
	struct ts_maxload_table t = {locos, wagon, INFINITY, 72e3, 5, 2, g, v, cells, 0, 1};
	struct ts_plot_layout lay;
	char png[256];
	render_all("loadtable", render_loadtable, &t, &lay, png, sizeof png);
	size_check(png, &lay, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX);
	CHECK(lay.nareas == 1, "load table: %zu panels, want 1", lay.nareas);
	static const unsigned pal[8] = TS_PLOT_RGB_TABLE;
	/* each curve crosses the graph: a few hundred exact pixels at least */
	colour_check(png, "40 km/h curve", pal[0], &lay.area[0], 300);
	colour_check(png, "100 km/h curve", pal[1], &lay.area[0], 300);
	colour_check(png, "start-limited stretch", TS_PLOT_RGB_START, &lay.area[0], 300);
	/* where: gradients -0.8 to 20.8 permille across (a margin of
	 * TS_PLOT_TABLE_MARGIN of the 20 permille either side), mass from 0 up */
	const struct ts_plot_area *a = &lay.area[0];
	double m = TS_PLOT_TABLE_MARGIN * 20;
#define GX(gp) (a->x0_px + ((gp) + m) / (20 + 2 * m) * (a->x1_px - a->x0_px))
	/* below the legend (four entries, some 100 px from the top) */
	double below = a->y0_px + 130;
	/* the stretch runs from half-way between 10 and 15 permille to 20 */
	long in = box_count(png, TS_PLOT_RGB_START, GX(12.5) + 3, GX(20) - 3, below, a->y1_px);
	long left = box_count(png, TS_PLOT_RGB_START, a->x0_px, GX(12.5) - 6, below, a->y1_px);
	CHECK(in > 300, "start-limited from 12.5 to 20 permille: %ld px", in);
	CHECK(left == 0, "nothing start-limited below 12.5 permille: %ld px", left);
	/* the 100 km/h curve at 15 permille (450 t) is not start-limited (the
	 * 40 km/h one there, at 800 t, is): around the top of its pixels in
	 * that column, no start colour */
	int y100 = first_row(png, pal[1], (int)GX(15) - 1, (int)GX(15) + 1, (int)below,
			     (int)a->y1_px);
	CHECK(y100 > 0, "the 100 km/h curve passes 15 permille");
	CHECK(y100 > 0 && box_count(png, TS_PLOT_RGB_START, GX(15) - 4, GX(15) + 4, y100 - 8,
				    y100 + 8) == 0,
	      "no start-limited mark on the 100 km/h curve (row %d)", y100);
	/* no load at 100 km/h on 20 permille: a cross in its colour just above the zero line */
	CHECK(box_count(png, pal[1], GX(20) - 7, GX(20) + 7, a->y1_px - 14, a->y1_px) > 10,
	      "a cross where there is no load");
	CHECK(box_count(png, pal[1], GX(17.5) - 2, GX(17.5) + 2, below, a->y1_px) == 0,
	      "the 100 km/h curve ends at 15 permille");
#undef GX

	/* a table from the library: no start-limited cell, no start colour */
	struct ts_err e;
	ts_err_init(&e);
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	struct ts_opt_opts oo = TS_OPT_OPTS_INIT;
	static const double gl[] = {0, 10, 20}, vl[] = {40 / 3.6, 140 / 3.6};
	struct ts_maxload_table lt;
	char p[256];
	path_in(p, sizeof p, "loadtable_lib.png");
	if (ts_opt_maxload_table(st, "el18", "wagon_4x18t", &o, gl, 3, vl, 2, INFINITY, &oo, &lt, &e) ||
	    ts_plot_maxload_table(p, &lt, &lay, NULL, &e)) {
		CHECK(0, "library load table: %s", e.msg);
	} else {
		struct count c;
		CHECK(read_png(p, TS_PLOT_RGB_START, &lay.area[0], &c) == 0 &&
			      c.inside + c.outside == 0, "no start-limited cell, no start colour");
		colour_check(p, "library table, 140 km/h", pal[1], &lay.area[0], 300);
	}
	ts_opt_maxload_table_release(&lt);

	/* too many speeds to draw, or none: refused, no file */
	double v17[17];
	for (int k = 0; k < 17; k++)
		v17[k] = (10.0 + k) / 3.6;
	struct ts_maxload_table many = t;
	many.speeds_mps = v17;
	many.nspeeds = 17;
	path_in(p, sizeof p, "loadtable_many.svg");
	ts_err_init(&e);
	CHECK(ts_plot_maxload_table(p, &many, NULL, NULL, &e) == TS_ERR_INPUT, "17 speeds: TS_ERR_INPUT");
	CHECK(strstr(e.msg, "17 speeds, at most 16 can be drawn") != NULL, "17 speeds: '%s'", e.msg);
	CHECK(access(p, F_OK) != 0, "17 speeds: no file");
	struct ts_maxload_table empty;
	memset(&empty, 0, sizeof empty);
	ts_err_init(&e);
	CHECK(ts_plot_maxload_table(p, &empty, NULL, NULL, &e) == TS_ERR_INPUT,
	      "empty table: TS_ERR_INPUT");
	CHECK(access(p, F_OK) != 0, "empty table: no file");

	/* the gradient table: one curve; a start-limited first cell made by hand */
	struct ts_train *tr = NULL;
	struct ts_maxgrade_table gt;
	memset(&gt, 0, sizeof gt);
	static const double vg[] = {100 / 3.6, 20 / 3.6, 60 / 3.6};
	if (ts_train_build(st, "el18 + 10*wagon_4x18t", &tr, &e) ||
	    ts_opt_maxgrade_table(tr, &o, vg, 3, INFINITY, &oo, &gt, &e)) {
		CHECK(0, "gradient table: %s", e.msg);
	} else {
		render_all("gradetable", render_gradetable, &gt, &lay, png, sizeof png);
		size_check(png, &lay, TS_PLOT_TABLE_W_PX, TS_PLOT_TABLE_H_PX);
		colour_check(png, "gradient curve", pal[0], &lay.area[0], 300);
		struct count c;
		CHECK(read_png(png, TS_PLOT_RGB_START, &lay.area[0], &c) == 0 &&
			      c.inside + c.outside == 0, "gradient table: no start colour");
		gt.cells[1].res.limited_by = TS_BIND_START;
		path_in(p, sizeof p, "gradetable_start.png");
		CHECK(ts_plot_maxgrade_table(p, &gt, &lay, NULL, &e) == TS_OK, "%s", e.msg);
		colour_check(p, "gradient table: start-limited", TS_PLOT_RGB_START, &lay.area[0], 100);
	}
	ts_opt_maxgrade_table_release(&gt);
	ts_train_free(tr);
}

/* --- names, formats and paths --- */

static void format_checks(void)
{
	static const struct {
		const char *name;
		enum ts_plot_format f;
	} cases[] = {
		{"a.svg", TS_PLOT_SVG},     {"out/A.PNG", TS_PLOT_PNG}, {"x.y.pdf", TS_PLOT_PDF},
		{"p.Svg", TS_PLOT_SVG},     {"x.jpg", TS_PLOT_UNKNOWN}, {"svg", TS_PLOT_UNKNOWN},
		{".svg", TS_PLOT_UNKNOWN},  {"d.svg/x", TS_PLOT_UNKNOWN}, {"x.", TS_PLOT_UNKNOWN},
		{"x.svgz", TS_PLOT_UNKNOWN}, {"", TS_PLOT_UNKNOWN},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		CHECK(ts_plot_format_of(cases[i].name) == cases[i].f, "format of '%s'", cases[i].name);
}

static void path_checks(struct ts_stock *st)
{
	struct ts_err e;
	struct ts_train *t = NULL;
	ts_err_init(&e);
	if (ts_train_build(st, "el18", &t, &e)) {
		CHECK(0, "train: %s", e.msg);
		return;
	}
	struct ts_phys_opts o = TS_PHYS_OPTS_INIT;
	static const double g[] = {0, 10};
	int before = dir_entries();
	char p[256], want[400];

	/* a directory that does not exist */
	path_in(p, sizeof p, "missing/e.png");
	ts_err_init(&e);
	CHECK(ts_plot_effort(p, t, &o, 0, 50, g, 2, NULL, NULL, &e) == TS_ERR_IO,
	      "missing dir: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: cannot write: No such file or directory", p);
	CHECK_STR(e.msg, want, "missing dir: message");

	/* the name is taken by a directory: refused, nothing written into it
	 * or beside it */
	path_in(p, sizeof p, "taken.svg");
	CHECK(mkdir(p, 0777) == 0, "mkdir %s", p);
	ts_err_init(&e);
	CHECK(ts_plot_effort(p, t, &o, 0, 50, g, 2, NULL, NULL, &e) == TS_ERR_IO, "taken: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: is a directory (expected a file name, a FIFO or a terminal)",
		 p);
	CHECK_STR(e.msg, want, "taken: message");
	CHECK(dir_entries() == before + 1, "taken: nothing but the directory left (%d entries)",
	      dir_entries());
	rmdir(p);

	/* an unknown extension: TS_ERR_INPUT, nothing written */
	path_in(p, sizeof p, "e.jpg");
	ts_err_init(&e);
	CHECK(ts_plot_effort(p, t, &o, 0, 50, g, 2, NULL, NULL, &e) == TS_ERR_INPUT, "jpg: TS_ERR_INPUT");
	CHECK(strstr(e.msg, "unknown picture format") != NULL, "jpg: message '%s'", e.msg);
	CHECK(dir_entries() == before, "jpg: no file");

	/* a good render leaves exactly the picture */
	path_in(p, sizeof p, "ok.png");
	ts_err_init(&e);
	CHECK(ts_plot_effort(p, t, &o, 0, 50, g, 2, NULL, NULL, &e) == TS_OK, "ok: %s", e.msg);
	CHECK(dir_entries() == before + 1, "ok: one file, no temporary left");
	remove(p);
	ts_train_free(t);
}

static void cleanup(void)
{
	DIR *d = opendir(dir);
	struct dirent *de;
	char p[512];
	while (d && (de = readdir(d))) {
		if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
			continue;
		snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
		remove(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

int main(void)
{
	check_traps();
	snprintf(dir, sizeof dir, "/tmp/trainsim_plot_XXXXXX");
	if (!mkdtemp(dir)) {
		CHECK(0, "cannot make a scratch directory: %s", strerror(errno));
		return check_done("plot");
	}
	struct ts_stock *st = ts_stock_open("rolling_stock");
	xml_checker_checks();
	format_checks();
	profile_checks(st);
	band_checks(st);
	advice_checks(st);
	timetable_on_time_checks(st);
	timetable_late_checks(st);
	timetable_pass_checks(st);
	timetable_blocking_checks(st);
	effort_checks(st);
	loadtable_checks(st);
	path_checks(st);
	ts_stock_free(st);
	cleanup();
	/* after everything: the leak checker sees no font caches */
	ts_plot_cleanup();
	return check_done("plot");
}
