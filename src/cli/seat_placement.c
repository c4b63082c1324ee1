/*
 * seat_placement.c - the head restraint's placement a seat study's runs
 * take where its grid does not set it (seat_plan.h).
 */
#include "seat_plan.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* One number: the grid's, the option's, the seat file's or the block's
 * default, with its value where it is one. */
static void one(const char *what, int swept, double option_mm, const char *option,
                const hn_head_restraint *hr, int field, char *out, size_t len)
{
    if (swept)
        snprintf(out, len, "%s the grid's", what);
    else if (!isnan(option_mm))
        snprintf(out, len, "%s %g mm (%s)", what, option_mm, option);
    else
        snprintf(out, len, "%s %g mm (%s)", what, hr->field[field].value,
                 hr->field[field].given ? "the seat file's" : "the head_restraint block's default");
}

const char *hn_seat_study_placement(const hn_head_restraint *hr, int backset_swept,
                                    int height_swept, double backset_mm, double height_mm,
                                    char *out, size_t len)
{
    if (!hr) {
        snprintf(out, len, "no head restraint");
        return out;
    }
    char b[96], h[96];
    one("backset", backset_swept, backset_mm, "--backset-mm", hr, HN_HR_BACKSET, b, sizeof b);
    one("height", height_swept, height_mm, "--hr-height-mm", hr, HN_HR_HEIGHT, h, sizeof h);
    snprintf(out, len, "head restraint placed at %s, %s", b, h);
    return out;
}
