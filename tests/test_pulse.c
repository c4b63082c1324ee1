/* test_pulse.c - the seat test's sled pulses (src/model/pulse.c,
 * models/pulses/, docs/model.md §19.3): each bundled pulse's Δv and peak,
 * found by integrating and sampling its a(t), against its stated numbers and
 * its Δv gate; its v and x against a's integrals; durations by hand; a
 * measured pulse from an input CSV; bad pulse files. */
#include "testutil.h"
#include "io/isomme.h"
#include "model/pulse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define KMH (1.0 / 3.6)

/* Δv, peak and the end position by the trapezoid rule on a fine grid. */
static void integrate(const hn_pulse *p, double t_end, double *dv, double *peak, double *x_end,
                      double *max_v_err, double *max_x_err)
{
    const int n = 200000;
    double h = t_end / n, v = 0.0, x = 0.0, a0, a1;
    *peak = 0.0;
    *max_v_err = *max_x_err = 0.0;
    hn_pulse_eval(p, 0.0, &a0, NULL, NULL);
    for (int i = 1; i <= n; i++) {
        double pv, px;
        hn_pulse_eval(p, i * h, &a1, &pv, &px);
        double v1 = v + 0.5 * (a0 + a1) * h;
        x += 0.5 * (v + v1) * h;
        v = v1;
        *peak = fmax(*peak, a1);
        *max_v_err = fmax(*max_v_err, fabs(pv - v));
        *max_x_err = fmax(*max_x_err, fabs(px - x));
        a0 = a1;
    }
    *dv = v;
    *x_end = x;
}

static void check_pulse(const char *spec, double dv_kmh, double peak_g, double T_ms)
{
    hn_pulse p;
    assert_int_equal(hn_pulse_open(spec, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_true(p.reconstructed); /* every bundled pulse says it is */
    double dv, peak, x, ev, ex;
    integrate(&p, 0.2, &dv, &peak, &x, &ev, &ex);
    print_message("%s: dv %.4f km/h (gate %.1f..%.1f), peak %.3f g, T %.2f ms, x(200 ms) %.4f m\n",
                  spec, dv / KMH, p.gate_dv_mps[0] / KMH, p.gate_dv_mps[1] / KMH, peak / HN_G0,
                  hn_pulse_end(&p) * 1e3, x);
    assert_true(fabs(dv / KMH - dv_kmh) < 1e-4);
    assert_true(dv >= p.gate_dv_mps[0] && dv <= p.gate_dv_mps[1]);
    assert_true(fabs(peak / HN_G0 - peak_g) < 1e-3 * peak_g);
    assert_true(fabs(hn_pulse_end(&p) * 1e3 - T_ms) < 0.05);
    assert_true(ev < 1e-6 && ex < 1e-6); /* v and x are a's integrals */
    double a;
    hn_pulse_eval(&p, -0.01, &a, NULL, NULL); /* nothing before the onset */
    assert_true(a == 0.0);
    hn_pulse_free(&p);
}

static void test_bundled_pulses(void **state)
{
    (void)state;
    /* each bundled pulse lies in its own gates; one that does not is refused */
    static const char *const names[] = {"low", "medium", "high", "volunteer2021"};
    for (int k = 0; k < 4; k++) {
        hn_pulse p;
        assert_int_equal(hn_pulse_open(names[k], HN_SOURCE_DIR "/models", &p), HN_OK);
        if (hn_pulse_check(&p, 0.3) != HN_OK)
            fail_msg("%s: %s", names[k], hn_last_error());
        p.gate_dv_mps[0] = p.delta_v_mps * 1.1, p.gate_dv_mps[1] = p.delta_v_mps * 1.2;
        assert_int_equal(hn_pulse_check(&p, 0.3), HN_ERR_INVALID);
        assert_non_null(strstr(hn_last_error(), "is outside its gate"));
        hn_pulse_free(&p);
    }
    /* T = 2 dv / A: 2 x 4.4444 / 98.0665 = 90.64 ms; 2 x 6.6667 / 127.49 = 104.58 ms */
    check_pulse("medium", 16.0, 10.0, 90.64);
    check_pulse("high", 24.0, 13.0, 104.58);
    /* trapezoid: T = dv / A + (r + f) / 2 = 4.4444 / 53.937 + 0.020 = 102.40 ms */
    check_pulse("low", 16.0, 5.5, 102.40);
    /* mean 2.1 g: peak 4.2 g, T = dv / mean = 1.8889 / 20.594 = 91.72 ms */
    check_pulse("volunteer2021", 6.8, 4.2, 91.72);
}

static void test_pulse_from_csv(void **state)
{
    (void)state;
    char dir[PATH_MAX], path[PATH_MAX + 16];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/pulse.csv", dir);
    /* a triangle, 0 -> 100 m/s² at 40 ms -> 0 at 100 ms: dv = 5 m/s */
    hn_test_write(path, "time_ms,sled_ax_mps2\n0,0\n40,100\n100,0\n");
    hn_pulse p;
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    double a, v, x;
    hn_pulse_eval(&p, 0.02, &a, &v, &x);
    assert_true(fabs(a - 50.0) < 1e-12 && fabs(v - 0.5) < 1e-12);
    assert_true(fabs(x - 2500.0 * 8e-6 / 6.0) < 1e-12); /* x = j t³/6, j = 2500 m/s³ */
    hn_pulse_eval(&p, 0.3, &a, &v, &x);
    assert_true(a == 0.0 && fabs(v - 5.0) < 1e-12);
    assert_true(fabs(hn_pulse_peak(&p) - 100.0) < 1e-12 && fabs(p.delta_v_mps - 5.0) < 1e-12);
    /* a measured pulse covers a run to its last sample, not beyond (after
     * it nothing was measured: not taken as 0 quietly); its last sample is
     * its value there, not 0 */
    assert_int_equal(hn_pulse_check(&p, 0.100), HN_OK);
    assert_int_equal(hn_pulse_check(&p, 0.150), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "the sled acceleration ends at 100.0 ms, before the "
                                            "run's 150 ms (--duration-ms)"));
    hn_pulse_free(&p);
    hn_test_write(path, "time_ms,sled_ax_mps2\n0,0\n40,100\n60,80\n");
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    hn_pulse_eval(&p, 0.060, &a, NULL, NULL);
    assert_true(a == 80.0);
    hn_pulse_free(&p);
    hn_test_write(path, "time_ms,t1_ax_mps2\n0,0\n40,100\n");
    assert_int_not_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_non_null(strstr(hn_last_error(), "sled_ax_mps2"));
    /* a pulse in mm/s² (or one spike) is refused as an input is, its line
     * named, when the file is read: it ran the whole settling and failed at
     * the onset with a message about the model and T1's velocity */
    hn_test_write(path, "# in mm/s²\ntime_ms,sled_ax_mps2\n0,0\n40,98066.5\n100,0\n");
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_ERR_INVALID);
    print_message("  %s\n", hn_last_error());
    assert_non_null(strstr(hn_last_error(), "pulse.csv:4: sample 2 (time_ms 40): the sled "
                                            "acceleration 98066.5 m/s² is beyond the plausible "
                                            "±2000 m/s²"));
    hn_test_write(path, "time_ms,sled_ax_mps2\n0,0\n40,2000\n100,0\n"); /* the limit itself */
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    hn_pulse_free(&p);
    /* a column in other units is named with the expected one (it read
     * "missing column 'time_ms'") */
    const char *units[][2] = {
        {"time_s,sled_ax_mps2\n0,0\n0.04,100\n0.1,0\n",
         "column 1: 'time_s' has units 's'; expected time_ms (a pulse file's columns"},
        {"time_ms,sled_ax_g\n0,0\n40,10\n100,0\n",
         "column 2: 'sled_ax_g' has units 'g'; expected sled_ax_mps2"}};
    for (int k = 0; k < 2; k++) {
        hn_test_write(path, units[k][0]);
        assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_ERR_INVALID);
        if (!strstr(hn_last_error(), units[k][1]))
            fail_msg("expected '%s' in: %s", units[k][1], hn_last_error());
    }
    hn_test_rmdir(dir);
}

/* An ISO-MME test written here (io/isomme.h): a sled x acceleration in g
 * with 10 ms of pre-trigger noise, a triangle 0 -> 10 g at 40 ms -> 0 at
 * 100 ms sampled every 1 ms (exact at its knots), and a T1 channel the
 * pulse must not take; dv = 10 g x 0.1 s / 2 = 4.903325 m/s. */
static void write_mme_scaled(const char *dir, const char *sled_code, double t0_s, double scale);
static void write_mme(const char *dir, const char *sled_code, double t0_s)
{
    write_mme_scaled(dir, sled_code, t0_s, 1.0);
}

/* The same with the triangle times scale. */
static void write_mme_scaled(const char *dir, const char *sled_code, double t0_s, double scale)
{
    enum { N = 131 };
    double sled[N], t1[N];
    for (int i = 0; i < N; i++) {
        double t = t0_s + i * 1e-3;
        sled[i] = t < -1e-12 ? 0.3 * ((i % 2) ? 1 : -1) /* pre-trigger noise, dropped */
                : t <= 0.04  ? scale * 10.0 * t / 0.04
                : t <= 0.1   ? scale * 10.0 * (0.1 - t) / 0.06
                             : 0.0;
        t1[i] = 50.0;
    }
    hn_mme_test *t = NULL;
    assert_int_equal(hn_mme_new("SLED1", &t), HN_OK);
    assert_int_equal(
        hn_mme_add_channel(t, "10THSP0100THACXA", "T1 x", "g", t0_s, 1e-3, N, t1, NULL), HN_OK);
    assert_int_equal(hn_mme_add_channel(t, sled_code, "sled x", "g", t0_s, 1e-3, N, sled, NULL),
                     HN_OK);
    if (hn_mme_write(t, dir) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_mme_free(t);
}

static void test_pulse_from_iso_mme(void **state)
{
    (void)state;
    char dir[PATH_MAX], test[PATH_MAX + 16], mme[PATH_MAX + 32];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(test, sizeof test, "%s/SLED1", dir);
    write_mme(test, "S0SLED000000ACX0", -0.010);
    hn_pulse p;
    /* the folder, as --pulse takes it */
    if (hn_pulse_open(test, HN_SOURCE_DIR "/models", &p) != HN_OK)
        fail_msg("%s", hn_last_error());
    double a, v, x;
    hn_pulse_eval(&p, 0.0, &a, &v, &x);
    assert_true(a == 0.0 && v == 0.0 && x == 0.0); /* pre-trigger samples dropped */
    hn_pulse_eval(&p, 0.02, &a, &v, &x);
    assert_true(fabs(a - 5.0 * HN_G0) < 1e-9 && fabs(v - 0.5 * 5.0 * HN_G0 * 0.02) < 1e-9);
    hn_pulse_eval(&p, 0.2, &a, &v, &x);
    print_message("ISO-MME pulse: peak %.6f m/s2, dv %.9f m/s (expected %.9f), end %.1f ms\n",
                  hn_pulse_peak(&p), v, 0.5 * 10.0 * HN_G0 * 0.1, hn_pulse_end(&p) * 1e3);
    assert_true(a == 0.0 && fabs(v - 0.5 * 10.0 * HN_G0 * 0.1) < 1e-9);
    assert_true(fabs(hn_pulse_peak(&p) - 10.0 * HN_G0) < 1e-9);
    assert_non_null(strstr(p.protocol, "S0SLED000000ACX0"));
    hn_pulse_free(&p);
    /* the .mme file itself */
    snprintf(mme, sizeof mme, "%s/SLED1.mme", test);
    assert_int_equal(hn_pulse_open(mme, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_true(fabs(p.delta_v_mps - 0.5 * 10.0 * HN_G0 * 0.1) < 1e-9);
    hn_pulse_free(&p);
    /* no sled channel: refused, naming the code looked for */
    snprintf(test, sizeof test, "%s/NOSLED", dir);
    write_mme(test, "10HEAD0000THACXA", -0.010);
    assert_int_equal(hn_pulse_open(test, HN_SOURCE_DIR "/models", &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "no sled x acceleration channel"));
    assert_non_null(strstr(hn_last_error(), HN_PULSE_MME_SLED_CODE));
    /* a record that starts after the onset: refused */
    snprintf(test, sizeof test, "%s/LATE", dir);
    write_mme(test, "S0SLED000000ACX0", 0.005);
    assert_int_equal(hn_pulse_open(test, HN_SOURCE_DIR "/models", &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "expected samples from the onset"));
    /* a test whose Title says it is synthetic is so named (it read
     * "measured", though import-mme's CSV of it said SYNTHETIC) */
    snprintf(test, sizeof test, "%s/SYN", dir);
    write_mme(test, "S0SLED000000ACX0", -0.010);
    char mmef[PATH_MAX + 32];
    snprintf(mmef, sizeof mmef, "%s/SLED1.mme", test);
    hn_test_write(mmef, "Title                       :a SYNTHETIC sled pulse\n");
    if (hn_pulse_open(test, HN_SOURCE_DIR "/models", &p) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(p.synthetic, 1);
    assert_string_equal(p.name, "synthetic");
    assert_non_null(strstr(p.protocol, "SYNTHETIC: its Title or Comments say so"));
    hn_pulse_free(&p);
    /* a sample beyond the plausible: named by its line, its number and
     * time in the channel file (it counted from t = 0 and named no line).
     * 300 g at 40 ms (10 pre-trigger samples, t = 0 the 11th); the
     * first above 2000 m/s² (20.4 g) is at 28 ms, sample 39 */
    snprintf(test, sizeof test, "%s/HARD", dir);
    write_mme_scaled(test, "S0SLED000000ACX0", -0.010, 30.0);
    assert_int_equal(hn_pulse_open(test, HN_SOURCE_DIR "/models", &p), HN_ERR_INVALID);
    print_message("  %s\n", hn_last_error());
    char chn[PATH_MAX + 64];
    snprintf(chn, sizeof chn, "%s/Channel/SLED1.002", test);
    char *ch = hn_test_slurp(chn); /* the first sample's line: the first without ':' */
    int first_sample_line = 1;
    for (const char *q = ch; *q && memchr(q, ':', strcspn(q, "\n")); q = strchr(q, '\n') + 1)
        first_sample_line++;
    free(ch);
    char want[PATH_MAX + 160];
    snprintf(want, sizeof want, "%s:%d: sample 39 (time_ms 28): the sled acceleration", chn,
             first_sample_line + 38);
    if (!strstr(hn_last_error(), want))
        fail_msg("expected '%s' in: %s", want, hn_last_error());
    /* a folder without a test */
    assert_int_not_equal(hn_pulse_open(dir, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_non_null(strstr(hn_last_error(), "expected one ISO-MME test file"));
    hn_test_rmdir(dir);
}

/* A pulse whose velocity change over the run is not forward is refused (a
 * negated medium pulse ran backwards, a very good seat, in silence); the
 * summary says what a pulse does; a .yml file is a pulse file. */
static void test_pulse_sign_and_summary(void **state)
{
    (void)state;
    char dir[PATH_MAX], path[PATH_MAX + 16], yml[PATH_MAX + 16];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/backwards.csv", dir);
    hn_test_write(path, "time_ms,sled_ax_mps2\n0,0\n40,-100\n100,0\n");
    hn_pulse p;
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_int_equal(hn_pulse_check(&p, 0.1), HN_ERR_INVALID);
    if (!strstr(hn_last_error(), "the sled's velocity change over the run is -18.00 km/h: a rear "
                                 "impact's pulse accelerates the sled forward"))
        fail_msg("%s", hn_last_error());
    hn_pulse_free(&p);
    snprintf(path, sizeof path, "%s/forward.csv", dir);
    hn_test_write(path, "time_ms,sled_ax_mps2\n0,0\n40,100\n100,0\n");
    assert_int_equal(hn_pulse_open(path, HN_SOURCE_DIR "/models", &p), HN_OK);
    assert_int_equal(hn_pulse_check(&p, 0.1), HN_OK);
    char text[96];
    assert_string_equal(hn_pulse_summary(&p, text, sizeof text),
                        "Δv 18.00 km/h, peak 10.20 g, 100.0 ms");
    hn_pulse_free(&p);
    snprintf(yml, sizeof yml, "%s/medium.yml", dir);
    char *med = hn_test_slurp(HN_SOURCE_DIR "/models/pulses/euroncap_medium.yaml");
    hn_test_write(yml, med);
    free(med);
    if (hn_pulse_open(yml, HN_SOURCE_DIR "/models", &p) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_string_equal(p.name, "euroncap_medium");
    hn_pulse_free(&p);
    hn_test_rmdir(dir);
}

static void test_bad_pulse_files(void **state)
{
    (void)state;
    char dir[PATH_MAX], path[PATH_MAX + 16];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/p.yaml", dir);
    hn_pulse p;
    hn_test_write(path, "name: x\nprotocol: y\nreconstructed: true\nshape: sin2\n"
                        "delta_v_kmh: 16 # P\npeak_g: 10 # E\nmean_g: 5 # E\n");
    assert_int_equal(hn_pulse_load(path, &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "exactly one of peak_g, mean_g"));
    hn_test_write(path, "name: x\nprotocol: y\nreconstructed: true\nshape: sin2\n"
                        "delta_v_kmh: 16\npeak_g: 10 # E\n");
    assert_int_equal(hn_pulse_load(path, &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "p.yaml:5: delta_v_kmh: expected a '# P'"));
    hn_test_write(path, "name: x\nprotocol: y\nreconstructed: true\nshape: halfsine\n"
                        "delta_v_kmh: 16 # P\npeak_g: 10 # E\n");
    assert_int_equal(hn_pulse_load(path, &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "p.yaml:4: shape: expected 'sin2' or 'trapezoid'"));
    hn_test_write(path, "name: x\nprotocol: y\nreconstructed: true\nshape: trapezoid\n"
                        "delta_v_kmh: 16 # P\npeak_g: 10 # E\nrise_ms: 80 # E\nfall_ms: 80 # E\n");
    assert_int_equal(hn_pulse_load(path, &p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "rise_ms + fall_ms exceed the duration"));
    hn_test_rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_pulses),         cmocka_unit_test(test_pulse_from_csv),
        cmocka_unit_test(test_pulse_from_iso_mme),     cmocka_unit_test(test_bad_pulse_files),
        cmocka_unit_test(test_pulse_sign_and_summary),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
