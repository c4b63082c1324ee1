/* fig_calibration.c - calibration and sensitivity figures (fig_calibration.h). */
#include "fig_calibration.h"
#include "fig_common.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIDE_MARGIN 8.0
#define GAP 12.0

const char HN_NOTE_CALIBRATED[] =
    "the calibrated model's values tagged C were fitted to corridors (its file's header and "
    "each value's comment name the data, objective and method); a fit is not a validation on "
    "the data it was fitted to.";

static const hn_rgb COLOR_BEFORE = {0.55, 0.55, 0.55};
static const hn_rgb COLOR_CALIBRATED = {0.10, 0.35, 0.70};
static const hn_rgb COLOR_NEGATIVE = {0.80, 0.33, 0.10};

/* The frame and the notes: estimated and, if asked, calibrated. */
static void frame(cairo_t *cr, double w, double h, const char *title, const char *footer,
                  int synthetic, int estimated, int calibrated, double *y0, double *y1)
{
    hn_fig_frame(cr, w, h, title, footer, synthetic, estimated ? HN_NOTE_MODEL_ESTIMATES : NULL, y0,
                 y1);
    if (calibrated) {
        char text[600];
        snprintf(text, sizeof text, "<b>CALIBRATED (C):</b> %s", HN_NOTE_CALIBRATED);
        *y0 += hn_text_block(cr, text, (hn_font){HN_FONT_LEGEND, 0}, COLOR_CALIBRATED, SIDE_MARGIN,
                             *y0, w - 2 * SIDE_MARGIN) +
               4.0;
    }
}

/* A note paragraph at the bottom of the band; returns the band's new end. */
static double bottom_note(cairo_t *cr, const char *note, double w, double y1)
{
    if (!note || !*note)
        return y1;
    hn_font f = {HN_FONT_LEGEND, 0};
    cairo_push_group(cr);
    double h = hn_text_block(cr, note, f, HN_COLOR_TEXT, SIDE_MARGIN, 0, w - 2 * SIDE_MARGIN);
    cairo_pattern_destroy(cairo_pop_group(cr));
    hn_text_block(cr, note, f, HN_COLOR_TEXT, SIDE_MARGIN, y1 - h, w - 2 * SIDE_MARGIN);
    return y1 - h - 6.0;
}

/* ---- convergence -------------------------------------------------------------- */

hn_status hn_fig_convergence(cairo_t *cr, double width, double height,
                             const hn_fig_convergence_data *d)
{
    if (!d || d->n < 1 || !d->J || !d->best)
        return hn_error(HN_ERR_ARG, "convergence figure: needs the objective of >= 1 evaluation");
    double y0, y1;
    frame(cr, width, height, d->title ? d->title : "Calibration: the objective", d->footer, 0,
          d->estimated, 1, &y0, &y1);
    y1 = bottom_note(cr, d->note, width, y1);
    double *idx = malloc((size_t)d->n * sizeof *idx), *Jok = malloc((size_t)d->n * sizeof *Jok);
    if (!idx || !Jok) {
        free(idx), free(Jok);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    double top = -INFINITY;
    for (int i = 0; i < d->n; i++) {
        idx[i] = i + 1;
        int ok = !d->ok || d->ok[i];
        Jok[i] = ok ? d->J[i] : NAN;
        if (ok && isfinite(d->J[i]))
            top = fmax(top, d->J[i]);
    }
    hn_axes ax;
    hn_axes_init(&ax, SIDE_MARGIN, y0, width - 2 * SIDE_MARGIN, y1 - y0);
    hn_axes_set_labels(&ax, "Objective per evaluation and best so far", "evaluation",
                       d->objective_label ? d->objective_label : "objective J");
    hn_axes_fix_x(&ax, 0, d->n + 1);
    hn_axes_include_y(&ax, Jok, (size_t)d->n);
    hn_axes_include_y(&ax, d->best, (size_t)d->n);
    const double zero = 0.0;
    hn_axes_include_y(&ax, &zero, 1);
    hn_status st = hn_axes_layout(&ax, cr);
    if (st) {
        free(idx), free(Jok);
        return st;
    }
    hn_axes_draw_frame(&ax, cr);
    for (int i = 0; i < d->n; i++)
        if (isfinite(Jok[i]))
            hn_fig_dot(&ax, cr, idx[i], Jok[i], 1.3, COLOR_BEFORE);
        else if (isfinite(top)) /* a failed run: a red dot at the top */
            hn_fig_dot(&ax, cr, idx[i], ax.y_hi, 1.6, HN_COLOR_SYNTHETIC);
    hn_line_style bl = {COLOR_CALIBRATED, 1.8, NULL, 0};
    hn_axes_line(&ax, cr, idx, d->best, (size_t)d->n, &bl);
    if (d->stage2_start > 0) {
        static const double dash[2] = {3.0, 2.0};
        hn_line_style sl = {HN_COLOR_TEXT, 0.7, dash, 2};
        hn_fig_vline(&ax, cr, d->stage2_start - 0.5, &sl, "stage 2 (local, from stage 1's best)",
                     3); /* below the legend */
    }
    hn_legend_entry le[2] = {
        {"objective of each evaluation", HN_LEGEND_LINE, {COLOR_BEFORE, 2.5, NULL, 0}},
        {"best so far", HN_LEGEND_LINE, bl},
    };
    hn_legend_draw(&ax, cr, le, 2, HN_CORNER_TOP_RIGHT);
    free(idx), free(Jok);
    return HN_OK;
}

hn_status hn_fig_convergence_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_convergence(cr, width, height, user_data);
}

/* ---- parameter paths ------------------------------------------------------------ */

/* rows x cols for n panels on a landscape page */
static void grid_of(int n, int *rows, int *cols)
{
    *cols = n <= 1 ? 1 : n <= 4 ? 2 : n <= 9 ? 3 : 4;
    *rows = (n + *cols - 1) / *cols;
}

hn_status hn_fig_paths(cairo_t *cr, double width, double height, const hn_fig_paths_data *d)
{
    if (!d || d->n < 1 || d->nparam < 1 || d->nparam > HN_FIG_MAX_PANELS || !d->x ||
        !d->best_index || !d->name || !d->lo || !d->hi)
        return hn_error(HN_ERR_ARG, "parameter paths figure: needs 1 to %d parameters",
                        HN_FIG_MAX_PANELS);
    double y0, y1;
    frame(cr, width, height, d->title ? d->title : "Calibration: the parameters' paths", d->footer,
          0, 1, 1, &y0, &y1);
    int rows, cols;
    grid_of(d->nparam, &rows, &cols);
    double pw = (width - 2 * SIDE_MARGIN - (cols - 1) * GAP) / cols;
    double ph = (y1 - y0 - (rows - 1) * GAP) / rows;
    double *idx = malloc((size_t)d->n * sizeof *idx), *v = malloc((size_t)d->n * sizeof *v),
           *b = malloc((size_t)d->n * sizeof *b);
    if (!idx || !v || !b) {
        free(idx), free(v), free(b);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    hn_status st = HN_OK;
    for (int k = 0; k < d->nparam && st == HN_OK; k++) {
        for (int i = 0; i < d->n; i++) {
            idx[i] = i + 1;
            v[i] = d->x[(size_t)i * d->nparam + k];
            b[i] = d->x[(size_t)d->best_index[i] * d->nparam + k];
        }
        hn_axes ax;
        hn_axes_init(&ax, SIDE_MARGIN + (k % cols) * (pw + GAP), y0 + (k / cols) * (ph + GAP), pw,
                     ph);
        char esc[200];
        hn_fig_escape(d->name[k], esc, sizeof esc, 48);
        hn_axes_set_labels(&ax, esc, k + cols >= d->nparam ? "evaluation" : NULL, NULL);
        hn_axes_fix_x(&ax, 0, d->n + 1);
        hn_axes_fix_y(&ax, d->lo[k], d->hi[k]);
        if ((st = hn_axes_layout(&ax, cr)))
            break;
        hn_axes_draw_frame(&ax, cr);
        for (int i = 0; i < d->n; i++)
            hn_fig_dot(&ax, cr, idx[i], v[i], 0.9, COLOR_BEFORE);
        if (d->start) {
            static const double dash[2] = {3.0, 2.0};
            hn_line_style sl = {HN_COLOR_TEXT, 0.7, dash, 2};
            hn_axes_hline(&ax, cr, d->start[k], &sl, NULL);
        }
        hn_line_style bl = {COLOR_CALIBRATED, 1.5, NULL, 0};
        hn_axes_line(&ax, cr, idx, b, (size_t)d->n, &bl);
    }
    free(idx), free(v), free(b);
    return st;
}

hn_status hn_fig_paths_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_paths(cr, width, height, user_data);
}

/* ---- before/after overlays -------------------------------------------------------- */

hn_status hn_fig_calib_overlay(cairo_t *cr, double width, double height,
                               const hn_fig_calib_overlay_data *d)
{
    if (!d || d->npanel < 1 || d->npanel > HN_FIG_MAX_PANELS || !d->panel)
        return hn_error(HN_ERR_ARG, "overlay figure: needs 1 to %d panels", HN_FIG_MAX_PANELS);
    double y0, y1;
    frame(cr, width, height, d->title ? d->title : "Before and after calibration", d->footer,
          d->synthetic, 1, d->calibrated, &y0, &y1);
    y1 = bottom_note(cr, d->note, width, y1);
    /* the legend in a row of its own */
    const double dash[2] = {4.0, 2.5};
    hn_line_style before = {COLOR_BEFORE, 1.3, NULL, 0}, after = {COLOR_CALIBRATED, 1.6, NULL, 0};
    hn_line_style ref = {HN_COLOR_MEAN, 0.9, dash, 2};
    int rows, cols;
    grid_of(d->npanel, &rows, &cols);
    double pw = (width - 2 * SIDE_MARGIN - (cols - 1) * GAP) / cols;
    double ph = (y1 - y0 - (rows - 1) * GAP) / rows;
    for (int k = 0; k < d->npanel; k++) {
        const hn_fig_calib_panel *p = &d->panel[k];
        if (!p->time_ms || !p->before || p->n < 2 || !p->lo || !p->hi || p->nc < 2)
            return hn_error(HN_ERR_ARG, "overlay figure: panel %d needs curves and a corridor", k);
        double *tc = malloc(p->nc * sizeof *tc);
        if (!tc)
            return hn_error(HN_ERR_NOMEM, "out of memory");
        for (size_t i = 0; i < p->nc; i++)
            tc[i] = (double)i;
        char title[300], ylab[160];
        if (isfinite(p->R_before) && isfinite(p->R_after))
            snprintf(title, sizeof title, "%s · R %.3f → %.3f", p->channel, p->R_before,
                     p->R_after);
        else if (isfinite(p->R_before))
            snprintf(title, sizeof title, "%s · R %.3f", p->channel, p->R_before);
        else
            snprintf(title, sizeof title, "%s", p->channel);
        snprintf(ylab, sizeof ylab, "%s", p->unit ? p->unit : "");
        hn_axes ax;
        hn_axes_init(&ax, SIDE_MARGIN + (k % cols) * (pw + GAP), y0 + (k / cols) * (ph + GAP), pw,
                     ph);
        hn_axes_set_labels(&ax, title, k + cols >= d->npanel ? "time (ms)" : NULL, ylab);
        double t0, t1;
        hn_data_range(p->time_ms, p->n, &t0, &t1);
        hn_axes_fix_x(&ax, t0, t1);
        hn_axes_include_y(&ax, p->lo, p->nc);
        hn_axes_include_y(&ax, p->hi, p->nc);
        hn_axes_include_y(&ax, p->before, p->n);
        if (p->after)
            hn_axes_include_y(&ax, p->after, p->n);
        hn_status st = hn_axes_layout(&ax, cr);
        if (st) {
            free(tc);
            return st;
        }
        hn_axes_draw_frame(&ax, cr);
        hn_axes_band(&ax, cr, tc, p->lo, p->hi, p->nc, HN_COLOR_CORRIDOR_FILL);
        if (p->ref)
            hn_axes_line(&ax, cr, tc, p->ref, p->nc, &ref);
        hn_axes_line(&ax, cr, p->time_ms, p->before, p->n, &before);
        if (p->after)
            hn_axes_line(&ax, cr, p->time_ms, p->after, p->n, &after);
        if (p->window_end_ms > 0 && p->window_end_ms < t1) {
            static const double wd[2] = {3.0, 2.0};
            hn_line_style win = {HN_COLOR_TEXT, 0.6, wd, 2};
            hn_fig_vline(&ax, cr, p->window_end_ms, &win, "T", 0);
        }
        if (k == 0) {
            hn_legend_entry le[4];
            int nle = 0;
            le[nle++] =
                (hn_legend_entry){"corridor", HN_LEGEND_BAND, {HN_COLOR_CORRIDOR_FILL, 0, NULL, 0}};
            if (p->ref)
                le[nle++] = (hn_legend_entry){p->ref_label ? p->ref_label : "reference",
                                              HN_LEGEND_LINE, ref};
            le[nle++] = (hn_legend_entry){d->before_label ? d->before_label : "before",
                                          HN_LEGEND_LINE, before};
            if (p->after)
                le[nle++] = (hn_legend_entry){d->after_label ? d->after_label : "after",
                                              HN_LEGEND_LINE, after};
            const double *xs[3] = {tc, p->time_ms, p->time_ms},
                         *ys[3] = {p->hi, p->before, p->after};
            size_t lens[3] = {p->nc, p->n, p->after ? p->n : 0};
            if (rows * cols > d->npanel) { /* in the grid's first empty cell: over a panel it
                                              hid a corridor's edge and a curve's minimum */
                int e = d->npanel;
                hn_axes cell = ax;
                cell.px = SIDE_MARGIN + (e % cols) * (pw + GAP) + ax.px - ax.box_x;
                cell.py = y0 + (e / cols) * (ph + GAP) + ax.py - ax.box_y;
                hn_legend_draw(&cell, cr, le, nle, HN_CORNER_TOP_LEFT);
            } else {
                hn_legend_draw(&ax, cr, le, nle,
                               hn_legend_best_corner(&ax, cr, le, nle, xs, ys, lens, 3));
            }
        }
        free(tc);
    }
    return HN_OK;
}

hn_status hn_fig_calib_overlay_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_calib_overlay(cr, width, height, user_data);
}

/* ---- the score table ----------------------------------------------------------------- */

hn_status hn_fig_score_table(cairo_t *cr, double width, double height,
                             const hn_fig_score_table_data *d)
{
    if (!d || d->nrow < 1 || d->ncol < 1 || !d->cell)
        return hn_error(HN_ERR_ARG, "score table: needs cells");
    double y0, y1;
    frame(cr, width, height, d->title ? d->title : "ISO/TS 18571 before and after", d->footer, 0, 1,
          d->calibrated, &y0, &y1);
    double x = 3 * SIDE_MARGIN, w = width - 6 * SIDE_MARGIN;
    double h = hn_table_draw(cr, x, y0 + 4.0, w, d->cell, d->nrow, d->ncol, HN_FONT_LABEL);
    if (d->notes)
        hn_text_block(cr, d->notes, (hn_font){HN_FONT_LEGEND, 0}, HN_COLOR_TEXT, x, y0 + h + 14.0,
                      w);
    (void)y1;
    return HN_OK;
}

hn_status hn_fig_score_table_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_score_table(cr, width, height, user_data);
}

/* ---- tornado ------------------------------------------------------------------------- */

/* The parameters by their main value, largest first (insertion sort). */
static void tornado_order(const hn_fig_tornado_data *d, int *order)
{
    int n = d->nparam;
    for (int k = 0; k < n; k++)
        order[k] = k;
    for (int a = 1; a < n; a++)
        for (int b = a; b > 0; b--) {
            double va = d->main[order[b]], vb = d->main[order[b - 1]];
            if (!(isfinite(va) && (!isfinite(vb) || va > vb)))
                break;
            int t = order[b];
            order[b] = order[b - 1];
            order[b - 1] = t;
        }
}

/* The axes right of the names' column (namew wide): the x label, the
 * values' range (Sobol indices kept near [0, 1]), one slot per parameter. */
static hn_status tornado_axes(hn_axes *ax, cairo_t *cr, const hn_fig_tornado_data *d, double width,
                              double namew, double y0, double y1)
{
    int n = d->nparam;
    double x0 = SIDE_MARGIN + namew + 8.0 - 20.0; /* the axes add room for tick labels */
    hn_axes_init(ax, x0, y0, width - x0 - SIDE_MARGIN, y1 - y0);
    ax->y_margin = 0.0;
    char xlab[200];
    if (d->sobol)
        snprintf(xlab, sizeof xlab,
                 "Sobol index (total S<sub>T</sub>: bar; first order "
                 "S<sub>1</sub>: inner bar; whiskers: ± 1 standard error)");
    else
        snprintf(xlab, sizeof xlab,
                 "Morris μ* (%s per full range of the parameter; whisker: σ; colour: sign of μ)",
                 d->unit ? d->unit : "output units");
    hn_axes_set_labels(ax, NULL, xlab, NULL);
    double lo = 0.0, hi = 0.0;
    for (int k = 0; k < n; k++) {
        double v = d->main[k] + (d->main_err && isfinite(d->main_err[k]) ? d->main_err[k] : 0);
        if (isfinite(v))
            hi = fmax(hi, v);
        if (d->inner && isfinite(d->inner[k]) && d->sobol)
            lo = fmin(lo, d->inner[k]);
    }
    if (d->sobol) { /* indices lie in [0, 1]; estimates from few samples may not */
        lo = fmax(lo, -0.2);
        hi = fmin(hi, 1.2);
    }
    if (!(hi > lo))
        hi = lo + 1.0;
    hn_axes_fix_x(ax, lo, hi * 1.05);
    hn_axes_fix_y(ax, 0, n);
    return hn_axes_layout(ax, cr);
}

/* Parameter p's bar in slot k (inner bar for Sobol's S1) and its whiskers. */
static void tornado_bar(const hn_axes *ax, cairo_t *cr, const hn_fig_tornado_data *d, int p, int k,
                        double slot)
{
    double yc = ax->py + (k + 0.5) * slot, bh = fmin(slot * 0.6, 16.0);
    double xa, xb, dummy;
    if (!isfinite(d->main[p]))
        return;
    hn_axes_to_device(ax, 0.0, 0, &xa, &dummy);
    hn_axes_to_device(ax, d->main[p], 0, &xb, &dummy);
    hn_rgb c = COLOR_CALIBRATED;
    if (!d->sobol && d->inner && isfinite(d->inner[p]) && d->inner[p] < 0)
        c = COLOR_NEGATIVE;
    if (d->sobol)
        c = (hn_rgb){0.62, 0.74, 0.90};
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, fmin(xa, xb), yc - bh / 2, fabs(xb - xa), bh);
    cairo_fill(cr);
    if (d->sobol && d->inner && isfinite(d->inner[p])) {
        double xi;
        hn_axes_to_device(ax, d->inner[p], 0, &xi, &dummy);
        cairo_set_source_rgb(cr, COLOR_CALIBRATED.r, COLOR_CALIBRATED.g, COLOR_CALIBRATED.b);
        cairo_rectangle(cr, fmin(xa, xi), yc - bh / 4, fabs(xi - xa), bh / 2);
        cairo_fill(cr);
    }
    const double *errs[2] = {d->main_err, d->sobol ? d->inner_err : NULL};
    const double *vals[2] = {d->main, d->inner};
    for (int e = 0; e < 2; e++) {
        if (!errs[e] || !vals[e] || !isfinite(errs[e][p]) || !isfinite(vals[e][p]))
            continue;
        double xl, xr;
        hn_axes_to_device(ax, d->sobol ? vals[e][p] - errs[e][p] : vals[e][p], 0, &xl, &dummy);
        hn_axes_to_device(ax, vals[e][p] + errs[e][p], 0, &xr, &dummy);
        cairo_set_source_rgb(cr, HN_COLOR_TEXT.r, HN_COLOR_TEXT.g, HN_COLOR_TEXT.b);
        cairo_set_line_width(cr, 0.8);
        double yy = yc + (e ? bh / 4 + 1 : 0);
        cairo_move_to(cr, xl, yy);
        cairo_line_to(cr, xr, yy);
        cairo_move_to(cr, xr, yy - 2.5);
        cairo_line_to(cr, xr, yy + 2.5);
        cairo_stroke(cr);
    }
}

static void tornado_legend(const hn_axes *ax, cairo_t *cr, int sobol)
{
    if (!sobol) {
        hn_legend_entry le[2] = {
            {"μ > 0: the output rises with the parameter",
             HN_LEGEND_BOX,
             {COLOR_CALIBRATED, 0, NULL, 0}},
            {"μ < 0: it falls", HN_LEGEND_BOX, {COLOR_NEGATIVE, 0, NULL, 0}},
        };
        hn_legend_draw(ax, cr, le, 2, HN_CORNER_BOTTOM_RIGHT);
    } else {
        hn_legend_entry le[2] = {
            {"total S<sub>T</sub>", HN_LEGEND_BOX, {{0.62, 0.74, 0.90}, 0, NULL, 0}},
            {"first order S<sub>1</sub>", HN_LEGEND_BOX, {COLOR_CALIBRATED, 0, NULL, 0}},
        };
        hn_legend_draw(ax, cr, le, 2, HN_CORNER_BOTTOM_RIGHT);
    }
}

hn_status hn_fig_tornado(cairo_t *cr, double width, double height, const hn_fig_tornado_data *d)
{
    if (!d || d->nparam < 1 || d->nparam > 64 || !d->name || !d->main)
        return hn_error(HN_ERR_ARG, "tornado figure: needs 1 to 64 parameters");
    double y0, y1;
    char title[400];
    snprintf(title, sizeof title, "%s%s%s", d->title ? d->title : "Sensitivity",
             d->subtitle ? " · " : "", d->subtitle ? d->subtitle : "");
    frame(cr, width, height, title, d->footer, d->synthetic, d->estimated, 0, &y0, &y1);
    int n = d->nparam, *order = malloc((size_t)n * sizeof *order);
    if (!order)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    tornado_order(d, order);
    /* the names in a column left of the bars */
    hn_font f = {HN_FONT_TICK, 0};
    double namew = 0;
    char esc[64][160];
    for (int k = 0; k < n; k++) {
        hn_fig_escape(d->name[order[k]], esc[k], sizeof esc[k], 52);
        double tw, th;
        hn_text_size(cr, esc[k], f, &tw, &th);
        namew = fmax(namew, tw);
    }
    hn_axes ax;
    hn_status st = tornado_axes(&ax, cr, d, width, namew, y0, y1);
    if (st) {
        free(order);
        return st;
    }
    hn_axes_draw_frame(&ax, cr);
    /* the y axis is only the bars' slots: its tick labels give way to the names */
    cairo_save(cr);
    cairo_set_source_rgb(cr, HN_COLOR_BACKGROUND.r, HN_COLOR_BACKGROUND.g, HN_COLOR_BACKGROUND.b);
    cairo_rectangle(cr, 0, ax.py - 8.0, ax.px - 0.5, ax.ph + 16.0);
    cairo_fill(cr);
    cairo_restore(cr);
    double slot = ax.ph / n;
    for (int k = 0; k < n; k++)
        hn_text_draw(cr, esc[k], f, HN_COLOR_TEXT, ax.px - 4.0, ax.py + (k + 0.5) * slot,
                     HN_ANCHOR_RIGHT, 0.0);
    cairo_save(cr); /* bars and whiskers inside the plot */
    cairo_rectangle(cr, ax.px, ax.py, ax.pw, ax.ph);
    cairo_clip(cr);
    for (int k = 0; k < n; k++)
        tornado_bar(&ax, cr, d, order[k], k, slot);
    cairo_restore(cr);
    tornado_legend(&ax, cr, d->sobol);
    free(order);
    return HN_OK;
}

hn_status hn_fig_tornado_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_tornado(cr, width, height, user_data);
}
