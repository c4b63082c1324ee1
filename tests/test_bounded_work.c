/*
 * test_bounded_work.c - every accepted input runs within a stated bound
 * (headneck.h HN_SIM_MAX_ROWS, HN_MEMORY_MAX_BYTES): a run of more output
 * rows than the cap is refused before any work with a message naming both
 * options (a 10 s input at --dt-ms 0.001 reached 2.6 GB and kept growing);
 * the inputs and results a program holds are counted against the bound and
 * given back when freed; and from the outside, the command refuses at once,
 * before it loads anything, and a FIFO given as model, input, load case or
 * corridor file is refused without waiting for a writer. The memory figures
 * themselves are bench/bench_limits' (peak RSS), not a test's.
 */
#include "testutil.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static hn_model *model;
static hn_loadcase *loadcase;
static hn_input *input;

static int progress_calls;
static int count_progress(double t, double duration, void *user)
{
    (void)t, (void)duration, (void)user;
    progress_calls++;
    return 0;
}

static void expect_refused(hn_status st, hn_status want, const char *const *needles, int n)
{
    if (st != want)
        fail_msg("status %d, expected %d: %s", st, want, hn_last_error());
    for (int k = 0; k < n; k++)
        if (!strstr(hn_last_error(), needles[k]))
            fail_msg("message '%s' lacks '%s'", hn_last_error(), needles[k]);
}

/* 10 s at 1 µs: 10,000,001 rows, ten times the cap. Refused by the check
 * and by hn_sim_run before the run does anything (no progress call, no
 * settling); the message names both options and what would do. */
static void test_row_cap(void **state)
{
    (void)state;
    const char *want[] = {"10000 ms (--duration-ms)", "every 0.001 ms (--dt-ms)",
                          "10000001 output rows", "more than the 1000001",
                          "give --dt-ms 0.01 or more, or --duration-ms 1000 or less"};
    expect_refused(hn_sim_check_output(10.0, 1e-6), HN_ERR_ARG, want, 5);
    hn_sim *sim = NULL;
    assert_int_equal(hn_sim_create(model, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, loadcase), HN_OK);
    assert_int_equal(hn_sim_set_input(sim, input), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 10.0), HN_OK);
    assert_int_equal(hn_sim_set_output_interval(sim, 1e-6), HN_OK);
    assert_int_equal(hn_sim_set_progress(sim, count_progress, NULL), HN_OK);
    progress_calls = 0;
    size_t held = hn_memory_held();
    expect_refused(hn_sim_run(sim), HN_ERR_ARG, want, 5);
    assert_int_equal(progress_calls, 0);
    assert_int_equal(hn_sim_row_count(sim), 0);
    assert_int_equal(hn_memory_held(), held);
    hn_sim_free(sim);
    /* the cap itself, and the other ways of reaching it, are accepted */
    assert_int_equal(hn_sim_check_output(10.0, 1e-5), HN_OK);
    assert_int_equal(hn_sim_check_output(1.0, 1e-6), HN_OK);
    assert_int_equal(hn_sim_check_output(1.000001, 1e-6), HN_ERR_ARG);
    /* and what a run at the cap keeps: every column of every row, 8 bytes each */
    size_t cols = 29 + 3 * (size_t)hn_model_joint_count(model) + 1; /* channels.h, energy */
    assert_int_equal(hn_sim_result_bytes(model, 10.0, 1e-5), HN_SIM_MAX_ROWS * cols * 8);
    assert_int_equal(hn_sim_result_bytes(model, 10.0, 1e-6), 0);
}

/* A run's last row is its end: a duration that is not a whole number of
 * output intervals (0.5 ms at 1 ms rows once ran to 1 ms) is refused by the
 * check and by hn_sim_run before anything runs; a multiple, whatever its
 * rounding in binary (0.3 s / 0.1 ms = 2999.9999999999995), runs to it. */
static void test_duration_in_whole_intervals(void **state)
{
    (void)state;
    const char *want[] = {"0.5 ms (--duration-ms)",
                          "not a whole number of output intervals of 1 ms (--dt-ms)"};
    expect_refused(hn_sim_check_output(0.0005, 0.001), HN_ERR_ARG, want, 2);
    assert_int_equal(hn_sim_check_output(0.2505, 0.001), HN_ERR_ARG);
    assert_int_equal(hn_sim_check_output(0.25, 0.001), HN_OK);
    assert_int_equal(hn_sim_check_output(0.3, 1e-4), HN_OK);
    assert_int_equal(hn_sim_check_output(0.1003, 1e-4), HN_OK);
    hn_sim *sim = NULL;
    assert_int_equal(hn_sim_create(model, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, loadcase), HN_OK);
    assert_int_equal(hn_sim_set_input(sim, input), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 0.0505), HN_OK);
    assert_int_equal(hn_sim_set_progress(sim, count_progress, NULL), HN_OK);
    progress_calls = 0;
    const char *want2[] = {"50.5 ms (--duration-ms)", "of 1 ms (--dt-ms)"};
    expect_refused(hn_sim_run(sim), HN_ERR_ARG, want2, 2);
    assert_int_equal(progress_calls, 0);
    assert_int_equal(hn_sim_row_count(sim), 0);
    assert_int_equal(hn_sim_set_duration(sim, 0.0503), HN_OK);
    assert_int_equal(hn_sim_set_output_interval(sim, 1e-4), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    size_t rows = hn_sim_row_count(sim);
    assert_int_equal(rows, 504);
    assert_true(fabs(hn_sim_channel(sim, "time_ms")[rows - 1] - 50.3) < 1e-9);
    hn_sim_free(sim);
}

/* An input's samples and a run's results are counted while they exist and
 * given back when freed; a run that would pass the bound is refused with
 * what is held, and one that fits runs. */
static void test_memory_is_counted(void **state)
{
    (void)state;
    size_t held0 = hn_memory_held();
    hn_input *in = NULL;
    assert_int_equal(hn_input_load(hn_loadcase_input_path(loadcase), &in), HN_OK);
    size_t per_input = hn_input_sample_count(in) * 13 * sizeof(double); /* t and a, v, p of 4 */
    assert_int_equal(hn_memory_held(), held0 + per_input);
    hn_sim *sim = NULL;
    assert_int_equal(hn_sim_create(model, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, loadcase), HN_OK);
    assert_int_equal(hn_sim_set_input(sim, in), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 0.05), HN_OK);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    size_t per_run = hn_sim_result_bytes(model, 0.05, 0.001);
    assert_int_equal(per_run, 51 * (29 + 3 * 8 + 1) * sizeof(double));
    assert_int_equal(hn_memory_held(), held0 + per_input + per_run);
    /* run again: the old results are given back before the new are taken */
    assert_int_equal(hn_sim_run(sim), HN_OK);
    assert_int_equal(hn_memory_held(), held0 + per_input + per_run);
    hn_sim_free(sim);
    assert_int_equal(hn_memory_held(), held0 + per_input);
    /* fill the bound to one byte short of what the run needs: refused, nothing kept */
    size_t filler = HN_MEMORY_MAX_BYTES - hn_memory_held() - (per_run - 1);
    assert_true(hn_memory_take(filler, NULL));
    assert_int_equal(hn_sim_create(model, 3, &sim), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(sim, loadcase), HN_OK);
    assert_int_equal(hn_sim_set_input(sim, in), HN_OK);
    assert_int_equal(hn_sim_set_duration(sim, 0.05), HN_OK);
    const char *want[] = {"case 3: its results", "HN_MEMORY_MAX_BYTES", "--duration-ms"};
    expect_refused(hn_sim_run(sim), HN_ERR_NOMEM, want, 3);
    assert_int_equal(hn_sim_row_count(sim), 0);
    /* an input that does not fit either */
    hn_input *more = NULL;
    const char *want_in[] = {"jari_synthetic_t1.csv: its", "samples take", "HN_MEMORY_MAX_BYTES"};
    expect_refused(hn_input_load(hn_loadcase_input_path(loadcase), &more), HN_ERR_NOMEM, want_in,
                   3);
    assert_null(more);
    /* one byte more room and it runs */
    hn_memory_give(1);
    assert_int_equal(hn_sim_run(sim), HN_OK);
    assert_int_equal(hn_memory_held(), HN_MEMORY_MAX_BYTES);
    hn_memory_give(filler - 1);
    hn_sim_free(sim);
    hn_input_free(in);
    assert_int_equal(hn_memory_held(), held0);
}

/* The command refuses the run at once as bad usage (exit 2), before
 * it loads the model (a model that does not exist is not even looked at),
 * with the message; joint-bounds (every command that runs cases at any
 * --dt-ms) shares it (sweep refuses every --dt-ms but 1, before loading too). */
static void test_command_refuses_before_loading(void **state)
{
    (void)state;
    char out[8192];
    const char *cmds[] = {"simulate no/such/model.yaml --case 3",
                          "joint-bounds no/such/model.yaml --case 3"};
    for (int k = 0; k < 2; k++) {
        int rc =
            hn_test_run(out, sizeof out, "%s %s --duration-ms 10000 --dt-ms 0.001 --out %s/never",
                        HN_CLI, cmds[k], hn_test_dir);
        print_message("  %s: %d: %s", cmds[k], rc, out);
        assert_int_equal(rc, 2);
        assert_non_null(strstr(out, "(--duration-ms) with outputs every 0.001 ms (--dt-ms)"));
        assert_null(strstr(out, "no/such/model.yaml"));
    }
}

/* A FIFO given to the command as the model, --input, --loadcase or
 * --corridors is refused at once (alarm: a command that waits for a writer
 * fails the test instead of hanging it; timeout ends such a command). */
static void test_command_refuses_a_fifo(void **state)
{
    (void)state;
    char fifo[512], out[8192];
    snprintf(fifo, sizeof fifo, "%s/pipe", hn_test_dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    const char *cmds[] = {"simulate %s --case 3 --out %s/o.csv",
                          "simulate models/female35.yaml --case 3 --input %s --out %s/o.csv",
                          "simulate models/female35.yaml --case 3 --loadcase %s --out %s/o.csv",
                          "validate models/female35.yaml --case 3 --corridors %s --out %s/v",
                          "sweep models/female35.yaml --case 3 --samples %s --out %s/s.csv"};
    alarm(60);
    for (int k = 0; k < 5; k++) {
        char cmd[1024];
        snprintf(cmd, sizeof cmd, cmds[k], fifo, hn_test_dir);
        int rc = hn_test_run(out, sizeof out, "timeout 20 %s %s --quiet", HN_CLI, cmd);
        print_message("  %s: %d: %s", cmd, rc, out);
        assert_int_equal(rc, 1);
        assert_non_null(strstr(out, "not a regular file: a FIFO"));
    }
    alarm(0);
    unlink(fifo);
}

static int setup(void **state)
{
    if (hn_test_dir_setup(state) != 0)
        return -1;
    return hn_test_load_default_case("models/female35.yaml", &model, &loadcase, &input);
}

static int teardown(void **state)
{
    hn_test_free_case(model, loadcase, input);
    return hn_test_dir_teardown(state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_row_cap),
        cmocka_unit_test(test_duration_in_whole_intervals),
        cmocka_unit_test(test_memory_is_counted),
        cmocka_unit_test(test_command_refuses_before_loading),
        cmocka_unit_test(test_command_refuses_a_fifo),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
