/*
 * test_solver.c - the speed levers change the cost of a run, not the model:
 * the structured Jacobian against the analytic one of a pendulum and the
 * central differences of the right-hand side where the terms it leaves out
 * vanish; the force laws' slopes against central differences; one Simbody
 * system per run and the input evaluated once give the same bits as before;
 * the production settings agree with the former integration at tight
 * tolerances.
 */
#include "testutil.h"
#include "model/channels.h"
#include "model/control.h"
#include "model/dynamics.h"
#include "model/internal.h"
#include "model/solver.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static hn_model *female;

/* The force laws' slopes (forces.c) against central differences of the
 * laws themselves, inside the RoM, at a table knot and deep in both stops. */
static void test_force_slopes_are_the_laws_derivatives(void **state)
{
    (void)state;
    const hn_model *m = female;
    const double h = 1e-7;
    const double deg[] = {-12.0, -8.0, -7.5001, -3.0, 0.0, 2.0, 5.6, 6.9999, 7.3, 11.0};
    for (size_t i = 0; i < sizeof deg / sizeof *deg; i++) {
        double a = deg[i] * HN_DEG;
        double k = hn_force_spring_stiffness(m, 0.65, a);
        double kd =
            (hn_force_spring_torque(m, 0.65, a + h) - hn_force_spring_torque(m, 0.65, a - h)) /
            (2 * h);
        assert_near(k, kd, 1e-6 * fmax(1.0, fabs(kd)));
        double c = hn_force_stop_damping_slope(m, a);
        double cd = (hn_force_stop_damping(m, a + h) - hn_force_stop_damping(m, a - h)) / (2 * h);
        assert_near(c, cd, 1e-6 * fmax(1.0, fabs(cd)));
    }
    /* deep in the flexion stop, 4° past: P'(δ) = 3·5/δ_ref·(4/3)² N·m/rad on top of s·M' */
    double a = 11.0 * HN_DEG, dref = 3.0 * HN_DEG;
    double k = hn_force_spring_stiffness(m, 0.0, a);
    assert_near(k, -3.0 * 5.0 / dref * (16.0 / 9.0), 1e-9); /* the spring resists: < 0 */
}

static double c_const(double t, void *data)
{
    (void)t;
    return *(const double *)data;
}

/* A pendulum with a linear spring k and damper c: θ̈ = -(k θ + c θ̇ + m g L sin θ)/J
 * about the pin, J = Icg + m L². The structured Jacobian is [[0, 1], [-k/J, -c/J]]
 * exactly; it leaves out gravity's -m g L cos θ / J. */
static void test_pendulum_jacobian_is_analytic(void **state)
{
    (void)state;
    const double mass = 2.0, L = 0.3, Icg = 0.01, k = 7.0, c = 0.4;
    const double J = Icg + mass * L * L;
    hn_model m;
    hn_test_one_body_model(&m, mass, L, Icg, k,
                           0.0); /* its gravity and damping unused: p has them */
    double cv = c;
    for (int grav = 0; grav < 2; grav++) {
        double g = grav ? 9.81 : 0.0;
        hn_dyn_params p = {.gravity_mps2 = g,
                           .stiffness_scale = 1.0,
                           .damping = c_const,
                           .damping_data = &cv,
                           .stop_damping_factor = 1.0};
        hn_dyn *d;
        assert_int_equal(hn_dyn_create(&m, &p, &d), HN_OK);
        double y[2] = {0.3, -1.2}, Jm[4];
        assert_int_equal(hn_dyn_jacobian(d, 0.1, y, Jm), 0);
        /* column-major: J[i + j·2] */
        assert_near(Jm[0], 0.0, 1e-15);
        assert_near(Jm[2], 1.0, 1e-15);
        assert_near(Jm[1], -k / J, 1e-9);
        assert_near(Jm[3], -c / J, 1e-9);
        /* the exact ∂θ̈/∂θ from central differences: the structured one plus gravity's term */
        double yp[2] = {y[0] + 1e-6, y[1]}, ym[2] = {y[0] - 1e-6, y[1]}, fp[2], fm[2];
        assert_int_equal(hn_dyn_deriv(d, 0.1, yp, fp), 0);
        assert_int_equal(hn_dyn_deriv(d, 0.1, ym, fm), 0);
        double exact = (fp[1] - fm[1]) / 2e-6;
        assert_near(exact, -k / J - mass * g * L * cos(y[0]) / J, 1e-6);
        assert_near(exact - Jm[1], -mass * g * L * cos(y[0]) / J, 1e-6);
        hn_dyn_free(d);
    }
    hn_test_one_body_free(&m);
}

/* The female35 neck at the neutral posture, at rest, T1 fixed, no gravity:
 * every term the structured Jacobian leaves out is zero there (no motion,
 * no acceleration, no weight), so it equals the right-hand side's central
 * differences, all 16 × 16 entries. (The spring curve has a knot at 0, where
 * its curvature jumps: the differences' error is then O(h), hence the small h.) */
static void test_neck_jacobian_where_it_is_exact(void **state)
{
    (void)state;
    double cv = 1.7;
    hn_dyn_params p = {.gravity_mps2 = 0.0,
                       .stiffness_scale = 0.65,
                       .damping = c_const,
                       .damping_data = &cv,
                       .stop_damping_factor = 1.0};
    hn_dyn *d;
    assert_int_equal(hn_dyn_create(female, &p, &d), HN_OK);
    const int N = hn_dyn_size(d);
    assert_int_equal(N, 16);
    double y[16] = {0}, Js[256], worst = 0, scale = 0;
    assert_int_equal(hn_dyn_jacobian(d, 0.0, y, Js), 0);
    for (int j = 0; j < N; j++) {
        double yp[16], ym[16], fp[16], fm[16], h = 1e-8;
        memcpy(yp, y, sizeof y);
        memcpy(ym, y, sizeof y);
        yp[j] += h;
        ym[j] -= h;
        assert_int_equal(hn_dyn_deriv(d, 0.0, yp, fp), 0);
        assert_int_equal(hn_dyn_deriv(d, 0.0, ym, fm), 0);
        for (int i = 0; i < N; i++) {
            double exact = (fp[i] - fm[i]) / (2 * h);
            worst = fmax(worst, fabs(exact - Js[i + j * N]));
            scale = fmax(scale, fabs(exact));
        }
    }
    print_message("  |structured - central differences| <= %.2e of %.2e\n", worst, scale);
    assert_true(scale > 1e4); /* the light vertebrae: stiff */
    assert_true(worst < 1e-6 * scale);
    hn_dyn_free(d);
}

static hn_sim *run_case(int number, const hn_solver *o, double rtol, double atol)
{
    hn_sim *s;
    assert_int_equal(hn_sim_create(female, number, &s), HN_OK);
    assert_int_equal(hn_sim_set_solver(s, o), HN_OK);
    if (rtol > 0)
        assert_int_equal(hn_sim_set_tolerances(s, rtol, atol), HN_OK);
    if (hn_sim_run(s) != HN_OK)
        fail_msg("case %d: %s", number, hn_last_error());
    return s;
}

/* Largest |a - b| over every channel and row (NaN only where both are). */
static double max_difference(const hn_sim *a, const hn_sim *b)
{
    double worst = 0;
    assert_int_equal(hn_sim_channel_count(a), hn_sim_channel_count(b));
    for (int c = 0; c < hn_sim_channel_count(a); c++) {
        const double *x = hn_sim_channel(a, hn_sim_channel_name(a, c));
        const double *y = hn_sim_channel(b, hn_sim_channel_name(a, c));
        for (size_t i = 0; i < hn_sim_row_count(a); i++)
            if (!(isnan(x[i]) && isnan(y[i])))
                worst = fmax(worst, fabs(x[i] - y[i]));
    }
    return worst;
}

/* One Simbody system for settling and impact, and the input evaluated once
 * per right-hand side from the previous interval: the same equations and
 * the same arithmetic, so the same bits. */
static void test_system_reuse_and_input_once_change_no_bit(void **state)
{
    (void)state;
    hn_solver a, b;
    hn_solver_production(&a);
    a.one_system = 0;
    a.input_once = 0;
    hn_solver_production(&b);
    b.one_system = 1;
    b.input_once = 1;
    hn_sim *x = run_case(5, &a, 0, 0), *y = run_case(5, &b, 0, 0);
    assert_true(max_difference(x, y) == 0.0);
    hn_sim_stats sx, sy;
    hn_sim_stats_get(x, &sx);
    hn_sim_stats_get(y, &sy);
    assert_int_equal(sx.steps, sy.steps);
    assert_int_equal(sx.rhs_evals, sy.rhs_evals);
    hn_sim_free(x);
    hn_sim_free(y);
}

/* The former integration (difference-quotient Jacobian, one system per
 * stage, the settling run at the run's tolerances) and the production
 * settings, both tight: they integrate the same model. */
static void test_production_and_baseline_agree_when_tight(void **state)
{
    (void)state;
    hn_solver base, prod;
    hn_solver_baseline(&base);
    hn_solver_production(&prod);
    prod.settle_tolerance_factor = 1.0;
    hn_sim *x = run_case(3, &base, 1e-9, 1e-11), *y = run_case(3, &prod, 1e-9, 1e-11);
    const char *names[] = {hn_channel_name(HN_CH_HEAD_REL_T1), hn_channel_name(HN_CH_HEAD_X),
                           hn_channel_name(HN_CH_UPPER_NECK_FX)};
    const double tol[] = {1e-5, 1e-5, 1e-3}; /* deg, mm, N */
    for (int k = 0; k < 3; k++) {
        const double *u = hn_sim_channel(x, names[k]), *v = hn_sim_channel(y, names[k]);
        double worst = 0;
        for (size_t i = 0; i < hn_sim_row_count(x); i++)
            worst = fmax(worst, fabs(u[i] - v[i]));
        print_message("  %s: |baseline - production| <= %.2e\n", names[k], worst);
        assert_true(worst < tol[k]);
    }
    hn_sim_free(x);
    hn_sim_free(y);
}

static void t1_wave(double t, double q[3], double v[3], double a[3], void *data)
{
    (void)data;
    for (int i = 0; i < 3; i++) {
        q[i] = 0.01 * sin(30.0 * t + i);
        v[i] = 0.3 * cos(30.0 * t + i);
        a[i] = -9.0 * sin(30.0 * t + i);
    }
}

/* With the controller (female35_active, posture+reflex, the reflex on):
 * the Jacobian's controller rows, and its joint rows' controller columns
 * (the inertial and gravity terms it leaves out do not depend on the
 * controller's states), against central differences of the chain's whole
 * right-hand side; the joint rows' joint columns hold the force laws'
 * slopes through M⁻¹ (the neglected terms are small there, checked loosely). */
static void test_control_jacobian_against_the_chain(void **state)
{
    (void)state;
    hn_model *m;
    assert_int_equal(hn_model_load("models/female35_active.yaml", &m), HN_OK);
    const int n = m->nbody, N = 2 * n + HN_CONTROL_STATES;
    hn_control c;
    assert_int_equal(hn_control_init(&c, m, HN_CONTROL_POSTURE_REFLEX, n), HN_OK);
    c.phi0_rad = 0.05;
    c.reflex_start_s = 0.0;
    for (int j = 0; j < n; j++)
        c.tone_Nm[j] = 0.1 * sin(j + 1.0);
    double coef = 0.7;
    hn_dyn_params p = {.gravity_mps2 = 9.81,
                       .stiffness_scale = 0.65,
                       .damping = c_const,
                       .damping_data = &coef,
                       .stop_damping_factor = 1.0,
                       .t1_motion = t1_wave,
                       .dynamics = HN_DYNAMICS_CHAIN,
                       .control = &c};
    hn_dyn *d;
    assert_int_equal(hn_dyn_create(m, &p, &d), HN_OK);
    double y[HN_MAX_STATE];
    for (int k = 0; k < N; k++)
        y[k] = k < n ? 0.02 * sin(3.0 * k) : (k < 2 * n ? 0.5 * cos(2.0 * k) : 0.0);
    y[2 * n + HN_CTL_DELAY1] = 0.002;
    y[2 * n + HN_CTL_DELAY2] = 0.03;
    y[2 * n + HN_CTL_ACT_EXT] = 0.3;
    y[2 * n + HN_CTL_ACT_FLEX] = 0.1;
    y[2 * n + HN_CTL_ACT_REFLEX] = 0.4;
    const double t = 0.05;
    double J[HN_MAX_STATE * HN_MAX_STATE];
    assert_int_equal(hn_dyn_jacobian_control(d, t, y, J), 0);
    double exact = 0.0, exact_scale = 0.0, joints = 0.0, joints_scale = 0.0;
    for (int k = 0; k < N; k++) {
        double yp[HN_MAX_STATE], ym[HN_MAX_STATE], fp[HN_MAX_STATE], fm[HN_MAX_STATE];
        double h = 1e-6 * fmax(1e-2, fabs(y[k]));
        memcpy(yp, y, sizeof yp);
        memcpy(ym, y, sizeof ym);
        yp[k] += h;
        ym[k] -= h;
        assert_int_equal(hn_dyn_deriv(d, t, yp, fp), 0);
        assert_int_equal(hn_dyn_deriv(d, t, ym, fm), 0);
        for (int i = n; i < N; i++) {
            double dq = (fp[i] - fm[i]) / (2 * h), jk = J[i + k * N];
            if (i >= 2 * n || k >= 2 * n) {
                exact = fmax(exact, fabs(jk - dq));
                exact_scale = fmax(exact_scale, fabs(dq));
            } else {
                joints = fmax(joints, fabs(jk - dq));
                joints_scale = fmax(joints_scale, fabs(dq));
            }
        }
    }
    print_message("  controller rows and columns: %.2e of %.2e; joint block: %.2e of %.2e\n", exact,
                  exact_scale, joints, joints_scale);
    assert_true(exact < 1e-5 * exact_scale);
    assert_true(joints < 0.05 * joints_scale);
    hn_dyn_free(d);
    hn_model_free(m);
}

static int setup(void **state)
{
    (void)state;
    return hn_model_load("models/female35.yaml", &female) == HN_OK ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    hn_model_free(female);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_force_slopes_are_the_laws_derivatives),
        cmocka_unit_test(test_pendulum_jacobian_is_analytic),
        cmocka_unit_test(test_neck_jacobian_where_it_is_exact),
        cmocka_unit_test(test_system_reuse_and_input_once_change_no_bit),
        cmocka_unit_test(test_production_and_baseline_agree_when_tight),
        cmocka_unit_test(test_control_jacobian_against_the_chain),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
