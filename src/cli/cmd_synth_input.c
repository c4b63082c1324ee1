/* cmd_synth_input.c - `headneck synth-input`: (re)make the synthetic
 * JARI-like input file of docs/model.md §7 for a model's T1 accelerometer origin. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "base/base.h"
#include "studies/synthetic.h"

#include <stdio.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Writes the SYNTHETIC JARI-like input of docs/model.md §7 (sled sin^2 pulse, T1\n"
             "smooth-step motion) as the accelerations a T1 accelerometer at the model's\n"
             "t1.accelerometer_origin_mm would record. For demonstration and tests only.\n",
};

int hn_cli_synth_input(int argc, char **argv)
{
    const char *model_path = NULL, *out = NULL;
    double duration_ms = 300.0, dt_ms = 0.1;
    const hn_option opts[] = {
        HN_OPT_MODEL(&model_path),
        HN_OPT_OUT(&out, "FILE.csv", HN_OPT_OUT_FILE_HELP("the input file to write"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_DURATION_MS(&duration_ms, "the input's duration"),
        HN_OPT_DT_MS(&dt_ms, "its sampling interval"),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    hn_arg_file in[] = {{"the model", model_path, 0}}, outs[] = {{"--out", out, 0}};
    if ((rc = hn_arg_check_files("synth-input", outs, 1, in, 1)) != 0)
        return rc;
    hn_model *m;
    if (hn_model_load(model_path, &m) != HN_OK) {
        fprintf(stderr, "headneck synth-input: %s\n", hn_last_error());
        return 1;
    }
    double origin_m[2];
    hn_model_t1_accelerometer(m, origin_m);
    hn_status st = hn_synth_write_input(out, duration_ms * 1e-3, dt_ms * 1e-3, origin_m);
    hn_model_free(m);
    if (st != HN_OK) { /* options that contradict each other: bad usage */
        fprintf(stderr, "headneck synth-input: %s\n", hn_last_error());
        return st == HN_ERR_ARG ? 2 : 1;
    }
    return 0;
}
