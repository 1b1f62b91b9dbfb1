/* test_grow.c - the array growth of grow.h (TS_GROW): the first size, the
 * doubling, nothing done when the elements fit, and a size whose bytes
 * overflow a size_t refused with the array left as it was. */
#include "check.h"

#include <stdint.h>
#include <stdlib.h>

#include "grow.h"

static void growth_checks(void)
{
	double *a = NULL;
	size_t cap = 0;
	/* empty: the first size, 4 elements, whatever is asked below it */
	CHECK(TS_GROW(a, cap, 1, 4) == 0 && a && cap == 4, "first growth: cap %zu, want 4", cap);
	for (size_t i = 0; i < 4; i++)
		a[i] = (double)i + 0.5;
	double *before = a;
	/* 4 fit in 4: nothing done, the same block */
	CHECK(TS_GROW(a, cap, 4, 4) == 0 && a == before && cap == 4, "4 in 4: cap %zu, want 4", cap);
	/* 5 elements: 4 doubled once, 8 */
	CHECK(TS_GROW(a, cap, 5, 4) == 0 && cap == 8, "5 in 4: cap %zu, want 8", cap);
	/* 20 elements: 8 -> 16 -> 32 */
	CHECK(TS_GROW(a, cap, 20, 4) == 0 && cap == 32, "20 in 8: cap %zu, want 32", cap);
	/* the elements written before the growth are still there */
	CHECK(a[0] == 0.5 && a[3] == 3.5, "kept: a[0] %g (want 0.5), a[3] %g (want 3.5)", a[0], a[3]);

	/* SIZE_MAX / 8 + 1 doubles take more than SIZE_MAX bytes: refused before
	 * any realloc, the block and its capacity as they were */
	before = a;
	CHECK(TS_GROW(a, cap, SIZE_MAX / sizeof *a + 1, 4) == -1 && a == before && cap == 32,
	      "more doubles than a size_t counts bytes: cap %zu, want 32 and -1", cap);
	CHECK(a[3] == 3.5, "refused growth keeps the elements: a[3] %g, want 3.5", a[3]);
	free(a);

	/* SIZE_MAX bytes (2^64 - 1 on 64 bits): doubling 16 reaches 2^63, the
	 * largest power of two a size_t holds, still short of SIZE_MAX, and one
	 * more doubling would overflow, so the growth is refused */
	char *b = NULL;
	size_t bcap = 0;
	CHECK(TS_GROW(b, bcap, SIZE_MAX, 16) == -1 && !b && bcap == 0,
	      "SIZE_MAX bytes: cap %zu, want 0 and -1", bcap);
	/* a first size of 1 doubles like any other: 1 -> 2 -> 4 -> 8 for 7 */
	CHECK(TS_GROW(b, bcap, 7, 1) == 0 && b && bcap == 8, "7 bytes from 1: cap %zu, want 8", bcap);
	free(b);
}

int main(void)
{
	check_traps();
	growth_checks();
	return check_done("grow");
}
