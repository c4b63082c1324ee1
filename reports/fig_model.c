/*
 * fig_model.c - figures of the model's own functions and inputs: the
 * torque-angle curves (paper Fig. 5), the damping functions (Figs. 6, 9),
 * the T1 input accelerations and sled pulse (Figs. 2, 7), and the
 * stiffness-scale sensitivity (Fig. A1).
 */
#include "fig_common.h"
#include "figures.h"
#include "base/base.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIDE_MARGIN 8.0
#define NCURVE_PTS 801

static const double DASH_MALE[2] = {5.0, 3.0};
static const double DASH_MARK[2] = {2.0, 2.0};

/* ---- torque-angle curves (Fig. 5) ----------------------------------------- */

hn_status hn_fig_torque(cairo_t *cr, double width, double height, const hn_fig_torque_data *d)
{
    if (!d || !d->model)
        return hn_error(HN_ERR_ARG, "torque figure: needs a model");
    static const double default_scales[2] = {0.40, 0.65};
    const double *scales = d->nscales > 0 ? d->scales : default_scales;
    int nscales = d->nscales > 0 ? d->nscales : 2;
    if (!scales || nscales > HN_SERIES_COLORS)
        return hn_error(HN_ERR_ARG, "torque figure: 1..%d stiffness scales", HN_SERIES_COLORS);
    double a0 = d->angle_min_deg, a1 = d->angle_max_deg;
    if (!(a1 > a0)) {
        a0 = -10.0;
        a1 = 10.0;
    }
    const hn_model *m = d->model;
    char title[256];
    snprintf(title, sizeof title, "Intervertebral torque–angle curves · %s", hn_model_name(m));
    double rom_flex, rom_ext;
    hn_model_range_of_motion(m, &rom_flex, &rom_ext);
    double y0, y1;
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic,
                 d->estimated ? "the torque–angle curve (Nightingale et al. 2007 male C4–C5, "
                                "scaled by s), the ranges of motion and the end-of-range stops "
                                "are literature estimates; the paper shows them only in its Fig. 5."
                              : NULL,
                 &y0, &y1);

    double ang[NCURVE_PTS], tq[HN_SERIES_COLORS + 1][NCURVE_PTS];
    for (int i = 0; i < NCURVE_PTS; i++) {
        ang[i] = a0 + (a1 - a0) * i / (NCURVE_PTS - 1);
        for (int k = 0; k < nscales; k++)
            tq[k][i] = -hn_force_spring_torque(m, scales[k], ang[i] * HN_DEG);
        tq[nscales][i] = -hn_force_spring_torque(m, 1.0, ang[i] * HN_DEG);
    }
    /* The stops rise steeply past the range of motion: scale the axis to the curves
     * inside the range of motion (the male one included) so that the stop
     * shows as a steep rise leaving the plot. */
    double lim = 0.0;
    for (int i = 0; i < NCURVE_PTS; i++)
        if (ang[i] * HN_DEG <= rom_flex && ang[i] * HN_DEG >= rom_ext)
            for (int k = 0; k <= nscales; k++)
                if (k < nscales || d->show_male)
                    lim = fmax(lim, fabs(tq[k][i]));
    lim = lim > 0 ? 1.35 * lim : 1.0;

    hn_axes ax;
    hn_axes_init(&ax, SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, y1 - y0);
    hn_axes_set_labels(&ax, NULL, "joint angle θ (°, flexion +, from the neutral posture)",
                       "spring torque M(θ) (N·m)");
    hn_axes_fix_x(&ax, a0, a1);
    hn_axes_fix_y(&ax, -lim, lim);
    hn_status st = hn_axes_layout(&ax, cr);
    if (st)
        return st;
    hn_axes_draw_frame(&ax, cr);

    hn_line_style zl = {HN_COLOR_GRID, 0.8, NULL, 0};
    hn_axes_hline(&ax, cr, 0.0, &zl, NULL);
    hn_line_style mark = {HN_COLOR_THRESHOLD, 0.8, DASH_MARK, 2};
    char lab[128];
    snprintf(lab, sizeof lab, "flexion RoM %+.1f°", rom_flex / HN_DEG);
    hn_fig_vline(&ax, cr, rom_flex / HN_DEG, &mark, lab, 0);
    snprintf(lab, sizeof lab, "extension RoM %.1f°", rom_ext / HN_DEG);
    hn_fig_vline(&ax, cr, rom_ext / HN_DEG, &mark, lab, 0);

    hn_legend_entry le[HN_SERIES_COLORS + 2];
    char labels[HN_SERIES_COLORS + 1][96];
    int nle = 0;
    if (d->show_male) {
        hn_line_style male = {HN_COLOR_TEXT, 1.0, DASH_MALE, 2};
        hn_axes_line(&ax, cr, ang, tq[nscales], NCURVE_PTS, &male);
        le[nle++] = (hn_legend_entry){"male curve (s = 1, E)", HN_LEGEND_LINE, male};
    }
    for (int k = 0; k < nscales; k++) {
        hn_line_style ls = {HN_COLOR_SERIES[k], 1.8, NULL, 0};
        hn_axes_line(&ax, cr, ang, tq[k], NCURVE_PTS, &ls);
        snprintf(labels[k], sizeof labels[k], "s = %.2f", scales[k]);
        le[nle++] = (hn_legend_entry){labels[k], HN_LEGEND_LINE, ls};
    }
    le[nle++] = (hn_legend_entry){"range-of-motion stop", HN_LEGEND_LINE, mark};
    hn_legend_draw(&ax, cr, le, nle, HN_CORNER_BOTTOM_RIGHT); /* M is odd: that quadrant is empty */
    if (d->axes_out)
        *d->axes_out = ax;
    return HN_OK;
}

hn_status hn_fig_torque_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_torque(cr, width, height, user_data);
}

/* ---- each joint's own torque-angle curve (a per-level model) ---------------- */

#define LEVEL_DASH_FROM HN_SERIES_COLORS /* joints past the palette: dashed */

/* "c7t1" -> "C7–T1" */
static void joint_label(const char *joint, char *out, size_t len)
{
    size_t o = 0;
    for (size_t i = 0; joint[i] && o + 4 < len; i++) {
        if (i > 0 && isalpha((unsigned char)joint[i]))
            o += (size_t)snprintf(out + o, len - o, "–");
        out[o++] = (char)toupper((unsigned char)joint[i]);
    }
    out[o] = '\0';
}

/* The x range: every joint's range of motion and 3° beyond. */
static void levels_range(const hn_model *m, int nj, double *a0, double *a1)
{
    *a0 = -10.0, *a1 = 10.0;
    for (int j = 0; j < nj; j++) {
        double f, e;
        if (hn_model_joint_range_of_motion(m, j, &f, &e) == HN_OK) {
            *a0 = fmin(*a0, e / HN_DEG - 3.0);
            *a1 = fmax(*a1, f / HN_DEG + 3.0);
        }
    }
}

hn_status hn_fig_torque_levels(cairo_t *cr, double width, double height,
                               const hn_fig_torque_levels_data *d)
{
    if (!d || !d->model || !hn_model_per_level(d->model))
        return hn_error(HN_ERR_ARG, "per-level torque figure: needs a per-level model");
    const hn_model *m = d->model;
    const int nj = hn_model_joint_count(m);
    if (nj < 1 || nj > HN_MAX_BODIES)
        return hn_error(HN_ERR_ARG, "per-level torque figure: %d joints", nj);
    double a0, a1, y0, y1, lim = 0.0;
    levels_range(m, nj, &a0, &a1);
    char title[256];
    snprintf(title, sizeof title, "Each joint's torque–angle curve (s = %.2f) · %s", d->scale,
             hn_model_name(m));
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic,
                 "every joint's curve and range of motion is a literature estimate (per-level "
                 "male data scaled to the female, or calibrated from such estimates; the title "
                 "page gives each tag and source).",
                 &y0, &y1);
    double ang[NCURVE_PTS], tq[HN_MAX_BODIES][NCURVE_PTS];
    double rf[HN_MAX_BODIES], re[HN_MAX_BODIES];
    for (int j = 0; j < nj; j++) {
        HN_TRY(hn_model_joint_range_of_motion(m, j, &rf[j], &re[j]));
        for (int i = 0; i < NCURVE_PTS; i++) {
            ang[i] = a0 + (a1 - a0) * i / (NCURVE_PTS - 1);
            tq[j][i] = -hn_force_joint_spring_torque(m, j, d->scale, ang[i] * HN_DEG);
            if (ang[i] * HN_DEG <= rf[j] && ang[i] * HN_DEG >= re[j])
                lim = fmax(lim, fabs(tq[j][i])); /* the curves inside their own RoM */
        }
    }
    lim = lim > 0 ? 1.35 * lim : 1.0;
    hn_axes ax;
    hn_axes_init(&ax, SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, y1 - y0);
    hn_axes_set_labels(&ax, NULL, "joint angle θ (°, flexion +, from the neutral posture)",
                       "spring torque s·M<sub>j</sub>(θ) ± stop (N·m, flexion +)");
    hn_axes_fix_x(&ax, a0, a1);
    hn_axes_fix_y(&ax, -lim, lim);
    HN_TRY(hn_axes_layout(&ax, cr));
    hn_axes_draw_frame(&ax, cr);
    hn_line_style zl = {HN_COLOR_GRID, 0.8, NULL, 0};
    hn_axes_hline(&ax, cr, 0.0, &zl, NULL);
    hn_legend_entry le[HN_MAX_BODIES + 1];
    char labels[HN_MAX_BODIES][96];
    for (int j = nj - 1, k = 0; j >= 0; j--, k++) { /* from the top: C0/C1 first */
        hn_line_style ls = {HN_COLOR_SERIES[k % HN_SERIES_COLORS], 1.6,
                            k >= LEVEL_DASH_FROM ? DASH_MALE : NULL, k >= LEVEL_DASH_FROM ? 2 : 0};
        hn_axes_line(&ax, cr, ang, tq[j], NCURVE_PTS, &ls);
        /* its range of motion: a dot where the stop begins */
        hn_fig_dot(&ax, cr, rf[j] / HN_DEG, -hn_force_joint_spring_torque(m, j, d->scale, rf[j]),
                   2.2, ls.color);
        hn_fig_dot(&ax, cr, re[j] / HN_DEG, -hn_force_joint_spring_torque(m, j, d->scale, re[j]),
                   2.2, ls.color);
        char name[32];
        joint_label(hn_model_joint_name(m, j), name, sizeof name);
        snprintf(labels[k], sizeof labels[k], "%s: RoM %+.1f° / %+.1f°", name, rf[j] / HN_DEG,
                 re[j] / HN_DEG);
        le[k] = (hn_legend_entry){labels[k], HN_LEGEND_LINE, ls};
    }
    hn_legend_draw(&ax, cr, le, nj, HN_CORNER_BOTTOM_RIGHT); /* M is odd: that quadrant is empty */
    if (d->axes_out)
        *d->axes_out = ax;
    return HN_OK;
}

hn_status hn_fig_torque_levels_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_torque_levels(cr, width, height, user_data);
}

/* ---- damping functions (Figs. 6, 9) ---------------------------------------- */

hn_status hn_fig_damping(cairo_t *cr, double width, double height, const hn_fig_damping_data *d)
{
    if (!d || !d->model)
        return hn_error(HN_ERR_ARG, "damping figure: needs a model");
    const hn_model *m = d->model;
    int ncase = d->ncases > 0 ? d->ncases : hn_model_case_count(m);
    if (ncase > HN_SERIES_COLORS || ncase < 1)
        return hn_error(HN_ERR_ARG, "damping figure: 1..%d cases", HN_SERIES_COLORS);
    hn_case_info info[HN_SERIES_COLORS];
    int numbers[HN_SERIES_COLORS];
    for (int k = 0; k < ncase; k++) {
        numbers[k] = d->ncases > 0 ? d->case_numbers[k] : hn_model_case_number(m, k);
        if (hn_model_case_info(m, numbers[k], &info[k]) != HN_OK)
            return hn_error(HN_ERR_ARG, "damping figure: %s has no case %d", hn_model_path(m),
                            numbers[k]);
    }
    double t_end = d->t_max_ms > 0 ? d->t_max_ms : 250.0;
    char title[256];
    snprintf(title, sizeof title, "Damping functions c(t) of the cases · %s", hn_model_name(m));
    double y0, y1;
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic,
                 d->estimated ? "the damping levels c₀, c<sub>max</sub>, c<sub>late</sub> are "
                                "placeholders to be calibrated (the paper gives them only in its "
                                "Fig. 9); the times 80/120/150/180 ms are the paper's."
                              : NULL,
                 &y0, &y1);

    double t[NCURVE_PTS], c[HN_SERIES_COLORS][NCURVE_PTS];
    for (int i = 0; i < NCURVE_PTS; i++) {
        t[i] = t_end * i / (NCURVE_PTS - 1);
        for (int k = 0; k < ncase; k++) {
            c[k][i] = hn_force_damping(m, numbers[k], 0, 1.0, t[i] * 1e-3);
        }
    }
    hn_axes ax;
    hn_axes_init(&ax, SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, y1 - y0);
    hn_axes_set_labels(&ax, NULL, "time (ms)", "damping coefficient c(t) (N·m·s/rad)");
    hn_axes_fix_x(&ax, 0.0, t_end);
    double cmax = 0.0;
    for (int k = 0; k < ncase; k++)
        for (int i = 0; i < NCURVE_PTS; i++)
            cmax = fmax(cmax, c[k][i]);
    hn_axes_fix_y(&ax, 0.0, cmax > 0 ? cmax * 1.3 : 1.0); /* room for the time labels */
    hn_status st = hn_axes_layout(&ax, cr);
    if (st)
        return st;
    hn_axes_draw_frame(&ax, cr);

    /* The times of the EMG-shaped pattern: the interior knots of the first
     * case's table (onset, peak, hold end, late for the parametric form). */
    const hn_case_info *c0 = &info[0];
    static const char *const names[4] = {"onset", "peak", "hold end", "late"};
    int interior = 0;
    for (int i = 0; i < c0->damping_nknot; i++)
        interior += c0->damping_knot_s[i] > 0.0 && c0->damping_knot_s[i] * 1e3 < t_end;
    hn_line_style mark = {HN_COLOR_TEXT, 0.6, DASH_MARK, 2};
    for (int i = 0, k = 0; i < c0->damping_nknot; i++) {
        double tm = c0->damping_knot_s[i] * 1e3;
        if (!(c0->damping_knot_s[i] > 0.0 && tm < t_end))
            continue;
        char lab[64];
        if (interior == 4)
            snprintf(lab, sizeof lab, "%s %.0f ms", names[k], tm);
        else
            snprintf(lab, sizeof lab, "%.0f ms", tm);
        hn_fig_vline(&ax, cr, tm, &mark, lab, k % 2);
        k++;
    }
    hn_legend_entry le[HN_SERIES_COLORS];
    char labels[HN_SERIES_COLORS][64];
    for (int k = 0; k < ncase; k++) {
        hn_line_style ls = {HN_COLOR_SERIES[k], 1.6, NULL, 0};
        hn_axes_line(&ax, cr, t, c[k], NCURVE_PTS, &ls);
        snprintf(labels[k], sizeof labels[k], "case %d (function %d%s)", numbers[k],
                 info[k].damping_function, info[k].damping_estimated ? ", E" : "");
        le[k] = (hn_legend_entry){labels[k], HN_LEGEND_LINE, ls};
    }
    /* before the onset, above c0, nothing is drawn: the legend goes there */
    hn_legend_draw(&ax, cr, le, ncase, HN_CORNER_TOP_LEFT);
    if (d->axes_out)
        *d->axes_out = ax;
    return HN_OK;
}

hn_status hn_fig_damping_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_damping(cr, width, height, user_data);
}

/* ---- input accelerations (Figs. 2, 7) -------------------------------------- */

hn_status hn_fig_input(cairo_t *cr, double width, double height, const hn_fig_input_data *d)
{
    if (!d || !d->input || hn_input_sample_count(d->input) < 2)
        return hn_error(HN_ERR_ARG, "input figure: needs an input of at least 2 samples");
    const hn_input *in = d->input;
    const size_t n = hn_input_sample_count(in);
    int synthetic = d->synthetic || hn_input_is_synthetic(in);
    double *buf = calloc(5 * n, sizeof *buf);
    if (!buf)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    /* the file's sled-frame signs: z down, rearward (extension) rotation positive */
    double *t = buf, *sled = buf + n, *ax_ = buf + 2 * n, *az = buf + 3 * n, *al = buf + 4 * n;
    for (size_t i = 0; i < n; i++) {
        hn_input_sample smp;
        hn_input_sample_get(in, i, &smp);
        t[i] = smp.t_s * 1e3;
        sled[i] = smp.sled_ax_mps2;
        ax_[i] = smp.t1_ax_mps2;
        az[i] = smp.t1_az_mps2;
        al[i] = smp.t1_alpha_radps2;
    }
    char title[256];
    snprintf(title, sizeof title, "T1 input accelerations and sled pulse%s",
             synthetic ? " (SYNTHETIC)" : "");
    double y0, y1;
    hn_fig_frame(cr, width, height, title, d->footer, synthetic, NULL, &y0, &y1);
    const double gap = 14.0;
    double h0 = (y1 - y0 - gap) * 0.55;
    hn_axes ax[2];
    hn_axes_init(&ax[0], SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, h0);
    hn_axes_init(&ax[1], SIDE_MARGIN, y0 + h0 + gap, width - 2 * SIDE_MARGIN, y1 - y0 - h0 - gap);
    hn_axes_set_labels(&ax[0], "Linear accelerations (sled frame S: x forward, z down)", NULL,
                       "acceleration (m/s²)");
    hn_axes_set_labels(&ax[1], "T1 angular acceleration (S: rearward/extension +)", "time (ms)",
                       "α (rad/s²)");
    double t0 = t[0], t1 = d->t_max_ms > 0 ? fmin(d->t_max_ms, t[n - 1]) : t[n - 1];
    for (int k = 0; k < 2; k++)
        hn_axes_fix_x(&ax[k], t0, t1);
    hn_axes_include_y(&ax[0], sled, n);
    hn_axes_include_y(&ax[0], ax_, n);
    hn_axes_include_y(&ax[0], az, n);
    hn_axes_include_y(&ax[1], al, n);
    hn_status st = HN_OK;
    for (int k = 0; k < 2 && !st; k++)
        if (!(st = hn_axes_layout(&ax[k], cr)))
            hn_axes_draw_frame(&ax[k], cr);
    if (!st) {
        hn_line_style sled_s = {HN_COLOR_TEXT, 1.2, DASH_MALE, 2};
        hn_line_style ax_s = {HN_COLOR_SERIES[0], 1.5, NULL, 0};
        hn_line_style az_s = {HN_COLOR_SERIES[1], 1.5, NULL, 0};
        hn_line_style al_s = {HN_COLOR_SERIES[2], 1.5, NULL, 0};
        hn_line_style zl = {HN_COLOR_TEXT, 0.5, NULL, 0};
        hn_axes_hline(&ax[0], cr, 0.0, &zl, NULL);
        hn_axes_hline(&ax[1], cr, 0.0, &zl, NULL);
        /* the sled dashed over T1's: a T1 on the sled's carriage (the
         * Stemper input) hid it under T1 a_x while the legend listed it */
        int same = 1;
        for (size_t i = 0; i < n && same; i++)
            same = fabs(sled[i] - ax_[i]) <= 1e-9 * (1.0 + fabs(ax_[i]));
        hn_axes_line(&ax[0], cr, t, ax_, n, &ax_s);
        hn_axes_line(&ax[0], cr, t, az, n, &az_s);
        hn_axes_line(&ax[0], cr, t, sled, n, &sled_s);
        hn_axes_line(&ax[1], cr, t, al, n, &al_s);
        hn_legend_entry le[3] = {
            {same ? "sled, along the rails (+ forward): the same as T1 a<sub>x</sub>"
                  : "sled, along the rails (+ forward)",
             HN_LEGEND_LINE, sled_s},
            {"T1 a<sub>x</sub>", HN_LEGEND_LINE, ax_s},
            {"T1 a<sub>z</sub> (+ down)", HN_LEGEND_LINE, az_s},
        };
        const double *xs[3] = {t, t, t}, *ys[3] = {sled, ax_, az};
        size_t lens[3] = {n, n, n};
        hn_legend_draw(&ax[0], cr, le, 3,
                       hn_legend_best_corner(&ax[0], cr, le, 3, xs, ys, lens, 3));
        hn_legend_entry la[1] = {{"T1 α", HN_LEGEND_LINE, al_s}};
        const double *xa[1] = {t}, *ya[1] = {al};
        hn_legend_draw(&ax[1], cr, la, 1,
                       hn_legend_best_corner(&ax[1], cr, la, 1, xa, ya, lens, 1));
        if (d->axes_out)
            d->axes_out[0] = ax[0], d->axes_out[1] = ax[1];
    }
    free(buf);
    return st;
}

hn_status hn_fig_input_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_input(cr, width, height, user_data);
}

/* ---- stiffness-scale sensitivity (Fig. A1) --------------------------------- */

hn_status hn_fig_sensitivity(cairo_t *cr, double width, double height,
                             const hn_fig_sensitivity_data *d)
{
    if (!d || !d->time_ms || !d->value || !d->scale || d->n < 2 || d->ncurve < 1 ||
        d->ncurve > HN_SERIES_COLORS)
        return hn_error(HN_ERR_ARG,
                        "sensitivity figure: needs time, 1..%d curves and their "
                        "scales, of at least 2 samples",
                        HN_SERIES_COLORS);
    const char *channel = d->channel ? d->channel : "response";
    char title[256], ylab[256];
    snprintf(title, sizeof title, "Stiffness-scale sensitivity: %s%s%s", channel,
             d->case_label ? " · " : "", d->case_label ? d->case_label : "");
    snprintf(ylab, sizeof ylab, "%s (%s)", channel, d->unit ? d->unit : "");
    double y0, y1;
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic,
                 d->estimated ? "the torque–angle curve scaled here is a literature estimate "
                                "(male C4–C5); damping levels are placeholders."
                              : NULL,
                 &y0, &y1);
    hn_axes ax;
    hn_axes_init(&ax, SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, y1 - y0);
    hn_axes_set_labels(&ax, NULL, "time (ms)", ylab);
    double t0, t1;
    hn_data_range(d->time_ms, d->n, &t0, &t1);
    hn_axes_fix_x(&ax, t0, t1);
    for (int k = 0; k < d->ncurve; k++)
        hn_axes_include_y(&ax, d->value[k], d->n);
    if (d->lo && d->hi) {
        hn_axes_include_y(&ax, d->lo, d->n);
        hn_axes_include_y(&ax, d->hi, d->n);
    }
    hn_status st = hn_axes_layout(&ax, cr);
    if (st)
        return st;
    hn_axes_draw_frame(&ax, cr);
    hn_legend_entry le[HN_SERIES_COLORS + 1];
    char labels[HN_SERIES_COLORS][48];
    int nle = 0;
    if (d->lo && d->hi) {
        hn_axes_band(&ax, cr, d->time_ms, d->lo, d->hi, d->n, HN_COLOR_CORRIDOR_FILL);
        le[nle++] = (hn_legend_entry){d->corridor_label ? d->corridor_label : "corridor",
                                      HN_LEGEND_BAND,
                                      {HN_COLOR_CORRIDOR_FILL, 0, NULL, 0}};
    }
    for (int k = 0; k < d->ncurve; k++) {
        hn_line_style ls = {HN_COLOR_SERIES[k], 1.5, NULL, 0};
        hn_axes_line(&ax, cr, d->time_ms, d->value[k], d->n, &ls);
        snprintf(labels[k], sizeof labels[k], "s = %.2f", d->scale[k]);
        le[nle++] = (hn_legend_entry){labels[k], HN_LEGEND_LINE, ls};
    }
    const double *xs[HN_SERIES_COLORS], *ys[HN_SERIES_COLORS];
    size_t lens[HN_SERIES_COLORS];
    for (int k = 0; k < d->ncurve; k++)
        xs[k] = d->time_ms, ys[k] = d->value[k], lens[k] = d->n;
    hn_legend_draw(&ax, cr, le, nle,
                   hn_legend_best_corner(&ax, cr, le, nle, xs, ys, lens, d->ncurve));
    if (d->axes_out)
        *d->axes_out = ax;
    return HN_OK;
}

hn_status hn_fig_sensitivity_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_sensitivity(cr, width, height, user_data);
}
