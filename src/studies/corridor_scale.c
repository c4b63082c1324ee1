/*
 * corridor_scale.c - a load case's corridors and pulse scaled by dimensional
 * analysis (see corridor_scale.h).
 *
 * The corridor file is rewritten in its own form rather than loaded and
 * written anew: loading keeps one source and drops the rest, the mean
 * curves' labels and the file's comments, and the bundled outlines are data
 * someone else digitised, to be passed on as they are with only their
 * numbers scaled.
 */
#include "studies/corridor_scale.h"
#include "studies/modelfile.h"

#include "assess/corridor.h"
#include "assess/corridor_label.h"
#include "base/base.h"
#include "io/csv.h"
#include "model/channels.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLS 256
#define MAX_SOURCES 16

int hn_corridor_unit_factor(const hn_scale_factors *f, const char *unit, double *k)
{
    const double L = f->L, M = f->M, T = f->T;
    static const char *const name[] = {"ms",     "s", "mm", "deg",  "mps2",
                                       "radps2", "N", "Nm", "m2ps2"};
    const double factor[] = {T,
                             T,
                             L,
                             1.0,
                             L / (T * T),
                             1.0 / (T * T),
                             M * L / (T * T),
                             M * L * L / (T * T),
                             (L / T) * (L / T)};
    for (size_t i = 0; i < sizeof name / sizeof name[0]; i++)
        if (unit && !strcmp(unit, name[i])) {
            *k = factor[i];
            return 1;
        }
    return 0;
}

/* The factor of a channel's values (its unit's), or an error naming what. */
static hn_status channel_factor(const hn_scale_factors *f, const char *channel, const char *what,
                                double *k)
{
    const hn_channel_info *ci = hn_channel_lookup(channel, NULL, 0);
    if (!ci)
        return hn_error(HN_ERR_INVALID, "%s: '%s' is not a channel headneck knows", what, channel);
    if (!hn_corridor_unit_factor(f, ci->unit, k))
        return hn_error(HN_ERR_INVALID,
                        "%s: channel '%s' (unit '%s') has no dimensional scaling rule (only times, "
                        "lengths, angles, accelerations, forces, moments and NIC scale)",
                        what, channel, ci->unit);
    return HN_OK;
}

/* ---- what every file's header says ------------------------------------------------ */

typedef struct job {
    const hn_corridor_scale_request *req;
    hn_loadcase *lc;
    hn_scale_factors f;
    hn_sbuf header;       /* '#' lines, each ending in '\n' */
    const char *comments; /* the input's own comments, for its header */
} job;

static void header_lines(job *j)
{
    const hn_corridor_scale_request *r = j->req;
    const hn_scale_factors *f = &j->f;
    hn_sbuf *b = &j->header;
    char lab[2048];
    hn_sbuf_printf(b,
                   "# Derived by `headneck scale-corridors` (docs/corridors.md, docs/model.md "
                   "§15.3) from load case %s: its corridors %s and its input %s, every number "
                   "dimensionally scaled; nothing else changed.\n",
                   r->loadcase, hn_loadcase_corridors_path(j->lc), hn_loadcase_input_path(j->lc));
    if (r->command)
        hn_sbuf_printf(b, "# Command: %s\n", r->command);
    hn_sbuf_printf(b,
                   "# Rule: dimensional analysis (Mertz 1984; Irwin & Mertz 1997): lambda_L = S / "
                   "S0 (stature), lambda_M = M / M0 (body mass), equal tissue modulus lambda_E = "
                   "1, lambda_rho = lambda_M / lambda_L^3, lambda_T = lambda_L sqrt(lambda_rho / "
                   "lambda_E).\n");
    hn_sbuf_printf(b, "# From (S0, M0): %.6g cm, %.6g kg: %s\n", r->from_stature_cm,
                   r->from_body_mass_kg, r->from_text);
    hn_sbuf_printf(b, "# To (S, M): %.6g cm, %.6g kg: %s\n", r->to_stature_cm, r->to_body_mass_kg,
                   r->to_text);
    if (r->assumption)
        hn_sbuf_printf(b, "# Assumption: %s\n", r->assumption);
    hn_sbuf_printf(b,
                   "# Factors: lambda_L = %.6g, lambda_M = %.6g, lambda_rho = %.6g, lambda_T = "
                   "%.6g. Times x lambda_T; lengths x lambda_L; angles unchanged; velocities x "
                   "lambda_L/lambda_T = %.6g; accelerations x lambda_L/lambda_T^2 = %.6g; angular "
                   "accelerations x 1/lambda_T^2 = %.6g; forces x lambda_M lambda_L/lambda_T^2; "
                   "moments x lambda_M lambda_L^2/lambda_T^2.\n",
                   f->L, f->M, f->rho, f->T, f->L / f->T, f->L / (f->T * f->T),
                   1.0 / (f->T * f->T));
    hn_corridor_scaling_label(j->lc, 1, lab, sizeof lab);
    hn_sbuf_printf(b, "# The source corridors' own relation to their specimens' size: %s\n",
                   lab[0] ? lab : "not stated by the load case");
    if (r->source)
        hn_sbuf_printf(b, "# Corridors: only the columns of source '%s' are kept.\n", r->source);
}

/* The header, then the source file's comments (text: '\n'-joined, no '#'). */
static void write_header(FILE *fp, const job *j, const char *comments)
{
    fputs(j->header.s ? j->header.s : "", fp);
    if (!comments || !*comments)
        return;
    fputs("# --- the source file's comments follow ---\n", fp);
    for (const char *p = comments; *p;) {
        size_t n = strcspn(p, "\n");
        fprintf(fp, "#%s%.*s\n", *p == ' ' || !n ? "" : " ", (int)n, p);
        p += n + (p[n] == '\n');
    }
}

/* ---- the corridors: a table (forms a, b) ------------------------------------------ */

static hn_status table_factor(const job *j, const hn_table *t, int c, double *k)
{
    const char *name = t->names[c];
    if (!strcmp(name, HN_TIME_COLUMN)) {
        *k = j->f.T;
        return HN_OK;
    }
    static const char *const suffix[] = {"_lo", "_hi", "_mean", "_sd"};
    char what[PATH_MAX + 64];
    snprintf(what, sizeof what, "%s: column '%s'", t->path, name);
    for (int s = 0; s < 4; s++) {
        size_t a = strlen(name), b = strlen(suffix[s]);
        if (a > b && !strcmp(name + a - b, suffix[s])) {
            char stem[HN_NAME_LEN];
            snprintf(stem, sizeof stem, "%.*s", (int)(a - b), name);
            return channel_factor(&j->f, stem, what, k);
        }
    }
    return hn_error(HN_ERR_INVALID, "%s is not time_ms or <channel>_lo, _hi, _mean, _sd", what);
}

static hn_status scale_table(job *j, const char *in, FILE *fp)
{
    hn_table t;
    HN_TRY(hn_table_read(in, &t));
    double k[MAX_COLS];
    hn_status st = t.ncol > MAX_COLS
                     ? hn_error(HN_ERR_INVALID, "%s: more than %d columns", in, MAX_COLS)
                     : HN_OK;
    for (int c = 0; !st && c < t.ncol; c++)
        st = table_factor(j, &t, c, &k[c]);
    if (!st) {
        write_header(fp, j, t.comments);
        for (int c = 0; c < t.ncol; c++)
            fprintf(fp, "%s%s", c ? "," : "", t.names[c]);
        fputc('\n', fp);
        for (size_t i = 0; i < t.nrow; i++)
            for (int c = 0; c < t.ncol; c++)
                fprintf(fp, "%.10g%s", k[c] * t.col[c][i], c + 1 < t.ncol ? "," : "\n");
    }
    hn_table_free(&t);
    return st;
}

/* ---- the corridors: outlines (form c) ------------------------------------------------ */

/* Split line (cut in place) at ';' into at most max trimmed fields; returns the count. */
static int split(char *line, char **f, int max)
{
    line[strcspn(line, "\r\n")] = '\0';
    int n = 0;
    for (char *p = line;;) {
        char *q = strchr(p, ';');
        if (q)
            *q = '\0';
        if (n < max)
            f[n] = hn_trim(p);
        n++;
        if (!q)
            break;
        p = q + 1;
    }
    return n < max ? n : -1;
}

typedef struct outline {
    char *line;   /* the current line, cut into fields */
    size_t cap;   /* its buffer's size: one for the whole file (getline(3)) */
    char *hdr[4]; /* the header rows, cut into fields */
    char *f[4][MAX_COLS];
    int ncol, lineno;
    int keep[MAX_COLS]; /* per column */
    double k[MAX_COLS]; /* per column */
    int nsrc;
    char src[MAX_SOURCES][HN_NAME_LEN]; /* the sources kept, to check the result with */
} outline;

/* The header rows' columns: which are kept and each one's factor. */
static hn_status outline_columns(job *j, const char *in, outline *o)
{
    int nkept = 0;
    for (int c = 0; c + 1 < o->ncol; c += 2) {
        const char *src = o->f[0][c], *ch = o->f[1][c], *kind = o->f[2][c];
        o->keep[c] = o->keep[c + 1] = !j->req->source || !strcmp(src, j->req->source);
        if (!o->keep[c])
            continue;
        nkept++;
        char ours[HN_NAME_LEN], what[PATH_MAX + 96];
        snprintf(what, sizeof what, "%s: column %d (%s %s %s)", in, c + 1, src, ch, kind);
        if (!hn_corridor_outline_channel(ch, kind, ours, sizeof ours))
            return hn_error(HN_ERR_INVALID, "%s: not a channel headneck reads", what);
        o->k[c] = j->f.T;
        HN_TRY(channel_factor(&j->f, ours, what, &o->k[c + 1]));
        int seen = 0;
        for (int s = 0; s < o->nsrc; s++)
            seen |= !strcmp(o->src[s], src);
        if (!seen && strlen(src) >= HN_NAME_LEN) /* never a cut source name */
            return hn_error(HN_ERR_INVALID, "%s: the source's name is longer than %d bytes", what,
                            HN_NAME_LEN - 1);
        if (!seen && o->nsrc < MAX_SOURCES)
            snprintf(o->src[o->nsrc++], HN_NAME_LEN, "%s", src);
    }
    if (!nkept)
        return hn_error(HN_ERR_INVALID, "%s: no columns of source '%s'", in, j->req->source);
    return HN_OK;
}

/* One data row, scaled, its kept columns only; nothing if they are all empty. */
static hn_status outline_row(const outline *o, char **f, int n, const char *in, FILE *fp)
{
    char out[MAX_COLS][40];
    int any = 0, first = 1;
    for (int c = 0; c < o->ncol; c++) {
        const char *cell = c < n ? f[c] : "";
        out[c][0] = '\0';
        if (!o->keep[c] || !*cell)
            continue;
        char *end;
        errno = 0;
        double v = strtod(cell, &end);
        if (*end || errno || !isfinite(v))
            return hn_error(HN_ERR_PARSE, "%s:%d:%d: '%s' is not a finite number", in, o->lineno,
                            c + 1, cell);
        hn_mfile_format_number(out[c], sizeof out[c], o->k[c] * v);
        any = 1;
    }
    for (int c = 0; any && c < o->ncol; c++)
        if (o->keep[c]) {
            fprintf(fp, "%s%s", first ? "" : ";", out[c]);
            first = 0;
        }
    if (any)
        fputc('\n', fp);
    return HN_OK;
}

/* The '#' lines and four header rows of an outline file into o (and comments). */
static hn_status outline_header(FILE *in_fp, const char *in, outline *o, hn_sbuf *comments)
{
    for (int r = 0; r < 4;) {
        ssize_t got =
            hn_getline_bounded(&o->line, &o->cap, in_fp, HN_TEXT_MAX_LINE, in, ++o->lineno);
        if (got < 0)
            return got == -2 ? HN_ERR_INVALID
                             : hn_error(HN_ERR_PARSE, "%s: needs 4 header rows, found %d", in, r);
        if (r == 0 && o->line[0] == '#') {
            o->line[strcspn(o->line, "\r\n")] = '\0';
            hn_sbuf_printf(comments, "%s\n", o->line + 1);
            continue;
        }
        if (!(o->hdr[r] = strdup(o->line)))
            return hn_error(HN_ERR_NOMEM, "out of memory");
        int n = split(o->hdr[r], o->f[r], MAX_COLS);
        if (n < 0 || (r > 0 && n != o->ncol) || n % 2)
            return hn_error(HN_ERR_PARSE, "%s:%d: a header row of %d X;Y columns was expected", in,
                            o->lineno, o->ncol);
        o->ncol = n;
        r++;
    }
    return HN_OK;
}

static hn_status scale_outline(job *j, const char *in, FILE *fp, outline *o)
{
    hn_status st;
    FILE *in_fp = hn_open_bounded(in, HN_TEXT_MAX_BYTES, "a corridor file", &st);
    if (!in_fp)
        return st;
    hn_sbuf comments = {0};
    st = outline_header(in_fp, in, o, &comments);
    if (!st)
        st = outline_columns(j, in, o);
    if (!st) {
        write_header(fp, j, comments.s);
        for (int r = 0; r < 4; r++) {
            int first = 1;
            for (int c = 0; c < o->ncol; c++)
                if (o->keep[c]) {
                    fprintf(fp, "%s%s", first ? "" : ";", o->f[r][c]);
                    first = 0;
                }
            fputc('\n', fp);
        }
    }
    ssize_t got;
    while (!st && (got = hn_getline_bounded(&o->line, &o->cap, in_fp, HN_TEXT_MAX_LINE, in,
                                            ++o->lineno)) != -1) {
        char *f[MAX_COLS];
        int n = got == -2 ? -2 : split(o->line, f, MAX_COLS);
        st = n == -2 ? HN_ERR_INVALID
           : n < 0 || n > o->ncol
               ? hn_error(HN_ERR_PARSE, "%s:%d: more fields than the %d header columns", in,
                          o->lineno, o->ncol)
               : outline_row(o, f, n, in, fp);
    }
    hn_sbuf_free(&comments);
    fclose(in_fp);
    return st;
}

static void outline_free(outline *o)
{
    free(o->line);
    for (int r = 0; r < 4; r++)
        free(o->hdr[r]);
}

/* The scaled corridor file, checked by the corridor loader (every source
 * kept) before it replaces anything. */
static hn_status write_corridors(job *j, hn_csv_writer *staged)
{
    const char *in = hn_loadcase_corridors_path(j->lc), *out = j->req->out_corridors;
    if (!in)
        return hn_error(HN_ERR_INVALID, "%s: names no corridors to scale", j->req->loadcase);
    int table = hn_corridor_file_is_table(in);
    if (table < 0)
        return (hn_status)table;
    if (table && j->req->source)
        return hn_error(HN_ERR_ARG, "--source %s: %s is a table, which has no sources",
                        j->req->source, in);
    hn_csv_writer w;
    HN_TRY(hn_csv_open(&w, out));
    outline o;
    memset(&o, 0, sizeof o);
    hn_status st = table ? scale_table(j, in, w.fp) : scale_outline(j, in, w.fp, &o);
    if (!st && fflush(w.fp))
        st = hn_error(HN_ERR_IO, "%s: write error", out);
    for (int s = 0; !st && s < (table ? 1 : o.nsrc); s++) {
        hn_corridor_set cs;
        if ((st = hn_corridor_set_load(hn_out_staged(&w.out), table ? NULL : o.src[s], &cs)) !=
            HN_OK) {
            char why[1024];
            snprintf(why, sizeof why, "%s", hn_last_error());
            st = hn_error(HN_ERR_INVALID, "%s: the scaled corridors do not load (%s)", out, why);
        }
        hn_corridor_set_free(&cs);
    }
    outline_free(&o);
    if (st) {
        hn_csv_abort(&w);
        return st;
    }
    HN_TRY(hn_csv_check(&w));
    *staged = w;
    return HN_OK;
}

/* ---- the input ---------------------------------------------------------------------- */

static void input_comments(FILE *fp, void *user)
{
    const job *j = user;
    write_header(fp, j, j->comments);
}

static hn_status write_input(job *j, hn_csv_writer *w)
{
    const char *in = hn_loadcase_input_path(j->lc);
    hn_table t;
    HN_TRY(hn_table_read(in, &t));
    hn_input_rows rows = {.n = t.nrow};
    hn_status st = HN_OK;
    double *col[HN_INPUT_NCOL] = {0};
    if (t.ncol != HN_INPUT_NCOL)
        st = hn_error(HN_ERR_INVALID, "%s: %d columns, an input has %d (docs/formats.md)", in,
                      t.ncol, HN_INPUT_NCOL);
    for (int c = 0; !st && c < HN_INPUT_NCOL; c++) {
        const double *v = hn_table_require(&t, hn_input_columns[c]);
        const char *unit = strrchr(hn_input_columns[c], '_') + 1;
        double k = 0;
        if (!v)
            st = HN_ERR_INVALID;
        else if (!(col[c] = malloc(t.nrow * sizeof *col[c])))
            st = hn_error(HN_ERR_NOMEM, "out of memory");
        else if (!hn_corridor_unit_factor(&j->f, unit, &k))
            st =
                hn_error(HN_ERR_INVALID, "%s: column %s: no scaling rule", in, hn_input_columns[c]);
        for (size_t i = 0; !st && i < t.nrow; i++)
            col[c][i] = k * v[i];
        rows.col[c] = col[c];
    }
    j->comments = t.comments;
    if (!st)
        st = hn_input_write_staged(w, j->req->out_input, &rows, input_comments, j);
    hn_input *check = NULL;
    if (!st && (st = hn_input_load(hn_out_staged(&w->out), &check)) != HN_OK)
        hn_csv_abort(w);
    hn_input_free(check);
    for (int c = 0; c < HN_INPUT_NCOL; c++)
        free(col[c]);
    hn_table_free(&t);
    return st;
}

/* ---- the load case ------------------------------------------------------------------ */

static hn_status loadcase_loads(const char *path)
{
    hn_loadcase *lc = NULL;
    hn_status st = hn_loadcase_load(path, &lc);
    hn_loadcase_free(lc);
    return st;
}

/* key: the source's scalar as written (with replacement text if given). */
static void copy_key(hn_sbuf *b, hn_mfile *m, const char *key)
{
    hn_mfile_site *s = hn_mfile_find(m, key);
    if (s)
        hn_sbuf_printf(b, "%s: %s\n", key, s->text);
}

static void quoted(hn_sbuf *b, const char *key, const char *text, const char *indent)
{
    size_t len = 2 * strlen(text) + 3; /* every byte escaped, and the quotes: never cut */
    char *q = malloc(len);
    if (!q) {
        b->failed = 1;
        return;
    }
    hn_mfile_yaml_string(q, len, text);
    hn_sbuf_printf(b, "%s%s: %s\n", indent, key, q);
    free(q);
}

static hn_status loadcase_body(job *j, hn_mfile *m, hn_sbuf *b)
{
    const hn_corridor_scale_request *r = j->req;
    char name[HN_NAME_LEN * 2], rel[PATH_MAX], num[64], text[2048];
    if (r->name)
        snprintf(name, sizeof name, "%s", r->name);
    else
        snprintf(name, sizeof name, "%s_to_%gcm_%gkg", hn_loadcase_name(j->lc), r->to_stature_cm,
                 r->to_body_mass_kg);
    quoted(b, "name", name, "");
    snprintf(text, sizeof text,
             "%s, corridors and pulse scaled from %g cm, %g kg to %g cm, %g kg (headneck "
             "scale-corridors)",
             hn_loadcase_name(j->lc), r->from_stature_cm, r->from_body_mass_kg, r->to_stature_cm,
             r->to_body_mass_kg);
    quoted(b, "description", text, "");
    if (hn_mfile_relative_to(rel, sizeof rel, r->out_input, r->out_loadcase) != 0)
        return hn_error(HN_ERR_ARG,
                        "%s: the input's path from the load case is longer than %zu bytes",
                        r->out_input, sizeof rel - 1);
    quoted(b, "input", rel, "");
    hn_mfile_site *v = hn_mfile_find(m, "sled_initial_velocity_kmh");
    hn_mfile_format_number(num, sizeof num, (v ? strtod(v->text, NULL) : 0.0) * j->f.L / j->f.T);
    hn_sbuf_printf(b, "sled_initial_velocity_kmh: %s   # x lambda_L / lambda_T\n", num);
    copy_key(b, m, "rail_angle_deg");
    copy_key(b, m, "posture");
    copy_key(b, m, "damping");
    copy_key(b, m, "control"); /* a passive specimen's none stays none */
    if (hn_mfile_relative_to(rel, sizeof rel, r->out_corridors, r->out_loadcase) != 0)
        return hn_error(HN_ERR_ARG,
                        "%s: the corridors' path from the load case is longer than %zu bytes",
                        r->out_corridors, sizeof rel - 1);
    quoted(b, "corridors", rel, "");
    if (r->source || hn_loadcase_corridor_source(j->lc))
        quoted(b, "corridor_source", r->source ? r->source : hn_loadcase_corridor_source(j->lc),
               "");
    copy_key(b, m, "synthetic");
    hn_sbuf_printf(b,
                   "corridor_scaling:\n  status: scaled\n  factors: {time: %.6g, length: %.6g, "
                   "mass: %.6g}\n",
                   j->f.T, j->f.L, j->f.M);
    hn_sbuf ft = {0}; /* the anthropometries' sources whole */
    hn_sbuf_printf(&ft, "%g cm, %g kg: %s", r->from_stature_cm, r->from_body_mass_kg, r->from_text);
    quoted(b, "from", ft.s ? ft.s : "", "  ");
    b->failed |= ft.failed;
    hn_sbuf_free(&ft);
    ft = (hn_sbuf){0};
    hn_sbuf_printf(&ft, "%g cm, %g kg: %s", r->to_stature_cm, r->to_body_mass_kg, r->to_text);
    quoted(b, "to", ft.s ? ft.s : "", "  ");
    b->failed |= ft.failed;
    hn_sbuf_free(&ft);
    char lab[1024];
    hn_corridor_scaling_label(j->lc, 0, lab, sizeof lab);
    hn_sbuf ev = {0};
    hn_sbuf_printf(&ev,
                   "derived by headneck scale-corridors from %s, whose corridors are: %s%s%s; the "
                   "rule and both anthropometries are stated in the header of %s",
                   hn_loadcase_name(j->lc), lab[0] ? lab : "of unstated scaling",
                   r->assumption ? "; assumed: " : "", r->assumption ? r->assumption : "", rel);
    quoted(b, "evidence", ev.s ? ev.s : "", "  ");
    quoted(b, "derived_from", hn_loadcase_name(j->lc), "  ");
    b->failed |= ev.failed;
    hn_sbuf_free(&ev);
    return HN_OK;
}

static hn_status write_loadcase(job *j, hn_outfile *f)
{
    hn_mfile m;
    HN_TRY(hn_mfile_open(&m, j->req->loadcase));
    hn_sbuf b = {0};
    hn_sbuf_printf(&b, "%s", j->header.s ? j->header.s : "");
    hn_status st = loadcase_body(j, &m, &b);
    hn_mfile_close(&m);
    if (st == HN_OK)
        st = b.failed ? hn_error(HN_ERR_NOMEM, "out of memory")
                      : hn_mfile_write_staged(f, j->req->out_loadcase, b.s, b.len,
                                              "the scaled load case", loadcase_loads);
    hn_sbuf_free(&b);
    return st;
}

/* ---- the whole ---------------------------------------------------------------------- */

static hn_status check_request(const hn_corridor_scale_request *r)
{
    if (!r || !r->loadcase || !r->out_corridors || !r->out_input || !r->out_loadcase)
        return hn_error(HN_ERR_ARG, "scale-corridors: a load case and three output files are "
                                    "needed");
    if (!r->from_text || !*r->from_text || !r->to_text || !*r->to_text)
        return hn_error(HN_ERR_ARG, "scale-corridors: say where both anthropometries come from");
    const char *out[3] = {r->out_corridors, r->out_input, r->out_loadcase};
    for (int a = 0; a < 3; a++)
        for (int b = a + 1; b < 3; b++)
            if (!strcmp(out[a], out[b]))
                return hn_error(HN_ERR_ARG, "scale-corridors: two outputs are the same file %s",
                                out[a]);
    return HN_OK;
}

hn_status hn_corridor_scale(const hn_corridor_scale_request *req, hn_scale_factors *f)
{
    HN_TRY(check_request(req));
    job j;
    memset(&j, 0, sizeof j);
    j.req = req;
    HN_TRY(hn_scale_body_factors(req->from_stature_cm, req->from_body_mass_kg, req->to_stature_cm,
                                 req->to_body_mass_kg, &j.f));
    HN_TRY(hn_loadcase_load(req->loadcase, &j.lc));
    header_lines(&j);
    /* The three are written and checked first, then committed together: a
     * failure leaves every target as it was (no partial set passed off as
     * complete, and nothing removed that was there before). */
    hn_csv_writer cor, in;
    hn_outfile lcf;
    int staged = 0;
    hn_status st = j.header.failed ? hn_error(HN_ERR_NOMEM, "out of memory") : HN_OK;
    if (!st && !(st = write_corridors(&j, &cor)))
        staged = 1;
    if (!st && !(st = write_input(&j, &in)))
        staged = 2;
    if (!st && !(st = write_loadcase(&j, &lcf)))
        staged = 3;
    hn_outfile *outs[3] = {&cor.out, &in.out, &lcf};
    const char *names[3] = {req->out_corridors, req->out_input, req->out_loadcase};
    for (int k = 0; k < staged && st; k++)
        hn_out_abort(outs[k]);
    /* a device or a stream first (where a write can still fail), then the
     * files, renamed into place */
    int committed[3] = {0, 0, 0};
    for (int pass = 0; pass < 2 && !st; pass++)
        for (int k = 0; k < 3 && !st; k++) {
            int direct = outs[k]->t.kind == HN_OUT_DEVICE || outs[k]->t.kind == HN_OUT_STREAM;
            if (direct != (pass == 0))
                continue;
            if ((st = hn_out_commit(outs[k])) != HN_OK) {
                char done[PATH_MAX * 2 + 64] = "";
                for (int i = 0; i < 3; i++)
                    if (committed[i])
                        snprintf(done + strlen(done), sizeof done - strlen(done), "%s%s",
                                 *done ? " and " : "", names[i]);
                for (int i = 0; i < 3; i++)
                    if (i != k && !committed[i])
                        hn_out_abort(outs[i]);
                if (*done)
                    hn_error(st, "%s (written: %s)", hn_last_error(), done);
            }
            committed[k] = 1;
        }
    if (!st && f)
        *f = j.f;
    hn_sbuf_free(&j.header);
    hn_loadcase_free(j.lc);
    return st;
}
