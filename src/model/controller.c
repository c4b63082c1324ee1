/*
 * controller.c - the active neck's controller (control.h, docs/model.md
 * §17) behind headneck.h's hn_controller_*: for a host that integrates the
 * controller's states itself (the Simbody attachment). The torques and
 * rates are control.c's, the onset rule the plugin's (neck.c).
 */
#include "model/control.h"

#include <math.h>
#include <stdlib.h>

_Static_assert(HN_CONTROLLER_STATES == HN_CONTROL_STATES, "the public and internal state counts");

struct hn_controller {
    hn_control ctl;
    int seen;              /* a sample of T1's acceleration given */
    double last_t, last_a; /* the last one */
};

hn_status hn_controller_create(const hn_model *m, hn_control_mode mode, hn_controller **out)
{
    if (!out)
        return hn_error(HN_ERR_ARG, "hn_controller_create: no place for the controller (NULL)");
    *out = NULL;
    if (!m)
        return hn_error(HN_ERR_ARG, "hn_controller_create: no model (NULL)");
    if (mode == HN_CONTROL_DEFAULT)
        mode = hn_model_control_mode(m);
    if (mode != HN_CONTROL_POSTURE && mode != HN_CONTROL_POSTURE_REFLEX)
        return hn_error(HN_ERR_ARG,
                        "hn_controller_create: %s: control %s has no controller (expected "
                        "posture or posture+reflex)",
                        m->path, hn_control_mode_name(mode) ? hn_control_mode_name(mode) : "?");
    hn_controller *c = calloc(1, sizeof *c);
    if (!c)
        return hn_error(HN_ERR_NOMEM, "hn_controller_create: out of memory");
    hn_status st = hn_control_init(&c->ctl, m, mode, m->nbody);
    if (st != HN_OK) {
        free(c);
        return st;
    }
    *out = c;
    return HN_OK;
}

void hn_controller_free(hn_controller *c) { free(c); }

hn_control_mode hn_model_control_mode(const hn_model *m)
{
    return m && m->control.present ? (hn_control_mode)m->control.mode : HN_CONTROL_NONE;
}

int hn_model_has_control(const hn_model *m) { return m && m->control.present; }

hn_control_mode hn_controller_mode(const hn_controller *c)
{
    return c ? (hn_control_mode)c->ctl.mode : HN_CONTROL_NONE;
}

hn_status hn_controller_hold(hn_controller *c, const double *angle_rad, const double *tone_Nm,
                             int n)
{
    if (!c || !angle_rad || !tone_Nm)
        return hn_error(HN_ERR_ARG, "hn_controller_hold: no controller, angles or tone (NULL)");
    if (n != c->ctl.n)
        return hn_error(HN_ERR_ARG, "hn_controller_hold: %d joints given, the model has %d", n,
                        c->ctl.n);
    c->ctl.phi0_rad = 0.0;
    for (int j = 0; j < n; j++) {
        c->ctl.phi0_rad += angle_rad[j];
        c->ctl.tone_Nm[j] = tone_Nm[j];
    }
    return HN_OK;
}

hn_status hn_controller_t1_acceleration(hn_controller *c, double t, double a)
{
    if (!c)
        return hn_error(HN_ERR_ARG, "hn_controller_t1_acceleration: no controller (NULL)");
    if (!isfinite(t) || !isfinite(a) || (c->seen && t < c->last_t))
        return hn_error(HN_ERR_ARG,
                        "hn_controller_t1_acceleration: t = %g s, a = %g m/s^2 (expected finite "
                        "values in time order)",
                        t, a);
    const hn_control_params *p = &c->ctl.p;
    if (!isfinite(c->ctl.reflex_start_s)) {
        double on = NAN;
        if (!c->seen)
            on = a >= p->onset_threshold_mps2 ? t : NAN;
        else
            on = hn_control_onset(p, c->last_t, c->last_a, t, a);
        if (!isnan(on))
            c->ctl.reflex_start_s = on + p->reflex_delay_s;
    }
    c->seen = 1;
    c->last_t = t;
    c->last_a = a;
    return HN_OK;
}

double hn_controller_reflex_start(const hn_controller *c)
{
    return c ? c->ctl.reflex_start_s : NAN;
}

hn_status hn_controller_eval(const hn_controller *c, double t, const double *y, double c_base,
                             double *torque_Nm, double *zdot, double *c_Nms)
{
    if (!c || !y || !torque_Nm || !zdot || !c_Nms)
        return hn_error(HN_ERR_ARG, "hn_controller_eval: a NULL argument");
    hn_control_out o;
    hn_control_eval(&c->ctl, t, y, &o);
    for (int j = 0; j < c->ctl.n; j++)
        torque_Nm[j] = o.torque_Nm[j];
    for (int k = 0; k < HN_CONTROL_STATES; k++)
        zdot[k] = o.xdot[k];
    *c_Nms = hn_control_damping(&c->ctl, y, c_base);
    return HN_OK;
}
