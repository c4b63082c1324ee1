/*
 * isomme.h - reading and writing ISO-MME crash-test data (ISO/TS 13499,
 * "Road vehicles - Multimedia data exchange format for impact tests"),
 * internal.
 *
 * WHAT IS IMPLEMENTED
 * A test is a folder:
 *   TEST.mme               the test file: one "Name of the field   :value"
 *                          line per field ("Data format edition number",
 *                          "Laboratory name", "Customer test ref. number",
 *                          "Number of test objects", "Comments", ...)
 *   Channel/TEST.chn       the channel list: "Number of channels :N" and one
 *                          "Name of channel 001 :CODE / description" per channel
 *   Channel/TEST.001 ...   one file per channel: header fields ("Channel code",
 *                          "Name of the channel", "Unit", "Time of first
 *                          sample" (s, negative for a pre-trigger segment),
 *                          "Sampling interval" (s), "Number of samples",
 *                          "Channel frequency class", "Reference system", ...)
 *                          followed by one sample value per line.
 * Field names are matched case-insensitively with runs of blanks folded to
 * one, whatever the padding before the ':' (the standard pads names to 28
 * columns; tabs occur too). The value is everything after the FIRST ':'
 * ("Time of test :10:32:45"), trimmed. LF and CRLF line endings and a UTF-8
 * byte-order mark are accepted. Only the implicit time base (first sample +
 * interval) is read; "Reference channel :explicit" is refused.
 *
 * A test is refused with the file and line when: the channel list or a
 * channel file is missing, a channel code is not 16 letters/digits or is
 * listed twice, the channel list's code differs from the channel file's,
 * "Number of channels" disagrees with the list, a unit is unknown for a
 * physical dimension headneck converts (below) or belongs to another
 * quantity, "Number of samples" disagrees with the data lines, a sample is
 * not a finite number (NOVALUE included), or a channel is empty.
 *
 * CHANNEL CODES (ISO/TS 13499 RED B, 16 characters; the tables as
 * transcribed from RED B 1.6.2 in pyisomme's channel_codes.xml):
 *   [0] test object: 0 undefined, 1..9 vehicle n ("also used to code several
 *       individual test objects in special setups"), B fixed barrier,
 *       C component, D dummy/dummy impactor, H linear impactor, M mobile
 *       barrier, P pendulum, S sled, T test rig
 *   [1] position: 0 undefined, 1 front left, 2 front middle, 3 front right,
 *       4..9 2nd and 3rd rows, A..Z seats A..Z
 *   [2..5] main location: HEAD, NECK, CESP cervical spine, THSP thoracic
 *       spine, SPIN spine, SLED ("transducers directly mounted on the
 *       sled"), NICR "NIC, rear impact", NKMC "Nkm criterion", ...; a code
 *       beginning with 1 is a customer ID code, with 2 a laboratory ID code
 *   [6..7] fine location 1: 00 not defined, CG, UP, LO, LE, RI, 01..99
 *       ("1.", "2.", ...: numbered parts, e.g. vertebrae); EA/EP/FA/FP the
 *       Nkm quadrants (with NKMC)
 *   [8..9] fine location 2: 00, ..., FI "fixed interval (0..150 ms), just
 *       used for BIORID and TRID neck", SI "selected interval"
 *   [10..11] fine location 3 (the dummy or human model): 00 not defined,
 *       BR BioRID, H3 Hybrid III 50th male, HF Hybrid III 5th female, ...;
 *       human models VF 5th-percentile female, VH 50th-, VM 95th-percentile
 *       male
 *   [12..13] physical dimension and its default unit: AC acceleration
 *       m/(s*s), AV angular velocity rad/s, AA angular acceleration
 *       rad/(s*s), AN angle rad, DS displacement m, FO force N, MO moment Nm,
 *       00 others 1, ...
 *   [14] direction: X longitudinal, Y lateral, Z vertical, R resultant,
 *       0 undefined; 1, 2, 3 the same axes "divergent to SAE J211 sign
 *       convention"
 *   [15] filter class: 0 unfiltered, A/B/C/D CFC 1000/600/180/60 (SAE J211
 *       MAR95), E..H the same after SAE J211 OCT88, L CFC 20, P prefiltered
 *       > CFC 1000, Q < CFC 60, S special, V film/video, X constant, 1 FIR
 *       100, 2, 3 combined classes
 * Directions follow SAE J211 (x forward, y right, z down; rotations
 * right-handed, so +Y is rearward rotation, extension) as the sled frame S.
 *
 * THE CODES headneck WRITES (model/mme_channels.c, the one table): test
 * object 1 (the test's one test object, named in the test file), position
 * 0 (a simulated sled seat is no vehicle seat), fine location 3 00 (RED B
 * has no code for a 35th-percentile female head-neck model: VF, VH, VM are
 * 5th/50th/95th-percentile whole-body models), filter class 0 (the model
 * does not filter) and D for NIC (from CFC 60 accelerations). T1 is THSP +
 * fine location 1 01: RED B numbers parts in fine location 1, and public
 * channel lists code T1 so (THOR: THSP0100T3ACXC "T1 X acceleration",
 * 11THSP0100THAVYA; Dynasaur numbers T8, T12 as THSP08, THSP12); THOR lists
 * also use SPIN01 for a T1 accelerometer, which import-mme accepts too. The
 * Euro NCAP data-format bulletin (TB 021) lists BioRID's codes; its tables
 * were not readable here, so whether it codes BioRID's T1 THSP01 is not
 * confirmed. Head relative to T1 has no RED B code: main location 2HRT,
 * laboratory-specific as RED B allows. NIC: 10NICR000000000D, Nkm:
 * 10NKMC0000000000 (the quadrant the load lies in; EA/EP/FA/FP would code
 * one quadrant each).
 *
 * WRITTEN FORM (hn_mme_write): CR LF line ends and plain ASCII (the
 * project's UTF-8 characters spelt in ASCII, N·m as N.m, § as Sec.; any
 * other character a '?'), as test archives are written for the readers
 * that read them (pyisomme's fixtures are CR LF; every reader met accepts
 * LF too); names padded with blanks to 28 columns then ':' (names of 28 or
 * more characters meet the ':' directly), as pyisomme's fixtures and
 * writers do; the channel file's header in the order of a real archive's
 * channel file (pyisomme data/tests/ascii/Channel/test.001, an NHTSA
 * channel: Channel code, Laboratory/Customer channel code, Reference
 * channel, ..., Sampling interval, Unit, Time of first sample, Number of
 * samples, extremes, Dimension, ..., Data status) with NOVALUE for what a
 * simulation has not, then further fields (Comments); "Reference channel:
 * implicit" (pyisomme's reader places samples at t0 + i dt only then; without
 * it, it spaces them over [t0, n dt]); numbers as the shortest decimal that
 * reads back as the same double (samples in E notation), so a reader gets
 * exactly the values written; "Data source: calculated" (as pyisomme's
 * fixture marks a computed channel; "transducer" for measured ones);
 * "Reference system: local" for the upper-neck loads (a load cell's own
 * frame, as in that NHTSA channel), NOVALUE for sled-frame kinematics.
 * Not settled against RED A itself (not available): the coded values of
 * Data source and Reference system, and whether RED A prescribes CR LF.
 *
 * SOURCES (read for the format only; no code was copied)
 *  - pyisomme (github.com/jonaskeller14/pyisomme): channel_codes.xml (RED B
 *    1.6.2 tables), parsing.py (split at the first ':', implicit and
 *    explicit time bases, NOVALUE), unit.py (Nm, g for AC), data/tests/
 *    (a real NHTSA channel file; generated fixtures with 28-column padding,
 *    tabs, CR LF, a BOM, "Name of channel 001 :CODE / text").
 *  - Public channel lists: THOR T1 (THSP0100T3ACXC, 11THSP0100THAVYA,
 *    11SPIN0100THACXC); Dynasaur's writer (THSP08, THSP12); a Euro NCAP
 *    test exporter's test file ("Data format edition number :1.6",
 *    "Laboratory test ref. number", "Customer test ref. number", "Number of
 *    test objects", "Name of test object 1").
 *  - Euro NCAP Technical Bulletin TB 021 "Data format and injury criteria
 *    calculation" (v3.1, 2020): its contents (ISO MME folder structure,
 *    BioRID UN and sled channel lists) were seen, its tables not.
 *  - SAE J211 / J1733 sign convention as summarised in NHTSA's Hybrid III
 *    polarity check (a sensor's output is positive when its axis points
 *    away from the earth, so an upright accelerometer at rest reads -1 g on
 *    z) and tnlab.org's J1733 overview.
 */
#ifndef HN_ISOMME_H
#define HN_ISOMME_H

#include "headneck.h"
#include "io/csv.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HN_MME_CODE_LEN 16
#define HN_MME_G 9.80665 /* standard gravity, m/s² (1 g) */

/* One "name :value" line of a test, channel list or channel file. */
typedef struct hn_mme_field {
    char *name;  /* as written, trimmed */
    char *value; /* trimmed; "" for an empty value */
    int line;    /* 1-based line in its file (0 for fields made in memory) */
} hn_mme_field;

typedef struct hn_mme_fields {
    int n, cap;
    hn_mme_field *f;
} hn_mme_fields;

/* Append a field (copies both strings). */
hn_status hn_mme_fields_add(hn_mme_fields *fs, const char *name, const char *value);
/* The first field whose name matches (case-insensitive, blanks folded), or NULL. */
const hn_mme_field *hn_mme_fields_find(const hn_mme_fields *fs, const char *name);
/* Its value, or NULL when absent. */
const char *hn_mme_fields_get(const hn_mme_fields *fs, const char *name);
void hn_mme_fields_free(hn_mme_fields *fs);

/* What a physical dimension measures (the code's characters 12..13). */
typedef enum hn_mme_quantity {
    HN_MME_OTHER = 0,        /* not converted (pressure, voltage, ...) */
    HN_MME_ACCELERATION,     /* AC: m/s² */
    HN_MME_ANGULAR_VELOCITY, /* AV: rad/s */
    HN_MME_ANGULAR_ACCEL,    /* AA: rad/s² */
    HN_MME_ANGLE,            /* AN: rad */
    HN_MME_LENGTH,           /* DS, DC, DV: m */
    HN_MME_FORCE,            /* FO: N */
    HN_MME_MOMENT,           /* MO: N·m */
    HN_MME_VELOCITY,         /* VE, VA, VD: m/s */
    HN_MME_TIME              /* TI: s */
} hn_mme_quantity;

/* The quantity of a two-letter physical dimension ("AC" ...), HN_MME_OTHER if
 * headneck does not convert it. */
hn_mme_quantity hn_mme_dimension_quantity(const char *dim2);

/* A unit as written in a channel file -> its quantity and the factor to SI
 * (value_SI = factor * value). Blanks and letter case are ignored, '°'
 * reads as deg. Returns 0 for a unit not in the table. */
int hn_mme_unit(const char *unit, hn_mme_quantity *q, double *factor_to_si);

/* One channel. Values are as written (in `unit`); si_factor converts them. */
typedef struct hn_mme_channel {
    int number; /* 1.. as in the channel list (file TEST.001 ...) */
    char code[HN_MME_CODE_LEN + 1];
    char *name;               /* "Name of the channel", else the list's text */
    char *unit;               /* as written */
    hn_mme_quantity quantity; /* from the code's dimension */
    double si_factor;         /* unit -> SI; NaN for HN_MME_OTHER */
    double t0_s;              /* time of first sample (< 0: pre-trigger) */
    double dt_s;              /* sampling interval (> 0) */
    size_t n;                 /* number of samples (>= 1) */
    double *v;                /* n samples, in `unit` */
    char path[4096];          /* its file (when read) */
    hn_mme_fields fields;     /* every header field */
} hn_mme_channel;

/* The line of c's file holding its sample k (0-based), read again from
 * the file (for a message); 0 if it cannot be found. */
int hn_mme_sample_line(const hn_mme_channel *c, size_t k);

/* A whole test. */
typedef struct hn_mme_test {
    char path[4096];          /* the .mme file (when read) */
    char chn_path[8600];      /* its channel list Channel/TEST.chn (when read) */
    char number[256];         /* test number: the .mme file's name without .mme */
    hn_mme_fields fields;     /* the test file's fields */
    hn_mme_fields chn_fields; /* the channel list's fields other than the names */
    int nchan;
    hn_mme_channel *chan;
} hn_mme_test;

/* 1 if dir (or sub: dir/Channel too) holds any file besides an output
 * set's own. */
int hn_mme_holds_files(const char *dir, int sub);
/* 1 if dir's test `number` is an earlier headneck write: export-mme's set
 * (dir/manifest.json lists NUMBER.mme) or a run's set that holds the folder
 * (its manifest lists FOLDER/NUMBER.mme). A measured test is neither, and
 * is never written over. */
int hn_mme_written_by_headneck(const char *dir, const char *number);

/* Read TEST.mme, Channel/TEST.chn and every channel file. */
hn_status hn_mme_read(const char *mme_path, hn_mme_test **out);
void hn_mme_free(hn_mme_test *t);

/* Building a test in memory: an empty test with that number, then channels
 * (values copied). */
hn_status hn_mme_new(const char *number, hn_mme_test **out);
hn_status hn_mme_add_channel(hn_mme_test *t, const char *code, const char *name, const char *unit,
                             double t0_s, double dt_s, size_t n, const double *v,
                             hn_mme_channel **added); /* *added: valid until the next add */

/* Write the test into folder dir (DIR/NUMBER.mme, DIR/Channel/NUMBER.chn,
 * DIR/Channel/NUMBER.001, ...) in the WRITTEN FORM above, as an output set
 * (base.h hn_outset_begin: staged, moved into place when all are complete,
 * DIR/manifest.json last, under the folder's lock; command: the manifest's
 * command line, NULL: a generic one). dir is new (its parent exists), empty,
 * or holds an earlier write of the same test (its channel files beyond this
 * test's count are removed after the new set is in); a folder holding other
 * files is refused, HN_ERR_IO. Each channel file carries the standard header
 * fields (code, name, time base, unit, count and extremes from the channel;
 * the rest from its own fields or NOVALUE), its other fields, then one
 * sample per line. A sample that is not finite refuses the test before
 * anything is made. */
hn_status hn_mme_write(const hn_mme_test *t, const char *dir);
hn_status hn_mme_write_cmd(const hn_mme_test *t, const char *dir, const char *command);
/* The same files as members of a caller's output set, their names starting
 * with prefix ("" or a member folder's "case3_mme/"). */
hn_status hn_mme_write_set(const hn_mme_test *t, hn_outset *set, const char *prefix);
/* 1 if folder dir (and dir/Channel) holds nothing but test NUMBER's files
 * (and an output set's manifest and lock). */
int hn_mme_folder_holds_test(const char *dir, const char *number);
/* The test file of a test folder: DIR/NAME.mme, the folder's one file
 * ending in .mme (any case) into out; an error if dir is not a folder
 * (HN_ERR_IO) or holds none or several (HN_ERR_INVALID). */
hn_status hn_mme_find_test_file(const char *dir, char *out, size_t len);

/* ---- a simulation CSV as a test (isomme_export.c) --------------------------- */

/* One column of a table as an ISO-MME channel. */
typedef struct hn_mme_export_channel {
    const char *column; /* the table's column (a simulation channel's name) */
    const char *code;   /* the channel code, 16 characters */
    const char *unit;   /* the column's unit as ISO-MME writes it */
    const char *name;   /* "Name of the channel" */
    const char *cfc;    /* "Channel frequency class" (NOVALUE: unfiltered) */
    const char *note;   /* "Comments": what the channel is */
} hn_mme_export_channel;

/* What an export wrote. */
typedef struct hn_mme_export_summary {
    int nchannel;   /* channels written */
    size_t nsample; /* samples per channel */
    double dt_ms;   /* their interval */
    int left_out;   /* the CSV's columns without a channel (not exported) */
} hn_mme_export_summary;

/* The test number of an export into out (len >= 256): number, or if NULL
 * the CSV's file name without its extension; HN_ERR_ARG if it holds other
 * characters than letters, digits, '_', '-', '.' or more than 200 (it names
 * the files). */
hn_status hn_mme_export_number(const char *csv, const char *number, char *out, size_t len);
/* Write the CSV file csv (a simulation's: time_ms uniformly spaced, its
 * provenance lines "# model: ...", "# case: ...", "# synthetic: ...") as the
 * ISO-MME test `number` into folder dir (hn_mme_write_cmd with made_by):
 * one channel per column of map[nmap] the CSV has (at
 * least one; nmap >= 3), the test file's fields naming the test as a
 * numerical simulation, made_by (the command line; NULL: "headneck
 * export-mme"), the simulation's provenance and the columns left out.
 * number: as hn_mme_export_number takes it. */
hn_status hn_mme_export_csv(const char *csv, const hn_mme_export_channel *map, int nmap,
                            const char *number, const char *made_by, const char *dir,
                            hn_mme_export_summary *sum);
/* The same into a caller's output set (hn_mme_write_set with prefix). */
hn_status hn_mme_export_csv_set(const char *csv, const hn_mme_export_channel *map, int nmap,
                                const char *number, const char *made_by, hn_outset *set,
                                const char *prefix, hn_mme_export_summary *sum);

/* The ISO-MME folder written beside a CSV: its path without ".csv" followed
 * by "_mme" (case3.csv -> case3_mme); HN_ERR_ARG naming the CSV and the
 * limit if it does not fit in len bytes (never a cut name). */
hn_status hn_mme_dir_beside(const char *csv, char *dir, size_t len);
/* That folder (into dir), checked for a new test: new, or holding a
 * previous ISO-MME test of the same number (NUMBER.mme, Channel/NUMBER.chn,
 * Channel/NUMBER.001 ... and an output set's manifest and lock), which the
 * new one replaces when it is written, as a rerun overwrites the CSV;
 * HN_ERR_IO if the folder holds other files. Nothing is removed here. */
hn_status hn_mme_replace_beside(const char *csv, char *dir, size_t len);

/* 1 if code matches pattern: both 16 characters, '?' in the pattern matches
 * any character, letters compare case-insensitively. */
int hn_mme_code_match(const char *pattern, const char *code);
/* 1 if code is 16 characters, each an ASCII letter or digit. */
int hn_mme_code_valid(const char *code);

/* ---- numerical helpers for turning channels into a headneck input ------- */

/* Linear interpolation of channel samples (t0 + i dt, v[i] * si_factor) at
 * n_out times t_out (s): SI values into out. A time outside the record
 * (beyond half a sample interval's rounding, 1e-9 s) is an error naming the
 * channel. */
hn_status hn_mme_resample(const hn_mme_channel *c, const double *t_out, size_t n_out, double *out);

/* Derivative of n uniformly spaced samples (spacing h): central differences
 * (y[i+1] - y[i-1]) / 2h inside, second-order one-sided differences
 * (∓3y0 ± 4y1 ∓ y2) / 2h at the two ends (first-order for n = 2). Error
 * h²/6 |y'''| inside, h²/3 |y'''| at the ends. n >= 2. */
void hn_mme_derivative(const double *y, size_t n, double h, double *dy);

/* Cumulative trapezoid integral of n uniformly spaced samples from y0 at
 * the first sample: out[0] = y0, out[i] = out[i-1] + h (y[i-1] + y[i]) / 2.
 * Error about t h²/12 max|y''|. */
void hn_mme_integrate(const double *y, size_t n, double h, double y0, double *out);

/* Body-fixed accelerometer readings (specific force f = a - g, gravity
 * included, in the sensor's J211 axes x' forward, z' down) of a body turned
 * by theta_rad about y (J211: positive = rearward rotation, extension)
 * relative to the level sled frame S (x forward, z down) -> the absolute
 * acceleration in S axes, gravity removed:
 *   a_x =  f_x' cos θ + f_z' sin θ
 *   a_z = -f_x' sin θ + f_z' cos θ + g
 * (derivation in isomme.c). */
void hn_mme_body_to_sled(double fx_body, double fz_body, double theta_rad, double g_mps2,
                         double *ax_sled, double *az_sled);

/* ---- a test's channels as a headneck input (isomme_import.c) ------------ */

/* The four channels an input is made of, in this order. */
enum { HN_MME_SLED, HN_MME_T1_AX, HN_MME_T1_AZ, HN_MME_T1_ANGULAR, HN_MME_NROLE };

typedef struct hn_mme_import {
    /* sled acceleration x, T1 accelerations x and z, T1's angular
     * acceleration (or, with angular_rate, velocity) about y: channels of
     * one test. NULL: the test has no such channel (absent), its column is
     * 0 at every time; T1's x acceleration may not be absent, nor its z
     * acceleration with body_fixed (a tilted sensor's z' reading carries
     * gravity). */
    const hn_mme_channel *chan[HN_MME_NROLE];
    /* for an absent channel, how it was declared so (e.g. "--t1-az none"),
     * for the provenance; NULL: "not in the test" */
    const char *absent_how[HN_MME_NROLE];
    int angular_rate;    /* chan[HN_MME_T1_ANGULAR] is an angular velocity: differentiated by
                         central differences on its own samples (hn_mme_derivative) */
    int body_fixed;      /* the T1 accelerations are a body-fixed sensor's readings with
                         gravity: turned into S (hn_mme_body_to_sled) */
    double angle_deg;    /* with body_fixed: T1's angle at t = 0 */
    double g;            /* with body_fixed: gravity, m/s² */
    double dt_ms;        /* the output interval; 0: the finest sampling interval */
    const char *made_by; /* the command line, for the file's comments (NULL: the command) */
} hn_mme_import;

/* The most rows an import makes (HN_INPUT_MAX_ROWS: 250 s every 0.1 ms);
 * the file must also stay within HN_TEXT_MAX_BYTES (32 MiB), what the
 * input reader accepts, which hn_input_write checks before writing. The
 * grid's arrays are then at most 8 x 2.5e6 doubles (160 MB). */
#define HN_MME_MAX_ROWS 2500000

/* The input's columns on one grid from time zero to the end of the
 * shortest channel (n >= 2 samples every dt_s), SI. */
typedef struct hn_mme_input {
    size_t n;
    double dt_s;
    double *time_s;             /* n times, s */
    double *col[HN_INPUT_NCOL]; /* the input file's columns (io/csv.h), n values each */
    double *buf;                /* owns them */
} hn_mme_input;

/* The input from o's channels: every channel interpolated linearly to the
 * grid (pre-trigger samples dropped; no filter; at most HN_MME_MAX_ROWS
 * rows, else an error naming the interval), an angular velocity
 * differentiated, a body-fixed sensor's readings turned into sled-frame
 * accelerations without gravity; an absent channel's column 0 (an absent
 * rotation with body_fixed: T1 keeps angle_deg). A channel starting after
 * time zero, a grid of fewer than two samples, an absent T1 x channel or
 * an absent T1 z channel with body_fixed is an error (naming the channel
 * or mme). The grid is the present channels'. */
hn_status hn_mme_input_make(const hn_mme_import *o, const char *mme, hn_mme_input *in);
void hn_mme_input_free(hn_mme_input *in);
/* The input file at path (io/csv.h, hn_input_write) with its provenance:
 * the test, each column's channel (code, name, unit, filter class) or
 * "COLUMN <- absent (HOW), taken as 0", the grid, the axes and how T1's
 * accelerations were taken. */
hn_status hn_mme_input_write(const hn_mme_input *in, const hn_mme_test *t, const hn_mme_import *o,
                             const char *path);
/* What a channel code's filter class character means ('0' "unfiltered",
 * 'D' "CFC 60", ...). */
const char *hn_mme_filter_class_text(char c);

#ifdef __cplusplus
}
#endif

#endif /* HN_ISOMME_H */
