/*
 * test_citations.c - the repository carries its own documentation: no file
 * cites the team's specification by its old name (the word SPEC followed
 * by a section sign, or that word with the extension .md) or a folder
 * beside the repository (two dots, a slash and "shared"); the model's
 * specification is docs/model.md, and every citation of one of its
 * sections (a section sign and a number after "model.md") names a section
 * that exists there (a citation written with "n" for the number, as in
 * the documentation's own explanations, is not one).
 *
 * The tree is walked from the source root, leaving out .git, build
 * folders (build*), the main job's out/ and other hidden folders.
 */
#include "testutil.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The strings no file may hold, put together at run time so that this
 * file does not hold them itself. */
static char forbidden[3][32];

static void make_forbidden(void)
{
    snprintf(forbidden[0], sizeof forbidden[0], "%s %s", "SPEC",
             "\xc2\xa7"); /* the word, a blank, a section sign */
    snprintf(forbidden[1], sizeof forbidden[1], "%s.%s", "SPEC", "md");
    snprintf(forbidden[2], sizeof forbidden[2], "%s/%s", "..", "shared");
}

static int violations, files_seen, citations_seen;
static char sections[256][16]; /* "§1", "§4.2", ... of docs/model.md's headings */
static int nsection;

/* docs/model.md's numbered headings ("## §4 Joints ...", "### §4.2 The spring"). */
static void read_sections(void)
{
    char *doc = hn_test_slurp(HN_SOURCE_DIR "/docs/model.md");
    assert_non_null(doc);
    nsection = 0;
    for (char *line = doc; line && *line;
         line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL) {
        if (line[0] != '#')
            continue;
        char *p = line;
        while (*p == '#')
            p++;
        while (*p == ' ')
            p++;
        if (strncmp(p, "\xc2\xa7", 2))
            continue;
        p += 2;
        int n = 0;
        char num[16];
        while (n < 15 && ((p[n] >= '0' && p[n] <= '9') ||
                          (p[n] == '.' && p[n + 1] >= '0' && p[n + 1] <= '9')))
            num[n] = p[n], n++;
        num[n] = '\0';
        if (n && nsection < 256)
            snprintf(sections[nsection++], sizeof sections[0], "%s", num);
    }
    free(doc);
}

static int section_exists(const char *num)
{
    for (int k = 0; k < nsection; k++)
        if (!strcmp(sections[k], num))
            return 1;
    return 0;
}

/* Check one file's text; path for messages. */
static void check_text(const char *path, const char *text)
{
    for (int k = 0; k < 3; k++)
        if (strstr(text, forbidden[k])) {
            print_message("  %s: cites '%s' (outside the repository)\n", path, forbidden[k]);
            violations++;
        }
    /* every citation of a section of docs/model.md names one that exists */
    for (const char *p = text; (p = strstr(p, "model.md \xc2\xa7")) != NULL;) {
        p += strlen("model.md \xc2\xa7");
        char num[16];
        int n = 0;
        while (n < 15 && ((p[n] >= '0' && p[n] <= '9') ||
                          (p[n] == '.' && p[n + 1] >= '0' && p[n + 1] <= '9')))
            num[n] = p[n], n++;
        num[n] = '\0';
        if (!n && p[0] == 'n')
            continue; /* "§n": how the docs explain the citations */
        citations_seen++;
        if (!n || !section_exists(num)) {
            print_message("  %s: cites docs/model.md \xc2\xa7%s, which has no such section\n", path,
                          num);
            violations++;
        }
    }
}

static void walk(const char *dir, int depth)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        const char *n = e->d_name;
        if (n[0] == '.' || (depth == 0 && (!strncmp(n, "build", 5) || !strcmp(n, "out"))))
            continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, n);
        struct stat st;
        if (lstat(path, &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode)) {
            walk(path, depth + 1);
        } else if (S_ISREG(st.st_mode) && st.st_size < (8 << 20)) {
            char *text = hn_test_slurp(path);
            if (text) {
                files_seen++;
                check_text(path + strlen(HN_SOURCE_DIR) + 1, text);
                free(text);
            }
        }
    }
    closedir(d);
}

static void test_no_outside_citations(void **state)
{
    (void)state;
    make_forbidden();
    read_sections();
    assert_true(nsection >= 19); /* §1 ... §19 at least */
    violations = files_seen = citations_seen = 0;
    walk(HN_SOURCE_DIR, 0);
    print_message("  %d files, %d citations of docs/model.md sections; %d violations\n", files_seen,
                  citations_seen, violations);
    assert_true(files_seen > 200);
    assert_true(citations_seen > 200);
    assert_int_equal(violations, 0);
}

/* Every data file under models/ that says it is under the Apache License
 * (a copy or a derived work of a published dataset) has the licence beside
 * it: LICENSE in its folder, or STEM.LICENSE for a file STEM.ext among
 * others (models/inputs/stemper2004_t1.csv had none, only a pointer). */
static int unlicensed;

static void license_walk(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        const char *n = e->d_name;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, n);
        struct stat st;
        if (n[0] == '.' || lstat(path, &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode)) {
            license_walk(path);
            continue;
        }
        if (!S_ISREG(st.st_mode) || strstr(n, "LICENSE") || strstr(n, "NOTICE") ||
            strstr(n, "README"))
            continue;
        char *text = hn_test_slurp(path);
        int apache = text && strstr(text, "Apache License") != NULL;
        free(text);
        if (!apache)
            continue;
        char lic[4200], own[4200];
        snprintf(lic, sizeof lic, "%s/LICENSE", dir);
        snprintf(own, sizeof own, "%s/%.*s.LICENSE", dir, (int)strcspn(n, "."), n);
        if (!hn_test_exists(lic) && !hn_test_exists(own)) {
            print_message("  %s: under the Apache License, no LICENSE beside it\n", path);
            unlicensed++;
        }
    }
    closedir(d);
}

static void test_licensed_data_has_its_license_beside_it(void **state)
{
    (void)state;
    char models[4096];
    snprintf(models, sizeof models, "%s/models", HN_SOURCE_DIR);
    unlicensed = 0;
    license_walk(models);
    assert_int_equal(unlicensed, 0);
}

/* The check can fail: each kind of bad citation is caught. */
static void test_check_catches_bad_citations(void **state)
{
    (void)state;
    make_forbidden();
    read_sections();
    violations = 0;
    char text[128];
    snprintf(text, sizeof text, "see %s4 and %s", forbidden[0], forbidden[2]);
    check_text("x.c", text);
    assert_int_equal(violations, 2);
    check_text("x.c", "docs/model.md \xc2\xa7"
                      "4.2 and docs/model.md \xc2\xa7"
                      "1");
    assert_int_equal(violations, 2); /* both exist */
    check_text("x.c", "docs/model.md \xc2\xa7"
                      "99 and docs/model.md \xc2\xa7"
                      "n");
    assert_int_equal(violations, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_outside_citations),
        cmocka_unit_test(test_check_catches_bad_citations),
        cmocka_unit_test(test_licensed_data_has_its_license_beside_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
