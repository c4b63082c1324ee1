/*
 * parallel.c - run n independent jobs on a few threads (see base.h).
 */
#include "base/base.h"

#include <pthread.h>

typedef struct pool {
    pthread_mutex_t lock;
    int next, n;
    hn_parallel_fn fn;
    void *user;
} pool;

/* Take the jobs one at a time, in order, until none is left. */
static void *worker(void *arg)
{
    pool *p = arg;
    for (;;) {
        pthread_mutex_lock(&p->lock);
        int k = p->next < p->n ? p->next++ : -1;
        pthread_mutex_unlock(&p->lock);
        if (k < 0)
            return NULL;
        p->fn(k, p->user);
    }
}

int hn_parallel_for(int n, int threads, hn_parallel_fn fn, void *user)
{
    pool p = {.lock = PTHREAD_MUTEX_INITIALIZER, .n = n, .fn = fn, .user = user};
    pthread_t tid[HN_PARALLEL_MAX_THREADS];
    int extra = 0, want = (threads < n ? threads : n) - 1;
    if (want > HN_PARALLEL_MAX_THREADS)
        want = HN_PARALLEL_MAX_THREADS;
    while (extra < want && pthread_create(&tid[extra], NULL, worker, &p) == 0)
        extra++;
    worker(&p); /* this thread takes its share: with no thread started, all */
    for (int k = 0; k < extra; k++)
        pthread_join(tid[k], NULL);
    return extra + 1;
}
