/*
 * input.h - the measured input of a run (docs/model.md §7), internal.
 *
 * An input file is a CSV table with these columns (sled frame S axes:
 * x forward, z down, rotation positive rearward/extension; gravity excluded):
 *   time_ms           time from the onset of the sled acceleration, ms
 *   sled_ax_mps2      sled acceleration along its rails, positive forward
 *                     (and up, on inclined rails), m/s²
 *   t1_ax_mps2        absolute x acceleration of the T1 accelerometer origin, m/s²
 *   t1_az_mps2        absolute z acceleration of the T1 accelerometer origin, m/s²
 *   t1_alpha_radps2   angular acceleration of T1, rad/s²
 * Comment lines ('#') describe where the data came from; a file whose
 * comments contain the word "synthetic" is synthetic.
 *
 * Between samples the accelerations are linear in time; positions and
 * velocities are their exact integrals (piecewise cubic), not the
 * integrator's, so T1 follows the input exactly (docs/model.md §7).
 */
#ifndef HN_INPUT_H
#define HN_INPUT_H

#include "headneck.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One acceleration channel and its exact integrals from zero initial
 * velocity and position: a(t) piecewise linear through the samples. */
typedef struct hn_channel {
    size_t n;
    const double *t; /* s, shared with the input */
    double *a;       /* samples */
    double *v;       /* ∫a at the samples (v(0) = 0) */
    double *p;       /* ∫∫a at the samples (p(0) = 0) */
} hn_channel;

struct hn_input {
    char path[4096];
    size_t n;
    double *t;           /* s, strictly increasing, t[0] <= 0 */
    hn_channel sled;     /* along the rails, m/s² */
    hn_channel t1_ax;    /* model frame M: x forward */
    hn_channel t1_az;    /* model frame M: z up (the file's z is down) */
    hn_channel t1_alpha; /* model frame M: flexion positive (the file's is extension) */
    int synthetic;
    char *description; /* the file's comment lines */
    size_t held_bytes; /* of HN_MEMORY_MAX_BYTES (model/internal.h), given back when freed */
};

/* Kinematics of T1 and the sled at time t, model frame M, absolute (ground
 * fixed at T1's anatomical centre at t = 0), for a sled that moves at
 * v0_mps along rails falling rearward at rail_angle_rad, every body
 * moving with it at t = 0 and T1 at angle 0. accel_origin_m is the T1
 * accelerometer origin in T1's frame. */
typedef struct hn_t1_state {
    double pos_m[2], vel_mps[2], acc_mps2[2];   /* T1 anatomical centre (x, z) */
    double angle_rad, rate_rad_s, accel_rad_s2; /* T1 angle (flexion positive) */
    double accel_origin_acc_mps2[2];            /* T1 accelerometer origin */
    double sled_pos_m[2], sled_vel_mps[2], sled_acc_mps2[2];
    double sled_rail_acc_mps2; /* the sled's acceleration along its rails, forward + */
} hn_t1_state;

/* A sample of input channel k (HN_INPUT_TIME, _SLED_AX, ...) within the
 * plausibility limits (headneck.h HN_INPUT_MAX_*): HN_OK, else an error
 * "WHERE: sample N (time_ms T): WHAT V unit is beyond the plausible ±L
 * unit (why)" (the input reader's, and a measured seat pulse's). */
/* A column of tab that is one of cols[0 .. ncols) in other units
 * ('t1_ax_g', 'time_s'), or a known channel in other units: HN_ERR_INVALID
 * naming the file, the column and the expected name ("what columns are in
 * the units their names end in", what e.g. "an input's"). Other columns pass. */
struct hn_table;
hn_status hn_input_check_units(const struct hn_table *tab, const char *const *cols, int ncols,
                               const char *what);
hn_status hn_input_check_plausible(int k, double value, const char *where, size_t sample,
                                   double t_ms, const char *what);
void hn_input_t1_state(const hn_input *in, double t, double v0_mps, double rail_angle_rad,
                       const double accel_origin_m[2], hn_t1_state *s);
/* A run's place in the input: the sample interval of its previous call
 * and the rails' direction for the rail angle it last asked with. Start
 * from {0}. */
typedef struct hn_input_hint {
    size_t lo;
    int rail_known;
    double rail_angle_rad, rail_fwd[2]; /* (cos, sin) of the rail angle */
} hn_input_hint;

/* The same, faster for a run that asks for nearby times: *hint (updated)
 * saves the interval search and the rails' trigonometry; the result is
 * the same to the bit. The input stays read-only, so threads share it,
 * each with its own hint. */
void hn_input_t1_state_hint(const hn_input *in, double t, double v0_mps, double rail_angle_rad,
                            const double accel_origin_m[2], hn_input_hint *hint, hn_t1_state *s);

#ifdef __cplusplus
}
#endif

#endif /* HN_INPUT_H */
