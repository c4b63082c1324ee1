/*
 * simbody_neck.h - the neck's bodies, pins and force elements added to a
 * Simbody system (C++, header only): the one builder behind the library's
 * own Simbody system (dynamics.cpp, under a T1 whose motion it prescribes)
 * and the monolithic attachment for Simbody hosts
 * (plugin/headneck_simbody.h, under the host's T1). It uses only
 * headneck.h's public functions, so a host compiles it against its own
 * Simbody: the bodies from hn_model_body and hn_model_joint_in_parent, the
 * torques from hn_force_spring_torque, hn_force_spring_energy and
 * hn_force_damper_torque (docs/model.md §4). The same joint state gives the same
 * numbers to the last bit in either system.
 *
 * Frames. The attachment frame A is fixed on the parent body (T1): origin
 * at T1's anatomical centre, X forward (x of the model frame M), Y up
 * (z of M), Z = -y of M, so the sagittal plane is X-Y. A body frame's
 * origin is its lower joint and it is parallel to A at the neutral posture
 * (every q = 0). The pins turn about Z: a pin's q is minus the joint's angle
 * in M's sign (flexion positive), and a torque in M's sign acts on the
 * pin's q as its negative.
 *
 * The active neck (docs/model.md §17), if NeckLaws::control has one: its
 * states (z) are continuous states of a subsystem of their own in the
 * system, so the system's integrator integrates them with the joints; the
 * controller's function gives, at the system's state, their rates, the
 * active torque at every joint (a third force element) and the dampers'
 * coefficient (the reflex). z is written with State::updZ, which notifies
 * the cache entries that depend on z (none in the neck's systems).
 *
 * Bodies: mass, CG and pitch inertia from the model; for a disc the inertia
 * about the axis along the spine (≈ Y) is m r²/2 (capped at twice the pitch
 * inertia, the triangle inequality) and the other transverse one equals the
 * pitch inertia (neither matters in the plane, but Simbody wants a physical
 * inertia); the head (r = 0) has the pitch inertia about every axis.
 */
#ifndef HN_SIMBODY_NECK_H
#define HN_SIMBODY_NECK_H

#include "headneck.h"

#include "Simbody.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace headneck
{

/* What the force elements compute with. */
struct NeckLaws {
    const hn_model *model = nullptr; /* borrowed: must outlive the system */
    double stiffness_scale = 1.0;    /* s of docs/model.md §4 */
    double stop_factor = 1.0;        /* multiplies the end stops' damping (0: elastic stops) */
    /* c(t), N·m·s/rad, at the system's time t (s); empty: no damping */
    std::function<double(double t_s)> damping;
    /* The active neck (docs/model.md §17): a controller whose `states`
     * continuous states (z) live in the system (a subsystem of their own,
     * integrated by the system's integrator with the joints), and which at
     * time t and y = [θ (n), θ̇ (n), z (states)] gives the active torque on
     * every joint's upper body (N·m, M sign), z's rates and the dampers'
     * coefficient from c_base = damping(t) (the reflex's c). states = 0:
     * none, and no subsystem or force element for it. */
    struct Control {
        int states = 0;
        std::vector<double> initial; /* z of the default state (size states) */
        std::function<void(double t, const double *y, double c_base, double *torque, double *zdot,
                           double *c)>
            eval;
    } control;
};

/* The bodies C7 .. C1 and the head on pins under a parent body, and the
 * spring and the damper at every joint (two Force::Custom elements). */
class NeckParts
{
  public:
    /* Add them under `parent` (T1) at frame X_PA (A in the parent's body
     * frame). Throws std::runtime_error if the model cannot be read. */
    NeckParts(SimTK::GeneralForceSubsystem &forces, const SimTK::MobilizedBody &parent,
              const SimTK::Transform &X_PA, const NeckLaws &laws)
        : laws_(laws), slots_(std::make_shared<Slots>())
    {
        const int nb = hn_model_body_count(laws.model);
        if (!laws.model || nb < 1)
            throw std::runtime_error("headneck::NeckParts: no model");
        SimTK::MobilizedBody up = parent;
        for (int k = 0; k < nb; k++) {
            hn_body_info b;
            double jp[2];
            if (hn_model_body(laws.model, k, &b) != HN_OK ||
                hn_model_joint_in_parent(laws.model, k, jp) != HN_OK)
                throw std::runtime_error(std::string("headneck::NeckParts: ") + hn_last_error());
            SimTK::Transform joint(SimTK::Vec3(jp[0], jp[1], 0.0));
            SimTK::MobilizedBody::Pin pin(up, k == 0 ? X_PA * joint : joint,
                                          SimTK::Body::Rigid(mass_properties(b)),
                                          SimTK::Transform());
            pins_.push_back(pin);
            up = pin;
        }
        if (laws_.control.states > 0) {
            if ((int)laws_.control.initial.size() != laws_.control.states || !laws_.control.eval)
                throw std::runtime_error("headneck::NeckParts: a controller without its "
                                         "initial states or its function");
            point_ = std::make_shared<ControlPoint>(laws_, pins_, slots_);
            SimTK::Subsystem sub;
            sub.adoptSubsystemGuts(new ControlStates(point_));
            point_->subsystem = forces.updSystem().adoptSubsystem(sub);
        }
        SimTK::Force::Custom(forces, new Springs(laws_, pins_, slots_));
        SimTK::Force::Custom(forces, new Dampers(laws_, pins_, slots_, point_));
        if (point_)
            SimTK::Force::Custom(forces, new Actives(point_));
    }

    int count() const { return (int)pins_.size(); }
    /* The pins, C7/T1 first: joint j turns body j (the head last) on its parent. */
    const std::vector<SimTK::MobilizedBody::Pin> &pins() const { return pins_; }
    const NeckLaws &laws() const { return laws_; }

    /* Optional, for speed: after the system's realizeModel, record where
     * the pins' q and u live in `s` (and so in every state of the system),
     * so that the force elements read and write them by index instead of
     * through the pins' accessors (the same numbers either way). The
     * library's own system binds; the attachment leaves them unbound, since
     * the host realizes its system when it likes. */
    void bind(const SimTK::State &s)
    {
        Slots k;
        for (const SimTK::MobilizedBody::Pin &pin : pins_) {
            k.q.push_back(pin.getFirstQIndex(s));
            k.u.push_back(pin.getFirstUIndex(s));
        }
        *slots_ = k;
    }
    /* Where joint j's u lives (after bind). */
    int uIndex(int j) const { return slots_->u.at(j); }

    /* The controller's states in s (laws().control.states of them; none
     * without a controller). Setting them invalidates s from Stage::Dynamics. */
    int controlStates() const { return point_ ? laws_.control.states : 0; }
    void setControlStates(SimTK::State &s, const double *z) const
    {
        if (!point_)
            return;
        SimTK::Vector &v = s.updZ(point_->subsystem);
        for (int k = 0; k < laws_.control.states; k++)
            v[k] = z[k];
    }
    /* Forget the controller's last evaluation: for a caller that changes
     * what laws().control.eval computes (its posture, tone, reflex start)
     * or c(t) between evaluations at the same state. */
    void forgetControl() const
    {
        if (point_)
            point_->forget();
    }
    void getControlStates(const SimTK::State &s, double *z) const
    {
        if (!point_)
            return;
        const SimTK::Vector &v = s.getZ(point_->subsystem);
        for (int k = 0; k < laws_.control.states; k++)
            z[k] = v[k];
    }

  private:
    struct Slots {
        std::vector<int> q, u; /* empty until bind */
    };
    typedef std::vector<SimTK::MobilizedBody::Pin> Pins;

    static SimTK::MassProperties mass_properties(const hn_body_info &b)
    {
        double Ip = b.pitch_inertia_kgm2;
        double Iaxial = b.radius_m > 0 ? 0.5 * b.mass_kg * b.radius_m * b.radius_m : Ip;
        if (Iaxial > 2 * Ip)
            Iaxial = 2 * Ip;
        SimTK::Inertia Icg(Ip, Iaxial, Ip);
        SimTK::Vec3 com(b.com_m[0], b.com_m[1], 0.0);
        return SimTK::MassProperties(b.mass_kg, com, Icg.shiftFromMassCenter(com, b.mass_kg));
    }

    /* A joint's angle and rate (M sign) and the torque (M sign) onto the
     * pin's generalized force, by index once bound, else by accessor. */
    class Joints
    {
      public:
        Joints(const Pins &pins, const std::shared_ptr<const Slots> &slots)
            : pins_(pins), slots_(slots)
        {
        }
        size_t size() const { return pins_.size(); }
        bool bound() const { return slots_->q.size() == pins_.size(); }
        double angle(const SimTK::State &s, size_t j) const
        {
            return bound() ? -s.getQ()[slots_->q[j]] : -pins_[j].getOneQ(s, 0);
        }
        double rate(const SimTK::State &s, size_t j) const
        {
            return bound() ? -s.getU()[slots_->u[j]] : -pins_[j].getOneU(s, 0);
        }
        void apply(const SimTK::State &s, size_t j, double tau, SimTK::Vector &mobility) const
        {
            if (bound())
                mobility[slots_->u[j]] -= tau;
            else
                pins_[j].applyOneMobilityForce(s, 0, -tau, mobility);
        }

      private:
        Pins pins_;
        std::shared_ptr<const Slots> slots_;
    };

    /* The controller at a state: y gathered from the state (the joints and
     * the controller's states), evaluated once per distinct (t, y) and kept
     * for the force elements and the states' rates that ask at the same
     * state (the controller is a function of (t, y) alone). */
    struct ControlPoint {
        struct Out {
            std::vector<double> torque, zdot;
            double c = 0.0;
        };
        NeckLaws laws;
        Joints joints;
        SimTK::SubsystemIndex subsystem;
        ControlPoint(const NeckLaws &l, const Pins &pins, const std::shared_ptr<const Slots> &slots)
            : laws(l), joints(pins, slots)
        {
        }
        const Out &at(const SimTK::State &s) const
        {
            const int n = (int)joints.size(), nz = laws.control.states;
            y_.resize(2 * n + nz);
            for (int j = 0; j < n; j++) {
                y_[j] = joints.angle(s, j);
                y_[n + j] = joints.rate(s, j);
            }
            const SimTK::Vector &z = s.getZ(subsystem);
            for (int k = 0; k < nz; k++)
                y_[2 * n + k] = z[k];
            double t = s.getTime();
            if (valid_ && t == t_ && y_ == last_y_)
                return out_;
            out_.torque.assign(n, 0.0);
            out_.zdot.assign(nz, 0.0);
            double c_base = laws.damping ? laws.damping(t) : 0.0;
            laws.control.eval(t, y_.data(), c_base, out_.torque.data(), out_.zdot.data(), &out_.c);
            t_ = t;
            last_y_ = y_;
            valid_ = true;
            return out_;
        }
        /* The next state evaluates afresh (the controller's function changed). */
        void forget() const { valid_ = false; }

      private:
        mutable std::vector<double> y_, last_y_;
        mutable double t_ = 0.0;
        mutable bool valid_ = false;
        mutable Out out_;
    };

    /* The intervertebral spring at every joint (conservative: its potential
     * energy counts in the system's energy). */
    class Springs : public SimTK::Force::Custom::Implementation
    {
      public:
        Springs(const NeckLaws &laws, const Pins &pins, const std::shared_ptr<const Slots> &slots)
            : laws_(laws), joints_(pins, slots)
        {
        }
        void calcForce(const SimTK::State &s, SimTK::Vector_<SimTK::SpatialVec> &,
                       SimTK::Vector_<SimTK::Vec3> &, SimTK::Vector &mobility) const override
        {
            for (size_t j = 0; j < joints_.size(); j++)
                joints_.apply(s, j,
                              hn_force_joint_spring_torque(
                                  laws_.model, (int)j, laws_.stiffness_scale, joints_.angle(s, j)),
                              mobility);
        }
        SimTK::Real calcPotentialEnergy(const SimTK::State &s) const override
        {
            double e = 0.0;
            for (size_t j = 0; j < joints_.size(); j++)
                e += hn_force_joint_spring_energy(laws_.model, (int)j, laws_.stiffness_scale,
                                                  joints_.angle(s, j));
            return e;
        }
        bool dependsOnlyOnPositions() const override { return true; }

      private:
        NeckLaws laws_;
        Joints joints_;
    };

    /* The damper at every joint: c(t) plus the end stop's Hunt-Crossley
     * dissipation, zero inside the range of motion (no potential energy). */
    class Dampers : public SimTK::Force::Custom::Implementation
    {
      public:
        Dampers(const NeckLaws &laws, const Pins &pins, const std::shared_ptr<const Slots> &slots,
                const std::shared_ptr<ControlPoint> &point)
            : laws_(laws), joints_(pins, slots), point_(point)
        {
        }
        void calcForce(const SimTK::State &s, SimTK::Vector_<SimTK::SpatialVec> &,
                       SimTK::Vector_<SimTK::Vec3> &, SimTK::Vector &mobility) const override
        {
            double c = point_ ? point_->at(s).c : laws_.damping ? laws_.damping(s.getTime()) : 0.0;
            for (size_t j = 0; j < joints_.size(); j++)
                joints_.apply(s, j,
                              hn_force_joint_damper_torque(laws_.model, (int)j, c,
                                                           laws_.stop_factor, joints_.angle(s, j),
                                                           joints_.rate(s, j)),
                              mobility);
        }
        SimTK::Real calcPotentialEnergy(const SimTK::State &) const override { return 0.0; }

      private:
        NeckLaws laws_;
        Joints joints_;
        std::shared_ptr<ControlPoint> point_;
    };

    /* The active torque at every joint (no potential energy: the
     * controller's work is not the system's). */
    class Actives : public SimTK::Force::Custom::Implementation
    {
      public:
        explicit Actives(const std::shared_ptr<ControlPoint> &point) : point_(point) {}
        void calcForce(const SimTK::State &s, SimTK::Vector_<SimTK::SpatialVec> &,
                       SimTK::Vector_<SimTK::Vec3> &, SimTK::Vector &mobility) const override
        {
            const ControlPoint::Out &o = point_->at(s);
            for (size_t j = 0; j < point_->joints.size(); j++)
                point_->joints.apply(s, j, o.torque[j], mobility);
        }
        SimTK::Real calcPotentialEnergy(const SimTK::State &) const override { return 0.0; }

      private:
        std::shared_ptr<ControlPoint> point_;
    };

    /* The controller's states as a subsystem of the system: allocated with
     * the topology, their rates computed with the accelerations (from the
     * state alone: time, joints and the states themselves). */
    class ControlStates : public SimTK::Subsystem::Guts
    {
      public:
        explicit ControlStates(const std::shared_ptr<ControlPoint> &point)
            : SimTK::Subsystem::Guts("headneck control", "1"), point_(point)
        {
        }
        SimTK::Subsystem::Guts *cloneImpl() const override { return new ControlStates(*this); }
        int realizeSubsystemTopologyImpl(SimTK::State &s) const override
        {
            const std::vector<double> &z0 = point_->laws.control.initial;
            SimTK::Vector z((int)z0.size());
            for (int k = 0; k < (int)z0.size(); k++)
                z[k] = z0[k];
            s.allocateZ(getMySubsystemIndex(), z);
            return 0;
        }
        int realizeSubsystemAccelerationImpl(const SimTK::State &s) const override
        {
            const ControlPoint::Out &o = point_->at(s);
            SimTK::Vector &zdot = s.updZDot(getMySubsystemIndex());
            for (int k = 0; k < (int)o.zdot.size(); k++)
                zdot[k] = o.zdot[k];
            return 0;
        }

      private:
        std::shared_ptr<ControlPoint> point_;
    };

    NeckLaws laws_;
    Pins pins_;
    std::shared_ptr<Slots> slots_;
    std::shared_ptr<ControlPoint> point_; /* the controller's, if any */
};

} // namespace headneck

#endif /* HN_SIMBODY_NECK_H */
