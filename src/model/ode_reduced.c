/* ode_reduced.c - CVODE's Newton systems with the positions eliminated
 * (ode_reduced.h). */
#include "model/ode_reduced.h"
#include "model/control.h"
#include "model/ode_linsol.h"

#include <stdlib.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct reduced {
    int n, k;
    int whole;                                /* the last set-up factored the whole matrix */
    double g;                                 /* γ, read off P's first row */
    long wholes;                              /* set-ups that factored the whole matrix */
    double LU[HN_MAX_STATE * HN_MAX_STATE];   /* row-major, m × m (or n × n) */
    double Pwq[HN_MAX_STATE * HN_MAX_BODIES]; /* P's rows k.., columns ..k, row-major */
    int piv[HN_MAX_STATE];
    sunindextype last_flag;
} reduced;

static reduced *solver_of(SUNLinearSolver S) { return (reduced *)S->content; }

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

/* Whether the first k rows of the column-major n × n a are exactly
 * [I, -g I, 0]. */
static int has_positions(const double *a, int n, int k, double g)
{
    for (int i = 0; i < k; i++)
        for (int j = 0; j < n; j++) {
            double want = j == i ? 1.0 : j == k + i ? -g : 0.0;
            if (a[i + (size_t)j * n] != want)
                return 0;
        }
    return 1;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    reduced *r = solver_of(S);
    const int n = r->n, k = r->k, m = n - k;
    if (SUNDenseMatrix_Rows(A) != n || SUNDenseMatrix_Columns(A) != n)
        return r->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
    const double *a = SUNDenseMatrix_Data(A);
    r->g = -a[(size_t)k * n];
    r->whole = !has_positions(a, n, k, r->g);
    int zero;
    if (r->whole) { /* not of the form: the whole matrix */
        r->wholes++;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                r->LU[i * n + j] = a[i + (size_t)j * n];
        zero = hn_lu_factor(n, r->LU, r->piv);
    } else { /* P_ww + γ P_wq on x_u's columns */
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < k; j++)
                r->Pwq[i * k + j] = a[(k + i) + (size_t)j * n];
            for (int j = 0; j < m; j++)
                r->LU[i * m + j] =
                    a[(k + i) + (size_t)(k + j) * n] + (j < k ? r->g * r->Pwq[i * k + j] : 0.0);
        }
        zero = hn_lu_factor(m, r->LU, r->piv);
    }
    r->last_flag = zero;
    return zero ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector bv, realtype tol)
{
    (void)A;
    (void)tol;
    reduced *r = solver_of(S);
    const int n = r->n, k = r->k, m = n - k;
    const double *b = N_VGetArrayPointer(bv);
    double *out = N_VGetArrayPointer(x), v[HN_MAX_STATE];
    if (r->whole) {
        for (int i = 0; i < n; i++)
            v[i] = b[i];
        hn_lu_solve(n, r->LU, r->piv, v);
        for (int i = 0; i < n; i++)
            out[i] = v[i];
    } else {
        for (int i = 0; i < m; i++) { /* b_w - P_wq b_q */
            double s = b[k + i];
            for (int j = 0; j < k; j++)
                s -= r->Pwq[i * k + j] * b[j];
            v[i] = s;
        }
        hn_lu_solve(m, r->LU, r->piv, v);
        for (int j = 0; j < k; j++)
            out[j] = b[j] + r->g * v[j]; /* x_q = b_q + γ x_u (b read before out is written) */
        for (int i = 0; i < m; i++)
            out[k + i] = v[i];
    }
    r->last_flag = 0;
    return SUNLS_SUCCESS;
}

static sunindextype ls_last_flag(SUNLinearSolver S) { return solver_of(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long *lrw, long *liw)
{
    (void)S;
    *lrw = (long)(sizeof(reduced) / sizeof(double));
    *liw = HN_MAX_STATE;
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

SUNLinearSolver hn_reduced_solver_create(int n, int k, SUNContext ctx)
{
    if (k < 1 || k > HN_MAX_BODIES || 2 * k > n || n > HN_MAX_STATE)
        return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S)
        return NULL;
    reduced *r = calloc(1, sizeof *r);
    if (!r) {
        SUNLinSolFreeEmpty(S);
        return NULL;
    }
    r->n = n;
    r->k = k;
    S->content = r;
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

long hn_reduced_solver_full_setups(SUNLinearSolver S) { return S ? solver_of(S)->wholes : 0; }
