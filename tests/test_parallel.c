/*
 * test_parallel.c - hn_parallel_for (src/base/parallel.c): every job once,
 * on at most the threads asked for, this thread among them.
 */
#include "testutil.h"
#include "base/base.h"

#include <pthread.h>
#include <string.h>
#include <time.h>

enum { NJOB = 7 };

typedef struct jobs {
    int hits[NJOB];
    pthread_t who[NJOB];
} jobs;

static void job(int k, void *user)
{
    jobs *j = user;
    j->hits[k]++;
    j->who[k] = pthread_self();
    struct timespec pause = {0, 5000000}; /* 5 ms: no one thread takes all */
    nanosleep(&pause, NULL);
}

static int distinct_threads(const jobs *j)
{
    int n = 0;
    for (int k = 0; k < NJOB; k++) {
        int seen = 0;
        for (int i = 0; i < k; i++)
            seen |= pthread_equal(j->who[i], j->who[k]);
        n += !seen;
    }
    return n;
}

static void test_every_job_once(void **state)
{
    (void)state;
    const int threads[] = {1, 3, 20};
    const int expect[] = {1, 3, NJOB};
    for (int t = 0; t < 3; t++) {
        jobs j;
        memset(&j, 0, sizeof j);
        assert_int_equal(hn_parallel_for(NJOB, threads[t], job, &j), expect[t]);
        for (int k = 0; k < NJOB; k++)
            assert_int_equal(j.hits[k], 1);
        /* the threads started took jobs (how many each depends on the machine) */
        assert_true(distinct_threads(&j) <= expect[t]);
        assert_true(distinct_threads(&j) >= (expect[t] > 1 ? 2 : 1));
        if (threads[t] == 1) /* all on this thread */
            for (int k = 0; k < NJOB; k++)
                assert_true(pthread_equal(j.who[k], pthread_self()));
    }
}

static void test_no_jobs(void **state)
{
    (void)state;
    jobs j;
    memset(&j, 0, sizeof j);
    assert_int_equal(hn_parallel_for(0, 4, job, &j), 1);
    for (int k = 0; k < NJOB; k++)
        assert_int_equal(j.hits[k], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_job_once),
        cmocka_unit_test(test_no_jobs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
