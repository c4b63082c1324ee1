/* cmd_filter.c - `headneck filter`: SAE J211-1 CFC filtering of a CSV file. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "io/csv.h"
#include "base/base.h"
#include "numerics/signal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Filters every column but the first (time_ms, uniformly sampled) with the\n"
             "SAE J211-1 / ISO 6487 CFC filter (4-pole phaseless Butterworth). OUT.csv is\n"
             "written whole or not at all ('-': standard output); it may not be IN.csv.\n",
};

int hn_cli_filter(int argc, char **argv)
{
    int cfc = 0;
    const char *in = NULL, *out = NULL;
    const hn_option opts[] = {
        HN_OPT_OPERAND(&in, "IN.csv", "the CSV to filter", .flags = HN_OPT_REQUIRED),
        HN_OPT_OPERAND(&out, "OUT.csv", "the filtered CSV", .flags = HN_OPT_REQUIRED),
        HN_OPT_CFC(&cfc, "the CFC filter class", .flags = HN_OPT_REQUIRED),
        HN_OPT_END(),
    };
    int parsed = hn_opt_parse(&USAGE, opts, argc, argv);
    if (parsed >= 0)
        return parsed;
    hn_arg_file input[] = {{"IN.csv", in, 0}}, output[] = {{"OUT.csv", out, 0}};
    int checked = hn_arg_check_files("filter", output, 1, input, 1);
    if (checked)
        return checked;
    hn_table t;
    if (hn_table_read(in, &t)) {
        fprintf(stderr, "headneck filter: %s\n", hn_last_error());
        return 1;
    }
    int rc = 1;
    if (t.ncol < 2 || strcmp(t.names[0], HN_TIME_COLUMN)) {
        fprintf(stderr, "headneck filter: %s: the first column must be time_ms (found '%s')%s\n",
                in, t.names[0], t.ncol < 2 ? " and at least one more" : "");
        goto done;
    }
    if (hn_table_check_increasing(&t, HN_TIME_COLUMN)) {
        fprintf(stderr, "headneck filter: %s\n", hn_last_error());
        goto done;
    }
    double dt = t.nrow > 1 ? (t.col[0][t.nrow - 1] - t.col[0][0]) / (double)(t.nrow - 1) : 0;
    double dt0 = t.nrow > 1 ? t.col[0][1] - t.col[0][0] : 0; /* a gap: the row it follows */
    for (size_t i = 1; i < t.nrow; i++)
        if (fabs(t.col[0][i] - t.col[0][i - 1] - dt0) > 1e-6 * dt0 + 1e-9) {
            fprintf(stderr,
                    "headneck filter: %s: time_ms is not uniformly sampled (step %g ms before "
                    "data row %zu, time_ms %g; the first step %g ms)\n",
                    in, t.col[0][i] - t.col[0][i - 1], i + 1, t.col[0][i], dt0);
            goto done;
        }
    for (int j = 1; j < t.ncol; j++)
        if (hn_cfc_filter(cfc, dt * 1e-3, t.col[j], t.col[j], t.nrow)) {
            fprintf(stderr, "headneck filter: %s: column %s: %s\n", in, t.names[j],
                    hn_last_error());
            goto done;
        }
    /* IN's comments (its model, case, intercepts, what is synthetic) carried
     * over, each a '#' line, then what this command did */
    char *comment = NULL;
    size_t clen = 0;
    FILE *cf = open_memstream(&comment, &clen);
    if (!cf) {
        fprintf(stderr, "headneck filter: out of memory\n");
        goto done;
    }
    for (const char *c = t.comments ? t.comments : ""; *c; c++)
        fputs(*c == '\n' ? "\n# " : (char[2]){*c, 0}, cf);
    fprintf(cf,
            "%sCFC %d filtered (SAE J211-1, forward-backward Butterworth) from %s: every column "
            "but time_ms, whatever its name says",
            t.comments && *t.comments ? "\n# " : "", cfc, in);
    fclose(cf);
    int written = hn_table_write(out, &t, comment);
    free(comment);
    if (written) {
        fprintf(stderr, "headneck filter: %s\n", hn_last_error());
        goto done;
    }
    rc = 0;
done:
    hn_table_free(&t);
    return rc;
}
