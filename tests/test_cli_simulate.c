/*
 * test_cli_simulate.c - `headneck simulate` from the outside: every case of
 * female35 runs and writes the docs/model.md §8 columns; bad inputs and bad options
 * give a non-zero exit, a message naming the file and line or field, and
 * leave no output file behind.
 */
#include "testutil.h"
#include "io/csv.h"
#include "model/injury.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];

static const char *HEADER_START =
    "time_ms,t1_x_mm,t1_z_mm,t1_theta_deg,head_x_mm,head_z_mm,head_theta_deg,head_rel_t1_deg,";

/* The summary's peak is the CSV's largest |head angle rel. T1| (within its
 * 0.01 deg print) and that row's time, or, within HN_PEAK_AT_END_MS of the
 * last row, no peak: "≥ X deg (still rising at T ms)" (female35's passive cases are
 * still extending at 250 ms; female35_active's case 3 peaks at 197 ms). */
static void summary_reads_the_csv(const char *msg, const char *csv)
{
    hn_table tab;
    assert_int_equal(hn_table_read(csv, &tab), HN_OK);
    const double *rel = hn_table_require(&tab, "head_rel_t1_deg");
    const double *t = hn_table_require(&tab, "time_ms");
    assert_non_null(rel);
    assert_non_null(t);
    size_t imax = 0;
    for (size_t i = 1; i < tab.nrow; i++)
        if (fabs(rel[i]) > fabs(rel[imax]))
            imax = i;
    const int at_end = t[imax] >= t[tab.nrow - 1] - HN_PEAK_AT_END_MS - 1e-9;
    const char *key = "peak head angle rel. T1 ", *p = strstr(msg, key);
    if (!p)
        fail_msg("%s: no summary line in: %s", csv, msg);
    p += strlen(key);
    const char *mark = rel[imax] < 0 ? "≤ " : "≥ ";
    if (at_end != (strncmp(p, mark, strlen(mark)) == 0))
        fail_msg("%s: the largest value is %s the last row, but the summary reads: %s", csv,
                 at_end ? "on" : "before", p);
    if (at_end)
        p += strlen(mark);
    char *rest;
    double v = strtod(p, &rest);
    if (fabs(v - rel[imax]) > 0.006)
        fail_msg("%s: the summary's %.4f deg against the CSV's %.4f", csv, v, rel[imax]);
    char want[64];
    if (at_end)
        snprintf(want, sizeof want, " deg (still %s at %.0f ms)",
                 rel[imax] < 0 ? "falling" : "rising", t[imax]);
    else
        snprintf(want, sizeof want, " deg at %.0f ms", t[imax]);
    if (strncmp(rest, want, strlen(want)))
        fail_msg("%s: expected \"%s\" after the value, the summary reads: %s", csv, want, rest);
    hn_table_free(&tab);
}

/* `simulate MODEL --case c` into dir/STEMc.csv (its path into csv), its
 * messages in out, and the summary read against the CSV. */
static void simulate_case(const char *model, const char *stem, int c, char *csv, size_t len)
{
    snprintf(csv, len, "%s/%s%d.csv", dir, stem, c);
    int rc =
        hn_test_run(out, sizeof out, "%s simulate %s --case %d --out %s", HN_CLI, model, c, csv);
    if (rc != 0)
        fail_msg("%s case %d: exit %d: %s", model, c, rc, out);
    assert_non_null(strstr(out, "peak head angle rel. T1")); /* the summary line */
    summary_reads_the_csv(out, csv);
}

/* A run that barely moves: its largest angle, a tiny negative value at the
 * end, reads "≤ 0.00 deg (still falling at 1 ms)", not "-0.00". */
static void test_summary_of_a_run_that_barely_moves(void **state)
{
    (void)state;
    char csv[512];
    snprintf(csv, sizeof csv, "%s/barely.csv", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --duration-ms 1 --out %s",
                         HN_CLI, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    summary_reads_the_csv(out, csv);
    if (strstr(out, "-0.00"))
        fail_msg("the summary prints a negative zero: %s", out);
    assert_non_null(strstr(out, "T1 ≤ 0.00 deg (still falling at 1 ms)"));
}

/* synth-input makes the bundled input byte for byte (docs/examples.md), and
 * refuses before writing what would end at another time than asked or
 * what the simulator would not read: a duration not a whole number of
 * intervals, an interval finer than 1e-9 ms steps can hold, a file beyond
 * the reader's 32 MiB. A fine interval gets the digits it needs. */
static void test_synth_input(void **state)
{
    (void)state;
    char csv[512];
    snprintf(csv, sizeof csv, "%s/synth.csv", dir);
    int rc =
        hn_test_run(out, sizeof out, "%s synth-input models/female35.yaml --out %s", HN_CLI, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    char *made = hn_test_slurp(csv),
         *bundled = hn_test_slurp("models/inputs/jari_synthetic_t1.csv");
    assert_string_equal(made, bundled);
    free(made), free(bundled);
    static const struct {
        const char *args, *why;
        int rc; /* 2: options that contradict each other (it was 1) */
    } refused[] = {
        {"--duration-ms 100.05",
         "100.05 ms (--duration-ms) is not a whole number of 0.1 ms intervals (--dt-ms", 2},
        {"--dt-ms 7", "300 ms (--duration-ms) is not a whole number of 7 ms intervals", 2},
        {"--dt-ms 1e-9", "more than an input may have", 2},
        {"--dt-ms 0.0002", "take more than the 32 MiB an input file may hold", 1},
    };
    char bad[512];
    snprintf(bad, sizeof bad, "%s/synth_bad.csv", dir);
    for (size_t k = 0; k < sizeof refused / sizeof *refused; k++) {
        rc = hn_test_run(out, sizeof out, "%s synth-input models/female35.yaml %s --out %s", HN_CLI,
                         refused[k].args, bad);
        if (rc != refused[k].rc || !strstr(out, refused[k].why) || hn_test_exists(bad))
            fail_msg("%s: exit %d, %s", refused[k].args, rc, out);
    }
    rc = hn_test_run(out, sizeof out,
                     "%s synth-input models/female35.yaml --dt-ms 0.00015 --duration-ms 0.003 "
                     "--out %s",
                     HN_CLI, csv);
    assert_int_equal(rc, 0);
    hn_table tab;
    assert_int_equal(hn_table_read(csv, &tab), HN_OK);
    assert_int_equal(tab.nrow, 21);
    assert_true(fabs(tab.col[0][20] - 0.003) < 1e-12 && fabs(tab.col[0][1] - 0.00015) < 1e-12);
    hn_table_free(&tab);
}

/* A peak before the run's end reads as a peak (the other case above). */
static void test_summary_peak_before_the_end(void **state)
{
    (void)state;
    char csv[512];
    simulate_case("models/female35_active.yaml", "active", 3, csv, sizeof csv);
    assert_null(strstr(out, "still rising"));
}

static void test_every_case_runs_and_writes_the_csv(void **state)
{
    (void)state;
    for (int c = 1; c <= 5; c++) {
        char csv[512];
        simulate_case("models/female35.yaml", "case", c, csv, sizeof csv);
        FILE *fp = fopen(csv, "r");
        assert_non_null(fp);
        char line[8192], prov[2048] = "";
        /* provenance comment lines, then the header */
        while (fgets(line, sizeof line, fp) && line[0] == '#')
            strncat(prov, line, sizeof prov - strlen(prov) - 1);
        assert_int_equal(strncmp(line, HEADER_START, strlen(HEADER_START)), 0);
        char want[64];
        snprintf(want, sizeof want, "# case: %d\n", c);
        assert_non_null(strstr(prov, want));
        assert_non_null(strstr(prov, "# model: female35\n"));
        assert_non_null(strstr(prov, "# input: "));
        assert_non_null(strstr(prov, "jari_synthetic_t1.csv\n# synthetic: yes\n"));
        for (const char *col = "c0c1_deg"; col; col = NULL)
            assert_non_null(strstr(line, col));
        assert_non_null(strstr(line, "c7t1_deg"));
        assert_non_null(strstr(line, "upper_neck_fx_N"));
        int rows = 0;
        while (fgets(line, sizeof line, fp))
            rows++;
        fclose(fp);
        assert_int_equal(rows, 251); /* 0..250 ms every 1 ms */
    }
}

typedef struct bad_input {
    const char *name;
    const char *text;
    const char *expect; /* in the message */
} bad_input;

#define HDR "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n"

static const bad_input BAD[] = {
    {"missing_column.csv", "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2\n0,0,0,0\n300,0,0,0\n",
     "missing column 't1_alpha_radps2'"},
    {"nan.csv", HDR "0,0,0,0,0\n1,nan,0,0,0\n300,0,0,0,0\n", ":3: column 'sled_ax_mps2'"},
    {"time_back.csv", HDR "0,0,0,0,0\n2,0,0,0,0\n1,0,0,0,0\n300,0,0,0,0\n", "does not increase"},
    {"too_short.csv", HDR "0,0,0,0,0\n100,0,0,0,0\n", "shorter than the requested duration"},
    {"late_start.csv", HDR "5,0,0,0,0\n300,0,0,0,0\n", "expected 0"},
    {"one_row.csv", HDR "0,0,0,0,0\n", "at least two"},
    {"ragged.csv", HDR "0,0,0,0,0\n1,0,0\n300,0,0,0,0\n", ":3: 3 fields, expected 5"},
    {"text.csv", HDR "0,0,0,0,0\n1,0,fast,0,0\n", "'fast' is not a finite decimal number"},
    {"empty.csv", "", "no header"},
    {"inf.csv", HDR "0,0,0,0,0\n1,0,0,inf,0\n300,0,0,0,0\n", "column 't1_az_mps2'"},
    /* plausibility limits (headneck.h HN_INPUT_MAX_*): file:line:column, sample, limit */
    {"sled_1e300.csv", HDR "0,0,0,0,0\n1,1e300,0,0,0\n300,0,0,0,0\n",
     ":3:2: sample 2 (time_ms 1): column 'sled_ax_mps2' = 1e+300 m/s² is beyond the plausible "
     "±2000 m/s²"},
    {"t1_1e300.csv", "# a comment line\n" HDR "0,0,0,0,0\n1,0,1e300,0,0\n300,0,0,0,0\n",
     ":4:3: sample 2"},
    {"t1_az_g.csv", HDR "0,0,0,0,0\n1,0,0,-2000.5,0\n300,0,0,0,0\n", ":3:4:"},
    {"alpha.csv", HDR "0,0,0,0,0\n1,0,0,0,50001\n300,0,0,0,0\n", "±50000 rad/s²"},
    {"hours.csv", HDR "0,0,0,0,0\n3600001,0,0,0,0\n", "time_ms' = 3.6e+06 ms is beyond"},
};

static void test_bad_inputs_are_clear_errors(void **state)
{
    (void)state;
    char sub[512], csv[600];
    for (size_t i = 0; i < sizeof BAD / sizeof *BAD; i++) {
        snprintf(sub, sizeof sub, "%s/bad%zu", dir, i);
        char in[700];
        int rc = hn_test_run(NULL, 0, "mkdir -p %s", sub);
        assert_int_equal(rc, 0);
        snprintf(in, sizeof in, "%s/%s", sub, BAD[i].name);
        hn_test_write(in, BAD[i].text);
        snprintf(csv, sizeof csv, "%s/out.csv", sub);
        rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --input %s --out %s --quiet",
                         HN_CLI, in, csv);
        if (rc == 0 || !strstr(out, BAD[i].expect) || !strstr(out, BAD[i].name))
            fail_msg("%s: exit %d, message '%s' (expected it to name the file and say '%s')",
                     BAD[i].name, rc, out, BAD[i].expect);
        assert_int_equal(hn_test_dir_count(sub), 1); /* only the input: no output, no .tmp */
    }
}

typedef struct bad_call {
    const char *args;
    int exit_code;
    const char *expect;
} bad_call;

static void test_bad_calls(void **state)
{
    (void)state;
    char csv[512];
    snprintf(csv, sizeof csv, "%s/call.csv", dir);
    const bad_call calls[] = {
        {"simulate models/female35.yaml --case 9 --out %s", 2,
         "--case '9': expected one of models/female35.yaml's cases (1, 2, 3, 4, 5)"},
        {"simulate models/female35.yaml --case 1 --dt-ms 0.7 --out %s", 2,
         "a run of 250 ms (--duration-ms) is not a whole number of output intervals of 0.7 ms"},
        {"simulate models/nope.yaml --case 1 --out %s", 1, "models/nope.yaml"},
        {"simulate models/female35.yaml --case 1 --integrator euler --out %s", 2,
         "expected cvode or rkm"},
        {"simulate models/female35.yaml --case 1 --dynamics fast --out %s", 2,
         "--dynamics 'fast': expected chain or simbody"},
        {"simulate models/female35.yaml --case x --out %s", 2,
         "--case 'x': expected a whole number"},
        {"simulate models/female35.yaml --out %s", 2, "no --case N given"},
        {"simulate models/female35.yaml --case 1 --rtol 0 --out %s", 2,
         "--rtol '0': expected a number from 1e-14 to 0.01"},
        {"simulate models/female35.yaml --case 1 --atol 0 --out %s", 2,
         "--atol '0': expected a number > 0"},
        {"simulate models/female35.yaml --case 1 --duration-ms 1e9 --out %s", 2,
         "--duration-ms '1e9': expected a number"},
        {"simulate models/female35.yaml --case 1 --bogus --out %s", 2, "--bogus: unknown option"},
        {"simulate models/female35.yaml --case 1 --duration-ms 400 --out %s", 1,
         "shorter than the requested"},
        /* RKM runs Simbody's system only: an explicit chain was run there */
        {"simulate models/female35.yaml --case 1 --integrator rkm --dynamics chain --out %s", 2,
         "--integrator rkm --dynamics chain: RKM integrates Simbody's system only"},
        /* a line break in an argument would split the outputs' '#' lines */
        {"simulate models/female35.yaml --case 1 --out '%s\nx.csv'", 2,
         "argument 5 contains a line break"},
        /* the output step's range in the option's unit (it said 1e-08 s) */
        {"simulate models/female35.yaml --case 1 --dt-ms 0.00001 --out %s", 2,
         "an output interval of 1e-05 ms (--dt-ms): expected 0.001 .. 100 ms"},
    };
    for (size_t i = 0; i < sizeof calls / sizeof *calls; i++) {
        char args[1024], cmd[1200];
        snprintf(args, sizeof args, calls[i].args, csv);
        snprintf(cmd, sizeof cmd, "%s %s --quiet", HN_CLI, args);
        int rc = hn_test_run(out, sizeof out, "%s", cmd);
        if (rc != calls[i].exit_code || !strstr(out, calls[i].expect))
            fail_msg("'%s': exit %d (expected %d), message '%s' (expected '%s')", args, rc,
                     calls[i].exit_code, out, calls[i].expect);
        assert_false(hn_test_exists(csv));
    }
    /* an unwritable output path: refused before the run, naming it */
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --duration-ms 5 --quiet "
                         "--out /nonexistent-dir/x.csv",
                         HN_CLI);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "/nonexistent-dir/x.csv"));
}

/* The column `name` of a simulate CSV (provenance lines into prov), up to
 * max rows; returns the row count. */
static int read_column(const char *csv, const char *name, double *v, int max, char *prov,
                       size_t nprov)
{
    FILE *fp = fopen(csv, "r");
    assert_non_null(fp);
    char line[8192];
    size_t used = 0;
    prov[0] = '\0';
    while (fgets(line, sizeof line, fp) && line[0] == '#')
        if (used < nprov)
            used += (size_t)snprintf(prov + used, nprov - used, "%s", line);
    int col = -1, k = 0;
    for (char *f = strtok(line, ",\n"); f; f = strtok(NULL, ",\n"), k++)
        if (!strcmp(f, name))
            col = k;
    assert_true(col >= 0);
    int rows = 0;
    while (rows < max && fgets(line, sizeof line, fp)) {
        k = 0;
        for (char *f = strtok(line, ",\n"); f; f = strtok(NULL, ",\n"), k++)
            if (k == col)
                v[rows] = atof(f);
        rows++;
    }
    fclose(fp);
    return rows;
}

/* --dynamics simbody runs the same case on Simbody's system: the CSV says
 * which equations it integrated, and the head angle agrees with the
 * chain's (the default) to well within the 0.01° the speed work allows. */
static void test_dynamics_option(void **state)
{
    (void)state;
    static double v[2][400];
    char prov[2][4096];
    for (int k = 0; k < 2; k++) {
        char csv[512];
        snprintf(csv, sizeof csv, "%s/dyn%d.csv", dir, k);
        int rc = hn_test_run(out, sizeof out,
                             "%s simulate models/female35.yaml --case 3 --quiet %s --out %s",
                             HN_CLI, k ? "--dynamics simbody" : "", csv);
        if (rc != 0)
            fail_msg("exit %d: %s", rc, out);
        assert_int_equal(read_column(csv, "head_rel_t1_deg", v[k], 400, prov[k], sizeof prov[k]),
                         251);
    }
    assert_non_null(strstr(prov[0], "# dynamics: chain"));
    assert_non_null(strstr(prov[1], "# dynamics: simbody\n"));
    double worst = 0.0;
    for (int i = 0; i < 251; i++)
        worst = fmax(worst, fabs(v[0][i] - v[1][i]));
    print_message("  chain - Simbody: head rel. T1 up to %.2e deg (peak %.2f deg)\n", worst,
                  v[0][250]);
    assert_true(worst > 0.0 && worst < 0.005); /* two integrations, one system */
    assert_true(fabs(v[0][250]) > 50.0);
}

/* A run too short for NIC's CFC 60 filter: the CSV leaves nic_m2ps2 out and
 * says why on a comment line (never a column of NaN); the rest is written. */
static void test_short_run_leaves_nic_out(void **state)
{
    (void)state;
    char csv[512];
    snprintf(csv, sizeof csv, "%s/short.csv", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --duration-ms 20 --quiet "
                         "--out %s",
                         HN_CLI, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    FILE *fp = fopen(csv, "r");
    assert_non_null(fp);
    char line[8192], comments[4096] = "";
    while (fgets(line, sizeof line, fp) && line[0] == '#')
        strncat(comments, line, sizeof comments - strlen(comments) - 1);
    int rows = 0;
    char row[8192];
    while (fgets(row, sizeof row, fp)) {
        rows++;
        assert_null(strstr(row, "nan"));
    }
    fclose(fp);
    assert_non_null(strstr(comments, "# not computed: nic_m2ps2 ("));
    assert_non_null(strstr(comments, "CFC 60"));
    assert_null(strstr(line, "nic_m2ps2"));
    assert_non_null(strstr(line, "nkm"));
    assert_int_equal(rows, 21);
}

/* One run's CSV read back (io/csv.h), its options given. */
static void run_to_table(const char *name, const char *opts, hn_table *t)
{
    char csv[512];
    snprintf(csv, sizeof csv, "%s/%s.csv", dir, name);
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --quiet %s --out %s", HN_CLI,
                         opts, csv);
    if (rc != 0)
        fail_msg("%s: exit %d: %s", opts, rc, out);
    if (hn_table_read(csv, t) != HN_OK)
        fail_msg("%s", hn_last_error());
}

/* --check-simbody (docs/model.md §13.5): the full check of the chain at
 * loading is accepted and passes on female35, and it changes no result:
 * every column of the CSV the same numbers as without it. */
static void test_check_simbody_option(void **state)
{
    (void)state;
    hn_table quick, full;
    run_to_table("quick", "", &quick);
    run_to_table("full", "--check-simbody", &full);
    assert_int_equal(quick.ncol, full.ncol);
    assert_int_equal(quick.nrow, full.nrow);
    for (int c = 0; c < quick.ncol; c++) {
        assert_string_equal(quick.names[c], full.names[c]);
        assert_memory_equal(quick.col[c], full.col[c], quick.nrow * sizeof(double));
    }
    print_message("  %d columns x %zu rows alike with and without --check-simbody\n", quick.ncol,
                  quick.nrow);
    hn_table_free(&quick), hn_table_free(&full);
}

/* --nkm-intercepts and --load-cell-offset-mm (docs/model.md §10.3, §10.5): the
 * CSV names the intercepts it used, its Nkm is that of its filtered loads
 * with them, by hand at every row; the load-cell moment is My + dz·Fx +
 * dx·Fz; without the option there is no load-cell column. */
static void test_injury_options(void **state)
{
    (void)state;
    hn_table base, male, half, lc;
    run_to_table("inj_model", "", &base);
    run_to_table("inj_male", "--nkm-intercepts male", &male);
    run_to_table("inj_half", "--nkm-intercepts 422.5,44.05,23.75", &half);
    run_to_table("inj_lc", "--load-cell-offset-mm 10,17.78", &lc);
    char v[256];
    hn_table_comment_value(&base, "nkm_intercepts_N_Nm", v, sizeof v);
    assert_string_equal(v, "562,47.8,25.8"); /* female35's own */
    hn_table_comment_value(&male, "nkm_intercepts_tag", v, sizeof v);
    assert_string_equal(v, "P");
    hn_table_comment_value(&half, "nkm_intercepts_source", v, sizeof v);
    assert_string_equal(v, "given on the command line");
    const double *fx = hn_table_require(&male, "upper_neck_fx_cfc1000_N"),
                 *fz = hn_table_require(&male, "upper_neck_fz_cfc1000_N"),
                 *my = hn_table_require(&male, "upper_neck_my_cfc600_Nm"),
                 *nm = hn_table_require(&male, "nkm"), *nh = hn_table_require(&half, "nkm"),
                 *nb = hn_table_require(&base, "nkm");
    assert_true(fx && fz && my && nm && nh && nb);
    double most = 0;
    for (size_t i = 0; i < male.nrow; i++) {
        double hand = fabs(fx[i]) / 845.0 + fabs(my[i]) / (my[i] >= 0 ? 88.1 : 47.5);
        assert_near(nm[i], hand, 1e-6 * (1 + hand));
        assert_near(nh[i], 2.0 * nm[i], 1e-6 * (1 + nm[i])); /* halved intercepts */
        most = fmax(most, nb[i] / fmax(nm[i], 1e-12));
    }
    assert_true(most > 1.5); /* female35's intercepts are lower: a larger Nkm */
    assert_int_equal(hn_table_find(&base, "upper_neck_lc_my_cfc600_Nm"), -1);
    const double *lfx = hn_table_require(&lc, "upper_neck_lc_fx_cfc1000_N"),
                 *lmy = hn_table_require(&lc, "upper_neck_lc_my_cfc600_Nm");
    assert_true(lfx && lmy);
    hn_table_comment_value(&lc, "load_cell_offset_mm", v, sizeof v);
    assert_non_null(strstr(v, "10,17.78"));
    for (size_t i = 0; i < lc.nrow; i++) {
        assert_near(lfx[i], fx[i], 1e-6 * (1 + fabs(fx[i])));
        double hand = my[i] + 0.01778 * fx[i] + 0.010 * fz[i];
        assert_near(lmy[i], hand, 1e-6 * (1 + fabs(hand)));
    }
    hn_table_free(&base), hn_table_free(&male), hn_table_free(&half), hn_table_free(&lc);
    /* bad values: usage errors naming what is expected */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate models/female35.yaml "
                                 "--nkm-intercepts 845,88.1 --out %s/x.csv",
                                 HN_CLI, dir),
                     2);
    assert_non_null(strstr(out, "F,Mflex,Mext"));
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate models/female35.yaml "
                                 "--load-cell-offset-mm 0,500 --out %s/x.csv",
                                 HN_CLI, dir),
                     2);
    assert_non_null(strstr(out, "within 200"));
    /* joint-bounds reports joint angles, neither Nkm nor a load cell: both
     * options were taken and changed nothing */
    static const char *const unused[] = {"--nkm-intercepts male", "--load-cell-offset-mm 17.78"};
    for (int k = 0; k < 2; k++) {
        int rc = hn_test_run(out, sizeof out,
                             "%s joint-bounds models/female35.yaml --case 3 %s --out %s/jb.txt",
                             HN_CLI, unused[k], dir);
        if (rc != 2 || !strstr(out, "unknown option"))
            fail_msg("joint-bounds %s: exit %d: %s", unused[k], rc, out);
    }
    /* and its table names the input and how the run integrated (neither
     * --input nor the integrator's options were named) */
    int rc = hn_test_run(out, sizeof out,
                         "%s joint-bounds models/female35.yaml --case 3 --input "
                         "models/inputs/stemper2004_t1.csv --rtol 1e-6 --duration-ms 200 --quiet",
                         HN_CLI);
    if (rc != 0 || !strstr(out, ", input models/inputs/stemper2004_t1.csv (--input); 200 ms, "
                                "control none · cvode rtol 1e-06 atol 1e-06 · dynamics chain\n"))
        fail_msg("joint-bounds: exit %d: %s", rc, out);
}

/* --control posture or posture+reflex on a model without a control block
 * is bad usage in every command that takes it: exit 2 before any run,
 * naming the option and the file, and no output (exit 1 after loading,
 * or at the first run, before). */
static void test_control_needs_the_control_block(void **state)
{
    (void)state;
    static const char *const calls[] = {
        "simulate models/female35.yaml --case 3 --out %s/c.csv",
        "validate models/female35.yaml --out %s/c",
        "cosim models/female35.yaml --case 3 --out %s/c.csv",
        "sweep models/female35.yaml --case 3 --grid stiffness_scale=1 --out %s/c.csv",
        "compare models/female35_active.yaml models/female35.yaml --case 3 --out %s/c.pdf",
        "joint-bounds models/female35.yaml --case 3 --out %s/c.txt",
        "report models/female35.yaml --case 3 --no-sensitivity --out %s/c.pdf",
    };
    const char *modes[] = {"posture", "posture+reflex"};
    for (size_t i = 0; i < sizeof calls / sizeof *calls; i++)
        for (int m = 0; m < 2; m++) {
            char args[1024], want[256];
            snprintf(args, sizeof args, calls[i], dir);
            snprintf(want, sizeof want, "--control %s: models/female35.yaml has no control block",
                     modes[m]);
            int rc =
                hn_test_run(out, sizeof out, "%s %s --control %s --quiet", HN_CLI, args, modes[m]);
            if (rc != 2 || !strstr(out, want))
                fail_msg("'%s --control %s': exit %d (expected 2), expected '%s' in:\n%s", args,
                         modes[m], rc, want, out);
            const char *ends[] = {"c.csv", "c", "c.pdf", "c.txt"};
            for (size_t e = 0; e < 4; e++) {
                char f[600];
                snprintf(f, sizeof f, "%s/%s", dir, ends[e]);
                assert_false(hn_test_exists(f));
            }
        }
    /* the model that has one runs under it */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate models/female35_active.yaml --case 3 --duration-ms "
                                 "5 --control posture --quiet --out %s/c.csv",
                                 HN_CLI, dir),
                     0);
}

/* posture+reflex whose reflex never fires within the run (a threshold
 * above every acceleration of the pulse, a delay past the run's end) runs
 * as posture control alone: the header says "no reflex" and why, and a
 * note says so (the header read "reflex excitation from inf ms", and
 * nothing else did); the bundled model's reflex is stated as before. */
static void test_reflex_that_never_fires_is_said(void **state)
{
    (void)state;
    char *model = hn_test_slurp("models/female35_active.yaml");
    const struct {
        const char *find, *repl, *header, *note;
    } cases[] = {
        {"onset_threshold_mps2: 2.0 ", "onset_threshold_mps2: 100 ",
         "no reflex: T1's acceleration never reached the onset threshold 100 m/s², the dampers at "
         "c(0) throughout)",
         "the reflex never starts: T1's acceleration never reached its onset threshold"},
        {"reflex_delay_ms: 50 ", "reflex_delay_ms: 500 ",
         "after the run's end: no reflex within the run, the dampers at c(0) throughout)",
         "the reflex starts after the run's end"},
        {NULL, NULL, "reflex excitation from 61.2", NULL},
    };
    for (int k = 0; k < 3; k++) {
        char path[600], csv[600];
        snprintf(path, sizeof path, "%s/reflex%d.yaml", dir, k);
        snprintf(csv, sizeof csv, "%s/reflex%d.csv", dir, k);
        if (cases[k].find)
            hn_test_write_edited("models/female35_active.yaml", path, cases[k].find, cases[k].repl);
        else
            hn_test_write(path, model);
        int rc = hn_test_run(out, sizeof out,
                             "%s simulate %s --case 3 --loadcase "
                             "models/loadcases/jari_synthetic.yaml --out %s",
                             HN_CLI, path, csv);
        print_message("%s", out);
        assert_int_equal(rc, 0);
        char *t = hn_test_slurp(csv);
        if (!strstr(t, cases[k].header))
            fail_msg("case %d: no '%s' in the header", k, cases[k].header);
        assert_null(strstr(t, "inf ms"));
        free(t);
        if (cases[k].note)
            assert_non_null(strstr(out, cases[k].note));
        else
            assert_null(strstr(out, "the reflex"));
    }
    free(model);
}

/* A head restraint whose foam deflects past the head contour's radius
 * (the softest foam the loader takes, the restraint at the head) is noted:
 * the pad has no bottoming and the contact there means nothing (the run
 * said only "wrote"); the generic seat's foam is not. */
static void test_restraint_past_the_contour_is_noted(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/soft.yaml", dir);
    hn_test_write_edited("models/seats/generic.yaml", path, "foam_k_N_per_m_n: 1.26e5",
                         "foam_k_N_per_m_n: 1000");
    const char *seats[] = {path, "models/seats/generic.yaml"};
    for (int k = 0; k < 2; k++) {
        int rc = hn_test_run(out, sizeof out,
                             "%s simulate models/female35.yaml --case 3 --loadcase "
                             "models/loadcases/stemper2004_passive.yaml --seat %s --backset-mm 0 "
                             "--out %s/hr%d.csv",
                             HN_CLI, seats[k], dir, k);
        print_message("%s", strstr(out, "note:") ? strstr(out, "note:") : "");
        assert_int_equal(rc, 0);
        if (k == 0)
            assert_non_null(strstr(out, "the head restraint's foam deflected "));
        else
            assert_null(strstr(out, "foam deflected"));
    }
    assert_non_null(strstr(out, "wrote"));
    assert_null(strstr(out, "on the restraint at t = 0")); /* a backset of 0 only touches */
    /* a backset below 0 presses the pad on the head at t = 0: a preload,
     * said as seat-test says it (1197 N and a NIC of -64 at t = 0, silent) */
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --seat "
                         "models/seats/generic.yaml --backset-mm -50 --duration-ms 20 --out "
                         "%s/pressed.csv",
                         HN_CLI, dir);
    assert_int_equal(rc, 0);
    if (!strstr(out, "note: case 3: the head is on the restraint at t = 0 (its force 1197.4 N): "
                     "the values at t = 0 are the placement's preload"))
        fail_msg("%s", out);
}

/* A prescribed T1 that turns over is noted (T1 held at 50 rad/s² for a
 * second turns 1432°: it ran in silence); the bundled inputs are not. */
static void test_impossible_t1_turn_is_noted(void **state)
{
    (void)state;
    char in[600];
    snprintf(in, sizeof in, "%s/turning.csv", dir);
    FILE *fp = fopen(in, "w");
    assert_non_null(fp);
    fprintf(fp, "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n");
    for (int i = 0; i <= 1000; i++)
        fprintf(fp, "%d,0,0,0,50\n", i);
    fclose(fp);
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --input %s --duration-ms 1000 "
                         "--out %s/turning_out.csv",
                         HN_CLI, in, dir);
    /* θ = α t²/2 = 25 rad = 1432.4° at 1 s */
    if (rc != 0 || !strstr(out, "note: case 3: T1 turned 1432 deg from its posture at t = 0 (at "
                                "1000.0 ms), beyond any seated torso's motion"))
        fail_msg("exit %d: %s", rc, out);
    rc = hn_test_run(out, sizeof out,
                     "%s simulate models/female35.yaml --case 3 --out %s/plain.csv", HN_CLI, dir);
    assert_int_equal(rc, 0);
    assert_null(strstr(out, "T1 turned"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_case_runs_and_writes_the_csv),
        cmocka_unit_test(test_summary_peak_before_the_end),
        cmocka_unit_test(test_summary_of_a_run_that_barely_moves),
        cmocka_unit_test(test_synth_input),
        cmocka_unit_test(test_bad_inputs_are_clear_errors),
        cmocka_unit_test(test_bad_calls),
        cmocka_unit_test(test_control_needs_the_control_block),
        cmocka_unit_test(test_reflex_that_never_fires_is_said),
        cmocka_unit_test(test_restraint_past_the_contour_is_noted),
        cmocka_unit_test(test_impossible_t1_turn_is_noted),
        cmocka_unit_test(test_short_run_leaves_nic_out),
        cmocka_unit_test(test_dynamics_option),
        cmocka_unit_test(test_injury_options),
        cmocka_unit_test(test_check_simbody_option),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
