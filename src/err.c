/* err.c - the caller-owned error buffer: first error wins.
 * A message longer than the buffer keeps its reason: the quoted input in it
 * (a value in '...', a long path or spec) is cut in the middle with "..."
 * until the whole sentence fits, and only a message with nothing left to cut
 * loses its end. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* what a cut keeps of the input at each side of its "...": enough to know
 * the value again */
#define CLIP_KEEP 12
#define CLIP_MIN (2 * CLIP_KEEP + 3)

void ts_err_init(struct ts_err *e)
{
	e->status = TS_OK;
	e->msg[0] = '\0';
}

static int is_word(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
	       (unsigned char)c >= 0x80;
}

/* @i moved back to the start of the UTF-8 character it is in. */
static size_t char_start(const char *t, size_t i)
{
	while (i > 0 && ((unsigned char)t[i] & 0xC0) == 0x80)
		i--;
	return i;
}

/* @i moved on to the start of the next UTF-8 character, unless it is at one. */
static size_t char_next(const char *t, size_t i)
{
	while (((unsigned char)t[i] & 0xC0) == 0x80)
		i++;
	return i;
}

/* Cut the span [@a, @a + @len) of @t (length *@n) to @keep bytes or a few
 * fewer (whole UTF-8 characters), its middle replaced by "...". */
static void cut_span(char *t, size_t *n, size_t a, size_t len, size_t keep)
{
	size_t head = (keep - 3) / 2, tail = keep - 3 - head;
	size_t h = char_start(t, a + head);
	size_t tl = char_next(t, a + len - tail);
	if (tl <= h + 3)
		return;
	memcpy(t + h, "...", 3);
	memmove(t + h + 3, t + tl, *n - tl + 1);
	*n -= tl - h - 3;
}

/* The longest span of @t worth cutting: the text between a pair of quotes
 * (an opening ' after a non-letter, its closing ' before one: "row's" is
 * neither), a run of characters without a blank (a path), or the first
 * @first bytes (a file name before ":LINE:COL: ").  0 when none is longer
 * than CLIP_MIN; *@second: the length of the next longest. */
static size_t longest_span(const char *t, size_t n, size_t first, size_t *at, size_t *second)
{
	size_t best = first > CLIP_MIN ? first : 0;
	*at = 0;
	*second = 0;
	for (size_t i = 0; i < n; i++) {
		size_t a = 0, len = 0;
		if (t[i] == '\'' && (i == 0 || !is_word(t[i - 1]))) {
			size_t j = i + 1;
			while (j < n && !(t[j] == '\'' && (j + 1 == n || !is_word(t[j + 1]))))
				j++;
			if (j < n)
				a = i + 1, len = j - i - 1;
		}
		if (t[i] != ' ' && (i == 0 || t[i - 1] == ' ')) {
			size_t j = i;
			while (j < n && t[j] != ' ')
				j++;
			if (j - i > len)
				a = i, len = j - i;
		}
		if (len <= CLIP_MIN)
			continue;
		if (len > best) {
			*second = best;
			best = len;
			*at = a;
		} else if (len > *second && a != *at) {
			*second = len;
		}
	}
	return best;
}

/* Shorten @t (length *@n) to at most @cap bytes by cutting the longest
 * spans in the middle, the longest first down to the next longest, so that
 * a long path and a long value share the cut; what no cut can save is cut
 * at the end. */
static void shorten(char *t, size_t *n, size_t cap, size_t first)
{
	while (*n > cap) {
		size_t at, second, len = longest_span(t, *n, first, &at, &second);
		if (len == 0)
			break;
		size_t over = *n - cap;
		size_t keep = over < len ? len - over : 0;
		if (keep < second)
			keep = second;
		if (keep >= len) /* a tie: this one takes half of what is over */
			keep = len > (over + 1) / 2 ? len - (over + 1) / 2 : 0;
		if (keep < CLIP_MIN)
			keep = CLIP_MIN;
		size_t before = *n;
		cut_span(t, n, at, len, keep);
		if (at < first)
			first -= before - *n;
		if (*n == before)
			break;
	}
	if (*n > cap) {
		size_t c = char_start(t, cap - 3);
		memcpy(t + c, "...", 4);
		*n = c + 3;
	}
}

const char *ts_err_clip(const char *text, char *buf, size_t n)
{
	size_t len = strlen(text);
	if (n < CLIP_MIN + 1 || len < n) {
		snprintf(buf, n, "%s", text);
		return buf;
	}
	size_t keep = n - 1, head = (keep - 3) / 2, tail = keep - 3 - head;
	size_t h = char_start(text, head), tl = char_next(text, len - tail);
	snprintf(buf, n, "%.*s...%s", (int)h, text, text + tl);
	return buf;
}

/* the checks of the callers' formats (include/trainsim/status.h) pass
 * through: fmt is a printf format for ap */
static enum ts_status vset(struct ts_err *e, enum ts_status st, const char *file, int line,
			   int col, const char *fmt, va_list ap) __attribute__((format(printf, 6, 0)));

static enum ts_status vset(struct ts_err *e, enum ts_status st, const char *file, int line,
			   int col, const char *fmt, va_list ap)
{
	if (!e || e->status != TS_OK)
		return st;
	e->status = st;
	char prefix[64] = "";
	if (file)
		snprintf(prefix, sizeof prefix, ":%d:%d: ", line, col);
	va_list aq;
	va_copy(aq, ap);
	int m = vsnprintf(NULL, 0, fmt, aq);
	va_end(aq);
	size_t fl = file ? strlen(file) : 0, ml = m > 0 ? (size_t)m : 0;
	/* the file name and the message with the control characters of the
	 * input they quote as escapes (at most 4 bytes for one), then too long
	 * a message cut in its quoted input, never in its reason */
	size_t cap = 4 * (fl + ml) + sizeof prefix + 1;
	char *raw = malloc(ml + 1), *t = malloc(cap);
	if (!raw || !t) {
		free(raw);
		free(t);
		/* out of memory: written as it comes */
		size_t k = (size_t)snprintf(e->msg, sizeof e->msg, "%s%s", file ? file : "", prefix);
		if (k < sizeof e->msg)
			vsnprintf(e->msg + k, sizeof e->msg - k, fmt, ap);
		ts_escape_in_place(e->msg, sizeof e->msg);
		return st;
	}
	vsnprintf(raw, ml + 1, fmt, ap);
	size_t flen = file ? ts_escape_text(t, cap, file) : 0;
	size_t plen = flen + (size_t)snprintf(t + flen, cap - flen, "%s", prefix);
	size_t n = plen + ts_escape_text(t + plen, cap - plen, raw);
	free(raw);
	if (n >= sizeof e->msg)
		shorten(t, &n, sizeof e->msg - 1, flen);
	memcpy(e->msg, t, n + 1);
	free(t);
	return st;
}

enum ts_status ts_err_set(struct ts_err *e, enum ts_status st, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vset(e, st, NULL, 0, 0, fmt, ap);
	va_end(ap);
	return st;
}

enum ts_status ts_err_at(struct ts_err *e, enum ts_status st, const char *file,
			 int line, int col, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vset(e, st, file, line, col, fmt, ap);
	va_end(ap);
	return st;
}
