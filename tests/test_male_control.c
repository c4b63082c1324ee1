/* test_male_control.c - the male models' postural control (docs/model.md
 * §17.7): the control blocks of models/male50.yaml and
 * models/male50_to_female35.yaml are female35_active.yaml's scaled by the
 * rules of §15.1 (values against factors computed here by hand from the
 * statures, masses and neck circumferences), `headneck scale` scales a
 * control block (hn_scale_model_file on female35_active.yaml), and each male
 * holds its head at rest with control posture (T1 still, gravity on,
 * models/loadcases/at_rest.yaml: < 1° over 5 s; without control the head
 * falls). */
#include "testutil.h"

#include "model/channels.h"
#include "model/internal.h"
#include "studies/scale.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ACTIVE HN_SOURCE_DIR "/models/female35_active.yaml"
#define MALE HN_SOURCE_DIR "/models/male50.yaml"
#define SCALED HN_SOURCE_DIR "/models/male50_to_female35.yaml"
#define AT_REST HN_SOURCE_DIR "/models/loadcases/at_rest.yaml"

/* The factors of §15.1 from S0, M0 to S, M, by hand: stiffness (torque per
 * angle) lambda_L^3, damping lambda_L^3 lambda_T, moments lambda_r^3. */
typedef struct factors {
    double K, D, r3;
} factors;

static factors by_hand(double s0, double m0, double s, double m, double r_ratio)
{
    double L = s / s0, M = m / m0, rho = M / (L * L * L), T = L * sqrt(rho);
    return (factors){L * L * L, L * L * L * T, r_ratio * r_ratio * r_ratio};
}

/* Every number of b is a's times its factor (times unchanged), 1e-9 relative. */
static void assert_scaled(const hn_control_params *a, const hn_control_params *b, factors f)
{
    assert_true(a->present && b->present);
    const struct {
        double x, y, k;
    } v[] = {
        {a->kp_Nm_per_rad, b->kp_Nm_per_rad, f.K},
        {a->kd_Nms_per_rad, b->kd_Nms_per_rad, f.D},
        {a->reflex_kp_Nm_per_rad, b->reflex_kp_Nm_per_rad, f.K},
        {a->reflex_c_max_Nms_per_rad, b->reflex_c_max_Nms_per_rad, f.D},
        {a->ext_capacity_Nm, b->ext_capacity_Nm, f.r3},
        {a->flex_capacity_Nm, b->flex_capacity_Nm, f.r3},
        /* physiological times, a threshold and a level: unchanged */
        {a->delay_s, b->delay_s, 1.0},
        {a->tau_act_s, b->tau_act_s, 1.0},
        {a->tau_deact_s, b->tau_deact_s, 1.0},
        {a->reflex_delay_s, b->reflex_delay_s, 1.0},
        {a->onset_threshold_mps2, b->onset_threshold_mps2, 1.0},
        {a->reflex_excitation, b->reflex_excitation, 1.0},
    };
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        double want = v[i].x * v[i].k;
        if (fabs(v[i].y - want) > 1e-9 * fabs(want))
            fail_msg("control number %zu: %.12g, expected %.12g x %.12g = %.12g", i, v[i].y, v[i].x,
                     v[i].k, want);
    }
}

/* male50 = female35_active (160 cm, 50 kg, neck circumference 2 pi 49.2 mm)
 * scaled to 175 cm, 78 kg with the male's 37.9 cm neck circumference;
 * male50_to_female35 = male50 scaled to 160 cm, 50 kg (no neck size:
 * lambda_r = lambda_L). Both leave control none as their default. */
static void test_bundled_blocks(void **state)
{
    (void)state;
    hn_model *f = hn_test_load_model(ACTIVE), *m = hn_test_load_model(MALE),
             *s = hn_test_load_model(SCALED);
    assert_non_null(f);
    assert_non_null(m);
    assert_non_null(s);
    factors fm = by_hand(160, 50, 175, 78, 379.0 / (2.0 * M_PI) / 49.2);
    print_message("  female35_active -> male50: K x %.6f, D x %.6f, moments x %.6f\n", fm.K, fm.D,
                  fm.r3);
    assert_scaled(&f->control, &m->control, fm);
    factors ms = by_hand(175, 78, 160, 50, 160.0 / 175.0);
    print_message("  male50 -> male50_to_female35: K x %.6f, D x %.6f, moments x %.6f\n", ms.K,
                  ms.D, ms.r3);
    assert_scaled(&m->control, &s->control, ms);
    assert_int_equal(m->control.mode, HN_CONTROL_NONE);
    assert_int_equal(s->control.mode, HN_CONTROL_NONE);
    /* the hand-computed factors are not 1: a block copied unscaled fails */
    assert_true(fabs(fm.K - 1.0) > 0.3 && fabs(ms.D - 1.0) > 0.3);
    hn_model_free(f);
    hn_model_free(m);
    hn_model_free(s);
}

/* `headneck scale` scales a control block: female35_active.yaml to 175 cm,
 * 78 kg, neck 37.9 cm gives male50's block; each scaled number is tagged D. */
static void test_scale_scales_control(void **state)
{
    (void)state;
    char out[512];
    snprintf(out, sizeof out, "%s/active_male.yaml", hn_test_dir);
    hn_scale_request req = {.stature_cm = 175, .body_mass_kg = 78, .neck_circumference_cm = 37.9};
    if (hn_scale_model_file(ACTIVE, &req, out, NULL) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_model *f = hn_test_load_model(ACTIVE), *o = hn_test_load_model(out);
    assert_non_null(o);
    assert_scaled(&f->control, &o->control, by_hand(160, 50, 175, 78, 379.0 / (2.0 * M_PI) / 49.2));
    char *text = hn_test_slurp(out);
    const char *kp = strstr(text, "posture_kp_Nm_per_rad:");
    assert_non_null(kp);
    const char *eol = strchr(kp, '\n');
    assert_non_null(strstr(kp, "# D scaled from female35_active.yaml (10 N m/rad) by lambda_K"));
    assert_true(strstr(kp, "# D scaled") < eol);
    free(text);
    hn_model_free(f);
    hn_model_free(o);
}

/* The head angle rel. T1 over 5 s at rest (T1 still, gravity on) with
 * control mode; its largest change, degrees. */
static double rest_drift(const char *model, hn_control_mode mode, double duration_s)
{
    hn_model *m = hn_test_load_model(model);
    hn_loadcase *lc = NULL;
    hn_sim *sim = NULL;
    assert_non_null(m);
    hn_status st = hn_loadcase_load(AT_REST, &lc);
    if (st == HN_OK)
        st = hn_sim_create(m, 3, &sim);
    if (st == HN_OK)
        st = hn_sim_set_loadcase(sim, lc);
    if (st == HN_OK)
        st = hn_sim_set_control(sim, mode);
    if (st == HN_OK)
        st = hn_sim_set_duration(sim, duration_s);
    if (st == HN_OK)
        st = hn_sim_set_output_interval(sim, 0.01);
    if (st == HN_OK)
        st = hn_sim_run(sim);
    if (st != HN_OK)
        fail_msg("%s: %s", model, hn_last_error());
    const double *rel = hn_sim_channel(sim, hn_channel_name(HN_CH_HEAD_REL_T1));
    size_t n = hn_sim_row_count(sim);
    double worst = 0.0;
    for (size_t i = 0; i < n; i++)
        worst = fmax(worst, fabs(rel[i] - rel[0]));
    hn_sim_free(sim);
    hn_loadcase_free(lc);
    hn_model_free(m);
    return worst;
}

static void test_males_hold_at_rest(void **state)
{
    (void)state;
    const char *males[] = {MALE, SCALED};
    for (int k = 0; k < 2; k++) {
        double held = rest_drift(males[k], HN_CONTROL_POSTURE, 5.0);
        double fall = rest_drift(males[k], HN_CONTROL_NONE, 0.5);
        print_message("  %s at rest: posture %.3g deg over 5 s; none %.1f deg in 0.5 s\n",
                      strrchr(males[k], '/') + 1, held, fall);
        assert_true(held < 1.0);
        assert_true(fall > 10.0); /* the check can fail: without control the head falls */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_blocks),
        cmocka_unit_test(test_scale_scales_control),
        cmocka_unit_test(test_males_hold_at_rest),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
