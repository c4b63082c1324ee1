/*
 * fig_title.c - the report's title page: the model, every number of its
 * file with its provenance tag (P paper, D derived, E estimate) and source,
 * the input and corridor sources, the software version and the date.
 */
#include "fig_common.h"
#include "figures.h"
#include "base/base.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MARGIN 24.0
#define NCOL 4
#define CELL 200        /* bytes of one escaped cell */
#define SOURCE_CHARS 42 /* a source longer than this is cut with "…" (the model file has it all) */

static void info_line(cairo_t *cr, double x, double *y, double w, const char *key,
                      const char *value)
{
    char esc[4096], line[4200]; /* the corridors' line may name two sets' scaling */
    hn_fig_escape(value ? value : "—", esc, sizeof esc, 0);
    snprintf(line, sizeof line, "<b>%s</b>  %s", key, esc);
    *y += hn_text_block(cr, line, (hn_font){HN_FONT_LABEL, 0}, HN_COLOR_TEXT, x, *y, w) + 1.5;
}

/* A file's line on the title page at most PATH_CHARS bytes, its middle
 * cut with "…" (a path of 800 characters took the room of the parameter
 * tables and the page failed; the CSVs and scores.json give it whole). */
#define PATH_CHARS 180
static const char *shortened(const char *v, char *out, size_t len)
{
    size_t n = v ? strlen(v) : 0;
    if (n <= PATH_CHARS || len < PATH_CHARS + 8)
        return v;
    size_t head = 60, tail = PATH_CHARS - head - 3;
    while (head > 0 && ((unsigned char)v[head] & 0xC0) == 0x80) /* whole characters */
        head--;
    while (tail > 0 && ((unsigned char)v[n - tail] & 0xC0) == 0x80)
        tail--;
    snprintf(out, len, "%.*s\xe2\x80\xa6%s", (int)head, v, v + n - tail);
    return out;
}

/* One parameter table: header + rows [r0, r1). Cells live in buf. */
static double param_table(cairo_t *cr, const hn_model *m, int r0, int r1, double x, double y,
                          double w, double font, int source_chars)
{
    int nrow = r1 - r0 + 1;
    char *buf = calloc((size_t)nrow * NCOL, CELL);
    const char **cell = calloc((size_t)nrow * NCOL, sizeof *cell);
    if (!buf || !cell) {
        free(buf), free(cell);
        return -1.0;
    }
    static const char *const head[NCOL] = {"parameter", "value", "tag", "source"};
    for (int c = 0; c < NCOL; c++)
        cell[c] = head[c];
    for (int r = r0; r < r1; r++) {
        hn_param_info p;
        hn_model_param(m, r, &p);
        char *row = buf + (size_t)(r - r0 + 1) * NCOL * CELL;
        hn_fig_escape(p.name, row, CELL, 44);
        hn_fig_escape(p.value, row + CELL, CELL, 18);
        snprintf(row + 2 * CELL, CELL, "%c", p.tag);
        hn_fig_escape(p.source[0] ? p.source : "—", row + 3 * CELL, CELL, source_chars);
        for (int c = 0; c < NCOL; c++)
            cell[(r - r0 + 1) * NCOL + c] = row + c * CELL;
    }
    double h = hn_table_draw(cr, x, y, w, cell, nrow, NCOL, font);
    free(buf);
    free(cell);
    return h;
}

/* Every parameter in ncol side-by-side tables at the largest font that
 * fits between y and y1 (2 tables, then 3); HN_ERR_ARG if none does. */
static hn_status param_tables(cairo_t *cr, const hn_model *m, double x, double y, double w,
                              double y1)
{
    const double gap = 14.0;
    const int nparam = hn_model_param_count(m);
    for (int ntab = 2; ntab <= 3; ntab++) {
        const double colw = (w - gap * (ntab - 1)) / ntab;
        const int per = (nparam + ntab - 1) / ntab;
        const int chars = ntab == 2 ? SOURCE_CHARS : SOURCE_CHARS * 2 / 3;
        for (double font = 7.0; font >= 4.0; font -= 0.5) {
            cairo_push_group(cr);
            double hmax = 0.0;
            for (int t = 0; t < ntab && hmax >= 0.0; t++) {
                int r0 = t * per, r1 = r0 + per < nparam ? r0 + per : nparam;
                double h =
                    r0 < r1 ? param_table(cr, m, r0, r1, x + t * (colw + gap), y, colw, font, chars)
                            : 0.0;
                hmax = h < 0 ? -1.0 : (h > hmax ? h : hmax);
            }
            if (hmax < 0) {
                cairo_pattern_destroy(cairo_pop_group(cr));
                return hn_error(HN_ERR_NOMEM, "out of memory");
            }
            if (y + hmax <= y1) {
                cairo_pop_group_to_source(cr);
                cairo_paint(cr);
                return HN_OK;
            }
            cairo_pattern_destroy(cairo_pop_group(cr));
        }
    }
    return hn_error(HN_ERR_ARG, "title page: %d parameters do not fit on the page", nparam);
}

hn_status hn_fig_title(cairo_t *cr, double width, double height, const hn_fig_title_data *d)
{
    if (!d || !d->model)
        return hn_error(HN_ERR_ARG, "title page: needs a model");
    const hn_model *m = d->model;
    char title[400], esc[300];
    hn_fig_escape(hn_model_name(m), esc, sizeof esc, 0);
    snprintf(title, sizeof title, "headneck validation report · model %s", esc);
    int nest = hn_fig_estimate_count(m);
    char note[500];
    snprintf(note, sizeof note,
             "%d of the model's %d numbers are tagged E: literature estimates or placeholders "
             "(the paper shows them only in figures or tables not available). Pages that "
             "depend on them say so.",
             nest, hn_model_param_count(m));
    int ncal = hn_fig_calibrated_count(m);
    if (ncal)
        snprintf(note + strlen(note), sizeof note - strlen(note),
                 " %d are tagged C: CALIBRATED, fitted to corridors (docs/model.md §16).", ncal);
    double y0, y1;
    hn_fig_frame(cr, width, height, title, d->footer, d->synthetic, nest || ncal ? note : NULL, &y0,
                 &y1);

    char date[64];
    if (d->date) {
        snprintf(date, sizeof date, "%s", d->date);
    } else {
        time_t now = time(NULL);
        struct tm tmv;
        gmtime_r(&now, &tmv);
        strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", &tmv);
    }
    double x = MARGIN, y = y0 + 2.0, w = width - 2 * MARGIN;
    info_line(cr, x, &y, w, "Model", hn_model_description(m));
    char cut[3][PATH_CHARS + 8];
    info_line(cr, x, &y, w, "Model file", shortened(hn_model_path(m), cut[0], sizeof cut[0]));
    info_line(cr, x, &y, w, "Load case", shortened(d->loadcase, cut[1], sizeof cut[1]));
    info_line(cr, x, &y, w, "Input", shortened(d->input_source, cut[2], sizeof cut[2]));
    info_line(cr, x, &y, w, "Corridors", d->corridor_source);
    if (d->run && d->run[0])
        info_line(cr, x, &y, w, "Run", d->run);
    char ver[128];
    snprintf(ver, sizeof ver, "headneck %s · generated %s", hn_version(), date);
    info_line(cr, x, &y, w, "Software", ver);
    y += hn_text_block(cr,
                       ncal ? "<b>Tags:</b> <b>P</b> stated in the paper's text · <b>D</b> derived "
                              "from P values · <b>E</b> estimate (literature value or placeholder; "
                              "not from the paper) · <b>C</b> calibrated (fitted to corridors; the "
                              "model file's header names the data, objective and method). Units "
                              "as in the parameter names; frames: docs/model.md §1."
                            : "<b>Tags:</b> <b>P</b> stated in the paper's text · <b>D</b> derived "
                              "from P values · <b>E</b> estimate (literature value or placeholder; "
                              "not from the paper). Units as in the parameter names; frames: "
                              "docs/model.md §1.",
                       (hn_font){HN_FONT_LABEL, 0}, HN_COLOR_ESTIMATE, x, y, w) +
         6.0;

    /* The parameters in two side-by-side tables, shrinking the font until
     * they fit in the height left; three for a model of many numbers (a
     * per-level neck's tables). */
    return param_tables(cr, m, x, y, w, y1);
}

hn_status hn_fig_title_fn(cairo_t *cr, double width, double height, void *user_data)
{
    return hn_fig_title(cr, width, height, user_data);
}
