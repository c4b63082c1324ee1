/* sensitivity_pages.c - a sensitivity study's tornado pages (sensitivity_pages.h). */
#include "reports/sensitivity_pages.h"
#include "assess/corridor_label.h"
#include "base/base.h"
#include "io/csv.h"
#include "reports/fig_calibration.h"
#include "reports/document.h"
#include "reports/fig_common.h"
#include "reports/surface.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FOOTER_LEN (4 * PATH_MAX + 800)

static const char *unit_of(int out)
{
    return out == HN_OUT_PEAK_HEAD_REL_T1 ? "°"
         : out == HN_OUT_PEAK_HEAD_X      ? "mm"
         : out == HN_OUT_NIC_MAX          ? "m²/s²"
                                          : "1";
}

/* One page's figure: target t, output o (page of npage). */
typedef struct page_data {
    double main[HN_STUDY_MAX_PARAMS], merr[HN_STUDY_MAX_PARAMS], inner[HN_STUDY_MAX_PARAMS],
        ierr[HN_STUDY_MAX_PARAMS];
    const char *names[HN_STUDY_MAX_PARAMS];
    char title[300], sub[200];
    char footer[FOOTER_LEN], esc[FOOTER_LEN + 400];
    hn_fig_tornado_data d;
} page_data;

static void page(page_data *g, const hn_sensitivity *a, const hn_study *s, int t, int o, int pg,
                 int npage)
{
    const hn_sensitivity_result *r = &a->res[t * HN_STUDY_NOUT + o];
    int sobol = a->o.sobol;
    for (int k = 0; k < s->nparam; k++) {
        g->names[k] = s->param[k].path;
        g->main[k] = sobol ? r->sr[k].ST : r->mr[k].mu_star;
        g->merr[k] = sobol ? r->sr[k].ST_se : r->mr[k].sigma;
        g->inner[k] = sobol ? r->sr[k].S1 : r->mr[k].mu;
        g->ierr[k] = sobol ? r->sr[k].S1_se : NAN;
    }
    snprintf(g->title, sizeof g->title, "Sensitivity of %s", hn_study_output_label(o));
    snprintf(g->sub, sizeof g->sub, "%s, %s", s->target[t].name,
             sobol ? "Sobol (Saltelli)" : "Morris");
    snprintf(g->sub + strlen(g->sub), sizeof g->sub - strlen(g->sub),
             sobol ? ", N = %d" : ", r = %d", a->o.samples);
    int finished, at_end = hn_sensitivity_at_end_count(a, t, o, &finished);
    if (at_end) /* then those runs' values are where they stopped, no peaks */
        snprintf(g->sub + strlen(g->sub), sizeof g->sub - strlen(g->sub),
                 "; in %d of %d runs at the run's end (still rising: no peak)", at_end, finished);
    /* the load case's statement of its corridors' scaling, as every report
     * footer gives it (docs/corridors.md), when they are its own */
    const hn_study_target *tg = &s->target[t];
    const char *own = hn_loadcase_corridors_path(tg->lc);
    char label[400] = "";
    if (own && !strcmp(own, tg->cs.path))
        hn_corridor_scaling_label(tg->lc, 0, label, sizeof label);
    snprintf(g->footer, sizeof g->footer,
             "model %s · case %d · load case %s (%s) · corridors %s%s%s%s%s%s · %d parameters "
             "varied over their ranges (the model file's E values; see the results CSV) "
             "· seed %lu · headneck %s · page %d of %d",
             s->model_path, tg->case_number, tg->name, hn_loadcase_path(tg->lc), tg->cs.path,
             tg->cs.source[0] || label[0] ? " (" : "", tg->cs.source,
             tg->cs.source[0] && label[0] ? ", " : "", label,
             tg->cs.source[0] || label[0] ? ")" : "", s->nparam, a->o.seed, hn_version(), pg + 1,
             npage);
    hn_fig_escape(g->footer, g->esc, sizeof g->esc, 0);
    g->d = (hn_fig_tornado_data){.title = g->title,
                                 .subtitle = g->sub,
                                 .sobol = sobol,
                                 .nparam = s->nparam,
                                 .name = g->names,
                                 .main = g->main,
                                 .main_err = g->merr,
                                 .inner = g->inner,
                                 .inner_err = sobol ? g->ierr : NULL,
                                 .unit = unit_of(o),
                                 .footer = g->esc,
                                 .estimated = 1,
                                 .synthetic = hn_study_target_synthetic(tg)};
}

/* Every page into pdf (and PNGs, listed in png_set's index.txt as the
 * other reports list theirs: page, file and title, tab-separated). */
static hn_status pages(hn_pdf *pdf, page_data *g, const hn_sensitivity *a, const hn_study *s,
                       hn_outset *png_set, int npage)
{
    int pg = 0;
    hn_csv_writer index = {0};
    if (png_set) {
        char path[PATH_MAX * 2];
        HN_TRY(hn_outset_file(png_set, "index.txt", path, sizeof path));
        HN_TRY(hn_csv_open(&index, path));
        fprintf(index.fp, "# headneck %s sensitivity: one PNG per page (150 dpi, %.2f × %.2f in)\n",
                hn_version(), HN_A4_LANDSCAPE_W_PT / 72.0, HN_A4_LANDSCAPE_H_PT / 72.0);
        fprintf(index.fp, "page\tfile\ttitle\n");
    }
    hn_status st = HN_OK;
    for (int t = 0; t < s->ntarget; t++)
        for (int o = 0; o < HN_STUDY_NOUT; o++) {
            if (!hn_sensitivity_output_computed(a, &a->res[t * HN_STUDY_NOUT + o]))
                continue; /* the CSV says "not computed" */
            page(g, a, s, t, o, pg, npage);
            if (st == HN_OK)
                st = hn_pdf_figure(pdf, hn_fig_tornado_fn, &g->d);
            if (st == HN_OK && png_set) {
                char name[PATH_MAX], png[PATH_MAX * 2];
                snprintf(name, sizeof name, "sensitivity_%s_%s.png", s->target[t].name,
                         hn_study_output_name(o));
                st = hn_outset_file(png_set, name, png, sizeof png);
                if (st == HN_OK)
                    st =
                        hn_png_render(png, HN_A4_LANDSCAPE_W_PT / 72.0, HN_A4_LANDSCAPE_H_PT / 72.0,
                                      150.0, hn_fig_tornado_fn, &g->d);
                char title[sizeof g->title];
                hn_doc_plain_text(g->title, title, sizeof title);
                fprintf(index.fp, "%d\t%s\t%s (%s)\n", pg + 1, name, title, s->target[t].name);
            }
            pg++;
        }
    if (png_set && st == HN_OK)
        return hn_csv_commit(&index);
    if (png_set)
        hn_csv_abort(&index);
    return st;
}

hn_status hn_sensitivity_pages_write(const hn_sensitivity *a, const hn_study *s,
                                     const char *pdf_path, const char *png_dir, hn_outset *set,
                                     int *npage_out)
{
    int npage = 0;
    for (int i = 0; i < s->ntarget * HN_STUDY_NOUT; i++)
        npage += hn_sensitivity_output_computed(a, &a->res[i]);
    *npage_out = npage;
    hn_outset *use = set; /* taken over */
    hn_status st = set ? HN_OK : hn_outset_begin(png_dir, "sensitivity", &use);
    if (st != HN_OK)
        return st;
    char staged[PATH_MAX];
    hn_pdf *pdf = NULL;
    page_data *g = NULL;
    if ((st = hn_outset_extra(use, pdf_path, staged, sizeof staged)) == HN_OK)
        st = hn_pdf_begin(staged, &pdf);
    if (st == HN_OK && !(g = calloc(1, sizeof *g)))
        st = hn_error(HN_ERR_NOMEM, "out of memory");
    if (st == HN_OK)
        st = pages(pdf, g, a, s, png_dir ? use : NULL, npage);
    free(g);
    if (st == HN_OK) {
        st = hn_pdf_end(pdf);
        pdf = NULL;
    }
    if (st == HN_OK)
        return hn_outset_commit(use);
    char msg[2048];
    snprintf(msg, sizeof msg, "%s", hn_last_error());
    if (pdf)
        hn_pdf_abort(pdf);
    hn_outset_abort(use);
    return hn_error(st, "%s", msg);
}
