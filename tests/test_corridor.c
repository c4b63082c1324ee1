/* test_corridor.c - corridor files: the three forms, the Stemper data, bad files. */
#include "testutil.h"
#include "assess/corridor.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The Stemper et al. 2004 corridors, as bundled in models/stemper2004/
 * (real data; Apache-2.0, see its LICENSE). */
static const char *stemper_path(void)
{
    static char p[1024];
    snprintf(p, sizeof p, "%s/models/stemper2004/corridors.csv", HN_SOURCE_DIR);
    return p;
}
#define STEMPER stemper_path()

static char *const dir = hn_test_dir; /* testutil.h */

static void path_of(char *p, size_t n, const char *name) { snprintf(p, n, "%s/%s", dir, name); }

/* A hand-made outline: out along the top (0,0.5) (10,5) (20,5), back along
 * the bottom (20,-1) (10,-1) (0,-0.5); the closing edge is x = 0 from -0.5
 * to 0.5 (gap 1 of a value span 6: 17 % <= 25 %). By hand, the vertical at
 * t = 0 meets the closing edge: [-0.5, 0.5]; at t = 5 the top is
 * 0.5 + 4.5·0.5 = 2.75 and the bottom -0.5 - 0.5·0.5 = -0.75; at 10..20:
 * [-1, 5]. */
static const char *outline =
    "test;test\nhead_x_mm;head_x_mm\ncorr;corr\nX;Y\n0;0.5\n10;5\n20;5\n20;-1\n10;-1\n0;-0.5\n";

static void test_outline_resamples_to_hand_values(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "outline.csv");
    hn_test_write(p, outline);
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(p, NULL, &s), HN_OK);
    assert_int_equal(s.n, 1);
    assert_int_equal(s.synthetic, 0);
    const hn_corridor *c = hn_corridor_find(&s, "head_x_mm");
    assert_non_null(c);
    double lo[21], hi[21];
    assert_int_equal(hn_corridor_resample(&s, c, 1.0, 21, lo, hi), HN_OK);
    assert_near(lo[0], -0.5, 1e-12);
    assert_near(hi[0], 0.5, 1e-12);
    assert_near(lo[5], -0.75, 1e-12);
    assert_near(hi[5], 2.75, 1e-12);
    for (int t = 10; t <= 20; t++) {
        assert_near(lo[t], -1.0, 1e-12);
        assert_near(hi[t], 5.0, 1e-12);
    }
    /* T = 25 ms is not covered: the error names the file, channel and range */
    double l2[26], h2[26];
    assert_int_not_equal(hn_corridor_resample(&s, c, 1.0, 26, l2, h2), HN_OK);
    const char *m = hn_last_error();
    assert_non_null(strstr(m, "outline.csv"));
    assert_non_null(strstr(m, "head_x_mm"));
    assert_non_null(strstr(m, "0.000 to 20.000"));
    hn_corridor_set_free(&s);
}

static void test_series_forms(void **state)
{
    (void)state;
    char p[512];
    /* (a) lo/hi and (b) mean/sd; by hand at t = 1.5: lo/hi interpolate to
     * (-0.5, 1.5); mean 10 + 1.5·2 = 13, sd 1 -> [12, 14]. The series
     * starting at 0.5 ms (within the 1 ms lead-in) holds its first value. */
    path_of(p, sizeof p, "series.csv");
    hn_test_write(
        p, "# synthetic\ntime_ms,head_z_mm_lo,head_z_mm_hi,head_theta_deg_mean,head_theta_deg_sd\n"
           "0.5,-1,1,11,1\n1,-1,1,12,1\n2,0,2,14,1\n3,0,2,16,1\n");
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(p, NULL, &s), HN_OK);
    assert_int_equal(s.n, 2);
    assert_int_equal(s.synthetic, 1); /* "# synthetic" */
    double lo[4], hi[4];
    assert_int_equal(
        hn_corridor_resample(&s, hn_corridor_find(&s, "head_theta_deg"), 0.5, 4, lo, hi), HN_OK);
    assert_near(lo[0], 10, 1e-12); /* t = 0 held at t = 0.5: 11 - 1 */
    assert_near(lo[3], 12, 1e-12);
    assert_near(hi[3], 14, 1e-12);
    assert_int_equal(hn_corridor_resample(&s, hn_corridor_find(&s, "head_z_mm"), 0.5, 4, lo, hi),
                     HN_OK);
    assert_near(lo[3], -0.5, 1e-12);
    assert_near(hi[3], 1.5, 1e-12);
    hn_corridor_set_free(&s);
}

static void test_stemper_file(void **state)
{
    (void)state;
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(STEMPER, NULL, &s), HN_OK);
    assert_string_equal(s.source, "Stemper");
    assert_int_equal(s.synthetic, 0); /* real PMHS data */
    assert_int_equal(s.n, 7);
    const char *want[7] = {"head_rel_t1_deg", "head_x_rel_t1_mm", "c2c3_deg", "c3c4_deg",
                           "c4c5_deg",        "c5c6_deg",         "c6c7_deg"};
    for (int i = 0; i < 7; i++)
        assert_non_null(hn_corridor_find(&s, want[i]));
    /* HT1 angle at 100 ms, read off the file: the top bound runs from
     * (97.782, 37.177) to (101.060, 40.464) (lines 24-25), the bottom from
     * (99.920, 9.933) to (105.015, 12.221) (lines 44-43); linear
     * interpolation gives hi = 39.401, lo = 9.969. */
    const hn_corridor *c = hn_corridor_find(&s, "head_rel_t1_deg");
    assert_near(c->t0_ms, 0.178, 1e-3);
    assert_near(c->t1_ms, 126.512, 1e-3);
    double lo[127], hi[127];
    assert_int_equal(hn_corridor_resample(&s, c, 1.0, 127, lo, hi), HN_OK);
    assert_true(hi[100] > 37.177 && hi[100] < 40.464);
    assert_true(lo[100] > 9.933 && lo[100] < 12.221);
    assert_near(hi[100], 39.401, 0.01);
    assert_near(lo[100], 9.969, 0.01);
    /* retraction: rearward negative in Stemper and in our S frame; at
     * 100 ms both bounds are rearward */
    c = hn_corridor_find(&s, "head_x_rel_t1_mm");
    assert_int_equal(hn_corridor_resample(&s, c, 1.0, 127, lo, hi), HN_OK);
    assert_true(hi[100] < 0 && lo[100] < hi[100]);
    assert_near(hn_corridor_set_common_end_ms(&s), 126.342, 1e-3);
    /* not covering 130 ms; the advice is the whole set's end (c2c3's 132 ms,
     * whose own end it gave, failed next on head_rel_t1's 126.5) */
    double l2[201], h2[201];
    assert_int_not_equal(hn_corridor_resample(&s, c, 1.0, 131, l2, h2), HN_OK);
    assert_non_null(strstr(hn_last_error(), "head_x_rel_t1_mm"));
    assert_int_not_equal(
        hn_corridor_resample(&s, hn_corridor_find(&s, "c2c3_deg"), 1.0, 201, l2, h2), HN_OK);
    assert_non_null(strstr(hn_last_error(), "(narrow the evaluation to at most 126 ms)"));
    /* a corridor that starts late: no shorter window mends it, so the
     * advice is not one (it said "narrow the evaluation to at most 126 ms"
     * for any window, 126 ms included) */
    hn_corridor late = *c;
    late.t0_ms = 2.0;
    assert_int_not_equal(hn_corridor_resample(&s, &late, 1.0, 100, l2, h2), HN_OK);
    print_message("  %s\n", hn_last_error());
    assert_non_null(strstr(hn_last_error(), "starts at 2.000 ms: a corridor must start at 0"));
    assert_null(strstr(hn_last_error(), "narrow"));
    hn_corridor_set_free(&s);
    /* the second set */
    assert_int_equal(hn_corridor_set_load(STEMPER, "Humm", &s), HN_OK);
    assert_int_equal(s.n, 5);
    assert_null(hn_corridor_find(&s, "head_rel_t1_deg"));
    hn_corridor_set_free(&s);
    /* a source it does not have: refused, naming those it has */
    assert_int_not_equal(hn_corridor_set_load(STEMPER, "Nobody", &s), HN_OK);
    assert_non_null(strstr(hn_last_error(),
                           "no columns with source 'Nobody' (its sources: 'Stemper', 'Humm')"));
}

static void expect_bad(const char *name, const char *text, const char *needle)
{
    char p[512];
    path_of(p, sizeof p, name);
    hn_test_write(p, text);
    hn_corridor_set s;
    assert_int_not_equal(hn_corridor_set_load(p, NULL, &s), HN_OK);
    const char *msg = hn_last_error();
    if (!strstr(msg, name) || !strstr(msg, needle))
        fail_msg("message for %s: '%s' (expected '%s')", name, msg, needle);
}

static void test_bad_files(void **state)
{
    (void)state;
    expect_bad("unsorted.csv", "time_ms,head_x_mm_lo,head_x_mm_hi\n0,0,1\n2,0,1\n1,0,1\n",
               "time_ms");
    expect_bad("nan.csv", "time_ms,head_x_mm_lo,head_x_mm_hi\n0,0,1\n1,nan,1\n", ":3:");
    expect_bad("units.csv", "time_ms,head_x_cm_lo,head_x_cm_hi\n0,0,1\n1,0,1\n",
               "expected head_x_mm");
    expect_bad("unknown.csv", "time_ms,neck_x_mm_lo,neck_x_mm_hi\n0,0,1\n1,0,1\n",
               "unknown channel");
    expect_bad("nopartner.csv", "time_ms,head_x_mm_lo\n0,0\n1,0\n", "head_x_mm_hi");
    expect_bad("lohi.csv", "time_ms,head_x_mm_lo,head_x_mm_hi\n0,2,1\n1,0,1\n", "lo 2 > hi 1");
    expect_bad("notime.csv", "time_s,head_x_mm_lo,head_x_mm_hi\n0,0,1\n", "time_ms");
    expect_bad("open.csv", "t;t\nhead_x_mm;head_x_mm\ncorr;corr\nX;Y\n0;0.5\n10;5\n20;5\n",
               "does not close");
    expect_bad(
        "bowtie.csv",
        "t;t\nhead_x_mm;head_x_mm\ncorr;corr\nX;Y\n0;0.5\n10;5\n20;-1\n20;5\n10;-1\n0;-0.5\n",
        "intersects itself");
    expect_bad("polynan.csv", "t;t\nhead_x_mm;head_x_mm\ncorr;corr\nX;Y\n0;0.5\n10;nan\n20;5\n",
               ":6:2");
    expect_bad("polyunits.csv", "t;t\nhead_x_cm;head_x_cm\ncorr;corr\nX;Y\n0;0.5\n10;5\n20;5\n",
               "expected head_x_mm");
    expect_bad("header.csv", "t;t\nhead_x_mm;head_x_mm\ncorr;corr\nX;Z\n0;0.5\n", "expected 'Y'");
}

static void test_missing_channel_and_late_start(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "late.csv");
    /* starts at 3 ms: beyond the 1 ms lead-in, so [0, T] is not covered */
    hn_test_write(p, "time_ms,head_x_mm_lo,head_x_mm_hi\n3,0,1\n10,0,1\n");
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(p, NULL, &s), HN_OK);
    assert_null(hn_corridor_find(&s, "head_z_mm"));
    double lo[6], hi[6];
    assert_int_not_equal(hn_corridor_resample(&s, &s.c[0], 1.0, 6, lo, hi), HN_OK);
    assert_non_null(strstr(hn_last_error(), "starts at 3.000 ms"));
    hn_corridor_set_free(&s);
}

/* The word "synthetic" in any case marks generated data; nothing else does. */
static void test_synthetic_word(void **state)
{
    (void)state;
    assert_int_equal(hn_text_says_synthetic("SYNTHETIC corridors - virtual population"), 1);
    assert_int_equal(hn_text_says_synthetic("a Synthetic pulse"), 1);
    assert_int_equal(hn_text_says_synthetic("x\nsynthetic"), 1);
    assert_int_equal(hn_text_says_synthetic("synthetiC"), 1);
    assert_int_equal(hn_text_says_synthetic("synthesis of PMHS data"), 0);
    assert_int_equal(hn_text_says_synthetic("synthe"), 0);
    assert_int_equal(hn_text_says_synthetic(""), 0);
    assert_int_equal(hn_text_says_synthetic(NULL), 0);
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(
                         HN_SOURCE_DIR "/models/corridors/jari_synthetic_corridors.csv", NULL, &s),
                     HN_OK);
    assert_int_equal(s.synthetic, 1);
    /* whose virtual population: the file's "Model:" line; a best case is a
     * pipeline check for that model alone (the report called female35's
     * population female35_active's own) */
    assert_string_equal(s.population, "female35");
    char text[300];
    assert_string_equal(hn_corridor_synthetic_best(&s, "female35", text, sizeof text),
                        HN_BEST_SYNTHETIC);
    hn_corridor_synthetic_best(&s, "female35_active", text, sizeof text);
    assert_string_equal(text, "against a virtual population of female35, not of "
                              "female35_active: neither a pipeline check nor a validation");
    hn_corridor_set_free(&s);
}

/* An outline closed explicitly (its last point its first) is closed, however
 * wide its start: it was refused "does not close", the dropped repeat's new
 * last point set against the first; an open one with that gap still is. */
static void test_explicitly_closed_outline(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/closed.csv", hn_test_dir);
    static const char *const head = "Lab;Lab\nC45;C45\ncorr;corr\nX;Y\n";
    char text[512];
    snprintf(text, sizeof text, "%s0;-2\n50;1\n100;5\n100;9\n50;5\n0;2\n0;-2\n", head);
    hn_test_write(path, text);
    hn_corridor_set s;
    if (hn_corridor_set_load(path, NULL, &s) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(s.n, 1);
    hn_corridor_set_free(&s);
    snprintf(text, sizeof text, "%s0;-2\n50;1\n100;5\n100;9\n50;5\n0;0\n", head);
    hn_test_write(path, text);
    assert_int_equal(hn_corridor_set_load(path, NULL, &s), HN_OK); /* within 25 %: closes */
    hn_corridor_set_free(&s);
    snprintf(text, sizeof text, "%s0;-2\n50;1\n100;5\n100;9\n50;5\n0;7\n", head);
    hn_test_write(path, text);
    assert_int_equal(hn_corridor_set_load(path, NULL, &s), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "does not close"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outline_resamples_to_hand_values),
        cmocka_unit_test(test_series_forms),
        cmocka_unit_test(test_stemper_file),
        cmocka_unit_test(test_synthetic_word),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_missing_channel_and_late_start),
        cmocka_unit_test(test_explicitly_closed_outline),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
