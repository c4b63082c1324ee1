/*
 * test_neck_jacobian.c - the stepped neck's Jacobian (docs/model.md §14.4):
 *  - the active neck (posture and reflex) stepped with the dynamics'
 *    Jacobian agrees with simulate on case 3's sled pulse at 1 ms and
 *    0.1 ms steps within the coupling error (0.05° of head angle rel. T1),
 *    as it does with CVODE's difference quotients;
 *  - at rest (T1 still, gravity on) the active neck holds its head with few
 *    Jacobians: at most one per 20 communication steps of 1 ms (CVODE's
 *    difference quotients took 24 per step, its Newton iteration failing
 *    on the round-off slopes of the zero rates);
 *  - in contact with the head restraint it agrees with CVODE's difference
 *    quotients;
 *  - the passive neck with the dynamics' Jacobian (not its default) agrees
 *    with simulate within the coupling error, as its default (CVODE's
 *    difference quotients) does.
 *  - the session's levers (docs/model.md §14.5: even steps, the
 *    controller's tolerance, the angles eliminated from the Newton
 *    systems) take fewer CVODE steps on case 3 at 1 ms steps and agree with
 *    simulate and with the neck without them within 0.002°.
 * (test_control.c's posture tests step the neck with its default, now
 * this Jacobian, at rest for 5 s and after a push.)
 */
#include "testutil.h"
#include "model/neck.h"
#include "model/restraint.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)
#define ACTIVE HN_SOURCE_DIR "/models/female35_active.yaml"
#define PASSIVE HN_SOURCE_DIR "/models/female35.yaml"
#define AT_REST HN_SOURCE_DIR "/models/loadcases/at_rest.yaml"

typedef struct run {
    double ode_per_step; /* CVODE steps per communication step */
    double rel_deg[250]; /* head rel. T1 at the first 250 communication points, deg */
    double err_deg;      /* largest |head rel. T1| difference against simulate, deg */
    double drift_deg;    /* largest |head rel. T1 change| from the start, deg */
    double jac_per_step;
    double rhs_per_step;
    double peak_force_N; /* the head restraint's largest load on the head */
} run;

/* simulate's head angle rel. T1 (deg) and its row times (ms). */
typedef struct reference {
    hn_sim *sim;
    const double *time_ms, *rel_deg;
    size_t rows;
} reference;

static void reference_run(const hn_model *m, const hn_loadcase *lc, reference *ref)
{
    assert_int_equal(hn_sim_create(m, 3, &ref->sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(ref->sim, lc), HN_OK);
    assert_int_equal(hn_sim_run(ref->sim), HN_OK);
    ref->time_ms = hn_sim_channel(ref->sim, "time_ms");
    ref->rel_deg = hn_sim_channel(ref->sim, "head_rel_t1_deg");
    ref->rows = hn_sim_row_count(ref->sim);
    assert_non_null(ref->time_ms);
    assert_non_null(ref->rel_deg);
    assert_true(ref->rows > 2);
}

/* The head restraint's defaults at backset_m (NaN: none) before the start. */
static void restraint(hn_neck *n, const hn_model *m, double backset_m)
{
    if (isnan(backset_m))
        return;
    hn_head_restraint hr;
    hn_hr_params p;
    hn_head_restraint_defaults(&hr);
    assert_int_equal(hn_head_restraint_params(&hr, m, &p), HN_OK);
    assert_int_equal(hn_neck_set_head_restraint(n, &p, backset_m, hn_head_restraint_height_m(&hr)),
                     HN_OK);
}

/* The session's levers step_run_hr sets (neck.h HN_NECK_EVEN_STEPS | ...). */
static int levers = HN_NECK_LEVERS_ALL;

/* t_end of case 3 in steps of h with the Jacobian jac (neck.h
 * hn_neck_set_stepping) and the head restraint at backset_m (NaN: none),
 * compared with ref where given. */
static void step_run_hr(const hn_model *m, const hn_loadcase *lc, const hn_input *in, int jac,
                        double h, double t_end, double backset_m, const reference *ref, run *r)
{
    hn_neck *n = NULL;
    hn_prescribed_t1 p;
    hn_neck_output o;
    const double g[2] = {0.0, -hn_neck_model_gravity(m)};
    memset(r, 0, sizeof *r);
    assert_int_equal(hn_neck_create(m, 3, &n), HN_OK);
    assert_int_equal(hn_neck_set_loadcase(n, lc), HN_OK);
    assert_int_equal(hn_neck_set_stepping(n, HN_NECK_STEP_PERSIST, jac), HN_OK);
    assert_int_equal(hn_neck_set_levers(n, levers), HN_OK);
    restraint(n, m, backset_m);
    assert_int_equal(hn_neck_prescribed_t1(m, lc, in, 0.0, &p), HN_OK);
    assert_int_equal(hn_neck_start(n, 0.0, &p.t1, g), HN_OK);
    assert_int_equal(hn_neck_output_get(n, &o), HN_OK);
    const double rel0 = o.head_rel_t1_flexion_rad;
    const long steps = lround(t_end / h);
    for (long k = 1; k <= steps; k++) {
        double t = (double)k * h;
        assert_int_equal(hn_neck_prescribed_t1(m, lc, in, t, &p), HN_OK);
        assert_int_equal(hn_neck_step(n, t, &p.t1, g), HN_OK);
        assert_int_equal(hn_neck_output_get(n, &o), HN_OK);
        double deg = -(o.head_rel_t1_flexion_rad - rel0) / DEG; /* the channel's sign */
        r->drift_deg = fmax(r->drift_deg, fabs(deg));
        if (k <= 250)
            r->rel_deg[k - 1] = deg;
        hn_neck_contact c;
        assert_int_equal(hn_neck_contact_get(n, &c), HN_OK);
        r->peak_force_N = fmax(r->peak_force_N, hypot(c.force_head[0], c.force_head[1]));
        if (!ref)
            continue;
        double row = t * 1e3 / (ref->time_ms[1] - ref->time_ms[0]);
        long i = lround(row);
        if (fabs(row - (double)i) < 1e-6 && i >= 0 && (size_t)i < ref->rows)
            r->err_deg = fmax(r->err_deg, fabs(deg - ref->rel_deg[i]));
    }
    hn_neck_stats st;
    assert_int_equal(hn_neck_stats_get(n, &st), HN_OK);
    r->jac_per_step = (double)st.jac_evals / (double)st.steps;
    r->rhs_per_step = (double)st.rhs_evals / (double)st.steps;
    r->ode_per_step = (double)st.ode_steps / (double)st.steps;
    hn_neck_free(n);
}

static void step_run(const hn_model *m, const hn_loadcase *lc, const hn_input *in, int jac,
                     double h, double t_end, const reference *ref, run *r)
{
    step_run_hr(m, lc, in, jac, h, t_end, NAN, ref, r);
}

static void test_active_neck_agrees_with_simulate(void **state)
{
    (void)state;
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    assert_int_equal(hn_test_load_default_case(ACTIVE, &m, &lc, &in), 0);
    reference ref = {0};
    reference_run(m, lc, &ref);
    const double steps_s[2] = {1e-3, 1e-4};
    for (int k = 0; k < 2; k++) {
        run r[2];
        for (int jac = HN_NECK_JAC_DYNAMICS; jac >= HN_NECK_JAC_CVODE; jac--) {
            step_run(m, lc, in, jac, steps_s[k], 0.250, &ref, &r[jac]);
            print_message("  active, case 3, %g ms steps, %s: |head rel. T1 - simulate| <= "
                          "%.4f deg (peak %.2f deg); %.3f Jacobians, %.2f rhs per step\n",
                          steps_s[k] * 1e3, jac ? "the dynamics' Jacobian" : "difference quotients",
                          r[jac].err_deg, r[jac].drift_deg, r[jac].jac_per_step,
                          r[jac].rhs_per_step);
            assert_true(r[jac].drift_deg > 5.0); /* the pulse moved the head */
            assert_true(r[jac].err_deg <= 0.05);
        }
        /* the Jacobian costs no right-hand side of the chain */
        assert_true(r[HN_NECK_JAC_DYNAMICS].rhs_per_step < r[HN_NECK_JAC_CVODE].rhs_per_step);
    }
    hn_sim_free(ref.sim);
    hn_test_free_case(m, lc, in);
}

/* CVODE forms a Jacobian when it starts, every 51 steps (its msbj), when
 * γ = h·β changes by more than 30 % (its dgmax) or after a Newton failure.
 * At rest with a Jacobian Newton can use, its steps grow to the 1 ms
 * communication step and stay there (stopping at each end), so a Jacobian
 * every 51 CVODE steps or after the few step-size changes: far below one
 * per 20 communication steps. The difference quotients' Newton failures
 * took 24 per step. */
static void test_at_rest_few_jacobians(void **state)
{
    (void)state;
    hn_model *m = hn_test_load_model(ACTIVE);
    assert_non_null(m);
    hn_loadcase *lc = NULL;
    hn_input *in = NULL;
    assert_int_equal(hn_loadcase_load(AT_REST, &lc), HN_OK);
    assert_int_equal(hn_input_load(hn_loadcase_input_path(lc), &in), HN_OK);
    run r;
    step_run(m, lc, in, HN_NECK_JAC_AUTO, 1e-3, 1.0, NULL, &r); /* the default */
    print_message("  active at rest, 1 s in 1 ms steps, the dynamics' Jacobian: %.3f Jacobians, "
                  "%.2f rhs per step; head angle change <= %.4f deg\n",
                  r.jac_per_step, r.rhs_per_step, r.drift_deg);
    assert_true(r.jac_per_step <= 0.05);
    assert_true(r.drift_deg < 1.0); /* holds its head */
    run dq;
    step_run(m, lc, in, HN_NECK_JAC_CVODE, 1e-3, 0.1, NULL, &dq);
    print_message("  the same with CVODE's difference quotients (100 ms): %.2f Jacobians, "
                  "%.1f rhs per step\n",
                  dq.jac_per_step, dq.rhs_per_step);
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
}

static void test_passive_neck_agrees_with_difference_quotients(void **state)
{
    (void)state;
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    assert_int_equal(hn_test_load_default_case(PASSIVE, &m, &lc, &in), 0);
    reference ref = {0};
    reference_run(m, lc, &ref);
    run a, b;
    step_run(m, lc, in, HN_NECK_JAC_DYNAMICS, 1e-3, 0.250, &ref, &a);
    step_run(m, lc, in, HN_NECK_JAC_CVODE, 1e-3, 0.250, &ref, &b);
    print_message("  passive, case 3, 1 ms steps: |rel. T1 - simulate| <= %.4f deg with the "
                  "dynamics' Jacobian (the default; %.2f Jacobians per step), %.4f deg with "
                  "CVODE's difference quotients (%.2f)\n",
                  a.err_deg, a.jac_per_step, b.err_deg, b.jac_per_step);
    assert_true(a.drift_deg > 5.0);
    assert_true(a.err_deg <= 0.05);
    assert_true(b.err_deg <= 0.05);
    hn_sim_free(ref.sim);
    hn_test_free_case(m, lc, in);
}

/* 250 ms of case 3 at a 30 mm backset in steps of h, with the Jacobian
 * jac (a) and with CVODE's difference quotients (b). */
static void contact_runs(const char *model, int jac, double h, run *a, run *b)
{
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    assert_int_equal(hn_test_load_default_case(model, &m, &lc, &in), 0);
    step_run_hr(m, lc, in, jac, h, 0.250, 0.030, NULL, a);
    step_run_hr(m, lc, in, HN_NECK_JAC_CVODE, h, 0.250, 0.030, NULL, b);
    hn_test_free_case(m, lc, in);
}

/* With the head restraint (30 mm backset, the head in contact on the
 * pulse) the active neck's Jacobian is difference quotients of the whole
 * right-hand side while in contact: the run agrees with CVODE's own
 * difference quotients within the coupling error. */
static void test_active_neck_in_contact(void **state)
{
    (void)state;
    run a, b;
    contact_runs(ACTIVE, HN_NECK_JAC_DYNAMICS, 1e-4, &a, &b);
    print_message("  active, case 3, 30 mm backset, 0.1 ms steps: peak contact force %.1f N; "
                  "peak |head rel. T1| %.4f deg (the dynamics' Jacobian) and %.4f deg (CVODE's); "
                  "%.2f and %.2f rhs per step\n",
                  a.peak_force_N, a.drift_deg, b.drift_deg, a.rhs_per_step, b.rhs_per_step);
    assert_true(a.peak_force_N > 50.0); /* the head reached the pad */
    assert_true(fabs(a.drift_deg - b.drift_deg) <= 0.05);
}

/* The passive neck takes the dynamics' Jacobian too (HN_NECK_JAC_AUTO):
 * in contact with the restraint its Jacobian is difference quotients of
 * the whole right-hand side, as the active neck's, and the run agrees with
 * CVODE's own difference quotients within the coupling error. */
static void test_passive_neck_in_contact(void **state)
{
    (void)state;
    run a, b;
    contact_runs(PASSIVE, HN_NECK_JAC_AUTO, 1e-3, &a, &b);
    double worst = 0.0;
    for (int k = 0; k < 250; k++)
        worst = fmax(worst, fabs(a.rel_deg[k] - b.rel_deg[k]));
    print_message("  passive, case 3, 30 mm backset, 1 ms steps: peak contact force %.1f N; "
                  "head rel. T1 within %.4f deg of CVODE's difference quotients over 250 ms; "
                  "%.2f and %.2f rhs per step\n",
                  a.peak_force_N, worst, a.rhs_per_step, b.rhs_per_step);
    assert_true(a.peak_force_N > 50.0); /* the head reached the pad */
    assert_true(fabs(a.drift_deg - b.drift_deg) <= 0.05);
    assert_true(worst <= 0.01);
}

/* With the levers (the default) against without: 7.14 CVODE steps per
 * 1 ms step without, 6.37 with (even steps alone 6.48, the controller's
 * tolerance alone 6.49); the results move by the tolerance. */
static void test_levers_take_fewer_steps(void **state)
{
    (void)state;
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    assert_int_equal(hn_test_load_default_case(ACTIVE, &m, &lc, &in), 0);
    reference ref = {0};
    reference_run(m, lc, &ref);
    static run r[3];
    const int sets[3] = {0, HN_NECK_EVEN_STEPS | HN_NECK_CONTROL_ATOL, HN_NECK_LEVERS_ALL};
    for (int k = 0; k < 3; k++) {
        levers = sets[k];
        step_run(m, lc, in, HN_NECK_JAC_AUTO, 1e-3, 0.250, &ref, &r[k]);
        print_message("  active, case 3, 1 ms steps, levers %d: %.2f CVODE steps per step, "
                      "|head rel. T1 - simulate| <= %.4f deg\n",
                      sets[k], r[k].ode_per_step, r[k].err_deg);
        assert_true(r[k].err_deg <= 0.005);
    }
    levers = HN_NECK_LEVERS_ALL;
    double d = 0.0;
    for (int i = 0; i < 250; i++)
        d = fmax(d, fabs(r[2].rel_deg[i] - r[0].rel_deg[i]));
    print_message("  with the levers against without: %.5f deg at most\n", d);
    assert_true(d <= 0.002 && d > 0.0);
    assert_true(r[1].ode_per_step < 0.95 * r[0].ode_per_step);
    assert_true(r[2].ode_per_step < 0.95 * r[0].ode_per_step);
    hn_sim_free(ref.sim);
    hn_test_free_case(m, lc, in);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_active_neck_agrees_with_simulate),
        cmocka_unit_test(test_at_rest_few_jacobians),
        cmocka_unit_test(test_passive_neck_agrees_with_difference_quotients),
        cmocka_unit_test(test_active_neck_in_contact),
        cmocka_unit_test(test_passive_neck_in_contact),
        cmocka_unit_test(test_levers_take_fewer_steps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
