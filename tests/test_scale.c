/*
 * test_scale.c - `headneck scale` (docs/model.md §15, src/scale.c), through the
 * command-line program and hn_model_load of what it writes:
 *  - scaling by 1 reproduces the source model's numbers exactly;
 *  - scaling twice equals scaling once by the product;
 *  - every scaled quantity is its source times the factor, against factors
 *    worked out by hand for 175 cm / 78 kg -> 160 cm / 50 kg, and the
 *    overrides and reflex timing do what the header says;
 *  - the scaling law in the dynamics: a scaled model's free oscillation
 *    (T1 fixed, no gravity, no damping) has lambda_T times the period;
 *  - bad calls exit non-zero with a clear message and leave no file.
 */
#include "testutil.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */

#define MALE50 HN_SOURCE_DIR "/models/male50.yaml"
#define FEMALE35 HN_SOURCE_DIR "/models/female35.yaml"

/* Factors worked out by hand for 175 cm / 78 kg -> 160 cm / 50 kg:
 *   lambda_L   = 160 / 175 = 32 / 35                      = 0.9142857142857
 *   lambda_M   = 50 / 78 = 25 / 39                        = 0.6410256410256
 *   lambda_L^2 = 1024 / 1225                              = 0.8359183673469
 *   lambda_L^3 = 32768 / 42875                            = 0.7642682215743
 *   lambda_rho = (25/39) / (32768/42875) = 1071875 / 1277952 = 0.8387443346855
 *   lambda_T   = lambda_L sqrt(lambda_rho) = 0.9142857142857 x 0.9158298612109
 *                                                         = 0.8373301588214
 *   lambda_I   = lambda_M lambda_L^2 = 25600 / 47775 = 1024 / 1911 = 0.5358451072737
 *   lambda_K   = lambda_E lambda_L^3 (lambda_E = 1)       = 0.7642682215743
 *   lambda_D   = lambda_K lambda_T = 0.7642682215743 x 0.8373301588214
 *                                                         = 0.6399448313530 */
#define LAMBDA_L 0.9142857142857
#define LAMBDA_M 0.6410256410256
#define LAMBDA_RHO 0.8387443346855
#define LAMBDA_T 0.8373301588214
#define LAMBDA_I 0.5358451072737
#define LAMBDA_K 0.7642682215743
#define LAMBDA_D 0.6399448313530
#define HAND 1e-12 /* the hand values carry 13 digits */

/* What each kind of number is multiplied by. */
typedef struct factors {
    double L, neck_M, neck_I, head_M, head_I, K, D, T, time; /* T: mechanical, time: reflex */
} factors;

static const factors ONE = {1, 1, 1, 1, 1, 1, 1, 1, 1};

static hn_model *load(const char *path)
{
    hn_model *m = NULL;
    if (hn_model_load(path, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    return m;
}

/* |got - f x want| within rel (relative; rel = 0 asks for equality). */
static void near_rel(double got, double want, double f, double rel, const char *what, int i)
{
    double expect = f * want;
    if (!(fabs(got - expect) <= rel * fabs(expect)))
        fail_msg("%s[%d]: got %.15g, expected %.15g x %.15g = %.15g", what, i, got, want, f,
                 expect);
}

/* Every number of the compiled model b against a's times its factor. */
static void compare_models(const hn_model *b, const hn_model *a, const factors *f, double rel)
{
    assert_int_equal(b->nbody, a->nbody);
    for (int k = 0; k < a->nbody; k++) {
        const hn_body *p = &a->body[k], *q = &b->body[k];
        int head = k == a->nbody - 1;
        near_rel(q->mass_kg, p->mass_kg, head ? f->head_M : f->neck_M, rel, "mass", k);
        near_rel(q->pitch_inertia_kgm2, p->pitch_inertia_kgm2, head ? f->head_I : f->neck_I, rel,
                 "inertia", k);
        for (int j = 0; j < 2; j++) {
            near_rel(q->com_m[j], p->com_m[j], f->L, rel, "com", k);
            near_rel(q->joint_in_parent_m[j], p->joint_in_parent_m[j], f->L, rel, "joint", k);
            near_rel(q->upper_joint_m[j], p->upper_joint_m[j], f->L, rel, "upper joint", k);
        }
        near_rel(q->tangent_angle_rad, p->tangent_angle_rad, 1, rel, "tangent angle", k);
        near_rel(q->height_m, p->height_m, f->L, rel, "height", k);
    }
    for (int j = 0; j < 2; j++) {
        near_rel(b->oc_in_t1_m[j], a->oc_in_t1_m[j], f->L, rel, "OC in T1", j);
        near_rel(b->t1_accelerometer_m[j], a->t1_accelerometer_m[j], f->L, rel, "T1 accel.", j);
    }
    assert_int_equal(b->spring.n, a->spring.n);
    for (int i = 0; i < a->spring.n; i++) {
        near_rel(b->spring.x[i], a->spring.x[i], 1, rel, "curve angle", i);
        near_rel(b->spring.y[i], a->spring.y[i], f->K, rel, "curve torque", i);
    }
    near_rel(b->rom_flexion_rad, a->rom_flexion_rad, 1, rel, "rom flexion", 0);
    near_rel(b->rom_extension_rad, a->rom_extension_rad, 1, rel, "rom extension", 0);
    near_rel(b->stop.torque_Nm, a->stop.torque_Nm, f->K, rel, "stop torque", 0);
    near_rel(b->stop.depth_rad, a->stop.depth_rad, 1, rel, "stop depth", 0);
    near_rel(b->stop.exponent, a->stop.exponent, 1, rel, "stop exponent", 0);
    near_rel(b->stop.dissipation_s_per_rad, a->stop.dissipation_s_per_rad, f->T, rel,
             "stop dissipation", 0);
    near_rel(b->gravity_mps2, a->gravity_mps2, 1, rel, "gravity", 0);
    assert_int_equal(b->ncase, a->ncase);
    for (int c = 0; c < a->ncase; c++) {
        const hn_case *p = &a->cases[c], *q = &b->cases[c];
        assert_int_equal(q->number, p->number);
        assert_int_equal(q->damping_id, p->damping_id);
        near_rel(q->initial_flexion_rad, p->initial_flexion_rad, 1, rel, "flexion", c);
        near_rel(q->stiffness_scale, p->stiffness_scale, 1, rel, "stiffness scale", c);
        assert_int_equal(q->damping.n, p->damping.n);
        for (int i = 0; i < p->damping.n; i++) {
            /* the loader's own hold point sits 0.1 s after the last: not a file time */
            double ft = i == p->damping.n - 1 ? 1 : f->time;
            if (i == p->damping.n - 1)
                near_rel(q->damping.x[i] - q->damping.x[i - 1],
                         p->damping.x[i] - p->damping.x[i - 1], 1, rel + 1e-12, "hold", c);
            else
                near_rel(q->damping.x[i], p->damping.x[i], ft, rel, "damping time", c);
            near_rel(q->damping.y[i], p->damping.y[i], f->D, rel, "damping", c);
        }
    }
    assert_int_equal(b->nparam, a->nparam);
}

static const hn_param *param(const hn_model *m, const char *name)
{
    for (int i = 0; i < m->nparam; i++)
        if (!strcmp(m->params[i].name, name))
            return &m->params[i];
    fail_msg("no parameter %s", name);
    return NULL;
}

/* headneck scale SOURCE OPTIONS --out DIR/NAME, expected to succeed. */
static void scale(const char *source, const char *options, const char *name, char *out,
                  size_t outlen)
{
    snprintf(out, outlen, "%s/%s", dir, name);
    char log[4096];
    int rc = hn_test_run(log, sizeof log, "%s scale %s %s --out %s", HN_CLI, source, options, out);
    if (rc != 0)
        fail_msg("scale failed (%d): %s", rc, log);
}

/* ---- identity and composition ----------------------------------------- */

static void test_scaling_by_one_reproduces_the_source(void **state)
{
    (void)state;
    const char *sources[] = {MALE50, FEMALE35};
    const char *sizes[] = {"--stature-cm 175 --mass-kg 78", "--stature-cm 160 --mass-kg 50"};
    for (int s = 0; s < 2; s++) {
        char out[512];
        scale(sources[s], sizes[s], "same.yaml", out, sizeof out);
        hn_model *a = load(sources[s]), *b = load(out);
        compare_models(b, a, &ONE, 0.0); /* exactly */
        for (int i = 0; i < a->nparam; i++) {
            assert_string_equal(b->params[i].name, a->params[i].name);
            assert_string_equal(b->params[i].value, a->params[i].value);
        }
        /* and it still runs where the source's load case is */
        assert_non_null(hn_model_default_loadcase(b));
        FILE *fp = fopen(hn_model_default_loadcase(b), "r");
        assert_non_null(fp);
        fclose(fp);
        hn_model_free(a);
        hn_model_free(b);
    }
}

static void test_scaling_twice_equals_scaling_once_by_the_product(void **state)
{
    (void)state;
    char once[512], half[512], twice[512];
    scale(MALE50, "--stature-cm 160 --mass-kg 50", "once.yaml", once, sizeof once);
    scale(MALE50, "--stature-cm 167 --mass-kg 64", "half.yaml", half, sizeof half);
    scale(half, "--stature-cm 160 --mass-kg 50", "twice.yaml", twice, sizeof twice);
    hn_model *a = load(once), *b = load(twice);
    /* %.10g printing: each step rounds to 10 significant digits */
    compare_models(b, a, &ONE, 2e-9);
    hn_model_free(a);
    hn_model_free(b);
    /* the second header names the first scaled file as its source */
    char *text = hn_test_slurp(twice);
    assert_non_null(strstr(text, "# Source: "));
    assert_non_null(strstr(text, "half.yaml"));
    free(text);
}

/* ---- each quantity times its factor ------------------------------------ */

static void test_every_quantity_times_its_hand_factor(void **state)
{
    (void)state;
    char out[512];
    scale(MALE50, "--stature-cm 160 --mass-kg 50", "female_size.yaml", out, sizeof out);
    hn_model *a = load(MALE50), *b = load(out);
    const factors f = {LAMBDA_L, LAMBDA_M, LAMBDA_I, LAMBDA_M, LAMBDA_I,
                       LAMBDA_K, LAMBDA_D, LAMBDA_T, 1};
    compare_models(b, a, &f, 1e-9); /* the printed 10 digits */
    /* the anthropometry as written, and the tags */
    assert_near(strtod(param(b, "anthropometry.stature_cm")->value, NULL), 160.0, 1e-9);
    assert_near(strtod(param(b, "anthropometry.body_mass_kg")->value, NULL), 50.0, 1e-9);
    near_rel(strtod(param(b, "anthropometry.density_g_cm3")->value, NULL), 0.91, LAMBDA_RHO, 1e-9,
             "density", 0);
    near_rel(b->body[b->nbody - 1].mass_kg, 4.42, LAMBDA_M, 1e-9, "head mass", 0); /* 2.8333 kg */
    assert_int_equal(param(b, "head.mass_kg")->tag, 'D');
    assert_int_equal(param(b, "stiffness.table_deg_Nm")->tag, 'D');
    assert_int_equal(param(b, "damping_functions[2].c_max_Nms_per_rad")->tag, 'D');
    /* unscaled numbers keep their own tags */
    assert_int_equal(param(b, "gravity_mps2")->tag, param(a, "gravity_mps2")->tag);
    assert_int_equal(param(b, "stiffness.rom_flexion_deg")->tag,
                     param(a, "stiffness.rom_flexion_deg")->tag);
    assert_int_equal(param(b, "damping_functions[2].onset_ms")->tag,
                     param(a, "damping_functions[2].onset_ms")->tag);
    /* the header records the command and the factors; comments name them */
    char *text = hn_test_slurp(out);
    assert_non_null(strstr(text, "# Written by: headneck scale "));
    assert_non_null(strstr(text, "lambda_L   = S / S0 = 160 / 175 = 0.9142857143"));
    assert_non_null(
        strstr(text, "lambda_T   = lambda_L sqrt(lambda_rho / lambda_E) = 0.8373301588"));
    assert_non_null(strstr(text, "mass_kg: 2.833333333"));
    assert_non_null(
        strstr(text, "# D scaled from male50.yaml (4.42 kg) by lambda_M = 0.641025641"));
    /* Nkm's intercepts (docs/model.md §10.3): no neck size given, so lambda_r =
     * lambda_L: shear 845 x lambda_L^2 = 706.3510204 N, moments x lambda_L^3 =
     * 67.33203032 and 36.30274052 N·m, tagged D, the source line saying how */
    assert_true(a->has_nkm && b->has_nkm);
    near_rel(b->nkm.shear_N, 845.0, LAMBDA_L * LAMBDA_L, 1e-9, "shear intercept", 0);
    near_rel(b->nkm.flexion_Nm, 88.1, LAMBDA_K, 1e-9, "flexion intercept", 0);
    near_rel(b->nkm.extension_Nm, 47.5, LAMBDA_K, 1e-9, "extension intercept", 0);
    assert_int_equal(b->nkm.tag, 'D');
    assert_int_equal(param(b, "injury.nkm_flexion_intercept_Nm")->tag, 'D');
    assert_non_null(strstr(b->nkm.source, "lambda_r = 0.9143"));
    assert_non_null(strstr(b->nkm.source, "= lambda_L, no neck size given"));
    assert_non_null(strstr(text, "nkm_shear_intercept_N: 706.3510204"));
    hn_model_free(a);
    hn_model_free(b);
    free(text);
}

static void test_overrides_and_reflex_timing(void **state)
{
    (void)state;
    char out[512];
    scale(MALE50,
          "--stature-cm 160 --mass-kg 50 --head-mass-kg 3.47 --neck-circumference-cm 30.91 "
          "--scale-reflex-timing --name scaled_male",
          "override.yaml", out, sizeof out);
    hn_model *a = load(MALE50), *b = load(out);
    assert_string_equal(hn_model_name(b), "scaled_male");
    /* head: 3.47 kg; inertia x (3.47 / 4.42) x lambda_L^2 = 0.785067873 x 0.835918367 */
    const hn_body *ha = &a->body[a->nbody - 1], *hb = &b->body[b->nbody - 1];
    assert_near(hb->mass_kg, 3.47, 1e-12);
    near_rel(hb->pitch_inertia_kgm2, ha->pitch_inertia_kgm2, 0.7850678733 * 0.8359183673, 1e-9,
             "head inertia", 0);
    near_rel(hb->com_m[1], ha->com_m[1], LAMBDA_L, 1e-9, "head CG", 0);
    /* disc radius 309.1 mm / 2 pi = 49.19479291 mm; neck mass x lambda_M (lambda_r/lambda_L)^2
     * with lambda_r = 49.19479291 / 60.32 = 0.8155635429:
     * 0.6410256410 x (0.8155635429 / 0.9142857143)^2 = 0.6410256410 x 0.7957046 = 0.5100669 */
    assert_near(b->body[0].radius_m * 1e3, 49.19479291, 1e-7);
    double neck_a = 0, neck_b = 0;
    for (int k = 0; k < a->nbody - 1; k++) {
        neck_a += a->body[k].mass_kg;
        neck_b += b->body[k].mass_kg;
    }
    near_rel(neck_b, neck_a, 0.5100668998, 1e-9, "neck mass", 0);
    /* reflex timing x lambda_T: onset 80 ms -> 66.98641271 ms */
    near_rel(b->cases[2].damping.x[1], a->cases[2].damping.x[1], LAMBDA_T, 1e-9, "onset", 0);
    assert_int_equal(param(b, "damping_functions[2].onset_ms")->tag, 'D');
    /* joints: stiffness and damping keep lambda_K and lambda_D */
    near_rel(b->spring.y[0], a->spring.y[0], LAMBDA_K, 1e-9, "torque", 0);
    near_rel(b->cases[2].damping.y[2], a->cases[2].damping.y[2], LAMBDA_D, 1e-9, "c_max", 0);
    /* with the neck's size given, the intercepts follow the neck-size ratio
     * lambda_r = 0.8155635429: 845 x lambda_r^2 = 562.05 N, 88.1 and 47.5 x
     * lambda_r^3 = 47.79 and 25.77 N·m, female35's own 562 / 47.8 / 25.8 to
     * their rounding: the female's and a scaled male's intercepts follow one rule */
    const double lr = 0.8155635429;
    near_rel(b->nkm.shear_N, 845.0, lr * lr, 1e-9, "shear intercept", 0);
    near_rel(b->nkm.flexion_Nm, 88.1, lr * lr * lr, 1e-9, "flexion intercept", 0);
    near_rel(b->nkm.extension_Nm, 47.5, lr * lr * lr, 1e-9, "extension intercept", 0);
    hn_model *f = load(FEMALE35);
    assert_near(b->nkm.shear_N, f->nkm.shear_N, 0.5);
    assert_near(b->nkm.flexion_Nm, f->nkm.flexion_Nm, 0.05);
    assert_near(b->nkm.extension_Nm, f->nkm.extension_Nm, 0.05);
    hn_model_free(f);
    assert_non_null(strstr(b->nkm.source, "the neck-circumference ratio"));
    char *text = hn_test_slurp(out);
    assert_non_null(strstr(text, "--head-mass-kg 3.47: lambda_head"));
    assert_non_null(strstr(text, "--neck-circumference-cm 30.91"));
    hn_model_free(a);
    hn_model_free(b);
    free(text);
}

/* A damping function given as a table: its c column scales by lambda_D, its
 * times only with --scale-reflex-timing; a row's own tag is rewritten too. */
static void test_damping_table_form(void **state)
{
    (void)state;
    char src[512], path[600], out[512];
    snprintf(src, sizeof src, "%s/table_src.yaml", dir);
    char *text = hn_test_slurp(FEMALE35);
    const char *from =
        "    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)\n"
        "    c_max_Nms_per_rad: 1.8   # E placeholder, 0.9 x the placeholder c_max 2.0 of docs/model.md §4\n"
        "    c_late_Nms_per_rad: 0.9  # E placeholder, c_max / 2\n"
        "    onset_ms: 80             # P paper: no active response before 80 ms\n"
        "    peak_ms: 120             # P paper: maximum at 120 ms\n"
        "    hold_end_ms: 150         # P paper: held to 150 ms\n"
        "    late_ms: 180             # P paper: falls until 180 ms\n";
    char *at = strstr(text, from);
    assert_non_null(at);
    FILE *fp = fopen(src, "w");
    assert_non_null(fp);
    fprintf(fp, "%.*s", (int)(at - text), text);
    fprintf(fp, "    table_ms_Nms_per_rad:  # E a table\n      - [0, 0.3]\n      - [80, 0.3]\n"
                "      - [120, 1.8]  # P a row with its own tag\n      - [180, 0.9]\n");
    /* the load case stays where female35's is */
    char *rest = at + strlen(from), *lc = strstr(rest, "default_loadcase: ");
    assert_non_null(lc);
    fprintf(fp, "%.*sdefault_loadcase: %s/models/loadcases/jari_synthetic.yaml\n", (int)(lc - rest),
            rest, HN_SOURCE_DIR);
    fclose(fp);
    free(text);
    snprintf(path, sizeof path, "%s", src);
    scale(path, "--stature-cm 175 --mass-kg 78", "table_scaled.yaml", out, sizeof out);
    hn_model *a = load(src), *b = load(out);
    /* 160/50 -> 175/78 is the inverse of the hand factors */
    const factors f = {1 / LAMBDA_L, 1 / LAMBDA_M, 1 / LAMBDA_I,
                       1 / LAMBDA_M, 1 / LAMBDA_I, 1 / LAMBDA_K,
                       1 / LAMBDA_D, 1 / LAMBDA_T, 1};
    compare_models(b, a, &f, 1e-9);
    char *t = hn_test_slurp(out);
    assert_non_null(strstr(t, "table_ms_Nms_per_rad:  # D column 2 (N m s/rad) scaled from "
                              "table_src.yaml by lambda_D"));
    assert_non_null(strstr(t, "column 1 (ms) unchanged"));
    assert_non_null(strstr(t, "source: P a row with its own tag"));
    hn_model_free(b);
    scale(path, "--stature-cm 175 --mass-kg 78 --scale-reflex-timing", "table_timed.yaml", out,
          sizeof out);
    b = load(out);
    const factors g = {1 / LAMBDA_L, 1 / LAMBDA_M, 1 / LAMBDA_I, 1 / LAMBDA_M, 1 / LAMBDA_I,
                       1 / LAMBDA_K, 1 / LAMBDA_D, 1 / LAMBDA_T, 1 / LAMBDA_T};
    compare_models(b, a, &g, 1e-9);
    hn_model_free(a);
    hn_model_free(b);
    free(t);
}

/* ---- the scaling law in the dynamics ------------------------------------ */

/* Upward zero crossings of a channel (linear interpolation), ms. */
static int zero_crossings(const double *t, const double *y, size_t n, double *at, int max)
{
    int k = 0;
    for (size_t i = 1; i < n && k < max; i++)
        if (y[i - 1] < 0 && y[i] >= 0)
            at[k++] = t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]);
    return k;
}

/* The period of a small free oscillation: T1 fixed, no gravity, no damping,
 * every joint 0.5 deg flexed at rest; from the upward zero crossings of the
 * C7/T1 joint angle (measured from the neutral posture; head_rel_t1_deg is
 * relative to its t = 0 value and so does not cross zero). The passive neck
 * without gravity is soft: the first mode's period is about 1.6 s. */
static double free_period_ms(const hn_model *m, const hn_loadcase *lc, double *first, int *count)
{
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, 3, &s), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(s, lc), HN_OK);
    assert_int_equal(hn_sim_set_gravity(s, 0.0), HN_OK);
    assert_int_equal(hn_sim_set_damping_factor(s, 0.0), HN_OK);
    assert_int_equal(hn_sim_set_duration(s, 2.9), HN_OK);
    assert_int_equal(hn_sim_set_output_interval(s, 5e-4), HN_OK);
    assert_int_equal(hn_sim_set_tolerances(s, 1e-9, 1e-11), HN_OK);
    double q0[HN_MAX_BODIES];
    for (int j = 0; j < hn_model_joint_count(m); j++)
        q0[j] = 0.5 * HN_DEG;
    assert_int_equal(hn_sim_set_initial_joints(s, q0, NULL, hn_model_joint_count(m)), HN_OK);
    if (hn_sim_run(s) != HN_OK)
        fail_msg("%s", hn_last_error());
    double at[64];
    int k = zero_crossings(hn_sim_channel(s, "time_ms"), hn_sim_channel(s, "c7t1_deg"),
                           hn_sim_row_count(s), at, 64);
    hn_sim_free(s);
    if (k < 2)
        fail_msg("only %d upward zero crossings in 2.9 s", k);
    *first = at[0];
    *count = k;
    return (at[k - 1] - at[0]) / (k - 1);
}

static void test_free_oscillation_period_scales_by_lambda_T(void **state)
{
    (void)state;
    char rest[512], lcpath[512], out[512], text[1024];
    snprintf(rest, sizeof rest, "%s/rest.csv", dir);
    hn_test_write(rest, "# T1 at rest\ntime_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n"
                        "0,0,0,0,0\n3000,0,0,0,0\n");
    snprintf(lcpath, sizeof lcpath, "%s/rest.yaml", dir);
    snprintf(text, sizeof text,
             "name: rest\ninput: rest.csv\nsled_initial_velocity_kmh: 0\nrail_angle_deg: 0\n"
             "posture: neutral\ndamping: case\nsynthetic: true\n");
    hn_test_write(lcpath, text);
    hn_loadcase *lc;
    if (hn_loadcase_load(lcpath, &lc) != HN_OK)
        fail_msg("%s", hn_last_error());
    scale(MALE50, "--stature-cm 160 --mass-kg 50", "dyn.yaml", out, sizeof out);
    hn_model *a = load(MALE50), *b = load(out);
    double fa, fb;
    int ka, kb;
    double pa = free_period_ms(a, lc, &fa, &ka), pb = free_period_ms(b, lc, &fb, &kb);
    print_message("  free period: source %.5f ms (%d crossings), scaled %.5f ms (%d); ratio "
                  "%.6f, lambda_T %.6f\n",
                  pa, ka, pb, kb, pb / pa, LAMBDA_T);
    assert_near(pb / pa, LAMBDA_T, 1e-4 * LAMBDA_T);
    assert_near(fb / fa, LAMBDA_T, 1e-4 * LAMBDA_T); /* the first crossing, too */
    /* a law that would hold for any factor would not test much: without
     * lambda_T the period would be the source's */
    assert_true(fabs(pb / pa - 1.0) > 0.1);
    hn_model_free(a);
    hn_model_free(b);
    hn_loadcase_free(lc);
}

/* ---- bad calls ---------------------------------------------------------- */

static void test_bad_calls_fail_clearly_and_leave_no_file(void **state)
{
    (void)state;
    char sub[512], bad_model[512];
    snprintf(sub, sizeof sub, "%s/bad", dir);
    assert_int_equal(hn_test_run(NULL, 0, "rm -rf %s && mkdir -p %s", sub, sub), 0);
    snprintf(bad_model, sizeof bad_model, "%s/untagged.yaml", dir);
    char *text = hn_test_slurp(MALE50);
    char *p = strstr(text, "mass_kg: 4.42            # P");
    assert_non_null(p);
    char *hash = strchr(p, '#'), *eol = strchr(p, '\n');
    memmove(hash, eol, strlen(eol) + 1); /* the head mass loses its tag comment */
    hn_test_write(bad_model, text);
    free(text);
    struct {
        const char *args;
        int rc;
        const char *message;
    } calls[] = {
        {MALE50 " --stature-cm 160 --mass-kg 50", 2, "no --out NEW.yaml given"},
        {MALE50 " --stature-cm 0 --mass-kg 50 --out %s/x.yaml", 2,
         "--stature-cm '0': expected a number > 0"},
        {MALE50 " --stature-cm -160 --mass-kg 50 --out %s/x.yaml", 2,
         "--stature-cm '-160': expected a number > 0"},
        {MALE50 " --stature-cm tall --mass-kg 50 --out %s/x.yaml", 2,
         "--stature-cm 'tall': expected a number > 0"},
        {MALE50 " --stature-cm 160 --out %s/x.yaml", 2, "no --mass-kg M given"},
        {MALE50 " --stature-cm 160 --mass-kg 50 --head-mass-kg 0 --out %s/x.yaml", 2,
         "--head-mass-kg '0': expected a number > 0"},
        {MALE50 " --stature-cm 160 --mass-kg 50 --bogus --out %s/x.yaml", 2,
         "--bogus: unknown option"},
        {"/nonexistent/male50.yaml --stature-cm 160 --mass-kg 50 --out %s/x.yaml", 1,
         "/nonexistent/male50.yaml: cannot open"},
        {"%s --stature-cm 160 --mass-kg 50 --out %s/x.yaml", 1, "head.mass_kg: expected a '# P'"},
        {MALE50 " --stature-cm 160 --mass-kg 50 --out %s/no/such/folder/x.yaml", 1, "cannot write"},
        /* the line under the target's name, not the staged file's
         * (x.yaml.XXXXXX.tmp:39) */
        {MALE50 " --stature-cm 1600 --mass-kg 50 --out %s/x.yaml", 1,
         "x.yaml: the scaled model does not load ("},
    };
    for (size_t i = 0; i < sizeof calls / sizeof calls[0]; i++) {
        char args[1024], out[4096];
        if (strstr(calls[i].args, "%s --stature"))
            snprintf(args, sizeof args, calls[i].args, bad_model, sub);
        else
            snprintf(args, sizeof args, calls[i].args, sub);
        int rc = hn_test_run(out, sizeof out, "%s scale %s", HN_CLI, args);
        if (rc != calls[i].rc || !strstr(out, calls[i].message) || strstr(out, ".tmp:"))
            fail_msg("scale %s: rc %d (expected %d), output:\n%s\nexpected '%s'", args, rc,
                     calls[i].rc, out, calls[i].message);
        assert_int_equal(hn_test_dir_count(sub), 0); /* no file, no .tmp */
    }
    char out[8192];
    assert_int_equal(hn_test_run(out, sizeof out, "%s scale --help", HN_CLI), 0);
    assert_non_null(strstr(out, "usage: headneck scale SOURCE.yaml --stature-cm S --mass-kg M"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scaling_by_one_reproduces_the_source),
        cmocka_unit_test(test_scaling_twice_equals_scaling_once_by_the_product),
        cmocka_unit_test(test_every_quantity_times_its_hand_factor),
        cmocka_unit_test(test_overrides_and_reflex_timing),
        cmocka_unit_test(test_damping_table_form),
        cmocka_unit_test(test_free_oscillation_period_scales_by_lambda_T),
        cmocka_unit_test(test_bad_calls_fail_clearly_and_leave_no_file),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
