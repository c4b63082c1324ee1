/*
 * test_population.c - the virtual population behind the SYNTHETIC
 * corridors (docs/model.md §12): the splitmix64 stream against its published first
 * output, reproducibility and seed dependence, mean/SD against hand
 * values, the sampling ranges, a small population's mean and SD against
 * the subjects' own runs, thread-count independence, and the
 * synth-corridors command's rules (N >= 50 unless --allow-few-subjects, an
 * unwritable --out fails early and leaves no file).
 */
#include "testutil.h"

#include "io/csv.h"
#include "headneck.h"
#include "studies/population.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];
static hn_model *model;

static void test_splitmix64(void **state)
{
    (void)state;
    hn_rng r;
    /* Vigna's splitmix64.c with x = 0: first output 0xe220a8397b1dcdaf. */
    hn_rng_seed(&r, 0);
    assert_true(hn_rng_next(&r) == UINT64_C(0xe220a8397b1dcdaf));
    /* Reproducible for a seed, different across seeds. */
    hn_rng a, b, c;
    hn_rng_seed(&a, 1);
    hn_rng_seed(&b, 1);
    hn_rng_seed(&c, 2);
    int same = 0;
    for (int i = 0; i < 1000; i++) {
        uint64_t x = hn_rng_next(&a), y = hn_rng_next(&b), z = hn_rng_next(&c);
        assert_true(x == y);
        same += x == z;
    }
    assert_int_equal(same, 0);
    /* Uniform in [0, 1): range and mean 1/2 (SD of the mean 1/sqrt(12·N)). */
    hn_rng_seed(&r, 12345);
    double sum = 0.0;
    int count[5] = {0};
    const int n = 100000;
    for (int i = 0; i < n; i++) {
        double u = hn_rng_uniform(&r);
        assert_true(u >= 0.0 && u < 1.0);
        sum += u;
        int k = hn_rng_index(&r, 5);
        assert_true(k >= 0 && k < 5);
        count[k]++;
    }
    assert_near(sum / n, 0.5, 5.0 / sqrt(12.0 * n));
    for (int k = 0; k < 5; k++) /* binomial SD sqrt(n·0.2·0.8) ≈ 126 */
        assert_near(count[k], n / 5.0, 700);
    double v = hn_rng_range(&r, 0.55, 0.75);
    assert_true(v >= 0.55 && v < 0.75);
}

static void test_mean_sd(void **state)
{
    (void)state;
    /* 2 4 4 4 5 5 7 9: mean 5, Σ(x - 5)² = 32, sample SD sqrt(32/7). */
    const double x[] = {2, 4, 4, 4, 5, 5, 7, 9};
    double m, sd;
    hn_mean_sd(x, 8, 1, &m, &sd);
    assert_near(m, 5.0, 1e-15);
    assert_near(sd, sqrt(32.0 / 7.0), 1e-15);
    /* every other value of a strided array: 1 3 5 -> mean 3, SD 2 */
    const double y[] = {1, 100, 3, -100, 5, 0};
    hn_mean_sd(y, 3, 2, &m, &sd);
    assert_near(m, 3.0, 1e-15);
    assert_near(sd, 2.0, 1e-15);
    /* one value: SD 0; a large offset does not cancel (two-pass) */
    hn_mean_sd(x, 1, 1, &m, &sd);
    assert_near(sd, 0.0, 0);
    const double z[] = {1e9 + 1, 1e9 + 2, 1e9 + 3};
    hn_mean_sd(z, 3, 1, &m, &sd);
    assert_near(sd, 1.0, 1e-6);
}

static void test_sampling(void **state)
{
    (void)state;
    enum { N = 2000 };
    static hn_subject s[N], t[N], u[N];
    assert_int_equal(hn_population_sample(model, 7, N, s), HN_OK);
    assert_int_equal(hn_population_sample(model, 7, N, t), HN_OK);
    assert_int_equal(hn_population_sample(model, 8, N, u), HN_OK);
    assert_memory_equal(s, t, sizeof s);
    int seen[6] = {0}, differ = 0;
    double smin = 1, smax = 0, dmin = 2, dmax = 0;
    for (int k = 0; k < N; k++) {
        assert_true(s[k].case_number >= 1 && s[k].case_number <= 5);
        seen[s[k].case_number]++;
        smin = fmin(smin, s[k].stiffness_scale);
        smax = fmax(smax, s[k].stiffness_scale);
        dmin = fmin(dmin, s[k].damping_factor);
        dmax = fmax(dmax, s[k].damping_factor);
        differ += s[k].stiffness_scale != u[k].stiffness_scale;
    }
    for (int c = 1; c <= 5; c++)
        assert_true(seen[c] > N / 5 - 150 && seen[c] < N / 5 + 150);
    assert_true(smin >= 0.55 && smin < 0.56 && smax < 0.75 && smax > 0.74);
    assert_true(dmin >= 0.8 && dmin < 0.82 && dmax < 1.2 && dmax > 1.18);
    assert_int_equal(differ, N);
    assert_int_equal(hn_population_sample(model, 1, 0, s), HN_ERR_ARG);
}

/* A 4-subject, 20 ms population: the stored runs equal separate runs of the
 * same subjects, mean lies within [min, max] of the subjects, SD equals a
 * hand computation raised to the floor, and 1 or 3 threads agree. */
static void test_small_population(void **state)
{
    (void)state;
    hn_subject s[4];
    assert_int_equal(hn_population_sample(model, 3, 4, s), HN_OK);
    hn_population_options o;
    hn_population_options_default(&o);
    o.duration_s = 0.020;
    o.threads = 3;
    hn_population *p, *q;
    assert_int_equal(hn_population_run(model, s, 4, &o, &p), HN_OK);
    o.threads = 1;
    assert_int_equal(hn_population_run(model, s, 4, &o, &q), HN_OK);
    assert_int_equal(p->nrow, 21);
    assert_int_equal(p->nchannel, 8 + hn_model_joint_count(model));
    assert_string_equal(p->channel[0], "head_x_mm");
    assert_string_equal(p->channel[8], "c7t1_deg");
    assert_near(p->time_ms[20], 20.0, 1e-9);
    assert_true(p->loadcase_synthetic);
    assert_memory_equal(p->mean, q->mean, p->nchannel * p->nrow * sizeof *p->mean);
    assert_memory_equal(p->sd, q->sd, p->nchannel * p->nrow * sizeof *p->sd);

    /* subject 2 run on its own */
    hn_sim *sim;
    assert_int_equal(hn_sim_create(model, s[2].case_number, &sim), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 0.020), HN_OK);
    assert_int_equal(hn_sim_set_stiffness_scale(sim, s[2].stiffness_scale), HN_OK);
    assert_int_equal(hn_sim_set_damping_factor(sim, s[2].damping_factor), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    for (int c = 0; c < p->nchannel; c++) {
        const double *a = hn_sim_channel(sim, p->channel[c]), *b = hn_population_value(p, 2, c);
        for (size_t i = 0; i < p->nrow; i++)
            assert_near(a[i], b[i], 1e-12);
    }
    hn_sim_free(sim);

    int wide = 0;
    for (int c = 0; c < p->nchannel; c++) {
        double floor_ = 0.5; /* 0.5 mm for _mm channels, 0.5 deg for _deg ones */
        assert_near(p->sd_floor[c], floor_, 0);
        for (size_t i = 0; i < p->nrow; i++) {
            double lo = INFINITY, hi = -INFINITY, sum = 0.0, ss = 0.0;
            for (int k = 0; k < 4; k++) {
                double v = hn_population_value(p, k, c)[i];
                lo = fmin(lo, v);
                hi = fmax(hi, v);
                sum += v;
            }
            for (int k = 0; k < 4; k++) {
                double d = hn_population_value(p, k, c)[i] - sum / 4;
                ss += d * d;
            }
            double m = p->mean[c * p->nrow + i], sd = p->sd[c * p->nrow + i];
            assert_true(m >= lo - 1e-12 && m <= hi + 1e-12);
            assert_true(sd >= floor_);
            assert_near(sd, fmax(sqrt(ss / 3), floor_), 1e-9);
            wide += sqrt(ss / 3) > floor_;
        }
    }
    assert_true(wide > 0); /* the subjects do differ (initial joint angles) */
    hn_population_free(p);
    hn_population_free(q);
}

/* The committed corridors: SYNTHETIC label, N >= 50, and the subjects listed
 * are the ones the sampler draws for the seed in the header. */
static void test_committed_corridors(void **state)
{
    (void)state;
    const char *path = "models/corridors/jari_synthetic_corridors.csv";
    hn_table t;
    assert_int_equal(hn_table_read(path, &t), HN_OK);
    assert_non_null(strstr(
        t.comments, "SYNTHETIC corridors - virtual population of the model, not volunteer data"));
    assert_non_null(strstr(t.comments,
                           "Command: headneck synth-corridors models/female35.yaml --out "
                           "models/corridors/jari_synthetic_corridors.csv --subjects 60 --seed 1"));
    assert_non_null(strstr(t.comments, "N = 60 virtual subjects, seed = 1,"));
    assert_int_equal(t.nrow, 251);
    assert_int_equal(t.ncol, 1 + 2 * 16);
    assert_string_equal(t.names[1], "head_x_mm_mean");
    assert_string_equal(t.names[2], "head_x_mm_sd");
    hn_subject s[60];
    assert_int_equal(hn_population_sample(model, 1, 60, s), HN_OK);
    for (int k = 0; k < 60; k++) {
        char want[96];
        snprintf(want, sizeof want, "%d: %d %.4f %.4f", k + 1, s[k].case_number,
                 s[k].stiffness_scale, s[k].damping_factor);
        if (!strstr(t.comments, want))
            fail_msg("subject '%s' not in the header", want);
    }
    for (int c = 2; c < t.ncol; c += 2)
        for (size_t i = 0; i < t.nrow; i++)
            assert_true(t.col[c][i] >= 0.5);
    hn_table_free(&t);
}

/* The committed corridors are what their own command makes of today's model:
 * regenerated here (60 runs), every value of theirs within 1e-3 (deg, mm)
 * of the regeneration's, the same columns and rows. A change to the model
 * or the scheme moves them by far more and fails this test until the file
 * is regenerated with the command in its header; the integration's own
 * error at the production tolerances is a few 1e-4 (a build with FMA
 * contraction, -march=native, moves them by up to 2.1e-4), which it
 * tolerates: the file is not byte for byte the build's. */
static void test_committed_corridors_are_current(void **state)
{
    (void)state;
    const char *committed = "models/corridors/jari_synthetic_corridors.csv";
    char out[512], cmd[2048], o[4096];
    snprintf(out, sizeof out, "%s/regenerated.csv", dir);
    snprintf(cmd, sizeof cmd,
             "%s synth-corridors models/female35.yaml --out %s --subjects 60 --seed 1 --threads 2 "
             "--quiet",
             HN_CLI, out);
    if (hn_test_run(o, sizeof o, "%s", cmd) != 0)
        fail_msg("%s: %s", cmd, o);
    hn_table a, b;
    assert_int_equal(hn_table_read(committed, &a), HN_OK);
    assert_int_equal(hn_table_read(out, &b), HN_OK);
    assert_int_equal(a.ncol, b.ncol);
    assert_int_equal(a.nrow, b.nrow);
    double worst = 0.0;
    int wc = 0;
    size_t wr = 0;
    for (int c = 0; c < a.ncol; c++) {
        assert_string_equal(a.names[c], b.names[c]);
        for (size_t i = 0; i < a.nrow; i++)
            if (fabs(a.col[c][i] - b.col[c][i]) > worst) {
                worst = fabs(a.col[c][i] - b.col[c][i]);
                wc = c;
                wr = i;
            }
    }
    if (worst > 0.0)
        print_message("  committed corridors against a regeneration: largest difference %.3g "
                      "(%s, line %d)\n",
                      worst, a.names[wc], a.line[wr]);
    else
        print_message("  committed corridors against a regeneration: every value the same\n");
    if (worst > 1e-3)
        fail_msg("%s is stale (regenerate it with the command in its header): %s at line %d is "
                 "%.6f, the model now gives %.6f",
                 committed, a.names[wc], a.line[wr], a.col[wc][wr], b.col[wc][wr]);
    hn_table_free(&a);
    hn_table_free(&b);
}

static void test_cli(void **state)
{
    (void)state;
    char csv[512];
    snprintf(csv, sizeof csv, "%s/few.csv", dir);
    int rc =
        hn_test_run(out, sizeof out,
                    "%s synth-corridors models/female35.yaml --out %s --subjects 3", HN_CLI, csv);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "at least 50 virtual subjects"));
    assert_non_null(strstr(out, "--allow-few-subjects"));
    assert_int_equal(hn_test_exists(csv), 0);
    rc = hn_test_run(
        out, sizeof out,
        "%s synth-corridors models/female35.yaml --out %s --subjects 1 --allow-few-subjects",
        HN_CLI, csv);
    assert_int_equal(rc, 2); /* an SD needs two */
    assert_non_null(strstr(out, "--subjects 1: expected 2 to 100000"));
    rc = hn_test_run(out, sizeof out,
                     "%s synth-corridors models/female35.yaml --out %s --subjects 100001", HN_CLI,
                     csv);
    assert_int_equal(rc, 2); /* the upper bound, named (it said "at least 50") */
    assert_non_null(strstr(out, "--subjects 100001: expected 50 to 100000"));
    assert_null(strstr(out, "--allow-few-subjects accepts fewer"));
    rc = hn_test_run(
        out, sizeof out,
        "%s synth-corridors models/female35.yaml --out %s --subjects 3 --allow-few-subjects "
        "--seed 5 --duration-ms 10 --threads 2",
        HN_CLI, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "subject 3/3 done"));
    hn_table t;
    assert_int_equal(hn_table_read(csv, &t), HN_OK);
    assert_non_null(strstr(t.comments, "SYNTHETIC"));
    assert_non_null(strstr(t.comments, "N = 3 virtual subjects, seed = 5,"));
    assert_non_null(strstr(t.comments, "N < 50: a test population"));
    assert_non_null(strstr(t.comments, "--allow-few-subjects --seed 5"));
    assert_int_equal(t.nrow, 11);
    hn_table_free(&t);
    /* unwritable --out: fails before running, leaves nothing behind */
    char bad[512];
    snprintf(bad, sizeof bad, "%s/no/such/dir/c.csv", dir);
    int before = hn_test_dir_count(dir);
    rc = hn_test_run(out, sizeof out, "%s synth-corridors models/female35.yaml --out %s", HN_CLI,
                     bad);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "cannot write"));
    assert_null(strstr(out, "subject 1/"));
    assert_int_equal(hn_test_exists(bad), 0);
    assert_int_equal(hn_test_dir_count(dir), before);
    /* --out the load case's own input (which the runs read): refused, the
     * input kept (it was replaced by corridors, and every later run on the
     * load case failed); a copy of the bundled load case and its input */
    char lcdir[600], indir[600], lc[700], input[700];
    snprintf(lcdir, sizeof lcdir, "%s/loadcases", dir);
    snprintf(indir, sizeof indir, "%s/inputs", dir);
    assert_int_equal(mkdir(lcdir, 0777), 0);
    assert_int_equal(mkdir(indir, 0777), 0);
    snprintf(lc, sizeof lc, "%s/jari.yaml", lcdir);
    snprintf(input, sizeof input, "%s/jari_synthetic_t1.csv", indir);
    char *text = hn_test_slurp("models/loadcases/jari_synthetic.yaml");
    hn_test_write(lc, text);
    free(text);
    char *in_text = hn_test_slurp("models/inputs/jari_synthetic_t1.csv");
    hn_test_write(input, in_text);
    rc = hn_test_run(out, sizeof out,
                     "%s synth-corridors models/female35.yaml --loadcase %s --out %s --quiet "
                     "--subjects 3 --allow-few-subjects --duration-ms 10",
                     HN_CLI, lc, input);
    print_message("%s", out);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "is the same file as the load case's input"));
    char *kept = hn_test_slurp(input);
    assert_string_equal(kept, in_text);
    free(kept), free(in_text);
    rc = hn_test_run(out, sizeof out, "%s synth-corridors models/female35.yaml --out %s --seed -1",
                     HN_CLI, csv);
    assert_int_equal(rc, 2);
    rc = hn_test_run(out, sizeof out,
                     "%s synth-corridors models/female35.yaml --out %s --threads 0", HN_CLI, csv);
    assert_int_equal(rc, 2);
}

static int setup(void **state)
{
    hn_test_dir_setup(state);
    return hn_model_load("models/female35.yaml", &model) == HN_OK ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    hn_model_free(model);
    hn_test_dir_teardown(state);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_splitmix64),
        cmocka_unit_test(test_mean_sd),
        cmocka_unit_test(test_sampling),
        cmocka_unit_test(test_small_population),
        cmocka_unit_test(test_committed_corridors),
        cmocka_unit_test(test_committed_corridors_are_current),
        cmocka_unit_test(test_cli),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
