/*
 * ode.h - the implicit integrator behind a narrow interface (internal).
 *
 * SUNDIALS CVODE (BDF, Newton iteration, dense direct linear solver with
 * the caller's Jacobian or a difference-quotient one) over y' = f(t, y). docs/model.md §13: the neck is
 * stiff (light vertebrae, high damping), so explicit methods are
 * stability-limited; BDF is the production choice.
 */
#ifndef HN_ODE_H
#define HN_ODE_H

#include "headneck.h"

#ifdef __cplusplus
extern "C" {
#endif

/* y' = f(t, y); return 0 ok, > 0 recoverable (CVODE retries with a smaller
 * step), < 0 fatal (the SUNDIALS convention). */
typedef int (*hn_rhs_fn)(double t, const double *y, double *ydot, void *user_data);
/* Root function g(t, y): the integration stops where it changes sign. */
typedef double (*hn_root_fn)(double t, const double *y, void *user_data);
/* ∂f/∂y at (t, y) into J (n × n, column-major: J[i + j·n] = ∂f_i/∂y_j);
 * fy = f(t, y). Returns 0 ok, > 0 recoverable, < 0 fatal. */
typedef int (*hn_jac_fn)(double t, const double *y, const double *fy, double *J, void *user_data);
/* The Jacobian of a mechanical system y = (θ, θ̇) of n = N/2 joints by its
 * blocks: J = [0, I; M⁻¹ diag(dq), M⁻¹ diag(du)] with M (n × n, row-major)
 * symmetric. Returns 0 ok, > 0 recoverable, < 0 fatal. */
typedef int (*hn_jac_blocks_fn)(double t, const double *y, double *M, double *dq, double *du,
                                void *user_data);
/* Called at every output time; return HN_OK to go on. */
typedef hn_status (*hn_output_fn)(double t, const double *y, void *user_data);
/* A sample with the state's rate too: yp = y' of CVODE's interpolating
 * polynomial at t (the derivative of the dense output, which agrees with
 * f(t, y) to the integration's error, not to the last bit). */
typedef hn_status (*hn_sample_fn)(double t, const double *y, const double *yp, void *user_data);

typedef struct hn_ode {
    int n; /* state size */
    hn_rhs_fn rhs;
    void *user_data;   /* passed to rhs, root and output */
    double rtol, atol; /* CVODE's scalar tolerances */
    double max_step;   /* s; 0 = none */
    /* Optional (zero: CVODE's defaults). */
    hn_jac_fn jac; /* the Jacobian; NULL: CVODE's difference quotients */
    /* The Jacobian by blocks instead (n even, no other states): CVODE's
     * Newton systems are then solved by their n/2 × n/2 Schur complement
     * (ode_linsol.h) instead of a dense n × n LU. NULL: jac. */
    hn_jac_blocks_fn jac_blocks;
    const double *atol_vec; /* n absolute tolerances, one per component; NULL: atol */
    int max_order;          /* of the BDF, 1..5; 0: 5 */
    long jac_every;         /* steps between Jacobians (and Newton matrix set-ups); 0: 51/20 */
    long max_steps;         /* steps between outputs before CVODE gives up; 0: 1,000,000 */
    /* Optional: samples between the outputs from CVODE's dense output
     * (docs/model.md §10.4). fine is called at t0 + (k + j/fine_per_out)·dt
     * for j = 1 .. fine_per_out − 1 between outputs k and k + 1, in time
     * order, with the interpolated state; the integrator takes the same
     * steps as without it, so the outputs do not change. NULL: none. */
    hn_output_fn fine;
    long fine_per_out;
    /* Optional, instead of fine: the same samples with y' from the dense
     * output (CVodeGetDky k = 1), so that the caller need not evaluate f
     * there (docs/model.md §13.6). NULL: fine. */
    hn_sample_fn fine_rate;
    /* With fine_rate: the entries of y' it reads, [fine_rate_first,
     * fine_rate_first + fine_rate_count); the others are left undefined
     * (a head's load needs the accelerations, not the rates, which y
     * holds). 0 count: all of y'. */
    int fine_rate_first, fine_rate_count;
    /* Sessions only (hn_ode_session_*, docs/model.md §14.5); 0: off. */
    int even_steps; /* CVODE's steps toward an advance's end evened out: none left short */

    /* 1: each fine sample by CVodeGetDky at its time (as before issue 25's
     * second round); 0: from the Taylor coefficients of the step that
     * covers it, taken once per step (the same polynomial; docs/model.md
     * §13.7). */
    int fine_by_dky;
    /* With jac (dense): the first kinematic_rows equations are θ̇ = u with
     * u the next kinematic_rows states, and jac writes J's rows for them
     * exactly [0, I, 0]; the Newton systems are then solved with those rows
     * eliminated (ode_linsol.h hn_kinematic_solver). 0: a dense LU. */
    int kinematic_rows;
    /* 1: the serial vectors' fused operations (N_VEnableFusedOps_Serial):
     * CVODE's linear combinations (its prediction, its step's completion,
     * CVodeGetDky) in one pass over their vectors instead of a scale and an
     * axpy call per vector; the same products and sums in the same order.
     * 0: SUNDIALS' default (off). */
    int fused_vector_ops;
    /* 0 (the default): the vectors' arithmetic compiled with the project
     * (ode_vector.h: the serial vector's expressions, the same bits);
     * 1: SUNDIALS' own serial vector (Debian builds it unoptimised), as
     * before. */
    int sundials_vector_ops;
    /* Optional: the one breakpoint where f itself jumps (has_jump 1), not
     * only a derivative of f (the reflex's excitation steps there,
     * docs/model.md §17). CVODE's step toward a stop time ends exactly on
     * it and evaluates f there, where a caller's f, written as "the new
     * value from jump_s on", would give that step the next step's value.
     * So the step that ends on jump_s sees f, and the Jacobian, at the
     * double just below it (f's left side), and the restart sees f at
     * jump_s (its right side). 0: every breakpoint a kink, f taken at the
     * breakpoint itself. */
    int has_jump;
    double jump_s;
} hn_ode;

typedef struct hn_ode_stats {
    long steps;
    long rhs_evals;     /* every evaluation of f, the Jacobian's difference quotients included */
    long jac_rhs_evals; /* of them, those the difference-quotient Jacobians took */
    long jac_evals, restarts;
} hn_ode_stats;

/* Integrate from (t0, y) and call out() at t0 + k·dt for k = 0..nout-1.
 * The integrator is stopped and restarted at every breakpoint inside the
 * interval (times where a derivative of f jumps: docs/model.md §13). y ends at the
 * last output. */
hn_status hn_ode_run(const hn_ode *ode, double t0, double *y, double dt, long nout,
                     const double *breakpoints, int nbreak, hn_output_fn out, hn_ode_stats *stats);

/* Integrate from (t0, y) until g changes sign (found by CVODE's root
 * finding, to round-off) or t_max. On return y and *t_end hold the state
 * there; *found is 1 if the root was reached. Also stops early, with
 * *found = 0, when every |y[k]| for k in [rest_from, n) stays below
 * rest_tol for rest_time s (the system has come to rest). */
hn_status hn_ode_until_root(const hn_ode *ode, double t0, double *y, hn_root_fn g, double t_max,
                            int rest_from, double rest_tol, double rest_time, double *t_end,
                            int *found, hn_ode_stats *stats);

/* ---- a persistent integration ----------------------------------------------
 * For a caller that integrates a piece at a time and knows the right-hand
 * side only up to the end of the piece it asks for (the stepped neck,
 * docs/model.md §14.3): CVODE is created once and keeps its BDF history,
 * step size, order and Newton matrix (with the Jacobian it was built from)
 * from one advance to the next, stopping exactly at each end (a stop time:
 * f is never evaluated beyond it). That is right where f is continuous
 * across the ends (a jump in a higher derivative is left to CVODE's error
 * test); where f jumps the caller re-initialises the session, which
 * forgets all of it, as a new session would. */
typedef struct hn_ode_session hn_ode_session;

/* A session at (t0, y0) for ode (copied; atol_vec copied; no fine samples). */
hn_status hn_ode_session_create(const hn_ode *ode, double t0, const double *y0,
                                hn_ode_session **out);
void hn_ode_session_free(hn_ode_session *session);
/* Start afresh at (t, y): history, step size, order and Jacobian forgotten
 * (CVodeReInit); the next advance begins as a new session would. */
hn_status hn_ode_session_reinit(hn_ode_session *session, double t, const double *y);
/* The session's jump (hn_ode.has_jump, jump_s) from now on: a controller
 * learns its reflex's start while it runs. */
void hn_ode_session_set_jump(hn_ode_session *session, int has_jump, double jump_s);
/* Integrate from the session's time to t_end (> it), not beyond, restarting
 * (as hn_ode_session_reinit) at each breakpoint strictly inside; y gets the
 * state at t_end. stats (may be NULL) gets the work of this call added
 * (not reset). After an error the session's state is undefined: re-initialise
 * it before the next advance. */
hn_status hn_ode_session_advance(hn_ode_session *session, double t_end, const double *bp, int nbp,
                                 double *y, hn_ode_stats *stats);
double hn_ode_session_time(const hn_ode_session *session);

#ifdef __cplusplus
}
#endif

#endif
