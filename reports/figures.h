/*
 * figures.h - the report's figures. Each is drawn once onto a cairo_t of
 * width × height pt by a function that does not know the output format
 * (surface.h decides PDF page or PNG). Inputs are plain arrays and strings;
 * text fields are Pango markup. Each figure also has an hn_figure_fn form
 * (..._fn) taking its data struct as user_data.
 */
#ifndef HN_FIGURES_H
#define HN_FIGURES_H

#include "plot.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A corridor plot beside its error graph (paper Figs. 10-15). */
typedef struct hn_fig_corridor_data {
    const double *time_ms;      /* n sample times, ms */
    const double *lo, *hi;      /* corridor limits lo(t), hi(t); NaN: no corridor there */
    const double *mean;         /* corridor mean μ(t) = (lo + hi)/2, or NULL (not drawn) */
    const double *model;        /* the model's response m(t); NaN: not drawn */
    const double *error;        /* e(t) = m − clamp(m, lo, hi) (docs/model.md §9), or NULL */
    size_t n;                   /* samples (>= 2) */
    const char *channel;        /* e.g. "Head angle rel. T1" */
    const char *unit;           /* e.g. "°", "mm" */
    const char *case_label;     /* e.g. "case 3", or NULL */
    const char *corridor_label; /* legend text for the band, or NULL for "corridor" */
    double window_end_ms;       /* > 0: the corridor window [0, T] ends here before the last
                                   sample; marked on both panels (the model goes on) */
    const char *footer;         /* the page's footer line, or NULL */
    int synthetic;              /* 1: draw the "SYNTHETIC DATA" marker */
    int estimated;              /* 1: the "ESTIMATED (E)" note: the model curve
                                   comes from parameters that include estimates */
    hn_axes *axes_out;          /* if not NULL, receives the two panels as drawn:
                                   [0] corridor, [1] error (for tests, overlays) */
    const char *mean_label;     /* the mean's legend, or NULL for "corridor mean μ" (e.g. a
                                   set's own average curve drawn as `mean`) */
} hn_fig_corridor_data;

hn_status hn_fig_corridor(cairo_t *cr, double width, double height, const hn_fig_corridor_data *d);
hn_status hn_fig_corridor_fn(cairo_t *cr, double width, double height, void *user_data);

/* Grouped bars, e.g. ε_T and ε_R per case with the best case marked
 * (paper Fig. 17), or maximum absolute errors per case (Fig. 16). */
typedef struct hn_fig_bars_data {
    const char *title;               /* figure title */
    const char *y_label;             /* with its unit, e.g. "error (mm, deg)" */
    int ngroups, nseries;            /* groups (cases) × series (metrics) */
    const char *const *group_label;  /* ngroups labels, e.g. "case 1" */
    const char *const *series_label; /* nseries legend labels, e.g. "ε<sub>T</sub>" */
    const double *value;             /* value[g * nseries + s]; non-finite: no bar */
    int best_group;                  /* marked "best", or -1 */
    const char *footer;              /* footer line, or NULL */
    int synthetic;                   /* 1: draw the "SYNTHETIC DATA" marker */
    int estimated;                   /* 1: the "ESTIMATED (E)" note (model results) */
    hn_axes *axes_out;               /* if not NULL, receives the panel as drawn */
} hn_fig_bars_data;

hn_status hn_fig_bars(cairo_t *cr, double width, double height, const hn_fig_bars_data *d);
hn_status hn_fig_bars_fn(cairo_t *cr, double width, double height, void *user_data);

/* ---- the model's functions and inputs (fig_model.c) ----------------------- */

/* Torque-angle curves of a joint spring (paper Fig. 5): the moment s·M(θ) ± P(δ)
 * (-hn_force_spring_torque) for each stiffness scale, the unscaled male curve dashed, the range-of-
 * motion stops marked. The y axis spans the curves within the RoM; the
 * stops' rise leaves the plot. */
typedef struct hn_fig_torque_data {
    const hn_model *model;
    const double *scales; /* stiffness scales s, or NULL with nscales 0: {0.40, 0.65} */
    int nscales;          /* 0 for the default; at most HN_SERIES_COLORS */
    double angle_min_deg, angle_max_deg; /* x range; equal (0, 0): −10° … +10° */
    int show_male;                       /* 1: the unscaled (s = 1) curve, dashed */
    const char *footer;                  /* footer line, or NULL */
    int synthetic;                       /* 1: the "SYNTHETIC DATA" marker */
    int estimated;     /* 1: the "ESTIMATED (E)" note (the curve is E in female35) */
    hn_axes *axes_out; /* if not NULL, receives the panel as drawn */
} hn_fig_torque_data;
hn_status hn_fig_torque(cairo_t *cr, double width, double height, const hn_fig_torque_data *d);
hn_status hn_fig_torque_fn(cairo_t *cr, double width, double height, void *user_data);

/* Each joint's own torque-angle curve of a per-level model (docs/model.md
 * §4.6): the moment s·M_j(θ) ± P_j(δ) (-hn_force_joint_spring_torque) at one
 * stiffness scale, C0/C1 first, a dot at each end of the joint's range of
 * motion (where its stop begins); the legend gives each range. The y axis
 * spans the curves within their ranges of motion. */
typedef struct hn_fig_torque_levels_data {
    const hn_model *model; /* per-level (hn_model_per_level) */
    double scale;          /* the stiffness scale s */
    const char *footer;
    int synthetic;
    hn_axes *axes_out; /* if not NULL, receives the panel as drawn */
} hn_fig_torque_levels_data;
hn_status hn_fig_torque_levels(cairo_t *cr, double width, double height,
                               const hn_fig_torque_levels_data *d);
hn_status hn_fig_torque_levels_fn(cairo_t *cr, double width, double height, void *user_data);

/* Damping functions c(t) of the cases (Figs. 6, 9), one colour per case,
 * with the pattern's onset / peak / hold-end / late times marked. */
typedef struct hn_fig_damping_data {
    const hn_model *model;
    const int *case_numbers; /* cases to draw, or NULL with ncases 0: all the model's */
    int ncases;
    double t_max_ms; /* x range 0 .. t_max_ms; 0: 250 ms */
    const char *footer;
    int synthetic;
    int estimated; /* 1: the "ESTIMATED (E)" note */
    hn_axes *axes_out;
} hn_fig_damping_data;
hn_status hn_fig_damping(cairo_t *cr, double width, double height, const hn_fig_damping_data *d);
hn_status hn_fig_damping_fn(cairo_t *cr, double width, double height, void *user_data);

/* The input (Figs. 2, 7): sled pulse, T1 a_x and a_z (m/s²) in one panel and
 * T1's angular acceleration (rad/s²) in a second, all in sled-frame signs
 * (z down, rearward rotation positive). Marked SYNTHETIC if the input is. */
typedef struct hn_fig_input_data {
    const hn_input *input;
    double t_max_ms; /* x range end; 0: the input's last sample */
    const char *footer;
    int synthetic;     /* forces the marker on; hn_input_is_synthetic also sets it */
    hn_axes *axes_out; /* if not NULL, 2 panels: [0] linear, [1] angular */
} hn_fig_input_data;
hn_status hn_fig_input(cairo_t *cr, double width, double height, const hn_fig_input_data *d);
hn_status hn_fig_input_fn(cairo_t *cr, double width, double height, void *user_data);

/* Stiffness-scale sensitivity (Fig. A1): one channel for several scales s
 * (e.g. 0.40, 0.55, 0.65, 0.75, 0.90), one colour each, optional corridor. */
typedef struct hn_fig_sensitivity_data {
    const double *time_ms; /* n sample times, ms */
    size_t n;
    int ncurve;                 /* 1..HN_SERIES_COLORS */
    const double *scale;        /* ncurve scales */
    const double *const *value; /* ncurve arrays of n values */
    const double *lo, *hi;      /* corridor, or NULL */
    const char *corridor_label;
    const char *channel, *unit; /* e.g. "Head angle rel. T1", "°" */
    const char *case_label;     /* or NULL */
    const char *footer;
    int synthetic, estimated;
    hn_axes *axes_out;
} hn_fig_sensitivity_data;
hn_status hn_fig_sensitivity(cairo_t *cr, double width, double height,
                             const hn_fig_sensitivity_data *d);
hn_status hn_fig_sensitivity_fn(cairo_t *cr, double width, double height, void *user_data);

/* ---- motion sequence (fig_motion.c) ---------------------------------------- */
/* One run's output channels, as in a simulation CSV (sled frame S, docs/model.md §8). */
typedef struct hn_motion_run {
    const char *label; /* e.g. "case 4" */
    size_t n;          /* rows */
    const double *time_ms;
    const double *t1_x_mm, *t1_z_mm, *t1_theta_deg; /* T1 rel. the sled and t = 0 */
    int njoint;                                     /* = the model's joint count */
    const double *joint_deg[16]; /* joint j (bottom, c7t1, first): "<joint>_deg" */
} hn_motion_run;

/* Fill a run from output channels by name (get(user_data, "t1_x_mm"), ...),
 * nrow rows: pointers into wherever the channels live. */
hn_status hn_motion_run_from_channels(const hn_model *m,
                                      const double *(*get)(void *user_data, const char *name),
                                      void *user_data, size_t nrow, const char *label,
                                      hn_motion_run *out);
/* The same from a finished simulation's channels (pointers into the sim). */
hn_status hn_motion_run_from_sim(const hn_model *m, const hn_sim *sim, const char *label,
                                 hn_motion_run *out);

/* The head-neck drawn as bodies at fixed intervals (Figs. 18-19): discs as
 * height × diameter rectangles along the arc tangent, the head as an egg
 * outline about its CG with its Frankfort line, T1 as a block; in the sled
 * frame (x_S right, −z_S up, equal scales); runs[1], if given, in grey. */
typedef struct hn_fig_motion_data {
    const hn_model *model;
    const hn_motion_run *runs; /* 1 or 2 runs; runs[1] is superimposed in grey */
    int nrun;
    double interval_ms;   /* 0: 25 ms */
    double t_end_ms;      /* 0: 250 ms (snapshots 0, interval, ..., t_end) */
    int overlaid;         /* 0: snapshots side by side; 1: all at their place */
    double head_length_m; /* 0: 0.1848 m (P, 35th-percentile female head length) */
    double head_height_m; /* 0: 0.215 m (E, vertex to chin) */
    const char *footer;
    int synthetic, estimated;
    hn_axes *axes_out;     /* if not NULL, receives the panel (mm, equal scales) */
    double *offset_mm_out; /* if not NULL, receives each snapshot's x shift, mm */
} hn_fig_motion_data;
hn_status hn_fig_motion(cairo_t *cr, double width, double height, const hn_fig_motion_data *d);
hn_status hn_fig_motion_fn(cairo_t *cr, double width, double height, void *user_data);

/* ---- result pages (fig_results.c) ------------------------------------------ */
/* Injury-criteria traces (docs/model.md §10), computed elsewhere: NIC(t) with the
 * 15 and 12 m²/s² (female, ADSEAT) thresholds, upper-neck Fx and Fz, My,
 * and Nkm(t); four panels. A NULL array shows "not available". */
typedef struct hn_fig_injury_data {
    const double *time_ms; /* n times, ms */
    size_t n;
    const double *nic;            /* m²/s², UNECE GTR 7 (docs/model.md §10.1) */
    const double *nic_bostrom;    /* Boström's form at OC (§10.2), or NULL */
    const double *fx, *fz;        /* upper-neck shear and axial force, head frame, N (CFC 1000) */
    const double *my;             /* upper-neck moment, N·m (CFC 600) */
    const double *my_lc;          /* the same at the load cell (CFC 600), or NULL */
    const double *nkm;            /* dimensionless */
    double nic_threshold;         /* 0: 15 m²/s² */
    double nic_threshold_female;  /* 0: 12 m²/s² (ADSEAT, 20% below) */
    double nic_t0_ms;             /* > 0: NIC's window start marked */
    double nic_window_ms;         /* > 0: the end of NIC's evaluation window marked */
    const char *nic_window_label; /* its label (NULL: "NIC window end") */
    const char *nic_label;        /* the NIC curve's legend (NULL: the definition) */
    const char *nkm_title;        /* the Nkm panel's title (NULL: "Nkm (Schmitt et al. 2002)") */
    const char *case_label;
    const char *footer;
    int synthetic, estimated;
    hn_axes *axes_out; /* if not NULL, 4 panels: NIC, forces, moment, Nkm */
} hn_fig_injury_data;
hn_status hn_fig_injury(cairo_t *cr, double width, double height, const hn_fig_injury_data *d);
hn_status hn_fig_injury_fn(cairo_t *cr, double width, double height, void *user_data);

/* ISO/TS 18571 ratings per channel (groups) and case (bars) over the grade
 * bands poor < 0.58 ≤ fair < 0.80 ≤ good < 0.94 ≤ excellent. */
typedef struct hn_fig_iso_data {
    const char *title;                /* or NULL */
    int nchannel, ncase;              /* ≤ HN_AXES_MAX_CATEGORIES, ≤ HN_SERIES_COLORS */
    const char *const *channel_label; /* nchannel */
    const char *const *case_label;    /* ncase, or NULL (no legend) */
    const double *score;              /* score[c * ncase + k] in [0, 1]; non-finite: no bar */
    const char *footer;
    int synthetic, estimated;  /* markers, as in hn_fig_bars_data */
    const char *estimate_note; /* not NULL: the ESTIMATED note's text (else the default) */
    hn_axes *axes_out;
} hn_fig_iso_data;
hn_status hn_fig_iso(cairo_t *cr, double width, double height, const hn_fig_iso_data *d);
hn_status hn_fig_iso_fn(cairo_t *cr, double width, double height, void *user_data);

/* Maximum absolute errors per case (Fig. 16): head x, z (mm), head angle
 * and head angle rel. T1 (°). */
typedef struct hn_fig_max_errors_data {
    int ncases;
    const char *const *case_label;
    const double *head_x_mm, *head_z_mm, *head_theta_deg, *head_rel_t1_deg; /* ncases each */
    int best_case; /* marked "best", or -1 */
    const char *footer;
    int synthetic, estimated; /* markers, as in hn_fig_bars_data */
    hn_axes *axes_out;
} hn_fig_max_errors_data;
hn_status hn_fig_max_errors(cairo_t *cr, double width, double height,
                            const hn_fig_max_errors_data *d);
hn_status hn_fig_max_errors_fn(cairo_t *cr, double width, double height, void *user_data);

/* The paper's Eq. (1)-(6) per case (Fig. 17): hn_fig_eps draws ε_T (mm/ms)
 * and ε_R (°/ms), hn_fig_norm_scores S_T, S_R and S (dimensionless). */
typedef struct hn_fig_scores_data {
    int ncases;
    const char *const *case_label;
    const double *eps_t, *eps_r; /* ncases each (hn_fig_eps) */
    const double *s_t, *s_r, *s; /* ncases each (hn_fig_norm_scores; s also picks the best) */
    int best_case;               /* -1: the lowest S if s is given, else none */
    const char *footer;
    int synthetic, estimated; /* markers, as in hn_fig_bars_data */
    hn_axes *axes_out;
} hn_fig_scores_data;
hn_status hn_fig_eps(cairo_t *cr, double width, double height, const hn_fig_scores_data *d);
hn_status hn_fig_eps_fn(cairo_t *cr, double width, double height, void *user_data);
hn_status hn_fig_norm_scores(cairo_t *cr, double width, double height, const hn_fig_scores_data *d);
hn_status hn_fig_norm_scores_fn(cairo_t *cr, double width, double height, void *user_data);

/* A page with one table of plain string cells (markup), e.g. cases × scores. */
typedef struct hn_fig_table_data {
    const char *title;
    const char *const *cell; /* cell[r * ncol + c]; row 0 the header */
    int nrow, ncol;
    double font_size; /* 0: 9 pt (shrinks to fit the width) */
    const char *note; /* a paragraph under the table, or NULL */
    const char *footer;
    int synthetic;
    const char *estimate_note; /* not NULL: the "ESTIMATED (E)" note with this text */
} hn_fig_table_data;
hn_status hn_fig_table(cairo_t *cr, double width, double height, const hn_fig_table_data *d);
hn_status hn_fig_table_fn(cairo_t *cr, double width, double height, void *user_data);

/* ---- title page (fig_title.c) ---------------------------------------------- */
/* Model name and description, every parameter of the model file with its
 * value, P/D/E tag and source (two tables side by side), the load case,
 * input and corridor sources, hn_version() and the date, and the tags' legend. */
typedef struct hn_fig_title_data {
    const hn_model *model;
    const char *loadcase;     /* plain text (escaped here), or NULL */
    const char *input_source; /* e.g. the input file and "SYNTHETIC JARI-like" */
    const char *corridor_source;
    const char *run;  /* how the cases ran, or NULL */
    const char *date; /* NULL: now, UTC */
    const char *footer;
    int synthetic;
} hn_fig_title_data;
hn_status hn_fig_title(cairo_t *cr, double width, double height, const hn_fig_title_data *d);
hn_status hn_fig_title_fn(cairo_t *cr, double width, double height, void *user_data);

#ifdef __cplusplus
}
#endif

#endif /* HN_FIGURES_H */
