/*
 * seat_report.c - the seat test's pages (seat_report.h): side view, time
 * histories, the criteria table against the limits, published values.
 */
#include "reports/seat_report.h"

#include "model/injury.h"
#include "reports/document.h"
#include "reports/fig_common.h"
#include "reports/figures.h"
#include "reports/plot.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIDE_MARGIN 8.0
#define G0 9.80665

static const char NOTE[] =
    "the seat's, the pulse's and the seated bodies' numbers are estimates or reconstructions "
    "(E, see their files); the Euro NCAP limits were set for BioRID II, a 50th-percentile male "
    "dummy (175 cm, 78 kg), and are not known to hold for a neck of another size";

static hn_rgb model_color(int k) { return HN_COLOR_SERIES[k % HN_SERIES_COLORS]; }

/* ---- the side view ---- */

typedef struct view {
    double x0, z0, scale, px, py; /* data (x0, z0) at device (px, py); pt per m */
} view;

static void to_dev(const view *v, double x, double z, double *dx, double *dy)
{
    *dx = v->px + (x - v->x0) * v->scale;
    *dy = v->py - (z - v->z0) * v->scale;
}

static void seg(cairo_t *cr, const view *v, double x0, double z0, double x1, double z1)
{
    double a, b, c, d;
    to_dev(v, x0, z0, &a, &b);
    to_dev(v, x1, z1, &c, &d);
    cairo_move_to(cr, a, b);
    cairo_line_to(cr, c, d);
    cairo_stroke(cr);
}

/* (dx, dz) turned by pitch phi (flexion +: x toward -z). */
static void turn(double phi, double dx, double dz, double *ox, double *oz)
{
    *ox = dx * cos(phi) + dz * sin(phi);
    *oz = -dx * sin(phi) + dz * cos(phi);
}

/* The seat at one snapshot: cushion, seatback (turned on its recliner), and
 * the head restraint drawn schematically above the seatback's top. */
static void draw_seat(cairo_t *cr, const view *v, const hn_seat_report_seat *s, const double sb[3])
{
    double bz = s->bight_height_m, ca = s->cushion_angle_rad, r = s->recline_rad;
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    cairo_set_line_width(cr, 2.0);
    seg(cr, v, 0, bz, s->cushion_length_m * cos(ca), bz + s->cushion_length_m * sin(ca));
    double rx = s->recliner_x_m, rz = bz + s->recliner_z_m; /* the axis at design */
    double pts[3][2] = {
        {0, bz},
        {-s->back_length_m * sin(r), bz + s->back_length_m * cos(r)},
        {-(s->back_length_m + 0.22) * sin(r), bz + (s->back_length_m + 0.22) * cos(r)}};
    double q[3][2];
    for (int k = 0; k < 3; k++) {
        turn(sb[2], pts[k][0] - rx, pts[k][1] - rz, &q[k][0], &q[k][1]);
        q[k][0] += sb[0], q[k][1] += sb[1];
    }
    seg(cr, v, q[0][0], q[0][1], q[1][0], q[1][1]);
    if (!s->head_restraint) /* none in the run: none drawn (the head passed through one) */
        return;
    cairo_set_line_width(cr, 5.0);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    seg(cr, v, q[1][0] + 0.03, q[1][1] + 0.04, q[2][0] + 0.03, q[2][1]);
}

static void draw_body(cairo_t *cr, const view *v, const hn_seat_report_snap *p, hn_rgb c)
{
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 1.6);
    seg(cr, v, p->hpoint[0], p->hpoint[1], p->t1[0], p->t1[1]);
    seg(cr, v, p->hpoint[0], p->hpoint[1], p->hpoint[0] + 0.42, p->hpoint[1] + 0.03);
    seg(cr, v, p->t1[0], p->t1[1], p->head[0], p->head[1]);
    double hx, hy;
    to_dev(v, p->head[0], p->head[1], &hx, &hy);
    cairo_new_path(cr);
    cairo_arc(cr, hx, hy, 0.09 * v->scale, 0, 2 * M_PI);
    if (p->in_contact) { /* translucent: two heads on the restraint both show */
        cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.4);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
    }
    cairo_stroke(cr);
    double fx, fz; /* the face: the head's x axis */
    turn(p->head[2], 0.09, 0.0, &fx, &fz);
    seg(cr, v, p->head[0], p->head[1], p->head[0] + fx, p->head[1] + fz);
}

typedef struct side_data {
    const hn_seat_report *r;
    char title[512];
} side_data;

static hn_status side_fn(cairo_t *cr, double width, double height, void *user)
{
    const side_data *d = user;
    const hn_seat_report *r = d->r;
    double y0, y1;
    hn_fig_frame(cr, width, height, d->title, r->run_text, r->synthetic, NOTE, &y0, &y1);
    int ns = r->model[0].nsnap;
    for (int k = 1; k < r->nmodel; k++)
        ns = r->model[k].nsnap < ns ? r->model[k].nsnap : ns;
    if (ns < 1)
        return hn_error(HN_ERR_ARG, "seat report: no snapshots");
    /* the caption's height first, so that it, the legend and the panels
     * fit above the footer (its last line ran into the footer's rule) */
    const char *caption =
        r->seat.head_restraint
            ? "Side view in the sled's frame (x forward, z up): pelvis to T1, T1 to the head's "
              "CG, the head (a circle of 90 mm radius, filled while the run has it touching "
              "the restraint, its x axis drawn); the seat's cushion and seatback lines as "
              "turned on the recliner; the head restraint drawn schematically above the "
              "seatback's top, placed by neither the backset nor the height (the run's are in "
              "the summary and criteria.json): where the drawing shows the head on or in it, "
              "the filled circle, not the drawing, says whether they touch."
            : "Side view in the sled's frame (x forward, z up): pelvis to T1, T1 to the head's "
              "CG, the head (a circle of 90 mm radius, its x axis drawn); the seat's cushion "
              "and seatback lines as turned on the recliner; no head restraint in these runs.";
    cairo_push_group(cr);
    double caption_h = hn_text_block(cr, caption, (hn_font){HN_FONT_FOOTER, 0}, HN_COLOR_TEXT,
                                     SIDE_MARGIN, 0.0, width - 2 * SIDE_MARGIN);
    cairo_pattern_destroy(cairo_pop_group(cr));
    double caption_y = y1 - caption_h - 4.0, ly = caption_y - 16.0;
    int ncol = ns > 3 ? 3 : ns, nrow = (ns + ncol - 1) / ncol;
    double cw = (width - 2 * SIDE_MARGIN) / ncol, ch = (ly - y0 - 4.0) / nrow - 18.0;
    double scale = fmin(cw / 1.25, ch / 1.3);
    for (int s = 0; s < ns; s++) {
        double top = y0 + (s / ncol) * (ch + 18.0);
        view v = {-0.75, 0.2, scale, SIDE_MARGIN + (s % ncol) * cw + (cw - 1.25 * scale) / 2,
                  top + 18.0 + 1.3 * scale};
        char t[64];
        snprintf(t, sizeof t, "%.0f ms", r->model[0].snap[s].t_ms);
        hn_text_draw(cr, t, (hn_font){HN_FONT_LABEL, 1}, HN_COLOR_TEXT, v.px + 0.625 * scale,
                     top + 2.0, HN_ANCHOR_TOP, 0.0);
        draw_seat(cr, &v, &r->seat, r->model[0].snap[s].seatback);
        for (int k = 0; k < r->nmodel; k++)
            draw_body(cr, &v, &r->model[k].snap[s], model_color(k));
    }
    double lx = SIDE_MARGIN;
    for (int k = 0; k < r->nmodel; k++) {
        char t[300];
        const char *slash =
            strrchr(r->model[k].body, '/'); /* the body's file: the footer has paths */
        snprintf(t, sizeof t, "■ %s (%s)", r->model[k].name, slash ? slash + 1 : r->model[k].body);
        hn_rgb c = model_color(k);
        double w, h;
        hn_text_size(cr, t, (hn_font){HN_FONT_LEGEND, 0}, &w, &h);
        hn_text_draw(cr, t, (hn_font){HN_FONT_LEGEND, 0}, c, lx, ly, HN_ANCHOR_TOP_LEFT, 0.0);
        lx += w + 14.0;
    }
    hn_text_block(cr, caption, (hn_font){HN_FONT_FOOTER, 0}, HN_COLOR_TEXT, SIDE_MARGIN, caption_y,
                  width - 2 * SIDE_MARGIN);
    return HN_OK;
}

/* ---- the time histories ---- */

enum { Q_EXT, Q_NIC, Q_FX, Q_FZ, Q_HR, Q_T1AX, NQ };

typedef struct hist_data {
    const hn_seat_report *r;
    double *q[HN_SEAT_REPORT_MAX_MODELS][NQ]; /* NULL: absent */
    double *t_ms[HN_SEAT_REPORT_MAX_MODELS];
    char title[512];
} hist_data;

static double *copy_scaled(const double *x, size_t n, double f)
{
    double *y = x ? malloc(n * sizeof *y) : NULL;
    for (size_t i = 0; y && i < n; i++)
        y[i] = x[i] * f;
    return y;
}

static hn_status hist_prepare(hist_data *h)
{
    for (int k = 0; k < h->r->nmodel; k++) {
        const hn_seat_report_model *m = &h->r->model[k];
        if (!(h->t_ms[k] = malloc(m->n * sizeof(double))))
            return hn_error(HN_ERR_NOMEM, "seat report: out of memory");
        for (size_t i = 0; i < m->n; i++)
            h->t_ms[k][i] = (double)i * m->dt_s * 1e3;
        h->q[k][Q_EXT] = copy_scaled(m->ext_deg, m->n, 1.0);
        h->q[k][Q_FX] = copy_scaled(m->fx, m->n, 1.0);
        h->q[k][Q_FZ] = copy_scaled(m->fz, m->n, 1.0);
        h->q[k][Q_HR] = copy_scaled(m->hr_N, m->n, 1.0);
        h->q[k][Q_T1AX] = copy_scaled(m->t1_ax, m->n, 1.0 / G0);
        if (m->t1_ax && m->head_ax && (h->q[k][Q_NIC] = malloc(m->n * sizeof(double))))
            HN_TRY(hn_nic_curve(m->t1_ax, m->head_ax, m->n, m->dt_s, HN_NIC_CFC, h->q[k][Q_NIC]));
    }
    return HN_OK;
}

static void hist_free(hist_data *h)
{
    for (int k = 0; k < HN_SEAT_REPORT_MAX_MODELS; k++) {
        free(h->t_ms[k]);
        for (int q = 0; q < NQ; q++)
            free(h->q[k][q]);
    }
}

static hn_status hist_panel(cairo_t *cr, hn_axes *ax, const hist_data *h, int q, const char *title,
                            const char *ylab)
{
    const hn_seat_report *r = h->r;
    double t1 = 0.0;
    for (int k = 0; k < r->nmodel; k++)
        t1 = fmax(t1, (double)(r->model[k].n - 1) * r->model[k].dt_s * 1e3);
    const double *v[HN_SEAT_REPORT_MAX_MODELS];
    for (int k = 0; k < r->nmodel; k++)
        v[k] = h->q[k][q];
    int any;
    HN_TRY(hn_fig_time_axes(ax, cr, title, ylab, 0.0, t1, v, r->nmodel, r->model[0].n, NULL, NULL,
                            0, &any));
    hn_legend_entry le[HN_SEAT_REPORT_MAX_MODELS];
    const double *xs[HN_SEAT_REPORT_MAX_MODELS], *ys[HN_SEAT_REPORT_MAX_MODELS];
    size_t lens[HN_SEAT_REPORT_MAX_MODELS];
    int nle = 0;
    for (int k = 0; k < r->nmodel; k++) {
        if (!v[k])
            continue;
        hn_line_style ls = {model_color(k), 1.2, NULL, 0};
        hn_axes_line(ax, cr, h->t_ms[k], v[k], r->model[k].n, &ls);
        le[nle] = (hn_legend_entry){r->model[k].name, HN_LEGEND_LINE, ls};
        xs[nle] = h->t_ms[k], ys[nle] = v[k], lens[nle] = r->model[k].n;
        nle++;
    }
    if (q == Q_EXT && nle > 0)
        hn_legend_draw(ax, cr, le, nle, hn_legend_best_corner(ax, cr, le, nle, xs, ys, lens, nle));
    return HN_OK;
}

static hn_status hist_fn(cairo_t *cr, double width, double height, void *user)
{
    const hist_data *h = user;
    double y0, y1;
    hn_fig_frame(cr, width, height, h->title, h->r->run_text, h->r->synthetic, NOTE, &y0, &y1);
    static const struct {
        int q;
        const char *title, *ylab;
    } P[NQ] = {
        {Q_EXT, "Head extension rel. T1", "angle (°, extension +, sled frame S)"},
        {Q_NIC, "NIC(t) (CFC 60, from t = 0)", "NIC (m²/s²)"},
        {Q_FX, "Upper neck shear F<sub>x</sub>", "force (N, SAE J211-1)"},
        {Q_FZ, "Upper neck axial F<sub>z</sub>", "force (N, tension +)"},
        {Q_HR, "Head-restraint force on the head", "|F| (N)"},
        {Q_T1AX, "T1 x acceleration (T1's own x axis)", "a (g, forward +)"},
    };
    const double gap = 12.0;
    double w3 = (width - 2 * SIDE_MARGIN - 2 * gap) / 3, h2 = (y1 - y0 - gap) / 2;
    for (int k = 0; k < NQ; k++) {
        hn_axes ax;
        hn_axes_init(&ax, SIDE_MARGIN + (k % 3) * (w3 + gap), y0 + (k / 3) * (h2 + gap), w3, h2);
        HN_TRY(hist_panel(cr, &ax, h, P[k].q, P[k].title, P[k].ylab));
    }
    return HN_OK;
}

/* ---- the criteria table ---- */

typedef struct crit_row {
    const char *key, *label;
    size_t off; /* of the hn_seat_value in hn_seat_criteria */
    int colour; /* 0: the limit is conditional or absent: no colour */
} crit_row;

#define CR(k, l, f, c)                                                                             \
    {                                                                                              \
        k, l, offsetof(hn_seat_criteria, f), c                                                     \
    }
static const crit_row ROWS[] = {
    CR("nic_max_m2ps2", "NIC<sub>max</sub> (m²/s², to T-HRC end, else 150 ms)", nic, 1),
    CR("nkm_protocol", "N<sub>km</sub> (protocol intercepts)", nkm_protocol, 1),
    CR("nkm_model", "N<sub>km</sub> (the model's intercepts)", nkm_model, 0),
    CR("upper_neck_shear_fwd_peak_N", "upper neck F<sub>x</sub> forward peak (N)", fx_pos, 1),
    CR("upper_neck_shear_rwd_peak_N", "upper neck F<sub>x</sub> rearward peak (N)", fx_neg, 1),
    CR("upper_neck_tension_peak_N", "upper neck tension F<sub>z</sub> peak (N)", fz, 1),
    CR("upper_neck_flexion_moment_peak_Nm", "upper neck M<sub>y</sub> flexion peak (N·m)", my_flex,
       1),
    CR("upper_neck_extension_moment_peak_Nm", "upper neck M<sub>y</sub> extension peak (N·m)",
       my_ext, 1),
    CR("t1_ax_peak_g", "T1 x acceleration peak (g)", t1_ax, 0),
    CR("head_extension_rel_t1_deg", "head extension rel. T1 peak (°)", ext, 0),
    CR("seatback_deflection_deg", "seatback deflection peak (°)", seatback, 1),
    CR("t_hrc_start_ms", "T-HRC start (ms)", thrc_start, 0),
    CR("t_hrc_end_ms", "T-HRC end (ms)", thrc_end, 0),
    CR("head_restraint_force_peak_N", "head-restraint force peak (N)", hr_force, 0),
    CR("rebound_velocity_mps", "rebound velocity (m/s)", rebound, 1),
};
#define NROW ((int)(sizeof ROWS / sizeof ROWS[0]))

/* The cell's background of a criterion's band (hn_seat_criterion_band);
 * "" without one. */
static const char *band_colour(const char *pulse, const char *key, double v)
{
    static const char *const COLOUR[] = {
        [HN_SEAT_BAND_NONE] = "",
        [HN_SEAT_BAND_GREEN] = "#c6efc6",
        [HN_SEAT_BAND_AMBER] = "#ffe4a3",
        [HN_SEAT_BAND_RED] = "#ffb3b3",
    };
    return COLOUR[hn_seat_criterion_band(pulse, key, v)];
}

static void limit_text(double x, char *out, size_t len)
{
    if (isfinite(x))
        snprintf(out, len, "%g", x);
    else
        snprintf(out, len, "–");
}

typedef struct crit_data {
    char cells[(NROW + 1) * (HN_SEAT_REPORT_MAX_MODELS + 4)][200];
    const char *cell[(NROW + 1) * (HN_SEAT_REPORT_MAX_MODELS + 4)];
    hn_fig_table_data t;
    char title[512], note[1600];
} crit_data;

/* "†" where model k's criterion key is not converged at the step (its
 * step check), else "". */
static const char *step_mark(const hn_seat_report *r, int k, const char *key)
{
    const int *bad = r->model[k].unconverged;
    for (int i = 0; bad && i < HN_SEAT_NCRITERIA; i++)
        if (!strcmp(hn_seat_criterion_key(i), key))
            return bad[i] ? "†" : "";
    return "";
}

static void crit_fill(crit_data *c, const hn_seat_report *r)
{
    int ncol = r->nmodel + 4;
    snprintf(c->cells[0], sizeof c->cells[0], "<b>criterion</b>");
    for (int k = 0; k < r->nmodel; k++)
        snprintf(c->cells[1 + k], sizeof c->cells[0], "<b>%s</b>", r->model[k].name);
    snprintf(c->cells[ncol - 3], sizeof c->cells[0], "<b>HPL</b>");
    snprintf(c->cells[ncol - 2], sizeof c->cells[0], "<b>LPL</b>");
    snprintf(c->cells[ncol - 1], sizeof c->cells[0], "<b>cap</b>");
    int marked = 0, unconverged = 0, checked = 0;
    for (int k = 0; k < r->nmodel; k++)
        checked |= r->model[k].unconverged != NULL;
    for (int i = 0; i < NROW; i++) {
        char(*row)[200] = &c->cells[(i + 1) * ncol];
        double hpl, lpl, cap;
        hn_seat_criteria_limits(r->pulse_name ? r->pulse_name : "", ROWS[i].key, &hpl, &lpl, &cap);
        snprintf(row[0], sizeof row[0], "%s", ROWS[i].label);
        for (int k = 0; k < r->nmodel; k++) {
            const hn_seat_value *v =
                (const hn_seat_value *)((const char *)r->model[k].criteria + ROWS[i].off);
            const char *bg =
                v->available && ROWS[i].colour
                    ? band_colour(r->pulse_name ? r->pulse_name : "", ROWS[i].key, v->value)
                    : "";
            const char *mark = v->available && v->at_end ? "*" : "";
            marked |= mark[0];
            const char *step = step_mark(r, k, ROWS[i].key);
            unconverged |= step[0];
            if (!v->available)
                snprintf(row[1 + k], sizeof row[0], "none%s", step);
            else if (bg[0])
                snprintf(row[1 + k], sizeof row[0],
                         "<span background=\"%s\">%.3g</span> @ %.0f ms%s%s", bg, v->value, v->t_ms,
                         mark, step);
            else
                snprintf(row[1 + k], sizeof row[0], "%.3g @ %.0f ms%s%s", v->value, v->t_ms, mark,
                         step);
        }
        limit_text(hpl, row[ncol - 3], sizeof row[0]);
        limit_text(lpl, row[ncol - 2], sizeof row[0]);
        limit_text(cap, row[ncol - 1], sizeof row[0]);
    }
    for (int i = 0; i < (NROW + 1) * ncol; i++)
        c->cell[i] = c->cells[i];
    char step_note[400];
    if (!checked)
        snprintf(step_note, sizeof step_note,
                 "No step check (criteria.json's step_check says "
                 "why).");
    else
        snprintf(step_note, sizeof step_note,
                 "%s the pulse again at half the step (%g ms) from the same settled body: %s "
                 "%.0f %%%s",
                 unconverged ? "† NOT CONVERGED:" : "Step check:", r->half_dt_ms,
                 unconverged ? "the value moves by more than" : "every criterion within",
                 100.0 * HN_SEAT_STEP_CHANGE,
                 unconverged ? ", or it or its first-order estimate lies in another band; read it "
                               "at a smaller --dt-ms (criteria.json's step_check)."
                             : " (or its floor) and in the same band.");
    snprintf(c->note, sizeof c->note,
             "Colours: green within the higher performance limit (HPL), amber up to the lower "
             "(LPL), red beyond it or the capping limit; no colour where the protocol's limit is "
             "conditional (T1 acceleration and T-HRC cap together) or absent. The limits are "
             "Euro NCAP's for the %s pulse, set for BioRID II, a 50th-percentile male dummy; "
             "N<sub>km</sub> with the protocol's intercepts is the one they apply to; "
             "" HN_SEAT_NOT_ASSESSED ".%s%s %s",
             r->pulse_name ? r->pulse_name : "(none)", marked ? " " : "",
             marked ? HN_SEAT_AT_END_NOTE "." : "", step_note);
    c->t = (hn_fig_table_data){.title = c->title,
                               .cell = c->cell,
                               .nrow = NROW + 1,
                               .ncol = ncol,
                               .note = c->note,
                               .footer = r->run_text,
                               .estimate_note = NOTE,
                               .synthetic = r->synthetic};
}

static hn_status extra_fn(cairo_t *cr, double width, double height, void *user)
{
    const hn_seat_report_table *x = user;
    hn_fig_table_data t = {.title = x->title,
                           .cell = x->cell,
                           .nrow = x->nrow,
                           .ncol = x->ncol,
                           .note = x->note,
                           .footer = x->footer,
                           .estimate_note = NOTE,
                           .synthetic = x->synthetic};
    return hn_fig_table(cr, width, height, &t);
}

int hn_seat_report_npages(const hn_seat_report *r) { return 3 + (r ? r->nextra : 0); }

hn_status hn_seat_report_pages(struct hn_document *d, const hn_seat_report *r)
{
    if (!r || r->nmodel < 1 || r->nmodel > HN_SEAT_REPORT_MAX_MODELS)
        return hn_error(HN_ERR_ARG, "seat report: 1..%d models", HN_SEAT_REPORT_MAX_MODELS);
    const char *pre = r->page_prefix ? r->page_prefix : "seat_test";
    char name[128], title[600];
    side_data sd = {.r = r};
    snprintf(sd.title, sizeof sd.title, "%s: side view", r->title);
    snprintf(name, sizeof name, "%s_side", pre);
    HN_TRY(hn_doc_page(d, name, sd.title, side_fn, &sd));
    hist_data h = {.r = r};
    snprintf(h.title, sizeof h.title, "%s: time histories", r->title);
    hn_status st = hist_prepare(&h);
    snprintf(name, sizeof name, "%s_histories", pre);
    if (st == HN_OK)
        st = hn_doc_page(d, name, h.title, hist_fn, &h);
    hist_free(&h);
    HN_TRY(st);
    crit_data *c = calloc(1, sizeof *c);
    if (!c)
        return hn_error(HN_ERR_NOMEM, "seat report: out of memory");
    snprintf(c->title, sizeof c->title, "%s: criteria against the Euro NCAP limits (BioRID II)",
             r->title);
    crit_fill(c, r);
    snprintf(name, sizeof name, "%s_criteria", pre);
    st = hn_doc_page(d, name, c->title, hn_fig_table_fn, &c->t);
    free(c);
    for (int k = 0; st == HN_OK && k < r->nextra; k++) {
        if (r->extra[k].page)
            snprintf(name, sizeof name, "%s_%s", pre, r->extra[k].page);
        else
            snprintf(name, sizeof name, "%s_published_%d", pre, k + 1);
        snprintf(title, sizeof title, "%s", r->extra[k].title);
        hn_seat_report_table x = r->extra[k]; /* marked and footed as the report is (its
                                                 placement was said on no table page) */
        x.synthetic |= r->synthetic;
        x.footer = r->run_text;
        st = hn_doc_page(d, name, title, extra_fn, &x);
    }
    return st;
}

/* ---- the study: criteria against one axis (backset by default) ---- */

static hn_status study_panel(cairo_t *cr, hn_axes *ax, const hn_seat_study_plot *p, size_t off,
                             const char *title, const char *ylab)
{
    double *x = malloc(p->n * sizeof *x), *y = malloc(p->n * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return hn_error(HN_ERR_NOMEM, "seat study plot: out of memory");
    }
    hn_axes_set_labels(ax, title, p->x_label ? p->x_label : "backset (mm)", ylab);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < p->n; i++) {
        const hn_seat_value *v = (const hn_seat_value *)((const char *)&p->criteria[i] + off);
        lo = fmin(lo, p->backset_mm[i]);
        hi = fmax(hi, p->backset_mm[i]);
        y[i] = p->ok[i] && v->available ? v->value : NAN;
    }
    hn_axes_fix_x(ax, lo, hi > lo ? hi : lo + 1.0);
    hn_axes_include_y(ax, y, p->n);
    const double zero = 0.0;
    hn_axes_include_y(ax, &zero, 1);
    hn_status st = hn_axes_layout(ax, cr);
    if (st == HN_OK) {
        hn_axes_draw_frame(ax, cr);
        for (int m = 0; m < p->nmodel; m++) {
            size_t k = 0;
            for (size_t i = 0; i < p->n; i++)
                if (p->model[i] == m)
                    x[k] = p->backset_mm[i], y[k] = y[i], k++;
            hn_line_style ls = {model_color(m), 1.4, NULL, 0};
            hn_axes_line(ax, cr, x, y, k, &ls);
            for (size_t i = 0; i < k; i++)
                if (isfinite(y[i]))
                    hn_fig_dot(ax, cr, x[i], y[i], 2.0, model_color(m));
            /* y is rebuilt for the next model from the criteria */
            for (size_t i = 0; i < p->n; i++) {
                const hn_seat_value *v =
                    (const hn_seat_value *)((const char *)&p->criteria[i] + off);
                y[i] = p->ok[i] && v->available ? v->value : NAN;
            }
        }
    }
    free(x);
    free(y);
    return st;
}

static hn_status study_fn(cairo_t *cr, double width, double height, void *user)
{
    const hn_seat_study_plot *p = user;
    double y0, y1;
    hn_fig_frame(cr, width, height, p->title, p->run_text, p->synthetic, NOTE, &y0, &y1);
    static const struct {
        size_t off;
        const char *title, *ylab;
    } P[6] = {
        {offsetof(hn_seat_criteria, nic), "NIC<sub>max</sub> (to T-HRC end, else 150 ms)",
         "NIC (m²/s²)"},
        {offsetof(hn_seat_criteria, nkm_protocol), "N<sub>km</sub> (protocol intercepts)", "1"},
        {offsetof(hn_seat_criteria, ext), "Head extension rel. T1, peak", "angle (°)"},
        {offsetof(hn_seat_criteria, fx_pos), "Upper neck F<sub>x</sub> forward peak", "force (N)"},
        {offsetof(hn_seat_criteria, fz), "Upper neck tension peak", "force (N)"},
        {offsetof(hn_seat_criteria, thrc_start), "T-HRC start (none: no contact)", "time (ms)"},
    };
    const double gap = 12.0, legend_h = 16.0;
    double w3 = (width - 2 * SIDE_MARGIN - 2 * gap) / 3, h2 = (y1 - y0 - gap - legend_h) / 2;
    for (int k = 0; k < 6; k++) {
        hn_axes ax;
        hn_axes_init(&ax, SIDE_MARGIN + (k % 3) * (w3 + gap), y0 + (k / 3) * (h2 + gap), w3, h2);
        HN_TRY(study_panel(cr, &ax, p, P[k].off, P[k].title, P[k].ylab));
    }
    double lx = SIDE_MARGIN;
    for (int m = 0; m < p->nmodel; m++) {
        char t[200];
        double w, h;
        snprintf(t, sizeof t, "■ %s", p->names[m]);
        hn_text_size(cr, t, (hn_font){HN_FONT_LEGEND, 0}, &w, &h);
        hn_text_draw(cr, t, (hn_font){HN_FONT_LEGEND, 0}, model_color(m), lx, y1 - legend_h + 2,
                     HN_ANCHOR_TOP_LEFT, 0.0);
        lx += w + 14.0;
    }
    return HN_OK;
}

hn_status hn_seat_study_page(struct hn_document *d, const hn_seat_study_plot *p)
{
    if (!p || p->nmodel < 1 || p->nmodel > HN_SEAT_REPORT_MAX_MODELS || p->n < 1)
        return hn_error(HN_ERR_ARG, "seat study plot: 1..%d models and a run",
                        HN_SEAT_REPORT_MAX_MODELS);
    return hn_doc_page(d, p->page ? p->page : "seat_study_backset", p->title, study_fn, (void *)p);
}
