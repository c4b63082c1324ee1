/*
 * chain.h - the planar multibody chain in plain C (internal): the same
 * system that dynamics.cpp builds in Simbody, T1 with prescribed motion and
 * the bodies C7 .. head on pins, computed by recursion over the chain.
 *
 * Why: Simbody is the model of record, but one realization of its system
 * costs ~13 µs, almost all of it in generic machinery (state cache, spatial
 * algebra in 3-D) that a planar chain of 9 bodies does not need. The chain
 * computes the same equations of motion in ~1 µs. Every model is checked
 * against Simbody when it is loaded (hn_dyn_check_chain), the tests compare
 * the two at random states and over whole runs, and every command can run
 * on Simbody instead (--dynamics simbody).
 *
 * Frames and signs are Simbody's (dynamics.cpp): the plane X-Y of frame B,
 * X = x_M, Y = z_M, Z = -y_M; angles about Z (extension positive, -θ_M);
 * a joint's torque is the torque about Z on the upper body.
 *
 * The equations (Newton-Euler, Featherstone's recursive form reduced to the
 * plane): a forward pass gives every body's angle, joint position, CG and
 * their rates and accelerations from T1's motion and the joints' q, u, u̇;
 * a backward pass gives the force f_k and moment n_k (about joint k) that
 * each body's parent exerts on it,
 *     f_k = m_k (a_k - g) + f_{k+1},
 *     n_k = I_k α_k + c_k × m_k (a_k - g) + (o_{k+1} - o_k) × f_{k+1} + n_{k+1},
 * with c_k the CG from joint k and a_k the CG's acceleration. A pin only
 * carries its applied torque about its axis, so n_k(u̇) = τ_k: with
 * n = M u̇ + h, h is n at u̇ = 0, M (whose columns are n at unit u̇_j with
 * no velocity, gravity or T1 acceleration) comes from the composite bodies
 * above each joint in O(n²) (chain.c), and u̇ = M⁻¹ (τ - h) by Cholesky.
 */
#ifndef HN_CHAIN_H
#define HN_CHAIN_H

#include "model/internal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* T1's body: its mass is immaterial to the neck (its motion is prescribed,
 * docs/model.md §2) but counts in the energy; the same nominal values in both
 * engines. */
#define HN_T1_NOMINAL_MASS_KG 1.0
#define HN_T1_NOMINAL_INERTIA_KGM2 1e-3

/* T1's prescribed motion in B: q = (angle about Z, X, Y) of T1's
 * anatomical centre, and its first and second time derivatives. */
typedef struct hn_chain_t1 {
    double q[3], v[3], a[3];
} hn_chain_t1;

/* One instant of the chain, B frame, absolute; index 0 is T1, k + 1 is
 * the model's body k. */
typedef struct hn_chain_point {
    int n;                                     /* moving bodies */
    double angle[HN_MAX_BODIES + 1];           /* about Z */
    double omega[HN_MAX_BODIES + 1];           /* angular rate */
    double alpha[HN_MAX_BODIES + 1];           /* angular acceleration */
    double origin[HN_MAX_BODIES + 1][2];       /* body frame origin (lower joint) */
    double origin_v[HN_MAX_BODIES + 1][2];     /* its velocity */
    double origin_a[HN_MAX_BODIES + 1][2];     /* its acceleration */
    double cg[HN_MAX_BODIES + 1][2];           /* CG */
    double joint_offset[HN_MAX_BODIES + 1][2]; /* origin from the parent's origin */
    double cg_offset[HN_MAX_BODIES + 1][2];    /* CG from the body's origin */
    double cg_v[HN_MAX_BODIES + 1][2], cg_a[HN_MAX_BODIES + 1][2];
    double force[HN_MAX_BODIES + 1][2]; /* from the parent on the body, at its origin */
    double moment[HN_MAX_BODIES + 1];   /* from the parent, about its origin */
} hn_chain_point;

/* The joints' mass matrix at q (n × n, row-major): the inertia seen by the
 * pins with T1 held. */
void hn_chain_mass_matrix(const hn_model *m, const double *q, double *M);

/* An external load on the head (the last body) at a point whose
 * positions and velocities are known (its accelerations are not yet):
 * load = (X, Y) force at the head's CG and the moment about Z (B frame),
 * docs/model.md §18.4. */
typedef void (*hn_chain_head_load_fn)(const hn_chain_point *p, double load[3], void *user_data);

/* Forward dynamics: u̇ from q, u and the joints' applied torques tau
 * (Simbody signs), and the point p at that u̇ (loads included). M, if not
 * NULL, receives the mass matrix. head_load (NULL: none) adds an external
 * load on the head, evaluated once at (q, u). Returns 0, or -1 if the mass
 * matrix is not positive definite. */
int hn_chain_forward(const hn_model *m, const hn_chain_t1 *t1, const double g[2], const double *q,
                     const double *u, const double *tau, hn_chain_head_load_fn head_load,
                     void *head_load_data, double *udot, double *M, hn_chain_point *p);

/* The head's kinematics and its parent's load on it (p->force[n],
 * p->moment[n]) at q, u and a given u̇ (Simbody signs): the forward pass
 * and the head's Newton–Euler alone, no mass matrix and no solve. The
 * lower bodies' force and moment, and their CGs' velocities and
 * accelerations, are not computed. head_load as for
 * hn_chain_forward. fast_trig 0: libm's sines and cosines, as
 * hn_chain_forward takes them, so that with its u̇ it gives its head load
 * to the last bit; 1: hn_sincos's (numerics/trig.h, within 2 ulp of 1). */
void hn_chain_head_reaction(const hn_model *m, const hn_chain_t1 *t1, const double g[2],
                            const double *q, const double *u, const double *udot,
                            hn_chain_head_load_fn head_load, void *head_load_data, int fast_trig,
                            hn_chain_point *p);

/* The acceleration (X, Y) at p of the point fixed at r (the body's own
 * frame) in body c (0: T1, k + 1: the model's body k). */
void hn_chain_station_acc(const hn_chain_point *p, int c, const double r[2], double out[2]);

/* Kinetic energy plus gravity's potential (-m g·p_cg, T1's nominal body
 * included) at p, as Simbody counts them; the springs' energy is the
 * caller's. */
double hn_chain_energy(const hn_model *m, const double g[2], const hn_chain_point *p);

/* Invert (or solve with) the n × n symmetric positive definite A
 * (row-major, n <= HN_MAX_BODIES) by Cholesky factorisation; false if A is
 * not positive definite. */
int hn_spd_inverse(int n, const double *A, double *inv);
int hn_spd_solve(int n, const double *A, const double *b, double *x);

#ifdef __cplusplus
}
#endif

#endif /* HN_CHAIN_H */
