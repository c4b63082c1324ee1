/* test_model.c - loading models/female35.yaml and load case files, and
 * rejecting each kind of bad file with file:line: field (model.c, loadcase.c). */
#include "testutil.h"
#include "model/injury.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FEMALE35 HN_SOURCE_DIR "/models/female35.yaml"
#define JARI HN_SOURCE_DIR "/models/loadcases/jari_synthetic.yaml"

static char *const dir = hn_test_dir; /* testutil.h */
static char *female35_text;           /* the real model file: the base of every bad variant */

static int setup(void **state)
{
    hn_test_dir_setup(state);
    female35_text = hn_test_read_text(FEMALE35);
    return female35_text ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    hn_test_dir_teardown(state);
    free(female35_text);
    return 0;
}

static const hn_param *param(const hn_model *m, const char *name)
{
    for (int i = 0; i < m->nparam; i++)
        if (strcmp(m->params[i].name, name) == 0)
            return &m->params[i];
    return NULL;
}

static void test_female35_loads_in_si(void **state)
{
    (void)state;
    hn_model *m = NULL;
    if (hn_model_load(FEMALE35, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_string_equal(hn_model_name(m), "female35");
    assert_int_equal(hn_model_body_count(m), 8);
    assert_int_equal(hn_model_joint_count(m), 8);
    assert_string_equal(hn_model_joint_name(m, 0), "c7t1");
    assert_string_equal(hn_model_joint_name(m, 7), "c0c1");
    assert_null(hn_model_joint_name(m, 8));
    assert_string_equal(m->body[6].name, "C1");

    /* head 3.47 kg (P); C1 mass 0.663 · 14.5/101.0 = 0.0951832 kg (D);
     * C3..C7 0.663 · 14.4/101.0 = 0.0945267 kg */
    assert_near(m->body[7].mass_kg, 3.47, 1e-12);
    assert_near(m->body[6].mass_kg, 0.09518, 1e-5);
    assert_near(m->body[0].mass_kg, 0.0945267, 1e-7);
    double total = 0.0;
    for (int k = 0; k < 7; k++)
        total += m->body[k].mass_kg;
    assert_near(total, 0.663, 1e-12);
    /* C1 inertia m(3r² + h²)/12 = 0.0951832 · (3 · 0.0492² + 0.0145²)/12
     * = 0.0951832 · 0.00747217/12 = 5.9269e-5 kg·m² */
    assert_near(m->body[6].pitch_inertia_kgm2, 5.9269e-5, 1e-9);
    assert_near(m->body[6].radius_m, 0.0492, 1e-15);
    assert_near(m->body[7].pitch_inertia_kgm2, 0.0157, 1e-15);
    assert_near(m->body[7].com_m[0], 0.012, 1e-15);
    assert_near(m->body[7].com_m[1], 0.033, 1e-15);
    /* OC at z = 20 + sqrt(100.1816² - 25²) = 117.012 mm (see test_geometry) */
    assert_near(m->oc_in_t1_m[1], 0.117012, 1e-6);
    assert_near(m->t1_accelerometer_m[0], -0.060, 1e-15);
    assert_near(m->gravity_mps2, 9.81, 1e-15);
    assert_near(m->rom_flexion_rad, 7.0 * HN_PI / 180.0, 1e-15);
    assert_near(m->rom_extension_rad, -7.5 * HN_PI / 180.0, 1e-15);
    /* the end stop (docs/model.md §4, revised): 5 N·m at 3° past the RoM, cubic, α 0.2 s/rad */
    assert_near(m->stop.torque_Nm, 5.0, 0.0);
    assert_near(m->stop.depth_rad, 3.0 * HN_PI / 180.0, 1e-15);
    assert_near(m->stop.exponent, 3.0, 0.0);
    assert_near(m->stop.dissipation_s_per_rad, 0.2, 0.0);
    assert_int_equal(param(m, "stiffness.stop_torque_Nm")->tag, 'E');
    assert_int_equal(param(m, "stiffness.stop_dissipation_s_per_rad")->tag, 'E');

    /* cases (docs/model.md §5) */
    assert_int_equal(hn_model_case_count(m), 5);
    for (int i = 0; i < 5; i++)
        assert_int_equal(hn_model_case_number(m, i), i + 1);
    assert_near(hn_model_find_case(m, 5)->stiffness_scale, 0.40, 1e-15);
    assert_near(hn_model_find_case(m, 1)->stiffness_scale, 0.65, 1e-15);
    assert_near(hn_model_find_case(m, 3)->initial_flexion_rad, 8.0 * HN_PI / 180.0, 1e-15);
    assert_near(hn_model_find_case(m, 4)->initial_flexion_rad, 0.2792527, 1e-7); /* 16° */
    assert_null(hn_model_find_case(m, 6));

    /* damping of case 3 (c0 0.3, c_max 2.0, c_late 1.0): flat c0 to 80 ms,
     * the monotone cubic from (80, 0.3) to (120, 2.0) has zero end slopes, so
     * at 100 ms (midway) it is exactly (0.3 + 2.0)/2 = 1.15 */
    double c;
    c = hn_force_damping(m, 3, 0, 1.0, 0.0);
    assert_near(c, 0.3, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.060);
    assert_near(c, 0.3, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.100);
    assert_true(c > 0.3 && c < 2.0);
    assert_near(c, 1.15, 1e-12);
    c = hn_force_damping(m, 3, 0, 1.0, 0.135);
    assert_near(c, 2.0, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.180);
    assert_near(c, 1.0, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.250); /* held afterwards */
    assert_near(c, 1.0, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 1.0);
    assert_near(c, 1.0, 1e-15);
    assert_true(isnan(hn_force_damping(m, 9, 0, 1.0, 0.1)));
    /* the five functions differ (docs/model.md §5): their values at 130 ms are c_max */
    double seen[5];
    for (int i = 0; i < 5; i++) {
        seen[i] = hn_force_damping(m, i + 1, 0, 1.0, 0.130);
        for (int j = 0; j < i; j++)
            assert_true(fabs(seen[i] - seen[j]) > 1e-3);
        assert_true(hn_model_find_case(m, i + 1)->damping_estimated);
    }

    /* spring: table point 3.9° → 0.5 N·m, × s = 0.65 → 0.325 N·m; at the
     * table point -8.0°, 0.5° past the extension limit, the stop adds
     * (unscaled) 5 · (0.5/3)³ = 0.0231481 N·m */
    assert_near(-hn_force_spring_torque(m, 0.65, 3.9 * HN_DEG), 0.325, 1e-12);
    assert_near(-hn_force_spring_torque(m, 0.65, -8.0 * HN_DEG), -0.65 * 3.0 - 5.0 / 216.0, 1e-12);
    assert_near(-hn_force_spring_torque(m, 0.65, 0.0), 0.0, 1e-15);

    /* provenance */
    const hn_param *p = param(m, "head.mass_kg");
    assert_non_null(p);
    assert_int_equal(p->tag, 'P');
    assert_string_equal(p->value, "3.47");
    assert_non_null(strstr(m->param_sources + p->source_at, "3.47"));
    assert_int_equal(param(m, "head.pitch_inertia_kgm2")->tag, 'E');
    assert_int_equal(param(m, "stiffness.table_deg_Nm")->tag, 'E');
    assert_int_equal(param(m, "cases[4].stiffness_scale")->tag, 'P');
    assert_int_equal(param(m, "damping_functions[2].c_max_Nms_per_rad")->tag, 'E');
    assert_string_equal(param(m, "t1.c7t1_joint_mm")->value, "[-25, 20]");

    const char *lc = hn_model_default_loadcase(m);
    assert_non_null(lc);
    const char *want = "/models/loadcases/jari_synthetic.yaml";
    assert_true(strlen(lc) > strlen(want) && strcmp(lc + strlen(lc) - strlen(want), want) == 0);
    hn_model_free(m);
}

/* Replace the single occurrence of find in the model text by repl; writes the
 * variant to dir/name; returns the 1-based line where the edit starts. */
static int write_variant(const char *base, const char *name, const char *find, const char *repl,
                         char *path, size_t pathlen)
{
    const char *at = strstr(base, find);
    if (!at)
        fail_msg("%s: '%s' not found in the base file", name, find);
    if (strstr(at + 1, find))
        fail_msg("%s: '%s' occurs more than once in the base file", name, find);
    size_t n = strlen(base) + strlen(repl) + 1;
    char *text = malloc(n);
    assert_non_null(text);
    snprintf(text, n, "%.*s%s%s", (int)(at - base), base, repl, at + strlen(find));
    snprintf(path, pathlen, "%s/%s", dir, name);
    hn_test_write(path, text);
    free(text);
    int line = 1;
    for (const char *p = base; p < at; p++)
        line += *p == '\n';
    return line;
}

typedef struct bad_file {
    const char *name;   /* file name written */
    const char *find;   /* text of the good file to replace (must be unique) */
    const char *repl;   /* replacement */
    const char *needle; /* must appear in the message (field or reason) */
    int at_edit;        /* 1: the message must give the line of the edit */
} bad_file;

static void check_message(const char *name, const char *needle, int line)
{
    const char *msg = hn_last_error();
    const char *f = strstr(msg, name);
    if (!f || f[strlen(name)] != ':' || !(f[strlen(name) + 1] >= '0' && f[strlen(name) + 1] <= '9'))
        fail_msg("%s: message '%s' does not start with the file name and a line", name, msg);
    if (!strstr(msg, needle))
        fail_msg("%s: message '%s' does not contain '%s'", name, msg, needle);
    if (line > 0) {
        char tag[300];
        snprintf(tag, sizeof tag, "%s:%d:", name, line);
        if (!strstr(msg, tag))
            fail_msg("%s: message '%s' does not name line %d", name, msg, line);
    }
}

/* Nkm's intercepts are the model file's (docs/model.md §10.3): female35's
 * D values from the neck-circumference ratio, male50's Schmitt P values; a
 * file without an injury section gets Schmitt's and says so; the run uses
 * its model's unless told otherwise. */
static void test_nkm_intercepts_from_the_file(void **state)
{
    (void)state;
    hn_model *f, *m;
    assert_int_equal(hn_model_load("models/female35.yaml", &f), HN_OK);
    assert_int_equal(hn_model_load("models/male50.yaml", &m), HN_OK);
    hn_injury_config cf, cm, cd;
    hn_model_injury_config(f, &cf);
    hn_model_injury_config(m, &cm);
    assert_near(cf.nkm.shear_N, 562, 0);
    assert_near(cf.nkm.flexion_Nm, 47.8, 0);
    assert_near(cf.nkm.extension_Nm, 25.8, 0);
    assert_int_equal(cf.nkm.tag, 'E'); /* derived from the E male circumference */
    assert_non_null(strstr(cf.nkm.source, "30.91/37.9"));
    /* 845 x (30.91/37.9)^2, 88.1 and 47.5 x (30.91/37.9)^3, to the file's 3 digits */
    double l = 30.91 / 37.9;
    assert_near(cf.nkm.shear_N, 845 * l * l, 0.5);
    assert_near(cf.nkm.flexion_Nm, 88.1 * l * l * l, 0.05);
    assert_near(cf.nkm.extension_Nm, 47.5 * l * l * l, 0.05);
    assert_near(cm.nkm.shear_N, 845, 0);
    assert_near(cm.nkm.flexion_Nm, 88.1, 0);
    assert_near(cm.nkm.extension_Nm, 47.5, 0);
    assert_int_equal(cm.nkm.tag, 'P');
    assert_false(cf.load_cell);
    hn_model_injury_config(NULL, &cd); /* no file: Schmitt's, which the source names */
    assert_near(cd.nkm.shear_N, 845, 0);
    assert_non_null(strstr(cd.nkm.source, "Schmitt"));
    hn_sim *s;
    assert_int_equal(hn_sim_create(f, 3, &s), HN_OK);
    hn_injury_config cs;
    assert_int_equal(hn_sim_injury_config(s, &cs), HN_OK);
    assert_near(cs.nkm.shear_N, 562, 0);
    assert_int_equal(hn_sim_set_nkm_intercepts(s, 600, 50, -1, NULL), HN_ERR_ARG);
    assert_int_equal(hn_sim_set_load_cell(s, 0, 0.5), HN_ERR_ARG);
    hn_sim_free(s);
    hn_model_free(f);
    hn_model_free(m);
}

static void test_rejects_bad_models(void **state)
{
    (void)state;
    static const bad_file bad[] = {
        {"missing_field.yaml", "  mass_kg: 3.47            # P paper: head mass 3.47 kg\n", "",
         "head.mass_kg: missing", 0},
        {"typo_key.yaml", "  mass_kg: 3.47 ", "  mas_kg: 3.47 ", "unknown key 'mas_kg'", 1},
        {"unknown_section.yaml", "gravity_mps2: 9.81 ", "gravity: 9.81 ", "unknown key 'gravity'",
         1},
        {"duplicate_key.yaml", "gravity_mps2: 9.81         # E standard gravity, rounded\n",
         "gravity_mps2: 9.81         # E standard gravity, rounded\n"
         "gravity_mps2: 9.80         # E standard gravity, rounded\n",
         "duplicate key 'gravity_mps2'", 0},
        {"quoted_number.yaml", "mass_kg: 3.47 ", "mass_kg: \"3.47\" ", "head.mass_kg", 1},
        {"list_for_number.yaml", "mass_kg: 0.663 ", "mass_kg: [0.663] ", "expected a number", 1},
        {"nan_number.yaml", "density_g_cm3: 0.91 ", "density_g_cm3: .nan ", "finite number", 1},
        {"negative_mass.yaml", "mass_kg: 0.663 ", "mass_kg: -0.663 ", "neck.mass_kg", 1},
        {"zero_height.yaml", "{name: C6, height_mm: 14.4}", "{name: C6, height_mm: 0}",
         "neck.segments[1].height_mm", 1},
        {"segment_order.yaml", "{name: C7,", "{name: C1,", "expected 'C7'", 1},
        {"torque_not_increasing.yaml", "- [5.6, 1.0]", "- [5.6, 0.4]",
         "stiffness.table_deg_Nm[9]: torque 0.4 N·m does not increase (previous 0.5)", 1},
        {"angle_not_increasing.yaml", "- [-4.5, -1.0]", "- [-6.0, -1.0]",
         "stiffness.table_deg_Nm[5]: angle -6 deg does not increase", 1},
        {"torque_not_through_zero.yaml", "- [0.0, 0.0]", "- [0.0, 0.1]", "(0, 0)", 0},
        {"table_row_width.yaml", "- [3.9, 0.5]", "- [3.9, 0.5, 1]",
         "stiffness.table_deg_Nm[8]: expected 2 items", 1},
        {"rom_sign.yaml", "rom_extension_deg: -7.5 ", "rom_extension_deg: 7.5 ",
         "stiffness.rom_extension_deg", 1},
        /* plausibility: numbers no human head and neck has, named with their line */
        {"implausible_head.yaml", "  mass_kg: 3.47 ", "  mass_kg: 1e300 ",
         "head.mass_kg: 1e+300 is outside the plausible range [0.3, 10]", 1},
        {"implausible_height.yaml", "{name: C6, height_mm: 14.4}", "{name: C6, height_mm: 500}",
         "neck.segments[1].height_mm: 500 is outside the plausible range [1, 60]", 1},
        {"implausible_torque.yaml", "- [8.7, 3.5]", "- [8.7, 3500]",
         "stiffness.table_deg_Nm: 3500 is outside the plausible range [-1000, 1000]", 1},
        {"implausible_cg.yaml", "cg_from_oc_mm: [12, 33]", "cg_from_oc_mm: [12, 3300]",
         "head.cg_from_oc_mm: 3300 is outside the plausible range [-200, 200]", 1},
        {"implausible_damping.yaml", "c_max_Nms_per_rad: 2.0 ", "c_max_Nms_per_rad: 2e6 ",
         "damping_functions[2].c_max_Nms_per_rad: 2e+06 is outside the plausible range", 1},
        /* the end stop's four keys: each required, tagged and in range; the
         * first version's key is unknown now */
        {"stop_old_key.yaml", "  stop_torque_Nm: 5 ", "  stop_stiffness_Nm_per_deg: 50 ",
         "unknown key 'stop_stiffness_Nm_per_deg'", 1},
        {"stop_missing.yaml", "  stop_depth_deg: 3                 # E reference penetration",
         "  # stop_depth_deg: 3                 # E reference penetration",
         "stiffness.stop_depth_deg: missing", 0},
        {"stop_untagged.yaml",
         "  stop_exponent: 3                  # E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)",
         "  stop_exponent: 3", "stiffness.stop_exponent: expected a '# P', '# D' or '# E'", 1},
        {"stop_torque_zero.yaml", "  stop_torque_Nm: 5 ", "  stop_torque_Nm: 0 ",
         "stiffness.stop_torque_Nm: expected a torque in (0, 1000] N·m, got 0", 1},
        {"stop_depth_negative.yaml", "  stop_depth_deg: 3 ", "  stop_depth_deg: -3 ",
         "stiffness.stop_depth_deg: expected a penetration in (0, 45] deg, got -3", 1},
        {"stop_kink.yaml", "  stop_exponent: 3 ", "  stop_exponent: 1 ",
         "stiffness.stop_exponent: expected an exponent in (1, 10]", 1},
        {"stop_dissipation_negative.yaml", "  stop_dissipation_s_per_rad: 0.2 ",
         "  stop_dissipation_s_per_rad: -0.2 ",
         "stiffness.stop_dissipation_s_per_rad: expected a value in [0, 10] s/rad, got -0.2", 1},
        {"damping_negative.yaml", "c_max_Nms_per_rad: 1.8 ", "c_max_Nms_per_rad: -1.8 ",
         "damping_functions[0].c_max_Nms_per_rad", 1},
        /* the injury section (docs/model.md §10.3): tagged, positive, no typos */
        {"nkm_untagged.yaml",
         "  nkm_flexion_intercept_Nm: 47.8    # E 88.1 N m (Schmitt et al. 2002) x 0.81557^3 = "
         "47.79; lambda as above (37.9 cm E)",
         "  nkm_flexion_intercept_Nm: 47.8",
         "injury.nkm_flexion_intercept_Nm: expected a '# P', '# D' or '# E'", 1},
        {"nkm_zero.yaml", "  nkm_shear_intercept_N: 562 ", "  nkm_shear_intercept_N: 0 ",
         "injury.nkm_shear_intercept_N: expected a value > 0", 1},
        {"nkm_typo.yaml", "  nkm_extension_intercept_Nm: 25.8 ", "  nkm_ext_intercept_Nm: 25.8 ",
         "unknown key 'nkm_ext_intercept_Nm'", 1},
        {"load_cell_far.yaml", "  nkm_shear_intercept_N: 562 ",
         "  load_cell_offset_mm: [0, 900]  # E a load cell\n  nkm_shear_intercept_N: 562 ",
         "injury.load_cell_offset_mm: 900 is outside the plausible range [-200, 200]", 1},
        {"damping_times.yaml", "peak_ms: 120             # P paper: maximum at 120 ms",
         "peak_ms: 70             # P paper: maximum at 120 ms", "damping_functions[0].peak_ms", 1},
        {"damping_missing_param.yaml",
         "    late_ms: 180             # P paper: falls until 180 ms\n", "",
         "damping_functions[0].late_ms: missing", 0},
        {"damping_table_time.yaml",
         "    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)\n"
         "    c_max_Nms_per_rad: 2.0   # E placeholder (docs/model.md §4)\n"
         "    c_late_Nms_per_rad: 1.0  # E placeholder (docs/model.md §4)\n"
         "    onset_ms: 80             # P\n    peak_ms: 120             # P\n"
         "    hold_end_ms: 150         # P\n    late_ms: 180             # P\n",
         "    table_ms_Nms_per_rad:  # E\n      - [0, 0.3]\n      - [120, 2.0]\n      - [120, 1.0]\n",
         "damping_functions[2].table_ms_Nms_per_rad[2]: time 120 ms does not increase", 0},
        {"damping_both_forms.yaml", "    late_ms: 180             # P paper: falls until 180 ms\n",
         "    late_ms: 180             # P paper: falls until 180 ms\n"
         "    table_ms_Nms_per_rad: [[0, 0.3], [100, 1.0]]  # E\n",
         "not both", 0},
        {"unknown_damping.yaml", "damping_function: 5}", "damping_function: 9}",
         "no damping function with id 9", 1},
        {"duplicate_case.yaml", "{number: 4,", "{number: 3,", "case 3 is defined twice", 1},
        {"negative_case.yaml", "{number: 4,", "{number: -4,",
         "cases[3].number: case -4: expected a whole number from 1 to 999", 1},
        {"zero_case.yaml", "{number: 4,", "{number: 0,", "case 0: expected a whole number", 1},
        {"scale_range.yaml", "stiffness_scale: 0.40", "stiffness_scale: 7",
         "cases[4].stiffness_scale", 1},
        {"flexion_range.yaml", "initial_flexion_deg: 8, stiffness_scale: 0.40",
         "initial_flexion_deg: 0, stiffness_scale: 0.40", "cases[4].initial_flexion_deg", 1},
        {"missing_tag.yaml", "  stature_cm: 160          # P paper: 160 cm stature",
         "  stature_cm: 160",
         "anthropometry.stature_cm: expected a '# P', '# D' or '# E' provenance comment", 1},
        {"word_not_tag.yaml", "  stature_cm: 160          # P paper",
         "  stature_cm: 160          # Paper", "provenance", 1},
        {"table_without_tag.yaml",
         "  table_deg_Nm:  # E Nightingale et al. 2007, C4-C5 osteoligamentous average, male; (0, 0) P: M(0) = 0, monotone\n",
         "  table_deg_Nm:\n", "stiffness.table_deg_Nm[0]: expected a '# P'", 0},
        {"yaml_syntax.yaml", "cg_from_oc_mm: [12, 33]", "cg_from_oc_mm: [12, 33",
         "YAML syntax error", 0},
        {"tab_indent.yaml", "  mass_kg: 3.47 ", "\tmass_kg: 3.47 ", "YAML syntax error", 0},
        /* a '---' line started a second document the loader never read:
         * everything after it (here the female intercepts) was dropped and
         * the run went on with the male defaults */
        /* flexion points only: extension was the end slope continued */
        {"one_sided_table.yaml",
         "    - [-8.6, -3.5]\n    - [-8.0, -3.0]\n    - [-7.4, -2.5]\n    - [-6.6, -2.0]\n"
         "    - [-5.7, -1.5]\n    - [-4.5, -1.0]\n    - [-3.0, -0.5]\n",
         "", "stiffness.table_deg_Nm: points in flexion only", 0},
        /* classic Mac OS line ends (CR alone): named as such (the message was a
         * missing provenance tag on a wrong line) */
        {"cr_line_ends.yaml", "  mass_kg: 3.47 ", "  mass_kg: 3.47 \r", "a line ends in CR alone",
         1},
        {"second_document.yaml", "\ninjury:", "\n---\ninjury:", "a second YAML document", 0},
        {"after_document.yaml", "\ninjury:", "\n---\n: : [[\ninjury:",
         "YAML syntax error after the file's first document", 0},
        {"short_chord.yaml", "c7t1_joint_mm: [-25, 20]", "c7t1_joint_mm: [-125, 20]", "chord", 0},
        {"sector_typo.yaml", "arc_sector_deg: 25.96 ", "arc_sector_deg: 259.6 ",
         "neck.arc_sector_deg", 1},
        {"string_for_section.yaml",
         "anthropometry:\n  stature_cm: 160          # P paper: 160 cm stature\n"
         "  body_mass_kg: 50         # P paper: 50 kg body mass (BMI 20)\n"
         "  density_g_cm3: 0.91      # P paper: uniform density 0.91 g/cm3\n",
         "anthropometry: tall\n", "anthropometry: expected a mapping", 1},
    };
    const int nbad = (int)(sizeof bad / sizeof bad[0]);
    assert_true(nbad >= 12);
    for (int i = 0; i < nbad; i++) {
        char path[512];
        int line =
            write_variant(female35_text, bad[i].name, bad[i].find, bad[i].repl, path, sizeof path);
        hn_model *m = (hn_model *)0x1;
        hn_status st = hn_model_load(path, &m);
        if (st == HN_OK)
            fail_msg("%s: loaded, expected an error", bad[i].name);
        assert_null(m);
        check_message(bad[i].name, bad[i].needle, bad[i].at_edit ? line : 0);
    }
    /* an unreadable file is an I/O error naming it */
    hn_model *m;
    assert_int_equal(hn_model_load("/nonexistent/model.yaml", &m), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "/nonexistent/model.yaml"));
    char empty[512];
    snprintf(empty, sizeof empty, "%s/empty.yaml", dir);
    hn_test_write(empty, "# nothing here\n");
    assert_int_equal(hn_model_load(empty, &m), HN_ERR_PARSE);
}

static void test_damping_table_form(void **state)
{
    (void)state;
    char path[512];
    write_variant(female35_text, "table_form.yaml",
                  "    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)\n"
                  "    c_max_Nms_per_rad: 2.0   # E placeholder (docs/model.md §4)\n"
                  "    c_late_Nms_per_rad: 1.0  # E placeholder (docs/model.md §4)\n"
                  "    onset_ms: 80             # P\n    peak_ms: 120             # P\n"
                  "    hold_end_ms: 150         # P\n    late_ms: 180             # P\n",
                  "    table_ms_Nms_per_rad:  # E test table\n      - [0, 0.5]\n"
                  "      - [100, 1.5]\n      - [200, 1.0]\n",
                  path, sizeof path);
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    double c;
    /* knots in ms become seconds; after 200 ms c is held at 1.0 */
    c = hn_force_damping(m, 3, 0, 1.0, 0.0);
    assert_near(c, 0.5, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.100);
    assert_near(c, 1.5, 1e-15);
    c = hn_force_damping(m, 3, 0, 1.0, 0.150);
    assert_true(c > 1.0 && c < 1.5);
    c = hn_force_damping(m, 3, 0, 1.0, 0.400);
    assert_near(c, 1.0, 1e-15);
    assert_true(hn_model_find_case(m, 3)->damping_estimated);
    assert_int_equal(param(m, "damping_functions[2].table_ms_Nms_per_rad")->tag, 'E');
    hn_model_free(m);
}

/* ---- load cases ---------------------------------------------------------- */

static const char *const loadcase_text = "name: test\n"
                                         "description: \"a test case\"\n"
                                         "input: inputs/t1.csv\n"
                                         "sled_initial_velocity_kmh: 7.9\n"
                                         "rail_angle_deg: 10\n"
                                         "posture: settle\n"
                                         "damping: case\n"
                                         "corridors: corridors/c.csv\n"
                                         "synthetic: true\n";

static void test_jari_loadcase_loads(void **state)
{
    (void)state;
    hn_loadcase *lc;
    if (hn_loadcase_load(JARI, &lc) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_string_equal(hn_loadcase_name(lc), "jari_synthetic");
    const char *want = "/models/inputs/jari_synthetic_t1.csv";
    const char *in = hn_loadcase_input_path(lc);
    assert_true(strlen(in) > strlen(want) && strcmp(in + strlen(in) - strlen(want), want) == 0);
    assert_near(lc->initial_speed_mps, 7.9 / 3.6, 1e-15); /* 2.1944 m/s */
    assert_near(lc->rail_angle_rad, 0.17453293, 1e-8);    /* 10° */
    assert_int_equal(lc->posture, HN_POSTURE_SETTLE);
    assert_int_equal(lc->damping, HN_DAMPING_CASE);
    assert_true(hn_loadcase_is_synthetic(lc));
    const char *cwant = "/models/corridors/jari_synthetic_corridors.csv";
    const char *cor = hn_loadcase_corridors_path(lc);
    assert_non_null(cor);
    assert_true(strlen(cor) > strlen(cwant) &&
                strcmp(cor + strlen(cor) - strlen(cwant), cwant) == 0);
    hn_loadcase_free(lc);

    char path[512];
    write_variant(loadcase_text, "good_lc.yaml", "posture: settle", "posture: neutral", path,
                  sizeof path);
    assert_int_equal(hn_loadcase_load(path, &lc), HN_OK);
    assert_int_equal(lc->posture, HN_POSTURE_NEUTRAL);
    char expect[600];
    snprintf(expect, sizeof expect, "%s/corridors/c.csv", dir);
    assert_string_equal(hn_loadcase_corridors_path(lc), expect);
    snprintf(expect, sizeof expect, "%s/inputs/t1.csv", dir);
    assert_string_equal(hn_loadcase_input_path(lc), expect);
    hn_loadcase_free(lc);
}

static void test_rejects_bad_loadcases(void **state)
{
    (void)state;
    static const bad_file bad[] = {
        {"lc_typo.yaml", "synthetic: true", "synthetc: true", "unknown key 'synthetc'", 1},
        {"lc_missing_input.yaml", "input: inputs/t1.csv\n", "", "input: missing", 0},
        {"lc_negative_speed.yaml", "kmh: 7.9", "kmh: -7.9", "sled_initial_velocity_kmh", 1},
        {"lc_speed_type.yaml", "kmh: 7.9", "kmh: fast",
         "sled_initial_velocity_kmh: expected a finite number", 1},
        {"lc_rail_angle.yaml", "rail_angle_deg: 10", "rail_angle_deg: 50", "rail_angle_deg", 1},
        {"lc_posture.yaml", "posture: settle", "posture: sit",
         "expected 'settle' or 'neutral', got 'sit'", 1},
        {"lc_damping.yaml", "damping: case", "damping: none", "expected 'case' or 'passive'", 1},
        {"lc_synthetic.yaml", "synthetic: true", "synthetic: yes", "true or false", 1},
        {"lc_duplicate.yaml", "rail_angle_deg: 10\n", "rail_angle_deg: 10\nrail_angle_deg: 12\n",
         "duplicate key 'rail_angle_deg'", 0},
        {"lc_syntax.yaml", "name: test\n", "name: [test\n", "YAML syntax error", 0},
        {"lc_second_document.yaml", "name: test\n", "name: test\n---\n", "a second YAML document",
         0},
        {"lc_input_list.yaml", "input: inputs/t1.csv", "input: [a, b]", "input: expected a string",
         1},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char path[512];
        int line =
            write_variant(loadcase_text, bad[i].name, bad[i].find, bad[i].repl, path, sizeof path);
        hn_loadcase *lc = (hn_loadcase *)0x1;
        if (hn_loadcase_load(path, &lc) == HN_OK)
            fail_msg("%s: loaded, expected an error", bad[i].name);
        assert_null(lc);
        check_message(bad[i].name, bad[i].needle, bad[i].at_edit ? line : 0);
    }
    hn_loadcase *lc;
    assert_int_equal(hn_loadcase_load("/nonexistent/lc.yaml", &lc), HN_ERR_IO);
}

/* Paths in a file resolve against the file's folder, with leading "../"
 * collapsed where that is lexically safe. */
/* The public accessors that reports and the CLI use (headneck.h) give the
 * compiled model's values, and the tag counts match the file's own text. */
static void test_public_accessors(void **state)
{
    (void)state;
    hn_model *m = NULL;
    if (hn_model_load(FEMALE35, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_case_info c;
    assert_int_equal(hn_model_case_info(m, 5, &c), HN_OK);
    assert_int_equal(c.number, 5);
    assert_near(c.stiffness_scale, 0.40, 1e-15);
    assert_near(c.initial_flexion_rad, 8.0 * HN_PI / 180.0, 1e-15);
    assert_int_equal(c.damping_function, 5);
    assert_true(c.damping_estimated);
    /* the EMG shape's knots: 0 (start), onset 80, peak 120, hold end 150, late 180 ms */
    assert_true(c.damping_nknot >= 5);
    int found = 0;
    for (int i = 0; i < c.damping_nknot; i++)
        found +=
            fabs(c.damping_knot_s[i] - 0.080) < 1e-12 || fabs(c.damping_knot_s[i] - 0.180) < 1e-12;
    assert_int_equal(found, 2);
    assert_int_equal(hn_model_case_info(m, 6, &c), HN_ERR_ARG);
    assert_true(hn_model_has_case(m, 3));
    assert_false(hn_model_has_case(m, 0));

    hn_body_info b;
    assert_int_equal(hn_model_body(m, 0, &b), HN_OK);
    assert_string_equal(b.name, "C7");
    assert_string_equal(b.joint_name, "c7t1");
    assert_near(b.mass_kg, 0.663 * 14.4 / 101.0, 1e-12);
    assert_near(b.height_m, 0.0144, 1e-15);
    assert_near(b.radius_m, 0.0492, 1e-15);
    assert_int_equal(hn_model_body(m, 7, &b), HN_OK);
    assert_string_equal(b.name, "head");
    assert_near(b.mass_kg, 3.47, 1e-15);
    assert_near(b.height_m, 0.0, 0.0); /* the head is not a disc */
    assert_near(b.com_m[1], 0.033, 1e-15);
    assert_int_equal(hn_model_body(m, 8, &b), HN_ERR_ARG);

    double flex, ext, acc[2];
    assert_int_equal(hn_model_range_of_motion(m, &flex, &ext), HN_OK);
    assert_near(flex, 7.0 * HN_PI / 180.0, 1e-15);
    assert_near(ext, -7.5 * HN_PI / 180.0, 1e-15);
    assert_int_equal(hn_model_t1_accelerometer(m, acc), HN_OK);
    assert_near(acc[0], -0.060, 1e-15);
    assert_near(acc[1], 0.010, 1e-15);

    /* every tagged number of the file is a parameter: count the tags in the
     * text (a '#' comment starting with "P", "D" or "E") independently; all
     * but the head_contour section's (the contact's numbers, docs/model.md
     * §18.1, which the model's list leaves out: 2 E lines) */
    int tags[3] = {0, 0, 0};
    const char *contour = strstr(female35_text, "\nhead_contour:\n");
    assert_non_null(contour);
    for (const char *q = female35_text; (q = strstr(q, "# ")) != NULL && q < contour; q += 2) {
        const char *t = q + 2;
        if ((t[0] == 'P' || t[0] == 'D' || t[0] == 'E') && (t[1] == ' ' || t[1] == '\n')) {
            /* only trailing comments of value lines: text before '#' on the line */
            const char *ls = q;
            while (ls > female35_text && ls[-1] != '\n')
                ls--;
            int value_line = 0;
            for (const char *k = ls; k < q; k++)
                value_line |= *k != ' ';
            if (value_line)
                tags[t[0] == 'P' ? 0 : t[0] == 'D' ? 1 : 2]++;
        }
    }
    /* an E line holds one field; a P line may hold several (a case's numbers) */
    assert_int_equal(hn_model_param_tag_count(m, 'E'), tags[2]);
    assert_true(tags[2] > 0);
    assert_true(hn_model_param_tag_count(m, 'P') >= tags[0] && tags[0] > 0);
    assert_int_equal(hn_model_param_tag_count(m, 'D'), tags[1]);
    assert_int_equal(hn_model_param_tag_count(m, 'P') + hn_model_param_tag_count(m, 'D') +
                         hn_model_param_tag_count(m, 'E'),
                     hn_model_param_count(m));
    hn_param_info p;
    assert_int_equal(hn_model_param(m, 0, &p), HN_OK);
    assert_true(p.tag == 'P' || p.tag == 'D' || p.tag == 'E');
    assert_int_equal(hn_model_param(m, hn_model_param_count(m), &p), HN_ERR_ARG);
    int seen_head = 0;
    for (int i = 0; i < hn_model_param_count(m); i++) {
        assert_int_equal(hn_model_param(m, i, &p), HN_OK);
        if (!strcmp(p.name, "head.mass_kg")) {
            seen_head = 1;
            assert_string_equal(p.value, "3.47");
            assert_int_equal(p.tag, 'P');
            assert_non_null(strstr(p.source, "3.47 kg"));
        }
    }
    assert_true(seen_head);
    assert_non_null(strstr(hn_model_description(m), "35th-percentile"));
    hn_model_free(m);
}

static void test_path_resolve(void **state)
{
    (void)state;
    static const char *const cases[][3] = {
        {"models/loadcases/jari.yaml", "../inputs/t1.csv", "models/inputs/t1.csv"},
        {"models/loadcases/jari.yaml", "../../x.csv", "x.csv"},
        {"models/loadcases/jari.yaml", "../../../x.csv", "../x.csv"},
        {"models/loadcases/jari.yaml", "t1.csv", "models/loadcases/t1.csv"},
        {"/abs/lc/jari.yaml", "../in/t1.csv", "/abs/in/t1.csv"},
        {"/lc/jari.yaml", "../t1.csv", "/t1.csv"},
        {"../lc/jari.yaml", "../../t1.csv", "../../t1.csv"},
        {"./jari.yaml", "../t1.csv", "./../t1.csv"},
        {"jari.yaml", "../t1.csv", "../t1.csv"},
        {"models/jari.yaml", "/etc/t1.csv", "/etc/t1.csv"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char out[256];
        hn_path_resolve(out, sizeof out, cases[k][0], cases[k][1]);
        if (strcmp(out, cases[k][2]))
            fail_msg("%s + %s: got %s, expected %s", cases[k][0], cases[k][1], out, cases[k][2]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_female35_loads_in_si),
        cmocka_unit_test(test_public_accessors),
        cmocka_unit_test(test_path_resolve),
        cmocka_unit_test(test_nkm_intercepts_from_the_file),
        cmocka_unit_test(test_rejects_bad_models),
        cmocka_unit_test(test_damping_table_form),
        cmocka_unit_test(test_jari_loadcase_loads),
        cmocka_unit_test(test_rejects_bad_loadcases),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
