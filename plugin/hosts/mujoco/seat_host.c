/*
 * seat_host.c - the seat-test host (seat_host.h, docs/model.md §19).
 *
 * The scene is written as MJCF text into MuJoCo's virtual file system: it
 * includes the body file by its absolute path and adds the sled with the
 * cushion (drawn only) and the seatback on its recliner hinge. The contacts,
 * the belt and the neck are forces the host computes from the state at the
 * start of each step and holds over it (mj_applyFT into qfrc_applied; the
 * neck through xfrc_applied, as mujoco_host.c does).
 */
#include "seat_host.h"
#include "base/base.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SLED_MASS_KG 1e5
#define SURFACE_OVERLAP_M 0.05 /* the surfaces reach this far behind the bight */

typedef struct contact {
    int site, body, surface; /* surface: 0 cushion, 1 seatback */
    double radius_m, stretch_m;
} contact;

struct hn_seathost {
    hn_seat seat;
    mjModel *m;
    mjData *d;
    int pelvis, thorax, legs, seatback, sled;
    int rail_qpos, rail_dof, root_qpos, root_dof, hip_qpos, recliner_qpos, recliner_dof;
    int t1_site, hpoint_site, belt_site;
    contact c[HN_SEATHOST_MAX_CONTACTS];
    int nc, n_cushion, n_back;
    double seatback_load[3];
    double body_mass_kg, back_tilt_rad, dt_s, t0_s, belt_L0_m;
    char neck_model[PATH_MAX];
    host_neck_fn neck;
    void *neck_user;
    hn_sled_motion_fn sled_fn;
    void *sled_user;
    long step;
    int badqacc_seen;
    /* T1's pitch as handed to the neck, unwrapped across exchanges (atan2
     * wraps at ±180°, a 2π jump in one step the neck refuses) */
    double t1_pitch_rad;
    int t1_pitch_set;
};

/* ---- the scene ------------------------------------------------------------ */

static void scene_xml(const char *body_path, const hn_seat *s, char *out, size_t len)
{
    double b = s->recline_rad, bz = s->bight_height_m;
    double hx = s->recliner_x_m, hz = bz + s->recliner_z_m; /* the hinge, sled frame */
    /* the seatback's CG: up its surface line from B, in the hinge's frame */
    double cgx = -hx - s->seatback_cg_m * sin(b), cgz = bz - hz + s->seatback_cg_m * cos(b);
    double I = s->seatback_inertia_kgm2, ca = s->cushion_angle_rad, Lc = s->cushion.length_m;
    double Lb = s->back.length_m;
    snprintf(out, len,
             "<mujoco model=\"seat_test\">\n"
             "  <include file=\"%s\"/>\n"
             "  <option gravity=\"0 0 -9.81\"/>\n"
             "  <worldbody>\n"
             "    <body name=\"sled\" pos=\"0 0 0\">\n"
             "      <joint name=\"sled_rail\" type=\"slide\" axis=\"1 0 0\"/>\n"
             "      <inertial pos=\"0 0 0\" mass=\"%g\" diaginertia=\"1e5 1e5 1e5\"/>\n"
             "      <geom name=\"cushion\" type=\"box\" contype=\"0\" conaffinity=\"0\" "
             "size=\"%.4f 0.25 0.04\" pos=\"%.4f 0 %.4f\" euler=\"0 %.4f 0\"/>\n"
             "      <body name=\"seatback\" pos=\"%.4f 0 %.4f\">\n"
             "        <joint name=\"recliner\" type=\"hinge\" axis=\"0 1 0\" stiffness=\"%.6g\" "
             "damping=\"%.6g\"/>\n"
             "        <inertial pos=\"%.5f 0 %.5f\" mass=\"%.6g\" diaginertia=\"%g %g %g\"/>\n"
             "        <geom name=\"seatback\" type=\"box\" contype=\"0\" conaffinity=\"0\" "
             "size=\"0.04 0.25 %.4f\" pos=\"%.4f 0 %.4f\" euler=\"0 %.4f 0\"/>\n"
             "      </body>\n"
             "    </body>\n"
             "  </worldbody>\n"
             "</mujoco>\n",
             body_path, SLED_MASS_KG, Lc / 2, Lc / 2 * cos(ca) + 0.04 * sin(ca),
             bz + Lc / 2 * sin(ca) - 0.04 * cos(ca), -ca * 180 / M_PI, hx, hz, s->recliner_k_Nm_rad,
             s->recliner_c_Nms_rad, cgx, cgz, s->seatback_mass_kg, I, I, I, Lb / 2,
             -hx - Lb / 2 * sin(b) - 0.04 * cos(b), bz - hz + Lb / 2 * cos(b) - 0.04 * sin(b),
             -b * 180 / M_PI);
}

static mjModel *load_scene(const char *body_xml, const hn_seat *s, char *err, size_t errlen)
{
    char abs[PATH_MAX], xml[PATH_MAX + 4096], mjerr[1000] = "";
    if (!realpath(body_xml, abs)) {
        snprintf(err, errlen, "cannot read the body file %s", body_xml);
        return NULL;
    }
    /* a regular file (a FIFO was opened and waited on; a folder gave
     * TinyXML's read error) */
    hn_status st;
    FILE *fp = hn_open_bounded(abs, HN_TEXT_MAX_BYTES, "a body file (MuJoCo MJCF)", &st);
    if (!fp) {
        snprintf(err, errlen, "the body file %s", hn_last_error());
        return NULL;
    }
    fclose(fp);
    scene_xml(abs, s, xml, sizeof xml);
    mjVFS *vfs = malloc(sizeof *vfs);
    if (!vfs) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    mj_defaultVFS(vfs);
    mjModel *m = NULL;
    int len = (int)strlen(xml), slot = -1;
    if (mj_makeEmptyFileVFS(vfs, "seat_test.xml", len) == 0)
        slot = mj_findFileVFS(vfs, "seat_test.xml");
    if (slot >= 0) {
        memcpy(vfs->filedata[slot], xml, (size_t)len);
        hn_mujoco_warnings_to_stderr();
        if (!(m = mj_loadXML("seat_test.xml", vfs, mjerr, sizeof mjerr)))
            snprintf(err, errlen, "%s (in the seat scene of %s): %s", body_xml, s->path, mjerr);
    } else {
        snprintf(err, errlen, "MuJoCo's virtual file system refused the scene");
    }
    mj_deleteVFS(vfs);
    free(vfs);
    return m;
}

static int need(const mjModel *m, int type, const char *name, const char *what, const char *file,
                char *err, size_t errlen)
{
    int id = mj_name2id(m, type, name);
    if (id < 0)
        snprintf(err, errlen, "%s: the body has no %s named '%s' (docs/model.md §19.1)", file, what,
                 name);
    return id;
}

/* The contact spheres: sites cushion_* and back_*. */
static int find_contacts(hn_seathost *h, const char *file, char *err, size_t errlen)
{
    const mjModel *m = h->m;
    for (int i = 0; i < m->nsite; i++) {
        const char *name = mj_id2name(m, mjOBJ_SITE, i);
        int surface = !name                         ? -1
                    : !strncmp(name, "cushion_", 8) ? 0
                    : !strncmp(name, "back_", 5)    ? 1
                                                    : -1;
        if (surface < 0)
            continue;
        if (h->nc == HN_SEATHOST_MAX_CONTACTS) {
            snprintf(err, errlen, "%s: more than %d contact sites", file, HN_SEATHOST_MAX_CONTACTS);
            return -1;
        }
        h->c[h->nc++] = (contact){.site = i,
                                  .body = m->site_bodyid[i],
                                  .surface = surface,
                                  .radius_m = m->site_size[3 * i]};
        surface ? h->n_back++ : h->n_cushion++;
    }
    if (!h->n_cushion || !h->n_back) {
        snprintf(err, errlen,
                 "%s: no contact sites named cushion_* or back_* (docs/model.md §19.1)", file);
        return -1;
    }
    return 0;
}

static double custom_numeric(const mjModel *m, const char *name, double fallback)
{
    int id = mj_name2id(m, mjOBJ_NUMERIC, name);
    return id < 0 || m->numeric_size[id] < 1 ? fallback : m->numeric_data[m->numeric_adr[id]];
}

static int find_parts(hn_seathost *h, const char *f, char *err, size_t errlen)
{
    const mjModel *m = h->m;
    int root, hip, rec, rail;
    if ((h->pelvis = need(m, mjOBJ_BODY, "pelvis", "body", f, err, errlen)) < 0 ||
        (h->thorax = need(m, mjOBJ_BODY, "thorax", "body", f, err, errlen)) < 0 ||
        (h->legs = need(m, mjOBJ_BODY, "legs", "body", f, err, errlen)) < 0 ||
        (root = need(m, mjOBJ_JOINT, "root", "joint", f, err, errlen)) < 0 ||
        (hip = need(m, mjOBJ_JOINT, "hip", "joint", f, err, errlen)) < 0 ||
        (h->t1_site = need(m, mjOBJ_SITE, "t1", "site", f, err, errlen)) < 0 ||
        (h->hpoint_site = need(m, mjOBJ_SITE, "hpoint", "site", f, err, errlen)) < 0 ||
        (h->belt_site = need(m, mjOBJ_SITE, "belt_lap", "site", f, err, errlen)) < 0)
        return -1;
    h->seatback = mj_name2id(m, mjOBJ_BODY, "seatback");
    h->sled = mj_name2id(m, mjOBJ_BODY, "sled");
    rec = mj_name2id(m, mjOBJ_JOINT, "recliner");
    rail = mj_name2id(m, mjOBJ_JOINT, "sled_rail");
    if (m->jnt_type[root] != mjJNT_FREE || m->site_bodyid[h->t1_site] != h->thorax) {
        snprintf(err, errlen, "%s: 'root' must be the pelvis's free joint, site t1 on the thorax",
                 f);
        return -1;
    }
    h->root_qpos = m->jnt_qposadr[root];
    h->root_dof = m->jnt_dofadr[root];
    h->hip_qpos = m->jnt_qposadr[hip];
    h->recliner_qpos = m->jnt_qposadr[rec];
    h->recliner_dof = m->jnt_dofadr[rec];
    h->rail_qpos = m->jnt_qposadr[rail];
    h->rail_dof = m->jnt_dofadr[rail];
    h->back_tilt_rad = custom_numeric(m, "back_tilt_deg", 0.0) * M_PI / 180.0;
    int text = mj_name2id(m, mjOBJ_TEXT, "neck_model");
    if (text >= 0)
        snprintf(h->neck_model, sizeof h->neck_model, "%s", m->text_data + m->text_adr[text]);
    h->body_mass_kg = m->body_subtreemass[h->pelvis];
    return find_contacts(h, f, err, errlen);
}

hn_seathost *hn_seathost_create(const char *body_xml, const hn_seat *seat, double dt_s, char *err,
                                size_t errlen)
{
    err[0] = '\0';
    if (!(dt_s > 0.0) || dt_s > 0.005) {
        snprintf(err, errlen, "timestep %g s is outside (0, 0.005]", dt_s);
        return NULL;
    }
    hn_seathost *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    h->seat = *seat;
    if (!(h->m = load_scene(body_xml, seat, err, errlen)) ||
        find_parts(h, body_xml, err, errlen) != 0 || !(h->d = mj_makeData(h->m))) {
        if (!err[0])
            snprintf(err, errlen, "out of memory");
        hn_seathost_free(h);
        return NULL;
    }
    h->m->opt.timestep = dt_s;
    h->dt_s = dt_s;
    return h;
}

void hn_seathost_free(hn_seathost *h)
{
    if (!h)
        return;
    if (h->d)
        mj_deleteData(h->d);
    if (h->m)
        mj_deleteModel(h->m);
    free(h);
}

void hn_seathost_set_neck(hn_seathost *h, host_neck_fn neck, void *user)
{
    h->neck = neck;
    h->neck_user = user;
}

void hn_seathost_set_sled(hn_seathost *h, hn_sled_motion_fn motion, void *user)
{
    h->sled_fn = motion;
    h->sled_user = user;
}

void hn_seathost_set_gravity(hn_seathost *h, double gx, double gz)
{
    h->m->opt.gravity[0] = gx;
    h->m->opt.gravity[1] = 0.0;
    h->m->opt.gravity[2] = gz;
}

double hn_seathost_body_mass(const hn_seathost *h) { return h->body_mass_kg; }
const char *hn_seathost_neck_model(const hn_seathost *h) { return h->neck_model; }
const mjModel *hn_seathost_model(const hn_seathost *h) { return h->m; }
mjData *hn_seathost_data(hn_seathost *h) { return h->d; }

/* ---- geometry of the surfaces ---------------------------------------------- */

/* A surface at the current state: a point B on it (the bight), its tangent
 * t (along the surface, away from B) and outward normal n, world x-z. */
typedef struct surface {
    double B[2], t[2], n[2];
} surface;

static void surfaces(const hn_seathost *h, surface *cushion, surface *back)
{
    const mjData *d = h->d;
    const hn_seat *s = &h->seat;
    double sx = d->qpos[h->rail_qpos], a = s->cushion_angle_rad;
    *cushion = (surface){{sx, s->bight_height_m}, {cos(a), sin(a)}, {-sin(a), cos(a)}};
    /* the seatback's: the design line turned with the recliner about its axis */
    double b = s->recline_rad - d->qpos[h->recliner_qpos]; /* rearward positive */
    const double *o = d->xpos + 3 * h->seatback;           /* the recliner axis */
    double q = d->qpos[h->recliner_qpos], rx = -s->recliner_x_m, rz = -s->recliner_z_m;
    /* B relative to the axis, turned by q about +y: (x, z) -> (x cos q + z sin q, -x sin q + z cos q) */
    back->B[0] = o[0] + rx * cos(q) + rz * sin(q);
    back->B[1] = o[2] - rx * sin(q) + rz * cos(q);
    back->t[0] = -sin(b), back->t[1] = cos(b);
    back->n[0] = cos(b), back->n[1] = sin(b);
}

void hn_seathost_seatback(const hn_seathost *h, double pose[3], double vel[3])
{
    const mjData *d = h->d;
    const double *o = d->xpos + 3 * h->seatback;
    pose[0] = o[0];
    pose[1] = o[2];
    pose[2] = d->qpos[h->recliner_qpos];
    vel[0] = d->qvel[h->rail_dof];
    vel[1] = 0.0;
    vel[2] = d->qvel[h->recliner_dof];
}

/* ---- the loads -------------------------------------------------------------- */

/* The planar velocity of a point p (world) of body `body`. */
static void point_velocity(const hn_seathost *h, int body, const double p[2], double v[2])
{
    double v6[6];
    mj_objectVelocity(h->m, h->d, mjOBJ_XBODY, body, v6, 0);
    const double *o = h->d->xpos + 3 * body;
    double rx = p[0] - o[0], rz = p[1] - o[2], w = v6[1];
    v[0] = v6[3] + w * rz; /* ω × r with ω = (0, w, 0) */
    v[1] = v6[5] - w * rx;
}

static void apply_force(hn_seathost *h, int body, const double f[2], const double p[2])
{
    const mjtNum force[3] = {f[0], 0.0, f[1]}, torque[3] = {0.0, 0.0, 0.0};
    const mjtNum point[3] = {p[0], 0.0, p[1]};
    mj_applyFT(h->m, h->d, force, torque, point, body, h->d->qfrc_applied);
}

/* One contact sphere against its surface: the force on the body (added to
 * sum), the reaction onto the seatback. Returns 1 in contact. */
static int contact_load(hn_seathost *h, contact *c, const surface *S, double sum[2], double *speed)
{
    const mjData *d = h->d;
    const hn_seat_foam *foam = c->surface ? &h->seat.back : &h->seat.cushion;
    double share = 1.0 / (c->surface ? h->n_back : h->n_cushion);
    const double *x = d->site_xpos + 3 * c->site;
    double rel[2] = {x[0] - S->B[0], x[2] - S->B[1]};
    double dist = rel[0] * S->n[0] + rel[1] * S->n[1], s = rel[0] * S->t[0] + rel[1] * S->t[1];
    double p[2] = {x[0] - dist * S->n[0], x[2] - dist * S->n[1]}; /* on the surface */
    double vb[2], vs[2] = {d->qvel[h->rail_dof], 0.0};
    point_velocity(h, c->body, p, vb);
    if (c->surface)
        point_velocity(h, h->seatback, p, vs);
    double vr[2] = {vb[0] - vs[0], vb[1] - vs[1]};
    double sp = hypot(vr[0], vr[1]);
    if (sp > *speed)
        *speed = sp;
    double delta = c->radius_m - dist;
    if (!(delta > 0.0) || s < -SURFACE_OVERLAP_M || s > foam->length_m) {
        c->stretch_m = 0.0;
        return 0;
    }
    double rate = -(vr[0] * S->n[0] + vr[1] * S->n[1]), vt = vr[0] * S->t[0] + vr[1] * S->t[1];
    double fn = hn_seat_foam_force(foam, share, delta, rate);
    double ft = hn_seat_foam_friction(foam, share, fn, vt, h->dt_s, &c->stretch_m);
    double f[2] = {fn * S->n[0] + ft * S->t[0], fn * S->n[1] + ft * S->t[1]};
    apply_force(h, c->body, f, p);
    if (c->surface) {
        double r[2] = {-f[0], -f[1]};
        apply_force(h, h->seatback, r, p);
    }
    sum[0] += f[0];
    sum[1] += f[1];
    return fn > 0.0;
}

static void belt_anchor(const hn_seathost *h, double A[2])
{
    A[0] = h->d->qpos[h->rail_qpos] + h->seat.belt_anchor_x_m;
    A[1] = h->seat.bight_height_m + h->seat.belt_anchor_z_m;
}

static double belt_length(const hn_seathost *h)
{
    double A[2];
    belt_anchor(h, A);
    const double *p = h->d->site_xpos + 3 * h->belt_site;
    return hypot(p[0] - A[0], p[2] - A[1]);
}

static void belt_load(hn_seathost *h, hn_seathost_sample *s)
{
    double A[2], L = belt_length(h);
    belt_anchor(h, A);
    const double *x = h->d->site_xpos + 3 * h->belt_site;
    double T = hn_seat_belt_tension(&h->seat, L, h->belt_L0_m), p[2] = {x[0], x[2]};
    s->belt_tension_N = T;
    if (!(T > 0.0) || !(L > 0.0))
        return;
    s->belt_force[0] = T * (A[0] - p[0]) / L;
    s->belt_force[1] = T * (A[1] - p[1]) / L;
    apply_force(h, h->pelvis, s->belt_force, p);
}

static void all_loads(hn_seathost *h, hn_seathost_sample *s)
{
    surface S[2];
    surfaces(h, &S[0], &S[1]);
    for (int i = 0; i < h->nc; i++) {
        contact *c = &h->c[i];
        int on = contact_load(h, c, &S[c->surface], c->surface ? s->back_force : s->cushion_force,
                              &s->max_body_speed_mps);
        if (c->surface)
            s->n_back_contacts += on;
        else
            s->n_cushion_contacts += on;
    }
    belt_load(h, s);
    const double *o = h->d->xpos + 3 * h->seatback, *L = h->seatback_load;
    const mjtNum force[3] = {L[0], 0.0, L[1]}, torque[3] = {0.0, L[2], 0.0};
    mj_applyFT(h->m, h->d, force, torque, o, h->seatback, h->d->qfrc_applied);
}

void hn_seathost_set_seatback_load(hn_seathost *h, const double load[3])
{
    for (int i = 0; i < 3; i++)
        h->seatback_load[i] = load[i];
}

/* ---- running ---------------------------------------------------------------- */

static double site_pitch(const mjData *d, int site)
{
    const double *R = d->site_xmat + 9 * site;
    return atan2(-R[6], R[0]);
}

static double body_pitch(const mjData *d, int body)
{
    const double *R = d->xmat + 9 * body;
    return atan2(-R[6], R[0]);
}

static void sled_state(const hn_seathost *h, double t, double *a, double *v, double *x)
{
    *a = *v = *x = 0.0;
    if (h->sled_fn)
        h->sled_fn(t, a, v, x, h->sled_user);
}

/* The body's state in the sample: H-point, pitches, the recliner, rates. */
static void describe(const hn_seathost *h, hn_seathost_sample *s)
{
    const mjModel *m = h->m;
    const mjData *d = h->d;
    const double *hp = d->site_xpos + 3 * h->hpoint_site;
    s->hpoint_seat[0] = hp[0] - s->sled_x_m;
    s->hpoint_seat[1] = hp[2] - h->seat.bight_height_m;
    s->pelvis_pitch_rad = body_pitch(d, h->pelvis);
    s->thorax_pitch_rad = body_pitch(d, h->thorax);
    s->seatback_deflection_rad = -d->qpos[h->recliner_qpos];
    double w = fabs(d->qvel[h->recliner_dof]);
    for (int j = 0; j < m->njnt; j++)
        if (m->jnt_type[j] == mjJNT_HINGE && fabs(d->qvel[m->jnt_dofadr[j]]) > w)
            w = fabs(d->qvel[m->jnt_dofadr[j]]);
    w = fmax(w, fabs(d->qvel[h->root_dof + 4])); /* the pelvis's pitch rate */
    s->max_joint_rate_radps = w;
}

/* The exchange at the host's time, up to the neck: the sled's state, the
 * seat's and belt's loads, T1's state under them (and the neck's last
 * load); into *s. */
static void exchange_to_neck(hn_seathost *h, hn_seathost_sample *s)
{
    const mjModel *m = h->m;
    mjData *d = h->d;
    double t = h->t0_s + (double)h->step * h->dt_s;
    *s = (hn_seathost_sample){.t_s = t};
    d->time = t;
    sled_state(h, t, &s->sled_a_mps2, &s->sled_v_mps, &s->sled_x_m);
    d->qpos[h->rail_qpos] = s->sled_x_m;
    d->qvel[h->rail_dof] = s->sled_v_mps;
    mj_forward(m, d);
    mju_zero(d->qfrc_applied, m->nv);
    d->qfrc_applied[h->rail_dof] = m->body_subtreemass[h->sled] * s->sled_a_mps2;
    all_loads(h, s);
    mj_forward(m, d); /* T1's acceleration under these loads (and the neck's last) */
    mj_rnePostConstraint(m, d);
    const double *t1p = m->site_pos + 3 * h->t1_site;
    hn_mjhost_planar_state(m, d, h->thorax, t1p, s->t1_pose, s->t1_vel, s->t1_acc);
    double pitch = site_pitch(d, h->t1_site);
    if (h->t1_pitch_set) /* the turn nearest the last: a body turning over is not a jump */
        pitch += 2.0 * M_PI * round((h->t1_pitch_rad - pitch) / (2.0 * M_PI));
    h->t1_pitch_rad = pitch;
    h->t1_pitch_set = 1;
    s->t1_pose[2] = pitch;
    s->gravity[0] = m->opt.gravity[0];
    s->gravity[1] = m->opt.gravity[2];
}

/* The rest of the exchange: the neck's load on T1, held over the next step. */
static void exchange_from_neck(hn_seathost *h, hn_seathost_sample *s, hn_seathost_sample *out)
{
    if (h->neck)
        h->neck(s->t_s, s->t1_pose, s->t1_vel, s->t1_acc, s->gravity, s->neck_load, h->neck_user);
    hn_mjhost_apply_planar_load(h->m, h->d, h->thorax, h->m->site_pos + 3 * h->t1_site,
                                s->neck_load);
    describe(h, s);
    if (out)
        *out = *s;
}

static void exchange(hn_seathost *h, hn_seathost_sample *out)
{
    hn_seathost_sample s;
    exchange_to_neck(h, &s);
    exchange_from_neck(h, &s, out);
}

/* The smallest gap between the spheres of one surface's group and it. */
static double min_gap(const hn_seathost *h, int which, const surface *S)
{
    double g = INFINITY;
    for (int i = 0; i < h->nc; i++) {
        if (h->c[i].surface != which)
            continue;
        const double *x = h->d->site_xpos + 3 * h->c[i].site;
        double dist = (x[0] - S->B[0]) * S->n[0] + (x[2] - S->B[1]) * S->n[1];
        g = fmin(g, dist - h->c[i].radius_m);
    }
    return g;
}

/* Recline the body onto the seatback and rest it on the cushion. */
static void place(hn_seathost *h, double lift_m)
{
    mjModel *m = h->m;
    mjData *d = h->d;
    /* the trunk line (hip joint centre to C7) reclines more than the back surface:
     * the buttocks reach further behind the hip than the back behind C7 */
    double trunk = h->seat.recline_rad + h->back_tilt_rad;
    mjtNum *q = d->qpos + h->root_qpos;
    q[3] = cos(-trunk / 2.0), q[4] = 0.0, q[5] = sin(-trunk / 2.0), q[6] = 0.0;
    d->qpos[h->hip_qpos] = trunk - h->seat.cushion_angle_rad; /* thighs on the cushion */
    for (int i = 0; i < m->nq; i++)
        m->qpos_spring[i] = d->qpos[i]; /* the joints' springs hold the seated pose */
    surface S[2];
    for (int pass = 0; pass < 2; pass++) { /* linear: the second pass only checks */
        mj_kinematics(m, d);
        surfaces(h, &S[0], &S[1]);
        double gc = min_gap(h, 0, &S[0]), gb = min_gap(h, 1, &S[1]);
        double det = S[0].n[0] * S[1].n[1] - S[0].n[1] * S[1].n[0];
        q[0] += (-gc * S[1].n[1] + gb * S[0].n[1]) / det;
        q[2] += (-gb * S[0].n[0] + gc * S[1].n[0]) / det;
    }
    q[2] += lift_m;
    mj_kinematics(m, d);
    h->belt_L0_m = belt_length(h);
}

int hn_seathost_start(hn_seathost *h, double t0_s, double lift_m, hn_seathost_sample *out)
{
    mj_resetData(h->m, h->d);
    h->t0_s = t0_s;
    h->step = 0;
    double a, v, x;
    sled_state(h, t0_s, &a, &v, &x);
    h->d->qpos[h->rail_qpos] = x;
    place(h, lift_m);
    for (int i = 0; i < h->nc; i++)
        h->c[i].stretch_m = 0.0;
    h->badqacc_seen = h->d->warning[mjWARN_BADQACC].number;
    exchange(h, out);
    return 0;
}

void hn_seathost_buckle(hn_seathost *h) { h->belt_L0_m = belt_length(h); }

void hn_seathost_set_timestep(hn_seathost *h, double dt_s)
{
    if (dt_s == h->dt_s)
        return;
    /* the time now, snapped to 0 when a settling ends there to rounding */
    double t = h->t0_s + (double)h->step * h->dt_s;
    h->t0_s = fabs(t) < 1e-9 * h->dt_s ? 0.0 : t;
    h->step = 0;
    h->dt_s = dt_s;
    h->m->opt.timestep = dt_s;
}

int hn_seathost_step_to_neck(hn_seathost *h, hn_seathost_sample *s, char *err, size_t errlen)
{
    mj_step(h->m, h->d);
    h->step++;
    int bad = h->d->warning[mjWARN_BADQACC].number != h->badqacc_seen;
    for (int i = 0; i < h->m->nq && !bad; i++)
        bad = !isfinite(h->d->qpos[i]);
    if (bad) {
        snprintf(err, errlen, "MuJoCo became unstable at t = %.4f s (try a smaller timestep)",
                 h->t0_s + (double)h->step * h->dt_s);
        return -1;
    }
    exchange_to_neck(h, s);
    return 0;
}

void hn_seathost_step_from_neck(hn_seathost *h, hn_seathost_sample *s, hn_seathost_sample *out)
{
    exchange_from_neck(h, s, out);
}

int hn_seathost_step(hn_seathost *h, hn_seathost_sample *out, char *err, size_t errlen)
{
    hn_seathost_sample s;
    if (hn_seathost_step_to_neck(h, &s, err, errlen) != 0)
        return -1;
    exchange_from_neck(h, &s, out);
    return 0;
}

hn_seathost *hn_seathost_copy(const hn_seathost *h, char *err, size_t errlen)
{
    hn_seathost *c = malloc(sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    *c = *h;
    c->neck = NULL;
    c->neck_user = NULL;
    c->sled_fn = NULL;
    c->sled_user = NULL;
    c->d = NULL;
    if (!(c->m = mj_copyModel(NULL, h->m)) || !(c->d = mj_copyData(NULL, c->m, h->d))) {
        snprintf(err, errlen, "out of memory");
        hn_seathost_free(c);
        return NULL;
    }
    return c;
}
