/* train_find.c - the one lookup of a vehicle in a train: the group that
 * holds vehicle ID (or the first with a suspension block), and the length
 * of the train ahead of it. */
#include <string.h>

#include "trainsim/stock.h"

int ts_train_find(const struct ts_train *t, const char *id, size_t *group, double *ahead_m)
{
	double ahead = 0;
	for (size_t g = 0; g < t->ngroups; g++) {
		const struct ts_vehicle *v = t->groups[g].v;
		if (id ? !strcmp(v->id, id) : v->suspension.present) {
			*group = g;
			if (ahead_m)
				*ahead_m = ahead;
			return 1;
		}
		ahead += t->groups[g].count * v->length_m;
	}
	return 0;
}
