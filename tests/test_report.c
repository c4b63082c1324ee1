/*
 * test_report.c - the validation report (reports/report.h): channel names,
 * stems and the corridor-page filter; then hn_report_write end to end on
 * one real simulation of case 3 scored against a small synthetic corridor
 * file written here: the page count against the page plan derived by hand,
 * the PDF's page count (poppler), the PNG page list and each PNG's size,
 * and failures that must leave no PDF, no temporary file and no page list.
 * Set HN_PLOT_OUT=dir to keep the report and its PNGs for viewing.
 */
#include "testutil.h"
#include "testimage.h"
#include "reports/figures.h"
#include "reports/report.h"
#include "assess/corridor.h"
#include "model/internal.h"
#include "assess/score.h"
#include "reports/surface.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static hn_model *model;
static hn_input *input;
static hn_sim *sim3;
static hn_corridor_set corridors;
static hn_case_result result3;

/* The corridor file's columns, in its order: the paper's four channels,
 * the head's retraction and one of T1's own (left out of the corridor
 * pages by default). */
#define NCOR 6
static const char *const COR_CHANNELS[NCOR] = {
    "head_x_mm", "head_z_mm", "head_theta_deg", "head_rel_t1_deg", "head_x_rel_t1_mm", "t1_x_mm"};

static void out_dir(char *p, size_t n, const char *name)
{
    const char *keep = getenv("HN_PLOT_OUT");
    snprintf(p, n, "%s/%s", keep && *keep ? keep : dir, name);
}

/* ---- channel names ---------------------------------------------------------- */
static void expect_stem(const char *channel, const char *stem)
{
    char out[HN_NAME_LEN];
    hn_report_channel_stem(channel, out, sizeof out);
    if (strcmp(out, stem))
        fail_msg("stem of '%s': '%s', expected '%s'", channel, out, stem);
}

static void test_channel_stem(void **state)
{
    (void)state;
    expect_stem("head_rel_t1_deg", "head_rel_t1");
    expect_stem("head_x_mm", "head_x");
    expect_stem("head_x_rel_t1_mm", "head_x_rel_t1");
    expect_stem("upper_neck_my_Nm", "upper_neck_my"); /* _Nm, not _N plus a stray 'm' */
    expect_stem("t1_ax_mps2", "t1_ax");
    expect_stem("upper_neck_fx_N", "upper_neck_fx");
    expect_stem("c2c3_deg", "c2c3");
    expect_stem("nkm", "nkm"); /* dimensionless: nothing to strip */
    expect_stem("_mm", "_mm"); /* a suffix alone is not a stem */
    /* a short buffer is cut, not overrun */
    char small[5] = "xxxx";
    hn_report_channel_stem("head_rel_t1_deg", small, sizeof small);
    assert_string_equal(small, "head");
}

static void expect_label(const char *channel, const char *name, const char *unit)
{
    char n[128], u[32];
    hn_report_channel_label(channel, n, sizeof n, u, sizeof u);
    if (strcmp(n, name) || strcmp(u, unit))
        fail_msg("label of '%s': '%s' (%s), expected '%s' (%s)", channel, n, u, name, unit);
}

static void test_channel_label(void **state)
{
    (void)state;
    expect_label("head_x_mm", "Head CG x displacement", "mm, positive forward");
    /* the sled frame's z points down: +49 mm is a drop (the pages said "(mm)") */
    expect_label("head_z_mm", "Head CG z displacement", "mm, positive down");
    expect_label("head_theta_deg", "Head angle", "°, positive extension");
    expect_label("head_rel_t1_deg", "Head angle rel. T1", "°, positive extension");
    expect_label("head_x_rel_t1_mm", "Head retraction rel. T1 (x)", "mm, positive forward");
    expect_label("t1_theta_deg", "T1 angle", "°, positive extension");
    expect_label("c2c3_deg", "C2–C3 segmental angle", "°, positive extension");
    expect_label("c0c1_deg", "C0–C1 segmental angle", "°, positive extension");
    expect_label("c7t1_deg", "C7–T1 segmental angle", "°, positive extension");
    expect_label("upper_neck_my_Nm", "Upper-neck moment M<sub>y</sub>", "N·m"); /* J211: its own */
    expect_label("t1_ax_mps2", "T1 x acceleration", "m/s², positive forward");
    expect_label("c4c5_spring_Nm", "C4–C5 spring torque", "N·m, positive extension");
    expect_label("nkm", "Nkm", ""); /* dimensionless */
    /* not a channel: the name itself, escaped for markup, and no unit */
    expect_label("spine<q>&r", "spine&lt;q&gt;&amp;r", "");
    expect_label("c3c5_deg", "c3c5_deg", ""); /* not a joint: C3 and C5 are not neighbours */
}

static void test_channel_short(void **state)
{
    (void)state;
    char out[128];
    static const char *const cases[][2] = {
        {"head_rel_t1_deg", "head rel. T1 (°)"},
        {"head_x_mm", "head x (mm)"},
        {"head_x_rel_t1_mm", "retraction (mm)"},
        {"c2c3_deg", "C2–C3 (°)"},
        {"c7t1_deg", "C7–T1 (°)"},
        {"nkm", "Nkm"},
        {"upper_neck_fx_N", "neck F<sub>x</sub> (N)"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        hn_report_channel_short(cases[k][0], out, sizeof out);
        if (strcmp(out, cases[k][1]))
            fail_msg("short name of '%s': '%s', expected '%s'", cases[k][0], out, cases[k][1]);
    }
}

static void test_wants_channel(void **state)
{
    (void)state;
    hn_report_set set = {.channels = NULL};
    /* default: every channel but T1's own */
    assert_true(hn_report_wants_channel(&set, "head_x_mm"));
    assert_true(hn_report_wants_channel(&set, "head_rel_t1_deg"));
    assert_true(hn_report_wants_channel(&set, "head_x_rel_t1_mm")); /* "t1_" inside, not first */
    assert_true(hn_report_wants_channel(&set, "c7t1_deg"));
    assert_false(hn_report_wants_channel(&set, "t1_x_mm"));
    assert_false(hn_report_wants_channel(&set, "t1_z_mm"));
    assert_false(hn_report_wants_channel(&set, "t1_theta_deg"));

    set.channels = "all";
    assert_true(hn_report_wants_channel(&set, "t1_x_mm"));
    assert_true(hn_report_wants_channel(&set, "head_x_mm"));

    /* a list matches whole names only */
    set.channels = "head_x_mm,t1_z_mm";
    assert_true(hn_report_wants_channel(&set, "head_x_mm"));
    assert_true(hn_report_wants_channel(&set, "t1_z_mm")); /* listed: T1 too */
    assert_false(hn_report_wants_channel(&set, "head_x_rel_t1_mm"));
    assert_false(hn_report_wants_channel(&set, "head_x"));
    assert_false(hn_report_wants_channel(&set, "head_x_m"));
    assert_false(hn_report_wants_channel(&set, "head_z_mm"));
    assert_false(hn_report_wants_channel(&set, "all"));
    set.channels = "head_x_rel_t1_mm";
    assert_false(hn_report_wants_channel(&set, "head_x_mm"));
    assert_true(hn_report_wants_channel(&set, "head_x_rel_t1_mm"));
    set.channels = "head_x,head,t1"; /* an item that only begins a name */
    assert_false(hn_report_wants_channel(&set, "head_x_mm"));
    assert_false(hn_report_wants_channel(&set, "t1_x_mm"));
    assert_true(hn_report_wants_channel(&set, "head_x"));
    set.channels = "head_z_mm,,head_x_mm"; /* empty items match nothing */
    assert_true(hn_report_wants_channel(&set, "head_x_mm"));
    assert_true(hn_report_wants_channel(&set, "head_z_mm"));
    set.channels = "";
    assert_false(hn_report_wants_channel(&set, "head_x_mm"));
}

/* ---- the report, end to end ------------------------------------------------- */

/* The sim's channels, optionally with one missing: always (fail_after 0)
 * or from its (fail_after + 1)-th request on. */
typedef struct channels {
    const hn_sim *sim;
    const char *fail;
    int fail_after, calls;
} channels;

static const double *get_channel(void *user_data, const char *name)
{
    channels *c = user_data;
    if (c->fail && !strcmp(name, c->fail) && ++c->calls > c->fail_after)
        return NULL;
    return hn_sim_channel(c->sim, name);
}

static channels ch3;
static hn_report_case case3;
static hn_report_set set3;

static hn_report report_of(const char *pdf, const char *png_dir)
{
    ch3 = (channels){.sim = sim3};
    case3 = (hn_report_case){.number = 3,
                             .get = get_channel,
                             .user_data = &ch3,
                             .nrow = hn_sim_row_count(sim3),
                             .result = result3};
    set3 = (hn_report_set){
        .name = "JARI-like, SYNTHETIC test corridors",
        .png_prefix = "",
        .loadcase_name = "jari_synthetic",
        .loadcase_path = "models/loadcases/jari_synthetic.yaml",
        .input = input,
        .corridors = &corridors,
        .corridor_label = "SYNTHETIC test corridor",
        .synthetic = 1,
        .cases = &case3,
        .ncase = 1,
        .channels = NULL,
        .motion_case = {3, 0},
        .sensitivity = {.nscale = 0},
    };
    return (hn_report){.model = model,
                       .sets = &set3,
                       .nset = 1,
                       .pdf_path = pdf,
                       .png_dir = png_dir,
                       .png_dpi = 30.0,
                       .date = "2024-01-01",
                       .quiet = 1};
}

/*
 * The page plan of report.c (all_pages) for this report, by hand:
 *   title                                   1
 *   summary                                 1
 *   model functions: torque_angle, damping  2
 *   set 1 (one case, 3):
 *     input (set->input is given)           1
 *     corridor pages: the case's scored channels the set wants; 6 corridor
 *       channels, the sim has all 6, channels = NULL drops t1_x_mm     5
 *     scores: the four paper channels are all there (scores.missing = 0),
 *       so max_errors, eps, norm_scores                                3
 *     ISO/TS 18571 (nchan >= 1)             1
 *     motion (motion_case[0] = 3 is in the set, one run)               1
 *     injury, one per case                  1
 *     sensitivity (nscale = 0)              0
 *   total                                  16
 */
#define EXPECTED_PAGES 16
static const char *const EXPECTED_NAMES[EXPECTED_PAGES] = {
    "title",        "summary",      "torque_angle",     "damping",           "input",
    "case3_head_x", "case3_head_z", "case3_head_theta", "case3_head_rel_t1", "case3_head_x_rel_t1",
    "max_errors",   "eps",          "norm_scores",      "iso18571",          "motion_case3",
    "case3_injury",
};

/* pdftotext of one page, whitespace runs made single spaces. */
static void page_text(const char *pdf, int page, char *out, size_t len)
{
    assert_int_equal(hn_test_run(out, len, "pdftotext -f %d -l %d '%s' -", page, page, pdf), 0);
    char *w = out;
    int space = 0;
    for (const char *r = out; *r; r++) {
        if (*r == ' ' || *r == '\n' || *r == '\t' || *r == '\f') {
            space = 1;
            continue;
        }
        if (space && w > out)
            *w++ = ' ';
        space = 0;
        *w++ = *r;
    }
    *w = '\0';
}

static void test_report_write(void **state)
{
    (void)state;
    char pdf[512], png[512], tmp[600];
    out_dir(pdf, sizeof pdf, "report.pdf");
    out_dir(png, sizeof png, "png");
    snprintf(tmp, sizeof tmp, "%s.tmp", pdf);
    /* an empty folder (HN_PLOT_OUT may hold an earlier run's pages) */
    assert_int_equal(
        hn_test_run(NULL, 0, "mkdir -p '%s' && rm -f '%s'/*.png '%s/index.txt'", png, png, png), 0);
    hn_report r = report_of(pdf, png);
    int npages = -1;
    if (hn_report_write(&r, &npages) != HN_OK)
        fail_msg("report: %s", hn_last_error());
    assert_int_equal(npages, EXPECTED_PAGES);
    assert_true(hn_test_exists(pdf));
    assert_false(hn_test_exists(tmp));
    assert_int_equal(hn_test_pdf_pages(pdf), EXPECTED_PAGES);

    /* the footers number the pages against the same plan */
    char text[16384], want[64];
    for (int k = 1; k <= EXPECTED_PAGES; k += EXPECTED_PAGES - 1) {
        page_text(pdf, k, text, sizeof text);
        snprintf(want, sizeof want, "page %d of %d", k, EXPECTED_PAGES);
        if (!strstr(text, want))
            fail_msg("page %d does not say '%s': %.300s", k, want, text);
    }
    page_text(pdf, 6, text, sizeof text); /* the first corridor page */
    assert_non_null(strstr(text, "Head CG x displacement"));
    assert_non_null(strstr(text, "SYNTHETIC"));
    assert_non_null(strstr(text, "ESTIMATED (E):")); /* female35 has E-tagged parameters */

    /* DIR/index.txt: a comment, a header, then one row per page */
    char idx[600];
    snprintf(idx, sizeof idx, "%s/index.txt", png);
    FILE *fp = fopen(idx, "r");
    assert_non_null(fp);
    char line[1024];
    assert_non_null(fgets(line, sizeof line, fp));
    assert_true(line[0] == '#');
    assert_non_null(strstr(line, "30 dpi"));
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "page\tfile\ttitle\n");
    const int want_w = (int)lround(HN_A4_LANDSCAPE_W_PT / 72.0 * 30.0);
    const int want_h = (int)lround(HN_A4_LANDSCAPE_H_PT / 72.0 * 30.0);
    assert_int_equal(want_w, 351); /* round(841.89 / 72 × 30) */
    assert_int_equal(want_h, 248); /* round(595.28 / 72 × 30) */
    int rows = 0;
    while (fgets(line, sizeof line, fp)) {
        int page = 0;
        char file[256], title[512];
        if (sscanf(line, "%d\t%255[^\t]\t%511[^\n]", &page, file, title) != 3)
            fail_msg("index.txt row '%s' is not page, file, title", line);
        assert_int_equal(page, rows + 1);
        assert_in_range(rows, 0, EXPECTED_PAGES - 1);
        char expect[128];
        snprintf(expect, sizeof expect, "%s.png", EXPECTED_NAMES[rows]);
        if (strcmp(file, expect))
            fail_msg("page %d is %s, expected %s", page, file, expect);
        char path[900];
        snprintf(path, sizeof path, "%s/%s", png, file);
        if (!hn_test_exists(path))
            fail_msg("index.txt lists %s, which does not exist", path);
        hn_test_image im = hn_test_image_load(path, 30.0);
        if (im.w != want_w || im.h != want_h)
            fail_msg("%s is %d × %d px, expected %d × %d", file, im.w, im.h, want_w, want_h);
        cairo_surface_destroy(im.s);
        rows++;
    }
    fclose(fp);
    assert_int_equal(rows, EXPECTED_PAGES);
    /* nothing else in the folder: the PNGs, index.txt and the set's manifest */
    assert_int_equal(hn_test_dir_count(png), EXPECTED_PAGES + 2);
    char t1[600];
    snprintf(t1, sizeof t1, "%s/case3_t1_x.png", png);
    assert_false(hn_test_exists(t1)); /* T1's own channel: no corridor page */

    /* "all" adds T1's corridor page */
    set3.channels = "all";
    npages = -1;
    if (hn_report_write(&r, &npages) != HN_OK)
        fail_msg("report: %s", hn_last_error());
    assert_int_equal(npages, EXPECTED_PAGES + 1);
    assert_int_equal(hn_test_pdf_pages(pdf), EXPECTED_PAGES + 1);
    assert_true(hn_test_exists(t1));
    /* a list of one channel: 4 corridor pages fewer than the default */
    set3.channels = "head_rel_t1_deg";
    assert_int_equal(hn_report_write(&r, &npages), HN_OK);
    assert_int_equal(npages, EXPECTED_PAGES - 4);
    assert_int_equal(hn_test_pdf_pages(pdf), EXPECTED_PAGES - 4);
}

/* No PDF, no temporary file, no page list in png_dir (if given). */
/* After a failed report: no PDF, no temporary or staged file, and the PNG
 * folder as the earlier run left it (its index.txt untouched). */
static void expect_nothing_written(const char *pdf, const char *png_dir)
{
    char tmp[600], idx[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", pdf);
    if (hn_test_exists(pdf))
        fail_msg("%s exists after a failed report", pdf);
    if (hn_test_exists(tmp))
        fail_msg("%s exists after a failed report", tmp);
    if (png_dir) {
        char out[4096];
        assert_int_equal(hn_test_run(out, sizeof out, "ls -a '%s'", png_dir), 0);
        if (strstr(out, ".new") || strstr(out, ".tmp") || strstr(out, ".png"))
            fail_msg("%s holds new files after a failed report:\n%s", png_dir, out);
        snprintf(idx, sizeof idx, "%s/index.txt", png_dir);
        FILE *fp = fopen(idx, "r");
        char line[128] = "";
        if (fp && !fgets(line, sizeof line, fp))
            line[0] = '\0';
        if (fp)
            fclose(fp);
        if (strcmp(line, "# stale page list\n"))
            fail_msg("%s was changed by a failed report: '%s'", idx, line);
    }
}

/* The plan alone, nothing drawn: the same 16 pages as the hand count above,
 * with their kinds, cases and channels; a channel list and a set without
 * the paper's four channels change it as the plan's rules say. */
static void test_report_plan(void **state)
{
    (void)state;
    char pdf[512];
    out_dir(pdf, sizeof pdf, "plan_only.pdf");
    hn_report r = report_of(pdf, NULL);
    static hn_report_plan plan;
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_OK);
    assert_int_equal(plan.npage, EXPECTED_PAGES);
    for (int k = 0; k < EXPECTED_PAGES; k++)
        assert_string_equal(plan.page[k].name, EXPECTED_NAMES[k]);
    assert_false(hn_test_exists(pdf)); /* planning draws nothing */
    static const hn_report_page_kind kinds[EXPECTED_PAGES] = {
        HN_PAGE_TITLE,       HN_PAGE_SUMMARY,  HN_PAGE_TORQUE,     HN_PAGE_DAMPING,
        HN_PAGE_INPUT,       HN_PAGE_CORRIDOR, HN_PAGE_CORRIDOR,   HN_PAGE_CORRIDOR,
        HN_PAGE_CORRIDOR,    HN_PAGE_CORRIDOR, HN_PAGE_MAX_ERRORS, HN_PAGE_EPS,
        HN_PAGE_NORM_SCORES, HN_PAGE_ISO,      HN_PAGE_MOTION,     HN_PAGE_INJURY,
    };
    for (int k = 0; k < EXPECTED_PAGES; k++) {
        assert_int_equal(plan.page[k].kind, kinds[k]);
        assert_int_equal(plan.page[k].set, k < 4 ? -1 : 0);
    }
    /* corridor pages point at the scored channel they draw */
    for (int k = 5; k < 10; k++) {
        const hn_report_page *pg = &plan.page[k];
        assert_int_equal(pg->case_index, 0);
        char stem[64];
        hn_report_channel_stem(case3.result.channel[pg->channel], stem, sizeof stem);
        char want[96];
        snprintf(want, sizeof want, "case3_%s", stem);
        assert_string_equal(pg->name, want);
    }
    assert_string_equal(plan.page[9].title, "Head retraction rel. T1 (x), case 3 (Figs. 10–15)");
    assert_int_equal(plan.page[14].other_case, -1); /* one run: no grey case */

    /* one channel asked for: one corridor page (16 - 4) */
    set3.channels = "head_rel_t1_deg";
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_OK);
    assert_int_equal(plan.npage, EXPECTED_PAGES - 4);
    assert_string_equal(plan.page[5].name, "case3_head_rel_t1");
    set3.channels = NULL;

    /* without the paper's four channels: one max-|e|-per-channel page instead of three */
    unsigned missing = case3.result.scores.missing;
    case3.result.scores.missing = 1u;
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_OK);
    assert_int_equal(plan.npage, EXPECTED_PAGES - 2);
    assert_int_equal(plan.page[10].kind, HN_PAGE_CHANNEL_ERRORS);
    assert_string_equal(plan.page[10].name, "max_errors");
    case3.result.scores.missing = missing;

    /* a motion case not in the set: no motion page */
    set3.motion_case[0] = 4;
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_OK);
    assert_int_equal(plan.npage, EXPECTED_PAGES - 1);
    set3.motion_case[0] = 3;
}

/* An extra page from another module comes after the sets, with its footer
 * (sources, "page 17 of 17") written into its buffer before it is drawn. */
static void test_report_extra_page(void **state)
{
    (void)state;
    char pdf[512], text[16384];
    out_dir(pdf, sizeof pdf, "extra.pdf");
    static char foot[1600];
    static const char *const cells[4] = {"what", "value", "extra", "42"};
    hn_fig_table_data t = {
        .title = "An extra page", .cell = cells, .nrow = 2, .ncol = 2, .footer = foot};
    hn_report_extra_page e = {.name = "extra_table",
                              .title = "An extra page",
                              .set = 0,
                              .cases = "case 3",
                              .fn = hn_fig_table_fn,
                              .data = &t,
                              .footer = foot,
                              .footer_len = sizeof foot};
    hn_report r = report_of(pdf, NULL);
    r.extra = &e;
    r.nextra = 1;
    static hn_report_plan plan;
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_OK);
    assert_int_equal(plan.npage, EXPECTED_PAGES + 1);
    assert_int_equal(plan.page[EXPECTED_PAGES].kind, HN_PAGE_EXTRA);
    assert_string_equal(plan.page[EXPECTED_PAGES].name, "extra_table");
    int npages = 0;
    if (hn_report_write(&r, &npages) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_int_equal(npages, EXPECTED_PAGES + 1);
    page_text(pdf, EXPECTED_PAGES + 1, text, sizeof text);
    assert_non_null(strstr(text, "An extra page"));
    assert_non_null(strstr(text, "page 17 of 17"));
    assert_non_null(strstr(text, "jari_synthetic"));
    /* a page without a figure is refused while planning */
    e.fn = NULL;
    assert_int_equal(hn_report_plan_make(&r, &plan), HN_ERR_ARG);
}

static void test_report_failures(void **state)
{
    (void)state;
    char sub[400], pdf[512], png[512], missing[512], idx[600];
    snprintf(sub, sizeof sub, "%s/fail", dir);
    snprintf(pdf, sizeof pdf, "%s/report.pdf", sub);
    snprintf(png, sizeof png, "%s/png", sub);
    snprintf(missing, sizeof missing, "%s/no/such/dir", sub);
    snprintf(idx, sizeof idx, "%s/index.txt", png);
    assert_int_equal(hn_test_run(NULL, 0, "mkdir -p '%s'", png), 0);

    /* a PNG folder that does not exist: refused before anything is written */
    hn_report r = report_of(pdf, missing);
    assert_int_equal(hn_report_write(&r, NULL), HN_ERR_IO);
    if (!strstr(hn_last_error(), missing))
        fail_msg("message '%s' should name %s", hn_last_error(), missing);
    expect_nothing_written(pdf, NULL);
    assert_int_equal(hn_test_dir_count(sub), 1); /* only png/ */

    /* a case without the joint channel the motion page needs: found while
     * planning; the earlier run's page list stays as it was */
    hn_test_write(idx, "# stale page list\n");
    r = report_of(pdf, png);
    ch3.fail = "c0c1_deg";
    int npages = -1;
    assert_int_not_equal(hn_report_write(&r, &npages), HN_OK);
    if (!strstr(hn_last_error(), "c0c1_deg"))
        fail_msg("message '%s' should name c0c1_deg", hn_last_error());
    assert_int_equal(npages, -1);
    expect_nothing_written(pdf, png);
    assert_int_equal(hn_test_dir_count(png), 1); /* no PNG drawn either: index.txt alone */

    /* the same channel lost while drawing (present when planning): the PDF,
     * half written, is removed, and so are the PNGs already staged */
    r = report_of(pdf, png);
    ch3.fail = "c0c1_deg";
    ch3.fail_after = 1;
    assert_int_not_equal(hn_report_write(&r, NULL), HN_OK);
    assert_int_equal(ch3.calls, 2); /* once per pass */
    if (!strstr(hn_last_error(), "c0c1_deg"))
        fail_msg("message '%s' should name c0c1_deg", hn_last_error());
    expect_nothing_written(pdf, png);
    char motion[600];
    snprintf(motion, sizeof motion, "%s/motion_case3.png", png);
    assert_false(hn_test_exists(motion));
    assert_int_equal(hn_test_dir_count(png), 1); /* the 14 pages before the motion page: gone */

    /* and the same report, whole, succeeds in the same place */
    r = report_of(pdf, png);
    assert_int_equal(hn_report_write(&r, &npages), HN_OK);
    assert_int_equal(npages, EXPECTED_PAGES);
    assert_true(hn_test_exists(pdf) && hn_test_exists(idx));
}

/* ---- fixtures ----------------------------------------------------------------- */

/* A corridor file around the model's own response: 6 units wide, the model
 * 3 below the top until 120 ms, then 2 above it (so errors are not all 0). */
static void write_corridors(const char *path)
{
    size_t n = hn_sim_row_count(sim3);
    assert_int_equal(n, 251);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "# synthetic test corridors (test_report.c), around the model's own response\n");
    fprintf(fp, "time_ms");
    for (int c = 0; c < NCOR; c++)
        fprintf(fp, ",%s_lo,%s_hi", COR_CHANNELS[c], COR_CHANNELS[c]);
    fprintf(fp, "\n");
    const double *t = hn_sim_channel(sim3, "time_ms");
    assert_non_null(t);
    for (size_t i = 0; i < n; i++) {
        fprintf(fp, "%.0f", t[i]);
        for (int c = 0; c < NCOR; c++) {
            const double *m = hn_sim_channel(sim3, COR_CHANNELS[c]);
            assert_non_null(m);
            double hi = m[i] + (t[i] < 120 ? 3.0 : -2.0);
            fprintf(fp, ",%.6f,%.6f", hi - 6.0, hi);
        }
        fprintf(fp, "\n");
    }
    assert_int_equal(fclose(fp), 0);
}

static int setup(void **state)
{
    hn_test_dir_setup(state);
    if (hn_model_load("models/female35.yaml", &model) ||
        hn_input_load("models/inputs/jari_synthetic_t1.csv", &input) ||
        hn_sim_create(model, 3, &sim3) || hn_sim_run(sim3)) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    char path[400];
    snprintf(path, sizeof path, "%s/corridors.csv", dir);
    write_corridors(path);
    if (hn_corridor_set_load(path, NULL, &corridors)) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    channels all = {.sim = sim3};
    if (hn_case_score(get_channel, &all, hn_sim_row_count(sim3), &corridors, 0, &result3)) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    return 0;
}

/* The fixtures themselves, so a wrong page count points at the right cause. */
static void test_fixtures(void **state)
{
    (void)state;
    assert_true(corridors.synthetic); /* "# synthetic test corridors" */
    assert_int_equal(corridors.n, NCOR);
    assert_int_equal(result3.nchan, NCOR);
    assert_near(result3.T_ms, 250.0, 0);
    assert_int_equal(result3.scores.missing, 0);
    for (int j = 0; j < NCOR; j++) {
        assert_string_equal(result3.channel[j], COR_CHANNELS[j]);
        assert_near(result3.max_abs_error[j], 2.0, 1e-5); /* 2 above the model after 120 ms */
    }
    assert_true(isfinite(result3.scores.S) && result3.scores.S > 0);
}

static int teardown(void **state)
{
    (void)state;
    hn_corridor_set_free(&corridors);
    hn_sim_free(sim3);
    hn_input_free(input);
    hn_model_free(model);
    hn_test_dir_teardown(state);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_channel_stem),    cmocka_unit_test(test_channel_label),
        cmocka_unit_test(test_channel_short),   cmocka_unit_test(test_wants_channel),
        cmocka_unit_test(test_fixtures),        cmocka_unit_test(test_report_plan),
        cmocka_unit_test(test_report_write),    cmocka_unit_test(test_report_extra_page),
        cmocka_unit_test(test_report_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
