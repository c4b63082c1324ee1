/*
 * schema.c - the model file's fields (see schema.h): the one table of them.
 */
#include "model/schema.h"

#include "base/base.h"

#include <math.h>
#include <string.h>

#define MM 1e-3 /* m per mm */

/* Non-numbers: a section, a list, a string, an integer or a path. */
#define OTHER(p, k, req, compiled_to, what)                                                        \
    {                                                                                              \
        .path = p, .column = -1, .kind = k, .required = req, .unit = "", .dimension = "",          \
        .why = "", .compiled = compiled_to, .meaning = what                                        \
    }
/* A physical number: unit, SI factor, dimension, check, bounds, reason, scaling, tag. */
#define NUMBER_AS(req, p, col, u, factor, dim, chk, l, h, lc, hc, reason, rule, tag_rule,          \
                  compiled_to, what)                                                               \
    {                                                                                              \
        .path = p, .column = col, .kind = HN_FIELD_NUMBER, .required = req, .unit = u,             \
        .si = factor, .dimension = dim, .check = chk, .lo = l, .hi = h, .lo_closed = lc,           \
        .hi_closed = hc, .why = reason, .scale = rule, .tag = tag_rule, .compiled = compiled_to,   \
        .meaning = what                                                                            \
    }
#define NUMBER(...) NUMBER_AS(1, __VA_ARGS__)
/* A damping function's table or parameters: one of the two forms (required 2). */
#define DAMPING_FORM(p, col, u, f, dim, l, h, reason, rule, tag, to, what)                         \
    NUMBER_AS(2, p, col, u, f, dim, HN_CHECK_PLAUSIBLE, l, h, 1, 1, reason, rule, tag, to, what)
/* The common shapes: plausible, > 0 then plausible, and an explicit range. */
#define PLAUSIBLE(p, col, u, f, dim, l, h, reason, rule, tag, to, what)                            \
    NUMBER(p, col, u, f, dim, HN_CHECK_PLAUSIBLE, l, h, 1, 1, reason, rule, tag, to, what)
#define POSITIVE(p, u, f, dim, l, h, reason, rule, to, what)                                       \
    NUMBER(p, -1, u, f, dim, HN_CHECK_POSITIVE, l, h, 1, 1, reason, rule, HN_TAG_LINE, to, what)
#define RANGE(p, u, f, dim, l, h, lc, hc, phrase, rule, to, what)                                  \
    NUMBER(p, -1, u, f, dim, HN_CHECK_EXPECTED, l, h, lc, hc, phrase, rule, HN_TAG_LINE, to, what)

/* A damping level: its E or C tag makes its function estimated. */
#define LEVEL(p, u, f, dim, l, h, reason, rule, tag_rule, to, what)                                \
    {                                                                                              \
        .path = p, .column = -1, .kind = HN_FIELD_NUMBER, .required = 2, .unit = u, .si = f,       \
        .dimension = dim, .check = HN_CHECK_PLAUSIBLE, .lo = l, .hi = h, .lo_closed = 1,           \
        .hi_closed = 1, .why = reason, .scale = rule, .tag = tag_rule, .marks_estimate = 1,        \
        .compiled = to, .meaning = what                                                            \
    }

static const char *const TIMES = "times within an hour", *const DAMPING = "a joint's damping";

static const hn_field FIELDS[] = {
    OTHER("model", HN_FIELD_TEXT, 1, "name", "the model's name (e.g. female35)"),
    OTHER("description", HN_FIELD_TEXT, 0, "description", "what the model is"),
    OTHER("anthropometry", HN_FIELD_SECTION, 1, "", "the person the model stands for"),
    POSITIVE("anthropometry.stature_cm", "cm", 1e-2, "length", 30, 250,
             "human statures, newborn to the tallest adults", HN_SCALE_LENGTH, "params only",
             "stature (scaling's reference length)"),
    POSITIVE("anthropometry.body_mass_kg", "kg", 1.0, "mass", 1, 300, "human body masses",
             HN_SCALE_MASS, "params only", "body mass (scaling's reference mass)"),
    POSITIVE("anthropometry.density_g_cm3", "g/cm3", 1e3, "density", 0.5, 2.5, "from fat to bone",
             HN_SCALE_DENSITY, "params only", "mean tissue density"),
    RANGE("gravity_mps2", "m/s2", 1.0, "acceleration", 0, 20, 1, 1, "a value in [0, 20]",
          HN_SCALE_NONE, "gravity_mps2", "gravity, along -z of M"),
    OTHER("head", HN_FIELD_SECTION, 1, "body[nbody-1]", "the head"),
    POSITIVE("head.mass_kg", "kg", 1.0, "mass", 0.3, 10,
             "a newborn's head to a large adult's with a helmet", HN_SCALE_HEAD_MASS,
             "body[nbody-1].mass_kg", "head mass"),
    POSITIVE("head.pitch_inertia_kgm2", "kg m2", 1.0, "inertia", 1e-4, 0.1, "heads of 0.3 to 10 kg",
             HN_SCALE_HEAD_INERTIA, "body[nbody-1].pitch_inertia_kgm2",
             "head inertia about its CG, about y"),
    PLAUSIBLE("head.cg_from_oc_mm[]", -1, "mm", MM, "length", -200, 200,
              "within a head's size of the condyles", HN_SCALE_LENGTH, HN_TAG_ROW,
              "body[nbody-1].com_m", "head CG (x, z) from the occipital condyles"),
    OTHER("neck", HN_FIELD_SECTION, 1, "body[0..nbody-2]", "the cervical spine C7 .. C1"),
    POSITIVE("neck.arc_radius_mm", "mm", MM, "length", 20, 10000,
             "a lordotic arc; 10 m is all but straight", HN_SCALE_LENGTH,
             "body[].joint_in_parent_m, com_m, upper_joint_m; oc_in_t1_m",
             "radius R of the arc the discs sit on"),
    POSITIVE("neck.arc_sector_deg", "deg", HN_DEG, "angle", 1, 120, "a cervical arc", HN_SCALE_NONE,
             "checked against sum h / R", "the arc's drawn sector"),
    POSITIVE("neck.segment_radius_mm", "mm", MM, "length", 5, 150,
             "neck circumferences of 3 to 94 cm", HN_SCALE_NECK_RADIUS,
             "body[0..nbody-2].radius_m, pitch_inertia_kgm2", "the discs' radius"),
    POSITIVE("neck.mass_kg", "kg", 1.0, "mass", 0.01, 10, "a neck's mass", HN_SCALE_NECK_MASS,
             "body[0..nbody-2].mass_kg (shared by height)", "the neck's mass"),
    OTHER("neck.segments", HN_FIELD_LIST, 1, "body[0..nbody-2]", "the discs, C7 first"),
    OTHER("neck.segments[].name", HN_FIELD_TEXT, 1, "body[k].name", "C7 .. C1, bottom first"),
    POSITIVE("neck.segments[].height_mm", "mm", MM, "length", 1, 60, "a vertebra's height",
             HN_SCALE_LENGTH, "body[k].height_m; the arc geometry", "the disc's height"),
    OTHER("t1", HN_FIELD_SECTION, 1, "", "T1, whose motion is the input"),
    PLAUSIBLE("t1.c7t1_joint_mm[]", -1, "mm", MM, "length", -300, 300,
              "within a thorax's size of T1's centre", HN_SCALE_LENGTH, HN_TAG_ROW,
              "body[0].joint_in_parent_m", "the C7/T1 joint (x, z) in T1's anatomical frame"),
    PLAUSIBLE("t1.accelerometer_origin_mm[]", -1, "mm", MM, "length", -300, 300,
              "within a thorax's size of T1's centre", HN_SCALE_LENGTH, HN_TAG_ROW,
              "t1_accelerometer_m", "the T1 accelerometer's origin (x, z) in T1's frame"),
    OTHER("stiffness", HN_FIELD_SECTION, 1, "spring, rom_*, stop", "every joint's spring"),
    PLAUSIBLE("stiffness.table_deg_Nm[][]", 0, "deg", HN_DEG, "angle", -90, 90, "a joint's angle",
              HN_SCALE_NONE, HN_TAG_ROW, "spring (x, rad)",
              "the moment-angle curve M: joint angle, flexion +"),
    PLAUSIBLE("stiffness.table_deg_Nm[][]", 1, "N m", 1.0, "torque", -1000, 1000,
              "a joint's torque", HN_SCALE_STIFFNESS, HN_TAG_ROW, "spring (y, N m)",
              "the moment-angle curve M: moment, strictly increasing, M(0) = 0"),
    RANGE("stiffness.rom_flexion_deg", "deg", HN_DEG, "angle", 0, 45, 0, 0,
          "a flexion limit in (0, 45) deg", HN_SCALE_NONE, "rom_flexion_rad",
          "where the flexion stop begins"),
    RANGE("stiffness.rom_extension_deg", "deg", HN_DEG, "angle", -45, 0, 0, 0,
          "an extension limit in (-45, 0) deg", HN_SCALE_NONE, "rom_extension_rad",
          "where the extension stop begins"),
    RANGE("stiffness.stop_torque_Nm", "N m", 1.0, "torque", 0, 1000, 0, 1,
          "a torque in (0, 1000] N·m", HN_SCALE_STIFFNESS, "stop.torque_Nm",
          "the stop's torque T_ref at depth delta_ref"),
    RANGE("stiffness.stop_depth_deg", "deg", HN_DEG, "angle", 0, 45, 0, 1,
          "a penetration in (0, 45] deg", HN_SCALE_NONE, "stop.depth_rad",
          "the stop's reference penetration delta_ref"),
    RANGE("stiffness.stop_exponent", "", 1.0, "1", 1, 10, 0, 1,
          "an exponent in (1, 10] (above 1 the stop adds no stiffness at the limit, so the torque "
          "keeps its slope there)",
          HN_SCALE_NONE, "stop.exponent", "the stop's exponent n"),
    RANGE("stiffness.stop_dissipation_s_per_rad", "s/rad", 1.0, "time per angle", 0, 10, 1, 1,
          "a value in [0, 10] s/rad", HN_SCALE_MECH_TIME, "stop.dissipation_s_per_rad",
          "the stop's Hunt-Crossley alpha"),
    OTHER("stiffness.levels", HN_FIELD_LIST, 0, "per_level, level[]",
          "each joint its own curve and range of motion, C7/T1 first (docs/model.md §4.6); "
          "without it every joint has the curve and range above (the paper's model)"),
    OTHER("stiffness.levels[].joint", HN_FIELD_TEXT, 1, "checked: level[j] is joint j",
          "the joint: c7t1 .. c0c1, bottom first, every joint once"),
    PLAUSIBLE("stiffness.levels[].table_deg_Nm[][]", 0, "deg", HN_DEG, "angle", -90, 90,
              "a joint's angle", HN_SCALE_NONE, HN_TAG_ROW, "level[j].spring (x, rad)",
              "the joint's moment-angle curve M_j: joint angle, flexion +"),
    PLAUSIBLE("stiffness.levels[].table_deg_Nm[][]", 1, "N m", 1.0, "torque", -1000, 1000,
              "a joint's torque", HN_SCALE_STIFFNESS, HN_TAG_ROW, "level[j].spring (y, N m)",
              "the joint's moment-angle curve M_j: moment, strictly increasing, M_j(0) = 0"),
    RANGE("stiffness.levels[].rom_flexion_deg", "deg", HN_DEG, "angle", 0, 45, 0, 0,
          "a flexion limit in (0, 45) deg", HN_SCALE_NONE, "level[j].rom_flexion_rad",
          "where the joint's flexion stop begins"),
    RANGE("stiffness.levels[].rom_extension_deg", "deg", HN_DEG, "angle", -45, 0, 0, 0,
          "an extension limit in (-45, 0) deg", HN_SCALE_NONE, "level[j].rom_extension_rad",
          "where the joint's extension stop begins"),
    NUMBER_AS(0, "stiffness.levels[].damping_factor", -1, "", 1.0, "1", HN_CHECK_EXPECTED, 0, 20, 0,
              1, "a factor in (0, 20]", HN_SCALE_NONE, HN_TAG_LINE, "level[j].damping_factor",
              "the joint's damper: c_j(t) = f_j c(t) (docs/model.md §4.8); 1 without it"),
    OTHER("damping_functions", HN_FIELD_LIST, 1, "cases[].damping",
          "c(t) of the cases: a table or the EMG-shaped parameters"),
    OTHER("damping_functions[].id", HN_FIELD_INT, 1, "cases[].damping_id",
          "the id cases[].damping_function names"),
    OTHER("damping_functions[].description", HN_FIELD_TEXT, 0, "", "what the function stands for"),
    DAMPING_FORM("damping_functions[].table_ms_Nms_per_rad[][]", 0, "ms", MM, "time", 0, 3.6e6,
                 TIMES, HN_SCALE_REFLEX_TIME, HN_TAG_ROW, "cases[].damping (x, s)",
                 "c(t) as a table: time from the onset (first row 0), increasing"),
    DAMPING_FORM("damping_functions[].table_ms_Nms_per_rad[][]", 1, "N m s/rad", 1.0, "damping", 0,
                 1000, DAMPING, HN_SCALE_DAMPING, HN_TAG_ROW, "cases[].damping (y, N m s/rad)",
                 "c(t) as a table: the coefficient, >= 0"),
    LEVEL("damping_functions[].c0_Nms_per_rad", "N m s/rad", 1.0, "damping", 0, 1000, DAMPING,
          HN_SCALE_DAMPING, HN_TAG_LINE, "cases[].damping", "c before the reflex (0 .. onset)"),
    LEVEL("damping_functions[].c_max_Nms_per_rad", "N m s/rad", 1.0, "damping", 0, 1000, DAMPING,
          HN_SCALE_DAMPING, HN_TAG_LINE, "cases[].damping",
          "c at the reflex's peak (peak .. hold_end)"),
    LEVEL("damping_functions[].c_late_Nms_per_rad", "N m s/rad", 1.0, "damping", 0, 1000, DAMPING,
          HN_SCALE_DAMPING, HN_TAG_LINE, "cases[].damping", "c from late on"),
    DAMPING_FORM("damping_functions[].onset_ms", -1, "ms", MM, "time", 0, 3.6e6, TIMES,
                 HN_SCALE_REFLEX_TIME, HN_TAG_LINE, "cases[].damping (a knot)",
                 "the reflex's onset (0 < onset < peak < hold_end < late)"),
    DAMPING_FORM("damping_functions[].peak_ms", -1, "ms", MM, "time", 0, 3.6e6, TIMES,
                 HN_SCALE_REFLEX_TIME, HN_TAG_LINE, "cases[].damping (a knot)", "c reaches c_max"),
    DAMPING_FORM("damping_functions[].hold_end_ms", -1, "ms", MM, "time", 0, 3.6e6, TIMES,
                 HN_SCALE_REFLEX_TIME, HN_TAG_LINE, "cases[].damping (a knot)", "c leaves c_max"),
    DAMPING_FORM("damping_functions[].late_ms", -1, "ms", MM, "time", 0, 3.6e6, TIMES,
                 HN_SCALE_REFLEX_TIME, HN_TAG_LINE, "cases[].damping (a knot)", "c reaches c_late"),
    OTHER("cases", HN_FIELD_LIST, 1, "cases", "the validation cases"),
    OTHER("cases[].number", HN_FIELD_INT, 1, "cases[].number", "the case's number (--case)"),
    RANGE("cases[].initial_flexion_deg", "deg", HN_DEG, "angle", 0, 60, 0, 0,
          "a flexion in (0, 60) deg", HN_SCALE_NONE, "cases[].initial_flexion_rad",
          "head flexion relative to T1 at t = 0"),
    RANGE("cases[].stiffness_scale", "", 1.0, "1", 0, 5, 0, 1, "a scale in (0, 5]", HN_SCALE_NONE,
          "cases[].stiffness_scale", "s: the spring curve's scale"),
    OTHER("cases[].damping_function", HN_FIELD_INT, 1, "cases[].damping (a copy)",
          "the id of its damping function"),
    OTHER("cases[].description", HN_FIELD_TEXT, 0, "", "what the case is"),
    OTHER("default_loadcase", HN_FIELD_PATH, 0, "default_loadcase (resolved)",
          "the load case runs use unless told otherwise"),
    OTHER("seated_body", HN_FIELD_PATH, 0, "seated_body (resolved)",
          "the seated body (MuJoCo MJCF, models/hosts/) that `headneck seat-test` puts this "
          "neck on unless --body says otherwise (docs/model.md §19)"),
    OTHER("injury", HN_FIELD_SECTION, 0, "has_nkm, nkm, has_load_cell, load_cell_m",
          "the injury criteria's numbers of this neck (docs/model.md §10); without it Nkm "
          "uses Schmitt et al.'s 50th-percentile male intercepts and says so"),
    OTHER("injury.nkm_intercepts_source", HN_FIELD_TEXT, 1, "nkm.source",
          "where Nkm's intercepts come from, one line (scores.json and the pages print it)"),
    POSITIVE("injury.nkm_shear_intercept_N", "N", 1.0, "force", 50, 5000,
             "from a child's neck to a large adult's (the 50th male: 845 N)", HN_SCALE_NECK_FORCE,
             "nkm.shear_N", "Nkm's shear intercept F_int, anterior and posterior"),
    POSITIVE("injury.nkm_flexion_intercept_Nm", "N m", 1.0, "torque", 5, 500,
             "from a child's neck to a large adult's (the 50th male: 88.1 N·m)",
             HN_SCALE_NECK_MOMENT, "nkm.flexion_Nm", "Nkm's flexion-moment intercept M_int"),
    POSITIVE("injury.nkm_extension_intercept_Nm", "N m", 1.0, "torque", 2, 500,
             "from a child's neck to a large adult's (the 50th male: 47.5 N·m)",
             HN_SCALE_NECK_MOMENT, "nkm.extension_Nm",
             "Nkm's extension-moment intercept M_int (a magnitude)"),
    NUMBER_AS(0, "injury.load_cell_offset_mm[]", -1, "mm", MM, "length", HN_CHECK_PLAUSIBLE, -200,
              200, 1, 1, "within a head's size of the condyles", HN_SCALE_NONE, HN_TAG_ROW,
              "load_cell_m",
              "an upper-neck load cell's centre (x forward, z up) from OC in the head frame: "
              "the run records the load-cell channels (docs/model.md §10.5); a dummy's sensor "
              "position, not scaled"),
    OTHER("head_contour", HN_FIELD_SECTION, 0, "has_head_contour",
          "the back of the head for head-restraint contact (docs/model.md §18.1); without it a "
          "head restraint is refused. Its numbers are the contact's, not the paper's: the "
          "report's list of the model's numbers leaves them out"),
    NUMBER_AS(1, "head_contour.centre_mm[]", -1, "mm", MM, "length", HN_CHECK_PLAUSIBLE, -100, 100,
              1, 1, "within a head's size of its CG", HN_SCALE_LENGTH, HN_TAG_ROW,
              "head_contour_centre_m",
              "the centre (x, z) of the circle that is the back of the head, from the head CG "
              "in the head frame"),
    NUMBER_AS(1, "head_contour.radius_mm", -1, "mm", MM, "length", HN_CHECK_POSITIVE, 30, 150, 1, 1,
              "a child's head to a large adult's", HN_SCALE_LENGTH, HN_TAG_LINE,
              "head_contour_radius_m", "the circle's radius"),
    OTHER("control", HN_FIELD_SECTION, 0, "control",
          "the active neck (docs/model.md §17): postural control and reflex; without it only "
          "control none (the paper's passive neck) runs"),
    OTHER("control.mode", HN_FIELD_TEXT, 1, "control.mode",
          "none, posture or posture+reflex: what runs use unless the load case or the command "
          "line says otherwise"),
    POSITIVE("control.posture_kp_Nm_per_rad", "N m/rad", 1.0, "rotational stiffness", 0.1, 1000,
             "a neck's active stiffness", HN_SCALE_STIFFNESS, "control.kp_Nm_per_rad",
             "K_p: the postural couple per radian of head angle rel. T1 from the initial posture"),
    RANGE("control.posture_kd_Nms_per_rad", "N m s/rad", 1.0, "damping", 0, 100, 1, 1,
          "a value in [0, 100] N·m·s/rad", HN_SCALE_DAMPING, "control.kd_Nms_per_rad",
          "K_d: the postural couple per rad/s of head rate rel. T1"),
    RANGE("control.posture_delay_ms", "ms", MM, "time", 0, 200, 1, 1, "a delay in [0, 200] ms",
          HN_SCALE_REFLEX_TIME, "control.delay_s",
          "τ_p: the postural feedback's neural delay (Padé (2, 2); 0: none)"),
    POSITIVE("control.activation_time_ms", "ms", MM, "time", 1, 200, "muscle activation times",
             HN_SCALE_REFLEX_TIME, "control.tau_act_s", "τ_act: first-order activation"),
    POSITIVE("control.deactivation_time_ms", "ms", MM, "time", 1, 500, "muscle deactivation times",
             HN_SCALE_REFLEX_TIME, "control.tau_deact_s", "τ_deact: first-order deactivation"),
    POSITIVE("control.extensor_capacity_Nm", "N m", 1.0, "torque", 1, 200,
             "neck extensor strengths", HN_SCALE_NECK_MOMENT, "control.ext_capacity_Nm",
             "M_e: the extensors' moment at full activation, at every joint"),
    POSITIVE("control.flexor_capacity_Nm", "N m", 1.0, "torque", 1, 200, "neck flexor strengths",
             HN_SCALE_NECK_MOMENT, "control.flex_capacity_Nm",
             "M_f: the flexors' moment at full activation, at every joint"),
    POSITIVE("control.onset_threshold_mps2", "m/s2", 1.0, "acceleration", 0.01, 100,
             "from a hundredth of g to 10 g", HN_SCALE_NONE, "control.onset_threshold_mps2",
             "the onset of T1's acceleration: the first time its magnitude reaches this"),
    RANGE("control.reflex_delay_ms", "ms", MM, "time", 0, 500, 1, 1, "a delay in [0, 500] ms",
          HN_SCALE_REFLEX_TIME, "control.reflex_delay_s",
          "τ_r: from the onset to the reflex's excitation"),
    RANGE("control.reflex_excitation", "", 1.0, "1", 0, 1, 0, 1, "a level in (0, 1]", HN_SCALE_NONE,
          "control.reflex_excitation", "ε: the reflex's excitation level"),
    RANGE("control.reflex_stiffness_Nm_per_rad", "N m/rad", 1.0, "rotational stiffness", 0, 1000, 1,
          1, "a value in [0, 1000] N·m/rad", HN_SCALE_STIFFNESS, "control.reflex_kp_Nm_per_rad",
          "K_r: the reflex's couple per radian from the initial posture at a = 1 (capped by "
          "a M_e, a M_f)"),
    RANGE("control.reflex_c_max_Nms_per_rad", "N m s/rad", 1.0, "damping", 0, 1000, 1, 1,
          "a value in [0, 1000] N·m·s/rad", HN_SCALE_DAMPING, "control.reflex_c_max_Nms_per_rad",
          "c_max: every damper's coefficient at full reflex activation, c = c0 + a (c_max - c0)"),
};
#define NFIELD ((int)(sizeof FIELDS / sizeof FIELDS[0]))

int hn_schema_count(void) { return NFIELD; }

const hn_field *hn_schema_get(int i) { return i >= 0 && i < NFIELD ? &FIELDS[i] : NULL; }

/* path with every "[<digits>]" written "[]" */
static void pattern_of(const char *path, char *out, size_t len)
{
    size_t o = 0;
    for (const char *p = path; *p && o + 1 < len; p++) {
        out[o++] = *p;
        if (*p == '[') {
            const char *q = p + 1;
            while (*q >= '0' && *q <= '9')
                q++;
            if (*q == ']')
                p = q - 1;
        }
    }
    out[o] = '\0';
}

const hn_field *hn_schema_find(const char *path, int column)
{
    char pat[2 * HN_NAME_LEN];
    pattern_of(path, pat, sizeof pat);
    for (int i = 0; i < NFIELD; i++)
        if (!strcmp(FIELDS[i].path, pat) &&
            (column < 0 || FIELDS[i].column < 0 || FIELDS[i].column == column))
            return &FIELDS[i];
    return NULL;
}

/* A field's mapping and key: its path without trailing "[]"s, split at the
 * last '.' ("neck.segments[].height_mm": "neck.segments[]", "height_mm"). */
static void copy_cut(char *dst, size_t len, const char *src, size_t n)
{
    if (n >= len) /* cut as snprintf would */
        n = len - 1;
    memcpy(dst, src, n);
    dst[n] = '\0';
}

static void split(const hn_field *f, char *parent, size_t plen, char *key, size_t klen)
{
    const char *p = f->path;
    size_t n = strlen(p);
    if (n >= 2 * HN_NAME_LEN) /* as the path was held before: cut to 2 HN_NAME_LEN - 1 */
        n = 2 * HN_NAME_LEN - 1;
    while (n >= 2 && p[n - 2] == '[' && p[n - 1] == ']')
        n -= 2;
    size_t dot = n;
    while (dot > 0 && p[dot - 1] != '.')
        dot--;
    if (dot == 0) { /* no '.': the whole path is the key */
        copy_cut(key, klen, p, n);
        copy_cut(parent, plen, "", 0);
    } else {
        copy_cut(key, klen, p + dot, n - dot);
        copy_cut(parent, plen, p, dot - 1);
    }
}

int hn_schema_keys(const char *section, char (*keys)[HN_SCHEMA_KEY_LEN], int max)
{
    int n = 0;
    for (int i = 0; i < NFIELD; i++) {
        char parent[2 * HN_NAME_LEN], key[2 * HN_NAME_LEN];
        split(&FIELDS[i], parent, sizeof parent, key, sizeof key);
        int seen = strcmp(parent, section) != 0;
        for (int k = 0; k < n && !seen; k++)
            seen = !strcmp(keys[k], key);
        if (seen)
            continue;
        if (n == max || strlen(key) >= HN_SCHEMA_KEY_LEN)
            return -1;
        memcpy(keys[n++], key, strlen(key) + 1);
    }
    return n;
}

/* ---- the tags ------------------------------------------------------------------ */

const char *hn_schema_tag_meaning(char tag)
{
    return tag == 'P' ? "stated in the paper"
         : tag == 'D' ? "derived from the paper's values"
         : tag == 'E' ? "an estimate"
         : tag == 'C' ? "calibrated"
                      : "untagged";
}

int hn_schema_tag_variable(char tag, int allow_paper_values)
{
    return tag == 'E' || tag == 'C' || (allow_paper_values && (tag == 'P' || tag == 'D'));
}

/* ---- Markdown -------------------------------------------------------------------- */

static const char *kind_name(hn_field_kind k)
{
    switch (k) {
    case HN_FIELD_SECTION: return "section";
    case HN_FIELD_LIST: return "list";
    case HN_FIELD_TEXT: return "text";
    case HN_FIELD_INT: return "integer";
    case HN_FIELD_NUMBER: return "number";
    case HN_FIELD_PATH: return "path";
    }
    return "";
}

static const char *scale_name(hn_scale_rule r)
{
    switch (r) {
    case HN_SCALE_NONE: return "unchanged";
    case HN_SCALE_LENGTH: return "λ_L";
    case HN_SCALE_MASS: return "λ_M";
    case HN_SCALE_DENSITY: return "λ_ρ = λ_M / λ_L³";
    case HN_SCALE_HEAD_MASS: return "λ_head (λ_M unless a head mass is given)";
    case HN_SCALE_HEAD_INERTIA: return "λ_head λ_L²";
    case HN_SCALE_NECK_RADIUS: return "λ_r (λ_L unless a neck circumference is given)";
    case HN_SCALE_NECK_MASS: return "λ_M (λ_r / λ_L)²";
    case HN_SCALE_STIFFNESS: return "λ_K = λ_E λ_L³";
    case HN_SCALE_DAMPING: return "λ_D = λ_K λ_T";
    case HN_SCALE_MECH_TIME: return "λ_T = λ_L √(λ_ρ / λ_E)";
    case HN_SCALE_REFLEX_TIME: return "λ_T if the reflex timing is scaled, else unchanged";
    case HN_SCALE_NECK_FORCE:
        return "λ_r² (λ_r: the neck-size ratio, λ_L unless a neck circumference is given)";
    case HN_SCALE_NECK_MOMENT:
        return "λ_r³ (λ_r: the neck-size ratio, λ_L unless a neck circumference is given)";
    }
    return "";
}

static const char *tag_rule_name(hn_tag_rule t)
{
    switch (t) {
    case HN_TAG_NONE: return "none";
    case HN_TAG_LINE: return "its line";
    case HN_TAG_ROW: return "its line or its key's";
    }
    return "";
}

static void bounds_text(const hn_field *f, char *out, size_t len)
{
    switch (f->check) {
    case HN_CHECK_NONE: snprintf(out, len, "—"); return;
    case HN_CHECK_PLAUSIBLE: snprintf(out, len, "[%g, %g]: %s", f->lo, f->hi, f->why); return;
    case HN_CHECK_POSITIVE: snprintf(out, len, "> 0; [%g, %g]: %s", f->lo, f->hi, f->why); return;
    case HN_CHECK_EXPECTED:
        snprintf(out, len, "%c%g, %g%c", f->lo_closed ? '[' : '(', f->lo, f->hi,
                 f->hi_closed ? ']' : ')');
        return;
    }
}

static void si_text(const hn_field *f, char *out, size_t len)
{
    if (f->kind != HN_FIELD_NUMBER)
        snprintf(out, len, "—");
    else if (f->si == HN_DEG)
        snprintf(out, len, "π/180 (rad)");
    else
        snprintf(out, len, "%g", f->si);
}

hn_status hn_schema_markdown(FILE *fp)
{
    fprintf(fp,
            "# The model file's fields\n\n"
            "Written by `tests/test_model_fields --write` from the schema table of\n"
            "`src/model/schema.c`, which the loader, scaling and the studies read; the\n"
            "test fails when this file and the table differ. Do not edit by hand.\n\n"
            "Paths: `[]` stands for any list index and for each number of a point\n"
            "(`[x, z]`); a table's numbers are `[][]` with their column. Units are the\n"
            "file's (they are in the key names); the SI factor turns a file value into\n"
            "the SI value the model computes with. Bounds are in the file's units:\n"
            "`[lo, hi]: why` a plausible range, `> 0; [lo, hi]` positive and then\n"
            "plausible, an interval with open or closed ends the field's own range.\n"
            "Scaling: how `headneck scale` changes the number. Tag: where its\n"
            "provenance comment (`# P` %s, `# D` %s, `# E` %s, `# C` %s) stands. A\n"
            "damping function gives either its table or its parameters (required: one\n"
            "of). Compiled into: the member of `struct hn_model` (`src/model/internal.h`)\n"
            "the loader fills from it.\n\n",
            hn_schema_tag_meaning('P'), hn_schema_tag_meaning('D'), hn_schema_tag_meaning('E'),
            hn_schema_tag_meaning('C'));
    fprintf(fp, "| field | kind | required | unit | SI factor | dimension | bounds | scaling | "
                "tag | compiled into | meaning |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < NFIELD; i++) {
        const hn_field *f = &FIELDS[i];
        char path[2 * HN_NAME_LEN], si[32], bounds[256];
        if (f->column >= 0)
            snprintf(path, sizeof path, "%s column %d", f->path, f->column);
        else
            snprintf(path, sizeof path, "%s", f->path);
        si_text(f, si, sizeof si);
        bounds_text(f, bounds, sizeof bounds);
        int number = f->kind == HN_FIELD_NUMBER;
        fprintf(fp, "| `%s` | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s%s |\n", path,
                kind_name(f->kind),
                f->required == 1   ? "yes"
                : f->required == 2 ? "one of"
                                   : "no",
                number && f->unit[0] ? f->unit : "—", si, number ? f->dimension : "—", bounds,
                number || f->kind == HN_FIELD_INT ? scale_name(f->scale) : "—",
                tag_rule_name(f->tag), f->compiled[0] ? f->compiled : "—", f->meaning,
                f->marks_estimate ? " (tagged E or C: the function is estimated)" : "");
    }
    return ferror(fp) ? hn_error(HN_ERR_IO, "writing the model fields' table failed") : HN_OK;
}
