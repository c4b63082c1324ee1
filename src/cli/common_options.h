/*
 * common_options.h - the options several commands share, each declared
 * here once (its name, kind, value placeholder, bounds and help line), as
 * git's OPT__QUIET and friends are: a command writes HN_OPT_CASE(&n) and
 * gets the same case option as every other command. Where an option comes as
 * one value in some commands and repeatable in others, both records use
 * the one name below. The run options (runopts.h) are built from these.
 */
#ifndef HN_CLI_COMMON_OPTIONS_H
#define HN_CLI_COMMON_OPTIONS_H

#include "options.h"

/* The simulation's default duration (hn_sim_create's), for the commands
 * that say it in their help or pass it on. */
#define HN_CLI_DURATION_MS 250.0

/* Names two records share, and that messages quote. */
#define HN_OPT_NAME_CASE "--case"
#define HN_OPT_NAME_LOADCASE "--loadcase"
#define HN_OPT_NAME_CORRIDORS "--corridors"
#define HN_OPT_NAME_DURATION_MS "--duration-ms"
#define HN_OPT_NAME_DT_MS "--dt-ms"
#define HN_OPT_NAME_CFC "--cfc"

/* The head restraint of prescribed-T1 runs (docs/model.md §18): a seat
 * file's head_restraint block and the placement on the model's head at
 * t = 0; without any of the three, no restraint (the paper's model). */
#define HN_OPT_SEAT(p)                                                                             \
    HN_OPT_STRING("--seat", p, "SEAT.yaml",                                                        \
                  "a seat file: its head_restraint block puts a head restraint behind the head "   \
                  "(docs/formats.md; the file's other blocks are not read here)",                  \
                  .default_text = "no head restraint")
#define HN_OPT_BACKSET_MM(p)                                                                       \
    HN_OPT_BACKSET_MM_SAYING(p, "; without --seat, the head_restraint block's defaults")
/* The same for a command whose --seat is required: no word of its absence. */
#define HN_OPT_BACKSET_MM_SAYING(p, more)                                                          \
    HN_OPT_DOUBLE_IN("--backset-mm", p, "MM", -50, 300,                                            \
                     "head-restraint backset, on the model's head at t = 0 (docs/model.md "        \
                     "§18.2; not an HRMD backset)" more,                                           \
                     .default_text = "the seat file's")
#define HN_OPT_HR_HEIGHT_MM(p)                                                                     \
    HN_OPT_DOUBLE_IN("--hr-height-mm", p, "MM", -200, 200,                                         \
                     "the head restraint's top above the head's top at t = 0 (< 0 below it)",      \
                     .default_text = "the seat file's")

/* MODEL.yaml, the argument of most commands */
#define HN_OPT_MODEL(p) HN_OPT_OPERAND(p, "MODEL.yaml", "the model file", .flags = HN_OPT_REQUIRED)

/* the case to run: one, or repeatable */
#define HN_OPT_CASE(p, ...)                                                                        \
    HN_OPT_INT(HN_OPT_NAME_CASE, p, "N", -INFINITY, INFINITY,                                      \
               "the model's case to run, by its number", __VA_ARGS__)
#define HN_OPT_CASES(list, cnt, max, ...)                                                          \
    HN_OPT_INTS(HN_OPT_NAME_CASE, list, cnt, max, "N", -INFINITY, INFINITY,                        \
                "a case of the model to run, by its number", __VA_ARGS__)

/* --loadcase FILE: one, or repeatable (with what it is for) */
#define HN_OPT_LOADCASE(p, ...)                                                                    \
    HN_OPT_STRING(HN_OPT_NAME_LOADCASE, p, "FILE",                                                 \
                  "load case (input, initial velocity, rails, posture, damping)",                  \
                  .default_text = "the model's default_loadcase", __VA_ARGS__)
#define HN_OPT_LOADCASES(list, cnt, max, h, ...)                                                   \
    HN_OPT_STRINGS(HN_OPT_NAME_LOADCASE, list, cnt, max, "FILE", h, __VA_ARGS__)
#define HN_OPT_INPUT(p)                                                                            \
    HN_OPT_STRING("--input", p, "FILE", "T1 input CSV, overriding the load case's")

/* a time span and a step, ms; the help says of what */
#define HN_OPT_DURATION_MS(p, h, ...)                                                              \
    HN_OPT_POSITIVE(HN_OPT_NAME_DURATION_MS, p, "MS", h, __VA_ARGS__)
/* a run's simulated time: within what hn_sim_set_duration takes */
#define HN_OPT_RUN_DURATION_MS(p, h, ...)                                                          \
    HN_OPT_DOUBLE_IN(HN_OPT_NAME_DURATION_MS, p, "MS", 0, 1e3 * HN_SIM_MAX_DURATION_S, h,          \
                     .lo_open = 1, __VA_ARGS__)
#define HN_OPT_DT_MS(p, h, ...) HN_OPT_POSITIVE(HN_OPT_NAME_DT_MS, p, "MS", h, __VA_ARGS__)

/* the integrator and the equations (hn_integrator, hn_dynamics) */
#define HN_OPT_INTEGRATOR(p)                                                                       \
    HN_OPT_CHOICE("--integrator", p, "NAME", ((const char *const[]){"cvode", "rkm", NULL}),        \
                  ((const int[]){HN_INTEGRATOR_CVODE, HN_INTEGRATOR_RKM}),                         \
                  "cvode (SUNDIALS CVODE, BDF) or rkm (Simbody RungeKuttaMerson)")
#define HN_OPT_DYNAMICS(p, g)                                                                      \
    HN_OPT_CHOICE("--dynamics", p, "NAME", ((const char *const[]){"chain", "simbody", NULL}),      \
                  ((const int[]){HN_DYNAMICS_CHAIN, HN_DYNAMICS_SIMBODY}),                         \
                  "chain (the planar recursion; CVODE only) or simbody (Simbody's system every "   \
                  "right-hand side; slower, the same equations; rkm always)",                      \
                  .given = (g))
/* the active neck (docs/model.md §17; hn_control_mode); not given: the
 * load case's control, else the model file's, else none */
#define HN_OPT_CONTROL(p)                                                                          \
    HN_OPT_CHOICE("--control", p, "MODE",                                                          \
                  ((const char *const[]){"none", "posture", "posture+reflex", NULL}),              \
                  ((const int[]){HN_CONTROL_NONE, HN_CONTROL_POSTURE, HN_CONTROL_POSTURE_REFLEX}), \
                  "the active neck: none (the paper's passive neck), posture (postural control "   \
                  "holding the initial posture) or posture+reflex (and the reflex from T1's "      \
                  "acceleration onset); docs/model.md §17",                                        \
                  .default_text = "the load case's control, else the model file's, else none")
/* the load-time check of the planar chain against Simbody's system
 * (docs/model.md §13.5; model/chain_check.h) */
#define HN_OPT_CHECK_SIMBODY(p)                                                                    \
    HN_OPT_FLAG("--check-simbody", p,                                                              \
                "check the planar chain against Simbody's system at all 16 check states when "     \
                "a model is loaded, not the quick 2 (docs/model.md §13.5)",                        \
                .default_text = "the quick check")
#define HN_OPT_RTOL(p, g)                                                                          \
    HN_OPT_DOUBLE_IN("--rtol", p, "R", HN_SIM_MIN_RTOL, HN_SIM_MAX_RTOL,                           \
                     "the integrator's relative tolerance", .given = (g))
#define HN_OPT_ATOL(p, g)                                                                          \
    HN_OPT_DOUBLE_IN("--atol", p, "A", 0, HN_SIM_MAX_ATOL, "the integrator's absolute tolerance",  \
                     .lo_open = 1, .given = (g))

/* the injury criteria's options (docs/model.md §10.3, §10.5; runopts.c reads them) */
#define HN_OPT_NKM_INTERCEPTS(p)                                                                   \
    HN_OPT_CALLBACK("--nkm-intercepts", (p), hn_run_parse_nkm, "male|model|F,Mflex,Mext",          \
                    "male, model, or three numbers > 0",                                           \
                    "Nkm's intercepts: Schmitt et al.'s 50th-percentile male (845 N, 88.1, "       \
                    "47.5 N·m), the model file's, or shear N, flexion and extension N·m",          \
                    .default_text = "model")
#define HN_OPT_LOAD_CELL(p)                                                                        \
    HN_OPT_CALLBACK("--load-cell-offset-mm", (p), hn_run_parse_load_cell, "[X,]Z",                 \
                    "Z or X,Z in mm, each within 200",                                             \
                    "record the upper-neck load-cell channels, the load cell's centre X forward "  \
                    "and Z up from OC in the head frame (Euro NCAP's BioRID: 17.78)",              \
                    .default_text = "the model file's load cell, else none")

/* --threads N, at most max; --quiet */
#define HN_OPT_THREADS(p, max, ...)                                                                \
    HN_OPT_INT("--threads", p, "N", 1, max,                                                        \
               "threads to run on; the results do not depend on them", __VA_ARGS__)
#define HN_OPT_QUIET(p) HN_OPT_FLAG("--quiet", p, "no progress or summary lines on stderr")

/* --out: what it names differs (file, folder, report), the help says it */
#define HN_OPT_OUT(p, arg, h, ...) HN_OPT_STRING("--out", p, arg, h, __VA_ARGS__)
/* The help of a single-file output: what it is, then how "-" is read. */
#define HN_OPT_OUT_FILE_HELP(what) what " ('-': standard output)"
#define HN_OPT_FORMAT(p)                                                                           \
    HN_OPT_CHOICE("--format", p, "csv|iso-mme", ((const char *const[]){"csv", "iso-mme", NULL}),   \
                  NULL,                                                                            \
                  "csv: the CSV only; iso-mme: also, beside it, the ISO-MME test of the "          \
                  "channels `headneck export-mme` writes, from the CSV")
#define HN_OPT_JSON(p, h) HN_OPT_STRING("--json", p, "FILE.json", h)
#define HN_OPT_PNG_DIR(p, h) HN_OPT_STRING("--png-dir", p, "DIR", h)
#define HN_OPT_DPI(p)                                                                              \
    HN_OPT_DOUBLE_IN("--dpi", p, "N", 10, 1200,                                                    \
                     "PNG resolution (150: A4 landscape at 1754 x 1240 px)")
#define HN_OPT_DATE(p)                                                                             \
    HN_OPT_STRING("--date", p, "TEXT", "the title page's date", .default_text = "now, UTC")

/* corridors and scoring */
#define HN_OPT_CORRIDORS(p, h, ...) HN_OPT_STRING(HN_OPT_NAME_CORRIDORS, p, "FILE", h, __VA_ARGS__)
#define HN_OPT_CORRIDORS_LIST(list, cnt, max, h)                                                   \
    HN_OPT_STRINGS(HN_OPT_NAME_CORRIDORS, list, cnt, max, "FILE", h)
#define HN_OPT_SOURCE(p, ...)                                                                      \
    HN_OPT_STRING("--source", p, "NAME", "which source of an outline (polygon) corridor file",     \
                  __VA_ARGS__)
#define HN_OPT_T_MS(p) HN_OPT_T_MS_DEFAULT(p, "what the corridors cover")
#define HN_OPT_T_MS_DEFAULT(p, d)                                                                  \
    HN_OPT_CALLBACK("--T-ms", p, hn_opt_whole_ms, "T", "a whole number of ms from 1 to 1e6",       \
                    "the scores' evaluation interval [0, T], whole ms (the 1 ms rows)",            \
                    .default_text = (d))

/* the studies' parameters, seeds and names */
#define HN_OPT_PARAMS(list, cnt, max)                                                              \
    HN_OPT_STRINGS("--param", list, cnt, max, "PATH=LO:HI",                                        \
                   "a number of the model file and its range (see above)",                         \
                   .flags = HN_OPT_REQUIRED)
#define HN_OPT_ALLOW_PAPER(p)                                                                      \
    HN_OPT_FLAG("--allow-paper-values", p, "let P (paper) and D (derived) numbers move too")
#define HN_OPT_SEED(p, max) HN_OPT_ULONG("--seed", p, "N", 0, max, "the seed of the random stream")
#define HN_OPT_MODEL_NAME(p, h, ...)                                                               \
    HN_OPT_CALLBACK("--name", HN_OPT_PTR(const char *, p), hn_opt_nonempty, "NAME",                \
                    "a non-empty name", h, __VA_ARGS__)
/* SAE J211 CFC filter classes (numerics/signal.h) */
#define HN_OPT_CFC(p, h, ...)                                                                      \
    HN_OPT_CHOICE(HN_OPT_NAME_CFC, p, "CLASS",                                                     \
                  ((const char *const[]){"60", "180", "600", "1000", NULL}),                       \
                  ((const int[]){60, 180, 600, 1000}), h, __VA_ARGS__)
#define HN_OPT_CFC_OR_NONE(p, h, ...)                                                              \
    HN_OPT_CHOICE(HN_OPT_NAME_CFC, p, "CLASS",                                                     \
                  ((const char *const[]){"60", "180", "600", "1000", "0", NULL}),                  \
                  ((const int[]){60, 180, 600, 1000, 0}), h, __VA_ARGS__)

#endif
