/* check.h - a minimal table-friendly test harness for the unit tests.
 * Each check compares with a stated tolerance |got - want| <= atol + rtol |want|;
 * the binary prints "RESULT passed failed" for tests/run.sh to add up. */
#ifndef TRAINSIM_CHECK_H
#define TRAINSIM_CHECK_H

#define _GNU_SOURCE 1
#include <fenv.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed, check_failed;

/* Every failure goes through CHECK (a helper that cannot go on writes
 * CHECK(0, ...)), so RESULT counts each "FAIL" line; tests/run.sh counts
 * stray "FAIL" lines too, and fails a binary that ends without RESULT. */
#define CHECK(cond, ...)                                                       \
	do {                                                                   \
		if (cond) {                                                    \
			check_passed++;                                        \
		} else {                                                       \
			check_failed++;                                        \
			printf("FAIL %s:%d: ", __FILE__, __LINE__);            \
			printf(__VA_ARGS__);                                   \
			printf("\n");                                          \
		}                                                              \
	} while (0)

#define CHECK_NEAR(got, want, atol, rtol, what)                                 \
	do {                                                                    \
		double g_ = (got), w_ = (want);                                 \
		CHECK(fabs(g_ - w_) <= (atol) + (rtol) * fabs(w_),              \
		      "%s: got %.12g, want %.12g (atol %g, rtol %g)", (what), g_, \
		      w_, (double)(atol), (double)(rtol));                      \
	} while (0)

#define CHECK_STR(got, want, what)                                              \
	do {                                                                    \
		const char *g_ = (got), *w_ = (want);                           \
		CHECK(g_ && strcmp(g_, w_) == 0, "%s: got '%s', want '%s'",     \
		      (what), g_ ? g_ : "(null)", w_);                          \
	} while (0)

/* Floating-point traps: a NaN or an overflow fails where it is born. */
static inline void check_traps(void)
{
	feenableexcept(FE_INVALID | FE_DIVBYZERO);
}

static inline int check_done(const char *name)
{
	printf("RESULT %d %d %s\n", check_passed, check_failed, name);
	return check_failed ? 1 : 0;
}

#endif
