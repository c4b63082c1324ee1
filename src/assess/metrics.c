/* metrics.c - corridor errors and the paper's scores (see metrics.h). */
#include "assess/metrics.h"
#include "base/base.h"
#include "model/channels.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *hn_score_channel(int k)
{
    const hn_channel_info *c = hn_channel_of_score(k);
    return c ? c->name : NULL;
}

void hn_corridor_error(const double *m, const double *lo, const double *hi, size_t n, double *e)
{
    for (size_t i = 0; i < n; i++) {
        double c = m[i] < lo[i] ? lo[i] : m[i] > hi[i] ? hi[i] : m[i];
        e[i] = m[i] - c;
    }
}

double hn_max_abs(const double *e, size_t n)
{
    double v = 0.0;
    for (size_t i = 0; i < n; i++)
        if (fabs(e[i]) > v)
            v = fabs(e[i]);
    return v;
}

static void add_note(hn_scores *s, const char *what)
{
    size_t len = strlen(s->note);
    snprintf(s->note + len, sizeof s->note - len, "%s%s", len ? "; " : "", what);
}

hn_status hn_validation_scores(const double *const m[HN_SCORE_N],
                               const double *const lo[HN_SCORE_N],
                               const double *const hi[HN_SCORE_N], size_t n, double dt_ms,
                               hn_scores *out)
{
    memset(out, 0, sizeof *out);
    if (n < 2 || !(dt_ms > 0))
        return hn_error(HN_ERR_ARG, "validation scores: need at least 2 samples and dt > 0");
    double T = dt_ms * (double)(n - 1); /* ms */
    double sum2[HN_SCORE_N] = {0};      /* Σ_i E_k,i² */
    double *e = malloc(n * sizeof *e);
    if (!e)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (int k = 0; k < HN_SCORE_N; k++) {
        if (!m[k] || !lo[k] || !hi[k]) {
            out->missing |= 1u << k;
            out->max_abs_error[k] = out->mean_abs_mu[k] = NAN;
            char w[96];
            snprintf(w, sizeof w, "%s: no model curve or corridor", hn_score_channel(k));
            add_note(out, w);
            continue;
        }
        hn_corridor_error(m[k], lo[k], hi[k], n, e);
        out->max_abs_error[k] = hn_max_abs(e, n);
        double mu = 0;
        for (size_t i = 0; i < n; i++) {
            sum2[k] += e[i] * e[i];
            mu += fabs(0.5 * (lo[k][i] + hi[k][i]));
        }
        out->mean_abs_mu[k] = mu / (double)n;
        if (!(out->mean_abs_mu[k] > 0)) {
            char w[96];
            snprintf(w, sizeof w, "%s: mean |mu| is 0, cannot normalise", hn_score_channel(k));
            add_note(out, w);
        }
    }
    free(e);
    /* Eqs. (1)-(2): the 2-norm of the stacked error vectors, over T */
    int have_T = !(out->missing & 3u), have_R = !(out->missing & 12u);
    out->eps_T = have_T ? sqrt(sum2[0] + sum2[1]) / T : NAN;
    out->eps_R = have_R ? sqrt(sum2[2] + sum2[3]) / T : NAN;
    /* Eqs. (3)-(5): Ê_k = E_k / mean|μ_k|, so ‖Ê_k‖² = Σ E² / mean|μ_k|² */
    double nT = NAN, nR = NAN;
    if (have_T && out->mean_abs_mu[0] > 0 && out->mean_abs_mu[1] > 0)
        nT = sqrt(sum2[0] / (out->mean_abs_mu[0] * out->mean_abs_mu[0]) +
                  sum2[1] / (out->mean_abs_mu[1] * out->mean_abs_mu[1]));
    if (have_R && out->mean_abs_mu[2] > 0 && out->mean_abs_mu[3] > 0)
        nR = sqrt(sum2[2] / (out->mean_abs_mu[2] * out->mean_abs_mu[2]) +
                  sum2[3] / (out->mean_abs_mu[3] * out->mean_abs_mu[3]));
    out->S_T = nT;
    out->S_R = nR;
    out->S = nT + nR; /* Eq. (6); NaN if either is */
    return HN_OK;
}

int hn_best_case(const double *S, int n)
{
    int best = -1;
    for (int i = 0; i < n; i++)
        if (isfinite(S[i]) && (best < 0 || S[i] < S[best]))
            best = i;
    return best;
}
