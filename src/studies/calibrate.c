/* calibrate.c - fitting estimated parameters to corridors with NLopt (calibrate.h). */
#include "studies/calibrate.h"
#include "base/base.h"
#include "assess/corridor.h"
#include "assess/metrics.h"
#include "io/csv.h"
#include "model/channels.h"

#include <limits.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <time.h>

void hn_calib_options_default(hn_calib_options *o)
{
    memset(o, 0, sizeof *o);
    o->objective = HN_CALIB_ISO;
    o->s_weight = 0.1;
    o->peak_margin = 0.10;
    o->peak_weight = 1.0;
    o->stop_share_limit = -1;
    o->stop_share_weight = 1.0;
    snprintf(o->algorithm, sizeof o->algorithm, "bobyqa");
    o->budget = 300;
    o->xtol_rel = 1e-4;
    o->initial_step = 0.1;
    o->seed = 1;
    o->target_threads = 1;
}

int hn_calib_objective_parse(const char *name, hn_calib_objective *out)
{
    static const char *const names[] = {"iso", "S", "weighted"};
    for (int k = 0; k < 3; k++)
        if (!strcmp(name, names[k])) {
            *out = (hn_calib_objective)k;
            return 1;
        }
    return 0;
}

const char *hn_calib_objective_name(hn_calib_objective o)
{
    return o == HN_CALIB_S ? "S" : o == HN_CALIB_WEIGHTED ? "weighted" : "iso";
}

/* ---- algorithms ------------------------------------------------------------------ */

static const struct {
    const char *name;
    nlopt_algorithm alg;
    int global;
    const char *what;
} ALGORITHMS[] = {
    {"bobyqa", NLOPT_LN_BOBYQA, 0, "LN_BOBYQA (Powell's quadratic models, bounds)"},
    {"cobyla", NLOPT_LN_COBYLA, 0, "LN_COBYLA (linear approximations)"},
    {"neldermead", NLOPT_LN_NELDERMEAD, 0, "LN_NELDERMEAD (simplex)"},
    {"sbplx", NLOPT_LN_SBPLX, 0, "LN_SBPLX (subplex)"},
    {"crs2", NLOPT_GN_CRS2_LM, 1, "GN_CRS2_LM (controlled random search, local mutation)"},
    {"direct", NLOPT_GN_DIRECT_L, 1, "GN_DIRECT_L (locally biased DIRECT)"},
    {"isres", NLOPT_GN_ISRES, 1, "GN_ISRES (evolution strategy)"},
    {"mlsl", NLOPT_G_MLSL_LDS, 1, "G_MLSL_LDS (multi-level single-linkage, LN_BOBYQA local)"},
};
#define NALG ((int)(sizeof ALGORITHMS / sizeof ALGORITHMS[0]))

static int algorithm_index(const char *name, size_t len)
{
    for (int k = 0; k < NALG; k++)
        if (strlen(ALGORITHMS[k].name) == len && !strncmp(ALGORITHMS[k].name, name, len))
            return k;
    return -1;
}

/* The stages of "A" or "A+B" as indices into ALGORITHMS; returns how many (0: unknown). */
static int algorithm_stages(const char *name, int stage[2])
{
    const char *plus = strchr(name, '+');
    size_t a = plus ? (size_t)(plus - name) : strlen(name);
    stage[0] = algorithm_index(name, a);
    if (stage[0] < 0)
        return 0;
    if (!plus)
        return 1;
    stage[1] = algorithm_index(plus + 1, strlen(plus + 1));
    return stage[1] < 0 ? 0 : 2;
}

hn_status hn_calib_algorithm_check(const char *name)
{
    int stage[2];
    if (name && algorithm_stages(name, stage))
        return HN_OK;
    char known[400] = "";
    for (int k = 0; k < NALG; k++) {
        strncat(known, k ? ", " : "", sizeof known - strlen(known) - 1);
        strncat(known, ALGORITHMS[k].name, sizeof known - strlen(known) - 1);
    }
    return hn_error(HN_ERR_INVALID,
                    "--algorithm '%s': expected one of %s, or A+B (A, then B from "
                    "its best)",
                    name ? name : "", known);
}

/* ---- the objective ------------------------------------------------------------------ */

static double weight_of(const hn_calib_options *o, const char *channel)
{
    for (int k = 0; k < o->nweight; k++)
        if (!strcmp(o->weight[k].channel, channel))
            return o->weight[k].w;
    return 1.0;
}

hn_status hn_calib_limits(const hn_study *s, const hn_calib_options *o, hn_calib_limit *lim)
{
    for (int k = 0; k < o->npeak; k++) {
        int found = 0;
        for (int t = 0; t < s->ntarget; t++)
            found |= hn_corridor_find(&s->target[t].cs, o->peak_channel[k]) != NULL;
        if (!found)
            return hn_error(HN_ERR_INVALID, "--peak-limit %s: no fit set has a corridor of it",
                            o->peak_channel[k]);
    }
    for (int k = 0; k < o->nweight; k++) {
        int found = 0;
        for (int t = 0; t < s->ntarget; t++)
            found |= hn_corridor_find(&s->target[t].cs, o->weight[k].channel) != NULL;
        if (!found)
            return hn_error(HN_ERR_INVALID, "--weight %s: no fit set has a corridor of it",
                            o->weight[k].channel);
        if (!(o->weight[k].w >= 0) || !isfinite(o->weight[k].w))
            return hn_error(HN_ERR_INVALID, "--weight %s=%g: expected a weight >= 0",
                            o->weight[k].channel, o->weight[k].w);
    }
    for (int t = 0; t < HN_STUDY_MAX_TARGETS; t++)
        for (int k = 0; k < HN_CORRIDOR_MAX; k++)
            lim->weight[t][k] = 0, lim->limit[t][k] = lim->R_floor[t][k] = NAN;
    for (int t = 0; t < s->ntarget; t++) {
        const hn_corridor_set *cs = &s->target[t].cs;
        double T = s->target[t].T_ms > 0 ? s->target[t].T_ms
                                         : floor(hn_corridor_set_common_end_ms(cs) + 1e-9);
        size_t n = (size_t)T + 1;
        double *lo = malloc(n * sizeof *lo), *hi = malloc(n * sizeof *hi);
        if (!lo || !hi) {
            free(lo), free(hi);
            return hn_error(HN_ERR_NOMEM, "out of memory");
        }
        for (int k = 0; k < cs->n; k++) {
            lim->weight[t][k] = weight_of(o, cs->c[k].channel);
            hn_status st = hn_corridor_resample(cs, &cs->c[k], 1.0, n, lo, hi);
            if (st != HN_OK) {
                free(lo), free(hi);
                return st;
            }
            double m = 0;
            for (size_t i = 0; i < n; i++)
                m = fmax(m, fmax(fabs(lo[i]), fabs(hi[i])));
            int limited = o->npeak == 0 && lim->weight[t][k] > 0;
            for (int q = 0; q < o->npeak; q++)
                limited |= !strcmp(o->peak_channel[q], cs->c[k].channel);
            if (o->peak_margin >= 0 && limited)
                lim->limit[t][k] = (1.0 + o->peak_margin) * m;
        }
        free(lo), free(hi);
    }
    int weighted = 0; /* the ISO term needs a channel to fit */
    for (int t = 0; t < s->ntarget; t++)
        for (int k = 0; k < s->target[t].cs.n; k++)
            weighted |= lim->weight[t][k] > 0;
    if (!weighted && o->objective != HN_CALIB_S)
        return hn_error(HN_ERR_INVALID,
                        "--weight: every corridor channel of the fit sets has weight 0, so the "
                        "objective '%s' has no ISO term to fit (give a channel a weight > 0, or "
                        "--objective S)",
                        hn_calib_objective_name(o->objective));
    /* S (and weighted's S term) needs a set with the paper's four channels */
    int scored = 0;
    for (int t = 0; t < s->ntarget && !scored; t++) {
        int all = 1;
        for (int k = 0; k < HN_SCORE_N; k++)
            all &= hn_corridor_find(&s->target[t].cs, hn_score_channel(k)) != NULL;
        scored = all;
    }
    if (!scored && o->objective != HN_CALIB_ISO)
        return hn_error(HN_ERR_INVALID,
                        "--objective %s: no fit set's corridors have the four channels S needs "
                        "(%s, %s, %s, %s; docs/model.md §9), so every run would fail: "
                        "--objective iso, or corridors with them",
                        hn_calib_objective_name(o->objective), hn_score_channel(0),
                        hn_score_channel(1), hn_score_channel(2), hn_score_channel(3));
    return HN_OK;
}

double hn_calib_objective_of(const hn_study *s, const hn_calib_options *o,
                             const hn_calib_limit *lim, const hn_study_run *run, double *iso,
                             double *S, double *penalty)
{
    double wsum = 0, rsum = 0, ssum = 0, pen = 0;
    int ns = 0;
    if (!run->ok) {
        if (iso)
            *iso = NAN;
        if (S)
            *S = NAN;
        if (penalty)
            *penalty = 0;
        return HN_CALIB_FAILED;
    }
    for (int t = 0; t < s->ntarget; t++) {
        for (int k = 0; k < s->target[t].cs.n; k++) {
            double w = lim->weight[t][k];
            if (w > 0 && isfinite(run->R[t][k]))
                wsum += w, rsum += w * run->R[t][k];
            double L = lim->limit[t][k], p = fabs(run->peak[t][k]);
            if (isfinite(L) && L > 0 && isfinite(p) && p > L)
                pen += o->peak_weight * (p / L - 1.0);
            double F = lim->R_floor[t][k];
            if (w > 0 && o->no_worse_weight > 0 && isfinite(F) && isfinite(run->R[t][k]) &&
                run->R[t][k] < F)
                pen += o->no_worse_weight * (F - run->R[t][k]);
        }
        for (int j = 0; o->stop_share_limit >= 0 && j < run->njoint; j++)
            if (run->stop_share[t][j] > o->stop_share_limit)
                pen += o->stop_share_weight * (run->stop_share[t][j] - o->stop_share_limit);
        double cap = 1.0 - o->extension_margin; /* the bound less its margin */
        if (o->extension_weight > 0 && run->extension_ratio[t] > cap)
            pen += o->extension_weight * (run->extension_ratio[t] - cap);
        if (isfinite(run->S[t]))
            ssum += run->S[t], ns++;
    }
    double j_iso = wsum > 0 ? 1.0 - rsum / wsum : NAN;
    double j_s = ns ? ssum / ns : NAN;
    if (iso)
        *iso = j_iso;
    if (S)
        *S = j_s;
    if (penalty)
        *penalty = pen;
    double J = o->objective == HN_CALIB_ISO ? j_iso
             : o->objective == HN_CALIB_S   ? j_s
                                            : j_iso + o->s_weight * j_s;
    return isfinite(J) ? J + pen : HN_CALIB_FAILED;
}

/* ---- the run ------------------------------------------------------------------------ */

typedef struct calib_ctx {
    hn_study *s;
    const hn_calib_options *o;
    hn_calibration *c;
    int stage, cap;
    nlopt_opt opt;    /* the stage running */
    hn_status status; /* a hard failure (I/O): stops the run */
    char message[1200];
} calib_ctx;

static void utc_now(char *out, size_t len)
{
    time_t now = time(NULL);
    struct tm tmv;
    gmtime_r(&now, &tmv);
    strftime(out, len, "%Y-%m-%d %H:%M:%S UTC", &tmv);
}

/* One evaluation at x (not through NLopt: the start); returns J. */
static double evaluate_at(calib_ctx *cx, const double *x)
{
    hn_calibration *c = cx->c;
    const hn_study *s = cx->s;
    if (cx->status != HN_OK)
        return HN_CALIB_FAILED;
    if (c->neval == cx->cap) {
        int cap = cx->cap ? 2 * cx->cap : 256;
        hn_calib_eval *e = realloc(c->eval, (size_t)cap * sizeof *e);
        if (!e) {
            cx->status = HN_ERR_NOMEM;
            snprintf(cx->message, sizeof cx->message, "out of memory");
            return HN_CALIB_FAILED;
        }
        c->eval = e;
        cx->cap = cap;
    }
    hn_calib_eval *e = &c->eval[c->neval];
    memset(e, 0, sizeof *e);
    e->index = c->neval + 1;
    e->stage = cx->stage;
    memcpy(e->x, x, (size_t)s->nparam * sizeof *x);
    /* the same point again (a stage starts where the last one stopped):
     * the run is deterministic, so its result is reused */
    const hn_calib_eval *last = c->neval ? &c->eval[c->neval - 1] : NULL;
    int same = last != NULL;
    for (int k = 0; same && k < s->nparam; k++)
        same = fabs(x[k] - last->x[k]) <= 1e-12 * (s->param[k].hi - s->param[k].lo);
    hn_status st = HN_OK;
    if (same)
        e->run = last->run;
    else
        st = hn_study_evaluate(cx->s, x, &e->run, NULL);
    if (st != HN_OK) {
        cx->status = st;
        snprintf(cx->message, sizeof cx->message, "%s", hn_last_error());
        return HN_CALIB_FAILED;
    }
    e->J = hn_calib_objective_of(s, cx->o, &c->lim, &e->run, &e->iso, &e->S, &e->penalty);
    if (c->neval == 0 || e->J < c->eval[c->best].J)
        c->best = c->neval;
    e->best = c->eval[c->best].J;
    c->neval++;
    if (cx->o->progress)
        cx->o->progress(e, cx->o->budget, cx->o->user);
    return e->J;
}

/* NLopt's objective on the unit cube. */
static double nlopt_objective(unsigned n, const double *u, double *grad, void *data)
{
    calib_ctx *cx = data;
    (void)grad; /* derivative-free methods only */
    double x[HN_STUDY_MAX_PARAMS];
    for (unsigned k = 0; k < n; k++) {
        const hn_study_param *p = &cx->s->param[k];
        double uk = fmin(fmax(u[k], 0.0), 1.0);
        x[k] = p->lo + uk * (p->hi - p->lo);
    }
    double J = evaluate_at(cx, x);
    if (cx->status != HN_OK)
        nlopt_force_stop(cx->opt); /* the stage reports cx->status */
    return J;
}

/* One NLopt stage from u (in/out), at most budget evaluations. */
static hn_status run_stage(calib_ctx *cx, int alg, int budget, double *u)
{
    const int n = cx->s->nparam;
    const hn_calib_options *o = cx->o;
    nlopt_opt opt = nlopt_create(ALGORITHMS[alg].alg, (unsigned)n);
    nlopt_opt local = NULL;
    if (!opt)
        return hn_error(HN_ERR_NOMEM, "NLopt: cannot create %s", ALGORITHMS[alg].name);
    double lb[HN_STUDY_MAX_PARAMS], ub[HN_STUDY_MAX_PARAMS], step[HN_STUDY_MAX_PARAMS];
    for (int k = 0; k < n; k++)
        lb[k] = 0.0, ub[k] = 1.0, step[k] = o->initial_step;
    nlopt_srand(o->seed); /* reproducible stochastic methods */
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_min_objective(opt, nlopt_objective, cx);
    nlopt_set_maxeval(opt, budget);
    if (!ALGORITHMS[alg].global) {
        nlopt_set_xtol_rel(opt, o->xtol_rel);
        nlopt_set_initial_step(opt, step);
    }
    if (ALGORITHMS[alg].alg == NLOPT_G_MLSL_LDS) {
        local = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)n);
        if (local) {
            nlopt_set_xtol_rel(local, o->xtol_rel);
            nlopt_set_initial_step(local, step);
            nlopt_set_local_optimizer(opt, local);
        }
    }
    double f = 0;
    cx->opt = opt;
    nlopt_result r = nlopt_optimize(opt, u, &f);
    cx->opt = NULL;
    snprintf(cx->c->stop[cx->stage - 1], sizeof cx->c->stop[0], "%s: %s", ALGORITHMS[alg].name,
             nlopt_result_to_string(r));
    nlopt_destroy(local);
    nlopt_destroy(opt);
    if (cx->status != HN_OK)
        return hn_error(cx->status, "%s", cx->message);
    if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED && r != NLOPT_FORCED_STOP)
        return hn_error(HN_ERR_INVALID, "NLopt %s failed: %s", ALGORITHMS[alg].name,
                        nlopt_result_to_string(r));
    return HN_OK;
}

hn_status hn_calibrate(hn_study *s, const hn_calib_options *o, hn_calibration *out)
{
    memset(out, 0, sizeof *out);
    if (s->nparam < 1)
        return hn_error(HN_ERR_INVALID, "calibrate: no parameters (--param PATH=LO:HI)");
    if (s->ntarget < 1)
        return hn_error(HN_ERR_INVALID, "calibrate: no data to fit (--loadcase)");
    int stage[2];
    out->nstage = algorithm_stages(o->algorithm, stage);
    if (!out->nstage)
        return hn_calib_algorithm_check(o->algorithm);
    if (o->budget < 2)
        return hn_error(HN_ERR_INVALID, "--budget %d: expected at least 2 evaluations", o->budget);
    HN_TRY(hn_calib_limits(s, o, &out->lim));
    int major, minor, bugfix;
    nlopt_version(&major, &minor, &bugfix);
    snprintf(out->nlopt_version, sizeof out->nlopt_version, "%d.%d.%d", major, minor, bugfix);
    s->target_threads = o->target_threads;
    calib_ctx cx = {.s = s, .o = o, .c = out, .stage = 1};
    utc_now(out->started, sizeof out->started);
    double t0 = hn_now_s();
    double x0[HN_STUDY_MAX_PARAMS], u[HN_STUDY_MAX_PARAMS];
    hn_study_start(s, x0);
    evaluate_at(&cx, x0); /* evaluation 1: the file's values */
    hn_status st = cx.status != HN_OK ? hn_error(cx.status, "%s", cx.message) : HN_OK;
    if (st == HN_OK && !out->eval[0].run.ok)
        st = hn_error(HN_ERR_INVALID, "calibrate: the model as its file gives it does not run: %s",
                      out->eval[0].run.message);
    if (st == HN_OK && o->no_worse_weight > 0) /* the start's R are the floors */
        for (int t = 0; t < s->ntarget; t++)
            for (int k = 0; k < s->target[t].cs.n; k++)
                out->lim.R_floor[t][k] = out->eval[0].run.R[t][k];
    int left = o->budget - 1;
    for (int g = 0; st == HN_OK && g < out->nstage && left > 0; g++) {
        cx.stage = g + 1;
        int b = out->nstage == 2 && g == 0 ? (2 * o->budget) / 3 : left;
        if (b > left)
            b = left;
        const hn_calib_eval *best = &out->eval[out->best];
        for (int k = 0; k < s->nparam; k++) {
            const hn_study_param *p = &s->param[k];
            u[k] = (best->x[k] - p->lo) / (p->hi - p->lo);
        }
        int before = out->neval;
        st = run_stage(&cx, stage[g], b, u);
        out->stage_evals[g] = out->neval - before;
        left -= out->neval - before;
    }
    out->wall_s = hn_now_s() - t0;
    utc_now(out->ended, sizeof out->ended);
    s->target_threads = 1;
    if (st != HN_OK)
        hn_calibration_free(out);
    return st;
}

void hn_calibration_free(hn_calibration *c)
{
    if (!c)
        return;
    free(c->eval);
    memset(c, 0, sizeof *c);
}

/* ---- the log -------------------------------------------------------------------------- */

static void describe_objective(const hn_study *s, const hn_calib_options *o, hn_sbuf *b,
                               const char *pre)
{
    if (o->objective != HN_CALIB_S) {
        hn_sbuf_printf(b,
                       "%sJ = 1 - sum_k w_k R_k / sum_k w_k over the fit sets' corridor channels "
                       "(ISO/TS 18571 R, each against its reference: the set's mean curve where it "
                       "gives one, else the corridor mean)",
                       pre);
        if (o->objective == HN_CALIB_WEIGHTED)
            hn_sbuf_printf(b, " + %g x S (the paper's S_T + S_R, Eqs. 3-6)", o->s_weight);
        hn_sbuf_printf(b, "\n%sweights w:", pre);
        int any = 0;
        for (int k = 0; k < o->nweight; k++)
            hn_sbuf_printf(b, "%s %s %g", any++ ? "," : "", o->weight[k].channel, o->weight[k].w);
        hn_sbuf_printf(b, "%s others 1\n", any ? ";" : "");
    } else {
        hn_sbuf_printf(b, "%sJ = S, the paper's S_T + S_R (Eqs. 3-6), mean over the fit sets\n",
                       pre);
    }
    if (o->peak_margin >= 0) {
        hn_sbuf_printf(b, "%s+ peak limit: %g x sum over ", pre, o->peak_weight);
        if (!o->npeak)
            hn_sbuf_printf(b, "the weighted channels");
        for (int q = 0; q < o->npeak; q++)
            hn_sbuf_printf(b, "%s%s", q ? ", " : "", o->peak_channel[q]);
        hn_sbuf_printf(
            b,
            " of max(0, |peak| / limit - 1), |peak| the largest |value| over the whole "
            "run (not only the window), limit = %g x the corridor's largest |bound| over "
            "the window\n",
            1.0 + o->peak_margin);
    } else
        hn_sbuf_printf(b, "%sno peak limit (--no-peak-limit)\n", pre);
    if (o->no_worse_weight > 0)
        hn_sbuf_printf(b,
                       "%s+ no channel worse: %g x sum over weighted channels of max(0, R at the "
                       "start - R)\n",
                       pre, o->no_worse_weight);
    if (o->stop_share_limit >= 0)
        hn_sbuf_printf(b,
                       "%s+ stop share: %g x sum over fit sets and joints of max(0, share - %g), "
                       "share the part of the joint's passive elastic torque (curve plus end "
                       "stop) its stop carries at the head's peak extension rel. T1 "
                       "(docs/model.md 4.7; the bound of issue 23 item 4: a peak set by the "
                       "tissues, not by the stops)\n",
                       pre, o->stop_share_weight, o->stop_share_limit);
    if (o->extension_weight > 0)
        hn_sbuf_printf(b,
                       "%s+ extension bound: %g x sum over fit sets of max(0, E / bound - %g), E "
                       "the head's peak extension rel. T1 from neutral over the whole run, bound "
                       "the sum of the joints' extension limits (the model's ranges of motion) + "
                       "2 deg per joint (docs/model.md 4.7; issue 23 item 4), not a corridor "
                       "value%s\n",
                       pre, o->extension_weight, 1.0 - o->extension_margin,
                       o->extension_margin > 0 ? " (the margin below 1: integration noise cannot "
                                                 "carry the calibrated head past the bound)"
                                               : "");
    (void)s;
}

static void describe_target(const hn_study_target *t, hn_sbuf *b)
{
    hn_sbuf_printf(b, "%s (load case %s; corridors %s%s%s%s; case %d; window ", t->name,
                   hn_loadcase_path(t->lc), t->cs.path, t->cs.source[0] ? ", source " : "",
                   t->cs.source, t->cs.synthetic ? ", SYNTHETIC" : "", t->case_number);
    if (t->T_ms > 0)
        hn_sbuf_printf(b, "0-%g ms)", t->T_ms);
    else
        hn_sbuf_printf(b, "0-%.0f ms)", floor(hn_corridor_set_common_end_ms(&t->cs) + 1e-9));
}

hn_status hn_calib_write_log(const hn_study *s, const hn_calib_options *o, const hn_calibration *c,
                             const char *path)
{
    hn_sbuf b = {0};
    hn_sbuf_printf(&b, "# calibration log of %s (headneck calibrate): one row per evaluation\n",
                   s->model_path);
    hn_sbuf_printf(&b, "# started %s, ended %s, %d evaluations, %.1f s; algorithm %s, budget %d\n",
                   c->started, c->ended, c->neval, c->wall_s, o->algorithm, o->budget);
    hn_sbuf_printf(&b, "# objective %s (minimised):\n", hn_calib_objective_name(o->objective));
    describe_objective(s, o, &b, "#   ");
    for (int k = 0; k < s->nparam; k++) {
        const hn_study_param *p = &s->param[k];
        hn_sbuf_printf(&b, "# x%d = %s%s, range %.10g:%.10g, start %.10g (tag %c: %s)\n", k,
                       p->path, p->column_factor ? " (factor on the column)" : "", p->lo, p->hi,
                       p->start, p->tag, p->tag_source);
    }
    for (int t = 0; t < s->ntarget; t++) {
        hn_sbuf_printf(&b, "# fit set %d = ", t);
        describe_target(&s->target[t], &b);
        hn_sbuf_printf(&b, "\n");
    }
    hn_sbuf_printf(&b,
                   "# ok = 0: the candidate did not load or run (J = %g; its R and peaks are "
                   "written as 0)\n",
                   HN_CALIB_FAILED);
    /* a run that ran can still leave a value undefined (a rating of a
     * channel it could not rate): the 0 written there is no rating of 0 */
    hn_sbuf_printf(&b, "# iso, S, R*, peak*: 0 also where a run that ran (ok = 1) gave no finite "
                       "value (a channel it could not rate, a score with a zero normaliser), "
                       "which is no value of 0: the calibrated file's header and the report "
                       "give the best candidate's\n");
    hn_sbuf_printf(&b, "eval,stage,ok,J,best,iso,penalty,wall_s");
    if (o->objective != HN_CALIB_ISO)
        hn_sbuf_printf(&b, ",S");
    for (int k = 0; k < s->nparam; k++)
        hn_sbuf_printf(&b, ",x%d", k);
    for (int pass = 0; pass < 2; pass++)
        for (int t = 0; t < s->ntarget; t++)
            for (int k = 0; k < s->target[t].cs.n; k++)
                hn_sbuf_printf(&b, ",%s%d_%s", pass ? "peak" : "R", t,
                               s->target[t].cs.c[k].channel);
    hn_sbuf_printf(&b, "\n");
    for (int i = 0; i < c->neval; i++) {
        const hn_calib_eval *e = &c->eval[i];
        int ok = e->run.ok;
        hn_sbuf_printf(&b, "%d,%d,%d,%.10g,%.10g,%.10g,%.10g,%.4f", e->index, e->stage, ok, e->J,
                       e->best, ok && isfinite(e->iso) ? e->iso : 0.0, e->penalty, e->run.wall_s);
        if (o->objective != HN_CALIB_ISO)
            hn_sbuf_printf(&b, ",%.10g", ok && isfinite(e->S) ? e->S : 0.0);
        for (int k = 0; k < s->nparam; k++)
            hn_sbuf_printf(&b, ",%.10g", e->x[k]);
        for (int pass = 0; pass < 2; pass++)
            for (int t = 0; t < s->ntarget; t++)
                for (int k = 0; k < s->target[t].cs.n; k++) {
                    double v = pass ? e->run.peak[t][k] : e->run.R[t][k];
                    hn_sbuf_printf(&b, ",%.6g", ok && isfinite(v) ? v : 0.0);
                }
        hn_sbuf_printf(&b, "\n");
    }
    hn_status st = b.failed ? hn_error(HN_ERR_NOMEM, "out of memory") : HN_OK;
    hn_csv_writer w;
    if (st == HN_OK && (st = hn_csv_open(&w, path)) == HN_OK) {
        fwrite(b.s, 1, b.len, (FILE *)w.fp);
        st = hn_csv_commit(&w);
    }
    hn_sbuf_free(&b);
    return st;
}

/* ---- the calibrated model file ----------------------------------------------------------- */

typedef struct write_ctx {
    const hn_study *s;
    const hn_calib_options *o;
    const hn_calibration *c;
} write_ctx;

/* "stemper2004_passive (stemper2004/corridors.csv, Stemper)" */
static void target_short(const hn_study_target *t, hn_sbuf *b)
{
    const char *p = t->cs.path, *base = strrchr(p, '/');
    const char *dir = base;
    while (dir && dir > p && dir[-1] != '/')
        dir--;
    hn_sbuf_printf(b, "%s (%s%s%s)", t->name, dir ? dir : p, t->cs.source[0] ? ", " : "",
                   t->cs.source);
}

/* The comment of a line that governs calibrated numbers: the values (before
 * -> after, bounds), the data, the objective, the method, then the old tag
 * and source. */
static void calibrated_comment(const hn_mfile *f, int line, hn_sbuf *b, void *user_data)
{
    const write_ctx *w = user_data;
    const hn_study *s = w->s;
    const hn_calib_eval *best = &w->c->eval[w->c->best];
    int nhere = 0;
    for (int k = 0; k < s->nparam; k++)
        for (int j = 0; j < s->param[k].nsite; j++)
            if (f->sites[s->param[k].site[j]].gov_line == line) {
                nhere++;
                break;
            }
    hn_sbuf_printf(b, "# C calibrated:");
    const char *sep = " ";
    for (int k = 0; k < s->nparam; k++) {
        const hn_study_param *p = &s->param[k];
        int here = 0;
        for (int j = 0; j < p->nsite && !here; j++)
            here = f->sites[p->site[j]].gov_line == line;
        if (!here)
            continue;
        /* several on one line: name each by its last part ("[0]", "c0_Nms_per_rad") */
        const char *name = strrchr(p->path, '.');
        name = name ? name + 1 : p->path;
        const char *br = strrchr(p->path, '[');
        if (br && br > name && !p->column_factor)
            name = br;
        if (p->column_factor)
            hn_sbuf_printf(b, "%scolumn %d%s x %.6g in [%g, %g]", sep,
                           f->sites[p->site[0]].column + 1,
                           p->rows == '-'   ? " (extension rows)"
                           : p->rows == '+' ? " (flexion rows)"
                                            : "",
                           best->x[k], p->lo, p->hi);
        else
            hn_sbuf_printf(b, "%s%s%s%.6g -> %.6g in [%g, %g]", sep, nhere > 1 ? name : "",
                           nhere > 1 ? " " : "", p->start, best->x[k], p->lo, p->hi);
        sep = ", ";
    }
    hn_sbuf_printf(b, "; %s J %.4f (start %.4f); %s, budget %d, %d evaluations; fit to ",
                   hn_calib_objective_name(w->o->objective), best->J, w->c->eval[0].J,
                   w->o->algorithm, w->o->budget, w->c->neval);
    for (int t = 0; t < s->ntarget; t++) {
        if (t)
            hn_sbuf_printf(b, " + ");
        target_short(&s->target[t], b);
    }
    char tag = 0;
    const char *src = "";
    size_t n = 0;
    hn_yaml_tag_source(&f->y, line, &tag, &src, &n); /* the source whole */
    hn_sbuf_printf(b, "; was %c %.*s", tag ? tag : '?', (int)n, src);
}

/* Same file? (by identity when both exist, else by name) */
static int same_path(const char *a, const char *b)
{
    char ra[PATH_MAX], rb[PATH_MAX];
    if (!a || !b)
        return 0;
    if (realpath(a, ra) && realpath(b, rb))
        return !strcmp(ra, rb);
    return !strcmp(a, b);
}

/* The load case a scaled one was made from (corridor_scaling.derived_from,
 * a load case of that name beside it), loaded into *origin; NULL if lc is
 * not scaled or its origin is not there. */
static const hn_loadcase *origin_of(const hn_loadcase *lc, hn_loadcase **origin)
{
    *origin = NULL;
    const char *from = hn_loadcase_corridor_scaling_text(lc, "derived_from");
    if (!from || !*from)
        return NULL;
    char name[HN_NAME_LEN + 8], path[PATH_MAX];
    snprintf(name, sizeof name, "%s.yaml", from);
    if (hn_path_resolve(path, sizeof path, hn_loadcase_path(lc), name) != 0 ||
        access(path, R_OK) != 0 || hn_loadcase_load(path, origin) != HN_OK) {
        hn_loadcase_free(*origin);
        *origin = NULL;
    }
    return *origin;
}

void hn_calib_dependence(const hn_loadcase *held, const hn_loadcase *const *fit_lc,
                         const hn_corridor_set *const *fit_cs, int nfit, char *out, size_t len)
{
    out[0] = '\0';
    /* scaled copies share what their origins share: the same laboratory and
     * pulse in other units (the scaled Humm set was called independent of
     * the scaled Stemper set it shares both with) */
    hn_loadcase *held_o = NULL;
    const hn_loadcase *h = origin_of(held, &held_o) ? held_o : held;
    for (int f = 0; f < nfit && !out[0]; f++) {
        hn_loadcase *fit_o = NULL;
        const hn_loadcase *g = origin_of(fit_lc[f], &fit_o) ? fit_o : fit_lc[f];
        int pulse = same_path(hn_loadcase_input_path(h), hn_loadcase_input_path(g));
        int file = same_path(hn_loadcase_corridors_path(h), hn_loadcase_corridors_path(g));
        const char *via =
            h != held || g != fit_lc[f] ? ", through the sets they were scaled from" : "";
        const char *who =
            fit_cs[f] && fit_cs[f]->source[0] ? fit_cs[f]->source : hn_loadcase_name(fit_lc[f]);
        if (pulse && file)
            snprintf(out, len,
                     " (not independent: it shares %s's laboratory and pulse, the same corridor "
                     "file and T1 input%s)",
                     who, via);
        else if (pulse)
            snprintf(out, len, " (not independent: it shares %s's pulse, the same T1 input%s)", who,
                     via);
        else if (file)
            snprintf(out, len,
                     " (not independent: it shares %s's laboratory, the same corridor file%s)", who,
                     via);
        hn_loadcase_free(fit_o);
    }
    hn_loadcase_free(held_o);
}

void hn_calib_study_dependence(const hn_study *held, const hn_study *fit, char *out, size_t len)
{
    const hn_loadcase *lc[HN_STUDY_MAX_TARGETS];
    const hn_corridor_set *cs[HN_STUDY_MAX_TARGETS];
    for (int t = 0; t < fit->ntarget; t++)
        lc[t] = fit->target[t].lc, cs[t] = &fit->target[t].cs;
    out[0] = '\0';
    for (int t = 0; t < held->ntarget && !out[0]; t++)
        hn_calib_dependence(held->target[t].lc, lc, cs, fit->ntarget, out, len);
}

static void score_lines(hn_sbuf *b, const hn_study *s, const hn_study_run *before,
                        const hn_study_run *after, const char *what)
{
    for (int t = 0; t < s->ntarget; t++) {
        const hn_corridor_set *cs = &s->target[t].cs;
        hn_sbuf_printf(b, "#   %s (%s):\n", s->target[t].name, what);
        double sb = 0, sa = 0;
        int n = 0;
        for (int k = 0; k < cs->n; k++) {
            hn_sbuf_printf(b, "#     %-18s %.3f -> %.3f\n", cs->c[k].channel, before->R[t][k],
                           after->R[t][k]);
            if (isfinite(before->R[t][k]) && isfinite(after->R[t][k]))
                sb += before->R[t][k], sa += after->R[t][k], n++;
        }
        if (n)
            hn_sbuf_printf(b, "#     %-18s %.3f -> %.3f\n", "mean", sb / n, sa / n);
    }
}

/* The calibrated file's header, first part: what it is, what made it, the
 * run, the algorithm and the objective. */
static void header_run(hn_sbuf *h, const hn_study *s, const hn_calib_options *o,
                       const hn_calibration *c, const hn_calib_record *rec, const char *base)
{
    const hn_calib_eval *e0 = &c->eval[0], *best = &c->eval[c->best];
    hn_sbuf_printf(
        h, "# %s - %s with %d estimated parameter%s CALIBRATED (tag C, docs/model.md §16)\n", base,
        hn_model_name(s->base), s->nparam, s->nparam == 1 ? "" : "s");
    hn_sbuf_printf(h, "# against ");
    for (int t = 0; t < s->ntarget; t++) {
        if (t)
            hn_sbuf_printf(h, " and ");
        target_short(&s->target[t], h);
    }
    char dep[400] = "";
    if (rec && rec->validation)
        hn_calib_study_dependence(rec->validation, s, dep, sizeof dep);
    hn_sbuf_printf(h,
                   ".\n# A fit to a data set is not a validation of the model on it: the "
                   "validation sets\n# below were never seen by the objective%s.\n",
                   dep);
    hn_sbuf_printf(h,
                   "# Only case %d under the fit sets' load cases was fitted; the calibrated "
                   "values are\n# shared by every case of the model, whose other cases are "
                   "therefore not calibrated.\n#\n",
                   s->target[0].case_number);
    hn_sbuf_printf(h, "# Written by: %s\n", rec && rec->command ? rec->command : "hn_calibrate");
    hn_sbuf_printf(h,
                   "# Source: %s (its header explains the P/D/E tags and derivations; every\n"
                   "#   number not listed below is as there).\n",
                   s->model_path);
    hn_sbuf_printf(h, "# Run: started %s, ended %s; %d evaluations in %.1f s wall", c->started,
                   c->ended, c->neval, c->wall_s);
    if (rec && rec->threads > 0)
        hn_sbuf_printf(h, " (%d thread%s)", rec->threads, rec->threads == 1 ? "" : "s");
    hn_sbuf_printf(h, ".\n# Algorithm: %s (NLopt %s; the start: 1 evaluation", o->algorithm,
                   c->nlopt_version);
    for (int g = 0; g < c->nstage; g++)
        hn_sbuf_printf(h, "; stage %d: %d evaluations, %s", g + 1, c->stage_evals[g], c->stop[g]);
    hn_sbuf_printf(h, "), budget %d, seed %lu, xtol_rel %g on the unit cube of the bounds.\n",
                   o->budget, o->seed, o->xtol_rel);
    hn_sbuf_printf(h, "# Objective %s (minimised):\n", hn_calib_objective_name(o->objective));
    describe_objective(s, o, h, "#   ");
    hn_sbuf_printf(h,
                   "#   start J = %.4f (penalty %.4f); calibrated J = %.4f (penalty %.4f), "
                   "evaluation %d.\n",
                   e0->J, e0->penalty, best->J, best->penalty, best->index);
}

/* The header, second part: the fit sets, the parameters, the ratings and
 * peaks before and after, the log and the tags. */
static void header_results(hn_sbuf *h, const hn_study *s, const hn_calibration *c,
                           const hn_calib_record *rec)
{
    const hn_calib_eval *e0 = &c->eval[0], *best = &c->eval[c->best];
    hn_sbuf_printf(h, "# Fit sets:\n");
    for (int t = 0; t < s->ntarget; t++) {
        hn_sbuf_printf(h, "#   ");
        describe_target(&s->target[t], h);
        hn_sbuf_printf(h, "\n");
    }
    hn_sbuf_printf(h, "# Parameters (file value -> calibrated, bounds; tag and source before):\n");
    for (int k = 0; k < s->nparam; k++) {
        const hn_study_param *p = &s->param[k];
        hn_sbuf_printf(h, "#   %s%s %.6g -> %.6g [%g, %g]; was %c %s\n", p->path,
                       p->column_factor ? " (factor)" : "", p->start, best->x[k], p->lo, p->hi,
                       p->tag, p->tag_source);
    }
    hn_sbuf_printf(h, "# ISO/TS 18571 R, before -> after:\n");
    score_lines(h, s, &e0->run, &best->run, "fit set");
    if (rec && rec->validation && rec->validation_before && rec->validation_after) {
        char what[480], dep[400];
        hn_calib_study_dependence(rec->validation, s, dep, sizeof dep);
        snprintf(what, sizeof what, "VALIDATION set, never seen by the objective%s", dep);
        score_lines(h, rec->validation, rec->validation_before, rec->validation_after, what);
    }
    hn_sbuf_printf(h, "# Peaks over the whole run, before -> after (limit):\n");
    for (int t = 0; t < s->ntarget; t++)
        for (int k = 0; k < s->target[t].cs.n; k++) {
            char lim[32];
            if (isfinite(c->lim.limit[t][k]))
                snprintf(lim, sizeof lim, "%.4g", c->lim.limit[t][k]);
            else
                snprintf(lim, sizeof lim, "no limit");
            hn_sbuf_printf(h, "#   %s %-18s %.4g -> %.4g (%s)\n", s->target[t].name,
                           s->target[t].cs.c[k].channel, e0->run.peak[t][k], best->run.peak[t][k],
                           lim);
        }
    if (rec && rec->log_path)
        hn_sbuf_printf(h, "# Log: %s (every evaluation: objective, parameters, R and peaks).\n",
                       rec->log_path);
    hn_sbuf_printf(h, "# Tags: P paper, D derived, E estimate, C calibrated here (its comment "
                      "names the\n#   data, objective, algorithm, budget, final objective and "
                      "the value before).\n");
}

/* The calibrated model's description: the source's, without an earlier
 * calibration's ", N estimated parameters CALIBRATED (C) against SET" (a
 * file calibrated again says so once, with "again"), then this one's;
 * the source's part is cut at a word, with "...", where the whole would
 * pass the loader's 255 characters. */
void hn_calib_description(const char *source, int nparam, const char *set, char *out, size_t len)
{
    char base[256], tail[200];
    snprintf(base, sizeof base, "%s", source);
    const char *again = "";
    char *mark = strstr(base, " CALIBRATED (C) against ");
    if (mark) {
        char *comma = mark;
        while (comma > base && *comma != ',')
            comma--;
        if (*comma == ',') {
            *comma = 0;
            again = " again";
        }
    }
    snprintf(tail, sizeof tail, ", %d estimated parameter%s CALIBRATED (C)%s against %s", nparam,
             nparam == 1 ? "" : "s", again, set);
    size_t room = len < 256 ? len - 1 : 255, tl = strlen(tail);
    if (strlen(base) + tl > room && room > tl + 4) {
        size_t keep = room - tl - 3;
        while (keep > 0 && base[keep] != ' ')
            keep--;
        snprintf(base + keep, sizeof base - keep, "...");
    }
    snprintf(out, len, "%s%s", base, tail);
}

/* The model file with the calibrated numbers, then its name and
 * description changed too (compose again), into b. */
static hn_status compose_model(hn_study *s, const hn_calib_options *o, const hn_calibration *c,
                               const hn_calib_record *rec, const char *header, const char *out_path,
                               hn_sbuf *b)
{
    hn_mfile *f = &s->mfile;
    char name[HN_NAME_LEN], text[600];
    if (rec && rec->name && strlen(rec->name) >= sizeof name) /* never a cut name */
        return hn_error(HN_ERR_ARG, "model name '%.40s...': %zu bytes; at most %zu", rec->name,
                        strlen(rec->name), sizeof name - 1);
    if (rec && rec->name && rec->name[0])
        snprintf(name, sizeof name, "%s", rec->name);
    else
        snprintf(name, sizeof name, "%.50s_calibrated", hn_model_name(s->base));
    hn_mfile_site *sm = hn_mfile_find(f, "model"), *sd = hn_mfile_find(f, "description");
    write_ctx w = {s, o, c};
    HN_TRY(hn_study_compose(s, c->eval[c->best].x, header, calibrated_comment, &w, out_path, b));
    /* compose set the numbers; the strings change too, then compose again */
    if (!sm && !sd)
        return HN_OK;
    if (sm)
        hn_mfile_yaml_string(sm->replacement, sizeof sm->replacement, name);
    if (sd) {
        hn_calib_description(hn_model_description(s->base), s->nparam, s->target[0].name, text,
                             sizeof text);
        hn_mfile_yaml_string(sd->replacement, sizeof sd->replacement, text);
    }
    b->len = 0;
    return hn_mfile_compose(f, header, calibrated_comment, &w, b);
}

hn_status hn_calib_write_model(hn_study *s, const hn_calib_options *o, const hn_calibration *c,
                               const hn_calib_record *rec, const char *out_path)
{
    if (!c->neval)
        return hn_error(HN_ERR_ARG, "calibrate: nothing to write");
    const char *base = strrchr(out_path, '/') ? strrchr(out_path, '/') + 1 : out_path;
    hn_sbuf h = {0};
    header_run(&h, s, o, c, rec, base);
    header_results(&h, s, c, rec);
    hn_status st = h.failed ? hn_error(HN_ERR_NOMEM, "out of memory") : HN_OK;
    hn_sbuf b = {0};
    if (st == HN_OK)
        st = compose_model(s, o, c, rec, h.s, out_path, &b);
    if (st == HN_OK)
        st = hn_mfile_write_checked(out_path, b.s, b.len, "the calibrated model");
    hn_sbuf_free(&b);
    hn_sbuf_free(&h);
    return st;
}
