/* cmd_scale_corridors.c - `headneck scale-corridors`: a load case's corridors and
 * T1 pulse scaled to another body size by dimensional analysis, and a load
 * case for them (docs/model.md §15.3; docs/corridors.md; studies/corridor_scale.h). */
#include "args.h"
#include "cli.h"
#include "common_options.h"
#include "studies/corridor_scale.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .synopsis = "LOADCASE.yaml --from-stature-cm S0 --from-mass-kg M0 --from-source TEXT\n"
                "    --to-stature-cm S --to-mass-kg M --to-source TEXT --out-corridors F.csv\n"
                "    --out-input T1.csv --out-loadcase NEW.yaml [options]",
    .about = "Scales the load case's corridors and its T1 pulse from the specimens' size (S0, M0)\n"
             "to another (S, M) by dimensional analysis (docs/model.md §15.3): lambda_L = S / S0,\n"
             "lambda_M = M / M0, lambda_E = 1, lambda_rho = lambda_M / lambda_L^3, lambda_T =\n"
             "lambda_L sqrt(lambda_rho / lambda_E), the factors `headneck scale` gives a model.\n"
             "Times x lambda_T; lengths x lambda_L; angles unchanged; accelerations x\n"
             "lambda_L / lambda_T^2 (the pulse's velocity change x lambda_L / lambda_T);\n"
             "angular accelerations x 1 / lambda_T^2; forces, moments and NIC by their\n"
             "dimensions; a channel without a rule (Nkm) is refused. So the scaled response and\n"
             "the scaled input that drives it stay consistent, but for gravity, which is not\n"
             "scaled (about 1 deg of head angle in the Stemper case: docs/model.md §15.3).\n"
             "Writes the corridors (the source\n"
             "file's form and columns, its comments kept), the input and a load case naming\n"
             "both with corridor_scaling status scaled; each file's header states the rule,\n"
             "both anthropometries, where they come from and any assumption. Each is written\n"
             "through a temporary file and must load before it replaces anything; a failure\n"
             "removes what the run wrote.\n",
    .example = "example: headneck scale-corridors models/loadcases/stemper2004_passive.yaml \\\n"
               "    --from-stature-cm 170.35 --from-mass-kg 64.8 \\\n"
               "    --from-source \"the specimens' mean\" --to-stature-cm 160 --to-mass-kg 50 \\\n"
               "    --to-source female35 --out-corridors f35.csv --out-input f35_t1.csv \\\n"
               "    --out-loadcase f35.yaml\n",
};

int hn_cli_scale_corridors(int argc, char **argv)
{
    hn_corridor_scale_request req = {0};
    int quiet = 0;
    const hn_option opts[] = {
        HN_OPT_OPERAND(&req.loadcase, "LOADCASE.yaml",
                       "the load case whose corridors and input "
                       "to scale",
                       .flags = HN_OPT_REQUIRED),
        HN_OPT_POSITIVE("--from-stature-cm", &req.from_stature_cm, "S0",
                        "the specimens' stature, cm", .flags = HN_OPT_REQUIRED),
        HN_OPT_POSITIVE("--from-mass-kg", &req.from_body_mass_kg, "M0",
                        "the specimens' body mass, kg", .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--from-source", &req.from_text, "TEXT",
                      "where S0 and M0 come from (a paper's table, an assumption), recorded in "
                      "every header",
                      .flags = HN_OPT_REQUIRED),
        HN_OPT_POSITIVE("--to-stature-cm", &req.to_stature_cm, "S", "target stature, cm",
                        .flags = HN_OPT_REQUIRED),
        HN_OPT_POSITIVE("--to-mass-kg", &req.to_body_mass_kg, "M", "target body mass, kg",
                        .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--to-source", &req.to_text, "TEXT",
                      "where S and M come from (e.g. the model file), recorded in every header",
                      .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--assumption", &req.assumption, "TEXT",
                      "what is assumed where the specimens' own size is not published, stated "
                      "in every header and in the load case's evidence"),
        HN_OPT_SOURCE(&req.source, .default_text = "every source of the file, scaled alike"),
        HN_OPT_STRING("--out-corridors", &req.out_corridors, "FILE", "the scaled corridors",
                      .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--out-input", &req.out_input, "FILE", "the scaled T1 input CSV",
                      .flags = HN_OPT_REQUIRED),
        HN_OPT_STRING("--out-loadcase", &req.out_loadcase, "FILE",
                      "the load case naming both (paths relative to it)", .flags = HN_OPT_REQUIRED),
        HN_OPT_MODEL_NAME(&req.name, "the new load case's name",
                          .default_text = "<name>_to_<S>cm_<M>kg"),
        HN_OPT_QUIET(&quiet),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    const char *named[2][2] = {{"--out-corridors", req.out_corridors},
                               {"--out-input", req.out_input}};
    for (int k = 0; k < 2; k++)
        if (!strcmp(named[k][1], "-")) {
            fprintf(stderr,
                    "headneck scale-corridors: %s -: the new load case names this file; give it "
                    "a path (only --out-loadcase may be standard output)\n",
                    named[k][0]);
            return 2;
        }
    /* no output is an input or another output (the same file by any path) */
    hn_loadcase *lc = NULL;
    if (hn_loadcase_load(req.loadcase, &lc) != HN_OK) {
        fprintf(stderr, "headneck scale-corridors: %s\n", hn_last_error());
        return 1;
    }
    hn_arg_file in[] = {{"LOADCASE.yaml", req.loadcase, 0},
                        {"its input", hn_loadcase_input_path(lc), 0},
                        {"its corridors", hn_loadcase_corridors_path(lc), 0}};
    hn_arg_file outs[] = {{"--out-corridors", req.out_corridors, 0},
                          {"--out-input", req.out_input, 0},
                          {"--out-loadcase", req.out_loadcase, 0}};
    rc = hn_arg_check_files("scale-corridors", outs, 3, in, 3);
    hn_loadcase_free(lc);
    if (rc)
        return rc;
    char *command = hn_arg_command_line(argc, argv);
    req.command = command;
    hn_scale_factors f;
    hn_status st = hn_corridor_scale(&req, &f);
    free(command);
    if (st != HN_OK) {
        fprintf(stderr, "headneck scale-corridors: %s\n", hn_last_error());
        return st == HN_ERR_ARG ? 2 : 1;
    }
    if (!quiet)
        fprintf(stderr,
                "  scaled %s from %g cm, %g kg to %g cm, %g kg: lambda_L %.6g, lambda_M %.6g, "
                "lambda_T %.6g (velocities x %.6g, accelerations x %.6g)\n"
                "  wrote %s, %s, %s\n",
                req.loadcase, req.from_stature_cm, req.from_body_mass_kg, req.to_stature_cm,
                req.to_body_mass_kg, f.L, f.M, f.T, f.L / f.T, f.L / (f.T * f.T), req.out_corridors,
                req.out_input, req.out_loadcase);
    return 0;
}
