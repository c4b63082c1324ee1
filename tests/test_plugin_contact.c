/*
 * test_plugin_contact.c - the head restraint and the external head load
 * through the C ABI (plugin/headneck_plugin.h, ABI 3; docs/model.md §18):
 *  - a constant external moment on the head, T1 held still without
 *    gravity, settles where every joint's spring carries that moment (the
 *    spring curve inverted by hand) and T1 carries it; a constant force
 *    settles with T1 carrying that force and its moment about T1's centre
 *    from where the head came to rest;
 *  - a sled run of female35's case 3 with the restraint moving with T1:
 *    contact at a 30 mm backset (T-HRC start and end, the force on the
 *    head equal and opposite to the reaction), none at 300 mm, and the head
 *    extension relative to T1 growing with backset;
 *  - the host's restraint motion, given as T1's rigid motion, repeats the
 *    default; save and restore with contact replays bit for bit;
 *  - bad calls refused with a message naming the function and the limit.
 */
#include "testutil.h"
#include "model/neck.h"
#include "plugin/headneck_plugin.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)
#define MODEL HN_SOURCE_DIR "/models/female35.yaml"

static hn_model *model;
static hn_loadcase *loadcase;
static hn_input *input;

static int group_setup(void **state)
{
    (void)state;
    return hn_test_load_default_case(MODEL, &model, &loadcase, &input);
}

static int group_teardown(void **state)
{
    (void)state;
    hn_test_free_case(model, loadcase, input);
    return 0;
}

static void t1_at(double t, hnp_t1 *t1)
{
    hn_prescribed_t1 p;
    assert_int_equal(hn_neck_prescribed_t1(model, loadcase, input, t, &p), HN_OK);
    memcpy(t1, &p.t1, sizeof *t1);
}

static hnp_neck *neck_of_case(int c)
{
    hnp_neck *n = NULL;
    assert_int_equal(hnp_neck_create_shared(model, c, &n), HNP_OK);
    return n;
}

static void ok(hnp_neck *n, hnp_status st)
{
    if (st != HNP_OK)
        print_message("%s\n", hnp_neck_error(n));
    assert_int_equal(st, HNP_OK);
}

/* The joint angle whose spring torque (on the upper body, flexion +) is
 * tau, by bisection on the model's curve. */
static double spring_inverse(double tau)
{
    double lo = -1.0, hi = 1.0;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (hn_force_spring_torque(model, 1.0, mid) > tau)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* T1 still at the origin, no gravity, passive damping, from the neutral
 * posture, under the load; run 4 s in 1 ms steps. */
static void settle_under(const double load[3], hnp_output *o)
{
    hnp_neck *n = neck_of_case(3);
    double zero[HNP_MAX_JOINTS] = {0};
    ok(n, hnp_neck_set_initial_joints(n, zero, hnp_neck_joint_count(n)));
    ok(n, hnp_neck_set_passive(n, 1));
    ok(n, hnp_neck_set_damping_factor(n, 5.0)); /* settles in about a second */
    ok(n, hnp_neck_set_stiffness_scale(n, 1.0));
    ok(n, hnp_neck_set_head_load(n, load));
    const hnp_t1 t1 = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const double g[2] = {0, 0};
    ok(n, hnp_neck_start(n, 0.0, &t1, g, NULL));
    for (int k = 1; k <= 4000; k++)
        ok(n, hnp_neck_step(n, k * 1e-3, &t1, g, o));
    hnp_neck_free(n);
}

static void test_external_moment_static_answer(void **state)
{
    (void)state;
    const double my = 0.5, load[3] = {0, 0, my};
    hnp_output o;
    settle_under(load, &o);
    /* each joint carries the moment: its spring's torque on its upper body is -my */
    double theta = spring_inverse(-my);
    print_message("  my = %.2f N·m: joint angle by hand %.5f deg; model:", my, theta / DEG);
    for (int j = 0; j < o.njoint; j++) {
        print_message(" %.5f", o.joint_angle_flexion_rad[j] / DEG);
        assert_near(o.spring_flexion_Nm[j], -my, 1e-4);
        assert_near(o.joint_angle_flexion_rad[j], theta, 1e-5);
    }
    print_message("\n  T1 load (%.2e, %.2e, %.5f)\n", o.t1_load[0], o.t1_load[1], o.t1_load[2]);
    /* what is left of the settling's motion: below 2 mN */
    assert_near(o.t1_load[0], 0.0, 2e-3);
    assert_near(o.t1_load[1], 0.0, 2e-3);
    assert_near(o.t1_load[2], my, 1e-3);
}

static void test_external_force_static_answer(void **state)
{
    (void)state;
    const double load[3] = {-15.0, 5.0, 0.0};
    hnp_output o;
    settle_under(load, &o);
    /* T1 (at the origin) carries the force and its moment about T1's centre
     * from the head CG where it came to rest: r_z F_x - r_x F_z */
    double my = o.head_pose[1] * load[0] - o.head_pose[0] * load[1];
    print_message("  F = (%.0f, %.0f) N at the head CG (%.1f, %.1f) mm: T1 load (%.4f, %.4f, "
                  "%.5f), by hand (%.0f, %.0f, %.5f)\n",
                  load[0], load[1], 1e3 * o.head_pose[0], 1e3 * o.head_pose[1], o.t1_load[0],
                  o.t1_load[1], o.t1_load[2], load[0], load[1], my);
    assert_near(o.t1_load[0], load[0], 1e-3);
    assert_near(o.t1_load[1], load[1], 1e-3);
    assert_near(o.t1_load[2], my, 1e-3);
    assert_true(o.joint_angle_flexion_rad[o.njoint - 1] < 0.0); /* pushed back: extension */
}

/* A head load set after the start reaches the outputs at once, as T1's
 * state does (hnp_neck_set_t1): at one state the outputs do not depend on
 * the calls made (they kept the old load until a T1 call, and kept the new
 * one after it was set back). */
static void test_head_load_reaches_the_outputs_at_once(void **state)
{
    (void)state;
    hnp_neck *n = neck_of_case(3);
    const hnp_t1 t1 = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const double g[2] = {0, -9.81}, none[3] = {0, 0, 0}, push[3] = {100, 0, 0};
    hnp_output o0, a, b;
    ok(n, hnp_neck_start(n, 0.0, &t1, g, NULL));
    for (int k = 1; k <= 5; k++)
        ok(n, hnp_neck_step(n, k * 1e-3, &t1, g, &o0));
    ok(n, hnp_neck_set_head_load(n, push));
    ok(n, hnp_neck_output(n, &a));
    ok(n, hnp_neck_set_t1(n, &t1)); /* the same T1: nothing to change */
    ok(n, hnp_neck_output(n, &b));
    print_message("  head load fx 0 -> 100 N: t1_load_fx %.4f -> %.4f N (after a T1 call %.4f)\n",
                  o0.t1_load[0], a.t1_load[0], b.t1_load[0]);
    assert_true(fabs(a.t1_load[0] - o0.t1_load[0]) > 5.0);
    assert_memory_equal(a.t1_load, b.t1_load, sizeof a.t1_load);
    assert_memory_equal(a.upper_neck, b.upper_neck, sizeof a.upper_neck);
    ok(n, hnp_neck_set_head_load(n, none)); /* back: the outputs of the state as they were */
    ok(n, hnp_neck_output(n, &b));
    assert_memory_equal(o0.t1_load, b.t1_load, sizeof b.t1_load);
    hnp_neck_free(n);
}

/* A sled run of case 3, 0.1 ms steps to 250 ms, the restraint at backset
 * (mm) moving with T1 (or given as T1's rigid motion: host = 1). */
typedef struct run_result {
    double peak_ext_deg, peak_force_N, t_start, t_end, max_imbalance;
    int touched;
} run_result;

static run_result sled_run(double backset_mm, int host, hnp_neck **keep)
{
    hnp_neck *n = neck_of_case(3);
    ok(n, hnp_neck_set_loadcase(n, hn_loadcase_path(loadcase)));
    ok(n, hnp_neck_set_head_restraint(n, NULL, backset_mm, 0.0));
    const double h = 1e-4, g[2] = {0, -hn_neck_model_gravity(model)};
    hnp_t1 t1;
    t1_at(0, &t1);
    const double pitch0 = t1.pose[2];
    if (host) {
        const double pose[3] = {t1.pose[0], t1.pose[1], 0.0};
        ok(n, hnp_neck_set_restraint_motion(n, pose, t1.vel));
    }
    hnp_output o0, o;
    ok(n, hnp_neck_start(n, 0, &t1, g, &o0));
    run_result r = {0};
    for (int k = 1; k <= 2500; k++) {
        t1_at(k * h, &t1);
        if (host) {
            const double pose[3] = {t1.pose[0], t1.pose[1], t1.pose[2] - pitch0};
            ok(n, hnp_neck_set_restraint_motion(n, pose, t1.vel));
        }
        ok(n, hnp_neck_step(n, k * h, &t1, g, &o));
        hnp_contact c;
        ok(n, hnp_neck_contact(n, &c));
        double ext = -(o.head_rel_t1_flexion_rad - o0.head_rel_t1_flexion_rad) / DEG;
        r.peak_ext_deg = fmax(r.peak_ext_deg, ext);
        r.peak_force_N = fmax(r.peak_force_N, hypot(c.force_head[0], c.force_head[1]));
        r.touched |= c.in_contact;
        r.t_start = c.t_hrc_start_s;
        r.t_end = c.t_hrc_end_s;
        r.max_imbalance = fmax(r.max_imbalance, fabs(c.force_head[0] + c.reaction[0]) +
                                                    fabs(c.force_head[1] + c.reaction[1]));
    }
    if (keep)
        *keep = n;
    else
        hnp_neck_free(n);
    return r;
}

static void test_sled_run_contact_and_backset(void **state)
{
    (void)state;
    const double backsets[] = {0, 30, 60, 100, 150, 300};
    double prev = -1.0;
    for (int i = 0; i < 6; i++) {
        run_result r = sled_run(backsets[i], 0, NULL);
        print_message("  backset %3.0f mm: peak extension rel. T1 %6.2f deg, peak contact force "
                      "%7.1f N, T-HRC %.1f .. %.1f ms\n",
                      backsets[i], r.peak_ext_deg, r.peak_force_N, 1e3 * r.t_start, 1e3 * r.t_end);
        assert_true(r.max_imbalance == 0.0);
        if (backsets[i] >= 300.0) {
            assert_false(r.touched);
            assert_true(isnan(r.t_start) && isnan(r.t_end) && r.peak_force_N == 0.0);
        } else if (backsets[i] <= 100.0) {
            assert_true(r.touched);
            assert_true(r.t_start >= 0.0);
        }
        if (backsets[i] == 30.0)
            assert_true(r.t_end > r.t_start); /* the head leaves the pad by 250 ms */
        /* more extension with more backset while the pad stops the head;
         * the same once it no longer reaches it */
        if (r.touched || i == 0)
            assert_true(r.peak_ext_deg > prev);
        else
            assert_true(r.peak_ext_deg >= prev);
        prev = r.peak_ext_deg;
    }
}

/* The host giving the restraint T1's rigid motion repeats the default
 * (up to the cubic's interpolation of T1's motion inside each step). */
static void test_host_motion_repeats_rigid_with_t1(void **state)
{
    (void)state;
    run_result a = sled_run(30, 0, NULL), b = sled_run(30, 1, NULL);
    print_message("  rigid with T1: %.4f deg, %.3f N, T-HRC %.1f ms; given by the host: %.4f deg, "
                  "%.3f N, %.1f ms\n",
                  a.peak_ext_deg, a.peak_force_N, 1e3 * a.t_start, b.peak_ext_deg, b.peak_force_N,
                  1e3 * b.t_start);
    assert_near(a.peak_ext_deg, b.peak_ext_deg, 1e-3);
    assert_near(a.peak_force_N, b.peak_force_N, 1e-2 * a.peak_force_N);
    assert_near(a.t_start, b.t_start, 1.01e-4);
}

static void test_state_with_contact_replays(void **state)
{
    (void)state;
    hnp_neck *n = NULL;
    sled_run(30, 0, &n); /* at 250 ms */
    hnp_t1 t1;
    const double h = 1e-4, g[2] = {0, -hn_neck_model_gravity(model)};
    size_t size = hnp_neck_state_size(n);
    unsigned char *saved = malloc(size);
    assert_non_null(saved);
    ok(n, hnp_neck_save_state(n, saved, size));
    hnp_output a[20], b[20];
    hnp_contact ca, cb;
    for (int k = 0; k < 20; k++) {
        t1_at(0.25 + (k + 1) * h, &t1);
        ok(n, hnp_neck_step(n, 0.25 + (k + 1) * h, &t1, g, &a[k]));
    }
    ok(n, hnp_neck_contact(n, &ca));
    ok(n, hnp_neck_restore_state(n, saved, size));
    for (int k = 0; k < 20; k++) {
        t1_at(0.25 + (k + 1) * h, &t1);
        ok(n, hnp_neck_step(n, 0.25 + (k + 1) * h, &t1, g, &b[k]));
    }
    ok(n, hnp_neck_contact(n, &cb));
    assert_memory_equal(a, b, sizeof a);
    assert_memory_equal(&ca, &cb, sizeof ca);
    /* not into a neck without the restraint */
    hnp_neck *m = neck_of_case(3);
    assert_int_equal(hnp_neck_restore_state(m, saved, size), HNP_ERR_ARGUMENT);
    assert_non_null(strstr(hnp_neck_error(m), "head restraint"));
    hnp_neck_free(m);
    free(saved);
    hnp_neck_free(n);
}

static void expect_refused(hnp_neck *n, hnp_status got, hnp_status want, const char *fn,
                           const char *what)
{
    assert_int_equal(got, want);
    const char *msg = hnp_neck_error(n);
    if (!strstr(msg, fn) || !strstr(msg, what))
        print_message("  message: %s\n", msg);
    assert_non_null(strstr(msg, fn));
    assert_non_null(strstr(msg, what));
}

static void test_bad_calls_refused(void **state)
{
    (void)state;
    hnp_neck *n = neck_of_case(3);
    ok(n, hnp_neck_set_loadcase(n, hn_loadcase_path(loadcase)));
    expect_refused(n, hnp_neck_set_head_restraint(n, NULL, 400.0, 0.0), HNP_ERR_ARGUMENT,
                   "hnp_neck_set_head_restraint", "backset 400 mm: expected -50 .. 300 mm");
    expect_refused(n, hnp_neck_set_head_restraint(n, NULL, 10.0, -250.0), HNP_ERR_ARGUMENT,
                   "hnp_neck_set_head_restraint", "±200 mm");
    expect_refused(n, hnp_neck_set_head_restraint(n, "/nonexistent/seat.yaml", NAN, NAN),
                   HNP_ERR_MODEL, "hnp_neck_set_head_restraint", "/nonexistent/seat.yaml");
    const double bad[3] = {NAN, 0, 0}, big[3] = {0, 2e4, 0};
    expect_refused(n, hnp_neck_set_head_load(n, bad), HNP_ERR_ARGUMENT, "hnp_neck_set_head_load",
                   "fx = nan");
    expect_refused(n, hnp_neck_set_head_load(n, big), HNP_ERR_ARGUMENT, "hnp_neck_set_head_load",
                   "within ±10000");
    expect_refused(n, hnp_neck_set_head_load(n, NULL), HNP_ERR_ARGUMENT, "hnp_neck_set_head_load",
                   "NULL");
    const double pose[3] = {0, 0, 10.0}, vel[3] = {0, 0, 0};
    expect_refused(n, hnp_neck_set_restraint_motion(n, pose, vel), HNP_ERR_ARGUMENT,
                   "hnp_neck_set_restraint_motion", "pitch");
    hnp_contact c;
    expect_refused(n, hnp_neck_contact(n, &c), HNP_ERR_ORDER, "hnp_neck_contact", "not started");
    ok(n, hnp_neck_set_head_restraint(n, NULL, NAN, NAN)); /* the block's defaults */
    hnp_t1 t1;
    t1_at(0, &t1);
    const double g[2] = {0, -9.81};
    ok(n, hnp_neck_start(n, 0, &t1, g, NULL));
    expect_refused(n, hnp_neck_set_head_restraint(n, NULL, 10.0, 0.0), HNP_ERR_ORDER,
                   "hnp_neck_set_head_restraint", "before hnp_neck_start");
    const double ok_pose[3] = {0, 0, 0};
    expect_refused(n, hnp_neck_set_restraint_motion(n, ok_pose, vel), HNP_ERR_ARGUMENT,
                   "hnp_neck_set_restraint_motion", "moves with T1");
    ok(n, hnp_neck_contact(n, &c));
    assert_false(c.in_contact); /* 40 mm behind the head at the start */
    assert_true(isnan(c.t_hrc_start_s) && isnan(c.t_hrc_end_s));
    hnp_neck_free(n);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_external_moment_static_answer),
        cmocka_unit_test(test_external_force_static_answer),
        cmocka_unit_test(test_head_load_reaches_the_outputs_at_once),
        cmocka_unit_test(test_sled_run_contact_and_backset),
        cmocka_unit_test(test_host_motion_repeats_rigid_with_t1),
        cmocka_unit_test(test_state_with_contact_replays),
        cmocka_unit_test(test_bad_calls_refused),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
