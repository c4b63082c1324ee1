/* test_csv.c - the CSV table reader: good tables and each kind of bad one. */
#include "testutil.h"
#include "base/base.h"
#include "io/csv.h"
#include "model/internal.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

static char *const dir = hn_test_dir; /* testutil.h */

static void path_of(char *p, size_t n, const char *name) { snprintf(p, n, "%s/%s", dir, name); }

static void test_reads_table_with_comments(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "good.csv");
    hn_test_write(
        p, "# synthetic: made by hand\n# second line\ntime_ms, a_mps2\n0,1.5\n1, -2e-3\n\n2,3\n");
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    assert_int_equal(t.ncol, 2);
    assert_int_equal(t.nrow, 3);
    assert_string_equal(t.names[1], "a_mps2");
    assert_near(t.col[1][1], -2e-3, 1e-15);
    assert_non_null(strstr(t.comments, "synthetic"));
    assert_int_equal(hn_table_check_increasing(&t, "time_ms"), HN_OK);
    assert_null(hn_table_require(&t, "nope"));
    assert_non_null(strstr(hn_last_error(), "nope"));
    hn_table_free(&t);
}

static void expect_error(const char *name, const char *text, const char *needle)
{
    char p[512];
    path_of(p, sizeof p, name);
    hn_test_write(p, text);
    hn_table t;
    assert_int_not_equal(hn_table_read(p, &t), HN_OK);
    const char *msg = hn_last_error();
    if (!strstr(msg, needle) || !strstr(msg, name))
        fail_msg("message for %s was '%s', expected it to contain '%s'", name, msg, needle);
}

static void test_rejects_bad_tables(void **state)
{
    (void)state;
    expect_error("nan.csv", "time_ms,a\n0,1\n1,nan\n", ":3:");
    expect_error("empty_cell.csv", "time_ms,a\n0,\n", "not a finite decimal number");
    /* hexadecimal is no number in a file (0x1p-8 was read as 0.0039) */
    expect_error("hex.csv", "time_ms,a\n0,1\n1,0x1p-8\n", ":3: column 'a': '0x1p-8' is not");
    expect_error("hex_fast.csv", "time_ms,a\n0,0x10\n", "'0x10' is not a finite decimal");
    expect_error("ragged.csv", "time_ms,a\n0,1,2\n", "3 fields, expected 2");
    expect_error("noheader.csv", "# only a comment\n", "no header");
    expect_error("nodata.csv", "time_ms,a\n", "no data rows");
    expect_error("dup.csv", "a,a\n1,2\n", "appears twice");
    expect_error("text.csv", "time_ms,a\n0,abc\n", "'abc'");
    /* an underflow is a finite number, 0 (1e-400 was "not a finite number");
     * an overflow is not */
    char p[512];
    path_of(p, sizeof p, "tiny.csv");
    FILE *fp = fopen(p, "w");
    assert_non_null(fp);
    fputs("time_ms,a\n0,1e-400\n1, 1e-400 \n", fp);
    fclose(fp);
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    assert_true(t.col[1][0] == 0.0 && t.col[1][1] == 0.0);
    hn_table_free(&t);
    expect_error("huge.csv", "time_ms,a\n0,1e400\n", "'1e400' is not a finite decimal number");
}

/* The rows are read in one pass (csv.c read_row_fast) unless a row is
 * not plain numbers between separators, which the splitting reader then
 * reads or refuses: both give strtod's values and the same messages. */
static void test_one_pass_rows_as_split_ones(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "blanks.csv");
    hn_test_write(p, "time_ms;a;b\r\n0 ;\t1.5; -2e-3\r\n1;8e0 ; 0.12345678901234567890123\n"
                     "2;+7;\v4\n");
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    assert_int_equal(t.ncol, 3);
    assert_int_equal(t.nrow, 3);
    const double want[3][3] = {{0, 1.5, strtod("-2e-3", NULL)},
                               {1, 8.0, strtod("0.12345678901234567890123", NULL)},
                               {2, 7.0, 4.0}};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            if (memcmp(&t.col[c][r], &want[r][c], sizeof(double)) != 0)
                fail_msg("row %d column %d: %.17g, expected %.17g", r, c, t.col[c][r], want[r][c]);
    assert_int_equal(t.line[2], 4);
    hn_table_free(&t);
    expect_error("trailing.csv", "time_ms,a\n0,1\n1,1e5x\n", "'1e5x'");
    expect_error("short.csv", "time_ms,a,b\n0,1,2\n1,2\n", "2 fields, expected 3");
    expect_error("hex_split.csv", "time_ms,a\n0 , 0x1p3 \n", "'0x1p3'"); /* decimal only */
    expect_error("blank_cell.csv", "time_ms,a\n0,  \t\n", ":2: column 'a'");
}

/* Table a read in one pass is table b read by splitting its rows: the
 * same names, rows, lines and bits. */
static int same_table(const hn_table *a, const hn_table *b)
{
    if (a->ncol != b->ncol || a->nrow != b->nrow || strcmp(a->comments, b->comments) ||
        memcmp(a->line, b->line, a->nrow * sizeof *a->line))
        return 0;
    for (int c = 0; c < a->ncol; c++)
        if (strcmp(a->names[c], b->names[c]) ||
            memcmp(a->col[c], b->col[c], a->nrow * sizeof *a->col[c]))
            return 0;
    return 1;
}

/* The columns' pages mapped ahead for the rows the first row's length
 * predicts (csv.c grow_rows): a first row far shorter or far longer than
 * the rest reads to the same table as with nothing mapped ahead. */
static void test_pages_ahead_any_row_lengths(void **state)
{
    (void)state;
    for (int first_short = 0; first_short < 2; first_short++) {
        char p[512];
        path_of(p, sizeof p, first_short ? "first_short.csv" : "first_long.csv");
        FILE *f = fopen(p, "w");
        assert_non_null(f);
        fprintf(f, "time_ms,a,b\n");
        if (first_short)
            fprintf(f, "0,1,2\n");
        else
            fprintf(f, "0,1.000000000000000000000000000000000000001,2.0000000000000000000000001\n");
        for (int r = 1; r < 5000; r++)
            fprintf(f, first_short ? "%d,%.17g,%.17g\n" : "%d,%g,%g\n", r, r * 0.1234567,
                    -r * 3.3e-3);
        fclose(f);
        hn_table a, b;
        assert_int_equal(hn_table_read(p, &a), HN_OK);
        hn_pages_warm_set(0);
        hn_status sb = hn_table_read(p, &b);
        hn_pages_warm_set(1);
        assert_int_equal(sb, HN_OK);
        assert_int_equal(a.nrow, 5000);
        if (!same_table(&a, &b))
            fail_msg("%s: the table read with its pages mapped ahead differs", p);
        hn_table_free(&a);
        hn_table_free(&b);
    }
}

/* hn_prefault maps the whole pages inside the range, and only those. */
static void test_prefault_maps_whole_pages(void **state)
{
    (void)state;
    long page = sysconf(_SC_PAGESIZE);
    size_t len = 16 * (size_t)page;
    unsigned char *m = mmap(NULL, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    assert_true(m != MAP_FAILED);
    unsigned char res[16];
    assert_int_equal(mincore(m, len, res), 0);
    for (int i = 0; i < 16; i++)
        assert_int_equal(res[i] & 1, 0);
#ifdef MADV_POPULATE_WRITE
    if (madvise(m + 8 * page, (size_t)page, MADV_POPULATE_WRITE) != 0) {
        munmap(m, len);
        skip(); /* a kernel before 5.14: hn_prefault does nothing there */
    }
#endif
    hn_prefault(m + 100, len - 200); /* pages 1 .. 14 whole, 0 and 15 in part */
    assert_int_equal(mincore(m, len, res), 0);
    for (int i = 0; i < 16; i++)
        if ((res[i] & 1) != (i >= 1 && i <= 14))
            fail_msg("page %d of 16: resident %d after hn_prefault of bytes 100 .. %zu", i,
                     res[i] & 1, len - 100);
    munmap(m, len);
}

/* Every bundled CSV file (models/ and its directories) reads the same in
 * one pass as split row by row (hn_table_set_one_pass 0: the reader
 * before the one-pass rows). */
static void test_bundled_tables_one_pass_as_split(void **state)
{
    (void)state;
    static const char *const dirs[] = {"models",
                                       "models/inputs",
                                       "models/corridors",
                                       "models/stemper2004",
                                       "models/stemper2004/female35",
                                       "models/volunteer2021"};
    long rows = 0;
    int files = 0;
    for (size_t d = 0; d < sizeof dirs / sizeof *dirs; d++) {
        DIR *dir = opendir(dirs[d]);
        assert_non_null(dir);
        for (struct dirent *de; (de = readdir(dir));) {
            size_t l = strlen(de->d_name);
            if (l < 5 || strcmp(de->d_name + l - 4, ".csv"))
                continue;
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", dirs[d], de->d_name);
            hn_table a, b;
            hn_status sa = hn_table_read(path, &a);
            hn_table_set_one_pass(0);
            hn_status sb = hn_table_read(path, &b);
            hn_table_set_one_pass(1);
            assert_int_equal(sa, sb);
            if (sa == HN_OK && !same_table(&a, &b))
                fail_msg("%s: read in one pass differs from the split reading", path);
            rows += sa == HN_OK ? (long)a.nrow : 0;
            files++;
            hn_table_free(&a);
            hn_table_free(&b);
        }
        closedir(dir);
    }
    print_message("  %d files, %ld rows: identical\n", files, rows);
    assert_true(files >= 18 && rows > 7000);
}

static void test_rejects_nonincreasing_time(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "time.csv");
    hn_test_write(p, "time_ms,a\n0,1\n1,1\n1,2\n");
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    assert_int_equal(hn_table_check_increasing(&t, "time_ms"), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "row 3"));
    hn_table_free(&t);
}

static void test_writer_is_atomic(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "out.csv");
    hn_csv_writer w;
    assert_int_equal(hn_csv_open(&w, p), HN_OK);
    fprintf(w.fp, "a\n1\n");
    assert_false(hn_test_exists(p)); /* not visible until committed */
    assert_int_equal(hn_csv_commit(&w), HN_OK);
    assert_true(hn_test_exists(p));
    assert_int_not_equal(hn_csv_open(&w, "/nonexistent-dir/x.csv"), HN_OK);
    assert_non_null(strstr(hn_last_error(), "/nonexistent-dir/x.csv"));
}

/* Write text through the writer; return the commit's status. */
static hn_status write_text(const char *path, const char *text)
{
    hn_csv_writer w;
    assert_int_equal(hn_csv_open(&w, path), HN_OK);
    fputs(text, w.fp);
    return hn_csv_commit(&w);
}

/* A written value that is not finite refuses the whole file, names its line
 * and column, and leaves neither the file nor its temporary behind (nor an
 * earlier complete file at that path changed). */
static void test_writer_refuses_nonfinite(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "nf.csv");
    assert_int_equal(write_text(p, "# nan in a comment is text\ntime_ms,x,y\n0,1,2\n"), HN_OK);
    const char *bad[] = {"time_ms,x,y\n0,1,2\n1,nan,2\n",  "time_ms,x,y\n0,1,2\n1,3,-inf\n",
                         "time_ms,x,y\n0,1,2\n1,3,-nan\n", "time_ms,x,y\n0,INF,2\n",
                         "time_ms,x,y\n0,1, nan(0x8)\n",   "time_ms,x,y\n0,1,Infinity\n"};
    const char *where[] = {"line 3, column 2 ('x'): the value 'nan'",
                           "line 3, column 3 ('y'): the value '-inf'",
                           "'-nan'",
                           "line 2, column 2 ('x')",
                           "nan(0x8)",
                           "Infinity"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        assert_int_equal(write_text(p, bad[i]), HN_ERR_INVALID);
        if (!strstr(hn_last_error(), where[i]) || !strstr(hn_last_error(), "nothing written"))
            fail_msg("case %zu: '%s' lacks '%s'", i, hn_last_error(), where[i]);
    }
    /* the earlier good file is unchanged; no temporary is left */
    hn_table t;
    assert_int_equal(hn_table_read(p, &t), HN_OK);
    assert_int_equal(t.nrow, 1);
    hn_table_free(&t);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "ls %s | grep -q tmp", dir);
    assert_int_not_equal(system(cmd), 0);
    /* JSON: line only; names that merely contain the letters are text */
    path_of(p, sizeof p, "nf.json");
    assert_int_equal(write_text(p, "{\"info\": 1, \"nancy\": \"infinite\"}\n"), HN_OK);
    assert_int_equal(write_text(p, "{\n  \"a\": 1,\n  \"b\": nan\n}\n"), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "nf.json: line 3: the value 'nan'"));
}

/* An input column that is an input's quantity in other units (t1_ax_g,
 * time_s) or another known channel's (head_x_cm) is refused with the
 * expected name; it was ignored (the input's own column then missing, or
 * read as if the g column were not there). Another column passes. */
static void test_input_columns_in_other_units(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "units.csv");
    const struct {
        const char *header, *want;
    } cases[] = {
        {"time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2,t1_ax_g",
         "column 6: 't1_ax_g' has units 'g'; expected t1_ax_mps2"},
        {"time_s,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2",
         "column 1: 'time_s' has units 's'; expected time_ms"},
        {"time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2,head_x_cm",
         "column 6: channel 'head_x_cm' has units 'cm'; expected head_x_mm"},
        {"time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2,operator_note", NULL},
    };
    for (int k = 0; k < 4; k++) {
        char text[512];
        int commas = 0;
        for (const char *c = cases[k].header; *c; c++)
            commas += *c == ',';
        int extra = commas > 4; /* a sixth column */
        snprintf(text, sizeof text, "%s\n0,0,0,0,0%s\n1,1,1,0,0%s\n", cases[k].header,
                 extra ? ",0" : "", extra ? ",0" : "");
        hn_test_write(p, text);
        hn_input *in = NULL;
        hn_status st = hn_input_load(p, &in);
        hn_input_free(in);
        if (!cases[k].want) {
            assert_int_equal(st, HN_OK);
            continue;
        }
        print_message("  %s\n", hn_last_error());
        assert_int_equal(st, HN_ERR_INVALID);
        assert_non_null(strstr(hn_last_error(), cases[k].want));
    }
}

/* hn_input_write refuses, before writing anything, rows the input reader
 * would refuse: times that do not increase as printed, a first time other
 * than 0, a value beyond the plausible limits, too many rows; good rows read
 * back. */
static void test_input_writer_refuses_what_the_reader_would(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "in.csv");
    enum { N = 11 };
    double t[N], a[N];
    for (int i = 0; i < N; i++)
        t[i] = i * 0.1, a[i] = 10.0 * i;
    hn_input_rows rows = {.n = N, .col = {t, a, a, NULL, NULL}, .time_format = "%.4f"};
    assert_int_equal(hn_input_write(p, &rows, NULL, NULL), HN_OK);
    hn_input *in = NULL;
    assert_int_equal(hn_input_load(p, &in), HN_OK);
    hn_input_free(in);
    char *good = hn_test_slurp(p);
    /* each bad set: refused, naming what, and the good file left as it was */
    for (int i = 0; i < N; i++)
        t[i] = i * 0.00004; /* 0.0000, 0.0000, 0.0001, ...: as printed they repeat */
    assert_int_equal(hn_input_write(p, &rows, NULL, NULL), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "row 2: time_ms 0.0000 does not increase"));
    for (int i = 0; i < N; i++)
        t[i] = 1.0 + i * 0.1;
    assert_int_equal(hn_input_write(p, &rows, NULL, NULL), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "the first time_ms is 1.0000, expected 0"));
    for (int i = 0; i < N; i++)
        t[i] = i * 0.1;
    a[5] = 2030.02; /* a sled in mm/s², say */
    assert_int_equal(hn_input_write(p, &rows, NULL, NULL), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "row 6 (time_ms 0.5000): sled_ax_mps2 = 2030.02 is "
                                            "beyond the plausible ±2000"));
    rows.n = 1;
    assert_int_equal(hn_input_write(p, &rows, NULL, NULL), HN_ERR_INVALID);
    char *after = hn_test_slurp(p);
    assert_string_equal(after, good);
    free(good), free(after);
}

/* hn_csv_write_columns leaves out a column with no finite value (naming it
 * and why) and writes the others; a column with some NaN is written and
 * then refused at commit. */
static void test_write_columns_leaves_out_uncomputed(void **state)
{
    (void)state;
    char p[512];
    path_of(p, sizeof p, "cols.csv");
    char names[3][16] = {"time_ms", "nic_m2ps2", "x"};
    double t[2] = {0, 1}, nic[2] = {NAN, NAN}, x[2] = {5, 6};
    double *cols[3] = {t, nic, x};
    hn_csv_writer w;
    assert_int_equal(hn_csv_open(&w, p), HN_OK);
    assert_int_equal(hn_csv_write_columns(w.fp, names[0], sizeof names[0], cols, 3, 2, "too short"),
                     1);
    assert_int_equal(hn_csv_commit(&w), HN_OK);
    char text[256];
    FILE *fp = fopen(p, "r");
    assert_non_null(fp);
    size_t n = fread(text, 1, sizeof text - 1, fp);
    fclose(fp);
    text[n] = '\0';
    assert_string_equal(text, "# not computed: nic_m2ps2 (too short)\ntime_ms,x\n0,5\n1,6\n");
    nic[1] = 2;
    assert_int_equal(hn_csv_open(&w, p), HN_OK);
    assert_int_equal(hn_csv_write_columns(w.fp, names[0], sizeof names[0], cols, 3, 2, NULL), 0);
    assert_int_equal(hn_csv_commit(&w), HN_ERR_INVALID);
    assert_non_null(strstr(hn_last_error(), "line 2, column 2 ('nic_m2ps2')"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reads_table_with_comments),
        cmocka_unit_test(test_rejects_bad_tables),
        cmocka_unit_test(test_one_pass_rows_as_split_ones),
        cmocka_unit_test(test_bundled_tables_one_pass_as_split),
        cmocka_unit_test(test_pages_ahead_any_row_lengths),
        cmocka_unit_test(test_prefault_maps_whole_pages),
        cmocka_unit_test(test_rejects_nonincreasing_time),
        cmocka_unit_test(test_writer_is_atomic),
        cmocka_unit_test(test_writer_refuses_nonfinite),
        cmocka_unit_test(test_input_writer_refuses_what_the_reader_would),
        cmocka_unit_test(test_input_columns_in_other_units),
        cmocka_unit_test(test_write_columns_leaves_out_uncomputed),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
