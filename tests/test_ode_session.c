/*
 * test_ode_session.c - the persistent integration (model/ode.h
 * hn_ode_session, docs/model.md §14.3) against independent truths:
 *  - an undamped oscillator advanced a piece at a time follows its
 *    analytic solution cos(ωt) to the tolerance, and keeping the history
 *    takes far fewer steps than a new integration per piece (hn_ode_run);
 *  - a re-initialised session repeats a new session created at the same
 *    point bit for bit (re-initialising forgets everything);
 *  - the right-hand side is never evaluated beyond the end asked for (a
 *    stop time), so a caller may define it only up to there;
 *  - a forcing with a jump at a breakpoint inside a piece: the exact
 *    integral, and the restart counted;
 *  - a forcing switched on at a breakpoint ("from t_b on"): with the jump
 *    declared (hn_ode.has_jump) the step that ends there sees the value
 *    before it, in a run and in a session's advance across it or ending
 *    on it, and the integral is exact; declared a kink, a run's is not;
 *  - an advance that does not go forward is refused.
 */
#include "testutil.h"
#include "model/ode.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define OMEGA 20.0

typedef struct oscillator {
    double t_max; /* the largest time f was evaluated at */
    long evals;
} oscillator;

static int oscillator_rhs(double t, const double *y, double *ydot, void *data)
{
    oscillator *o = data;
    o->t_max = fmax(o->t_max, t);
    o->evals++;
    ydot[0] = y[1];
    ydot[1] = -OMEGA * OMEGA * y[0];
    return 0;
}

static hn_status keep(double t, const double *y, void *data)
{
    (void)t, (void)y, (void)data;
    return HN_OK;
}

static hn_ode oscillator_ode(oscillator *o)
{
    return (hn_ode){.n = 2, .rhs = oscillator_rhs, .user_data = o, .rtol = 1e-9, .atol = 1e-12};
}

static void test_pieces_follow_the_analytic_solution(void **state)
{
    (void)state;
    oscillator o = {0};
    hn_ode ode = oscillator_ode(&o);
    const double h = 1e-3;
    const int pieces = 1000; /* one second: about three periods */
    double y[2] = {1.0, 0.0};
    hn_ode_session *s = NULL;
    assert_int_equal(hn_ode_session_create(&ode, 0.0, y, &s), HN_OK);
    hn_ode_stats st = {0};
    double worst = 0.0;
    for (int k = 1; k <= pieces; k++) {
        double t = k * h;
        assert_int_equal(hn_ode_session_advance(s, t, NULL, 0, y, &st), HN_OK);
        assert_true(hn_ode_session_time(s) == t);
        /* never beyond the end asked for (within CVODE's round-off) */
        assert_true(o.t_max <= t * (1.0 + 1e-12));
        worst = fmax(worst, fabs(y[0] - cos(OMEGA * t)));
        worst = fmax(worst, fabs(y[1] / OMEGA + sin(OMEGA * t)));
    }
    assert_int_equal(st.rhs_evals, o.evals);
    hn_ode_session_free(s);

    /* the same pieces, a new integration each (hn_ode_run from the last state) */
    oscillator r = {0};
    hn_ode ode_r = oscillator_ode(&r);
    double z[2] = {1.0, 0.0};
    hn_ode_stats sr = {0}, one;
    for (int k = 0; k < pieces; k++) {
        assert_int_equal(hn_ode_run(&ode_r, k * h, z, h, 2, NULL, 0, keep, &one), HN_OK);
        sr.steps += one.steps;
        sr.rhs_evals += one.rhs_evals;
    }
    print_message("  oscillator over %d pieces: largest error %.2e; session %ld steps, %ld "
                  "right-hand sides; a new integration per piece %ld, %ld\n",
                  pieces, worst, st.steps, st.rhs_evals, sr.steps, sr.rhs_evals);
    assert_true(worst < 1e-6);
    assert_true(3 * st.rhs_evals < sr.rhs_evals);
    assert_true(st.steps < sr.steps);
}

/* Re-initialising forgets everything: the pieces after it repeat those of a
 * session created there, bit for bit. */
static void test_reinit_is_a_new_session(void **state)
{
    (void)state;
    oscillator o = {0};
    hn_ode ode = oscillator_ode(&o);
    double y[2] = {1.0, 0.0}, mid[2];
    hn_ode_session *a = NULL, *b = NULL;
    assert_int_equal(hn_ode_session_create(&ode, 0.0, y, &a), HN_OK);
    for (int k = 1; k <= 50; k++)
        assert_int_equal(hn_ode_session_advance(a, k * 1e-3, NULL, 0, y, NULL), HN_OK);
    memcpy(mid, y, sizeof mid);
    assert_int_equal(hn_ode_session_reinit(a, 0.05, mid), HN_OK);
    assert_int_equal(hn_ode_session_create(&ode, 0.05, mid, &b), HN_OK);
    double ya[2], yb[2];
    hn_ode_stats sa = {0}, sb = {0};
    for (int k = 51; k <= 200; k++) {
        assert_int_equal(hn_ode_session_advance(a, k * 1e-3, NULL, 0, ya, &sa), HN_OK);
        assert_int_equal(hn_ode_session_advance(b, k * 1e-3, NULL, 0, yb, &sb), HN_OK);
        assert_memory_equal(ya, yb, sizeof ya);
    }
    assert_int_equal(sa.steps, sb.steps);
    assert_int_equal(sa.rhs_evals, sb.rhs_evals);
    assert_int_equal(sa.jac_evals, sb.jac_evals);
    hn_ode_session_free(a);
    hn_ode_session_free(b);
}

/* y' = 1 before t_b and -1 after: a jump of f at a breakpoint inside the
 * piece; y(t) = t before, 2 t_b - t after. */
static int jump_rhs(double t, const double *y, double *ydot, void *data)
{
    (void)y, (void)data;
    ydot[0] = t < 0.0123 ? 1.0 : -1.0;
    return 0;
}

static void test_breakpoint_inside_a_piece(void **state)
{
    (void)state;
    hn_ode ode = {.n = 1, .rhs = jump_rhs, .rtol = 1e-10, .atol = 1e-12};
    double y[1] = {0.0};
    hn_ode_session *s = NULL;
    assert_int_equal(hn_ode_session_create(&ode, 0.0, y, &s), HN_OK);
    const double bp[1] = {0.0123};
    hn_ode_stats st = {0};
    assert_int_equal(hn_ode_session_advance(s, 0.01, bp, 1, y, &st), HN_OK);
    assert_int_equal(st.restarts, 0); /* not inside (0, 0.01) */
    assert_near(y[0], 0.01, 1e-10);
    assert_int_equal(hn_ode_session_advance(s, 0.02, bp, 1, y, &st), HN_OK);
    assert_int_equal(st.restarts, 1);
    assert_near(y[0], 2 * 0.0123 - 0.02, 1e-10);
    /* an advance that does not go forward */
    assert_int_equal(hn_ode_session_advance(s, 0.02, NULL, 0, y, NULL), HN_ERR_ARG);
    assert_non_null(strstr(hn_last_error(), "advance"));
    hn_ode_session_free(s);
}

/* y' = 0 before t_b and 1 from t_b on ("the new value from the
 * breakpoint on", as the reflex's excitation is written): y(t) =
 * max(0, t - t_b), which the BDF integrates exactly on either side. The
 * step that ends on t_b must see the 0 before it (hn_ode.has_jump); seen
 * from t_b on, the 1 lifts y(t_b) by a share of that step's length. */
#define JUMP_T 0.0123001

typedef struct step_on {
    double worst; /* the largest error of a row against max(0, t - t_b) */
    double t_max; /* the latest time f was given */
} step_on;

static int step_on_rhs(double t, const double *y, double *ydot, void *data)
{
    step_on *o = data;
    (void)y;
    o->t_max = fmax(o->t_max, t);
    ydot[0] = t >= JUMP_T ? 1.0 : 0.0;
    return 0;
}

static hn_status step_on_row(double t, const double *y, void *data)
{
    step_on *o = data;
    o->worst = fmax(o->worst, fabs(y[0] - fmax(0.0, t - JUMP_T)));
    return HN_OK;
}

/* Steps of at most 10 µs, as a run's are near a reflex's start. CVODE
 * ends the step toward a stop time 4 rounding units of the step short of
 * it, which rounds to the stop time itself once the step is small beside
 * t; or, when its steps' sum falls within its round-off of the stop time,
 * returns there without a step. Which one depends on the steps' rounding:
 * for this t_b the run, the session across it and the one ending on it
 * all step onto t_b (without has_jump f is given t_b: each check below
 * fails). */
static hn_ode step_on_ode(step_on *o, int has_jump)
{
    return (hn_ode){.n = 1,
                    .rhs = step_on_rhs,
                    .user_data = o,
                    .rtol = 1e-6,
                    .atol = 1e-9,
                    .max_step = 1e-5,
                    .has_jump = has_jump,
                    .jump_s = JUMP_T};
}

/* hn_ode_run's rows every 1 ms to 20 ms, the jump a breakpoint between
 * two of them: exact with has_jump, off by about atol with the same
 * breakpoint a kink. */
static void test_jump_seen_from_its_left_side(void **state)
{
    (void)state;
    const double bp[1] = {JUMP_T};
    double err[2];
    long steps[2];
    for (int has = 0; has < 2; has++) {
        step_on o = {0};
        hn_ode ode = step_on_ode(&o, has);
        double y[1] = {0.0};
        hn_ode_stats st = {0};
        assert_int_equal(hn_ode_run(&ode, 0.0, y, 1e-3, 21, bp, 1, step_on_row, &st), HN_OK);
        err[has] = o.worst;
        steps[has] = st.steps;
    }
    print_message("  a run: rows off by %.3g (a kink), %.3g (the jump); %ld, %ld steps\n", err[0],
                  err[1], steps[0], steps[1]);
    assert_true(err[0] > 1e-10);
    assert_true(err[1] < 1e-14);
}

/* A session's advances across the jump and ending on it (the caller then
 * re-initialises there, as the neck does), and a jump set while the
 * session runs (hn_ode_session_set_jump): f is never given t_b before the
 * integration starts afresh there, and the integral is exact. */
static void test_session_sees_a_jump_from_its_left_side(void **state)
{
    (void)state;
    const double bp[1] = {JUMP_T};
    for (int across = 1; across >= 0; across--) {
        step_on o = {0};
        hn_ode ode = step_on_ode(&o, !across); /* across: the jump learnt later */
        double y[1] = {0.0};
        hn_ode_session *s = NULL;
        assert_int_equal(hn_ode_session_create(&ode, 0.0, y, &s), HN_OK);
        assert_int_equal(hn_ode_session_advance(s, 0.01, bp, 1, y, NULL), HN_OK);
        if (across) {
            hn_ode_session_set_jump(s, 1, JUMP_T);
        } else {
            assert_int_equal(hn_ode_session_advance(s, JUMP_T, bp, 1, y, NULL), HN_OK);
            assert_true(o.t_max < JUMP_T);
            assert_true(fabs(y[0]) < 1e-14);
            assert_int_equal(hn_ode_session_reinit(s, JUMP_T, y), HN_OK);
        }
        assert_int_equal(hn_ode_session_advance(s, 0.02, bp, 1, y, NULL), HN_OK);
        print_message("  a session %s the jump: off by %.3g at 20 ms\n",
                      across ? "across" : "ending on", fabs(y[0] - (0.02 - JUMP_T)));
        assert_true(fabs(y[0] - (0.02 - JUMP_T)) < 1e-14);
        hn_ode_session_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pieces_follow_the_analytic_solution),
        cmocka_unit_test(test_reinit_is_a_new_session),
        cmocka_unit_test(test_breakpoint_inside_a_piece),
        cmocka_unit_test(test_jump_seen_from_its_left_side),
        cmocka_unit_test(test_session_sees_a_jump_from_its_left_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
