/*
 * test_cli_validate.c - `headneck validate` end to end on a hand-made
 * corridor set: it writes each case's simulation and error signals and a
 * scores.json of the documented shape; bad calls fail cleanly.
 */
#include "testutil.h"
#include "io/csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];
static char corr[512];

static void test_validate_two_cases(void **state)
{
    (void)state;
    char od[512];
    snprintf(od, sizeof od, "%s/val", dir);
    int rc = hn_test_run(
        out, sizeof out,
        "%s validate models/female35.yaml --corridors %s --case 3 --case 5 --out %s --quiet",
        HN_CLI, corr, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "<- best (lowest S)"));
    /* Nkm_max at the run's end (cases 3 and 5 still rise at 250 ms) is
     * marked in the summary table, as the case's own table says it (the
     * table printed it as a peak) */
    const char *row3 = strstr(out, "\n3 ");
    assert_non_null(row3);
    const char *end3 = strchr(row3 + 1, '\n');
    assert_non_null(end3);
    assert_non_null(memchr(row3, '*', (size_t)(end3 - row3)));
    assert_non_null(strstr(out, "; * at the end of the run (Nkm) or of NIC's window"));
    /* these corridors are not synthetic: the best case is no pipeline check */
    assert_null(strstr(out, "pipeline check"));
    char p[700];
    snprintf(p, sizeof p, "%s/case3.csv", od);
    assert_true(hn_test_exists(p));
    snprintf(p, sizeof p, "%s/case5_errors.csv", od);
    assert_true(hn_test_exists(p));
    char *errors = hn_test_slurp(p);
    assert_non_null(strstr(errors, "head_rel_t1_deg_error"));
    free(errors);
    snprintf(p, sizeof p, "%s/scores.json", od);
    char *j = hn_test_slurp(p);
    const char *keys[] = {"\"units\"", "\"best_case\"",     "\"cases\"",  "\"3\"",
                          "\"5\"",     "\"max_abs_error\"", "\"eps_T\"",  "\"eps_R\"",
                          "\"S_T\"",   "\"S_R\"",           "\"S\"",      "\"iso18571\"",
                          "\"grade\"", "\"NIC_max\"",       "\"Nkm_max\""};
    for (size_t k = 0; k < sizeof keys / sizeof *keys; k++)
        if (!strstr(j, keys[k]))
            fail_msg("scores.json lacks %s:\n%s", keys[k], j);
    /* The bands exclude 0, where every channel starts: every run
     * that moves has a non-zero error, so eps_T must be a positive number. */
    const char *e = strstr(strstr(j, "\"cases\""), "\"eps_T\"");
    assert_non_null(e);
    double eps = strtod(strchr(e, ':') + 1, NULL);
    assert_true(eps > 0.0 && isfinite(eps));
    /* how the cases ran, as each case's CSV header says it (scores.json
     * did not say the control, the integrator or its tolerances) */
    assert_non_null(strstr(j, "\"run\": {\"model_file\": \"models/female35.yaml\", \"control\": "
                              "\"none\", \"integrator\": \"cvode\", \"rtol\": 1e-05, \"atol\": "
                              "1e-06, \"dynamics\": \"chain\", "));
    /* and on what: the load case, input, length and restraint (it named
     * none of them, as the case CSVs do) */
    assert_non_null(strstr(j, "\"loadcase\": \"models/loadcases/jari_synthetic.yaml\", "
                              "\"input\": \"models/inputs/jari_synthetic_t1.csv\", "
                              "\"input_from\": \"the load case's\", \"duration_ms\": 250, "
                              "\"dt_ms\": 1, \"head_restraint\": null}"));
    free(j);
    /* with a head restraint: its file and placement, whose each number is */
    snprintf(od, sizeof od, "%s/val_hr", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --case 3 --seat "
                     "models/seats/generic.yaml --backset-mm 60 --out %s --quiet",
                     HN_CLI, corr, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(p, sizeof p, "%s/scores.json", od);
    j = hn_test_slurp(p);
    assert_non_null(strstr(j, "\"head_restraint\": {\"file\": \"models/seats/generic.yaml\", "
                              "\"backset_mm\": 60, \"backset_from\": \"--backset-mm\", "
                              "\"height_mm\": "));
    assert_non_null(strstr(j, "\"height_from\": \"the seat file's\"}"));
    free(j);
    snprintf(od, sizeof od, "%s/val_active", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35_active.yaml --corridors %s --case 3 --rtol 1e-6 "
                     "--out %s --quiet",
                     HN_CLI, corr, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(p, sizeof p, "%s/scores.json", od);
    j = hn_test_slurp(p);
    assert_non_null(strstr(j, "\"control\": \"posture+reflex\", \"integrator\": \"cvode\", "
                              "\"rtol\": 1e-06, \"atol\": 1e-06,"));
    free(j);
    snprintf(p, sizeof p, "%s/case3.csv", od);
    j = hn_test_slurp(p);
    assert_non_null(strstr(j, "# integrator: cvode rtol 1e-06 atol 1e-06\n"));
    free(j);
}

/* scores.json's peaks: each scored channel's largest |value| over the whole
 * simulation, found again here from the case's CSV, with its time and
 * whether it lies after the corridors' window (here 100 ms of 250). */
static void test_peaks_cover_the_whole_simulation(void **state)
{
    (void)state;
    char c100[512], od[512], p[700];
    snprintf(c100, sizeof c100, "%s/corr100.csv", dir);
    snprintf(od, sizeof od, "%s/peaks", dir);
    FILE *fp = fopen(c100, "w");
    assert_non_null(fp);
    fprintf(fp, "time_ms,head_rel_t1_deg_lo,head_rel_t1_deg_hi,c0c1_deg_lo,c0c1_deg_hi\n");
    for (int t = 0; t <= 100; t += 5)
        fprintf(fp, "%d,-100,100,-100,100\n", t);
    fclose(fp);
    int rc =
        hn_test_run(out, sizeof out,
                    "%s validate models/female35.yaml --corridors %s --case 3 --out %s --quiet",
                    HN_CLI, c100, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(p, sizeof p, "%s/case3.csv", od);
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    snprintf(p, sizeof p, "%s/scores.json", od);
    char *j = hn_test_slurp(p);
    const char *peaks = strstr(strstr(j, "\"cases\""), "\"peaks\"");
    assert_non_null(peaks);
    const char *names[2] = {"head_rel_t1_deg", "c0c1_deg"};
    for (int k = 0; k < 2; k++) {
        const double *x = hn_table_require(&t, names[k]);
        assert_non_null(x);
        size_t ipk = 0;
        for (size_t i = 1; i < t.nrow; i++)
            if (fabs(x[i]) > fabs(x[ipk]))
                ipk = i;
        char key[64];
        snprintf(key, sizeof key, "\"%s\": {\"value\": ", names[k]);
        const char *e = strstr(peaks, key);
        if (!e)
            fail_msg("no peak of %s in %s", names[k], peaks);
        double v = strtod(e + strlen(key), NULL);
        double tm = strtod(strstr(e, "\"t_ms\": ") + 8, NULL);
        int outside = !strncmp(strstr(e, "\"outside_window\": ") + 18, "true", 4);
        print_message("  %s: peak %g at %g ms (CSV: %g at %zu ms), outside %d\n", names[k], v, tm,
                      x[ipk], ipk, outside);
        assert_near(v, x[ipk], 1e-5 * fabs(x[ipk]));
        assert_near(tm, (double)ipk, 0);
        assert_int_equal(outside, ipk > 100);
        /* case 3's head angle still rises at 250 ms (docs/model.md §10.6): at_end,
         * and no first maximum in extension before it */
        int at_end = !strncmp(strstr(e, "\"at_end\": ") + 10, "true", 4);
        assert_int_equal(at_end, ipk >= t.nrow - 3);
        if (k == 0) {
            assert_true(at_end);
            assert_non_null(strstr(e, "\"first_local_max\": null"));
        }
    }
    hn_table_free(&t);
    free(j);
}

static void test_validate_bad_calls(void **state)
{
    (void)state;
    int rc =
        hn_test_run(out, sizeof out,
                    "%s validate models/female35.yaml --corridors %s/none.csv --out %s/x --quiet",
                    HN_CLI, dir, dir);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "none.csv"));
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --out /proc/nope --quiet",
                     HN_CLI, corr);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "/proc/nope"));
    /* a folder output that is a file: bad usage, the file as it was (exit 1,
     * "cannot create the folder: Not a directory", before) */
    char file[600];
    snprintf(file, sizeof file, "%s/a_file", dir);
    hn_test_write(file, "mine\n");
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --out %s --quiet", HN_CLI,
                     corr, file);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "a_file: expected a folder; it is a file (left as it is)"));
    char *kept = hn_test_slurp(file);
    assert_string_equal(kept, "mine\n");
    free(kept);
    rc = hn_test_run(out, sizeof out, "%s validate models/female35.yaml --corridors %s --quiet",
                     HN_CLI, corr);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--out"));
    /* --case and --all together (the last one won), a case twice: usage errors */
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --case 3 --all --case 4 "
                     "--out %s/c --quiet",
                     HN_CLI, corr, dir);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--case and --all: give one"));
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --case 3 --case 3 --out %s/c "
                     "--quiet",
                     HN_CLI, corr, dir);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--case 3: given twice"));
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --corridors %s --case 3 --case 9 --out %s/c "
                     "--quiet",
                     HN_CLI, corr, dir);
    assert_int_equal(rc, 2); /* before any run: case 3 is not run first */
    assert_non_null(strstr(out, "--case '9': expected one of models/female35.yaml's cases"));
    assert_null(strstr(out, "case 3:"));
    /* a window in whole ms: a fraction (dropped before) is refused */
    rc =
        hn_test_run(out, sizeof out,
                    "%s validate models/female35.yaml --corridors %s --T-ms 0.5 --out %s/t --quiet",
                    HN_CLI, corr, dir);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--T-ms '0.5': expected a whole number of ms"));
    /* a run shorter than the corridors' window: refused, not scored over the
     * run alone (Stemper's corridors end at 126 ms); with --T-ms it fits */
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --loadcase "
                     "models/loadcases/stemper2004_passive.yaml --duration-ms 100 --out %s/w",
                     HN_CLI, dir);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "stemper2004_passive: its scores' window is 0-126 ms (what its "
                                "corridors cover), longer than the 100 ms simulated: give "
                                "--duration-ms 126 or more, or --T-ms 100 or less"));
    char w[600];
    snprintf(w, sizeof w, "%s/w", dir);
    assert_false(hn_test_exists(w));
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --loadcase "
                     "models/loadcases/stemper2004_passive.yaml --duration-ms 100 --T-ms 100 "
                     "--case 3 --out %s/w --quiet",
                     HN_CLI, dir);
    assert_int_equal(rc, 0);
    /* a run that fails after the folders were made leaves none of them behind
     * (corridors covering under 1 ms fail at the scoring, after the run) */
    char tiny[512], made[512];
    snprintf(tiny, sizeof tiny, "%s/tiny.csv", dir);
    hn_test_write(tiny, "time_ms,head_x_mm_lo,head_x_mm_hi\n0,-1,1\n0.5,-1,1\n");
    snprintf(made, sizeof made, "%s/new", dir);
    rc =
        hn_test_run(out, sizeof out,
                    "%s validate models/female35.yaml --case 3 --corridors %s --out %s/a/b --quiet",
                    HN_CLI, tiny, made);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "less than 1 ms"));
    if (hn_test_exists(made))
        fail_msg("the failed run left %s: %s", made, out);
}

static int setup(void **state)
{
    hn_test_dir_setup(state);
    snprintf(corr, sizeof corr, "%s/corr.csv", dir);
    /* form (a): lo/hi series; constant bands away from zero (so mean |mu| > 0) */
    FILE *fp = fopen(corr, "w");
    assert_non_null(fp);
    fprintf(fp, "time_ms,head_x_mm_lo,head_x_mm_hi,head_z_mm_lo,head_z_mm_hi,head_theta_deg_lo,"
                "head_theta_deg_hi,head_rel_t1_deg_lo,head_rel_t1_deg_hi\n");
    for (int t = 0; t <= 250; t += 5)
        fprintf(fp, "%d,-30,-10,-30,-10,10,30,10,30\n", t);
    fclose(fp);
    return 0;
}

/* A run shorter than NIC's 150 ms cap says where its windows end: at the
 * run's end (it said "150 ms cap"), Boström's form over 0-80 ms (it said
 * 0-150, in the table and scores.json) with its maximum at the run's end
 * marked. */
/* case<N>_errors.csv names the source it was scored against (Humm's set
 * shares Stemper's file) and says when the bands are synthetic; it named
 * the file alone. */
static void test_errors_csv_names_source_and_synthetic(void **state)
{
    (void)state;
    const struct {
        const char *args, *first, *second;
    } runs[] = {
        {"--loadcase models/loadcases/humm2021_female_passive.yaml",
         "against models/stemper2004/corridors.csv, source Humm (docs/model.md §9)\n", "time_ms,"},
        {"", "against models/corridors/jari_synthetic_corridors.csv (docs/model.md §9)\n",
         "# SYNTHETIC corridors: the lo and hi columns are no measured data\ntime_ms,"},
    };
    for (int k = 0; k < 2; k++) {
        char od[512], p[700];
        snprintf(od, sizeof od, "%s/errors%d", dir, k);
        int rc = hn_test_run(out, sizeof out,
                             "%s validate models/female35.yaml %s --case 3 --out %s --quiet",
                             HN_CLI, runs[k].args, od);
        if (rc != 0)
            fail_msg("exit %d: %s", rc, out);
        snprintf(p, sizeof p, "%s/case3_errors.csv", od);
        char *e = hn_test_slurp(p), *first = strstr(e, runs[k].first);
        if (!first ||
            strncmp(first + strlen(runs[k].first), runs[k].second, strlen(runs[k].second)))
            fail_msg("expected '%s' then '%s' in:\n%.600s", runs[k].first, runs[k].second, e);
        free(e);
    }
}

static void test_short_run_windows_named(void **state)
{
    (void)state;
    char od[512], p[700];
    snprintf(od, sizeof od, "%s/short80", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s validate models/female35.yaml --corridors %s --case 3 --duration-ms "
                         "80 --T-ms 80 --out %s --quiet",
                         HN_CLI, corr, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "window 0-80 ms: the run's end, rule E"));
    assert_null(strstr(out, "150 ms cap"));
    assert_non_null(strstr(out, "NIC Bostrom (OC, sled x, 0-80 ms)"));
    assert_non_null(strstr(out, "at 80 ms (at the run's end)"));
    snprintf(p, sizeof p, "%s/scores.json", od);
    char *j = hn_test_slurp(p);
    assert_non_null(strstr(j, "\"window_ms\": [0, 80], \"at_window_end\": true"));
    free(j);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_validate_two_cases),
        cmocka_unit_test(test_errors_csv_names_source_and_synthetic),
        cmocka_unit_test(test_short_run_windows_named),
        cmocka_unit_test(test_peaks_cover_the_whole_simulation),
        cmocka_unit_test(test_validate_bad_calls),
    };
    return cmocka_run_group_tests(tests, setup, hn_test_dir_teardown);
}
