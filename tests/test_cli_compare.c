/*
 * test_cli_compare.c - `headneck compare` end to end:
 *  - female35 against male50 scaled to 160 cm / 50 kg on the synthetic
 *    JARI-like and the Stemper load cases: the PDF has the planned pages and
 *    poppler renders every one, the PNGs are listed and of the stated size,
 *    every page's footer names both model files, the case, the load case,
 *    input and corridors and its number, synthetic and estimated data are
 *    marked, and the tables and the reading show the numbers of the JSON;
 *  - a model against itself through the command: every difference in the
 *    JSON is 0 and every ISO/TS 18571 R is 1;
 *  - bad calls and failed runs exit non-zero with a clear message and leave
 *    neither the PDF, its temporary, the page list nor the JSON.
 */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];
static char scaled[512];

#define DPI 40
#define JARI "models/loadcases/jari_synthetic.yaml"
#define JARI_COR "models/corridors/jari_synthetic_corridors.csv"
#define STEMPER "models/loadcases/stemper2004_passive.yaml"
#define STEMPER_COR "models/stemper2004/corridors.csv"

static void contains(const char *text, const char *what, const char *where)
{
    if (!text || !strstr(text, what))
        fail_msg("%s: expected \"%s\" in:\n%s", where, what, text ? text : "(no page)");
}

/* The number after the k-th (0-based) `"key": ` following `after` in json. */
static double json_number(const char *json, const char *after, const char *key, int k)
{
    const char *p = strstr(json, after);
    if (!p)
        fail_msg("JSON: no %s", after);
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    for (int i = 0; i <= k; i++) {
        p = strstr(p, pat);
        if (!p)
            fail_msg("JSON: no %d-th %s after %s", k, key, after);
        p += strlen(pat);
    }
    return strtod(p, NULL);
}

static int group_setup(void **state)
{
    hn_test_dir_setup(state);
    snprintf(scaled, sizeof scaled, "%s/scaled.yaml", dir);
    char log[4096];
    if (hn_test_run(log, sizeof log,
                    "%s scale models/male50.yaml --stature-cm 160 --mass-kg 50 --out %s --quiet",
                    HN_CLI, scaled) != 0) {
        print_error("scale: %s\n", log);
        return -1;
    }
    return 0;
}

/*
 * Pages, counted by hand: title, anthropometry (2); per load case summary,
 * kinematics, joints, neck loads, injury traces, peaks, ISO, injury table,
 * scores (9, the scores because corridors are given): 2 + 2 x 9 = 20.
 */
#define PAGES 20

static void test_female_against_scaled_male(void **state)
{
    (void)state;
    char pdf[512], png[512], json[512];
    snprintf(pdf, sizeof pdf, "%s/sub/dir/cmp.pdf", dir); /* folders created */
    snprintf(png, sizeof png, "%s/png", dir);
    snprintf(json, sizeof json, "%s/out/cmp.json", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35.yaml %s --case 3 --loadcase " JARI
                         " --corridors " JARI_COR " --loadcase " STEMPER " --corridors " STEMPER_COR
                         " --out %s --png-dir %s --json %s --dpi %d --date 2026-01-01",
                         HN_CLI, scaled, pdf, png, json, DPI);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    contains(out, "compare: page 1/20 compare_title", "progress");
    contains(out, "(20 pages)", "summary line");
    contains(out, "M2 male50_to_160cm_50kg", "the table on stdout");

    /* the PDF: page count, and poppler renders every page */
    assert_int_equal(hn_test_pdf_pages(pdf), PAGES);
    char prefix[700], o[4096], rd[600];
    snprintf(rd, sizeof rd, "%s/render", dir);
    snprintf(prefix, sizeof prefix, "%s/p", rd);
    hn_test_run(o, sizeof o, "mkdir -p '%s'", rd);
    if (hn_test_run(o, sizeof o, "pdftoppm -png -r 12 '%s' '%s'", pdf, prefix) != 0)
        fail_msg("pdftoppm: %s", o);
    assert_int_equal(hn_test_dir_count(rd), PAGES);

    /* the PNGs: one per page, of the stated size, listed with stable names */
    char ip[600];
    snprintf(ip, sizeof ip, "%s/index.txt", png);
    char *index = hn_test_slurp(ip);
    assert_int_equal(hn_test_dir_count(png), PAGES + 2); /* + index.txt, manifest.json */
    static const char *const names[] = {"compare_title",
                                        "compare_anthropometry",
                                        "compare_jari_synthetic_summary",
                                        "compare_jari_synthetic_kinematics",
                                        "compare_jari_synthetic_joints",
                                        "compare_jari_synthetic_neck_loads",
                                        "compare_jari_synthetic_injury",
                                        "compare_jari_synthetic_peaks",
                                        "compare_jari_synthetic_iso18571",
                                        "compare_jari_synthetic_injury_table",
                                        "compare_jari_synthetic_scores",
                                        "compare_stemper2004_passive_summary",
                                        "compare_stemper2004_passive_scores"};
    int w_want = (int)lround(297.0 / 25.4 * DPI), h_want = (int)lround(210.0 / 25.4 * DPI);
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        if (!hn_test_page_of(index, names[k]))
            fail_msg("no page %s.png in index.txt:\n%s", names[k], index);
        char p[800];
        snprintf(p, sizeof p, "%s/%s.png", png, names[k]);
        int w, h;
        hn_test_png_size(p, &w, &h);
        if (w != w_want || h != h_want)
            fail_msg("%s: %d x %d px, expected %d x %d", names[k], w, h, w_want, h_want);
    }
    assert_int_equal(hn_test_page_of(index, "compare_stemper2004_passive_scores"), PAGES);

    /* every page: both model files, the case, load case, input, corridors, its number */
    int n;
    char **text = hn_test_pdf_page_texts(pdf, &n);
    assert_int_equal(n, PAGES);
    char m2[700];
    snprintf(m2, sizeof m2, "M2 male50_to_160cm_50kg (%s)", scaled);
    for (int i = 0; i < n; i++) {
        char pg[64], where[64];
        snprintf(pg, sizeof pg, "page %d of %d", i + 1, PAGES);
        snprintf(where, sizeof where, "page %d", i + 1);
        contains(text[i], "M1 female35 (models/female35.yaml)", where);
        contains(text[i], m2, where);
        contains(text[i], "case 3", where);
        contains(text[i], "load case", where);
        contains(text[i], "input", where);
        contains(text[i], "corridors", where);
        contains(text[i], pg, where);
        contains(text[i], "ESTIMATED (E)", where); /* every model has estimates */
    }
    /* the sets' sources and markers */
    const char *t = text[hn_test_page_of(index, "compare_jari_synthetic_kinematics") - 1];
    contains(t, "SYNTHETIC DATA", "JARI page");
    contains(t, "input models/inputs/jari_synthetic_t1.csv [SYNTHETIC]", "JARI page");
    contains(t, "corridors " JARI_COR " [SYNTHETIC]", "JARI page");
    contains(t, "load case jari_synthetic (" JARI ")", "JARI page");
    t = text[hn_test_page_of(index, "compare_stemper2004_passive_kinematics") - 1];
    assert_null(strstr(t, "SYNTHETIC"));
    contains(t, "input models/inputs/stemper2004_t1.csv", "Stemper page");
    contains(t, "corridors " STEMPER_COR, "Stemper page");
    assert_null(strstr(text[1], "SYNTHETIC DATA")); /* the anthropometry: the files only */
    contains(text[0], "2026-01-01", "title");
    contains(text[0], "SYNTHETIC: a virtual population", "title");
    /* how every run integrated, on the title page, stdout and the JSON (it
     * was said nowhere) */
    contains(text[0], "Runs: cvode rtol 1e-05 atol 1e-06, dynamics chain.", "title");
    contains(out, "every run cvode rtol 1e-05 atol 1e-06, dynamics chain, its control in [ ]",
             "stdout");

    /* the tables and the reading show the JSON's numbers */
    char *js = hn_test_slurp(json);
    assert_null(strstr(js, "nan"));
    contains(js,
             "\"run\": {\"control\": \"each model's: sets[].control\", \"integrator\": "
             "\"cvode\", \"rtol\": 1e-05, \"atol\": 1e-06, \"dynamics\": \"chain\"},",
             "JSON (scores.json's shape)");
    for (int s = 0; s < 2; s++) {
        const char *set =
            s == 0 ? "\"loadcase\": \"jari_synthetic\"" : "\"loadcase\": \"stemper2004_passive\"";
        const char *stem =
            s == 0 ? "compare_jari_synthetic_summary" : "compare_stemper2004_passive_summary";
        const char *summary = text[hn_test_page_of(index, stem) - 1];
        char after[200];
        snprintf(after, sizeof after, "%s", set);
        /* head_rel_t1_deg is the first channel: its peaks are the set's first two */
        double p0 = json_number(js, after, "peak", 0), p1 = json_number(js, after, "peak", 1);
        assert_true(p0 > 10 && p1 > 10); /* both extend the head by tens of degrees */
        char want[64];
        snprintf(want, sizeof want, "%.2f", p1); /* the table */
        contains(summary, want, stem);
        contains(summary, "male50_to_160cm_50kg (160 cm, 50 kg): ", stem); /* the reading */
        snprintf(want, sizeof want, "%.1f°", p1);
        contains(summary, want, stem);
        /* the reading separates the body from what the files build in */
        contains(summary, "From anthropometry:", stem);
        contains(summary, "Built into the model files:", stem);
        contains(summary, "Reading.", stem);
        double R = json_number(js, after, "R", 1); /* M2 against M1, head rel. T1 */
        assert_true(R > 0.5 && R < 1.0);
        snprintf(want, sizeof want, "%.3f", R);
        contains(text[hn_test_page_of(index, stem) + 4], want, "peaks page"); /* summary + 5 */
        contains(text[hn_test_page_of(index, stem) + 4], "C2–C3 (°)", "peaks page");
    }
    const char *inj = text[hn_test_page_of(index, "compare_jari_synthetic_injury_table") - 1];
    contains(inj, "below", "injury table");
    /* each model's own Nkm intercepts: female35's from the neck-circumference
     * ratio, the scaled male's from λ_L = 160/175 (no neck size given) */
    contains(inj, "562 / 47.8 / 25.8 (E)", "injury table");
    contains(inj, "706.4 / 67.3 / 36.3 (D)", "injury table");
    contains(inj, "CFC 60", "injury table");
    contains(inj, "CFC 1000", "injury table");
    /* the JARI head angle still rises at 250 ms: printed as no peak */
    contains(text[hn_test_page_of(index, "compare_jari_synthetic_summary") - 1],
             "(still rising at 250 ms)", "summary");
    contains(text[hn_test_page_of(index, "compare_jari_synthetic_neck_loads") - 1], "CFC 1000",
             "neck loads");
    contains(text[hn_test_page_of(index, "compare_jari_synthetic_injury") - 1], "CFC 60",
             "injury traces");
    contains(text[1], "head-to-neck mass ratio", "anthropometry");
    contains(text[1], "5.23", "anthropometry"); /* female35: 3.47 / 0.663 */
    contains(text[1], "3.84", "anthropometry"); /* male50, scaled or not: 4.42 / 1.15 */
    contains(js, "\"neck_circumference_cm\": 30.9", "JSON");
    contains(js, "\"at_end\": true", "JSON");
    contains(js, "\"shear_N\": 706.351", "JSON");
    free(js);
    hn_test_free_texts(text, n);
    free(index);
}

/* A model against itself (a check of the comparison): zero differences and
 * R = 1 everywhere, and a note that the two are one file. */
static void test_self_comparison(void **state)
{
    (void)state;
    char pdf[512], json[512];
    snprintf(pdf, sizeof pdf, "%s/self.pdf", dir);
    snprintf(json, sizeof json, "%s/self.json", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35.yaml models/../models/female35.yaml --case 3 "
                         "--out %s --json %s --quiet",
                         HN_CLI, pdf, json);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    /* said, even with --quiet: the same file by another name */
    assert_non_null(strstr(out, "note: 'models/../models/female35.yaml' is the same model file as "
                                "'models/female35.yaml'"));
    assert_int_equal(hn_test_pdf_pages(pdf), 2 + 8); /* no corridors: no scores page */
    char *all = hn_test_slurp(json), *js = strstr(all, "\"sets\"");
    assert_non_null(js); /* past the "units", which name the fields too */
    int ndiff = 0, nR = 0;
    static const char *const zero[] = {"\"diff\": ", "\"diff_rel\": ", "\"diff_t_ms\": "};
    for (size_t k = 0; k < 3; k++)
        for (const char *p = strstr(js, zero[k]); p; p = strstr(p + 1, zero[k])) {
            const char *v = p + strlen(zero[k]);
            if (strncmp(v, "null", 4) && strtod(v, NULL) != 0.0)
                fail_msg("a non-zero difference: %.60s", p);
            ndiff++;
        }
    for (const char *p = strstr(js, "\"R\": "); p; p = strstr(p + 1, "\"R\": ")) {
        if (strtod(p + 5, NULL) != 1.0)
            fail_msg("ISO R != 1: %.60s", p);
        nR++;
    }
    assert_int_equal(ndiff, 3 * 2 * 18); /* 3 fields x 2 models x 18 channels */
    assert_int_equal(nR, 2 * 18);
    free(all);
    /* 1 ms: curves of two samples (straight lines) still rate 1 against
     * themselves; NIC and Nkm, too short for their filters, read n/a; no
     * value reads -0.0 */
    rc = hn_test_run(out, sizeof out,
                     "%s compare models/female35.yaml models/female35.yaml --case 3 "
                     "--duration-ms 1 --out %s --json %s",
                     HN_CLI, pdf, json);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    all = hn_test_slurp(json);
    for (const char *p = strstr(all, "\"R\": "); p; p = strstr(p + 1, "\"R\": "))
        if (strtod(p + 5, NULL) != 1.0)
            fail_msg("1 ms: ISO R != 1: %.60s", p);
    free(all);
    const char *m1 = strstr(out, "  M1 female35");
    assert_non_null(m1);
    if (!strstr(m1, " n/a ") || strstr(out, "nan"))
        fail_msg("%s", out);
    /* the reading says so too (it read "NIC_max stays below the proposed
     * female 12 m²/s² ... for every model", n/a counted as below; and "0.0°
     * more" of the same model) */
    if (!strstr(out, "NIC_max is computed for no model (n/a above)") ||
        strstr(out, "NIC_max stays below") || strstr(out, "0.0° more"))
        fail_msg("1 ms reading: %s", out);
    for (const char *p = strstr(out, "-0.0"); p; p = strstr(p + 1, "-0.0")) {
        const char *q = p + 3;
        while (*q == '0')
            q++;
        if (!(*q >= '1' && *q <= '9'))
            fail_msg("a negative zero: %.40s", p);
    }
}

/* Models that run under different neck control (each its file's: the
 * active female, the passive male) are compared with that said: the
 * table names each model's control, the reading opens with it and the
 * JSON lists it (the reading put the whole difference down to stiffness
 * and damping); one --control for all says nothing of the kind. */
static void test_mixed_control_is_said(void **state)
{
    (void)state;
    char pdf[512], json[512];
    snprintf(pdf, sizeof pdf, "%s/mixed.pdf", dir);
    snprintf(json, sizeof json, "%s/mixed.json", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35_active.yaml models/male50.yaml --case 3 "
                         "--duration-ms 120 --out %s --json %s --quiet",
                         HN_CLI, pdf, json);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "M1 female35_active [posture+reflex]"));
    assert_non_null(strstr(out, "M2 male50 [none]"));
    assert_non_null(strstr(out, "reading: The models ran under different neck control "
                                "(female35_active posture+reflex, male50 none:"));
    char *j = hn_test_slurp(json);
    assert_non_null(strstr(j, "\"control\": [\"posture+reflex\", \"none\"]"));
    free(j);
    rc = hn_test_run(out, sizeof out,
                     "%s compare models/female35_active.yaml models/male50.yaml --case 3 "
                     "--duration-ms 120 --control posture+reflex --out %s --quiet",
                     HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_non_null(strstr(out, "M2 male50 [posture+reflex]"));
    assert_null(strstr(out, "different neck control"));
}

static void no_output(const char *pdf, const char *json)
{
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", pdf);
    assert_false(hn_test_exists(pdf));
    assert_false(hn_test_exists(tmp));
    if (json) {
        assert_false(hn_test_exists(json));
        snprintf(tmp, sizeof tmp, "%s.tmp", json);
        assert_false(hn_test_exists(tmp));
    }
}

static void test_bad_calls(void **state)
{
    (void)state;
    char pdf[512], json[512];
    snprintf(pdf, sizeof pdf, "%s/bad.pdf", dir);
    snprintf(json, sizeof json, "%s/bad.json", dir);
    static const struct {
        const char *args; /* X.pdf, X.json: the scratch outputs; S: the scaled model */
        int rc;
        const char *msg;
    } cases[] = {
        {"models/female35.yaml --out X.pdf", 2, "1 MODEL.yaml given; expected at least 2"},
        {"models/female35.yaml S", 2, "no --out COMPARE.pdf given"},
        {"models/female35.yaml S --out cmp.png", 2, "expected a file name ending in .pdf"},
        {"models/female35.yaml S --out X.pdf --json x.txt", 2,
         "expected a file name ending in .json"},
        {"models/female35.yaml S --out X.pdf --bogus", 2, "--bogus: unknown option"},
        {"models/female35.yaml S --out X.pdf --dpi 5", 2,
         "--dpi '5': expected a number from 10 to 1200"},
        {"models/female35.yaml S --out X.pdf --dt-ms 2", 2, "--dt-ms must be 1"},
        {"models/female35.yaml S --out X.pdf --case x", 2, "--case 'x': expected a whole number"},
        {"models/female35.yaml S --out X.pdf --loadcase " JARI " --loadcase " STEMPER
         " --corridors " JARI_COR,
         2, "1 --corridors for 2 load case(s)"},
        {"models/female35.yaml S --out X.pdf --loadcase " JARI " --loadcase " STEMPER
         " --input models/inputs/stemper2004_t1.csv",
         2, "--input replaces the input of one load case"},
        {"a.yaml b.yaml c.yaml d.yaml e.yaml f.yaml g.yaml --out X.pdf", 2,
         "'g.yaml': expected at most 6 MODEL.yaml"},
        {"models/female35.yaml S --out X.pdf --case 9 --json X.json", 2,
         "--case '9': expected one of models/female35.yaml's cases (1, 2, 3, 4, 5)"},
        {"models/female35.yaml models/nope.yaml --out X.pdf --json X.json", 1, "models/nope.yaml"},
        {"models/female35.yaml S --out X.pdf --loadcase models/loadcases/nope.yaml", 1,
         "models/loadcases/nope.yaml"},
        {"models/female35.yaml S --out X.pdf --corridors models/nope.csv --json X.json", 1,
         "models/nope.csv"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        char args[2048] = "";
        size_t o = 0;
        for (const char *p = cases[k].args; *p && o + 600 < sizeof args; p++) {
            if (!strncmp(p, "X.pdf", 5))
                o += (size_t)snprintf(args + o, sizeof args - o, "%s", pdf), p += 4;
            else if (!strncmp(p, "X.json", 6))
                o += (size_t)snprintf(args + o, sizeof args - o, "%s", json), p += 5;
            else if (*p == 'S' && (p[1] == ' ' || !p[1]) && p[-1] == ' ')
                o += (size_t)snprintf(args + o, sizeof args - o, "%s", scaled);
            else
                args[o++] = *p, args[o] = '\0';
        }
        int rc = hn_test_run(out, sizeof out, "%s compare %s --quiet", HN_CLI, args);
        if (rc != cases[k].rc || !strstr(out, cases[k].msg))
            fail_msg("'%s': exit %d (expected %d), expected '%s' in:\n%s", cases[k].args, rc,
                     cases[k].rc, cases[k].msg, out);
        no_output(pdf, json);
    }
    /* --help works and documents the options */
    assert_int_equal(hn_test_run(out, sizeof out, "%s compare --help", HN_CLI), 0);
    contains(out, "--corridors FILE", "--help");
    contains(out, "--json FILE", "--help");
    contains(out, "FIRST model is the reference", "--help");
}

/* A failure half-way through the pages (a folder where a PNG goes) leaves
 * no PDF, no temporary, no page list and no JSON; the pages before it keep
 * their PNGs. */
static void test_failed_run_leaves_nothing(void **state)
{
    (void)state;
    char pdf[512], png[512], json[512], blocker[700], idx[600], o[1024];
    snprintf(pdf, sizeof pdf, "%s/half.pdf", dir);
    snprintf(png, sizeof png, "%s/halfpng", dir);
    snprintf(json, sizeof json, "%s/half.json", dir);
    snprintf(blocker, sizeof blocker, "%s/compare_jari_synthetic_joints.png", png);
    snprintf(idx, sizeof idx, "%s/index.txt", png);
    hn_test_run(o, sizeof o, "mkdir -p '%s'", blocker);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35.yaml %s --out %s --png-dir %s --json %s "
                         "--dpi 20",
                         HN_CLI, scaled, pdf, png, json);
    if (rc != 1 || !strstr(out, "compare_jari_synthetic_joints.png") ||
        !strstr(out, "compare: page 4/"))
        fail_msg("exit %d, expected a failure naming page 5's PNG:\n%s", rc, out);
    no_output(pdf, json);
    assert_false(hn_test_exists(idx));
    /* no new PNG was moved in (reports/document.h), none is left staged */
    snprintf(blocker, sizeof blocker, "%s/compare_jari_synthetic_kinematics.png", png);
    assert_false(hn_test_exists(blocker));
    assert_int_equal(hn_test_run(o, sizeof o, "ls -a '%s' | grep 'new$\\|tmp$'", png), 1);
}

/* The text of pdf's injury-table page (one of its first 12) into text. */
static void injury_page(const char *pdf, char *text, size_t len)
{
    for (int p = 1; p <= 12; p++) {
        hn_test_run(text, len, "pdftotext -f %d -l %d '%s' -", p, p, pdf);
        if (strstr(text, "Injury criteria against their thresholds"))
            return;
    }
    fail_msg("%s: no injury table in its first 12 pages", pdf);
}

/* The reading and the tables say what each model's numbers are:
 * - a per-level model's joints have curves of their own (it said
 *   female35_active's curve was female35's times 1.000, the reference law
 *   no joint of it uses), and the head's pitch inertia is among the
 *   factors;
 * - "a run's end, not a peak" only of the model whose value lies there (it
 *   said so of female35_active's real peak when the reference's was at the
 *   end);
 * - "more" or "less" of the head's turn by magnitude (-4.9° against -9.6°
 *   read "4.7° more");
 * - NIC at its window's end marked ≥ on stdout and in the PDF's injury
 *   table, and not compared, as Nkm at the run's end. */
static void test_reading_says_what_values_are(void **state)
{
    (void)state;
    char pdf[512];
    snprintf(pdf, sizeof pdf, "%s/reading.pdf", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35.yaml models/female35_active.yaml --case 3 "
                         "--out %s --quiet",
                         HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    contains(out, "its joints have curves of their own (stiffness.levels", "reading");
    assert_null(strstr(out, "times 1.000 at every angle"));
    contains(out, "head pitch inertia 0.02 against 0.0157 kg·m²", "reading");
    contains(out,
             "49.7° at 197 ms (a peak; the reference's is a run's end: no difference of peaks)",
             "reading");
    contains(out, "Nkm not compared: the reference's is a run's end", "reading");
    /* nor the head's turn (it said "30.3° less ... by the run's end": a peak
     * against the reference's value at 250 ms) */
    contains(out, "Its head's turn and female35's are not compared", "reading");
    assert_null(strstr(out, "30.3° less"));
    /* a negative value still falling at the run's end is a bound from above
     * (it read "≥ -4.237 at 250") */
    char table[1 << 16];
    injury_page(pdf, table, sizeof table);
    contains(table, "≤ -4.237 at 250", "injury table");
    assert_null(strstr(table, "≥ -"));
    rc = hn_test_run(out, sizeof out,
                     "%s compare models/female35.yaml models/female35_active.yaml --case 3 "
                     "--duration-ms 80 --out %s --quiet",
                     HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    contains(out, "turns its head 4.7° less than female35", "reading");
    contains(out, "≥ 6.097 @80", "table");
    contains(out, "NIC not compared: at its window's end", "reading");
    char text[1 << 16];
    injury_page(pdf, text, sizeof text);
    contains(text, "≥ 6.1", "injury table");
    /* scored over a run shorter than the corridors: said in the reading */
    rc = hn_test_run(out, sizeof out,
                     "%s compare models/female35.yaml models/male50.yaml --case 3 --duration-ms "
                     "150 --corridors " JARI_COR " --out %s --quiet",
                     HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    contains(out, "over the run alone (0-150 ms), shorter than the corridors' window (0-250 ms)",
             "reading");
    contains(text, "(the run's end)", "injury table");
    contains(text, "≥ X: the largest value lies at the", "injury table");
}

/* The load case's own corridor file is read with its corridor_source: on
 * Humm's load case compare scored Stemper's source, the file's first, and
 * said only the file's path. */
static void test_corridor_source_of_the_loadcase(void **state)
{
    (void)state;
    char pdf[512];
    snprintf(pdf, sizeof pdf, "%s/humm.pdf", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s compare models/female35.yaml models/female35_perlevel.yaml --case 3 "
                         "--loadcase models/loadcases/humm2021_female_passive.yaml --corridors "
                         "models/stemper2004/corridors.csv --out %s --quiet",
                         HN_CLI, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    contains(out,
             "Against the corridors (models/stemper2004/corridors.csv, source Humm): no "
             "corridor of head angle rel. T1 there",
             "reading");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_female_against_scaled_male),
        cmocka_unit_test(test_self_comparison),
        cmocka_unit_test(test_mixed_control_is_said),
        cmocka_unit_test(test_bad_calls),
        cmocka_unit_test(test_failed_run_leaves_nothing),
        cmocka_unit_test(test_reading_says_what_values_are),
        cmocka_unit_test(test_corridor_source_of_the_loadcase),
    };
    return cmocka_run_group_tests(tests, group_setup, hn_test_dir_teardown);
}
