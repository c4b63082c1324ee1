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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pieces_follow_the_analytic_solution),
        cmocka_unit_test(test_reinit_is_a_new_session),
        cmocka_unit_test(test_breakpoint_inside_a_piece),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
