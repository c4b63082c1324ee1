/*
 * cmd_seat_study.c - `headneck seat-study`: the seat test's criteria over
 * the head restraint's backset and height and the seatback's stiffness, for
 * one or several models, on the sweep machinery (threads, shards; the runs
 * in src/cli/seat_study.c, each a seat test of plugin/hosts/mujoco/).
 */
#include "cli.h"
#include "common_options.h"
#include "seat_plan.h"
#include "studies/sweep.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define CMD "seat-study"

static const hn_opt_command USAGE = {
    .synopsis = "MODEL.yaml ... --seat SEAT.yaml --pulse NAME|FILE|DIR --grid SPEC ... --out "
                "STUDY.csv [options]",
    .about = "The seat test (headneck seat-test, docs/model.md §19) over a grid of the head\n"
             "restraint's backset (backset_mm), its height (hr_height_mm) and the recliner's\n"
             "stiffness (seatback_stiffness_scale, times the seat file's), for every model on its\n"
             "own seated body, on several threads; one CSV row per run, in order (the model\n"
             "slowest, then the grids' axes as given): the sample, the model, the three values\n"
             "and each criterion of criteria.json with its time (nan where there is none), and\n"
             "the error of a run that failed. --grid NAME=VALUES (a,b,c or FROM:TO:N), several\n"
             "axes separated by ';' or several --grid. --shard K/N runs the K-th of N contiguous\n"
             "blocks; the shards' outputs concatenated in order are the whole study's (only shard\n"
             "1 writes the header). Runs that differ only in backset or head-restraint height\n"
             "settle once a thread and run their pulses from copies of that state: the rows are\n"
             "those of runs settled one by one, bit for bit (docs/model.md §19.6). The seat's,\n"
             "the pulses' and the bodies' numbers are estimates or reconstructions (E); the Euro\n"
             "NCAP limits were set for BioRID II.\n"
             "Needs MuJoCo at build time. Exit status: 0 every run done; 3 every row written,\n"
             "some runs failed (their rows have the error column set and nan results; the\n"
             "command prints how many and the first reasons); 1 nothing written; 2 bad usage.\n",
    .example = "example: headneck seat-study models/female35_active.yaml models/male50.yaml \\\n"
               "    --seat models/seats/generic.yaml --pulse medium --grid backset_mm=0:150:6 \\\n"
               "    --control posture+reflex --threads 2 --out study.csv\n",
};

static int shard_option(const char *v, void *dst, char *why, size_t len)
{
    hn_seat_study *s = dst;
    int used = 0;
    (void)why, (void)len;
    return sscanf(v, "%d/%d%n", &s->shard, &s->nshard, &used) == 2 && !v[used] && s->nshard >= 1 &&
           s->shard >= 1 && s->shard <= s->nshard;
}

static int parse_args(int argc, char **argv, hn_seat_plan *p, hn_seat_study *s)
{
    hn_seat_plan_defaults(p);
    memset(s, 0, sizeof *s);
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    s->threads = ncpu > 0 ? (int)ncpu : 1;
    const hn_option opts[] = {
        HN_OPT_OPERANDS(p->models, &p->nmodel, 1, HN_SEAT_PLAN_MAX_MODELS, "MODEL.yaml",
                        "the models, each on its own seated body (the model file's seated_body)"),
        HN_SEAT_PLAN_OPTIONS(p),
        HN_OPT_STRINGS("--grid", s->grid, &s->ngrid, 8, "SPEC",
                       "axes backset_mm, hr_height_mm, seatback_stiffness_scale =a,b,c or "
                       "FROM:TO:N",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_INT("--threads", &s->threads, "N", 1, HN_SWEEP_MAX_THREADS, "worker threads",
                   .default_text = "the cores"),
        HN_OPT_CALLBACK("--shard", s, shard_option, "K/N", "K/N with 1 <= K <= N",
                        "run only the K-th of N blocks of runs"),
        HN_OPT_STRING("--plot", &s->plot, "FILE.pdf",
                      "the criteria against the grid's axis, one line per model (one --grid "
                      "of backset_mm, hr_height_mm or seatback_stiffness_scale)"),
        HN_OPT_STRING("--png-dir", &s->png_dir, "DIR", "the plot's PNG in DIR (with --plot)"),
        HN_OPT_OUT(&p->out, "STUDY.csv", "the study's CSV", .flags = HN_OPT_REQUIRED),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    return rc >= 0 ? rc : hn_seat_plan_check(CMD, p, s->plot != NULL) ? 2 : -1;
}

int hn_cli_seat_study(int argc, char **argv)
{
    hn_seat_plan p;
    hn_seat_study s;
    int rc = parse_args(argc, argv, &p, &s);
    if (rc >= 0)
        return rc;
    return hn_seat_plan_run_study(CMD, &p, &s, argc, argv);
}
