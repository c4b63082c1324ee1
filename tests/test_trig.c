/*
 * test_trig.c - hn_sincos (numerics/trig.h) against libm's sin and cos:
 * within 2 units in the last place of 1 (4.44e-16 absolute) on a dense
 * grid and at random points in [-1e3, 1e3], next to every multiple of π/2
 * there (where the reduction cancels) and at the kernel's seam π/4; exact
 * at 0; odd and even to the last bit; sin² + cos² within 4e-16 of 1; and
 * beyond the range (and at infinities and NaN) libm's own values.
 *
 * Measured (this test's points, glibc 2.36): the largest difference from
 * libm is 1.11e-16 = 0.5 unit of 1, the largest |sin² + cos² − 1| 2.2e-16.
 */
#include "testutil.h"
#include "numerics/trig.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define ULP1 0x1p-52 /* a unit in the last place of 1 */
#define BOUND (2.0 * ULP1)

typedef struct worst {
    double err, x, circle;
} worst;

/* One point against libm; the worst so far in w. */
static void check_at(double x, worst *w)
{
    double s, c;
    hn_sincos(x, &s, &c);
    double e = fmax(fabs(s - sin(x)), fabs(c - cos(x)));
    if (!(e <= BOUND))
        fail_msg("x = %.17g: sin %.17g (libm %.17g), cos %.17g (libm %.17g): %.3g > 2 ulp of 1", x,
                 s, sin(x), c, cos(x), e);
    if (e > w->err) {
        w->err = e;
        w->x = x;
    }
    double circle = fabs(s * s + c * c - 1.0);
    if (!(circle <= 4e-16))
        fail_msg("x = %.17g: sin² + cos² − 1 = %.3g", x, circle);
    w->circle = fmax(w->circle, circle);
}

static double uniform(uint64_t *r)
{
    *r = *r * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*r >> 11) / 9007199254740992.0;
}

static void test_against_libm(void **state)
{
    (void)state;
    worst w = {0};
    for (long i = -2000000; i <= 2000000; i++) /* every 0.5 mrad over the range */
        check_at((double)i * 5e-4, &w);
    for (long i = -400000; i <= 400000; i++) /* denser where the chain's angles are */
        check_at((double)i * 1e-5 + 1e-7, &w);
    uint64_t r = 20261224;
    for (int i = 0; i < 1000000; i++)
        check_at((2.0 * uniform(&r) - 1.0) * HN_SINCOS_MAX_RAD, &w);
    for (int i = 0; i < 200000; i++) /* every binade down to tiny angles */
        check_at((uniform(&r) - 0.5) * ldexp(1.0, -(int)(uniform(&r) * 60.0)), &w);
    for (int k = 1; k <= 636; k++) { /* next to every multiple of π/2: the reduction cancels */
        double x = (double)k * 1.57079632679489661923;
        for (int d = -4; d <= 4; d++) {
            double y = x;
            for (int j = 0; j < (d < 0 ? -d : d); j++)
                y = nextafter(y, d < 0 ? 0.0 : INFINITY);
            check_at(y, &w);
            check_at(-y, &w);
        }
    }
    double seam = HN_PIO4_RAD; /* the kernel alone below it, the reduction above */
    for (int j = 0; j < 64; j++) {
        check_at(seam, &w);
        check_at(-seam, &w);
        seam = nextafter(seam, j < 32 ? INFINITY : 0.0);
    }
    print_message("largest difference from libm %.3g (%.2f ulp of 1) at x = %.17g; largest "
                  "|sin² + cos² − 1| %.3g\n",
                  w.err, w.err / ULP1, w.x, w.circle);
    assert_true(w.err <= BOUND);
}

static void test_exact_values(void **state)
{
    (void)state;
    double s, c;
    hn_sincos(0.0, &s, &c);
    assert_true(s == 0.0 && !signbit(s) && c == 1.0);
    hn_sincos(-0.0, &s, &c);
    assert_true(s == 0.0 && signbit(s) && c == 1.0); /* libm's -0 */
    /* a tiny angle: sin x = x and cos x = 1 in doubles */
    hn_sincos(1e-20, &s, &c);
    assert_true(s == 1e-20 && c == 1.0);
    /* hand values: sin π/6 = 1/2, cos π/3 = 1/2, sin π/2 = 1, cos π = -1 */
    hn_sincos(0.52359877559829887, &s, &c);
    assert_near(s, 0.5, BOUND);
    hn_sincos(1.0471975511965976, &s, &c);
    assert_near(c, 0.5, BOUND);
    hn_sincos(1.5707963267948966, &s, &c);
    assert_near(s, 1.0, BOUND);
    hn_sincos(3.1415926535897931, &s, &c);
    assert_near(c, -1.0, BOUND);
}

static void test_symmetry(void **state)
{
    (void)state;
    uint64_t r = 7;
    for (int i = 0; i < 200000; i++) {
        double x = uniform(&r) * (i % 2 ? HN_SINCOS_MAX_RAD : 3.0);
        double sp, cp, sm, cm;
        hn_sincos(x, &sp, &cp);
        hn_sincos(-x, &sm, &cm);
        if (sm != -sp || cm != cp)
            fail_msg("x = %.17g: sin(-x) %.17g, -sin(x) %.17g; cos(-x) %.17g, cos(x) %.17g", x, sm,
                     -sp, cm, cp);
    }
}

/* Beyond the reduction's range libm's values themselves: its k would no
 * longer make the first parts exact (and beyond 2³¹ would not fit in an
 * int). */
static void test_beyond_range_is_libm(void **state)
{
    (void)state;
    const double x[] = {
        nextafter(HN_SINCOS_MAX_RAD, INFINITY), -1.5e3, 1e6, -3.0e9, 1e22, 1e300, -1e308};
    for (size_t i = 0; i < sizeof x / sizeof *x; i++) {
        double s, c, ls = sin(x[i]), lc = cos(x[i]);
        hn_sincos(x[i], &s, &c);
        if (memcmp(&s, &ls, sizeof s) || memcmp(&c, &lc, sizeof c))
            fail_msg("x = %.17g: (%.17g, %.17g), libm (%.17g, %.17g)", x[i], s, c, ls, lc);
    }
    double s, c;
    hn_sincos(INFINITY, &s, &c);
    assert_true(isnan(s) && isnan(c));
    hn_sincos(NAN, &s, &c);
    assert_true(isnan(s) && isnan(c));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_libm),
        cmocka_unit_test(test_exact_values),
        cmocka_unit_test(test_symmetry),
        cmocka_unit_test(test_beyond_range_is_libm),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
