/*
 * pages.c - mapping fresh memory in one call rather than a page fault a
 * page (see base.h): on the machines we measure, a fresh process pays
 * ~8 us for each page of memory it first touches, and one
 * MADV_POPULATE_WRITE call maps many pages for ~1.7 us each
 * (docs/speed.md, loading).
 */
#include "base/base.h"

#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

static int warm_on = 1; /* hn_pages_warm_set */

void hn_prefault(void *p, size_t bytes)
{
#ifdef MADV_POPULATE_WRITE
    uintptr_t page = (uintptr_t)sysconf(_SC_PAGESIZE);
    if (!p || page <= 1)
        return;
    uintptr_t a = ((uintptr_t)p + page - 1) & ~(page - 1), e = ((uintptr_t)p + bytes) & ~(page - 1);
    if (e > a)
        (void)madvise((void *)a, e - a, MADV_POPULATE_WRITE);
#else
    (void)p;
    (void)bytes;
#endif
}

void hn_pages_warm_set(int on) { warm_on = on != 0; }

int hn_pages_warm_on(void) { return warm_on; }

void hn_heap_warm(size_t bytes)
{
    if (!warm_on || bytes == 0 || bytes > HN_HEAP_WARM_MAX_BYTES)
        return;
    void *p = malloc(bytes);
    hn_prefault(p, bytes);
    free(p);
}
