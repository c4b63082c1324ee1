/*
 * test_ode_reduced.c - CVODE's Newton systems with the positions
 * eliminated (src/model/ode_reduced.c, docs/model.md §14.5) against the
 * dense system P x = b, P = I − γ J, for J = [0, I, 0; random rows] as the
 * dynamics' Jacobian has it (the first k rows exactly [0, I, 0]); and a
 * matrix without that form (a difference quotient's round-off in a
 * position row), which must be solved whole and as exactly.
 */
#include "testutil.h"
#include "model/control.h"
#include "model/ode_reduced.h"

#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

static double uniform(void) { return 2.0 * rand() / ((double)RAND_MAX + 1.0) - 1.0; }

/* P = I − γ J into A (column-major), J's first k rows [0, I, 0], the
 * others random with a dominant (stiff) diagonal. */
static void newton_matrix(SUNMatrix A, int n, int k, double gamma, unsigned seed)
{
    double *a = SUNDenseMatrix_Data(A);
    srand(seed);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double J = i < k ? (j == k + i ? 1.0 : 0.0) : 50.0 * uniform() - (i == j ? 3e3 : 0.0);
            a[i + j * n] = (i == j ? 1.0 : 0.0) - gamma * J;
        }
}

/* The largest |P x − b| / max |b| for the solver's x. */
static double residual(SUNMatrix A, int n, const double *x, const double *b)
{
    const double *a = SUNDenseMatrix_Data(A);
    double r = 0.0, bmax = 0.0;
    for (int i = 0; i < n; i++) {
        double v = -b[i];
        for (int j = 0; j < n; j++)
            v += a[i + j * n] * x[j];
        r = fmax(r, fabs(v));
        bmax = fmax(bmax, fabs(b[i]));
    }
    return r / bmax;
}

/* Solve with the reduced solver; the residual, and the whole factorisations
 * it did. */
static double solve(SUNContext ctx, SUNMatrix A, int n, int k, long *wholes)
{
    SUNLinearSolver LS = hn_reduced_solver_create(n, k, ctx);
    N_Vector x = N_VNew_Serial(n, ctx), b = N_VNew_Serial(n, ctx);
    assert_true(LS && x && b);
    double *bb = N_VGetArrayPointer(b);
    for (int i = 0; i < n; i++)
        bb[i] = uniform() * (i < k ? 1e-3 : 1.0);
    assert_int_equal(SUNLinSolInitialize(LS), 0);
    assert_int_equal(SUNLinSolSetup(LS, A), 0);
    assert_int_equal(SUNLinSolSolve(LS, A, x, b, 0.0), 0);
    double r = residual(A, n, N_VGetArrayPointer(x), bb);
    *wholes = hn_reduced_solver_full_setups(LS);
    SUNLinSolFree(LS);
    N_VDestroy(x);
    N_VDestroy(b);
    return r;
}

static void test_reduced_solves_the_dense_system(void **state)
{
    (void)state;
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    for (int k = 1; k <= HN_MAX_BODIES; k++)
        for (int extra = 0; extra <= HN_CONTROL_STATES; extra += HN_CONTROL_STATES) {
            const int n = 2 * k + extra;
            SUNMatrix A = SUNDenseMatrix(n, n, ctx);
            newton_matrix(A, n, k, 2.5e-5 * k, 31u * (unsigned)n + (unsigned)k);
            long wholes = -1;
            double r = solve(ctx, A, n, k, &wholes);
            assert_true(r < 1e-13);
            assert_int_equal(wholes, 0); /* the reduced system, not the whole one */
            SUNMatDestroy(A);
        }
    SUNContext_Free(&ctx);
}

static void test_other_matrices_are_solved_whole(void **state)
{
    (void)state;
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    const int k = 8, n = 2 * k + HN_CONTROL_STATES;
    SUNMatrix A = SUNDenseMatrix(n, n, ctx);
    newton_matrix(A, n, k, 1e-4, 7u);
    double *a = SUNDenseMatrix_Data(A);
    a[3 + (k + 3) * n] *= 1.0 + 4e-16; /* a rate's slope 1 by a difference quotient */
    a[2 + (k + 5) * n] = 3e-12;        /* and a stray entry */
    long wholes = -1;
    double r = solve(ctx, A, n, k, &wholes);
    assert_true(r < 1e-13);
    assert_int_equal(wholes, 1);
    SUNMatDestroy(A);
    assert_null(hn_reduced_solver_create(n, 0, ctx));
    assert_null(hn_reduced_solver_create(n, n, ctx)); /* 2k > n */
    SUNContext_Free(&ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reduced_solves_the_dense_system),
        cmocka_unit_test(test_other_matrices_are_solved_whole),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
