/*
 * metrics.h - the paper's corridor errors and validation scores (internal;
 * docs/model.md §9, paper §5, Eqs. (1)-(6)).
 */
#ifndef HN_METRICS_H
#define HN_METRICS_H

#include "model/injury.h"
#include "headneck.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The error signal e = m − clamp(m, lo, hi): 0 inside the corridor,
 * negative below it, positive above it (docs/model.md §9). */
void hn_corridor_error(const double *m, const double *lo, const double *hi, size_t n, double *e);
/* max_i |e_i| (0 for n = 0). */
double hn_max_abs(const double *e, size_t n);
/* A signal's peak index: hn_peak_index (model/injury.h), one rule for every command. */

/* The four channels of Eqs. (1)-(6), in this order: head CG x and z, head
 * angle, head angle relative to T1 (the channel table's score column,
 * model/channels.h). */
enum {
    HN_SCORE_HEAD_X = 0,
    HN_SCORE_HEAD_Z,
    HN_SCORE_HEAD_THETA,
    HN_SCORE_HEAD_REL_T1,
    HN_SCORE_N
};
/* The output channel of score channel k: "head_x_mm", ... */
const char *hn_score_channel(int k);

typedef struct hn_scores {
    double max_abs_error[HN_SCORE_N]; /* mm, mm, deg, deg */
    double mean_abs_mu[HN_SCORE_N];   /* mean_i |μ_k,i|, the normaliser of Eqs. (3)-(4) */
    double eps_T;                     /* ε_T = ‖(E_x, E_z)‖₂ / T, mm/ms (Eq. 1) */
    double eps_R;                     /* ε_R = ‖(E_θ, E_θ/T1)‖₂ / T, deg/ms (Eq. 2) */
    double S_T;                       /* ‖(Ê_x, Ê_z)‖₂, dimensionless (Eq. 5) */
    double S_R;                       /* ‖(Ê_θ, Ê_θ/T1)‖₂ (Eq. 5) */
    double S;                         /* S_T + S_R (Eq. 6) */
    unsigned missing;                 /* bit k set: channel k had no model curve or corridor */
    char note[256];                   /* why a score is NaN, or "" */
} hn_scores;

/*
 * Scores of one case. m[k], lo[k], hi[k] are the model curve and corridor of
 * channel k sampled every dt_ms from t = 0 (n samples; T = (n − 1)·dt_ms,
 * 250 ms in the paper, 1 ms sampling). A channel with any of the three
 * pointers NULL is missing: its max error and every score that needs it are
 * NaN and `note` says which (a missing channel is not an error, so that a
 * corridor set with only some channels still yields the others).
 * Normalisers mean|μ| = 0 also give NaN scores with a note.
 */
hn_status hn_validation_scores(const double *const m[HN_SCORE_N],
                               const double *const lo[HN_SCORE_N],
                               const double *const hi[HN_SCORE_N], size_t n, double dt_ms,
                               hn_scores *out);

/* Index of the lowest finite S among n cases, or -1 if none is finite. */
int hn_best_case(const double *S, int n);

#ifdef __cplusplus
}
#endif

#endif /* HN_METRICS_H */
