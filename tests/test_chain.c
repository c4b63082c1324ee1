/*
 * test_chain.c - the planar chain (src/model/chain.c) is Simbody's system:
 * against closed forms (a two-link mass matrix by hand, a pendulum on an
 * accelerating and rotating T1), against Simbody at random states for every
 * bundled model, and over whole runs; and the check hn_model_load makes can
 * fail, its quick form as the full one does.
 */
#include "testutil.h"
#include "model/chain.h"
#include "model/chain_check.h"
#include "model/channels.h"
#include "model/dynamics.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Two links by hand: joint 1 at T1's origin, joint 2 at l = (0.02, 0.15)
 * in link 1's frame, CGs c1, c2 in their frames. With a = R(q1) l and
 * b = R(q1 + q2) c2 (T1 at angle 0), the CG velocities are Z × (…) of the
 * rates, so M11 = I1 + m1|c1|² + I2 + m2|a + b|², M12 = I2 + m2 (a + b)·b,
 * M22 = I2 + m2|b|². */
static void test_two_link_mass_matrix_by_hand(void **state)
{
    (void)state;
    hn_model m;
    hn_test_one_body_model(&m, 1.3, 0.07, 0.004, 5.0, 0.0);
    m.nbody = 2;
    hn_body *b1 = &m.body[0], *b2 = &m.body[1];
    b1->com_m[0] = 0.01, b1->com_m[1] = 0.07;
    *b2 = *b1;
    b2->mass_kg = 3.2;
    b2->pitch_inertia_kgm2 = 0.015;
    b2->com_m[0] = 0.03, b2->com_m[1] = 0.05;
    b2->joint_in_parent_m[0] = 0.02, b2->joint_in_parent_m[1] = 0.15;
    const double q[2] = {0.3, -0.7};
    double M[4];
    hn_chain_mass_matrix(&m, q, M);
    double c = cos(q[0]), s = sin(q[0]), c2 = cos(q[0] + q[1]), s2 = sin(q[0] + q[1]);
    double a[2] = {c * 0.02 - s * 0.15, s * 0.02 + c * 0.15};
    double bb[2] = {c2 * 0.03 - s2 * 0.05, s2 * 0.03 + c2 * 0.05};
    double ab[2] = {a[0] + bb[0], a[1] + bb[1]};
    double m11 =
        0.004 + 1.3 * (0.01 * 0.01 + 0.07 * 0.07) + 0.015 + 3.2 * (ab[0] * ab[0] + ab[1] * ab[1]);
    double m12 = 0.015 + 3.2 * (ab[0] * bb[0] + ab[1] * bb[1]);
    double m22 = 0.015 + 3.2 * (0.03 * 0.03 + 0.05 * 0.05);
    print_message("  M = [%.9f %.9f; %.9f %.9f]\n", M[0], M[1], M[2], M[3]);
    assert_near(M[0], m11, 1e-15);
    assert_near(M[1], m12, 1e-15);
    assert_near(M[2], m12, 1e-15);
    assert_near(M[3], m22, 1e-15);
    hn_test_one_body_free(&m);
}

/* T1 accelerating forward at a and pitching at α (M frame: x forward, z
 * up, flexion +), the pendulum pinned at T1's origin, CG L below the pin:
 * with r = (-L sin θ_abs, -L cos θ_abs) and the torque about +y of a force
 * F at r being r_z F_x - r_x F_z, gravity gives -m g L sin θ_abs and the
 * pseudo-force -m a gives m a L cos θ_abs; J = Icg + m L² about the pin;
 * the joint angle θ = θ_abs - θ_T1, so
 *     θ̈ = (-k θ - c θ̇ - m g L sin θ_abs + m a L cos θ_abs)/J - α. */
typedef struct t1_const {
    double a, alpha, theta;
} t1_const;

static void t1_accelerating(double t, double q[3], double v[3], double acc[3], void *data)
{
    const t1_const *k = data;
    (void)t;
    q[0] = 0.01, q[1] = -0.02, q[2] = k->theta;
    v[0] = 0.5, v[1] = 0.1, v[2] = 0.0;
    acc[0] = k->a, acc[1] = 0.0, acc[2] = k->alpha;
}

static double c_of(double t, void *data)
{
    (void)t;
    return *(const double *)data;
}

static void test_pendulum_on_moving_t1_by_hand(void **state)
{
    (void)state;
    const double mass = 2.0, L = 0.3, Icg = 0.01, k = 7.0, g = 9.81, J = Icg + mass * L * L;
    double c = 0.4;
    hn_model m;
    hn_test_one_body_model(&m, mass, L, Icg, k, 0.0);
    t1_const t1 = {.a = 30.0, .alpha = -50.0, .theta = 0.2};
    for (int engine = 0; engine < 2; engine++) {
        hn_dyn_params p = {.gravity_mps2 = g,
                           .stiffness_scale = 1.0,
                           .damping = c_of,
                           .damping_data = &c,
                           .stop_damping_factor = 1.0,
                           .t1_motion = t1_accelerating,
                           .t1_data = &t1,
                           .dynamics = engine ? HN_DYNAMICS_SIMBODY : HN_DYNAMICS_CHAIN};
        hn_dyn *d;
        assert_int_equal(hn_dyn_create(&m, &p, &d), HN_OK);
        double y[2] = {0.35, -1.1}, f[2];
        assert_int_equal(hn_dyn_deriv(d, 0.05, y, f), 0);
        double abs_th = t1.theta + y[0];
        double expect =
            (-k * y[0] - c * y[1] - mass * g * L * sin(abs_th) + mass * t1.a * L * cos(abs_th)) /
                J -
            t1.alpha;
        print_message("  %s: θ̈ = %.12f, by hand %.12f rad/s²\n", engine ? "Simbody" : "chain", f[1],
                      expect);
        assert_near(f[0], y[1], 0.0);
        assert_near(f[1], expect, 1e-10 * fabs(expect));
        hn_dyn_free(d);
    }
    hn_test_one_body_free(&m);
}

/* Every bundled model: the chain and Simbody at 200 random states (hn_model_load
 * already checked 16), at the stiffness scale of case 3 and a stiffer one. */
static void test_chain_is_simbody_on_every_bundled_model(void **state)
{
    (void)state;
    const char *paths[] = {"models/female35.yaml", "models/male50.yaml",
                           "models/female05_from_female35.yaml", "models/male95_from_male50.yaml",
                           "models/female35_passive_calibrated.yaml"};
    for (size_t i = 0; i < sizeof paths / sizeof *paths; i++) {
        hn_model *m;
        if (hn_model_load(paths[i], &m) != HN_OK)
            fail_msg("%s", hn_last_error());
        for (int k = 0; k < 2; k++) {
            hn_dyn_params p = {.stiffness_scale = k ? 1.0 : 0.65, .stop_damping_factor = 1.0};
            double diff = 1.0;
            assert_int_equal(hn_dyn_check_chain(m, NULL, &p, 200, &diff), HN_OK);
            print_message("  %s, s = %.2f: largest relative difference %.2e\n", paths[i],
                          p.stiffness_scale, diff);
            assert_true(diff < 1e-10);
        }
        hn_model_free(m);
    }
}

/* The comparison sees a small change of any body: a head 10 ppm heavier, or
 * C4's CG 1 µm forward, on Simbody's side is far beyond the load check's
 * 1e-9. */
static void test_the_check_sees_a_different_body(void **state)
{
    (void)state;
    hn_model *m;
    if (hn_model_load("models/female35.yaml", &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_model *other = malloc(sizeof *other);
    hn_dyn_params p = {.stiffness_scale = 0.65, .stop_damping_factor = 1.0};
    for (int change = 0; change < 2; change++) {
        memcpy(other, m, sizeof *other); /* shares m's curves: not freed */
        if (change == 0)
            other->body[other->nbody - 1].mass_kg *= 1.0 + 1e-5;
        else
            other->body[3].com_m[0] += 1e-6;
        double diff = 0.0;
        assert_int_equal(hn_dyn_check_chain(m, other, &p, 16, &diff), HN_OK);
        print_message("  %s: relative difference %.2e\n",
                      change ? "C4's CG 1 µm forward" : "head 10 ppm heavier", diff);
        assert_true(diff > 1e-6);
    }
    other->nbody = m->nbody - 1;
    assert_int_equal(hn_dyn_check_chain(m, other, &p, 16, NULL), HN_ERR_ARG);
    free(other);
    hn_model_free(m);
}

/* The quick check (two states, the default of hn_model_load) sees every
 * change the full one does, each far beyond the load check's 1e-9: a head
 * 10 ppm heavier, C4's CG 1 µm forward, and a flipped sign in each of the
 * numbers the chain and Simbody build the equations from (a CG's x, a
 * joint's x and z, the head's CG height), on Simbody's side only. And on
 * the bundled models it finds what the full one finds: rounding. */
static void test_the_quick_check_sees_what_the_full_one_sees(void **state)
{
    (void)state;
    hn_model *m;
    if (hn_model_load_checked("models/female35_active.yaml", HN_CHAIN_CHECK_NONE, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_model *other = malloc(sizeof *other);
    hn_dyn_params p = {.stiffness_scale = 0.65, .stop_damping_factor = 1.0};
    const char *what[] = {"head 10 ppm heavier",   "C4's CG 1 µm forward",  "-x of C3's CG",
                          "-x of the C5/C6 joint", "-z of the C1/C2 joint", "-z of the head's CG"};
    for (int change = 0; change < 6; change++) {
        memcpy(other, m, sizeof *other); /* shares m's curves: not freed */
        hn_body *b = other->body;
        const int head = other->nbody - 1;
        if (change == 0)
            b[head].mass_kg *= 1.0 + 1e-5;
        else if (change == 1)
            b[3].com_m[0] += 1e-6;
        else if (change == 2)
            b[4].com_m[0] = -b[4].com_m[0];
        else if (change == 3)
            b[2].joint_in_parent_m[0] = -b[2].joint_in_parent_m[0];
        else if (change == 4)
            b[6].joint_in_parent_m[1] = -b[6].joint_in_parent_m[1];
        else
            b[head].com_m[1] = -b[head].com_m[1];
        double quick = 0.0, full = 0.0;
        assert_int_equal(hn_dyn_check_chain_quick(m, other, &p, &quick), HN_OK);
        assert_int_equal(hn_dyn_check_chain(m, other, &p, HN_CHAIN_CHECK_STATES_FULL, &full),
                         HN_OK);
        print_message("  %-22s quick %.3g, full %.3g\n", what[change], quick, full);
        assert_true(quick > 1e-6);
        assert_true(full > 1e-6);
    }
    /* one realisation of Simbody's state a state (the default) finds the
     * numbers of one realisation for each comparison, to the bit */
    memcpy(other, m, sizeof *other);
    other->body[4].com_m[0] = -other->body[4].com_m[0];
    double once = 0.0, thrice = 0.0;
    assert_int_equal(hn_dyn_check_chain(m, other, &p, HN_CHAIN_CHECK_STATES_FULL, &once), HN_OK);
    hn_dyn_check_set_one_realisation(0);
    assert_int_equal(hn_dyn_check_chain(m, other, &p, HN_CHAIN_CHECK_STATES_FULL, &thrice), HN_OK);
    hn_dyn_check_set_one_realisation(1);
    assert_true(once > 1e-6);
    assert_memory_equal(&once, &thrice, sizeof once);
    free(other);
    double quick = 1.0, full = 1.0;
    assert_int_equal(hn_dyn_check_chain_quick(m, NULL, &p, &quick), HN_OK);
    assert_int_equal(hn_dyn_check_chain(m, NULL, &p, HN_CHAIN_CHECK_STATES_FULL, &full), HN_OK);
    print_message("  the model itself: quick %.3g, full %.3g\n", quick, full);
    assert_true(quick <= HN_CHAIN_CHECK_TOL && full <= HN_CHAIN_CHECK_TOL);
    /* the loads: quick by default, full when asked for, and a derived
     * model at least as its base */
    assert_int_equal(hn_model_chain_check(), HN_CHAIN_CHECK_QUICK);
    assert_int_equal(hn_model_check_chain(m, HN_CHAIN_CHECK_QUICK), HN_OK);
    assert_int_equal(hn_model_check_chain(m, HN_CHAIN_CHECK_FULL), HN_OK);
    assert_int_equal(hn_model_check_chain(m, HN_CHAIN_CHECK_NONE), HN_ERR_ARG);
    hn_model_set_chain_check(HN_CHAIN_CHECK_FULL);
    assert_int_equal(hn_model_chain_check(), HN_CHAIN_CHECK_FULL);
    hn_model *full_m = NULL;
    assert_int_equal(hn_model_load("models/female35.yaml", &full_m), HN_OK);
    assert_int_equal(full_m->chain_check, HN_CHAIN_CHECK_FULL);
    hn_model_set_chain_check(HN_CHAIN_CHECK_QUICK);
    const char *path = "head.mass_kg";
    double mass = 4.0;
    hn_model *derived = NULL;
    assert_int_equal(hn_model_derive(full_m, 1, &path, &mass, &derived), HN_OK);
    assert_int_equal(derived->chain_check, HN_CHAIN_CHECK_FULL);
    hn_model_free(derived);
    hn_model_free(full_m);
    hn_model_free(m);
}

static hn_sim *run3(const hn_model *m, hn_dynamics dyn, double rtol, double atol)
{
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, 3, &s), HN_OK);
    assert_int_equal(hn_sim_set_dynamics(s, dyn), HN_OK);
    if (rtol > 0)
        assert_int_equal(hn_sim_set_tolerances(s, rtol, atol), HN_OK);
    if (hn_sim_run(s) != HN_OK)
        fail_msg("%s", hn_last_error());
    return s;
}

static double max_diff(const hn_sim *a, const hn_sim *b, hn_channel_id id)
{
    const double *x = hn_sim_channel(a, hn_channel_name(id));
    const double *y = hn_sim_channel(b, hn_channel_name(id));
    assert_int_equal(hn_sim_row_count(a), hn_sim_row_count(b));
    double d = 0.0;
    for (size_t i = 0; i < hn_sim_row_count(a); i++)
        d = fmax(d, fabs(x[i] - y[i]));
    return d;
}

/* Case 3, settling included, on the chain and on Simbody: at tight
 * tolerances the two runs are the same to the integrator's error; at the
 * production tolerances they differ by much less than the 0.01° and
 * 0.01 mm the speed work allows. */
static void test_whole_runs_agree(void **state)
{
    (void)state;
    hn_model *m;
    if (hn_model_load("models/female35.yaml", &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    for (int tight = 1; tight >= 0; tight--) {
        hn_sim *a = run3(m, HN_DYNAMICS_CHAIN, tight ? 1e-9 : 0, 1e-11);
        hn_sim *b = run3(m, HN_DYNAMICS_SIMBODY, tight ? 1e-9 : 0, 1e-11);
        double deg = max_diff(a, b, HN_CH_HEAD_REL_T1), mm = max_diff(a, b, HN_CH_HEAD_X);
        double my = max_diff(a, b, HN_CH_UPPER_NECK_MY), fx = max_diff(a, b, HN_CH_UPPER_NECK_FX);
        print_message("  %s: chain - Simbody: head rel. T1 %.2e deg, head x %.2e mm, "
                      "upper-neck My %.2e N·m, Fx %.2e N\n",
                      tight ? "rtol 1e-9" : "production", deg, mm, my, fx);
        double tol = tight ? 1e-5 : 1e-2;
        assert_true(deg < tol && mm < tol);
        assert_true(my < (tight ? 1e-4 : 0.1) && fx < (tight ? 1e-3 : 1.0));
        hn_sim_free(a);
        hn_sim_free(b);
    }
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, 3, &s), HN_OK);
    assert_int_equal(hn_sim_set_dynamics(s, (hn_dynamics)7), HN_ERR_ARG);
    hn_sim_free(s);
    hn_model_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_link_mass_matrix_by_hand),
        cmocka_unit_test(test_pendulum_on_moving_t1_by_hand),
        cmocka_unit_test(test_chain_is_simbody_on_every_bundled_model),
        cmocka_unit_test(test_the_check_sees_a_different_body),
        cmocka_unit_test(test_the_quick_check_sees_what_the_full_one_sees),
        cmocka_unit_test(test_whole_runs_agree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
