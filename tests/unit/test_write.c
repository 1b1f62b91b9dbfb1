/* test_write.c - the file writer (write.c): atomic replacement, links
 * written through, refusals, the table of temporaries, --out sets swapped
 * in whole; everything in a scratch directory of its own. */
#include "check.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trainsim/trainsim.h"

static char dir[64];
static struct ts_tmp_table tmps;

/* @p = dir/@name */
static const char *at(char *p, size_t n, const char *name)
{
	snprintf(p, n, "%s/%s", dir, name);
	return p;
}

/* The entries of @path other than . and .., sorted, space-separated. */
static const char *entries(const char *path)
{
	static char out[1024];
	char names[32][256];
	int n = 0;
	DIR *d = opendir(path);
	struct dirent *de;
	while (d && (de = readdir(d)) && n < 32)
		if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
			snprintf(names[n++], sizeof names[0], "%s", de->d_name);
	if (d)
		closedir(d);
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
			char t[256];
			memcpy(t, names[j], sizeof t);
			memcpy(names[j], names[j - 1], sizeof t);
			memcpy(names[j - 1], t, sizeof t);
		}
	out[0] = '\0';
	for (int i = 0; i < n; i++) {
		size_t l = strlen(out);
		snprintf(out + l, sizeof out - l, "%s%s", i ? " " : "", names[i]);
	}
	return out;
}

static const char *slurp(const char *path)
{
	static char buf[256];
	FILE *f = fopen(path, "rb");
	size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
	if (f)
		fclose(f);
	buf[n] = '\0';
	return f ? buf : "(none)";
}

static int table_empty(void)
{
	for (int i = 0; i < TS_TMP_SLOTS; i++)
		if (tmps.kind[i])
			return 0;
	return 1;
}

static void put(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	CHECK(f != NULL, "cannot write %s", path);
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

static void file_checks(void)
{
	char p[256], q[256], want[512];
	struct ts_err e;

	/* a new name: the bytes, mode 0666 less the umask 022 = 0644, no
	 * temporary left, nothing left in the table */
	ts_err_init(&e);
	CHECK(ts_write_file(at(p, sizeof p, "new.csv"), "a,b\n", 4, &tmps, &e) == TS_OK, "new: %s",
	      e.msg);
	CHECK_STR(slurp(p), "a,b\n", "new: content");
	struct stat st;
	CHECK(stat(p, &st) == 0 && (st.st_mode & 07777) == 0644, "new: mode %o, want 644",
	      (unsigned)(st.st_mode & 07777));
	CHECK_STR(entries(dir), "new.csv", "new: only the file");
	CHECK(table_empty(), "new: table empty");

	/* a regular file replaced keeps its permissions (0600) */
	chmod(p, 0600);
	ts_err_init(&e);
	CHECK(ts_write_file(p, "c\n", 2, &tmps, &e) == TS_OK, "replace: %s", e.msg);
	CHECK_STR(slurp(p), "c\n", "replace: content");
	CHECK(stat(p, &st) == 0 && (st.st_mode & 07777) == 0600, "replace: mode %o, want 600",
	      (unsigned)(st.st_mode & 07777));

	/* a chain of links is written through to the file at its end, a
	 * dangling link to the name it points to; the links stay */
	CHECK(symlink("new.csv", at(q, sizeof q, "l1")) == 0, "symlink l1");
	CHECK(symlink("l1", at(q, sizeof q, "l2")) == 0, "symlink l2");
	ts_err_init(&e);
	CHECK(ts_write_file(q, "d\n", 2, &tmps, &e) == TS_OK, "chain: %s", e.msg);
	CHECK_STR(slurp(p), "d\n", "chain: the file at its end");
	struct stat lst;
	CHECK(lstat(q, &lst) == 0 && S_ISLNK(lst.st_mode), "chain: l2 still a link");
	CHECK(symlink("made.csv", at(q, sizeof q, "dangling")) == 0, "symlink dangling");
	ts_err_init(&e);
	CHECK(ts_write_file(q, "e\n", 2, &tmps, &e) == TS_OK, "dangling: %s", e.msg);
	CHECK_STR(slurp(at(p, sizeof p, "made.csv")), "e\n", "dangling: the named file made");
	CHECK_STR(entries(dir), "dangling l1 l2 made.csv new.csv", "links: nothing else");

	/* a loop of links, a directory, a name ending in '/', a missing
	 * directory: refused, nothing made */
	CHECK(symlink("loop", at(q, sizeof q, "loop")) == 0, "symlink loop");
	ts_err_init(&e);
	CHECK(ts_write_file(q, "x", 1, &tmps, &e) == TS_ERR_IO, "loop: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: cannot write: Too many levels of symbolic links", q);
	CHECK_STR(e.msg, want, "loop: message");
	CHECK(mkdir(at(q, sizeof q, "d"), 0777) == 0, "mkdir d");
	ts_err_init(&e);
	CHECK(ts_write_file(q, "x", 1, &tmps, &e) == TS_ERR_IO, "dir: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: is a directory (expected a file name, a FIFO or a terminal)", q);
	CHECK_STR(e.msg, want, "dir: message");
	CHECK_STR(entries(q), "", "dir: nothing written into it");
	ts_err_init(&e);
	CHECK(ts_write_file(at(q, sizeof q, "d/"), "x", 1, &tmps, &e) == TS_ERR_IO, "slash: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: names a directory (expected a file name)", q);
	CHECK_STR(e.msg, want, "slash: message");
	ts_err_init(&e);
	CHECK(ts_write_file(at(q, sizeof q, "none/x.csv"), "x", 1, &tmps, &e) == TS_ERR_IO,
	      "missing dir: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: cannot write: No such file or directory", q);
	CHECK_STR(e.msg, want, "missing dir: message");
	CHECK_STR(entries(dir), "d dangling l1 l2 loop made.csv new.csv", "refusals: nothing made");
	CHECK(table_empty(), "refusals: table empty");

	/* a full table: the write is refused before a temporary is made */
	for (int i = 0; i < TS_TMP_SLOTS; i++) {
		snprintf(tmps.path[i], sizeof tmps.path[i], "%s/noted%d", dir, i);
		tmps.kind[i] = TS_TMP_FILE;
	}
	ts_err_init(&e);
	CHECK(ts_write_file(at(p, sizeof p, "full.csv"), "x", 1, &tmps, &e) == TS_ERR_IO,
	      "full: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: cannot write: more than %d temporary files at once", p,
		 TS_TMP_SLOTS);
	CHECK_STR(e.msg, want, "full: message");
	CHECK_STR(entries(dir), "d dangling l1 l2 loop made.csv new.csv", "full: nothing made");
	ts_tmp_table_remove_all(&tmps);
	CHECK(table_empty(), "full: emptied");

	rmdir(at(p, sizeof p, "d"));
	const char *names[] = {"new.csv", "l1", "l2", "dangling", "made.csv", "loop"};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		unlink(at(p, sizeof p, names[i]));
}

/* What a signal handler does: every noted file, then the directories
 * (here noted parent first, so the deeper one goes in a later pass). */
static void table_checks(void)
{
	char p[256];
	ts_tmp_table_init(&tmps);
	mkdir(at(p, sizeof p, "a"), 0777);
	mkdir(at(p, sizeof p, "a/b"), 0777);
	put(at(p, sizeof p, "a/x"), "1");
	put(at(p, sizeof p, "a/b/y"), "2");
	const char *noted[] = {"a", "a/x", "a/b", "a/b/y", "a/gone"};
	for (int i = 0; i < 5; i++) {
		at(tmps.path[i], sizeof tmps.path[i], noted[i]);
		tmps.kind[i] = i == 0 || i == 2 ? TS_TMP_DIR : TS_TMP_FILE;
	}
	ts_tmp_table_remove_all(&tmps);
	CHECK_STR(entries(dir), "", "table: everything noted removed");
	CHECK(table_empty(), "table: emptied");
}

static void set_checks(void)
{
	char d[256], p[512], want[1024];
	struct ts_err e;
	struct ts_outdir *od = NULL;
	at(d, sizeof d, "set");

	/* a new set: staged beside DIR (noted, with the lock), swapped in */
	ts_err_init(&e);
	CHECK(ts_outdir_begin(d, &tmps, &od, &e) == TS_OK && od, "begin: %s", e.msg);
	if (!od)
		return;
	CHECK(!table_empty(), "begin: staging and lock noted");
	CHECK(strncmp(entries(dir), ".set.", 5) == 0, "begin: staged beside: %s", entries(dir));
	CHECK(ts_outdir_path(od, "summary.json", p, sizeof p, &e) == TS_OK, "path: %s", e.msg);
	CHECK(ts_write_file(p, "{}\n", 3, &tmps, &e) == TS_OK, "write summary: %s", e.msg);
	CHECK(ts_outdir_path(od, "sub/p.svg", p, sizeof p, &e) == TS_OK, "sub path: %s", e.msg);
	CHECK(ts_write_file(p, "<svg/>", 6, &tmps, &e) == TS_OK, "write sub: %s", e.msg);
	ts_err_init(&e);
	CHECK(ts_outdir_path(od, "../x.svg", p, sizeof p, &e) == TS_ERR_INPUT, "..: TS_ERR_INPUT");
	snprintf(want, sizeof want, "../x.svg: a file of --out %s may not leave it ('..'; give an "
				    "absolute path)", d);
	CHECK_STR(e.msg, want, "..: message");
	ts_err_init(&e);
	CHECK(ts_outdir_path(od, "/x.svg", p, sizeof p, &e) == TS_ERR_INPUT, "absolute: TS_ERR_INPUT");
	CHECK(access(d, F_OK) != 0, "before commit: no DIR yet");
	CHECK(ts_outdir_commit(od, &e) == TS_OK, "commit: %s", e.msg);
	CHECK_STR(entries(dir), "set", "commit: no staging or lock beside");
	CHECK_STR(entries(d), "sub summary.json", "commit: the set");
	CHECK_STR(slurp(at(p, sizeof p, "set/sub/p.svg")), "<svg/>", "commit: the picture");
	CHECK(table_empty(), "commit: table empty");

	/* abort: the previous set as it was */
	ts_err_init(&e);
	CHECK(ts_outdir_begin(d, &tmps, &od, &e) == TS_OK && od, "begin 2: %s", e.msg);
	if (!od)
		return;
	CHECK(ts_outdir_path(od, "x.csv", p, sizeof p, &e) == TS_OK, "path 2: %s", e.msg);
	CHECK(ts_write_file(p, "x\n", 2, &tmps, &e) == TS_OK, "write 2: %s", e.msg);
	ts_outdir_abort(od);
	CHECK_STR(entries(dir), "set", "abort: nothing beside");
	CHECK_STR(entries(d), "sub summary.json", "abort: the previous set");
	CHECK(table_empty(), "abort: table empty");

	/* a second set replaces the first whole, keeping DIR's mode 0750 */
	chmod(d, 0750);
	ts_err_init(&e);
	CHECK(ts_outdir_begin(d, &tmps, &od, &e) == TS_OK && od, "begin 3: %s", e.msg);
	if (!od)
		return;
	CHECK(ts_outdir_path(od, "y.csv", p, sizeof p, &e) == TS_OK, "path 3: %s", e.msg);
	CHECK(ts_write_file(p, "y\n", 2, &tmps, &e) == TS_OK, "write 3: %s", e.msg);
	CHECK(ts_outdir_commit(od, &e) == TS_OK, "commit 3: %s", e.msg);
	CHECK_STR(entries(d), "y.csv", "commit 3: only the new set");
	struct stat st;
	CHECK(stat(d, &st) == 0 && (st.st_mode & 07777) == 0750, "commit 3: mode %o, want 750",
	      (unsigned)(st.st_mode & 07777));
	CHECK_STR(entries(dir), "set", "commit 3: nothing beside");

	/* a directory with a file trainsim does not write: refused, untouched */
	put(at(p, sizeof p, "set/notes.txt"), "mine");
	ts_err_init(&e);
	CHECK(ts_outdir_begin(d, &tmps, &od, &e) == TS_ERR_IO && !od, "foreign: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: holds 'notes.txt', which trainsim does not write; --out "
				    "replaces the whole directory (expected only *.json, *.csv, "
				    "*.svg, *.png and *.pdf files)", d);
	CHECK_STR(e.msg, want, "foreign: message");
	CHECK_STR(entries(d), "notes.txt y.csv", "foreign: untouched");
	CHECK_STR(entries(dir), "set", "foreign: no lock or staging left");
	CHECK(table_empty(), "foreign: table empty");

	/* a file is no directory */
	ts_err_init(&e);
	CHECK(ts_outdir_begin(at(p, sizeof p, "set/y.csv"), &tmps, &od, &e) == TS_ERR_IO && !od,
	      "file: TS_ERR_IO");
	snprintf(want, sizeof want, "%s: not a directory (--out needs a directory name)", p);
	CHECK_STR(e.msg, want, "file: message");

	unlink(at(p, sizeof p, "set/notes.txt"));
	unlink(at(p, sizeof p, "set/y.csv"));
	rmdir(d);
}

int main(void)
{
	check_traps();
	umask(022);
	snprintf(dir, sizeof dir, "/tmp/trainsim_write_XXXXXX");
	if (!mkdtemp(dir)) {
		CHECK(0, "cannot make a scratch directory: %s", strerror(errno));
		return check_done("write");
	}
	ts_tmp_table_init(&tmps);
	file_checks();
	table_checks();
	set_checks();
	CHECK_STR(entries(dir), "", "the scratch directory is empty at the end");
	rmdir(dir);
	return check_done("write");
}
