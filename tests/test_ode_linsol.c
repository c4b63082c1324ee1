/*
 * test_ode_linsol.c - the Schur-complement solver of CVODE's Newton
 * systems (src/model/ode_linsol.c, docs/model.md §13.6) against the dense
 * 2n × 2n matrix P = I − γ J built by hand from J = [0, I; M⁻¹ Dq, M⁻¹ Du]
 * (M⁻¹ by Cholesky, chain.h), and through CVODE on a problem whose
 * solution is known in closed form; the kinematic rows' elimination
 * (hn_kinematic_solver) against the residual of the dense P = I − γ J of a
 * Jacobian with rows [0, I, 0] and dense other rows (the active neck's
 * shape), and a matrix without those rows factored whole.
 */
#include "testutil.h"
#include "model/chain.h"
#include "model/ode.h"
#include "model/ode_linsol.h"

#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

/* A reproducible symmetric positive definite n × n matrix (row-major):
 * B Bᵀ + n I with B's entries in [-1, 1). */
static void spd(int n, unsigned seed, double *M)
{
    double B[HN_MAX_BODIES * HN_MAX_BODIES];
    srand(seed);
    for (int k = 0; k < n * n; k++)
        B[k] = 2.0 * rand() / ((double)RAND_MAX + 1.0) - 1.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double v = i == j ? n : 0.0;
            for (int k = 0; k < n; k++)
                v += B[i * n + k] * B[j * n + k];
            M[i * n + j] = 1e-3 * v;
        }
}

/* P x − b by the dense P, for x the Schur solver's answer. */
static void test_schur_solves_the_dense_system(void **state)
{
    (void)state;
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    for (int n = 1; n <= HN_MAX_BODIES; n++) {
        const int N = 2 * n;
        SUNMatrix A = hn_blockmat_create(n, ctx);
        SUNMatrix saved = SUNMatClone(A);
        SUNLinearSolver LS = hn_schur_solver_create(n, ctx);
        assert_true(A && saved && LS);
        double *M, *dq, *du;
        assert_int_equal(SUNMatZero(A), 0);
        hn_blockmat_blocks(A, &M, &dq, &du);
        spd(n, 17u + (unsigned)n, M);
        for (int j = 0; j < n; j++) { /* springs and dampers, one with a negative slope */
            dq[j] = j == 1 ? 0.3 : -(5.0 + j);
            du[j] = -(0.2 + 0.1 * j);
        }
        assert_int_equal(SUNMatCopy(A, saved), 0); /* CVODE keeps J and copies it back */
        const double gamma = 3.7e-4;
        assert_int_equal(SUNMatScaleAddI(-gamma, A), 0);
        assert_int_equal(SUNLinSolInitialize(LS), 0);
        assert_int_equal(SUNLinSolSetup(LS, A), 0);
        /* the dense P by hand */
        double Minv[HN_MAX_BODIES * HN_MAX_BODIES], P[4 * HN_MAX_BODIES * HN_MAX_BODIES] = {0};
        double *Ms;
        hn_blockmat_blocks(saved, &Ms, &dq, &du);
        assert_true(hn_spd_inverse(n, Ms, Minv));
        for (int i = 0; i < N; i++)
            P[i * N + i] = 1.0;
        for (int i = 0; i < n; i++) {
            P[i * N + n + i] -= gamma;
            for (int j = 0; j < n; j++) {
                P[(n + i) * N + j] -= gamma * Minv[i * n + j] * dq[j];
                P[(n + i) * N + n + j] -= gamma * Minv[i * n + j] * du[j];
            }
        }
        N_Vector b = N_VNew_Serial(N, ctx), x = N_VNew_Serial(N, ctx);
        double *bb = N_VGetArrayPointer(b), *xx = N_VGetArrayPointer(x);
        for (int i = 0; i < N; i++)
            bb[i] = sin(1.0 + 3.0 * i) * (i < n ? 1e-3 : 1.0);
        assert_int_equal(SUNLinSolSolve(LS, A, x, b, 0.0), 0);
        double worst = 0.0, scale = 0.0;
        for (int i = 0; i < N; i++) {
            double r = -bb[i];
            for (int j = 0; j < N; j++)
                r += P[i * N + j] * xx[j];
            worst = fmax(worst, fabs(r));
            scale = fmax(scale, fabs(bb[i]));
        }
        /* and the matrix's own product agrees with the dense one */
        double Px[2 * HN_MAX_BODIES], dense[2 * HN_MAX_BODIES];
        hn_blockmat_apply(A, xx, Px);
        double apply = 0.0;
        for (int i = 0; i < N; i++) {
            dense[i] = 0.0;
            for (int j = 0; j < N; j++)
                dense[i] += P[i * N + j] * xx[j];
            apply = fmax(apply, fabs(Px[i] - dense[i]));
        }
        if (n == HN_MAX_BODIES || n == 8)
            print_message("  n = %d: |P x - b| %.2e of |b| %.2e; apply %.2e\n", n, worst, scale,
                          apply);
        assert_true(worst < 1e-12 * scale);
        assert_true(apply < 1e-12 * scale);
        N_VDestroy(b);
        N_VDestroy(x);
        SUNLinSolFree(LS);
        SUNMatDestroy(saved);
        SUNMatDestroy(A);
    }
    SUNContext_Free(&ctx);
}

/* Two decoupled damped oscillators with a coupled mass matrix, through
 * CVODE with the blocks: M θ̈ = −K θ − C θ̇ with M = [2 1; 1 3],
 * K = diag(50, 80), C = diag(0.4, 0.9). Against the same problem with the
 * dense Jacobian the two solutions agree to the tolerances, and the blocks
 * reach the answer of a tight run. */
typedef struct osc {
    double M[4], k[2], c[2];
} osc;

static int osc_rhs(double t, const double *y, double *ydot, void *data)
{
    (void)t;
    const osc *o = data;
    double f[2] = {-o->k[0] * y[0] - o->c[0] * y[2], -o->k[1] * y[1] - o->c[1] * y[3]}, a[2];
    if (!hn_spd_solve(2, o->M, f, a))
        return -1;
    ydot[0] = y[2];
    ydot[1] = y[3];
    ydot[2] = a[0];
    ydot[3] = a[1];
    return 0;
}

static int osc_blocks(double t, const double *y, double *M, double *dq, double *du, void *data)
{
    (void)t;
    (void)y;
    const osc *o = data;
    memcpy(M, o->M, sizeof o->M);
    for (int j = 0; j < 2; j++) {
        dq[j] = -o->k[j];
        du[j] = -o->c[j];
    }
    return 0;
}

static double last_y[4];
static hn_status keep(double t, const double *y, void *data)
{
    (void)t;
    (void)data;
    memcpy(last_y, y, sizeof last_y);
    return HN_OK;
}

static void run_osc(const osc *o, double rtol, int blocks, double out[4], hn_ode_stats *st)
{
    hn_ode ode = {.n = 4,
                  .rhs = osc_rhs,
                  .user_data = (void *)o,
                  .rtol = rtol,
                  .atol = rtol * 1e-2,
                  .jac_blocks = blocks ? osc_blocks : NULL};
    double y[4] = {0.1, -0.05, 0.0, 1.0};
    assert_int_equal(hn_ode_run(&ode, 0.0, y, 0.01, 101, NULL, 0, keep, st), HN_OK);
    memcpy(out, last_y, sizeof last_y);
}

static void test_cvode_with_the_blocks(void **state)
{
    (void)state;
    const osc o = {.M = {2, 1, 1, 3}, .k = {50, 80}, .c = {0.4, 0.9}};
    double tight[4], blk[4], dq[4];
    hn_ode_stats s1, s2, s3;
    run_osc(&o, 1e-11, 0, tight, &s1);
    run_osc(&o, 1e-6, 1, blk, &s2);
    run_osc(&o, 1e-6, 0, dq, &s3); /* CVODE's own difference quotients */
    double e_blk = 0, e_dq = 0;
    for (int i = 0; i < 4; i++) {
        e_blk = fmax(e_blk, fabs(blk[i] - tight[i]));
        e_dq = fmax(e_dq, fabs(dq[i] - tight[i]));
    }
    print_message("  at 1 s: blocks %.2e (%ld steps, %ld Jacobians), difference quotients "
                  "%.2e (%ld steps)\n",
                  e_blk, s2.steps, s2.jac_evals, e_dq, s3.steps);
    assert_true(s2.jac_evals > 0 && s2.jac_rhs_evals == 0);
    assert_true(e_blk < 1e-4);
    assert_true(e_blk < 10.0 * e_dq + 1e-6);
}

/* |P x − b| / |b| for the dense N × N P (column-major SUNDenseMatrix). */
static double residual(SUNMatrix P, const double *x, const double *b, int N)
{
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < N; i++) {
        double v = -b[i];
        for (int j = 0; j < N; j++)
            v += SM_ELEMENT_D(P, i, j) * x[j];
        worst = fmax(worst, fabs(v));
        scale = fmax(scale, fabs(b[i]));
    }
    return worst / scale;
}

static void test_kinematic_rows_eliminated(void **state)
{
    (void)state;
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    const int n = 8, N = 2 * n + 5;
    for (int broken = 0; broken < 2; broken++) {
        SUNMatrix A = SUNDenseMatrix(N, N, ctx);
        SUNLinearSolver LS = hn_kinematic_solver_create(N, n, ctx);
        assert_true(A && LS);
        SUNMatZero(A);
        srand(7u);
        for (int i = 0; i < n; i++)
            SM_ELEMENT_D(A, i, n + i) = 1.0; /* θ̇ = u */
        for (int i = n; i < N; i++)          /* the rest dense, stiff */
            for (int j = 0; j < N; j++)
                SM_ELEMENT_D(A, i, j) =
                    (i == j ? -400.0 : 0.0) + 50.0 * (2.0 * rand() / (double)RAND_MAX - 1.0);
        if (broken) /* not kinematic any more: the whole LU */
            SM_ELEMENT_D(A, 2, 5) = 0.5;
        const double gamma = 2.3e-3;
        assert_int_equal(SUNMatScaleAddI(-gamma, A), 0); /* P = I − γ J, as CVODE forms it */
        assert_int_equal(SUNLinSolInitialize(LS), 0);
        assert_int_equal(SUNLinSolSetup(LS, A), 0);
        assert_int_equal(hn_kinematic_solver_reduced(LS), !broken);
        N_Vector b = N_VNew_Serial(N, ctx), x = N_VNew_Serial(N, ctx);
        double *bb = N_VGetArrayPointer(b);
        for (int i = 0; i < N; i++)
            bb[i] = cos(0.5 + 2.0 * i) * (i < n ? 1e-3 : 1.0);
        assert_int_equal(SUNLinSolSolve(LS, A, x, b, 0.0), 0);
        double r = residual(A, N_VGetArrayPointer(x), bb, N);
        print_message("  %s: relative residual %.2e\n", broken ? "whole LU" : "reduced 13 x 13", r);
        assert_true(r < 1e-14);
        N_VDestroy(b);
        N_VDestroy(x);
        SUNLinSolFree(LS);
        SUNMatDestroy(A);
    }
    assert_null(hn_kinematic_solver_create(9, 5, ctx)); /* 2 nq > N */
    SUNContext_Free(&ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_schur_solves_the_dense_system),
        cmocka_unit_test(test_cvode_with_the_blocks),
        cmocka_unit_test(test_kinematic_rows_eliminated),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
