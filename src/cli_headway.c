/* cli_headway.c - `trainsim headway`: the least headway between trains on
 * a line with signals, from each train's blocking times (blocking.c): for
 * one train behind another, or as a table of every pair of a set. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_sim.h"

static const char usage[] =
	"Usage: trainsim headway --route FILE --train A --train B [--reverse]\n"
	"                        [--from STOP] [--to STOP] [--stops A,B,C] [--json]\n"
	"       trainsim headway --route FILE --trains A,B,C ... [--json]\n"
	"The least headway between trains on a line with signals: the least time\n"
	"between the departures of a leading train and a following one such that\n"
	"the following train's blocking time of no block section begins before the\n"
	"leading train's ends (blocking times as `trainsim run --blocking`: Pachl,\n"
	"UIC 406, from the route's `signals:` and `blocking:`).  Both run the route\n"
	"from its first stop (or --from) at their minimum running time; the block\n"
	"section that sets the headway is named.  For two trains alike the headway\n"
	"is the largest blocking time.\n"
	"\n"
	"  --route FILE          route file with signals (routes/*.yaml)\n"
	"  --train SPEC          the leading train, then the following one (twice)\n"
	"  --trains A;B;C        instead: a table of the headway of every train behind\n"
	"                        every other (and behind itself); specs separated by ';'\n"
	"  --reverse, --from STOP, --to STOP, --stops A,B,C\n"
	"                        as for `trainsim run`\n"
	"  --json                one JSON object on stdout\n"
	"  --stock DIR, --adhesion A, --tractive-effort F, --gravity G, --curve-model M,\n"
	"  --exact-gradient, --mass-model M, --rtol R, --min-start-acceleration A\n"
	"                        as for `trainsim run`\n";

enum { OPT_ROUTE = OPT_CMD_BASE, OPT_HW_TRAIN, OPT_TRAINS };

#define MAX_TRAINS 32

struct args {
	struct cli_common c;
	struct ts_sim_opts so;
	const char *route;
	const char *spec[MAX_TRAINS];
	size_t nspec;
	int table;
	char *trains;            /* --trains, split in place */
};

static int add_spec(struct args *a, const char *s)
{
	if (a->nspec == MAX_TRAINS)
		return cli_usage("headway", "at most %d trains", MAX_TRAINS);
	if (!s[0])
		return cli_usage("headway", "a train spec is empty");
	a->spec[a->nspec++] = s;
	return 0;
}

static int parse(int argc, char **argv, struct args *a)
{
	static const struct option opts[] = {
		/* before the common --train, which takes one train: here two */
		{"train", required_argument, NULL, OPT_HW_TRAIN},
		CLI_COMMON_OPTIONS,
		{"route", required_argument, NULL, OPT_ROUTE},
		{"trains", required_argument, NULL, OPT_TRAINS},
		{"reverse", no_argument, NULL, OPT_REVERSE},
		{"from", required_argument, NULL, OPT_FROM_STOP},
		{"to", required_argument, NULL, OPT_TO_STOP},
		{"stops", required_argument, NULL, OPT_STOPS},
		CLI_SIM_OPTIONS,
		{NULL, 0, NULL, 0}};
	struct ts_sim_opts so = TS_SIM_OPTS_INIT;
	memset(a, 0, sizeof *a);
	cli_common_init(&a->c, "headway");
	a->so = so;
	int opt, rc;
	optind = 1;
	while ((opt = cli_next_option(&a->c, argc, argv, opts)) != -1) {
		if (opt == CLI_OPT_ERROR)
			return EXIT_USAGE;
		switch (opt) {
		case OPT_ROUTE:
			a->route = optarg;
			break;
		case OPT_HW_TRAIN:
			if (a->table)
				return cli_usage("headway", "--train and --trains do not go together");
			if (a->nspec == 2)
				return cli_usage("headway", "--train given three times (expected the "
						 "leading and the following train; --trains for a "
						 "table)");
			if ((rc = add_spec(a, optarg)))
				return rc;
			break;
		case OPT_TRAINS:
			if (a->nspec)
				return cli_usage("headway", "--train and --trains do not go together");
			a->table = 1;
			free(a->trains);
			if (!(a->trains = strdup(optarg)))
				return cli_usage("headway", "out of memory");
			for (char *p = a->trains, *q;; p = q + 1) {
				q = strchr(p, ';');
				if (q)
					*q = '\0';
				if ((rc = add_spec(a, p)))
					return rc;
				if (!q)
					break;
			}
			break;
		default:
			if (cli_sim_option("headway", opt, optarg, &a->so) != 1)
				return EXIT_USAGE;
		}
	}
	if (a->c.help) {
		fputs(usage, stdout);
		return 0;
	}
	if (optind < argc)
		return cli_usage("headway", "unexpected argument '%s'", argv[optind]);
	if (!a->route)
		return cli_usage("headway", "missing --route FILE");
	if (!a->table && a->nspec != 2)
		return cli_usage("headway", "give --train twice (the leading and the following "
				 "train), or --trains A;B;C for a table");
	a->so.phys = a->c.phys;
	return 0;
}

static void text_pair(struct ts_buf *b, const struct ts_route *rt, const struct ts_train *lead,
		      const struct ts_train *follow, const struct ts_blocking *bl,
		      const struct ts_blocking *bf, const struct ts_headway *h)
{
	const struct ts_block *c = &bl->blocks[h->critical];
	const struct ts_block *cf = NULL;
	for (size_t j = 0; j < bf->nblocks; j++)
		if (bf->blocks[j].entry == c->entry)
			cf = &bf->blocks[j];
	char name[160], clock[32];
	ts_block_name(name, sizeof name, rt, c);
	ts_clock(clock, sizeof clock, h->headway_s);
	ts_buf_printf(b, "leading        %s (%.1f t, %.1f m)\n", lead->spec, lead->mass_kg / 1000,
		      lead->length_m);
	ts_buf_printf(b, "following      %s (%.1f t, %.1f m)\n", follow->spec,
		      follow->mass_kg / 1000, follow->length_m);
	ts_buf_printf(b, "headway        %.1f s (%s), set by block %s (%.3f to %.3f km): the "
			 "leading train's blocking time there ends %.1f s after its departure, the "
			 "following train's begins %.1f s after its own\n", h->headway_s, clock, name,
		      ts_route_chainage(rt, c->from_m) / 1000, ts_route_chainage(rt, c->to_m) / 1000,
		      c->end_s, cf ? cf->start_s : NAN);
	ts_buf_printf(b, "blocks         %zu used by both and cleared\n", h->nshared);
}

static void json_pair(struct ts_json *j, const struct ts_route *rt, const char *lead,
		      const char *follow, const struct ts_blocking *bl,
		      const struct ts_blocking *bf, const struct ts_headway *h)
{
	const struct ts_block *c = &bl->blocks[h->critical];
	char name[160];
	ts_block_name(name, sizeof name, rt, c);
	double fs = NAN;
	for (size_t k = 0; k < bf->nblocks; k++)
		if (bf->blocks[k].entry == c->entry)
			fs = bf->blocks[k].start_s;
	ts_json_open(j, NULL, '{');
	ts_json_str(j, "leading", lead);
	ts_json_str(j, "following", follow);
	ts_json_num(j, "headway_s", h->headway_s);
	ts_json_str(j, "critical_block", name);
	ts_json_num(j, "critical_from_chainage_m", ts_route_chainage(rt, c->from_m));
	ts_json_num(j, "critical_to_chainage_m", ts_route_chainage(rt, c->to_m));
	ts_json_num(j, "leading_end_s", c->end_s);
	ts_json_num(j, "following_start_s", fs);
	ts_json_int(j, "shared_blocks", (long)h->nshared);
	ts_json_close(j, '}');
}

/* The headway table: rows the leading train, columns the following one */
static void text_table(struct ts_buf *b, const struct args *a, struct ts_train **t,
		       const struct ts_headway *h)
{
	size_t n = a->nspec;
	ts_buf_printf(b, "headways in s (rows: the leading train, columns: the following one)\n");
	for (size_t i = 0; i < n; i++)
		ts_buf_printf(b, "  %c = %s (%.1f t, %.1f m)\n", (int)('A' + i), t[i]->spec,
			      t[i]->mass_kg / 1000, t[i]->length_m);
	ts_buf_printf(b, "\n%-8s", "");
	for (size_t j = 0; j < n; j++)
		ts_buf_printf(b, " %8c", (int)('A' + j));
	ts_buf_printf(b, "\n");
	for (size_t i = 0; i < n; i++) {
		ts_buf_printf(b, "%-8c", (int)('A' + i));
		for (size_t j = 0; j < n; j++)
			ts_buf_printf(b, " %8.1f", h[i * n + j].headway_s);
		ts_buf_printf(b, "\n");
	}
}

int cmd_headway(int argc, char **argv)
{
	struct args a;
	int rc = parse(argc, argv, &a);
	if (rc || a.c.help) {
		free(a.trains);
		return rc;
	}
	struct ts_err e;
	ts_err_init(&e);
	size_t n = a.nspec;
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t[MAX_TRAINS] = {0};
	struct ts_blocking bk[MAX_TRAINS];
	memset(bk, 0, sizeof bk);
	struct ts_headway *h = calloc(n * n, sizeof *h);
	struct ts_buf out = TS_BUF_INIT;
	if (!h) {
		ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	if (cli_route_open(&a.c, a.route, &rt, &e) || !(stock = cli_stock_open(&a.c, &e))) {
		rc = cli_fail(&e);
		goto done;
	}
	if (rt->nsignals < 2) {
		ts_err_set(&e, TS_ERR_INPUT, "route '%s' (%s) has %zu signal%s facing the direction "
			   "of travel, so no block section and no headway (expected `signals:` in "
			   "the route file; docs/FORMATS.md)", rt->name, rt->file, rt->nsignals,
			   rt->nsignals == 1 ? "" : "s");
		rc = cli_fail(&e);
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		if (ts_train_build(stock, a.spec[i], &t[i], &e) ||
		    ts_blocking_run(rt, t[i], &a.so, &bk[i], NULL, &e)) {
			rc = cli_fail(&e);
			goto done;
		}
	}
	/* every pair: with --train the second behind the first */
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++) {
			if (!a.table && !(i == 0 && j == 1))
				continue;
			if (ts_headway(&bk[i], &bk[j], &h[i * n + j], &e)) {
				rc = cli_fail(&e);
				goto done;
			}
		}
	if (a.c.json) {
		struct ts_json j;
		ts_json_init(&j, &out);
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "route", rt->name);
		ts_report_direction(&j, rt);
		ts_json_open(&j, "headways", '[');
		for (size_t i = 0; i < n; i++)
			for (size_t k = 0; k < n; k++)
				if (a.table || (i == 0 && k == 1))
					json_pair(&j, rt, t[i]->spec, t[k]->spec, &bk[i], &bk[k],
						  &h[i * n + k]);
		ts_json_close(&j, ']');
		ts_json_close(&j, '}');
	} else {
		ts_buf_printf(&out, "route          %s\n", rt->name);
		ts_buf_printf(&out, "direction      %s, from %s to %s\n",
			      rt->reversed ? "reverse" : "forward", rt->stops[0].name,
			      rt->stops[rt->nstops - 1].name);
		if (a.table)
			text_table(&out, &a, t, h);
		else
			text_pair(&out, rt, t[0], t[1], &bk[0], &bk[1], &h[1]);
	}
	rc = cli_stdout(&out);
done:
	ts_buf_release(&out);
	for (size_t i = 0; i < n; i++) {
		ts_blocking_release(&bk[i]);
		ts_train_free(t[i]);
	}
	free(h);
	ts_stock_free(stock);
	ts_route_free(rt);
	free(a.trains);
	return rc;
}
