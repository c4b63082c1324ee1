/*
 * test_cli_isomme.c - `headneck import-mme` and `headneck export-mme` from
 * the outside. The ISO-MME tests are written HERE from analytic signals (one
 * channel in g, one in m/s², a pre-trigger segment, an angular rate in deg/s
 * and, for --body-fixed, the readings a T1 accelerometer would give for a
 * known rigid T1 motion, gravity included); the imported input must equal
 * the analytic input within the interpolation / differentiation / integration
 * error of the method (each tolerance below says why). Bad calls exit non-zero
 * and leave no output.
 */
#include "testutil.h"
#include "headneck.h"
#include "io/isomme.h"
#include "io/csv.h"
#include "model/channels.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static char *const dir = hn_test_dir;
static char out[64 * 1024];

#define G0 9.80665
#define D2R (M_PI / 180.0)

/* ---- writing an ISO-MME test from analytic channels ----------------------- */

typedef double (*signal_fn)(double t_s);

typedef struct spec {
    const char *code;
    const char *unit;   /* as written */
    double si_per_unit; /* value in the file = SI value / si_per_unit */
    double t0_s, dt_s;
    int n;
    signal_fn f; /* SI */
} spec;

/* DIR/name/name.mme, Channel/name.chn, Channel/name.001 ...; CRLF if crlf. */
static void write_test(const char *name, const spec *s, int ns, int crlf, char *mme, size_t len)
{
    const char *nl = crlf ? "\r\n" : "\n";
    char p[800];
    snprintf(p, sizeof p, "%s/%s/Channel", dir, name);
    assert_int_equal(hn_test_run(out, sizeof out, "rm -rf '%s/%s'; mkdir -p '%s'", dir, name, p),
                     0);
    snprintf(mme, len, "%s/%s/%s.mme", dir, name, name);
    FILE *fp = fopen(mme, "w");
    assert_non_null(fp);
    fprintf(fp,
            "Data format edition number  :1.6%sLaboratory name             :test_cli_isomme%s"
            "Customer test ref. number   :CT-%s%sTitle                       :SYNTHETIC "
            "ISO-MME test written by test_cli_isomme%sNumber of test objects      :1%s",
            nl, nl, name, nl, nl, nl);
    fclose(fp);
    snprintf(p, sizeof p, "%s/%s/Channel/%s.chn", dir, name, name);
    fp = fopen(p, "w");
    assert_non_null(fp);
    fprintf(fp, "Instrumentation standard    :SAEJ211%sNumber of channels          :%d%s", nl, ns,
            nl);
    for (int i = 0; i < ns; i++)
        fprintf(fp, "Name of channel %03d         :%s / channel %d%s", i + 1, s[i].code, i + 1, nl);
    fclose(fp);
    for (int i = 0; i < ns; i++) {
        snprintf(p, sizeof p, "%s/%s/Channel/%s.%03d", dir, name, name, i + 1);
        fp = fopen(p, "w");
        assert_non_null(fp);
        fprintf(fp,
                "Channel code                :%s%sName of the channel         :channel %d%s"
                "Unit                        :%s%sTime of first sample        :%.12g%s"
                "Sampling interval           :%.12g%sNumber of samples           :%d%s",
                s[i].code, nl, i + 1, nl, s[i].unit, nl, s[i].t0_s, nl, s[i].dt_s, nl, s[i].n, nl);
        for (int k = 0; k < s[i].n; k++)
            fprintf(fp, "%.12E%s", s[i].f(s[i].t0_s + k * s[i].dt_s) / s[i].si_per_unit, nl);
        fclose(fp);
    }
}

/* The input CSV written by import-mme. */
static void read_input(const char *csv, hn_table *t)
{
    if (hn_table_read(csv, t) != HN_OK)
        fail_msg("%s", hn_last_error());
    const char *cols[] = {"time_ms", "sled_ax_mps2", "t1_ax_mps2", "t1_az_mps2", "t1_alpha_radps2"};
    assert_int_equal(t->ncol, 5);
    for (int i = 0; i < 5; i++)
        assert_string_equal(t->names[i], cols[i]);
}

/* ---- the analytic signals --------------------------------------------------- */

static double zero(double t)
{
    (void)t;
    return 0.0;
}
/* sled: the synthetic JARI-like pulse, 37 m/s² sin²(πt/T), T = 0.15 s */
static double sled(double t)
{
    return t <= 0 || t >= 0.15 ? 0.0 : 37.0 * pow(sin(M_PI * t / 0.15), 2);
}
static double ax(double t) { return 30.0 * sin(2 * M_PI * 6 * t); }
static double az(double t) { return -12.0 * cos(2 * M_PI * 4 * t) + 3.0; }
/* T1 rotation θ = A sin Ωt, A = 20°, Ω = 2π 5 Hz (extension positive) */
static const double A = 20 * D2R, W = 2 * M_PI * 5;
static double theta(double t) { return A * sin(W * t); }
static double omega(double t) { return A * W * cos(W * t); }
static double alpha(double t) { return -A * W * W * sin(W * t); }

/* ---- import: sled-frame channels, an angular rate ------------------------- */

static void test_import_sled_frame_channels(void **state)
{
    (void)state;
    const spec s[] = {
        {"11HEAD0000BRACXA", "g", G0, -0.02, 1e-4, 100, ax}, /* not a T1 channel */
        {"S0SLED000000ACXD", "m/s**2", 1, -0.01, 2e-4, 1551, sled},
        {"11THSP0100BRACXD", "g", G0, -0.02, 1e-4, 3201, ax}, /* in g */
        {"11THSP0100BRACZD", "m/(s*s)", 1, -0.02, 1e-4, 3201, az},
        {"11THSP0100BRAVYC", "deg/s", D2R, -0.02, 1e-4, 3201, omega},
        {"11SEBA0000BRPR00", "kPa", 1, 0, 1e-3, 10, zero}, /* a dimension not converted */
    };
    char mme[700], csv[700];
    write_test("SF", s, 6, 1, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/sf.csv", dir);
    int rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    hn_table t;
    read_input(csv, &t);
    /* one grid, the finest interval (0.1 ms), from the test's time zero to
     * the end of the shortest channel (300 ms): the pre-trigger is dropped */
    assert_int_equal(t.nrow, 3001);
    double e_sled = 0, e_ax = 0, e_az = 0, e_al = 0;
    for (size_t i = 0; i < t.nrow; i++) {
        double ts = i * 1e-4;
        assert_near(t.col[0][i], ts * 1e3, 1e-9);
        e_sled = fmax(e_sled, fabs(t.col[1][i] - sled(ts)));
        e_ax = fmax(e_ax, fabs(t.col[2][i] - ax(ts)));
        e_az = fmax(e_az, fabs(t.col[3][i] - az(ts)));
        e_al = fmax(e_al, fabs(t.col[4][i] - alpha(ts)));
    }
    print_message("  measured max errors: sled %.3g m/s^2, t1_ax %.3g, t1_az %.3g m/s^2, "
                  "alpha %.3g rad/s^2\n",
                  e_sled, e_ax, e_az, e_al);
    /* sled sampled every 0.2 ms, interpolated at the 0.1 ms midpoints:
     * linear interpolation errs by at most h²/8 max|a''| = (0.2 ms)²/8 ·
     * 2·37·(π/0.15 s)² = 1.6e-4 m/s² */
    assert_true(e_sled <= 2e-4 || (print_message("sled %g\n", e_sled), 0));
    assert_true(e_sled > 1e-5); /* the midpoints are really interpolated */
    /* T1 channels on the output grid: only decimal printing (12 and 10
     * significant digits of ~30 m/s²) */
    assert_true(e_ax <= 1e-7 || (print_message("ax %g\n", e_ax), 0));
    assert_true(e_az <= 1e-7 || (print_message("az %g\n", e_az), 0));
    /* α from ω by central differences, h = 0.1 ms: h²/6 AΩ⁴ = 5.7e-4 rad/s²
     * inside (t = 0 is inside: the pre-trigger sample is used), one-sided
     * h²/3 AΩ⁴ = 1.1e-3 at 300 ms, against an amplitude AΩ² = 345 rad/s² */
    assert_true(e_al <= 1.5e-3 || (print_message("alpha %g\n", e_al), 0));
    hn_table_free(&t);
    /* provenance: test, number, codes, units, filter classes */
    FILE *fp = fopen(csv, "r");
    char text[16384] = "";
    size_t got = fread(text, 1, sizeof text - 1, fp);
    text[got] = '\0';
    fclose(fp);
    const char *want[] = {"# test file: ",
                          "SF.mme (test number SF;",
                          "customer test ref. CT-SF",
                          "# sled_ax_mps2 <- S0SLED000000ACXD",
                          "unit m/s**2",
                          "filter class D = CFC 60",
                          "# t1_ax_mps2 <- 11THSP0100BRACXD",
                          "unit g = 9.80665 SI",
                          "# t1_az_mps2 <- 11THSP0100BRACZD",
                          "unit m/(s*s)",
                          "# t1_alpha_radps2 <- 11THSP0100BRAVYC",
                          "filter class C = CFC 180",
                          "central differences",
                          "pre-trigger samples (t < 0) dropped",
                          "gravity excluded",
                          "# test Title: SYNTHETIC"};
    for (size_t i = 0; i < sizeof want / sizeof *want; i++)
        if (!strstr(text, want[i]))
            fail_msg("provenance lacks '%s':\n%s", want[i], text);
    /* the simulator reads it, and knows it is synthetic */
    hn_input *in;
    if (hn_input_load(csv, &in) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_true(hn_input_is_synthetic(in));
    assert_near(hn_input_duration_s(in), 0.3, 1e-12);
    hn_input_free(in);
}

/* ---- import: a body-fixed T1 sensor, gravity included ------------------------ */

/* A known rigid T1 motion in the sled frame S (x forward, z down): the T1
 * centre C accelerates by a_C(t), T1 turns by θ(t); the accelerometer origin
 * sits at p (T1 axes x' forward, z' down). Its absolute acceleration is
 * a_A = a_C + α dR/dθ p - ω² R p, with R(θ) = [[cos, sin], [-sin, cos]] on
 * (x, z) (a right-handed turn about y, the J211 +Y of extension). */
static const double PX = -0.060, PZ = -0.010;
static double acx(double t) { return 40.0 * sin(2 * M_PI * 3 * t); }
static double acz(double t) { return 15.0 * (1 - cos(2 * M_PI * 3 * t)); }
static void origin_acc(double t, double a[2])
{
    double c = cos(theta(t)), s = sin(theta(t)), w = omega(t), al = alpha(t);
    double r[2] = {c * PX + s * PZ, -s * PX + c * PZ};   /* R p */
    double dr[2] = {-s * PX + c * PZ, -c * PX - s * PZ}; /* dR/dθ p */
    a[0] = acx(t) + al * dr[0] - w * w * r[0];
    a[1] = acz(t) + al * dr[1] - w * w * r[1];
}
static double truth_ax(double t)
{
    double a[2];
    origin_acc(t, a);
    return a[0];
}
static double truth_az(double t)
{
    double a[2];
    origin_acc(t, a);
    return a[1];
}
/* What the body-fixed sensor reads: f = a - g⃗, g⃗ = (0, +g) in S, in T1 axes */
static double read_x(double t)
{
    double a[2], c = cos(theta(t)), s = sin(theta(t));
    origin_acc(t, a);
    return c * a[0] - s * (a[1] - G0);
}
static double read_z(double t)
{
    double a[2], c = cos(theta(t)), s = sin(theta(t));
    origin_acc(t, a);
    return s * a[0] + c * (a[1] - G0);
}

static void test_import_body_fixed_sensor(void **state)
{
    (void)state;
    const spec s[] = {
        {"10SLED000000ACX0", "g", G0, -0.01, 1e-4, 3101, sled},
        {"10THSP0100BRACX0", "g", G0, -0.02, 1e-4, 3201, read_x},
        {"10THSP0100BRACZ0", "m/s**2", 1, -0.02, 1e-4, 3201, read_z},
        {"10THSP0100BRAVY0", "rad/s", 1, -0.02, 1e-4, 3201, omega},
    };
    char mme[700], csv[700];
    write_test("BF", s, 4, 0, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/bf.csv", dir);
    int rc =
        hn_test_run(out, sizeof out, "%s import-mme %s --body-fixed --out %s", HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    hn_table t;
    read_input(csv, &t);
    assert_int_equal(t.nrow, 3001);
    double e_ax = 0, e_az = 0, e_al = 0, e_s = 0, peak = 0;
    for (size_t i = 0; i < t.nrow; i++) {
        double ts = i * 1e-4;
        e_s = fmax(e_s, fabs(t.col[1][i] - sled(ts)));
        e_ax = fmax(e_ax, fabs(t.col[2][i] - truth_ax(ts)));
        e_az = fmax(e_az, fabs(t.col[3][i] - truth_az(ts)));
        e_al = fmax(e_al, fabs(t.col[4][i] - alpha(ts)));
        peak = fmax(peak, fabs(read_z(ts) - truth_az(ts)));
    }
    print_message("  measured max errors (body-fixed): t1_ax %.3g, t1_az %.3g m/s^2, alpha "
                  "%.3g rad/s^2; gravity and rotation change z by up to %.3g m/s^2\n",
                  e_ax, e_az, e_al, peak);
    assert_true(peak > 5.0); /* gravity and rotation really matter here */
    assert_true(e_s <= 1e-7);
    /* θ by the trapezoid rule of ω, h = 0.1 ms: |δθ| <= t h²/12 AΩ³ = 2.7e-6
     * rad at 300 ms; it turns the readings (|f| < 70 m/s²) by δθ: <= 1.9e-4
     * m/s² */
    assert_true(e_ax <= 2e-4 || (print_message("ax %g\n", e_ax), 0));
    assert_true(e_az <= 2e-4 || (print_message("az %g\n", e_az), 0));
    assert_true(e_al <= 1.5e-3 || (print_message("alpha %g\n", e_al), 0)); /* as above */
    hn_table_free(&t);
    /* without --body-fixed the readings would be taken as they are: far off */
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, csv);
    assert_int_equal(rc, 0);
    read_input(csv, &t);
    assert_true(fabs(t.col[3][0] - truth_az(0)) > 9.0); /* -g at rest */
    hn_table_free(&t);
}

/* T1 at rest, leaned back 20°: its forward axis points up and reads +g sin 20°,
 * its z axis -g cos 20° (SAE J211 polarity); with --initial-angle-deg 20 the
 * input is still. Here the angular channel is an angular acceleration. */
static double rest_x(double t)
{
    (void)t;
    return G0 * sin(20 * D2R);
}
static double rest_z(double t)
{
    (void)t;
    return -G0 * cos(20 * D2R);
}

static void test_import_body_fixed_at_rest(void **state)
{
    (void)state;
    const spec s[] = {
        {"10SLED000000ACX0", "m/s**2", 1, 0, 1e-3, 101, zero},
        {"10THSP0100BRACX0", "g", G0, 0, 1e-3, 101, rest_x},
        {"10THSP0100BRACZ0", "g", G0, 0, 1e-3, 101, rest_z},
        {"10THSP0100BRAAY0", "deg/s**2", D2R, 0, 1e-3, 101, zero},
    };
    char mme[700], csv[700];
    write_test("REST", s, 4, 0, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/rest.csv", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s import-mme %s --body-fixed --initial-angle-deg 20 "
                         "--out %s",
                         HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    hn_table t;
    read_input(csv, &t);
    assert_int_equal(t.nrow, 101);
    for (size_t i = 0; i < t.nrow; i++) {
        assert_near(t.col[2][i], 0, 1e-9);
        assert_near(t.col[3][i], 0, 1e-9);
        assert_near(t.col[4][i], 0, 0);
    }
    hn_table_free(&t);
    /* leaned back but told it is upright: gravity leaks into x by g sin 20° */
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --body-fixed --out %s", HN_CLI, mme, csv);
    assert_int_equal(rc, 0);
    read_input(csv, &t);
    assert_near(t.col[2][0], G0 * sin(20 * D2R), 1e-8);
    hn_table_free(&t);
}

/* ---- import: choosing channels ------------------------------------------------- */

static void test_several_candidates_ask_for_the_option(void **state)
{
    (void)state;
    const spec s[] = {
        {"10SLED000000ACX0", "m/s**2", 1, 0, 1e-3, 51, sled},
        {"10THSP01LEBRACXD", "g", G0, 0, 1e-3, 51, ax}, /* T1 left */
        {"10THSP01RIBRACXD", "g", G0, 0, 1e-3, 51, az}, /* T1 right */
        {"10THSP01LEBRACZD", "g", G0, 0, 1e-3, 51, az},
        {"10THSP01LEBRAAYD", "rad/s**2", 1, 0, 1e-3, 51, alpha},
    };
    char mme[700], csv[700];
    write_test("TWO", s, 5, 0, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/two.csv", dir);
    int rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, csv);
    if (rc != 2 || !strstr(out, "10THSP01LEBRACXD") || !strstr(out, "10THSP01RIBRACXD") ||
        !strstr(out, "--t1-ax"))
        fail_msg("exit %d: %s", rc, out);
    assert_false(hn_test_exists(csv));
    /* the option picks one; '?' wildcards and lower case are fine */
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --t1-ax '??thsp01ri??acx?' --out %s",
                     HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    hn_table t;
    read_input(csv, &t);
    assert_near(t.col[2][10], az(0.010), 1e-7);
    assert_near(t.col[4][10], alpha(0.010), 1e-6);
    hn_table_free(&t);
    /* --list shows every channel */
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --list", HN_CLI, mme);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "005  10THSP01LEBRAAYD"));
    /* with --out it wrote nothing and said nothing of it: refused */
    char listed[700];
    snprintf(listed, sizeof listed, "%s/listed.csv", dir);
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --list --out %s", HN_CLI, mme, listed);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--list prints the test's channels and writes nothing"));
    assert_false(hn_test_exists(listed));
    /* T1 coded as its own main location (??T1..) is found too */
    const spec u[] = {
        {"10SLED000000ACX0", "m/s**2", 1, 0, 1e-3, 51, sled},
        {"10T1XX0000BRACX0", "m/s**2", 1, 0, 1e-3, 51, ax},
        {"10T1XX0000BRACZ0", "m/s**2", 1, 0, 1e-3, 51, az},
        {"10T1XX0000BRAVY0", "rad/s", 1, 0, 1e-3, 51, omega},
    };
    write_test("T1ML", u, 4, 0, mme, sizeof mme);
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "10T1XX0000BRAVY0"));
    /* 70 candidates: the first 64 listed, the rest counted, none left unsaid */
    static char codes[70][17];
    spec many[70];
    for (int i = 0; i < 70; i++) {
        snprintf(codes[i], sizeof codes[i], "10THSP01%02dBRACX0", i);
        many[i] = (spec){codes[i], "m/s**2", 1, 0, 1e-3, 3, ax};
    }
    write_test("MANY", many, 70, 0, mme, sizeof mme);
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, csv);
    if (rc != 2 || !strstr(out, "70 channels match") || !strstr(out, "10THSP0163BRACX0") ||
        strstr(out, "10THSP0164BRACX0") || !strstr(out, "... and 6 more"))
        fail_msg("exit %d: %s", rc, out);
}

/* ---- import: channels the test does not have --------------------------------- */

/* A test with only T1's x channel (as many PMHS and sled tests: no T1 z, no
 * rotation, no sled channel): refused while the defaults find nothing, the
 * message saying 'none' is possible; imported with 'none' for the others,
 * whose columns are then exactly 0 and whose provenance says absent. */
static void test_absent_channels_taken_as_zero(void **state)
{
    (void)state;
    const spec s[] = {
        {"11THSP0100BRACXD", "g", G0, -0.01, 1e-4, 1101, ax},
        {"11HEAD0000BRACXA", "g", G0, 0, 1e-4, 1001, az}, /* not a T1 channel */
    };
    char mme[700], csv[700];
    write_test("ONLYX", s, 2, 0, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/onlyx.csv", dir);
    /* without 'none': refused, every missing channel named at once with the
     * way out; a role given 'none' is no longer named */
    const char *msg_sled = "give --sled-ax CODE, or --sled-ax none if the test has no such channel",
               *msg_az = "give --t1-az CODE, or --t1-az none if the test has no such channel",
               *msg_rot = "give --t1-alpha CODE or --t1-omega CODE, or --t1-alpha none if the "
                          "test has no rotation channel";
    const struct {
        const char *args;
        int sled, az, rot;
    } refused[] = {
        {"", 1, 1, 1},
        {"--sled-ax none", 0, 1, 1},
        {"--sled-ax none --t1-az none", 0, 0, 1},
        {"--t1-omega none", 1, 1, 0},
    };
    for (size_t i = 0; i < sizeof refused / sizeof *refused; i++) {
        int rc = hn_test_run(out, sizeof out, "%s import-mme %s %s --out %s", HN_CLI, mme,
                             refused[i].args, csv);
        if (rc != 1 || !strstr(out, refused[i].sled ? msg_sled : "") ||
            !strstr(out, refused[i].az ? msg_az : "") ||
            !strstr(out, refused[i].rot ? msg_rot : "") ||
            (!refused[i].sled && strstr(out, msg_sled)) ||
            (!refused[i].az && strstr(out, msg_az)) || (!refused[i].rot && strstr(out, msg_rot)))
            fail_msg("'%s': exit %d, message '%s'", refused[i].args, rc, out);
        assert_false(hn_test_exists(csv));
    }
    /* with 'none' (any letter case; --t1-omega none as --t1-alpha none) */
    const char *ways[] = {"--sled-ax none --t1-az none --t1-alpha none",
                          "--sled-ax NONE --t1-az None --t1-omega none"};
    for (int w = 0; w < 2; w++) {
        int rc =
            hn_test_run(out, sizeof out, "%s import-mme %s %s --out %s", HN_CLI, mme, ways[w], csv);
        if (rc != 0)
            fail_msg("'%s': exit %d: %s", ways[w], rc, out);
        assert_non_null(strstr(out, "(sled none, T1 11THSP0100BRACXD none none)"));
        hn_table t;
        read_input(csv, &t);
        /* the grid is the present channel's: 0.1 ms, 0 .. 100 ms */
        assert_int_equal(t.nrow, 1001);
        double e_ax = 0;
        for (size_t i = 0; i < t.nrow; i++) {
            assert_near(t.col[0][i], i * 0.1, 1e-9);
            assert_true(t.col[1][i] == 0.0 && t.col[3][i] == 0.0 && t.col[4][i] == 0.0);
            e_ax = fmax(e_ax, fabs(t.col[2][i] - ax(i * 1e-4)));
        }
        assert_true(e_ax <= 1e-7); /* decimal printing only, as above */
        hn_table_free(&t);
        char text[16384] = "";
        FILE *fp = fopen(csv, "r");
        assert_non_null(fp);
        text[fread(text, 1, sizeof text - 1, fp)] = '\0';
        fclose(fp);
        const char *want[] = {
            "# sled_ax_mps2 <- absent (--sled-ax none), taken as 0\n",
            "# t1_ax_mps2 <- 11THSP0100BRACXD",
            "# t1_az_mps2 <- absent (--t1-az none), taken as 0\n",
            w == 0 ? "# t1_alpha_radps2 <- absent (--t1-alpha none), taken as 0\n"
                   : "# t1_alpha_radps2 <- absent (--t1-omega none), taken as 0\n",
        };
        for (size_t i = 0; i < sizeof want / sizeof *want; i++)
            if (!strstr(text, want[i]))
                fail_msg("provenance lacks '%s':\n%s", want[i], text);
        /* the simulator reads it */
        hn_input *in;
        if (hn_input_load(csv, &in) != HN_OK)
            fail_msg("%s", hn_last_error());
        assert_near(hn_input_duration_s(in), 0.1, 1e-12);
        hn_input_free(in);
    }
    /* T1 x cannot be absent; a body-fixed sensor needs its z reading */
    const struct {
        const char *args, *expect;
    } usage[] = {
        {"--t1-ax none --sled-ax none --t1-az none --t1-alpha none",
         "--t1-ax none: T1's x acceleration is required"},
        {"--sled-ax none --t1-az none --t1-alpha none --body-fixed",
         "--body-fixed needs the T1 z channel"},
        {"--sled-ax none --t1-az none --t1-alpha none --t1-omega none", "not both"},
    };
    for (size_t i = 0; i < sizeof usage / sizeof *usage; i++) {
        remove(csv);
        int rc = hn_test_run(out, sizeof out, "%s import-mme %s %s --out %s", HN_CLI, mme,
                             usage[i].args, csv);
        if (rc != 2 || !strstr(out, usage[i].expect))
            fail_msg("'%s': exit %d, message '%s' (expected '%s')", usage[i].args, rc, out,
                     usage[i].expect);
        assert_false(hn_test_exists(csv));
    }
}

/* A body-fixed sensor without a rotation channel: T1 keeps its initial
 * angle, so a sensor at rest leaned back 20° still gives a still input, and
 * the provenance says omega = 0. */
static void test_body_fixed_without_rotation(void **state)
{
    (void)state;
    const spec s[] = {
        {"10THSP0100BRACX0", "g", G0, 0, 1e-3, 101, rest_x},
        {"10THSP0100BRACZ0", "g", G0, 0, 1e-3, 101, rest_z},
    };
    char mme[700], csv[700];
    write_test("NOROT", s, 2, 0, mme, sizeof mme);
    snprintf(csv, sizeof csv, "%s/norot.csv", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s import-mme %s --sled-ax none --t1-omega none --body-fixed "
                         "--initial-angle-deg 20 --out %s",
                         HN_CLI, mme, csv);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    hn_table t;
    read_input(csv, &t);
    assert_int_equal(t.nrow, 101);
    for (size_t i = 0; i < t.nrow; i++) {
        assert_near(t.col[2][i], 0, 1e-9);
        assert_near(t.col[3][i], 0, 1e-9);
        assert_true(t.col[1][i] == 0.0 && t.col[4][i] == 0.0);
    }
    hn_table_free(&t);
    char text[16384] = "";
    FILE *fp = fopen(csv, "r");
    assert_non_null(fp);
    text[fread(text, 1, sizeof text - 1, fp)] = '\0';
    fclose(fp);
    assert_non_null(strstr(text, "omega = 0: the rotation is absent"));
    assert_non_null(strstr(text, "# t1_alpha_radps2 <- absent (--t1-omega none), taken as 0"));
}

typedef struct bad_call {
    const char *args; /* %s: the test */
    int exit_code;
    const char *expect;
} bad_call;

static void test_bad_calls_leave_no_output(void **state)
{
    (void)state;
    const spec s[] = {
        {"10SLED000000ACX0", "m/s**2", 1, 0, 1e-3, 51, sled},
        {"10THSP0100BRACX0", "g", G0, 0, 1e-3, 51, ax},
        {"10THSP0100BRACZ0", "g", G0, 0, 1e-3, 51, az},
        {"10THSP0100BRAVY0", "rad/s", 1, 0, 1e-3, 51, omega},
        {"10THSP0100BRAC10", "g", G0, 0, 1e-3, 51, ax}, /* direction 1: not J211 */
    };
    char mme[700], csv[700];
    write_test("OK", s, 5, 0, mme, sizeof mme);
    const spec late[] = {
        {"10SLED000000ACX0", "m/s**2", 1, 0.005, 1e-3, 51, sled},
        {"10THSP0100BRACX0", "g", G0, 0, 1e-3, 51, ax},
        {"10THSP0100BRACZ0", "g", G0, 0, 1e-3, 51, az},
        {"10THSP0100BRAVY0", "rad/s", 1, 0, 1e-3, 51, omega},
    };
    char late_mme[700];
    write_test("LATE", late, 4, 0, late_mme, sizeof late_mme);
    const spec nosled[] = {
        {"10THSP0100BRACX0", "g", G0, 0, 1e-3, 51, ax},
        {"10THSP0100BRACZ0", "g", G0, 0, 1e-3, 51, az},
        {"10THSP0100BRAVY0", "rad/s", 1, 0, 1e-3, 51, omega},
    };
    char nosled_mme[700];
    write_test("NOSLED", nosled, 3, 0, nosled_mme, sizeof nosled_mme);
    /* a malformed test: an unknown unit */
    const spec bad[] = {{"10SLED000000ACX0", "furlong/fortnight", 1, 0, 1e-3, 51, sled}};
    char bad_mme[700];
    write_test("BADUNIT", bad, 1, 0, bad_mme, sizeof bad_mme);

    char outdir[600];
    snprintf(outdir, sizeof outdir, "%s/calls", dir);
    assert_int_equal(mkdir(outdir, 0777), 0);
    snprintf(csv, sizeof csv, "%s/in.csv", outdir);
    const struct {
        const char *mme, *args;
        int exit_code;
        const char *expect;
    } calls[] = {
        {"/nonexistent/T.mme", "", 1, "/nonexistent/T.mme"},
        {bad_mme, "", 1, "BADUNIT.001:3: Unit: unknown unit 'furlong/fortnight'"},
        {late_mme, "", 1, "starts at 5 ms, after time zero"},
        {nosled_mme, "", 1, "give --sled-ax CODE"},
        {mme, "--t1-omega 10THSP0100BRAVY0 --t1-alpha 10THSP0100BRAVY0", 2, "not both"},
        {mme, "--t1-ax 10THSP0100BRAVY0", 2, "needs ACX"},
        {mme, "--t1-ax 10THSP0100BRAC10", 2, "divergent from SAE J211"},
        {mme, "--t1-ax 10THSP01", 2, "16 characters"},
        {mme, "--t1-az 10THSP0100BRACZ9", 2, "no channel of"},
        {mme, "--initial-angle-deg 10", 2, "go with --body-fixed"},
        /* z is down, so a 'negative' gravity added a 2 g offset, and 0 none */
        {mme, "--body-fixed --gravity -9.80665", 2,
         "--gravity '-9.80665': expected a number from "
         "9.7 to 9.9"},
        {mme, "--body-fixed --gravity 0", 2, "--gravity '0': expected"},
        {mme, "--dt-ms 0", 2, "--dt-ms '0': expected a number > 0"},
        /* 50 ms every 1 ns: 5e7 rows, beyond what an input file may hold
         * (HN_MME_MAX_ROWS), refused before memory is taken; every 1e-300
         * ms: no overflow of the row count */
        {mme, "--dt-ms 1e-6", 1, "50 ms every 1e-06 ms would be 5e+07 rows, more than an input"},
        {mme, "--dt-ms 1e-300", 1, "would be 5e+301 rows"},
        {mme, "--bogus", 2, "--bogus: unknown option"},
        {"", "", 2, "no TEST.mme given"},
    };
    for (size_t i = 0; i < sizeof calls / sizeof *calls; i++) {
        int rc = hn_test_run(out, sizeof out, "%s import-mme %s %s --out %s", HN_CLI, calls[i].mme,
                             calls[i].args, csv);
        if (rc != calls[i].exit_code || !strstr(out, calls[i].expect))
            fail_msg("'%s %s': exit %d (expected %d), message '%s' (expected '%s')", calls[i].mme,
                     calls[i].args, rc, calls[i].exit_code, out, calls[i].expect);
        assert_int_equal(hn_test_dir_count(outdir), 0); /* no input, no .tmp */
    }
    /* --out one of the test's own files: refused, the file kept; the
     * channel list was missing from those checked and was written over
     * (the test then no longer read) */
    char own[3][800];
    snprintf(own[0], sizeof own[0], "%s", mme);
    snprintf(own[1], sizeof own[1], "%s/OK/Channel/OK.chn", dir);
    snprintf(own[2], sizeof own[2], "%s/OK/Channel/OK.001", dir);
    for (int k = 0; k < 3; k++) {
        char *before = hn_test_slurp(own[k]);
        int rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, own[k]);
        print_message("  %s", out);
        assert_int_equal(rc, 2);
        assert_non_null(strstr(out, "an output never replaces an input"));
        char *after = hn_test_slurp(own[k]);
        assert_string_equal(after, before);
        free(before), free(after);
    }
    /* an output that cannot be written: its folder does not exist (one of
     * this test's own, so that no other program can have made it) */
    char nowhere[700];
    snprintf(nowhere, sizeof nowhere, "%s/no-such-folder/in.csv", dir);
    int rc = hn_test_run(out, sizeof out, "%s import-mme %s --out %s", HN_CLI, mme, nowhere);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(out, nowhere));
    assert_false(hn_test_exists(nowhere));
}

/* ---- export ------------------------------------------------------------------ */

/* A simulation CSV made here: analytic columns every 0.5 ms, 0..50 ms. */
static void write_sim(const char *path)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "# headneck 0.1.0 simulation\n# model: female35\n# case: 3\n# synthetic: yes\n");
    fprintf(fp,
            "time_ms,head_x_mm,head_theta_deg,c0c1_deg,%s,%s,%s,head_ax_mps2,t1_ax_mps2,"
            "nic_m2ps2,nkm\n",
            hn_channel_name(HN_CH_UPPER_NECK_FX), hn_channel_name(HN_CH_UPPER_NECK_FZ),
            hn_channel_name(HN_CH_UPPER_NECK_MY));
    for (int i = 0; i <= 100; i++) {
        double t = i * 0.5e-3;
        fprintf(fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t * 1e3,
                -30 * sin(40 * t), 15 * t, 0.1 * i, 120 * sin(60 * t), -300.0 + i,
                4.5 * cos(50 * t), ax(t), 0.5 * ax(t), 0.01 * i * i, 0.002 * i);
    }
    fclose(fp);
}

static void check_export(const char *mme, const char *csv_path)
{
    hn_mme_test *t;
    if (hn_mme_read(mme, &t) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_table tab;
    assert_int_equal(hn_table_read(csv_path, &tab), HN_OK);
    /* column -> code (docs/formats.md's export-mme table), unit */
    const struct {
        const char *col, *code, *unit;
    } want[] = {
        {"head_x_mm", "10HEADCG0000DSX0", "mm"},
        {"head_theta_deg", "10HEADCG0000ANY0", "deg"},
        {hn_channel_name(HN_CH_UPPER_NECK_FX), "10NECKUP0000FOX0", "N"},
        {hn_channel_name(HN_CH_UPPER_NECK_FZ), "10NECKUP0000FOZ0", "N"},
        {hn_channel_name(HN_CH_UPPER_NECK_MY), "10NECKUP0000MOY0", "Nm"},
        {"head_ax_mps2", "10HEADCG0000ACX0", "m/(s*s)"},
        {"t1_ax_mps2", "10THSP010000ACX0", "m/(s*s)"},
        {"nic_m2ps2", "10NICR000000000D", "m*m/(s*s)"},
        {"nkm", "10NKMC0000000000", "1"},
    };
    assert_int_equal(t->nchan, (int)(sizeof want / sizeof *want));
    for (size_t k = 0; k < sizeof want / sizeof *want; k++) {
        const hn_mme_channel *c = NULL;
        for (int i = 0; i < t->nchan; i++)
            if (!strcmp(t->chan[i].code, want[k].code))
                c = &t->chan[i];
        if (!c)
            fail_msg("no channel %s", want[k].code);
        assert_string_equal(c->unit, want[k].unit);
        assert_string_equal(hn_mme_fields_get(&c->fields, "Laboratory channel code"), want[k].col);
        assert_near(c->t0_s, 0, 0);
        assert_near(c->dt_s, 0.5e-3, 1e-15);
        const double *v = hn_table_require(&tab, want[k].col);
        assert_non_null(v);
        assert_int_equal(c->n, tab.nrow);
        for (size_t i = 0; i < c->n; i++)
            assert_true(c->v[i] == v[i]); /* the writer's decimals read back exactly */
    }
    /* provenance and what was left out */
    int synthetic = 0, left = 0;
    for (int i = 0; i < t->fields.n; i++) {
        synthetic |= strstr(t->fields.f[i].value, "synthetic: yes") != NULL;
        left |= strstr(t->fields.f[i].value, "not exported (no ISO-MME channel): c0c1_deg") != NULL;
    }
    assert_true(synthetic);
    assert_true(left);
    assert_string_equal(hn_mme_fields_get(&t->fields, "Title"),
                        "headneck simulation, model female35, case 3 (SYNTHETIC input or load "
                        "case)");
    hn_table_free(&tab);
    hn_mme_free(t);
}

static void test_export_then_read_gives_the_signals(void **state)
{
    (void)state;
    char sim[600], odir[600], mme[700];
    snprintf(sim, sizeof sim, "%s/sim.csv", dir);
    snprintf(odir, sizeof odir, "%s/export", dir);
    write_sim(sim);
    int rc = hn_test_run(out, sizeof out, "%s export-mme %s --out %s --test-number RUN", HN_CLI,
                         sim, odir);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(mme, sizeof mme, "%s/RUN.mme", odir);
    check_export(mme, sim);
    /* and the importer reads the exported test */
    rc = hn_test_run(out, sizeof out, "%s import-mme %s --list", HN_CLI, mme);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "10NECKUP0000MOY0"));
}

static void test_export_a_simulation_run(void **state)
{
    (void)state;
    char sim[600], odir[600], mme[700];
    snprintf(sim, sizeof sim, "%s/case3.csv", dir);
    snprintf(odir, sizeof odir, "%s/case3_mme", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --quiet "
                         "--duration-ms 100 --out %s && %s export-mme %s --out %s",
                         HN_CLI, sim, HN_CLI, sim, odir);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(mme, sizeof mme, "%s/case3.mme", odir);
    hn_mme_test *t;
    if (hn_mme_read(mme, &t) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(t->nchan, 20); /* 16 raw, the loads at CFC 1000 / 600, the sled */
    hn_table tab;
    assert_int_equal(hn_table_read(sim, &tab), HN_OK);
    for (int i = 0; i < t->nchan; i++) {
        const hn_mme_channel *c = &t->chan[i];
        const double *v =
            hn_table_require(&tab, hn_mme_fields_get(&c->fields, "Laboratory channel code"));
        assert_non_null(v);
        for (size_t k = 0; k < c->n; k++)
            assert_near(c->v[k], v[k], 1e-9 * fabs(v[k]) + 1e-300);
    }
    hn_table_free(&tab);
    hn_mme_free(t);
    /* simulate --format iso-mme over export-mme's test of its CSV, and
     * export-mme over simulate's: one kind of set, each replaces the other
     * (export-mme refused simulate's folder as another command's) */
    rc = hn_test_run(out, sizeof out,
                     "%s simulate models/female35.yaml --case 2 --quiet --duration-ms 100 --format "
                     "iso-mme --out %s && %s export-mme %s --out %s --quiet",
                     HN_CLI, sim, HN_CLI, sim, odir);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
}

/* The written form is plain ASCII that says what the UTF-8 text said: N·m
 * as N.m, § as Sec., ° as deg, any other character one '?' (each byte was
 * a '?': "N??m"); a time of maximum or minimum in the digits of its sample
 * (104 x 1 ms is 0.104, not 0.10400000000000001). */
static void test_export_text_is_ascii(void **state)
{
    (void)state;
    char sim[600], odir[600], path[700];
    snprintf(sim, sizeof sim, "%s/utf8.csv", dir);
    snprintf(odir, sizeof odir, "%s/utf8_mme", dir);
    FILE *fp = fopen(sim, "w");
    assert_non_null(fp);
    fprintf(fp, "# model: female35\n# case: 3\n# note: 47.8 N·m (docs/model.md §10.4), "
                "8° flexion, a star ★.\ntime_ms,head_x_mm\n");
    for (int i = 0; i <= 200; i++)
        fprintf(fp, "%d,%g\n", i, i == 104 ? 9.0 : i == 7 ? -3.0 : 0.0);
    fclose(fp);
    int rc = hn_test_run(out, sizeof out, "%s export-mme %s --out %s --test-number U", HN_CLI, sim,
                         odir);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(path, sizeof path, "%s/U.mme", odir);
    char *mme = hn_test_slurp(path);
    assert_non_null(
        strstr(mme, "note: 47.8 N.m (docs/model.md Sec. 10.4), 8 deg flexion, a star ?.\r\n"));
    for (const unsigned char *p = (const unsigned char *)mme; *p; p++)
        if (*p > 126)
            fail_msg("a byte 0x%02x in %s", *p, path);
    free(mme);
    snprintf(path, sizeof path, "%s/Channel/U.001", odir);
    char *chn = hn_test_slurp(path);
    assert_non_null(strstr(chn, "Time of maximum value       :0.104\r\n"));
    assert_non_null(strstr(chn, "Time of minimum value       :0.007\r\n"));
    free(chn);
    /* the summary line goes to stderr; --quiet silences it, as every
     * writing command's (docs/formats.md): it was refused as unknown */
    assert_non_null(strstr(out, "wrote "));
    rc = hn_test_run(out, sizeof out, "%s export-mme %s --out %s --test-number U --quiet", HN_CLI,
                     sim, odir);
    if (rc != 0 || out[0])
        fail_msg("exit %d, expected 0 and no output: %s", rc, out);
}

/* Long values from the CSV stay whole: a 600-character model name in the
 * title, a 3000-character column without a channel in the comments (it
 * overflowed a 1200-byte buffer), the provenance line beyond 1000
 * characters; and no empty comment is written. */
static void test_export_keeps_long_values_whole(void **state)
{
    (void)state;
    char sim[600], odir[600], mme[700];
    snprintf(sim, sizeof sim, "%s/long.csv", dir);
    snprintf(odir, sizeof odir, "%s/long_mme", dir);
    static char model[601], col[3001], note[1501];
    memset(model, 'm', 600);
    memset(col, 'c', 3000);
    memset(note, 'n', 1500);
    FILE *fp = fopen(sim, "w");
    assert_non_null(fp);
    fprintf(fp, "# model: %s\n# case: 3\n# note: %s\ntime_ms,head_x_mm,%s,short_one\n", model, note,
            col);
    for (int i = 0; i < 5; i++)
        fprintf(fp, "%d,%g,%d,%d\n", i, 0.5 * i, i, -i);
    fclose(fp);
    int rc = hn_test_run(out, sizeof out, "%s export-mme %s --out %s", HN_CLI, sim, odir);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(mme, sizeof mme, "%s/long.mme", odir);
    hn_mme_test *t;
    if (hn_mme_read(mme, &t) != HN_OK)
        fail_msg("%s", hn_last_error());
    char want[4000];
    snprintf(want, sizeof want, "headneck simulation, model %s, case 3", model);
    assert_string_equal(hn_mme_fields_get(&t->fields, "Title"), want);
    int whole_col = 0, whole_note = 0, short_alone = 0;
    for (int i = 0; i < t->fields.n; i++) {
        const char *v = t->fields.f[i].value;
        if (strcasecmp(t->fields.f[i].name, "Comments"))
            continue;
        assert_true(v[0] != '\0');
        snprintf(want, sizeof want, "not exported (no ISO-MME channel): %s", col);
        whole_col |= !strcmp(v, want);
        short_alone |= !strcmp(v, "not exported (no ISO-MME channel): short_one");
        snprintf(want, sizeof want, "simulation CSV: note: %s", note);
        whole_note |= !strcmp(v, want);
    }
    assert_true(whole_col && whole_note && short_alone);
    hn_mme_free(t);
}

static void test_export_bad_calls_leave_no_output(void **state)
{
    (void)state;
    char sim[600], bumpy[600], odir[600], full[600];
    snprintf(sim, sizeof sim, "%s/good.csv", dir);
    write_sim(sim);
    snprintf(bumpy, sizeof bumpy, "%s/bumpy.csv", dir);
    hn_test_write(bumpy, "time_ms,head_ax_mps2\n0,1\n1,2\n2.5,3\n");
    /* a known channel in other units: refused, named (it was left out as a
     * column without an ISO-MME channel, exit 0) */
    char cm[600];
    snprintf(cm, sizeof cm, "%s/cm.csv", dir);
    hn_test_write(cm, "time_ms,head_x_cm,head_ax_mps2\n0,1,1\n1,2,2\n2,3,3\n");
    /* a seat test's or a host's history, world frame, z up, absolute: its
     * head_z_mm was exported as the sled frame's, z down, from t = 0 */
    char world[600];
    snprintf(world, sizeof world, "%s/world.csv", dir);
    hn_test_write(world, "# frame: world (docs/model.md §1 M), x forward, z up\n"
                         "time_ms,head_z_mm\n0,967.77\n1,967.7\n2,967.6\n");
    snprintf(odir, sizeof odir, "%s/never", dir);
    snprintf(full, sizeof full, "%s/full", dir);
    assert_int_equal(mkdir(full, 0777), 0);
    char keep[700];
    snprintf(keep, sizeof keep, "%s/keep.txt", full);
    hn_test_write(keep, "mine\n");
    const struct {
        const char *args;
        int exit_code;
        const char *expect, *dir;
    } calls[] = {
        {"%s --out %s", 1, "uniform sampling interval", bumpy},
        {"%s --out %s", 1, "not empty", sim},
        {"%s --out %s", 1,
         "cm.csv: column 2: channel 'head_x_cm' has units 'cm'; expected head_x_mm", cm},
        {"%s --out %s", 1, "world.csv: its columns are in the world frame", world},
        {"%s", 2, "no --out DIR given", sim},
        {"%s --out %s --test-number 'a/b'", 2, "test number 'a/b'", sim},
        {"%s --out %s --test-number .", 2, "test number '.': use letters", sim},
        {"%s --out %s --test-number ..", 2, "'.', not first", sim},
        {"%s --out %s --bogus", 2, "--bogus: unknown option", sim},
        {"/nonexistent/sim.csv --out %s", 1, "/nonexistent/sim.csv", NULL},
    };
    for (size_t i = 0; i < sizeof calls / sizeof *calls; i++) {
        char args[1400];
        const char *target = i == 1 ? full : odir;
        if (calls[i].dir)
            snprintf(args, sizeof args, calls[i].args, calls[i].dir, target);
        else
            snprintf(args, sizeof args, calls[i].args, target);
        int rc = hn_test_run(out, sizeof out, "%s export-mme %s", HN_CLI, args);
        if (rc != calls[i].exit_code || !strstr(out, calls[i].expect))
            fail_msg("'%s': exit %d (expected %d), message '%s' (expected '%s')", args, rc,
                     calls[i].exit_code, out, calls[i].expect);
        assert_false(hn_test_exists(odir));
        assert_int_equal(hn_test_dir_count(full), 1); /* untouched */
    }
    char listing[4096];
    hn_test_run(listing, sizeof listing, "ls %s | grep -c '\\.tmp'", dir);
    assert_string_equal(listing, "0\n");
    /* simulate --format iso-mme names its test after --out: a name that is
     * no test number is refused before the run and the file kept (the run
     * replaced it, then failed advising an option simulate lacks) */
    char spaced[600];
    snprintf(spaced, sizeof spaced, "%s/a b.csv", dir);
    hn_test_write(spaced, "old\n");
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --format iso-mme --out '%s'",
                         HN_CLI, spaced);
    if (rc != 2 || !strstr(out, "--format iso-mme names its test after the file, 'a b'") ||
        strstr(out, "simulated"))
        fail_msg("exit %d: %s", rc, out);
    char *kept = hn_test_slurp(spaced);
    assert_string_equal(kept, "old\n");
    free(kept);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_import_sled_frame_channels),
        cmocka_unit_test(test_import_body_fixed_sensor),
        cmocka_unit_test(test_import_body_fixed_at_rest),
        cmocka_unit_test(test_several_candidates_ask_for_the_option),
        cmocka_unit_test(test_absent_channels_taken_as_zero),
        cmocka_unit_test(test_body_fixed_without_rotation),
        cmocka_unit_test(test_bad_calls_leave_no_output),
        cmocka_unit_test(test_export_then_read_gives_the_signals),
        cmocka_unit_test(test_export_a_simulation_run),
        cmocka_unit_test(test_export_keeps_long_values_whole),
        cmocka_unit_test(test_export_text_is_ascii),
        cmocka_unit_test(test_export_bad_calls_leave_no_output),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
