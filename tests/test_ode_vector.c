/*
 * test_ode_vector.c - CVODE's vector arithmetic compiled with the project
 * (src/model/ode_vector.c) against SUNDIALS' serial vector, bit for bit:
 * every operation it replaces, every branch of the linear sum (a, b = ±1,
 * equal, opposite, zero, other; z apart from x and y or the same vector),
 * linear combinations of one to six vectors (z apart, z the first, z a
 * later one), scaled sums, norms and the vector arrays, and the dense
 * matrix's operations; then a CVODE integration and whole cases (hn_sim,
 * the passive and the active neck) the same bits with it and without.
 */
#include "testutil.h"
#include "model/ode_vector.h"
#include "model/solver.h"

#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define N 21 /* the active neck's states */
#define NV 7 /* vectors of each kind */

/* Two sets of NV vectors with the same numbers: SUNDIALS' serial (ref)
 * and the same with the project's arithmetic (own), fused operations on. */
typedef struct pair {
    SUNContext ctx;
    N_Vector ref[NV], own[NV];
} pair;

/* Numbers of every size and sign, a few zeros: where a·(x + y) and
 * a·x + a·y round apart. */
static double number(unsigned *seed)
{
    *seed = *seed * 1103515245u + 12345u;
    unsigned r = (*seed >> 8) & 0xffffu;
    if (r % 23 == 0)
        return 0.0;
    double m = (double)r / 65536.0 + 0.5;
    int e = (int)(r % 41) - 20;
    return (r & 1 ? -m : m) * pow(2.0, e) * (1.0 + 1e-3 * (r % 7));
}

static void fill(pair *p, unsigned seed)
{
    for (int k = 0; k < NV; k++)
        for (int i = 0; i < N; i++) {
            double v = number(&seed);
            NV_Ith_S(p->ref[k], i) = v;
            NV_Ith_S(p->own[k], i) = v;
        }
}

static void pair_init(pair *p)
{
    assert_int_equal(SUNContext_Create(NULL, &p->ctx), 0);
    N_Vector r = N_VNew_Serial(N, p->ctx), o = N_VNew_Serial(N, p->ctx);
    assert_int_equal(N_VEnableFusedOps_Serial(r, SUNTRUE), 0);
    assert_int_equal(N_VEnableFusedOps_Serial(o, SUNTRUE), 0);
    hn_vector_ops_use(o);
    p->ref[0] = r;
    p->own[0] = o;
    for (int k = 1; k < NV; k++) { /* clones, as CVODE makes its own */
        p->ref[k] = N_VClone(r);
        p->own[k] = N_VClone(o);
    }
}

static void pair_free(pair *p)
{
    for (int k = 0; k < NV; k++) {
        N_VDestroy(p->ref[k]);
        N_VDestroy(p->own[k]);
    }
    SUNContext_Free(&p->ctx);
}

/* Every vector of the two sets the same bits. */
static void same(const pair *p, const char *what)
{
    for (int k = 0; k < NV; k++)
        if (memcmp(N_VGetArrayPointer(p->ref[k]), N_VGetArrayPointer(p->own[k]),
                   N * sizeof(double)) != 0) {
            for (int i = 0; i < N; i++)
                if (NV_Ith_S(p->ref[k], i) != NV_Ith_S(p->own[k], i) ||
                    signbit(NV_Ith_S(p->ref[k], i)) != signbit(NV_Ith_S(p->own[k], i)))
                    print_error("%s: vector %d element %d: SUNDIALS %.17g, here %.17g\n", what, k,
                                i, NV_Ith_S(p->ref[k], i), NV_Ith_S(p->own[k], i));
            fail();
        }
}

static const double COEF[] = {1.0, -1.0, 0.0, 2.5, -2.5, 0.3, -1.0 / 3.0, 1e-7, 7e5};
enum { NCOEF = sizeof COEF / sizeof *COEF };

static void test_clones_inherit(void **state)
{
    (void)state;
    pair p;
    pair_init(&p);
    assert_ptr_equal(p.own[3]->ops->nvlinearsum, p.own[0]->ops->nvlinearsum);
    assert_ptr_not_equal(p.own[3]->ops->nvlinearsum, p.ref[0]->ops->nvlinearsum);
    assert_ptr_not_equal(p.own[3]->ops->nvlinearcombination, p.ref[0]->ops->nvlinearcombination);
    /* an optional operation the vector lacks stays absent */
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    N_Vector v = N_VNew_Serial(N, ctx);
    hn_vector_ops_use(v);
    assert_null(v->ops->nvlinearcombination);
    assert_null(v->ops->nvscaleaddmulti);
    N_VDestroy(v);
    SUNContext_Free(&ctx);
    pair_free(&p);
}

static void test_linear_sum_every_branch(void **state)
{
    (void)state;
    pair p;
    pair_init(&p);
    long apart = 0; /* elements where a(x + y) and ax + ay round apart: the test can fail */
    for (int ia = 0; ia < NCOEF; ia++)
        for (int ib = 0; ib < NCOEF; ib++)
            for (int alias = 0; alias < 3; alias++) {
                double a = COEF[ia], b = COEF[ib];
                fill(&p, 17u * (unsigned)(ia * NCOEF + ib) + (unsigned)alias);
                int z = alias == 0 ? 2 : alias == 1 ? 0 : 1; /* apart, z = x, z = y */
                N_VLinearSum(a, p.ref[0], b, p.ref[1], p.ref[z]);
                N_VLinearSum(a, p.own[0], b, p.own[1], p.own[z]);
                if (memcmp(N_VGetArrayPointer(p.ref[z]), N_VGetArrayPointer(p.own[z]),
                           N * sizeof(double)))
                    print_error("a %g b %g alias %d\n", a, b, alias);
                same(&p, "linear sum");
                for (int i = 0; i < N; i++) {
                    double x = NV_Ith_S(p.ref[3], i), y = NV_Ith_S(p.ref[4], i);
                    apart += a * (x + y) != a * x + a * y;
                }
                /* a = b and a = -b themselves, with this (a, b)'s data */
                N_VLinearSum(a, p.ref[3], a, p.ref[4], p.ref[5]);
                N_VLinearSum(a, p.own[3], a, p.own[4], p.own[5]);
                N_VLinearSum(b, p.ref[3], -b, p.ref[4], p.ref[6]);
                N_VLinearSum(b, p.own[3], -b, p.own[4], p.own[6]);
                same(&p, "linear sum, a = b, a = -b");
            }
    print_message("  %ld elements where a(x + y) != ax + ay\n", apart);
    assert_true(apart > 100);
    pair_free(&p);
}

static void test_elementwise(void **state)
{
    (void)state;
    pair p;
    pair_init(&p);
    for (int ic = 0; ic < NCOEF; ic++) {
        double c = COEF[ic];
        fill(&p, 101u + (unsigned)ic);
        N_VScale(c, p.ref[0], p.ref[2]);
        N_VScale(c, p.own[0], p.own[2]);
        N_VScale(c, p.ref[1], p.ref[1]);
        N_VScale(c, p.own[1], p.own[1]);
        N_VAddConst(p.ref[3], c, p.ref[4]);
        N_VAddConst(p.own[3], c, p.own[4]);
        N_VConst(c, p.ref[5]);
        N_VConst(c, p.own[5]);
        same(&p, "scale, add const, const");
        N_VProd(p.ref[0], p.ref[1], p.ref[2]);
        N_VProd(p.own[0], p.own[1], p.own[2]);
        N_VDiv(p.ref[3], p.ref[4], p.ref[6]); /* a zero divisor: the same inf or NaN */
        N_VDiv(p.own[3], p.own[4], p.own[6]);
        N_VAbs(p.ref[0], p.ref[3]);
        N_VAbs(p.own[0], p.own[3]);
        N_VInv(p.ref[1], p.ref[4]);
        N_VInv(p.own[1], p.own[4]);
        same(&p, "prod, div, abs, inv");
        double r1 = N_VWrmsNorm(p.ref[0], p.ref[1]), o1 = N_VWrmsNorm(p.own[0], p.own[1]);
        double r2 = N_VMaxNorm(p.ref[2]), o2 = N_VMaxNorm(p.own[2]);
        double r3 = N_VWSqrSumLocal(p.ref[3], p.ref[4]), o3 = N_VWSqrSumLocal(p.own[3], p.own[4]);
        assert_memory_equal(&r1, &o1, sizeof r1);
        assert_memory_equal(&r2, &o2, sizeof r2);
        assert_memory_equal(&r3, &o3, sizeof r3);
        assert_ptr_equal(N_VGetArrayPointer(p.own[2]), NV_DATA_S(p.own[2]));
    }
    pair_free(&p);
}

static void test_fused(void **state)
{
    (void)state;
    pair p;
    pair_init(&p);
    double c[6];
    N_Vector Xr[6], Xo[6], Yr[3], Yo[3], Zr[3], Zo[3];
    for (int nvec = 1; nvec <= 6; nvec++)
        for (int first = 0; first < NCOEF; first++)
            for (int alias = 0; alias < 3; alias++) {
                /* alias 0: z apart; 1: z = X0; 2: z = the last X */
                if (alias == 2 && nvec < 2)
                    continue;
                fill(&p, 1000u + 31u * (unsigned)(nvec * NCOEF + first) + (unsigned)alias);
                for (int i = 0; i < nvec; i++) {
                    c[i] = i == 0 ? COEF[first] : COEF[(first + 3 * i) % NCOEF];
                    Xr[i] = p.ref[i];
                    Xo[i] = p.own[i];
                }
                int z = alias == 0 ? 6 : alias == 1 ? 0 : nvec - 1;
                assert_int_equal(N_VLinearCombination(nvec, c, Xr, p.ref[z]), 0);
                assert_int_equal(N_VLinearCombination(nvec, c, Xo, p.own[z]), 0);
                same(&p, "linear combination");
            }
    /* signed zeros: a sum of -0 terms is -0 (+0 times negative
     * coefficients, -0 times positive ones) */
    for (int neg = 0; neg < 2; neg++)
        for (int nvec = 1; nvec <= 6; nvec++) {
            for (int k = 0; k < NV; k++)
                for (int i = 0; i < N; i++) {
                    double v = neg ? 0.0 : -0.0;
                    NV_Ith_S(p.ref[k], i) = v;
                    NV_Ith_S(p.own[k], i) = v;
                }
            for (int i = 0; i < nvec; i++) {
                c[i] = (neg ? -1.0 : 1.0) * (i % 2 ? 2.5 : 0.3);
                Xr[i] = p.ref[i];
                Xo[i] = p.own[i];
            }
            assert_int_equal(N_VLinearCombination(nvec, c, Xr, p.ref[6]), 0);
            assert_int_equal(N_VLinearCombination(nvec, c, Xo, p.own[6]), 0);
            assert_true(signbit(NV_Ith_S(p.ref[6], 0)));
            same(&p, "linear combination of zeros");
        }
    for (int nvec = 1; nvec <= 3; nvec++)
        for (int ic = 0; ic < NCOEF; ic++)
            for (int alias = 0; alias < 2; alias++) {
                fill(&p, 5000u + 13u * (unsigned)(nvec * NCOEF + ic) + (unsigned)alias);
                for (int i = 0; i < nvec; i++) {
                    c[i] = COEF[(ic + 2 * i) % NCOEF];
                    Yr[i] = p.ref[1 + i];
                    Yo[i] = p.own[1 + i];
                    Zr[i] = alias ? Yr[i] : p.ref[4 + i];
                    Zo[i] = alias ? Yo[i] : p.own[4 + i];
                }
                assert_int_equal(N_VScaleAddMulti(nvec, c, p.ref[0], Yr, Zr), 0);
                assert_int_equal(N_VScaleAddMulti(nvec, c, p.own[0], Yo, Zo), 0);
                same(&p, "scale add multi");
            }
    pair_free(&p);
}

static void test_vector_arrays(void **state)
{
    (void)state;
    pair p;
    pair_init(&p);
    for (int ia = 0; ia < NCOEF; ia++)
        for (int ib = 0; ib < NCOEF; ib++) {
            fill(&p, 9000u + (unsigned)(ia * NCOEF + ib));
            double a = COEF[ia], b = COEF[ib], c[2] = {a, b}, nr[2], no[2];
            N_Vector Xr[2] = {p.ref[0], p.ref[1]}, Yr[2] = {p.ref[2], p.ref[3]},
                     Zr[2] = {p.ref[4], p.ref[5]};
            N_Vector Xo[2] = {p.own[0], p.own[1]}, Yo[2] = {p.own[2], p.own[3]},
                     Zo[2] = {p.own[4], p.own[5]};
            assert_int_equal(N_VLinearSumVectorArray(2, a, Xr, b, Yr, Zr), 0);
            assert_int_equal(N_VLinearSumVectorArray(2, a, Xo, b, Yo, Zo), 0);
            assert_int_equal(N_VLinearSumVectorArray(2, a, Xr, 1.0, Yr, Yr), 0); /* Y += aX */
            assert_int_equal(N_VLinearSumVectorArray(2, a, Xo, 1.0, Yo, Yo), 0);
            assert_int_equal(N_VScaleVectorArray(2, c, Zr, Zr), 0);
            assert_int_equal(N_VScaleVectorArray(2, c, Zo, Zo), 0);
            assert_int_equal(N_VWrmsNormVectorArray(2, Xr, Yr, nr), 0);
            assert_int_equal(N_VWrmsNormVectorArray(2, Xo, Yo, no), 0);
            assert_memory_equal(nr, no, sizeof nr);
            same(&p, "vector arrays");
            assert_int_equal(N_VConstVectorArray(2, a, Xr), 0);
            assert_int_equal(N_VConstVectorArray(2, a, Xo), 0);
            same(&p, "const vector array");
        }
    pair_free(&p);
}

static void test_dense_matrix(void **state)
{
    (void)state;
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    SUNMatrix R = SUNDenseMatrix(N, N, ctx), O = SUNDenseMatrix(N, N, ctx);
    hn_dense_ops_use(O);
    SUNMatrix Rc = SUNMatClone(R), Oc = SUNMatClone(O); /* CVODE's saved Jacobian */
    assert_ptr_equal(Oc->ops->scaleaddi, O->ops->scaleaddi);
    assert_ptr_not_equal(Oc->ops->scaleaddi, R->ops->scaleaddi);
    unsigned seed = 77u;
    for (int ic = 0; ic < NCOEF; ic++) {
        for (int k = 0; k < N * N; k++) {
            double v = number(&seed);
            SM_DATA_D(R)[k] = SM_DATA_D(O)[k] = v;
            v = number(&seed);
            SM_DATA_D(Rc)[k] = SM_DATA_D(Oc)[k] = v;
        }
        double c = COEF[ic];
        assert_int_equal(SUNMatScaleAddI(c, R), 0);
        assert_int_equal(SUNMatScaleAddI(c, O), 0);
        assert_memory_equal(SM_DATA_D(R), SM_DATA_D(O), N * N * sizeof(double));
        assert_int_equal(SUNMatScaleAdd(c, R, Rc), 0);
        assert_int_equal(SUNMatScaleAdd(c, O, Oc), 0);
        assert_memory_equal(SM_DATA_D(R), SM_DATA_D(O), N * N * sizeof(double));
        assert_int_equal(SUNMatCopy(R, Rc), 0);
        assert_int_equal(SUNMatCopy(O, Oc), 0);
        assert_memory_equal(SM_DATA_D(Rc), SM_DATA_D(Oc), N * N * sizeof(double));
    }
    assert_int_equal(SUNMatZero(O), 0);
    for (int k = 0; k < N * N; k++)
        assert_true(SM_DATA_D(O)[k] == 0.0 && !signbit(SM_DATA_D(O)[k]));
    SUNMatrix small = SUNDenseMatrix(3, 3, ctx);
    assert_int_not_equal(SUNMatCopy(O, small), 0); /* shapes that differ: refused */
    SUNMatDestroy(small);
    SUNMatDestroy(R);
    SUNMatDestroy(O);
    SUNMatDestroy(Rc);
    SUNMatDestroy(Oc);
    SUNContext_Free(&ctx);
}

/* A damped oscillator chain, the neck's size: y = (θ, θ̇), θ̈_i = −k_i θ_i − c θ̇_i + coupling. */
static int oscillators(sunrealtype t, N_Vector y, N_Vector yd, void *u)
{
    (void)u;
    const double *a = N_VGetArrayPointer(y);
    double *d = N_VGetArrayPointer(yd);
    const int n = 8;
    for (int i = 0; i < n; i++) {
        double left = i ? a[i - 1] : 0.0, right = i + 1 < n ? a[i + 1] : 0.0;
        d[i] = a[n + i];
        d[n + i] = -400.0 * (i + 1) * a[i] - 3.0 * a[n + i] + 50.0 * (left + right - 2.0 * a[i]) +
                   20.0 * sin(30.0 * t) * (i == 0);
    }
    return 0;
}

static void integrate(int own, double out[16], long *steps)
{
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    N_Vector y = N_VNew_Serial(16, ctx);
    assert_int_equal(N_VEnableFusedOps_Serial(y, SUNTRUE), 0);
    if (own)
        hn_vector_ops_use(y);
    for (int i = 0; i < 16; i++)
        NV_Ith_S(y, i) = i < 8 ? 0.01 * (i + 1) : 0.0;
    void *cv = CVodeCreate(CV_BDF, ctx);
    SUNMatrix A = SUNDenseMatrix(16, 16, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    assert_int_equal(CVodeInit(cv, oscillators, 0.0, y), CV_SUCCESS);
    assert_int_equal(CVodeSStolerances(cv, 1e-6, 1e-9), CV_SUCCESS);
    assert_int_equal(CVodeSetLinearSolver(cv, LS, A), CV_SUCCESS);
    double t;
    assert_true(CVode(cv, 0.25, y, &t, CV_NORMAL) >= 0);
    assert_int_equal(CVodeGetNumSteps(cv, steps), CV_SUCCESS);
    assert_int_equal(CVodeGetDky(cv, t, 1, y), CV_SUCCESS);
    memcpy(out, N_VGetArrayPointer(y), 16 * sizeof *out);
    CVodeFree(&cv);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
}

static void test_cvode_same_bits(void **state)
{
    (void)state;
    double a[16], b[16];
    long sa, sb;
    integrate(0, a, &sa);
    integrate(1, b, &sb);
    print_message("  CVODE, 16 states to 0.25 s: %ld and %ld steps\n", sa, sb);
    assert_int_equal(sa, sb);
    assert_true(sa > 100);
    assert_memory_equal(a, b, sizeof a);
}

/* A whole case, every channel, with the project's arithmetic and SUNDIALS':
 * the passive neck (the Schur solver's blocks) and the active one (a dense
 * matrix for its Newton systems). */
static void case_same_bits(const char *model)
{
    hn_model *m;
    assert_int_equal(hn_model_load(model, &m), HN_OK);
    hn_sim *s[2];
    for (int own = 0; own < 2; own++) {
        hn_solver o;
        hn_solver_production(&o);
        o.own_vector_ops = own;
        assert_int_equal(hn_sim_create(m, 3, &s[own]), HN_OK);
        assert_int_equal(hn_sim_set_solver(s[own], &o), HN_OK);
        assert_int_equal(hn_sim_run(s[own]), HN_OK);
    }
    size_t rows = hn_sim_row_count(s[0]);
    int nch = hn_sim_channel_count(s[0]);
    assert_int_equal(nch, hn_sim_channel_count(s[1]));
    assert_true(nch > 20);
    for (int k = 0; k < nch; k++) {
        const char *name = hn_sim_channel_name(s[0], k);
        assert_memory_equal(hn_sim_channel(s[0], name), hn_sim_channel(s[1], name),
                            rows * sizeof(double));
    }
    hn_sim_stats a, b;
    hn_sim_stats_get(s[0], &a);
    hn_sim_stats_get(s[1], &b);
    assert_int_equal(a.steps, b.steps);
    assert_int_equal(a.rhs_evals, b.rhs_evals);
    hn_sim_free(s[0]);
    hn_sim_free(s[1]);
    hn_model_free(m);
}

static void test_case_same_bits(void **state)
{
    (void)state;
    case_same_bits(HN_SOURCE_DIR "/models/female35.yaml");
    case_same_bits(HN_SOURCE_DIR "/models/female35_active.yaml");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clones_inherit),  cmocka_unit_test(test_linear_sum_every_branch),
        cmocka_unit_test(test_elementwise),     cmocka_unit_test(test_fused),
        cmocka_unit_test(test_vector_arrays),   cmocka_unit_test(test_dense_matrix),
        cmocka_unit_test(test_cvode_same_bits), cmocka_unit_test(test_case_same_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
