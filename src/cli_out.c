/* cli_out.c - where the command's files go: the one table of temporary
 * files and directories, which SIGINT, SIGTERM and SIGHUP empty before the
 * process ends, and the writes and --out sets that fill it. */
#include <signal.h>
#include <string.h>

#include "cli.h"

/* The library keeps no state of its own: this table is the program's,
 * and every write of the command notes its temporaries here
 * (ts_write_file, ts_plot_*, ts_outdir_*), so the handler finds them. */
static struct ts_tmp_table tmps;

struct ts_tmp_table *cli_tmps(void)
{
	return &tmps;
}

/* Runs in whichever thread the signal hits; ts_tmp_table_remove_all only
 * calls unlink and rmdir.  SA_RESETHAND has put the default action back,
 * so the signal raised again (pending until the handler returns) ends the
 * process as it would have, status 128+N. */
static void on_signal(int sig)
{
	ts_tmp_table_remove_all(&tmps);
	raise(sig);
}

void cli_signals_init(void)
{
	static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
	ts_tmp_table_init(&tmps);
	for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
		struct sigaction old, sa;
		/* a signal ignored from the start (nohup, a background job of a
		 * script) stays ignored */
		if (sigaction(sigs[i], NULL, &old) || old.sa_handler == SIG_IGN)
			continue;
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = on_signal;
		sigemptyset(&sa.sa_mask);
		sa.sa_flags = SA_RESETHAND;
		sigaction(sigs[i], &sa, NULL);
	}
}

enum ts_status cli_write(const struct ts_buf *b, const char *path, struct ts_err *e)
{
	if (b->failed)
		return ts_err_set(e, TS_ERR_NOMEM, "%s: out of memory while formatting", path);
	return ts_write_file(path, b->data ? b->data : "", b->len, &tmps, e);
}

int cli_in_set(const char *outdir, const char *name)
{
	return outdir && name[0] != '/';
}

void cli_add_plot_outputs(struct cli_output *outs, size_t *n_outs, const char *outdir,
			  const char *const *plots, int n)
{
	for (int i = 0; i < n; i++) {
		struct cli_output o = {plots[i], cli_in_set(outdir, plots[i]), NULL};
		outs[(*n_outs)++] = o;
	}
}

/* Output @o at @path: its text, or the command's picture */
static enum ts_status write_one(const struct cli_output *o, const char *path, cli_draw draw,
				const void *arg, struct ts_err *e)
{
	return o->text ? cli_write(o->text, path, e) : draw(path, arg, e);
}

int cli_write_outputs(struct ts_outdir **od, const struct cli_output *outs, size_t n,
		      cli_draw draw, const void *arg)
{
	struct ts_err e;
	ts_err_init(&e);
	char path[4096];
	for (size_t i = 0; *od && i < n; i++) {
		if (!outs[i].in_set)
			continue;
		if (ts_outdir_path(*od, outs[i].name, path, sizeof path, &e) ||
		    write_one(&outs[i], path, draw, arg, &e)) {
			int rc = cli_fail(&e);
			ts_outdir_abort(*od);
			*od = NULL;
			return rc;
		}
	}
	if (*od) {
		enum ts_status st = ts_outdir_commit(*od, &e);
		*od = NULL;
		if (st)
			return cli_fail(&e);
	}
	for (size_t i = 0; i < n; i++)
		if (!outs[i].in_set && write_one(&outs[i], outs[i].name, draw, arg, &e))
			return cli_fail(&e);
	return 0;
}
