/*
 * at_rest_page.c - the at-rest page (at_rest_page.h; docs/model.md §17.6):
 * the two runs, their figures and the page that draws them.
 */
#include "reports/at_rest_page.h"

#include "fig_common.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIDE_MARGIN 8.0
#define FOOTER_LEN 1600

/* [0] control posture, [1] control none */
static const hn_control_mode MODES[2] = {HN_CONTROL_POSTURE, HN_CONTROL_NONE};

struct hn_at_rest_page {
    const hn_model *model;
    int case_number;
    hn_loadcase *lc;
    int synthetic;
    hn_at_rest_trace tr[2];
    hn_at_rest_figures fig[2];
    double *t_ms, *load_N[2], *load_dev_pct; /* the curves as drawn */
    hn_report_extra_page page;
    char cases[32], sources[PATH_MAX * 2 + 128], footer[FOOTER_LEN];
};

static hn_status curves(hn_at_rest_page *p)
{
    size_t n = p->tr[0].n;
    if (p->tr[1].n != n)
        return hn_error(HN_ERR_INVALID, "--at-rest: the two runs differ in length");
    p->t_ms = calloc(n, sizeof(double));
    p->load_dev_pct = calloc(n, sizeof(double));
    for (int k = 0; k < 2; k++)
        p->load_N[k] = calloc(n, sizeof(double));
    if (!p->t_ms || !p->load_dev_pct || !p->load_N[0] || !p->load_N[1])
        return hn_error(HN_ERR_NOMEM, "--at-rest: out of memory");
    const double W = p->fig[0].static_N;
    for (size_t i = 0; i < n; i++) {
        p->t_ms[i] = p->tr[0].t_s[i] * 1e3;
        for (int k = 0; k < 2; k++)
            p->load_N[k][i] = -p->tr[k].t1_fz_N[i];
        p->load_dev_pct[i] = 100.0 * (p->load_N[0][i] - W) / W;
    }
    return HN_OK;
}

static hn_status run_both(hn_at_rest_page *p, int quiet)
{
    const double W = hn_at_rest_static_load_N(p->model);
    for (int k = 0; k < 2; k++) {
        if (!quiet)
            fprintf(stderr, "report: at rest, case %d, control %s, %.0f s\n", p->case_number,
                    hn_control_mode_name(MODES[k]), HN_AT_REST_DURATION_S);
        HN_TRY(hn_at_rest_run(p->model, p->case_number, p->lc, MODES[k], HN_AT_REST_DURATION_S,
                              HN_AT_REST_STEP_S, &p->tr[k]));
        HN_TRY(hn_at_rest_figures_of(&p->tr[k], W, &p->fig[k]));
    }
    return curves(p);
}

static hn_status draw_fn(cairo_t *cr, double w, double h, void *data);

static void describe(hn_at_rest_page *p)
{
    char esc[2][PATH_MAX + 64];
    hn_fig_escape(hn_loadcase_path(p->lc), esc[0], sizeof esc[0], 0);
    hn_fig_escape(hn_loadcase_input_path(p->lc), esc[1], sizeof esc[1], 0);
    snprintf(p->cases, sizeof p->cases, "case %d", p->case_number);
    size_t o = 0;
    hn_appendf(p->sources, sizeof p->sources, &o,
               "load case %s (%s) · input %s%s · corridors: none (no test data: T1 still, the "
               "figures against the static load)",
               hn_loadcase_name(p->lc), esc[0], esc[1], p->synthetic ? " [SYNTHETIC]" : "");
    p->page = (hn_report_extra_page){
        .name = "at_rest",
        .title = "At rest, 5 s: head angle rel. T1 and the load on T1 (control posture and none)",
        .set = -1,
        .cases = p->cases,
        .fn = draw_fn,
        .data = p,
        .footer = p->footer,
        .footer_len = sizeof p->footer,
        .sources = p->sources,
        .early = 1, /* after the model's functions: the neck at rest before the runs */
    };
}

hn_status hn_at_rest_page_build(hn_at_rest_page **out, const hn_model *model, int case_number,
                                const char *loadcase_path, int quiet)
{
    if (!out || !model || !loadcase_path)
        return hn_error(HN_ERR_ARG, "hn_at_rest_page_build: NULL argument");
    *out = NULL;
    hn_at_rest_page *p = calloc(1, sizeof *p);
    if (!p)
        return hn_error(HN_ERR_NOMEM, "--at-rest: out of memory");
    p->model = model;
    p->case_number = case_number;
    hn_status st = hn_loadcase_load(loadcase_path, &p->lc);
    if (st == HN_OK) {
        hn_input *in = NULL;
        if ((st = hn_input_load(hn_loadcase_input_path(p->lc), &in)) == HN_OK)
            p->synthetic = hn_loadcase_is_synthetic(p->lc) || hn_input_is_synthetic(in);
        hn_input_free(in);
    }
    if (st == HN_OK)
        st = run_both(p, quiet);
    if (st != HN_OK) {
        char why[1024];
        snprintf(why, sizeof why, "%s", hn_last_error());
        hn_at_rest_page_free(p);
        return hn_error(st, "--at-rest %s: %s", loadcase_path, why);
    }
    describe(p);
    *out = p;
    return HN_OK;
}

const hn_report_extra_page *hn_at_rest_page_list(const hn_at_rest_page *p, int *n)
{
    *n = p ? 1 : 0;
    return p ? &p->page : NULL;
}

const hn_at_rest_figures *hn_at_rest_page_figures(const hn_at_rest_page *p, int k)
{
    return p && k >= 0 && k < 2 ? &p->fig[k] : NULL;
}

void hn_at_rest_page_print(FILE *fp, const hn_at_rest_page *p)
{
    if (!p)
        return;
    const hn_at_rest_figures *a = &p->fig[0], *b = &p->fig[1];
    fprintf(fp,
            "at rest (case %d, %.0f s, %s): control posture: head angle rel. T1 changes by at "
            "most %.3g deg (%s); load on T1 -Fz = %.4f N = %.4f %% of W = sum m g = %.4f N (%s); "
            "control none: the head falls %.1f deg (largest change)\n",
            p->case_number, a->duration_s, hn_loadcase_path(p->lc), a->max_change_deg,
            a->angle_ok ? "< 1 deg" : "NOT < 1 deg", a->final_load_N, a->final_load_pct,
            a->static_N, a->load_ok ? "within 1 %" : "NOT within 1 %", b->max_change_deg);
}

void hn_at_rest_page_free(hn_at_rest_page *p)
{
    if (!p)
        return;
    for (int k = 0; k < 2; k++) {
        hn_at_rest_trace_free(&p->tr[k]);
        free(p->load_N[k]);
    }
    free(p->t_ms);
    free(p->load_dev_pct);
    hn_loadcase_free(p->lc);
    free(p);
}

/* ---- the page ----------------------------------------------------------------- */

/* One panel of nv curves over time with nref reference lines and a legend. */
static hn_status panel(cairo_t *cr, hn_axes *ax, const char *title, const char *ylab,
                       const hn_at_rest_page *p, const double *const *v, const char *const *label,
                       int nv, const double *ref, const char *const *ref_label, int nref)
{
    int any;
    size_t n = p->tr[0].n;
    HN_TRY(hn_fig_time_axes(ax, cr, title, ylab, 0.0, p->t_ms[n - 1], v, nv, n, ref, ref_label,
                            nref, &any));
    hn_legend_entry le[2];
    for (int k = 0; k < nv; k++) {
        hn_line_style ls = {HN_COLOR_SERIES[k], 1.6, NULL, 0};
        hn_axes_line(ax, cr, p->t_ms, v[k], n, &ls);
        le[k] = (hn_legend_entry){label[k], HN_LEGEND_LINE, ls};
    }
    const double *xs[2] = {p->t_ms, p->t_ms};
    size_t lens[2] = {n, n};
    hn_legend_draw(ax, cr, le, nv, hn_legend_best_corner(ax, cr, le, nv, xs, v, lens, nv));
    return HN_OK;
}

/* The figures as the page prints them (markup). */
static void figures_text(const hn_at_rest_page *p, char *out, size_t len)
{
    const hn_at_rest_figures *a = &p->fig[0], *b = &p->fig[1];
    const size_t i250 = (size_t)lround(0.25 / HN_AT_REST_STEP_S); /* the sample at 250 ms */
    double mass = NAN, g = NAN;
    hn_at_rest_static_parts(p->model, &mass, &g);
    size_t o = 0;
    hn_appendf(out, len, &o,
               "<b>Control posture</b>: the head angle rel. T1 changes by at most %.3g° over "
               "%.0f s (%.3g° at the end): %s. The load on T1 at %.0f s, −F<sub>z</sub> = "
               "%.4f N, is <b>%.4f %%</b> of the static value W = Σm·g = %.4f kg × %.2f m/s² = "
               "%.4f N (%s); F<sub>x</sub> %.3g %% of W. ",
               a->max_change_deg, a->duration_s, a->final_change_deg,
               a->angle_ok ? "below 1° (met)" : "<b>not below 1° (NOT met)</b>", a->duration_s,
               a->final_load_N, a->final_load_pct, mass, g, a->static_N,
               a->load_ok ? "within 1 %: met" : "<b>not within 1 %: NOT met</b>",
               a->final_shear_pct);
    hn_appendf(
        out, len, &o,
        "<b>Control none</b> (no controller: the passive neck): the head falls forward, %.1f° "
        "at 250 ms, %.1f° at the end (largest %.1f°); at the end the load is %.2f %% of "
        "W. Conventions: head angle rel. T1 as the channel head_rel_t1_deg (extension "
        "+, from t = 0: falling forward is negative); load on T1: the neck's load on "
        "T1 at T1's anatomical centre, model frame M (x forward, z up; −F<sub>z</sub> "
        "is the weight carried), as the stepped neck (the plugin's engine) reports it, "
        "%.0f ms steps.",
        i250 < p->tr[1].n ? p->tr[1].head_rel_t1_deg[i250] : NAN, b->final_change_deg,
        b->max_change_deg, b->final_load_pct, HN_AT_REST_STEP_S * 1e3);
}

static hn_status draw_fn(cairo_t *cr, double w, double h, void *data)
{
    const hn_at_rest_page *p = data;
    char title[256], text[2400];
    snprintf(title, sizeof title, "At rest, %.0f s: T1 upright and still, gravity on · %s, case %d",
             HN_AT_REST_DURATION_S, hn_model_name(p->model), p->case_number);
    double y0, y1;
    hn_fig_frame(cr, w, h, title, p->footer, p->synthetic,
                 "the controller's gains, delays and time constants and the joints' per-level "
                 "properties are literature estimates (E-tagged; the title page lists them).",
                 &y0, &y1);
    figures_text(p, text, sizeof text);
    const double text_h = 92.0, gap = 14.0;
    hn_text_block(cr, text, (hn_font){HN_FONT_LABEL, 0}, HN_COLOR_TEXT, SIDE_MARGIN,
                  y1 - text_h + 4.0, w - 2 * SIDE_MARGIN);
    y1 -= text_h;
    double w2 = (w - 2 * SIDE_MARGIN - gap) / 2, h2 = (y1 - y0 - gap) / 2;
    hn_axes ax[4];
    for (int k = 0; k < 4; k++)
        hn_axes_init(&ax[k], SIDE_MARGIN + (k % 2) * (w2 + gap), y0 + (k / 2) * (h2 + gap), w2, h2);
    const double *rel[2] = {p->tr[0].head_rel_t1_deg, p->tr[1].head_rel_t1_deg};
    const char *lab[2] = {"control posture", "control none (falls)"};
    const double lim[2] = {1.0, -1.0}, W = p->fig[0].static_N;
    const char *lim_lab[2] = {"±1° (the done-when)", NULL};
    char wl[64];
    snprintf(wl, sizeof wl, "W = Σm·g = %.2f N", W);
    const char *w_lab[1] = {wl};
    HN_TRY(panel(cr, &ax[0], "Head angle rel. T1, change from t = 0", "angle (°, extension +)", p,
                 rel, lab, 2, lim, lim_lab, 2));
    HN_TRY(panel(cr, &ax[1], "Head angle rel. T1 with control posture (detail)",
                 "angle (°, extension +)", p, rel, lab, 1, NULL, NULL, 0));
    const double *load[2] = {p->load_N[0], p->load_N[1]};
    HN_TRY(panel(cr, &ax[2], "Load on T1, −F<sub>z</sub> (model frame M, z up)", "force (N)", p,
                 load, lab, 2, &W, w_lab, 1));
    const double *dev[1] = {p->load_dev_pct};
    const char *dev_lab[1] = {"control posture: (−F<sub>z</sub> − W) / W"};
    return panel(cr, &ax[3], "Load on T1 with control posture, against W (detail)", "(%)", p, dev,
                 dev_lab, 1, NULL, NULL, 0);
}
