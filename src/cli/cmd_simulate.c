/* cmd_simulate.c - `headneck simulate`: run one case and write its CSV. */
#include "args.h"
#include "cli.h"
#include "mme_export.h"
#include "common_options.h"
#include "runopts.h"
#include "base/base.h"
#include "io/isomme.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Runs one validation case of the model (settling to the case's initial\n"
             "posture first, if the load case asks) and writes one row per output\n"
             "interval (docs/model.md §8) to FILE.csv (`--out -`: standard output). With\n"
             "--format iso-mme also the ISO-MME test FILE_mme/ beside it (test number FILE;\n"
             "the channels of `headneck export-mme`, which it runs on FILE.csv).\n",
    .example =
        "example: headneck simulate models/female35.yaml " HN_OPT_NAME_CASE " 3 --out case3.csv\n",
};

/* The output (and the ISO-MME folder beside it) against the inputs,
 * before the run; returns 0 or the exit code (message printed). */
static int check_outputs(const hn_run_context *ctx, const char *out, int iso_mme)
{
    hn_arg_file in[HN_RUN_MAX_FILES];
    int nin = hn_run_context_files(ctx, in);
    char dir[4200];
    hn_out_target t;
    if (iso_mme &&
        hn_out_resolve(out, &t) != HN_OK) { /* a read-only file: why (it said "not a file") */
        fprintf(stderr, "headneck simulate: --out %s\n", hn_last_error());
        return 2;
    }
    if (iso_mme && t.kind != HN_OUT_NEW && t.kind != HN_OUT_REPLACE) {
        fprintf(stderr, "headneck simulate: --format iso-mme writes the test beside FILE.csv: "
                        "--out must be a file, not standard output or a device\n");
        return 2;
    }
    char num[256]; /* the test is named after the file: checked before the run (it was after) */
    if (iso_mme && hn_mme_export_number(out, NULL, num, sizeof num) != HN_OK) {
        hn_error_clear();
        fprintf(stderr,
                "headneck simulate: --out %s: --format iso-mme names its test after the file, "
                "'%s', and a test number takes letters, digits, '_', '-' and '.' (not first): "
                "give --out such a name, or export-mme the CSV with --test-number\n",
                out, num);
        return 2;
    }
    if (iso_mme && hn_mme_replace_beside(out, dir, sizeof dir) != HN_OK) {
        fprintf(stderr, "headneck simulate: %s\n", hn_last_error());
        return 1;
    }
    /* the test's folder may be written (it was found after the run, the CSV replaced) */
    if (iso_mme && hn_outset_check_folder(dir, "headneck simulate") != HN_OK) {
        fprintf(stderr, "headneck simulate: %s\n", hn_last_error());
        return 2;
    }
    hn_arg_file outs[] = {{"--out", out, 0}};
    return hn_arg_check_files("simulate", outs, 1, in, nin);
}

int hn_cli_simulate(int argc, char **argv)
{
    const char *model_path = NULL, *out = NULL;
    int case_number = 0, iso_mme = 0;
    hn_run_options o;
    hn_run_options_default(&o);
    const hn_option opts[] = {
        HN_OPT_MODEL(&model_path),
        HN_OPT_CASE(&case_number, .flags = HN_OPT_REQUIRED),
        HN_OPT_OUT(&out, "FILE.csv", HN_OPT_OUT_FILE_HELP("the output file"),
                   .default_text = "case<N>.csv"),
        HN_OPT_FORMAT(&iso_mme),
        HN_OPT_RUN(&o),
        HN_OPT_RESTRAINT(&o),
        HN_OPT_END(),
    };
    int parsed = hn_opt_parse(&USAGE, opts, argc, argv);
    if (parsed >= 0)
        return parsed;
    char default_out[64];
    if (!out) {
        snprintf(default_out, sizeof default_out, "case%d.csv", case_number);
        out = default_out;
    }
    int rc = hn_run_options_check("simulate", &o);
    if (rc)
        return rc;
    hn_run_context ctx;
    if (!hn_run_context_open(&ctx, "simulate", model_path, &o))
        return 1;
    rc = hn_run_check_case("simulate", HN_OPT_NAME_CASE, ctx.model, case_number);
    if (!rc)
        rc = hn_run_check_control("simulate", ctx.model, o.control);
    if (!rc)
        rc = check_outputs(&ctx, out, iso_mme);
    if (rc) {
        hn_run_context_close(&ctx);
        return rc;
    }
    hn_sim *sim = hn_run_case(&ctx, case_number, &o, "simulate");
    rc = 1;
    if (sim) {
        if (hn_sim_write_csv(sim, out) != HN_OK)
            fprintf(stderr, "headneck simulate: %s\n", hn_last_error());
        else {
            rc = 0;
            if (!o.quiet)
                fprintf(stderr, "  wrote %s (%zu rows, %d channels)\n", hn_out_name(out),
                        hn_sim_row_count(sim), hn_sim_channel_count(sim));
        }
    }
    if (rc == 0 && iso_mme) { /* the ISO-MME test beside the CSV, from the CSV */
        char dir[4200];
        char *made_by = hn_arg_command_line(argc, argv);
        rc = !hn_cli_mme_replace_beside("simulate", out, dir, sizeof dir) ||
             hn_cli_mme_export("simulate", out, dir, NULL, made_by, o.quiet);
        free(made_by);
    }
    hn_sim_free(sim);
    hn_run_context_close(&ctx);
    return rc;
}
