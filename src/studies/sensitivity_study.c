/* sensitivity_study.c - a Morris or Sobol study of the model's parameters
 * (sensitivity_study.h). */
#include "studies/sensitivity_study.h"
#include "io/csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

hn_status hn_sensitivity_design(hn_sensitivity *a, const hn_study *s,
                                const hn_sensitivity_options *o)
{
    memset(a, 0, sizeof *a);
    a->o = *o;
    const int k = a->k = s->nparam;
    a->npoint = o->sobol ? o->samples * (k + 2) : o->samples * (k + 1);
    hn_status st = o->sobol
                     ? hn_saltelli_design(k, o->samples, o->seed, &a->u)
                     : hn_morris_design(k, o->samples, o->levels, o->seed, &a->u, &a->factor);
    a->x = malloc((size_t)a->npoint * k * sizeof *a->x);
    a->runs = malloc((size_t)a->npoint * sizeof *a->runs);
    a->y = malloc((size_t)a->npoint * sizeof *a->y);
    a->res = calloc((size_t)s->ntarget * HN_STUDY_NOUT, sizeof *a->res);
    if (st != HN_OK)
        return st;
    if (!a->x || !a->runs || !a->y || !a->res)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (int p = 0; p < a->npoint; p++)
        for (int i = 0; i < k; i++)
            a->x[p * k + i] = s->param[i].lo + a->u[p * k + i] * (s->param[i].hi - s->param[i].lo);
    return HN_OK;
}

hn_status hn_sensitivity_run(hn_sensitivity *a, hn_study *s, hn_study_progress_fn progress,
                             void *user)
{
    HN_TRY(hn_study_evaluate_many(s, a->npoint, a->x, a->runs, progress, user));
    a->nfail = 0;
    for (int p = 0; p < a->npoint; p++)
        a->nfail += !a->runs[p].ok;
    return HN_OK;
}

hn_status hn_sensitivity_indices(hn_sensitivity *a, const hn_study *s)
{
    const int k = a->k;
    for (int t = 0; t < s->ntarget; t++)
        for (int o = 0; o < HN_STUDY_NOUT; o++) {
            double *y = a->y;
            for (int p = 0; p < a->npoint; p++)
                y[p] = a->runs[p].ok ? a->runs[p].out[t][o] : NAN;
            hn_sensitivity_result *r = &a->res[t * HN_STUDY_NOUT + o];
            int any = 0;
            for (int p = 0; p < a->npoint; p++)
                any |= isfinite(y[p]);
            if (!any) { /* e.g. no head angle corridor: nothing to rank */
                for (int i = 0; i < k; i++)
                    r->mr[i] = (hn_morris_result){NAN, NAN, NAN, 0},
                    r->sr[i] = (hn_sobol_result){NAN, NAN, NAN, NAN, 0};
                continue;
            }
            hn_status st = a->o.sobol
                             ? hn_sobol_indices(k, a->o.samples, y, 200, a->o.seed + 1, r->sr)
                             : hn_morris_effects(k, a->o.samples, a->u, a->factor, y, r->mr);
            if (st != HN_OK) {
                char msg[1800];
                snprintf(msg, sizeof msg, "%s", hn_last_error());
                return hn_error(st, "%s: %s", hn_study_output_name(o), msg);
            }
        }
    return HN_OK;
}

void hn_sensitivity_free(hn_sensitivity *a)
{
    free(a->u), free(a->x), free(a->y), free(a->factor), free(a->runs), free(a->res);
    memset(a, 0, sizeof *a);
}

int hn_sensitivity_row_finite(const hn_sensitivity *a, const hn_sensitivity_result *r, int k)
{
    if (a->o.sobol)
        return isfinite(r->sr[k].S1) && isfinite(r->sr[k].S1_se) && isfinite(r->sr[k].ST) &&
               isfinite(r->sr[k].ST_se);
    return isfinite(r->mr[k].mu) && isfinite(r->mr[k].mu_star) && isfinite(r->mr[k].sigma);
}

int hn_sensitivity_output_computed(const hn_sensitivity *a, const hn_sensitivity_result *r)
{
    for (int k = 0; k < a->k; k++)
        if (hn_sensitivity_row_finite(a, r, k))
            return 1;
    return 0;
}

int hn_sensitivity_at_end_count(const hn_sensitivity *a, int t, int o, int *finished)
{
    int n = 0, ok = 0;
    for (int p = 0; p < a->npoint; p++)
        if (a->runs[p].ok && isfinite(a->runs[p].out[t][o])) {
            ok++;
            n += a->runs[p].at_end[t][o];
        }
    *finished = ok;
    return n;
}

/* ---- the results CSV ---------------------------------------------------------------- */

/* An output with no finite value in any run (ISO R without a corridor for
 * the head angle, S without the paper's channels) or a parameter with no
 * finite effect has no row: a comment says so (the CSV holds numbers); so
 * does an output that some runs give at their end (still rising). */
static void not_computed(FILE *fp, const hn_sensitivity *a, const hn_study *s)
{
    for (int t = 0; t < s->ntarget; t++)
        for (int o = 0; o < HN_STUDY_NOUT; o++) {
            const hn_sensitivity_result *r = &a->res[t * HN_STUDY_NOUT + o];
            if (!hn_sensitivity_output_computed(a, r)) {
                fprintf(fp, "# not computed: %s,%s (no run gave a finite value)\n",
                        s->target[t].name, hn_study_output_name(o));
                continue;
            }
            int finished, at_end = hn_sensitivity_at_end_count(a, t, o, &finished);
            if (at_end)
                fprintf(fp,
                        "# at the run's end: %s,%s in %d of %d runs (the curve still rising "
                        "there: the value is where the run stopped, no peak)\n",
                        s->target[t].name, hn_study_output_name(o), at_end, finished);
            for (int k = 0; k < s->nparam; k++)
                if (!hn_sensitivity_row_finite(a, r, k))
                    fprintf(fp, "# not computed: %s,%s,%s (no finite %s)\n", s->target[t].name,
                            hn_study_output_name(o), s->param[k].path,
                            a->o.sobol ? "index" : "elementary effect");
        }
}

static void rows(FILE *fp, const hn_sensitivity *a, const hn_study *s)
{
    for (int t = 0; t < s->ntarget; t++)
        for (int o = 0; o < HN_STUDY_NOUT; o++) {
            const hn_sensitivity_result *r = &a->res[t * HN_STUDY_NOUT + o];
            for (int k = 0; k < s->nparam; k++) {
                if (!hn_sensitivity_row_finite(a, r, k))
                    continue;
                fprintf(fp, "%s,%s,%s,", s->target[t].name, hn_study_output_name(o),
                        s->param[k].path);
                if (a->o.sobol)
                    fprintf(fp, "%.6g,%.6g,%.6g,%.6g,%d\n", r->sr[k].S1, r->sr[k].S1_se,
                            r->sr[k].ST, r->sr[k].ST_se, r->sr[k].n);
                else
                    fprintf(fp, "%.6g,%.6g,%.6g,%d\n", r->mr[k].mu, r->mr[k].mu_star,
                            r->mr[k].sigma, r->mr[k].n);
            }
        }
}

hn_status hn_sensitivity_write_csv(const hn_sensitivity *a, const hn_study *s, const char *path,
                                   double wall_s, int threads)
{
    hn_csv_writer w;
    HN_TRY(hn_csv_open(&w, path));
    FILE *fp = w.fp;
    char levels[40] = ""; /* the Morris grid (the header named no levels) */
    if (!a->o.sobol)
        snprintf(levels, sizeof levels, " on a %d-level grid", a->o.levels);
    fprintf(fp,
            "# sensitivity of %s (headneck sensitivity): %s, %d %s%s, seed %lu; %d runs (%d "
            "failed) in %.1f s on %d thread(s); every run cvode rtol %g atol %g\n",
            s->model_path,
            a->o.sobol ? "Sobol indices, Saltelli sampling" : "Morris elementary effects",
            a->o.samples, a->o.sobol ? "base samples" : "trajectories", levels, a->o.seed,
            a->npoint, a->nfail, wall_s, threads, s->rtol, s->atol);
    for (int k = 0; k < s->nparam; k++)
        fprintf(fp, "# parameter %s%s: %g..%g (file value %g, tag %c)\n", s->param[k].path,
                s->param[k].column_factor ? " (factor)" : "", s->param[k].lo, s->param[k].hi,
                s->param[k].start, s->param[k].tag);
    for (int t = 0; t < s->ntarget; t++) {
        const char *mode = hn_control_mode_name(hn_study_target_control(s, t));
        const hn_study_target *tg = &s->target[t];
        /* which case ran, how long and over which window it was scored
         * (the header named none of them) */
        double run_ms = tg->duration_ms > 0 ? tg->duration_ms : 1e3 * HN_SIM_DEFAULT_DURATION_S;
        double T = tg->T_ms > 0 ? tg->T_ms : floor(hn_corridor_set_common_end_ms(&tg->cs) + 1e-9);
        char window[64];
        snprintf(window, sizeof window, "0-%g ms%s", fmin(T, run_ms),
                 T > run_ms ? " (the run, shorter than the corridors)" : "");
        fprintf(fp,
                "# target %s: load case %s (input %s), corridors %s%s%s, control %s; case %d, "
                "%g ms runs, scores over %s%s\n",
                tg->name, hn_loadcase_path(tg->lc), hn_input_path(tg->input), tg->cs.path,
                tg->cs.source[0] ? " source " : "", tg->cs.source, mode ? mode : "?",
                tg->case_number, run_ms, window,
                hn_study_target_synthetic(tg) ? "; SYNTHETIC input or corridors (not measured data)"
                                              : "");
    }
    if (hn_study_control_idle(s))
        fputs("# note: a target runs under control none, where the control block's numbers "
              "varied here (control.*) never act: their effects there are 0\n",
              fp);
    fputs("# outputs: peak_head_rel_t1_deg and peak_head_x_mm are magnitudes, |value| of the "
          "run's value of largest magnitude (the sign dropped: head x peaks rearward, negative; "
          "sweep's peaks keep it), a run's end value if the curve had not turned; nic_max_m2ps2 "
          "and nkm_max as the injury criteria; iso_r_* ISO/TS 18571 ratings\n",
          fp);
    fputs(a->o.sobol ? "# S1, ST: the shares of the output's variance (first order, total), "
                       "with bootstrap standard errors\n"
                     : "# mu, mu_star, sigma: mean, mean |.| and standard deviation of the "
                       "elementary effects, in the output's units per the parameter's whole "
                       "range (its range mapped onto [0, 1])\n",
          fp);
    not_computed(fp, a, s);
    fprintf(fp, a->o.sobol ? "target,output,parameter,S1,S1_se,ST,ST_se,n\n"
                           : "target,output,parameter,mu,mu_star,sigma,n\n");
    rows(fp, a, s);
    return hn_csv_commit(&w);
}
