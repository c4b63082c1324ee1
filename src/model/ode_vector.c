/*
 * ode_vector.c - CVODE's vector arithmetic at the project's optimisation
 * (see ode_vector.h).
 *
 * Every element is computed by the serial vector's own expression. Its
 * linear sum picks one of ten loops by the values of a and b (and whether
 * z is x or y). Those for a or b = ±1, which it tries first, give the bits
 * of a·x + b·y (a product by ±1 is exact, and x − y is x + (−y), zeros'
 * signs included); of the others, a = b gives a·(x + y), a = −b gives
 * a·(x − y), and the rest a·x + b·y. So z = one of three expressions,
 * element by element: the same bits, which
 * tests/test_ode_vector.c checks against SUNDIALS' serial vector on every
 * branch. A linear combination is c₀x₀ + c₁x₁ + … summed in order (its two-
 * vector form is the linear sum above), a scaled sum a_i·x + y_i, a norm
 * the squares of x_i·w_i summed in order.
 */
#include "model/ode_vector.h"

#include <math.h>
#include <nvector/nvector_serial.h>
#include <string.h>
#include <sunmatrix/sunmatrix_dense.h>

static long length(N_Vector v) { return (long)NV_LENGTH_S(v); }

static void lin(double a, const double *x, double b, const double *y, double *z, long n)
{
    const int unit = a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0;
    if (unit) /* the serial vector's branches for ±1 come first */
        for (long i = 0; i < n; i++)
            z[i] = a * x[i] + b * y[i];
    else if (a == b)
        for (long i = 0; i < n; i++)
            z[i] = a * (x[i] + y[i]);
    else if (a == -b)
        for (long i = 0; i < n; i++)
            z[i] = a * (x[i] - y[i]);
    else
        for (long i = 0; i < n; i++)
            z[i] = a * x[i] + b * y[i];
}

static void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z)
{
    lin(a, hn_nv_data(x), b, hn_nv_data(y), hn_nv_data(z), length(z));
}

static void set_const(double c, N_Vector z)
{
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = hn_nv_data(x), *yd = hn_nv_data(y);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = xd[i] * yd[i];
}

static void quotient(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = hn_nv_data(x), *yd = hn_nv_data(y);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = xd[i] / yd[i];
}

static void scale(double c, N_Vector x, N_Vector z)
{
    const double *xd = hn_nv_data(x);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = c * xd[i];
}

static void absolute(N_Vector x, N_Vector z)
{
    const double *xd = hn_nv_data(x);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = fabs(xd[i]);
}

static void inverse(N_Vector x, N_Vector z)
{
    const double *xd = hn_nv_data(x);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, double b, N_Vector z)
{
    const double *xd = hn_nv_data(x);
    double *zd = hn_nv_data(z);
    for (long i = 0, n = length(z); i < n; i++)
        zd[i] = xd[i] + b;
}

static double weighted_squares(N_Vector x, N_Vector w)
{
    const double *xd = hn_nv_data(x), *wd = hn_nv_data(w);
    double sum = 0.0;
    for (long i = 0, n = length(x); i < n; i++) {
        double p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

static double wrms_norm(N_Vector x, N_Vector w)
{
    return sqrt(weighted_squares(x, w) / (double)length(x));
}

static double max_norm(N_Vector x)
{
    const double *xd = hn_nv_data(x);
    double m = 0.0;
    for (long i = 0, n = length(x); i < n; i++)
        if (fabs(xd[i]) > m)
            m = fabs(xd[i]);
    return m;
}

/* z = Σ c_i X_i, i = 0 .. nvec − 1, in order (z may be any X_i); one
 * vector is c₀X₀, the serial vector's scale. */
static int linear_combination(int nvec, double *c, N_Vector *X, N_Vector z)
{
    if (nvec < 1)
        return -1;
    const long n = length(z);
    double *zd = hn_nv_data(z);
    if (nvec == 2) {
        lin(c[0], hn_nv_data(X[0]), c[1], hn_nv_data(X[1]), zd, n);
        return 0;
    }
    for (int i = 1; i < nvec; i++)
        if (X[i] == z) { /* z is read after its first term: the serial order, vector by vector */
            scale(c[0], X[0], z);
            for (int k = 1; k < nvec; k++) {
                const double *xk = hn_nv_data(X[k]);
                for (long j = 0; j < n; j++)
                    zd[j] += c[k] * xk[j];
            }
            return 0;
        }
    const double *x0 = hn_nv_data(X[0]);
    for (long j = 0; j < n; j++) {
        double v = c[0] * x0[j];
        for (int i = 1; i < nvec; i++)
            v += c[i] * hn_nv_data(X[i])[j];
        zd[j] = v;
    }
    return 0;
}

/* Z_i = a_i x + Y_i. */
static int scale_add_multi(int nvec, double *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    const long n = length(x);
    const double *xd = hn_nv_data(x);
    for (int i = 0; i < nvec; i++) {
        const double *yd = hn_nv_data(Y[i]);
        double *zd = hn_nv_data(Z[i]);
        for (long j = 0; j < n; j++)
            zd[j] = a[i] * xd[j] + yd[j];
    }
    return 0;
}

static int linear_sum_array(int nvec, double a, N_Vector *X, double b, N_Vector *Y, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        linear_sum(a, X[i], b, Y[i], Z[i]);
    return 0;
}

static int scale_array(int nvec, double *c, N_Vector *X, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        scale(c[i], X[i], Z[i]);
    return 0;
}

static int const_array(int nvec, double c, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        set_const(c, Z[i]);
    return 0;
}

static int wrms_norm_array(int nvec, N_Vector *X, N_Vector *W, double *norm)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        norm[i] = wrms_norm(X[i], W[i]);
    return 0;
}

void hn_vector_ops_use(N_Vector v)
{
    N_Vector_Ops o = v->ops;
    o->nvgetarraypointer = hn_nv_data;
    o->nvlinearsum = linear_sum;
    o->nvconst = set_const;
    o->nvprod = prod;
    o->nvdiv = quotient;
    o->nvscale = scale;
    o->nvabs = absolute;
    o->nvinv = inverse;
    o->nvaddconst = add_const;
    o->nvwrmsnorm = wrms_norm;
    o->nvwsqrsumlocal = weighted_squares;
    o->nvmaxnorm = max_norm;
    o->nvmaxnormlocal = max_norm;
    /* the optional ones only where the vector has them (CVODE's path
     * depends on whether they are there) */
#define WHERE_PRESENT(op, fn) (o->op = o->op ? fn : NULL)
    WHERE_PRESENT(nvlinearcombination, linear_combination);
    WHERE_PRESENT(nvscaleaddmulti, scale_add_multi);
    WHERE_PRESENT(nvlinearsumvectorarray, linear_sum_array);
    WHERE_PRESENT(nvscalevectorarray, scale_array);
    WHERE_PRESENT(nvconstvectorarray, const_array);
    WHERE_PRESENT(nvwrmsnormvectorarray, wrms_norm_array);
#undef WHERE_PRESENT
}

/* ---- the dense matrix (column-major, SM_ELEMENT_D(A, i, j)) ---------------- */

static int dense_zero(SUNMatrix A)
{
    double *a = SM_DATA_D(A);
    for (sunindextype k = 0, n = SM_LDATA_D(A); k < n; k++)
        a[k] = 0.0;
    return 0;
}

/* B = A (the same shape: CVODE's saved Jacobian is A's clone) */
static int dense_copy(SUNMatrix A, SUNMatrix B)
{
    if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B))
        return -1;
    memcpy(SM_DATA_D(B), SM_DATA_D(A), (size_t)SM_LDATA_D(A) * sizeof(double));
    return 0;
}

/* A = c A + I: each element times c, then 1 added on the diagonal */
static int dense_scale_add_identity(double c, SUNMatrix A)
{
    const sunindextype m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    double *a = SM_DATA_D(A);
    for (sunindextype j = 0; j < n; j++)
        for (sunindextype i = 0; i < m; i++) {
            a[j * m + i] *= c;
            if (i == j)
                a[j * m + i] += 1.0;
        }
    return 0;
}

/* A = c A + B */
static int dense_scale_add(double c, SUNMatrix A, SUNMatrix B)
{
    if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B))
        return -1;
    double *a = SM_DATA_D(A);
    const double *b = SM_DATA_D(B);
    for (sunindextype k = 0, n = SM_LDATA_D(A); k < n; k++)
        a[k] = c * a[k] + b[k];
    return 0;
}

static SUNMatrix dense_clone(SUNMatrix A)
{
    SUNMatrix B = SUNDenseMatrix(SM_ROWS_D(A), SM_COLUMNS_D(A), A->sunctx);
    if (B)
        hn_dense_ops_use(B);
    return B;
}

void hn_dense_ops_use(SUNMatrix A)
{
    A->ops->zero = dense_zero;
    A->ops->copy = dense_copy;
    A->ops->scaleaddi = dense_scale_add_identity;
    A->ops->scaleadd = dense_scale_add;
    A->ops->clone = dense_clone;
}
