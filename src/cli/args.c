/* args.c - the command line for file headers, output folders (see args.h). */
#include "args.h"
#include "base/base.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int hn_arg_suffix(const char *cmd, const char *opt, const char *path, const char *suffix,
                  int stdout_ok)
{
    size_t n = strlen(path), k = strlen(suffix);
    if ((n > k && !strcmp(path + n - k, suffix)) || (stdout_ok && hn_out_is_stdout(path)))
        return 1;
    fprintf(stderr, "headneck %s: %s %s: expected a file name ending in %s\n", cmd, opt, path,
            suffix);
    return 0;
}

char *hn_arg_command_line(int argc, char **argv) { return hn_command_line("headneck", argc, argv); }

static int is_dir(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISDIR(sb.st_mode);
}

/* The folders hn_arg_make_dirs made (parents first), for a failed command
 * to take back (hn_arg_unmake_dirs). */
#define MADE_MAX 32
static char made[MADE_MAX][PATH_MAX];
static volatile sig_atomic_t nmade; /* also read by the signal handler (main.c) */

void hn_arg_unmake_dirs(void)
{
    while (nmade > 0) {
        nmade = nmade - 1;
        rmdir(made[nmade]); /* only an empty one goes; async-signal-safe */
    }
}

int hn_arg_make_dirs(const char *cmd, const char *opt, const char *dir)
{
    char p[4096];
    if (snprintf(p, sizeof p, "%s", dir) >= (int)sizeof p) {
        fprintf(stderr, "headneck %s: %s %.60s...: the path is too long (%zu bytes; at most %zu)\n",
                cmd, opt, dir, strlen(dir), sizeof p - 1);
        return 0;
    }
    int err = 0;
    for (char *s = p + 1;; s++) {
        if (*s != '/' && *s != '\0')
            continue;
        char c = *s;
        *s = '\0';
        hn_tmp_sigmask m; /* no interrupt between making a folder and noting it */
        hn_tmp_signals_hold(&m);
        if (mkdir(p, 0777) == 0) {
            if (nmade < MADE_MAX && strlen(p) < PATH_MAX) {
                memcpy(made[nmade], p, strlen(p) + 1);
                nmade = nmade + 1;
            }
        } else if (errno != EEXIST) {
            err = errno;
        } else if (!is_dir(p)) {
            err = ENOTDIR;
        }
        hn_tmp_signals_release(&m);
        *s = c;
        if (err || c == '\0')
            break;
    }
    if (err) {
        fprintf(stderr, "headneck %s: %s %s: cannot create the folder: %s\n", cmd, opt, dir,
                strerror(err));
        return 0;
    }
    return 1;
}

int hn_arg_output_file(const char *cmd, const char *opt, const char *file)
{
    char dir[PATH_MAX];
    if (snprintf(dir, sizeof dir, "%s", file) >= (int)sizeof dir) { /* no folder of a cut path */
        fprintf(stderr, "headneck %s: %s %.60s...: the path is too long (%zu bytes; at most %zu)\n",
                cmd, opt, file, strlen(file), sizeof dir - 1);
        return 0;
    }
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir)
        *slash = '\0';
    else
        snprintf(dir, sizeof dir, "%s", slash ? "/" : ".");
    if (!hn_arg_make_dirs(cmd, opt, dir))
        return 0;
    if (access(dir, W_OK) != 0) {
        fprintf(stderr, "headneck %s: %s %s: cannot write in %s: %s\n", cmd, opt, file, dir,
                strerror(errno));
        return 0;
    }
    return 1;
}

int hn_arg_output_dir(const char *cmd, const char *opt, const char *dir)
{
    if (!hn_arg_make_dirs(cmd, opt, dir))
        return 0;
    if (access(dir, W_OK) != 0) {
        fprintf(stderr, "headneck %s: %s %s: cannot write there: %s\n", cmd, opt, dir,
                strerror(errno));
        return 0;
    }
    return 1;
}

/* ---- outputs against inputs ------------------------------------------------------- */

/* Where a path leads, for comparing two: its device and inode if it
 * exists, else its folder's real path and its name. */
typedef struct place {
    int exists;
    dev_t dev;
    ino_t ino;
    char canon[PATH_MAX + 256];
} place;

static void canonical(const char *path, char *out, size_t len, int depth)
{
    char real[PATH_MAX];
    if (realpath(path, real) || depth > 32) {
        snprintf(out, len, "%s", depth > 32 ? path : real);
        return;
    }
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    const char *name = slash ? path + (slash - dir) + 1 : path;
    if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == dir)
        snprintf(dir, sizeof dir, "/");
    else
        *slash = '\0';
    char folder[PATH_MAX + 256];
    canonical(dir, folder, sizeof folder, depth + 1);
    if (snprintf(out, len, "%s/%s", strcmp(folder, "/") ? folder : "", name) >= (int)len)
        snprintf(out, len, "%s", path); /* too long to resolve: compared as given */
}

static void place_of(const char *path, place *p)
{
    struct stat sb;
    p->exists = stat(path, &sb) == 0;
    p->dev = p->exists ? sb.st_dev : 0;
    p->ino = p->exists ? sb.st_ino : 0;
    canonical(path, p->canon, sizeof p->canon, 0);
}

static int same_file(const char *a, const char *b)
{
    static place pa, pb; /* large; the CLI checks on one thread */
    place_of(a, &pa);
    place_of(b, &pb);
    if (pa.exists || pb.exists)
        return pa.exists && pb.exists && pa.dev == pb.dev && pa.ino == pb.ino;
    return !strcmp(pa.canon, pb.canon);
}

int hn_arg_same_file(const char *a, const char *b) { return same_file(a, b); }

/* The folder of file output o (its target, file) exists (made first for
 * HN_ARG_FILE_MKDIR) and can be written in; else a message and 0. */
static int writable_folder(const char *cmd, const hn_arg_file *o, const char *file)
{
    if (o->kind == HN_ARG_FILE_MKDIR)
        return hn_arg_output_file(cmd, o->opt, file);
    char dir[PATH_MAX];
    if (snprintf(dir, sizeof dir, "%s", file) >= (int)sizeof dir) { /* never a cut folder */
        fprintf(stderr, "headneck %s: %s %.60s...: the path is too long (%zu bytes; at most %zu)\n",
                cmd, o->opt, file, strlen(file), sizeof dir - 1);
        return 0;
    }
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir)
        *slash = '\0';
    else
        snprintf(dir, sizeof dir, "%s", slash ? "/" : ".");
    if (access(dir, W_OK) != 0) {
        fprintf(stderr, "headneck %s: %s %s: cannot write in %s: %s\n", cmd, o->opt, o->path, dir,
                strerror(errno));
        return 0;
    }
    return 1;
}

/* Output o is input in: refused, 2. */
static int refuse_input(const char *cmd, const hn_arg_file *o, const hn_arg_file *in)
{
    fprintf(stderr,
            "headneck %s: %s %s is the same file as %s %s: an output never replaces an input; "
            "nothing was written\n",
            cmd, o->opt, o->path, in->opt, in->path);
    return 2;
}

/* Output i against the inputs and the outputs before it; 2 (message
 * printed) if it is one of them. */
static int check_identity(const char *cmd, const hn_arg_file *out, int i, const hn_arg_file *in,
                          int nin)
{
    const hn_arg_file *o = &out[i];
    for (int j = 0; j < nin; j++)
        if (in[j].path && same_file(o->path, in[j].path))
            return refuse_input(cmd, o, &in[j]);
    for (int k = 0; k < i; k++) {
        hn_out_target t;
        if (!out[k].path || out[k].kind == HN_ARG_FOLDER ||
            hn_out_resolve(out[k].path, &t) != HN_OK || t.kind == HN_OUT_DEVICE ||
            t.kind == HN_OUT_STREAM)
            continue;
        if (same_file(o->path, out[k].path)) {
            fprintf(stderr,
                    "headneck %s: %s %s and %s %s are the same file; give each output "
                    "its own\n",
                    cmd, out[k].opt, out[k].path, o->opt, o->path);
            return 2;
        }
    }
    return 0;
}

/* Standard output, or a device path that is a regular file after all
 * (/dev/fd/N, /proc/self/fd/N): the same file as an input? `filter IN - >>
 * IN` appended to its own input. 2 with a message, else 0. */
static int stream_is_input(const char *cmd, const hn_arg_file *o, const hn_arg_file *in, int nin)
{
    struct stat so, si;
    int got = hn_out_is_stdout(o->path) ? fstat(STDOUT_FILENO, &so) : stat(o->path, &so);
    if (got != 0 || !S_ISREG(so.st_mode))
        return 0;
    for (int j = 0; j < nin; j++)
        if (in[j].path && stat(in[j].path, &si) == 0 && si.st_dev == so.st_dev &&
            si.st_ino == so.st_ino)
            return refuse_input(cmd, o, &in[j]);
    return 0;
}

/* The folder that holds path (realpath), into dir; 0 if it cannot be had. */
static int parent_of(const char *path, char *dir)
{
    char copy[PATH_MAX];
    if (snprintf(copy, sizeof copy, "%s", path) >= (int)sizeof copy)
        return 0;
    char *slash = strrchr(copy, '/');
    const char *parent = !slash ? "." : slash == copy ? "/" : (*slash = '\0', copy);
    return realpath(parent, dir) != NULL;
}

/* A folder output (an output set) against the files beside it: an input
 * in it may be replaced by one of the set's files (seat-test wrote
 * NAME.csv over a pulse CSV of that name); a file output in it named as
 * the set's own files are (index.txt, manifest.json, *.png) is replaced
 * by them. 2 with a message, else 0. */
static int inside_folder(const char *cmd, const hn_arg_file *f, const hn_arg_file *out, int nout,
                         const hn_arg_file *in, int nin)
{
    char dir[PATH_MAX], at[PATH_MAX];
    for (int j = 0, there = realpath(f->path, dir) != NULL; there && j < nin; j++)
        if (in[j].path && strcmp(in[j].path, "-") && parent_of(in[j].path, at) &&
            !strcmp(at, dir)) {
            fprintf(stderr,
                    "headneck %s: %s %s is in %s %s, which the run writes as one output set: "
                    "its files may replace it; keep the inputs outside the folder\n",
                    cmd, in[j].opt, in[j].path, f->opt, f->path);
            return 2;
        }
    for (int k = 0; k < nout; k++) {
        const char *p = out[k].path, *base = p ? strrchr(p, '/') : NULL;
        base = base ? base + 1 : p;
        size_t l = base ? strlen(base) : 0;
        int own = base && (!strcmp(base, "index.txt") || !strcmp(base, HN_OUTSET_MANIFEST) ||
                           (l > 4 && !strcmp(base + l - 4, ".png")));
        char parent[PATH_MAX]; /* as written: the folder may not be there yet */
        int plen = base && base > p ? (int)(base - p - 1) : 0;
        snprintf(parent, sizeof parent, "%.*s", plen ? plen : 1,
                 plen               ? p
                 : base && base > p ? "/"
                                    : ".");
        if (out[k].kind != HN_ARG_FOLDER && own && same_file(parent, f->path)) {
            fprintf(stderr,
                    "headneck %s: %s %s is in %s %s under a name of that set's own files "
                    "(index.txt, manifest.json, the PNGs): give it another name or folder\n",
                    cmd, out[k].opt, p, f->opt, f->path);
            return 2;
        }
    }
    return 0;
}

int hn_arg_check_files(const char *cmd, const hn_arg_file *out, int nout, const hn_arg_file *in,
                       int nin)
{
    int nstdout = 0;
    for (int i = 0; i < nout; i++) {
        const hn_arg_file *o = &out[i];
        if (!o->path)
            continue;
        if (o->kind == HN_ARG_FOLDER) {
            if (!strcmp(o->path, "-")) {
                fprintf(stderr,
                        "headneck %s: %s -: standard output takes a single file; this is a "
                        "folder of files\n",
                        cmd, o->opt);
                return 2;
            }
            for (int k = 0; k < nout; k++) /* a folder that is another output's path */
                if (k != i && out[k].path && strcmp(out[k].path, "-") &&
                    same_file(o->path, out[k].path)) {
                    fprintf(stderr,
                            "headneck %s: %s %s and %s %s are the same path; give each output "
                            "its own\n",
                            cmd, out[k].opt, out[k].path, o->opt, o->path);
                    return 2;
                }
            if (inside_folder(cmd, o, out, nout, in, nin))
                return 2;
            continue;
        }
        hn_out_target t;
        if (hn_out_resolve(o->path, &t) != HN_OK) {
            fprintf(stderr, "headneck %s: %s %s\n", cmd, o->opt, hn_last_error());
            return 2;
        }
        if (hn_out_is_stdout(o->path) && ++nstdout > 1) {
            fprintf(stderr, "headneck %s: %s %s: a second output on standard output\n", cmd, o->opt,
                    o->path);
            return 2;
        }
        int rc = t.kind == HN_OUT_DEVICE || t.kind == HN_OUT_STREAM
                   ? stream_is_input(cmd, o, in, nin)
                   : check_identity(cmd, out, i, in, nin);
        if (rc)
            return rc;
    }
    for (int i = 0; i < nout; i++) {
        hn_out_target t;
        const hn_arg_file *o = &out[i];
        if (!o->path)
            continue;
        struct stat sb; /* a folder output that is a file cannot be one: bad usage */
        if (o->kind == HN_ARG_FOLDER && stat(o->path, &sb) == 0 && !S_ISDIR(sb.st_mode)) {
            fprintf(stderr, "headneck %s: %s %s: expected a folder; it is a file (left as it is)\n",
                    cmd, o->opt, o->path);
            return 2;
        }
        if (o->kind == HN_ARG_FOLDER ? !hn_arg_output_dir(cmd, o->opt, o->path)
                                     : hn_out_resolve(o->path, &t) == HN_OK &&
                                           (t.kind == HN_OUT_NEW || t.kind == HN_OUT_REPLACE) &&
                                           !writable_folder(cmd, o, t.file))
            return 1;
    }
    if (nstdout)
        hn_out_claim_stdout();
    return 0;
}

/* Every word of argv (and the value of an --opt=value word) that names an
 * existing regular file and is not one of the outputs' own strings. */
static int argv_inputs(int argc, char **argv, const hn_arg_file *out, int nout, hn_arg_file *in,
                       int max)
{
    int n = 0;
    for (int i = 1; i < argc && n < max; i++)
        for (int v = 0; v < 2 && n < max; v++) {
            const char *eq = strchr(argv[i], '=');
            const char *w = v == 0 ? argv[i] : argv[i][0] == '-' && eq ? eq + 1 : NULL;
            int output = 0;
            for (int k = 0; k < nout; k++)
                output |= w == out[k].path;
            struct stat sb;
            if (w && !output && stat(w, &sb) == 0 && S_ISREG(sb.st_mode))
                in[n++] = (hn_arg_file){"the input", w, 0};
        }
    return n;
}

int hn_arg_check_with_argv(const char *cmd, int argc, char **argv, const hn_arg_file *out, int nout,
                           const hn_arg_file *extra, int nextra)
{
    hn_arg_file *in = calloc((size_t)argc * 2 + (size_t)nextra + 1, sizeof *in);
    if (!in) {
        fprintf(stderr, "headneck %s: out of memory\n", cmd);
        return 1;
    }
    int n = argv_inputs(argc, argv, out, nout, in, 2 * argc);
    for (int k = 0; k < nextra; k++)
        in[n++] = extra[k];
    int rc = hn_arg_check_files(cmd, out, nout, in, n);
    free(in);
    return rc;
}

int hn_arg_document_set(const char *cmd, int argc, char **argv, const char *pdf, const char *json,
                        const char *png_dir, hn_outset **set, char *json_staged, size_t len)
{
    *set = NULL;
    hn_arg_file out[] = {{"--out", pdf, HN_ARG_FILE_MKDIR},
                         {"--json", json, HN_ARG_FILE_MKDIR},
                         {"--png-dir", png_dir, HN_ARG_FOLDER}};
    hn_arg_file *in = calloc((size_t)argc * 2 + 1, sizeof *in);
    char *command = hn_arg_command_line(argc, argv);
    int rc = in && command ? 0 : 1;
    if (rc)
        fprintf(stderr, "headneck %s: out of memory\n", cmd);
    if (rc == 0)
        rc = hn_arg_check_files(cmd, out, 3, in, argv_inputs(argc, argv, out, 3, in, 2 * argc));
    hn_status st = HN_OK;
    if (rc == 0 && ((st = hn_outset_begin(png_dir, command, set)) != HN_OK ||
                    (json && (st = hn_outset_extra(*set, json, json_staged, len)) != HN_OK))) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        hn_outset_abort(*set);
        *set = NULL;
        rc = st == HN_ERR_ARG ? 2 : 1; /* another command's folder: bad usage */
    }
    free(in);
    free(command);
    return rc;
}
