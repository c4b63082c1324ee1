/*
 * seat_test_check.c - a seat test's runs with their step check, and its
 * criteria.json (seat_test_check.h).
 *
 * The step check runs each model's pulse again at half the coupling step
 * from the same settled body (the settling has its own step, so both start
 * from one seated body, docs/model.md §19.4) and names every criterion
 * that the halving moves by more than HN_SEAT_STEP_CHANGE or across a
 * Euro NCAP band (hn_seat_step_sensitive): at the default 0.1 ms the high
 * pulse's NIC_max of male50 read 14.5 m²/s², above the higher performance
 * limit, where 0.025 ms gives 10.5.
 */
#ifdef HN_HAVE_SEAT_TEST
#include "seat_test_check.h"

#include "base/base.h"
#include "io/json.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int hn_seat_test_run(const hn_seatrun_opts *o, int no_step_check, test_run *t, char *err,
                     size_t len)
{
    hn_seatrun_settled *st = NULL;
    t->checked = 0;
    snprintf(t->unchecked, sizeof t->unchecked, "--no-step-check");
    if (hn_seatrun_settle(o, &st, err, len) != 0)
        return 1;
    int rc = hn_seatrun_from(o, st, &t->r, err, len);
    hn_seatrun_opts h = *o;
    h.dt_ms = o->dt_ms / 2.0;
    h.csv_path = NULL;
    h.progress = NULL;
    if (rc == 0 && !no_step_check && h.dt_ms < HNP_MIN_STEP_S * 1e3 * (1.0 - 1e-9))
        snprintf(t->unchecked, sizeof t->unchecked,
                 "half of --dt-ms %g is below the neck's smallest step, %g ms: check it against "
                 "a run at twice the step",
                 o->dt_ms, HNP_MIN_STEP_S * 1e3);
    else if (rc == 0 && !no_step_check) {
        char why[1600];
        if (hn_seatrun_from(&h, st, &t->half, why, sizeof why) == 0) {
            t->checked = 1;
            t->unchecked[0] = '\0';
            for (int i = 0; i < HN_SEAT_NCRITERIA; i++)
                t->unconverged[i] =
                    hn_seat_step_sensitive(t->r.pulse_name, i, hn_seat_criterion(&t->r.criteria, i),
                                           hn_seat_criterion(&t->half.criteria, i), &t->change[i]);
        } else {
            snprintf(t->unchecked, sizeof t->unchecked, "its run at --dt-ms %g failed: %s", h.dt_ms,
                     why);
            hn_seatrun_free(&t->half);
        }
    }
    hn_seatrun_settled_free(st);
    return rc;
}

/* "NAME 14.46 -> 11.87 (-17.9 %)" of criterion i into buf. */
static void change_text(const test_run *t, int i, char *buf, size_t len)
{
    const hn_seat_value *a = hn_seat_criterion(&t->r.criteria, i),
                        *b = hn_seat_criterion(&t->half.criteria, i);
    char va[32] = "none", vb[32] = "none", pct[32] = "";
    if (a->available)
        snprintf(va, sizeof va, "%.4g", a->value);
    if (b->available)
        snprintf(vb, sizeof vb, "%.4g", b->value);
    if (isfinite(t->change[i]))
        snprintf(pct, sizeof pct, " (%+.1f %%)", 100.0 * t->change[i]);
    snprintf(buf, len, "%s %s -> %s%s", hn_seat_criterion_key(i), va, vb, pct);
}

void hn_seat_test_step_print(FILE *fp, const test_run *t, int n, double dt_ms)
{
    int any = 0;
    for (int k = 0; k < n; k++)
        any |= t[k].checked;
    if (!any) {
        fprintf(fp, "step check: none (%s)\n", n ? t[0].unchecked : "no runs");
        return;
    }
    fprintf(fp,
            "step check: the pulse again at --dt-ms %g from the same settled body; a "
            "criterion moving more than %.0f %% (and more than its floor), or whose value there "
            "or first-order estimate lies in another band, is not converged at --dt-ms %g (at "
            "first order its error there is about twice the move):\n",
            dt_ms / 2.0, 100.0 * HN_SEAT_STEP_CHANGE, dt_ms);
    for (int k = 0; k < n; k++) {
        if (!t[k].checked) {
            fprintf(fp,
                    "  %s: no step check: %s; its criteria are the --dt-ms %g run's, "
                    "unchecked\n",
                    t[k].name, t[k].unchecked, dt_ms);
            continue;
        }
        char list[HN_SEAT_NCRITERIA * 96] = "";
        size_t used = 0;
        for (int i = 0; i < HN_SEAT_NCRITERIA; i++) {
            if (!t[k].unconverged[i])
                continue;
            char text[160];
            change_text(&t[k], i, text, sizeof text);
            hn_appendf(list, sizeof list, &used, "%s%s", used ? ", " : "", text);
        }
        if (used)
            fprintf(fp, "  %s: NOT CONVERGED at --dt-ms %g: %s; read these at a smaller --dt-ms\n",
                    t[k].name, dt_ms, list);
        else
            fprintf(fp,
                    "  %s: every criterion within %.0f %% (or its floor) and in the same band "
                    "(up to about %.0f %% from converged)\n",
                    t[k].name, 100.0 * HN_SEAT_STEP_CHANGE, 200.0 * HN_SEAT_STEP_CHANGE);
    }
}

/* One model's "step_check" object. */
static void step_json(FILE *fp, const test_run *t, double dt_ms)
{
    if (!t->checked) {
        fputs("{\"done\": false, \"why_none\": ", fp);
        hn_json_str(fp, t->unchecked);
        fputs("}", fp);
        return;
    }
    fputs("{\"done\": true, \"dt_ms\": ", fp);
    hn_json_num(fp, dt_ms);
    fputs(", \"half_dt_ms\": ", fp);
    hn_json_num(fp, dt_ms / 2.0);
    fprintf(fp,
            ", \"rule\": \"not converged: the value at half the step differs by more than %.0f "
            "%% of the larger (and more than the criterion's floor), it or the first-order "
            "estimate of the converged value (2 half - value) lies in another Euro NCAP band, "
            "or only one has a value; at first order the error at dt_ms is about twice the "
            "change\", \"not_converged\": [",
            100.0 * HN_SEAT_STEP_CHANGE);
    int bad = 0;
    for (int i = 0; i < HN_SEAT_NCRITERIA; i++)
        if (t->unconverged[i])
            fprintf(fp, "%s\"%s\"", bad++ ? ", " : "", hn_seat_criterion_key(i));
    fputs("],\n  \"half_step\": {", fp);
    for (int i = 0; i < HN_SEAT_NCRITERIA; i++) {
        const hn_seat_value *b = hn_seat_criterion(&t->half.criteria, i);
        fprintf(fp, "%s\"%s\": {\"value\": ", i ? ", " : "", hn_seat_criterion_key(i));
        hn_json_num(fp, b->available ? b->value : NAN);
        fputs(", \"t_ms\": ", fp);
        hn_json_num(fp, b->available ? b->t_ms : NAN);
        fputs(", \"change\": ", fp);
        hn_json_num(fp, t->change[i]);
        fputs("}", fp);
    }
    fputs("}}", fp);
}

int hn_seat_test_write_criteria(const char *cmd, const hn_seat_plan *p, hn_outset *set,
                                const test_run *t, int n)
{
    char path[PATH_MAX + 64];
    hn_outfile f;
    if (hn_outset_file(set, "criteria.json", path, sizeof path) != HN_OK ||
        hn_out_open(&f, path) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 1;
    }
    fputs("{\n\"seat\": ", f.fp);
    hn_json_str(f.fp, p->seat);
    fputs(",\n\"pulse\": ", f.fp);
    hn_json_str(f.fp, p->pulse);
    fputs(",\n\"estimates\": \"The seat's, the pulses' and the seated bodies' numbers are "
          "estimates or reconstructions (E); the Euro NCAP limits were set for BioRID II, a "
          "male dummy.\",\n\"models\": [\n",
          f.fp);
    for (int k = 0; k < n; k++) {
        fputs("{\"name\": ", f.fp);
        hn_json_str(f.fp, t[k].name);
        fputs(", \"model\": ", f.fp);
        hn_json_str(f.fp, p->models[k]);
        fputs(", \"body\": ", f.fp);
        hn_json_str(f.fp, t[k].body);
        fputs(", \"control\": ", f.fp);
        hn_json_str(f.fp, t[k].r.control);
        fputs(",\n\"settled\": ", f.fp);
        hn_seatrun_settled_json(f.fp, &t[k].r);
        fputs(", \"t1_folded_forward_ms\": ", f.fp); /* HN_SEATRUN_FOLD_DEG, null: never */
        hn_json_num(f.fp, t[k].r.peaks.fold_t * 1e3);
        fputs(",\n\"step_check\": ", f.fp);
        step_json(f.fp, &t[k], p->dt_ms);
        fputs(", \"result\":\n", f.fp);
        hn_seatrun_criteria_json(f.fp, &t[k].r);
        fprintf(f.fp, "}%s\n", k + 1 < n ? "," : "");
    }
    fputs("]\n}\n", f.fp);
    if (hn_out_commit(&f) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 1;
    }
    return 0;
}
#endif
