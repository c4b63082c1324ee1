/*
 * sim_reuse.h - one simulation for many runs (sim.c): what a sweep's
 * worker uses so that its runs allocate nothing new.
 */
#ifndef HN_MODEL_SIM_REUSE_H
#define HN_MODEL_SIM_REUSE_H

#include "headneck.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Make sim what hn_sim_create(model, case_number) makes (every option at
 * its default, no results), but keep its result buffers for the next run
 * (zeroed when taken, as hn_sim_create's are): for a worker that runs many
 * samples one after another (studies/sweep.c). The results are those of a
 * fresh simulation, bit for bit (test_sweep). The kept buffers are one
 * run's worth and not counted in HN_MEMORY_MAX_BYTES while kept. */
hn_status hn_sim_reuse(hn_sim *sim, const hn_model *model, int case_number);

#ifdef __cplusplus
}
#endif

#endif
