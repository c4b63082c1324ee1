/*
 * trig.h - sine and cosine of one angle at once, for the planar chain's
 * angles (docs/model.md §13.7).
 *
 * hn_sincos(x, &s, &c) gives sin x and cos x within 2 units in the last
 * place of 1 (absolute error at most 4.5e-16; tests/test_trig.c measures
 * the largest against libm) for |x| <= HN_SINCOS_MAX_RAD, exact at 0, odd
 * in s and even in c to the last bit. Beyond that range (and for infinities
 * and NaN) it returns libm's sin and cos.
 *
 * How: x = k π/2 + r with |r| <= π/4 (Cody–Waite: π/2 in three parts, the
 * first two short enough that k times them is exact), then the Taylor
 * polynomials of sin r (to r¹⁷) and cos r (to r¹⁸), whose truncation is
 * below 1e-19 on |r| <= π/4, and the quadrant k mod 4. Defined in the
 * header (static inline) so that a caller's independent angles can be
 * evaluated side by side, without a call each.
 */
#ifndef HN_TRIG_H
#define HN_TRIG_H

#include <math.h>

/* The range of the reduction: k = round(|x| 2/π) <= 637, so k times the
 * first two parts of π/2 (32 bits each) is exact. */
#define HN_SINCOS_MAX_RAD 1e3

/* π/2 = HN_PIO2_1 + HN_PIO2_2 + HN_PIO2_3 + 1.0e-37: π/2 rounded to 32
 * bits, the remainder rounded to 32 bits, the rest rounded to 53 bits. */
#define HN_PIO2_1 0x1.921fb544p+0
#define HN_PIO2_2 0x1.0b4611a6p-34
#define HN_PIO2_3 0x1.3198a2e037073p-69
#define HN_PIO4_RAD 0x1.921fb54442d18p-1 /* π/4 rounded down */
#define HN_2_OVER_PI 0x1.45f306dc9c883p-1

/* a0 + a1 z + … + a7 z⁷ by Estrin's scheme (three levels instead of
 * Horner's seven, so that the latency is short), z2 = z², z4 = z⁴. */
static inline double hn_poly8(const double a[8], double z, double z2, double z4)
{
    const double p01 = a[0] + a[1] * z, p23 = a[2] + a[3] * z;
    const double p45 = a[4] + a[5] * z, p67 = a[6] + a[7] * z;
    return (p01 + z2 * p23) + z4 * (p45 + z2 * p67);
}

/* sin r and cos r for |r| <= π/4 by their Taylor polynomials, the terms
 * as ±1/n! with n! exact in a double (18! < 2⁵³), so each coefficient is
 * the correctly rounded 1/n!. */
static inline void hn_sincos_kernel(double r, double *s, double *c)
{
    /* sin r = r + r z Σ (−1)^(k+1) z^k / (2k + 3)!, cos r = 1 − z/2 + z² Σ (−1)^k z^k / (2k + 4)! */
    static const double S[8] = {
        -1.0 / 6.0,        1.0 / 120.0,        -1.0 / 5040.0,          1.0 / 362880.0,
        -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
    static const double C[8] = {
        1.0 / 24.0,        -1.0 / 720.0,         1.0 / 40320.0,          -1.0 / 3628800.0,
        1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0, -1.0 / 6402373705728000.0};
    const double z = r * r, z2 = z * z, z4 = z2 * z2;
    const double ps = hn_poly8(S, z, z2, z4), pc = hn_poly8(C, z, z2, z4);
    const double sr = r + r * z * ps;
    /* cos r = 1 − z/2 + z² pc, with the rounding error of 1 − z/2 (exact
     * by Sterbenz, z/2 <= 0.31) added back */
    const double h = 0.5 * z, w = 1.0 - h;
    *c = w + (((1.0 - w) - h) + z2 * pc);
    *s = sr;
}

/* libm's, beyond the range (trig.c) */
void hn_sincos_libm(double x, double *s, double *c);

static inline __attribute__((always_inline)) void hn_sincos(double x, double *s, double *c)
{
    const double ax = fabs(x);
    if (ax <= HN_PIO4_RAD) { /* no reduction; sin |x| >= 0 takes x's sign (−0 too) */
        double sa;
        hn_sincos_kernel(ax, &sa, c);
        *s = copysign(sa, x);
        return;
    }
    if (!(ax <= HN_SINCOS_MAX_RAD)) { /* also infinities and NaN */
        hn_sincos_libm(x, s, c);
        return;
    }
    const int k = (int)(ax * HN_2_OVER_PI + 0.5);
    const double kf = (double)k;
    /* t exact (k·HN_PIO2_1 has at most 42 bits); w the rest of k π/2 */
    const double t = ax - kf * HN_PIO2_1;
    const double w = kf * HN_PIO2_2 + kf * HN_PIO2_3;
    const double r = t - w, r_lo = (t - r) - w;
    double s0, c0;
    hn_sincos_kernel(r, &s0, &c0);
    /* sin(r + r_lo) ≈ sin r + r_lo cos r, cos(r + r_lo) ≈ cos r − r_lo sin r */
    const double sr = s0 + r_lo * c0, cr = c0 - r_lo * s0;
    /* quadrant k mod 4: (sin, cos) = (sr, cr), (cr, −sr), (−sr, −cr), (−cr, sr) */
    const int q = k & 3;
    double sv = q & 1 ? cr : sr, cv = q & 1 ? sr : cr;
    if (q & 2)
        sv = -sv;
    if ((q + 1) & 2)
        cv = -cv;
    *s = signbit(x) ? -sv : sv;
    *c = cv;
}

#endif /* HN_TRIG_H */
