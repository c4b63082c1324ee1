/*
 * restraint.h - the head restraint of a seat file: its `head_restraint:`
 * block (the seat files of models/seats; docs/formats.md "Seat files: the
 * head_restraint block") read into numbers, and made into the contact's
 * parameters (model/contact.h) with a model's head (docs/model.md §18).
 * The seat file's other blocks belong to the seat's reader; this one reads
 * only head_restraint.
 */
#ifndef HN_RESTRAINT_H
#define HN_RESTRAINT_H

/* A number's source, bytes with the end: a longer one is refused, never cut. */
#define HN_RESTRAINT_SOURCE_LEN 1024

#include "headneck.h"
#include "model/contact.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the restraint frame moves with in a prescribed-T1 run (simulate,
 * validate): T1 (as a seatback that turns with the torso), or the sled
 * (translation only, a rigid seat). A host of the plugin passes its own. */
typedef enum hn_hr_motion { HN_HR_WITH_T1 = 0, HN_HR_WITH_SLED = 1 } hn_hr_motion;

/* One number of the block with its provenance, as the file gives it (or
 * the default's, "default" in source). */
typedef struct hn_hr_field {
    const char *key; /* the block's key */
    double value;    /* in the file's unit (the key says it) */
    char tag;        /* P, D or E */
    int given;       /* 1: the file gives it; 0: the default */
    char source[HN_RESTRAINT_SOURCE_LEN];
} hn_hr_field;

enum {
    HN_HR_BACKSET,
    HN_HR_HEIGHT,
    HN_HR_PAD_HEIGHT,
    HN_HR_FOAM_K,
    HN_HR_FOAM_N,
    HN_HR_FOAM_C,
    HN_HR_FOAM_H,
    HN_HR_FOAM_VH,
    HN_HR_FRICTION,
    HN_HR_FRICTION_V,
    HN_HR_THRESHOLD,
    HN_HR_NFIELD
};

typedef struct hn_head_restraint {
    char path[4096]; /* the seat file ("" for the defaults) */
    hn_hr_motion moves_with;
    hn_hr_field field[HN_HR_NFIELD]; /* by the enum above */
} hn_head_restraint;

/* The block's defaults (every field as docs/formats.md lists it). */
void hn_head_restraint_defaults(hn_head_restraint *hr);
/* The head_restraint block of the seat file at path: every key known,
 * every number plain, within its bounds and tagged (# P, # D or # E with a
 * source); a missing key takes its default. Errors name file:line, the
 * field and what was expected. */
hn_status hn_head_restraint_load(const char *path, hn_head_restraint *hr);
/* SI values. */
double hn_head_restraint_backset_m(const hn_head_restraint *hr);
/* Whose a field's number is: "the seat file's" (the file gives it) or "the
 * head_restraint block's default". */
const char *hn_head_restraint_whose(const hn_head_restraint *hr, int field);
/* The block's source: its seat file, or "the head_restraint block's defaults". */
const char *hn_head_restraint_source(const hn_head_restraint *hr);
/* One placement number as a run uses it, "60 mm (--backset-mm)": the
 * option's (option_mm finite, named option), else the field's with whose
 * it is; hr NULL (the block could not be read again): "the seat file's". */
void hn_head_restraint_placement_text(double option_mm, const char *option,
                                      const hn_head_restraint *hr, int field, char *text,
                                      size_t len);
double hn_head_restraint_height_m(const hn_head_restraint *hr);

/* The contact's parameters for this restraint and a model's head (its
 * back_contour: HN_ERR_INVALID if the model file has none), the pad not
 * yet placed (hn_hr_place). */
hn_status hn_head_restraint_params(const hn_head_restraint *hr, const hn_model *model,
                                   hn_hr_params *out);

/* Backset and height as given (mm; NaN: the file's) checked against the
 * block's bounds; HN_ERR_ARG naming what was given. */
hn_status hn_head_restraint_check_placement(double backset_mm, double height_mm);
#define HN_HR_MAX_BACKSET_MM 300.0 /* -50 .. 300 mm: from pressed in to far behind */
#define HN_HR_MIN_BACKSET_MM (-50.0)
#define HN_HR_MAX_HEIGHT_MM 200.0 /* -200 .. 200 mm about the head's top */

/* A prescribed-T1 run with this head restraint (copied; NULL: none, the
 * default), placed by backset_m and height_m (NaN: the block's) on the
 * head at t = 0; the restraint frame moves as hr->moves_with says. The
 * model needs its head_contour. The run then writes the hr_* channels,
 * T-HRC in its injury configuration and ends NIC's window by contact. */
hn_status hn_sim_set_head_restraint(hn_sim *sim, const hn_head_restraint *hr, double backset_m,
                                    double height_m);

#ifdef __cplusplus
}
#endif

#endif /* HN_RESTRAINT_H */
