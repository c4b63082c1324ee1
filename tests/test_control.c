/* test_control.c - the active neck (docs/model.md §17): postural control
 * holds the initial posture with T1 at rest (head angle, load on T1 against
 * the weight of head and neck), the passive neck falls; control none is the
 * paper's model bit for bit; the reflex's activation against the analytic
 * solution of the first-order law; the chain against Simbody's system with
 * the controller on; the plugin's saved state with the controller's states;
 * the model-file, load-case and ABI checks. */
#include "testutil.h"
#include "model/channels.h"
#include "model/control.h"
#include "model/dynamics.h"
#include "model/internal.h"
#include "model/neck.h"
#include "plugin/headneck_plugin.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ACTIVE HN_SOURCE_DIR "/models/female35_active.yaml"
#define PAPER HN_SOURCE_DIR "/models/female35.yaml"

static hn_model *active, *paper;
static char rest_lc[512];

/* T1 upright and at rest for 6 s, the settled posture: an input of zeros. */
static int setup(void **state)
{
    hn_test_dir_setup(state);
    active = hn_test_load_model(ACTIVE);
    paper = hn_test_load_model(PAPER);
    char path[512];
    snprintf(path, sizeof path, "%s/rest_t1.csv", hn_test_dir);
    hn_test_write(path, "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n"
                        "0,0,0,0,0\n6000,0,0,0,0\n");
    snprintf(rest_lc, sizeof rest_lc, "%s/rest.yaml", hn_test_dir);
    hn_test_write(rest_lc, "name: at_rest\ninput: rest_t1.csv\nsled_initial_velocity_kmh: 0\n"
                           "rail_angle_deg: 0\nposture: settle\ndamping: passive\n");
    return active && paper ? 0 : -1;
}

static int teardown(void **state)
{
    hn_model_free(active);
    hn_model_free(paper);
    return hn_test_dir_teardown(state);
}

/* A run of case 3 of model m under load case lc (NULL: the model's) with
 * control mode, duration_s, output every dt_s; NULL on failure (printed). */
static hn_sim *run(const hn_model *m, const char *lc_path, hn_control_mode mode, double duration_s,
                   double dt_s, hn_dynamics dyn, hn_loadcase **lc)
{
    hn_sim *sim = NULL;
    *lc = NULL;
    hn_status st = hn_sim_create(m, 3, &sim);
    if (st == HN_OK && lc_path && (st = hn_loadcase_load(lc_path, lc)) == HN_OK)
        st = hn_sim_set_loadcase(sim, *lc);
    if (st == HN_OK)
        st = hn_sim_set_control(sim, mode);
    if (st == HN_OK)
        st = hn_sim_set_duration(sim, duration_s);
    if (st == HN_OK)
        st = hn_sim_set_output_interval(sim, dt_s);
    if (st == HN_OK)
        st = hn_sim_set_dynamics(sim, dyn);
    if (st == HN_OK)
        st = hn_sim_run(sim);
    if (st != HN_OK) {
        print_message("run: %s\n", hn_last_error());
        hn_sim_free(sim);
        hn_loadcase_free(*lc);
        *lc = NULL;
        return NULL;
    }
    return sim;
}

static double max_abs(const double *v, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, fabs(v[i]));
    return m;
}

/* --control posture, T1 at rest, gravity on, 5 s: the head angle relative
 * to T1 changes by less than 1°; without control the head falls (the
 * issue's 42° in 250 ms). */
static void test_posture_holds_at_rest(void **state)
{
    (void)state;
    hn_loadcase *lc;
    hn_sim *sim = run(active, rest_lc, HN_CONTROL_POSTURE, 5.0, 0.01, HN_DYNAMICS_CHAIN, &lc);
    assert_non_null(sim);
    const double *rel = hn_sim_channel(sim, hn_channel_name(HN_CH_HEAD_REL_T1));
    size_t n = hn_sim_row_count(sim);
    assert_int_equal(n, 501);
    double drift = max_abs(rel, n);
    print_message(
        "  posture, at rest: largest change of the head angle rel. T1 over 5 s %.3g deg\n", drift);
    assert_true(drift < 1.0);
    /* the activation channels are there and the tone is not zero */
    assert_non_null(hn_sim_channel(sim, "activation"));
    assert_non_null(hn_sim_channel(sim, "c7t1_active_Nm"));
    assert_true(fabs(hn_sim_channel(sim, "c7t1_active_Nm")[0]) > 0.1);
    hn_sim_free(sim);
    hn_loadcase_free(lc);

    sim = run(active, rest_lc, HN_CONTROL_NONE, 0.25, 0.001, HN_DYNAMICS_CHAIN, &lc);
    assert_non_null(sim);
    rel = hn_sim_channel(sim, hn_channel_name(HN_CH_HEAD_REL_T1));
    n = hn_sim_row_count(sim);
    print_message("  none, at rest: the head falls %.2f deg in 250 ms\n", fabs(rel[n - 1]));
    assert_true(fabs(rel[n - 1]) > 30.0);
    assert_null(hn_sim_channel(sim, "activation")); /* no control: no such column */
    hn_sim_free(sim);
    hn_loadcase_free(lc);
}

/* A neck stepped with T1 at rest (1 ms steps) from its settled posture,
 * perturbed by a head rate of rate0 rad/s at C0/C1; after t_end the head
 * angle change (deg), the largest change on the way and the load on T1. */
static void rest_steps(hn_control_mode mode, double rate0, double t_end, double *drift,
                       double *worst, double load[3])
{
    hn_neck *neck = NULL;
    hn_loadcase *lc = NULL;
    assert_int_equal(hn_neck_create(active, 3, &neck), HN_OK);
    assert_int_equal(hn_loadcase_load(rest_lc, &lc), HN_OK);
    assert_int_equal(hn_neck_set_loadcase(neck, lc), HN_OK);
    assert_int_equal(hn_neck_set_control(neck, mode), HN_OK);
    double q[HN_MAX_BODIES], u[HN_MAX_BODIES] = {0};
    assert_int_equal(hn_neck_prepare(neck), HN_OK);
    assert_int_equal(hn_neck_initial_joints(neck, q, HN_MAX_BODIES), HN_OK);
    u[active->nbody - 1] = rate0;
    assert_int_equal(hn_neck_set_initial_joints(neck, q, u), HN_OK);
    hn_neck_t1 t1 = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const double g[2] = {0.0, -9.81};
    assert_int_equal(hn_neck_start(neck, 0.0, &t1, g), HN_OK);
    hn_neck_output o;
    assert_int_equal(hn_neck_output_get(neck, &o), HN_OK);
    double phi0 = o.head_rel_t1_flexion_rad;
    *worst = 0.0;
    long steps = lround(t_end / 1e-3);
    for (long k = 1; k <= steps; k++) {
        assert_int_equal(hn_neck_step(neck, k * 1e-3, &t1, g), HN_OK);
        assert_int_equal(hn_neck_output_get(neck, &o), HN_OK);
        *worst = fmax(*worst, fabs(o.head_rel_t1_flexion_rad - phi0) / HN_DEG);
    }
    *drift = (o.head_rel_t1_flexion_rad - phi0) / HN_DEG;
    memcpy(load, o.t1_load, 3 * sizeof *load);
    hn_neck_free(neck);
    hn_loadcase_free(lc);
}

/* The weight of head and neck, N. */
static double weight(const hn_model *m)
{
    double mass = 0.0;
    for (int k = 0; k < m->nbody; k++)
        mass += m->body[k].mass_kg;
    return mass * 9.81;
}

/* The neck held by the controller: the load on T1 settles to the weight of
 * head and neck within 1 % (fz; fx to 1 % of it), the head angle within 1°
 * over 5 s, also after a push (0.5 rad/s of head rate at the start). */
static void test_posture_t1_load_settles(void **state)
{
    (void)state;
    double drift, worst, load[3], W = weight(active);
    rest_steps(HN_CONTROL_POSTURE, 0.0, 5.0, &drift, &worst, load);
    print_message("  posture at rest, 5 s: head angle change %.3g deg (largest %.3g), T1 load "
                  "fx %.4f fz %.4f N (weight %.4f N: error %.3g %%)\n",
                  drift, worst, load[0], load[1], W, 100.0 * fabs(-load[1] - W) / W);
    assert_true(worst < 1.0);
    assert_true(fabs(-load[1] - W) <= 0.01 * W);
    assert_true(fabs(load[0]) <= 0.01 * W);
    rest_steps(HN_CONTROL_POSTURE, 0.5, 5.0, &drift, &worst, load);
    print_message("  posture after a 0.5 rad/s push: head angle change at 5 s %.3g deg (largest "
                  "%.3g on the way), T1 load fz %.4f N (error %.3g %%)\n",
                  drift, worst, load[1], 100.0 * fabs(-load[1] - W) / W);
    assert_true(fabs(drift) < 1.0);
    assert_true(fabs(-load[1] - W) <= 0.01 * W);
    /* the passive neck: the head falls */
    rest_steps(HN_CONTROL_NONE, 0.0, 0.25, &drift, &worst, load);
    print_message("  none at rest: head angle change in 250 ms %.2f deg\n", drift);
    assert_true(drift > 30.0);
}

/* control none is the paper's model: female35.yaml with female35_active's
 * control block, run without control, gives the paper file's five cases
 * bit for bit (the control block changes nothing until it runs). The
 * female35_active.yaml itself has the per-level neck (docs/model.md §4.6). */
static hn_model *paper_with_control(void)
{
    char *paper_text = hn_test_slurp(PAPER), *active_text = hn_test_slurp(ACTIVE);
    assert_non_null(paper_text);
    assert_non_null(active_text);
    const char *block = strstr(active_text, "\ncontrol:\n");
    assert_non_null(block);
    char path[600];
    snprintf(path, sizeof path, "%s/paper_with_control.yaml", hn_test_dir);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    const char *dl = strstr(paper_text, "\ndefault_loadcase:");
    assert_non_null(dl);
    fwrite(paper_text, 1, (size_t)(dl + 1 - paper_text), fp);
    fprintf(fp, "default_loadcase: %s/models/loadcases/jari_synthetic.yaml\n", HN_SOURCE_DIR);
    fputs(strchr(dl + 1, '\n') + 1, fp);
    fputs(block, fp);
    fclose(fp);
    free(paper_text);
    free(active_text);
    return hn_test_load_model(path);
}

static void test_none_is_the_paper(void **state)
{
    (void)state;
    hn_model *with = paper_with_control();
    assert_non_null(with);
    for (int kase = 1; kase <= 5; kase++) {
        hn_sim *a = NULL, *b = NULL;
        assert_int_equal(hn_sim_create(with, kase, &a), HN_OK);
        assert_int_equal(hn_sim_create(paper, kase, &b), HN_OK);
        assert_int_equal(hn_sim_set_control(a, HN_CONTROL_NONE), HN_OK);
        assert_int_equal(hn_sim_control(b), HN_CONTROL_NONE);
        assert_int_equal(hn_sim_run(a), HN_OK);
        assert_int_equal(hn_sim_run(b), HN_OK);
        assert_int_equal(hn_sim_channel_count(a), hn_sim_channel_count(b));
        size_t n = hn_sim_row_count(a);
        assert_int_equal(n, hn_sim_row_count(b));
        for (int c = 0; c < hn_sim_channel_count(a); c++) {
            const char *name = hn_sim_channel_name(a, c);
            const double *x = hn_sim_channel(a, name), *y = hn_sim_channel(b, name);
            assert_non_null(y);
            for (size_t i = 0; i < n; i++)
                if (!(isnan(x[i]) && isnan(y[i])))
                    assert_memory_equal(&x[i], &y[i], sizeof x[i]);
        }
        hn_sim_free(a);
        hn_sim_free(b);
    }
    hn_model_free(with);
}

/* The reflex's activation: 0 before onset + delay, then the first-order
 * law's solution a = ε (1 - exp(-(t - t_s)/τ_act)); the onset found here
 * from the input's samples (first |a_T1| >= the threshold, linear between). */
static void test_reflex_activation_analytic(void **state)
{
    (void)state;
    hn_loadcase *lc;
    hn_sim *sim = run(active, NULL, HN_CONTROL_POSTURE_REFLEX, 0.25, 0.001, HN_DYNAMICS_CHAIN, &lc);
    assert_non_null(sim);
    hn_loadcase *dl = NULL;
    hn_input *in = NULL;
    assert_int_equal(hn_loadcase_load(active->default_loadcase, &dl), HN_OK);
    assert_int_equal(hn_input_load(hn_loadcase_input_path(dl), &in), HN_OK);
    const hn_control_params *p = &active->control;
    double t_on = NAN, t0 = 0, a0 = 0;
    for (size_t i = 0; i < hn_input_sample_count(in) && isnan(t_on); i++) {
        hn_input_sample v;
        hn_input_sample_get(in, i, &v);
        double a = sqrt(v.t1_ax_mps2 * v.t1_ax_mps2 + v.t1_az_mps2 * v.t1_az_mps2);
        if (i > 0 && a0 < p->onset_threshold_mps2 && a >= p->onset_threshold_mps2)
            t_on = t0 + (v.t_s - t0) * (p->onset_threshold_mps2 - a0) / (a - a0);
        t0 = v.t_s;
        a0 = a;
    }
    assert_false(isnan(t_on));
    double ts = t_on + p->reflex_delay_s;
    print_message("  onset of T1's acceleration %.3f ms, reflex from %.3f ms\n", t_on * 1e3,
                  ts * 1e3);
    const double *t = hn_sim_channel(sim, HN_TIME_COLUMN), *a = hn_sim_channel(sim, "activation");
    assert_non_null(a);
    double worst = 0.0;
    for (size_t i = 0; i < hn_sim_row_count(sim); i++) {
        double ti = t[i] * 1e-3;
        double exact =
            ti < ts ? 0.0 : p->reflex_excitation * (1.0 - exp(-(ti - ts) / p->tau_act_s));
        if (ti < ts)
            assert_true(a[i] == 0.0);
        worst = fmax(worst, fabs(a[i] - exact));
    }
    print_message("  activation against the analytic solution: largest difference %.3g\n", worst);
    assert_true(worst < 1e-4);
    assert_near(a[hn_sim_row_count(sim) - 1], p->reflex_excitation, 1e-4);
    hn_input_free(in);
    hn_loadcase_free(dl);
    hn_sim_free(sim);
    hn_loadcase_free(lc);
}

/* The chain and Simbody's system with the controller on: the load-time
 * check's figure, and whole runs of posture+reflex on each. */
static void test_chain_simbody_with_control(void **state)
{
    (void)state;
    hn_dyn_params p = {.stiffness_scale = 0.65, .stop_damping_factor = 1.0};
    double diff = 1.0;
    assert_int_equal(hn_dyn_check_chain(active, NULL, &p, 32, &diff), HN_OK);
    print_message("  chain vs Simbody at 32 states (16 with the controller): %.3g relative\n",
                  diff);
    assert_true(diff <= 1e-9);
    hn_loadcase *la, *lb;
    hn_sim *a = run(active, NULL, HN_CONTROL_POSTURE_REFLEX, 0.25, 0.001, HN_DYNAMICS_CHAIN, &la);
    hn_sim *b = run(active, NULL, HN_CONTROL_POSTURE_REFLEX, 0.25, 0.001, HN_DYNAMICS_SIMBODY, &lb);
    assert_non_null(a);
    assert_non_null(b);
    const char *ch[] = {"head_rel_t1_deg", "activation", "activation_ext", "c7t1_active_Nm"};
    for (int k = 0; k < 4; k++) {
        const double *x = hn_sim_channel(a, ch[k]), *y = hn_sim_channel(b, ch[k]);
        double d = 0.0, scale = max_abs(y, hn_sim_row_count(b));
        for (size_t i = 0; i < hn_sim_row_count(a); i++)
            d = fmax(d, fabs(x[i] - y[i]));
        print_message("  %s: chain vs Simbody run %.3g (largest value %.3g)\n", ch[k], d, scale);
        assert_true(d <= 1e-3 * fmax(scale, 1e-3));
    }
    hn_sim_free(a);
    hn_sim_free(b);
}

/* Case 3 of the active model under load case lc_path (NULL: the model's)
 * with mode, integrator integ at rtol (atol rtol/100), duration_s, output
 * every dt_s. */
static hn_sim *run_integ(const char *lc_path, hn_control_mode mode, hn_integrator integ,
                         double rtol, double duration_s, double dt_s, hn_loadcase **lc)
{
    hn_sim *sim = NULL;
    *lc = NULL;
    assert_int_equal(hn_sim_create(active, 3, &sim), HN_OK);
    if (lc_path) {
        assert_int_equal(hn_loadcase_load(lc_path, lc), HN_OK);
        assert_int_equal(hn_sim_set_loadcase(sim, *lc), HN_OK);
    }
    assert_int_equal(hn_sim_set_control(sim, mode), HN_OK);
    assert_int_equal(hn_sim_set_integrator(sim, integ), HN_OK);
    assert_int_equal(hn_sim_set_tolerances(sim, rtol, rtol * 1e-2), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, duration_s), HN_OK);
    assert_int_equal(hn_sim_set_output_interval(sim, dt_s), HN_OK);
    if (hn_sim_run(sim) != HN_OK)
        fail_msg("%s: %s", integ == HN_INTEGRATOR_RKM ? "rkm" : "cvode", hn_last_error());
    return sim;
}

/* The largest difference of a channel between two runs. */
static double channel_diff(const hn_sim *a, const hn_sim *b, const char *name)
{
    const double *x = hn_sim_channel(a, name), *y = hn_sim_channel(b, name);
    assert_non_null(x);
    assert_non_null(y);
    assert_int_equal(hn_sim_row_count(a), hn_sim_row_count(b));
    double d = 0.0;
    for (size_t i = 0; i < hn_sim_row_count(a); i++)
        d = fmax(d, fabs(x[i] - y[i]));
    return d;
}

/* --integrator rkm with the controller: its states in Simbody's system,
 * integrated by RungeKuttaMerson, against CVODE on the chain. Two
 * integrators each at a local tolerance of 1e-9 (RKM) and 1e-10 (CVODE)
 * leave a global error of order 1e-7 rad on angles of order 1 rad over
 * 250 ms (6e-6 deg): the bound, 1e-4 deg, is about fifteen times that,
 * and ten times tighter than the passive cross-check's (test_simulate:
 * 1e-3 deg at the same tolerances); a wrong sign or a missing term of the
 * controller moves the head by degrees. A controller that
 * RKM did not integrate (its states held at 0) would leave the flexors'
 * activation at 0 against CVODE's 0.6. */
static void test_rkm_with_control(void **state)
{
    (void)state;
    const hn_control_mode modes[] = {HN_CONTROL_POSTURE, HN_CONTROL_POSTURE_REFLEX};
    for (int k = 0; k < 2; k++) {
        hn_loadcase *la, *lb;
        hn_sim *a = run_integ(NULL, modes[k], HN_INTEGRATOR_CVODE, 1e-10, 0.25, 0.001, &la);
        hn_sim *b = run_integ(NULL, modes[k], HN_INTEGRATOR_RKM, 1e-9, 0.25, 0.001, &lb);
        double d_deg = channel_diff(a, b, "head_rel_t1_deg");
        double d_flex = channel_diff(a, b, "activation_flex");
        double d_ref = channel_diff(a, b, "activation");
        double peak_flex = max_abs(hn_sim_channel(a, "activation_flex"), hn_sim_row_count(a));
        print_message("  case 3, %s: |CVODE - RKM| head rel. T1 %.3g deg, activations flexors "
                      "%.3g (peak %.3g), reflex %.3g\n",
                      hn_control_mode_name(modes[k]), d_deg, d_flex, peak_flex, d_ref);
        assert_true(peak_flex > 0.1);
        assert_true(d_deg < 1e-4);
        assert_true(d_flex < 1e-5 && d_ref < 1e-5);
        hn_sim_free(a);
        hn_sim_free(b);
    }
    /* at rest, posture, 1 s at RKM's default accuracy: the head holds */
    hn_loadcase *la, *lb;
    hn_sim *a = run_integ(rest_lc, HN_CONTROL_POSTURE, HN_INTEGRATOR_CVODE, 1e-5, 1.0, 0.01, &la);
    hn_sim *b = run_integ(rest_lc, HN_CONTROL_POSTURE, HN_INTEGRATOR_RKM, 1e-5, 1.0, 0.01, &lb);
    double drift = max_abs(hn_sim_channel(b, "head_rel_t1_deg"), hn_sim_row_count(b));
    double d_deg = channel_diff(a, b, "head_rel_t1_deg");
    print_message("  at rest, posture, 1 s: RKM's head angle change %.3g deg, |CVODE - RKM| "
                  "%.3g deg\n",
                  drift, d_deg);
    assert_true(drift < 1e-3 && d_deg < 1e-3);
    hn_sim_free(a);
    hn_sim_free(b);
    hn_loadcase_free(la);
    hn_loadcase_free(lb);
}

/* The reflex's excitation steps on at its start, a breakpoint where the
 * integration stops and starts afresh. The step that ends there must see
 * the excitation off (hn_ode.has_jump): seen on, the activation starts a
 * share of that step early, 4.8e-5 above the converged run's just after
 * the start at the production tolerances, and the chain and Simbody's
 * system, whose last steps differ, disagreed by as much. At the
 * production tolerances the first 5 ms after the start are now within
 * 1e-6 of an rtol 1e-11 run, on the chain and on Simbody's system. */
static void test_reflex_starts_on_time(void **state)
{
    (void)state;
    hn_loadcase *lr, *la, *lb;
    hn_sim *ref =
        run_integ(NULL, HN_CONTROL_POSTURE_REFLEX, HN_INTEGRATOR_CVODE, 1e-11, 0.25, 0.001, &lr);
    hn_sim *a = run(active, NULL, HN_CONTROL_POSTURE_REFLEX, 0.25, 0.001, HN_DYNAMICS_CHAIN, &la);
    hn_sim *b = run(active, NULL, HN_CONTROL_POSTURE_REFLEX, 0.25, 0.001, HN_DYNAMICS_SIMBODY, &lb);
    assert_non_null(a);
    assert_non_null(b);
    const double *r = hn_sim_channel(ref, "activation"), *x = hn_sim_channel(a, "activation"),
                 *y = hn_sim_channel(b, "activation");
    size_t n = hn_sim_row_count(ref), on = 0;
    while (on < n && r[on] == 0.0)
        on++;
    assert_true(on > 10 && on + 5 < n); /* the reflex starts inside the run */
    assert_true(x[on - 1] == 0.0 && y[on - 1] == 0.0);
    double dx = 0.0, dy = 0.0;
    for (size_t i = on; i < on + 5; i++) {
        dx = fmax(dx, fabs(x[i] - r[i]));
        dy = fmax(dy, fabs(y[i] - r[i]));
    }
    print_message("  reflex from row %zu (activation %.4g there): 5 ms on, the chain %.3g and "
                  "Simbody's system %.3g from rtol 1e-11\n",
                  on, r[on], dx, dy);
    assert_true(r[on] > 1e-3);
    assert_true(dx < 1e-6 && dy < 1e-6);
    hn_sim_free(ref);
    hn_sim_free(a);
    hn_sim_free(b);
    hn_loadcase_free(lr);
    hn_loadcase_free(la);
    hn_loadcase_free(lb);
}

/* headneck.h's controller (for a host's own integrator) is control.c's:
 * the same torques, rates and damping at a state; the onset rule linear
 * between the samples given; refused without a control block. */
static void test_public_controller(void **state)
{
    (void)state;
    hn_controller *pc = NULL;
    assert_int_equal(hn_controller_create(paper, HN_CONTROL_DEFAULT, &pc), HN_ERR_ARG);
    assert_int_equal(hn_controller_create(paper, HN_CONTROL_POSTURE, &pc), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "control block"));
    assert_int_equal(hn_model_control_mode(active), HN_CONTROL_POSTURE_REFLEX);
    assert_true(hn_model_has_control(active) && !hn_model_has_control(paper));
    assert_int_equal(hn_controller_create(active, HN_CONTROL_DEFAULT, &pc), HN_OK);
    assert_int_equal(hn_controller_mode(pc), HN_CONTROL_POSTURE_REFLEX);
    const int n = hn_model_joint_count(active);
    hn_control c;
    assert_int_equal(hn_control_init(&c, active, HN_CONTROL_POSTURE_REFLEX, n), HN_OK);
    double q[HN_MAX_BODIES], tone[HN_MAX_BODIES], y[HN_MAX_STATE];
    for (int j = 0; j < n; j++) {
        q[j] = 0.01 * (j + 1);
        tone[j] = 0.3 * j - 1.0;
        c.tone_Nm[j] = tone[j];
        c.phi0_rad += q[j];
    }
    assert_int_equal(hn_controller_hold(pc, q, tone, n), HN_OK);
    assert_int_equal(hn_controller_hold(pc, q, tone, n - 1), HN_ERR_ARG);
    /* T1's acceleration 0 at 0 s, 4 m/s² at 10 ms: the threshold (2) at 5 ms */
    assert_true(isinf(hn_controller_reflex_start(pc)));
    assert_int_equal(hn_controller_t1_acceleration(pc, 0.0, 0.0), HN_OK);
    assert_int_equal(hn_controller_t1_acceleration(pc, 0.010, 4.0), HN_OK);
    assert_int_equal(hn_controller_t1_acceleration(pc, 0.005, 4.0), HN_ERR_ARG); /* back in time */
    double on = hn_control_onset(&c.p, 0.0, 0.0, 0.010, 4.0);
    c.reflex_start_s = on + c.p.reflex_delay_s;
    assert_true(hn_controller_reflex_start(pc) == c.reflex_start_s);
    print_message(
        "  public controller: reflex from %.3f ms (threshold %.1f m/s^2, delay %.0f ms)\n",
        hn_controller_reflex_start(pc) * 1e3, c.p.onset_threshold_mps2, c.p.reflex_delay_s * 1e3);
    for (int i = 0; i < 2 * n + HN_CONTROL_STATES; i++)
        y[i] = i < n ? 0.02 * i : i < 2 * n ? 0.5 - 0.1 * (i - n) : 0.1 * (i - 2 * n + 1);
    y[2 * n + HN_CTL_ACT_REFLEX] = 0.1; /* below the reflex's excitation */
    for (int k = 0; k < 2; k++) {
        double t = k ? 0.2 : 0.01; /* before and after the reflex's start */
        double torque[HN_MAX_BODIES], zdot[HN_CONTROLLER_STATES], cd;
        assert_int_equal(hn_controller_eval(pc, t, y, 0.47, torque, zdot, &cd), HN_OK);
        hn_control_out o;
        hn_control_eval(&c, t, y, &o);
        for (int j = 0; j < n; j++)
            assert_true(torque[j] == o.torque_Nm[j]);
        for (int i = 0; i < HN_CONTROL_STATES; i++)
            assert_true(zdot[i] == o.xdot[i]);
        assert_true(cd == hn_control_damping(&c, y, 0.47));
        if (k)
            assert_true(zdot[HN_CTL_ACT_REFLEX] > 0.0); /* the reflex excites */
        else
            assert_true(zdot[HN_CTL_ACT_REFLEX] < 0.0); /* not yet: a_r decays */
    }
    hn_controller_free(pc);
}

/* A neck of the active model on the default load case's T1 (prescribed),
 * posture+reflex, 1 ms steps from start for `steps` steps. */
static void drive(hn_neck *neck, const hn_loadcase *lc, const hn_input *in, int k0, int steps,
                  double *rel)
{
    const double g[2] = {0.0, -9.81};
    for (int k = k0; k < k0 + steps; k++) {
        hn_prescribed_t1 pt;
        assert_int_equal(hn_neck_prescribed_t1(active, lc, in, (k + 1) * 1e-3, &pt), HN_OK);
        assert_int_equal(hn_neck_step(neck, (k + 1) * 1e-3, &pt.t1, g), HN_OK);
        hn_neck_output o;
        assert_int_equal(hn_neck_output_get(neck, &o), HN_OK);
        rel[k - k0] = o.head_rel_t1_flexion_rad + o.activation;
    }
}

/* Save at 60 ms (before the reflex), continue, restore, continue: identical
 * bit for bit, also into a fresh neck. */
static void test_saved_state_with_control(void **state)
{
    (void)state;
    hn_loadcase *lc = NULL;
    hn_input *in = NULL;
    assert_int_equal(hn_loadcase_load(active->default_loadcase, &lc), HN_OK);
    assert_int_equal(hn_input_load(hn_loadcase_input_path(lc), &in), HN_OK);
    hn_neck *neck = NULL, *fresh = NULL;
    assert_int_equal(hn_neck_create(active, 3, &neck), HN_OK);
    assert_int_equal(hn_neck_set_loadcase(neck, lc), HN_OK);
    assert_int_equal(hn_neck_set_control(neck, HN_CONTROL_POSTURE_REFLEX), HN_OK);
    hn_prescribed_t1 pt;
    assert_int_equal(hn_neck_prescribed_t1(active, lc, in, 0.0, &pt), HN_OK);
    const double g[2] = {0.0, -9.81};
    assert_int_equal(hn_neck_start(neck, 0.0, &pt.t1, g), HN_OK);
    double r1[120], r2[120], r3[120], pre[60];
    drive(neck, lc, in, 0, 60, pre);
    size_t size = hn_neck_state_size(neck);
    void *buf = malloc(size);
    assert_int_equal(hn_neck_state_save(neck, buf, size), HN_OK);
    drive(neck, lc, in, 60, 120, r1);
    assert_int_equal(hn_neck_state_restore(neck, buf, size), HN_OK);
    drive(neck, lc, in, 60, 120, r2);
    assert_memory_equal(r1, r2, sizeof r1);
    assert_true(r1[119] - pre[59] != 0.0);
    assert_int_equal(hn_neck_create(active, 3, &fresh), HN_OK);
    assert_int_equal(hn_neck_set_loadcase(fresh, lc), HN_OK);
    assert_int_equal(hn_neck_set_control(fresh, HN_CONTROL_POSTURE_REFLEX), HN_OK);
    assert_int_equal(hn_neck_state_restore(fresh, buf, size), HN_OK);
    drive(fresh, lc, in, 60, 120, r3);
    assert_memory_equal(r1, r3, sizeof r1);
    hn_neck_output o;
    assert_int_equal(hn_neck_output_get(neck, &o), HN_OK);
    print_message("  activation at 180 ms %.4f (the reflex ran inside the replay)\n", o.activation);
    assert_true(o.activation > 0.1);
    /* a neck of another control mode refuses the state */
    hn_neck *other = NULL;
    assert_int_equal(hn_neck_create(active, 3, &other), HN_OK);
    assert_int_equal(hn_neck_set_control(other, HN_CONTROL_NONE), HN_OK);
    assert_int_equal(hn_neck_start(other, 0.0, &pt.t1, g), HN_OK);
    assert_int_equal(hn_neck_state_restore(other, buf, size), HN_ERR_ARG);
    hn_neck_free(other);
    free(buf);
    hn_neck_free(neck);
    hn_neck_free(fresh);
    hn_input_free(in);
    hn_loadcase_free(lc);
}

/* The C ABI: hnp_neck_set_control's checks, hnp_neck_activation. */
static void test_abi(void **state)
{
    (void)state;
    hnp_neck *n = NULL;
    assert_int_equal(hnp_neck_create(ACTIVE, 3, &n), HNP_OK);
    assert_int_equal(hnp_neck_set_control(n, "reflexes"), HNP_ERR_ARGUMENT);
    assert_non_null(strstr(hnp_neck_error(n), "'reflexes'"));
    assert_non_null(strstr(hnp_neck_error(n), "hnp_neck_set_control"));
    assert_int_equal(hnp_neck_set_control(n, NULL), HNP_ERR_ARGUMENT);
    double a = -1.0;
    assert_int_equal(hnp_neck_activation(n, &a), HNP_ERR_ORDER);
    assert_int_equal(hnp_neck_set_control(n, "posture+reflex"), HNP_OK);
    hnp_t1 t1;
    memset(&t1, 0, sizeof t1);
    const double g[2] = {0.0, -9.81};
    assert_int_equal(hnp_neck_start(n, 0.0, &t1, g, NULL), HNP_OK);
    assert_int_equal(hnp_neck_set_control(n, "none"), HNP_ERR_ORDER);
    assert_int_equal(hnp_neck_activation(n, NULL), HNP_ERR_ARGUMENT);
    assert_int_equal(hnp_neck_activation(n, &a), HNP_OK);
    assert_true(a == 0.0); /* T1 at rest: no onset, no reflex */
    hnp_neck_free(n);
    /* the paper's model has no control block */
    assert_int_equal(hnp_neck_create(PAPER, 3, &n), HNP_OK);
    assert_int_equal(hnp_neck_set_control(n, "posture"), HNP_ERR_ARGUMENT);
    assert_non_null(strstr(hnp_neck_error(n), "control block"));
    assert_int_equal(hnp_neck_set_control(n, "none"), HNP_OK);
    hnp_neck_free(n);
}

/* The model file's control block, the load case's control and the
 * precedence: command line (hn_sim_set_control) > load case > model file. */
static void test_files_and_precedence(void **state)
{
    (void)state;
    char *text = hn_test_slurp(ACTIVE), path[512], lcp[512];
    char *at = strstr(text, "mode: posture+reflex");
    assert_non_null(at);
    size_t len = strlen(text);
    char *bad = malloc(len + 16);
    memcpy(bad, text, (size_t)(at - text));
    sprintf(bad + (at - text), "mode: reflexes%s", at + strlen("mode: posture+reflex"));
    snprintf(path, sizeof path, "%s/bad_mode.yaml", hn_test_dir);
    hn_test_write(path, bad);
    hn_model *m = NULL;
    assert_int_equal(hn_model_load(path, &m), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "control.mode"));
    assert_non_null(strstr(hn_last_error(), "'reflexes'"));
    free(bad);
    free(text);
    assert_int_equal(active->control.mode, HN_CONTROL_POSTURE_REFLEX);
    snprintf(lcp, sizeof lcp, "%s/rest_posture.yaml", hn_test_dir);
    hn_test_write(lcp, "name: at_rest\ninput: rest_t1.csv\nsled_initial_velocity_kmh: 0\n"
                       "rail_angle_deg: 0\nposture: settle\ndamping: passive\ncontrol: posture\n");
    hn_loadcase *lc = NULL;
    assert_int_equal(hn_loadcase_load(lcp, &lc), HN_OK);
    hn_sim *sim = NULL;
    assert_int_equal(hn_sim_create(active, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_control(sim), HN_CONTROL_POSTURE_REFLEX); /* the model file's */
    assert_int_equal(hn_sim_set_loadcase(sim, lc), HN_OK);
    assert_int_equal(hn_sim_control(sim), HN_CONTROL_POSTURE); /* the load case's */
    assert_int_equal(hn_sim_set_control(sim, HN_CONTROL_NONE), HN_OK);
    assert_int_equal(hn_sim_control(sim), HN_CONTROL_NONE); /* the caller's */
    assert_int_equal(hn_sim_set_control(sim, (hn_control_mode)7), HN_ERR_ARG);
    assert_int_equal(hn_sim_set_control(sim, HN_CONTROL_POSTURE), HN_OK);
    hn_sim_free(sim);
    /* a control mode on the paper's file, which has no block */
    assert_int_equal(hn_sim_create(paper, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_control(sim, HN_CONTROL_POSTURE), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "control block"));
    hn_sim_free(sim);
    hn_loadcase_free(lc);
    /* a bad load-case word */
    hn_test_write(lcp, "name: at_rest\ninput: rest_t1.csv\nsled_initial_velocity_kmh: 0\n"
                       "rail_angle_deg: 0\nposture: settle\ndamping: passive\ncontrol: on\n");
    assert_int_equal(hn_loadcase_load(lcp, &lc), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "control: unknown control mode 'on'"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_posture_holds_at_rest),
        cmocka_unit_test(test_posture_t1_load_settles),
        cmocka_unit_test(test_none_is_the_paper),
        cmocka_unit_test(test_reflex_activation_analytic),
        cmocka_unit_test(test_chain_simbody_with_control),
        cmocka_unit_test(test_reflex_starts_on_time),
        cmocka_unit_test(test_rkm_with_control),
        cmocka_unit_test(test_public_controller),
        cmocka_unit_test(test_saved_state_with_control),
        cmocka_unit_test(test_abi),
        cmocka_unit_test(test_files_and_precedence),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
