/*
 * dynamics.h - the multibody system behind a narrow C interface (internal).
 *
 * dynamics.cpp builds a Simbody system from a compiled hn_model: T1 on a
 * planar mobilizer whose motion is prescribed from a callback, uniform
 * gravity, and under T1 the neck as model/simbody_neck.h builds it (the
 * builder the plugin's Simbody attachment uses too): the bodies C7 .. C1
 * and the head on revolute (pin) joints and two custom force elements at
 * every joint, the intervertebral spring (curve and end stop,
 * conservative) and the damper (activation-driven c(t) plus the end stop's
 * dissipation, which needs the joint rate); their math is in forces.c.
 *
 * The state seen from C is y = [θ_0 .. θ_{n-1}, θ̇_0 .. θ̇_{n-1}]: joint
 * angles from the neutral posture in the model frame's sign (flexion
 * positive), bottom joint (C7/T1) first.
 *
 * The same system is also computed by the planar chain of chain.h (the
 * default, params.dynamics); hn_dyn_check_chain compares the two.
 *
 * Inside, Simbody works in the plane X-Y of its frame B: X = x_M, Y = z_M,
 * Z = -y_M, so Simbody's angles about Z are extension positive (-θ_M).
 */
#ifndef HN_DYNAMICS_H
#define HN_DYNAMICS_H

#include "model/control.h"
#include "model/internal.h"

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Prescribed T1 motion, model frame M: centre position (x, z), angle
 * (flexion positive), and their first and second derivatives. */
typedef void (*hn_t1_motion_fn)(double t, double q[3], double qdot[3], double qddot[3],
                                void *user_data);
/* Damping coefficient c(t), N·m·s/rad. */
typedef double (*hn_damping_fn)(double t, void *user_data);
/* An external load on the head (docs/model.md §18.4: the head restraint's
 * contact, a host's load) at time t for the head's state: pose = head CG
 * (x, z) and head angle (flexion +), vel their rates, model frame M,
 * absolute. load = (fx, fz) at the head CG, N, M axes, and the moment
 * about +y (flexion +), N·m. */
typedef void (*hn_head_load_fn)(double t, const double pose[3], const double vel[3], double load[3],
                                void *user_data);

typedef struct hn_dyn_params {
    double gravity_mps2;    /* along -z of M */
    double stiffness_scale; /* s of docs/model.md §4 */
    hn_damping_fn damping;  /* NULL: no damping */
    void *damping_data;
    double stop_damping_factor; /* multiplies the end stops' damping (0: elastic stops) */
    hn_t1_motion_fn t1_motion;  /* NULL: T1 fixed at the origin */
    void *t1_data;
    /* 0: gravity_mps2 along -z, fixed. 1: a gravity vector in the plane that
     * hn_dyn_set_gravity may change between integrations (the plugin's hosts
     * give theirs each step); it starts as (0, -gravity_mps2). */
    int gravity_settable;
    /* the equations of motion: the chain (chain.h, default) or Simbody's
     * system (built at creation); Simbody's is built on first use by the
     * chain too where only it will do (hn_dyn_integrate_rkm) */
    hn_dynamics dynamics;
    /* NULL: no external load on the head (the paper's model); both engines
     * apply it as a force at the head CG and a moment on the head */
    hn_head_load_fn head_load;
    void *head_load_data;
    /* The active neck (control.h, docs/model.md §17), borrowed; NULL: none
     * (the paper's passive neck, and the system exactly as without it).
     * With it the state has HN_CONTROL_STATES more entries after the 2n
     * mechanical ones, both engines add its torques to the joints and its
     * reflex to the dampers' c, and hn_dyn_jacobian is refused (CVODE's
     * difference quotients cover the controller's coupling); the caller
     * may change the struct's contents between calls (its posture, tone,
     * reflex start). */
    const hn_control *control;
    /* 1: hn_dyn_observe_head's chain takes its sines and cosines from
     * hn_sincos (numerics/trig.h) instead of libm's; the right-hand side
     * keeps libm's, so the integration is the same to the bit. */
    int fast_trig_observe;
} hn_dyn_params;

typedef struct hn_dyn hn_dyn;

/* What one instant of a run looks like (model frame M, absolute, SI). */
typedef struct hn_observation {
    double t1_pos[2], t1_angle;         /* T1 anatomical centre, angle */
    double head_cg[2], head_angle;      /* head CG, head (anatomical frame) angle */
    double head_cg_acc[2];              /* head CG acceleration */
    double oc_pos[2], oc_acc[2];        /* occipital condyles */
    double t1_origin_acc[2];            /* T1 accelerometer origin acceleration */
    double joint_pos[HN_MAX_BODIES][2]; /* every joint's position */
    double body_angle[HN_MAX_BODIES];   /* every body's angle */
    double spring_Nm[HN_MAX_BODIES];    /* spring torque on the upper body, M sign */
    double damper_Nm[HN_MAX_BODIES];    /* damper torque on the upper body, M sign */
    double active_Nm[HN_MAX_BODIES];    /* active (controller) torque on the upper body, M sign */
    double activation[3];               /* a_r (the reflex), a_e, a_f (control.h); 0 without */
    double neck_force_on_head[2];       /* from C1 on the head at OC, M axes, N */
    double neck_moment_on_head;         /* about OC, about +y of M (flexion positive), N·m */
    double head_vel[2], head_rate;      /* head CG velocity; head angular rate (flexion +) */
    double head_load[3];                /* the external load on the head (hn_head_load_fn) */
    double energy_J;                    /* kinetic + spring + gravity potential */
} hn_observation;

hn_status hn_dyn_create(const hn_model *model, const hn_dyn_params *params, hn_dyn **out);
void hn_dyn_free(hn_dyn *dyn);
int hn_dyn_size(const hn_dyn *dyn); /* length of y: 2 × joints (+ HN_CONTROL_STATES) */

/* ẏ at (t, y). Returns 0, or -1 if Simbody threw (message in hn_last_error). */
int hn_dyn_deriv(hn_dyn *dyn, double t, const double *y, double *ydot);
/* ∂ẏ/∂y at (t, y) into J (2n × 2n, column-major: J[i + j·2n] = ∂ẏ_i/∂y_j),
 * for the implicit integrator: the springs' and dampers' slopes (diagonal
 * in joint coordinates) through the inverse mass matrix from Simbody; the
 * dependence of the inertial and gravity terms on the state is left out
 * (see dynamics.cpp). Returns 0, or -1 if Simbody threw. */
int hn_dyn_jacobian(hn_dyn *dyn, double t, const double *y, double *J);
/* The same Jacobian by its blocks (ode.h hn_jac_blocks_fn): the mass
 * matrix M (n × n, row-major) and the slopes dq = ∂τ/∂θ, du = ∂τ/∂θ̇ of
 * the joints' torques (M sign), J = [0, I; M⁻¹ diag(dq), M⁻¹ diag(du)].
 * Returns 0, or -1 (message in hn_last_error). */
int hn_dyn_jacobian_blocks(hn_dyn *dyn, double t, const double *y, double *M, double *dq,
                           double *du);
/* ∂ẏ/∂y with the controller (N = 2n + HN_CONTROL_STATES, column-major as
 * hn_dyn_jacobian): the joints' rows are M⁻¹ times the slopes of the
 * joints' torques (springs, dampers with the reflex's c, active torques)
 * with respect to every state, the controller's rows the slopes of its
 * rates; both by forward difference quotients of the force laws and
 * control.c alone (N evaluations of those, no evaluation of the chain),
 * and, as in hn_dyn_jacobian, without the dependence of the inertial and
 * gravity terms on the state. Returns 0, or -1 (hn_last_error). */
int hn_dyn_jacobian_control(hn_dyn *dyn, double t, const double *y, double *J);
/* The forward difference quotients' increment for a state at y: √ε·max(|y|,
 * 1e-3), so that a state at zero (the rates at rest) gets a slope above
 * round-off (hn_dyn_jacobian_control and the stepped neck's contact
 * Jacobian alike). */
static inline double hn_dq_increment(double y)
{
    return 1.4901161193847656e-08 * fmax(fabs(y), 1e-3);
}
/* Everything the outputs need at (t, y). */
hn_status hn_dyn_observe(hn_dyn *dyn, double t, const double *y, hn_observation *obs);

/* The head's part of the observation at (t, y) with the rates yp = ẏ
 * given (e.g. an integrator's dense output): head_angle, head_cg,
 * head_vel, head_rate, head_load and the neck's load on the head; the
 * chain leaves the other fields as they were (a fine sample, taken
 * thousands of times a run, does not clear the whole observation). The
 * chain computes it from yp's joint accelerations without
 * solving the equations of motion (chain.h hn_chain_head_reaction), so it
 * is f's answer only as far as yp agrees with f(t, y); on Simbody's
 * system it is hn_dyn_observe (yp unused). */
hn_status hn_dyn_observe_head(hn_dyn *dyn, double t, const double *y, const double *yp,
                              hn_observation *obs);

/* The gravity vector (x, z of M, m/s²) from now on; needs
 * params.gravity_settable. */
hn_status hn_dyn_set_gravity(hn_dyn *dyn, const double g_mps2[2]);

/* The load the neck exerts on T1 at (t, y): the C7/T1 joint's reaction on
 * T1 (Simbody's mobilizer reaction, which includes the joint's spring and
 * damper torques) moved from the joint to T1's anatomical centre. load =
 * (fx, fz) in M axes, N, and the moment about +y of M (flexion positive)
 * about T1's centre, N·m. */
hn_status hn_dyn_t1_load(hn_dyn *dyn, double t, const double *y, double load[3]);

/* The torques (M sign, on each joint's upper body) that hold the joints
 * at y's angles at rest: T1 at its pose at time t but at rest, gravity on,
 * no joint rate: the statics of the chain (either engine's equations). */
hn_status hn_dyn_hold_torques(hn_dyn *dyn, double t, const double *y, double *torque_Nm);

/* Compare the chain for `model` with Simbody's system for simbody_model
 * (NULL: the same model; another one only to show that the comparison can
 * fail): ẏ, the observation and the load on T1 at `count` reproducible
 * pseudo-random states (joint angles within ±0.25 rad, rates ±10 rad/s,
 * T1 moving, gravity on, c(t) = 0.7 N·m·s/rad), with params' stiffness
 * scale and stop damping; every other state with an external load on the
 * head: a head restraint's contact (contact.h, a pad moving with T1 that
 * the head presses in some states and misses in others) plus a constant
 * load; and the odd-numbered states with the controller on (posture+reflex,
 * the model's control block or control.h's check values, random tone,
 * posture and controller states, the reflex started), so that the active
 * torques and the reflex's damping are compared too. max_rel_diff receives
 * the largest difference,
 * relative to max(1, |Simbody's value|) (the joint accelerations: to the
 * largest of them, since the mass matrix couples the joints). */
hn_status hn_dyn_check_chain(const hn_model *model, const hn_model *simbody_model,
                             const hn_dyn_params *params, int count, double *max_rel_diff);

/* The quick check (docs/model.md §13.5): states 10 and 11 of that sequence
 * alone, both with the head load on and the restraint pressed (on every
 * bundled model), the controller idle in one and on in the other: every
 * term of the equations is non-zero in them, so a term that differs shows
 * as in the full check. If neither presses the restraint (a head the
 * check's pad misses there), the first 16 states are compared. */
#define HN_DYN_CHECK_QUICK_FIRST 10
#define HN_DYN_CHECK_QUICK_STATES 2
hn_status hn_dyn_check_chain_quick(const hn_model *model, const hn_model *simbody_model,
                                   const hn_dyn_params *params, double *max_rel_diff);

/* 1 (the default): the checks realise Simbody's state once a state for its
 * derivatives, observation and load on T1; 0: once for each, as before
 * (the same numbers): for bench_load's levers only, not while a check runs. */
void hn_dyn_check_set_one_realisation(int on);

/* Integrate with Simbody's RungeKuttaMerson from (t0, y) and call `report`
 * at t0 + k·dt_out for k = 0..nout-1 (y updated in place, the controller's
 * states too: with params.control they are continuous states of Simbody's
 * system). Returns the status; steps receives the integrator's step count. */
typedef hn_status (*hn_report_fn)(double t, const double *y, void *user_data);
hn_status hn_dyn_integrate_rkm(hn_dyn *dyn, double t0, double *y, double dt_out, long nout,
                               double accuracy, hn_report_fn report, void *user_data, long *steps);

#ifdef __cplusplus
}
#endif

#endif /* HN_DYNAMICS_H */
