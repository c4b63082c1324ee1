/*
 * seat_host.h - the seat-test host: a seated body (models/hosts/NAME.xml) in a
 * seat (models/seats/NAME.yaml) on a sled, in Debian's MuJoCo, carrying the
 * headneck neck at T1 through a callback (docs/model.md §19).
 *
 * What MuJoCo integrates: the body (pelvis free; lumbar, thorax and legs on
 * hinges with the body file's spring-dampers), the seatback (a hinge at the
 * recliner axis with the seat file's stiffness and damping) and the sled (a
 * prescribed slide along x). What the host computes each step and applies
 * over the next (explicit, zero-order hold): the foam contacts of the body's
 * contact spheres (sites cushion_* against the cushion, back_* against the
 * seatback; seat.h's Hunt–Crossley law and stick-slip friction; the
 * reaction goes onto the seatback), the lap belt (site belt_lap to the
 * anchor) and the neck's load on T1 (site t1). MuJoCo's own collisions are
 * off.
 *
 * Frames (docs/model.md §1's model frame M): MuJoCo's world, x forward, z
 * up, pitch about +y positive in flexion; planar vectors (x, z, pitch) in m,
 * m, rad. The sled starts with the bight B at (0, seat bight height).
 * Quantities "in the seat" are relative to B in the sled's axes.
 *
 * The head restraint (docs/model.md §18) is computed by the neck itself
 * (hnp_neck_set_head_restraint / hnp_neck_set_restraint_motion): the host
 * gives the seatback's pose and velocity for that (hn_seathost_seatback).
 */
#ifndef HN_SEAT_HOST_H
#define HN_SEAT_HOST_H

#include "model/seat.h"
#include "mujoco_host.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The sled's motion at time t (s): acceleration, velocity, position along
 * x (m/s², m/s, m), 0 before the pulse. NULL: at rest. */
typedef void (*hn_sled_motion_fn)(double t, double *a, double *v, double *x, void *user);

#define HN_SEATHOST_MAX_CONTACTS 16

typedef struct hn_seathost hn_seathost;

/* One exchange at the end of a step. */
typedef struct hn_seathost_sample {
    double t_s;
    double sled_a_mps2, sled_v_mps, sled_x_m;
    double t1_pose[3], t1_vel[3], t1_acc[3]; /* as mujoco_host.h, T1's frame (site t1) */
    double gravity[2];
    double neck_load[3];   /* the neck's load on T1 at its centre, world axes */
    double hpoint_seat[2]; /* the H-point relative to B, sled axes (m) */
    double pelvis_pitch_rad, thorax_pitch_rad;
    double seatback_deflection_rad; /* the recliner's rotation, rearward positive */
    double cushion_force[2];        /* the cushion's total force on the body (fx, fz, N) */
    double back_force[2];           /* the seatback's */
    double belt_force[2];           /* the belt's */
    double belt_tension_N;
    int n_cushion_contacts, n_back_contacts;
    double max_body_speed_mps;   /* the fastest contact sphere's speed relative to the sled */
    double max_joint_rate_radps; /* the fastest body or recliner hinge */
} hn_seathost_sample;

/* Build the scene from a body file and a loaded seat; timestep dt (s). NULL
 * on error with a message naming the file and what is wrong (a body file
 * lacking a named body, joint or site the host needs). */
hn_seathost *hn_seathost_create(const char *body_xml, const hn_seat *seat, double dt_s, char *err,
                                size_t errlen);
void hn_seathost_free(hn_seathost *h);

void hn_seathost_set_neck(hn_seathost *h, host_neck_fn neck, void *user);
void hn_seathost_set_sled(hn_seathost *h, hn_sled_motion_fn motion, void *user);
/* Gravity (g_x, g_z), default (0, -9.81); for the drop test. */
void hn_seathost_set_gravity(hn_seathost *h, double gx, double gz);
/* Seat the body (reclined onto the seatback, resting on the cushion, the
 * contacts just touching, raised by lift_m above that), reset to rest and
 * exchange at time t0_s (<= 0 to settle before the pulse). */
int hn_seathost_start(hn_seathost *h, double t0_s, double lift_m, hn_seathost_sample *out);
/* A load on the seatback (fx, fz in N, my in N·m flexion positive, world
 * axes) at its recliner axis, held from the next step on until replaced:
 * the head restraint's reaction (hnp_neck_contact), or a test's. */
void hn_seathost_set_seatback_load(hn_seathost *h, const double load[3]);
/* Buckle the belt now: its design length becomes the current one, so that it
 * holds its pretension on the body as it sits (call once settled; before,
 * the belt is as fitted on the body when it was put in the seat). */
void hn_seathost_buckle(hn_seathost *h);
/* MuJoCo's timestep and the exchanges' from now on (the host's time goes
 * on from where it is; unchanged: nothing changes). */
void hn_seathost_set_timestep(hn_seathost *h, double dt_s);
/* One MuJoCo step with the loads held, then the exchange; -1 and a message
 * if MuJoCo became unstable. */
int hn_seathost_step(hn_seathost *h, hn_seathost_sample *out, char *err, size_t errlen);
/* hn_seathost_step in two halves: the step and the exchange up to the neck
 * (*s: the sample so far, T1's state for the neck), then the neck's call and
 * the rest; the two in turn are hn_seathost_step. */
int hn_seathost_step_to_neck(hn_seathost *h, hn_seathost_sample *s, char *err, size_t errlen);
void hn_seathost_step_from_neck(hn_seathost *h, hn_seathost_sample *s, hn_seathost_sample *out);
/* A copy of h as it is (MuJoCo's model and data copied whole; neck and sled
 * callbacks unset): stepped on, it computes what h would, bit for bit. NULL
 * on error (err says why). */
hn_seathost *hn_seathost_copy(const hn_seathost *h, char *err, size_t errlen);

/* The body's mass without head and neck (kg), the body file's neck model
 * (its <custom> text neck_model; "" if none). */
double hn_seathost_body_mass(const hn_seathost *h);
const char *hn_seathost_neck_model(const hn_seathost *h);
/* The seatback's planar pose (x, z, pitch: its frame at the recliner axis,
 * pitch flexion positive, 0 at the design recline) and velocity, world axes. */
void hn_seathost_seatback(const hn_seathost *h, double pose[3], double vel[3]);
const mjModel *hn_seathost_model(const hn_seathost *h);
mjData *hn_seathost_data(hn_seathost *h);

#ifdef __cplusplus
}
#endif

#endif
