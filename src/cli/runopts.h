/* runopts.h - the options every command that runs the model shares
 * (simulate, validate, report, sweep, compare, cosim), and running one
 * case with them. */
#ifndef HN_CLI_RUNOPTS_H
#define HN_CLI_RUNOPTS_H

#include "headneck.h"
#include "args.h"
#include "io/csv.h"
#include "common_options.h"
#include "model/injury.h"
#include "model/restraint.h"
#include "studies/study.h"
#include "studies/sweep.h"

#include <stdio.h>

/* --nkm-intercepts and --load-cell-offset-mm as read (docs/model.md §10.3, §10.5). */
typedef struct hn_run_nkm {
    int set;              /* 1: male or explicit values replace the model's */
    hn_nkm_intercepts ic; /* those values */
} hn_run_nkm;
typedef struct hn_run_load_cell {
    int set;
    double m[2]; /* x forward, z up from OC in the head frame, m */
} hn_run_load_cell;

typedef struct hn_run_options {
    const char *loadcase_path;  /* NULL: the model's default load case */
    const char *input_path;     /* NULL: the load case's input */
    double duration_ms;         /* 250 */
    double dt_ms;               /* 1 */
    int integrator;             /* an hn_integrator: CVODE */
    int dynamics;               /* an hn_dynamics: the chain */
    int dynamics_given;         /* --dynamics was given */
    int control;                /* an hn_control_mode: HN_CONTROL_DEFAULT (the files') */
    double rtol, atol;          /* HN_SIM_DEFAULT_RTOL, HN_SIM_DEFAULT_ATOL (headneck.h) */
    int tolerances_given;       /* --rtol or --atol was given */
    double stiffness_scale;     /* > 0: replaces the case's s (docs/model.md §4); 0: the case's */
    int quiet;                  /* no progress output */
    int check_simbody;          /* --check-simbody: the full check of the chain at loading */
    hn_run_nkm nkm;             /* --nkm-intercepts; unset: the model file's */
    hn_run_load_cell load_cell; /* --load-cell-offset-mm; unset: the model file's, or none */
    /* the head restraint (simulate, validate): --seat, --backset-mm,
     * --hr-height-mm (NaN: the seat file's); none of them: no restraint */
    const char *seat_path;
    double backset_mm, hr_height_mm;
} hn_run_options;

/* The options' readers (options.h callbacks). */
int hn_run_parse_nkm(const char *value, void *dst, char *why, size_t len);
int hn_run_parse_load_cell(const char *value, void *dst, char *why, size_t len);

/* The run options' records for a command's table (options.h), filling *o:
 * all of them, or those but the load case and input (a command that takes
 * several load cases declares its own), or those the plugin takes (cosim:
 * no integrator, dynamics or Simbody check to choose). */
#define HN_OPT_RUN(o)                                                                              \
    HN_OPT_GROUP("run options"), HN_OPT_LOADCASE(&(o)->loadcase_path),                             \
        HN_OPT_INPUT(&(o)->input_path), HN_OPT_RUN_NUMERICS(o)
#define HN_OPT_RUN_NUMERICS(o)                                                                     \
    HN_OPT_RUN_TIMES(o), HN_OPT_INTEGRATOR(&(o)->integrator),                                      \
        HN_OPT_DYNAMICS(&(o)->dynamics, &(o)->dynamics_given), HN_OPT_RUN_MODEL(o),                \
        HN_OPT_CHECK_SIMBODY(&(o)->check_simbody), HN_OPT_QUIET(&(o)->quiet)
#define HN_OPT_RUN_PLUGIN(o)                                                                       \
    HN_OPT_GROUP("run options"), HN_OPT_LOADCASE(&(o)->loadcase_path),                             \
        HN_OPT_INPUT(&(o)->input_path), HN_OPT_RUN_TIMES(o), HN_OPT_RUN_MODEL(o),                  \
        HN_OPT_QUIET(&(o)->quiet)
#define HN_OPT_RUN_TIMES(o)                                                                        \
    HN_OPT_RUN_DURATION_MS(&(o)->duration_ms, "simulated time, a whole number of --dt-ms"),        \
        HN_OPT_DT_MS(&(o)->dt_ms, "output interval")
#define HN_OPT_RUN_MODEL(o)                                                                        \
    HN_OPT_RUN_SOLVE(o), HN_OPT_NKM_INTERCEPTS(&(o)->nkm), HN_OPT_LOAD_CELL(&(o)->load_cell)
#define HN_OPT_RUN_SOLVE(o)                                                                        \
    HN_OPT_CONTROL(&(o)->control), HN_OPT_RTOL(&(o)->rtol, &(o)->tolerances_given),                \
        HN_OPT_ATOL(&(o)->atol, &(o)->tolerances_given)
/* The run options of a command that records no channels (sweep: its
 * results are peaks, Nkm's among them; joint-bounds: joint angles): no
 * --load-cell-offset-mm, whose channels it would not record, and the
 * command adds --nkm-intercepts where it reports Nkm. Both were taken and
 * changed nothing. */
#define HN_OPT_RUN_UNRECORDED(o)                                                                   \
    HN_OPT_GROUP("run options"), HN_OPT_LOADCASE(&(o)->loadcase_path),                             \
        HN_OPT_INPUT(&(o)->input_path), HN_OPT_RUN_TIMES(o), HN_OPT_INTEGRATOR(&(o)->integrator),  \
        HN_OPT_DYNAMICS(&(o)->dynamics, &(o)->dynamics_given), HN_OPT_RUN_SOLVE(o),                \
        HN_OPT_CHECK_SIMBODY(&(o)->check_simbody), HN_OPT_QUIET(&(o)->quiet)

/* The head restraint's options (simulate, validate). */
#define HN_OPT_RESTRAINT(o)                                                                        \
    HN_OPT_GROUP("head restraint"), HN_OPT_SEAT(&(o)->seat_path),                                  \
        HN_OPT_BACKSET_MM(&(o)->backset_mm), HN_OPT_HR_HEIGHT_MM(&(o)->hr_height_mm)

/* The defaults above. */
void hn_run_options_default(hn_run_options *o);

/* --check-simbody: every later model load of the process checks the chain
 * fully (model/chain_check.h); call before loading. */
void hn_run_options_apply_check(const hn_run_options *o);

/* Before anything is loaded: --duration-ms and --dt-ms agree and are within
 * the run's caps (hn_sim_check_output). 0, or 2 (bad usage) with a message. */
int hn_run_options_check(const char *cmd, const hn_run_options *o);
/* The scoring commands' run options (validate, report): --dt-ms 1 (the
 * metrics' grid, docs/model.md §9), and hn_run_options_check. 0, or 2. */
int hn_run_options_check_scored(const char *cmd, const hn_run_options *o);
/* Cases of a repeatable --case option given twice: 0, or 2 naming the first. */
int hn_run_check_cases_distinct(const char *cmd, const int *cases, int n);
/* After the model is loaded, before any run: the case option opt (--case,
 * --passive-case, ...) names one of its cases. 0, or 2 with a message listing them. */
int hn_run_check_case(const char *cmd, const char *opt, const hn_model *model, int case_number);
/* --control MODE (posture or posture+reflex) needs the model file's control
 * block (docs/model.md §17): 0, or 2 (bad usage) with the message printed,
 * before any run rather than at the first. */
int hn_run_check_control(const char *cmd, const hn_model *model, hn_control_mode mode);
/* A simulation CSV read back: 1 (message printed) if a column is a known
 * channel in other units ('head_x_cm': docs/formats.md, "Rules every file
 * follows"), which would be left out as if unknown; else 0. */
int hn_run_check_columns(const char *cmd, const hn_table *t);

/* Everything a run needs, loaded once (the model is shared by the cases). */
typedef struct hn_run_context {
    hn_model *model; /* owned, or borrowed (hn_run_context_borrow) */
    int borrowed;
    hn_loadcase *loadcase;       /* --loadcase, else the model's default (NULL if none) */
    hn_input *input;             /* --input, else the load case's */
    int has_restraint;           /* --seat, --backset-mm or --hr-height-mm given */
    hn_head_restraint restraint; /* the seat file's head_restraint block, or its defaults */
} hn_run_context;

/* Load the model, the load case (the option's or the model's default) and
 * the input (the option's or the load case's) once; prints errors. */
int hn_run_context_open(hn_run_context *ctx, const char *cmd, const char *model_path,
                        const hn_run_options *o);
/* The same with a model already loaded (not freed by close): for a second
 * set of runs under another load case. */
int hn_run_context_borrow(hn_run_context *ctx, const char *cmd, const hn_model *model,
                          const hn_run_options *o);
void hn_run_context_close(hn_run_context *ctx);

/* The files a context read or names, as inputs for hn_arg_check_files:
 * the model, the load case, the load case's input and corridors, and the
 * input run (--input or the load case's), the seat file. Into in (HN_RUN_MAX_FILES
 * entries); returns how many. */
#define HN_RUN_MAX_FILES 6
int hn_run_context_files(const hn_run_context *ctx, hn_arg_file *in);
/* The same for a study's targets (studies/study.h: each load case, its
 * input and corridors) after the model file: at most max entries. */
int hn_run_study_files(const hn_study *s, const char *model_path, hn_arg_file *in, int max);
/* A study's runs (studies/study.h) keep a row every 1 ms, the simulation's
 * default: --duration-ms must be a whole number of them (hn_sim_check_output).
 * Returns 0, or 2 with the message printed. */
int hn_run_check_study_duration(const char *cmd, double duration_ms);

/* How runs under o in ctx integrate, as their CSV headers say it. */
typedef struct hn_run_how {
    const char *control;    /* "none", "posture", "posture+reflex": --control, else the
                               load case's, else the model file's */
    const char *integrator; /* "cvode" or "rkm" */
    const char *dynamics;   /* "chain" or "simbody" (rkm runs Simbody's system always) */
} hn_run_how;
void hn_run_how_of(const hn_run_options *o, const hn_run_context *ctx, hn_run_how *h);
/* After a case ran (hn_run_case, unless --quiet): its notes on stderr,
 * each "headneck CMD: note: case N: ..." (run_notes.c). */
void hn_run_case_notes(const char *cmd, int case_number, const hn_run_options *o, hn_sim *sim);
/* What validate's scores.json says the cases ran on (hn_json_run's
 * loadcase .. height_from): the load case and input files, the duration
 * and output interval, the head restraint and its placement with whose
 * each number is. The strings point into ctx and static text. */
struct hn_json_run;
void hn_run_json_files(const hn_run_options *o, const hn_run_context *ctx, struct hn_json_run *run);
/* The same as one line: "control none · cvode rtol 1e-05 atol 1e-06 ·
 * dynamics chain"; buf. */
const char *hn_run_how_text(const hn_run_options *o, const hn_run_context *ctx, char *buf,
                            size_t len);

/* A summary's peak of a head angle (deg) at t_ms of a record ending at
 * end_ms: hn_peak_when_text's "80.04 deg at 175 ms" or, at the record's end,
 * "≥ 80.04 deg (still rising at 250 ms)" (≤ … falling below zero; a value
 * that rounds to zero reads 0.00, never -0.00). */
const char *hn_run_peak_text(double deg, double t_ms, double end_ms, char *out, size_t len);

/* Run one case with progress on stderr and a one-line summary; returns the
 * finished simulation or NULL (message printed). */
hn_sim *hn_run_case(const hn_run_context *ctx, int case_number, const hn_run_options *o,
                    const char *cmd);

/* How many of a study's runs failed and the first reasons, on stderr (even
 * with --quiet: the exit status alone does not say which); returns the count. */
long hn_run_report_failures(const char *cmd, const hn_sweep_failures *f, long runs,
                            const char *out);

/* Sweep options (studies/sweep.h, defaults first) for runs of case
 * case_number with the run options o over ctx's load case and input. */
void hn_run_sweep_options(const hn_run_context *ctx, int case_number, const hn_run_options *o,
                          hn_sweep_options *so);

#endif
