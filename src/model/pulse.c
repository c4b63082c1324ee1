/*
 * pulse.c - the seat test's sled pulses (pulse.h, docs/model.md §19.3).
 */
#include "model/pulse.h"
#include "io/csv.h"
#include "io/isomme.h"
#include "io/yamltree.h"
#include "model/input.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#define KMH (1.0 / 3.6)

static hn_status tagged(hn_yaml *y, const yaml_node_t *n, int line, const char *field)
{
    char tag, source[256];
    if (hn_yaml_tag(y, line, &tag, source, sizeof source) && tag != 'C')
        return HN_OK;
    return hn_error(HN_ERR_INVALID,
                    "%s:%d: %s: expected a '# P', '# D' or '# E' provenance comment at the end "
                    "of the line",
                    y->path, n ? hn_yaml_line(n) : line, field);
}

/* An optional tagged number in (lo, hi], times si; *v untouched if absent. */
static hn_status number(hn_yaml *y, const yaml_node_t *root, const char *key, double si, double lo,
                        double hi, double *v, int *present)
{
    int line;
    yaml_node_t *n = hn_yaml_get(y, root, key, &line);
    *present = n != NULL;
    if (!n)
        return HN_OK;
    double x;
    HN_TRY(hn_yaml_number(y, n, key, &x));
    if (!(x > lo && x <= hi))
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: expected a value in (%g, %g], got %g", y->path,
                        hn_yaml_line(n), key, lo, hi, x);
    HN_TRY(tagged(y, n, line, key));
    *v = x * si;
    return HN_OK;
}

/* An optional gate [lo, hi], tagged on its key's line. */
static hn_status gate(hn_yaml *y, const yaml_node_t *root, const char *key, double si, double g[2])
{
    int line, count;
    g[0] = g[1] = NAN;
    yaml_node_t *n = hn_yaml_get(y, root, key, &line);
    if (!n)
        return HN_OK;
    HN_TRY(hn_yaml_sequence(y, n, key, 2, 2, &count));
    for (int i = 0; i < 2; i++) {
        char f[96];
        hn_yaml_index(f, sizeof f, key, i);
        HN_TRY(hn_yaml_number(y, hn_yaml_item(y, n, i), f, &g[i]));
        g[i] *= si;
    }
    if (!(g[0] < g[1]))
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: expected [low, high] with low < high", y->path,
                        hn_yaml_line(n), key);
    return tagged(y, n, line, key);
}

static hn_status shape_numbers(hn_yaml *y, const yaml_node_t *root, hn_pulse *p)
{
    int has_dv, has_peak, has_mean, has_rise, has_fall;
    double mean = 0.0;
    HN_TRY(number(y, root, "delta_v_kmh", KMH, 0.0, 100.0, &p->delta_v_mps, &has_dv));
    HN_TRY(number(y, root, "peak_g", HN_G0, 0.0, 100.0, &p->peak_mps2, &has_peak));
    HN_TRY(number(y, root, "mean_g", HN_G0, 0.0, 100.0, &mean, &has_mean));
    HN_TRY(number(y, root, "rise_ms", 1e-3, 0.0, 1000.0, &p->rise_s, &has_rise));
    HN_TRY(number(y, root, "fall_ms", 1e-3, 0.0, 1000.0, &p->fall_s, &has_fall));
    int line = hn_yaml_line(root);
    if (!has_dv || has_peak == has_mean)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: a pulse gives delta_v_kmh and exactly one of peak_g, mean_g",
                        y->path, line);
    if (p->shape == HN_PULSE_SIN2) {
        if (has_rise || has_fall)
            return hn_error(HN_ERR_INVALID, "%s:%d: rise_ms, fall_ms: only for shape trapezoid",
                            y->path, line);
        if (has_mean)
            p->peak_mps2 = 2.0 * mean;                       /* sin²'s mean over T is A/2 */
        p->duration_s = 2.0 * p->delta_v_mps / p->peak_mps2; /* Δv = A T / 2 */
        return HN_OK;
    }
    if (!has_rise || !has_fall || has_mean)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: shape trapezoid: give peak_g (the plateau), rise_ms and fall_ms",
                        y->path, line);
    /* Δv = A (T - (r + f) / 2) */
    p->duration_s = p->delta_v_mps / p->peak_mps2 + 0.5 * (p->rise_s + p->fall_s);
    if (p->duration_s < p->rise_s + p->fall_s)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: rise_ms + fall_ms exceed the duration %.1f ms that delta_v_kmh "
                        "and peak_g give",
                        y->path, line, p->duration_s * 1e3);
    return HN_OK;
}

static hn_status read_pulse(hn_yaml *y, hn_pulse *p)
{
    static const char *const keys[] = {
        "name",    "protocol", "reconstructed",    "shape",       "delta_v_kmh", "peak_g", "mean_g",
        "rise_ms", "fall_ms",  "gate_delta_v_kmh", "gate_peak_g", NULL};
    yaml_node_t *root = hn_yaml_root(y), *n;
    HN_TRY(hn_yaml_mapping(y, root, "", keys));
    HN_TRY(hn_yaml_require(y, root, "", "name", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "name", p->name, sizeof p->name));
    HN_TRY(hn_yaml_require(y, root, "", "protocol", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "protocol", p->protocol, sizeof p->protocol));
    HN_TRY(hn_yaml_require(y, root, "", "reconstructed", &n, NULL));
    HN_TRY(hn_yaml_bool(y, n, "reconstructed", &p->reconstructed));
    char word[HN_NAME_LEN];
    HN_TRY(hn_yaml_require(y, root, "", "shape", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "shape", word, sizeof word));
    if (strcmp(word, "sin2") == 0)
        p->shape = HN_PULSE_SIN2;
    else if (strcmp(word, "trapezoid") == 0)
        p->shape = HN_PULSE_TRAPEZOID;
    else
        return hn_error(HN_ERR_INVALID, "%s:%d: shape: expected 'sin2' or 'trapezoid', got '%s'",
                        y->path, hn_yaml_line(n), word);
    HN_TRY(shape_numbers(y, root, p));
    HN_TRY(gate(y, root, "gate_delta_v_kmh", KMH, p->gate_dv_mps));
    return gate(y, root, "gate_peak_g", HN_G0, p->gate_peak_mps2);
}

hn_status hn_pulse_load(const char *path, hn_pulse *p)
{
    memset(p, 0, sizeof *p);
    snprintf(p->path, sizeof p->path, "%s", path);
    hn_yaml y;
    HN_TRY(hn_yaml_open(&y, path));
    hn_status st = read_pulse(&y, p);
    hn_yaml_close(&y);
    return st;
}

void hn_pulse_free(hn_pulse *p)
{
    free(p->t);
    free(p->a);
    free(p->v);
    free(p->x);
    p->t = p->a = p->v = p->x = NULL;
    p->n = 0;
}

/* The exact integrals of a piecewise-linear a at its samples. */
static void integrate_table(hn_pulse *p)
{
    p->v[0] = p->x[0] = 0.0;
    for (size_t i = 0; i + 1 < p->n; i++) {
        double h = p->t[i + 1] - p->t[i];
        p->v[i + 1] = p->v[i] + 0.5 * (p->a[i] + p->a[i + 1]) * h;
        p->x[i + 1] = p->x[i] + p->v[i] * h + (2.0 * p->a[i] + p->a[i + 1]) * h * h / 6.0;
    }
}

/* A measured pulse's samples within an input's plausibility limits
 * (model/input.h, docs/formats.md "Limits"): a pulse in mm/s² ran the whole
 * settling and failed at the onset with a message naming the model and T1's
 * velocity. line: each sample's line in path, or NULL. */
static hn_status check_plausible(const char *path, const int *line, const double *t_s,
                                 const double *a, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char where[PATH_MAX + 16];
        if (fabs(a[i]) <= HN_INPUT_MAX_ACCEL_MPS2 && t_s[i] * 1e3 <= HN_INPUT_MAX_TIME_MS)
            continue;
        if (line)
            snprintf(where, sizeof where, "%s:%d", path, line[i]);
        else
            snprintf(where, sizeof where, "%s", path);
        HN_TRY(hn_input_check_plausible(HN_INPUT_TIME, t_s[i] * 1e3, where, i + 1, t_s[i] * 1e3,
                                        "the time"));
        HN_TRY(hn_input_check_plausible(HN_INPUT_SLED_AX, a[i], where, i + 1, t_s[i] * 1e3,
                                        "the sled acceleration"));
    }
    return HN_OK;
}

hn_status hn_pulse_from_csv(const char *path, hn_pulse *p)
{
    memset(p, 0, sizeof *p);
    snprintf(p->path, sizeof p->path, "%s", path);
    hn_table tab;
    HN_TRY(hn_table_read(path, &tab));
    /* time_s or sled_ax_g is named as such (it read "missing column") */
    static const char *const cols[] = {HN_TIME_COLUMN, HN_INPUT_SLED_AX_COLUMN};
    hn_status st = hn_input_check_units(&tab, cols, 2, "a pulse file's");
    const double *t = st ? NULL : hn_table_require(&tab, HN_TIME_COLUMN);
    const double *a = t ? hn_table_require(&tab, HN_INPUT_SLED_AX_COLUMN) : NULL;
    if (st == HN_OK)
        st = !a ? HN_ERR_INVALID : hn_table_check_increasing(&tab, HN_TIME_COLUMN);
    if (st == HN_OK && (tab.nrow < 2 || t[0] != 0.0))
        st = hn_error(HN_ERR_INVALID,
                      "%s: %s: expected at least two rows starting at the pulse's onset, 0 ms",
                      path, HN_TIME_COLUMN);
    size_t n = tab.nrow;
    if (st == HN_OK && (!(p->t = malloc(n * sizeof *p->t)) || !(p->a = malloc(n * sizeof *p->a)) ||
                        !(p->v = malloc(n * sizeof *p->v)) || !(p->x = malloc(n * sizeof *p->x))))
        st = hn_error(HN_ERR_NOMEM, "%s: out of memory", path);
    if (st == HN_OK) {
        p->n = n;
        for (size_t i = 0; i < n; i++) {
            p->t[i] = t[i] * 1e-3;
            p->a[i] = a[i];
        }
        st = check_plausible(path, tab.line, p->t, p->a, n);
    }
    if (st == HN_OK) {
        integrate_table(p);
        p->shape = HN_PULSE_TABLE;
        p->duration_s = p->t[n - 1];
        p->peak_mps2 = hn_pulse_peak(p);
        p->delta_v_mps = p->v[n - 1];
        p->gate_dv_mps[0] = p->gate_dv_mps[1] = NAN;
        p->gate_peak_mps2[0] = p->gate_peak_mps2[1] = NAN;
        p->synthetic = hn_text_says_synthetic(tab.comments);
        snprintf(p->name, sizeof p->name, "%s", p->synthetic ? "synthetic" : "measured");
        snprintf(p->protocol, sizeof p->protocol, "sled acceleration of %s%s", path,
                 p->synthetic ? " (SYNTHETIC: its file says so; not measured)" : "");
    }
    hn_table_free(&tab);
    if (st != HN_OK)
        hn_pulse_free(p);
    return st;
}

/* The table's arrays for n samples (p->n set). */
static hn_status table_alloc(hn_pulse *p, size_t n, const char *path)
{
    if (!(p->t = malloc(n * sizeof *p->t)) || !(p->a = malloc(n * sizeof *p->a)) ||
        !(p->v = malloc(n * sizeof *p->v)) || !(p->x = malloc(n * sizeof *p->x)))
        return hn_error(HN_ERR_NOMEM, "%s: out of memory", path);
    p->n = n;
    return HN_OK;
}

/* The test's one sled x acceleration channel (HN_PULSE_MME_SLED_CODE). */
static hn_status sled_channel(const hn_mme_test *t, const hn_mme_channel **out)
{
    *out = NULL;
    int found = 0;
    for (int i = 0; i < t->nchan; i++)
        if (hn_mme_code_match(HN_PULSE_MME_SLED_CODE, t->chan[i].code)) {
            if (found++)
                return hn_error(HN_ERR_INVALID,
                                "%s: two sled x acceleration channels (%s, %s): expected one "
                                "matching %s",
                                t->path, (*out)->code, t->chan[i].code, HN_PULSE_MME_SLED_CODE);
            *out = &t->chan[i];
        }
    if (!found)
        return hn_error(HN_ERR_INVALID,
                        "%s: no sled x acceleration channel (a code matching %s: test object "
                        "any, main location SLED, acceleration, X) among its %d channels",
                        t->path, HN_PULSE_MME_SLED_CODE, t->nchan);
    if ((*out)->quantity != HN_MME_ACCELERATION)
        return hn_error(HN_ERR_INVALID, "%s: channel %s: unit '%s' is not an acceleration",
                        (*out)->path, (*out)->code, (*out)->unit);
    return HN_OK;
}

/* The channel's samples a pulse takes (those from the one before t = 0 on)
 * within the plausibility limits, a sample beyond them named by its line,
 * number and time in the channel file (the message counted from t = 0 and
 * named no line). */
static hn_status channel_plausible(const hn_mme_channel *c)
{
    long first = lround(floor(-c->t0_s / c->dt_s + 1e-6));
    for (size_t i = first > 0 ? (size_t)first : 0; i < c->n; i++) {
        double a = c->v[i] * c->si_factor, t_ms = (c->t0_s + (double)i * c->dt_s) * 1e3;
        if (fabs(a) <= HN_INPUT_MAX_ACCEL_MPS2 && t_ms <= HN_INPUT_MAX_TIME_MS)
            continue;
        char where[PATH_MAX + 16];
        snprintf(where, sizeof where, "%s:%d", c->path, hn_mme_sample_line(c, i));
        HN_TRY(hn_input_check_plausible(HN_INPUT_TIME, t_ms, where, i + 1, t_ms, "the time"));
        HN_TRY(hn_input_check_plausible(HN_INPUT_SLED_AX, a, where, i + 1, t_ms,
                                        "the sled acceleration"));
    }
    return HN_OK;
}

/* The sled channel from t = 0 (pre-trigger samples dropped; a first sample
 * after 0 refused), SI, on its own sampling. */
static hn_status pulse_of_channel(const hn_mme_channel *c, hn_pulse *p)
{
    double i0 = -c->t0_s / c->dt_s;
    long k0 = lround(ceil(i0 - 1e-6));
    if (c->t0_s > 1e-9 || (size_t)k0 + 2 > c->n)
        return hn_error(HN_ERR_INVALID,
                        "%s: channel %s: expected samples from the onset (time 0) on, at least "
                        "two; its first is at %g s, %zu samples every %g s",
                        c->path, c->code, c->t0_s, c->n, c->dt_s);
    size_t n = c->n - (size_t)k0;
    int at0 = fabs(i0 - (double)k0) < 1e-6; /* a sample at t = 0 */
    HN_TRY(table_alloc(p, at0 ? n : n + 1, c->path));
    size_t j = 0;
    if (!at0) { /* a(0) between the samples around 0 */
        double w = (double)k0 - i0, a1 = c->v[k0] * c->si_factor, a0 = c->v[k0 - 1] * c->si_factor;
        p->t[j] = 0.0;
        p->a[j++] = a1 + w * (a0 - a1);
    }
    for (size_t i = 0; i < n; i++, j++) {
        p->t[j] = c->t0_s + (double)((size_t)k0 + i) * c->dt_s;
        p->a[j] = c->v[(size_t)k0 + i] * c->si_factor;
    }
    p->t[0] = 0.0;
    return HN_OK;
}

static void table_finish(hn_pulse *p)
{
    integrate_table(p);
    p->shape = HN_PULSE_TABLE;
    p->duration_s = p->t[p->n - 1];
    p->peak_mps2 = hn_pulse_peak(p);
    p->delta_v_mps = p->v[p->n - 1];
    p->gate_dv_mps[0] = p->gate_dv_mps[1] = NAN;
    p->gate_peak_mps2[0] = p->gate_peak_mps2[1] = NAN;
    snprintf(p->name, sizeof p->name, "measured");
}

/* 1: s ends in suffix (and has more before it). */
static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a > b && memcmp(s + (a - b), suffix, b) == 0;
}

/* 1: spec names an ISO-MME test (a folder, or a file ending in .mme). */
static int is_mme(const char *spec)
{
    size_t n = strlen(spec);
    struct stat st;
    return (n > 4 && strcasecmp(spec + n - 4, ".mme") == 0) ||
           (stat(spec, &st) == 0 && S_ISDIR(st.st_mode));
}

hn_status hn_pulse_from_mme(const char *path, hn_pulse *p)
{
    memset(p, 0, sizeof *p);
    char mme[PATH_MAX];
    size_t n = strlen(path);
    if (n > 4 && strcasecmp(path + n - 4, ".mme") == 0)
        snprintf(mme, sizeof mme, "%s", path);
    else
        HN_TRY(hn_mme_find_test_file(path, mme, sizeof mme));
    snprintf(p->path, sizeof p->path, "%s", mme);
    hn_mme_test *t = NULL;
    HN_TRY(hn_mme_read(mme, &t));
    const hn_mme_channel *c = NULL;
    hn_status st = sled_channel(t, &c);
    if (st == HN_OK)
        st = pulse_of_channel(c, p);
    if (st == HN_OK)
        st = channel_plausible(c);
    if (st == HN_OK) {
        table_finish(p);
        /* a test whose Title or Comments say synthetic is (it was "measured",
         * though import-mme's CSV of it said SYNTHETIC) */
        const char *title = hn_mme_fields_get(&t->fields, "Title"),
                   *comments = hn_mme_fields_get(&t->fields, "Comments");
        p->synthetic = hn_text_says_synthetic(title) || hn_text_says_synthetic(comments);
        if (p->synthetic)
            snprintf(p->name, sizeof p->name, "synthetic");
        snprintf(p->protocol, sizeof p->protocol,
                 "sled acceleration %s (%.80s, %.16s) of ISO-MME test %.300s%s", c->code,
                 c->name ? c->name : "", c->unit ? c->unit : "", mme,
                 p->synthetic ? " (SYNTHETIC: its Title or Comments say so; not measured)" : "");
    }
    hn_mme_free(t);
    if (st != HN_OK)
        hn_pulse_free(p);
    return st;
}

hn_status hn_pulse_open(const char *spec, const char *models_dir, hn_pulse *p)
{
    static const char *const named[][2] = {{"low", "euroncap_low"},
                                           {"medium", "euroncap_medium"},
                                           {"high", "euroncap_high"},
                                           {"volunteer2021", "volunteer2021"}};
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
        if (strcmp(spec, named[i][0]) == 0) {
            char path[PATH_MAX];
            snprintf(path, sizeof path, "%s/pulses/%s.yaml", models_dir, named[i][1]);
            return hn_pulse_load(path, p);
        }
    if (ends_with(spec, ".yaml") || ends_with(spec, ".yml")) /* .yml was read as a CSV */
        return hn_pulse_load(spec, p);
    if (is_mme(spec))
        return hn_pulse_from_mme(spec, p);
    struct stat sb;
    if (!strchr(spec, '/') && !strchr(spec, '.') && stat(spec, &sb) != 0) /* a mistyped name */
        return hn_error(HN_ERR_IO,
                        "'%s': not a pulse name (low, medium, high, volunteer2021), nor a "
                        "pulse file, an input CSV or an ISO-MME test",
                        spec);
    return hn_pulse_from_csv(spec, p);
}

/* The closed forms: sin² (mujoco's sled_pulse.h as well) and the trapezoid. */
static void eval_sin2(const hn_pulse *p, double t, double *a, double *v, double *x)
{
    const double A = p->peak_mps2, T = p->duration_s, w = 2.0 * HN_PI / T;
    double tc = t < T ? t : T, s = sin(HN_PI * tc / T);
    *a = t < T ? A * s * s : 0.0;
    *v = A * (tc / 2.0 - sin(w * tc) / (2.0 * w));
    *x = A * (tc * tc / 4.0 + (cos(w * tc) - 1.0) / (2.0 * w * w)) + *v * (t - tc);
}

/* A piecewise-linear a through (t_k, a_k): segment by segment, exactly. */
static void eval_linear(const double *tk, const double *ak, size_t n, double t, double *a,
                        double *v, double *x)
{
    double vv = 0.0, xx = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double h = tk[i + 1] - tk[i], tau = fmin(t - tk[i], h), j = (ak[i + 1] - ak[i]) / h;
        if (t < tk[i + 1]) {
            *a = ak[i] + j * tau;
            *v = vv + ak[i] * tau + j * tau * tau / 2.0;
            *x = xx + vv * tau + ak[i] * tau * tau / 2.0 + j * tau * tau * tau / 6.0;
            return;
        }
        xx += vv * h + ak[i] * h * h / 2.0 + j * h * h * h / 6.0;
        vv += ak[i] * h + j * h * h / 2.0;
    }
    *a = 0.0; /* after the last sample: coasting */
    *v = vv;
    *x = xx + vv * (t - tk[n - 1]);
}

/* A table: its segment by bisection, from the integrals stored at its samples. */
static void eval_table(const hn_pulse *p, double t, double *a, double *v, double *x)
{
    size_t n = p->n;
    if (t >= p->t[n - 1]) { /* its last sample, then nothing measured (hn_pulse_check) */
        *a = t > p->t[n - 1] ? 0.0 : p->a[n - 1];
        *v = p->v[n - 1];
        *x = p->x[n - 1] + p->v[n - 1] * (t - p->t[n - 1]);
        return;
    }
    size_t lo = 0, hi = n - 1; /* t[lo] <= t < t[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        *(t < p->t[mid] ? &hi : &lo) = mid;
    }
    double tau = t - p->t[lo], j = (p->a[hi] - p->a[lo]) / (p->t[hi] - p->t[lo]);
    *a = p->a[lo] + j * tau;
    *v = p->v[lo] + p->a[lo] * tau + j * tau * tau / 2.0;
    *x = p->x[lo] + p->v[lo] * tau + p->a[lo] * tau * tau / 2.0 + j * tau * tau * tau / 6.0;
}

void hn_pulse_eval(const hn_pulse *p, double t, double *a, double *v, double *x)
{
    double aa = 0.0, vv = 0.0, xx = 0.0;
    if (t > 0.0) {
        if (p->shape == HN_PULSE_SIN2) {
            eval_sin2(p, t, &aa, &vv, &xx);
        } else if (p->shape == HN_PULSE_TRAPEZOID) {
            const double T = p->duration_s, A = p->peak_mps2;
            const double tk[4] = {0.0, p->rise_s, T - p->fall_s, T}, ak[4] = {0.0, A, A, 0.0};
            eval_linear(tk, ak, 4, t, &aa, &vv, &xx);
        } else {
            eval_table(p, t, &aa, &vv, &xx);
        }
    }
    if (a)
        *a = aa;
    if (v)
        *v = vv;
    if (x)
        *x = xx;
}

double hn_pulse_end(const hn_pulse *p) { return p->duration_s; }

hn_status hn_pulse_check(const hn_pulse *p, double run_s)
{
    if (p->shape == HN_PULSE_TABLE && run_s > p->duration_s + 1e-9)
        return hn_error(HN_ERR_INVALID,
                        "%s: the sled acceleration ends at %.1f ms, before the run's %g ms "
                        "(--duration-ms): shorten the run or extend the pulse (after its last "
                        "sample it would be taken as 0)",
                        p->path, p->duration_s * 1e3, run_s * 1e3);
    double dv, peak = hn_pulse_peak(p), kmh = 3.6, g = HN_G0, dv_run;
    hn_pulse_eval(p, p->duration_s, NULL, &dv, NULL);
    hn_pulse_eval(p, fmin(run_s, p->duration_s), NULL, &dv_run, NULL);
    if (!(dv_run > 0.0)) /* it ran backwards, a very good seat, in silence */
        return hn_error(HN_ERR_INVALID,
                        "%s: the sled's velocity change over the run is %.2f km/h: a rear "
                        "impact's pulse accelerates the sled forward (x forward, SAE J211: "
                        "positive values), so its velocity change is > 0; a pulse of the other "
                        "sign (a sled braking, or one recorded in other axes) would run the test "
                        "backwards: negate it",
                        p->path, dv_run * kmh);
    const double *gd = p->gate_dv_mps, *gp = p->gate_peak_mps2;
    if (!isnan(gd[0]) && !(dv >= gd[0] - 1e-9 && dv <= gd[1] + 1e-9))
        return hn_error(HN_ERR_INVALID,
                        "%s: its velocity change %.2f km/h is outside its gate [%g, %g] km/h "
                        "(gate_delta_v_kmh): not the test it names",
                        p->path, dv * kmh, gd[0] * kmh, gd[1] * kmh);
    if (!isnan(gp[0]) && !(peak >= gp[0] - 1e-9 && peak <= gp[1] + 1e-9))
        return hn_error(HN_ERR_INVALID,
                        "%s: its peak %.2f g is outside its gate [%g, %g] g (gate_peak_g): not "
                        "the test it names",
                        p->path, peak / g, gp[0] / g, gp[1] / g);
    return HN_OK;
}

const char *hn_pulse_summary(const hn_pulse *p, char *buf, size_t len)
{
    double dv;
    hn_pulse_eval(p, p->duration_s, NULL, &dv, NULL);
    snprintf(buf, len, "Δv %.2f km/h, peak %.2f g, %.1f ms", dv * 3.6, hn_pulse_peak(p) / HN_G0,
             p->duration_s * 1e3);
    return buf;
}

double hn_pulse_peak(const hn_pulse *p)
{
    if (p->shape != HN_PULSE_TABLE)
        return p->peak_mps2;
    double m = 0.0;
    for (size_t i = 0; i < p->n; i++)
        m = fmax(m, p->a[i]);
    return m;
}
