/*
 * test_number.c - hn_strtod (base.h) against the C library's strtod, the
 * truth it must equal bit for bit, with the same end pointer: the plain
 * decimals of its fast path (Clinger's: m < 2^53, |e| <= 22), the edges of
 * that path and whatever falls back (long mantissas, large exponents,
 * hexadecimal, inf, nan, trailing text), and every number of the bundled
 * input files.
 */
#include "base/base.h"

#include <dirent.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int same(const char *s)
{
    char *e1 = NULL, *e2 = NULL;
    double a = strtod(s, &e1), b = hn_strtod(s, &e2);
    if (memcmp(&a, &b, sizeof a) != 0 || e1 != e2) {
        print_message("  '%s': strtod %.17g (end +%td), hn_strtod %.17g (end +%td)\n", s, a, e1 - s,
                      b, e2 - s);
        return 0;
    }
    return 1;
}

static void test_edges(void **state)
{
    (void)state;
    const char *cases[] = {"0",
                           "-0",
                           "+0",
                           "0.0",
                           "-0.0",
                           ".5",
                           "5.",
                           "-.5",
                           ".",
                           "-",
                           "+",
                           "",
                           "e5",
                           "1e",
                           "1e+",
                           "1e-",
                           "1e5",
                           "1E5",
                           "1e+22",
                           "1e22",
                           "1e23",
                           "1e-22",
                           "1e-23",
                           "9007199254740992",
                           "9007199254740993",
                           "9007199254740991.5",
                           "0.1",
                           "0.2",
                           "0.3",
                           "123.456",
                           "-2.812674812e-05",
                           "0.0001619754869",
                           "4.9406564584124654e-324",
                           "1.7976931348623157e308",
                           "1e309",
                           "1e-400",
                           "0x1p3",
                           "inf",
                           "-inf",
                           "nan",
                           "infinity",
                           " 1",
                           "1 ",
                           "1x",
                           "1.5.5",
                           "1e5.5",
                           "00001.25",
                           "0.000000000000000000000000001",
                           "12345678901234567890",
                           "1234567890123456789",
                           "0.1234567890123456789",
                           "1e0000005",
                           "1e000005",
                           "3.14159265358979323846",
                           "2.2250738585072014e-308",
                           "100000000000000000000000",
                           "1e-5",
                           "-1e-5",
                           "0e999",
                           "-0e-999"};
    int ok = 1;
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
        ok &= same(cases[i]);
    assert_true(ok);
}

/* Random decimals: 1 to 20 digits, a point anywhere or none, an exponent
 * or none, a sign or none; the fast path and its fallbacks alike. */
static void test_random_decimals(void **state)
{
    (void)state;
    uint64_t seed = 12345;
    long fast = 0, n = 200000;
    int ok = 1;
    for (long k = 0; k < n && ok; k++) {
        char s[64];
        size_t len = 0;
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        uint64_t r = seed >> 11;
        if (r % 3 == 0)
            s[len++] = r % 2 ? '-' : '+';
        int ndig = 1 + (int)((r >> 3) % 20), point = (int)((r >> 8) % (ndig + 2));
        for (int d = 0; d < ndig; d++) {
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            if (d == point)
                s[len++] = '.';
            s[len++] = (char)('0' + (seed >> 33) % 10);
        }
        if ((r >> 13) % 2)
            len += (size_t)snprintf(s + len, sizeof s - len, "e%d", (int)((r >> 14) % 61) - 30);
        s[len] = '\0';
        ok &= same(s);
        fast += ndig <= 15 && (r >> 13) % 2 == 0;
    }
    print_message("  %ld random decimals, %ld of them short plain ones: identical\n", n, fast);
    assert_true(ok);
}

/* Every cell of every bundled input file (models/inputs/\*.csv). */
static void test_bundled_inputs(void **state)
{
    (void)state;
    DIR *dir = opendir("models/inputs");
    assert_non_null(dir);
    struct dirent *de;
    long cells = 0;
    int ok = 1;
    while ((de = readdir(dir))) {
        size_t l = strlen(de->d_name);
        if (l < 5 || strcmp(de->d_name + l - 4, ".csv"))
            continue;
        char path[512], line[4096];
        snprintf(path, sizeof path, "models/inputs/%s", de->d_name);
        FILE *fp = fopen(path, "r");
        assert_non_null(fp);
        while (fgets(line, sizeof line, fp))
            for (char *tok = strtok(line, ",\r\n"); tok; tok = strtok(NULL, ",\r\n"))
                if (line[0] != '#' && ((*tok >= '0' && *tok <= '9') || *tok == '-')) {
                    ok &= same(tok);
                    cells++;
                }
        fclose(fp);
    }
    closedir(dir);
    print_message("  %ld numbers of models/inputs: identical\n", cells);
    assert_true(cells > 10000);
    assert_true(ok);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_edges),
        cmocka_unit_test(test_random_decimals),
        cmocka_unit_test(test_bundled_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
