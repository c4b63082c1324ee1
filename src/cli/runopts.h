/* runopts.h - the options every command that runs the model shares
 * (simulate, validate, report), and running one case with them. */
#ifndef HN_CLI_RUNOPTS_H
#define HN_CLI_RUNOPTS_H

#include "headneck.h"

#include <stdio.h>

typedef struct hn_run_options {
    const char *loadcase_path; /* NULL: the model's default load case */
    const char *input_path;    /* NULL: the load case's input */
    double duration_ms;        /* 250 */
    double dt_ms;              /* 1 */
    hn_integrator integrator;  /* CVODE */
    hn_dynamics dynamics;      /* the chain */
    double rtol, atol;         /* HN_SIM_DEFAULT_RTOL, HN_SIM_DEFAULT_ATOL (headneck.h) */
    int tolerances_given;      /* --rtol or --atol was given */
    double stiffness_scale;    /* > 0: replaces the case's s (SPEC §4); 0: the case's */
    int quiet;                 /* no progress output */
} hn_run_options;

#define HN_RUN_OPTIONS_HELP                                                                        \
    "  --loadcase FILE        load case (input, initial velocity, rails, posture, damping);\n"     \
    "                         default: the model's default_loadcase\n"                             \
    "  --input FILE           T1 input CSV, overriding the load case's\n"                          \
    "  --duration-ms MS       simulated time (default 250)\n"                                      \
    "  --dt-ms MS             output interval (default 1)\n"                                       \
    "  --integrator NAME      cvode (BDF, default) or rkm (Simbody RungeKuttaMerson)\n"            \
    "  --dynamics NAME        chain (the planar recursion, default) or simbody (Simbody's\n"       \
    "                         system every right-hand side; ~5x slower, same equations)\n"         \
    "  --rtol R, --atol A     integrator tolerances (default 1e-5, 1e-6)\n"                        \
    "  --quiet                no progress output\n"

void hn_run_options_default(hn_run_options *o);
/* If argv[*i] is one of the shared options, parse it (advancing *i) and
 * return 1; return 0 if it is not one; -1 on a bad value (message printed). */
int hn_run_options_parse(hn_run_options *o, const char *cmd, int argc, char **argv, int *i);
/* The shared head of a run command's argument loop: the run options, and
 * --help / -h (usage(stdout) printed). Returns 1 if argv[*i] was handled,
 * 0 if it is the command's own, HN_ARGS_HELP after --help (exit 0) and
 * HN_ARGS_BAD on a bad value (message printed; exit 2). */
#define HN_ARGS_HELP (-2)
#define HN_ARGS_BAD (-1)
int hn_run_args(hn_run_options *o, const char *cmd, int argc, char **argv, int *i,
                void (*usage)(FILE *fp));

/* Everything a run needs, loaded once (the model is shared by the cases). */
typedef struct hn_run_context {
    hn_model *model; /* owned, or borrowed (hn_run_context_borrow) */
    int borrowed;
    hn_loadcase *loadcase; /* --loadcase, else the model's default (NULL if none) */
    hn_input *input;       /* --input, else the load case's */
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

/* Run one case with progress on stderr and a one-line summary; returns the
 * finished simulation or NULL (message printed). */
hn_sim *hn_run_case(const hn_run_context *ctx, int case_number, const hn_run_options *o,
                    const char *cmd);

#endif
