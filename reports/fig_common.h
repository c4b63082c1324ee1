/*
 * fig_common.h - small pieces the report's figures share (internal to
 * reports/): the page frame with the markers (docs/model.md §11) for synthetic data and
 * estimated (E-tagged) parameters, vertical marker lines, markup escaping.
 */
#ifndef HN_FIG_COMMON_H
#define HN_FIG_COMMON_H

#include "plot.h"

#include <stddef.h>

/* The colour of the "ESTIMATED" note (amber, distinct from the red synthetic marker). */
extern const hn_rgb HN_COLOR_ESTIMATE;
/* Light fills of the ISO/TS 18571 grade bands: poor, fair, good, excellent. */
extern const hn_rgb HN_COLOR_GRADE[4];

/* The note on pages that show the model's results: its parameters include
 * E-tagged literature estimates (docs/model.md: estimates are
 * documented as such wherever a report shows them). */
extern const char HN_NOTE_MODEL_ESTIMATES[];

/* How many of the model file's numbers are tagged E (estimates). */
int hn_fig_estimate_count(const hn_model *m);
/* How many are tagged C (calibrated, docs/model.md §16). */
int hn_fig_calibrated_count(const hn_model *m);

/* The report of a model with C-tagged (calibrated) numbers sets this note
 * (NULL clears it): every page that carries the ESTIMATED note then also
 * says "CALIBRATED (C): <note>". Set and cleared by hn_report_write around
 * its drawing (one report at a time). */
void hn_fig_set_calibration_note(const char *note);

/* hn_figure_frame, and if estimate_note is not NULL a line under the title
 * that says the page shows estimated values (it always contains the word
 * "estimate"): "ESTIMATED (E): <note>". */
void hn_fig_frame(cairo_t *cr, double w, double h, const char *title, const char *footer,
                  int synthetic, const char *estimate_note, double *y0, double *y1);

/* A vertical line at data x across the plot, with an optional label
 * (markup) right of its top, inside the plot area; row > 0 moves the label
 * down by that many text lines (to keep neighbours' labels apart), row < 0
 * puts it at the bottom (-1), or that many lines up from it (clear of a
 * legend at the top). */
void hn_fig_vline(const hn_axes *ax, cairo_t *cr, double x, const hn_line_style *style,
                  const char *label, int row);

/* Escape &, <, > for Pango markup into out (truncated to len, ending in
 * "…" if max_chars > 0 and the text is longer than max_chars characters). */
void hn_fig_escape(const char *text, char *out, size_t len, int max_chars);

/* A filled dot of radius r pt at data (x, y). */
void hn_fig_dot(const hn_axes *ax, cairo_t *cr, double x, double y, double r, hn_rgb c);

/* The axes of a panel of curves over time: labels, x fixed to [t0, t1], y
 * spanning 0, the nv curves of n samples (NULL: absent; y spans 1 if all
 * are) and the nref horizontal reference values; laid out and framed, with
 * a line at 0 and the references dashed (the first long, the next short)
 * and labelled. *any: whether a curve was given. Curves are left to the caller. */
hn_status hn_fig_time_axes(hn_axes *ax, cairo_t *cr, const char *title, const char *y_label,
                           double t0, double t1, const double *const *v, int nv, size_t n,
                           const double *ref, const char *const *ref_label, int nref, int *any);
/* "not available" in the middle of the plot area (a panel without data). */
void hn_fig_not_available(const hn_axes *ax, cairo_t *cr);

#endif /* HN_FIG_COMMON_H */
