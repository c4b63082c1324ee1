/* digitised_input.c - digitised T1 curves made into an input file (docs/model.md §7
 * pipeline; digitised_input.h). */
#include "model/digitised_input.h"
#include "base/base.h"
#include "io/csv.h"
#include "io/digitised.h"
#include "numerics/spline.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Linear interpolation of column y over increasing x at t (t within range). */
static double interp(const double *x, const double *y, size_t n, double t)
{
    if (t <= x[0])
        return y[0];
    if (t >= x[n - 1])
        return y[n - 1];
    size_t a = 0, b = n - 1;
    while (b - a > 1) {
        size_t m = (a + b) / 2;
        if (x[m] <= t)
            a = m;
        else
            b = m;
    }
    return y[a] + (y[b] - y[a]) * (t - x[a]) / (x[b] - x[a]);
}

/* The inputs, read and checked, and the output grid. */
typedef struct digitised_inputs {
    hn_digitised d[3]; /* the curves of o->file */
    hn_table sled;
    const double *t, *ax, *az; /* the sled's time (ms) and accelerations (m/s²); az NULL: none */
    size_t n;                  /* grid points 0, dt, 2 dt, ... */
    double origin_m[2];        /* the T1 accelerometer origin in T1's frame (model axes), m */
    hn_smoothing_info fit[3];  /* per curve, for a smoothing spline */
    double *acc[3], *ang[2];   /* T1's motion relative to the sled (relative_motion) */
} digitised_inputs;

static void inputs_free(digitised_inputs *in)
{
    for (int k = 0; k < 3; k++) {
        hn_digitised_free(&in->d[k]);
        free(in->acc[k]);
        if (k < 2)
            free(in->ang[k]);
    }
    hn_table_free(&in->sled);
}

/* The sled table: increasing time from 0, sled_ax_mps2 (sled_az_mps2 if given). */
static hn_status read_sled(const hn_digitised_input_options *o, digitised_inputs *in)
{
    hn_table *s = &in->sled;
    HN_TRY(hn_table_read(o->sled, s));
    HN_TRY(hn_table_check_increasing(s, HN_TIME_COLUMN));
    in->t = hn_table_require(s, HN_TIME_COLUMN);
    in->ax = hn_table_require(s, hn_input_columns[HN_INPUT_SLED_AX]);
    if (!in->t || !in->ax)
        return HN_ERR_INVALID; /* the message names the column */
    int jz = hn_table_find(s, "sled_az_mps2");
    in->az = jz >= 0 ? s->col[jz] : NULL;
    return HN_OK;
}

/* Read the three curves and the sled table; the grid ends where the first
 * of them ends (the curves may be extrapolated by 1 ms) or at duration_ms;
 * the accelerometer origin from the model file or the options. */
static hn_status read_inputs(const hn_digitised_input_options *o, digitised_inputs *in)
{
    for (int k = 0; k < 3; k++)
        HN_TRY(hn_digitised_read(o->file[k], &in->d[k]));
    HN_TRY(read_sled(o, in));
    double end = in->t[in->sled.nrow - 1];
    for (int k = 0; k < 3; k++)
        end = fmin(end, in->d[k].x[in->d[k].n - 1] + 1.0);
    if (o->duration_ms > 0) {
        if (o->duration_ms > end + 1e-9)
            return hn_error(HN_ERR_INVALID,
                            "--duration-ms %g exceeds the data (the curves and the sled pulse "
                            "end by %g ms)",
                            o->duration_ms, end);
        end = o->duration_ms;
    }
    if (in->t[0] > 1e-9)
        return hn_error(HN_ERR_INVALID, "%s: the sled pulse starts at %g ms, not 0", o->sled,
                        in->t[0]);
    in->n = (size_t)floor(end / o->dt_ms + 1e-9) + 1;
    in->origin_m[0] = o->origin_mm[0] * 1e-3;
    in->origin_m[1] = o->origin_mm[1] * 1e-3;
    if (o->model) {
        hn_model *m;
        HN_TRY(hn_model_load(o->model, &m));
        hn_model_t1_accelerometer(m, in->origin_m);
        hn_model_free(m);
    }
    return HN_OK;
}

/* T1's motion relative to the sled on the grid, from each curve's spline
 * (the grid checked against the curve's range first):
 *   acc[0], acc[1]: x'', z'' of the curves' point (mm/ms², sled axes);
 *   acc[2]: theta'' (deg/ms²); ang[0], ang[1]: theta (deg) and theta'
 *   (deg/ms), used for the centre -> origin transfer.
 * Each sampled signal is CFC filtered (cfc 0: not). */
static hn_status relative_motion(const hn_digitised_input_options *o, digitised_inputs *in)
{
    double **acc = in->acc, **ang = in->ang;
    for (int k = 0; k < 3; k++) {
        acc[k] = malloc(in->n * sizeof *acc[k]);
        if (k < 2)
            ang[k] = malloc(in->n * sizeof *ang[k]);
        if (!acc[k] || (k < 2 && !ang[k]))
            return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    for (int k = 0; k < 3; k++) {
        hn_spline s;
        const hn_digitised *d = &in->d[k];
        const hn_points pts = {d->path, d->x, d->y, d->n};
        HN_TRY(hn_points_check_grid(&pts, o->dt_ms, in->n, 1.0));
        HN_TRY(hn_points_fit(&pts, o->lambda, &s, &in->fit[k]));
        hn_status st = hn_spline_sample(&s, d->path, o->dt_ms, in->n, 2, o->cfc, 1e-3, acc[k]);
        for (int order = 0; order < 2 && k == 2 && st == HN_OK; order++)
            st = hn_spline_sample(&s, d->path, o->dt_ms, in->n, order, o->cfc, 1e-3, ang[order]);
        hn_spline_free(&s);
        HN_TRY(st);
    }
    return HN_OK;
}

/* The absolute-frame-free part of the T1 accelerometer origin A's
 * acceleration relative to the sled, from the centre C's (docs/model.md §3, §7;
 * the same kinematics as synth-input). In the model frame M (x forward,
 * z up, rotation positive = flexion; x_M = x_S, z_M = -z_S, theta_M =
 * -theta_S), with r = A - C = R(theta) p, p = (p_x, p_z) A's place in
 * T1's frame and R the rotation about +y (x toward -z):
 *   r = (p_x cos theta + p_z sin theta, -p_x sin theta + p_z cos theta),
 *   a_A = a_C + alpha y x r - omega^2 r = a_C + (alpha r_z - omega^2 r_x,
 *                                                -alpha r_x - omega^2 r_z).
 * Inputs and outputs in S: accelerations m/s², theta rad from its t = 0
 * value, omega rad/s, alpha rad/s². */
static void centre_to_origin(const double p[2], double ax_s, double az_s, double theta_s,
                             double omega_s, double alpha_s, double *ax_out, double *az_out)
{
    double th = -theta_s, om = -omega_s, al = -alpha_s; /* S -> M */
    double r[2] = {p[0] * cos(th) + p[1] * sin(th), -p[0] * sin(th) + p[1] * cos(th)};
    double ax = ax_s + al * r[1] - om * om * r[0];
    double az = -az_s - al * r[0] - om * om * r[1];
    *ax_out = ax;
    *az_out = -az; /* M -> S */
}

typedef struct digitised_source {
    const hn_digitised_input_options *o;
    const digitised_inputs *in;
} digitised_source;

/* The input file's provenance: the curves, each fit, the grid, the filter
 * and the point the accelerations are of. */
static void digitised_comments(FILE *fp, void *user)
{
    const digitised_source *src = user;
    const hn_digitised_input_options *o = src->o;
    const digitised_inputs *in = src->in;
    fprintf(fp,
            "# T1 input made by 'headneck digitised' from digitised curves: x %s, z %s, angle %s\n",
            o->file[0], o->file[1], o->file[2]);
    for (int k = 0; k < 3; k++) {
        if (o->lambda == 0)
            fprintf(fp, "# %s: not-a-knot interpolating cubic spline\n", o->file[k]);
        else
            fprintf(fp,
                    "# %s: cubic smoothing spline, lambda %.6g ms^3 (%s), %.2f effective degrees "
                    "of freedom of %d points, residual rms %.6g; natural ends: its second "
                    "derivative, the acceleration relative to the sled, is 0 at the first and "
                    "last points (%.6g, %.6g ms)\n",
                    o->file[k], in->fit[k].lambda, o->lambda < 0 ? "by GCV" : "given",
                    in->fit[k].edf, in->d[k].n, sqrt(in->fit[k].rss / in->d[k].n), in->d[k].x[0],
                    in->d[k].x[in->d[k].n - 1]);
    }
    /* the grid may run up to 1 ms past the curves' last point (read_inputs) */
    double last = INFINITY, grid_end = (double)(in->n - 1) * o->dt_ms;
    for (int k = 0; k < 3; k++)
        last = fmin(last, in->d[k].x[in->d[k].n - 1]);
    if (grid_end > last + 1e-9)
        fprintf(fp,
                "# the input ends at %.6g ms, %.6g ms past the curves' last common point (%.6g "
                "ms): extrapolated by the splines' end cubics\n",
                grid_end, grid_end - last, last);
    fprintf(fp,
            "# differentiated on a %g ms grid; sled acceleration from %s (linear "
            "interpolation) added.\n",
            o->dt_ms, o->sled);
    if (o->cfc)
        fprintf(fp, "# filter: CFC %d (SAE J211-1) on every sampled signal\n", o->cfc);
    else
        fprintf(fp, "# filter: none (--cfc 0)\n");
    if (o->centre)
        fprintf(fp,
                "# the x/z curves are T1's anatomical centre; the accelerations are of the T1 "
                "accelerometer origin (%.6g, %.6g) mm in T1's frame (%s) by rigid-body "
                "kinematics: a_A = a_C + alpha x r - omega^2 r, r = R(theta - theta(0)) p\n",
                in->origin_m[0] * 1e3, in->origin_m[1] * 1e3, o->model ? o->model : "--origin-mm");
    else
        fprintf(fp, "# the x/z curves are taken as the T1 accelerometer origin's motion\n");
    fprintf(fp, "# Sled frame: x forward, z down, alpha positive = extension.\n");
}

/* The input file: per grid time the sled's acceleration and T1's absolute
 * ones (the sled's added), in SI units. */
static hn_status write_input(const hn_digitised_input_options *o, const digitised_inputs *in,
                             const char *out)
{
    double *buf = malloc(HN_INPUT_NCOL * in->n * sizeof *buf);
    if (!buf)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    hn_input_rows rows = {.n = in->n};
    for (int k = 0; k < HN_INPUT_NCOL; k++)
        rows.col[k] = buf + k * in->n;
    double *const *acc = in->acc, *const *ang = in->ang;
    size_t nrow = in->sled.nrow;
    for (size_t i = 0; i < in->n; i++) {
        double t = o->dt_ms * (double)i;
        double ax = interp(in->t, in->ax, nrow, t);
        double az = in->az ? interp(in->t, in->az, nrow, t) : 0.0;
        /* mm/ms² = 1e3 m/s²; deg/ms = (π/180)·1e3 rad/s; deg/ms² = (π/180)·1e6 rad/s² */
        double rx = 1e3 * acc[0][i], rz = 1e3 * acc[1][i], al = acc[2][i] * HN_DEG * 1e6;
        if (o->centre)
            centre_to_origin(in->origin_m, rx, rz, (ang[0][i] - ang[0][0]) * HN_DEG,
                             ang[1][i] * HN_DEG * 1e3, al, &rx, &rz);
        buf[i] = t;
        /* the input's sled column is along the rails, which the sled moves
         * along: with its z too, the length of (ax, az) (rails at 10°: ax
         * alone is cos 10° of it, and T1 drifts from a sled it rides) */
        buf[in->n + i] = in->az ? copysign(hypot(ax, az), ax) : ax;
        buf[2 * in->n + i] = ax + rx;
        buf[3 * in->n + i] = az + rz;
        buf[4 * in->n + i] = al;
    }
    digitised_source src = {o, in};
    hn_status st = hn_input_write(out, &rows, digitised_comments, &src);
    free(buf);
    return st;
}

hn_status hn_digitised_input_write(const hn_digitised_input_options *o, const char *out)
{
    digitised_inputs in;
    memset(&in, 0, sizeof in);
    hn_status st = read_inputs(o, &in);
    if (st == HN_OK)
        st = relative_motion(o, &in);
    if (st == HN_OK)
        st = write_input(o, &in, out);
    inputs_free(&in);
    return st;
}
