/*
 * seat_test_check.h - a seat test's runs with their step check, and its
 * criteria.json (seat_test_check.c; docs/model.md §19.4, §19.6). Built
 * with the seat test only (HN_HAVE_SEAT_TEST).
 */
#ifndef HN_CLI_SEAT_TEST_CHECK_H
#define HN_CLI_SEAT_TEST_CHECK_H

#include "seat_plan.h"

#include "plugin/hosts/mujoco/seat_run.h"

#include <stdio.h>

/* One model's run: its names, and the pulse at --dt-ms and, with the step
 * check, at half of it from the same settled body (checked 1). */
typedef struct test_run {
    char name[HN_NAME_LEN + 8], body[PATH_MAX], csv[PATH_MAX + 64];
    hn_seatrun_result r, half;
    int checked;
    char unchecked[1700]; /* why there is no step check ("" with one) */
    /* with the check, per criterion (hn_seat_criterion's order): not
     * converged at the step, and its change (hn_seat_step_sensitive) */
    int unconverged[HN_SEAT_NCRITERIA];
    double change[HN_SEAT_NCRITERIA];
} test_run;

/* Settle once, run the pulse at o's step into t->r and, unless
 * no_step_check, at half the step into t->half (no time histories, no
 * progress) and judge each criterion (t->unconverged, t->change); 0, or 1
 * with err set when the run at o's step failed. A step
 * check that cannot run (half the step below the neck's smallest, 0.01 ms)
 * or whose run fails leaves t->checked 0 and says why in t->unchecked: the
 * run asked for stands, unchecked. */
int hn_seat_test_run(const hn_seatrun_opts *o, int no_step_check, test_run *t, char *err,
                     size_t len);

/* The step check's lines under the criteria table: per model the criteria
 * that are not converged at the step (hn_seat_step_sensitive) with both
 * values, or that every one held. */
void hn_seat_test_step_print(FILE *fp, const test_run *t, int n, double dt_ms);

/* DIR/criteria.json: one object per model, its step check included. */
int hn_seat_test_write_criteria(const char *cmd, const hn_seat_plan *p, hn_outset *set,
                                const test_run *t, int n);

#endif
