/* csv.c - the steps shared by the CSV readers (route profiles in route.c,
 * track height tables in ztrack.c): the file as text, its lines of content,
 * the fields of a line and plain decimal numbers in them. */
#include <fenv.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

enum ts_status ts_csv_text(const char *path, char *buf, size_t *len, struct ts_err *e)
{
	/* a UTF-8 byte-order mark, as spreadsheets write one, is skipped as the
	 * YAML reader skips it; columns count from the character after it */
	if (*len >= 3 && !memcmp(buf, "\xEF\xBB\xBF", 3)) {
		*len -= 3;
		memmove(buf, buf + 3, *len + 1);
	}
	const char *nul = memchr(buf, '\0', *len);
	if (nul) {
		/* the NUL byte as a line and column */
		int nline = 1, ncol = 1;
		size_t off = (size_t)(nul - buf);
		for (size_t i = 0; i < off; i++) {
			if (buf[i] == '\n') {
				nline++;
				ncol = 1;
			} else {
				ncol++;
			}
		}
		return ts_err_at(e, TS_ERR_SYNTAX, path, nline, ncol,
				 "binary file (NUL byte at offset %zu); expected CSV text", off);
	}
	return TS_OK;
}

enum ts_status ts_csv_load(const char *path, char **out, struct ts_err *e)
{
	char *buf;
	size_t len;
	*out = NULL;
	enum ts_status st = ts_read_file(path, &buf, &len, e);
	if (st)
		return st;
	if ((st = ts_csv_text(path, buf, &len, e))) {
		free(buf);
		return st;
	}
	*out = buf;
	return TS_OK;
}

char *ts_csv_next_line(char **cursor, int *lineno)
{
	while (*cursor) {
		char *line = *cursor, *nl = strchr(line, '\n');
		if (nl)
			*nl = '\0';
		*cursor = nl ? nl + 1 : NULL;
		++*lineno;
		const char *s = line;
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s != '\0' && *s != '\r' && *s != '#')
			return line;
	}
	return NULL;
}

size_t ts_csv_split(char *line, char **f, size_t max)
{
	size_t n = 0;
	char *s = line;
	for (;;) {
		while (*s == ' ' || *s == '\t')
			s++;
		if (n < max)
			f[n] = s;
		char *c = strchr(s, ',');
		if (c)
			*c = '\0';
		size_t l = strlen(s);
		while (l && (s[l - 1] == ' ' || s[l - 1] == '\t' || s[l - 1] == '\r'))
			s[--l] = '\0';
		n++;
		if (!c)
			break;
		s = c + 1;
	}
	return n;
}

enum ts_status ts_csv_numbers(const char *path, int lineno, const char *line, char *const *f,
			      size_t n, double *x, struct ts_err *e)
{
	for (size_t k = 0; k < n; k++) {
		char *end;
		/* no overflow trap under the caller's FP traps (see units.c) */
		fenv_t env;
		feholdexcept(&env);
		x[k] = strtod(f[k], &end);
		fesetenv(&env);
		int col = (int)(f[k] - line) + 1;
		if (end == f[k] || *end || !isfinite(x[k]) || strpbrk(f[k], "nNiIxX"))
			return ts_err_at(e, TS_ERR_INPUT, path, lineno, col,
					 "'%s' is not a number (expected a plain decimal number)", f[k]);
		if (!(fabs(x[k]) <= 1e12)) /* the callers scale it without overflow */
			return ts_err_at(e, TS_ERR_INPUT, path, lineno, col,
					 "'%s' is out of range (expected a magnitude below 1e12)", f[k]);
	}
	return TS_OK;
}
