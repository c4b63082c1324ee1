/*
 * curve.h - monotone piecewise cubic curves: the torque-angle springs and
 * the damping functions c(t) of the model files (docs/model.md §4).
 *
 * A piecewise cubic Hermite interpolant through (x[i], y[i]) with
 * Fritsch-Carlson slopes (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17):
 * monotone on every interval where the data are, flat at local extrema.
 * Outside [x[0], x[n-1]] it continues linearly with the end slopes.
 */
#ifndef HN_CURVE_H
#define HN_CURVE_H

#include "headneck.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hn_curve {
    int n;     /* number of knots (>= 2) */
    double *x; /* knots, strictly increasing */
    double *y; /* values at the knots */
    double *d; /* slopes at the knots (Fritsch-Carlson) */
    /* cum[k] = the integral from x[0] to x[k], summed interval by interval
     * in order (so hn_curve_integral's bits do not depend on the table) */
    double *cum;
} hn_curve;

/* Build from n points; x must be strictly increasing and finite. Returns
 * HN_OK or HN_ERR_INVALID (message names the offending index). */
hn_status hn_curve_init(hn_curve *c, const double *x, const double *y, int n);
void hn_curve_free(hn_curve *c);
double hn_curve_eval(const hn_curve *c, double x);
double hn_curve_deriv(const hn_curve *c, double x);
/* The exact integral of the interpolant (with its linear extrapolation) over [a, b]. */
double hn_curve_integral(const hn_curve *c, double a, double b);
/* Index of the first i with y[i+1] <= y[i] (not strictly increasing), or -1. */
int hn_curve_first_nonincreasing(const double *y, int n);

#ifdef __cplusplus
}
#endif

#endif /* HN_CURVE_H */
