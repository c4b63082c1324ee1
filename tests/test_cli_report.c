/*
 * test_cli_report.c - `headneck report` end to end: the PDF opens with the
 * planned page count and every page renders (poppler), the PNGs have the
 * stated size and stable names, every page's footer names model, case(s),
 * input and corridors, synthetic and estimated data are marked; --from
 * reuses a `validate` folder (with its provenance checked) and scores the
 * same; bad calls and failed runs exit non-zero and leave no PDF.
 */
#include "testutil.h"
#include "reports/document.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];

#define DPI 40
#define PASSIVE "models/loadcases/stemper2004_passive.yaml"

/*
 * Cases 3 and 4 against the synthetic corridors plus the passive case 3
 * against Stemper's. The page plan (reports/report.c), counted by hand:
 *   title, summary, torque-angle, damping                              4
 *   synthetic set: input 1; corridor pages 2 cases × 13 channels (the
 *     file's 16 less T1's own x, z, angle) 26; Fig. 16 and both Fig. 17
 *     charts 3; ISO 1; motion 1; injury 2; sensitivity, 4 channels 4   38
 *   passive set: input 1; 7 Stemper channels 7; max |e| bars 1; ISO 1;
 *     motion 1; injury 1                                               12
 *                                                                    = 54
 */
#define FULL_PAGES 54

static void test_report_in_process(void **state)
{
    (void)state;
    char pdf[512], png[512];
    snprintf(pdf, sizeof pdf, "%s/sub/dir/r.pdf", dir); /* folders created */
    snprintf(png, sizeof png, "%s/png", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s report models/female35.yaml --case 3 --case 4 --passive " PASSIVE
                         " --out %s --png-dir %s --dpi %d --date 2026-01-01",
                         HN_CLI, pdf, png, DPI);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    /* progress, then the summary line with what was written */
    assert_non_null(strstr(out, "report: page 1/54 title"));
    assert_non_null(strstr(out, "report: page 54/54"));
    assert_non_null(strstr(out, "(54 pages)"));

    /* the PDF: page count, and poppler renders every page */
    assert_int_equal(hn_test_pdf_pages(pdf), FULL_PAGES);
    char prefix[600], o[4096];
    snprintf(prefix, sizeof prefix, "%s/render/p", dir);
    hn_test_run(o, sizeof o, "mkdir -p '%s/render'", dir);
    if (hn_test_run(o, sizeof o, "pdftoppm -png -r 12 '%s' '%s'", pdf, prefix) != 0)
        fail_msg("pdftoppm: %s", o);
    char rd[600];
    snprintf(rd, sizeof rd, "%s/render", dir);
    assert_int_equal(hn_test_dir_count(rd), FULL_PAGES);

    /* the PNGs: one per page, listed in index.txt, all of the stated size */
    char ip[600];
    snprintf(ip, sizeof ip, "%s/index.txt", png);
    char *index = hn_test_slurp(ip);
    assert_int_equal(hn_test_dir_count(png), FULL_PAGES + 2); /* + index.txt, manifest.json */
    int w_want = (int)lround(297.0 / 25.4 * DPI), h_want = (int)lround(210.0 / 25.4 * DPI);
    int listed = 0;
    for (char *line = strchr(index, '\n'); line && line[1]; line = strchr(line + 1, '\n')) {
        if (line[1] == '#' || !strncmp(line + 1, "page\t", 5))
            continue;
        char name[200];
        int page;
        assert_int_equal(sscanf(line + 1, "%d\t%199[^\t]", &page, name), 2);
        assert_int_equal(page, ++listed);
        char p[800];
        snprintf(p, sizeof p, "%s/%s", png, name);
        int w, h;
        hn_test_png_size(p, &w, &h);
        if (w != w_want || h != h_want)
            fail_msg("%s: %d x %d px, expected %d x %d", name, w, h, w_want, h_want);
    }
    assert_int_equal(listed, FULL_PAGES);
    /* stable, descriptive names */
    static const char *const names[] = {"title",
                                        "summary",
                                        "torque_angle",
                                        "damping",
                                        "input",
                                        "case3_head_rel_t1",
                                        "case4_head_x",
                                        "case4_c2c3",
                                        "max_errors",
                                        "eps",
                                        "norm_scores",
                                        "iso18571",
                                        "motion_case4_case3",
                                        "case3_injury",
                                        "sensitivity_case3_head_rel_t1",
                                        "passive_input",
                                        "passive_case3_head_rel_t1",
                                        "passive_case3_head_x_rel_t1",
                                        "passive_max_errors",
                                        "passive_iso18571",
                                        "passive_motion_case3",
                                        "passive_case3_injury"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++)
        if (!hn_test_page_of(index, names[k]))
            fail_msg("no page %s.png in index.txt", names[k]);
    assert_int_equal(hn_test_page_of(index, "case3_t1_x"), 0); /* T1 is the input, not a response */
    assert_int_equal(hn_test_page_of(index, "torque_angle_levels"), 0); /* a uniform neck */
    assert_true(hn_test_page_of(index, "case3_head_rel_t1") <
                hn_test_page_of(index, "case4_head_x"));

    /* every page: model, case(s), input, corridors and the page number */
    int n;
    char **text = hn_test_pdf_page_texts(pdf, &n);
    assert_int_equal(n, FULL_PAGES);
    for (int i = 0; i < n; i++) {
        char pg[64];
        snprintf(pg, sizeof pg, "page %d of %d", i + 1, FULL_PAGES);
        const char *t = text[i];
        if (!strstr(t, "model female35 (models/female35.yaml)") || !strstr(t, pg) ||
            !(strstr(t, "input") && strstr(t, "corridors")) || !(strstr(t, "case")))
            fail_msg("page %d's footer lacks model, case, input, corridors or its number:\n%s",
                     i + 1, t);
    }
    /* the title page and the summary name the cases this report ran (it said "all cases") */
    for (int pg = 0; pg < 2; pg++)
        if (!strstr(text[pg], "model female35 (models/female35.yaml) · cases 3, 4 ·") ||
            strstr(text[pg], "all cases"))
            fail_msg("page %d's footer: %s", pg + 1, text[pg]);
    /* the synthetic set's pages are marked, the passive set's are not */
    const char *t = text[hn_test_page_of(index, "case3_head_rel_t1") - 1];
    assert_non_null(strstr(t, "SYNTHETIC DATA"));
    assert_non_null(strstr(t, "jari_synthetic_corridors.csv [SYNTHETIC]"));
    assert_non_null(strstr(t, "input models/inputs/jari_synthetic_t1.csv [SYNTHETIC]"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    assert_non_null(strstr(t, "case 3 "));
    t = text[hn_test_page_of(index, "passive_case3_head_rel_t1") - 1];
    assert_null(strstr(t, "SYNTHETIC"));
    assert_non_null(strstr(t, "corridors models/stemper2004/corridors.csv"));
    assert_non_null(strstr(t, "input models/inputs/stemper2004_t1.csv"));
    assert_non_null(strstr(t, "Stemper corridor"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    /* the input page of real data is not marked; the model-only pages
     * name no input but mark the estimates */
    assert_null(strstr(text[hn_test_page_of(index, "passive_input") - 1], "SYNTHETIC DATA"));
    assert_non_null(strstr(text[hn_test_page_of(index, "input") - 1], "SYNTHETIC DATA"));
    /* a sled curve the same as T1's is said so (hidden under it, the legend
     * listed a curve the page did not show); the JARI sled differs */
    assert_non_null(strstr(text[hn_test_page_of(index, "passive_input") - 1],
                           "sled, along the rails (+ forward): the same as T1 a"));
    assert_null(strstr(text[hn_test_page_of(index, "input") - 1], "the same as T1"));
    t = text[hn_test_page_of(index, "torque_angle") - 1];
    assert_non_null(strstr(t, "input: none (model functions only)"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    /* the title page: tags, sources, the given date */
    t = text[0];
    assert_non_null(strstr(t, "2026-01-01"));
    assert_non_null(strstr(t, "head.mass_kg"));
    assert_non_null(strstr(t, "stemper2004_passive (models/loadcases/stemper2004_passive.yaml)"));
    assert_non_null(strstr(t, "SYNTHETIC: a virtual population of female35, not volunteers"));
    /* how the cases ran, for each set (it was said nowhere in the report) */
    assert_non_null(strstr(t, "Run"));
    assert_non_null(strstr(t, "control none · cvode rtol 1e-05 atol 1e-06 · dynamics chain"));
    /* the summary: both sets, the synthetic best case marked as what it is,
     * and the intercepts Nkm used */
    t = text[1];
    assert_non_null(strstr(t, "stemper2004_passive"));
    assert_non_null(
        strstr(t, "◀ best: a pipeline check against the model's own virtual population"));
    assert_non_null(strstr(t, "562 N, 47.8 N·m flexion, 25.8 N·m extension (E"));
    /* case 3's Nkm lies at the run's end: a bound, marked (it read as a peak) */
    if (!strstr(t, "≥ 0.274 (NEA)") || !strstr(t, "≥: a maximum at its window's or the run's end"))
        fail_msg("%s", t);
    /* the injury page: the window, the filter classes, the intercepts */
    t = text[hn_test_page_of(index, "case3_injury") - 1];
    assert_non_null(strstr(t, "CFC 60"));
    assert_non_null(strstr(t, "CFC 1000"));
    assert_non_null(strstr(t, "CFC 600"));
    assert_non_null(strstr(t, "intercepts 562 N, 47.8 / 25.8 N·m (E)"));
    assert_non_null(strstr(t, "window end"));
    hn_test_free_texts(text, n);
    free(index);
}

/*
 * female35_active's own pages: case 3 against the synthetic corridors, the
 * passive case 3 against Stemper's and against Humm's (control none from
 * the load cases), the at-rest page. Counted by hand:
 *   title, summary, torque-angle, each joint's torque-angle, damping    5
 *   at rest (after the model's functions)                               1
 *   cases: input 1; 13 corridor pages; Fig. 16, both Fig. 17 charts 3;
 *     ISO 1; motion 1; injury 1                                        20
 *   Stemper: input 1; 7 channels; max |e| 1; ISO 1; motion 1; injury 1  12
 *   Humm: input 1; 5 channels (C2-C3 .. C6-C7); the same 4 more         10
 *                                                                    = 48
 */
static void test_active_pages(void **state)
{
    (void)state;
    char pdf[512], png[512];
    snprintf(pdf, sizeof pdf, "%s/active.pdf", dir);
    snprintf(png, sizeof png, "%s/active_png", dir);
    int rc = hn_test_run(
        out, sizeof out,
        "%s report models/female35_active.yaml --case 3 --no-sensitivity --passive " PASSIVE
        " --passive models/loadcases/humm2021_female_passive.yaml --at-rest "
        "models/loadcases/at_rest.yaml --out %s --png-dir %s --dpi %d --quiet",
        HN_CLI, pdf, png, DPI);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    assert_int_equal(hn_test_pdf_pages(pdf), 48);
    /* the at-rest figures on stdout, after the summary line */
    assert_non_null(strstr(out, "at rest (case 3, 5 s, models/loadcases/at_rest.yaml): control "
                                "posture: head angle rel. T1 changes by at most"));
    assert_non_null(strstr(out, "(< 1 deg); load on T1 -Fz = 40.5447 N = 100.0000 % of W"));
    assert_non_null(strstr(out, "(within 1 %)"));
    char ip[600];
    snprintf(ip, sizeof ip, "%s/index.txt", png);
    char *index = hn_test_slurp(ip);
    assert_non_null(index);
    static const char *const names[] = {
        "torque_angle_levels", "passive_case3_head_rel_t1", "passive2_input", "passive2_case3_c2c3",
        "passive2_case3_c6c7", "passive2_iso18571",         "at_rest"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++)
        if (!hn_test_page_of(index, names[k]))
            fail_msg("no page %s.png in index.txt:\n%s", names[k], index);
    assert_true(hn_test_page_of(index, "torque_angle_levels") ==
                hn_test_page_of(index, "torque_angle") + 1);
    assert_true(hn_test_page_of(index, "at_rest") == hn_test_page_of(index, "damping") + 1);
    assert_true(hn_test_page_of(index, "input") == hn_test_page_of(index, "at_rest") + 1);
    int n;
    char **text = hn_test_pdf_page_texts(pdf, &n);
    assert_int_equal(n, 48);
    /* each joint's curve, its range of motion, marked as estimates */
    const char *t = text[hn_test_page_of(index, "torque_angle_levels") - 1];
    assert_non_null(strstr(t, "C0–C1: RoM +9.4° / -14.9°"));
    assert_non_null(strstr(t, "C7–T1: RoM"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    /* Humm's set: its corridors, estimates marked */
    t = text[hn_test_page_of(index, "passive2_case3_c2c3") - 1];
    assert_non_null(strstr(t, "humm2021_female_passive"));
    assert_non_null(strstr(t, "Humm corridor"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    /* the at-rest page: both figures met, the static value, synthetic and
     * estimated marked, its load case in the footer */
    t = text[hn_test_page_of(index, "at_rest") - 1];
    assert_non_null(strstr(t, "below 1° (met)"));
    assert_non_null(strstr(t, "within 1 %: met"));
    assert_non_null(strstr(t, "4.1330 kg × 9.81 m/s² = 40.5447 N"));
    assert_non_null(strstr(t, "SYNTHETIC DATA"));
    assert_non_null(strstr(t, "ESTIMATED (E)"));
    assert_non_null(strstr(t, "load case at_rest (models/loadcases/at_rest.yaml)"));
    hn_test_free_texts(text, n);
    free(index);
}

/* validate, then report --from its folder: the same scores as a run in
 * process (the CSV keeps 9 digits; the summary shows 4). */
static void test_report_from_validate(void **state)
{
    (void)state;
    char vd[512], pdf_a[512], pdf_b[512];
    snprintf(vd, sizeof vd, "%s/val", dir);
    snprintf(pdf_a, sizeof pdf_a, "%s/from.pdf", dir);
    snprintf(pdf_b, sizeof pdf_b, "%s/run.pdf", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s validate models/female35.yaml --case 3 --case 5 --out %s --quiet",
                         HN_CLI, vd);
    if (rc != 0)
        fail_msg("validate: exit %d: %s", rc, out);
    const char *common = "--case 3 --case 5 --no-sensitivity --date D --quiet";
    rc = hn_test_run(out, sizeof out, "%s report models/female35.yaml --from %s %s --out %s",
                     HN_CLI, vd, common, pdf_a);
    if (rc != 0)
        fail_msg("report --from: exit %d: %s", rc, out);
    rc = hn_test_run(out, sizeof out, "%s report models/female35.yaml %s --out %s", HN_CLI, common,
                     pdf_b);
    if (rc != 0)
        fail_msg("report: exit %d: %s", rc, out);
    /* 4 + input 1 + 2 × 13 corridor pages + 3 score charts + ISO + motion
     * (cases 3 and 5: the first two, as case 4 is not in) + 2 injury = 38 */
    assert_int_equal(hn_test_pdf_pages(pdf_a), 38);
    assert_int_equal(hn_test_pdf_pages(pdf_b), 38);
    int na, nb;
    char **a = hn_test_pdf_page_texts(pdf_a, &na), **b = hn_test_pdf_page_texts(pdf_b, &nb);
    assert_int_equal(na, nb);
    assert_string_equal(a[1], b[1]); /* the summary table, digit for digit */
    /* and it shows validate's numbers: case 3's S from scores.json */
    char sj[600];
    snprintf(sj, sizeof sj, "%s/scores.json", vd);
    char *json = hn_test_slurp(sj);
    const char *c3 = strstr(json, "\"3\"");
    assert_non_null(c3);
    const char *s = strstr(c3, "\"S\":");
    assert_non_null(s);
    char want[32];
    snprintf(want, sizeof want, "%.4g", strtod(s + 4, NULL));
    if (!strstr(a[1], want))
        fail_msg("summary lacks case 3's S = %s:\n%s", want, a[1]);
    free(json);
    hn_test_free_texts(a, na);
    hn_test_free_texts(b, nb);
    /* a case the folder lacks: refused, and the progress line before it
     * says the cases are to be read, not that they were ("5 case(s) read
     * from DIR", then the refusal) */
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35.yaml --from %s --case 1 --no-sensitivity --out %s",
                     HN_CLI, vd, pdf_a);
    if (rc == 0 || !strstr(out, "report: female35, 1 case(s), to be read from ") ||
        !strstr(out, "case1.csv"))
        fail_msg("report --from, case 1: exit %d: %s", rc, out);
    /* its PNGs into validate's folder: refused, validate's manifest kept
     * (the PNG set's manifest replaced it) */
    snprintf(sj, sizeof sj, "%s/manifest.json", vd);
    char *manifest = hn_test_slurp(sj);
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35.yaml --from %s --case 3 --no-sensitivity --out %s "
                     "--png-dir %s --quiet",
                     HN_CLI, vd, pdf_a, vd);
    if (rc != 2 || !strstr(out, "holds the output set of another command, validate"))
        fail_msg("report --png-dir into validate's folder: exit %d: %s", rc, out);
    char *kept = hn_test_slurp(sj);
    assert_string_equal(manifest, kept);
    free(manifest);
    free(kept);
}

/* --from checks the CSVs' provenance against the model and the options,
 * the run options included. */
static void test_from_provenance(void **state)
{
    (void)state;
    char vd[512], bad[512], pdf[512], o[4096];
    snprintf(vd, sizeof vd, "%s/val", dir); /* from test_report_from_validate */
    snprintf(bad, sizeof bad, "%s/bad", dir);
    snprintf(pdf, sizeof pdf, "%s/bad.pdf", dir);
    hn_test_run(o, sizeof o, "rm -rf '%s' && mkdir -p '%s'", bad, bad);
    static const struct {
        const char *edit; /* shell command making bad/case3.csv from val/case3.csv */
        const char *opts;
        const char *msg;
    } cases[] = {
        {"cp '%s/case3.csv' '%s/case4.csv'", "--case 4", "provenance says case '3', expected 4"},
        {"sed 's/^# model: female35$/# model: male50/' '%s/case3.csv' > '%s/case3.csv'", "--case 3",
         "made with model 'male50', not 'female35'"},
        {"grep -v '^#' '%s/case3.csv' > '%s/case3.csv'", "--case 3", "no provenance lines"},
        /* a model file of the same name with other numbers (a gain, a load
         * cell): its parameters were drawn beside the other file's curves */
        {"sed 's/^# model_fingerprint: [0-9a-f]*/# model_fingerprint: 0123456789abcdef/' "
         "'%s/case3.csv' > '%s/case3.csv'",
         "--case 3",
         "run with the numbers of models/female35.yaml (model_fingerprint 0123456789abcdef), not "
         "those of models/female35.yaml"},
        {"grep -v '^# model_fingerprint' '%s/case3.csv' > '%s/case3.csv'", "--case 3",
         "no '# model_fingerprint:' line"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --loadcase " PASSIVE,
         "was run with load case"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --input models/inputs/stemper2004_t1.csv",
         "was run with input"},
        {"sed '/^5,/d' '%s/case3.csv' > '%s/case3.csv'", "--case 3", "expected 1 ms rows from 0"},
        {"true '%s' '%s'", "--case 3", "case3.csv: No such file"},
        /* a channel validate writes, missing: its page went without a word, the
         * NIC curve left the injury page beside a NIC_max from another column */
        {"awk -F, -v OFS=, '/^#/{print;next} !k{for(i=1;i<=NF;i++) if($i==\"nic_m2ps2\") k=i} "
         "{for(i=k;i<NF;i++) $i=$(i+1); NF--; print}' '%s/case3.csv' > '%s/case3.csv'",
         "--case 3", "case3.csv: no column nic_m2ps2, which `headneck validate` writes"},
        /* run options the CSVs were not run with (the stiffness study would
         * run with them, the pages would show the CSVs' runs) */
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --rtol 1e-8",
         "run with integrator 'cvode rtol 1e-05 atol 1e-06', not the options' 'cvode rtol 1e-08 "
         "atol 1e-06' (--integrator, --rtol, --atol)"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --dynamics simbody",
         "run with dynamics 'chain', not the options' 'simbody'"},
        {"sed '/^# dynamics/a # control: posture (edited)' '%s/case3.csv' > '%s/case3.csv'",
         "--case 3 --control none", "run with control 'posture', not the options' 'none'"},
        /* without --control, the CSVs' own, one for all of them */
        {"d='%s' b='%s'; sed '/^# dynamics/a # control: posture (edited)' \"$d/case3.csv\" > "
         "\"$b/case3.csv\" && cp \"$d/case5.csv\" \"$b/case5.csv\"",
         "--case 3 --case 5", "case5.csv: run with control 'none', but case3.csv with 'posture'"},
        {"sed '/^# dynamics/a # control: stiff (edited)' '%s/case3.csv' > '%s/case3.csv'",
         "--case 3", "control 'stiff': expected none, posture or posture+reflex"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --duration-ms 200",
         "a run of 250 ms, not the options' 200 ms (--duration-ms)"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --nkm-intercepts male",
         "run with nkm_intercepts_N_Nm '562,47.8,25.8', not the options' '845,88.1,47.5'"},
        {"cp '%s/case3.csv' '%s/case3.csv'", "--case 3 --load-cell-offset-mm 17.78,0",
         "run with load_cell_offset_mm 'none', not the options' '17.78,0'"},
        /* a run with a head restraint: its curves read as the free neck's, its
         * sensitivity pages ran without one (it drew them, in silence) */
        {"sed '/^# dynamics/a # head_restraint: the test; backset 5 mm, height 30 mm' '%s/case3.csv'"
         " > '%s/case3.csv'",
         "--case 3", "case3.csv: run with a head restraint (its '# head_restraint: the test"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        hn_test_run(o, sizeof o, "rm -f '%s'/*.csv", bad);
        char cmd[2048];
        snprintf(cmd, sizeof cmd, cases[k].edit, vd, bad);
        if (hn_test_run(o, sizeof o, "%s", cmd) != 0)
            fail_msg("%s: %s", cmd, o);
        int rc = hn_test_run(
            out, sizeof out,
            "%s report models/female35.yaml --from %s %s --no-sensitivity --out %s --quiet", HN_CLI,
            bad, cases[k].opts, pdf);
        if (rc == 0 || !strstr(out, cases[k].msg))
            fail_msg("case %zu (%s): exit %d, expected '%s' in:\n%s", k, cases[k].opts, rc,
                     cases[k].msg, out);
        assert_false(hn_test_exists(pdf));
    }
}

/* Failed runs leave neither the PDF nor its temporary, nor a page list:
 * one whose CSV lacks a joint channel the motion page needs (found while
 * planning), and one that fails half-way through drawing. */
/* Without --control, report --from runs its stiffness study under the
 * CSVs' control mode, as it takes their load case and input: female35_active
 * validated with --control none gives the sensitivity pages of a report run
 * with --control none, pixel for pixel (the model file's posture+reflex,
 * before). */
static void test_from_takes_the_csvs_control(void **state)
{
    (void)state;
    char vd[512];
    snprintf(vd, sizeof vd, "%s/val_none", dir);
    int rc = hn_test_run(
        out, sizeof out,
        "%s validate models/female35_active.yaml --case 3 --control none --out %s --quiet", HN_CLI,
        vd);
    if (rc != 0)
        fail_msg("validate: exit %d: %s", rc, out);
    const char *common = "--case 3 --sensitivity-case 3 --scales 1 --date D --quiet";
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35_active.yaml --from %s %s --out %s/f.pdf "
                     "--png-dir %s/f_png",
                     HN_CLI, vd, common, dir, dir);
    if (rc != 0)
        fail_msg("report --from: exit %d: %s", rc, out);
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35_active.yaml --control none %s --out %s/n.pdf "
                     "--png-dir %s/n_png",
                     HN_CLI, common, dir, dir);
    if (rc != 0)
        fail_msg("report --control none: exit %d: %s", rc, out);
    static const char *const pages[] = {"sensitivity_case3_head_rel_t1.png",
                                        "sensitivity_case3_head_x.png"};
    for (int k = 0; k < 2; k++) {
        char a[700], b[700];
        snprintf(a, sizeof a, "%s/f_png/%s", dir, pages[k]);
        snprintf(b, sizeof b, "%s/n_png/%s", dir, pages[k]);
        rc = hn_test_run(out, sizeof out, "cmp '%s' '%s'", a, b);
        if (rc != 0)
            fail_msg("%s: the study from the CSVs differs from --control none's: %s", pages[k],
                     out);
    }
}

static void test_failed_run_leaves_no_pdf(void **state)
{
    (void)state;
    char vd[512], bad[512], pdf[512], tmp[600], png[512], idx[600], o[4096];
    snprintf(vd, sizeof vd, "%s/val", dir);
    snprintf(bad, sizeof bad, "%s/nojoint", dir);
    snprintf(pdf, sizeof pdf, "%s/half.pdf", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", pdf);
    snprintf(png, sizeof png, "%s/halfpng", dir);
    snprintf(idx, sizeof idx, "%s/index.txt", png);
    /* drop the c0c1_deg column (the 10th) */
    if (hn_test_run(o, sizeof o,
                    "mkdir -p '%s' && awk -F, 'BEGIN{OFS=\",\"} /^#/{print; next} "
                    "{$10=\"\"; sub(/,,/, \",\"); print}' '%s/case3.csv' > '%s/case3.csv'",
                    bad, vd, bad) != 0)
        fail_msg("%s", o);
    char csv[600];
    snprintf(csv, sizeof csv, "%s/case3.csv", bad);
    char *text = hn_test_slurp(csv);
    assert_null(strstr(text, "c0c1_deg"));
    assert_non_null(strstr(text, "c1c2_deg"));
    free(text);
    int rc =
        hn_test_run(out, sizeof out,
                    "%s report models/female35.yaml --from %s --case 3 --no-sensitivity --out %s "
                    "--png-dir %s --dpi 20 --quiet",
                    HN_CLI, bad, pdf, png);
    if (rc == 0 || !strstr(out, "c0c1_deg"))
        fail_msg("exit %d, expected an error naming c0c1_deg:\n%s", rc, out);
    assert_false(hn_test_exists(pdf));
    assert_false(hn_test_exists(tmp));
    assert_false(hn_test_exists(idx));
    /* a run shorter than the corridors' window is refused, as validate
     * refuses it (the report scored [0, 100 ms], called it S and did not
     * say T); --T-ms within the run is the way */
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35.yaml --case 3 --no-sensitivity --duration-ms 100 "
                     "--out %s --quiet",
                     HN_CLI, pdf);
    if (rc == 0 || !strstr(out, "its scores' window is 0-250 ms (what its corridors cover), "
                                "longer than the 100 ms simulated"))
        fail_msg("exit %d, expected the window refused:\n%s", rc, out);
    assert_false(hn_test_exists(pdf));

    /* A failure after the pages are drawn: a folder where page 7's PNG goes
     * is found before any new PNG replaces an old one or the PDF is kept. */
    char blocker[700];
    snprintf(blocker, sizeof blocker, "%s/case3_head_z.png", png);
    hn_test_run(o, sizeof o, "mkdir -p '%s'", blocker);
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35.yaml --from %s --case 3 --no-sensitivity --out %s "
                     "--png-dir %s --dpi 20",
                     HN_CLI, vd, pdf, png);
    if (rc == 0 || !strstr(out, "case3_head_z.png") || !strstr(out, "report: page 6/"))
        fail_msg("exit %d, expected a failure naming page 7's PNG:\n%s", rc, out);
    assert_false(hn_test_exists(pdf));
    assert_false(hn_test_exists(tmp));
    assert_false(hn_test_exists(idx));
    /* no new PNG was moved in and none is left staged; the list is absent */
    snprintf(blocker, sizeof blocker, "%s/case3_head_x.png", png);
    assert_false(hn_test_exists(blocker));
    assert_int_equal(hn_test_run(o, sizeof o, "ls -a '%s' | grep -c 'new\\|tmp'", png), 1);
}

/* SIGINT or SIGTERM during a real report run: exit 130 or 143, no PDF, no
 * temporary or staged file, and the PNG folder of an earlier complete run
 * exactly as it was (its files and their contents). */
static void test_interrupted_report_leaves_the_earlier_run(void **state)
{
    (void)state;
    char vd[512], pdf[512], png[512], o[4096], before[4096], after[4096];
    snprintf(vd, sizeof vd, "%s/val", dir);
    snprintf(pdf, sizeof pdf, "%s/intr.pdf", dir);
    snprintf(png, sizeof png, "%s/intrpng", dir);
    const char *base =
        "%s report models/female35.yaml --from %s --case 3 --case 5 --no-sensitivity --out %s "
        "--png-dir %s --dpi %d";
    char cmd[2048];
    snprintf(cmd, sizeof cmd, base, HN_CLI, vd, pdf, png, 20);
    assert_int_equal(hn_test_run(o, sizeof o, "%s --quiet", cmd), 0); /* the earlier run */
    assert_int_equal(hn_test_run(before, sizeof before, "cd '%s' && md5sum * | sort", png), 0);
    const int sigs[2] = {SIGINT, SIGTERM};
    for (int k = 0; k < 2; k++) {
        snprintf(cmd, sizeof cmd, base, HN_CLI, vd, pdf, png, 150);
        int rc = hn_test_run(o, sizeof o,
                             "%s 2> '%s/intr.err' & pid=$!; "
                             "for i in $(seq 600); do grep -q 'page 4/' '%s/intr.err' && break; "
                             "sleep 0.02; done; kill -%d $pid; wait $pid; echo \"exit $?\"",
                             cmd, dir, dir, sigs[k]);
        (void)rc;
        char want[32];
        snprintf(want, sizeof want, "exit %d", 128 + sigs[k]);
        if (!strstr(o, want))
            fail_msg("signal %d: expected '%s':\n%s", sigs[k], want, o);
        char tmp[600];
        snprintf(tmp, sizeof tmp, "%s.tmp", pdf);
        assert_false(hn_test_exists(tmp));
        assert_int_equal(hn_test_run(after, sizeof after, "cd '%s' && md5sum * | sort", png), 0);
        if (strcmp(before, after))
            fail_msg("signal %d changed the PNG folder:\nbefore\n%s\nafter\n%s", sigs[k], before,
                     after);
        if (hn_test_run(o, sizeof o, "ls -a '%s' '%s' | grep 'tmp$\\|new$'", png, dir) != 1)
            fail_msg("signal %d left temporary files:\n%s", sigs[k], o);
    }
}

static void test_bad_calls(void **state)
{
    (void)state;
    char file[512], pdf[512], o[256];
    snprintf(file, sizeof file, "%s/plain_file", dir);
    hn_test_write(file, "not a folder\n");
    snprintf(pdf, sizeof pdf, "%s/x.pdf", dir);
    static const struct {
        const char *args; /* %s: the plain file (some), then nothing */
        int rc;
        const char *msg;
    } cases[] = {
        {"models/female35.yaml --all", 2, "no --out REPORT.pdf given"},
        {"--out X.pdf", 2, "no MODEL.yaml given"},
        {"models/female35.yaml --out report.png", 2, "expected a file name ending in .pdf"},
        {"models/female35.yaml --out X.pdf --bogus", 2, "--bogus: unknown option"},
        {"models/female35.yaml --out X.pdf --dpi 5", 2,
         "--dpi '5': expected a number from 10 to 1200"},
        {"models/female35.yaml --out X.pdf --scales 0.4,zero", 2,
         "--scales '0.4,zero': expected 1 to 6 numbers > 0 and <= 10, separated by commas"},
        {"models/female35.yaml --out X.pdf --scales 0.4,-1", 2,
         "--scales '0.4,-1': expected 1 to 6"},
        {"models/female35.yaml --out X.pdf --scales 1,2,3,4,5,6,7", 2, "expected 1 to 6 numbers"},
        {"models/female35.yaml --out X.pdf --from-passive d", 2, "needs --passive LOADCASE"},
        {"models/female35.yaml --out X.pdf --dt-ms 2", 2, "--dt-ms must be 1"},
        {"models/female35.yaml --out X.pdf --motion 4.5", 2,
         "--motion '4.5': expected 1 to 2 whole numbers, separated by commas"},
        {"models/female35.yaml --out X.pdf --motion 1,2,3", 2, "--motion '1,2,3': expected 1 to 2"},
        {"models/female35.yaml --out X.pdf --case 9", 2,
         "--case '9': expected one of models/female35.yaml's cases (1, 2, 3, 4, 5)"},
        {"models/female35.yaml --out X.pdf --sensitivity-case 7", 2,
         "--sensitivity-case '7': expected one of"},
        {"models/female35.yaml --out X.pdf --case 3 --case 3", 2, "--case 3: given twice"},
        {"models/female35.yaml --out X.pdf --case 3 --motion 4 --no-sensitivity", 1,
         "--motion: case 4 is not among the report's cases"},
        {"models/female35.yaml --out X.pdf --case 3 --channels head_x_mm,nope --no-sensitivity", 1,
         "'nope' is not a scored channel"},
        /* an empty list drew no corridor page, exit 0 */
        {"models/female35.yaml --out X.pdf --case 3 --channels '' --no-sensitivity", 1,
         "--channels '': expected channel names (comma-separated) or 'all'"},
        {"models/nope.yaml --out X.pdf", 1, "models/nope.yaml"},
        {"models/female35.yaml --out X.pdf --passive models/loadcases/nope.yaml", 1,
         "models/loadcases/nope.yaml"},
        {"models/female35.yaml --out X.pdf --corridors models/nope.csv", 1, "models/nope.csv"},
        {"models/female35.yaml --out X.pdf --passive a --passive b --passive c --passive d", 2,
         "--passive at most 3 times"},
        {"models/female35.yaml --out X.pdf --passive a --passive b --from-passive d", 2,
         "--from-passive needs --passive LOADCASE, once"},
        /* they were taken in order (--all --case 3: case 3; --case 3 --all: every case)
         * or ignored (--passive-case alone) */
        {"models/female35.yaml --out X.pdf --all --case 3", 2,
         "--case and --all: give one (--all is every case)"},
        {"models/female35.yaml --out X.pdf --passive-case 3", 2,
         "--passive-case needs --passive LOADCASE"},
        /* a table corridor file has no sources: a --source was ignored, a bogus one ran */
        {"models/female35.yaml --out X.pdf --case 3 --source Bogus --no-sensitivity", 1,
         "a table of corridors (lo/hi or mean/SD), which has no sources: the source 'Bogus'"},
        {"models/female35.yaml --out X.pdf --case 3 --no-sensitivity --at-rest "
         "models/loadcases/at_rest.yaml",
         1, "has no control block"},
        {"models/female35_active.yaml --out X.pdf --case 3 --no-sensitivity --at-rest " PASSIVE, 1,
         "covers 1 s, the at-rest run 5 s"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        char args[1024];
        snprintf(args, sizeof args, "%s", cases[k].args);
        char *x = strstr(args, "X.pdf");
        if (x) { /* the scratch PDF path */
            char rest[1024];
            snprintf(rest, sizeof rest, "%s", x + 5);
            snprintf(x, sizeof args - (size_t)(x - args), "%s%s", pdf, rest);
        }
        int rc = hn_test_run(out, sizeof out, "%s report %s --quiet", HN_CLI, args);
        if (rc != cases[k].rc || !strstr(out, cases[k].msg))
            fail_msg("'%s': exit %d (expected %d), expected '%s' in:\n%s", cases[k].args, rc,
                     cases[k].rc, cases[k].msg, out);
        assert_false(hn_test_exists(pdf));
    }
    /* output folders that cannot be made: a plain file in the way */
    int rc = hn_test_run(out, sizeof out, "%s report models/female35.yaml --out %s/r.pdf --quiet",
                         HN_CLI, file);
    if (rc != 1 || !strstr(out, "cannot create the folder: Not a directory"))
        fail_msg("--out under a file: exit %d:\n%s", rc, out);
    rc =
        hn_test_run(out, sizeof out, "%s report models/female35.yaml --out %s --png-dir %s --quiet",
                    HN_CLI, pdf, file);
    if (rc != 2 || !strstr(out, "--png-dir") || !strstr(out, "expected a folder; it is a file"))
        fail_msg("--png-dir a file: exit %d:\n%s", rc, out); /* bad usage (it was exit 1) */
    assert_false(hn_test_exists(pdf));
    /* --help works and documents the options */
    assert_int_equal(hn_test_run(out, sizeof out, "%s report --help", HN_CLI), 0);
    assert_non_null(strstr(out, "--png-dir DIR"));
    assert_non_null(strstr(out, "--from DIR"));
    (void)o;
}

/* A load case that says synthetic: true marks the input page and the injury
 * page too (the two read the input alone, which said nothing). */
/* index.txt is plain text: a page title with markup (a user's corridor of
 * the upper-neck moment: "Upper-neck moment M<sub>y</sub>") is listed
 * without it, its entities as characters. */
static void test_index_titles_are_plain_text(void **state)
{
    (void)state;
    char cor[600], pdf[600], png[600], ip[700];
    snprintf(cor, sizeof cor, "%s/my_corridor.csv", dir);
    snprintf(pdf, sizeof pdf, "%s/my.pdf", dir);
    snprintf(png, sizeof png, "%s/my_png", dir);
    hn_test_write(cor, "time_ms,upper_neck_my_Nm_lo,upper_neck_my_Nm_hi,head_x_mm_lo,head_x_mm_hi\n"
                       "0,-5,5,-300,10\n250,-5,5,-300,10\n");
    int rc = hn_test_run(out, sizeof out,
                         "%s report models/female35.yaml --case 3 --corridors %s --no-sensitivity "
                         "--out %s --png-dir %s --dpi 20 --quiet",
                         HN_CLI, cor, pdf, png);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    snprintf(ip, sizeof ip, "%s/index.txt", png);
    char *index = hn_test_slurp(ip);
    if (!strstr(index, "\tcase3_upper_neck_my.png\tUpper-neck moment My, case 3") ||
        strchr(index, '<') || strstr(index, "&amp;"))
        fail_msg("index.txt:\n%s", index);
    free(index);
    char plain[64];
    hn_doc_plain_text("NIC<sub>max</sub> &amp; N<sub>km</sub> &lt; 1", plain, sizeof plain);
    assert_string_equal(plain, "NICmax & Nkm < 1");
    hn_doc_plain_text("M<sub>y</sub>", plain, 3); /* cut to fit */
    assert_string_equal(plain, "My");
}

/* A model under a path of about 800 characters: the title page shortens
 * its file lines (it failed, "75 parameters do not fit on the page"). */
static void test_long_model_path(void **state)
{
    (void)state;
    char deep[1200], pdf[1300];
    int n = snprintf(deep, sizeof deep, "%s", dir);
    for (int k = 0; k < 12; k++)
        n += snprintf(deep + n, sizeof deep - (size_t)n, "/%060d", k);
    int rc = hn_test_run(out, sizeof out, "mkdir -p %s && ln -s %s/models %s/models", deep,
                         HN_SOURCE_DIR, deep);
    assert_int_equal(rc, 0);
    snprintf(pdf, sizeof pdf, "%s/long.pdf", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s report %s/models/female35.yaml --case 3 --no-sensitivity --out %s --quiet",
                     HN_CLI, deep, pdf);
    if (rc != 0)
        fail_msg("a model path of %zu characters: exit %d: %s", strlen(deep) + 23, rc, out);
    int np = 0;
    char **pages = hn_test_pdf_page_texts(pdf, &np);
    assert_true(np > 1);
    assert_non_null(strstr(pages[0], "\xe2\x80\xa6")); /* the middle of the path cut */
    assert_non_null(strstr(pages[0], "female35.yaml"));
    hn_test_free_texts(pages, np);
}

static void test_synthetic_loadcase_marks_every_page(void **state)
{
    (void)state;
    char lc[512], pdf[512];
    snprintf(lc, sizeof lc, "%s/models/loadcases/flagged.yaml", dir);
    char mk[2048];
    snprintf(mk, sizeof mk,
             "mkdir -p %s/models/loadcases %s/models/inputs %s/models/stemper2004 && cp "
             "models/inputs/stemper2004_t1.csv %s/models/inputs/ && cp "
             "models/stemper2004/corridors.csv %s/models/stemper2004/",
             dir, dir, dir, dir, dir);
    assert_int_equal(hn_test_run(out, sizeof out, "%s", mk), 0);
    hn_test_write_edited("models/loadcases/stemper2004_passive.yaml", lc, "synthetic: false",
                         "synthetic: true");
    snprintf(pdf, sizeof pdf, "%s/flagged.pdf", dir);
    int rc = hn_test_run(out, sizeof out,
                         "%s report models/female35.yaml --case 3 --loadcase %s "
                         "--no-sensitivity --out %s --quiet",
                         HN_CLI, lc, pdf);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    int n;
    char **page = hn_test_pdf_page_texts(pdf, &n);
    for (int k = 0; k < n; k++)
        if ((strstr(page[k], "T1 input accelerations") || strstr(page[k], "Injury criteria")) &&
            !strstr(page[k], "SYNTHETIC DATA"))
            fail_msg("page %d shows the synthetic run unmarked: %.200s", k + 1, page[k]);
    hn_test_free_texts(page, n);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_report_in_process),
        cmocka_unit_test(test_synthetic_loadcase_marks_every_page),
        cmocka_unit_test(test_index_titles_are_plain_text),
        cmocka_unit_test(test_long_model_path),
        cmocka_unit_test(test_active_pages),
        cmocka_unit_test(test_report_from_validate),
        cmocka_unit_test(test_from_provenance),
        cmocka_unit_test(test_from_takes_the_csvs_control),
        cmocka_unit_test(test_failed_run_leaves_no_pdf),
        cmocka_unit_test(test_interrupted_report_leaves_the_earlier_run),
        cmocka_unit_test(test_bad_calls),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
