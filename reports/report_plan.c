/*
 * report_plan.c - the report's page plan (report.h): which pages there are,
 * in the paper's order, with their PNG names and titles, decided before
 * anything is drawn. report.c draws the plan.
 *
 * The order: title and summary; the model's functions (Figs. 5, 6/9); then
 * per set of cases the input (Figs. 2/7), the corridor and error pages
 * (Figs. 10-15), the error and score charts (Figs. 16-17), the ISO/TS 18571
 * ratings, the motion sequence (Figs. 18-19), the injury traces and the
 * stiffness sensitivity (Fig. A1). Other modules' pages come after the sets,
 * or, marked early, after the model's functions (the at-rest page).
 */
#include "report.h"

#include "base/base.h"
#include "fig_common.h"
#include "figures.h"
#include "model/channels.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* ---- channel names (model/channels.h has them all) ---------------------------- */

void hn_report_channel_stem(const char *channel, char *out, size_t len)
{
    hn_channel_stem(channel, out, len);
}

/* Which way a kinematic channel counts, in words for an axis label (NULL:
 * none to say, or its own convention, as the loads' J211 signs are). */
static const char *sign_words(const char *channel)
{
    char joint[HN_NAME_LEN];
    const hn_channel_info *c = hn_channel_lookup(channel, joint, sizeof joint);
    const char *v = c ? c->convention : NULL;
    if (!v)
        return NULL;
    int sled = strstr(v, HN_CONV_SLED) || !strncmp(v, HN_CONV_ACCEL, strlen(HN_CONV_ACCEL));
    if (sled && c->axis == HN_AXIS_X)
        return "positive forward";
    if (sled && c->axis == HN_AXIS_Z)
        return "positive down";
    if (c->axis == HN_AXIS_PITCH && (!strncmp(v, HN_CONV_ANGLE, strlen(HN_CONV_ANGLE)) ||
                                     !strncmp(v, HN_CONV_JOINT, strlen(HN_CONV_JOINT)) ||
                                     !strncmp(v, HN_CONV_TORQUE, strlen(HN_CONV_TORQUE))))
        return "positive extension";
    return NULL;
}

void hn_report_channel_label(const char *channel, char *name, size_t name_len, char *unit,
                             size_t unit_len)
{
    /* the unit with the sign: "mm, positive down" (the sled frame's z points
     * down, so +49 mm of head z is a drop; the pages said "(mm)" alone) */
    const char *sign = sign_words(channel);
    snprintf(unit, unit_len, "%s%s%s", hn_channel_unit_label(channel), sign ? ", " : "",
             sign ? sign : "");
    if (!hn_channel_label(channel, name, name_len))
        hn_fig_escape(channel, name, name_len, 0);
}

void hn_report_channel_short(const char *channel, char *out, size_t len)
{
    char name[128];
    if (!hn_channel_short_label(channel, name, sizeof name))
        hn_fig_escape(channel, name, sizeof name, 0);
    const char *unit = hn_channel_unit_label(channel);
    if (unit[0])
        snprintf(out, len, "%s (%s)", name, unit);
    else
        snprintf(out, len, "%s", name);
}

int hn_report_wants_channel(const hn_report_set *set, const char *channel)
{
    if (!set->channels) {
        const hn_channel_info *c = hn_channel_lookup(channel, NULL, 0);
        return !(c && (c->flags & HN_CH_T1_INPUT));
    }
    if (!strcmp(set->channels, "all"))
        return 1;
    size_t n = strlen(channel);
    for (const char *p = set->channels; *p;) {
        const char *end = strchr(p, ',');
        size_t k = end ? (size_t)(end - p) : strlen(p);
        if (k == n && !strncmp(p, channel, n))
            return 1;
        p += k + (end != NULL);
    }
    return 0;
}

/* ---- adding pages ------------------------------------------------------------- */

static hn_status add(hn_report_plan *plan, hn_report_page_kind kind, int set, int case_index,
                     int channel, const char *title, const char *name_fmt, ...)
    __attribute__((format(printf, 7, 8)));

static hn_status add(hn_report_plan *plan, hn_report_page_kind kind, int set, int case_index,
                     int channel, const char *title, const char *name_fmt, ...)
{
    if (plan->npage >= HN_REPORT_MAX_PAGES)
        return hn_error(HN_ERR_ARG, "report: more than %d pages", HN_REPORT_MAX_PAGES);
    hn_report_page *p = &plan->page[plan->npage++];
    *p = (hn_report_page){
        .kind = kind, .set = set, .case_index = case_index, .other_case = -1, .channel = channel};
    va_list ap;
    va_start(ap, name_fmt);
    vsnprintf(p->name, sizeof p->name, name_fmt, ap);
    va_end(ap);
    snprintf(p->title, sizeof p->title, "%s", title);
    return HN_OK;
}

/* The case index of a case number in a set, or -1. */
static int case_index(const hn_report_set *set, int number)
{
    for (int k = 0; number && k < set->ncase; k++)
        if (set->cases[k].number == number)
            return k;
    return -1;
}

/* 1 if every case has the paper's four channels (head x, z, angle, angle rel. T1). */
static int has_paper_channels(const hn_report_set *set)
{
    for (int k = 0; k < set->ncase; k++)
        if (set->cases[k].result.scores.missing)
            return 0;
    return 1;
}

/* A corridor page needs the model's channel over [0, T]. */
static hn_status check_channel(const hn_report_case *c, const char *name, size_t n)
{
    if (!c->get(c->user_data, name))
        return hn_error(HN_ERR_INVALID, "case %d has no channel %s", c->number, name);
    if (c->nrow < n)
        return hn_error(HN_ERR_INVALID, "case %d: %zu rows of %s, %zu needed", c->number, c->nrow,
                        name, n);
    return HN_OK;
}

static hn_status plan_corridors(hn_report_plan *plan, const hn_report_set *set, int s)
{
    for (int k = 0; k < set->ncase; k++) {
        const hn_report_case *c = &set->cases[k];
        for (int j = 0; j < c->result.nchan; j++) {
            const char *ch = c->result.channel[j];
            if (!hn_report_wants_channel(set, ch))
                continue;
            hn_status st = check_channel(c, ch, (size_t)lround(c->result.T_ms) + 1);
            char label[128], unit[32], stem[HN_NAME_LEN], title[200];
            hn_report_channel_label(ch, label, sizeof label, unit, sizeof unit);
            hn_report_channel_stem(ch, stem, sizeof stem);
            snprintf(title, sizeof title, "%s, case %d (Figs. 10–15)", label, c->number);
            if (st || (st = add(plan, HN_PAGE_CORRIDOR, s, k, j, title, "%scase%d_%s",
                                set->png_prefix, c->number, stem)))
                return st;
        }
    }
    return HN_OK;
}

static hn_status plan_scores(hn_report_plan *plan, const hn_report_set *set, int s)
{
    const char *px = set->png_prefix;
    hn_status st;
    if (!has_paper_channels(set))
        return add(plan, HN_PAGE_CHANNEL_ERRORS, s, -1, -1, "Maximum absolute error per channel",
                   "%smax_errors", px);
    if ((st = add(plan, HN_PAGE_MAX_ERRORS, s, -1, -1, "Maximum absolute errors per case (Fig. 16)",
                  "%smax_errors", px)) ||
        (st = add(plan, HN_PAGE_EPS, s, -1, -1, "ε_T and ε_R per case (Fig. 17)", "%seps", px)))
        return st;
    return add(plan, HN_PAGE_NORM_SCORES, s, -1, -1, "S_T, S_R and S per case (Fig. 17)",
               "%snorm_scores", px);
}

/* The ISO page: if any of the first case's scored channels is wanted. */
static hn_status plan_iso(hn_report_plan *plan, const hn_report_set *set, int s)
{
    const hn_case_result *r0 = &set->cases[0].result;
    for (int c = 0; c < r0->nchan; c++)
        if (hn_report_wants_channel(set, r0->channel[c]))
            return add(plan, HN_PAGE_ISO, s, -1, -1, "ISO/TS 18571 ratings", "%siso18571",
                       set->png_prefix);
    return HN_OK;
}

/* The motion sequence needs T1's and every joint's channels of its cases. */
static hn_status plan_motion(hn_report_plan *plan, const hn_report *r, int s)
{
    const hn_report_set *set = &r->sets[s];
    int a = case_index(set, set->motion_case[0]), b = case_index(set, set->motion_case[1]);
    if (a < 0)
        return HN_OK;
    const int idx[2] = {a, b};
    for (int k = 0; k < (b >= 0 ? 2 : 1); k++) {
        const hn_report_case *c = &set->cases[idx[k]];
        char label[32];
        snprintf(label, sizeof label, "case %d", c->number);
        hn_motion_run run;
        hn_status st =
            hn_motion_run_from_channels(r->model, c->get, c->user_data, c->nrow, label, &run);
        if (st)
            return st;
    }
    int na = set->cases[a].number, nb = b >= 0 ? set->cases[b].number : 0;
    char cs[64], title[160];
    if (b >= 0)
        snprintf(cs, sizeof cs, "cases %d and %d (grey)", na, nb);
    else
        snprintf(cs, sizeof cs, "case %d", na);
    snprintf(title, sizeof title, "Motion sequence, %s (Figs. 18–19)", cs);
    hn_status st =
        b >= 0 ? add(plan, HN_PAGE_MOTION, s, a, -1, title, "%smotion_case%d_case%d",
                     set->png_prefix, na, nb)
               : add(plan, HN_PAGE_MOTION, s, a, -1, title, "%smotion_case%d", set->png_prefix, na);
    if (st == HN_OK)
        plan->page[plan->npage - 1].other_case = b;
    return st;
}

static hn_status plan_injury(hn_report_plan *plan, const hn_report_set *set, int s)
{
    for (int k = 0; k < set->ncase; k++) {
        const hn_report_case *c = &set->cases[k];
        if (!c->get(c->user_data, HN_TIME_COLUMN))
            return hn_error(HN_ERR_INVALID, "case %d has no channel %s", c->number, HN_TIME_COLUMN);
        char title[160];
        snprintf(title, sizeof title, "Injury criteria, case %d (NIC, upper-neck loads, Nkm)",
                 c->number);
        hn_status st = add(plan, HN_PAGE_INJURY, s, k, -1, title, "%scase%d_injury",
                           set->png_prefix, c->number);
        if (st)
            return st;
    }
    return HN_OK;
}

/* Fig. A1: one page per score channel that every run has and the set wants. */
static hn_status plan_sensitivity(hn_report_plan *plan, const hn_report_set *set, int s)
{
    const hn_report_sensitivity *sv = &set->sensitivity;
    for (int j = 0; sv->nscale > 0 && j < HN_SCORE_N; j++) {
        const char *ch = hn_score_channel(j);
        int ok = sv->get(sv->user_data[0], HN_TIME_COLUMN) != NULL;
        for (int i = 0; i < sv->nscale; i++)
            ok &= sv->get(sv->user_data[i], ch) != NULL;
        if (!ok || !hn_report_wants_channel(set, ch))
            continue; /* a channel the runs lack, or not asked for: no page */
        char label[128], unit[32], stem[HN_NAME_LEN], title[200];
        hn_report_channel_label(ch, label, sizeof label, unit, sizeof unit);
        hn_report_channel_stem(ch, stem, sizeof stem);
        snprintf(title, sizeof title, "Stiffness-scale sensitivity, %s (Fig. A1)", label);
        hn_status st = add(plan, HN_PAGE_SENSITIVITY, s, -1, j, title, "%ssensitivity_case%d_%s",
                           set->png_prefix, sv->case_number, stem);
        if (st)
            return st;
    }
    return HN_OK;
}

static hn_status plan_set(hn_report_plan *plan, const hn_report *r, int s)
{
    const hn_report_set *set = &r->sets[s];
    hn_status st = HN_OK;
    if (set->input)
        st = add(plan, HN_PAGE_INPUT, s, -1, -1, "T1 input (Figs. 2, 7)", "%sinput",
                 set->png_prefix);
    if (st || (st = plan_corridors(plan, set, s)) || (st = plan_scores(plan, set, s)) ||
        (st = plan_iso(plan, set, s)) || (st = plan_motion(plan, r, s)) ||
        (st = plan_injury(plan, set, s)))
        return st;
    return plan_sensitivity(plan, set, s);
}

/* The extra pages placed early (early 1) or after the sets (0). */
static hn_status plan_extra(hn_report_plan *plan, const hn_report *r, int early)
{
    for (int k = 0; k < r->nextra; k++) {
        const hn_report_extra_page *e = &r->extra[k];
        if (!e->name || !e->title || !e->fn || !e->footer || e->footer_len < 2 || e->set >= r->nset)
            return hn_error(HN_ERR_ARG,
                            "report: extra page %d needs a name, a title, a figure "
                            "and a footer buffer (and a set index < %d or -1)",
                            k, r->nset);
        if (!e->early != !early)
            continue;
        hn_status st = add(plan, HN_PAGE_EXTRA, e->set, -1, k, e->title, "%s", e->name);
        if (st)
            return st;
    }
    return HN_OK;
}

hn_status hn_report_plan_make(const hn_report *r, hn_report_plan *plan)
{
    if (!r || !plan)
        return hn_error(HN_ERR_ARG, "hn_report_plan_make: NULL argument");
    plan->npage = 0;
    hn_status st;
    if ((st = add(plan, HN_PAGE_TITLE, -1, -1, -1,
                  "Title page: model, parameters and their tags, sources", "title")) ||
        (st =
             add(plan, HN_PAGE_SUMMARY, -1, -1, -1, "Summary table: scores per case", "summary")) ||
        (st = add(plan, HN_PAGE_TORQUE, -1, -1, -1, "Torque–angle curves (Fig. 5)",
                  "torque_angle")) ||
        (hn_model_per_level(r->model) &&
         (st = add(plan, HN_PAGE_TORQUE_LEVELS, -1, -1, -1,
                   "Each joint's own torque–angle curve (per-level model)",
                   "torque_angle_levels"))) ||
        (st = add(plan, HN_PAGE_DAMPING, -1, -1, -1, "Damping functions (Figs. 6, 9)", "damping")))
        return st;
    if ((st = plan_extra(plan, r, 1)))
        return st;
    for (int s = 0; s < r->nset; s++)
        if ((st = plan_set(plan, r, s)))
            return st;
    return plan_extra(plan, r, 0);
}
