/*
 * test_cli_docs.c - the command line's documentation is made from its
 * tables and kept current: docs/cli.md is what `headneck help --markdown`
 * prints, byte for byte (regenerate it with that command when an option
 * changes); `headneck help` lists every command of the one table, each
 * command's --help is generated; and the options the commands share are
 * spelled once in src/cli/ (the string literals "--case" and
 * "--duration-ms" appear in common_options.h only).
 */
#include "testutil.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char out[1 << 16];

/* The first line where a and b differ, for the failure message. */
static void first_difference(const char *a, const char *b, char *msg, size_t len)
{
    int line = 1;
    const char *la = a, *lb = b;
    while (*a && *a == *b) {
        if (*a == '\n')
            line++, la = a + 1, lb = b + 1;
        a++, b++;
    }
    snprintf(msg, len, "line %d:\n  docs/cli.md: %.*s\n  generated:   %.*s", line,
             (int)strcspn(la, "\n"), la, (int)strcspn(lb, "\n"), lb);
}

static void test_docs_cli_md_is_current(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/cli.md", hn_test_dir);
    assert_int_equal(hn_test_run(out, sizeof out, "%s help --markdown > %s", HN_CLI, path), 0);
    char *made = hn_test_slurp(path), *kept = hn_test_read_text(HN_SOURCE_DIR "/docs/cli.md");
    if (!kept)
        fail_msg("docs/cli.md is missing: run 'build/headneck help --markdown > docs/cli.md'");
    if (strcmp(made, kept)) {
        char where[1024];
        first_difference(kept, made, where, sizeof where);
        fail_msg("docs/cli.md is not what the option tables say (%s); regenerate it: "
                 "build/headneck help --markdown > docs/cli.md",
                 where);
    }
    /* every command has its section */
    assert_int_equal(hn_test_run(out, sizeof out, "%s help", HN_CLI), 0);
    int n = 0;
    for (char *line = strstr(out, "commands:\n"); line && (line = strchr(line, '\n'));) {
        char name[64];
        line++;
        if (sscanf(line, "  %63s", name) != 1 || line[0] != ' ')
            break;
        char heading[128];
        snprintf(heading, sizeof heading, "\n## headneck %s\n", name);
        if (!strstr(made, heading))
            fail_msg("docs/cli.md has no section for '%s'", name);
        n++;
    }
    assert_true(n >= 20);
    free(made);
    free(kept);
}

static void test_help_lists_the_commands(void **state)
{
    (void)state;
    static char list[1 << 14], again[1 << 14];
    assert_int_equal(hn_test_run(list, sizeof list, "%s help", HN_CLI), 0);
    assert_non_null(
        strstr(list, "  simulate          run one case of a model and write its CSV\n"));
    assert_non_null(strstr(list, "  version           print the version\n"));
    assert_int_equal(hn_test_run(again, sizeof again, "%s --help", HN_CLI), 0);
    assert_string_equal(list, again);
    assert_int_equal(hn_test_run(again, sizeof again, "%s", HN_CLI), 2); /* the list, on stderr */
    assert_string_equal(list, again);
    assert_int_equal(hn_test_run(out, sizeof out, "%s frobnicate", HN_CLI), 2);
    assert_string_equal(
        out, "headneck: 'frobnicate': unknown command (expected one of 'headneck help')\n");
    /* 'help COMMAND' is the command's --help */
    assert_int_equal(hn_test_run(list, sizeof list, "%s help sweep", HN_CLI), 0);
    assert_int_equal(hn_test_run(again, sizeof again, "%s sweep --help", HN_CLI), 0);
    assert_string_equal(list, again);
    assert_non_null(strstr(list, "usage: headneck sweep MODEL.yaml (--grid SPEC ... | --samples "));
    assert_non_null(
        strstr(list, "  --duration-ms MS       simulated time, a whole number of --dt-ms [default: "
                     "250]\n"));
    assert_int_equal(hn_test_run(out, sizeof out, "%s help frobnicate", HN_CLI), 2);
    assert_int_equal(hn_test_run(out, sizeof out, "%s version", HN_CLI), 0);
    assert_true(!strncmp(out, "headneck ", 9));
}

/* How often s occurs in the string literals of a C file's text. */
static int in_literals(const char *text, const char *s)
{
    int n = 0;
    size_t len = strlen(s);
    for (const char *p = text; *p; p++) {
        if (p[0] == '/' && p[1] == '*') { /* a comment */
            const char *end = strstr(p + 2, "*/");
            p = end ? end + 1 : p + strlen(p) - 1;
        } else if (p[0] == '/' && p[1] == '/') {
            p += strcspn(p, "\n");
            if (!*p)
                break;
        } else if (p[0] == '\'') { /* a character constant: '"' */
            p += p[1] == '\\' ? 3 : 2;
        } else if (p[0] == '"') {
            for (p++; *p && *p != '"'; p++) {
                if (!strncmp(p, s, len) && !(p[len] >= 'a' && p[len] <= 'z') && p[len] != '-')
                    n++;
                if (*p == '\\' && p[1])
                    p++;
            }
            if (!*p)
                break;
        }
    }
    return n;
}

static void test_shared_options_are_spelled_once(void **state)
{
    (void)state;
    const char *names[] = {"--case", "--duration-ms"};
    int count[2] = {0, 0};
    DIR *d = opendir(HN_SOURCE_DIR "/src/cli");
    assert_non_null(d);
    for (struct dirent *e; (e = readdir(d));) {
        size_t l = strlen(e->d_name);
        if (l < 3 || (strcmp(e->d_name + l - 2, ".c") && strcmp(e->d_name + l - 2, ".h")))
            continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/src/cli/%s", HN_SOURCE_DIR, e->d_name);
        char *text = hn_test_slurp(path);
        for (int k = 0; k < 2; k++) {
            int n = in_literals(text, names[k]);
            if (n && strcmp(e->d_name, "common_options.h"))
                fail_msg("src/cli/%s spells \"%s\" %d time(s): use common_options.h's", e->d_name,
                         names[k], n);
            count[k] += n;
        }
        free(text);
    }
    closedir(d);
    assert_int_equal(count[0], 1);
    assert_int_equal(count[1], 1);
    /* the scanner sees literals, not comments */
    assert_int_equal(in_literals("/* \"--case\" */ x = \"a --case b\"; y = \"--cases\";", "--case"),
                     1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_docs_cli_md_is_current),
        cmocka_unit_test(test_help_lists_the_commands),
        cmocka_unit_test(test_shared_options_are_spelled_once),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
