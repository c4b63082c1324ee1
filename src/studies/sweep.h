/*
 * sweep.h - many runs of one model: a parameter grid or a file of samples,
 * on every core, over one shared, immutable model (internal; `headneck
 * sweep`, the virtual population and the report's stiffness sensitivity).
 *
 * A parameter is named as in the model file, list indices from 0
 * ("cases[2].stiffness_scale", "damping_functions[2].c_max_Nms_per_rad",
 * "stiffness.stop_torque_Nm", "stiffness.table_deg_Nm[8][1]"): each run
 * compiles a copy of the model with its values in memory (hn_model_derive;
 * no file is written). A name that is not a number of the file (unknown, a
 * list or mapping, text such as "model") refuses the whole plan before any
 * run; a value the file's checks refuse fails that sample alone. Besides
 * those, four run settings:
 *   case             the case number (as in the model file)
 *   loadcase         a load case file (the column holds its path)
 *   stiffness_scale  replaces the case's s (hn_sim_set_stiffness_scale)
 *   damping_factor   multiplies c(t) and the end stops' damping
 *                    (hn_sim_set_damping_factor)
 *
 * Determinism: a run depends only on its sample, never on which thread ran
 * it or what ran before, so the results are the same bits for any thread
 * count; runs that settle alike (same case, load case and every value but
 * the reflex's: the settling run sees c(0) only, docs/model.md §6) share one
 * settling run, whose posture is the same either way. Shards are contiguous
 * blocks of samples, so that the shards' outputs, concatenated in order,
 * are the whole sweep's output byte for byte (only the first shard writes
 * the header). Memory: the plan (a grid is computed, not stored), one
 * simulation per thread, a window of rows waiting for their turn to be
 * written, and a bounded cache of settled postures: it does not grow with
 * the runs finished.
 */
#ifndef HN_SWEEP_H
#define HN_SWEEP_H

#include "headneck.h"
#include "model/injury.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HN_SWEEP_MAX_PARAMS 32
#define HN_SWEEP_MAX_VALUES 100000 /* on one grid axis */
/* The most runs a plan may have (a grid's product of axis lengths, computed
 * with overflow checks, or a sample file's rows): 10^8 runs take about 30
 * hours on two cores at the ~900 runs/s of bench_sweep (docs/speed.md), an
 * hour or so sharded over a cluster; a grid beyond it is a mistake (an axis
 * far too fine) rather than a study, and is refused before any run starts. */
#define HN_SWEEP_MAX_RUNS 100000000L
#define HN_SWEEP_MAX_LOADCASES 64 /* distinct load case files in one sweep */
#define HN_SWEEP_CASE "case"      /* the run settings' names */
#define HN_SWEEP_LOADCASE "loadcase"
#define HN_SWEEP_STIFFNESS_SCALE "stiffness_scale"
#define HN_SWEEP_DAMPING_FACTOR "damping_factor"

typedef enum hn_sweep_kind {
    HN_SWEEP_MODEL = 0,      /* a number of the model file, by path */
    HN_SWEEP_KIND_CASE,      /* "case" */
    HN_SWEEP_KIND_LOADCASE,  /* "loadcase" */
    HN_SWEEP_KIND_STIFFNESS, /* "stiffness_scale" */
    HN_SWEEP_KIND_DAMPING,   /* "damping_factor" */
    HN_SWEEP_KIND_EXTERNAL   /* a name of hn_sweep_set_external: the caller's run_model reads it */
} hn_sweep_kind;

typedef struct hn_sweep hn_sweep;

/* An empty plan; add grid axes (Cartesian product, the first axis varying
 * slowest) or read samples. */
hn_status hn_sweep_create(hn_sweep **out);
void hn_sweep_free(hn_sweep *sw);
/* Names that are neither model numbers nor run settings but the caller's
 * (a seat test's backset_mm): their values reach run_model through
 * run->values and the engine does nothing else with them. Before any
 * parameter is added; only with o->run_model. */
hn_status hn_sweep_set_external(hn_sweep *sw, int n, const char *const *names);
/* Grid axes: "NAME=VALUES[;NAME=VALUES...]", VALUES either a list "a,b,c"
 * or FROM:TO:N, N values evenly spaced from FROM to TO inclusive; a load
 * case's values are file paths. Errors name the axis and what was expected. */
hn_status hn_sweep_add_grid(hn_sweep *sw, const char *spec);
/* Samples from a CSV file: '#' comment lines, a header naming the
 * parameters, one sample per row (errors name file:line: column). Cannot be
 * mixed with grid axes. */
hn_status hn_sweep_read_samples(hn_sweep *sw, const char *path);
/* Samples given in memory: nparam names, nsample rows of nparam numbers
 * (row-major; no load case parameter). */
hn_status hn_sweep_set_samples(hn_sweep *sw, int nparam, const char *const *names, long nsample,
                               const double *values);

long hn_sweep_count(const hn_sweep *sw);
int hn_sweep_param_count(const hn_sweep *sw);
const char *hn_sweep_param_name(const hn_sweep *sw, int k);
hn_sweep_kind hn_sweep_param_kind(const hn_sweep *sw, int k);
/* Sample i's values (nparam numbers; a load case's is its index into
 * hn_sweep_loadcase_path). */
hn_status hn_sweep_sample(const hn_sweep *sw, long i, double *values);
const char *hn_sweep_loadcase_path(const hn_sweep *sw, int index);
/* How the plan was given, for file headers ("grid: ...", "samples: FILE"). */
const char *hn_sweep_describe(const hn_sweep *sw);

/* How to run. */
typedef struct hn_sweep_run hn_sweep_run; /* one run, below */
#define HN_SWEEP_MAX_THREADS 256
typedef struct hn_sweep_options {
    int threads;       /* worker threads, 1..HN_SWEEP_MAX_THREADS */
    int shard, nshard; /* run block `shard` (1..nshard) of nshard; 0, 0: all */
    int case_number;   /* when the plan has no "case" (0: it must have one) */
    /* Load case and input of runs whose sample names no load case: borrowed
     * objects, else loaded from loadcase_path, else the model's default. */
    const hn_loadcase *loadcase;
    const char *loadcase_path;
    const hn_input *input; /* replaces every load case's input (borrowed); NULL: theirs */
    double duration_s, dt_s;
    hn_integrator integrator;
    hn_dynamics dynamics; /* the equations CVODE integrates (0: the chain, the default) */
    /* the active neck (docs/model.md §17): control_given 0: the load case's,
     * else the model file's */
    int control_given;
    hn_control_mode control;
    double rtol, atol; /* 0: hn_sim_create's */
    /* Nkm's intercepts and the load cell (x, z from OC in the head frame, m)
     * of every run (model/injury.h); NULL: each run's model's own. */
    const hn_nkm_intercepts *nkm_intercepts;
    const double *load_cell_m;
    /* Called (serialised) after every finished run; may be NULL. */
    void (*progress)(long done, long total, double wall_s, void *user);
    void *progress_user;
    /* Run each sample yourself (NULL: the engine simulates it): called in a
     * worker thread for every sample of the shard, concurrently for
     * different samples, with run->model the sample's model (the base, or
     * the copy derived with the sample's model numbers; NULL if those do not
     * make a model that loads, run->status and run->error saying why). The
     * engine then makes no simulation, needs no case, opens no load case and
     * calls no done function; the line returned goes to the ordered output
     * as done's does. user is hn_sweep_execute's. */
    char *(*run_model)(const hn_sweep_run *run, void *user);
    /* 1: every sample a new simulation (hn_sim_create); 0, the default: a
     * worker's simulation serves its next sample with its result buffers
     * kept (hn_sim_reuse: the results bit for bit the same). */
    int fresh_simulations;
} hn_sweep_options;

void hn_sweep_options_default(hn_sweep_options *o);
/* The samples shard o->shard of o->nshard runs: [*first, *end). */
void hn_sweep_shard_range(const hn_sweep *sw, const hn_sweep_options *o, long *first, long *end);

/* What hn_sweep_execute and hn_sweep_write_table check of the plan before
 * any run (samples, threads, shard, a case, the output step, the
 * parameters against the model): the message names what is wrong. */
hn_status hn_sweep_check_plan(const hn_sweep *sw, const hn_model *model, const hn_sweep_options *o);

/* The threads hn_sweep_execute runs on: o->threads, but no more than the
 * shard's samples, nor more simulations at once than their results fit in
 * what HN_MEMORY_MAX_BYTES leaves after the inputs held (long runs at fine
 * output steps run on fewer threads rather than past the memory bound).
 * Called before the engine loads its load cases' inputs, it counts only
 * those already loaded. */
int hn_sweep_threads(const hn_sweep *sw, const hn_model *model, const hn_sweep_options *o);

/* One finished (or failed) run, as the engine hands it over. */
struct hn_sweep_run {
    long sample;          /* index in the whole plan */
    const double *values; /* its parameter values */
    int case_number;
    const char *loadcase;  /* its load case file */
    const hn_model *model; /* what it ran (the base or a derived copy; valid during the call) */
    hn_status status;      /* HN_OK, or why it failed */
    const char *error;     /* the failure's message, or "" */
    double wall_s;         /* how long it took (for progress; results never depend on it) */
};

/* Called in a worker thread for every run of the shard, concurrently for
 * different runs. sim is the finished simulation (NULL if the run failed).
 * Return a line of text for the ordered output (malloc'ed, written in
 * sample order and freed by the engine; NULL for none); set *keep = 1 to
 * take the simulation (free it with hn_sim_free). */
typedef char *(*hn_sweep_done_fn)(const hn_sweep_run *run, hn_sim *sim, int *keep, void *user);

/* The runs that failed: how many, and the first few in sample order (the
 * same whatever the thread count) with their reasons. */
#define HN_SWEEP_SHOWN_FAILURES 3
typedef struct hn_sweep_failures {
    long count;
    int nshown; /* min(count, HN_SWEEP_SHOWN_FAILURES) */
    long sample[HN_SWEEP_SHOWN_FAILURES];
    char reason[HN_SWEEP_SHOWN_FAILURES][1024];
} hn_sweep_failures;

/* Count a failed run of sample and keep its reason if it is among the
 * first HN_SWEEP_SHOWN_FAILURES in sample order, whatever order the runs
 * finish in (the caller serialises the calls). For the engine's own runs
 * and a run_model caller's. */
void hn_sweep_failures_add(hn_sweep_failures *f, long sample, const char *reason);

/* Run every sample of the shard. Lines are written to out (may be NULL) in
 * sample order. Returns HN_OK if the sweep ran, its failed runs included (a
 * run that fails is handed over with its reason and the sweep goes on:
 * *failed counts them and keeps the first reasons; may be NULL), or an
 * error that stopped it before any run (bad plan, unreadable load case, no
 * case) or while writing. A run_model caller's own failures are its to
 * count: *failed counts the samples whose model did not derive. */
hn_status hn_sweep_execute(const hn_sweep *sw, const hn_model *model, const hn_sweep_options *o,
                           hn_sweep_done_fn done, void *user, FILE *out, hn_sweep_failures *failed);

/* The sweep's result table, one CSV row per run: sample, the parameters,
 * the peak (largest |value|, signed) and its time of the head angle
 * relative to T1, head x and head z; NIC_max (UNECE GTR 7 over its window,
 * docs/model.md §10.1) and its
 * time; Nkm_max and its time; with corridors, the paper's S and the ISO/TS
 * 18571 rating R of the head angle relative to T1 and the mean R of every
 * corridor channel; and the error of a failed run. header: write the
 * comment lines and the column names first (the first shard only). */
typedef struct hn_sweep_table_options {
    const char *corridors_path; /* NULL: no scores */
    int header;
    const char *command; /* the command line, for the header (may be NULL) */
} hn_sweep_table_options;
hn_status hn_sweep_write_table(const hn_sweep *sw, const hn_model *model, const hn_sweep_options *o,
                               const hn_sweep_table_options *t, FILE *out,
                               hn_sweep_failures *failed);
/* The runs' neck control as the table's header says it, into text: "control
 * none (the model file's)", "... (--control)", "... (the load case's)"; for
 * the default load case when a loadcase column names others. Returns 1 if
 * the plan sweeps numbers of the control block (control.*) that a control of
 * none never uses (then a note is due: the results would not move). */
int hn_sweep_control_text(const hn_sweep *sw, const hn_model *model, const hn_sweep_options *o,
                          char *text, size_t len);

/* The stiffness-scale study (the paper's Fig. A1; stiffness_scales.c): the
 * case o->case_number under o's load case and input again at each of the
 * nscale scales, as the samples of a sweep on o->threads threads, every
 * run kept: sims[k] is the run at scales[k] (free each with hn_sim_free).
 * A run that fails is an error naming the case and the scale. */
hn_status hn_sweep_stiffness_scales(const hn_model *model, const hn_sweep_options *o,
                                    const double *scales, int nscale, hn_sim **sims);

#ifdef __cplusplus
}
#endif

#endif /* HN_SWEEP_H */
