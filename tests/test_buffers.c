/*
 * test_buffers.c - fixed-size buffers filled from files, paths and options
 * never cut what they hold silently (docs/development.md "Fixed-size
 * buffers"): a path, a key, a channel code or a comment's value too long
 * for its buffer is refused with an error naming the file and line (or the
 * option) and the limit, and what fits is kept whole.
 */
#include "testutil.h"

#include "assess/corridor.h"
#include "assess/score.h"
#include "base/base.h"
#include "io/csv.h"
#include "io/isomme.h"
#include "io/lsdyna_curve.h"
#include "studies/modelfile.h"
#include "studies/study.h"
#include "headneck.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char *const dir = hn_test_dir; /* testutil.h */

/* n copies of c, NUL-terminated (malloc'ed). */
static char *repeat(char c, size_t n)
{
    char *s = malloc(n + 1);
    assert_non_null(s);
    memset(s, c, n);
    s[n] = '\0';
    return s;
}

static void assert_error_has(const char *what)
{
    if (!strstr(hn_last_error(), what))
        fail_msg("expected '%s' in: %s", what, hn_last_error());
}

/* ---- paths ------------------------------------------------------------------- */

/* hn_path_resolve says when the result does not fit (it used to cut it). */
static void test_path_resolve_refuses_a_cut(void **state)
{
    (void)state;
    char out[64];
    assert_int_equal(hn_path_resolve(out, sizeof out, "models/loadcases/a.yaml", "../in.csv"), 0);
    assert_string_equal(out, "models/in.csv");
    char *rel = repeat('x', 60);
    assert_int_equal(hn_path_resolve(out, sizeof out, "models/loadcases/a.yaml", rel), -1);
    assert_int_equal(hn_path_resolve(out, sizeof out, NULL, rel), 0); /* 60 bytes fit */
    free(rel);
}

/* A load case whose input, resolved beside it, is longer than a path may
 * be: refused naming file:line and the limit, not cut into another file. */
static void test_loadcase_input_path_too_long(void **state)
{
    (void)state;
    char *text = hn_test_slurp("models/loadcases/jari_synthetic.yaml");
    char *name = repeat('n', 4030); /* fits the field (4095), not beside the file */
    size_t len = strlen(text) + 5000;
    char *mod = malloc(len);
    assert_non_null(mod);
    const char *line = strstr(text, "input: ");
    assert_non_null(line);
    const char *eol = strchr(line, '\n');
    snprintf(mod, len, "%.*sinput: ../%s/%s.csv%s", (int)(line - text), text, name, name + 3980,
             eol);
    char sub[512], path[600];
    snprintf(sub, sizeof sub, "%s/a_folder_that_makes_the_input_longer", dir);
    assert_int_equal(mkdir(sub, 0777), 0);
    snprintf(path, sizeof path, "%s/lc.yaml", sub);
    hn_test_write(path, mod);
    int lineno = 1;
    for (const char *p = mod; p < mod + (line - text); p++)
        lineno += *p == '\n';
    char where[700];
    snprintf(where, sizeof where,
             "%s:%d: input: the path resolved beside the load case is longer "
             "than 4095 bytes",
             path, lineno);
    hn_loadcase *lc = NULL;
    assert_int_equal(hn_loadcase_load(path, &lc), HN_ERR_INVALID);
    assert_null(lc);
    assert_error_has(where);
    free(text);
    free(name);
    free(mod);
}

/* The ISO-MME folder beside a CSV: refused when it does not fit. */
static void test_mme_folder_beside_too_long(void **state)
{
    (void)state;
    char d[32];
    assert_int_equal(hn_mme_dir_beside("out/case3.csv", d, sizeof d), HN_OK);
    assert_string_equal(d, "out/case3_mme");
    assert_int_equal(hn_mme_dir_beside("out/a_rather_long_name_of_case3.csv", d, sizeof d),
                     HN_ERR_ARG);
    assert_error_has("is longer than 31 bytes");
    char *csv = repeat('c', 300);
    memcpy(csv + 296, ".csv", 4);
    char big[400];
    assert_int_equal(hn_mme_replace_beside(csv, big, sizeof big), HN_ERR_ARG);
    assert_error_has("a test number of 296 bytes; at most 255");
    free(csv);
}

/* ---- keys -------------------------------------------------------------------- */

/* A model file's key too long for a field path: refused with its line by
 * the rewriter (scale, calibrate, studies), never matched cut. */
static void test_model_file_key_too_long(void **state)
{
    (void)state;
    char *key = repeat('k', 200);
    char text[512], path[300];
    snprintf(text, sizeof text, "model: x   # P\nhead:\n  %s: 1   # P\n", key);
    snprintf(path, sizeof path, "%s/longkey.yaml", dir);
    hn_test_write(path, text);
    hn_mfile f;
    assert_int_not_equal(hn_mfile_open(&f, path), HN_OK);
    char where[400];
    snprintf(where, sizeof where, "%s:3: key 'kkkk", path);
    assert_error_has(where);
    assert_error_has("the field path is longer than 127 bytes");
    free(key);
}

/* A number written with more characters than the rewriter keeps: refused
 * (a scaled copy would carry it cut). */
static void test_model_file_number_too_long(void **state)
{
    (void)state;
    char *digits = repeat('0', 70);
    char text[512], path[300];
    snprintf(text, sizeof text, "model: x   # P\nhead:\n  mass_kg: 3.%s1   # P\n", digits);
    snprintf(path, sizeof path, "%s/longnumber.yaml", dir);
    hn_test_write(path, text);
    hn_mfile f;
    assert_int_not_equal(hn_mfile_open(&f, path), HN_OK);
    char where[400];
    snprintf(where, sizeof where,
             "%s:3: head.mass_kg: a number written with 73 characters; at "
             "most 63",
             path);
    assert_error_has(where);
    free(digits);
}

/* A model derived by a field path with an overlong key: refused, saying the limit. */
static void test_derive_key_too_long(void **state)
{
    (void)state;
    hn_model *m = hn_test_load_model("models/female35.yaml");
    assert_non_null(m);
    char *key = repeat('k', 200);
    char path[300];
    snprintf(path, sizeof path, "head.%s", key);
    const char *paths[1] = {path};
    double v = 1.0;
    hn_model *d = NULL;
    assert_int_not_equal(hn_model_derive(m, 1, paths, &v, &d), HN_OK);
    assert_null(d);
    assert_error_has("models/female35.yaml");
    assert_error_has("overlong key after 'head' (keys of 1 to 127 bytes)");
    free(key);
    hn_model_free(m);
}

/* A study's --param PATH too long for a field path: refused with the limit. */
static void test_study_param_path_too_long(void **state)
{
    (void)state;
    static hn_study s; /* large */
    assert_int_equal(hn_study_open(&s, "models/female35.yaml", 1, 0), HN_OK);
    char *key = repeat('k', 200);
    char spec[300];
    snprintf(spec, sizeof spec, "head.%s=0.5:2", key);
    assert_int_equal(hn_study_add_param(&s, spec), HN_ERR_INVALID);
    assert_error_has("a field path of 205 bytes; at most 127");
    hn_study_close(&s);
    free(key);
}

/* The CLI: a new model's --name and a sweep's load case path that do not
 * fit are refused (they were cut into another name, another file). */
static void test_cli_name_and_sweep_path_too_long(void **state)
{
    (void)state;
    static char out[16384];
    char *name = repeat('m', 70);
    int rc = hn_test_run(out, sizeof out,
                         "%s scale models/male50.yaml --stature-cm 160 --mass-kg 50 --name %s "
                         "--out %s/scaled.yaml",
                         HN_CLI, name, dir);
    assert_int_not_equal(rc, 0);
    if (!strstr(out, "has 70 bytes; at most 63"))
        fail_msg("%s", out);
    char *lc = repeat('l', 4100);
    rc = hn_test_run(out, sizeof out,
                     "%s sweep models/female35.yaml --case 3 --grid 'loadcase=%s' --out %s/s.csv",
                     HN_CLI, lc, dir);
    assert_int_not_equal(rc, 0);
    if (!strstr(out, "--grid: loadcase: a path of 4100 bytes; at most 4095"))
        fail_msg("%s", out);
    free(name);
    free(lc);
}

/* An outline corridor file whose source name (row 1) is longer than a set
 * keeps: refused with its line (the name is compared, never cut). */
static void test_corridor_source_too_long(void **state)
{
    (void)state;
    char *src = repeat('S', 70);
    char text[1024], path[300];
    snprintf(text, sizeof text,
             "# a comment line\n%s;%s\nHT1;HT1\nangle;angle\nX;Y\n0;0\n10;1\n20;0\n", src, src);
    snprintf(path, sizeof path, "%s/longsource.csv", dir);
    hn_test_write(path, text);
    hn_corridor_set set;
    assert_int_equal(hn_corridor_set_load(path, NULL, &set), HN_ERR_INVALID);
    char where[400];
    snprintf(where, sizeof where, "%s:2: source 'SSSS", path);
    assert_error_has(where);
    assert_error_has("is longer than 63 bytes");
    free(src);
}

/* ---- channel codes ----------------------------------------------------------- */

/* A channel list naming a code longer than ISO-MME's 16 characters:
 * refused with file:line (test_isomme.c checks an 80-character one in the
 * list; this one is in the channel file itself). A channel's name, however
 * long, is written whole and read back whole. */
static void test_channel_name_written_whole(void **state)
{
    (void)state;
    hn_mme_test *t = NULL;
    assert_int_equal(hn_mme_new("LONGNAME", &t), HN_OK);
    char *name = repeat('a', 700);
    double v[3] = {1, 2, 3};
    assert_int_equal(
        hn_mme_add_channel(t, "10HEAD0000H3ACXA", name, "m/s**2", 0.0, 1e-3, 3, v, NULL), HN_OK);
    char out[300], mme[400];
    snprintf(out, sizeof out, "%s/longname", dir);
    assert_int_equal(hn_mme_write(t, out), HN_OK);
    hn_mme_free(t);
    char chn[400];
    snprintf(chn, sizeof chn, "%s/Channel/LONGNAME.chn", out);
    char *list = hn_test_slurp(chn);
    char want[800];
    snprintf(want, sizeof want, "10HEAD0000H3ACXA / %s\r\n", name);
    assert_non_null(strstr(list, want)); /* was cut at 500 bytes */
    free(list);
    snprintf(mme, sizeof mme, "%s/LONGNAME.mme", out);
    assert_int_equal(hn_mme_read(mme, &t), HN_OK);
    assert_int_equal(t->nchan, 1);
    assert_string_equal(t->chan[0].code, "10HEAD0000H3ACXA");
    assert_string_equal(t->chan[0].name, name);
    hn_mme_free(t);
    /* a code of 17 characters in the list: refused with file:line */
    char *bad = hn_test_slurp(chn);
    char *at = strstr(bad, "10HEAD0000H3ACXA /");
    assert_non_null(at);
    size_t pre = (size_t)(at - bad);
    char *mod = malloc(strlen(bad) + 2);
    assert_non_null(mod);
    snprintf(mod, strlen(bad) + 2, "%.*s10HEAD0000H3ACXAX%s", (int)pre, bad, at + 16);
    hn_test_write(chn, mod);
    assert_int_equal(hn_mme_read(mme, &t), HN_ERR_INVALID);
    assert_error_has("Channel/LONGNAME.chn:");
    assert_error_has("channel code '10HEAD0000H3ACXAX' has 17 characters: expected 16");
    free(bad);
    free(mod);
    free(name);
}

/* ---- comment values ---------------------------------------------------------- */

/* A simulation CSV's "# key: value" line longer than the caller's buffer:
 * -1 and an error naming file:line, the key and the limit; never cut. */
static void test_comment_value_too_long(void **state)
{
    (void)state;
    char *src = repeat('s', 600);
    char text[1024], path[300];
    snprintf(text, sizeof text,
             "#\n# model: female35\n\n# nkm_intercepts_N_Nm: 845,88.1,47.5\n"
             "# nkm_intercepts_source: %s\ntime_ms,a\n0,1\n",
             src);
    snprintf(path, sizeof path, "%s/comments.csv", dir);
    hn_test_write(path, text);
    hn_table t;
    assert_int_equal(hn_table_read(path, &t), HN_OK);
    char v[1024];
    assert_int_equal(hn_table_comment_value(&t, "model", v, sizeof v), 1);
    assert_string_equal(v, "female35");
    assert_int_equal(hn_table_comment_value(&t, "case", v, sizeof v), 0);
    assert_string_equal(v, "");
    assert_int_equal(hn_table_comment_value(&t, "nkm_intercepts_source", v, 601), 1);
    assert_string_equal(v, src); /* whole, 600 bytes */
    assert_int_equal(hn_table_comment_value(&t, "nkm_intercepts_source", v, 600), -1);
    assert_string_equal(v, "");
    char where[400];
    snprintf(where, sizeof where,
             "%s:5: comment 'nkm_intercepts_source': the value has 600 bytes; at most 599", path);
    assert_error_has(where);
    /* the injury criteria of a CSV read back refuse it too (512 bytes) */
    hn_injury_config cfg;
    assert_int_equal(hn_injury_config_of_channels(hn_channel_of_table, &t, &cfg), HN_ERR_INVALID);
    assert_error_has("at most 511");
    hn_table_free(&t);
    free(src);
}

/* A model file's provenance comment longer than the loader keeps: refused
 * with its line (the estimate count reads "source: E" at its end). */
static void test_provenance_source_too_long(void **state)
{
    (void)state;
    char *text = hn_test_slurp("models/female35.yaml");
    const char *at = strstr(text, "\nhead:\n");
    assert_non_null(at);
    const char *line = strstr(at + 1, "# ");
    assert_non_null(line);
    const char *eol = strchr(line, '\n');
    char *more = repeat('y', 1100);
    size_t len = strlen(text) + 1200;
    char *mod = malloc(len);
    assert_non_null(mod);
    snprintf(mod, len, "%.*s %s%s", (int)(eol - text), text, more, eol);
    int lineno = 1;
    for (const char *p = text; p < eol; p++)
        lineno += *p == '\n';
    char path[300];
    snprintf(path, sizeof path, "%s/longsource.yaml", dir);
    hn_test_write(path, mod);
    hn_model *m = NULL;
    assert_int_equal(hn_model_load(path, &m), HN_ERR_INVALID);
    char where[400];
    snprintf(where, sizeof where, "%s:%d: ", path, lineno);
    assert_error_has(where);
    assert_error_has("the provenance comment's source has");
    assert_error_has("at most 1023");
    free(text);
    free(more);
    free(mod);
}

/* An LS-DYNA field longer than the reader's 95 characters: refused with
 * file:line, not cut into another number. */
static void test_lsdyna_field_too_long(void **state)
{
    (void)state;
    char *zeros = repeat('0', 110);
    char text[1024], path[300];
    snprintf(text, sizeof text,
             "*KEYWORD\n*DEFINE_CURVE\n1,0,1.0,1.0,0.0,0.0\n0.0,0.0\n1.0,0.%s1\n*END\n", zeros);
    snprintf(path, sizeof path, "%s/longfield.key", dir);
    hn_test_write(path, text);
    hn_lsdyna_curve c;
    assert_int_not_equal(hn_lsdyna_curve_read(path, 0, &c), HN_OK);
    char where[400];
    snprintf(where, sizeof where, "%s:5: a field of more than 95 characters", path);
    assert_error_has(where);
    free(zeros);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_path_resolve_refuses_a_cut),
        cmocka_unit_test(test_loadcase_input_path_too_long),
        cmocka_unit_test(test_mme_folder_beside_too_long),
        cmocka_unit_test(test_model_file_key_too_long),
        cmocka_unit_test(test_model_file_number_too_long),
        cmocka_unit_test(test_derive_key_too_long),
        cmocka_unit_test(test_study_param_path_too_long),
        cmocka_unit_test(test_cli_name_and_sweep_path_too_long),
        cmocka_unit_test(test_corridor_source_too_long),
        cmocka_unit_test(test_channel_name_written_whole),
        cmocka_unit_test(test_comment_value_too_long),
        cmocka_unit_test(test_provenance_source_too_long),
        cmocka_unit_test(test_lsdyna_field_too_long),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
