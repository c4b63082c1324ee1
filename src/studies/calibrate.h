/*
 * calibrate.h - fitting a model's estimated parameters to corridors with
 * NLopt (docs/model.md §16), and writing the calibrated model file.
 *
 * The objective, minimised over the parameters' box (NLopt works on the
 * unit cube, x = lo + u (hi - lo)):
 *   iso       J = 1 - sum w_tk R_tk / sum w_tk: ISO/TS 18571 R of every
 *             corridor channel k of every fit set t, each against its
 *             reference (the set's mean curve where it gives one, else the
 *             corridor mean), weighted (default 1; --weight CHANNEL=W);
 *   S         J = the paper's S = S_T + S_R (Eqs. 3-6), mean over the fit
 *             sets (needs head x, z, angle and angle rel. T1 corridors);
 *   weighted  J = iso's J + s_weight x S's.
 * plus the peak limit, a penalty that keeps the response honest after the
 * corridors end: for every weighted channel (or those named), the model's largest |value|
 * over the whole run must not exceed (1 + peak_margin) times the largest
 * |bound| of its corridor over the window; J += peak_weight x sum of the
 * relative excesses. A candidate whose model does not load or run scores
 * HN_CALIB_FAILED.
 *
 * Constraints hold by construction: the parameters are model-file values
 * within their bounds (study.h), a torque column moves by a positive
 * factor (the curve stays monotone through 0), the damping functions' EMG
 * times are P (only levels move), and every candidate passes the loader.
 *
 * Algorithms (NLopt): local derivative-free bobyqa, cobyla, neldermead,
 * sbplx; global crs2 (controlled random search with local mutation),
 * direct (DIRECT-L), isres, mlsl (multi-level single-linkage with bobyqa
 * as its local method); "A+B" runs A with two thirds of the budget, then B
 * from A's best with the rest. Stochastic methods draw from NLopt's
 * generator seeded with `seed`, so a run is reproducible; each evaluation is
 * deterministic, whatever the number of threads.
 */
#ifndef HN_CALIBRATE_H
#define HN_CALIBRATE_H

#include "studies/study.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_CALIB_FAILED 10.0 /* the objective of a candidate that does not load or run */

typedef enum hn_calib_objective {
    HN_CALIB_ISO = 0, /* 1 - weighted mean ISO R */
    HN_CALIB_S,       /* the paper's S */
    HN_CALIB_WEIGHTED /* both: iso + s_weight S */
} hn_calib_objective;

typedef struct hn_calib_weight {
    char channel[HN_NAME_LEN];
    double w; /* >= 0; 0 leaves the channel out */
} hn_calib_weight;

typedef struct hn_calib_eval hn_calib_eval;
/* Called after every evaluation (progress output). */
typedef void (*hn_calib_progress_fn)(const hn_calib_eval *e, int budget, void *user);

typedef struct hn_calib_options {
    hn_calib_objective objective;
    int nweight;
    hn_calib_weight weight[HN_CORRIDOR_MAX]; /* per channel; others 1 */
    double s_weight;                         /* weighted: S's weight (default 0.1) */
    double peak_margin;                      /* < 0: no peak limit (default 0.10) */
    int npeak;                               /* channels the peak limit applies to; 0: every
                                                weighted channel */
    char peak_channel[HN_CORRIDOR_MAX][HN_NAME_LEN];
    double peak_weight;       /* default 1 */
    double stop_share_limit;  /* >= 0: J += stop_share_weight x sum over fit sets and joints
                                 of max(0, share - limit), the share of a joint's passive
                                 torque its end stop carries at the head's peak extension
                                 (docs/model.md §4.7); < 0: no such term (default) */
    double stop_share_weight; /* default 1 */
    double extension_weight;  /* > 0: J += it x sum over fit sets of max(0, E / bound - 1), E
                                 the head's peak extension rel. T1 from neutral and bound the
                                 sum of the joints' extension limits + 2° each (docs/model.md
                                 §4.7); 0: no such term (default) */
    double extension_margin;  /* that penalty from E / bound > 1 - it (default 0): a
                                 calibration aims this fraction below the bound */
    double no_worse_weight;   /* > 0: J += it x sum over weighted channels of
                                                max(0, R at the start - R): no channel may end
                                                worse than it began (default 0: off) */
    char algorithm[64];       /* see above; default "bobyqa" */
    int budget;               /* evaluations in all (default 300) */
    double xtol_rel;          /* on the unit cube (default 1e-4) */
    double initial_step;      /* local methods' first step, unit cube (0.1) */
    unsigned long seed;       /* NLopt's generator (default 1) */
    int target_threads;       /* fit sets run in parallel (1 .. ntarget) */
    hn_calib_progress_fn progress;
    void *user;
} hn_calib_options;

void hn_calib_options_default(hn_calib_options *o);
/* "iso", "S", "weighted" -> objective; 0 if unknown. */
int hn_calib_objective_parse(const char *name, hn_calib_objective *out);
const char *hn_calib_objective_name(hn_calib_objective o);
/* Check an algorithm name ("bobyqa", "crs2+bobyqa", ...); the error lists
 * the known ones. */
hn_status hn_calib_algorithm_check(const char *name);

/* One evaluation of the objective. */
struct hn_calib_eval {
    int index; /* 1-based */
    int stage; /* 1, or 2 for B of "A+B" */
    double x[HN_STUDY_MAX_PARAMS];
    double J;       /* the objective (HN_CALIB_FAILED if the run failed) */
    double iso, S;  /* its terms: 1 - weighted mean R, and S (NaN if not used) */
    double penalty; /* the peak limit's part */
    double best;    /* the best J so far */
    hn_study_run run;
};

/* A channel's peak limit: (1 + margin) x the corridor's largest |bound|. */
typedef struct hn_calib_limit {
    double weight[HN_STUDY_MAX_TARGETS][HN_CORRIDOR_MAX];
    double limit[HN_STUDY_MAX_TARGETS][HN_CORRIDOR_MAX];   /* NaN: no limit */
    double R_floor[HN_STUDY_MAX_TARGETS][HN_CORRIDOR_MAX]; /* the start's R (no_worse), or NaN */
} hn_calib_limit;

typedef struct hn_calibration {
    int neval;
    hn_calib_eval *eval; /* neval, in order */
    int best;            /* index into eval of the best (lowest J) */
    hn_calib_limit lim;
    char started[32], ended[32]; /* UTC, "2026-12-20 14:03:11 UTC" */
    double wall_s;
    char stop[2][96]; /* why each stage ended (NLopt's result) */
    int nstage;
    int stage_evals[2];
    char nlopt_version[16];
} hn_calibration;

/* The weights and peak limits of a study's fit sets under o. */
hn_status hn_calib_limits(const hn_study *s, const hn_calib_options *o, hn_calib_limit *lim);
/* The objective of a run (and its terms; any may be NULL). */
double hn_calib_objective_of(const hn_study *s, const hn_calib_options *o,
                             const hn_calib_limit *lim, const hn_study_run *run, double *iso,
                             double *S, double *penalty);

/* Minimise the objective over s's parameters from the file's values
 * (evaluation 1 is the start). The study's targets are the fit sets. */
hn_status hn_calibrate(hn_study *s, const hn_calib_options *o, hn_calibration *out);
void hn_calibration_free(hn_calibration *c);

/* Why a held-out set is not independent of the fit sets (docs/model.md §16):
 * " (it shares Stemper's laboratory and pulse: the same corridor file and T1
 * input)" naming the first fit set whose corridor file and/or T1 input it
 * shares by its corridors' source (else its load case), or "" if it shares
 * neither. fit_lc, fit_cs: nfit fit sets. */
void hn_calib_dependence(const hn_loadcase *held_out, const hn_loadcase *const *fit_lc,
                         const hn_corridor_set *const *fit_cs, int nfit, char *out, size_t len);
/* The same for a study's targets: every target of held_out against fit's. */
void hn_calib_study_dependence(const hn_study *held_out, const hn_study *fit, char *out,
                               size_t len);

/* What the output file's header records beyond the calibration itself. */
typedef struct hn_calib_record {
    const char *command;        /* the command line */
    const char *name;           /* the new model's name (NULL: <model>_calibrated) */
    const char *log_path;       /* the evaluation log (or NULL) */
    const hn_study *validation; /* sets never seen by the objective, or NULL */
    const hn_study_run *validation_before, *validation_after;
    int threads;
} hn_calib_record;

/* Write the calibrated model: the source file with the best values, each
 * tagged C with the data, objective, algorithm, budget and final objective
 * in its comment; a header recording the command, the run and the scores
 * before and after (fit and validation sets). Through the one output
 * writer, moved into place after the file has loaded. */
hn_status hn_calib_write_model(hn_study *s, const hn_calib_options *o, const hn_calibration *c,
                               const hn_calib_record *rec, const char *out_path);
/* Every evaluation as CSV: eval, stage, ok, J, best, iso, S, penalty,
 * wall_s, x0.. (the parameters), R<t>_<channel>.. and peak<t>_<channel>..;
 * '#' lines name the parameters, bounds and sets. Failed evaluations have
 * ok = 0 and their R and peaks written as 0. */
hn_status hn_calib_write_log(const hn_study *s, const hn_calib_options *o, const hn_calibration *c,
                             const char *path);

/* The description a calibrated file gets (calibrate.c): the source's, an
 * earlier calibration's suffix replaced, within the loader's 255 characters. */
void hn_calib_description(const char *source, int nparam, const char *set, char *out, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* HN_CALIBRATE_H */
