/*
 * test_input_hint.c - T1's motion with the caller's interval hint
 * (model/input.h hn_input_t1_state_hint) is the motion without it, bit for
 * bit, whatever the hint: the walk from the hint and the bisection find
 * the one sample interval that holds t, and the rails' direction kept in
 * the hint is the one asked for. Times as an integration asks for
 * them (forward by a step, back to an output inside it), far jumps, every
 * sample time itself, the ends and beyond them (clamped).
 */
#include "testutil.h"
#include "model/input.h"

#include <math.h>
#include <string.h>

#define INPUT HN_SOURCE_DIR "/models/inputs/jari_synthetic_t1.csv"

static const double origin[2] = {0.02, 0.03};

/* The state at t with a hint, against the state from a hint the walk
 * cannot use (past the last interval: bisection alone). */
static void expect_same(const hn_input *in, double t, hn_input_hint *hint)
{
    hn_t1_state a, b;
    hn_input_hint far = {.lo = in->n + 5};
    hn_input_t1_state_hint(in, t, 4.0, 0.1, origin, hint, &a);
    hn_input_t1_state_hint(in, t, 4.0, 0.1, origin, &far, &b);
    if (memcmp(&a, &b, sizeof a))
        fail_msg("t = %.17g s: the state with the hint differs from the bisection's", t);
    assert_true(hint->lo == far.lo); /* the same interval */
}

static void test_hint_changes_nothing(void **state)
{
    (void)state;
    hn_input *in = NULL;
    if (hn_input_load(INPUT, &in) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_true(in->n > 100);
    const double t0 = in->t[0], t1 = in->t[in->n - 1], dt = (t1 - t0) / (double)(in->n - 1);
    hn_input_hint hint = {0};
    /* an integration's pattern: ahead by a step of 0.3-7 samples, back to a
     * fine sample or an output inside it */
    unsigned long r = 12345;
    for (double t = t0; t < t1;) {
        r = r * 6364136223846793005UL + 1442695040888963407UL;
        double step = dt * (0.3 + 6.7 * (double)(r >> 11) / 9007199254740992.0);
        expect_same(in, t + step, &hint);
        expect_same(in, t + 0.5 * step, &hint);
        t += step;
    }
    for (size_t i = 0; i < in->n; i++) /* every sample, and just below it */
        for (int k = 0; k < 2; k++) {
            double t = k ? nextafter(in->t[i], -INFINITY) : in->t[i];
            expect_same(in, t, &hint);
        }
    const double jumps[] = {t1, t0, 0.5 * (t0 + t1), t1 + 1.0, t0 - 1.0, t1 - 0.1 * dt, t0};
    for (size_t k = 0; k < sizeof jumps / sizeof *jumps; k++)
        expect_same(in, jumps[k], &hint);
    /* another rail angle with the same hint: that angle's rails */
    for (int k = 0; k < 3; k++) {
        double rail = 0.1 + 0.2 * k, t = t0 + 0.3 * (t1 - t0);
        hn_t1_state a, b;
        hn_input_t1_state_hint(in, t, 4.0, rail, origin, &hint, &a);
        hn_input_t1_state(in, t, 4.0, rail, origin, &b);
        assert_memory_equal(&a, &b, sizeof a);
    }
    hn_input_free(in);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hint_changes_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
