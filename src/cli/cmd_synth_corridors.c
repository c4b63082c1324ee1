/* cmd_synth_corridors.c - `headneck synth-corridors`: SYNTHETIC mean ± SD
 * corridors from a virtual population of the model (docs/model.md §12). The
 * sampling, the runs and the statistics live in src/population.c. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "studies/population.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static void about(FILE *fp)
{
    fprintf(fp,
            "Draws N virtual subjects around the model's cases, runs each on the load case,\n"
            "and writes the mean and SD per output time of the head, T1 and joint-angle\n"
            "channels as form (b) corridors (time_ms,<channel>_mean,<channel>_sd,...).\n"
            "The result is SYNTHETIC: the spread of the model, not volunteer data.\n"
            "\n"
            "Sampling (per subject, one splitmix64 stream from --seed): base case uniform over\n"
            "the model's cases (damping function, initial flexion); stiffness scale uniform\n"
            "in [0.55, 0.75]; damping factor uniform in [0.8, 1.2]. SD = sample SD, floored at\n"
            "0.5 mm / 0.5 deg. Corridors need at least %d subjects (docs/model.md §12).\n",
            HN_POPULATION_MIN_SUBJECTS);
}

static const hn_opt_command USAGE = {
    .about_fn = about,
    .example = "example: headneck synth-corridors models/female35.yaml --out corridors.csv\n",
};

typedef struct progress {
    int tty;
    int quiet;
} progress;

static void show_progress(int done, int total, const hn_subject *s, double wall_s, void *user)
{
    progress *p = user;
    if (p->quiet)
        return;
    fprintf(stderr,
            p->tty ? "\r  subject %d/%d done (case %d, s %.3f, f %.3f, %.2f s wall)   "
                   : "  subject %d/%d done (case %d, s %.3f, f %.3f, %.2f s wall)\n",
            done, total, s->case_number, s->stiffness_scale, s->damping_factor, wall_s);
    if (p->tty && done == total)
        fputc('\n', stderr);
}

/* What the command line asks for. */
typedef struct synth_args {
    const char *model_path, *out;
    int nsubject;  /* --subjects (60) */
    int allow_few; /* --allow-few-subjects */
    int quiet;
    unsigned long seed;        /* --seed (1) */
    double duration_ms, dt_ms; /* 250, 1 */
    hn_population_options pop; /* --threads (2) and --loadcase */
} synth_args;

/* The option values within their ranges (docs/model.md §12 for the subjects).
 * Returns -1 to go on, else 2 (message printed). */
static int check_args(const synth_args *args)
{
    int n = args->nsubject, lo = args->allow_few ? 2 : HN_POPULATION_MIN_SUBJECTS;
    if (n < lo || n > HN_POPULATION_MAX_SUBJECTS) {
        fprintf(stderr,
                "headneck synth-corridors: --subjects %d: expected %d to %d (corridors need at "
                "least %d virtual subjects, docs/model.md §12; a mean and SD at least 2)%s\n",
                n, lo, HN_POPULATION_MAX_SUBJECTS, HN_POPULATION_MIN_SUBJECTS,
                n >= 2 && n < lo ? "; --allow-few-subjects accepts fewer, for tests" : "");
        return 2;
    }
    if (args->dt_ms > args->duration_ms) {
        fprintf(stderr, "headneck synth-corridors: need " HN_OPT_NAME_DT_MS
                        " <= " HN_OPT_NAME_DURATION_MS "\n");
        return 2;
    }
    return -1;
}

/* Parse argv into args and check it. Returns -1 to go on, else the exit
 * code: 0 after --help, 2 on bad usage (message printed). */
static int parse_args(int argc, char **argv, synth_args *args)
{
    memset(args, 0, sizeof *args);
    args->nsubject = 60;
    args->seed = 1;
    args->duration_ms = HN_CLI_DURATION_MS;
    args->dt_ms = 1.0;
    hn_population_options_default(&args->pop);
    args->pop.threads = 2;
    const hn_option opts[] = {
        HN_OPT_MODEL(&args->model_path),
        HN_OPT_OUT(&args->out, "FILE.csv", HN_OPT_OUT_FILE_HELP("the corridors file"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_INT("--subjects", &args->nsubject, "N", -INFINITY, INFINITY,
                   "virtual subjects (see above)"),
        HN_OPT_FLAG("--allow-few-subjects", &args->allow_few,
                    "accept fewer subjects than corridors need (tests and quick looks only)"),
        HN_OPT_SEED(&args->seed, INFINITY),
        HN_OPT_THREADS(&args->pop.threads, 256),
        HN_OPT_LOADCASE(&args->pop.loadcase_path),
        HN_OPT_RUN_DURATION_MS(&args->duration_ms, "simulated time per subject"),
        HN_OPT_DT_MS(&args->dt_ms, "output interval"),
        HN_OPT_QUIET(&args->quiet),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    return rc >= 0 ? rc : check_args(args);
}

/* Everything the runs need, made before the first. */
typedef struct synth_plan {
    hn_population_options o; /* the options' run settings, with progress */
    progress pr;
    hn_model *model;
    hn_subject *subj;   /* the drawn subjects */
    char *made_by;      /* the command line, for the file's header */
    hn_population *pop; /* the runs' results */
    int refused;        /* the exit code of a refused --out (args.h), else 0 */
} synth_plan;

/* Fail on an unusable --out before minutes of simulation: one that is an
 * input, a folder, or in a folder that cannot be written (args.h). */
static int check_out(synth_plan *p, const synth_args *args, const hn_model *m)
{
    const char *lc =
        args->pop.loadcase_path ? args->pop.loadcase_path : hn_model_default_loadcase(m);
    /* and the input the load case names, which the runs read (it was written
     * over; the load case's corridors are not read: the bundled ones are
     * regenerated in place, docs/studies.md) */
    hn_loadcase *l = NULL;
    if (lc && hn_loadcase_load(lc, &l) != HN_OK)
        hn_error_clear(); /* the run says why it does not load */
    hn_arg_file in[] = {{"the model", args->model_path, 0},
                        {"the load case", lc, 0},
                        {"the load case's input", l ? hn_loadcase_input_path(l) : NULL, 0}};
    hn_arg_file out[] = {{"--out", args->out, 0}};
    p->refused = hn_arg_check_files("synth-corridors", out, 1, in, 3);
    hn_loadcase_free(l);
    return p->refused == 0;
}

/* The run settings, the model, the subjects drawn from the seed, and a
 * writable --out. Returns 1 if ready (0: message printed). */
static int plan(synth_plan *p, const synth_args *args, int argc, char **argv)
{
    p->o = args->pop;
    p->o.duration_s = args->duration_ms * 1e-3;
    p->o.dt_s = args->dt_ms * 1e-3;
    p->pr = (progress){isatty(2), args->quiet};
    p->o.progress = show_progress;
    p->o.user = &p->pr;
    p->subj = calloc((size_t)args->nsubject, sizeof *p->subj);
    p->made_by = hn_arg_command_line(argc, argv);
    if (!p->subj || !p->made_by) {
        fprintf(stderr, "headneck synth-corridors: out of memory\n");
        return 0;
    }
    if (hn_model_load(args->model_path, &p->model) != HN_OK ||
        hn_population_sample(p->model, (uint64_t)args->seed, args->nsubject, p->subj) != HN_OK) {
        fprintf(stderr, "headneck synth-corridors: %s\n", hn_last_error());
        return 0;
    }
    return check_out(p, args, p->model);
}

/* Run the subjects and write the corridors. Returns 1 if all went well. */
static int run(synth_plan *p, const synth_args *args)
{
    if (!args->quiet)
        fprintf(stderr, "  %d virtual subjects of %s, seed %llu, %d thread(s)\n", args->nsubject,
                hn_model_name(p->model), (unsigned long long)args->seed, p->o.threads);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (hn_population_run(p->model, p->subj, args->nsubject, &p->o, &p->pop) != HN_OK) {
        fprintf(stderr, "headneck synth-corridors: %s\n", hn_last_error());
        return 0;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (hn_population_write_corridors(p->pop, p->model, (uint64_t)args->seed, p->made_by,
                                      args->out) != HN_OK) {
        fprintf(stderr, "headneck synth-corridors: %s\n", hn_last_error());
        return 0;
    }
    if (!args->quiet)
        fprintf(stderr, "  wrote %s (%zu rows, %d channels, mean and sd) in %.2f s wall\n",
                hn_out_name(args->out), p->pop->nrow, p->pop->nchannel,
                (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec));
    return 1;
}

int hn_cli_synth_corridors(int argc, char **argv)
{
    synth_args args;
    int rc = parse_args(argc, argv, &args);
    if (rc >= 0)
        return rc;
    synth_plan p;
    memset(&p, 0, sizeof p);
    rc = plan(&p, &args, argc, argv) && run(&p, &args) ? 0 : p.refused ? p.refused : 1;
    hn_population_free(p.pop);
    hn_model_free(p.model);
    free(p.subj);
    free(p.made_by);
    return rc;
}
