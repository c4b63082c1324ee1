/*
 * cmd_report.c - `headneck report`: run (or read back from a `validate`
 * folder) the cases, score them and draw the validation report (docs/model.md §11):
 * one multi-page PDF and, with --png-dir, one PNG per page.
 */
#include "args.h"
#include "cli.h"
#include "reports/calibration_pages.h"
#include "reports/fig_hosts.h"
#include "reports/report.h"
#include "common_options.h"
#include "reports/report_inputs.h"
#include "runopts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define CMD "report"

static const hn_opt_command USAGE = {
    .about = "Runs the cases (or reads them back from a `headneck validate` folder with --from),\n"
             "scores them against the corridors and draws the validation report: title page\n"
             "with every parameter's P/D/E tag, summary table, torque-angle curves (Fig. 5),\n"
             "damping functions (Figs. 6, 9), the T1 input (Figs. 2, 7), per case and channel\n"
             "the corridor with the model curve beside its error graph (Figs. 10-15), maximum\n"
             "errors (Fig. 16), eps and S bars (Fig. 17), ISO/TS 18571 ratings, the motion\n"
             "sequence (Figs. 18-19), injury-criteria traces and the stiffness-scale\n"
             "sensitivity (Fig. A1). Every page's footer names the model, case(s), load case,\n"
             "input and corridors; synthetic data and estimated parameters are marked.\n"
             "\n"
             "--passive LOADCASE (at most 3 times; PNGs passive_*, passive2_*, passive3_*) adds\n"
             "a set: --passive-case under this load case, scored against its corridors (e.g.\n"
             "the passive neck vs the Stemper et al. 2004 PMHS corridors). --at-rest LOADCASE\n"
             "adds a page: case 3 with T1 still, gravity on, 5 s, control posture and none,\n"
             "the head angle rel. T1 and the load on T1 against the weight of head and neck\n"
             "(docs/model.md §17.6). --calibrated FILE adds pages for a calibrated model\n"
             "(headneck calibrate): per --compare-loadcase the corridors with MODEL before and\n"
             "FILE after, and a table of ISO R before and after (beside --published ratings).\n"
             "The metrics are defined on a 1 ms grid: --dt-ms must be 1.\n",
    .example =
        "examples:\n"
        "  headneck report models/female35.yaml --all --out report.pdf --png-dir png\n"
        "  headneck report models/female35.yaml --from out/jari_synthetic \\\n"
        "      --passive models/loadcases/stemper2004_passive.yaml --from-passive out/stemper2004_passive \\\n"
        "      --out out/report/headneck_validation.pdf --png-dir out/report/png\n",
};

/* ---- one set of cases --------------------------------------------------------- */

typedef struct set_job {
    const char *what;           /* "cases" or "passive case" (messages) */
    const char *from;           /* --from DIR, or NULL: run */
    const char *corridors_path; /* NULL: the load case's */
    const char *source;
    double T_ms;
    hn_run_options o; /* load case and input: the options' (or the CSVs') */
    int cases[HN_REPORT_MAX_CASES], ncase;

    hn_run_context ctx;
    hn_corridor_set cs;
    hn_table tables[HN_REPORT_MAX_CASES];
    hn_sim *sims[HN_REPORT_MAX_CASES];
    hn_sim *sens[HN_REPORT_MAX_SCALES];
    hn_report_case rc[HN_REPORT_MAX_CASES];
    char name[HN_NAME_LEN + 16], corridor_label[160], scaling[256], scaling_full[2048];
    char lc_from[PATH_MAX], in_from[PATH_MAX]; /* the CSVs' provenance */
    char run[160];                             /* how the cases ran (hn_run_how_text) */
} set_job;

static void set_job_free(set_job *j)
{
    for (int k = 0; k < HN_REPORT_MAX_CASES; k++) {
        hn_table_free(&j->tables[k]);
        hn_sim_free(j->sims[k]);
    }
    for (int k = 0; k < HN_REPORT_MAX_SCALES; k++)
        hn_sim_free(j->sens[k]);
    hn_corridor_set_free(&j->cs);
    hn_run_context_close(&j->ctx);
}

/* The set's cases read back (--from) or run, and scored. */
static int cases_of_set(set_job *j)
{
    for (int k = 0; k < j->ncase; k++) {
        hn_report_case *c = &j->rc[k];
        c->number = j->cases[k];
        if (j->from) {
            c->get = hn_channel_of_table;
            c->user_data = &j->tables[k];
            c->nrow = j->tables[k].nrow;
        } else {
            if (!(j->sims[k] = hn_run_case(&j->ctx, j->cases[k], &j->o, CMD)))
                return 0;
            c->get = hn_channel_of_sim;
            c->user_data = j->sims[k];
            c->nrow = hn_sim_row_count(j->sims[k]);
        }
        if (hn_report_score_case(c, &j->cs, j->T_ms) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 0;
        }
    }
    return 1;
}

/* Load (or read back, taking the load case, the input and, without
 * --control, the control mode from the CSVs), score and describe one set. */
static int prepare_set(set_job *j, const hn_model *m)
{
    if (j->from) {
        const hn_run_options *o = &j->o;
        hn_report_runs runs;
        hn_report_runs_make(&runs, o->integrator, o->rtol, o->atol, o->dynamics, o->control,
                            o->duration_ms, o->nkm.set ? &o->nkm.ic : NULL,
                            o->load_cell.set ? o->load_cell.m : NULL);
        if (hn_report_read_cases(j->from, m, j->cases, j->ncase, &runs, j->o.loadcase_path,
                                 j->o.input_path, j->tables, j->lc_from, j->in_from,
                                 &j->o.control) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 0;
        }
        j->o.loadcase_path = *j->lc_from ? j->lc_from : NULL;
        j->o.input_path = *j->in_from ? j->in_from : NULL;
    }
    if (!hn_run_context_borrow(&j->ctx, CMD, m, &j->o))
        return 0;
    if (hn_report_corridors(j->what, j->corridors_path, j->source, j->ctx.loadcase, &j->cs, j->name,
                            sizeof j->name, j->corridor_label, sizeof j->corridor_label) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 0;
    }
    return cases_of_set(j);
}

/* ---- parsing ------------------------------------------------------------------ */

#define MAX_PASSIVE 3 /* passive sets: with the cases, report.h's 4 */
/* The command's options; the sets' own ones go into their set_jobs. */
typedef struct report_opts {
    const char *model_path, *out, *png_dir, *date, *channels, *hosts, *at_rest;
    const char *passive_lc[MAX_PASSIVE];
    int npassive;
    hn_calib_pages_options cal; /* --calibrated and its options (cal.calibrated NULL: none) */
    int passive_case, sens_case, nscale, motion_n, no_sens, case_given, all_given, pcase_given;
    int motion[2];
    double scales[HN_REPORT_MAX_SCALES], dpi;
} report_opts;

/* Parse argv; returns -1 to go on, or the exit code (0 after --help, 2). */
static int parse_args(int argc, char **argv, report_opts *o, set_job *J, set_job *P)
{
    const hn_option opts[] = {
        HN_OPT_MODEL(&o->model_path),
        HN_OPT_OUT(&o->out, "REPORT.pdf", "the report, a file whose name ends in .pdf (not '-')",
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_PNG_DIR(&o->png_dir, "also one PNG per page, named after its content "
                                    "(case3_head_rel_t1.png, ...), DIR/index.txt listing them "
                                    "and DIR/manifest.json (an output set)"),
        HN_OPT_DPI(&o->dpi),
        HN_OPT_CORRIDORS(&J->corridors_path, "corridor set",
                         .default_text = "the load case's corridors"),
        HN_OPT_SOURCE(&J->source,
                      .default_text = "the load case's corridor_source, else the file's first"),
        HN_OPT_CASES(J->cases, &J->ncase, HN_REPORT_MAX_CASES, .given = &o->case_given),
        HN_OPT_SET_INT("--all", &J->ncase, 0, "every case of the model (the default)",
                       .given = &o->all_given),
        HN_OPT_T_MS(&J->T_ms),
        HN_OPT_STRING("--from", &J->from, "DIR",
                      "read DIR/case<N>.csv written by `headneck validate` instead of running the "
                      "cases (their provenance must match the model and the run options; "
                      "without --control, the study runs under theirs)"),
        HN_OPT_STRING("--channels", &o->channels, "LIST",
                      "corridor pages for these channels only (comma-separated), or 'all'",
                      .default_text = "every scored channel except T1's own (t1_*, the prescribed "
                                      "input, drawn on the input page)"),
        HN_OPT_INT_LIST("--motion", o->motion, &o->motion_n, 2, "A[,B]", -INFINITY, INFINITY,
                        "motion sequence of case A with case B in grey",
                        .default_text = "4,3 as in the paper's Figs. 18-19, if those cases run"),
        HN_OPT_GROUP("the stiffness-scale study"),
        HN_OPT_INT("--sensitivity-case", &o->sens_case, "N", -INFINITY, INFINITY,
                   "the stiffness-scale study's case"),
        HN_OPT_DOUBLE_LIST("--scales", o->scales, &o->nscale, HN_REPORT_MAX_SCALES, "LIST", 0, 1,
                           10, "its stiffness scales"),
        HN_OPT_FLAG("--no-sensitivity", &o->no_sens, "no sensitivity pages"),
        HN_OPT_GROUP("more sets: the passive neck"),
        HN_OPT_STRINGS("--passive", o->passive_lc, &o->npassive, MAX_PASSIVE, "LOADCASE",
                       "add a set: --passive-case run under this load case"),
        HN_OPT_INT("--passive-case", &o->passive_case, "N", -INFINITY, INFINITY,
                   "the passive set's case", .given = &o->pcase_given),
        HN_OPT_STRING("--passive-corridors", &P->corridors_path, "F",
                      "corridors (with one --passive)", .default_text = "its load case's"),
        HN_OPT_STRING("--from-passive", &P->from, "DIR",
                      "read the passive case from a `validate` folder (one --passive)"),
        HN_OPT_GROUP("pages of other modules"),
        HN_OPT_STRING("--at-rest", &o->at_rest, "LOADCASE",
                      "add the at-rest page (T1 still: e.g. models/loadcases/at_rest.yaml)"),
        HN_OPT_DATE(&o->date),
        HN_OPT_STRING("--calibrated", &o->cal.calibrated, "FILE",
                      "add pages for a calibrated model (see above)"),
        HN_OPT_STRINGS("--compare-loadcase", o->cal.loadcase, &o->cal.nloadcase,
                       HN_CALIB_PAGES_MAX_SETS, "F", "a load case to compare them on",
                       .default_text = "--passive"),
        HN_OPT_STRING("--calibration-log", &o->cal.log, "F",
                      "the calibration's log: the objective's convergence and the parameters' "
                      "paths"),
        HN_OPT_STRING("--published", &o->cal.published, "FILE",
                      "published ratings to show beside them (loadcase,channel,R)"),
        HN_OPT_STRING("--hosts", &o->hosts, "DIR",
                      "add the embedding hosts' pages from DIR (files of headneck_mujoco_host, "
                      "headneck cosim, headneck_simbody_host; see scripts/validate.sh)"),
        HN_OPT_RUN(&J->o),
        HN_OPT_END(),
    };
    return hn_opt_parse(&USAGE, opts, argc, argv);
}

/* What the options must agree on; returns 0 (a message printed) if not. */
static int check_args(const report_opts *o, const set_job *J, const set_job *P)
{
    if (hn_run_options_check_scored(CMD, &J->o) ||
        hn_run_check_cases_distinct(CMD, J->cases, J->ncase))
        return 0;
    const char *why = /* --all beside --case, --passive-case alone: the order decided */
        (o->cal.log || o->cal.published || o->cal.nloadcase) && !o->cal.calibrated
            ? "--calibration-log, --published and --compare-loadcase need --calibrated FILE"
        : o->cal.calibrated && !o->cal.nloadcase && !o->npassive
            ? "--calibrated needs --compare-loadcase (or --passive)"
        : P->from && o->npassive != 1 ? "--from-passive needs --passive LOADCASE, once"
        : P->corridors_path && o->npassive != 1
            ? "--passive-corridors needs --passive LOADCASE, once"
        : o->case_given && o->all_given ? HN_OPT_NAME_CASE
            " and --all: give one (--all is every case)"
        : o->pcase_given && !o->npassive ? "--passive-case needs --passive LOADCASE"
                                         : NULL;
    if (why)
        fprintf(stderr, "headneck " CMD ": %s\n", why);
    return why ? 0 : hn_arg_suffix(CMD, "--out", o->out, ".pdf", 0);
}

/* ---- planning ----------------------------------------------------------------- */

/* Which cases each set runs (every case by default; a passive set one): 0,
 * or 2 for a case the model does not have. */
static int plan_cases(const report_opts *o, const hn_model *model, set_job *J, set_job *Ps)
{
    if (J->ncase == 0)
        for (int i = 0; i < hn_model_case_count(model) && J->ncase < HN_REPORT_MAX_CASES; i++)
            J->cases[J->ncase++] = hn_model_case_number(model, i);
    for (int k = 0; k < J->ncase; k++)
        if (hn_run_check_case(CMD, HN_OPT_NAME_CASE, model, J->cases[k]))
            return 2;
    if (hn_run_check_control(CMD, model, J->o.control))
        return 2;
    for (int k = 0; k < o->npassive; k++) {
        Ps[k].what = "passive case";
        Ps[k].o = J->o;
        Ps[k].o.loadcase_path = o->passive_lc[k];
        Ps[k].o.input_path = NULL; /* the passive load case's own input */
        Ps[k].cases[0] = o->passive_case;
        Ps[k].ncase = 1;
    }
    if (o->npassive && hn_run_check_case(CMD, "--passive-case", model, o->passive_case))
        return 2;
    return o->no_sens ? 0 : hn_run_check_case(CMD, "--sensitivity-case", model, o->sens_case);
}

/* ---- doing -------------------------------------------------------------------- */

/* The stiffness-scale study (Fig. A1): the sensitivity case again with each
 * scale, on every core, over the model and the load case and input the
 * cases ran with (studies/sweep.h). */
static int run_sensitivity(const report_opts *o, set_job *J, hn_report_sensitivity *sens)
{
    memset(sens, 0, sizeof *sens);
    if (o->no_sens)
        return 1;
    sens->case_number = o->sens_case;
    sens->nscale = o->nscale;
    sens->get = hn_channel_of_sim;
    if (!J->o.quiet)
        fprintf(stderr, "report: stiffness sensitivity, case %d at %d scales\n", o->sens_case,
                o->nscale);
    hn_sweep_options so;
    hn_run_sweep_options(&J->ctx, o->sens_case, &J->o, &so);
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    so.threads = cpus > 0 && cpus <= 256 ? (int)cpus : 1;
    if (hn_sweep_stiffness_scales(J->ctx.model, &so, o->scales, o->nscale, J->sens) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": stiffness sensitivity: %s\n", hn_last_error());
        return 0;
    }
    for (int k = 0; k < o->nscale; k++) {
        sens->scale[k] = o->scales[k];
        sens->user_data[k] = J->sens[k];
        sens->nrow = hn_sim_row_count(J->sens[k]);
    }
    return 1;
}

/* The report's view of set s (0: the cases, 1..: the passive cases). */
static int describe_set(const report_opts *o, set_job *j, int s, const hn_report_sensitivity *sens,
                        hn_report_set *set)
{
    static const char *const prefix[1 + MAX_PASSIVE] = {"", "passive_", "passive2_", "passive3_"};
    const hn_loadcase *lc = j->ctx.loadcase;
    memset(set, 0, sizeof *set);
    set->name = j->name;
    set->png_prefix = prefix[s];
    set->loadcase_name = lc ? hn_loadcase_name(lc) : NULL;
    set->loadcase_path = lc ? hn_loadcase_path(lc) : NULL;
    set->input = j->ctx.input;
    set->corridors = &j->cs;
    set->corridor_label = j->corridor_label;
    if (!j->corridors_path && !j->source) /* the load case's own corridors: its statement */
        hn_report_corridor_scaling(set, lc, j->scaling, sizeof j->scaling, j->scaling_full,
                                   sizeof j->scaling_full);
    set->input_synthetic = (lc && hn_loadcase_is_synthetic(lc)) ||
                           (j->ctx.input && hn_input_is_synthetic(j->ctx.input));
    set->synthetic = set->input_synthetic || j->cs.synthetic;
    set->run = hn_run_how_text(&j->o, &j->ctx, j->run, sizeof j->run);
    set->cases = j->rc;
    set->ncase = j->ncase;
    if (s > 0) { /* the passive set has its own channels and no study */
        set->motion_case[0] = j->cases[0];
        return 1;
    }
    set->channels = o->channels;
    set->sensitivity = *sens;
    if (hn_report_check_channels(o->channels, &j->rc[0], &j->cs) != HN_OK ||
        hn_report_motion_cases(j->cases, j->ncase, o->motion, o->motion_n, set->motion_case) !=
            HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 0;
    }
    return 1;
}

/* The pages of other modules, after the report's own (reports/report_inputs.h). */
static int extra_pages(report_opts *o, const hn_model *model, int quiet, hn_report_extras *ex,
                       hn_report_extra_page *extra, int *nextra)
{
    if (o->cal.calibrated && !o->cal.nloadcase)
        o->cal.loadcase[o->cal.nloadcase++] = o->passive_lc[0];
    o->cal.case_number = o->passive_case;
    o->cal.quiet = quiet;
    /* the calibrated model's, the hosts', the at-rest page (case 3) */
    const hn_report_extra_options eo = {o->cal.calibrated ? &o->cal : NULL, o->hosts, o->at_rest,
                                        HN_DEFAULT_CASE, quiet};
    if (hn_report_extra_pages(model, &eo, ex, extra, nextra) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 0;
    }
    return 1;
}

static void print_summary(const report_opts *o, int npages, double wall_s,
                          const hn_report_extras *ex)
{
    printf("wrote %s (%d pages)", o->out, npages);
    if (o->png_dir)
        printf(" and %d PNGs in %s/ (%ld x %ld px, %.0f dpi; index.txt lists them)", npages,
               o->png_dir, lround(HN_A4_LANDSCAPE_W_PT / 72.0 * o->dpi),
               lround(HN_A4_LANDSCAPE_H_PT / 72.0 * o->dpi), o->dpi);
    printf(" in %.1f s\n", wall_s);
    hn_at_rest_page_print(stdout, ex->at_rest); /* the at-rest figures, if the page was asked for */
}

int hn_cli_report(int argc, char **argv)
{
    static set_job job[1 + MAX_PASSIVE]; /* large: not on the stack */
    memset(job, 0, sizeof job);
    set_job *J = &job[0], *P = &job[1];
    J->what = "cases";
    hn_run_options_default(&J->o);
    report_opts o = {.passive_case = 3,
                     .sens_case = 3,
                     .nscale = 5,
                     .dpi = 150.0,
                     .scales = {0.40, 0.55, 0.65, 0.75, 0.90}};
    int r = parse_args(argc, argv, &o, J, P);
    if (r >= 0)
        return r;
    if (!check_args(&o, J, P))
        return 2;
    double wall0 = hn_now_s(); /* the wall clock: what users wait for */
    hn_outset *set;            /* outputs first: refused, or locked, before minutes of work */
    if ((r = hn_arg_document_set(CMD, argc, argv, o.out, NULL, o.png_dir, &set, NULL, 0)) != 0)
        return r;
    hn_model *model = NULL;
    hn_run_options_apply_check(&J->o);
    if (hn_model_load(o.model_path, &model) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        hn_outset_abort(set);
        return 1;
    }
    int rc = 1, nset = 1 + o.npassive, npages = 0;
    hn_report_extras ex = {0};
    hn_report_sensitivity sens;
    hn_report_set sets[1 + MAX_PASSIVE];
    if ((rc = plan_cases(&o, model, J, P)) != 0)
        goto done;
    rc = 1;
    if (!J->o.quiet)
        fprintf(stderr, "report: %s, %d case(s)%s%s\n", hn_model_name(model), J->ncase,
                J->from ? ", to be read from " : "", J->from ? J->from : "");
    for (int s = 0; s < nset; s++)
        if (!prepare_set(&job[s], model))
            goto done;
    if (!run_sensitivity(&o, J, &sens))
        goto done;
    for (int s = 0; s < nset; s++)
        if (!describe_set(&o, &job[s], s, &sens, &sets[s]))
            goto done;
    hn_report_extra_page extra[HN_REPORT_MAX_EXTRA];
    int nextra = 0;
    if (!extra_pages(&o, model, J->o.quiet, &ex, extra, &nextra))
        goto done;
    hn_report rep = {
        .model = model,
        .sets = sets,
        .nset = nset,
        .extra = extra,
        .nextra = nextra,
        .pdf_path = o.out,
        .png_dir = o.png_dir,
        .png_dpi = o.dpi,
        .date = o.date,
        .quiet = J->o.quiet,
        .set = set,
    };
    hn_status st = hn_report_write(&rep, &npages); /* the set is the report's */
    set = NULL;
    if (st != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    print_summary(&o, npages, hn_now_s() - wall0, &ex);
    rc = 0;
done:
    hn_outset_abort(set);
    hn_report_extras_free(&ex);
    for (int s = 0; s < 1 + MAX_PASSIVE; s++)
        set_job_free(&job[s]);
    hn_model_free(model);
    return rc;
}
