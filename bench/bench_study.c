/*
 * bench_study.c - what a study's candidate costs (issue 13): the main job's
 * sensitivity study (female35, the twelve estimates of the passive neck
 * over their ranges, Morris with 10 trajectories: 130 candidates, case 3
 * under the Stemper load case, 250 ms).
 *
 * (a) Building a candidate's model, over the 130 candidates: as study.c did
 * before (hn_study_compose, the file written to a temporary folder and read
 * back with hn_model_load) and as it does now (hn_study_derive, in memory):
 * milliseconds per candidate.
 * (b) Running them (hn_study_evaluate_many) on 1 and 2 threads: wall time,
 * candidates per second, and CPU seconds per candidate (the process's user +
 * system time: on a shared machine the wall clock also counts other
 * people's work).
 *
 * usage: bench_study [REPEATS]   (run from the source tree; default 5 for (a))
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"
#include "studies/sensitivity.h"
#include "studies/study.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

static const char *const PARAMS[] = {
    "damping_functions[2].c0_Nms_per_rad=0.05:3",
    "stiffness.table_deg_Nm[][1]=1:2.5",
    "stiffness.rom_extension_deg=-12:-5",
    "stiffness.rom_flexion_deg=4:10",
    "stiffness.stop_torque_Nm=0.5:40",
    "stiffness.stop_exponent=1.5:6",
    "stiffness.stop_dissipation_s_per_rad=0:3",
    "head.pitch_inertia_kgm2=0.012:0.020",
    "head.cg_from_oc_mm[0]=6:18",
    "head.cg_from_oc_mm[1]=25:40",
    "t1.c7t1_joint_mm[0]=-35:-15",
    "t1.c7t1_joint_mm[1]=10:30",
};
#define NPARAM ((int)(sizeof PARAMS / sizeof *PARAMS))
#define TRAJECTORIES 10

static double cpu_s(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
           1e-6 * u.ru_stime.tv_usec;
}

static int open_study(hn_study *s, int threads)
{
    if (hn_study_open(s, "models/female35.yaml", threads, 0) != HN_OK)
        return 0;
    for (int k = 0; k < NPARAM; k++)
        if (hn_study_add_param(s, PARAMS[k]) != HN_OK)
            return 0;
    return hn_study_add_target(s, "models/loadcases/stemper2004_passive.yaml", NULL, NULL, 3, 0) ==
           HN_OK;
}

/* The old way: the candidate's file written and loaded. */
static int build_from_file(hn_study *s, const double *x, const char *path)
{
    hn_sbuf b = {0};
    hn_model *m = NULL;
    int ok = hn_study_compose(s, x, NULL, NULL, NULL, path, &b) == HN_OK;
    FILE *fp = ok ? fopen(path, "wb") : NULL;
    ok = fp && fwrite(b.s, 1, b.len, fp) == b.len;
    if (fp)
        ok = fclose(fp) == 0 && ok;
    ok = ok && hn_model_load(path, &m) == HN_OK;
    hn_model_free(m);
    hn_sbuf_free(&b);
    return ok;
}

int main(int argc, char **argv)
{
    bench_help(argc, argv, "usage: bench_study [REPEATS]   (from the source tree; default 5)\n");
    int repeats = argc > 1 ? (int)bench_count("bench_study", "REPEATS", argv[1], 1, 1000) : 5;
    static hn_study s;
    double *u = NULL;
    int *factor = NULL;
    const int n = TRAJECTORIES * (NPARAM + 1);
    if (!open_study(&s, 1) || hn_morris_design(NPARAM, TRAJECTORIES, 4, 1, &u, &factor) != HN_OK) {
        fprintf(stderr, "bench_study: %s\n", hn_last_error());
        return 1;
    }
    double *x = malloc((size_t)n * NPARAM * sizeof *x);
    hn_study_run *runs = malloc((size_t)n * sizeof *runs);
    for (int p = 0; p < n; p++)
        for (int k = 0; k < NPARAM; k++)
            x[p * NPARAM + k] = s.param[k].lo + u[p * NPARAM + k] * (s.param[k].hi - s.param[k].lo);
    char dir[] = "/tmp/bench_study_XXXXXX", path[64];
    if (!mkdtemp(dir))
        return 1;
    snprintf(path, sizeof path, "%s/candidate.yaml", dir);

    printf("bench_study: %d candidates (Morris, %d parameters, %d trajectories), case 3, Stemper "
           "load case, 250 ms\n",
           n, NPARAM, TRAJECTORIES);
    for (int way = 0; way < 2; way++) {
        double t0 = hn_now_s(), c0 = cpu_s();
        int ok = 1;
        for (int r = 0; r < repeats; r++)
            for (int p = 0; p < n && ok; p++) {
                if (way == 0) {
                    ok = build_from_file(&s, x + p * NPARAM, path);
                } else {
                    hn_model *m = NULL;
                    ok = hn_study_derive(&s, x + p * NPARAM, &m) == HN_OK;
                    hn_model_free(m);
                }
            }
        if (!ok) {
            fprintf(stderr, "bench_study: %s\n", hn_last_error());
            return 1;
        }
        double per = 1e3 / (repeats * n);
        printf("  a candidate's model, %-44s %.3f ms wall, %.3f ms CPU\n",
               way == 0 ? "composed, written, hn_model_load (before):" : "hn_study_derive (now):",
               (hn_now_s() - t0) * per, (cpu_s() - c0) * per);
    }
    unlink(path);
    rmdir(dir);

    for (int threads = 1; threads <= 2; threads++) {
        s.nthread = threads;
        double t0 = hn_now_s(), c0 = cpu_s();
        if (hn_study_evaluate_many(&s, n, x, runs, NULL, NULL) != HN_OK) {
            fprintf(stderr, "bench_study: %s\n", hn_last_error());
            return 1;
        }
        double wall = hn_now_s() - t0, cpu = cpu_s() - c0;
        int failed = 0;
        for (int p = 0; p < n; p++)
            failed += !runs[p].ok;
        printf("  evaluate_many, %d thread(s): %.2f s wall, %.1f candidates/s, %.1f ms CPU per "
               "candidate (%d failed)\n",
               threads, wall, n / wall, 1e3 * cpu / n, failed);
    }
    free(x), free(runs), free(u), free(factor);
    hn_study_close(&s);
    return 0;
}
