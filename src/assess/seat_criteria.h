/*
 * seat_criteria.h - the seat test's criteria (docs/model.md §19.5) from the
 * time histories of one run, and the Euro NCAP performance limits beside
 * them: NIC_max, Nkm_max (with named intercepts), the upper-neck shear,
 * tension and flexion and extension moment peaks, the T1 x acceleration peak, the peak head extension
 * relative to T1, the seatback's deflection, and, when the run had a head
 * restraint, T-HRC, the restraint's force and the head's rebound velocity.
 * The limits were set for BioRID II, a male dummy; criteria.json says so.
 */
#ifndef HN_SEAT_CRITERIA_H
#define HN_SEAT_CRITERIA_H

#include "model/injury.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One run's records, every dt_s from the pulse's onset (t = 0), n samples.
 * Accelerations body-fixed as NIC takes them (docs/model.md §10.1): t1_ax
 * the T1 accelerometer origin's along T1's own x axis, head_ax the head
 * CG's along the head's own x axis (m/s², gravity excluded); upper-neck
 * loads SAE J211-1 (fx > 0 forward on the head, fz > 0 tension, my > 0
 * flexion; N, N·m); head extension relative to T1 in degrees (extension
 * +, from t = 0); seatback deflection in degrees (rearward +). contact_N is
 * the head restraint's force magnitude (NULL: no head restraint). */
typedef struct hn_seat_record {
    size_t n;
    double dt_s;
    const double *t1_ax, *head_ax, *fx, *fz, *my, *ext_deg, *seatback_deg;
    const double *contact_N;
    double contact_threshold_N; /* T-HRC's: the restraint's (seat file), 0: HN_SEAT_CONTACT_N */
    const double *head_vx_rel;  /* head CG x velocity relative to the sled (m/s); may be NULL */
    /* > 0: the record was cut here, at T1's fold (ms; the seat run's: after
     * it no value is a seat test's), not at the run's end; 0: not cut */
    double fold_cut_ms;
} hn_seat_record;

/* A criterion's value and time, or why there is none. */
typedef struct hn_seat_value {
    int available;
    double value, t_ms;
    /* 1: t_ms lies at the record's end (hn_peak_at_end): a largest value,
     * not a peak (the curve may go on), or a contact still on at the end */
    int at_end;
    char why[400]; /* when not available, or how it was taken */
} hn_seat_value;

typedef struct hn_seat_criteria {
    hn_seat_value nic, nkm_protocol, nkm_model, fx_pos, fx_neg, fz, my_flex, my_ext, t1_ax, ext,
        seatback;
    hn_seat_value thrc_start, thrc_end, hr_force, rebound;
    char nkm_protocol_quadrant[8], nkm_model_quadrant[8];
    hn_nkm_intercepts protocol_ic, model_ic;
} hn_seat_criteria;

/* The footnote of a table whose cells mark at_end values with '*'. */
#define HN_SEAT_AT_END_NOTE                                                                        \
    "* at the record's end (or the 150 ms window's, or T1's fold, where the criteria stop): a "    \
    "largest value, not a peak (the curve may still be rising), or T-HRC(end) with the head "      \
    "still on the restraint; a longer --duration-ms shows more, but not past the fold"

/* The protocol's caps the seat test does not assess (criteria.json's
 * not_assessed, the table's and the report's notes). */
#define HN_SEAT_NOT_ASSESSED                                                                       \
    "the protocol's lower-neck caps (Fx 360 N, My 30 N·m at BioRID II's lower-neck load cell) "   \
    "are not assessed: the neck's load on T1 is not moved to that load cell"

/* Contact: force above this (N) (docs/model.md §18's threshold). */
#define HN_SEAT_CONTACT_N 1.0

/* The criteria of a record; model_ic: the neck model's own Nkm intercepts. */
hn_status hn_seat_criteria_compute(const hn_seat_record *r, const hn_nkm_intercepts *model_ic,
                                   hn_seat_criteria *out);

/* criteria.json: the values, their times and conventions, and beside each
 * the Euro NCAP higher and lower performance limits (and capping limit) of
 * the pulse named (medium, high: the 2026 protocol; low: the three-pulse
 * protocols, recalled values marked unverified; none for other pulses). */
void hn_seat_criteria_json(FILE *fp, const hn_seat_criteria *c, const char *pulse_name,
                           const char *run_text, const char *limits_note);

/* criteria.json's limits_note for a run of neck model m: the limits were set
 * for BioRID II, a 50th-percentile male dummy (175 cm, 78 kg), and whether
 * m is of that size (stature within 2.5 cm, body mass within 4 kg: the
 * limits are of its size) or another, whose tolerance is not known to be
 * the same; m named with its stature and body mass. */
void hn_seat_limits_note(const hn_model *m, char *buf, size_t len);

/* The Euro NCAP limits of criterion (criteria.json's key) for the pulse
 * named, as criteria.json gives them (NaN: none): 1 if the table has the
 * pair, else 0 (all NaN). Set for BioRID II. */
int hn_seat_criteria_limits(const char *pulse_name, const char *criterion, double *hpl, double *lpl,
                            double *cap);

/* The criteria in criteria.json's order: criterion i's key (NULL past
 * the last) and its value in c (NULL past the last). */
#define HN_SEAT_NCRITERIA 15
const char *hn_seat_criterion_key(int i);
const hn_seat_value *hn_seat_criterion(const hn_seat_criteria *c, int i);

/* Where value v of criterion key lies against the pulse's Euro NCAP limits:
 * green within the higher performance limit, amber up to the lower, red
 * beyond it or at the capping limit (a negative limit: below it); none
 * where the pulse has no limit for it or its cap is conditional (T1's
 * acceleration and T-HRC(start) cap only together). */
typedef enum hn_seat_band {
    HN_SEAT_BAND_NONE,
    HN_SEAT_BAND_GREEN,
    HN_SEAT_BAND_AMBER,
    HN_SEAT_BAND_RED
} hn_seat_band;
hn_seat_band hn_seat_criterion_band(const char *pulse_name, const char *key, double v);

/* The step check (docs/model.md §19.4): criterion i of a run at the
 * coupling step (a) against the same run at half of it (half, from the
 * same settled body). 1 (not converged at the step) when the two differ
 * by more than HN_SEAT_STEP_CHANGE of the larger magnitude (and by more
 * than the criterion's floor, which keeps a value near zero from being
 * named for a change of nothing: 0.1 m²/s² of NIC, 0.005 of Nkm, 1 N,
 * 0.1 N·m, 0.05 g, 0.1°, 0.5 ms, 0.02 m/s), when the half step's value or
 * the first-order estimate of the converged one (2 half - a) lies in
 * another Euro NCAP band than a's, or when one has a value and the other
 * none; *change: (half - a) / the larger magnitude, NaN without both
 * values. At first order the error at the step is about twice the change. */
#define HN_SEAT_STEP_CHANGE 0.05
int hn_seat_step_sensitive(const char *pulse_name, int i, const hn_seat_value *a,
                           const hn_seat_value *half, double *change);

#ifdef __cplusplus
}
#endif

#endif
