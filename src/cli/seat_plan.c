/*
 * seat_plan.c - the seat-test commands' shared plan (seat_plan.h): load the
 * seat and the pulse, find each model's seated body, call the seat-test
 * library once per model, and write the files as one output set.
 */
#include "seat_plan.h"

#include "args.h"
#include "base/base.h"
#include "headneck.h"
#include "io/json.h"
#include "model/pulse.h"
#include "model/seat.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reports/seat_report.h"
#ifdef HN_HAVE_SEAT_TEST
#include "plugin/hosts/mujoco/seat_run.h"
#include "reports/document.h"
#include "seat_test_check.h"
#endif

void hn_seat_plan_defaults(hn_seat_plan *p)
{
    memset(p, 0, sizeof *p);
    p->backset_mm = p->hr_height_mm = NAN;
    p->settle_ms = 3000;
    p->duration_ms = 300;
    p->dt_ms = 0.1;
    p->settle_dt_ms = HN_SEATRUN_SETTLE_DT_MS;
    p->case_number = 3;
}

int hn_seat_plan_parse_control(const char *value, void *dst, char *why, size_t len)
{
    (void)why, (void)len;
    hn_control_mode mode; /* the library's words, kept as its own name of the mode */
    if (hn_control_mode_parse(value, &mode) != HN_OK)
        return 0;
    *(const char **)dst = hn_control_mode_name(mode);
    return 1;
}

#ifndef HN_HAVE_SEAT_TEST
int hn_seat_plan_run_test(const char *cmd, const hn_seat_plan *p, int argc, char **argv)
{
    (void)p, (void)argc, (void)argv;
    fprintf(stderr,
            "headneck %s: not built: MuJoCo was not found when headneck was built (Debian: "
            "apt-get install libmujoco-dev, then build again)\n",
            cmd);
    return 1;
}

int hn_seat_plan_run_study(const char *cmd, const hn_seat_plan *p, const hn_seat_study *s, int argc,
                           char **argv)
{
    (void)s;
    return hn_seat_plan_run_test(cmd, p, argc, argv);
}
#else

typedef struct progress_line {
    char what[2 * HN_NAME_LEN + PATH_MAX + 64];
    int quarter; /* the last quarter said */
} progress_line;

/* A line at every quarter of the run (settling included). */
static void progress(double f, void *user)
{
    progress_line *p = user;
    int q = (int)(4.0 * f);
    if (q > p->quarter) {
        p->quarter = q;
        fprintf(stderr, "%s %d %%\n", p->what, 25 * q);
    }
}

/* Run model k into its staged CSV (t->csv). */
static int run_one(const char *cmd, const hn_seat_plan *p, const hn_seat *seat,
                   const hn_pulse *pulse, test_run *t, int k)
{
    char err[1600];
    progress_line pl = {.quarter = -1};
    hn_seatrun_opts o;
    hn_seat_plan_run_opts(p, k, t->body, seat, pulse, &o);
    o.csv_path = t->csv;
    o.csv_title = "headneck seat-test";
    snprintf(pl.what, sizeof pl.what, "headneck %s: [%d/%d] %s on %s:", cmd, k + 1, p->nmodel,
             t->name, t->body);
    o.progress = p->quiet ? NULL : progress;
    o.progress_user = &pl;
    int rc = hn_seat_test_run(&o, p->no_step_check, t, err, sizeof err);
    if (rc)
        fprintf(stderr, "headneck %s: %s: %s\n", cmd, p->models[k], err);
    return rc;
}

/* Every model's body and a file name of its own. */
static int plan_models(const char *cmd, const hn_seat_plan *p, test_run *t)
{
    int controlled = 0, rc;
    for (int k = 0; k < p->nmodel; k++) {
        if ((rc = hn_seat_plan_model_body(cmd, p, k, t[k].body, sizeof t[k].body, t[k].name,
                                          sizeof t[k].name, &controlled)) != 0)
            return rc;
        hn_seat_plan_unique_name(t[k].name, sizeof t[k].name, t[0].name, sizeof *t, k);
    }
    return hn_seat_plan_check_control(cmd, p, controlled);
}

typedef struct all_runs {
    const char *cmd;
    const hn_seat_plan *p;
    const hn_seat *seat;
    const hn_pulse *pulse;
    test_run *t;
    int failed[HN_SEAT_PLAN_MAX_MODELS];
} all_runs;

static void run_job(int k, void *user)
{
    all_runs *a = user;
    a->failed[k] = run_one(a->cmd, a->p, a->seat, a->pulse, &a->t[k], k);
}

static int run_all(const char *cmd, const hn_seat_plan *p, const hn_seat *seat,
                   const hn_pulse *pulse, hn_outset *set, test_run *t)
{
    const hn_seatrun_result *r[HN_SEAT_PLAN_MAX_MODELS];
    const char *names[HN_SEAT_PLAN_MAX_MODELS];
    char rt[400];
    all_runs a = {cmd, p, seat, pulse, t, {0}};
    for (int k = 0; k < p->nmodel; k++) { /* the set's members before the threads */
        char file[HN_NAME_LEN + 16];
        snprintf(file, sizeof file, "%s.csv", t[k].name);
        if (hn_outset_file(set, file, t[k].csv, sizeof t[k].csv) != HN_OK) {
            fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
            return 1;
        }
    }
    hn_parallel_for(p->nmodel, p->threads > 0 ? p->threads : 1, run_job, &a);
    for (int k = 0; k < p->nmodel; k++) {
        if (a.failed[k])
            return 1;
        r[k] = &t[k].r;
        names[k] = t[k].name;
    }
    hn_seatrun_opts o;
    hn_seatrun_defaults(&o);
    o.seat_path = p->seat;
    o.backset_mm = p->backset_mm;
    o.hr_height_mm = p->hr_height_mm;
    char does[96];
    printf("seat test: seat %s, pulse %s (%s); %s; case %d\n", p->seat, p->pulse,
           hn_pulse_summary(pulse, does, sizeof does),
           hn_seatrun_restraint_text(&o, t[0].r.restraint, rt, sizeof rt), p->case_number);
    if (pulse->delta_v_mps < 1.0 / 3.6) /* does: the line above's */
        printf("  note: the pulse's velocity change is below 1 km/h (%s): check its units "
               "(m/s², time in ms; an ISO-MME sampling interval in s)\n",
               does);
    for (int k = 0; k < p->nmodel; k++) {
        const hn_seatrun_result *q = &t[k].r;
        printf("  %s: control %s; settling with the neck ", t[k].name, q->control);
        if (q->neck_live_settle)
            printf("live (control posture), before the pulse: head rel. T1 within %.2g deg over "
                   "the last %.0f ms, joint rate %.2g rad/s at t = 0\n",
                   q->neck_rest_drift_deg, q->neck_rest_window_ms, q->neck_rest_rate_radps);
        else
            printf("held rigid\n");
        const hn_seat_value *hrc = &q->criteria.thrc_start;
        if (hrc->available && hrc->value == 0.0) /* a negative backset, or a restraint too close */
            printf("  note: %s's head is on the restraint at t = 0 (T-HRC(start) 0 ms): the "
                   "values at t = 0 are the placement's preload, not the pulse's\n",
                   t[k].name);
        if (q->peaks.hr_deflection_m > q->hr_contour_radius_m)
            printf("  note: %s's head-restraint foam deflected %.0f mm, more than the head "
                   "contour's %.0f mm radius: the pad has no bottoming (docs/model.md §18.3), so "
                   "the contact past that depth means nothing\n",
                   t[k].name, q->peaks.hr_deflection_m * 1e3, q->hr_contour_radius_m * 1e3);
        if (q->model_load_cell)
            hn_seat_plan_notes(stdout, "  note: ", t[k].name, HN_SEAT_NOTE_LOAD_CELL);
        if (q->neck_live_settle && !strncmp(q->control, "none", 4))
            hn_seat_plan_note_passive(stdout, "  note: ", t[k].name);
        if (isfinite(q->peaks.fold_t)) /* a body turning over: no seat test's values */
            printf("  note: %s's T1 pitched %.0f° forward of its seated pitch at %.0f ms: the "
                   "torso folds over the lap belt (no shoulder belt), and values after it are "
                   "not a seat test's: its criteria are taken up to it, and a value there is "
                   "marked as at the record's end (a shorter " HN_OPT_NAME_DURATION_MS ")\n",
                   t[k].name, HN_SEATRUN_FOLD_DEG, q->peaks.fold_t * 1e3);
        char why[400];
        if (!hn_seatrun_at_rest(q, why, sizeof why)) /* it passed in silence */
            printf("  note: %s's body is not at rest at t = 0: %s; its criteria depend on when "
                   "the pulse met it: settle longer (--settle-ms, 3000 ms by default)\n",
                   t[k].name, why);
    }
    hn_seatrun_print_table(stdout, r, names, p->nmodel);
    hn_seat_test_step_print(stdout, t, p->nmodel, p->dt_ms);
    return hn_seat_test_write_criteria(cmd, p, set, t, p->nmodel);
}

/* The report's view of the runs. */
static void report_of(const hn_seat_plan *p, const hn_seat *seat, const test_run *t,
                      hn_seat_report *rep, hn_seat_report_snap (*snaps)[HN_SEAT_REPORT_MAX_SNAPS])
{
    rep->seat = (hn_seat_report_seat){
        seat->name,        seat->bight_height_m, seat->cushion_angle_rad, seat->cushion.length_m,
        seat->recline_rad, seat->back.length_m,  seat->recliner_x_m,      seat->recliner_z_m,
        t[0].r.restraint};
    rep->pulse_name = t[0].r.pulse_name;
    rep->half_dt_ms = p->dt_ms / 2.0;
    rep->synthetic = t[0].r.pulse_synthetic;
    rep->nmodel = p->nmodel < HN_SEAT_REPORT_MAX_MODELS ? p->nmodel : HN_SEAT_REPORT_MAX_MODELS;
    for (int k = 0; k < rep->nmodel; k++) {
        const hn_seatrun_result *r = &t[k].r;
        for (int s = 0; s < r->nsnap && s < HN_SEAT_REPORT_MAX_SNAPS; s++) {
            const hn_seatrun_snap *a = &r->snap[s];
            hn_seat_report_snap *b = &snaps[k][s];
            b->t_ms = a->t_ms;
            memcpy(b->hpoint, a->hpoint, sizeof b->hpoint);
            memcpy(b->t1, a->t1, sizeof b->t1);
            memcpy(b->head, a->head, sizeof b->head);
            memcpy(b->seatback, a->seatback, sizeof b->seatback);
            b->in_contact = a->in_contact;
        }
        rep->model[k] = (hn_seat_report_model){
            .name = t[k].name,
            .body = t[k].body,
            .n = r->n,
            .dt_s = r->dt_s,
            .ext_deg = r->x[HN_SR_EXT],
            .t1_ax = r->x[HN_SR_T1AX],
            .head_ax = r->x[HN_SR_HEADAX],
            .fx = r->x[HN_SR_FX],
            .fz = r->x[HN_SR_FZ],
            .hr_N = r->restraint ? r->x[HN_SR_HR] : NULL,
            .criteria = &r->criteria,
            .unconverged = t[k].checked ? t[k].unconverged : NULL,
            .snap = snaps[k],
            .nsnap = r->nsnap < HN_SEAT_REPORT_MAX_SNAPS ? r->nsnap : HN_SEAT_REPORT_MAX_SNAPS};
    }
}

/* The at-rest check of every run's settling as a table (docs/model.md §19.6). */
typedef struct settled_table {
    char cells[(HN_SEATRUN_SETTLED_ROWS + 1) * (HN_SEAT_PLAN_MAX_MODELS + 1)][128];
    const char *cell[(HN_SEATRUN_SETTLED_ROWS + 1) * (HN_SEAT_PLAN_MAX_MODELS + 1)];
} settled_table;

static hn_seat_report_table settled_page(const test_run *t, int n, settled_table *s)
{
    const int ncol = n + 1, nrow = HN_SEATRUN_SETTLED_ROWS + 1;
    snprintf(s->cells[0], sizeof s->cells[0], "<b>at rest before the pulse (world axes, N)</b>");
    for (int k = 0; k < n; k++)
        snprintf(s->cells[1 + k], sizeof s->cells[0], "<b>%s</b>", t[k].name);
    for (int row = 0; row < HN_SEATRUN_SETTLED_ROWS; row++) {
        char *c = s->cells[(row + 1) * ncol];
        snprintf(c, sizeof s->cells[0], "%s", hn_seatrun_settled_label(row));
        for (int k = 0; k < n; k++)
            hn_seatrun_settled_cell(&t[k].r, row, s->cells[(row + 1) * ncol + 1 + k],
                                    sizeof s->cells[0]);
    }
    int rest = 1;
    for (int i = 0; i < nrow * ncol; i++)
        s->cell[i] = s->cells[i];
    for (int k = 0; k < n; k++) {
        char why[400];
        rest &= hn_seatrun_at_rest(&t[k].r, why, sizeof why);
    }
    static const char NOTE_SETTLED[] =
        "The loads on the body at the last exchange before t = 0 (world axes: x forward, z up; "
        "gravity along -z) and their sum plus the body's weight, zero at rest; the fastest "
        "contact sphere and joint; the neck's head angle relative to T1 over the last 500 ms "
        "of settling (or the time it was live, if shorter), when it settled live with postural "
        "control (criteria.json's settled).";
    return (hn_seat_report_table){.title = rest ? "Settled: the body and the neck at rest "
                                                  "before the pulse"
                                                : "Settled: NOT AT REST before the pulse (the "
                                                  "last row: settle longer)",
                                  .note = NOTE_SETTLED,
                                  .cell = s->cell,
                                  .nrow = nrow,
                                  .ncol = ncol,
                                  .page = "settled"};
}

/* DIR/report.pdf and its PNGs in DIR, committed with the set. */
static int write_report(const char *cmd, const hn_seat_plan *p, const hn_seat *seat,
                        const test_run *t, hn_outset *set)
{
    static hn_seat_report_snap snaps[HN_SEAT_REPORT_MAX_MODELS][HN_SEAT_REPORT_MAX_SNAPS];
    hn_seat_report rep = {0};
    char title[400], run[900], pdf[PATH_MAX + 16], rt[300];
    report_of(p, seat, t, &rep, snaps);
    snprintf(title, sizeof title, "Seat test: %s seat, %s pulse", seat->name, p->pulse);
    hn_seatrun_opts o;
    hn_seatrun_defaults(&o);
    o.seat_path = p->seat;
    o.backset_mm = p->backset_mm;
    o.hr_height_mm = p->hr_height_mm;
    char steps[96];
    hn_seatrun_steps_text(p->dt_ms, p->settle_dt_ms, steps, sizeof steps);
    char ctl[400] = "";
    for (int k = 0; k < p->nmodel && !p->control; k++) /* each model's own: say which */
        snprintf(ctl + strlen(ctl), sizeof ctl - strlen(ctl), "%s%s: %s",
                 k ? "; " : "per model: ", t[k].name, t[k].r.control);
    snprintf(run, sizeof run, "%s; case %d, control %s%s; %s",
             hn_seatrun_restraint_text(&o, t[0].r.restraint, rt, sizeof rt), p->case_number,
             p->control ? p->control : ctl,
             p->control ? " (none for a model without a control block)" : "", steps);
    rep.title = title;
    rep.run_text = run;
    static hn_seat_published pub;
    static settled_table settled;
    hn_seat_report_table extra[2];
    extra[0] = settled_page(t, p->nmodel, &settled);
    rep.extra = extra;
    rep.nextra = 1;
    if (p->published) {
        const hn_seatrun_result *r[HN_SEAT_PLAN_MAX_MODELS];
        const char *names[HN_SEAT_PLAN_MAX_MODELS];
        for (int k = 0; k < p->nmodel; k++)
            r[k] = &t[k].r, names[k] = t[k].name;
        if (hn_seat_published_read(cmd, p->published, r, names, p->nmodel, &pub)) {
            hn_outset_abort(set);
            return 1;
        }
        extra[rep.nextra++] = (hn_seat_report_table){.title = "Published values beside the model's",
                                                     .note = pub.note,
                                                     .cell = pub.cell,
                                                     .nrow = pub.nrow,
                                                     .ncol = pub.ncol,
                                                     .page = "published_1"};
    }
    snprintf(pdf, sizeof pdf, "%s/report.pdf", p->out);
    hn_doc_options d = {.pdf_path = pdf,
                        .png_dir = p->out,
                        .what = "seat report",
                        .progress = cmd,
                        .quiet = p->quiet,
                        .npages = hn_seat_report_npages(&rep),
                        .set = set};
    hn_document *doc = NULL;
    hn_status st = hn_doc_begin(&d, &doc);
    if (st == HN_OK)
        st = hn_seat_report_pages(doc, &rep);
    st = hn_doc_finish(doc, st);
    if (st != HN_OK)
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
    return st != HN_OK;
}

int hn_seat_plan_run_test(const char *cmd, const hn_seat_plan *p, int argc, char **argv)
{
    hn_seat seat;
    hn_pulse pulse;
    char dir[PATH_MAX];
    hn_seat_plan_pulses_dir(p, dir, sizeof dir);
    if (hn_seat_plan_open(cmd, p, dir, &seat, &pulse))
        return 1;
    if (p->published && hn_seat_published_check(cmd, p->published)) { /* before the runs */
        hn_pulse_free(&pulse);
        return 1;
    }
    test_run *t = calloc((size_t)p->nmodel, sizeof *t);
    char *line = hn_arg_command_line(argc, argv);
    hn_outset *set = NULL;
    int rc = 1;
    if (!t || !line)
        fprintf(stderr, "headneck %s: out of memory\n", cmd);
    else if ((rc = plan_models(cmd, p, t)) == 0) {
        /* against every file it reads (the command line's, the bodies, a
         * named pulse's): none was checked, and a pulse CSV in DIR named as a
         * model was replaced by its time histories */
        hn_arg_file out = {"--out", p->out, HN_ARG_FOLDER}, extra[HN_SEAT_PLAN_MAX_MODELS + 1];
        int nx = 0;
        extra[nx++] = (hn_arg_file){"the pulse", pulse.path[0] ? pulse.path : NULL, 0};
        for (int k = 0; k < p->nmodel; k++)
            extra[nx++] = (hn_arg_file){"the seated body", t[k].body, 0};
        if ((rc = hn_arg_check_with_argv(cmd, argc, argv, &out, 1, extra, nx)) == 0 &&
            (rc = hn_outset_begin(p->out, line, &set) != HN_OK) != 0)
            fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        if (rc == 0 && (rc = run_all(cmd, p, &seat, &pulse, set, t)) != 0)
            hn_outset_abort(set);
        else if (rc == 0 && !p->no_report)
            rc = write_report(cmd, p, &seat, t, set); /* commits or aborts the set */
        else if (rc == 0 && (rc = hn_outset_commit(set) != HN_OK) != 0)
            fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
    }
    for (int k = 0; t && k < p->nmodel; k++) {
        hn_seatrun_free(&t[k].r);
        hn_seatrun_free(&t[k].half);
    }
    free(t);
    free(line);
    hn_pulse_free(&pulse);
    return rc;
}
#endif
