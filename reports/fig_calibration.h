/*
 * fig_calibration.h - figures of calibration and sensitivity studies: the
 * objective's convergence, the parameters' paths, before/after corridor
 * overlays, a before/after ISO/TS 18571 table beside published numbers,
 * and tornado charts of sensitivity indices. Like every figure (figures.h)
 * each draws onto a cairo_t and does not know the output format; each has
 * an hn_figure_fn form (..._fn) taking its data struct. Every page marks
 * estimated (E) and calibrated (C) values.
 */
#ifndef HN_FIG_CALIBRATION_H
#define HN_FIG_CALIBRATION_H

#include "reports/plot.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_FIG_MAX_PANELS 16

/* The line under the title of pages that show calibrated values (always
 * contains the word "CALIBRATED"). */
extern const char HN_NOTE_CALIBRATED[];

/* The objective per evaluation (dots; failed runs as crosses at the top),
 * the best so far (a line), the boundary between stages. */
typedef struct hn_fig_convergence_data {
    int n;                       /* evaluations */
    const double *J;             /* n objectives */
    const double *best;          /* n best-so-far values */
    const int *ok;               /* n flags: 0 failed run (or NULL: all ran) */
    int stage2_start;            /* first evaluation (1-based) of stage 2, or 0 */
    const char *title;           /* e.g. "Calibration: objective" */
    const char *objective_label; /* y axis, e.g. "J = 1 − weighted mean ISO R + peak penalty" */
    const char *note;            /* a line of text under the plot (markup), or NULL */
    const char *footer;
    int estimated; /* the ESTIMATED (E) note */
} hn_fig_convergence_data;
hn_status hn_fig_convergence(cairo_t *cr, double width, double height,
                             const hn_fig_convergence_data *d);
hn_status hn_fig_convergence_fn(cairo_t *cr, double width, double height, void *user_data);

/* One small panel per parameter: its value at every evaluation (dots), the
 * best so far (a line), its start (dashed) and its bounds (the y range). */
typedef struct hn_fig_paths_data {
    int n;                   /* evaluations */
    int nparam;              /* <= HN_FIG_MAX_PANELS */
    const double *x;         /* x[i * nparam + k] */
    const int *best_index;   /* n: the best evaluation so far (0-based) after each */
    const char *const *name; /* nparam parameter paths */
    const double *lo, *hi, *start;
    const char *title;
    const char *footer;
} hn_fig_paths_data;
hn_status hn_fig_paths(cairo_t *cr, double width, double height, const hn_fig_paths_data *d);
hn_status hn_fig_paths_fn(cairo_t *cr, double width, double height, void *user_data);

/* One panel per channel: corridor band, its reference (the set's mean
 * curve or the corridor mean, dashed), the model before (grey) and after
 * (the model's colour), the corridor window's end; each panel's title has
 * R before → after. */
typedef struct hn_fig_calib_panel {
    const char *channel; /* markup label, e.g. "Head angle rel. T1" */
    const char *unit;
    size_t n;                     /* samples of the curves */
    const double *time_ms;        /* n */
    const double *before, *after; /* n each (after may be NULL) */
    size_t nc;                    /* corridor samples (1 ms from 0) */
    const double *lo, *hi, *ref;  /* nc each; ref may be NULL */
    const char *ref_label;        /* e.g. "Humm average", "corridor mean" */
    double R_before, R_after;     /* ISO R (NaN: not shown) */
    double window_end_ms;
} hn_fig_calib_panel;
typedef struct hn_fig_calib_overlay_data {
    const char *title;
    const char *before_label, *after_label; /* legend, e.g. "female35 (E)" */
    int npanel;
    const hn_fig_calib_panel *panel;
    const char *note; /* under the title (markup), or NULL */
    const char *footer;
    int synthetic;
    int calibrated; /* the CALIBRATED (C) note */
} hn_fig_calib_overlay_data;
hn_status hn_fig_calib_overlay(cairo_t *cr, double width, double height,
                               const hn_fig_calib_overlay_data *d);
hn_status hn_fig_calib_overlay_fn(cairo_t *cr, double width, double height, void *user_data);

/* A table of ISO R per channel: rows of cells (markup), the header first,
 * with a paragraph of notes (sources, what was fitted and what held out). */
#define HN_FIG_TABLE_MAX_ROWS 40
#define HN_FIG_TABLE_MAX_COLS 8
typedef struct hn_fig_score_table_data {
    const char *title;
    int nrow, ncol;          /* including the header row */
    const char *const *cell; /* cell[r * ncol + c] */
    const char *notes;       /* markup paragraph under the table, or NULL */
    const char *footer;
    int calibrated;
} hn_fig_score_table_data;
hn_status hn_fig_score_table(cairo_t *cr, double width, double height,
                             const hn_fig_score_table_data *d);
hn_status hn_fig_score_table_fn(cairo_t *cr, double width, double height, void *user_data);

/* A tornado chart: one horizontal bar per parameter, the largest on top.
 * Morris: bar = mu*, whisker = sigma, colour by the sign of mu. Sobol: bar
 * = total index S_T, inner bar = first order S_1, whiskers = their
 * standard errors. */
typedef struct hn_fig_tornado_data {
    const char *title;    /* e.g. "Sensitivity of peak head angle rel. T1" */
    const char *subtitle; /* method and sample, e.g. "Morris, r = 10 trajectories" */
    int sobol;            /* 0 Morris, 1 Sobol */
    int nparam;
    const char *const *name;
    const double *main, *main_err;   /* mu* (sigma) or S_T (se) */
    const double *inner, *inner_err; /* Sobol: S_1 (se); Morris: mu (signs), err NULL */
    const char *unit;                /* Morris: the output's unit per full range */
    const char *footer;
    int estimated;
    int synthetic; /* the "SYNTHETIC DATA" marker: the load case, its input or corridors are */
} hn_fig_tornado_data;
hn_status hn_fig_tornado(cairo_t *cr, double width, double height, const hn_fig_tornado_data *d);
hn_status hn_fig_tornado_fn(cairo_t *cr, double width, double height, void *user_data);

#ifdef __cplusplus
}
#endif

#endif /* HN_FIG_CALIBRATION_H */
