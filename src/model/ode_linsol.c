/* ode_linsol.c - the structured Newton matrix and its Schur-complement
 * solver (see ode_linsol.h for the algebra). */
#include "model/ode_linsol.h"
#include "model/chain.h"
#include "model/ode_vector.h"

#include <math.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <stdlib.h>
#include <string.h>

/* P = α J + β I with J's blocks M (row-major), dq, du. */
typedef struct blockmat {
    int n;
    double alpha, beta;
    double M[HN_MAX_BODIES * HN_MAX_BODIES], dq[HN_MAX_BODIES], du[HN_MAX_BODIES];
} blockmat;

static blockmat *content(SUNMatrix A) { return (blockmat *)A->content; }

static SUNMatrix_ID mat_id(SUNMatrix A)
{
    (void)A;
    return SUNMATRIX_CUSTOM;
}

static void mat_destroy(SUNMatrix A)
{
    if (!A)
        return;
    free(A->content);
    A->content = NULL;
    SUNMatFreeEmpty(A);
}

static int mat_zero(SUNMatrix A)
{
    blockmat *b = content(A);
    int n = b->n;
    memset(b, 0, sizeof *b);
    b->n = n;
    return 0;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)
{
    *content(B) = *content(A);
    return 0;
}

/* A = c A + I */
static int mat_scaleaddi(realtype c, SUNMatrix A)
{
    blockmat *b = content(A);
    b->alpha *= c;
    b->beta = b->beta * c + 1.0;
    return 0;
}

static int mat_space(SUNMatrix A, long *lrw, long *liw)
{
    (void)A;
    *lrw = (long)(sizeof(blockmat) / sizeof(double));
    *liw = 1;
    return 0;
}

static SUNMatrix mat_clone(SUNMatrix A) { return hn_blockmat_create(content(A)->n, A->sunctx); }

SUNMatrix hn_blockmat_create(int n, SUNContext ctx)
{
    if (n < 1 || n > HN_MAX_BODIES)
        return NULL;
    SUNMatrix A = SUNMatNewEmpty(ctx);
    if (!A)
        return NULL;
    blockmat *b = calloc(1, sizeof *b);
    if (!b) {
        SUNMatFreeEmpty(A);
        return NULL;
    }
    b->n = n;
    A->content = b;
    A->ops->getid = mat_id;
    A->ops->clone = mat_clone;
    A->ops->destroy = mat_destroy;
    A->ops->zero = mat_zero;
    A->ops->copy = mat_copy;
    A->ops->scaleaddi = mat_scaleaddi;
    A->ops->space = mat_space;
    return A;
}

void hn_blockmat_blocks(SUNMatrix A, double **M, double **dq, double **du)
{
    blockmat *b = content(A);
    b->alpha = 1.0;
    b->beta = 0.0;
    *M = b->M;
    *dq = b->dq;
    *du = b->du;
}

/* out = M x (n) */
static void mul_M(const blockmat *b, const double *x, double *out)
{
    const int n = b->n;
    for (int i = 0; i < n; i++) {
        double v = 0.0;
        for (int j = 0; j < n; j++)
            v += b->M[i * n + j] * x[j];
        out[i] = v;
    }
}

/* P x = (β x₁ + α x₂, β x₂ + α M⁻¹ (Dq x₁ + Du x₂)): M⁻¹ by a solve with
 * the Cholesky factor, only for the tests. */
void hn_blockmat_apply(SUNMatrix A, const double *x, double *out)
{
    const blockmat *b = content(A);
    const int n = b->n;
    double f[HN_MAX_BODIES] = {0}, g[HN_MAX_BODIES] = {0};
    for (int j = 0; j < n; j++)
        f[j] = b->dq[j] * x[j] + b->du[j] * x[n + j];
    if (!hn_spd_solve(n, b->M, f, g))
        memset(g, 0, sizeof g);
    for (int i = 0; i < n; i++) {
        out[i] = b->beta * x[i] + b->alpha * x[n + i];
        out[n + i] = b->beta * x[n + i] + b->alpha * g[i];
    }
}

/* ---- the solver ------------------------------------------------------------ */

typedef struct schur {
    int n;
    double alpha, beta; /* of the matrix factored */
    double LU[HN_MAX_BODIES * HN_MAX_BODIES];
    int piv[HN_MAX_BODIES];
    long last_flag;
} schur;

static schur *solver_of(SUNLinearSolver S) { return (schur *)S->content; }

static SUNLinearSolver_Type ls_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID ls_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int ls_initialize(SUNLinearSolver S)
{
    solver_of(S)->last_flag = 0;
    return SUNLS_SUCCESS;
}

/* LU with partial pivoting of the n × n row-major a, in place, U's
 * diagonal kept as its reciprocals (lu_solve multiplies by them); the row
 * swapped into place k in piv[k]. Returns 0, or k + 1 for a zero pivot. */
static int lu_factor(int n, double *a, int *piv)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
                p = i;
        piv[k] = p;
        if (a[p * n + k] == 0.0)
            return k + 1;
        if (p != k)
            for (int j = 0; j < n; j++) {
                double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
        double inv = 1.0 / a[k * n + k];
        for (int i = k + 1; i < n; i++) {
            double l = a[i * n + k] *= inv;
            for (int j = k + 1; j < n; j++)
                a[i * n + j] -= l * a[k * n + j];
        }
        a[k * n + k] = inv;
    }
    return 0;
}

/* x = A⁻¹ x from lu_factor's P A = L U (whole rows swapped, so P first;
 * U's diagonal as its reciprocals). */
static void lu_solve(int n, const double *a, const int *piv, double *x)
{
    for (int k = 0; k < n; k++) {
        double t = x[piv[k]];
        x[piv[k]] = x[k];
        x[k] = t;
    }
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i < n; i++)
            x[i] -= a[i * n + k] * x[k];
    for (int i = n - 1; i >= 0; i--) {
        double v = x[i];
        for (int j = i + 1; j < n; j++)
            v -= a[i * n + j] * x[j];
        x[i] = v * a[i * n + i];
    }
}

/* Factor S = β² M - α² Dq + α β Du. */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    schur *s = solver_of(S);
    const blockmat *b = content(A);
    const int n = b->n;
    if (n != s->n || b->beta == 0.0)
        return s->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
    const double a = b->alpha, be = b->beta;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            s->LU[i * n + j] = be * be * b->M[i * n + j];
    for (int j = 0; j < n; j++)
        s->LU[j * n + j] += -a * a * b->dq[j] + a * be * b->du[j];
    s->alpha = a;
    s->beta = be;
    int zero = lu_factor(n, s->LU, s->piv);
    s->last_flag = zero;
    return zero ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector bv, realtype tol)
{
    (void)tol;
    schur *s = solver_of(S);
    const blockmat *b = content(A);
    const int n = b->n;
    const double *rhs = hn_nv_data(bv);
    double *out = hn_nv_data(x);
    double b1[HN_MAX_BODIES], x2[HN_MAX_BODIES];
    memcpy(b1, rhs, (size_t)n * sizeof *b1);
    mul_M(b, rhs + n, x2);
    for (int i = 0; i < n; i++)
        x2[i] = s->beta * x2[i] - s->alpha * b->dq[i] * b1[i];
    lu_solve(n, s->LU, s->piv, x2);
    for (int i = 0; i < n; i++) {
        out[i] = (b1[i] - s->alpha * x2[i]) / s->beta;
        out[n + i] = x2[i];
    }
    s->last_flag = 0;
    return SUNLS_SUCCESS;
}

static sunindextype ls_last_flag(SUNLinearSolver S) { return solver_of(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long *lrw, long *liw)
{
    (void)S;
    *lrw = (long)(sizeof(schur) / sizeof(double));
    *liw = HN_MAX_BODIES;
    return SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S)
{
    if (!S)
        return SUNLS_SUCCESS;
    free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver hn_schur_solver_create(int n, SUNContext ctx)
{
    if (n < 1 || n > HN_MAX_BODIES)
        return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S)
        return NULL;
    schur *s = calloc(1, sizeof *s);
    if (!s) {
        SUNLinSolFreeEmpty(S);
        return NULL;
    }
    s->n = n;
    S->content = s;
    S->ops->gettype = ls_type;
    S->ops->getid = ls_id;
    S->ops->initialize = ls_initialize;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->lastflag = ls_last_flag;
    S->ops->space = ls_space;
    S->ops->free = ls_free;
    return S;
}

/* ---- the kinematic rows eliminated (hn_kinematic_solver) ------------------ */

typedef struct kinematic {
    int N, nq;
    int reduced;  /* the last set-up found the structure */
    double gamma; /* −P[0][nq] */
    double *LU;   /* (N − nq)² reduced, or N² whole, row-major */
    double *P1;   /* the reduced rows' columns for x₁: (N − nq) × nq */
    int *piv;
    long last_flag;
} kinematic;

static kinematic *kin_of(SUNLinearSolver S) { return (kinematic *)S->content; }

/* P's first nq rows are [I, −γ I, 0] exactly (CVODE's I − γJ of J's
 * [0, I, 0]): their γ, or NAN. */
static double kinematic_gamma(SUNMatrix A, int N, int nq)
{
    double g = -SM_ELEMENT_D(A, 0, nq);
    for (int i = 0; i < nq; i++)
        for (int j = 0; j < N; j++) {
            double want = j == i ? 1.0 : j == nq + i ? -g : 0.0;
            if (SM_ELEMENT_D(A, i, j) != want)
                return NAN;
        }
    return g;
}

static int kin_setup(SUNLinearSolver S, SUNMatrix A)
{
    kinematic *k = kin_of(S);
    const int N = k->N, nq = k->nq, m = N - nq;
    if (SM_ROWS_D(A) != N || SM_COLUMNS_D(A) != N)
        return k->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
    k->gamma = kinematic_gamma(A, N, nq);
    k->reduced = !isnan(k->gamma);
    if (!k->reduced) { /* a whole LU */
        for (int i = 0; i < N; i++)
            for (int j = 0; j < N; j++)
                k->LU[i * N + j] = SM_ELEMENT_D(A, i, j);
        int zero = lu_factor(N, k->LU, k->piv);
        k->last_flag = zero;
        return zero ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
    }
    for (int r = 0; r < m; r++) {
        for (int c = 0; c < nq; c++)
            k->P1[r * nq + c] = SM_ELEMENT_D(A, nq + r, c);
        for (int c = 0; c < m; c++) /* x₂'s columns take γ times x₁'s */
            k->LU[r * m + c] =
                SM_ELEMENT_D(A, nq + r, nq + c) + (c < nq ? k->gamma * k->P1[r * nq + c] : 0.0);
    }
    int zero = lu_factor(m, k->LU, k->piv);
    k->last_flag = zero;
    return zero ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int kin_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector bv, realtype tol)
{
    (void)A;
    (void)tol;
    kinematic *k = kin_of(S);
    const int N = k->N, nq = k->nq, m = N - nq;
    const double *b = hn_nv_data(bv);
    double *out = hn_nv_data(x);
    if (!k->reduced) {
        memmove(out, b, (size_t)N * sizeof *out);
        lu_solve(N, k->LU, k->piv, out);
    } else {
        double z[HN_MAX_BODIES * 2 + 8];
        for (int r = 0; r < m; r++) {
            double v = b[nq + r];
            for (int c = 0; c < nq; c++)
                v -= k->P1[r * nq + c] * b[c];
            z[r] = v;
        }
        lu_solve(m, k->LU, k->piv, z);
        for (int i = 0; i < nq; i++)
            out[i] = b[i] + k->gamma * z[i];
        memcpy(out + nq, z, (size_t)m * sizeof *z);
    }
    k->last_flag = 0;
    return SUNLS_SUCCESS;
}

static sunindextype kin_last_flag(SUNLinearSolver S) { return kin_of(S)->last_flag; }

static int kin_initialize(SUNLinearSolver S)
{
    kin_of(S)->last_flag = 0;
    return SUNLS_SUCCESS;
}

static int kin_free(SUNLinearSolver S)
{
    if (!S)
        return SUNLS_SUCCESS;
    kinematic *k = kin_of(S);
    if (k) {
        free(k->LU);
        free(k->P1);
        free(k->piv);
        free(k);
    }
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

int hn_kinematic_solver_reduced(SUNLinearSolver S) { return kin_of(S)->reduced; }

SUNLinearSolver hn_kinematic_solver_create(int N, int nq, SUNContext ctx)
{
    if (nq < 1 || 2 * nq > N || N - nq > 2 * HN_MAX_BODIES + 8)
        return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S)
        return NULL;
    kinematic *k = calloc(1, sizeof *k);
    if (k) {
        k->N = N;
        k->nq = nq;
        k->LU = malloc((size_t)N * N * sizeof *k->LU);
        k->P1 = malloc((size_t)(N - nq) * nq * sizeof *k->P1);
        k->piv = malloc((size_t)N * sizeof *k->piv);
    }
    S->content = k;
    if (!k || !k->LU || !k->P1 || !k->piv) {
        kin_free(S);
        return NULL;
    }
    S->ops->gettype = ls_type;
    S->ops->getid = ls_id;
    S->ops->initialize = kin_initialize;
    S->ops->setup = kin_setup;
    S->ops->solve = kin_solve;
    S->ops->lastflag = kin_last_flag;
    S->ops->free = kin_free;
    return S;
}
