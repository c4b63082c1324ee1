/*
 * test_case_accuracy.c - the production configuration's accuracy (issue
 * 25's targets, docs/model.md §13.7): on the five cases and on case 3
 * under the Stemper passive load case, for female35 and female35_active,
 * the head angle relative to T1 stays within 0.01° and head x within
 * 0.01 mm of a converged run (the chain at rtol 1e-10, atol 1e-12, the
 * settling run as tight; the chain is Simbody's system to ~1e-8°,
 * test_chain). A loose run (rtol 3e-3) breaks the bound, so the check can
 * tell.
 */
#include "testutil.h"
#include "model/channels.h"
#include "model/solver.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct errs {
    double deg, mm;
} errs;

static hn_sim *run(const hn_model *m, int number, const hn_loadcase *lc, const hn_input *in,
                   const hn_solver *o, double rtol, double atol)
{
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, number, &s), HN_OK);
    if (lc) {
        assert_int_equal(hn_sim_set_loadcase(s, lc), HN_OK);
        assert_int_equal(hn_sim_set_input(s, in), HN_OK);
    }
    if (o)
        assert_int_equal(hn_sim_set_solver(s, o), HN_OK);
    if (rtol > 0)
        assert_int_equal(hn_sim_set_tolerances(s, rtol, atol), HN_OK);
    if (hn_sim_run(s) != HN_OK)
        fail_msg("case %d: %s", number, hn_last_error());
    return s;
}

static errs compare(const hn_sim *a, const hn_sim *ref)
{
    errs e = {0, 0};
    const char *rel = hn_channel_name(HN_CH_HEAD_REL_T1), *x = hn_channel_name(HN_CH_HEAD_X);
    const double *a1 = hn_sim_channel(a, rel), *r1 = hn_sim_channel(ref, rel);
    const double *a2 = hn_sim_channel(a, x), *r2 = hn_sim_channel(ref, x);
    assert_true(a1 && r1 && a2 && r2);
    assert_int_equal(hn_sim_row_count(a), hn_sim_row_count(ref));
    for (size_t i = 0; i < hn_sim_row_count(a); i++) {
        e.deg = fmax(e.deg, fabs(a1[i] - r1[i]));
        e.mm = fmax(e.mm, fabs(a2[i] - r2[i]));
    }
    return e;
}

/* The production run and a loose one against the converged run. */
static void one(const hn_model *m, int number, const hn_loadcase *lc, const hn_input *in,
                const char *what)
{
    hn_solver tight;
    hn_solver_production(&tight);
    tight.settle_tolerance_factor = 1.0;
    hn_sim *ref = run(m, number, lc, in, &tight, 1e-10, 1e-12);
    hn_sim *prod = run(m, number, lc, in, NULL, 0, 0);
    hn_sim *loose = run(m, number, lc, in, NULL, 3e-3, 3e-4);
    errs p = compare(prod, ref), l = compare(loose, ref);
    print_message("  %s case %d %s: production %.1e deg, %.1e mm; rtol 3e-3: %.1e deg, %.1e mm\n",
                  hn_model_name(m), number, what, p.deg, p.mm, l.deg, l.mm);
    assert_true(p.deg <= 0.01);
    assert_true(p.mm <= 0.01);
    assert_true(l.deg > 0.01 || l.mm > 0.01);
    hn_sim_free(ref);
    hn_sim_free(prod);
    hn_sim_free(loose);
}

static void model_cases(const char *path)
{
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    if (hn_model_load(path, &m) != HN_OK ||
        hn_loadcase_load("models/loadcases/stemper2004_passive.yaml", &lc) != HN_OK ||
        hn_input_load(hn_loadcase_input_path(lc), &in) != HN_OK)
        fail_msg("%s", hn_last_error());
    for (int c = 1; c <= 5; c++)
        one(m, c, NULL, NULL, "(its default load case)");
    one(m, 3, lc, in, "(Stemper passive)");
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
}

static void test_female35(void **state)
{
    (void)state;
    model_cases("models/female35.yaml");
}

static void test_female35_active(void **state)
{
    (void)state;
    model_cases("models/female35_active.yaml");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_female35),
        cmocka_unit_test(test_female35_active),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
