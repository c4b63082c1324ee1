/* input_csv.c - the input file's columns and its one writer (csv.h). */
#include "base/base.h"
#include "io/csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

const char *const hn_input_columns[HN_INPUT_NCOL] = {HN_TIME_COLUMN, HN_INPUT_SLED_AX_COLUMN,
                                                     HN_INPUT_T1_AX_COLUMN, "t1_az_mps2",
                                                     "t1_alpha_radps2"};

/* What hn_input_load would refuse of these rows, refused before the file is
 * in place (a command must not write an input the simulator then rejects):
 * fewer than two rows or too many, a first time other than 0, times that do
 * not increase as printed (an interval finer than the time format), a value
 * beyond the reader's plausible limits. The count first; each row as it is
 * written, its time as printed (text). */
static hn_status check_count(const char *path, const hn_input_rows *r)
{
    if (r->n < 2 || r->n > HN_INPUT_MAX_ROWS)
        return hn_error(HN_ERR_INVALID,
                        "%s: %zu rows; an input has 2 to %d (its file must stay within the %zu "
                        "MiB the input reader accepts): a larger interval or a shorter duration",
                        path, r->n, HN_INPUT_MAX_ROWS, HN_TEXT_MAX_BYTES >> 20);
    return HN_OK;
}

static hn_status check_row(const char *path, const hn_input_rows *r, size_t i, const char *text,
                           double *before)
{
    double t = strtod(text, NULL);
    if (i == 0 && t != 0.0)
        return hn_error(HN_ERR_INVALID, "%s: the first time_ms is %s, expected 0", path, text);
    if (!(t > *before))
        return hn_error(HN_ERR_INVALID,
                        "%s: row %zu: time_ms %s does not increase as written (after %.10g): "
                        "the interval is finer than the file's times can say",
                        path, i + 1, text, *before);
    *before = t;
    if (t > HN_INPUT_MAX_TIME_MS)
        return hn_error(HN_ERR_INVALID, "%s: row %zu: time_ms %s is beyond the reader's %g", path,
                        i + 1, text, HN_INPUT_MAX_TIME_MS);
    for (int k = 1; k < HN_INPUT_NCOL; k++) {
        double v = r->col[k] ? r->col[k][i] : 0.0;
        double limit = k == HN_INPUT_T1_ALPHA ? HN_INPUT_MAX_ALPHA_RADPS2 : HN_INPUT_MAX_ACCEL_MPS2;
        if (!(fabs(v) <= limit))
            return hn_error(HN_ERR_INVALID,
                            "%s: row %zu (time_ms %s): %s = %g is beyond the plausible ±%g %s "
                            "the simulator accepts (a unit mistake?); nothing written",
                            path, i + 1, text, hn_input_columns[k], v, limit,
                            k == HN_INPUT_T1_ALPHA ? "rad/s²" : "m/s²");
    }
    return HN_OK;
}

hn_status hn_input_write(const char *path, const hn_input_rows *rows, hn_input_comments_fn comments,
                         void *user)
{
    hn_csv_writer w;
    HN_TRY(hn_input_write_staged(&w, path, rows, comments, user));
    return hn_out_commit(&w.out); /* checked as staged */
}

hn_status hn_input_write_staged(hn_csv_writer *out, const char *path, const hn_input_rows *rows,
                                hn_input_comments_fn comments, void *user)
{
    HN_TRY(check_count(path, rows));
    hn_csv_writer w;
    HN_TRY(hn_csv_open(&w, path));
    FILE *fp = w.fp;
    if (comments)
        comments(fp, user);
    for (int k = 0; k < HN_INPUT_NCOL; k++)
        fprintf(fp, "%s%s", k ? "," : "", hn_input_columns[k]);
    fputc('\n', fp);
    const char *time_format = rows->time_format ? rows->time_format : "%.10g";
    double before = -INFINITY;
    for (size_t i = 0; i < rows->n; i++) {
        char text[64];
        snprintf(text, sizeof text, time_format, rows->col[HN_INPUT_TIME][i]);
        hn_status st = check_row(path, rows, i, text, &before);
        if (st != HN_OK) { /* the temporary goes: nothing written */
            char msg[2048];
            snprintf(msg, sizeof msg, "%s", hn_last_error());
            hn_csv_abort(&w);
            return hn_error(st, "%s", msg);
        }
        fputs(text, fp);
        for (int k = 1; k < HN_INPUT_NCOL; k++)
            fprintf(fp, ",%.10g", rows->col[k] ? rows->col[k][i] : 0.0);
        fputc('\n', fp);
        if ((i & 1023) == 1023 && ftell(fp) > (long)HN_TEXT_MAX_BYTES)
            break;
    }
    long bytes = ftell(fp);
    if (bytes > (long)HN_TEXT_MAX_BYTES) {
        hn_csv_abort(&w);
        return hn_error(HN_ERR_INVALID,
                        "%s: %zu rows take more than the %zu MiB an input file may hold (the "
                        "simulator would refuse it); nothing written: a larger interval or a "
                        "shorter duration",
                        path, rows->n, HN_TEXT_MAX_BYTES >> 20);
    }
    HN_TRY(hn_csv_check(&w));
    *out = w;
    return HN_OK;
}
