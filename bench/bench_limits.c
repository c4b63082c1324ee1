/*
 * bench_limits.c - bounded work (issue 20): the peak resident memory of
 * loading the largest input the readers accept and running it at the
 * longest output a run accepts, which must stay within 1 GB.
 *
 * The largest accepted input is HN_TEXT_MAX_BYTES of input CSV (and no later
 * time than HN_INPUT_MAX_TIME_MS), written two ways:
 *   dense      the shortest rows there are ("t,0,0,0,0", t in whole ms):
 *              the most samples per byte, so the most memory per byte;
 *   realistic  a 10 kHz T1 pulse written as `headneck synth-input` and
 *              `import-mme` write inputs ("%.10g" in every column).
 * For each, in a child process of its own: hn_input_load alone (peak RSS,
 * getrusage ru_maxrss), then `headneck simulate` of case 3 on that input at
 * the longest output a run may have (HN_SIM_MAX_ROWS rows: --duration-ms
 * 10000 --dt-ms 0.01) writing its CSV, and `headneck sweep` of two such runs
 * asked for on two threads (the memory bound lets them run one at a time),
 * each measured with wait4's rusage of the child. Then what is refused:
 * the 10 s at 1 µs (before anything is loaded) and an input one
 * byte over the limit (before it is read).
 *
 * usage: bench_limits [HEADNECK] [MODEL.yaml]   (run from the source tree;
 *                                                defaults build/headneck,
 *                                                models/female35.yaml)
 * It writes about 1 GB of scratch files in a temporary folder and removes
 * them; it takes a minute or two.
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define GB_KB (1024L * 1024L) /* 1 GiB in kB, as ru_maxrss counts */

static char dir[256];

static double now_s(void) { return hn_now_s(); }

/* The largest input of one form: header, then rows until the next would
 * pass HN_TEXT_MAX_BYTES (or its time the hour of HN_INPUT_MAX_TIME_MS).
 * Returns the rows written. */
static long write_input(const char *path, int dense)
{
    FILE *fp = fopen(path, "w");
    if (!fp) {
        perror(path);
        exit(1);
    }
    const char *head = "time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n";
    size_t size = strlen(head);
    fputs(head, fp);
    char line[256];
    long n = 0;
    for (;; n++) {
        double t_ms = dense ? (double)n : 0.1 * (double)n;
        if (t_ms > HN_INPUT_MAX_TIME_MS)
            break;
        int len;
        if (dense) {
            len = snprintf(line, sizeof line, "%ld,0,0,0,0\n", n);
        } else { /* a sled pulse of 150 ms repeating, as a test's channels look */
            double ph = fmod(t_ms, 1000.0) / 150.0;
            double a = ph < 1.0 ? 37.0 * pow(sin(M_PI * ph), 2) : 0.0;
            len = snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g\n", t_ms, a, 1.1 * a,
                           -0.05 * a, 0.8 * a);
        }
        if (size + (size_t)len > HN_TEXT_MAX_BYTES)
            break;
        fputs(line, fp);
        size += (size_t)len;
    }
    fclose(fp);
    return n;
}

/* Peak RSS (kB) of a child that loads the input, and its wall time. */
static long load_alone(const char *path, double *wall)
{
    double t0 = now_s();
    fflush(NULL); /* the child must not write the parent's buffered lines again */
    pid_t pid = fork();
    if (pid == 0) {
        hn_input *in = NULL;
        int ok = hn_input_load(path, &in) == HN_OK;
        if (!ok)
            fprintf(stderr, "  %s\n", hn_last_error());
        hn_input_free(in);
        _exit(ok ? 0 : 1);
    }
    int status;
    struct rusage ru;
    wait4(pid, &status, 0, &ru);
    *wall = now_s() - t0;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? ru.ru_maxrss : -1;
}

/* Run argv (the program and its arguments, stdout and stderr to log): its
 * exit status, peak RSS (kB) and wall time. */
static int run(char *const *argv, const char *log, long *rss_kb, double *wall)
{
    double t0 = now_s();
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen(log, "w", stdout) || !freopen(log, "a", stderr))
            _exit(126);
        execv(argv[0], argv);
        _exit(127);
    }
    int status;
    struct rusage ru;
    wait4(pid, &status, 0, &ru);
    *wall = now_s() - t0;
    *rss_kb = ru.ru_maxrss;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void show(const char *what, int rc, long rss_kb, double wall, int want_rc)
{
    printf("  %-58s exit %d  %7.1f s  peak RSS %7.1f MiB%s\n", what, rc, wall, rss_kb / 1024.0,
           rc != want_rc    ? "  UNEXPECTED EXIT"
           : rss_kb > GB_KB ? "  OVER 1 GB"
                            : "");
}

static void last_line(const char *log)
{
    FILE *fp = fopen(log, "r");
    char line[2048], last[2048] = "";
    while (fp && fgets(line, sizeof line, fp))
        snprintf(last, sizeof last, "%s", line);
    if (fp)
        fclose(fp);
    printf("      %s", last[0] ? last : "(no output)\n");
}

/* simulate and sweep at the longest output on one input. */
static void runs_on(const char *cli, const char *model, const char *input)
{
    char out[512], log[512], sweep_out[512];
    snprintf(out, sizeof out, "%s/run.csv", dir);
    snprintf(sweep_out, sizeof sweep_out, "%s/sweep.csv", dir);
    snprintf(log, sizeof log, "%s/log.txt", dir);
    long rss;
    double wall;
    char *sim[] = {(char *)cli,   "simulate",      (char *)model, "--case",  "3",    "--input",
                   (char *)input, "--duration-ms", "10000",       "--dt-ms", "0.01", "--out",
                   out,           "--quiet",       NULL};
    int rc = run(sim, log, &rss, &wall);
    struct stat sb;
    char what[128];
    snprintf(what, sizeof what, "simulate, 10 s at 10 us (1,000,001 rows; CSV %.0f MB)",
             stat(out, &sb) == 0 ? sb.st_size / 1e6 : 0.0);
    show(what, rc, rss, wall, 0);
    remove(out);
    char *sw[] = {(char *)cli,     "sweep",     (char *)model,
                  "--case",        "3",         "--input",
                  (char *)input,   "--grid",    "stiffness_scale=0.6,0.7",
                  "--duration-ms", "10000",     "--dt-ms",
                  "0.01",          "--threads", "2",
                  "--out",         sweep_out,   NULL};
    rc = run(sw, log, &rss, &wall);
    show("sweep of 2 such runs, --threads 2", rc, rss, wall, 0);
    FILE *fp = fopen(log, "r");
    char line[2048];
    while (fp && fgets(line, sizeof line, fp))
        if (strstr(line, "thread"))
            printf("      %s", line);
    if (fp)
        fclose(fp);
    remove(sweep_out);
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_limits [HEADNECK] [MODEL.yaml]   (from the source tree)\n");
    const char *cli = argc > 1 ? argv[1] : "build/headneck";
    const char *model = argc > 2 ? argv[2] : "models/female35.yaml";
    if (access(cli, X_OK) != 0) {
        fprintf(stderr, "bench_limits: %s is not a program (give the built headneck)\n", cli);
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/bench_limits_XXXXXX");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    printf("limits: inputs of at most %zu bytes (HN_TEXT_MAX_BYTES, %.0f MiB), runs of at most "
           "%ld output rows (HN_SIM_MAX_ROWS),\n        %.0f MiB of inputs and results held at "
           "once (HN_MEMORY_MAX_BYTES); model %s\n",
           HN_TEXT_MAX_BYTES, HN_TEXT_MAX_BYTES / 1048576.0, (long)HN_SIM_MAX_ROWS,
           HN_MEMORY_MAX_BYTES / 1048576.0, model);
    const char *forms[] = {"dense", "realistic"};
    for (int k = 0; k < 2; k++) {
        char input[512];
        snprintf(input, sizeof input, "%s/%s.csv", dir, forms[k]);
        long rows = write_input(input, k == 0);
        struct stat sb;
        stat(input, &sb);
        printf("\n%s input: %ld samples, %lld bytes\n", forms[k], rows, (long long)sb.st_size);
        double wall;
        long rss = load_alone(input, &wall);
        show("hn_input_load alone", rss < 0 ? 1 : 0, rss, wall, 0);
        runs_on(cli, model, input);
        remove(input);
    }
    printf("\nrefused:\n");
    char log[512], big[512];
    snprintf(log, sizeof log, "%s/log.txt", dir);
    snprintf(big, sizeof big, "%s/over.csv", dir);
    long rss;
    double wall;
    char *fine[] = {(char *)cli, "simulate", (char *)model, "--case", "3", "--duration-ms",
                    "10000",     "--dt-ms",  "0.001",       "--out",  big, NULL};
    int rc = run(fine, log, &rss, &wall);
    show("simulate --duration-ms 10000 --dt-ms 0.001", rc, rss, wall, 1);
    last_line(log);
    FILE *fp = fopen(big, "w"); /* one byte over the limit (sparse) */
    if (fp)
        fclose(fp);
    if (truncate(big, (off_t)HN_TEXT_MAX_BYTES + 1) != 0)
        perror(big);
    char out[512];
    snprintf(out, sizeof out, "%s/never.csv", dir);
    char *over[] = {(char *)cli, "simulate", (char *)model, "--case", "3",
                    "--input",   big,        "--out",       out,      NULL};
    rc = run(over, log, &rss, &wall);
    show("simulate --input (HN_TEXT_MAX_BYTES + 1 bytes)", rc, rss, wall, 1);
    last_line(log);
    remove(big);
    remove(log);
    rmdir(dir);
    return 0;
}
