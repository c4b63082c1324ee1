/*
 * test_figures.c - the report's figures drawn to PNG and PDF. Pixels are
 * sampled at data coordinates through each panel's own transform and
 * compared with values computed here independently (the model's torque and
 * damping functions, the input's samples, forward kinematics of a run);
 * the PDF is checked with poppler (page count, every page renders, the
 * SYNTHETIC and estimate markers are real text).
 * Set HN_PLOT_OUT=dir to keep the PNGs and the PDF for viewing.
 */
#include "testutil.h"
#include "testimage.h"
#include "reports/figures.h"
#include "reports/fig_common.h"
#include "model/input.h"
#include "model/internal.h"
#include "model/kinematics.h"
#include "reports/surface.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static hn_model *model;
static hn_input *input;
static hn_sim *sim3, *sim4;
static const double DPI = 100.0;
static const char *FOOTER = "model female35 · input synthetic JARI-like (SYNTHETIC) · "
                            "corridors synthetic · headneck test";

static void path_of(char *p, size_t n, const char *name)
{
    const char *keep = getenv("HN_PLOT_OUT");
    snprintf(p, n, "%s/%s", keep && *keep ? keep : dir, name);
}

/* ---- pixels --------------------------------------------------------------- */
typedef hn_test_image image;

static image render(const char *name, double w_in, double h_in, hn_figure_fn fn, void *data)
{
    char p[512];
    path_of(p, sizeof p, name);
    if (hn_png_render(p, w_in, h_in, DPI, fn, data) != HN_OK)
        fail_msg("%s: %s", name, hn_last_error());
    image im = hn_test_image_load(p, DPI);
    /* the stated size */
    assert_int_equal(im.w, (int)lround(w_in * DPI));
    assert_int_equal(im.h, (int)lround(h_in * DPI));
    return im;
}

/* The colour c within 1 px of the point (lines are antialiased). */
static void expect_near_color(const image *im, double x_pt, double y_pt, hn_rgb c, const char *what)
{
    double d = 1.0 / im->px_per_pt;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int r, g, b;
            hn_test_pixel(im, x_pt + dx * d, y_pt + dy * d, &r, &g, &b);
            if (hn_test_color_close(r, g, b, c, 12))
                return;
        }
    int r, g, b;
    hn_test_pixel(im, x_pt, y_pt, &r, &g, &b);
    fail_msg("%s at (%.1f, %.1f) pt: pixel (%d, %d, %d), expected (%ld, %ld, %ld)", what, x_pt,
             y_pt, r, g, b, lround(c.r * 255), lround(c.g * 255), lround(c.b * 255));
}

static void expect_data_color(const image *im, const hn_axes *ax, double x, double y, hn_rgb c,
                              const char *what)
{
    double dx, dy;
    hn_axes_to_device(ax, x, y, &dx, &dy);
    expect_near_color(im, dx, dy, c, what);
}

static void expect_not_color(const image *im, const hn_axes *ax, double x, double y, hn_rgb c,
                             const char *what)
{
    double dx, dy;
    int r, g, b;
    hn_axes_to_device(ax, x, y, &dx, &dy);
    hn_test_pixel(im, dx, dy, &r, &g, &b);
    if (hn_test_color_close(r, g, b, c, 12))
        fail_msg("%s at (%.1f, %.1f) pt: unexpected colour (%d, %d, %d)", what, dx, dy, r, g, b);
}

static int count_color(const image *im, double x0, double y0, double x1, double y1, hn_rgb c)
{
    int n = 0;
    for (double y = y0; y < y1; y += 1.0 / im->px_per_pt)
        for (double x = x0; x < x1; x += 1.0 / im->px_per_pt) {
            int r, g, b;
            hn_test_pixel(im, x, y, &r, &g, &b);
            n += hn_test_color_close(r, g, b, c, 10);
        }
    return n;
}

/* Pixels clearly red (threshold lines, antialiased to any shade). */
static int count_reddish(const image *im, double x0, double y0, double x1, double y1)
{
    int n = 0;
    for (double y = y0; y < y1; y += 1.0 / im->px_per_pt)
        for (double x = x0; x < x1; x += 1.0 / im->px_per_pt) {
            int r, g, b;
            hn_test_pixel(im, x, y, &r, &g, &b);
            n += r > g + 50 && r > b + 50;
        }
    return n;
}

static int synthetic_marker_shown(const image *im)
{
    return count_color(im, im->w / im->px_per_pt - 150, 0, im->w / im->px_per_pt, 30,
                       HN_COLOR_SYNTHETIC) > 50;
}

static int estimate_note_shown(const image *im)
{
    return count_color(im, 0, 0, im->w / im->px_per_pt, 60, HN_COLOR_ESTIMATE) > 30;
}

/* ---- figure data ---------------------------------------------------------- */
static hn_axes drawn[4];

static hn_fig_torque_data torque_data(void)
{
    return (hn_fig_torque_data){
        .model = model, .show_male = 1, .footer = FOOTER, .estimated = 1, .axes_out = drawn};
}

static hn_fig_damping_data damping_data(void)
{
    return (hn_fig_damping_data){
        .model = model, .footer = FOOTER, .estimated = 1, .axes_out = drawn};
}

static hn_fig_input_data input_data(void)
{
    return (hn_fig_input_data){
        .input = input, .t_max_ms = 250, .footer = FOOTER, .axes_out = drawn};
}

static hn_motion_run runs[2];
static double offsets[64];

static hn_fig_motion_data motion_data(int overlaid)
{
    assert_int_equal(hn_motion_run_from_sim(model, sim4, "case 4", &runs[0]), HN_OK);
    assert_int_equal(hn_motion_run_from_sim(model, sim3, "case 3", &runs[1]), HN_OK);
    return (hn_fig_motion_data){.model = model,
                                .runs = runs,
                                .nrun = 2,
                                .overlaid = overlaid,
                                .footer = FOOTER,
                                .synthetic = 1,
                                .estimated = 1,
                                .axes_out = drawn,
                                .offset_mm_out = offsets};
}

/* ---- the model's functions ------------------------------------------------ */
static void test_torque_png(void **state)
{
    (void)state;
    hn_fig_torque_data d = torque_data();
    image im = render("torque.png", 8.0, 5.0, hn_fig_torque_fn, &d);
    const hn_axes *ax = &drawn[0];
    assert_near(ax->x_lo, -10.0, 0);
    assert_near(ax->x_hi, 10.0, 0);
    /* the curves at 7° (the flexion stop) and −5°: s·M_male, M_male from the
     * docs/model.md §4.2's table by the same monotone cubic (independent: 1.0 N·m at 5.6°) */
    const double s[2] = {0.40, 0.65};
    for (int k = 0; k < 2; k++) {
        expect_data_color(&im, ax, 7.0, -hn_force_spring_torque(model, s[k], 7.0 * HN_DEG),
                          HN_COLOR_SERIES[k], "torque curve at 7°");
        expect_data_color(&im, ax, -5.0, -hn_force_spring_torque(model, s[k], -5.0 * HN_DEG),
                          HN_COLOR_SERIES[k], "torque curve at −5°");
        expect_data_color(&im, ax, 5.6, s[k] * 1.0, HN_COLOR_SERIES[k], "s × 1.0 N·m at 5.6°");
    }
    /* the male curve (dashed, so look along a short stretch) passes 1.0 N·m at 5.6° */
    expect_data_color(&im, ax, 0.0, 0.0, HN_COLOR_SERIES[1], "the curves pass the origin");
    assert_true(estimate_note_shown(&im));
    assert_false(synthetic_marker_shown(&im));
    cairo_surface_destroy(im.s);
}

/* A per-level model's page: each joint's own curve in its own colour (the
 * six joints from C0/C1 down drawn solid), at 0.9 of its flexion and of its
 * extension range of motion, where the curves lie apart; the uniform paper
 * model is refused (its page is the one above). */
static void test_torque_levels_png(void **state)
{
    (void)state;
    hn_model *m = hn_test_load_model("models/female35_active.yaml");
    assert_non_null(m);
    hn_fig_torque_levels_data d = {.model = m, .scale = 0.65, .footer = FOOTER, .axes_out = drawn};
    image im = render("torque_levels.png", 11.7, 8.3, hn_fig_torque_levels_fn, &d);
    const hn_axes *ax = &drawn[0];
    const int nj = hn_model_joint_count(m);
    for (int k = 0; k < HN_SERIES_COLORS && k < nj; k++) {
        int j = nj - 1 - k; /* C0/C1 first */
        double f, e;
        assert_int_equal(hn_model_joint_range_of_motion(m, j, &f, &e), HN_OK);
        const double at[2] = {0.9 * f, 0.9 * e};
        for (int i = 0; i < 2; i++) {
            double y = -hn_force_joint_spring_torque(m, j, 0.65, at[i]);
            if (y > ax->y_lo && y < ax->y_hi)
                expect_data_color(&im, ax, at[i] / HN_DEG, y, HN_COLOR_SERIES[k],
                                  hn_model_joint_name(m, j));
        }
    }
    assert_true(estimate_note_shown(&im));
    cairo_surface_destroy(im.s);
    hn_fig_torque_levels_data u = {.model = model, .scale = 0.65};
    cairo_surface_t *s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
    cairo_t *cr = cairo_create(s);
    assert_int_equal(hn_fig_torque_levels(cr, 100, 100, &u), HN_ERR_ARG);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    hn_model_free(m);
}

/* A corridor page over the whole simulation: the corridor ends with its
 * window (T = 126 ms), the model goes on to 250 ms, and the window's end is
 * marked on both panels. */
static void test_corridor_beyond_its_window_png(void **state)
{
    (void)state;
    enum { N = 251, T = 126 };
    static double t[N], lo[N], hi[N], mu[N], m[N], e[N];
    for (int i = 0; i < N; i++) {
        t[i] = i;
        m[i] = 0.4 * i; /* rises past the corridor's end to 100 at 250 ms */
        lo[i] = i <= T ? 0.4 * i - 5.0 : NAN;
        hi[i] = i <= T ? 0.4 * i + 5.0 : NAN;
        mu[i] = 0.5 * (lo[i] + hi[i]);
        e[i] = i <= T ? 0.0 : NAN;
    }
    hn_fig_corridor_data d = {.time_ms = t,
                              .lo = lo,
                              .hi = hi,
                              .mean = mu,
                              .model = m,
                              .error = e,
                              .n = N,
                              .window_end_ms = T,
                              .channel = "Head angle",
                              .unit = "°",
                              .axes_out = drawn};
    image im = render("corridor_window.png", 9.0, 5.0, hn_fig_corridor_fn, &d);
    const hn_axes *ax = &drawn[0];
    assert_near(ax->x_lo, 0.0, 0);
    assert_near(ax->x_hi, 250.0, 0);
    expect_data_color(&im, ax, 200.0, 80.0, HN_COLOR_MODEL, "the model after the window");
    expect_not_color(&im, ax, 200.0, 84.0, HN_COLOR_CORRIDOR_FILL, "no corridor after T");
    expect_data_color(&im, ax, 60.0, 27.0, HN_COLOR_CORRIDOR_FILL, "the corridor inside T");
    /* the dashed window line: dark pixels along x = T down the corridor panel */
    for (int k = 0; k < 2; k++) {
        double x, ytop, ybot;
        hn_axes_to_device(&drawn[k], (double)T, drawn[k].y_hi, &x, &ytop);
        hn_axes_to_device(&drawn[k], (double)T, drawn[k].y_lo, &x, &ybot);
        int dark = 0;
        for (double y = ytop + 20; y < ybot - 5; y += 1.0 / im.px_per_pt) {
            int grey = 0; /* the darkest pixel within one of the line (antialiased, dashed) */
            for (int dx = -1; dx <= 1; dx++) {
                int r, g, b;
                hn_test_pixel(&im, x + dx / im.px_per_pt, y, &r, &g, &b);
                grey |= r < 200 && abs(r - g) < 20 && abs(r - b) < 20;
            }
            dark += grey;
        }
        print_message("  panel %d: %d dark pixels along the window line\n", k, dark);
        assert_true(dark > 50);
    }
    /* and none where no window ends (the same figure without it) */
    d.window_end_ms = 0;
    image plain = render("corridor_nowindow.png", 9.0, 5.0, hn_fig_corridor_fn, &d);
    double x, ytop, ybot;
    hn_axes_to_device(&drawn[1], (double)T, drawn[1].y_hi, &x, &ytop);
    hn_axes_to_device(&drawn[1], (double)T, drawn[1].y_lo, &x, &ybot);
    int dark = 0;
    for (double y = ytop + 20; y < ybot - 5; y += 1.0 / plain.px_per_pt) {
        int r, g, b;
        hn_test_pixel(&plain, x, y, &r, &g, &b);
        dark += r < 200 && abs(r - g) < 20 && abs(r - b) < 20;
    }
    assert_true(dark < 20); /* the zero line and grid only */
    cairo_surface_destroy(plain.s);
    cairo_surface_destroy(im.s);
}

static void test_damping_png(void **state)
{
    (void)state;
    hn_fig_damping_data d = damping_data();
    image im = render("damping.png", 8.0, 5.0, hn_fig_damping_fn, &d);
    const hn_axes *ax = &drawn[0];
    assert_near(ax->x_lo, 0.0, 0);
    assert_near(ax->x_hi, 250.0, 0);
    /* case 3 holds c_max = 2.0 N·m·s/rad (model file, E) from 120 to 150 ms;
     * case 5 holds 2.4; before 80 ms every case is at c0 = 0.3 */
    expect_data_color(&im, ax, 135.0, 2.0, HN_COLOR_SERIES[2], "case 3 at its peak");
    expect_data_color(&im, ax, 135.0, 2.4, HN_COLOR_SERIES[4], "case 5 at its peak");
    expect_data_color(&im, ax, 220.0, 1.0, HN_COLOR_SERIES[2], "case 3 late level");
    expect_not_color(&im, ax, 135.0, 2.2, HN_COLOR_SERIES[2], "between the peaks");
    assert_true(estimate_note_shown(&im));
    cairo_surface_destroy(im.s);
}

static void test_input_png(void **state)
{
    (void)state;
    hn_fig_input_data d = input_data();
    image im = render("input.png", 8.0, 6.0, hn_fig_input_fn, &d);
    /* sled-frame signs: T1 α is plotted as −(model α) and a_z as −(model a_z);
     * check a sample where the alpha is clearly non-zero */
    size_t best = 0;
    for (size_t i = 0; i < input->n; i++)
        if (input->t[i] <= 0.25 && fabs(input->t1_alpha.a[i]) > fabs(input->t1_alpha.a[best]))
            best = i;
    double t = input->t[best] * 1e3, alpha_s = -input->t1_alpha.a[best];
    expect_data_color(&im, &drawn[1], t, alpha_s, HN_COLOR_SERIES[2], "T1 α in S signs");
    expect_not_color(&im, &drawn[1], t, -alpha_s, HN_COLOR_SERIES[2], "not in M signs");
    /* the synthetic T1 rotates rearward (−20° in M, extension): the first
     * angular acceleration peak is positive in S */
    size_t first = 0;
    for (size_t i = 0; i < input->n; i++)
        if (fabs(input->t1_alpha.a[i]) > 0.5 * fabs(input->t1_alpha.a[best])) {
            first = i;
            break;
        }
    assert_true(-input->t1_alpha.a[first] > 0.0);
    /* sled pulse peak 37 m/s² at 75 ms (docs/model.md §7): the dashed line crosses
     * a small box around it, and nothing is drawn 5 m/s² above */
    double px, py;
    hn_axes_to_device(&drawn[0], 75.075, 37.0, &px, &py);
    assert_true(count_color(&im, px - 6, py - 2, px + 6, py + 2, HN_COLOR_TEXT) > 5);
    hn_axes_to_device(&drawn[0], 75.075, 42.0, &px, &py);
    assert_int_equal(count_color(&im, px - 6, py - 2, px + 6, py + 2, HN_COLOR_TEXT), 0);
    assert_true(synthetic_marker_shown(&im)); /* the input file says it is synthetic */
    cairo_surface_destroy(im.s);
}

/* ---- motion sequence ------------------------------------------------------ */
static void test_motion_png(void **state)
{
    (void)state;
    hn_fig_motion_data d = motion_data(0);
    image im = render("motion.png", 11.0, 4.5, hn_fig_motion_fn, &d);
    const hn_axes *ax = &drawn[0];
    /* equal scales */
    double mx = (ax->x_hi - ax->x_lo) / ax->pw, mz = (ax->y_hi - ax->y_lo) / ax->ph;
    assert_near(mx / mz, 1.0, 1e-3);
    /* snapshots side by side, left to right */
    for (int k = 1; k <= 10; k++)
        assert_true(offsets[k] > offsets[k - 1]);
    /* the head CG dot of case 4 (drawn on top) where forward kinematics puts it */
    for (int k = 0; k <= 10; k += 5) {
        hn_pose p;
        size_t row = (size_t)(k * 25);
        double q[HN_MAX_BODIES];
        for (int j = 0; j < model->nbody; j++)
            q[j] = runs[0].joint_deg[j][row];
        assert_int_equal(hn_pose_from_outputs(model, runs[0].t1_x_mm[row], runs[0].t1_z_mm[row],
                                              runs[0].t1_theta_deg[row], q, &p),
                         HN_OK);
        expect_data_color(&im, ax, p.head_cg_m[0] * 1e3 + offsets[k], p.head_cg_m[1] * 1e3,
                          HN_COLOR_MODEL, "case 4 head CG");
    }
    assert_true(synthetic_marker_shown(&im));
    assert_true(estimate_note_shown(&im));
    cairo_surface_destroy(im.s);

    /* overlaid: no shifts; under the synthetic input the head moves rearward
     * (−x in S) and extends relative to T1 */
    d = motion_data(1);
    im = render("motion_overlaid.png", 8.0, 5.5, hn_fig_motion_fn, &d);
    for (int k = 0; k <= 10; k++)
        assert_near(offsets[k], 0.0, 0);
    const double *hx = hn_sim_channel(sim4, "head_x_mm"),
                 *rel = hn_sim_channel(sim4, "head_rel_t1_deg");
    assert_true(hx[250] < -50.0);
    assert_true(rel[250] > 30.0);
    hn_pose p0, p1;
    double q0[HN_MAX_BODIES], q1[HN_MAX_BODIES];
    for (int j = 0; j < model->nbody; j++)
        q0[j] = runs[0].joint_deg[j][0], q1[j] = runs[0].joint_deg[j][250];
    hn_pose_from_outputs(model, runs[0].t1_x_mm[0], runs[0].t1_z_mm[0], runs[0].t1_theta_deg[0], q0,
                         &p0);
    hn_pose_from_outputs(model, runs[0].t1_x_mm[250], runs[0].t1_z_mm[250],
                         runs[0].t1_theta_deg[250], q1, &p1);
    assert_true(p1.head_cg_m[0] < p0.head_cg_m[0] - 0.05); /* rearward */
    assert_true(p1.head_angle_rad - p1.t1_angle_rad <
                p0.head_angle_rad - p0.t1_angle_rad); /* extends */
    expect_data_color(&im, &drawn[0], p1.head_cg_m[0] * 1e3, p1.head_cg_m[1] * 1e3, HN_COLOR_MODEL,
                      "head CG at 250 ms");
    expect_data_color(&im, &drawn[0], p0.head_cg_m[0] * 1e3, p0.head_cg_m[1] * 1e3, HN_COLOR_MODEL,
                      "head CG at 0 ms");
    cairo_surface_destroy(im.s);
}

/* ---- result pages --------------------------------------------------------- */
#define NT 251
static double t_ms[NT], nic[NT], fx[NT], fz[NT], my[NT], nkm[NT];
static const char *const CASES[5] = {"case 1", "case 2", "case 3", "case 4", "case 5"};

static hn_fig_injury_data injury_data(void)
{
    /* simple known traces: NIC a bump to 10 m²/s² at 100 ms */
    for (int i = 0; i < NT; i++) {
        t_ms[i] = i;
        double b = exp(-pow((i - 100) / 25.0, 2));
        nic[i] = 10.0 * b;
        fx[i] = -150.0 * b;
        fz[i] = 300.0 * b;
        my[i] = -8.0 * b;
        nkm[i] = 0.4 * b;
    }
    return (hn_fig_injury_data){.time_ms = t_ms,
                                .n = NT,
                                .nic = nic,
                                .fx = fx,
                                .fz = fz,
                                .my = my,
                                .nkm = nkm,
                                .nic_window_ms = 150,
                                .case_label = "case 3",
                                .footer = FOOTER,
                                .synthetic = 1,
                                .estimated = 1,
                                .axes_out = drawn};
}

static void test_injury_png(void **state)
{
    (void)state;
    hn_fig_injury_data d = injury_data();
    image im = render("injury.png", 10.0, 6.5, hn_fig_injury_fn, &d);
    /* thresholds 15 and 12 on the NIC panel, away from the curve and labels */
    for (int k = 0; k < 2; k++) { /* dashed: look along a stretch */
        double px, py;
        hn_axes_to_device(&drawn[0], 30.0, k ? 12.0 : 15.0, &px, &py);
        assert_true(count_reddish(&im, px - 8, py - 1.5, px + 8, py + 1.5) > 4);
        hn_axes_to_device(&drawn[0], 30.0, k ? 13.5 : 17.0, &px, &py);
        assert_int_equal(count_reddish(&im, px - 8, py - 1.5, px + 8, py + 1.5), 0);
    }
    expect_data_color(&im, &drawn[0], 100.0, 10.0, HN_COLOR_SERIES[0], "NIC peak");
    expect_data_color(&im, &drawn[1], 100.0, -150.0, HN_COLOR_SERIES[0], "Fx peak");
    expect_data_color(&im, &drawn[1], 100.0, 300.0, HN_COLOR_SERIES[1], "Fz peak");
    expect_data_color(&im, &drawn[2], 100.0, -8.0, HN_COLOR_SERIES[0], "My peak");
    expect_data_color(&im, &drawn[3], 100.0, 0.4, HN_COLOR_SERIES[0], "Nkm peak");
    assert_true(drawn[0].y_hi >= 15.0); /* the threshold is always in view */
    for (int k = 1; k < 4; k++)         /* four separate panels */
        assert_true(drawn[k].px > drawn[k - 1].px + drawn[k - 1].pw ||
                    drawn[k].py > drawn[k - 1].py + drawn[k - 1].ph);
    assert_true(synthetic_marker_shown(&im) && estimate_note_shown(&im));
    cairo_surface_destroy(im.s);
    /* a missing array is drawn as "not available", not an error */
    d.nkm = NULL;
    im = render("injury_no_nkm.png", 10.0, 6.5, hn_fig_injury_fn, &d);
    expect_not_color(&im, &drawn[3], 100.0, 0.4, HN_COLOR_SERIES[0], "no Nkm");
    cairo_surface_destroy(im.s);
}

static const char *const CHANNELS[4] = {"head x", "head z", "head angle", "head angle rel. T1"};
static const double ISO[20] = {0.95, 0.70, 0.85, 0.50, 0.62, /* head x: cases 1..5 */
                               0.81, 0.60, 0.97, 0.40, 0.75, 0.90, 0.88, 0.86,
                               0.30, 0.57, 0.66, 0.70, 0.99, 0.59, 0.93};

static hn_fig_iso_data iso_data(void)
{
    return (hn_fig_iso_data){.nchannel = 4,
                             .ncase = 5,
                             .channel_label = CHANNELS,
                             .case_label = CASES,
                             .score = ISO,
                             .footer = FOOTER,
                             .synthetic = 1,
                             .axes_out = drawn};
}

static void test_iso_png(void **state)
{
    (void)state;
    hn_fig_iso_data d = iso_data();
    image im = render("iso.png", 9.0, 5.0, hn_fig_iso_fn, &d);
    const hn_axes *ax = &drawn[0];
    assert_near(ax->y_lo, 0.0, 0);
    assert_near(ax->y_hi, 1.0, 0);
    /* bands between the groups (x = g + 0.05 has no bar); the top-left
     * corner is taken by the legend, so look at group 3 */
    expect_data_color(&im, ax, 3.05, 0.30, HN_COLOR_GRADE[0], "poor band");
    expect_data_color(&im, ax, 3.05, 0.70, HN_COLOR_GRADE[1], "fair band");
    expect_data_color(&im, ax, 3.05, 0.87, HN_COLOR_GRADE[2], "good band");
    expect_data_color(&im, ax, 3.05, 0.97, HN_COLOR_GRADE[3], "excellent band");
    /* bars: channel c, case k at x = c + 0.5 - 0.375 + (k + 0.5) * 0.75 / 5 */
    for (int c = 0; c < 4; c++)
        for (int k = 0; k < 5; k++) {
            double x = c + 0.5 - 0.375 + (k + 0.5) * 0.75 / 5;
            expect_data_color(&im, ax, x, ISO[c * 5 + k] / 2, HN_COLOR_SERIES[k], "ISO bar");
        }
    cairo_surface_destroy(im.s);
}

static const double EPS_T[5] = {0.42, 0.37, 0.19, 0.52, 0.28},
                    EPS_R[5] = {0.12, 0.40, 0.31, 0.44, 0.35};
static const double S_T[5] = {1.0, 1.2, 0.5, 1.6, 0.8}, S_R[5] = {0.9, 1.1, 0.6, 1.4, 0.9};
static double S_SUM[5];
static const double MX[5] = {8.1, 9.3, 5.2, 11.7, 6.0}, MZ[5] = {4.2, 5.5, 3.1, 6.8, 3.0},
                    MTH[5] = {3.0, 4.3, 2.1, 4.2, 2.8}, MREL[5] = {2.5, 3.8, 1.9, 4.0, 2.2};

static hn_fig_scores_data scores_data(void)
{
    for (int k = 0; k < 5; k++)
        S_SUM[k] = S_T[k] + S_R[k];
    return (hn_fig_scores_data){.ncases = 5,
                                .case_label = CASES,
                                .eps_t = EPS_T,
                                .eps_r = EPS_R,
                                .s_t = S_T,
                                .s_r = S_R,
                                .s = S_SUM,
                                .best_case = -1,
                                .footer = FOOTER,
                                .synthetic = 1,
                                .axes_out = drawn};
}

static hn_fig_max_errors_data max_errors_data(void)
{
    return (hn_fig_max_errors_data){.ncases = 5,
                                    .case_label = CASES,
                                    .head_x_mm = MX,
                                    .head_z_mm = MZ,
                                    .head_theta_deg = MTH,
                                    .head_rel_t1_deg = MREL,
                                    .best_case = 2,
                                    .footer = FOOTER,
                                    .synthetic = 1,
                                    .axes_out = drawn};
}

static void test_bar_wrappers_png(void **state)
{
    (void)state;
    hn_fig_scores_data d = scores_data();
    image im = render("eps.png", 7.0, 4.0, hn_fig_eps_fn, &d);
    for (int k = 0; k < 5; k++) {
        expect_data_color(&im, &drawn[0], k + 0.5 - 0.375 + 0.5 * 0.75 / 2, EPS_T[k] / 2,
                          HN_COLOR_SERIES[0], "ε_T bar");
        expect_data_color(&im, &drawn[0], k + 0.5 - 0.375 + 1.5 * 0.75 / 2, EPS_R[k] / 2,
                          HN_COLOR_SERIES[1], "ε_R bar");
    }
    /* the best case (lowest S: case 3) carries the marker */
    double px, py;
    hn_axes_to_device(&drawn[0], 2.5, EPS_R[2], &px, &py);
    assert_true(count_color(&im, px - 30, py - 40, px + 30, py, HN_COLOR_BEST) > 5);
    hn_axes_to_device(&drawn[0], 3.5, EPS_T[3], &px, &py);
    assert_int_equal(count_color(&im, px - 30, py - 40, px + 30, py, HN_COLOR_BEST), 0);
    cairo_surface_destroy(im.s);

    im = render("scores.png", 7.0, 4.0, hn_fig_norm_scores_fn, &d);
    for (int k = 0; k < 5; k++)
        expect_data_color(&im, &drawn[0], k + 0.5 - 0.375 + 2.5 * 0.75 / 3, S_SUM[k] / 2,
                          HN_COLOR_SERIES[2], "S bar");
    cairo_surface_destroy(im.s);

    hn_fig_max_errors_data m = max_errors_data();
    im = render("max_errors.png", 7.0, 4.0, hn_fig_max_errors_fn, &m);
    for (int k = 0; k < 5; k++)
        expect_data_color(&im, &drawn[0], k + 0.5 - 0.375 + 0.5 * 0.75 / 4, MX[k] / 2,
                          HN_COLOR_SERIES[0], "max |e| head x bar");
    cairo_surface_destroy(im.s);
    d.s = NULL;
    d.s_t = NULL;
    assert_int_equal(hn_png_render("/tmp/never.png", 4, 3, 72, hn_fig_norm_scores_fn, &d),
                     HN_ERR_ARG);
}

static const char *const SUMMARY[] = {
    "case",
    "ε<sub>T</sub> (mm/ms)",
    "ε<sub>R</sub> (°/ms)",
    "S",
    "NIC<sub>max</sub> (m²/s²)",
    "1",
    "0.42",
    "0.12",
    "1.90",
    "9.8",
    "2",
    "0.37",
    "0.40",
    "2.30",
    "10.4",
    "3",
    "0.19",
    "0.31",
    "1.10",
    "8.7",
    "4",
    "0.52",
    "0.44",
    "3.00",
    "11.9",
    "5",
    "0.28",
    "0.35",
    "1.70",
    "12.6",
};

static hn_fig_table_data table_data(void)
{
    return (hn_fig_table_data){.title = "Summary: scores per case",
                               .cell = SUMMARY,
                               .nrow = 6,
                               .ncol = 5,
                               .note = "Best case: 3 (lowest S).",
                               .footer = FOOTER,
                               .synthetic = 1};
}

static hn_fig_title_data title_data(void)
{
    return (hn_fig_title_data){.model = model,
                               .loadcase = "jari_synthetic (SYNTHETIC)",
                               .input_source = "models/inputs/jari_synthetic_t1.csv — SYNTHETIC "
                                               "JARI-like input <not measured>",
                               .corridor_source = "synthetic virtual population (SYNTHETIC)",
                               .date = "2024-01-01",
                               .footer = FOOTER,
                               .synthetic = 1};
}

static double sens_v[5][NT];
static const double SENS_S[5] = {0.40, 0.55, 0.65, 0.75, 0.90};
static const double *sens_p[5] = {sens_v[0], sens_v[1], sens_v[2], sens_v[3], sens_v[4]};

static hn_fig_sensitivity_data sensitivity_data(void)
{
    for (int k = 0; k < 5; k++)
        for (int i = 0; i < NT; i++)
            sens_v[k][i] = (80.0 - 40.0 * SENS_S[k]) * (1 - cos(HN_PI * i / 250.0)) / 2;
    for (int i = 0; i < NT; i++)
        t_ms[i] = i;
    return (hn_fig_sensitivity_data){.time_ms = t_ms,
                                     .n = NT,
                                     .ncurve = 5,
                                     .scale = SENS_S,
                                     .value = sens_p,
                                     .channel = "Head angle rel. T1",
                                     .unit = "°",
                                     .case_label = "case 3",
                                     .footer = FOOTER,
                                     .synthetic = 1,
                                     .estimated = 1,
                                     .axes_out = drawn};
}

static void test_pages_png(void **state)
{
    (void)state;
    hn_fig_sensitivity_data sd = sensitivity_data();
    image im = render("sensitivity.png", 8.0, 5.0, hn_fig_sensitivity_fn, &sd);
    for (int k = 0; k < 5; k++)
        expect_data_color(&im, &drawn[0], 200.0, sens_v[k][200], HN_COLOR_SERIES[k], "s curve");
    cairo_surface_destroy(im.s);

    hn_fig_table_data td = table_data();
    im = render("summary.png", 8.0, 4.0, hn_fig_table_fn, &td);
    assert_true(count_color(&im, 0, 40, 8.0 * 72, 200, HN_COLOR_TEXT) > 200); /* text drawn */
    cairo_surface_destroy(im.s);

    hn_fig_title_data ti = title_data();
    im = render("title.png", HN_A4_LANDSCAPE_W_PT / 72, HN_A4_LANDSCAPE_H_PT / 72, hn_fig_title_fn,
                &ti);
    assert_true(synthetic_marker_shown(&im) && estimate_note_shown(&im));
    cairo_surface_destroy(im.s);
}

/* ---- the ESTIMATED (E) note on the result figures ------------------------- */
static double est_t[NT], est_lo[NT], est_hi[NT], est_m[NT], est_e[NT];
static const char *const BAR_SERIES[2] = {"ε<sub>T</sub>", "ε<sub>R</sub>"};
static const double BAR_VALUES[10] = {0.42, 0.12, 0.37, 0.40, 0.19, 0.31, 0.52, 0.44, 0.28, 0.35};

typedef struct estimated_figure {
    const char *name;
    hn_figure_fn fn;
    void *data;
    int *estimated; /* the flag inside data */
} estimated_figure;

/* Each result figure drawn with estimated = 1 and 0: the amber note under
 * the title appears only with the flag, and it pushes the panel down. */
static void test_estimated_note_png(void **state)
{
    (void)state;
    for (int i = 0; i < NT; i++) {
        est_t[i] = i;
        est_lo[i] = -10.0 + 0.1 * i;
        est_hi[i] = 10.0 + 0.1 * i;
        est_m[i] = 0.13 * i;
        est_e[i] = est_m[i] - fmin(fmax(est_m[i], est_lo[i]), est_hi[i]);
    }
    hn_fig_corridor_data cor = {
        .time_ms = est_t,
        .lo = est_lo,
        .hi = est_hi,
        .model = est_m,
        .error = est_e,
        .n = NT,
        .channel = "Head angle rel. T1",
        .unit = "°",
        .case_label = "case 3",
        .footer = FOOTER,
        .synthetic = 1,
        .axes_out = drawn,
    };
    hn_fig_bars_data bars = {
        .title = "Corridor errors per case",
        .y_label = "error per unit time",
        .ngroups = 5,
        .nseries = 2,
        .group_label = CASES,
        .series_label = BAR_SERIES,
        .value = BAR_VALUES,
        .best_group = 2,
        .footer = FOOTER,
        .synthetic = 1,
        .axes_out = drawn,
    };
    hn_fig_iso_data iso = iso_data();
    hn_fig_max_errors_data me = max_errors_data();
    hn_fig_scores_data sc = scores_data();
    estimated_figure figs[] = {
        {"corridor", hn_fig_corridor_fn, &cor, &cor.estimated},
        {"bars", hn_fig_bars_fn, &bars, &bars.estimated},
        {"iso", hn_fig_iso_fn, &iso, &iso.estimated},
        {"max_errors", hn_fig_max_errors_fn, &me, &me.estimated},
        {"eps", hn_fig_eps_fn, &sc, &sc.estimated},
        {"norm_scores", hn_fig_norm_scores_fn, &sc, &sc.estimated},
    };
    for (size_t f = 0; f < sizeof figs / sizeof figs[0]; f++) {
        double py[2];
        int amber[2];
        for (int est = 1; est >= 0; est--) {
            char name[64];
            snprintf(name, sizeof name, "estimated_%s_%d.png", figs[f].name, est);
            *figs[f].estimated = est;
            memset(drawn, 0, sizeof drawn);
            image im = render(name, 8.0, 5.0, figs[f].fn, figs[f].data);
            amber[est] = count_color(&im, 0, 0, im.w / im.px_per_pt, 60, HN_COLOR_ESTIMATE);
            if (estimate_note_shown(&im) != est)
                fail_msg("%s, estimated = %d: the note is %s (%d amber pixels)", figs[f].name, est,
                         est ? "missing" : "shown", amber[est]);
            assert_true(synthetic_marker_shown(&im)); /* the other marker stays */
            assert_true(drawn[0].laid_out);
            py[est] = drawn[0].py;
            cairo_surface_destroy(im.s);
        }
        print_message("  %-11s amber pixels: %d with the note, %d without; panel top %.1f vs "
                      "%.1f pt\n",
                      figs[f].name, amber[1], amber[0], py[1], py[0]);
        assert_int_equal(amber[0], 0);
        assert_true(py[1] > py[0] + HN_FONT_LEGEND); /* the note's line(s) come first */
    }
}

/* ---- every figure in one PDF ---------------------------------------------- */
static void test_pdf_all_figures(void **state)
{
    (void)state;
    hn_fig_title_data ti = title_data();
    hn_fig_torque_data tq = torque_data();
    hn_fig_damping_data dm = damping_data();
    hn_fig_input_data in = input_data();
    hn_fig_motion_data mo = motion_data(0), mo2 = motion_data(1);
    hn_fig_injury_data ij = injury_data();
    hn_fig_iso_data iso = iso_data();
    hn_fig_scores_data sc = scores_data();
    hn_fig_max_errors_data me = max_errors_data();
    hn_fig_table_data tb = table_data();
    hn_fig_sensitivity_data se = sensitivity_data();
    struct {
        hn_figure_fn fn;
        void *data;
    } pages[] = {
        {hn_fig_title_fn, &ti},       {hn_fig_torque_fn, &tq},      {hn_fig_damping_fn, &dm},
        {hn_fig_input_fn, &in},       {hn_fig_motion_fn, &mo},      {hn_fig_motion_fn, &mo2},
        {hn_fig_injury_fn, &ij},      {hn_fig_iso_fn, &iso},        {hn_fig_max_errors_fn, &me},
        {hn_fig_eps_fn, &sc},         {hn_fig_norm_scores_fn, &sc}, {hn_fig_table_fn, &tb},
        {hn_fig_sensitivity_fn, &se},
    };
    const int npages = (int)(sizeof pages / sizeof pages[0]);
    char p[512], out[16384];
    path_of(p, sizeof p, "figures.pdf");
    hn_pdf *pdf;
    assert_int_equal(hn_pdf_begin(p, &pdf), HN_OK);
    for (int i = 0; i < npages; i++)
        if (hn_pdf_figure(pdf, pages[i].fn, pages[i].data) != HN_OK)
            fail_msg("page %d: %s", i + 1, hn_last_error());
    if (hn_pdf_end(pdf) != HN_OK)
        fail_msg("end: %s", hn_last_error());

    assert_int_equal(hn_test_pdf_pages(p), npages);
    char prefix[600];
    snprintf(prefix, sizeof prefix, "%s/allpage", dir);
    assert_int_equal(hn_test_run(out, sizeof out, "pdftoppm -png -r 20 '%s' '%s'", p, prefix), 0);
    for (int i = 1; i <= npages; i++) {
        char png[700];
        snprintf(png, sizeof png, "%s-%02d.png", prefix, i);
        if (!hn_test_exists(png))
            fail_msg("pdftoppm did not render page %d (%s)", i, png);
    }
    /* text markers: the input page says SYNTHETIC, the torque page "estimate" */
    assert_int_equal(hn_test_run(out, sizeof out, "pdftotext -f 4 -l 4 '%s' -", p), 0);
    assert_non_null(strstr(out, "SYNTHETIC"));
    assert_int_equal(hn_test_run(out, sizeof out, "pdftotext -f 2 -l 2 '%s' -", p), 0);
    assert_non_null(strstr(out, "estimate"));
    assert_non_null(strstr(out, "RoM"));
    /* the title page lists every parameter with its tag, the version and the date */
    assert_int_equal(hn_test_run(out, sizeof out, "pdftotext -raw -f 1 -l 1 '%s' -", p), 0);
    assert_non_null(strstr(out, hn_version()));
    assert_non_null(strstr(out, "2024-01-01"));
    assert_non_null(strstr(out, "<not measured>")); /* escaped, shown literally */
    const char *names[] = {"anthropometry.stature_cm", "head.mass_kg", "neck.arc_radius_mm",
                           "stiffness.stop_torque_Nm", "cases[4].stiffness_scale"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        if (!strstr(out, names[i]))
            fail_msg("title page lacks %s", names[i]);
    /* every parameter: its name, then its value (the first characters; long
     * tables are cut) on the same row */
    int rows = 0;
    for (int i = 0; i < model->nparam; i++) {
        char needle[200];
        snprintf(needle, sizeof needle, "%s %.10s", model->params[i].name, model->params[i].value);
        if (strstr(out, needle))
            rows++;
        else
            print_message("  title page: no row '%s'\n", needle);
    }
    assert_int_equal(rows, model->nparam);
    assert_int_equal(model->nparam, 75); /* 72 of the neck, 3 Nkm intercepts */
}

static int setup(void **state)
{
    hn_test_dir_setup(state);
    if (hn_model_load("models/female35.yaml", &model) ||
        hn_input_load("models/inputs/jari_synthetic_t1.csv", &input)) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    if (hn_sim_create(model, 3, &sim3) || hn_sim_run(sim3) || hn_sim_create(model, 4, &sim4) ||
        hn_sim_run(sim4)) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    hn_sim_free(sim3);
    hn_sim_free(sim4);
    hn_input_free(input);
    hn_model_free(model);
    hn_test_dir_teardown(state);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torque_png),
        cmocka_unit_test(test_torque_levels_png),
        cmocka_unit_test(test_damping_png),
        cmocka_unit_test(test_corridor_beyond_its_window_png),
        cmocka_unit_test(test_input_png),
        cmocka_unit_test(test_motion_png),
        cmocka_unit_test(test_injury_png),
        cmocka_unit_test(test_iso_png),
        cmocka_unit_test(test_bar_wrappers_png),
        cmocka_unit_test(test_pages_png),
        cmocka_unit_test(test_estimated_note_png),
        cmocka_unit_test(test_pdf_all_figures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
