/*
 * cmd_seat_test.c - `headneck seat-test`: the virtual whiplash seat test
 * (docs/model.md §19). Each model's neck on its own seated body (the model
 * file's seated_body, or --body for the first) in the same seat with the
 * same pulse, in MuJoCo through the plugin's C ABI (the seat-test library,
 * plugin/hosts/mujoco/seat_run.h). The command parses, plans the runs and
 * writes their files as one output set; the runs are the library's.
 *
 * Built with the seat test only where MuJoCo is found (HN_HAVE_SEAT_TEST);
 * elsewhere the command parses its options and says it was not built.
 */
#include "args.h"
#include "base/base.h"
#include "cli.h"
#include "common_options.h"
#include "headneck.h"
#include "seat_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CMD "seat-test"

static const hn_opt_command USAGE = {
    .synopsis = "MODEL.yaml --seat SEAT.yaml --pulse NAME|FILE|DIR [--compare MODEL.yaml ...] "
                "--out DIR [options]",
    .about = "The virtual whiplash seat test (docs/model.md §19): the model's neck on its seated\n"
             "body (MuJoCo, the model file's seated_body) in the seat (models/seats/), settled\n"
             "under gravity, then a sled pulse: low, medium, high (the Euro NCAP whiplash pulses,\n"
             "RECONSTRUCTED from the protocols' nominal shapes), volunteer2021 (the 2021 female-\n"
             "volunteer sled pulse, RECONSTRUCTED) or a measured sled acceleration CSV. The head\n"
             "restraint is the seat file's, placed by --backset-mm and --hr-height-mm (measured\n"
             "on the neck's head at t = 0, docs/model.md §18). --compare adds models, each on its\n"
             "own body in the same seat with the same pulse; the models run side by side on\n"
             "--threads threads (the results do not depend on it).\n"
             "\n"
             "Writes into DIR, as one output set: MODEL.csv per model (the time histories of the\n"
             "body, the seat, the belt, the neck and the head restraint after the onset; frames\n"
             "in the header) and criteria.json (one object per model: NIC_max windowed to\n"
             "T-HRC(end), Nkm with the protocol's and the model's intercepts, the upper-neck\n"
             "shear, tension and flexion and extension moment peaks, T1's x acceleration, head\n"
             "extension relative to T1, the seatback's deflection, T-HRC, the restraint's\n"
             "force, the rebound velocity; each with its time and the Euro NCAP limits beside\n"
             "it, set for BioRID II, a male dummy; the lower-neck caps are not assessed). The\n"
             "seat's, the pulses' and the bodies' numbers are estimates or reconstructions\n"
             "(tagged E in their files). Progress on stderr.\n"
             "\n"
             "The step check runs each pulse again at half --dt-ms from the same settled body\n"
             "and names every criterion that moves by more than 5 % (and a small floor), or\n"
             "whose value there or first-order estimate lies in another Euro NCAP band: not\n"
             "converged at --dt-ms (the table's lines under it, criteria.json's step_check, a\n"
             "† on the report's criteria page; docs/model.md §19.4). It costs about twice the\n"
             "pulse's time; --no-step-check skips it.\n"
             "\n"
             "Needs MuJoCo (Debian: libmujoco-dev) at build time; without it the command says so\n"
             "and exits 1. Exit status: 0 done, 1 a run failed (DIR as it was), 2 bad usage.\n",
    .example = "example: headneck seat-test models/female35_active.yaml --seat "
               "models/seats/generic.yaml \\\n    --pulse medium --backset-mm 60 --compare "
               "models/male50.yaml --control posture+reflex --out st\n",
};

/* -1 to go on, 0 after --help, 2 bad usage */
static int parse_args(int argc, char **argv, hn_seat_plan *p)
{
    hn_seat_plan_defaults(p);
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    p->threads = ncpu > 0 ? (int)ncpu : 1;
    const char *compare[HN_SEAT_PLAN_MAX_MODELS - 1];
    int ncompare = 0;
    const hn_option opts[] = {
        HN_OPT_MODEL(&p->models[0]),
        HN_SEAT_PLAN_OPTIONS(p),
        HN_OPT_STRING("--body", &p->body, "HOST.xml",
                      "the first model's seated body (MuJoCo MJCF, models/hosts/)",
                      .default_text = "the model file's seated_body"),
        HN_OPT_STRINGS("--compare", compare, &ncompare, HN_SEAT_PLAN_MAX_MODELS - 1, "MODEL.yaml",
                       "another model, on its own seated body in the same seat"),
        HN_OPT_STRING("--published", &p->published, "FILE.csv",
                      "published values set beside the models' on a page of the report "
                      "(models/volunteer2021/published_hr10.csv)"),
        HN_OPT_FLAG("--no-step-check", &p->no_step_check,
                    "no step check (the pulse again at half --dt-ms from the same settled body, "
                    "naming the criteria not converged at the step)"),
        HN_OPT_FLAG("--no-report", &p->no_report,
                    "no report (DIR/report.pdf, one DIR/seat_test_*.png a page, DIR/index.txt)"),
        HN_OPT_THREADS(&p->threads, HN_PARALLEL_MAX_THREADS, .default_text = "the cores"),
        HN_OPT_OUT(&p->out, "DIR", "the output folder", .flags = HN_OPT_REQUIRED),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    if (p->published && p->no_report) {
        fprintf(stderr,
                "headneck %s: --published: its page is the report's; not with "
                "--no-report\n",
                CMD);
        return 2;
    }
    for (int k = 0; k < ncompare; k++)
        p->models[1 + k] = compare[k];
    p->nmodel = 1 + ncompare;
    return hn_seat_plan_check(CMD, p, !p->no_report) ? 2 : -1;
}

int hn_cli_seat_test(int argc, char **argv)
{
    hn_seat_plan p;
    int rc = parse_args(argc, argv, &p);
    if (rc >= 0)
        return rc;
    return hn_seat_plan_run_test(CMD, &p, argc, argv);
}
