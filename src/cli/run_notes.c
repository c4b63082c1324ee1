/*
 * run_notes.c - what a finished case's run says on stderr beyond its
 * summary line (runopts.h hn_run_case_notes): the reflex that never
 * started, a restraint pressed on at t = 0, foam past the head's contour,
 * and a T1 motion no torso makes.
 */
#include "runopts.h"
#include "model/channels.h"

#include <math.h>
#include <stdio.h>

/* A T1 that turned more than this from its posture at t = 0 over a run
 * (deg): a seated torso in a rear impact turns some tens of degrees. */
#define HN_RUN_T1_TURN_NOTE_DEG 90.0

void hn_run_case_notes(const char *cmd, int case_number, const hn_run_options *o, hn_sim *sim)
{
    hn_sim_stats st;
    hn_sim_stats_get(sim, &st);
    size_t n = hn_sim_row_count(sim);
    /* posture+reflex asked for, no reflex had: said (the run's header only
     * read "from inf ms") */
    if (!(st.reflex_start_s <= o->duration_ms * 1e-3))
        if (!isnan(st.reflex_start_s))
            fprintf(stderr,
                    "headneck %s: note: case %d: the reflex %s: the run is posture control "
                    "with the dampers at the case's c(0) throughout (posture+reflex's dampers "
                    "follow the reflex, not c(t); --control posture keeps c(t)); see the control "
                    "block's onset_threshold_mps2 and reflex_delay_ms\n",
                    cmd, case_number,
                    isfinite(st.reflex_start_s)
                        ? "starts after the run's end"
                        : "never starts: T1's acceleration never reached its onset threshold");
    /* a restraint pressed on the head at t = 0 (a negative backset): the run
     * starts from a preload, as seat-test says (simulate said nothing of a
     * 1197 N push and a -64 NIC at t = 0) */
    const double *on = hn_sim_channel(sim, hn_channel_name(HN_CH_HR_CONTACT)),
                 *fn = hn_sim_channel(sim, hn_channel_name(HN_CH_HR_NORMAL));
    if (on && fn && n && on[0] > 0.5)
        fprintf(stderr,
                "headneck %s: note: case %d: the head is on the restraint at t = 0 (its force "
                "%.1f N): the values at t = 0 are the placement's preload, not the input's "
                "(a backset below 0 presses the pad in)\n",
                cmd, case_number, fn[0]);
    if (st.hr_deflection_max_m > st.hr_contour_radius_m)
        fprintf(
            stderr,
            "headneck %s: note: case %d: the head restraint's foam deflected %.0f mm, more "
            "than the head contour's %.0f mm radius: the pad has no bottoming (docs/model.md "
            "§18.3), so the contact past that depth means nothing: give a stiffer foam (the seat "
            "file's foam_k_N_per_m_n)\n",
            cmd, case_number, st.hr_deflection_max_m * 1e3, st.hr_contour_radius_m * 1e3);
    /* a prescribed T1 that turns over (an angular acceleration held: 2 s
     * of it turned T1 11,459 degrees in silence) */
    const double *th = hn_sim_channel(sim, hn_channel_name(HN_CH_T1_THETA)),
                 *t = hn_sim_channel(sim, HN_TIME_COLUMN);
    size_t far = 0;
    for (size_t i = 0; th && i < n; i++)
        if (fabs(th[i]) > fabs(th[far]))
            far = i;
    if (th && n && fabs(th[far]) > HN_RUN_T1_TURN_NOTE_DEG)
        fprintf(stderr,
                "headneck %s: note: case %d: T1 turned %.0f deg from its posture at t = 0 (at "
                "%.1f ms), beyond any seated torso's motion: is the input's t1_alpha_radps2 held "
                "too long, or in other units?\n",
                cmd, case_number, th[far], t[far]);
}
