/* synthetic.c - the synthetic JARI-like input (see synthetic.h; docs/model.md §7). */
#include "studies/synthetic.h"
#include "io/csv.h"
#include "model/channels.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

double hn_synth_sled_accel(double t)
{
    const double T = 2.0 * HN_SYNTH_DELTA_V_MPS / HN_SYNTH_PEAK_MPS2; /* so that ∫a = Δv */
    if (t <= 0.0 || t >= T)
        return 0.0;
    double s = sin(HN_PI * t / T);
    return HN_SYNTH_PEAK_MPS2 * s * s;
}

/* Quintic smooth step and its derivatives with respect to t. */
static void smooth_step(double t, double *s, double *ds, double *dds)
{
    const double L = HN_SYNTH_LENGTH_S;
    double tau = (t - HN_SYNTH_START_S) / L;
    if (tau <= 0.0 || tau >= 1.0) {
        *s = tau <= 0.0 ? 0.0 : 1.0;
        *ds = *dds = 0.0;
        return;
    }
    double t2 = tau * tau, t3 = t2 * tau;
    *s = 10 * t3 - 15 * t3 * tau + 6 * t3 * t2;
    *ds = (30 * t2 - 60 * t3 + 30 * t2 * t2) / L;
    *dds = (60 * tau - 180 * t2 + 120 * t3) / (L * L);
}

void hn_synth_t1_relative(double t, double pos[2], double vel[2], double acc[2], double *angle,
                          double *rate, double *accel)
{
    double s, ds, dds;
    smooth_step(t, &s, &ds, &dds);
    const double amp[2] = {HN_SYNTH_X_MM * 1e-3, HN_SYNTH_Z_MM * 1e-3};
    for (int k = 0; k < 2; k++) {
        if (pos)
            pos[k] = amp[k] * s;
        if (vel)
            vel[k] = amp[k] * ds;
        if (acc)
            acc[k] = amp[k] * dds;
    }
    const double th = HN_SYNTH_THETA_DEG * HN_DEG;
    if (angle)
        *angle = th * s;
    if (rate)
        *rate = th * ds;
    if (accel)
        *accel = th * dds;
}

/* The input file's provenance: how the synthetic input is made. */
static void synth_comments(FILE *fp, void *user)
{
    const double *p = user;
    fprintf(
        fp,
        "# SYNTHETIC JARI-like input - for demonstration and tests only, not measured data.\n"
        "# Made by `headneck synth-input` (src/synthetic.c) after docs/model.md §7:\n"
        "#   sled a(t) = 37 m/s^2 * sin^2(pi t / T), T = 2 dv / A = %.6f s (dv = 10 km/h),\n"
        "#   along rails at 10 deg; T1 centre relative to the sled (model frame, z up):\n"
        "#   x = -25 mm, z = +15 mm, T1 angle -20 deg (extension), each times the smooth step\n"
        "#   s = 10u^3 - 15u^4 + 6u^5, u = (t - 20 ms) / 140 ms in [0, 1].\n"
        "# Columns are what a test would record: the absolute acceleration of the T1\n"
        "# accelerometer origin (at x = %.1f mm, z = %.1f mm in T1's frame), found from\n"
        "# the centre's motion by rigid-body kinematics, and T1's angular acceleration,\n"
        "# in sled-frame axes (x forward, z down, rotation positive rearward), gravity excluded.\n",
        2.0 * HN_SYNTH_DELTA_V_MPS / HN_SYNTH_PEAK_MPS2, p[0] * 1e3, p[1] * 1e3);
}

hn_status hn_synth_write_input(const char *path, double duration_s, double dt_s, const double p[2])
{
    if (!(dt_s > 0.0) || !(duration_s > dt_s))
        return hn_error(HN_ERR_ARG,
                        "synthetic input: need 0 < the interval (%g ms, --dt-ms) < the duration "
                        "(%g ms, --duration-ms)",
                        dt_s * 1e3, duration_s * 1e3);
    const double rail = HN_SYNTH_RAIL_DEG * HN_DEG;
    double steps = duration_s / dt_s; /* a double first: a tiny interval must not overflow */
    if (fabs(steps - nearbyint(steps)) > 1e-9 * fmax(1.0, steps))
        return hn_error(HN_ERR_ARG,
                        "synthetic input: %g ms (--duration-ms) is not a whole number of %g ms "
                        "intervals (--dt-ms; it would end at another time than asked)",
                        duration_s * 1e3, dt_s * 1e3);
    if (steps + 1 > HN_INPUT_MAX_ROWS)
        return hn_error(HN_ERR_ARG,
                        "synthetic input: %g ms every %g ms would be %.4g rows, more than an "
                        "input may have (%d): a larger interval",
                        duration_s * 1e3, dt_s * 1e3, steps + 1, HN_INPUT_MAX_ROWS);
    long n = lround(steps);
    double *buf = malloc(HN_INPUT_NCOL * (size_t)(n + 1) * sizeof *buf);
    if (!buf)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    /* times with as many decimals as the interval needs (4 for 0.1 ms) */
    int digits = 4;
    while (digits < 9 &&
           fabs(dt_s * 1e3 * pow(10, digits) - nearbyint(dt_s * 1e3 * pow(10, digits))) > 1e-6)
        digits++;
    char time_format[8];
    snprintf(time_format, sizeof time_format, "%%.%df", digits);
    hn_input_rows rows = {.n = (size_t)(n + 1), .time_format = time_format};
    for (int k = 0; k < HN_INPUT_NCOL; k++)
        rows.col[k] = buf + k * (n + 1);
    double *time_ms = buf, *sled = buf + (n + 1), *t1_ax = buf + 2 * (n + 1),
           *t1_az = buf + 3 * (n + 1), *t1_alpha = buf + 4 * (n + 1);
    for (long i = 0; i <= n; i++) {
        double t = i * dt_s;
        double sa = hn_synth_sled_accel(t);
        double acc[2], th, om, al;
        hn_synth_t1_relative(t, NULL, NULL, acc, &th, &om, &al);
        /* centre: sled + relative; origin A = C + R(θ)p (rotation about +y). */
        double r[2] = {p[0] * cos(th) + p[1] * sin(th), -p[0] * sin(th) + p[1] * cos(th)};
        double ax = sa * cos(rail) + acc[0] + al * r[1] - om * om * r[0];
        double az = sa * sin(rail) + acc[1] - al * r[0] - om * om * r[1];
        time_ms[i] = t * 1e3;
        sled[i] = sa;
        t1_ax[i] = hn_frame_s_from_m(HN_AXIS_X, ax);
        t1_az[i] = hn_frame_s_from_m(HN_AXIS_Z, az);
        t1_alpha[i] = hn_frame_s_from_m(HN_AXIS_PITCH, al);
    }
    hn_status st = hn_input_write(path, &rows, synth_comments, (void *)p);
    free(buf);
    return st;
}
