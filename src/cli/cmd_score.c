/* cmd_score.c - `headneck score`: corridor errors, scores and injury
 * criteria of an existing simulation output. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "io/csv.h"
#include "assess/score.h"
#include "runopts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Scores a simulation output against corridors (lo/hi or mean/sd CSV, or\n"
             "outline polygons such as models/stemper2004/corridors.csv; --source\n"
             "picks the polygon file's source, e.g. Humm). T defaults to the shorter of\n"
             "the simulation and the corridors' common coverage. Exit status: 0 scored;\n"
             "1 an unreadable input, or none of the corridors' channels in the CSV;\n"
             "2 bad usage.\n",
};

int hn_cli_score(int argc, char **argv)
{
    const char *sim = NULL, *corr = NULL, *json = NULL, *source = NULL;
    double T = 0;
    const hn_option opts[] = {
        HN_OPT_STRING("--sim", &sim, "SIM.csv", "the simulation CSV", .flags = HN_OPT_REQUIRED),
        HN_OPT_CORRIDORS(&corr, "the corridor set", .flags = HN_OPT_REQUIRED),
        HN_OPT_JSON(&json, HN_OPT_OUT_FILE_HELP("the scores as JSON")),
        HN_OPT_SOURCE(&source, .default_text = "the file's first"),
        HN_OPT_T_MS_DEFAULT(&T, "what the corridors cover, or the simulation where it is "
                                "shorter"),
        HN_OPT_END(),
    };
    int parsed = hn_opt_parse(&USAGE, opts, argc, argv);
    if (parsed >= 0)
        return parsed;
    hn_arg_file in[] = {{"--sim", sim, 0}, {"--corridors", corr, 0}}, out[] = {{"--json", json, 0}};
    int checked = hn_arg_check_files("score", out, 1, in, 2);
    if (checked)
        return checked;
    if (source && hn_corridor_file_is_table(corr) == 1) { /* it would be ignored */
        fprintf(stderr,
                "headneck score: --source %s: %s is a table of corridors (lo/hi or mean/SD), "
                "which has no sources; --source picks one of an outline file's\n",
                source, corr);
        return 2;
    }
    hn_table t;
    if (hn_table_read(sim, &t)) {
        fprintf(stderr, "headneck score: %s\n", hn_last_error());
        return 1;
    }
    if (hn_run_check_columns("score", &t)) {
        hn_table_free(&t);
        return 1;
    }
    int rc = 1;
    hn_corridor_set cs;
    memset(&cs, 0, sizeof cs);
    hn_case_result *r = calloc(1, sizeof *r);
    const double *time = hn_table_require(&t, HN_TIME_COLUMN);
    if (!r || !time) {
        fprintf(stderr, "headneck score: %s\n", r ? hn_last_error() : "out of memory");
        goto done;
    }
    for (size_t i = 0; i < t.nrow; i++)
        if (fabs(time[i] - (double)i) > 1e-6) {
            fprintf(stderr,
                    "headneck score: %s: rows must be every 1 ms from 0 (row %zu has "
                    "time_ms %g)\n",
                    sim, i + 1, time[i]);
            goto done;
        }
    if (hn_corridor_set_load(corr, source, &cs) ||
        hn_case_score(hn_channel_of_table, &t, t.nrow, &cs, T, r)) {
        fprintf(stderr, "headneck score: %s\n", hn_last_error());
        goto done;
    }
    if (r->nchan == 0) { /* nothing to score: not a result */
        char names[512] = "";
        for (int k = 0; k < cs.n; k++)
            snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", k ? ", " : "",
                     cs.c[k].channel);
        fprintf(stderr,
                "headneck score: %s: none of the corridor channels of %s (%s) is a column of it: "
                "nothing to score (is --sim a simulation CSV and --corridors its corridor set?)\n",
                sim, corr, names);
        goto done;
    }
    printf("score of %s against %s%s%s, 0 .. %g ms\n\n", sim, corr, cs.source[0] ? " source " : "",
           cs.source, r->T_ms);
    hn_case_result_print(stdout, r);
    hn_json_scored what = {sim, &t, corr, cs.source};
    if (json && hn_json_write_case_file(json, r, &what)) {
        fprintf(stderr, "headneck score: %s\n", hn_last_error());
        goto done;
    }
    rc = 0;
done:
    free(r);
    hn_corridor_set_free(&cs);
    hn_table_free(&t);
    return rc;
}
