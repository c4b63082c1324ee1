/*
 * bench_target.h - a benchmark's figure printed beside the target issue 25
 * set for it (docs/speed.md), and whether this run meets it. The figure is
 * the one the benchmark's own table shows above the line.
 */
#ifndef HN_BENCH_TARGET_H
#define HN_BENCH_TARGET_H

#include <stdio.h>

/* "target: WHAT <= TARGET UNIT: VALUE UNIT, met" (at_most: <=, else >=). */
static inline void bench_target(const char *what, double value, int at_most, double target,
                                const char *unit)
{
    int met = at_most ? value <= target : value >= target;
    printf("target: %s %s %g %s: %.3g %s here, %s\n", what, at_most ? "<=" : ">=", target, unit,
           value, unit, met ? "met" : "not met");
}

#endif
