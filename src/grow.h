/* grow.h - the library's one way to grow an array: its capacity doubles
 * (from a first size) until the elements wanted fit, with one overflow
 * check; included by internal.h (and by physics.c, which needs no more). */
#ifndef TRAINSIM_GROW_H
#define TRAINSIM_GROW_H

#include <stdint.h>
#include <stdlib.h>

/* The block @p (of *@cap elements of @elem bytes; NULL when *@cap is 0)
 * grown to hold at least @need elements: *@cap doubled, or @init (at
 * least 1) when it is 0, until it does.  Returns the new block and sets
 * *@cap; when the bytes would not fit a size_t or realloc fails, returns
 * @p itself, still owned by the caller, and leaves *@cap as it was. */
static inline void *ts_grow_block(void *p, size_t *cap, size_t need, size_t init, size_t elem)
{
	const size_t most = SIZE_MAX / elem; /* elements whose bytes fit a size_t */
	size_t nc = *cap ? *cap : init;
	while (nc < need && nc <= most / 2)
		nc *= 2;
	if (nc < need || nc > most)
		return p;
	void *np = realloc(p, nc * elem);
	if (!np)
		return p;
	*cap = nc;
	return np;
}

/* Room in the array @p (a pointer lvalue, its capacity in the size_t
 * lvalue @cap) for @need elements, doubling from @init elements: 0 when
 * they fit (grown if needed), -1 when out of memory, @p and @cap then as
 * they were.  @p, @cap and @need are evaluated more than once. */
#define TS_GROW(p, cap, need, init)                                                          \
	((need) <= (cap) ? 0                                                                 \
			 : ((p) = ts_grow_block((p), &(cap), (need), (init), sizeof *(p)),     \
			    (need) <= (cap) ? 0 : -1))

#endif
