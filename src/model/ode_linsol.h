/*
 * ode_linsol.h - CVODE's Newton systems solved through their structure
 * (internal to src/model/; docs/model.md §13.6).
 *
 * The chain's Jacobian (dynamics.h hn_dyn_jacobian_blocks) is, for the
 * state y = (θ, θ̇) of n joints,
 *     J = [ 0          I         ]
 *         [ M⁻¹ Dq     M⁻¹ Du    ]
 * with M the joints' mass matrix and Dq, Du diagonal (the force elements'
 * slopes). CVODE's Newton matrix is P = β I + α J (β = 1, α = -γ after its
 * set-up). Its 2n × 2n system P x = b reduces to an n × n one: the first
 * block row gives x₁ = (b₁ - α x₂)/β, and the second, multiplied by β M,
 *     (β² M - α² Dq + α β Du) x₂ = β M b₂ - α Dq b₁,
 * a symmetric n × n matrix (the Schur complement, scaled), factored by LU
 * with partial pivoting. No inverse of M and no 2n × 2n factorisation.
 *
 * hn_blockmat is a SUNMatrix that holds J's blocks and (α, β), with the
 * operations CVODE's linear solver interface uses (clone, zero, copy,
 * scale-add-identity); hn_schur_solver is the SUNLinearSolver (direct) for
 * it.
 */
#ifndef HN_ODE_LINSOL_H
#define HN_ODE_LINSOL_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A 2n × 2n structured matrix (n joints), zero; NULL if out of memory. */
SUNMatrix hn_blockmat_create(int n, SUNContext ctx);
/* Where a Jacobian evaluation writes J's blocks (M row-major n × n, the
 * diagonals dq and du); the matrix becomes J (α = 1, β = 0). */
void hn_blockmat_blocks(SUNMatrix A, double **M, double **dq, double **du);
/* The matrix times x (2n), for the tests. */
void hn_blockmat_apply(SUNMatrix A, const double *x, double *out);

/* The direct solver for hn_blockmat; NULL if out of memory. */
SUNLinearSolver hn_schur_solver_create(int n, SUNContext ctx);

/* A direct solver for CVODE's dense N × N Newton matrix P = I − γJ of a
 * system whose first nq equations are kinematic, θ̇ = u with u the next nq
 * states (J's first nq rows [0, I, 0]; the active neck: nq joints, then
 * their rates, then the controller's states). Those rows give
 * x₁ = b₁ + γ x₂, which leaves an (N − nq)-square system for the rest
 * (the other rows' columns for x₂ plus γ times their columns for x₁),
 * factored by LU with partial pivoting: for the active neck 13 × 13
 * instead of 21 × 21. A matrix without that structure (checked at every
 * set-up: exact ones, −γ and zeros) is factored whole. NULL if out of
 * memory or 2 nq > N. */
SUNLinearSolver hn_kinematic_solver_create(int N, int nq, SUNContext ctx);
/* 1 if the last set-up found the kinematic rows (and reduced), for the tests. */
int hn_kinematic_solver_reduced(SUNLinearSolver S);

#ifdef __cplusplus
}
#endif

#endif /* HN_ODE_LINSOL_H */
