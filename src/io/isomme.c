/* isomme.c - ISO-MME (ISO/TS 13499) tests: reading, writing and the
 * numerical helpers that turn channels into a headneck input (see isomme.h). */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* getline, strdup, strcasecmp */
#endif
#include "io/isomme.h"
#include "base/base.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- fields ---------------------------------------------------------------- */

/* Field names compare case-insensitively with runs of blanks folded to one
 * (the standard pads names to 28 columns, so "Name of channel 001" may be
 * followed by any number of blanks before the ':'). */
static int name_equal(const char *a, const char *b)
{
    for (;;) {
        while (*a == ' ' || *a == '\t') {
            if (a[1] != ' ' && a[1] != '\t')
                break;
            a++;
        }
        while (*b == ' ' || *b == '\t') {
            if (b[1] != ' ' && b[1] != '\t')
                break;
            b++;
        }
        int ca = *a == '\t' ? ' ' : tolower((unsigned char)*a);
        int cb = *b == '\t' ? ' ' : tolower((unsigned char)*b);
        if (ca != cb)
            return 0;
        if (!ca)
            return 1;
        a++;
        b++;
    }
}

static hn_status fields_add_line(hn_mme_fields *fs, const char *name, const char *value, int line)
{
    if (fs->n == fs->cap) {
        int cap = fs->cap ? 2 * fs->cap : 32;
        hn_mme_field *f = realloc(fs->f, (size_t)cap * sizeof *f);
        if (!f)
            return hn_error(HN_ERR_NOMEM, "out of memory");
        fs->f = f;
        fs->cap = cap;
    }
    hn_mme_field *f = &fs->f[fs->n];
    f->name = strdup(name);
    f->value = strdup(value);
    f->line = line;
    if (!f->name || !f->value) {
        free(f->name);
        free(f->value);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    fs->n++;
    return HN_OK;
}

hn_status hn_mme_fields_add(hn_mme_fields *fs, const char *name, const char *value)
{
    return fields_add_line(fs, name, value ? value : "", 0);
}

const hn_mme_field *hn_mme_fields_find(const hn_mme_fields *fs, const char *name)
{
    for (int i = 0; i < fs->n; i++)
        if (name_equal(fs->f[i].name, name))
            return &fs->f[i];
    return NULL;
}

const char *hn_mme_fields_get(const hn_mme_fields *fs, const char *name)
{
    const hn_mme_field *f = hn_mme_fields_find(fs, name);
    return f ? f->value : NULL;
}

void hn_mme_fields_free(hn_mme_fields *fs)
{
    for (int i = 0; i < fs->n; i++) {
        free(fs->f[i].name);
        free(fs->f[i].value);
    }
    free(fs->f);
    memset(fs, 0, sizeof *fs);
}

/* ---- units and codes --------------------------------------------------------- */

hn_mme_quantity hn_mme_dimension_quantity(const char *d)
{
    static const struct {
        const char *dim;
        hn_mme_quantity q;
    } T[] = {{"AC", HN_MME_ACCELERATION},  {"AV", HN_MME_ANGULAR_VELOCITY},
             {"AA", HN_MME_ANGULAR_ACCEL}, {"AN", HN_MME_ANGLE},
             {"DS", HN_MME_LENGTH},        {"DC", HN_MME_LENGTH},
             {"DV", HN_MME_LENGTH},        {"FO", HN_MME_FORCE},
             {"MO", HN_MME_MOMENT},        {"VE", HN_MME_VELOCITY},
             {"VA", HN_MME_VELOCITY},      {"VD", HN_MME_VELOCITY},
             {"TI", HN_MME_TIME}};
    for (size_t i = 0; i < sizeof T / sizeof *T; i++)
        if (toupper((unsigned char)d[0]) == T[i].dim[0] &&
            toupper((unsigned char)d[1]) == T[i].dim[1])
            return T[i].q;
    return HN_MME_OTHER;
}

static const char *quantity_name(hn_mme_quantity q)
{
    switch (q) {
    case HN_MME_ACCELERATION: return "an acceleration (e.g. m/s**2, m/(s*s), g)";
    case HN_MME_ANGULAR_VELOCITY: return "an angular velocity (rad/s, deg/s)";
    case HN_MME_ANGULAR_ACCEL: return "an angular acceleration (rad/s**2, rad/(s*s), deg/s**2)";
    case HN_MME_ANGLE: return "an angle (rad, deg)";
    case HN_MME_LENGTH: return "a length (m, mm, cm)";
    case HN_MME_FORCE: return "a force (N, kN, daN)";
    case HN_MME_MOMENT: return "a moment (Nm, N*m, kNm, Nmm)";
    case HN_MME_VELOCITY: return "a velocity (m/s, km/h)";
    case HN_MME_TIME: return "a time (s, ms)";
    default: return "a quantity headneck does not convert";
    }
}

/* The units read, as hn_mme_unit normalises them, with their factor to SI. */
static const struct {
    const char *u;
    hn_mme_quantity q;
    double f;
} UNITS[] = {
    /* accelerations */
    {"m/s**2", HN_MME_ACCELERATION, 1},
    {"m/s^2", HN_MME_ACCELERATION, 1},
    {"m/s2", HN_MME_ACCELERATION, 1},
    {"m/(s*s)", HN_MME_ACCELERATION, 1},
    {"m/(s**2)", HN_MME_ACCELERATION, 1},
    {"m/(s^2)", HN_MME_ACCELERATION, 1},
    {"m/s/s", HN_MME_ACCELERATION, 1},
    {"m/sec**2", HN_MME_ACCELERATION, 1},
    {"m/sec^2", HN_MME_ACCELERATION, 1},
    {"m/sec2", HN_MME_ACCELERATION, 1},
    {"g", HN_MME_ACCELERATION, HN_MME_G},
    {"mm/s**2", HN_MME_ACCELERATION, 1e-3},
    {"mm/s^2", HN_MME_ACCELERATION, 1e-3},
    {"mm/s2", HN_MME_ACCELERATION, 1e-3},
    {"mm/(s*s)", HN_MME_ACCELERATION, 1e-3},
    {"mm/ms**2", HN_MME_ACCELERATION, 1e3},
    {"mm/ms^2", HN_MME_ACCELERATION, 1e3},
    {"mm/ms2", HN_MME_ACCELERATION, 1e3},
    {"mm/(ms*ms)", HN_MME_ACCELERATION, 1e3},
    /* lengths */
    {"m", HN_MME_LENGTH, 1},
    {"mm", HN_MME_LENGTH, 1e-3},
    {"cm", HN_MME_LENGTH, 1e-2},
    {"um", HN_MME_LENGTH, 1e-6},
    /* angles */
    {"rad", HN_MME_ANGLE, 1},
    {"deg", HN_MME_ANGLE, HN_DEG},
    {"degree", HN_MME_ANGLE, HN_DEG},
    {"degrees", HN_MME_ANGLE, HN_DEG},
    /* angular velocities */
    {"rad/s", HN_MME_ANGULAR_VELOCITY, 1},
    {"rad/sec", HN_MME_ANGULAR_VELOCITY, 1},
    {"deg/s", HN_MME_ANGULAR_VELOCITY, HN_DEG},
    {"deg/sec", HN_MME_ANGULAR_VELOCITY, HN_DEG},
    {"degree/s", HN_MME_ANGULAR_VELOCITY, HN_DEG},
    /* angular accelerations */
    {"rad/s**2", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/s^2", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/s2", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/(s*s)", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/(s**2)", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/(s^2)", HN_MME_ANGULAR_ACCEL, 1},
    {"rad/s/s", HN_MME_ANGULAR_ACCEL, 1},
    {"deg/s**2", HN_MME_ANGULAR_ACCEL, HN_DEG},
    {"deg/s^2", HN_MME_ANGULAR_ACCEL, HN_DEG},
    {"deg/s2", HN_MME_ANGULAR_ACCEL, HN_DEG},
    {"deg/(s*s)", HN_MME_ANGULAR_ACCEL, HN_DEG},
    {"deg/s/s", HN_MME_ANGULAR_ACCEL, HN_DEG},
    /* forces */
    {"n", HN_MME_FORCE, 1},
    {"kn", HN_MME_FORCE, 1e3},
    {"dan", HN_MME_FORCE, 10},
    {"lbf", HN_MME_FORCE, 4.4482216152605},
    /* moments */
    {"nm", HN_MME_MOMENT, 1},
    {"n*m", HN_MME_MOMENT, 1},
    {"n.m", HN_MME_MOMENT, 1},
    {"n-m", HN_MME_MOMENT, 1},
    {"knm", HN_MME_MOMENT, 1e3},
    {"kn*m", HN_MME_MOMENT, 1e3},
    {"nmm", HN_MME_MOMENT, 1e-3},
    {"n*mm", HN_MME_MOMENT, 1e-3},
    /* velocities */
    {"m/s", HN_MME_VELOCITY, 1},
    {"km/h", HN_MME_VELOCITY, 1 / 3.6},
    {"mm/s", HN_MME_VELOCITY, 1e-3},
    {"mm/ms", HN_MME_VELOCITY, 1},
    /* times */
    {"s", HN_MME_TIME, 1},
    {"sec", HN_MME_TIME, 1},
    {"ms", HN_MME_TIME, 1e-3},
};

/* unit normalised into u (len bytes): blanks removed, ASCII lower case, '°'
 * (UTF-8 or Latin-1) as "deg", '²' as "^2". Returns 0 if it does not fit
 * (no unit of the table is that long). */
static int normalise_unit(const char *unit, char *u, size_t len)
{
    size_t k = 0;
    const unsigned char *p = (const unsigned char *)unit;
    for (; *p && k + 4 < len; p++) {
        if (*p == ' ' || *p == '\t')
            continue;
        if ((p[0] == 0xC2 && p[1] == 0xB0) || p[0] == 0xB0) {
            memcpy(u + k, "deg", 3);
            k += 3;
            p += p[0] == 0xC2;
        } else if ((p[0] == 0xC2 && p[1] == 0xB2) || p[0] == 0xB2) {
            memcpy(u + k, "^2", 2);
            k += 2;
            p += p[0] == 0xC2;
        } else
            u[k++] = (char)tolower(*p);
    }
    u[k] = '\0';
    while (*p == ' ' || *p == '\t')
        p++;
    return *p == '\0';
}

int hn_mme_unit(const char *unit, hn_mme_quantity *q, double *factor)
{
    char u[64];
    if (!normalise_unit(unit, u, sizeof u))
        return 0; /* longer than any unit known: unknown, not a cut one matched */
    for (size_t i = 0; i < sizeof UNITS / sizeof *UNITS; i++)
        if (!strcmp(u, UNITS[i].u)) {
            *q = UNITS[i].q;
            *factor = UNITS[i].f;
            return 1;
        }
    return 0;
}

int hn_mme_code_valid(const char *code)
{
    size_t n = strlen(code);
    if (n != HN_MME_CODE_LEN)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!isalnum((unsigned char)code[i]) || (unsigned char)code[i] > 127)
            return 0;
    return 1;
}

int hn_mme_code_match(const char *pattern, const char *code)
{
    if (strlen(pattern) != HN_MME_CODE_LEN || strlen(code) != HN_MME_CODE_LEN)
        return 0;
    for (int i = 0; i < HN_MME_CODE_LEN; i++)
        if (pattern[i] != '?' &&
            toupper((unsigned char)pattern[i]) != toupper((unsigned char)code[i]))
            return 0;
    return 1;
}

/* ---- reading ------------------------------------------------------------------ */

/* A text file read whole into lines (LF or CRLF; a UTF-8 BOM dropped). */
typedef struct text {
    char path[4096];
    int n;
    char **line; /* trimmed of the line end only */
} text;

static void text_free(text *t)
{
    for (int i = 0; i < t->n; i++)
        free(t->line[i]);
    free(t->line);
    t->n = 0;
    t->line = NULL;
}

static hn_status text_read(const char *path, text *t)
{
    memset(t, 0, sizeof *t);
    if (snprintf(t->path, sizeof t->path, "%s", path) >= (int)sizeof t->path)
        return hn_error(HN_ERR_IO, "%.200s...: path too long (%zu bytes; at most %zu)", path,
                        strlen(path), sizeof t->path - 1);
    hn_status st;
    FILE *fp = hn_open_bounded(path, HN_TEXT_MAX_BYTES, "an ISO-MME file", &st);
    if (!fp)
        return st;
    char *buf = NULL;
    size_t cap = 0, lcap = 0;
    ssize_t len;
    while ((len = hn_getline_bounded(&buf, &cap, fp, HN_TEXT_MAX_LINE, path, t->n + 1)) >= 0) {
        while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '\r'))
            buf[--len] = '\0';
        char *s = buf;
        if (t->n == 0 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB &&
            (unsigned char)s[2] == 0xBF)
            s += 3;
        if ((size_t)t->n == lcap) {
            lcap = lcap ? 2 * lcap : 256;
            char **l = realloc(t->line, lcap * sizeof *l);
            if (!l) {
                st = hn_error(HN_ERR_NOMEM, "out of memory");
                break;
            }
            t->line = l;
        }
        if (!(t->line[t->n] = strdup(s))) {
            st = hn_error(HN_ERR_NOMEM, "out of memory");
            break;
        }
        t->n++;
    }
    if (st == HN_OK && len == -2)
        st = HN_ERR_INVALID; /* hn_getline_bounded named the line */
    if (st == HN_OK && ferror(fp))
        st = hn_error(HN_ERR_IO, "%s: read error: %s", path, strerror(errno));
    free(buf);
    fclose(fp);
    if (st != HN_OK)
        text_free(t);
    return st;
}

/* Split "name :value" at the first ':'. Returns 0 when the line has none. */
static int split_field(char *line, char **name, char **value)
{
    char *c = strchr(line, ':');
    if (!c)
        return 0;
    *c = '\0';
    *name = hn_trim(line);
    *value = hn_trim(c + 1);
    return 1;
}

/* Fields of a file that holds only fields (the test file, the channel list). */
static hn_status read_field_file(const char *path, hn_mme_fields *fs)
{
    text t;
    hn_status st = text_read(path, &t);
    if (st != HN_OK)
        return st;
    for (int i = 0; i < t.n && st == HN_OK; i++) {
        char *s = hn_trim(t.line[i]), *name, *value;
        if (!*s)
            continue;
        if (!split_field(s, &name, &value) || !*name)
            st = hn_error(HN_ERR_PARSE, "%s:%d: '%.60s': expected 'Name of the field :value'", path,
                          i + 1, s);
        else
            st = fields_add_line(fs, name, value, i + 1);
    }
    text_free(&t);
    return st;
}

/* A decimal number (0x10 was read as 16; 1e-400, an underflow, is 0). */
static int parse_double(const char *s, double *v)
{
    char *end;
    *v = hn_strtod_decimal(s, &end);
    return *s && *end == '\0' && isfinite(*v);
}

/* A header field as a number, or an error naming file:line. */
static hn_status field_number(const hn_mme_fields *fs, const char *path, const char *name,
                              double *v)
{
    const hn_mme_field *f = hn_mme_fields_find(fs, name);
    if (!f)
        return hn_error(HN_ERR_INVALID, "%s: no '%s' field", path, name);
    if (!parse_double(f->value, v))
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: '%s' is not a number", path, f->line, f->name,
                        f->value);
    return HN_OK;
}

static int is_dir(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISDIR(sb.st_mode);
}

static int is_file(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* The channel file's header: its fields, from line *i on, until the first
 * line without ':' (the first sample, left at *i). */
static hn_status read_header(hn_mme_channel *c, const text *t, int *i)
{
    for (; *i < t->n; (*i)++) {
        char *s = hn_trim(t->line[*i]), *name, *value;
        if (!*s)
            continue;
        char *copy = strdup(s);
        if (!copy)
            return hn_error(HN_ERR_NOMEM, "out of memory");
        int is_field = split_field(copy, &name, &value);
        hn_status st = is_field ? fields_add_line(&c->fields, name, value, *i + 1) : HN_OK;
        free(copy);
        if (!is_field)
            break; /* the first sample */
        HN_TRY(st);
    }
    return HN_OK;
}

/* The channel's code (the channel file's must agree with the channel
 * list's) and its time base, which must be implicit. */
static hn_status channel_code(hn_mme_channel *c, const char *path, const char *list_code,
                              const char *chn_path, int chn_line)
{
    const hn_mme_field *fc = hn_mme_fields_find(&c->fields, "Channel code");
    const char *code = fc ? fc->value : list_code;
    if (!hn_mme_code_valid(code))
        return hn_error(HN_ERR_INVALID, "%s:%d: channel code '%s': expected 16 letters or digits",
                        fc ? path : chn_path, fc ? fc->line : chn_line, code);
    for (int k = 0; k < HN_MME_CODE_LEN; k++)
        c->code[k] = (char)toupper((unsigned char)code[k]);
    c->code[HN_MME_CODE_LEN] = '\0';
    if (!hn_mme_code_match(list_code, c->code))
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: channel code %s, but the channel list (%s:%d) names %s for "
                        "channel %03d",
                        path, fc->line, c->code, chn_path, chn_line, list_code, c->number);
    const char *ref = hn_mme_fields_get(&c->fields, "Reference channel");
    if (ref && !strncasecmp(ref, "explicit", 8)) {
        const hn_mme_field *fr = hn_mme_fields_find(&c->fields, "Reference channel");
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: Reference channel: explicit time channels are not supported "
                        "(only 'Time of first sample' and 'Sampling interval')",
                        path, fr->line);
    }
    return HN_OK;
}

/* The channel's name and unit, and the unit's factor to SI for a dimension
 * headneck converts (the unit must measure the code's dimension). */
static hn_status channel_unit(hn_mme_channel *c, const char *path, const char *list_text)
{
    const char *nm = hn_mme_fields_get(&c->fields, "Name of the channel");
    c->name = strdup(nm && *nm ? nm : (list_text ? list_text : ""));
    const hn_mme_field *fu = hn_mme_fields_find(&c->fields, "Unit");
    if (!fu)
        return hn_error(HN_ERR_INVALID, "%s: no 'Unit' field", path);
    c->unit = strdup(fu->value);
    if (!c->name || !c->unit)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    c->quantity = hn_mme_dimension_quantity(c->code + 12);
    c->si_factor = NAN;
    if (c->quantity == HN_MME_OTHER)
        return HN_OK;
    hn_mme_quantity uq;
    double f;
    if (!hn_mme_unit(fu->value, &uq, &f))
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: Unit: unknown unit '%s' (the code's dimension %.2s needs %s)", path,
                        fu->line, fu->value, c->code + 12, quantity_name(c->quantity));
    if (uq != c->quantity)
        return hn_error(
            HN_ERR_INVALID, "%s:%d: Unit: '%s' is %s, but the code's dimension %.2s needs %s", path,
            fu->line, fu->value, quantity_name(uq), c->code + 12, quantity_name(c->quantity));
    c->si_factor = f;
    return HN_OK;
}

/* Time of first sample, sampling interval (> 0) and the declared count. */
static hn_status channel_time_base(hn_mme_channel *c, const char *path, double *n_declared)
{
    HN_TRY(field_number(&c->fields, path, "Time of first sample", &c->t0_s));
    HN_TRY(field_number(&c->fields, path, "Sampling interval", &c->dt_s));
    HN_TRY(field_number(&c->fields, path, "Number of samples", n_declared));
    if (!(c->dt_s > 0.0)) {
        const hn_mme_field *f = hn_mme_fields_find(&c->fields, "Sampling interval");
        return hn_error(HN_ERR_INVALID, "%s:%d: Sampling interval: %g s, expected > 0", path,
                        f->line, c->dt_s);
    }
    const hn_mme_field *fn = hn_mme_fields_find(&c->fields, "Number of samples");
    if (*n_declared < 0 || *n_declared != floor(*n_declared) || *n_declared > 1e9)
        return hn_error(HN_ERR_INVALID, "%s:%d: Number of samples: '%s' is not a count", path,
                        fn->line, fn->value);
    return HN_OK;
}

/* The samples, one per line from line i on: as many as declared, every one
 * a number (NOVALUE refused). */
static hn_status read_samples(hn_mme_channel *c, const text *t, int i, const char *path,
                              double n_declared)
{
    const hn_mme_field *fn = hn_mme_fields_find(&c->fields, "Number of samples");
    size_t cap = (size_t)fmin(n_declared, 1e6) + 1, n = 0; /* grows if the file holds more */
    c->v = malloc(cap * sizeof *c->v);
    if (!c->v)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    for (; i < t->n; i++) {
        char *s = hn_trim(t->line[i]);
        if (!*s)
            continue;
        double v;
        if (!parse_double(s, &v)) {
            if (!strcasecmp(s, "NOVALUE"))
                return hn_error(HN_ERR_INVALID,
                                "%s:%d: sample %zu is NOVALUE (missing); headneck needs every "
                                "sample",
                                path, i + 1, n + 1);
            return hn_error(HN_ERR_PARSE, "%s:%d: sample %zu: '%.40s' is not a number", path, i + 1,
                            n + 1, s);
        }
        if (n == cap) {
            cap *= 2;
            double *nv = realloc(c->v, cap * sizeof *nv);
            if (!nv)
                return hn_error(HN_ERR_NOMEM, "out of memory");
            c->v = nv;
        }
        c->v[n++] = v;
    }
    c->n = n;
    if (n == 0)
        return hn_error(HN_ERR_INVALID, "%s:%d: empty channel: no samples (Number of samples %s)",
                        path, fn->line, fn->value);
    if ((double)n != n_declared)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: Number of samples is %s, but the file holds %zu sample line(s)",
                        path, fn->line, fn->value, n);
    return HN_OK;
}

/* One channel file: header fields until the first line without ':', then
 * one sample per line. */
static hn_status read_channel(hn_mme_channel *c, const char *path, const char *list_code,
                              const char *list_text, const char *chn_path, int chn_line)
{
    if (snprintf(c->path, sizeof c->path, "%s", path) >= (int)sizeof c->path)
        return hn_error(HN_ERR_IO, "%.200s...: path too long", path);
    if (!is_file(path))
        return hn_error(HN_ERR_IO, "%s:%d: channel %03d (%s): its channel file %s is missing",
                        chn_path, chn_line, c->number, list_code, path);
    text t;
    HN_TRY(text_read(path, &t));
    int i = 0;
    double n_declared = 0;
    hn_status st = read_header(c, &t, &i);
    if (st == HN_OK)
        st = channel_code(c, path, list_code, chn_path, chn_line);
    if (st == HN_OK)
        st = channel_unit(c, path, list_text);
    if (st == HN_OK)
        st = channel_time_base(c, path, &n_declared);
    if (st == HN_OK)
        st = read_samples(c, &t, i, path, n_declared);
    text_free(&t);
    return st;
}

int hn_mme_sample_line(const hn_mme_channel *c, size_t k)
{
    text t;
    if (!c->path[0] || text_read(c->path, &t) != HN_OK) {
        hn_error_clear();
        return 0;
    }
    hn_mme_channel scratch;
    memset(&scratch, 0, sizeof scratch);
    int i = 0, line = 0;
    if (read_header(&scratch, &t, &i) == HN_OK)
        for (size_t n = 0; i < t.n && !line; i++)
            if (*hn_trim(t.line[i]) && n++ == k)
                line = i + 1;
    hn_error_clear();
    hn_mme_fields_free(&scratch.fields);
    text_free(&t);
    return line;
}

static void channel_free(hn_mme_channel *c)
{
    free(c->name);
    free(c->unit);
    free(c->v);
    hn_mme_fields_free(&c->fields);
}

void hn_mme_free(hn_mme_test *t)
{
    if (!t)
        return;
    for (int i = 0; i < t->nchan; i++)
        channel_free(&t->chan[i]);
    free(t->chan);
    hn_mme_fields_free(&t->fields);
    hn_mme_fields_free(&t->chn_fields);
    free(t);
}

/* dir/name, trying the case variants a test from another file system may use. */
static int find_variant(char *out, size_t len, const char *dir, const char *const *names)
{
    for (int i = 0; names[i]; i++) {
        snprintf(out, len, "%s/%s", dir, names[i]);
        if (is_file(out) || is_dir(out))
            return 1;
    }
    snprintf(out, len, "%s/%s", dir, names[0]);
    return 0;
}

/* "Name of channel 001" -> 1; 0 if the name is not of that form. */
static int channel_list_number(const char *name)
{
    static const char prefix[] = "name of channel";
    size_t k = 0, i = 0;
    for (; prefix[k]; i++) {
        if (prefix[k] == ' ') {
            if (name[i] != ' ' && name[i] != '\t')
                return 0;
            while (name[i + 1] == ' ' || name[i + 1] == '\t')
                i++;
            k++;
            continue;
        }
        if (tolower((unsigned char)name[i]) != prefix[k++])
            return 0;
    }
    while (name[i] == ' ' || name[i] == '\t')
        i++;
    if (!isdigit((unsigned char)name[i]))
        return 0;
    char *end;
    long v = strtol(name + i, &end, 10);
    while (*end == ' ' || *end == '\t')
        end++;
    return *end || v < 1 || v > 99999 ? 0 : (int)v;
}

/* The test number (the file name without .mme) into t->number and the
 * test's folder into dir. */
static hn_status test_number(hn_mme_test *t, const char *mme_path, char *dir, size_t len)
{
    const char *base = strrchr(mme_path, '/');
    base = base ? base + 1 : mme_path;
    size_t bl = strlen(base);
    if (bl < 5 || strcasecmp(base + bl - 4, ".mme") != 0)
        return hn_error(HN_ERR_ARG, "%s: expected a test file named TEST.mme", mme_path);
    if (bl - 4 >= sizeof t->number) /* a file name is at most 255 bytes anyway */
        return hn_error(HN_ERR_ARG, "%s: a test number of %zu characters; at most %zu", mme_path,
                        bl - 4, sizeof t->number - 1);
    snprintf(t->number, sizeof t->number, "%.*s", (int)(bl - 4), base);
    if (base == mme_path)
        snprintf(dir, len, ".");
    else if (base - mme_path == 1)
        snprintf(dir, len, "/");
    else
        snprintf(dir, len, "%.*s", (int)(base - mme_path - 1), mme_path);
    return HN_OK;
}

/* The channel list Channel/NUMBER.chn (path into chn) with as many channels
 * named as "Number of channels" says (*nlisted). */
static hn_status read_channel_list(const hn_mme_test *t, const char *mme_path, const char *chdir_,
                                   char *chn, size_t len, hn_mme_fields *list, int *nlisted)
{
    char n1[300], n2[300];
    snprintf(n1, sizeof n1, "%s.chn", t->number);
    snprintf(n2, sizeof n2, "%s.CHN", t->number);
    const char *const chns[] = {n1, n2, NULL};
    if (!find_variant(chn, len, chdir_, chns))
        return hn_error(HN_ERR_IO, "%s: its channel list %s is missing", mme_path, chn);
    HN_TRY(read_field_file(chn, list));
    const hn_mme_field *fn = hn_mme_fields_find(list, "Number of channels");
    double nch;
    if (!fn)
        return hn_error(HN_ERR_INVALID, "%s: no 'Number of channels' field", chn);
    if (!parse_double(fn->value, &nch) || nch < 0 || nch != floor(nch) || nch > 99999)
        return hn_error(HN_ERR_INVALID, "%s:%d: Number of channels: '%s' is not a count", chn,
                        fn->line, fn->value);
    *nlisted = 0;
    for (int i = 0; i < list->n; i++)
        *nlisted += channel_list_number(list->f[i].name) > 0;
    if (*nlisted != (int)nch)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: Number of channels is %s, but the list names %d channel(s)", chn,
                        fn->line, fn->value, *nlisted);
    return HN_OK;
}

/* The channel the list's field f names ("CODE / description"), number num,
 * read from its file in chdir_. */
static hn_status read_listed_channel(hn_mme_test *t, const hn_mme_field *f, int num,
                                     const char *chn, const char *chdir_)
{
    char code[HN_MME_CODE_LEN + 2] = "", *text_part = NULL;
    size_t k = 0;
    const char *v = f->value;
    while (v[k] && v[k] != ' ' && v[k] != '\t' && v[k] != '/') /* the code's end */
        k++;
    if (k > HN_MME_CODE_LEN) /* refused below by its length, named whole */
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: %s: channel code '%.*s' has %zu characters: expected 16 letters "
                        "or digits",
                        chn, f->line, f->name, (int)(k < 200 ? k : 200), v, k);
    memcpy(code, v, k);
    code[k] = '\0';
    const char *slash = strchr(v + k, '/');
    if (slash) {
        text_part = strdup(slash + 1);
        if (text_part) {
            char *tp = hn_trim(text_part);
            memmove(text_part, tp, strlen(tp) + 1);
        }
    }
    hn_status st = HN_OK;
    if (!hn_mme_code_valid(code))
        st = hn_error(HN_ERR_INVALID, "%s:%d: %s: channel code '%s': expected 16 letters or digits",
                      chn, f->line, f->name, code);
    for (int j = 0; st == HN_OK && j < t->nchan; j++)
        if (t->chan[j].number == num || hn_mme_code_match(t->chan[j].code, code)) {
            const char *what = t->chan[j].number == num ? "channel number" : "channel code";
            st = hn_error(HN_ERR_INVALID, "%s:%d: duplicate %s: %s '%s' is already channel %03d",
                          chn, f->line, what, f->name, f->value, t->chan[j].number);
        }
    if (st == HN_OK) {
        hn_mme_channel *c = &t->chan[t->nchan++];
        c->number = num;
        char name[600], path[8800];
        snprintf(name, sizeof name, "%s.%03d", t->number, num);
        snprintf(path, sizeof path, "%s/%s", chdir_, name);
        st = read_channel(c, path, code, text_part, chn, f->line);
    }
    free(text_part);
    return st;
}

/* The test file's fields, the channel list and every channel. */
static hn_status read_test(hn_mme_test *t, const char *mme_path)
{
    char dir[4096];
    HN_TRY(test_number(t, mme_path, dir, sizeof dir));
    HN_TRY(read_field_file(mme_path, &t->fields));
    char chdir_[4200], chn[8600];
    static const char *const chdirs[] = {"Channel", "channel", "CHANNEL", NULL};
    find_variant(chdir_, sizeof chdir_, dir, chdirs);
    hn_mme_fields list = {0};
    int nlisted = 0;
    hn_status st = read_channel_list(t, mme_path, chdir_, chn, sizeof chn, &list, &nlisted);
    if (st == HN_OK)
        snprintf(t->chn_path, sizeof t->chn_path, "%s", chn);
    if (st == HN_OK && !(t->chan = calloc((size_t)(nlisted ? nlisted : 1), sizeof *t->chan)))
        st = hn_error(HN_ERR_NOMEM, "out of memory");
    for (int i = 0; i < list.n && st == HN_OK; i++) {
        const hn_mme_field *f = &list.f[i];
        int num = channel_list_number(f->name);
        st = num ? read_listed_channel(t, f, num, chn, chdir_)
                 : fields_add_line(&t->chn_fields, f->name, f->value, f->line);
    }
    hn_mme_fields_free(&list);
    return st;
}

hn_status hn_mme_read(const char *mme_path, hn_mme_test **out)
{
    *out = NULL;
    /* the test's folder and every file's path derive from it: with it below
     * 4096 bytes, the buffers of read_test hold them (none is cut) */
    if (strlen(mme_path) >= sizeof((hn_mme_test *)0)->path)
        return hn_error(HN_ERR_IO, "%.200s...: path too long (%zu bytes; at most %zu)", mme_path,
                        strlen(mme_path), sizeof((hn_mme_test *)0)->path - 1);
    hn_mme_test *t = calloc(1, sizeof *t);
    if (!t)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    snprintf(t->path, sizeof t->path, "%s", mme_path);
    hn_status st = read_test(t, mme_path);
    if (st != HN_OK) {
        hn_mme_free(t);
        return st;
    }
    *out = t;
    return HN_OK;
}

/* ---- building and writing ------------------------------------------------------- */

hn_status hn_mme_new(const char *number, hn_mme_test **out)
{
    *out = NULL;
    if (!number || !*number || strchr(number, '/') || strlen(number) >= 200)
        return hn_error(HN_ERR_ARG, "test number '%s': expected a non-empty name without '/'",
                        number ? number : "");
    hn_mme_test *t = calloc(1, sizeof *t);
    if (!t)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    snprintf(t->number, sizeof t->number, "%s", number);
    *out = t;
    return HN_OK;
}

hn_status hn_mme_add_channel(hn_mme_test *t, const char *code, const char *name, const char *unit,
                             double t0_s, double dt_s, size_t n, const double *v,
                             hn_mme_channel **added)
{
    if (!hn_mme_code_valid(code))
        return hn_error(HN_ERR_ARG, "channel code '%s': expected 16 letters or digits", code);
    for (int j = 0; j < t->nchan; j++)
        if (hn_mme_code_match(t->chan[j].code, code))
            return hn_error(HN_ERR_ARG, "channel code %s given twice", code);
    if (!(dt_s > 0.0) || n == 0 || !isfinite(t0_s))
        return hn_error(HN_ERR_ARG, "channel %s: need dt > 0 and at least one sample", code);
    hn_mme_channel *nc = realloc(t->chan, (size_t)(t->nchan + 1) * sizeof *nc);
    if (!nc)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    t->chan = nc;
    hn_mme_channel *c = &t->chan[t->nchan];
    memset(c, 0, sizeof *c);
    c->number = t->nchan + 1;
    for (int k = 0; k < HN_MME_CODE_LEN; k++)
        c->code[k] = (char)toupper((unsigned char)code[k]);
    c->name = strdup(name ? name : "");
    c->unit = strdup(unit ? unit : "");
    c->v = malloc(n * sizeof *c->v);
    if (!c->name || !c->unit || !c->v) {
        channel_free(c);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    memcpy(c->v, v, n * sizeof *v);
    c->n = n;
    c->t0_s = t0_s;
    c->dt_s = dt_s;
    c->quantity = hn_mme_dimension_quantity(c->code + 12);
    hn_mme_quantity uq;
    if (!hn_mme_unit(c->unit, &uq, &c->si_factor) || uq != c->quantity)
        c->si_factor = NAN;
    t->nchan++;
    if (added)
        *added = c;
    return HN_OK;
}

/* The writer's line end: CR LF, as the test archives that ISO-MME readers are
 * built for are written (MS-DOS text; see isomme.h, WRITTEN FORM). */
#define MME_EOL "\r\n"

/* The ASCII spelling of the UTF-8 characters the project's texts use. */
static const struct {
    const char *utf8, *ascii;
} ASCII_OF[] = {
    {"§", "Sec. "}, {"·", "."},      {"°", " deg"}, {"²", "^2"}, {"³", "^3"},    {"µ", "u"},
    {"±", "+-"},    {"×", "x"},      {"–", "-"},    {"—", "-"},  {"−", "-"},     {"≤", "<="},
    {"≥", ">="},    {"≈", "~"},      {"→", "->"},   {"’", "'"},  {"“", "\""},    {"”", "\""},
    {"é", "e"},     {"ö", "o"},      {"ä", "a"},    {"ü", "u"},  {"θ", "theta"}, {"ω", "omega"},
    {"α", "alpha"}, {"Δ", "delta "},
};

/* "Name<pad to 28>:value" + CR LF. Line breaks in a value become blanks,
 * the characters above their ASCII spelling (N·m: N.m, §10.4: Sec. 10.4),
 * and any other character outside 7-bit ASCII one '?' (not one a byte):
 * the files stay plain ASCII, which every code page a reader may assume
 * (ISO 8859-1, Windows-1252, UTF-8) decodes alike. */
static void put_field_value(FILE *fp, const char *value)
{
    for (const unsigned char *p = (const unsigned char *)value; *p; p++) {
        if (*p < 128) {
            fputc(*p == '\n' || *p == '\r' || *p == '\t' ? ' '
                  : *p < 32 || *p > 126                  ? '?'
                                                         : *p,
                  fp);
            continue;
        }
        size_t k = 0, nk = sizeof ASCII_OF / sizeof *ASCII_OF;
        while (k < nk && strncmp((const char *)p, ASCII_OF[k].utf8, strlen(ASCII_OF[k].utf8)))
            k++;
        fputs(k < nk ? ASCII_OF[k].ascii : "?", fp);
        size_t len = k < nk     ? strlen(ASCII_OF[k].utf8)
                   : *p >= 0xf0 ? 4
                   : *p >= 0xe0 ? 3
                   : *p >= 0xc0 ? 2
                                : 1;
        for (size_t i = 1; i < len && p[1] >= 0x80 && p[1] < 0xc0; i++)
            p++; /* the character's continuation bytes (a stray one is a '?' of its own) */
    }
    fputs(MME_EOL, fp);
}

static void put_field(FILE *fp, const char *name, const char *value)
{
    fprintf(fp, "%-28s:", name);
    put_field_value(fp, value);
}

/* The shortest decimal form of v that reads back as the same double
 * (printf's %.*E or %.*G with the fewest digits that round-trip through
 * strtod), so that any reader gets exactly the values written. */
static void format_exact(char *buf, size_t len, double v, int e_style)
{
    for (int p = e_style ? 0 : 1; p <= 17; p++) {
        snprintf(buf, len, e_style ? "%.*E" : "%.*G", p, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

/* Sample i's time, t0 + i dt, in the fewest digits within a millionth of a
 * sampling interval of it: 104 x 0.001 s is 0.104, not the double's
 * 0.10400000000000001. */
static void format_sample_time(char *buf, size_t len, const hn_mme_channel *c, size_t i)
{
    double t = c->t0_s + (double)i * c->dt_s;
    for (int p = 1; p <= 17; p++) {
        snprintf(buf, len, "%.*G", p, t);
        if (fabs(strtod(buf, NULL) - t) <= 1e-6 * c->dt_s)
            return;
    }
}

/* A file of the test, NAME in the output set (its staged path, written
 * through the one output writer). */
static hn_status open_out(hn_outset *set, const char *name, hn_outfile *f)
{
    char path[PATH_MAX * 2];
    HN_TRY(hn_outset_file(set, name, path, sizeof path));
    return hn_out_open(f, path);
}

/* 1 if name is NUMBER.mme, NUMBER.chn or NUMBER.<3 digits>: a file of test
 * NUMBER (its channel number into *channel, else 0). */
static int test_file_name(const char *name, const char *number, int *channel)
{
    size_t l = strlen(number);
    *channel = 0;
    if (strncmp(name, number, l) || name[l] != '.')
        return 0;
    const char *e = name + l + 1;
    if (!strcmp(e, "mme") || !strcmp(e, "chn"))
        return 1;
    if (strlen(e) != 3 || !isdigit((unsigned char)e[0]) || !isdigit((unsigned char)e[1]) ||
        !isdigit((unsigned char)e[2]))
        return 0;
    *channel = atoi(e);
    return 1;
}

/* An entry of a test's folder (sub: the folder itself, else its Channel/)
 * that is none of the test's files: ".", "..", Channel/ and the output
 * set's manifest, lock and staging folder. */
static int not_the_tests(const char *n, int sub)
{
    return !strcmp(n, ".") || !strcmp(n, "..") ||
           (sub && (!strcmp(n, "Channel") || !strcmp(n, HN_OUTSET_MANIFEST) ||
                    !strcmp(n, HN_OUTSET_LOCK) ||
                    !strncmp(n, HN_OUTSET_STAGING, strlen(HN_OUTSET_STAGING))));
}

/* Whether folder dir (and dir/Channel) holds nothing but test NUMBER's files
 * and an output set's manifest, lock and staging folders; with
 * remove_above > 0, channel files numbered above it are given to set
 * (hn_outset_remove: removed at its commit, under its lock), their names
 * after prefix. */
static int test_folder(const char *dir, const char *number, int sub, int remove_above,
                       hn_outset *set, const char *prefix)
{
    char p[PATH_MAX * 2];
    if (sub) {
        snprintf(p, sizeof p, "%s/Channel", dir);
        if (is_dir(p) && !test_folder(p, number, 0, remove_above, set, "Channel/"))
            return 0;
    }
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    struct dirent *e;
    int ok = 1, ch;
    while (ok && (e = readdir(d))) {
        const char *n = e->d_name;
        if (not_the_tests(n, sub))
            continue;
        ok = test_file_name(n, number, &ch);
        if (ok && remove_above > 0 && ch > remove_above) { /* an earlier, longer test's */
            snprintf(p, sizeof p, "%s%s", prefix, n);
            ok = hn_outset_remove(set, p) == HN_OK;
        }
    }
    closedir(d);
    return ok;
}

/* 1 if dir (or dir/Channel) holds any file besides an output set's own. */
int hn_mme_holds_files(const char *dir, int sub)
{
    char p[PATH_MAX * 2];
    if (sub) {
        snprintf(p, sizeof p, "%s/Channel", dir);
        if (is_dir(p) && hn_mme_holds_files(p, 0))
            return 1;
    }
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    struct dirent *e;
    int any = 0;
    while (!any && (e = readdir(d))) {
        const char *n = e->d_name;
        any = !not_the_tests(n, sub);
    }
    closedir(d);
    return any;
}

/* 1 if manifest (an output set's manifest.json) is headneck's and lists
 * the file name. */
static int manifest_lists(const char *manifest, const char *name)
{
    char want[PATH_MAX + 16];
    snprintf(want, sizeof want, "{\"name\": \"%s\"", name);
    hn_status st;
    FILE *fp = hn_open_bounded(manifest, HN_TEXT_MAX_BYTES, "a manifest", &st);
    if (!fp) {
        hn_error_clear();
        return 0;
    }
    struct stat sb;
    size_t cap = fstat(fileno(fp), &sb) == 0 && sb.st_size > 0 ? (size_t)sb.st_size + 1 : 1;
    char *buf = malloc(cap);
    size_t n = buf ? fread(buf, 1, cap - 1, fp) : 0;
    fclose(fp);
    if (!buf)
        return 0;
    buf[n] = '\0';
    int listed = strstr(buf, "\"headneck_output_set\"") && strstr(buf, want);
    free(buf);
    return listed;
}

int hn_mme_written_by_headneck(const char *dir, const char *number)
{
    char p[PATH_MAX * 2], name[PATH_MAX];
    snprintf(p, sizeof p, "%s/%s", dir, HN_OUTSET_MANIFEST);
    snprintf(name, sizeof name, "%s.mme", number);
    if (manifest_lists(p, name)) /* export-mme's own set */
        return 1;
    /* a run's set that holds the test's folder (simulate, validate --format iso-mme) */
    char d[PATH_MAX];
    snprintf(d, sizeof d, "%s", dir);
    for (size_t l = strlen(d); l > 1 && d[l - 1] == '/'; l--)
        d[l - 1] = '\0';
    char *slash = strrchr(d, '/');
    const char *base = slash ? slash + 1 : d;
    snprintf(name, sizeof name, "%s/%s.mme", base, number);
    if (slash)
        *slash = '\0';
    snprintf(p, sizeof p, "%s/%s", slash ? (d[0] ? d : "/") : ".", HN_OUTSET_MANIFEST);
    return manifest_lists(p, name);
}

int hn_mme_folder_holds_test(const char *dir, const char *number)
{
    return test_folder(dir, number, 1, 0, NULL, "");
}

hn_status hn_mme_find_test_file(const char *dir, char *out, size_t len)
{
    DIR *d = is_dir(dir) ? opendir(dir) : NULL;
    if (!d)
        return hn_error(HN_ERR_IO, "%s: not a folder", dir);
    struct dirent *e;
    int found = 0;
    char first[256] = "";
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l > 4 && strcasecmp(e->d_name + l - 4, ".mme") == 0) {
            if (!found++)
                snprintf(first, sizeof first, "%s", e->d_name);
            else
                break;
        }
    }
    closedir(d);
    if (found != 1)
        return hn_error(HN_ERR_INVALID, "%s: expected one ISO-MME test file (TEST.mme), found %s",
                        dir, found ? "more than one" : "none");
    int n = snprintf(out, len, "%s/%s", dir, first);
    if (n < 0 || (size_t)n >= len)
        return hn_error(HN_ERR_ARG, "%s/%s: path too long", dir, first);
    return HN_OK;
}

/* The channel file's header fields, in the order of a channel file of a
 * real test archive (pyisomme's data/tests/ascii/Channel/test.001, an NHTSA
 * channel; isomme.h, WRITTEN FORM). Values the channel does not give are
 * NOVALUE; fields of the channel not in this list follow, before the data. */
static const char *const CHANNEL_FIELD_ORDER[] = {
    "Channel code",
    "Laboratory channel code",
    "Customer channel code",
    "Reference channel",
    "Reference channel name",
    "Data source",
    "Test object number",
    "Name of the channel",
    "Location",
    "Direction",
    "Pre-filter type",
    "Channel frequency class",
    "Cut off frequency",
    "Reference system",
    "Transducer type",
    "Transducer id",
    "Transducer natural frequency",
    "Transducer damping ratio",
    "Offset post test",
    "Channel amplitude class",
    "Sampling interval",
    "Unit",
    "Time of first sample",
    "Number of samples",
    "First global maximum value",
    "Time of maximum value",
    "First global minimum value",
    "Time of minimum value",
    "Dimension",
    "Bit resolution",
    "Start offset interval",
    "End offset interval",
    "Data status",
};
#define N_CHANNEL_FIELDS (sizeof CHANNEL_FIELD_ORDER / sizeof *CHANNEL_FIELD_ORDER)

/* The value of standard field k for channel c into buf: computed from the
 * channel (code, name, time base, unit, count, extremes) or its own field. */
static const char *channel_field_value(const hn_mme_channel *c, size_t k, char *buf, size_t len)
{
    const char *nm = CHANNEL_FIELD_ORDER[k];
    size_t imax = 0, imin = 0;
    for (size_t i = 1; i < c->n; i++) {
        if (c->v[i] > c->v[imax])
            imax = i;
        if (c->v[i] < c->v[imin])
            imin = i;
    }
    if (!strcmp(nm, "Channel code"))
        return c->code;
    if (!strcmp(nm, "Name of the channel"))
        return c->name;
    if (!strcmp(nm, "Unit"))
        return c->unit;
    /* implicit: the times are t0 + i dt (the reader of pyisomme, for one,
     * counts on this field to place the samples) */
    if (!strcmp(nm, "Reference channel"))
        return "implicit";
    if (!strcmp(nm, "Sampling interval"))
        format_exact(buf, len, c->dt_s, 0);
    else if (!strcmp(nm, "Time of first sample"))
        format_exact(buf, len, c->t0_s, 0);
    else if (!strcmp(nm, "Number of samples"))
        snprintf(buf, len, "%zu", c->n);
    else if (!strcmp(nm, "First global maximum value"))
        format_exact(buf, len, c->v[imax], 1);
    else if (!strcmp(nm, "Time of maximum value"))
        format_sample_time(buf, len, c, imax);
    else if (!strcmp(nm, "First global minimum value"))
        format_exact(buf, len, c->v[imin], 1);
    else if (!strcmp(nm, "Time of minimum value"))
        format_sample_time(buf, len, c, imin);
    else {
        const char *v = hn_mme_fields_get(&c->fields, nm);
        if (v && *v)
            return v;
        if (!strcmp(nm, "Dimension"))
            snprintf(buf, len, "%.2s", c->code + 12);
        else if (!strcmp(nm, "Direction"))
            snprintf(buf, len, "%c", c->code[14]);
        else
            snprintf(buf, len, "NOVALUE");
    }
    return buf;
}

static hn_status write_channel(const hn_mme_channel *c, hn_outset *set, const char *name)
{
    hn_outfile f;
    HN_TRY(open_out(set, name, &f));
    FILE *fp = f.fp;
    char buf[64];
    for (size_t k = 0; k < N_CHANNEL_FIELDS; k++)
        put_field(fp, CHANNEL_FIELD_ORDER[k], channel_field_value(c, k, buf, sizeof buf));
    for (int i = 0; i < c->fields.n; i++) {
        const char *nm = c->fields.f[i].name;
        int standard = 0;
        for (size_t k = 0; k < N_CHANNEL_FIELDS && !standard; k++)
            standard = name_equal(nm, CHANNEL_FIELD_ORDER[k]);
        if (!standard)
            put_field(fp, nm, c->fields.f[i].value);
    }
    for (size_t i = 0; i < c->n; i++) {
        format_exact(buf, sizeof buf, c->v[i], 1);
        fprintf(fp, "%s" MME_EOL, buf);
    }
    return hn_out_commit(&f);
}

/* What a test must be before anything of it is written (where: for messages). */
static hn_status check_writable(const hn_mme_test *t, const char *where)
{
    if (t->nchan > 999)
        return hn_error(HN_ERR_ARG, "%s: %d channels; the writer numbers at most 999", where,
                        t->nchan);
    for (int i = 0; i < t->nchan; i++)
        for (size_t k = 0; k < t->chan[i].n; k++)
            if (!isfinite(t->chan[i].v[k]))
                return hn_error(HN_ERR_INVALID,
                                "%s: channel %03d (%s) sample %zu (t = %g s) is %g, not finite; "
                                "nothing written",
                                where, i + 1, t->chan[i].code, k + 1,
                                t->chan[i].t0_s + (double)k * t->chan[i].dt_s, t->chan[i].v[k]);
    return HN_OK;
}

hn_status hn_mme_write_set(const hn_mme_test *t, hn_outset *set, const char *prefix)
{
    char where[PATH_MAX * 2], name[PATH_MAX];
    snprintf(where, sizeof where, "%s/%s", hn_outset_dir(set) ? hn_outset_dir(set) : "",
             prefix ? prefix : "");
    HN_TRY(check_writable(t, where));
    prefix = prefix ? prefix : "";
    /* the test file */
    hn_outfile f;
    snprintf(name, sizeof name, "%s%s.mme", prefix, t->number);
    HN_TRY(open_out(set, name, &f));
    for (int i = 0; i < t->fields.n; i++)
        put_field(f.fp, t->fields.f[i].name, t->fields.f[i].value);
    HN_TRY(hn_out_commit(&f));
    /* the channel list */
    snprintf(name, sizeof name, "%sChannel/%s.chn", prefix, t->number);
    HN_TRY(open_out(set, name, &f));
    for (int i = 0; i < t->chn_fields.n; i++)
        if (!name_equal(t->chn_fields.f[i].name, "Number of channels"))
            put_field(f.fp, t->chn_fields.f[i].name, t->chn_fields.f[i].value);
    char val[32];
    snprintf(val, sizeof val, "%d", t->nchan);
    put_field(f.fp, "Number of channels", val);
    for (int i = 0; i < t->nchan; i++) {
        char nm[64];
        snprintf(nm, sizeof nm, "Name of channel %03d", i + 1);
        /* "CODE / name", the name whole (put_field writes it as it comes) */
        fprintf(f.fp, "%-28s:%s / ", nm, t->chan[i].code);
        put_field_value(f.fp, t->chan[i].name);
    }
    HN_TRY(hn_out_commit(&f));
    /* the channels, numbered in order */
    for (int i = 0; i < t->nchan; i++) {
        snprintf(name, sizeof name, "%sChannel/%s.%03d", prefix, t->number, i + 1);
        HN_TRY(write_channel(&t->chan[i], set, name));
    }
    return HN_OK;
}

hn_status hn_mme_write(const hn_mme_test *t, const char *dir)
{
    return hn_mme_write_cmd(t, dir, NULL);
}

hn_status hn_mme_write_cmd(const hn_mme_test *t, const char *dir_in, const char *command)
{
    char dir[4096];
    if (snprintf(dir, sizeof dir, "%s", dir_in) >= (int)sizeof dir)
        return hn_error(HN_ERR_IO, "%.200s...: path too long (%zu bytes; at most %zu)", dir_in,
                        strlen(dir_in), sizeof dir - 1);
    for (size_t l = strlen(dir); l > 1 && dir[l - 1] == '/'; l--)
        dir[l - 1] = '\0';
    HN_TRY(check_writable(t, dir)); /* before anything is created */
    int existed = is_dir(dir);
    if (!existed && access(dir, F_OK) == 0)
        return hn_error(HN_ERR_IO, "%s: exists and is not a folder", dir);
    if (existed && !test_folder(dir, t->number, 1, 0, NULL, ""))
        return hn_error(HN_ERR_IO,
                        "%s: the folder is not empty: it holds files other than test %s's (an "
                        "ISO-MME test is written into a new or empty folder, or over an earlier "
                        "write of the same test)",
                        dir, t->number);
    if (existed && hn_mme_holds_files(dir, 1) && !hn_mme_written_by_headneck(dir, t->number))
        return hn_error(HN_ERR_IO,
                        "%s: holds test %s, not written by headneck (no manifest.json of an "
                        "earlier export lists %s.mme): a test that may be measured data is never "
                        "written over; give a new or empty folder",
                        dir, t->number, t->number);
    if (!existed && mkdir(dir, 0777) != 0)
        return hn_error(HN_ERR_IO, "%s: cannot create the folder: %s", dir, strerror(errno));
    hn_outset *set = NULL;
    hn_status st = hn_outset_begin(dir, command ? command : "headneck (an ISO-MME test)", &set);
    if (st == HN_OK && (st = hn_mme_write_set(t, set, "")) == HN_OK && existed &&
        !test_folder(dir, t->number, 1, t->nchan, set, "")) /* an earlier, longer test's */
        st = hn_error(HN_ERR_IO, "%s: %s", dir, hn_last_error());
    if (st != HN_OK)
        hn_outset_abort(set);
    else
        st = hn_outset_commit(set);
    if (st != HN_OK && !existed) { /* leave no folder behind */
        char lock[PATH_MAX];
        int n = snprintf(lock, sizeof lock, "%s/%s", dir, HN_OUTSET_LOCK);
        if (n > 0 && (size_t)n < sizeof lock) /* never a cut name: it would be another file */
            unlink(lock);
        rmdir(dir);
    }
    return st;
}

/* ---- numerical helpers ---------------------------------------------------------------- */

hn_status hn_mme_resample(const hn_mme_channel *c, const double *t_out, size_t n_out, double *out)
{
    if (!isfinite(c->si_factor))
        return hn_error(HN_ERR_INVALID, "%s: channel %s (unit '%s') has no SI conversion", c->path,
                        c->code, c->unit);
    const double eps = 1e-9; /* s: rounding of times written in decimal */
    const double t_last = c->t0_s + (double)(c->n - 1) * c->dt_s;
    for (size_t k = 0; k < n_out; k++) {
        double t = t_out[k];
        if (t < c->t0_s - eps || t > t_last + eps)
            return hn_error(HN_ERR_INVALID, "%s: channel %s covers %.6g .. %.6g ms, not %.6g ms",
                            c->path, c->code, c->t0_s * 1e3, t_last * 1e3, t * 1e3);
        if (c->n == 1) {
            out[k] = c->v[0] * c->si_factor;
            continue;
        }
        double u = (t - c->t0_s) / c->dt_s;
        if (u < 0.0)
            u = 0.0;
        size_t i = (size_t)floor(u);
        if (i > c->n - 2)
            i = c->n - 2;
        double f = u - (double)i;
        if (f > 1.0)
            f = 1.0;
        out[k] = (c->v[i] + f * (c->v[i + 1] - c->v[i])) * c->si_factor;
    }
    return HN_OK;
}

void hn_mme_derivative(const double *y, size_t n, double h, double *dy)
{
    if (n == 2) {
        dy[0] = dy[1] = (y[1] - y[0]) / h;
        return;
    }
    for (size_t i = 1; i + 1 < n; i++)
        dy[i] = (y[i + 1] - y[i - 1]) / (2.0 * h);
    dy[0] = (-3.0 * y[0] + 4.0 * y[1] - y[2]) / (2.0 * h);
    dy[n - 1] = (3.0 * y[n - 1] - 4.0 * y[n - 2] + y[n - 3]) / (2.0 * h);
}

void hn_mme_integrate(const double *y, size_t n, double h, double y0, double *out)
{
    out[0] = y0;
    for (size_t i = 1; i < n; i++)
        out[i] = out[i - 1] + 0.5 * h * (y[i - 1] + y[i]);
}

/*
 * A body-fixed accelerometer on T1, in the sled frame S (SAE J211 axes: x
 * forward, y right, z down; S is level and only translates, so its axes are
 * inertial directions).
 *  1. An accelerometer measures the specific force f = a - g⃗, a the absolute
 *     acceleration of its origin, g⃗ the gravitational acceleration; in S,
 *     g⃗ = (0, 0, +g) (down is +z). At rest a = 0, so an upright sensor reads
 *     f = (0, 0, -g): -1 g on its z axis, as NHTSA's J211 polarity check
 *     says (an axis pointing away from the earth reads +1 g).
 *  2. T1's axes B (x' forward, z' down at θ = 0) are turned by θ about y;
 *     J211's right-handed +y rotation takes x toward -z (up), i.e. positive
 *     θ is rearward rotation, extension, as in S. B components -> S
 *     components: v_S = R(θ) v_B with R = [[cos θ, sin θ], [-sin θ, cos θ]]
 *     acting on (x, z) (the x' axis is (cos θ, -sin θ) in S: tilted up).
 *  3. The sensor reports f_B = Rᵀ(θ) (a_S - g⃗), hence
 *     a_S = R(θ) f_B + g⃗:
 *        a_x =  f_x' cos θ + f_z' sin θ
 *        a_z = -f_x' sin θ + f_z' cos θ + g.
 *  Check: T1 at rest leaned back by θ reads f_x' = g sin θ, f_z' = -g cos θ,
 *  which gives a_x = 0, a_z = -g sin²θ - g cos²θ + g = 0.
 */
void hn_mme_body_to_sled(double fx, double fz, double th, double g, double *ax, double *az)
{
    double c = cos(th), s = sin(th);
    *ax = fx * c + fz * s;
    *az = -fx * s + fz * c + g;
}
