/* opt_cobyla.h - the library's one way to NLopt (opt_cobyla.c): COBYLA,
 * derivative-free, with inequality constraints, for the one-variable
 * searches (opt.c). */
#ifndef TRAINSIM_OPT_COBYLA_H
#define TRAINSIM_OPT_COBYLA_H

/** The objective or a constraint (met where it is <= 0) at the point @x:
 * its value into *@value and 0, or non-zero to stop the search (the
 * function keeps its own reason). */
typedef int (*ts_cobyla_fn)(const double *x, double *value, void *data);

#define TS_COBYLA_MAXC 4

/* which stopping rules a problem sets (the others stay at NLopt's defaults) */
#define TS_COBYLA_XTOL_REL 1u
#define TS_COBYLA_XTOL_ABS 2u
#define TS_COBYLA_FTOL_REL 4u

/** One problem: the objective over [@lo, @hi] in each of @n variables,
 * largest (@maximize) or smallest, subject to every constraint <= 0. */
struct ts_cobyla {
	unsigned n;
	double lo, hi;
	int maximize;
	ts_cobyla_fn objective;
	void *objective_data;
	int ncons;                            /* at most TS_COBYLA_MAXC */
	ts_cobyla_fn cons[TS_COBYLA_MAXC];
	void *cons_data[TS_COBYLA_MAXC];
	unsigned rules;                       /* TS_COBYLA_* of the tolerances below */
	double xtol_rel, xtol_abs, ftol_rel;  /* x: of each variable; f: of the objective */
	int max_evals;
	double initial_step;                  /* of each variable */
};

enum ts_cobyla_end {
	TS_COBYLA_DONE,     /* a stopping rule met, or the round-off limit: x is the answer */
	TS_COBYLA_STOPPED,  /* a function asked to stop */
	TS_COBYLA_NOMEM,    /* the optimizer could not be made */
	TS_COBYLA_SETUP,    /* NLopt refused the problem's setup */
	TS_COBYLA_FAILED    /* NLopt failed otherwise */
};

/** Search from the @p->n values at @x, which hold the answer after
 * TS_COBYLA_DONE; *@f the objective there, *@code NLopt's own result (of
 * the setting it refused, after TS_COBYLA_SETUP), for messages. */
enum ts_cobyla_end ts_cobyla_run(const struct ts_cobyla *p, double *x, double *f, int *code);

#endif
