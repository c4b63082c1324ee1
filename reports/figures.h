/*
 * figures.h - the report's figures. Each is drawn once onto a cairo_t of
 * width × height pt by a function that does not know the output format
 * (surface.h decides PDF page or PNG). Inputs are plain arrays and strings;
 * text fields are Pango markup. Each figure also has an hn_figure_fn form
 * (..._fn) taking its data struct as user_data.
 */
#ifndef HN_FIGURES_H
#define HN_FIGURES_H

#include "plot.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A corridor plot beside its error graph (paper Figs. 10-15). */
typedef struct hn_fig_corridor_data {
    const double *time_ms;      /* n sample times, ms */
    const double *lo, *hi;      /* corridor limits lo(t), hi(t); NaN: no corridor there */
    const double *mean;         /* corridor mean μ(t) = (lo + hi)/2, or NULL (not drawn) */
    const double *model;        /* the model's response m(t); NaN: not drawn */
    const double *error;        /* e(t) = m − clamp(m, lo, hi) (SPEC §9), or NULL */
    size_t n;                   /* samples (>= 2) */
    const char *channel;        /* e.g. "Head angle rel. T1" */
    const char *unit;           /* e.g. "°", "mm" */
    const char *case_label;     /* e.g. "case 3", or NULL */
    const char *corridor_label; /* legend text for the band, or NULL for "corridor" */
    const char *footer;         /* the page's footer line, or NULL */
    int synthetic;              /* 1: draw the "SYNTHETIC DATA" marker */
    hn_axes *axes_out;          /* if not NULL, receives the two panels as drawn:
                                   [0] corridor, [1] error (for tests, overlays) */
} hn_fig_corridor_data;

hn_status hn_fig_corridor(cairo_t *cr, double width, double height,
                          const hn_fig_corridor_data *d);
hn_status hn_fig_corridor_fn(cairo_t *cr, double width, double height, void *user_data);

/* Grouped bars, e.g. ε_T and ε_R per case with the best case marked
 * (paper Fig. 17), or maximum absolute errors per case (Fig. 16). */
typedef struct hn_fig_bars_data {
    const char *title;                /* figure title */
    const char *y_label;              /* with its unit, e.g. "error (mm, deg)" */
    int ngroups, nseries;             /* groups (cases) × series (metrics) */
    const char *const *group_label;   /* ngroups labels, e.g. "case 1" */
    const char *const *series_label;  /* nseries legend labels, e.g. "ε<sub>T</sub>" */
    const double *value;              /* value[g * nseries + s]; non-finite: no bar */
    int best_group;                   /* marked "best", or -1 */
    const char *footer;               /* footer line, or NULL */
    int synthetic;                    /* 1: draw the "SYNTHETIC DATA" marker */
    hn_axes *axes_out;                /* if not NULL, receives the panel as drawn */
} hn_fig_bars_data;

hn_status hn_fig_bars(cairo_t *cr, double width, double height, const hn_fig_bars_data *d);
hn_status hn_fig_bars_fn(cairo_t *cr, double width, double height, void *user_data);

#ifdef __cplusplus
}
#endif

#endif /* HN_FIGURES_H */
