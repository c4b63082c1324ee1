/*
 * seat_report.h - the seat test's report (docs/model.md §19): a side view of
 * body, seat and head restraint at fixed times, the time histories, the
 * criteria table coloured against the Euro NCAP limits (set for BioRID II),
 * and optional pages of published values beside the model's; one or more
 * models on the same pages. Every page says that the seat's, the pulse's
 * and the bodies' numbers are estimates or reconstructions (E) and that the
 * limits were set for BioRID II, a male dummy.
 *
 * Frames: the side view in the sled's frame (x forward, z up, m, relative
 * to the sled: docs/model.md §1's M moving with the sled); time histories
 * as seat_run.h records them (head extension relative to T1 in the sled
 * frame S, extension +, from t = 0; upper-neck loads SAE J211-1).
 */
#ifndef HN_SEAT_REPORT_H
#define HN_SEAT_REPORT_H

#include "assess/seat_criteria.h"
#include "base/base.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HN_SEAT_REPORT_MAX_MODELS 6
#define HN_SEAT_REPORT_MAX_SNAPS 6

/* A side view at one time (relative to the sled, m; poses x, z, pitch flexion +). */
typedef struct hn_seat_report_snap {
    double t_ms;
    double hpoint[2], t1[3], head[3], seatback[3];
    int in_contact;
} hn_seat_report_snap;

typedef struct hn_seat_report_model {
    const char *name, *body;
    size_t n;
    double dt_s;
    /* n samples each from t = 0 (NULL: absent) */
    const double *ext_deg, *t1_ax, *head_ax, *fx, *fz, *hr_N;
    const hn_seat_criteria *criteria;
    /* the step check (docs/model.md §19.4): per criterion, in
     * hn_seat_criterion's order, 1 where it is not converged at the step
     * (hn_seat_step_sensitive); NULL: no check */
    const int *unconverged;
    const hn_seat_report_snap *snap;
    int nsnap;
} hn_seat_report_model;

/* The seat's lines for the side view (docs/model.md §19.2). */
typedef struct hn_seat_report_seat {
    const char *name;
    double bight_height_m, cushion_angle_rad, cushion_length_m;
    double recline_rad, back_length_m;
    double recliner_x_m, recliner_z_m; /* the recliner axis relative to the bight (sled axes) */
    int head_restraint;                /* 1: the runs had one (drawn above the seatback) */
} hn_seat_report_seat;

/* A page of a table (published values, the at-rest check): rows of cells
 * (markup), row 0 the header. */
typedef struct hn_seat_report_table {
    const char *title, *note;
    const char *const *cell;
    int nrow, ncol;
    const char *page;   /* the PNG's name after the prefix; NULL: published_K (K from 1) */
    int synthetic;      /* 1: marked SYNTHETIC DATA (the report sets it from its own) */
    const char *footer; /* the report sets it: its run line (the placement, case, control) */
} hn_seat_report_table;

typedef struct hn_seat_report {
    const char *title;      /* "Seat test: generic seat, medium pulse, backset 60 mm" */
    const char *pulse_name; /* the limits' key: low, medium, high (others: no limits) */
    double half_dt_ms;      /* the step check's step (the models' unconverged) */
    const char *run_text;   /* one line under the title: pulse, restraint, case */
    int synthetic;          /* 1: a synthetic pulse: every page marked SYNTHETIC DATA */
    hn_seat_report_seat seat;
    hn_seat_report_model model[HN_SEAT_REPORT_MAX_MODELS];
    int nmodel;
    const hn_seat_report_table *extra; /* NULL: none */
    int nextra;
    const char *page_prefix; /* the PNGs' names: PREFIX_side.png, ... ("seat_test") */
} hn_seat_report;

/* The number of pages hn_seat_report_pages draws. */
int hn_seat_report_npages(const hn_seat_report *r);

struct hn_document;
/* Draw r's pages into document d (reports/document.h). */
hn_status hn_seat_report_pages(struct hn_document *d, const hn_seat_report *r);

/* The seat study's page: criteria against the grid's one axis (the head
 * restraint's backset unless x_label says otherwise), one line per model
 * (n runs: each one's model index, axis value in backset_mm, criteria; ok
 * 0: a failed run, left out). */
typedef struct hn_seat_study_plot {
    const char *title, *run_text;
    int synthetic; /* 1: a synthetic pulse: the page marked SYNTHETIC DATA */
    int nmodel;
    const char *names[HN_SEAT_REPORT_MAX_MODELS];
    size_t n;
    const int *model, *ok;
    const double *backset_mm; /* the axis's values (backset, mm, unless x_label) */
    const char *x_label;      /* the axis's label; NULL: "backset (mm)" */
    const char *page;         /* the page's name; NULL: "seat_study_backset" */
    const hn_seat_criteria *criteria;
} hn_seat_study_plot;
hn_status hn_seat_study_page(struct hn_document *d, const hn_seat_study_plot *p);

#ifdef __cplusplus
}
#endif

#endif
