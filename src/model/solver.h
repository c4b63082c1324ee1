/*
 * solver.h - how hn_sim integrates a run (internal to src/model/; the
 * benchmark and the tests include it).
 *
 * Each field is one lever of the speed work (issue 12), kept switchable so
 * that bench/bench_speed.c can measure them one by one in one process:
 * hn_solver_production() is what hn_sim_create sets; hn_solver_baseline()
 * is how runs were integrated before (the benchmark's first line). None of
 * them changes the model: with the same tolerances every setting integrates
 * the same equations, only at a different cost (and, for the Jacobian, with
 * another Newton path, so the results agree to the tolerances, not bit for
 * bit).
 */
#ifndef HN_SOLVER_H
#define HN_SOLVER_H

#include "headneck.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hn_solver {
    /* 1: the settling run and the impact share one Simbody system and
     * State; 0: each builds its own (as before). */
    int one_system;
    /* 1: T1's input is evaluated once per right-hand side, one interval
     * search for its four channels, starting from the previous interval;
     * 0: as before, at each of Simbody's three stages (position, rate,
     * second derivative), each channel searched from scratch. */
    int input_once;
    /* 1: CVODE uses hn_dyn_jacobian (the force elements' slopes through
     * Simbody's inverse mass matrix); 0: its dense difference quotients,
     * 2n right-hand sides per Jacobian. */
    int structured_jacobian;
    /* CVODE steps between Jacobians and Newton matrix set-ups; 0: CVODE's
     * defaults (51 and 20). A cheap Jacobian pays for itself more often. */
    long jac_every;
    /* The settling run's tolerances are the run's (hn_sim_set_tolerances)
     * times this (>= 1; rtol at most 1e-2, atol at most
     * HN_SIM_SETTLE_MAX_ATOL): it only has to find where the
     * fall passes the case's flexion, and the velocities are set to zero
     * there (docs/model.md §6), so its error enters the run through the posture
     * alone (bench_speed measures how much). */
    double settle_tolerance_factor;
#define HN_SIM_SETTLE_MAX_ATOL 1e-4 /* rad, rad/s: the production settling's */
    /* CVODE's step limit between two outputs (0: 1,000,000): a bound on
     * one run's cost; the tests set it low to make a run fail. */
    long max_steps;
    /* The equations of motion CVODE integrates: HN_DYNAMICS_CHAIN, the planar
     * recursion of chain.h (Simbody's equations in ~1 µs instead of ~13 µs
     * per right-hand side; one_system and input_once then concern the
     * Simbody system only), or HN_DYNAMICS_SIMBODY (as before). */
    hn_dynamics dynamics;
    /* 1: the upper-neck loads are sampled every HN_SIM_FINE_DT_S between the
     * outputs (docs/model.md §10.4), so that CFC 1000 and 600 can be applied;
     * 0: only at the outputs (the filtered loads and Nkm are then not
     * computed at a 1 ms output). bench_simulate measures what it costs. */
    int fine_loads;
    /* 1: a fine sample takes the joints' accelerations from CVODE's dense
     * output (its derivative, y') and computes the head's load from them
     * alone (hn_dyn_observe_head: no mass matrix, no solve; docs/model.md
     * §13.6); 0: a whole observation at the interpolated state (as before
     * issue 25). The outputs at the output times do not change; the fine
     * loads agree to the integration's error. */
    int fine_from_dense;
    /* 1 (with structured_jacobian): CVODE's Newton systems solved by the
     * n × n Schur complement of the structured Jacobian (ode_linsol.h,
     * docs/model.md §13.6) instead of a dense 2n × 2n LU; the same
     * Jacobian, so the same Newton iteration up to rounding. On in
     * production (docs/model.md §13.7). */
    int schur_solver;
    /* 1: with the active neck's controller, CVODE uses
     * hn_dyn_jacobian_control (the force laws' and the controller's slopes
     * through M⁻¹, no evaluation of the chain; docs/model.md §13.6); 0:
     * CVODE's difference quotients of the whole right-hand side (2n + 5
     * right-hand sides per Jacobian). */
    int control_jacobian;
    /* 1: the fine samples from the Taylor coefficients of the CVODE step
     * that covers them, taken once per step (CVodeGetDky at the step's end
     * for each derivative up to its order), then a few multiply-adds per
     * sample; 0: two CVodeGetDky calls per sample (as before). The same
     * interpolating polynomial, so the fine loads agree to rounding
     * (docs/model.md §13.7). */
    int fine_taylor;
    /* 1 (with control_jacobian): the active neck's Newton systems with the
     * kinematic rows θ̇ = u eliminated (ode_linsol.h hn_kinematic_solver:
     * 13 × 13 instead of 21 × 21 for eight joints); 0: CVODE's dense LU.
     * The same Newton iteration up to rounding (docs/model.md §13.7). */
    int kinematic_solver;
    /* 1 (with fine_from_dense and fine_taylor): of the dense output's y' a
     * fine sample takes only the joints' accelerations, the half the head's
     * load reads (hn_ode.fine_rate_first, _count); 0: the whole y' (the
     * rates again, which y holds, and the controller's). The same bits. */
    int fine_accelerations_only;
    /* 1: the fine samples' chain (hn_dyn_observe_head) and the upper-neck
     * load's axes take their sines and cosines from hn_sincos
     * (numerics/trig.h: within 2 ulp of 1, inline, the chain's angles side
     * by side) instead of libm's; 0: libm's. The right-hand side keeps
     * libm's: a different rounding in f moves CVODE's steps, and with them
     * the fine loads' integration error (docs/model.md §13.7), while these
     * samples do not feed back, so the steps stay the same to the bit. */
    int fast_trig_fine;
    /* 1: CVODE's vectors with SUNDIALS' fused operations (hn_ode
     * fused_vector_ops): a linear combination of its history (prediction,
     * step completion, the dense output) in one call instead of one axpy
     * per vector; 0: SUNDIALS' default. The same operations in the same
     * order: every channel of the five cases byte-identical on and off,
     * female35 and female35_active. */
    int fused_vector_ops;
    /* 1: CVODE's vector (and dense-matrix) arithmetic compiled with the
     * project (ode_vector.h; Debian's SUNDIALS is built unoptimised): each element
     * by the serial vector's own expression, so every channel is the same
     * bits on and off; 0: SUNDIALS' serial vector (hn_ode
     * sundials_vector_ops). */
    int own_vector_ops;
} hn_solver;

/* What hn_sim_create sets (chosen from bench/bench_speed.c's figures). */
void hn_solver_production(hn_solver *o);
/* The integration as it was before issue 12 (with tolerances 1e-6, 1e-8). */
void hn_solver_baseline(hn_solver *o);
/* Replace a simulation's solver settings (before hn_sim_run). */
hn_status hn_sim_set_solver(hn_sim *sim, const hn_solver *o);

#ifdef __cplusplus
}
#endif

#endif /* HN_SOLVER_H */
