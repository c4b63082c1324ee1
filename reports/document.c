/* document.c - PDF pages and staged PNGs committed together (document.h). */
#include "reports/document.h"

#include "base/base.h"
#include "io/csv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct doc_page {
    char name[96];   /* PNG stem */
    char title[512]; /* index.txt's: a longer one is cut at a character, with "…" */
} doc_page;

struct hn_document {
    hn_doc_options o;
    char pdf_path[PATH_MAX], png_dir[PATH_MAX], what[32], progress[32];
    hn_outset *set; /* the PNGs, index.txt and the PDF, committed together */
    hn_pdf *pdf;
    double w_in, h_in, dpi;
    int tty, npage;
    doc_page page[HN_DOC_MAX_PAGES];
};

/* The output set (the caller's, taken over, or one of our own: the PNG
 * folder's, or none but the PDF) and the PDF begun at its staged name. */
static hn_status begin_outputs(hn_document *d)
{
    if (d->o.set)
        d->set = d->o.set;
    else
        HN_TRY(hn_outset_begin(d->o.png_dir, d->what, &d->set));
    char staged[PATH_MAX];
    HN_TRY(hn_outset_extra(d->set, d->pdf_path, staged, sizeof staged));
    return hn_pdf_begin(staged, &d->pdf);
}

hn_status hn_doc_begin(const hn_doc_options *o, hn_document **out)
{
    *out = NULL;
    hn_status st = HN_OK;
    if (!o || !o->pdf_path || !*o->pdf_path || o->npages < 1 || o->npages > HN_DOC_MAX_PAGES)
        st = hn_error(HN_ERR_ARG, "document: needs a PDF path and 1 to %d pages", HN_DOC_MAX_PAGES);
    else if (strlen(o->pdf_path) >= PATH_MAX || (o->png_dir && strlen(o->png_dir) >= PATH_MAX))
        st = hn_error(HN_ERR_ARG, "%.80s...: the path is too long (at most %d bytes)",
                      strlen(o->pdf_path) >= PATH_MAX ? o->pdf_path : o->png_dir, PATH_MAX - 1);
    else if (o->png_dir && access(o->png_dir, W_OK) != 0)
        st = hn_error(HN_ERR_IO, "%s: cannot write PNGs there: %s", o->png_dir, strerror(errno));
    else if (o->set &&
             (o->png_dir ? !hn_outset_dir(o->set) || strcmp(hn_outset_dir(o->set), o->png_dir)
                         : hn_outset_dir(o->set) != NULL))
        st = hn_error(HN_ERR_ARG, "%s: the PNG folder is not the output set's",
                      o->png_dir ? o->png_dir : "(none)");
    hn_document *d = st == HN_OK ? calloc(1, sizeof *d) : NULL;
    if (!d) {
        if (o)
            hn_outset_abort(o->set); /* taken over: nothing of it stays */
        return st ? st : hn_error(HN_ERR_NOMEM, "out of memory");
    }
    d->o = *o;
    snprintf(d->pdf_path, sizeof d->pdf_path, "%s", o->pdf_path);
    snprintf(d->png_dir, sizeof d->png_dir, "%s", o->png_dir ? o->png_dir : "");
    snprintf(d->what, sizeof d->what, "%s", o->what ? o->what : "document");
    snprintf(d->progress, sizeof d->progress, "%s", o->progress ? o->progress : d->what);
    d->o.pdf_path = d->pdf_path;
    d->o.png_dir = o->png_dir ? d->png_dir : NULL;
    d->w_in = HN_A4_LANDSCAPE_W_PT / 72.0;
    d->h_in = HN_A4_LANDSCAPE_H_PT / 72.0;
    d->dpi = o->png_dpi > 0 ? o->png_dpi : 150.0;
    d->tty = isatty(fileno(stderr));
    st = begin_outputs(d);
    if (st) {
        char msg[2048];
        snprintf(msg, sizeof msg, "%s", hn_last_error());
        hn_doc_abort(d);
        return hn_error(st, "%s", msg);
    }
    *out = d;
    return HN_OK;
}

void hn_doc_plain_text(const char *in, char *out, size_t len)
{
    static const struct {
        const char *entity, *text;
    } ent[] = {{"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}};
    size_t n = 0;
    int tag = 0;
    while (*in && n + 1 < len) {
        if (tag || *in == '<') {
            tag = *in != '>';
            in++;
            continue;
        }
        size_t e = 0, ne = sizeof ent / sizeof *ent;
        while (e < ne && (*in != '&' || strncmp(in, ent[e].entity, strlen(ent[e].entity))))
            e++;
        if (e < ne) {
            out[n++] = ent[e].text[0];
            in += strlen(ent[e].entity);
        } else {
            out[n++] = *in++;
        }
    }
    if (len)
        out[n < len ? n : len - 1] = '\0';
}

hn_status hn_doc_page(hn_document *d, const char *name, const char *title, hn_figure_fn fn,
                      void *data)
{
    if (d->npage >= d->o.npages)
        return hn_error(HN_ERR_ARG, "%s: more pages than the %d planned", d->what, d->o.npages);
    if (strlen(name) >= sizeof d->page[0].name) /* a cut name could be another page's PNG */
        return hn_error(HN_ERR_ARG, "%s: page name '%.40s...' longer than %zu bytes", d->what, name,
                        sizeof d->page[0].name - 1);
    int k = d->npage++;
    doc_page *pg = &d->page[k];
    snprintf(pg->name, sizeof pg->name, "%s", name);
    /* index.txt is plain text: the title without its markup ("Upper-neck
     * moment M<sub>y</sub>" read so there) */
    char plain[sizeof pg->title * 2];
    hn_doc_plain_text(title ? title : name, plain, sizeof plain);
    const char *t = plain;
    size_t n = strlen(t);
    if (n < sizeof pg->title) {
        memcpy(pg->title, t, n + 1);
    } else { /* cut at a character's first byte, "…" after (it cut mid-word, unmarked) */
        n = sizeof pg->title - 4;
        while (n > 0 && ((unsigned char)t[n] & 0xC0) == 0x80)
            n--;
        memcpy(pg->title, t, n);
        memcpy(pg->title + n, "\xe2\x80\xa6", 4);
    }
    if (!d->o.quiet) {
        if (d->tty)
            fprintf(stderr, "\r%s: page %d/%d %-44s", d->progress, k + 1, d->o.npages, name);
        else
            fprintf(stderr, "%s: page %d/%d %s\n", d->progress, k + 1, d->o.npages, name);
    }
    hn_status st = hn_pdf_figure(d->pdf, fn, data);
    if (st != HN_OK)
        return hn_error(st, "%s: page %d (%s): %s", d->what, k + 1, name, hn_last_error());
    if (d->o.png_dir) {
        char file[PATH_MAX], staged[PATH_MAX * 2];
        snprintf(file, sizeof file, "%s.png", pg->name);
        HN_TRY(hn_outset_file(d->set, file, staged, sizeof staged));
        st = hn_png_render(staged, d->w_in, d->h_in, d->dpi, fn, data);
    }
    return st;
}

/* DIR/index.txt: page, PNG file and title, tab-separated. */
static hn_status write_index(const hn_document *d)
{
    char path[PATH_MAX * 2];
    HN_TRY(hn_outset_file(d->set, "index.txt", path, sizeof path));
    hn_csv_writer w;
    hn_status st = hn_csv_open(&w, path);
    if (st)
        return st;
    FILE *fp = w.fp;
    fprintf(fp, "# headneck %s %s %s: one PNG per page (%.0f dpi, %.2f × %.2f in)\n", hn_version(),
            d->what, d->pdf_path, d->dpi, d->w_in, d->h_in);
    fprintf(fp, "page\tfile\ttitle\n");
    for (int k = 0; k < d->npage; k++)
        fprintf(fp, "%d\t%s.png\t%s\n", k + 1, d->page[k].name, d->page[k].title);
    return hn_csv_commit(&w);
}

/* Abort d after the failure st, keeping st's message (removing the files
 * may set another). */
static hn_status abort_keeping(hn_document *d, hn_status st)
{
    char msg[2048];
    snprintf(msg, sizeof msg, "%s", hn_last_error());
    hn_doc_abort(d);
    return hn_error(st, "%s", msg);
}

hn_status hn_doc_end(hn_document *d)
{
    if (d->tty && !d->o.quiet)
        fputc('\n', stderr);
    hn_status st = HN_OK;
    if (d->npage != d->o.npages)
        st = hn_error(HN_ERR_ARG, "%s: planned %d pages, drew %d", d->what, d->o.npages, d->npage);
    if (st == HN_OK && d->o.png_dir)
        st = write_index(d);
    if (st == HN_OK) {
        st = hn_pdf_end(d->pdf); /* to its staged name */
        d->pdf = NULL;
    }
    if (st != HN_OK)
        return abort_keeping(d, st);
    /* the PNGs and index.txt move in, the manifest, then the PDF */
    st = hn_outset_commit(d->set);
    free(d);
    return st;
}

hn_status hn_doc_finish(hn_document *d, hn_status st)
{
    if (st == HN_OK)
        return hn_doc_end(d);
    return d ? abort_keeping(d, st) : st;
}

void hn_doc_abort(hn_document *d)
{
    if (!d)
        return;
    if (d->pdf)
        hn_pdf_abort(d->pdf);
    hn_outset_abort(d->set);
    free(d);
}
