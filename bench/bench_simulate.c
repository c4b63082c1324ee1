/*
 * bench_simulate.c - speed of one 250 ms simulation of each female35 case.
 *
 * Prints, per case and integrator, the median and minimum wall time over
 * repeated runs (settling included), the integrator's steps and right-hand
 * side evaluations, and the peak head angle relative to T1. The paper's
 * commercial implementation needs ~35 s per 250 ms run (paper §6).
 *
 * Then, per case, what the loads' 0.1 ms samples between the outputs cost
 * (docs/model.md §10.4: CFC 1000 and 600 need them): the median wall time of
 * CVODE runs with them and without (hn_solver.fine_loads).
 *
 * usage: bench_simulate [MODEL.yaml] [REPEATS]   (run from the source tree)
 */
#include "bench_target.h"
#include "headneck.h"
#include "model/channels.h"
#include "model/solver.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median wall time of repeats CVODE runs of case number, the loads
 * sampled between the outputs or not; 0 on a failure (message printed). */
static double median_wall(const hn_model *m, int number, int fine, int repeats)
{
    double *wall = calloc((size_t)repeats, sizeof *wall), med = 0;
    for (int r = 0; wall && r < repeats; r++) {
        hn_sim *s;
        hn_solver o;
        hn_solver_production(&o);
        o.fine_loads = fine;
        hn_sim_stats st;
        if (hn_sim_create(m, number, &s) != HN_OK || hn_sim_set_solver(s, &o) != HN_OK ||
            hn_sim_run(s) != HN_OK) {
            fprintf(stderr, "bench_simulate: %s\n", hn_last_error());
            hn_sim_free(s);
            free(wall);
            return 0;
        }
        hn_sim_stats_get(s, &st);
        wall[r] = st.wall_s;
        hn_sim_free(s);
    }
    if (wall) {
        qsort(wall, (size_t)repeats, sizeof *wall, cmp);
        med = wall[repeats / 2];
    }
    free(wall);
    return med;
}

static void fine_cost(const hn_model *m, int repeats)
{
    printf("\nthe loads every 0.1 ms between the outputs (CFC 1000 / 600), CVODE, median of %d:\n",
           repeats);
    printf("%-4s %12s %12s %10s %8s\n", "case", "with_s", "without_s", "cost_ms", "cost_%");
    for (int ci = 0; ci < hn_model_case_count(m); ci++) {
        int number = hn_model_case_number(m, ci);
        double on = median_wall(m, number, 1, repeats), off = median_wall(m, number, 0, repeats);
        printf("%-4d %12.4f %12.4f %10.2f %8.1f\n", number, on, off, 1e3 * (on - off),
               off > 0 ? 100.0 * (on - off) / off : 0.0);
    }
}

int main(int argc, char **argv)
{
    bench_help(argc, argv,
               "usage: bench_simulate [MODEL.yaml] [REPEATS]   (from the source tree)\n");
    const char *path = argc > 1 ? argv[1] : "models/female35.yaml";
    int repeats = argc > 2 ? (int)bench_count("bench_simulate", "REPEATS", argv[2], 1, 1000) : 5;
    if (repeats < 1 || repeats > 1000)
        repeats = 5;
    hn_model *m;
    if (hn_model_load(path, &m) != HN_OK) {
        fprintf(stderr, "bench_simulate: %s\n", hn_last_error());
        return 1;
    }
    printf("model %s, %d repeats per row, 250 ms at 1 ms output, rtol %g, atol %g (defaults)\n",
           path, repeats, HN_SIM_DEFAULT_RTOL, HN_SIM_DEFAULT_ATOL);
    printf("%-4s %-6s %10s %10s %8s %9s %9s %6s %12s %14s\n", "case", "integ", "median_s", "min_s",
           "steps", "rhs_all", "rhs_jac", "jacs", "speedup_35s", "peak_rel_t1");
    for (int ci = 0; ci < hn_model_case_count(m); ci++) {
        int number = hn_model_case_number(m, ci);
        for (int integ = 0; integ < 2; integ++) {
            double *wall = calloc((size_t)repeats, sizeof *wall), peak = 0;
            hn_sim_stats st = {0};
            for (int r = 0; r < repeats; r++) {
                hn_sim *s;
                if (hn_sim_create(m, number, &s) != HN_OK ||
                    hn_sim_set_integrator(s, (hn_integrator)integ) != HN_OK ||
                    hn_sim_run(s) != HN_OK) {
                    fprintf(stderr, "bench_simulate: %s\n", hn_last_error());
                    return 1;
                }
                hn_sim_stats_get(s, &st);
                wall[r] = st.wall_s;
                const double *rel = hn_sim_channel(s, hn_channel_name(HN_CH_HEAD_REL_T1));
                for (size_t i = 0; i < hn_sim_row_count(s); i++)
                    peak = fmax(peak, fabs(rel[i]));
                hn_sim_free(s);
            }
            qsort(wall, (size_t)repeats, sizeof *wall, cmp);
            double med = wall[repeats / 2];
            /* right-hand sides: all of them, and those of the difference-quotient
             * Jacobians (CVODE's linear solver); Simbody's integrator does not count them */
            char rhs[32] = "-", rhs_jac[32] = "-", jacs[32] = "-";
            if (!integ) {
                snprintf(rhs, sizeof rhs, "%ld", st.rhs_evals);
                snprintf(rhs_jac, sizeof rhs_jac, "%ld", st.jac_rhs_evals);
                snprintf(jacs, sizeof jacs, "%ld", st.jac_evals);
            }
            printf("%-4d %-6s %10.4f %10.4f %8ld %9s %9s %6s %12.0f %13.2f°\n", number,
                   integ ? "rkm" : "cvode", med, wall[0], st.steps, rhs, rhs_jac, jacs, 35.0 / med,
                   peak);
            free(wall);
        }
    }
    fine_cost(m, repeats);
    hn_model_free(m);
    return 0;
}
