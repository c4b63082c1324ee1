/* test_iso18571.c - ISO/TS 18571 rating on worked examples. */
#include "testutil.h"
#include "assess/iso18571.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define N 1001 /* 100 ms at 10 kHz */

static double gauss(double i, double c)
{
    return 5.0 * exp(-0.5 * (i - c) * (i - c) / (50.0 * 50.0));
}

static void test_identical_signals_score_one(void **state)
{
    (void)state;
    static double r[N];
    for (int i = 0; i < N; i++)
        r[i] = gauss(i, 500) - 1.0;
    hn_iso18571 q;
    assert_int_equal(hn_iso18571_rate_10khz(r, r, N, &q), HN_OK);
    assert_near(q.Z, 1, 1e-15);
    assert_near(q.EP, 1, 1e-15);
    assert_near(q.EM, 1, 1e-15);
    assert_near(q.ES, 1, 1e-15);
    assert_near(q.R, 1, 1e-15);
    assert_string_equal(q.grade, "excellent");
    /* the same through the resampling entry (1 ms samples -> 10 kHz) */
    double a[101];
    for (int i = 0; i < 101; i++)
        a[i] = sin(0.05 * i) + 0.01 * i * i;
    assert_int_equal(hn_iso18571_rate(a, a, 101, 1.0, &q), HN_OK);
    assert_near(q.R, 1, 1e-15);
    /* straight lines, where every shift correlates perfectly and rounding
     * alone decided (38 % of these two-sample ramps rated 0.894): shift 0 */
    for (int k = 1; k <= 2000; k++) {
        double ramp[2] = {0.0, -0.37e-6 * k};
        assert_int_equal(hn_iso18571_rate(ramp, ramp, 2, 1.0, &q), HN_OK);
        if (q.R != 1.0 || q.shift != 0)
            fail_msg("ramp %d: R %.17g, shift %d", k, q.R, q.shift);
    }
}

/* Worked example 1: the signal is the reference pulse 40 samples (4 ms)
 * late. The overlapping parts at shift 40 are identical (ρ = 1), so the
 * best shift is +40; the maximum shift is ε_P·N = 0.2·1001 = 200.2 samples,
 * E_P = (200.2 − 40)/200.2 = 0.800200; after the shift both are equal:
 * E_M = E_S = 1. */
static void test_time_shift(void **state)
{
    (void)state;
    static double r[N], s[N];
    for (int i = 0; i < N; i++) {
        r[i] = gauss(i, 500);
        s[i] = gauss(i, 540);
    }
    hn_iso18571 q;
    assert_int_equal(hn_iso18571_rate_10khz(s, r, N, &q), HN_OK);
    assert_int_equal(q.shift, 40);
    assert_near(q.EP, (200.2 - 40) / 200.2, 1e-12);
    assert_near(q.EM, 1, 1e-12);
    assert_near(q.ES, 1, 1e-12);
    /* Z on the unshifted pair, by its definition (δi = 0.25, δo = 2.5) */
    double z = 0;
    for (int i = 0; i < N; i++) {
        double d = fabs(s[i] - r[i]);
        z += d <= 0.25 ? 1 : d >= 2.5 ? 0 : pow((2.5 - d) / 2.25, 2);
    }
    assert_near(q.Z, z / N, 1e-12);
    assert_near(q.R, 0.4 * q.Z + 0.2 * (q.EP + 2), 1e-12);
    /* the other way round: shift -40, same E_P */
    assert_int_equal(hn_iso18571_rate_10khz(r, s, N, &q), HN_OK);
    assert_int_equal(q.shift, -40);
    assert_near(q.EP, (200.2 - 40) / 200.2, 1e-12);
}

/* Worked example 2: a rectangular pulse (samples 300..699 = 2, else 0) and
 * the same scaled by 1.2. Correlation is scale-free: shift 0, E_P = 1.
 * Warping cannot lower the cost (every plateau sample costs at least
 * (0.4)² wherever it is matched), so the path is the diagonal and
 * ε_mag = Σ|0.4| / Σ|2| = 0.2: E_M = (0.5 − 0.2)/0.5 = 0.6. Slopes scale by
 * 1.2 too: ε_slope = 0.2, E_S = (2 − 0.2)/2 = 0.9. Corridor: max|ref| = 2,
 * δi = 0.1, δo = 1; on the plateau |d| = 0.4 scores ((1 − 0.4)/0.9)² = 4/9,
 * elsewhere 1: Z = (601 + 400·4/9)/1001 = 0.7779998.
 * R = 0.4·0.7779998 + 0.2·(1 + 0.6 + 0.9) = 0.8111999: "good". */
static void test_scaled_rectangle(void **state)
{
    (void)state;
    static double r[N], s[N];
    for (int i = 0; i < N; i++) {
        r[i] = i >= 300 && i < 700 ? 2.0 : 0.0;
        s[i] = 1.2 * r[i];
    }
    hn_iso18571 q;
    assert_int_equal(hn_iso18571_rate_10khz(s, r, N, &q), HN_OK);
    assert_int_equal(q.shift, 0);
    assert_near(q.EP, 1, 0);
    assert_near(q.eps_mag, 0.2, 1e-12);
    assert_near(q.EM, 0.6, 1e-12);
    assert_near(q.eps_slope, 0.2, 1e-12);
    assert_near(q.ES, 0.9, 1e-12);
    assert_near(q.Z, (601 + 400 * 4.0 / 9.0) / 1001, 1e-12);
    assert_near(q.R, 0.8111999, 1e-6);
    assert_string_equal(q.grade, "good");
}

/* Worked example 3: an offset of 3 % of max|ref| lies inside the inner
 * corridor (5 %): Z = 1; correlation and slopes ignore offsets: E_P = 1,
 * E_S = 1; the magnitude score is below 1 (a nonzero L1 difference). */
static void test_small_offset(void **state)
{
    (void)state;
    static double r[N], s[N];
    for (int i = 0; i < N; i++) {
        r[i] = 10.0 * sin(2 * 3.14159265358979 * i / 1000.0);
        s[i] = r[i] + 0.3;
    }
    hn_iso18571 q;
    assert_int_equal(hn_iso18571_rate_10khz(s, r, N, &q), HN_OK);
    assert_near(q.Z, 1, 0);
    assert_near(q.EP, 1, 0);
    assert_near(q.ES, 1, 1e-9);
    assert_true(q.EM > 0.8 && q.EM < 1);
}

static void test_grades_and_errors(void **state)
{
    (void)state;
    assert_string_equal(hn_iso18571_grade(0.95), "excellent");
    assert_string_equal(hn_iso18571_grade(0.94), "good");
    assert_string_equal(hn_iso18571_grade(0.81), "good");
    assert_string_equal(hn_iso18571_grade(0.80), "fair");
    assert_string_equal(hn_iso18571_grade(0.59), "fair");
    assert_string_equal(hn_iso18571_grade(0.58), "poor");
    double a[5] = {0};
    hn_iso18571 q;
    assert_int_not_equal(hn_iso18571_rate_10khz(a, a, 5, &q), HN_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical_signals_score_one),
        cmocka_unit_test(test_time_shift),
        cmocka_unit_test(test_scaled_rectangle),
        cmocka_unit_test(test_small_offset),
        cmocka_unit_test(test_grades_and_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
