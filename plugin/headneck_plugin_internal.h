/*
 * headneck_plugin_internal.h - what the FMU (plugin/fmi2/) takes from the
 * C ABI's implementation beyond the ABI itself: not exported by
 * libheadneck_plugin.so (hidden), not part of headneck_plugin.h.
 */
#ifndef HN_PLUGIN_INTERNAL_H
#define HN_PLUGIN_INTERNAL_H

#include "plugin/headneck_plugin.h"

/* T1's state, gravity and the head load at the neck's current time at once,
 * and the outputs for them (hn_neck_set_inputs: the FMU's direct
 * feedthrough); after hnp_neck_start. Nothing changes on an error. */
hnp_status hn_plugin_neck_set_inputs(hnp_neck *neck, const hnp_t1 *t1, const double gravity[2],
                                     const double load[3]);

#endif
