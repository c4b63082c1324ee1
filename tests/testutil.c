/* testutil.c - see testutil.h. */
#define _GNU_SOURCE
#include "testutil.h"
#include "model/internal.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

int hn_test_run(char *out, size_t outlen, const char *fmt, ...)
{
    char cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    char full[8300];
    snprintf(full, sizeof full, "(%s) 2>&1 </dev/null", cmd);
    FILE *p = popen(full, "r");
    if (!p)
        return -1;
    size_t n = 0;
    if (out && outlen)
        out[0] = '\0';
    char buf[4096];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, p)) > 0) {
        if (out && n + 1 < outlen) {
            size_t take = got < outlen - 1 - n ? got : outlen - 1 - n;
            memcpy(out + n, buf, take);
            n += take;
            out[n] = '\0';
        }
    }
    int st = pclose(p);
    if (st == -1 || !WIFEXITED(st))
        return -1;
    return WEXITSTATUS(st);
}

void hn_test_mkdtemp(char *dir, size_t len)
{
    snprintf(dir, len, "/tmp/hn_test_XXXXXX");
    assert_non_null(mkdtemp(dir));
}

void hn_test_rmdir(const char *dir)
{
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        print_message("could not remove %s\n", dir);
}

void hn_test_write(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    assert_true(fputs(text, fp) >= 0);
    assert_int_equal(fclose(fp), 0);
}

void hn_test_write_edited(const char *from, const char *to, const char *find, const char *repl)
{
    char *text = hn_test_slurp(from), *at = strstr(text, find);
    if (!at)
        fail_msg("%s: no '%s' to replace", from, find);
    char *edited = malloc(strlen(text) + strlen(repl) + 1);
    assert_non_null(edited);
    sprintf(edited, "%.*s%s%s", (int)(at - text), text, repl, at + strlen(find));
    hn_test_write(to, edited);
    free(edited);
    free(text);
}

int hn_test_exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

int hn_test_dir_count(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

char *hn_test_tree(const char *dir)
{
    static char out[256 * 1024];
    int rc = hn_test_run(out, sizeof out,
                         "cd '%s' && find . | LC_ALL=C sort | while read -r f; do printf '%%s ' "
                         "\"$f\"; if [ -f \"$f\" ] && [ ! -L \"$f\" ]; then md5sum < \"$f\"; "
                         "else echo; fi; done",
                         dir);
    if (rc != 0)
        fail_msg("cannot list %s: %s", dir, out);
    char *s = strdup(out);
    assert_non_null(s);
    return s;
}

char hn_test_dir[256];

int hn_test_dir_setup(void **state)
{
    (void)state;
    hn_test_mkdtemp(hn_test_dir, sizeof hn_test_dir);
    return 0;
}

int hn_test_dir_teardown(void **state)
{
    (void)state;
    hn_test_rmdir(hn_test_dir);
    return 0;
}

int hn_test_pdf_pages(const char *pdf)
{
    char out[8192];
    if (hn_test_run(out, sizeof out, "pdfinfo '%s'", pdf) != 0)
        fail_msg("pdfinfo %s: %s", pdf, out);
    const char *p = strstr(out, "Pages:");
    int n = -1;
    if (!p || sscanf(p, "Pages: %d", &n) != 1)
        fail_msg("pdfinfo %s: no page count in:\n%s", pdf, out);
    return n;
}

char *hn_test_read_text(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s && fread(s, 1, (size_t)n, fp) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = '\0';
    fclose(fp);
    return s;
}

char *hn_test_slurp(const char *path)
{
    char *s = hn_test_read_text(path);
    if (!s)
        fail_msg("cannot read %s", path);
    return s;
}

char **hn_test_pdf_page_texts(const char *pdf, int *n)
{
    enum { MAX_PAGES = 512 };
    char txt[600], o[4096];
    snprintf(txt, sizeof txt, "%s.txt", pdf);
    if (hn_test_run(o, sizeof o, "pdftotext '%s' '%s'", pdf, txt) != 0)
        fail_msg("pdftotext: %s", o);
    char *all = hn_test_slurp(txt);
    char **page = calloc(MAX_PAGES, sizeof *page);
    assert_non_null(page);
    *n = 0;
    for (char *p = all, *ff; *p && *n < MAX_PAGES; p = ff + 1) {
        ff = strchr(p, '\f');
        if (ff)
            *ff = '\0';
        char *w = malloc(strlen(p) + 1), *q = w;
        assert_non_null(w);
        for (const char *s = p; *s; s++)
            if (*s == '\n' || *s == ' ' || *s == '\t') {
                if (q > w && q[-1] != ' ')
                    *q++ = ' ';
            } else {
                *q++ = *s;
            }
        *q = '\0';
        page[(*n)++] = w;
        if (!ff)
            break;
    }
    while (*n > 0 && !page[*n - 1][0]) /* pdftotext ends with a form feed */
        free(page[--*n]);
    free(all);
    return page;
}

void hn_test_free_texts(char **page, int n)
{
    for (int i = 0; i < n; i++)
        free(page[i]);
    free(page);
}

void hn_test_png_size(const char *path, int *w, int *h)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        fail_msg("missing PNG %s", path);
    unsigned char b[24];
    assert_int_equal(fread(b, 1, 24, fp), 24);
    fclose(fp);
    assert_memory_equal(b, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(b + 12, "IHDR", 4);
    *w = (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19];
    *h = (b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23];
}

int hn_test_page_of(const char *index, const char *name)
{
    char key[160];
    snprintf(key, sizeof key, "\t%s.png\t", name);
    const char *p = strstr(index, key);
    if (!p)
        return 0;
    while (p > index && p[-1] != '\n')
        p--;
    return atoi(p);
}

hn_model *hn_test_load_model(const char *path)
{
    hn_model *m = NULL;
    if (hn_model_load(path, &m) != HN_OK) {
        print_error("%s\n", hn_last_error());
        return NULL;
    }
    return m;
}

int hn_test_load_default_case(const char *model_path, hn_model **model, hn_loadcase **loadcase,
                              hn_input **input)
{
    if (hn_model_load(model_path, model) != HN_OK ||
        hn_loadcase_load(hn_model_default_loadcase(*model), loadcase) != HN_OK ||
        hn_input_load(hn_loadcase_input_path(*loadcase), input) != HN_OK) {
        print_error("%s\n", hn_last_error());
        return -1;
    }
    return 0;
}

void hn_test_free_case(hn_model *model, hn_loadcase *loadcase, hn_input *input)
{
    hn_input_free(input);
    hn_loadcase_free(loadcase);
    hn_model_free(model);
}

void hn_test_one_body_model(hn_model *m, double mass, double L, double Icg, double k_lin,
                            double c_const)
{
    memset(m, 0, sizeof *m);
    snprintf(m->path, sizeof m->path, "hand-built");
    snprintf(m->name, sizeof m->name, "pendulum");
    m->nbody = 1;
    hn_body *b = &m->body[0];
    snprintf(b->name, sizeof b->name, "head");
    snprintf(b->joint_name, sizeof b->joint_name, "c0c1");
    b->mass_kg = mass;
    b->pitch_inertia_kgm2 = Icg;
    b->com_m[0] = 0.0;
    b->com_m[1] = -L;
    /* A linear spring: torque k θ (Fritsch-Carlson reproduces collinear data exactly). */
    double x[3] = {-1, 0, 1}, y[3] = {-k_lin, 0, k_lin};
    assert_int_equal(hn_curve_init(&m->spring, x, y, 3), HN_OK);
    m->rom_flexion_rad = 100.0; /* no stop */
    m->rom_extension_rad = -100.0;
    m->gravity_mps2 = 9.81;
    m->ncase = 1;
    hn_case *c = &m->cases[0];
    c->number = 1;
    c->initial_flexion_rad = 0.1;
    c->stiffness_scale = 1.0;
    double tx[2] = {0, 1}, cy[2] = {c_const, c_const};
    assert_int_equal(hn_curve_init(&c->damping, tx, cy, 2), HN_OK);
}

void hn_test_one_body_free(hn_model *m)
{
    hn_curve_free(&m->spring);
    for (int i = 0; i < m->ncase; i++)
        hn_curve_free(&m->cases[i].damping);
}
