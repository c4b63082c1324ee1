/*
 * corridor.h - response corridors: load, check, resample (internal; docs/model.md §9).
 *
 * A corridor set holds, per output channel (our names, e.g. head_x_mm), a
 * bottom and top limit lo(t) <= hi(t). Three file forms are read:
 *  (a) CSV with time_ms and <channel>_lo, <channel>_hi columns;
 *  (b) CSV with time_ms and <channel>_mean, <channel>_sd (lo/hi = mean ∓ sd);
 *  (c) closed outline polygons, the Stemper/SAFER HBM form: ';' separated,
 *      optional '#' comment lines, then four header rows (source; channel;
 *      kind; X/Y), then ragged X;Y pairs,
 *      each polygon going out along one bound and back along the other.
 *      lo(t)/hi(t) are the lowest and highest crossings of the vertical at t.
 * Column names carry units (head_x_mm); a known quantity with other units
 * (head_x_cm) is an error.
 */
#ifndef HN_CORRIDOR_H
#define HN_CORRIDOR_H

#include "base/base.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_CORRIDOR_MAX 32
/* A corridor that starts at most this late (ms) still counts as covering
 * t = 0; the earliest limits are held back to 0 (digitised outlines seldom
 * start exactly at the origin; Stemper's start at 0.0-0.7 ms). */
#define HN_CORRIDOR_LEAD_IN_MS 1.0
/* Polygon closure: the first and last points must be within these
 * fractions of the polygon's time span and value span; the closing edge is
 * then added explicitly. */
#define HN_POLYGON_CLOSE_X 0.05
#define HN_POLYGON_CLOSE_Y 0.25

typedef enum hn_corridor_form {
    HN_CORRIDOR_SERIES = 0, /* lo/hi (or mean/sd, converted) at given times */
    HN_CORRIDOR_POLYGON = 1 /* closed outline */
} hn_corridor_form;

typedef struct hn_corridor {
    char channel[HN_NAME_LEN]; /* our output channel, e.g. "head_rel_t1_deg" */
    char label[128];           /* where it came from, e.g. "Stemper HT1 angle" */
    hn_corridor_form form;
    int n;               /* points (series samples or polygon vertices) */
    double *t_ms;        /* series times / vertex times */
    double *lo, *hi;     /* series limits; for a polygon lo = vertex value, hi unused */
    double t0_ms, t1_ms; /* covered time range */
    /* A reference curve the source gives beside its corridor (outline files:
     * kind "avg", e.g. Humm et al.'s mean curves): ISO/TS 18571's reference
     * where present, in place of the corridor mean (lo + hi)/2. */
    int nref;               /* points; 0: none */
    double *ref_t_ms, *ref; /* strictly increasing times, values (ours) */
    char ref_label[128];    /* e.g. "Humm C23 avg" */
} hn_corridor;

typedef struct hn_corridor_set {
    char path[PATH_MAX];
    char source[HN_NAME_LEN]; /* polygon files: the source column read ("Stemper"); else "" */
    int synthetic;            /* the file's comments say "synthetic" (any case) */
    /* a SYNTHETIC set's virtual population's model, from its comments'
     * "Model: NAME" (synth-corridors writes it), else "" */
    char population[HN_NAME_LEN];
    int n;
    hn_corridor c[HN_CORRIDOR_MAX];
} hn_corridor_set;

/* Which form a corridor file is: 1 a table (forms a, b), 0 outlines (form c:
 * '#' comment lines may precede its four header rows), or an hn_status < 0
 * (cannot be read, with a message). */
int hn_corridor_file_is_table(const char *path);
/* The channel of ours an outline column (its row-2 channel, its row-3 kind)
 * is read as, into ours: 1, or 0 if the file's labels name none (e.g.
 * ("HT1", "Retraction") -> head_x_rel_t1_mm, ("C23", "avg") -> c2c3_deg). */
int hn_corridor_outline_channel(const char *channel, const char *kind, char *ours, size_t len);

/* Load any of the three forms. source selects the polygon file's source
 * row (NULL: the first in the file, "Stemper" for the Stemper file; "Humm"
 * for its second set); ignored for CSV forms. Errors name the file (and
 * line/column or channel). */
hn_status hn_corridor_set_load(const char *path, const char *source, hn_corridor_set *set);
void hn_corridor_set_free(hn_corridor_set *set);
/* The corridor of a channel, or NULL. */
const hn_corridor *hn_corridor_find(const hn_corridor_set *set, const char *channel);
/* The latest time every corridor in the set covers (min of t1_ms), ms. */
double hn_corridor_set_common_end_ms(const hn_corridor_set *set);
/* The label of a best case against synthetic corridors of the model's own
 * virtual population (docs/model.md §12.1). */
#define HN_BEST_SYNTHETIC "a pipeline check against the model's own virtual population"
/* What a SYNTHETIC set's best case is for the model named model: against
 * the model's own virtual population, a pipeline check; against another
 * model's (set->population), neither a pipeline check nor a validation;
 * against an unnamed one, no validation. Into out; returns out. */
const char *hn_corridor_synthetic_best(const hn_corridor_set *set, const char *model, char *out,
                                       size_t len);

/* The reference curve of c (linear between its points) at t_i = i·dt_ms,
 * i = 0 .. n-1, held at its first and last values outside them. Returns 0
 * if c has none (out untouched), 1 if written, and an hn_status < 0 (error
 * naming the file, the channel and the covered range) if the curve does not
 * cover [0, T] within HN_CORRIDOR_LEAD_IN_MS at either end. */
int hn_corridor_reference(const hn_corridor_set *set, const hn_corridor *c, double dt_ms, size_t n,
                          double *out);

/* Limits at t_i = i·dt_ms, i = 0 .. n-1 (n = T/dt + 1), T = (n-1)·dt_ms.
 * Error (naming the file, the channel and its covered range) if the
 * corridor does not cover [0, T]. */
hn_status hn_corridor_resample(const hn_corridor_set *set, const hn_corridor *c, double dt_ms,
                               size_t n, double *lo, double *hi);

#ifdef __cplusplus
}
#endif

#endif /* HN_CORRIDOR_H */
