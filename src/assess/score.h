/*
 * score.h - scoring one simulated case against a corridor set, and the
 * validation JSON (internal). Used by `headneck score` and `validate`.
 */
#ifndef HN_SCORE_H
#define HN_SCORE_H

#include "assess/corridor.h"
#include "model/injury.h"
#include "assess/iso18571.h"
#include "assess/metrics.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A simulation's output channels by name (1 ms rows from t = 0), e.g.
 * hn_sim_channel or a CSV table; NULL if absent. */
typedef const double *(*hn_channel_fn)(void *user_data, const char *name);
/* The two sources of channels: a finished simulation (user_data: hn_sim *)
 * and a CSV table (user_data: hn_table *, e.g. a simulation CSV read back). */
const double *hn_channel_of_sim(void *sim, const char *name);
const double *hn_channel_of_table(void *table, const char *name);

/* The injury criteria of one run (docs/model.md §10), from its channels. */
typedef struct hn_injury_result {
    hn_injury_config config; /* the intercepts, load cell and T0 rule used */
    /* NIC as UNECE GTR 7 / Euro NCAP define it (nic_m2ps2) */
    int nic_ok;
    double nic_max, nic_t_ms;     /* its maximum over the window, and when */
    double nic_t0_ms, nic_end_ms; /* the window [T0, end] */
    hn_nic_end_rule nic_end_rule;
    int nic_at_window_end; /* the maximum lies within HN_PEAK_AT_END_MS of the window's end */
    /* Boström's form at the occipital condyles, sled-horizontal (nic_bostrom_oc_m2ps2) */
    int bostrom_ok;
    double bostrom_max, bostrom_t_ms; /* over 0 .. HN_NIC_BOSTROM_WINDOW_MS */
    double bostrom_end_ms;            /* that window's end: 150 ms or the record's end */
    int bostrom_at_end;               /* the maximum lies at that end of a shorter record */
    /* Nkm from the CFC 1000 shear force and CFC 600 moment */
    int nkm_ok;
    double nkm_max, nkm_t_ms;
    int nkm_quadrant;
    int nkm_at_end; /* the maximum lies at the record's end: still rising */
    /* With a head restraint (config.restraint; docs/model.md §18.5): NIC's
     * maximum with the window ended as without contact (the retraction or
     * cap rule), to set beside the contact-windowed one; and the head's
     * rebound velocity: the largest forward (+x of S) velocity of the head
     * CG relative to the sled after T-HRC(end), from head_x_mm by central
     * differences, m/s (rebound_ok 0 without an end of contact) */
    int nic_free_ok;
    double nic_free_max, nic_free_t_ms, nic_free_end_ms;
    int rebound_ok;
    double rebound_mps, rebound_t_ms;
    int rebound_at_end; /* the largest velocity lies at the record's end */
} hn_injury_result;

/* Where a run's injury configuration comes from: a finished simulation
 * (get == hn_channel_of_sim) knows its own; a simulation CSV read back
 * (hn_channel_of_table) names it in its "# nkm_intercepts_N_Nm:",
 * "# nkm_intercepts_source:", "# load_cell_offset_mm:" and "# nic_t0:"
 * lines; anything else, or a table without them, gets the defaults
 * (Schmitt's male intercepts: the source says so). A line's value too
 * long for its field is refused (HN_ERR_INVALID naming file:line and the
 * limit); a simulation's own configuration is always HN_OK. */
hn_status hn_injury_config_of_channels(hn_channel_fn get, void *user_data, hn_injury_config *cfg);

/* The criteria of nrow 1 ms rows: NIC over its window (docs/model.md §10.1)
 * from head_ax_head_cfc60_mps2, t1_ax_t1_cfc60_mps2, sled_ax_mps2 and
 * head_x_rel_t1_mm; Boström's NIC from t1_ax_mps2 and oc_ax_mps2; Nkm from
 * upper_neck_fx_cfc1000_N and upper_neck_my_cfc600_Nm with cfg's
 * intercepts. A criterion whose channels are missing or cannot be computed
 * is left out (its *_ok 0) and note (note_len bytes) says why. */
void hn_injury_assess(hn_channel_fn get, void *user_data, size_t nrow, const hn_injury_config *cfg,
                      hn_injury_result *out, char *note, size_t note_len);

/* The injury entries of scores.json and compare.json at indent ind:
 * "NIC": {...}, "nic_bostrom_oc": {...}, "Nkm": {...} (each followed by
 * ",\n"). */
void hn_json_write_injury(FILE *fp, const hn_injury_result *r, int ind);

/* "≥ 80.05 (still rising at 250 ms)" for a peak at the end of its record,
 * else the value ("%.4g"); negative values at the end read "≤ … (still
 * falling …)". Returns out. */
const char *hn_peak_text(double value, int at_end, double end_ms, char *out, size_t len);
/* A summary's value (formatted with its unit) at t_ms of a record ending at
 * end_ms: "80.04 deg at 175 ms", or at the end (hn_peak_at_end), where the
 * curve had not turned, "≥ 80.04 deg (still rising at 250 ms)" (largest: the
 * run's largest value; else its lowest, "≤ … (still falling …)"); the time
 * with ms_digits decimals. Returns out. */
const char *hn_peak_when_text(const char *value, int largest, double t_ms, double end_ms,
                              int ms_digits, char *out, size_t len);

typedef struct hn_case_result {
    double T_ms; /* evaluation interval [0, T] */
    int nchan;   /* corridor channels the model has */
    char channel[HN_CORRIDOR_MAX][HN_NAME_LEN];
    double max_abs_error[HN_CORRIDOR_MAX]; /* channel units */
    hn_iso18571 iso[HN_CORRIDOR_MAX];      /* model vs the reference: the corridor's mean
                                              curve where its source gives one (iso_ref),
                                              else the corridor mean (lo + hi)/2 */
    int iso_ref[HN_CORRIDOR_MAX];          /* 1: rated against the source's mean curve */
    /* The model's peak over the whole simulation, not only [0, T]: the
     * sample of largest |value| (its signed value, channel units), its time,
     * and whether it lies after T (outside the corridor window). */
    double peak[HN_CORRIDOR_MAX], peak_t_ms[HN_CORRIDOR_MAX];
    int peak_outside_window[HN_CORRIDOR_MAX];
    /* the peak at the simulation's end (within HN_PEAK_AT_END_MS): not a
     * peak, the curve still rising; and the first local maximum, if any */
    int peak_at_end[HN_CORRIDOR_MAX], has_first_max[HN_CORRIDOR_MAX];
    double first_max[HN_CORRIDOR_MAX], first_max_t_ms[HN_CORRIDOR_MAX];
    double end_ms;    /* the simulation's last sample */
    hn_scores scores; /* ε_T, ε_R, S_T, S_R, S (NaN where a channel is missing) */
    /* The criteria (docs/model.md §10): NIC_max as GTR 7 defines it over its
     * window, Nkm_max with the run's intercepts; NaN where not computed. */
    double nic_max_m2ps2, nic_t_ms;
    double nkm_max;
    int nkm_quadrant;
    double nkm_t_ms;
    hn_injury_result injury; /* everything else about them */
    char note[1024];         /* what was missing or skipped */
} hn_case_result;

/*
 * Score one case: `get` gives the model's channels, nrow rows at 1 ms.
 * T_ms <= 0 picks T = min(model duration, the latest time every corridor
 * covers, floored to 1 ms); otherwise the given T, which must be covered.
 * Corridor channels the model lacks are noted and skipped.
 */
hn_status hn_case_score(hn_channel_fn get, void *user_data, size_t nrow,
                        const hn_corridor_set *corridors, double T_ms, hn_case_result *out);

/* Before a run of duration_ms: its scores' window, T_ms (> 0: --T-ms) or
 * else what the corridors cover (hn_case_score's), lies within it; if not,
 * HN_ERR_ARG naming what (the load case), the window and the options
 * (--T-ms only if t_option: the command has it). */
hn_status hn_score_window_fits(const char *what, const hn_corridor_set *corridors, double T_ms,
                               double duration_ms, int t_option);

/* Write the CASE object (max_abs_error, eps_T, eps_R, S_T, S_R, S,
 * iso18571, NIC_max, Nkm_max, ... ) at the given indent; NaN as null.
 * with_units adds the "units" member. */
void hn_json_write_case(FILE *fp, const hn_case_result *c, int indent, int with_units);
/* One ISO/TS 18571 rating as {"Z":…, "EP":…, "EM":…, "ES":…, "R":…, "grade":…};
 * mean_reference adds "reference": "mean curve". */
void hn_json_write_iso18571(FILE *fp, const hn_iso18571 *r, int mean_reference);
/* The "units" object. */
void hn_json_write_units(FILE *fp, int indent);
/* What `headneck score` scored: the simulation CSV, the run its header
 * names, and the corridors. */
typedef struct hn_json_scored {
    const char *sim;            /* the simulation CSV */
    const struct hn_table *tab; /* it as read (its '# key: value' header) */
    const char *corridors;      /* the corridor file */
    const char *source;         /* the source scored ("" or NULL: none) */
} hn_json_scored;
/* A file holding one CASE object with units (`headneck score --json`);
 * with what (may be NULL) "scored": {"sim", and the header's "model",
 * "model_file", "case", "loadcase", "input", "synthetic", "integrator",
 * "dynamics", "control", "head_restraint" it has, each a string} and
 * "corridors": {"path", "source", "scaling": null} after the units. */
hn_status hn_json_write_case_file(const char *path, const hn_case_result *c,
                                  const hn_json_scored *what);
/* How the cases were run, for scores.json's "run" member. */
typedef struct hn_json_run {
    const char *model_file; /* NULL: left out (compare's runs have several) */
    const char *control;    /* "none", "posture", "posture+reflex" */
    const char *integrator; /* "cvode" or "rkm" */
    const char *dynamics;   /* "chain" or "simbody" */
    double rtol, atol;
    /* What the cases ran on (validate; compare's sets name their own):
     * written when loadcase is set. */
    const char *loadcase;   /* the load case file ("" none), NULL: the four below left out */
    const char *input;      /* the input file the runs took */
    const char *input_from; /* "--input" or "the load case's" */
    double duration_ms, dt_ms;
    /* The head restraint: NULL none (written as null); else its file (or
     * "the head_restraint block's defaults") and the placement with
     * whose each number is ("--backset-mm", "the seat file's", ...). */
    const char *restraint;
    double backset_mm, height_mm;
    const char *backset_from, *height_from;
} hn_json_run;

/* run as {"model_file" (left out if NULL), "control", "integrator", "rtol",
 * "atol", "dynamics", and with loadcase set "loadcase", "input",
 * "input_from", "duration_ms", "dt_ms", "head_restraint" (null, or {"file",
 * "backset_mm", "backset_from", "height_mm", "height_from"})}: scores.json's
 * and compare.json's "run". */
void hn_json_write_run(FILE *fp, const hn_json_run *run);

/* {"units":…, "best_case":N, "best_case_note":…, "run":…, "corridors":…, "cases":{"1":CASE,…}}
 * (`headneck validate`); case_number[i] labels cases[i]; best_case < 0 writes
 * null; best_note (NULL: none) becomes "best_case_note" (what the best case
 * means, e.g. against synthetic corridors). "corridors" names the set scored
 * against and, from lc (the load case whose statement applies to that file, or
 * NULL), its scaling (assess/corridor_label.h); corridors NULL leaves the member
 * out; run (NULL: left out) says how the cases ran. Written via a temporary
 * file renamed on success. */
hn_status hn_json_write_validation(const char *path, const hn_case_result *cases,
                                   const int *case_number, int ncase, int best_case,
                                   const char *best_note, const hn_json_run *run,
                                   const hn_corridor_set *corridors, const hn_loadcase *lc);

/* The case's error signals (`headneck validate`'s case<N>_errors.csv):
 * time_ms over the window of r, and per scored channel the model (get,
 * user_data), the corridor's lo and hi and e = m - clamp(m, lo, hi), via a
 * temporary file renamed on success. */
hn_status hn_case_write_errors(const char *path, hn_channel_fn get, void *user_data,
                               const hn_corridor_set *corridors, const hn_case_result *r);

/* A readable table of one case's scores (channels, ISO 18571, ε, S, NIC, Nkm). */
void hn_case_result_print(FILE *fp, const hn_case_result *r);

#ifdef __cplusplus
}
#endif

#endif /* HN_SCORE_H */
