/* fig_common.c - page frame with markers, marker lines, escaping (fig_common.h). */
#include "fig_common.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const hn_rgb HN_COLOR_ESTIMATE = {0.72, 0.42, 0.00};
const hn_rgb HN_COLOR_GRADE[4] = {
    {0.98, 0.85, 0.85}, /* poor      < 0.58 */
    {0.99, 0.92, 0.80}, /* fair      0.58 .. 0.80 */
    {0.95, 0.97, 0.80}, /* good      0.80 .. 0.94 */
    {0.84, 0.94, 0.84}, /* excellent >= 0.94 */
};

const char HN_NOTE_MODEL_ESTIMATES[] =
    "the model's response depends on parameters that are literature estimates (E-tagged: "
    "damping levels, stiffness curve, ranges of motion and more; the model file tags every "
    "parameter, and the validation report's title page lists them).";

int hn_fig_estimate_count(const hn_model *m) { return hn_model_param_tag_count(m, 'E'); }
int hn_fig_calibrated_count(const hn_model *m) { return hn_model_param_tag_count(m, 'C'); }

static const char *calibration_note; /* hn_fig_set_calibration_note */
static const hn_rgb COLOR_CALIBRATED_NOTE = {0.10, 0.35, 0.70};

void hn_fig_set_calibration_note(const char *note) { calibration_note = note; }

#define NOTE_MARGIN 8.0

void hn_fig_frame(cairo_t *cr, double w, double h, const char *title, const char *footer,
                  int synthetic, const char *estimate_note, double *y0, double *y1)
{
    hn_figure_frame(cr, w, h, title, footer, synthetic, y0, y1);
    if (estimate_note) {
        char text[600];
        snprintf(text, sizeof text, "<b>ESTIMATED (E):</b> %s", estimate_note);
        const hn_font f = {HN_FONT_LEGEND, 0};
        double bh =
            hn_text_block(cr, text, f, HN_COLOR_ESTIMATE, NOTE_MARGIN, *y0, w - 2 * NOTE_MARGIN);
        *y0 += bh + 4.0;
        if (calibration_note) { /* the model's calibrated values, on the same pages */
            snprintf(text, sizeof text, "<b>CALIBRATED (C):</b> %s", calibration_note);
            *y0 += hn_text_block(cr, text, f, COLOR_CALIBRATED_NOTE, NOTE_MARGIN, *y0,
                                 w - 2 * NOTE_MARGIN) +
                   4.0;
        }
    }
}

void hn_fig_vline(const hn_axes *ax, cairo_t *cr, double x, const hn_line_style *style,
                  const char *label, int row)
{
    if (!(x >= ax->x_lo && x <= ax->x_hi))
        return;
    double dx, dy;
    hn_axes_to_device(ax, x, ax->y_lo, &dx, &dy);
    cairo_save(cr);
    cairo_set_source_rgb(cr, style->color.r, style->color.g, style->color.b);
    cairo_set_line_width(cr, style->width);
    if (style->dash)
        cairo_set_dash(cr, style->dash, style->ndash, 0.0);
    cairo_move_to(cr, dx, ax->py);
    cairo_line_to(cr, dx, ax->py + ax->ph);
    cairo_stroke(cr);
    cairo_restore(cr);
    if (label) {
        const hn_font f = {HN_FONT_TICK, 0};
        double tw, th;
        hn_text_size(cr, label, f, &tw, &th);
        /* just right of the line (left of it near the right edge), rows
         * stacked down from the top, or (row < 0) up from the bottom */
        int left = dx + 2.0 + tw > ax->px + ax->pw, bottom = row < 0;
        double y = bottom ? ax->py + ax->ph - 2.0 - (-row - 1) * (th + 1.0)
                          : ax->py + 2.0 + row * (th + 1.0);
        hn_anchor a = bottom ? (left ? HN_ANCHOR_BOTTOM_RIGHT : HN_ANCHOR_BOTTOM_LEFT)
                             : (left ? HN_ANCHOR_TOP_RIGHT : HN_ANCHOR_TOP_LEFT);
        hn_text_draw(cr, label, f, style->color, left ? dx - 2.0 : dx + 2.0, y, a, 0.0);
    }
}

void hn_fig_escape(const char *text, char *out, size_t len, int max_chars)
{
    size_t o = 0;
    int chars = 0;
    if (!len)
        return;
    for (const char *p = text ? text : ""; *p; p++) {
        const char *rep = NULL;
        char one[2] = {*p, 0};
        if ((*p & 0xC0) != 0x80) { /* the first byte of a character */
            if (max_chars > 0 && chars == max_chars) {
                rep = "…";
                if (o + strlen(rep) < len)
                    memcpy(out + o, rep, strlen(rep)), o += strlen(rep);
                break;
            }
            chars++;
        }
        rep = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : one;
        size_t k = strlen(rep);
        if (o + k >= len)
            break;
        memcpy(out + o, rep, k);
        o += k;
    }
    out[o] = '\0';
}

void hn_fig_dot(const hn_axes *ax, cairo_t *cr, double x, double y, double r, hn_rgb c)
{
    double dx, dy;
    hn_axes_to_device(ax, x, y, &dx, &dy);
    cairo_save(cr);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_arc(cr, dx, dy, r, 0, 2 * HN_PI);
    cairo_fill(cr);
    cairo_restore(cr);
}

hn_status hn_fig_time_axes(hn_axes *ax, cairo_t *cr, const char *title, const char *y_label,
                           double t0, double t1, const double *const *v, int nv, size_t n,
                           const double *ref, const char *const *ref_label, int nref, int *any)
{
    hn_axes_set_labels(ax, title, "time (ms)", y_label);
    hn_axes_fix_x(ax, t0, t1);
    const double zero = 0.0;
    hn_axes_include_y(ax, &zero, 1);
    *any = 0;
    for (int k = 0; k < nv; k++)
        if (v[k])
            hn_axes_include_y(ax, v[k], n), *any = 1;
    for (int k = 0; k < nref; k++)
        hn_axes_include_y(ax, &ref[k], 1);
    if (!*any) {
        const double one = 1.0;
        hn_axes_include_y(ax, &one, 1);
    }
    hn_status st = hn_axes_layout(ax, cr);
    if (st)
        return st;
    hn_axes_draw_frame(ax, cr);
    hn_line_style zl = {HN_COLOR_TEXT, 0.5, NULL, 0};
    hn_axes_hline(ax, cr, 0.0, &zl, NULL);
    static const double dash[2][2] = {{5.0, 2.5}, {2.0, 2.0}};
    for (int k = 0; k < nref; k++) {
        hn_line_style rl = {HN_COLOR_THRESHOLD, 0.9, dash[k % 2], 2};
        hn_axes_hline(ax, cr, ref[k], &rl, ref_label[k]);
    }
    return HN_OK;
}

void hn_fig_not_available(const hn_axes *ax, cairo_t *cr)
{
    hn_text_draw(cr, "not available", (hn_font){HN_FONT_LABEL, 0}, HN_COLOR_TEXT,
                 ax->px + ax->pw / 2, ax->py + ax->ph / 2, HN_ANCHOR_CENTER, 0.0);
}
