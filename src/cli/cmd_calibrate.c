/*
 * cmd_calibrate.c - `headneck calibrate`: fit a model's estimated parameters
 * to corridors with NLopt (studies/calibrate.h), write the calibrated model
 * file with its provenance, and score it on sets the objective never saw.
 */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "runopts.h"
#include "studies/calibrate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CMD "calibrate"
#define MAX_LIST 32

static const hn_opt_command USAGE = {
    .synopsis = "MODEL.yaml " HN_OPT_NAME_LOADCASE " FILE [" HN_OPT_NAME_LOADCASE
                " FILE ...]\n           --param PATH=LO:HI [--param ...] --out CALIBRATED.yaml "
                "[options]",
    .about = "Fits the named model-file numbers to the corridors of the load case(s) with NLopt\n"
             "and writes CALIBRATED.yaml: MODEL.yaml with the fitted values, each tagged C with\n"
             "the data, objective, algorithm, budget and final objective in its comment, and a\n"
             "header recording the command, the run and the scores before and after. Sets given\n"
             "with --validate-on are scored before and after but never seen by the objective:\n"
             "a fit to one data set is not a validation on it (docs/model.md §16).\n"
             "\n"
             "--param PATH=LO:HI names a number of the model file by the loader's field name,\n"
             "e.g. stiffness.rom_extension_deg=-10:-5, damping_functions[2].c0_Nms_per_rad=0.05:2\n"
             "(0-based indices), head.cg_from_oc_mm[0]=5:20; or a table column as a whole by a\n"
             "factor > 0, stiffness.table_deg_Nm[][1]=0.5:2 (the torques: the curve stays\n"
             "monotone), or one direction of it: TABLE[-][1] the rows of negative angle\n"
             "(extension), TABLE[+][1] those of positive angle (flexion; docs/model.md §4.8).\n"
             "Only E and C numbers move unless --allow-paper-values.\n"
             "\n"
             "The objective (minimised; the calibrated file's header gives its exact form):\n"
             "iso: 1 - weighted mean ISO/TS 18571 R over the corridor channels; S: the paper's\n"
             "S; weighted: iso + w S. The peak limit: the largest |value| over the whole run may\n"
             "exceed the corridor's largest |bound| by --peak-margin F; beyond, a penalty (so a\n"
             "fit cannot ride the corridor and fly off after).\n",
    .example =
        "example:\n"
        "  headneck calibrate models/female35.yaml --loadcase models/loadcases/stemper2004_passive.yaml \\\n"
        "      --param damping_functions[2].c0_Nms_per_rad=0.05:2 --param stiffness.stop_torque_Nm=1:20 \\\n"
        "      --weight head_rel_t1_deg=3 --algorithm crs2+bobyqa --budget 200 \\\n"
        "      --validate-on models/loadcases/humm2021_female_passive.yaml --out calibrated.yaml\n",
};

typedef struct calib_args {
    const char *model, *out, *log, *name, *corridors, *source;
    const char *loadcase[MAX_LIST], *validate[MAX_LIST], *param[MAX_LIST];
    int nloadcase, nvalidate, nparam, case_number, threads, quiet, allow_paper;
    double T_ms, duration_ms;
    hn_calib_options o;
} calib_args;

/* --weight CHANNEL=W into the options' weights */
static int weight_option(const char *v, void *dst, char *why, size_t len)
{
    hn_calib_options *o = dst;
    const char *eq = strrchr(v, '=');
    double w;
    if (eq && (size_t)(eq - v) >= sizeof o->weight[0].channel) { /* never a cut name */
        snprintf(why, len, "a channel name of at most %zu bytes", sizeof o->weight[0].channel - 1);
        return 0;
    }
    if (!eq || eq == v || !hn_opt_number(eq + 1, &w) || o->nweight == HN_CORRIDOR_MAX)
        return 0;
    for (int j = 0; j < o->nweight; j++) /* the first won in silence */
        if (strlen(o->weight[j].channel) == (size_t)(eq - v) &&
            !strncmp(o->weight[j].channel, v, (size_t)(eq - v))) {
            snprintf(why, len, "one weight per channel: %s has %g already", o->weight[j].channel,
                     o->weight[j].w);
            return 0;
        }
    hn_calib_weight *k = &o->weight[o->nweight++];
    snprintf(k->channel, sizeof k->channel, "%.*s", (int)(eq - v), v);
    k->w = w;
    return 1;
}

/* --peak-limit CHANNEL into the options' channels */
static int peak_option(const char *v, void *dst, char *why, size_t len)
{
    hn_calib_options *o = dst;
    if (strlen(v) >= HN_NAME_LEN) { /* never a cut name */
        snprintf(why, len, "a channel name of at most %d bytes", HN_NAME_LEN - 1);
        return 0;
    }
    if (o->npeak == HN_CORRIDOR_MAX)
        return 0;
    snprintf(o->peak_channel[o->npeak++], HN_NAME_LEN, "%s", v);
    return 1;
}

static int objective_option(const char *v, void *dst, char *why, size_t len)
{
    (void)why, (void)len;
    return hn_calib_objective_parse(v, dst);
}

/* --algorithm: one the library knows (its message says which) */
static int algorithm_option(const char *v, void *dst, char *why, size_t len)
{
    hn_calib_options *o = dst;
    if (hn_calib_algorithm_check(v) != HN_OK) {
        const char *e = strstr(hn_last_error(), "expected ");
        snprintf(why, len, "%s", e ? e + 9 : hn_last_error());
        return 0;
    }
    snprintf(o->algorithm, sizeof o->algorithm, "%s", v);
    return 1;
}

/* Returns -1 to go on, else the exit code. */
static int parse_args(int argc, char **argv, calib_args *a)
{
    memset(a, 0, sizeof *a);
    hn_calib_options_default(&a->o);
    a->case_number = 3;
    a->threads = 1;
    a->duration_ms = HN_CLI_DURATION_MS;
    hn_calib_options *o = &a->o;
    int margin_given = 0, no_limit_given = 0;
    const hn_option opts[] = {
        HN_OPT_MODEL(&a->model),
        HN_OPT_GROUP("parameters (bounds required)"),
        HN_OPT_PARAMS(a->param, &a->nparam, MAX_LIST),
        HN_OPT_ALLOW_PAPER(&a->allow_paper),
        HN_OPT_GROUP("data"),
        HN_OPT_LOADCASES(a->loadcase, &a->nloadcase, MAX_LIST,
                         "a fit set: the load case and its corridors", .flags = HN_OPT_REQUIRED),
        HN_OPT_CORRIDORS(&a->corridors, "corridors for every fit set",
                         .default_text = "each load case's"),
        HN_OPT_SOURCE(&a->source, .default_text = "the load case's"),
        HN_OPT_CASE(&a->case_number),
        HN_OPT_T_MS(&a->T_ms),
        HN_OPT_RUN_DURATION_MS(&a->duration_ms, "simulated time; peaks are taken over it"),
        HN_OPT_STRINGS("--validate-on", a->validate, &a->nvalidate, MAX_LIST, "FILE",
                       "a load case scored before and after only"),
        HN_OPT_GROUP("objective"),
        HN_OPT_CALLBACK("--objective", &o->objective, objective_option, "NAME",
                        "iso, S or weighted", "what is minimised: iso, S or weighted (see above)",
                        .default_text = "iso"),
        HN_OPT_CALLBACK_REPEAT("--weight", o, weight_option, "CHANNEL=W",
                               "CHANNEL=W with W a number, once per corridor channel",
                               "ISO term weight of a channel (1 unless given; 0 leaves it out)"),
        HN_OPT_NONNEGATIVE("--s-weight", &o->s_weight, "W", "S's weight in 'weighted'"),
        HN_OPT_NONNEGATIVE("--peak-margin", &o->peak_margin, "F",
                           "the peak limit's margin over the corridor's largest |bound|",
                           .given = &margin_given),
        HN_OPT_NONNEGATIVE("--peak-weight", &o->peak_weight, "W", "the peak penalty's weight"),
        HN_OPT_CALLBACK_REPEAT(
            "--peak-limit", o, peak_option, "CHANNEL", "a channel name, once per corridor channel",
            "a channel the peak limit applies to", .default_text = "every weighted channel"),
        HN_OPT_SET_DOUBLE("--no-peak-limit", &o->peak_margin, -1, "no peak limit",
                          .given = &no_limit_given),
        HN_OPT_NONNEGATIVE("--no-worse", &o->no_worse_weight, "W",
                           "penalty W x (R at the start - R) for every weighted channel that ends "
                           "worse than it began (0: off)"),
        HN_OPT_DOUBLE_IN("--stop-share-limit", &o->stop_share_limit, "F", 0, 1,
                         "penalty for every joint whose end stop carries more than F of its "
                         "passive torque at the head's peak (docs/model.md §4.7)",
                         .default_text = "off"),
        HN_OPT_NONNEGATIVE("--stop-share-weight", &o->stop_share_weight, "W",
                           "the stop-share penalty's weight"),
        HN_OPT_NONNEGATIVE("--extension-bound", &o->extension_weight, "W",
                           "penalty W x the relative excess of the head's peak extension over "
                           "the joints' extension limits + 2° each (docs/model.md §4.7; 0: off)"),
        HN_OPT_DOUBLE_IN("--extension-margin", &o->extension_margin, "F", 0, 0.5,
                         "the extension penalty starts F of the bound below it (e.g. 0.005: "
                         "0.4° of 80°), so that integration noise cannot carry the calibrated "
                         "head past the bound"),
        HN_OPT_GROUP("method"),
        HN_OPT_CALLBACK("--algorithm", o, algorithm_option, "NAME", "an NLopt algorithm",
                        "bobyqa, cobyla, neldermead, sbplx (local); crs2, direct, isres, mlsl "
                        "(global); A+B: A with 2/3 of the budget, then B from A's best",
                        .default_text = "bobyqa"),
        HN_OPT_INT("--budget", &o->budget, "N", 1, 1e9, "evaluations in all"),
        HN_OPT_POSITIVE("--xtol", &o->xtol_rel, "X", "local methods' relative step tolerance"),
        HN_OPT_SEED(&o->seed, 1e9),
        HN_OPT_THREADS(&a->threads, HN_STUDY_MAX_THREADS),
        HN_OPT_GROUP("output"),
        HN_OPT_OUT(&a->out, "FILE.yaml",
                   HN_OPT_OUT_FILE_HELP("the calibrated model (moved into place after it has "
                                        "loaded)"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_MODEL_NAME(&a->name, "its model name", .default_text = "<model>_calibrated"),
        HN_OPT_STRING("--log", &a->log, "FILE.csv", HN_OPT_OUT_FILE_HELP("every evaluation"),
                      .default_text = "FILE.log.csv beside --out (a file)"),
        HN_OPT_QUIET(&a->quiet),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc < 0 && margin_given && no_limit_given) { /* the last one won, in silence */
        fprintf(stderr, "headneck " CMD ": --peak-margin and --no-peak-limit: give one\n");
        return 2;
    }
    return rc < 0 && hn_run_check_study_duration(CMD, a->duration_ms) ? 2 : rc;
}

/* The model and the log against the inputs of both studies (args.h);
 * returns 0 or the exit code. */
static int check_outputs(const calib_args *a, const hn_study *fit, const hn_study *val,
                         const char *log)
{
    hn_out_target t;
    if (hn_out_resolve(a->out, &t) != HN_OK) { /* a folder, a dangling link: that first */
        fprintf(stderr, "headneck " CMD ": --out %s\n", hn_last_error());
        return 2;
    }
    if (!a->log && t.kind != HN_OUT_NEW && t.kind != HN_OUT_REPLACE) {
        fprintf(stderr,
                "headneck " CMD ": --out %s: give --log FILE too (its default is a file "
                "beside --out)\n",
                a->out);
        return 2;
    }
    enum { MAX = 2 * (1 + 4 * HN_STUDY_MAX_TARGETS) };
    hn_arg_file in[MAX],
        out[] = {{"--out", a->out, HN_ARG_FILE_MKDIR}, {"--log", log, HN_ARG_FILE_MKDIR}};
    int nin = hn_run_study_files(fit, a->model, in, MAX);
    nin += hn_run_study_files(val, a->model, in + nin, MAX - nin);
    return hn_arg_check_files(CMD, out, 2, in, nin);
}

/* Set up a study (the fit sets, or the validation sets) with the parameters.
 * Returns 0 if ready, else the exit code (message printed): 2 for a bad
 * --param, 1 otherwise. */
static int open_study(hn_study *s, const calib_args *a, const char *const *lcs, int nlc)
{
    if (hn_study_open(s, a->model, 1, a->allow_paper) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 1;
    }
    for (int k = 0; k < a->nparam; k++)
        if (hn_study_add_param(s, a->param[k]) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": --param %s\n", hn_last_error());
            return 2;
        }
    int rc = hn_run_check_case(CMD, HN_OPT_NAME_CASE, s->base, a->case_number);
    if (rc)
        return rc;
    for (int k = 0; k < nlc; k++) {
        if (hn_study_add_target(s, lcs[k], a->corridors, a->source, a->case_number, a->T_ms) !=
            HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 1;
        }
        if (hn_study_set_duration(s, s->ntarget - 1, a->duration_ms, 1) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 2;
        }
    }
    return 0;
}

typedef struct progress {
    int tty, quiet;
    const hn_study *s;
} progress;

static void show(const hn_calib_eval *e, int budget, void *user)
{
    const progress *p = user;
    if (p->quiet)
        return;
    fprintf(stderr, "%scalibrate: %4d/%d  J %.5f  best %.5f  stage %d  %.2f s%s%s",
            p->tty ? "\r" : "", e->index, budget, e->J, e->best, e->stage, e->run.wall_s,
            e->run.ok ? "" : "  (failed: ", e->run.ok ? "" : e->run.message);
    fprintf(stderr, "%s%s", e->run.ok ? "" : ")", p->tty ? "   " : "\n");
}

static void print_scores(const hn_study *s, const hn_study_run *before, const hn_study_run *after,
                         const char *what)
{
    for (int t = 0; t < s->ntarget; t++) {
        const hn_corridor_set *cs = &s->target[t].cs;
        printf("\n%s: %s (%s%s%s)\n", what, s->target[t].name, cs->path, cs->source[0] ? ", " : "",
               cs->source);
        printf("  %-18s %8s %8s %10s %10s\n", "channel", "R before", "R after", "peak before",
               "peak after");
        for (int k = 0; k < cs->n; k++)
            printf("  %-18s %8.3f %8.3f %10.4g %10.4g\n", cs->c[k].channel, before->R[t][k],
                   after->R[t][k], before->peak[t][k], after->peak[t][k]);
    }
}

/* What the calibration found: the run, the parameters, the scores before
 * and after (the validation sets' with what they share with the fit sets). */
static void print_result(const calib_args *a, const hn_study *fit, const hn_study *val,
                         const hn_calibration *c, const hn_study_run *vb, const hn_study_run *va)
{
    const hn_calib_eval *best = &c->eval[c->best];
    printf("calibration of %s: started %s, ended %s; %d evaluations in %.1f s\n", a->model,
           c->started, c->ended, c->neval, c->wall_s);
    printf("objective %s: start %.5f (penalty %.4f) -> %.5f (penalty %.4f) at evaluation %d\n",
           hn_calib_objective_name(a->o.objective), c->eval[0].J, c->eval[0].penalty, best->J,
           best->penalty, best->index);
    printf("the start: 1 evaluation (the file's values; its log row is stage 1's)\n");
    for (int g = 0; g < c->nstage; g++)
        printf("stage %d: %d evaluations, %s\n", g + 1, c->stage_evals[g], c->stop[g]);
    printf("\n  %-44s %12s %12s %10s %10s\n", "parameter", "start", "calibrated", "lo", "hi");
    for (int k = 0; k < fit->nparam; k++)
        printf("  %-44s %12.6g %12.6g %10g %10g\n", fit->param[k].path, fit->param[k].start,
               best->x[k], fit->param[k].lo, fit->param[k].hi);
    print_scores(fit, &c->eval[0].run, &best->run, "fit set");
    if (a->nvalidate) {
        char what[480], dep[400];
        hn_calib_study_dependence(val, fit, dep, sizeof dep);
        snprintf(what, sizeof what, "VALIDATION set (never seen by the objective%s)", dep);
        print_scores(val, vb, va, what);
    }
}

int hn_cli_calibrate(int argc, char **argv)
{
    calib_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0)
        return rc;
    for (int v = 0; v < a.nvalidate; v++) /* a fit set is no validation (it was called unseen) */
        for (int f = 0; f < a.nloadcase; f++)
            if (hn_arg_same_file(a.validate[v], a.loadcase[f])) {
                fprintf(stderr,
                        "headneck " CMD ": --validate-on %s is the fit set %s (%s): a set the "
                        "objective fits is no validation; give another load case\n",
                        a.validate[v], a.loadcase[f], HN_OPT_NAME_LOADCASE);
                return 2;
            }
    static hn_study fit, val; /* large */
    memset(&fit, 0, sizeof fit);
    memset(&val, 0, sizeof val);
    hn_calibration c = {0};
    char log[PATH_MAX];
    int ln;
    if (a.log)
        ln = snprintf(log, sizeof log, "%s", a.log);
    else {
        size_t n = strlen(a.out);
        int yaml = n > 5 && !strcmp(a.out + n - 5, ".yaml");
        ln = snprintf(log, sizeof log, "%.*s.log.csv", (int)(yaml ? n - 5 : n), a.out);
    }
    if (ln < 0 || (size_t)ln >= sizeof log) { /* a cut name would be another file */
        fprintf(stderr, "headneck calibrate: the log's path (%s) is longer than %zu bytes\n",
                a.log ? "--log" : "--out without .yaml, then .log.csv", sizeof log - 1);
        return 2;
    }
    char *command = hn_arg_command_line(argc, argv);
    rc = 1;
    int bad = open_study(&fit, &a, a.loadcase, a.nloadcase);
    if (!bad && a.nvalidate)
        bad = open_study(&val, &a, a.validate, a.nvalidate);
    if (!bad && hn_study_check_bounds(&fit) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": --param %s\n", hn_last_error());
        bad = 2;
    }
    if (!bad)
        bad = check_outputs(&a, &fit, &val, log);
    if (bad) {
        rc = bad;
        goto done;
    }
    progress pr = {isatty(2), a.quiet, &fit};
    a.o.progress = show;
    a.o.user = &pr;
    a.o.target_threads = a.threads;
    if (!a.quiet)
        fprintf(stderr, "calibrate: %s, %d parameter(s), %d fit set(s), %s, budget %d\n", a.model,
                fit.nparam, fit.ntarget, a.o.algorithm, a.o.budget);
    if (hn_calibrate(&fit, &a.o, &c) != HN_OK) {
        if (pr.tty && !a.quiet)
            fputc('\n', stderr);
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    if (pr.tty && !a.quiet)
        fputc('\n', stderr);
    hn_study_run vb, va;
    const hn_calib_eval *best = &c.eval[c.best];
    if (a.nvalidate) {
        double x0[HN_STUDY_MAX_PARAMS];
        hn_study_start(&val, x0);
        val.target_threads = a.threads;
        if (hn_study_evaluate(&val, x0, &vb, NULL) != HN_OK ||
            hn_study_evaluate(&val, best->x, &va, NULL) != HN_OK || !vb.ok || !va.ok) {
            fprintf(stderr, "headneck " CMD ": validation: %s\n",
                    !vb.ok   ? vb.message
                    : !va.ok ? va.message
                             : hn_last_error());
            goto done;
        }
    }
    hn_calib_record rec = {.command = command,
                           .name = a.name,
                           .log_path = log,
                           .validation = a.nvalidate ? &val : NULL,
                           .validation_before = &vb,
                           .validation_after = &va,
                           .threads = a.threads};
    if (hn_calib_write_log(&fit, &a.o, &c, log) != HN_OK ||
        hn_calib_write_model(&fit, &a.o, &c, &rec, a.out) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    print_result(&a, &fit, &val, &c, &vb, &va);
    printf("\nwrote %s and %s\n", hn_out_name(a.out), hn_out_name(log));
    rc = 0;
done:
    free(command);
    hn_calibration_free(&c);
    hn_study_close(&val);
    hn_study_close(&fit);
    return rc;
}
