/*
 * mujoco_host.c - the humanoid-on-a-sled host (see mujoco_host.h).
 *
 * What is loaded and how. sled.xml (ours) includes Debian's humanoid.xml by
 * its system path and adds a sled; nothing of the humanoid's file is copied.
 * MJCF cannot delete or re-pose included bodies, so after compiling, the host
 * edits the mjModel arrays:
 *  - the head goes: its body's mass and inertia become 0 and its geom no
 *    longer collides or shows (the neck model carries head and neck; the
 *    humanoid has no neck of its own, its head sphere floats above the chest);
 *  - the humanoid is seated: qpos_spring (the joints' spring reference)
 *    becomes the seated pose, so its joint springs hold that pose instead of
 *    pulling it back to standing, and each run starts from that pose (qpos0
 *    itself stays: MuJoCo measures hinge angles from it);
 *  - the subtree masses and mj_setConst's constants are recomputed.
 *
 * The sled's motion is prescribed: before every step and before every
 * exchange the rail joint's position and velocity are set to the pulse's
 * exact values, and during a step it is pushed with its mass × a(t). With a
 * 1e5 kg sled the humanoid's reaction (≈ 1.5 kN) changes its acceleration
 * within a step by ≈ 0.015 m/s², and the next step starts on the exact
 * trajectory again.
 */
#include "mujoco_host.h"
#include "plugin/hosts/sled_pulse.h"

#include <pthread.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

_Static_assert(sizeof(mjtNum) == sizeof(double),
               "the host expects MuJoCo built with double mjtNum");

#define DEG (M_PI / 180.0)

/* T1's anatomical centre in the torso's body frame. The torso body holds the
 * chest capsule (radius 0.07 m about its origin) and the shoulders (z = 0.06);
 * the removed head's centre was at (0, 0, 0.19). In the neck model (docs/model.md §2-3)
 * the head CG at the neutral posture lies at (+12, +150) mm from T1's centre:
 * OC on T1's z axis at 20 mm + sqrt(c² - 25²) mm = 117 mm above it (C7/T1 at
 * (-25, +20) mm, arc chord c = 2·228.75·sin(101.0/(2·228.75)) = 100.2 mm), the
 * CG +12, +33 mm from OC. T1's centre is put where that neck would carry the
 * head to the humanoid's own head position: (0 - 0.012, 0.19 - 0.150), inside
 * the chest capsule at shoulder height, 12 mm behind its axis. T1's axes are
 * the torso's (x forward, z up in the humanoid's standing pose). */
const double HN_MJHOST_T1_CENTRE[3] = {-0.012, 0.0, 0.040};

/* The seated pose (derived from humanoid.xml's body offsets):
 *  - torso at (0, 0, 1.0), reclined 20° (pitch -20°, the seatback angle);
 *    abdomen joints 0, so pelvis and lumbar recline with it;
 *  - hips -70° (joint axis +y: flexion of the thigh is negative here), so the
 *    thighs are horizontal (-20° - 70° = -90°); knees -90° (axis -y), so the
 *    shins hang vertically;
 *  - then the butt capsule's bottom (centre (-0.03, -0.425), r 0.09, in the
 *    torso frame) and the thighs' (hip at (-0.01, -0.465), r 0.06) lie at
 *    z = 0.500 and the feet's at 0.123 (as MuJoCo computes them for this
 *    pose): the seat pan (top 0.499) and floor plate (0.122) of sled.xml;
 *    the torso's back (x = -0.07) is 1 mm in front of the seatback. */
#define SEAT_TORSO_Z 1.0
#define SEAT_RECLINE (-20.0 * DEG)
static const struct {
    const char *joint;
    double angle_rad;
} seated_joints[] = {
    {"right_hip_y", -70.0 * DEG},
    {"left_hip_y", -70.0 * DEG},
    {"right_knee", -90.0 * DEG},
    {"left_knee", -90.0 * DEG},
};

struct hn_mjhost {
    mjModel *m;
    mjData *d;
    int torso, head, sled;
    int rail_qpos, rail_dof;
    mjtNum *seated_qpos; /* nq: where every run starts */
    double sled_mass_kg; /* sled and seatback: what the rail joint carries */
    double humanoid_mass_kg, head_mass_kg;
    double dt_s;
    double peak_mps2, duration_s;
    host_neck_fn neck;
    void *neck_user;
    double t0_s;
    long step;
    int badqacc_seen;
};

/* ------------------------------------------------------------------------ */

static void warning_to_stderr(const char *msg) { fprintf(stderr, "headneck: MuJoCo: %s\n", msg); }

static void set_warning_hook(void) { mju_user_warning = warning_to_stderr; }

/* MuJoCo's hook is one global: set once, whatever threads load scenes (each
 * set it, a data race that helgrind named, if a harmless one). */
void hn_mujoco_warnings_to_stderr(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, set_warning_hook);
}

void hn_mjhost_moment_transfer(const double force[3], const double moment_at_p[3],
                               const double p[3], const double q[3], double moment_at_q[3])
{
    double r[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
    double rxf[3] = {r[1] * force[2] - r[2] * force[1], r[2] * force[0] - r[0] * force[2],
                     r[0] * force[1] - r[1] * force[0]};
    for (int i = 0; i < 3; i++)
        moment_at_q[i] = moment_at_p[i] + rxf[i];
}

void hn_mjhost_point_acc(const double pose[3], const double vel[3], const double acc[3],
                         const double local_m[2], double out[2])
{
    double c = cos(pose[2]), s = sin(pose[2]), w = vel[2], al = acc[2];
    double r[2] = {local_m[0] * c + local_m[1] * s, -local_m[0] * s + local_m[1] * c};
    out[0] = acc[0] + al * r[1] - w * w * r[0];
    out[1] = acc[1] - al * r[0] - w * w * r[1];
}

double hn_mjhost_along_x(const double v[2], double pitch_rad)
{
    return v[0] * cos(pitch_rad) - v[1] * sin(pitch_rad);
}

void hn_mjhost_sled_pulse(double peak_mps2, double duration_s, double t_s, double *a_mps2,
                          double *v_mps, double *x_m)
{
    hn_host_sled_pulse(peak_mps2, duration_s, t_s, a_mps2, v_mps, x_m);
}

/* ------------------------------------------------------------------------ */

/* The world position of a body-frame point and its offset r from the body's
 * frame origin. */
static void body_point(const mjData *d, int body, const double point_body[3], double r[3],
                       double p[3])
{
    mju_rotVecMat(r, point_body, d->xmat + 9 * body);
    for (int i = 0; i < 3; i++)
        p[i] = d->xpos[3 * body + i] + r[i];
}

void hn_mjhost_smooth_pose(const double pose0[3], const double vel0[3], const double acc0[3],
                           const double vel1[3], const double acc1[3], double h, double pose1[3])
{
    for (int i = 0; i < 3; i++)
        pose1[i] = pose0[i] + h * (vel0[i] + vel1[i]) / 2.0 - h * h * (acc1[i] - acc0[i]) / 12.0;
}

void hn_mjhost_planar_state(const mjModel *m, const mjData *d, int body, const double point_body[3],
                            double pose[3], double vel[3], double acc[3])
{
    double r[3], p[3];
    body_point(d, body, point_body, r, p);
    const double *R = d->xmat + 9 * body; /* row-major, body to world */

    /* Pitch: the body's x axis (R's first column) is (cos θ, ·, -sin θ) for a
     * rotation θ about +y. Out-of-plane rotation makes this the projection. */
    pose[0] = p[0];
    pose[1] = p[2];
    pose[2] = atan2(-R[6], R[0]);

    /* Velocity: MuJoCo's 6-D velocity [ω; v] of the body frame's origin in
     * world axes (mjOBJ_XBODY: the frame at xpos; mjOBJ_BODY would be the
     * centre of mass), moved to the point: v_p = v_o + ω × r. */
    double v6[6], wxr[3];
    mj_objectVelocity(m, d, mjOBJ_XBODY, body, v6, 0);
    mju_cross(wxr, v6, r);
    vel[0] = v6[3] + wxr[0];
    vel[1] = v6[5] + wxr[2];
    vel[2] = v6[1];

    /* Acceleration: from d->cacc (mj_rnePostConstraint), the exact
     * acceleration of this state under the current forces; no finite
     * differences (contact makes those noisy at 0.1 ms, and lag half a step).
     * mj_objectAcceleration gives [α; a_o - g] (MuJoCo seeds the world's
     * acceleration with -g, as an accelerometer reads), already the classical
     * acceleration of the frame's origin. Moved to the point:
     * a_p = a_o + α × r + ω × (ω × r), then gravity added back. */
    double a6[6], axr[3], wxwxr[3];
    mj_objectAcceleration(m, d, mjOBJ_XBODY, body, a6, 0);
    mju_cross(axr, a6, r);
    mju_cross(wxwxr, v6, wxr);
    acc[0] = a6[3] + axr[0] + wxwxr[0] + m->opt.gravity[0];
    acc[1] = a6[5] + axr[2] + wxwxr[2] + m->opt.gravity[2];
    acc[2] = a6[1];
}

void hn_mjhost_apply_planar_load(const mjModel *m, mjData *d, int body, const double point_body[3],
                                 const double load[3])
{
    (void)m;
    double r[3], p[3];
    body_point(d, body, point_body, r, p);
    const double force[3] = {load[0], 0.0, load[1]};
    const double couple[3] = {0.0, load[2], 0.0};
    double moment_com[3];
    /* xfrc_applied acts at the body's centre of mass, d->xipos. */
    hn_mjhost_moment_transfer(force, couple, p, d->xipos + 3 * body, moment_com);
    mjtNum *x = d->xfrc_applied + 6 * body;
    for (int i = 0; i < 3; i++) {
        x[i] = force[i];
        x[3 + i] = moment_com[i];
    }
}

/* ------------------------------------------------------------------------ */

/* Read a whole file; NULL if it cannot be read. */
static char *read_text(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    char *buf = NULL;
    long n = -1;
    if (fseek(fp, 0, SEEK_END) == 0 && (n = ftell(fp)) >= 0 && fseek(fp, 0, SEEK_SET) == 0)
        buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, fp) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(fp);
    if (buf) {
        buf[n] = '\0';
        *len = (size_t)n;
    }
    return buf;
}

/* Every <include file="..."> of the text must be readable; say which is not,
 * and which Debian package provides the humanoid. */
static int check_includes(const char *xml, const char *sled_path, char *err, size_t errlen)
{
    const char *tag = "<include file=\"";
    for (const char *s = strstr(xml, tag); s; s = strstr(s + 1, tag)) {
        const char *b = s + strlen(tag), *e = strchr(b, '"');
        if (!e)
            break;
        char path[1024];
        snprintf(path, sizeof path, "%.*s", (int)(e - b), b);
        if (access(path, R_OK) != 0) {
            snprintf(err, errlen,
                     "%s includes %s, which is missing: install the Debian package "
                     "libmujoco-samples (apt-get install libmujoco-samples)",
                     sled_path, path);
            return -1;
        }
    }
    return 0;
}

static int find_id(const mjModel *m, int type, const char *name, const char *what, char *err,
                   size_t errlen)
{
    int id = mj_name2id(m, type, name);
    if (id < 0)
        snprintf(err, errlen, "the model has no %s named '%s' (is it MuJoCo's humanoid?)", what,
                 name);
    return id;
}

/* The head goes: no mass, no inertia, no contact, not drawn. */
static int remove_head(hn_mjhost *h, char *err, size_t errlen)
{
    mjModel *m = h->m;
    int geom = find_id(m, mjOBJ_GEOM, "head", "geom", err, errlen);
    if (geom < 0)
        return -1;
    h->head_mass_kg = m->body_mass[h->head];
    m->body_mass[h->head] = 0.0;
    for (int i = 0; i < 3; i++)
        m->body_inertia[3 * h->head + i] = 0.0;
    m->geom_contype[geom] = 0;
    m->geom_conaffinity[geom] = 0;
    m->geom_matid[geom] = -1;
    m->geom_rgba[4 * geom + 3] = 0.0f;
    return 0;
}

/* The seated pose: where runs start and what the joint springs pull to. */
static int seat_humanoid(hn_mjhost *h, char *err, size_t errlen)
{
    mjModel *m = h->m;
    if (!(h->seated_qpos = malloc(sizeof(mjtNum) * (size_t)m->nq))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int i = 0; i < m->nq; i++)
        h->seated_qpos[i] = m->qpos0[i];
    int root = find_id(m, mjOBJ_JOINT, "root", "joint", err, errlen);
    if (root < 0)
        return -1;
    if (m->jnt_type[root] != mjJNT_FREE || m->jnt_bodyid[root] != h->torso) {
        snprintf(err, errlen, "joint 'root' is not the torso's free joint");
        return -1;
    }
    mjtNum *q = h->seated_qpos + m->jnt_qposadr[root];
    q[0] = 0.0;
    q[1] = 0.0;
    q[2] = SEAT_TORSO_Z;
    q[3] = cos(SEAT_RECLINE / 2.0); /* quaternion (w, x, y, z): rotation about +y */
    q[4] = 0.0;
    q[5] = sin(SEAT_RECLINE / 2.0);
    q[6] = 0.0;
    for (size_t i = 0; i < sizeof seated_joints / sizeof seated_joints[0]; i++) {
        int j = find_id(m, mjOBJ_JOINT, seated_joints[i].joint, "joint", err, errlen);
        if (j < 0)
            return -1;
        double a = seated_joints[i].angle_rad;
        if (m->jnt_limited[j] && (a < m->jnt_range[2 * j] || a > m->jnt_range[2 * j + 1])) {
            snprintf(err, errlen, "seated angle of joint '%s' is outside its range",
                     seated_joints[i].joint);
            return -1;
        }
        h->seated_qpos[m->jnt_qposadr[j]] = a;
    }
    for (int i = 0; i < m->nq; i++)
        m->qpos_spring[i] = h->seated_qpos[i];
    return 0;
}

hn_mjhost *hn_mjhost_create(const char *sled_xml, double dt_s, char *err, size_t errlen)
{
    err[0] = '\0';
    if (!(dt_s > 0.0) || dt_s > 0.01) {
        snprintf(err, errlen, "timestep %g s is outside (0, 0.01]", dt_s);
        return NULL;
    }
    size_t len = 0;
    char *xml = read_text(sled_xml, &len);
    if (!xml) {
        snprintf(err, errlen, "cannot read the sled model %s", sled_xml);
        return NULL;
    }
    if (check_includes(xml, sled_xml, err, errlen) != 0) {
        free(xml);
        return NULL;
    }
    /* Through a VFS, so MuJoCo sees a file without a directory (see sled.xml). */
    mjVFS *vfs = malloc(sizeof *vfs); /* large: file name tables */
    hn_mjhost *h = calloc(1, sizeof *h);
    if (!vfs || !h) {
        snprintf(err, errlen, "out of memory");
        free(xml);
        free(vfs);
        free(h);
        return NULL;
    }
    mj_defaultVFS(vfs);
    int slot = -1;
    if (mj_makeEmptyFileVFS(vfs, "sled.xml", (int)len) == 0)
        slot = mj_findFileVFS(vfs, "sled.xml");
    if (slot >= 0) {
        memcpy(vfs->filedata[slot], xml, len);
        char mjerr[1000] = "";
        hn_mujoco_warnings_to_stderr();
        h->m = mj_loadXML("sled.xml", vfs, mjerr, sizeof mjerr);
        if (!h->m)
            snprintf(err, errlen, "%s: %s", sled_xml, mjerr);
    } else {
        snprintf(err, errlen, "MuJoCo's virtual file system refused %s", sled_xml);
    }
    mj_deleteVFS(vfs);
    free(vfs);
    free(xml);
    if (!h->m) {
        free(h);
        return NULL;
    }
    mjModel *m = h->m;
    int rail;
    if ((h->torso = find_id(m, mjOBJ_BODY, "torso", "body", err, errlen)) < 0 ||
        (h->head = find_id(m, mjOBJ_BODY, "head", "body", err, errlen)) < 0 ||
        (h->sled = find_id(m, mjOBJ_BODY, "sled", "body", err, errlen)) < 0 ||
        (rail = find_id(m, mjOBJ_JOINT, "sled_rail", "joint", err, errlen)) < 0 ||
        remove_head(h, err, errlen) != 0 || seat_humanoid(h, err, errlen) != 0 ||
        !(h->d = mj_makeData(m))) {
        if (!err[0])
            snprintf(err, errlen, "out of memory");
        hn_mjhost_free(h);
        return NULL;
    }
    h->rail_qpos = m->jnt_qposadr[rail];
    h->rail_dof = m->jnt_dofadr[rail];
    m->opt.timestep = dt_s;
    /* The seat's soft contacts (sled.xml) let the seated humanoid creep
     * (MuJoCo's soft friction: ≈ 5° of recline per second at rest); MuJoCo's
     * no-slip post-solver stops that (0.05° in 1 s). */
    m->opt.noslip_iterations = 10;
    h->dt_s = dt_s;
    /* Subtree masses after the head's removal (children follow parents in
     * MuJoCo's body order), then the constants that depend on qpos0. */
    for (int b = 0; b < m->nbody; b++)
        m->body_subtreemass[b] = m->body_mass[b];
    for (int b = m->nbody - 1; b > 0; b--)
        m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];
    mj_setConst(m, h->d);
    h->sled_mass_kg = m->body_subtreemass[h->sled];
    h->humanoid_mass_kg = m->body_subtreemass[h->torso];
    h->peak_mps2 = 37.0; /* docs/model.md §7: A = 37 m/s², T = 2 Δv / A = 0.150 s */
    h->duration_s = 0.150;
    return h;
}

void hn_mjhost_free(hn_mjhost *h)
{
    if (!h)
        return;
    if (h->d)
        mj_deleteData(h->d);
    if (h->m)
        mj_deleteModel(h->m);
    free(h->seated_qpos);
    free(h);
}

void hn_mjhost_set_pulse(hn_mjhost *h, double peak_mps2, double duration_s)
{
    h->peak_mps2 = peak_mps2;
    h->duration_s = duration_s;
}

void hn_mjhost_set_neck(hn_mjhost *h, host_neck_fn neck, void *user)
{
    h->neck = neck;
    h->neck_user = user;
}

const mjModel *hn_mjhost_model(const hn_mjhost *h) { return h->m; }
mjData *hn_mjhost_data(hn_mjhost *h) { return h->d; }
int hn_mjhost_t1_body(const hn_mjhost *h) { return h->torso; }
int hn_mjhost_sled_body(const hn_mjhost *h) { return h->sled; }
double hn_mjhost_humanoid_mass(const hn_mjhost *h) { return h->humanoid_mass_kg; }
double hn_mjhost_removed_head_mass(const hn_mjhost *h) { return h->head_mass_kg; }

static double host_time(const hn_mjhost *h) { return h->t0_s + (double)h->step * h->dt_s; }

/* Put the sled on its prescribed trajectory at time t and set its push. */
static double drive_sled(hn_mjhost *h, double t)
{
    double a, v, x;
    hn_mjhost_sled_pulse(h->peak_mps2, h->duration_s, t, &a, &v, &x);
    h->d->qpos[h->rail_qpos] = x;
    h->d->qvel[h->rail_dof] = v;
    h->d->qfrc_applied[h->rail_dof] = h->sled_mass_kg * a;
    return a;
}

/* The exchange at the current state: T1's state to the neck, its load onto
 * the torso (held through the next step). */
static void exchange(hn_mjhost *h, double sled_v_mujoco, hn_mjhost_sample *out)
{
    const mjModel *m = h->m;
    mjData *d = h->d;
    double t = host_time(h);
    d->time = t;
    double a_sled = drive_sled(h, t);
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);
    hn_mjhost_sample s = {.t_s = t, .sled_a_mps2 = a_sled, .sled_v_mps = sled_v_mujoco};
    hn_mjhost_planar_state(m, d, h->torso, HN_MJHOST_T1_CENTRE, s.t1_pose, s.t1_vel, s.t1_acc);
    s.t1_pose[2] += HN_MJHOST_T1_PITCH_OFFSET_RAD; /* T1's frame, not the torso's */
    s.gravity[0] = m->opt.gravity[0];
    s.gravity[1] = m->opt.gravity[2];
    if (h->neck)
        h->neck(t, s.t1_pose, s.t1_vel, s.t1_acc, s.gravity, s.load, h->neck_user);
    hn_mjhost_apply_planar_load(m, d, h->torso, HN_MJHOST_T1_CENTRE, s.load);
    if (out)
        *out = s;
}

int hn_mjhost_start(hn_mjhost *h, double t0_s, hn_mjhost_sample *out)
{
    mj_resetData(h->m, h->d);
    for (int i = 0; i < h->m->nq; i++) /* the seated pose, at rest */
        h->d->qpos[i] = h->seated_qpos[i];
    h->t0_s = t0_s;
    h->step = 0;
    h->badqacc_seen = h->d->warning[mjWARN_BADQACC].number;
    double v0;
    hn_mjhost_sled_pulse(h->peak_mps2, h->duration_s, t0_s, NULL, &v0, NULL);
    exchange(h, v0, out);
    return 0;
}

int hn_mjhost_step(hn_mjhost *h, hn_mjhost_sample *out, char *err, size_t errlen)
{
    mj_step(h->m, h->d);
    h->step++;
    mjData *d = h->d;
    /* MuJoCo resets the data itself when the accelerations blow up. */
    int bad = d->warning[mjWARN_BADQACC].number != h->badqacc_seen;
    for (int i = 0; i < h->m->nq && !bad; i++)
        bad = !isfinite(d->qpos[i]);
    if (bad) {
        snprintf(err, errlen, "MuJoCo became unstable at t = %.4f s (try a smaller --dt-ms)",
                 host_time(h));
        return -1;
    }
    exchange(h, d->qvel[h->rail_dof], out);
    return 0;
}

/* ------------------------------------------------------------------------ */

/* The stand-in's load point: the combined CG of head (3.47 kg at +12, +150 mm
 * from T1's centre, see HN_MJHOST_T1_CENTRE) and neck (0.663 kg, near the
 * centroid of the cervical arc, ≈ -9, +68 mm) at the neutral posture:
 * ((3.47·12 - 0.663·9)/4.133, (3.47·150 + 0.663·68)/4.133) ≈ (+9, +137) mm. */
const double HN_MJHOST_STANDIN_CG[2] = {0.009, 0.137};

void hn_mjhost_standin_neck(double t, const double t1_pose[3], const double t1_vel[3],
                            const double t1_acc[3], const double gravity[2], double load_out[3],
                            void *user)
{
    (void)t;
    (void)t1_vel;
    (void)t1_acc;
    (void)user;
    const double mass = HN_MJHOST_STANDIN_MASS_KG;
    double c = cos(t1_pose[2]), s = sin(t1_pose[2]);
    /* T1 frame -> world: a rotation θ about +y maps (x, z) to
     * (x cos θ + z sin θ, -x sin θ + z cos θ). */
    double rx = HN_MJHOST_STANDIN_CG[0] * c + HN_MJHOST_STANDIN_CG[1] * s;
    double rz = -HN_MJHOST_STANDIN_CG[0] * s + HN_MJHOST_STANDIN_CG[1] * c;
    double fx = mass * gravity[0], fz = mass * gravity[1];
    load_out[0] = fx;
    load_out[1] = fz;
    load_out[2] = rz * fx - rx * fz; /* (r × F)_y */
}
