/*
 * population.c - a virtual population of the model and its SYNTHETIC
 * mean ± SD corridors (see population.h for the scheme).
 *
 * Threads: the subjects are the samples of a sweep (studies/sweep.h: case,
 * stiffness_scale, damping_factor) over the shared, read-only model, load
 * case and input; every subject's parameters are drawn before any run
 * starts, so the results do not depend on the thread count.
 */
#include "studies/population.h"
#include "io/csv.h"
#include "studies/sweep.h"
#include "model/channels.h"
#include "base/base.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- splitmix64 ---------------------------------------------------------- */

void hn_rng_seed(hn_rng *r, uint64_t seed) { r->state = seed; }

uint64_t hn_rng_next(hn_rng *r)
{
    uint64_t z = (r->state += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

double hn_rng_uniform(hn_rng *r) { return (double)(hn_rng_next(r) >> 11) * 0x1.0p-53; }

double hn_rng_range(hn_rng *r, double lo, double hi) { return lo + (hi - lo) * hn_rng_uniform(r); }

int hn_rng_index(hn_rng *r, int n)
{
    int k = (int)floor(n * hn_rng_uniform(r));
    return k < n ? k : n - 1;
}

/* ---- statistics ---------------------------------------------------------- */

void hn_mean_sd(const double *x, int n, size_t stride, double *mean, double *sd)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m += x[(size_t)i * stride];
    m = n > 0 ? m / n : 0.0;
    double ss = 0.0; /* two passes: no cancellation from Σx² - n·m² */
    for (int i = 0; i < n; i++) {
        double d = x[(size_t)i * stride] - m;
        ss += d * d;
    }
    *mean = m;
    *sd = n > 1 ? sqrt(ss / (n - 1)) : 0.0;
}

/* ---- subjects ------------------------------------------------------------ */

hn_status hn_population_sample(const hn_model *model, uint64_t seed, int n, hn_subject *out)
{
    if (!model || !out || n < 1)
        return hn_error(HN_ERR_ARG, "hn_population_sample: need a model and n >= 1 (got %d)", n);
    int ncase = hn_model_case_count(model);
    if (ncase < 1)
        return hn_error(HN_ERR_INVALID, "%s: the model has no cases to sample from",
                        hn_model_path(model));
    hn_rng r;
    hn_rng_seed(&r, seed);
    for (int k = 0; k < n; k++) {
        out[k].case_number = hn_model_case_number(model, hn_rng_index(&r, ncase));
        out[k].stiffness_scale =
            hn_rng_range(&r, HN_POPULATION_STIFFNESS_MIN, HN_POPULATION_STIFFNESS_MAX);
        out[k].damping_factor =
            hn_rng_range(&r, HN_POPULATION_DAMPING_MIN, HN_POPULATION_DAMPING_MAX);
    }
    return HN_OK;
}

/* ---- running ------------------------------------------------------------- */

void hn_population_options_default(hn_population_options *o)
{
    memset(o, 0, sizeof *o);
    o->duration_s = HN_SIM_DEFAULT_DURATION_S;
    o->dt_s = 0.001;
    o->threads = 1;
}

/* The channels a population spreads, in the column order of synthetic
 * corridor files (kept, so that committed files regenerate identically):
 * these, then every joint's angle, bottom joint first. */
static const hn_channel_id BASE_CHANNELS[] = {
    HN_CH_HEAD_X,        HN_CH_HEAD_Z, HN_CH_HEAD_THETA, HN_CH_HEAD_REL_T1,
    HN_CH_HEAD_X_REL_T1, HN_CH_T1_X,   HN_CH_T1_Z,       HN_CH_T1_THETA,
};
#define NBASE ((int)(sizeof BASE_CHANNELS / sizeof *BASE_CHANNELS))

typedef struct job {
    const hn_population_options *o;
    hn_population *p;
    pthread_mutex_t mu;
    int done;
    int failed;         /* the lowest failed subject, or -1 */
    hn_status status;   /* its failure */
    char message[2400]; /* its message (errors are per thread) */
} job;

/* One finished subject (a worker thread): its channels into p->value. */
static hn_status store_subject(job *j, int k, hn_sim *sim)
{
    hn_population *p = j->p;
    if (hn_sim_row_count(sim) != p->nrow)
        return hn_error(HN_ERR_INVALID, "%zu output rows, expected %zu", hn_sim_row_count(sim),
                        p->nrow);
    for (int c = 0; c < p->nchannel; c++) {
        const double *v = hn_sim_channel(sim, p->channel[c]);
        if (!v)
            return hn_error(HN_ERR_INVALID, "the simulation has no channel '%s'", p->channel[c]);
        memcpy(p->value + ((size_t)k * p->nchannel + c) * p->nrow, v, p->nrow * sizeof *v);
    }
    if (k == 0)
        memcpy(p->time_ms, hn_sim_channel(sim, HN_TIME_COLUMN), p->nrow * sizeof *p->time_ms);
    return HN_OK;
}

static char *subject_done(const hn_sweep_run *run, hn_sim *sim, int *keep, void *user)
{
    job *j = user;
    int k = (int)run->sample;
    (void)keep;
    hn_status st = run->status;
    char message[1024];
    snprintf(message, sizeof message, "%s", run->error);
    if (st == HN_OK && (st = store_subject(j, k, sim)) != HN_OK)
        snprintf(message, sizeof message, "%s", hn_last_error());
    pthread_mutex_lock(&j->mu);
    if (st != HN_OK) {
        if (j->failed < 0 || k < j->failed) { /* the lowest, whatever the threads did */
            const hn_subject *s = &j->p->subject[k];
            j->failed = k;
            j->status = st;
            snprintf(j->message, sizeof j->message,
                     "virtual subject %d (case %d, stiffness scale %.4f, damping factor %.4f): %s",
                     k + 1, s->case_number, s->stiffness_scale, s->damping_factor, message);
        }
    } else {
        j->done++;
        if (j->o->progress)
            j->o->progress(j->done, j->p->nsubject, &j->p->subject[k], run->wall_s, j->o->user);
    }
    pthread_mutex_unlock(&j->mu);
    return NULL;
}

/* The subjects as the samples of a sweep, run on o->threads threads. */
static hn_status run_subjects(const hn_model *model, const hn_loadcase *lc, const hn_input *input,
                              const hn_population_options *o, hn_population *p)
{
    static const char *const names[] = {HN_SWEEP_CASE, HN_SWEEP_STIFFNESS_SCALE,
                                        HN_SWEEP_DAMPING_FACTOR};
    int n = p->nsubject;
    double *values = malloc((size_t)n * 3 * sizeof *values);
    hn_sweep *sw = NULL;
    hn_status st = values ? hn_sweep_create(&sw) : hn_error(HN_ERR_NOMEM, "out of memory");
    for (int k = 0; st == HN_OK && k < n; k++) {
        values[3 * k] = p->subject[k].case_number;
        values[3 * k + 1] = p->subject[k].stiffness_scale;
        values[3 * k + 2] = p->subject[k].damping_factor;
    }
    if (st == HN_OK)
        st = hn_sweep_set_samples(sw, 3, names, n, values);
    job j = {.o = o, .p = p, .failed = -1, .status = HN_OK};
    if (st == HN_OK) {
        hn_sweep_options so;
        hn_sweep_options_default(&so);
        so.threads = o->threads;
        so.loadcase = lc;
        so.input = input;
        so.duration_s = o->duration_s;
        so.dt_s = o->dt_s;
        pthread_mutex_init(&j.mu, NULL);
        st = hn_sweep_execute(sw, model, &so, subject_done, &j, NULL, NULL);
        pthread_mutex_destroy(&j.mu);
        if (st == HN_OK && j.status != HN_OK)
            st = hn_error(j.status, "%s", j.message);
    }
    hn_sweep_free(sw);
    free(values);
    return st;
}

static hn_population *population_alloc(const hn_model *model, const hn_subject *subject, int n,
                                       size_t nrow)
{
    hn_population *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    int nj = hn_model_joint_count(model);
    p->nsubject = n;
    p->nchannel = NBASE + nj;
    p->nrow = nrow;
    p->subject = malloc((size_t)n * sizeof *p->subject);
    p->channel = calloc((size_t)p->nchannel, sizeof *p->channel);
    p->time_ms = calloc(nrow, sizeof *p->time_ms);
    p->value = calloc((size_t)n * p->nchannel * nrow, sizeof *p->value);
    p->mean = calloc((size_t)p->nchannel * nrow, sizeof *p->mean);
    p->sd = calloc((size_t)p->nchannel * nrow, sizeof *p->sd);
    p->sd_floor = calloc((size_t)p->nchannel, sizeof *p->sd_floor);
    if (!p->subject || !p->channel || !p->time_ms || !p->value || !p->mean || !p->sd ||
        !p->sd_floor) {
        hn_population_free(p);
        return NULL;
    }
    memcpy(p->subject, subject, (size_t)n * sizeof *subject);
    for (int c = 0; c < NBASE; c++)
        snprintf(p->channel[c], sizeof p->channel[c], "%s", hn_channel_name(BASE_CHANNELS[c]));
    for (int jt = 0; jt < nj; jt++)
        hn_channel_name_of(HN_CH_JOINT_ANGLE, hn_model_joint_name(model, jt),
                           p->channel[NBASE + jt], sizeof p->channel[0]);
    for (int c = 0; c < p->nchannel; c++) {
        const hn_channel_info *info = hn_channel_lookup(p->channel[c], NULL, 0);
        p->sd_floor[c] = !strcmp(info->unit, "mm")  ? HN_POPULATION_SD_FLOOR_MM
                       : !strcmp(info->unit, "deg") ? HN_POPULATION_SD_FLOOR_DEG
                                                    : 0.0;
    }
    return p;
}

hn_status hn_population_run(const hn_model *model, const hn_subject *subject, int n,
                            const hn_population_options *o, hn_population **out)
{
    if (!out)
        return hn_error(HN_ERR_ARG, "hn_population_run: out is NULL");
    *out = NULL;
    if (!model || !subject || !o || n < 1)
        return hn_error(HN_ERR_ARG, "hn_population_run: need a model, n >= 1 subjects, options");
    if (!(o->duration_s > 0.0) || !(o->dt_s > 0.0) || o->dt_s > o->duration_s)
        return hn_error(HN_ERR_ARG, "hn_population_run: duration %g s, interval %g s",
                        o->duration_s, o->dt_s);
    if (o->threads < 1 || o->threads > 256)
        return hn_error(HN_ERR_ARG, "hn_population_run: threads = %d, expected 1..256", o->threads);
    const char *lc_path = o->loadcase_path ? o->loadcase_path : hn_model_default_loadcase(model);
    if (!lc_path)
        return hn_error(HN_ERR_INVALID, "%s: the model names no default_loadcase; give one",
                        hn_model_path(model));
    hn_loadcase *lc = NULL;
    hn_input *input = NULL;
    hn_status st = hn_loadcase_load(lc_path, &lc);
    if (st != HN_OK)
        return st;
    if ((st = hn_input_load(hn_loadcase_input_path(lc), &input)) != HN_OK) {
        hn_loadcase_free(lc);
        return st;
    }
    size_t nrow = (size_t)llround(o->duration_s / o->dt_s) + 1;
    hn_population *p = population_alloc(model, subject, n, nrow);
    if (!p) {
        hn_input_free(input);
        hn_loadcase_free(lc);
        return hn_error(HN_ERR_NOMEM, "hn_population_run: out of memory");
    }
    snprintf(p->loadcase, sizeof p->loadcase, "%s", lc_path);
    p->loadcase_synthetic = hn_loadcase_is_synthetic(lc) || hn_input_is_synthetic(input);

    st = run_subjects(model, lc, input, o, p);
    hn_input_free(input);
    hn_loadcase_free(lc);
    if (st != HN_OK) {
        hn_population_free(p);
        return st;
    }

    for (int c = 0; c < p->nchannel; c++)
        for (size_t i = 0; i < nrow; i++) {
            double m, sd;
            hn_mean_sd(p->value + (size_t)c * nrow + i, n, (size_t)p->nchannel * nrow, &m, &sd);
            p->mean[(size_t)c * nrow + i] = m;
            p->sd[(size_t)c * nrow + i] = fmax(sd, p->sd_floor[c]);
        }
    hn_error_clear();
    *out = p;
    return HN_OK;
}

void hn_population_free(hn_population *p)
{
    if (!p)
        return;
    free(p->subject);
    free(p->channel);
    free(p->time_ms);
    free(p->value);
    free(p->mean);
    free(p->sd);
    free(p->sd_floor);
    free(p);
}

const double *hn_population_value(const hn_population *p, int subject, int channel)
{
    if (!p || subject < 0 || subject >= p->nsubject || channel < 0 || channel >= p->nchannel)
        return NULL;
    return p->value + ((size_t)subject * p->nchannel + channel) * p->nrow;
}

/* ---- writing ------------------------------------------------------------- */

hn_status hn_population_write_corridors(const hn_population *p, const hn_model *model,
                                        uint64_t seed, const char *made_by, const char *path)
{
    if (!p || !model || !path)
        return hn_error(HN_ERR_ARG, "hn_population_write_corridors: NULL argument");
    hn_csv_writer w;
    hn_status st = hn_csv_open(&w, path);
    if (st != HN_OK)
        return st;
    FILE *fp = w.fp;
    fprintf(fp,
            "# SYNTHETIC corridors - virtual population of the model, not volunteer data.\n"
            "# For demonstrating and testing the validation pipeline only (docs/model.md §12):\n"
            "# they show the spread of the model's own response, not of human subjects.\n");
    if (made_by)
        fprintf(fp, "# Command: %s\n", made_by);
    fprintf(fp, "# Made by `headneck synth-corridors` (src/studies/population.c), headneck %s.\n",
            hn_version());
    fprintf(fp, "# Model: %s (%s); load case: %s%s.\n", hn_model_name(model), hn_model_path(model),
            p->loadcase, p->loadcase_synthetic ? " (its input is SYNTHETIC)" : "");
    fprintf(fp, "# N = %d virtual subjects, seed = %llu, outputs every %.4g ms over %.4g ms.\n",
            p->nsubject, (unsigned long long)seed,
            p->nrow > 1 ? p->time_ms[1] - p->time_ms[0] : 0.0, p->time_ms[p->nrow - 1]);
    if (p->nsubject < HN_POPULATION_MIN_SUBJECTS)
        fprintf(fp, "# N < %d: a test population, too small for corridors meant to be used.\n",
                HN_POPULATION_MIN_SUBJECTS);
    fprintf(fp, "# Sampling scheme: %s.\n", HN_POPULATION_SCHEME);
    fprintf(fp, "# Form (b) of docs/model.md §9: <channel>_mean and <channel>_sd per time; the\n"
                "# corridor is mean - sd .. mean + sd. Units in the channel names.\n");
    fprintf(fp, "# Subjects (k: base case, stiffness scale, damping factor):\n");
    for (int k = 0; k < p->nsubject; k++)
        fprintf(fp, "%s%d: %d %.4f %.4f%s", k % 4 == 0 ? "#   " : "", k + 1,
                p->subject[k].case_number, p->subject[k].stiffness_scale,
                p->subject[k].damping_factor, k % 4 == 3 || k == p->nsubject - 1 ? "\n" : ";  ");
    fprintf(fp, "%s", HN_TIME_COLUMN);
    for (int c = 0; c < p->nchannel; c++)
        fprintf(fp, ",%s_mean,%s_sd", p->channel[c], p->channel[c]);
    fputc('\n', fp);
    for (size_t i = 0; i < p->nrow; i++) {
        fprintf(fp, "%.6g", p->time_ms[i]);
        for (int c = 0; c < p->nchannel; c++)
            fprintf(fp, ",%.6f,%.6f", p->mean[(size_t)c * p->nrow + i],
                    p->sd[(size_t)c * p->nrow + i]);
        fputc('\n', fp);
    }
    return hn_csv_commit(&w);
}
