/*
 * test_isomme.c - the ISO-MME reader and writer (src/isomme.c) against tests
 * written here by hand: field syntax (padding, case, CRLF, BOM, a ':' inside
 * a value), units against their SI factors (1 g = 9.80665 m/s², 1 deg =
 * π/180 rad), malformed tests refused with file and line, a written test read
 * back, and the numerical helpers against analytic functions with their
 * textbook error bounds.
 */
#include "testutil.h"
#include "io/isomme.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

static char *const dir = hn_test_dir;

/* Make DIR/<name>/ with <name>.mme and Channel/; returns the .mme path. */
static void make_test_dir(const char *name, char *mme, size_t len)
{
    char d[600];
    snprintf(d, sizeof d, "%s/%s/Channel", dir, name);
    char out[512];
    assert_int_equal(hn_test_run(out, sizeof out, "rm -rf '%s/%s' && mkdir -p '%s'", dir, name, d),
                     0);
    snprintf(mme, len, "%s/%s/%s.mme", dir, name, name);
}

static void write_file(const char *name, const char *rel, const char *text)
{
    char p[800];
    snprintf(p, sizeof p, "%s/%s/%s", dir, name, rel);
    hn_test_write(p, text);
}

/* A test with two channels, written the way labs write them: CRLF, a BOM,
 * tab padding, lower-case field names, a colon inside a value. */
#define MME_OK                                                                                     \
    "\xEF\xBB\xBF"                                                                                 \
    "Data format edition number  :1.6\r\n"                                                         \
    "Laboratory name             :Test lab\r\n"                                                    \
    "Customer test ref. number   :C-42\r\n"                                                        \
    "Time of test                :10:32:45\r\n"                                                    \
    "number of test objects\t\t:1\r\n"                                                             \
    "\r\n"                                                                                         \
    "Comments                    :first\r\n"                                                       \
    "Comments                    :second\r\n"

#define CHN_OK                                                                                     \
    "Instrumentation standard    :SAEJ211\r\n"                                                     \
    "Number of channels          :2\r\n"                                                           \
    "Name of channel 001         :10SLED000000ACXD / Sled acceleration X\r\n"                      \
    "NAME OF CHANNEL   002\t:10THSP0100BRAVY0\r\n"

static void write_ok_test(const char *name)
{
    char mme[700];
    make_test_dir(name, mme, sizeof mme);
    hn_test_write(mme, MME_OK);
    char chn[200];
    snprintf(chn, sizeof chn, "Channel/%s.chn", name);
    write_file(name, chn, CHN_OK);
    char c1[200], c2[200];
    snprintf(c1, sizeof c1, "Channel/%s.001", name);
    snprintf(c2, sizeof c2, "Channel/%s.002", name);
    write_file(name, c1,
               "Channel code                :10SLED000000ACXD\r\n"
               "Name of the channel         :Sled X\r\n"
               "Channel frequency class     :60\r\n"
               "Unit                        :g\r\n"
               "Time of first sample        :-0.002\r\n"
               "Sampling interval           :0.001\r\n"
               "Number of samples           :5\r\n"
               "0\r\n0\r\n1.0\r\n2.0E+0\r\n-1.5\r\n");
    write_file(name, c2,
               "channel code:10THSP0100BRAVY0\n"
               "UNIT\t:deg/s\n"
               "Time of first sample:0\n"
               "Sampling interval:0.0005\n"
               "Number of samples:3\n"
               "\n"
               "10\n20\n30\n\n");
}

static void test_reads_a_test(void **state)
{
    (void)state;
    write_ok_test("T1");
    char mme[700];
    snprintf(mme, sizeof mme, "%s/T1/T1.mme", dir);
    hn_mme_test *t;
    if (hn_mme_read(mme, &t) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_string_equal(t->number, "T1");
    assert_string_equal(hn_mme_fields_get(&t->fields, "data format edition number"), "1.6");
    assert_string_equal(hn_mme_fields_get(&t->fields, "Customer test ref. number"), "C-42");
    assert_string_equal(hn_mme_fields_get(&t->fields, "Time of test"), "10:32:45");
    assert_string_equal(hn_mme_fields_get(&t->fields, "Number   of test objects"), "1");
    assert_int_equal(hn_mme_fields_find(&t->fields, "Comments")->line, 7);
    assert_string_equal(hn_mme_fields_get(&t->chn_fields, "Instrumentation standard"), "SAEJ211");
    assert_int_equal(t->nchan, 2);
    const hn_mme_channel *s = &t->chan[0], *w = &t->chan[1];
    assert_string_equal(s->code, "10SLED000000ACXD");
    assert_string_equal(s->name, "Sled X");
    assert_string_equal(s->unit, "g");
    assert_int_equal(s->quantity, HN_MME_ACCELERATION);
    assert_near(s->si_factor, 9.80665, 1e-15);
    assert_near(s->t0_s, -0.002, 1e-15);
    assert_near(s->dt_s, 0.001, 1e-15);
    assert_int_equal(s->n, 5);
    assert_near(s->v[3], 2.0, 0);
    assert_near(s->v[4], -1.5, 0);
    assert_string_equal(hn_mme_fields_get(&s->fields, "Channel frequency class"), "60");
    assert_int_equal(w->number, 2);
    assert_string_equal(w->name, ""); /* no name anywhere */
    assert_int_equal(w->quantity, HN_MME_ANGULAR_VELOCITY);
    assert_near(w->si_factor, M_PI / 180.0, 1e-17);
    assert_int_equal(w->n, 3);
    /* resampling: t = 0 is the third sled sample; halfway points interpolate */
    double tt[3] = {0.0, 0.0005, 0.002}, v[3];
    assert_int_equal(hn_mme_resample(s, tt, 3, v), HN_OK);
    assert_near(v[0], 1.0 * 9.80665, 1e-12);
    assert_near(v[1], 1.5 * 9.80665, 1e-12);
    assert_near(v[2], -1.5 * 9.80665, 1e-12);
    double late = 0.0021;
    assert_int_equal(hn_mme_resample(s, &late, 1, v), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "10SLED000000ACXD"));
    hn_mme_free(t);
}

static void test_units_and_codes(void **state)
{
    (void)state;
    const struct {
        const char *unit;
        hn_mme_quantity q;
        double f;
    } U[] = {
        {"m/s**2", HN_MME_ACCELERATION, 1},
        {"m/(s*s)", HN_MME_ACCELERATION, 1},
        {"M/S^2", HN_MME_ACCELERATION, 1},
        {"g", HN_MME_ACCELERATION, 9.80665},
        {"G", HN_MME_ACCELERATION, 9.80665},
        {"mm/ms**2", HN_MME_ACCELERATION, 1000},
        {"m", HN_MME_LENGTH, 1},
        {"mm", HN_MME_LENGTH, 0.001},
        {"deg", HN_MME_ANGLE, M_PI / 180},
        {"\xC2\xB0", HN_MME_ANGLE, M_PI / 180},
        {"rad", HN_MME_ANGLE, 1},
        {"rad/s", HN_MME_ANGULAR_VELOCITY, 1},
        {"deg/s", HN_MME_ANGULAR_VELOCITY, M_PI / 180},
        {"\xC2\xB0/s", HN_MME_ANGULAR_VELOCITY, M_PI / 180},
        {"rad/s**2", HN_MME_ANGULAR_ACCEL, 1},
        {"rad/(s*s)", HN_MME_ANGULAR_ACCEL, 1},
        {"deg/s**2", HN_MME_ANGULAR_ACCEL, M_PI / 180},
        {"N", HN_MME_FORCE, 1},
        {"kN", HN_MME_FORCE, 1000},
        {"Nm", HN_MME_MOMENT, 1},
        {"N m", HN_MME_MOMENT, 1},
        {"N*m", HN_MME_MOMENT, 1},
        {"kNm", HN_MME_MOMENT, 1000},
        {"km/h", HN_MME_VELOCITY, 1 / 3.6},
        {"ms", HN_MME_TIME, 0.001},
    };
    for (size_t i = 0; i < sizeof U / sizeof *U; i++) {
        hn_mme_quantity q;
        double f;
        if (!hn_mme_unit(U[i].unit, &q, &f))
            fail_msg("unit '%s' not known", U[i].unit);
        assert_int_equal(q, U[i].q);
        assert_near(f, U[i].f, 1e-15 * U[i].f);
    }
    hn_mme_quantity q;
    double f;
    assert_false(hn_mme_unit("furlong/fortnight", &q, &f));
    assert_false(hn_mme_unit("", &q, &f));
    assert_int_equal(hn_mme_dimension_quantity("AC"), HN_MME_ACCELERATION);
    assert_int_equal(hn_mme_dimension_quantity("AA"), HN_MME_ANGULAR_ACCEL);
    assert_int_equal(hn_mme_dimension_quantity("00"), HN_MME_OTHER);
    assert_true(hn_mme_code_valid("11HEAD0000H3ACXA"));
    assert_false(hn_mme_code_valid("11HEAD0000H3ACX"));
    assert_false(hn_mme_code_valid("11HEAD0000H3AC-A"));
    assert_true(hn_mme_code_match("??HEAD0000??ACX?", "11head0000h3acxa"));
    assert_false(hn_mme_code_match("??HEAD0000??ACZ?", "11HEAD0000H3ACXA"));
    assert_false(hn_mme_code_match("??HEAD", "11HEAD0000H3ACXA"));
}

/* ---- malformed tests ------------------------------------------------------ */

typedef struct bad_test {
    const char *name;
    const char *chn;   /* the channel list (NULL: none written) */
    const char *c1;    /* channel 001 (NULL: none written) */
    const char *where; /* the message names this file:line */
    const char *what;  /* and says this */
} bad_test;

#define HDR1                                                                                       \
    "Channel code :11HEAD0000H3ACXA\nUnit :g\nTime of first sample :0\nSampling interval :0.001\n"
#define CHN1 "Number of channels :1\nName of channel 001 :11HEAD0000H3ACXA / head\n"
#define CHN2                                                                                       \
    "Number of channels :2\nName of channel 001 :11HEAD0000H3ACXA / head\n"                        \
    "Name of channel 002 :11HEAD0000H3ACXA / again\n"

static const bad_test BAD[] = {
    {"nochn", NULL, NULL, "nochn.chn", "channel list"},
    {"nofile", CHN1, NULL, "nofile.chn:2", "channel file"},
    {"unit", CHN1,
     "Channel code :11HEAD0000H3ACXA\nUnit :furlong/fortnight\nTime of first sample :0\n"
     "Sampling interval :0.001\nNumber of samples :1\n1\n",
     "unit.001:2", "unknown unit 'furlong/fortnight'"},
    {"wrongq", CHN1,
     "Channel code :11HEAD0000H3ACXA\nUnit :kN\nTime of first sample :0\n"
     "Sampling interval :0.001\nNumber of samples :1\n1\n",
     "wrongq.001:2", "is a force"},
    {"fewer", CHN1, HDR1 "Number of samples :3\n1\n2\n", "fewer.001:5", "holds 2 sample"},
    {"more", CHN1, HDR1 "Number of samples :1\n1\n2\n", "more.001:5", "holds 2 sample"},
    {"dup", CHN2, HDR1 "Number of samples :1\n1\n", "dup.chn:3", "duplicate channel code"},
    {"nan", CHN1, HDR1 "Number of samples :3\n1\nabc\n3\n", "nan.001:7", "'abc' is not a number"},
    {"inf", CHN1, HDR1 "Number of samples :2\n1\ninf\n", "inf.001:7", "not a number"},
    /* decimal only: 0x10 was read as 16 (g: 156.9 m/s²) */
    {"hex", CHN1, HDR1 "Number of samples :2\n1\n0x10\n", "hex.001:7", "'0x10' is not a number"},
    {"novalue", CHN1, HDR1 "Number of samples :2\n1\nNOVALUE\n", "novalue.001:7", "NOVALUE"},
    {"empty", CHN1, HDR1 "Number of samples :0\n", "empty.001:5", "empty channel"},
    {"count", "Number of channels :2\nName of channel 001 :11HEAD0000H3ACXA\n",
     HDR1 "Number of samples :1\n1\n", "count.chn:1", "names 1 channel"},
    {"code", CHN1,
     "Channel code :11HEAD0000H3ACZA\nUnit :g\nTime of first sample :0\n"
     "Sampling interval :0.001\nNumber of samples :1\n1\n",
     "code.001:1", "channel list"},
    {"badcode", "Number of channels :1\nName of channel 001 :HEAD / short\n", NULL, "badcode.chn:2",
     "16 letters or digits"},
    /* a code longer than any buffer would hold is named with its length, not cut */
    {"longcode",
     "Number of channels :1\nName of channel 001 :"
     "11HEAD0000H3ACXA11HEAD0000H3ACXA11HEAD0000H3ACXA11HEAD0000H3ACXA11HEAD0000H3ACXA / long\n",
     NULL, "longcode.chn:2", "has 80 characters: expected 16 letters or digits"},
    /* a unit longer than the normaliser's buffer is unknown, not matched by a cut prefix */
    {"longunit", CHN1,
     "Channel code :11HEAD0000H3ACXA\nUnit :g"
     "ggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggggg\n"
     "Time of first sample :0\nSampling interval :0.001\nNumber of samples :1\n1\n",
     "longunit.001:2", "unknown unit 'gggg"},
    {"dt", CHN1,
     "Channel code :11HEAD0000H3ACXA\nUnit :g\nTime of first sample :0\n"
     "Sampling interval :0\nNumber of samples :1\n1\n",
     "dt.001:4", "expected > 0"},
    {"t0", CHN1,
     "Channel code :11HEAD0000H3ACXA\nUnit :g\nTime of first sample :NOVALUE\n"
     "Sampling interval :0.001\nNumber of samples :1\n1\n",
     "t0.001:3", "not a number"},
    {"explicit", CHN1,
     "Channel code :11HEAD0000H3ACXA\nReference channel :explicit\nUnit :g\n"
     "Time of first sample :0\nSampling interval :0.001\nNumber of samples :1\n1\n",
     "explicit.001:2", "explicit time channels"},
    {"noline", "Number of channels :0\njust text\n", NULL, "noline.chn:2", "expected 'Name"},
};

static void test_malformed_tests_are_refused_with_file_and_line(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof BAD / sizeof *BAD; i++) {
        const bad_test *b = &BAD[i];
        char mme[700], rel[200];
        make_test_dir(b->name, mme, sizeof mme);
        hn_test_write(mme, "Data format edition number :1.6\n");
        if (b->chn) {
            snprintf(rel, sizeof rel, "Channel/%s.chn", b->name);
            write_file(b->name, rel, b->chn);
        }
        if (b->c1) {
            snprintf(rel, sizeof rel, "Channel/%s.001", b->name);
            write_file(b->name, rel, b->c1);
        }
        hn_mme_test *t = NULL;
        hn_status st = hn_mme_read(mme, &t);
        const char *msg = hn_last_error();
        if (st == HN_OK || !strstr(msg, b->where) || !strstr(msg, b->what))
            fail_msg("%s: status %d, message '%s' (expected '%s' and '%s')", b->name, st, msg,
                     b->where, b->what);
        assert_null(t);
    }
    /* a test file line without a ':' */
    char mme[700];
    make_test_dir("mmeline", mme, sizeof mme);
    hn_test_write(mme, "Data format edition number :1.6\nhello\n");
    hn_mme_test *t;
    assert_int_not_equal(hn_mme_read(mme, &t), HN_OK);
    assert_non_null(strstr(hn_last_error(), "mmeline.mme:2"));
    /* not a .mme file, and a missing one */
    assert_int_equal(hn_mme_read("/tmp/whatever.txt", &t), HN_ERR_ARG);
    assert_int_equal(hn_mme_read("/nonexistent/x.mme", &t), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "/nonexistent/x.mme"));
    /* a path longer than the reader's buffers (4096 bytes): refused, not cut
     * (cut, its folder would be another one) */
    static char longpath[5001];
    memset(longpath, 'a', 5000);
    for (int i = 0; i < 5000; i += 100)
        longpath[i] = '/';
    memcpy(longpath + 4990, "/TEST1.mme", 10);
    assert_int_equal(hn_mme_read(longpath, &t), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "path too long (5000 bytes; at most 4095)"));
    /* a test number longer than hn_mme_test.number holds */
    static char longname[400];
    memset(longname, 'n', 300);
    memcpy(longname + 300, ".mme", 5);
    assert_int_equal(hn_mme_read(longname, &t), HN_ERR_ARG);
    assert_non_null(strstr(hn_last_error(), "a test number of 300 characters; at most 255"));
}

/* ---- writing ------------------------------------------------------------- */

static void test_written_test_reads_back(void **state)
{
    (void)state;
    hn_mme_test *t;
    assert_int_equal(hn_mme_new("RUN7", &t), HN_OK);
    assert_int_equal(hn_mme_fields_add(&t->fields, "Data format edition number", "1.6"), HN_OK);
    assert_int_equal(hn_mme_fields_add(&t->fields, "Comments", "line\nbreak"), HN_OK);
    double a[4] = {0.0, 1.25e-7, -3.5, 123456.789}, b[2] = {10, 20};
    hn_mme_channel *c;
    assert_int_equal(
        hn_mme_add_channel(t, "10HEADCG0000ACX0", "Head X", "m/(s*s)", -0.001, 0.0005, 4, a, &c),
        HN_OK);
    assert_int_equal(hn_mme_fields_add(&c->fields, "Laboratory channel code", "head_ax_mps2"),
                     HN_OK);
    assert_int_equal(hn_mme_fields_add(&c->fields, "Unit", "ignored: written from the channel"),
                     HN_OK);
    assert_int_equal(hn_mme_add_channel(t, "10NECKUP0000MOY0", "My", "Nm", 0, 0.001, 2, b, NULL),
                     HN_OK);
    assert_int_equal(hn_mme_add_channel(t, "10neckup0000moy0", "again", "Nm", 0, 0.001, 2, b, NULL),
                     HN_ERR_ARG);
    assert_int_equal(hn_mme_add_channel(t, "SHORT", "x", "Nm", 0, 0.001, 2, b, NULL), HN_ERR_ARG);
    char out_dir[600];
    snprintf(out_dir, sizeof out_dir, "%s/written/", dir);
    if (hn_mme_write(t, out_dir) != HN_OK)
        fail_msg("%s", hn_last_error());
    /* layout and padding */
    char p[800], line[512];
    snprintf(p, sizeof p, "%s/written/Channel/RUN7.chn", dir);
    FILE *fp = fopen(p, "r");
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    /* names padded to 28 columns, CR LF line ends */
    assert_string_equal(line, "Number of channels          :2\r\n");
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "Name of channel 001         :10HEADCG0000ACX0 / Head X\r\n");
    fclose(fp);
    snprintf(p, sizeof p, "%s/written/RUN7.mme", dir);
    hn_mme_test *r;
    if (hn_mme_read(p, &r) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_string_equal(hn_mme_fields_get(&r->fields, "Comments"), "line break");
    assert_int_equal(r->nchan, 2);
    assert_string_equal(r->chan[0].code, "10HEADCG0000ACX0");
    assert_string_equal(r->chan[0].unit, "m/(s*s)");
    assert_string_equal(hn_mme_fields_get(&r->chan[0].fields, "Laboratory channel code"),
                        "head_ax_mps2");
    assert_near(r->chan[0].t0_s, -0.001, 1e-15);
    assert_near(r->chan[0].dt_s, 0.0005, 1e-15);
    for (int i = 0; i < 4; i++) /* the shortest decimal that reads back as the same double */
        assert_true(r->chan[0].v[i] == a[i]);
    assert_string_equal(r->chan[1].unit, "Nm");
    assert_near(r->chan[1].v[1], 20, 0);
    hn_mme_free(r);
    /* the folder is an output set: RUN7.mme, Channel/ and the manifest, nothing
     * staged left over */
    snprintf(p, sizeof p, "%s/written", dir);
    assert_int_equal(hn_test_dir_count(p), 3);
    /* an earlier write of the same test is replaced; a folder holding another
     * file is refused and left as it was */
    assert_int_equal(hn_mme_write(t, out_dir), HN_OK);
    assert_int_equal(hn_test_dir_count(p), 3);
    char stray[900];
    snprintf(stray, sizeof stray, "%s/notes.txt", p);
    hn_test_write(stray, "a user's file\n");
    assert_int_equal(hn_mme_write(t, out_dir), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "not empty"));
    assert_int_equal(hn_test_dir_count(p), 4);
    unlink(stray);
    /* a folder holding test RUN7 that no headneck write made (a measured
     * test of the same number: no manifest lists RUN7.mme) is never written
     * over; it was, channel files and all */
    char manifest[900], mme[900];
    snprintf(manifest, sizeof manifest, "%s/manifest.json", p);
    snprintf(mme, sizeof mme, "%s/RUN7.mme", p);
    assert_int_equal(unlink(manifest), 0);
    char *measured = hn_test_slurp(mme);
    assert_int_equal(hn_mme_write(t, out_dir), HN_ERR_IO);
    print_message("  %s\n", hn_last_error());
    assert_non_null(strstr(hn_last_error(), "holds test RUN7, not written by headneck"));
    char *after = hn_test_slurp(mme);
    assert_string_equal(after, measured);
    assert_false(hn_test_exists(manifest));
    free(measured), free(after);
    hn_test_write(manifest, "{\"files\": [{\"name\": \"RUN7.mme\"}]}\n"); /* not headneck's */
    assert_int_equal(hn_mme_write(t, out_dir), HN_ERR_IO);
    /* an empty folder is filled */
    snprintf(p, sizeof p, "%s/emptydir", dir);
    assert_int_equal(mkdir(p, 0777), 0);
    assert_int_equal(hn_mme_write(t, p), HN_OK);
    assert_int_equal(hn_test_dir_count(p), 3);
    /* the same test with one channel fewer over it: the earlier write's
     * second channel goes (at the set's commit, under its lock), the
     * listed ones stay */
    char ch2[900], ch1[900];
    snprintf(ch1, sizeof ch1, "%s/Channel/RUN7.001", p);
    snprintf(ch2, sizeof ch2, "%s/Channel/RUN7.002", p);
    assert_true(hn_test_exists(ch2));
    t->nchan = 1;
    assert_int_equal(hn_mme_write(t, p), HN_OK);
    t->nchan = 2;
    assert_false(hn_test_exists(ch2));
    assert_true(hn_test_exists(ch1));
    hn_mme_test *one = NULL;
    char onemme[900];
    snprintf(onemme, sizeof onemme, "%s/RUN7.mme", p);
    assert_int_equal(hn_mme_read(onemme, &one), HN_OK);
    assert_int_equal(one->nchan, 1);
    hn_mme_free(one);
    /* a folder that cannot be made (its parent is missing: one of this
     * test's own, which no other program makes) leaves nothing */
    snprintf(p, sizeof p, "%s/no-such-folder/out", dir);
    assert_int_equal(hn_mme_write(t, p), HN_ERR_IO);
    snprintf(p, sizeof p, "%s/no-such-folder", dir);
    assert_false(hn_test_exists(p));
    /* a folder path longer than the writer's buffers: refused, not cut */
    static char longdir[5001];
    memset(longdir, 'd', 5000);
    memcpy(longdir, dir, strlen(dir));
    longdir[strlen(dir)] = '/';
    assert_int_equal(hn_mme_write(t, longdir), HN_ERR_IO);
    assert_non_null(strstr(hn_last_error(), "path too long (5000 bytes; at most 4095)"));
    /* a sample that is not finite refuses the test: named, and no folder made */
    t->chan[1].v[1] = INFINITY;
    snprintf(p, sizeof p, "%s/nonfinite", dir);
    assert_int_equal(hn_mme_write(t, p), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "channel 002"));
    assert_non_null(strstr(hn_last_error(), "sample 2"));
    assert_false(hn_test_exists(p));
    hn_mme_free(t);
    int before = hn_test_dir_count(dir);
    char listing[4096];
    hn_test_run(listing, sizeof listing, "ls %s | grep -c tmp", dir);
    assert_string_equal(listing, "0\n");
    assert_int_equal(hn_test_dir_count(dir), before);
}

/* ---- numerical helpers ------------------------------------------------------ */

static void test_derivative_and_integral_within_their_error_bounds(void **state)
{
    (void)state;
    const double W = 2 * M_PI * 5, h = 1e-3;
    enum { N = 301 };
    double y[N], dy[N], in[N];
    for (int i = 0; i < N; i++)
        y[i] = sin(W * i * h);
    hn_mme_derivative(y, N, h, dy);
    /* central: h²/6 max|y'''| = h² W³/6; ends (one-sided): h² W³/3 */
    double err_in = 0, err_end = 0;
    for (int i = 0; i < N; i++) {
        double e = fabs(dy[i] - W * cos(W * i * h));
        if (i == 0 || i == N - 1)
            err_end = fmax(err_end, e);
        else
            err_in = fmax(err_in, e);
    }
    assert_true(err_in <= h * h * W * W * W / 6 * 1.0001);
    assert_true(err_end <= h * h * W * W * W / 3 * 1.0001);
    assert_true(err_in > h * h * W * W * W / 6 *
                             0.9); /* the bound is nearly reached: the scheme is second order */
    /* trapezoid of cos: |error| <= t h²/12 max|y''| = t h² W²/12 */
    for (int i = 0; i < N; i++)
        y[i] = cos(W * i * h);
    hn_mme_integrate(y, N, h, 2.0, in);
    for (int i = 0; i < N; i++)
        assert_near(in[i], 2.0 + sin(W * i * h) / W, i * h * h * h * W * W / 12 + 1e-15);
    /* two samples: the slope */
    double two[2] = {1, 3}, d2[2];
    hn_mme_derivative(two, 2, 0.5, d2);
    assert_near(d2[0], 4, 1e-15);
    assert_near(d2[1], 4, 1e-15);
}

static void test_body_fixed_sensor_at_rest_gives_no_acceleration(void **state)
{
    (void)state;
    const double g = HN_MME_G;
    /* upright at rest: J211 z down, the sensor reads -1 g on z (NHTSA polarity check) */
    double ax, az;
    hn_mme_body_to_sled(0, -g, 0, g, &ax, &az);
    assert_near(ax, 0, 1e-12);
    assert_near(az, 0, 1e-12);
    /* leaned back (extension) by 20 deg: its forward axis points up, away
     * from the earth, so it reads +g sin 20°; its z axis reads -g cos 20° */
    const double th = 20 * M_PI / 180;
    hn_mme_body_to_sled(g * sin(th), -g * cos(th), th, g, &ax, &az);
    assert_near(ax, 0, 1e-12);
    assert_near(az, 0, 1e-12);
    /* turned 90° back: x' points straight up and reads +1 g */
    hn_mme_body_to_sled(g, 0, M_PI / 2, g, &ax, &az);
    assert_near(ax, 0, 1e-12);
    assert_near(az, 0, 1e-12);
    /* upright, pushed forward at 5 m/s² (a blow to the back: +x) */
    hn_mme_body_to_sled(5, -g, 0, g, &ax, &az);
    assert_near(ax, 5, 1e-12);
    assert_near(az, 0, 1e-12);
    /* leaned back 90°, the sled pushed forward at 5 m/s²: the forward push
     * is along the sensor's z' (head-to-toe now points forward), which
     * reads +5 */
    hn_mme_body_to_sled(g, 5, M_PI / 2, g, &ax, &az);
    assert_near(ax, 5, 1e-12);
    assert_near(az, 0, 1e-12);
}

/* The input from a test with only T1's x channel: the absent channels'
 * columns are 0 and the grid is the present channel's; T1 x absent, or T1 z
 * absent under a body-fixed sensor (whose z' reading carries gravity), is
 * refused. */
static void test_absent_channels_are_zero(void **state)
{
    (void)state;
    hn_mme_test *t;
    assert_int_equal(hn_mme_new("ONLYX", &t), HN_OK);
    const double a[5] = {0, 1, 2, 1, 0}; /* g */
    hn_mme_channel *c;
    assert_int_equal(
        hn_mme_add_channel(t, "11THSP0100BRACXD", "T1 x", "g", -0.001, 0.001, 5, a, &c), HN_OK);
    hn_mme_import o = {.chan = {NULL, c, NULL, NULL}, .g = HN_MME_G};
    hn_mme_input in;
    assert_int_equal(hn_mme_input_make(&o, "ONLYX.mme", &in), HN_OK);
    assert_int_equal(in.n, 4); /* 0 .. 3 ms: the pre-trigger sample dropped */
    for (size_t i = 0; i < in.n; i++) {
        assert_near(in.col[HN_INPUT_T1_AX][i], a[i + 1] * HN_MME_G, 1e-12);
        assert_true(in.col[HN_INPUT_SLED_AX][i] == 0.0 && in.col[HN_INPUT_T1_AZ][i] == 0.0 &&
                    in.col[HN_INPUT_T1_ALPHA][i] == 0.0);
    }
    hn_mme_input_free(&in);
    /* with a body-fixed sensor the rotation may be absent (T1 keeps its angle),
     * its z reading may not */
    o.body_fixed = 1;
    assert_int_equal(hn_mme_input_make(&o, "ONLYX.mme", &in), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "ONLYX.mme: a body-fixed T1 sensor needs its z"));
    o.body_fixed = 0;
    o.chan[HN_MME_T1_AX] = NULL;
    o.chan[HN_MME_SLED] = c; /* whatever else is there */
    assert_int_equal(hn_mme_input_make(&o, "ONLYX.mme", &in), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "T1's x acceleration channel cannot be absent"));
    hn_mme_free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reads_a_test),
        cmocka_unit_test(test_units_and_codes),
        cmocka_unit_test(test_malformed_tests_are_refused_with_file_and_line),
        cmocka_unit_test(test_written_test_reads_back),
        cmocka_unit_test(test_derivative_and_integral_within_their_error_bounds),
        cmocka_unit_test(test_body_fixed_sensor_at_rest_gives_no_acceleration),
        cmocka_unit_test(test_absent_channels_are_zero),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
