/* input.c - loading the input CSV and integrating it exactly (see input.h). */
#include "model/input.h"
#include "io/csv.h"
#include "model/channels.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Exact integrals of the piecewise-linear a(t): trapezoid for v, and for p
 * the cubic's closed form p(t+h) = p + v h + (2 a0 + a1) h²/6. The channel
 * takes samples (n values, malloc'd) as its a, converted in place. */
static hn_status channel_init(hn_channel *c, const double *t, double *samples, hn_axis axis,
                              size_t n)
{
    c->n = n;
    c->t = t;
    c->a = samples;
    c->v = malloc(n * sizeof *c->v);
    c->p = malloc(n * sizeof *c->p);
    if (!c->v || !c->p)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    hn_prefault(c->v, n * sizeof *c->v);
    hn_prefault(c->p, n * sizeof *c->p);
    for (size_t i = 0; i < n; i++)
        c->a[i] = hn_frame_s_from_m(axis, samples[i]);
    c->v[0] = c->p[0] = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double h = t[i + 1] - t[i];
        c->v[i + 1] = c->v[i] + 0.5 * (c->a[i] + c->a[i + 1]) * h;
        c->p[i + 1] = c->p[i] + c->v[i] * h + (2.0 * c->a[i] + c->a[i + 1]) * h * h / 6.0;
    }
    return HN_OK;
}

/* Column k of tab (HN_INPUT_*), taken out of it: the caller owns it. */
static double *take_column(hn_table *tab, int k)
{
    int i = hn_table_find(tab, hn_input_columns[k]);
    double *c = tab->col[i];
    tab->col[i] = NULL;
    return c;
}

static void channel_free(hn_channel *c)
{
    free(c->a);
    free(c->v);
    free(c->p);
}

/* The sample interval [t[lo], t[lo+1]] holding t (t clamped to the
 * samples; the last interval holds the last sample): a walk of a few
 * intervals either way from the caller's hint (a run asks for nearby
 * times, forward by an integrator step, back to an output or a fine
 * sample inside it), then bisection. Either finds the one interval, so
 * the hint changes the cost only. */
static size_t interval_of(const double *tt, size_t n, double t, size_t hint)
{
    size_t lo = hint;
    for (int k = 0; lo + 1 < n && k < 16; k++) {
        if (t < tt[lo]) {
            if (lo == 0)
                break;
            lo--;
        } else if (lo + 2 >= n || t < tt[lo + 1]) {
            return lo;
        } else {
            lo++;
        }
    }
    lo = 0;
    size_t hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (tt[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* a, v, p of channel c at tau = t - t[lo] into interval lo. */
static void channel_at(const hn_channel *c, size_t lo, double tau, double *a, double *v, double *p)
{
    double h = c->t[lo + 1] - c->t[lo];
    double k = (c->a[lo + 1] - c->a[lo]) / h;
    double a0 = c->a[lo];
    if (a)
        *a = a0 + k * tau;
    if (v)
        *v = c->v[lo] + a0 * tau + 0.5 * k * tau * tau;
    if (p)
        *p = c->p[lo] + c->v[lo] * tau + 0.5 * a0 * tau * tau + k * tau * tau * tau / 6.0;
}

static double clamp_time(const double *tt, size_t n, double t)
{
    return t <= tt[0] ? tt[0] : t >= tt[n - 1] ? tt[n - 1] : t;
}

void hn_input_free(hn_input *in)
{
    if (!in)
        return;
    channel_free(&in->sled);
    channel_free(&in->t1_ax);
    channel_free(&in->t1_az);
    channel_free(&in->t1_alpha);
    free(in->t);
    free(in->description);
    hn_memory_give(in->held_bytes);
    free(in);
}

/* Channel k's plausibility limit (headneck.h HN_INPUT_MAX_*). */
static double limit_of(int k)
{
    return k == HN_INPUT_TIME     ? HN_INPUT_MAX_TIME_MS
         : k == HN_INPUT_T1_ALPHA ? HN_INPUT_MAX_ALPHA_RADPS2
                                  : HN_INPUT_MAX_ACCEL_MPS2;
}

hn_status hn_input_check_plausible(int k, double value, const char *where, size_t sample,
                                   double t_ms, const char *what)
{
    double limit = limit_of(k);
    if (fabs(value) <= limit)
        return HN_OK;
    const char *unit = k == HN_INPUT_TIME ? "ms" : k == HN_INPUT_T1_ALPHA ? "rad/s²" : "m/s²";
    const char *why = k == HN_INPUT_TIME     ? "an hour"
                    : k == HN_INPUT_T1_ALPHA ? "far above any measured torso angular "
                                               "acceleration: a unit or sign mistake?"
                                             : "about 204 g, far above any sled or crash "
                                               "pulse: a unit mistake (mm/s², g)?";
    return hn_error(HN_ERR_INVALID,
                    "%s: sample %zu (time_ms %g): %s %g %s is beyond the plausible %s%g %s (%s)",
                    where, sample, t_ms, what, value, unit, k == HN_INPUT_TIME ? "" : "±", limit,
                    unit, why);
}

/* Every sample within the plausibility limits; the message formatted only
 * for the one beyond them. */
static hn_status check_plausible(const hn_table *tab, const double *const *col)
{
    for (int k = 0; k < HN_INPUT_NCOL; k++) {
        double limit = limit_of(k);
        for (size_t i = 0; i < tab->nrow; i++)
            if (fabs(col[k][i]) > limit) {
                char where[PATH_MAX + 32], what[64];
                snprintf(where, sizeof where, "%s:%d:%d", tab->path, tab->line[i],
                         hn_table_find(tab, hn_input_columns[k]) + 1);
                snprintf(what, sizeof what, "column '%s' =", hn_input_columns[k]);
                return hn_input_check_plausible(k, col[k][i], where, i + 1, col[HN_INPUT_TIME][i],
                                                what);
            }
    }
    return HN_OK;
}

/* A new input of tab's samples, their bytes (the time and each channel's
 * a, v, p) taken from the program's memory bound (HN_MEMORY_MAX_BYTES). */
static hn_status take_memory(const hn_table *tab, hn_input **out)
{
    size_t bytes = tab->nrow * 13 * sizeof(double), before = 0;
    if (!hn_memory_take(bytes, &before))
        return hn_error(HN_ERR_NOMEM,
                        "%s: its %zu samples take %.0f MB, and with the inputs and simulation "
                        "results this program holds already (%.0f MB) that is more than the %.0f "
                        "MB all may hold at once (HN_MEMORY_MAX_BYTES, so that a program stays "
                        "within 1 GB): fewer or shorter inputs at once",
                        tab->path, tab->nrow, bytes / 1e6, before / 1e6, HN_MEMORY_MAX_BYTES / 1e6);
    *out = calloc(1, sizeof **out);
    if (!*out) {
        hn_memory_give(bytes);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    (*out)->held_bytes = bytes;
    return HN_OK;
}

/* A column that is an input's quantity in other units (t1_ax_g, time_s)
 * or another known channel's: refused with the expected name (formats.md,
 * "Rules every file follows"); it was ignored, the input's own column then
 * missing or another one used. Other columns pass (ignored, as before). */
hn_status hn_input_check_units(const hn_table *tab, const char *const *cols, int ncols,
                               const char *what)
{
    for (int c = 0; c < tab->ncol; c++) {
        const char *name = tab->names[c], *us = strrchr(name, '_');
        int known = 0;
        for (int k = 0; k < ncols; k++)
            known |= !strcmp(name, cols[k]);
        if (known || !us)
            continue;
        for (int k = 0; k < ncols; k++) {
            const char *want = cols[k], *wus = strrchr(want, '_');
            if (wus - want == us - name && !strncmp(want, name, (size_t)(us - name)))
                return hn_error(HN_ERR_INVALID,
                                "%s: column %d: '%s' has units '%s'; expected %s (%s columns are "
                                "in the units their names end in)",
                                tab->path, c + 1, name, us + 1, want, what);
        }
        char where[PATH_MAX + 32];
        snprintf(where, sizeof where, "%s: column %d", tab->path, c + 1);
        HN_TRY(hn_channel_check_unit(name, where));
    }
    return HN_OK;
}

hn_status hn_input_load(const char *path, hn_input **out)
{
    if (!out)
        return hn_error(HN_ERR_ARG, "hn_input_load: no place for the input (NULL)");
    *out = NULL;
    if (!path)
        return hn_error(HN_ERR_ARG, "hn_input_load: no path (NULL)");
    hn_table tab;
    hn_status st = hn_table_read(path, &tab);
    if (st != HN_OK)
        return st;
    if ((st = hn_input_check_units(&tab, hn_input_columns, HN_INPUT_NCOL, "an input's")) != HN_OK) {
        hn_table_free(&tab);
        return st;
    }
    const double *col[HN_INPUT_NCOL];
    for (int i = 0; i < HN_INPUT_NCOL; i++) {
        if (!(col[i] = hn_table_require(&tab, hn_input_columns[i]))) {
            char all[256] = "";
            for (int k = 0; k < HN_INPUT_NCOL; k++)
                snprintf(all + strlen(all), sizeof all - strlen(all), "%s%s", k ? ", " : "",
                         hn_input_columns[k]);
            st = hn_error(HN_ERR_INVALID, "%s: missing column '%s' (an input needs %s)", path,
                          hn_input_columns[i], all);
            goto fail;
        }
    }
    if (tab.nrow < 2) {
        st = hn_error(HN_ERR_INVALID, "%s: %zu data row(s); an input needs at least two", path,
                      tab.nrow);
        goto fail;
    }
    if ((st = hn_table_check_increasing(&tab, HN_TIME_COLUMN)) != HN_OK ||
        (st = check_plausible(&tab, col)) != HN_OK)
        goto fail;
    if (col[HN_INPUT_TIME][0] != 0.0) {
        st = hn_error(HN_ERR_INVALID,
                      "%s: first data row: time_ms = %g, expected 0 (time zero is the onset "
                      "of the sled acceleration)",
                      path, col[HN_INPUT_TIME][0]);
        goto fail;
    }
    hn_input *in = NULL;
    if ((st = take_memory(&tab, &in)) != HN_OK || !in)
        goto fail;
    snprintf(in->path, sizeof in->path, "%s", path);
    in->n = tab.nrow;
    /* the table's columns become the input's time and accelerations
     * (converted in place, not copied) */
    in->t = take_column(&tab, HN_INPUT_TIME);
    for (size_t i = 0; i < in->n; i++)
        in->t[i] *= 1e-3;
    /* S -> M (docs/model.md §1); the sled's own axis is its rails, not S's */
    static const hn_axis axis[HN_INPUT_NCOL] = {[HN_INPUT_SLED_AX] = HN_AXIS_NONE,
                                                [HN_INPUT_T1_AX] = HN_AXIS_X,
                                                [HN_INPUT_T1_AZ] = HN_AXIS_Z,
                                                [HN_INPUT_T1_ALPHA] = HN_AXIS_PITCH};
    hn_channel *chan[HN_INPUT_NCOL] = {[HN_INPUT_SLED_AX] = &in->sled,
                                       [HN_INPUT_T1_AX] = &in->t1_ax,
                                       [HN_INPUT_T1_AZ] = &in->t1_az,
                                       [HN_INPUT_T1_ALPHA] = &in->t1_alpha};
    for (int k = HN_INPUT_SLED_AX; k < HN_INPUT_NCOL && st == HN_OK; k++)
        st = channel_init(chan[k], in->t, take_column(&tab, k), axis[k], in->n);
    if (st != HN_OK) {
        hn_input_free(in);
        goto fail;
    }
    in->description = strdup(tab.comments ? tab.comments : "");
    in->synthetic = hn_text_says_synthetic(tab.comments);
    hn_table_free(&tab);
    *out = in;
    return HN_OK;
fail:
    hn_table_free(&tab);
    return st;
}

double hn_input_duration_s(const hn_input *in) { return in ? in->t[in->n - 1] : NAN; }
const char *hn_input_path(const hn_input *in) { return in ? in->path : NULL; }
int hn_input_is_synthetic(const hn_input *in) { return in ? in->synthetic : 0; }
size_t hn_input_sample_count(const hn_input *in) { return in ? in->n : 0; }

hn_status hn_input_sample_get(const hn_input *in, size_t i, hn_input_sample *out)
{
    if (!in || !out || i >= in->n)
        return hn_error(HN_ERR_ARG, "hn_input_sample_get: no sample %zu", i);
    /* stored in M (input.h): back to the file's S signs */
    *out = (hn_input_sample){
        .t_s = in->t[i],
        .sled_ax_mps2 = in->sled.a[i],
        .t1_ax_mps2 = hn_frame_s_from_m(HN_AXIS_X, in->t1_ax.a[i]),
        .t1_az_mps2 = hn_frame_s_from_m(HN_AXIS_Z, in->t1_az.a[i]),
        .t1_alpha_radps2 = hn_frame_s_from_m(HN_AXIS_PITCH, in->t1_alpha.a[i]),
    };
    return HN_OK;
}

/* Rotation of T1 by angle th about +y (flexion positive): x -> (cos, -sin). */
static void rotate(double th, const double p[2], double r[2])
{
    r[0] = p[0] * cos(th) + p[1] * sin(th);
    r[1] = -p[0] * sin(th) + p[1] * cos(th);
}

void hn_input_t1_state(const hn_input *in, double t, double v0_mps, double rail_angle_rad,
                       const double accel_origin_m[2], hn_t1_state *s)
{
    hn_input_hint hint = {0};
    hn_input_t1_state_hint(in, t, v0_mps, rail_angle_rad, accel_origin_m, &hint, s);
}

void hn_input_t1_state_hint(const hn_input *in, double t, double v0_mps, double rail_angle_rad,
                            const double accel_origin_m[2], hn_input_hint *hint, hn_t1_state *s)
{
    /* The four channels share the input's time grid: one interval for all. */
    double tc = clamp_time(in->t, in->n, t);
    size_t lo = interval_of(in->t, in->n, tc, hint->lo);
    hint->lo = lo;
    if (!hint->rail_known || hint->rail_angle_rad != rail_angle_rad) {
        hint->rail_fwd[0] = cos(rail_angle_rad);
        hint->rail_fwd[1] = sin(rail_angle_rad);
        hint->rail_angle_rad = rail_angle_rad;
        hint->rail_known = 1;
    }
    double tau = tc - in->t[lo];

    /* The rails fall toward the rear; the sled moves rearward along them at
     * v0 and its (positive) acceleration points forward and up (docs/model.md §6). */
    const double *fwd = hint->rail_fwd;
    double sa, sv, sp;
    channel_at(&in->sled, lo, tau, &sa, &sv, &sp);
    s->sled_rail_acc_mps2 = sa;
    for (int k = 0; k < 2; k++) {
        s->sled_acc_mps2[k] = sa * fwd[k];
        s->sled_vel_mps[k] = (sv - v0_mps) * fwd[k];
        s->sled_pos_m[k] = (sp - v0_mps * t) * fwd[k];
    }
    double al, om, th;
    channel_at(&in->t1_alpha, lo, tau, &al, &om, &th);
    s->angle_rad = th;
    s->rate_rad_s = om;
    s->accel_rad_s2 = al;

    /* Accelerometer origin A: starts at its T1-frame position, moving with the sled. */
    double aa[2], av[2], ap[2];
    channel_at(&in->t1_ax, lo, tau, &aa[0], &av[0], &ap[0]);
    channel_at(&in->t1_az, lo, tau, &aa[1], &av[1], &ap[1]);
    for (int k = 0; k < 2; k++) {
        av[k] -= v0_mps * fwd[k];
        ap[k] += accel_origin_m[k] - v0_mps * fwd[k] * t;
        s->accel_origin_acc_mps2[k] = aa[k];
    }
    /* Centre C = A - R(θ)p: rigid-body kinematics in the plane, with
     * ω×r = (ω r_z, -ω r_x) for a rotation about +y. */
    double r[2];
    rotate(th, accel_origin_m, r);
    s->pos_m[0] = ap[0] - r[0];
    s->pos_m[1] = ap[1] - r[1];
    s->vel_mps[0] = av[0] - om * r[1];
    s->vel_mps[1] = av[1] + om * r[0];
    s->acc_mps2[0] = aa[0] - al * r[1] + om * om * r[0];
    s->acc_mps2[1] = aa[1] + al * r[0] + om * om * r[1];
}
