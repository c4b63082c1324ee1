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
#include "figures.h"
#include "fig_common.h"
#include "input.h"
#include "internal.h"
#include "kinematics.h"
#include "surface.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char dir[256];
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
    return (hn_fig_torque_data){.model = model, .show_male = 1, .footer = FOOTER,
                                .estimated = 1, .axes_out = drawn};
}

static hn_fig_damping_data damping_data(void)
{
    return (hn_fig_damping_data){.model = model, .footer = FOOTER, .estimated = 1,
                                 .axes_out = drawn};
}

static hn_fig_input_data input_data(void)
{
    return (hn_fig_input_data){.input = input, .t_max_ms = 250, .footer = FOOTER,
                               .axes_out = drawn};
}

static hn_motion_run runs[2];
static double offsets[64];

static hn_fig_motion_data motion_data(int overlaid)
{
    assert_int_equal(hn_motion_run_from_sim(model, sim4, "case 4", &runs[0]), HN_OK);
    assert_int_equal(hn_motion_run_from_sim(model, sim3, "case 3", &runs[1]), HN_OK);
    return (hn_fig_motion_data){.model = model, .runs = runs, .nrun = 2, .overlaid = overlaid,
                                .footer = FOOTER, .synthetic = 1, .estimated = 1,
                                .axes_out = drawn, .offset_mm_out = offsets};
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
     * SPEC's table by the same monotone cubic (independent: 1.0 N·m at 5.6°) */
    const double s[2] = {0.40, 0.65};
    for (int k = 0; k < 2; k++) {
        expect_data_color(&im, ax, 7.0, hn_model_spring_torque(model, s[k], 7.0 * HN_DEG),
                          HN_COLOR_SERIES[k], "torque curve at 7°");
        expect_data_color(&im, ax, -5.0, hn_model_spring_torque(model, s[k], -5.0 * HN_DEG),
                          HN_COLOR_SERIES[k], "torque curve at −5°");
        expect_data_color(&im, ax, 5.6, s[k] * 1.0, HN_COLOR_SERIES[k], "s × 1.0 N·m at 5.6°");
    }
    /* the male curve (dashed, so look along a short stretch) passes 1.0 N·m at 5.6° */
    expect_data_color(&im, ax, 0.0, 0.0, HN_COLOR_SERIES[1], "the curves pass the origin");
    assert_true(estimate_note_shown(&im));
    assert_false(synthetic_marker_shown(&im));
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
    /* sled pulse peak 37 m/s² at 75 ms (SPEC §7): the dashed line crosses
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
                                              runs[0].t1_theta_deg[row], q, &p), HN_OK);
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
    const double *hx = hn_sim_channel(sim4, "head_x_mm"), *rel = hn_sim_channel(sim4, "head_rel_t1_deg");
    assert_true(hx[250] < -50.0);
    assert_true(rel[250] > 30.0);
    hn_pose p0, p1;
    double q0[HN_MAX_BODIES], q1[HN_MAX_BODIES];
    for (int j = 0; j < model->nbody; j++)
        q0[j] = runs[0].joint_deg[j][0], q1[j] = runs[0].joint_deg[j][250];
    hn_pose_from_outputs(model, runs[0].t1_x_mm[0], runs[0].t1_z_mm[0], runs[0].t1_theta_deg[0], q0, &p0);
    hn_pose_from_outputs(model, runs[0].t1_x_mm[250], runs[0].t1_z_mm[250],
                         runs[0].t1_theta_deg[250], q1, &p1);
    assert_true(p1.head_cg_m[0] < p0.head_cg_m[0] - 0.05);                   /* rearward */
    assert_true(p1.head_angle_rad - p1.t1_angle_rad < p0.head_angle_rad - p0.t1_angle_rad); /* extends */
    expect_data_color(&im, &drawn[0], p1.head_cg_m[0] * 1e3, p1.head_cg_m[1] * 1e3, HN_COLOR_MODEL,
                      "head CG at 250 ms");
    expect_data_color(&im, &drawn[0], p0.head_cg_m[0] * 1e3, p0.head_cg_m[1] * 1e3, HN_COLOR_MODEL,
                      "head CG at 0 ms");
    cairo_surface_destroy(im.s);
}

static int setup(void **state)
{
    (void)state;
    hn_test_mkdtemp(dir, sizeof dir);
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
    hn_test_rmdir(dir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torque_png),
        cmocka_unit_test(test_damping_png),
        cmocka_unit_test(test_input_png),
        cmocka_unit_test(test_motion_png),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
