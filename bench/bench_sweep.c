/*
 * bench_sweep.c - what a sweep costs (issue 12): runs per second on 1 and 2
 * threads, and memory.
 *
 * Throughput: RUNS 250 ms runs of case 3 on the model's default load case,
 * (a) over the stiffness scale of case 3 (cases[2].stiffness_scale: every
 * run settles afresh) and (b) over the reflex's c_max (runs share the
 * settled posture), each with 1 and 2 threads: wall time, runs per second,
 * and CPU seconds per run (the process's user + system time: on a shared
 * machine the wall clock also counts other people's work); each first with
 * a new simulation per sample (hn_sweep_options.fresh_simulations, as
 * before issue 25), then with the worker's simulation and its result
 * buffers reused (the default).
 *
 * Memory, each in a child process of its own: peak resident memory
 * (getrusage ru_maxrss) of loading the model alone, of one case, and of a
 * MEMRUNS-run sweep (2 threads, results to /dev/null), with the resident
 * memory (VmRSS) sampled as the sweep goes: it does not grow with the runs
 * finished.
 *
 * usage: bench_sweep [MODEL.yaml] [RUNS] [MEMRUNS]   (run from the source tree;
 *                                                     defaults 400, 10000)
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"
#include "studies/sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

static double cpu_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
           1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

static long rss_kb(void)
{
    FILE *fp = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    while (fp && fgets(line, sizeof line, fp))
        if (!strncmp(line, "VmRSS:", 6))
            kb = atol(line + 6);
    if (fp)
        fclose(fp);
    return kb;
}

static long maxrss_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

static void die(const char *what)
{
    fprintf(stderr, "bench_sweep: %s: %s\n", what, hn_last_error());
    exit(1);
}

static hn_sweep *plan(const char *spec)
{
    hn_sweep *sw;
    if (hn_sweep_create(&sw) != HN_OK || hn_sweep_add_grid(sw, spec) != HN_OK)
        die(spec);
    return sw;
}

static void options(hn_sweep_options *o, int threads)
{
    hn_sweep_options_default(o);
    o->threads = threads;
    o->case_number = HN_DEFAULT_CASE;
}

/* Prints the sweep on 1 and 2 threads; returns the 2 threads' runs a second. */
static double throughput(const hn_model *m, const char *label, const char *spec, int fresh)
{
    double per_s = 0.0;
    hn_sweep *sw = plan(spec);
    long n = hn_sweep_count(sw);
    for (int threads = 1; threads <= 2; threads++) {
        hn_sweep_options o;
        options(&o, threads);
        o.fresh_simulations = fresh;
        hn_sweep_table_options t = {.header = 1};
        FILE *null = fopen("/dev/null", "w");
        hn_sweep_failures failed;
        double w0 = hn_now_s(), c0 = cpu_s();
        if (hn_sweep_write_table(sw, m, &o, &t, null, &failed) != HN_OK || failed.count)
            die(spec);
        double wall = hn_now_s() - w0, cpu = cpu_s() - c0;
        fclose(null);
        printf("%-34s %-8s %7ld %7d %9.2f %9.1f %11.2f\n", label, fresh ? "fresh" : "reused", n,
               threads, wall, n / wall, 1e3 * cpu / n);
        per_s = n / wall;
    }
    hn_sweep_free(sw);
    return per_s;
}

/* Run fn in a child process; it prints its own line. */
static void in_child(void (*fn)(const char *, long), const char *path, long arg)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        fn(path, arg);
        fflush(stdout);
        _exit(0);
    }
    int status;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status))
        fprintf(stderr, "bench_sweep: the child failed\n");
}

static void mem_load(const char *path, long unused)
{
    (void)unused;
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK)
        die(path);
    printf("  model loaded, nothing run:        peak RSS %6ld kB\n", maxrss_kb());
    hn_model_free(m);
}

static void mem_one_case(const char *path, long unused)
{
    (void)unused;
    hn_model *m;
    hn_sim *s;
    if (hn_model_load(path, &m) != HN_OK || hn_sim_create(m, 3, &s) != HN_OK ||
        hn_sim_run(s) != HN_OK)
        die("one case");
    printf("  one case (model, load case, input, run, outputs): peak RSS %6ld kB\n", maxrss_kb());
    hn_sim_free(s);
    hn_model_free(m);
}

typedef struct rss_log {
    long every, next;
    long kb[64];
    long at[64];
    int n;
} rss_log;

static rss_log memlog;

static void sample_rss(long done, long total, double wall, void *user)
{
    rss_log *l = user;
    (void)wall;
    if ((done >= l->next || done == total) && l->n < 64) {
        l->at[l->n] = done;
        l->kb[l->n++] = rss_kb();
        l->next += l->every;
    }
}

static void mem_sweep(const char *path, long runs)
{
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK)
        die(path);
    /* every run settles afresh: no posture is shared */
    char spec[128];
    snprintf(spec, sizeof spec, "cases[2].stiffness_scale=0.45:0.85:%ld", runs);
    hn_sweep *sw = plan(spec);
    hn_sweep_options o;
    options(&o, 2);
    memlog.every = runs / 10 > 0 ? runs / 10 : 1;
    memlog.next = memlog.every;
    o.progress = sample_rss;
    o.progress_user = &memlog;
    hn_sweep_table_options t = {.header = 1};
    FILE *null = fopen("/dev/null", "w");
    hn_sweep_failures failed;
    double w0 = hn_now_s();
    if (hn_sweep_write_table(sw, m, &o, &t, null, &failed) != HN_OK || failed.count)
        die(spec);
    double wall = hn_now_s() - w0;
    fclose(null);
    printf("  %ld-run sweep on 2 threads (%.1f s, %.0f runs/s): peak RSS %6ld kB; VmRSS after\n",
           runs, wall, runs / wall, maxrss_kb());
    for (int i = 0; i < memlog.n; i++)
        printf("%s%ld runs %ld kB",
               i == 0  ? "    "
               : i % 5 ? ", "
                       : ",\n    ",
               memlog.at[i], memlog.kb[i]);
    printf("\n");
    hn_sweep_free(sw);
    hn_model_free(m);
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_sweep [MODEL.yaml] [RUNS] [MEMRUNS]   (from the source tree)\n");
    const char *path = argc > 1 ? argv[1] : "models/female35.yaml";
    long runs = argc > 2 ? bench_count("bench_sweep", "RUNS", argv[2], 1, 10000000) : 400,
         memruns = argc > 3 ? bench_count("bench_sweep", "MEMRUNS", argv[3], 1, 10000000) : 10000;
    if (runs < 2)
        runs = 400;
    if (memruns < 10)
        memruns = 10000;
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK)
        die(path);
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    double load[3] = {0};
    FILE *la = fopen("/proc/loadavg", "r");
    if (la) {
        if (fscanf(la, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
            load[0] = -1;
        fclose(la);
    }
    printf("model %s, case 3, 250 ms runs, hn_sim's defaults; %ld processors online, load "
           "average %.2f (others' work shares them)\n",
           path, cpus, load[0]);
    printf("%-34s %-8s %7s %7s %9s %9s %11s\n", "sweep", "sims", "runs", "threads", "wall_s",
           "runs/s", "cpu_ms/run");
    char a[128], b[128];
    snprintf(a, sizeof a, "cases[2].stiffness_scale=0.45:0.85:%ld", runs);
    snprintf(b, sizeof b, "damping_functions[2].c_max_Nms_per_rad=1.0:3.0:%ld", runs);
    /* before and after the lever: a new simulation per sample (fresh),
     * or the worker's kept with its buffers (reused, the default) */
    double stiffness_per_s = 0.0;
    for (int fresh = 1; fresh >= 0; fresh--) {
        stiffness_per_s = throughput(m, "stiffness (each run settles)", a, fresh);
        throughput(m, "reflex c_max (posture shared)", b, fresh);
    }
    bench_target("the stiffness sweep, reused, 2 threads, wall", stiffness_per_s, 0, 1500.0,
                 "runs/s");
    hn_model_free(m);
    printf("\nmemory (each in a child process):\n");
    in_child(mem_load, path, 0);
    in_child(mem_one_case, path, 0);
    in_child(mem_sweep, path, memruns);
    return 0;
}
