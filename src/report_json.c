/* report_json.c - the JSON objects trainsim prints and writes (--json,
 * summary.json of an --out set): one writer per command's result, built
 * on the JSON writer of output.c, so the number format is defined once. */
#include "trainsim/report.h"

void ts_report_vehicle_files(struct ts_json *j, const struct ts_train *t)
{
	ts_json_open(j, "vehicle_files", '{');
	for (size_t i = 0; i < t->ngroups; i++) {
		const struct ts_vehicle *v = t->groups[i].v;
		int seen = 0;
		for (size_t k = 0; k < i && !seen; k++)
			seen = t->groups[k].v == v;
		if (!seen)
			ts_json_str(j, v->id, v->file);
	}
	ts_json_close(j, '}');
}

void ts_report_warnings(struct ts_json *j, int n, const char (*w)[TS_SIM_WARNING_LEN])
{
	ts_json_open(j, "warnings", '[');
	for (int i = 0; i < n; i++)
		ts_json_str(j, NULL, w[i]);
	ts_json_close(j, ']');
}
