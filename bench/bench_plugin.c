/*
 * bench_plugin.c - what the embeddable neck costs a host: time per
 * communication step at 0.1 ms and 1 ms over a 250 ms case (T1 prescribed
 * by the model's default load case, as `headneck cosim`), for each lever
 * of the stepping and its Jacobian (docs/model.md §14.3, §14.4) alone and
 * cumulatively, beside the
 * same case run by `simulate` (hn_sim_run), and once more through the C ABI
 * with its defaults. Wall time and the thread's CPU time
 * (CLOCK_THREAD_CPUTIME_ID: on a shared machine the CPU time is the
 * steadier figure), medians of the repeats; the coupling error is the
 * largest |head angle rel. T1| difference against simulate's at the
 * communication points that are simulate's output rows. Prints its
 * figures; never run by the tests.
 *
 *   build/bench_plugin MODEL.yaml [CASE] [REPEATS] [LOADCASE.yaml]
 *
 * (the load case: the model's default unless given, e.g.
 * models/loadcases/at_rest.yaml for the active neck holding its head)
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"
#include "model/neck.h"
#include "plugin/headneck_plugin.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { MAX_REPEATS = 50 };

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The case as simulate runs it: its head angle rel. T1 at its rows. */
typedef struct reference {
    const double *time_ms, *rel_deg;
    size_t rows;
    double wall_s, cpu_s;
    hn_sim *sim;
} reference;

/* A lever set: how the neck steps (neck.h). */
typedef struct lever {
    const char *name;
    hn_neck_stepping stepping;
    int structured_jacobian;
    double rtol, atol; /* 0: the neck's defaults */
    int levers;        /* the session's (neck.h HN_NECK_EVEN_STEPS | ...) */
} lever;

typedef struct run_figures {
    double wall_s, cpu_s; /* the stepping alone (not the settling) */
    long steps;
    hn_neck_stats st;
    double peak_rel_deg, err_deg; /* peak |rel. T1|; largest difference against simulate */
} run_figures;

typedef struct bench {
    const hn_model *m;
    const hn_loadcase *lc;
    const hn_input *in;
    int case_number;
    double g[2];
    const reference *ref;
} bench;

/* The coupling error at communication point t (s) with head angle rel. T1
 * rel (flexion +, rad) against rel0 at t = 0, where t is one of simulate's rows. */
static void compare(const bench *b, double t, double rel, double rel0, run_figures *r)
{
    double deg = -(rel - rel0) * 180.0 / M_PI; /* the channel's convention (docs/model.md §14.1) */
    r->peak_rel_deg = fmax(r->peak_rel_deg, fabs(deg));
    const reference *ref = b->ref;
    if (ref->rows < 2)
        return;
    double dt_ms = ref->time_ms[1] - ref->time_ms[0];
    double k = t * 1e3 / dt_ms;
    long i = lround(k);
    if (fabs(k - (double)i) < 1e-6 && i >= 0 && (size_t)i < ref->rows)
        r->err_deg = fmax(r->err_deg, fabs(deg - ref->rel_deg[i]));
}

static int fail_neck(hn_neck *n)
{
    fprintf(stderr, "bench_plugin: %s\n", hn_last_error());
    hn_neck_free(n);
    return 0;
}

/* 250 ms in steps of h through the model layer's neck with the lever set. */
static int run_neck(const bench *b, const lever *lv, double h, run_figures *r)
{
    hn_neck *n = NULL;
    hn_prescribed_t1 p;
    hn_neck_output o;
    memset(r, 0, sizeof *r);
    if (hn_neck_create(b->m, b->case_number, &n) != HN_OK ||
        hn_neck_set_loadcase(n, b->lc) != HN_OK ||
        hn_neck_set_stepping(n, lv->stepping, lv->structured_jacobian) != HN_OK ||
        hn_neck_set_levers(n, lv->levers) != HN_OK ||
        (lv->rtol > 0 && hn_neck_set_tolerances(n, lv->rtol, lv->atol) != HN_OK) ||
        hn_neck_prescribed_t1(b->m, b->lc, b->in, 0.0, &p) != HN_OK ||
        hn_neck_start(n, 0.0, &p.t1, b->g) != HN_OK || hn_neck_output_get(n, &o) != HN_OK)
        return fail_neck(n);
    const double rel0 = o.head_rel_t1_flexion_rad;
    const long nstep = lround(0.250 / h);
    double w0 = hn_now_s(), c0 = cpu_s();
    for (long k = 1; k <= nstep; k++) {
        double t = (double)k * h;
        if (hn_neck_prescribed_t1(b->m, b->lc, b->in, t, &p) != HN_OK ||
            hn_neck_step(n, t, &p.t1, b->g) != HN_OK || hn_neck_output_get(n, &o) != HN_OK)
            return fail_neck(n);
        compare(b, t, o.head_rel_t1_flexion_rad, rel0, r);
    }
    r->cpu_s = cpu_s() - c0;
    r->wall_s = hn_now_s() - w0;
    r->steps = nstep;
    hn_neck_stats_get(n, &r->st);
    hn_neck_free(n);
    return 1;
}

/* The same through the C ABI with its defaults. */
static int run_abi(const bench *b, double h, run_figures *r)
{
    hnp_neck *n = NULL;
    hn_prescribed_t1 p;
    hnp_t1 t1;
    hnp_output o, o0;
    memset(r, 0, sizeof *r);
    if (hnp_neck_create_shared(b->m, b->case_number, &n) != HNP_OK ||
        hnp_neck_set_loadcase(n, hn_loadcase_path(b->lc)) != HNP_OK ||
        hn_neck_prescribed_t1(b->m, b->lc, b->in, 0.0, &p) != HN_OK)
        goto fail;
    memcpy(&t1, &p.t1, sizeof t1);
    if (hnp_neck_start(n, 0.0, &t1, b->g, &o0) != HNP_OK)
        goto fail;
    const long nstep = lround(0.250 / h);
    double w0 = hn_now_s(), c0 = cpu_s();
    for (long k = 1; k <= nstep; k++) {
        double t = (double)k * h;
        hn_neck_prescribed_t1(b->m, b->lc, b->in, t, &p);
        memcpy(&t1, &p.t1, sizeof t1);
        if (hnp_neck_step(n, t, &t1, b->g, &o) != HNP_OK)
            goto fail;
        compare(b, t, o.head_rel_t1_flexion_rad, o0.head_rel_t1_flexion_rad, r);
    }
    r->cpu_s = cpu_s() - c0;
    r->wall_s = hn_now_s() - w0;
    r->steps = nstep;
    hnp_neck_counts(n, NULL, &r->st.ode_steps, &r->st.rhs_evals);
    r->st.steps = nstep;
    hnp_neck_free(n);
    return 1;
fail:
    fprintf(stderr, "bench_plugin: %s\n", n ? hnp_neck_error(n) : hnp_last_error());
    hnp_neck_free(n);
    return 0;
}

/* Prints a row and returns its median CPU µs a step; abi: the C ABI's
 * counts have no Jacobians or integrator starts ("-"). */
static double print_row(const char *name, const run_figures *runs, int repeats, int abi)
{
    double wall[MAX_REPEATS], cpu[MAX_REPEATS];
    for (int k = 0; k < repeats; k++) {
        wall[k] = runs[k].wall_s / (double)runs[k].steps * 1e6;
        cpu[k] = runs[k].cpu_s / (double)runs[k].steps * 1e6;
    }
    const run_figures *r = &runs[0];
    double ns = (double)r->steps;
    char jac[16] = "-", starts[16] = "-";
    if (!abi) {
        snprintf(jac, sizeof jac, "%.3f", (double)r->st.jac_evals / ns);
        snprintf(starts, sizeof starts, "%.3f", (double)r->st.integrator_starts / ns);
    }
    printf("  %-44s %9.1f %9.1f %9.2f %9.2f %9s %9s %9.4f %9.3f\n", name, median(wall, repeats),
           median(cpu, repeats), (double)r->st.ode_steps / ns, (double)r->st.rhs_evals / ns, jac,
           starts, r->err_deg, r->peak_rel_deg);
    return median(cpu, repeats);
}

static int bench_levers(const bench *b, double h, int repeats)
{
    /* before; each lever alone; cumulatively (the last: the default and more) */
    enum { CV = HN_NECK_JAC_CVODE, DYN = HN_NECK_JAC_DYNAMICS, AUTO = HN_NECK_JAC_AUTO };
    /* the session's levers (docs/model.md §14.5) */
    enum { EVEN = HN_NECK_EVEN_STEPS, CATOL = HN_NECK_CONTROL_ATOL, RED = HN_NECK_REDUCED_SOLVE };
    enum { VEC = HN_NECK_OWN_VECTORS, ALL = HN_NECK_LEVERS_ALL };
    static const lever levers[] = {
        {"before: a new CVODE every step", HN_NECK_STEP_RESTART, CV, 0, 0, 0},
        {"alone: CVODE kept, re-initialised every step", HN_NECK_STEP_REINIT, CV, 0, 0, 0},
        {"alone: the dynamics' Jacobian", HN_NECK_STEP_RESTART, DYN, 0, 0, 0},
        {"cumul.: CVODE kept + history kept", HN_NECK_STEP_PERSIST, CV, 0, 0, 0},
        {"cumul.: + the dynamics' Jacobian", HN_NECK_STEP_PERSIST, AUTO, 0, 0, 0},
        {"cumul.: + even steps", HN_NECK_STEP_PERSIST, AUTO, 0, 0, EVEN},
        {"cumul.: + controller's atol x100", HN_NECK_STEP_PERSIST, AUTO, 0, 0, EVEN | CATOL},
        {"cumul.: + angles eliminated", HN_NECK_STEP_PERSIST, AUTO, 0, 0, ALL & ~VEC},
        {"cumul.: + vector arithmetic here (default)", HN_NECK_STEP_PERSIST, AUTO, 0, 0, ALL},
        {"issue-25 default alone: even steps", HN_NECK_STEP_PERSIST, AUTO, 0, 0, EVEN},
        {"issue-25 default alone: controller's atol", HN_NECK_STEP_PERSIST, AUTO, 0, 0, CATOL},
        {"issue-25 default alone: angles eliminated", HN_NECK_STEP_PERSIST, AUTO, 0, 0, RED},
        {"issue-25 default alone: vector arithmetic", HN_NECK_STEP_PERSIST, AUTO, 0, 0, VEC},
        {"alone: vector arithmetic here", HN_NECK_STEP_RESTART, CV, 0, 0, VEC},
        {"default but CVODE's difference quotients", HN_NECK_STEP_PERSIST, CV, 0, 0, ALL},
        {"default + simulate's tolerances 1e-5, 1e-6", HN_NECK_STEP_PERSIST, AUTO,
         HN_SIM_DEFAULT_RTOL, HN_SIM_DEFAULT_ATOL, ALL},
        {"alone: simulate's tolerances 1e-5, 1e-6", HN_NECK_STEP_RESTART, CV, HN_SIM_DEFAULT_RTOL,
         HN_SIM_DEFAULT_ATOL, 0},
        {"default, tolerances 1e-6, 1e-7", HN_NECK_STEP_PERSIST, AUTO, 1e-6, 1e-7, ALL},
        {"default, tolerances 1e-6, 1e-6", HN_NECK_STEP_PERSIST, AUTO, 1e-6, 1e-6, ALL},
        {"default, tolerances 1e-7, 1e-9", HN_NECK_STEP_PERSIST, AUTO, 1e-7, 1e-9, ALL},
    };
    printf("steps of %g ms:\n", h * 1e3);
    printf("  %-44s %9s %9s %9s %9s %9s %9s %9s %9s\n", "lever", "wall_us", "cpu_us", "cvode/st",
           "rhs/st", "jac/st", "starts/st", "err_deg", "peak_deg");
    run_figures runs[MAX_REPEATS];
    for (size_t i = 0; i < sizeof levers / sizeof *levers; i++) {
        for (int k = 0; k < repeats; k++)
            if (!run_neck(b, &levers[i], h, &runs[k]))
                return 0;
        print_row(levers[i].name, runs, repeats, 0);
    }
    for (int k = 0; k < repeats; k++)
        if (!run_abi(b, h, &runs[k]))
            return 0;
    double cpu_us = print_row("the C ABI, its defaults", runs, repeats, 1);
    char what[64];
    snprintf(what, sizeof what, "a plugin step of %g ms, the C ABI, CPU", h * 1e3);
    bench_target(what, cpu_us, 1, h < 0.5e-3 ? 10.0 : 30.0, "us");
    bench_target("its head angle rel. T1 against simulate's", runs[0].err_deg, 1, 0.01, "deg");
    return 1;
}

static int simulate(const bench *b, reference *ref, int repeats)
{
    double wall[MAX_REPEATS], cpu[MAX_REPEATS];
    for (int r = 0; r < repeats; r++) {
        hn_sim *s;
        double c0 = cpu_s(), w0 = hn_now_s();
        if (hn_sim_create(b->m, b->case_number, &s) != HN_OK ||
            hn_sim_set_loadcase(s, b->lc) != HN_OK || hn_sim_run(s) != HN_OK) {
            fprintf(stderr, "bench_plugin: %s\n", hn_last_error());
            return 0;
        }
        cpu[r] = cpu_s() - c0;
        wall[r] = hn_now_s() - w0;
        if (ref->sim)
            hn_sim_free(ref->sim);
        ref->sim = s;
    }
    ref->time_ms = hn_sim_channel(ref->sim, "time_ms");
    ref->rel_deg = hn_sim_channel(ref->sim, "head_rel_t1_deg");
    ref->rows = hn_sim_row_count(ref->sim);
    ref->wall_s = median(wall, repeats);
    ref->cpu_s = median(cpu, repeats);
    if (!ref->time_ms || !ref->rel_deg) {
        fprintf(stderr, "bench_plugin: simulate has no time_ms or head_rel_t1_deg channel\n");
        return 0;
    }
    return 1;
}

int main(int argc, char **argv)
{
    bench_help(argc, argv, "usage: bench_plugin MODEL.yaml [CASE] [REPEATS] [LOADCASE.yaml]\n");
    if (argc < 2) {
        fprintf(stderr, "usage: bench_plugin MODEL.yaml [CASE] [REPEATS] [LOADCASE.yaml]\n");
        return 2;
    }
    int case_number = argc > 2 ? (int)bench_count("bench_plugin", "CASE", argv[2], 1, 99) : 3,
        repeats = argc > 3 ? (int)bench_count("bench_plugin", "REPEATS", argv[3], 1, 1000) : 3;
    if (repeats < 1 || repeats > MAX_REPEATS)
        repeats = 3;
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    const char *lc_path = argc > 4 ? argv[4] : NULL; /* default: the model's */
    if (hn_model_load(argv[1], &m) != HN_OK || !(lc_path || hn_model_default_loadcase(m)) ||
        hn_loadcase_load(lc_path ? lc_path : hn_model_default_loadcase(m), &lc) != HN_OK ||
        hn_input_load(hn_loadcase_input_path(lc), &in) != HN_OK) {
        fprintf(stderr, "bench_plugin: %s\n", hn_last_error());
        return 1;
    }
    reference ref = {0};
    bench b = {.m = m,
               .lc = lc,
               .in = in,
               .case_number = case_number,
               .g = {0, -hn_neck_model_gravity(m)},
               .ref = &ref};
    int active = 0;
    { /* the neck's control mode, as the load case and the model file select it */
        hn_neck *n = NULL;
        hn_prescribed_t1 p;
        if (hn_neck_create(m, case_number, &n) != HN_OK || hn_neck_set_loadcase(n, lc) != HN_OK ||
            hn_neck_prescribed_t1(m, lc, in, 0.0, &p) != HN_OK ||
            hn_neck_start(n, 0.0, &p.t1, b.g) != HN_OK) {
            fprintf(stderr, "bench_plugin: %s\n", hn_last_error());
            return 1;
        }
        active = hn_neck_control_mode(n) != HN_CONTROL_NONE;
        hn_neck_free(n);
    }
    printf("model %s, case %d, load case %s, control %s, 250 ms, %d repeats (medians); rtol "
           "1e-6, atol 1e-8;\n"
           "us per communication step (wall, and the thread's CPU); per step: CVODE steps, "
           "right-hand sides\n(Jacobians' included), Jacobians, integrator starts; err_deg: "
           "largest |head rel. T1| difference\nagainst simulate at its rows; the machine may be "
           "shared\n",
           argv[1], case_number, hn_loadcase_name(lc), active ? "on" : "none", repeats);
    if (!simulate(&b, &ref, repeats))
        return 1;
    printf("simulate (hn_sim_run, settling included): %.4f s wall, %.4f s CPU, %zu rows\n",
           ref.wall_s, ref.cpu_s, ref.rows);
    int ok = bench_levers(&b, 1e-4, repeats) && bench_levers(&b, 1e-3, repeats);
    hn_sim_free(ref.sim);
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
    return ok ? 0 : 1;
}
