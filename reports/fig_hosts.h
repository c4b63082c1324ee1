/*
 * fig_hosts.h - the report pages of the embedding hosts (docs/model.md §14, issue
 * 10): the neck inside MuJoCo's humanoid (plugin/hosts/mujoco) beside the
 * same neck with T1 prescribed by the load case (`headneck cosim`), and the
 * Simbody host's monolithic attachment beside its co-simulation through the
 * C ABI at several communication steps (plugin/hosts/simbody). The hosts
 * write CSV files into one folder; hn_report_hosts_load reads what is there
 * and hn_report_hosts_pages makes the extra pages (reports/report.h).
 *
 * Files (all optional, at least one page's worth required):
 *   mujoco_host.csv          headneck_mujoco_host --out (the real neck)
 *   mujoco_prescribed.csv    headneck cosim of the same case (the reference)
 *   simbody_steps.csv        headneck_simbody_host --out-dir (the table)
 *   simbody_monolithic.csv, simbody_cosim_<H>ms.csv  its time histories
 */
#ifndef HN_FIG_HOSTS_H
#define HN_FIG_HOSTS_H

#include "reports/figures.h"
#include "reports/report.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One time history in the channels' conventions (sled frame S, relative
 * to the sled and to t = 0; loads on T1 in the model frame). */
typedef struct hn_host_series {
    const char *label; /* legend (markup) */
    size_t n;
    const double *time_ms, *t1_x_mm, *t1_theta_deg, *head_rel_t1_deg;
    const double *load_fx_N, *load_fz_N, *load_my_Nm;
} hn_host_series;

/* The MuJoCo page: T1's motion relative to the sled (x, angle), the head's
 * angle relative to T1, and the three loads on T1, each panel with the
 * host's (two-way) and the prescribed run's curves. */
typedef struct hn_fig_host_data {
    const char *title;
    const hn_host_series *series; /* [0] the host, [1..] references */
    int nseries;                  /* 1..4 */
    const char *note;             /* a paragraph under the panels (markup), or NULL */
    const char *footer;
    int synthetic, estimated;
    hn_axes *axes_out; /* if not NULL, receives the 6 panels */
} hn_fig_host_data;
hn_status hn_fig_host(cairo_t *cr, double width, double height, const hn_fig_host_data *d);
hn_status hn_fig_host_fn(cairo_t *cr, double width, double height, void *user_data);

/* The Simbody page: head angle rel. T1 of the monolithic run, the
 * co-simulations' differences from it (head angle rel. T1, the load on T1)
 * over time, and the table of their largest differences against the
 * communication step. */
typedef struct hn_fig_host_steps_data {
    const char *title;
    const hn_host_series *series; /* [0] monolithic, [1..] co-simulations */
    int nseries;                  /* 1..HN_SERIES_COLORS */
    /* per co-simulation k >= 1, at its series' times (index k - 1): */
    const double *const *diff_rel_deg; /* its head angle rel. T1 minus the monolithic one */
    const double *const *diff_load_N;  /* |its load on T1 minus the monolithic one| (force) */
    const char *const *cell;           /* the table: cell[r * ncol + c], row 0 the header */
    int nrow, ncol;
    const char *note;
    const char *footer;
    int synthetic, estimated;
    hn_axes *axes_out; /* if not NULL, receives the 3 panels */
} hn_fig_host_steps_data;
hn_status hn_fig_host_steps(cairo_t *cr, double width, double height,
                            const hn_fig_host_steps_data *d);
hn_status hn_fig_host_steps_fn(cairo_t *cr, double width, double height, void *user_data);

/* ---- the pages from a hosts' folder ---------------------------------------- */

typedef struct hn_report_hosts hn_report_hosts;
/* Read DIR's host files (above). HN_ERR_IO/INVALID naming the file if one
 * is unreadable or lacks a column, or if DIR holds none of them. */
hn_status hn_report_hosts_load(const char *dir, hn_report_hosts **out);
/* The host files of h (read from dir) are runs of the model file
 * model_path (by its file name, as their headers record it): HN_ERR_INVALID
 * naming the file and both models otherwise. */
hn_status hn_report_hosts_check_model(const hn_report_hosts *h, const char *dir,
                                      const char *model_path);
/* The extra pages (at most 2; their data live in hosts): returns the count. */
int hn_report_hosts_pages(hn_report_hosts *hosts, hn_report_extra_page *pages, int max);
void hn_report_hosts_free(hn_report_hosts *hosts);

#ifdef __cplusplus
}
#endif

#endif /* HN_FIG_HOSTS_H */
