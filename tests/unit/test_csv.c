/* test_csv.c - the steps of reading CSV text (csv.c): the file as text (a
 * byte-order mark dropped, a NUL byte placed), the lines of content, the
 * fields of a line, plain decimal numbers with the line and column of a bad one. */
#include "check.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"

static char dir[64];

/* @name in the scratch directory, holding the @len bytes of @text */
static const char *file(const char *name, const char *text, size_t len)
{
	static char path[128];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "wb");
	if (!f || fwrite(text, 1, len, f) != len)
		CHECK(0, "cannot write %s: %s", path, strerror(errno));
	if (f)
		fclose(f);
	return path;
}

static void load_checks(void)
{
	struct ts_err e;
	char *buf, want[256];

	/* a byte-order mark dropped: the 3 bytes EF BB BF go, the 35 after stay
	 * ("position_m,gradient_permille\n" 10 + 1 + 17 + 1 = 29, "0,1.5\n" 6) */
	static const char bom[] = "\xEF\xBB\xBFposition_m,gradient_permille\n0,1.5\n";
	ts_err_init(&e);
	const char *p = file("bom.csv", bom, sizeof bom - 1);
	CHECK(ts_csv_load(p, &buf, &e) == TS_OK && buf, "bom.csv: %s", e.msg);
	if (buf) {
		CHECK_STR(buf, "position_m,gradient_permille\n0,1.5\n", "the text after the mark");
		CHECK(strlen(buf) == 35, "35 bytes after the mark, got %zu", strlen(buf));
	}
	free(buf);

	/* a mark alone, and an empty file: no text, no error */
	ts_err_init(&e);
	p = file("mark.csv", "\xEF\xBB\xBF", 3);
	CHECK(ts_csv_load(p, &buf, &e) == TS_OK && buf && !*buf, "a mark alone: %s", e.msg);
	free(buf);
	ts_err_init(&e);
	p = file("empty.csv", "", 0);
	CHECK(ts_csv_load(p, &buf, &e) == TS_OK && buf && !*buf, "empty: %s", e.msg);
	free(buf);

	/* a NUL byte: "a,b\n1,\0" holds it at offset 6 (a , b \n 1 , are 0-5),
	 * line 2, column 3 (after "1,") */
	ts_err_init(&e);
	p = file("nul.csv", "a,b\n1,\0" "2\n", 9);
	CHECK(ts_csv_load(p, &buf, &e) == TS_ERR_SYNTAX && !buf, "nul.csv: status %d", (int)e.status);
	snprintf(want, sizeof want, "%s:2:3: binary file (NUL byte at offset 6); expected CSV text",
		 p);
	CHECK_STR(e.msg, want, "a NUL byte placed");
	free(buf);

	/* after a mark, offsets and columns count from the byte after it: the
	 * NUL right after EF BB BF is at offset 0, line 1, column 1 */
	ts_err_init(&e);
	p = file("bomnul.csv", "\xEF\xBB\xBF\0", 4);
	CHECK(ts_csv_load(p, &buf, &e) == TS_ERR_SYNTAX && !buf, "bomnul.csv: status %d",
	      (int)e.status);
	snprintf(want, sizeof want, "%s:1:1: binary file (NUL byte at offset 0); expected CSV text",
		 p);
	CHECK_STR(e.msg, want, "a NUL byte after a mark");
	free(buf);

	/* no such file: the reader's I/O error, nothing returned */
	ts_err_init(&e);
	snprintf(want, sizeof want, "%s/none.csv", dir);
	CHECK(ts_csv_load(want, &buf, &e) == TS_ERR_IO && !buf, "none.csv: status %d",
	      (int)e.status);
	CHECK(strstr(e.msg, "none.csv: cannot open: No such file or directory") != NULL,
	      "a missing file: '%s'", e.msg);
}

static void line_checks(void)
{
	/* 8 lines: a comment, an empty line, blanks only, a row ending in CR,
	 * an indented comment, a CR alone, a row in blanks, a last row without
	 * a newline; only lines 4, 7 and 8 have content */
	char text[] = "# comment\n\n  \t\nx,1\r\n   # indented\n\r\n y , 2 \nlast";
	char *cursor = text, *line;
	int lineno = 0;
	line = ts_csv_next_line(&cursor, &lineno);
	CHECK(line && !strcmp(line, "x,1\r") && lineno == 4, "first row: '%s' on line %d, want "
	      "'x,1\\r' on 4", line ? line : "(none)", lineno);
	line = ts_csv_next_line(&cursor, &lineno);
	CHECK(line && !strcmp(line, " y , 2 ") && lineno == 7, "second row: '%s' on line %d, "
	      "want ' y , 2 ' on 7", line ? line : "(none)", lineno);
	line = ts_csv_next_line(&cursor, &lineno);
	CHECK(line && !strcmp(line, "last") && lineno == 8, "last row: '%s' on line %d, want "
	      "'last' on 8", line ? line : "(none)", lineno);
	line = ts_csv_next_line(&cursor, &lineno);
	CHECK(!line && lineno == 8, "the end: NULL on line 8, got %s on %d", line ? line : "NULL",
	      lineno);
	CHECK(!ts_csv_next_line(&cursor, &lineno) && lineno == 8, "past the end: still 8, got %d",
	      lineno);

	/* a text ending in a newline: the empty line after it is counted, so
	 * the end is line 2 of "a\n" (the readers place "no rows" there) */
	char two[] = "a\n";
	cursor = two;
	lineno = 0;
	line = ts_csv_next_line(&cursor, &lineno);
	CHECK(line && !strcmp(line, "a") && lineno == 1, "'a' on line 1, got %d", lineno);
	CHECK(!ts_csv_next_line(&cursor, &lineno) && lineno == 2, "end of 'a\\n' on line 2, got %d",
	      lineno);

	/* nothing but comments and blanks: NULL, the count of lines taken (3) */
	char none[] = "#a\n \n#b";
	cursor = none;
	lineno = 0;
	CHECK(!ts_csv_next_line(&cursor, &lineno) && lineno == 3, "comments only: line %d, want 3",
	      lineno);
}

static void split_checks(void)
{
	char *f[4];
	/* blanks and a carriage return trimmed at both ends of each field; the
	 * fields point into the line: " 1.5 ,\t-2\r" has "1.5" at offset 1 and
	 * "-2" at offset 7 (space 0, 1.5 1-3, space 4, comma 5, tab 6) */
	char a[] = " 1.5 ,\t-2\r";
	CHECK(ts_csv_split(a, f, 4) == 2, "two fields");
	CHECK_STR(f[0], "1.5", "first field trimmed");
	CHECK_STR(f[1], "-2", "second field trimmed, CR gone");
	CHECK(f[0] - a == 1 && f[1] - a == 7, "offsets %td and %td, want 1 and 7", f[0] - a,
	      f[1] - a);

	/* empty fields are fields: "x,,y" three, "," two, "" one */
	char b[] = "x,,y";
	CHECK(ts_csv_split(b, f, 4) == 3 && !strcmp(f[1], "") && !strcmp(f[2], "y"),
	      "x,,y: three fields, the middle one empty");
	char c[] = ",";
	CHECK(ts_csv_split(c, f, 4) == 2 && !*f[0] && !*f[1], "',': two empty fields");
	char d[] = "";
	CHECK(ts_csv_split(d, f, 4) == 1 && !*f[0], "'': one empty field");

	/* more fields than room: all are counted, only @max stored */
	char *g[2] = {NULL, NULL};
	char e[] = "a,b,c,d";
	CHECK(ts_csv_split(e, g, 2) == 4, "a,b,c,d: 4 fields counted");
	CHECK_STR(g[0], "a", "first of four");
	CHECK_STR(g[1], "b", "second of four");

	/* no quoting: a comma in quotes separates all the same (the readers
	 * take column names and numbers, neither of which holds a comma) */
	char q[] = "\"a,b\"";
	CHECK(ts_csv_split(q, f, 4) == 2 && !strcmp(f[0], "\"a") && !strcmp(f[1], "b\""),
	      "a quoted comma still separates");
	/* a blank inside a field stays */
	char s[] = " 1 2 ,3";
	CHECK(ts_csv_split(s, f, 4) == 2 && !strcmp(f[0], "1 2"), "inner blank kept: '%s'", f[0]);
}

/* @line (a copy) split into its first two fields and read as numbers on
 * line 7 of "p.csv"; the status, the numbers in @x, the message in @e */
static enum ts_status numbers(const char *text, double *x, struct ts_err *e)
{
	char line[128], *f[2] = {NULL, NULL};
	snprintf(line, sizeof line, "%s", text);
	ts_err_init(e);
	size_t n = ts_csv_split(line, f, 2);
	return ts_csv_numbers("p.csv", 7, line, f, n < 2 ? n : 2, x, e);
}

static void number_checks(void)
{
	struct ts_err e;
	double x[2] = {NAN, NAN};
	CHECK(numbers("0, 1.5e3", x, &e) == TS_OK && x[0] == 0 && x[1] == 1500,
	      "0, 1.5e3: %g %g (%s)", x[0], x[1], e.msg);
	CHECK(numbers("-12.25,+0.5", x, &e) == TS_OK && x[0] == -12.25 && x[1] == 0.5,
	      "-12.25,+0.5: %g %g (%s)", x[0], x[1], e.msg);
	/* the bound: a magnitude of 1e12 is taken, 1.000001e12 is not */
	CHECK(numbers("1e12,-1e12", x, &e) == TS_OK && x[0] == 1e12 && x[1] == -1e12,
	      "+-1e12: %s", e.msg);

	/* each bad field by its column: "10," is 3 characters, so the second
	 * field starts in column 4; a field in blanks at its first non-blank */
	static const struct {
		const char *line, *msg;
	} bad[] = {
		{"10,abc", "p.csv:7:4: 'abc' is not a number (expected a plain decimal number)"},
		{"10,", "p.csv:7:4: '' is not a number (expected a plain decimal number)"},
		{"nan,1", "p.csv:7:1: 'nan' is not a number (expected a plain decimal number)"},
		{"1,inf", "p.csv:7:3: 'inf' is not a number (expected a plain decimal number)"},
		{"1,INFINITY", "p.csv:7:3: 'INFINITY' is not a number (expected a plain decimal "
			       "number)"},
		{"0x10,1", "p.csv:7:1: '0x10' is not a number (expected a plain decimal number)"},
		{"1.5x,1", "p.csv:7:1: '1.5x' is not a number (expected a plain decimal number)"},
		{"1 2,3", "p.csv:7:1: '1 2' is not a number (expected a plain decimal number)"},
		/* beyond the largest double: not finite, so not a number (and no
		 * overflow trap, though this test runs with traps on) */
		{"1,  1e400", "p.csv:7:5: '1e400' is not a number (expected a plain decimal number)"},
		{"1.000001e12,0", "p.csv:7:1: '1.000001e12' is out of range (expected a magnitude "
				  "below 1e12)"},
		{"0,  -2e12", "p.csv:7:5: '-2e12' is out of range (expected a magnitude below 1e12)"},
		/* the first bad field is the one reported */
		{"a,b", "p.csv:7:1: 'a' is not a number (expected a plain decimal number)"},
	};
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		CHECK(numbers(bad[k].line, x, &e) == TS_ERR_INPUT, "'%s': status %d, want input",
		      bad[k].line, (int)e.status);
		CHECK_STR(e.msg, bad[k].msg, bad[k].line);
	}
	/* below the smallest double: read as 0, taken (a height or position of
	 * 1e-400 is 0 to any resolution) */
	CHECK(numbers("1e-400,5", x, &e) == TS_OK && x[0] == 0 && x[1] == 5, "1e-400: %g (%s)",
	      x[0], e.msg);
}

/* The steps together, as route.c and ztrack.c take them: a file with a
 * mark, a comment and a bad number; line 4 (the comment is line 3), and
 * in " 250 , 2..5" the second field starts in column 8 (space, 250,
 * space, comma, space are columns 1-7). */
static void chain_checks(void)
{
	static const char text[] =
		"\xEF\xBB\xBFposition_m,gradient_permille\n0,1\n# note\n 250 , 2..5\n";
	struct ts_err e;
	ts_err_init(&e);
	const char *p = file("chain.csv", text, sizeof text - 1);
	char path[128];
	snprintf(path, sizeof path, "%s", p);
	char *buf = NULL, *cursor, *line, *f[2];
	CHECK(ts_csv_load(path, &buf, &e) == TS_OK, "chain.csv: %s", e.msg);
	if (!buf)
		return;
	cursor = buf;
	int lineno = 0, rows = 0;
	enum ts_status st = TS_OK;
	double x[2];
	while (!st && (line = ts_csv_next_line(&cursor, &lineno))) {
		size_t n = ts_csv_split(line, f, 2);
		if (rows++ == 0) {
			CHECK(n == 2 && !strcmp(f[0], "position_m"), "the header after the mark: '%s'",
			      f[0]);
			continue;
		}
		st = ts_csv_numbers(path, lineno, line, f, 2, x, &e);
		if (rows == 2)
			CHECK(st == TS_OK && x[0] == 0 && x[1] == 1, "row 0,1: %s", e.msg);
	}
	char want[256];
	snprintf(want, sizeof want, "%s:4:8: '2..5' is not a number (expected a plain decimal number)",
		 path);
	CHECK(st == TS_ERR_INPUT && rows == 3, "the bad row: status %d after %d rows", (int)st, rows);
	CHECK_STR(e.msg, want, "a bad number placed after a mark and a comment");
	free(buf);
}

int main(void)
{
	check_traps();
	snprintf(dir, sizeof dir, "/tmp/trainsim_csv_XXXXXX");
	if (!mkdtemp(dir)) {
		CHECK(0, "cannot make a scratch directory: %s", strerror(errno));
		return check_done("csv");
	}
	load_checks();
	line_checks();
	split_checks();
	number_checks();
	chain_checks();
	static const char *const names[] = {"bom.csv", "mark.csv", "empty.csv", "nul.csv",
					    "bomnul.csv", "chain.csv"};
	char path[128];
	for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
		snprintf(path, sizeof path, "%s/%s", dir, names[k]);
		unlink(path);
	}
	CHECK(rmdir(dir) == 0, "the scratch directory %s is left: %s", dir, strerror(errno));
	return check_done("csv");
}
