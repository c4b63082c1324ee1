/*
 * test_simbody_host.c - the monolithic attachment (plugin/headneck_simbody.h)
 * and the Simbody host (plugin/hosts/simbody):
 *  - with T1 prescribed by the load case, the neck attached to a Simbody
 *    system built apart from the library's own, integrated by Simbody's
 *    RungeKuttaMerson, follows `simulate` (CVODE) and its load on T1 is the C
 *    ABI's: the attachment shares the force laws and geometry exactly, and
 *    two integrators agree;
 *  - at t = 0 (before any integration) its load on T1 is the ABI's to the
 *    printed digits;
 *  - the active neck (the host's default model): its controller's states
 *    in the host's system follow `simulate` and the C ABI on case 3, and
 *    with posture control the head holds on a T1 at rest for 5 s;
 *  - two-way, the co-simulation through the C ABI converges to the
 *    monolithic run at first order in the communication step (the load held
 *    over the host's step).
 */
#include "testutil.h"
#include "model/injury.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MODEL HN_SOURCE_DIR "/models/female35.yaml"
#define ACTIVE HN_SOURCE_DIR "/models/female35_active.yaml"

static char *const dir = hn_test_dir; /* testutil.h */

/* The column `name` of a CSV ('#' lines skipped), into v (at most max rows). */
static int column(const char *path, const char *name, double *v, int max)
{
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    static char line[1 << 14];
    int col = -1, n = 0;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#')
            continue;
        line[strcspn(line, "\r\n")] = '\0';
        int k = 0;
        if (col < 0) {
            for (char *tok = strtok(line, ","); tok; tok = strtok(NULL, ","), k++)
                if (!strcmp(tok, name))
                    col = k;
            if (col < 0)
                fail_msg("%s: no column %s", path, name);
            continue;
        }
        for (char *tok = strtok(line, ","); tok; tok = strtok(NULL, ","), k++)
            if (k == col && n < max)
                v[n++] = strtod(tok, NULL);
    }
    fclose(fp);
    return n;
}

static double max_diff(const double *a, const double *b, int n)
{
    double d = 0;
    for (int i = 0; i < n; i++)
        d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

static void test_attached_neck_with_prescribed_t1_follows_simulate(void **state)
{
    (void)state;
    static char out[16384];
    char pres[320], sim[320], co[320];
    snprintf(pres, sizeof pres, "%s/prescribed.csv", dir);
    snprintf(sim, sizeof sim, "%s/sim.csv", dir);
    snprintf(co, sizeof co, "%s/cosim.csv", dir);
    int rc = hn_test_run(out, sizeof out, "%s --prescribed --model %s --out %s", HN_SIMBODY_HOST,
                         MODEL, pres);
    print_message("%s", out);
    assert_int_equal(rc, 0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s simulate %s --case 3 --quiet --out %s",
                                 HN_CLI, MODEL, sim),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s cosim %s --case 3 --step-ms 0.1 --quiet --out %s", HN_CLI,
                                 MODEL, co),
                     0);
    static double a[300], b[300];
    int n = column(pres, "head_rel_t1_deg", a, 300);
    assert_int_equal(n, 251);
    assert_int_equal(column(sim, "head_rel_t1_deg", b, 300), 251);
    double d = max_diff(a, b, n);
    print_message("  attached (RungeKuttaMerson) vs simulate (CVODE): head rel. T1 %.2e deg\n", d);
    assert_true(d < 0.005);
    assert_true(fabs(a[250]) > 60); /* it did move */
    const char *loads[] = {"t1_load_fx_N", "t1_load_fz_N", "t1_load_my_Nm"};
    for (int k = 0; k < 3; k++) {
        column(pres, loads[k], a, 300);
        column(co, loads[k], b, 300);
        double dl = max_diff(a, b, 251);
        print_message("  attached vs the C ABI: %s %.2e\n", loads[k], dl);
        assert_true(dl < 0.05);
        assert_true(fabs(a[0] - b[0]) <= 1e-8 * fmax(1.0, fabs(b[0]))); /* the same numbers */
    }
    /* under a load case with its own rules (Stemper's: passive damping,
     * control none) the attachment follows them as simulate does (it ran the
     * case's c(t): 81.9° at 191 ms against simulate's 94.9° at 175) */
    const char *lc = HN_SOURCE_DIR "/models/loadcases/stemper2004_passive.yaml";
    rc = hn_test_run(out, sizeof out, "%s --prescribed --model %s --loadcase %s --out %s",
                     HN_SIMBODY_HOST, MODEL, lc, pres);
    assert_int_equal(rc, 0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate %s --case 3 --loadcase %s --quiet "
                                 "--out %s",
                                 HN_CLI, MODEL, lc, sim),
                     0);
    n = column(pres, "head_rel_t1_deg", a, 300);
    assert_int_equal(column(sim, "head_rel_t1_deg", b, 300), n);
    d = max_diff(a, b, n);
    print_message("  Stemper's load case: attached vs simulate %.2e deg\n", d);
    assert_true(d < 0.005);
    char *head = hn_test_slurp(pres);
    assert_non_null(strstr(head, "# damping: the load case's passive rule, c(0) throughout"));
    free(head);
}

/* The active neck through the attachment (its states in the Simbody
 * system, docs/model.md §17): the host's default model
 * (female35_active.yaml, posture+reflex) with T1 prescribed on case 3
 * against `simulate` and the C ABI. The bound is the passive attachment's
 * above: the attachment and simulate take T1's motion by different paths
 * (the plugin's prescription of the input against the simulation's), which
 * leaves 7e-4 deg with or without the controller, while RKM against CVODE
 * on one system with the controller differs by 2e-7 deg (test_control); a
 * reflex started at another time, a tone of another posture or a
 * controller left out moves the head by degrees. */
static void test_attached_active_neck_follows_simulate(void **state)
{
    (void)state;
    static char out[16384];
    char pres[320], sim[320], co[320];
    snprintf(pres, sizeof pres, "%s/prescribed_active.csv", dir);
    snprintf(sim, sizeof sim, "%s/sim_active.csv", dir);
    snprintf(co, sizeof co, "%s/cosim_active.csv", dir);
    int rc = hn_test_run(out, sizeof out, "cd %s && %s --prescribed --out %s", HN_SOURCE_DIR,
                         HN_SIMBODY_HOST, pres);
    print_message("%s", out);
    assert_int_equal(rc, 0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s simulate %s --case 3 --quiet --out %s",
                                 HN_CLI, ACTIVE, sim),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s cosim %s --case 3 --step-ms 0.1 --quiet --out %s", HN_CLI,
                                 ACTIVE, co),
                     0);
    static double a[300], b[300];
    assert_int_equal(column(pres, "head_rel_t1_deg", a, 300), 251);
    assert_int_equal(column(sim, "head_rel_t1_deg", b, 300), 251);
    double d = max_diff(a, b, 251), peak = 0;
    for (int i = 0; i < 251; i++)
        peak = fmax(peak, fabs(b[i]));
    print_message("  active, attached vs simulate: head rel. T1 %.2e deg (peak %.2f deg)\n", d,
                  peak);
    assert_true(d < 0.005);
    assert_true(peak > 40 && peak < 55); /* posture+reflex: 47.7 deg; none 51.7 at 250 ms */
    const char *loads[] = {"t1_load_fx_N", "t1_load_fz_N", "t1_load_my_Nm"};
    for (int k = 0; k < 3; k++) {
        column(pres, loads[k], a, 300);
        column(co, loads[k], b, 300);
        double dl = max_diff(a, b, 251);
        print_message("  active, attached vs the C ABI: %s %.2e\n", loads[k], dl);
        assert_true(dl < 0.05);
    }
}

/* --control posture through the attachment, T1 upright and at rest for
 * 5 s, gravity on: the head angle rel. T1 changes by less than 1° and the
 * load on T1 is the weight of head and neck; control none falls. */
static void test_attached_active_neck_holds_at_rest(void **state)
{
    (void)state;
    static char out[16384];
    char pres[320];
    snprintf(pres, sizeof pres, "%s/rest_active.csv", dir);
    const char *lc = HN_SOURCE_DIR "/models/loadcases/at_rest.yaml";
    int rc = hn_test_run(out, sizeof out,
                         "%s --prescribed --model %s --loadcase %s --control posture "
                         "--duration-ms 5000 --accuracy 1e-6 --out %s",
                         HN_SIMBODY_HOST, ACTIVE, lc, pres);
    print_message("%s", out);
    assert_int_equal(rc, 0);
    static double v[5100];
    assert_int_equal(column(pres, "head_rel_t1_deg", v, 5100), 5001);
    double drift = 0;
    for (int i = 0; i < 5001; i++)
        drift = fmax(drift, fabs(v[i]));
    column(pres, "t1_load_fz_N", v, 5100);
    double weight = -(3.47 + 0.663) * 9.81;
    print_message("  attached, posture, at rest 5 s: head angle change %.2e deg; T1 load fz "
                  "%.5f N at 5 s (weight %.5f N)\n",
                  drift, v[5000], weight);
    assert_true(drift < 1.0);
    assert_true(fabs(v[5000] - weight) < 0.01 * fabs(weight));
    rc = hn_test_run(out, sizeof out,
                     "%s --prescribed --model %s --loadcase %s --control none --duration-ms 250 "
                     "--out %s",
                     HN_SIMBODY_HOST, ACTIVE, lc, pres);
    assert_int_equal(rc, 0);
    assert_int_equal(column(pres, "head_rel_t1_deg", v, 5100), 251);
    print_message("  attached, none, at rest: the head falls %.1f deg in 250 ms\n", fabs(v[250]));
    assert_true(fabs(v[250]) > 30);
}

static void test_cosim_converges_to_monolithic_at_first_order(void **state)
{
    (void)state;
    static char out[16384];
    int rc = hn_test_run(out, sizeof out,
                         "%s --model %s --out-dir %s --steps-ms 0.25,0.5,1 --duration-ms 160",
                         HN_SIMBODY_HOST, MODEL, dir);
    print_message("%s", out);
    assert_int_equal(rc, 0);
    char table[320];
    snprintf(table, sizeof table, "%s/simbody_steps.csv", dir);
    double h[4], rel[4], load[4];
    assert_int_equal(column(table, "step_ms", h, 4), 3);
    column(table, "max_diff_head_rel_t1_deg", rel, 4);
    column(table, "max_diff_t1_load_N", load, 4);
    for (int i = 0; i + 1 < 3; i++) {
        double r = rel[i + 1] / rel[i], l = load[i + 1] / load[i];
        print_message("  H %.2f -> %.2f ms: head rel. T1 diff x%.2f, load diff x%.2f\n", h[i],
                      h[i + 1], r, l);
        assert_true(r > 1.6 && r < 2.5); /* first order: x2 */
        assert_true(l > 1.6 && l < 2.6);
    }
    assert_true(rel[0] < 0.02); /* and small: 0.25 ms steps within 0.02° */
    char mono[320];
    snprintf(mono, sizeof mono, "%s/simbody_monolithic.csv", dir);
    static double v[300];
    int n = column(mono, "t1_load_fz_N", v, 300);
    assert_int_equal(n, 161);
    /* at rest at t = 0 the torso carries (about) the weight of head and neck */
    assert_near(v[0], -(3.47 + 0.663) * 9.81, 3.0);
    /* the summary's peak is the monolithic run's largest |head angle rel.
     * T1|, and near its end (160 ms: the head still extending) none */
    static double rel_deg[300], t_ms[300];
    assert_int_equal(column(mono, "head_rel_t1_deg", rel_deg, 300), 161);
    column(mono, "time_ms", t_ms, 300);
    int ipk = 0;
    for (int i = 1; i < 161; i++)
        if (fabs(rel_deg[i]) > fabs(rel_deg[ipk]))
            ipk = i;
    char want[128];
    if (t_ms[ipk] >= t_ms[160] - HN_PEAK_AT_END_MS - 1e-9)
        snprintf(want, sizeof want,
                 "monolithic: peak head rel. T1 %s %.2f deg (still %s at %.0f ms)",
                 rel_deg[ipk] < 0 ? "≤" : "≥", rel_deg[ipk],
                 rel_deg[ipk] < 0 ? "falling" : "rising", t_ms[ipk]);
    else
        snprintf(want, sizeof want, "monolithic: peak head rel. T1 %.2f deg at %.0f ms",
                 rel_deg[ipk], t_ms[ipk]);
    if (!strstr(out, want))
        fail_msg("expected \"%s\" in the summary", want);
}

/* --out-dir's files are one output set: a manifest names them, and a run
 * that fails part way (a member's target is a folder) leaves the earlier
 * set as it was, the monolithic run's file included. */
static void test_out_dir_is_one_output_set(void **state)
{
    (void)state;
    static char out[16384];
    char sub[320], path[400];
    snprintf(sub, sizeof sub, "%s/set", dir);
    assert_int_equal(hn_test_run(out, sizeof out, "mkdir -p %s", sub), 0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s --model %s --out-dir %s --steps-ms 1 "
                                 "--duration-ms 20 --quiet",
                                 HN_SIMBODY_HOST, MODEL, sub),
                     0);
    snprintf(path, sizeof path, "%s/manifest.json", sub);
    char *manifest = hn_test_slurp(path);
    assert_non_null(strstr(manifest, "\"simbody_monolithic.csv\""));
    assert_non_null(strstr(manifest, "\"simbody_cosim_1ms.csv\""));
    assert_non_null(strstr(manifest, "\"simbody_steps.csv\""));
    /* --loadcase belongs to --prescribed: refused beside --out-dir (it was
     * ignored, the hosts running their own pulse, and recorded) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s --model %s --out-dir %s --loadcase "
                                 "models/loadcases/at_rest.yaml --quiet",
                                 HN_SIMBODY_HOST, MODEL, sub),
                     2);
    assert_non_null(strstr(out, "--loadcase is for --prescribed"));
    /* and --steps-ms to --out-dir: --prescribed has no communication step */
    assert_int_equal(hn_test_run(out, sizeof out, "%s --prescribed --steps-ms 0.5 --out %s/p.csv",
                                 HN_SIMBODY_HOST, sub),
                     2);
    assert_non_null(strstr(out, "--steps-ms is for --out-dir"));
    /* the command as given (it was "--out-dir DIR" alone, whatever ran) */
    char want[600];
    snprintf(want, sizeof want,
             "\"command\": \"headneck_simbody_host --model %s --out-dir %s --steps-ms 1 "
             "--duration-ms 20 --quiet\"",
             MODEL, sub);
    assert_non_null(strstr(manifest, want));
    free(manifest);
    snprintf(path, sizeof path, "%s/simbody_monolithic.csv", sub);
    char *csv = hn_test_slurp(path); /* the columns' conventions, as the channels' */
    assert_non_null(strstr(csv, "# frame: t1_x_mm, t1_z_mm T1's centre in the sled frame S (x "
                                "forward, z down)"));
    assert_non_null(strstr(csv, "t1_load_* the neck's load on T1 at its centre, model frame M"));
    free(csv);
    static double v[300];
    assert_int_equal(column(path, "time_ms", v, 300), 21);
    assert_int_equal(hn_test_run(out, sizeof out, "mkdir %s/simbody_cosim_0.5ms.csv", sub), 0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s --model %s --out-dir %s --steps-ms 0.5,1 "
                                 "--duration-ms 30 --quiet",
                                 HN_SIMBODY_HOST, MODEL, sub),
                     1);
    assert_non_null(strstr(out, "simbody_cosim_0.5ms.csv"));
    assert_int_equal(column(path, "time_ms", v, 300), 21); /* the earlier run's, untouched */
}

static void test_usage(void **state)
{
    (void)state;
    static char out[4096];
    assert_int_equal(hn_test_run(out, sizeof out, "%s --help", HN_SIMBODY_HOST), 0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s", HN_SIMBODY_HOST), 2);
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s --out-dir %s --steps-ms 0.3", HN_SIMBODY_HOST, dir), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s --model /nonexistent.yaml --out-dir %s",
                                 HN_SIMBODY_HOST, dir),
                     1);
    assert_non_null(strstr(out, "/nonexistent.yaml"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_attached_neck_with_prescribed_t1_follows_simulate),
        cmocka_unit_test(test_attached_active_neck_follows_simulate),
        cmocka_unit_test(test_attached_active_neck_holds_at_rest),
        cmocka_unit_test(test_cosim_converges_to_monolithic_at_first_order),
        cmocka_unit_test(test_out_dir_is_one_output_set),
        cmocka_unit_test(test_usage),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
