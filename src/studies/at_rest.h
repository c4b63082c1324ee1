/*
 * at_rest.h - the active neck at rest (docs/model.md §17.6): T1 upright and
 * still, gravity on, the head and neck stepped from the case's initial
 * posture for a few seconds under one control mode (the plugin's engine,
 * model/neck.h, T1 driven by a load case whose input is at rest), and the
 * figures the done-when names: how far the head angle relative to
 * T1 moves, and the load on T1 at the end against the static value, the
 * weight of head and neck (the sum of the model's body masses times its
 * gravity).
 *
 * Conventions: the head angle relative to T1 is the channel
 * head_rel_t1_deg's (docs/model.md §1: extension positive, degrees, from its
 * value at t = 0, so a head that falls forward goes negative); the load on
 * T1 is the neck's load on T1 at T1's anatomical centre in the model frame
 * M (x forward, z up; the channel t1_load_fz_N's convention), so at rest
 * F_z = -(m_head + m_neck) g. Times in s from the start.
 */
#ifndef HN_AT_REST_H
#define HN_AT_REST_H

#include "headneck.h"
#include "base/base.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The done-when (issue 23): over 5 s the head angle relative to T1
 * changes by less than 1°, and the load on T1 settles to the static value
 * within 1 %. */
#define HN_AT_REST_DURATION_S 5.0
#define HN_AT_REST_STEP_S 0.01
#define HN_AT_REST_MAX_CHANGE_DEG 1.0
#define HN_AT_REST_LOAD_TOL 0.01

/* One run at rest: n samples at the communication points, t = 0 first. */
typedef struct hn_at_rest_trace {
    hn_control_mode control; /* the mode it ran with (none, posture, posture+reflex) */
    size_t n;
    double *t_s;
    double *head_rel_t1_deg; /* extension +, minus its value at t = 0 */
    double *t1_fx_N;         /* the neck's load on T1, model frame M: x forward */
    double *t1_fz_N;         /* ... z up (the weight carried: F_z < 0) */
} hn_at_rest_trace;

/* What the page prints. */
typedef struct hn_at_rest_figures {
    double duration_s;       /* the last sample's time */
    double max_change_deg;   /* the largest |head_rel_t1_deg| over the run */
    double final_change_deg; /* head_rel_t1_deg at the end */
    double static_N;         /* the static value (hn_at_rest_static_load_N) */
    double final_load_N;     /* -F_z at the end: the vertical load carried */
    double final_load_pct;   /* 100 · final_load_N / static_N */
    double final_shear_pct;  /* 100 · |F_x| at the end / static_N */
    int angle_ok;            /* max_change_deg < HN_AT_REST_MAX_CHANGE_DEG */
    int load_ok;             /* |final_load_N - static_N| <= HN_AT_REST_LOAD_TOL · static_N */
} hn_at_rest_figures;

/* The weight of head and neck, N: the sum of the model's body masses
 * (hn_model_body) times its gravity (the model file's gravity_mps2); NaN
 * without a model. */
double hn_at_rest_static_load_N(const hn_model *model);
/* Its two factors: the sum of the body masses, kg, and the gravity, m/s². */
hn_status hn_at_rest_static_parts(const hn_model *model, double *mass_kg, double *g_mps2);

/* The figures of a trace against static_N (> 0). Pure: reads the trace only. */
hn_status hn_at_rest_figures_of(const hn_at_rest_trace *trace, double static_N,
                                hn_at_rest_figures *out);

/* Step case_number of the model with control mode (none, posture or
 * posture+reflex: named, not the default) for duration_s in steps of step_s, T1 as
 * load case lc prescribes (its input must hold T1 still over the run: a
 * load case that moves it is refused, naming the time), gravity along -z
 * of M. The trace's arrays are allocated here: hn_at_rest_trace_free. */
hn_status hn_at_rest_run(const hn_model *model, int case_number, const hn_loadcase *lc,
                         hn_control_mode mode, double duration_s, double step_s,
                         hn_at_rest_trace *out);
void hn_at_rest_trace_free(hn_at_rest_trace *trace);

#ifdef __cplusplus
}
#endif

#endif /* HN_AT_REST_H */
