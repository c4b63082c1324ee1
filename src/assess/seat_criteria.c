/*
 * seat_criteria.c - the seat test's criteria and the Euro NCAP limits beside
 * them (seat_criteria.h, docs/model.md §19.5).
 */
#include "assess/seat_criteria.h"
#include "base/base.h"
#include "io/json.h"
#include "numerics/signal.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* The criteria in criteria.json's order, with the smallest change of each
 * that the step check counts (hn_seat_step_sensitive): below it a change
 * is the run's rounding, not the step's. */
static const struct {
    const char *key;
    size_t off;
    double floor;
    const char *unit; /* criteria.json's */
} CRITERIA[HN_SEAT_NCRITERIA] = {
    {"nic_max_m2ps2", offsetof(hn_seat_criteria, nic), 0.1, "m^2/s^2"},
    {"nkm_protocol", offsetof(hn_seat_criteria, nkm_protocol), 0.005, "1"},
    {"nkm_model", offsetof(hn_seat_criteria, nkm_model), 0.005, "1"},
    {"upper_neck_shear_fwd_peak_N", offsetof(hn_seat_criteria, fx_pos), 1.0, "N"},
    {"upper_neck_shear_rwd_peak_N", offsetof(hn_seat_criteria, fx_neg), 1.0, "N"},
    {"upper_neck_tension_peak_N", offsetof(hn_seat_criteria, fz), 1.0, "N"},
    {"upper_neck_flexion_moment_peak_Nm", offsetof(hn_seat_criteria, my_flex), 0.1, "N m"},
    {"upper_neck_extension_moment_peak_Nm", offsetof(hn_seat_criteria, my_ext), 0.1, "N m"},
    {"t1_ax_peak_g", offsetof(hn_seat_criteria, t1_ax), 0.05, "g"},
    {"head_extension_rel_t1_deg", offsetof(hn_seat_criteria, ext), 0.1, "deg"},
    {"seatback_deflection_deg", offsetof(hn_seat_criteria, seatback), 0.1, "deg"},
    {"t_hrc_start_ms", offsetof(hn_seat_criteria, thrc_start), 0.5, "ms"},
    {"t_hrc_end_ms", offsetof(hn_seat_criteria, thrc_end), 0.5, "ms"},
    {"head_restraint_force_peak_N", offsetof(hn_seat_criteria, hr_force), 1.0, "N"},
    {"rebound_velocity_mps", offsetof(hn_seat_criteria, rebound), 0.02, "m/s"},
};

/* Criterion i of c, to be set. */
static hn_seat_value *value_at(hn_seat_criteria *c, int i)
{
    return (hn_seat_value *)((char *)c + CRITERIA[i].off);
}

static void set(hn_seat_value *v, double value, double t_ms, const char *how)
{
    v->available = 1;
    v->value = value + 0.0; /* no -0 (a head that only flexes: extension 0 at t = 0) */
    v->t_ms = t_ms;
    v->at_end = 0;
    snprintf(v->why, sizeof v->why, "%s", how);
}

/* v's time at the record of n samples' end: marked, and said in its text. */
static void mark_end(hn_seat_value *v, size_t n, double dt, const char *what)
{
    if (!v->available || !hn_peak_at_end(v->t_ms, (double)(n - 1) * dt * 1e3))
        return;
    v->at_end = 1;
    size_t len = strlen(v->why);
    snprintf(v->why + len, sizeof v->why - len, "; AT THE RECORD'S END: %s", what);
}

static void none(hn_seat_value *v, const char *why)
{
    v->available = 0;
    v->value = v->t_ms = NAN;
    snprintf(v->why, sizeof v->why, "%s", why);
}

/* The largest (sign +1) or smallest (-1) of x[0 .. n). */
static void extreme(const double *x, size_t n, double dt, int sign, hn_seat_value *v,
                    const char *how)
{
    size_t k = 0;
    for (size_t i = 1; i < n; i++)
        if (sign * x[i] > sign * x[k])
            k = i;
    set(v, x[k], k * dt * 1e3, how);
    mark_end(v, n, dt, "not a peak, the curve may still be rising");
}

/* A one-sided peak: the largest value on sign's side of zero (+1: positive,
 * -1: negative), as Euro NCAP reads Fz+ or Fx-. A curve that never crosses to
 * that side peaks at 0 there; its closest approach is said, not passed off as
 * a peak of the wrong sign (a neck in compression throughout has no tension). */
static void one_sided(const double *x, size_t n, double dt, int sign, hn_seat_value *v,
                      const char *how, const char *never)
{
    extreme(x, n, dt, sign, v, how);
    if (sign * v->value > 0.0)
        return;
    char text[sizeof v->why];
    snprintf(text, sizeof text, "%s: never %s (closest %.4g at %.1f ms), so 0", how, never,
             v->value, v->t_ms);
    set(v, 0.0, v->t_ms, text);
    mark_end(v, n, dt, "the curve may still cross");
}

/* T-HRC, the restraint's force and the rebound, from the contact force. */
static void contact(const hn_seat_record *r, hn_seat_criteria *c, size_t *end)
{
    *end = r->n;
    const char *no = "no head-restraint contact in this run";
    if (!r->contact_N) {
        const char *nohr = "no head restraint in this run";
        none(&c->thrc_start, nohr), none(&c->thrc_end, nohr), none(&c->hr_force, nohr);
        none(&c->rebound, nohr);
        return;
    }
    size_t first = r->n, last = 0;
    double thr = r->contact_threshold_N > 0 ? r->contact_threshold_N : HN_SEAT_CONTACT_N;
    for (size_t i = 0; i < r->n; i++)
        if (r->contact_N[i] > thr) {
            first = first < r->n ? first : i;
            last = i;
        }
    if (first == r->n) {
        none(&c->thrc_start, no), none(&c->thrc_end, no), none(&c->hr_force, no);
        none(&c->rebound, no);
        return;
    }
    char how[2][120];
    for (int k = 0; k < 2; k++)
        snprintf(how[k], sizeof how[k], "%s instant of a restraint force above %g N%s",
                 k ? "last" : "first", thr,
                 r->contact_threshold_N > 0 ? " (the seat file's contact_threshold_N)" : "");
    set(&c->thrc_start, first * r->dt_s * 1e3, first * r->dt_s * 1e3, how[0]);
    set(&c->thrc_end, last * r->dt_s * 1e3, last * r->dt_s * 1e3, how[1]);
    mark_end(&c->thrc_end, r->n, r->dt_s, "the head is still on the restraint");
    extreme(r->contact_N, r->n, r->dt_s, 1, &c->hr_force, "the restraint's force on the head");
    *end = last + 1;
    if (r->head_vx_rel && last + 1 < r->n)
        extreme(r->head_vx_rel + last, r->n - last, r->dt_s, 1, &c->rebound,
                "the head CG's largest forward x velocity relative to the sled after T-HRC(end)");
    else
        none(&c->rebound, "the head is still on the restraint at the record's end");
    if (c->rebound.available)
        c->rebound.t_ms += last * r->dt_s * 1e3;
    /* extreme() saw the record from T-HRC(end) on: its end is the record's */
}

/* A window cut at 150 ms (no contact) whose largest value lies at its end
 * is no peak either: marked as the record's end is (it read as a peak at
 * 150.0 ms while Nkm was still rising). */
static void mark_window_end(hn_seat_value *v, const hn_seat_criteria *c, double last_ms)
{
    if (c->thrc_end.available || v->at_end || last_ms < HN_NIC_CAP_MS ||
        !hn_peak_at_end(v->t_ms, HN_NIC_CAP_MS))
        return;
    v->at_end = 1;
    size_t len = strlen(v->why);
    snprintf(v->why + len, sizeof v->why - len,
             "; AT THE WINDOW'S END (150 ms): not a peak, the curve may still be rising");
}

static hn_status nkm(const hn_seat_record *r, size_t end, const char *window,
                     const hn_nkm_intercepts *ic, hn_seat_value *v, char quadrant[8],
                     const char *whose)
{
    double max;
    int q;
    size_t i;
    HN_TRY(hn_nkm(r->fx, r->my, end, ic, NULL, &max, &q, &i));
    char how[sizeof v->why], ictext[96];
    hn_nkm_intercepts_text(ic, ictext, sizeof ictext);
    snprintf(how, sizeof how,
             "%s; %s intercepts %s; loads at the occipital condyles, not moved to a BioRID load "
             "cell",
             window, whose, ictext);
    set(v, max, i * r->dt_s * 1e3, how);
    mark_end(v, r->n, r->dt_s, "not a peak, the curve may still be rising");
    snprintf(quadrant, 8, "%s", hn_nkm_quadrant_name(q));
    return HN_OK;
}

/* The upper-neck loads as the criteria read them: Fx and Fz at CFC 1000, My
 * at CFC 600 (SAE J211-1's classes for a dummy's upper-neck load cell, as
 * simulate's do, docs/model.md §10.4), into buf (3 n); f gets them. A
 * record too coarse for the filters (a --dt-ms above 0.2 ms: CFC 1000 needs
 * 4617 Hz) keeps them as they are, and *how says so (every criterion was
 * lost to the filter's refusal). */
static hn_status filtered_loads(const hn_seat_record *r, double *buf, hn_seat_record *f, char *how,
                                size_t len, int *filtered)
{
    *f = *r;
    hn_cfc_coeffs k;
    *filtered = hn_cfc_design(HN_NKM_FORCE_CFC, r->dt_s, &k) == HN_OK;
    if (!*filtered) {
        snprintf(how, len, "unfiltered: the record's %.0f Hz is too coarse for CFC 1000 and 600",
                 1.0 / r->dt_s);
        hn_error_clear();
        return HN_OK;
    }
    snprintf(how, len, "Fx and Fz CFC 1000, My CFC 600");
    HN_TRY(hn_cfc_filter(HN_NKM_FORCE_CFC, r->dt_s, r->fx, buf, r->n));
    HN_TRY(hn_cfc_filter(HN_NKM_FORCE_CFC, r->dt_s, r->fz, buf + r->n, r->n));
    HN_TRY(hn_cfc_filter(HN_NKM_MOMENT_CFC, r->dt_s, r->my, buf + 2 * r->n, r->n));
    f->fx = buf, f->fz = buf + r->n, f->my = buf + 2 * r->n;
    return HN_OK;
}

/* NIC_max and, over the same window, Nkm_max (docs/model.md §19.5): [0,
 * T-HRC(end)], or without contact [0, 150 ms] (the record's end if
 * shorter). f holds the filtered loads. */
static hn_status nic_and_nkm(const hn_seat_record *r, const hn_seat_record *f, size_t end,
                             const char *filter, const hn_nkm_intercepts *model_ic,
                             hn_seat_criteria *c)
{
    double window = c->thrc_end.available ? c->thrc_end.value : HN_NIC_CAP_MS, nic, t;
    double last_ms = 1e3 * r->dt_s * (double)(r->n ? r->n - 1 : 0);
    const char *over = c->thrc_end.available ? "over [0, T-HRC(end)]"
                     : last_ms < HN_NIC_CAP_MS
                         ? "over [0, the record's end] (shorter than the 150 ms cap)"
                         : "over [0, 150 ms]";
    HN_TRY(hn_nic(r->t1_ax, r->head_ax, r->n, r->dt_s, HN_NIC_CFC, window, NULL, &nic, &t));
    char how[sizeof c->nic.why];
    snprintf(how, sizeof how, "%s, CFC 60%s", over,
             c->thrc_end.available
                 ? " (UNECE GTR 7, Euro NCAP CP 005)"
                 : ": no head-restraint contact, so the cap of docs/model.md §10.1's window (not "
                   "its end at peak retraction, which simulate uses)");
    set(&c->nic, nic, t, how);
    mark_end(&c->nic, r->n, r->dt_s, "not a peak, the curve may still be rising");
    mark_window_end(&c->nic, c, last_ms);
    if (!c->thrc_end.available) { /* the samples up to 150 ms, as NIC's window */
        size_t cap = (size_t)lround(HN_NIC_CAP_MS * 1e-3 / r->dt_s) + 1;
        end = cap < r->n ? cap : r->n;
    }
    char nkm_over[200];
    snprintf(nkm_over, sizeof nkm_over, "%s as NIC, %s", over, filter);
    hn_nkm_intercepts_male(&c->protocol_ic);
    c->model_ic = *model_ic;
    HN_TRY(nkm(f, end, nkm_over, &c->protocol_ic, &c->nkm_protocol, c->nkm_protocol_quadrant,
               "Euro NCAP's (Schmitt et al. 2002, BioRID II)"));
    HN_TRY(
        nkm(f, end, nkm_over, model_ic, &c->nkm_model, c->nkm_model_quadrant, "the neck model's"));
    mark_window_end(&c->nkm_protocol, c, last_ms);
    mark_window_end(&c->nkm_model, c, last_ms);
    return HN_OK;
}

/* A record cut at T1's fold says so where a value lies at its end (it said
 * the record's end, and "a longer --duration-ms shows more"). */
static void say_fold(const hn_seat_record *r, hn_seat_criteria *c)
{
    static const char at[] = "AT THE RECORD'S END";
    for (int k = 0; k < HN_SEAT_NCRITERIA && r->fold_cut_ms > 0; k++) {
        hn_seat_value *v = value_at(c, k);
        char *p = v->at_end ? strstr(v->why, at) : NULL;
        if (!p)
            continue;
        char rest[sizeof v->why];
        snprintf(rest, sizeof rest, "%s", p + strlen(at));
        snprintf(p, sizeof v->why - (size_t)(p - v->why),
                 "AT T1'S FOLD (%.1f ms), WHERE THE CRITERIA STOP%s", r->fold_cut_ms, rest);
    }
}

hn_status hn_seat_criteria_compute(const hn_seat_record *r, const hn_nkm_intercepts *model_ic,
                                   hn_seat_criteria *c)
{
    memset(c, 0, sizeof *c);
    size_t end;
    contact(r, c, &end);
    double *buf = malloc(4 * r->n * sizeof *buf), *a = buf + 3 * r->n;
    if (!buf)
        return hn_error(HN_ERR_NOMEM, "seat criteria: out of memory");
    hn_seat_record f;
    char filter[120], how[5][240];
    int filtered;
    hn_status st = filtered_loads(r, buf, &f, filter, sizeof filter, &filtered);
    if (st == HN_OK)
        st = nic_and_nkm(r, &f, end, filter, model_ic, c);
    if (st != HN_OK) {
        free(buf);
        return st;
    }
    /* over the whole record (up to T1's fold), not cut at T-HRC(end) as NIC
     * and Nkm are: a longer --duration-ms may find a later one (the
     * rebound's), and says so */
    const char *whole = r->fold_cut_ms > 0 ? "over the record up to T1's fold"
                                           : "over the whole "
                                             "record";
    const char *fxz = filtered ? "CFC 1000" : filter;
    snprintf(how[0], sizeof how[0], "upper neck shear, head forward on the neck, %s, %s", fxz,
             whole);
    snprintf(how[1], sizeof how[1], "upper neck shear, head rearward, %s, %s", fxz, whole);
    snprintf(how[2], sizeof how[2], "upper neck tension, %s, %s", fxz, whole);
    one_sided(f.fx, r->n, r->dt_s, 1, &c->fx_pos, how[0], "forward");
    one_sided(f.fx, r->n, r->dt_s, -1, &c->fx_neg, how[1], "rearward");
    one_sided(f.fz, r->n, r->dt_s, 1, &c->fz, how[2], "in tension");
    const char *my = filtered ? "CFC 600" : filter;
    snprintf(how[3], sizeof how[3], "upper neck moment, flexion (My > 0), %s, %s", my, whole);
    snprintf(how[4], sizeof how[4], "upper neck moment, extension (My < 0), %s, %s", my, whole);
    one_sided(f.my, r->n, r->dt_s, 1, &c->my_flex, how[3], "in flexion");
    one_sided(f.my, r->n, r->dt_s, -1, &c->my_ext, how[4], "in extension");
    st = hn_cfc_filter(HN_NIC_CFC, r->dt_s, r->t1_ax, a, r->n);
    if (st == HN_OK)
        extreme(
            a, r->n, r->dt_s, 1, &c->t1_ax,
            "the T1 accelerometer origin's acceleration along T1's own x axis, CFC 60, in g (9.80665 m/s²)");
    c->t1_ax.value /= 9.80665;
    free(buf);
    extreme(r->ext_deg, r->n, r->dt_s, 1, &c->ext, "head extension relative to T1 from t = 0");
    extreme(r->seatback_deg, r->n, r->dt_s, 1, &c->seatback, "seatback rotation, rearward");
    say_fold(r, c);
    return st;
}

/* ---- criteria.json ------------------------------------------------------- */

#define SRC26                                                                                      \
    "Euro NCAP / ANCAP Crash Protection Rear Impact Protocol v1.2 (2026) and CP 005 v1.4.1, as "   \
    "transcribed by the crashmetrics package (secondary source)"
#define SRCV3                                                                                      \
    "Euro NCAP whiplash assessment protocols v3.x (three pulses): recalled, UNVERIFIED (E)"

/* A limit: higher and lower performance limits (sliding scale) and capping. */
typedef struct seat_limit {
    const char *pulse, *criterion;
    double hpl, lpl, cap;
    char tag;
    const char *source;
} seat_limit;

/* A cap that applies only with another criterion's (T1's acceleration and
 * T-HRC(start) together): its source says so, and it has no band. */
#define CAPS_ONLY "; caps only with "
#define IF_THRC CAPS_ONLY "T-HRC(start) >= 92 ms"

static const seat_limit limits[] = {
    {"medium", "nic_max_m2ps2", 11, 24, 27, 'P', SRC26},
    {"medium", "upper_neck_shear_fwd_peak_N", 30, 190, 290, 'P', SRC26},
    {"medium", "upper_neck_shear_rwd_peak_N", NAN, NAN, -360, 'P', SRC26},
    {"medium", "upper_neck_tension_peak_N", 360, 750, 900, 'P', SRC26},
    {"medium", "upper_neck_flexion_moment_peak_Nm", NAN, NAN, 30, 'P', SRC26},
    {"medium", "upper_neck_extension_moment_peak_Nm", NAN, NAN, -30, 'P', SRC26},
    {"medium", "rebound_velocity_mps", NAN, NAN, 5.2, 'P', SRC26},
    {"medium", "t1_ax_peak_g", NAN, NAN, 15.55, 'P', SRC26 IF_THRC},
    {"medium", "t_hrc_start_ms", NAN, NAN, 92, 'P', SRC26 CAPS_ONLY "T1 >= 15.55 g"},
    {"high", "nic_max_m2ps2", 13, 23, 25.5, 'P', SRC26},
    {"high", "nkm_protocol", NAN, NAN, 0.78, 'P', SRC26},
    {"high", "upper_neck_shear_fwd_peak_N", 30, 210, 364, 'P', SRC26},
    {"high", "upper_neck_shear_rwd_peak_N", NAN, NAN, -360, 'P', SRC26},
    {"high", "upper_neck_tension_peak_N", 470, 770, 1024, 'P', SRC26},
    {"high", "upper_neck_flexion_moment_peak_Nm", NAN, NAN, 30, 'P', SRC26},
    {"high", "upper_neck_extension_moment_peak_Nm", NAN, NAN, -30, 'P', SRC26},
    {"high", "rebound_velocity_mps", NAN, NAN, 6.0, 'P', SRC26},
    {"high", "t1_ax_peak_g", NAN, NAN, 17.80, 'P', SRC26 IF_THRC},
    {"high", "t_hrc_start_ms", NAN, NAN, 92, 'P', SRC26 CAPS_ONLY "T1 >= 17.80 g"},
    {"high", "seatback_deflection_deg", NAN, NAN, 32, 'P', SRC26},
    {"low", "nic_max_m2ps2", 9, 15, NAN, 'E', SRCV3},
    {"low", "nkm_protocol", 0.12, 0.35, NAN, 'E', SRCV3},
    {"low", "rebound_velocity_mps", 3.0, 4.4, NAN, 'E', SRCV3},
    {"low", "upper_neck_shear_fwd_peak_N", 30, 190, NAN, 'E', SRCV3},
    {"low", "upper_neck_tension_peak_N", 360, 750, NAN, 'E', SRCV3},
    {"low", "t1_ax_peak_g", 9.3, 13.1, NAN, 'E', SRCV3},
    {"low", "t_hrc_start_ms", 61, 83, NAN, 'E', SRCV3},
};

/* The limits of criterion name for the pulse named, or NULL. */
static const seat_limit *find_limit(const char *pulse, const char *name)
{
    for (size_t i = 0; pulse && name && i < sizeof limits / sizeof limits[0]; i++)
        if (!strcmp(limits[i].pulse, pulse) && !strcmp(limits[i].criterion, name))
            return &limits[i];
    return NULL;
}

int hn_seat_criteria_limits(const char *pulse, const char *name, double *hpl, double *lpl,
                            double *cap)
{
    const seat_limit *l = find_limit(pulse, name);
    *hpl = l ? l->hpl : NAN;
    *lpl = l ? l->lpl : NAN;
    *cap = l ? l->cap : NAN;
    return l != NULL;
}

const char *hn_seat_criterion_key(int i)
{
    return i >= 0 && i < HN_SEAT_NCRITERIA ? CRITERIA[i].key : NULL;
}

const hn_seat_value *hn_seat_criterion(const hn_seat_criteria *c, int i)
{
    if (!c || i < 0 || i >= HN_SEAT_NCRITERIA)
        return NULL;
    return value_at((hn_seat_criteria *)c, i);
}

hn_seat_band hn_seat_criterion_band(const char *pulse, const char *key, double v)
{
    const seat_limit *l = find_limit(pulse, key);
    if (!isfinite(v) || !l || strstr(l->source, CAPS_ONLY))
        return HN_SEAT_BAND_NONE;
    double hpl = l->hpl, lpl = l->lpl, cap = l->cap;
    int neg = (isfinite(cap) && cap < 0) || (isfinite(lpl) && lpl < 0);
    double s = neg ? -1.0 : 1.0;
    if ((isfinite(cap) && s * v >= s * cap) || (isfinite(lpl) && s * v > s * lpl))
        return HN_SEAT_BAND_RED;
    if (isfinite(hpl) && isfinite(lpl))
        return s * v <= s * hpl ? HN_SEAT_BAND_GREEN : HN_SEAT_BAND_AMBER;
    return isfinite(cap) ? HN_SEAT_BAND_GREEN : HN_SEAT_BAND_NONE;
}

int hn_seat_step_sensitive(const char *pulse, int i, const hn_seat_value *a,
                           const hn_seat_value *half, double *change)
{
    *change = NAN;
    if (i < 0 || i >= HN_SEAT_NCRITERIA || !a || !half)
        return 0;
    if (a->available != half->available)
        return 1; /* a value at one step, none at the other */
    if (!a->available)
        return 0;
    double d = half->value - a->value, big = fmax(fabs(a->value), fabs(half->value));
    *change = big > 0 ? d / big : 0.0;
    const char *key = CRITERIA[i].key;
    hn_seat_band band = hn_seat_criterion_band(pulse, key, a->value);
    /* the band of the first-order estimate of the converged value too:
     * -380.6 N at 0.1 ms and -362.2 at 0.05 are both past the -360 N cap,
     * the converged -346 is not */
    return (fabs(d) > CRITERIA[i].floor && fabs(*change) > HN_SEAT_STEP_CHANGE) ||
           band != hn_seat_criterion_band(pulse, key, half->value) ||
           band != hn_seat_criterion_band(pulse, key, 2.0 * half->value - a->value);
}

static void num_or_null(FILE *fp, const char *key, double v)
{
    fprintf(fp, "\"%s\": ", key);
    if (isfinite(v))
        hn_json_num(fp, v);
    else
        fputs("null", fp);
}

static void limits_json(FILE *fp, const char *pulse, const char *name)
{
    const seat_limit *l = find_limit(pulse, name);
    if (l) {
        fputs(", \"euro_ncap\": {", fp);
        num_or_null(fp, "higher_performance_limit", l->hpl);
        fputs(", ", fp);
        num_or_null(fp, "lower_performance_limit", l->lpl);
        fputs(", ", fp);
        num_or_null(fp, "capping_limit", l->cap);
        fprintf(fp, ", \"tag\": \"%c\", \"tag_means\": \"%s\", \"source\": ", l->tag,
                l->tag == 'P' ? "stated in the source named (the protocol, through a secondary "
                                "source), not in the neck model's paper"
                              : "an estimate: recalled, not verified against the protocol");
        hn_json_str(fp, l->source);
        fputs(", \"set_for\": \"BioRID II, a 50th-percentile male dummy\"}", fp);
    }
}

static void value_json(FILE *fp, const char *name, const hn_seat_value *v, const char *unit,
                       const char *pulse, int last)
{
    fprintf(fp, "    \"%s\": {", name);
    num_or_null(fp, "value", v->available ? v->value : NAN);
    fputs(", ", fp);
    num_or_null(fp, "t_ms", v->available ? v->t_ms : NAN);
    fprintf(fp, ", \"unit\": \"%s\", \"%s\": ", unit, v->available ? "how" : "why_none");
    hn_json_str(fp, v->why);
    limits_json(fp, pulse, name);
    fprintf(fp, "}%s\n", last ? "" : ",");
}

#define BIORID_STATURE_CM 175.0 /* BioRID II: a 50th-percentile male, as Hybrid III 50th */
#define BIORID_MASS_KG 78.0

void hn_seat_limits_note(const hn_model *m, char *buf, size_t len)
{
    double cm = hn_model_param_number(m, "anthropometry.stature_cm");
    double kg = hn_model_param_number(m, "anthropometry.body_mass_kg");
    int same = fabs(cm - BIORID_STATURE_CM) <= 2.5 && fabs(kg - BIORID_MASS_KG) <= 4.0;
    hn_injury_config ic;
    hn_model_injury_config(m, &ic);
    snprintf(buf, len,
             "The Euro NCAP limits were set for BioRID II, a 50th-percentile male dummy (%.0f "
             "cm, %.0f kg); the neck tested here, %s (%.4g cm, %.4g kg), is %s. Times in ms from "
             "the pulse's onset; loads SAE J211-1 upper neck at the occipital condyles%s.",
             BIORID_STATURE_CM, BIORID_MASS_KG, hn_model_name(m), cm, kg,
             same ? "of that size"
                  : "of another size, and its tolerance is not known to be the same",
             ic.load_cell ? " (the model file's load cell is not used here)" : "");
}

void hn_seat_criteria_json(FILE *fp, const hn_seat_criteria *c, const char *pulse, const char *run,
                           const char *limits_note)
{
    fputs("{\n  \"run\": ", fp);
    hn_json_str(fp, run);
    fputs(",\n  \"limits_note\": ", fp);
    hn_json_str(fp, limits_note);
    fputs(",\n  \"not_assessed\": \"" HN_SEAT_NOT_ASSESSED "\"", fp);
    fputs(",\n  \"criteria\": {\n", fp);
    for (int i = 0; i < HN_SEAT_NCRITERIA; i++)
        value_json(fp, CRITERIA[i].key, hn_seat_criterion(c, i), CRITERIA[i].unit, pulse,
                   i + 1 == HN_SEAT_NCRITERIA);
    fprintf(fp, "  },\n  \"nkm_quadrants\": {\"protocol\": \"%s\", \"model\": \"%s\"}\n}\n",
            c->nkm_protocol_quadrant, c->nkm_model_quadrant);
}
