/* fig_corridor.c - a corridor plot beside its error graph (paper Figs. 10-15). */
#include "fig_common.h"
#include "figures.h"
#include "base/base.h"

#include <stdio.h>

#define PANEL_GAP 18.0 /* pt between the two panels */
#define SIDE_MARGIN 8.0

/* The two panels side by side, laid out and framed: the corridor (the main
 * content: more width) and the error graph, time exactly the samples'
 * span (its end into *t1). */
static hn_status corridor_axes(hn_axes ax[2], cairo_t *cr, const hn_fig_corridor_data *d,
                               double width, double y0, double y1, double *t1)
{
    const char *unit = d->unit ? d->unit : "";
    const char *channel = d->channel ? d->channel : "response";
    char y_label[256], e_label[256];
    snprintf(y_label, sizeof y_label, "%s (%s)", channel, unit);
    snprintf(e_label, sizeof e_label, "error e(t) (%s)", unit);
    double inner = width - 2 * SIDE_MARGIN - PANEL_GAP;
    double left_w = inner * 0.58, right_w = inner - left_w;
    hn_axes_init(&ax[0], SIDE_MARGIN, y0, left_w, y1 - y0);
    hn_axes_init(&ax[1], SIDE_MARGIN + left_w + PANEL_GAP, y0, right_w, y1 - y0);
    hn_axes_set_labels(&ax[0], "Corridor and model", "time (ms)", y_label);
    hn_axes_set_labels(&ax[1], "Error graph", "time (ms)", e_label);
    double t0;
    if (hn_data_range(d->time_ms, d->n, &t0, t1) < 2 || !(*t1 > t0))
        return hn_error(HN_ERR_ARG, "corridor figure: the time samples span no interval");
    for (int k = 0; k < 2; k++)
        hn_axes_fix_x(&ax[k], t0, *t1);
    hn_axes_include_y(&ax[0], d->lo, d->n);
    hn_axes_include_y(&ax[0], d->hi, d->n);
    hn_axes_include_y(&ax[0], d->model, d->n);
    if (d->mean)
        hn_axes_include_y(&ax[0], d->mean, d->n);
    const double zero = 0.0;
    hn_axes_include_y(&ax[1], &zero, 1); /* the zero line is always shown */
    if (d->error)
        hn_axes_include_y(&ax[1], d->error, d->n);
    for (int k = 0; k < 2; k++) {
        HN_TRY(hn_axes_layout(&ax[k], cr));
        hn_axes_draw_frame(&ax[k], cr);
    }
    return HN_OK;
}

/* The corridor panel: band, its limits, mean, model on top, the legend. */
static void corridor_panel(const hn_axes *ax, cairo_t *cr, const hn_fig_corridor_data *d)
{
    const double dash_mean[2] = {4.0, 2.5};
    hn_line_style edge = {HN_COLOR_CORRIDOR_EDGE, 0.6, NULL, 0};
    hn_line_style mean = {HN_COLOR_MEAN, 0.9, dash_mean, 2};
    hn_line_style model = {HN_COLOR_MODEL, 1.6, NULL, 0};
    hn_axes_band(ax, cr, d->time_ms, d->lo, d->hi, d->n, HN_COLOR_CORRIDOR_FILL);
    hn_axes_line(ax, cr, d->time_ms, d->lo, d->n, &edge);
    hn_axes_line(ax, cr, d->time_ms, d->hi, d->n, &edge);
    if (d->mean)
        hn_axes_line(ax, cr, d->time_ms, d->mean, d->n, &mean);
    hn_axes_line(ax, cr, d->time_ms, d->model, d->n, &model);
    hn_legend_entry le[3];
    int nle = 0;
    le[nle++] = (hn_legend_entry){d->corridor_label ? d->corridor_label : "corridor",
                                  HN_LEGEND_BAND,
                                  {HN_COLOR_CORRIDOR_FILL, 0, NULL, 0}};
    le[nle++] = (hn_legend_entry){"model", HN_LEGEND_LINE, model};
    if (d->mean)
        le[nle++] = (hn_legend_entry){d->mean_label ? d->mean_label : "corridor mean μ",
                                      HN_LEGEND_LINE, mean};
    const double *xs[4] = {d->time_ms, d->time_ms, d->time_ms, d->time_ms};
    const double *ys[4] = {d->lo, d->hi, d->model, d->mean};
    size_t lens[4] = {d->n, d->n, d->n, d->mean ? d->n : 0};
    hn_legend_draw(ax, cr, le, nle, hn_legend_best_corner(ax, cr, le, nle, xs, ys, lens, 4));
}

/* The error panel: zero line, e(t) and its legend. */
static void error_panel(const hn_axes *ax, cairo_t *cr, const hn_fig_corridor_data *d)
{
    hn_line_style zline = {HN_COLOR_TEXT, 0.6, NULL, 0};
    hn_line_style err = {HN_COLOR_ERROR, 1.4, NULL, 0};
    hn_axes_hline(ax, cr, 0.0, &zline, NULL);
    if (!d->error)
        return;
    hn_axes_line(ax, cr, d->time_ms, d->error, d->n, &err);
    hn_legend_entry ee[1] = {{"e(t) = m − clamp(m, lo, hi)", HN_LEGEND_LINE, err}};
    const double *exs[1] = {d->time_ms}, *eys[1] = {d->error};
    size_t elen[1] = {d->n};
    hn_legend_draw(ax, cr, ee, 1, hn_legend_best_corner(ax, cr, ee, 1, exs, eys, elen, 1));
}

hn_status hn_fig_corridor(cairo_t *cr, double width, double height, const hn_fig_corridor_data *d)
{
    if (!d || !d->time_ms || !d->lo || !d->hi || !d->model || d->n < 2)
        return hn_error(HN_ERR_ARG, "corridor figure: needs time, lo, hi and model arrays "
                                    "of at least 2 samples");
    const char *channel = d->channel ? d->channel : "response";
    char title[512];
    if (d->case_label && *d->case_label)
        snprintf(title, sizeof title, "%s · %s", channel, d->case_label);
    else
        snprintf(title, sizeof title, "%s", channel);
    double y0, y1, t1;
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic,
                 d->estimated ? HN_NOTE_MODEL_ESTIMATES : NULL, &y0, &y1);
    hn_axes ax[2];
    HN_TRY(corridor_axes(ax, cr, d, width, y0, y1, &t1));
    corridor_panel(&ax[0], cr, d);
    /* the corridor window: scores cover [0, T]; the model's response goes on */
    if (d->window_end_ms > 0 && d->window_end_ms < t1) {
        static const double dash_window[2] = {3.0, 2.0};
        hn_line_style win = {HN_COLOR_TEXT, 0.7, dash_window, 2};
        char lab[96];
        snprintf(lab, sizeof lab, "corridor window ends (T = %.0f ms)", d->window_end_ms);
        for (int k = 0; k < 2; k++)
            hn_fig_vline(&ax[k], cr, d->window_end_ms, &win, k == 0 ? lab : "T",
                         -1); /* at the bottom: the legend, top right, hid it */
    }
    error_panel(&ax[1], cr, d);
    if (d->axes_out) {
        d->axes_out[0] = ax[0];
        d->axes_out[1] = ax[1];
    }
    return HN_OK;
}

hn_status hn_fig_corridor_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_corridor(cr, width, height, user_data);
}
