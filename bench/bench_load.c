/*
 * bench_load.c - what loading costs (issue 25): the model file, the
 * Simbody check of its planar chain, the load case and the T1 input, cold
 * (the first load in a fresh process) and warm (loaded again in the same
 * process), with each lever of loading off and on.
 *
 * Cold: each sample is this program run again as a child (posix_spawn of
 * /proc/self/exe, so the libraries and the heap start as a user's process
 * does); the child times one sequence and prints it; the parent prints the
 * median over SAMPLES children (the lines' children in turn). Warm: the
 * same sequence REPEATS more times
 * in one process, the median. Per part: wall and CPU time (this thread's,
 * CLOCK_THREAD_CPUTIME_ID: on a shared machine the wall clock also counts
 * other people's work), ms, and the page faults (minor + major, getrusage)
 * the part took: a fresh process pays for every page it first touches, of
 * memory or of a library's code, and the machine's price of one is printed
 * first (a child touching fresh pages of its own).
 *
 * The sequences (chain_check.h):
 *   parts, full / quick   the model file unchecked, then the chain check
 *                         (16 states or the quick 2), then the load case,
 *                         then its input, with the levers as the line says
 *   hn_model_load         what a command does: hn_model_load (the quick
 *                         check by default), hn_loadcase_load, hn_input_load
 *   --check-simbody       the same with the full check asked for
 *   Simbody's system      the floor of any check: the model's Simbody system
 *                         built (hn_dyn_create) and one derivative realised,
 *                         in the "check" column; nothing else
 * and the child's whole life (spawn to exit, wall) for the hn_model_load
 * lines: the libraries' loading before main included.
 *
 * The levers that can be switched off in this build (the rest are in the
 * before figures of docs/speed.md): the CSV rows read in one pass into
 * columns sized from the file (hn_table_set_one_pass; the input's part),
 * the check's one realisation of Simbody's state a state
 * (hn_dyn_check_set_one_realisation; the check's part), and the pages
 * mapped ahead (hn_pages_warm_set: the top of the heap before the model
 * file's parse and before the check, and the CSV columns' pages; the model
 * file's, the check's and the input's parts). The first two each act on
 * their own part, so a part's change is that lever alone.
 *
 * usage: bench_load [MODEL.yaml] [SAMPLES] [REPEATS]  (run from the source
 *                                                       tree; defaults 21, 21)
 */
#include "bench_target.h"
#include "headneck.h"
#include "base/base.h"
#include "io/csv.h"
#include "model/chain_check.h"
#include "model/dynamics.h"
#include "model/internal.h"

#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

enum { PART_MODEL, PART_CHECK, PART_LOADCASE, PART_INPUT, NPART };
static const char *const PART_NAME[NPART] = {"model file", "Simbody check", "load case", "input"};

typedef enum { SEQ_PARTS, SEQ_LOAD, SEQ_SIMBODY } sequence;

/* One line of the table: a sequence with its check and levers. */
typedef struct line {
    const char *name;
    sequence seq;
    hn_chain_check check;
    int one_pass, one_realisation, pages; /* the levers (1: on, this build's default) */
} line;

static const line LINES[] = {
    {"parts, full, levers off", SEQ_PARTS, HN_CHAIN_CHECK_FULL, 0, 0, 0},
    {"parts, full, one-pass CSV", SEQ_PARTS, HN_CHAIN_CHECK_FULL, 1, 0, 0},
    {"parts, full, one realisation", SEQ_PARTS, HN_CHAIN_CHECK_FULL, 0, 1, 0},
    {"parts, full, pages ahead", SEQ_PARTS, HN_CHAIN_CHECK_FULL, 0, 0, 1},
    {"parts, full, all three", SEQ_PARTS, HN_CHAIN_CHECK_FULL, 1, 1, 1},
    {"parts, quick, levers off", SEQ_PARTS, HN_CHAIN_CHECK_QUICK, 0, 0, 0},
    {"parts, quick, first two", SEQ_PARTS, HN_CHAIN_CHECK_QUICK, 1, 1, 0},
    {"parts, quick, all three", SEQ_PARTS, HN_CHAIN_CHECK_QUICK, 1, 1, 1},
    {"hn_model_load (quick)", SEQ_LOAD, HN_CHAIN_CHECK_QUICK, 1, 1, 1},
    {"--check-simbody (full)", SEQ_LOAD, HN_CHAIN_CHECK_FULL, 1, 1, 1},
    {"Simbody's system alone", SEQ_SIMBODY, HN_CHAIN_CHECK_NONE, 1, 1, 1},
};
enum { NLINE = sizeof LINES / sizeof LINES[0] };

/* a part's figures: wall ms, CPU ms, page faults */
typedef struct figures {
    double wall, cpu, faults;
} figures;

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double faults(void)
{
    struct rusage r;
    getrusage(RUSAGE_SELF, &r);
    return (double)(r.ru_minflt + r.ru_majflt);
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

/* The clocks and the fault count now. */
typedef struct mark {
    double wall, cpu, faults;
} mark;

static mark now(void) { return (mark){hn_now_s(), cpu_s(), faults()}; }

static figures since(mark a, mark b)
{
    return (figures){1e3 * (b.wall - a.wall), 1e3 * (b.cpu - a.cpu), b.faults - a.faults};
}

/* The floor of a check: the model's Simbody system built and one
 * derivative realised (T1 still, the model's own laws). */
static void simbody_alone(const hn_model *m)
{
    hn_dyn_params p = {.gravity_mps2 = 9.81,
                       .stiffness_scale = 1.0,
                       .stop_damping_factor = 1.0,
                       .dynamics = HN_DYNAMICS_SIMBODY};
    hn_dyn *d;
    if (hn_dyn_create(m, &p, &d) != HN_OK)
        die("hn_dyn_create");
    double y[HN_MAX_STATE] = {0}, yd[HN_MAX_STATE];
    y[0] = 0.05;
    if (hn_dyn_deriv(d, 0.0, y, yd) != 0)
        die("hn_dyn_deriv");
    hn_dyn_free(d);
}

/* One sequence of line l: each part's figures into f (in the hn_model_load
 * lines the model file's figures hold the check's, and the check's are 0). */
static void run_line(const char *path, const line *l, figures f[NPART])
{
    hn_model *m;
    hn_loadcase *lc;
    hn_input *in;
    hn_table_set_one_pass(l->one_pass);
    hn_dyn_check_set_one_realisation(l->one_realisation);
    hn_pages_warm_set(l->pages);
    memset(f, 0, NPART * sizeof *f);
    mark t0 = now();
    if (l->seq == SEQ_LOAD) {
        hn_model_set_chain_check(l->check);
        if (hn_model_load(path, &m) != HN_OK)
            die(path);
        f[PART_MODEL] = since(t0, now());
        hn_model_set_chain_check(HN_CHAIN_CHECK_QUICK);
    } else {
        if (hn_model_load_checked(path, HN_CHAIN_CHECK_NONE, &m) != HN_OK)
            die(path);
        mark t1 = now();
        f[PART_MODEL] = since(t0, t1);
        if (l->seq == SEQ_SIMBODY) {
            simbody_alone(m);
            f[PART_CHECK] = since(t1, now());
            hn_model_free(m);
            return;
        }
        if (hn_model_check_chain(m, l->check) != HN_OK)
            die("check");
        f[PART_CHECK] = since(t1, now());
    }
    mark t2 = now();
    if (!hn_model_default_loadcase(m) || hn_loadcase_load(hn_model_default_loadcase(m), &lc))
        die("load case");
    mark t3 = now();
    f[PART_LOADCASE] = since(t2, t3);
    if (hn_input_load(hn_loadcase_input_path(lc), &in) != HN_OK)
        die("input");
    f[PART_INPUT] = since(t3, now());
    hn_input_free(in);
    hn_loadcase_free(lc);
    hn_model_free(m);
}

/* The machine's price of a first-touched page, in a fresh process: of
 * memory (anonymous, written) and of a file in the page cache (read one
 * page per 64 kB, as a library's code is: the kernel maps the pages
 * around a fault with it), µs of CPU each. */
static void page_prices(double *anon_us, double *file_us)
{
    enum { PAGES = 256 };
    long page = sysconf(_SC_PAGESIZE);
    volatile char *a = mmap(NULL, (size_t)PAGES * page, PROT_READ | PROT_WRITE,
                            MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (a == MAP_FAILED)
        die("mmap");
    double c0 = cpu_s();
    for (int i = 0; i < PAGES; i++)
        a[(size_t)i * page] = 1;
    *anon_us = 1e6 * (cpu_s() - c0) / PAGES;
    int fd = open("/proc/self/exe", O_RDONLY);
    struct stat sb;
    if (fd < 0 || fstat(fd, &sb) != 0)
        die("/proc/self/exe");
    volatile const char *f = mmap(NULL, (size_t)sb.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (f == MAP_FAILED)
        die("mmap");
    long sum = 0, n = 0;
    c0 = cpu_s();
    for (off_t o = 0; o < sb.st_size; o += 65536, n++)
        sum += f[o];
    *file_us = 1e6 * (cpu_s() - c0) / (double)(n ? n : 1) + 0.0 * (double)sum;
    close(fd);
}

/* The child: one cold sequence of line k (or the page prices, k < 0),
 * printed as numbers. */
static int child(const char *path, int k)
{
    if (k < 0) {
        double anon, file;
        page_prices(&anon, &file);
        printf("%.6f %.6f 0 ", anon, file);
        for (int p = 1; p < NPART; p++)
            printf("0 0 0 ");
        printf("\n");
        return 0;
    }
    figures f[NPART];
    run_line(path, &LINES[k], f);
    for (int p = 0; p < NPART; p++)
        printf("%.6f %.6f %.0f ", f[p].wall, f[p].cpu, f[p].faults);
    printf("\n");
    return 0;
}

/* Spawn this program as the child of one cold sample; its figures into f
 * and its whole life (wall, ms) into *life. */
static void cold_sample(const char *self, const char *path, int k, figures f[NPART], double *life)
{
    int fd[2];
    if (pipe(fd) != 0)
        die("pipe");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
    char ktext[16];
    snprintf(ktext, sizeof ktext, "%d", k);
    char *argv[] = {(char *)self, "--child", (char *)path, ktext, NULL};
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
        f[p].wall = strtod(s, &s);
        f[p].cpu = strtod(s, &s);
        f[p].faults = strtod(s, &s);
    }
}

/* The median of n samples' figures, part by part. */
static void medians(figures *samples, int n, figures out[NPART])
{
    double *col = malloc(sizeof *col * (size_t)n);
    if (!col)
        die("out of memory");
    for (int p = 0; p < NPART; p++) {
        for (int k = 0; k < n; k++)
            col[k] = samples[(size_t)k * NPART + p].wall;
        out[p].wall = median(col, n);
        for (int k = 0; k < n; k++)
            col[k] = samples[(size_t)k * NPART + p].cpu;
        out[p].cpu = median(col, n);
        for (int k = 0; k < n; k++)
            col[k] = samples[(size_t)k * NPART + p].faults;
        out[p].faults = median(col, n);
    }
    free(col);
}

static void print_line(const char *what, const char *name, const figures f[NPART], double life)
{
    figures t = {0, 0, 0};
    printf("%-5s %-30s", what, name);
    for (int p = 0; p < NPART; p++) {
        printf(" %6.3f/%6.3f/%3.0f", f[p].wall, f[p].cpu, f[p].faults);
        t.wall += f[p].wall;
        t.cpu += f[p].cpu;
        t.faults += f[p].faults;
    }
    printf("  %6.3f/%6.3f/%3.0f", t.wall, t.cpu, t.faults);
    if (life > 0)
        printf("  %6.2f", life);
    printf("\n");
}

int main(int argc, char **argv)
{
    if (argc == 4 && !strcmp(argv[1], "--child"))
        return child(argv[2], atoi(argv[3]));
    bench_help(argc, argv,
               "usage: bench_load [MODEL.yaml] [SAMPLES] [REPEATS]   (from the source tree)\n");
    const char *path = argc > 1 ? argv[1] : "models/female35.yaml";
    int samples = argc > 2 ? (int)bench_count("bench_load", "SAMPLES", argv[2], 1, 1000) : 21,
        repeats = argc > 3 ? (int)bench_count("bench_load", "REPEATS", argv[3], 1, 1000) : 21;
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
    int n = samples > repeats ? samples : repeats;
    figures *s = malloc(sizeof *s * (size_t)n * NPART), m[NPART];
    double *lives = malloc(sizeof *lives * (size_t)n);
    if (!s || !lives)
        die("out of memory");
    printf("model %s; median of %d cold samples (each a fresh process) and of %d warm "
           "loads; load average %.2f (the machine is shared)\n",
           path, samples, repeats, load);
    for (int k = 0; k < samples; k++)
        cold_sample(argv[0], path, -1, s + (size_t)k * NPART, &lives[k]);
    medians(s, samples, m);
    printf("a fresh process's first touch of a page: memory %.2f us CPU, a file in the page "
           "cache (a library's code, 64 kB mapped a fault) %.2f us a fault\n",
           m[0].wall, m[0].cpu);
    printf("wall/CPU ms/page faults per part; the check's states: quick %d, full %d\n",
           hn_chain_check_states(HN_CHAIN_CHECK_QUICK), hn_chain_check_states(HN_CHAIN_CHECK_FULL));
    printf("%-5s %-30s", "", "sequence");
    for (int p = 0; p < NPART; p++)
        printf(" %17s", PART_NAME[p]);
    printf("  %17s  %6s\n", "total", "life");
    /* the lines' cold samples in turn, so that a change of the machine's
     * load during the run falls on every line alike */
    figures *all = malloc(sizeof *all * (size_t)samples * NLINE * NPART);
    double *all_lives = malloc(sizeof *all_lives * (size_t)samples * NLINE);
    if (!all || !all_lives)
        die("out of memory");
    for (int k = 0; k < samples; k++)
        for (int l = 0; l < NLINE; l++)
            cold_sample(argv[0], path, l, all + ((size_t)l * samples + k) * NPART,
                        &all_lives[(size_t)l * samples + k]);
    double check_cpu = NAN, load_cpu = NAN; /* the targets' figures, cold */
    for (int l = 0; l < NLINE; l++) {
        medians(all + (size_t)l * samples * NPART, samples, m);
        print_line("cold", LINES[l].name, m,
                   LINES[l].seq == SEQ_LOAD ? median(all_lives + (size_t)l * samples, samples) : 0);
        if (!strcmp(LINES[l].name, "parts, quick, all three"))
            check_cpu = m[1].cpu;
        if (!strcmp(LINES[l].name, "hn_model_load (quick)")) {
            load_cpu = 0.0;
            for (int p = 0; p < NPART; p++)
                load_cpu += m[p].cpu;
        }
    }
    bench_target("the Simbody check, quick, cold, CPU", check_cpu, 1, 1.0, "ms");
    bench_target("hn_model_load + load case + input, cold, CPU", load_cpu, 1, 2.0, "ms");
    free(all);
    free(all_lives);
    for (int l = 0; l < NLINE; l++) {
        for (int k = 0; k < repeats; k++)
            run_line(path, &LINES[l], s + (size_t)k * NPART);
        medians(s, repeats, m);
        print_line("warm", LINES[l].name, m, 0.0);
    }
    hn_table_set_one_pass(1);
    hn_dyn_check_set_one_realisation(1);
    hn_pages_warm_set(1);
    free(s);
    free(lives);
    return 0;
}
