/* test_fmu_neck.c - the neck's FMI 2.0 Co-Simulation FMU, as the build
 * zips it (build/headneck_female35.fmu), driven by the tests' minimal
 * master (fmi2_master.c: dlopen, fmi2Instantiate ... fmi2DoStep ...
 * fmi2FreeInstance): its archive and variables (names, limits, the sign and
 * reference of every output), agreement with `headneck cosim` (the same
 * neck through the C ABI with T1 at the steps' ends), bit-for-bit replay
 * from fmi2GetFMUstate/fmi2SetFMUstate (and serialized into another
 * instance), corrupted, truncated and foreign states refused, bad calls
 * and out-of-range values answered with fmi2Error and a logged message
 * naming the fmi2 function, and fmi2Instantiate's failure without its model
 * file (clean under the suite's AddressSanitizer pass). */
#include "testutil.h"
#include "fmi2_master.h"
#include "io/csv.h"
#include "model/neck.h"
#include "plugin/headneck_plugin.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MODEL HN_SOURCE_DIR "/models/female35.yaml"

static char fmu_dir[256];
static hn_fmi2_fmu fmu;
static hn_model *model;
static hn_loadcase *loadcase;
static hn_input *input;

/* value references by name */
enum { NIN = 11, NOUT = 10 };
/* "_host": host frame, absolute; "_flexion": about +y, flexion positive
 * (docs/model.md §14.1) */
static const char *const input_names[NIN] = {
    "t1_x_host_m",     "t1_z_host_m",     "t1_theta_flexion_rad",
    "t1_vx_host_mps",  "t1_vz_host_mps",  "t1_omega_flexion_radps",
    "t1_ax_host_mps2", "t1_az_host_mps2", "t1_alpha_flexion_radps2",
    "gravity_x_mps2",  "gravity_z_mps2"};
/* each input's limit, |value| <= it (plugin/headneck_plugin.h) */
static const double input_limit[NIN] = {
    HNP_MAX_T1_POSITION_M,   HNP_MAX_T1_POSITION_M, HNP_MAX_T1_PITCH_RAD,  HNP_MAX_T1_SPEED_MPS,
    HNP_MAX_T1_SPEED_MPS,    HNP_MAX_T1_RATE_RADPS, HNP_MAX_T1_ACCEL_MPS2, HNP_MAX_T1_ACCEL_MPS2,
    HNP_MAX_T1_ALPHA_RADPS2, HNP_MAX_GRAVITY_MPS2,  HNP_MAX_GRAVITY_MPS2};
static const char *const output_names[NOUT] = {
    "t1_load_fx_N",    "t1_load_fz_N",           "t1_load_my_Nm",   "head_x_host_m",
    "head_z_host_m",   "head_theta_flexion_rad", "head_rel_t1_deg", "upper_neck_fx_N",
    "upper_neck_fz_N", "upper_neck_my_Nm"};
static fmi2ValueReference vin[NIN], vout[NOUT], vr_case;

/* The text of the ScalarVariable named name in the model description, up
 * to its end (a static copy). */
static const char *variable(const char *md, const char *name)
{
    static char text[2048];
    char key[128];
    snprintf(key, sizeof key, "name=\"%s\"", name);
    const char *p = strstr(md, key), *end = p ? strstr(p, "</ScalarVariable>") : NULL;
    if (!p || !end || (size_t)(end - p) >= sizeof text)
        fail_msg("no ScalarVariable %s", name);
    memcpy(text, p, (size_t)(end - p));
    text[end - p] = '\0';
    return text;
}

static int group_setup(void **state)
{
    (void)state;
    hn_test_mkdtemp(fmu_dir, sizeof fmu_dir);
    char out[4096], err[2000];
    if (hn_test_run(out, sizeof out, "cd '%s' && '%s' -E tar xf '%s'", fmu_dir, HN_CMAKE_COMMAND,
                    HN_NECK_FMU) != 0) {
        print_message("unzipping %s failed: %s\n", HN_NECK_FMU, out);
        return -1;
    }
    if (hn_fmi2_load(&fmu, fmu_dir, err, sizeof err) != 0) {
        print_message("%s\n", err);
        return -1;
    }
    for (int i = 0; i < NIN; i++)
        vin[i] = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, input_names[i]);
    for (int i = 0; i < NOUT; i++)
        vout[i] = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, output_names[i]);
    vr_case = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "case_number");
    return hn_test_load_default_case(MODEL, &model, &loadcase, &input);
}

static int group_teardown(void **state)
{
    (void)state;
    hn_test_free_case(model, loadcase, input);
    hn_fmi2_unload(&fmu);
    hn_test_rmdir(fmu_dir);
    return 0;
}

/* The model whose T1 the inputs prescribe (NULL: female35). */
static const hn_model *drive_model;

/* The inputs at t: T1 as the load case prescribes it, gravity -z. */
static void inputs_at(double t, double u[NIN])
{
    hn_prescribed_t1 p;
    assert_int_equal(
        hn_neck_prescribed_t1(drive_model ? drive_model : model, loadcase, input, t, &p), HN_OK);
    for (int k = 0; k < 3; k++) {
        u[k] = p.t1.pose[k];
        u[3 + k] = p.t1.vel[k];
        u[6 + k] = p.t1.acc[k];
    }
    u[9] = 0.0;
    u[10] = -hn_neck_model_gravity(model);
}

static hn_fmi2_instance *start(const char *name, int logging, int case_number)
{
    char err[1000];
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, name, logging, err, sizeof err);
    if (!in)
        print_message("%s\n", err);
    assert_non_null(in);
    double u[NIN];
    inputs_at(0.0, u);
    fmi2Integer c = case_number;
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
    return in;
}

/* Steps k0+1 .. k0+n of h: inputs at the step's start, outputs after. */
static void steps(hn_fmi2_instance *in, int k0, int n, double h, double (*y)[NOUT])
{
    for (int k = k0; k < k0 + n; k++) {
        double u[NIN];
        inputs_at(k * h, u);
        assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
        fmi2Status s = fmu.DoStep(in->c, k * h, h, fmi2True);
        if (s != fmi2OK && in->n_messages)
            print_message("%s\n", in->messages[in->n_messages - 1].text);
        assert_int_equal(s, fmi2OK);
        assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y[k - k0]), fmi2OK);
    }
}

/* ABI 3: the head restraint through the FMU. The restraint frame follows
 * T1 rigidly (its inputs are T1's pose turned back by T1's pitch at the
 * start, and T1's velocity), as the C ABI's default does: at a 30 mm
 * backset the head touches the pad (the contact flag, a contact force) and
 * extends less than at 300 mm, where it never touches it. */
static double fmu_restraint_run(double backset_mm, double *peak_fx, int *touched)
{
    char err[1000];
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "hr", 0, err, sizeof err);
    assert_non_null(in);
    fmi2ValueReference vr_hr = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "head_restraint");
    fmi2ValueReference vr_b = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "backset_mm");
    fmi2ValueReference vr_h = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "hr_height_mm");
    fmi2ValueReference vr_c = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "contact");
    static const char *const rn[6] = {"restraint_x",  "restraint_z",  "restraint_pitch",
                                      "restraint_vx", "restraint_vz", "restraint_wy"};
    fmi2ValueReference vr_r[6], vr_cf;
    for (int k = 0; k < 6; k++)
        vr_r[k] = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, rn[k]);
    vr_cf = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "contact_fx");
    fmi2Boolean on = fmi2True;
    fmi2Real b = backset_mm, h0 = 0.0;
    fmi2Integer c = 3;
    double u[NIN], r[6], y[NOUT];
    inputs_at(0.0, u);
    const double pitch0 = u[2];
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.SetBoolean(in->c, &vr_hr, 1, &on), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, &vr_b, 1, &b), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, &vr_h, 1, &h0), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    const double h = 1e-4;
    double peak_ext = 0.0, rel0 = NAN;
    *peak_fx = 0.0;
    *touched = 0;
    for (int k = 0; k <= 2000; k++) {
        inputs_at(k * h, u);
        for (int i = 0; i < 3; i++) {
            r[i] = i < 2 ? u[i] : u[2] - pitch0;
            r[3 + i] = u[3 + i];
        }
        assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
        assert_int_equal(fmu.SetReal(in->c, vr_r, 6, r), fmi2OK);
        if (k == 0)
            assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
        else
            assert_int_equal(fmu.DoStep(in->c, (k - 1) * h, h, fmi2True), fmi2OK);
        fmi2Boolean ct;
        fmi2Real fx;
        assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
        assert_int_equal(fmu.GetBoolean(in->c, &vr_c, 1, &ct), fmi2OK);
        assert_int_equal(fmu.GetReal(in->c, &vr_cf, 1, &fx), fmi2OK);
        if (isnan(rel0))
            rel0 = y[6];
        peak_ext = fmax(peak_ext, y[6] - rel0);
        *peak_fx = fmax(*peak_fx, fx);
        *touched |= ct == fmi2True;
    }
    hn_fmi2_free_instance(in);
    return peak_ext;
}

/* Steps k0+1 .. k0+n of h with the restraint frame rigid with T1 (pitch0:
 * T1's at the start): the outputs and contact_fx after each. */
static void restraint_steps(hn_fmi2_instance *in, int k0, int n, double h, double pitch0,
                            double (*y)[NOUT + 1])
{
    static const char *const rn[6] = {"restraint_x",  "restraint_z",  "restraint_pitch",
                                      "restraint_vx", "restraint_vz", "restraint_wy"};
    fmi2ValueReference vr_r[6];
    for (int k = 0; k < 6; k++)
        vr_r[k] = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, rn[k]);
    fmi2ValueReference vr_cf = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "contact_fx");
    for (int k = k0; k < k0 + n; k++) {
        double u[NIN], r[6];
        inputs_at(k * h, u);
        for (int i = 0; i < 3; i++) {
            r[i] = i < 2 ? u[i] : u[2] - pitch0;
            r[3 + i] = u[3 + i];
        }
        assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
        assert_int_equal(fmu.SetReal(in->c, vr_r, 6, r), fmi2OK);
        assert_int_equal(fmu.DoStep(in->c, k * h, h, fmi2True), fmi2OK);
        assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y[k - k0]), fmi2OK);
        assert_int_equal(fmu.GetReal(in->c, &vr_cf, 1, &y[k - k0][NOUT]), fmi2OK);
    }
}

/* The FMU state with a head restraint in contact replays bit for bit, in
 * the same instance and, serialized, in another made without one. */
static void test_head_restraint_state_replays(void **state)
{
    (void)state;
    char err[1000];
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "hr-replay", 0, err, sizeof err);
    assert_non_null(in);
    fmi2ValueReference vr_hr = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "head_restraint");
    fmi2ValueReference vr_b = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "backset_mm");
    fmi2Boolean on = fmi2True;
    fmi2Real b = 30.0;
    fmi2Integer c = 3;
    double u[NIN];
    inputs_at(0.0, u);
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.SetBoolean(in->c, &vr_hr, 1, &on), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, &vr_b, 1, &b), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
    const double h = 5e-4;
    static double warm[320][NOUT + 1], first[40][NOUT + 1], again[40][NOUT + 1],
        other[40][NOUT + 1];
    restraint_steps(in, 0, 320, h, u[2], warm); /* to 160 ms: in contact */
    assert_true(warm[319][NOUT] > 0.0);
    fmi2FMUstate saved = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &saved), fmi2OK);
    restraint_steps(in, 320, 40, h, u[2], first);
    assert_int_equal(fmu.SetFMUstate(in->c, saved), fmi2OK);
    restraint_steps(in, 320, 40, h, u[2], again);
    assert_memory_equal(first, again, sizeof first);
    size_t size = 0;
    assert_int_equal(fmu.SerializedFMUstateSize(in->c, saved, &size), fmi2OK);
    fmi2Byte *bytes = malloc(size);
    assert_non_null(bytes);
    assert_int_equal(fmu.SerializeFMUstate(in->c, saved, bytes, size), fmi2OK);
    hn_fmi2_instance *two = start("hr-other", 0, 4); /* no restraint: the state brings it */
    fmi2FMUstate copy = NULL;
    assert_int_equal(fmu.DeSerializeFMUstate(two->c, bytes, size, &copy), fmi2OK);
    assert_int_equal(fmu.SetFMUstate(two->c, copy), fmi2OK);
    restraint_steps(two, 320, 40, h, u[2], other);
    assert_memory_equal(first, other, sizeof first);
    free(bytes);
    fmu.FreeFMUstate(two->c, &copy);
    fmu.FreeFMUstate(in->c, &saved);
    hn_fmi2_free_instance(two);
    hn_fmi2_free_instance(in);
}

static void test_head_restraint_through_the_fmu(void **state)
{
    (void)state;
    double fx30, fx300;
    int t30, t300;
    double e30 = fmu_restraint_run(30, &fx30, &t30), e300 = fmu_restraint_run(300, &fx300, &t300);
    print_message("  FMU, case 3 to 200 ms: backset 30 mm: peak extension %.2f deg, peak contact "
                  "fx %.1f N; 300 mm: %.2f deg, %.1f N\n",
                  e30, fx30, e300, fx300);
    assert_true(t30 && fx30 > 50.0);
    assert_true(!t300 && fx300 == 0.0);
    assert_true(e300 > e30);
}

static void test_archive_and_variables(void **state)
{
    (void)state;
    const char *files[] = {"modelDescription.xml", "binaries/linux64/headneck_female35.so",
                           "resources/models/female35.yaml",
                           "resources/models/loadcases/jari_synthetic.yaml",
                           "resources/models/inputs/jari_synthetic_t1.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", fmu_dir, files[i]);
        if (!hn_test_exists(path))
            fail_msg("the FMU lacks %s", files[i]);
    }
    assert_string_equal(fmu.model_identifier, "headneck_female35");
    const char *md = fmu.model_description;
    assert_non_null(strstr(md, "canHandleVariableCommunicationStepSize=\"true\""));
    assert_non_null(strstr(md, "canGetAndSetFMUstate=\"true\""));
    /* every variable of the issue, with its causality and unit */
    const char *params[] = {"case_number", "stiffness_scale", "damping_factor", "passive"};
    for (size_t i = 0; i < 4; i++)
        assert_true(hn_fmi2_value_reference(&fmu, params[i]) >= 0);
    for (int i = 0; i < NIN; i++)
        assert_true((long)vin[i] >= 0 && hn_fmi2_value_reference(&fmu, input_names[i]) >= 0);
    for (int i = 0; i < NOUT; i++)
        assert_true(hn_fmi2_value_reference(&fmu, output_names[i]) >= 0);
    assert_non_null(
        strstr(md, "name=\"t1_load_my_Nm\" valueReference=\"32\" causality=\"output\""));
    assert_non_null(strstr(md, "<Real unit=\"N.m\"/>"));
    assert_non_null(strstr(md, "name=\"gravity_z_mps2\""));
    assert_non_null(strstr(md, "unit=\"m/s2\" start=\"-9.81\""));
    assert_non_null(strstr(md, "<Unit name=\"N.m\"><BaseUnit kg=\"1\" m=\"2\" s=\"-2\"/></Unit>"));
    assert_non_null(strstr(md, "SYNTHETIC"));
    /* the names of version 1 are gone (their conventions differed from the
     * channels of the same stem) */
    const char *old[] = {"\"t1_x_m\"",     "\"t1_theta_rad\"", "\"t1_vx_mps\"",
                         "\"t1_ax_mps2\"", "\"head_x_m\"",     "\"head_theta_rad\""};
    for (size_t i = 0; i < sizeof old / sizeof old[0]; i++)
        assert_null(strstr(md, old[i]));
    /* every input states its limits (min, max), and every output its sign
     * ("> 0 ...") and, for the kinematics, its reference */
    for (int i = 0; i < NIN; i++) {
        char want[128];
        const char *v = variable(md, input_names[i]);
        snprintf(want, sizeof want, "min=\"%.17g\" max=\"%.17g\"", -input_limit[i], input_limit[i]);
        if (!strstr(v, want))
            fail_msg("%s: no %s", input_names[i], want);
    }
    for (int i = 0; i < NOUT; i++)
        if (!strstr(variable(md, output_names[i]), "&gt; 0") &&
            !strstr(variable(md, output_names[i]), "> 0"))
            fail_msg("%s: its description states no sign", output_names[i]);
    assert_non_null(strstr(variable(md, "head_x_host_m"), "absolute"));
    assert_non_null(strstr(variable(md, "head_theta_flexion_rad"), "absolute"));
    assert_non_null(strstr(variable(md, "head_rel_t1_deg"), "from its value at the start"));
    assert_non_null(strstr(variable(md, "case_number"), "min=\"1\" max=\"5\""));
    /* every unit a variable names is defined (mm, of backset_mm and
     * hr_height_mm, was not) */
    for (const char *p = strstr(md, " unit=\""); p; p = strstr(p + 1, " unit=\"")) {
        char unit[64], def[96];
        snprintf(unit, sizeof unit, "%.*s", (int)strcspn(p + 7, "\""), p + 7);
        snprintf(def, sizeof def, "<Unit name=\"%s\"", unit);
        if (!strstr(md, def))
            fail_msg("unit \"%s\" is used but not in UnitDefinitions", unit);
    }
}

/* The outputs follow the inputs as soon as they are set (direct
 * feedthrough, as ModelStructure declares): gravity and the head load
 * reached the outputs only at the next step (a head load once a T1 input
 * was touched), so a read right after fmi2SetReal gave the old value; the
 * value read is the one the next step starts from (a 10 µs step moves it
 * by less than 1 N). In initialization, inputs set after an output was
 * read start the neck again (it kept the start made at the read: the
 * active neck's tone for the old posture drifted the head 4.9° in 1 s at
 * rest). A jump of the acceleration input within its limits steps (the
 * extrapolation doubled 0 -> 1200 m/s² and failed). NULL arrays are
 * refused (the Integer and Boolean calls crashed). */
static void test_inputs_reach_the_outputs_at_once(void **state)
{
    (void)state;
    char err[1000];
    fmi2ValueReference vr_load = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "head_load_fx");
    fmi2ValueReference vr_control = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "control");
    double u[NIN] = {0}, y[NOUT];
    u[10] = -9.81;
    /* step mode: gravity, then the head load */
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "feed", 0, err, sizeof err);
    assert_non_null(in);
    fmi2Integer c = 3;
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 0.0, 1e-3, fmi2True), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    double before = y[1];
    double gz = -5.0;
    assert_int_equal(fmu.SetReal(in->c, &vin[10], 1, &gz), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    double now = y[1];
    assert_int_equal(fmu.DoStep(in->c, 1e-3, 1e-5, fmi2True), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    print_message("  gravity z -9.81 -> -5: t1_load_fz %.3f -> %.3f N at once, %.3f N 10 us on\n",
                  before, now, y[1]);
    assert_true(fabs(y[1] - before) > 5.0);
    assert_true(fabs(now - y[1]) < 1.0);
    before = y[0];
    double fx = 100.0;
    assert_int_equal(fmu.SetReal(in->c, &vr_load, 1, &fx), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    now = y[0];
    assert_int_equal(fmu.DoStep(in->c, 1e-3 + 1e-5, 1e-5, fmi2True), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    print_message("  head load fx 0 -> 100 N: t1_load_fx %.3f -> %.3f N at once, %.3f N 10 us on\n",
                  before, now, y[0]);
    assert_true(fabs(y[0] - before) > 5.0);
    assert_true(fabs(now - y[0]) < 1.0);
    /* a jump of T1's acceleration within its limit */
    double a = 1200.0;
    assert_int_equal(fmu.SetReal(in->c, &vin[6], 1, &a), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 1e-3 + 2e-5, 1e-4, fmi2True), fmi2OK);
    /* NULL arrays: refused, not a crash */
    assert_int_equal(fmu.GetInteger(in->c, NULL, 1, NULL), fmi2Error);
    assert_int_equal(fmu.GetBoolean(in->c, NULL, 1, NULL), fmi2Error);
    assert_int_equal(fmu.GetString(in->c, NULL, 1, NULL), fmi2Error);
    assert_int_equal(fmu.SetDebugLogging(in->c, fmi2True, 2, NULL), fmi2Error);
    assert_true(hn_fmi2_logged(in, "fmi2SetDebugLogging: 2 categories, no array (NULL)"));
    hn_fmi2_free_instance(in);
    for (int k = 0; k < 2; k++) { /* an error ends an instance's calls: one each */
        in = hn_fmi2_instantiate(&fmu, "null", 0, err, sizeof err);
        assert_non_null(in);
        assert_int_equal(k ? fmu.SetBoolean(in->c, NULL, 1, NULL)
                           : fmu.SetInteger(in->c, NULL, 1, NULL),
                         fmi2Error);
        assert_true(
            hn_fmi2_logged(in, k ? "fmi2SetBoolean: NULL arrays" : "fmi2SetInteger: NULL arrays"));
        hn_fmi2_free_instance(in);
    }
    /* initialization: an output read, then T1's pitch set; the active neck
     * holds the posture it starts from */
    in = hn_fmi2_instantiate(&fmu, "init", 0, err, sizeof err);
    assert_non_null(in);
    fmi2Integer ctl = 1;
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_control, 1, &ctl), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK); /* starts the neck */
    u[2] = -0.3;
    assert_int_equal(fmu.SetReal(in->c, &vin[2], 1, &u[2]), fmi2OK);
    assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
    double worst = 0.0;
    for (int k = 0; k < 1000; k++) {
        assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
        assert_int_equal(fmu.DoStep(in->c, k * 1e-3, 1e-3, fmi2True), fmi2OK);
        assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
        worst = fmax(worst, fabs(y[6]));
    }
    print_message("  T1 pitched after a read in initialization: the head moves %.3g deg in 1 s\n",
                  worst);
    assert_true(worst < 0.5);
    hn_fmi2_free_instance(in);
}

/* The FMU at 0.1 ms steps against `headneck cosim` at 0.1 ms. */
static void test_fmu_agrees_with_cosim(void **state)
{
    (void)state;
    char csv[512], out[16384];
    snprintf(csv, sizeof csv, "%s/cosim.csv", fmu_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s cosim %s --case 3 --step-ms 0.1 --quiet --out %s", HN_CLI,
                                 MODEL, csv),
                     0);
    hn_table t;
    assert_int_equal(hn_table_read(csv, &t), HN_OK);
    assert_int_equal(t.nrow, 251);

    hn_fmi2_instance *in = start("neck", 0, 3);
    static double y[2500][NOUT];
    const double h = 1e-4;
    steps(in, 0, 2500, h, y);
    const char *cols[] = {"head_rel_t1_deg", "t1_load_fx_N", "t1_load_fz_N", "t1_load_my_Nm",
                          "upper_neck_fx_N"};
    const int which[] = {6, 0, 1, 2, 7};
    const double tol[] = {0.01, 0.2, 0.2, 0.02, 0.2};
    for (int c = 0; c < 5; c++) {
        const double *ref = hn_table_require(&t, cols[c]);
        assert_non_null(ref);
        double worst = 0, peak = 0;
        for (int r = 1; r <= 250; r++) {
            worst = fmax(worst, fabs(y[r * 10 - 1][which[c]] - ref[r]));
            peak = fmax(peak, fabs(ref[r]));
        }
        print_message("  %-16s max |FMU - cosim| %.2e (peak %.3g)\n", cols[c], worst, peak);
        assert_true(worst < tol[c]);
    }
    assert_int_equal(fmu.Terminate(in->c), fmi2OK);
    assert_int_equal(in->n_errors, 0);
    hn_fmi2_free_instance(in);
    hn_table_free(&t);
}

static void test_fmu_state_replays_bit_for_bit(void **state)
{
    (void)state;
    const double h = 5e-4;
    hn_fmi2_instance *in = start("replay", 0, 3);
    static double warm[160][NOUT], first[40][NOUT], again[40][NOUT], other[40][NOUT];
    steps(in, 0, 160, h, warm);
    fmi2FMUstate saved = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &saved), fmi2OK);
    steps(in, 160, 40, h, first);
    assert_int_equal(fmu.SetFMUstate(in->c, saved), fmi2OK);
    steps(in, 160, 40, h, again);
    assert_memory_equal(first, again, sizeof first);
    assert_true(first[39][6] != warm[159][6]);

    /* serialized, into another instance */
    size_t size = 0;
    assert_int_equal(fmu.SerializedFMUstateSize(in->c, saved, &size), fmi2OK);
    fmi2Byte *bytes = malloc(size);
    assert_non_null(bytes);
    assert_int_equal(fmu.SerializeFMUstate(in->c, saved, bytes, size), fmi2OK);
    hn_fmi2_instance *two = start("other", 0, 4); /* another case: the state brings its own */
    fmi2FMUstate copy = NULL;
    assert_int_equal(fmu.DeSerializeFMUstate(two->c, bytes, size, &copy), fmi2OK);
    assert_int_equal(fmu.SetFMUstate(two->c, copy), fmi2OK);
    steps(two, 160, 40, h, other);
    assert_memory_equal(first, other, sizeof first);
    fmi2Integer c;
    assert_int_equal(fmu.GetInteger(two->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(c, 3);
    free(bytes);
    fmu.FreeFMUstate(two->c, &copy);
    fmu.FreeFMUstate(in->c, &saved);
    assert_null(saved);
    hn_fmi2_free_instance(two);
    hn_fmi2_free_instance(in);
}

static void test_bad_calls_return_fmi2Error_with_a_message(void **state)
{
    (void)state;
    char err[1000];
    /* a step before initialization */
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "early", 0, err, sizeof err);
    assert_non_null(in);
    assert_int_equal(fmu.DoStep(in->c, 0.0, 1e-3, fmi2True), fmi2Error);
    assert_true(hn_fmi2_logged(in, "fmi2DoStep: not allowed in the instantiated mode"));
    hn_fmi2_free_instance(in);

    in = start("bad", 1, 3);
    fmi2FMUstate ok = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &ok), fmi2OK);
    assert_true(hn_fmi2_logged(in, "fmi2Instantiate: model")); /* logCalls is on */
    /* a NaN input */
    double nan = NAN;
    assert_int_equal(fmu.SetReal(in->c, &vin[6], 1, &nan), fmi2Error);
    assert_true(hn_fmi2_logged(
        in, "fmi2SetReal: t1_ax_host_mps2 (value reference 16) = nan is not a finite"));
    /* in the error mode only restoring helps */
    assert_int_equal(fmu.DoStep(in->c, 0.0, 1e-3, fmi2True), fmi2Error);
    assert_true(hn_fmi2_logged(in, "not allowed in the error mode"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    /* a negative step, a zero step, the wrong time */
    assert_int_equal(fmu.DoStep(in->c, 0.0, -1e-3, fmi2True), fmi2Error);
    assert_true(hn_fmi2_logged(in, "communicationStepSize = -0.001 must be positive"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 0.0, 0.0, fmi2True), fmi2Error);
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 0.5, 1e-3, fmi2True), fmi2Error);
    assert_true(hn_fmi2_logged(in, "is not the FMU's time"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    /* fixed parameters after initialization, unknown references */
    fmi2Integer five = 5;
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &five), fmi2Error);
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    fmi2ValueReference nobody = 999;
    double v;
    assert_int_equal(fmu.GetReal(in->c, &nobody, 1, &v), fmi2Error);
    assert_true(hn_fmi2_logged(in, "no Real variable has value reference 999"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    /* after all that it steps as a fresh instance does */
    static double y[5][NOUT], fresh[5][NOUT];
    steps(in, 0, 5, 1e-3, y);
    hn_fmi2_instance *ref = start("fresh", 0, 3);
    steps(ref, 0, 5, 1e-3, fresh);
    assert_memory_equal(y, fresh, sizeof y);
    fmu.FreeFMUstate(in->c, &ok);
    hn_fmi2_free_instance(ref);
    hn_fmi2_free_instance(in);

    /* a case the model does not have; a foreign GUID */
    in = hn_fmi2_instantiate(&fmu, "case9", 0, err, sizeof err);
    fmi2Integer nine = 9;
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &nine), fmi2Error);
    assert_true(hn_fmi2_logged(in, "case_number 9"));
    hn_fmi2_free_instance(in);
    char guid[256];
    snprintf(guid, sizeof guid, "%s", fmu.guid);
    snprintf(fmu.guid, sizeof fmu.guid, "{00000000-0000-0000-0000-000000000000}");
    assert_null(hn_fmi2_instantiate(&fmu, "foreign", 0, err, sizeof err));
    assert_non_null(strstr(err, "does not match"));
    snprintf(fmu.guid, sizeof fmu.guid, "%s", guid);
}

/* The values and every input's limit edge: accepted just inside,
 * refused just outside with fmi2Error and a message naming fmi2SetReal
 * (issue 20, row 7). A refused call changes nothing. */
static void test_out_of_range_values_refused(void **state)
{
    (void)state;
    hn_fmi2_instance *in = start("limits", 0, 3);
    fmi2FMUstate ok = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &ok), fmi2OK);
    double big = 1e8;
    assert_int_equal(fmu.SetReal(in->c, &vin[3], 1, &big), fmi2Error);
    assert_true(hn_fmi2_logged(
        in, "fmi2SetReal: t1_vx_host_mps (value reference 13) = 1e+08 m/s: expected -50 .. 50"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    double pitch = 1e6;
    assert_int_equal(fmu.SetReal(in->c, &vin[2], 1, &pitch), fmi2Error);
    assert_true(hn_fmi2_logged(in, "fmi2SetReal: t1_theta_flexion_rad (value reference 12) = "
                                   "1e+06 rad: expected"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    for (int i = 0; i < NIN; i++)
        for (int sign = -1; sign <= 1; sign += 2) {
            double edge = sign * input_limit[i], beyond = nextafter(edge, sign * INFINITY);
            assert_int_equal(fmu.SetReal(in->c, &vin[i], 1, &edge), fmi2OK);
            int before = in->n_errors;
            assert_int_equal(fmu.SetReal(in->c, &vin[i], 1, &beyond), fmi2Error);
            assert_int_equal(in->n_errors, before + 1);
            assert_true(hn_fmi2_logged(in, input_names[i]));
            assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
        }
    /* a refused value changed nothing: the state's inputs stand */
    double u[NIN], v[NIN];
    inputs_at(0.0, u);
    assert_int_equal(fmu.GetReal(in->c, vin, NIN, v), fmi2OK);
    assert_memory_equal(u, v, sizeof u);
    /* steps: 10 µs .. 1 s */
    assert_int_equal(fmu.DoStep(in->c, 0.0, 1e-6, fmi2True), fmi2Error);
    assert_true(hn_fmi2_logged(in, "fmi2DoStep: communicationStepSize = 1e-06 s: expected 1e-05 .. "
                                   "1 s"));
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 0.0, 1.5, fmi2True), fmi2Error);
    assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    assert_int_equal(fmu.DoStep(in->c, 0.0, HNP_MIN_STEP_S, fmi2True), fmi2OK);
    fmu.FreeFMUstate(in->c, &ok);
    hn_fmi2_free_instance(in);

    /* parameters before initialization: stiffness 0 .. 10, damping 0 .. 100,
     * case_number 1 .. 5 (0 and 6 refused) */
    char err[1000];
    in = hn_fmi2_instantiate(&fmu, "parameters", 0, err, sizeof err);
    assert_non_null(in);
    const fmi2ValueReference vs =
        (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "stiffness_scale");
    const fmi2ValueReference vd =
        (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "damping_factor");
    assert_int_equal(fmu.GetFMUstate(in->c, &ok), fmi2OK);
    const struct {
        fmi2ValueReference vr;
        double max;
    } par[2] = {{vs, HNP_MAX_STIFFNESS_SCALE}, {vd, HNP_MAX_DAMPING_FACTOR}};
    for (int k = 0; k < 2; k++) {
        double edge = par[k].max, beyond = nextafter(par[k].max, INFINITY), neg = -1e-300;
        assert_int_equal(fmu.SetReal(in->c, &par[k].vr, 1, &edge), fmi2OK);
        assert_int_equal(fmu.SetReal(in->c, &par[k].vr, 1, &beyond), fmi2Error);
        assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
        assert_int_equal(fmu.SetReal(in->c, &par[k].vr, 1, &neg), fmi2Error);
        assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    }
    for (fmi2Integer c = 0; c <= 6; c += 6) {
        assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2Error);
        assert_true(hn_fmi2_logged(in, "fmi2SetInteger: case_number"));
        assert_int_equal(fmu.SetFMUstate(in->c, ok), fmi2OK);
    }
    fmu.FreeFMUstate(in->c, &ok);
    hn_fmi2_free_instance(in);
}

/* The serialized state with any one byte changed, cut short or extended,
 * or saved with another model file, is refused by
 * fmi2DeSerializeFMUstate (issue 20, row 7); the good one still replays. */
static void test_corrupted_or_foreign_state_refused(void **state)
{
    (void)state;
    const double h = 1e-3;
    hn_fmi2_instance *in = start("corrupt", 0, 3);
    static double y[20][NOUT], first[5][NOUT], again[5][NOUT];
    steps(in, 0, 20, h, y);
    fmi2FMUstate saved = NULL, copy = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &saved), fmi2OK);
    steps(in, 20, 5, h, first);
    size_t size = 0;
    assert_int_equal(fmu.SerializedFMUstateSize(in->c, saved, &size), fmi2OK);
    fmi2Byte *good = malloc(size + 1), *bad = malloc(size + 1);
    assert_non_null(good);
    assert_non_null(bad);
    assert_int_equal(fmu.SerializeFMUstate(in->c, saved, good, size), fmi2OK);
    int refused = 0;
    for (size_t i = 0; i < size; i++) {
        memcpy(bad, good, size);
        bad[i] = (fmi2Byte)(bad[i] ^ 0xff);
        if (fmu.DeSerializeFMUstate(in->c, bad, size, &copy) == fmi2Error && !copy)
            refused++;
        else
            fail_msg("byte %zu of %zu flipped: deserialized", i, size);
    }
    print_message("  %d of %zu single-byte corruptions of the serialized state refused\n", refused,
                  size);
    memcpy(bad, good, size);
    bad[size - 8] = (fmi2Byte)(bad[size - 8] ^ 0x01); /* in the neck's part */
    assert_int_equal(fmu.DeSerializeFMUstate(in->c, bad, size, &copy), fmi2Error);
    assert_true(hn_fmi2_logged(in, "fmi2DeSerializeFMUstate: the state is corrupted"));
    assert_int_equal(fmu.DeSerializeFMUstate(in->c, good, size - 1, &copy), fmi2Error);
    assert_true(hn_fmi2_logged(in, "truncated or extended"));
    assert_int_equal(fmu.DeSerializeFMUstate(in->c, good, 10, &copy), fmi2Error);
    memcpy(bad, good, size);
    assert_int_equal(fmu.DeSerializeFMUstate(in->c, bad, size + 1, &copy), fmi2Error);
    assert_null(copy);
    /* the good bytes still replay the steps */
    assert_int_equal(fmu.DeSerializeFMUstate(in->c, good, size, &copy), fmi2OK);
    assert_int_equal(fmu.SetFMUstate(in->c, copy), fmi2OK);
    steps(in, 20, 5, h, again);
    assert_memory_equal(first, again, sizeof first);

    /* an FMU whose model file differs (one comment line added) refuses it */
    char other[512], out[2000], err[1000];
    snprintf(other, sizeof other, "%s/other_resources", fmu_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "cp -r '%s/resources' '%s' && echo '# another model' >> "
                                 "'%s/models/female35.yaml'",
                                 fmu_dir, other, other),
                     0);
    hn_fmi2_instance *two = hn_fmi2_instantiate_at(&fmu, "other", 0, other, err, sizeof err);
    assert_non_null(two);
    fmi2FMUstate theirs = NULL;
    assert_int_equal(fmu.DeSerializeFMUstate(two->c, good, size, &theirs), fmi2Error);
    assert_true(hn_fmi2_logged(two, "saved with another model file"));
    hn_fmi2_free_instance(two);
    free(bad);
    free(good);
    fmu.FreeFMUstate(in->c, &copy);
    fmu.FreeFMUstate(in->c, &saved);
    hn_fmi2_free_instance(in);
}

/* fmi2Instantiate with a resource location that lacks the model file
 * returns NULL with a message naming the file. It used to format the
 * message from the freed instance (a use after free the suite's
 * AddressSanitizer pass reports). */
static void test_instantiate_without_model_file(void **state)
{
    (void)state;
    char empty[512], err[1000];
    snprintf(empty, sizeof empty, "%s/empty_resources", fmu_dir);
    assert_int_equal(mkdir(empty, 0755), 0);
    for (int logging = 0; logging <= 1; logging++) {
        assert_null(hn_fmi2_instantiate_at(&fmu, "nomodel", logging, empty, err, sizeof err));
        if (!strstr(err, "fmi2Instantiate: cannot read the model file") ||
            !strstr(err, "empty_resources/models/female35.yaml"))
            fail_msg("message: %s", err);
    }
    /* and a resource location that is no file:// URI: refused too */
    char nouri[1200];
    snprintf(nouri, sizeof nouri, "%s", "relative/resources");
    assert_null(hn_fmi2_instantiate_at(&fmu, "relative", 0, nouri, err, sizeof err));
    /* a '%' without two hexadecimal digits: refused (a "%2" at the URI's
     * end was decoded and the copy ran on past the string's NUL; the URI
     * is allocated to its length, so AddressSanitizer sees any read past
     * it); the same URI decoded right instantiates */
    static const char *const bad[] = {"%2", "%7", "%2g", "% 4", "%+4", "%00"};
    char good[1200];
    snprintf(good, sizeof good, "file://%s/resources", fmu_dir);
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        size_t n = strlen(good) + strlen(bad[k]) + 1;
        char *uri = malloc(n);
        assert_non_null(uri);
        snprintf(uri, n, "%s%s", good, bad[k]);
        hn_fmi2_instance *in = hn_fmi2_instantiate_uri(&fmu, "badescape", 0, uri, err, sizeof err);
        if (in || !strstr(err, "not followed by two hexadecimal digits"))
            fail_msg("%s: %s", uri, in ? "instantiated" : err);
        free(uri);
    }
    snprintf(good, sizeof good, "file://%s/resource%%73", fmu_dir); /* %73: 's' */
    hn_fmi2_instance *in = hn_fmi2_instantiate_uri(&fmu, "escaped", 0, good, err, sizeof err);
    if (!in)
        fail_msg("%s: %s", good, err);
    hn_fmi2_free_instance(in);
}

/* The conventions the names say (issue 20, row 10): at t = 0 of case 3 the
 * FMU's head_rel_t1_deg (extension +, from the start) is 0 while the C
 * ABI's head_rel_t1_flexion_rad (from the neutral posture) is the case's
 * +8°; head_theta_flexion_rad is absolute, flexion +. */
static void test_outputs_carry_the_conventions_their_names_say(void **state)
{
    (void)state;
    hn_fmi2_instance *in = start("conventions", 0, 3);
    double y[NOUT];
    assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
    assert_true(y[6] == 0.0);
    /* the same neck through the C ABI */
    hnp_neck *n = NULL;
    assert_int_equal(hnp_neck_create(MODEL, 3, &n), HNP_OK);
    double u[NIN];
    inputs_at(0.0, u);
    hnp_t1 t1 = {{u[0], u[1], u[2]}, {u[3], u[4], u[5]}, {u[6], u[7], u[8]}};
    hnp_output o;
    assert_int_equal(hnp_neck_start(n, 0.0, &t1, (double[2]){u[9], u[10]}, &o), HNP_OK);
    print_message("  t = 0: FMU head_rel_t1_deg %g, ABI head_rel_t1_flexion_rad %.4f (%.3f deg), "
                  "head_theta_flexion_rad %.4f\n",
                  y[6], o.head_rel_t1_flexion_rad, o.head_rel_t1_flexion_rad * 180 / M_PI, y[5]);
    assert_true(fabs(o.head_rel_t1_flexion_rad * 180 / M_PI - 8.0) < 0.5);
    /* T1 upright at t = 0, so the head's absolute angle is its angle rel. T1 */
    assert_near(y[5], o.head_rel_t1_flexion_rad + u[2], 1e-12);
    assert_near(y[5], o.head_pose[2], 1e-12);
    hnp_neck_free(n);
    hn_fmi2_free_instance(in);
}

/* The parameter control (docs/model.md §17): T1 upright and at rest, gravity
 * on, 1 ms steps from case 3's settled posture. control 0 (the paper's neck)
 * falls; 1 (posture) holds the head within 1° over 5 s and the load on T1 is
 * the weight of head and neck; a state saved with control 2 replays bit
 * for bit; values outside 0..2 are refused. */
static void test_control_parameter_at_rest(void **state)
{
    (void)state;
    fmi2ValueReference vr_control = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "control");
    assert_int_equal(vr_control, 40);
    const char *md = variable(fmu.model_description, "control");
    assert_non_null(strstr(md, "causality=\"parameter\""));
    double fall = 0.0, worst = 0.0, fz = 0.0;
    const double h = 1e-3;
    for (int mode = 0; mode <= 1; mode++) {
        char err[1000];
        hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "rest", 0, err, sizeof err);
        assert_non_null(in);
        double u[NIN] = {0}, y[NOUT];
        u[10] = -9.81;
        fmi2Integer c = 3, ctl = mode;
        assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
        assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
        assert_int_equal(fmu.SetInteger(in->c, &vr_control, 1, &ctl), fmi2OK);
        assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
        assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
        assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
        int n = mode ? 5000 : 250;
        for (int k = 0; k < n; k++) {
            assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
            assert_int_equal(fmu.DoStep(in->c, k * h, h, fmi2True), fmi2OK);
            assert_int_equal(fmu.GetReal(in->c, vout, NOUT, y), fmi2OK);
            if (mode)
                worst = fmax(worst, fabs(y[6])); /* head_rel_t1_deg, from its start */
        }
        if (mode)
            fz = y[1];
        else
            fall = y[6];
        fmu.Terminate(in->c);
        hn_fmi2_free_instance(in);
    }
    print_message("  FMU at rest: control 0 the head falls %.2f deg in 250 ms; control 1 it "
                  "moves %.3g deg over 5 s, load on T1 fz %.4f N\n",
                  -fall, worst, fz);
    assert_true(-fall > 30.0); /* head_rel_t1_deg is extension positive */
    assert_true(worst < 1.0);
    assert_true(fabs(-fz - (3.47 + 0.663) * 9.81) < 0.01 * 40.5);
    /* control 2 on the prescribed pulse: the state replays bit for bit */
    char err[1000];
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "ctl2", 0, err, sizeof err);
    assert_non_null(in);
    double u[NIN];
    inputs_at(0.0, u);
    fmi2Integer c = 3, two = 2, got = -1;
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_control, 1, &two), fmi2OK);
    assert_int_equal(fmu.GetInteger(in->c, &vr_control, 1, &got), fmi2OK);
    assert_int_equal(got, 2);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    assert_int_equal(fmu.ExitInitializationMode(in->c), fmi2OK);
    static double y1[100][NOUT], y2[100][NOUT], y0[60][NOUT];
    steps(in, 0, 60, h, y0);
    fmi2FMUstate st = NULL;
    assert_int_equal(fmu.GetFMUstate(in->c, &st), fmi2OK);
    steps(in, 60, 100, h, y1);
    assert_int_equal(fmu.SetFMUstate(in->c, st), fmi2OK);
    steps(in, 60, 100, h, y2);
    assert_memory_equal(y1, y2, sizeof y1);
    assert_int_equal(fmu.FreeFMUstate(in->c, &st), fmi2OK);
    fmu.Terminate(in->c);
    hn_fmi2_free_instance(in);
    in = hn_fmi2_instantiate(&fmu, "bad", 0, err, sizeof err);
    assert_non_null(in);
    fmi2Integer bad = 3;
    assert_int_equal(fmu.SetInteger(in->c, &vr_control, 1, &bad), fmi2Error);
    assert_non_null(strstr(in->messages[in->n_messages - 1].text, "control 3"));
    hn_fmi2_free_instance(in);
}

/* The largest |head_rel_t1_deg| of case 3 through the FMU with the
 * parameters model and control (h = 0.1 ms, 250 ms, T1 as female35's load
 * case prescribes it); NAN if the neck does not start (the message in
 * why). */
static double fmu_peak(int model_value, int control, char *why, size_t len)
{
    fmi2ValueReference vr_model = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "model");
    fmi2ValueReference vr_control = (fmi2ValueReference)hn_fmi2_value_reference(&fmu, "control");
    char err[1000];
    hn_fmi2_instance *in = hn_fmi2_instantiate(&fmu, "model", 0, err, sizeof err);
    assert_non_null(in);
    double u[NIN];
    inputs_at(0.0, u);
    fmi2Integer c = 3, m = model_value, ctl = control;
    assert_int_equal(fmu.SetupExperiment(in->c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_case, 1, &c), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_model, 1, &m), fmi2OK);
    assert_int_equal(fmu.SetInteger(in->c, &vr_control, 1, &ctl), fmi2OK);
    assert_int_equal(fmu.EnterInitializationMode(in->c), fmi2OK);
    assert_int_equal(fmu.SetReal(in->c, vin, NIN, u), fmi2OK);
    double peak = NAN;
    if (fmu.ExitInitializationMode(in->c) != fmi2OK) {
        snprintf(why, len, "%s", in->n_messages ? in->messages[in->n_messages - 1].text : "");
    } else {
        static double y[2500][NOUT];
        steps(in, 0, 2500, 1e-4, y);
        peak = 0.0;
        for (int k = 0; k < 2500; k++)
            peak = fmax(peak, fabs(y[k][6]));
        fmu.Terminate(in->c);
    }
    hn_fmi2_free_instance(in);
    return peak;
}

/* The parameter model (value reference 57) chooses the bundled model,
 * independent of control: each choice gives that model file's answer
 * (the peak head angle of case 3 against `headneck cosim` of the same file
 * through the C ABI, as test_fmu_agrees_with_cosim's 0.01°), the models'
 * answers differ from one another by far more, model 0 keeps the FMU's
 * first behaviour, and control on a model without a control block is
 * refused with its reason. */
static void test_model_parameter(void **state)
{
    (void)state;
    static const char *const names[] = {NULL,
                                        "female35",
                                        "female35_perlevel",
                                        "female35_passive_perlevel",
                                        "female35_passive_calibrated",
                                        "female35_active",
                                        "male50"};
    assert_int_equal(hn_fmi2_value_reference(&fmu, "model"), 57);
    assert_int_equal(hn_fmi2_value_reference(&fmu, "control"), 40); /* unchanged */
    const char *md = variable(fmu.model_description, "model");
    assert_non_null(strstr(md, "causality=\"parameter\""));
    assert_non_null(strstr(md, "max=\"6\""));
    double peaks[7];
    char why[1000], csv[512], out[16384];
    for (int k = 1; k <= 6; k++) {
        /* T1 as the load case prescribes it for this model (its accelerometer origin) */
        char path[512];
        snprintf(path, sizeof path, "%s/resources/models/%s.yaml", fmu_dir, names[k]);
        hn_model *m = hn_test_load_model(path);
        assert_non_null(m);
        drive_model = m;
        peaks[k] = fmu_peak(k, 0, why, sizeof why);
        drive_model = NULL;
        hn_model_free(m);
        assert_false(isnan(peaks[k]));
        snprintf(csv, sizeof csv, "%s/cosim_%s.csv", fmu_dir, names[k]);
        assert_int_equal(hn_test_run(out, sizeof out,
                                     "%s cosim %s/resources/models/%s.yaml --case 3 --control none "
                                     "--step-ms 0.1 --quiet --out %s",
                                     HN_CLI, fmu_dir, names[k], csv),
                         0);
        hn_table t;
        assert_int_equal(hn_table_read(csv, &t), HN_OK);
        const double *ref = hn_table_require(&t, "head_rel_t1_deg");
        assert_non_null(ref);
        double peak = 0.0;
        for (size_t r = 0; r < t.nrow; r++)
            peak = fmax(peak, fabs(ref[r]));
        hn_table_free(&t);
        print_message("  model %d (%s), control 0: peak head rel. T1 %.4f deg; cosim %.4f\n", k,
                      names[k], peaks[k], peak);
        assert_true(fabs(peaks[k] - peak) < 0.01);
    }
    /* each answer is its file's: ignoring the parameter would give female35's six times */
    for (int k = 2; k <= 6; k++)
        assert_true(fabs(peaks[k] - peaks[1]) > 0.5);
    assert_true(fabs(peaks[2] - peaks[3]) > 1.0); /* uncalibrated against calibrated */
    /* model 0: control chooses, as before (female35 for 0, female35_active else) */
    assert_true(fmu_peak(0, 0, why, sizeof why) == peaks[1]);
    double active = fmu_peak(5, 2, why, sizeof why);
    assert_true(fmu_peak(0, 2, why, sizeof why) == active);
    assert_true(fabs(active - peaks[5]) > 1.0); /* control applies to the chosen model */
    print_message("  model 5 with control 2: %.4f deg (model 0, control 2: the same)\n", active);
    /* control on a model without a control block */
    assert_true(isnan(fmu_peak(1, 1, why, sizeof why)));
    print_message("  model 1 with control 1: %s\n", why);
    assert_non_null(strstr(why, "control"));
    assert_non_null(strstr(why, "female35.yaml"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_archive_and_variables),
        cmocka_unit_test(test_head_restraint_through_the_fmu),
        cmocka_unit_test(test_head_restraint_state_replays),
        cmocka_unit_test(test_fmu_agrees_with_cosim),
        cmocka_unit_test(test_fmu_state_replays_bit_for_bit),
        cmocka_unit_test(test_bad_calls_return_fmi2Error_with_a_message),
        cmocka_unit_test(test_out_of_range_values_refused),
        cmocka_unit_test(test_corrupted_or_foreign_state_refused),
        cmocka_unit_test(test_instantiate_without_model_file),
        cmocka_unit_test(test_outputs_carry_the_conventions_their_names_say),
        cmocka_unit_test(test_control_parameter_at_rest),
        cmocka_unit_test(test_model_parameter),
        cmocka_unit_test(test_inputs_reach_the_outputs_at_once),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
