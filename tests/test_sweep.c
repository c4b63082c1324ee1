/*
 * test_sweep.c - sweeps (studies/sweep.h, `headneck sweep`): grids and
 * sample files give the planned samples in order; every row is what a run
 * of its own gives (model numbers through hn_model_derive, a shared settled
 * posture or not); the table is the same bytes for 1, 2 or 3 threads, and
 * shards concatenate to it; a failed run is a row with its error; a caller
 * that runs the samples itself (run_model) is handed each sample's derived
 * model, or NULL and the reason, and needs no case or load case; the
 * command's usage and exit codes.
 */
#include "testutil.h"
#include "assess/score.h"
#include "model/channels.h"
#include "model/injury.h"
#include "model/sim_reuse.h"
#include "studies/sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static hn_model *model;
#define DURATION 0.060 /* short runs: the checks need no more */

static void test_grid_plan(void **state)
{
    (void)state;
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "cases[2].stiffness_scale=0.4:0.9:6; case=1,3"), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "damping_factor=0.8"), HN_OK);
    assert_int_equal(hn_sweep_count(sw), 12);
    assert_int_equal(hn_sweep_param_count(sw), 3);
    assert_string_equal(hn_sweep_param_name(sw, 0), "cases[2].stiffness_scale");
    assert_int_equal(hn_sweep_param_kind(sw, 0), HN_SWEEP_MODEL);
    assert_int_equal(hn_sweep_param_kind(sw, 1), HN_SWEEP_KIND_CASE);
    assert_int_equal(hn_sweep_param_kind(sw, 2), HN_SWEEP_KIND_DAMPING);
    double v[3];
    /* the first axis varies slowest: sample 3 = (0.5, 3, 0.8) */
    assert_int_equal(hn_sweep_sample(sw, 3, v), HN_OK);
    assert_near(v[0], 0.4 + 0.5 / 5, 1e-15);
    assert_true(v[1] == 3 && v[2] == 0.8);
    assert_int_equal(hn_sweep_sample(sw, 11, v), HN_OK);
    assert_true(v[0] == 0.9 && v[1] == 3); /* both ends exact */
    assert_int_equal(hn_sweep_sample(sw, 12, v), HN_ERR_ARG);
    hn_sweep_free(sw);

    const char *bad[] = {"case", "case=1.5", "x=1:2:0", "a=1;a=2", "a=1,,2", "a=1e999"};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        assert_int_equal(hn_sweep_create(&sw), HN_OK);
        assert_int_equal(hn_sweep_add_grid(sw, bad[k]), HN_ERR_ARG);
        print_message("  '%s': %s\n", bad[k], hn_last_error());
        hn_sweep_free(sw);
    }
    /* a range of one point would drop TO; a fractional N is a range's mistake */
    const char *why[][2] = {{"a=0.5:1:1", "one point from 0.5 to 1"},
                            {"a=0:150:2.5", "expected FROM:TO:N, N a whole number"}};
    for (size_t k = 0; k < 2; k++) {
        assert_int_equal(hn_sweep_create(&sw), HN_OK);
        assert_int_equal(hn_sweep_add_grid(sw, why[k][0]), HN_ERR_ARG);
        if (!strstr(hn_last_error(), why[k][1]))
            fail_msg("'%s': %s", why[k][0], hn_last_error());
        hn_sweep_free(sw);
    }
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "a=0.5:0.5:1"), HN_OK); /* one point, said once */
    assert_int_equal(hn_sweep_count(sw), 1);
    hn_sweep_free(sw);
}

static void test_sample_file(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/samples.csv", hn_test_dir);
    hn_test_write(path, "# three samples\n"
                        "case, loadcase, damping_functions[2].c_max_Nms_per_rad\n"
                        "3, models/loadcases/jari_synthetic.yaml, 1.5\n"
                        "\n"
                        "1, models/loadcases/stemper2004_passive.yaml, 2.5\n"
                        "3, models/loadcases/jari_synthetic.yaml, 2.0\n");
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_read_samples(sw, path), HN_OK);
    assert_int_equal(hn_sweep_count(sw), 3);
    double v[3];
    assert_int_equal(hn_sweep_sample(sw, 1, v), HN_OK);
    assert_true(v[0] == 1 && v[2] == 2.5);
    assert_string_equal(hn_sweep_loadcase_path(sw, (int)v[1]),
                        "models/loadcases/stemper2004_passive.yaml");
    assert_int_equal(hn_sweep_sample(sw, 2, v), HN_OK);
    assert_string_equal(hn_sweep_loadcase_path(sw, (int)v[1]),
                        "models/loadcases/jari_synthetic.yaml");
    assert_int_equal(hn_sweep_add_grid(sw, "case=1"), HN_ERR_ARG); /* not both */
    hn_sweep_free(sw);
    /* ';' separated, as every CSV may be (formats.md): it was refused,
     * "'0.5;1' is not a finite decimal number" */
    hn_test_write(path, "case;stiffness_scale\n3;0.5\n1;1.25\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    if (hn_sweep_read_samples(sw, path) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(hn_sweep_count(sw), 2);
    assert_int_equal(hn_sweep_sample(sw, 1, v), HN_OK);
    assert_true(v[0] == 1 && v[1] == 1.25);
    hn_sweep_free(sw);

    hn_test_write(path, "case,stiffness_scale\n3,0.5\n3\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_true(hn_sweep_read_samples(sw, path) != HN_OK);
    print_message("  %s\n", hn_last_error());
    assert_non_null(strstr(hn_last_error(), "samples.csv:3: 1 values, expected 2"));
    hn_sweep_free(sw);

    /* a relative load case is read from the folder the sweep runs in; one
     * that names a file beside the samples file instead, or another there
     * too, is refused saying which (it ran the other folder's in silence,
     * or failed "cannot open") */
    char beside[600], dir2[600];
    snprintf(beside, sizeof beside, "%s/lc_beside.yaml", hn_test_dir);
    hn_test_write(beside, "# not read\n");
    hn_test_write(path, "loadcase\nlc_beside.yaml\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_true(hn_sweep_read_samples(sw, path) != HN_OK);
    if (!strstr(hn_last_error(), "samples.csv:2: loadcase 'lc_beside.yaml': no such file in the "
                                 "folder the sweep runs in") ||
        !strstr(hn_last_error(), "lc_beside.yaml beside the samples file exists: write that path"))
        fail_msg("%s", hn_last_error());
    hn_sweep_free(sw);
    snprintf(dir2, sizeof dir2, "%s/models", hn_test_dir);
    mkdir(dir2, 0777);
    snprintf(dir2, sizeof dir2, "%s/models/loadcases", hn_test_dir);
    mkdir(dir2, 0777);
    snprintf(beside, sizeof beside, "%s/models/loadcases/jari_synthetic.yaml", hn_test_dir);
    hn_test_write(beside, "# another file of the same name\n");
    hn_test_write(path, "loadcase\nmodels/loadcases/jari_synthetic.yaml\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_true(hn_sweep_read_samples(sw, path) != HN_OK);
    assert_non_null(strstr(hn_last_error(), "names a file in the folder the sweep runs in (which "
                                            "it reads) and another beside the samples file"));
    hn_sweep_free(sw);
    remove(beside);
    rmdir(dir2);
    snprintf(dir2, sizeof dir2, "%s/models", hn_test_dir);
    rmdir(dir2);
    snprintf(beside, sizeof beside, "%s/lc_beside.yaml", hn_test_dir);
    remove(beside);

    /* a quoted field: refused at its line (a quoted load case ran as a file
     * named with its quotes, and its row's error cell read as a quoted one) */
    hn_test_write(path, "loadcase\n\"models/loadcases/jari_synthetic.yaml\"\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_true(hn_sweep_read_samples(sw, path) != HN_OK);
    assert_non_null(strstr(hn_last_error(), "samples.csv:2: field 1"));
    assert_non_null(strstr(hn_last_error(), "a quote; sample files are plain CSV, unquoted"));
    hn_sweep_free(sw);

    /* a message that quotes the one before it reads whole (hn_error formats
     * apart from the message it quotes) */
    hn_test_write(path, "case,stiffness_scale,case\n3,0.5,3\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_true(hn_sweep_read_samples(sw, path) != HN_OK);
    print_message("  %s\n", hn_last_error());
    char want[600];
    snprintf(want, sizeof want, "%s:1: sweep: parameter 'case' given twice", path);
    assert_string_equal(hn_last_error(), want);
    hn_sweep_free(sw);

    /* a stiffness scale of 0 is a neck without springs: refused in a sample
     * file and in a grid (both ran), as the model file refuses it */
    hn_test_write(path, "stiffness_scale\n0.5\n0\n");
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_read_samples(sw, path), HN_ERR_ARG);
    snprintf(want, sizeof want, "%s:3: stiffness_scale: 0: expected a scale in (0, 10]", path);
    assert_string_equal(hn_last_error(), want);
    hn_sweep_free(sw);
    static const char *const grids[] = {"stiffness_scale=0:1:3", "stiffness_scale=0.5,0",
                                        "stiffness_scale=11"};
    for (int g = 0; g < 3; g++) {
        assert_int_equal(hn_sweep_create(&sw), HN_OK);
        assert_int_equal(hn_sweep_add_grid(sw, grids[g]), HN_ERR_ARG);
        assert_non_null(strstr(hn_last_error(), "expected a scale in (0, 10]"));
        hn_sweep_free(sw);
    }
}

/* A sweep's table in memory (fresh_tables: every sample a new simulation). */
static int fresh_tables;
static char *table(const hn_sweep *sw, int threads, int shard, int nshard, int header,
                   hn_sweep_failures *failed)
{
    hn_sweep_options o;
    hn_sweep_options_default(&o);
    o.threads = threads;
    o.shard = shard;
    o.nshard = nshard;
    o.case_number = 3;
    o.duration_s = DURATION;
    o.fresh_simulations = fresh_tables;
    hn_sweep_table_options t = {.header = header};
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_non_null(fp);
    if (hn_sweep_write_table(sw, model, &o, &t, fp, failed) != HN_OK)
        fail_msg("%s", hn_last_error());
    fclose(fp);
    return buf;
}

/* Field `col` (0-based) of the CSV line for sample k in a table. */
static double field(const char *tab, long k, int col)
{
    char key[32];
    snprintf(key, sizeof key, "\n%ld,", k);
    const char *p = strstr(tab, key);
    assert_non_null(p);
    p++;
    for (int c = 0; c < col; c++) {
        p = strchr(p, ',');
        assert_non_null(p);
        p++;
    }
    return strtod(p, NULL);
}

/* The value of largest magnitude of a channel, and its time, by hand. */
static void peak_of(const hn_sim *s, hn_channel_id id, double *v, double *t)
{
    const double *x = hn_sim_channel(s, hn_channel_name(id)),
                 *tm = hn_sim_channel(s, hn_channel_name(HN_CH_TIME));
    *v = 0;
    *t = 0;
    for (size_t i = 0; i < hn_sim_row_count(s); i++)
        if (fabs(x[i]) > fabs(*v)) {
            *v = x[i];
            *t = tm[i];
        }
}

/* The table's number (printed %.9g) is the run's, as printed. */
static int same9(double a, double b)
{
    char x[32], y[32];
    snprintf(x, sizeof x, "%.9g", a);
    snprintf(y, sizeof y, "%.9g", b);
    return !strcmp(x, y);
}

/* Every row equals a run of its own: the sample's model numbers written
 * into a derived model, its case; the c_max samples share one settled
 * posture in the sweep, and the stiffness ones each settle. */
static void test_rows_are_single_runs(void **state)
{
    (void)state;
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "case=3,5;damping_functions[2].c_max_Nms_per_rad=1,3;"
                                           "cases[2].stiffness_scale=0.6,0.7"),
                     HN_OK);
    hn_sweep_failures failed;
    char *tab = table(sw, 2, 0, 0, 1, &failed);
    assert_int_equal(failed.count, 0);
    for (long k = 0; k < hn_sweep_count(sw); k++) {
        double v[3];
        hn_sweep_sample(sw, k, v);
        const char *paths[] = {"damping_functions[2].c_max_Nms_per_rad",
                               "cases[2].stiffness_scale"};
        hn_model *d;
        assert_int_equal(hn_model_derive(model, 2, paths, v + 1, &d), HN_OK);
        hn_sim *s;
        assert_int_equal(hn_sim_create(d, (int)v[0], &s), HN_OK);
        assert_int_equal(hn_sim_set_duration(s, DURATION), HN_OK);
        if (hn_sim_run(s) != HN_OK)
            fail_msg("%s", hn_last_error());
        double pv, pt;
        peak_of(s, HN_CH_HEAD_REL_T1, &pv, &pt);
        assert_true(same9(field(tab, k, 4), pv) && field(tab, k, 5) == pt);
        peak_of(s, HN_CH_HEAD_X, &pv, &pt);
        assert_true(same9(field(tab, k, 6), pv) && field(tab, k, 7) == pt);
        peak_of(s, HN_CH_HEAD_Z, &pv, &pt);
        assert_true(same9(field(tab, k, 8), pv) && field(tab, k, 9) == pt);
        /* the criteria as a single run's scores give them (docs/model.md §10) */
        hn_injury_config cfg;
        hn_injury_result ij;
        char why[512] = "";
        hn_injury_config_of_channels(hn_channel_of_sim, s, &cfg);
        hn_injury_assess(hn_channel_of_sim, s, hn_sim_row_count(s), &cfg, &ij, why, sizeof why);
        assert_true(ij.nic_ok && ij.nkm_ok);
        double nic = ij.nic_max, nkm = ij.nkm_max;
        assert_true(same9(field(tab, k, 10), nic) && same9(field(tab, k, 12), nkm));
        hn_sim_free(s);
        hn_model_free(d);
    }
    print_message("  %ld rows equal single runs\n", hn_sweep_count(sw));
    free(tab);
    hn_sweep_free(sw);
}

static void test_threads_and_shards_give_the_same_bytes(void **state)
{
    (void)state;
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "stiffness_scale=0.5:0.8:4;"
                                           "damping_functions[2].c_max_Nms_per_rad=1.5,2.5"),
                     HN_OK);
    hn_sweep_failures failed;
    char *one = table(sw, 1, 0, 0, 1, &failed);
    for (int threads = 2; threads <= 3; threads++) {
        char *many = table(sw, threads, 0, 0, 1, &failed);
        assert_string_equal(one, many);
        free(many);
    }
    /* three shards (3, 3 and 2 samples), only the first with the header */
    char *cat = calloc(1, strlen(one) + 1);
    for (int k = 1; k <= 3; k++) {
        char *part = table(sw, 2, k, 3, k == 1, &failed);
        strcat(cat, part);
        free(part);
    }
    assert_string_equal(one, cat);
    print_message("  %zu bytes alike for 1, 2 and 3 threads and three shards\n", strlen(one));
    free(cat);
    free(one);
    hn_sweep_free(sw);
}

/* A simulation reused (hn_sim_reuse, as a sweep's worker does) gives the
 * results of a fresh one bit for bit: after a run of another case, another
 * length and a stiffer neck, its kept buffers (longer, not zero) serve a shorter run of case 3; every channel, the stats but
 * the wall time and the initial joints against hn_sim_create's. And a
 * sweep's table is the same bytes with fresh simulations. */
static void test_reused_simulations_are_fresh_ones(void **state)
{
    (void)state;
    hn_sim *fresh, *used;
    assert_int_equal(hn_sim_create(model, 3, &fresh), HN_OK);
    assert_int_equal(hn_sim_set_duration(fresh, DURATION), HN_OK);
    assert_int_equal(hn_sim_run(fresh), HN_OK);
    assert_int_equal(hn_sim_create(model, 1, &used), HN_OK);
    assert_int_equal(hn_sim_set_duration(used, 2 * DURATION), HN_OK);
    assert_int_equal(hn_sim_set_stiffness_scale(used, 0.9), HN_OK);
    assert_int_equal(hn_sim_run(used), HN_OK);
    for (int again = 0; again < 2; again++) {
        assert_int_equal(hn_sim_reuse(used, model, 3), HN_OK);
        assert_int_equal(hn_sim_set_duration(used, DURATION), HN_OK);
        assert_int_equal(hn_sim_run(used), HN_OK);
        size_t n = hn_sim_row_count(fresh);
        assert_int_equal(hn_sim_row_count(used), n);
        assert_int_equal(hn_sim_channel_count(used), hn_sim_channel_count(fresh));
        for (int c = 0; c < hn_sim_channel_count(fresh); c++) {
            const char *name = hn_sim_channel_name(fresh, c);
            assert_string_equal(hn_sim_channel_name(used, c), name);
            const double *a = hn_sim_channel(fresh, name), *b = hn_sim_channel(used, name);
            if (memcmp(a, b, n * sizeof *a) != 0)
                fail_msg("channel %s differs after hn_sim_reuse", name);
        }
        hn_sim_stats sa, sb;
        assert_int_equal(hn_sim_stats_get(fresh, &sa), HN_OK);
        assert_int_equal(hn_sim_stats_get(used, &sb), HN_OK);
        sa.wall_s = sb.wall_s = 0.0;
        assert_memory_equal(&sa, &sb, sizeof sa);
        double qa[HN_MAX_BODIES] = {0}, qb[HN_MAX_BODIES] = {0};
        assert_int_equal(hn_sim_initial_joints(fresh, qa, HN_MAX_BODIES), HN_OK);
        assert_int_equal(hn_sim_initial_joints(used, qb, HN_MAX_BODIES), HN_OK);
        assert_memory_equal(qa, qb, sizeof qa);
    }
    print_message("  %d channels x %zu rows bit-identical after hn_sim_reuse\n",
                  hn_sim_channel_count(fresh), hn_sim_row_count(fresh));
    hn_sim_free(used);
    hn_sim_free(fresh);
    assert_int_equal(hn_sim_reuse(NULL, model, 3), HN_ERR_ARG);

    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "stiffness_scale=0.5:0.8:4"), HN_OK);
    hn_sweep_failures failed;
    char *reused = table(sw, 2, 0, 0, 1, &failed);
    fresh_tables = 1;
    char *made = table(sw, 2, 0, 0, 1, &failed);
    fresh_tables = 0;
    assert_string_equal(reused, made);
    free(reused);
    free(made);
    hn_sweep_free(sw);
}

static void test_failed_run_is_a_row(void **state)
{
    (void)state;
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "cases[2].stiffness_scale=0.6,7"), HN_OK);
    hn_sweep_failures failed;
    char *tab = table(sw, 2, 0, 0, 1, &failed);
    assert_int_equal(failed.count, 1);
    print_message("%s", tab);
    assert_true(isfinite(field(tab, 0, 2)));
    assert_true(isnan(field(tab, 1, 2)));
    assert_non_null(strstr(tab, "expected a scale in (0; 5]; got 7\n"));
    free(tab);
    hn_sweep_free(sw);
}

/* run_model: the caller is handed each sample's model (its head mass the
 * sample's value), NULL and the loader's reason for a value the loader
 * refuses; no case, no load case (a missing file is never opened), no done;
 * the lines come out in sample order for any thread count. */
static int done_called;
static char *never_done(const hn_sweep_run *run, hn_sim *sim, int *keep, void *user)
{
    (void)run, (void)sim, (void)keep, (void)user;
    done_called = 1;
    return NULL;
}

static char *head_mass_line(const hn_sweep_run *run, void *user)
{
    int *seen = user;
    seen[run->sample]++;
    char *line = malloc(256);
    if (!run->model) {
        snprintf(line, 256, "%ld,failed,%s\n", run->sample,
                 strstr(run->error, "head.mass_kg") ? "names the field" : run->error);
        return line;
    }
    hn_body_info b;
    assert_int_equal(hn_model_body(run->model, hn_model_body_count(run->model) - 1, &b), HN_OK);
    snprintf(line, 256, "%ld,%.17g\n", run->sample, b.mass_kg);
    return line;
}

static void test_run_model_is_given_the_derived_model(void **state)
{
    (void)state;
    const char *name = "head.mass_kg";
    const double mass[] = {3.0, 4.5, -1.0, 3.47, 2.25};
    const char *expected = "0,3\n1,4.5\n2,failed,names the field\n3,3.4700000000000002\n4,2.25\n";
    for (int threads = 1; threads <= 2; threads++) {
        hn_sweep *sw;
        assert_int_equal(hn_sweep_create(&sw), HN_OK);
        assert_int_equal(hn_sweep_set_samples(sw, 1, &name, 5, mass), HN_OK);
        hn_sweep_options o;
        hn_sweep_options_default(&o);
        o.threads = threads;
        o.loadcase_path = "no/such/loadcase.yaml";
        o.run_model = head_mass_line;
        int seen[5] = {0};
        hn_sweep_failures failed = {.count = -1};
        done_called = 0;
        char *buf = NULL;
        size_t len = 0;
        FILE *fp = open_memstream(&buf, &len);
        assert_non_null(fp);
        if (hn_sweep_execute(sw, model, &o, never_done, seen, fp, &failed) != HN_OK)
            fail_msg("%s", hn_last_error());
        fclose(fp);
        assert_string_equal(buf, expected);
        assert_int_equal(failed.count, 1);
        assert_int_equal(failed.nshown, 1);
        assert_int_equal(failed.sample[0], 2);
        assert_int_equal(done_called, 0);
        for (int k = 0; k < 5; k++)
            assert_int_equal(seen[k], 1);
        free(buf);
        hn_sweep_free(sw);
    }
}

static void test_command(void **state)
{
    (void)state;
    char out[8192], path[512];
    assert_int_equal(hn_test_run(out, sizeof out, "%s sweep --help", HN_CLI), 0);
    assert_non_null(strstr(out, "--shard K/N"));
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s sweep models/female35.yaml --grid case=3", HN_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --grid case=3 --shard 3/2 --out x",
                                 HN_CLI),
                     2);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --grid 'stiffness_scale=0.6' --out "
                                 "%s/none.csv",
                                 HN_CLI, hn_test_dir),
                     2); /* no case, said before any line announces the runs */
    assert_non_null(strstr(out, "sweep: no case: give one (--case N)"));
    assert_null(strstr(out, "runs 0..0"));
    assert_int_equal(
        hn_test_run(out, sizeof out,
                    "%s sweep models/female35.yaml --grid 'stiffness_scale=0.6' --case 9 "
                    "--out %s/none.csv --quiet",
                    HN_CLI, hn_test_dir),
        2); /* not "no case": case 9 is not the model's */
    assert_non_null(strstr(out, "sweep: --case '9': expected one of models/female35.yaml's cases"));
    /* what every run would fail on is refused once, before any run: a
     * duration beyond the input, a tolerance hn_sim refuses; no file */
    snprintf(path, sizeof path, "%s/never.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 400 --grid "
                                 "'stiffness_scale=0.6,0.7' --threads 1 --out %s",
                                 HN_CLI, path),
                     1);
    assert_non_null(strstr(out, "the input ends at 300.000 ms, shorter than the runs' 400.000 ms"));
    assert_null(strstr(out, "runs failed"));
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --rtol 1 --grid "
                                 "'stiffness_scale=0.6,0.7' --out %s",
                                 HN_CLI, path),
                     2);
    assert_false(hn_test_exists(path));
    /* the results (NIC, Nkm and their times, ISO R) are on a 1 ms grid: any
     * other --dt-ms is refused (at 0.5 ms they read NIC 9.14 at 115 ms for
     * 6.09 at 39, an Nkm time of 339 ms in a 250 ms run); a grid value in
     * hexadecimal is no number (0x1 ran as 1) */
    /* options that would change nothing are refused: sweep records no
     * load-cell channel, and an option's Nkm intercepts override a swept
     * one (both were taken in silence) */
    static const char *const refused[4][2] = {
        {"--dt-ms 0.5 --grid 'stiffness_scale=0.6'",
         "sweep: the metrics are defined on a 1 ms grid"},
        {"--grid 'stiffness_scale=0x1'", "'0x1' is not a finite decimal number"},
        {"--grid 'stiffness_scale=0.6' --load-cell-offset-mm 17.78",
         "--load-cell-offset-mm: unknown option"},
        {"--grid 'injury.nkm_shear_intercept_N=500,600' --nkm-intercepts male",
         "--nkm-intercepts sets every run's Nkm intercepts, and the plan sweeps "
         "injury.nkm_shear_intercept_N"}};
    for (int k = 0; k < 4; k++) {
        int rc = hn_test_run(out, sizeof out, "%s sweep models/female35.yaml --case 3 %s --out %s",
                             HN_CLI, refused[k][0], path);
        if (rc != 2 || !strstr(out, refused[k][1]))
            fail_msg("%s: exit %d: %s", refused[k][0], rc, out);
        assert_false(hn_test_exists(path));
    }
    /* runs shorter than the corridors' window: scored over the run, and the
     * table says so (it did not; sensitivity did) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --loadcase "
                                 "models/loadcases/stemper2004_passive.yaml --corridors "
                                 "models/stemper2004/corridors.csv --grid stiffness_scale=0.65 "
                                 "--duration-ms 80 --quiet --out %s",
                                 HN_CLI, path),
                     0);
    char *short_run = hn_test_slurp(path);
    assert_non_null(strstr(short_run, "# scores: over the run alone (0-80 ms), shorter than the "
                                      "corridors' window (0-126 ms)"));
    /* the load case and the input the runs took (two sweeps on different
     * load cases had the same header) */
    assert_non_null(strstr(short_run, "# load case: models/loadcases/stemper2004_passive.yaml\n"
                                      "# input: models/inputs/stemper2004_t1.csv (the load "
                                      "case's)\n"));
    /* and the intercepts of its Nkm (it said "each run's", no number) */
    assert_non_null(strstr(short_run, "# nkm intercepts: 562 N, 47.8 N·m flexion, 25.8 N·m "
                                      "extension (the model file's: Schmitt et al. 2002"));
    free(short_run);
    /* more shards than runs: the empty one says so (it read "runs 0..-1") */
    snprintf(path, sizeof path, "%s/empty_shard.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 10 --grid "
                                 "'stiffness_scale=0.6,0.7' --shard 1/3 --out %s",
                                 HN_CLI, path),
                     0);
    assert_non_null(strstr(out, "no runs of 2 in shard 1/3 (more shards than runs)"));
    snprintf(path, sizeof path, "%s/sweep.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 40 --grid "
                                 "'stiffness_scale=0.6,0.7' --threads 2 --out %s",
                                 HN_CLI, path),
                     0);
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    int rows = 0, comments = 0;
    char line[4096];
    while (fgets(line, sizeof line, fp))
        line[0] == '#' ? comments++ : rows++;
    fclose(fp);
    assert_int_equal(rows, 3); /* the header and two runs */
    assert_true(comments >= 3);
    snprintf(path, sizeof path, "%s/shard2.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 40 --grid "
                                 "'stiffness_scale=0.6,0.7' --shard 2/2 --quiet --out %s",
                                 HN_CLI, path),
                     0);
    fp = fopen(path, "r");
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    fclose(fp);
    assert_true(!strncmp(line, "1,0.7,", 6)); /* no header: the second sample alone */
}

/* The last data row of a sweep CSV as numbers (at most max); *runs_line
 * gets the "# runs:" header line. Returns the number of values. */
static int last_row(const char *path, double *v, int max, char *runs_line, size_t len)
{
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    char line[8192], last[8192] = "";
    while (fgets(line, sizeof line, fp)) {
        if (!strncmp(line, "# runs:", 7))
            snprintf(runs_line, len, "%.*s", (int)(len - 1), line);
        else if (line[0] != '#')
            snprintf(last, sizeof last, "%s", line);
    }
    fclose(fp);
    int n = 0;
    for (char *p = last, *end; n < max && *p; p = *end ? end + 1 : end) {
        v[n++] = strtod(p, &end);
        if (end == p)
            break;
        end += strcspn(end, ",");
    }
    return n;
}

/* --dynamics simbody reaches the sweep's runs (it used to be accepted and
 * ignored): the CSV says which equations ran, and the results agree with
 * the chain's (the same equations) to the integrator's level. Two
 * integrations of the same equations at rtol 1e-5 take different steps
 * wherever their right-hand sides round differently, so they agree to the
 * tolerance's order, not to rounding: here 1.7e-6 relative (head x) when
 * the solvers' factors divided by their pivots and 2.0e-5 (head z) now that
 * they multiply by the pivots' reciprocals (docs/speed.md, the sixth round);
 * the bound is ten times rtol. A model built differently on the two sides
 * moves them by more: a stiffness scale of 0.601 instead of 0.6 moves head
 * x by 3.5e-4 relative. */
static void test_command_dynamics(void **state)
{
    (void)state;
    char out[8192], chain[512], simbody[512], runs_chain[8192], runs_simbody[8192];
    snprintf(chain, sizeof chain, "%s/dyn_chain.csv", hn_test_dir);
    snprintf(simbody, sizeof simbody, "%s/dyn_simbody.csv", hn_test_dir);
    const char *cmd = "%s sweep models/female35.yaml --case 3 --duration-ms 60 --grid "
                      "'stiffness_scale=0.6' --quiet %s --out %s";
    assert_int_equal(hn_test_run(out, sizeof out, cmd, HN_CLI, "", chain), 0);
    assert_int_equal(hn_test_run(out, sizeof out, cmd, HN_CLI, "--dynamics simbody", simbody), 0);
    double a[64], b[64];
    int na = last_row(chain, a, 64, runs_chain, sizeof runs_chain);
    int nb = last_row(simbody, b, 64, runs_simbody, sizeof runs_simbody);
    assert_int_equal(na, nb);
    assert_true(na > 4);
    assert_null(strstr(runs_chain, "Simbody"));
    assert_non_null(strstr(runs_simbody, "on Simbody's system"));

    for (int k = 0; k < na; k++) {
        if (isnan(a[k]) && isnan(b[k]))
            continue;
        if (!(fabs(a[k] - b[k]) <= 1e-4 * fmax(1.0, fabs(a[k]))))
            fail_msg("result %d: the chain %.9g, Simbody's system %.9g", k, a[k], b[k]);
    }
}

/* A failed sample does not stop the sweep (it used to delete the whole
 * file: "'nan' is not finite; nothing written"): every row is written, the
 * failed one with its reason and nan results, the others as they run alone;
 * the command says how many failed and why, and exits 3 (some runs failed,
 * rows written), not 1 (nothing written). */
static void test_command_keeps_going(void **state)
{
    (void)state;
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/keeps_going.csv", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s sweep models/female35.yaml --case 3 --duration-ms 60 --grid "
                         "'cases[2].stiffness_scale=-1,0.5,0.6' --quiet --out %s",
                         HN_CLI, path);
    print_message("%s", out);
    assert_int_equal(rc, 3);
    assert_non_null(strstr(out, "1 of 3 runs failed"));
    assert_non_null(strstr(out, "sample 0: the sample's cases[2].stiffness_scale = -1 (the "
                                "sweep's, in place of the model file's): models/female35.yaml:"));
    assert_non_null(strstr(out, "cases[2].stiffness_scale: expected a scale in (0, 5]"));
    char *tab = hn_test_slurp(path);
    int rows = 0;
    for (const char *p = tab; *p; p = strchr(p, '\n') + 1) {
        if (*p != '#')
            rows++;
        if (!strchr(p, '\n'))
            break;
    }
    assert_int_equal(rows, 4); /* the header and three runs */
    for (int col = 2; col < 12; col++)
        assert_true(isnan(field(tab, 0, col)));
    assert_non_null(strstr(tab, "\n0,-1,nan,"));
    assert_non_null(strstr(tab, "expected a scale in (0; 5]; got -1\n"));
    /* the others stand: what the same runs give on their own */
    snprintf(path, sizeof path, "%s/alone.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 60 --grid "
                                 "'cases[2].stiffness_scale=0.5,0.6' --quiet --out %s",
                                 HN_CLI, path),
                     0);
    char *alone = hn_test_slurp(path);
    for (long k = 1; k <= 2; k++) {
        for (int col = 2; col < 12; col++)
            assert_true(field(tab, k, col) == field(alone, k - 1, col));
        char want[16];
        snprintf(want, sizeof want, "\n%ld,0.", k);
        const char *row = strstr(tab, want);
        assert_non_null(row);
        row = strchr(row + 1, '\n');
        assert_true(row && row[-1] == ','); /* an empty error */
    }
    free(alone);
    free(tab);
    /* every run failing is still a written file and status 3 */
    snprintf(path, sizeof path, "%s/all_fail.csv", hn_test_dir);
    rc = hn_test_run(out, sizeof out,
                     "%s sweep models/female35.yaml --case 3 --duration-ms 60 --grid "
                     "'cases[2].stiffness_scale=-1,-2,-3,-4' --quiet --out %s",
                     HN_CLI, path);
    assert_int_equal(rc, 3);
    assert_non_null(strstr(out, "4 of 4 runs failed"));
    assert_non_null(strstr(out, "the first:\n  sample 0:"));
    assert_non_null(strstr(out, "\n  sample 2:"));
    assert_null(strstr(out, "sample 3:")); /* the first three reasons only */
    assert_true(hn_test_exists(path));
    /* nothing ran: 1 (a model that does not load), and no file */
    snprintf(path, sizeof path, "%s/nothing.csv", hn_test_dir);
    rc = hn_test_run(out, sizeof out,
                     "%s sweep no/such/model.yaml --case 3 --grid 'stiffness_scale=0.5' --quiet "
                     "--out %s",
                     HN_CLI, path);
    assert_int_equal(rc, 1);
    assert_false(hn_test_exists(path));
}

/* A finished run whose results cannot all be computed (S against corridors
 * without the paper's four channels, NIC of a record too short for its CFC
 * 60 filter) is a row with those results nan and the error column saying
 * which and why (the channel the run did not compute, and the filter's
 * reason); the sweep still succeeds (it used to write nothing). */
static void test_not_computed_results(void **state)
{
    (void)state;
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/short.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --duration-ms 5 --grid "
                                 "'stiffness_scale=0.5' --quiet --out %s",
                                 HN_CLI, path),
                     0);
    char *tab = hn_test_slurp(path);
    assert_true(isfinite(field(tab, 0, 2)));
    assert_true(isnan(field(tab, 0, 8)));
    assert_non_null(
        strstr(tab, "not computed: nic_m2ps2_max; nic_m2ps2_max_t_ms (NIC not computed: "));
    /* why: its filtered input channel was not computed (not "sample 0 is
     * not a finite number", the filter's view of that channel), and the
     * filter's own reason beside it */
    assert_non_null(strstr(tab, "NIC not computed: its t1_ax_t1_cfc60_mps2 channel has no finite "
                                "sample (the run did not compute it)"));
    assert_null(strstr(tab, "not a finite number"));
    assert_non_null(strstr(tab, "fewer than the 26 needed"));
    free(tab);
}

/* A sample whose value makes the model invalid says the value is the
 * sample's: the loader's message names the model file's line, where the
 * file has another value (it read "models/female35.yaml:33: head.mass_kg:
 * 20 ...", and line 33 says 3.47). */
static void test_sample_value_named_as_the_sample_s(void **state)
{
    (void)state;
    char out[8192], samples[512], path[512];
    snprintf(samples, sizeof samples, "%s/bad_mass.csv", hn_test_dir);
    snprintf(path, sizeof path, "%s/bad_mass_out.csv", hn_test_dir);
    hn_test_write(samples, "head.mass_kg\n3.5\n20\n");
    int rc = hn_test_run(out, sizeof out,
                         "%s sweep models/female35.yaml --case 3 --samples %s "
                         "--duration-ms 20 --quiet --out %s",
                         HN_CLI, samples, path);
    assert_int_equal(rc, 3); /* one run failed, its row written */
    char *tab = hn_test_slurp(path);
    assert_non_null(strstr(tab, "the sample's head.mass_kg = 20 (the sweep's; in place of the "
                                "model file's): models/female35.yaml:"));
    free(tab);
}

/* The cell of column `name` in row k (a fresh copy, "" if empty). */
static char *cell(const char *tab, long k, const char *name)
{
    const char *h = strstr(tab, "\nsample,");
    assert_non_null(h);
    int col = 0;
    for (const char *p = h + 1; p < strstr(h, name); p++)
        col += *p == ',';
    char key[32];
    snprintf(key, sizeof key, "\n%ld,", k);
    const char *p = strstr(tab, key);
    assert_non_null(p);
    p++;
    for (int c = 0; c < col; c++)
        p = strchr(p, ',') + 1;
    return strndup(p, strcspn(p, ",\n"));
}

/* A result at the run's end is no peak, and the row says so in its at_end
 * column (simulate and score print "≥ X (still rising)"; the sweep's rows
 * gave the end value as a peak with nothing to tell them apart). Case 1 at
 * s = 1 still rises at 300 ms; at s = 3 every peak lies before the end. */
static void test_results_at_the_end(void **state)
{
    (void)state;
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/at_end.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 1 --duration-ms 300 "
                                 "--grid 'stiffness_scale=1,3' --quiet --out %s",
                                 HN_CLI, path),
                     0);
    char *tab = hn_test_slurp(path);
    assert_non_null(strstr(tab, "# at_end: "));
    assert_non_null(strstr(tab, "_t_ms,at_end,error\n"));
    char *t0 = cell(tab, 0, "head_rel_t1_deg_peak_t_ms"), *e0 = cell(tab, 0, "at_end");
    char *t1 = cell(tab, 1, "head_rel_t1_deg_peak_t_ms"), *e1 = cell(tab, 1, "at_end");
    print_message("  s = 1: peak at %s ms, at_end '%s'; s = 3: %s ms, '%s'\n", t0, e0, t1, e1);
    assert_string_equal(t0, "300");
    assert_non_null(strstr(e0, "head_rel_t1_deg_peak"));
    assert_non_null(strstr(e0, "head_x_mm_peak"));
    assert_true(strtod(t1, NULL) < 298);
    assert_string_equal(e1, "");
    free(t0), free(e0), free(t1), free(e1);
    free(tab);
}

/* The header says the runs' neck control, and a plan that sweeps numbers
 * of the control block under control none says that they never act (three
 * identical rows for K_p 5, 13, 20 of male50, which runs passive unless
 * asked, and nothing said why). */
static void test_control_is_said(void **state)
{
    (void)state;
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/ctl.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/male50.yaml --case 3 --duration-ms 20 --grid "
                                 "'control.posture_kp_Nm_per_rad=5,13' --out %s",
                                 HN_CLI, path),
                     0);
    assert_non_null(strstr(out, "note: the runs' control none (the model file's): the control "
                                "block's numbers swept (control.*) never act"));
    char *t = hn_test_slurp(path);
    assert_non_null(strstr(t, "; control none (the model file's)"));
    assert_non_null(strstr(t, "# note: the runs' control is none"));
    free(t);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/male50.yaml --case 3 --duration-ms 20 --grid "
                                 "'control.posture_kp_Nm_per_rad=5,13' --control posture --out %s",
                                 HN_CLI, path),
                     0);
    assert_null(strstr(out, "never act"));
    t = hn_test_slurp(path);
    assert_non_null(strstr(t, "; control posture (--control)"));
    assert_null(strstr(t, "# note: the runs' control"));
    free(t);
}

/* Run counts are computed with overflow checks and capped at
 * HN_SWEEP_MAX_RUNS (10^8): four axes of 100,000 values made
 * "7766279631452241920 runs" (the product wrapped around) and ran on. A grid
 * beyond the cap is refused when it is added, naming the count and the cap,
 * and leaves the plan as it was; nothing runs. */
static long calls;
static char *count_call(const hn_sweep_run *run, void *user)
{
    (void)run, (void)user;
    __atomic_add_fetch(&calls, 1, __ATOMIC_SEQ_CST);
    return NULL;
}
static void count_progress(long done, long total, double wall_s, void *user)
{
    (void)done, (void)total, (void)wall_s, (void)user;
    __atomic_add_fetch(&calls, 1, __ATOMIC_SEQ_CST);
}

static void test_run_count_cap(void **state)
{
    (void)state;
    hn_sweep *sw;
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    /* 10^10 runs: refused, the count and the cap in the message */
    assert_int_equal(
        hn_sweep_add_grid(sw, "stiffness_scale=0.1:1:100000;damping_factor=0.1:1:100000"),
        HN_ERR_ARG);
    print_message("  %s\n", hn_last_error());
    assert_non_null(strstr(hn_last_error(), "100000 × 100000 = 10000000000 runs"));
    assert_non_null(strstr(hn_last_error(), "more than the 100000000 (10^8)"));
    assert_int_equal(hn_sweep_count(sw), 0);
    assert_int_equal(hn_sweep_param_count(sw), 0);
    /* nothing runs: no run and no progress callback */
    hn_sweep_options o;
    hn_sweep_options_default(&o);
    o.run_model = count_call;
    o.progress = count_progress;
    calls = 0;
    assert_int_not_equal(hn_sweep_execute(sw, model, &o, NULL, NULL, NULL, NULL), HN_OK);
    assert_int_equal(calls, 0);
    /* four axes of 100,000 (10^20, past 64 bits): refused as such */
    assert_int_equal(hn_sweep_add_grid(sw, "a=0:1:100000;b=0:1:100000;c=0:1:100000;"
                                           "d=0:1:100000"),
                     HN_ERR_ARG);
    assert_non_null(strstr(hn_last_error(), "= 1e+20 (more than 2^64) runs"));
    /* axis by axis: the second is refused and the first stays */
    assert_int_equal(hn_sweep_add_grid(sw, "a=0:1:100000"), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "b=0:1:100000"), HN_ERR_ARG);
    assert_int_equal(hn_sweep_count(sw), 100000);
    assert_int_equal(hn_sweep_param_count(sw), 1);
    /* the cap itself is allowed: 10^4 x 10^4 */
    hn_sweep_free(sw);
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    assert_int_equal(hn_sweep_add_grid(sw, "a=0:1:10000;b=0:1:10000"), HN_OK);
    assert_int_equal(hn_sweep_count(sw), HN_SWEEP_MAX_RUNS);
    assert_int_equal(hn_sweep_add_grid(sw, "c=1,2"), HN_ERR_ARG);
    hn_sweep_free(sw);
    /* samples in memory: the same cap, checked before the values are read */
    const char *name = "damping_factor";
    assert_int_equal(hn_sweep_create(&sw), HN_OK);
    double one = 1;
    assert_int_equal(hn_sweep_set_samples(sw, 1, &name, HN_SWEEP_MAX_RUNS + 1, &one), HN_ERR_ARG);
    hn_sweep_free(sw);
    /* the command: refused at once, exit 2, no run started, no file */
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/huge.csv", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s sweep models/female35.yaml --case 3 --grid "
                         "'stiffness_scale=0.1:1:100000;damping_factor=0.1:1:100000' --grid "
                         "'cases[2].stiffness_scale=0.1:1:100000;head.mass_kg=3:4:100000' "
                         "--out %s",
                         HN_CLI, path);
    print_message("%s", out);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "10000000000 runs, more than the 100000000"));
    assert_null(strstr(out, "runs 0.."));
    assert_false(hn_test_exists(path));
}

/* A parameter must be a number of the model file: `model=1` (the model's
 * name, text) ran as if nothing were changed; a path the file lacks, a
 * mapping or text is refused for the whole plan before any run (and the
 * command exits 2 without a file), while a value the model refuses stays
 * that sample's failure. */
static void test_parameter_must_be_a_number(void **state)
{
    (void)state;
    const char *bad[][2] = {{"model=1", "female35.yaml:22: 'model' is not a number but the text"},
                            {"description=1,2", "'description' is not a number but the text"},
                            {"head=1", "'head' is not a number but a mapping"},
                            {"nonsense.path=1", "no key 'nonsense'"},
                            {"case=3;model=1", "'model' is not a number"}};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        hn_sweep *sw;
        assert_int_equal(hn_sweep_create(&sw), HN_OK);
        assert_int_equal(hn_sweep_add_grid(sw, bad[k][0]), HN_OK);
        hn_sweep_options o;
        hn_sweep_options_default(&o);
        o.case_number = 3;
        o.duration_s = DURATION;
        o.progress = count_progress;
        calls = 0;
        hn_sweep_table_options t = {.header = 1};
        char *buf = NULL;
        size_t len = 0;
        FILE *fp = open_memstream(&buf, &len);
        assert_non_null(fp);
        assert_int_equal(hn_sweep_write_table(sw, model, &o, &t, fp, NULL), HN_ERR_ARG);
        fclose(fp);
        print_message("  %s: %s\n", bad[k][0], hn_last_error());
        assert_non_null(strstr(hn_last_error(), bad[k][1]));
        assert_non_null(strstr(hn_last_error(), "a parameter is a number of the model file"));
        assert_int_equal(calls, 0);
        assert_int_equal(len, 0); /* not even the header */
        free(buf);
        o.run_model = count_call; /* a caller that runs the samples is refused alike */
        assert_int_equal(hn_sweep_execute(sw, model, &o, NULL, NULL, NULL, NULL), HN_ERR_ARG);
        assert_int_equal(calls, 0);
        hn_sweep_free(sw);
    }
    char out[8192], path[512];
    snprintf(path, sizeof path, "%s/model1.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s sweep models/female35.yaml --case 3 --grid model=1 --quiet "
                                 "--out %s",
                                 HN_CLI, path),
                     2);
    assert_non_null(strstr(out, "'model' is not a number but the text 'female35'"));
    assert_false(hn_test_exists(path));
}

/* A load case file a sample names that does not load (a path that does not
 * exist) fails the samples that name it, not the sweep: it used to stop it
 * before any run, nothing written. */
static void test_unloadable_loadcase_fails_its_samples(void **state)
{
    (void)state;
    char path[512], out[8192], csv[512];
    snprintf(path, sizeof path, "%s/lc_samples.csv", hn_test_dir);
    snprintf(csv, sizeof csv, "%s/lc.csv", hn_test_dir);
    hn_test_write(path, "case,loadcase,stiffness_scale\n"
                        "3,models/loadcases/jari_synthetic.yaml,0.6\n"
                        "3,no/such/loadcase.yaml,0.6\n"
                        "3,models/loadcases/jari_synthetic.yaml,0.7\n"
                        "3,no/such/loadcase.yaml,0.7\n");
    int rc = hn_test_run(out, sizeof out,
                         "%s sweep models/female35.yaml --samples %s --duration-ms 60 --quiet "
                         "--out %s",
                         HN_CLI, path, csv);
    print_message("%s", out);
    assert_int_equal(rc, 3);
    assert_non_null(strstr(out, "2 of 4 runs failed"));
    assert_non_null(strstr(out, "sample 1: no/such/loadcase.yaml: cannot open"));
    assert_non_null(strstr(out, "sample 3: no/such/loadcase.yaml: cannot open"));
    char *tab = hn_test_slurp(csv);
    assert_true(isfinite(field(tab, 0, 4)) && isfinite(field(tab, 2, 4)));
    assert_true(isnan(field(tab, 1, 4)) && isnan(field(tab, 3, 4)));
    assert_non_null(strstr(tab, "\n1,3,no/such/loadcase.yaml,0.6,nan,"));
    free(tab);
}

static int setup(void **state)
{
    if (hn_test_dir_setup(state) != 0)
        return -1;
    return hn_model_load("models/female35.yaml", &model) == HN_OK ? 0 : -1;
}

static int teardown(void **state)
{
    hn_model_free(model);
    return hn_test_dir_teardown(state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid_plan),
        cmocka_unit_test(test_sample_file),
        cmocka_unit_test(test_rows_are_single_runs),
        cmocka_unit_test(test_threads_and_shards_give_the_same_bytes),
        cmocka_unit_test(test_reused_simulations_are_fresh_ones),
        cmocka_unit_test(test_failed_run_is_a_row),
        cmocka_unit_test(test_run_model_is_given_the_derived_model),
        cmocka_unit_test(test_command),
        cmocka_unit_test(test_command_dynamics),
        cmocka_unit_test(test_command_keeps_going),
        cmocka_unit_test(test_not_computed_results),
        cmocka_unit_test(test_sample_value_named_as_the_sample_s),
        cmocka_unit_test(test_results_at_the_end),
        cmocka_unit_test(test_control_is_said),
        cmocka_unit_test(test_run_count_cap),
        cmocka_unit_test(test_parameter_must_be_a_number),
        cmocka_unit_test(test_unloadable_loadcase_fails_its_samples),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
