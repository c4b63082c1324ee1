/*
 * test_compare.c - the comparison's numbers (studies/compare.c) against
 * independent truths:
 *  - a model compared with itself (two runs of the same case) has zero
 *    differences and ISO/TS 18571 R = 1 on every channel;
 *  - hand-made curves: peaks, times, differences and relative differences
 *    by hand; a pure 10 ms delay gives the ISO phase score of a 100-sample
 *    shift at 10 kHz, rated late (the model against the reference, not the
 *    reverse); Nkm from hand statics (Schmitt et al. intercepts); NIC = 0
 *    when head and T1 accelerate alike;
 *  - the reading quotes those numbers and picks its words by their sign;
 *  - the anthropometry: female35's published head and neck, and a male
 *    model scaled to 160 cm / 50 kg whose head mass, torque and damping are
 *    the male's times the hand-computed factors, its mass ratio unchanged.
 */
#include "testutil.h"

#include "assess/iso18571.h"
#include "base/base.h"
#include "io/csv.h"
#include "model/channels.h"
#include "studies/compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */

#define FEMALE35 HN_SOURCE_DIR "/models/female35.yaml"
#define MALE50 HN_SOURCE_DIR "/models/male50.yaml"

/* 175 cm / 78 kg -> 160 cm / 50 kg by hand (test_scale.c derives them):
 * lambda_L = 32/35, lambda_M = 25/39, lambda_K = lambda_L^3, lambda_D = lambda_K lambda_T. */
#define LAMBDA_L 0.9142857142857
#define LAMBDA_M 0.6410256410256
#define LAMBDA_K 0.7642682215743
#define LAMBDA_D 0.6399448313530

static hn_model *load(const char *path)
{
    hn_model *m = NULL;
    if (hn_model_load(path, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    return m;
}

/* ---- hand-made runs ------------------------------------------------------------ */

#define N 251 /* 0 .. 250 ms */
#define NCOL 12

typedef struct fake {
    const char *name[NCOL];
    double col[NCOL][N];
} fake;

static const double *fake_get(void *ud, const char *name)
{
    fake *f = ud;
    for (int c = 0; c < NCOL; c++)
        if (f->name[c] && !strcmp(f->name[c], name))
            return f->col[c];
    return NULL;
}

/* 10 sin²(π t / 200 ms) on [0, 200], 0 after: peak 10 at 100 ms. */
static double bump(double t) { return t >= 0 && t <= 200 ? pow(sin(HN_PI * t / 200.0), 2) : 0.0; }

/* head angle rel. T1 = gain × 10 bump(t − delay); head x (and head x rel.
 * T1) = −gain × 100 bump; T1 and the head accelerate alike, along the sled
 * and along their own axes (NIC = 0 both ways); the sled as T1; Fx = 84.5
 * N, My = −23.75 gain bump (as the CFC 1000 and 600 channels the criteria
 * read). */
static void make_fake(fake *f, double gain, double delay_ms)
{
    memset(f, 0, sizeof *f);
    const hn_channel_id id[NCOL - 1] = {HN_CH_HEAD_REL_T1,
                                        HN_CH_HEAD_X,
                                        HN_CH_T1_AX,
                                        HN_CH_OC_AX,
                                        HN_CH_UPPER_NECK_FX_CFC1000,
                                        HN_CH_UPPER_NECK_MY_CFC600,
                                        HN_CH_T1_AX_T1_CFC60,
                                        HN_CH_HEAD_AX_HEAD_CFC60,
                                        HN_CH_SLED_AX,
                                        HN_CH_HEAD_X_REL_T1,
                                        HN_CH_HEAD_Z};
    f->name[0] = HN_TIME_COLUMN;
    for (int c = 1; c < NCOL - 1; c++) /* no head z: absent channels stay absent */
        f->name[c] = hn_channel_name(id[c - 1]);
    for (int i = 0; i < N; i++) {
        double t = i;
        f->col[0][i] = t;
        f->col[1][i] = gain * 10.0 * bump(t - delay_ms);
        f->col[2][i] = f->col[10][i] = -gain * 100.0 * bump(t - delay_ms);
        f->col[3][i] = f->col[4][i] = 30.0 * bump(t); /* identical: a_rel = 0 */
        f->col[7][i] = f->col[8][i] = f->col[9][i] = 30.0 * bump(t);
        f->col[5][i] = 84.5;
        f->col[6][i] = -23.75 * gain * bump(t - delay_ms);
    }
}

static fake fa, fb;
static hn_compare cmp;

static void set_up(const hn_model *m0, const hn_model *m1, fake *a, fake *b)
{
    memset(&cmp, 0, sizeof cmp);
    cmp.nmodel = 2;
    cmp.model[0] = m0, cmp.model[1] = m1;
    cmp.case_number = 3;
    cmp.nset = 1;
    cmp.set[0].loadcase_name = "hand";
    cmp.set[0].run[0] = (hn_compare_run){fake_get, a, N};
    cmp.set[0].run[1] = (hn_compare_run){fake_get, b, N};
}

static const hn_compare_channel *chan(const char *name)
{
    int c = hn_compare_find_channel(&cmp.set[0], name);
    if (c < 0)
        fail_msg("no channel %s in the comparison", name);
    return &cmp.set[0].chan[c];
}

static void contains(const char *text, const char *what)
{
    if (!strstr(text, what))
        fail_msg("expected \"%s\" in:\n%s", what, text);
}

static void test_hand_made_curves(void **state)
{
    (void)state;
    hn_model *f = load(FEMALE35), *m = load(MALE50);
    make_fake(&fa, 1.0, 0.0);
    make_fake(&fb, 1.2, 0.0);
    set_up(f, m, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    assert_int_equal(cmp.set[0].n, N);
    const hn_compare_channel *r = chan(hn_channel_name(HN_CH_HEAD_REL_T1));
    assert_true(r->present[0] && r->present[1]);
    assert_near(r->peak[0], 10.0, 1e-12);
    assert_near(r->peak_t_ms[0], 100.0, 0);
    assert_near(r->peak[1], 12.0, 1e-12);
    assert_near(r->diff[1], 2.0, 1e-12);
    assert_near(r->diff_rel[1], 0.2, 1e-12);
    assert_near(r->diff_t_ms[1], 0.0, 0);
    assert_near(r->diff[0], 0.0, 0);
    /* a signed peak: head x is negative */
    const hn_compare_channel *x = chan(hn_channel_name(HN_CH_HEAD_X));
    assert_near(x->peak[1], -120.0, 1e-10);
    assert_near(x->diff[1], -20.0, 1e-10);
    assert_near(x->diff_rel[1], -0.2, 1e-12);
    /* channels the runs lack are absent, not zero */
    const hn_compare_channel *z = chan(hn_channel_name(HN_CH_HEAD_Z));
    assert_false(z->present[0]);
    assert_false(z->iso_ok[1]);
    /* Nkm with the intercepts a run without a model file's gets, Schmitt's
     * male ones: 84.5/845 + 23.75/47.5 = 0.6 (extension, anterior), x1.2 in
     * My -> 0.7 */
    assert_near(cmp.set[0].injury[0].r.config.nkm.shear_N, 845.0, 0);
    assert_near(cmp.set[0].injury[0].nkm_max, 0.6, 1e-12);
    assert_int_equal(cmp.set[0].injury[0].nkm_quadrant, HN_NKM_NEA);
    assert_near(cmp.set[0].injury[0].nkm_t_ms, 100.0, 0);
    assert_near(cmp.set[0].injury[1].nkm_max, 0.7, 1e-12);
    /* NIC: T1 and the head accelerate alike; the head's x relative to T1 is
     * least at 100 ms: the window [0, 100] ms (peak retraction) */
    assert_near(cmp.set[0].injury[0].nic_max_m2ps2, 0.0, 1e-9);
    assert_near(cmp.set[0].injury[0].r.nic_end_ms, 100.0, 0);
    assert_int_equal(cmp.set[0].injury[0].r.nic_end_rule, HN_NIC_END_RETRACTION);
    assert_false(r->at_end[0]);
    assert_true(r->has_first_max[0]);
    assert_near(r->first_max_t_ms[0], 100.0, 0);
    /* the reading quotes the numbers and their signs, and says what the
     * model files build in: male50's curve is female35's unscaled curve, at
     * case 3's scale 1 against female35's 0.65, so 1/0.65 = 1.538 times */
    const char *rd = cmp.set[0].reading;
    contains(rd, "female35 (160 cm, 50 kg), the reference");
    contains(rd, "head angle rel. T1 10.0° at 100 ms");
    contains(rd, "male50 (175 cm, 78 kg): 12.0° at 100 ms (+2.0°, |peak| +20.0 %)");
    /* magnitudes, said so: the peaks table's Δ/|ref| of head x is -20 % (it
     * read "(+20.0 %)" beside it) */
    contains(rd, "head x -120.0 mm (|peak| +20.0 %)");
    contains(rd, "Nkm_max 0.700 (NEA; intercepts 845 N, 88.1, 47.5 N·m)");
    contains(rd, "Nkm +16.7 %");
    contains(rd, "From anthropometry: stature 175 against 160 cm, head 4.42 kg against 3.47");
    contains(rd, "Built into the model files: its joint curve is female35's times 1.538 at "
                 "every angle, the same curve shape (its unscaled curve 1.000 times "
                 "female35's, at its case scale s = 1 against 0.65); the case scales' 1.538 of "
                 "that is built into the files");
    contains(rd, "its damping is female35's times 1.538 at every level");
    contains(rd, "So that it turns its head 2.0° more than female35 follows from those factors; "
                 "it loads its upper neck more");
    contains(rd, "NIC_max stays below the proposed female 12 m²/s²");
    contains(rd, "Nkm_max stays below 1");

    /* the other way round: a smaller response is read as such */
    make_fake(&fb, 0.8, 0.0);
    set_up(f, m, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    contains(cmp.set[0].reading, "it turns its head 2.0° less than female35 follows from those "
                                 "factors; it loads its upper neck less");
    /* the same response: neither more nor less (it read "0.0° more", "more") */
    make_fake(&fb, 1.0, 0.0);
    set_up(f, m, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    contains(cmp.set[0].reading, "it turns its head as far as female35 (within 0.05°) follows "
                                 "from those factors; it loads its upper neck as much (within "
                                 "0.05 %)");
    /* a response still rising at the run's end is no peak: ≥, no difference */
    for (int i = 0; i < N; i++)
        fb.col[1][i] = 0.05 * i;
    set_up(f, m, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    assert_true(chan(hn_channel_name(HN_CH_HEAD_REL_T1))->at_end[1]);
    assert_false(chan(hn_channel_name(HN_CH_HEAD_REL_T1))->has_first_max[1]);
    contains(cmp.set[0].reading, "male50 (175 cm, 78 kg): ≥ 12.5° (still rising at 250 ms) (a "
                                 "run's end, not a peak: no difference of peaks)");
    contains(cmp.set[0].reading, "A value marked ≥ lies at the end of the run (250 ms)");
    /* so is an Nkm still rising at the run's end: no percentage, and no
     * "loads its upper neck less/more" (it read "Nkm -35.8 %") */
    for (int i = 0; i < N; i++)
        fb.col[6][i] = -0.2 * i;
    set_up(f, m, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    assert_true(cmp.set[0].injury[1].r.nkm_at_end);
    contains(cmp.set[0].reading, "Nkm not compared: a run's end, not a peak)");
    if (strstr(cmp.set[0].reading, "it loads its upper neck"))
        fail_msg("Nkm at the run's end compared: %s", cmp.set[0].reading);
    hn_model_free(f);
    hn_model_free(m);
}

/* A pure 10 ms delay: ISO/TS 18571's best shift is +100 samples at 10 kHz
 * (the model late against the reference), EP = (0.2 N - 100) / (0.2 N)
 * with N = 2501 samples over 250 ms; the peak moves by 10 ms, not in value. */
static void test_delay_is_rated_against_the_reference(void **state)
{
    (void)state;
    hn_model *f = load(FEMALE35);
    make_fake(&fa, 1.0, 0.0);
    make_fake(&fb, 1.0, 10.0);
    set_up(f, f, &fa, &fb);
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    const hn_compare_channel *r = chan(hn_channel_name(HN_CH_HEAD_REL_T1));
    assert_near(r->diff[1], 0.0, 1e-12);
    assert_near(r->diff_t_ms[1], 10.0, 0);
    assert_true(r->iso_ok[1]);
    assert_int_equal(r->iso[1].shift, 100);
    assert_near(r->iso[1].EP, (0.2 * 2501 - 100) / (0.2 * 2501), 1e-12);
    assert_true(r->iso[1].R < 1.0);
    assert_near(r->iso[0].R, 1.0, 1e-12); /* the reference against itself */
    hn_model_free(f);
}

/* A model against itself: two runs of case 3, every difference zero, every
 * rating 1. */
static void test_model_against_itself(void **state)
{
    (void)state;
    hn_model *f = load(FEMALE35);
    hn_sim *s[2];
    for (int k = 0; k < 2; k++) {
        assert_int_equal(hn_sim_create(f, 3, &s[k]), HN_OK);
        if (hn_sim_run(s[k]) != HN_OK)
            fail_msg("%s", hn_last_error());
    }
    memset(&cmp, 0, sizeof cmp);
    cmp.nmodel = 2;
    cmp.model[0] = cmp.model[1] = f;
    cmp.case_number = 3;
    cmp.nset = 1;
    cmp.set[0].loadcase_name = "jari_synthetic";
    cmp.set[0].input_synthetic = 1;
    for (int k = 0; k < 2; k++)
        cmp.set[0].run[k] = (hn_compare_run){hn_channel_of_sim, s[k], hn_sim_row_count(s[k])};
    assert_int_equal(hn_compare_evaluate(&cmp), HN_OK);
    const hn_compare_set *set = &cmp.set[0];
    assert_int_equal(set->nchan, 5 + 8 + 5); /* head 5, joints 8, loads and criteria 5 */
    for (int c = 0; c < set->nchan; c++) {
        const hn_compare_channel *ch = &set->chan[c];
        assert_true(ch->present[0] && ch->present[1]);
        if (ch->diff[1] != 0.0 || ch->diff_t_ms[1] != 0.0)
            fail_msg("%s: diff %g, diff_t %g", ch->name, ch->diff[1], ch->diff_t_ms[1]);
        assert_true(ch->iso_ok[1]);
        if (ch->iso[1].R != 1.0 || ch->iso[1].Z != 1.0 || ch->iso[1].EP != 1.0 ||
            ch->iso[1].EM != 1.0 || ch->iso[1].ES != 1.0)
            fail_msg("%s: R %.17g (Z %g, EP %g, EM %g, ES %g)", ch->name, ch->iso[1].R,
                     ch->iso[1].Z, ch->iso[1].EP, ch->iso[1].EM, ch->iso[1].ES);
    }
    assert_true(set->injury[0].nic_max_m2ps2 > 0);
    assert_true(set->injury[1].nic_max_m2ps2 == set->injury[0].nic_max_m2ps2);
    assert_true(set->injury[1].nkm_max == set->injury[0].nkm_max);
    /* case 3's head angle still rises at 250 ms: no difference of peaks */
    contains(set->reading, "(a run's end, not a peak: no difference of peaks)");
    contains(set->reading, "intercepts 562 N, 47.8, 25.8 N·m");
    /* the JSON: written through a temporary, NaN as null, the reading in it */
    char path[512];
    snprintf(path, sizeof path, "%s/self.json", dir);
    assert_int_equal(hn_compare_write_json(&cmp, path), HN_OK);
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    static char json[1 << 18];
    size_t n = fread(json, 1, sizeof json - 1, fp);
    fclose(fp);
    json[n] = '\0';
    contains(json, "\"case\": 3");
    contains(json, "\"reading\": \"Case 3 on jari_synthetic");
    contains(json, "\"head_rel_t1_deg\": [");
    contains(json, "\"at_end\": true");
    contains(json, "\"intercepts\": {\"shear_N\": 562");
    contains(json, "\"window_ms\": [0, 150]");
    assert_null(strstr(json, "nan"));
    assert_null(strstr(json, "inf"));
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    assert_false(hn_test_exists(tmp));
    for (int k = 0; k < 2; k++)
        hn_sim_free(s[k]);
    hn_model_free(f);
}

/* The anthropometry the comparison shows, against the model files and the
 * scaling law. */
static void test_anthropometry(void **state)
{
    (void)state;
    hn_model *f = load(FEMALE35), *m = load(MALE50);
    hn_compare_anthropometry a;
    assert_int_equal(hn_compare_anthropometry_of(f, 3, &a), HN_OK);
    assert_near(a.stature_cm, 160.0, 0);
    assert_near(a.body_mass_kg, 50.0, 0);
    assert_near(a.head_mass_kg, 3.47, 1e-12);                     /* P */
    assert_near(a.neck_mass_kg, 0.663, 1e-12);                    /* P */
    assert_near(a.head_neck_mass_ratio, 3.47 / 0.663, 1e-12);     /* 5.234 */
    assert_near(a.neck_circumference_cm, 2 * HN_PI * 4.92, 1e-9); /* 30.91 cm, P */
    assert_near(a.stiffness_scale, 0.65, 0);
    /* +5° lies between the knots 3.9° (0.5 N m) and 5.6° (1.0 N m) of the
     * monotone curve, −5° between −4.5° (−1.0) and −5.7° (−1.5); scale 0.65 */
    assert_true(a.torque_flex_Nm > 0.65 * 0.5 && a.torque_flex_Nm < 0.65 * 1.0);
    assert_true(a.torque_ext_Nm < -0.65 * 1.0 && a.torque_ext_Nm > -0.65 * 1.5);
    assert_near(a.damping_c0, 0.3, 1e-12); /* case 3's function: 0.3 ... 2.0 N m s/rad */
    assert_near(a.damping_cmax, 2.0, 1e-12);
    assert_int_equal(a.estimated, hn_model_param_tag_count(f, 'E'));

    /* male50 scaled to 160 cm / 50 kg by the command */
    char scaled[512], log[4096];
    snprintf(scaled, sizeof scaled, "%s/scaled.yaml", dir);
    if (hn_test_run(log, sizeof log, "%s scale %s --stature-cm 160 --mass-kg 50 --out %s --quiet",
                    HN_CLI, MALE50, scaled) != 0)
        fail_msg("%s", log);
    hn_model *s = load(scaled);
    hn_compare_anthropometry am, as;
    assert_int_equal(hn_compare_anthropometry_of(m, 3, &am), HN_OK);
    assert_int_equal(hn_compare_anthropometry_of(s, 3, &as), HN_OK);
    const double rel = 2e-9; /* the scaled file prints 10 significant digits */
    assert_near(as.stature_cm, 160.0, 0);
    assert_near(as.head_mass_kg, LAMBDA_M * 4.42, rel * 4.42);
    assert_near(as.head_neck_mass_ratio, am.head_neck_mass_ratio, rel * 4); /* unchanged */
    assert_near(am.head_neck_mass_ratio, 4.42 / 1.15, 1e-12);
    assert_near(as.neck_circumference_cm, LAMBDA_L * 2 * HN_PI * 6.032, rel * 40);
    assert_near(as.torque_flex_Nm, LAMBDA_K * am.torque_flex_Nm, rel);
    assert_near(as.torque_ext_Nm, LAMBDA_K * am.torque_ext_Nm, rel);
    assert_near(as.damping_cmax, LAMBDA_D * 3.077, rel * 3);
    assert_near(as.damping_c0, LAMBDA_D * 0.4615, rel);
    /* the scaled neck is stiffer than female35's (0.65 x the male curve vs
     * lambda_K = 0.764 x it) under a lighter head (2.83 vs 3.47 kg): docs/model.md §15 */
    assert_true(as.torque_flex_Nm > a.torque_flex_Nm && as.head_mass_kg < a.head_mass_kg);
    /* scaling neither adds nor removes estimates: the D numbers from E sources count */
    assert_int_equal(as.estimated, am.estimated);
    assert_true(as.estimated > hn_model_param_tag_count(s, 'E'));
    hn_model_free(s);
    hn_model_free(f);
    hn_model_free(m);
}

static void test_bad_input(void **state)
{
    (void)state;
    hn_model *f = load(FEMALE35);
    make_fake(&fa, 1.0, 0.0);
    make_fake(&fb, 1.0, 0.0);
    set_up(f, f, &fa, &fb);
    cmp.nmodel = 1;
    assert_int_equal(hn_compare_evaluate(&cmp), HN_ERR_ARG);
    set_up(f, f, &fa, &fb);
    fb.col[0][7] = 7.5; /* not 1 ms rows */
    assert_int_equal(hn_compare_evaluate(&cmp), HN_ERR_INVALID);
    contains(hn_last_error(), "expected 1 ms rows");
    set_up(f, f, &fa, &fb);
    cmp.case_number = 9;
    assert_true(hn_compare_evaluate(&cmp) != HN_OK);
    hn_model_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_made_curves),
        cmocka_unit_test(test_delay_is_rated_against_the_reference),
        cmocka_unit_test(test_model_against_itself),
        cmocka_unit_test(test_anthropometry),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
