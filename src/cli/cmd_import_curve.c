/* cmd_import_curve.c - `headneck import-curve`: an LS-DYNA load curve
 * (*DEFINE_CURVE or *DEFINE_CURVE_TITLE) -> a headneck input CSV. The
 * parsing and the conversion live in src/lsdyna_curve.c. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "io/lsdyna_curve.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Converts one *DEFINE_CURVE(_TITLE) of an LS-DYNA keyword file into a headneck\n"
             "input file (time_ms,sled_ax_mps2,t1_ax_mps2,t1_az_mps2,t1_alpha_radps2; sled-frame\n"
             "axes, x forward, z down). The curve's SFA/SFO scale factors and OFFO are applied;\n"
             "its abscissa offset OFFA is not: time 0 is abscissa 0, the onset of the pulse.\n"
             "Points before time 0 are dropped. The abscissa must be in ms.\n",
    .example = "example: headneck import-curve models/stemper2004/t1_pulse.key --out t1.csv\n",
};

/* What the command line asks for. */
typedef struct import_args {
    const char *key, *out;
    double scale;   /* --scale: ordinate -> SI (NaN: the channel's, import_scale) */
    int lcid;       /* --lcid; 0: the first curve */
    int channel;    /* --channel, an hn_curve_channel (t1_ax) */
    char *comments; /* the --comment lines, each ending in a newline (malloc'd) */
} import_args;

/* --channel: the library's names */
static int channel_option(const char *v, void *dst, char *why, size_t len)
{
    (void)why, (void)len;
    return (*(int *)dst = hn_curve_channel_parse(v)) >= 0;
}

/* --comment TEXT: one line more of the comments */
static int comment_option(const char *v, void *dst, char *why, size_t len)
{
    (void)why, (void)len;
    if (strchr(v, '\n'))
        return 0;
    strcat(strcat(*(char **)dst, v), "\n");
    return 1;
}

/* Parse argv into args; args->comments is to be freed whatever the result.
 * Returns -1 to go on, else the exit code: 0 after --help, 1 out of
 * memory, 2 on bad usage (message printed). */
static int parse_args(int argc, char **argv, import_args *args)
{
    memset(args, 0, sizeof *args);
    args->scale = NAN;
    args->channel = HN_CURVE_T1_AX;
    size_t clen = 1; /* room for every argument as a comment line */
    for (int i = 1; i < argc; i++)
        clen += strlen(argv[i]) + 1;
    if (!(args->comments = calloc(1, clen))) {
        fprintf(stderr, "headneck import-curve: out of memory\n");
        return 1;
    }
    const hn_option opts[] = {
        HN_OPT_OPERAND(&args->key, "FILE.key", "the LS-DYNA keyword file",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_OUT(&args->out, "INPUT.csv", HN_OPT_OUT_FILE_HELP("the input file to write"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_DOUBLE("--scale", &args->scale, "S",
                      "ordinate -> SI factor, for a curve in LS-DYNA's mm-ms units",
                      .default_text = "1000 (mm/ms^2 -> m/s^2); 1e6 for t1_alpha (rad/ms^2 -> "
                                      "rad/s^2)"),
        HN_OPT_CALLBACK("--channel", &args->channel, channel_option, "NAME",
                        "t1_ax, t1_az, t1_alpha or sled_ax",
                        "the input column the curve fills: t1_ax (T1 on a carriage, sled_ax = "
                        "t1_ax, no vertical motion or rotation), t1_az, t1_alpha or sled_ax",
                        .default_text = "t1_ax"),
        HN_OPT_INT("--lcid", &args->lcid, "N", 1, INFINITY, "the load curve id to read",
                   .default_text = "the first curve"),
        HN_OPT_CALLBACK_REPEAT("--comment", &args->comments, comment_option, "TEXT",
                               "one line per --comment",
                               "a header comment line (source, licence, ...)"),
        HN_OPT_END(),
    };
    return hn_opt_parse(&USAGE, opts, argc, argv);
}

/* The default scale of the channel's curve in LS-DYNA's mm-ms units: an
 * acceleration in mm/ms^2 is 1000 m/s^2, an angular one in rad/ms^2 1e6
 * rad/s^2 (t1_alpha took the 1000 too, a thousandth of the curve's value,
 * far inside the plausible limits, so nothing caught it). */
static double import_scale(const import_args *args)
{
    if (!isnan(args->scale))
        return args->scale;
    return args->channel == HN_CURVE_T1_ALPHA ? 1e6 : 1000.0;
}

/* Read the curve, write the input file and say what was done; returns the
 * exit code. */
static int import_curve(const import_args *args, int argc, char **argv)
{
    hn_lsdyna_curve c;
    if (hn_lsdyna_curve_read(args->key, args->lcid, &c) != HN_OK) {
        fprintf(stderr, "headneck import-curve: %s\n", hn_last_error());
        return 1;
    }
    hn_arg_file in[] = {{"FILE.key", args->key, 0}}, out[] = {{"--out", args->out, 0}};
    int refused = hn_arg_check_files("import-curve", out, 1, in, 1);
    if (refused) {
        hn_lsdyna_curve_free(&c);
        return refused;
    }
    int rc = 1;
    char *made_by = hn_arg_command_line(argc, argv);
    if (hn_lsdyna_curve_write_input(&c, args->out, (hn_curve_channel)args->channel,
                                    import_scale(args), args->comments, made_by) != HN_OK) {
        fprintf(stderr, "headneck import-curve: %s\n", hn_last_error());
    } else {
        rc = 0;
        int kept = 0, at0 = 0, before = 0;
        for (int i = 0; i < c.n; i++) {
            kept += c.x[i] >= 0.0;
            at0 |= c.x[i] == 0.0;
            before |= c.x[i] < 0.0;
        }
        int made = before && !at0; /* the value at 0, interpolated, is a row too */
        fprintf(stderr,
                "  read curve %d%s%s%s: %d points, %g .. %g ms; wrote %s (%d points from 0 ms%s)\n",
                c.lcid, c.title[0] ? " \"" : "", c.title, c.title[0] ? "\"" : "", c.n, c.x[0],
                c.x[c.n - 1], hn_out_name(args->out), kept + made,
                made ? ", the one at 0 interpolated" : "");
        if (c.x[c.n - 1] < 250.0)
            fprintf(stderr,
                    "headneck import-curve: warning: the curve ends at %g ms, before the 250 ms "
                    "of a standard run\n",
                    c.x[c.n - 1]);
    }
    free(made_by);
    hn_lsdyna_curve_free(&c);
    return rc;
}

int hn_cli_import_curve(int argc, char **argv)
{
    import_args args;
    int rc = parse_args(argc, argv, &args);
    if (rc < 0 && args.scale == 0.0) { /* every value 0: an input of nothing (it was written) */
        fprintf(stderr, "headneck import-curve: --scale 0: every value would be 0; expected the "
                        "curve's unit factor (1000 for mm/ms^2, or negative to turn its sign)\n");
        rc = 2;
    }
    if (rc < 0)
        rc = import_curve(&args, argc, argv);
    free(args.comments);
    return rc;
}
