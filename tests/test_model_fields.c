/*
 * test_model_fields.c - the model file's schema table (src/model/schema.h)
 * and its Markdown, docs/model_fields.md.
 *
 * `test_model_fields --write` (from the source tree) writes the Markdown
 * again; the suite fails while the file in the repository differs from it.
 */
#include "testutil.h"
#include "model/schema.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DOC HN_SOURCE_DIR "/docs/model_fields.md"

static char *markdown(void)
{
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    assert_non_null(fp);
    assert_int_equal(hn_schema_markdown(fp), HN_OK);
    fclose(fp);
    return text;
}

static void test_doc_is_current(void **state)
{
    (void)state;
    char *want = markdown(), *have = hn_test_read_text(DOC);
    if (!have || strcmp(want, have))
        fail_msg("docs/model_fields.md is stale (or missing): run build/test_model_fields --write "
                 "from the source tree and commit it");
    free(want);
    free(have);
}

/* The unit a key's name ends in, and its SI factor: the names carry the
 * units (model files are read by people), so the schema must agree. */
static const struct {
    const char *suffix, *unit;
    double si;
} UNITS[] = {
    {"_Nms_per_rad", "N m s/rad", 1.0},
    {"_Nm_per_rad", "N m/rad", 1.0},
    {"_s_per_rad", "s/rad", 1.0},
    {"_g_cm3", "g/cm3", 1e3},
    {"_kgm2", "kg m2", 1.0},
    {"_mps2", "m/s2", 1.0},
    {"_Nm", "N m", 1.0},
    {"_mm", "mm", 1e-3},
    {"_cm", "cm", 1e-2},
    {"_ms", "ms", 1e-3},
    {"_kg", "kg", 1.0},
    {"_deg", "deg", HN_DEG},
    {"_N", "N", 1.0},
};

static int ends_with(const char *s, size_t n, const char *suffix)
{
    size_t k = strlen(suffix);
    return n >= k && !strncmp(s + n - k, suffix, k);
}

static void test_units_follow_the_key_names(void **state)
{
    (void)state;
    int checked = 0;
    for (int i = 0; i < hn_schema_count(); i++) {
        const hn_field *f = hn_schema_get(i);
        if (f->kind != HN_FIELD_NUMBER)
            continue;
        /* the key without its "[]"s; a table's name holds both columns' units */
        char key[128];
        snprintf(key, sizeof key, "%s",
                 strrchr(f->path, '.') ? strrchr(f->path, '.') + 1 : f->path);
        key[strcspn(key, "[")] = '\0';
        size_t n = strlen(key);
        if (!strncmp(key, "table_", 6) && f->column == 0) {
            /* "table_<x unit>_<y unit>": the first unit after "table" */
            for (size_t u = 0; u < sizeof UNITS / sizeof *UNITS; u++)
                if (!strncmp(key + 5, UNITS[u].suffix, strlen(UNITS[u].suffix)) &&
                    key[5 + strlen(UNITS[u].suffix)] == '_')
                    n = 5 + strlen(UNITS[u].suffix);
        }
        const char *unit = "", *why = "no unit in the name";
        double si = 1.0;
        for (size_t u = 0; u < sizeof UNITS / sizeof *UNITS && !unit[0]; u++)
            if (ends_with(key, n, UNITS[u].suffix)) {
                unit = UNITS[u].unit;
                si = UNITS[u].si;
                why = UNITS[u].suffix;
            }
        if (strcmp(f->unit, unit) || f->si != si)
            fail_msg("%s column %d: unit '%s' x %g, but its name says '%s' x %g (%s)", f->path,
                     f->column, f->unit, f->si, unit, si, why);
        checked++;
    }
    assert_true(checked >= 30);
}

/* The loader's key lists, in the order its messages list them. */
static void test_keys_of_each_mapping(void **state)
{
    (void)state;
    static const struct {
        const char *section, *keys;
    } want[] = {
        {"", "model description anthropometry gravity_mps2 head neck t1 stiffness "
             "damping_functions cases default_loadcase seated_body injury head_contour control"},
        {"anthropometry", "stature_cm body_mass_kg density_g_cm3"},
        {"head", "mass_kg pitch_inertia_kgm2 cg_from_oc_mm"},
        {"neck", "arc_radius_mm arc_sector_deg segment_radius_mm mass_kg segments"},
        {"neck.segments[]", "name height_mm"},
        {"t1", "c7t1_joint_mm accelerometer_origin_mm"},
        {"stiffness", "table_deg_Nm rom_flexion_deg rom_extension_deg stop_torque_Nm "
                      "stop_depth_deg stop_exponent stop_dissipation_s_per_rad levels"},
        {"stiffness.levels[]",
         "joint table_deg_Nm rom_flexion_deg rom_extension_deg damping_factor"},
        {"damping_functions[]", "id description table_ms_Nms_per_rad c0_Nms_per_rad "
                                "c_max_Nms_per_rad c_late_Nms_per_rad onset_ms peak_ms "
                                "hold_end_ms late_ms"},
        {"cases[]", "number initial_flexion_deg stiffness_scale damping_function description"},
        {"injury", "nkm_intercepts_source nkm_shear_intercept_N nkm_flexion_intercept_Nm "
                   "nkm_extension_intercept_Nm load_cell_offset_mm"},
        {"head_contour", "centre_mm radius_mm"},
        {"control", "mode posture_kp_Nm_per_rad posture_kd_Nms_per_rad posture_delay_ms "
                    "activation_time_ms deactivation_time_ms extensor_capacity_Nm "
                    "flexor_capacity_Nm onset_threshold_mps2 reflex_delay_ms reflex_excitation "
                    "reflex_stiffness_Nm_per_rad reflex_c_max_Nms_per_rad"},
    };
    for (size_t i = 0; i < sizeof want / sizeof *want; i++) {
        char keys[16][HN_SCHEMA_KEY_LEN], got[512] = "";
        int n = hn_schema_keys(want[i].section, keys, 16);
        for (int k = 0; k < n; k++)
            snprintf(got + strlen(got), sizeof got - strlen(got), "%s%s", k ? " " : "", keys[k]);
        if (strcmp(got, want[i].keys))
            fail_msg("section '%s': keys '%s', expected '%s'", want[i].section, got, want[i].keys);
    }
    char keys[2][HN_SCHEMA_KEY_LEN];
    assert_int_equal(hn_schema_keys("stiffness", keys, 2), -1); /* too many for the room */
    assert_int_equal(hn_schema_keys("nothing", keys, 2), 0);
}

static void test_find_by_any_index(void **state)
{
    (void)state;
    const hn_field *f = hn_schema_find("cases[2].stiffness_scale", -1);
    assert_non_null(f);
    assert_string_equal(f->path, "cases[].stiffness_scale");
    f = hn_schema_find("stiffness.table_deg_Nm[3][1]", 1);
    assert_non_null(f);
    assert_int_equal(f->column, 1);
    assert_int_equal(f->scale, HN_SCALE_STIFFNESS);
    assert_null(hn_schema_find("head.mass_g", -1));
    /* every number has a tag rule, a dimension and, unless text, bounds */
    for (int i = 0; i < hn_schema_count(); i++) {
        f = hn_schema_get(i);
        if (f->kind == HN_FIELD_NUMBER) {
            assert_true(f->tag != HN_TAG_NONE);
            assert_true(f->dimension[0] != '\0');
            assert_true(f->check != HN_CHECK_NONE && f->lo < f->hi && f->why[0]);
        }
    }
    assert_true(hn_schema_tag_variable('E', 0) && hn_schema_tag_variable('C', 0));
    assert_false(hn_schema_tag_variable('P', 0) || hn_schema_tag_variable('D', 0));
    assert_true(hn_schema_tag_variable('P', 1));
}

int main(int argc, char **argv)
{
    if (argc == 2 && !strcmp(argv[1], "--write")) {
        FILE *fp = fopen("docs/model_fields.md", "w");
        if (!fp || hn_schema_markdown(fp) != HN_OK || fclose(fp) != 0) {
            fprintf(stderr, "test_model_fields: cannot write docs/model_fields.md (run it from "
                            "the source tree)\n");
            return 1;
        }
        printf("wrote docs/model_fields.md\n");
        return 0;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_doc_is_current),
        cmocka_unit_test(test_units_follow_the_key_names),
        cmocka_unit_test(test_keys_of_each_mapping),
        cmocka_unit_test(test_find_by_any_index),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
