/*
 * seat_placement.c - the head restraint's placement a seat study's runs
 * take where its grid does not set it (seat_plan.h).
 */
#include "seat_plan.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* One number: the grid's, else as a run uses it (hn_head_restraint_placement_text). */
static void one(const char *what, int swept, double option_mm, const char *option,
                const hn_head_restraint *hr, int field, char *out, size_t len)
{
    char v[96];
    hn_head_restraint_placement_text(option_mm, option, hr, field, v, sizeof v);
    snprintf(out, len, "%s %s", what, swept ? "the grid's" : v);
}

const char *hn_seat_study_placement(const hn_head_restraint *hr, int backset_swept,
                                    int height_swept, double backset_mm, double height_mm,
                                    char *out, size_t len)
{
    if (!hr) {
        snprintf(out, len, "no head restraint");
        return out;
    }
    char b[128], h[128];
    one("backset", backset_swept, backset_mm, "--backset-mm", hr, HN_HR_BACKSET, b, sizeof b);
    one("height", height_swept, height_mm, "--hr-height-mm", hr, HN_HR_HEIGHT, h, sizeof h);
    snprintf(out, len, "head restraint placed at %s, %s", b, h);
    return out;
}
