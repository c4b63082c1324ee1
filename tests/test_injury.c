/* test_injury.c - the injury criteria (docs/model.md §10) against closed
 * forms and by hand: NIC and its window, Nkm with a model's intercepts, the
 * load-cell transfer, the peak flags, the CFC classes the recorded
 * channels carry. */
#include "testutil.h"
#include "model/injury.h"
#include "model/internal.h"
#include "numerics/signal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a_T1 = A sin²(πt/τ) on [0, τ], then 0; a_head = 0 (A = 30 m/s², τ = 0.1 s).
 * v_rel = A (t/2 − τ/(4π) sin(2πt/τ)), constant Aτ/2 = 1.5 m/s after τ;
 * NIC = 0.2·a_rel + v_rel². */
#define A 30.0
#define TAU 0.1
static double a_rel(double t) { return t <= TAU ? A * pow(sin(HN_PI * t / TAU), 2) : 0.0; }
static double v_rel(double t)
{
    if (t > TAU)
        t = TAU;
    return A * (t / 2 - TAU / (4 * HN_PI) * sin(2 * HN_PI * t / TAU));
}
static double nic_exact(double t) { return 0.2 * a_rel(t) + v_rel(t) * v_rel(t); }

static void test_nic_closed_form(void **state)
{
    (void)state;
    enum { n = 251 };
    double t1[n], head[n], nic[n], best = 0, tbest = 0;
    for (int i = 0; i < n; i++) {
        t1[i] = a_rel(1e-3 * i);
        head[i] = 0;
        if (i <= 150 && nic_exact(1e-3 * i) > best)
            best = nic_exact(1e-3 * i), tbest = i;
    }
    double mx, tmx;
    /* no filter: only the trapezoid rule's O(dt²) error (< 1e-3 m²/s² here) */
    assert_int_equal(hn_nic(t1, head, n, 1e-3, 0, HN_NIC_BOSTROM_WINDOW_MS, nic, &mx, &tmx), HN_OK);
    for (int i = 0; i < n; i++)
        assert_near(nic[i], nic_exact(1e-3 * i), 1e-3);
    assert_near(mx, best, 1e-3);
    assert_near(tmx, tbest, 1.0);
    /* after the pulse NIC = (Aτ/2)² = 2.25; the maximum lies inside the pulse */
    assert_near(nic[200], 2.25, 1e-3);
    /* CFC 60 on this smooth 10-20 Hz pulse changes NIC by < 1 % of its maximum */
    assert_int_equal(hn_nic(t1, head, n, 1e-3, 60, HN_NIC_BOSTROM_WINDOW_MS, nic, &mx, &tmx),
                     HN_OK);
    for (int i = 0; i < n; i++)
        assert_near(nic[i], nic_exact(1e-3 * i), 0.01 * best);
    /* a 40 ms window: the maximum at or before 40 ms */
    assert_int_equal(hn_nic(t1, head, n, 1e-3, 0, 40.0, NULL, &mx, &tmx), HN_OK);
    double b40 = 0;
    for (int i = 0; i <= 40; i++)
        b40 = fmax(b40, nic_exact(1e-3 * i));
    assert_near(mx, b40, 1e-3);
    assert_true(tmx <= 40.0);
    assert_int_not_equal(hn_nic(t1, head, n, 1e-3, 77, 150, NULL, &mx, NULL), HN_OK);
}

/* The largest closed-form NIC on the 1 ms samples of [0, end_ms], and when. */
static double nic_exact_max(int end_ms, double *t_ms)
{
    double best = -INFINITY;
    for (int i = 0; i <= end_ms; i++)
        if (nic_exact(1e-3 * i) > best)
            best = nic_exact(1e-3 * i), *t_ms = i;
    return best;
}

/* The window of docs/model.md §10.1 on constructed signals. The head's x
 * relative to T1 is −60 + (t − 60)²/100 mm (least, the peak retraction, at
 * 60 ms); NIC is the sin² pulse above. With head-restraint contact ending
 * at 40 ms the window is [0, 40], and NIC, still rising there (its maximum
 * 6.66 m²/s² is at 54 ms), peaks at the window's end: 0.2·30·sin²(0.4π) +
 * (30·(0.02 − 0.1/(4π)·sin(0.8π)))². A head still moving rearward at 150 ms
 * ends the window at the cap; T0 by the 1 g rule. */
static void test_nic_window(void **state)
{
    (void)state;
    enum { n = 251 };
    double x[n], mono[n], nic[n], t1[n], head[n];
    for (int i = 0; i < n; i++) {
        x[i] = -60.0 + (i - 60.0) * (i - 60.0) / 100.0;
        mono[i] = -0.5 * i; /* rearward throughout */
        t1[i] = a_rel(1e-3 * i);
        head[i] = 0;
    }
    assert_int_equal(hn_nic_curve(t1, head, n, 1e-3, 0, nic), HN_OK);
    double end, mx, tmx;
    hn_nic_end_rule rule;
    assert_int_equal(hn_nic_window_end(x, n, 1e-3, 0.0, NAN, &end, &rule), HN_OK);
    assert_near(end, 60.0, 1e-12);
    assert_int_equal(rule, HN_NIC_END_RETRACTION);
    double want_t = -1, want = nic_exact_max(60, &want_t);
    assert_int_equal(hn_window_max(nic, n, 1e-3, 0.0, end, &mx, &tmx, NULL), HN_OK);
    assert_near(mx, want, 1e-3);
    assert_near(tmx, want_t, 0);
    assert_near(want_t, 54.0, 0); /* inside the window, before its end */
    assert_near(want,
                0.2 * A * pow(sin(0.54 * HN_PI), 2) +
                    pow(A * (0.027 - TAU / (4 * HN_PI) * sin(1.08 * HN_PI)), 2),
                1e-12);
    /* contact: the window ends where contact ends, whatever the retraction */
    assert_int_equal(hn_nic_window_end(x, n, 1e-3, 0.0, 40.0, &end, &rule), HN_OK);
    assert_near(end, 40.0, 1e-12);
    assert_int_equal(rule, HN_NIC_END_CONTACT);
    assert_int_equal(hn_window_max(nic, n, 1e-3, 0.0, end, &mx, &tmx, NULL), HN_OK);
    assert_near(tmx, 40.0, 0);
    assert_near(mx,
                0.2 * A * pow(sin(0.4 * HN_PI), 2) +
                    pow(A * (0.02 - TAU / (4 * HN_PI) * sin(0.8 * HN_PI)), 2),
                1e-3);
    assert_int_not_equal(hn_nic_window_end(x, n, 1e-3, 50.0, 45.0, &end, &rule), HN_OK);
    /* no peak of retraction before the cap: the window ends 150 ms after T0 */
    assert_int_equal(hn_nic_window_end(mono, n, 1e-3, 0.0, NAN, &end, &rule), HN_OK);
    assert_near(end, HN_NIC_CAP_MS, 1e-12);
    assert_int_equal(rule, HN_NIC_END_CAP);
    assert_int_equal(hn_nic_window_end(mono, n, 1e-3, 20.0, NAN, &end, &rule), HN_OK);
    assert_near(end, 170.0, 1e-12);
    /* a record shorter than the retraction: the head first a little forward
     * of its start (as in a 40 ms case, 0.38 mm) and back by the record's
     * end: the least is at T0, no retraction seen, and the window runs to
     * the record's end, not [T0, T0] (which gave NIC_max at T0) */
    double fwd[41];
    for (int i = 0; i < 41; i++)
        fwd[i] = 0.4 * sin(HN_PI * i / 40.0) + 1e-3;
    fwd[0] = 0.0;
    assert_int_equal(hn_nic_window_end(fwd, 41, 1e-3, 0.0, NAN, &end, &rule), HN_OK);
    assert_near(end, 40.0, 1e-12);
    assert_int_equal(rule, HN_NIC_END_CAP);
    assert_int_equal(hn_nic_window_end(fwd, 41, 1e-3, 10.0, NAN, &end, &rule), HN_OK);
    assert_near(end, 40.0, 1e-12); /* its least after T0 = 10 is at the end */
    assert_int_equal(rule, HN_NIC_END_CAP);
    fwd[5] = -0.1; /* behind its start at 5 ms: a retraction's end */
    assert_int_equal(hn_nic_window_end(fwd, 41, 1e-3, 0.0, NAN, &end, &rule), HN_OK);
    assert_near(end, 5.0, 1e-12);
    assert_int_equal(rule, HN_NIC_END_RETRACTION);
    /* T0: the onset is t = 0; the 1 g rule on a 37 m/s² sin² pulse of 150 ms
     * crosses 9.81 m/s² at (150/π) asin(√(9.81/37)) ms, within the CFC 60
     * filter's effect on this slow pulse */
    double sled[n], t0;
    for (int i = 0; i < n; i++)
        sled[i] = i <= 150 ? 37.0 * pow(sin(HN_PI * i / 150.0), 2) : 0.0;
    assert_int_equal(hn_nic_t0(NULL, n, 1e-3, HN_NIC_T0_ONSET, &t0), HN_OK);
    assert_near(t0, 0.0, 0.0);
    assert_int_equal(hn_nic_t0(sled, n, 1e-3, HN_NIC_T0_SLED_1G, &t0), HN_OK);
    assert_near(t0, 150.0 / HN_PI * asin(sqrt(9.81 / 37.0)), 0.1);
    for (int i = 0; i < n; i++)
        sled[i] = 5.0;
    assert_int_not_equal(hn_nic_t0(sled, n, 1e-3, HN_NIC_T0_SLED_1G, &t0), HN_OK);
    assert_int_not_equal(hn_window_max(nic, n, 1e-3, 300.0, 400.0, &mx, &tmx, NULL), HN_OK);
}

/* By hand with Schmitt's male intercepts: (Fx, My) = (422.5 N, −23.75 N·m):
 * 422.5/845 + 23.75/47.5 = 1.0, NEA; (−845 N, 44.05 N·m): 845/845 +
 * 44.05/88.1 = 1.5, NFP; (0, 0): 0. */
static void test_nkm_by_hand(void **state)
{
    (void)state;
    double fx[3] = {422.5, -845, 0}, my[3] = {-23.75, 44.05, 0}, nkm[3], mx;
    int q;
    size_t imax;
    assert_int_equal(hn_nkm(fx, my, 3, NULL, nkm, &mx, &q, &imax), HN_OK);
    assert_near(nkm[0], 1.0, 1e-12);
    assert_near(nkm[1], 1.5, 1e-12);
    assert_near(nkm[2], 0.0, 1e-12);
    assert_near(mx, 1.5, 1e-12);
    assert_int_equal(q, HN_NKM_NFP);
    assert_int_equal(imax, 1);
    assert_string_equal(hn_nkm_quadrant_name(HN_NKM_NEA), "NEA");
    double fx2[1] = {-100}, my2[1] = {-47.5};
    assert_int_equal(hn_nkm(fx2, my2, 1, NULL, NULL, &mx, &q, NULL), HN_OK);
    assert_near(mx, 100 / 845.0 + 1.0, 1e-12);
    assert_int_equal(q, HN_NKM_NEP);
    /* female35's intercepts 562 N, 47.8, 25.8 N·m: (281 N, −12.9 N·m) is
     * 0.5 + 0.5 = 1.0 in NEA (against 0.333 + 0.272 = 0.604 with the male's) */
    hn_nkm_intercepts f = {.shear_N = 562, .flexion_Nm = 47.8, .extension_Nm = 25.8};
    double fx3[1] = {281}, my3[1] = {-12.9};
    assert_int_equal(hn_nkm(fx3, my3, 1, &f, NULL, &mx, &q, NULL), HN_OK);
    assert_near(mx, 1.0, 1e-12);
    assert_int_equal(q, HN_NKM_NEA);
    assert_int_equal(hn_nkm(fx3, my3, 1, NULL, NULL, &mx, &q, NULL), HN_OK);
    assert_near(mx, 281 / 845.0 + 12.9 / 47.5, 1e-12);
    hn_nkm_intercepts bad = {.shear_N = 0, .flexion_Nm = 47.8, .extension_Nm = 25.8};
    assert_int_not_equal(hn_nkm(fx3, my3, 1, &bad, NULL, &mx, &q, NULL), HN_OK);
}

static void test_intercepts_parse(void **state)
{
    (void)state;
    hn_nkm_intercepts model = {
        .shear_N = 562, .flexion_Nm = 47.8, .extension_Nm = 25.8, .tag = 'D'};
    snprintf(model.source, sizeof model.source, "scaled");
    hn_nkm_intercepts ic;
    assert_int_equal(hn_nkm_intercepts_parse("male", &model, &ic), HN_OK);
    assert_near(ic.shear_N, 845, 0);
    assert_near(ic.flexion_Nm, 88.1, 0);
    assert_near(ic.extension_Nm, 47.5, 0);
    assert_int_equal(ic.tag, 'P');
    assert_non_null(strstr(ic.source, "Schmitt"));
    assert_int_equal(hn_nkm_intercepts_parse("model", &model, &ic), HN_OK);
    assert_near(ic.shear_N, 562, 0);
    assert_string_equal(ic.source, "scaled");
    assert_int_equal(hn_nkm_intercepts_parse("600,50.5,25", &model, &ic), HN_OK);
    assert_near(ic.shear_N, 600, 0);
    assert_near(ic.flexion_Nm, 50.5, 0);
    assert_near(ic.extension_Nm, 25, 0);
    assert_int_equal(ic.tag, 0);
    const char *bad[] = {"",           "female",   "600,50",  "600,50,25,1",
                         "600,-50,25", "600,50,x", "0,50,25", "inf,50,25"};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        assert_int_equal(hn_nkm_intercepts_parse(bad[k], &model, &ic), HN_ERR_ARG);
        assert_non_null(strstr(hn_last_error(), "F,Mflex,Mext"));
    }
    char text[160];
    assert_string_equal(hn_nkm_intercepts_text(&model, text, sizeof text),
                        "562 N, 47.8 N·m flexion, 25.8 N·m extension");
}

/* The load moved to a load cell (SAE J211 head axes, x forward, z down): a
 * load cell 17.78 mm above OC (the Hybrid III's, Euro NCAP CP 005) and 10
 * mm forward, Fx 100 N, Fz 200 N, My 5 N·m at OC: My_lc = 5 + 0.01778·100
 * + 0.010·200 = 8.778 N·m; Euro NCAP's transfer back, M_OC = My_lc −
 * 0.01778 Fx (forward offset 0), returns the OC moment. A force through OC
 * alone has at the load cell the moment of the force about it, r × F. */
static void test_load_cell(void **state)
{
    (void)state;
    double fx[2] = {100, -300}, fz[2] = {200, 0}, my[2] = {5, 0}, lc[2];
    const double off[2] = {0.010, 0.01778};
    hn_load_cell_moment(fx, fz, my, 2, off, lc);
    assert_near(lc[0], 8.778, 1e-12);
    assert_near(lc[1], 0.01778 * -300, 1e-12);
    const double up[2] = {0, 0.01778};
    hn_load_cell_moment(fx, fz, my, 2, up, lc);
    assert_near(lc[0] - 0.01778 * fx[0], my[0], 1e-12);
    /* r × F in J211 axes, r from the load cell to OC = (−dx, 0, +dz) (z down),
     * F = (Fx, 0, Fz): its y part r_z F_x − r_x F_z = dz·Fx + dx·Fz */
    double rx = -off[0], rz = off[1];
    hn_load_cell_moment(fx, fz, (double[2]){0, 0}, 2, off, lc);
    assert_near(lc[0], rz * fx[0] - rx * fz[0], 1e-12);
    const double zero[2] = {0, 0};
    hn_load_cell_moment(fx, fz, my, 2, zero, lc);
    assert_near(lc[0], my[0], 0);
}

/* The peak flags: a curve rising to its end (the synthetic cases' head
 * angle), a hump and then a larger end, an interior peak, a peak 1 ms
 * before the end, and noise near zero that is no maximum. */
static void test_peak_flags(void **state)
{
    (void)state;
    enum { n = 251 };
    double rising[n], hump[n], inner[n], late[n], noisy[n];
    for (int i = 0; i < n; i++) {
        double t = i * 1e-3;
        rising[i] = 80.0 * t / 0.25;
        hump[i] = 10.0 * exp(-pow((i - 60) / 10.0, 2)) + 40.0 * pow(t / 0.25, 4);
        inner[i] = -100.0 * sin(HN_PI * t / 0.2) * (t <= 0.2);
        late[i] = -pow(i - 249.0, 2);
        noisy[i] = (i % 2 ? 1e-9 : 0) + 5.0 * exp(-pow((i - 120) / 20.0, 2));
    }
    hn_peak p;
    hn_peak_find(rising, n, 1e-3, &p);
    assert_true(p.at_end);
    assert_false(p.has_first_max);
    assert_near(p.value, 80.0, 1e-12);
    assert_near(p.t_ms, 250.0, 1e-12);
    hn_peak_find(hump, n, 1e-3, &p);
    assert_true(p.at_end);
    assert_true(p.has_first_max);
    assert_near(p.first_max_t_ms, 60.0, 1e-12);
    assert_near(p.first_max, hump[60], 1e-12);
    hn_peak_find(inner, n, 1e-3, &p);
    assert_false(p.at_end);
    assert_near(p.t_ms, 100.0, 1e-12);
    assert_near(p.value, -100.0, 1e-12);
    assert_true(p.has_first_max);
    assert_near(p.first_max_t_ms, 100.0, 1e-12);
    /* late[] is 0 at 249 ms and -1 at 250 ms: largest |value| -62001 at 0 ms */
    hn_peak_find(late, n, 1e-3, &p);
    assert_near(p.t_ms, 0.0, 0);
    assert_false(p.at_end);
    for (int i = 0; i < n; i++)
        late[i] = 1.0 - pow((i - 249.0) / 249.0, 2); /* the largest |value| at 249 ms */
    hn_peak_find(late, n, 1e-3, &p);
    assert_near(p.t_ms, 249.0, 0);
    assert_true(p.at_end); /* within 2 ms of the end: not a peak */
    assert_false(p.has_first_max);
    /* a flexion dip to −13 before an extension still rising at the end (the
     * synthetic case 3's head angle): no first maximum in the peak's sense */
    for (int i = 0; i < n; i++)
        late[i] = i < 100 ? -13.0 * sin(HN_PI * i / 100.0) : 80.0 * (i - 100) / 150.0;
    hn_peak_find(late, n, 1e-3, &p);
    assert_true(p.at_end);
    assert_near(p.value, 80.0, 1e-12);
    assert_false(p.has_first_max);
    /* a flat top whose larger sample comes second, within the plateau's 1e-6
     * (female35_active on the Stemper pulse: 79.2243115 at 210 ms, 79.2243253
     * at 211): the peak where the plateau begins, by hn_peak_index too (which
     * simulate's summary, sweep and cosim use: they said 211, validate 210),
     * and the first maximum no later than it (it was 211, after the peak) */
    static double top[300];
    for (int i = 0; i < n; i++)
        top[i] = 79.0 - 1e-3 * (i - 210.0) * (i - 210.0);
    top[210] = 79.2243115, top[211] = 79.2243253;
    hn_peak_find(top, n, 1e-3, &p);
    assert_int_equal(p.index, 210);
    assert_int_equal(hn_peak_index(top, n), 210);
    assert_true(p.has_first_max);
    assert_near(p.first_max_t_ms, 210.0, 0);
    assert_true(p.first_max == top[210]);
    hn_peak_find(noisy, n, 1e-3, &p);
    assert_true(p.has_first_max);
    assert_near(p.first_max_t_ms, 120.0, 1e-12);
    /* a plateau from 160 ms on (T1's displacement once its motion ends),
     * rounding noise at the end: the peak is where the plateau begins */
    for (int i = 0; i < n; i++)
        late[i] = i < 160 ? -15.0 * i / 160.0 : -15.0 - (i == 250 ? 1e-12 : 0);
    hn_peak_find(late, n, 1e-3, &p);
    assert_near(p.t_ms, 160.0, 0);
    assert_false(p.at_end);
    /* a wiggle of 5 % of the peak early on is no first maximum */
    for (int i = 0; i < n; i++)
        late[i] =
            (i < 10 ? 0.5 * sin(HN_PI * i / 10.0) : 0) + (i >= 10 ? 10.0 * (i - 10) / 240.0 : 0);
    hn_peak_find(late, n, 1e-3, &p);
    assert_true(p.at_end);
    assert_false(p.has_first_max);
}

/* The single-pass J211 design is a 2-pole Butterworth at fd = 2.0775·CFC,
 * pre-warped: |H(f)|² = 1/(1 + (tan(πfT)/tan(πf_dT))⁴); run forward and
 * backward, a sine's amplitude is multiplied by |H(f)|², away from the ends. */
static double cfc_gain(int cfc, double f, double dt)
{
    double r = tan(HN_PI * f * dt) / tan(HN_PI * 2.0775 * cfc * dt);
    return 1.0 / (1.0 + pow(r, 4));
}

/* The recorded channels apply each class where it belongs: a 1500 Hz sine
 * on the loads' 0.1 ms grid comes out of Fx at CFC 1000's gain and out of
 * My at CFC 600's; the body-fixed accelerations at CFC 60; Boström's NIC
 * and the GTR 7 NIC are NIC of their inputs; Nkm uses the intercepts. */
static void test_recorded_channels(void **state)
{
    (void)state;
    const size_t nrow = 2501, per = 1; /* 0.1 ms rows: the fine grid is the output grid */
    const double dt = 1e-4, f = 1500.0;
    double *buf = calloc(20 * nrow, sizeof *buf);
    assert_non_null(buf);
    double *in[7], *out[14];
    for (int k = 0; k < 7; k++)
        in[k] = buf + k * nrow;
    for (int k = 0; k < 13; k++)
        out[k] = buf + (7 + k) * nrow;
    for (size_t i = 0; i < nrow; i++) {
        double t = dt * (double)i, s = sin(2 * HN_PI * f * t);
        in[0][i] = in[2][i] = s; /* fx, my */
        in[1][i] = 0;            /* fz */
        in[3][i] = a_rel(t);     /* head_ax_head: then T1 − head = −a_rel */
        in[4][i] = 0;
        in[5][i] = a_rel(t); /* t1_ax */
        in[6][i] = 0;        /* oc_ax */
    }
    hn_injury_record r = {.nrow = nrow,
                          .per_row = per,
                          .dt_s = dt,
                          .fx_fine = in[0],
                          .fz_fine = in[1],
                          .my_fine = in[2],
                          .head_ax_head = in[3],
                          .t1_ax_t1 = in[4],
                          .t1_ax = in[5],
                          .oc_ax = in[6],
                          .head_ax_head_cfc60 = out[0],
                          .t1_ax_t1_cfc60 = out[1],
                          .fx_cfc1000 = out[2],
                          .fz_cfc1000 = out[3],
                          .my_cfc600 = out[4],
                          .lc_fx_cfc1000 = out[5],
                          .lc_fz_cfc1000 = out[6],
                          .lc_my_cfc600 = out[7],
                          .nic = out[8],
                          .nic_bostrom_oc = out[9],
                          .nkm = out[10]};
    hn_injury_config cfg;
    hn_injury_config_default(&cfg);
    cfg.load_cell = 1;
    cfg.load_cell_m[1] = 0.02;
    char why[256];
    hn_injury_channels(&r, &cfg, why, sizeof why);
    assert_string_equal(why, "");
    double a1000 = 0, a600 = 0;
    for (size_t i = nrow / 4; i < 3 * nrow / 4; i++) {
        a1000 = fmax(a1000, fabs(out[2][i]));
        a600 = fmax(a600, fabs(out[4][i]));
    }
    assert_near(a1000, cfc_gain(1000, f, dt), 0.01);
    assert_near(a600, cfc_gain(600, f, dt), 0.01);
    assert_true(cfc_gain(600, f, dt) < 0.5 && cfc_gain(1000, f, dt) > 0.8); /* they differ */
    /* CFC 60 on the body-fixed accelerations: that filter, that input */
    double *ref = calloc(nrow, sizeof *ref);
    assert_int_equal(hn_cfc_filter(60, dt, in[3], ref, nrow), HN_OK);
    for (size_t i = 0; i < nrow; i++)
        assert_near(out[0][i], ref[i], 1e-12);
    /* the load cell 20 mm above OC: My + 0.02 Fx, both after their filters */
    for (size_t i = 0; i < nrow; i++)
        assert_near(out[7][i], out[4][i] + 0.02 * out[2][i], 1e-12);
    /* NIC (GTR 7) of T1 0 minus head a_rel: 0.2·(−a) + v²; Boström's of a_rel */
    double *nic = calloc(nrow, sizeof *nic);
    assert_int_equal(hn_nic_curve(out[1], out[0], nrow, dt, 0, nic), HN_OK);
    for (size_t i = 0; i < nrow; i++)
        assert_near(out[8][i], nic[i], 1e-12);
    assert_near(out[9][1000], nic_exact(0.1), 0.02 * 2.25); /* CFC 60, dt² error */
    /* Nkm from the filtered loads with the male intercepts */
    for (size_t i = nrow / 4; i < nrow / 4 + 10; i++)
        assert_near(out[10][i],
                    fabs(out[2][i]) / 845.0 + fabs(out[4][i]) / (out[4][i] >= 0 ? 88.1 : 47.5),
                    1e-12);
    /* a record at 1 ms cannot carry CFC 1000: NaN and a reason, NIC still computed */
    r.nrow = 251;
    r.dt_s = 1e-3;
    hn_injury_channels(&r, &cfg, why, sizeof why);
    assert_non_null(strstr(why, "CFC 1000"));
    assert_true(isnan(out[2][10]) && isnan(out[10][10]));
    assert_false(isnan(out[8][10]));
    free(nic);
    free(ref);
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nic_closed_form),   cmocka_unit_test(test_nic_window),
        cmocka_unit_test(test_nkm_by_hand),       cmocka_unit_test(test_intercepts_parse),
        cmocka_unit_test(test_load_cell),         cmocka_unit_test(test_peak_flags),
        cmocka_unit_test(test_recorded_channels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
