/*
 * test_dynamics.c - the Simbody system and both integrators against
 * analytic solutions: a rigid pendulum on one revolute joint (small-angle
 * period, large-angle period from the complete elliptic integral, energy),
 * a linear spring-damper joint (closed-form decay), a bounce off an end stop
 * (elastic: energy conserved; dissipative: Hunt & Crossley's loss), and
 * energy conservation of the whole female35 neck, driven into its end
 * stops, with gravity and damping off, on the chain and on Simbody's
 * system (CVODE and RKM).
 */
#include "testutil.h"
#include "model/internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static char *const dir = hn_test_dir; /* testutil.h */
static char rest_input[512];          /* T1 at rest for 3 s */

static void rest_loadcase(hn_loadcase *lc)
{
    memset(lc, 0, sizeof *lc);
    snprintf(lc->name, sizeof lc->name, "rest");
    snprintf(lc->input_path, sizeof lc->input_path, "%s", rest_input);
    lc->posture = HN_POSTURE_NEUTRAL;
    lc->damping = HN_DAMPING_CASE;
}

static hn_sim *run(const hn_model *m, const hn_loadcase *lc, hn_integrator integ, double dur,
                   double dt, double rtol, const double *q0, const double *u0, double g)
{
    hn_sim *s;
    assert_int_equal(hn_sim_create(m, 1, &s), HN_OK);
    assert_int_equal(hn_sim_set_loadcase(s, lc), HN_OK);
    assert_int_equal(hn_sim_set_duration(s, dur), HN_OK);
    assert_int_equal(hn_sim_set_output_interval(s, dt), HN_OK);
    assert_int_equal(hn_sim_set_integrator(s, integ), HN_OK);
    assert_int_equal(hn_sim_set_tolerances(s, rtol, rtol * 1e-2), HN_OK);
    assert_int_equal(hn_sim_set_gravity(s, g), HN_OK);
    assert_int_equal(hn_sim_set_initial_joints(s, q0, u0, hn_model_joint_count(m)), HN_OK);
    hn_status st = hn_sim_run(s);
    if (st != HN_OK)
        fail_msg("run failed: %s", hn_last_error());
    return s;
}

/* Mean period from the upward zero crossings of theta (linear interpolation). */
static double period(const double *t, const double *th, size_t n)
{
    double first = -1, last = -1;
    int count = 0;
    for (size_t i = 1; i < n; i++)
        if (th[i - 1] < 0 && th[i] >= 0) {
            double tc = t[i - 1] + (t[i] - t[i - 1]) * (-th[i - 1]) / (th[i] - th[i - 1]);
            if (first < 0)
                first = tc;
            last = tc;
            count++;
        }
    assert_true(count >= 2);
    return (last - first) / (count - 1);
}

/* Complete elliptic integral of the first kind by the arithmetic-geometric mean. */
static double ellipk(double k)
{
    double a = 1.0, b = sqrt(1.0 - k * k);
    for (int i = 0; i < 30; i++) {
        double an = 0.5 * (a + b);
        b = sqrt(a * b);
        a = an;
    }
    return HN_PI / (2.0 * a);
}

static void pendulum_case(hn_integrator integ)
{
    const double m = 2.0, L = 0.3, Icg = 0.01, g = 9.81;
    const double J = Icg + m * L * L; /* about the pin: 0.19 kg·m² */
    hn_model model;
    hn_test_one_body_model(&model, m, L, Icg, 0.0, 0.0);
    hn_loadcase lc;
    rest_loadcase(&lc);

    /* Small angle: T0 = 2π sqrt(J / (m g L)) = 1.6519 s; at 0.01 rad the
     * amplitude correction (1 + θ0²/16) is 6e-6, below the 1e-4 tolerance. */
    double q0 = 0.01;
    hn_sim *s = run(&model, &lc, integ, 2.5, 1e-4, 1e-10, &q0, NULL, g);
    double T0 = 2 * HN_PI * sqrt(J / (m * g * L));
    double T =
        period(hn_sim_channel(s, "time_ms"), hn_sim_channel(s, "c0c1_deg"), hn_sim_row_count(s)) *
        1e-3;
    assert_near(T / T0, 1.0, 1e-4);
    hn_sim_free(s);

    /* Large angle, 2.5 rad: T = 4 sqrt(J/(m g L)) K(sin(θ0/2)), and energy conserved. */
    q0 = 2.5;
    s = run(&model, &lc, integ, 3.0, 1e-4, 1e-10, &q0, NULL, g);
    double Tl = 4.0 * sqrt(J / (m * g * L)) * ellipk(sin(q0 / 2));
    T = period(hn_sim_channel(s, "time_ms"), hn_sim_channel(s, "c0c1_deg"), hn_sim_row_count(s)) *
        1e-3;
    assert_near(T / Tl, 1.0, 1e-4);
    double e0, e, worst = 0;
    assert_int_equal(hn_sim_energy(s, 0, &e0), HN_OK);
    for (size_t i = 0; i < hn_sim_row_count(s); i++) {
        assert_int_equal(hn_sim_energy(s, i, &e), HN_OK);
        worst = fmax(worst, fabs(e - e0));
    }
    /* relative to the swing's energy m g L (1 - cos θ0) = 10.6 J */
    assert_true(worst / (m * g * L * (1 - cos(q0))) < 1e-6);
    hn_sim_free(s);
    hn_test_one_body_free(&model);
}

static void test_pendulum_cvode(void **state)
{
    (void)state;
    pendulum_case(HN_INTEGRATOR_CVODE);
}

static void test_pendulum_rkm(void **state)
{
    (void)state;
    pendulum_case(HN_INTEGRATOR_RKM);
}

/* J θ'' + c θ' + k θ = 0 from θ0 at rest: θ = θ0 e^{-ζωt}(cos ω_d t + ζω/ω_d sin ω_d t). */
static void test_linear_spring_damper_decay(void **state)
{
    (void)state;
    const double m = 1.0, L = 0.1, Icg = 0.001, k = 2.0, c = 0.05;
    const double J = Icg + m * L * L; /* 0.011 kg·m² */
    hn_model model;
    hn_test_one_body_model(&model, m, L, Icg, k, c);
    hn_loadcase lc;
    rest_loadcase(&lc);
    double q0 = 0.05;
    for (int integ = 0; integ < 2; integ++) {
        hn_sim *s = run(&model, &lc, (hn_integrator)integ, 1.0, 1e-3, 1e-10, &q0, NULL, 0.0);
        double w = sqrt(k / J), zeta = c / (2 * sqrt(k * J)), wd = w * sqrt(1 - zeta * zeta);
        const double *t = hn_sim_channel(s, "time_ms"), *th = hn_sim_channel(s, "c0c1_deg");
        const double *damper = hn_sim_channel(s, "c0c1_damper_Nm");
        assert_non_null(damper);
        double worst = 0.0, largest = 0.0;
        for (size_t i = 0; i < hn_sim_row_count(s); i++) {
            double tt = t[i] * 1e-3;
            double exact = q0 * exp(-zeta * w * tt) * (cos(wd * tt) + zeta * w / wd * sin(wd * tt));
            /* the channel is extension positive: -θ_M */
            assert_near(-th[i] * HN_DEG, exact, 1e-7);
            /* and the damper column is -c θ' in that sign: θ'_M of the closed form is
             * -θ0 ω²/ω_d e^{-ζωt} sin ω_d t, and the S column is -(-c θ'_M) */
            double rate = -q0 * w * w / wd * exp(-zeta * w * tt) * sin(wd * tt);
            worst = fmax(worst, fabs(damper[i] - c * rate));
            largest = fmax(largest, fabs(c * rate));
        }
        print_message("  integrator %d: damper column off -c θ' by %.2e N·m (|c θ'| up to %.3f)\n",
                      integ, worst, largest);
        assert_true(largest > 0.01);
        assert_true(worst < 1e-6);
        hn_sim_free(s);
    }
    hn_test_one_body_free(&model);
}

/* One body, free inside a ±0.05 rad range of motion (no curve, no c(t), no
 * gravity), sent into the flexion stop at v0: with the stop's damping off
 * (damping factor 0) the stop is a potential and the energy stays constant
 * through the bounce; with it on, the bounce keeps e = 1 - α·v0 of the rate
 * for small α·v0, i.e. it loses 2·α·v0 of the energy (Hunt & Crossley 1975;
 * forces.c), whatever the elastic law. */
static void test_stop_bounce(void **state)
{
    (void)state;
    const double m = 1.0, L = 0.1, Icg = 0.001, v0 = 0.05;
    hn_model model;
    hn_test_one_body_model(&model, m, L, Icg, 0.0, 0.0);
    model.rom_flexion_rad = 0.05;
    model.rom_extension_rad = -0.05;
    model.stop = (hn_stop_law){5.0, 3.0 * HN_DEG, 3.0, 0.2}; /* female35's */
    hn_loadcase lc;
    rest_loadcase(&lc);
    double q0 = 0.0, u0 = v0;
    for (int integ = 0; integ < 2; integ++) {
        for (int damped = 0; damped < 2; damped++) {
            hn_sim *s;
            assert_int_equal(hn_sim_create(&model, 1, &s), HN_OK);
            hn_sim_set_loadcase(s, &lc);
            hn_sim_set_duration(s, 2.5);
            hn_sim_set_gravity(s, 0.0);
            hn_sim_set_damping_factor(s, damped ? 1.0 : 0.0);
            hn_sim_set_tolerances(s, 1e-10, 1e-12);
            hn_sim_set_integrator(s, (hn_integrator)integ);
            hn_sim_set_initial_joints(s, &q0, &u0, 1);
            if (hn_sim_run(s) != HN_OK)
                fail_msg("%s", hn_last_error());
            const double *th = hn_sim_channel(s, "c0c1_deg"); /* extension positive */
            size_t n = hn_sim_row_count(s), i = 0, out = 0;
            double deepest = 0.0;
            for (i = 0; i < n; i++) {
                double depth = -th[i] * HN_DEG - model.rom_flexion_rad;
                deepest = fmax(deepest, depth);
                if (deepest > 0 && depth < 0 && !out)
                    out = i; /* back inside the RoM */
            }
            assert_true(out > 0); /* it went in and came out */
            double e0, e1, worst = 0.0;
            hn_sim_energy(s, 0, &e0);
            hn_sim_energy(s, out, &e1);
            assert_near(e0, 0.5 * (Icg + m * L * L) * v0 * v0, 1e-12);
            for (i = 0; i < out; i++) {
                double e;
                hn_sim_energy(s, i, &e);
                worst = fmax(worst, fabs(e - e0) / e0);
            }
            print_message("  %s, stop damping %s: %.2f° deep, energy lost %.5f (2αv0 = %.5f)\n",
                          integ ? "rkm" : "cvode", damped ? "on" : "off", deepest / HN_DEG,
                          1.0 - e1 / e0, 2 * 0.2 * v0);
            assert_true(deepest > 0.3 * HN_DEG); /* into the stop: P = 5·(0.3/3)³ N·m there */
            if (!damped) {
                assert_true(worst < 1e-6);
            } else {
                /* first order in α·v0 = 0.01: the exact loss is 1.5 % below 2αv0 */
                assert_near((1.0 - e1 / e0) / (2 * 0.2 * v0), 1.0, 0.03);
                /* the damper channel carries the stop's dissipation */
                const double *dmp = hn_sim_channel(s, "c0c1_damper_Nm");
                double most = 0.0;
                for (i = 0; i < out; i++)
                    most = fmax(most, fabs(dmp[i]));
                assert_true(most > 0.0);
            }
            hn_sim_free(s);
        }
    }
    hn_test_one_body_free(&model);
}

/* The whole neck, no gravity, no damping, T1 at rest: kinetic + spring
 * energy stays constant (to 1e-6 relative over 250 ms), also when the
 * joints are thrown into their end stops (100 ms) (whose elastic part is a
 * potential; damping off switches the stops' dissipation off too). */
static void test_neck_energy_conserved(void **state)
{
    (void)state;
    hn_model *m;
    if (hn_model_load("models/female35.yaml", &m) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_loadcase lc;
    rest_loadcase(&lc);
    for (int into_stops = 0; into_stops < 2; into_stops++) {
        double q0[HN_MAX_BODIES], u0[HN_MAX_BODIES];
        for (int j = 0; j < m->nbody; j++) {
            q0[j] = (j % 2 ? -3.0 : 4.0) * HN_DEG * (into_stops ? 1.6 : 1.0);
            u0[j] = (j % 3 - 1) * (into_stops ? 4.0 : 0.5);
        }
        /* CVODE on the chain, CVODE on Simbody's system, RKM (Simbody's) */
        for (int run = 0; run < 3; run++) {
            int integ = run == 2;
            hn_sim *s;
            assert_int_equal(hn_sim_create(m, 3, &s), HN_OK);
            hn_sim_set_loadcase(s, &lc);
            hn_sim_set_gravity(s, 0.0);
            hn_sim_set_damping_factor(s, 0.0);
            hn_sim_set_tolerances(s, 1e-11, 1e-13);
            hn_sim_set_integrator(s, (hn_integrator)integ);
            hn_sim_set_dynamics(s, run == 0 ? HN_DYNAMICS_CHAIN : HN_DYNAMICS_SIMBODY);
            hn_sim_set_initial_joints(s, q0, u0, hn_model_joint_count(m));
            if (into_stops)
                hn_sim_set_duration(s, 0.1); /* the stops stiffen the system: keep it short */
            if (hn_sim_run(s) != HN_OK)
                fail_msg("%s", hn_last_error());
            double e0, e, worst = 0;
            hn_sim_energy(s, 0, &e0);
            assert_true(e0 > 1e-4);
            for (size_t i = 0; i < hn_sim_row_count(s); i++) {
                hn_sim_energy(s, i, &e);
                worst = fmax(worst, fabs(e - e0) / e0);
            }
            /* how far past the RoM the joints went (channels: extension positive) */
            double deepest = 0;
            for (int j = 0; j < m->nbody; j++) {
                char name[HN_NAME_LEN + 8];
                snprintf(name, sizeof name, "%s_deg", m->body[j].joint_name);
                const double *th = hn_sim_channel(s, name);
                for (size_t i = 0; i < hn_sim_row_count(s); i++)
                    deepest = fmax(deepest, fmax(-th[i] * HN_DEG - m->rom_flexion_rad,
                                                 m->rom_extension_rad + th[i] * HN_DEG));
            }
            print_message("  %s: energy %.6g J, worst relative drift %.2e, deepest %.2f° past "
                          "the RoM\n",
                          run == 2   ? "rkm (Simbody)"
                          : run == 1 ? "cvode, Simbody's system"
                                     : "cvode, the chain",
                          e0, worst, deepest / HN_DEG);
            assert_true(worst < 1e-6);
            if (into_stops)
                assert_true(deepest > 1.0 * HN_DEG);
            /* the motion is not trivial: the joints moved */
            const double *c4 = hn_sim_channel(s, "c4c5_deg");
            double span = 0;
            for (size_t i = 0; i < hn_sim_row_count(s); i++)
                span = fmax(span, fabs(c4[i] - c4[0]));
            assert_true(span > 0.5);
            hn_sim_free(s);
        }
    }
    hn_model_free(m);
}

static int setup(void **state)
{
    hn_test_dir_setup(state);
    snprintf(rest_input, sizeof rest_input, "%s/rest.csv", dir);
    hn_test_write(rest_input,
                  "# T1 at rest\ntime_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2\n"
                  "0,0,0,0,0\n3000,0,0,0,0\n");
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pendulum_cvode),
        cmocka_unit_test(test_pendulum_rkm),
        cmocka_unit_test(test_linear_spring_damper_decay),
        cmocka_unit_test(test_stop_bounce),
        cmocka_unit_test(test_neck_energy_conserved),
    };
    return cmocka_run_group_tests(tests, setup, hn_test_dir_teardown);
}
