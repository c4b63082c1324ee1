/*
 * compare_report.c - the comparison PDF and PNGs (compare_report.h): the
 * page plan, each page's data built from an evaluated hn_compare, and the
 * drawing through surface.h. Figures: fig_compare.c (overlays,
 * anthropometry), fig_results.c (tables, ISO/TS 18571 bars).
 */
#include "compare_report.h"
#include "document.h"

#include "assess/corridor_label.h"
#include "base/base.h"
#include "fig_common.h"
#include "fig_compare.h"
#include "figures.h"
#include "report.h"
#include "io/csv.h"
#include "model/channels.h"
#include "model/injury.h"
#include "assess/score.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define FOOTER_LEN 2400
#define CELL 96

/* ---- the plan ------------------------------------------------------------------ */

typedef enum page_kind {
    PG_TITLE,
    PG_ANTHROPOMETRY,
    PG_SUMMARY,
    PG_KINEMATICS,
    PG_JOINTS,
    PG_LOADS,
    PG_INJURY,
    PG_PEAKS,
    PG_ISO,
    PG_INJURY_TABLE,
    PG_SCORES
} page_kind;

typedef struct page {
    page_kind kind;
    int set; /* -1: not a set's page */
    char stem[96];
    char title[160];
} page;

/* A set's PNG prefix: its load case name in [a-z0-9_], unique among the sets. */
static void set_stem(const hn_compare *c, int s, char *out, size_t len)
{
    const char *name = c->set[s].loadcase_name ? c->set[s].loadcase_name : "input";
    size_t o = 0;
    for (const char *p = name; *p && o + 1 < len && o < 40; p++)
        out[o++] = isalnum((unsigned char)*p) ? (char)tolower((unsigned char)*p) : '_';
    out[o] = '\0';
    for (int t = 0; t < s; t++) {
        const char *other = c->set[t].loadcase_name ? c->set[t].loadcase_name : "input";
        if (!strcmp(other, name)) {
            snprintf(out + o, len - o, "_%d", s + 1);
            break;
        }
    }
}

static int plan(const hn_compare *c, page *pg, int max)
{
    static const struct {
        page_kind kind;
        const char *stem, *title;
    } per_set[] = {
        {PG_SUMMARY, "summary", "summary and reading"},
        {PG_KINEMATICS, "kinematics", "head kinematics overlaid"},
        {PG_JOINTS, "joints", "joint angles overlaid"},
        {PG_LOADS, "neck_loads", "upper-neck loads overlaid"},
        {PG_INJURY, "injury", "NIC and Nkm overlaid"},
        {PG_PEAKS, "peaks", "peaks and differences from the first model"},
        {PG_ISO, "iso18571", "ISO/TS 18571 against the first model"},
        {PG_INJURY_TABLE, "injury_table", "injury criteria against thresholds"},
        {PG_SCORES, "scores", "scores against the corridors"},
    };
    int n = 0;
    if (n < max)
        pg[n++] = (page){PG_TITLE, -1, "compare_title", "models, case, load cases, sources"};
    if (n < max)
        pg[n++] = (page){PG_ANTHROPOMETRY, -1, "compare_anthropometry",
                         "anthropometry and torque-angle curves side by side"};
    for (int s = 0; s < c->nset; s++) {
        char prefix[64];
        set_stem(c, s, prefix, sizeof prefix);
        for (size_t k = 0; k < sizeof per_set / sizeof *per_set; k++) {
            if (per_set[k].kind == PG_SCORES && !c->set[s].corridors)
                continue;
            if (n == max)
                return -1;
            pg[n] = (page){per_set[k].kind, s, "", ""};
            snprintf(pg[n].stem, sizeof pg[n].stem, "compare_%s_%s", prefix, per_set[k].stem);
            snprintf(pg[n].title, sizeof pg[n].title, "%s: %s",
                     c->set[s].loadcase_name ? c->set[s].loadcase_name : "input", per_set[k].title);
            n++;
        }
    }
    return n;
}

/* ---- the pager ------------------------------------------------------------------ */

typedef struct pager {
    const hn_compare_report *r;
    const hn_compare *c;
    const page *pg;
    int npage, page; /* the plan; the page being drawn (0-based) */
    hn_document *doc;
    char estimate_note[600];                  /* "" if no model has estimates */
    const char *label[HN_COMPARE_MAX_MODELS]; /* escaped model names */
    char label_buf[HN_COMPARE_MAX_MODELS][HN_NAME_LEN * 2];
} pager;

static hn_status draw(pager *p, hn_figure_fn fn, void *data)
{
    const page *pg = &p->pg[p->page++];
    return hn_doc_page(p->doc, pg->stem, pg->title, fn, data);
}

/* snprintf into buf, cut at its end (vsnprintf: long paths are cut, not an error) */
static void setf(char *buf, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void setf(char *buf, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, len, fmt, ap);
    va_end(ap);
}

static const char *esc(const char *text, char *buf, size_t len)
{
    hn_fig_escape(text ? text : "—", buf, len, 0);
    return buf;
}

/* Is set s's page synthetic: its input or corridors? */
static int set_synthetic(const hn_compare_set *s)
{
    return s->input_synthetic || (s->corridors && s->corridors->synthetic);
}

/* The footer of the page being drawn: the models and their files, the case,
 * the set's load case, input and corridors (set -1: the title page, which
 * lists them; -2: a page of the model files' own numbers), page k of N. */
static void footer(const pager *p, int set, char *out, size_t len)
{
    const hn_compare *c = p->c;
    char e[PATH_MAX + 64];
    size_t o = 0;
    hn_appendf(out, len, &o, "models");
    for (int k = 0; k < c->nmodel; k++)
        hn_appendf(out, len, &o, "%s M%d %s (%s)", k ? "," : "", k + 1, p->label[k],
                   esc(hn_model_path(c->model[k]), e, sizeof e));
    hn_appendf(out, len, &o, " · case %d", c->case_number);
    if (set >= 0) {
        const hn_compare_set *s = &c->set[set];
        hn_appendf(out, len, &o, " · load case %s", esc(s->loadcase_name, e, sizeof e));
        hn_appendf(out, len, &o, " (%s)", esc(s->loadcase_path, e, sizeof e));
        hn_appendf(out, len, &o, " · input %s%s", esc(s->input_path, e, sizeof e),
                   s->input_synthetic ? " [SYNTHETIC]" : "");
        char lab[256];
        if (s->corridors)
            hn_appendf(out, len, &o, " · corridors %s%s", esc(s->corridors->path, e, sizeof e),
                       s->corridors->synthetic ? " [SYNTHETIC]" : "");
        if (s->corridors && hn_corridor_scaling_label(s->scaling_of, 0, lab, sizeof lab)[0])
            hn_appendf(out, len, &o, " (%s%s%s)", s->corridors->source,
                       s->corridors->source[0] ? ", " : "", esc(lab, e, sizeof e));
        if (!s->corridors)
            hn_appendf(out, len, &o, " · corridors: none (not scored)");
    } else if (set == -1) {
        hn_appendf(out, len, &o, " · load cases, inputs and corridors: listed above");
    } else {
        hn_appendf(out, len, &o,
                   " · load case, input, corridors: none (the model files' own numbers)");
    }
    hn_appendf(out, len, &o, " · headneck %s · page %d of %d", hn_version(), p->page + 1, p->npage);
}

static const char *fmt(char *out, size_t len, const char *format, double v)
{
    if (isfinite(v))
        snprintf(out, len, format, v);
    else
        snprintf(out, len, "n/a");
    return out;
}

/* A channel's peak of model k: the value, or at the run's end "≥ 80.05
 * (still rising at 250 ms)" (assess/score.h hn_peak_text). */
static const char *peak_cell(char *out, size_t len, const hn_compare_channel *ch, int k)
{
    if (!ch || !ch->present[k])
        return fmt(out, len, "%g", NAN);
    return hn_peak_text(ch->peak[k], ch->at_end[k], ch->peak_t_ms[k], out, len);
}

/* A table of CELL-sized strings: nrow × ncol cells and their pointers. */
typedef struct table {
    int nrow, ncol;
    char (*buf)[CELL];
    const char **cell;
} table;

static hn_status table_new(table *t, int nrow, int ncol)
{
    t->nrow = nrow, t->ncol = ncol;
    t->buf = calloc((size_t)nrow * (size_t)ncol, sizeof *t->buf);
    t->cell = calloc((size_t)nrow * (size_t)ncol, sizeof *t->cell);
    if (!t->buf || !t->cell) {
        free(t->buf), free(t->cell);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    for (int i = 0; i < nrow * ncol; i++)
        t->cell[i] = t->buf[i];
    return HN_OK;
}

static char *at(table *t, int r, int c) { return t->buf[r * t->ncol + c]; }

static void table_free(table *t)
{
    free(t->buf);
    free(t->cell);
}

/* Draw a table page, then free its table: the page's footer for `set` (as
 * footer() takes it), the models' estimate note; font_size 0 is the figure's own. */
static hn_status draw_table_page(pager *p, int set, table *t, const char *title, const char *note,
                                 double font_size, int synthetic)
{
    char foot[FOOTER_LEN];
    footer(p, set, foot, sizeof foot);
    hn_fig_table_data d = {
        .title = title,
        .cell = t->cell,
        .nrow = t->nrow,
        .ncol = t->ncol,
        .font_size = font_size,
        .note = note,
        .footer = foot,
        .synthetic = synthetic,
        .estimate_note = p->estimate_note[0] ? p->estimate_note : NULL,
    };
    hn_status st = draw(p, hn_fig_table_fn, &d);
    table_free(t);
    return st;
}

/* "M1 = female35 (reference), M2 = …" */
static void model_key(const pager *p, char *out, size_t len)
{
    size_t o = 0;
    for (int k = 0; k < p->c->nmodel; k++)
        hn_appendf(out, len, &o, "%sM%d = %s%s", k ? ", " : "", k + 1, p->label[k],
                   k ? "" : " (the reference)");
}

/* ---- pages ---------------------------------------------------------------------- */

static hn_status page_title(pager *p)
{
    const hn_compare *c = p->c;
    table t;
    hn_status st = table_new(&t, c->nmodel + 1, 8);
    if (st)
        return st;
    static const char *const head[8] = {"#",
                                        "model",
                                        "file",
                                        "description",
                                        "stature (cm)",
                                        "body mass (kg)",
                                        "case: flexion, s, c(t)",
                                        "numbers P / D / E (E or from E)"};
    for (int j = 0; j < 8; j++)
        snprintf(at(&t, 0, j), CELL, "%s", head[j]);
    int synthetic = 0;
    for (int s = 0; s < c->nset; s++)
        synthetic |= set_synthetic(&c->set[s]);
    for (int k = 0; k < c->nmodel; k++) {
        const hn_model *m = c->model[k];
        const hn_compare_anthropometry *a = &c->anthro[k];
        hn_case_info ci;
        hn_model_case_info(m, c->case_number, &ci);
        snprintf(at(&t, k + 1, 0), CELL, "M%d%s", k + 1, k ? "" : " (ref.)");
        snprintf(at(&t, k + 1, 1), CELL, "%s", p->label[k]);
        hn_fig_escape(hn_model_path(m), at(&t, k + 1, 2), CELL, 44);
        hn_fig_escape(hn_model_description(m), at(&t, k + 1, 3), CELL, 40);
        fmt(at(&t, k + 1, 4), CELL, "%.4g", a->stature_cm);
        fmt(at(&t, k + 1, 5), CELL, "%.4g", a->body_mass_kg);
        snprintf(at(&t, k + 1, 6), CELL, "%.0f°, %.4g, no. %d", ci.initial_flexion_rad / HN_DEG,
                 ci.stiffness_scale, ci.damping_function);
        snprintf(at(&t, k + 1, 7), CELL, "%d / %d / %d (%d)", hn_model_param_tag_count(m, 'P'),
                 hn_model_param_tag_count(m, 'D'), hn_model_param_tag_count(m, 'E'), a->estimated);
    }
    char note[6000], e[PATH_MAX + 64], date[64];
    if (p->r->date)
        snprintf(date, sizeof date, "%s", p->r->date);
    else {
        time_t now = time(NULL);
        strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
    }
    size_t o = 0;
    hn_appendf(
        note, sizeof note, &o,
        "<b>Case %d</b> of every model: the same scenario (initial flexion, and each model's own "
        "stiffness scale s and damping function, as its file defines case %d).",
        c->case_number, c->case_number);
    for (int s = 0; s < c->nset; s++) {
        const hn_compare_set *set = &c->set[s];
        hn_appendf(note, sizeof note, &o, " <b>Load case %d</b>: %s", s + 1,
                   esc(set->loadcase_name, e, sizeof e));
        hn_appendf(note, sizeof note, &o, " (%s)", esc(set->loadcase_path, e, sizeof e));
        hn_appendf(note, sizeof note, &o, "; input %s%s; corridors ",
                   esc(set->input_path, e, sizeof e),
                   set->input_synthetic ? " (SYNTHETIC)" : " (measured)");
        char lab[2048];
        if (set->corridors)
            hn_appendf(note, sizeof note, &o, "%s%s", esc(set->corridors->path, e, sizeof e),
                       set->corridors->synthetic
                           ? " (SYNTHETIC: a virtual population, not volunteers)"
                           : "");
        if (set->corridors && hn_corridor_scaling_label(set->scaling_of, 0, lab, sizeof lab)[0])
            hn_appendf(note, sizeof note, &o, " (%s)", esc(lab, e, sizeof e));
        if (set->corridors)
            hn_appendf(note, sizeof note, &o, ".");
        else
            hn_appendf(note, sizeof note, &o, "none (the models are not scored).");
    }
    char run[160]; /* how every run integrated; each model's control is on its tables */
    if (hn_compare_run_text(c, run, sizeof run)[0])
        hn_appendf(note, sizeof note, &o, " <b>Runs</b>: %s.", esc(run, e, sizeof e));
    hn_appendf(
        note, sizeof note, &o,
        " <b>Reading the comparison</b>: M1 is the reference. Every difference is a model's "
        "peak minus M1's, and every ISO/TS 18571 rating rates a model's curve against M1's "
        "over the whole run (1 ms samples, resampled to 10 kHz). A peak is the sample of "
        "largest |value| (signed); one within 2 ms of the run's end is printed ≥ X (still "
        "rising): it is where the run stopped, not a peak. NIC as UNECE GTR 7 and Euro NCAP "
        "define it (T1 and head CG x accelerations along their own axes, CFC 60) over [T0, "
        "the window's end], each model's window on its injury table, against 15 m²/s² and "
        "the proposed female %.0f m²/s²; Nkm from the CFC 1000 shear force and CFC 600 "
        "moment with each model file's own intercepts (named on the injury table), against "
        "1. Tags: P published (the paper, or the cited source), D derived (a scaled file tags "
        "its scaled numbers D with the factor and the source's tag), E estimate. headneck "
        "%s, %s.",
        HN_NIC_THRESHOLD_FEMALE, hn_version(), esc(date, e, sizeof e));
    char title[600];
    size_t to = 0;
    hn_appendf(title, sizeof title, &to, "Model comparison, case %d:", c->case_number);
    for (int k = 0; k < c->nmodel; k++)
        hn_appendf(title, sizeof title, &to, "%s %s", k ? "," : "", p->label[k]);
    return draw_table_page(p, -1, &t, title, note, 0, synthetic);
}

static hn_status page_anthropometry(pager *p)
{
    const hn_compare *c = p->c;
    enum { NROW = 15 };
    table t;
    hn_status st = table_new(&t, NROW, c->nmodel + 1);
    if (st)
        return st;
    static const char *const rows[NROW] = {"quantity",
                                           "stature (cm)",
                                           "body mass (kg)",
                                           "head mass (kg)",
                                           "head pitch inertia (kg·m²)",
                                           "neck mass, 7 discs (kg)",
                                           "head-to-neck mass ratio",
                                           "neck circumference (cm)",
                                           "case stiffness scale s",
                                           "spring torque at +5° (N·m; joints' mean)",
                                           "spring torque at −5° (N·m; joints' mean)",
                                           "head mass ÷ torque at +5° (kg/(N·m))",
                                           "damping c(0) (N·m·s/rad)",
                                           "damping max c(t) (N·m·s/rad)",
                                           "numbers E or from E"};
    for (int r = 0; r < NROW; r++)
        snprintf(at(&t, r, 0), CELL, "%s", rows[r]);
    double scale[HN_COMPARE_MAX_MODELS];
    for (int k = 0; k < c->nmodel; k++) {
        const hn_compare_anthropometry *a = &c->anthro[k];
        int j = k + 1;
        snprintf(at(&t, 0, j), CELL, "M%d %s", j, p->label[k]);
        fmt(at(&t, 1, j), CELL, "%.4g", a->stature_cm);
        fmt(at(&t, 2, j), CELL, "%.4g", a->body_mass_kg);
        fmt(at(&t, 3, j), CELL, "%.3f", a->head_mass_kg);
        fmt(at(&t, 4, j), CELL, "%.5f", a->head_inertia_kgm2);
        fmt(at(&t, 5, j), CELL, "%.3f", a->neck_mass_kg);
        fmt(at(&t, 6, j), CELL, "%.2f", a->head_neck_mass_ratio);
        fmt(at(&t, 7, j), CELL, "%.2f", a->neck_circumference_cm);
        fmt(at(&t, 8, j), CELL, "%.4g", a->stiffness_scale);
        fmt(at(&t, 9, j), CELL, "%.3f", a->torque_flex_Nm);
        fmt(at(&t, 10, j), CELL, "%.3f", a->torque_ext_Nm);
        fmt(at(&t, 11, j), CELL, "%.2f", a->head_mass_kg / a->torque_flex_Nm);
        fmt(at(&t, 12, j), CELL, "%.3f", a->damping_c0);
        fmt(at(&t, 13, j), CELL, "%.3f", a->damping_cmax);
        snprintf(at(&t, 14, j), CELL, "%d", a->estimated);
        scale[k] = a->stiffness_scale;
    }
    char note[1600], key[600], foot[FOOTER_LEN];
    model_key(p, key, sizeof key);
    setf(note, sizeof note,
         "%s. As each model file compiles them: the head body; the neck = the seven discs "
         "C1–C7; neck circumference = 2π × the disc radius; spring torque s·M(θ) of one joint "
         "at case %d's stiffness scale s, model frame (flexion positive), with the end stop "
         "past the range of motion; damping c(t) of case %d's function over 0–250 ms. A "
         "model scaled from a male by dimensional analysis keeps the male's proportions: "
         "compare its head-to-neck mass ratio and its head mass per unit torque with M1's.",
         key, c->case_number, c->case_number);
    footer(p, -2, foot, sizeof foot);
    hn_fig_anthropometry_data d = {
        .title = "Anthropometry and joint properties side by side",
        .cell = t.cell,
        .nrow = t.nrow,
        .ncol = t.ncol,
        .nmodel = c->nmodel,
        .model = c->model,
        .scale = scale,
        .label = p->label,
        .angle_mark_deg = HN_COMPARE_STIFFNESS_DEG,
        .note = note,
        .footer = foot,
        .estimate_note = p->estimate_note[0] ? p->estimate_note : NULL,
    };
    st = draw(p, hn_fig_anthropometry_fn, &d);
    table_free(&t);
    return st;
}

/* The label and unit of a channel ("Head angle rel. T1", "°"). */
static const char *loadcase_of(const hn_compare_set *s)
{
    return s->loadcase_name ? s->loadcase_name : "the given input";
}

typedef struct overlay_buf overlay_buf;
static void overlay_fill(pager *p, int si, const char *what, const char *const *names, int nname,
                         overlay_buf *b, hn_fig_overlay_data *d);
static hn_status page_summary_draw(pager *p, int si, const char *const *cell, int nrow, int ncol,
                                   const char *note);

static hn_status page_summary(pager *p, int si)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    int ncol = s->corridors ? 12 : 10;
    table t;
    hn_status st = table_new(&t, c->nmodel + 1, ncol);
    if (st)
        return st;
    static const char *const head[12] = {"#",
                                         "model",
                                         "head rel. T1 peak (°)",
                                         "at (ms)",
                                         "Δ vs M1 (°)",
                                         "head x peak (mm)",
                                         "at (ms)",
                                         "NIC<sub>max</sub> (m²/s²)",
                                         "Nkm<sub>max</sub>",
                                         "ISO R head rel. T1 vs M1",
                                         "ISO R vs corridor mean",
                                         "S (Eq. 6)"};
    for (int j = 0; j < ncol; j++)
        snprintf(at(&t, 0, j), CELL, "%s", head[j]);
    int rel = hn_compare_find_channel(s, hn_channel_name(HN_CH_HEAD_REL_T1));
    int hx = hn_compare_find_channel(s, hn_channel_name(HN_CH_HEAD_X));
    for (int k = 0; k < c->nmodel; k++) {
        int r = k + 1;
        snprintf(at(&t, r, 0), CELL, "M%d", r);
        snprintf(at(&t, r, 1), CELL, "%s", p->label[k]);
        double nan = NAN;
        const hn_compare_channel *cr = rel >= 0 ? &s->chan[rel] : NULL,
                                 *cx = hx >= 0 ? &s->chan[hx] : NULL;
        peak_cell(at(&t, r, 2), CELL, cr, k);
        fmt(at(&t, r, 3), CELL, "%.0f", cr ? cr->peak_t_ms[k] : nan);
        fmt(at(&t, r, 4), CELL, "%+.2f",
            cr && !cr->at_end[k] && !cr->at_end[0] ? cr->diff[k] : nan);
        peak_cell(at(&t, r, 5), CELL, cx, k);
        fmt(at(&t, r, 6), CELL, "%.0f", cx ? cx->peak_t_ms[k] : nan);
        fmt(at(&t, r, 7), CELL, "%.3g", s->injury[k].nic_max_m2ps2);
        if (isfinite(s->injury[k].nkm_max) && s->injury[k].nkm_quadrant >= 0)
            snprintf(at(&t, r, 8), CELL, "%.3f %s", s->injury[k].nkm_max,
                     hn_nkm_quadrant_name(s->injury[k].nkm_quadrant));
        else
            snprintf(at(&t, r, 8), CELL, "n/a");
        if (cr && cr->iso_ok[k])
            snprintf(at(&t, r, 9), CELL, "%.3f %s", cr->iso[k].R, cr->iso[k].grade);
        else
            snprintf(at(&t, r, 9), CELL, "n/a");
        if (s->corridors) {
            const hn_case_result *sc = &s->score[k];
            snprintf(at(&t, r, 10), CELL, "n/a");
            for (int j = 0; j < sc->nchan; j++)
                if (!strcmp(sc->channel[j], hn_channel_name(HN_CH_HEAD_REL_T1)))
                    snprintf(at(&t, r, 10), CELL, "%.3f %s", sc->iso[j].R, sc->iso[j].grade);
            fmt(at(&t, r, 11), CELL, "%.3g", sc->scores.S);
        }
    }
    char note[HN_COMPARE_READING_LEN * 2 + 600], reading[HN_COMPARE_READING_LEN * 2], key[600];
    hn_fig_escape(s->reading, reading, sizeof reading, 0);
    model_key(p, key, sizeof key);
    setf(note, sizeof note,
         "<b>Reading.</b> %s\n\n%s. Peaks over the whole run (0–%zu ms); ≥ X: still "
         "rising at the run's end, no peak; Δ = the model's peak minus M1's (n/a where "
         "either is the run's end); ISO/TS 18571 R of the model's curve against M1's over the same "
         "interval (1.000 for M1 itself).%s",
         reading, key, s->n ? s->n - 1 : 0,
         s->corridors ? " Corridor columns: ISO R of head angle rel. T1 against the corridor "
                        "mean, and S of Eqs. (1)–(6) (n/a when the corridors lack one of "
                        "head x, z, angle, angle rel. T1)."
                      : "");
    st = page_summary_draw(p, si, t.cell, t.nrow, t.ncol, note);
    table_free(&t);
    return st;
}

/* The panels, labels and page furniture of an overlay of the given channels. */
struct overlay_buf {
    hn_fig_overlay_panel panel[HN_FIG_OVERLAY_MAX_PANELS];
    char label[HN_FIG_OVERLAY_MAX_PANELS][128], ylab[HN_FIG_OVERLAY_MAX_PANELS][160];
    char thr[3][64], title[300], foot[FOOTER_LEN];
};

static void overlay_fill(pager *p, int si, const char *what, const char *const *names, int nname,
                         overlay_buf *b, hn_fig_overlay_data *d)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    int np = 0;
    for (int i = 0; i < nname && np < HN_FIG_OVERLAY_MAX_PANELS; i++) {
        hn_fig_overlay_panel *q = &b->panel[np];
        memset(q, 0, sizeof *q);
        char unit[32];
        hn_report_channel_label(names[i], b->label[np], sizeof b->label[np], unit, sizeof unit);
        setf(b->ylab[np], sizeof b->ylab[np], unit[0] ? "%s (%s)" : "%s%s", b->label[np], unit);
        q->title = b->label[np];
        q->y_label = b->ylab[np];
        for (int k = 0; k < c->nmodel; k++) {
            const hn_compare_run *r = &s->run[k];
            q->value[k] = r->get(r->user_data, names[i]);
        }
        if (!strcmp(names[i], hn_channel_name(HN_CH_NIC))) {
            snprintf(b->thr[0], sizeof b->thr[0], "%.0f m²/s² (NIC threshold)", HN_NIC_THRESHOLD);
            snprintf(b->thr[1], sizeof b->thr[1], "%.0f m²/s² (female, ADSEAT −20%%)",
                     HN_NIC_THRESHOLD_FEMALE);
            q->nref = 2;
            q->ref[0] = HN_NIC_THRESHOLD, q->ref[1] = HN_NIC_THRESHOLD_FEMALE;
            q->ref_label[0] = b->thr[0], q->ref_label[1] = b->thr[1];
            q->mark_x = s->injury[0].r.nic_ok ? s->injury[0].r.nic_end_ms : NAN;
            q->mark_label = "M1's NIC window end";
        } else if (!strcmp(names[i], hn_channel_name(HN_CH_NKM))) {
            snprintf(b->thr[2], sizeof b->thr[2], "1.0 (Nkm threshold)");
            q->nref = 1;
            q->ref[0] = 1.0;
            q->ref_label[0] = b->thr[2];
        }
        np++;
    }
    char e[160];
    setf(b->title, sizeof b->title, "%s · %s · case %d", what, esc(loadcase_of(s), e, sizeof e),
         c->case_number);
    footer(p, si, b->foot, sizeof b->foot);
    *d = (hn_fig_overlay_data){
        .title = b->title,
        .time_ms = s->run[0].get(s->run[0].user_data, HN_TIME_COLUMN),
        .n = s->n,
        .ncurve = c->nmodel,
        .curve_label = p->label,
        .npanel = np,
        .panel = b->panel,
        .footer = b->foot,
        .synthetic = set_synthetic(s),
        .estimate_note = p->estimate_note[0] ? p->estimate_note : NULL,
    };
}

/* The summary page: its table and reading, with head angle rel. T1 and
 * head CG x overlaid below. */
static hn_status page_summary_draw(pager *p, int si, const char *const *cell, int nrow, int ncol,
                                   const char *note)
{
    const char *names[2] = {hn_channel_name(HN_CH_HEAD_REL_T1), hn_channel_name(HN_CH_HEAD_X)};
    overlay_buf b;
    hn_fig_compare_summary_data d = {.cell = cell, .nrow = nrow, .ncol = ncol, .note = note};
    overlay_fill(p, si, "Summary and reading", names, 2, &b, &d.overlay);
    return draw(p, hn_fig_compare_summary_fn, &d);
}

/* An overlay page of the given channels (up to 8). */
static hn_status page_overlay(pager *p, int si, const char *what, const char *const *names,
                              int nname)
{
    overlay_buf b;
    hn_fig_overlay_data d;
    overlay_fill(p, si, what, names, nname, &b, &d);
    return draw(p, hn_fig_overlay_fn, &d);
}

static hn_status page_kinematics(pager *p, int si)
{
    const char *names[5] = {hn_channel_name(HN_CH_HEAD_REL_T1), hn_channel_name(HN_CH_HEAD_X),
                            hn_channel_name(HN_CH_HEAD_Z), hn_channel_name(HN_CH_HEAD_THETA),
                            hn_channel_name(HN_CH_HEAD_X_REL_T1)};
    return page_overlay(p, si, "Head kinematics (sled frame, from t = 0)", names, 5);
}

static hn_status page_joints(pager *p, int si)
{
    const hn_model *m = p->c->model[0];
    char buf[HN_FIG_OVERLAY_MAX_PANELS][HN_NAME_LEN];
    const char *names[HN_FIG_OVERLAY_MAX_PANELS];
    int n = 0;
    for (int j = hn_model_joint_count(m) - 1; j >= 0 && n < HN_FIG_OVERLAY_MAX_PANELS; j--, n++)
        names[n] =
            hn_channel_name_of(HN_CH_JOINT_ANGLE, hn_model_joint_name(m, j), buf[n], sizeof buf[n]);
    return page_overlay(p, si, "Joint angles (extension +, from the neutral posture)", names, n);
}

static hn_status page_loads(pager *p, int si)
{
    const char *names[3] = {hn_channel_name(HN_CH_UPPER_NECK_FX_CFC1000),
                            hn_channel_name(HN_CH_UPPER_NECK_FZ_CFC1000),
                            hn_channel_name(HN_CH_UPPER_NECK_MY_CFC600)};
    return page_overlay(p, si,
                        "Upper-neck loads, forces CFC 1000, moment CFC 600 (SAE J211-1: Fz + "
                        "tension, My + flexion)",
                        names, 3);
}

static hn_status page_injury(pager *p, int si)
{
    const char *names[2] = {hn_channel_name(HN_CH_NIC), hn_channel_name(HN_CH_NKM)};
    return page_overlay(p, si,
                        "NIC (UNECE GTR 7: CFC 60 accelerations) and Nkm (Schmitt et al. 2002; "
                        "CFC 1000 / 600 loads, each model's intercepts)",
                        names, 2);
}

static hn_status page_peaks(pager *p, int si)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    int ncol = 3 + 5 * (c->nmodel - 1);
    table t;
    hn_status st = table_new(&t, s->nchan + 1, ncol);
    if (st)
        return st;
    snprintf(at(&t, 0, 0), CELL, "channel");
    snprintf(at(&t, 0, 1), CELL, "M1 peak");
    snprintf(at(&t, 0, 2), CELL, "at (ms)");
    for (int k = 1; k < c->nmodel; k++) {
        int j = 3 + 5 * (k - 1);
        snprintf(at(&t, 0, j), CELL, "M%d peak", k + 1);
        snprintf(at(&t, 0, j + 1), CELL, "at (ms)");
        snprintf(at(&t, 0, j + 2), CELL, "Δ");
        snprintf(at(&t, 0, j + 3), CELL, "Δ %%");
        snprintf(at(&t, 0, j + 4), CELL, "ISO R");
    }
    for (int i = 0; i < s->nchan; i++) {
        const hn_compare_channel *ch = &s->chan[i];
        int r = i + 1;
        hn_report_channel_short(ch->name, at(&t, r, 0), CELL);
        peak_cell(at(&t, r, 1), CELL, ch, 0);
        fmt(at(&t, r, 2), CELL, "%.0f", ch->peak_t_ms[0]);
        for (int k = 1; k < c->nmodel; k++) {
            int j = 3 + 5 * (k - 1), ends = ch->at_end[k] || ch->at_end[0];
            peak_cell(at(&t, r, j), CELL, ch, k);
            fmt(at(&t, r, j + 1), CELL, "%.0f", ch->peak_t_ms[k]);
            fmt(at(&t, r, j + 2), CELL, "%+.3g", ends ? NAN : ch->diff[k]);
            fmt(at(&t, r, j + 3), CELL, "%+.1f", ends ? NAN : 100.0 * ch->diff_rel[k]);
            fmt(at(&t, r, j + 4), CELL, "%.3f", ch->iso_ok[k] ? ch->iso[k].R : NAN);
        }
    }
    char note[1200], key[600], title[300], e[160];
    model_key(p, key, sizeof key);
    setf(
        note, sizeof note,
        "%s. Peak: the sample of largest |value| over 0–%zu ms, signed, in the channel's "
        "unit; ≥ X (still rising): the largest value lies at the run's end, so it is no "
        "peak; Δ = peak − M1's peak, Δ %% = Δ / |M1's peak|, n/a where either is the run's "
        "end (a difference of truncations); loads filtered as their labels say; ISO R: ISO/TS 18571 rating of "
        "the model's whole curve against M1's (excellent > 0.94, good > 0.80, fair > 0.58). "
        "Angles: extension positive; upper-neck loads: SAE J211-1 (Fx + forward on the "
        "head, Fz + tension, My + flexion).",
        key, s->n ? s->n - 1 : 0);
    setf(title, sizeof title, "Peaks, differences from M1 and ISO/TS 18571 against M1 · %s",
         esc(loadcase_of(s), e, sizeof e));
    return draw_table_page(p, si, &t, title, note, 8.0, set_synthetic(s));
}

static hn_status page_iso(pager *p, int si)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    int nch = s->nchan < HN_AXES_MAX_CATEGORIES ? s->nchan : HN_AXES_MAX_CATEGORIES;
    int nm = c->nmodel - 1;
    char chl[HN_AXES_MAX_CATEGORIES][128];
    const char *channels[HN_AXES_MAX_CATEGORIES], *models[HN_COMPARE_MAX_MODELS];
    double score[HN_AXES_MAX_CATEGORIES * HN_COMPARE_MAX_MODELS];
    char ml[HN_COMPARE_MAX_MODELS][HN_NAME_LEN * 2 + 48];
    for (int j = 0; j < nch; j++) {
        hn_report_channel_short(s->chan[j].name, chl[j], sizeof chl[j]);
        channels[j] = chl[j];
        for (int k = 1; k < c->nmodel; k++)
            score[j * nm + k - 1] = s->chan[j].iso_ok[k] ? s->chan[j].iso[k].R : NAN;
    }
    for (int k = 1; k < c->nmodel; k++) { /* which model and which body size */
        snprintf(ml[k - 1], sizeof ml[k - 1], "M%d %s (%.4g cm, %.4g kg)", k + 1, p->label[k],
                 c->anthro[k].stature_cm, c->anthro[k].body_mass_kg);
        models[k - 1] = ml[k - 1];
    }
    char title[300], e[160], foot[FOOTER_LEN];
    setf(title, sizeof title, "ISO/TS 18571 rating of each model's curve against M1 (%s) · %s",
         p->label[0], esc(loadcase_of(s), e, sizeof e));
    footer(p, si, foot, sizeof foot);
    hn_fig_iso_data d = {
        .title = title,
        .nchannel = nch,
        .ncase = nm,
        .channel_label = channels,
        .case_label = models,
        .score = score,
        .footer = foot,
        .synthetic = set_synthetic(s),
        .estimated = p->estimate_note[0] != '\0',
        .estimate_note = p->estimate_note[0] ? p->estimate_note : NULL,
    };
    return draw(p, hn_fig_iso_fn, &d);
}

/* One model's row of the injury table. */
static void injury_row(const pager *p, const hn_compare_set *s, table *t, int k)
{
    const hn_compare_injury *ij = &s->injury[k];
    const hn_injury_result *x = &ij->r;
    int r = k + 1;
    snprintf(at(t, r, 0), CELL, "M%d", r);
    snprintf(at(t, r, 1), CELL, "%s", p->label[k]);
    /* ≥: a largest value at the run's or its window's end, no peak (it
     * marked none, though its help says so) */
    fmt(at(t, r, 2), CELL, x->nic_at_window_end ? "≥ %.3g" : "%.3g", ij->nic_max_m2ps2);
    fmt(at(t, r, 3), CELL, "%.0f", ij->nic_t_ms);
    int record_end =
        x->nic_end_rule == HN_NIC_END_CAP && x->nic_end_ms < x->nic_t0_ms + HN_NIC_CAP_MS - 1e-6;
    if (x->nic_ok)
        snprintf(at(t, r, 4), CELL, "%.0f–%.0f%s", x->nic_t0_ms, x->nic_end_ms,
                 x->nic_end_rule == HN_NIC_END_RETRACTION ? " (retraction)"
                 : record_end                             ? " (the run's end)"
                 : x->nic_end_rule == HN_NIC_END_CAP      ? " (cap)"
                                                          : " (contact)");
    else
        snprintf(at(t, r, 4), CELL, "n/a");
    snprintf(at(t, r, 5), CELL, "%s / %s",
             !isfinite(ij->nic_max_m2ps2)            ? "n/a"
             : ij->nic_max_m2ps2 >= HN_NIC_THRESHOLD ? "<b>exceeds</b>"
                                                     : "below",
             !isfinite(ij->nic_max_m2ps2)                   ? "n/a"
             : ij->nic_max_m2ps2 >= HN_NIC_THRESHOLD_FEMALE ? "<b>exceeds</b>"
                                                            : "below");
    if (x->bostrom_ok)
        snprintf(at(t, r, 6), CELL, "%s%.3g at %.0f", x->bostrom_at_end ? "≥ " : "", x->bostrom_max,
                 x->bostrom_t_ms);
    else
        snprintf(at(t, r, 6), CELL, "n/a");
    if (x->nkm_ok)
        snprintf(at(t, r, 7), CELL, "%s%.3f %s", x->nkm_at_end ? "≥ " : "", ij->nkm_max,
                 hn_nkm_quadrant_name(ij->nkm_quadrant));
    else
        snprintf(at(t, r, 7), CELL, "n/a");
    fmt(at(t, r, 8), CELL, "%.0f", ij->nkm_t_ms);
    snprintf(at(t, r, 9), CELL, "%s",
             !isfinite(ij->nkm_max) ? "n/a"
             : ij->nkm_max >= 1.0   ? "<b>exceeds</b>"
                                    : "below");
    const hn_nkm_intercepts *ic = &x->config.nkm;
    snprintf(at(t, r, 10), CELL, "%.4g / %.3g / %.3g (%c)", ic->shear_N, ic->flexion_Nm,
             ic->extension_Nm, ic->tag ? ic->tag : '?');
    const char *load[3] = {hn_channel_name(HN_CH_UPPER_NECK_FX_CFC1000),
                           hn_channel_name(HN_CH_UPPER_NECK_FZ_CFC1000),
                           hn_channel_name(HN_CH_UPPER_NECK_MY_CFC600)};
    for (int q = 0; q < 3; q++) {
        int ci = hn_compare_find_channel(s, load[q]);
        if (ci >= 0 && s->chan[ci].present[k])
            snprintf(at(t, r, 11 + q), CELL, "%s%.4g at %.0f", /* at the end: a bound */
                     !s->chan[ci].at_end[k]      ? ""
                     : s->chan[ci].peak[k] < 0.0 ? "≤ " /* still falling */
                                                 : "≥ ",
                     s->chan[ci].peak[k], s->chan[ci].peak_t_ms[k]);
        else
            snprintf(at(t, r, 11 + q), CELL, "n/a");
    }
}

static hn_status page_injury_table(pager *p, int si)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    enum { NCOL = 14 };
    table t;
    hn_status st = table_new(&t, c->nmodel + 1, NCOL);
    if (st)
        return st;
    char h15[48];
    snprintf(h15, sizeof h15, "vs %.0f / %.0f (female)", HN_NIC_THRESHOLD, HN_NIC_THRESHOLD_FEMALE);
    const char *head[NCOL] = {"#",
                              "model",
                              "NIC<sub>max</sub> (m²/s²)",
                              "at (ms)",
                              "window (ms)",
                              h15,
                              "Boström NIC, OC (m²/s², ms)",
                              "Nkm<sub>max</sub>",
                              "at (ms)",
                              "vs 1",
                              "intercepts N / N·m / N·m (tag)",
                              "peak F<sub>x</sub> CFC 1000 (N)",
                              "peak F<sub>z</sub> CFC 1000 (N)",
                              "peak M<sub>y</sub> CFC 600 (N·m)"};
    for (int j = 0; j < NCOL; j++)
        snprintf(at(&t, 0, j), CELL, "%s", head[j]);
    for (int k = 0; k < c->nmodel; k++)
        injury_row(p, s, &t, k);
    char note[2400], key[600], title[300], e[160];
    model_key(p, key, sizeof key);
    setf(note, sizeof note,
         "%s. <b>NIC</b>(t) = 0.2 m · a<sub>rel</sub> + v<sub>rel</sub>² as UNECE GTR 7 and the "
         "Euro NCAP whiplash protocol define it: a<sub>rel</sub> = T1 x minus head CG x "
         "acceleration, each along its own body-fixed x axis, both CFC 60 (the GTR 7 text); "
         "NIC<sub>max</sub> over [T0, window end]: T0 the onset of the sled acceleration (the "
         "run's t = 0, GTR 7's T = 0); the window ends at head-restraint contact's end where a "
         "run has contact, else at the peak of head retraction relative to T1, capped at %.0f "
         "ms (the project's rule, E: no head restraint here). Against %.0f m²/s² (Boström et "
         "al. 1996) and the proposed female %.0f m²/s² (ADSEAT, 20 %% lower). <b>Boström's</b> "
         "original form (T1 minus the head at OC, both along the sled's horizontal x, CFC 60, "
         "0–%.0f ms) beside it. <b>Nkm</b> = |F<sub>x</sub>|/F<sub>int</sub> + "
         "|M<sub>y</sub>|/M<sub>int</sub> (Schmitt et al. 2002) from the upper-neck shear force "
         "at CFC 1000 and moment at CFC 600 (SAE J211-1's neck classes) at OC, with each model "
         "file's own intercepts (shear / flexion / extension and their tag: P published, D "
         "derived, E estimate), against 1; quadrant N(F|E)(A|P). Upper-neck peaks over the "
         "whole run (SAE J211-1 polarity). ≥ X: the largest value lies at the end of the run "
         "(or of NIC's window), where the curve may still be rising: no peak.",
         key, HN_NIC_CAP_MS, HN_NIC_THRESHOLD, HN_NIC_THRESHOLD_FEMALE, HN_NIC_BOSTROM_WINDOW_MS);
    setf(title, sizeof title, "Injury criteria against their thresholds · %s · case %d",
         esc(loadcase_of(s), e, sizeof e), c->case_number);
    return draw_table_page(p, si, &t, title, note, 0, set_synthetic(s));
}

#define SCORE_MAX_CHANNEL_ROWS 24

static hn_status page_scores(pager *p, int si)
{
    const hn_compare *c = p->c;
    const hn_compare_set *s = &c->set[si];
    const hn_case_result *r0 = &s->score[0];
    int nch = r0->nchan < SCORE_MAX_CHANNEL_ROWS ? r0->nchan : SCORE_MAX_CHANNEL_ROWS;
    int ncol = 1 + 2 * c->nmodel;
    table t;
    hn_status st = table_new(&t, 1 + 5 + nch, ncol);
    if (st)
        return st;
    snprintf(at(&t, 0, 0), CELL, "quantity");
    for (int k = 0; k < c->nmodel; k++) {
        snprintf(at(&t, 0, 1 + 2 * k), CELL, "M%d max |e|", k + 1);
        snprintf(at(&t, 0, 2 + 2 * k), CELL, "M%d ISO R", k + 1);
    }
    static const char *const srow[5] = {"ε<sub>T</sub> (mm/ms)", "ε<sub>R</sub> (°/ms)",
                                        "S<sub>T</sub>", "S<sub>R</sub>",
                                        "S = S<sub>T</sub> + S<sub>R</sub>"};
    for (int q = 0; q < 5; q++) {
        snprintf(at(&t, 1 + q, 0), CELL, "%s", srow[q]);
        for (int k = 0; k < c->nmodel; k++) {
            const hn_scores *sc = &s->score[k].scores;
            double v[5] = {sc->eps_T, sc->eps_R, sc->S_T, sc->S_R, sc->S};
            fmt(at(&t, 1 + q, 1 + 2 * k), CELL, "%.4g", v[q]);
            snprintf(at(&t, 1 + q, 2 + 2 * k), CELL, "–"); /* no rating (and no empty cell:
                                                              Pango measures "" oddly in PNGs) */
        }
    }
    for (int j = 0; j < nch; j++) {
        int r = 6 + j;
        char sh[160];
        hn_report_channel_short(r0->channel[j], sh, sizeof sh);
        setf(at(&t, r, 0), CELL, "%s", sh);
        for (int k = 0; k < c->nmodel; k++) {
            const hn_case_result *rk = &s->score[k];
            snprintf(at(&t, r, 1 + 2 * k), CELL, "n/a");
            snprintf(at(&t, r, 2 + 2 * k), CELL, "n/a");
            for (int i = 0; i < rk->nchan; i++)
                if (!strcmp(rk->channel[i], r0->channel[j])) {
                    fmt(at(&t, r, 1 + 2 * k), CELL, "%.4g", rk->max_abs_error[i]);
                    fmt(at(&t, r, 2 + 2 * k), CELL, "%.3f", rk->iso[i].R);
                }
        }
    }
    char note[1600], key[600], title[300], e[PATH_MAX + 64];
    model_key(p, key, sizeof key);
    setf(note, sizeof note,
         "%s. Each model against the corridors %s%s over [0, %.0f ms]: the paper's Eqs. (1)–(6) "
         "(ε and S use head CG x, z, head angle and head angle rel. T1; n/a where the "
         "corridors lack one), the maximum absolute error per channel (the channel's unit) and "
         "ISO/TS 18571 R against the corridor mean.%s%s",
         key, esc(s->corridors->path, e, sizeof e), s->corridors->synthetic ? " (SYNTHETIC)" : "",
         r0->T_ms, r0->nchan > nch ? " More channels in the JSON." : "",
         s->corridors->synthetic
             ? " <b>SYNTHETIC corridors are a virtual population of one model: they test the "
               "pipeline, not the models.</b>"
             : "");
    setf(title, sizeof title, "Scores against the corridors · %s · case %d",
         esc(loadcase_of(s), key, sizeof key), c->case_number);
    return draw_table_page(p, si, &t, title, note, 8.0, set_synthetic(s));
}

static hn_status draw_page(pager *p, const page *pg)
{
    switch (pg->kind) {
    case PG_TITLE: return page_title(p);
    case PG_ANTHROPOMETRY: return page_anthropometry(p);
    case PG_SUMMARY: return page_summary(p, pg->set);
    case PG_KINEMATICS: return page_kinematics(p, pg->set);
    case PG_JOINTS: return page_joints(p, pg->set);
    case PG_LOADS: return page_loads(p, pg->set);
    case PG_INJURY: return page_injury(p, pg->set);
    case PG_PEAKS: return page_peaks(p, pg->set);
    case PG_ISO: return page_iso(p, pg->set);
    case PG_INJURY_TABLE: return page_injury_table(p, pg->set);
    case PG_SCORES: return page_scores(p, pg->set);
    }
    return hn_error(HN_ERR_ARG, "compare report: page %s of unknown kind", pg->stem);
}

/* ---- the document ----------------------------------------------------------------- */

static void estimate_note(pager *p)
{
    const hn_compare *c = p->c;
    int any = 0;
    for (int k = 0; k < c->nmodel; k++)
        any |= c->anthro[k].estimated > 0;
    p->estimate_note[0] = '\0';
    if (!any)
        return;
    size_t o = 0, len = sizeof p->estimate_note;
    hn_appendf(p->estimate_note, len, &o,
               "the models' numbers include estimates (tagged E, or D from an "
               "E source):");
    for (int k = 0; k < c->nmodel; k++)
        hn_appendf(p->estimate_note, len, &o, "%s %s %d", k ? "," : "", p->label[k],
                   c->anthro[k].estimated);
    hn_appendf(p->estimate_note, len, &o,
               "; every response shown rests on them (each model file gives its reasoning).");
}

/* The checks of hn_compare_report_write before anything is drawn. */
static hn_status check_report(const hn_compare_report *r)
{
    if (!r || !r->cmp || !r->pdf_path || !*r->pdf_path)
        return hn_error(HN_ERR_ARG, "compare report: needs an evaluated comparison and a PDF path");
    const hn_compare *c = r->cmp;
    if (c->nmodel < 1 || c->nmodel > HN_COMPARE_MAX_MODELS || c->nset < 1)
        return hn_error(HN_ERR_ARG, "compare report: %d models, %d load cases", c->nmodel, c->nset);
    if (r->png_dir && access(r->png_dir, W_OK) != 0)
        return hn_error(HN_ERR_IO, "%s: cannot write PNGs there: %s", r->png_dir, strerror(errno));
    return HN_OK;
}

hn_status hn_compare_report_write(const hn_compare_report *r, int *npages)
{
    hn_status st = check_report(r);
    if (st) {
        if (r)
            hn_outset_abort(r->set); /* the set is ours: nothing of it stays */
        return st;
    }
    const hn_compare *c = r->cmp;
    page pg[HN_COMPARE_MAX_PAGES];
    pager p;
    memset(&p, 0, sizeof p);
    p.r = r, p.c = c, p.pg = pg;
    p.npage = plan(c, pg, HN_COMPARE_MAX_PAGES);
    if (p.npage < 0) {
        hn_outset_abort(r->set);
        return hn_error(HN_ERR_ARG, "compare report: more than %d pages", HN_COMPARE_MAX_PAGES);
    }
    for (int k = 0; k < c->nmodel; k++) {
        hn_fig_escape(hn_model_name(c->model[k]), p.label_buf[k], sizeof p.label_buf[k], 0);
        p.label[k] = p.label_buf[k];
    }
    estimate_note(&p);
    hn_doc_options o = {.pdf_path = r->pdf_path,
                        .png_dir = r->png_dir,
                        .png_dpi = r->png_dpi,
                        .what = "comparison",
                        .progress = "compare",
                        .npages = p.npage,
                        .quiet = r->quiet,
                        .set = r->set};
    st = hn_doc_begin(&o, &p.doc); /* it takes the set over */
    for (int k = 0; st == HN_OK && k < p.npage; k++)
        st = draw_page(&p, &pg[k]);
    st = hn_doc_finish(p.doc, st); /* the PNGs, index.txt, then the PDF */
    if (st == HN_OK && npages)
        *npages = p.npage;
    return st;
}
