/* args.c - option parsing helpers (see args.h). */
#include "args.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int hn_arg_double(const char *cmd, const char *opt, const char *val, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(val, &end);
    if (*val == '\0' || *end != '\0' || errno || !isfinite(v)) {
        fprintf(stderr, "headneck %s: %s: '%s' is not a number\n", cmd, opt, val);
        return 0;
    }
    *out = v;
    return 1;
}

int hn_arg_int(const char *cmd, const char *opt, const char *val, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(val, &end, 10);
    if (*val == '\0' || *end != '\0' || errno || v < -1000000 || v > 1000000) {
        fprintf(stderr, "headneck %s: %s: '%s' is not a whole number\n", cmd, opt, val);
        return 0;
    }
    *out = (int)v;
    return 1;
}

const char *hn_arg_value(const char *cmd, int argc, char **argv, int *i)
{
    if (*i + 1 >= argc) {
        fprintf(stderr, "headneck %s: %s needs a value\n", cmd, argv[*i]);
        return NULL;
    }
    return argv[++*i];
}

char *hn_arg_command_line(int argc, char **argv)
{
    size_t len = 16;
    for (int i = 0; i < argc; i++)
        len += 2 * strlen(argv[i]) + 4;
    char *s = malloc(len), *p = s;
    if (!s)
        return NULL;
    p += sprintf(p, "headneck");
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int quote = !*a || strpbrk(a, " \t'\"$`\\;&|<>()*?") != NULL;
        *p++ = ' ';
        if (!quote) {
            p += sprintf(p, "%s", a);
            continue;
        }
        *p++ = '\'';
        for (; *a; a++) {
            if (*a == '\'') {
                memcpy(p, "'\\''", 4);
                p += 4;
            } else
                *p++ = *a;
        }
        *p++ = '\'';
        *p = '\0';
    }
    return s;
}
