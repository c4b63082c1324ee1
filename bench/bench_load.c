/*
 * bench_load.c - what loading costs (issue 25): the model file, the
 * Simbody check of its planar chain, the load case and the T1 input, cold
 * (the first load in a fresh process) and warm (loaded again in the same
 * process), before and after each lever.
 *
 * Cold: each sample is this program run again as a child (posix_spawn of
 * /proc/self/exe, so the libraries and the heap start as a user's process
 * does); the child times one sequence and prints it; the parent prints the
 * median over SAMPLES children. Warm: the same sequence REPEATS more times
 * in one process, the median. Per part: wall and CPU time (this thread's,
 * CLOCK_THREAD_CPUTIME_ID: on a shared machine the wall clock also counts
 * other people's work), ms.
 *
 * The sequences (chain_check.h):
 *   parts, full check   the model file unchecked, then the full 16-state
 *                       check, then the load case, then its input: the
 *                       parts as main loaded them before this issue
 *   parts, quick check  the same with the quick 4-state check
 *   hn_model_load       what a command does: hn_model_load (the quick check
 *                       by default), hn_loadcase_load, hn_input_load
 *   --check-simbody     the same with the full check asked for
 * and the child's whole life (spawn to exit, wall) for the last two: the
 * libraries' loading before main included.
 *
 * usage: bench_load [MODEL.yaml] [SAMPLES] [REPEATS]  (run from the source
 *                                                       tree; defaults 21, 21)
 */
#include "headneck.h"
#include "base/base.h"
#include "model/chain_check.h"

#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

enum { PART_MODEL, PART_CHECK, PART_LOADCASE, PART_INPUT, NPART };
static const char *const PART_NAME[NPART] = {"model file", "Simbody check", "load case", "input"};

typedef enum { SEQ_PARTS_FULL, SEQ_PARTS_QUICK, SEQ_LOAD, SEQ_LOAD_FULL, NSEQ } sequence;
static const char *const SEQ_NAME[NSEQ] = {"parts, full check (before)", "parts, quick check",
                                           "hn_model_load (quick)", "--check-simbody (full)"};

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void die(const char *what)
{
    fprintf(stderr, "bench_load: %s: %s\n", what, hn_last_error());
    exit(1);
}

/* One sequence: wall[p], cpu[p] in ms (in the hn_model_load sequences the
 * model file's time holds the check's, and the check's is 0). */
static void run_sequence(const char *path, sequence seq, double *wall, double *cpu)
{
    double w[NPART + 1], c[NPART + 1];
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    w[0] = hn_now_s();
    c[0] = cpu_s();
    if (seq == SEQ_LOAD || seq == SEQ_LOAD_FULL) {
        hn_model_set_chain_check(seq == SEQ_LOAD_FULL ? HN_CHAIN_CHECK_FULL : HN_CHAIN_CHECK_QUICK);
        if (hn_model_load(path, &m) != HN_OK)
            die(path);
        w[1] = w[2] = hn_now_s();
        c[1] = c[2] = cpu_s();
    } else {
        if (hn_model_load_checked(path, HN_CHAIN_CHECK_NONE, &m) != HN_OK)
            die(path);
        w[1] = hn_now_s();
        c[1] = cpu_s();
        if (hn_model_check_chain(m, seq == SEQ_PARTS_FULL ? HN_CHAIN_CHECK_FULL
                                                          : HN_CHAIN_CHECK_QUICK) != HN_OK)
            die("check");
        w[2] = hn_now_s();
        c[2] = cpu_s();
    }
    if (!hn_model_default_loadcase(m) || hn_loadcase_load(hn_model_default_loadcase(m), &lc))
        die("load case");
    w[3] = hn_now_s();
    c[3] = cpu_s();
    if (hn_input_load(hn_loadcase_input_path(lc), &in) != HN_OK)
        die("input");
    w[4] = hn_now_s();
    c[4] = cpu_s();
    for (int p = 0; p < NPART; p++) {
        wall[p] = 1e3 * (w[p + 1] - w[p]);
        cpu[p] = 1e3 * (c[p + 1] - c[p]);
    }
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
}

/* The child: one cold sequence, printed as 2 NPART numbers. */
static int child(const char *path, sequence seq)
{
    double wall[NPART], cpu[NPART];
    run_sequence(path, seq, wall, cpu);
    for (int p = 0; p < NPART; p++)
        printf("%.6f %.6f ", wall[p], cpu[p]);
    printf("\n");
    return 0;
}

/* Spawn this program as the child of one cold sample; its numbers into
 * wall, cpu and its whole life (wall, ms) into *life. */
static void cold_sample(const char *self, const char *path, sequence seq, double *wall, double *cpu,
                        double *life)
{
    int fd[2];
    if (pipe(fd) != 0)
        die("pipe");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
    char seqtext[8];
    snprintf(seqtext, sizeof seqtext, "%d", (int)seq);
    char *argv[] = {(char *)self, "--child", (char *)path, seqtext, NULL};
    pid_t pid;
    double t0 = hn_now_s();
    if (posix_spawn(&pid, "/proc/self/exe", &fa, NULL, argv, environ) != 0)
        die("posix_spawn");
    close(fd[1]);
    char buf[1024];
    size_t len = 0;
    ssize_t r;
    while ((r = read(fd[0], buf + len, sizeof buf - 1 - len)) > 0)
        len += (size_t)r;
    buf[len] = '\0';
    close(fd[0]);
    int status;
    waitpid(pid, &status, 0);
    *life = 1e3 * (hn_now_s() - t0);
    posix_spawn_file_actions_destroy(&fa);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        die("the child failed");
    char *s = buf;
    for (int p = 0; p < NPART; p++) {
        wall[p] = strtod(s, &s);
        cpu[p] = strtod(s, &s);
    }
}

static void print_line(const char *what, const char *seq, double w[NPART], double c[NPART],
                       double life)
{
    double tw = 0.0, tc = 0.0;
    printf("%-5s %-27s", what, seq);
    for (int p = 0; p < NPART; p++) {
        printf(" %6.3f/%6.3f", w[p], c[p]);
        tw += w[p];
        tc += c[p];
    }
    printf("  %6.3f/%6.3f", tw, tc);
    if (life > 0)
        printf("  %6.2f", life);
    printf("\n");
}

int main(int argc, char **argv)
{
    if (argc == 4 && !strcmp(argv[1], "--child"))
        return child(argv[2], (sequence)atoi(argv[3]));
    const char *path = argc > 1 ? argv[1] : "models/female35.yaml";
    int samples = argc > 2 ? atoi(argv[2]) : 21, repeats = argc > 3 ? atoi(argv[3]) : 21;
    if (samples < 1 || samples > 1001)
        samples = 21;
    if (repeats < 1 || repeats > 1001)
        repeats = 21;
    double load = -1;
    FILE *la = fopen("/proc/loadavg", "r");
    if (la) {
        if (fscanf(la, "%lf", &load) != 1)
            load = -1;
        fclose(la);
    }
    printf("model %s; median of %d cold samples (each a fresh process) and of %d warm "
           "loads; load average %.2f (the machine is shared)\n",
           path, samples, repeats, load);
    printf("wall/CPU ms per part; the check's states: quick %d, full %d\n",
           hn_chain_check_states(HN_CHAIN_CHECK_QUICK), hn_chain_check_states(HN_CHAIN_CHECK_FULL));
    printf("%-5s %-27s", "", "sequence");
    for (int p = 0; p < NPART; p++)
        printf(" %13s", PART_NAME[p]);
    printf("  %13s  %6s\n", "total", "life");
    double *w = malloc(sizeof *w * (size_t)(samples > repeats ? samples : repeats) * 2 * NPART);
    double *lives = malloc(sizeof *lives * (size_t)samples);
    if (!w || !lives)
        die("out of memory");
    for (int seq = 0; seq < NSEQ; seq++) {
        int n = samples;
        for (int k = 0; k < n; k++)
            cold_sample(argv[0], path, (sequence)seq, w + (size_t)k * 2 * NPART,
                        w + (size_t)k * 2 * NPART + NPART, &lives[k]);
        double mw[NPART], mc[NPART], col[1001];
        for (int p = 0; p < NPART; p++) {
            for (int k = 0; k < n; k++)
                col[k] = w[(size_t)k * 2 * NPART + p];
            mw[p] = median(col, n);
            for (int k = 0; k < n; k++)
                col[k] = w[(size_t)k * 2 * NPART + NPART + p];
            mc[p] = median(col, n);
        }
        print_line("cold", SEQ_NAME[seq], mw, mc, seq >= SEQ_LOAD ? median(lives, n) : 0.0);
    }
    for (int seq = 0; seq < NSEQ; seq++) {
        double mw[NPART], mc[NPART], col[1001];
        for (int k = 0; k < repeats; k++)
            run_sequence(path, (sequence)seq, w + (size_t)k * 2 * NPART,
                         w + (size_t)k * 2 * NPART + NPART);
        for (int p = 0; p < NPART; p++) {
            for (int k = 0; k < repeats; k++)
                col[k] = w[(size_t)k * 2 * NPART + p];
            mw[p] = median(col, repeats);
            for (int k = 0; k < repeats; k++)
                col[k] = w[(size_t)k * 2 * NPART + NPART + p];
            mc[p] = median(col, repeats);
        }
        print_line("warm", SEQ_NAME[seq], mw, mc, 0.0);
    }
    hn_model_set_chain_check(HN_CHAIN_CHECK_QUICK);
    free(w);
    free(lives);
    return 0;
}
