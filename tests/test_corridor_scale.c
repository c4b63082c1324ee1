/*
 * test_corridor_scale.c - corridors scaled to another body size
 * (docs/model.md §15.3, docs/corridors.md) and the label that says how a set
 * relates to its specimens' size:
 *  - `scale-corridors` on a hand-made outline file and pulse: times scale by
 *    lambda_T and lengths by lambda_L (both computed here from the two
 *    anthropometries), angles do not change, the pulse's velocity change
 *    (its exact integral, the input being piecewise linear) scales by
 *    lambda_L / lambda_T, and scaling there and back gives every number back
 *    to the written precision; every output's header states the rule, both
 *    anthropometries and the assumption;
 *  - a mean/SD table form likewise, a channel without a rule refused with no
 *    output left behind;
 *  - the load case's corridor_scaling read and refused with file:line;
 *  - the label in validate's scores.json and on the report's pages.
 */
#include "testutil.h"
#include "assess/corridor.h"
#include "assess/corridor_label.h"
#include "io/csv.h"
#include "model/internal.h"
#include "studies/corridor_scale.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[256 * 1024];

/* The factors from 180 cm, 80 kg to 160 cm, 50 kg, by hand. */
#define S0 180.0
#define M0 80.0
#define S1 160.0
#define M1 50.0
static double lam_L(void) { return S1 / S0; }
static double lam_T(void)
{
    double L = S1 / S0, rho = (M1 / M0) / (L * L * L);
    return L * sqrt(rho); /* lambda_E = 1 */
}

/* Two sources: A, head angle rel. T1 and retraction outlines; B, a C2-C3
 * outline and its mean curve. */
static const char OUTLINE[] = "# a hand-made outline file\n"
                              "A;A;A;A;B;B;B;B\n"
                              "HT1;HT1;HT1;HT1;C23;C23;C23;C23\n"
                              "angle;angle;Retraction;Retraction;corr;corr;avg;avg\n"
                              "X;Y;X;Y;X;Y;X;Y\n"
                              "0;0;0;-2;0;0;0;0.5\n"
                              "50;10;50;-20;50;2;50;3\n"
                              "100;20;100;-40;100;4;100;5\n"
                              "100;30;100;-30;100;6;;\n"
                              "50;20;50;-10;50;4;;\n"
                              "0;5;0;0;0;1;;\n";

static void write_case(const char *name, const char *corridors_text, const char *corridors_name)
{
    char p[600];
    snprintf(p, sizeof p, "%s/%s", dir, corridors_name);
    hn_test_write(p, corridors_text);
    /* a triangle pulse over 0-100 ms peaking at 20 m/s^2: dv = 1 m/s; 300 ms long */
    char in[16384];
    size_t o = (size_t)snprintf(in, sizeof in,
                                "# hand-made\ntime_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,"
                                "t1_alpha_radps2\n");
    for (int t = 0; t <= 300; t += 10) {
        double a = t <= 100 ? 20.0 * (1.0 - fabs(t - 50.0) / 50.0) : 0.0;
        o += (size_t)snprintf(in + o, sizeof in - o, "%d,%g,%g,0,%g\n", t, a, a, 0.1 * a);
    }
    snprintf(p, sizeof p, "%s/in.csv", dir);
    hn_test_write(p, in);
    char lc[2048];
    snprintf(lc, sizeof lc,
             "name: hand\ninput: in.csv\nsled_initial_velocity_kmh: 3.6\nrail_angle_deg: 0\n"
             "posture: neutral\ndamping: passive\ncontrol: none\ncorridors: %s\n"
             "corridor_scaling:\n  status: unknown\n  evidence: \"made by hand\"\n",
             corridors_name);
    snprintf(p, sizeof p, "%s/%s", dir, name);
    hn_test_write(p, lc);
}

static hn_corridor_scale_request request(const char *lc, const char *tag, double s0, double m0,
                                         double s1, double m1, char paths[3][600])
{
    snprintf(paths[0], 600, "%s/%s_c.csv", dir, tag);
    snprintf(paths[1], 600, "%s/%s_t1.csv", dir, tag);
    snprintf(paths[2], 600, "%s/%s.yaml", dir, tag);
    static char lcp[600];
    snprintf(lcp, sizeof lcp, "%s/%s", dir, lc);
    return (hn_corridor_scale_request){.loadcase = lcp,
                                       .from_stature_cm = s0,
                                       .from_body_mass_kg = m0,
                                       .to_stature_cm = s1,
                                       .to_body_mass_kg = m1,
                                       .from_text = "the hand-made specimens",
                                       .to_text = "the target",
                                       .assumption = "the hand-made set is as published",
                                       .out_corridors = paths[0],
                                       .out_input = paths[1],
                                       .out_loadcase = paths[2]};
}

/* Every number of a text file after its '#' lines (and, for outlines, its
 * four header rows), in order; ';' or ',' separated; empty cells skipped. */
static int numbers(const char *path, int header_rows, double *v, int max)
{
    char *text = hn_test_slurp(path), *save = NULL;
    int n = 0, row = 0;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (line[0] == '#' || row++ < header_rows)
            continue;
        for (char *p = line; *p;) {
            char *end;
            double x = strtod(p, &end);
            if (end != p && n < max)
                v[n++] = x;
            p = end != p ? end : p + 1;
        }
    }
    free(text);
    return n;
}

/* The exact integral of t1_ax (piecewise linear) over the file, m/s. */
static double delta_v(const char *input)
{
    hn_table t;
    assert_int_equal(hn_table_read(input, &t), HN_OK);
    const double *time = hn_table_require(&t, "time_ms"), *a = hn_table_require(&t, "t1_ax_mps2");
    double dv = 0;
    for (size_t i = 1; i < t.nrow; i++)
        dv += 0.5 * (a[i] + a[i - 1]) * (time[i] - time[i - 1]) * 1e-3;
    hn_table_free(&t);
    return dv;
}

static void test_outline_times_lengths_angles(void **state)
{
    (void)state;
    write_case("hand.yaml", OUTLINE, "c.csv");
    char p[3][600], c0[600];
    hn_corridor_scale_request r = request("hand.yaml", "f", S0, M0, S1, M1, p);
    hn_scale_factors f;
    if (hn_corridor_scale(&r, &f) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_near(f.L, lam_L(), 1e-12);
    assert_near(f.T, lam_T(), 1e-12);
    /* the sources, read as the loader reads them: A's angle and retraction, B's C2-C3 */
    snprintf(c0, sizeof c0, "%s/c.csv", dir);
    static const struct {
        const char *src, *ch;
        double k;
    } want[] = {
        {"A", "head_rel_t1_deg", 1.0}, {"A", "head_x_rel_t1_mm", S1 / S0}, {"B", "c2c3_deg", 1.0}};
    for (size_t w = 0; w < 3; w++) {
        hn_corridor_set a, b;
        assert_int_equal(hn_corridor_set_load(c0, want[w].src, &a), HN_OK);
        assert_int_equal(hn_corridor_set_load(p[0], want[w].src, &b), HN_OK);
        const hn_corridor *ca = hn_corridor_find(&a, want[w].ch),
                          *cb = hn_corridor_find(&b, want[w].ch);
        assert_non_null(ca);
        assert_non_null(cb);
        assert_int_equal(ca->n, cb->n);
        for (int i = 0; i < ca->n; i++) {
            assert_near(cb->t_ms[i], ca->t_ms[i] * lam_T(), 1e-8 * (1 + ca->t_ms[i]));
            assert_near(cb->lo[i], ca->lo[i] * want[w].k, 1e-8 * (1 + fabs(ca->lo[i])));
        }
        for (int i = 0; i < ca->nref; i++) { /* the mean curve: time scaled, angle not */
            assert_near(cb->ref_t_ms[i], ca->ref_t_ms[i] * lam_T(), 1e-8 * (1 + ca->ref_t_ms[i]));
            assert_near(cb->ref[i], ca->ref[i], 1e-9);
        }
        hn_corridor_set_free(&a);
        hn_corridor_set_free(&b);
    }
    /* the pulse's velocity change by lambda_L / lambda_T; its angular acceleration 1/lambda_T^2 */
    char in0[600];
    snprintf(in0, sizeof in0, "%s/in.csv", dir);
    assert_near(delta_v(in0), 1.0, 1e-12);
    assert_near(delta_v(p[1]), lam_L() / lam_T(), 1e-8);
    double v0[512], v1[512];
    int n0 = numbers(in0, 1, v0, 512), n1 = numbers(p[1], 1, v1, 512);
    assert_int_equal(n0, n1);
    for (int i = 0; i < n0; i += 5) /* rows of five: time, sled, T1 x, z, alpha */
        assert_near(v1[i + 4], v0[i + 4] / (lam_T() * lam_T()), 1e-8 * (1 + fabs(v0[i + 4])));
    /* the load case: its statement, the sled's speed x lambda_L / lambda_T */
    hn_loadcase *lc = NULL;
    assert_int_equal(hn_loadcase_load(p[2], &lc), HN_OK);
    assert_string_equal(hn_loadcase_corridor_scaling(lc), "scaled");
    assert_near(hn_loadcase_corridor_scaling_factor(lc, "time"), lam_T(), 1e-6);
    assert_near(hn_loadcase_corridor_scaling_factor(lc, "length"), lam_L(), 1e-6);
    assert_non_null(strstr(hn_loadcase_corridor_scaling_text(lc, "from"), "180 cm, 80 kg"));
    assert_non_null(strstr(hn_loadcase_corridor_scaling_text(lc, "evidence"), "scaling unknown"));
    assert_string_equal(hn_loadcase_corridor_scaling_text(lc, "derived_from"), "hand");
    /* the source's control (a passive specimen's none) is kept, not left to the model file */
    assert_int_equal(lc->control, HN_CONTROL_NONE);
    hn_loadcase_free(lc);
    char *y = hn_test_slurp(p[2]);
    char speed[64];
    snprintf(speed, sizeof speed, "sled_initial_velocity_kmh: %.10g", 3.6 * lam_L() / lam_T());
    assert_non_null(strstr(y, speed));
    free(y);
}

/* Every output's header: the rule, both anthropometries, the assumption, the source. */
static void test_headers_state_rule_and_sizes(void **state)
{
    (void)state;
    write_case("hand.yaml", OUTLINE, "c.csv");
    char p[3][600];
    hn_corridor_scale_request r = request("hand.yaml", "h", S0, M0, S1, M1, p);
    assert_int_equal(hn_corridor_scale(&r, NULL), HN_OK);
    const char *lines[] = {"# Derived by `headneck scale-corridors`",
                           "# Rule: dimensional analysis",
                           "lambda_T = lambda_L sqrt(lambda_rho / lambda_E)",
                           "# From (S0, M0): 180 cm, 80 kg: the hand-made specimens",
                           "# To (S, M): 160 cm, 50 kg: the target",
                           "# Assumption: the hand-made set is as published",
                           "# Factors: lambda_L = 0.888889",
                           "own relation to their specimens' size: scaling unknown"};
    for (int k = 0; k < 3; k++) {
        char *text = hn_test_slurp(p[k]);
        for (size_t i = 0; i < sizeof lines / sizeof *lines; i++)
            if (!strstr(text, lines[i]))
                fail_msg("%s lacks '%s'", p[k], lines[i]);
        free(text);
    }
    char *c = hn_test_slurp(p[0]);
    assert_non_null(strstr(c, "# a hand-made outline file")); /* the source's comments kept */
    free(c);
}

static void test_there_and_back_is_the_identity(void **state)
{
    (void)state;
    write_case("hand.yaml", OUTLINE, "c.csv");
    char p[3][600], q[3][600], orig[2][600];
    hn_corridor_scale_request r = request("hand.yaml", "go", S0, M0, S1, M1, p);
    assert_int_equal(hn_corridor_scale(&r, NULL), HN_OK);
    hn_corridor_scale_request back = request("go.yaml", "back", S1, M1, S0, M0, q);
    assert_int_equal(hn_corridor_scale(&back, NULL), HN_OK);
    snprintf(orig[0], 600, "%s/c.csv", dir);
    snprintf(orig[1], 600, "%s/in.csv", dir);
    for (int k = 0; k < 2; k++) {
        static double a[4096], b[4096];
        int na = numbers(orig[k], k ? 1 : 4, a, 4096), nb = numbers(q[k], k ? 1 : 4, b, 4096);
        assert_int_equal(na, nb);
        assert_true(na > 20);
        for (int i = 0; i < na; i++)
            if (fabs(a[i] - b[i]) > 1e-9 * (1 + fabs(a[i])))
                fail_msg("%s: number %d: %.12g back as %.12g", q[k], i, a[i], b[i]);
    }
}

static void test_one_source_kept(void **state)
{
    (void)state;
    write_case("hand.yaml", OUTLINE, "c.csv");
    char p[3][600];
    hn_corridor_scale_request r = request("hand.yaml", "b", S0, M0, S1, M1, p);
    r.source = "B";
    assert_int_equal(hn_corridor_scale(&r, NULL), HN_OK);
    hn_corridor_set s;
    assert_int_equal(hn_corridor_set_load(p[0], NULL, &s), HN_OK);
    assert_string_equal(s.source, "B");
    assert_int_equal(s.n, 1);
    hn_corridor_set_free(&s);
    assert_int_not_equal(hn_corridor_set_load(p[0], "A", &s), HN_OK);
    r.source = "Z";
    assert_int_not_equal(hn_corridor_scale(&r, NULL), HN_OK);
    assert_non_null(strstr(hn_last_error(), "no columns of source 'Z'"));
}

static void test_table_form_and_refusals(void **state)
{
    (void)state;
    write_case("table.yaml",
               "# mean and SD\ntime_ms,head_x_mm_mean,head_x_mm_sd,head_theta_deg_mean,"
               "head_theta_deg_sd\n0,0,1,0,2\n100,-50,5,30,3\n200,-80,6,40,4\n",
               "t.csv");
    char p[3][600];
    hn_corridor_scale_request r = request("table.yaml", "t", S0, M0, S1, M1, p);
    assert_int_equal(hn_corridor_scale(&r, NULL), HN_OK);
    double v[64];
    assert_int_equal(numbers(p[0], 1, v, 64), 15);
    const double want[15] = {0, 0, 1, 0, 2, 100, -50, 5, 30, 3, 200, -80, 6, 40, 4};
    for (int i = 0; i < 15; i++) {
        int c = i % 5;
        double k = c == 0 ? lam_T() : c < 3 ? lam_L() : 1.0;
        assert_near(v[i], want[i] * k, 1e-8 * (1 + fabs(want[i])));
    }
    r.source = "Stemper"; /* a table has no sources */
    assert_int_equal(hn_corridor_scale(&r, NULL), HN_ERR_ARG);
    /* Nkm has no dimensional rule: refused, naming the file and column, nothing left */
    write_case("nkm.yaml", "time_ms,nkm_lo,nkm_hi\n0,0,1\n200,0,1\n", "n.csv");
    hn_corridor_scale_request bad = request("nkm.yaml", "n", S0, M0, S1, M1, p);
    assert_int_not_equal(hn_corridor_scale(&bad, NULL), HN_OK);
    assert_non_null(strstr(hn_last_error(), "n.csv: column 'nkm_lo'"));
    assert_non_null(strstr(hn_last_error(), "no dimensional scaling rule"));
    for (int k = 0; k < 3; k++)
        assert_int_equal(access(p[k], F_OK), -1);
}

/* The three outputs are one: a failure at the last leaves the earlier files
 * and a FIFO as they were (it removed them: the new corridors and input
 * were written over earlier files, then removed), and no output may be an
 * input or another output by any spelling (the command replaced its own
 * input and exited 0). */
/* A first run into a folder names its own outputs relative to the new load
 * case (it wrote their absolute paths while they did not exist yet, and
 * relative ones on a second run). */
static void test_first_run_paths_relative(void **state)
{
    (void)state;
    write_case("rel.yaml", OUTLINE, "rel_c_in.csv");
    char p[3][600];
    hn_corridor_scale_request r = request("rel.yaml", "fresh", S0, M0, S1, M1, p);
    remove(p[0]), remove(p[1]), remove(p[2]);
    if (hn_corridor_scale(&r, NULL) != HN_OK)
        fail_msg("%s", hn_last_error());
    char *lc = hn_test_slurp(p[2]);
    if (!strstr(lc, "\ninput: fresh_t1.csv") || !strstr(lc, "\ncorridors: fresh_c.csv"))
        fail_msg("%s", lc);
    free(lc);
    hn_loadcase *back;
    assert_int_equal(hn_loadcase_load(p[2], &back), HN_OK); /* and it loads */
    hn_loadcase_free(back);
}

static void test_outputs_never_destroy_a_file(void **state)
{
    (void)state;
    write_case("keep.yaml", OUTLINE, "keep_c.csv");
    char p[3][600], fifo[600];
    hn_corridor_scale_request r = request("keep.yaml", "k", S0, M0, S1, M1, p);
    hn_test_write(p[0], "earlier corridors\n");
    hn_test_write(p[1], "earlier input\n");
    r.out_loadcase = "/dev/full"; /* the last to fail, at its commit */
    assert_int_not_equal(hn_corridor_scale(&r, NULL), HN_OK);
    assert_non_null(strstr(hn_last_error(), "/dev/full"));
    for (int k = 0; k < 2; k++) {
        char *kept = hn_test_slurp(p[k]);
        assert_string_equal(kept, k ? "earlier input\n" : "earlier corridors\n");
        free(kept);
    }
    snprintf(fifo, sizeof fifo, "%s/k_fifo", dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    r.out_corridors = fifo;
    snprintf(p[2], sizeof p[2], "%s/no_such_folder/k.yaml", dir);
    r.out_loadcase = p[2];
    assert_int_not_equal(hn_corridor_scale(&r, NULL), HN_OK);
    struct stat st;
    assert_int_equal(stat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    char *kept = hn_test_slurp(p[1]);
    assert_string_equal(kept, "earlier input\n");
    free(kept);
    /* the command: an output that is an input, two outputs one file */
    char lcp[600], in[600], c[600];
    snprintf(lcp, sizeof lcp, "%s/keep.yaml", dir);
    snprintf(in, sizeof in, "%s/in.csv", dir);
    char *before = hn_test_slurp(in);
    const char *args = "--from-stature-cm 180 --from-mass-kg 80 --from-source a --to-stature-cm "
                       "160 --to-mass-kg 50 --to-source b --quiet";
    int rc = hn_test_run(out, sizeof out,
                         "cd '%s' && %s scale-corridors keep.yaml %s --out-corridors x_c.csv "
                         "--out-input ./in.csv --out-loadcase x.yaml",
                         dir, HN_CLI, args);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "--out-input ./in.csv is the same file as its input"));
    char *after = hn_test_slurp(in);
    assert_string_equal(after, before);
    free(after);
    free(before);
    snprintf(c, sizeof c, "%s/x_c.csv", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s scale-corridors %s %s --out-corridors %s --out-input %s/./x_c.csv "
                     "--out-loadcase %s/x.yaml",
                     HN_CLI, lcp, args, c, dir, dir);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "are the same file"));
    assert_int_equal(access(c, F_OK), -1);
}

/* ---- the load case's corridor_scaling ------------------------------------------ */

static hn_status load_with(const char *block, hn_loadcase **lc)
{
    char p[600], text[4096];
    snprintf(p, sizeof p, "%s/x.yaml", dir);
    snprintf(text, sizeof text,
             "name: x\ninput: in.csv\nsled_initial_velocity_kmh: 0\nrail_angle_deg: 0\n"
             "posture: neutral\ndamping: passive\ncorridors: c.csv\n%s",
             block);
    hn_test_write(p, text);
    *lc = NULL;
    return hn_loadcase_load(p, lc);
}

static void test_loadcase_field(void **state)
{
    (void)state;
    hn_loadcase *lc;
    assert_int_equal(load_with("", &lc), HN_OK); /* absent: not stated */
    assert_null(hn_loadcase_corridor_scaling(lc));
    assert_true(isnan(hn_loadcase_corridor_scaling_factor(lc, "time")));
    char lab[256];
    assert_string_equal(hn_corridor_scaling_label(lc, 1, lab, sizeof lab), "");
    hn_loadcase_free(lc);
    assert_int_equal(load_with("corridor_scaling:\n  status: as_published\n  evidence: the paper's "
                               "figures\n",
                               &lc),
                     HN_OK);
    assert_string_equal(hn_loadcase_corridor_scaling(lc), "as_published");
    assert_string_equal(hn_corridor_scaling_label(lc, 0, lab, sizeof lab), "as published");
    assert_null(hn_loadcase_corridor_scaling_text(lc, "from"));
    hn_loadcase_free(lc);
    assert_int_equal(load_with("corridor_scaling:\n  status: scaled\n  factors: {time: 0.9, "
                               "length: 0.95}\n  from: a\n  to: b\n  evidence: e\n",
                               &lc),
                     HN_OK);
    assert_string_equal(hn_corridor_scaling_label(lc, 0, lab, sizeof lab),
                        "scaled: time ×0.9, lengths ×0.95");
    assert_true(isnan(hn_loadcase_corridor_scaling_factor(lc, "mass")));
    assert_string_equal(hn_corridor_scaling_label(lc, 1, lab, sizeof lab),
                        "scaled: time ×0.9, lengths ×0.95; from a; to b (evidence: e)");
    hn_loadcase_free(lc);
    static const struct {
        const char *block, *msg;
    } bad[] = {
        {"corridor_scaling:\n  status: maybe\n  evidence: e\n",
         "x.yaml:9: corridor_scaling.status: expected 'as_published', 'scaled' or 'unknown'"},
        {"corridor_scaling:\n  status: unknown\n", "corridor_scaling.evidence"},
        {"corridor_scaling:\n  status: unknown\n  evidence: e\n  factors: {time: 1, length: 1}\n",
         "x.yaml:11: corridor_scaling.factors: only a scaled set"},
        {"corridor_scaling:\n  status: scaled\n  evidence: e\n  factors: {time: 1, length: 1}\n"
         "  to: b\n",
         "corridor_scaling.from: missing"},
        {"corridor_scaling:\n  status: scaled\n  evidence: e\n  factors: {time: 0, length: 1}\n"
         "  from: a\n  to: b\n",
         "x.yaml:11: corridor_scaling.factors.time: expected a factor in (0, 100), got 0"},
        {"corridor_scaling:\n  status: scaled\n  evidence: e\n  factors: {time: 1}\n"
         "  from: a\n  to: b\n",
         "corridor_scaling.factors.length: missing"},
        {"corridor_scaling:\n  status: unknown\n  evidence: e\n  why: x\n", "why"},
        {"corridor_scaling:\n  status: as_published\n  evidence: e\n  derived_from: y\n",
         "x.yaml:11: corridor_scaling.derived_from: only a scaled set"},
        {"corridor_scaling: unknown\n", "x.yaml:8: corridor_scaling"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        if (load_with(bad[k].block, &lc) == HN_OK)
            fail_msg("accepted:\n%s", bad[k].block);
        if (!strstr(hn_last_error(), bad[k].msg))
            fail_msg("'%s' lacks '%s'", hn_last_error(), bad[k].msg);
    }
    /* it speaks of corridors: none, no statement */
    char p[600];
    snprintf(p, sizeof p, "%s/nc.yaml", dir);
    hn_test_write(p, "name: x\ninput: in.csv\nsled_initial_velocity_kmh: 0\nrail_angle_deg: 0\n"
                     "posture: neutral\ndamping: passive\ncorridor_scaling:\n  status: unknown\n"
                     "  evidence: e\n");
    assert_int_not_equal(hn_loadcase_load(p, &lc), HN_OK);
    if (!strstr(hn_last_error(), "nc.yaml:8: corridor_scaling: needs a corridors file"))
        fail_msg("%s", hn_last_error());
}

/* ---- the label in the outputs ----------------------------------------------------- */

static void test_label_in_scores_json(void **state)
{
    (void)state;
    char od[600], p[700];
    snprintf(od, sizeof od, "%s/val", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s validate models/female35.yaml --case 3 --loadcase "
                         "models/loadcases/humm2021_female_passive.yaml --out %s --quiet",
                         HN_CLI, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "source Humm: scaling unknown (evidence:"));
    snprintf(p, sizeof p, "%s/scores.json", od);
    char *j = hn_test_slurp(p);
    const char *want[] = {"\"corridors\": {",     "\"path\": \"models/stemper2004/corridors.csv\"",
                          "\"source\": \"Humm\"", "\"scaling\": {\"status\": \"unknown\"",
                          "\"factors\": null",    "\"evidence\": \"the same SAFER HBM file"};
    for (size_t k = 0; k < sizeof want / sizeof *want; k++)
        if (!strstr(j, want[k]))
            fail_msg("scores.json lacks %s", want[k]);
    free(j);
    /* other corridors than the load case's: no statement */
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --case 3 --loadcase "
                     "models/loadcases/humm2021_female_passive.yaml --corridors "
                     "models/stemper2004/corridors.csv --out %s --quiet",
                     HN_CLI, od);
    assert_int_equal(rc, 0);
    j = hn_test_slurp(p);
    assert_non_null(strstr(j, "\"source\": \"Stemper\",\n    \"scaling\": null"));
    free(j);
}

static void test_label_on_the_pages(void **state)
{
    (void)state;
    char pdf[600];
    snprintf(pdf, sizeof pdf, "%s/r.pdf", dir);
    /* the synthetic set (no statement) and the passive neck on Stemper's */
    int rc = hn_test_run(out, sizeof out,
                         "%s report models/female35.yaml --case 3 --passive "
                         "models/loadcases/stemper2004_passive.yaml --no-sensitivity --channels "
                         "head_rel_t1_deg --date 2020-01-01 --out %s --quiet",
                         HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    int n;
    char **page = hn_test_pdf_page_texts(pdf, &n);
    assert_true(n > 10);
    assert_non_null(strstr(page[0], "scaling unknown (evidence: SAFER HBM"));
    assert_non_null(strstr(page[1], "Corridors of stemper2004_passive: Stemper, scaling unknown."));
    int stemper_pages = 0;
    for (int k = 0; k < n; k++) {
        if (strstr(page[k],
                   "corridors models/corridors/jari_synthetic_corridors.csv [SYNTHETIC] ("))
            fail_msg("page %d labels the synthetic set, which states nothing", k + 1);
        if (!strstr(page[k], "stemper2004"))
            continue;
        stemper_pages++; /* every page that shows the set says how it relates to its size */
        if (!strstr(page[k], "scaling unknown"))
            fail_msg("page %d shows the Stemper set without its scaling:\n%s", k + 1, page[k]);
        if (strstr(page[k], "corridors models/stemper2004/corridors.csv") &&
            !strstr(page[k],
                    "corridors models/stemper2004/corridors.csv (Stemper, scaling unknown)"))
            fail_msg("page %d: the footer's corridor file lacks its label:\n%s", k + 1, page[k]);
    }
    assert_true(stemper_pages > 3);
    hn_test_free_texts(page, n);
}

/* A text without its "# Command:" lines (they name the output paths). */
static char *without_command(const char *path)
{
    char *t = hn_test_slurp(path), *w = t;
    for (char *r = t; *r;) {
        size_t n = strcspn(r, "\n") + (r[strcspn(r, "\n")] == '\n');
        if (strncmp(r, "# Command:", 10)) {
            memmove(w, r, n);
            w += n;
        }
        r += n;
    }
    *w = '\0';
    return t;
}

/* The shipped female-scaled sets are what scripts/scaled_corridors.sh makes now,
 * and their load cases say so. */
static void test_shipped_sets_are_current(void **state)
{
    (void)state;
    char od[600];
    snprintf(od, sizeof od, "%s/shipped", dir);
    int rc = hn_test_run(out, sizeof out,
                         "HN_CLI=%s HN_SCALED_OUT=%s bash scripts/scaled_corridors.sh", HN_CLI, od);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    static const char *const files[] = {"stemper", "humm", "stemper_from_male50",
                                        "humm_from_male50"};
    for (size_t k = 0; k < 4; k++)
        for (int f = 0; f < 2; f++) {
            char a[700], b[700];
            snprintf(a, sizeof a, "models/stemper2004/female35/%s_%s", files[k],
                     f ? "t1.csv" : "corridors.csv");
            snprintf(b, sizeof b, "%s/%s_%s", od, files[k], f ? "t1.csv" : "corridors.csv");
            char *x = without_command(a), *y = without_command(b);
            if (strcmp(x, y))
                fail_msg("%s is not what scripts/scaled_corridors.sh makes now", a);
            free(x), free(y);
        }
    static const char *const lcs[] = {
        "stemper2004_passive_female35", "humm2021_female_passive_female35",
        "stemper2004_passive_female35_from_male50", "humm2021_female_passive_female35_from_male50"};
    for (size_t k = 0; k < 4; k++) {
        char p[700];
        snprintf(p, sizeof p, "models/loadcases/%s.yaml", lcs[k]);
        hn_loadcase *lc = NULL;
        assert_int_equal(hn_loadcase_load(p, &lc), HN_OK);
        assert_string_equal(hn_loadcase_name(lc), lcs[k]);
        assert_string_equal(hn_loadcase_corridor_scaling(lc), "scaled");
        assert_non_null(strstr(hn_loadcase_corridor_scaling_text(lc, "to"), "160 cm, 50 kg"));
        /* its source's control: the specimens' none */
        hn_loadcase *src = NULL;
        snprintf(p, sizeof p, "models/loadcases/%s.yaml",
                 hn_loadcase_corridor_scaling_text(lc, "derived_from"));
        assert_int_equal(hn_loadcase_load(p, &src), HN_OK);
        if (lc->control != src->control || src->control != HN_CONTROL_NONE)
            fail_msg("%s: control %d, its source %s's %d", lcs[k], lc->control, p, src->control);
        hn_loadcase_free(src);
        hn_loadcase_free(lc);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outline_times_lengths_angles),
        cmocka_unit_test(test_headers_state_rule_and_sizes),
        cmocka_unit_test(test_there_and_back_is_the_identity),
        cmocka_unit_test(test_one_source_kept),
        cmocka_unit_test(test_table_form_and_refusals),
        cmocka_unit_test(test_first_run_paths_relative),
        cmocka_unit_test(test_outputs_never_destroy_a_file),
        cmocka_unit_test(test_loadcase_field),
        cmocka_unit_test(test_label_in_scores_json),
        cmocka_unit_test(test_label_on_the_pages),
        cmocka_unit_test(test_shipped_sets_are_current),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
