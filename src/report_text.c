/* report_text.c - the text summaries trainsim prints on stdout: aligned
 * columns for a reader, the same figures as the JSON objects of
 * report_json.c. */
#include "trainsim/report.h"

void ts_report_text_warnings(struct ts_buf *b, int width, int n,
			     const char (*w)[TS_SIM_WARNING_LEN])
{
	for (int i = 0; i < n; i++)
		ts_buf_printf(b, "%-*s%s\n", width, "warning", w[i]);
}
