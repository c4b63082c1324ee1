/*
 * test_plugin_stepping.c - the stepped neck's integrator across
 * communication steps (docs/model.md §14.3):
 *  - a new CVODE every step (the stepping before) and one CVODE
 *    re-initialised every step give the same bits: re-initialising forgets
 *    everything;
 *  - keeping the history agrees with restarting every step to well inside
 *    the coupling error (0.005° of head angle rel. T1 on case 3's sled
 *    pulse at 1 ms steps) for a third of the right-hand sides or less;
 *  - the integrator starts afresh exactly where the rules say: the start,
 *    hnp_neck_restart, a save, T1's state or the head load at a step's start
 *    beyond the join tolerances (not within them, and not when put back),
 *    gravity changed, the damping's knot on a communication point; and
 *    nowhere else on a smooth pulse;
 *  - the join tolerances at their edges.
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
static double G[2];

static int group_setup(void **state)
{
    (void)state;
    int rc = hn_test_load_default_case(MODEL, &model, &loadcase, &input);
    G[1] = -hn_neck_model_gravity(model);
    return rc;
}

static int group_teardown(void **state)
{
    (void)state;
    hn_test_free_case(model, loadcase, input);
    return 0;
}

static hn_neck_t1 t1_at(double t)
{
    hn_prescribed_t1 p;
    assert_int_equal(hn_neck_prescribed_t1(model, loadcase, input, t, &p), HN_OK);
    return p.t1;
}

/* A neck of case 3 on the default load case, started at 0. */
static hn_neck *neck(hn_neck_stepping mode, int passive)
{
    hn_neck *n = NULL;
    assert_int_equal(hn_neck_create(model, 3, &n), HN_OK);
    assert_int_equal(hn_neck_set_loadcase(n, loadcase), HN_OK);
    assert_int_equal(hn_neck_set_stepping(n, mode, 0), HN_OK);
    if (passive)
        assert_int_equal(hn_neck_set_passive(n, 1), HN_OK);
    hn_neck_t1 t1 = t1_at(0.0);
    assert_int_equal(hn_neck_start(n, 0.0, &t1, G), HN_OK);
    return n;
}

static void step(hn_neck *n, double t, hn_neck_output *o)
{
    hn_neck_t1 t1 = t1_at(t);
    assert_int_equal(hn_neck_step(n, t, &t1, G), HN_OK);
    assert_int_equal(hn_neck_output_get(n, o), HN_OK);
}

static long starts(const hn_neck *n)
{
    hn_neck_stats s;
    hn_neck_stats_get(n, &s);
    return s.integrator_starts;
}

static void test_reinit_every_step_is_a_new_cvode(void **state)
{
    (void)state;
    hn_neck *a = neck(HN_NECK_STEP_RESTART, 0), *b = neck(HN_NECK_STEP_REINIT, 0);
    hn_neck_output oa, ob;
    for (int k = 1; k <= 120; k++) { /* across the damping's onset at 80 ms */
        step(a, k * 1e-3, &oa);
        step(b, k * 1e-3, &ob);
        assert_memory_equal(&oa, &ob, sizeof oa);
    }
    assert_int_equal(starts(a), 120);
    assert_int_equal(starts(b), 120);
    hn_neck_free(a);
    hn_neck_free(b);
}

static void test_history_kept_agrees_for_less_work(void **state)
{
    (void)state;
    hn_neck *a = neck(HN_NECK_STEP_RESTART, 0), *b = neck(HN_NECK_STEP_PERSIST, 0);
    hn_neck_output oa, ob;
    double worst = 0.0;
    for (int k = 1; k <= 250; k++) {
        step(a, k * 1e-3, &oa);
        step(b, k * 1e-3, &ob);
        worst = fmax(worst, fabs(oa.head_rel_t1_flexion_rad - ob.head_rel_t1_flexion_rad));
    }
    hn_neck_stats sa, sb;
    hn_neck_stats_get(a, &sa);
    hn_neck_stats_get(b, &sb);
    print_message("  250 steps of 1 ms: head rel. T1 within %.2e deg; right-hand sides %ld "
                  "restarting, %ld keeping the history; integrator starts %ld, %ld\n",
                  worst / DEG, sa.rhs_evals, sb.rhs_evals, sa.integrator_starts,
                  sb.integrator_starts);
    assert_true(worst / DEG < 0.005);
    assert_true(3 * sb.rhs_evals <= sa.rhs_evals);
    /* the start and the damping's knots at 80, 120, 150 and 180 ms, all
     * communication points: five */
    assert_int_equal(sb.integrator_starts, 5);
    hn_neck_free(a);
    hn_neck_free(b);
}

/* The steps from t: one more integrator start (1) or none (0). */
static void expect_start(hn_neck *n, double *t, int fresh, const char *what)
{
    long before = starts(n);
    hn_neck_output o;
    *t += 1e-3;
    step(n, *t, &o);
    if (starts(n) - before != fresh)
        fail_msg("%s: %ld integrator starts, expected %d", what, starts(n) - before, fresh);
}

static void test_starts_where_the_rules_say(void **state)
{
    (void)state;
    hn_neck *n = neck(HN_NECK_STEP_PERSIST, 1); /* passive: c(0) throughout, no knots */
    double t = 0.0;
    expect_start(n, &t, 1, "the first step");
    for (int k = 0; k < 30; k++)
        expect_start(n, &t, 0, "a smooth pulse");
    hn_neck_restart(n);
    expect_start(n, &t, 1, "after hn_neck_restart");
    expect_start(n, &t, 0, "the step after it");

    /* T1's state replaced at the neck's time */
    hn_neck_t1 now = t1_at(t), off = now;
    assert_int_equal(hn_neck_set_t1(n, &now), HN_OK);
    expect_start(n, &t, 0, "T1 replaced by the same state");
    now = t1_at(t);
    off.acc[0] = now.acc[0] + 0.5 * HN_NECK_JOIN_ACCEL_MPS2;
    memcpy(off.pose, now.pose, sizeof off.pose);
    memcpy(off.vel, now.vel, sizeof off.vel);
    off.acc[1] = now.acc[1];
    off.acc[2] = now.acc[2];
    assert_int_equal(hn_neck_set_t1(n, &off), HN_OK);
    expect_start(n, &t, 0, "T1's acceleration within the join tolerance");
    now = t1_at(t);
    off = now;
    off.acc[0] += 2.0 * HN_NECK_JOIN_ACCEL_MPS2;
    assert_int_equal(hn_neck_set_t1(n, &off), HN_OK);
    expect_start(n, &t, 1, "T1's acceleration beyond the join tolerance");
    now = t1_at(t);
    off = now;
    off.pose[2] += 2.0 * HN_NECK_JOIN_PITCH_RAD;
    assert_int_equal(hn_neck_set_t1(n, &off), HN_OK);
    expect_start(n, &t, 1, "T1's pitch beyond the join tolerance");
    now = t1_at(t);
    off = now;
    off.vel[0] += 1.0; /* replaced, then put back (an FMU's held inputs) */
    assert_int_equal(hn_neck_set_t1(n, &off), HN_OK);
    assert_int_equal(hn_neck_set_t1(n, &now), HN_OK);
    expect_start(n, &t, 0, "T1 replaced and put back");

    /* the head load, held */
    double load[3] = {0.5 * HN_NECK_JOIN_HEAD_FORCE_N, 0.0, 0.0};
    assert_int_equal(hn_neck_set_head_load(n, load), HN_OK);
    expect_start(n, &t, 0, "a head load within the join tolerance");
    load[2] = 2.0 * HN_NECK_JOIN_HEAD_MOMENT_NM;
    assert_int_equal(hn_neck_set_head_load(n, load), HN_OK);
    expect_start(n, &t, 1, "a head moment beyond the join tolerance");
    expect_start(n, &t, 0, "the load held");

    /* gravity */
    const double g0[2] = {G[0], G[1]};
    G[0] = 1e-3;
    expect_start(n, &t, 1, "gravity changed");
    G[0] = g0[0];
    expect_start(n, &t, 1, "gravity changed back");
    expect_start(n, &t, 0, "gravity held");

    /* a save is a restart point; a restore starts afresh */
    size_t size = hn_neck_state_size(n);
    void *buf = malloc(size);
    assert_non_null(buf);
    assert_int_equal(hn_neck_state_save(n, buf, size), HN_OK);
    double t_saved = t;
    expect_start(n, &t, 1, "after a save");
    expect_start(n, &t, 0, "the step after it");
    assert_int_equal(hn_neck_state_restore(n, buf, size), HN_OK);
    t = t_saved;
    expect_start(n, &t, 1, "after a restore");
    free(buf);
    hn_neck_free(n);
}

/* The damping's onset knot at 80 ms on a communication point: the step
 * from it starts afresh; inside a step it is a breakpoint (no start at the
 * step's start). */
static void test_knot_on_a_communication_point(void **state)
{
    (void)state;
    hn_neck *n = neck(HN_NECK_STEP_PERSIST, 0);
    double t = 0.0;
    for (int k = 0; k < 79; k++)
        expect_start(n, &t, k == 0, "before the knot");
    assert_near(t, 0.079, 1e-12);
    expect_start(n, &t, 0, "the step to the knot");
    expect_start(n, &t, 1, "the step from the knot");
    hn_neck_free(n);

    n = neck(HN_NECK_STEP_PERSIST, 0);
    hn_neck_output o;
    step(n, 0.0795, &o);
    long before = starts(n);
    step(n, 0.0805, &o); /* the knot inside */
    assert_int_equal(starts(n) - before, 0);
    hn_neck_free(n);
}

/* Through the C ABI: hnp_neck_restart takes a neck, changes no output, and
 * the step after it starts CVODE afresh: from its first, tiny step at
 * order one, so more integrator steps and right-hand sides than the step
 * before. */
static void test_abi_restart(void **state)
{
    (void)state;
    assert_int_equal(hnp_neck_restart(NULL), HNP_ERR_ARGUMENT);
    assert_non_null(strstr(hnp_last_error(), "hnp_neck_restart"));
    hnp_neck *n = NULL;
    assert_int_equal(hnp_neck_create_shared(model, 3, &n), HNP_OK);
    assert_int_equal(hnp_neck_restart(n), HNP_OK); /* before the start: nothing to do */
    assert_int_equal(hnp_neck_set_passive(n, 1), HNP_OK);
    hn_neck_t1 t1 = t1_at(0.0);
    hnp_output o, o2;
    assert_int_equal(hnp_neck_start(n, 0.0, (const hnp_t1 *)&t1, G, &o), HNP_OK);
    long rhs[40], solver[40];
    for (int k = 1; k <= 40; k++) {
        if (k == 30) {
            assert_int_equal(hnp_neck_output(n, &o), HNP_OK);
            assert_int_equal(hnp_neck_restart(n), HNP_OK);
            assert_int_equal(hnp_neck_output(n, &o2), HNP_OK);
            assert_memory_equal(&o, &o2, sizeof o);
        }
        t1 = t1_at(k * 1e-4);
        assert_int_equal(hnp_neck_step(n, k * 1e-4, (const hnp_t1 *)&t1, G, NULL), HNP_OK);
        assert_int_equal(hnp_neck_counts(n, NULL, &solver[k - 1], &rhs[k - 1]), HNP_OK);
    }
    long at = rhs[29] - rhs[28], before = rhs[28] - rhs[27];
    long steps_at = solver[29] - solver[28], steps_before = solver[28] - solver[27];
    print_message("  the step before hnp_neck_restart: %ld CVODE steps, %ld right-hand sides; "
                  "the step after: %ld, %ld\n",
                  steps_before, before, steps_at, at);
    assert_true(steps_at >= steps_before + 3); /* the climb from CVODE's first step */
    assert_true(at >= before + 4);
    hnp_neck_free(n);
}

static void test_join_tolerances_at_their_edges(void **state)
{
    (void)state;
    const hn_neck_t1 a = {.pose = {0.1, 0.2, 0.3}, .vel = {1, 2, 3}, .acc = {10, 20, 30}};
    hn_neck_t1 b = a;
    assert_true(hn_neck_t1_joins(&a, &b));
    const double tol[9] = {
        HN_NECK_JOIN_POSE_M,     HN_NECK_JOIN_POSE_M,     HN_NECK_JOIN_PITCH_RAD,
        HN_NECK_JOIN_SPEED_MPS,  HN_NECK_JOIN_SPEED_MPS,  HN_NECK_JOIN_RATE_RADPS,
        HN_NECK_JOIN_ACCEL_MPS2, HN_NECK_JOIN_ACCEL_MPS2, HN_NECK_JOIN_ALPHA_RADPS2};
    for (int i = 0; i < 9; i++) {
        double *x = i < 3 ? &b.pose[i] : i < 6 ? &b.vel[i - 3] : &b.acc[i - 6];
        const double x0 = *x;
        *x = x0 + 0.9 * tol[i];
        assert_true(hn_neck_t1_joins(&a, &b));
        *x = x0 - 1.1 * tol[i];
        assert_false(hn_neck_t1_joins(&a, &b));
        *x = NAN;
        assert_false(hn_neck_t1_joins(&a, &b));
        *x = x0;
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reinit_every_step_is_a_new_cvode),
        cmocka_unit_test(test_history_kept_agrees_for_less_work),
        cmocka_unit_test(test_starts_where_the_rules_say),
        cmocka_unit_test(test_knot_on_a_communication_point),
        cmocka_unit_test(test_abi_restart),
        cmocka_unit_test(test_join_tolerances_at_their_edges),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
