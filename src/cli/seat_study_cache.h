/*
 * seat_study_cache.h - seat-study's settled states, one a worker (the
 * study's runs, seat_study.c): the samples that differ only in backset or
 * head-restraint height settle once a worker and run their pulses from
 * copies of that state, bit for bit the rows they would have settled alone
 * (seat_run.h); and the study's tallies: runs, settlings, failures, runs
 * whose body was not at rest at t = 0.
 */
#ifndef HN_SEAT_STUDY_CACHE_H
#define HN_SEAT_STUDY_CACHE_H

#include "plugin/hosts/mujoco/seat_run.h"
#include "studies/sweep.h"

#include <pthread.h>

typedef struct hn_seat_study_slot {
    pthread_t owner;
    int used;
    hn_seatrun_settled *st;
} hn_seat_study_slot;

typedef struct hn_seat_study_cache {
    pthread_mutex_t lock;
    hn_seat_study_slot slot[HN_SWEEP_MAX_THREADS];
    long settlings, runs;
    hn_sweep_failures failed; /* the runs that failed, the first in sample order */
    long not_at_rest;         /* finished runs whose body was not at rest at t = 0 */
    long first_not_at_rest;   /* the first of them in sample order (-1: none) */
    long folded;              /* finished runs whose T1 folded forward (criteria cut there) */
    double first_fold_ms;     /* the earliest fold's time */
    char why[400];            /* what was not at rest in it (hn_seatrun_at_rest) */
} hn_seat_study_cache;

/* One seat test, from the calling worker's last settled state if it fits
 * (else settled, and kept); a finished run's rest tallied. 0: done; 1:
 * failed (err). */
int hn_seat_study_test(hn_seat_study_cache *c, long sample, const hn_seatrun_opts *o,
                       hn_seatrun_result *r, char *err, size_t len);
/* The tallies zeroed, the settled states kept from an earlier study freed. */
void hn_seat_study_cache_clear(hn_seat_study_cache *c);
/* On stderr after "headneck CMD: note: ", how many of n runs were not at
 * rest, the first with its reason; nothing if none. */
void hn_seat_study_note_rest(const hn_seat_study_cache *c, const char *cmd, long n);

#endif
