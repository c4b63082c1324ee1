/*
 * cmd_sensitivity.c - `headneck sensitivity`: which estimated parameters
 * drive which outputs. Morris elementary effects or Sobol indices (Saltelli
 * sampling) of the outputs of studies/study.h (peak head angle rel. T1,
 * peak head x, NIC_max, Nkm_max, ISO R) over parameters named by model-file
 * path (studies/sensitivity_study.h), the candidates run on the sweep
 * engine's threads; the tornado pages are reports/sensitivity_pages.h.
 */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "runopts.h"
#include "reports/sensitivity_pages.h"
#include "studies/sensitivity_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CMD "sensitivity"
#define MAX_LIST 32

static const hn_opt_command USAGE = {
    .synopsis = "MODEL.yaml " HN_OPT_NAME_LOADCASE " FILE --param PATH=LO:HI [--param ...]\n"
                "           [--method morris|sobol] [--samples N] [--out RESULTS.csv] [options]",
    .about = "Varies the named model-file numbers over their ranges and reports how much each\n"
             "moves the outputs: peak head angle rel. T1 and peak head x over the whole run,\n"
             "NIC_max, Nkm_max, and ISO/TS 18571 R (the mean over the load case's corridor\n"
             "channels, and that of head angle rel. T1). Prints the ranking per output; --report\n"
             "draws a tornado chart per output.\n"
             "\n"
             "--param PATH=LO:HI as for `headneck calibrate`: a model-file number, or a table\n"
             "column by a factor (stiffness.table_deg_Nm[][1]=0.5:2); only E and C numbers\n"
             "unless --allow-paper-values. Morris: elementary effects mu, mu*, sigma on a grid\n"
             "of --levels levels, --samples trajectories (default 10: 10 (k + 1) runs); Sobol:\n"
             "first-order and total indices from --samples base samples (default 64: 64 (k + 2)\n"
             "runs).\n"
             "\n"
             "A run that fails (a candidate the model refuses, a solver failure) does not stop\n"
             "the study: the effects or samples that need it are left out (each row's n counts\n"
             "those used), and the command prints how many failed and the first reasons and\n"
             "exits with 3 once every output is written (0: every run done; 1: nothing\n"
             "written).\n",
    .example =
        "example:\n"
        "  headneck sensitivity models/female35.yaml --loadcase models/loadcases/stemper2004_passive.yaml \\\n"
        "      --param 'damping_functions[2].c0_Nms_per_rad=0.1:1' --param stiffness.stop_torque_Nm=2:20 \\\n"
        "      --method morris --samples 10 --threads 2 --out sens.csv --report sens.pdf\n",
};

typedef struct sens_args {
    const char *model, *out, *report, *png_dir;
    const char *loadcase[MAX_LIST], *param[MAX_LIST];
    int nloadcase, nparam, case_number, threads, quiet, allow_paper, sobol, samples, levels;
    unsigned long seed;
    double duration_ms;
} sens_args;

static int parse_args(int argc, char **argv, sens_args *a)
{
    memset(a, 0, sizeof *a);
    a->case_number = 3;
    a->threads = 1;
    a->levels = 4;
    a->seed = 1;
    a->duration_ms = HN_CLI_DURATION_MS;
    int levels_given = 0;
    const hn_option opts[] = {
        HN_OPT_MODEL(&a->model),
        HN_OPT_PARAMS(a->param, &a->nparam, MAX_LIST),
        HN_OPT_ALLOW_PAPER(&a->allow_paper),
        HN_OPT_LOADCASES(a->loadcase, &a->nloadcase, MAX_LIST, "the load case and its corridors",
                         .flags = HN_OPT_REQUIRED),
        HN_OPT_CASE(&a->case_number),
        HN_OPT_RUN_DURATION_MS(&a->duration_ms, "simulated time"),
        HN_OPT_CHOICE("--method", &a->sobol, "NAME",
                      ((const char *const[]){"morris", "sobol", NULL}), NULL,
                      "morris (elementary effects) or sobol (first-order and total indices)"),
        HN_OPT_INT("--samples", &a->samples, "N", 2, 1e7,
                   "Morris trajectories or Sobol base samples (at least 2: an effect's spread "
                   "sigma, a Sobol index's estimate, needs two)",
                   .default_text = "10 for morris, 64 for sobol"),
        HN_OPT_INT("--levels", &a->levels, "P", 2, 1e7, "Morris grid levels (even)",
                   .given = &levels_given),
        HN_OPT_SEED(&a->seed, 1e7),
        HN_OPT_THREADS(&a->threads, HN_STUDY_MAX_THREADS),
        HN_OPT_OUT(&a->out, "FILE.csv",
                   HN_OPT_OUT_FILE_HELP("the indices (target, output, parameter, ...)")),
        HN_OPT_STRING("--report", &a->report, "FILE.pdf",
                      HN_OPT_OUT_FILE_HELP("tornado charts, one page per load case and output")),
        HN_OPT_PNG_DIR(&a->png_dir, "and one PNG per page (an output set: DIR/manifest.json)"),
        HN_OPT_QUIET(&a->quiet),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    if (a->sobol && levels_given) { /* Morris's grid: Sobol ignored it */
        fprintf(stderr, "headneck " CMD ": --levels is Morris's grid; --method sobol samples "
                        "without one\n");
        return 2;
    }
    if (a->levels % 2) {
        char v[16];
        snprintf(v, sizeof v, "%d", a->levels);
        hn_opt_error(CMD, "--levels", v, "an even number");
        return 2;
    }
    if (a->png_dir && !a->report) {
        fprintf(stderr, "headneck " CMD ": --png-dir needs --report\n");
        return 2;
    }
    if (hn_run_check_study_duration(CMD, a->duration_ms))
        return 2;
    if (!a->samples)
        a->samples = a->sobol ? 64 : 10;
    return -1;
}

typedef struct progress {
    int tty, quiet;
    double t0;
} progress;

static void show(int done, int total, const hn_study_run *run, void *user)
{
    progress *p = user;
    if (p->quiet)
        return;
    if (p->tty || done == total || done % 10 == 0 || !run->ok)
        fprintf(stderr, "%ssensitivity: %d/%d runs, %.1f s%s%s%s", p->tty ? "\r" : "", done, total,
                hn_now_s() - p->t0, run->ok ? "" : " (a run failed: ", run->ok ? "" : run->message,
                run->ok ? (p->tty ? "" : "\n") : ")\n");
}

/* Rank of the parameters of one result by mu* or S_T, into order[k]. */
static void rank(const sens_args *a, const hn_sensitivity_result *r, int k, int *order)
{
    for (int i = 0; i < k; i++)
        order[i] = i;
    for (int i = 1; i < k; i++)
        for (int j = i; j > 0; j--) {
            double x = a->sobol ? r->sr[order[j]].ST : r->mr[order[j]].mu_star;
            double y = a->sobol ? r->sr[order[j - 1]].ST : r->mr[order[j - 1]].mu_star;
            if (!(isfinite(x) && (!isfinite(y) || x > y)))
                break;
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
}

/* The ranking per target and output on stdout. */
static void print_ranking(const sens_args *a, const hn_study *s, const hn_sensitivity *sa,
                          double wall)
{
    const int k = s->nparam;
    printf("sensitivity of %s: %s, %d %s, %d runs (%d failed) in %.1f s on %d thread(s)\n",
           a->model, a->sobol ? "Sobol indices (Saltelli sampling)" : "Morris elementary effects",
           a->samples, a->sobol ? "base samples" : "trajectories", sa->npoint, sa->nfail, wall,
           a->threads);
    for (int t = 0; t < s->ntarget; t++)
        for (int o = 0; o < HN_STUDY_NOUT; o++) {
            const hn_sensitivity_result *r = &sa->res[t * HN_STUDY_NOUT + o];
            if (!isfinite(a->sobol ? r->sr[0].ST : r->mr[0].mu_star) && !r->mr[0].n && !r->sr[0].n)
                continue;
            int order[HN_STUDY_MAX_PARAMS];
            rank(a, r, k, order);
            printf("\n%s%s, %s (ranked by %s):\n", s->target[t].name,
                   hn_study_target_synthetic(&s->target[t]) ? " (SYNTHETIC)" : "",
                   hn_study_output_name(o), a->sobol ? "total index S_T" : "mu*");
            int finished, at_end = hn_sensitivity_at_end_count(sa, t, o, &finished);
            if (at_end)
                printf("  in %d of %d runs at the run's end (still rising: where it stopped, "
                       "no peak)\n",
                       at_end, finished);
            printf(a->sobol ? "  %-44s %8s %8s %8s %8s\n" : "  %-44s %10s %10s %10s\n", "parameter",
                   a->sobol ? "S1" : "mu", a->sobol ? "+-" : "mu*", a->sobol ? "ST" : "sigma",
                   a->sobol ? "+-" : "");
            for (int q = 0; q < k; q++) {
                int i = order[q];
                if (a->sobol)
                    printf("  %-44s %8.3f %8.3f %8.3f %8.3f\n", s->param[i].path, r->sr[i].S1,
                           r->sr[i].S1_se, r->sr[i].ST, r->sr[i].ST_se);
                else
                    printf("  %-44s %10.4g %10.4g %10.4g\n", s->param[i].path, r->mr[i].mu,
                           r->mr[i].mu_star, r->mr[i].sigma);
            }
        }
}

/* The study: its parameters and targets (exit code 2 for a bad --param). */
static int open_study(const sens_args *a, hn_study *s)
{
    if (hn_study_open(s, a->model, a->threads, a->allow_paper) != HN_OK) {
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
    for (int k = 0; k < a->nloadcase; k++) {
        if (hn_study_add_target(s, a->loadcase[k], NULL, NULL, a->case_number, 0) != HN_OK) {
            fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
            return 1;
        }
        /* the peaks, NIC and Nkm are over the run, whatever its length; only
         * the ratings need the corridors' window, and they say it */
        if (hn_study_set_duration(s, k, a->duration_ms, 0) != HN_OK) {
            fprintf(stderr,
                    "headneck " CMD ": note: %s; its ISO/TS 18571 ratings are taken "
                    "over the run alone\n",
                    hn_last_error());
            s->target[k].duration_ms = a->duration_ms;
        }
    }
    if (hn_study_check_bounds(s) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": --param %s\n", hn_last_error());
        return 2;
    }
    if (hn_study_control_idle(s)) /* said before minutes of runs give effects of 0 */
        fprintf(stderr, "headneck " CMD ": note: a load case runs under control none (its own or "
                        "the model file's), where the control block's numbers varied (control.*) "
                        "never act: their effects there are 0\n");
    return 0;
}

/* The outputs against the inputs, then one output set for all of them (the
 * PNG folder's, or none): its lock is taken before the runs. --out's
 * staged name into csv. Returns 0 or the exit code (message printed). */
static int plan_outputs(const sens_args *a, const hn_study *s, const char *command, hn_outset **set,
                        char *csv, size_t len)
{
    hn_arg_file in[1 + 4 * MAX_LIST];
    int nin = hn_run_study_files(s, a->model, in, 1 + 4 * MAX_LIST);
    hn_arg_file out[] = {
        {"--out", a->out, 0}, {"--report", a->report, 0}, {"--png-dir", a->png_dir, HN_ARG_FOLDER}};
    int rc = hn_arg_check_files(CMD, out, 3, in, nin);
    if (rc)
        return rc;
    if (hn_outset_begin(a->png_dir, command, set) != HN_OK ||
        (a->out && hn_outset_extra(*set, a->out, csv, len) != HN_OK)) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        hn_outset_abort(*set);
        *set = NULL;
        return 1;
    }
    return 0;
}

/* The design run and its indices; the runs' wall time into *wall. */
static int run_study(const sens_args *a, hn_study *s, hn_sensitivity *sa, double *wall)
{
    hn_sensitivity_options so = {a->sobol, a->samples, a->levels, a->seed};
    if (hn_sensitivity_design(sa, s, &so) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 0;
    }
    progress pr = {isatty(2), a->quiet, hn_now_s()};
    if (!a->quiet)
        fprintf(stderr, "sensitivity: %s, %d parameters, %s, %d runs on %d thread(s)\n", a->model,
                sa->k, a->sobol ? "Sobol" : "Morris", sa->npoint, a->threads);
    if (hn_sensitivity_run(sa, s, show, &pr) != HN_OK) {
        fprintf(stderr, "%sheadneck " CMD ": %s\n", pr.tty && !a->quiet ? "\n" : "",
                hn_last_error());
        return 0;
    }
    *wall = hn_now_s() - pr.t0;
    if (pr.tty && !a->quiet)
        fputc('\n', stderr);
    if (hn_sensitivity_indices(sa, s) != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        return 0;
    }
    return 1;
}

/* How many runs failed and the first reasons (in run order), on stderr;
 * returns the count. */
static int report_failures(const hn_sensitivity *sa)
{
    if (!sa->nfail)
        return 0;
    fprintf(stderr,
            "headneck " CMD ": %d of %d runs failed (the effects or samples that need them are "
            "left out)%s\n",
            sa->nfail, sa->npoint, sa->nfail > 3 ? "; the first:" : ":");
    for (int p = 0, shown = 0; p < sa->npoint && shown < 3; p++)
        if (!sa->runs[p].ok) {
            fprintf(stderr, "  run %d: %s\n", p, sa->runs[p].message);
            shown++;
        }
    return sa->nfail;
}

int hn_cli_sensitivity(int argc, char **argv)
{
    sens_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0)
        return rc;
    static hn_study s;
    hn_sensitivity sa;
    memset(&sa, 0, sizeof sa);
    double wall = 0;
    int npage = 0;
    hn_outset *set = NULL;
    char csv[PATH_MAX];
    char *command = hn_arg_command_line(argc, argv);
    if ((rc = open_study(&a, &s)) || (rc = plan_outputs(&a, &s, command, &set, csv, sizeof csv)) ||
        (rc = !run_study(&a, &s, &sa, &wall)))
        goto done;
    rc = 1;
    print_ranking(&a, &s, &sa, wall);
    hn_status st = a.out ? hn_sensitivity_write_csv(&sa, &s, csv, wall, a.threads) : HN_OK;
    if (st == HN_OK && a.report) /* it takes the set over: the PNGs, manifest, CSV, PDF */
        st = hn_sensitivity_pages_write(&sa, &s, a.report, a.png_dir, set, &npage);
    else if (st == HN_OK)
        st = hn_outset_commit(set);
    else
        hn_outset_abort(set);
    set = NULL;
    if (st != HN_OK) {
        fprintf(stderr, "headneck " CMD ": %s\n", hn_last_error());
        goto done;
    }
    if (a.out)
        printf("\nwrote %s\n", hn_out_name(a.out));
    if (a.report)
        printf("wrote %s (%d pages)%s%s\n", hn_out_name(a.report), npage,
               a.png_dir ? " and PNGs in " : "", a.png_dir ? a.png_dir : "");
    rc = report_failures(&sa) ? HN_EXIT_SOME_RUNS_FAILED : 0;
done:
    hn_outset_abort(set);
    free(command);
    hn_sensitivity_free(&sa);
    hn_study_close(&s);
    return rc;
}
