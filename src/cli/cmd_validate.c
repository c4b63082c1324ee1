/*
 * cmd_validate.c - `headneck validate`: run cases, score them against a
 * corridor set (docs/model.md §9-§10), write each simulation, its error signals and
 * DIR/scores.json.
 */
#include "args.h"
#include "cli.h"
#include "io/csv.h"
#include "mme_export.h"
#include "model/channels.h"
#include "common_options.h"
#include "runopts.h"
#include "assess/score.h"
#include "assess/corridor_label.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Runs the case(s), scores each against the corridors (the paper's error\n"
             "signals, max |e|, eps_T, eps_R, S_T, S_R, S; ISO/TS 18571; NIC, Nkm) and writes\n"
             "  DIR/case<N>.csv          the simulation\n"
             "  DIR/case<N>_errors.csv   per corridor channel: model, lo, hi and error e(t)\n"
             "  DIR/scores.json          {\"units\", \"best_case\", \"run\", \"cases\": …}\n"
             "and prints a table of the scores. With --format iso-mme also DIR/case<N>_mme/,\n"
             "each case's simulation as an ISO-MME test (test number case<N>); the scores use\n"
             "the run itself. The metrics are defined on a 1 ms grid: --dt-ms must be 1.\n"
             "The files are one output set (docs/formats.md \"Output sets\"): written under\n"
             "temporary names, moved into place when all are complete, then DIR/manifest.json\n"
             "(the command, version, time, every file and its size); other files in DIR are\n"
             "left alone. Another run writing DIR meanwhile is refused (exit 1) while this one\n"
             "holds DIR/.headneck.lock; an interrupted or failed run leaves DIR as it was.\n",
    .example = "examples:\n"
               "  headneck validate models/female35.yaml --all --out out/jari\n"
               "  headneck validate models/female35.yaml " HN_OPT_NAME_CASE
               " 3 --loadcase models/loadcases/stemper2004_passive.yaml --out out/stemper\n",
};

/* What the command line asks for. */
typedef struct validate_args {
    const char *model_path;
    const char *corridors; /* --corridors; NULL: the load case's */
    const char *source;    /* --source of a polygon file; NULL: its first */
    const char *dir;       /* --out */
    int cases[64], ncase;  /* the cases asked for; none: every case */
    double T_ms;           /* --T-ms; 0: what the corridors cover */
    int iso_mme;           /* --format iso-mme: each case also as an ISO-MME test */
    hn_run_options run;
} validate_args;

/* Parse argv into args. Returns -1 to go on, else the exit code: 0 after
 * --help, 2 on bad usage (message printed). */
static int parse_args(int argc, char **argv, validate_args *args)
{
    int case_given = 0, all_given = 0;
    memset(args, 0, sizeof *args);
    hn_run_options_default(&args->run);
    const hn_option opts[] = {
        HN_OPT_MODEL(&args->model_path),
        HN_OPT_CORRIDORS(&args->corridors,
                         "corridor set (lo/hi CSV, mean/SD CSV or outline polygons)",
                         .default_text = "the load case's corridors"),
        HN_OPT_SOURCE(&args->source,
                      .default_text = "the load case's corridor_source, else the file's first"),
        HN_OPT_CASES(args->cases, &args->ncase, 64, .given = &case_given),
        HN_OPT_SET_INT("--all", &args->ncase, 0, "every case of the model (the default)",
                       .given = &all_given),
        HN_OPT_T_MS(&args->T_ms),
        HN_OPT_OUT(&args->dir, "DIR", "output folder (created if missing; not '-')",
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_FORMAT(&args->iso_mme),
        HN_OPT_RUN(&args->run),
        HN_OPT_RESTRAINT(&args->run),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    if (case_given && all_given) {
        fprintf(stderr,
                "headneck validate: " HN_OPT_NAME_CASE " and --all: give one (--all is every "
                "case)\n");
        return 2;
    }
    if ((rc = hn_run_check_cases_distinct("validate", args->cases, args->ncase)) != 0 ||
        (rc = hn_run_options_check_scored("validate", &args->run)) != 0)
        return rc;
    return -1;
}

/* Everything the runs need, loaded before the first. */
typedef struct validate_plan {
    hn_run_context ctx;    /* model, load case, input */
    const char *corridors; /* the corridor file */
    hn_corridor_set cs;
    const hn_loadcase *stated; /* the load case whose corridor_scaling applies to them, or NULL */
    char label[2048];          /* that statement (assess/corridor_label.h), or "" */
    int cases[64], ncase;      /* the cases to run, in order */
    hn_case_result *res;       /* per case */
    char json[4200];           /* DIR/scores.json */
    hn_outset *set;            /* DIR's output set: every file of the run, staged */
    char *command;             /* the command line, for the manifest */
} validate_plan;

/* Member NAME's staged path in the set (path, len); 0 (message printed) if
 * the set refuses it. */
static int member(const validate_plan *p, const char *name, char *path, size_t len, int folder)
{
    hn_status st = folder ? hn_outset_folder(p->set, name, path, len)
                          : hn_outset_file(p->set, name, path, len);
    if (st != HN_OK)
        fprintf(stderr, "headneck validate: %s\n", hn_last_error());
    return st == HN_OK;
}

/* The outputs against the inputs, then DIR's output set (its lock taken
 * before the runs) with every member's name. Returns 0 or the exit code. */
static int plan_outputs(validate_plan *p, const validate_args *args)
{
    hn_arg_file in[HN_RUN_MAX_FILES + 1], out[1 + 3 * 64 + 1];
    int nin = hn_run_context_files(&p->ctx, in), nout = 0;
    in[nin++] = (hn_arg_file){"the corridors", p->corridors, 0};
    static char name[3 * 64 + 1][4300]; /* the members' final paths */
    out[nout++] = (hn_arg_file){"--out", args->dir, HN_ARG_FOLDER};
    for (int k = 0; k < p->ncase; k++)
        for (int f = 0; f < 2; f++) {
            snprintf(name[nout], sizeof name[nout], "%s/case%d%s.csv", args->dir, p->cases[k],
                     f ? "_errors" : "");
            out[nout] = (hn_arg_file){"the output", name[nout], 0};
            nout++;
        }
    out[nout++] = (hn_arg_file){"the output", p->json, 0};
    int rc = hn_arg_check_files("validate", out, nout, in, nin);
    if (rc)
        return rc;
    if (hn_outset_begin(args->dir, p->command, &p->set) != HN_OK) {
        fprintf(stderr, "headneck validate: %s\n", hn_last_error());
        return 1;
    }
    char staged[PATH_MAX * 2], file[64];
    for (int k = 0; k < p->ncase; k++) {
        char csv[4300], mme[4400];
        snprintf(csv, sizeof csv, "%s/case%d.csv", args->dir, p->cases[k]);
        if (args->iso_mme && !hn_cli_mme_replace_beside("validate", csv, mme, sizeof mme))
            return 1;
        for (int f = 0; f < 2 + args->iso_mme; f++) {
            snprintf(file, sizeof file, "case%d%s", p->cases[k],
                     f == 0   ? ".csv"
                     : f == 1 ? "_errors.csv"
                              : "_mme");
            if (!member(p, file, staged, sizeof staged, f == 2))
                return 1;
        }
    }
    return member(p, "scores.json", staged, sizeof staged, 0) ? 0 : 1;
}

/* After the context: the corridors (the option's, else the load case's),
 * the cases (the options', else every case of the model), the output
 * folder and its output set. Returns 0 if ready, else the exit code (message
 * printed). */
static int plan(validate_plan *p, const validate_args *args)
{
    p->corridors = args->corridors;
    if (!p->corridors && p->ctx.loadcase)
        p->corridors = hn_loadcase_corridors_path(p->ctx.loadcase);
    if (!p->corridors) {
        fprintf(stderr, "headneck validate: no --corridors given and the load case names none\n");
        return 1;
    }
    const char *source = args->source;
    if (!source && !args->corridors && p->ctx.loadcase)
        source = hn_loadcase_corridor_source(p->ctx.loadcase);
    if (hn_corridor_set_load(p->corridors, source, &p->cs) != HN_OK) {
        fprintf(stderr, "headneck validate: %s\n", hn_last_error());
        return 1;
    }
    if (hn_score_window_fits(p->ctx.loadcase ? hn_loadcase_name(p->ctx.loadcase) : p->corridors,
                             &p->cs, args->T_ms, args->run.duration_ms, 1) != HN_OK) {
        fprintf(stderr, "headneck validate: %s\n", hn_last_error());
        return 2;
    }
    /* the load case's statement covers its own corridors, read as it says */
    if (!args->corridors && !args->source)
        p->stated = p->ctx.loadcase;
    hn_corridor_scaling_label(p->stated, 1, p->label, sizeof p->label);
    memcpy(p->cases, args->cases, sizeof p->cases);
    p->ncase = args->ncase;
    if (p->ncase == 0)
        for (int i = 0; i < hn_model_case_count(p->ctx.model) && i < 64; i++)
            p->cases[p->ncase++] = hn_model_case_number(p->ctx.model, i);
    snprintf(p->json, sizeof p->json, "%s/scores.json", args->dir);
    p->res = calloc((size_t)p->ncase, sizeof *p->res);
    if (!p->res)
        return 1;
    return plan_outputs(p, args);
}

/* Run, score and write each case: DIR/case<N>.csv and DIR/case<N>_errors.csv.
 * Returns 1 if all went well (0: message printed). */
static int run_cases(validate_plan *p, const validate_args *args)
{
    const hn_loadcase *lc = p->ctx.loadcase;
    if (!args->run.quiet)
        fprintf(stderr, "validate: %s, %d case(s), corridors %s%s%s%s\n",
                hn_model_name(p->ctx.model), p->ncase, p->corridors,
                lc && hn_loadcase_is_synthetic(lc) ? " (SYNTHETIC load case)" : "",
                p->label[0] ? ": " : "", p->label);
    for (int k = 0; k < p->ncase; k++) {
        hn_sim *sim = hn_run_case(&p->ctx, p->cases[k], &args->run, "validate");
        if (!sim)
            return 0;
        char path[PATH_MAX * 2], name[64];
        snprintf(name, sizeof name, "case%d.csv", p->cases[k]);
        hn_status st = hn_outset_file(p->set, name, path, sizeof path);
        if (st == HN_OK)
            st = hn_sim_write_csv(sim, path);
        if (st == HN_OK && args->iso_mme) { /* DIR/case<N>_mme/ from DIR/case<N>.csv */
            char prefix[64];
            snprintf(prefix, sizeof prefix, "case%d_mme/", p->cases[k]);
            if (hn_cli_mme_export_set("validate", path, p->set, prefix, args->run.quiet)) {
                hn_sim_free(sim);
                return 0;
            }
        }
        if (st == HN_OK)
            st = hn_case_score(hn_channel_of_sim, sim, hn_sim_row_count(sim), &p->cs, args->T_ms,
                               &p->res[k]);
        snprintf(name, sizeof name, "case%d_errors.csv", p->cases[k]);
        if (st == HN_OK)
            st = hn_outset_file(p->set, name, path, sizeof path);
        if (st == HN_OK)
            st = hn_case_write_errors(path, hn_channel_of_sim, sim, &p->cs, &p->res[k]);
        hn_sim_free(sim);
        if (st != HN_OK) {
            fprintf(stderr, "headneck validate: case %d: %s\n", p->cases[k], hn_last_error());
            return 0;
        }
    }
    return 1;
}

/* DIR/scores.json, naming the best case (lowest S); *best is its index or -1. */
static int write_scores(validate_plan *p, const validate_args *a, int *best)
{
    hn_run_how how;
    hn_run_how_of(&a->run, &p->ctx, &how);
    hn_json_run run = {.model_file = hn_model_path(p->ctx.model),
                       .control = how.control,
                       .integrator = how.integrator,
                       .dynamics = how.dynamics,
                       .rtol = a->run.rtol,
                       .atol = a->run.atol};
    hn_run_json_files(&a->run, &p->ctx, &run); /* scores.json named none of them */
    double S[64];
    for (int k = 0; k < p->ncase; k++)
        S[k] = p->res[k].scores.S;
    *best = hn_best_case(S, p->ncase);
    char path[PATH_MAX * 2];
    hn_status st = hn_outset_file(p->set, "scores.json", path, sizeof path);
    char reading[300], note[360];
    hn_corridor_synthetic_best(&p->cs, hn_model_name(p->ctx.model), reading, sizeof reading);
    snprintf(note, sizeof note, "lowest S against SYNTHETIC corridors: %s%s", reading,
             strstr(reading, "validation") ? "" : ", not a validation");
    if (st == HN_OK)
        st = hn_json_write_validation(path, p->res, p->cases, p->ncase,
                                      *best >= 0 ? p->cases[*best] : -1,
                                      p->cs.synthetic ? note : NULL, &run, &p->cs, p->stated);
    if (st == HN_OK) { /* every file moves in, then the manifest */
        st = hn_outset_commit(p->set);
        p->set = NULL;
    }
    if (st != HN_OK) {
        fprintf(stderr, "headneck validate: %s\n", hn_last_error());
        return 0;
    }
    return 1;
}

/* Each case's scores, then one line per case. */
static void print_tables(const validate_plan *p, int best)
{
    if (p->label[0]) /* what the scores are against: the set, its source and scaling */
        printf("corridors %s%s%s: %s\n", p->corridors, p->cs.source[0] ? ", source " : "",
               p->cs.source, p->label);
    for (int k = 0; k < p->ncase; k++) {
        printf("\n=== case %d ===\n", p->cases[k]);
        hn_case_result_print(stdout, &p->res[k]);
    }
    printf("\n%-5s %10s %10s %8s %8s %8s %10s %8s %10s\n", "case", "eps_T", "eps_R", "S_T", "S_R",
           "S", "NIC_max", "Nkm_max", "R(h/T1)");
    printf("%-5s %10s %10s %8s %8s %8s %10s %8s %10s\n", "", "mm/ms", "deg/ms", "-", "-", "-",
           "m2/s2", "-", "ISO18571");
    int marked = 0;
    char reading[300];
    hn_corridor_synthetic_best(&p->cs, hn_model_name(p->ctx.model), reading, sizeof reading);
    for (int k = 0; k < p->ncase; k++) {
        const hn_case_result *r = &p->res[k];
        double R = NAN;
        for (int c = 0; c < r->nchan; c++)
            if (!strcmp(r->channel[c], hn_channel_name(HN_CH_HEAD_REL_T1)))
                R = r->iso[c].R;
        /* a maximum at the run's or window's end is no peak: marked, as the
         * case's own table says "(... at 250 ms, the run's end)" */
        int nic_end = isfinite(r->nic_max_m2ps2) && r->injury.nic_at_window_end;
        int nkm_end = isfinite(r->nkm_max) && r->injury.nkm_at_end;
        marked |= nic_end || nkm_end;
        printf("%-5d %10.4g %10.4g %8.4g %8.4g %8.4g %9.4g%s %7.4g%s %10.3f%s%s%s\n", p->cases[k],
               r->scores.eps_T, r->scores.eps_R, r->scores.S_T, r->scores.S_R, r->scores.S,
               r->nic_max_m2ps2, nic_end ? "*" : " ", r->nkm_max, nkm_end ? "*" : " ", R,
               k == best ? "  <- best (lowest S)" : "", k == best && p->cs.synthetic ? ": " : "",
               k == best && p->cs.synthetic ? reading : "");
    }
    if (p->ncase)
        printf("(NIC_max: UNECE GTR 7 over each case's window; Nkm_max with the intercepts of "
               "case %d's table above%s)\n",
               p->cases[0],
               marked ? "; * at the end of the run (Nkm) or of NIC's window: the largest value "
                        "there, the curve still rising, no peak"
                      : "");
}

int hn_cli_validate(int argc, char **argv)
{
    validate_args args;
    int rc = parse_args(argc, argv, &args);
    if (rc >= 0)
        return rc;
    validate_plan p;
    memset(&p, 0, sizeof p);
    if (!strcmp(args.dir, "-")) {
        fprintf(stderr, "headneck validate: --out -: standard output takes a single file; "
                        "validate writes a folder of files\n");
        return 2;
    }
    if (!hn_run_context_open(&p.ctx, "validate", args.model_path, &args.run))
        return 1;
    rc = hn_run_check_control("validate", p.ctx.model, args.run.control);
    for (int k = 0; !rc && k < args.ncase; k++)
        rc = hn_run_check_case("validate", HN_OPT_NAME_CASE, p.ctx.model, args.cases[k]);
    if (rc) {
        hn_run_context_close(&p.ctx);
        return rc;
    }
    p.command = hn_arg_command_line(argc, argv);
    int best;
    rc = p.command ? plan(&p, &args) : 1;
    if (rc == 0 && (!run_cases(&p, &args) || !write_scores(&p, &args, &best)))
        rc = 1;
    if (rc == 0) {
        print_tables(&p, best);
        printf("\nwrote %s\n", p.json);
    }
    hn_outset_abort(p.set); /* a failed run: DIR as it was */
    free(p.command);
    free(p.res);
    hn_corridor_set_free(&p.cs);
    hn_run_context_close(&p.ctx);
    return rc;
}
