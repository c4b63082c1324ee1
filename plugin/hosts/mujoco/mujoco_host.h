/*
 * mujoco_host.h - a MuJoCo host for the neck: Debian's MuJoCo humanoid,
 * without its head, seated on a sled that runs a rear-impact pulse, with
 * the neck's load applied to its upper torso (docs/model.md §14, issue 10).
 *
 * The neck is a callback (host_neck_fn). Each step the host gives it T1's
 * planar state at the step's end and applies the load it returns during the
 * next step (explicit co-simulation, zero-order hold on the load).
 * headneck_mujoco_host (mujoco_host_main.c) passes the plugin's neck through
 * its C ABI; hn_mjhost_standin_neck is a static stand-in for tests.
 *
 * Frames (docs/model.md §1, model frame M): MuJoCo's world, x forward (the humanoid
 * faces +x), z up, the sagittal plane is x-z; pitch is the rotation about +y,
 * positive when it turns x toward -z (flexion). Planar vectors are
 * (x, z, pitch): pose (m, m, rad), velocity (m/s, m/s, rad/s), acceleration
 * (m/s², m/s², rad/s²), absolute (inertial world), gravity excluded; gravity
 * is (g_x, g_z) in m/s². Loads are (fx, fz, my): the force (N) and moment
 * (N·m, about +y) the neck exerts on T1, at T1's anatomical centre, in world
 * axes.
 *
 * T1 is the humanoid's "torso" body (chest, shoulders and arms; the head was
 * welded to it). Its anatomical centre is the point HN_MJHOST_T1_CENTRE in
 * the torso's body frame (see mujoco_host.c for the derivation), its axes
 * the torso's turned by HN_MJHOST_T1_PITCH_OFFSET_RAD.
 */
#ifndef HN_MUJOCO_HOST_H
#define HN_MUJOCO_HOST_H

#include <stddef.h>

#include <mujoco/mujoco.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The neck, as the host sees it: given T1's planar pose, velocity and
 * acceleration at time t (s) and gravity, write the load the neck exerts on
 * T1 (fx, fz in N, my in N·m; at T1's anatomical centre, world axes). */
typedef void (*host_neck_fn)(double t, const double t1_pose[3], const double t1_vel[3],
                             const double t1_acc[3], const double gravity[2],
                             double load_out[3] /* fx, fz, my on T1 */, void *user);

/* Debian's humanoid (libmujoco-samples), included by sled.xml. */
#define HN_MJHOST_HUMANOID_XML "/usr/share/mujoco/model/humanoid/humanoid.xml"

/* T1's anatomical centre in the torso's body frame (m). */
extern const double HN_MJHOST_T1_CENTRE[3];
/* T1's anatomical frame is the torso's turned forward (flexion) by this
 * pitch, the seatback's recline: seated, T1 is upright, as the neck's
 * neutral posture has it (head and T1 frames parallel to the sled's). */
#define HN_MJHOST_T1_PITCH_OFFSET_RAD (20.0 * 3.14159265358979323846 / 180.0)

/* ---- plain mechanics, no MuJoCo state (tests call these directly) ---- */

/* Moment about point q of a force applied at point p together with a couple:
 * m_q = m_p + (p - q) × f. All vectors world-frame, 3-D. */
/* MuJoCo's warnings on stderr ("headneck: MuJoCo: ..."), not in a
 * MUJOCO_LOG.TXT it would write into the user's working folder; the hosts
 * call it before they load a scene (a run MuJoCo found unstable still
 * fails, with its own message). */
void hn_mujoco_warnings_to_stderr(void);

void hn_mjhost_moment_transfer(const double force[3], const double moment_at_p[3],
                               const double p[3], const double q[3], double moment_at_q[3]);

/* The acceleration (world x, z; gravity excluded) of the point at local_m
 * (x, z in the body's frame, m) of a planar body whose frame has pose, vel
 * and acc (x, z, pitch as above: pitch turns x toward -z): the frame's
 * origin's acceleration plus α × r - ω² r, r the point's offset turned by
 * the pitch, the rotation about +y (ω × r = (ω r_z, -ω r_x)). */
void hn_mjhost_point_acc(const double pose[3], const double vel[3], const double acc[3],
                         const double local_m[2], double out[2]);
/* A world (x, z) vector's component along the x axis of a body at pitch
 * (that axis is (cos pitch, -sin pitch)): what an accelerometer fixed to
 * the body along its x reads (gravity aside). */
double hn_mjhost_along_x(const double v[2], double pitch_rad);

/* The synthetic JARI-like sled pulse (docs/model.md §7): a(t) = A sin²(πt/T) for
 * 0 <= t <= T, 0 otherwise, and its exact integrals from rest at x = 0:
 * v(t) = A (t/2 - T sin(2πt/T)/(4π)), x(t) = A (t²/4 + T² (cos(2πt/T) - 1)/(8π²)),
 * so Δv = A T / 2 (37 m/s², 0.150 s: 2.775 m/s = 9.99 km/h). Any output may be NULL. */
void hn_mjhost_sled_pulse(double peak_mps2, double duration_s, double t_s, double *a_mps2,
                          double *v_mps, double *x_m);

/* ---- planar state and load on a MuJoCo body ---- */

/* The planar pose, velocity and acceleration (gravity excluded) of the point
 * point_body (body frame, m) of body `body`. Needs mj_forward and
 * mj_rnePostConstraint on d first (the acceleration comes from d->cacc). */
void hn_mjhost_planar_state(const mjModel *m, const mjData *d, int body, const double point_body[3],
                            double pose[3], double vel[3], double acc[3]);

/* T1's pose for the neck's next exchange, from the last pose handed over
 * (pose0, with vel0 and acc0 h seconds before) and the host's velocity and
 * acceleration now: the increment of the smooth motion with those end
 * values, h (v0 + v1)/2 - h² (a1 - a0)/12 (exact when the pose is a
 * polynomial of degree 4 or less in time), each of the three (x, z, pitch).
 * A semi-implicit Euler host sets p1 = p0 + h v1 instead, about h² a/2 a
 * step away, and the plugin's quintic join of p, v and a would carry that
 * mismatch δ as an in-step acceleration swing of up to 5.8 δ/h² (docs/speed.md,
 * the seat test). The smoothed pose stays within about h |v1 - v(start)| / 2
 * of an Euler host's. */
void hn_mjhost_smooth_pose(const double pose0[3], const double vel0[3], const double acc0[3],
                           const double vel1[3], const double acc1[3], double h, double pose1[3]);

/* Apply a planar load (fx, fz, my) acting at point_body (body frame, m) of
 * body `body`: writes d->xfrc_applied (world frame, at the body's centre of
 * mass, so the moment is transferred with r × F). Overwrites that body's row. */
void hn_mjhost_apply_planar_load(const mjModel *m, mjData *d, int body, const double point_body[3],
                                 const double load[3]);

/* ---- the host: humanoid on a sled ---- */

typedef struct hn_mjhost hn_mjhost;

/* One exchange at the end of a step. */
typedef struct hn_mjhost_sample {
    double t_s;         /* time from the pulse's onset (negative while settling) */
    double sled_a_mps2; /* the prescribed sled acceleration, x */
    double sled_v_mps;  /* the sled's velocity, x, as MuJoCo has it */
    double t1_pose[3];  /* x, z (m), pitch (rad, flexion positive; T1's frame) */
    double t1_vel[3];   /* m/s, m/s, rad/s */
    double t1_acc[3];   /* m/s², m/s², rad/s², gravity excluded */
    double gravity[2];  /* g_x, g_z (m/s²) */
    double load[3];     /* fx, fz (N), my (N·m) on T1 at its centre, world axes */
} hn_mjhost_sample;

/* Load sled.xml (path) with the humanoid it includes, remove the head, seat
 * the humanoid, set the timestep (s). NULL on error, with a message in err. */
hn_mjhost *hn_mjhost_create(const char *sled_xml, double dt_s, char *err, size_t errlen);
void hn_mjhost_free(hn_mjhost *host);

/* The pulse (peak m/s², duration s; peak 0 for a run at rest). Default: docs/model.md §7. */
void hn_mjhost_set_pulse(hn_mjhost *host, double peak_mps2, double duration_s);
/* The neck callback and its user pointer (default: no neck, zero load). */
void hn_mjhost_set_neck(hn_mjhost *host, host_neck_fn neck, void *user);

/* Start at time t0_s (s, <= 0 to settle before the pulse): reset to the
 * seated pose, make the first exchange and return it in out. */
int hn_mjhost_start(hn_mjhost *host, double t0_s, hn_mjhost_sample *out);
/* Advance one MuJoCo step with the load held, then exchange at the step's
 * end. Returns 0, or -1 if MuJoCo reported an instability (message in err). */
int hn_mjhost_step(hn_mjhost *host, hn_mjhost_sample *out, char *err, size_t errlen);

/* Read-only views for callers and tests. */
const mjModel *hn_mjhost_model(const hn_mjhost *host);
mjData *hn_mjhost_data(hn_mjhost *host);
int hn_mjhost_t1_body(const hn_mjhost *host); /* the torso */
int hn_mjhost_sled_body(const hn_mjhost *host);
double hn_mjhost_humanoid_mass(const hn_mjhost *host);     /* kg, after removing the head */
double hn_mjhost_removed_head_mass(const hn_mjhost *host); /* kg */

/* ---- the stand-in neck (TESTING THE COUPLING ONLY, not a neck model) ---- */

/* Static weight of head and neck, m g with m = 3.47 + 0.663 kg (docs/model.md §2),
 * acting at a point above T1, HN_MJHOST_STANDIN_CG in T1's frame (rotated
 * with T1's pitch): load = (m g_x, m g_z, (r × m g)_y). No inertia, no
 * dynamics: it only lets the host run end to end. user is unused. */
#define HN_MJHOST_STANDIN_MASS_KG (3.47 + 0.663)
extern const double HN_MJHOST_STANDIN_CG[2]; /* x, z in T1's frame (m) */
void hn_mjhost_standin_neck(double t, const double t1_pose[3], const double t1_vel[3],
                            const double t1_acc[3], const double gravity[2], double load_out[3],
                            void *user);

#ifdef __cplusplus
}
#endif

#endif
