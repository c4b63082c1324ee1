/*
 * test_bench_args.c - the benchmarks' own arguments (bench/bench_target.h):
 * each answers --help with its usage, and refuses a count that is not a
 * whole number in range before doing any work (a count of 0 printed "inf
 * ms", a word ran the default). Only their arguments are tested here:
 * their figures are measured, never checked (docs/speed.md).
 */
#include "testutil.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

typedef struct bad_count {
    const char *program, *args, *expect;
} bad_count;

static void test_help_and_bad_counts(void **state)
{
    (void)state;
    static const char *const programs[] = {"bench_speed", "bench_load",     "bench_plugin",
                                           "bench_seat",  "bench_simulate", "bench_study",
                                           "bench_sweep", "bench_limits",   "bench_loads"};
    char out[4096], path[600];
    for (size_t i = 0; i < sizeof programs / sizeof *programs; i++) {
        snprintf(path, sizeof path, "%s/%s", HN_BENCH_DIR, programs[i]);
        if (access(path, X_OK) != 0) { /* bench_seat needs MuJoCo */
            print_message("  %s not built: skipped\n", programs[i]);
            continue;
        }
        assert_int_equal(hn_test_run(out, sizeof out, "%s --help", path), 0);
        char want[64];
        snprintf(want, sizeof want, "usage: %s", programs[i]);
        if (!strstr(out, want))
            fail_msg("%s --help: '%s'", programs[i], out);
    }
    const bad_count bad[] = {
        {"bench_study", "0", "bench_study: REPEATS '0': expected a whole number from 1 to 1000"},
        {"bench_speed", "models/female35.yaml x", "bench_speed: CASE 'x': expected a whole number"},
        {"bench_speed", "models/female35.yaml 3 0 --case", "bench_speed: REPEATS '0'"},
        {"bench_speed", "models/female35.yaml --production 2.5", "bench_speed: REPEATS '2.5'"},
        {"bench_load", "models/female35.yaml 0", "bench_load: SAMPLES '0'"},
        {"bench_plugin", "models/female35.yaml 3 -1", "bench_plugin: REPEATS '-1'"},
        {"bench_simulate", "models/female35.yaml many", "bench_simulate: REPEATS 'many'"},
        {"bench_sweep", "models/female35.yaml 0", "bench_sweep: RUNS '0'"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        snprintf(path, sizeof path, "%s/%s", HN_BENCH_DIR, bad[i].program);
        int rc = hn_test_run(out, sizeof out, "%s %s", path, bad[i].args);
        if (rc != 2 || !strstr(out, bad[i].expect))
            fail_msg("%s %s: exit %d, '%s' (expected 2 and '%s')", bad[i].program, bad[i].args, rc,
                     out, bad[i].expect);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_help_and_bad_counts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
