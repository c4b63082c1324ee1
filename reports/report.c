/*
 * report.c - the validation report (report.h): draw the page plan
 * (report_plan.c) onto PDF pages and, if asked, into one PNG per page.
 * Each page's figure data are built here from the plan's set, case and
 * channel; the figures themselves are in fig_*.c.
 */
#include "report.h"

#include "io/csv.h"
#include "model/channels.h"
#include "fig_common.h"
#include "figures.h"
#include "base/base.h"
#include "reports/document.h"
#include "surface.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define FOOTER_LEN 1600

/* ---- the page machinery ----------------------------------------------------- */

typedef struct pager {
    const hn_report *r;
    const hn_report_plan *plan;
    hn_document *doc;
    int page, npages; /* the page being drawn (0-based), of the plan's */
    int estimated;    /* the model has E-tagged numbers */
} pager;

/* Draw the current page of the plan to the PDF and its PNG. */
static hn_status draw(pager *p, hn_figure_fn fn, void *data)
{
    const hn_report_page *pg = &p->plan->page[p->page++];
    return hn_doc_page(p->doc, pg->name, pg->title, fn, data);
}

/* Append printf-style to buf (len bytes; o is the length so far), cutting
 * at the end of the buffer. */
/* The footer of the next page: model, case(s), load case, input, corridors,
 * software and the page number. Markup (paths escaped). */
static void footer_with(const pager *p, const hn_report_set *set, const char *cases,
                        const char *sources, char *out, size_t len);

static void footer(const pager *p, const hn_report_set *set, const char *cases, char *out,
                   size_t len)
{
    footer_with(p, set, cases, NULL, out, len);
}

/* The cases set shows: "all cases" if it has every case of the model, else
 * "case 3" or "cases 1, 3" (the title page and the summary name them). */
static const char *cases_of(const pager *p, const hn_report_set *set, char *out, size_t len)
{
    if (!set || set->ncase >= hn_model_case_count(p->r->model))
        return "all cases";
    size_t o = 0;
    hn_appendf(out, len, &o, "case%s ", set->ncase > 1 ? "s" : "");
    for (int k = 0; k < set->ncase; k++)
        hn_appendf(out, len, &o, "%s%d", k ? ", " : "", set->cases[k].number);
    return out;
}

/* The footer; without a set, sources (if given) name what the page shows. */
static void footer_with(const pager *p, const hn_report_set *set, const char *cases,
                        const char *sources, char *out, size_t len)
{
    const hn_model *m = p->r->model;
    char esc[PATH_MAX + 64];
    size_t o = 0;
    hn_fig_escape(hn_model_path(m), esc, sizeof esc, 0);
    hn_appendf(out, len, &o, "model %s (%s) · %s", hn_model_name(m), esc, cases);
    if (set) {
        hn_fig_escape(set->loadcase_path ? set->loadcase_path : "—", esc, sizeof esc, 0);
        hn_appendf(out, len, &o, " · load case %s (%s)",
                   set->loadcase_name ? set->loadcase_name : "—", esc);
        hn_fig_escape(set->input ? hn_input_path(set->input) : "—", esc, sizeof esc, 0);
        hn_appendf(out, len, &o, " · input %s%s", esc,
                   set->input && hn_input_is_synthetic(set->input) ? " [SYNTHETIC]" : "");
        hn_fig_escape(set->corridors ? set->corridors->path : "—", esc, sizeof esc, 0);
        hn_appendf(out, len, &o, " · corridors %s%s", esc,
                   set->corridors && set->corridors->synthetic ? " [SYNTHETIC]" : "");
        if (set->corridor_scaling) {
            hn_fig_escape(set->corridor_scaling, esc, sizeof esc, 0);
            hn_appendf(out, len, &o, " (%s%s%s)", set->corridors->source,
                       set->corridors->source[0] ? ", " : "", esc);
        }
    } else if (sources) {
        hn_appendf(out, len, &o, " · %s", sources);
    } else {
        hn_appendf(out, len, &o, " · input: none (model functions only) · corridors: none");
    }
    hn_appendf(out, len, &o, " · headneck %s · page %d of %d", hn_version(), p->page + 1,
               p->npages);
}

/* "case 3" */
static const char *case_text(int number, char *buf, size_t len)
{
    snprintf(buf, len, "case %d", number);
    return buf;
}

/* "cases 1, 2, 3, 4, 5" */
static const char *cases_text(const hn_report_set *set, char *buf, size_t len)
{
    size_t o = (size_t)snprintf(buf, len, set->ncase == 1 ? "case" : "cases");
    for (int k = 0; k < set->ncase && o < len; k++)
        o += (size_t)snprintf(buf + o, len - o, "%s %d", k ? "," : "", set->cases[k].number);
    return buf;
}

static void fmt_value(char *out, size_t len, double v, const char *fmt)
{
    if (isfinite(v))
        snprintf(out, len, fmt, v);
    else
        snprintf(out, len, "n/a");
}

/* ---- pages ------------------------------------------------------------------ */

static hn_status page_title(pager *p)
{
    const hn_report *r = p->r;
    char lc[2048] = "", in[2048] = "", cor[4096] = "", run[1024] = "", foot[FOOTER_LEN];
    size_t a = 0, b = 0, c = 0, u = 0;
    for (int s = 0; s < r->nset; s++) {
        const hn_report_set *set = &r->sets[s];
        const char *sep = s ? "; " : "";
        hn_appendf(lc, sizeof lc, &a, "%s%s (%s)", sep,
                   set->loadcase_name ? set->loadcase_name : "—",
                   set->loadcase_path ? set->loadcase_path : "—");
        hn_appendf(in, sizeof in, &b, "%s%s: %s%s", sep, set->name,
                   set->input ? hn_input_path(set->input) : "—",
                   set->input && hn_input_is_synthetic(set->input) ? " (SYNTHETIC)" : "");
        hn_appendf(cor, sizeof cor, &c, "%s%s: %s", sep, set->name,
                   set->corridors ? set->corridors->path : "—");
        if (set->corridors && set->corridors->synthetic) /* whose population: the file says */
            hn_appendf(cor, sizeof cor, &c,
                       " (SYNTHETIC: a virtual population of %s, not volunteers)",
                       set->corridors->population[0] ? set->corridors->population : "a model");
        if (set->corridor_scaling_full)
            hn_appendf(cor, sizeof cor, &c, " — %s", set->corridor_scaling_full);
        if (set->run)
            hn_appendf(run, sizeof run, &u, "%s%s: %s", u ? "; " : "", set->name, set->run);
    }
    int synthetic = 0;
    for (int s = 0; s < r->nset; s++)
        synthetic |= r->sets[s].synthetic;
    char shown[128];
    const char *cases = cases_of(p, r->nset ? &r->sets[0] : NULL, shown, sizeof shown);
    footer(p, r->nset ? &r->sets[0] : NULL, cases, foot, sizeof foot);
    if (r->nset > 1) { /* several sets: the page itself lists their sources */
        char esc[PATH_MAX + 64];
        size_t o = 0;
        hn_fig_escape(hn_model_path(r->model), esc, sizeof esc, 0);
        hn_appendf(foot, sizeof foot, &o,
                   "model %s (%s) · %s · load cases, inputs and "
                   "corridors as listed above · headneck %s · page %d of %d",
                   hn_model_name(r->model), esc, cases, hn_version(), p->page + 1, p->npages);
    }
    hn_fig_title_data d = {
        .model = r->model,
        .loadcase = lc,
        .input_source = in,
        .corridor_source = cor,
        .run = run,
        .date = r->date,
        .footer = foot,
        .synthetic = synthetic,
    };
    return draw(p, hn_fig_title_fn, &d);
}

#define SUMMARY_COLS 11

/* The intercepts the report's Nkm used (the first case's; its injury pages
 * name each case's). */
static void intercepts_text(const hn_report *r, char *out, size_t len)
{
    snprintf(out, len, "each run's intercepts");
    if (r->nset && r->sets[0].ncase) {
        const hn_nkm_intercepts *n = &r->sets[0].cases[0].result.injury.config.nkm;
        char v[160];
        snprintf(out, len, "the intercepts %s (%c; the injury pages give their source)",
                 hn_nkm_intercepts_text(n, v, sizeof v), n->tag ? n->tag : '?');
    }
}

/* One summary row: case k of set, best the set's best case. */
static void summary_row(const hn_report *r, const hn_report_set *set, int k, int best,
                        char (*rc)[160])
{
    const hn_case_result *cr = &set->cases[k].result;
    hn_fig_escape(set->name, rc[0], sizeof rc[0], 34);
    snprintf(rc[1], sizeof rc[1], "%d", set->cases[k].number);
    fmt_value(rc[2], sizeof rc[2], cr->scores.eps_T, "%.4g");
    fmt_value(rc[3], sizeof rc[3], cr->scores.eps_R, "%.4g");
    fmt_value(rc[4], sizeof rc[4], cr->scores.S_T, "%.4g");
    fmt_value(rc[5], sizeof rc[5], cr->scores.S_R, "%.4g");
    fmt_value(rc[6], sizeof rc[6], cr->scores.S, "%.4g");
    snprintf(rc[7], sizeof rc[7], "n/a");
    for (int c = 0; c < cr->nchan; c++)
        if (!strcmp(cr->channel[c], hn_channel_name(HN_CH_HEAD_REL_T1)))
            snprintf(rc[7], sizeof rc[7], "%.3f %s", cr->iso[c].R, cr->iso[c].grade);
    /* a maximum at its window's (record's) end is a bound, marked ≥ as the
     * injury pages and the comparison mark it (it read as a peak here) */
    fmt_value(rc[8], sizeof rc[8], cr->nic_max_m2ps2,
              cr->injury.nic_at_window_end ? "≥ %.4g" : "%.4g");
    if (isfinite(cr->nkm_max))
        snprintf(rc[9], sizeof rc[9], "%s%.3g (%s)", cr->injury.nkm_at_end ? "≥ " : "", cr->nkm_max,
                 hn_nkm_quadrant_name(cr->nkm_quadrant));
    else
        snprintf(rc[9], sizeof rc[9], "n/a");
    char reading[300] = "";
    if (set->corridors && set->corridors->synthetic)
        hn_corridor_synthetic_best(set->corridors, hn_model_name(r->model), reading,
                                   sizeof reading);
    snprintf(rc[10], sizeof rc[10], "%s%s%s", k != best ? "" : "◀ best",
             k == best && reading[0] ? ": " : "", k == best ? reading : "");
}

static hn_status page_summary(pager *p)
{
    const hn_report *r = p->r;
    static const char *const head[SUMMARY_COLS] = {"set",
                                                   "case",
                                                   "ε<sub>T</sub> (mm/ms)",
                                                   "ε<sub>R</sub> (°/ms)",
                                                   "S<sub>T</sub>",
                                                   "S<sub>R</sub>",
                                                   "S",
                                                   "ISO R, head rel. T1",
                                                   "NIC<sub>max</sub> (m²/s²)",
                                                   "Nkm<sub>max</sub>",
                                                   "best (lowest S)"};
    int nrow = 1;
    for (int s = 0; s < r->nset; s++)
        nrow += r->sets[s].ncase;
    char(*buf)[160] = calloc((size_t)nrow * SUMMARY_COLS, sizeof *buf);
    const char **cell = calloc((size_t)nrow * SUMMARY_COLS, sizeof *cell);
    if (!buf || !cell) {
        free(buf), free(cell);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    for (int c = 0; c < SUMMARY_COLS; c++)
        cell[c] = head[c];
    int row = 1, synthetic = 0;
    for (int s = 0; s < r->nset; s++) {
        const hn_report_set *set = &r->sets[s];
        synthetic |= set->synthetic;
        double S[HN_REPORT_MAX_CASES];
        for (int k = 0; k < set->ncase; k++)
            S[k] = set->cases[k].result.scores.S;
        int best = hn_best_case(S, set->ncase);
        for (int k = 0; k < set->ncase; k++, row++) {
            char(*rc)[160] = buf + (size_t)row * SUMMARY_COLS;
            summary_row(r, set, k, best, rc);
            for (int c = 0; c < SUMMARY_COLS; c++)
                cell[row * SUMMARY_COLS + c] = rc[c];
        }
    }
    char note[1600], foot[FOOTER_LEN], ic[400];
    intercepts_text(r, ic, sizeof ic);
    snprintf(
        note, sizeof note,
        "ε<sub>T</sub>, ε<sub>R</sub> (Eq. 1–2) and S<sub>T</sub>, S<sub>R</sub>, S (Eq. 3–6) "
        "use head CG x, z, head angle and head angle rel. T1 over [0, T]; n/a where a corridor "
        "set lacks one of them. ISO/TS 18571 R of the model against the corridor mean. "
        "NIC<sub>max</sub> as UNECE GTR 7 defines it (T1 and head CG x accelerations in their "
        "own axes, CFC 60) over each case's window (its injury page; threshold 15 m²/s², "
        "proposed female 12 m²/s²); Nkm from the CFC 1000 / 600 loads with %s and its "
        "quadrant; ≥: a maximum at its window's or the run's end, not a peak. %s",
        ic,
        synthetic ? "<b>Rows against SYNTHETIC corridors compare the model with a virtual "
                    "population (of the model the corridor file names), not with volunteers: "
                    "their best case is a pipeline check when that is this model, else neither "
                    "that nor a validation.</b>"
                  : "");
    size_t o = strlen(note);
    for (int s = 0; s < r->nset; s++) /* each set's corridors and their size scaling */
        if (r->sets[s].corridor_scaling) {
            char esc[600];
            hn_fig_escape(r->sets[s].corridor_scaling, esc, sizeof esc, 0);
            hn_appendf(note, sizeof note, &o, " Corridors of %s: %s%s%s.",
                       r->sets[s].loadcase_name ? r->sets[s].loadcase_name : "—",
                       r->sets[s].corridors->source, r->sets[s].corridors->source[0] ? ", " : "",
                       esc);
        }
    char shown[128];
    footer(p, r->nset ? &r->sets[0] : NULL,
           cases_of(p, r->nset ? &r->sets[0] : NULL, shown, sizeof shown), foot, sizeof foot);
    if (r->nset > 1)
        snprintf(foot + strlen(foot), sizeof foot - strlen(foot),
                 " · other sets: see the title page");
    hn_fig_table_data d = {
        .title = "Summary: scores per case",
        .cell = cell,
        .nrow = nrow,
        .ncol = SUMMARY_COLS,
        .note = note,
        .footer = foot,
        .synthetic = synthetic,
        .estimate_note = p->estimated ? HN_NOTE_MODEL_ESTIMATES : NULL,
    };
    hn_status st = draw(p, hn_fig_table_fn, &d);
    free(buf);
    free(cell);
    return st;
}

static hn_status page_torque(pager *p)
{
    const hn_model *m = p->r->model;
    char foot[FOOTER_LEN];
    /* Fig. 5: the stiffness scales the cases use (distinct, in case order). */
    double scales[HN_SERIES_COLORS];
    int ns = 0;
    for (int i = 0; i < hn_model_case_count(m) && ns < HN_SERIES_COLORS; i++) {
        hn_case_info c;
        hn_model_case_info(m, hn_model_case_number(m, i), &c);
        int seen = 0;
        for (int k = 0; k < ns; k++)
            seen |= fabs(scales[k] - c.stiffness_scale) < 1e-12;
        if (!seen)
            scales[ns++] = c.stiffness_scale;
    }
    footer(p, NULL, "all cases", foot, sizeof foot);
    hn_fig_torque_data t = {
        .model = m,
        .scales = ns ? scales : NULL,
        .nscales = ns,
        .show_male = 1,
        .footer = foot,
        .estimated = p->estimated,
    };
    return draw(p, hn_fig_torque_fn, &t);
}

/* A per-level model's joints, each its own curve, at the default case's
 * stiffness scale (else the first case's). */
static hn_status page_torque_levels(pager *p)
{
    const hn_model *m = p->r->model;
    hn_case_info c = {.stiffness_scale = 1.0};
    if (hn_model_case_info(m, HN_DEFAULT_CASE, &c) != HN_OK && hn_model_case_count(m) > 0)
        hn_model_case_info(m, hn_model_case_number(m, 0), &c);
    char foot[FOOTER_LEN], cases[32];
    snprintf(cases, sizeof cases, "case %d's stiffness scale", c.number);
    footer(p, NULL, c.number ? cases : "all cases", foot, sizeof foot);
    hn_fig_torque_levels_data t = {.model = m, .scale = c.stiffness_scale, .footer = foot};
    return draw(p, hn_fig_torque_levels_fn, &t);
}

static hn_status page_damping(pager *p)
{
    char foot[FOOTER_LEN];
    footer(p, NULL, "all cases", foot, sizeof foot);
    hn_fig_damping_data d = {
        .model = p->r->model, .t_max_ms = 250.0, .footer = foot, .estimated = p->estimated};
    return draw(p, hn_fig_damping_fn, &d);
}

static hn_status page_input(pager *p, const hn_report_set *set)
{
    char foot[FOOTER_LEN], cases[256];
    footer(p, set, cases_text(set, cases, sizeof cases), foot, sizeof foot);
    /* the axis spans what was simulated (1 ms rows), not an input's trailing samples */
    hn_fig_input_data d = {.input = set->input,
                           .t_max_ms = (double)(set->cases[0].nrow - 1),
                           .footer = foot,
                           .synthetic = set->input_synthetic};
    return draw(p, hn_fig_input_fn, &d);
}

/* A channel with at least n samples, or NULL (error set). */
static const double *channel(const hn_report_case *c, const char *name, size_t n)
{
    const double *v = c->get(c->user_data, name);
    if (!v) {
        hn_error(HN_ERR_INVALID, "case %d has no channel %s", c->number, name);
        return NULL;
    }
    if (c->nrow < n) {
        hn_error(HN_ERR_INVALID, "case %d: %zu rows of %s, %zu needed", c->number, c->nrow, name,
                 n);
        return NULL;
    }
    return v;
}

static hn_status page_corridor(pager *p, const hn_report_set *set, const hn_report_case *c, int k)
{
    const hn_case_result *res = &c->result;
    const char *ch = res->channel[k];
    /* the corridor over its window [0, T]; the model over the whole run */
    size_t n = (size_t)lround(res->T_ms) + 1, N = c->nrow > n ? c->nrow : n;
    const double *model = channel(c, ch, N);
    if (!model)
        return HN_ERR_INVALID;
    double *buf = calloc(5 * N, sizeof *buf);
    if (!buf)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    double *t = buf, *lo = buf + N, *hi = buf + 2 * N, *mean = buf + 3 * N, *e = buf + 4 * N;
    hn_status st =
        hn_corridor_resample(set->corridors, hn_corridor_find(set->corridors, ch), 1.0, n, lo, hi);
    if (st == HN_OK) {
        for (size_t i = 0; i < N; i++) {
            t[i] = (double)i;
            if (i >= n)
                lo[i] = hi[i] = NAN; /* no corridor, no error after T */
            mean[i] = 0.5 * (lo[i] + hi[i]);
        }
        /* the set's own mean curve, where it gives one, is ISO/TS 18571's reference */
        int ref = hn_corridor_reference(set->corridors, hn_corridor_find(set->corridors, ch), 1.0,
                                        n, mean);
        st = ref < 0 ? (hn_status)ref : HN_OK;
        hn_corridor_error(model, lo, hi, n, e);
        for (size_t i = n; i < N; i++)
            e[i] = NAN;
        char label[128], unit[32], cl[256], foot[FOOTER_LEN], cs[32];
        hn_report_channel_label(ch, label, sizeof label, unit, sizeof unit);
        snprintf(cl, sizeof cl, "case %d · %s", c->number, set->name);
        footer(p, set, case_text(c->number, cs, sizeof cs), foot, sizeof foot);
        hn_fig_corridor_data d = {
            .time_ms = t,
            .lo = lo,
            .hi = hi,
            .mean = mean,
            .model = model,
            .error = e,
            .n = N,
            .window_end_ms = N > n ? res->T_ms : 0.0,
            .channel = label,
            .unit = unit,
            .case_label = cl,
            .corridor_label = set->corridor_label,
            .footer = foot,
            .synthetic = set->synthetic,
            .estimated = p->estimated,
            .mean_label = ref > 0 ? "the set's mean curve (ISO reference)" : NULL,
        };
        if (st == HN_OK)
            st = draw(p, hn_fig_corridor_fn, &d);
    }
    free(buf);
    return st;
}

/* Max |e| per channel (sets without the paper's four channels, e.g.
 * Stemper): the channels as groups and the cases as bars. */
static hn_status page_channel_errors(pager *p, const hn_report_set *set, const char **labels,
                                     const char *foot)
{
    const hn_case_result *r0 = &set->cases[0].result;
    int nch = r0->nchan < HN_AXES_MAX_CATEGORIES ? r0->nchan : HN_AXES_MAX_CATEGORIES;
    char glab[HN_AXES_MAX_CATEGORIES][128];
    const char *groups[HN_AXES_MAX_CATEGORIES];
    double *val = calloc((size_t)set->ncase * (size_t)nch, sizeof *val);
    if (!val)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (int g = 0; g < nch; g++) {
        hn_report_channel_short(r0->channel[g], glab[g], sizeof glab[g]);
        groups[g] = glab[g];
        for (int k = 0; k < set->ncase; k++) {
            const hn_case_result *r = &set->cases[k].result;
            val[g * set->ncase + k] = NAN;
            for (int c = 0; c < r->nchan; c++)
                if (!strcmp(r->channel[c], r0->channel[g]))
                    val[g * set->ncase + k] = r->max_abs_error[c];
        }
    }
    char title[300];
    snprintf(title, sizeof title, "Maximum absolute error per channel · %s", set->name);
    hn_fig_bars_data b = {
        .title = title,
        .y_label = "max |e(t)| (the channel's unit)",
        .ngroups = nch,
        .nseries = set->ncase,
        .group_label = groups,
        .series_label = labels,
        .value = val,
        .best_group = -1,
        .footer = foot,
        .synthetic = set->synthetic,
        .estimated = p->estimated,
    };
    hn_status st = draw(p, hn_fig_bars_fn, &b);
    free(val);
    return st;
}

/* The score charts of a set: Fig. 16's max errors, Fig. 17's ε and S, or
 * max |e| per channel. */
static hn_status page_scores(pager *p, const hn_report_set *set, hn_report_page_kind kind)
{
    char foot[FOOTER_LEN], cases[256];
    const char *labels[HN_REPORT_MAX_CASES];
    char lab[HN_REPORT_MAX_CASES][32];
    double v[6][HN_REPORT_MAX_CASES], S[HN_REPORT_MAX_CASES], mx[4][HN_REPORT_MAX_CASES];
    for (int k = 0; k < set->ncase; k++) {
        const hn_scores *s = &set->cases[k].result.scores;
        labels[k] = case_text(set->cases[k].number, lab[k], sizeof lab[k]);
        v[0][k] = s->eps_T, v[1][k] = s->eps_R, v[2][k] = s->S_T, v[3][k] = s->S_R;
        v[4][k] = s->S;
        S[k] = s->S;
        for (int j = 0; j < 4; j++)
            mx[j][k] = s->max_abs_error[j];
    }
    int best = hn_best_case(S, set->ncase);
    footer(p, set, cases_text(set, cases, sizeof cases), foot, sizeof foot);
    if (kind == HN_PAGE_CHANNEL_ERRORS)
        return page_channel_errors(p, set, labels, foot);
    if (kind == HN_PAGE_MAX_ERRORS) {
        hn_fig_max_errors_data me = {
            .ncases = set->ncase,
            .case_label = labels,
            .head_x_mm = mx[0],
            .head_z_mm = mx[1],
            .head_theta_deg = mx[2],
            .head_rel_t1_deg = mx[3],
            .best_case = best,
            .footer = foot,
            .synthetic = set->synthetic,
            .estimated = p->estimated,
        };
        return draw(p, hn_fig_max_errors_fn, &me);
    }
    hn_fig_scores_data sd = {
        .ncases = set->ncase,
        .case_label = labels,
        .eps_t = v[0],
        .eps_r = v[1],
        .s_t = v[2],
        .s_r = v[3],
        .s = v[4],
        .best_case = best,
        .footer = foot,
        .synthetic = set->synthetic,
        .estimated = p->estimated,
    };
    return draw(p, kind == HN_PAGE_EPS ? hn_fig_eps_fn : hn_fig_norm_scores_fn, &sd);
}

static hn_status page_iso(pager *p, const hn_report_set *set)
{
    /* the channels of the corridor pages (T1's own rate 1 trivially: it is the input) */
    const hn_case_result *r0 = &set->cases[0].result;
    const char *pick[HN_AXES_MAX_CATEGORIES];
    int nch = 0;
    for (int c = 0; c < r0->nchan && nch < HN_AXES_MAX_CATEGORIES; c++)
        if (hn_report_wants_channel(set, r0->channel[c]))
            pick[nch++] = r0->channel[c];
    if (nch < 1)
        return HN_OK;
    char chl[HN_AXES_MAX_CATEGORIES][128], cl[HN_REPORT_MAX_CASES][32];
    const char *channels[HN_AXES_MAX_CATEGORIES], *cases[HN_REPORT_MAX_CASES];
    double *score = calloc((size_t)nch * (size_t)set->ncase, sizeof *score);
    if (!score)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (int j = 0; j < nch; j++) {
        hn_report_channel_short(pick[j], chl[j], sizeof chl[j]);
        channels[j] = chl[j];
        for (int k = 0; k < set->ncase; k++) {
            const hn_case_result *r = &set->cases[k].result;
            score[j * set->ncase + k] = NAN;
            for (int c = 0; c < r->nchan; c++)
                if (!strcmp(r->channel[c], pick[j]))
                    score[j * set->ncase + k] = r->iso[c].R;
        }
    }
    for (int k = 0; k < set->ncase; k++)
        cases[k] = case_text(set->cases[k].number, cl[k], sizeof cl[k]);
    char title[300], foot[FOOTER_LEN], cs[256];
    snprintf(title, sizeof title, "ISO/TS 18571 rating per channel and case · %s", set->name);
    footer(p, set, cases_text(set, cs, sizeof cs), foot, sizeof foot);
    hn_fig_iso_data d = {
        .title = title,
        .nchannel = nch,
        .ncase = set->ncase,
        .channel_label = channels,
        .case_label = cases,
        .score = score,
        .footer = foot,
        .synthetic = set->synthetic,
        .estimated = p->estimated,
    };
    hn_status st = draw(p, hn_fig_iso_fn, &d);
    free(score);
    return st;
}

/* The motion sequence of the plan's case, the other case in grey. */
static hn_status page_motion(pager *p, const hn_report_set *set, const hn_report_page *pg)
{
    const hn_report_case *c[2] = {&set->cases[pg->case_index],
                                  pg->other_case >= 0 ? &set->cases[pg->other_case] : NULL};
    hn_motion_run runs[2];
    char label[2][32], foot[FOOTER_LEN], cs[64];
    int nrun = c[1] ? 2 : 1;
    for (int k = 0; k < nrun; k++) {
        hn_status st = hn_motion_run_from_channels(
            p->r->model, c[k]->get, c[k]->user_data, c[k]->nrow,
            case_text(c[k]->number, label[k], sizeof label[k]), &runs[k]);
        if (st)
            return st;
    }
    if (nrun == 2)
        snprintf(cs, sizeof cs, "cases %d and %d (grey)", c[0]->number, c[1]->number);
    else
        snprintf(cs, sizeof cs, "case %d", c[0]->number);
    footer(p, set, cs, foot, sizeof foot);
    hn_fig_motion_data d = {
        .model = p->r->model,
        .runs = runs,
        .nrun = nrun,
        .interval_ms = 25.0,
        .t_end_ms = 0.0,
        .footer = foot,
        .synthetic = set->synthetic,
        .estimated = p->estimated,
    };
    if (runs[0].n && runs[0].time_ms[runs[0].n - 1] < 250.0)
        d.t_end_ms = floor(runs[0].time_ms[runs[0].n - 1] / 25.0) * 25.0;
    return draw(p, hn_fig_motion_fn, &d);
}

static hn_status page_injury(pager *p, const hn_report_set *set, const hn_report_case *c)
{
    size_t n = c->nrow;
    const double *t = c->get(c->user_data, HN_TIME_COLUMN);
    if (!t)
        return hn_error(HN_ERR_INVALID, "case %d has no channel %s", c->number, HN_TIME_COLUMN);
    const hn_injury_result *ij = &c->result.injury;
    const hn_nkm_intercepts *ic = &ij->config.nkm;
    char foot[FOOTER_LEN], cs[32], cl[256], wl[160], nt[320], nl[160] = "";
    snprintf(cl, sizeof cl, "case %d · %s", c->number, set->name);
    footer(p, set, case_text(c->number, cs, sizeof cs), foot, sizeof foot);
    if (ij->nic_ok) {
        snprintf(wl, sizeof wl, "window end %.0f ms (%s)", ij->nic_end_ms,
                 ij->nic_end_rule == HN_NIC_END_CONTACT      ? "contact ends"
                 : ij->nic_end_rule == HN_NIC_END_RETRACTION ? "peak retraction, E"
                                                             : "cap, E");
        snprintf(nl, sizeof nl, "NIC(t), GTR 7: max %.2f at %.0f ms", ij->nic_max, ij->nic_t_ms);
    }
    snprintf(nt, sizeof nt,
             "N<sub>km</sub> · F<sub>x</sub> CFC 1000, M<sub>y</sub> CFC 600 · intercepts %.4g N, "
             "%.3g / %.3g N·m (%c)",
             ic->shear_N, ic->flexion_Nm, ic->extension_Nm, ic->tag ? ic->tag : '?');
    hn_fig_injury_data d = {
        .time_ms = t,
        .n = n,
        .nic = c->get(c->user_data, hn_channel_name(HN_CH_NIC)),
        .nic_bostrom = c->get(c->user_data, hn_channel_name(HN_CH_NIC_BOSTROM_OC)),
        .fx = c->get(c->user_data, hn_channel_name(HN_CH_UPPER_NECK_FX_CFC1000)),
        .fz = c->get(c->user_data, hn_channel_name(HN_CH_UPPER_NECK_FZ_CFC1000)),
        .my = c->get(c->user_data, hn_channel_name(HN_CH_UPPER_NECK_MY_CFC600)),
        .my_lc = c->get(c->user_data, hn_channel_name(HN_CH_LC_MY_CFC600)),
        .nkm = c->get(c->user_data, hn_channel_name(HN_CH_NKM)),
        .nic_t0_ms = ij->nic_ok ? ij->nic_t0_ms : 0,
        .nic_window_ms = ij->nic_ok ? ij->nic_end_ms : 0,
        .nic_window_label = wl,
        .nic_label = nl[0] ? nl : NULL,
        .nkm_title = nt,
        .case_label = cl,
        .footer = foot,
        .synthetic = set->input_synthetic || (set->input && hn_input_is_synthetic(set->input)),
        .estimated = p->estimated,
    };
    return draw(p, hn_fig_injury_fn, &d);
}

/* Fig. A1 for score channel j: the case at each stiffness scale. */
static hn_status page_sensitivity(pager *p, const hn_report_set *set, int j)
{
    const hn_report_sensitivity *sv = &set->sensitivity;
    const char *ch = hn_score_channel(j);
    const double *value[HN_REPORT_MAX_SCALES];
    for (int i = 0; i < sv->nscale; i++)
        value[i] = sv->get(sv->user_data[i], ch);
    const double *t = sv->get(sv->user_data[0], HN_TIME_COLUMN);
    size_t n = sv->nrow;
    const hn_corridor *cor = set->corridors ? hn_corridor_find(set->corridors, ch) : NULL;
    double *lo = NULL, *hi = NULL;
    if (cor) {
        size_t nc = (size_t)floor(fmin(cor->t1_ms, t[n - 1])) + 1;
        n = nc < n ? nc : n;
        lo = calloc(n, sizeof *lo), hi = calloc(n, sizeof *hi);
        if (!lo || !hi || hn_corridor_resample(set->corridors, cor, 1.0, n, lo, hi) != HN_OK) {
            free(lo), free(hi);
            lo = hi = NULL; /* the curves without the band */
            n = sv->nrow;
        }
    }
    char label[128], unit[32], cl[256], foot[FOOTER_LEN], cs[64];
    hn_report_channel_label(ch, label, sizeof label, unit, sizeof unit);
    snprintf(cl, sizeof cl, "case %d · %s", sv->case_number, set->name);
    snprintf(cs, sizeof cs, "case %d, stiffness scales varied", sv->case_number);
    footer(p, set, cs, foot, sizeof foot);
    hn_fig_sensitivity_data d = {
        .time_ms = t,
        .n = n,
        .ncurve = sv->nscale,
        .scale = sv->scale,
        .value = value,
        .lo = lo,
        .hi = hi,
        .corridor_label = set->corridor_label,
        .channel = label,
        .unit = unit,
        .case_label = cl,
        .footer = foot,
        .synthetic = set->synthetic,
        .estimated = p->estimated,
    };
    hn_status st = draw(p, hn_fig_sensitivity_fn, &d);
    free(lo);
    free(hi);
    return st;
}

static hn_status page_extra(pager *p, const hn_report_extra_page *e)
{
    const hn_report_set *set = e->set >= 0 ? &p->r->sets[e->set] : NULL;
    footer_with(p, set, e->cases ? e->cases : "", e->sources, e->footer, e->footer_len);
    return draw(p, e->fn, e->data);
}

/* Draw one page of the plan. */
static hn_status draw_page(pager *p, const hn_report_page *pg)
{
    const hn_report_set *set = pg->set >= 0 ? &p->r->sets[pg->set] : NULL;
    switch (pg->kind) {
    case HN_PAGE_TITLE: return page_title(p);
    case HN_PAGE_SUMMARY: return page_summary(p);
    case HN_PAGE_TORQUE: return page_torque(p);
    case HN_PAGE_TORQUE_LEVELS: return page_torque_levels(p);
    case HN_PAGE_DAMPING: return page_damping(p);
    case HN_PAGE_INPUT: return page_input(p, set);
    case HN_PAGE_CORRIDOR: return page_corridor(p, set, &set->cases[pg->case_index], pg->channel);
    case HN_PAGE_MAX_ERRORS:
    case HN_PAGE_EPS:
    case HN_PAGE_NORM_SCORES:
    case HN_PAGE_CHANNEL_ERRORS: return page_scores(p, set, pg->kind);
    case HN_PAGE_ISO: return page_iso(p, set);
    case HN_PAGE_MOTION: return page_motion(p, set, pg);
    case HN_PAGE_INJURY: return page_injury(p, set, &set->cases[pg->case_index]);
    case HN_PAGE_SENSITIVITY: return page_sensitivity(p, set, pg->channel);
    case HN_PAGE_EXTRA: return page_extra(p, &p->r->extra[pg->channel]);
    }
    return hn_error(HN_ERR_ARG, "report: page %s of unknown kind %d", pg->name, (int)pg->kind);
}

/* ---- the report --------------------------------------------------------------- */

static hn_status check(const hn_report *r)
{
    if (!r || !r->model || !r->pdf_path || !*r->pdf_path)
        return hn_error(HN_ERR_ARG, "report: needs a model and an output path");
    if (r->nset < 1 || r->nset > 4 || !r->sets)
        return hn_error(HN_ERR_ARG, "report: needs 1 to 4 sets of cases, not %d", r->nset);
    for (int s = 0; s < r->nset; s++) {
        const hn_report_set *set = &r->sets[s];
        if (set->ncase < 1 || set->ncase > HN_REPORT_MAX_CASES || !set->cases)
            return hn_error(HN_ERR_ARG, "report: set '%s' has %d cases (1 to %d)",
                            set->name ? set->name : "?", set->ncase, HN_REPORT_MAX_CASES);
        if (!set->corridors || !set->name || !set->png_prefix)
            return hn_error(HN_ERR_ARG, "report: set %d needs a name, a PNG prefix and corridors",
                            s);
        if (set->sensitivity.nscale < 0 || set->sensitivity.nscale > HN_REPORT_MAX_SCALES ||
            (set->sensitivity.nscale && !set->sensitivity.get))
            return hn_error(HN_ERR_ARG, "report: set '%s': 0 to %d sensitivity runs", set->name,
                            HN_REPORT_MAX_SCALES);
        for (int k = 0; k < set->ncase; k++)
            if (!set->cases[k].get || set->cases[k].nrow < 2)
                return hn_error(HN_ERR_ARG, "report: set '%s', case %d has no channels", set->name,
                                set->cases[k].number);
    }
    if (r->png_dir && access(r->png_dir, W_OK) != 0)
        return hn_error(HN_ERR_IO, "%s: cannot write PNGs there: %s", r->png_dir, strerror(errno));
    return HN_OK;
}

/* Draw every page of the plan into the PDF (and PNGs); the PDF is removed
 * on failure. */

hn_status hn_report_write(const hn_report *r, int *npages)
{
    hn_status st = check(r);
    hn_report_plan *plan = st ? NULL : calloc(1, sizeof *plan);
    if (!plan) {
        hn_outset_abort(r->set); /* the set is ours: nothing of it stays */
        return st ? st : hn_error(HN_ERR_NOMEM, "out of memory");
    }
    pager p = {.r = r, .plan = plan, .estimated = hn_fig_estimate_count(r->model) > 0};
    st = hn_report_plan_make(r, plan);
    char cal[PATH_MAX + 400];
    int ncal = hn_fig_calibrated_count(r->model);
    if (ncal) { /* pages that depend on the model's values say that some were fitted */
        char esc[PATH_MAX + 64];
        hn_fig_escape(hn_model_path(r->model), esc, sizeof esc, 0);
        snprintf(cal, sizeof cal,
                 "%d of the model's numbers are tagged C: fitted to corridors (%s: its header and "
                 "each value's comment name the data, objective and method); a fit is not a "
                 "validation on the data it was fitted to.",
                 ncal, esc);
        hn_fig_set_calibration_note(cal);
    }
    if (st == HN_OK) {
        p.npages = plan->npage;
        hn_doc_options o = {.pdf_path = r->pdf_path,
                            .png_dir = r->png_dir,
                            .png_dpi = r->png_dpi,
                            .what = "report",
                            .npages = p.npages,
                            .quiet = r->quiet,
                            .set = r->set};
        st = hn_doc_begin(&o, &p.doc); /* it takes the set over */
    } else
        hn_outset_abort(r->set);
    for (int k = 0; st == HN_OK && k < p.npages; k++)
        st = draw_page(&p, &plan->page[k]);
    st = hn_doc_finish(p.doc, st); /* the PNGs, index.txt, then the PDF */
    hn_fig_set_calibration_note(NULL);
    if (st == HN_OK && npages)
        *npages = p.npages;
    free(plan);
    return st;
}
