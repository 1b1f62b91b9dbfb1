/* jsonpath.c - flatten one JSON text (strict RFC 8259) into one line per
 * value named by its path, for the golden cases' keys (tests/golden_case.sh).
 * Usage: jsonpath FILE; built by tests/run.sh as numdiff.c is. */

/* A path is the object keys joined by "." and the array indices as "[I]"
 * from 0 (sections[1].energy_aux_kwh; a top-level key is its plain name,
 * each key as written between its quotes); the root has the empty path.
 * Each line is tab-separated (JSON text holds no raw tab):
 *   V PATH TEXT   a string (with its quotes and escapes), number, true,
 *                 false or null, its text exactly as in the input
 *   O PATH N      an object of N members
 *   A PATH N      an array of N elements
 * in the input's order, each container after its members.  Exit 0; a FILE
 * of white space alone prints nothing; a FILE that is not one JSON text
 * prints "LINE:COL: what is wrong" on stderr and exits 1 (2: a usage or
 * read error). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* deep enough for any output of trainsim; deeper input is an error, not a
 * stack overflow */
#define MAX_DEPTH 256

struct reader {
	const char *s; /* the input, NUL-terminated */
	size_t n;      /* its length (a NUL inside is an error) */
	size_t i;      /* the next byte */
	char *path;    /* the path of the value being read */
	size_t path_len, path_cap;
	const char *err; /* the first error, or NULL */
	size_t err_at;
};

static int fail(struct reader *r, const char *what)
{
	if (!r->err) {
		r->err = what;
		r->err_at = r->i;
	}
	return -1;
}

static void skip_space(struct reader *r)
{
	while (r->i < r->n && strchr(" \t\r\n", r->s[r->i]) && r->s[r->i] != '\0')
		r->i++;
}

/* appends TEXT[0..len) to the path; the caller cuts it back afterwards */
static int path_push(struct reader *r, const char *text, size_t len)
{
	if (r->path_len + len + 1 > r->path_cap) {
		size_t cap = 2 * (r->path_len + len + 1);
		char *p = realloc(r->path, cap);
		if (!p)
			return fail(r, "out of memory");
		r->path = p;
		r->path_cap = cap;
	}
	memcpy(r->path + r->path_len, text, len);
	r->path_len += len;
	r->path[r->path_len] = '\0';
	return 0;
}

static void emit(const struct reader *r, char kind, const char *text, size_t len)
{
	printf("%c\t%s\t%.*s\n", kind, r->path ? r->path : "", (int)len, text);
}

/* the string whose opening quote is at r->i; r->i ends past its closing one */
static int read_string(struct reader *r)
{
	r->i++;
	while (r->i < r->n) {
		unsigned char c = (unsigned char)r->s[r->i];
		if (c == '"') {
			r->i++;
			return 0;
		}
		if (c < 0x20)
			return fail(r, "control character in a string (expected \\u escape)");
		if (c == '\\') {
			r->i++;
			if (r->i >= r->n)
				break;
			c = (unsigned char)r->s[r->i];
			if (c == 'u') {
				for (int k = 1; k <= 4; k++)
					if (r->i + k >= r->n || !strchr("0123456789abcdefABCDEF", r->s[r->i + k]) ||
					    r->s[r->i + k] == '\0') {
						r->i += (size_t)k;
						return fail(r, "bad \\u escape (expected 4 hex digits)");
					}
				r->i += 4;
			} else if (!strchr("\"\\/bfnrt", c) || c == '\0') {
				return fail(r, "bad escape in a string");
			}
		}
		r->i++;
	}
	return fail(r, "unterminated string");
}

static int is_digit(const struct reader *r)
{
	return r->i < r->n && r->s[r->i] >= '0' && r->s[r->i] <= '9';
}

/* -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][-+]?[0-9]+)? */
static int read_number(struct reader *r)
{
	if (r->s[r->i] == '-')
		r->i++;
	if (!is_digit(r))
		return fail(r, "bad number (expected a digit)");
	if (r->s[r->i] == '0')
		r->i++;
	else
		while (is_digit(r))
			r->i++;
	if (r->i < r->n && r->s[r->i] == '.') {
		r->i++;
		if (!is_digit(r))
			return fail(r, "bad number (expected a digit after '.')");
		while (is_digit(r))
			r->i++;
	}
	if (r->i < r->n && (r->s[r->i] == 'e' || r->s[r->i] == 'E')) {
		r->i++;
		if (r->i < r->n && (r->s[r->i] == '+' || r->s[r->i] == '-'))
			r->i++;
		if (!is_digit(r))
			return fail(r, "bad number (expected an exponent)");
		while (is_digit(r))
			r->i++;
	}
	return 0;
}

static int read_value(struct reader *r, int depth);

/* the object or array at r->i, each member under its own path, then the
 * container's own line with its count */
static int read_container(struct reader *r, int depth)
{
	char kind = r->s[r->i] == '{' ? 'O' : 'A';
	char close = kind == 'O' ? '}' : ']';
	int count = 0;
	size_t base = r->path_len;
	r->i++;
	skip_space(r);
	if (r->i < r->n && r->s[r->i] == close) {
		r->i++;
	} else {
		for (;;) {
			skip_space(r);
			if (kind == 'O') {
				if (r->i >= r->n || r->s[r->i] != '"')
					return fail(r, "expected a key (a string)");
				size_t k0 = r->i;
				if (read_string(r) < 0)
					return -1;
				if ((base > 0 && path_push(r, ".", 1) < 0) ||
				    path_push(r, r->s + k0 + 1, r->i - k0 - 2) < 0)
					return -1;
				skip_space(r);
				if (r->i >= r->n || r->s[r->i] != ':')
					return fail(r, "expected ':' after a key");
				r->i++;
			} else {
				char ix[32];
				int len = snprintf(ix, sizeof ix, "[%d]", count);
				if (path_push(r, ix, (size_t)len) < 0)
					return -1;
			}
			if (read_value(r, depth + 1) < 0)
				return -1;
			r->path_len = base;
			r->path[base] = '\0';
			count++;
			skip_space(r);
			if (r->i < r->n && r->s[r->i] == ',') {
				r->i++;
				continue;
			}
			if (r->i < r->n && r->s[r->i] == close) {
				r->i++;
				break;
			}
			return fail(r, kind == 'O' ? "expected ',' or '}'" : "expected ',' or ']'");
		}
	}
	char num[32];
	int len = snprintf(num, sizeof num, "%d", count);
	emit(r, kind, num, (size_t)len);
	return 0;
}

static int read_value(struct reader *r, int depth)
{
	if (depth > MAX_DEPTH)
		return fail(r, "nested too deep");
	skip_space(r);
	if (r->i >= r->n)
		return fail(r, "expected a value");
	size_t start = r->i;
	char c = r->s[r->i];
	if (c == '{' || c == '[')
		return read_container(r, depth);
	if (c == '"') {
		if (read_string(r) < 0)
			return -1;
	} else if (c == '-' || (c >= '0' && c <= '9')) {
		if (read_number(r) < 0)
			return -1;
	} else {
		static const char *const words[] = {"true", "false", "null"};
		size_t k;
		for (k = 0; k < 3; k++) {
			size_t len = strlen(words[k]);
			if (r->n - r->i >= len && memcmp(r->s + r->i, words[k], len) == 0) {
				r->i += len;
				break;
			}
		}
		if (k == 3)
			return fail(r, "expected a value (a string, number, object, array, true, false or null)");
	}
	emit(r, 'V', r->s + start, r->i - start);
	return 0;
}

static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0, got;
	char *b = malloc(cap);
	while (b && (got = fread(b + n, 1, cap - n - 1, f)) > 0) {
		n += got;
		if (n + 1 >= cap) {
			char *nb = realloc(b, cap *= 2);
			if (!nb)
				free(b);
			b = nb;
		}
	}
	if (b && ferror(f)) {
		free(b);
		b = NULL;
	}
	fclose(f);
	if (b) {
		b[n] = '\0';
		*len = n;
	}
	return b;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: jsonpath FILE\n");
		return 2;
	}
	struct reader r = {0};
	r.s = slurp(argv[1], &r.n);
	if (!r.s) {
		fprintf(stderr, "jsonpath: cannot read %s\n", argv[1]);
		return 2;
	}
	skip_space(&r);
	if (r.i < r.n) {
		read_value(&r, 0);
		skip_space(&r);
		if (!r.err && r.i < r.n)
			fail(&r, "text after the JSON value");
	}
	if (r.err) {
		size_t line = 1, col = 1;
		for (size_t k = 0; k < r.err_at && k < r.n; k++) {
			if (r.s[k] == '\n') {
				line++;
				col = 1;
			} else {
				col++;
			}
		}
		fflush(stdout);
		fprintf(stderr, "%zu:%zu: %s\n", line, col, r.err);
	}
	free((char *)r.s);
	free(r.path);
	if (fflush(stdout) != 0 || ferror(stdout)) {
		fprintf(stderr, "jsonpath: cannot write the output\n");
		return 2;
	}
	return r.err ? 1 : 0;
}
