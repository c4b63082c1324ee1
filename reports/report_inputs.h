/*
 * report_inputs.h - what `headneck report` hands the report (report.h),
 * made ready: a set's cases read back from a `headneck validate` folder
 * with their provenance checked, the set's corridors and their label, each
 * case scored, and the channels and motion cases the options ask for
 * checked against what ran. Errors name the file, case or option
 * (hn_last_error()).
 */
#ifndef HN_REPORTS_REPORT_INPUTS_H
#define HN_REPORTS_REPORT_INPUTS_H

#include "io/csv.h"
#include "model/injury.h"
#include "reports/at_rest_page.h"
#include "reports/calibration_pages.h"
#include "reports/fig_hosts.h"
#include "reports/report.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How the runs read back must have been run, as the report's run options
 * say (its stiffness study runs with them): their provenance lines and
 * last row. */
typedef struct hn_report_runs {
    char integrator[96];  /* sim.c's integrator line: "cvode rtol 1e-05 atol 1e-06" */
    const char *dynamics; /* the dynamics line's first word: "chain" or "simbody" */
    const char *control;  /* the control line's first word, "" for none; NULL: the files' */
    double duration_ms;   /* the last row's time */
    /* --nkm-intercepts (N, N·m, N·m) and --load-cell-offset-mm (mm), when
     * given: the CSVs' nkm_intercepts_N_Nm and load_cell_offset_mm lines */
    int check_nkm, check_load_cell;
    double nkm[3], load_cell_mm[2];
} hn_report_runs;

/* What runs of these options write (hn_integrator, hn_dynamics,
 * hn_control_mode; nkm and load_cell_m, in m, NULL where not given). */
void hn_report_runs_make(hn_report_runs *r, int integrator, double rtol, double atol, int dynamics,
                         int control, double duration_ms, const hn_nkm_intercepts *nkm,
                         const double *load_cell_m);

/* DIR/case<N>.csv for each of the ncase cases into tables[]: 1 ms rows
 * from 0 to runs->duration_ms, provenance lines ("# model: ...", "# case:
 * ...") naming model m and the case, run as runs says, one load case and
 * input for all, which go into loadcase_from and input_from (PATH_MAX
 * bytes each; "" if none), and one control mode (none for files without
 * a control line), which goes into *control if it is HN_CONTROL_DEFAULT
 * (the options' hn_control_mode: none given). A load case or input the
 * options name (NULL: none) must be the same file. */
hn_status hn_report_read_cases(const char *dir, const hn_model *m, const int *cases, int ncase,
                               const hn_report_runs *runs, const char *loadcase, const char *input,
                               hn_table *tables, char *loadcase_from, char *input_from,
                               int *control);

/* A set's corridors: the file given (source NULL: its first), else the
 * load case's (its corridor_source); its name (the load case's, or "no
 * load case") into name and the label its pages give the corridor
 * ("SYNTHETIC corridor (virtual population)", "<source> corridor",
 * "corridor") into label. what names the set in a message ("cases"). */
hn_status hn_report_corridors(const char *what, const char *path, const char *source,
                              const hn_loadcase *lc, hn_corridor_set *cs, char *name,
                              size_t name_len, char *label, size_t label_len);

/* The set's corridor_scaling labels (assess/corridor_label.h) from the load case
 * whose corridors it shows: the short one into brief (the footers), the long one
 * into full (the title page), both pointed at by set; left NULL if lc states
 * nothing. */
void hn_report_corridor_scaling(hn_report_set *set, const hn_loadcase *lc, char *brief,
                                size_t brief_len, char *full, size_t full_len);

/* Score case c (its channels c->get, c->user_data, c->nrow) against cs over
 * [0, T_ms] (0: what the corridors cover) into c->result; a case with none
 * of the corridors' channels is an error. */
hn_status hn_report_score_case(hn_report_case *c, const hn_corridor_set *cs, double T_ms);

/* Every channel of the comma-separated list (NULL or "all": none to check)
 * must be one of case c's scored channels. */
hn_status hn_report_check_channels(const char *channels, const hn_report_case *c,
                                   const hn_corridor_set *cs);

/* The motion sequence's cases (Figs. 18-19) into motion[2] (motion[1] 0:
 * none): the nasked cases asked for (each must be among cases[ncase]),
 * else case 4 with case 3 in grey if both ran, else the first two that ran. */
hn_status hn_report_motion_cases(const int *cases, int ncase, const int *asked, int nasked,
                                 int motion[2]);

/* The pages of other modules, after the report's own, and what they hold. */
typedef struct hn_report_extras {
    hn_calib_pages *cal;      /* a calibrated model's (reports/calibration_pages.h), or NULL */
    hn_report_hosts *hosts;   /* the embedding hosts' (reports/fig_hosts.h), or NULL */
    hn_at_rest_page *at_rest; /* the at-rest page (reports/at_rest_page.h), or NULL */
} hn_report_extras;

/* What asks for them: cal NULL: no calibrated model; hosts_dir NULL: no
 * hosts; at_rest_loadcase NULL: no at-rest page (else case at_rest_case of
 * the model run at rest under it). */
typedef struct hn_report_extra_options {
    const hn_calib_pages_options *cal;
    const char *hosts_dir;
    const char *at_rest_loadcase;
    int at_rest_case;
    int quiet;
} hn_report_extra_options;

/* Build the pages into ex and append them to extra (*nextra of at most
 * HN_REPORT_MAX_EXTRA): the at-rest page first, then the calibrated
 * model's, then the hosts'. An error is prefixed with its option
 * ("--hosts: ", "--at-rest ...: "); free ex with hn_report_extras_free
 * either way. */
hn_status hn_report_extra_pages(const hn_model *model, const hn_report_extra_options *o,
                                hn_report_extras *ex, hn_report_extra_page *extra, int *nextra);
void hn_report_extras_free(hn_report_extras *ex);

#ifdef __cplusplus
}
#endif

#endif /* HN_REPORTS_REPORT_INPUTS_H */
