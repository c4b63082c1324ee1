/*
 * report.h - the validation report: every figure of docs/model.md §11 for one or
 * more sets of scored cases, as pages of one PDF and, optionally, one PNG
 * per page with a stable, descriptive name (case3_head_rel_t1.png).
 *
 * The report does not run or score anything: the caller (`headneck report`)
 * hands it each case's output channels and its hn_case_result. Pages are
 * planned first (so footers can say "page k of N"), then drawn; the PDF is
 * written to a temporary file and renamed only when every page and every
 * PNG succeeded.
 */
#ifndef HN_REPORT_H
#define HN_REPORT_H

#include "assess/score.h"
#include "base/base.h"
#include "reports/surface.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_REPORT_MAX_CASES 6 /* = HN_SERIES_COLORS: one colour per case */
#define HN_REPORT_MAX_SCALES 6

/* One case of a set: its channels (1 ms rows from t = 0) and its scores. */
typedef struct hn_report_case {
    int number;        /* the model's case number */
    hn_channel_fn get; /* the case's output channels by name (docs/model.md §8) */
    void *user_data;
    size_t nrow;
    hn_case_result result; /* scored against the set's corridors */
} hn_report_case;

/* A stiffness-scale study of one case (Fig. A1): the same case run with
 * stiffness scales s[i]. */
typedef struct hn_report_sensitivity {
    int case_number;
    int nscale; /* 0: no sensitivity pages */
    double scale[HN_REPORT_MAX_SCALES];
    void *user_data[HN_REPORT_MAX_SCALES]; /* channels of each run, read with get */
    hn_channel_fn get;
    size_t nrow;
} hn_report_sensitivity;

/* Cases run under one load case and scored against one corridor set. */
typedef struct hn_report_set {
    const char *name;          /* shown in titles, e.g. "JARI-like, SYNTHETIC corridors" */
    const char *png_prefix;    /* PNG names start with it: "" or "passive_" */
    const char *loadcase_name; /* e.g. "jari_synthetic" (or NULL) */
    const char *loadcase_path; /* file, or NULL */
    const hn_input *input;     /* the T1 input the cases ran with (its figure and source) */
    const hn_corridor_set *corridors;
    const char *corridor_label;   /* the band's legend, e.g. "SYNTHETIC corridor (mean ± SD)" */
    const char *corridor_scaling; /* how the corridors relate to their specimens' size,
                                          plain text (assess/corridor_label.h): the short
                                          label on every footer, or NULL: not stated */
    const char *corridor_scaling_full; /* the long one (title page), or NULL */
    int synthetic;                     /* the load case, input or corridors are synthetic */
    int input_synthetic; /* the input, or the load case that runs it, says synthetic: the input
                            and injury pages' mark (the load case's synthetic: true missed them) */
    const char *run; /* how the cases ran (control, integrator, tolerances, dynamics), or NULL */
    const hn_report_case *cases; /* ncase, in the order shown */
    int ncase;                   /* 1 .. HN_REPORT_MAX_CASES */
    const char *channels;        /* corridor pages for these channels (comma-separated), "all",
                                    or NULL: every scored channel but T1's own (t1_*: the
                                    prescribed input, shown on the input page) */
    int motion_case[2];          /* motion sequence: case numbers, [1] in grey; 0: none */
    hn_report_sensitivity sensitivity; /* nscale 0: none */
} hn_report_set;

/* A page another module draws (a study, an embedding host), appended after
 * the sets: the report plans it, names its PNG, writes its footer (the
 * sources of set `set`, or none if -1, with the page number) into
 * footer[footer_len] just before drawing, and draws it with fn(data). The
 * figure puts footer on its page and marks synthetic or estimated data. */
typedef struct hn_report_extra_page {
    const char *name;  /* PNG stem, e.g. "mujoco_host" */
    const char *title; /* for index.txt */
    int set;           /* whose sources the footer names, or -1 */
    const char *cases; /* the footer's case text, e.g. "case 3" */
    hn_figure_fn fn;
    void *data;
    char *footer; /* filled before fn runs; the figure data should point at it */
    size_t footer_len;
    const char *sources; /* with set -1: the footer's sources (markup) in place of "input:
                            none ... corridors: none" (e.g. another model, load case and
                            corridors); NULL: as before */
    int early; /* 1: right after the model's own pages (title .. damping), before the sets,
                  in the order given; 0: after the sets */
} hn_report_extra_page;

/* At most this many extra pages per report (a calibrated model's five and
 * the hosts' two today). */
#define HN_REPORT_MAX_EXTRA 32

typedef struct hn_report {
    const hn_model *model;
    const hn_report_set *sets;
    int nset;                          /* 1 or 2 */
    const hn_report_extra_page *extra; /* pages after the sets, or NULL */
    int nextra;
    const char *pdf_path; /* the report */
    const char *png_dir;  /* one PNG per page here, or NULL */
    double png_dpi;       /* 0: 150 */
    const char *date;     /* title page date, or NULL for now (UTC) */
    int quiet;            /* no progress on stderr */
    hn_outset *set;       /* an output set the caller began on png_dir (or without a folder)
                           * for the PNGs and the PDF, which hn_report_write takes over:
                           * committed on success, aborted on failure; NULL: its own */
} hn_report;

/* ---- the page plan: every page, decided before anything is drawn ---------- */
#define HN_REPORT_MAX_PAGES 256

typedef enum hn_report_page_kind {
    HN_PAGE_TITLE = 0,      /* model, parameters and their tags, sources */
    HN_PAGE_SUMMARY,        /* scores per case, all sets */
    HN_PAGE_TORQUE,         /* torque-angle curves (Fig. 5) */
    HN_PAGE_DAMPING,        /* damping functions (Figs. 6, 9) */
    HN_PAGE_INPUT,          /* a set's T1 input (Figs. 2, 7) */
    HN_PAGE_CORRIDOR,       /* one case and channel: corridor and error (Figs. 10-15) */
    HN_PAGE_MAX_ERRORS,     /* max |e| of the paper's four channels per case (Fig. 16) */
    HN_PAGE_EPS,            /* ε_T, ε_R per case (Fig. 17) */
    HN_PAGE_NORM_SCORES,    /* S_T, S_R, S per case (Fig. 17) */
    HN_PAGE_CHANNEL_ERRORS, /* max |e| per channel (sets without the paper's four channels) */
    HN_PAGE_ISO,            /* ISO/TS 18571 ratings */
    HN_PAGE_MOTION,         /* motion sequence (Figs. 18-19) */
    HN_PAGE_INJURY,         /* one case's NIC, upper-neck loads, Nkm */
    HN_PAGE_SENSITIVITY,    /* one channel's stiffness-scale study (Fig. A1) */
    HN_PAGE_EXTRA,          /* an hn_report_extra_page (channel: its index) */
    HN_PAGE_TORQUE_LEVELS   /* each joint's own torque-angle curve (a per-level model) */
} hn_report_page_kind;

typedef struct hn_report_page {
    hn_report_page_kind kind;
    int set;         /* index into hn_report.sets, or -1 for the report's own pages */
    int case_index;  /* the set's case (corridor, injury, motion pages), or -1 */
    int other_case;  /* motion: the case drawn in grey, or -1 */
    int channel;     /* corridor: index into the case's result.channel; sensitivity:
                         the score channel (assess/metrics.h); else -1 */
    char name[96];   /* the PNG's stem, e.g. "case3_head_rel_t1" */
    char title[512]; /* the title as index.txt lists it (hn_doc: cut with "…" beyond) */
} hn_report_page;

typedef struct hn_report_plan {
    int npage;
    hn_report_page page[HN_REPORT_MAX_PAGES];
} hn_report_plan;

/* Decide the report's pages, in order, without drawing anything: which
 * exist, their names and titles. Checks what each page needs (e.g. the
 * channels of the motion sequence) and fails, naming it, if it is missing. */
hn_status hn_report_plan_make(const hn_report *r, hn_report_plan *plan);

/* Plan and draw the report. On success *npages (if not NULL) receives the
 * page count. The PNGs, DIR/index.txt and the PDF are one output set
 * (reports/document.h): on failure nothing new is left at pdf_path or in
 * png_dir. */
hn_status hn_report_write(const hn_report *r, int *npages);

/* A short name for category axes: "head_rel_t1_deg" -> "head rel. T1 (°)",
 * "c2c3_deg" -> "C2–C3 (°)". */
void hn_report_channel_short(const char *channel, char *out, size_t len);

/* 1 if set's corridor pages include channel (see hn_report_set.channels). */
int hn_report_wants_channel(const hn_report_set *set, const char *channel);

/* The file stem for a channel: its name without the unit suffix
 * ("head_rel_t1_deg" -> "head_rel_t1"). */
void hn_report_channel_stem(const char *channel, char *out, size_t len);
/* A readable name and unit (Pango markup) for a channel:
 * "head_rel_t1_deg" -> "Head angle rel. T1", "°". */
void hn_report_channel_label(const char *channel, char *name, size_t name_len, char *unit,
                             size_t unit_len);

#ifdef __cplusplus
}
#endif

#endif /* HN_REPORT_H */
