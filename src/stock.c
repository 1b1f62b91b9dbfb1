/* stock.c - the stock: a search path of directories of vehicle files
 * (DIR/ID.yaml) and every vehicle or train file read, each once, looked up
 * by id or by path; the middle stage of the rolling stock. */
#include <ctype.h>
#include <errno.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "internal.h"
#include "stock_private.h"

/* One file the stock has read, known by its device and inode (one file is
 * one entry, however its path is written): a vehicle, found by its id in a
 * directory or named by its path, or a train file named in a spec. */
struct stock_file {
	dev_t dev;
	ino_t ino;
	int by_id;                /* found as DIR/ID.yaml of the search path */
	struct ts_vehicle *v;     /* a vehicle file, or */
	struct ts_train *t;       /* a train file: its consist, owning its own vehicles */
};

struct ts_stock {
	char **dirs;
	size_t ndirs;
	size_t n;
	struct stock_file *f;
	int depth;                /* train files being read, one named within another */
};

/* train files named within train files: deeper than this is a loop */
#define STOCK_MAX_DEPTH 8

struct ts_stock *ts_stock_open_path(const char *const *dirs, size_t ndirs)
{
	struct ts_stock *s = calloc(1, sizeof *s);
	if (!s || !(s->dirs = calloc(ndirs ? ndirs : 1, sizeof *s->dirs))) {
		free(s);
		return NULL;
	}
	for (size_t i = 0; i < ndirs; i++) {
		/* "stock/" is "stock": DIR/ID.yaml without a doubled '/' */
		size_t l = strlen(dirs[i]);
		while (l > 1 && dirs[i][l - 1] == '/')
			l--;
		/* "" is the working directory, as in PATH, not "/ID.yaml" */
		char *d = l ? strndup(dirs[i], l) : strdup(".");
		if (!d) {
			ts_stock_free(s);
			return NULL;
		}
		/* a directory named twice keeps its first place */
		int again = 0;
		for (size_t k = 0; k < s->ndirs && !again; k++)
			again = !strcmp(s->dirs[k], d);
		if (again)
			free(d);
		else
			s->dirs[s->ndirs++] = d;
	}
	return s;
}

struct ts_stock *ts_stock_open(const char *dir)
{
	return ts_stock_open_path(&dir, 1);
}

void ts_stock_free(struct ts_stock *s)
{
	if (!s)
		return;
	/* the trains first: they borrow vehicles of other entries */
	for (size_t i = 0; i < s->n; i++)
		ts_train_free(s->f[i].t);
	for (size_t i = 0; i < s->n; i++) {
		ts_vehicle_free(s->f[i].v);
	}
	free(s->f);
	for (size_t i = 0; i < s->ndirs; i++)
		free(s->dirs[i]);
	free(s->dirs);
	free(s);
}

size_t ts_stock_dirs(const struct ts_stock *s, const char *const **dirs)
{
	*dirs = (const char *const *)s->dirs;
	return s->ndirs;
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

size_t ts_stock_ids(const struct ts_stock *s, char ***ids)
{
	*ids = NULL;
	size_t n = 0, cap = 0;
	char **list = NULL;
	int full = 0; /* out of memory: the list is what was read */
	for (size_t k = 0; k < s->ndirs && !full; k++) {
		DIR *dd = opendir(s->dirs[k]);
		if (!dd)
			continue;
		struct dirent *de;
		while (!full && (de = readdir(dd))) {
			size_t l = strlen(de->d_name);
			if (l <= 5 || strcmp(de->d_name + l - 5, ".yaml"))
				continue;
			if (TS_GROW(list, cap, n + 1, 16)) {
				full = 1;
				break;
			}
			if (!(list[n] = strndup(de->d_name, l - 5)))
				full = 1;
			else
				n++;
		}
		closedir(dd);
	}
	if (n) {
		/* an id in two directories is one id (the first one wins) */
		qsort(list, n, sizeof *list, cmp_str);
		size_t m = 0;
		for (size_t i = 0; i < n; i++) {
			if (m && !strcmp(list[m - 1], list[i]))
				free(list[i]);
			else
				list[m++] = list[i];
		}
		n = m;
	}
	*ids = list;
	return n;
}

static int valid_id(const char *id)
{
	if (!*id || strlen(id) >= 64)
		return 0;
	for (const char *c = id; *c; c++)
		if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-')
			return 0;
	return 1;
}

static int ends_with(const char *s, const char *end)
{
	size_t l = strlen(s), m = strlen(end);
	return l > m && !strcmp(s + l - m, end);
}

int ts_stock_is_path(const char *s)
{
	return strchr(s, '/') || ends_with(s, ".yaml") || ends_with(s, ".yml") ||
	       ends_with(s, ".json");
}

enum ts_status ts_stock_file(struct ts_stock *s, const char *path, int any, int by_id,
			     struct ts_vehicle **v, struct ts_train **t, int *at_path,
			     struct ts_err *e)
{
	*v = NULL;
	*t = NULL;
	*at_path = 0;
	struct stat sb;
	if (stat(path, &sb)) {
		*at_path = 1;
		return ts_err_set(e, TS_ERR_INPUT, "cannot open '%s': %s", path, strerror(errno));
	}
	/* a directory, a device or a pipe is no vehicle (and /dev/stdin would
	 * wait for ever) */
	if (!S_ISREG(sb.st_mode)) {
		*at_path = 1;
		return ts_err_set(e, TS_ERR_INPUT, "'%s' is not a regular file (%s; expected a "
				  "vehicle or train file)", path, ts_file_kind((unsigned)sb.st_mode));
	}
	for (size_t i = 0; i < s->n; i++) {
		struct stock_file *f = &s->f[i];
		if (f->dev != sb.st_dev || f->ino != sb.st_ino)
			continue;
		if (f->t && !any) {
			*at_path = 1;
			return ts_err_set(e, TS_ERR_INPUT, "'%s' is a train file, not a vehicle", path);
		}
		f->by_id |= by_id;
		*v = f->v;
		*t = f->t;
		return TS_OK;
	}
	struct ts_ydoc *d;
	enum ts_status st = ts_ydoc_load(path, &d, e);
	if (st)
		return st;
	enum ts_format fmt = ts_import_detect(d);
	const struct ts_ynode *r = d->root;
	int train = !by_id && (fmt == TS_FMT_RTK_STOCK || fmt == TS_FMT_OSRD_STOCK ||
			       (r && r->kind == TS_Y_MAP && ts_y_get(r, "consist")));
	struct ts_vehicle *nv = NULL;
	struct ts_train *nt = NULL;
	if (train && !any) {
		*at_path = 1;
		st = ts_err_set(e, TS_ERR_INPUT, "'%s' is a train file, not a vehicle", path);
	} else if (any && !train && fmt != TS_FMT_TRAINSIM) {
		st = ts_err_at(e, TS_ERR_INPUT, path, 1, 1,
			       "this is %s, not a train or a vehicle (expected a trainsim vehicle or "
			       "train file, or railtoolkit or OSRD rolling stock)", ts_format_name(fmt));
	} else if (train && s->depth >= STOCK_MAX_DEPTH) {
		*at_path = 1;
		st = ts_err_set(e, TS_ERR_INPUT, "train files are named within one another more than "
			        "%d deep at '%s' (does a train file name itself?)", STOCK_MAX_DEPTH,
			        path);
	} else if (train) {
		s->depth++;
		st = ts_train_read_doc(s, d, &nt, e);
		s->depth--;
	} else if (!(nv = calloc(1, sizeof *nv))) {
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	} else {
		snprintf(nv->file, sizeof nv->file, "%s", path);
		st = ts_vehicle_read(d, r, 1, nv, e);
	}
	ts_ydoc_free(d);
	struct stock_file *nf = st ? NULL : realloc(s->f, (s->n + 1) * sizeof *nf);
	if (!st && !nf)
		st = ts_err_set(e, TS_ERR_NOMEM, "out of memory");
	if (st) {
		ts_vehicle_free(nv);
		ts_train_free(nt);
		return st;
	}
	s->f = nf;
	s->f[s->n++] = (struct stock_file){sb.st_dev, sb.st_ino, by_id, nv, nt};
	*v = nv;
	*t = nt;
	return TS_OK;
}

/* "no ID.yaml in A, B or C" (or "no A/ID.yaml" for one directory) */
static void searched(const struct ts_stock *s, const char *id, char *buf, size_t n)
{
	if (s->ndirs == 1) {
		snprintf(buf, n, "no %s/%s.yaml", s->dirs[0], id);
		return;
	}
	snprintf(buf, n, "no %s.yaml in ", id);
	for (size_t k = 0; k < s->ndirs; k++) {
		size_t l = strlen(buf);
		snprintf(buf + l, n - l, "%s%s", k == 0 ? "" : k + 1 == s->ndirs ? " or " : ", ",
			 s->dirs[k]);
	}
}

static enum ts_status unknown_vehicle(const struct ts_stock *s, const char *id, struct ts_err *e)
{
	if (s->ndirs == 0)
		return ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s' (the stock has no directory "
				  "to look in; expected the path of a vehicle file)", id);
	char **ids;
	size_t n = ts_stock_ids(s, &ids);
	const char *dym = ts_did_you_mean(id, (const char *const *)ids, n);
	char list[512] = "", where[1024];
	for (size_t i = 0; i < n; i++) {
		size_t l = strlen(list);
		snprintf(list + l, sizeof list - l, "%s%s", i ? ", " : "", ids[i]);
	}
	searched(s, id, where, sizeof where);
	if (dym && s->ndirs == 1)
		ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s' (did you mean '%s'?)", id, dym);
	else if (dym)
		ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s': %s (did you mean '%s'?)", id, where,
			   dym);
	else if (n)
		ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s': %s (expected one of: %s)", id, where,
			   list);
	else if (s->ndirs == 1)
		ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s': %s (%s holds no vehicle files "
			   "ID.yaml)", id, where, s->dirs[0]);
	else
		ts_err_set(e, TS_ERR_INPUT, "unknown vehicle '%s': %s (none of them holds vehicle "
			   "files ID.yaml)", id, where);
	for (size_t i = 0; i < n; i++)
		free(ids[i]);
	free(ids);
	return TS_ERR_INPUT;
}

enum ts_status ts_stock_lookup(struct ts_stock *s, const char *id, const struct ts_vehicle **out,
			       int *at_path, struct ts_err *e)
{
	*out = NULL;
	*at_path = 0;
	struct ts_vehicle *v;
	struct ts_train *t;
	if (ts_stock_is_path(id)) {
		enum ts_status st = ts_stock_file(s, id, 0, 0, &v, &t, at_path, e);
		*out = v;
		return st;
	}
	for (size_t i = 0; i < s->n; i++)
		if (s->f[i].by_id && !strcmp(s->f[i].v->id, id)) {
			*out = s->f[i].v;
			return TS_OK;
		}
	/* the first directory that holds ID.yaml, whatever the file holds */
	for (size_t k = 0; k < s->ndirs && valid_id(id); k++) {
		char path[1024];
		snprintf(path, sizeof path, "%s/%s.yaml", s->dirs[k], id);
		/* looked at, not opened: opening a FIFO would wait for a writer */
		struct stat sb;
		if (stat(path, &sb))
			continue;
		enum ts_status st = ts_stock_file(s, path, 0, 1, &v, &t, at_path, e);
		*out = v;
		return st;
	}
	*at_path = 1;
	return unknown_vehicle(s, id, e);
}

enum ts_status ts_stock_find(struct ts_stock *s, const char *id, const struct ts_vehicle **out,
			     struct ts_err *e)
{
	int at_path;
	return ts_stock_lookup(s, id, out, &at_path, e);
}
