/* test_cli_validation.c - `headneck filter`, `score` and `digitised` on small files. */
#include "testutil.h"
#include "io/csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[8192];

static void path_of(char *p, size_t n, const char *name) { snprintf(p, n, "%s/%s", dir, name); }

static void test_filter(void **state)
{
    (void)state;
    char in[512], res[512];
    path_of(in, sizeof in, "sig.csv");
    path_of(res, sizeof res, "sig_f.csv");
    FILE *fp = fopen(in, "w");
    fprintf(fp, "# model: hand\n# synthetic: yes\ntime_ms,a_mps2,b_mps2\n");
    for (int i = 0; i < 300; i++)
        fprintf(fp, "%d,2.5,%g\n", i, i % 2 ? 1.0 : -1.0); /* DC, and a 500 Hz square wave */
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, in, res), 0);
    char *text = hn_test_read_text(res);
    assert_non_null(text);
    /* the input's comments carried over (what a later command reads from
     * them: model, synthetic, intercepts), then what filter did */
    char want[700];
    snprintf(want, sizeof want,
             "# model: hand\n# synthetic: yes\n# CFC 60 filtered (SAE J211-1, forward-backward "
             "Butterworth) from %s: every column but time_ms, whatever its name says\n"
             "time_ms,a_mps2,b_mps2\n",
             in);
    assert_int_equal(strncmp(text, want, strlen(want)), 0);
    /* row 150: DC passes (gain 1); the Nyquist-rate alternation is removed
     * (the bilinear filter has a double zero at fs/2) */
    char *row = strstr(text, "\n150,");
    assert_non_null(row);
    double t, a, b;
    assert_int_equal(sscanf(row + 1, "%lf,%lf,%lf", &t, &a, &b), 3);
    assert_near(a, 2.5, 1e-9);
    assert_near(b, 0, 1e-6);

    /* errors: exit 2 for usage, 1 for bad input; no output, no temporary file */
    int before = hn_test_dir_count(dir);
    char bad[512];
    path_of(bad, sizeof bad, "bad_out.csv");
    assert_int_equal(hn_test_run(out, sizeof out, "%s filter --cfc 100 %s %s", HN_CLI, in, bad), 2);
    assert_non_null(strstr(out, "--cfc"));
    char notime[512];
    path_of(notime, sizeof notime, "notime.csv");
    hn_test_write(notime, "t_s,a\n0,1\n1,2\n");
    assert_int_equal(hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, notime, bad),
                     1);
    assert_non_null(strstr(out, "time_ms"));
    char shortf[512];
    path_of(shortf, sizeof shortf, "short.csv");
    hn_test_write(shortf, "time_ms,a\n0,1\n1,2\n2,3\n");
    assert_int_equal(hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, shortf, bad),
                     1);
    assert_non_null(strstr(out, "samples"));
    /* a gap (48 ms missing) is named where it is, not at the first row */
    char gap[512];
    path_of(gap, sizeof gap, "gap.csv");
    fp = fopen(gap, "w");
    fprintf(fp, "time_ms,a\n");
    for (int i = 0; i < 100; i++)
        if (i != 48)
            fprintf(fp, "%d,1\n", i);
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, gap, bad), 1);
    if (!strstr(out, "not uniformly sampled (step 2 ms before data row 49, time_ms 49; the first "
                     "step 1 ms)"))
        fail_msg("%s", out);
    assert_false(hn_test_exists(bad));
    assert_int_equal(hn_test_dir_count(dir), before + 3); /* only the three inputs written above */
    free(text);
}

static void test_score(void **state)
{
    (void)state;
    char sim[512], cor[512], json[512];
    path_of(sim, sizeof sim, "sim.csv");
    path_of(cor, sizeof cor, "cor.csv");
    path_of(json, sizeof json, "score.json");
    /* 0..20 ms; head_x = t (mm), corridor [0, 10]: above it after 10 ms,
     * max |e| = 20 − 10 = 10 mm; head_z = 0 inside [−1, 1] */
    FILE *fp = fopen(sim, "w");
    fprintf(fp, "time_ms,head_x_mm,head_z_mm,t1_ax_mps2,oc_ax_mps2,upper_neck_fx_cfc1000_N,"
                "upper_neck_my_cfc600_Nm\n");
    for (int i = 0; i <= 20; i++)
        fprintf(fp, "%d,%d,0,0,0,%g,%g\n", i, i, i == 5 ? 845.0 : 0.0, i == 5 ? 88.1 : 0.0);
    fclose(fp);
    fp = fopen(cor, "w");
    fprintf(
        fp,
        "time_ms,head_x_mm_lo,head_x_mm_hi,head_z_mm_lo,head_z_mm_hi\n0,0,10,-1,1\n30,0,10,-1,1\n");
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out, "%s score --sim %s --corridors %s --json %s",
                                 HN_CLI, sim, cor, json),
                     0);
    assert_non_null(strstr(out, "head_x_mm"));
    char *text = hn_test_read_text(json);
    assert_non_null(text);
    assert_non_null(strstr(text, "\"head_x_mm\": 10"));
    assert_non_null(strstr(text, "\"head_z_mm\": 0"));
    assert_non_null(strstr(text, "\"units\""));
    assert_non_null(strstr(text, "\"eps_R\": null")); /* no angle channels */
    /* ε_T = √(Σ_{t=11}^{20} (t − 10)²)/20 = √385/20 = 0.981071 */
    assert_non_null(strstr(text, "\"eps_T\": 0.981071"));
    /* 21 rows at 1 ms are too few for CFC 60 (26 needed): NIC is null with a note */
    assert_non_null(strstr(text, "\"NIC_max\": null"));
    assert_non_null(strstr(text, "NIC not computed"));
    /* a CSV that names no intercepts: Schmitt's male ones, and it says so */
    assert_non_null(strstr(text, "\"Nkm_max\": 2")); /* 845/845 + 88.1/88.1 */
    assert_non_null(strstr(text, "\"Nkm_quadrant\": \"NFA\""));
    assert_non_null(strstr(text, "the CSV names no intercepts"));
    assert_non_null(strstr(text, "\"grade\""));
    /* T's default as score takes it: 20 ms here, the run, not the corridors' 30 */
    assert_non_null(strstr(text, "\"T_ms\": 20,"));
    /* what was scored: the CSV (its header names no run here) and the
     * corridors (score --json named neither) */
    char want[1400];
    snprintf(want, sizeof want,
             "\"scored\": {\"sim\": \"%s\"},\n  \"corridors\": {\n    \"path\": \"%s\",", sim, cor);
    if (!strstr(text, want))
        fail_msg("expected %s in:\n%s", want, text);
    free(text);
    /* a corridor channel in other units: refused, named (it said only that
     * no corridor channel is a column) */
    char cm[512];
    path_of(cm, sizeof cm, "sim_cm.csv");
    assert_int_equal(hn_test_run(out, sizeof out, "sed 's/head_x_mm/head_x_cm/' %s > %s", sim, cm),
                     0);
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s score --sim %s --corridors %s", HN_CLI, cm, cor), 1);
    assert_non_null(strstr(out, "sim_cm.csv: column 2: channel 'head_x_cm' has units 'cm'; "
                                "expected head_x_mm"));
    /* a CSV that names them (as simulations write them): 845/422.5 + 88.1/44.05 = 4 */
    char sim2[512], json3[512];
    path_of(sim2, sizeof sim2, "sim2.csv");
    path_of(json3, sizeof json3, "score3.json");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "(echo '# nkm_intercepts_N_Nm: 422.5,44.05,23.75'; echo "
                                 "'# nkm_intercepts_tag: D'; echo '# nkm_intercepts_source: "
                                 "halved'; cat %s) > %s && %s score --sim %s --corridors %s "
                                 "--json %s",
                                 sim, sim2, HN_CLI, sim2, cor, json3),
                     0);
    text = hn_test_read_text(json3);
    assert_non_null(text);
    assert_non_null(strstr(text, "\"Nkm_max\": 4"));
    assert_non_null(strstr(text, "\"shear_N\": 422.5"));
    assert_non_null(strstr(text, "\"tag\": \"D\", \"source\": \"halved\""));

    /* a corridor that ends before the requested T: exit 1, message names the channel */
    char json2[512];
    path_of(json2, sizeof json2, "score2.json");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s score --sim %s --corridors %s --T-ms 40 --json %s", HN_CLI,
                                 sim, cor, json2),
                     1);
    assert_non_null(strstr(out, "exceeds"));
    fp = fopen(cor, "w");
    fprintf(fp, "time_ms,head_x_mm_lo,head_x_mm_hi\n0,0,10\n8,0,10\n");
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s score --sim %s --corridors %s --T-ms 15 --json %s", HN_CLI,
                                 sim, cor, json2),
                     1);
    assert_non_null(strstr(out, "head_x_mm"));
    assert_non_null(strstr(out, "cor.csv"));
    assert_false(hn_test_exists(json2));
    /* --source on a table of corridors (no sources): refused, not ignored */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s score --sim %s --corridors %s --source Humm --json %s", HN_CLI,
                                 sim, cor, json2),
                     2);
    assert_non_null(strstr(out, "--source Humm: "));
    assert_non_null(strstr(out, "is a table of corridors"));
    assert_false(hn_test_exists(json2));
    /* corridors of channels the CSV does not have: nothing scored is an error, no JSON */
    fp = fopen(cor, "w");
    fprintf(fp, "time_ms,c2c3_deg_lo,c2c3_deg_hi\n0,0,10\n30,0,10\n");
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out, "%s score --sim %s --corridors %s --json %s",
                                 HN_CLI, sim, cor, json2),
                     1);
    assert_non_null(strstr(out, "none of the corridor channels of"));
    assert_non_null(strstr(out, "(c2c3_deg) is a column of it: nothing to score"));
    assert_false(hn_test_exists(json2));
    assert_int_equal(hn_test_run(out, sizeof out, "%s score --sim %s", HN_CLI, sim), 2);
    free(text);
}

/* The quintic step of docs/model.md §7, 25 mm over 140 ms: x'' at 35 ms (τ = 1/4) is
 * 25/140²·(60/4 − 180/16 + 120/64) = 7.1747e-3 mm/ms² = 7.1747 m/s². */
static void test_digitised(void **state)
{
    (void)state;
    char x[512], z[512], th[512], sled[512], res[512];
    path_of(x, sizeof x, "t1x.csv");
    path_of(z, sizeof z, "t1z.csv");
    path_of(th, sizeof th, "t1th.csv");
    path_of(sled, sizeof sled, "sled.csv");
    path_of(res, sizeof res, "input.csv");
    FILE *fx = fopen(x, "w"), *fz = fopen(z, "w"), *ft = fopen(th, "w");
    fprintf(fx, "x,y\n");
    for (int i = 70; i >= 0; i--) { /* written backwards: the reader sorts */
        double u = 2.0 * i / 140.0;
        fprintf(fx, "%g,%.12g\n", 2.0 * i, 25 * (10 * pow(u, 3) - 15 * pow(u, 4) + 6 * pow(u, 5)));
        fprintf(fz, "%g,0\n", 2.0 * i);
        fprintf(ft, "%g,%.12g\n", 2.0 * i,
                0.5 * (2.0 * i) * (2.0 * i) * 1e-3); /* θ'' = 1e-3 deg/ms² */
    }
    fclose(fx), fclose(fz), fclose(ft);
    hn_test_write(sled, "time_ms,sled_ax_mps2\n0,10\n200,10\n");
    assert_int_equal(
        hn_test_run(out, sizeof out,
                    "%s digitised %s %s %s --sled %s --out %s --dt-ms 0.5 --t1-point origin",
                    HN_CLI, x, z, th, sled, res),
        0);
    char *text = hn_test_read_text(res);
    assert_non_null(text);
    assert_non_null(strstr(text, "# T1 input made by 'headneck digitised'"));
    assert_non_null(strstr(text, "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2"));
    char *row = strstr(text, "\n35,");
    assert_non_null(row);
    double t, sax, ax, az, al;
    assert_int_equal(sscanf(row + 1, "%lf,%lf,%lf,%lf,%lf", &t, &sax, &ax, &az, &al), 5);
    assert_near(sax, 10, 1e-12);
    assert_near(ax, 10 + 7.1747, 0.05 * 7.1747);
    assert_near(az, 0, 1e-9);
    /* 1e-3 deg/ms² = 1e-3·(π/180)·1e6 rad/s² = 17.4533 rad/s² */
    assert_near(al, 17.4533, 0.01 * 17.4533);
    /* without --sled: usage error, nothing written */
    char res2[512];
    path_of(res2, sizeof res2, "input2.csv");
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s digitised %s %s %s --out %s", HN_CLI, x, z, th, res2), 2);
    assert_non_null(strstr(out, "--sled"));
    /* a NaN in a curve: exit 1 naming the file and line */
    char bad[512];
    path_of(bad, sizeof bad, "badx.csv");
    hn_test_write(bad, "0,0\n1,nan\n2,1\n");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s --t1-point origin",
                                 HN_CLI, bad, z, th, sled, res2),
                     1);
    assert_non_null(strstr(out, "badx.csv:2"));
    assert_false(hn_test_exists(res2));
    /* curves of T1's centre (the default) need the accelerometer origin */
    assert_int_equal(hn_test_run(out, sizeof out, "%s digitised %s %s %s --sled %s --out %s",
                                 HN_CLI, x, z, th, sled, res2),
                     2);
    assert_non_null(strstr(out, "--model"));
    assert_false(hn_test_exists(res2));
    free(text);
}

/* The synthetic T1 motion of docs/model.md §7 in the sled frame S: the centre moves
 * x = -25 mm, z = -15 mm (z down; +15 mm up in the model frame) while T1
 * turns +20 deg (extension), each times the quintic smooth step over
 * 20 .. 160 ms. u(t) and its time derivatives (per ms). */
static void step(double t, double *s, double *ds, double *dds)
{
    double u = (t - 20) / 140;
    if (u <= 0 || u >= 1) {
        *s = u <= 0 ? 0 : 1;
        *ds = *dds = 0;
        return;
    }
    *s = u * u * u * (10 - 15 * u + 6 * u * u);
    *ds = 30 * u * u * (1 - u) * (1 - u) / 140;
    *dds = 60 * u * (1 - u) * (1 - 2 * u) / (140.0 * 140);
}

/* Read input.csv rows (time, sled, ax, az, alpha) into arrays; returns the count. */
static int read_rows(const char *path, double (*row)[5], int max)
{
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    char line[512];
    int n = 0;
    while (fgets(line, sizeof line, fp) && n < max)
        if (line[0] != '#' && line[0] != 't' &&
            sscanf(line, "%lf,%lf,%lf,%lf,%lf", &row[n][0], &row[n][1], &row[n][2], &row[n][3],
                   &row[n][4]) == 5)
            n++;
    fclose(fp);
    return n;
}

static void test_digitised_t1_centre(void **state)
{
    (void)state;
    char x[512], z[512], th[512], sled[512], rc[512], ro[512], rm[512];
    path_of(x, sizeof x, "cx.csv");
    path_of(z, sizeof z, "cz.csv");
    path_of(th, sizeof th, "cth.csv");
    path_of(sled, sizeof sled, "sled0.csv");
    path_of(rc, sizeof rc, "in_centre.csv");
    path_of(ro, sizeof ro, "in_origin.csv");
    path_of(rm, sizeof rm, "in_model.csv");
    FILE *fx = fopen(x, "w"), *fz = fopen(z, "w"), *ft = fopen(th, "w");
    for (int i = 0; i <= 250; i++) { /* every 1 ms, as digitised points */
        double s, ds, dds;
        step(i, &s, &ds, &dds);
        fprintf(fx, "%d,%.12g\n", i, -25 * s);
        fprintf(fz, "%d,%.12g\n", i, -15 * s);
        fprintf(ft, "%d,%.12g\n", i, 20 * s);
    }
    fclose(fx), fclose(fz), fclose(ft);
    hn_test_write(sled, "time_ms,sled_ax_mps2\n0,0\n300,0\n");
    const char *common = "--dt-ms 0.5 --cfc 0 --duration-ms 240";
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s %s --origin-mm -60,10",
                                 HN_CLI, x, z, th, sled, rc, common),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s %s --t1-point origin",
                                 HN_CLI, x, z, th, sled, ro, common),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s %s --model "
                                 "%s/models/female35.yaml",
                                 HN_CLI, x, z, th, sled, rm, common, HN_SOURCE_DIR),
                     0);
    static double c[600][5], o[600][5], m[600][5];
    int n = read_rows(rc, c, 600);
    assert_int_equal(n, 481);
    assert_int_equal(read_rows(ro, o, 600), n);
    assert_int_equal(read_rows(rm, m, 600), n);
    /* 1. centre mode: the origin's acceleration, against the analytic rigid
     * motion (model frame M: x_M = x_S, z_M = -z_S, theta_M = -theta_S) */
    const double px = -0.060, pz = 0.010, D = M_PI / 180;
    double err = 0, peak = 0, err_a = 0, peak_a = 0;
    for (int i = 0; i < n; i++) {
        double t = c[i][0], s, ds, dds;
        step(t, &s, &ds, &dds);
        double th_m = -20 * D * s, om = -20 * D * ds * 1e3, al = -20 * D * dds * 1e6;
        double acx = -25e-3 * dds * 1e6, acz = 15e-3 * dds * 1e6; /* centre, M, m/s² */
        double r[2] = {px * cos(th_m) + pz * sin(th_m), -px * sin(th_m) + pz * cos(th_m)};
        double ax = acx + al * r[1] - om * om * r[0], az = acz - al * r[0] - om * om * r[1];
        err = fmax(err, fmax(fabs(c[i][2] - ax), fabs(c[i][3] - (-az))));
        peak = fmax(peak, fmax(fabs(ax), fabs(az)));
        err_a = fmax(err_a, fabs(c[i][4] - (-al)));
        peak_a = fmax(peak_a, fabs(al));
        assert_true(m[i][2] == c[i][2] && m[i][3] == c[i][3]); /* the model file's origin */
    }
    print_message("  centre -> origin: max error %.3g of peak %.3g m/s^2; alpha %.3g of %.3g "
                  "rad/s^2\n",
                  err, peak, err_a, peak_a);
    assert_true(err < 0.03 * peak);
    assert_true(err_a < 0.03 * peak_a);
    /* 2. the two readings of the same curves differ by the rigid-body term:
     * integrated twice (trapezoid, from rest) it is r(t) - r(0), whose size
     * after a 20 deg turn is 2 |p| sin(10 deg) = 21.1 mm */
    double v[2] = {0, 0}, d[2] = {0, 0}, dt = 0.5e-3;
    for (int i = 1; i < n; i++)
        for (int k = 0; k < 2; k++) {
            double a0 = c[i - 1][2 + k] - o[i - 1][2 + k], a1 = c[i][2 + k] - o[i][2 + k];
            double v1 = v[k] + 0.5 * dt * (a0 + a1);
            d[k] += 0.5 * dt * (v[k] + v1);
            v[k] = v1;
        }
    double th_end = -20 * D; /* M */
    double want[2] = {px * cos(th_end) + pz * sin(th_end) - px,
                      -(-px * sin(th_end) + pz * cos(th_end) - pz)}; /* in S: z down */
    double size = hypot(d[0], d[1]) * 1e3;
    print_message("  origin - centre displacement after the 20 deg turn: (%.2f, %.2f) mm, "
                  "|.| = %.2f mm (rigid body: (%.2f, %.2f) mm, %.2f mm)\n",
                  d[0] * 1e3, d[1] * 1e3, size, want[0] * 1e3, want[1] * 1e3,
                  2 * hypot(px, pz) * sin(10 * D) * 1e3);
    assert_near(d[0], want[0], 0.3e-3);
    assert_near(d[1], want[1], 0.3e-3);
    assert_near(size, 2 * hypot(px, pz) * sin(10 * D) * 1e3, 0.3);
}

/* --smooth gcv on noisy centre curves: the input stays near the clean one. */
static void test_digitised_smoothing(void **state)
{
    (void)state;
    char x[512], z[512], th[512], sled[512], rs[512], rn[512], rc[512];
    path_of(x, sizeof x, "nx.csv");
    path_of(z, sizeof z, "nz.csv");
    path_of(th, sizeof th, "nth.csv");
    path_of(sled, sizeof sled, "sled1.csv");
    path_of(rs, sizeof rs, "in_smooth.csv");
    path_of(rn, sizeof rn, "in_noisy.csv");
    path_of(rc, sizeof rc, "in_clean.csv");
    char cx[512], cz[512], cth[512];
    path_of(cx, sizeof cx, "clx.csv");
    path_of(cz, sizeof cz, "clz.csv");
    path_of(cth, sizeof cth, "clth.csv");
    FILE *f[6] = {fopen(x, "w"),  fopen(z, "w"),  fopen(th, "w"),
                  fopen(cx, "w"), fopen(cz, "w"), fopen(cth, "w")};
    unsigned long long seed = 99;
    for (int i = 0; i <= 250; i += 2) {
        double s, ds, dds, e[3];
        step(i, &s, &ds, &dds);
        for (int k = 0; k < 3; k++) { /* uniform noise of +-0.5 mm, +-0.2 deg */
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            e[k] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * (k < 2 ? 1.0 : 0.4);
        }
        fprintf(f[0], "%d,%.9g\n", i, -25 * s + e[0]);
        fprintf(f[1], "%d,%.9g\n", i, -15 * s + e[1]);
        fprintf(f[2], "%d,%.9g\n", i, 20 * s + e[2]);
        fprintf(f[3], "%d,%.12g\n", i, -25 * s);
        fprintf(f[4], "%d,%.12g\n", i, -15 * s);
        fprintf(f[5], "%d,%.12g\n", i, 20 * s);
    }
    for (int k = 0; k < 6; k++)
        fclose(f[k]);
    hn_test_write(sled, "time_ms,sled_ax_mps2\n0,0\n300,0\n");
    const char *common = "--dt-ms 0.5 --duration-ms 240 --origin-mm -60,10";
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s %s --smooth gcv", HN_CLI,
                                 x, z, th, sled, rs, common),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s digitised %s %s %s --sled %s --out %s %s",
                                 HN_CLI, x, z, th, sled, rn, common),
                     0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s digitised %s %s %s --sled %s --out %s %s",
                                 HN_CLI, cx, cz, cth, sled, rc, common),
                     0);
    char *text = hn_test_slurp(rs);
    assert_non_null(strstr(text, "by GCV"));
    /* the smoothing spline's natural ends are said: its acceleration is 0 at
     * the first and last points (they were not, in the file or the docs) */
    assert_non_null(strstr(text, "natural ends: its second derivative, the acceleration relative "
                                 "to the sled, is 0 at the first and last points (0, 250 ms)"));
    free(text);
    /* without --duration-ms the input runs 1 ms past the curves' 250 ms,
     * extrapolated, and says so (it did not) */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s --dt-ms 0.5 "
                                 "--origin-mm -60,10",
                                 HN_CLI, cx, cz, cth, sled, rn),
                     0);
    text = hn_test_slurp(rn);
    assert_non_null(strstr(text, "# the input ends at 251 ms, 1 ms past the curves' last common "
                                 "point (250 ms): extrapolated"));
    free(text);
    assert_int_equal(hn_test_run(out, sizeof out, "%s digitised %s %s %s --sled %s --out %s %s",
                                 HN_CLI, x, z, th, sled, rn, common),
                     0);
    static double a[600][5], b[600][5], c[600][5];
    int n = read_rows(rs, a, 600);
    assert_int_equal(read_rows(rn, b, 600), n);
    assert_int_equal(read_rows(rc, c, 600), n);
    double es = 0, en = 0, peak = 0;
    for (int i = 0; i < n; i++)
        for (int k = 2; k <= 3; k++) {
            es = fmax(es, fabs(a[i][k] - c[i][k]));
            en = fmax(en, fabs(b[i][k] - c[i][k]));
            peak = fmax(peak, fabs(c[i][k]));
        }
    print_message("  noisy curves (CFC 60): max error %.3g m/s^2 smoothed by GCV, %.3g "
                  "interpolated (peak %.3g)\n",
                  es, en, peak);
    assert_true(es < 0.5 * en);
    assert_true(es < 0.5 * peak);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --out %s %s "
                                 "--smooth -3",
                                 HN_CLI, x, z, th, sled, rs, common),
                     2);
}

/* T1 digitised as fixed to a sled on the JARI load case's rails, 10° below
 * the horizontal toward the rear, its acceleration given in sled-frame axes
 * (x and z): the run keeps T1 on the sled (it drifted 7 mm when the input's
 * along-the-rails column took x alone, cos 10° of the pulse). */
static void test_digitised_inclined_sled(void **state)
{
    (void)state;
    char x[512], z[512], th[512], sled[512], in[512], sim[512];
    path_of(x, sizeof x, "fx.csv");
    path_of(z, sizeof z, "fz.csv");
    path_of(th, sizeof th, "fth.csv");
    path_of(sled, sizeof sled, "incl.csv");
    path_of(in, sizeof in, "incl_in.csv");
    path_of(sim, sizeof sim, "incl_sim.csv");
    FILE *f[3] = {fopen(x, "w"), fopen(z, "w"), fopen(th, "w")};
    for (int k = 0; k < 3; k++) {
        fprintf(f[k], "x,y\n");
        for (int t = 0; t <= 300; t += 10)
            fprintf(f[k], "%d,0\n", t);
        fclose(f[k]);
    }
    FILE *fs = fopen(sled, "w");
    fprintf(fs, "time_ms,sled_ax_mps2,sled_az_mps2\n");
    const double c = cos(10 * M_PI / 180), s = sin(10 * M_PI / 180);
    for (int i = 0; i <= 3000; i++) {
        double t = 0.1 * i, sn = t <= 150 ? sin(M_PI * t / 150) : 0, a = 37 * sn * sn;
        fprintf(fs, "%.1f,%.12g,%.12g\n", t, a * c, -a * s); /* forward and up (z down) */
    }
    fclose(fs);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s digitised %s %s %s --sled %s --t1-point origin --out %s && "
                                 "%s simulate models/female35.yaml --case 3 --input %s --out %s "
                                 "--quiet",
                                 HN_CLI, x, z, th, sled, in, HN_CLI, in, sim),
                     0);
    hn_table t;
    assert_int_equal(hn_table_read(sim, &t), HN_OK);
    const double *tx = hn_table_require(&t, "t1_x_mm"), *tz = hn_table_require(&t, "t1_z_mm");
    double worst = 0;
    for (size_t i = 0; i < t.nrow; i++)
        worst = fmax(worst, hypot(tx[i], tz[i]));
    print_message("  T1 relative to the sled: at most %.3g mm\n", worst);
    assert_true(worst < 0.05);
    hn_table_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_filter, hn_test_dir_setup, hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_score, hn_test_dir_setup, hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_digitised, hn_test_dir_setup, hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_digitised_t1_centre, hn_test_dir_setup,
                                        hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_digitised_smoothing, hn_test_dir_setup,
                                        hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_digitised_inclined_sled, hn_test_dir_setup,
                                        hn_test_dir_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
