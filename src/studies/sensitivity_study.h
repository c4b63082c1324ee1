/*
 * sensitivity_study.h - which of a study's parameters drive which outputs:
 * Morris elementary effects or Sobol indices (Saltelli sampling,
 * studies/sensitivity.h) of the outputs of studies/study.h (peak head angle
 * rel. T1, peak head x, NIC_max, Nkm_max, ISO R) per target, the design's
 * points run as the study's candidates (hn_study_evaluate_many), and the
 * results CSV `headneck sensitivity --out` writes.
 *
 * The steps: hn_sensitivity_design (the unit-cube design mapped onto the
 * parameters' ranges), hn_sensitivity_run (every point on the study's
 * threads), hn_sensitivity_indices (per target and output; an output no run
 * computed gets NaN rows). Results depend on the seed only.
 */
#ifndef HN_SENSITIVITY_STUDY_H
#define HN_SENSITIVITY_STUDY_H

#include "studies/sensitivity.h"
#include "studies/study.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hn_sensitivity_options {
    int sobol;          /* 0: Morris elementary effects; 1: Sobol indices (Saltelli) */
    int samples;        /* Morris trajectories r, or Sobol base samples N */
    int levels;         /* Morris grid levels p (even) */
    unsigned long seed; /* the design's seed (Sobol's bootstrap: seed + 1) */
} hn_sensitivity_options;

/* The indices of one (target, output): Morris (mr) or Sobol (sr), one per parameter. */
typedef struct hn_sensitivity_result {
    hn_morris_result mr[HN_STUDY_MAX_PARAMS];
    hn_sobol_result sr[HN_STUDY_MAX_PARAMS];
} hn_sensitivity_result;

typedef struct hn_sensitivity {
    hn_sensitivity_options o;
    int k;                      /* parameters */
    int npoint;                 /* design points: r (k + 1) Morris, N (k + 2) Sobol */
    double *u;                  /* npoint * k unit-cube points */
    int *factor;                /* Morris: the factor each step moves */
    double *x;                  /* npoint * k parameter values */
    double *y;                  /* one output over the points (scratch) */
    hn_study_run *runs;         /* npoint, after hn_sensitivity_run */
    int nfail;                  /* runs that failed */
    hn_sensitivity_result *res; /* [t * HN_STUDY_NOUT + output], after hn_sensitivity_indices */
} hn_sensitivity;

/* The design for study s's parameters (their ranges checked first by the
 * caller: hn_study_check_bounds). */
hn_status hn_sensitivity_design(hn_sensitivity *a, const hn_study *s,
                                const hn_sensitivity_options *o);
/* Run every point (hn_study_evaluate_many, progress as there). */
hn_status hn_sensitivity_run(hn_sensitivity *a, hn_study *s, hn_study_progress_fn progress,
                             void *user);
/* The indices of every target and output; an error names the output. */
hn_status hn_sensitivity_indices(hn_sensitivity *a, const hn_study *s);
void hn_sensitivity_free(hn_sensitivity *a);

/* Whether parameter k's row of r holds finite numbers only. */
int hn_sensitivity_row_finite(const hn_sensitivity *a, const hn_sensitivity_result *r, int k);
/* Whether any parameter of r has a finite row (else no run computed the
 * output: no row, no page). */
int hn_sensitivity_output_computed(const hn_sensitivity *a, const hn_sensitivity_result *r);
/* How many of the runs that finished give target t's output o at the run's
 * end (hn_study_run.at_end: the curve still rising, the value where the run
 * stopped, no peak); *finished gets how many finished. */
int hn_sensitivity_at_end_count(const hn_sensitivity *a, int t, int o, int *finished);

/* The results CSV (target, output, parameter, mu, mu_star, sigma, n or S1,
 * S1_se, ST, ST_se, n), its comments naming the method, the parameters and
 * what was not computed; wall_s and threads for its first line. */
hn_status hn_sensitivity_write_csv(const hn_sensitivity *a, const hn_study *s, const char *path,
                                   double wall_s, int threads);

#ifdef __cplusplus
}
#endif

#endif /* HN_SENSITIVITY_STUDY_H */
