/*
 * test_fuzz_corpus.c - every file of the committed fuzz corpus
 * (tests/fuzz/corpus/<reader>/) through its reader's harness, with the
 * suite's own compiler: an input that once crashed a reader stays in the
 * corpus and keeps being read. The corpus holds the project's own model,
 * load-case, input, corridor and curve files and the inputs fuzzing found.
 */
#include "testutil.h"
#include "fuzz/fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    const char *dir;
    int (*fn)(const uint8_t *, size_t);
} HARNESSES[] = {
    {"model", hn_fuzz_model},         {"loadcase", hn_fuzz_loadcase}, {"input", hn_fuzz_input},
    {"corridor", hn_fuzz_corridor},   {"table", hn_fuzz_table},       {"lsdyna", hn_fuzz_lsdyna},
    {"digitised", hn_fuzz_digitised}, {"isomme", hn_fuzz_isomme},     {"seat", hn_fuzz_seat},
    {"pulse", hn_fuzz_pulse},
};

static size_t slurp(const char *path, uint8_t **out)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    *out = malloc((size_t)n + 1);
    assert_non_null(*out);
    assert_int_equal(fread(*out, 1, (size_t)n, fp), (size_t)n);
    fclose(fp);
    return (size_t)n;
}

static void test_corpus_replays(void **state)
{
    (void)state;
    int total = 0;
    for (size_t h = 0; h < sizeof HARNESSES / sizeof HARNESSES[0]; h++) {
        char dir[1024];
        snprintf(dir, sizeof dir, "%s/tests/fuzz/corpus/%s", HN_SOURCE_DIR, HARNESSES[h].dir);
        DIR *d = opendir(dir);
        if (!d)
            fail_msg("no corpus for %s: %s", HARNESSES[h].dir, dir);
        int n = 0;
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.')
                continue;
            char path[2048];
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            uint8_t *data;
            size_t size = slurp(path, &data);
            assert_int_equal(HARNESSES[h].fn(data, size), 0);
            free(data);
            n++;
        }
        closedir(d);
        print_message("  %-10s %d inputs\n", HARNESSES[h].dir, n);
        assert_true(n >= 2); /* a corpus of at least a valid file and a broken one */
        total += n;
    }
    assert_true(total > 20);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_corpus_replays)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
