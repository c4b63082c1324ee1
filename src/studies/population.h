/*
 * population.h - a virtual population of the model and the SYNTHETIC
 * corridors it makes (docs/model.md §12); internal.
 *
 * The paper's JARI volunteer corridors are not available. To demonstrate and
 * test the validation pipeline, N virtual subjects are drawn around the
 * model's own cases, each is run on a load case, and the mean ± SD of each
 * channel per output time becomes a corridor of form (b) (docs/model.md §9). These
 * corridors say how much the model's own parameters spread its response;
 * they are NOT volunteer data and must be labelled synthetic wherever used.
 *
 * Sampling scheme (HN_POPULATION_SCHEME spells it out for file headers):
 * for subject k = 1..N in turn, from one splitmix64 stream seeded once,
 *   1. a base case, uniform over the model's cases: it gives the damping
 *      function and the initial flexion (8° or 16° for female35);
 *   2. the stiffness scale s, uniform in [0.55, 0.75] (replaces the case's);
 *   3. a damping factor f, uniform in [0.8, 1.2], multiplying the case's
 *      damping function c(t).
 * The mean is the arithmetic mean over subjects, the SD the sample standard
 * deviation (divisor N - 1), then raised to a floor of 0.5 mm for lengths
 * and 0.5° for angles, so that corridors have width where the subjects agree
 * (T1 is prescribed: its SD is 0; every channel is 0 at t = 0).
 */
#ifndef HN_POPULATION_H
#define HN_POPULATION_H

#include "headneck.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the random numbers: splitmix64 -------------------------------------- */
/* Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
 * OOPSLA 2014; constants as in Vigna's reference splitmix64.c. Small, fast,
 * passes BigCrush, and every 64-bit seed gives a usable stream. */
typedef struct hn_rng {
    uint64_t state;
} hn_rng;

void hn_rng_seed(hn_rng *r, uint64_t seed);
uint64_t hn_rng_next(hn_rng *r);
/* Uniform in [0, 1): the top 53 bits of the next number. */
double hn_rng_uniform(hn_rng *r);
/* Uniform in [lo, hi). */
double hn_rng_range(hn_rng *r, double lo, double hi);
/* Uniform in {0, ..., n - 1} (n >= 1), as floor(n·u). */
int hn_rng_index(hn_rng *r, int n);

/* ---- statistics ---------------------------------------------------------- */
/* Arithmetic mean and sample SD (divisor n - 1; 0 when n < 2) of x[0..n-1],
 * x[i] taken every `stride` doubles. */
void hn_mean_sd(const double *x, int n, size_t stride, double *mean, double *sd);

/* ---- subjects ------------------------------------------------------------ */
#define HN_POPULATION_STIFFNESS_MIN 0.55
#define HN_POPULATION_STIFFNESS_MAX 0.75
#define HN_POPULATION_DAMPING_MIN 0.8
#define HN_POPULATION_DAMPING_MAX 1.2
#define HN_POPULATION_SD_FLOOR_MM 0.5     /* channels ending in _mm */
#define HN_POPULATION_SD_FLOOR_DEG 0.5    /* channels ending in _deg */
#define HN_POPULATION_MIN_SUBJECTS 50     /* for corridors meant to be used (docs/model.md §12) */
#define HN_POPULATION_MAX_SUBJECTS 100000 /* the most synth-corridors --subjects runs */

#define HN_POPULATION_SCHEME                                                                       \
    "for each subject in turn, from one splitmix64 stream: base case uniform over the model's "    \
    "cases (its damping function and initial flexion); stiffness scale uniform in "                \
    "[0.55, 0.75] (replacing the case's); damping factor uniform in [0.8, 1.2] times the "         \
    "case's c(t). mean = arithmetic mean; sd = sample SD (N - 1), floored at 0.5 mm for "          \
    "_mm channels and 0.5 deg for _deg channels"

typedef struct hn_subject {
    int case_number;        /* base case: damping function and initial flexion */
    double stiffness_scale; /* s of docs/model.md §4 */
    double damping_factor;  /* times the case's damping function */
} hn_subject;

/* Draw n subjects from seed (scheme above). */
hn_status hn_population_sample(const hn_model *model, uint64_t seed, int n, hn_subject *out);

/* ---- running a population ------------------------------------------------ */
typedef struct hn_population_options {
    const char *loadcase_path; /* NULL: the model's default load case */
    double duration_s;         /* 0.250 */
    double dt_s;               /* 0.001 */
    int threads;               /* worker threads (>= 1); one hn_sim per subject */
    /* Called (serialised) after each finished subject; may be NULL. */
    void (*progress)(int done, int total, const hn_subject *subject, double wall_s, void *user);
    void *user;
} hn_population_options;

void hn_population_options_default(hn_population_options *o);

typedef struct hn_population {
    int nsubject;
    hn_subject *subject;
    int nchannel;
    char (*channel)[64]; /* corridor channels, e.g. "head_x_mm", "c0c1_deg" */
    size_t nrow;         /* output times */
    double *time_ms;     /* nrow */
    double *value;       /* [subject][channel][row] */
    double *mean;        /* [channel][row] */
    double *sd;          /* [channel][row], after the floor */
    double *sd_floor;    /* nchannel */
    char loadcase[4096]; /* the load case's path */
    int loadcase_synthetic;
} hn_population;

/* Run every subject (threads share the read-only model) and compute mean
 * and SD per channel and time. The channels are head_x_mm, head_z_mm,
 * head_theta_deg, head_rel_t1_deg, head_x_rel_t1_mm, t1_x_mm, t1_z_mm,
 * t1_theta_deg and every joint's <joint>_deg. On a failed subject, the
 * error names the subject and its parameters. */
hn_status hn_population_run(const hn_model *model, const hn_subject *subject, int n,
                            const hn_population_options *o, hn_population **out);
void hn_population_free(hn_population *p);
/* The column of channel c of subject k (nrow values). */
const double *hn_population_value(const hn_population *p, int subject, int channel);

/* Write the corridors, form (b) of docs/model.md §9: time_ms,<ch>_mean,<ch>_sd,...,
 * with a '#' header saying they are SYNTHETIC, the model, the load case,
 * seed, N, the scheme, the floor, made_by (the command line; may be NULL)
 * and each subject's parameters. Written via a temporary file. */
hn_status hn_population_write_corridors(const hn_population *p, const hn_model *model,
                                        uint64_t seed, const char *made_by, const char *path);

#ifdef __cplusplus
}
#endif

#endif
