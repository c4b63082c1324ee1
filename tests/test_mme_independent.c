/*
 * test_mme_independent.c - an ISO-MME test written by `headneck export-mme`
 * (and by `simulate --format iso-mme`) read by a small reader written HERE
 * from the format description below, without src/io/isomme.c: every value
 * must come back identical to the simulation CSV's, at the same time.
 *
 * THE FORMAT, as this reader understands it (ISO/TS 13499 as ISO-MME
 * archives and open readers such as pyisomme show it; see src/io/isomme.h):
 *  - a test is a folder: NUMBER.mme (the test file), Channel/NUMBER.chn (the
 *    channel list) and Channel/NUMBER.001, .002, ... (one file per channel,
 *    three digits, numbered as in the list);
 *  - every header line is "Name<blanks>:value": the name padded with blanks
 *    to 28 columns (a name of 28 characters or more is followed directly by
 *    the ':'), the value is the rest of the line after the first ':';
 *    lines end with CR LF; the text is 7-bit ASCII;
 *  - the channel list holds "Number of channels :N" and N lines "Name of
 *    channel NNN :CODE / name", CODE 16 letters or digits;
 *  - a channel file is a header (its "Channel code" the list's), then, from
 *    the first line without ':', one sample per line to the end of the file;
 *    "Number of samples" is their count; with "Reference channel :implicit"
 *    sample i is at "Time of first sample" + i * "Sampling interval" (s);
 *    "Unit" is the samples' unit.
 * The expected codes, units and columns are docs/formats.md's export-mme table.
 */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *const dir = hn_test_dir;
static char out[1 << 16];

/* ---- the independent reader --------------------------------------------- */

#define MAXF 96
typedef struct rfile {
    int nf;
    char name[MAXF][64], value[MAXF][512];
    size_t ns;
    double *s; /* samples (channel files) */
} rfile;

/* Read a file by the rules above; every line must end in CR LF and be ASCII,
 * every name be padded to 28 columns. */
static void read_file(const char *path, rfile *f, int samples)
{
    memset(f, 0, sizeof *f);
    FILE *fp = fopen(path, "rb");
    if (!fp)
        fail_msg("%s: missing", path);
    char line[2048];
    int in_data = 0, lineno = 0;
    size_t cap = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        size_t l = strlen(line);
        if (l < 2 || line[l - 2] != '\r' || line[l - 1] != '\n')
            fail_msg("%s:%d: the line does not end with CR LF", path, lineno);
        line[l - 2] = '\0';
        for (const unsigned char *p = (const unsigned char *)line; *p; p++)
            if (*p < 32 || *p > 126)
                fail_msg("%s:%d: byte 0x%02x is not printable ASCII", path, lineno, *p);
        char *colon = strchr(line, ':');
        if (!in_data && colon) {
            if (colon - line < 28)
                for (char *p = line; p < line + 28; p++)
                    if (p >= colon)
                        fail_msg("%s:%d: the name is not padded to 28 columns", path, lineno);
            if (colon - line > 28)
                for (char *p = line + 28; p < colon; p++)
                    if (*p == ' ')
                        fail_msg("%s:%d: padding beyond column 28", path, lineno);
            char *e = colon;
            while (e > line && e[-1] == ' ')
                e--;
            assert_true(f->nf < MAXF);
            snprintf(f->name[f->nf], 64, "%.*s", (int)(e - line), line);
            snprintf(f->value[f->nf], 512, "%s", colon + 1);
            f->nf++;
            continue;
        }
        if (!samples)
            fail_msg("%s:%d: a line without ':' in a header-only file", path, lineno);
        in_data = 1;
        if (f->ns == cap) {
            cap = cap ? 2 * cap : 256;
            f->s = realloc(f->s, cap * sizeof *f->s);
            assert_non_null(f->s);
        }
        char *end;
        f->s[f->ns] = strtod(line, &end);
        if (end == line || *end)
            fail_msg("%s:%d: '%s' is not a number", path, lineno, line);
        f->ns++;
    }
    fclose(fp);
}

static const char *get(const rfile *f, const char *name)
{
    for (int i = 0; i < f->nf; i++)
        if (!strcmp(f->name[i], name))
            return f->value[i];
    return NULL;
}

static double get_number(const rfile *f, const char *name)
{
    const char *v = get(f, name);
    if (!v)
        fail_msg("no field '%s'", name);
    char *end;
    double x = strtod(v, &end);
    if (end == v || *end)
        fail_msg("field '%s': '%s' is not a number", name, v);
    return x;
}

/* ---- the CSV, read independently too --------------------------------------- */

typedef struct csv {
    int ncol;
    char names[160][64];
    size_t nrow;
    double *v; /* nrow x ncol */
} csv;

static void read_csv(const char *path, csv *c)
{
    memset(c, 0, sizeof *c);
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    static char line[1 << 14];
    size_t cap = 0;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#')
            continue;
        line[strcspn(line, "\r\n")] = '\0';
        if (!c->ncol) {
            for (char *tok = strtok(line, ","); tok; tok = strtok(NULL, ","))
                snprintf(c->names[c->ncol++], 64, "%s", tok);
            continue;
        }
        if (c->nrow == cap) {
            cap = cap ? 2 * cap : 256;
            c->v = realloc(c->v, cap * (size_t)c->ncol * sizeof *c->v);
            assert_non_null(c->v);
        }
        char *p = line;
        for (int j = 0; j < c->ncol; j++) {
            c->v[c->nrow * (size_t)c->ncol + (size_t)j] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        c->nrow++;
    }
    fclose(fp);
}

static int csv_col(const csv *c, const char *name)
{
    for (int j = 0; j < c->ncol; j++)
        if (!strcmp(c->names[j], name))
            return j;
    return -1;
}

/* ---- docs/formats.md's export-mme table ----------------------------------------------------- */

static const struct {
    const char *column, *code, *unit;
} TABLE[] = {
    {"head_ax_mps2", "10HEADCG0000ACX0", "m/(s*s)"},
    {"oc_ax_mps2", "10NECKUP0000ACX0", "m/(s*s)"},
    {"t1_ax_mps2", "10THSP010000ACX0", "m/(s*s)"},
    {"head_theta_deg", "10HEADCG0000ANY0", "deg"},
    {"t1_theta_deg", "10THSP010000ANY0", "deg"},
    {"head_rel_t1_deg", "102HRT000000ANY0", "deg"},
    {"head_x_mm", "10HEADCG0000DSX0", "mm"},
    {"head_z_mm", "10HEADCG0000DSZ0", "mm"},
    {"head_x_rel_t1_mm", "102HRT000000DSX0", "mm"},
    {"t1_x_mm", "10THSP010000DSX0", "mm"},
    {"t1_z_mm", "10THSP010000DSZ0", "mm"},
    {"upper_neck_fx_N", "10NECKUP0000FOX0", "N"},
    {"upper_neck_fz_N", "10NECKUP0000FOZ0", "N"},
    {"upper_neck_my_Nm", "10NECKUP0000MOY0", "Nm"},
    {"nic_m2ps2", "10NICR000000000D", "m*m/(s*s)"},
    {"nkm", "10NKMC0000000000", "1"},
    {"upper_neck_fx_cfc1000_N", "10NECKUP0000FOXA", "N"},
    {"upper_neck_fz_cfc1000_N", "10NECKUP0000FOZA", "N"},
    {"upper_neck_my_cfc600_Nm", "10NECKUP0000MOYB", "Nm"},
    {"sled_ax_mps2", "S0SLED000000ACX0", "m/(s*s)"},
};
#define NTABLE (sizeof TABLE / sizeof *TABLE)

/* Read test NUMBER in folder tdir and compare every channel with the CSV:
 * identical values, times within 1e-12 s. Returns the number of channels. */
static int check_test(const char *tdir, const char *number, const char *csv_path)
{
    csv c;
    read_csv(csv_path, &c);
    int jt = csv_col(&c, "time_ms");
    assert_true(jt >= 0);
    char p[1024];
    rfile test, list;
    snprintf(p, sizeof p, "%s/%s.mme", tdir, number);
    read_file(p, &test, 0);
    assert_string_equal(get(&test, "Data format edition number"), "1.6");
    assert_string_equal(get(&test, "Number of test objects"), "1");
    snprintf(p, sizeof p, "%s/Channel/%s.chn", tdir, number);
    read_file(p, &list, 0);
    int n = (int)get_number(&list, "Number of channels");
    int listed = 0, matched = 0;
    for (int i = 0; i < list.nf; i++) {
        int num;
        char code[64];
        if (sscanf(list.name[i], "Name of channel %d", &num) != 1)
            continue;
        listed++;
        assert_int_equal(num, listed);
        assert_int_equal(sscanf(list.value[i], "%63s", code), 1);
        assert_int_equal(strlen(code), 16);
        assert_non_null(strstr(list.value[i], " / "));
        rfile ch;
        snprintf(p, sizeof p, "%s/Channel/%s.%03d", tdir, number, num);
        read_file(p, &ch, 1);
        assert_string_equal(get(&ch, "Channel code"), code);
        assert_string_equal(get(&ch, "Reference channel"), "implicit");
        assert_int_equal((size_t)get_number(&ch, "Number of samples"), ch.ns);
        double t0 = get_number(&ch, "Time of first sample"),
               dt = get_number(&ch, "Sampling interval");
        size_t k = 0;
        while (k < NTABLE && strcmp(TABLE[k].code, code))
            k++;
        if (k == NTABLE)
            fail_msg("channel %03d: code %s is not in docs/formats.md's export-mme table", num,
                     code);
        assert_string_equal(get(&ch, "Unit"), TABLE[k].unit);
        int j = csv_col(&c, TABLE[k].column);
        assert_true(j >= 0);
        assert_int_equal(ch.ns, c.nrow);
        for (size_t r = 0; r < ch.ns; r++) {
            double want = c.v[r * (size_t)c.ncol + (size_t)j];
            if (ch.s[r] != want)
                fail_msg("%s sample %zu: %.17g, the CSV %.17g", code, r, ch.s[r], want);
            double t = t0 + (double)r * dt, tw = c.v[r * (size_t)c.ncol + (size_t)jt] * 1e-3;
            if (fabs(t - tw) > 1e-12)
                fail_msg("%s sample %zu at %.15g s, the CSV at %.15g s", code, r, t, tw);
        }
        free(ch.s);
        matched++;
    }
    assert_int_equal(listed, n);
    free(c.v);
    return matched;
}

/* A CSV with awkward values (tiny, huge, negative zero, thirds) and the
 * columns of a simulation; export-mme; read independently. */
static void test_exported_csv_reads_back_identically(void **state)
{
    (void)state;
    char sim[512], tdir[512];
    snprintf(sim, sizeof sim, "%s/awkward.csv", dir);
    snprintf(tdir, sizeof tdir, "%s/awkward_mme", dir);
    FILE *fp = fopen(sim, "w");
    assert_non_null(fp);
    fprintf(fp, "# model: female35\n# case: 3\n# synthetic: yes\ntime_ms");
    for (size_t k = 0; k < NTABLE; k++)
        fprintf(fp, ",%s", TABLE[k].column);
    fprintf(fp, ",c0c1_deg\n");
    for (int r = 0; r <= 40; r++) {
        fprintf(fp, "%g", 0.5 * r);
        for (size_t k = 0; k < NTABLE; k++) {
            double v = (r % 5 == 0) ? 1e-300 * (double)k
                     : (r % 5 == 1) ? -0.0
                     : (r % 5 == 2) ? 123456.789012 * (double)k
                                    : (double)(r + (int)k) / 3.0;
            fprintf(fp, ",%.9g", v);
        }
        fprintf(fp, ",%d\n", r);
    }
    fclose(fp);
    assert_int_equal(hn_test_run(out, sizeof out, "%s export-mme %s --out %s --test-number AWK1",
                                 HN_CLI, sim, tdir),
                     0);
    assert_int_equal(check_test(tdir, "AWK1", sim), (int)NTABLE);
}

/* A real run: simulate --format iso-mme writes CASE.csv and CASE_mme/. */
static void test_simulated_case_reads_back_identically(void **state)
{
    (void)state;
    char sim[512], tdir[512];
    snprintf(sim, sizeof sim, "%s/case3.csv", dir);
    snprintf(tdir, sizeof tdir, "%s/case3_mme", dir);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate %s/models/female35.yaml --case 3 --duration-ms 60 "
                                 "--out %s --format iso-mme --quiet",
                                 HN_CLI, HN_SOURCE_DIR, sim),
                     0);
    int n = check_test(tdir, "case3", sim);
    print_message("  %d channels of case3 read back identically\n", n);
    assert_int_equal(n, (int)NTABLE);
    /* a rerun replaces the previous test of that number; a folder with other
     * files in it is refused and kept */
    char cmd[2048], stray[600];
    snprintf(cmd, sizeof cmd,
             "%s simulate %s/models/female35.yaml --case 3 --duration-ms 60 --out %s "
             "--format iso-mme --quiet",
             HN_CLI, HN_SOURCE_DIR, sim);
    assert_int_equal(hn_test_run(out, sizeof out, "%s", cmd), 0);
    assert_int_equal(check_test(tdir, "case3", sim), (int)NTABLE);
    snprintf(stray, sizeof stray, "%s/notes.txt", tdir);
    hn_test_write(stray, "a user's file\n");
    assert_int_equal(hn_test_run(out, sizeof out, "%s", cmd), 1);
    assert_non_null(strstr(out, "not replaced"));
    assert_true(hn_test_exists(stray));
    assert_int_equal(check_test(tdir, "case3", sim), (int)NTABLE);
    /* a bad --format is a usage error */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s simulate %s/models/female35.yaml --case 3 --out %s/x.csv "
                                 "--format mme",
                                 HN_CLI, HN_SOURCE_DIR, dir),
                     2);
    assert_non_null(strstr(out, "--format"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_exported_csv_reads_back_identically, hn_test_dir_setup,
                                        hn_test_dir_teardown),
        cmocka_unit_test_setup_teardown(test_simulated_case_reads_back_identically,
                                        hn_test_dir_setup, hn_test_dir_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
