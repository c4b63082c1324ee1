/*
 * at_rest.c - the active neck at rest (at_rest.h; docs/model.md §17.6): the
 * head and neck stepped with T1 still, and the figures of the run against
 * the weight of head and neck.
 */
#include "studies/at_rest.h"

#include "model/neck.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

hn_status hn_at_rest_static_parts(const hn_model *m, double *mass_kg, double *g_mps2)
{
    if (!m || !mass_kg || !g_mps2)
        return hn_error(HN_ERR_ARG, "hn_at_rest_static_parts: NULL argument");
    *mass_kg = 0.0;
    for (int k = 0; k < hn_model_body_count(m); k++) {
        hn_body_info b;
        HN_TRY(hn_model_body(m, k, &b));
        *mass_kg += b.mass_kg;
    }
    *g_mps2 = hn_neck_model_gravity(m);
    return HN_OK;
}

double hn_at_rest_static_load_N(const hn_model *m)
{
    double mass, g;
    return m && hn_at_rest_static_parts(m, &mass, &g) == HN_OK ? mass * g : NAN;
}

hn_status hn_at_rest_figures_of(const hn_at_rest_trace *tr, double W, hn_at_rest_figures *f)
{
    if (!tr || !f || !tr->t_s || !tr->head_rel_t1_deg || !tr->t1_fx_N || !tr->t1_fz_N)
        return hn_error(HN_ERR_ARG, "hn_at_rest_figures_of: NULL argument");
    if (tr->n < 2 || !(W > 0.0))
        return hn_error(HN_ERR_ARG,
                        "at rest: %zu samples and a static load of %g N (expected >= 2 and > 0)",
                        tr->n, W);
    memset(f, 0, sizeof *f);
    const size_t e = tr->n - 1;
    f->duration_s = tr->t_s[e];
    for (size_t i = 0; i < tr->n; i++)
        f->max_change_deg = fmax(f->max_change_deg, fabs(tr->head_rel_t1_deg[i]));
    f->final_change_deg = tr->head_rel_t1_deg[e];
    f->static_N = W;
    f->final_load_N = -tr->t1_fz_N[e];
    f->final_load_pct = 100.0 * f->final_load_N / W;
    f->final_shear_pct = 100.0 * fabs(tr->t1_fx_N[e]) / W;
    f->angle_ok = f->max_change_deg < HN_AT_REST_MAX_CHANGE_DEG;
    f->load_ok = fabs(f->final_load_N - W) <= HN_AT_REST_LOAD_TOL * W;
    return HN_OK;
}

void hn_at_rest_trace_free(hn_at_rest_trace *tr)
{
    if (!tr)
        return;
    free(tr->t_s);
    free(tr->head_rel_t1_deg);
    free(tr->t1_fx_N);
    free(tr->t1_fz_N);
    memset(tr, 0, sizeof *tr);
}

static hn_status trace_alloc(hn_at_rest_trace *tr, size_t n, hn_control_mode mode)
{
    memset(tr, 0, sizeof *tr);
    tr->control = mode;
    tr->n = n;
    tr->t_s = calloc(n, sizeof(double));
    tr->head_rel_t1_deg = calloc(n, sizeof(double));
    tr->t1_fx_N = calloc(n, sizeof(double));
    tr->t1_fz_N = calloc(n, sizeof(double));
    if (!tr->t_s || !tr->head_rel_t1_deg || !tr->t1_fx_N || !tr->t1_fz_N) {
        hn_at_rest_trace_free(tr);
        return hn_error(HN_ERR_NOMEM, "at rest: out of memory");
    }
    return HN_OK;
}

/* T1 at t as the load case prescribes it; refused if it moves. */
static hn_status t1_at(const hn_model *m, const hn_loadcase *lc, const hn_input *in, double t,
                       hn_neck_t1 *t1)
{
    hn_prescribed_t1 p;
    hn_status st = hn_neck_prescribed_t1(m, lc, in, t, &p);
    if (st)
        return st;
    for (int k = 0; k < 3; k++)
        if (p.t1.vel[k] != 0.0 || p.t1.acc[k] != 0.0)
            return hn_error(HN_ERR_INVALID,
                            "load case %s: T1 moves at t = %.3f s (velocity %g, acceleration %g "
                            "in component %d); the at-rest run needs T1 still (e.g. "
                            "models/loadcases/at_rest.yaml)",
                            hn_loadcase_path(lc), t, p.t1.vel[k], p.t1.acc[k], k);
    *t1 = p.t1;
    return HN_OK;
}

/* The neck set up for the run; NULL (the error set) on failure. */
static hn_neck *make_neck(const hn_model *m, int case_number, const hn_loadcase *lc,
                          hn_control_mode mode)
{
    hn_neck *neck = NULL;
    hn_status st = hn_neck_create(m, case_number, &neck);
    if (st == HN_OK)
        st = hn_neck_set_loadcase(neck, lc);
    if (st == HN_OK)
        st = hn_neck_set_control(neck, mode);
    if (st != HN_OK) {
        hn_neck_free(neck);
        return NULL;
    }
    return neck;
}

static void record(hn_at_rest_trace *tr, size_t i, const hn_neck_output *o, double phi0)
{
    tr->t_s[i] = o->t_s;
    tr->head_rel_t1_deg[i] = -(o->head_rel_t1_flexion_rad - phi0) / HN_DEG; /* extension + */
    tr->t1_fx_N[i] = o->t1_load[0];
    tr->t1_fz_N[i] = o->t1_load[1];
}

static hn_status check_run(const hn_loadcase *lc, const hn_input *in, hn_control_mode mode,
                           double duration_s, double step_s, size_t *n)
{
    if (mode != HN_CONTROL_NONE && mode != HN_CONTROL_POSTURE && mode != HN_CONTROL_POSTURE_REFLEX)
        return hn_error(HN_ERR_ARG, "at rest: name the control mode (none, posture or "
                                    "posture+reflex)");
    if (!(step_s >= HN_NECK_MIN_STEP_S && step_s <= HN_NECK_MAX_STEP_S) ||
        !(duration_s >= step_s && duration_s <= 3600.0))
        return hn_error(HN_ERR_ARG,
                        "at rest: a step of %g s over %g s (expected a step of %g .. %g s and "
                        "a duration of one step .. 3600 s)",
                        step_s, duration_s, HN_NECK_MIN_STEP_S, HN_NECK_MAX_STEP_S);
    if (hn_input_duration_s(in) < duration_s - 1e-9)
        return hn_error(
            HN_ERR_INVALID, "load case %s: its input %s covers %g s, the at-rest run %g s",
            hn_loadcase_path(lc), hn_input_path(in), hn_input_duration_s(in), duration_s);
    *n = (size_t)lround(duration_s / step_s) + 1;
    return HN_OK;
}

hn_status hn_at_rest_run(const hn_model *m, int case_number, const hn_loadcase *lc,
                         hn_control_mode mode, double duration_s, double step_s,
                         hn_at_rest_trace *tr)
{
    if (!m || !lc || !tr)
        return hn_error(HN_ERR_ARG, "hn_at_rest_run: NULL argument");
    memset(tr, 0, sizeof *tr);
    hn_input *in = NULL;
    hn_status st = hn_input_load(hn_loadcase_input_path(lc), &in);
    size_t n = 0;
    if (st || (st = check_run(lc, in, mode, duration_s, step_s, &n))) {
        hn_input_free(in);
        return st;
    }
    hn_neck *neck = make_neck(m, case_number, lc, mode);
    const double g[2] = {0.0, -hn_neck_model_gravity(m)};
    hn_neck_t1 t1;
    hn_neck_output o;
    double phi0 = 0.0;
    if (!neck)
        st = HN_ERR_INVALID; /* the neck's message stands */
    if (st == HN_OK && (st = trace_alloc(tr, n, mode)) == HN_OK &&
        (st = t1_at(m, lc, in, 0.0, &t1)) == HN_OK &&
        (st = hn_neck_start(neck, 0.0, &t1, g)) == HN_OK &&
        (st = hn_neck_output_get(neck, &o)) == HN_OK) {
        phi0 = o.head_rel_t1_flexion_rad;
        record(tr, 0, &o, phi0);
    }
    for (size_t i = 1; st == HN_OK && i < n; i++) {
        double t = (double)i * step_s;
        if ((st = t1_at(m, lc, in, t, &t1)) == HN_OK &&
            (st = hn_neck_step(neck, t, &t1, g)) == HN_OK &&
            (st = hn_neck_output_get(neck, &o)) == HN_OK)
            record(tr, i, &o, phi0);
    }
    hn_neck_free(neck);
    hn_input_free(in);
    if (st)
        hn_at_rest_trace_free(tr);
    return st;
}
