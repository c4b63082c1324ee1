/*
 * dynamics.cpp - the thin Simbody layer (see dynamics.h). Everything here is
 * plumbing: the bodies, pins and force elements come from the one builder
 * that the Simbody attachment uses too (model/simbody_neck.h), the force
 * laws are the plain C functions of forces.c, the geometry comes compiled
 * from the model file.
 *
 * Frames: Simbody's plane is X-Y of frame B with X = x_M, Y = z_M and
 * Z = -y_M. A Simbody angle about Z is therefore -θ_M (extension positive)
 * and a generalized force on a pin's q is minus the torque in M's sign.
 */
#include "model/dynamics.h"

#include "model/chain.h"
#include "model/contact.h"
#include "model/simbody_neck.h"

#include "Simbody.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <vector>

using namespace SimTK;

namespace
{

/* A pose, rate or acceleration of T1 from M to B: (x, z, θ_M) -> (θ_B = -θ_M,
 * X = x, Y = z). */
void m_to_b(const double m[3], double *b)
{
    b[0] = -m[2];
    b[1] = m[0];
    b[2] = m[1];
}

/* T1's motion: prescribed at position level so that T1 follows the input
 * exactly; Planar q = [angle about Z, X, Y] in B. Simbody asks for the
 * position, its rate and its second derivative at three stages of one
 * realization; the callback is evaluated once per time and the three are
 * kept until the time changes or hn_dyn loads a new state (forget()). */
class T1Motion : public Motion::Custom::Implementation
{
  public:
    T1Motion(hn_t1_motion_fn fn, void *data) : fn_(fn), data_(data) {}
    Motion::Level getLevel(const State &) const override { return Motion::Position; }
    void calcPrescribedPosition(const State &s, int, Real *q) const override
    {
        m_to_b(eval(s.getTime())->p, q);
    }
    void calcPrescribedPositionDot(const State &s, int, Real *qdot) const override
    {
        m_to_b(eval(s.getTime())->v, qdot);
    }
    void calcPrescribedPositionDotDot(const State &s, int, Real *qdotdot) const override
    {
        m_to_b(eval(s.getTime())->a, qdotdot);
    }
    void forget() const { cached_ = false; }
    long evaluations() const { return evaluations_; }

  private:
    struct motion {
        double p[3], v[3], a[3];
    };
    const motion *eval(double t) const
    {
        if (!cached_ || t != cached_t_) {
            motion &m = cache_;
            if (fn_) {
                fn_(t, m.p, m.v, m.a, data_);
            } else {
                for (int i = 0; i < 3; i++)
                    m.p[i] = m.v[i] = m.a[i] = 0.0;
            }
            cached_t_ = t;
            cached_ = true;
            evaluations_++;
        }
        return &cache_;
    }
    hn_t1_motion_fn fn_;
    void *data_;
    mutable motion cache_;
    mutable double cached_t_ = 0.0;
    mutable bool cached_ = false;
    mutable long evaluations_ = 0;
};

Vec3 station(const double p[2]) { return Vec3(p[0], p[1], 0.0); }

} // namespace

/* The head's state in B from Simbody (CG, its velocity, angle and rate
 * about Z; the angle as the chain sums it, T1's q plus the pins'). */
struct HeadState {
    double cg[2], cg_v[2], angle, omega;
};

static HeadState head_state(const State &s, const MobilizedBody::Planar &t1,
                            const std::vector<MobilizedBody::Pin> &pins, const hn_body &hb)
{
    HeadState h;
    const MobilizedBody::Pin &head = pins.back();
    Vec3 cg = head.findStationLocationInGround(s, station(hb.com_m));
    Vec3 v = head.findStationVelocityInGround(s, station(hb.com_m));
    h.angle = t1.getOneQ(s, 0);
    for (const MobilizedBody::Pin &p : pins)
        h.angle += p.getOneQ(s, 0);
    h.omega = head.getBodyAngularVelocity(s)[2];
    for (int k = 0; k < 2; k++) {
        h.cg[k] = cg[k];
        h.cg_v[k] = v[k];
    }
    return h;
}

/* The external load on the head as a Simbody force element: the same
 * function (dynamics.h hn_head_load_fn) at the head's state, as a force at
 * the head's CG and a torque on the head. */
class HeadLoad : public Force::Custom::Implementation
{
  public:
    HeadLoad(const hn_dyn *d, const MobilizedBody::Planar &t1,
             const std::vector<MobilizedBody::Pin> &pins)
        : d_(d), t1_(t1), pins_(pins)
    {
    }
    void calcForce(const State &s, Vector_<SpatialVec> &bodyForces, Vector_<Vec3> &,
                   Vector &) const override;
    Real calcPotentialEnergy(const State &) const override { return 0.0; }
    bool dependsOnlyOnPositions() const override { return false; }

  private:
    const hn_dyn *d_;
    MobilizedBody::Planar t1_;
    std::vector<MobilizedBody::Pin> pins_;
};

/* The Simbody system (the model of record), built when first needed: at
 * creation for HN_DYNAMICS_SIMBODY, for the RungeKuttaMerson cross-check,
 * or by hn_dyn_check_chain. */
struct SimbodyRep {
    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    GeneralForceSubsystem forces;
    MobilizedBody::Planar t1;
    std::unique_ptr<headneck::NeckParts> neck; /* the pins and force elements */
    std::vector<MobilizedBody::Pin> pins;      /* neck's, C7/T1 first */
    std::vector<int> u;                        /* where each pin's u lives */
    const T1Motion *t1motion = nullptr;
    Force::Gravity gravity; /* params.gravity_settable only */
    State state;
    Matrix mass; /* scratch for the Jacobian */
    /* the (t, y) last loaded into the state */
    double loaded_t = 0.0;
    std::vector<double> loaded_y;
    /* 1: a call at the (t, y) last loaded uses the state as realised (the
     * chain check, whose T1 motion, damping and loads are fixed functions
     * of (t, y): one realisation for its derivatives, observation and
     * load on T1); 0: every call loads afresh (a caller's T1 motion,
     * damping and gravity may change between calls at one (t, y)) */
    bool reuse_state = false;

    SimbodyRep() : matter(system), forces(system) {}

    /* Load (t, y) into the state, T1's prescribed q and u included. The
     * writes go through the mobilizers (compiled into Simbody): State's
     * inline writers (updQ, updU) invalidate cache entries whose layout
     * depends on NDEBUG, and Debian builds Simbody without it, so inlining
     * them here under a -DNDEBUG build corrupts the state. Reads of q, u
     * and u̇ (plain members) are safe inline. */
    void load(double t, const double *y)
    {
        int n = (int)pins.size();
        loaded_t = t;
        loaded_y.assign(y, y + 2 * n);
        t1motion->forget();
        state.setTime(t);
        for (int j = 0; j < n; j++) {
            pins[j].setOneQ(state, 0, -y[j]);
            pins[j].setOneU(state, 0, -y[n + j]);
        }
        if (neck->controlStates() > 0) {
            neck->setControlStates(state, y + 2 * n);
            neck->forgetControl(); /* the caller may have changed its controller */
        }
        system.prescribe(state);
    }
    /* (t, y) in the state, loaded afresh unless reuse_state holds it */
    void at(double t, const double *y)
    {
        if (!reuse_state || !holds(t, y))
            load(t, y);
    }
    bool holds(double t, const double *y) const
    {
        return t == loaded_t && !loaded_y.empty() &&
               std::memcmp(y, loaded_y.data(), loaded_y.size() * sizeof *y) == 0;
    }
};

struct hn_dyn {
    const hn_model *model;
    hn_dyn_params params;
    int n = 0;
    double g[2] = {0, 0}; /* gravity, (x, z) of M = (X, Y) of B */
    std::unique_ptr<SimbodyRep> sb;
    /* the chain's last evaluation; its mass matrix, at the angles chain_q */
    bool chain_M_valid = false;
    double chain_q[HN_MAX_BODIES];
    double chain_M[HN_MAX_BODIES * HN_MAX_BODIES];
    double chain_udot[HN_MAX_BODIES];
    hn_chain_point chain_p;
    double chain_t = 0.0;                  /* the time of the chain's evaluation */
    double chain_head_load[3] = {0, 0, 0}; /* its external load on the head, M */
    /* the joints' spring and damper torques of the last chain_eval (M's
     * sign, on the upper body), for the observation at the same (t, y) */
    double chain_spring[HN_MAX_BODIES] = {}, chain_damper[HN_MAX_BODIES] = {};
    /* the controller at the (t, y) of the last evaluation (params.control) */
    hn_control_out ctl;
    double ctl_y[HN_MAX_STATE];

    hn_dyn(const hn_model *m, const hn_dyn_params &p) : model(m), params(p), n(m->nbody)
    {
        g[1] = -p.gravity_mps2;
    }
    bool simbody_engine() const { return params.dynamics == HN_DYNAMICS_SIMBODY; }

    /* The force laws for the chain, the observation and the Jacobian: the
     * functions, and so the numbers, of the Simbody system's force elements
     * (forces.c). Angles and torques in M's sign. */
    double coefficient(double t) const
    {
        double c = params.damping ? params.damping(t, params.damping_data) : 0.0;
        return params.control ? hn_control_damping(params.control, ctl_y, c) : c;
    }
    /* The controller at (t, y), for the force laws that follow (a no-op
     * without one). */
    void control_at(double t, const double *y)
    {
        if (!params.control)
            return;
        std::memcpy(ctl_y, y, (2 * n + HN_CONTROL_STATES) * sizeof *y);
        hn_control_eval(params.control, t, y, &ctl);
    }
    double active_torque(int j) const { return params.control ? ctl.torque_Nm[j] : 0.0; }
    double spring_torque(int j, double th) const
    {
        return hn_force_joint_spring_torque(model, j, params.stiffness_scale, th);
    }
    double damper_torque(int j, double c, double th, double rate) const
    {
        return hn_force_joint_damper_torque(model, j, c, params.stop_damping_factor, th, rate);
    }
    /* both, from one evaluation of the joint's law (the same values) */
    void passive_torques(int j, double c, double th, double rate, double *spring,
                         double *damper) const
    {
        hn_force_joint_torques(model, j, params.stiffness_scale, c, params.stop_damping_factor, th,
                               rate, spring, damper);
    }
    /* d(spring torque)/dθ; the damping coefficient at θ given c(t), and its d/dθ */
    double spring_stiffness(int j, double th) const
    {
        return hn_force_joint_spring_stiffness(model, j, params.stiffness_scale, th);
    }
    double total_damping(int j, double c, double th) const
    {
        return hn_force_joint_damping(model, j, c, params.stop_damping_factor, th);
    }
    double damping_slope(int j, double th) const
    {
        return params.stop_damping_factor * hn_force_joint_stop_damping_slope(model, j, th);
    }
    /* The external load on the head in M from the head's state in B (CG
     * (X, Y), angle and rate about Z); load in M (fx, fz, my flexion +). */
    void head_load_m(double t, const double cg[2], const double cg_v[2], double angle_b,
                     double omega_b, double load[3]) const
    {
        const double pose[3] = {cg[0], cg[1], -angle_b}, vel[3] = {cg_v[0], cg_v[1], -omega_b};
        params.head_load(t, pose, vel, load, params.head_load_data);
    }
};

/* The chain's head-load callback: the head's state from the point, the
 * load back in B (force at the CG, moment about Z = -y_M). */
static void chain_head_load(const hn_chain_point *p, double load[3], void *user)
{
    hn_dyn *d = static_cast<hn_dyn *>(user);
    const int c = p->n;
    d->head_load_m(d->chain_t, p->cg[c], p->cg_v[c], p->angle[c], p->omega[c], d->chain_head_load);
    load[0] = d->chain_head_load[0];
    load[1] = d->chain_head_load[1];
    load[2] = -d->chain_head_load[2];
}

static void build(hn_dyn *d);

void HeadLoad::calcForce(const State &s, Vector_<SpatialVec> &bodyForces, Vector_<Vec3> &,
                         Vector &) const
{
    const hn_body &hb = d_->model->body[d_->n - 1];
    HeadState h = head_state(s, t1_, pins_, hb);
    double load[3];
    d_->head_load_m(s.getTime(), h.cg, h.cg_v, h.angle, h.omega, load);
    const MobilizedBody::Pin &head = pins_.back();
    head.applyForceToBodyPoint(s, station(hb.com_m), Vec3(load[0], load[1], 0.0), bodyForces);
    head.applyBodyTorque(s, Vec3(0.0, 0.0, -load[2]), bodyForces);
}

/* The Simbody system, built on first use. */
static SimbodyRep &simbody(hn_dyn *d)
{
    if (!d->sb)
        build(d);
    return *d->sb;
}

/* T1's pose, velocity and acceleration at t for the chain (its B axes;
 * zero without a motion). */
static hn_chain_t1 chain_t1(const hn_dyn *d, double t)
{
    hn_chain_t1 t1 = {};
    double pm[3] = {0, 0, 0}, vm[3] = {0, 0, 0}, am[3] = {0, 0, 0};
    if (d->params.t1_motion)
        d->params.t1_motion(t, pm, vm, am, d->params.t1_data);
    m_to_b(pm, t1.q);
    m_to_b(vm, t1.v);
    m_to_b(am, t1.a);
    return t1;
}

/* The chain at (t, y): T1's motion, the joints' torques from the force
 * laws, the accelerations, and (with_point) the kinematics and loads at
 * those accelerations into d->chain_p. Evaluated afresh
 * on every call: T1's motion, c(t) and gravity are the caller's and may
 * change between calls at the same (t, y) (a host's new step, settling and
 * impact); only the mass matrix, a function of the angles alone, is kept
 * for the Jacobian. */
static int chain_eval(hn_dyn *d, double t, const double *y, bool with_point)
{
    const int n = d->n;
    hn_chain_t1 t1 = chain_t1(d, t);
    double q[HN_MAX_BODIES], u[HN_MAX_BODIES], tau[HN_MAX_BODIES];
    d->control_at(t, y);
    double c = d->coefficient(t);
    for (int j = 0; j < n; j++) {
        q[j] = -y[j];
        u[j] = -y[n + j];
        /* the torques on the upper body in M's sign, then on Simbody's q */
        d->passive_torques(j, c, y[j], y[n + j], &d->chain_spring[j], &d->chain_damper[j]);
        tau[j] = -(d->chain_spring[j] + d->chain_damper[j]);
        if (d->params.control)
            tau[j] -= d->active_torque(j);
    }
    d->chain_M_valid = false;
    d->chain_t = t;
    for (int k = 0; k < 3; k++)
        d->chain_head_load[k] = 0.0;
    hn_chain_head_load_fn hl = d->params.head_load ? chain_head_load : nullptr;
    if (hn_chain_forward(d->model, &t1, d->g, q, u, tau, hl, d, d->chain_udot, d->chain_M,
                         with_point ? &d->chain_p : nullptr) != 0) {
        hn_error(HN_ERR_SOLVER, "dynamics: the mass matrix is not positive definite at t = %g s",
                 t);
        return -1;
    }
    std::memcpy(d->chain_q, y, n * sizeof *y);
    d->chain_M_valid = true;
    return 0;
}

static void build(hn_dyn *d)
{
    std::unique_ptr<SimbodyRep> rep(new SimbodyRep());
    SimbodyRep &r = *rep;
    /* T1: its mass is immaterial (motion prescribed, docs/model.md §2); a nominal one. */
    Body::Rigid t1body(
        MassProperties(HN_T1_NOMINAL_MASS_KG, Vec3(0),
                       UnitInertia(HN_T1_NOMINAL_INERTIA_KGM2 / HN_T1_NOMINAL_MASS_KG)));
    r.t1 = MobilizedBody::Planar(r.matter.Ground(), Transform(), t1body, Transform());
    T1Motion *motion = new T1Motion(d->params.t1_motion, d->params.t1_data);
    r.t1motion = motion;
    Motion::Custom(r.t1, motion);
    if (d->params.gravity_settable)
        r.gravity = Force::Gravity(r.forces, r.matter, Vec3(d->g[0], d->g[1], 0));
    else if (d->params.gravity_mps2 != 0.0)
        Force::UniformGravity(r.forces, r.matter, Vec3(0, -d->params.gravity_mps2, 0));
    /* the neck under T1 at its anatomical frame (B = A here) */
    headneck::NeckLaws laws;
    laws.model = d->model;
    laws.stiffness_scale = d->params.stiffness_scale;
    laws.stop_factor = d->params.stop_damping_factor;
    if (d->params.damping) {
        hn_damping_fn fn = d->params.damping;
        void *data = d->params.damping_data;
        laws.damping = [fn, data](double t) { return fn(t, data); };
    }
    if (d->params.control) {
        /* the controller's states in the system, its torques and the
         * reflex's c from control.c at the system's own state (so that
         * Simbody's integrators integrate them too) */
        laws.control.states = HN_CONTROL_STATES;
        laws.control.initial.assign(HN_CONTROL_STATES, 0.0);
        const int n = d->n;
        laws.control.eval = [d, n](double t, const double *y, double c_base, double *torque,
                                   double *zdot, double *c) {
            hn_control_out o;
            hn_control_eval(d->params.control, t, y, &o);
            std::memcpy(torque, o.torque_Nm, n * sizeof *torque);
            std::memcpy(zdot, o.xdot, HN_CONTROL_STATES * sizeof *zdot);
            *c = hn_control_damping(d->params.control, y, c_base);
        };
    }
    r.neck.reset(new headneck::NeckParts(r.forces, r.t1, Transform(), laws));
    r.pins = r.neck->pins();
    if (d->params.head_load)
        Force::Custom(r.forces, new HeadLoad(d, r.t1, r.pins));
    r.system.realizeTopology();
    r.state = r.system.getDefaultState();
    r.system.realizeModel(r.state);
    r.neck->bind(r.state);
    for (int j = 0; j < r.neck->count(); j++)
        r.u.push_back(r.neck->uIndex(j));
    d->sb = std::move(rep);
}

extern "C" {

hn_status hn_dyn_create(const hn_model *model, const hn_dyn_params *params, hn_dyn **out)
{
    *out = nullptr;
    if (model->nbody < 1 || model->nbody > HN_MAX_BODIES)
        return hn_error(HN_ERR_ARG, "dynamics: %d bodies (expected 1..%d)", model->nbody,
                        HN_MAX_BODIES);
    if (params->dynamics != HN_DYNAMICS_CHAIN && params->dynamics != HN_DYNAMICS_SIMBODY)
        return hn_error(HN_ERR_ARG, "dynamics: unknown engine %d", (int)params->dynamics);
    hn_dyn *d = nullptr;
    try {
        d = new hn_dyn(model, *params);
        if (d->simbody_engine())
            build(d);
    } catch (const std::exception &e) {
        delete d;
        return hn_error(HN_ERR_SOLVER, "dynamics: building the Simbody system failed: %s",
                        e.what());
    }
    *out = d;
    return HN_OK;
}

void hn_dyn_free(hn_dyn *d) { delete d; }

int hn_dyn_size(const hn_dyn *d) { return 2 * d->n + (d->params.control ? HN_CONTROL_STATES : 0); }

/* ẏ's controller part (after the mechanical 2n) at the last control_at. */
static void control_rates(const hn_dyn *d, double *ydot)
{
    if (d->params.control)
        std::memcpy(ydot + 2 * d->n, d->ctl.xdot, HN_CONTROL_STATES * sizeof *ydot);
}

int hn_dyn_deriv(hn_dyn *d, double t, const double *y, double *ydot)
{
    const int n = d->n;
    if (!d->simbody_engine()) {
        if (chain_eval(d, t, y, false) != 0)
            return -1;
        for (int j = 0; j < n; j++) {
            ydot[j] = y[n + j];
            ydot[n + j] = -d->chain_udot[j];
        }
        control_rates(d, ydot);
        return 0;
    }
    try {
        SimbodyRep &r = simbody(d);
        d->control_at(t, y);
        r.at(t, y);
        r.system.realize(r.state, Stage::Acceleration);
        const Vector &udot = r.state.getUDot();
        for (int j = 0; j < n; j++) {
            ydot[j] = y[n + j];
            ydot[n + j] = -udot[r.u[j]];
        }
        control_rates(d, ydot);
        return 0;
    } catch (const std::exception &e) {
        hn_error(HN_ERR_SOLVER, "dynamics: Simbody failed at t = %g s: %s", t, e.what());
        return -1;
    }
}

/* The pins' mass matrix at (t, y) into M (n × n, row-major): the chain's,
 * or Simbody's calcM (an O(n²) operator at Position stage; T1's mobilities
 * are prescribed, so the free motion sees the pin block alone). */
static int mass_matrix(hn_dyn *d, double t, const double *y, double *M)
{
    const int n = d->n;
    if (!d->simbody_engine()) {
        if (d->chain_M_valid && std::memcmp(y, d->chain_q, n * sizeof *y) == 0) {
            std::memcpy(M, d->chain_M, n * n * sizeof *M);
        } else {
            double q[HN_MAX_BODIES];
            for (int j = 0; j < n; j++)
                q[j] = -y[j];
            hn_chain_mass_matrix(d->model, q, M);
        }
        return 0;
    }
    try {
        SimbodyRep &r = simbody(d);
        if (!r.holds(t, y))
            r.load(t, y);
        r.system.realize(r.state, Stage::Position);
        r.matter.calcM(r.state, r.mass);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                M[i * n + j] = r.mass(r.u[i], r.u[j]);
        return 0;
    } catch (const std::exception &e) {
        hn_error(HN_ERR_SOLVER, "dynamics: Simbody failed at t = %g s: %s", t, e.what());
        return -1;
    }
}

/* M⁻¹ at (t, y), the joints' mass matrix inverted; -1 (with the error set)
 * where it cannot be formed or is not positive definite. */
static int inverse_mass(hn_dyn *d, double t, const double *y, double *Minv)
{
    double M[HN_MAX_BODIES * HN_MAX_BODIES];
    if (mass_matrix(d, t, y, M) != 0)
        return -1;
    if (!hn_spd_inverse(d->n, M, Minv)) {
        hn_error(HN_ERR_SOLVER, "dynamics: the mass matrix is not positive definite at t = %g s",
                 t);
        return -1;
    }
    return 0;
}

/* ∂ẏ/∂y, structured: the joint rows are M⁻¹ times the force elements'
 * slopes, which act joint by joint (diagonal in joint coordinates), with M
 * the mass matrix of the pins. θ = -q_B, so that θ̈ = M⁻¹ τ_M + …,
 * ∂θ̈/∂θ = M⁻¹ diag(∂τ_M/∂θ) and ∂θ̈/∂θ̇ = M⁻¹ diag(∂τ_M/∂θ̇), with
 * τ_M = -k(θ) - (c(t) + c_stop(θ))·θ̇. Left out: how M, gravity and the
 * velocity and T1-motion terms change with the state (slower and smaller
 * than the springs and dampers of the light vertebrae; CVODE's Newton
 * iteration only needs an approximate Jacobian). An integrator asks at the
 * point of its last right-hand side, whose M is still at hand. */
int hn_dyn_jacobian(hn_dyn *d, double t, const double *y, double *J)
{
    const int n = d->n, N = 2 * n;
    if (d->params.control) {
        hn_error(HN_ERR_ARG, "dynamics: no structured Jacobian with the controller (use CVODE's "
                             "difference quotients)");
        return -1;
    }
    double Minv[HN_MAX_BODIES * HN_MAX_BODIES];
    if (inverse_mass(d, t, y, Minv) != 0)
        return -1;
    double c = d->coefficient(t);
    double dq[HN_MAX_BODIES], du[HN_MAX_BODIES];
    for (int j = 0; j < n; j++) {
        double th = y[j], rate = y[n + j];
        dq[j] = d->spring_stiffness(j, th) - d->damping_slope(j, th) * rate;
        du[j] = -d->total_damping(j, c, th);
    }
    for (int k = 0; k < N * N; k++)
        J[k] = 0.0;
    for (int j = 0; j < n; j++) {
        J[j + (n + j) * N] = 1.0; /* ∂θ̇_j/∂θ̇_j */
        for (int i = 0; i < n; i++) {
            J[(n + i) + j * N] = Minv[i * n + j] * dq[j];
            J[(n + i) + (n + j) * N] = Minv[i * n + j] * du[j];
        }
    }
    return 0;
}

/* A joint's passive torques are a function of its angle, its rate and c
 * alone (forces.c). The joints' torques (M sign) and the controller's rates
 * at (t, y): the force laws and control.c, without the chain; passive[j]
 * (spring plus damper torque) is evaluated afresh where joint j's angle or
 * rate differs from ref's or c from ref_c, and else kept (the value its law
 * would give again); ref NULL: every joint's. c_out (may be NULL): c at y. */
static void torques_and_rates(hn_dyn *d, double t, const double *y, const double *ref, double ref_c,
                              double *passive, double *tau, double *xdot, double *c_out)
{
    const int n = d->n;
    d->control_at(t, y);
    double c = d->coefficient(t);
    for (int j = 0; j < n; j++) {
        if (!ref || y[j] != ref[j] || y[n + j] != ref[n + j] || c != ref_c) {
            double spring, damper;
            d->passive_torques(j, c, y[j], y[n + j], &spring, &damper);
            passive[j] = spring + damper;
        }
        tau[j] = passive[j] + d->active_torque(j);
    }
    std::memcpy(xdot, d->ctl.xdot, HN_CONTROL_STATES * sizeof *xdot);
    if (c_out)
        *c_out = c;
}

int hn_dyn_jacobian_control(hn_dyn *d, double t, const double *y, double *J)
{
    const int n = d->n, N = 2 * n + HN_CONTROL_STATES;
    if (!d->params.control) {
        hn_error(HN_ERR_ARG, "dynamics: hn_dyn_jacobian_control without a controller");
        return -1;
    }
    double Minv[HN_MAX_BODIES * HN_MAX_BODIES];
    if (inverse_mass(d, t, y, Minv) != 0)
        return -1;
    double tau0[HN_MAX_BODIES], x0[HN_CONTROL_STATES], yy[HN_MAX_STATE];
    double passive0[HN_MAX_BODIES], passive[HN_MAX_BODIES], c0;
    torques_and_rates(d, t, y, nullptr, 0.0, passive0, tau0, x0, &c0);
    std::memcpy(yy, y, N * sizeof *y);
    std::memset(J, 0, (size_t)N * N * sizeof *J);
    for (int j = 0; j < n; j++)
        J[j + (n + j) * N] = 1.0; /* ∂θ̇_j/∂θ̇_j */
    for (int k = 0; k < N; k++) {
        /* forward difference quotients of the force laws and the controller */
        double h = hn_dq_increment(y[k]);
        double tau[HN_MAX_BODIES], x[HN_CONTROL_STATES], dtau[HN_MAX_BODIES];
        yy[k] = y[k] + h;
        h = yy[k] - y[k]; /* the increment as represented */
        /* an angle or a rate moves its own joint's law alone, a controller
         * state the laws only through c (the reflex's damping) */
        std::memcpy(passive, passive0, n * sizeof *passive);
        torques_and_rates(d, t, yy, y, c0, passive, tau, x, nullptr);
        yy[k] = y[k];
        for (int j = 0; j < n; j++)
            dtau[j] = (tau[j] - tau0[j]) / h;
        for (int i = 0; i < n; i++) {
            double v = 0.0;
            for (int j = 0; j < n; j++)
                v += Minv[i * n + j] * dtau[j];
            J[(n + i) + k * N] = v;
        }
        for (int i = 0; i < HN_CONTROL_STATES; i++)
            J[(2 * n + i) + k * N] = (x[i] - x0[i]) / h;
    }
    d->control_at(t, y); /* leave the controller at y */
    return 0;
}

int hn_dyn_jacobian_blocks(hn_dyn *d, double t, const double *y, double *M, double *dq, double *du)
{
    const int n = d->n;
    if (d->params.control) {
        hn_error(HN_ERR_ARG, "dynamics: no structured Jacobian with the controller (use CVODE's "
                             "difference quotients)");
        return -1;
    }
    if (mass_matrix(d, t, y, M) != 0)
        return -1;
    double c = d->coefficient(t);
    for (int j = 0; j < n; j++) {
        double th = y[j], rate = y[n + j];
        dq[j] = d->spring_stiffness(j, th) - d->damping_slope(j, th) * rate;
        du[j] = -d->total_damping(j, c, th);
    }
    return 0;
}

/* The controller's part of the observation, at the last control_at. */
static void observe_control(const hn_dyn *d, const double *y, hn_observation *o)
{
    if (!d->params.control)
        return;
    for (int j = 0; j < d->n; j++)
        o->active_Nm[j] = d->active_torque(j);
    const double *x = y + 2 * d->n;
    o->activation[0] =
        d->params.control->mode == HN_CONTROL_POSTURE_REFLEX ? x[HN_CTL_ACT_REFLEX] : 0.0;
    o->activation[1] = x[HN_CTL_ACT_EXT];
    o->activation[2] = x[HN_CTL_ACT_FLEX];
}

/* The observation from the chain's point at (t, y). */
static hn_status observe_chain(hn_dyn *d, double t, const double *y, hn_observation *o)
{
    const hn_model *m = d->model;
    const int n = d->n;
    if (chain_eval(d, t, y, true) != 0)
        return HN_ERR_SOLVER;
    const hn_chain_point &p = d->chain_p;
    for (int k = 0; k < 2; k++)
        o->t1_pos[k] = p.origin[0][k];
    o->t1_angle = -p.angle[0];
    hn_chain_station_acc(&p, 0, m->t1_accelerometer_m, o->t1_origin_acc);
    double angle = o->t1_angle;
    for (int j = 0; j < n; j++) {
        angle += y[j];
        o->body_angle[j] = angle;
        o->joint_pos[j][0] = p.origin[j + 1][0];
        o->joint_pos[j][1] = p.origin[j + 1][1];
        o->spring_Nm[j] = d->chain_spring[j]; /* chain_eval's, at this (t, y) */
        o->damper_Nm[j] = d->chain_damper[j];
    }
    observe_control(d, y, o);
    o->head_angle = o->body_angle[n - 1];
    for (int k = 0; k < 2; k++) {
        o->head_cg[k] = p.cg[n][k];
        o->head_cg_acc[k] = p.cg_a[n][k];
        o->oc_pos[k] = p.origin[n][k];
        o->oc_acc[k] = p.origin_a[n][k];
        o->neck_force_on_head[k] = p.force[n][k];
        o->head_vel[k] = p.cg_v[n][k];
        o->head_load[k] = d->chain_head_load[k];
    }
    o->head_rate = -p.omega[n];
    o->head_load[2] = d->chain_head_load[2];
    o->neck_moment_on_head = -p.moment[n]; /* about +y_M = -Z_B */
    double spring_e = 0.0;
    for (int j = 0; j < n; j++)
        spring_e += hn_force_joint_spring_energy(m, j, d->params.stiffness_scale, y[j]);
    o->energy_J = hn_chain_energy(m, d->g, &p) + spring_e;
    return HN_OK;
}

hn_status hn_dyn_observe(hn_dyn *d, double t, const double *y, hn_observation *o)
{
    std::memset(o, 0, sizeof *o);
    if (!d->simbody_engine())
        return observe_chain(d, t, y, o);
    try {
        SimbodyRep &rep = simbody(d);
        const hn_model *m = d->model;
        int n = d->n;
        d->control_at(t, y);
        rep.at(t, y);
        rep.system.realize(rep.state, Stage::Acceleration);
        const State &s = rep.state;

        Vec3 p = rep.t1.getBodyOriginLocation(s);
        o->t1_pos[0] = p[0];
        o->t1_pos[1] = p[1];
        o->t1_angle = -rep.t1.getOneQ(s, 0);
        Vec3 a = rep.t1.findStationAccelerationInGround(s, station(m->t1_accelerometer_m));
        o->t1_origin_acc[0] = a[0];
        o->t1_origin_acc[1] = a[1];

        double angle = o->t1_angle, coef = d->coefficient(t);
        for (int j = 0; j < n; j++) {
            const MobilizedBody::Pin &pin = rep.pins[j];
            angle += y[j];
            o->body_angle[j] = angle;
            Vec3 jp = pin.getBodyOriginLocation(s);
            o->joint_pos[j][0] = jp[0];
            o->joint_pos[j][1] = jp[1];
            o->spring_Nm[j] = d->spring_torque(j, y[j]);
            o->damper_Nm[j] = d->damper_torque(j, coef, y[j], y[n + j]);
        }
        observe_control(d, y, o);
        const hn_body &hb = m->body[n - 1];
        const MobilizedBody::Pin &head = rep.pins[n - 1];
        o->head_angle = o->body_angle[n - 1];
        Vec3 cg = head.findStationLocationInGround(s, station(hb.com_m));
        Vec3 cga = head.findStationAccelerationInGround(s, station(hb.com_m));
        Vec3 oca = head.findStationAccelerationInGround(s, Vec3(0));
        for (int k = 0; k < 2; k++) {
            o->head_cg[k] = cg[k];
            o->head_cg_acc[k] = cga[k];
            o->oc_pos[k] = o->joint_pos[n - 1][k];
            o->oc_acc[k] = oca[k];
        }
        /* Upper-neck load: Newton-Euler on the head, whose other loads are
         * gravity and the external load (F_e at the CG, M_e):
         * F = m (a_cg - g) - F_e; about OC, M = I α - M_e - (r_oc - r_cg) × F. */
        HeadState hs = head_state(s, rep.t1, rep.pins, hb);
        if (d->params.head_load)
            d->head_load_m(t, hs.cg, hs.cg_v, hs.angle, hs.omega, o->head_load);
        for (int k = 0; k < 2; k++)
            o->head_vel[k] = hs.cg_v[k];
        o->head_rate = -hs.omega;
        double mass = hb.mass_kg;
        double F[2] = {mass * (cga[0] - d->g[0]) - o->head_load[0],
                       mass * (cga[1] - d->g[1]) - o->head_load[1]};
        double alphaB = head.getBodyAngularAcceleration(s)[2]; /* about Z_B */
        double r[2] = {o->oc_pos[0] - cg[0], o->oc_pos[1] - cg[1]};
        double MzB = hb.pitch_inertia_kgm2 * alphaB + o->head_load[2] - (r[0] * F[1] - r[1] * F[0]);
        o->neck_force_on_head[0] = F[0];
        o->neck_force_on_head[1] = F[1];
        o->neck_moment_on_head = -MzB; /* about +y_M = -Z_B */
        o->energy_J = rep.system.calcEnergy(s);
        return HN_OK;
    } catch (const std::exception &e) {
        return hn_error(HN_ERR_SOLVER, "dynamics: Simbody failed at t = %g s: %s", t, e.what());
    }
}

hn_status hn_dyn_observe_head(hn_dyn *d, double t, const double *y, const double *yp,
                              hn_observation *o)
{
    if (d->simbody_engine())
        return hn_dyn_observe(d, t, y, o);
    const int n = d->n;
    hn_chain_t1 t1 = chain_t1(d, t);
    double q[HN_MAX_BODIES], u[HN_MAX_BODIES], udot[HN_MAX_BODIES];
    for (int j = 0; j < n; j++) {
        q[j] = -y[j];
        u[j] = -y[n + j];
        udot[j] = -yp[n + j];
    }
    d->chain_t = t;
    for (int k = 0; k < 3; k++)
        d->chain_head_load[k] = 0.0;
    hn_chain_point p;
    hn_chain_head_reaction(d->model, &t1, d->g, q, u, udot,
                           d->params.head_load ? chain_head_load : nullptr, d,
                           d->params.fast_trig_observe, &p);
    o->head_angle = -p.angle[n];
    for (int k = 0; k < 2; k++) {
        o->head_cg[k] = p.cg[n][k];
        o->head_vel[k] = p.cg_v[n][k];
        o->neck_force_on_head[k] = p.force[n][k];
        o->head_load[k] = d->chain_head_load[k];
    }
    o->head_rate = -p.omega[n];
    o->head_load[2] = d->chain_head_load[2];
    o->neck_moment_on_head = -p.moment[n];
    return HN_OK;
}

hn_status hn_dyn_set_gravity(hn_dyn *d, const double g[2])
{
    if (!d->params.gravity_settable)
        return hn_error(HN_ERR_ARG, "dynamics: gravity is fixed (built without gravity_settable)");
    try {
        if (d->sb)
            d->sb->gravity.setGravityVector(d->sb->state, Vec3(g[0], g[1], 0));
        d->g[0] = g[0];
        d->g[1] = g[1];
        return HN_OK;
    } catch (const std::exception &e) {
        return hn_error(HN_ERR_SOLVER, "dynamics: setting gravity failed: %s", e.what());
    }
}

hn_status hn_dyn_t1_load(hn_dyn *d, double t, const double *y, double load[3])
{
    if (!d->simbody_engine()) {
        /* the reaction on T1 at the C7/T1 joint, moved to T1's centre */
        if (chain_eval(d, t, y, true) != 0)
            return HN_ERR_SOLVER;
        const hn_chain_point &p = d->chain_p;
        double f[2] = {-p.force[1][0], -p.force[1][1]};
        double r[2] = {p.origin[1][0] - p.origin[0][0], p.origin[1][1] - p.origin[0][1]};
        load[0] = f[0];
        load[1] = f[1];
        load[2] = -(-p.moment[1] + (r[0] * f[1] - r[1] * f[0])); /* about +y_M = -Z_B */
        return HN_OK;
    }
    try {
        SimbodyRep &rep = simbody(d);
        d->control_at(t, y);
        rep.at(t, y);
        rep.system.realize(rep.state, Stage::Acceleration);
        const State &s = rep.state;
        /* [moment, force] on T1 at the joint (C7's F frame), Ground axes;
         * Simbody's reactions include the mobility forces (our springs and
         * dampers), so this is everything the neck does to T1. */
        const MobilizedBody::Pin &c7 = rep.pins[0];
        SpatialVec r = c7.findMobilizerReactionOnParentAtFInGround(s);
        Vec3 joint =
            rep.t1.findStationLocationInGround(s, station(d->model->body[0].joint_in_parent_m));
        Vec3 centre = rep.t1.getBodyOriginLocation(s);
        Vec3 moment = r[0] + (joint - centre) % r[1];
        load[0] = r[1][0];
        load[1] = r[1][1];
        load[2] = -moment[2]; /* about +y_M = -Z_B */
        return HN_OK;
    } catch (const std::exception &e) {
        return hn_error(HN_ERR_SOLVER, "dynamics: Simbody failed at t = %g s: %s", t, e.what());
    }
}

hn_status hn_dyn_hold_torques(hn_dyn *d, double t, const double *y, double *torque)
{
    const int n = d->n;
    hn_chain_t1 t1 = {};
    double pm[3] = {0, 0, 0}, vm[3], am[3];
    if (d->params.t1_motion)
        d->params.t1_motion(t, pm, vm, am, d->params.t1_data);
    m_to_b(pm, t1.q); /* T1 at its pose, at rest */
    double q[HN_MAX_BODIES], zero[HN_MAX_BODIES] = {0}, udot[HN_MAX_BODIES];
    double M[HN_MAX_BODIES * HN_MAX_BODIES];
    for (int j = 0; j < n; j++)
        q[j] = -y[j];
    /* with no torque, M u̇₀ = -h; holding needs τ_B = h, i.e. τ_M = M u̇₀ */
    if (hn_chain_forward(d->model, &t1, d->g, q, zero, zero, nullptr, nullptr, udot, M, nullptr) !=
        0)
        return hn_error(HN_ERR_SOLVER,
                        "dynamics: the mass matrix is not positive definite at t = %g s", t);
    for (int i = 0; i < n; i++) {
        double v = 0.0;
        for (int j = 0; j < n; j++)
            v += M[i * n + j] * udot[j];
        torque[i] = v;
    }
    return HN_OK;
}

/* ---- the chain against Simbody ------------------------------------------ */

/* A smooth T1 motion for the check: sums of sines with derivatives. */
static void check_t1_motion(double t, double q[3], double v[3], double a[3], void *)
{
    static const double amp[3] = {0.03, 0.02, 0.4}, w[3] = {31.0, 23.0, 17.0};
    for (int i = 0; i < 3; i++) {
        q[i] = amp[i] * std::sin(w[i] * t + i);
        v[i] = amp[i] * w[i] * std::cos(w[i] * t + i);
        a[i] = -amp[i] * w[i] * w[i] * std::sin(w[i] * t + i);
    }
}

static double check_damping(double, void *) { return 0.7; }

/* The check's external load on the head, on in every other state: a head
 * restraint (contact.h) on a frame moving with T1 (turned back to M at
 * t = 0), its face 10 mm into the head at the neutral posture, so that the
 * random states press it, slide along it, go over its top or miss it; and
 * a constant load of a host. Stiff foam so that the contact's load is of
 * the size of the inertial terms. */
struct CheckLoad {
    int on;
    hn_hr_params hr;
};
static const double CHECK_HOST_LOAD[3] = {-20.0, 35.0, 1.5};

static void check_restraint_pose(double t, double pose[3], double vel[3])
{
    double q[3], v[3], a[3], q0[3], v0[3], a0[3];
    check_t1_motion(t, q, v, a, nullptr);
    check_t1_motion(0.0, q0, v0, a0, nullptr);
    pose[0] = q[0];
    pose[1] = q[1];
    pose[2] = q[2] - q0[2];
    for (int k = 0; k < 3; k++)
        vel[k] = v[k];
}

static void check_head_load(double t, const double pose[3], const double vel[3], double load[3],
                            void *user)
{
    const CheckLoad *c = static_cast<const CheckLoad *>(user);
    for (int k = 0; k < 3; k++)
        load[k] = 0.0;
    if (!c->on)
        return;
    double rp[3], rv[3];
    check_restraint_pose(t, rp, rv);
    hn_hr_contact hc;
    hn_hr_eval(&c->hr, pose, vel, rp, rv, &hc);
    for (int k = 0; k < 3; k++)
        load[k] = hc.head_load[k] + CHECK_HOST_LOAD[k];
}

/* The check's restraint placed on the model's head at the neutral posture
 * and t = 0 (T1 as check_t1_motion has it). */
static hn_status check_place(const hn_model *model, const hn_dyn_params &p, CheckLoad *c)
{
    c->on = 0;
    c->hr = hn_hr_params{};
    c->hr.head_centre_m[0] = -0.005;
    c->hr.head_centre_m[1] = 0.015;
    c->hr.head_radius_m = 0.09;
    c->hr.pad_height_m = 0.15;
    c->hr.foam = hn_foam_law{2e6, 1.5, 0.5, 0.3, 0.05};
    c->hr.friction = 0.4;
    c->hr.friction_speed_mps = 0.05;
    c->hr.contact_threshold_N = 1.0;
    hn_dyn_params q = p;
    q.dynamics = HN_DYNAMICS_CHAIN;
    q.head_load = nullptr;
    q.control = nullptr;
    hn_dyn *d = nullptr;
    HN_TRY(hn_dyn_create(model, &q, &d));
    double y[HN_MAX_STATE] = {0};
    hn_observation o;
    hn_status st = hn_dyn_observe(d, 0.0, y, &o);
    hn_dyn_free(d);
    if (st != HN_OK)
        return st;
    double head[3] = {o.head_cg[0], o.head_cg[1], o.head_angle}, rp[3], rv[3];
    check_restraint_pose(0.0, rp, rv);
    hn_hr_place(&c->hr, head, rp, -0.01, -0.02);
    return HN_OK;
}

/* The controller of the check: the model's block, or these values (so that
 * every model's check exercises the active terms), posture+reflex, the
 * reflex started. */
static void check_control(const hn_model *m, hn_control *c)
{
    std::memset(c, 0, sizeof *c);
    c->mode = HN_CONTROL_POSTURE_REFLEX;
    c->n = m->nbody;
    if (m->control.present) {
        c->p = m->control;
    } else {
        hn_control_params &p = c->p;
        p.present = 1;
        p.kp_Nm_per_rad = 10.0;
        p.kd_Nms_per_rad = 1.2;
        p.delay_s = 0.025;
        p.tau_act_s = 0.010;
        p.tau_deact_s = 0.040;
        p.ext_capacity_Nm = 30.0;
        p.flex_capacity_Nm = 18.0;
        p.reflex_excitation = 0.3;
        p.reflex_kp_Nm_per_rad = 30.0;
        p.reflex_c_max_Nms_per_rad = 2.0;
    }
    c->reflex_start_s = 0.0;
}

/* the larger of |a - b| / max(1, |b|, scale) and worst */
static double worse(double worst, double a, double b, double scale = 0.0)
{
    double d = std::fabs(a - b) / std::fmax(std::fmax(1.0, scale), std::fabs(b));
    return std::isnan(d) ? INFINITY : std::fmax(worst, d);
}

static bool check_one_realisation = true; /* hn_dyn_check_set_one_realisation */

/* The check's two engines: params' laws with the check's damping, T1
 * motion, gravity and head load. */
static hn_status check_engines(const hn_model *model, const hn_model *simbody_model,
                               const hn_dyn_params *params, CheckLoad *load, const hn_control *ctl,
                               hn_dyn **chain, hn_dyn **sim)
{
    hn_dyn_params p = *params;
    p.gravity_mps2 = 9.81;
    p.gravity_settable = 0;
    p.damping = check_damping;
    p.damping_data = nullptr;
    p.t1_motion = check_t1_motion;
    p.t1_data = nullptr;
    HN_TRY(check_place(model, p, load));
    p.head_load = check_head_load;
    p.head_load_data = load;
    p.control = ctl;
    p.dynamics = HN_DYNAMICS_CHAIN;
    HN_TRY(hn_dyn_create(model, &p, chain));
    p.dynamics = HN_DYNAMICS_SIMBODY;
    HN_TRY(hn_dyn_create(simbody_model, &p, sim));
    (*sim)->sb->reuse_state = check_one_realisation; /* SimbodyRep */
    return HN_OK;
}

/* State k of the check's sequence: the joints' angles and rates, tone,
 * posture and controller states drawn from seed (every state draws the
 * same numbers, evaluated or not, so that a state is the same in every
 * selection of them); load.on and the controller as the sequence has them. */
static double check_state(const hn_model *model, int k, unsigned long long *seed, CheckLoad *load,
                          hn_control *ctl, double *y)
{
    const int n = model->nbody;
    auto uniform = [seed](double lo, double hi) {
        *seed = *seed * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * (double)(*seed >> 11) / 9007199254740992.0;
    };
    for (int i = 0; i < HN_MAX_STATE; i++)
        y[i] = 0.0;
    load->on = (k / 2) % 2; /* with the controller on the odd states: every combination */
    double t = uniform(0.0, 0.3);
    for (int j = 0; j < n; j++) {
        y[j] = uniform(-0.25, 0.25);
        y[n + j] = uniform(-10.0, 10.0);
    }
    /* even states: the controller idle (no tone, no activation: the
     * passive system); odd: tone, posture and controller states drawn */
    ctl->phi0_rad = uniform(-0.5, 0.5);
    for (int j = 0; j < n; j++)
        ctl->tone_Nm[j] = k % 2 ? uniform(-3.0, 3.0) : 0.0;
    for (int i = 0; i < HN_CONTROL_STATES && k % 2; i++)
        y[2 * n + i] = i < 2 ? uniform(-5.0, 5.0) : uniform(0.0, 1.0);
    return t;
}

/* One state compared: the largest relative difference into *worst;
 * *touched is 1 if the check's head restraint carried load. */
static hn_status check_compare(hn_dyn *chain, hn_dyn *sim, int n, double t, const double *y,
                               const CheckLoad &load, double *worst_io, int *touched)
{
    double ya[HN_MAX_STATE], yb[HN_MAX_STATE];
    hn_observation oa, ob;
    double la[3], lb[3];
    hn_status st = HN_OK;
    if (hn_dyn_deriv(chain, t, y, ya) != 0 || hn_dyn_deriv(sim, t, y, yb) != 0 ||
        (st = hn_dyn_observe(chain, t, y, &oa)) != HN_OK ||
        (st = hn_dyn_observe(sim, t, y, &ob)) != HN_OK ||
        (st = hn_dyn_t1_load(chain, t, y, la)) != HN_OK ||
        (st = hn_dyn_t1_load(sim, t, y, lb)) != HN_OK)
        return st == HN_OK ? HN_ERR_SOLVER : st;
    *touched = load.on && oa.head_load[0] != CHECK_HOST_LOAD[0];
    double worst = *worst_io;
    /* the joint accelerations against the largest of them: the mass
     * matrix couples the joints, so a small one can come out of large
     * terms that cancel */
    double scale = 0.0;
    for (int j = n; j < 2 * n; j++)
        scale = std::fmax(scale, std::fabs(yb[j]));
    for (int j = 0; j < 2 * n + HN_CONTROL_STATES; j++)
        worst = worse(worst, ya[j], yb[j], j < n || j >= 2 * n ? 0.0 : scale);
    /* The point accelerations and the loads against the largest of
     * them: they are sums of inertial terms of that size (m a, I α), so
     * a small load can be what is left of large terms. */
    double *acc_a[] = {oa.head_cg_acc,         oa.oc_acc, oa.t1_origin_acc,
                       oa.neck_force_on_head,  la,        la + 2,
                       &oa.neck_moment_on_head};
    double *acc_b[] = {ob.head_cg_acc,         ob.oc_acc, ob.t1_origin_acc,
                       ob.neck_force_on_head,  lb,        lb + 2,
                       &ob.neck_moment_on_head};
    const int acc_n[] = {2, 2, 2, 2, 2, 1, 1};
    double load_scale = 0.0;
    for (int g = 0; g < 7; g++)
        for (int i = 0; i < acc_n[g]; i++)
            load_scale = std::fmax(load_scale, std::fabs(acc_b[g][i]));
    for (int g = 0; g < 7; g++)
        for (int i = 0; i < acc_n[g]; i++) {
            worst = worse(worst, acc_a[g][i], acc_b[g][i], load_scale);
            acc_a[g][i] = acc_b[g][i] = 0.0; /* compared: out of the loop below */
        }
    /* every other field of the observation, as the doubles it is made of,
     * each against itself: positions, angles, the joints' torques and the
     * energy */
    static_assert(sizeof(hn_observation) % sizeof(double) == 0, "hn_observation: doubles only");
    const double *a = reinterpret_cast<const double *>(&oa);
    const double *b = reinterpret_cast<const double *>(&ob);
    for (size_t i = 0; i < sizeof oa / sizeof *a; i++)
        worst = worse(worst, a[i], b[i]);
    *worst_io = worst;
    return HN_OK;
}

/* States first..count-1 of the check's sequence compared (the ones before
 * first drawn, not evaluated); *touched_out: how many pressed the
 * restraint. */
static hn_status check_states(const hn_model *model, const hn_model *simbody_model,
                              const hn_dyn_params *params, int first, int count,
                              double *max_rel_diff, int *touched_out)
{
    if (!simbody_model)
        simbody_model = model;
    if (simbody_model->nbody != model->nbody)
        return hn_error(HN_ERR_ARG, "dynamics: %d bodies against %d", model->nbody,
                        simbody_model->nbody);
    CheckLoad load;
    hn_control ctl;
    check_control(model, &ctl);
    hn_dyn *chain = nullptr, *sim = nullptr;
    hn_status st = check_engines(model, simbody_model, params, &load, &ctl, &chain, &sim);
    double worst = 0.0;
    int touched = 0, loaded = 0; /* states with the restraint pressed; with the load on */
    unsigned long long seed = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < count && st == HN_OK; k++) {
        double y[HN_MAX_STATE];
        double t = check_state(model, k, &seed, &load, &ctl, y);
        int pressed = 0;
        if (k < first)
            continue;
        sim->sb->loaded_y.clear(); /* a new state: its load and controller loaded afresh */
        st = check_compare(chain, sim, model->nbody, t, y, load, &worst, &pressed);
        touched += pressed;
        loaded += load.on;
    }
    hn_dyn_free(chain);
    hn_dyn_free(sim);
    if (st == HN_OK && first == 0 && count >= 8 && touched == 0)
        st = hn_error(HN_ERR_SOLVER,
                      "dynamics: the check's head restraint was touched in none "
                      "of %d states with it (its placement is wrong)",
                      loaded);
    if (max_rel_diff)
        *max_rel_diff = worst;
    if (touched_out)
        *touched_out = touched;
    return st;
}

void hn_dyn_check_set_one_realisation(int on) { check_one_realisation = on != 0; }

hn_status hn_dyn_check_chain(const hn_model *model, const hn_model *simbody_model,
                             const hn_dyn_params *params, int count, double *max_rel_diff)
{
    return check_states(model, simbody_model, params, 0, count, max_rel_diff, nullptr);
}

hn_status hn_dyn_check_chain_quick(const hn_model *model, const hn_model *simbody_model,
                                   const hn_dyn_params *params, double *max_rel_diff)
{
    int touched = 0;
    hn_status st =
        check_states(model, simbody_model, params, HN_DYN_CHECK_QUICK_FIRST,
                     HN_DYN_CHECK_QUICK_FIRST + HN_DYN_CHECK_QUICK_STATES, max_rel_diff, &touched);
    if (st == HN_OK && touched == 0) /* a head the two states miss: the full sequence */
        st = check_states(model, simbody_model, params, 0, 16, max_rel_diff, nullptr);
    return st;
}

hn_status hn_dyn_integrate_rkm(hn_dyn *d, double t0, double *y, double dt_out, long nout,
                               double accuracy, hn_report_fn report, void *user, long *steps)
{
    try {
        SimbodyRep &r = simbody(d);
        int n = d->n;
        r.load(t0, y);
        RungeKuttaMersonIntegrator integ(r.system);
        integ.setAccuracy(accuracy);
        integ.setMaximumStepSize(dt_out);
        TimeStepper ts(r.system, integ);
        ts.initialize(r.state);
        for (long k = 0; k < nout; k++) {
            double t = t0 + k * dt_out;
            if (k > 0) {
                Integrator::SuccessfulStepStatus st = ts.stepTo(t);
                if (st == Integrator::EndOfSimulation && integ.getTime() < t - 1e-12)
                    return hn_error(
                        HN_ERR_SOLVER, "RungeKuttaMerson stopped at t = %g s: %s", integ.getTime(),
                        integ.getTerminationReasonString(integ.getTerminationReason()).c_str());
            }
            const State &s = integ.getState();
            for (int j = 0; j < n; j++) {
                y[j] = -r.pins[j].getOneQ(s, 0);
                y[n + j] = -r.pins[j].getOneU(s, 0);
            }
            r.neck->getControlStates(s, y + 2 * n); /* the controller's, if any */
            hn_status rs = report(t, y, user);
            if (rs != HN_OK)
                return rs;
        }
        if (steps)
            *steps = integ.getNumStepsTaken();
        return HN_OK;
    } catch (const std::exception &e) {
        return hn_error(HN_ERR_SOLVER, "RungeKuttaMerson failed: %s", e.what());
    }
}

} // extern "C"
