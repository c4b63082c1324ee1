/*
 * test_cli_outputs.c - how the commands write (docs/formats.md "How outputs
 * are written", "Output sets"), from the outside, each reproduction of
 * issue 20's rows 1, 2 and 5 as a user would type it:
 *   - a device target stays a device and is written (a null device node made
 *     here with mknod: a failing test can only replace its own node; the
 *     real /dev/null is only looked at), a FIFO gets the bytes, '--out -'
 *     gives the CSV on stdout, folders and sockets are refused, a link is
 *     written through, planted links at the old temporary names are not
 *     followed;
 *   - an output that is an input is refused before anything runs, the
 *     input byte for byte as it was;
 *   - concurrent validates into one folder: one holds the lock at a time,
 *     the others are refused, and the folder's files are all one run's, as
 *     its manifest says; an interrupted validate leaves the earlier set as
 *     it was, byte for byte.
 */
#define _GNU_SOURCE
#include "testutil.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "base/base.h"

static char *const dir = hn_test_dir; /* testutil.h */
static char out[64 * 1024];

#define SIM "simulate models/female35.yaml --case 3 --duration-ms 30 --quiet"
#define SIM_LOUD "simulate models/female35.yaml --case 3 --duration-ms 30" /* says "simulated" */

static void path_of(char *p, size_t len, const char *name) { snprintf(p, len, "%s/%s", dir, name); }

/* Start a shell command in the background, its stdout and stderr into the
 * file log; its pid. */
static pid_t start(const char *log, const char *cmd)
{
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        dup2(fd, 1);
        dup2(fd, 2);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    return pid;
}

/* Its exit code, 128 + the signal that ended it. */
static int finish(pid_t pid)
{
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

static void expect_same_file(const char *a, const char *b)
{
    char *x = hn_test_slurp(a), *y = hn_test_slurp(b);
    if (strcmp(x, y))
        fail_msg("%s and %s differ", a, b);
    free(x);
    free(y);
}

/* ---- row 1: what the output path is ------------------------------------------------ */

static void test_device_and_fifo_targets(void **state)
{
    (void)state;
    struct stat null_before, null_after;
    assert_int_equal(stat("/dev/null", &null_before), 0); /* only looked at */
    char ref[512], node[512], fifo[512], got[512];
    path_of(ref, sizeof ref, "ref.csv");
    assert_int_equal(hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, ref), 0);
    /* the null device, as a node of our own: written, still the device */
    path_of(node, sizeof node, "null");
    if (mknod(node, S_IFCHR | 0666, makedev(1, 3)) == 0) {
        struct stat before, after;
        assert_int_equal(stat(node, &before), 0);
        int rc = hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, node);
        if (rc != 0)
            fail_msg("--out %s: exit %d: %s", node, rc, out);
        assert_int_equal(lstat(node, &after), 0);
        assert_true(S_ISCHR(after.st_mode) && after.st_rdev == before.st_rdev &&
                    after.st_ino == before.st_ino);
        unlink(node);
    } else
        print_message("  mknod: %s: the device node check is skipped\n", strerror(errno));
    /* a FIFO with a reader: it gets exactly the CSV, and stays a FIFO */
    path_of(fifo, sizeof fifo, "pipe");
    path_of(got, sizeof got, "from_pipe.csv");
    assert_int_equal(mkfifo(fifo, 0666), 0);
    char cmd[1200], log[512];
    snprintf(cmd, sizeof cmd, "cat '%s' > '%s'", fifo, got);
    path_of(log, sizeof log, "cat.log");
    pid_t reader = start(log, cmd);
    assert_int_equal(hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, fifo), 0);
    assert_int_equal(finish(reader), 0);
    expect_same_file(ref, got);
    struct stat sb;
    assert_int_equal(lstat(fifo, &sb), 0);
    assert_true(S_ISFIFO(sb.st_mode));
    unlink(fifo);
    assert_int_equal(stat("/dev/null", &null_after), 0);
    assert_true(S_ISCHR(null_after.st_mode) && null_after.st_rdev == null_before.st_rdev &&
                null_after.st_ino == null_before.st_ino);
}

static void test_out_dash_is_standard_output(void **state)
{
    (void)state;
    char ref[512], so[512], filtered[512], err[512];
    path_of(ref, sizeof ref, "ref.csv");
    path_of(so, sizeof so, "stdout.csv");
    path_of(err, sizeof err, "stderr.txt");
    assert_int_equal(hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, ref), 0);
    /* the CSV alone on stdout; the summary on stderr */
    int rc = hn_test_run(out, sizeof out,
                         "%s simulate models/female35.yaml --case 3 --duration-ms 30 --out - "
                         "> %s 2> %s",
                         HN_CLI, so, err);
    assert_int_equal(rc, 0);
    expect_same_file(ref, so);
    char *e = hn_test_slurp(err);
    assert_non_null(strstr(e, "wrote standard output"));
    free(e);
    /* another command's single file, and a report printed beside it goes to stderr */
    path_of(filtered, sizeof filtered, "filtered.csv");
    assert_int_equal(
        hn_test_run(out, sizeof out, "%s filter --cfc 60 %s - > %s", HN_CLI, ref, filtered), 0);
    char *f = hn_test_slurp(filtered);
    assert_int_equal(strncmp(f, "# headneck ", 11), 0); /* the simulation's comments first */
    assert_non_null(strstr(f, "\n# CFC 60 filtered"));
    free(f);
    char json[512];
    path_of(json, sizeof json, "score.json");
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s score --sim %s/case3.csv --corridors "
                                 "models/corridors/jari_synthetic_corridors.csv --T-ms 20 "
                                 "--json - > %s 2>/dev/null",
                                 HN_CLI, dir, json),
                     1); /* no such simulation: nothing on stdout */
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s score --sim %s --corridors "
                                 "models/corridors/jari_synthetic_corridors.csv "
                                 "--T-ms 20 --json - > %s 2>/dev/null",
                                 HN_CLI, ref, json),
                     0);
    char *j = hn_test_slurp(json);
    assert_int_equal(j[0], '{'); /* the JSON alone: the score table went to stderr */
    /* the run it scored, from the simulation's header */
    assert_non_null(strstr(j, "\"model\": \"female35\", \"model_file\": \"models/female35.yaml\", "
                              "\"case\": \"3\", \"loadcase\": "));
    free(j);
    /* a folder of files cannot go to stdout; nor can two outputs */
    const struct {
        const char *args, *msg;
    } refused[] = {
        {"validate models/female35.yaml --case 3 --out -", "standard output takes a single file"},
        {"export-mme REF --out -", "standard output takes a single file"},
        {"simulate models/female35.yaml --case 3 --out - --format iso-mme", "not standard output"},
        {"scale-corridors models/loadcases/stemper2004_passive.yaml --from-stature-cm 170 "
         "--from-mass-kg 65 --from-source a --to-stature-cm 160 --to-mass-kg 50 --to-source b "
         "--out-corridors - --out-input REF --out-loadcase REF.yaml",
         "--out-corridors -: the new load case names this file"},
    };
    for (size_t i = 0; i < sizeof refused / sizeof *refused; i++) {
        char args[1200];
        snprintf(args, sizeof args, "%s", refused[i].args);
        for (char *r = strstr(args, "REF"); r; r = strstr(r + strlen(ref), "REF")) {
            char rest[600]; /* every REF: the test folder's, never the working folder */
            snprintf(rest, sizeof rest, "%s", r + 3);
            snprintf(r, sizeof args - (size_t)(r - args), "%s%s", ref, rest);
        }
        rc = hn_test_run(out, sizeof out, "%s %s", HN_CLI, args);
        if (rc != 2 || !strstr(out, refused[i].msg))
            fail_msg("'%s': exit %d, expected 2 and '%s' in: %s", args, rc, refused[i].msg, out);
    }
    /* a model written to stdout names its files absolutely: no folder to be
     * relative to, so it runs wherever the redirection put it */
    char sub[512], piped[600];
    path_of(sub, sizeof sub, "elsewhere");
    snprintf(piped, sizeof piped, "%s/piped.yaml", sub);
    rc = hn_test_run(out, sizeof out,
                     "mkdir -p %s && %s scale models/male50.yaml --stature-cm 160 --mass-kg 50 "
                     "--out - > %s && %s simulate %s --case 3 --duration-ms 5 --out %s/p.csv",
                     sub, HN_CLI, piped, HN_CLI, piped, sub);
    if (rc != 0)
        fail_msg("exit %d: %s", rc, out);
    char *y = hn_test_slurp(piped);
    assert_non_null(strstr(y, "default_loadcase: /"));
    assert_int_equal(strncmp(y, "# male50_to_160cm_50kg - male50 scaled", 38), 0);
    free(y);
}

static void test_refused_targets_and_links(void **state)
{
    (void)state;
    char folder[512], sock[512], dangling[512], real[512], link[512], ref[512];
    path_of(ref, sizeof ref, "ref.csv");
    path_of(folder, sizeof folder, "a_folder");
    assert_int_equal(mkdir(folder, 0777), 0);
    path_of(sock, sizeof sock, "a_socket");
    int s = socket(AF_UNIX, SOCK_STREAM, 0);
    struct sockaddr_un sa = {.sun_family = AF_UNIX};
    assert_true(snprintf(sa.sun_path, sizeof sa.sun_path, "%s", sock) < (int)sizeof sa.sun_path);
    assert_int_equal(bind(s, (struct sockaddr *)&sa, sizeof sa), 0);
    path_of(dangling, sizeof dangling, "dangling.csv");
    assert_int_equal(symlink("not_there/x.csv", dangling), 0);
    char kept[512]; /* a file made read-only to keep it: it was renamed over */
    path_of(kept, sizeof kept, "kept.csv");
    hn_test_write(kept, "keep me\n");
    assert_int_equal(chmod(kept, 0444), 0);
    const struct {
        const char *path, *msg;
    } cases[] = {
        {folder, "a folder"},
        {sock, "a socket"},
        {dangling, "which does not exist"},
        {kept, "a read-only file (mode 0444): not replaced"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        struct stat before, after;
        assert_int_equal(lstat(cases[i].path, &before), 0);
        int rc = hn_test_run(out, sizeof out, "%s " SIM_LOUD " --out %s", HN_CLI, cases[i].path);
        if (rc != 2 || !strstr(out, cases[i].path) || !strstr(out, cases[i].msg))
            fail_msg("--out %s: exit %d, expected 2 naming it as %s: %s", cases[i].path, rc,
                     cases[i].msg, out);
        assert_null(strstr(out, "simulated")); /* refused before the run */
        assert_int_equal(lstat(cases[i].path, &after), 0);
        assert_true(after.st_ino == before.st_ino && after.st_mode == before.st_mode);
    }
    assert_int_equal(hn_test_dir_count(folder), 0);
    char never[512];
    path_of(never, sizeof never, "not_there");
    assert_false(hn_test_exists(never));
    /* simulate --format iso-mme says why (it said "--out must be a file") */
    int rk = hn_test_run(out, sizeof out, "%s " SIM " --format iso-mme --out %s", HN_CLI, kept);
    if (rk != 2 || !strstr(out, "a read-only file (mode 0444): not replaced"))
        fail_msg("--format iso-mme --out a read-only file: exit %d: %s", rk, out);
    char *k = hn_test_slurp(kept);
    assert_string_equal(k, "keep me\n");
    free(k);
    close(s);
    unlink(sock);
    unlink(dangling);
    unlink(kept);
    /* a link to a file: written through, the link kept */
    path_of(real, sizeof real, "a_folder/real.csv");
    hn_test_write(real, "old\n");
    path_of(link, sizeof link, "link.csv");
    assert_int_equal(symlink(real, link), 0);
    assert_int_equal(hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, link), 0);
    struct stat sb;
    assert_int_equal(lstat(link, &sb), 0);
    assert_true(S_ISLNK(sb.st_mode));
    expect_same_file(ref, real);
    assert_int_equal(hn_test_dir_count(folder), 1); /* real.csv, no temporary */
    unlink(link);
    unlink(real);
    rmdir(folder);
}

/* The temporary names the writers used to take (OUT.tmp, OUT.<pid>.tmp)
 * with links planted at them: not one is followed, and no temporary stays. */
static void test_planted_links_are_not_followed(void **state)
{
    (void)state;
    char sub[512], victim[512], target[600], planted[700], yaml[600];
    path_of(sub, sizeof sub, "planted");
    assert_int_equal(mkdir(sub, 0777), 0);
    path_of(victim, sizeof victim, "victim.txt");
    hn_test_write(victim, "keep me\n");
    snprintf(target, sizeof target, "%s/out.csv", sub);
    snprintf(yaml, sizeof yaml, "%s/scaled.yaml", sub);
    int n = 0;
    for (const char *t = target; t; t = t == target ? yaml : NULL) {
        snprintf(planted, sizeof planted, "%s.tmp", t);
        assert_int_equal(symlink(victim, planted), 0);
        n++;
        for (long pid = getpid() + 1; pid < getpid() + 200; pid++, n++) { /* the next pids */
            snprintf(planted, sizeof planted, "%s.%ld.tmp", t, pid);
            assert_int_equal(symlink(victim, planted), 0);
        }
    }
    assert_int_equal(hn_test_run(out, sizeof out, "%s " SIM " --out %s", HN_CLI, target), 0);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "%s scale models/male50.yaml --stature-cm 160 --mass-kg 50 "
                                 "--quiet --out %s",
                                 HN_CLI, yaml),
                     0);
    char *v = hn_test_slurp(victim);
    assert_string_equal(v, "keep me\n");
    free(v);
    assert_int_equal(hn_test_dir_count(sub), n + 2); /* the links, out.csv, scaled.yaml */
    hn_test_rmdir(sub);
    unlink(victim);
}

/* ---- row 2: an output that is an input ------------------------------------------------ */

/* Inputs no check saw: a swept load case's input (a loadcase column's),
 * standard output appended to the input, a measured ISO-MME test in a run's
 * folder, and a file output named as a PNG set's own files; each refused,
 * the file as it was. */
static void test_unchecked_inputs_are_refused(void **state)
{
    (void)state;
    char m[512], in[700], *before, *after;
    path_of(m, sizeof m, "mcopy");
    assert_int_equal(hn_test_run(out, sizeof out, "cp -r models %s", m), 0);
    snprintf(in, sizeof in, "%s/inputs/stemper2004_t1.csv", m);
    before = hn_test_slurp(in);
    int rc = hn_test_run(out, sizeof out,
                         "%s sweep %s/female35.yaml --case 3 --duration-ms 20 --grid "
                         "'loadcase=%s/loadcases/jari_synthetic.yaml,%s/loadcases/"
                         "stemper2004_passive.yaml' --out %s --quiet",
                         HN_CLI, m, m, m, in);
    if (rc != 2 || !strstr(out, "is the same file as a load case's input"))
        fail_msg("sweep over a swept load case's input: exit %d: %s", rc, out);
    after = hn_test_slurp(in);
    assert_string_equal(after, before);
    free(after);
    /* filter IN - >> IN appended to its own input */
    rc = hn_test_run(out, sizeof out, "%s filter --cfc 60 %s - >> %s", HN_CLI, in, in);
    if (rc != 2 || !strstr(out, "is the same file as"))
        fail_msg("filter onto its input through standard output: exit %d: %s", rc, out);
    after = hn_test_slurp(in);
    assert_string_equal(after, before);
    free(after), free(before);
    /* validate --format iso-mme over a measured test of its case's number */
    char v[512], mme[700];
    path_of(v, sizeof v, "measured");
    snprintf(mme, sizeof mme, "%s/case3_mme/case3.mme", v);
    assert_int_equal(hn_test_run(out, sizeof out,
                                 "mkdir -p %s/case3_mme/Channel && echo measured > %s && echo 1 > "
                                 "%s/case3_mme/Channel/case3.001 && echo chn > "
                                 "%s/case3_mme/Channel/case3.chn",
                                 v, mme, v, v),
                     0);
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --case 3 --out %s --format iso-mme --quiet",
                     HN_CLI, v);
    if (rc == 0 || !strstr(out, "holds test case3, not written by headneck"))
        fail_msg("validate over a measured test: exit %d: %s", rc, out);
    char *kept = hn_test_slurp(mme);
    assert_string_equal(kept, "measured\n");
    free(kept);
    /* a file output named as its PNG set's index.txt, in that folder */
    char png[512];
    path_of(png, sizeof png, "sens_png");
    rc = hn_test_run(out, sizeof out,
                     "%s sensitivity models/female35.yaml --loadcase "
                     "models/loadcases/stemper2004_passive.yaml --param "
                     "stiffness.stop_torque_Nm=3:8 --samples 2 --out %s/index.txt --report "
                     "%s.pdf --png-dir %s",
                     HN_CLI, png, png, png);
    if (rc != 2 || !strstr(out, "under a name of that set's own files"))
        fail_msg("an output named as the set's index.txt: exit %d: %s", rc, out);
}

static void test_output_that_is_an_input_is_refused(void **state)
{
    (void)state;
    char m[512], hard[512], soft[512], in[512], c[600], v[512], ref[512];
    path_of(m, sizeof m, "model.yaml");
    assert_int_equal(hn_test_run(out, sizeof out, "cp models/female35.yaml %s", m), 0);
    path_of(hard, sizeof hard, "model_hard.yaml");
    assert_int_equal(link(m, hard), 0);
    path_of(soft, sizeof soft, "model_soft.yaml");
    assert_int_equal(symlink(m, soft), 0);
    char *before = hn_test_tree(dir);
    const char *lc = "--loadcase models/loadcases/jari_synthetic.yaml";
    const char *outs[] = {m, hard, soft, NULL};
    char dotted[600];
    snprintf(dotted, sizeof dotted, "%s/./a/../model.yaml", dir);
    path_of(ref, sizeof ref, "a");
    assert_int_equal(mkdir(ref, 0777), 0);
    for (int i = 0; i < 4; i++) {
        const char *o = outs[i] ? outs[i] : dotted;
        int rc = hn_test_run(out, sizeof out, "%s simulate %s --case 3 %s --quiet --out %s", HN_CLI,
                             m, lc, o);
        if (rc != 2 || !strstr(out, "is the same file as the model") || !strstr(out, o) ||
            !strstr(out, m))
            fail_msg("--out %s: exit %d, expected 2 naming both: %s", o, rc, out);
    }
    rmdir(ref);
    char *after = hn_test_tree(dir);
    assert_string_equal(after, before); /* the model untouched, nothing else written */
    free(after);
    free(before);
    /* the input CSV, through a relative spelling */
    path_of(in, sizeof in, "input.csv");
    assert_int_equal(hn_test_run(out, sizeof out, "cp models/inputs/jari_synthetic_t1.csv %s", in),
                     0);
    char *in_before = hn_test_slurp(in);
    int rc = hn_test_run(out, sizeof out,
                         "cd %s && %s simulate %s/models/female35.yaml --case 3 --input input.csv "
                         "--out ./input.csv",
                         dir, HN_CLI, HN_SOURCE_DIR);
    if (rc != 2 || !strstr(out, "the same file as the input"))
        fail_msg("--out ./input.csv: exit %d: %s", rc, out);
    /* filter IN IN, and IN through a link */
    rc = hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, in, in);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "is the same file as IN.csv"));
    char in_link[512];
    path_of(in_link, sizeof in_link, "input_link.csv");
    assert_int_equal(symlink(in, in_link), 0);
    rc = hn_test_run(out, sizeof out, "%s filter --cfc 60 %s %s", HN_CLI, in, in_link);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, in_link));
    char *in_after = hn_test_slurp(in);
    assert_string_equal(in_after, in_before);
    free(in_after);
    free(in_before);
    /* validate: a corridor file among the files the set would replace */
    path_of(v, sizeof v, "vdir");
    assert_int_equal(mkdir(v, 0777), 0);
    snprintf(c, sizeof c, "%s/case3.csv", v);
    assert_int_equal(
        hn_test_run(out, sizeof out, "cp models/corridors/jari_synthetic_corridors.csv %s", c), 0);
    char *c_before = hn_test_slurp(c);
    rc = hn_test_run(out, sizeof out,
                     "%s validate models/female35.yaml --case 3 --corridors %s --out %s", HN_CLI, c,
                     v);
    /* refused as an input inside the output set's folder (hn_arg_check_files,
     * for every command), before validate's own list of the names it writes */
    if (rc != 2 || !strstr(out, "the corridors") ||
        !strstr(out, "which the run writes as one output set"))
        fail_msg("validate over its corridors: exit %d: %s", rc, out);
    char *c_after = hn_test_slurp(c);
    assert_string_equal(c_after, c_before);
    free(c_after);
    free(c_before);
    assert_int_equal(hn_test_dir_count(v), 1); /* no manifest, no lock */
    /* scale over its source */
    rc = hn_test_run(out, sizeof out, "%s scale %s --stature-cm 160 --mass-kg 50 --out %s", HN_CLI,
                     m, hard);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "is the same file as SOURCE.yaml"));
    /* a folder output on another output's path: refused before any run, no folder made */
    char pdf[600];
    snprintf(pdf, sizeof pdf, "%s/twice.pdf", dir);
    rc = hn_test_run(out, sizeof out,
                     "%s report models/female35.yaml --case 3 --out %s --png-dir %s", HN_CLI, pdf,
                     pdf);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(out, "are the same path; give each output its own"));
    assert_false(hn_test_exists(pdf));
}

/* ---- row 5: output sets ---------------------------------------------------------------- */

/* The --duration-ms of the command line in a manifest. */
static double manifest_duration(const char *d)
{
    char p[600];
    snprintf(p, sizeof p, "%s/manifest.json", d);
    char *m = hn_test_slurp(p);
    const char *k = strstr(m, "--duration-ms ");
    double v = k ? atof(k + 14) : -1;
    free(m);
    return v;
}

/* Every file the manifest lists has the size it gives; their count. */
static int check_manifest_sizes(const char *d)
{
    char p[600];
    snprintf(p, sizeof p, "%s/manifest.json", d);
    char *m = hn_test_slurp(p);
    int n = 0;
    for (const char *q = m; (q = strstr(q, "{\"name\": \"")); n++) {
        q += 10;
        char name[256], f[900];
        long long bytes = -1;
        int len = (int)strcspn(q, "\"");
        snprintf(name, sizeof name, "%.*s", len, q);
        const char *b = strstr(q, "\"bytes\": ");
        assert_non_null(b);
        bytes = atoll(b + 9);
        snprintf(f, sizeof f, "%s/%s", d, name);
        struct stat sb;
        if (stat(f, &sb) != 0 || (long long)sb.st_size != bytes)
            fail_msg("%s: %lld bytes, the manifest says %lld", f, (long long)sb.st_size, bytes);
    }
    free(m);
    return n;
}

/* The last time_ms of a simulation CSV. */
static double last_time(const char *csv)
{
    char *t = hn_test_slurp(csv);
    size_t n = strlen(t);
    while (n > 0 && t[n - 1] == '\n')
        t[--n] = '\0';
    const char *line = strrchr(t, '\n');
    double v = line ? atof(line + 1) : -1;
    free(t);
    return v;
}

static void test_concurrent_validates_leave_one_run(void **state)
{
    (void)state;
    char same[512];
    path_of(same, sizeof same, "same");
    const int durations[4] = {170, 190, 210, 230};
    pid_t pid[4];
    char log[4][512];
    for (int k = 0; k < 4; k++) {
        char cmd[1200];
        snprintf(cmd, sizeof cmd,
                 "%s validate models/female35.yaml --all --duration-ms %d --T-ms 150 --out %s",
                 HN_CLI, durations[k], same);
        snprintf(log[k], sizeof log[k], "%s/validate%d.log", dir, k);
        pid[k] = start(log[k], cmd);
    }
    int won = 0, refused = 0;
    for (int k = 0; k < 4; k++) {
        int rc = finish(pid[k]);
        char *l = hn_test_slurp(log[k]);
        if (rc == 0)
            won++;
        else if (rc == 1 && strstr(l, "another run is writing this folder") &&
                 strstr(l, "/.headneck.lock is held by pid ") && strstr(l, ": headneck validate"))
            refused++;
        else
            fail_msg("validate %d: exit %d:\n%s", k, rc, l);
        free(l);
    }
    print_message("  4 validates at once: %d wrote the set, %d refused by the lock\n", won,
                  refused);
    assert_true(won >= 1);
    /* every file is the one run's the manifest names */
    double d = manifest_duration(same);
    assert_true(d == 170 || d == 190 || d == 210 || d == 230);
    assert_int_equal(check_manifest_sizes(same), 11); /* 5 x 2 CSVs and scores.json */
    for (int c = 1; c <= 5; c++) {
        char csv[600];
        snprintf(csv, sizeof csv, "%s/case%d.csv", same, c);
        assert_near(last_time(csv), d, 1e-9);
        snprintf(csv, sizeof csv, "%s/case%d_errors.csv", same, c);
        assert_true(last_time(csv) <= d);
    }
    assert_int_equal(hn_test_dir_count(same), 12); /* no staging folder, lock or temporary */
    /* a writer holding the lock refuses the next one, deterministically */
    hn_outset *held;
    assert_int_equal(hn_outset_begin(same, "headneck validate (the test holds it)", &held), HN_OK);
    char *before = hn_test_tree(same);
    int rc = hn_test_run(out, sizeof out, "%s validate models/female35.yaml --case 3 --out %s",
                         HN_CLI, same);
    char want[128];
    snprintf(want, sizeof want, "held by pid %ld: headneck validate (the test holds it)",
             (long)getpid());
    if (rc != 1 || !strstr(out, want))
        fail_msg("exit %d, expected 1 and '%s': %s", rc, want, out);
    assert_null(strstr(out, "simulated")); /* refused before the runs */
    char *after = hn_test_tree(same);
    assert_string_equal(after, before);
    free(after);
    free(before);
    hn_outset_abort(held);
}

/* SIGINT to validate, early and while it stages its files: the earlier
 * complete set and its manifest stay byte for byte, nothing new stays. */
static void test_interrupted_validate_leaves_the_earlier_set(void **state)
{
    (void)state;
    char d[512], log[512], cmd[1200];
    path_of(d, sizeof d, "interrupted");
    int rc = hn_test_run(out, sizeof out,
                         "%s validate models/female35.yaml --all --quiet --out %s > /dev/null",
                         HN_CLI, d);
    assert_int_equal(rc, 0);
    char *before = hn_test_tree(d);
    path_of(log, sizeof log, "interrupted.log");
    snprintf(
        cmd, sizeof cmd,
        "exec %s validate models/female35.yaml --all --dynamics simbody --duration-ms 240 --T-ms 150 "
        "--out %s",
        HN_CLI, d);
    for (int when = 0; when < 2; when++) {
        pid_t pid = start(log, cmd);
        if (when == 0) { /* after 0.1 s */
            struct timespec ts = {0, 100 * 1000 * 1000};
            nanosleep(&ts, NULL);
        } else { /* once it stages its files */
            int staged = 0;
            for (int i = 0; i < 60000 && !staged; i++) {
                DIR *dp = opendir(d);
                struct dirent *e;
                while (dp && (e = readdir(dp)))
                    staged |= !strncmp(e->d_name, HN_OUTSET_STAGING, strlen(HN_OUTSET_STAGING));
                if (dp)
                    closedir(dp);
                struct timespec ts = {0, 1000 * 1000};
                nanosleep(&ts, NULL);
            }
            assert_true(staged);
        }
        kill(pid, SIGINT);
        rc = finish(pid);
        if (rc != 130)
            fail_msg("interrupt %d: exit %d (expected 130):\n%s", when, rc, hn_test_slurp(log));
        char *after = hn_test_tree(d);
        if (strcmp(after, before))
            fail_msg("interrupt %d changed the folder:\nbefore:\n%s\nafter:\n%s", when, before,
                     after);
        free(after);
    }
    free(before);
    /* into folders it made (new/a/b): an interrupt takes them back, as a
     * failed run does, once they are empty */
    char made[600], top[512];
    path_of(top, sizeof top, "new");
    snprintf(made, sizeof made, "%s/a/b", top);
    snprintf(cmd, sizeof cmd, "exec %s validate models/female35.yaml --all --out %s", HN_CLI, made);
    pid_t pid = start(log, cmd);
    for (int i = 0; i < 10000 && !hn_test_exists(made); i++) {
        struct timespec ts = {0, 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    assert_true(hn_test_exists(made));
    kill(pid, SIGTERM);
    rc = finish(pid);
    if (rc != 143)
        fail_msg("SIGTERM: exit %d (expected 143):\n%s", rc, hn_test_slurp(log));
    assert_false(hn_test_exists(top));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_device_and_fifo_targets),
        cmocka_unit_test(test_out_dash_is_standard_output),
        cmocka_unit_test(test_refused_targets_and_links),
        cmocka_unit_test(test_planted_links_are_not_followed),
        cmocka_unit_test(test_output_that_is_an_input_is_refused),
        cmocka_unit_test(test_unchecked_inputs_are_refused),
        cmocka_unit_test(test_concurrent_validates_leave_one_run),
        cmocka_unit_test(test_interrupted_validate_leaves_the_earlier_set),
    };
    return cmocka_run_group_tests(tests, hn_test_dir_setup, hn_test_dir_teardown);
}
