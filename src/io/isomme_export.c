/* isomme_export.c - a simulation CSV written as an ISO-MME test through a
 * table of its columns' channel codes, and the test folders written beside
 * CSVs (isomme.h). */
#include "io/isomme.h"
#include "base/base.h"
#include "io/csv.h"

#include <sys/stat.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int valid_number(const char *s)
{
    if (!*s || *s == '.') /* '.', '..' or '.x' would name hidden files, or no file */
        return 0;
    for (; *s; s++)
        if (!(*s >= 'A' && *s <= 'Z') && !(*s >= 'a' && *s <= 'z') && !(*s >= '0' && *s <= '9') &&
            *s != '_' && *s != '-' && *s != '.')
            return 0;
    return 1;
}

/* A printf-formatted string of any length, malloc'ed (NULL: out of memory):
 * values that hold paths, command lines and the CSV's own lines are never
 * cut. */
static char *dup_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static char *dup_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *v = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (v) {
        va_start(ap, fmt);
        vsnprintf(v, (size_t)n + 1, fmt, ap);
        va_end(ap);
    }
    return v;
}

/* Add the field name with value v (taken: freed here); v NULL: out of memory. */
static hn_status fields_add_owned(hn_mme_fields *fs, const char *name, char *v)
{
    hn_status st = v ? hn_mme_fields_add(fs, name, v) : hn_error(HN_ERR_NOMEM, "out of memory");
    free(v);
    return st;
}

/* The test file's identification: the fields every ISO-MME test file has,
 * in the order archives write them; title and obj as made below. */
static hn_status identification_table(hn_mme_test *t, const char *title, const char *obj)
{
    char date[32];
    time_t now = time(NULL);
    strftime(date, sizeof date, "%Y-%m-%d", localtime(&now));
    const char *const F[][2] = {
        {"Data format edition number", "1.6"},
        {"Laboratory name", "headneck (numerical simulation)"},
        {"Laboratory contact name", "NOVALUE"},
        {"Laboratory test ref. number", t->number},
        {"Customer name", "NOVALUE"},
        {"Customer test ref. number", "NOVALUE"},
        {"Customer project ref. number", "NOVALUE"},
        {"Title", title},
        {"Medium No./number of media", "1/1"},
        {"Type of the test", "Rear impact sled test, numerical simulation"},
        {"Regulation", "NOVALUE"},
        {"Date of the test", date},
        {"Number of test objects", "1"},
        {"Name of test object 1", obj},
    };
    hn_status st = HN_OK;
    for (size_t i = 0; i < sizeof F / sizeof *F && st == HN_OK; i++)
        st = hn_mme_fields_add(&t->fields, F[i][0], F[i][1]);
    return st;
}

/* The identification from the simulation's provenance lines (model, case,
 * synthetic), whole whatever their length. */
static hn_status identification_fields(hn_mme_test *t, const hn_table *tab)
{
    /* a provenance value is no longer than the comments that hold it */
    size_t clen = strlen(tab->comments ? tab->comments : "") + 1;
    char *model = malloc(clen), *kase = malloc(clen), *synth = malloc(clen);
    char *title = NULL, *obj = NULL;
    if (model && kase && synth) {
        /* each value fits (clen): found or not, never cut */
        const char *m = hn_table_comment_value(tab, "model", model, clen) > 0 ? model : NULL;
        const char *k = hn_table_comment_value(tab, "case", kase, clen) > 0 ? kase : NULL;
        const char *sy = hn_table_comment_value(tab, "synthetic", synth, clen) > 0 ? synth : NULL;
        title = dup_printf("headneck simulation%s%s%s%s%s", m ? ", model " : "", m ? m : "",
                           k ? ", case " : "", k ? k : "",
                           sy && !strcmp(sy, "yes") ? " (SYNTHETIC input or load case)" : "");
        obj = dup_printf("headneck %s head-neck model (numerical)", m ? m : "");
    }
    hn_status st = title && obj ? identification_table(t, title, obj)
                                : hn_error(HN_ERR_NOMEM, "out of memory");
    free(model);
    free(kase);
    free(synth);
    free(title);
    free(obj);
    return st;
}

/* The columns that have no channel, named in comments of at most ~200
 * characters (a longer column name in a comment of its own, whole). */
static hn_status left_out_fields(hn_mme_test *t, const hn_table *tab, const int *used)
{
    static const char head[] = "not exported (no ISO-MME channel):";
    size_t longest = 0;
    for (int j = 1; j < tab->ncol; j++)
        if (!used[j] && strlen(tab->names[j]) > longest)
            longest = strlen(tab->names[j]);
    /* a comment holds head, then names while it is at most 200 characters,
     * then one more: sizeof head + 201 + 1 + longest bytes at most */
    char *line = malloc(sizeof head + 202 + longest + 1);
    if (!line)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    hn_status st = HN_OK;
    line[0] = '\0';
    for (int j = 1; j < tab->ncol && st == HN_OK; j++) {
        if (used[j])
            continue;
        if (line[0] && strlen(line) + strlen(tab->names[j]) > 200) {
            st = hn_mme_fields_add(&t->fields, "Comments", line);
            line[0] = '\0';
        }
        if (!line[0])
            strcpy(line, head);
        strcat(line, " ");
        strcat(line, tab->names[j]);
    }
    if (st == HN_OK && line[0])
        st = hn_mme_fields_add(&t->fields, "Comments", line);
    free(line);
    return st;
}

/* The test file's comments: provenance, the codes' conventions, the
 * simulation's own provenance lines and the columns left out. */
static hn_status comment_fields(hn_mme_test *t, const hn_table *tab, const char *csv,
                                const int *used, const char *made_by)
{
    hn_status st = fields_add_owned(&t->fields, "Comments",
                                    dup_printf("exported from %s by %s", hn_out_name(csv),
                                               made_by ? made_by : "headneck export-mme"));
    if (st == HN_OK)
        st = hn_mme_fields_add(&t->fields, "Comments",
                               "codes: test object 1 (S, the sled, for its acceleration), "
                               "position 0, SAE J211 "
                               "axes (x forward, y right, z down; +Y rotation rearward = "
                               "extension), filter class 0 (unfiltered) unless noted; 2HRT is a "
                               "laboratory-specific main location");
    /* the simulation's provenance lines, one comment each (they say whether
     * the input was synthetic) */
    for (const char *p = tab->comments; st == HN_OK && p && *p;) {
        const char *e = strchr(p, '\n');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        if (l)
            st = fields_add_owned(&t->fields, "Comments",
                                  dup_printf("simulation CSV: %.*s", (int)l, p));
        p = e ? e + 1 : NULL;
    }
    return st == HN_OK ? left_out_fields(t, tab, used) : st;
}

/* The test file's fields: identification, provenance, the columns left out.
 * Names as ISO-MME writers and archives spell them (isomme.h, WRITTEN FORM);
 * a "Comments" field may repeat. */
static hn_status test_fields(hn_mme_test *t, const hn_table *tab, const char *csv, const int *used,
                             const char *made_by)
{
    HN_TRY(identification_fields(t, tab));
    HN_TRY(comment_fields(t, tab, csv, used, made_by));
    return hn_mme_fields_add(&t->chn_fields, "Instrumentation standard",
                             "SAE J211 sign convention (numerical simulation, no transducers)");
}

/* A channel's own fields (the writer adds code, name, time base, unit,
 * count and extremes). "Data source: calculated" as archives mark channels
 * computed rather than measured; "Reference system: local" for the upper-
 * neck loads (the head's frame, as a load cell's), NOVALUE for the sled-
 * frame kinematics (no coded value for a translating, non-rotating frame
 * is known to us; each channel's Comments say which frame it is). */
static hn_status channel_fields(hn_mme_channel *c, const hn_mme_export_channel *e,
                                const char *column)
{
    int load = e->code[12] == 'F' || e->code[12] == 'M';
    char loc[16];
    snprintf(loc, sizeof loc, "%.10s", e->code + 2);
    const char *const F[][2] = {
        {"Laboratory channel code", column},
        {"Customer channel code", "NOVALUE"},
        {"Data source", "calculated"},
        {"Test object number", "1"},
        {"Location", loc},
        {"Channel frequency class", e->cfc},
        {"Reference system", load ? "local" : "NOVALUE"},
        {"Data status", "ok"},
        {"Comments", e->note},
    };
    hn_status st = HN_OK;
    for (size_t i = 0; i < sizeof F / sizeof *F && st == HN_OK; i++)
        st = hn_mme_fields_add(&c->fields, F[i][0], F[i][1]);
    return st;
}

/* The time column's uniform step (ms) into *dt_ms. */
static hn_status uniform_step(const hn_table *tab, const char *csv, const double *time_ms,
                              double *dt_ms)
{
    if (tab->nrow < 2)
        return hn_error(HN_ERR_INVALID, "a simulation needs at least two rows");
    *dt_ms = time_ms[1] - time_ms[0];
    for (size_t i = 1; i < tab->nrow; i++) {
        double d = time_ms[i] - time_ms[i - 1];
        if (!(*dt_ms > 0) || fabs(d - *dt_ms) > 1e-6 * *dt_ms + 1e-9)
            return hn_error(HN_ERR_INVALID,
                            "%s: data row %zu: time_ms steps by %g ms, the first step by %g ms; "
                            "ISO-MME channels need a uniform sampling interval",
                            csv, i + 1, d, *dt_ms);
    }
    return HN_OK;
}

/* The channels of map the table has, into test t; used[j]: column j exported. */
static hn_status add_channels(hn_mme_test *t, const hn_table *tab, const char *csv,
                              const hn_mme_export_channel *map, int nmap, const double *time_ms,
                              double dt_ms, int *used, int *nout)
{
    used[0] = 1; /* time_ms */
    *nout = 0;
    for (int k = 0; k < nmap; k++) {
        const hn_mme_export_channel *e = &map[k];
        int j = hn_table_find(tab, e->column);
        if (j < 0)
            continue;
        used[j] = 1;
        hn_mme_channel *c;
        HN_TRY(hn_mme_add_channel(t, e->code, e->name, e->unit, time_ms[0] * 1e-3, dt_ms * 1e-3,
                                  tab->nrow, tab->col[j], &c));
        HN_TRY(channel_fields(c, e, tab->names[j]));
        (*nout)++;
    }
    if (*nout == 0)
        return hn_error(HN_ERR_INVALID,
                        "%s: none of the exported columns (%s, %s, %s, ...) is in the CSV", csv,
                        map[0].column, map[1].column, map[2].column);
    return HN_OK;
}

/* Where an export goes: a folder of its own, or a caller's output set. */
typedef struct export_dest {
    const char *dir;
    hn_outset *set;
    const char *prefix;
} export_dest;

/* The test's channels and fields from the table, written to d. */
static hn_status export_table(const hn_table *tab, const char *csv,
                              const hn_mme_export_channel *map, int nmap, const char *number,
                              const char *made_by, const export_dest *d, hn_mme_export_summary *sum)
{
    const double *time_ms = hn_table_require(tab, HN_TIME_COLUMN);
    if (!time_ms)
        return HN_ERR_INVALID; /* the message names the column */
    double dt_ms = 0;
    HN_TRY(uniform_step(tab, csv, time_ms, &dt_ms));
    int *used = calloc((size_t)tab->ncol, sizeof *used);
    if (!used)
        return hn_error(HN_ERR_NOMEM, "out of memory");
    hn_mme_test *t = NULL;
    int nout = 0;
    hn_status st = hn_mme_new(number, &t);
    if (st == HN_OK)
        st = add_channels(t, tab, csv, map, nmap, time_ms, dt_ms, used, &nout);
    if (st == HN_OK)
        st = test_fields(t, tab, csv, used, made_by);
    if (st == HN_OK)
        st = d->set ? hn_mme_write_set(t, d->set, d->prefix) : hn_mme_write_cmd(t, d->dir, made_by);
    if (st == HN_OK) {
        *sum = (hn_mme_export_summary){.nchannel = nout, .nsample = tab->nrow, .dt_ms = dt_ms};
        for (int j = 0; j < tab->ncol; j++)
            sum->left_out += !used[j];
    }
    free(used);
    hn_mme_free(t);
    return st;
}

hn_status hn_mme_export_number(const char *csv, const char *number, char *out, size_t len)
{
    if (!number) { /* the CSV's name without its extension */
        const char *b = strrchr(csv, '/');
        b = b ? b + 1 : csv;
        const char *dot = strrchr(b, '.');
        snprintf(out, len, "%.*s", (int)(dot && dot != b ? dot - b : (long)strlen(b)), b);
    } else {
        snprintf(out, len, "%s", number);
    }
    if (!valid_number(out) || strlen(out) > 200)
        return hn_error(HN_ERR_ARG,
                        "test number '%s': use letters, digits, '_', '-' and '.', not first (it "
                        "names the files)%s",
                        out, number ? "" : "; give one with --test-number");
    return HN_OK;
}

hn_status hn_mme_export_csv(const char *csv, const hn_mme_export_channel *map, int nmap,
                            const char *number, const char *made_by, const char *dir,
                            hn_mme_export_summary *sum)
{
    char num[256];
    memset(sum, 0, sizeof *sum);
    HN_TRY(hn_mme_export_number(csv, number, num, sizeof num));
    hn_table tab;
    HN_TRY(hn_table_read(csv, &tab));
    export_dest d = {dir, NULL, NULL};
    hn_status st = export_table(&tab, csv, map, nmap, num, made_by, &d, sum);
    hn_table_free(&tab);
    return st;
}

hn_status hn_mme_export_csv_set(const char *csv, const hn_mme_export_channel *map, int nmap,
                                const char *number, const char *made_by, hn_outset *set,
                                const char *prefix, hn_mme_export_summary *sum)
{
    char num[256];
    memset(sum, 0, sizeof *sum);
    HN_TRY(hn_mme_export_number(csv, number, num, sizeof num));
    hn_table tab;
    HN_TRY(hn_table_read(csv, &tab));
    export_dest d = {NULL, set, prefix};
    hn_status st = export_table(&tab, csv, map, nmap, num, made_by, &d, sum);
    hn_table_free(&tab);
    return st;
}

/* ---- the test folder beside a CSV --------------------------------------------------- */

hn_status hn_mme_dir_beside(const char *csv, char *dir, size_t len)
{
    size_t l = strlen(csv);
    if (l > 4 && !strcmp(csv + l - 4, ".csv"))
        l -= 4;
    int n = snprintf(dir, len, "%.*s_mme", (int)l, csv);
    if (n < 0 || (size_t)n >= len) /* a cut name would be another folder */
        return hn_error(HN_ERR_ARG,
                        "%.200s...: the test folder beside it (%zu bytes) is longer than %zu bytes",
                        csv, l + 4, len - 1);
    return HN_OK;
}

hn_status hn_mme_replace_beside(const char *csv, char *dir, size_t len)
{
    HN_TRY(hn_mme_dir_beside(csv, dir, len));
    const char *b = strrchr(csv, '/');
    b = b ? b + 1 : csv;
    char number[256];
    size_t bl = strlen(b) > 4 && !strcmp(b + strlen(b) - 4, ".csv") ? strlen(b) - 4 : strlen(b);
    if (bl >= sizeof number) /* longer than a file name can be */
        return hn_error(HN_ERR_ARG, "%.200s...: a test number of %zu bytes; at most %zu", csv, bl,
                        sizeof number - 1);
    snprintf(number, sizeof number, "%.*s", (int)bl, b);
    struct stat sb;
    if (stat(dir, &sb) != 0)
        return HN_OK; /* a new folder */
    if (!S_ISDIR(sb.st_mode))
        return hn_error(HN_ERR_IO, "%s: exists and is not a folder", dir);
    if (!hn_mme_folder_holds_test(dir, number))
        return hn_error(HN_ERR_IO,
                        "%s: holds files other than test %s's; not replaced (remove it or choose "
                        "another --out)",
                        dir, number);
    if (hn_mme_holds_files(dir, 1) && !hn_mme_written_by_headneck(dir, number))
        return hn_error(HN_ERR_IO,
                        "%s: holds test %s, not written by headneck (no manifest.json of an "
                        "earlier run lists it): a test that may be measured data is never written "
                        "over; choose another --out",
                        dir, number);
    return HN_OK;
}
