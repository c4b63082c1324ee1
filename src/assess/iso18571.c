/*
 * iso18571.c - ISO/TS 18571:2014 objective rating metric (see iso18571.h).
 *
 * The standard is not reproduced here; the formulas follow its published
 * description (ISO/TS 18571:2014 clause 5, "Calculation of the rating";
 * Barbat et al. 2013, "Objective rating metric for dynamic systems", ESV
 * paper 13-0220, which introduced it) and agree with the public reference
 * implementations (e.g. the objective_rating_metrics Python package), which
 * were read, not copied. Parameters (the standard's Table 1):
 *   corridor   a0 = 0.05 (inner half-width δi = a0·max|ref|),
 *              b0 = 0.50 (outer δo = b0·max|ref|), kz = 2;
 *   phase      ε_P = 0.2 (maximum shift: 20 % of the interval), kp = 1;
 *   magnitude  ε_M = 0.5, km = 1 (after phase shift and dynamic time warping);
 *   slope      ε_S = 2.0, ks = 1 (forward differences, 10-point moving average);
 *   weights    R = 0.4 Z + 0.2 EP + 0.2 EM + 0.2 ES;
 *   grades     excellent R > 0.94, good R > 0.80, fair R > 0.58, else poor.
 * Sampling at 10 kHz, as the standard requires.
 */
#include "assess/iso18571.h"
#include "base/base.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ISO_A0 0.05
#define ISO_B0 0.5
#define ISO_KZ 2.0
#define ISO_EPS_P 0.2
#define ISO_EPS_M 0.5
#define ISO_EPS_S 2.0
#define ISO_DTW_WINDOW                                                                             \
    0.1 /* Sakoe-Chiba band, fraction of the length (as the reference implementations) */
#define ISO_SLOPE_AVG 10 /* moving-average points for the slope */

const char *hn_iso18571_grade(double R)
{
    if (R > 0.94)
        return "excellent";
    if (R > 0.80)
        return "good";
    if (R > 0.58)
        return "fair";
    return "poor";
}

/* Corridor score (clause 5.2): mean over time of
 * C = 1 inside δi, 0 outside δo, ((δo − |d|)/(δo − δi))^kz between. */
static double corridor_score(const double *s, const double *r, size_t n)
{
    double tmax = 0;
    for (size_t i = 0; i < n; i++)
        tmax = fmax(tmax, fabs(r[i]));
    double di = ISO_A0 * tmax, dout = ISO_B0 * tmax, sum = 0;
    for (size_t i = 0; i < n; i++) {
        double d = fabs(s[i] - r[i]);
        if (d <= di)
            sum += 1.0;
        else if (d < dout)
            sum += pow((dout - d) / (dout - di), ISO_KZ);
    }
    return sum / (double)n;
}

/* Pearson correlation of a[0..m-1] and b[0..m-1]; NaN if either is constant. */
static double pearson(const double *a, const double *b, size_t m)
{
    double ma = 0, mb = 0;
    for (size_t i = 0; i < m; i++)
        ma += a[i], mb += b[i];
    ma /= (double)m, mb /= (double)m;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < m; i++) {
        double x = a[i] - ma, y = b[i] - mb;
        sab += x * y, saa += x * x, sbb += y * y;
    }
    if (!(saa > 0) || !(sbb > 0))
        return NAN;
    return sab / sqrt(saa * sbb);
}

/* Phase (clause 5.3): the shift k (|k| <= ε_P·N) maximising the
 * cross-correlation of the overlapping parts; zero shift wins ties, then
 * smaller |k|, a tie being within ISO_RHO_TIE: on a straight segment every
 * shift correlates perfectly, and rounding alone must not pick one (two
 * identical ramps rated 0.894, their phase 0.545, in 38 % of cases). k > 0:
 * signal[i + k] is compared with reference[i]. */
#define ISO_RHO_TIE 1e-12
static int best_shift(const double *s, const double *r, size_t n)
{
    int kmax = (int)floor(ISO_EPS_P * (double)n);
    int best = 0;
    double rho_best = -INFINITY;
    for (int a = 0; a <= kmax; a++) {
        for (int sg = 1; sg >= -1; sg -= 2) {
            int k = sg * a;
            if (a == 0 && sg < 0)
                continue;
            size_t m = n - (size_t)a;
            if (m < 2)
                continue;
            double rho = k >= 0 ? pearson(s + k, r, m) : pearson(s, r - k, m);
            if (isfinite(rho) && (rho_best == -INFINITY || rho > rho_best + ISO_RHO_TIE)) {
                rho_best = rho;
                best = k;
            }
        }
    }
    return best;
}

/* Dynamic time warping of x and y (length m) with squared-difference cost,
 * steps (1,0), (0,1), (1,1) of weight 1, inside a Sakoe-Chiba band of half
 * width w; the warped sequences along the optimal path are returned. */
static hn_status dtw(const double *x, const double *y, size_t m, double **xw, double **yw,
                     size_t *len)
{
    size_t w = (size_t)ceil(ISO_DTW_WINDOW * (double)m);
    size_t bw = 2 * w + 1; /* band: column j = i − w + b, b = 0 .. bw-1 */
    unsigned char *dir = malloc(m * bw);
    double *prev = malloc(bw * sizeof *prev), *cur = malloc(bw * sizeof *cur);
    *xw = malloc(2 * m * sizeof **xw);
    *yw = malloc(2 * m * sizeof **yw);
    if (!dir || !prev || !cur || !*xw || !*yw) {
        free(dir), free(prev), free(cur), free(*xw), free(*yw);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    for (size_t i = 0; i < m; i++) {
        for (size_t b = 0; b < bw; b++) {
            long j = (long)i - (long)w + (long)b;
            cur[b] = INFINITY;
            dir[i * bw + b] = 0;
            if (j < 0 || j >= (long)m)
                continue;
            double c = (x[i] - y[j]) * (x[i] - y[j]);
            if (i == 0 && j == 0) {
                cur[b] = c;
                continue;
            }
            /* candidates: diagonal (i-1, j-1) = prev[b]; up (i-1, j) = prev[b+1];
             * left (i, j-1) = cur[b-1] */
            double dg = i > 0 && j > 0 ? prev[b] : INFINITY;
            double up = i > 0 && b + 1 < bw ? prev[b + 1] : INFINITY;
            double lf = j > 0 && b > 0 ? cur[b - 1] : INFINITY;
            double v = dg;
            unsigned char d = 1;
            if (up < v)
                v = up, d = 2;
            if (lf < v)
                v = lf, d = 3;
            cur[b] = v + c;
            dir[i * bw + b] = d;
        }
        double *t = prev;
        prev = cur;
        cur = t;
    }
    /* backtrack from (m-1, m-1) */
    size_t i = m - 1, j = m - 1, k = 0;
    for (;;) {
        (*xw)[k] = x[i];
        (*yw)[k] = y[j];
        k++;
        if (i == 0 && j == 0)
            break;
        size_t b = j + w - i;
        unsigned char d = dir[i * bw + b];
        if (d == 1)
            i--, j--;
        else if (d == 2)
            i--;
        else if (d == 3)
            j--;
        else
            break; /* cannot happen: (0,0) is reachable from every band cell */
    }
    *len = k; /* reversed order; irrelevant for the sums that use it */
    free(dir), free(prev), free(cur);
    return HN_OK;
}

/* ((ε_max − ε)/ε_max)^1, clamped to [0, 1] (clauses 5.4, 5.5, k = 1). */
static double linear_score(double eps, double eps_max)
{
    if (!(eps > 0))
        return 1.0;
    if (eps >= eps_max)
        return 0.0;
    return (eps_max - eps) / eps_max;
}

/* Forward differences, then a moving average over ISO_SLOPE_AVG points
 * (window i−4 .. i+5, clipped at the ends); out has m − 1 values. */
static void slope(const double *x, size_t m, double dt, double *d, double *out)
{
    for (size_t i = 0; i + 1 < m; i++)
        d[i] = (x[i + 1] - x[i]) / dt;
    size_t nd = m - 1;
    for (size_t i = 0; i < nd; i++) {
        long a = (long)i - (ISO_SLOPE_AVG / 2 - 1), b = (long)i + ISO_SLOPE_AVG / 2;
        if (a < 0)
            a = 0;
        if (b > (long)nd - 1)
            b = (long)nd - 1;
        double s = 0;
        for (long k = a; k <= b; k++)
            s += d[k];
        out[i] = s / (double)(b - a + 1);
    }
}

static double ratio_l1(const double *a, const double *b, size_t m)
{
    double num = 0, den = 0;
    for (size_t i = 0; i < m; i++) {
        num += fabs(a[i] - b[i]);
        den += fabs(b[i]);
    }
    if (den > 0)
        return num / den;
    return num > 0 ? INFINITY : 0.0;
}

hn_status hn_iso18571_rate_10khz(const double *s, const double *r, size_t n, hn_iso18571 *out)
{
    memset(out, 0, sizeof *out);
    if (n < 10)
        return hn_error(HN_ERR_INVALID, "ISO 18571: need at least 10 samples at 10 kHz, got %zu",
                        n);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(s[i]) || !isfinite(r[i]))
            return hn_error(HN_ERR_INVALID, "ISO 18571: sample %zu is not finite", i);
    out->Z = corridor_score(s, r, n);
    int k = best_shift(s, r, n);
    out->shift = k;
    double lim = ISO_EPS_P * (double)n;
    out->EP = k == 0 ? 1.0 : fabs((double)k) >= lim ? 0.0 : (lim - fabs((double)k)) / lim;
    size_t a = (size_t)abs(k), m = n - a;
    const double *ss = k >= 0 ? s + a : s, *rs = k >= 0 ? r : r + a;
    double *xw = NULL, *yw = NULL;
    size_t len = 0;
    hn_status st = dtw(ss, rs, m, &xw, &yw, &len);
    if (st)
        return st;
    out->eps_mag = ratio_l1(xw, yw, len);
    out->EM = linear_score(out->eps_mag, ISO_EPS_M);
    free(xw), free(yw);
    double *d = malloc(m * sizeof *d), *ds = malloc(m * sizeof *ds), *dr = malloc(m * sizeof *dr);
    if (!d || !ds || !dr) {
        free(d), free(ds), free(dr);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    slope(ss, m, 1e-4, d, ds);
    slope(rs, m, 1e-4, d, dr);
    out->eps_slope = ratio_l1(ds, dr, m - 1);
    out->ES = linear_score(out->eps_slope, ISO_EPS_S);
    free(d), free(ds), free(dr);
    out->R = 0.4 * out->Z + 0.2 * out->EP + 0.2 * out->EM + 0.2 * out->ES;
    out->grade = hn_iso18571_grade(out->R);
    return HN_OK;
}

hn_status hn_iso18571_rate(const double *s, const double *r, size_t n, double dt_ms,
                           hn_iso18571 *out)
{
    if (n < 2 || !(dt_ms > 0))
        return hn_error(HN_ERR_ARG, "ISO 18571: need at least 2 samples and dt > 0");
    double T = dt_ms * (double)(n - 1);
    size_t m = (size_t)floor(T / 0.1 + 1e-9) + 1;
    double *a = malloc(m * sizeof *a), *b = malloc(m * sizeof *b);
    if (!a || !b) {
        free(a), free(b);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    for (size_t i = 0; i < m; i++) {
        double u = 0.1 * (double)i / dt_ms;
        size_t j = (size_t)floor(u);
        if (j >= n - 1)
            j = n - 2;
        double w = u - (double)j;
        a[i] = s[j] + w * (s[j + 1] - s[j]);
        b[i] = r[j] + w * (r[j + 1] - r[j]);
    }
    hn_status st = hn_iso18571_rate_10khz(a, b, m, out);
    free(a), free(b);
    return st;
}
