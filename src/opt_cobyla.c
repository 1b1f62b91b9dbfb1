/* opt_cobyla.c - the only file that includes <nlopt.h>: one COBYLA search
 * set up, run and turned into the library's own terms (opt_cobyla.h), so
 * that the searches above it see no NLopt type or return code. */
#include <math.h>

#include <nlopt.h>

#include "opt_cobyla.h"

/* a function of the problem, with the optimizer that a stop goes to */
struct call {
	ts_cobyla_fn fn;
	void *data;
	nlopt_opt opt;
};

static double call_fn(unsigned n, const double *x, double *grad, void *data)
{
	(void)n;
	(void)grad; /* COBYLA asks for no gradient */
	struct call *c = data;
	double v;
	if (c->fn(x, &v, c->data)) {
		nlopt_force_stop(c->opt);
		return HUGE_VAL;
	}
	return v;
}

/* Every setting of @p in one order, each given to NLopt only when @p asks
 * for it; the first refused ends the setup with its code. */
static nlopt_result set_up(nlopt_opt opt, const struct ts_cobyla *p, struct call *obj,
			   struct call *cons)
{
	nlopt_result rc = nlopt_set_lower_bounds1(opt, p->lo);
	if (rc > 0)
		rc = nlopt_set_upper_bounds1(opt, p->hi);
	if (rc > 0)
		rc = p->maximize ? nlopt_set_max_objective(opt, call_fn, obj)
				 : nlopt_set_min_objective(opt, call_fn, obj);
	for (int k = 0; rc > 0 && k < p->ncons; k++)
		rc = nlopt_add_inequality_constraint(opt, call_fn, &cons[k], 0);
	if (rc > 0 && (p->rules & TS_COBYLA_XTOL_REL))
		rc = nlopt_set_xtol_rel(opt, p->xtol_rel);
	if (rc > 0 && (p->rules & TS_COBYLA_XTOL_ABS))
		rc = nlopt_set_xtol_abs1(opt, p->xtol_abs);
	if (rc > 0 && (p->rules & TS_COBYLA_FTOL_REL))
		rc = nlopt_set_ftol_rel(opt, p->ftol_rel);
	if (rc > 0)
		rc = nlopt_set_maxeval(opt, p->max_evals);
	if (rc > 0)
		rc = nlopt_set_initial_step1(opt, p->initial_step);
	return rc;
}

enum ts_cobyla_end ts_cobyla_run(const struct ts_cobyla *p, double *x, double *f, int *code)
{
	*code = 0;
	if (p->ncons < 0 || p->ncons > TS_COBYLA_MAXC)
		return TS_COBYLA_SETUP;
	nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, p->n);
	if (!opt)
		return TS_COBYLA_NOMEM;
	struct call obj = {p->objective, p->objective_data, opt}, cons[TS_COBYLA_MAXC];
	for (int k = 0; k < p->ncons; k++)
		cons[k] = (struct call){p->cons[k], p->cons_data[k], opt};
	nlopt_result rc = set_up(opt, p, &obj, cons);
	if (rc < 0) {
		nlopt_destroy(opt);
		*code = (int)rc;
		return TS_COBYLA_SETUP;
	}
	rc = nlopt_optimize(opt, x, f);
	nlopt_destroy(opt);
	*code = (int)rc;
	if (rc == NLOPT_FORCED_STOP)
		return TS_COBYLA_STOPPED;
	if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED)
		return TS_COBYLA_FAILED;
	return TS_COBYLA_DONE;
}
