/*
 * at_rest_page.h - the page `headneck report --at-rest LOADCASE` adds after
 * the report's own (docs/model.md §17.6): the model's case run at rest (T1
 * upright and still, gravity on; studies/at_rest.h) for 5 s with control
 * posture and with control none beside it, the head angle relative to T1
 * and the load on T1 against the static value (the weight of head and
 * neck), and the figures printed on the page: the largest change of the
 * head angle in 5 s and the final load as a share of the static value.
 */
#ifndef HN_REPORTS_AT_REST_PAGE_H
#define HN_REPORTS_AT_REST_PAGE_H

#include "reports/report.h"
#include "studies/at_rest.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hn_at_rest_page hn_at_rest_page;

/* Load the load case (its input must hold T1 still), run case_number of
 * the model with control posture and none for HN_AT_REST_DURATION_S in
 * HN_AT_REST_STEP_S steps and lay out the page (progress on stderr unless
 * quiet). The model needs a control block. Errors name the option
 * ("--at-rest: ...", hn_last_error()); *out is then NULL. */
hn_status hn_at_rest_page_build(hn_at_rest_page **out, const hn_model *model, int case_number,
                                const char *loadcase_path, int quiet);
/* The page, for hn_report.extra (one). */
const hn_report_extra_page *hn_at_rest_page_list(const hn_at_rest_page *p, int *n);
/* The figures of the run with control posture [0] and none [1]. */
const hn_at_rest_figures *hn_at_rest_page_figures(const hn_at_rest_page *p, int k);
/* The figures as one line on fp (nothing for NULL): what `headneck report`
 * prints after the report's summary line. */
void hn_at_rest_page_print(FILE *fp, const hn_at_rest_page *p);
void hn_at_rest_page_free(hn_at_rest_page *p);

#ifdef __cplusplus
}
#endif

#endif /* HN_REPORTS_AT_REST_PAGE_H */
