/*
 * joint_bounds.c - the stop share and extension bounds of one run, and the
 * segment peaks (joint_bounds.h; docs/model.md §4.7).
 */
#include "studies/joint_bounds.h"

#include "io/csv.h"
#include "model/channels.h"
#include "model/injury.h"

#include <math.h>
#include <string.h>

/* The row of the head's largest extension from neutral: the sum of the
 * joint angles (extension +), which is the head's angle relative to T1
 * measured from the neutral posture. */
static double head_angle(const double *const *ang, int n, size_t i)
{
    double s = 0.0;
    for (int j = 0; j < n; j++)
        s += ang[j][i];
    return s;
}

static size_t head_peak(const double *const *ang, int n, size_t rows, double *peak)
{
    size_t best = 0;
    *peak = -INFINITY;
    for (size_t i = 0; i < rows; i++) {
        double s = head_angle(ang, n, i);
        if (s > *peak) {
            *peak = s;
            best = i;
        }
    }
    /* a flat top peaks where it begins, as hn_peak_index's (simulate's and
     * validate's: it said 211 ms where they say 210) */
    for (size_t i = 0; i < best; i++) {
        double s = head_angle(ang, n, i);
        if (*peak > 0 && s >= *peak * (1.0 - 1e-6)) {
            *peak = s;
            return i;
        }
    }
    return best;
}

static void segment_peaks(hn_joint_bound *r, const double *a, const double *t, size_t rows,
                          double window_ms)
{
    const double end = t[rows - 1];
    const double window_end = window_ms > 0 && window_ms < end ? window_ms : end;
    r->peak_ext_deg = r->run_peak_ext_deg = -INFINITY;
    for (size_t i = 0; i < rows; i++) {
        double ms = t[i];
        if (a[i] > r->run_peak_ext_deg) {
            r->run_peak_ext_deg = a[i];
            r->run_peak_ms = ms;
        }
        if ((window_ms <= 0 || ms <= window_ms + 1e-9) && a[i] > r->peak_ext_deg) {
            r->peak_ext_deg = a[i];
            r->peak_ext_ms = ms;
        }
    }
    r->peak_ext_at_end = hn_peak_at_end(r->peak_ext_ms, window_end);
    r->run_peak_at_end = hn_peak_at_end(r->run_peak_ms, end);
}

/* "value@ms" as the table's column (time left-aligned), "*" after the time
 * where the value lies at its window's end (no peak). */
static void print_cell(FILE *fp, double deg, double ms, int at_end)
{
    char when[32];
    snprintf(when, sizeof when, "%.1f%s", ms, at_end ? "*" : "");
    fprintf(fp, " %6.2f@%-6s", deg + 0.0, when);
}

hn_status hn_joint_bounds_of(const hn_model *m, const hn_sim *sim, double scale, double window_ms,
                             hn_joint_bounds *b)
{
    if (!m || !sim || !b)
        return hn_error(HN_ERR_ARG, "hn_joint_bounds_of: NULL argument");
    memset(b, 0, sizeof *b);
    const int n = hn_model_joint_count(m);
    const size_t rows = hn_sim_row_count(sim);
    const double *t = hn_sim_channel(sim, HN_TIME_COLUMN);
    const double *ang[HN_MAX_BODIES];
    if (!t || rows == 0 || n <= 0 || n > HN_MAX_BODIES)
        return hn_error(HN_ERR_ARG, "hn_joint_bounds_of: a run without rows or joints");
    for (int j = 0; j < n; j++) {
        char name[96];
        hn_channel_name_of(HN_CH_JOINT_ANGLE, hn_model_joint_name(m, j), name, sizeof name);
        if (!(ang[j] = hn_sim_channel(sim, name)))
            return hn_error(HN_ERR_ARG, "hn_joint_bounds_of: the run has no channel %s", name);
    }
    size_t at = head_peak(ang, n, rows, &b->head_peak_deg);
    b->head_peak_ms = t[at];
    b->head_peak_at_end = hn_peak_at_end(t[at], t[rows - 1]);
    b->window_ms = window_ms;
    b->run_ms = t[rows - 1];
    b->n = n;
    b->share_ok = 1;
    for (int j = 0; j < n; j++) {
        hn_joint_bound *r = &b->j[j];
        snprintf(r->joint, sizeof r->joint, "%s", hn_model_joint_name(m, j));
        double flex, ext;
        HN_TRY(hn_model_joint_range_of_motion(m, j, &flex, &ext));
        r->rom_flexion_deg = flex / HN_DEG;
        r->rom_extension_deg = -ext / HN_DEG;
        b->extension_sum_deg += r->rom_extension_deg;
        segment_peaks(r, ang[j], t, rows, window_ms);
        r->angle_deg = ang[j][at];
        double curve, stop; /* flexion +: the joint's extension is -θ */
        HN_TRY(hn_force_joint_spring_parts(m, j, scale, -r->angle_deg * HN_DEG, &curve, &stop));
        r->curve_Nm = -curve;
        r->stop_Nm = -stop;
        double total = fabs(curve) + fabs(stop);
        r->stop_share = total > 0 ? fabs(stop) / total : 0.0;
        b->max_share = fmax(b->max_share, r->stop_share);
        b->share_ok &= r->stop_share <= HN_STOP_SHARE_MAX;
    }
    b->bound_deg = b->extension_sum_deg + HN_EXTENSION_MARGIN_DEG_PER_JOINT * n;
    b->extension_ok = b->head_peak_deg <= b->bound_deg;
    return HN_OK;
}

hn_status hn_joint_bounds_print(FILE *fp, const hn_joint_bounds *b, const char *title)
{
    fprintf(fp, "%s\n", title);
    fprintf(fp,
            "joint angles extension positive from the neutral posture (deg); torques the moment "
            "holding the joint, extension positive (N m; minus the CSV's <joint>_spring_Nm, the "
            "spring's moment on the joint)\n");
    if (b->head_peak_at_end) /* no peak: within 2 ms of where the run stopped */
        fprintf(fp,
                "the head's largest extension rel. T1 from neutral: %.2f deg at %.1f ms, within "
                "%.0f ms of the run's end at %.1f ms: a largest value, not a peak (a longer "
                "--duration-ms shows more)\n",
                b->head_peak_deg, b->head_peak_ms, HN_PEAK_AT_END_MS, b->run_ms);
    else
        fprintf(fp, "the head's peak extension rel. T1 from neutral: %.2f deg at %.1f ms\n",
                b->head_peak_deg, b->head_peak_ms);
    fprintf(fp, "%-6s %9s %9s %13s %13s | at the head's peak: %8s %9s %8s %7s\n", "joint",
            "rom flex", "rom ext", "peak ext", "run peak ext", "angle", "curve", "stop", "share");
    int marked = 0;
    for (int j = b->n - 1; j >= 0; j--) { /* the top joint first, as the CSV */
        const hn_joint_bound *r = &b->j[j];
        fprintf(fp, "%-6s %9.2f %9.2f", r->joint, r->rom_flexion_deg, r->rom_extension_deg);
        print_cell(fp, r->peak_ext_deg, r->peak_ext_ms, r->peak_ext_at_end);
        print_cell(fp, r->run_peak_ext_deg, r->run_peak_ms, r->run_peak_at_end);
        fprintf(fp, " | %27.2f %9.3f %8.3f %6.1f%%\n", r->angle_deg + 0.0, r->curve_Nm + 0.0,
                r->stop_Nm + 0.0, 100.0 * r->stop_share);
        marked |= r->peak_ext_at_end || r->run_peak_at_end;
    }
    char window[96];
    if (b->window_ms > 0 && b->window_ms < b->run_ms + 1e-9)
        snprintf(window, sizeof window, "0-%g ms (the corridors' window)", b->window_ms);
    else /* the run ends first: the window is cut to it */
        snprintf(window, sizeof window, "0-%g ms (the run, shorter than the %g ms window)",
                 b->run_ms, b->window_ms);
    fprintf(fp,
            "peak ext: the largest extension (value@ms) over %s; run peak ext: over the run "
            "(@0.0: the joint only flexed from its angle at t = 0)\n",
            window);
    if (marked)
        fprintf(fp,
                "*: within %.0f ms of the end of its window (run peak ext: of the run): the "
                "joint was still extending there, so this is its largest value, not a peak\n",
                HN_PEAK_AT_END_MS);
    fprintf(fp, "stop share: largest %.1f %% (bound %.0f %%): %s\n", 100.0 * b->max_share,
            100.0 * HN_STOP_SHARE_MAX, b->share_ok ? "within" : "EXCEEDED");
    fprintf(fp,
            "head extension: %.2f deg against the joints' extension limits %.2f + %.0f x %d = "
            "%.2f deg: %s\n",
            b->head_peak_deg, b->extension_sum_deg, HN_EXTENSION_MARGIN_DEG_PER_JOINT, b->n,
            b->bound_deg, b->extension_ok ? "within" : "EXCEEDED");
    return ferror(fp) ? hn_error(HN_ERR_IO, "writing the joint bounds failed") : HN_OK;
}
