/*
 * headneck_plugin.c - the C ABI (headneck_plugin.h) on the model layer's
 * stepper (model/neck.h): the lifecycle checks, the per-neck messages, the
 * conversion of statuses and structs. No physics here.
 */
#include "headneck_plugin.h"
#include "headneck_plugin_internal.h"
#include "headneck.h"
#include "model/neck.h"
#include "model/restraint.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(HNP_MAX_JOINTS == HN_MAX_BODIES, "the ABI's joint arrays hold every joint");
_Static_assert(sizeof(hnp_t1) == sizeof(hn_neck_t1), "hnp_t1 and hn_neck_t1 have one layout");
/* the header's limits are the stepper's */
_Static_assert(HNP_MIN_STEP_S == HN_NECK_MIN_STEP_S && HNP_MAX_STEP_S == HN_NECK_MAX_STEP_S &&
                   HNP_STEP_REL_TOL == HN_NECK_STEP_REL_TOL && HNP_MAX_TIME_S == HN_NECK_MAX_TIME_S,
               "step and time limits");
_Static_assert(HNP_MAX_T1_POSITION_M == HN_NECK_MAX_T1_POSITION_M &&
                   HNP_MAX_T1_PITCH_RAD == HN_NECK_MAX_T1_PITCH_RAD &&
                   HNP_MAX_T1_SPEED_MPS == HN_NECK_MAX_T1_SPEED_MPS &&
                   HNP_MAX_T1_RATE_RADPS == HN_NECK_MAX_T1_RATE_RADPS &&
                   HNP_MAX_T1_ACCEL_MPS2 == HN_NECK_MAX_T1_ACCEL_MPS2 &&
                   HNP_MAX_T1_ALPHA_RADPS2 == HN_NECK_MAX_T1_ALPHA_RADPS2 &&
                   HNP_MAX_GRAVITY_MPS2 == HN_NECK_MAX_GRAVITY_MPS2,
               "T1 and gravity limits");
_Static_assert(HNP_INITIAL_JOINT_MARGIN_RAD == HN_NECK_INITIAL_JOINT_MARGIN_RAD &&
                   HNP_MAX_STIFFNESS_SCALE == HN_NECK_MAX_STIFFNESS_SCALE &&
                   HNP_MAX_DAMPING_FACTOR == HN_NECK_MAX_DAMPING_FACTOR,
               "option limits");
_Static_assert(HNP_MIN_BACKSET_MM == HN_HR_MIN_BACKSET_MM &&
                   HNP_MAX_BACKSET_MM == HN_HR_MAX_BACKSET_MM &&
                   HNP_MAX_HR_HEIGHT_MM == HN_HR_MAX_HEIGHT_MM &&
                   HNP_MAX_HEAD_FORCE_N == HN_NECK_MAX_HEAD_FORCE_N &&
                   HNP_MAX_HEAD_MOMENT_NM == HN_NECK_MAX_HEAD_MOMENT_NM,
               "head-restraint and head-load limits");

struct hnp_neck {
    hn_neck *neck;
    hn_model *own_model; /* created from a path */
    hn_loadcase *loadcase;
    char error[1024];
};

static _Thread_local char thread_error[1024];

static hnp_status status_of(hn_status st)
{
    switch (st) {
    case HN_OK: return HNP_OK;
    case HN_ERR_ARG: return HNP_ERR_ARGUMENT;
    case HN_ERR_SOLVER: return HNP_ERR_SOLVER;
    case HN_ERR_NOMEM: return HNP_ERR_MEMORY;
    default: return HNP_ERR_MODEL; /* file, value, posture */
    }
}

/* Record a failure on the neck (or the thread, if none) and return it. */
static hnp_status failf(hnp_neck *n, hnp_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static hnp_status failf(hnp_neck *n, hnp_status st, const char *fmt, ...)
{
    char message[sizeof thread_error]; /* a message may quote the last one */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    memcpy(thread_error, message, sizeof message);
    if (n)
        snprintf(n->error, sizeof n->error, "%s", thread_error);
    return st;
}

/* A library status, with the library's message after the name of the
 * public function called (the library's messages name no function). */
static hnp_status lib(hnp_neck *n, const char *fn, hn_status st)
{
    if (st == HN_OK)
        return HNP_OK;
    char why[sizeof thread_error];
    snprintf(why, sizeof why, "%s", hn_last_error());
    return failf(n, status_of(st), "%s: %s", fn, why);
}

#define NEED_NECK(n, fn)                                                                           \
    do {                                                                                           \
        if (!(n))                                                                                  \
            return failf(NULL, HNP_ERR_ARGUMENT, "%s: no neck (NULL)", fn);                        \
    } while (0)

#define BEFORE_START(n, fn)                                                                        \
    do {                                                                                           \
        NEED_NECK(n, fn);                                                                          \
        if (hn_neck_started((n)->neck))                                                            \
            return failf(n, HNP_ERR_ORDER, "%s: options are set before hnp_neck_start", fn);       \
    } while (0)

#define AFTER_START(n, fn)                                                                         \
    do {                                                                                           \
        NEED_NECK(n, fn);                                                                          \
        if (!hn_neck_started((n)->neck))                                                           \
            return failf(n, HNP_ERR_ORDER, "%s: the neck has not started (hnp_neck_start)", fn);   \
    } while (0)

/* ---- version, models, errors ------------------------------------------- */

int hnp_abi_version(void) { return HNP_ABI_VERSION; }
const char *hnp_library_version(void) { return hn_version(); }
const char *hnp_last_error(void) { return thread_error; }

hnp_status hnp_model_load(const char *path, hn_model **out)
{
    if (!out)
        return failf(NULL, HNP_ERR_ARGUMENT, "hnp_model_load: no place for the model (NULL)");
    *out = NULL;
    if (!path)
        return failf(NULL, HNP_ERR_ARGUMENT, "hnp_model_load: no path (NULL)");
    return lib(NULL, "hnp_model_load", hn_model_load(path, out));
}

void hnp_model_free(hn_model *model) { hn_model_free(model); }

/* ---- a neck -------------------------------------------------------------- */

static hnp_status create(const char *fn, const hn_model *model, hn_model *owned, int case_number,
                         hnp_neck **out)
{
    hnp_neck *n = calloc(1, sizeof *n);
    if (!n) {
        hn_model_free(owned);
        return failf(NULL, HNP_ERR_MEMORY, "%s: out of memory", fn);
    }
    hn_status st = hn_neck_create(model, case_number, &n->neck);
    if (st != HN_OK) {
        hnp_status s = lib(NULL, fn, st);
        if (!hn_model_has_case(model, case_number))
            s = HNP_ERR_MODEL; /* as documented: the number may be another model's case */
        hn_model_free(owned);
        free(n);
        return s;
    }
    n->own_model = owned;
    *out = n;
    return HNP_OK;
}

hnp_status hnp_neck_create(const char *model_path, int case_number, hnp_neck **out)
{
    if (!out)
        return failf(NULL, HNP_ERR_ARGUMENT, "hnp_neck_create: no place for the neck (NULL)");
    *out = NULL;
    if (!model_path)
        return failf(NULL, HNP_ERR_ARGUMENT, "hnp_neck_create: no model path (NULL)");
    hn_model *m = NULL;
    hn_status st = hn_model_load(model_path, &m);
    if (st != HN_OK)
        return lib(NULL, "hnp_neck_create", st);
    return create("hnp_neck_create", m, m, case_number, out);
}

hnp_status hnp_neck_create_shared(const hn_model *model, int case_number, hnp_neck **out)
{
    if (!out)
        return failf(NULL, HNP_ERR_ARGUMENT,
                     "hnp_neck_create_shared: no place for the neck (NULL)");
    *out = NULL;
    if (!model)
        return failf(NULL, HNP_ERR_ARGUMENT, "hnp_neck_create_shared: no model (NULL)");
    return create("hnp_neck_create_shared", model, NULL, case_number, out);
}

void hnp_neck_free(hnp_neck *n)
{
    if (!n)
        return;
    hn_neck_free(n->neck);
    hn_loadcase_free(n->loadcase);
    hn_model_free(n->own_model);
    free(n);
}

const char *hnp_neck_error(const hnp_neck *n) { return n ? n->error : thread_error; }

/* ---- options ------------------------------------------------------------- */

hnp_status hnp_neck_set_stiffness_scale(hnp_neck *n, double scale)
{
    BEFORE_START(n, "hnp_neck_set_stiffness_scale");
    return lib(n, "hnp_neck_set_stiffness_scale", hn_neck_set_stiffness_scale(n->neck, scale));
}

hnp_status hnp_neck_set_damping_factor(hnp_neck *n, double factor)
{
    BEFORE_START(n, "hnp_neck_set_damping_factor");
    return lib(n, "hnp_neck_set_damping_factor", hn_neck_set_damping_factor(n->neck, factor));
}

hnp_status hnp_neck_set_passive(hnp_neck *n, int passive)
{
    BEFORE_START(n, "hnp_neck_set_passive");
    hn_status st = hn_neck_set_passive(n->neck, passive);
    if (st == HN_OK) /* the paper's model: no control */
        st = hn_neck_set_control(n->neck, HN_CONTROL_NONE);
    return lib(n, "hnp_neck_set_passive", st);
}

hnp_status hnp_neck_set_control(hnp_neck *n, const char *mode)
{
    BEFORE_START(n, "hnp_neck_set_control");
    if (!mode)
        return failf(n, HNP_ERR_ARGUMENT,
                     "hnp_neck_set_control: no mode (NULL; expected none, posture or "
                     "posture+reflex)");
    hn_control_mode m;
    hn_status st = hn_control_mode_parse(mode, &m);
    if (st == HN_OK)
        st = hn_neck_set_control(n->neck, m);
    return lib(n, "hnp_neck_set_control", st);
}

hnp_status hnp_neck_activation(const hnp_neck *n, double *a)
{
    hnp_neck *m = (hnp_neck *)n; /* only the message changes */
    AFTER_START(m, "hnp_neck_activation");
    if (!a)
        return failf(m, HNP_ERR_ARGUMENT, "hnp_neck_activation: no place for it (NULL)");
    hn_neck_output o;
    hn_status st = hn_neck_output_get(n->neck, &o);
    if (st == HN_OK)
        *a = o.activation;
    return lib(m, "hnp_neck_activation", st);
}

hnp_status hnp_neck_set_loadcase(hnp_neck *n, const char *path)
{
    BEFORE_START(n, "hnp_neck_set_loadcase");
    if (!path)
        return failf(n, HNP_ERR_ARGUMENT, "hnp_neck_set_loadcase: no path (NULL)");
    hn_loadcase *lc = NULL;
    hn_status st = hn_loadcase_load(path, &lc);
    if (st == HN_OK)
        st = hn_neck_set_loadcase(n->neck, lc);
    if (st != HN_OK) {
        hn_loadcase_free(lc);
        return lib(n, "hnp_neck_set_loadcase", st);
    }
    hn_loadcase_free(n->loadcase);
    n->loadcase = lc;
    return HNP_OK;
}

hnp_status hnp_neck_set_initial_joints(hnp_neck *n, const double *angle_rad, int count)
{
    BEFORE_START(n, "hnp_neck_set_initial_joints");
    int nj = hnp_neck_joint_count(n);
    if (angle_rad && count != nj)
        return failf(n, HNP_ERR_ARGUMENT,
                     "hnp_neck_set_initial_joints: %d angles given, the neck has %d joints", count,
                     nj);
    return lib(n, "hnp_neck_set_initial_joints",
               hn_neck_set_initial_joints(n->neck, angle_rad, NULL));
}

hnp_status hnp_neck_set_tolerances(hnp_neck *n, double rtol, double atol)
{
    BEFORE_START(n, "hnp_neck_set_tolerances");
    return lib(n, "hnp_neck_set_tolerances", hn_neck_set_tolerances(n->neck, rtol, atol));
}

int hnp_neck_joint_count(const hnp_neck *n)
{
    return n ? hn_model_joint_count(hn_neck_model(n->neck)) : 0;
}

const char *hnp_neck_joint_name(const hnp_neck *n, int joint)
{
    if (!n || joint < 0 || joint >= hnp_neck_joint_count(n))
        return NULL;
    return hn_model_joint_name(hn_neck_model(n->neck), joint);
}

hnp_status hnp_neck_initial_joints(hnp_neck *n, double *angle_rad, int count)
{
    NEED_NECK(n, "hnp_neck_initial_joints");
    if (!angle_rad)
        return failf(n, HNP_ERR_ARGUMENT, "hnp_neck_initial_joints: no array (NULL)");
    hn_status st = hn_neck_prepare(n->neck);
    if (st == HN_OK)
        st = hn_neck_initial_joints(n->neck, angle_rad, count);
    return lib(n, "hnp_neck_initial_joints", st);
}

hnp_status hnp_neck_static_load(hnp_neck *n, const double pose[3], const double g[2],
                                double load[3])
{
    NEED_NECK(n, "hnp_neck_static_load");
    if (!load)
        return failf(n, HNP_ERR_ARGUMENT, "hnp_neck_static_load: no place for the load (NULL)");
    return lib(n, "hnp_neck_static_load", hn_neck_static_load(n->neck, pose, g, load));
}

/* ---- running ------------------------------------------------------------- */

static void convert(const hn_neck_output *o, hnp_output *out)
{
    memset(out, 0, sizeof *out);
    out->t_s = o->t_s;
    memcpy(out->t1_load, o->t1_load, sizeof out->t1_load);
    out->head_pose[0] = o->head_cg_m[0];
    out->head_pose[1] = o->head_cg_m[1];
    out->head_pose[2] = o->head_angle_rad;
    out->head_rel_t1_flexion_rad = o->head_rel_t1_flexion_rad;
    memcpy(out->head_acc, o->head_cg_acc_mps2, sizeof out->head_acc);
    memcpy(out->oc_pos, o->oc_m, sizeof out->oc_pos);
    memcpy(out->oc_acc, o->oc_acc_mps2, sizeof out->oc_acc);
    memcpy(out->upper_neck, o->upper_neck, sizeof out->upper_neck);
    out->njoint = o->njoint;
    for (int j = 0; j < o->njoint; j++) {
        out->joint_angle_flexion_rad[j] = o->joint_angle_flexion_rad[j];
        out->joint_rate_flexion_radps[j] = o->joint_rate_flexion_radps[j];
        out->spring_flexion_Nm[j] = o->spring_flexion_Nm[j];
        out->damper_flexion_Nm[j] = o->damper_flexion_Nm[j];
    }
    out->energy_J = o->energy_J;
}

static hnp_status report(hnp_neck *n, const char *fn, hnp_output *out)
{
    if (!out)
        return HNP_OK;
    hn_neck_output o;
    hn_status st = hn_neck_output_get(n->neck, &o);
    if (st != HN_OK)
        return lib(n, fn, st);
    convert(&o, out);
    return HNP_OK;
}

hnp_status hnp_neck_start(hnp_neck *n, double t_s, const hnp_t1 *t1, const double g[2],
                          hnp_output *out)
{
    NEED_NECK(n, "hnp_neck_start");
    hn_status st = hn_neck_start(n->neck, t_s, (const hn_neck_t1 *)t1, g);
    if (st != HN_OK)
        return lib(n, "hnp_neck_start", st);
    return report(n, "hnp_neck_start", out);
}

hnp_status hnp_neck_step(hnp_neck *n, double t_end_s, const hnp_t1 *t1, const double g[2],
                         hnp_output *out)
{
    AFTER_START(n, "hnp_neck_step");
    hn_status st = hn_neck_step(n->neck, t_end_s, (const hn_neck_t1 *)t1, g);
    if (st != HN_OK)
        return lib(n, "hnp_neck_step", st);
    return report(n, "hnp_neck_step", out);
}

hnp_status hnp_neck_set_t1(hnp_neck *n, const hnp_t1 *t1)
{
    AFTER_START(n, "hnp_neck_set_t1");
    return lib(n, "hnp_neck_set_t1", hn_neck_set_t1(n->neck, (const hn_neck_t1 *)t1));
}

hnp_status hn_plugin_neck_set_inputs(hnp_neck *n, const hnp_t1 *t1, const double gravity[2],
                                     const double load[3])
{
    AFTER_START(n, "hn_plugin_neck_set_inputs");
    return lib(n, "hn_plugin_neck_set_inputs",
               hn_neck_set_inputs(n->neck, (const hn_neck_t1 *)t1, gravity, load));
}

hnp_status hnp_neck_output(const hnp_neck *n, hnp_output *out)
{
    hnp_neck *m = (hnp_neck *)n; /* only the message changes */
    AFTER_START(m, "hnp_neck_output");
    if (!out)
        return failf(m, HNP_ERR_ARGUMENT, "hnp_neck_output: no place for the output (NULL)");
    return report(m, "hnp_neck_output", out);
}

double hnp_neck_time(const hnp_neck *n)
{
    return n && hn_neck_started(n->neck) ? hn_neck_time(n->neck) : NAN;
}

/* ---- the head restraint and external loads ------------------------------ */

hnp_status hnp_neck_set_head_restraint(hnp_neck *n, const char *seat_path, double backset_mm,
                                       double height_mm)
{
    const char *fn = "hnp_neck_set_head_restraint";
    BEFORE_START(n, fn);
    hn_head_restraint hr;
    hn_hr_params p;
    hn_status st = hn_head_restraint_check_placement(backset_mm, height_mm);
    if (st == HN_OK && seat_path)
        st = hn_head_restraint_load(seat_path, &hr);
    else if (st == HN_OK)
        hn_head_restraint_defaults(&hr);
    if (st == HN_OK)
        st = hn_head_restraint_params(&hr, hn_neck_model(n->neck), &p);
    if (st != HN_OK)
        return lib(n, fn, st);
    double b = isnan(backset_mm) ? hn_head_restraint_backset_m(&hr) : backset_mm * 1e-3;
    double h = isnan(height_mm) ? hn_head_restraint_height_m(&hr) : height_mm * 1e-3;
    return lib(n, fn, hn_neck_set_head_restraint(n->neck, &p, b, h));
}

hnp_status hnp_neck_set_restraint_motion(hnp_neck *n, const double pose[3], const double vel[3])
{
    NEED_NECK(n, "hnp_neck_set_restraint_motion");
    return lib(n, "hnp_neck_set_restraint_motion",
               hn_neck_set_restraint_motion(n->neck, pose, vel));
}

hnp_status hnp_neck_set_head_load(hnp_neck *n, const double load[3])
{
    NEED_NECK(n, "hnp_neck_set_head_load");
    return lib(n, "hnp_neck_set_head_load", hn_neck_set_head_load(n->neck, load));
}

hnp_status hnp_neck_contact(const hnp_neck *n, hnp_contact *out)
{
    hnp_neck *m = (hnp_neck *)n; /* only the message changes */
    AFTER_START(m, "hnp_neck_contact");
    if (!out)
        return failf(m, HNP_ERR_ARGUMENT, "hnp_neck_contact: no place for the contact (NULL)");
    hn_neck_contact c;
    hn_status st = hn_neck_contact_get(n->neck, &c);
    if (st != HN_OK)
        return lib(m, "hnp_neck_contact", st);
    memset(out, 0, sizeof *out);
    out->in_contact = c.in_contact;
    for (int k = 0; k < 3; k++) {
        out->force_head[k] = c.force_head[k];
        out->reaction[k] = c.reaction[k];
    }
    out->deflection_m = c.deflection_m;
    out->t_hrc_start_s = c.t_hrc_start_s;
    out->t_hrc_end_s = c.t_hrc_end_s;
    return HNP_OK;
}

/* ---- state ---------------------------------------------------------------- */

size_t hnp_neck_state_size(const hnp_neck *n) { return n ? hn_neck_state_size(n->neck) : 0; }

hnp_status hnp_neck_save_state(const hnp_neck *n, void *buf, size_t size)
{
    hnp_neck *m = (hnp_neck *)n;
    AFTER_START(m, "hnp_neck_save_state");
    return lib(m, "hnp_neck_save_state", hn_neck_state_save(n->neck, buf, size));
}

hnp_status hnp_neck_restore_state(hnp_neck *n, const void *buf, size_t size)
{
    NEED_NECK(n, "hnp_neck_restore_state");
    return lib(n, "hnp_neck_restore_state", hn_neck_state_restore(n->neck, buf, size));
}

hnp_status hnp_neck_counts(const hnp_neck *n, long *steps, long *solver_steps, long *rhs_evals)
{
    hnp_neck *m = (hnp_neck *)n;
    NEED_NECK(m, "hnp_neck_counts");
    hn_neck_stats s;
    hn_neck_stats_get(n->neck, &s);
    if (steps)
        *steps = s.steps;
    if (solver_steps)
        *solver_steps = s.ode_steps;
    if (rhs_evals)
        *rhs_evals = s.rhs_evals;
    return HNP_OK;
}

hnp_status hnp_neck_restart(hnp_neck *n)
{
    NEED_NECK(n, "hnp_neck_restart");
    hn_neck_restart(n->neck);
    return HNP_OK;
}
