/* yaml.c - the one place that talks to libyaml.
 * Builds a small tree of scalars, sequences and mappings in which every node
 * keeps its line and column, so that every later error can be placed. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <yaml.h>

#include "internal.h"

const char *ts_file_kind(unsigned mode)
{
	mode_t m = (mode_t)mode;
	return S_ISDIR(m)    ? "a directory"
	       : S_ISFIFO(m) ? "a FIFO"
	       : S_ISCHR(m)  ? "a character device"
	       : S_ISBLK(m)  ? "a block device"
	       : S_ISSOCK(m) ? "a socket"
			     : "not a plain file";
}

/* Whether the open descriptor @fd is a pipe without a name, as a shell
 * hands one over (/dev/stdin, /dev/fd/N of `<(...)`): Linux names it
 * "pipe:[inode]" under /proc/self/fd.  Without /proc, no pipe is known as
 * one and a pipe is refused like a named pipe. */
static int anonymous_pipe(int fd)
{
	char link[64], target[32];
	snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
	ssize_t n = readlink(link, target, sizeof target - 1);
	if (n < 0)
		return 0;
	target[n] = '\0';
	return strncmp(target, "pipe:", 5) == 0;
}

/* The open descriptor for @path: "-" is standard input; any other path is
 * opened without waiting (a named pipe with no writer would block open(2)
 * for ever) and must be a regular file or a pipe that has no name. */
static enum ts_status open_input(const char *path, int *fd, struct ts_err *e)
{
	int stdin_ = !strcmp(path, "-");
	*fd = stdin_ ? 0 : open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
	if (*fd < 0)
		return ts_err_set(e, TS_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
	struct stat sb;
	if (fstat(*fd, &sb)) {
		int err = errno;
		if (!stdin_)
			close(*fd);
		return ts_err_set(e, TS_ERR_IO, "%s: cannot open: %s", path, strerror(err));
	}
	if (S_ISREG(sb.st_mode) || stdin_ || (S_ISFIFO(sb.st_mode) && anonymous_pipe(*fd))) {
		/* a pipe is read to its end: waiting for its writer is what it asks */
		int fl = fcntl(*fd, F_GETFL);
		if (!stdin_ && fl >= 0)
			fcntl(*fd, F_SETFL, fl & ~O_NONBLOCK);
		return TS_OK;
	}
	close(*fd);
	return ts_err_set(e, TS_ERR_INPUT, "%s: not a regular file (%s; expected a file%s)", path,
			  ts_file_kind((unsigned)sb.st_mode),
			  S_ISFIFO(sb.st_mode) ? ", or a pipe as /dev/stdin or -" : "");
}

enum ts_status ts_read_file(const char *path, char **out, size_t *len, struct ts_err *e)
{
	*out = NULL;
	*len = 0;
	int fd;
	enum ts_status st = open_input(path, &fd, e);
	if (st)
		return st;
	size_t cap = 4096, n = 0;
	char *buf = malloc(cap);
	if (!buf)
		st = ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", path);
	while (!st) {
		if (n + 1 >= cap) {
			/* room for one more byte than now and the final NUL */
			if (cap >= (size_t)TS_MAX_FILE_BYTES)
				st = ts_err_set(e, TS_ERR_INPUT, "%s: file is larger than %ld MiB", path,
						TS_MAX_FILE_BYTES / (1024 * 1024));
			else if (TS_GROW(buf, cap, n + 2, 4096))
				st = ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", path);
			if (st)
				break;
		}
		ssize_t got = read(fd, buf + n, cap - 1 - n);
		if (got < 0 && errno == EINTR)
			continue;
		if (got < 0)
			st = ts_err_set(e, TS_ERR_IO, "%s: read error: %s", path, strerror(errno));
		else if (got == 0)
			break;
		else
			n += (size_t)got;
	}
	if (strcmp(path, "-"))
		close(fd);
	if (st) {
		free(buf);
		return st;
	}
	buf[n] = '\0';
	*out = buf;
	*len = n;
	return TS_OK;
}

static void node_free(struct ts_ynode *n)
{
	if (!n)
		return;
	for (size_t i = 0; i < n->n; i++)
		node_free(n->items[i]);
	free(n->items);
	free(n->str);
	free(n);
}

void ts_ydoc_free(struct ts_ydoc *d)
{
	if (!d)
		return;
	node_free(d->root);
	free(d->file);
	free(d);
}

static int push(struct ts_ynode *parent, struct ts_ynode *child)
{
	if (TS_GROW(parent->items, parent->cap, parent->n + 1, 1))
		return -1;
	parent->items[parent->n++] = child;
	return 0;
}

static struct ts_ynode *new_node(enum ts_ykind kind, const yaml_mark_t *m)
{
	struct ts_ynode *n = calloc(1, sizeof *n);
	if (n) {
		n->kind = kind;
		n->line = (int)m->line + 1;
		n->col = (int)m->column + 1;
	}
	return n;
}

/* Parse one node whose first event is @ev (consumed by the caller). */
static enum ts_status parse_node(yaml_parser_t *p, yaml_event_t *ev, const char *file, int depth,
				 size_t *nodes, struct ts_ynode **out, struct ts_err *e);

/* Line and column (from 1, columns in characters as libyaml counts them)
 * of byte @off in @data. */
static void place_of(const char *data, size_t off, int *line, int *col)
{
	*line = 1;
	*col = 1;
	for (size_t i = 0; i < off; i++) {
		if (data[i] == '\n') {
			++*line;
			*col = 1;
		} else if (((unsigned char)data[i] & 0xC0) != 0x80) {
			++*col;
		}
	}
}

/* The byte at 0-based @line, @col (characters) of @data, or -1. */
static int char_at(const char *data, size_t len, size_t line, size_t col)
{
	size_t i = 0;
	for (size_t l = 0; l < line && i < len; i++)
		if (data[i] == '\n')
			l++;
	for (size_t c = 0; i < len && data[i] != '\n'; i++)
		if (((unsigned char)data[i] & 0xC0) != 0x80 && c++ == col)
			return (unsigned char)data[i];
	return -1;
}

static enum ts_status next_event(yaml_parser_t *p, yaml_event_t *ev, const char *file,
				 struct ts_err *e)
{
	if (yaml_parser_parse(p, ev))
		return TS_OK;
	/* the input is always a string (ts_ydoc_parse) */
	const char *data = (const char *)p->input.string.start;
	size_t len = (size_t)(p->input.string.end - p->input.string.start);
	const char *prob = p->problem ? p->problem : "malformed YAML";
	yaml_mark_t m = p->problem_mark;
	if (p->error == YAML_READER_ERROR) {
		int line, col;
		place_of(data, p->problem_offset < len ? p->problem_offset : len, &line, &col);
		return ts_err_at(e, TS_ERR_SYNTAX, file, line, col,
				 "not a YAML text file: %s at byte %zu (expected UTF-8 text)", prob,
				 p->problem_offset);
	}
	const char *hint = "";
	if (char_at(data, len, m.line, m.column) == '\t')
		hint = " (a tab; YAML indents with spaces only)";
	else if (strstr(prob, "mapping values are not allowed"))
		hint = " (expected 'key: value' lined up with the keys around it; quote a value "
		       "that holds ': ')";
	if (p->context && (p->context_mark.line != m.line || p->context_mark.column != m.column))
		return ts_err_at(e, TS_ERR_SYNTAX, file, (int)m.line + 1, (int)m.column + 1,
				 "YAML syntax error: %s %s that starts at line %d, column %d%s",
				 prob, p->context, (int)p->context_mark.line + 1,
				 (int)p->context_mark.column + 1, hint);
	return ts_err_at(e, TS_ERR_SYNTAX, file, (int)m.line + 1, (int)m.column + 1,
			 "YAML syntax error: %s%s%s%s", prob, p->context ? " " : "",
			 p->context ? p->context : "", hint);
}

static enum ts_status parse_children(yaml_parser_t *p, struct ts_ynode *parent, const char *file,
				     int depth, size_t *nodes, yaml_event_type_t end, struct ts_err *e)
{
	for (;;) {
		yaml_event_t ev;
		enum ts_status st = next_event(p, &ev, file, e);
		if (st)
			return st;
		if (ev.type == end) {
			yaml_event_delete(&ev);
			return TS_OK;
		}
		struct ts_ynode *child = NULL;
		st = parse_node(p, &ev, file, depth + 1, nodes, &child, e);
		yaml_event_delete(&ev);
		if (st)
			return st;
		if (push(parent, child)) {
			node_free(child);
			return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", file);
		}
	}
}

static enum ts_status parse_node(yaml_parser_t *p, yaml_event_t *ev, const char *file, int depth,
				 size_t *nodes, struct ts_ynode **out, struct ts_err *e)
{
	*out = NULL;
	const yaml_mark_t *m = &ev->start_mark;
	if (depth > TS_MAX_DEPTH)
		return ts_err_at(e, TS_ERR_INPUT, file, (int)m->line + 1, (int)m->column + 1,
				 "nested deeper than %d levels", TS_MAX_DEPTH);
	if (++*nodes > TS_MAX_NODES)
		return ts_err_at(e, TS_ERR_INPUT, file, (int)m->line + 1, (int)m->column + 1,
				 "more than %d YAML nodes (keys, values, lists and mappings); "
				 "expected a long profile in a CSV file", TS_MAX_NODES);
	struct ts_ynode *n = NULL;
	enum ts_status st = TS_OK;
	switch (ev->type) {
	case YAML_SCALAR_EVENT:
		if (ev->data.scalar.length > TS_MAX_SCALAR)
			return ts_err_at(e, TS_ERR_INPUT, file, (int)m->line + 1,
					 (int)m->column + 1, "value longer than %d bytes",
					 TS_MAX_SCALAR);
		/* an escaped "\0" in a quoted value: C strings would end there */
		if (memchr(ev->data.scalar.value, '\0', ev->data.scalar.length))
			return ts_err_at(e, TS_ERR_INPUT, file, (int)m->line + 1,
					 (int)m->column + 1,
					 "value holds a NUL character (an escaped \\0, \\x00 or "
					 "\\u0000); expected text without one");
		n = new_node(TS_Y_SCALAR, m);
		if (n)
			n->quoted = ev->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
				    ev->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
		if (!n || !(n->str = strndup((const char *)ev->data.scalar.value,
					     ev->data.scalar.length))) {
			node_free(n);
			return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", file);
		}
		break;
	case YAML_SEQUENCE_START_EVENT:
		if (!(n = new_node(TS_Y_SEQ, m)))
			return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", file);
		st = parse_children(p, n, file, depth, nodes, YAML_SEQUENCE_END_EVENT, e);
		break;
	case YAML_MAPPING_START_EVENT:
		if (!(n = new_node(TS_Y_MAP, m)))
			return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", file);
		st = parse_children(p, n, file, depth, nodes, YAML_MAPPING_END_EVENT, e);
		for (size_t i = 0; !st && i < n->n; i += 2)
			if (n->items[i]->kind != TS_Y_SCALAR)
				st = ts_err_at(e, TS_ERR_INPUT, file, n->items[i]->line,
					       n->items[i]->col,
					       "a mapping key must be a plain word");
		break;
	case YAML_ALIAS_EVENT:
		return ts_err_at(e, TS_ERR_INPUT, file, (int)m->line + 1, (int)m->column + 1,
				 "YAML aliases (*name) are not supported; write the value out");
	default:
		return ts_err_at(e, TS_ERR_SYNTAX, file, (int)m->line + 1, (int)m->column + 1,
				 "unexpected YAML event");
	}
	if (st) {
		node_free(n);
		return st;
	}
	*out = n;
	return TS_OK;
}

enum ts_status ts_ydoc_parse(const char *name, const char *data, size_t len,
			     struct ts_ydoc **out, struct ts_err *e)
{
	*out = NULL;
	const char *nul = memchr(data, '\0', len);
	if (nul) {
		int line, col;
		place_of(data, (size_t)(nul - data), &line, &col);
		return ts_err_at(e, TS_ERR_SYNTAX, name, line, col,
				 "binary file (NUL byte at offset %zu); expected YAML text",
				 (size_t)(nul - data));
	}
	struct ts_ydoc *d = calloc(1, sizeof *d);
	if (!d || !(d->file = strdup(name))) {
		free(d);
		return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", name);
	}
	yaml_parser_t p;
	if (!yaml_parser_initialize(&p)) {
		ts_ydoc_free(d);
		return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory", name);
	}
	yaml_parser_set_input_string(&p, (const unsigned char *)data, len);
	enum ts_status st = TS_OK;
	int docs = 0;
	size_t nodes = 0;
	for (;;) {
		yaml_event_t ev;
		st = next_event(&p, &ev, name, e);
		if (st)
			break;
		yaml_event_type_t t = ev.type;
		if (t == YAML_STREAM_END_EVENT) {
			yaml_event_delete(&ev);
			break;
		}
		if (t == YAML_DOCUMENT_START_EVENT) {
			if (++docs > 1)
				st = ts_err_at(e, TS_ERR_INPUT, name, (int)ev.start_mark.line + 1,
					       (int)ev.start_mark.column + 1,
					       "more than one YAML document; expected one");
		} else if (t != YAML_STREAM_START_EVENT && t != YAML_DOCUMENT_END_EVENT) {
			st = parse_node(&p, &ev, name, 0, &nodes, &d->root, e);
		}
		yaml_event_delete(&ev);
		if (st)
			break;
	}
	yaml_parser_delete(&p);
	if (st) {
		ts_ydoc_free(d);
		return st;
	}
	*out = d;
	return TS_OK;
}

enum ts_status ts_ydoc_load(const char *path, struct ts_ydoc **out, struct ts_err *e)
{
	char *buf;
	size_t len;
	*out = NULL;
	enum ts_status st = ts_read_file(path, &buf, &len, e);
	if (st)
		return st;
	st = ts_ydoc_parse(path, buf, len, out, e);
	free(buf);
	return st;
}
