/* error.c - the per-thread last-error message behind hn_last_error(). */
#include "base/base.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

static _Thread_local char last_error[2048];

/* Formatted apart and then copied: a message may quote the last one
 * (hn_error(st, "%s: %s", path, hn_last_error())). */
hn_status hn_error(hn_status status, const char *fmt, ...)
{
    char message[sizeof last_error];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    memcpy(last_error, message, sizeof message);
    return status;
}

void hn_error_clear(void) { last_error[0] = '\0'; }

const char *hn_last_error(void) { return last_error; }

const char *hn_version(void) { return HN_VERSION; }

int hn_path_resolve(char *out, size_t outlen, const char *base, const char *rel)
{
    int n;
    if (rel[0] == '/' || !base || !strchr(base, '/')) {
        n = snprintf(out, outlen, "%s", rel);
        return n >= 0 && (size_t)n < outlen ? 0 : -1;
    }
    int dirlen = (int)(strrchr(base, '/') - base);
    /* Drop the base's trailing directories for each leading "../" of rel,
     * where that is lexically safe (the directory is not itself ".." or "."),
     * so that messages and provenance show "models/inputs/x.csv" rather
     * than "models/loadcases/../inputs/x.csv". */
    while (!strncmp(rel, "../", 3) && dirlen > 0) {
        int start = dirlen;
        while (start > 0 && base[start - 1] != '/')
            start--;
        int seglen = dirlen - start;
        if ((seglen == 2 && !strncmp(base + start, "..", 2)) || (seglen == 1 && base[start] == '.'))
            break;
        rel += 3;
        dirlen = start > 0 ? start - 1 : 0;
        if (start == 0) {
            n = snprintf(out, outlen, "%s", *rel ? rel : ".");
            return n >= 0 && (size_t)n < outlen ? 0 : -1;
        }
    }
    n = snprintf(out, outlen, "%.*s/%s", dirlen, base, rel);
    return n >= 0 && (size_t)n < outlen ? 0 : -1;
}

int hn_text_says_synthetic(const char *comments)
{
    static const char word[] = "synthetic";
    for (const char *p = comments ? comments : ""; *p; p++) {
        size_t k = 0;
        while (word[k] && tolower((unsigned char)p[k]) == word[k])
            k++;
        if (!word[k])
            return 1;
    }
    return 0;
}
