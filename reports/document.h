/*
 * document.h - a document of figure pages: one PDF and, optionally, one PNG
 * per page with a stable name, committed together. Used by the validation
 * report and the comparison report.
 *
 * The PNGs, DIR/index.txt (page, file, title) and the PDF are one output
 * set (base.h hn_outset_begin): one the caller began and hands over, or one
 * the document makes on the PNG folder. Pages are drawn in order; each goes to the PDF and its
 * PNG to its staged name in the set. Only the set's commit makes them the
 * document: every PNG and index.txt moves in, DIR/manifest.json is
 * written, the PDF moves into place last. A failure anywhere, hn_doc_abort,
 * or an interrupt (the staging folder and the PDF's temporary are
 * registered, base.h) leaves no PDF, no staged file, and the PNG folder of
 * an earlier run as it was.
 */
#ifndef HN_DOCUMENT_H
#define HN_DOCUMENT_H

#include "base/base.h"
#include "reports/surface.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_DOC_MAX_PAGES 256

typedef struct hn_document hn_document;

typedef struct hn_doc_options {
    const char *pdf_path; /* the document */
    const char *png_dir;  /* one PNG per page there, or NULL */
    double png_dpi;       /* 0: 150 */
    const char *what;     /* for messages and index.txt: "report", "comparison" */
    const char *progress; /* the progress lines' prefix ("compare"), or NULL: what */
    int npages;           /* the pages that will be drawn (footers say "page k of n") */
    int quiet;            /* no progress on stderr */
    hn_outset *set;       /* an output set the caller began (its folder is png_dir, or it
                           * has none; its lock taken early), which the document takes
                           * over: committed by hn_doc_end, aborted on any failure
                           * (hn_doc_begin's too); NULL: the document makes its own */
} hn_doc_options;

/* Start a document (the PDF's temporary is created; without o->set, the
 * PNG folder's lock is taken: refused if another run holds it). */
hn_status hn_doc_begin(const hn_doc_options *o, hn_document **out);
/* Draw the next page: fn(data) onto the PDF and into its staged PNG `name`;
 * title goes to index.txt. A progress line per page unless quiet. */
/* A page title's plain text: Pango's markup tags dropped and its five
 * entities (&amp; ...) turned into their characters ("NIC<sub>max</sub>":
 * "NICmax"). */
void hn_doc_plain_text(const char *in, char *out, size_t len);
hn_status hn_doc_page(hn_document *d, const char *name, const char *title, hn_figure_fn fn,
                      void *data);
/* Commit (see above) and free; on failure nothing is left and the message
 * is the first failure's. */
hn_status hn_doc_end(hn_document *d);
/* Remove everything the document wrote (its output set aborted), and free. */
void hn_doc_abort(hn_document *d);
/* The end of a document after its pages: hn_doc_end if st is HN_OK, else
 * hn_doc_abort (d may be NULL: nothing begun) keeping st and its message.
 * Returns the outcome. */
hn_status hn_doc_finish(hn_document *d, hn_status st);

#ifdef __cplusplus
}
#endif

#endif /* HN_DOCUMENT_H */
