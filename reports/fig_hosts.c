/*
 * fig_hosts.c - the embedding hosts' report pages (see fig_hosts.h): the
 * figures, and reading the hosts' CSV files into them.
 */
#include "reports/fig_hosts.h"
#include "assess/score.h"
#include "base/base.h"
#include "fig_common.h"
#include "io/csv.h"
#include "model/channels.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define SIDE_MARGIN 8.0

/* ---- the figures ------------------------------------------------------------ */

enum { Q_T1_X, Q_T1_THETA, Q_REL, Q_FX, Q_FZ, Q_MY, Q_F };

static const double *quantity(const hn_host_series *s, int q)
{
    switch (q) {
    case Q_T1_X: return s->t1_x_mm;
    case Q_T1_THETA: return s->t1_theta_deg;
    case Q_REL: return s->head_rel_t1_deg;
    case Q_FX: return s->load_fx_N;
    case Q_FZ: return s->load_fz_N;
    case Q_MY: return s->load_my_Nm;
    default: return NULL;
    }
}

static hn_line_style style_of(int k, int nseries_ref_grey)
{
    static const double dash[2] = {4.0, 2.5};
    if (k == 0)
        return (hn_line_style){HN_COLOR_MODEL, 1.5, NULL, 0};
    if (nseries_ref_grey)
        return (hn_line_style){HN_COLOR_SUPERIMPOSED, 1.3, dash, 2};
    return (hn_line_style){HN_COLOR_SERIES[k % HN_SERIES_COLORS], 1.0, NULL, 0};
}

/* A panel's axes over time from t0 to t1 ms, its y range holding zero. */
static void time_axes(hn_axes *ax, const char *title, const char *ylab, double t0, double t1)
{
    hn_axes_set_labels(ax, title, "time (ms)", ylab);
    hn_axes_fix_x(ax, t0, t1);
    const double zero = 0.0;
    hn_axes_include_y(ax, &zero, 1);
}

/* One panel of quantity q for every series; |F| for Q_F. */
static hn_status panel(cairo_t *cr, hn_axes *ax, const char *title, const char *ylab,
                       const hn_host_series *s, int ns, int q, double t0, double t1, int grey_refs,
                       int legend)
{
    time_axes(ax, title, ylab, t0, t1);
    double *mag[HN_SERIES_COLORS] = {0};
    for (int k = 0; k < ns && k < HN_SERIES_COLORS; k++) {
        if (q == Q_F) {
            if (!s[k].load_fx_N || !s[k].load_fz_N || !(mag[k] = malloc(s[k].n * sizeof(double))))
                continue;
            for (size_t i = 0; i < s[k].n; i++)
                mag[k][i] = hypot(s[k].load_fx_N[i], s[k].load_fz_N[i]);
        }
        const double *v = q == Q_F ? mag[k] : quantity(&s[k], q);
        if (v)
            hn_axes_include_y(ax, v, s[k].n);
    }
    hn_status st = hn_axes_layout(ax, cr);
    if (st == HN_OK) {
        hn_axes_draw_frame(ax, cr);
        hn_line_style zl = {HN_COLOR_TEXT, 0.5, NULL, 0};
        hn_axes_hline(ax, cr, 0.0, &zl, NULL);
        hn_legend_entry le[HN_SERIES_COLORS];
        const double *xs[HN_SERIES_COLORS], *ys[HN_SERIES_COLORS];
        size_t lens[HN_SERIES_COLORS];
        int nle = 0;
        /* references first, the host on top */
        for (int k = ns - 1; k >= 0; k--) {
            if (k >= HN_SERIES_COLORS)
                continue;
            const double *v = q == Q_F ? mag[k] : quantity(&s[k], q);
            if (!v)
                continue;
            hn_line_style ls = style_of(k, grey_refs);
            hn_axes_line(ax, cr, s[k].time_ms, v, s[k].n, &ls);
            le[nle] = (hn_legend_entry){s[k].label, HN_LEGEND_LINE, ls};
            xs[nle] = s[k].time_ms, ys[nle] = v, lens[nle] = s[k].n;
            nle++;
        }
        if (legend && nle > 0)
            hn_legend_draw(ax, cr, le, nle,
                           hn_legend_best_corner(ax, cr, le, nle, xs, ys, lens, nle));
    }
    for (int k = 0; k < HN_SERIES_COLORS; k++)
        free(mag[k]);
    return st;
}

static void time_range(const hn_host_series *s, int ns, double *t0, double *t1)
{
    *t0 = INFINITY;
    *t1 = -INFINITY;
    for (int k = 0; k < ns; k++) {
        double a, b;
        if (s[k].n && hn_data_range(s[k].time_ms, s[k].n, &a, &b)) {
            *t0 = fmin(*t0, a);
            *t1 = fmax(*t1, b);
        }
    }
    if (!(*t1 > *t0)) {
        *t0 = 0.0;
        *t1 = 1.0;
    }
}

hn_status hn_fig_host(cairo_t *cr, double width, double height, const hn_fig_host_data *d)
{
    if (!d || !d->series || d->nseries < 1 || d->nseries > 4 || d->series[0].n < 2)
        return hn_error(HN_ERR_ARG, "host figure: needs 1..4 series of at least 2 samples");
    double y0, y1;
    hn_fig_frame(cr, width, height, d->title ? d->title : "The neck in a host", d->footer,
                 d->synthetic, d->estimated ? HN_NOTE_MODEL_ESTIMATES : NULL, &y0, &y1);
    double note_h = 0.0;
    if (d->note) { /* measure the note: draw it off the page first */
        cairo_save(cr);
        cairo_push_group(cr);
        note_h = hn_text_block(cr, d->note, (hn_font){HN_FONT_LEGEND, 0}, HN_COLOR_TEXT,
                               3 * SIDE_MARGIN, 0, width - 6 * SIDE_MARGIN);
        cairo_pattern_destroy(cairo_pop_group(cr));
        cairo_restore(cr);
        note_h += 8.0;
    }
    double t0, t1;
    time_range(d->series, d->nseries, &t0, &t1);
    const double gap = 12.0;
    double w3 = (width - 2 * SIDE_MARGIN - 2 * gap) / 3, h2 = (y1 - y0 - note_h - gap) / 2;
    hn_axes ax[6];
    for (int k = 0; k < 6; k++)
        hn_axes_init(&ax[k], SIDE_MARGIN + (k % 3) * (w3 + gap), y0 + (k / 3) * (h2 + gap), w3, h2);
    static const struct {
        const char *title, *ylab;
        int q;
    } P[6] = {
        {"T1 x rel. the sled", "x (mm, forward +)", Q_T1_X},
        {"T1 angle", "angle (°, extension +)", Q_T1_THETA},
        {"Head angle rel. T1", "angle (°, extension +)", Q_REL},
        {"Load on T1 F<sub>x</sub>", "force (N, forward +)", Q_FX},
        {"Load on T1 F<sub>z</sub>", "force (N, up +)", Q_FZ},
        {"Load on T1 M<sub>y</sub>", "moment (N·m, flexion +)", Q_MY},
    };
    hn_status st;
    for (int k = 0; k < 6; k++)
        if ((st = panel(cr, &ax[k], P[k].title, P[k].ylab, d->series, d->nseries, P[k].q, t0, t1, 1,
                        k == 2)) != HN_OK)
            return st;
    if (d->note)
        hn_text_block(cr, d->note, (hn_font){HN_FONT_LEGEND, 0}, HN_COLOR_TEXT, 3 * SIDE_MARGIN,
                      y1 - note_h + 4.0, width - 6 * SIDE_MARGIN);
    if (d->axes_out)
        memcpy(d->axes_out, ax, sizeof ax);
    return HN_OK;
}

hn_status hn_fig_host_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_host(cr, width, height, user_data);
}

/* The co-simulations' differences (v[k - 1] at series k's times). */
static hn_status diff_panel(cairo_t *cr, hn_axes *ax, const char *title, const char *ylab,
                            const hn_host_series *s, int ns, const double *const *v, double t0,
                            double t1)
{
    time_axes(ax, title, ylab, t0, t1);
    for (int k = 1; k < ns; k++)
        if (v[k - 1])
            hn_axes_include_y(ax, v[k - 1], s[k].n);
    hn_status st = hn_axes_layout(ax, cr);
    if (st != HN_OK)
        return st;
    hn_axes_draw_frame(ax, cr);
    hn_line_style zl = {HN_COLOR_TEXT, 0.5, NULL, 0};
    hn_axes_hline(ax, cr, 0.0, &zl, NULL);
    for (int k = ns - 1; k >= 1; k--) {
        if (!v[k - 1])
            continue;
        hn_line_style ls = style_of(k, 0);
        hn_axes_line(ax, cr, s[k].time_ms, v[k - 1], s[k].n, &ls);
    }
    return HN_OK;
}

hn_status hn_fig_host_steps(cairo_t *cr, double width, double height,
                            const hn_fig_host_steps_data *d)
{
    if (!d || !d->series || d->nseries < 1 || d->nseries > HN_SERIES_COLORS || d->series[0].n < 2 ||
        !d->cell || d->nrow < 1 || d->ncol < 1 ||
        (d->nseries > 1 && (!d->diff_rel_deg || !d->diff_load_N)))
        return hn_error(HN_ERR_ARG,
                        "host steps figure: needs 1..%d series, their differences "
                        "and a table",
                        HN_SERIES_COLORS);
    double y0, y1;
    hn_fig_frame(cr, width, height, d->title ? d->title : "Monolithic attachment vs co-simulation",
                 d->footer, d->synthetic, d->estimated ? HN_NOTE_MODEL_ESTIMATES : NULL, &y0, &y1);
    double t0, t1;
    time_range(d->series, d->nseries, &t0, &t1);
    const double gap = 12.0;
    double w3 = (width - 2 * SIDE_MARGIN - 2 * gap) / 3, ph = 0.52 * (y1 - y0);
    hn_axes ax[3];
    for (int k = 0; k < 3; k++)
        hn_axes_init(&ax[k], SIDE_MARGIN + k * (w3 + gap), y0, w3, ph);
    hn_status st;
    if ((st = panel(cr, &ax[0], "Head angle rel. T1", "angle (°, extension +)", d->series,
                    d->nseries, Q_REL, t0, t1, 0, 1)) != HN_OK)
        return st;
    if (d->nseries > 1 &&
        ((st = diff_panel(cr, &ax[1], "Co-simulation minus monolithic: head angle rel. T1",
                          "Δ angle (°)", d->series, d->nseries, d->diff_rel_deg, t0, t1)) !=
             HN_OK ||
         (st = diff_panel(cr, &ax[2], "|Δ load on T1| (force)", "|ΔF| (N)", d->series, d->nseries,
                          d->diff_load_N, t0, t1)) != HN_OK))
        return st;
    double ty = y0 + ph + gap;
    double th = hn_table_draw(cr, 3 * SIDE_MARGIN, ty, width - 6 * SIDE_MARGIN, d->cell, d->nrow,
                              d->ncol, 8.5);
    if (d->note)
        hn_text_block(cr, d->note, (hn_font){HN_FONT_LEGEND, 0}, HN_COLOR_TEXT, 3 * SIDE_MARGIN,
                      ty + th + 8.0, width - 6 * SIDE_MARGIN);
    if (ty + th > y1)
        return hn_error(HN_ERR_ARG, "host steps figure: %d table rows do not fit", d->nrow);
    if (d->axes_out)
        memcpy(d->axes_out, ax, sizeof ax);
    return HN_OK;
}

hn_status hn_fig_host_steps_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_host_steps(cr, width, height, user_data);
}

/* ---- reading the hosts' folder ------------------------------------------------ */

enum { MAX_STEPS = HN_SERIES_COLORS - 1, MAX_CELLS = 8 * (MAX_STEPS + 1) };

struct hn_report_hosts {
    /* MuJoCo: the host and the prescribed reference */
    int have_mujoco;
    hn_table mj, ref;
    double *mj_x, *mj_theta;
    hn_host_series mj_series[2];
    hn_fig_host_data mj_fig;
    char mj_note[1024], mj_sources[1024], mj_cases[64], mj_footer[2048];
    /* Simbody: monolithic, co-simulations, the table */
    int have_simbody;
    hn_table steps, mono, co[MAX_STEPS];
    int nco;
    hn_host_series sb_series[MAX_STEPS + 1];
    double *diff_rel[MAX_STEPS], *diff_load[MAX_STEPS];
    const double *diff_rel_c[MAX_STEPS], *diff_load_c[MAX_STEPS];
    char sb_label[MAX_STEPS + 1][48];
    char cell_text[MAX_CELLS][48];
    const char *cell[MAX_CELLS];
    hn_fig_host_steps_data sb_fig;
    char sb_note[1024], sb_sources[1024], sb_cases[64], sb_footer[2048];
};

/* Whether a path names anything (without opening it: a FIFO would wait for
 * a writer; the reader then refuses what is not a regular file). */
static int exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

/* Read path into t and require the columns. */
static hn_status read_table(const char *path, hn_table *t, const char *const *cols, int ncol)
{
    hn_status st = hn_table_read(path, t);
    if (st != HN_OK)
        return st;
    for (int i = 0; i < ncol; i++)
        if (!hn_table_require(t, cols[i]))
            return hn_error(HN_ERR_INVALID, "%s: no column '%s' (a host file of %s?)", path,
                            cols[i],
                            "headneck_mujoco_host, headneck cosim or headneck_simbody_host");
    if (t->nrow < 2)
        return hn_error(HN_ERR_INVALID, "%s: %zu rows, expected a time history", path, t->nrow);
    return HN_OK;
}

/* Read path into t and require the channels' own columns (channel_series'). */
static hn_status read_channel_table(const char *path, hn_table *t)
{
    const char *cols[] = {HN_TIME_COLUMN,
                          hn_channel_name(HN_CH_T1_X),
                          hn_channel_name(HN_CH_T1_THETA),
                          hn_channel_name(HN_CH_HEAD_REL_T1),
                          hn_channel_name(HN_CH_T1_LOAD_FX),
                          hn_channel_name(HN_CH_T1_LOAD_FZ),
                          hn_channel_name(HN_CH_T1_LOAD_MY)};
    return read_table(path, t, cols, 7);
}

/* A series from a table in the channels' own columns. */
static void channel_series(const hn_table *t, const char *label, hn_host_series *s)
{
    *s = (hn_host_series){
        .label = label,
        .n = t->nrow,
        .time_ms = hn_table_require(t, HN_TIME_COLUMN),
        .t1_x_mm = hn_table_require(t, hn_channel_name(HN_CH_T1_X)),
        .t1_theta_deg = hn_table_require(t, hn_channel_name(HN_CH_T1_THETA)),
        .head_rel_t1_deg = hn_table_require(t, hn_channel_name(HN_CH_HEAD_REL_T1)),
        .load_fx_N = hn_table_require(t, hn_channel_name(HN_CH_T1_LOAD_FX)),
        .load_fz_N = hn_table_require(t, hn_channel_name(HN_CH_T1_LOAD_FZ)),
        .load_my_Nm = hn_table_require(t, hn_channel_name(HN_CH_T1_LOAD_MY)),
    };
}

static double peak_abs(const double *v, size_t n, size_t *at)
{
    size_t k = 0;
    for (size_t i = 1; i < n; i++)
        if (fabs(v[i]) > fabs(v[k]))
            k = i;
    if (at)
        *at = k;
    return n ? v[k] : NAN;
}

/* "90.7° at 212 ms", or at the record's end "≥ 90.7° (still rising at 250
 * ms)": a largest value there is no peak (hn_peak_when_text). */
static const char *when(double v, int digits, const char *unit, const double *time_ms, size_t at,
                        size_t n, char *out, size_t len)
{
    char value[64];
    snprintf(value, sizeof value, "%.*f%s", digits, v, unit);
    return hn_peak_when_text(value, v >= 0, time_ms[at], time_ms[n - 1], 0, out, len);
}

static double peak_force(const hn_host_series *s, size_t *at)
{
    size_t k = 0;
    for (size_t i = 1; i < s->n; i++)
        if (hypot(s->load_fx_N[i], s->load_fz_N[i]) > hypot(s->load_fx_N[k], s->load_fz_N[k]))
            k = i;
    *at = k;
    return hypot(s->load_fx_N[k], s->load_fz_N[k]);
}

static hn_status load_mujoco(hn_report_hosts *h, const char *dir)
{
    char path[PATH_MAX], ref[PATH_MAX], esc[PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/mujoco_host.csv", dir);
    snprintf(ref, sizeof ref, "%s/mujoco_prescribed.csv", dir);
    if (!exists(path))
        return HN_OK;
    const char *mj_cols[] = {HN_TIME_COLUMN,
                             "t1_x_rel_sled_mm",
                             "t1_pitch_deg",
                             "load_fx_N",
                             "load_fz_N",
                             "load_my_Nm",
                             hn_channel_name(HN_CH_HEAD_REL_T1)};
    hn_status st = read_table(path, &h->mj, mj_cols, 7);
    if (st == HN_OK && !exists(ref))
        st = hn_error(HN_ERR_IO,
                      "%s: missing: the MuJoCo page compares with the neck under prescribed T1 "
                      "motion (headneck cosim MODEL --case N --out %s)",
                      ref, ref);
    if (st == HN_OK)
        st = read_channel_table(ref, &h->ref);
    if (st != HN_OK)
        return st;
    /* the host's T1 in the channels' convention: relative to t = 0, S's sign */
    size_t n = h->mj.nrow;
    const double *x = hn_table_require(&h->mj, "t1_x_rel_sled_mm");
    const double *pitch = hn_table_require(&h->mj, "t1_pitch_deg");
    h->mj_x = malloc(n * sizeof *h->mj_x);
    h->mj_theta = malloc(n * sizeof *h->mj_theta);
    if (!h->mj_x || !h->mj_theta)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < n; i++) {
        h->mj_x[i] = hn_frame_s_from_m(HN_AXIS_X, x[i] - x[0]);
        h->mj_theta[i] = hn_frame_s_from_m(HN_AXIS_PITCH, pitch[i] - pitch[0]);
    }
    h->mj_series[0] = (hn_host_series){
        .label = "in MuJoCo's humanoid (two-way)",
        .n = n,
        .time_ms = hn_table_require(&h->mj, HN_TIME_COLUMN),
        .t1_x_mm = h->mj_x,
        .t1_theta_deg = h->mj_theta,
        .head_rel_t1_deg = hn_table_require(&h->mj, hn_channel_name(HN_CH_HEAD_REL_T1)),
        .load_fx_N = hn_table_require(&h->mj, "load_fx_N"),
        .load_fz_N = hn_table_require(&h->mj, "load_fz_N"),
        .load_my_Nm = hn_table_require(&h->mj, "load_my_Nm"),
    };
    channel_series(&h->ref, "T1 prescribed (load case)", &h->mj_series[1]);
    char lc[PATH_MAX], in[PATH_MAX], kase[32];
    if (hn_table_comment_value(&h->ref, "loadcase", lc, sizeof lc) < 0 ||
        hn_table_comment_value(&h->ref, "input", in, sizeof in) < 0 ||
        hn_table_comment_value(&h->ref, "case", kase, sizeof kase) < 0)
        return HN_ERR_INVALID; /* the message names the line and the limit */
    snprintf(h->mj_cases, sizeof h->mj_cases, "case %s", kase[0] ? kase : "?");
    hn_fig_escape(path, esc, sizeof esc, 0);
    size_t o = (size_t)snprintf(h->mj_sources, sizeof h->mj_sources,
                                "host MuJoCo humanoid (Debian libmujoco-samples) %.300s", esc);
    hn_fig_escape(lc, esc, sizeof esc, 0);
    o += (size_t)snprintf(h->mj_sources + o, sizeof h->mj_sources - o,
                          " · reference: cosim, load case %.300s", esc);
    hn_fig_escape(in, esc, sizeof esc, 0);
    snprintf(h->mj_sources + o, sizeof h->mj_sources - o, ", input %.300s · SYNTHETIC pulses", esc);
    size_t ih, ip, fh, fp;
    double rh = peak_abs(h->mj_series[0].head_rel_t1_deg, n, &ih);
    double rp = peak_abs(h->mj_series[1].head_rel_t1_deg, h->mj_series[1].n, &ip);
    double Fh = peak_force(&h->mj_series[0], &fh), Fp = peak_force(&h->mj_series[1], &fp);
    double th = peak_abs(h->mj_theta, n, NULL),
           tp = peak_abs(h->mj_series[1].t1_theta_deg, h->mj_series[1].n, NULL);
    char w[4][128];
    const hn_host_series *m0 = &h->mj_series[0], *m1 = &h->mj_series[1];
    snprintf(h->mj_note, sizeof h->mj_note,
             "The neck through the plugin's C ABI inside MuJoCo's humanoid on a sled (SYNTHETIC "
             "37 m/s² sin² pulse, 150 ms), coupled both ways every MuJoCo step; grey: the same "
             "neck with T1 prescribed by the load case's SYNTHETIC input. Largest head angle "
             "rel. T1: %s in the humanoid, %s prescribed; largest load on T1 |F|: %s, %s; T1 "
             "rotates %.1f° in the humanoid, %.1f° prescribed. T1 and head angles in the sled "
             "frame (extension +), loads in the model frame (x forward, z up).",
             when(rh, 1, "°", m0->time_ms, ih, n, w[0], sizeof w[0]),
             when(rp, 1, "°", m1->time_ms, ip, m1->n, w[1], sizeof w[1]),
             when(Fh, 0, " N", m0->time_ms, fh, n, w[2], sizeof w[2]),
             when(Fp, 0, " N", m1->time_ms, fp, m1->n, w[3], sizeof w[3]), th, tp);
    h->mj_fig = (hn_fig_host_data){
        .title = "The neck inside a full-body model: MuJoCo's humanoid (two-way) vs T1 "
                 "prescribed",
        .series = h->mj_series,
        .nseries = 2,
        .note = h->mj_note,
        .footer = h->mj_footer,
        .synthetic = 1,
        .estimated = 1,
    };
    h->have_mujoco = 1;
    return HN_OK;
}

/* The columns of simbody_steps.csv: one row per communication step. */
static const char *const STEP_COLS[6] = {"step_ms",
                                         "max_diff_head_rel_t1_deg",
                                         "max_diff_t1_theta_deg",
                                         "max_diff_t1_load_N",
                                         "max_diff_t1_load_my_Nm",
                                         "wall_s"};

/* Row r of the steps' table (of nr rows): its cells, its co-simulation's
 * history (the largest steps first: the smallest would hide under the
 * monolithic curve) and its differences from the monolithic run at the
 * same times. */
static hn_status load_cosim_step(hn_report_hosts *h, const char *dir, size_t r, size_t nr)
{
    static const char *const unit[6] = {"ms", "°", "°", "N", "N·m", "s"};
    const double *H = hn_table_require(&h->steps, "step_ms");
    for (int c = 0; c < 6; c++) {
        double v = hn_table_require(&h->steps, STEP_COLS[c])[r];
        snprintf(h->cell_text[r * 6 + c], sizeof h->cell_text[0],
                 c == 0   ? "%g %s"
                 : c == 5 ? "%.2f %s"
                          : "%.4f %s",
                 v, unit[c]);
        h->cell[(r + 1) * 6 + c] = h->cell_text[r * 6 + c];
    }
    char co[PATH_MAX];
    snprintf(co, sizeof co, "%s/simbody_cosim_%gms.csv", dir, H[r]);
    HN_TRY(read_channel_table(co, &h->co[r]));
    h->nco++;
    snprintf(h->sb_label[r + 1], sizeof h->sb_label[0], "C ABI, step %g ms", H[r]);
    hn_host_series *c = &h->sb_series[nr - r];
    channel_series(&h->co[r], h->sb_label[r + 1], c);
    const hn_host_series *m = &h->sb_series[0];
    double *dr = h->diff_rel[nr - r - 1] = malloc(c->n * sizeof(double));
    double *dl = h->diff_load[nr - r - 1] = malloc(c->n * sizeof(double));
    if (!dr || !dl)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < c->n; i++) {
        long j = lround(c->time_ms[i] - m->time_ms[0]);
        int same = j >= 0 && (size_t)j < m->n && fabs(m->time_ms[j] - c->time_ms[i]) < 1e-6;
        dr[i] = same ? c->head_rel_t1_deg[i] - m->head_rel_t1_deg[j] : NAN;
        dl[i] = same ? hypot(c->load_fx_N[i] - m->load_fx_N[j], c->load_fz_N[i] - m->load_fz_N[j])
                     : NAN;
    }
    h->diff_rel_c[nr - r - 1] = dr;
    h->diff_load_c[nr - r - 1] = dl;
    return HN_OK;
}

/* The Simbody page's note (the order of convergence from the two largest
 * steps, the monolithic peak), cases, sources and figure data. */
static void simbody_page(hn_report_hosts *h, const char *dir, size_t nr)
{
    char esc[PATH_MAX + 64];
    const double *H = hn_table_require(&h->steps, "step_ms");
    const double *dr = hn_table_require(&h->steps, "max_diff_head_rel_t1_deg");
    double order = nr >= 2 && dr[nr - 2] > 0 && H[nr - 1] > H[nr - 2]
                     ? log(dr[nr - 1] / dr[nr - 2]) / log(H[nr - 1] / H[nr - 2])
                     : NAN;
    /* the smallest step down to which they keep falling, and what the
     * smaller steps gave (the order of two steps was said of all of them) */
    size_t lo = nr ? nr - 1 : 0;
    while (lo > 0 && dr[lo - 1] < dr[lo])
        lo--;
    char floor_text[240] = "";
    if (lo > 0)
        snprintf(floor_text, sizeof floor_text,
                 " down to %g ms; below it they no longer fall (%.2g° at %g ms against %.2g° "
                 "at %g ms): a smaller step gains nothing there",
                 H[lo], dr[lo - 1], H[lo - 1], dr[lo], H[lo]);
    size_t at;
    char sbw[128];
    double peak = peak_abs(h->sb_series[0].head_rel_t1_deg, h->sb_series[0].n, &at);
    snprintf(h->sb_note, sizeof h->sb_note,
             "A Simbody host (plugin/hosts/simbody: a made-up seated upper body, ESTIMATED "
             "mass, inertia and seatback; SYNTHETIC 37 m/s² sin² sled pulse) carries the neck "
             "two ways: attached to its own system (plugin/headneck_simbody.h, the same force "
             "laws, integrated with the host's RungeKuttaMerson) and through the C ABI, the "
             "neck's load on T1 held over each host step. The differences fall with the step at "
             "order %.2f between the two largest steps (first order expected for the held "
             "load)%s. Monolithic largest head angle rel. T1 %s.",
             order, floor_text,
             when(peak, 1, "°", h->sb_series[0].time_ms, at, h->sb_series[0].n, sbw, sizeof sbw));
    char kase[PATH_MAX] = "";
    hn_table_comment_value(&h->mono, "model", kase, sizeof kase);
    const char *c = strstr(kase, "case ");
    snprintf(h->sb_cases, sizeof h->sb_cases, "%.16s", c ? c : "case ?");
    hn_fig_escape(dir, esc, sizeof esc, 0);
    snprintf(h->sb_sources, sizeof h->sb_sources,
             "host: headneck_simbody_host (ESTIMATED upper body, SYNTHETIC pulse), "
             "%.300s/simbody_*.csv",
             esc);
    h->sb_fig = (hn_fig_host_steps_data){
        .title = "Simbody host: the monolithic attachment vs co-simulation through the C ABI",
        .series = h->sb_series,
        .nseries = (int)nr + 1,
        .diff_rel_deg = h->diff_rel_c,
        .diff_load_N = h->diff_load_c,
        .cell = h->cell,
        .nrow = (int)nr + 1,
        .ncol = 6,
        .note = h->sb_note,
        .footer = h->sb_footer,
        .synthetic = 1,
        .estimated = 1,
    };
}

static hn_status load_simbody(hn_report_hosts *h, const char *dir)
{
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/simbody_steps.csv", dir);
    if (!exists(path))
        return HN_OK;
    hn_status st = read_table(path, &h->steps, STEP_COLS, 6);
    char mono[PATH_MAX];
    snprintf(mono, sizeof mono, "%s/simbody_monolithic.csv", dir);
    if (st == HN_OK)
        st = read_channel_table(mono, &h->mono);
    if (st != HN_OK)
        return st;
    channel_series(&h->mono, "monolithic (attached)", &h->sb_series[0]);
    size_t nr = h->steps.nrow;
    if (nr > MAX_STEPS)
        return hn_error(HN_ERR_INVALID, "%s: %zu steps, at most %d", path, nr, MAX_STEPS);
    static const char *const head[6] = {"communication step",
                                        "max |Δ| head rel. T1",
                                        "max |Δ| T1 angle",
                                        "max |Δ| load on T1 |F|",
                                        "max |Δ| load on T1 M<sub>y</sub>",
                                        "wall time"};
    for (int c = 0; c < 6; c++)
        h->cell[c] = head[c];
    for (size_t r = 0; r < nr; r++)
        HN_TRY(load_cosim_step(h, dir, r, nr));
    simbody_page(h, dir, nr);
    h->have_simbody = 1;
    return HN_OK;
}

/* The model file a host file's header names: its key's value up to ", case"
 * (after "model " within the value when inner). "" if none. */
static void recorded_model(const hn_table *t, const char *key, const char *inner, char *out,
                           size_t len)
{
    char v[PATH_MAX + 512] = "";
    out[0] = '\0';
    if (hn_table_comment_value(t, key, v, sizeof v) != 1) {
        hn_error_clear();
        return;
    }
    const char *p = v;
    if (inner && !(p = strstr(v, inner)))
        return;
    p += inner ? strlen(inner) : 0;
    size_t n = strcspn(p, ",;");
    snprintf(out, len, "%.*s", (int)n, p);
}

static const char *base_of(const char *p)
{
    const char *s = strrchr(p, '/');
    return s ? s + 1 : p;
}

/* A host file of another model is refused: its page would read as the
 * report's model's (the active neck's host runs in a female35 report). */
static hn_status check_model(const char *dir, const char *file, const char *recorded,
                             const char *model_path)
{
    if (!model_path || !recorded[0] || !strcmp(base_of(recorded), base_of(model_path)))
        return HN_OK;
    return hn_error(HN_ERR_INVALID,
                    "%s/%s: a run of %s, not of the report's model %s: its page would read as "
                    "this model's; give the folder the hosts' runs of this model (their --model)",
                    dir, file, recorded, model_path);
}

hn_status hn_report_hosts_check_model(const hn_report_hosts *h, const char *dir,
                                      const char *model_path)
{
    char m[PATH_MAX];
    if (h->have_mujoco) {
        recorded_model(&h->mj, "neck", "model ", m, sizeof m);
        HN_TRY(check_model(dir, "mujoco_host.csv", m, model_path));
        recorded_model(&h->ref, "model_file", NULL, m, sizeof m);
        HN_TRY(check_model(dir, "mujoco_prescribed.csv", m, model_path));
    }
    if (h->have_simbody) {
        recorded_model(&h->mono, "model", NULL, m, sizeof m);
        HN_TRY(check_model(dir, "simbody_monolithic.csv", m, model_path));
    }
    return HN_OK;
}

hn_status hn_report_hosts_load(const char *dir, hn_report_hosts **out)
{
    *out = NULL;
    /* the longest file name read from dir, "/simbody_cosim_<H>ms.csv", fits beside it */
    if (strlen(dir) > PATH_MAX - 64)
        return hn_error(HN_ERR_ARG, "%.80s...: the folder's path is longer than %d bytes", dir,
                        PATH_MAX - 64);
    hn_report_hosts *h = calloc(1, sizeof *h);
    if (!h)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    hn_status st = load_mujoco(h, dir);
    if (st == HN_OK)
        st = load_simbody(h, dir);
    if (st == HN_OK && !h->have_mujoco && !h->have_simbody)
        st = hn_error(HN_ERR_IO,
                      "%s: no host files (mujoco_host.csv with mujoco_prescribed.csv, or "
                      "simbody_steps.csv with its runs)",
                      dir);
    if (st != HN_OK) {
        hn_report_hosts_free(h);
        return st;
    }
    *out = h;
    return HN_OK;
}

int hn_report_hosts_pages(hn_report_hosts *h, hn_report_extra_page *pages, int max)
{
    int n = 0;
    if (h->have_mujoco && n < max)
        pages[n++] = (hn_report_extra_page){.name = "mujoco_host",
                                            .title = "The neck in MuJoCo's humanoid (two-way) "
                                                     "vs T1 prescribed",
                                            .set = -1,
                                            .cases = h->mj_cases,
                                            .fn = hn_fig_host_fn,
                                            .data = &h->mj_fig,
                                            .footer = h->mj_footer,
                                            .footer_len = sizeof h->mj_footer,
                                            .sources = h->mj_sources};
    if (h->have_simbody && n < max)
        pages[n++] = (hn_report_extra_page){.name = "simbody_host",
                                            .title = "Simbody host: monolithic vs co-simulation "
                                                     "against the step",
                                            .set = -1,
                                            .cases = h->sb_cases,
                                            .fn = hn_fig_host_steps_fn,
                                            .data = &h->sb_fig,
                                            .footer = h->sb_footer,
                                            .footer_len = sizeof h->sb_footer,
                                            .sources = h->sb_sources};
    return n;
}

void hn_report_hosts_free(hn_report_hosts *h)
{
    if (!h)
        return;
    hn_table_free(&h->mj);
    hn_table_free(&h->ref);
    free(h->mj_x);
    free(h->mj_theta);
    hn_table_free(&h->steps);
    hn_table_free(&h->mono);
    for (int k = 0; k < h->nco; k++)
        hn_table_free(&h->co[k]);
    for (int k = 0; k < MAX_STEPS; k++) {
        free(h->diff_rel[k]);
        free(h->diff_load[k]);
    }
    free(h);
}
