/*
 * headneck_simbody.h - the monolithic attachment for Simbody hosts (C++,
 * header only): adds the female head and neck, their bodies, pins, springs
 * and dampers, to an existing SimTK::MultibodySystem under a given host body
 * (T1) at a given frame, so that a Simbody full-body model integrates the
 * neck with its own integrator, exactly (docs/model.md §14). Link with libheadneck
 * (the model file, its geometry and force laws) and Simbody.
 *
 * One builder for both systems. The neck's own Simbody system
 * (src/model/dynamics.cpp) and this attachment are built by the same code,
 * headneck::NeckParts (model/simbody_neck.h): the same bodies from the same
 * compiled model (hn_model_body, hn_model_joint_in_parent), a pin per
 * joint, body frames parallel to the attachment frame at the neutral
 * posture, and the same two force elements, whose torques come from the
 * model layer's force laws (headneck.h: hn_force_spring_torque,
 * hn_force_damper_torque with c(t) from hn_force_damping): the same numbers
 * to the last bit for the same joint state. What the host adds (gravity,
 * its integrator, T1's motion) is the host's.
 *
 * Frames. The attachment frame A is fixed on the host's T1 body: origin at
 * T1's anatomical centre; X forward, Y up, Z to the occupant's right (the
 * sagittal plane is X-Y). The pins turn about Z; a Simbody angle about Z is
 * extension positive, so the neck's joint angles (flexion positive) are
 * minus the pins' q. The host's gravity acts on the neck's bodies as on its
 * own (add a Force::Gravity or UniformGravity to the host system as usual).
 *
 * Time: c(t) follows the case's reflex pattern on the clock t - t_impact
 * (the host's time of the impact's onset, Options::impact_time_s); before
 * it the damping is c(0). Restart the host's integrator at the knots of c(t)
 * (SimbodyNeck::dampingKnots) for full accuracy.
 *
 * The active neck (docs/model.md §17). Options::control (default: the
 * model file's control.mode, none for a file without a control block)
 * puts the controller's five states into the host's system as continuous
 * states of a subsystem of their own, so the host's integrator integrates
 * them with the joints; the torques, the states' rates and the reflex's
 * damping come from headneck.h's hn_controller_eval at the system's state
 * (the function `simulate` and the plugin integrate). The host then
 *  - calls holdPosture(s) on its initial state, at rest (every u zero),
 *    after setJoints: the controller holds that posture, its tone the
 *    torques that hold every joint there under the host's gravity with T1
 *    where the state has it (Simbody's residual forces at zero
 *    acceleration);
 *  - tells the neck T1's acceleration as time goes on (noteT1Acceleration
 *    at a state realized to Acceleration, e.g. after every output step, or
 *    t1Acceleration with its own numbers): the reflex starts the model's
 *    delay after the first time it reaches the model's threshold (linear
 *    between the samples given), as the plugin finds it.
 * With posture+reflex the dampers' base coefficient is c(0) (the reflex's
 * activation drives c instead of the case's pattern, as in `simulate`).
 *
 * Example:
 *     hn_model *m; hn_model_load("models/female35.yaml", &m);
 *     headneck::SimbodyNeck neck(matter, forces, torso, Transform(Vec3(0, 0.45, 0)), m, opts);
 *     system.realizeTopology();
 *     State s = system.getDefaultState();
 *     neck.setJoints(s, q0, nullptr);   // e.g. the case's settled posture
 */
#ifndef HEADNECK_SIMBODY_H
#define HEADNECK_SIMBODY_H

#include "headneck.h"
#include "model/simbody_neck.h"

#include "Simbody.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace headneck
{

class SimbodyNeck
{
  public:
    struct Options {
        int case_number = HN_DEFAULT_CASE;
        double stiffness_scale = 0.0; /* <= 0: the case's */
        double damping_factor = 1.0;
        bool passive = false;     /* c = c(0) throughout */
        double impact_time_s = 0; /* the host's time of the impact's onset */
        /* the active neck: HN_CONTROL_DEFAULT the model file's mode */
        hn_control_mode control = HN_CONTROL_DEFAULT;
    };

    /* Add the neck to matter/forces under host body t1 at frame X_T1A
     * (A in T1's body frame). The model must outlive the system. */
    SimbodyNeck(SimTK::SimbodyMatterSubsystem &matter, SimTK::GeneralForceSubsystem &forces,
                const SimTK::MobilizedBody &t1, const SimTK::Transform &X_T1A,
                const hn_model *model, const Options &opts)
        : model_(model), opts_(opts), matter_(&matter), t1_(t1), X_T1A_(X_T1A),
          scale_(case_scale(model, opts)), ctl_(controller(model, opts)),
          parts_(forces, t1, X_T1A, laws(model, opts, scale_, ctl_))
    {
    }

    /* The active neck's mode (none without a controller). */
    hn_control_mode control() const
    {
        return ctl_ ? hn_controller_mode(ctl_.get()) : HN_CONTROL_NONE;
    }
    /* Hold the posture of s (after setJoints; s at rest): see the top. */
    void holdPosture(SimTK::State &s) const
    {
        if (!ctl_)
            return;
        const int n = jointCount();
        std::vector<double> q(n), tone(n, 0.0), z(HN_CONTROLLER_STATES, 0.0);
        getJoints(s, q.data(), nullptr);
        check(hn_controller_hold(ctl_.get(), q.data(), tone.data(), n)); /* no tone yet */
        parts_.setControlStates(s, z.data());
        parts_.forgetControl();
        /* the matter subsystem's system is a MultibodySystem (its constructor's) */
        const SimTK::MultibodySystem &sys =
            static_cast<const SimTK::MultibodySystem &>(matter_->getSystem());
        sys.realize(s, SimTK::Stage::Dynamics);
        SimTK::Vector udot(s.getNU(), 0.0), residual;
        matter_->calcResidualForceIgnoringConstraints(
            s, sys.getMobilityForces(s, SimTK::Stage::Dynamics),
            sys.getRigidBodyForces(s, SimTK::Stage::Dynamics), udot, residual);
        /* the pin's q is minus the joint's angle: a torque τ (M sign) acts as -τ */
        for (int j = 0; j < n; j++)
            tone[j] = -residual[pins()[j].getFirstUIndex(s)];
        check(hn_controller_hold(ctl_.get(), q.data(), tone.data(), n));
        parts_.forgetControl();
        s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    }
    /* T1's acceleration at A's origin (gravity excluded) at s (realized to
     * Acceleration), for the reflex's onset; or the host's own numbers. */
    void noteT1Acceleration(const SimTK::State &s) const
    {
        SimTK::Vec3 a = t1_.findStationAccelerationInGround(s, X_T1A_.p());
        t1Acceleration(s.getTime(), std::hypot(a[0], a[1]));
    }
    void t1Acceleration(double t, double acc_mps2) const
    {
        if (!ctl_)
            return;
        check(hn_controller_t1_acceleration(ctl_.get(), t, acc_mps2));
        parts_.forgetControl();
    }
    /* When the reflex's excitation starts (host's time; INFINITY: not yet). */
    double reflexStart() const { return ctl_ ? hn_controller_reflex_start(ctl_.get()) : INFINITY; }
    /* The controller's states at s: Padé states, a_e, a_f, a_r (control.h). */
    std::vector<double> controlStates(const SimTK::State &s) const
    {
        std::vector<double> z(parts_.controlStates());
        parts_.getControlStates(s, z.data());
        return z;
    }

    int jointCount() const { return parts_.count(); }
    const SimTK::MobilizedBody::Pin &pin(int j) const { return pins().at(j); } /* C7/T1 first */
    const SimTK::MobilizedBody::Pin &head() const { return pins().back(); }
    double stiffnessScale() const { return scale_; }

    /* Joint angles (rad, flexion +, from the neutral posture) and rates. */
    void setJoints(SimTK::State &s, const double *angle_rad, const double *rate_radps) const
    {
        for (size_t j = 0; j < pins().size(); j++) {
            pins()[j].setOneQ(s, 0, -angle_rad[j]);
            pins()[j].setOneU(s, 0, rate_radps ? -rate_radps[j] : 0.0);
        }
    }
    void getJoints(const SimTK::State &s, double *angle_rad, double *rate_radps) const
    {
        for (size_t j = 0; j < pins().size(); j++) {
            angle_rad[j] = -pins()[j].getOneQ(s, 0);
            if (rate_radps)
                rate_radps[j] = -pins()[j].getOneU(s, 0);
        }
    }

    /* c(t) at the host's time t, N·m·s/rad (without the reflex's part:
     * with posture+reflex c(0), which the reflex's activation raises). */
    double damping(double t) const
    {
        Options o = opts_;
        o.passive = o.passive || control() == HN_CONTROL_POSTURE_REFLEX;
        return damping_at(model_, o, t);
    }
    /* The knots of c(t) in the host's time within (t0, t1) (none with
     * posture+reflex, whose base c is c(0)), and the reflex's start there
     * once known (its excitation steps). */
    std::vector<double> dampingKnots(double t0, double t1) const
    {
        double k[64];
        int n = opts_.passive || control() == HN_CONTROL_POSTURE_REFLEX
                  ? 0
                  : hn_force_damping_knots(model_, opts_.case_number, t0 - opts_.impact_time_s,
                                           t1 - opts_.impact_time_s, k, 64);
        std::vector<double> out;
        for (int i = 0; i < n; i++)
            out.push_back(k[i] + opts_.impact_time_s);
        double r = reflexStart();
        if (control() == HN_CONTROL_POSTURE_REFLEX && r > t0 && r < t1)
            out.push_back(r);
        return out;
    }

    /* The load the neck exerts on T1 at A's origin (T1's anatomical
     * centre), in Ground's X-Y plane: fx, fy (N) and the moment about +Z
     * (N·m, extension positive in this frame). Stage::Acceleration. */
    void t1LoadInGround(const SimTK::State &s, double load[3]) const
    {
        const SimTK::MobilizedBody::Pin &c7 = pins().front();
        SimTK::SpatialVec r = c7.findMobilizerReactionOnParentAtFInGround(s);
        SimTK::Vec3 joint = c7.getInboardFrame(s).p(); /* F's origin in T1's frame */
        SimTK::Vec3 pj = t1_.findStationLocationInGround(s, joint);
        SimTK::Vec3 pc = t1_.findStationLocationInGround(s, X_T1A_.p());
        SimTK::Vec3 m = r[0] + (pj - pc) % r[1];
        load[0] = r[1][0];
        load[1] = r[1][1];
        load[2] = m[2];
    }

    /* Head CG position in Ground, and the head's angle about Z in Ground. */
    SimTK::Vec3 headCgInGround(const SimTK::State &s) const
    {
        hn_body_info b;
        hn_model_body(model_, jointCount() - 1, &b);
        return head().findStationLocationInGround(s, SimTK::Vec3(b.com_m[0], b.com_m[1], 0));
    }

  private:
    const std::vector<SimTK::MobilizedBody::Pin> &pins() const { return parts_.pins(); }

    /* The stiffness scale: the option's, else the case's. */
    static double case_scale(const hn_model *model, const Options &opts)
    {
        hn_case_info ci;
        if (!model || hn_model_case_info(model, opts.case_number, &ci) != HN_OK)
            throw std::runtime_error(std::string("headneck::SimbodyNeck: ") + hn_last_error());
        return opts.stiffness_scale > 0 ? opts.stiffness_scale : ci.stiffness_scale;
    }
    /* c(t) on the host's clock: the case's reflex pattern from the impact's onset. */
    static double damping_at(const hn_model *model, const Options &opts, double t)
    {
        return hn_force_damping(model, opts.case_number, opts.passive ? 1 : 0, opts.damping_factor,
                                t - opts.impact_time_s);
    }
    static void check(hn_status st)
    {
        if (st != HN_OK)
            throw std::runtime_error(std::string("headneck::SimbodyNeck: ") + hn_last_error());
    }
    typedef std::shared_ptr<hn_controller> Controller;
    /* The options' controller, or none. */
    static Controller controller(const hn_model *model, const Options &opts)
    {
        hn_control_mode mode = opts.control;
        if (mode == HN_CONTROL_DEFAULT)
            mode = hn_model_control_mode(model);
        if (mode == HN_CONTROL_NONE)
            return Controller();
        hn_controller *c = nullptr;
        check(hn_controller_create(model, mode, &c));
        return Controller(c, hn_controller_free);
    }
    /* What the force elements compute with: the options' damping factor on
     * c(t) and on the end stops' damping alike; the controller's states,
     * torques and reflex damping (on c(0): the reflex drives c instead). */
    static NeckLaws laws(const hn_model *model, const Options &opts, double scale,
                         const Controller &ctl)
    {
        NeckLaws l;
        l.model = model;
        l.stiffness_scale = scale;
        l.stop_factor = opts.damping_factor;
        Options o = opts;
        if (ctl && hn_controller_mode(ctl.get()) == HN_CONTROL_POSTURE_REFLEX)
            o.passive = true;
        l.damping = [model, o](double t) { return damping_at(model, o, t); };
        if (ctl) {
            l.control.states = HN_CONTROLLER_STATES;
            l.control.initial.assign(HN_CONTROLLER_STATES, 0.0);
            l.control.eval = [ctl](double t, const double *y, double c_base, double *torque,
                                   double *zdot, double *c) {
                check(hn_controller_eval(ctl.get(), t, y, c_base, torque, zdot, c));
            };
        }
        return l;
    }

    const hn_model *model_;
    Options opts_;
    const SimTK::SimbodyMatterSubsystem *matter_;
    SimTK::MobilizedBody t1_;
    SimTK::Transform X_T1A_;
    double scale_ = 0.0;
    Controller ctl_;
    NeckParts parts_;
};

} // namespace headneck

#endif /* HEADNECK_SIMBODY_H */
