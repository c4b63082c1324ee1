/* test_seat_criteria.c - the seat test's criteria (src/assess/seat_criteria.c,
 * docs/model.md §19.5) on records whose answers are known by hand, and the
 * Euro NCAP limits beside them in criteria.json. */
#include "testutil.h"
#include "assess/seat_criteria.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 3001 /* 300 ms at 0.1 ms */
#define DT 1e-4

static double t1[N], head[N], fx[N], fz[N], my[N], ext[N], sb[N], hr[N], vx[N];

static hn_seat_record make_record(int with_restraint)
{
    for (int i = 0; i < N; i++) {
        double t = i * DT * 1e3; /* ms */
        t1[i] = 10.0;            /* a_rel = 10 m/s² throughout: NIC = 2 + (0.01 t_ms)² */
        head[i] = 0.0;
        fx[i] = t <= 50 ? 6.0 * t : t <= 100 ? 300 - 7.0 * (t - 50) : -50.0 * (t > 200);
        fz[i] = 100.0 * sin(M_PI * t / 300.0); /* peak 100 N at 150 ms */
        my[i] = -23.75;                        /* half of the extension intercept */
        ext[i] = t < 120 ? 0.5 * t : 60.0;     /* 60 deg from 120 ms */
        sb[i] = t < 80 ? t / 10.0 : 8.0;
        hr[i] = t >= 60 && t <= 100 ? 200.0 * sin(M_PI * (t - 60) / 40.0) + 2.0 : 0.0;
        vx[i] = t > 100 ? 1.5 * exp(-pow((t - 150) / 20.0, 2)) : 0.0;
    }
    return (hn_seat_record){.n = N,
                            .dt_s = DT,
                            .t1_ax = t1,
                            .head_ax = head,
                            .fx = fx,
                            .fz = fz,
                            .my = my,
                            .ext_deg = ext,
                            .seatback_deg = sb,
                            .contact_N = with_restraint ? hr : NULL,
                            .head_vx_rel = with_restraint ? vx : NULL};
}

static void test_criteria_by_hand(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_criteria c;
    hn_seat_record r = make_record(1);
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    /* T-HRC: force above 1 N from 60 to 100 ms; its peak 202 N at 80 ms */
    assert_true(fabs(c.thrc_start.value - 60.0) < 0.05 && fabs(c.thrc_end.value - 100.0) < 0.05);
    assert_true(fabs(c.hr_force.value - 202.0) < 1e-9 && fabs(c.hr_force.t_ms - 80.0) < 0.05);
    /* NIC over [0, T-HRC(end)]: 2 + (0.01 x 100)² = 3 at 100 ms */
    assert_true(fabs(c.nic.value - 3.0) < 1e-6 && fabs(c.nic.t_ms - 100.0) < 0.05);
    /* Nkm to T-HRC(end): 300/845 + 23.75/47.5 at 50 ms (extension, anterior
     * shear); the loads at CFC 1000 (My constant passes CFC 600) round the
     * shear's tent top by 0.30 N (299.70: the filter alone, by hand) */
    assert_true(fabs(c.nkm_protocol.value - (299.70 / 845.0 + 0.5)) < 1e-5);
    assert_true(fabs(c.nkm_protocol.t_ms - 50.0) < 0.05);
    assert_string_equal(c.nkm_protocol_quadrant, "NEA");
    assert_non_null(
        strstr(c.nkm_protocol.why, "over [0, T-HRC(end)] as NIC, Fx and Fz CFC 1000, My CFC 600"));
    /* the -50 N step at 200 ms overshoots to -52.67 N (the filter alone) */
    assert_true(fabs(c.fx_pos.value - 299.70) < 5e-3 && fabs(c.fx_neg.value + 52.67) < 5e-3);
    assert_non_null(strstr(c.fx_pos.why, "CFC 1000"));
    assert_true(fabs(c.fz.value - 100.0) < 1e-6 && fabs(c.fz.t_ms - 150.0) < 0.05);
    /* My -23.75 N·m throughout (a constant passes CFC 600): the extension
     * peak, and no flexion */
    assert_true(fabs(c.my_ext.value + 23.75) < 1e-9 && c.my_flex.value == 0.0);
    assert_non_null(strstr(c.my_ext.why, "upper neck moment, extension (My < 0), CFC 600"));
    assert_true(fabs(c.t1_ax.value - 10.0 / 9.80665) < 1e-6); /* a constant passes CFC 60 */
    assert_true(fabs(c.ext.value - 60.0) < 1e-9 && fabs(c.ext.t_ms - 120.0) < 0.05);
    assert_true(fabs(c.seatback.value - 8.0) < 1e-9);
    /* rebound: the largest forward velocity after T-HRC(end): 1.5 m/s at 150 ms */
    assert_true(fabs(c.rebound.value - 1.5) < 1e-9 && fabs(c.rebound.t_ms - 150.0) < 0.05);
    /* T-HRC at the seat file's threshold when the record gives it (it said
     * "above 1 N" whatever the threshold): 200 sin(π(t - 60)/40) + 2 > 150
     * from 60 + 40 asin(0.74)/π = 70.61 ms */
    r.contact_threshold_N = 150.0;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(fabs(c.thrc_start.value - 70.61) <= 0.1); /* the next 0.1 ms sample */
    assert_non_null(strstr(c.thrc_start.why, "above 150 N (the seat file's contact_threshold_N)"));
    /* without a restraint: NIC over the project's 150 ms, 2 + 1.5² = 4.25; no T-HRC */
    r = make_record(0);
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(fabs(c.nic.value - 4.25) < 1e-6 && fabs(c.nic.t_ms - 150.0) < 0.05);
    assert_false(c.thrc_start.available || c.rebound.available || c.hr_force.available);
    assert_non_null(strstr(c.rebound.why, "no head restraint"));
}

/* A largest value within HN_PEAK_AT_END_MS (2 ms) of the record's end, 2
 * ms itself included as everywhere else in the project (hn_peak_at_end), is
 * marked as no peak; 2.1 ms before the end it is a peak. The seatback's
 * rotation here is a tent whose top is moved. */
static void test_extreme_at_the_record_end(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    static const struct {
        int before_end; /* samples of 0.1 ms */
        int marked;
    } cases[] = {{0, 1}, {19, 1}, {20, 1}, {21, 0}, {100, 0}};
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        hn_seat_record r = make_record(0);
        int top = N - 1 - cases[k].before_end;
        for (int i = 0; i < N; i++)
            sb[i] = 10.0 - 0.01 * abs(i - top);
        hn_seat_criteria c;
        assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
        assert_true(fabs(c.seatback.value - 10.0) < 1e-12);
        assert_true(fabs(c.seatback.t_ms - top * DT * 1e3) < 1e-9);
        if (cases[k].marked != (strstr(c.seatback.why, "AT THE RECORD'S END") != NULL) ||
            cases[k].marked != c.seatback.at_end)
            fail_msg("the top %d samples before the end: at_end %d, '%s'", cases[k].before_end,
                     c.seatback.at_end, c.seatback.why);
    }
}

/* A record cut at 100 ms: every criterion whose value lies at its end says
 * so (at_end, and its text), the others do not; T-HRC(end) with the head
 * still on the restraint too. A head that only flexes has extension 0, not
 * -0, at t = 0. */
static void test_record_cut_short(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_record r = make_record(1);
    r.n = 1001; /* 0-100 ms: NIC, extension still rising, the restraint on at the end */
    for (int i = 0; i < N; i++)
        hr[i] = i * DT * 1e3 >= 60 ? 50.0 : 0.0;
    hn_seat_criteria c;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    const struct {
        const char *name;
        const hn_seat_value *v;
        int at_end;
    } want[] = {{"NIC", &c.nic, 1},
                {"extension", &c.ext, 1},
                {"T-HRC(end)", &c.thrc_end, 1},
                {"T-HRC(start)", &c.thrc_start, 0},
                {"seatback", &c.seatback, 0},
                {"tension", &c.fz, 1},
                {"shear fwd", &c.fx_pos, 0}};
    for (size_t k = 0; k < sizeof want / sizeof *want; k++) {
        const hn_seat_value *v = want[k].v;
        if (!v->available || v->at_end != want[k].at_end ||
            want[k].at_end != (strstr(v->why, "AT THE RECORD'S END") != NULL))
            fail_msg("%s: %g @ %g ms, at_end %d (expected %d): '%s'", want[k].name, v->value,
                     v->t_ms, v->at_end, want[k].at_end, v->why);
    }
    assert_true(fabs(c.thrc_end.value - 100.0) < 1e-9);
    assert_non_null(strstr(c.thrc_end.why, "the head is still on the restraint"));
    assert_false(c.rebound.available); /* still on the restraint */
    for (int i = 0; i < N; i++)
        ext[i] = -0.5 * i * DT * 1e3; /* flexion only: the largest extension is at t = 0 */
    ext[0] = -0.0;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(c.ext.value == 0.0 && !signbit(c.ext.value) && c.ext.t_ms == 0.0);
    make_record(1); /* the arrays as the other tests expect them */
}

/* One-sided peaks: a neck in compression throughout has a tension peak of 0,
 * not its smallest compression, and a head never sheared rearward (or
 * forward) a rearward (forward) peak of 0; each says where the curve came
 * closest. */
static void test_one_sided_peaks(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_record r = make_record(1);
    for (int i = 0; i < N; i++) {
        double t = i * DT * 1e3;
        fz[i] = -25.0 - 100.0 * sin(M_PI * t / 300.0); /* compression, closest -25 N at 0 */
        fx[i] = 2.0 + t / 100.0;                       /* forward only: 2 N to 5 N */
    }
    hn_seat_criteria c;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(c.fz.available && c.fz.value == 0.0 && !signbit(c.fz.value));
    assert_non_null(strstr(c.fz.why, "never in tension (closest -25 at 0.0 ms)"));
    assert_true(c.fx_neg.value == 0.0 && strstr(c.fx_neg.why, "never rearward (closest 2 at"));
    assert_false(c.fx_neg.at_end);
    assert_true(fabs(c.fx_pos.value - 5.0) < 1e-6 && c.fx_pos.at_end); /* still rising */
    for (int i = 0; i < N; i++)
        fx[i] = -fx[i]; /* rearward only, closest to forward at t = 0 */
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(c.fx_pos.value == 0.0 && strstr(c.fx_pos.why, "never forward (closest -2 at"));
    assert_true(fabs(c.fx_neg.value + 5.0) < 1e-6);
    for (int i = 0; i < N; i++)
        fz[i] = -100.0 + i * DT * 1e3 / 3.0; /* compression easing to 0 at the end */
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    assert_true(c.fz.value == 0.0 && c.fz.at_end);
    assert_non_null(strstr(c.fz.why, "AT THE RECORD'S END: the curve may still cross"));
    make_record(1);
}

/* Without head-restraint contact Nkm is taken over NIC's window, [0, 150
 * ms] (docs/model.md §19.5), not the whole record: a larger shear at 250 ms
 * is not its peak (it took the record's 2.5 (1000/845 + 0.5) at 250 ms). */
static void test_nkm_window_without_contact(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_record r = make_record(0);
    for (int i = 0; i < N; i++) {
        double t = i * DT * 1e3;
        if (t > 200)
            fx[i] = 1000.0 * exp(-pow((t - 250) / 10.0, 2));
    }
    hn_seat_criteria c;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    if (!(fabs(c.nkm_protocol.value - (299.70 / 845.0 + 0.5)) < 1e-5) ||
        !(fabs(c.nkm_protocol.t_ms - 50.0) < 0.05))
        fail_msg("Nkm %g at %g ms: expected %g at 50 ms (%s)", c.nkm_protocol.value,
                 c.nkm_protocol.t_ms, 299.70 / 845.0 + 0.5, c.nkm_protocol.why);
    assert_non_null(strstr(c.nkm_protocol.why, "over [0, 150 ms] as NIC"));
    assert_true(fabs(c.nkm_model.t_ms - 50.0) < 0.05);
    assert_true(fabs(c.fx_pos.value - 1000.0) < 0.5); /* the shear peak: the whole record */
    make_record(1);
}

/* The loads are filtered before their peaks are read (Fx, Fz at CFC 1000, My
 * at CFC 600, as simulate's): a one-sample spike of 100 N on a 50 N tension
 * counts 42 N of it (CFC 1000 at 10 kHz, by the filter alone), not 100; the
 * raw peak was 150 N. */
static void test_loads_filtered(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_record r = make_record(1);
    for (int i = 0; i < N; i++)
        fz[i] = 50.0 + (i == 1200 ? 100.0 : 0.0);
    hn_seat_criteria c;
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    if (!(fabs(c.fz.value - 92.2) < 0.1) || !(fabs(c.fz.t_ms - 120.0) < 0.05))
        fail_msg("tension %g N at %g ms: expected 92.2 N at 120 ms", c.fz.value, c.fz.t_ms);
    assert_non_null(strstr(c.fz.why, "CFC 1000"));
    make_record(1);
}

/* A record too coarse for CFC 1000 (0.25 ms: 4000 Hz) keeps its loads
 * unfiltered and says so (every criterion was lost to the filter's
 * refusal); a record cut at T1's fold names it where a value lies there; a
 * maximum at the 150 ms window's end without contact is marked. */
static void test_coarse_record_fold_and_window_end(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_record r = make_record(1);
    r.dt_s = 2.5e-4;
    r.n = 1201; /* 300 ms */
    hn_seat_criteria c;
    if (hn_seat_criteria_compute(&r, &male, &c) != HN_OK)
        fail_msg("%s", hn_last_error());
    assert_non_null(
        strstr(c.fz.why, "unfiltered: the record's 4000 Hz is too coarse for CFC 1000"));
    assert_non_null(strstr(c.nkm_protocol.why, "unfiltered"));
    r = make_record(1);
    r.n = 1801; /* cut at 180 ms, T1's fold */
    r.fold_cut_ms = 180.0;
    for (int i = 0; i < N; i++)
        sb[i] = i * DT * 1e3 / 10.0; /* rising to the cut */
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    if (!c.seatback.at_end ||
        !strstr(c.seatback.why, "AT T1'S FOLD (180.0 ms), WHERE THE CRITERIA STOP: not a peak"))
        fail_msg("%s", c.seatback.why);
    assert_non_null(strstr(c.fz.why, "over the record up to T1's fold"));
    r = make_record(0);
    for (int i = 0; i < N; i++)
        fx[i] = i * DT * 1e3 <= 150 ? 2.0 * i * DT * 1e3 : 300.0; /* rising at 150 ms */
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    if (!c.nkm_protocol.at_end || !strstr(c.nkm_protocol.why, "AT THE WINDOW'S END (150 ms)"))
        fail_msg("Nkm %g at %g ms: %s", c.nkm_protocol.value, c.nkm_protocol.t_ms,
                 c.nkm_protocol.why);
    make_record(1);
}

static void test_criteria_json_has_the_limits(void **state)
{
    (void)state;
    hn_nkm_intercepts male;
    hn_nkm_intercepts_male(&male);
    hn_seat_criteria c;
    hn_seat_record r = make_record(1);
    assert_int_equal(hn_seat_criteria_compute(&r, &male, &c), HN_OK);
    char dir[PATH_MAX], path[PATH_MAX + 16];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/criteria.json", dir);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    hn_seat_criteria_json(fp, &c, "medium", "a test", "the note");
    fclose(fp);
    char *text = hn_test_slurp(path);
    /* the medium pulse's NIC limits, with what they were set for */
    assert_non_null(strstr(text, "\"nic_max_m2ps2\": {\"value\": 3, \"t_ms\": 100"));
    assert_non_null(strstr(text, "\"higher_performance_limit\": 11, \"lower_performance_limit\": "
                                 "24, \"capping_limit\": 27"));
    assert_non_null(strstr(text, "\"set_for\": \"BioRID II, a 50th-percentile male dummy\""));
    assert_non_null(strstr(text, "\"nkm_quadrants\": {\"protocol\": \"NEA\""));
    assert_non_null(strstr(text, "\"limits_note\": \"the note\""));
    /* the upper-neck moment caps (30 N·m either way) beside the moment
     * peaks: My -23.75 N·m throughout, never in flexion; the lower-neck
     * caps said to be not assessed */
    assert_non_null(strstr(text, "\"upper_neck_extension_moment_peak_Nm\": {\"value\": -23.75, "));
    assert_non_null(strstr(text, "\"upper_neck_flexion_moment_peak_Nm\": {\"value\": 0, "));
    assert_non_null(strstr(text, "never in flexion (closest -23.75"));
    const char *ext = strstr(text, "\"upper_neck_extension_moment_peak_Nm\"");
    assert_non_null(ext);
    assert_non_null(strstr(ext, "\"capping_limit\": -30, \"tag\": \"P\", \"tag_means\": "
                                "\"stated in the source named (the protocol, through a "
                                "secondary source), not in the neck model's paper\""));
    assert_non_null(strstr(text, "\"not_assessed\": \"the protocol's lower-neck caps (Fx 360 N"));
    free(text);
    hn_test_rmdir(dir);
}

/* The limits' note follows the neck tested: BioRID II's size (a 50th male,
 * 175 cm, 78 kg) for male50, another size for female35 and for a 95th male;
 * a male neck was called "a 35th-percentile female's" on every seat test. */
/* The bands of the medium pulse's limits (HPL, LPL, cap), and the step
 * check's rule (hn_seat_step_sensitive), by hand. */
static hn_seat_value val(double v) { return (hn_seat_value){.available = 1, .value = v}; }

static void test_bands_and_step_rule(void **state)
{
    (void)state;
    hn_seat_criteria c;
    assert_string_equal(hn_seat_criterion_key(0), "nic_max_m2ps2");
    assert_string_equal(hn_seat_criterion_key(5), "upper_neck_tension_peak_N");
    assert_null(hn_seat_criterion_key(HN_SEAT_NCRITERIA));
    assert_ptr_equal(hn_seat_criterion(&c, 5), &c.fz);
    assert_ptr_equal(hn_seat_criterion(&c, HN_SEAT_NCRITERIA - 1), &c.rebound);
    assert_ptr_equal(hn_seat_criterion(&c, 7), &c.my_ext);
    /* the extension moment's cap: -30 N·m on the medium and high pulses */
    assert_int_equal(hn_seat_criterion_band("high", "upper_neck_extension_moment_peak_Nm", -29.0),
                     HN_SEAT_BAND_GREEN);
    assert_int_equal(hn_seat_criterion_band("high", "upper_neck_extension_moment_peak_Nm", -31.0),
                     HN_SEAT_BAND_RED);
    assert_int_equal(hn_seat_criterion_band("medium", "upper_neck_flexion_moment_peak_Nm", 30.0),
                     HN_SEAT_BAND_RED);
    /* NIC, medium: HPL 11, LPL 24, cap 27 */
    assert_int_equal(hn_seat_criterion_band("medium", "nic_max_m2ps2", 10.0), HN_SEAT_BAND_GREEN);
    assert_int_equal(hn_seat_criterion_band("medium", "nic_max_m2ps2", 11.0), HN_SEAT_BAND_GREEN);
    assert_int_equal(hn_seat_criterion_band("medium", "nic_max_m2ps2", 15.0), HN_SEAT_BAND_AMBER);
    assert_int_equal(hn_seat_criterion_band("medium", "nic_max_m2ps2", 24.5), HN_SEAT_BAND_RED);
    /* rearward shear: a negative cap alone (-360 N) */
    assert_int_equal(hn_seat_criterion_band("medium", "upper_neck_shear_rwd_peak_N", -100.0),
                     HN_SEAT_BAND_GREEN);
    assert_int_equal(hn_seat_criterion_band("medium", "upper_neck_shear_rwd_peak_N", -360.0),
                     HN_SEAT_BAND_RED);
    /* T1's cap is conditional (with T-HRC(start)): no band; no limits: none */
    assert_int_equal(hn_seat_criterion_band("medium", "t1_ax_peak_g", 30.0), HN_SEAT_BAND_NONE);
    assert_int_equal(hn_seat_criterion_band("medium", "nkm_model", 3.0), HN_SEAT_BAND_NONE);
    assert_int_equal(hn_seat_criterion_band("volunteer2021", "nic_max_m2ps2", 30.0),
                     HN_SEAT_BAND_NONE);
    double ch;
    hn_seat_value a = val(14.46), b = val(11.87);
    /* -17.9 %: not converged, whatever the bands (both amber) */
    assert_int_equal(hn_seat_step_sensitive("medium", 0, &a, &b, &ch), 1);
    assert_true(fabs(ch - (11.87 - 14.46) / 14.46) < 1e-12);
    a = val(14.0), b = val(14.5); /* 3.4 %, one band */
    assert_int_equal(hn_seat_step_sensitive("medium", 0, &a, &b, &ch), 0);
    a = val(10.9), b = val(11.1); /* 1.8 %, but across the HPL */
    assert_int_equal(hn_seat_step_sensitive("medium", 0, &a, &b, &ch), 1);
    a = val(10.9), b = val(11.1); /* the same without limits */
    assert_int_equal(hn_seat_step_sensitive("volunteer2021", 0, &a, &b, &ch), 0);
    a = val(3.0), b = val(3.5); /* tension: 14 %, but 0.5 N, below the 1 N floor */
    assert_int_equal(hn_seat_step_sensitive("volunteer2021", 5, &a, &b, &ch), 0);
    a = val(20.0), b = val(22.0); /* 9 %, 2 N */
    assert_int_equal(hn_seat_step_sensitive("volunteer2021", 5, &a, &b, &ch), 1);
    a = val(2.468), b = val(2.915); /* a flexion moment: 15 %, 0.45 N·m (a helper's run) */
    assert_int_equal(hn_seat_step_sensitive("medium", 6, &a, &b, &ch), 1);
    /* rearward shear -380.6 and -362.2 N: both past the -360 N cap, 4.8 %,
     * but the first-order estimate, -343.8, is not (the converged -346.6) */
    a = val(-380.6), b = val(-362.2);
    assert_int_equal(hn_seat_step_sensitive("high", 4, &a, &b, &ch), 1);
    a = val(-420.0), b = val(-405.0); /* 3.6 %, the estimate -390 still past it */
    assert_int_equal(hn_seat_step_sensitive("high", 4, &a, &b, &ch), 0);
    b.available = 0; /* a value at one step only */
    assert_int_equal(hn_seat_step_sensitive("medium", 5, &a, &b, &ch), 1);
    assert_true(isnan(ch));
    a.available = 0;
    assert_int_equal(hn_seat_step_sensitive("medium", 5, &a, &b, &ch), 0);
}

static void test_limits_note_names_the_neck(void **state)
{
    (void)state;
    static const struct {
        const char *file, *want;
    } m[] = {
        {"female35.yaml",
         "the neck tested here, female35 (160 cm, 50 kg), is of another size, and its tolerance "
         "is not known to be the same"},
        {"male50.yaml", "the neck tested here, male50 (175 cm, 78 kg), is of that size."},
        {"male95_from_male50.yaml", "male95_from_male50 (188 cm, 101 kg), is of another size"},
    };
    for (size_t k = 0; k < sizeof m / sizeof *m; k++) {
        char path[512], note[640];
        snprintf(path, sizeof path, "%s/models/%s", HN_SOURCE_DIR, m[k].file);
        hn_model *model;
        assert_int_equal(hn_model_load(path, &model), HN_OK);
        hn_seat_limits_note(model, note, sizeof note);
        if (!strstr(note, m[k].want) || !strstr(note, "BioRID II, a 50th-percentile male dummy"))
            fail_msg("%s: '%s'", m[k].file, note);
        hn_model_free(model);
    }
    /* a model file with a load cell: the note says the seat test does not use it */
    char dir[PATH_MAX], path[PATH_MAX + 16], note[640];
    hn_test_mkdtemp(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/lc.yaml", dir);
    char *text = hn_test_slurp(HN_SOURCE_DIR "/models/female35.yaml");
    char *at = strstr(text, "  nkm_shear_intercept_N: 562 ");
    assert_non_null(at);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "%.*s  load_cell_offset_mm: [0, 17.78]  # E a test's load cell\n%s",
            (int)(at - text), text, at);
    fclose(fp);
    free(text);
    hn_model *model;
    if (hn_model_load(path, &model) != HN_OK)
        fail_msg("%s", hn_last_error());
    hn_seat_limits_note(model, note, sizeof note);
    assert_non_null(strstr(note, "(the model file's load cell is not used here)."));
    hn_model_free(model);
    hn_test_rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_criteria_by_hand),
        cmocka_unit_test(test_criteria_json_has_the_limits),
        cmocka_unit_test(test_limits_note_names_the_neck),
        cmocka_unit_test(test_bands_and_step_rule),
        cmocka_unit_test(test_extreme_at_the_record_end),
        cmocka_unit_test(test_record_cut_short),
        cmocka_unit_test(test_one_sided_peaks),
        cmocka_unit_test(test_nkm_window_without_contact),
        cmocka_unit_test(test_loads_filtered),
        cmocka_unit_test(test_coarse_record_fold_and_window_end),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
