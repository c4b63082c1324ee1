/*
 * curve.c - monotone piecewise cubic Hermite curves (see curve.h).
 *
 * Slopes after Fritsch & Carlson (1980), "Monotone piecewise cubic
 * interpolation", SIAM J. Numer. Anal. 17(2):238-246, in its standard form:
 *  1. secant slopes delta_k = (y[k+1] - y[k]) / (x[k+1] - x[k]);
 *  2. initial slopes: the average of the neighbouring secants inside, the
 *     one-sided secant at the two ends; zero where the secants change sign
 *     or either is zero (local extrema and flat parts stay flat);
 *  3. on each interval with alpha = d_k/delta_k, beta = d_{k+1}/delta_k, if
 *     alpha^2 + beta^2 > 9 both slopes are scaled by 3/sqrt(alpha^2+beta^2),
 *     which is sufficient for monotonicity on that interval.
 * The torque-angle springs (docs/model.md §4) need monotone curves: a physical dummy
 * must be buildable from them; the damping functions must stay within their
 * table values.
 */
#include "numerics/curve.h"
#include "base/base.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int hn_curve_first_nonincreasing(const double *y, int n)
{
    for (int i = 0; i + 1 < n; i++)
        if (!(y[i + 1] > y[i])) /* also catches NaN */
            return i;
    return -1;
}

void hn_curve_free(hn_curve *c)
{
    if (!c)
        return;
    free(c->x);
    free(c->y);
    free(c->d);
    free(c->cum);
    memset(c, 0, sizeof *c);
}

static void fritsch_carlson_slopes(int n, const double *x, const double *y, double *d)
{
    /* secants are recomputed where needed rather than stored */
#define SECANT(k) ((y[(k) + 1] - y[(k)]) / (x[(k) + 1] - x[(k)]))
    d[0] = SECANT(0);
    d[n - 1] = SECANT(n - 2);
    for (int k = 1; k < n - 1; k++) {
        double a = SECANT(k - 1), b = SECANT(k);
        d[k] = (a == 0.0 || b == 0.0 || (a > 0.0) != (b > 0.0)) ? 0.0 : 0.5 * (a + b);
    }
    for (int k = 0; k < n - 1; k++) {
        double delta = SECANT(k);
        if (delta == 0.0) {
            d[k] = d[k + 1] = 0.0;
            continue;
        }
        double alpha = d[k] / delta, beta = d[k + 1] / delta;
        double r2 = alpha * alpha + beta * beta;
        if (r2 > 9.0) {
            double tau = 3.0 / sqrt(r2);
            d[k] = tau * alpha * delta;
            d[k + 1] = tau * beta * delta;
        }
    }
#undef SECANT
}

hn_status hn_curve_init(hn_curve *c, const double *x, const double *y, int n)
{
    memset(c, 0, sizeof *c);
    if (n < 2)
        return hn_error(HN_ERR_INVALID, "curve: %d point(s), expected at least 2", n);
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return hn_error(HN_ERR_INVALID, "curve: point %d (%g, %g) is not finite", i, x[i],
                            y[i]);
        if (i > 0 && !(x[i] > x[i - 1]))
            return hn_error(HN_ERR_INVALID,
                            "curve: point %d: x = %g does not increase (previous %g)", i, x[i],
                            x[i - 1]);
    }
    c->x = malloc((size_t)n * sizeof *c->x);
    c->y = malloc((size_t)n * sizeof *c->y);
    c->d = malloc((size_t)n * sizeof *c->d);
    c->cum = malloc((size_t)n * sizeof *c->cum);
    if (!c->x || !c->y || !c->d || !c->cum) {
        hn_curve_free(c);
        return hn_error(HN_ERR_NOMEM, "curve: out of memory for %d points", n);
    }
    memcpy(c->x, x, (size_t)n * sizeof *x);
    memcpy(c->y, y, (size_t)n * sizeof *y);
    c->n = n;
    fritsch_carlson_slopes(n, c->x, c->y, c->d);
    c->cum[0] = 0.0;
    for (int k = 0; k + 1 < n; k++) {
        /* the full interval: h(y0 + y1)/2 + h²(d0 - d1)/12 */
        double h = c->x[k + 1] - c->x[k];
        c->cum[k + 1] = c->cum[k] + (0.5 * h * (c->y[k] + c->y[k + 1]) +
                                     h * h * (c->d[k] - c->d[k + 1]) / 12.0);
    }
    return HN_OK;
}

/* The interval k with x[k] <= v < x[k+1], for x[0] <= v <= x[n-1]. */
static int interval(const hn_curve *c, double v)
{
    int lo = 0, hi = c->n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (v >= c->x[mid])
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double hn_curve_eval(const hn_curve *c, double v)
{
    if (c->n < 2)
        return 0.0;
    int n = c->n;
    if (v <= c->x[0])
        return c->y[0] + c->d[0] * (v - c->x[0]);
    if (v >= c->x[n - 1])
        return c->y[n - 1] + c->d[n - 1] * (v - c->x[n - 1]);
    int k = interval(c, v);
    double h = c->x[k + 1] - c->x[k], t = (v - c->x[k]) / h;
    double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * c->y[k] + (t3 - 2 * t2 + t) * h * c->d[k] +
           (-2 * t3 + 3 * t2) * c->y[k + 1] + (t3 - t2) * h * c->d[k + 1];
}

double hn_curve_deriv(const hn_curve *c, double v)
{
    if (c->n < 2)
        return 0.0;
    int n = c->n;
    if (v <= c->x[0])
        return c->d[0];
    if (v >= c->x[n - 1])
        return c->d[n - 1];
    int k = interval(c, v);
    double h = c->x[k + 1] - c->x[k], t = (v - c->x[k]) / h;
    double t2 = t * t;
    return ((6 * t2 - 6 * t) * (c->y[k] - c->y[k + 1])) / h + (3 * t2 - 4 * t + 1) * c->d[k] +
           (3 * t2 - 2 * t) * c->d[k + 1];
}

/* ∫ from x[k] to x[k] + t·h of the Hermite cubic of interval k (t in [0, 1]):
 * h times the integrals of the four basis polynomials from 0 to t. */
static double segment_integral(const hn_curve *c, int k, double t)
{
    double h = c->x[k + 1] - c->x[k];
    double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
    double i00 = 0.5 * t4 - t3 + t, i10 = 0.25 * t4 - (2.0 / 3.0) * t3 + 0.5 * t2;
    double i01 = -0.5 * t4 + t3, i11 = 0.25 * t4 - t3 / 3.0;
    return h * (i00 * c->y[k] + i10 * h * c->d[k] + i01 * c->y[k + 1] + i11 * h * c->d[k + 1]);
}

/* Antiderivative F(v) = ∫ from x[0] to v, including the linear extrapolation. */
static double antiderivative(const hn_curve *c, double v)
{
    int n = c->n;
    if (v <= c->x[0]) {
        double u = v - c->x[0];
        return c->y[0] * u + 0.5 * c->d[0] * u * u;
    }
    int last = v >= c->x[n - 1] ? n - 1 : interval(c, v);
    double sum = c->cum[last]; /* the whole intervals before v's, as hn_curve_init summed them */
    if (last == n - 1) {
        double u = v - c->x[n - 1];
        return sum + c->y[n - 1] * u + 0.5 * c->d[n - 1] * u * u;
    }
    return sum + segment_integral(c, last, (v - c->x[last]) / (c->x[last + 1] - c->x[last]));
}

double hn_curve_integral(const hn_curve *c, double a, double b)
{
    if (c->n < 2 || a == b)
        return 0.0;
    return antiderivative(c, b) - antiderivative(c, a);
}
