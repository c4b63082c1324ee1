/*
 * seat_plan.h - what `headneck seat-test` and `headneck seat-study` share:
 * their options (the seat, the pulse, the head restraint's placement, the
 * neck's case and control, the run's times) and the calls into the
 * seat-test library (plugin/hosts/mujoco/seat_run.h), built where MuJoCo is
 * found (HN_HAVE_SEAT_TEST).
 */
#ifndef HN_CLI_SEAT_PLAN_H
#define HN_CLI_SEAT_PLAN_H

#include "common_options.h"
#include "options.h"
#include "model/restraint.h"

#include <math.h>

#define HN_SEAT_PLAN_MAX_MODELS 8

typedef struct hn_seat_plan {
    const char *models[HN_SEAT_PLAN_MAX_MODELS];
    int nmodel;
    const char *body; /* the first model's body; NULL: its seated_body */
    const char *seat, *pulse, *pulses_dir, *control, *out;
    double backset_mm, hr_height_mm, settle_ms, duration_ms, dt_ms, settle_dt_ms;
    int case_number, no_restraint, no_report;
    int no_step_check;     /* seat-test --no-step-check: no second run at half the step */
    int quiet;             /* --quiet: no progress or summary lines on stderr */
    int threads;           /* seat-test: the models' runs on this many threads at most */
    const char *published; /* seat-test --published FILE.csv, or NULL */
} hn_seat_plan;

/* The cells of a page of published values beside the models' (seat_published.c). */
#define HN_SEAT_PUBLISHED_MAX_CELLS 256
typedef struct hn_seat_published {
    char cells[HN_SEAT_PUBLISHED_MAX_CELLS][256];
    const char *cell[HN_SEAT_PUBLISHED_MAX_CELLS];
    int ncell, nrow, ncol;
    char note[2048];
} hn_seat_published;

void hn_seat_plan_defaults(hn_seat_plan *p);

/* The options both commands take (the seat, the pulse, the restraint's
 * placement, the case, the control, the times). */
#define HN_SEAT_PLAN_OPTIONS(p)                                                                    \
    HN_OPT_STRING("--seat", &(p)->seat, "SEAT.yaml", "the seat file (models/seats/)",              \
                  .flags = HN_OPT_REQUIRED),                                                       \
        HN_OPT_STRING("--pulse", &(p)->pulse, "NAME|FILE|DIR",                                     \
                      "low, medium, high, volunteer2021 (models/pulses/), a pulse file (.yaml, "   \
                      "as models/pulses/ holds), a sled acceleration CSV or an ISO-MME test "      \
                      "(its folder or .mme file: the channel ??SLED??????ACX?)",                   \
                      .flags = HN_OPT_REQUIRED),                                                   \
        HN_OPT_STRING("--pulses", &(p)->pulses_dir, "DIR",                                         \
                      "the folder whose pulses/ holds the named pulses",                           \
                      .default_text = "the first model file's folder"),                            \
        HN_OPT_BACKSET_MM_SAYING(&(p)->backset_mm, ""), HN_OPT_HR_HEIGHT_MM(&(p)->hr_height_mm),   \
        HN_OPT_FLAG("--no-restraint", &(p)->no_restraint, "no head restraint"),                    \
        HN_OPT_CASE(&(p)->case_number),                                                            \
        HN_OPT_CALLBACK("--control", &(p)->control, hn_seat_plan_parse_control, "MODE",            \
                        "none, posture or posture+reflex",                                         \
                        "the neck's control: none, posture, posture+reflex (docs/model.md §17)",   \
                        .default_text = "each model file's own"),                                  \
        HN_OPT_DOUBLE_IN("--settle-ms", &(p)->settle_ms, "MS", 200, 1e5,                           \
                         "settling before the pulse (the neck rigid, then live with control "      \
                         "posture for the last third if it has control: docs/model.md §19.4)"),    \
        HN_OPT_DOUBLE_IN(HN_OPT_NAME_DURATION_MS, &(p)->duration_ms, "MS", 25, 1e4,                \
                         "time after the pulse's onset (25 ms or more: NIC's CFC 60 filter pads "  \
                         "its record's ends by 24.1 ms)"),                                         \
        HN_OPT_DOUBLE_IN(HN_OPT_NAME_DT_MS, &(p)->dt_ms, "MS", 0.01, 1,                            \
                         "MuJoCo's timestep and the coupling step of the pulse"),                  \
        HN_OPT_DOUBLE_IN("--settle-dt-ms", &(p)->settle_dt_ms, "MS", 0.01, 1,                      \
                         "the settling's timestep and coupling step, whatever --dt-ms: runs at "   \
                         "different steps then start from one seated body (docs/model.md §19.4)"), \
        HN_OPT_QUIET(&(p)->quiet)

/* After parsing, before anything is loaded: options that contradict each
 * other (--no-restraint with --backset-mm or --hr-height-mm), and more
 * models than a report draws when one is drawn (draws: seat-test's report,
 * seat-study's --plot). 0, or 2 with a message. */
int hn_seat_plan_check(const char *cmd, const hn_seat_plan *p, int draws);
/* --control's reader: none, posture or posture+reflex (the word kept). */
int hn_seat_plan_parse_control(const char *value, void *dst, char *why, size_t len);

/* Run the seat test of plan p for command cmd (argv for the manifest):
 * every model, its files as one output set in p->out. The exit status. */
int hn_seat_plan_run_test(const char *cmd, const hn_seat_plan *p, int argc, char **argv);

/* The study (seat-study): the grids' runs (backset_mm, hr_height_mm,
 * seatback_stiffness_scale) for every model, on threads threads, the shard
 * shard/nshard (0/0: all), one CSV row per run into p->out. */
/* "head restraint placed at backset the grid's, height 30 mm (the seat
 * file's)": where the study's runs put the restraint (each number the
 * grid's, the option's, the seat file's or the block's default; hr NULL:
 * "no head restraint"); out. */
const char *hn_seat_study_placement(const hn_head_restraint *hr, int backset_swept,
                                    int height_swept, double backset_mm, double height_mm,
                                    char *out, size_t len);
typedef struct hn_seat_study {
    const char *grid[8];
    int ngrid, threads, shard, nshard;
    const char *plot, *png_dir; /* the criteria against backset: a PDF, its PNG; NULL: none */
} hn_seat_study;
int hn_seat_plan_run_study(const char *cmd, const hn_seat_plan *p, const hn_seat_study *s, int argc,
                           char **argv);

/* Model k's body (p->body for the first if given, else its seated_body) and
 * its name; 1 with a message if it has none. */
int hn_seat_plan_model_body(const char *cmd, const hn_seat_plan *p, int k, char *body, size_t blen,
                            char *name, size_t nlen, int *controlled);
/* --control other than none with no model of the run (*controlled of the
 * models' hn_seat_plan_model_body: how many have a control block) able to
 * run it: 2 (message printed), before any run; else 0. */
int hn_seat_plan_check_control(const char *cmd, const hn_seat_plan *p, int controlled);
/* Model k's name made one no earlier model has ("_2", "_3" added): the k
 * earlier names at names, stride bytes apart (seat-test's files and
 * seat-study's rows tell two models of one file name apart). */
void hn_seat_plan_unique_name(char *name, size_t len, const char *names, size_t stride, int k);
#ifdef HN_HAVE_SEAT_TEST
struct hn_seatrun_result;
struct hn_seatrun_opts;
struct hn_seat;
struct hn_pulse;
/* The seat file and the pulse (in pulses_dir if named), and the pulse
 * checked for the run (hn_pulse_check: a measured one covers
 * --duration-ms, its Δv and peak within its gates): 0, or 1 with a message
 * and nothing held. */
int hn_seat_plan_open(const char *cmd, const hn_seat_plan *p, const char *pulses_dir,
                      struct hn_seat *seat, struct hn_pulse *pulse);
/* The seat-test library's options of model k's run of plan p on body in
 * seat with pulse (seat-test's run and each seat-study sample; the study
 * sets its grid's values after). */
void hn_seat_plan_run_opts(const hn_seat_plan *p, int k, const char *body,
                           const struct hn_seat *seat, const struct hn_pulse *pulse,
                           struct hn_seatrun_opts *o);
/* Model k's control and settling as its runs under p have them, into text
 * ("control posture+reflex (the model file's); settling with the neck live
 * (control posture)"); flags: HN_SEAT_NOTE_PASSIVE if it settles under
 * postural control but runs the pulse passive (control none),
 * HN_SEAT_NOTE_LOAD_CELL if its file names a load cell, which the seat
 * test does not use; hn_seat_plan_notes says each on fp after lead. */
enum { HN_SEAT_NOTE_PASSIVE = 1, HN_SEAT_NOTE_LOAD_CELL = 2 };
int hn_seat_plan_model_control(const hn_seat_plan *p, int k, const char *body,
                               const struct hn_seat *seat, const struct hn_pulse *pulse, char *text,
                               size_t len);
void hn_seat_plan_note_passive(FILE *fp, const char *lead, const char *name);
void hn_seat_plan_notes(FILE *fp, const char *lead, const char *name, int flags);
/* Read --published FILE.csv into t, the runs' values beside (names: the
 * models'); 1 with a message naming file:line and what was expected. */
int hn_seat_published_read(const char *cmd, const char *path,
                           const struct hn_seatrun_result *const *r, const char *const *names,
                           int n, hn_seat_published *t);
/* The same before any run: the file reads and names known criteria (1
 * with the message, else 0), so that a bad file is refused at once. */
int hn_seat_published_check(const char *cmd, const char *path);
#endif
/* The folder whose pulses/ holds the named pulses. */
void hn_seat_plan_pulses_dir(const hn_seat_plan *p, char *dir, size_t len);

#endif
