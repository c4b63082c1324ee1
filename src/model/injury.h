/*
 * injury.h - the neck injury criteria (docs/model.md §10): NIC as UNECE GTR 7
 * and Euro NCAP define it, Boström's original NIC at the occipital
 * condyles, Nkm with a model's own intercepts, the upper-neck load moved to
 * a dummy's load cell, and the peak flags the scores print. Plain functions
 * on sampled signals; the simulator (sim.c) and the co-simulation record the
 * channels with hn_injury_channels, scoring reads them back.
 */
#ifndef HN_INJURY_H
#define HN_INJURY_H

#include "headneck.h"

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* NIC thresholds, m²/s²: 15 (Boström et al. 1996, IRCOBI; AIS 1 neck
 * injury) and 12 for a female neck (the ADSEAT project's proposed 20 %
 * reduction for female occupants, adseat.eu "Thresholds"). */
#define HN_NIC_THRESHOLD 15.0
#define HN_NIC_THRESHOLD_FEMALE 12.0
/* The NIC window's cap without head-restraint contact, ms from T0 (docs/model.md §10.1). */
#define HN_NIC_CAP_MS 150.0
/* Boström's form (docs/model.md §10.2) keeps its window 0 .. 150 ms. */
#define HN_NIC_BOSTROM_WINDOW_MS 150.0

/* NIC's accelerations are filtered at CFC 60 (UNECE GTR 7; Euro NCAP). */
#define HN_NIC_CFC 60
/* Nkm's shear force and moment: the SAE J211-1 classes of neck forces and
 * neck moments (docs/model.md §10.4). */
#define HN_NKM_FORCE_CFC 1000
#define HN_NKM_MOMENT_CFC 600
/* A peak within this many ms of a record's last sample is not a peak but
 * the record's end (the curve may still be rising). */
#define HN_PEAK_AT_END_MS 2.0
/* Whether a value at t_ms of a record whose last sample is at end_ms lies
 * at its end (within HN_PEAK_AT_END_MS): no peak. */
static inline int hn_peak_at_end(double t_ms, double end_ms)
{
    return t_ms >= end_ms - HN_PEAK_AT_END_MS - 1e-9;
}

/* ---- Nkm ------------------------------------------------------------------ */

/* Nkm intercepts (Schmitt, Muser, Walz, Niederer 2002, "Nkm - a proposal
 * for a neck protection criterion for low-speed rear-end impacts", Traffic
 * Injury Prevention 3:117-126; as Euro NCAP CP 005 applies them to BioRID
 * II): shear 845 N (anterior and posterior), flexion 88.1 N·m, extension
 * 47.5 N·m. They are the 50th-percentile male's; a model file names its own
 * (docs/model.md §10.3). */
#define HN_NKM_FINT_N 845.0
#define HN_NKM_MINT_FLEXION_NM 88.1
#define HN_NKM_MINT_EXTENSION_NM 47.5

/* The intercepts a criterion uses, with where they come from. */
typedef struct hn_nkm_intercepts {
    double shear_N;      /* F_int, anterior and posterior shear (> 0) */
    double flexion_Nm;   /* M_int in flexion (> 0) */
    double extension_Nm; /* M_int in extension (> 0, a magnitude) */
    char tag;            /* their provenance tag ('P', 'D', 'E', 'C'), or 0 if none */
    char source[512];    /* one line: who derived them and how */
} hn_nkm_intercepts;

/* Schmitt et al.'s 50th-percentile male intercepts, tagged P of that paper. */
void hn_nkm_intercepts_male(hn_nkm_intercepts *out);
/* "845 N, 88.1 N·m flexion, 47.5 N·m extension": the values as pages and
 * headers print them. Returns out. */
const char *hn_nkm_intercepts_text(const hn_nkm_intercepts *ic, char *out, size_t len);
/* The intercepts an option names: "male" (Schmitt's), "model" (model_ic,
 * the model file's) or "F,Mflex,Mext" (N, N·m, N·m, each > 0 and finite;
 * tag 0, source "given on the command line"). HN_ERR_ARG names what was
 * expected. */
hn_status hn_nkm_intercepts_parse(const char *text, const hn_nkm_intercepts *model_ic,
                                  hn_nkm_intercepts *out);

/* Nkm quadrants: flexion/extension moment × anterior/posterior shear. */
typedef enum hn_nkm_quadrant {
    HN_NKM_NFA = 0, /* flexion, anterior shear */
    HN_NKM_NFP = 1, /* flexion, posterior shear */
    HN_NKM_NEA = 2, /* extension, anterior shear */
    HN_NKM_NEP = 3  /* extension, posterior shear */
} hn_nkm_quadrant;
const char *hn_nkm_quadrant_name(int q); /* "NFA", "NFP", "NEA", "NEP" */

/*
 * Nkm(t) = |Fx|/F_int + |My|/M_int in the quadrant the load lies in (the
 * other quadrants' terms are zero at that instant: each combination counts
 * only where both terms have its signs). Inputs: upper-neck shear force on
 * the head at OC, head frame (fx_N > 0 anterior, i.e. forward), and moment
 * (my_Nm > 0 flexion), as the simulator writes them (SAE J211-1 upper-neck
 * polarity, model/channels.h). ic NULL: Schmitt's male intercepts. nkm (n
 * values) may be NULL; returns the maximum, its quadrant and index.
 */
hn_status hn_nkm(const double *fx_N, const double *my_Nm, size_t n, const hn_nkm_intercepts *ic,
                 double *nkm, double *nkm_max, int *quadrant, size_t *imax);

/* ---- the load cell ----------------------------------------------------------- */

/*
 * The upper-neck moment at a load cell instead of OC: the same load (the
 * neck's force and moment on the head, SAE J211-1 head axes) as a force and
 * a couple about the load cell, whose centre lies offset_m = (dx forward,
 * dz up) from OC in the head's frame: My_lc = My + dz·Fx + dx·Fz. Forces do
 * not change. Euro NCAP's transfer from a BioRID or Hybrid III load cell
 * 17.78 mm above OC to OC, M_OC = My − 0.01778·Fx (CP 005 §3.2.7), is this
 * with offset (0, 0.01778 m) run backwards. my_lc may be my_Nm.
 */
void hn_load_cell_moment(const double *fx_N, const double *fz_N, const double *my_Nm, size_t n,
                         const double offset_m[2], double *my_lc_Nm);

/* ---- NIC ------------------------------------------------------------------------ */

/*
 * NIC(t) = 0.2 m · a_rel(t) + v_rel(t)², a_rel = a_T1x − a_head_x (both
 * filtered with CFC cfc first; 0 = no filter), v_rel = ∫_0^t a_rel dt by the
 * trapezoid rule from the record's start (Boström et al. 1996). Samples
 * every dt_s from t = 0; a in m/s². nic holds n values.
 */
hn_status hn_nic_curve(const double *a_t1_mps2, const double *a_head_mps2, size_t n, double dt_s,
                       int cfc, double *nic);

/* The largest of x[i] over the samples with from_ms <= t_i <= to_ms (t_i =
 * i·dt_s), its time and index; HN_ERR_ARG if the window holds no sample. */
hn_status hn_window_max(const double *x, size_t n, double dt_s, double from_ms, double to_ms,
                        double *max, double *t_ms, size_t *index);

/* NIC_max over [0, window_ms] from the accelerations as hn_nic_curve takes
 * them (Boström's form: window_ms = HN_NIC_BOSTROM_WINDOW_MS). nic (n
 * values) may be NULL. */
hn_status hn_nic(const double *a_t1_mps2, const double *a_head_mps2, size_t n, double dt_s, int cfc,
                 double window_ms, double *nic, double *nic_max, double *t_max_ms);

/* T0, the start of NIC's window, from the sled's acceleration. */
typedef enum hn_nic_t0_rule {
    /* the onset of the sled acceleration: t = 0 of the run (docs/model.md §1.3),
     * the UNECE text's "T = 0 (start of test)" */
    HN_NIC_T0_ONSET = 0,
    /* the first 1 g crossing of the CFC 60 sled acceleration, linearly
     * interpolated: recalled Euro NCAP practice, unverified (E) */
    HN_NIC_T0_SLED_1G = 1
} hn_nic_t0_rule;
const char *hn_nic_t0_rule_text(hn_nic_t0_rule rule);
/* T0 by rule from n samples of the sled acceleration (m/s², every dt_s);
 * sled_mps2 may be NULL for HN_NIC_T0_ONSET. A sled that never reaches
 * 1 g gives HN_ERR_INVALID. */
hn_status hn_nic_t0(const double *sled_mps2, size_t n, double dt_s, hn_nic_t0_rule rule,
                    double *t0_ms);

/* How NIC's window ends. */
typedef enum hn_nic_end_rule {
    HN_NIC_END_CONTACT = 0,    /* the end of head-restraint contact, T-HRC(end) */
    HN_NIC_END_RETRACTION = 1, /* the most rearward head x relative to T1 */
    HN_NIC_END_CAP = 2         /* HN_NIC_CAP_MS after T0, or the record's end: no end of
                                  retraction seen */
} hn_nic_end_rule;

/* What a window end rule is, for files and pages (with its source or tag). */
const char *hn_nic_end_rule_text(hn_nic_end_rule rule);

/*
 * The end of NIC's window, given T0 (docs/model.md §10.1): with head-restraint
 * contact (contact_end_ms finite, the end of contact T-HRC(end)), that
 * instant; otherwise the instant of peak head retraction, the most rearward
 * (least) head x relative to T1 (x_rel_mm, sled frame, every dt_s) over [T0,
 * T0 + HN_NIC_CAP_MS], unless that is the cap itself or the record's end
 * (the head still moving rearward) or T0 itself (the head not yet behind
 * where it started: a record shorter than the retraction), and then the
 * cap or the record's end ends the window. x_rel_mm
 * may be NULL with contact. *rule says which.
 */
hn_status hn_nic_window_end(const double *x_rel_mm, size_t n, double dt_s, double t0_ms,
                            double contact_end_ms, double *end_ms, hn_nic_end_rule *rule);

/* ---- peaks --------------------------------------------------------------------- */

/* What a record's peak is (the sample of largest |value|). */
typedef struct hn_peak {
    double value, t_ms; /* signed value and time of the largest |value| */
    size_t index;
    int at_end;            /* within HN_PEAK_AT_END_MS of the last sample: not a peak */
    int has_first_max;     /* a first local maximum in the peak's sense exists */
    double first_max;      /* its signed value */
    double first_max_t_ms; /* and time */
} hn_peak;

/* The peak of x (n samples every dt_s from t = 0) and its flags: at_end,
 * and the first local maximum in the peak's sense (of s·x, s the peak's
 * sign: an extension peak's first maximum in extension, not a flexion dip
 * before it) — the first interior sample above both neighbours (a plateau
 * counts at its first sample) that is not within HN_PEAK_AT_END_MS of the
 * end and exceeds 10 % of the peak's magnitude (so that the small wiggles of
 * a run's first milliseconds are no maximum). A plateau at the largest
 * |value| (to 1e-6 relative) peaks where it begins. */
void hn_peak_find(const double *x, size_t n, double dt_s, hn_peak *out);
/* The index of that peak (the plateau rule), 0 for n = 0: every command's
 * peak (simulate's summary, sweep's rows, cosim's) is this one. */
size_t hn_peak_index(const double *x, size_t n);

/* ---- the recorded channels --------------------------------------------------------- */

/* What the recorded criteria depend on besides the signals. */
typedef struct hn_injury_config {
    hn_nkm_intercepts nkm; /* Nkm's intercepts */
    int load_cell;         /* 1: the load-cell channels are recorded */
    double load_cell_m[2]; /* their offset from OC, head frame (x forward, z up), m */
    hn_nic_t0_rule t0_rule;
    double contact_end_ms; /* NIC's window end by contact: T-HRC(end), or the record's end
                              while the head is still in contact; NaN: no contact */
    /* the head restraint (docs/model.md §18.5): 1 if the run had one; its
     * T-HRC(start) and T-HRC(end), ms, NaN when they did not happen */
    int restraint;
    double t_hrc_start_ms, t_hrc_end_ms;
} hn_injury_config;

/* The defaults: Schmitt's male intercepts, no load cell, T0 at the onset,
 * no contact. */
void hn_injury_config_default(hn_injury_config *cfg);

/*
 * The signals a run records and the injury channels made from them once
 * it is complete. The loads are sampled on a fine grid of per_row samples
 * per output interval ((nrow − 1)·per_row + 1 samples every dt_s/per_row)
 * so that CFC 1000 and 600 can be applied (docs/model.md §10.4); the rest on
 * the output grid (nrow samples every dt_s). Outputs hold nrow values.
 */
typedef struct hn_injury_record {
    size_t nrow, per_row;
    double dt_s;
    const double *fx_fine, *fz_fine, *my_fine; /* upper-neck load at OC, fine grid */
    const double *head_ax_head, *t1_ax_t1;     /* body-fixed x accelerations, raw */
    const double *t1_ax, *oc_ax;               /* along x of S, raw (Boström's form) */
    double *head_ax_head_cfc60, *t1_ax_t1_cfc60;
    double *fx_cfc1000, *fz_cfc1000, *my_cfc600;
    double *lc_fx_cfc1000, *lc_fz_cfc1000, *lc_my_cfc600;
    double *nic, *nic_bostrom_oc, *nkm;
} hn_injury_record;

/* Fill the record's outputs (every one required but the load cell's, which
 * are filled only when cfg->load_cell); a channel that cannot be computed
 * (a record too short or too coarse for its filter) is filled with NaN and
 * why says so ("" when all are computed). */
void hn_injury_channels(const hn_injury_record *r, const hn_injury_config *cfg, char *why,
                        size_t why_len);

/* The comment lines a simulation CSV carries about its injury channels
 * (docs/formats.md): the filter classes and the fine grid of the loads
 * (fine_dt_s), Nkm's intercepts in a form scoring reads back
 * ("# nkm_intercepts_N_Nm: 562,47.8,25.8", "# nkm_intercepts_tag: D",
 * "# nkm_intercepts_source: ..."), the load cell and NIC's T0 rule. */
void hn_injury_write_header(FILE *fp, const hn_injury_config *cfg, double fine_dt_s);

/* The model file's criteria numbers (its injury section) with the
 * defaults for the rest: Nkm's intercepts (Schmitt's male ones if the file
 * names none), its load cell if it names one. */
void hn_model_injury_config(const hn_model *m, hn_injury_config *cfg);
/* A run's configuration, and setting all of it at once (sim.c). */
hn_status hn_sim_injury_config(const hn_sim *sim, hn_injury_config *out);
hn_status hn_sim_set_injury_config(hn_sim *sim, const hn_injury_config *cfg);
/* Nkm's intercepts with their tag and source (hn_sim_set_nkm_intercepts keeps no tag). */
hn_status hn_sim_set_nkm(hn_sim *sim, const hn_nkm_intercepts *ic);

#ifdef __cplusplus
}
#endif

#endif /* HN_INJURY_H */
