/*
 * bench_target.h - a benchmark's figure printed beside the target issue 25
 * set for it (docs/speed.md), and whether this run meets it. The figure is
 * the one the benchmark's own table shows above the line. And the
 * benchmarks' shared argument handling: --help, and counts checked.
 */
#ifndef HN_BENCH_TARGET_H
#define HN_BENCH_TARGET_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --help or -h as any argument: usage (the program's usage lines) on
 * stdout, and exit 0. */
static inline void bench_help(int argc, char **argv, const char *usage)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage, stdout);
            exit(0);
        }
}

/* A count argument (repeats, runs, samples): a whole number in [lo, hi];
 * anything else is refused with the usage's program name and exit 2 (a
 * count of 0 used to print "inf ms", a word to run the default count). */
static inline long bench_count(const char *prog, const char *what, const char *text, long lo,
                               long hi)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < lo || v > hi) {
        fprintf(stderr, "%s: %s '%s': expected a whole number from %ld to %ld (--help)\n", prog,
                what, text, lo, hi);
        exit(2);
    }
    return v;
}

/* "target: WHAT <= TARGET UNIT: VALUE UNIT, met" (at_most: <=, else >=). */
static inline void bench_target(const char *what, double value, int at_most, double target,
                                const char *unit)
{
    int met = at_most ? value <= target : value >= target;
    printf("target: %s %s %g %s: %.3g %s here, %s\n", what, at_most ? "<=" : ">=", target, unit,
           value, unit, met ? "met" : "not met");
}

#endif
