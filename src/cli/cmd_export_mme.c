/* cmd_export_mme.c - `headneck export-mme`: a simulation CSV (README
 * "Simulation output CSV") -> an ISO-MME test (ISO/TS 13499) through ONE
 * table from simulation columns to channel codes (model/mme_channels.h).
 * The writer lives in src/io/isomme_export.c; hn_cli_mme_export
 * (mme_export.h) is shared with `simulate` and `validate --format iso-mme`. */
#include "args.h"
#include "cli.h"
#include "base/base.h"
#include "io/isomme.h"
#include "mme_export.h"
#include "common_options.h"
#include "model/mme_channels.h"
#include "runopts.h"
#include "io/csv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CMD "export-mme"

static void about(FILE *fp)
{
    fprintf(fp,
            "Writes a simulation CSV (headneck simulate/validate) as an ISO-MME test:\n"
            "DIR/N.mme, DIR/Channel/N.chn and one channel file per channel, DIR/Channel/N.001 ...\n"
            "(N: --test-number, default the CSV's name without .csv). DIR must be new, empty\n"
            "or hold an earlier export of the same test (its manifest.json lists N.mme: a\n"
            "test headneck did not write, a measured one, is never written over); the\n"
            "files are one output set\n"
            "(docs/formats.md \"Output sets\"): staged, moved into place when all are\n"
            "complete, then DIR/manifest.json; another run writing DIR meanwhile is refused.\n"
            "Channels (SAE J211 axes; values in the CSV's own units; unfiltered unless noted):\n");
    hn_mme_export_channel map[HN_MME_MAX_CHANNELS];
    int n = hn_mme_channels(map, HN_MME_MAX_CHANNELS);
    for (int i = 0; i < n; i++)
        fprintf(fp, "  %-18s %s  %-9s %s\n", map[i].column, map[i].code, map[i].unit, map[i].name);
    fprintf(fp, "2HRT is a laboratory-specific main location (no RED B code);\n"
                "the joint angles and torques have no ISO-MME channel and are not exported (the\n"
                "test file's comments list them). The sampling interval is the CSV's time step,\n"
                "which must be uniform.\n");
}

static const hn_opt_command USAGE = {.about_fn = about};

int hn_cli_mme_replace_beside(const char *cmd, const char *csv, char *dir, size_t len)
{
    if (hn_mme_replace_beside(csv, dir, len) == HN_OK)
        return 1;
    fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
    return 0;
}

int hn_cli_mme_export(const char *cmd, const char *csv, const char *out, const char *number,
                      const char *made_by, int quiet)
{
    hn_mme_export_channel map[HN_MME_MAX_CHANNELS];
    int nmap = hn_mme_channels(map, HN_MME_MAX_CHANNELS);
    char num[256];
    hn_mme_export_summary sum;
    if (hn_mme_export_number(csv, number, num, sizeof num) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 2;
    }
    hn_table tab; /* a column in other units was left out as if unknown */
    if (hn_table_read(csv, &tab) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 1;
    }
    int bad = hn_run_check_columns(cmd, &tab);
    /* a host's or the seat test's history is in the world frame, z up and
     * absolute: its head_z_mm and t1_z_mm read as the sled-frame, z down,
     * from-t = 0 channels the codes say (a seat test's head at 968 mm) */
    char frame[4096];
    if (!bad && hn_table_comment_value(&tab, "frame", frame, sizeof frame) != 0 &&
        !strncmp(frame, "world", 5)) {
        fprintf(stderr,
                "headneck %s: %s: its columns are in the world frame (its '# frame:' line), not "
                "the sled frame S, relative to t = 0, that export-mme's channels are; export a "
                "simulate or validate CSV\n",
                cmd, csv);
        bad = 1;
    }
    hn_error_clear(); /* a frame line too long for the buffer: not a world one */
    hn_table_free(&tab);
    if (bad)
        return 1;
    if (hn_mme_export_csv(csv, map, nmap, num, made_by, out, &sum) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 1;
    }
    if (!quiet)
        fprintf(stderr,
                "  wrote %s/%s.mme: %d channels, %zu samples every %g ms; %d column(s) without "
                "an ISO-MME channel not exported\n",
                out, num, sum.nchannel, sum.nsample, sum.dt_ms, sum.left_out);
    return 0;
}

int hn_cli_mme_export_set(const char *cmd, const char *csv, hn_outset *set, const char *prefix,
                          int quiet)
{
    hn_mme_export_channel map[HN_MME_MAX_CHANNELS];
    int nmap = hn_mme_channels(map, HN_MME_MAX_CHANNELS);
    hn_mme_export_summary sum;
    if (hn_mme_export_csv_set(csv, map, nmap, NULL, NULL, set, prefix, &sum) != HN_OK) {
        fprintf(stderr, "headneck %s: %s\n", cmd, hn_last_error());
        return 1;
    }
    if (!quiet)
        fprintf(stderr, "  staged %s/%s: %d channels, %zu samples every %g ms\n",
                hn_outset_dir(set), prefix, sum.nchannel, sum.nsample, sum.dt_ms);
    return 0;
}

int hn_cli_export_mme(int argc, char **argv)
{
    const char *csv = NULL, *out = NULL, *number = NULL;
    int quiet = 0;
    const hn_option opts[] = {
        HN_OPT_OPERAND(&csv, "SIM.csv", "the simulation CSV", .flags = HN_OPT_REQUIRED),
        HN_OPT_OUT(&out, "DIR", "the test's folder (new, empty or an earlier export of the test)",
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--test-number", &number, "N", "the test number",
                      .default_text = "the CSV's name without .csv"),
        HN_OPT_QUIET(&quiet),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    if (!strcmp(out, "-")) {
        fprintf(stderr, "headneck " CMD ": --out -: standard output takes a single file; an "
                        "ISO-MME test is a folder of files\n");
        return 2;
    }
    char *made_by = hn_arg_command_line(argc, argv);
    rc = hn_cli_mme_export(CMD, csv, out, number, made_by, quiet);
    free(made_by);
    return rc;
}
