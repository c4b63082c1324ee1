/*
 * study.h - running the model with some of its file's numbers changed: the
 * machinery that calibration (calibrate.h) and sensitivity studies
 * (`headneck sensitivity`) share.
 *
 * A study names its parameters by model-file path (the loader's field
 * names, studies/modelfile.h) with bounds, and its targets: load cases with
 * their corridor sets and the case to run. A candidate is a vector x of
 * parameter values; evaluating it compiles the model with those values in
 * memory from the study's base model (hn_model_derive: no file is written),
 * with each number as hn_study_compose writes it in the candidate's file
 * (%.10g, a column's zeros kept), so the candidate is the model that file
 * would load to and every check of the loader applies to it; then it runs
 * the case under each target's load case and scores it against the
 * target's corridors.
 *
 * Parameters:
 *  - a number of the file: "stiffness.stop_torque_Nm", "head.cg_from_oc_mm[0]",
 *    "damping_functions[2].c0_Nms_per_rad" (0-based indices, as the loader's
 *    messages and hn_model_param name them); bounds in the field's unit;
 *  - a table column scaled as a whole: "stiffness.table_deg_Nm[][1]" (the
 *    torques); the bounds are the factor's, which must be > 0, so that the
 *    torque-angle curve stays strictly increasing through (0, 0) (docs/model.md §4)
 *    by construction. Single points of a table are refused: moving one can
 *    break the curve's monotonicity;
 *  - one direction of a column: "stiffness.levels[3].table_deg_Nm[-][1]" the
 *    rows whose angle (column 0) is negative (extension), "[+][1]" the
 *    positive ones (flexion); a factor > 0 on either side of M(0) = 0 keeps
 *    the curve strictly increasing.
 * Numbers tagged P (the paper's) or D (derived from them) are refused unless
 * the study allows paper values; E and C numbers may move. The damping
 * functions' times are P in the bundled models: only their levels move.
 *
 * Threads: the candidates' targets run as the samples of a sweep
 * (studies/sweep.h) over the one shared base model, each deriving its own
 * copy; results depend only on x, never on the thread count or on what ran
 * before.
 */
#ifndef HN_STUDY_H
#define HN_STUDY_H

#include "assess/score.h"
#include "studies/modelfile.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_STUDY_MAX_PARAMS 32
#define HN_STUDY_MAX_TARGETS 4
#define HN_STUDY_SOURCE_LEN 1024 /* a provenance source, as the model loader keeps it */
#define HN_STUDY_MAX_THREADS 64
#define HN_STUDY_MAX_COLUMN 64 /* values a column parameter moves */

typedef struct hn_study_param {
    char path[HN_NAME_LEN * 2]; /* as given, e.g. "stiffness.rom_extension_deg" */
    int column_factor;          /* 1: a table column times the value ("TABLE[][c]") */
    char rows;                  /* of that column: 0 every row, '-' those of negative
                                   angle ("TABLE[-][c]"), '+' of positive ("TABLE[+][c]") */
    double lo, hi;              /* bounds (the field's unit; a column: the factor) */
    double start;               /* the file's value (a column: 1) */
    char tag;                   /* the file's tag of it: 'E', 'C' (or 'P', 'D' if allowed) */
    char tag_source[HN_STUDY_SOURCE_LEN]; /* the rest of that comment (longer: refused) */
    int line;                             /* the line of its tag */
    int nsite;                            /* the file's numbers it sets ... */
    int site[HN_STUDY_MAX_COLUMN];
    double site_value[HN_STUDY_MAX_COLUMN]; /* ... and their values in the file */
} hn_study_param;

typedef struct hn_study_target {
    char name[HN_NAME_LEN]; /* the load case's name */
    hn_loadcase *lc;
    hn_input *input;
    hn_corridor_set cs;
    int case_number;    /* the model's case run under the load case */
    double T_ms;        /* the scores' window; 0: what the corridors cover */
    double duration_ms; /* simulated time; 0: the simulation's default (250 ms) */
} hn_study_target;

/* The outputs a study reports per target and candidate. */
typedef enum hn_study_output {
    HN_OUT_PEAK_HEAD_REL_T1 = 0, /* largest |head angle rel. T1| over the whole run, deg */
    HN_OUT_PEAK_HEAD_X,          /* largest |head x| (sled frame) over the whole run, mm */
    HN_OUT_NIC_MAX,              /* NIC_max, m^2/s^2 (GTR 7, its window: docs/model.md §10.1) */
    HN_OUT_NKM_MAX,              /* Nkm_max */
    HN_OUT_ISO_MEAN,             /* mean ISO/TS 18571 R over the target's corridor channels */
    HN_OUT_ISO_HEAD_REL_T1,      /* ISO R of head angle rel. T1 (NaN if no corridor) */
    HN_STUDY_NOUT
} hn_study_output;
const char *hn_study_output_name(int k);  /* "peak_head_rel_t1_deg", ... */
const char *hn_study_output_label(int k); /* "|peak head angle rel. T1| (°)", ... (markup) */

/* One candidate's results. */
typedef struct hn_study_run {
    int ok;            /* 0: the candidate's model did not load or run (message) */
    char message[400]; /* why not */
    double out[HN_STUDY_MAX_TARGETS][HN_STUDY_NOUT];
    /* 1: that output lies at the run's end (NIC: at its window's end), the
     * curve still rising there: the value is where the run stopped, no peak */
    unsigned char at_end[HN_STUDY_MAX_TARGETS][HN_STUDY_NOUT];
    /* per target and corridor (index in the target's set): ISO R, and the
     * model's peak |value| over the whole run (NaN: not scored) */
    double R[HN_STUDY_MAX_TARGETS][HN_CORRIDOR_MAX];
    double peak[HN_STUDY_MAX_TARGETS][HN_CORRIDOR_MAX];
    double S[HN_STUDY_MAX_TARGETS]; /* the paper's S (NaN without its four channels) */
    /* per target and joint: the share of the joint's passive elastic torque its
     * end stop carries at the head's peak extension (studies/joint_bounds.h,
     * docs/model.md §4.7) */
    double stop_share[HN_STUDY_MAX_TARGETS][HN_MAX_BODIES];
    int njoint;
    /* per target: the head's peak extension rel. T1 from neutral over the
     * joints' extension limits plus 2° each (the same file), a ratio */
    double extension_ratio[HN_STUDY_MAX_TARGETS];
    double wall_s; /* wall time of the evaluation */
} hn_study_run;

typedef struct hn_study {
    char model_path[PATH_MAX];
    hn_model *base; /* the model as its file gives it */
    int allow_paper_values;
    int nparam;
    hn_study_param param[HN_STUDY_MAX_PARAMS];
    int ntarget;
    hn_study_target target[HN_STUDY_MAX_TARGETS];
    hn_mfile mfile;     /* the file's index: the parameters' numbers, hn_study_compose */
    int nthread;        /* hn_study_evaluate_many runs this many runs at once */
    int target_threads; /* hn_study_evaluate runs the targets on this many threads (<= 1:
                           in order) */
    double rtol, atol;  /* every run's tolerances: HN_STUDY_DEFAULT_* after hn_study_open */
} hn_study;

/* A study's runs are integrated more tightly than a single run's default
 * (HN_SIM_DEFAULT_*): an optimiser or an elementary effect differences
 * nearby candidates, and the integrator's error must stay far below those
 * differences (at 1e-5 a weakly identified parameter, the stop torque of
 * the synthetic recovery test, came back 3 % off; at 1e-6 within 0.2 %). */
#define HN_STUDY_DEFAULT_RTOL 1e-6
#define HN_STUDY_DEFAULT_ATOL 1e-8

/* Load and index the model file (it must load); nthread 1 .. HN_STUDY_MAX_THREADS. */
hn_status hn_study_open(hn_study *s, const char *model_path, int nthread, int allow_paper_values);
void hn_study_close(hn_study *s);

/* Add a parameter "PATH=LO:HI". Errors name the path: no such field, not a
 * number, a single table point, a P/D tag without allow_paper_values, an
 * empty (LO = HI) or inverted (LO > HI) range, a factor range not > 0, the
 * file's value outside the range, the same field twice. */
hn_status hn_study_add_param(hn_study *s, const char *spec);
/* Add a target: the load case file, its corridors (NULL: the load case's)
 * and source (NULL: the load case's corridor_source, else the file's
 * first), the case to run, the window (0: the corridors'). The simulated
 * time is the default (250 ms) unless target[].duration_ms is set after. */
hn_status hn_study_add_target(hn_study *s, const char *loadcase_path, const char *corridors,
                              const char *source, int case_number, double T_ms);
/* 1 if target tg's load case, its input or its corridors are synthetic
 * (then every file and page that shows its runs says so). */
int hn_study_target_synthetic(const hn_study_target *tg);
/* The neck control target t's runs have: its load case's control, else the
 * model file's (the runs take no --control). */
hn_control_mode hn_study_target_control(const hn_study *s, int t);
/* 1 if a parameter is a number of the control block (control.*) and some
 * target runs under control none, where it never acts. */
int hn_study_control_idle(const hn_study *s);
/* Target t's simulated time (0: the default, 250 ms), which must cover its
 * scores' window (T_ms, else what its corridors cover): HN_ERR_ARG naming
 * both otherwise (--T-ms too if t_option: the command has it), rather
 * than scores quietly taken over a shorter window. */
hn_status hn_study_set_duration(hn_study *s, int t, double duration_ms, int t_option);
/* Check that the model loads (hn_model_derive) with each parameter at each
 * of its bounds (the others at the file's values); the error names the
 * parameter and bound. */
hn_status hn_study_check_bounds(hn_study *s);

/* The file's values of the parameters (x0[nparam]). */
void hn_study_start(const hn_study *s, double *x0);

/* The model file with the parameters at x into b (a calibrated model's
 * file): header (whole '#' lines) in place of the source's leading
 * comments; every line that governs a changed number gets comment_fn's
 * comment (NULL: "# C candidate value; was <tag> <source>"); the default
 * load case is written relative to out_path. Changes s->mfile's
 * replacements: not for several threads at once. */
hn_status hn_study_compose(hn_study *s, const double *x, const char *header,
                           hn_mfile_comment_fn comment_fn, void *user_data, const char *out_path,
                           hn_sbuf *b);

/* Candidate x's model (free it with hn_model_free): the base model with
 * x's numbers as hn_study_compose writes them, compiled in memory
 * (hn_model_derive) and checked as hn_model_load checks that file; its
 * errors name the study's model file. */
hn_status hn_study_derive(const hn_study *s, const double *x, hn_model **out);

/* Evaluate candidate x: run and score every target (on target_threads
 * threads). A candidate whose model does not load or run is not an error:
 * run->ok = 0 and run->message say why. HN_OK unless x holds a value that
 * is not finite or memory runs out. If res is not NULL it receives each
 * target's full case result. */
hn_status hn_study_evaluate(hn_study *s, const double *x, hn_study_run *run, hn_case_result *res);

/* Progress of hn_study_evaluate_many: called (under a lock) after each
 * finished candidate, with how many are done. */
typedef void (*hn_study_progress_fn)(int done, int total, const hn_study_run *run, void *user);

/* Evaluate n candidates x[i * nparam ...] on the study's nthread threads;
 * runs[i] holds candidate i's results whatever the thread count. */
hn_status hn_study_evaluate_many(hn_study *s, int n, const double *x, hn_study_run *runs,
                                 hn_study_progress_fn progress, void *user);

#ifdef __cplusplus
}
#endif

#endif /* HN_STUDY_H */
