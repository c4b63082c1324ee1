/*
 * bench_speed.c - what one 250 ms case costs, lever by lever (issue 12).
 *
 * For one case on the model's default load case (the bundled synthetic
 * input): a converged reference (CVODE at rtol 1e-11 on Simbody's system,
 * the model of record, checked against Simbody's RungeKuttaMerson at
 * accuracy 1e-10, and the planar chain at the same tolerances), then every configuration
 * timed as the median of REPEATS runs in this process (the configurations
 * interleaved, so that a noisy machine slows them alike; model, load case
 * and input loaded once, before, and timed apart). Per line: wall time per
 * 250 ms case (creating the simulation, settling, the impact and the
 * output table; freeing it), integrator steps, right-hand sides (all of
 * them: settling, impact and the difference-quotient Jacobians),
 * Jacobians, and the largest difference from the reference of the head
 * angle relative to T1 (deg) and of head x (mm) over the 251 output rows.
 *
 * The first block adds the levers one at a time (each line has the lines
 * above it); the second has each lever alone on the baseline. Then the
 * RKM cross-check at its default accuracy and, last, the production
 * configuration: what hn_sim_create sets.
 *
 * Then issue 25's levers on that production configuration, alone and added
 * up, and what the production case's parts cost: the case without its
 * 10 kHz loads, without its 1 ms rows, at the loosest tolerances that hold
 * the accuracy targets and at rtol 1e-2 (--case: those two blocks only,
 * after the reference).
 *
 * --accuracy: the production configuration's errors on the five cases and
 * on case 3 under the Stemper passive load case, each against its own
 * reference (and a candidate's at RTOL ATOL), untimed.
 *
 * usage: bench_speed [MODEL.yaml] [CASE] [REPEATS [--case]]   (from the source tree)
 *        bench_speed MODEL.yaml --accuracy [RTOL ATOL]
 *        bench_speed MODEL.yaml --production [REPEATS]   (the five cases'
 *                                                 best CPU, default 15)
 *        bench_speed MODEL.yaml CASE --tolerances    (steps and errors over a
 *                                                     tolerance grid, untimed)
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"
#include "model/channels.h"
#include "model/dynamics.h"
#include "model/solver.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* CPU time of this thread: what a run costs when the machine is shared
 * (a descheduled thread's wall clock runs on; its CPU clock does not). */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Issue 12's production tolerances (hn_sim's defaults): the first blocks
 * name them, so that they read as before whatever the defaults become. */
#define ISSUE12_RTOL 1e-5
#define ISSUE12_ATOL 1e-6

/* One way to run the case. */
typedef struct config {
    const char *name;
    hn_integrator integrator;
    hn_solver solver;
    double rtol, atol; /* 0: hn_sim_create's */
    double dt_s;       /* output interval; 0: hn_sim_create's (1 ms) */
    /* results */
    double *wall, *cpu;
    long steps, rhs, jacs;
    double err_deg, err_mm;
} config;

typedef struct bench {
    const hn_model *model;
    const hn_loadcase *lc;
    const hn_input *input;
    int case_number;
    size_t nrow;
    double *ref_rel, *ref_x; /* the reference's head angle rel. T1 and head x */
} bench;

static void die(const char *what)
{
    fprintf(stderr, "bench_speed: %s: %s\n", what, hn_last_error());
    exit(1);
}

/* Run c once; returns the finished simulation (caller frees), its wall
 * and CPU times. */
static hn_sim *run(const bench *b, const config *c, double *wall, double *cpu)
{
    double t0 = hn_now_s(), c0 = cpu_s();
    hn_sim *s;
    if (hn_sim_create(b->model, b->case_number, &s) != HN_OK ||
        hn_sim_set_loadcase(s, b->lc) != HN_OK || hn_sim_set_input(s, b->input) != HN_OK ||
        hn_sim_set_integrator(s, c->integrator) != HN_OK ||
        hn_sim_set_solver(s, &c->solver) != HN_OK ||
        (c->rtol > 0 && hn_sim_set_tolerances(s, c->rtol, c->atol) != HN_OK) ||
        (c->dt_s > 0 && hn_sim_set_output_interval(s, c->dt_s) != HN_OK) || hn_sim_run(s) != HN_OK)
        die(c->name);
    if (wall)
        *wall = hn_now_s() - t0;
    if (cpu)
        *cpu = cpu_s() - c0;
    return s;
}

/* Against the reference's rows at the run's output times (a run with a
 * longer output interval has every stride-th of them). */
static void errors(const bench *b, const hn_sim *s, double *deg, double *mm)
{
    const double *rel = hn_sim_channel(s, hn_channel_name(HN_CH_HEAD_REL_T1));
    const double *x = hn_sim_channel(s, hn_channel_name(HN_CH_HEAD_X));
    size_t n = hn_sim_row_count(s), stride = n > 1 ? (b->nrow - 1) / (n - 1) : 1;
    *deg = *mm = 0.0;
    for (size_t i = 0; i < n && i * stride < b->nrow; i++) {
        *deg = fmax(*deg, fabs(rel[i] - b->ref_rel[i * stride]));
        *mm = fmax(*mm, fabs(x[i] - b->ref_x[i * stride]));
    }
}

/* Steps, right-hand sides and Jacobians of a run, settling included. */
static void counts(const hn_sim *s, hn_integrator integ, long *steps, long *rhs, long *jacs)
{
    hn_sim_stats st;
    hn_sim_stats_get(s, &st);
    *steps = st.steps + st.settle_steps;
    *rhs = integ == HN_INTEGRATOR_CVODE ? st.rhs_evals + st.settle_rhs_evals : -1;
    *jacs = integ == HN_INTEGRATOR_CVODE ? st.jac_evals + st.settle_jac_evals : -1;
}

static double *copy_channel(const hn_sim *s, hn_channel_id id, size_t n)
{
    double *c = malloc(n * sizeof *c);
    memcpy(c, hn_sim_channel(s, hn_channel_name(id)), n * sizeof *c);
    return c;
}

/* Run c once and print how far it is from the reference. */
static void check(const bench *b, const config *c)
{
    double w, deg, mm;
    long steps, rhs, jacs;
    hn_sim *s = run(b, c, &w, NULL);
    errors(b, s, &deg, &mm);
    counts(s, c->integrator, &steps, &rhs, &jacs);
    hn_sim_free(s);
    printf("check:     %s, %ld steps, %.2f s: differs from the reference by at most "
           "%.1e deg (head angle rel. T1), %.1e mm (head x)\n",
           c->name, steps, w, deg, mm);
}

/* The run's control mode: RKM integrates no controller yet, so it refuses
 * a run with control other than none (hn_sim_run, before any work). */
static hn_control_mode run_control(const bench *b)
{
    hn_sim *s;
    if (hn_sim_create(b->model, b->case_number, &s) != HN_OK)
        die("hn_sim_create");
    hn_sim_set_loadcase(s, b->lc);
    hn_sim_set_input(s, b->input);
    hn_control_mode mode = hn_sim_control(s);
    hn_sim_free(s);
    return mode;
}

/* The converged reference, and how far RKM at a tight accuracy and the
 * chain at the same tolerances are from it. */
static config reference_config(void)
{
    config ref = {.name = "reference (CVODE rtol 1e-11, atol 1e-13, Simbody's system)",
                  .integrator = HN_INTEGRATOR_CVODE,
                  .rtol = 1e-11,
                  .atol = 1e-13};
    hn_solver_production(&ref.solver);
    ref.solver.settle_tolerance_factor = 1.0;  /* the settling run as tight as the rest */
    ref.solver.dynamics = HN_DYNAMICS_SIMBODY; /* the model of record */
    ref.solver.schur_solver = 0;               /* and its dense LU */
    return ref;
}

/* The reference's head angle rel. T1 and head x into b; its steps and time. */
static void reference_run(bench *b, long *steps, double *wall)
{
    config ref = reference_config();
    long rhs, jacs;
    hn_sim *s = run(b, &ref, wall, NULL);
    b->nrow = hn_sim_row_count(s);
    free(b->ref_rel);
    free(b->ref_x);
    b->ref_rel = copy_channel(s, HN_CH_HEAD_REL_T1, b->nrow);
    b->ref_x = copy_channel(s, HN_CH_HEAD_X, b->nrow);
    counts(s, HN_INTEGRATOR_CVODE, steps, &rhs, &jacs);
    hn_sim_free(s);
}

static void reference(bench *b)
{
    config ref = reference_config();
    double w;
    long steps;
    reference_run(b, &steps, &w);
    printf("reference: %s, %ld steps, %.2f s\n", ref.name, steps, w);
    config rkm = {.name = "RKM accuracy 1e-10",
                  .integrator = HN_INTEGRATOR_RKM,
                  .rtol = 1e-10,
                  .atol = 1e-12};
    hn_solver_production(&rkm.solver);
    rkm.solver.settle_tolerance_factor = 1.0;
    hn_control_mode mode = run_control(b);
    if (mode != HN_CONTROL_NONE)
        printf("check:     RKM skipped: control %s, which --integrator rkm does not integrate "
               "yet (refused \"not yet\")\n",
               hn_control_mode_name(mode));
    else
        check(b, &rkm);
    config chain = ref;
    chain.name = "the planar chain at the reference's tolerances";
    chain.solver.dynamics = HN_DYNAMICS_CHAIN;
    check(b, &chain);
    printf("\n");
}

/* What one evaluation costs on each engine, outside any integrator: the
 * right-hand side, the structured Jacobian and an observation, at states
 * that change every call (neither engine may reuse one). */
static void t1_smooth(double t, double q[3], double v[3], double a[3], void *data)
{
    (void)data;
    for (int i = 0; i < 3; i++) {
        q[i] = 0.01 * sin(30.0 * t + i);
        v[i] = 0.3 * cos(30.0 * t + i);
        a[i] = -9.0 * sin(30.0 * t + i);
    }
}

static double c_fixed(double t, void *data)
{
    (void)t;
    (void)data;
    return 0.7;
}

static void evaluation_cost(const hn_model *m)
{
    printf("one evaluation (mean over many, no integrator):\n");
    for (int e = 0; e < 2; e++) {
        hn_dyn_params p = {.gravity_mps2 = 9.81,
                           .stiffness_scale = 0.65,
                           .stop_damping_factor = 1.0,
                           .damping = c_fixed,
                           .t1_motion = t1_smooth,
                           .dynamics = e ? HN_DYNAMICS_SIMBODY : HN_DYNAMICS_CHAIN};
        hn_dyn *d;
        if (hn_dyn_create(m, &p, &d) != HN_OK)
            die("hn_dyn_create");
        const int n = hn_dyn_size(d) / 2, N = e ? 20000 : 200000;
        double y[2 * HN_MAX_BODIES], f[2 * HN_MAX_BODIES];
        double J[4 * HN_MAX_BODIES * HN_MAX_BODIES];
        hn_observation o;
        for (int j = 0; j < 2 * n; j++)
            y[j] = 0.01 * (j % 5);
        double t0 = hn_now_s();
        for (int k = 0; k < N; k++) {
            y[0] = 1e-9 * k;
            hn_dyn_deriv(d, 1e-7 * k, y, f);
        }
        double t1 = hn_now_s();
        for (int k = 0; k < N / 4; k++) {
            y[0] = 1e-9 * k;
            hn_dyn_jacobian(d, 1e-7 * k, y, J);
        }
        double t2 = hn_now_s();
        for (int k = 0; k < N / 4; k++) {
            y[0] = 1e-9 * k;
            hn_dyn_observe(d, 1e-7 * k, y, &o);
        }
        double t3 = hn_now_s();
        printf("  %-16s right-hand side %6.2f us, Jacobian %6.2f us, observation %6.2f us\n",
               e ? "Simbody's system" : "the planar chain", 1e6 * (t1 - t0) / N,
               4e6 * (t2 - t1) / N, 4e6 * (t3 - t2) / N);
        hn_dyn_free(d);
    }
    printf("\n");
}

static void print_header(void)
{
    printf("%-44s %8s %8s %6s %6s %5s %11s %9s\n", "configuration", "wall_ms", "cpu_ms", "steps",
           "rhs", "jacs", "err_rel_deg", "err_x_mm");
}

static void print_line(const config *c, int repeats)
{
    char rhs[24] = "-", jacs[24] = "-";
    if (c->rhs >= 0) {
        snprintf(rhs, sizeof rhs, "%ld", c->rhs);
        snprintf(jacs, sizeof jacs, "%ld", c->jacs);
    }
    printf("%-44s %8.2f %8.2f %6ld %6s %5s %11.1e %9.1e\n", c->name, 1e3 * c->wall[repeats / 2],
           1e3 * c->cpu[repeats / 2], c->steps, rhs, jacs, c->err_deg, c->err_mm);
}

/* Time every configuration, interleaved, REPEATS times each. */
static void measure(const bench *b, config *c, int nc, int repeats)
{
    for (int k = 0; k < nc; k++) {
        c[k].wall = calloc((size_t)repeats, sizeof *c[k].wall);
        c[k].cpu = calloc((size_t)repeats, sizeof *c[k].cpu);
        hn_sim *s = run(b, &c[k], NULL, NULL); /* warm-up; its counts and errors */
        counts(s, c[k].integrator, &c[k].steps, &c[k].rhs, &c[k].jacs);
        errors(b, s, &c[k].err_deg, &c[k].err_mm);
        hn_sim_free(s);
    }
    for (int r = 0; r < repeats; r++)
        for (int k = 0; k < nc; k++)
            hn_sim_free(run(b, &c[k], &c[k].wall[r], &c[k].cpu[r]));
    for (int k = 0; k < nc; k++) {
        qsort(c[k].wall, (size_t)repeats, sizeof *c[k].wall, cmp);
        qsort(c[k].cpu, (size_t)repeats, sizeof *c[k].cpu, cmp);
    }
}

/* Untimed: steps, right-hand sides and errors over a grid of tolerances
 * (the impact's and the settling run's) and Jacobian intervals. */
static void tolerance_grid(const bench *b)
{
    static const double rtols[] = {1e-5, 3e-5, 1e-4};
    static const double ratios[] = {1e-2, 1e-1};
    static const double settle[] = {1, 10, 100, 1000};
    static const long jac_every[] = {0, 5, 2};
    printf("%-8s %-8s %-8s %4s %7s %7s %7s %5s %11s %10s\n", "rtol", "atol", "settle_x", "jacN",
           "steps", "settle", "rhs", "jacs", "err_rel_deg", "err_x_mm");
    for (size_t i = 0; i < sizeof rtols / sizeof *rtols; i++)
        for (size_t j = 0; j < sizeof ratios / sizeof *ratios; j++)
            for (size_t k = 0; k < sizeof settle / sizeof *settle; k++)
                for (size_t l = 0; l < sizeof jac_every / sizeof *jac_every; l++) {
                    config c = {.name = "grid",
                                .integrator = HN_INTEGRATOR_CVODE,
                                .rtol = rtols[i],
                                .atol = rtols[i] * ratios[j]};
                    hn_solver_production(&c.solver);
                    c.solver.settle_tolerance_factor = settle[k];
                    c.solver.jac_every = jac_every[l];
                    hn_sim *s = run(b, &c, NULL, NULL);
                    counts(s, c.integrator, &c.steps, &c.rhs, &c.jacs);
                    errors(b, s, &c.err_deg, &c.err_mm);
                    hn_sim_stats st;
                    hn_sim_stats_get(s, &st);
                    hn_sim_free(s);
                    printf("%-8.0e %-8.0e %-8.0f %4ld %7ld %7ld %7ld %5ld %11.1e %10.1e\n", c.rtol,
                           c.atol, c.solver.settle_tolerance_factor, c.solver.jac_every, c.steps,
                           st.settle_steps, c.rhs, c.jacs, c.err_deg, c.err_mm);
                }
}

/* The production configuration's accuracy on the five cases (the model's
 * default load case) and on case 3 under the Stemper passive load case,
 * each against its own reference; with rtol, atol > 0 also a candidate at
 * those tolerances. Untimed. */
static void accuracy(bench *b, double rtol, double atol)
{
    static const char *stemper = "models/loadcases/stemper2004_passive.yaml";
    hn_loadcase *own = NULL;
    hn_input *own_in = NULL;
    const hn_loadcase *lc0 = b->lc;
    const hn_input *in0 = b->input;
    printf("%-40s %4s %7s %11s %10s", "load case", "case", "steps", "err_rel_deg", "err_x_mm");
    if (rtol > 0)
        printf("   | rtol %g atol %g: %7s %11s %10s", rtol, atol, "steps", "err_rel_deg",
               "err_x_mm");
    printf("\n");
    double worst_deg = 0.0, worst_mm = 0.0; /* production's, over the six */
    for (int k = 0; k < 6; k++) {
        if (k == 5) {
            if (hn_loadcase_load(stemper, &own) != HN_OK ||
                hn_input_load(hn_loadcase_input_path(own), &own_in) != HN_OK)
                die(stemper);
            b->lc = own;
            b->input = own_in;
        }
        b->case_number = k < 5 ? k + 1 : 3;
        long steps, rhs, jacs;
        double w;
        reference_run(b, &steps, &w);
        config c[2] = {
            {.name = "production", .integrator = HN_INTEGRATOR_CVODE},
            {.name = "candidate", .integrator = HN_INTEGRATOR_CVODE, .rtol = rtol, .atol = atol}};
        printf("%-40s %4d", hn_loadcase_path(b->lc), b->case_number);
        for (int j = 0; j < (rtol > 0 ? 2 : 1); j++) {
            hn_solver_production(&c[j].solver);
            hn_sim *s = run(b, &c[j], NULL, NULL);
            errors(b, s, &c[j].err_deg, &c[j].err_mm);
            counts(s, HN_INTEGRATOR_CVODE, &c[j].steps, &rhs, &jacs);
            hn_sim_free(s);
            printf("%s %7ld %11.1e %10.1e", j ? "   |                         " : "", c[j].steps,
                   c[j].err_deg, c[j].err_mm);
        }
        printf("\n");
        worst_deg = fmax(worst_deg, c[0].err_deg);
        worst_mm = fmax(worst_mm, c[0].err_mm);
    }
    bench_target("production's largest error, head angle rel. T1", worst_deg, 1, 0.01, "deg");
    bench_target("production's largest error, head x", worst_mm, 1, 0.01, "mm");
    b->lc = lc0;
    b->input = in0;
    hn_input_free(own_in);
    hn_loadcase_free(own);
}

/* --production: the five cases as hn_sim_create makes them (every
 * default), each run repeats times in a row; the best CPU time of each and
 * their sum, the figure a change to production moves (and, run under
 * `valgrind --tool=callgrind`, 5 x repeats calls of hn_sim_run to count). */
static void production_block(bench *b, int repeats)
{
    printf("production (hn_sim_create's defaults), the five cases, best CPU of %d runs each\n",
           repeats);
    printf("%4s %8s %6s\n", "case", "cpu_ms", "steps");
    double sum = 0.0;
    for (int k = 1; k <= 5; k++) {
        b->case_number = k;
        config c = {.name = "production", .integrator = HN_INTEGRATOR_CVODE};
        hn_solver_production(&c.solver);
        double best = INFINITY;
        long steps = 0, rhs, jacs;
        for (int r = 0; r < repeats; r++) {
            double cpu;
            hn_sim *s = run(b, &c, NULL, &cpu);
            counts(s, c.integrator, &steps, &rhs, &jacs);
            hn_sim_free(s);
            best = fmin(best, cpu);
        }
        printf("%4d %8.3f %6ld\n", k, 1e3 * best, steps);
        sum += best;
    }
    printf("five cases, the best of each summed: %.3f ms CPU\n", 1e3 * sum);
}

/* Issue 25's levers on issue 12's production configuration, one at a
 * time and added up, as the first two blocks do; n_levers of them. */
typedef void (*lever_fn)(config *c);

static void lever_fine_dense(config *c) { c->solver.fine_from_dense = 1; }
static void lever_schur(config *c) { c->solver.schur_solver = 1; }
static void lever_control_jacobian(config *c) { c->solver.control_jacobian = 1; }
static void lever_fine_taylor(config *c) { c->solver.fine_taylor = 1; }
static void lever_kinematic(config *c) { c->solver.kinematic_solver = 1; }
static void lever_fine_accelerations(config *c) { c->solver.fine_accelerations_only = 1; }
static void lever_fast_trig(config *c) { c->solver.fast_trig_fine = 1; }
static void lever_fused(config *c) { c->solver.fused_vector_ops = 1; }
static void lever_own_vectors(config *c) { c->solver.own_vector_ops = 1; }
/* the tolerance grid's choice (--tolerances, --accuracy): not hn_sim's
 * default (it holds the head's accuracy targets, but the fine loads' error
 * against a converged run grows 3-7 times: docs/model.md §13.7) */
static void lever_tolerances(config *c)
{
    c->rtol = 3e-5;
    c->atol = 3e-6;
}

static const struct {
    const char *name;
    lever_fn apply;
} case_levers[] = {
    {"fine loads from the dense output", lever_fine_dense},
    {"Schur-complement solver", lever_schur},
    {"controller's Jacobian without the chain", lever_control_jacobian},
    {"fine samples by each step's Taylor terms", lever_fine_taylor},
    {"controller's Newton systems reduced", lever_kinematic},
    {"fine samples' y': accelerations alone", lever_fine_accelerations},
    {"fine samples' trig by hn_sincos", lever_fast_trig},
    {"CVODE's fused vector operations", lever_fused},
    {"CVODE's vector arithmetic compiled here", lever_own_vectors},
    {"rtol 3e-5, atol 3e-6 (not the default)", lever_tolerances},
};
enum { NLEVER = sizeof case_levers / sizeof *case_levers };

static void case_block(const bench *b, int repeats)
{
    hn_solver before;
    hn_solver_production(&before);
    before.fine_from_dense = 0;
    before.schur_solver = 0;
    before.control_jacobian = 0;
    before.fine_taylor = 0;
    before.kinematic_solver = 0;
    before.fine_accelerations_only = 0;
    before.fast_trig_fine = 0;
    before.fused_vector_ops = 0;
    before.own_vector_ops = 0;
    config c[2 * NLEVER + 2];
    int nc = 0;
    c[nc++] = (config){.name = "issue 12's production (before issue 25)",
                       .integrator = HN_INTEGRATOR_CVODE,
                       .solver = before,
                       .rtol = ISSUE12_RTOL,
                       .atol = ISSUE12_ATOL};
    config sum = c[0];
    char names[2 * NLEVER][64];
    for (int k = 0; k < NLEVER; k++) { /* added one at a time */
        case_levers[k].apply(&sum);
        snprintf(names[k], sizeof names[k], "+ %s", case_levers[k].name);
        sum.name = names[k];
        c[nc++] = sum;
    }
    for (int k = 0; k < NLEVER; k++) { /* each alone */
        config one = c[0];
        case_levers[k].apply(&one);
        snprintf(names[NLEVER + k], sizeof names[NLEVER + k], "%s only", case_levers[k].name);
        one.name = names[NLEVER + k];
        c[nc++] = one;
    }
    c[nc++] = (config){.name = "production (hn_sim_create's defaults)",
                       .integrator = HN_INTEGRATOR_CVODE};
    hn_solver_production(&c[nc - 1].solver);
    printf("issue 25's levers on issue 12's production: median of %d runs each, interleaved; "
           "settling included\n",
           repeats);
    measure(b, c, nc, repeats);
    print_header();
    for (int k = 0; k < nc; k++) {
        if (k == 1 + NLEVER || k == nc - 1)
            printf("\n");
        print_line(&c[k], repeats);
    }
    bench_target("a 250 ms case, production, CPU", 1e3 * c[nc - 1].cpu[repeats / 2], 1, 1.0, "ms");
    printf("\n");
    for (int k = 0; k < nc; k++) {
        free(c[k].wall);
        free(c[k].cpu);
    }
}

/* What the production case's parts cost: the case with them taken out
 * (runs no user gets: without the 10 kHz loads there are no CFC 1000 and
 * 600 channels and no Nkm, docs/model.md §10.4). What is left when the
 * fine grid, the 1 ms rows and most steps are gone is the floor under a
 * case's time. */
static void parts_block(const bench *b, int repeats)
{
    hn_solver prod, coarse;
    hn_solver_production(&prod);
    coarse = prod;
    coarse.fine_loads = 0;
    config c[] = {
        {.name = "production", .solver = prod},
        {.name = "- the 10 kHz loads", .solver = coarse},
        {.name = "- the 10 kHz loads, rows every 10 ms", .solver = coarse, .dt_s = 0.01},
        /* the loosest of the grid that holds 0.01 deg and 0.01 mm on the five cases */
        {.name = "rtol 3e-5, atol 3e-6 - loads, 10 ms rows",
         .solver = coarse,
         .rtol = 3e-5,
         .atol = 3e-6,
         .dt_s = 0.01},
        {.name = "rtol 1e-2, atol 1e-3", .solver = prod, .rtol = 1e-2, .atol = 1e-3},
        {.name = "rtol 1e-2, atol 1e-3 - loads, 10 ms rows",
         .solver = coarse,
         .rtol = 1e-2,
         .atol = 1e-3,
         .dt_s = 0.01},
    };
    enum { NPART = sizeof c / sizeof *c };
    for (int k = 0; k < NPART; k++)
        c[k].integrator = HN_INTEGRATOR_CVODE;
    printf("what a case's parts cost: production with parts taken out (not runs a user gets); "
           "median of %d runs each, interleaved\n",
           repeats);
    measure(b, c, NPART, repeats);
    print_header();
    for (int k = 0; k < NPART; k++)
        print_line(&c[k], repeats);
    printf("\n");
    for (int k = 0; k < NPART; k++) {
        free(c[k].wall);
        free(c[k].cpu);
    }
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_speed [MODEL.yaml] [CASE] [REPEATS [--case]]   (from the source "
               "tree)\n       bench_speed MODEL.yaml --accuracy [RTOL ATOL]\n"
               "       bench_speed MODEL.yaml --production [REPEATS]\n"
               "       bench_speed MODEL.yaml CASE --tolerances\n");
    const char *path = argc > 1 ? argv[1] : "models/female35.yaml";
    int grid = argc > 3 && !strcmp(argv[3], "--tolerances");
    int case_only = argc > 4 && !strcmp(argv[4], "--case");
    int acc = argc > 2 && !strcmp(argv[2], "--accuracy");
    int production = argc > 2 && !strcmp(argv[2], "--production");
    bench b = {.case_number = argc > 2 && !acc && !production
                                ? (int)bench_count("bench_speed", "CASE", argv[2], 1, 99)
                                : 3};
    int repeats = argc > 3 && !grid && !acc
                    ? (int)bench_count("bench_speed", "REPEATS", argv[3], 1, 1001)
                : production ? 15
                             : 21;

    double t0 = hn_now_s();
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK)
        die(path);
    double t1 = hn_now_s();
    hn_loadcase *lc;
    hn_input *in;
    if (!hn_model_default_loadcase(m) ||
        hn_loadcase_load(hn_model_default_loadcase(m), &lc) != HN_OK ||
        hn_input_load(hn_loadcase_input_path(lc), &in) != HN_OK)
        die("load case");
    double t2 = hn_now_s();
    b.model = m;
    b.lc = lc;
    b.input = in;
    printf("model %s, case %d, load case %s (input %s, %zu samples%s)\n", path, b.case_number,
           hn_loadcase_path(lc), hn_input_path(in), hn_input_sample_count(in),
           hn_input_is_synthetic(in) ? ", SYNTHETIC" : "");
    printf("loading (once, not in the times below): model %.2f ms, load case and input %.2f ms\n",
           1e3 * (t1 - t0), 1e3 * (t2 - t1));
    if (acc) {
        accuracy(&b, argc > 4 ? atof(argv[3]) : 0.0, argc > 4 ? atof(argv[4]) : 0.0);
        return 0;
    }
    if (production) {
        production_block(&b, repeats);
        return 0;
    }
    reference(&b);
    if (grid) {
        tolerance_grid(&b);
        return 0;
    }

    evaluation_cost(m);
    case_block(&b, repeats);
    parts_block(&b, repeats);
    if (case_only)
        return 0;
    /* The levers, added one at a time (solver.h says what each does). */
    hn_solver base, prod;
    hn_solver_baseline(&base);
    hn_solver_production(&prod);
    hn_sim *probe;
    if (hn_sim_create(m, b.case_number, &probe) != HN_OK)
        die("hn_sim_create");
    hn_sim_free(probe);
    enum { NSTEP = 7 };
    config step[NSTEP];
    hn_solver o = base;
    const char *names[NSTEP] = {"baseline (before; rtol 1e-6, atol 1e-8)",
                                "+ one Simbody system per run",
                                "+ input evaluated once per rhs",
                                "+ structured Jacobian (Simbody's M)",
                                "+ Jacobian every 5 steps",
                                "+ settling and impact tolerances",
                                "+ planar chain (Simbody's equations in C)"};
    for (int k = 0; k < NSTEP; k++) {
        if (k == 1)
            o.one_system = 1;
        if (k == 2)
            o.input_once = 1;
        if (k == 3)
            o.structured_jacobian = 1;
        if (k == 4)
            o.jac_every = prod.jac_every;
        if (k == 5)
            o.settle_tolerance_factor = prod.settle_tolerance_factor;
        if (k == 6)
            o.dynamics = prod.dynamics;
        step[k] = (config){.name = names[k],
                           .integrator = HN_INTEGRATOR_CVODE,
                           .solver = o,
                           .rtol = k < 5 ? 1e-6 : ISSUE12_RTOL,
                           .atol = k < 5 ? 1e-8 : ISSUE12_ATOL};
    }
    /* Each lever alone on the baseline. */
    enum { NALONE = 5 };
    config alone[NALONE];
    const char *alone_names[NALONE] = {
        "baseline + one Simbody system only", "baseline + input once only",
        "baseline + structured Jacobian only", "baseline + issue 12's tolerances only",
        "baseline + planar chain only"};
    for (int k = 0; k < NALONE; k++) {
        hn_solver a = base;
        if (k == 0)
            a.one_system = 1;
        if (k == 1)
            a.input_once = 1;
        if (k == 2)
            a.structured_jacobian = 1;
        if (k == 4)
            a.dynamics = prod.dynamics;
        alone[k] = (config){.name = alone_names[k], .integrator = HN_INTEGRATOR_CVODE, .solver = a};
        if (k != 3) {
            alone[k].rtol = 1e-6;
            alone[k].atol = 1e-8;
        } else {
            alone[k].solver.settle_tolerance_factor = prod.settle_tolerance_factor;
            alone[k].rtol = ISSUE12_RTOL;
            alone[k].atol = ISSUE12_ATOL;
        }
    }
    config last[2] = {
        {.name = "RKM cross-check (accuracy 1e-6)",
         .integrator = HN_INTEGRATOR_RKM,
         .rtol = 1e-6,
         .atol = 1e-8,
         .solver = base},
        {.name = "production (hn_sim_create's defaults)",
         .integrator = HN_INTEGRATOR_CVODE,
         .solver = prod},
    };
    enum { NALL = NSTEP + NALONE + 2 };
    config all[NALL];
    memcpy(all, step, sizeof step);
    memcpy(all + NSTEP, alone, sizeof alone);
    memcpy(all + NSTEP + NALONE, last, sizeof last);
    /* RKM refuses a run with control: that line is left out (a note says so) */
    const int rkm = run_control(&b) == HN_CONTROL_NONE, nall = rkm ? NALL : NALL - 1;
    if (!rkm)
        all[NALL - 2] = all[NALL - 1];
    printf("median of %d runs each, interleaved; settling included in every column\n", repeats);
    measure(&b, all, nall, repeats);
    print_header();
    for (int k = 0; k < NSTEP; k++)
        print_line(&all[k], repeats);
    printf("\n");
    for (int k = NSTEP; k < NSTEP + NALONE; k++)
        print_line(&all[k], repeats);
    printf("\n");
    if (!rkm)
        printf("RKM cross-check: skipped (control %s: --integrator rkm refuses it, \"not yet\")\n",
               hn_control_mode_name(run_control(&b)));
    for (int k = NSTEP + NALONE; k < nall; k++)
        print_line(&all[k], repeats);
    const config *pc = &all[nall - 1];
    double base_ms = 1e3 * all[0].wall[repeats / 2], prod_ms = 1e3 * pc->wall[repeats / 2];
    printf("\nproduction: %.2f ms per case (wall; %.2f ms CPU), %.1fx faster than the baseline",
           prod_ms, 1e3 * pc->cpu[repeats / 2], base_ms / prod_ms);
    if (rkm)
        printf(", %.1fx faster than RKM", 1e3 * all[NALL - 2].wall[repeats / 2] / prod_ms);
    printf("; %.0fx faster than the paper's ~35 s\n", 35e3 / prod_ms);
    for (int k = 0; k < nall; k++) {
        free(all[k].wall);
        free(all[k].cpu);
    }
    free(b.ref_rel);
    free(b.ref_x);
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
    return 0;
}
