/*
 * seat_run.c - one seat test (seat_run.h): the neck as the seat host's
 * callback, the settling and the pulse, the records, the criteria.
 */
#include "seat_run.h"
#include "mujoco_host.h"

#include "base/base.h"
#include "io/json.h"
#include "model/restraint.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DEG (M_PI / 180.0)

void hn_seatrun_defaults(hn_seatrun_opts *o)
{
    *o = (hn_seatrun_opts){.settle_ms = 3000,
                           .duration_ms = 300,
                           .dt_ms = 0.1,
                           .settle_dt_ms = HN_SEATRUN_SETTLE_DT_MS,
                           .backset_mm = NAN,
                           .hr_height_mm = NAN,
                           .seatback_stiffness_scale = 1.0,
                           .live_from_ms = NAN,
                           .case_number = 3};
}

double hn_seatrun_snap_time_ms(int k) { return 50.0 * k; }

/* The neck as the host's callback. Before t = 0, while the body settles:
 * live with postural control (the settling neck, `posture`, no reflex, no
 * restraint) when the model has a control block, else rigid (its static
 * load). At t = 0 the pulse's neck starts from the settling neck's joint
 * angles then (docs/model.md §19.4): its controller holds that posture, its
 * reflex looks for T1's onset from t = 0 on and its restraint is placed on
 * the head at t = 0. */
typedef struct neck_ctx {
    hn_model *model;
    hnp_neck *neck;
    hnp_neck *settle_neck; /* NULL: rigid while settling (or settled already) */
    int live_settle;       /* 1: the neck settled live (settle_out its posture at t = 0) */
    double live_from_s;    /* the settling neck runs from here (rigid before) */
    int settle_started;
    /* the settling neck's T1 as last handed over (hn_mjhost_smooth_pose):
     * smooth 0: MuJoCo's pose as it is (hn_seatrun_opts.settle_t1_as_given) */
    int smooth;
    double t1_t, t1_pose[3], t1_vel[3], t1_acc[3];
    hnp_output settle_out;
    int rest_ref_set;
    double rest_ref_rad;    /* the settling head angle rel. T1 at the window's start */
    double rest_from_s;     /* that start: the window's, or where the neck went live */
    double rest_drift_rad;  /* its largest change since */
    double rest_rate_radps; /* the settling neck's largest joint rate at t = 0 */
    hn_seathost *host;      /* for the seatback's motion (the head restraint's) */
    int restraint;          /* 1: the neck has a head restraint */
    double seatback0;       /* the recliner's angle at the neck's start */
    hnp_contact contact;    /* after the latest step */
    int started, failed;
    char error[1200];
    hnp_output out;
    double rel0_rad;
    double cpu_s;          /* the neck's CPU time after the onset */
    char control_text[64]; /* the pulse neck's control, as the run text says it */
    int reflex;            /* 1: the pulse neck's control is posture+reflex */
    /* the reflex's onset as the pulse's neck sees it, found again beside it
     * (the library's controller fed the same T1 samples), and the sled */
    hn_controller *onset;
    int onset_seen;
    double onset_threshold_mps2;
    const hn_pulse *pulse;
    double t1_accel_origin_m[2]; /* the model's T1 accelerometer origin, T1's frame */
    double dt_ms;                /* the coupling step (the pulse's), for its messages */
} neck_ctx;

/* NIC's accelerations as simulate takes them (docs/model.md §10.1, §19.5):
 * the T1 accelerometer origin's along T1's own x axis and the head CG's
 * along the head's own x axis, body-fixed like a dummy's sensors (the seat
 * test took both along the world's x, about 10 % off NIC_max). */
static double t1_ax_t1(const hn_seathost_sample *s, const neck_ctx *n)
{
    double a[2];
    hn_mjhost_point_acc(s->t1_pose, s->t1_vel, s->t1_acc, n->t1_accel_origin_m, a);
    return hn_mjhost_along_x(a, s->t1_pose[2]);
}

static double head_ax_head(const neck_ctx *n)
{
    return hn_mjhost_along_x(n->out.head_acc, n->out.head_pose[2]);
}

/* The restraint moves with the seatback: its frame at the recliner axis,
 * turned as the recliner turns from the neck's start. */
static hnp_status restraint_motion(neck_ctx *c)
{
    if (!c->restraint)
        return HNP_OK;
    double pose[3], vel[3];
    hn_seathost_seatback(c->host, pose, vel);
    if (!c->started)
        c->seatback0 = pose[2];
    pose[2] -= c->seatback0;
    return hnp_neck_set_restraint_motion(c->neck, pose, vel);
}

/* The head's load on the restraint goes onto the seatback over the next step. */
static hnp_status restraint_reaction(neck_ctx *c)
{
    hnp_status st = hnp_neck_contact(c->neck, &c->contact);
    if (st == HNP_OK)
        hn_seathost_set_seatback_load(c->host, c->contact.reaction);
    return st;
}

/* The model's reflex onset threshold as its file writes it ("?" if absent). */
static const char *onset_threshold_text(const hn_model *m)
{
    for (int i = 0; i < hn_model_param_count(m); i++) {
        hn_param_info p;
        if (hn_model_param(m, i, &p) == HN_OK && !strcmp(p.name, "control.onset_threshold_mps2"))
            return p.value;
    }
    return "?";
}

/* 1 if the reflex's onset, seen at this step (T1's acceleration a reaching
 * the threshold, as the neck's controller judges it), is not the pulse's:
 * the sled's own acceleration there (*sled) is still below the threshold,
 * so T1's comes from the settling's motion (a body not at rest) or a head
 * restraint pressed onto the head at t = 0, and the reflex would fire
 * from it, against docs/model.md §19.4. */
static int onset_not_from_pulse(neck_ctx *c, double t, const double acc[3], double *a, double *sled)
{
    if (!c->onset || c->onset_seen)
        return 0;
    *a = hypot(acc[0], acc[1]);
    if (hn_controller_t1_acceleration(c->onset, t, *a) != HN_OK ||
        !isfinite(hn_controller_reflex_start(c->onset)))
        return 0;
    c->onset_seen = 1;
    double v, x;
    hn_pulse_eval(c->pulse, t, sled, &v, &x);
    return fabs(*sled) < c->onset_threshold_mps2;
}

static hnp_status neck_pulse_step(neck_ctx *c, double t, const double pose[3], const double vel[3],
                                  const double acc[3], const double gravity[2])
{
    clock_t c0 = clock();
    double a, sled;
    if (onset_not_from_pulse(c, t, acc, &a, &sled)) {
        snprintf(c->error, sizeof c->error,
                 "the reflex's onset at %.1f ms is not the pulse's: T1 accelerates at %.3g "
                 "m/s^2, at or above the onset threshold (%s m/s^2), while the sled's "
                 "acceleration is %.3g m/s^2, below it; the settling's motion (the body not at "
                 "rest: settle longer, --settle-ms, 3000 ms by default) or a head restraint "
                 "pressed onto the head at t = 0 (a backset below 0) would fire the reflex "
                 "(docs/model.md §19.4); or run control posture",
                 t * 1e3, a, onset_threshold_text(c->model), sled);
        return HNP_ERR_ARGUMENT;
    }
    hnp_t1 t1;
    memcpy(t1.pose, pose, sizeof t1.pose);
    memcpy(t1.vel, vel, sizeof t1.vel);
    memcpy(t1.acc, acc, sizeof t1.acc);
    hnp_status st = restraint_motion(c);
    if (st == HNP_OK)
        st = c->started ? hnp_neck_step(c->neck, t, &t1, gravity, &c->out)
                        : hnp_neck_start(c->neck, t, &t1, gravity, &c->out);
    if (st == HNP_OK && c->restraint)
        st = restraint_reaction(c);
    if (st == HNP_OK && !c->started)
        c->rel0_rad = c->out.head_rel_t1_flexion_rad;
    c->started = c->started || st == HNP_OK;
    c->cpu_s += (double)(clock() - c0) / CLOCKS_PER_SEC;
    return st;
}

/* The settling neck over the last HN_SEATRUN_REST_WINDOW_S before t = 0:
 * its head angle's largest change and, at t = 0, its joint rates. */
static void settle_track(neck_ctx *c, double t)
{
    const hnp_output *q = &c->settle_out;
    if (t < -HN_SEATRUN_REST_WINDOW_S - 1e-9 || !c->rest_ref_set) {
        /* before the window, or the window's start if the neck went live in it */
        c->rest_ref_rad = q->head_rel_t1_flexion_rad;
        c->rest_from_s = t;
        c->rest_drift_rad = 0.0;
        c->rest_ref_set = 1;
        if (t < -HN_SEATRUN_REST_WINDOW_S - 1e-9)
            return;
    }
    c->rest_drift_rad = fmax(c->rest_drift_rad, fabs(q->head_rel_t1_flexion_rad - c->rest_ref_rad));
    c->rest_rate_radps = 0.0;
    for (int j = 0; j < q->njoint; j++)
        c->rest_rate_radps = fmax(c->rest_rate_radps, fabs(q->joint_rate_flexion_radps[j]));
}

/* The settling neck's T1: MuJoCo's velocity and acceleration, and the pose
 * by the smooth increment from the last one handed over (within about
 * h |Δv| / 2 of MuJoCo's, whose semi-implicit Euler positions would put an
 * in-step swing into the plugin's quintic join that CVODE then resolves:
 * docs/model.md §19.4). The pulse's neck takes MuJoCo's pose as it is. */
static hnp_status neck_settle_step(neck_ctx *c, double t, const double pose[3], const double vel[3],
                                   const double acc[3], const double gravity[2])
{
    hnp_t1 t1;
    if (c->smooth && c->settle_started) /* from the pose of its last step */
        hn_mjhost_smooth_pose(c->t1_pose, c->t1_vel, c->t1_acc, vel, acc, t - c->t1_t, t1.pose);
    else
        memcpy(t1.pose, pose, sizeof t1.pose);
    c->t1_t = t;
    memcpy(c->t1_pose, t1.pose, sizeof c->t1_pose);
    memcpy(c->t1_vel, vel, sizeof c->t1_vel);
    memcpy(c->t1_acc, acc, sizeof c->t1_acc);
    memcpy(t1.vel, vel, sizeof t1.vel);
    memcpy(t1.acc, acc, sizeof t1.acc);
    hnp_status st = c->settle_started
                      ? hnp_neck_step(c->settle_neck, t, &t1, gravity, &c->settle_out)
                      : hnp_neck_start(c->settle_neck, t, &t1, gravity, &c->settle_out);
    c->settle_started = c->settle_started || st == HNP_OK;
    if (st == HNP_OK)
        settle_track(c, t);
    return st;
}

/* t = 0: the settling neck, stepped to 0 (hn_seatrun_settle), hands its
 * posture over. */
static hnp_status hand_over(neck_ctx *c)
{
    return hnp_neck_set_initial_joints(c->neck, c->settle_out.joint_angle_flexion_rad,
                                       c->settle_out.njoint);
}

static void neck_fn(double t, const double pose[3], const double vel[3], const double acc[3],
                    const double gravity[2], double load[3], void *user)
{
    neck_ctx *c = user;
    load[0] = load[1] = load[2] = 0.0;
    if (c->failed)
        return;
    hnp_status st = HNP_OK;
    hnp_neck *which = c->neck;
    if (t < -1e-12 && c->settle_neck && t >= c->live_from_s - 1e-12) {
        which = c->settle_neck;
        st = neck_settle_step(c, t, pose, vel, acc, gravity);
        if (st == HNP_OK)
            memcpy(load, c->settle_out.t1_load, sizeof c->settle_out.t1_load);
    } else if (t < -1e-12) {
        st = hnp_neck_static_load(c->neck, pose, gravity, load);
    } else {
        if (!c->started && c->live_settle)
            st = hand_over(c);
        if (st == HNP_OK)
            st = neck_pulse_step(c, t, pose, vel, acc, gravity);
        if (st == HNP_OK)
            memcpy(load, c->out.t1_load, sizeof c->out.t1_load);
    }
    if (st != HNP_OK) {
        c->failed = 1;
        /* in the pulse T1 is the seated body's: the step may be what fails
         * (a 3x medium pulse failed at 0.1 ms and ran at 0.02; the message
         * spoke of T1's step ends alone) */
        char hint[240] = "";
        if (t >= -1e-12 && c->dt_ms > 0.02 + 1e-12) /* no hint at the step it names */
            snprintf(hint, sizeof hint,
                     "; here T1 moves with the seated body, which a severe pulse or a stiff "
                     "seat or restraint can move faster than the coupling step of %g ms "
                     "resolves: a smaller --dt-ms (e.g. 0.02) may run it",
                     c->dt_ms);
        if (!c->error[0])
            snprintf(c->error, sizeof c->error, "the %sneck at t = %.4f s: %s%s",
                     which == c->settle_neck ? "settling " : "", t, hnp_neck_error(which), hint);
    }
}

hn_control_mode hn_seatrun_control(const hn_model *m, const hn_seatrun_opts *o, char *text,
                                   size_t len)
{
    int block = hn_model_has_control(m);
    hn_control_mode mode = block ? hn_model_control_mode(m) : HN_CONTROL_NONE;
    if (o->control && !block && o->control_where_given && strcmp(o->control, "none") != 0)
        snprintf(text, len, "none (no control block)");
    else if (o->control)
        snprintf(text, len, "%s", o->control);
    else if (block) /* say which: a file's none does not hold the head */
        snprintf(text, len, "%s (the model file's)", hn_control_mode_name(mode));
    else
        snprintf(text, len, "none (no control block)");
    if (o->control && block && hn_control_mode_parse(o->control, &mode) != HN_OK)
        mode = HN_CONTROL_NONE;
    return mode;
}

int hn_seatrun_settles_live(const hn_model *m, const hn_seatrun_opts *o)
{
    return !o->rigid_settle && hn_model_has_control(m);
}

/* The settling neck: posture control, no reflex, no restraint. */
static int open_settle_neck(const hn_seatrun_opts *o, neck_ctx *nc, char *err, size_t len)
{
    if (!hn_seatrun_settles_live(nc->model, o)) {
        if (!isnan(o->live_from_ms)) { /* it was ignored without a word */
            snprintf(err, len,
                     "--live-from-ms %g: the neck is held rigid through the settling (%s), never "
                     "live",
                     o->live_from_ms,
                     o->rigid_settle ? "--rigid-settle" : "its model file has no control block");
            return 0;
        }
        return 1;
    }
    if (!(isnan(o->live_from_ms) ||
          (o->live_from_ms >= -o->settle_ms && o->live_from_ms <= -o->settle_dt_ms))) {
        snprintf(err, len, /* later than one step before 0 it was never live, said live */
                 "--live-from-ms %g: expected a time within the settling, from -%g ms (its "
                 "start, --settle-ms) to -%g ms (one settling step before 0)",
                 o->live_from_ms, o->settle_ms, o->settle_dt_ms);
        return 0;
    }
    if (hnp_neck_create_shared(nc->model, o->case_number, &nc->settle_neck) != HNP_OK ||
        hnp_neck_set_control(nc->settle_neck, "posture") != HNP_OK) {
        snprintf(err, len, "the settling neck: %s",
                 nc->settle_neck ? hnp_neck_error(nc->settle_neck) : hnp_last_error());
        return 0;
    }
    return 1;
}

/* The pulse neck's tolerances (hn_seatrun_opts.pulse_rtol). Its posture
 * stays the one found at the plugin's own, which the settling held (the
 * rigid neck's static load): taken first and given back. 1: done. */
static int pulse_tolerances(const hn_seatrun_opts *o, hnp_neck *neck)
{
    double f = o->dt_ms / HN_SEATRUN_PULSE_TOL_DT_MS, q[HN_MAX_BODIES];
    double rtol = o->pulse_rtol > 0.0 ? o->pulse_rtol : HN_SEATRUN_PULSE_RTOL * f;
    double atol = o->pulse_atol > 0.0 ? o->pulse_atol : HN_SEATRUN_PULSE_ATOL * f;
    int n = hnp_neck_joint_count(neck);
    return n > 0 && n <= HN_MAX_BODIES && hnp_neck_initial_joints(neck, q, n) == HNP_OK &&
           hnp_neck_set_tolerances(neck, rtol, atol) == HNP_OK &&
           hnp_neck_set_initial_joints(neck, q, n) == HNP_OK;
}

/* The neck, its control and its head restraint; with settle, the settling
 * neck too. */
static int open_neck(const hn_seatrun_opts *o, const char *model, int settle, neck_ctx *nc,
                     char *err, size_t len)
{
    if (hnp_abi_version() != HNP_ABI_VERSION || hnp_model_load(model, &nc->model) != HNP_OK ||
        hnp_neck_create_shared(nc->model, o->case_number, &nc->neck) != HNP_OK) {
        snprintf(err, len, "%s", nc->neck ? hnp_neck_error(nc->neck) : hnp_last_error());
        return 0;
    }
    if (hn_model_t1_accelerometer(nc->model, nc->t1_accel_origin_m) != HN_OK) {
        snprintf(err, len, "%s", hn_last_error());
        return 0;
    }
    int block = hn_model_has_control(nc->model);
    if (o->control && (block || !o->control_where_given || !strcmp(o->control, "none")) &&
        hnp_neck_set_control(nc->neck, o->control) != HNP_OK) {
        snprintf(err, len, "%s", hnp_neck_error(nc->neck));
        return 0;
    }
    nc->reflex = hn_seatrun_control(nc->model, o, nc->control_text, sizeof nc->control_text) ==
                 HN_CONTROL_POSTURE_REFLEX;
    if (!settle && nc->reflex) { /* the onset found again beside the neck's own */
        if (hn_controller_create(nc->model, HN_CONTROL_POSTURE_REFLEX, &nc->onset) != HN_OK) {
            snprintf(err, len, "%s", hn_last_error());
            return 0;
        }
        nc->onset_threshold_mps2 = strtod(onset_threshold_text(nc->model), NULL);
        nc->pulse = o->pulse;
    }
    if (!settle && !pulse_tolerances(o, nc->neck)) {
        snprintf(err, len, "%s", hnp_neck_error(nc->neck));
        return 0;
    }
    if (settle && !open_settle_neck(o, nc, err, len))
        return 0;
    if (o->no_restraint || !o->seat->has_head_restraint) {
        if (isfinite(o->backset_mm) || isfinite(o->hr_height_mm)) {
            if (o->no_restraint) /* it said the seat file had none */
                snprintf(err, len,
                         "--backset-mm, --hr-height-mm: no head restraint in this run "
                         "(--no-restraint)");
            else
                snprintf(err, len, "--backset-mm, --hr-height-mm: %s has no head restraint",
                         o->seat_path);
            return 0;
        }
        return 1;
    }
    if (hnp_neck_set_head_restraint(nc->neck, o->seat_path, o->backset_mm, o->hr_height_mm) !=
        HNP_OK) {
        snprintf(err, len, "%s", hnp_neck_error(nc->neck));
        return 0;
    }
    nc->restraint = 1;
    return 1;
}

static void sled_fn(double t, double *a, double *v, double *x, void *user)
{
    hn_pulse_eval(user, t, a, v, x);
}

static void write_header(FILE *fp, const hn_seatrun_opts *o, const char *model, int restraint)
{
    const hn_pulse *p = o->pulse;
    char rt[512];
    fprintf(fp, "# %s: body %s, seat %s, neck %s case %d\n", o->csv_title ? o->csv_title : "",
            o->body, o->seat_path, model, o->case_number);
    fprintf(fp, "# %s\n", hn_seatrun_restraint_text(o, restraint, rt, sizeof rt));
    fprintf(fp, "# pulse %s: %s%s\n", p->name, p->protocol,
            p->reconstructed ? " (RECONSTRUCTED: not the protocol's own curve)" : "");
    fprintf(fp, "# frame: world (docs/model.md §1 M), x forward, z up, pitch flexion +; the seat "
                "columns relative to the bight in the sled's axes; head_rel_t1_deg in the sled "
                "frame S (extension +, from t = 0); upper_neck_* SAE J211-1; t1_ax_mps2, "
                "t1_az_mps2 T1's centre's, t1_ax_t1_mps2 the T1 accelerometer origin's along "
                "T1's own x axis, head_ax_head_mps2 the head CG's along the head's own x axis "
                "(body-fixed, as NIC takes them: docs/model.md §10.1); gravity excluded\n");
    fprintf(fp, "time_ms,sled_ax_mps2,sled_vx_mps,t1_x_rel_sled_mm,t1_z_mm,t1_pitch_deg,"
                "t1_ax_mps2,t1_az_mps2,hpoint_x_mm,hpoint_z_mm,pelvis_pitch_deg,"
                "thorax_pitch_deg,seatback_deflection_deg,cushion_fx_N,cushion_fz_N,back_fx_N,"
                "back_fz_N,belt_N,neck_load_fx_N,neck_load_fz_N,neck_load_my_Nm,"
                "head_rel_t1_deg,upper_neck_fx_N,upper_neck_fz_N,upper_neck_my_Nm,"
                "head_x_rel_sled_mm,head_z_mm,head_ax_mps2,hr_contact,hr_fx_N,hr_fz_N,"
                "hr_deflection_mm,reflex_activation,head_pitch_deg,head_az_mps2,"
                "t1_ax_t1_mps2,head_ax_head_mps2\n");
}

static void write_row(FILE *fp, const hn_seathost_sample *s, const neck_ctx *n)
{
    const hnp_output *q = &n->out;
    fprintf(fp,
            "%.4f,%.6g,%.6g,%.5g,%.5g,%.5g,%.6g,%.6g,%.5g,%.5g,%.5g,%.5g,%.5g,%.6g,%.6g,%.6g,"
            "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.5g,%.6g",
            s->t_s * 1e3, s->sled_a_mps2, s->sled_v_mps, (s->t1_pose[0] - s->sled_x_m) * 1e3,
            s->t1_pose[1] * 1e3, s->t1_pose[2] / DEG, s->t1_acc[0], s->t1_acc[1],
            s->hpoint_seat[0] * 1e3, s->hpoint_seat[1] * 1e3, s->pelvis_pitch_rad / DEG,
            s->thorax_pitch_rad / DEG, s->seatback_deflection_rad / DEG, s->cushion_force[0],
            s->cushion_force[1], s->back_force[0], s->back_force[1], s->belt_tension_N,
            s->neck_load[0], s->neck_load[1], s->neck_load[2],
            -(q->head_rel_t1_flexion_rad - n->rel0_rad) / DEG, q->upper_neck[0], q->upper_neck[1],
            q->upper_neck[2], (q->head_pose[0] - s->sled_x_m) * 1e3, q->head_pose[1] * 1e3,
            q->head_acc[0]);
    double a = 0.0;
    if (hnp_neck_activation(n->neck, &a) != HNP_OK)
        a = NAN;
    fprintf(fp, ",%d,%.6g,%.6g,%.5g,%.6g,%.6g,%.6g,%.6g,%.6g\n", n->contact.in_contact,
            n->contact.force_head[0], n->contact.force_head[1], n->contact.deflection_m * 1e3, a,
            q->head_pose[2] / DEG, q->head_acc[1], t1_ax_t1(s, n), head_ax_head(n));
}

static int records_alloc(hn_seatrun_result *r, size_t cap)
{
    for (int k = 0; k < HN_SR_N; k++)
        if (!(r->x[k] = malloc(cap * sizeof(double))))
            return -1;
    return 0;
}

void hn_seatrun_free(hn_seatrun_result *r)
{
    for (int k = 0; k < HN_SR_N; k++) {
        free(r->x[k]);
        r->x[k] = NULL;
    }
}

static void record(hn_seatrun_result *r, size_t cap, const hn_seathost_sample *s, const neck_ctx *n)
{
    if (r->n == cap)
        return;
    const double v[HN_SR_N] = {
        t1_ax_t1(s, n),
        head_ax_head(n),
        n->out.upper_neck[0],
        n->out.upper_neck[1],
        n->out.upper_neck[2],
        -(n->out.head_rel_t1_flexion_rad - n->rel0_rad) / DEG,
        s->seatback_deflection_rad / DEG,
        n->contact.in_contact ? hypot(n->contact.force_head[0], n->contact.force_head[1]) : 0.0,
        n->out.head_pose[0] - s->sled_x_m};
    for (int k = 0; k < HN_SR_N; k++)
        r->x[k][r->n] = v[k];
    r->n++;
}

static void track(hn_seatrun_peaks *p, const hn_seathost_sample *s, const neck_ctx *n)
{
    double ext = -(n->out.head_rel_t1_flexion_rad - n->rel0_rad) / DEG;
    double t1_ax = t1_ax_t1(s, n);
    if (t1_ax > p->t1_ax)
        p->t1_ax = t1_ax, p->t1_ax_t = s->t_s;
    if (ext > p->ext)
        p->ext = ext, p->ext_t = s->t_s;
    p->fx_pos = fmax(p->fx_pos, n->out.upper_neck[0]);
    p->fx_neg = fmin(p->fx_neg, n->out.upper_neck[0]);
    if (n->out.upper_neck[1] > p->fz)
        p->fz = n->out.upper_neck[1], p->fz_t = s->t_s;
    if (s->seatback_deflection_rad > p->sb)
        p->sb = s->seatback_deflection_rad, p->sb_t = s->t_s;
    p->dv = s->sled_v_mps;
    p->hr_deflection_m = fmax(p->hr_deflection_m, n->contact.deflection_m);
    if (!p->pitch0_set)
        p->pitch0 = s->t1_pose[2], p->pitch0_set = 1, p->fold_t = NAN;
    if (isnan(p->fold_t) && s->t1_pose[2] - p->pitch0 > HN_SEATRUN_FOLD_DEG * DEG)
        p->fold_t = s->t_s;
}

/* The model file's head contour radius in m, NaN without one. */
static double contour_radius_m(const hn_model *m)
{
    double centre[2], r;
    if (hn_model_head_contour(m, centre, &r) == HN_OK)
        return r;
    hn_error_clear();
    return NAN;
}

/* A side view at the snapshot times. */
static void snapshot(hn_seatrun_result *r, hn_seathost *h, const hn_seathost_sample *s,
                     const neck_ctx *n, const hn_seat *seat)
{
    if (r->nsnap >= HN_SEATRUN_NSNAP || s->t_s * 1e3 < hn_seatrun_snap_time_ms(r->nsnap) - 1e-6)
        return;
    hn_seatrun_snap *p = &r->snap[r->nsnap++];
    double sb[3], v[3];
    hn_seathost_seatback(h, sb, v);
    p->t_ms = s->t_s * 1e3;
    p->hpoint[0] = s->hpoint_seat[0];
    p->hpoint[1] = s->hpoint_seat[1] + seat->bight_height_m;
    p->t1[0] = s->t1_pose[0] - s->sled_x_m;
    p->t1[1] = s->t1_pose[1];
    p->t1[2] = s->t1_pose[2];
    p->head[0] = n->out.head_pose[0] - s->sled_x_m;
    p->head[1] = n->out.head_pose[1];
    p->head[2] = n->out.head_pose[2];
    p->seatback[0] = sb[0] - s->sled_x_m;
    p->seatback[1] = sb[1];
    p->seatback[2] = sb[2];
    p->in_contact = n->contact.in_contact;
}

/* The body settled, at t = 0 (hn_seatrun_settle): the host stepped to 0
 * and its exchange up to the neck, the settling neck stepped to 0. */
struct hn_seatrun_settled {
    hn_seathost *h;
    hn_seathost_sample at0;     /* the exchange at t = 0 so far */
    hn_seathost_sample settled; /* the last exchange before t = 0 */
    int live;                   /* the neck settled live (settle_out its posture at 0) */
    hnp_output settle_out;
    double rest_drift_rad, rest_rate_radps, rest_window_s;
    long settle_steps, settle_cvode_steps;
    double cpu_settle_s;
    /* what it depends on (hn_seatrun_settled_fits): the options' numbers
     * (their texts cleared; seat and pulse kept as the objects' identity),
     * copies of the texts, and the neck's model file as resolved */
    hn_seatrun_opts o;
    hn_seat seat; /* o.seat with the seatback's stiffness scaled */
    char body[PATH_MAX], seat_path[PATH_MAX], model[PATH_MAX], control[64];
    int has_control;
    double contact_threshold_N; /* the seat file's, read once for every run (0: none) */
};

typedef struct run_ctx {
    const hn_seatrun_opts *o;
    hn_seathost *h;
    neck_ctx *nc;
    FILE *fp;
    hn_seatrun_result *r;
    size_t cap;
} run_ctx;

static long settle_steps_of(const hn_seatrun_opts *o)
{
    return lround(o->settle_ms / o->settle_dt_ms);
}

static long total_steps(const hn_seatrun_opts *o)
{
    return settle_steps_of(o) + lround(o->duration_ms / o->dt_ms);
}

static void progress_at(const hn_seatrun_opts *o, long k)
{
    long every = total_steps(o) / 50 + 1;
    if (o->progress && k % every == 0)
        o->progress((double)k / (double)total_steps(o), o->progress_user);
}

/* Settle (the belt buckled halfway) up to t = 0: the step to 0, its
 * exchange up to the neck and the settling neck's step to 0 (st->at0). */
static int settle_run(const hn_seatrun_opts *o, hn_seathost *h, neck_ctx *nc,
                      hn_seatrun_settled *st, char *err, size_t len)
{
    long settle = settle_steps_of(o);
    hn_seathost_sample s;
    hn_seathost_start(h, -(double)settle * o->settle_dt_ms * 1e-3, 0.005, &s);
    for (long k = 0; k < settle; k++) {
        if (k == settle / 2)
            hn_seathost_buckle(h);
        if (k > 0 && hn_seathost_step(h, &s, err, len) != 0)
            return 1;
        if (nc->failed) {
            snprintf(err, len, "%s", nc->error);
            return 1;
        }
        progress_at(o, k);
    }
    st->settled = s; /* the last exchange before the neck starts */
    if (hn_seathost_step_to_neck(h, &st->at0, err, len) != 0)
        return 1;
    const hn_seathost_sample *z = &st->at0;
    if (nc->settle_neck &&
        neck_settle_step(nc, z->t_s, z->t1_pose, z->t1_vel, z->t1_acc, z->gravity) != HNP_OK) {
        snprintf(err, len, "the settling neck at t = %.4f s: %s", z->t_s,
                 hnp_neck_error(nc->settle_neck));
        return 1;
    }
    return 0;
}

/* The pulse from the settled state: the exchange at t = 0 finished (the
 * pulse's neck starts), then every step to the end. */
static int pulse_run(run_ctx *c, const hn_seatrun_settled *st, const hn_seat *seat, char *err,
                     size_t len)
{
    const hn_seatrun_opts *o = c->o;
    long settle = settle_steps_of(o);
    hn_seatrun_peaks *pk = &c->r->peaks;
    *pk = (hn_seatrun_peaks){.t1_ax = -INFINITY, .ext = -INFINITY, .fz = -INFINITY};
    c->r->hr_contour_radius_m = contour_radius_m(c->nc->model);
    hn_seathost_sample s = st->at0;
    hn_seathost_set_timestep(c->h, o->dt_ms * 1e-3);
    for (long k = settle; k <= total_steps(o); k++) {
        if (k == settle)
            hn_seathost_step_from_neck(c->h, &s, &s);
        else if (hn_seathost_step(c->h, &s, err, len) != 0)
            return 1;
        if (c->nc->failed) {
            snprintf(err, len, "%s", c->nc->error);
            return 1;
        }
        progress_at(o, k);
        track(pk, &s, c->nc);
        record(c->r, c->cap, &s, c->nc);
        snapshot(c->r, c->h, &s, c->nc, seat);
        if (c->fp)
            write_row(c->fp, &s, c->nc);
    }
    if (o->progress)
        o->progress(1.0, o->progress_user);
    return 0;
}

static const char *pulse_key(const hn_pulse *p)
{
    return !strcmp(p->name, "euroncap_medium") ? "medium"
         : !strcmp(p->name, "euroncap_high")   ? "high"
         : !strcmp(p->name, "euroncap_low")    ? "low"
                                               : p->name;
}

const char *hn_seatrun_restraint_text(const hn_seatrun_opts *o, int restraint, char *text,
                                      size_t len)
{
    if (!restraint) {
        snprintf(text, len, "no head restraint");
        return text;
    }
    hn_head_restraint hr; /* the block the neck read, read again for its numbers */
    int read = o->seat_path && hn_head_restraint_load(o->seat_path, &hr) == HN_OK;
    char b[80], hh[80];
    hn_head_restraint_placement_text(o->backset_mm, "--backset-mm", read ? &hr : NULL,
                                     HN_HR_BACKSET, b, sizeof b);
    hn_head_restraint_placement_text(o->hr_height_mm, "--hr-height-mm", read ? &hr : NULL,
                                     HN_HR_HEIGHT, hh, sizeof hh);
    snprintf(text, len,
             "head restraint of the seat file (docs/model.md §18) on the seatback, backset %s, "
             "height %s",
             b, hh);
    return text;
}

/* The criteria from the records. */
static int criteria(const hn_seatrun_opts *o, const neck_ctx *nc, double contact_threshold_N,
                    hn_seatrun_result *r, char *err, size_t len)
{
    /* up to the fold: after it the torso turns over the lap belt and no
     * value is a seat test's (they were read past it: a tension peak at 753
     * ms of a 2 s run) */
    size_t n = r->n;
    if (isfinite(r->peaks.fold_t) && r->peaks.fold_t >= 0.0) {
        size_t fold = (size_t)lround(r->peaks.fold_t / r->dt_s) + 1;
        n = fold < n ? fold : n;
    }
    hn_seat_record rec = {.n = n,
                          .dt_s = r->dt_s,
                          .t1_ax = r->x[HN_SR_T1AX],
                          .head_ax = r->x[HN_SR_HEADAX],
                          .fx = r->x[HN_SR_FX],
                          .fz = r->x[HN_SR_FZ],
                          .my = r->x[HN_SR_MY],
                          .ext_deg = r->x[HN_SR_EXT],
                          .seatback_deg = r->x[HN_SR_SB],
                          .fold_cut_ms = n < r->n ? r->peaks.fold_t * 1e3 : 0.0};
    double *vx = NULL;
    if (nc->restraint) { /* the head's x velocity relative to the sled, by central differences */
        if (!(vx = malloc(r->n * sizeof *vx))) {
            snprintf(err, len, "out of memory");
            return 1;
        }
        const double *xr = r->x[HN_SR_HEADXR];
        for (size_t i = 0; i < r->n; i++) {
            size_t a = i ? i - 1 : 0, b = i + 1 < r->n ? i + 1 : i;
            vx[i] = (xr[b] - xr[a]) / ((double)(b - a) * rec.dt_s);
        }
        rec.contact_N = r->x[HN_SR_HR];
        rec.head_vx_rel = vx;
        rec.contact_threshold_N = contact_threshold_N;
    }
    hn_injury_config cfg;
    hn_model_injury_config(nc->model, &cfg);
    hn_status st = hn_seat_criteria_compute(&rec, &cfg.nkm, &r->criteria);
    free(vx);
    if (st != HN_OK) {
        snprintf(err, len, "%s", hn_last_error());
        return 1;
    }
    char rt[512], steps[96], does[96];
    const hn_pulse *p = o->pulse;
    hn_seatrun_steps_text(o->dt_ms, o->settle_dt_ms, steps, sizeof steps);
    snprintf(r->run_text, sizeof r->run_text,
             "%s in %s, pulse %s (%s%s; %s), neck %s case %d, control %s (settling: %s); %s; %s",
             o->body, o->seat_path, p->name, p->protocol,
             p->reconstructed ? "; RECONSTRUCTED, not the protocol's own curve" : "",
             hn_pulse_summary(p, does, sizeof does), r->model, o->case_number, nc->control_text,
             nc->live_settle ? "live, control posture" : "neck held rigid",
             hn_seatrun_restraint_text(o, nc->restraint, rt, sizeof rt), steps);
    if (n < r->n) { /* the host's criteria.json said nothing of the fold */
        size_t u = strlen(r->run_text);
        snprintf(r->run_text + u, sizeof r->run_text - u,
                 "; T1 pitched %.0f° forward of its seated pitch at %.1f ms (the torso folding "
                 "over the lap belt): the criteria are taken up to it",
                 HN_SEATRUN_FOLD_DEG, r->peaks.fold_t * 1e3);
    }
    return 0;
}

const char *hn_seatrun_steps_text(double dt_ms, double settle_dt_ms, char *buf, size_t len)
{
    if (settle_dt_ms == dt_ms)
        snprintf(buf, len, "dt %g ms", dt_ms);
    else
        snprintf(buf, len, "dt %g ms (the settling's %g ms)", dt_ms, settle_dt_ms);
    return buf;
}

static void pair(FILE *fp, const char *key, const double v[2], const char *sep)
{
    fprintf(fp, "\"%s\": [%.6g, %.6g]%s", key, v[0], v[1], sep);
}

/* The loads on the body at the last exchange before t = 0 summed, plus its
 * weight W (world axes, N): zero at rest. Returns W. */
static double settled_residual(const hn_seatrun_result *r, double sum[2])
{
    const hn_seathost_sample *s = &r->settled;
    double W = r->body_mass_kg * 9.81;
    sum[0] = s->cushion_force[0] + s->back_force[0] + s->belt_force[0] + s->neck_load[0];
    sum[1] = s->cushion_force[1] + s->back_force[1] + s->belt_force[1] + s->neck_load[1] - W;
    return W;
}

static const char *const SETTLED_LABEL[HN_SEATRUN_SETTLED_ROWS] = {
    "t, ms (the last exchange before the pulse)",
    "the body's weight W, N",
    "cushion on the body (Fx, Fz), N",
    "seatback on the body (Fx, Fz), N",
    "belt on the body (Fx, Fz), N",
    "neck on the body at T1 (Fx, Fz), N",
    "sum of the loads plus the weight (Fx, Fz), N",
    "the residual's size, % of W",
    "fastest contact sphere (rel. to the sled), m/s",
    "fastest body joint or recliner, rad/s",
    "the neck while the body settled",
    "head angle rel. T1: change over the last 500 ms (live), deg",
    "the neck's fastest joint at t = 0, rad/s",
    "at rest (within 1 % of W, 10 mm/s, 0.02 rad/s, 1°)",
};

int hn_seatrun_at_rest(const hn_seatrun_result *r, char *why, size_t len)
{
    const hn_seathost_sample *s = &r->settled;
    double sum[2], W = settled_residual(r, sum), res = hypot(sum[0], sum[1]) / W;
    size_t used = 0;
    why[0] = '\0';
    if (!(res <= HN_SEATRUN_REST_RESIDUAL))
        hn_appendf(why, len, &used, "the loads on it miss its weight by %.2g %% (at rest: %g %%)",
                   100.0 * res, 100.0 * HN_SEATRUN_REST_RESIDUAL);
    if (!(s->max_body_speed_mps <= HN_SEATRUN_REST_SPEED_MPS))
        hn_appendf(why, len, &used, "%sa contact sphere moves at %.2g m/s (%g)", used ? ", " : "",
                   s->max_body_speed_mps, HN_SEATRUN_REST_SPEED_MPS);
    if (!(s->max_joint_rate_radps <= HN_SEATRUN_REST_JOINT_RADPS))
        hn_appendf(why, len, &used, "%sa body joint turns at %.2g rad/s (%g)", used ? ", " : "",
                   s->max_joint_rate_radps, HN_SEATRUN_REST_JOINT_RADPS);
    if (r->neck_live_settle && !(r->neck_rest_drift_deg <= HN_SEATRUN_REST_NECK_DEG))
        hn_appendf(why, len, &used, "%sits neck's head angle moved %.2g° over %.0f ms (%g°)",
                   used ? ", " : "", r->neck_rest_drift_deg, r->neck_rest_window_ms,
                   HN_SEATRUN_REST_NECK_DEG);
    return used == 0;
}

const char *hn_seatrun_settled_label(int row)
{
    return row >= 0 && row < HN_SEATRUN_SETTLED_ROWS ? SETTLED_LABEL[row] : "";
}

void hn_seatrun_settled_cell(const hn_seatrun_result *r, int row, char *out, size_t len)
{
    const hn_seathost_sample *s = &r->settled;
    double sum[2], W = settled_residual(r, sum);
    const double *pair_of[] = {s->cushion_force, s->back_force, s->belt_force, s->neck_load, sum};
    const int live = r->neck_live_settle;
    if (row == 0)
        snprintf(out, len, "%.4g", s->t_s * 1e3);
    else if (row == 1)
        snprintf(out, len, "%.2f", W);
    else if (row >= 2 && row <= 6)
        snprintf(out, len, "%.3f, %.3f", pair_of[row - 2][0], pair_of[row - 2][1]);
    else if (row == 7)
        snprintf(out, len, "%.3f %%", 100.0 * hypot(sum[0], sum[1]) / W);
    else if (row == 8)
        snprintf(out, len, "%.2g", s->max_body_speed_mps);
    else if (row == 9)
        snprintf(out, len, "%.2g", s->max_joint_rate_radps);
    else if (row == 10)
        snprintf(out, len, "%s", live ? "live, control posture" : "held rigid (its static load)");
    else if (row == 11 && live && r->neck_rest_window_ms < HN_SEATRUN_REST_WINDOW_S * 1e3 - 1e-6)
        snprintf(out, len, "%.3g (live %.0f ms)", r->neck_rest_drift_deg, r->neck_rest_window_ms);
    else if (row == 11 && live)
        snprintf(out, len, "%.3g", r->neck_rest_drift_deg);
    else if (row == 12 && live)
        snprintf(out, len, "%.2g", r->neck_rest_rate_radps);
    else if (row == 13) {
        char why[400];
        snprintf(out, len, "%s", hn_seatrun_at_rest(r, why, sizeof why) ? "yes" : "NO");
    } else
        snprintf(out, len, "-");
}

void hn_seatrun_settled_json(FILE *fp, const hn_seatrun_result *r)
{
    const hn_seathost_sample *s = &r->settled;
    double sum[2], W = settled_residual(r, sum);
    char why[400];
    int rest = hn_seatrun_at_rest(r, why, sizeof why);
    fprintf(fp, "{\"at_rest\": %s, \"not_at_rest\": ", rest ? "true" : "false");
    if (rest)
        fputs("null", fp);
    else
        hn_json_str(fp, why);
    fprintf(fp,
            ", \"t_ms\": %.6g, \"frame\": \"world (docs/model.md §1 M), x forward, z up; N\", "
            "\"body_weight_N\": %.6g, \"loads_on_body_N\": {",
            s->t_s * 1e3, W);
    pair(fp, "cushion", s->cushion_force, ", ");
    pair(fp, "seatback", s->back_force, ", ");
    pair(fp, "belt", s->belt_force, ", ");
    pair(fp, "neck", s->neck_load, ", ");
    pair(fp, "sum_plus_weight", sum, "}, ");
    fprintf(fp, "\"max_contact_speed_mps\": %.6g, \"max_body_joint_rate_radps\": %.6g, ",
            s->max_body_speed_mps, s->max_joint_rate_radps);
    if (r->neck_live_settle)
        fprintf(fp,
                "\"neck\": \"live, control posture\", \"neck_head_rel_t1_change_deg\": %.6g, "
                "\"neck_window_ms\": %.6g, \"neck_max_joint_rate_radps_at_0\": %.6g}",
                r->neck_rest_drift_deg, r->neck_rest_window_ms, r->neck_rest_rate_radps);
    else
        fputs("\"neck\": \"held rigid in its case's posture (its static load)\", "
              "\"neck_head_rel_t1_change_deg\": null, \"neck_window_ms\": null, "
              "\"neck_max_joint_rate_radps_at_0\": null}",
              fp);
}

void hn_seatrun_criteria_json(FILE *fp, const hn_seatrun_result *r)
{
    hn_seat_criteria_json(fp, &r->criteria, r->pulse_name, r->run_text, r->limits_note);
}

static const char *neck_model_of(const hn_seatrun_opts *o, const hn_seathost *h)
{
    return o->model ? o->model : hn_seathost_neck_model(h);
}

static int checked(const hn_seatrun_opts *o, char *err, size_t len)
{
    if (!(o->seatback_stiffness_scale > 0.0)) {
        snprintf(err, len, "the seatback's stiffness scale must be > 0, got %g",
                 o->seatback_stiffness_scale);
        return 0;
    }
    if (!(o->settle_dt_ms >= 0.01 && o->settle_dt_ms <= 1.0)) {
        snprintf(err, len, "the settling's step %g ms: expected 0.01 to 1 ms", o->settle_dt_ms);
        return 0;
    }
    if (settle_steps_of(o) < 1) {
        snprintf(err, len, "settling of %g ms at %g ms steps: expected at least one step",
                 o->settle_ms, o->settle_dt_ms);
        return 0;
    }
    return 1;
}

static void free_necks(neck_ctx *nc)
{
    hn_controller_free(nc->onset);
    nc->onset = NULL;
    hnp_neck_free(nc->neck);
    hnp_neck_free(nc->settle_neck);
    hnp_model_free(nc->model);
}

int hn_seatrun_settle(const hn_seatrun_opts *o, hn_seatrun_settled **out, char *err, size_t len)
{
    err[0] = '\0';
    *out = NULL;
    if (!checked(o, err, len))
        return 1;
    hn_seatrun_settled *st = calloc(1, sizeof *st);
    if (!st) {
        snprintf(err, len, "out of memory");
        return 1;
    }
    st->o = *o;
    st->o.body = st->o.seat_path = st->o.model = st->o.control = NULL;
    st->o.csv_path = st->o.csv_title = NULL;
    st->o.progress = NULL;
    st->o.progress_user = NULL;
    st->seat = *o->seat;
    st->seat.recliner_k_Nm_rad *= o->seatback_stiffness_scale;
    snprintf(st->body, sizeof st->body, "%s", o->body);
    snprintf(st->seat_path, sizeof st->seat_path, "%s", o->seat_path ? o->seat_path : "");
    hn_head_restraint hr; /* T-HRC's threshold: the contact's own (the record is 0 below it) */
    st->contact_threshold_N = hn_head_restraint_load(o->seat_path, &hr) == HN_OK
                                ? hr.field[HN_HR_THRESHOLD].value /* N (si 1) */
                                : 0.0;
    snprintf(st->control, sizeof st->control, "%s", o->control ? o->control : "");
    st->has_control = o->control != NULL;
    clock_t c0 = clock();
    neck_ctx nc = {0};
    int rc = 1;
    hn_seathost *h = hn_seathost_create(o->body, &st->seat, o->settle_dt_ms * 1e-3, err, len);
    if (h) {
        const char *model = neck_model_of(o, h);
        snprintf(st->model, sizeof st->model, "%s", model);
        if (!model[0])
            snprintf(err, len, "%s names no neck_model: give the neck's model", o->body);
        else if (open_neck(o, model, 1, &nc, err, len)) {
            nc.host = h;
            nc.live_from_s =
                (isnan(o->live_from_ms) ? -o->settle_ms / 3.0 : o->live_from_ms) * 1e-3;
            nc.smooth = !o->settle_t1_as_given;
            hn_seathost_set_neck(h, neck_fn, &nc);
            hn_seathost_set_sled(h, sled_fn, (void *)o->pulse);
            rc = settle_run(o, h, &nc, st, err, len);
            hn_seathost_set_neck(h, NULL, NULL);
            hn_seathost_set_sled(h, NULL, NULL);
        }
    }
    st->h = h;
    st->live = nc.settle_neck != NULL;
    st->settle_out = nc.settle_out;
    st->rest_drift_rad = nc.rest_drift_rad;
    st->rest_rate_radps = nc.rest_rate_radps;
    st->rest_window_s = fmin(HN_SEATRUN_REST_WINDOW_S, -nc.rest_from_s); /* live for less? */
    long rhs;
    if (nc.settle_neck)
        hnp_neck_counts(nc.settle_neck, &st->settle_steps, &st->settle_cvode_steps, &rhs);
    free_necks(&nc);
    st->cpu_settle_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (rc != 0) {
        hn_seatrun_settled_free(st);
        return 1;
    }
    *out = st;
    return 0;
}

void hn_seatrun_settled_free(hn_seatrun_settled *st)
{
    if (!st)
        return;
    hn_seathost_free(st->h);
    free(st);
}

static int same_text(const char *a, const char *b) { return !strcmp(a ? a : "", b ? b : ""); }

static int same_number(double a, double b) { return a == b || (isnan(a) && isnan(b)); }

int hn_seatrun_settled_fits(const hn_seatrun_settled *st, const hn_seatrun_opts *o)
{
    const hn_seatrun_opts *a = &st->o;
    return same_text(st->body, o->body) && same_text(st->seat_path, o->seat_path) &&
           a->seat == o->seat && a->pulse == o->pulse &&
           same_text(st->model, neck_model_of(o, st->h)) &&
           st->has_control == (o->control != NULL) && same_text(st->control, o->control) &&
           a->control_where_given == o->control_where_given && a->case_number == o->case_number &&
           a->no_restraint == o->no_restraint && a->rigid_settle == o->rigid_settle &&
           same_number(a->live_from_ms, o->live_from_ms) &&
           a->settle_t1_as_given == o->settle_t1_as_given && a->settle_ms == o->settle_ms &&
           a->settle_dt_ms == o->settle_dt_ms &&
           a->seatback_stiffness_scale == o->seatback_stiffness_scale;
}

/* The pulse from st on h, the settled host itself or a copy (freed here). */
static int run_from(const hn_seatrun_opts *o, const hn_seatrun_settled *st, hn_seathost *h,
                    hn_seatrun_result *r, char *err, size_t len)
{
    r->dt_s = o->dt_ms * 1e-3;
    r->pulse_name = pulse_key(o->pulse);
    r->pulse_synthetic = o->pulse->synthetic;
    r->settled = st->settled;
    r->cpu_settle_s = st->cpu_settle_s;
    if (records_alloc(r, (size_t)lround(o->duration_ms / o->dt_ms) + 2) != 0) {
        snprintf(err, len, "out of memory");
        hn_seathost_free(h);
        return 1;
    }
    const char *model = st->model;
    snprintf(r->model, sizeof r->model, "%s", model);
    r->body_mass_kg = hn_seathost_body_mass(h);
    neck_ctx nc = {.live_settle = st->live, .settle_out = st->settle_out, .dt_ms = o->dt_ms};
    hn_outfile out;
    FILE *fp = NULL;
    int rc = 1;
    int ok = open_neck(o, model, 0, &nc, err, len);
    if (ok) {
        hn_seat_limits_note(nc.model, r->limits_note, sizeof r->limits_note);
        hn_injury_config ic;
        hn_model_injury_config(nc.model, &ic);
        r->model_load_cell = ic.load_cell;
    }
    if (ok && o->csv_path && hn_out_open(&out, o->csv_path) != HN_OK) {
        snprintf(err, len, "%s", hn_last_error());
        ok = 0;
    }
    if (ok) {
        if (o->csv_path)
            write_header(fp = out.fp, o, model, nc.restraint);
        nc.host = h;
        hn_seathost_set_neck(h, neck_fn, &nc);
        hn_seathost_set_sled(h, sled_fn, (void *)o->pulse);
        run_ctx c = {o, h, &nc, fp, r, (size_t)lround(o->duration_ms / o->dt_ms) + 2};
        clock_t c0 = clock();
        rc = pulse_run(&c, st, &st->seat, err, len);
        r->cpu_pulse_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
        if (fp && rc == 0 && hn_out_commit(&out) != HN_OK) {
            snprintf(err, len, "%s", hn_last_error());
            rc = 1;
        } else if (fp && rc != 0) {
            hn_out_abort(&out);
        }
    }
    r->restraint = nc.restraint;
    r->contact = nc.contact;
    r->cpu_neck_pulse_s = nc.cpu_s;
    long rhs;
    if (nc.neck)
        hnp_neck_counts(nc.neck, &r->neck_pulse_steps, &r->neck_pulse_cvode_steps, &rhs);
    r->neck_settle_steps = st->settle_steps;
    r->neck_settle_cvode_steps = st->settle_cvode_steps;
    r->neck_live_settle = st->live;
    snprintf(r->control, sizeof r->control, "%s", nc.control_text);
    r->neck_rest_drift_deg = st->rest_drift_rad / DEG;
    r->neck_rest_rate_radps = st->rest_rate_radps;
    r->neck_rest_window_ms = st->live ? st->rest_window_s * 1e3 : 0.0;
    if (rc == 0)
        rc = criteria(o, &nc, st->contact_threshold_N, r, err, len);
    free_necks(&nc);
    hn_seathost_free(h);
    return rc;
}

int hn_seatrun_from(const hn_seatrun_opts *o, const hn_seatrun_settled *st, hn_seatrun_result *r,
                    char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    err[0] = '\0';
    if (!hn_seatrun_settled_fits(st, o)) {
        snprintf(err, len,
                 "hn_seatrun_from: the settled state is another run's (its body, seat, "
                 "neck, case, settling or step differ)");
        return 1;
    }
    hn_seathost *h = hn_seathost_copy(st->h, err, len);
    return h ? run_from(o, st, h, r, err, len) : 1;
}

int hn_seatrun(const hn_seatrun_opts *o, hn_seatrun_result *r, char *err, size_t len)
{
    memset(r, 0, sizeof *r);
    hn_seatrun_settled *st;
    if (hn_seatrun_settle(o, &st, err, len) != 0)
        return 1;
    hn_seathost *h = st->h; /* the settled host itself: nothing copied */
    st->h = NULL;
    int rc = run_from(o, st, h, r, err, len);
    hn_seatrun_settled_free(st);
    return rc;
}

void hn_seatrun_csv_names(FILE *fp)
{
    for (int k = 0; k < HN_SEAT_NCRITERIA; k++)
        fprintf(fp, "%s%s,%s_t_ms", k ? "," : "", hn_seat_criterion_key(k),
                hn_seat_criterion_key(k));
    fputs(",at_rest", fp);
}

void hn_seatrun_csv_values(FILE *fp, const hn_seatrun_result *r)
{
    for (int k = 0; k < HN_SEAT_NCRITERIA; k++) {
        const hn_seat_value *v = hn_seat_criterion(&r->criteria, k);
        if (v->available)
            fprintf(fp, "%s%.6g,%.6g", k ? "," : "", v->value, v->t_ms);
        else
            fprintf(fp, "%snan,nan", k ? "," : "");
    }
    char why[400];
    fprintf(fp, ",%d", hn_seatrun_at_rest(r, why, sizeof why));
}

static void limit_cell(FILE *fp, double x)
{
    if (isfinite(x))
        fprintf(fp, " %7g", x);
    else
        fprintf(fp, " %7s", "-");
}

void hn_seatrun_print_table(FILE *fp, const hn_seatrun_result *const *r, const char *const *names,
                            int n)
{
    fprintf(fp, "%-36s", "criterion (value @ ms)");
    for (int k = 0; k < n; k++)
        fprintf(fp, " %20.20s", names[k]);
    fprintf(fp, " %7s %7s %7s\n", "HPL", "LPL", "cap");
    int marked = 0;
    for (int c = 0; c < HN_SEAT_NCRITERIA; c++) {
        fprintf(fp, "%-36s", hn_seat_criterion_key(c));
        for (int k = 0; k < n; k++) {
            const hn_seat_value *v = hn_seat_criterion(&r[k]->criteria, c);
            char cell[48] = "none";
            if (v->available)
                snprintf(cell, sizeof cell, "%.4g @ %.1f%s", v->value, v->t_ms,
                         v->at_end ? "*" : "");
            marked |= v->available && v->at_end;
            fprintf(fp, " %20s", cell);
        }
        double hpl, lpl, cap;
        hn_seat_criteria_limits(n ? r[0]->pulse_name : "", hn_seat_criterion_key(c), &hpl, &lpl,
                                &cap);
        limit_cell(fp, hpl);
        limit_cell(fp, lpl);
        limit_cell(fp, cap);
        fputc('\n', fp);
    }
    fprintf(
        fp,
        "(limits: Euro NCAP's for the %s pulse, if it has any, set for BioRID II, a male dummy; the "
        "seat, pulse and bodies are estimates or reconstructions, E; " HN_SEAT_NOT_ASSESSED ")\n",
        n ? r[0]->pulse_name : "");
    if (marked)
        fprintf(fp, "%s\n", HN_SEAT_AT_END_NOTE);
}

const hn_seat_value *hn_seatrun_value(const hn_seatrun_result *r, const char *key)
{
    for (int c = 0; c < HN_SEAT_NCRITERIA; c++)
        if (!strcmp(hn_seat_criterion_key(c), key))
            return hn_seat_criterion(&r->criteria, c);
    return NULL;
}
