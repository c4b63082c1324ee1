/*
 * test_ode_fine.c - the samples between the outputs (ode.h fine_rate,
 * docs/model.md §13.7): from each CVODE step's Taylor terms they are
 * CVODE's own interpolant, so they agree with CVodeGetDky at each sample
 * (fine_by_dky) to rounding, and both follow the analytic solution of a
 * damped oscillator to the integration's error; the steps, and so the
 * outputs, are the same bits either way.
 */
#include "testutil.h"
#include "model/ode.h"

#include <math.h>
#include <string.h>

/* x'' = -w² x - 2 z w x', x(0) = 1, x'(0) = 0 */
static const double W = 30.0, Z = 0.1;

static int rhs(double t, const double *y, double *f, void *data)
{
    (void)t;
    (void)data;
    f[0] = y[1];
    f[1] = -W * W * y[0] - 2.0 * Z * W * y[1];
    return 0;
}

static void exact(double t, double *x, double *v, double *a)
{
    double wd = W * sqrt(1.0 - Z * Z), e = exp(-Z * W * t), c = cos(wd * t), s = sin(wd * t);
    double k = Z * W / wd;
    *x = e * (c + k * s);
    *v = -e * (W * W / wd) * s;
    *a = -W * W * *x - 2.0 * Z * W * *v;
}

enum { NOUT = 101, PER = 10, NFINE = (NOUT - 1) * PER };

typedef struct record {
    double fine[NFINE][3]; /* x, x', x'' */
    double out[NOUT][2];
    int nfine, nout;
} record;

static hn_status on_fine(double t, const double *y, const double *yp, void *data)
{
    record *r = data;
    long j = lround(t / 1e-4);
    assert_true(j > 0 && j < NFINE && j % PER != 0);
    r->fine[j][0] = y[0];
    r->fine[j][1] = y[1];
    r->fine[j][2] = yp[1];
    r->nfine++;
    return HN_OK;
}

static hn_status on_out(double t, const double *y, void *data)
{
    record *r = data;
    (void)t;
    r->out[r->nout][0] = y[0];
    r->out[r->nout][1] = y[1];
    r->nout++;
    return HN_OK;
}

static void run(int by_dky, record *r, hn_ode_stats *st)
{
    memset(r, 0, sizeof *r);
    hn_ode ode = {.n = 2,
                  .rhs = rhs,
                  .user_data = r,
                  .rtol = 1e-7,
                  .atol = 1e-9,
                  .fine_rate = on_fine,
                  .fine_per_out = PER,
                  .fine_by_dky = by_dky};
    double y[2] = {1.0, 0.0};
    assert_int_equal(hn_ode_run(&ode, 0.0, y, 1e-3, NOUT, NULL, 0, on_out, st), HN_OK);
    assert_int_equal(r->nout, NOUT);
    assert_int_equal(r->nfine, NFINE - (NOUT - 1)); /* every sample but the outputs */
}

static void test_taylor_terms_are_cvodes_interpolant(void **state)
{
    (void)state;
    static record a, b;
    hn_ode_stats sa, sb;
    run(0, &a, &sa);
    run(1, &b, &sb);
    assert_int_equal(sa.steps, sb.steps);
    assert_memory_equal(a.out, b.out, sizeof a.out); /* the same steps, the same outputs */
    double same = 0.0, err[3] = {0, 0, 0};
    for (int j = 1; j < NFINE; j++) {
        if (j % PER == 0)
            continue;
        double ex[3];
        exact(j * 1e-4, &ex[0], &ex[1], &ex[2]);
        const double scale[3] = {1.0, W, W * W};
        for (int k = 0; k < 3; k++) {
            same = fmax(same, fabs(a.fine[j][k] - b.fine[j][k]) / scale[k]);
            err[k] = fmax(err[k], fabs(a.fine[j][k] - ex[k]) / scale[k]);
        }
    }
    print_message("  Taylor terms against CVodeGetDky: %.2e; against the solution: x %.2e, "
                  "x' %.2e, x'' %.2e (scaled by 1, w, w²)\n",
                  same, err[0], err[1], err[2]);
    assert_true(same < 1e-13);                          /* rounding */
    assert_true(err[0] < 1e-4 && err[1] < 1e-4);        /* the integration's error */
    assert_true(err[2] < 1e-3 && err[2] > 10.0 * same); /* the derivative's, not rounding */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_taylor_terms_are_cvodes_interpolant),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
