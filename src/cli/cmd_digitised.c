/* cmd_digitised.c - `headneck digitised`: digitised T1 displacement and
 * angle curves -> the simulator's input CSV (docs/model.md §7 pipeline, done by
 * model/digitised_input.h): spline (interpolating, or smoothing with lambda
 * given or by GCV), derivatives, CFC filter, and, for curves of T1's
 * anatomical centre, the T1 accelerometer origin's acceleration by
 * rigid-body kinematics. */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "model/digitised_input.h"
#include "numerics/signal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about =
        "T1_X, T1_Z: digitised T1 displacement (x: ms, y: mm) relative to the sled, in\n"
        "the sled frame (x forward, z down); T1_ANGLE: T1 angle (deg, extension\n"
        "positive). Each curve is fitted with a spline, differentiated on a uniform\n"
        "grid and CFC filtered. SLED.csv (time_ms, sled_ax_mps2 and optionally\n"
        "sled_az_mps2; sled-frame axes) gives the sled's own acceleration, which is\n"
        "added: the input holds absolute T1 accelerations. The input's sled column is\n"
        "the acceleration along the rails: sled_ax_mps2, or with sled_az_mps2 the\n"
        "length of the two (the sled moves along its rails, inclined or not). Curves\n"
        "may start up to 1 ms after 0 (extrapolated).\n"
        "\n"
        "--t1-point centre (the default): the x/z curves are of T1's anatomical centre, as\n"
        "published T1 displacements are; the input's accelerations are those of the T1\n"
        "accelerometer origin p (T1's frame, model axes x forward, z up), by rigid-body\n"
        "kinematics:\n"
        "  a_A = a_C + alpha x r - omega^2 r,  r = R(theta) p,\n"
        "theta the T1 angle from its value at t = 0 (T1's frame parallel to the model\n"
        "frame at t = 0, as synth-input and the simulator take it); p from --model\n"
        "(t1.accelerometer_origin_mm) or --origin-mm X,Z (mm). --t1-point origin: the\n"
        "curves are already of the accelerometer origin.\n"
        "\n"
        "--smooth none (the default): a not-a-knot interpolating spline through the points;\n"
        "gcv: a cubic smoothing spline (docs/model.md §7, for noisy points), lambda by generalised\n"
        "cross-validation, per curve; LAMBDA: a smoothing spline with that lambda (ms^3;\n"
        "larger is smoother).\n",
};

/* What the command line asks for. */
typedef struct digitised_args {
    const char *file[3]; /* T1 x, T1 z (mm) and T1 angle (deg) curves over time (ms) */
    const char *sled;    /* the sled's acceleration (time_ms, sled_ax_mps2[, sled_az_mps2]) */
    const char *out;
    int cfc;            /* CFC class of the filter (60; 0: none) */
    double dt_ms;       /* output interval (0.1) */
    double duration_ms; /* 0: as far as the curves and the sled pulse reach */
    int centre;         /* 1: the x/z curves are of T1's anatomical centre (default) */
    const char *model;  /* --model: the accelerometer origin from the model file */
    int have_origin;    /* --origin-mm given */
    double origin_mm[2];
    double lambda; /* --smooth: 0 none (interpolate), < 0 GCV, > 0 lambda (ms^3) */
} digitised_args;

/* --origin-mm X,Z */
static int origin_option(const char *v, void *dst, char *why, size_t len)
{
    digitised_args *a = dst;
    int k = 0;
    (void)why, (void)len;
    a->have_origin = 1;
    return sscanf(v, "%lf,%lf%n", &a->origin_mm[0], &a->origin_mm[1], &k) == 2 && !v[k] &&
           isfinite(a->origin_mm[0]) && isfinite(a->origin_mm[1]);
}

/* --smooth none|gcv|LAMBDA: 0, -1 (GCV) or lambda > 0 */
static int smooth_option(const char *v, void *dst, char *why, size_t len)
{
    double *lambda = dst;
    (void)why, (void)len;
    if (!strcmp(v, "none") || !strcmp(v, "gcv")) {
        *lambda = !strcmp(v, "none") ? 0 : -1;
        return 1;
    }
    return hn_opt_number(v, lambda) && *lambda > 0;
}

/* Parse argv into args. Returns -1 to go on, else the exit code: 0 after
 * --help, 2 on bad usage (message printed). */
static int parse_args(int argc, char **argv, digitised_args *args)
{
    memset(args, 0, sizeof *args);
    args->cfc = 60;
    args->dt_ms = 0.1;
    args->centre = 1;
    const hn_option opts[] = {
        HN_OPT_OPERAND(&args->file[0], "T1_X.csv", "T1's x displacement (mm) over time (ms)",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_OPERAND(&args->file[1], "T1_Z.csv", "T1's z displacement (mm) over time (ms)",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_OPERAND(&args->file[2], "T1_ANGLE.csv", "T1's angle (deg) over time (ms)",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--sled", &args->sled, "SLED.csv",
                      "the sled's acceleration (T1's absolute acceleration = the sled's + T1's "
                      "relative)",
                      .flags = HN_OPT_REQUIRED),
        HN_OPT_OUT(&args->out, "INPUT.csv", HN_OPT_OUT_FILE_HELP("the input file to write"),
                   .flags = HN_OPT_REQUIRED),
        HN_OPT_CHOICE("--t1-point", &args->centre, "centre|origin",
                      ((const char *const[]){"centre", "center", "origin", NULL}),
                      ((const int[]){1, 1, 0}), "which point of T1 the x/z curves are of"),
        HN_OPT_STRING("--model", &args->model, "MODEL.yaml",
                      "the T1 accelerometer origin from the model file"),
        HN_OPT_CALLBACK("--origin-mm", args, origin_option, "X,Z",
                        "X,Z in mm (T1's frame, x forward, z up), e.g. -60,10",
                        "the T1 accelerometer origin, mm"),
        HN_OPT_CALLBACK("--smooth", &args->lambda, smooth_option, "none|gcv|LAMBDA",
                        "none, gcv or a positive lambda (ms^3)", "the spline (see above)",
                        .default_text = "none"),
        HN_OPT_CFC_OR_NONE(&args->cfc, "CFC filter class, or 0 for no filter"),
        HN_OPT_DT_MS(&args->dt_ms, "the input's sampling interval"),
        HN_OPT_DURATION_MS(&args->duration_ms, "the input's duration",
                           .default_text = "as far as the curves and the sled pulse reach"),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    if (args->model && args->have_origin) {
        fprintf(stderr, "headneck digitised: give --model or --origin-mm, not both\n");
        return 2;
    }
    if (args->centre && !args->model && !args->have_origin) {
        fprintf(stderr,
                "headneck digitised: the curves are taken as T1's anatomical centre "
                "(--t1-point centre): give --model MODEL.yaml or --origin-mm X,Z for the T1 "
                "accelerometer origin, or --t1-point origin if the curves are of that point\n");
        return 2;
    }
    if (!args->centre && (args->model || args->have_origin)) {
        fprintf(stderr, "headneck digitised: --model and --origin-mm go with --t1-point centre\n");
        return 2;
    }
    return -1;
}

int hn_cli_digitised(int argc, char **argv)
{
    digitised_args args;
    int rc = parse_args(argc, argv, &args);
    if (rc >= 0)
        return rc;
    hn_digitised_input_options o = {.file = {args.file[0], args.file[1], args.file[2]},
                                    .sled = args.sled,
                                    .cfc = args.cfc,
                                    .dt_ms = args.dt_ms,
                                    .duration_ms = args.duration_ms,
                                    .centre = args.centre,
                                    .model = args.model,
                                    .origin_mm = {args.origin_mm[0], args.origin_mm[1]},
                                    .lambda = args.lambda};
    hn_arg_file in[] = {{"T1_X.csv", args.file[0], 0},
                        {"T1_Z.csv", args.file[1], 0},
                        {"T1_ANGLE.csv", args.file[2], 0},
                        {"--sled", args.sled, 0},
                        {"--model", args.model, 0}};
    hn_arg_file out[] = {{"--out", args.out, 0}};
    if ((rc = hn_arg_check_files("digitised", out, 1, in, 5)) != 0)
        return rc;
    if (hn_digitised_input_write(&o, args.out) != HN_OK) {
        fprintf(stderr, "headneck digitised: %s\n", hn_last_error());
        return 1;
    }
    return 0;
}
