/* seat_study_cache.c - seat-study's settled states and tallies (see seat_study_cache.h). */
#include "seat_plan.h" /* HN_HAVE_SEAT_TEST */

#ifdef HN_HAVE_SEAT_TEST
#include "seat_study_cache.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* This worker's slot (NULL if all are taken: it settles every run). */
static hn_seat_study_slot *worker_slot(hn_seat_study_cache *c)
{
    hn_seat_study_slot *mine = NULL;
    pthread_mutex_lock(&c->lock);
    for (int k = 0; k < HN_SWEEP_MAX_THREADS && !mine; k++)
        if (c->slot[k].used && pthread_equal(c->slot[k].owner, pthread_self()))
            mine = &c->slot[k];
    for (int k = 0; k < HN_SWEEP_MAX_THREADS && !mine; k++)
        if (!c->slot[k].used) {
            mine = &c->slot[k];
            mine->used = 1;
            mine->owner = pthread_self();
        }
    c->runs++;
    pthread_mutex_unlock(&c->lock);
    return mine;
}

static int run(hn_seat_study_cache *c, const hn_seatrun_opts *o, hn_seatrun_result *r, char *err,
               size_t len)
{
    hn_seat_study_slot *slot = worker_slot(c);
    if (!slot)
        return hn_seatrun(o, r, err, len);
    if (!slot->st || !hn_seatrun_settled_fits(slot->st, o)) {
        hn_seatrun_settled_free(slot->st);
        slot->st = NULL;
        if (hn_seatrun_settle(o, &slot->st, err, len) != 0) {
            memset(r, 0, sizeof *r);
            return 1;
        }
        pthread_mutex_lock(&c->lock);
        c->settlings++;
        pthread_mutex_unlock(&c->lock);
    }
    return hn_seatrun_from(o, slot->st, r, err, len);
}

int hn_seat_study_test(hn_seat_study_cache *c, long sample, const hn_seatrun_opts *o,
                       hn_seatrun_result *r, char *err, size_t len)
{
    int rc = run(c, o, r, err, len);
    char why[sizeof c->why];
    if (rc == 0 && isfinite(r->peaks.fold_t)) { /* said at the end, as the rest is */
        pthread_mutex_lock(&c->lock);
        if (c->folded++ == 0 || r->peaks.fold_t * 1e3 < c->first_fold_ms)
            c->first_fold_ms = r->peaks.fold_t * 1e3;
        pthread_mutex_unlock(&c->lock);
    }
    if (rc != 0 || hn_seatrun_at_rest(r, why, sizeof why))
        return rc;
    pthread_mutex_lock(&c->lock);
    if (c->not_at_rest++ == 0 || sample < c->first_not_at_rest) {
        c->first_not_at_rest = sample;
        snprintf(c->why, sizeof c->why, "%s", why);
    }
    pthread_mutex_unlock(&c->lock);
    return 0;
}

void hn_seat_study_cache_clear(hn_seat_study_cache *c)
{
    for (int k = 0; k < HN_SWEEP_MAX_THREADS; k++) {
        hn_seatrun_settled_free(c->slot[k].st);
        c->slot[k] = (hn_seat_study_slot){0};
    }
    c->settlings = c->runs = c->not_at_rest = c->folded = 0;
    c->first_fold_ms = NAN;
    c->first_not_at_rest = -1;
    c->failed = (hn_sweep_failures){0};
    c->why[0] = '\0';
}

void hn_seat_study_note_rest(const hn_seat_study_cache *c, const char *cmd, long n)
{
    if (c->not_at_rest > 0)
        fprintf(stderr,
                "headneck %s: note: %ld of %ld runs' bodies were not at rest at t = 0 (their "
                "at_rest column 0; the first, sample %ld: %s): their criteria depend on when "
                "the pulse met them; settle longer (--settle-ms, 3000 ms by default)\n",
                cmd, c->not_at_rest, n, c->first_not_at_rest, c->why);
    if (c->folded > 0)
        fprintf(stderr,
                "headneck %s: note: %ld of %ld runs' T1 pitched %.0f° forward of its seated "
                "pitch (the earliest at %.1f ms): the torso folds over the lap belt, and their "
                "criteria are taken up to it (a shorter " HN_OPT_NAME_DURATION_MS ")\n",
                cmd, c->folded, n, HN_SEATRUN_FOLD_DEG, c->first_fold_ms);
}
#endif
