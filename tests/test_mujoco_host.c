/* test_mujoco_host.c - the MuJoCo host (plugin/hosts/mujoco): the r × F
 * transfer, the planar state of a MuJoCo body against known motions, the load
 * path into xfrc_applied, the sled pulse, and the humanoid on the sled. */
#include "testutil.h"
#include "model/injury.h"
#include "mujoco_host.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEG (M_PI / 180.0)
#define G 9.81

static int have_humanoid(void)
{
    if (access(HN_MJHOST_HUMANOID_XML, R_OK) == 0)
        return 1;
    print_message("skipped: %s missing (Debian package libmujoco-samples)\n",
                  HN_MJHOST_HUMANOID_XML);
    return 0;
}

/* A model from an MJCF string, through MuJoCo's virtual file system. */
static mjModel *model_from_string(const char *xml)
{
    mjVFS *vfs = malloc(sizeof *vfs);
    assert_non_null(vfs);
    mj_defaultVFS(vfs);
    assert_int_equal(mj_makeEmptyFileVFS(vfs, "t.xml", (int)strlen(xml)), 0);
    memcpy(vfs->filedata[mj_findFileVFS(vfs, "t.xml")], xml, strlen(xml));
    char err[1000] = "";
    mjModel *m = mj_loadXML("t.xml", vfs, err, sizeof err);
    if (!m)
        print_message("%s\n", err);
    assert_non_null(m);
    mj_deleteVFS(vfs);
    free(vfs);
    return m;
}

/* ---- r × F ------------------------------------------------------------- */

static void test_moment_transfer_by_hand(void **state)
{
    (void)state;
    /* Planar: F = (10, 0, -20) N at p = (0.3, 0, 0.2) with a couple of
     * 1.5 N·m about y, moved to q = (0.1, 0, -0.1): r = p - q = (0.2, 0, 0.3),
     * (r × F)_y = r_z F_x - r_x F_z = 0.3·10 - 0.2·(-20) = 7, so 8.5 N·m. */
    double f[3] = {10, 0, -20}, mp[3] = {0, 1.5, 0}, p[3] = {0.3, 0, 0.2}, q[3] = {0.1, 0, -0.1};
    double mq[3];
    hn_mjhost_moment_transfer(f, mp, p, q, mq);
    assert_near(mq[0], 0.0, 1e-15);
    assert_near(mq[1], 8.5, 1e-14);
    assert_near(mq[2], 0.0, 1e-15);

    /* 3-D: r = (4, 5, 6), F = (1, 2, 3): r × F = (5·3 - 6·2, 6·1 - 4·3, 4·2 - 5·1)
     * = (3, -6, 3); plus the couple (1, 1, 1). */
    double f3[3] = {1, 2, 3}, m3[3] = {1, 1, 1}, p3[3] = {5, 5, 5}, q3[3] = {1, 0, -1};
    hn_mjhost_moment_transfer(f3, m3, p3, q3, mq);
    assert_near(mq[0], 4.0, 1e-14);
    assert_near(mq[1], -5.0, 1e-14);
    assert_near(mq[2], 4.0, 1e-14);

    /* moving to the point of application itself changes nothing */
    hn_mjhost_moment_transfer(f3, m3, p3, p3, mq);
    assert_near(mq[0], 1.0, 0.0);
    assert_near(mq[1], 1.0, 0.0);
    assert_near(mq[2], 1.0, 0.0);
}

/* A point fixed in a planar body: its acceleration from the frame's motion
 * (hn_mjhost_point_acc, the seat test's T1 accelerometer origin) against
 * the second central difference of the point's own position, placed by
 * hand as origin + R(θ) r, in a motion with every term nonzero; and an
 * accelerometer's reading along the body's x axis (cos θ, -sin θ). */
static void place(double t, const double r[2], double p[2], double pose[3], double vel[3],
                  double acc[3])
{
    pose[0] = 0.1 * t * t + 0.02 * t * t * t, vel[0] = 0.2 * t + 0.06 * t * t,
    acc[0] = 0.2 + 0.12 * t;
    pose[1] = -0.3 * t * t, vel[1] = -0.6 * t, acc[1] = -0.6;
    pose[2] = 0.2 + 3 * t + 40 * t * t, vel[2] = 3 + 80 * t, acc[2] = 80;
    double c = cos(pose[2]), s = sin(pose[2]);
    p[0] = pose[0] + r[0] * c + r[1] * s;
    p[1] = pose[1] - r[0] * s + r[1] * c;
}

static void test_point_acceleration_and_body_x(void **state)
{
    (void)state;
    const double r[2] = {-0.06, 0.01}, t = 0.05, h = 1e-4;
    double pose[3], vel[3], acc[3], pm[2], p0[2], pp[2], a[2];
    place(t - h, r, pm, pose, vel, acc);
    place(t + h, r, pp, pose, vel, acc);
    place(t, r, p0, pose, vel, acc);
    hn_mjhost_point_acc(pose, vel, acc, r, a);
    for (int k = 0; k < 2; k++) {
        double fd = (pp[k] - 2 * p0[k] + pm[k]) / (h * h);
        print_message("  point acc %c: %.6f, by differences %.6f\n", "xz"[k], a[k], fd);
        assert_near(a[k], fd, 1e-4 * fmax(1.0, fabs(fd)));
    }
    /* the origin itself: the frame's acceleration */
    const double zero[2] = {0, 0};
    hn_mjhost_point_acc(pose, vel, acc, zero, a);
    assert_near(a[0], acc[0], 0.0);
    assert_near(a[1], acc[1], 0.0);
    /* along x: upright, x itself; pitched 90° forward (x pointing down), -z */
    const double ax[2] = {1, 0}, down[2] = {0, -1}, v[2] = {3, 4};
    assert_near(hn_mjhost_along_x(ax, 0.0), 1.0, 0.0);
    assert_near(hn_mjhost_along_x(down, M_PI / 2), 1.0, 1e-15);
    assert_near(hn_mjhost_along_x(ax, M_PI / 2), 0.0, 1e-15);
    assert_near(hn_mjhost_along_x(v, 0.3), 3 * cos(0.3) - 4 * sin(0.3), 1e-15);
}

/* ---- planar state of a body in a known motion --------------------------- */

/* A free body whose centre of mass is off its frame's origin, (0.1, 0, 0.05)
 * in the body frame, with principal axes along the body's. */
static const char free_body_xml[] =
    "<mujoco><option gravity='0 0 -9.81'/><worldbody>"
    "<body name='b' pos='0 0 1'><freejoint name='j'/>"
    "<inertial pos='0.1 0 0.05' mass='2' diaginertia='0.1 0.2 0.3'/></body>"
    "</worldbody></mujoco>";
#define MASS 2.0
#define IYY 0.2
static const double com_b[3] = {0.1, 0, 0.05};

/* body frame (x, z) -> world offset for pitch θ: (x cos θ + z sin θ, -x sin θ + z cos θ) */
static void rot(double th, double x, double z, double *rx, double *rz)
{
    *rx = x * cos(th) + z * sin(th);
    *rz = -x * sin(th) + z * cos(th);
}

static void test_planar_state_of_a_spinning_free_body(void **state)
{
    (void)state;
    mjModel *m = model_from_string(free_body_xml);
    mjData *d = mj_makeData(m);
    int b = mj_name2id(m, mjOBJ_BODY, "b");
    /* pitched 0.3 rad (flexion), origin at (0.4, 2.0), moving at (1.5, -0.7)
     * m/s and spinning at 2 rad/s about +y (a principal axis through the CoM,
     * so ω stays constant and α = 0); gravity acts on the CoM. */
    const double th = 0.3, w = 2.0, x0 = 0.4, z0 = 2.0, vx = 1.5, vz = -0.7;
    d->qpos[0] = x0;
    d->qpos[1] = 0;
    d->qpos[2] = z0;
    d->qpos[3] = cos(th / 2);
    d->qpos[4] = 0;
    d->qpos[5] = sin(th / 2);
    d->qpos[6] = 0;
    d->qvel[0] = vx; /* free joint: linear velocity of the frame origin, world */
    d->qvel[1] = 0;
    d->qvel[2] = vz;
    d->qvel[3] = 0; /* angular velocity, body frame (= world for a pure pitch) */
    d->qvel[4] = w;
    d->qvel[5] = 0;
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);

    const double point[3] = {-0.05, 0, 0.2};
    double pose[3], vel[3], acc[3];
    hn_mjhost_planar_state(m, d, b, point, pose, vel, acc);

    double rx, rz, cx, cz;
    rot(th, point[0], point[2], &rx, &rz);
    rot(th, com_b[0], com_b[2], &cx, &cz);
    assert_near(pose[0], x0 + rx, 1e-12);
    assert_near(pose[1], z0 + rz, 1e-12);
    assert_near(pose[2], th, 1e-12);
    /* flexion turns the body's x axis toward -z */
    assert_true(d->xmat[9 * b + 6] < 0);
    /* v = v_o + ω × r, ω × r = (w r_z, 0, -w r_x) */
    assert_near(vel[0], vx + w * rz, 1e-12);
    assert_near(vel[1], vz - w * rx, 1e-12);
    assert_near(vel[2], w, 1e-12);
    /* a = g + centripetal toward the CoM: -w² (r - c); α = 0 */
    assert_near(acc[0], 0.0 - w * w * (rx - cx), 1e-9);
    assert_near(acc[1], -G - w * w * (rz - cz), 1e-9);
    assert_near(acc[2], 0.0, 1e-9);

    /* at the CoM itself: free fall exactly */
    hn_mjhost_planar_state(m, d, b, com_b, pose, vel, acc);
    assert_near(acc[0], 0.0, 1e-9);
    assert_near(acc[1], -G, 1e-9);

    /* a negative pitch (extension) reads negative */
    d->qpos[3] = cos(-0.5 / 2);
    d->qpos[5] = sin(-0.5 / 2);
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);
    hn_mjhost_planar_state(m, d, b, point, pose, vel, acc);
    assert_near(pose[2], -0.5, 1e-12);
    mj_deleteData(d);
    mj_deleteModel(m);
}

static void test_pose_and_velocity_follow_stepped_motion(void **state)
{
    (void)state;
    /* The same body without gravity, stepped by MuJoCo: a torque-free spin
     * about a principal axis with constant linear velocity of the CoM, so the
     * CoM moves in a straight line and the pitch grows linearly. */
    mjModel *m = model_from_string(free_body_xml);
    m->opt.gravity[2] = 0;
    m->opt.timestep = 1e-4;
    m->opt.integrator = mjINT_RK4; /* the free rotation exactly enough */
    mjData *d = mj_makeData(m);
    int b = mj_name2id(m, mjOBJ_BODY, "b");
    const double w = 3.0, vcx = 0.8, vcz = 0.25;
    /* origin velocity so that the CoM moves at (vcx, vcz): v_o = v_c - ω × c */
    double cx, cz;
    rot(0, com_b[0], com_b[2], &cx, &cz);
    d->qvel[0] = vcx - w * cz;
    d->qvel[2] = vcz + w * cx;
    d->qvel[4] = w;
    mj_forward(m, d);
    double pose[3], vel[3], acc[3], c0[3];
    mj_rnePostConstraint(m, d);
    hn_mjhost_planar_state(m, d, b, com_b, c0, vel, acc);
    for (int k = 0; k < 5000; k++)
        mj_step(m, d);
    const double t = 0.5;
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);
    hn_mjhost_planar_state(m, d, b, com_b, pose, vel, acc);
    assert_near(pose[0], c0[0] + vcx * t, 1e-6);
    assert_near(pose[1], c0[1] + vcz * t, 1e-6);
    assert_near(pose[2], w * t, 1e-6);
    assert_near(vel[0], vcx, 1e-6);
    assert_near(vel[1], vcz, 1e-6);
    assert_near(vel[2], w, 1e-9);
    assert_near(acc[0], 0.0, 1e-6);
    assert_near(acc[1], 0.0, 1e-6);
    mj_deleteData(d);
    mj_deleteModel(m);
}

static void test_applied_load_accelerates_the_body_by_hand(void **state)
{
    (void)state;
    /* A load (fx, fz, my) at a point off the CoM, through xfrc_applied, on the
     * body at rest and pitched: a_com = F/m + g, α = (my + (r × F)_y)/I_yy
     * with r from the CoM to the point: MuJoCo applies xfrc at the CoM, so
     * this checks the transfer and where MuJoCo applies it. */
    mjModel *m = model_from_string(free_body_xml);
    mjData *d = mj_makeData(m);
    int b = mj_name2id(m, mjOBJ_BODY, "b");
    const double th = -0.4;
    d->qpos[3] = cos(th / 2);
    d->qpos[5] = sin(th / 2);
    mj_forward(m, d);
    const double point[3] = {0.3, 0, -0.1}, load[3] = {12.0, -30.0, 0.7};
    hn_mjhost_apply_planar_load(m, d, b, point, load);
    mj_forward(m, d);
    mj_rnePostConstraint(m, d);
    double pose[3], vel[3], acc[3];
    hn_mjhost_planar_state(m, d, b, com_b, pose, vel, acc);
    double px, pz, cx, cz;
    rot(th, point[0], point[2], &px, &pz);
    rot(th, com_b[0], com_b[2], &cx, &cz);
    double rx = px - cx, rz = pz - cz;
    double my_com = load[2] + rz * load[0] - rx * load[1];
    assert_near(acc[0], load[0] / MASS, 1e-9);
    assert_near(acc[1], load[1] / MASS - G, 1e-9);
    assert_near(acc[2], my_com / IYY, 1e-9);
    /* the row written: force, then the moment about the CoM */
    assert_near(d->xfrc_applied[6 * b + 0], load[0], 0.0);
    assert_near(d->xfrc_applied[6 * b + 2], load[1], 0.0);
    assert_near(d->xfrc_applied[6 * b + 4], my_com, 1e-12);
    mj_deleteData(d);
    mj_deleteModel(m);
}

/* ---- the sled pulse ------------------------------------------------------ */

static void test_sled_pulse_delta_v_is_10_kmh(void **state)
{
    (void)state;
    const double A = 37.0, T = 0.150;
    double a, v, x;
    hn_mjhost_sled_pulse(A, T, T, &a, &v, &x);
    /* Δv = A T / 2 = 2.775 m/s = 9.99 km/h (docs/model.md §7: Δv 10 km/h, peak 37 m/s²) */
    assert_near(v, 2.775, 1e-12);
    assert_near(v * 3.6, 10.0, 0.02);
    /* peak at T/2 */
    hn_mjhost_sled_pulse(A, T, T / 2, &a, NULL, NULL);
    assert_near(a, A, 1e-12);
    /* the closed forms against the trapezoid rule at 10 µs (independent) */
    double vi = 0, xi = 0, aprev = 0, vprev = 0;
    const double h = 1e-5;
    for (int k = 1; k <= 25000; k++) {
        double t = k * h, ak;
        hn_mjhost_sled_pulse(A, T, t, &ak, NULL, NULL);
        vi += 0.5 * h * (ak + aprev);
        xi += 0.5 * h * (vi + vprev);
        aprev = ak;
        vprev = vi;
        if (k % 2500 == 0) {
            hn_mjhost_sled_pulse(A, T, t, NULL, &v, &x);
            assert_near(v, vi, 1e-7);
            assert_near(x, xi, 1e-7);
        }
    }
    /* after the pulse: coasting at Δv */
    hn_mjhost_sled_pulse(A, T, 0.25, &a, &v, &x);
    assert_near(a, 0.0, 0.0);
    assert_near(v, 2.775, 1e-12);
    assert_near(x, A * T * T / 4 + 2.775 * 0.1, 1e-12);
    /* before the onset, and a zero pulse: rest */
    hn_mjhost_sled_pulse(A, T, -0.1, &a, &v, &x);
    assert_true(a == 0 && v == 0 && x == 0);
    hn_mjhost_sled_pulse(0, T, 0.1, &a, &v, &x);
    assert_true(a == 0 && v == 0 && x == 0);
}

/* ---- the stand-in neck --------------------------------------------------- */

static void test_standin_load_by_hand(void **state)
{
    (void)state;
    const double g[2] = {0, -G}, zero[3] = {0, 0, 0};
    double pose[3] = {0.1, 1.0, 0.0}, load[3];
    const double W = (3.47 + 0.663) * G; /* 40.545 N */
    /* upright T1: the weight straight down at (+9, +137) mm: flexion moment
     * 0.009 m · 40.545 N = 0.365 N·m (docs/model.md §14 static check: m g down) */
    hn_mjhost_standin_neck(0, pose, zero, zero, g, load, NULL);
    assert_near(load[0], 0.0, 0.0);
    assert_near(load[1], -W, 1e-12);
    assert_near(load[2], 0.009 * W, 1e-12);
    /* T1 reclined 20°: the point is at x = 0.009 cos20° - 0.137 sin20° =
     * -0.03840 m, behind T1: an extension moment of -0.03840 · 40.545 N */
    pose[2] = -20 * DEG;
    hn_mjhost_standin_neck(0, pose, zero, zero, g, load, NULL);
    double rx = 0.009 * cos(20 * DEG) - 0.137 * sin(20 * DEG);
    assert_near(rx, -0.03840, 1e-5);
    assert_near(load[1], -W, 1e-12);
    assert_near(load[2], rx * W, 1e-12);
}

/* ---- the humanoid on the sled -------------------------------------------- */

static hn_mjhost *make_host(double dt_s)
{
    char err[1200];
    hn_mjhost *h = hn_mjhost_create(HN_MJHOST_SLED_XML, dt_s, err, sizeof err);
    if (!h)
        print_message("%s\n", err);
    assert_non_null(h);
    return h;
}

static void test_host_removes_the_head_and_seats_the_humanoid(void **state)
{
    (void)state;
    if (!have_humanoid())
        skip();
    hn_mjhost *h = make_host(2e-4);
    const mjModel *m = hn_mjhost_model(h);
    int head = mj_name2id(m, mjOBJ_BODY, "head"), geom = mj_name2id(m, mjOBJ_GEOM, "head");
    assert_near(m->body_mass[head], 0.0, 0.0);
    assert_int_equal(m->geom_contype[geom] | m->geom_conaffinity[geom], 0);
    /* the humanoid's head sphere, r = 0.09 m at density 1000: 3.054 kg */
    assert_near(hn_mjhost_removed_head_mass(h), 1000 * 4.0 / 3 * M_PI * pow(0.09, 3), 1e-3);
    assert_int_equal(hn_mjhost_t1_body(h), mj_name2id(m, mjOBJ_BODY, "torso"));
    hn_mjhost_sample s;
    hn_mjhost_start(h, 0, &s);
    /* the seated pose: the torso reclined 20°, T1 at its centre in the torso,
     * T1's frame turned forward by the recline: upright */
    assert_near(s.t1_pose[2], -20 * DEG + HN_MJHOST_T1_PITCH_OFFSET_RAD, 1e-12);
    assert_near(s.t1_pose[2], 0.0, 1e-12);
    double rx, rz;
    rot(-20 * DEG, HN_MJHOST_T1_CENTRE[0], HN_MJHOST_T1_CENTRE[2], &rx, &rz);
    assert_near(s.t1_pose[0], rx, 1e-12);
    assert_near(s.t1_pose[1], 1.0 + rz, 1e-12);
    assert_near(s.gravity[0], 0.0, 0.0);
    assert_near(s.gravity[1], -G, 1e-12);
    hn_mjhost_free(h);
}

/* Run from -settle to t_end; returns the last sample; peak T1 x acceleration
 * and the sled's velocity (from its body, via the planar state) at t_check. */
static hn_mjhost_sample run(hn_mjhost *h, double dt, double settle, double t_end,
                            hn_mjhost_sample *at0, double *peak_ax, double *sled_v_at,
                            double t_check)
{
    char err[1200];
    hn_mjhost_sample s;
    long n_settle = lround(settle / dt), n = lround((settle + t_end) / dt);
    hn_mjhost_start(h, -n_settle * dt, &s);
    *peak_ax = -INFINITY;
    for (long k = 1; k <= n; k++) {
        int rc = hn_mjhost_step(h, &s, err, sizeof err);
        if (rc)
            print_message("%s\n", err);
        assert_int_equal(rc, 0);
        if (k == n_settle)
            *at0 = s;
        if (k >= n_settle && s.t1_acc[0] > *peak_ax)
            *peak_ax = s.t1_acc[0];
        if (sled_v_at && fabs(s.t_s - t_check) < dt / 2) {
            double pose[3], vel[3], acc[3];
            const double origin[3] = {0, 0, 0};
            hn_mjhost_planar_state(hn_mjhost_model(h), hn_mjhost_data(h), hn_mjhost_sled_body(h),
                                   origin, pose, vel, acc);
            *sled_v_at = vel[0];
        }
    }
    return s;
}

static void test_pulse_carries_the_humanoid_to_10_kmh(void **state)
{
    (void)state;
    if (!have_humanoid())
        skip();
    const double dt = 2e-4;
    hn_mjhost *h = make_host(dt);
    hn_mjhost_set_neck(h, hn_mjhost_standin_neck, NULL);
    hn_mjhost_sample s0, s;
    double peak_ax, sled_v = 0;
    s = run(h, dt, 0.3, 0.30, &s0, &peak_ax, &sled_v, 0.2);
    /* the sled, as MuJoCo moves it, reaches Δv = 2.775 m/s (9.99 km/h) */
    assert_near(sled_v, 2.775, 1e-9);
    assert_near(s.sled_v_mps, 2.775, 2.775 * 1e-3); /* integrated over the last step */
    print_message("  T1 at 300 ms: vx %.4f m/s, peak ax %.2f m/s², pitch change %.3f deg\n",
                  s.t1_vel[0], peak_ax, (s.t1_pose[2] - s0.t1_pose[2]) / DEG);
    /* the seatback pushed the torso forward: T1 moves on with the sled,
     * having lagged by a few mm, its peak acceleration near the sled's 37 */
    assert_near(s.t1_vel[0], 2.775, 0.05 * 2.775);
    assert_true(peak_ax > 30 && peak_ax < 60);
    double sled_x;
    hn_mjhost_sled_pulse(37, 0.15, s.t_s, NULL, NULL, &sled_x);
    assert_near(s.t1_pose[0] - sled_x, s0.t1_pose[0], 0.02);
    assert_near(s.load[1], -(3.47 + 0.663) * G, 1e-9);
    hn_mjhost_free(h);
}

static void test_at_rest_the_standin_leaves_the_humanoid_seated(void **state)
{
    (void)state;
    if (!have_humanoid())
        skip();
    const double dt = 2e-4;
    hn_mjhost *h = make_host(dt);
    hn_mjhost_set_pulse(h, 0, 0.15);
    hn_mjhost_set_neck(h, hn_mjhost_standin_neck, NULL);
    hn_mjhost_sample s0, s;
    double peak_ax;
    s = run(h, dt, 0.5, 1.0, &s0, &peak_ax, NULL, 0);
    print_message("  at rest over 1 s: dx %.3f mm, dz %.3f mm, dpitch %.3f deg\n",
                  (s.t1_pose[0] - s0.t1_pose[0]) * 1e3, (s.t1_pose[1] - s0.t1_pose[1]) * 1e3,
                  (s.t1_pose[2] - s0.t1_pose[2]) / DEG);
    assert_near(s.t1_pose[0], s0.t1_pose[0], 2e-3);
    assert_near(s.t1_pose[1], s0.t1_pose[1], 2e-3);
    assert_near(s.t1_pose[2], s0.t1_pose[2], 0.5 * DEG);
    assert_near(s.t1_vel[0], 0.0, 0.01);
    assert_near(s.t1_vel[1], 0.0, 0.01);
    /* seated near the seatback's 20° (T1's frame: upright) */
    assert_near(s.t1_pose[2] - HN_MJHOST_T1_PITCH_OFFSET_RAD, -20 * DEG, 3 * DEG);
    /* the static check of docs/model.md §14: the load is the weight, straight down */
    assert_near(s.load[0], 0.0, 0.0);
    assert_near(s.load[1], -(3.47 + 0.663) * G, 1e-9);
    hn_mjhost_free(h);
}

/* ---- errors and the program ---------------------------------------------- */

static void test_missing_humanoid_is_a_clear_error(void **state)
{
    (void)state;
    char dir[64], path[128], err[1200];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/sled.xml", dir);
    hn_test_write(path, "<mujoco><include file=\"/nonexistent/humanoid.xml\"/></mujoco>\n");
    assert_null(hn_mjhost_create(path, 1e-4, err, sizeof err));
    assert_non_null(strstr(err, "/nonexistent/humanoid.xml"));
    assert_non_null(strstr(err, "libmujoco-samples"));
    /* a sled file that is not there */
    assert_null(hn_mjhost_create("/nonexistent/sled.xml", 1e-4, err, sizeof err));
    assert_non_null(strstr(err, "/nonexistent/sled.xml"));
    /* a timestep out of range */
    assert_null(hn_mjhost_create(HN_MJHOST_SLED_XML, 0.0, err, sizeof err));
    assert_non_null(strstr(err, "timestep"));
    hn_test_rmdir(dir);
}

/* Every time the summary gives ("… at T ms") is a peak before the run's
 * end, or, within HN_PEAK_AT_END_MS of its end (end_ms), is marked as none: "(still rising at T ms)"
 * or "(still falling …)". Returns how many times it read. */
static int times_read_against_the_end(const char *out, double end_ms)
{
    int n = 0;
    for (const char *p = strstr(out, " at "); p; p = strstr(p + 1, " at ")) {
        double t;
        char unit[4];
        if (sscanf(p, " at %lf %3s", &t, unit) != 2 || strncmp(unit, "ms", 2))
            continue;
        int still = p - out >= 13 && (!strncmp(p - 13, "(still rising", 13) ||
                                      (p - out >= 14 && !strncmp(p - 14, "(still falling", 14)));
        if (still != (t >= end_ms - HN_PEAK_AT_END_MS - 1e-9))
            fail_msg("\"…%.40s\": at %.1f ms, the run ending at %.1f ms, %s", p, t, end_ms,
                     still ? "is marked still rising or falling" : "is called a peak");
        n++;
    }
    return n;
}

static void test_program_writes_the_csv_and_summary(void **state)
{
    (void)state;
    if (!have_humanoid())
        skip();
    char dir[64], out[8192];
    hn_test_mkdtemp(dir, sizeof dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s --duration-ms 20 --dt-ms 0.5 --settle-ms 100 --out %s/run.csv",
                         HN_MJHOST_CLI, dir);
    print_message("%s", out);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "peak T1 rotation"));
    assert_non_null(strstr(out, "peak T1 x acceleration"));
    assert_non_null(strstr(out, "peak head angle rel. T1"));
    assert_true(times_read_against_the_end(out, 20.0) >= 5); /* three of T1, two of the neck */
    assert_non_null(strstr(out, "the plugin's neck through its C ABI"));
    /* the default neck is the active one (issue 23); --model chooses */
    assert_non_null(
        strstr(out, "neck (female35_active case 3, control posture+reflex (the model file's), "
                    "C ABI)"));
    static char out2[8192];
    assert_int_equal(hn_test_run(out2, sizeof out2,
                                 "%s --duration-ms 5 --dt-ms 0.5 --settle-ms 10 --model %s",
                                 HN_MJHOST_CLI, HN_SOURCE_DIR "/models/female35.yaml"),
                     0);
    assert_non_null(strstr(out2, "neck (female35 case 3, control none (the model file's), C ABI)"));
    /* --control chooses the neck's control, and the CSV's header names it
     * (the host had no --control, and named none); --passive is control
     * none, and refused beside the reflex, which drives the dampers */
    char csv2[128];
    snprintf(csv2, sizeof csv2, "%s/posture.csv", dir);
    assert_int_equal(hn_test_run(out2, sizeof out2,
                                 "%s --duration-ms 5 --dt-ms 0.5 --settle-ms 10 --control posture "
                                 "--out %s",
                                 HN_MJHOST_CLI, csv2),
                     0);
    assert_non_null(strstr(out2, "neck (female35_active case 3, control posture, C ABI)"));
    char *posture = hn_test_slurp(csv2);
    assert_non_null(strstr(posture, "/models/female35_active.yaml, case 3, control posture;"));
    free(posture);
    assert_int_equal(hn_test_run(out2, sizeof out2,
                                 "%s --duration-ms 5 --dt-ms 0.5 --settle-ms 10 --passive",
                                 HN_MJHOST_CLI),
                     0);
    assert_non_null(strstr(out2, "control none (--passive), C ABI)"));
    assert_int_equal(
        hn_test_run(out2, sizeof out2, "%s --passive --control posture+reflex", HN_MJHOST_CLI), 2);
    assert_non_null(strstr(out2, "--passive and --control posture+reflex"));
    assert_int_equal(hn_test_run(out2, sizeof out2, "%s --control fast", HN_MJHOST_CLI), 2);
    assert_non_null(strstr(out2, "unknown control mode 'fast'"));
    /* the real neck's options with another neck: refused (it ran without them, exit 0) */
    assert_int_equal(
        hn_test_run(out2, sizeof out2, "%s --neck standin --control posture", HN_MJHOST_CLI), 2);
    assert_non_null(strstr(out2, "--control: an option of the real neck (--neck real)"));
    assert_int_equal(hn_test_run(out2, sizeof out2, "%s --case 9 --neck none", HN_MJHOST_CLI), 2);
    assert_non_null(strstr(out2, "--case: an option of the real neck"));
    char path[128];
    snprintf(path, sizeof path, "%s/run.csv", dir);
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    char line[1024];
    int rows = 0, header = 0;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#')
            continue;
        if (!header) {
            assert_int_equal(strncmp(line, "time_ms,sled_ax_mps2,sled_vx_mps,t1_x_mm", 40), 0);
            assert_non_null(strstr(line, "load_fx_N,load_fz_N,load_my_Nm"));
            /* the real neck's response, as the simulation's channels */
            assert_non_null(strstr(line, ",head_rel_t1_deg,upper_neck_fx_N,upper_neck_fz_N,"
                                         "upper_neck_my_Nm"));
            header = 1;
        } else
            rows++;
    }
    fclose(fp);
    assert_int_equal(rows, 41); /* 0, 0.5, ..., 20 ms */
    /* the stand-in still runs */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s --neck standin --duration-ms 5 --dt-ms 0.5 --settle-ms 20",
                                 HN_MJHOST_CLI),
                     0);
    assert_non_null(strstr(out, "STAND-IN"));
    /* bad usage: exit 2, nothing written */
    assert_int_equal(hn_test_run(out, sizeof out, "%s --dt-ms 0", HN_MJHOST_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s --bogus", HN_MJHOST_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s --neck maybe", HN_MJHOST_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s --model /nonexistent.yaml", HN_MJHOST_CLI),
                     1);
    assert_non_null(strstr(out, "/nonexistent.yaml"));
    hn_test_rmdir(dir);
}

/* The quintic join's acceleration at s in [0, 1] of a step of h from
 * (p0, v0, a0) to (p1, v1, a1): the second derivative of the quintic
 * Hermite interpolant the plugin puts through T1's ends. */
static double join_acc(double s, double h, const double e0[3], const double e1[3])
{
    double hp0 = -60 * s + 180 * s * s - 120 * s * s * s;
    double hv0 = (-36 * s + 96 * s * s - 60 * s * s * s) * h;
    double ha0 = (2 - 18 * s + 36 * s * s - 20 * s * s * s) / 2 * h * h;
    double hv1 = (-24 * s + 84 * s * s - 60 * s * s * s) * h;
    double ha1 = (6 * s - 24 * s * s + 20 * s * s * s) / 2 * h * h;
    return (hp0 * (e0[0] - e1[0]) + hv0 * e0[1] + ha0 * e0[2] + hv1 * e1[1] + ha1 * e1[2]) /
           (h * h);
}

/* hn_mjhost_smooth_pose: exact on a quartic motion, and on a semi-implicit
 * Euler host's motion it takes the quintic join's in-step swing from about
 * three times the acceleration to under 1 % of it, within h |v - v0| / 2 of
 * the host's pose. */
static void test_smooth_pose(void **state)
{
    (void)state;
    const double h = 1e-4, c[3][5] = {{0.1, -0.5, 3.0, -20.0, 40.0},
                                      {0.8, 0.2, -1.0, 5.0, -9.0},
                                      {0.01, 1.5, -30.0, 100.0, 250.0}};
    double pose[3];
    for (int i = 0; i < 3; i++)
        pose[i] = c[i][0];
    for (int n = 1; n <= 2000; n++) {
        double t0 = (n - 1) * h, t1 = n * h, v0[3], a0[3], v1[3], a1[3], next[3];
        for (int i = 0; i < 3; i++) {
            const double *k = c[i];
            v0[i] = k[1] + 2 * k[2] * t0 + 3 * k[3] * t0 * t0 + 4 * k[4] * t0 * t0 * t0;
            a0[i] = 2 * k[2] + 6 * k[3] * t0 + 12 * k[4] * t0 * t0;
            v1[i] = k[1] + 2 * k[2] * t1 + 3 * k[3] * t1 * t1 + 4 * k[4] * t1 * t1 * t1;
            a1[i] = 2 * k[2] + 6 * k[3] * t1 + 12 * k[4] * t1 * t1;
        }
        hn_mjhost_smooth_pose(pose, v0, a0, v1, a1, h, next);
        memcpy(pose, next, sizeof pose);
        for (int i = 0; i < 3; i++) {
            const double *k = c[i];
            double exact =
                k[0] + k[1] * t1 + k[2] * t1 * t1 + k[3] * t1 * t1 * t1 + k[4] * t1 * t1 * t1 * t1;
            if (fabs(pose[i] - exact) > 1e-13)
                fail_msg("quartic %d at step %d: %.17g, exact %.17g", i, n, pose[i], exact);
        }
    }
    /* a semi-implicit Euler host: v1 = v0 + h a0, p1 = p0 + h v1, a = A sin(ωt) */
    const double A = 30.0, w = 2 * M_PI * 20.0;
    double e[3] = {0, 0, 0}, sm[3] = {0, 0, 0}, raw_swing = 0, smooth_swing = 0, off = 0, bound = 0;
    for (int n = 1; n <= 3000; n++) {
        double e1[3];
        e1[1] = e[1] + h * e[2];
        e1[0] = e[0] + h * e1[1];
        e1[2] = A * sin(w * n * h);
        double s1[3] = {0, e1[1], e1[2]}, p1[3];
        double pv0[3] = {e[1], 0, 0}, pa0[3] = {e[2], 0, 0}, pv1[3] = {e1[1], 0, 0},
               pa1[3] = {e1[2], 0, 0}, pp0[3] = {sm[0], 0, 0};
        hn_mjhost_smooth_pose(pp0, pv0, pa0, pv1, pa1, h, p1);
        s1[0] = p1[0];
        for (int k = 1; k < 20; k++) {
            double s = k / 20.0, lin = (1 - s) * e[2] + s * e1[2];
            raw_swing = fmax(raw_swing, fabs(join_acc(s, h, e, e1) - lin));
            smooth_swing = fmax(smooth_swing, fabs(join_acc(s, h, sm, s1) - lin));
        }
        off = fmax(off, fabs(s1[0] - e1[0]));
        bound = fmax(bound, h * fabs(e1[1]) / 2);
        memcpy(e, e1, sizeof e);
        memcpy(sm, s1, sizeof sm);
    }
    print_message("  Euler host, a = 30 sin(2π 20 t) m/s², h 0.1 ms: the join's swing %.3g m/s² as "
                  "given, %.3g smoothed; pose within %.3g m (h |v|/2 <= %.3g)\n",
                  raw_swing, smooth_swing, off, bound);
    assert_true(raw_swing > 2.0 * A);
    assert_true(smooth_swing < 0.01 * A);
    assert_true(off <= bound * (1 + 1e-9) + 1e-15);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_moment_transfer_by_hand),
        cmocka_unit_test(test_point_acceleration_and_body_x),
        cmocka_unit_test(test_smooth_pose),
        cmocka_unit_test(test_planar_state_of_a_spinning_free_body),
        cmocka_unit_test(test_pose_and_velocity_follow_stepped_motion),
        cmocka_unit_test(test_applied_load_accelerates_the_body_by_hand),
        cmocka_unit_test(test_sled_pulse_delta_v_is_10_kmh),
        cmocka_unit_test(test_standin_load_by_hand),
        cmocka_unit_test(test_host_removes_the_head_and_seats_the_humanoid),
        cmocka_unit_test(test_pulse_carries_the_humanoid_to_10_kmh),
        cmocka_unit_test(test_at_rest_the_standin_leaves_the_humanoid_seated),
        cmocka_unit_test(test_missing_humanoid_is_a_clear_error),
        cmocka_unit_test(test_program_writes_the_csv_and_summary),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
