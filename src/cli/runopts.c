/* runopts.c - shared run options and running one case (see runopts.h). */
#include "runopts.h"
#include "model/chain_check.h"
#include "base/base.h"
#include "model/channels.h"
#include "assess/score.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int hn_run_parse_nkm(const char *value, void *dst, char *why, size_t len)
{
    hn_run_nkm *n = dst;
    if (!strcmp(value, "model")) {
        n->set = 0;
        return 1;
    }
    if (hn_nkm_intercepts_parse(value, NULL, &n->ic) != HN_OK) {
        snprintf(why, len,
                 "male, model or F,Mflex,Mext (shear N, flexion and extension N·m, "
                 "each > 0), e.g. 845,88.1,47.5");
        hn_error_clear();
        return 0;
    }
    n->set = 1;
    return 1;
}

int hn_run_parse_load_cell(const char *value, void *dst, char *why, size_t len)
{
    hn_run_load_cell *c = dst;
    double v[2];
    int n = 0;
    const char *p = value;
    for (; n < 2; n++) {
        char *end;
        v[n] = strtod(p, &end);
        if (end == p || !isfinite(v[n]) || fabs(v[n]) > 200.0 || (*end && *end != ',') ||
            (*end == ',' && n == 1)) {
            snprintf(why, len, "Z or X,Z in mm (forward, up from OC), each within 200");
            return 0;
        }
        if (!*end)
            break;
        p = end + 1;
    }
    if (n == 0) { /* Z alone: straight above OC, as a dummy's load cell */
        v[1] = v[0];
        v[0] = 0.0;
    }
    c->set = 1;
    c->m[0] = v[0] * 1e-3;
    c->m[1] = v[1] * 1e-3;
    return 1;
}

void hn_run_options_default(hn_run_options *o)
{
    memset(o, 0, sizeof *o);
    o->duration_ms = HN_CLI_DURATION_MS;
    o->dt_ms = 1.0;
    o->integrator = HN_INTEGRATOR_CVODE;
    o->rtol = HN_SIM_DEFAULT_RTOL;
    o->atol = HN_SIM_DEFAULT_ATOL;
    o->control = HN_CONTROL_DEFAULT;
    o->backset_mm = o->hr_height_mm = NAN;
}

/* Load case (the option's or the model's default) and input (the option's
 * or the load case's), read once and shared by every case run. */
static int open_rest(hn_run_context *ctx, const char *cmd, const hn_run_options *o)
{
    const char *lc_path =
        o->loadcase_path ? o->loadcase_path : hn_model_default_loadcase(ctx->model);
    int ok = !lc_path || hn_loadcase_load(lc_path, &ctx->loadcase) == HN_OK;
    const char *in_path = NULL;
    if (ok)
        in_path = o->input_path ? o->input_path
                : ctx->loadcase ? hn_loadcase_input_path(ctx->loadcase)
                                : NULL;
    ok = ok && (!in_path || hn_input_load(in_path, &ctx->input) == HN_OK);
    ctx->has_restraint = o->seat_path || !isnan(o->backset_mm) || !isnan(o->hr_height_mm);
    if (ok && o->seat_path)
        ok = hn_head_restraint_load(o->seat_path, &ctx->restraint) == HN_OK;
    else if (ok && ctx->has_restraint)
        hn_head_restraint_defaults(&ctx->restraint);
    if (!ok) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        hn_run_context_close(ctx);
    }
    return ok;
}

/* The run's length and output interval, checked before anything is loaded
 * (a run too long for its output step is refused naming both options). */
static int check_output(const char *cmd, const hn_run_options *o)
{
    if (o->integrator == HN_INTEGRATOR_RKM && o->dynamics_given &&
        o->dynamics == HN_DYNAMICS_CHAIN) { /* it ran Simbody's system, the header said so */
        fprintf(stderr,
                "headneck %s: --integrator rkm --dynamics chain: RKM integrates Simbody's "
                "system only (the planar chain is CVODE's); give --integrator cvode, or no "
                "--dynamics\n",
                cmd);
        return 0;
    }
    if (hn_sim_check_output(o->duration_ms * 1e-3, o->dt_ms * 1e-3) == HN_OK)
        return 1;
    fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
    return 0;
}

int hn_run_options_check(const char *cmd, const hn_run_options *o)
{
    return check_output(cmd, o) ? 0 : 2;
}

int hn_run_options_check_scored(const char *cmd, const hn_run_options *o)
{
    if (o->dt_ms == 1.0)
        return hn_run_options_check(cmd, o);
    fprintf(stderr,
            "headneck %s: the metrics are defined on a 1 ms grid (docs/model.md §9); "
            "--dt-ms must be 1\n",
            cmd);
    return 2;
}

int hn_run_check_cases_distinct(const char *cmd, const int *cases, int n)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            if (cases[i] == cases[j]) {
                fprintf(stderr, "headneck %s: " HN_OPT_NAME_CASE " %d: given twice\n", cmd,
                        cases[i]);
                return 2;
            }
    return 0;
}

int hn_run_check_case(const char *cmd, const char *opt, const hn_model *model, int case_number)
{
    if (hn_model_has_case(model, case_number))
        return 0;
    char list[256] = "";
    for (int i = 0; i < hn_model_case_count(model); i++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%d", i ? ", " : "",
                 hn_model_case_number(model, i));
    fprintf(stderr, "headneck %s: %s '%d': expected one of %s's cases (%s)\n", cmd, opt,
            case_number, hn_model_path(model), list);
    return 2;
}

int hn_run_check_columns(const char *cmd, const hn_table *t)
{
    for (int k = 0; k < t->ncol; k++) {
        char what[PATH_MAX + 64];
        snprintf(what, sizeof what, "%s: column %d", t->path, k + 1);
        if (hn_channel_check_unit(t->names[k], what) != HN_OK) {
            fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
            return 1;
        }
    }
    return 0;
}

int hn_run_check_control(const char *cmd, const hn_model *model, hn_control_mode mode)
{
    if (mode == HN_CONTROL_DEFAULT || mode == HN_CONTROL_NONE || hn_model_has_control(model))
        return 0;
    fprintf(stderr,
            "headneck %s: --control %s: %s has no control block (docs/model.md §17; "
            "models/female35_active.yaml has one)\n",
            cmd, hn_control_mode_name(mode), hn_model_path(model));
    return 2;
}

void hn_run_options_apply_check(const hn_run_options *o)
{
    if (o->check_simbody)
        hn_model_set_chain_check(HN_CHAIN_CHECK_FULL);
}

int hn_run_context_open(hn_run_context *ctx, const char *cmd, const char *model_path,
                        const hn_run_options *o)
{
    memset(ctx, 0, sizeof *ctx);
    if (!check_output(cmd, o))
        return 0;
    hn_run_options_apply_check(o);
    if (hn_model_load(model_path, &ctx->model) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 0;
    }
    return open_rest(ctx, cmd, o);
}

int hn_run_context_borrow(hn_run_context *ctx, const char *cmd, const hn_model *model,
                          const hn_run_options *o)
{
    memset(ctx, 0, sizeof *ctx);
    ctx->model = (hn_model *)model;
    ctx->borrowed = 1;
    return check_output(cmd, o) && open_rest(ctx, cmd, o);
}

void hn_run_context_close(hn_run_context *ctx)
{
    hn_input_free(ctx->input);
    hn_loadcase_free(ctx->loadcase);
    if (!ctx->borrowed)
        hn_model_free(ctx->model);
    memset(ctx, 0, sizeof *ctx);
}

int hn_run_context_files(const hn_run_context *ctx, hn_arg_file *in)
{
    const hn_loadcase *lc = ctx->loadcase;
    int n = 0;
    in[n++] = (hn_arg_file){"the model", ctx->model ? hn_model_path(ctx->model) : NULL, 0};
    in[n++] = (hn_arg_file){"the load case", lc ? hn_loadcase_path(lc) : NULL, 0};
    in[n++] = (hn_arg_file){"the load case's input", lc ? hn_loadcase_input_path(lc) : NULL, 0};
    in[n++] = (hn_arg_file){"the corridors", lc ? hn_loadcase_corridors_path(lc) : NULL, 0};
    in[n++] = (hn_arg_file){"the input", ctx->input ? hn_input_path(ctx->input) : NULL, 0};
    in[n++] =
        (hn_arg_file){"the seat file", ctx->restraint.path[0] ? ctx->restraint.path : NULL, 0};
    return n;
}

int hn_run_check_study_duration(const char *cmd, double duration_ms)
{
    if (hn_sim_check_output(duration_ms * 1e-3, 1e-3) == HN_OK)
        return 0;
    fprintf(stderr,
            "headneck %s: " HN_OPT_NAME_DURATION_MS " %g: the runs keep a row every 1 ms and end "
            "at their last row, so the simulated time is a whole number of ms (at most 10000)\n",
            cmd, duration_ms);
    return 2;
}

int hn_run_study_files(const hn_study *s, const char *model_path, hn_arg_file *in, int max)
{
    int n = 0;
    if (n < max)
        in[n++] = (hn_arg_file){"the model", model_path, 0};
    for (int t = 0; t < s->ntarget && n + 4 <= max; t++) {
        const hn_study_target *g = &s->target[t];
        in[n++] = (hn_arg_file){"the load case", g->lc ? hn_loadcase_path(g->lc) : NULL, 0};
        in[n++] =
            (hn_arg_file){"the load case's input", g->lc ? hn_loadcase_input_path(g->lc) : NULL, 0};
        in[n++] = (hn_arg_file){"the corridors", g->cs.path[0] ? g->cs.path : NULL, 0};
        in[n++] = (hn_arg_file){"the input", g->input ? hn_input_path(g->input) : NULL, 0};
    }
    return n;
}

typedef struct progress {
    int tty, last_decile, case_number;
} progress;

static int show_progress(double t, double duration, void *data)
{
    progress *p = data;
    int decile = (int)floor(10.0 * t / duration + 1e-9);
    if (decile != p->last_decile) {
        p->last_decile = decile;
        fprintf(stderr, p->tty ? "\r  case %d: %5.1f / %.0f ms" : "  case %d: %.1f / %.0f ms\n",
                p->case_number, t * 1e3, duration * 1e3);
        if (p->tty && decile >= 10)
            fputc('\n', stderr);
    }
    return 0;
}

void hn_run_how_of(const hn_run_options *o, const hn_run_context *ctx, hn_run_how *h)
{
    int rkm = o->integrator == HN_INTEGRATOR_RKM;
    h->control = hn_control_mode_name(
        hn_control_of_run(ctx->model, ctx->loadcase, (hn_control_mode)o->control));
    h->integrator = rkm ? "rkm" : "cvode";
    h->dynamics = rkm || o->dynamics == HN_DYNAMICS_SIMBODY ? "simbody" : "chain";
}

void hn_run_json_files(const hn_run_options *o, const hn_run_context *ctx, hn_json_run *run)
{
    run->loadcase = ctx->loadcase ? hn_loadcase_path(ctx->loadcase) : "";
    run->input = ctx->input ? hn_input_path(ctx->input) : "";
    run->input_from = o->input_path ? "--input" : "the load case's";
    run->duration_ms = o->duration_ms;
    run->dt_ms = o->dt_ms;
    run->restraint = NULL;
    if (!ctx->has_restraint)
        return;
    const hn_head_restraint *hr = &ctx->restraint;
    run->restraint = hn_head_restraint_source(hr);
    run->backset_mm = isnan(o->backset_mm) ? 1e3 * hn_head_restraint_backset_m(hr) : o->backset_mm;
    run->height_mm =
        isnan(o->hr_height_mm) ? 1e3 * hn_head_restraint_height_m(hr) : o->hr_height_mm;
    run->backset_from =
        !isnan(o->backset_mm) ? "--backset-mm" : hn_head_restraint_whose(hr, HN_HR_BACKSET);
    run->height_from =
        !isnan(o->hr_height_mm) ? "--hr-height-mm" : hn_head_restraint_whose(hr, HN_HR_HEIGHT);
}

const char *hn_run_how_text(const hn_run_options *o, const hn_run_context *ctx, char *buf,
                            size_t len)
{
    hn_run_how h;
    hn_run_how_of(o, ctx, &h);
    snprintf(buf, len, "control %s · %s rtol %g atol %g · dynamics %s", h.control, h.integrator,
             o->rtol, o->atol, h.dynamics);
    return buf;
}

const char *hn_run_peak_text(double deg, double t_ms, double end_ms, char *out, size_t len)
{
    char value[48];
    snprintf(value, sizeof value, "%.2f deg", deg);
    if (!strcmp(value, "-0.00 deg")) /* a small negative value: no sign on zero */
        memmove(value, value + 1, strlen(value));
    return hn_peak_when_text(value, deg >= 0, t_ms, end_ms, 0, out, len);
}

hn_sim *hn_run_case(const hn_run_context *ctx, int case_number, const hn_run_options *o,
                    const char *cmd)
{
    hn_sim *sim = NULL;
    progress pr = {isatty(2), -1, case_number};
    if (hn_sim_create(ctx->model, case_number, &sim) != HN_OK ||
        (ctx->loadcase && hn_sim_set_loadcase(sim, ctx->loadcase) != HN_OK) ||
        (ctx->input && hn_sim_set_input(sim, ctx->input) != HN_OK) ||
        hn_sim_set_duration(sim, o->duration_ms * 1e-3) != HN_OK ||
        hn_sim_set_output_interval(sim, o->dt_ms * 1e-3) != HN_OK ||
        hn_sim_set_integrator(sim, o->integrator) != HN_OK ||
        hn_sim_set_dynamics(sim, o->dynamics) != HN_OK ||
        hn_sim_set_control(sim, (hn_control_mode)o->control) != HN_OK ||
        hn_sim_set_tolerances(sim, o->rtol, o->atol) != HN_OK ||
        (o->stiffness_scale > 0 && hn_sim_set_stiffness_scale(sim, o->stiffness_scale) != HN_OK) ||
        (ctx->has_restraint && hn_sim_set_head_restraint(sim, &ctx->restraint, o->backset_mm * 1e-3,
                                                         o->hr_height_mm * 1e-3) != HN_OK) ||
        (o->nkm.set && hn_sim_set_nkm(sim, &o->nkm.ic) != HN_OK) ||
        (o->load_cell.set &&
         hn_sim_set_load_cell(sim, o->load_cell.m[0], o->load_cell.m[1]) != HN_OK) ||
        (!o->quiet && hn_sim_set_progress(sim, show_progress, &pr) != HN_OK) ||
        hn_sim_run(sim) != HN_OK) {
        if (pr.tty && pr.last_decile >= 0 && pr.last_decile < 10)
            fputc('\n', stderr);
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        hn_sim_free(sim);
        return NULL;
    }
    hn_sim_stats st;
    hn_sim_stats_get(sim, &st);
    const double *rel = hn_sim_channel(sim, hn_channel_name(HN_CH_HEAD_REL_T1));
    const double *t = hn_sim_channel(sim, HN_TIME_COLUMN);
    size_t n = hn_sim_row_count(sim), imax = hn_peak_index(rel, n); /* validate's peak */
    char peak[96];
    hn_run_peak_text(rel[imax], t[imax], t[n - 1], peak, sizeof peak);
    if (!o->quiet)
        fprintf(stderr,
                "  case %d: %.0f ms simulated in %.3f s wall, %ld %s steps%s (settling: %ld "
                "steps, %.1f ms); peak head angle rel. T1 %s\n",
                case_number, o->duration_ms, st.wall_s, st.steps,
                o->integrator == HN_INTEGRATOR_CVODE ? "CVODE" : "RKM",
                o->integrator == HN_INTEGRATOR_RKM || o->dynamics == HN_DYNAMICS_SIMBODY
                    ? " on Simbody's system"
                    : "",
                st.settle_steps, st.settle_time_s * 1e3, peak);
    if (!o->quiet)
        hn_run_case_notes(cmd, case_number, o, sim);
    return sim;
}

void hn_run_sweep_options(const hn_run_context *ctx, int case_number, const hn_run_options *o,
                          hn_sweep_options *so)
{
    hn_sweep_options_default(so);
    so->case_number = case_number;
    so->loadcase = ctx->loadcase;
    so->input = ctx->input;
    so->duration_s = o->duration_ms * 1e-3;
    so->dt_s = o->dt_ms * 1e-3;
    so->integrator = (hn_integrator)o->integrator;
    so->dynamics = (hn_dynamics)o->dynamics;
    so->control_given = o->control != HN_CONTROL_DEFAULT;
    so->control = (hn_control_mode)o->control;
    so->rtol = o->rtol;
    so->atol = o->atol;
    so->nkm_intercepts = o->nkm.set ? &o->nkm.ic : NULL;
    so->load_cell_m = o->load_cell.set ? o->load_cell.m : NULL;
}

long hn_run_report_failures(const char *cmd, const hn_sweep_failures *f, long runs, const char *out)
{
    if (!f->count)
        return 0;
    fprintf(stderr,
            "headneck %s: %ld of %ld runs failed (their rows in %s have the error column set "
            "and nan results; the other rows stand)%s\n",
            cmd, f->count, runs, out, f->count > f->nshown ? "; the first:" : ":");
    for (int k = 0; k < f->nshown; k++)
        fprintf(stderr, "  sample %ld: %s\n", f->sample[k], f->reason[k]);
    return f->count;
}
