/*
 * test_layout.c - the layout holds what src/README.md says: includes run one
 * way along base <- numerics, io <- model <- assess <- studies <- reports,
 * plugin <- cli; the model's private headers stay inside src/model/; and
 * every output channel's name is a string literal in the channel table only
 * (model/channels.h; io/csv.h for the columns inputs share).
 */
#include "testutil.h"
#include "model/channels.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct layer {
    const char *dir;  /* from the source root */
    const char *name; /* as includes write it */
    int rank;
} layer;

static const layer LAYERS[] = {
    {"src/base", "base", 0},   {"src/numerics", "numerics", 1}, {"src/io", "io", 1},
    {"src/model", "model", 2}, {"src/assess", "assess", 3},     {"src/studies", "studies", 4},
    {"reports", "reports", 5}, {"plugin", "plugin", 5},         {"src/cli", "cli", 6},
};
#define NLAYER ((int)(sizeof LAYERS / sizeof LAYERS[0]))

static const char *const PRIVATE[] = {"model/internal.h", "model/input.h", "model/dynamics.h",
                                      "model/chain.h",    "model/ode.h",   "model/solver.h"};

static const layer *layer_named(const char *name, size_t n)
{
    for (int k = 0; k < NLAYER; k++)
        if (strlen(LAYERS[k].name) == n && !strncmp(LAYERS[k].name, name, n))
            return &LAYERS[k];
    return NULL;
}

static int is_source(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot && (!strcmp(dot, ".c") || !strcmp(dot, ".h") || !strcmp(dot, ".cpp"));
}

/* ---- includes ------------------------------------------------------------------ */

static int violations;

static void check_includes(const layer *own, const char *path, const char *text)
{
    for (const char *p = text; (p = strstr(p, "#include \"")) != NULL; p++) {
        const char *q = p + 10, *end = strchr(q, '"'), *slash = strchr(q, '/');
        if (!end)
            break;
        char inc[256];
        snprintf(inc, sizeof inc, "%.*s", (int)(end - q), q);
        for (size_t k = 0; k < sizeof PRIVATE / sizeof *PRIVATE; k++)
            if (!strcmp(inc, PRIVATE[k]) && strcmp(own->name, "model")) {
                print_message("  %s includes %s, private to src/model/\n", path, inc);
                violations++;
            }
        if (!slash || slash > end)
            continue; /* "headneck.h" or a header of the same folder */
        const layer *to = layer_named(q, (size_t)(slash - q));
        if (!to) {
            print_message("  %s includes \"%s\": not a layer of the library\n", path, inc);
            violations++;
        } else if (to != own && to->rank >= own->rank) {
            print_message("  %s (%s) includes \"%s\" (%s): against the direction\n", path,
                          own->name, inc, to->name);
            violations++;
        }
    }
}

/* ---- string literals ------------------------------------------------------------ */

/* The names every channel can take, joints of a seven-segment neck included. */
static int channel_names(char names[][64], int max)
{
    static const char *const joints[] = {"c0c1", "c1c2", "c2c3", "c3c4",
                                         "c4c5", "c5c6", "c6c7", "c7t1"};
    int n = 0;
    for (int id = 0; id < HN_CH_COUNT; id++) {
        const hn_channel_info *c = hn_channel_get((hn_channel_id)id);
        int per_joint = (c->flags & HN_CH_PER_JOINT) != 0;
        for (int j = 0; j < (per_joint ? 8 : 1) && n < max; j++)
            hn_channel_name_of(c->id, joints[j], names[n++], 64);
    }
    return n;
}

/* Each string literal of C text (comments and character constants skipped). */
static void literals(const char *s, void (*fn)(const char *lit, size_t n, void *u), void *u)
{
    while (*s) {
        if (s[0] == '/' && s[1] == '*') {
            const char *e = strstr(s + 2, "*/");
            s = e ? e + 2 : s + strlen(s);
        } else if (s[0] == '/' && s[1] == '/') {
            s += strcspn(s, "\n");
        } else if (*s == '\'' || *s == '"') {
            char q = *s++;
            const char *start = s;
            while (*s && *s != q)
                s += s[0] == '\\' && s[1] ? 2 : 1;
            if (q == '"')
                fn(start, (size_t)(s - start), u);
            if (*s)
                s++;
        } else {
            s++;
        }
    }
}

typedef struct literal_scan {
    const char *path;
    char (*names)[64];
    int nname;
    int allowed; /* the channel table's own files */
} literal_scan;

static void check_literal(const char *lit, size_t n, void *u)
{
    literal_scan *ls = u;
    for (int k = 0; k < ls->nname; k++)
        if (strlen(ls->names[k]) == n && !strncmp(ls->names[k], lit, n) && !ls->allowed) {
            print_message("  %s: the channel name \"%s\" outside the channel table\n", ls->path,
                          ls->names[k]);
            violations++;
        }
}

/* ---- the walk ---------------------------------------------------------------------- */

static int files_seen;

static void walk(const layer *own, const char *dir, char (*names)[64], int nname)
{
    DIR *d = opendir(dir);
    if (!d)
        return; /* plugin/ may have no sources yet */
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
            walk(own, path, names, nname);
            continue;
        }
        if (!is_source(e->d_name))
            continue;
        char *text = hn_test_read_text(path);
        assert_non_null(text);
        files_seen++;
        check_includes(own, path, text);
        literal_scan ls = {path, names, nname, 0};
        ls.allowed = strstr(path, "src/model/channels.h") || strstr(path, "src/io/csv.h");
        literals(text, check_literal, &ls);
        free(text);
    }
    closedir(d);
}

static void test_layers_and_channel_names(void **state)
{
    (void)state;
    static char names[256][64];
    int nname = channel_names(names, 256);
    assert_true(nname > 40);
    violations = 0;
    files_seen = 0;
    for (int k = 0; k < NLAYER; k++) {
        char dir[1024];
        snprintf(dir, sizeof dir, "%s/%s", HN_SOURCE_DIR, LAYERS[k].dir);
        walk(&LAYERS[k], dir, names, nname);
    }
    print_message("  %d source files, %d violations\n", files_seen, violations);
    assert_true(files_seen > 60);
    assert_int_equal(violations, 0);
}

/* The checks can fail: a file that breaks each rule is caught. */
static void test_checks_catch_violations(void **state)
{
    (void)state;
    static char names[256][64];
    int nname = channel_names(names, 256);
    violations = 0;
    check_includes(&LAYERS[3], "src/model/x.c", "#include \"assess/score.h\"\n");
    assert_int_equal(violations, 1); /* model may not use assess */
    check_includes(&LAYERS[1], "src/numerics/x.c", "#include \"io/csv.h\"\n");
    assert_int_equal(violations, 2); /* siblings */
    check_includes(&LAYERS[6], "reports/x.c", "#include \"model/internal.h\"\n");
    assert_int_equal(violations, 3); /* below reports, but private to src/model/ */
    check_includes(&LAYERS[8], "src/cli/x.c", "#include \"reports/report.h\"\n#include \"x.h\"\n");
    assert_int_equal(violations, 3); /* allowed */
    literal_scan ls = {"x.c", names, nname, 0};
    literals("/* \"head_x_mm\" in a comment */ f('\"'); g(\"head_x_mm\"); h(\"c2c3_deg\");",
             check_literal, &ls);
    assert_int_equal(violations, 5); /* the two literals, not the comment */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_layers_and_channel_names),
        cmocka_unit_test(test_checks_catch_violations),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
