/*
 * chain_check.h - how thoroughly hn_model_load checks the planar chain
 * against Simbody's system (docs/model.md §13.5).
 *
 * Every model a run can see is checked: hn_model_load and hn_model_derive
 * (for new bodies) compare the chain's derivatives, observation and load
 * on T1 with Simbody's at reproducible random states. The quick check
 * (the default) uses HN_CHAIN_CHECK_STATES_QUICK states, with the head
 * load on and the controller idle in one, on in the other: every term of
 * the equations non-zero; the full check HN_CHAIN_CHECK_STATES_FULL
 * (`--check-simbody`) every combination of load and controller.
 * Both to HN_CHAIN_CHECK_TOL relative.
 */
#ifndef HN_MODEL_CHAIN_CHECK_H
#define HN_MODEL_CHAIN_CHECK_H

#include "headneck.h"

#define HN_CHAIN_CHECK_STATES_QUICK 2 /* dynamics.h: HN_DYN_CHECK_QUICK_STATES */
#define HN_CHAIN_CHECK_STATES_FULL 16
#define HN_CHAIN_CHECK_TOL 1e-9

typedef enum hn_chain_check {
    HN_CHAIN_CHECK_NONE = 0, /* only for hn_model_load_checked: timing the parts (bench_load) */
    HN_CHAIN_CHECK_QUICK = 1,
    HN_CHAIN_CHECK_FULL = 2
} hn_chain_check;

/* The check of every later hn_model_load and hn_model_derive in this
 * process (QUICK or FULL; the CLI's --check-simbody sets FULL). A derived
 * model is checked at least as thoroughly as its base was. */
void hn_model_set_chain_check(hn_chain_check level);
hn_chain_check hn_model_chain_check(void);

/* The number of states of a level's check (0 for NONE). */
int hn_chain_check_states(hn_chain_check level);

/* hn_model_load with this level of check. NONE loads a model whose chain
 * is not checked: for a benchmark that times the check apart
 * (hn_model_check_chain), never for a run. */
hn_status hn_model_load_checked(const char *path, hn_chain_check level, hn_model **out);

/* Check m's chain against Simbody's system at level (QUICK or FULL); an
 * error names the model file, the difference and the tolerance. */
hn_status hn_model_check_chain(const hn_model *m, hn_chain_check level);

#endif
