/* ode_cvode.c - SUNDIALS CVODE behind ode.h (SUNDIALS 6.4 API). */
#include "model/ode.h"
#include "model/control.h"
#include "model/internal.h"
#include "model/ode_linsol.h"
#include "model/ode_vector.h"

#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

enum { HN_BDF_MAX_ORDER = 5 }; /* CVODE's BDF */

typedef struct solver {
    const hn_ode *ode;
    hn_root_fn root;
    SUNContext ctx;
    N_Vector y, atol, tmp;            /* tmp: the fine samples' states (hn_ode_run) */
    N_Vector tmp_rate;                /* their rates (ode->fine_rate) */
    N_Vector D[HN_BDF_MAX_ORDER + 1]; /* the last step's Taylor coefficients (taylor_of) */
    SUNMatrix A;
    SUNLinearSolver LS;
    void *cv;
    /* The jump the integration is stopping at (INFINITY: none) and the
     * double just below it (set_jump). */
    double jump_at, below_jump;
    char message[512]; /* CVODE's last error message */
} solver;

/* The jump (hn_ode.has_jump) the integration is stopping at, if it is:
 * f, the Jacobian and the linear solver's set-up take t = b at the double
 * just below b (INFINITY: no jump ahead). */
static void set_jump(solver *s, double b)
{
    s->jump_at = b;
    s->below_jump = isfinite(b) ? nextafter(b, -INFINITY) : b;
}

/* Whether a stop at b is on the jump (within eps). */
static int is_jump(const hn_ode *ode, double b, double eps)
{
    return ode->has_jump && fabs(b - ode->jump_s) <= eps;
}

static double side_of(const solver *s, double t) { return t < s->jump_at ? t : s->below_jump; }

static int rhs_adapter(realtype t, N_Vector y, N_Vector ydot, void *user)
{
    solver *s = user;
    return s->ode->rhs(side_of(s, t), hn_nv_data(y), hn_nv_data(ydot), s->ode->user_data);
}

static int jac_adapter(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1,
                       N_Vector t2, N_Vector t3)
{
    solver *s = user;
    (void)t1;
    (void)t2;
    (void)t3;
    /* a dense SUNMatrix is column-major with leading dimension M (= n) */
    return s->ode->jac(side_of(s, t), hn_nv_data(y), hn_nv_data(fy), SM_DATA_D(J),
                       s->ode->user_data);
}

static int jac_blocks_adapter(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                              N_Vector t1, N_Vector t2, N_Vector t3)
{
    solver *s = user;
    (void)fy;
    (void)t1;
    (void)t2;
    (void)t3;
    double *M, *dq, *du;
    hn_blockmat_blocks(J, &M, &dq, &du);
    return s->ode->jac_blocks(side_of(s, t), hn_nv_data(y), M, dq, du, s->ode->user_data);
}

static int root_adapter(realtype t, N_Vector y, realtype *gout, void *user)
{
    solver *s = user;
    gout[0] = s->root(t, hn_nv_data(y), s->ode->user_data);
    return 0;
}

static void error_handler(int code, const char *module, const char *function, char *msg, void *user)
{
    solver *s = user;
    (void)code;
    snprintf(s->message, sizeof s->message, "%s %s: %s", module, function, msg);
}

static void solver_free(solver *s)
{
    if (s->cv)
        CVodeFree(&s->cv);
    if (s->LS)
        SUNLinSolFree(s->LS);
    if (s->A)
        SUNMatDestroy(s->A);
    if (s->y)
        N_VDestroy(s->y);
    if (s->atol)
        N_VDestroy(s->atol);
    if (s->tmp)
        N_VDestroy(s->tmp);
    if (s->tmp_rate)
        N_VDestroy(s->tmp_rate);
    for (int k = 0; k <= HN_BDF_MAX_ORDER; k++)
        if (s->D[k])
            N_VDestroy(s->D[k]);
    if (s->ctx)
        SUNContext_Free(&s->ctx);
    memset(s, 0, sizeof *s); /* freed twice is harmless */
}

/* The error of a CVODE call that returned flag, the solver kept. */
static hn_status error_of(solver *s, const char *what, int flag)
{
    hn_status st;
    /* If the right-hand side failed, its own message is already recorded. */
    if (flag == CV_RHSFUNC_FAIL || flag == CV_UNREC_RHSFUNC_ERR)
        st = HN_ERR_SOLVER;
    else {
        double t = NAN;
        if (s->cv)
            CVodeGetCurrentTime(s->cv, &t);
        char at[64] = "";
        if (isfinite(t))
            snprintf(at, sizeof at, " at t = %.4f ms", t * 1e3);
        char *name = CVodeGetReturnFlagName(flag); /* SUNDIALS mallocs it */
        st = hn_error(HN_ERR_SOLVER, "CVODE: %s failed%s (%s, flag %d): %s", what, at,
                      name ? name : "?", flag, s->message[0] ? s->message : (name ? name : "?"));
        free(name);
    }
    return st;
}

/* The error, and the solver freed. */
static hn_status fail(solver *s, const char *what, int flag)
{
    hn_status st = error_of(s, what, flag);
    solver_free(s);
    return st;
}

static hn_status solver_init(solver *s, const hn_ode *ode, double t0, const double *y0)
{
    memset(s, 0, sizeof *s);
    s->ode = ode;
    set_jump(s, INFINITY);
    if (SUNContext_Create(NULL, &s->ctx) != 0)
        return hn_error(HN_ERR_SOLVER, "CVODE: cannot create a SUNDIALS context");
    const int blocks = ode->jac_blocks != NULL;
    if (blocks && (ode->n % 2 || ode->n / 2 > HN_MAX_BODIES))
        return hn_error(HN_ERR_ARG,
                        "CVODE: a Jacobian by blocks needs 2 x at most %d states, not %d",
                        HN_MAX_BODIES, ode->n);
    s->y = N_VNew_Serial(ode->n, s->ctx);
    /* CVODE's vectors are clones of y (as are the fine samples'): they
     * inherit its fused operations */
    if (s->y && ode->fused_vector_ops && N_VEnableFusedOps_Serial(s->y, SUNTRUE) != 0) {
        solver_free(s);
        return hn_error(HN_ERR_SOLVER, "CVODE: cannot enable the fused vector operations");
    }
    if (s->y && !ode->sundials_vector_ops)
        hn_vector_ops_use(s->y);
    s->A = blocks ? hn_blockmat_create(ode->n / 2, s->ctx) : SUNDenseMatrix(ode->n, ode->n, s->ctx);
    if (s->A && !blocks && !ode->sundials_vector_ops)
        hn_dense_ops_use(s->A);
    s->cv = CVodeCreate(CV_BDF, s->ctx);
    if (s->y && s->A)
        s->LS = blocks ? hn_schur_solver_create(ode->n / 2, s->ctx)
              : ode->jac && ode->kinematic_rows > 0
                  ? hn_kinematic_solver_create(ode->n, ode->kinematic_rows, s->ctx)
                  : SUNLinSol_Dense(s->y, s->A, s->ctx);
    if (!s->y || !s->A || !s->cv || !s->LS) {
        solver_free(s);
        return hn_error(HN_ERR_NOMEM, "CVODE: out of memory");
    }
    memcpy(hn_nv_data(s->y), y0, (size_t)ode->n * sizeof *y0);
    int flag;
    if ((flag = CVodeSetErrHandlerFn(s->cv, error_handler, s)) != CV_SUCCESS ||
        (flag = CVodeInit(s->cv, rhs_adapter, t0, s->y)) != CV_SUCCESS ||
        (flag = CVodeSetUserData(s->cv, s)) != CV_SUCCESS ||
        (flag = CVodeSStolerances(s->cv, ode->rtol, ode->atol)) != CV_SUCCESS ||
        (flag = CVodeSetLinearSolver(s->cv, s->LS, s->A)) != CV_SUCCESS ||
        (flag = CVodeSetMaxNumSteps(s->cv, ode->max_steps > 0 ? ode->max_steps : 1000000)) !=
            CV_SUCCESS)
        return fail(s, "set-up", flag);
    if (ode->max_step > 0 && (flag = CVodeSetMaxStep(s->cv, ode->max_step)) != CV_SUCCESS)
        return fail(s, "set-up", flag);
    if ((blocks || ode->jac) &&
        (flag = CVodeSetJacFn(s->cv, blocks ? jac_blocks_adapter : jac_adapter)) != CV_SUCCESS)
        return fail(s, "set-up", flag);
    if (ode->max_order > 0 && (flag = CVodeSetMaxOrd(s->cv, ode->max_order)) != CV_SUCCESS)
        return fail(s, "set-up", flag);
    if (ode->jac_every > 0 &&
        ((flag = CVodeSetJacEvalFrequency(s->cv, ode->jac_every)) != CV_SUCCESS ||
         (flag = CVodeSetLSetupFrequency(s->cv, ode->jac_every)) != CV_SUCCESS))
        return fail(s, "set-up", flag);
    if (ode->atol_vec) {
        s->atol = N_VNew_Serial(ode->n, s->ctx);
        if (!s->atol) {
            solver_free(s);
            return hn_error(HN_ERR_NOMEM, "CVODE: out of memory");
        }
        if (!ode->sundials_vector_ops)
            hn_vector_ops_use(s->atol);
        memcpy(hn_nv_data(s->atol), ode->atol_vec, (size_t)ode->n * sizeof(double));
        if ((flag = CVodeSVtolerances(s->cv, ode->rtol, s->atol)) != CV_SUCCESS)
            return fail(s, "set-up", flag);
    }
    return HN_OK;
}

static void add_stats(solver *s, hn_ode_stats *st)
{
    long v;
    if (CVodeGetNumSteps(s->cv, &v) == CV_SUCCESS)
        st->steps += v;
    /* CVODE counts the integrator's own evaluations apart from those of the
     * linear solver's difference-quotient Jacobian: report both, and the total */
    if (CVodeGetNumRhsEvals(s->cv, &v) == CV_SUCCESS)
        st->rhs_evals += v;
    if (CVodeGetNumLinRhsEvals(s->cv, &v) == CV_SUCCESS) {
        st->rhs_evals += v;
        st->jac_rhs_evals += v;
    }
    if (CVodeGetNumJacEvals(s->cv, &v) == CV_SUCCESS)
        st->jac_evals += v;
}

/* Stop at tstop and start afresh from there: a restart forgets the history
 * that straddles a jump in a derivative of f. */
static hn_status restart(solver *s, double t, hn_ode_stats *st, double next_stop)
{
    add_stats(s, st);
    st->restarts++;
    int flag;
    if ((flag = CVodeReInit(s->cv, t, s->y)) != CV_SUCCESS ||
        (flag = CVodeSetStopTime(s->cv, next_stop)) != CV_SUCCESS)
        return fail(s, "restart", flag);
    return HN_OK;
}

/* ---- samples between the outputs ---------------------------------------------
 * CVode(tout, CV_NORMAL) takes steps until it passes tout and interpolates
 * there. advance() takes the same steps one at a time (CV_ONE_STEP: the
 * step sizes do not depend on tout after the first call, whose tout is the
 * same), and after each step hands the fine samples the step covered to
 * ode->fine from CVODE's dense output (CVodeGetDky is exact on the last
 * step's interval). The outputs are therefore the same bits as without
 * fine samples. */

typedef struct fine_grid {
    double t0, dt, dtf;
    long per;          /* fine samples per output interval */
    long next, last;   /* the next fine index (t0 + next·dtf), the last one */
    int stop_returned; /* CVODE returned at its stop time (and forgot it) */
} fine_grid;

/* Fine index j's time: output k = j / per plus (j mod per) fine steps, so
 * that every per-th sample is exactly an output time. */
static double fine_time(const fine_grid *g, long j)
{
    return g->t0 + (double)(j / g->per) * g->dt + (double)(j % g->per) * g->dtf;
}

/* The last step's dense output as its Taylor polynomial about the step's
 * end tn: D[k] = the k-th derivative there (CVodeGetDky(tn, k)) for k = 0
 * .. q, q the step's order. CVODE's interpolant has degree q, so
 * y(t) = Σ D[k] (t − tn)^k / k! is the same polynomial (the same values to
 * rounding), and each sample then costs a few multiply-adds instead of
 * two CVodeGetDky calls. Returns the order, or -1 (message recorded). */
static int taylor_of(solver *s, double tn)
{
    int q;
    if (CVodeGetLastOrder(s->cv, &q) != CV_SUCCESS || q < 1 || q > HN_BDF_MAX_ORDER)
        return -1;
    for (int k = 0; k <= q; k++)
        if (CVodeGetDky(s->cv, tn, k, s->D[k]) != CV_SUCCESS)
            return -1;
    return q;
}

/* y and (if yp) y' at tn + h from the Taylor coefficients, by Horner;
 * of y' only the entries fine_rate reads (hn_ode.fine_rate_first, _count). */
static void taylor_at(solver *s, int q, double h, double *y, double *yp)
{
    const int n = s->ode->n;
    const double *D[HN_BDF_MAX_ORDER + 1];
    double c[HN_BDF_MAX_ORDER + 1];
    for (int k = 0; k <= q; k++) {
        D[k] = hn_nv_data(s->D[k]);
        c[k] = h / (double)(k + 1);
    }
    for (int i = 0; i < n; i++) {
        double v = D[q][i];
        for (int k = q - 1; k >= 0; k--)
            v = D[k][i] + v * c[k];
        y[i] = v;
    }
    const int first = s->ode->fine_rate_count > 0 ? s->ode->fine_rate_first : 0;
    const int end = s->ode->fine_rate_count > 0 ? first + s->ode->fine_rate_count : n;
    for (int i = first; yp && i < end; i++) {
        double v = D[q][i];
        for (int k = q - 1; k >= 1; k--)
            v = D[k][i] + v * c[k - 1];
        yp[i] = v;
    }
}

/* The fine sample at tf of the last step (ending at tn) into s->tmp and
 * s->tmp_rate: from the Taylor coefficients (*q their order, 0 until a
 * sample needs them) or from CVodeGetDky (hn_ode.fine_by_dky). */
static int dense_at(solver *s, double tn, double tf, int *q)
{
    double *ypf = s->tmp_rate ? hn_nv_data(s->tmp_rate) : NULL;
    if (s->ode->fine_by_dky) {
        int flag = CVodeGetDky(s->cv, tf, 0, s->tmp);
        if (flag == CV_SUCCESS && ypf)
            flag = CVodeGetDky(s->cv, tf, 1, s->tmp_rate);
        return flag;
    }
    if (!*q && (*q = taylor_of(s, tn)) < 0) {
        *q = 0;
        return CV_ILL_INPUT;
    }
    taylor_at(s, *q, tf - tn, hn_nv_data(s->tmp), ypf);
    return CV_SUCCESS;
}

/* Every fine sample not on an output time up to tn, from the last step. */
static hn_status emit_fine(solver *s, fine_grid *g, double tn)
{
    int q = 0;
    for (; g->next < g->last; g->next++) {
        if (g->next % g->per == 0)
            continue; /* an output: the output callback records it */
        double tf = fine_time(g, g->next);
        if (tf > tn)
            break;
        int flag = dense_at(s, tn, tf, &q);
        if (flag != CV_SUCCESS)
            return fail(s, "dense output", flag);
        double *yf = hn_nv_data(s->tmp);
        double *ypf = s->tmp_rate ? hn_nv_data(s->tmp_rate) : NULL;
        hn_status rs = ypf ? s->ode->fine_rate(tf, yf, ypf, s->ode->user_data)
                           : s->ode->fine(tf, yf, s->ode->user_data);
        if (rs != HN_OK) {
            solver_free(s);
            return rs;
        }
    }
    return HN_OK;
}

/* What CVode(target, s->y, CV_NORMAL) does, a step at a time, with the fine
 * samples on the way; s->y ends as the state at target. */
static hn_status advance(solver *s, fine_grid *g, double target)
{
    const long mxstep = s->ode->max_steps > 0 ? s->ode->max_steps : 1000000;
    for (long nstloc = 0;; nstloc++) {
        double tn;
        long nst;
        CVodeGetCurrentTime(s->cv, &tn);
        CVodeGetNumSteps(s->cv, &nst);
        if ((nst > 0 && tn >= target) || g->stop_returned) {
            int flag = CVodeGetDky(s->cv, target, 0, s->y);
            if (flag != CV_SUCCESS)
                return fail(s, "dense output", flag);
            return HN_OK;
        }
        if (nstloc >= mxstep) { /* CV_NORMAL's limit of steps per call */
            snprintf(s->message, sizeof s->message,
                     "CVODE CVode: At t = %g, mxstep steps taken before reaching tout.", tn);
            return fail(s, "integration", CV_TOO_MUCH_WORK);
        }
        double tret;
        int flag = CVode(s->cv, target, s->y, &tret, CV_ONE_STEP);
        if (flag < 0)
            return fail(s, "integration", flag);
        CVodeGetCurrentTime(s->cv, &tn);
        hn_status rs = emit_fine(s, g, tn);
        if (rs != HN_OK)
            return rs;
        if (flag == CV_TSTOP_RETURN)
            g->stop_returned = 1;
    }
}

/* The integration to one target: CVODE's own CV_NORMAL call, or advance(). */
static hn_status integrate_to(solver *s, fine_grid *g, double target)
{
    if (g)
        return advance(s, g, target);
    double tret;
    int flag = CVode(s->cv, target, s->y, &tret, CV_NORMAL);
    return flag < 0 ? fail(s, "integration", flag) : HN_OK;
}

/* A restart forgets the stop time CVODE returned at. */
static hn_status restart_grid(solver *s, fine_grid *g, double t, hn_ode_stats *st, double stop)
{
    if (g)
        g->stop_returned = 0;
    return restart(s, t, st, stop);
}

/* The end of the segment from breakpoint ib on: bp[ib] if it falls before
 * t_end, else t_end; set_jump'd if it is the jump. */
static double segment_end(solver *s, const double *bp, int nbp, int ib, double t_end, double eps)
{
    double end = ib < nbp && bp[ib] < t_end - eps ? bp[ib] : t_end;
    set_jump(s, is_jump(s->ode, end, eps) ? end : INFINITY);
    return end;
}

/* The outputs at t0 + k·dt, k = 0 .. nout − 1, stopping and restarting at
 * the breakpoints. On an error the solver is freed. */
static hn_status run_outputs(solver *s, fine_grid *g, double t0, double dt, long nout,
                             const double *bp, int nbp, hn_output_fn out, hn_ode_stats *st)
{
    const hn_ode *ode = s->ode;
    const double t_end = t0 + (double)(nout - 1) * dt;
    const double eps = 1e-9 * (dt > 0 ? dt : 1.0);
    int ib = 0; /* next breakpoint */
    while (ib < nbp && bp[ib] <= t0 + eps)
        ib++;
    double seg_end = segment_end(s, bp, nbp, ib, t_end, eps);
    int flag = CVodeSetStopTime(s->cv, seg_end);
    if (flag != CV_SUCCESS)
        return fail(s, "set-up", flag);
    double *yy = hn_nv_data(s->y);
    hn_status rs;
    if ((rs = out(t0, yy, ode->user_data)) != HN_OK) {
        solver_free(s);
        return rs;
    }
    for (long k = 1; k < nout; k++) {
        double tout = t0 + (double)k * dt;
        while (seg_end < tout - eps) { /* cross a breakpoint between outputs */
            if ((rs = integrate_to(s, g, seg_end)) != HN_OK)
                return rs;
            double t = seg_end;
            ib++;
            seg_end = segment_end(s, bp, nbp, ib, t_end, eps);
            if ((rs = restart_grid(s, g, t, st, seg_end)) != HN_OK)
                return rs;
        }
        int at_stop = fabs(tout - seg_end) <= eps;
        if ((rs = integrate_to(s, g, at_stop ? seg_end : tout)) != HN_OK)
            return rs;
        if ((rs = out(tout, yy, ode->user_data)) != HN_OK) {
            solver_free(s);
            return rs;
        }
        if (at_stop && k + 1 < nout) {
            ib++;
            seg_end = segment_end(s, bp, nbp, ib, t_end, eps);
            if ((rs = restart_grid(s, g, tout, st, seg_end)) != HN_OK)
                return rs;
        }
    }
    return HN_OK;
}

hn_status hn_ode_run(const hn_ode *ode, double t0, double *y, double dt, long nout,
                     const double *bp, int nbp, hn_output_fn out, hn_ode_stats *stats)
{
    hn_ode_stats local = {0};
    hn_ode_stats *st = stats ? stats : &local;
    memset(st, 0, sizeof *st);
    if (ode->fine_rate_count < 0 || ode->fine_rate_first < 0 ||
        ode->fine_rate_first + ode->fine_rate_count > ode->n)
        return hn_error(HN_ERR_ARG, "CVODE: fine rates [%d, %d + %d) outside the %d states",
                        ode->fine_rate_first, ode->fine_rate_first, ode->fine_rate_count, ode->n);
    solver s;
    hn_status rs = solver_init(&s, ode, t0, y);
    if (rs != HN_OK)
        return rs;
    fine_grid grid = {0}, *g = NULL;
    if ((ode->fine || ode->fine_rate) && ode->fine_per_out > 1 && nout > 1) {
        grid = (fine_grid){.t0 = t0,
                           .dt = dt,
                           .dtf = dt / (double)ode->fine_per_out,
                           .per = ode->fine_per_out,
                           .next = 1,
                           .last = (nout - 1) * ode->fine_per_out};
        int ok = (s.tmp = N_VClone(s.y)) && (!ode->fine_rate || (s.tmp_rate = N_VClone(s.y)));
        for (int k = 0; ok && k <= HN_BDF_MAX_ORDER; k++)
            ok = (s.D[k] = N_VClone(s.y)) != NULL;
        if (!ok) {
            solver_free(&s);
            return hn_error(HN_ERR_NOMEM, "CVODE: out of memory");
        }
        if (s.tmp_rate) /* the entries taylor_at leaves out stay zero */
            N_VConst(0.0, s.tmp_rate);
        g = &grid;
    }
    rs = run_outputs(&s, g, t0, dt, nout, bp, nbp, out, st);
    if (rs == HN_OK) {
        memcpy(y, hn_nv_data(s.y), (size_t)ode->n * sizeof *y);
        add_stats(&s, st);
        solver_free(&s);
    }
    return rs;
}

hn_status hn_ode_until_root(const hn_ode *ode, double t0, double *y, hn_root_fn g, double t_max,
                            int rest_from, double rest_tol, double rest_time, double *t_end,
                            int *found, hn_ode_stats *stats)
{
    hn_ode_stats local = {0};
    hn_ode_stats *st = stats ? stats : &local;
    memset(st, 0, sizeof *st);
    *found = 0;
    solver s;
    hn_status rs = solver_init(&s, ode, t0, y);
    if (rs != HN_OK)
        return rs;
    s.root = g;
    int dir = 0, flag;
    if ((flag = CVodeRootInit(s.cv, 1, root_adapter)) != CV_SUCCESS ||
        (flag = CVodeSetRootDirection(s.cv, &dir)) != CV_SUCCESS ||
        (flag = CVodeSetStopTime(s.cv, t_max)) != CV_SUCCESS)
        return fail(&s, "root set-up", flag);
    double *yy = hn_nv_data(s.y), t = t0, rest_since = -1.0;
    for (;;) {
        flag = CVode(s.cv, t_max, s.y, &t, CV_ONE_STEP);
        if (flag < 0)
            return fail(&s, "integration", flag);
        if (flag == CV_ROOT_RETURN) {
            *found = 1;
            break;
        }
        if (flag == CV_TSTOP_RETURN || t >= t_max)
            break;
        double vmax = 0.0;
        for (int k = rest_from; k < ode->n; k++)
            vmax = fmax(vmax, fabs(yy[k]));
        if (vmax < rest_tol) {
            if (rest_since < 0)
                rest_since = t;
            if (t - rest_since >= rest_time)
                break;
        } else {
            rest_since = -1.0;
        }
    }
    memcpy(y, yy, (size_t)ode->n * sizeof *y);
    *t_end = t;
    add_stats(&s, st);
    solver_free(&s);
    return HN_OK;
}

/* ---- a persistent integration (ode.h hn_ode_session) ----------------------
 * One CVODE kept across calls: each advance sets the stop time to its end
 * (CVODE never evaluates f beyond it, so the caller may define f there only
 * when it calls) and goes on from where the last one stopped with the BDF
 * history, step size, order and Newton matrix it had. CVODE's counters run
 * from its last (re)initialisation; the session hands out their growth. */

struct hn_ode_session {
    hn_ode ode; /* a copy: the solver points at it */
    solver s;
    double t;
    hn_ode_stats last; /* CVODE's counters at the last hand-out */
    long restarts;     /* since the last hand-out */
};

/* CVODE's counters now, as add_stats counts them. */
static hn_ode_stats counters(solver *s)
{
    hn_ode_stats c = {0};
    add_stats(s, &c);
    return c;
}

/* The counters' growth since the last hand-out, added to st. */
static void hand_out(hn_ode_session *ss, hn_ode_stats *st)
{
    hn_ode_stats c = counters(&ss->s);
    if (st) {
        st->steps += c.steps - ss->last.steps;
        st->rhs_evals += c.rhs_evals - ss->last.rhs_evals;
        st->jac_rhs_evals += c.jac_rhs_evals - ss->last.jac_rhs_evals;
        st->jac_evals += c.jac_evals - ss->last.jac_evals;
        st->restarts += ss->restarts;
    }
    ss->last = c;
    ss->restarts = 0;
}

hn_status hn_ode_session_create(const hn_ode *ode, double t0, const double *y0,
                                hn_ode_session **out)
{
    *out = NULL;
    if (ode->fine)
        return hn_error(HN_ERR_ARG, "CVODE session: no fine samples (hn_ode.fine) in a session");
    if (ode->n < 1 || ode->n > HN_MAX_STATE)
        return hn_error(HN_ERR_ARG, "CVODE session: %d states, expected 1 .. %d", ode->n,
                        HN_MAX_STATE);
    hn_ode_session *ss = calloc(1, sizeof *ss);
    if (!ss)
        return hn_error(HN_ERR_NOMEM, "CVODE: out of memory");
    ss->ode = *ode;
    hn_status rs = solver_init(&ss->s, ode, t0, y0); /* atol_vec copied into CVODE's vector */
    if (rs != HN_OK) {
        free(ss);
        return rs;
    }
    ss->s.ode = &ss->ode; /* the copy, which lives as long as the session */
    ss->ode.atol_vec = NULL;
    ss->t = t0;
    *out = ss;
    return HN_OK;
}

void hn_ode_session_free(hn_ode_session *ss)
{
    if (!ss)
        return;
    solver_free(&ss->s);
    free(ss);
}

double hn_ode_session_time(const hn_ode_session *ss) { return ss->t; }

void hn_ode_session_set_jump(hn_ode_session *ss, int has_jump, double jump_s)
{
    ss->ode.has_jump = has_jump;
    ss->ode.jump_s = jump_s;
}

hn_status hn_ode_session_reinit(hn_ode_session *ss, double t, const double *y)
{
    hand_out(ss, NULL); /* what was not handed out yet is dropped with the history */
    memcpy(hn_nv_data(ss->s.y), y, (size_t)ss->ode.n * sizeof *y);
    ss->s.message[0] = '\0';
    int flag = CVodeReInit(ss->s.cv, t, ss->s.y);
    if (flag != CV_SUCCESS)
        return error_of(&ss->s, "re-initialisation", flag);
    ss->last = (hn_ode_stats){0}; /* CVODE's counters start again */
    ss->t = t;
    return HN_OK;
}

/* Where CVODE's next step toward target should stop (docs/model.md
 * §14.5): target, or, when the step h it would take next leaves a
 * remainder short of a whole step, the first of the n = ⌈r/h⌉ equal steps
 * that cover what is left r. (CVODE on its own takes whole steps and
 * shortens the last to land on target; a short last step, and the smaller
 * steps it hands to the next advance, cost steps and Newton set-ups.) */
static double even_stop(hn_ode_session *ss, double target)
{
    double tn, h;
    CVodeGetCurrentTime(ss->s.cv, &tn);
    CVodeGetCurrentStep(ss->s.cv, &h);
    const double r = target - tn;
    if (!(h > 0.0) || r <= h * (1.0 + 1e-9))
        return target;
    const double n = ceil(r / h * (1.0 - 1e-9)), stop = tn + r / n;
    return stop < target - 1e-9 * r ? stop : target;
}

/* Integrate to target with CVODE's steps evened out: one step at a time,
 * the next stop from even_stop when CVODE's next step is known (after a
 * step that did not end at a stop: after a stop CVODE reports the step it
 * took, not the one it will take). */
static int even_steps_to(hn_ode_session *ss, double target)
{
    const long mxstep = ss->ode.max_steps > 0 ? ss->ode.max_steps : 1000000;
    int known = 0, flag = CV_SUCCESS;
    for (long k = 0; k < mxstep; k++) {
        double tret, stop = known ? even_stop(ss, target) : target;
        if ((flag = CVodeSetStopTime(ss->s.cv, stop)) != CV_SUCCESS)
            return flag;
        flag = CVode(ss->s.cv, target, ss->s.y, &tret, CV_ONE_STEP);
        if (flag < 0 || (flag == CV_TSTOP_RETURN && stop == target))
            return flag;
        known = flag == CV_SUCCESS;
    }
    snprintf(ss->s.message, sizeof ss->s.message,
             "CVODE CVode: mxstep steps taken before reaching %g s.", target);
    return CV_TOO_MUCH_WORK;
}

/* Integrate to target, stopping there exactly (CVODE's stop time); on the
 * jump (within eps) from its left side (set_jump). */
static hn_status session_to(hn_ode_session *ss, double target, double eps)
{
    double tret;
    int flag;
    set_jump(&ss->s, is_jump(&ss->ode, target, eps) ? target : INFINITY);
    if (ss->ode.even_steps)
        flag = even_steps_to(ss, target);
    else if ((flag = CVodeSetStopTime(ss->s.cv, target)) == CV_SUCCESS)
        flag = CVode(ss->s.cv, target, ss->s.y, &tret, CV_NORMAL);
    set_jump(&ss->s, INFINITY);
    if (flag < 0)
        return error_of(&ss->s, "integration", flag);
    ss->t = target;
    return HN_OK;
}

hn_status hn_ode_session_advance(hn_ode_session *ss, double t_end, const double *bp, int nbp,
                                 double *y, hn_ode_stats *stats)
{
    const double t0 = ss->t, eps = 1e-9 * fabs(t_end - t0);
    if (!(t_end > t0))
        return hn_error(HN_ERR_ARG, "CVODE session: advance to t = %.17g s from %.17g s", t_end,
                        t0);
    hn_status rs;
    for (int i = 0; i < nbp; i++) { /* restart at the breakpoints inside */
        if (!(bp[i] > ss->t + eps && bp[i] < t_end - eps))
            continue;
        double b = bp[i];
        if ((rs = session_to(ss, b, eps)) != HN_OK)
            return rs;
        hand_out(ss, stats);
        double yb[HN_MAX_STATE];
        memcpy(yb, hn_nv_data(ss->s.y), (size_t)ss->ode.n * sizeof *yb);
        if ((rs = hn_ode_session_reinit(ss, b, yb)) != HN_OK)
            return rs;
        if (stats)
            stats->restarts++;
    }
    /* a jump on the end: its left side up to it (the caller starts the
     * session afresh there before the next advance) */
    if ((rs = session_to(ss, t_end, eps)) != HN_OK)
        return rs;
    memcpy(y, hn_nv_data(ss->s.y), (size_t)ss->ode.n * sizeof *y);
    hand_out(ss, stats);
    return HN_OK;
}
