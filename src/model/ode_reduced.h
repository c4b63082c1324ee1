/*
 * ode_reduced.h - CVODE's Newton systems with the positions eliminated
 * (internal to src/model/; docs/model.md §14.5).
 *
 * For a state y = (q, w) whose first k components have q' = u exactly,
 * u the first k components of w (the joints' angles and rates, then any
 * further states: the controller's), a Jacobian J whose first k rows are
 * exactly [0, I, 0] gives CVODE's Newton matrix P = I - γJ the rows
 * [I, -γI, 0]. P x = b then reduces to an (n - k) × (n - k) system: the
 * first block row gives x_q = b_q + γ x_u, and the others, with it
 * substituted,
 *     (P_ww + γ P_wq E) x_w = b_w - P_wq b_q,
 * E putting x_u's k columns first. One LU of n - k unknowns instead of n
 * (21 → 13 for eight joints and the controller). A matrix whose first k
 * rows are not exactly of that form (a difference-quotient Jacobian's
 * round-off) is factored whole, so the solver is never wrong, only not
 * faster.
 *
 * hn_reduced_solver works on CVODE's dense SUNMatrix (column-major).
 */
#ifndef HN_ODE_REDUCED_H
#define HN_ODE_REDUCED_H

#include <sundials/sundials_linearsolver.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The direct solver for n × n dense matrices with k positions first
 * (1 <= k, 2k <= n <= HN_MAX_STATE); NULL if out of memory or out of range. */
SUNLinearSolver hn_reduced_solver_create(int n, int k, SUNContext ctx);
/* How many set-ups factored the whole matrix (the structure was not found). */
long hn_reduced_solver_full_setups(SUNLinearSolver S);

#ifdef __cplusplus
}
#endif

#endif /* HN_ODE_REDUCED_H */
