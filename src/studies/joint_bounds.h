/*
 * joint_bounds.h - the bounds a per-level neck must keep (docs/model.md §4.7),
 * read off one finished run: at the peak of the head's extension relative to
 * T1, the share of each joint's passive torque that its end stop carries, and
 * the head's extension from the neutral posture against the sum of the
 * joints' extension limits plus a margin per joint; and each joint's peak
 * extension (the segment peaks, which must differ across levels as in the
 * data).
 *
 * Conventions: angles in degrees, extension positive (the joint channels'
 * sign, docs/model.md §1), from the neutral posture; torques in N·m, the
 * moment that holds the joint against its spring, extension positive; times
 * in ms from the run's start.
 */
#ifndef HN_JOINT_BOUNDS_H
#define HN_JOINT_BOUNDS_H

#include "headneck.h"
#include "base/base.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* docs/model.md §4.7 (issue 23, item 4): at most this share of a joint's
 * passive torque (curve plus stop) in its stop at the head's peak, and the
 * head within the sum of the extension limits plus this much per joint. */
#define HN_STOP_SHARE_MAX 0.30
#define HN_EXTENSION_MARGIN_DEG_PER_JOINT 2.0

typedef struct hn_joint_bound {
    char joint[HN_NAME_LEN];              /* "c7t1" .. "c0c1" */
    double rom_flexion_deg;               /* its flexion limit (> 0, shown flexion +) */
    double rom_extension_deg;             /* its extension limit, extension + (> 0) */
    double peak_ext_deg, peak_ext_ms;     /* largest extension over the window */
    double run_peak_ext_deg, run_peak_ms; /* ... over the whole run */
    /* each within HN_PEAK_AT_END_MS of its window's (the run's) end: the
     * joint still extending there, a largest value but no peak */
    int peak_ext_at_end, run_peak_at_end;
    double angle_deg;         /* at the head's peak */
    double curve_Nm, stop_Nm; /* the spring's two parts there */
    double stop_share;        /* |stop| / (|curve| + |stop|), 0 if both 0 */
} hn_joint_bound;

typedef struct hn_joint_bounds {
    int n; /* joints, C7/T1 first */
    hn_joint_bound j[HN_MAX_BODIES];
    double window_ms;     /* the segment peaks' window (the corridors'), or the run */
    double run_ms;        /* the run's end: window_ms > run_ms is cut to it */
    double head_peak_deg; /* the head's largest extension rel. T1 from neutral (sum of joints) */
    double head_peak_ms;  /* when */
    int head_peak_at_end; /* within HN_PEAK_AT_END_MS of the run's end: still extending, no peak */
    double extension_sum_deg; /* sum of the joints' extension limits */
    double bound_deg;         /* extension_sum_deg + 2° per joint */
    double max_share;         /* the largest stop share at the head's peak */
    int share_ok, extension_ok;
} hn_joint_bounds;

/* The bounds of a finished run of model with stiffness scale s (the case's
 * or the run's); window_ms > 0 limits the segment peaks to [0, window_ms]. */
hn_status hn_joint_bounds_of(const hn_model *model, const hn_sim *sim, double scale,
                             double window_ms, hn_joint_bounds *out);
/* As a text table (what `headneck joint-bounds` prints and writes). */
hn_status hn_joint_bounds_print(FILE *fp, const hn_joint_bounds *b, const char *title);

#ifdef __cplusplus
}
#endif

#endif /* HN_JOINT_BOUNDS_H */
