/*
 * cmd_compare.c - `headneck compare`: the same case of several models under
 * the same load case(s), measured side by side (studies/compare.h) and drawn
 * as a PDF of its own (reports/compare_report.h), with an optional JSON of
 * every number (issue 11: the 35th-percentile female against male models
 * scaled to her size).
 */
#include "args.h"
#include "cli.h"
#include "base/base.h"
#include "model/channels.h"
#include "model/injury.h"
#include "reports/compare_report.h"
#include "common_options.h"
#include "runopts.h"
#include "studies/compare.h"
#include "assess/corridor_label.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CMD "compare"

/* "94.93 @175", or at the run's end "≥ 80.04 (still rising at 250 ms)". */
static void peak_at(const hn_compare_channel *ch, int k, char *out, size_t len)
{
    char v[48];
    if (!ch || !ch->present[k])
        snprintf(out, len, "n/a");
    else if (ch->at_end[k])
        snprintf(out, len, "%s", hn_peak_text(ch->peak[k], 1, ch->peak_t_ms[k], v, sizeof v));
    else
        snprintf(out, len, "%.2f @%.0f", ch->peak[k], ch->peak_t_ms[k]);
}

static void about(FILE *fp)
{
    fprintf(fp,
            "Runs the same case of every model (2 to %d) under the same load case(s) and\n"
            "compares them; the FIRST model is the reference of every difference and rating.\n"
            "Per load case: each channel's peak and its time per model and the difference\n"
            "from the first model; ISO/TS 18571 of each model's curve against the first's;\n"
            "NIC (UNECE GTR 7, over its window) against %.0f and the proposed female %.0f\n"
            "m2/s2, Nkm (each model's intercepts) against 1; a peak at the run's end is\n"
            "printed >= X (still rising), never compared as a peak;\n"
            "with --corridors, each model's scores (Eqs. 1-6, ISO/TS 18571, max |e|); and a\n"
            "one-paragraph reading written from those numbers. Also the models' anthropometry\n"
            "side by side (head mass, head-to-neck mass ratio, neck circumference, spring\n"
            "torque at +-5 deg). The PDF (a document of its own, beside the validation report)\n"
            "overlays head angle rel. T1, head CG x and z, head angle, every joint angle, the\n"
            "upper-neck loads, NIC and Nkm; every page names the models' files, the case, the\n"
            "load case, input and corridors, and marks SYNTHETIC data and ESTIMATED numbers.\n"
            "Peaks, ISO/TS 18571 and the scores are taken on a 1 ms grid: --dt-ms must be 1.\n",
            HN_COMPARE_MAX_MODELS, HN_NIC_THRESHOLD, HN_NIC_THRESHOLD_FEMALE);
}

static const hn_opt_command USAGE = {
    .about_fn = about,
    .example =
        "examples:\n"
        "  headneck scale models/male50.yaml --stature-cm 160 --mass-kg 50 --out scaled.yaml\n"
        "  headneck compare models/female35.yaml scaled.yaml models/male50.yaml " HN_OPT_NAME_CASE
        " 3 \\\n"
        "      --out cmp.pdf --json cmp.json\n"
        "  headneck compare models/female35.yaml scaled.yaml " HN_OPT_NAME_CASE " 3 \\\n"
        "      --loadcase models/loadcases/stemper2004_passive.yaml \\\n"
        "      --corridors models/stemper2004/corridors.csv --out stemper_cmp.pdf --png-dir png\n",
};

/* ---- options -------------------------------------------------------------------- */

typedef struct compare_opts {
    const char *model_path[HN_COMPARE_MAX_MODELS];
    int nmodel;
    const char *loadcase[HN_COMPARE_MAX_SETS];
    int nloadcase;
    const char *corridors[HN_COMPARE_MAX_SETS];
    int ncorridors;
    const char *out, *png_dir, *json, *date;
    int case_number;
    double dpi;
    hn_run_options run; /* --input, durations, integrator, tolerances, --quiet */
} compare_opts;

/* Parse argv; returns -1 to go on, or the exit code (0 after --help, 2). */
static int parse_args(int argc, char **argv, compare_opts *o)
{
    const hn_option opts[] = {
        HN_OPT_OPERANDS(o->model_path, &o->nmodel, 2, HN_COMPARE_MAX_MODELS, "MODEL.yaml",
                        "the model files; the first is the reference"),
        HN_OPT_CASE(&o->case_number),
        HN_OPT_LOADCASES(o->loadcase, &o->nloadcase, HN_COMPARE_MAX_SETS,
                         "a load case (one set of pages each)",
                         .default_text = "the first model's default_loadcase, for every model"),
        HN_OPT_CORRIDORS_LIST(o->corridors, &o->ncorridors, HN_COMPARE_MAX_SETS,
                              "score every model against these corridors: none, or one per "
                              "--loadcase in the same order (a single one without --loadcase)"),
        HN_OPT_INPUT(&o->run.input_path),
        HN_OPT_OUT(&o->out, "COMPARE.pdf",
                   HN_OPT_OUT_FILE_HELP("the comparison (its folder is created); moved into place "
                                        "with the PNGs and the JSON only when every page "
                                        "succeeded"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_PNG_DIR(&o->png_dir, "also one PNG per page (compare_<loadcase>_<page>.png), "
                                    "DIR/index.txt and DIR/manifest.json (an output set)"),
        HN_OPT_JSON(&o->json,
                    HN_OPT_OUT_FILE_HELP("every number as JSON (peaks, differences, ISO ratings, "
                                         "injury criteria, scores, anthropometry, the reading)")),
        HN_OPT_DPI(&o->dpi),
        HN_OPT_DATE(&o->date),
        HN_OPT_GROUP("run options"),
        HN_OPT_RUN_NUMERICS(&o->run),
        HN_OPT_END(),
    };
    return hn_opt_parse(&USAGE, opts, argc, argv);
}

/* What the options must agree on; 0 (message printed) if they do not. */
static int check_args(const compare_opts *o)
{
    for (int a = 1; a < o->nmodel; a++)
        for (int b = 0; b < a; b++)
            if (hn_arg_same_file(o->model_path[a], o->model_path[b])) /* a check, or a slip */
                fprintf(stderr,
                        "headneck " CMD ": note: '%s' is the same model file as '%s': their "
                        "runs are the same (differences 0, ratings 1)\n",
                        o->model_path[a], o->model_path[b]);
    if (!hn_arg_suffix(CMD, "--out", o->out, ".pdf", 1) ||
        (o->json && !hn_arg_suffix(CMD, "--json", o->json, ".json", 1)))
        return 0;
    if (hn_run_options_check_scored(CMD, &o->run))
        return 0;
    int nset = o->nloadcase ? o->nloadcase : 1;
    if (o->ncorridors && o->ncorridors != nset) {
        fprintf(stderr,
                "headneck " CMD ": %d --corridors for %d load case(s): give none, or one per "
                "--loadcase in the same order\n",
                o->ncorridors, nset);
        return 0;
    }
    if (o->run.input_path && nset > 1) {
        fprintf(stderr,
                "headneck " CMD ": --input replaces the input of one load case; %d are "
                "given\n",
                nset);
        return 0;
    }
    return 1;
}

/* ---- the job ----------------------------------------------------------------------- */

typedef struct compare_job {
    hn_model *model[HN_COMPARE_MAX_MODELS];
    hn_run_context ctx[HN_COMPARE_MAX_SETS]; /* load case and input of each set */
    hn_corridor_set cs[HN_COMPARE_MAX_SETS];
    hn_sim *sim[HN_COMPARE_MAX_SETS][HN_COMPARE_MAX_MODELS];
    hn_compare cmp;
} compare_job;

static void job_free(compare_job *j)
{
    for (int s = 0; s < HN_COMPARE_MAX_SETS; s++) {
        for (int k = 0; k < HN_COMPARE_MAX_MODELS; k++)
            hn_sim_free(j->sim[s][k]);
        hn_corridor_set_free(&j->cs[s]);
        hn_run_context_close(&j->ctx[s]);
    }
    for (int k = 0; k < HN_COMPARE_MAX_MODELS; k++)
        hn_model_free(j->model[k]);
}

/* Load the models and check that each has the case: 0, or the exit status. */
static int load_models(const compare_opts *o, compare_job *j)
{
    hn_run_options_apply_check(&o->run);
    for (int k = 0; k < o->nmodel; k++) {
        if (hn_model_load(o->model_path[k], &j->model[k]) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 1;
        }
        if (hn_run_check_case(CMD, HN_OPT_NAME_CASE, j->model[k], o->case_number) ||
            hn_run_check_control(CMD, j->model[k], o->run.control))
            return 2;
        j->cmp.model[k] = j->model[k];
    }
    j->cmp.nmodel = o->nmodel;
    j->cmp.case_number = o->case_number;
    return 0;
}

/* Each set's load case (the first model's default without --loadcase),
 * input and corridors, loaded once for every model. */
static int plan_sets(const compare_opts *o, compare_job *j)
{
    int nset = o->nloadcase ? o->nloadcase : 1;
    if (!o->nloadcase && !hn_model_default_loadcase(j->model[0])) {
        fprintf(stderr, "headneck " CMD ": no --loadcase given and %s names no default_loadcase\n",
                o->model_path[0]);
        return 0;
    }
    for (int s = 0; s < nset; s++) {
        hn_run_options ro = o->run;
        ro.loadcase_path = o->nloadcase ? o->loadcase[s] : NULL;
        if (!hn_run_context_borrow(&j->ctx[s], CMD, j->model[0], &ro))
            return 0;
        const hn_loadcase *lc = j->ctx[s].loadcase;
        /* the load case's own corridor file is read with its corridor_source
         * (Humm's load case scored Stemper's, the file's first source) */
        const char *own = lc ? hn_loadcase_corridors_path(lc) : NULL,
                   *src = lc ? hn_loadcase_corridor_source(lc) : NULL;
        char a[PATH_MAX], b[PATH_MAX];
        int same = o->ncorridors && own && realpath(own, a) && realpath(o->corridors[s], b) &&
                   !strcmp(a, b);
        if (o->ncorridors &&
            hn_corridor_set_load(o->corridors[s], same ? src : NULL, &j->cs[s]) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 0;
        }
        hn_compare_set *set = &j->cmp.set[s];
        set->loadcase_name = lc ? hn_loadcase_name(lc) : NULL;
        set->loadcase_path = lc ? hn_loadcase_path(lc) : NULL;
        set->input_path = j->ctx[s].input ? hn_input_path(j->ctx[s].input) : NULL;
        set->input_synthetic = (lc && hn_loadcase_is_synthetic(lc)) ||
                               (j->ctx[s].input && hn_input_is_synthetic(j->ctx[s].input));
        set->corridors = o->ncorridors ? &j->cs[s] : NULL;
        /* the load case's corridor_scaling speaks of its own corridors as it reads them */
        if (set->corridors && same)
            set->scaling_of = lc;
    }
    j->cmp.nset = nset;
    hn_run_how how; /* the models' controls are theirs: each set names them */
    hn_run_how_of(&o->run, &j->ctx[0], &how);
    j->cmp.how = (hn_json_run){.control = "each model's: sets[].control",
                               .integrator = how.integrator,
                               .dynamics = how.dynamics,
                               .rtol = o->run.rtol,
                               .atol = o->run.atol};
    return 1;
}

/* Every model under every set's load case and input. */
static int run_all(const compare_opts *o, compare_job *j)
{
    for (int s = 0; s < j->cmp.nset; s++) {
        hn_compare_set *set = &j->cmp.set[s];
        for (int k = 0; k < j->cmp.nmodel; k++) {
            if (!o->run.quiet)
                fprintf(stderr, "compare: %s, case %d, on %s\n", hn_model_name(j->model[k]),
                        o->case_number, set->loadcase_name ? set->loadcase_name : "the input");
            hn_run_context ctx = j->ctx[s]; /* the set's load case and input ... */
            ctx.model = j->model[k];        /* ... for this model (not owned) */
            if (!(j->sim[s][k] = hn_run_case(&ctx, o->case_number, &o->run, CMD)))
                return 0;
            set->run[k] =
                (hn_compare_run){hn_channel_of_sim, j->sim[s][k], hn_sim_row_count(j->sim[s][k])};
            const char *mode = hn_control_mode_name(hn_sim_control(j->sim[s][k]));
            snprintf(set->control[k], sizeof set->control[k], "%s", mode ? mode : "");
        }
    }
    return 1;
}

/* The measured numbers the closing notes quote, per set and model. */
static void print_tables(const hn_compare *c)
{
    char run[160];
    printf("compare: case %d; M1 = %s (%s) is the reference; every run %s, its control in "
           "[ ]\n",
           c->case_number, hn_model_name(c->model[0]), hn_model_path(c->model[0]),
           hn_compare_run_text(c, run, sizeof run));
    for (int s = 0; s < c->nset; s++) {
        const hn_compare_set *set = &c->set[s];
        char lab[256];
        hn_corridor_scaling_label(set->corridors ? set->scaling_of : NULL, 0, lab, sizeof lab);
        printf("\n%s (%s), input %s%s, corridors %s%s%s%s%s\n",
               set->loadcase_name ? set->loadcase_name : "-",
               set->loadcase_path ? set->loadcase_path : "-",
               set->input_path ? set->input_path : "-", set->input_synthetic ? " [SYNTHETIC]" : "",
               set->corridors ? set->corridors->path : "none",
               set->corridors && set->corridors->synthetic ? " [SYNTHETIC]" : "",
               lab[0] ? " (" : "", lab, lab[0] ? ")" : "");
        printf("  %-36s %34s %34s %14s %13s %12s\n", "model [control]", "head rel T1 (deg) @ms",
               "head x (mm) @ms", "NIC_max @ms", "Nkm_max", "ISO R vs M1");
        int rel = hn_compare_find_channel(set, hn_channel_name(HN_CH_HEAD_REL_T1));
        int hx = hn_compare_find_channel(set, hn_channel_name(HN_CH_HEAD_X));
        for (int k = 0; k < c->nmodel; k++) {
            char name[64], a[64], b[64], q[32], nic[32];
            snprintf(name, sizeof name, "M%d %s [%s]", k + 1, hn_model_name(c->model[k]),
                     set->control[k][0] ? set->control[k] : "?");
            const hn_compare_channel *cr = rel >= 0 ? &set->chan[rel] : NULL,
                                     *cx = hx >= 0 ? &set->chan[hx] : NULL;
            peak_at(cr, k, a, sizeof a);
            peak_at(cx, k, b, sizeof b);
            if (isfinite(set->injury[k].nic_max_m2ps2)) /* ≥ at its window's end, as Nkm */
                snprintf(nic, sizeof nic, "%s%.3f @%.0f",
                         set->injury[k].r.nic_at_window_end ? "≥ " : "",
                         set->injury[k].nic_max_m2ps2, set->injury[k].nic_t_ms);
            else /* a run too short for its filter: the JSON says why */
                snprintf(nic, sizeof nic, "n/a");
            snprintf(q, sizeof q, "%s%.3f %s", set->injury[k].r.nkm_at_end ? "≥ " : "",
                     set->injury[k].nkm_max,
                     set->injury[k].nkm_quadrant >= 0
                         ? hn_nkm_quadrant_name(set->injury[k].nkm_quadrant)
                         : "-");
            if (!isfinite(set->injury[k].nkm_max))
                snprintf(q, sizeof q, "n/a");
            printf("  %-36s %34s %34s %14s %13s %12.3f\n", name, a, b, nic, q,
                   cr && cr->iso_ok[k] ? cr->iso[k].R : NAN);
        }
        printf("  reading: %s\n", set->reading);
    }
}

int hn_cli_compare(int argc, char **argv)
{
    static compare_job job; /* large: not on the stack */
    memset(&job, 0, sizeof job);
    compare_opts o = {.case_number = 3, .dpi = 150.0};
    hn_run_options_default(&o.run);
    int r = parse_args(argc, argv, &o);
    if (r >= 0)
        return r;
    if (!check_args(&o))
        return 2;
    double wall0 = hn_now_s();
    hn_outset *set; /* outputs first: refused, or locked, before the runs */
    char json[PATH_MAX];
    if ((r = hn_arg_document_set(CMD, argc, argv, o.out, o.json, o.png_dir, &set, json,
                                 sizeof json)) != 0)
        return r;
    int npages = 0, rc = load_models(&o, &job);
    if (rc)
        goto done;
    rc = 1;
    if (!plan_sets(&o, &job) || !run_all(&o, &job))
        goto done;
    if (hn_compare_evaluate(&job.cmp) != HN_OK ||
        (o.json && hn_compare_write_json(&job.cmp, json) != HN_OK)) { /* staged */
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    hn_compare_report rep = {
        .cmp = &job.cmp,
        .pdf_path = o.out,
        .png_dir = o.png_dir,
        .png_dpi = o.dpi,
        .date = o.date,
        .quiet = o.run.quiet,
        .set = set,
    };
    hn_status st = hn_compare_report_write(&rep, &npages); /* all or nothing: the set's */
    set = NULL;
    if (st != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    print_tables(&job.cmp);
    printf("\nwrote %s (%d pages)%s%s", hn_out_name(o.out), npages, o.json ? ", " : "",
           o.json ? hn_out_name(o.json) : "");
    if (o.png_dir)
        printf(" and %d PNGs in %s/ (index.txt lists them)", npages, o.png_dir);
    printf(" in %.1f s\n", hn_now_s() - wall0);
    rc = 0;
done:
    hn_outset_abort(set);
    job_free(&job);
    return rc;
}
