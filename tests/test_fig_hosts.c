/*
 * test_fig_hosts.c - the embedding hosts' report pages (reports/fig_hosts.h)
 * from hand-made host files: which pages a folder gives, the host's T1 turned
 * into the channels' convention (relative to t = 0, extension positive),
 * the co-simulations' differences from the monolithic run (hand values), the
 * figures drawn, and clear errors for a folder without host files or a
 * MuJoCo run without its reference.
 */
#include "testutil.h"
#include "reports/fig_hosts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */

static void write_file(const char *name, const char *text)
{
    char path[400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    hn_test_write(path, text);
}

#define CHANNELS                                                                                   \
    "time_ms,t1_x_mm,t1_z_mm,t1_theta_deg,head_rel_t1_deg,t1_load_fx_N,t1_load_fz_N,t1_load_my_Nm\n"

static void write_hosts(void)
{
    /* the MuJoCo host: T1 starts 27 mm ahead of the sled and pitched -0.5°
     * (flexion +), then moves back 3 mm and extends by 2° */
    write_file("mujoco_host.csv",
               "# host: MuJoCo (test)\n"
               "time_ms,t1_x_rel_sled_mm,t1_pitch_deg,load_fx_N,load_fz_N,load_my_Nm,"
               "head_rel_t1_deg,upper_neck_fx_N,upper_neck_fz_N,upper_neck_my_Nm\n"
               "0,27,-0.5,-6,-40,-0.5,0,0,0,0\n"
               "1,25,-1.5,-50,-60,-3,5,1,1,1\n"
               "2,24,-2.5,-30,-45,-2,9,1,1,1\n");
    write_file("mujoco_prescribed.csv", "# case: 3\n# loadcase: lc.yaml\n# input: in.csv\n" CHANNELS
                                        "0,0,0,0,0,-6,-40,-0.5\n"
                                        "1,-2,0,1,3,-40,-70,-2\n"
                                        "2,-5,0,3,7,-35,-50,-1\n");
    write_file("simbody_steps.csv",
               "step_ms,max_diff_head_rel_t1_deg,max_diff_t1_theta_deg,max_diff_t1_load_N,"
               "max_diff_t1_load_my_Nm,peak_load_N,wall_s\n"
               "0.5,0.01,0.005,0.3,0.02,100,1\n"
               "1,0.02,0.01,0.6,0.04,100,0.5\n");
    write_file("simbody_monolithic.csv", "# model: m.yaml, case 3\n" CHANNELS "0,0,0,0,0,0,-40,0\n"
                                         "1,-1,0,1,2,-30,-50,-1\n"
                                         "2,-2,0,2,4,-20,-60,-2\n");
    write_file("simbody_cosim_0.5ms.csv", CHANNELS "0,0,0,0,0,0,-40,0\n"
                                                   "1,-1,0,1,2.01,-30,-50,-1\n"
                                                   "2,-2,0,2,4.01,-20,-60.3,-2\n");
    write_file("simbody_cosim_1ms.csv", CHANNELS "0,0,0,0,0,0,-40,0\n"
                                                 "1,-1,0,1,2.02,-30.6,-50,-1\n"
                                                 "2,-2,0,2,4.02,-20,-60.6,-2\n");
}

static void test_pages_from_a_hosts_folder(void **state)
{
    (void)state;
    write_hosts();
    hn_report_hosts *h;
    if (hn_report_hosts_load(dir, &h) != HN_OK)
        fail_msg("%s", hn_last_error());
    /* the runs are of m.yaml (simbody_monolithic.csv's header): another
     * model's report refuses them, naming the file (the active neck's host
     * runs read as female35's) */
    assert_int_equal(hn_report_hosts_check_model(h, dir, "models/m.yaml"), HN_OK);
    assert_int_equal(hn_report_hosts_check_model(h, dir, "models/female35.yaml"), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "simbody_monolithic.csv: a run of m.yaml, not of the "
                                            "report's model models/female35.yaml"));
    hn_report_extra_page pages[4];
    assert_int_equal(hn_report_hosts_pages(h, pages, 4), 2);
    assert_string_equal(pages[0].name, "mujoco_host");
    assert_string_equal(pages[1].name, "simbody_host");
    assert_string_equal(pages[0].cases, "case 3");
    assert_string_equal(pages[1].cases, "case 3");
    assert_non_null(strstr(pages[0].sources, "SYNTHETIC"));
    assert_int_equal(pages[0].set, -1);

    /* the host's T1 as the channels report it: from t = 0, S's signs */
    const hn_fig_host_data *mj = pages[0].data;
    assert_int_equal(mj->nseries, 2);
    const hn_host_series *s = &mj->series[0];
    assert_int_equal(s->n, 3);
    assert_near(s->t1_x_mm[2], -3.0, 1e-12);     /* 24 - 27 */
    assert_near(s->t1_theta_deg[2], 2.0, 1e-12); /* -(−2.5 − (−0.5)): extension */
    assert_near(s->load_fz_N[1], -60.0, 0.0);
    assert_near(mj->series[1].head_rel_t1_deg[2], 7.0, 0.0);
    /* the records end at their largest values: no peaks (they read "Peak head
     * angle rel. T1: 9.0° at 2 ms") */
    if (!strstr(mj->note, "Largest head angle rel. T1: ≥ 9.0° (still rising at 2 ms) in the "
                          "humanoid, ≥ 7.0° (still rising at 2 ms) prescribed"))
        fail_msg("%s", mj->note);

    /* the Simbody page: the differences by hand, the table, the order */
    const hn_fig_host_steps_data *sb = pages[1].data;
    assert_int_equal(sb->nseries, 3); /* monolithic, 1 ms, 0.5 ms */
    assert_string_equal(sb->series[1].label, "C ABI, step 1 ms");
    assert_near(sb->diff_rel_deg[0][2], 0.02, 1e-12);
    assert_near(sb->diff_load_N[0][1], 0.6, 1e-12);
    assert_near(sb->diff_load_N[1][2], 0.3, 1e-12);
    assert_near(sb->diff_rel_deg[1][1], 0.01, 1e-12);
    assert_int_equal(sb->nrow, 3);
    assert_string_equal(sb->cell[6 + 1], "0.0100 °");
    assert_non_null(strstr(sb->note, "order 1.00"));
    assert_null(strstr(sb->note, "no longer fall")); /* they fall at every step here */
    if (!strstr(sb->note, "largest head angle rel. T1 ≥ 4.0° (still rising at 2 ms)"))
        fail_msg("%s", sb->note);

    /* both draw */
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 842, 595);
    cairo_t *cr = cairo_create(surf);
    assert_int_equal(pages[0].fn(cr, 842, 595, pages[0].data), HN_OK);
    assert_int_equal(pages[1].fn(cr, 842, 595, pages[1].data), HN_OK);
    assert_int_equal(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
    hn_report_hosts_free(h);
}

/* Differences that stop falling below some step are said so: the order of
 * the two largest steps was said of them all (0.1 ms gave twice 0.2 ms's). */
static void test_simbody_floor_is_said(void **state)
{
    (void)state;
    write_hosts();
    write_file("simbody_steps.csv",
               "step_ms,max_diff_head_rel_t1_deg,max_diff_t1_theta_deg,max_diff_t1_load_N,"
               "max_diff_t1_load_my_Nm,peak_load_N,wall_s\n"
               "0.2,0.015,0.005,0.3,0.02,100,1\n"
               "0.5,0.01,0.005,0.3,0.02,100,1\n"
               "1,0.02,0.01,0.6,0.04,100,0.5\n");
    write_file("simbody_cosim_0.2ms.csv", CHANNELS "0,0,0,0,0,0,-40,0\n"
                                                   "1,-1,0,1,2.015,-30,-50,-1\n"
                                                   "2,-2,0,2,4.01,-20,-60.3,-2\n");
    hn_report_hosts *h;
    if (hn_report_hosts_load(dir, &h) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_report_extra_page pages[4];
    assert_int_equal(hn_report_hosts_pages(h, pages, 4), 2);
    const hn_fig_host_steps_data *sb = pages[1].data;
    if (!strstr(sb->note, "order 1.00 between the two largest steps") ||
        !strstr(sb->note, "down to 0.5 ms; below it they no longer fall (0.015° at 0.2 ms "
                          "against 0.01° at 0.5 ms)"))
        fail_msg("%s", sb->note);
    hn_report_hosts_free(h);
    char path[400];
    snprintf(path, sizeof path, "%s/simbody_cosim_0.2ms.csv", dir);
    remove(path);
    write_hosts();
}

static void test_errors_name_the_files(void **state)
{
    (void)state;
    char empty[64];
    hn_test_mkdtemp(empty, sizeof empty);
    hn_report_hosts *h = NULL;
    assert_int_equal(hn_report_hosts_load(empty, &h), HN_ERR_IO);
    assert_null(h);
    assert_non_null(strstr(hn_last_error(), "no host files"));
    /* a MuJoCo run without the prescribed reference */
    char path[128];
    snprintf(path, sizeof path, "%s/mujoco_host.csv", empty);
    hn_test_write(path, "time_ms,t1_x_rel_sled_mm,t1_pitch_deg,load_fx_N,load_fz_N,load_my_Nm,"
                        "head_rel_t1_deg\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
    assert_int_equal(hn_report_hosts_load(empty, &h), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "mujoco_prescribed.csv: missing"));
    /* a file without its columns */
    hn_test_write(path, "time_ms,x\n0,0\n1,1\n");
    assert_int_equal(hn_report_hosts_load(empty, &h), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "no column 't1_x_rel_sled_mm'"));
    hn_test_rmdir(empty);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pages_from_a_hosts_folder),
        cmocka_unit_test(test_simbody_floor_is_said),
        cmocka_unit_test(test_errors_name_the_files),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
