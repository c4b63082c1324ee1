/*
 * pulse.h - sled pulses for the seat test (docs/model.md §19.3): the named
 * pulses of models/pulses/ (a shape and its numbers, each tagged), or a
 * measured sled acceleration from an input CSV (its sled_ax_mps2 column,
 * docs/formats.md "Input CSV").
 *
 * The sled's acceleration a(t) is along its x axis (forward; a rear impact
 * pushes the sled forward, a > 0), from rest at x = 0, t = 0 the pulse's
 * onset; v and x are a's exact integrals (closed forms for the shapes,
 * exact for a piecewise-linear table). After the pulse the sled coasts.
 */
#ifndef HN_PULSE_H
#define HN_PULSE_H

#include "base/base.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HN_G0 9.80665 /* standard gravity: pulses given in g */

typedef enum hn_pulse_shape {
    HN_PULSE_SIN2,      /* a = A sin²(πt/T), 0 <= t <= T */
    HN_PULSE_TRAPEZOID, /* linear rise over r to A, plateau, linear fall over f, ends at T */
    HN_PULSE_TABLE      /* a measured curve, linear between samples */
} hn_pulse_shape;

typedef struct hn_pulse {
    char path[PATH_MAX];
    char name[HN_NAME_LEN];
    char protocol[512]; /* the protocol (version) or study it follows */
    int reconstructed;  /* 1: a reconstruction, not the protocol's own curve */
    int synthetic;      /* 1: a CSV whose comments say its data are synthetic (named
                           "synthetic", not "measured"; every output marks it) */
    hn_pulse_shape shape;
    double peak_mps2, duration_s, rise_s, fall_s;
    double delta_v_mps;       /* the nominal Δv the file states */
    double gate_dv_mps[2];    /* the Δv gate [lo, hi] (NaN: none) */
    double gate_peak_mps2[2]; /* the peak gate (NaN: none) */
    /* HN_PULSE_TABLE: n samples of t, a and the exact integrals v, x there */
    size_t n;
    double *t, *a, *v, *x;
} hn_pulse;

/* A pulse file (models/pulses/NAME.yaml): errors name file:line: field. */
hn_status hn_pulse_load(const char *path, hn_pulse *p);
/* A sled acceleration from an input CSV (its time_s and sled_ax_mps2
 * columns); the pulse ends at the last sample. */
hn_status hn_pulse_from_csv(const char *path, hn_pulse *p);
/* A sled acceleration from an ISO-MME test (io/isomme.h): path a test
 * folder (one .mme file and Channel/) or its .mme file; the test's one
 * channel matching HN_PULSE_MME_SLED_CODE (main location SLED,
 * acceleration, X: SAE J211 x forward, so a rear impact's pulse is
 * positive), in SI by its unit, from t = 0 (pre-trigger samples dropped; a
 * value at 0 interpolated if no sample falls there), linear between
 * samples; the pulse ends at the last sample. */
#define HN_PULSE_MME_SLED_CODE "??SLED??????ACX?"
hn_status hn_pulse_from_mme(const char *path, hn_pulse *p);
/* "low", "medium", "high", "volunteer2021": the bundled file under
 * models_dir/pulses/; anything else: a pulse file (.yaml), an ISO-MME test
 * (a folder holding a .mme file, or the .mme file) or an input CSV. */
hn_status hn_pulse_open(const char *spec, const char *models_dir, hn_pulse *p);
void hn_pulse_free(hn_pulse *p);

/* a(t), v(t), x(t) (m/s², m/s, m); any output may be NULL. */
void hn_pulse_eval(const hn_pulse *p, double t_s, double *a, double *v, double *x);
/* Before a run of run_s from the onset: a measured pulse (a table) covers
 * it, and the pulse's Δv and peak lie in its file's gates (the protocol's,
 * gate_delta_v_kmh, gate_peak_g); HN_ERR_INVALID naming the file if not. */
hn_status hn_pulse_check(const hn_pulse *p, double run_s);
/* The pulse's end (s) and its peak acceleration (m/s²). */
double hn_pulse_end(const hn_pulse *p);
double hn_pulse_peak(const hn_pulse *p);
/* "Δv 16.00 km/h, peak 10.00 g, 90.6 ms": what the pulse does, for the run's
 * words (a measured pulse's were given nowhere: a time base in ms read as s
 * ran a Δv of 0.00035 m/s in silence). Returns buf. */
const char *hn_pulse_summary(const hn_pulse *p, char *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif
