/*
 * test_sensitivity.c - Morris elementary effects and Sobol indices
 * (studies/sensitivity.h) against known answers:
 *  - a linear function: every elementary effect is its coefficient exactly
 *    (mu = c, mu* = |c|, sigma = 0);
 *  - the Morris design: each step moves one factor by Delta on the grid,
 *    every factor once per trajectory, all inside [0, 1];
 *  - Morris on the Ishigami function: mu* against its expectation over the
 *    design's grid, worked out by enumeration below (x2's is exact: every
 *    effect of x2 has the same size), within four standard errors;
 *  - Sobol first-order and total indices of the Ishigami function against
 *    their closed forms (Ishigami & Homma 1990; Saltelli et al. 2008,
 *    "Global Sensitivity Analysis: the Primer", §4.8), within four bootstrap
 *    standard errors, which must themselves be small.
 */
#include "testutil.h"
#include "studies/sensitivity.h"
#include "studies/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define A 7.0
#define B 0.1

static void test_linear_effects_are_the_coefficients(void **state)
{
    (void)state;
    const int k = 4, r = 7;
    const double c[4] = {2.0, -3.5, 0.0, 10.0};
    double *x;
    int *f;
    assert_int_equal(hn_morris_design(k, r, 6, 11, &x, &f), HN_OK);
    int n = r * (k + 1);
    double *y = malloc((size_t)n * sizeof *y);
    for (int p = 0; p < n; p++) {
        y[p] = 1.0;
        for (int i = 0; i < k; i++)
            y[p] += c[i] * x[p * k + i];
    }
    hn_morris_result m[4];
    assert_int_equal(hn_morris_effects(k, r, x, f, y, m), HN_OK);
    for (int i = 0; i < k; i++) {
        assert_int_equal(m[i].n, r);
        assert_near(m[i].mu, c[i], 1e-12);
        assert_near(m[i].mu_star, fabs(c[i]), 1e-12);
        assert_near(m[i].sigma, 0.0, 1e-9);
    }
    free(x), free(f), free(y);
}

static void test_morris_design_moves_one_factor_at_a_time(void **state)
{
    (void)state;
    const int k = 5, r = 40, p = 4;
    const double delta = p / (2.0 * (p - 1)), step = 1.0 / (p - 1);
    double *x;
    int *f;
    assert_int_equal(hn_morris_design(k, r, p, 3, &x, &f), HN_OK);
    for (int t = 0; t < r; t++) {
        int seen[5] = {0};
        for (int j = 0; j <= k; j++)
            for (int i = 0; i < k; i++) {
                double v = x[(t * (k + 1) + j) * k + i];
                assert_true(v >= 0.0 && v <= 1.0);
                assert_near(v / step, round(v / step), 1e-9); /* on the grid */
            }
        for (int j = 0; j < k; j++) {
            const double *a = x + (t * (k + 1) + j) * k, *b = a + k;
            int moved = f[t * k + j];
            seen[moved]++;
            for (int i = 0; i < k; i++)
                if (i == moved)
                    assert_near(fabs(b[i] - a[i]), delta, 1e-12);
                else
                    assert_true(b[i] == a[i]);
        }
        for (int i = 0; i < k; i++)
            assert_int_equal(seen[i], 1);
    }
    free(x), free(f);
    assert_int_not_equal(hn_morris_design(k, r, 3, 1, &x, &f), HN_OK); /* odd levels */
    assert_null(x);
    assert_null(f);
}

/* x on the grid of p = 4 levels: u in {0, 1/3, 2/3, 1}, x = -pi + 2 pi u. */
static double level_x(int l) { return -PI + 2.0 * PI * l / 3.0; }

static void test_morris_on_ishigami(void **state)
{
    (void)state;
    const int k = 3, r = 600, p = 4;
    const double delta = p / (2.0 * (p - 1)); /* 2/3 */
    /* The design's pairs are levels (0, 2) and (1, 3); the other factors
     * sit on any of the four levels with equal chance.
     *  x1: |EE| = |sin x1' - sin x1| (1 + b x3^4) / Delta;
     *  x2: |EE| = a |sin^2 x2' - sin^2 x2| / Delta;
     *  x3: |EE| = b |sin x1| |x3'^4 - x3^4| / Delta.
     * Mean and variance of each by enumeration. */
    double mean[3] = {0}, sq[3] = {0};
    int count = 0;
    for (int pair = 0; pair < 2; pair++)
        for (int other = 0; other < 4; other++) {
            double lo = level_x(pair), hi = level_x(pair + 2), o = level_x(other);
            double e[3] = {
                fabs(sin(hi) - sin(lo)) * (1 + B * pow(o, 4)) / delta,
                A * fabs(sin(hi) * sin(hi) - sin(lo) * sin(lo)) / delta,
                B * fabs(sin(o)) * fabs(pow(hi, 4) - pow(lo, 4)) / delta,
            };
            for (int i = 0; i < 3; i++)
                mean[i] += e[i], sq[i] += e[i] * e[i];
            count++;
        }
    for (int i = 0; i < 3; i++) {
        mean[i] /= count;
        sq[i] = sqrt(fmax(0.0, sq[i] / count - mean[i] * mean[i])); /* the sd */
    }
    /* x2's effects all have one size: a (3/4) / (2/3) = 7.875 */
    assert_near(mean[1], 7.875, 1e-12);
    assert_near(sq[1], 0.0, 1e-9);

    double *x;
    int *f;
    assert_int_equal(hn_morris_design(k, r, p, 2024, &x, &f), HN_OK);
    int n = r * (k + 1);
    double *y = malloc((size_t)n * sizeof *y);
    for (int q = 0; q < n; q++)
        y[q] = hn_ishigami(x + q * k, A, B);
    hn_morris_result m[3];
    assert_int_equal(hn_morris_effects(k, r, x, f, y, m), HN_OK);
    for (int i = 0; i < 3; i++) {
        double tol = 4.0 * sq[i] / sqrt((double)r) + 1e-9;
        print_message("  x%d: mu* %.4f, expected %.4f +- %.4f\n", i + 1, m[i].mu_star, mean[i],
                      tol);
        assert_near(m[i].mu_star, mean[i], tol);
    }
    free(x), free(f), free(y);
}

static void test_sobol_on_ishigami(void **state)
{
    (void)state;
    const int k = 3, N = 8192;
    /* closed forms: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
     * V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V3 = 0, V13 = 8 b^2 pi^8 / 225 */
    const double pi4 = pow(PI, 4), pi8 = pow(PI, 8);
    const double V = A * A / 8 + B * pi4 / 5 + B * B * pi8 / 18 + 0.5;
    const double V1 = 0.5 * pow(1 + B * pi4 / 5, 2), V2 = A * A / 8, V13 = 8 * B * B * pi8 / 225;
    const double S1[3] = {V1 / V, V2 / V, 0.0}, ST[3] = {(V1 + V13) / V, V2 / V, V13 / V};
    /* the published values, to be sure the closed forms are typed right */
    assert_near(S1[0], 0.3139, 1e-4);
    assert_near(S1[1], 0.4424, 1e-4);
    assert_near(ST[0], 0.5576, 1e-4);
    assert_near(ST[2], 0.2437, 1e-4);

    double *x;
    assert_int_equal(hn_saltelli_design(k, N, 7, &x), HN_OK);
    int n = N * (k + 2);
    double *y = malloc((size_t)n * sizeof *y);
    for (int q = 0; q < n; q++)
        y[q] = hn_ishigami(x + q * k, A, B);
    hn_sobol_result s[3];
    assert_int_equal(hn_sobol_indices(k, N, y, 200, 9, s), HN_OK);
    for (int i = 0; i < 3; i++) {
        print_message("  x%d: S1 %.4f +- %.4f (%.4f), ST %.4f +- %.4f (%.4f)\n", i + 1, s[i].S1,
                      s[i].S1_se, S1[i], s[i].ST, s[i].ST_se, ST[i]);
        assert_int_equal(s[i].n, N);
        assert_true(s[i].S1_se > 0 && s[i].S1_se < 0.03);
        assert_true(s[i].ST_se > 0 && s[i].ST_se < 0.03);
        assert_near(s[i].S1, S1[i], 4 * s[i].S1_se);
        assert_near(s[i].ST, ST[i], 4 * s[i].ST_se);
    }
    /* AB_i differs from A in column i only, and takes it from B */
    for (int j = 0; j < 5; j++)
        for (int i = 0; i < k; i++)
            for (int c = 0; c < k; c++) {
                double ab = x[((2 + i) * N + j) * k + c];
                assert_true(ab == (c == i ? x[(N + j) * k + c] : x[j * k + c]));
            }
    /* a failed point drops its sample, not the study */
    y[2 * N + 5] = NAN;
    assert_int_equal(hn_sobol_indices(k, N, y, 0, 9, s), HN_OK);
    assert_int_equal(s[0].n, N - 1);
    free(x), free(y);
}

/* The model study through the program: the indices do not depend on the
 * thread count (each run depends only on its parameters), and a P-tagged
 * parameter is refused. */
static void test_model_study_is_thread_independent(void **state)
{
    (void)state;
    static char out[1 << 16];
    char dir[256], a[512], b[512];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(a, sizeof a, "%s/one.csv", dir);
    snprintf(b, sizeof b, "%s/two.csv", dir);
    const char *common =
        HN_SOURCE_DIR "/models/female35.yaml --loadcase " HN_SOURCE_DIR
                      "/models/loadcases/stemper2004_passive.yaml --param "
                      "'damping_functions[2].c0_Nms_per_rad=0.1:1' --param "
                      "stiffness.stop_torque_Nm=2:20 --samples 3 --duration-ms 80 --quiet";
    for (int k = 0; k < 2; k++) {
        int rc = hn_test_run(out, sizeof out, "%s sensitivity %s --threads %d --out %s", HN_CLI,
                             common, k + 1, k ? b : a);
        if (rc != 0)
            fail_msg("sensitivity: %d %s", rc, out);
        /* 80 ms runs: the ratings over the run alone, and said */
        assert_non_null(strstr(out, "sensitivity: note: stemper2004_passive: its scores' window "
                                    "is 0-126 ms (what its corridors cover), longer than the 80 "
                                    "ms simulated"));
    }
    /* the same rows (the first comment line has the wall time) */
    static char ta[1 << 15], tb[1 << 15];
    FILE *fa = fopen(a, "r"), *fb = fopen(b, "r");
    assert_non_null(fa);
    assert_non_null(fb);
    size_t na = fread(ta, 1, sizeof ta - 1, fa), nb = fread(tb, 1, sizeof tb - 1, fb);
    fclose(fa), fclose(fb);
    ta[na] = tb[nb] = '\0';
    const char *ra = strstr(ta, "\ntarget,"), *rb = strstr(tb, "\ntarget,");
    assert_non_null(ra);
    assert_non_null(rb);
    assert_string_equal(ra, rb);
    assert_non_null(
        strstr(ra, "stemper2004_passive,peak_head_rel_t1_deg,stiffness.stop_torque_Nm,"));
    int rc = hn_test_run(out, sizeof out,
                         "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                         "stemper2004_passive.yaml --param 'cases[2].stiffness_scale=0.3:1'",
                         HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "cases[2].stiffness_scale: tagged P"));
    /* one trajectory has no spread (sigma): refused, not a CSV of no rows */
    char one[600];
    snprintf(one, sizeof one, "%s/single.csv", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                     "stemper2004_passive.yaml --param 'stiffness.stop_torque_Nm=3:8' "
                     "--samples 1 --out %s",
                     HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR, one);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--samples '1': expected a whole number from 2"));
    assert_false(hn_test_exists(one));
    /* --levels is Morris's: with Sobol it was ignored */
    rc = hn_test_run(out, sizeof out,
                     "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                     "stemper2004_passive.yaml --param 'stiffness.stop_torque_Nm=3:8' "
                     "--method sobol --levels 6 --out %s",
                     HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR, one);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--levels is Morris's grid"));
    assert_false(hn_test_exists(one));
    hn_test_rmdir(dir);
}

/* An output that no run can compute (ISO R of the head angle: the Humm set
 * has no head-angle corridor) has neither rows nor a page, and the CSV says
 * so; the other outputs are written as usual (the run used to fail on the
 * NaN indices, writing nothing). */
static void test_uncomputable_output_is_named_not_written(void **state)
{
    (void)state;
    static char out[1 << 16];
    char dir[256], csv[512], pdf[512], png[512], index[600];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(csv, sizeof csv, "%s/humm.csv", dir);
    snprintf(pdf, sizeof pdf, "%s/humm.pdf", dir);
    snprintf(png, sizeof png, "%s/png", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                         "humm2021_female_passive.yaml --param stiffness.stop_torque_Nm=2:20 "
                         "--param stiffness.rom_extension_deg=-10:-6 --samples 2 --duration-ms 80 "
                         "--quiet --out %s --report %s --png-dir %s",
                         HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR, csv, pdf, png);
    if (rc != 0)
        fail_msg("sensitivity: %d %s", rc, out);
    char *t = hn_test_slurp(csv);
    assert_non_null(
        strstr(t, "# not computed: humm2021_female_passive,iso_r_head_rel_t1 (no run gave"));
    assert_null(strstr(t, "\nhumm2021_female_passive,iso_r_head_rel_t1,"));
    assert_non_null(strstr(t, "\nhumm2021_female_passive,iso_r_mean,stiffness.stop_torque_Nm,"));
    assert_non_null(
        strstr(t, "\nhumm2021_female_passive,peak_head_rel_t1_deg,stiffness.stop_torque_Nm,"));
    /* what the numbers are: the peaks' magnitudes, the effects' units (unsaid
     * before: sweep's signed head x peak of -124.9 mm is 124.9 here) */
    assert_non_null(strstr(t, "# outputs: peak_head_rel_t1_deg and peak_head_x_mm are "
                              "magnitudes, |value| of the run's value of largest magnitude"));
    assert_non_null(strstr(t, "# mu, mu_star, sigma: mean, mean |.| and standard deviation of "
                              "the elementary effects, in the output's units per the "
                              "parameter's whole range"));
    free(t);
    assert_int_equal(hn_test_pdf_pages(pdf), HN_STUDY_NOUT - 1);
    /* every footer says how the corridors relate to their specimens' size,
     * as the report's do; the estimate note points at a page that exists
     * (it named "the title page", which this PDF has none of) */
    int np = 0;
    char **pages = hn_test_pdf_page_texts(pdf, &np);
    for (int k = 0; k < np; k++) {
        if (!strstr(pages[k], "corridors.csv (Humm, scaling unknown)"))
            fail_msg("page %d: no scaling label in\n%s", k + 1, pages[k]);
        if (strstr(pages[k], "the title page lists"))
            fail_msg("page %d points at a title page", k + 1);
    }
    hn_test_free_texts(pages, np);
    assert_non_null(strstr(out, "(5 pages)"));
    /* --png-dir's set has its index.txt, as report's and compare's do (it
     * had none): a line a page, plain text */
    snprintf(index, sizeof index, "%s/index.txt", png);
    char *ix = hn_test_slurp(index);
    assert_non_null(strstr(ix, "page\tfile\ttitle\n1\tsensitivity_humm2021_female_passive_"));
    assert_non_null(strstr(ix, "\n5\tsensitivity_humm2021_female_passive_"));
    assert_null(strstr(ix, "\n6\t"));
    assert_null(strstr(ix, "<sub>"));
    free(ix);
    hn_test_rmdir(dir);
}

/* An output that runs give at their end (the curve still rising there, as
 * case 1 at s <= 1 is at 300 ms) is no peak: the CSV, the ranking and the
 * page say in how many runs (they said nothing). And a synthetic load case
 * says so in the CSV, the ranking and on every page (the tornado pages had
 * no SYNTHETIC DATA marker); the measured Humm set does not. */
static void test_outputs_at_the_end_and_synthetic_targets(void **state)
{
    (void)state;
    static char out[1 << 16];
    char dir[256], csv[512], pdf[512];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(csv, sizeof csv, "%s/end.csv", dir);
    snprintf(pdf, sizeof pdf, "%s/end.pdf", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                         "jari_synthetic.yaml --loadcase %s/models/loadcases/"
                         "humm2021_female_passive.yaml --case 1 --allow-paper-values --param "
                         "'cases[0].stiffness_scale=0.5:3' --samples 3 --duration-ms 300 "
                         "--out %s --report %s",
                         HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR, HN_SOURCE_DIR, csv, pdf);
    if (rc != 0)
        fail_msg("sensitivity: %d %s", rc, out);
    char *t = hn_test_slurp(csv);
    print_message("%s", t);
    assert_non_null(strstr(t, "# at the run's end: jari_synthetic,peak_head_rel_t1_deg in "));
    const char *line = strstr(t, "# at the run's end: jari_synthetic,peak_head_x_mm in ");
    assert_non_null(line);
    int k = 0, n = 0;
    assert_int_equal(
        sscanf(line, "# at the run's end: jari_synthetic,peak_head_x_mm in %d of %d", &k, &n), 2);
    assert_true(k > 0 && k < n && n == 6); /* s = 3 peaks before 300 ms */
    assert_non_null(strstr(t, "# target jari_synthetic: load case "));
    assert_non_null(strstr(t, "jari_synthetic_corridors.csv, control none;")); /* female35's */
    /* the case, the runs' length and the scores' window (none was said),
     * the levels and tolerances */
    assert_non_null(strstr(t, "control none; case 1, 300 ms runs, scores over 0-250 ms; "
                              "SYNTHETIC input or corridors"));
    assert_non_null(strstr(t, "3 trajectories on a 4-level grid, seed 1;"));
    assert_non_null(strstr(t, "; every run cvode rtol 1e-06 atol 1e-08\n"));
    assert_non_null(strstr(t, "(input " HN_SOURCE_DIR "/models/inputs/jari_synthetic_t1.csv), "));
    const char *humm = strstr(t, "# target humm2021_female_passive: ");
    assert_non_null(humm);
    assert_null(strstr(humm, "SYNTHETIC"));
    assert_non_null(strstr(humm, "stemper2004/corridors.csv source Humm, control none"));
    free(t);
    assert_non_null(strstr(out, "\njari_synthetic (SYNTHETIC), peak_head_rel_t1_deg (ranked"));
    assert_non_null(strstr(out, "\nhumm2021_female_passive, peak_head_rel_t1_deg (ranked"));
    assert_non_null(
        strstr(out, " runs at the run's end (still rising: where it stopped, no peak)"));
    int np = 0, jari = 0, rising = 0;
    char **pages = hn_test_pdf_page_texts(pdf, &np);
    for (int p = 0; p < np; p++) {
        int synthetic = strstr(pages[p], "SYNTHETIC DATA") != NULL;
        int is_jari = strstr(pages[p], "load case jari_synthetic") != NULL;
        if (synthetic != is_jari)
            fail_msg("page %d: SYNTHETIC DATA %s\n%s", p + 1, synthetic ? "on" : "missing",
                     pages[p]);
        jari += is_jari;
        rising += strstr(pages[p], "at the run's end (still rising: no peak)") != NULL;
    }
    hn_test_free_texts(pages, np);
    assert_true(jari >= 5 && np > jari);
    assert_true(rising >= 2);
    hn_test_rmdir(dir);
}

/* Runs that fail do not stop the study (as a sweep's do not): two
 * parameters that load at their bounds alone but not together (the reflex's
 * onset after its peak) fail a few candidates; their effects are left out,
 * every output is written, the failures and their first reasons are
 * printed and the exit status is 3 (written, some runs failed), as sweep's. */
static void test_failed_runs_are_counted_and_exit_3(void **state)
{
    (void)state;
    static char out[1 << 16];
    char dir[256], csv[512];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(csv, sizeof csv, "%s/fail.csv", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s sensitivity %s/models/female35.yaml --loadcase %s/models/loadcases/"
                         "jari_synthetic.yaml --case 2 --allow-paper-values --param "
                         "'damping_functions[1].onset_ms=60:119' --param "
                         "'damping_functions[1].peak_ms=81:149' --samples 4 --duration-ms 150 "
                         "--quiet --out %s",
                         HN_CLI, HN_SOURCE_DIR, HN_SOURCE_DIR, csv);
    print_message("%s", strstr(out, "headneck sensitivity:") ? strstr(out, "headneck sensitivity:")
                                                             : out);
    assert_int_equal(rc, 3);
    assert_non_null(strstr(out, "2 of 12 runs failed"));
    assert_non_null(strstr(out, "\n  run 2: the candidate model does not load: "));
    assert_non_null(strstr(out, "expected times strictly increasing"));
    char *t = hn_test_slurp(csv);
    assert_non_null(strstr(t, "12 runs (2 failed)"));
    assert_non_null(
        strstr(t, "\njari_synthetic,peak_head_rel_t1_deg,damping_functions[1].onset_ms,"));
    free(t);
    hn_test_rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_effects_are_the_coefficients),
        cmocka_unit_test(test_morris_design_moves_one_factor_at_a_time),
        cmocka_unit_test(test_morris_on_ishigami),
        cmocka_unit_test(test_sobol_on_ishigami),
        cmocka_unit_test(test_model_study_is_thread_independent),
        cmocka_unit_test(test_uncomputable_output_is_named_not_written),
        cmocka_unit_test(test_failed_runs_are_counted_and_exit_3),
        cmocka_unit_test(test_outputs_at_the_end_and_synthetic_targets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
