/*
 * compare.h - several head-neck models on the same case and load case: the
 * numbers of `headneck compare` (issue 11; docs/model.md §15).
 *
 * The caller runs one case of each model under each load case and hands the
 * runs' channels over; this module measures them: each channel's peak and
 * its time per model and the differences from the first model, ISO/TS 18571
 * of each model's curve against the first model's, the injury criteria
 * (docs/model.md §10: NIC over its window against 15 and the proposed female
 * 12 m²/s²; Nkm with each model's intercepts against 1),
 * optionally each model's scores against corridors, the models'
 * anthropometry side by side, and a one-paragraph reading of the result
 * written from those numbers. The first model is the reference of every
 * difference and rating (e.g. the dedicated female model).
 */
#ifndef HN_COMPARE_H
#define HN_COMPARE_H

#include "headneck.h"
#include "assess/score.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HN_COMPARE_MAX_MODELS 6 /* = HN_SERIES_COLORS: one colour per model */
#define HN_COMPARE_MAX_SETS 4   /* load cases */
#define HN_COMPARE_MAX_CHANNELS 32
#define HN_COMPARE_READING_LEN 6144
#define HN_COMPARE_STIFFNESS_DEG 5.0 /* the stiffness is read at ±5° */

/* A model's anthropometry and joint properties as the comparison shows them
 * (the model file's values; NaN where the file has none). */
typedef struct hn_compare_anthropometry {
    double stature_cm, body_mass_kg;      /* anthropometry.stature_cm, .body_mass_kg */
    double head_mass_kg, neck_mass_kg;    /* the head body; the sum of the discs */
    double head_neck_mass_ratio;          /* head mass / neck mass */
    double head_inertia_kgm2;             /* head pitch inertia about its CG */
    double neck_circumference_cm;         /* 2 pi x the disc radius */
    double stiffness_scale;               /* the case's s */
    double torque_flex_Nm, torque_ext_Nm; /* spring torque s M(+5°) (flexion, > 0) and
                                            s M(−5°) (extension, < 0), -hn_force_spring_torque */
    double damping_c0, damping_cmax; /* the case's c(0) and max c(t) over 0..250 ms, N m s/rad */
    int estimated; /* numbers tagged E, or tagged D with an E source ("source: E", as a
                      scaled file writes them): estimates or derived from estimates */
} hn_compare_anthropometry;

/* The anthropometry of model m for case_number. */
hn_status hn_compare_anthropometry_of(const hn_model *m, int case_number,
                                      hn_compare_anthropometry *out);

/* One model's run under a set's load case: its channels by name, nrow rows
 * of 1 ms from t = 0 (assess/score.h hn_channel_fn). */
typedef struct hn_compare_run {
    hn_channel_fn get;
    void *user_data;
    size_t nrow;
} hn_compare_run;

/* One channel across the models. Index k is the model. */
typedef struct hn_compare_channel {
    char name[HN_NAME_LEN];                  /* e.g. "head_rel_t1_deg" */
    int present[HN_COMPARE_MAX_MODELS];      /* the model has the channel */
    double peak[HN_COMPARE_MAX_MODELS];      /* the sample of largest |value| (signed) */
    double peak_t_ms[HN_COMPARE_MAX_MODELS]; /* its time */
    double diff[HN_COMPARE_MAX_MODELS];      /* peak − the first model's (0 for k = 0) */
    double diff_rel[HN_COMPARE_MAX_MODELS];  /* diff / |first's peak| (NaN if that is 0) */
    double diff_t_ms[HN_COMPARE_MAX_MODELS]; /* peak time − the first model's */
    /* the peak lies at the run's end (within HN_PEAK_AT_END_MS): no peak but
     * where the run stopped, still rising; never ranked or compared as a peak */
    int at_end[HN_COMPARE_MAX_MODELS];
    int has_first_max[HN_COMPARE_MAX_MODELS]; /* a first local maximum in the peak's sense */
    double first_max[HN_COMPARE_MAX_MODELS], first_max_t_ms[HN_COMPARE_MAX_MODELS];
    hn_iso18571 iso[HN_COMPARE_MAX_MODELS]; /* the model's curve against the first's */
    int iso_ok[HN_COMPARE_MAX_MODELS];      /* 0: not rated (iso is zero, R NaN in JSON) */
} hn_compare_channel;

/* The injury criteria of one run (docs/model.md §10, model/injury.h). */
typedef struct hn_compare_injury {
    double nic_max_m2ps2, nic_t_ms; /* NIC (GTR 7) over its window; NaN if not computed */
    double nkm_max, nkm_t_ms;       /* with the run's intercepts */
    int nkm_quadrant;               /* hn_nkm_quadrant, -1 if not computed */
    hn_injury_result r;             /* the criteria in full: windows, intercepts, flags */
    char note[512];                 /* what could not be computed, or "" */
} hn_compare_injury;

/* The models under one load case. */
typedef struct hn_compare_set {
    /* filled by the caller */
    const char *loadcase_name;        /* e.g. "jari_synthetic", or NULL */
    const char *loadcase_path;        /* or NULL */
    const char *input_path;           /* the T1 input the runs used, or NULL */
    int input_synthetic;              /* the load case or its input is synthetic */
    const hn_corridor_set *corridors; /* NULL: the models are not scored */
    const hn_loadcase *scaling_of;    /* the load case whose corridor_scaling applies to
                                         corridors (the same file and source), or NULL */
    hn_compare_run run[HN_COMPARE_MAX_MODELS];
    /* each model's neck control as run ("none", "posture", "posture+reflex";
     * "" unknown): each model's file's own unless --control set one for all,
     * so a comparison may mix an active and a passive neck, and says so */
    char control[HN_COMPARE_MAX_MODELS][32];
    /* results of hn_compare_evaluate */
    size_t n; /* rows every run has (the comparison's interval: 0 .. n − 1 ms) */
    int nchan;
    hn_compare_channel chan[HN_COMPARE_MAX_CHANNELS];
    hn_compare_injury injury[HN_COMPARE_MAX_MODELS];
    hn_case_result score[HN_COMPARE_MAX_MODELS]; /* against corridors, if given */
    char reading[HN_COMPARE_READING_LEN];        /* plain UTF-8 text, one paragraph */
} hn_compare_set;

typedef struct hn_compare {
    int nmodel; /* 2 .. HN_COMPARE_MAX_MODELS */
    const hn_model *model[HN_COMPARE_MAX_MODELS];
    int case_number;
    int nset; /* 1 .. HN_COMPARE_MAX_SETS */
    hn_compare_set set[HN_COMPARE_MAX_SETS];
    hn_json_run how; /* how every run integrated (each model's control is its set's;
                        how.integrator NULL: not said) */
    /* results of hn_compare_evaluate */
    hn_compare_anthropometry anthro[HN_COMPARE_MAX_MODELS];
} hn_compare;

/* The channels a comparison reads, in the order shown: head angle rel. T1,
 * head CG x and z, head angle, head retraction rel. T1, every joint angle of
 * m (top, c0c1, first), upper-neck Fx, Fz (CFC 1000) and My (CFC 600), NIC
 * and Nkm. Returns the
 * count (at most max). */
int hn_compare_channel_list(const hn_model *m, char names[][HN_NAME_LEN], int max);

/* Measure every set (peaks, differences, ISO ratings, injury criteria,
 * scores) and the anthropometry, and write each set's reading. Errors name
 * the model and set. */
hn_status hn_compare_evaluate(hn_compare *c);

/* The index of channel name in set s's results, or -1. */
int hn_compare_find_channel(const hn_compare_set *s, const char *name);

/* How every run integrated as text: "cvode rtol 1e-05 atol 1e-06, dynamics
 * chain" ("" if not said); buf. */
const char *hn_compare_run_text(const hn_compare *c, char *buf, size_t len);

/* Write the comparison as JSON (via a temporary file renamed on success):
 * {"case", "run", "models": [{name, file, anthropometry…}], "sets": [{loadcase,
 * input, corridors, channels: {name: {peak, t_ms, diff, diff_rel, iso18571}},
 * injury, scores, reading}]}; NaN as null. */
hn_status hn_compare_write_json(const hn_compare *c, const char *path);

#ifdef __cplusplus
}
#endif

#endif /* HN_COMPARE_H */
