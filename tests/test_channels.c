/*
 * test_channels.c - the output-channel table (model/channels.h): its rows
 * are consistent, names resolve to their rows, the M -> S map has docs/model.md §1's
 * signs, and a simulation's columns are the table expanded in order.
 */
#include "testutil.h"
#include "assess/metrics.h"
#include "model/channels.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void test_rows_are_consistent(void **state)
{
    (void)state;
    for (int id = 0; id < HN_CH_COUNT; id++) {
        const hn_channel_info *c = hn_channel_get((hn_channel_id)id);
        assert_non_null(c);
        assert_int_equal(c->id, id);
        assert_true(c->label[0] && c->short_label[0] && c->convention[0]);
        /* a name ends with its unit, except a dimensionless one */
        size_t n = strlen(c->name), u = strlen(c->unit);
        if (strcmp(c->unit, "1")) {
            assert_true(n > u + 1);
            assert_int_equal(c->name[n - u - 1], '_');
            assert_string_equal(c->name + n - u, c->unit);
        }
        /* per-joint rows, and only they, have a place for the joint */
        int has_slot = strstr(c->name, "%s") != NULL;
        assert_int_equal(has_slot, (c->flags & HN_CH_PER_JOINT) != 0);
        assert_int_equal(strstr(c->label, "%s") != NULL, has_slot);
        assert_true(has_slot ? hn_channel_name(c->id) == NULL : hn_channel_name(c->id) == c->name);
        /* names are unique and find their own row */
        char name[64], joint[16];
        hn_channel_name_of(c->id, "c4c5", name, sizeof name);
        assert_ptr_equal(hn_channel_lookup(name, joint, sizeof joint), c);
        assert_string_equal(joint, has_slot ? "c4c5" : "");
    }
    assert_null(hn_channel_get(HN_CH_COUNT));
    assert_null(hn_channel_lookup("neck_x_mm", NULL, 0));
    assert_null(hn_channel_lookup("c3c5_deg", NULL, 0)); /* C3 and C5 are no joint */
    assert_non_null(hn_channel_lookup("c7t1_deg", NULL, 0));
    assert_string_equal(hn_channel_name(HN_CH_TIME), HN_TIME_COLUMN);
}

/* docs/model.md §1: x_S = x_M, z_S = -z_M, θ_S = -θ_M, and back again. */
static void test_frame_map(void **state)
{
    (void)state;
    assert_true(hn_frame_s_from_m(HN_AXIS_X, 2.5) == 2.5);
    assert_true(hn_frame_s_from_m(HN_AXIS_Z, 2.5) == -2.5);
    assert_true(hn_frame_s_from_m(HN_AXIS_PITCH, -0.3) == 0.3);
    assert_true(hn_frame_s_from_m(HN_AXIS_NONE, -7.0) == -7.0);
    for (int a = HN_AXIS_NONE; a <= HN_AXIS_PITCH; a++)
        assert_true(hn_frame_s_from_m((hn_axis)a, hn_frame_s_from_m((hn_axis)a, 1.25)) == 1.25);
    /* the rows: positions and accelerations along z and every angle flip */
    assert_int_equal(hn_channel_get(HN_CH_HEAD_Z)->axis, HN_AXIS_Z);
    assert_int_equal(hn_channel_get(HN_CH_HEAD_REL_T1)->axis, HN_AXIS_PITCH);
    assert_int_equal(hn_channel_get(HN_CH_JOINT_ANGLE)->axis, HN_AXIS_PITCH);
    assert_int_equal(hn_channel_get(HN_CH_HEAD_X)->axis, HN_AXIS_X);
}

static void test_score_channels_and_flags(void **state)
{
    (void)state;
    /* assess/metrics.h numbers the paper's four channels; the table agrees */
    assert_string_equal(hn_score_channel(HN_SCORE_HEAD_X), "head_x_mm");
    assert_string_equal(hn_score_channel(HN_SCORE_HEAD_Z), "head_z_mm");
    assert_string_equal(hn_score_channel(HN_SCORE_HEAD_THETA), "head_theta_deg");
    assert_string_equal(hn_score_channel(HN_SCORE_HEAD_REL_T1), "head_rel_t1_deg");
    assert_null(hn_score_channel(HN_SCORE_N));
    /* T1's own channels are the prescribed input */
    int t1 = 0;
    for (int id = 0; id < HN_CH_COUNT; id++)
        t1 += (hn_channel_get((hn_channel_id)id)->flags & HN_CH_T1_INPUT) != 0;
    assert_int_equal(t1, 4); /* t1_x, t1_z, t1_theta, t1_ax */
    assert_true(hn_channel_get(HN_CH_T1_AX)->flags & HN_CH_T1_INPUT);
    assert_false(hn_channel_get(HN_CH_HEAD_X)->flags & HN_CH_T1_INPUT);
}

/* Every row states its filter class (docs/model.md §10.4): a filtered
 * channel carries "_cfc<N>_" in its name and the class's source, every other
 * is "none"; the raw loads stay unfiltered beside their filtered copies. */
static void test_filter_classes(void **state)
{
    (void)state;
    int filtered = 0;
    for (int id = 0; id < HN_CH_COUNT; id++) {
        const hn_channel_info *c = hn_channel_get((hn_channel_id)id);
        char tag[32], text[32];
        snprintf(tag, sizeof tag, "_cfc%d_", c->cfc);
        hn_channel_filter_text(c, text, sizeof text);
        if (c->cfc == HN_CFC_NONE) {
            assert_null(strstr(c->name, "_cfc"));
            assert_string_equal(c->cfc_source, "");
            assert_string_equal(text, "none");
        } else {
            filtered++;
            if (!strstr(c->name, tag))
                fail_msg("%s: class %d not in its name", c->name, c->cfc);
            assert_true(c->cfc_source[0] != '\0');
            assert_true(c->cfc == 60 || c->cfc == 600 || c->cfc == 1000);
            assert_non_null(strstr(text, "CFC"));
        }
    }
    assert_int_equal(filtered, 2 + 3 + 3); /* NIC's accelerations, the loads, the load cell's */
    assert_int_equal(hn_channel_get(HN_CH_UPPER_NECK_FX)->cfc, HN_CFC_NONE);
    assert_int_equal(hn_channel_get(HN_CH_UPPER_NECK_FX_CFC1000)->cfc, 1000);
    assert_int_equal(hn_channel_get(HN_CH_UPPER_NECK_MY_CFC600)->cfc, 600);
    assert_int_equal(hn_channel_get(HN_CH_HEAD_AX_HEAD_CFC60)->cfc, 60);
}

static void check_name(const char *name, int ok, const char *message)
{
    hn_status st = hn_channel_check(name, "f.csv");
    if ((st == HN_OK) != ok)
        fail_msg("'%s': %s", name, hn_last_error());
    if (message && !strstr(hn_last_error(), message))
        fail_msg("'%s': message '%s' lacks '%s'", name, hn_last_error(), message);
}

static void test_check(void **state)
{
    (void)state;
    check_name("head_x_mm", 1, NULL);
    check_name("c2c3_deg", 1, NULL);
    check_name("c7t1_damper_Nm", 1, NULL);
    check_name("upper_neck_fx_N", 1, NULL);
    check_name("head_x_cm", 0, "has units 'cm'; expected head_x_mm");
    check_name("c2c3_rad", 0, "expected c2c3_deg");
    check_name("c2c3_spring_Ncm", 0, "expected c2c3_spring_Nm");
    check_name("neck_x_mm", 0, "unknown channel 'neck_x_mm'");
    /* a criterion is a known channel without corridors: said so (it read
     * "unknown channel", though `headneck channels` lists it) */
    check_name("nic_m2ps2", 0, "channel 'nic_m2ps2' takes no corridor (`headneck channels` marks");
    check_name(HN_TIME_COLUMN, 0, "channel 'time_ms' takes no corridor");
}

static void test_joint_names(void **state)
{
    (void)state;
    char out[32];
    assert_true(hn_joint_display_name("c2c3", out, sizeof out));
    assert_string_equal(out, "C2–C3");
    assert_true(hn_joint_display_name("c0c1", out, sizeof out));
    assert_string_equal(out, "C0–C1");
    assert_true(hn_joint_display_name("c7t1", out, sizeof out));
    assert_string_equal(out, "C7–T1");
    assert_false(hn_joint_display_name("c2", out, sizeof out));
    assert_false(hn_joint_display_name("head", out, sizeof out));
    assert_false(hn_joint_display_name("c2c4", out, sizeof out));
}

/* A simulation writes the table's rows in order, per-joint rows top joint
 * first, and its joint angles (M's flexion in S's sign) add up to the head's
 * angle relative to T1. */
static void test_simulation_columns(void **state)
{
    (void)state;
    hn_model *m;
    assert_int_equal(hn_model_load(HN_SOURCE_DIR "/models/female35.yaml", &m), HN_OK);
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, 3, &s), HN_OK);
    assert_int_equal(hn_sim_set_duration(s, 0.020), HN_OK);
    if (hn_sim_run(s) != HN_OK)
        fail_msg("%s", hn_last_error());
    int k = 0, nj = hn_model_joint_count(m);
    for (int id = 0; id < HN_CH_COUNT; id++) {
        const hn_channel_info *c = hn_channel_get((hn_channel_id)id);
        int per_joint = (c->flags & HN_CH_PER_JOINT) != 0;
        if (c->flags & (HN_CH_COSIM | HN_CH_LOAD_CELL | HN_CH_CONTROL | HN_CH_RESTRAINT)) {
            /* cosim's; the load cell's and the restraint's, unasked; the controller's
             * (female35: no control) */
            assert_null(hn_sim_channel(s, c->name));
            continue;
        }
        for (int j = 0; j < (per_joint ? nj : 1); j++) {
            char name[64];
            hn_channel_name_of(c->id, per_joint ? hn_model_joint_name(m, nj - 1 - j) : NULL, name,
                               sizeof name);
            assert_string_equal(hn_sim_channel_name(s, k), name);
            k++;
        }
    }
    assert_int_equal(hn_sim_channel_count(s), k);
    /* 9 kinematic, 3 per joint, 17 loads, accelerations and criteria (docs/model.md §8, §10) */
    assert_int_equal(k, 9 + 3 * 8 + 17);
    /* the joints' angles sum to head rel. T1 (a planar chain), in S's sign */
    size_t last = hn_sim_row_count(s) - 1;
    double sum = 0;
    for (int j = 0; j < nj; j++) {
        char name[64];
        sum += hn_sim_channel(s, hn_channel_name_of(HN_CH_JOINT_ANGLE, hn_model_joint_name(m, j),
                                                    name, sizeof name))[last];
    }
    const double *rel = hn_sim_channel(s, hn_channel_name(HN_CH_HEAD_REL_T1));
    /* joint angles are from the neutral posture, head rel. T1 from t = 0: they
     * differ by the settled posture, 8° of flexion, -8° in S (extension +) */
    assert_near(sum - rel[last], -8.0, 1e-6);
    hn_sim_free(s);
    hn_model_free(m);
}

/* `headneck channels MODEL` lists the columns a simulation of it writes,
 * one line each, with the upper-neck moment's J211 convention. */
static void test_channels_command(void **state)
{
    (void)state;
    static char out[32768];
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s channels %s/models/female35.yaml", HN_CLI, HN_SOURCE_DIR),
        0);
    int lines = 0;
    for (const char *p = out; (p = strchr(p, '\n')) != NULL; p++)
        lines++;
    /* header, every column, the load cell's three, the controller's three and
     * one per joint, the head restraint's five and cosim's three */
    assert_int_equal(lines, 1 + 9 + 3 * 8 + 17 + 3 + 3 + 8 + 5 + 3);
    assert_non_null(strstr(out, "hr_normal_N"));
    assert_non_null(strstr(out, "upper_neck_fx_cfc1000_N"));
    assert_non_null(strstr(out, "CFC 1000"));
    assert_non_null(strstr(out, "SAE J211-1 class of neck moments"));
    assert_non_null(strstr(out, "t1_load_fz_N"));
    assert_non_null(strstr(out, "cosim"));
    assert_non_null(strstr(out, "c7t1_damper_Nm"));
    assert_non_null(strstr(out, "upper_neck_my_Nm"));
    assert_non_null(strstr(out, "My > 0 flexion"));
    assert_int_equal(hn_test_run(out, sizeof out, "%s channels --bogus", HN_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s channels /nonexistent.yaml", HN_CLI), 1);
    assert_non_null(strstr(out, "/nonexistent.yaml"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_are_consistent),
        cmocka_unit_test(test_frame_map),
        cmocka_unit_test(test_score_channels_and_flags),
        cmocka_unit_test(test_filter_classes),
        cmocka_unit_test(test_check),
        cmocka_unit_test(test_joint_names),
        cmocka_unit_test(test_simulation_columns),
        cmocka_unit_test(test_channels_command),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
