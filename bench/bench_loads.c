/*
 * bench_loads.c - what the end-of-range stops do to the kinematics and the
 * upper-neck loads (issue 9, "End stops as physics, not a wall").
 *
 * For every case of the model on its default load case, and for case 3 on
 * the Stemper et al. (2004) passive load case, prints:
 *   - the peak head angle relative to T1 (head_rel_t1_deg, largest
 *     magnitude; relative to t = 0, extension positive) and its time, or,
 *     where that lies at the run's end (hn_peak_at_end: the head still
 *     turning), "≥ X (still rising at T ms)" as simulate's summary, the lines
 *     below then taken at the run's end;
 *   - each joint's largest penetration past its range of motion, deg
 *     (E extension, F flexion; "-" never past it);
 *   - the ringing ratio of the unfiltered upper-neck loads upper_neck_fx_N,
 *     upper_neck_fz_N, upper_neck_my_Nm at the default 1 ms output: the total variation
 *     Σ|x[i+1] − x[i]| over the whole record divided by that of the same
 *     channel low-passed by a 2-pole Butterworth at 100 Hz run forward and
 *     backward (hn_butterworth2_filter: −6 dB at 100 Hz, zero phase);
 *     1.00 means no oscillation the filter removes;
 *   - the range of upper_neck_fz_N and the largest |head_ax_mps2|;
 *   - at the peak head angle, how the joints' torques split between the
 *     scaled torque-angle curve s·M(θ), the end stop's elastic torque P(δ),
 *     the stop's damping and the damper c(t) (sums of magnitudes over the
 *     joints, percent);
 *   - what absorbed the work from t = 0 to the peak, summed over the joints
 *     (a second run at 0.1 ms output, trapezoid rule): the change of the
 *     curve's and of the stop's potential energy, and the energy the damper
 *     c(t) and the stop's damping dissipated (∫ c θ̇² dt, with θ̇ recovered
 *     exactly from the damper channel, -(c + c_stop)·θ̇).
 *
 * usage: bench_loads [--stop T_Nm,DEPTH_DEG,EXPONENT,ALPHA_S_PER_RAD] [MODEL.yaml]
 *                    [PASSIVE_LOADCASE.yaml]   (run from the source tree)
 * --stop replaces the model's end stop (stiffness.stop_torque_Nm, stop_depth_deg,
 * stop_exponent, stop_dissipation_s_per_rad) for a sensitivity study.
 */
#include "bench_target.h"
#include "headneck.h"
#include "assess/score.h"
#include "model/injury.h"
#include "model/internal.h"
#include "numerics/signal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const LOADS[] = {"upper_neck_fx_N", "upper_neck_fz_N", "upper_neck_my_Nm"};
enum { NLOADS = 3 };
static const double LOWPASS_HZ = 100.0;

/* TV(x) / TV(low-passed x); NaN if the filter fails. */
static double ringing_ratio(const double *x, size_t n, double dt_s)
{
    double *lp = malloc(n * sizeof *lp);
    double r = NAN;
    if (lp && hn_butterworth2_filter(LOWPASS_HZ, dt_s, x, lp, n) == HN_OK)
        r = hn_total_variation(x, n) / hn_total_variation(lp, n);
    free(lp);
    return r;
}

/* c(t) as the run applies it (sim.c: c(0) throughout for a passive load case). */
static double reflex_damping(const hn_model *m, const hn_case *kase, const hn_loadcase *lc,
                             double t_s)
{
    int passive = lc && lc->damping == HN_DAMPING_PASSIVE;
    return hn_force_damping(m, kase->number, passive, 1.0, t_s);
}

/* One joint's channels at row i, split into the curve, the stop's elastic
 * torque, the stop's damping and c(t)'s damping, and the joint rate (M
 * sign). The channels are the torques on the upper body, extension
 * positive: the spring channel is -hn_force_spring_torque(θ) = s·M(θ) ± P(δ) and
 * the damper channel (c + c_stop)·θ̇, with θ and θ̇ in M's sign. */
typedef struct joint_split {
    double curve, stop, stop_damping, damper, rate;
} joint_split;

static joint_split split(const hn_model *m, double scale, double c, const double *ang,
                         const double *spring, const double *damper, size_t i)
{
    joint_split js;
    double th = -ang[i] * HN_DEG;
    js.curve = scale * hn_curve_eval(&m->spring, th);
    js.stop = spring[i] - js.curve;
    double cs = hn_force_stop_damping(m, th);
    js.rate = c + cs > 0 ? damper[i] / (c + cs) : 0.0;
    js.stop_damping = c + cs > 0 ? damper[i] * cs / (c + cs) : 0.0;
    js.damper = damper[i] - js.stop_damping;
    return js;
}

static const double *joint_channel(const hn_sim *s, const char *joint, const char *suffix)
{
    char name[HN_NAME_LEN + 16];
    snprintf(name, sizeof name, "%s%s", joint, suffix);
    return hn_sim_channel(s, name);
}

static hn_sim *run(const hn_model *m, int number, const hn_loadcase *lc, double dt_s)
{
    hn_sim *s;
    if (hn_sim_create(m, number, &s) != HN_OK)
        return NULL;
    if ((lc && hn_sim_set_loadcase(s, lc) != HN_OK) ||
        hn_sim_set_output_interval(s, dt_s) != HN_OK || hn_sim_run(s) != HN_OK) {
        hn_sim_free(s);
        return NULL;
    }
    return s;
}

/* Work absorbed from t = 0 to t_peak_ms, J, summed over the joints:
 * [0] curve potential, [1] stop potential, [2] dissipated by c(t),
 * [3] dissipated by the stop's damping. */
static void energy_budget(const hn_model *m, const hn_case *kase, const hn_loadcase *lc,
                          const hn_sim *s, double scale, double t_peak_ms, double w[4])
{
    size_t n = hn_sim_row_count(s);
    const double *t = hn_sim_channel(s, "time_ms");
    for (int k = 0; k < 4; k++)
        w[k] = 0.0;
    for (int j = 0; j < m->nbody; j++) {
        const char *joint = m->body[j].joint_name;
        const double *ang = joint_channel(s, joint, "_deg");
        const double *spring = joint_channel(s, joint, "_spring_Nm");
        const double *damper = joint_channel(s, joint, "_damper_Nm");
        double prev[2] = {0, 0};
        size_t i;
        for (i = 0; i < n && t[i] <= t_peak_ms + 1e-9; i++) {
            double c = reflex_damping(m, kase, lc, t[i] * 1e-3);
            joint_split js = split(m, scale, c, ang, spring, damper, i);
            /* dissipated power c·θ̇² */
            double p[2] = {js.damper * js.rate, js.stop_damping * js.rate};
            if (i > 0)
                for (int k = 0; k < 2; k++)
                    w[2 + k] += 0.5 * (p[k] + prev[k]) * (t[i] - t[i - 1]) * 1e-3;
            prev[0] = p[0];
            prev[1] = p[1];
        }
        double th0 = -ang[0] * HN_DEG, th1 = -ang[i - 1] * HN_DEG;
        double full1 = hn_force_spring_energy(m, scale, th1);
        double full0 = hn_force_spring_energy(m, scale, th0);
        double curve1 = scale * hn_curve_integral(&m->spring, 0.0, th1);
        double curve0 = scale * hn_curve_integral(&m->spring, 0.0, th0);
        w[0] += curve1 - curve0;
        w[1] += (full1 - curve1) - (full0 - curve0);
    }
}

static int report(const hn_model *m, int number, const hn_loadcase *lc, const char *label)
{
    hn_sim *s = run(m, number, lc, 1e-3), *fine = s ? run(m, number, lc, 1e-4) : NULL;
    if (!s || !fine) {
        fprintf(stderr, "bench_loads: %s: %s\n", label, hn_last_error());
        hn_sim_free(s);
        return 1;
    }
    const hn_case *kase = hn_model_find_case(m, number);
    size_t n = hn_sim_row_count(s), ipk = 0;
    const double *t = hn_sim_channel(s, "time_ms"), *rel = hn_sim_channel(s, "head_rel_t1_deg");
    for (size_t i = 1; i < n; i++)
        if (fabs(rel[i]) > fabs(rel[ipk]))
            ipk = i;
    /* the largest |angle| at the run's end is no peak: the head still turning */
    const int at_end = hn_peak_at_end(t[ipk], t[n - 1]);
    const char *when = at_end ? "the run's end" : "the peak";
    char value[32], text[96];
    snprintf(value, sizeof value, "%.2f deg", rel[ipk]);
    hn_peak_when_text(value, rel[ipk] >= 0, t[ipk], t[n - 1], 0, text, sizeof text);
    printf("%s: peak head angle rel. T1 %s\n", label, text); /* as simulate's summary */

    /* penetration past the RoM; channels are extension positive (-θ_M) */
    printf("  max penetration past RoM, deg:");
    double sum[4] = {0, 0, 0, 0}; /* curve, stop, stop damping, damper c(t) */
    double c_pk = reflex_damping(m, kase, lc, t[ipk] * 1e-3);
    for (int j = m->nbody - 1; j >= 0; j--) {
        const char *joint = m->body[j].joint_name;
        const double *ang = joint_channel(s, joint, "_deg");
        double ext = 0, flex = 0;
        for (size_t i = 0; i < n; i++) {
            double th = -ang[i] * HN_DEG; /* M sign, flexion positive */
            ext = fmax(ext, m->rom_extension_rad - th);
            flex = fmax(flex, th - m->rom_flexion_rad);
        }
        if (ext <= 0 && flex <= 0)
            printf(" %s -", joint);
        else
            printf(" %s %.2f%c", joint, fmax(ext, flex) / HN_DEG, ext >= flex ? 'E' : 'F');
        joint_split js =
            split(m, kase->stiffness_scale, c_pk, ang, joint_channel(s, joint, "_spring_Nm"),
                  joint_channel(s, joint, "_damper_Nm"), ipk);
        sum[0] += fabs(js.curve);
        sum[1] += fabs(js.stop);
        sum[2] += fabs(js.stop_damping);
        sum[3] += fabs(js.damper);
    }
    printf("\n");
    double total = sum[0] + sum[1] + sum[2] + sum[3];
    printf("  joint torques at %s (sum over joints %.2f N·m): curve %.0f%%, stop %.0f%% "
           "(elastic %.0f%%, damping %.0f%%), damper c(t) %.0f%%\n",
           when, total, 100 * sum[0] / total, 100 * (sum[1] + sum[2]) / total, 100 * sum[1] / total,
           100 * sum[2] / total, 100 * sum[3] / total);
    double w[4];
    energy_budget(m, kase, lc, fine, kase->stiffness_scale, t[ipk], w);
    printf("  work to %s, J: curve %+.3f, stop %+.3f (stored), damper c(t) %.3f, stop "
           "damping %.3f (dissipated)\n",
           when, w[0], w[1], w[2], w[3]);

    double dt_s = (t[1] - t[0]) * 1e-3;
    printf("  ringing ratio TV/TV(%.0f Hz):", LOWPASS_HZ);
    for (int k = 0; k < NLOADS; k++)
        printf(" %s %.2f", LOADS[k], ringing_ratio(hn_sim_channel(s, LOADS[k]), n, dt_s));
    const double *fz = hn_sim_channel(s, "upper_neck_fz_N"),
                 *ax = hn_sim_channel(s, "head_ax_mps2");
    const double *my = hn_sim_channel(s, "upper_neck_my_Nm");
    double fz_lo = fz[0], fz_hi = fz[0], ax_max = 0, my_max = 0;
    for (size_t i = 0; i < n; i++) {
        fz_lo = fmin(fz_lo, fz[i]);
        fz_hi = fmax(fz_hi, fz[i]);
        ax_max = fmax(ax_max, fabs(ax[i]));
        my_max = fmax(my_max, fabs(my[i]));
    }
    printf("\n  upper_neck_fz_N %.0f .. %.0f N, max |My| %.1f N·m, max |head_ax| %.0f m/s²\n",
           fz_lo, fz_hi, my_max, ax_max);
    hn_sim_free(s);
    hn_sim_free(fine);
    return 0;
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_loads [--stop T_Nm,DEPTH_DEG,EXPONENT,ALPHA_S_PER_RAD] [MODEL.yaml] "
               "[PASSIVE_LOADCASE.yaml]\n");
    int a = 1, override = 0;
    hn_stop_law stop;
    if (a + 1 < argc && !strcmp(argv[a], "--stop")) {
        if (sscanf(argv[a + 1], "%lf,%lf,%lf,%lf", &stop.torque_Nm, &stop.depth_rad, &stop.exponent,
                   &stop.dissipation_s_per_rad) != 4) {
            fprintf(stderr, "bench_loads: --stop T_Nm,DEPTH_DEG,EXPONENT,ALPHA_S_PER_RAD\n");
            return 2;
        }
        stop.depth_rad *= HN_DEG;
        override = 1;
        a += 2;
    }
    const char *path = argc > a ? argv[a] : "models/female35.yaml";
    const char *passive = argc > a + 1 ? argv[a + 1] : "models/loadcases/stemper2004_passive.yaml";
    hn_model *m;
    hn_loadcase *lc;
    if (hn_model_load(path, &m) != HN_OK || hn_loadcase_load(passive, &lc) != HN_OK) {
        fprintf(stderr, "bench_loads: %s\n", hn_last_error());
        return 1;
    }
    if (override)
        m->stop = stop;
    printf("model %s; 250 ms at 1 ms output, CVODE, default tolerances\n", path);
    printf("end stop: %g N·m at %g deg past the RoM, exponent %g, dissipation %g s/rad%s\n",
           m->stop.torque_Nm, m->stop.depth_rad / HN_DEG, m->stop.exponent,
           m->stop.dissipation_s_per_rad, override ? " (--stop)" : "");
    int bad = 0;
    for (int ci = 0; ci < hn_model_case_count(m); ci++) {
        char label[64];
        int number = hn_model_case_number(m, ci);
        snprintf(label, sizeof label, "case %d (default load case)", number);
        bad |= report(m, number, NULL, label);
    }
    bad |= report(m, 3, lc, "case 3, Stemper 2004 passive");
    hn_loadcase_free(lc);
    hn_model_free(m);
    return bad;
}
