/* test_seat_cli.c - `headneck seat-test` (docs/model.md §19): bad options
 * named, a failed run leaving the folder as it was, the files written as
 * one output set, criteria.json with every criterion per model and the
 * limits' BioRID II note, and each model of --compare on its own body.
 * Built only with MuJoCo. */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

#define SEAT " --seat models/seats/generic.yaml"
#define SHORT " --settle-ms 1500 --duration-ms 200"

static char out[16384];

static int exists(const char *dir, const char *name)
{
    char p[512];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return stat(p, &st) == 0;
}

static void test_bad_options_are_named(void **state)
{
    (void)state;
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml --pulse "
                                        "medium --out %s/x",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--seat"));
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse medium --backset-mm 400 --out %s/x",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--backset-mm '400'"));
    /* too short for NIC's filter: refused at once, not after the settling */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse medium --duration-ms 24 --out %s/x",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--duration-ms '24': expected a number from 25"));
    /* a duration that is no whole number of steps: refused (it rounded the
     * record's end: 100 ms at 0.07 ms ended at 100.03) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse medium --duration-ms 100 --dt-ms 0.07 --out %s/x",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--duration-ms 100 is not a whole number of --dt-ms 0.07 steps"));
    /* a stiffness scale that takes the recliner outside what a seat file may
     * give: refused (1e-9 ran, its seatback at 186° at t = 0) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT
                                        " --pulse medium --grid seatback_stiffness_scale=1e-9,1"
                                        " --out %s/x.csv",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "seatback_stiffness_scale = 1e-09 makes the recliner 1.5e-07 "
                                "N·m/deg: expected within the 1 .. 100000"));
    /* an option and the grid of the same number: the grid won, in silence */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT
                                        " --pulse medium --backset-mm 10 --grid backset_mm=20,40"
                                        " --out %s/x.csv",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--grid backset_mm and --backset-mm: give one"));
    /* seat-study ran a control no model has as none, in silence: refused too */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT
                                        " --pulse medium --control posture --grid backset_mm=20,40 "
                                        "--out %s/x.csv",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--control posture: no model has a control block"));
    assert_false(exists(hn_test_dir, "x.csv"));
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse nosuchpulse --out %s/x",
                                 hn_test_dir),
                     1);
    assert_non_null(strstr(out, "'nosuchpulse': not a pulse name (low, medium, high, "
                                "volunteer2021)"));
    assert_false(exists(hn_test_dir, "x"));
    /* a control word no neck has: bad usage before any run (it was exit 1
     * after loading, and for seat-study exit 3 with every row failed); a
     * restraint placed by a grid axis with --no-restraint likewise */
    static const char *const usage[][2] = {
        {"seat-test models/female35_active.yaml" SEAT " --pulse medium --control bogus --out",
         "--control 'bogus': expected none, posture or posture+reflex"},
        {"seat-study models/female35_active.yaml" SEAT " --pulse medium --control bogus "
         "--grid backset_mm=20,40 --out",
         "--control 'bogus': expected none, posture or posture+reflex"},
        {"seat-study models/female35.yaml" SEAT " --pulse medium --no-restraint "
         "--grid hr_height_mm=-20,0 --out",
         "--grid hr_height_mm with --no-restraint: there is no restraint to place"},
        /* its report drew six of eight models, unsaid */
        {"seat-test models/female35.yaml" SEAT " --pulse medium --compare models/female35.yaml "
         "--compare models/female35.yaml --compare models/female35.yaml --compare "
         "models/female35.yaml --compare models/female35.yaml --compare models/female35.yaml "
         "--out",
         "7 models: the report draws at most 6; give fewer, or no report"}};
    for (int k = 0; k < 4; k++) {
        int rc = hn_test_run(out, sizeof out, HN_CLI " %s %s/u.csv", usage[k][0], hn_test_dir);
        if (rc != 2 || !strstr(out, usage[k][1]) || exists(hn_test_dir, "u.csv"))
            fail_msg("%s: exit %d: %s", usage[k][0], rc, out);
    }
}

/* A model without a seated_body and no --body: refused, nothing written. */
static void test_model_without_body_refused(void **state)
{
    (void)state;
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35_passive_calibrated.yaml" SEAT
                                        " --pulse medium --out %s/nobody",
                                 hn_test_dir),
                     1);
    assert_non_null(strstr(out, "seated_body"));
    assert_false(exists(hn_test_dir, "nobody/criteria.json"));
    /* --control with no model that has a control block: a usage error before
     * any run (it was refused after every run), no folder made */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse medium" SHORT " --control posture --out %s/noctl",
                                 hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--control posture: no model has a control block"));
    assert_null(strstr(out, "%")); /* no progress: nothing ran */
    assert_false(exists(hn_test_dir, "noctl"));
}

/* A head restraint whose foam deflects past the head contour's radius (the
 * softest foam the loader takes, the restraint at the head) is noted: no
 * bottoming is modelled, and the contact there means nothing (nothing said
 * it); the generic seat's foam is not. */
static void test_restraint_past_the_contour_is_noted(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/soft.yaml", hn_test_dir);
    hn_test_write_edited("models/seats/generic.yaml", path, "foam_k_N_per_m_n: 1.26e5",
                         "foam_k_N_per_m_n: 1000");
    const char *seats[] = {path, "models/seats/generic.yaml"};
    for (int k = 0; k < 2; k++) {
        int rc = hn_test_run(out, sizeof out,
                             HN_CLI " seat-test models/female35_active.yaml --seat %s --pulse "
                                    "medium" SHORT " --backset-mm 0 --no-report --out %s/soft%d",
                             seats[k], hn_test_dir, k);
        assert_int_equal(rc, 0);
        const char *note = strstr(out, "head-restraint foam deflected ");
        print_message("  %s: %.160s\n", seats[k], note ? note : "no note");
        if (k == 0)
            assert_non_null(strstr(out, "more than the head contour's 90 mm radius"));
        else
            assert_null(note);
    }
}

/* seat-test and seat-study check every file they read: a pulse CSV in the
 * output folder (seat-test wrote NAME.csv over it, exit 0), the model and
 * a named pulse's file as seat-study's --out (it wrote its CSV over
 * them). Each refused before any run, the file as it was. */
static void test_inputs_never_replaced(void **state)
{
    (void)state;
    char d[512], pulse[600], m[600], *before, *after;
    snprintf(d, sizeof d, "%s/stp", hn_test_dir);
    snprintf(pulse, sizeof pulse, "%s/female35_active.csv", d);
    assert_int_equal(hn_test_run(out, sizeof out, "mkdir -p %s", d), 0);
    hn_test_write(pulse, "time_ms,sled_ax_mps2\n0,0\n50,100\n300,0\n");
    before = hn_test_slurp(pulse);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35_active.yaml" SEAT " --pulse %s" SHORT
                                " --no-report --out %s",
                         pulse, d);
    if (rc != 2 || !strstr(out, "which the run writes as one output set") || strstr(out, "%"))
        fail_msg("seat-test over its pulse: exit %d: %s", rc, out);
    after = hn_test_slurp(pulse);
    assert_string_equal(after, before);
    free(after), free(before);
    snprintf(m, sizeof m, "%s/mcopy", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out, "cp -r models %s", m), 0);
    const char *targets[] = {"female35_active.yaml", "pulses/euroncap_medium.yaml"};
    for (int k = 0; k < 2; k++) {
        char target[700];
        snprintf(target, sizeof target, "%s/%s", m, targets[k]);
        before = hn_test_slurp(target);
        rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-study %s/female35_active.yaml --seat %s/seats/generic.yaml "
                                "--pulse medium --grid backset_mm=20" SHORT " --out %s",
                         m, m, target);
        if (rc != 2 || !strstr(out, "an output never replaces an input"))
            fail_msg("seat-study over %s: exit %d: %s", targets[k], rc, out);
        after = hn_test_slurp(target);
        assert_string_equal(after, before);
        free(after), free(before);
    }
}

/* --compare: both models, each on its own body, as one set, the same on one
 * thread as on two; the criteria with their limits and the note that they
 * were set for BioRID II. */
static void test_compare_writes_one_set(void **state)
{
    (void)state;
    char dir[400];
    snprintf(dir, sizeof dir, "%s/st", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35.yaml" SEAT " --pulse medium"
                                " --backset-mm 60" SHORT
                                " --compare models/male50.yaml --control posture+reflex "
                                "--threads 2 --no-report --out %s",
                         dir);
    if (rc)
        print_message("%s\n", out);
    assert_int_equal(rc, 0);
    /* 1.5 s of settling leaves female35's body moving: noted on stdout and in
     * criteria.json (it passed in silence, the report's page saying "at
     * rest") */
    assert_non_null(strstr(out, "note: female35's body is not at rest at t = 0: "));
    /* what the pulse does, on the first line (a measured pulse's was said
     * nowhere) */
    assert_non_null(strstr(out, "pulse medium (Δv 16.00 km/h, peak 10.00 g, 90.6 ms); "));
    char cj[500];
    snprintf(cj, sizeof cj, "%s/criteria.json", dir);
    char *crit = hn_test_slurp(cj);
    assert_non_null(strstr(crit, "\"settled\": {\"at_rest\": false, \"not_at_rest\": \""));
    /* the placement's numbers and whose they are, here and in each time
     * history's header (it said "height the seat file's"; the CSV nothing) */
    const char *placed = "backset 60 mm (--backset-mm), height 30 mm (the seat file's)";
    assert_non_null(strstr(crit, placed));
    free(crit);
    snprintf(cj, sizeof cj, "%s/male50.csv", dir);
    crit = hn_test_slurp(cj);
    char *row = strstr(crit, "\ntime_ms,");
    assert_non_null(row);
    *row = '\0';
    assert_non_null(strstr(crit, placed)); /* a '#' line, before the column names */
    free(crit);
    /* the two models side by side on two threads, or one after the other:
     * the same files, byte for byte */
    char one[400];
    snprintf(one, sizeof one, "%s/st_one_thread", hn_test_dir);
    char *stdout2 = malloc(sizeof out);
    assert_non_null(stdout2);
    assert_int_equal(hn_test_run(stdout2, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT " --pulse medium"
                                        " --backset-mm 60" SHORT
                                        " --compare models/male50.yaml --control posture+reflex "
                                        "--threads 1 --no-report --out %s",
                                 one),
                     0);
    free(stdout2);
    static const char *const files[] = {"criteria.json", "female35.csv", "male50.csv"};
    for (int k = 0; k < 3; k++) {
        char a[512], b[512];
        snprintf(a, sizeof a, "%s/%s", dir, files[k]);
        snprintf(b, sizeof b, "%s/%s", one, files[k]);
        char *ta = hn_test_slurp(a), *tb = hn_test_slurp(b);
        assert_non_null(ta);
        assert_non_null(tb);
        assert_string_equal(ta, tb);
        free(ta);
        free(tb);
    }
    /* --control for the model with a control block; the other runs none and says so */
    assert_non_null(strstr(out, "female35: control none (no control block); settling with the "
                                "neck held rigid"));
    assert_non_null(strstr(out, "male50: control posture+reflex; settling with the neck live"));
    assert_true(exists(dir, "female35.csv") && exists(dir, "male50.csv") &&
                exists(dir, "manifest.json") && exists(dir, "criteria.json"));
    char p[512];
    snprintf(p, sizeof p, "%s/criteria.json", dir);
    char *j = hn_test_slurp(p);
    static const char *const fields[] = {"nic_max_m2ps2",
                                         "nkm_protocol",
                                         "nkm_model",
                                         "upper_neck_shear_fwd_peak_N",
                                         "upper_neck_shear_rwd_peak_N",
                                         "upper_neck_tension_peak_N",
                                         "upper_neck_flexion_moment_peak_Nm",
                                         "upper_neck_extension_moment_peak_Nm",
                                         "t1_ax_peak_g",
                                         "head_extension_rel_t1_deg",
                                         "t_hrc_start_ms",
                                         "t_hrc_end_ms",
                                         "head_restraint_force_peak_N",
                                         "rebound_velocity_mps"};
    const char *second = strstr(j, "\"name\": \"male50\"");
    assert_non_null(strstr(j, "\"name\": \"female35\""));
    assert_non_null(second);
    /* the at-rest check of each: the loads on the body, the neck rigid or live */
    const char *rigid = strstr(j, "\"neck\": \"held rigid"),
               *live = strstr(j, "\"neck\": \"live, control posture\", "
                                 "\"neck_head_rel_t1_change_deg\": ");
    assert_non_null(rigid);
    assert_non_null(live);
    assert_true(rigid < second && live > second);
    assert_non_null(strstr(j, "\"control\": \"none (no control block)\""));
    assert_non_null(strstr(second, "\"control\": \"posture+reflex\""));
    assert_non_null(strstr(j, "\"sum_plus_weight\": ["));
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++) {
        char key[80];
        snprintf(key, sizeof key, "\"%s\": {\"value\": ", fields[k]);
        const char *first = strstr(j, key);
        assert_non_null(first);
        assert_true(first < second);
        assert_non_null(strstr(second, key));
    }
    assert_non_null(strstr(j, "models/hosts/female35_seated.xml"));
    assert_non_null(strstr(second, "models/hosts/male50_seated.xml"));
    assert_non_null(strstr(j, "BioRID II"));
    assert_non_null(strstr(j, "higher_performance_limit"));
    free(j);
    snprintf(p, sizeof p, "%s/manifest.json", dir);
    j = hn_test_slurp(p);
    assert_non_null(strstr(j, "female35.csv"));
    assert_non_null(strstr(j, "criteria.json"));
    free(j);
}

/* A pulse file of 100 g, 100 km/h, under the test folder: its T1 reaches
 * more than the plugin's 2000 m/s², so each run with it fails mid-pulse. */
static void violent_pulse(char *path, size_t len)
{
    snprintf(path, len, "%s/violent.yaml", hn_test_dir);
    hn_test_write(path, "name: violent\nprotocol: a test's\nreconstructed: true\nshape: sin2\n"
                        "delta_v_kmh: 100  # E a test's\npeak_g: 100  # E a test's\n");
}

/* A run that fails (a 100 g pulse, beyond the plugin's T1 accelerations)
 * after the folder holds a set: the folder is as it was. Options that
 * contradict each other (--no-restraint with a backset) are refused before
 * it (exit 2; the run used to fail on them). */
static void test_failed_run_leaves_folder(void **state)
{
    (void)state;
    char dir[400], pulse[400];
    snprintf(dir, sizeof dir, "%s/st", hn_test_dir);
    violent_pulse(pulse, sizeof pulse);
    char p[512];
    snprintf(p, sizeof p, "%s/criteria.json", dir);
    char *before = hn_test_slurp(p);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/male50.yaml" SEAT " --pulse %s" SHORT
                                        " --no-report --out %s",
                                 pulse, dir),
                     1);
    assert_non_null(strstr(out, "T1's motion across the step"));
    /* the seat test's own cause and what to try (a 3x medium pulse failed at
     * 0.1 ms and ran at 0.02; the message spoke of the step's ends alone) */
    assert_non_null(strstr(out, "here T1 moves with the seated body, which a severe pulse or a "
                                "stiff seat or restraint can move faster than the coupling step "
                                "of 0.1 ms resolves: a smaller --dt-ms (e.g. 0.02) may run it"));
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/male50.yaml" SEAT
                                        " --pulse high --no-restraint --backset-mm 20" SHORT
                                        " --no-report --out %s",
                                 dir),
                     2);
    assert_non_null(
        strstr(out, "--backset-mm with --no-restraint: there is no restraint to place"));
    char *after = hn_test_slurp(p);
    assert_string_equal(before, after);
    assert_false(exists(dir, "male50_2.csv"));
    free(before);
    free(after);
}

/* The study's column of head extension (column 20: the criteria start at
 * column 6, two per criterion, extension the eighth) for rows of model. */
static int study_col(const char *csv, const char *model, int col, double *v, int max);

/* The index of column name in a seat-study CSV's header (-1: none). */
static int study_index(const char *csv, const char *name)
{
    const char *h = strstr(csv, "sample,");
    int k = 0;
    size_t n = strlen(name);
    for (const char *c = h; c && *c && *c != '\n'; k++) {
        if (!strncmp(c, name, n) && (c[n] == ',' || c[n] == '\n'))
            return k;
        c = strpbrk(c, ",\n");
        c = c && *c == ',' ? c + 1 : NULL;
    }
    return -1;
}

static int study_ext(const char *csv, const char *model, double *ext, int max)
{
    return study_col(csv, model, study_index(csv, "head_extension_rel_t1_deg"), ext, max);
}

/* Column col (0: sample) of model's rows of a seat-study CSV. */
static int study_col(const char *csv, const char *model, int col, double *v, int max)
{
    assert_true(col >= 0); /* study_index found it */
    int n = 0;
    const char *line = csv;
    while (line && *line && n < max) {
        char name[64];
        if (line[0] != '#' && sscanf(line, "%*d,%63[^,],", name) == 1 && !strcmp(name, model)) {
            const char *c = line;
            for (int k = 0; k < col && c; k++)
                c = strchr(c, ',') ? strchr(c, ',') + 1 : NULL;
            assert_non_null(c);
            v[n++] = strtod(c, NULL);
        }
        line = strchr(line, '\n');
        line = line ? line + 1 : NULL;
    }
    return n;
}

/* seat-study: a row per run, head extension growing with the backset, and
 * two shards concatenated are the whole study byte for byte, however the
 * runs shared their settling. */
static void test_study_rows_and_shards(void **state)
{
    (void)state;
    const char *args = " seat-study models/female35_active.yaml" SEAT " --pulse medium" SHORT
                       " --grid backset_mm=0,60,150";
    char whole[400], a[400], b[400];
    snprintf(whole, sizeof whole, "%s/study.csv", hn_test_dir);
    snprintf(a, sizeof a, "%s/s1.csv", hn_test_dir);
    snprintf(b, sizeof b, "%s/s2.csv", hn_test_dir);
    char pdf[400], png[400];
    snprintf(pdf, sizeof pdf, "%s/study.pdf", hn_test_dir);
    snprintf(png, sizeof png, "%s/study_png", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI "%s --threads 2 --out %s --plot %s --png-dir %s", args,
                                 whole, pdf, png),
                     0);
    assert_int_equal(hn_test_pdf_pages(pdf), 1);
    assert_true(exists(png, "seat_study_backset.png"));
    assert_int_equal(
        hn_test_run(out, sizeof out, HN_CLI "%s --threads 1 --shard 1/2 --out %s", args, a), 0);
    assert_int_equal(
        hn_test_run(out, sizeof out, HN_CLI "%s --threads 1 --shard 2/2 --out %s", args, b), 0);
    /* its two backsets settle once (seat_run.h: hn_seatrun_settle); the rows
     * still equal the whole study's, whose two workers settled for themselves */
    assert_non_null(strstr(out, "2 runs, 1 of them settled"));
    char *w = hn_test_slurp(whole), *sa = hn_test_slurp(a), *sb = hn_test_slurp(b);
    assert_non_null(strstr(w, "sample,model,backset_mm,"));
    double ext[8];
    assert_int_equal(study_ext(w, "female35_active", ext, 8), 3);
    assert_true(ext[0] < ext[1] && ext[1] < ext[2]);
    /* the height not swept: the seat file's 30 mm, as run (it read nan) */
    double height[8];
    assert_int_equal(study_col(w, "female35_active", 3, height, 8), 3);
    assert_true(height[0] == 30.0 && height[1] == 30.0 && height[2] == 30.0);
    /* and the header and the plot say where the restraint was (neither did) */
    assert_non_null(strstr(w, "\n# head restraint placed at backset the grid's, height 30 mm (the "
                              "seat file's)\n"));
    char page[8192];
    assert_int_equal(hn_test_run(page, sizeof page, "pdftotext -raw '%s' -", pdf), 0);
    assert_non_null(strstr(page, "head restraint placed at backset the grid's, height 30 mm"));
    /* the header names the command line: compare the rows */
    const char *rw = strstr(w, "\n0,"), *ra = strstr(sa, "\n0,");
    assert_non_null(rw);
    assert_non_null(ra);
    size_t la = strlen(ra);
    assert_memory_equal(rw, ra, la);
    assert_string_equal(rw + la, sb);
    free(w);
    free(sa);
    free(sb);
    assert_int_equal(
        hn_test_run(out, sizeof out, HN_CLI "%s --grid head.mass_kg=3,4 --out %s", args, whole), 2);
    assert_non_null(strstr(out, "head.mass_kg"));
}

/* A run stopped at 50 ms: the table marks every value taken at the
 * record's end ('*' and its footnote), and only those. */
static void test_table_marks_the_record_end(void **state)
{
    (void)state;
    char dir[400];
    snprintf(dir, sizeof dir, "%s/short50", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35.yaml" SEAT
                                " --pulse medium --settle-ms 1000 --duration-ms 50 --no-report "
                                "--out %s",
                         dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    int marks = 0;
    for (const char *p = strstr(out, "\nnic_max_m2ps2"); p && *p; p = strchr(p + 1, '\n')) {
        char name[64], cell[64];
        double t;
        if (sscanf(p + 1, "%63s %*s @ %lf%63s", name, &t, cell) < 2 || !strchr(name, '_'))
            continue;
        int marked = strchr(p + 1, '*') && strchr(p + 1, '*') < strchr(p + 1, '\n');
        if (marked != (t >= 48.0 - 1e-9))
            fail_msg("%s at %.1f ms of 50: %s", name, t, marked ? "marked" : "not marked");
        marks += marked;
    }
    assert_true(marks >= 2); /* NIC over its 150 ms window, stopped at 50: at the end */
    assert_non_null(strstr(out, "\nnic_max_m2ps2"));
    assert_non_null(strstr(out, "@ 50.0*"));
    assert_non_null(strstr(out, "\n* at the record's end (or the 150 ms window's, or T1's fold, "
                                "where the criteria stop): a largest value, not a peak"));
}

/* The step check (docs/model.md §19.4): the high pulse's NIC_max of male50
 * at 0.1 ms is a late peak that half the step takes 19 % lower (15.6
 * against 12.6 here; 14.5 against 10.5 converged over the default run), so
 * it is named as not converged on stdout and in criteria.json; with
 * --no-step-check there is no second run, and both say so. */
static void test_step_check_names_unconverged(void **state)
{
    (void)state;
    char dir[400], p[512];
    snprintf(dir, sizeof dir, "%s/stepcheck", hn_test_dir);
    static const char ARGS[] = " seat-test models/male50.yaml" SEAT
                               " --pulse high --control posture --settle-ms 1500 --duration-ms "
                               "120 --no-report --threads 1";
    int rc = hn_test_run(out, sizeof out, HN_CLI "%s --out %s", ARGS, dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "\nstep check: the pulse again at --dt-ms 0.05 from the same "
                                "settled body"));
    const char *line = strstr(out, "\n  male50: NOT CONVERGED at --dt-ms 0.1: nic_max_m2ps2 ");
    if (!line)
        fail_msg("no NIC named as not converged: %s", out);
    double a, b;
    assert_int_equal(sscanf(line,
                            "\n  male50: NOT CONVERGED at --dt-ms 0.1: nic_max_m2ps2 %lf -> "
                            "%lf",
                            &a, &b),
                     2);
    assert_true(a > 13.0 && b < 0.9 * a); /* above the HPL at 0.1 ms, 10 % lower at 0.05 */
    snprintf(p, sizeof p, "%s/criteria.json", dir);
    char *j = hn_test_slurp(p);
    assert_non_null(j);
    assert_non_null(
        strstr(j, "\"step_check\": {\"done\": true, \"dt_ms\": 0.1, \"half_dt_ms\": 0.05, "));
    assert_non_null(strstr(j, "\"not_converged\": [\"nic_max_m2ps2\""));
    assert_non_null(strstr(j, "\"half_step\": {\"nic_max_m2ps2\": {\"value\": "));
    free(j);
    rc = hn_test_run(out, sizeof out, HN_CLI "%s --no-step-check --out %s/off", ARGS, dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "\nstep check: none (--no-step-check)"));
    assert_null(strstr(out, "NOT CONVERGED"));
    snprintf(p, sizeof p, "%s/off/criteria.json", dir);
    j = hn_test_slurp(p);
    assert_non_null(j);
    assert_non_null(strstr(j, "\"step_check\": {\"done\": false, \"why_none\": "
                              "\"--no-step-check\"}"));
    free(j);
    /* a step whose half the neck does not take (below 0.01 ms): the run
     * stands, unchecked, and says why (it failed, exit 1, after the run) */
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-test models/female35_active.yaml" SEAT
                            " --pulse medium --settle-ms 1500 --duration-ms 30 --dt-ms 0.015 "
                            "--no-report --threads 1 --out %s/fine",
                     dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "\nstep check: none (half of --dt-ms 0.015 is below the neck's "
                                "smallest step, 0.01 ms"));
}

/* seat-study's failed runs: every row written, the failed ones with their
 * error, and exit 3 with how many failed and why (as sweep). Here a pulse
 * of 100 g, beyond the plugin's T1 accelerations, fails each run. A case the
 * model does not have, and a grid value seat-test's options refuse, are
 * refused before any run (exit 2, no file). */
static void test_study_failed_runs(void **state)
{
    (void)state;
    char csv[400], pulse[400];
    snprintf(csv, sizeof csv, "%s/failed.csv", hn_test_dir);
    violent_pulse(pulse, sizeof pulse);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT " --pulse %s" SHORT
                                        " --grid backset_mm=20,40 --threads 1 --out %s",
                                 pulse, csv),
                     3);
    assert_non_null(strstr(out, "seat-study: 2 of 2 runs failed (their rows in"));
    assert_non_null(strstr(out, "  sample 0: "));
    assert_non_null(strstr(out, "  sample 1: "));
    char *w = hn_test_slurp(csv);
    assert_non_null(strstr(w, "\n0,female35,20,"));
    assert_non_null(strstr(w, "\n1,female35,40,"));
    assert_non_null(strstr(w, "T1's motion across the step"));
    free(w);
    /* the plot says which runs failed and are not drawn (it looked like a
     * sparser grid) */
    char pdf[420];
    snprintf(pdf, sizeof pdf, "%s/failed.pdf", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT " --pulse %s" SHORT
                                        " --grid backset_mm=20,40 --threads 1 --plot %s --out %s",
                                 pulse, pdf, csv),
                     3);
    int npage;
    char **page = hn_test_pdf_page_texts(pdf, &npage);
    assert_int_equal(npage, 1);
    if (!strstr(page[0], "2 of 2 runs FAILED, not drawn (the CSV's error column): female35 at "
                         "20, female35 at 40"))
        fail_msg("%s", page[0]);
    hn_test_free_texts(page, npage);
    snprintf(csv, sizeof csv, "%s/nocase.csv", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT
                                        " --pulse medium" SHORT
                                        " --case 9 --grid backset_mm=20,40 --out %s",
                                 csv),
                     2);
    assert_non_null(strstr(out, "--case '9': expected one of models/female35.yaml's cases"));
    assert_false(hn_test_exists(csv));
    /* a measured pulse that ends before the run: refused, not taken as 0 after its end */
    char cut[400], dir[400];
    snprintf(cut, sizeof cut, "%s/cut_pulse.csv", hn_test_dir);
    snprintf(dir, sizeof dir, "%s/cut_run", hn_test_dir);
    hn_test_write(cut, "time_ms,sled_ax_mps2\n0,0\n30,90\n60,75\n");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT " --pulse %s" SHORT
                                        " --no-report --out %s",
                                 cut, dir),
                     1);
    assert_non_null(strstr(out, "the sled acceleration ends at 60.0 ms, before the run's 200 ms"));
    assert_false(hn_test_exists(dir));
    /* a run MuJoCo finds unstable fails with its reason; MuJoCo's own
     * warning goes to stderr, not into a MUJOCO_LOG.TXT in the user's
     * working folder */
    char cwd[400], log[500];
    snprintf(cwd, sizeof cwd, "%s/elsewhere", hn_test_dir);
    snprintf(log, sizeof log, "%s/MUJOCO_LOG.TXT", cwd);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "mkdir -p %s && cd %s && " HN_CLI " seat-study " HN_SOURCE_DIR
                                 "/models/female35.yaml --seat " HN_SOURCE_DIR
                                 "/models/seats/generic.yaml --pulse medium" SHORT
                                 " --grid seatback_stiffness_scale=666 --dt-ms 1 --settle-dt-ms 1"
                                 " --out s.csv", /* 99,900 N·m/deg, MuJoCo's step of 1 ms */
                                 cwd, cwd),
                     3);
    assert_non_null(strstr(out, "headneck: MuJoCo: Nan, Inf or huge value in QACC"));
    assert_non_null(strstr(out, "MuJoCo became unstable at t = "));
    assert_false(hn_test_exists(log));
    static const char *const refused[] = {"backset_mm=20,400", "hr_height_mm=-250",
                                          "seatback_stiffness_scale=0,1"};
    for (size_t k = 0; k < 3; k++) {
        char bad[400];
        snprintf(bad, sizeof bad, "%s/refused%zu.csv", hn_test_dir, k);
        int rc = hn_test_run(out, sizeof out,
                             HN_CLI " seat-study models/female35.yaml" SEAT " --pulse medium" SHORT
                                    " --grid %s --out %s",
                             refused[k], bad);
        if (rc != 2 || !strstr(out, "--grid: sample ") || access(bad, F_OK) == 0)
            fail_msg("--grid %s: exit %d, %s: %s", refused[k], rc,
                     access(bad, F_OK) == 0 ? "a file written" : "no file", out);
    }
}

/* Without --control each model runs its file's mode, and every output names
 * it (it said "the model file's"); male50's file says none: settled live
 * under postural control, its pulse neck is passive, which the run says. */
static void test_control_is_named(void **state)
{
    (void)state;
    char dir[400], json[500];
    snprintf(dir, sizeof dir, "%s/ctl_named", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/male50.yaml" SEAT " --pulse medium" SHORT
                                        " --no-report --out %s",
                                 dir),
                     0);
    assert_non_null(strstr(out, "male50: control none (the model file's); settling with the neck "
                                "live"));
    assert_non_null(strstr(out, "note: male50 settled under postural control but runs the pulse "
                                "passive"));
    snprintf(json, sizeof json, "%s/criteria.json", dir);
    char *cj = hn_test_slurp(json);
    assert_non_null(strstr(cj, "\"control\": \"none (the model file's)\""));
    free(cj);
    /* the settled neck's state is said as what it is before the pulse, not
     * "at rest" (a short settling is not); a head placed on the restraint
     * (a negative backset) is said to start there */
    assert_non_null(strstr(out, "(control posture), before the pulse: head rel. T1 within"));
    snprintf(dir, sizeof dir, "%s/on_restraint", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse medium --backset-mm -50 --settle-ms 300 "
                                        "--duration-ms 30 --no-report --out %s",
                                 dir),
                     0);
    assert_non_null(strstr(out, "note: female35's head is on the restraint at t = 0"));
}

/* seat-study --plot over the restraint's height and the seatback's
 * stiffness: a page against that axis; a softer recliner turns further. */
static void test_study_plot_other_axes(void **state)
{
    (void)state;
    static const struct {
        const char *grid, *png, *word;
    } G[] = {{"seatback_stiffness_scale=0.5,2", "seat_study_seatback_stiffness.png",
              "seatback (recliner) stiffness scale"},
             {"hr_height_mm=-40,0", "seat_study_hr_height.png", "head restraint height (mm)"}};
    for (int g = 0; g < 2; g++) {
        char csv[400], pdf[400], png[400];
        snprintf(csv, sizeof csv, "%s/axis%d.csv", hn_test_dir, g);
        snprintf(pdf, sizeof pdf, "%s/axis%d.pdf", hn_test_dir, g);
        snprintf(png, sizeof png, "%s/axis%d_png", hn_test_dir, g);
        int rc = hn_test_run(out, sizeof out,
                             HN_CLI " seat-study models/female35.yaml" SEAT " --pulse medium" SHORT
                                    " --backset-mm 60 --grid %s --threads 2 --out %s --plot %s "
                                    "--png-dir %s",
                             G[g].grid, csv, pdf, png);
        if (rc)
            print_message("%s\n", out);
        assert_int_equal(rc, 0);
        assert_true(exists(png, G[g].png));
        int n = 0;
        char **pages = hn_test_pdf_page_texts(pdf, &n);
        assert_int_equal(n, 1);
        assert_non_null(strstr(pages[0], G[g].word));
        hn_test_free_texts(pages, n);
        if (g == 0) { /* seatback_deflection_deg */
            char *w = hn_test_slurp(csv);
            double d[4];
            int col = study_index(w, "seatback_deflection_deg");
            assert_true(col > 3);
            assert_int_equal(study_col(w, "female35", col, d, 4), 2);
            print_message("seatback deflection peak %.2f deg at 0.5 x the recliner's stiffness, "
                          "%.2f deg at 2 x\n",
                          d[0], d[1]);
            assert_true(d[0] > 1.5 * d[1]);
            free(w);
        }
    }
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-study models/female35.yaml" SEAT
                                        " --pulse medium --grid backset_mm=20,60 --grid "
                                        "hr_height_mm=0,20 --out %s/x.csv --plot %s/x.pdf",
                                 hn_test_dir, hn_test_dir),
                     2);
    assert_non_null(strstr(out, "--plot: not yet: it draws the criteria against one axis"));
}

/* The report: its pages in the PDF and as PNGs, the published page with
 * --published, a bad published file named by file:line and the folder as
 * it was. */
static void test_report_pages(void **state)
{
    (void)state;
    char dir[400], pub[400];
    snprintf(dir, sizeof dir, "%s/vol", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35_active.yaml --seat "
                                "models/seats/volunteer2021.yaml --pulse volunteer2021"
                                " --settle-ms 1000 --duration-ms 200" /* at rest in this seat */
                                " --published models/volunteer2021/published_hr10.csv --out %s",
                         dir);
    if (rc)
        print_message("%s\n", out);
    assert_int_equal(rc, 0);
    char pdf[512];
    snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
    assert_int_equal(hn_test_pdf_pages(pdf), 5);
    assert_true(exists(dir, "seat_test_side.png") && exists(dir, "seat_test_histories.png") &&
                exists(dir, "seat_test_criteria.png") && exists(dir, "seat_test_settled.png") &&
                exists(dir, "seat_test_published_1.png"));
    int n = 0;
    char **pages = hn_test_pdf_page_texts(pdf, &n);
    for (int k = 0; k < n; k++) {
        assert_non_null(strstr(pages[k], "estimate"));
        assert_non_null(strstr(pages[k], "BioRID II"));
    }
    /* the settled page: the body's weight as criteria.json gives it, the
     * residual of the loads plus the weight below 1 % of it, the neck live */
    char json[512], w[64];
    snprintf(json, sizeof json, "%s/criteria.json", dir);
    char *cj = hn_test_slurp(json);
    const char *bw = strstr(cj, "\"body_weight_N\": ");
    assert_non_null(bw);
    snprintf(w, sizeof w, "%.2f", strtod(bw + strlen("\"body_weight_N\": "), NULL));
    /* settling 1000 ms, the neck live for its last third: the neck's rest is
     * taken over those 333 ms, and said so (it said "the last 500 ms") */
    assert_non_null(strstr(cj, "\"neck_window_ms\": 333.3"));
    assert_non_null(strstr(out, "deg over the last 333 ms, joint rate"));
    free(cj);
    const char *page = pages[3];
    assert_non_null(strstr(page, "at rest before the pulse"));
    assert_non_null(strstr(page, w));
    const char *cell = strstr(page, "the residual's size, % of W");
    assert_non_null(cell);
    double share = strtod(cell + strlen("the residual's size, % of W"), NULL);
    assert_true(share > 0.0 && share < 1.0);
    assert_non_null(strstr(page, "live, control posture"));
    assert_non_null(strstr(page, "(live 333 ms)"));
    assert_non_null(strstr(pages[4], "3.9"));
    /* the table pages carry the run's line, its placement with it (they had
     * no footer: the page compared with HR10 never said the backset) */
    for (int k = 3; k <= 4; k++)
        if (!strstr(pages[k], "head restraint of the seat file (docs/model.md §18) on the "
                              "seatback, backset "))
            fail_msg("page %d: %s", k + 1, pages[k]);
    /* the model's head never reached the restraint, beside groups that all
     * touched it: said on the page (it was not) */
    if (!strstr(pages[4], "female35_active's head never touched the head restraint in its run "
                          "(no T-HRC): its NIC is over [0, 150 ms]"))
        fail_msg("%s", pages[4]);
    /* the side view says its restraint is placed by neither the backset nor
     * the height, and that the run, not the drawing, says contact */
    char side[4096];
    snprintf(side, sizeof side, "%s", pages[0]);
    for (char *q = side; *q; q++)
        if (*q == '\n')
            *q = ' ';
    assert_non_null(strstr(side, "placed by neither the backset nor the height"));
    hn_test_free_texts(pages, n);
    snprintf(pub, sizeof pub, "%s/bad.csv", hn_test_dir);
    hn_test_write(pub, "# x\nquantity,criterion,value,tag,source\nNIC,no_such_key,3,P,x\n");
    char *before = hn_test_slurp(pdf);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI
                                 " seat-test models/female35_active.yaml --seat "
                                 "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                                 " --published %s --out %s",
                                 pub, dir),
                     1);
    assert_non_null(strstr(out, "bad.csv:3:"));
    /* a value that is no number, a tag that is none of P, D, E: refused too
     * (it was shown as 'abc (Q)') */
    hn_test_write(pub, "quantity,criterion,value,tag,source\nNIC,nic_max_m2ps2,abc,Q,x\n");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI
                                 " seat-test models/female35_active.yaml --seat "
                                 "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                                 " --published %s --out %s",
                                 pub, dir),
                     1);
    assert_non_null(strstr(out, "bad.csv:2: expected a published value that is a number (or - "
                                "for none given) and a tag P, D or E (got 'abc', 'Q')"));
    assert_null(strstr(out, "%")); /* refused before any run (it was after all of them) */
    /* trailing blank and blank-looking lines are skipped, as every reader
     * skips them (they were refused, "expected 5 fields (got 1)") */
    char *hr10 = hn_test_slurp("models/volunteer2021/published_hr10.csv");
    char padded[16384];
    size_t np = 0; /* and blanks at every line's end, the header's too (it was "expected the
                      header quantity,criterion,..." of that header), and after every comma
                      (a quoted field after one was split at its own commas) */
    for (const char *c = hr10; *c && np + 4 < sizeof padded; c++) {
        if (*c == '\n')
            padded[np++] = ' ', padded[np++] = '\t';
        padded[np++] = *c;
        if (*c == ',')
            padded[np++] = ' ';
    }
    snprintf(padded + np, sizeof padded - np,
             "a test's row, -, 1, E, \"quoted after a blank, with a comma\"\n   \n\t\n\n");
    free(hr10);
    hn_test_write(pub, padded);
    int prc = hn_test_run(out, sizeof out,
                          HN_CLI " seat-test models/female35_active.yaml --seat "
                                 "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                                 " --published %s --out %s/padded",
                          pub, hn_test_dir);
    if (prc != 0)
        fail_msg("a published file with blanks at its lines' ends: exit %d: %s", prc, out);
    /* a header that is not the five names (only the first was checked), a
     * hexadecimal value, a FIFO (it was opened and waited on for ever) and a
     * folder: refused before any run, named */
    char fifo[420];
    snprintf(fifo, sizeof fifo, "%s/fifo.csv", hn_test_dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    const struct {
        const char *text, *path, *want;
    } bad[] = {
        {"quantity,whatever\nNIC,nic_max_m2ps2,3,P,x\n", NULL,
         "bad.csv:1: expected the header quantity,criterion,value,tag,source"},
        {"quantity,criterion,value,tag,source\nNIC,nic_max_m2ps2,0x10,P,x\n", NULL,
         "(got '0x10', 'P')"},
        /* text after a closing quote was dropped: "3".9 read as 3 */
        {"quantity,criterion,value,tag,source\nNIC,nic_max_m2ps2, \"3\".9,P,x\n", NULL,
         "bad.csv:2: a quoted field with text after its closing quote"},
        {"quantity,criterion,value,tag,source\nNIC,nic_max_m2ps2,3,P, \"a\" more\n", NULL,
         "bad.csv:2: a quoted field with text after its closing quote"},
        {NULL, fifo, "not a regular file: a FIFO (named pipe)"},
        {NULL, hn_test_dir, "not a regular file: a directory"},
    };
    for (int k = 0; k < 4; k++) {
        if (bad[k].text)
            hn_test_write(pub, bad[k].text);
        assert_int_equal(hn_test_run(out, sizeof out,
                                     HN_CLI
                                     " seat-test models/female35_active.yaml --seat "
                                     "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                                     " --published %s --out %s",
                                     bad[k].path ? bad[k].path : pub, dir),
                         1);
        if (!strstr(out, bad[k].want) || strstr(out, "%"))
            fail_msg("case %d: expected '%s' before any run, got\n%s", k, bad[k].want, out);
    }
    /* --body a FIFO: refused, named (MuJoCo's loader waited on it) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35_active.yaml" SEAT
                                        " --pulse medium" SHORT " --body %s --out %s/fifobody",
                                 fifo, hn_test_dir),
                     1);
    assert_non_null(strstr(out, "fifo.csv: not a regular file: a FIFO (named pipe)"));
    unlink(fifo);
    /* the bundled HR15 file, with a value not given ('-'), is read, here
     * with a byte order mark as a spreadsheet saves it (its first comment
     * line was then taken for the header) */
    char dir15[420], bom[420];
    snprintf(dir15, sizeof dir15, "%s/vol15", hn_test_dir);
    snprintf(bom, sizeof bom, "%s/bom15.csv", hn_test_dir);
    char *hr15 = hn_test_slurp("models/volunteer2021/published_hr15.csv");
    char *with_bom = malloc(strlen(hr15) + 4);
    assert_non_null(with_bom);
    sprintf(with_bom, "\xEF\xBB\xBF%s", hr15);
    hn_test_write(bom, with_bom);
    free(hr15), free(with_bom);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI
                                 " seat-test models/female35_active.yaml --seat "
                                 "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                                 " --published %s --out %s",
                                 bom, dir15),
                     0);
    char *after = hn_test_slurp(pdf);
    assert_true(strcmp(before, after) == 0);
    free(before);
    free(after);
}

/* seat-test and headneck_seat_host run the same seat test (one library
 * call): the same rows, bit for bit, and the same criteria. */
static void test_same_run_as_the_host(void **state)
{
    (void)state;
    char a[400], b[400], p[512];
    snprintf(a, sizeof a, "%s/cmd", hn_test_dir);
    snprintf(b, sizeof b, "%s/host", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_CLI " seat-test models/female35.yaml" SEAT
                                        " --pulse high --backset-mm 40" SHORT
                                        " --no-report --out %s",
                                 a),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 HN_SEAT_HOST_CLI SEAT " --pulse high --backset-mm 40" SHORT
                                                       " --model models/female35.yaml --out %s",
                                 b),
                     0);
    snprintf(p, sizeof p, "%s/female35.csv", a);
    char *x = hn_test_slurp(p);
    snprintf(p, sizeof p, "%s/time_histories.csv", b);
    char *y = hn_test_slurp(p);
    const char *rx = strstr(x, "\ntime_ms,"), *ry = strstr(y, "\ntime_ms,");
    assert_non_null(rx);
    assert_non_null(ry);
    assert_string_equal(rx, ry);
    free(x);
    free(y);
    snprintf(p, sizeof p, "%s/criteria.json", b);
    y = hn_test_slurp(p);
    snprintf(p, sizeof p, "%s/criteria.json", a);
    x = hn_test_slurp(p);
    const char *cy = strstr(y, "\"criteria\": {");
    assert_non_null(cy);
    assert_non_null(strstr(x, cy)); /* the host's criteria and quadrants, whole, in seat-test's */
    free(x);
    free(y);
}

/* The value of criterion key in a criteria.json text (NaN if absent). */
static double criterion(const char *json, const char *key)
{
    char k[96];
    snprintf(k, sizeof k, "\"%s\": {\"value\": ", key);
    const char *p = strstr(json, k);
    return p ? strtod(p + strlen(k), NULL) : NAN;
}

/* The first data row (t = 0) of a time-history CSV, malloc'd. */
static char *first_row(const char *path)
{
    char *text = hn_test_slurp(path);
    assert_non_null(text);
    char *line = text, *row = NULL;
    int header = 1;
    while (line && *line && !row) {
        char *end = strchr(line, '\n');
        if (end)
            *end = '\0';
        if (line[0] != '#' && !header)
            row = strdup(line);
        else if (line[0] != '#')
            header = 0;
        line = end ? end + 1 : NULL;
    }
    free(text);
    assert_non_null(row);
    return row;
}

/* The coupling step: peak head extension and NIC within 1 % between 0.1 ms
 * and 0.05 ms steps (issue 24's check; the medium pulse at 60 mm, settled
 * as the main job settles). Both settle at 0.1 ms (--settle-dt-ms's
 * default), so their t = 0 rows are the same seated body to the bit: at
 * its own step the settling's stick-slip friction leaves it elsewhere by
 * a few 0.1 mm (docs/model.md §19.4), and this check was 0.9996 % apart
 * (0.82 % now). */
static void test_coupling_step_converged(void **state)
{
    (void)state;
    double nic[2], ext[2];
    char *row[2];
    const char *dt[2] = {"0.1", "0.05"};
    for (int k = 0; k < 2; k++) {
        char dir[512];
        snprintf(dir, sizeof dir, "%s/dt%d", hn_test_dir, k);
        assert_int_equal(hn_test_run(out, sizeof out,
                                     HN_CLI " seat-test models/female35_active.yaml" SEAT
                                            " --pulse medium --backset-mm 60 --dt-ms %s "
                                            "--no-report --out %s",
                                     dt[k], dir),
                         0);
        char path[600];
        snprintf(path, sizeof path, "%s/criteria.json", dir);
        char *j = hn_test_slurp(path);
        nic[k] = criterion(j, "nic_max_m2ps2");
        ext[k] = criterion(j, "head_extension_rel_t1_deg");
        free(j);
        snprintf(path, sizeof path, "%s/female35_active.csv", dir);
        row[k] = first_row(path);
    }
    assert_string_equal(row[0], row[1]);
    free(row[0]);
    free(row[1]);
    print_message("  coupling 0.1 / 0.05 ms: NIC %.4g / %.4g, head extension %.4g / %.4g deg\n",
                  nic[0], nic[1], ext[0], ext[1]);
    assert_true(isfinite(nic[0]) && isfinite(ext[0]) && ext[0] > 5.0);
    assert_true(fabs(nic[0] - nic[1]) <= 0.01 * fabs(nic[1]));
    assert_true(fabs(ext[0] - ext[1]) <= 0.01 * fabs(ext[1]));
}

/* seat-study's CSV names each model's control and settling, as seat-test
 * prints them, and notes (in the CSV and on stderr) a model that settles
 * under postural control but runs the pulse passive: it said neither. */
static void test_study_names_each_model_s_control(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/study_control.csv", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-study models/female35_active.yaml models/female35.yaml" SEAT
                                " --pulse medium --settle-ms 1500 --duration-ms 30 --grid "
                                "backset_mm=60 --control none --out %s",
                         path);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "headneck seat-study: note: female35_active settled under "
                                "postural control but runs the pulse passive (control none"));
    assert_null(strstr(out, "note: female35 settled"));
    char *csv = hn_test_slurp(path);
    assert_non_null(strstr(csv, "# model female35_active: models/female35_active.yaml on "
                                "models/hosts/female35_seated.xml; control none; settling with "
                                "the neck live (control posture)\n# note: female35_active settled "
                                "under postural control but runs the pulse passive"));
    assert_non_null(strstr(csv, "# model female35: models/female35.yaml on "
                                "models/hosts/female35_seated.xml; control none; settling with "
                                "the neck held rigid\n"));
    free(csv);
    /* a model in a folder without pulses/: the message says where named
     * pulses are read and how to give the bundled ones */
    char m[600];
    snprintf(m, sizeof m, "%s/mnp", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out, "cp -r models %s && rm -r %s/pulses", m, m), 0);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI
                     " seat-test %s/female35.yaml --seat %s/seats/generic.yaml --pulse medium "
                     "--duration-ms 30 --out %s/mnp_out",
                     m, m, hn_test_dir);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "a named pulse is read from FOLDER/pulses/, FOLDER the first model "
                                "file's"));
    assert_non_null(strstr(out, "unless --pulses gives it (the bundled pulses: --pulses models"));
    /* a model file with a load cell: the study's loads are the condyles', and
     * it says so (it said nothing, while the other commands use the cell) */
    snprintf(m, sizeof m, "%s/mlc", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "cp -r models %s && sed -i 's/^  nkm_shear_intercept_N: 562 /  "
                                 "load_cell_offset_mm: [0, 17.78]  # E a test\\n&/' "
                                 "%s/female35.yaml",
                                 m, m),
                     0);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI
                     " seat-study %s/female35.yaml --seat %s/seats/generic.yaml --pulse medium "
                     "--settle-ms 1500 --duration-ms 30 --grid backset_mm=60 --out %s",
                     m, m, path);
    if (rc)
        fail_msg("a model with a load cell: exit %d: %s", rc, out);
    assert_non_null(strstr(out, "headneck seat-study: note: female35's model file names a load "
                                "cell; the seat test's loads are the occipital condyles'"));
    csv = hn_test_slurp(path);
    assert_non_null(strstr(csv, "; its load cell not used (the loads are the condyles')\n# note: "
                                "female35's model file names a load cell"));
    free(csv);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35_active.yaml" SEAT
                            " --pulse medium --settle-ms 1500 --duration-ms 30 --grid "
                            "backset_mm=60 --out %s",
                     path);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_null(strstr(out, "settled under postural control"));
    /* 1.5 s of settling leaves the body moving: said on stderr, and the
     * rows' at_rest column is 0 */
    assert_non_null(strstr(out, "note: 1 of 1 runs' bodies were not at rest at t = 0 (their "
                                "at_rest column 0; the first, sample 0: "));
    csv = hn_test_slurp(path);
    assert_non_null(strstr(csv, ",rebound_velocity_mps_t_ms,at_rest,error\n"));
    assert_non_null(strstr(csv, ",0,\n"));
    free(csv);
    /* two models of one file name: rows and header lines tell them apart, as
     * seat-test's files do (both were 'female35_active') */
    rc = hn_test_run(out, sizeof out,
                     HN_CLI
                     " seat-study models/female35_active.yaml models/female35_active.yaml" SEAT
                     " --pulse medium --settle-ms 1500 --duration-ms 30 --grid "
                     "backset_mm=60 --out %s",
                     path);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    csv = hn_test_slurp(path);
    assert_non_null(strstr(csv, "# model female35_active: "));
    assert_non_null(strstr(csv, "# model female35_active_2: "));
    assert_non_null(strstr(csv, "\n0,female35_active,"));
    assert_non_null(strstr(csv, "\n1,female35_active_2,"));
    assert_non_null(strstr(csv, "; control posture+reflex (the model file's); settling with the "
                                "neck live (control posture)\n"));
    free(csv);
}

/* A pulse CSV whose comments say its data are synthetic (the bundled JARI
 * input) is named so, not "measured", in the time histories' header, the
 * run text of criteria.json and every report page (SYNTHETIC DATA): the
 * pulse reader never looked for the marker. */
static void test_synthetic_pulse_is_marked(void **state)
{
    (void)state;
    char dir[400], p[500];
    snprintf(dir, sizeof dir, "%s/synthpulse", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35.yaml" SEAT
                                " --pulse models/inputs/jari_synthetic_t1.csv --settle-ms 1500 "
                                "--duration-ms 60 --out %s",
                         dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    snprintf(p, sizeof p, "%s/female35.csv", dir);
    char *csv = hn_test_slurp(p);
    assert_non_null(strstr(csv, "# pulse synthetic: sled acceleration of "
                                "models/inputs/jari_synthetic_t1.csv (SYNTHETIC: its file says so; "
                                "not measured)\n"));
    assert_null(strstr(csv, "measured:"));
    free(csv);
    snprintf(p, sizeof p, "%s/criteria.json", dir);
    char *cj = hn_test_slurp(p);
    assert_non_null(strstr(cj, "pulse synthetic (sled acceleration of"));
    free(cj);
    /* seat-study's header says so too (it called every pulse RECONSTRUCTED) */
    char study[500];
    snprintf(study, sizeof study, "%s/synth_study.csv", hn_test_dir);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35.yaml" SEAT
                            " --pulse models/inputs/jari_synthetic_t1.csv --settle-ms 1500 "
                            "--duration-ms 30 --grid backset_mm=60 --out %s",
                     study);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    char *sc = hn_test_slurp(study);
    assert_non_null(strstr(sc, "jari_synthetic_t1.csv (SYNTHETIC: its file says so; "));
    assert_null(strstr(sc, "RECONSTRUCTED"));
    free(sc);
    snprintf(p, sizeof p, "%s/report.pdf", dir);
    for (int page = 1; page <= 4; page++) {
        assert_int_equal(hn_test_run(out, sizeof out, "pdftotext -f %d -l %d %s -", page, page, p),
                         0);
        if (!strstr(out, "SYNTHETIC DATA"))
            fail_msg("page %d is not marked SYNTHETIC DATA", page);
    }
}

/* A run past the rebound: T1's pitch passes 180° (the torso folding over
 * the lap belt) and the host hands the neck a continuous angle (it wrapped
 * at ±180°, a 2π jump the neck refused: every run past about 0.6 s failed);
 * and the fold, T1 90° forward of its seated pitch, is noted and given in
 * criteria.json, values after it being no seat test's. */
static void test_long_run_past_the_fold(void **state)
{
    (void)state;
    char dir[400], p[500];
    snprintf(dir, sizeof dir, "%s/long700", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35_active.yaml" SEAT
                                " --pulse medium --duration-ms 700 --no-report --out %s",
                         dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "note: female35_active's T1 pitched 90° forward of its seated "
                                "pitch at "));
    snprintf(p, sizeof p, "%s/criteria.json", dir);
    char *cj = hn_test_slurp(p);
    const char *f = strstr(cj, "\"t1_folded_forward_ms\": ");
    assert_non_null(f);
    double t = strtod(f + strlen("\"t1_folded_forward_ms\": "), NULL);
    print_message("  T1 90° forward at %.1f ms\n", t);
    assert_true(t > 300.0 && t < 700.0);
    /* the run text says so too (the host's criteria.json said nothing) */
    assert_non_null(strstr(cj, "forward of its seated pitch at 380.7 ms (the torso folding over "
                               "the lap belt): the criteria are taken up to it"));
    /* every criterion up to the fold (a tension peak was read at 753 ms of a
     * 2 s run, after it) */
    for (const char *q = strstr(cj, "\"t_ms\": "); q; q = strstr(q + 1, "\"t_ms\": ")) {
        double at = strtod(q + strlen("\"t_ms\": "), NULL); /* null reads 0 */
        if (!(at <= t + 1e-9))
            fail_msg("a criterion at %.1f ms, after the fold at %.1f ms", at, t);
    }
    free(cj);
}

/* Without a head restraint: the published page says the model ran without
 * one beside groups that touched theirs, the side view draws none (the head
 * passed through one) and says so; seat-study refuses a grid of a
 * placement a seat file without one cannot have (every run failed, after
 * the settling); a seat file's own largest recliner is no refusal of a
 * scale of 1 (its bound read back through radians); no smaller-step hint at
 * the step it names. */
static void test_without_restraint_and_bounds(void **state)
{
    (void)state;
    char dir[400], pdf[420], bare[420], stiff[420], csv[420], pulse[400];
    snprintf(dir, sizeof dir, "%s/norest", hn_test_dir);
    int rc =
        hn_test_run(out, sizeof out,
                    HN_CLI " seat-test models/female35_active.yaml --seat "
                           "models/seats/volunteer2021.yaml --pulse volunteer2021" SHORT
                           " --no-restraint --published models/volunteer2021/published_hr10.csv"
                           " --quiet --out %s",
                    dir);
    if (rc)
        fail_msg("exit %d: %s", rc, out);
    snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
    int n;
    char **page = hn_test_pdf_page_texts(pdf, &n);
    assert_int_equal(n, 5);
    assert_non_null(strstr(page[0], "no head restraint in these runs"));
    if (!strstr(page[4], "female35_active ran without a head restraint (--no-restraint, or none "
                         "in the seat file)"))
        fail_msg("%s", page[4]);
    hn_test_free_texts(page, n);
    /* a seat file without a head_restraint block: its text up to the block */
    snprintf(bare, sizeof bare, "%s/bare_seat.yaml", hn_test_dir);
    char *g = hn_test_slurp("models/seats/generic.yaml");
    char *b = strstr(g, "\nhead_restraint:");
    assert_non_null(b);
    b[1] = '\0';
    hn_test_write(bare, g);
    free(g);
    snprintf(csv, sizeof csv, "%s/bare.csv", hn_test_dir);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35.yaml --seat %s --pulse medium" SHORT
                            " --grid hr_height_mm=10,20 --out %s",
                     bare, csv);
    if (rc != 2 || !strstr(out, "--grid hr_height_mm: ") || !strstr(out, "has no head restraint"))
        fail_msg("exit %d: %s", rc, out);
    assert_false(hn_test_exists(csv));
    snprintf(stiff, sizeof stiff, "%s/stiff_seat.yaml", hn_test_dir);
    hn_test_write_edited("models/seats/generic.yaml", stiff, "stiffness_Nm_per_deg: 150 ",
                         "stiffness_Nm_per_deg: 100000 ");
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35.yaml --seat %s --pulse medium" SHORT
                            " --grid seatback_stiffness_scale=1 --quiet --out %s",
                     stiff, csv);
    if (rc == 2)
        fail_msg("a seat file's own recliner refused: %s", out);
    violent_pulse(pulse, sizeof pulse);
    snprintf(dir, sizeof dir, "%s/fine", hn_test_dir);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-test models/female35.yaml" SEAT " --pulse %s --settle-ms 1500"
                            " --duration-ms 100 --dt-ms 0.02 --no-report --quiet --out %s",
                     pulse, dir);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, "T1's motion across the step"));
    assert_null(strstr(out, "a smaller --dt-ms"));
}

/* --quiet, as formats.md says of every command: no progress or summary on
 * stderr, the report's pages' lines included, notes kept (seat-test and
 * seat-study refused it as unknown) */
static void test_quiet(void **state)
{
    (void)state;
    char dir[400], csv[420];
    snprintf(dir, sizeof dir, "%s/quiet", hn_test_dir);
    snprintf(csv, sizeof csv, "%s/quiet_study.csv", hn_test_dir);
    int rc = hn_test_run(out, sizeof out,
                         HN_CLI " seat-test models/female35.yaml" SEAT " --pulse medium" SHORT
                                " --quiet --out %s 2>&1 >/dev/null",
                         dir);
    if (rc || out[0])
        fail_msg("exit %d, stderr '%s'", rc, out);
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35.yaml" SEAT " --pulse medium" SHORT
                            " --grid backset_mm=40,60 --quiet --out %s 2>&1 >/dev/null",
                     csv);
    /* a note stays (1.5 s of settling leaves the body moving); progress goes */
    if (rc || strstr(out, " runs, ") || strstr(out, "of them settled"))
        fail_msg("exit %d, stderr '%s'", rc, out);
    assert_non_null(strstr(out, "note: 2 of 2 runs' bodies were not at rest"));
    rc = hn_test_run(out, sizeof out,
                     HN_CLI " seat-study models/female35.yaml" SEAT " --pulse medium" SHORT
                            " --grid backset_mm=40,60 --out %s 2>&1 >/dev/null",
                     csv);
    assert_non_null(strstr(out, "2/2 runs, ")); /* without it: said */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_options_are_named),
        cmocka_unit_test(test_model_without_body_refused),
        cmocka_unit_test(test_restraint_past_the_contour_is_noted),
        cmocka_unit_test(test_inputs_never_replaced),
        cmocka_unit_test(test_compare_writes_one_set),
        cmocka_unit_test(test_failed_run_leaves_folder),
        cmocka_unit_test(test_study_rows_and_shards),
        cmocka_unit_test(test_study_failed_runs),
        cmocka_unit_test(test_table_marks_the_record_end),
        cmocka_unit_test(test_step_check_names_unconverged),
        cmocka_unit_test(test_control_is_named),
        cmocka_unit_test(test_study_plot_other_axes),
        cmocka_unit_test(test_report_pages),
        cmocka_unit_test(test_same_run_as_the_host),
        cmocka_unit_test(test_coupling_step_converged),
        cmocka_unit_test(test_study_names_each_model_s_control),
        cmocka_unit_test(test_synthetic_pulse_is_marked),
        cmocka_unit_test(test_long_run_past_the_fold),
        cmocka_unit_test(test_quiet),
        cmocka_unit_test(test_without_restraint_and_bounds),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
