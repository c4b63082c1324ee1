/*
 * bench_seat.c - what one seat test costs (docs/model.md §19, issue 24):
 * the settling and the pulse phase timed apart, and the pulse phase split
 * between the neck (the plugin's hnp_neck_start at t = 0 and hnp_neck_step
 * after, the head restraint included) and the rest (MuJoCo's steps and the
 * host's foam contacts, friction and belt), with the necks' CVODE steps per
 * coupling step. Three times: the settling neck given MuJoCo's T1 pose as
 * it is and the pulse neck at the plugin's tolerances (before), the pose
 * smoothed, and the pulse neck at its own tolerances (the defaults,
 * docs/model.md §19.4). CPU times of
 * one thread from clock(), the run's wall time from the monotonic clock;
 * the best of REPEATS runs. Then a backset study of five runs (20 to 100 mm,
 * as `seat-study` runs one on a thread): each run settled for itself (as
 * before) and all from one settled state (hn_seatrun_settle, the default),
 * their CPU and whether their criteria agree bit for bit. Prints its
 * figures (target: the 300 ms pulse phase in <= 1 s); never run by the
 * tests.
 *
 *   build/bench_seat [MODEL.yaml [BODY.xml [REPEATS]]]
 *     (default models/female35_active.yaml on models/hosts/female35_seated.xml,
 *      the generic seat, the medium pulse, backset 60 mm, dt 0.1 ms, 3 repeats)
 */
#include "bench_target.h"
#include "base/base.h"
#include "model/pulse.h"
#include "model/seat.h"
#include "seat_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { NSTUDY = 5 };

/* A backset study on one thread: each run settled for itself (shared 0) or
 * all from one settled state; CPU seconds, criteria into crit. */
static double study(hn_seatrun_opts *o, int shared, hn_seat_criteria crit[NSTUDY])
{
    char err[1600];
    clock_t c0 = clock();
    hn_seatrun_settled *st = NULL;
    if (shared && hn_seatrun_settle(o, &st, err, sizeof err)) {
        fprintf(stderr, "bench_seat: %s\n", err);
        exit(1);
    }
    for (int k = 0; k < NSTUDY; k++) {
        o->backset_mm = 20.0 + 20.0 * k;
        hn_seatrun_result r;
        if (shared ? hn_seatrun_from(o, st, &r, err, sizeof err)
                   : hn_seatrun(o, &r, err, sizeof err)) {
            fprintf(stderr, "bench_seat: %s\n", err);
            exit(1);
        }
        crit[k] = r.criteria;
        hn_seatrun_free(&r);
    }
    hn_seatrun_settled_free(st);
    o->backset_mm = 60;
    return (double)(clock() - c0) / CLOCKS_PER_SEC;
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_seat [MODEL.yaml [BODY.xml [REPEATS]]]   (from the source tree)\n");
    const char *model = argc > 1 ? argv[1] : "models/female35_active.yaml";
    const char *body = argc > 2 ? argv[2] : "models/hosts/female35_seated.xml";
    int repeats = argc > 3 ? (int)bench_count("bench_seat", "REPEATS", argv[3], 1, 100) : 3;
    hn_seat seat;
    hn_pulse pulse;
    if (hn_seat_load("models/seats/generic.yaml", &seat) != HN_OK ||
        hn_pulse_open("medium", "models", &pulse) != HN_OK) {
        fprintf(stderr, "bench_seat: %s (run from the source tree)\n", hn_last_error());
        return 1;
    }
    hn_seatrun_opts o;
    hn_seatrun_defaults(&o);
    o.body = body;
    o.seat_path = "models/seats/generic.yaml";
    o.seat = &seat;
    o.pulse = &pulse;
    o.model = model;
    o.backset_mm = 60;
    long steps = lround(o.duration_ms / o.dt_ms),
         settle_steps = lround(o.settle_ms / o.settle_dt_ms);
    printf(
        "seat test: %s on %s, generic seat, medium pulse, backset 60 mm, dt %g ms (best of %d)\n",
        model, body, o.dt_ms, repeats);
    /* the settling neck's T1 pose as MuJoCo gives it and the pulse neck at the plugin's
     * tolerances (before), then the pose smoothed, then the pulse neck at its own
     * tolerances (the defaults) */
    static const struct {
        int given;
        double rtol, atol;
        const char *what;
    } variant[] = {
        {1, 1e-6, 1e-8,
         "the settling neck given MuJoCo's T1 pose as it is, the pulse neck at the plugin's "
         "tolerances 1e-6, 1e-8 (before)"},
        {0, 1e-6, 1e-8,
         "the settling neck's T1 pose smoothed (hn_mjhost_smooth_pose), the pulse neck at the "
         "plugin's tolerances"},
        {0, 0, 0,
         "the pulse neck at HN_SEATRUN_PULSE_RTOL, _ATOL (1e-5, 1e-6 at 0.1 ms; the defaults)"},
    };
    for (int v = 0; v < 3; v++) {
        o.settle_t1_as_given = variant[v].given;
        o.pulse_rtol = variant[v].rtol;
        o.pulse_atol = variant[v].atol;
        double best_wall = 1e300, settle = 0, pulse_s = 1e300, neck = 0, cvode_pulse = 0,
               cvode_settle = 0, ext = NAN;
        int live = 0;
        for (int k = 0; k < (repeats > 0 ? repeats : 1); k++) {
            hn_seatrun_result r;
            char err[1600];
            double t0 = hn_now_s();
            int rc = hn_seatrun(&o, &r, err, sizeof err);
            double wall = hn_now_s() - t0;
            if (rc) {
                fprintf(stderr, "bench_seat: %s\n", err);
                hn_seatrun_free(&r);
                return 1;
            }
            if (r.cpu_pulse_s < pulse_s) {
                pulse_s = r.cpu_pulse_s, neck = r.cpu_neck_pulse_s, settle = r.cpu_settle_s,
                live = r.neck_live_settle, ext = r.criteria.ext.value;
                cvode_pulse = r.neck_pulse_steps > 0
                                ? (double)r.neck_pulse_cvode_steps / (double)r.neck_pulse_steps
                                : 0.0;
                cvode_settle = r.neck_settle_steps > 0
                                 ? (double)r.neck_settle_cvode_steps / (double)r.neck_settle_steps
                                 : 0.0;
            }
            if (wall < best_wall)
                best_wall = wall;
            hn_seatrun_free(&r);
        }
        printf("%s\n", variant[v].what);
        printf("  settling  %6.0f ms (%ld steps, the neck %s): %.3f s CPU\n", o.settle_ms,
               settle_steps,
               live ? "rigid for the first two thirds, live with control posture for the last"
                    : "rigid",
               settle);
        if (live)
            printf("            the live neck: %.1f CVODE steps per coupling step\n", cvode_settle);
        printf("  pulse     %6.0f ms (%ld steps): %.3f s CPU (target <= 1 s): the neck %.3f s "
               "(%.0f %%, %.1f us/step), MuJoCo and the host's contacts %.3f s (%.1f us/step)\n",
               o.duration_ms, steps, pulse_s, neck, 100.0 * neck / pulse_s, 1e6 * neck / steps,
               pulse_s - neck, 1e6 * (pulse_s - neck) / steps);
        printf("            the neck: %.1f CVODE steps per coupling step (bench_plugin's "
               "prescribed sled T1: about 1.4; docs/speed.md, the seat test)\n",
               cvode_pulse);
        printf("  peak head extension rel. T1 %.4f deg; whole run (load, settle, pulse, "
               "criteria): %.3f s wall\n",
               ext, best_wall);
    }
    hn_seat_criteria each[NSTUDY], once[NSTUDY];
    double cpu_each = study(&o, 0, each), cpu_once = study(&o, 1, once);
    int same = 1;
    for (int k = 0; k < NSTUDY; k++)
        same &= each[k].ext.value == once[k].ext.value && each[k].nic.value == once[k].nic.value &&
                each[k].fz.value == once[k].fz.value;
    printf("a backset study, %d runs (20 to 100 mm) on one thread: each settled for itself %.3f "
           "s CPU (%.3f s a run), from one settled state %.3f s CPU (%.3f s a run; the default "
           "of seat-study); criteria %s\n",
           NSTUDY, cpu_each, cpu_each / NSTUDY, cpu_once, cpu_once / NSTUDY,
           same ? "the same, bit for bit" : "DIFFERENT");
    hn_pulse_free(&pulse);
    return same ? 0 : 1;
}
