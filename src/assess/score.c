/* score.c - scoring a case against corridors; validation JSON (see score.h). */
#include "assess/score.h"
#include "io/csv.h"
#include "io/json.h"
#include "assess/corridor_label.h"
#include "model/channels.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

const double *hn_channel_of_sim(void *sim, const char *name) { return hn_sim_channel(sim, name); }

const double *hn_channel_of_table(void *table, const char *name)
{
    const hn_table *t = table;
    int j = hn_table_find(t, name);
    return j < 0 ? NULL : t->col[j];
}

static void note(hn_case_result *c, const char *what)
{
    size_t len = strlen(c->note);
    snprintf(c->note + len, sizeof c->note - len, "%s%s", len ? "; " : "", what);
}

hn_status hn_score_window_fits(const char *what, const hn_corridor_set *cs, double T_ms,
                               double duration_ms, int t_option)
{
    double T = T_ms > 0 ? T_ms : floor(hn_corridor_set_common_end_ms(cs) + 1e-9);
    if (T <= duration_ms + 1e-9)
        return HN_OK;
    char alt[64] = "";
    if (t_option)
        snprintf(alt, sizeof alt, ", or --T-ms %g or less", duration_ms);
    return hn_error(HN_ERR_ARG,
                    "%s: its scores' window is 0-%g ms (%s), longer than the %g ms simulated: "
                    "give --duration-ms %g or more%s",
                    what, T, T_ms > 0 ? "--T-ms" : "what its corridors cover", duration_ms, T, alt);
}

/* The scores' window [0, T] in whole ms (T_ms 0: what the corridors cover). */
static hn_status score_window(size_t nrow, const hn_corridor_set *cs, double *T_ms)
{
    if (nrow < 2)
        return hn_error(HN_ERR_INVALID, "score: the simulation has %zu rows, need at least 2",
                        nrow);
    double Tsim = (double)(nrow - 1); /* 1 ms rows */
    if (*T_ms <= 0) {
        *T_ms = fmin(Tsim, floor(hn_corridor_set_common_end_ms(cs) + 1e-9));
        if (*T_ms < 1)
            return hn_error(HN_ERR_INVALID, "%s: the corridors cover less than 1 ms", cs->path);
    } else if (*T_ms > Tsim + 1e-9) {
        return hn_error(HN_ERR_INVALID, "score: T = %g ms exceeds the simulation's %g ms", *T_ms,
                        Tsim);
    }
    *T_ms = floor(*T_ms + 1e-9);
    return HN_OK;
}

/* Each corridor channel the model has over the window's n samples: the
 * corridor (lo, hi: HN_CORRIDOR_MAX * n each), the error, the peak, ISO/TS
 * 18571 against the reference (mu, e: n each, scratch); the paper's Eqs.
 * 1-6 from the four channels they use. */
static hn_status score_channels(hn_channel_fn get, void *ud, size_t nrow, const hn_corridor_set *cs,
                                size_t n, hn_case_result *out, double *lo, double *hi, double *mu,
                                double *e)
{
    const double *sm[HN_SCORE_N] = {0}, *slo[HN_SCORE_N] = {0}, *shi[HN_SCORE_N] = {0};
    for (int k = 0; k < cs->n; k++) {
        const hn_corridor *c = &cs->c[k];
        const double *m = get(ud, c->channel);
        if (!m) {
            char w[128];
            snprintf(w, sizeof w, "model has no channel %s", c->channel);
            note(out, w);
            continue;
        }
        int j = out->nchan;
        double *l = lo + (size_t)j * n, *h = hi + (size_t)j * n;
        HN_TRY(hn_corridor_resample(cs, c, 1.0, n, l, h));
        snprintf(out->channel[j], HN_NAME_LEN, "%s", c->channel);
        hn_corridor_error(m, l, h, n, e);
        out->max_abs_error[j] = hn_max_abs(e, n);
        hn_peak pk;
        hn_peak_find(m, nrow, 1e-3, &pk); /* 1 ms rows */
        out->peak[j] = pk.value;
        out->peak_t_ms[j] = pk.t_ms;
        out->peak_outside_window[j] = out->peak_t_ms[j] > out->T_ms + 1e-9;
        out->peak_at_end[j] = pk.at_end;
        out->has_first_max[j] = pk.has_first_max;
        out->first_max[j] = pk.has_first_max ? pk.first_max : NAN;
        out->first_max_t_ms[j] = pk.has_first_max ? pk.first_max_t_ms : NAN;
        int ref = hn_corridor_reference(cs, c, 1.0, n, mu);
        if (ref < 0)
            return (hn_status)ref;
        out->iso_ref[j] = ref;
        for (size_t i = 0; !ref && i < n; i++)
            mu[i] = 0.5 * (l[i] + h[i]);
        HN_TRY(hn_iso18571_rate(m, mu, n, 1.0, &out->iso[j]));
        for (int q = 0; q < HN_SCORE_N; q++)
            if (!strcmp(c->channel, hn_score_channel(q)))
                sm[q] = m, slo[q] = l, shi[q] = h;
        out->nchan++;
    }
    return hn_validation_scores(sm, slo, shi, n, 1.0, &out->scores);
}

/* ---- the injury criteria (docs/model.md §10) ------------------------------- */

/* The configuration a table's comment lines name (hn_injury_config_of_channels). */
static hn_status config_of_table(const hn_table *t, hn_injury_config *cfg)
{
    char v[400];
    double a[3];
    int got = hn_table_comment_value(t, "nkm_intercepts_N_Nm", v, sizeof v);
    if (got > 0 && sscanf(v, "%lf,%lf,%lf", &a[0], &a[1], &a[2]) == 3 && a[0] > 0 && a[1] > 0 &&
        a[2] > 0) {
        cfg->nkm = (hn_nkm_intercepts){.shear_N = a[0], .flexion_Nm = a[1], .extension_Nm = a[2]};
        if (hn_table_comment_value(t, "nkm_intercepts_tag", v, sizeof v) < 0 ||
            hn_table_comment_value(t, "nkm_intercepts_source", cfg->nkm.source,
                                   sizeof cfg->nkm.source) < 0)
            return HN_ERR_INVALID; /* the message names the line and the limit */
        cfg->nkm.tag = strchr("PDEC", v[0]) && v[0] ? v[0] : 0;
    } else {
        snprintf(cfg->nkm.source, sizeof cfg->nkm.source,
                 "Schmitt et al. 2002, 50th-percentile male: the CSV names no intercepts");
    }
    if (got < 0 || (got = hn_table_comment_value(t, "load_cell_offset_mm", v, sizeof v)) < 0)
        return HN_ERR_INVALID;
    if (got > 0 && sscanf(v, "%lf,%lf", &a[0], &a[1]) == 2) {
        cfg->load_cell = 1;
        cfg->load_cell_m[0] = a[0] * 1e-3;
        cfg->load_cell_m[1] = a[1] * 1e-3;
    }
    if ((got = hn_table_comment_value(t, "nic_t0", v, sizeof v)) < 0)
        return HN_ERR_INVALID;
    if (got > 0 && !strncmp(v, "1g", 2))
        cfg->t0_rule = HN_NIC_T0_SLED_1G;
    if ((got = hn_table_comment_value(t, "t_hrc_ms", v, sizeof v)) < 0)
        return HN_ERR_INVALID;
    if (got > 0 && sscanf(v, "%lf,%lf,%lf", &a[0], &a[1], &a[2]) == 3) {
        cfg->restraint = 1;
        cfg->t_hrc_start_ms = a[0];
        cfg->t_hrc_end_ms = a[1];
        cfg->contact_end_ms = a[2];
    }
    return HN_OK;
}

hn_status hn_injury_config_of_channels(hn_channel_fn get, void *ud, hn_injury_config *cfg)
{
    hn_injury_config_default(cfg);
    if (get == hn_channel_of_sim && ud)
        hn_sim_injury_config(ud, cfg);
    else if (get == hn_channel_of_table && ud)
        return config_of_table(ud, cfg);
    return HN_OK;
}

static void note_to(char *note, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void note_to(char *note, size_t len, const char *fmt, ...)
{
    size_t o = strlen(note);
    if (o)
        snprintf(note + o, len - o, "; "), o = strlen(note);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(note + o, len - o, fmt, ap);
    va_end(ap);
}

/* The channels a criterion needs, or a note naming the first one missing
 * or with no finite sample in its nrow (a channel the run could not
 * compute, e.g. a filter on too short a run: its own reason is the run's). */
static int need(hn_channel_fn get, void *ud, size_t nrow, const char *what,
                const hn_channel_id *ids, const double **v, int n, char *note, size_t len)
{
    for (int k = 0; k < n; k++) {
        if (!(v[k] = get(ud, hn_channel_name(ids[k])))) {
            note_to(note, len, "%s not computed: no %s channel", what, hn_channel_name(ids[k]));
            return 0;
        }
        size_t i = 0;
        while (i < nrow && !isfinite(v[k][i]))
            i++;
        if (nrow > 0 && i == nrow) {
            note_to(note, len,
                    "%s not computed: its %s channel has no finite sample (the run "
                    "did not compute it)",
                    what, hn_channel_name(ids[k]));
            return 0;
        }
    }
    return 1;
}

/* NIC over [T0, end] (docs/model.md §10.1), from the CFC 60 channels. */
static void assess_nic(hn_channel_fn get, void *ud, size_t nrow, const hn_injury_config *cfg,
                       hn_injury_result *r, char *note, size_t len)
{
    static const hn_channel_id ids[4] = {HN_CH_T1_AX_T1_CFC60, HN_CH_HEAD_AX_HEAD_CFC60,
                                         HN_CH_SLED_AX, HN_CH_HEAD_X_REL_T1};
    const double *v[4];
    if (!need(get, ud, nrow, "NIC", ids, v, 4, note, len))
        return;
    double *nic = malloc(nrow * sizeof *nic);
    hn_status st = nic ? HN_OK : hn_error(HN_ERR_NOMEM, "out of memory");
    if (!st)
        st = hn_nic_curve(v[0], v[1], nrow, 1e-3, 0, nic);
    if (!st)
        st = hn_nic_t0(v[2], nrow, 1e-3, cfg->t0_rule, &r->nic_t0_ms);
    if (!st)
        st = hn_nic_window_end(v[3], nrow, 1e-3, r->nic_t0_ms, cfg->contact_end_ms, &r->nic_end_ms,
                               &r->nic_end_rule);
    if (!st)
        st = hn_window_max(nic, nrow, 1e-3, r->nic_t0_ms, r->nic_end_ms, &r->nic_max, &r->nic_t_ms,
                           NULL);
    free(nic);
    if (st) {
        note_to(note, len, "NIC not computed: %s", hn_last_error());
        return;
    }
    r->nic_ok = 1;
    r->nic_at_window_end = hn_peak_at_end(r->nic_t_ms, r->nic_end_ms);
}

/* With a head restraint: NIC with the window ended as without contact, and
 * the head's rebound velocity after T-HRC(end) (docs/model.md §18.5). */
static void assess_restraint(hn_channel_fn get, void *ud, size_t nrow, const hn_injury_config *cfg,
                             hn_injury_result *r, char *note, size_t len)
{
    static const hn_channel_id ids[5] = {HN_CH_T1_AX_T1_CFC60, HN_CH_HEAD_AX_HEAD_CFC60,
                                         HN_CH_SLED_AX, HN_CH_HEAD_X_REL_T1, HN_CH_HEAD_X};
    const double *v[5];
    if (!cfg->restraint || !need(get, ud, nrow, "the restraint's criteria", ids, v, 5, note, len))
        return;
    double *nic = malloc(nrow * sizeof *nic), t0;
    hn_nic_end_rule rule;
    if (nic && hn_nic_curve(v[0], v[1], nrow, 1e-3, 0, nic) == HN_OK &&
        hn_nic_t0(v[2], nrow, 1e-3, cfg->t0_rule, &t0) == HN_OK &&
        hn_nic_window_end(v[3], nrow, 1e-3, t0, NAN, &r->nic_free_end_ms, &rule) == HN_OK &&
        hn_window_max(nic, nrow, 1e-3, t0, r->nic_free_end_ms, &r->nic_free_max, &r->nic_free_t_ms,
                      NULL) == HN_OK)
        r->nic_free_ok = 1;
    free(nic);
    double end = cfg->t_hrc_end_ms;
    if (!isfinite(end)) {
        note_to(note, len, "rebound velocity not computed: the head did not leave the restraint");
        return;
    }
    r->rebound_mps = -INFINITY;
    for (size_t i = 1; i + 1 < nrow; i++) { /* head x of S, mm, every 1 ms: mm/ms = m/s */
        if ((double)i < end)
            continue;
        double vx = 0.5 * (v[4][i + 1] - v[4][i - 1]);
        if (vx > r->rebound_mps)
            r->rebound_mps = vx, r->rebound_t_ms = (double)i;
    }
    if (isfinite(r->rebound_mps)) {
        r->rebound_ok = 1;
        r->rebound_at_end = hn_peak_at_end(r->rebound_t_ms, (double)(nrow - 2)); /* its last row */
    }
}

/* Boström's form over 0 .. 150 ms and Nkm over the whole record. */
static void assess_bostrom_nkm(hn_channel_fn get, void *ud, size_t nrow,
                               const hn_injury_config *cfg, hn_injury_result *r, char *note,
                               size_t len)
{
    static const hn_channel_id bos[2] = {HN_CH_T1_AX, HN_CH_OC_AX};
    static const hn_channel_id nkm[2] = {HN_CH_UPPER_NECK_FX_CFC1000, HN_CH_UPPER_NECK_MY_CFC600};
    const double *v[2];
    if (need(get, ud, nrow, "NIC (Boström, OC)", bos, v, 2, note, len)) {
        if (hn_nic(v[0], v[1], nrow, 1e-3, HN_NIC_CFC, HN_NIC_BOSTROM_WINDOW_MS, NULL,
                   &r->bostrom_max, &r->bostrom_t_ms) == HN_OK) {
            r->bostrom_ok = 1; /* its window as far as the record goes (it said 0-150 ms) */
            r->bostrom_end_ms = fmin(HN_NIC_BOSTROM_WINDOW_MS, (double)(nrow - 1));
            r->bostrom_at_end = r->bostrom_end_ms < HN_NIC_BOSTROM_WINDOW_MS &&
                                hn_peak_at_end(r->bostrom_t_ms, r->bostrom_end_ms);
        } else
            note_to(note, len, "NIC (Boström, OC) not computed: %s", hn_last_error());
    }
    if (need(get, ud, nrow, "Nkm", nkm, v, 2, note, len)) {
        size_t imax;
        if (hn_nkm(v[0], v[1], nrow, &cfg->nkm, NULL, &r->nkm_max, &r->nkm_quadrant, &imax) ==
            HN_OK) {
            r->nkm_ok = 1;
            r->nkm_t_ms = (double)imax;
            r->nkm_at_end = hn_peak_at_end(r->nkm_t_ms, (double)(nrow - 1));
        } else {
            note_to(note, len, "Nkm not computed: %s", hn_last_error());
        }
    }
}

void hn_injury_assess(hn_channel_fn get, void *ud, size_t nrow, const hn_injury_config *cfg,
                      hn_injury_result *out, char *note, size_t len)
{
    memset(out, 0, sizeof *out);
    out->config = *cfg;
    out->nic_max = out->nic_t_ms = out->bostrom_max = out->bostrom_t_ms = NAN;
    out->nkm_max = out->nkm_t_ms = NAN;
    out->nkm_quadrant = -1;
    if (nrow < 2) {
        note_to(note, len, "injury criteria not computed: %zu rows", nrow);
        return;
    }
    out->nic_free_max = out->nic_free_t_ms = out->nic_free_end_ms = NAN;
    out->rebound_mps = out->rebound_t_ms = NAN;
    assess_nic(get, ud, nrow, cfg, out, note, len);
    assess_bostrom_nkm(get, ud, nrow, cfg, out, note, len);
    assess_restraint(get, ud, nrow, cfg, out, note, len);
    hn_error_clear();
}

/* NIC and Nkm over the simulation as the run was configured. */
static hn_status score_injury(hn_channel_fn get, void *ud, size_t nrow, hn_case_result *out)
{
    hn_injury_config cfg;
    HN_TRY(hn_injury_config_of_channels(get, ud, &cfg));
    char why[sizeof out->note] = "";
    hn_injury_assess(get, ud, nrow, &cfg, &out->injury, why, sizeof why);
    if (why[0])
        note(out, why);
    const hn_injury_result *r = &out->injury;
    out->nic_max_m2ps2 = r->nic_ok ? r->nic_max : NAN;
    out->nic_t_ms = r->nic_ok ? r->nic_t_ms : NAN;
    out->nkm_max = r->nkm_ok ? r->nkm_max : NAN;
    out->nkm_t_ms = r->nkm_ok ? r->nkm_t_ms : NAN;
    out->nkm_quadrant = r->nkm_ok ? r->nkm_quadrant : -1;
    return HN_OK;
}

hn_status hn_case_score(hn_channel_fn get, void *ud, size_t nrow, const hn_corridor_set *cs,
                        double T_ms, hn_case_result *out)
{
    memset(out, 0, sizeof *out);
    HN_TRY(score_window(nrow, cs, &T_ms));
    out->T_ms = T_ms;
    out->end_ms = (double)(nrow - 1); /* 1 ms rows */
    size_t n = (size_t)T_ms + 1;
    double *lo = malloc(HN_CORRIDOR_MAX * n * sizeof *lo),
           *hi = malloc(HN_CORRIDOR_MAX * n * sizeof *hi);
    double *mu = malloc(n * sizeof *mu), *e = malloc(n * sizeof *e);
    if (!lo || !hi || !mu || !e) {
        free(lo), free(hi), free(mu), free(e);
        return hn_error(HN_ERR_NOMEM, "out of memory");
    }
    hn_status st = score_channels(get, ud, nrow, cs, n, out, lo, hi, mu, e);
    free(lo), free(hi), free(mu), free(e);
    if (st)
        return st;
    if (out->scores.note[0])
        note(out, out->scores.note);
    return score_injury(get, ud, nrow, out);
}

/* ---- JSON ---------------------------------------------------------------- */

void hn_json_write_units(FILE *fp, int ind)
{
    static const char *const units[][2] = {
        {"time", "ms"},
        {"max_abs_error", "units of each channel (mm, deg)"},
        {"eps_T", "mm/ms"},
        {"eps_R", "deg/ms"},
        {"S_T", "1"},
        {"S_R", "1"},
        {"S", "1"},
        {"iso18571", "1 (scores 0..1)"},
        {"peaks", "the model's largest |value| over the whole simulation (signed, units of each "
                  "channel), its time (ms) and whether it lies after T_ms, outside the window "
                  "the corridors and scores cover"},
        {"peaks.at_end", "true: the largest |value| lies within 2 ms of the simulation's end, "
                         "so it is no peak but where the run stopped (still rising)"},
        {"peaks.first_local_max", "the first local maximum of |value| (signed value, ms), "
                                  "null if the curve has none"},
        {"NIC_max", "m^2/s^2: NIC as UNECE GTR 7 / Euro NCAP define it, over the window of "
                    "NIC.window_ms (docs/model.md §10.1)"},
        {"nic_bostrom_oc", "m^2/s^2: Boström et al. 1996's form at the occipital condyles, "
                           "sled-horizontal accelerations, 0-150 ms (docs/model.md §10.2)"},
        {"Nkm_max", "1, with the intercepts of Nkm.intercepts (N, N·m; docs/model.md §10.3)"},
    };
    const size_t n = sizeof units / sizeof units[0];
    fputs("{\n", fp);
    for (size_t k = 0; k < n; k++)
        fprintf(fp, "%*s\"%s\": \"%s\"%s\n", ind + 2, "", units[k][0], units[k][1],
                k + 1 < n ? "," : "");
    fprintf(fp, "%*s}", ind, "");
}

void hn_json_write_iso18571(FILE *fp, const hn_iso18571 *r, int mean_reference)
{
    fputs("{\"Z\": ", fp);
    hn_json_num(fp, r->Z);
    fputs(", \"EP\": ", fp);
    hn_json_num(fp, r->EP);
    fputs(", \"EM\": ", fp);
    hn_json_num(fp, r->EM);
    fputs(", \"ES\": ", fp);
    hn_json_num(fp, r->ES);
    fputs(", \"R\": ", fp);
    hn_json_num(fp, r->R);
    fputs(", \"grade\": ", fp);
    hn_json_str(fp, r->grade);
    if (mean_reference)
        fputs(", \"reference\": \"mean curve\"", fp);
    fputc('}', fp);
}

/* "name": "CFC 60" for each channel, from the channel table. */
static void json_filters(FILE *fp, const hn_channel_id *ids, int n)
{
    fputs("{", fp);
    for (int k = 0; k < n; k++) {
        char f[32];
        const hn_channel_info *c = hn_channel_get(ids[k]);
        fprintf(fp, "%s\"%s\": \"%s\"", k ? ", " : "", c->name,
                hn_channel_filter_text(c, f, sizeof f));
    }
    fputs("}", fp);
}

static void json_bool(FILE *fp, const char *key, int v)
{
    fprintf(fp, ", \"%s\": %s", key, v ? "true" : "false");
}

static void json_key_num(FILE *fp, const char *key, double v)
{
    fprintf(fp, ", \"%s\": ", key);
    hn_json_num(fp, v);
}

static void json_nic(FILE *fp, const hn_injury_result *r, int ind)
{
    static const hn_channel_id f[2] = {HN_CH_T1_AX_T1_CFC60, HN_CH_HEAD_AX_HEAD_CFC60};
    fprintf(fp, "%*s\"NIC\": {\"definition\": ", ind, "");
    hn_json_str(fp, "UNECE GTR 7 / Euro NCAP: NIC = 0.2 m a_rel + v_rel^2, a_rel = T1 x minus "
                    "head CG x acceleration, each along its own body-fixed x axis at CFC 60, "
                    "v_rel its integral from t = 0; NIC_max over [T0, window end]");
    json_key_num(fp, "max", r->nic_ok ? r->nic_max : NAN);
    json_key_num(fp, "t_ms", r->nic_ok ? r->nic_t_ms : NAN);
    fputs(", \"window_ms\": ", fp);
    if (r->nic_ok) {
        fputc('[', fp);
        hn_json_num(fp, r->nic_t0_ms);
        fputs(", ", fp);
        hn_json_num(fp, r->nic_end_ms);
        fputc(']', fp);
    } else {
        fputs("null", fp);
    }
    fputs(", \"T0_rule\": ", fp);
    hn_json_str(fp, hn_nic_t0_rule_text(r->config.t0_rule));
    fputs(", \"window_end_rule\": ", fp);
    if (r->nic_ok)
        hn_json_str(fp, hn_nic_end_rule_text(r->nic_end_rule));
    else
        fputs("null", fp);
    json_bool(fp, "at_window_end", r->nic_ok && r->nic_at_window_end);
    fputs(", \"filters\": ", fp);
    json_filters(fp, f, 2);
    fputs(", \"filter_source\": ", fp);
    hn_json_str(fp, HN_CFC_SRC_NIC);
    fputs("},\n", fp);
}

static void json_bostrom(FILE *fp, const hn_injury_result *r, int ind)
{
    fprintf(fp, "%*s\"nic_bostrom_oc\": {\"definition\": ", ind, "");
    hn_json_str(fp, "Boström et al. 1996: T1 accelerometer origin minus head at the occipital "
                    "condyles, both along the sled frame's horizontal x, CFC 60 (the filter "
                    "applied here; the channels are unfiltered)");
    json_key_num(fp, "max", r->bostrom_ok ? r->bostrom_max : NAN);
    json_key_num(fp, "t_ms", r->bostrom_ok ? r->bostrom_t_ms : NAN);
    fprintf(fp,
            ", \"window_ms\": [0, %g], \"at_window_end\": %s, \"filters\": {\"%s\": \"CFC %d\", "
            "\"%s\": \"CFC %d\"}},\n",
            r->bostrom_ok ? r->bostrom_end_ms : HN_NIC_BOSTROM_WINDOW_MS,
            r->bostrom_at_end ? "true" : "false", hn_channel_name(HN_CH_T1_AX), HN_NIC_CFC,
            hn_channel_name(HN_CH_OC_AX), HN_NIC_CFC);
}

static void json_nkm(FILE *fp, const hn_injury_result *r, int ind)
{
    static const hn_channel_id f[2] = {HN_CH_UPPER_NECK_FX_CFC1000, HN_CH_UPPER_NECK_MY_CFC600};
    const hn_nkm_intercepts *ic = &r->config.nkm;
    fprintf(fp, "%*s\"Nkm\": {", ind, "");
    fputs("\"max\": ", fp);
    hn_json_num(fp, r->nkm_ok ? r->nkm_max : NAN);
    json_key_num(fp, "t_ms", r->nkm_ok ? r->nkm_t_ms : NAN);
    fputs(", \"quadrant\": ", fp);
    if (r->nkm_ok)
        hn_json_str(fp, hn_nkm_quadrant_name(r->nkm_quadrant));
    else
        fputs("null", fp);
    json_bool(fp, "at_end", r->nkm_ok && r->nkm_at_end);
    fprintf(fp, ",\n%*s  \"intercepts\": {\"shear_N\": ", ind, "");
    hn_json_num(fp, ic->shear_N);
    json_key_num(fp, "flexion_Nm", ic->flexion_Nm);
    json_key_num(fp, "extension_Nm", ic->extension_Nm);
    fputs(", \"tag\": ", fp);
    if (ic->tag) {
        char t[2] = {ic->tag, 0};
        hn_json_str(fp, t);
    } else {
        fputs("null", fp);
    }
    fputs(", \"source\": ", fp);
    hn_json_str(fp, ic->source);
    fprintf(fp, "},\n%*s  \"filters\": ", ind, "");
    json_filters(fp, f, 2);
    fputs("},\n", fp);
}

/* The head restraint's criteria (only for a run with one). */
static void json_restraint(FILE *fp, const hn_injury_result *r, int ind)
{
    const hn_injury_config *c = &r->config;
    fprintf(fp, "%*s\"head_restraint\": {\"T_HRC_start_ms\": ", ind, "");
    hn_json_num(fp, c->t_hrc_start_ms);
    json_key_num(fp, "T_HRC_end_ms", c->t_hrc_end_ms);
    fputs(", \"T_HRC_definition\": ", fp);
    hn_json_str(fp, "the first and last 0.1 ms samples with the foam's force above the "
                    "restraint's contact_threshold_N (docs/model.md §18.5); end null while in "
                    "contact at the record's end");
    json_key_num(fp, "NIC_max_without_contact_window", r->nic_free_ok ? r->nic_free_max : NAN);
    json_key_num(fp, "NIC_t_ms_without_contact_window", r->nic_free_ok ? r->nic_free_t_ms : NAN);
    json_key_num(fp, "NIC_window_end_without_contact_ms",
                 r->nic_free_ok ? r->nic_free_end_ms : NAN);
    json_key_num(fp, "rebound_velocity_mps", r->rebound_ok ? r->rebound_mps : NAN);
    json_key_num(fp, "rebound_t_ms", r->rebound_ok ? r->rebound_t_ms : NAN);
    json_bool(fp, "rebound_at_end", r->rebound_ok && r->rebound_at_end);
    fputs(", \"rebound_definition\": ", fp);
    hn_json_str(fp, "the largest forward (+x of the sled frame) velocity of the head CG relative "
                    "to the sled after T-HRC(end), central differences of head_x_mm at 1 ms (the "
                    "protocols film a head target; docs/model.md §18.5)");
    fputs("},\n", fp);
}

void hn_json_write_injury(FILE *fp, const hn_injury_result *r, int ind)
{
    json_nic(fp, r, ind);
    if (r->config.restraint)
        json_restraint(fp, r, ind);
    json_bostrom(fp, r, ind);
    json_nkm(fp, r, ind);
    fprintf(fp, "%*s\"load_cell_offset_mm\": ", ind, "");
    if (r->config.load_cell)
        fprintf(fp, "[%.6g, %.6g],\n", r->config.load_cell_m[0] * 1e3,
                r->config.load_cell_m[1] * 1e3);
    else
        fputs("null,\n", fp);
}

const char *hn_peak_text(double value, int at_end, double end_ms, char *out, size_t len)
{
    if (!isfinite(value))
        snprintf(out, len, "n/a");
    else if (!at_end)
        snprintf(out, len, "%.4g", value);
    else
        snprintf(out, len, "%s %.4g (still %s at %.0f ms)", value < 0 ? "≤" : "≥", value,
                 value < 0 ? "falling" : "rising", end_ms);
    return out;
}

const char *hn_peak_when_text(const char *value, int largest, double t_ms, double end_ms,
                              int ms_digits, char *out, size_t len)
{
    if (hn_peak_at_end(t_ms, end_ms))
        snprintf(out, len, "%s %s (still %s at %.*f ms)", largest ? "≥" : "≤", value,
                 largest ? "rising" : "falling", ms_digits, t_ms);
    else
        snprintf(out, len, "%s at %.*f ms", value, ms_digits, t_ms);
    return out;
}

/* lead, then "key": value as a JSON string. */
static void member_str(FILE *fp, const char *lead, const char *key, const char *value)
{
    fprintf(fp, "%s\"%s\": ", lead, key);
    hn_json_str(fp, value);
}

/* score --json's "scored" and "corridors" members (hn_json_scored). */
static void write_scored(FILE *fp, const hn_json_scored *w, int i2)
{
    static const char *const keys[] = {"model",   "model_file",    "case",       "loadcase",
                                       "input",   "synthetic",     "integrator", "dynamics",
                                       "control", "head_restraint"};
    fprintf(fp, "%*s\"scored\": {\"sim\": ", i2, "");
    hn_json_str(fp, w->sim);
    char value[4096];
    for (size_t k = 0; k < sizeof keys / sizeof *keys; k++)
        if (w->tab && hn_table_comment_value(w->tab, keys[k], value, sizeof value) == 1)
            member_str(fp, ", ", keys[k], value);
    hn_error_clear(); /* a value too long for the buffer is left out */
    fprintf(fp, "},\n%*s\"corridors\": ", i2, "");
    hn_json_write_corridors(fp, i2, w->corridors, w->source, NULL);
    fputs(",\n", fp);
}

static void write_case(FILE *fp, const hn_case_result *c, int ind, int with_units,
                       const hn_json_scored *what)
{
    int i2 = ind + 2, i4 = ind + 4;
    fprintf(fp, "{\n");
    if (with_units) {
        fprintf(fp, "%*s\"units\": ", i2, "");
        hn_json_write_units(fp, i2);
        fprintf(fp, ",\n");
    }
    if (what)
        write_scored(fp, what, i2);
    fprintf(fp, "%*s\"T_ms\": ", i2, "");
    hn_json_num(fp, c->T_ms);
    fprintf(fp, ",\n%*s\"max_abs_error\": {", i2, "");
    for (int k = 0; k < c->nchan; k++) {
        fprintf(fp, "%s\n%*s", k ? "," : "", i4, "");
        hn_json_str(fp, c->channel[k]);
        fputs(": ", fp);
        hn_json_num(fp, c->max_abs_error[k]);
    }
    fprintf(fp, "%s%*s},\n", c->nchan ? "\n" : "", c->nchan ? i2 : 0, "");
    const char *names[5] = {"eps_T", "eps_R", "S_T", "S_R", "S"};
    double vals[5] = {c->scores.eps_T, c->scores.eps_R, c->scores.S_T, c->scores.S_R, c->scores.S};
    for (int k = 0; k < 5; k++) {
        fprintf(fp, "%*s\"%s\": ", i2, "", names[k]);
        hn_json_num(fp, vals[k]);
        fputs(",\n", fp);
    }
    fprintf(fp, "%*s\"iso18571\": {", i2, "");
    for (int k = 0; k < c->nchan; k++) {
        const hn_iso18571 *r = &c->iso[k];
        fprintf(fp, "%s\n%*s", k ? "," : "", i4, "");
        hn_json_str(fp, c->channel[k]);
        fputs(": ", fp);
        /* the reference only where it is the mean curve: other sets' JSON stays as it was */
        hn_json_write_iso18571(fp, r, c->iso_ref[k]);
    }
    fprintf(fp, "%s%*s},\n", c->nchan ? "\n" : "", c->nchan ? i2 : 0, "");
    fprintf(fp, "%*s\"peaks\": {", i2, "");
    for (int k = 0; k < c->nchan; k++) {
        fprintf(fp, "%s\n%*s", k ? "," : "", i4, "");
        hn_json_str(fp, c->channel[k]);
        fputs(": {\"value\": ", fp);
        hn_json_num(fp, c->peak[k]);
        fputs(", \"t_ms\": ", fp);
        hn_json_num(fp, c->peak_t_ms[k]);
        fprintf(fp, ", \"outside_window\": %s, \"at_end\": %s, \"first_local_max\": ",
                c->peak_outside_window[k] ? "true" : "false", c->peak_at_end[k] ? "true" : "false");
        if (c->has_first_max[k]) {
            fputs("{\"value\": ", fp);
            hn_json_num(fp, c->first_max[k]);
            fputs(", \"t_ms\": ", fp);
            hn_json_num(fp, c->first_max_t_ms[k]);
            fputc('}', fp);
        } else {
            fputs("null", fp);
        }
        fputc('}', fp);
    }
    fprintf(fp, "%s%*s},\n", c->nchan ? "\n" : "", c->nchan ? i2 : 0, "");
    fprintf(fp, "%*s\"NIC_max\": ", i2, "");
    hn_json_num(fp, c->nic_max_m2ps2);
    fprintf(fp, ",\n%*s\"NIC_t_ms\": ", i2, "");
    hn_json_num(fp, c->nic_t_ms);
    fprintf(fp, ",\n%*s\"Nkm_max\": ", i2, "");
    hn_json_num(fp, c->nkm_max);
    fprintf(fp, ",\n%*s\"Nkm_quadrant\": ", i2, "");
    if (c->nkm_quadrant >= 0)
        hn_json_str(fp, hn_nkm_quadrant_name(c->nkm_quadrant));
    else
        fputs("null", fp);
    fputs(",\n", fp);
    hn_json_write_injury(fp, &c->injury, i2);
    fprintf(fp, "%*s\"note\": ", i2, "");
    hn_json_str(fp, c->note);
    fprintf(fp, "\n%*s}", ind, "");
}

void hn_json_write_case(FILE *fp, const hn_case_result *c, int ind, int with_units)
{
    write_case(fp, c, ind, with_units, NULL);
}

hn_status hn_case_write_errors(const char *path, hn_channel_fn get, void *ud,
                               const hn_corridor_set *cs, const hn_case_result *r)
{
    size_t n = (size_t)lround(r->T_ms) + 1;
    double *lo = calloc(n * (size_t)r->nchan, sizeof *lo);
    double *hi = calloc(n * (size_t)r->nchan, sizeof *hi);
    hn_status st = lo && hi ? HN_OK : hn_error(HN_ERR_NOMEM, "out of memory");
    for (int k = 0; st == HN_OK && k < r->nchan; k++)
        st = hn_corridor_resample(cs, hn_corridor_find(cs, r->channel[k]), 1.0, n, lo + k * n,
                                  hi + k * n);
    hn_csv_writer w;
    if (st == HN_OK && (st = hn_csv_open(&w, path)) == HN_OK) {
        FILE *fp = w.fp;
        /* the source scored and whether the bands are measured (the line
         * named the file alone: a shared file's source, SYNTHETIC bands) */
        fprintf(fp, "# error signals e = m - clamp(m, lo, hi) against %s%s%s (docs/model.md §9)\n",
                cs->path, cs->source[0] ? ", source " : "", cs->source);
        if (cs->synthetic)
            fputs("# SYNTHETIC corridors: the lo and hi columns are no measured data\n", fp);
        fputs(HN_TIME_COLUMN, fp);
        for (int k = 0; k < r->nchan; k++)
            fprintf(fp, ",%s,%s_lo,%s_hi,%s_error", r->channel[k], r->channel[k], r->channel[k],
                    r->channel[k]);
        fputc('\n', fp);
        for (size_t i = 0; i < n; i++) {
            fprintf(fp, "%zu", i);
            for (int k = 0; k < r->nchan; k++) {
                double m = get(ud, r->channel[k])[i], e;
                hn_corridor_error(&m, lo + k * n + i, hi + k * n + i, 1, &e);
                fprintf(fp, ",%.9g,%.9g,%.9g,%.9g", m, lo[k * n + i], hi[k * n + i], e);
            }
            fputc('\n', fp);
        }
        st = hn_csv_commit(&w);
    }
    free(lo);
    free(hi);
    return st;
}

hn_status hn_json_write_case_file(const char *path, const hn_case_result *c,
                                  const hn_json_scored *what)
{
    hn_csv_writer w;
    hn_status st = hn_csv_open(&w, path);
    if (st)
        return st;
    write_case((FILE *)w.fp, c, 0, 1, what);
    fputc('\n', (FILE *)w.fp);
    return hn_csv_commit(&w);
}

void hn_json_write_run(FILE *fp, const hn_json_run *run)
{
    fputc('{', fp);
    if (run->model_file) {
        fputs("\"model_file\": ", fp);
        hn_json_str(fp, run->model_file);
        fputs(", ", fp);
    }
    fputs("\"control\": ", fp);
    hn_json_str(fp, run->control);
    fputs(", \"integrator\": ", fp);
    hn_json_str(fp, run->integrator);
    fprintf(fp, ", \"rtol\": %.6g, \"atol\": %.6g, \"dynamics\": ", run->rtol, run->atol);
    hn_json_str(fp, run->dynamics);
    if (run->loadcase) { /* the run's files, length and restraint (the case CSVs had them) */
        member_str(fp, ", ", "loadcase", run->loadcase);
        member_str(fp, ", ", "input", run->input);
        member_str(fp, ", ", "input_from", run->input_from);
        fprintf(fp,
                ", \"duration_ms\": %.9g, \"dt_ms\": %.9g, \"head_restraint\": ", run->duration_ms,
                run->dt_ms);
        if (!run->restraint) {
            fputs("null", fp);
        } else {
            member_str(fp, "{", "file", run->restraint);
            fprintf(fp, ", \"backset_mm\": %.9g", run->backset_mm);
            member_str(fp, ", ", "backset_from", run->backset_from);
            fprintf(fp, ", \"height_mm\": %.9g", run->height_mm);
            member_str(fp, ", ", "height_from", run->height_from);
            fputc('}', fp);
        }
    }
    fputc('}', fp);
}

hn_status hn_json_write_validation(const char *path, const hn_case_result *cases,
                                   const int *case_number, int ncase, int best_case,
                                   const char *best_note, const hn_json_run *run,
                                   const hn_corridor_set *corridors, const hn_loadcase *lc)
{
    hn_csv_writer w;
    hn_status st = hn_csv_open(&w, path);
    if (st)
        return st;
    FILE *fp = w.fp;
    fputs("{\n  \"units\": ", fp);
    hn_json_write_units(fp, 2);
    fputs(",\n  \"best_case\": ", fp);
    if (best_case >= 0)
        fprintf(fp, "%d", best_case);
    else
        fputs("null", fp);
    if (best_note) {
        fputs(",\n  \"best_case_note\": ", fp);
        hn_json_str(fp, best_note);
    }
    if (run) {
        fputs(",\n  \"run\": ", fp);
        hn_json_write_run(fp, run);
    }
    if (corridors) { /* what the cases were scored against (assess/corridor_label.h) */
        fputs(",\n  \"corridors\": ", fp);
        hn_json_write_corridors(fp, 2, corridors->path, corridors->source, lc);
    }
    fputs(",\n  \"cases\": {", fp);
    for (int i = 0; i < ncase; i++) {
        fprintf(fp, "%s\n    \"%d\": ", i ? "," : "", case_number[i]);
        hn_json_write_case(fp, &cases[i], 4, 0);
    }
    fputs("\n  }\n}\n", fp);
    return hn_csv_commit(&w);
}

static void print_num(FILE *fp, double v, const char *fmt)
{
    if (isfinite(v))
        fprintf(fp, fmt, v);
    else
        fprintf(fp, "%10s", "n/a");
}

/* The criteria's lines of a case's table (docs/model.md §10). */
static void print_injury(FILE *fp, const hn_case_result *r)
{
    const hn_injury_result *ij = &r->injury;
    char v[160];
    if (ij->nic_ok)
        fprintf(fp,
                "\n NIC_max (m^2/s^2; UNECE GTR 7, window %.0f-%.0f ms: %s; thresholds 15, female "
                "12) %.4g at %.0f ms%s",
                ij->nic_t0_ms, ij->nic_end_ms,
                ij->nic_end_rule == HN_NIC_END_CONTACT      ? "head-restraint contact"
                : ij->nic_end_rule == HN_NIC_END_RETRACTION ? "peak retraction, rule E"
                : ij->nic_end_ms < ij->nic_t0_ms + HN_NIC_CAP_MS - 1e-6
                    ? "the run's end, rule E" /* a shorter run: no cap */
                    : "150 ms cap, rule E",
                ij->nic_max, ij->nic_t_ms, ij->nic_at_window_end ? " (at the window's end)" : "");
    else
        fprintf(fp, "\n NIC_max (m^2/s^2)        n/a");
    if (ij->bostrom_ok)
        fprintf(fp, "\n NIC Bostrom (OC, sled x, 0-%.0f ms)  %.4g at %.0f ms%s", ij->bostrom_end_ms,
                ij->bostrom_max, ij->bostrom_t_ms, ij->bostrom_at_end ? " (at the run's end)" : "");
    fprintf(fp, "\n Nkm_max       ");
    print_num(fp, r->nkm_max, "%10.4g");
    if (r->nkm_quadrant >= 0)
        fprintf(fp, "  (%s at %g ms%s)", hn_nkm_quadrant_name(r->nkm_quadrant), r->nkm_t_ms,
                ij->nkm_at_end ? ", the run's end" : "");
    fprintf(fp, "\n   intercepts %s (%c): %s\n",
            hn_nkm_intercepts_text(&ij->config.nkm, v, sizeof v),
            ij->config.nkm.tag ? ij->config.nkm.tag : '?', ij->config.nkm.source);
}

void hn_case_result_print(FILE *fp, const hn_case_result *r)
{
    fprintf(fp, "%-18s %10s %6s %6s %6s %6s %6s  %-10s %34s %8s\n", "channel", "max|e|", "Z", "EP",
            "EM", "ES", "R", "ISO grade", "peak", "at (ms)");
    for (int k = 0; k < r->nchan; k++) {
        const hn_iso18571 *q = &r->iso[k];
        char pk[64];
        hn_peak_text(r->peak[k], r->peak_at_end[k], r->peak_t_ms[k], pk, sizeof pk);
        fprintf(fp, "%-18s %10.4g %6.3f %6.3f %6.3f %6.3f %6.3f  %-10s %34s %8.0f", r->channel[k],
                r->max_abs_error[k], q->Z, q->EP, q->EM, q->ES, q->R, q->grade, pk,
                r->peak_t_ms[k]);
        if (r->peak_outside_window[k])
            fprintf(fp, "  after T: outside the corridor window");
        if (r->has_first_max[k] && r->first_max_t_ms[k] < r->peak_t_ms[k] - 0.5)
            fprintf(fp, "  (first maximum %.4g at %.0f ms)", r->first_max[k], r->first_max_t_ms[k]);
        fputc('\n', fp);
    }
    fprintf(fp,
            " (scores over [0, T], T = %g ms; peaks over the whole simulation; >= X: still rising "
            "at its end, no peak)\n",
            r->T_ms);
    int nref = 0;
    for (int k = 0; k < r->nchan; k++)
        nref += r->iso_ref[k];
    if (nref)
        fprintf(fp,
                " (ISO/TS 18571 reference: the source's mean curve for %d of %d channels, "
                "else the corridor mean)\n",
                nref, r->nchan);
    fprintf(fp, "\n eps_T (mm/ms) ");
    print_num(fp, r->scores.eps_T, "%10.4g");
    fprintf(fp, "\n eps_R (deg/ms)");
    print_num(fp, r->scores.eps_R, "%10.4g");
    fprintf(fp, "\n S_T           ");
    print_num(fp, r->scores.S_T, "%10.4g");
    fprintf(fp, "\n S_R           ");
    print_num(fp, r->scores.S_R, "%10.4g");
    fprintf(fp, "\n S             ");
    print_num(fp, r->scores.S, "%10.4g");
    print_injury(fp, r);
    if (r->note[0])
        fprintf(fp, "\nnote: %s\n", r->note);
}
