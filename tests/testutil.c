/* testutil.c - see testutil.h. */
#define _GNU_SOURCE
#include "testutil.h"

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
