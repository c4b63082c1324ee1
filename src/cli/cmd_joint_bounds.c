/* cmd_joint_bounds.c - `headneck joint-bounds`: run one case and report, per
 * joint, the segment peaks and the share of the passive torque its end stop
 * carries at the head's peak, and the head's extension against the joints'
 * limits (studies/joint_bounds.h; docs/model.md §4.7). */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "runopts.h"
#include "base/base.h"
#include "studies/joint_bounds.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Runs one case of the model and prints, for each joint (the top one first), its\n"
             "range of motion, its largest extension over the corridors' window (--window-ms)\n"
             "and over the run (marked * where it lies at the window's or the run's end: the\n"
             "joint still extending there, no peak), and at the peak of the head's extension\n"
             "relative to T1 (or where the run stops, if it is still rising there) its\n"
             "angle, the spring's two parts (the curve s·M_j and the end stop) and the share\n"
             "the stop carries; then the largest share against 30 % and the head's extension\n"
             "from the neutral posture against the sum of the joints' extension limits plus\n"
             "2° per joint (docs/model.md §4.7). With --out also into FILE. Exit 0 whether\n"
             "or not the bounds hold (the table says).\n",
    .example =
        "example: headneck joint-bounds models/female35_passive_perlevel.yaml " HN_OPT_NAME_CASE
        " 3 --loadcase models/loadcases/stemper2004_passive.yaml\n",
};

static int write_file(const char *out, const hn_joint_bounds *b, const char *title)
{
    hn_outfile f;
    hn_status st = hn_out_open(&f, out);
    if (st == HN_OK) {
        st = hn_joint_bounds_print(f.fp, b, title);
        st = st == HN_OK ? hn_out_commit(&f) : (hn_out_abort(&f), st);
    }
    if (st != HN_OK)
        fprintf(stderr, "headneck joint-bounds: %s\n", hn_last_error());
    return st == HN_OK ? 0 : 1;
}

int hn_cli_joint_bounds(int argc, char **argv)
{
    const char *model_path = NULL, *out = NULL;
    int case_number = 0;
    double window_ms = 126;
    hn_run_options o;
    hn_run_options_default(&o);
    const hn_option opts[] = {
        HN_OPT_MODEL(&model_path),
        HN_OPT_CASE(&case_number, .flags = HN_OPT_REQUIRED),
        HN_OPT_POSITIVE("--window-ms", &window_ms, "MS",
                        "the segment peaks' window from t = 0 (the corridors' end)",
                        .default_text = "126, the Stemper head-T1 corridor's end"),
        HN_OPT_OUT(&out, "FILE", "also write the table to FILE"),
        HN_OPT_RUN_UNRECORDED(&o),
        HN_OPT_END(),
    };
    int parsed = hn_opt_parse(&USAGE, opts, argc, argv);
    if (parsed >= 0)
        return parsed;
    int rc = hn_run_options_check("joint-bounds", &o);
    if (rc)
        return rc;
    hn_run_context ctx;
    if (!hn_run_context_open(&ctx, "joint-bounds", model_path, &o))
        return 1;
    hn_arg_file in[HN_RUN_MAX_FILES];
    int nin = hn_run_context_files(&ctx, in);
    hn_arg_file outs[] = {{"--out", out, 0}};
    rc = hn_run_check_case("joint-bounds", HN_OPT_NAME_CASE, ctx.model, case_number);
    if (!rc)
        rc = hn_run_check_control("joint-bounds", ctx.model, o.control);
    if (!rc && out)
        rc = hn_arg_check_files("joint-bounds", outs, 1, in, nin);
    hn_case_info ci;
    if (!rc && hn_model_case_info(ctx.model, case_number, &ci) != HN_OK) {
        fprintf(stderr, "headneck joint-bounds: %s\n", hn_last_error());
        rc = 1;
    }
    hn_sim *sim = rc ? NULL : hn_run_case(&ctx, case_number, &o, "joint-bounds");
    if (!rc && !sim)
        rc = 1;
    hn_joint_bounds b;
    double s = o.stiffness_scale > 0 ? o.stiffness_scale : ci.stiffness_scale;
    if (!rc && hn_joint_bounds_of(ctx.model, sim, s, window_ms, &b) != HN_OK) {
        fprintf(stderr, "headneck joint-bounds: %s\n", hn_last_error());
        rc = 1;
    }
    if (!rc) {
        /* the input and how the run integrated too (--input and the
         * integrator's options were named nowhere) */
        char title[2 * PATH_MAX], how[200];
        const char *lc = hn_loadcase_name(ctx.loadcase);
        snprintf(title, sizeof title,
                 "joint bounds of %s, case %d, s = %g, load case %s%s, input %s (%s); %g ms, %s",
                 hn_model_name(ctx.model), case_number, s, lc ? lc : "(none)",
                 hn_model_per_level(ctx.model) ? " (each joint its own law)"
                                               : " (every joint the same law)",
                 hn_input_path(ctx.input), o.input_path ? "--input" : "the load case's",
                 o.duration_ms, hn_run_how_text(&o, &ctx, how, sizeof how));
        hn_joint_bounds_print(stdout, &b, title);
        if (out)
            rc = write_file(out, &b, title);
    }
    hn_sim_free(sim);
    hn_run_context_close(&ctx);
    return rc;
}
