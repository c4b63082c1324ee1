/*
 * test_calibrate.c - `headneck calibrate` (studies/calibrate.h, study.h):
 *  - a synthetic problem with a known answer: corridors generated from
 *    female35 with two parameters moved (the passive damping and the
 *    spring's torque column, each to its value / 0.7), and calibration from
 *    the file's values (30 % below) lowers the objective and recovers both
 *    within 1 %. Both shape every channel of the response, so the answer
 *    is resolved far more finely than 1 % whatever the integrator's
 *    rounding (the end stop's torque, tried first, barely engages in this
 *    case: the objective cannot place it to 1 %, and a change of linear
 *    solver moved it 3.7 %);
 *  - the calibrated file loads and runs; its values are tagged C and are
 *    the log's best evaluation; the comment names the data and the method;
 *  - a table column moved by a factor scales the spring torque by exactly
 *    that factor (the monotone cubic is linear in its values), so the
 *    curve stays monotone by construction;
 *  - refusals: a P-tagged number without --allow-paper-values, an unknown
 *    path, a section, a string, a single table point, an empty or inverted
 *    range, a range that excludes the file's value, a bound at which the
 *    model does not load: exit 2, the message names the path, no file left.
 */
#include "testutil.h"
#include "io/csv.h"
#include "model/channels.h"
#include "studies/calibrate.h"
#include "studies/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FEMALE35 HN_SOURCE_DIR "/models/female35.yaml"
#define STEMPER_INPUT HN_SOURCE_DIR "/models/inputs/stemper2004_t1.csv"
#define STEMPER_LC HN_SOURCE_DIR "/models/loadcases/stemper2004_passive.yaml"

static char *const dir = hn_test_dir;
static char out[1 << 16];

#define C0_PARAM "damping_functions[2].c0_Nms_per_rad=0.1:1"
#define FACTOR_PARAM "stiffness.table_deg_Nm[][1]=0.5:2"
#define C0_TRUE (0.3 / 0.7)
#define FACTOR_TRUE (1.0 / 0.7)

static char *read_text(const char *path)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    static char text[1 << 17];
    size_t n = fread(text, 1, sizeof text - 1, fp);
    fclose(fp);
    text[n] = '\0';
    return text;
}

/* The truth: female35 with c0 of damping function 3 and the spring's
 * torque column moved, written as calibrate writes a candidate. */
static void write_truth(const char *path)
{
    static hn_study s;
    assert_int_equal(hn_study_open(&s, FEMALE35, 1, 0), HN_OK);
    assert_int_equal(hn_study_add_param(&s, C0_PARAM), HN_OK);
    assert_int_equal(hn_study_add_param(&s, FACTOR_PARAM), HN_OK);
    const double x[2] = {C0_TRUE, FACTOR_TRUE};
    hn_sbuf b = {0};
    assert_int_equal(hn_study_compose(&s, x, NULL, NULL, NULL, path, &b), HN_OK);
    hn_test_write(path, b.s);
    hn_sbuf_free(&b);
    hn_study_close(&s);
}

/* The factor by which m's spring torque stands to female35's (one factor
 * at every angle: test_column_factor_scales_the_curve). */
static double spring_factor(const hn_model *m)
{
    hn_model *a = NULL;
    assert_int_equal(hn_model_load(FEMALE35, &a), HN_OK);
    double th = 5.0 * 3.14159265358979 / 180;
    double f = hn_force_spring_torque(m, 0.65, th) / hn_force_spring_torque(a, 0.65, th);
    hn_model_free(a);
    return f;
}

/* Corridors lo = hi = the truth's response, 0-150 ms, and a load case using them. */
static void write_synthetic_set(const char *truth, const char *corridors, const char *lc_path)
{
    hn_model *m = NULL;
    hn_loadcase *lc = NULL;
    hn_sim *sim = NULL;
    if (hn_model_load(truth, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(hn_loadcase_load(STEMPER_LC, &lc), HN_OK);
    assert_int_equal(hn_sim_create(m, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, lc), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 0.160), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    const char *ch[7] = {"head_rel_t1_deg", "head_x_rel_t1_mm", "c2c3_deg", "c3c4_deg",
                         "c4c5_deg",        "c5c6_deg",         "c6c7_deg"};
    FILE *fp = fopen(corridors, "w");
    assert_non_null(fp);
    fprintf(fp, "# SYNTHETIC corridors: female35 with c0 and the spring's torque moved (test)\n");
    fprintf(fp, "%s", HN_TIME_COLUMN);
    for (int k = 0; k < 7; k++)
        fprintf(fp, ",%s_lo,%s_hi", ch[k], ch[k]);
    fputc('\n', fp);
    for (int i = 0; i <= 150; i++) {
        fprintf(fp, "%d", i);
        for (int k = 0; k < 7; k++) {
            double v = hn_sim_channel(sim, ch[k])[i];
            fprintf(fp, ",%.10g,%.10g", v, v);
        }
        fputc('\n', fp);
    }
    fclose(fp);
    hn_sim_free(sim);
    hn_loadcase_free(lc);
    hn_model_free(m);
    char text[2048];
    snprintf(text, sizeof text,
             "name: synthetic_recovery\ninput: %s\nsled_initial_velocity_kmh: 0\n"
             "rail_angle_deg: 0\nposture: neutral\ndamping: passive\ncorridors: %s\n"
             "synthetic: true\n",
             STEMPER_INPUT, corridors);
    hn_test_write(lc_path, text);
}

static const hn_param_info *param(const hn_model *m, const char *name, hn_param_info *p)
{
    for (int i = 0; i < hn_model_param_count(m); i++) {
        hn_model_param(m, i, p);
        if (!strcmp(p->name, name))
            return p;
    }
    fail_msg("no parameter %s", name);
    return NULL;
}

static void test_recovers_two_moved_parameters(void **state)
{
    (void)state;
    char truth[512], cor[512], lc[512], cal[512], log[512];
    snprintf(truth, sizeof truth, "%s/truth.yaml", dir);
    snprintf(cor, sizeof cor, "%s/synthetic_corridors.csv", dir);
    snprintf(lc, sizeof lc, "%s/synthetic.yaml", dir);
    snprintf(cal, sizeof cal, "%s/calibrated.yaml", dir);
    snprintf(log, sizeof log, "%s/calibrated.log.csv", dir);
    write_truth(truth);
    write_synthetic_set(truth, cor, lc);
    int rc = hn_test_run(out, sizeof out,
                         "%s calibrate %s --loadcase %s --param '" C0_PARAM
                         "' --param '" FACTOR_PARAM "' --no-peak-limit --algorithm bobyqa "
                         "--budget 150 --xtol 1e-7 --duration-ms 160 --out %s --quiet",
                         HN_CLI, FEMALE35, lc, cal);
    if (rc != 0)
        fail_msg("calibrate failed (%d): %s", rc, out);
    print_message("%s", out);
    hn_model *m = NULL;
    if (hn_model_load(cal, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_param_info p;
    double c0 = atof(param(m, "damping_functions[2].c0_Nms_per_rad", &p)->value);
    assert_int_equal(p.tag, 'C');
    assert_non_null(strstr(p.source, "bobyqa"));
    assert_non_null(strstr(p.source, "budget 150"));
    /* the file's comment names the data, objective, method and the old value */
    char *text = read_text(cal), *line = strstr(text, "c0_Nms_per_rad: ");
    for (int i = 0; line && i < 2; i++) /* the third damping function's */
        line = strstr(line + 1, "c0_Nms_per_rad: ");
    assert_non_null(line);
    char *eol = strchr(line, '\n');
    *eol = '\0';
    assert_non_null(strstr(line, "# C calibrated: 0.3 -> "));
    assert_non_null(strstr(line, "fit to synthetic_recovery ("));
    assert_non_null(strstr(line, "synthetic_corridors.csv)"));
    assert_non_null(strstr(line, "iso J "));
    assert_non_null(strstr(line, "was E placeholder baseline"));
    *eol = '\n';
    assert_non_null(strstr(text, "# Written by: headneck calibrate "));
    double factor = spring_factor(m);
    assert_int_equal(param(m, "stiffness.table_deg_Nm", &p)->tag, 'C');
    print_message("  c0 %.6f (true %.6f), spring factor %.6f (true %.6f)\n", c0, C0_TRUE, factor,
                  FACTOR_TRUE);
    assert_near(c0, C0_TRUE, 0.01 * C0_TRUE);
    assert_near(factor, FACTOR_TRUE, 0.01 * FACTOR_TRUE);
    /* the other damping functions and numbers keep their values and tags */
    assert_string_equal(param(m, "damping_functions[1].c0_Nms_per_rad", &p)->value, "0.3");
    assert_int_equal(p.tag, 'E');
    assert_int_equal(hn_model_param_tag_count(m, 'C'), 2); /* c0 and the table */

    /* the log's best evaluation holds the file's values; its header says
     * what a 0 in a rating column can stand for */
    char *logtext = hn_test_slurp(log);
    assert_non_null(strstr(logtext, "# iso, S, R*, peak*: 0 also where a run that ran (ok = 1) "
                                    "gave no finite value"));
    free(logtext);
    hn_table t;
    assert_int_equal(hn_table_read(log, &t), HN_OK);
    const double *J = hn_table_require(&t, "J"), *x0 = hn_table_require(&t, "x0"),
                 *x1 = hn_table_require(&t, "x1");
    assert_non_null(J);
    size_t best = 0;
    for (size_t i = 1; i < t.nrow; i++)
        if (J[i] < J[best])
            best = i;
    assert_near(x0[best], c0, 1e-9 * c0);
    assert_near(x1[best], factor, 1e-9 * factor);
    assert_true(J[best] < 0.02); /* R close to 1 on every channel */
    /* the first evaluation is the file's values; the calibration improved on it */
    assert_true(x0[0] == 0.3 && x1[0] == 1.0);
    print_message("  J %.3g at the file's values, %.3g at the best\n", J[0], J[best]);
    assert_true(J[best] < 0.1 * J[0]);
    hn_table_free(&t);

    /* it runs */
    hn_sim *sim = NULL;
    hn_loadcase *l = NULL;
    assert_int_equal(hn_loadcase_load(lc, &l), HN_OK);
    assert_int_equal(hn_sim_create(m, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, l), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    assert_int_equal(hn_sim_row_count(sim), 251);
    hn_sim_free(sim);
    hn_loadcase_free(l);
    hn_model_free(m);
}

/* The study's file with the parameters at x, written as NAME in the scratch
 * folder and loaded. */
static hn_model *composed(hn_study *s, const double *x, const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    hn_sbuf b = {0};
    assert_int_equal(hn_study_compose(s, x, NULL, NULL, NULL, path, &b), HN_OK);
    hn_test_write(path, b.s);
    hn_sbuf_free(&b);
    hn_model *m = NULL;
    if (hn_model_load(path, &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    return m;
}

static void test_column_factor_scales_the_curve(void **state)
{
    (void)state;
    static hn_study s;
    assert_int_equal(hn_study_open(&s, FEMALE35, 1, 0), HN_OK);
    assert_int_equal(hn_study_add_param(&s, "stiffness.table_deg_Nm[][1]=0.5:2"), HN_OK);
    assert_int_equal(s.param[0].nsite, 15);
    double x = 1.75;
    hn_model *a = NULL, *m = composed(&s, &x, "factor.yaml");
    assert_int_equal(hn_model_load(FEMALE35, &a), HN_OK);
    for (double deg = -7.0; deg <= 6.9; deg += 0.25) {
        double th = deg * 3.14159265358979 / 180;
        assert_near(hn_force_spring_torque(m, 0.65, th), 1.75 * hn_force_spring_torque(a, 0.65, th),
                    1e-9);
    }
    hn_model_free(a);
    hn_model_free(m);
    hn_study_close(&s);
}

/* A per-level joint's torque column (docs/model.md §4.6) moves as a whole,
 * that joint's alone: 15 points, the other joints and the reference curve
 * unchanged. */
static void test_level_column_factor(void **state)
{
    (void)state;
    static hn_study s;
    const char *perlevel = HN_SOURCE_DIR "/models/female35_perlevel.yaml";
    assert_int_equal(hn_study_open(&s, perlevel, 1, 0), HN_OK);
    assert_int_equal(hn_study_add_param(&s, "stiffness.levels[3].table_deg_Nm[][1]=0.5:2"), HN_OK);
    assert_int_equal(s.param[0].nsite, 15);
    double x = 1.75;
    hn_model *a = NULL, *m = composed(&s, &x, "level_factor.yaml");
    assert_int_equal(hn_model_load(perlevel, &a), HN_OK);
    for (double deg = -8.0; deg <= 8.0; deg += 0.25) {
        double th = deg * 3.14159265358979 / 180;
        for (int j = 0; j < 8; j++)
            assert_near(hn_force_joint_spring_torque(m, j, 0.65, th),
                        (j == 3 ? 1.75 : 1.0) * hn_force_joint_spring_torque(a, j, 0.65, th), 1e-9);
        assert_true(hn_force_spring_torque(m, 0.65, th) == hn_force_spring_torque(a, 0.65, th));
    }
    hn_model_free(a);
    hn_model_free(m);
    hn_study_close(&s);
}

/* One direction of a joint's torque column (docs/model.md §4.6): "[-][1]"
 * the 7 rows of negative angle (extension), "[+][1]" the 7 of positive
 * angle; the curve scales by one factor below 0 and by the other above, the
 * other joints unchanged; the two together are two parameters, and a
 * direction of the angle column is refused. */
static void test_level_direction_factors(void **state)
{
    (void)state;
    static hn_study s;
    const char *perlevel = HN_SOURCE_DIR "/models/female35_perlevel.yaml";
    assert_int_equal(hn_study_open(&s, perlevel, 1, 0), HN_OK);
    assert_int_equal(hn_study_add_param(&s, "stiffness.levels[4].table_deg_Nm[-][1]=0.5:2"), HN_OK);
    assert_int_equal(hn_study_add_param(&s, "stiffness.levels[4].table_deg_Nm[+][1]=0.5:3"), HN_OK);
    assert_int_equal(s.param[0].nsite, 7);
    assert_int_equal(s.param[1].nsite, 7);
    assert_int_equal(s.param[0].rows, '-');
    assert_int_equal(hn_study_add_param(&s, "stiffness.levels[4].table_deg_Nm[][1]=0.5:2"),
                     HN_ERR_INVALID); /* the same numbers again */
    assert_int_equal(hn_study_add_param(&s, "stiffness.levels[4].table_deg_Nm[-][0]=0.5:2"),
                     HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "column 0"));
    double x[2] = {1.5, 2.5};
    hn_model *a = NULL, *m = composed(&s, x, "direction_factor.yaml");
    assert_int_equal(hn_model_load(perlevel, &a), HN_OK);
    /* C3-C4's knots run -5.15 .. 7.05 deg: one factor on each side, away
     * from the intervals that meet at 0 (whose cubic's slope at 0 sees both)
     * and inside the range of motion (the stop is not scaled) */
    double prev = INFINITY;
    for (double deg = -8.0; deg <= 8.0; deg += 0.05) {
        double th = deg * 3.14159265358979 / 180;
        for (int j = 0; j < 8; j++) {
            double got = hn_force_joint_spring_torque(m, j, 0.65, th),
                   was = hn_force_joint_spring_torque(a, j, 0.65, th);
            if (j != 4)
                assert_true(got == was);
            else if ((deg > -5.1 && deg < -1.8) || (deg > 3.2 && deg < 7.0))
                assert_near(got, (deg < 0 ? 1.5 : 2.5) * was, 1e-9);
        }
        double t4 = hn_force_joint_spring_torque(m, 4, 0.65, th);
        assert_true(t4 < prev); /* still strictly resisting: monotone through 0 */
        prev = t4;
    }
    hn_model_free(a);
    hn_model_free(m);
    hn_study_close(&s);
}

/* A file calibrated again names its calibration once ("again"), and a long
 * source description is cut at a word so that the whole still loads (255
 * characters). */
static void test_description_of_a_recalibration(void **state)
{
    (void)state;
    char out[600], src[400];
    hn_calib_description("neck, 16 estimated parameters CALIBRATED (C) against stemper", 25,
                         "stemper", out, sizeof out);
    assert_string_equal(out, "neck, 25 estimated parameters CALIBRATED (C) again against stemper");
    hn_calib_description("neck", 1, "humm", out, sizeof out);
    assert_string_equal(out, "neck, 1 estimated parameter CALIBRATED (C) against humm");
    memset(src, 0, sizeof src);
    for (int i = 0; i < 50; i++)
        strcat(src, "word ");
    hn_calib_description(src, 32, "stemper2004_passive", out, sizeof out);
    assert_true(strlen(out) <= 255);
    assert_non_null(strstr(out, "... , 32 estimated parameters") ? strstr(out, "...")
                                                                 : strstr(out, "word..."));
    assert_non_null(strstr(out, ", 32 estimated parameters CALIBRATED (C) against "
                                "stemper2004_passive"));
}

/* A bad --param: exit 2, the message names the path and says why, no file. */
static void expect_refused(const char *param, const char *path, const char *why, const char *extra)
{
    char cal[512];
    snprintf(cal, sizeof cal, "%s/refused.yaml", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s calibrate %s --loadcase %s --param '%s' %s --budget 2 --out %s",
                         HN_CLI, FEMALE35, STEMPER_LC, param, extra, cal);
    if (rc != 2 || !strstr(out, path) || !strstr(out, why))
        fail_msg("--param %s: exit %d, '%s' (expected 2 and '%s', '%s')", param, rc, out, path,
                 why);
    assert_false(hn_test_exists(cal));
}

static void test_refusals_name_the_path(void **state)
{
    (void)state;
    expect_refused("cases[2].stiffness_scale=0.3:1", "cases[2].stiffness_scale", "tagged P", "");
    expect_refused("cases[2].stiffness_scale=0.3:1", "cases[2].stiffness_scale",
                   "--allow-paper-values", "");
    expect_refused("stiffness.rom_extension_degrees=-9:-6", "stiffness.rom_extension_degrees",
                   "no such field", "");
    expect_refused("stiffness=0:1", "stiffness", "a section or list", "");
    expect_refused("damping_functions[2].description=0:1", "damping_functions[2].description",
                   "is not a number", "");
    expect_refused("stiffness.table_deg_Nm[3][1]=-3:-1", "stiffness.table_deg_Nm[3][1]",
                   "one point of a table", "");
    expect_refused("stiffness.stop_torque_Nm=5:5", "stiffness.stop_torque_Nm", "is empty", "");
    expect_refused("stiffness.stop_torque_Nm=10:2", "stiffness.stop_torque_Nm", "is inverted", "");
    expect_refused("stiffness.stop_torque_Nm=6:10", "stiffness.stop_torque_Nm", "outside the range",
                   "");
    expect_refused("stiffness.stop_exponent=0.5:4", "stiffness.stop_exponent",
                   "does not load with stiffness.stop_exponent = 0.5", "");
    expect_refused("stiffness.table_deg_Nm[][1]=0:2", "stiffness.table_deg_Nm[][1]", "> 0", "");
    expect_refused("stiffness.stop_torque_Nm", "stiffness.stop_torque_Nm", "PATH=LO:HI", "");
    /* allowed with the flag (two evaluations) */
    char cal[512];
    snprintf(cal, sizeof cal, "%s/paper.yaml", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s calibrate %s --loadcase %s --param 'cases[2].stiffness_scale=0.5:0.8'"
                         " --allow-paper-values --budget 2 --duration-ms 60 --T-ms 60 --out %s "
                         "--quiet",
                         HN_CLI, FEMALE35, STEMPER_LC, cal);
    if (rc != 0)
        fail_msg("with --allow-paper-values: %d, %s", rc, out);
    assert_true(hn_test_exists(cal));
    /* the summary's counts add up to the total: the start's evaluation is
     * said (stage 1's count left it out, 8 + 3 of 12) */
    assert_non_null(strstr(out, "; 2 evaluations in "));
    assert_non_null(strstr(out, "\nthe start: 1 evaluation (the file's values"));
    assert_non_null(strstr(out, "\nstage 1: 1 evaluations, "));
    char *y = hn_test_slurp(cal);
    assert_non_null(strstr(y, "; the start: 1 evaluation; stage 1: 1 evaluations, "));
    free(y);
}

/* What cannot be fitted is refused before any evaluation, with no model
 * written: every channel at weight 0 (the ISO term has nothing to fit), and
 * a run shorter than the corridors' window (its scores would be taken over
 * the run alone while the file says 0-126 ms). */
static void test_refused_before_any_run(void **state)
{
    (void)state;
    char cal[512], weights[2048] = "";
    snprintf(cal, sizeof cal, "%s/unfittable.yaml", dir);
    hn_study s;
    assert_int_equal(hn_study_open(&s, FEMALE35, 1, 0), HN_OK);
    assert_int_equal(hn_study_add_target(&s, STEMPER_LC, NULL, NULL, 3, 0), HN_OK);
    const hn_corridor_set *cs = &s.target[0].cs;
    for (int k = 0; k < cs->n; k++)
        snprintf(weights + strlen(weights), sizeof weights - strlen(weights), " --weight %s=0",
                 cs->c[k].channel);
    assert_int_equal(hn_study_set_duration(&s, 0, 125, 1), HN_ERR_ARG); /* the window: 0-126 ms */
    assert_int_equal(hn_study_set_duration(&s, 0, 126, 1), HN_OK);
    assert_int_equal(hn_study_set_duration(&s, 0, 0, 1), HN_OK); /* 250 ms */
    hn_study_close(&s);
    const char *param = "--param 'stiffness.stop_torque_Nm=3:8' --budget 3";
    int rc = hn_test_run(out, sizeof out, "%s calibrate %s --loadcase %s %s%s --out %s", HN_CLI,
                         FEMALE35, STEMPER_LC, param, weights, cal);
    if (rc == 0 || !strstr(out, "every corridor channel of the fit sets has weight 0") ||
        strstr(out, "calibrate:    1/"))
        fail_msg("every weight 0: exit %d: %s", rc, out);
    assert_false(hn_test_exists(cal));
    /* S of corridors without the paper's four channels (Stemper's): every
     * run's J was the failure value and the file said "C calibrated" */
    for (int k = 0; k < 2; k++) {
        rc =
            hn_test_run(out, sizeof out, "%s calibrate %s --loadcase %s %s --objective %s --out %s",
                        HN_CLI, FEMALE35, STEMPER_LC, param, k ? "weighted" : "S", cal);
        if (rc == 0 || !strstr(out, "no fit set's corridors have the four channels S needs") ||
            strstr(out, "calibrate:    1/"))
            fail_msg("--objective %s on Stemper: exit %d: %s", k ? "weighted" : "S", rc, out);
        assert_false(hn_test_exists(cal));
    }
    /* --out a folder: said so (it asked for --log first, as for a device) */
    rc = hn_test_run(out, sizeof out, "%s calibrate %s --loadcase %s %s --out %s", HN_CLI, FEMALE35,
                     STEMPER_LC, param, dir);
    if (rc != 2 || !strstr(out, "a folder") || strstr(out, "give --log FILE too"))
        fail_msg("--out a folder: exit %d: %s", rc, out);
    rc = hn_test_run(out, sizeof out, "%s calibrate %s --loadcase %s %s --duration-ms 50 --out %s",
                     HN_CLI, FEMALE35, STEMPER_LC, param, cal);
    if (rc != 2 || !strstr(out, "its scores' window is 0-126 ms (what its corridors cover), "
                                "longer than the 50 ms simulated"))
        fail_msg("--duration-ms 50: exit %d: %s", rc, out);
    assert_false(hn_test_exists(cal));
    /* the two set one number: the last one won, in silence, either way */
    rc = hn_test_run(out, sizeof out,
                     "%s calibrate %s --loadcase %s %s --no-peak-limit --peak-margin 0.2 --out %s",
                     HN_CLI, FEMALE35, STEMPER_LC, param, cal);
    if (rc != 2 || !strstr(out, "--peak-margin and --no-peak-limit: give one"))
        fail_msg("--no-peak-limit --peak-margin: exit %d: %s", rc, out);
    assert_false(hn_test_exists(cal));
    /* a channel weighted twice (the first won in silence), and a fit set
     * given as a validation set (its scores were called "never seen by the
     * objective") */
    const char *twice[][2] = {{"--weight head_rel_t1_deg=3 --weight head_rel_t1_deg=0",
                               "one weight per channel: head_rel_t1_deg has 3 already"},
                              {"--validate-on " STEMPER_LC,
                               "is the fit set " STEMPER_LC " (--loadcase): a set the "
                               "objective fits is no validation"}};
    for (int k = 0; k < 2; k++) {
        rc = hn_test_run(out, sizeof out, "%s calibrate %s --loadcase %s %s %s --out %s", HN_CLI,
                         FEMALE35, STEMPER_LC, param, twice[k][0], cal);
        if (rc != 2 || !strstr(out, twice[k][1]))
            fail_msg("%s: exit %d: %s", twice[k][0], rc, out);
        assert_false(hn_test_exists(cal));
    }
}

/* Scaled copies share what their origins share: the Humm set scaled to
 * female35 uses Stemper's pulse and corridor file, in other units, as the
 * scaled Stemper set does (it was called independent of it). */
static void test_scaled_sets_are_not_independent(void **state)
{
    (void)state;
    char held_p[600], fit_p[600], own_p[600];
    snprintf(held_p, sizeof held_p, "%s/models/loadcases/humm2021_female_passive_female35.yaml",
             HN_SOURCE_DIR);
    snprintf(fit_p, sizeof fit_p, "%s/models/loadcases/stemper2004_passive_female35.yaml",
             HN_SOURCE_DIR);
    snprintf(own_p, sizeof own_p, "%s/models/loadcases/jari_synthetic.yaml", HN_SOURCE_DIR);
    hn_loadcase *held, *fit, *own;
    assert_int_equal(hn_loadcase_load(held_p, &held), HN_OK);
    assert_int_equal(hn_loadcase_load(fit_p, &fit), HN_OK);
    assert_int_equal(hn_loadcase_load(own_p, &own), HN_OK);
    char dep[400];
    const hn_loadcase *lc[1] = {fit};
    const hn_corridor_set *cs[1] = {NULL};
    hn_calib_dependence(held, lc, cs, 1, dep, sizeof dep);
    if (!strstr(dep, "not independent: it shares stemper2004_passive_female35's laboratory and "
                     "pulse, the same corridor file and T1 input, through the sets they were "
                     "scaled from)"))
        fail_msg("'%s'", dep);
    hn_calib_dependence(own, lc, cs, 1, dep, sizeof dep); /* an unrelated set: independent */
    assert_string_equal(dep, "");
    hn_loadcase_free(held);
    hn_loadcase_free(fit);
    hn_loadcase_free(own);
}

/* headneck report --calibrated: the calibrated model's pages after the
 * report's own, each marked CALIBRATED, the fit and validation sets named,
 * the published ratings shown (text read back with poppler's pdftotext). */
static void test_report_pages_of_a_calibrated_model(void **state)
{
    (void)state;
    char pdf[512], png[512], idx[600];
    snprintf(pdf, sizeof pdf, "%s/cal_report.pdf", dir);
    snprintf(png, sizeof png, "%s/cal_png", dir);
    int rc = hn_test_run(
        out, sizeof out,
        "%s report %s --case 3 --no-sensitivity --channels head_rel_t1_deg --passive %s "
        "--calibrated %s/models/"
        "female35_passive_calibrated.yaml --calibration-log %s/models/"
        "female35_passive_calibrated.log.csv --compare-loadcase %s --compare-loadcase "
        "%s/models/loadcases/humm2021_female_passive.yaml --published "
        "%s/models/stemper2004/safer_v11_iso18571.csv --out %s --png-dir %s --quiet",
        HN_CLI, FEMALE35, STEMPER_LC, HN_SOURCE_DIR, HN_SOURCE_DIR, STEMPER_LC, HN_SOURCE_DIR,
        HN_SOURCE_DIR, pdf, png);
    if (rc != 0)
        fail_msg("report --calibrated: %d %s", rc, out);
    snprintf(idx, sizeof idx, "%s/index.txt", png);
    char *text = read_text(idx);
    const char *pages[5] = {"calibrated_scores.png", "calibrated_stemper2004_passive.png",
                            "calibrated_humm2021_female_passive.png", "calibration_convergence.png",
                            "calibration_paths.png"};
    for (int k = 0; k < 5; k++)
        if (!strstr(text, pages[k]))
            fail_msg("index.txt has no %s", pages[k]);
    assert_non_null(strstr(text, "VALIDATION set (never seen by the objective)"));
    /* Humm's set shares Stemper's corridor file and pulse, and says so */
    assert_non_null(strstr(text, "humm2021_female_passive · VALIDATION set (never seen by the "
                                 "objective) (not independent: it shares Stemper's laboratory "
                                 "and pulse"));
    assert_non_null(strstr(text, "stemper2004_passive · FIT set"));
    /* index.txt holds the whole title (it was cut at 160 bytes, mid-phrase) */
    assert_non_null(strstr(text, "and pulse, the same corridor file and T1 input)"));
    rc = hn_test_run(out, sizeof out, "pdftotext -f %d %s - | tr -s ' \n' ' '",
                     hn_test_pdf_pages(pdf) - 4, pdf);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "SAFER HBM v11"));
    assert_non_null(strstr(out, "50th-percentile male")); /* which model, which body size */
    assert_non_null(strstr(out, "0.961"));                /* the published head angle rating */
    assert_non_null(strstr(out, "CALIBRATED (C)"));
    assert_non_null(strstr(out, "(validation)"));
    /* bad use: the calibrated pages' options need --calibrated */
    rc = hn_test_run(out, sizeof out, "%s report %s --case 3 --published x.csv --out %s", HN_CLI,
                     FEMALE35, pdf);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "need --calibrated"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_column_factor_scales_the_curve),
        cmocka_unit_test(test_level_column_factor),
        cmocka_unit_test(test_level_direction_factors),
        cmocka_unit_test(test_description_of_a_recalibration),
        cmocka_unit_test(test_refusals_name_the_path),
        cmocka_unit_test(test_refused_before_any_run),
        cmocka_unit_test(test_recovers_two_moved_parameters),
        cmocka_unit_test(test_scaled_sets_are_not_independent),
        cmocka_unit_test(test_report_pages_of_a_calibrated_model),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
