/* test_at_rest.c - the at-rest figures of the active neck's report page
 * (studies/at_rest.h; docs/model.md §17.6): the static load against the
 * model file's masses by hand, the figures of a trace against hand values,
 * the refusals, and the run itself: female35_active with control posture
 * holds its head (< 1° over 5 s, the load on T1 the static value within
 * 1 %), with control none the head falls. */
#include "testutil.h"
#include "studies/at_rest.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define ACTIVE HN_SOURCE_DIR "/models/female35_active.yaml"
#define PAPER HN_SOURCE_DIR "/models/female35.yaml"
#define AT_REST HN_SOURCE_DIR "/models/loadcases/at_rest.yaml"
#define STEMPER HN_SOURCE_DIR "/models/loadcases/stemper2004_passive.yaml"

/* The model files' masses by hand: head 3.47 kg and neck 0.663 kg (the
 * paper's, shared over C7..C1), gravity 9.81 m/s². */
static void test_static_load_by_hand(void **state)
{
    (void)state;
    const double W = (3.47 + 0.663) * 9.81; /* 40.54473 N */
    const char *files[2] = {ACTIVE, PAPER};
    for (int k = 0; k < 2; k++) {
        hn_model *m = hn_test_load_model(files[k]);
        assert_non_null(m);
        double got = hn_at_rest_static_load_N(m);
        print_message("  %s: static load %.6f N (by hand %.6f N)\n", hn_model_name(m), got, W);
        assert_true(fabs(got - W) < 1e-9 * W);
        hn_model_free(m);
    }
    assert_true(isnan(hn_at_rest_static_load_N(NULL)));
}

/* Three samples: figures by hand. */
static void test_figures_by_hand(void **state)
{
    (void)state;
    double t[3] = {0, 2.5, 5.0}, rel[3] = {0, 0.4, -0.7}, fx[3] = {0, 0.1, -0.2},
           fz[3] = {-40, -41, -40.2};
    hn_at_rest_trace tr = {HN_CONTROL_POSTURE, 3, t, rel, fx, fz};
    hn_at_rest_figures f;
    assert_int_equal(hn_at_rest_figures_of(&tr, 40.0, &f), HN_OK);
    assert_true(fabs(f.duration_s - 5.0) < 1e-15);
    assert_true(fabs(f.max_change_deg - 0.7) < 1e-15);
    assert_true(fabs(f.final_change_deg + 0.7) < 1e-15);
    assert_true(fabs(f.final_load_N - 40.2) < 1e-12);
    assert_true(fabs(f.final_load_pct - 100.5) < 1e-12);
    assert_true(fabs(f.final_shear_pct - 0.5) < 1e-12);
    assert_int_equal(f.angle_ok, 1);
    assert_int_equal(f.load_ok, 1);
    /* 1.2° of change and a load 1.5 % off: both fail */
    rel[1] = 1.2;
    fz[2] = -39.4;
    assert_int_equal(hn_at_rest_figures_of(&tr, 40.0, &f), HN_OK);
    assert_true(fabs(f.max_change_deg - 1.2) < 1e-15);
    assert_true(fabs(f.final_load_pct - 98.5) < 1e-12);
    assert_int_equal(f.angle_ok, 0);
    assert_int_equal(f.load_ok, 0);
    /* exactly 1 % off still settles (within 1 %) */
    fz[2] = -40.4;
    assert_int_equal(hn_at_rest_figures_of(&tr, 40.0, &f), HN_OK);
    assert_int_equal(f.load_ok, 1);
    /* refused: no static load, one sample */
    assert_int_equal(hn_at_rest_figures_of(&tr, 0.0, &f), HN_ERR_ARG);
    tr.n = 1;
    assert_int_equal(hn_at_rest_figures_of(&tr, 40.0, &f), HN_ERR_ARG);
    assert_int_equal(hn_at_rest_figures_of(NULL, 40.0, &f), HN_ERR_ARG);
}

/* The run: posture holds, none falls; a moving T1 and an unnamed mode are
 * refused. */
static void test_run(void **state)
{
    (void)state;
    hn_model *m = hn_test_load_model(ACTIVE);
    hn_loadcase *lc = NULL, *moving = NULL;
    assert_non_null(m);
    assert_int_equal(hn_loadcase_load(AT_REST, &lc), HN_OK);
    const double W = hn_at_rest_static_load_N(m);
    hn_at_rest_trace tr;
    hn_at_rest_figures f;
    assert_int_equal(hn_at_rest_run(m, 3, lc, HN_CONTROL_POSTURE, 5.0, 0.01, &tr), HN_OK);
    assert_int_equal(tr.n, 501);
    assert_true(fabs(tr.t_s[500] - 5.0) < 1e-12);
    assert_int_equal(hn_at_rest_figures_of(&tr, W, &f), HN_OK);
    print_message("  posture: largest change %.3g deg, at 5 s %.3g deg; load %.6f N = %.6f %% of "
                  "%.6f N, shear %.3g %%\n",
                  f.max_change_deg, f.final_change_deg, f.final_load_N, f.final_load_pct, W,
                  f.final_shear_pct);
    assert_int_equal(f.angle_ok, 1);
    assert_int_equal(f.load_ok, 1);
    hn_at_rest_trace_free(&tr);

    assert_int_equal(hn_at_rest_run(m, 3, lc, HN_CONTROL_NONE, 1.0, 0.01, &tr), HN_OK);
    assert_int_equal(hn_at_rest_figures_of(&tr, W, &f), HN_OK);
    print_message("  none: largest change over 1 s %.2f deg (the head falls forward: %.2f deg at "
                  "0.25 s)\n",
                  f.max_change_deg, tr.head_rel_t1_deg[25]);
    assert_true(tr.head_rel_t1_deg[25] < -30.0); /* flexion: negative */
    assert_int_equal(f.angle_ok, 0);
    hn_at_rest_trace_free(&tr);

    assert_int_equal(hn_at_rest_run(m, 3, lc, HN_CONTROL_DEFAULT, 1.0, 0.01, &tr), HN_ERR_ARG);
    assert_int_equal(hn_at_rest_run(m, 3, lc, HN_CONTROL_NONE, 20.0, 0.01, &tr), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "covers"));
    assert_int_equal(hn_loadcase_load(STEMPER, &moving), HN_OK);
    assert_int_equal(hn_at_rest_run(m, 3, moving, HN_CONTROL_NONE, 0.2, 0.01, &tr), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "T1 moves"));
    assert_null(tr.t_s);
    hn_loadcase_free(moving);
    hn_loadcase_free(lc);
    hn_model_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_static_load_by_hand),
        cmocka_unit_test(test_figures_by_hand),
        cmocka_unit_test(test_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
