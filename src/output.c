/* output.c - text buffers and JSON; every number format is defined here:
 * JSON numbers with %.10g (ten significant digits, enough for 1e-9
 * comparisons of round trips), NaN and infinity as null. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trainsim/output.h"
#include "internal.h"

void ts_buf_printf(struct ts_buf *b, const char *fmt, ...)
{
	if (b->failed)
		return;
	for (;;) {
		va_list ap;
		va_start(ap, fmt);
		size_t room = b->cap - b->len;
		int n = vsnprintf(b->data ? b->data + b->len : NULL, room, fmt, ap);
		va_end(ap);
		if (n < 0) {
			b->failed = 1;
			return;
		}
		if ((size_t)n < room) {
			b->len += (size_t)n;
			return;
		}
		if (TS_GROW(b->data, b->cap, b->len + (size_t)n + 1, 1024)) {
			b->failed = 1;
			return;
		}
	}
}

void ts_buf_release(struct ts_buf *b)
{
	free(b->data);
	*b = (struct ts_buf)TS_BUF_INIT;
}

void ts_json_init(struct ts_json *j, struct ts_buf *b)
{
	j->b = b;
	j->depth = 0;
	j->first[0] = 1;
}

static void indent(struct ts_json *j)
{
	ts_buf_printf(j->b, "\n%*s", 2 * j->depth, "");
}

static void escaped(struct ts_buf *b, const char *s)
{
	ts_buf_printf(b, "\"");
	for (const unsigned char *c = (const unsigned char *)s; *c; c++) {
		if (*c == '"' || *c == '\\')
			ts_buf_printf(b, "\\%c", *c);
		else if (*c < 0x20)
			ts_buf_printf(b, "\\u%04x", *c);
		else
			ts_buf_printf(b, "%c", *c);
	}
	ts_buf_printf(b, "\"");
}

static void key(struct ts_json *j, const char *k)
{
	if (j->depth > 0) {
		if (!j->first[j->depth])
			ts_buf_printf(j->b, ",");
		indent(j);
	}
	j->first[j->depth] = 0;
	if (k) {
		escaped(j->b, k);
		ts_buf_printf(j->b, ": ");
	}
}

void ts_json_open(struct ts_json *j, const char *k, char bracket)
{
	key(j, k);
	ts_buf_printf(j->b, "%c", bracket);
	if (j->depth < 31)
		j->depth++;
	j->first[j->depth] = 1;
}

void ts_json_close(struct ts_json *j, char bracket)
{
	int empty = j->first[j->depth];
	if (j->depth > 0)
		j->depth--;
	if (!empty)
		indent(j);
	ts_buf_printf(j->b, "%c", bracket);
	if (j->depth == 0)
		ts_buf_printf(j->b, "\n");
}

void ts_json_num(struct ts_json *j, const char *k, double x)
{
	key(j, k);
	if (isfinite(x))
		ts_buf_printf(j->b, "%.10g", x == 0 ? 0.0 : x);
	else
		ts_buf_printf(j->b, "null");
}

void ts_json_int(struct ts_json *j, const char *k, long x)
{
	key(j, k);
	ts_buf_printf(j->b, "%ld", x);
}

void ts_json_str(struct ts_json *j, const char *k, const char *s)
{
	key(j, k);
	escaped(j->b, s);
}

void ts_json_bool(struct ts_json *j, const char *k, int x)
{
	key(j, k);
	ts_buf_printf(j->b, x ? "true" : "false");
}
