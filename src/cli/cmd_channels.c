/* cmd_channels.c - `headneck channels`: the simulation's output channels
 * (model/channels.h) with their units, frames, signs and uses. */
#include "cli.h"
#include "common_options.h"
#include "model/channels.h"

#include <stdio.h>
#include <string.h>

static const hn_opt_command USAGE = {
    .about = "Lists every column a simulation writes, in CSV order: name, unit, what uses it\n"
             "(S: the paper's scores, Eqs. 1-6; C: a corridor may name it; T1: prescribed\n"
             "input; cosim: written by `headneck cosim` only; lc: the load-cell set, written\n"
             "when a run names a load cell; ctl: the active neck's, written when a run's\n"
             "control is not none; hr: the head restraint's, written when a run has one,\n"
             "--seat or --backset-mm), its SAE J211-1 filter class (CFC 60 .. 1000, or\n"
             "none) and its frame and sign convention. With a model, per-joint columns are\n"
             "listed for each of its joints; without, once with <joint>.\n",
};

static void row(const hn_channel_info *c, const char *name)
{
    char use[16] = "";
    if (c->score_index >= 0)
        strcat(use, "S");
    if (c->flags & HN_CH_CORRIDOR)
        strcat(use, use[0] ? ",C" : "C");
    if (c->flags & HN_CH_T1_INPUT)
        strcat(use, ",T1");
    if (c->flags & HN_CH_COSIM)
        strcat(use, use[0] ? ",cosim" : "cosim");
    if (c->flags & HN_CH_LOAD_CELL)
        strcat(use, use[0] ? ",lc" : "lc");
    if (c->flags & HN_CH_CONTROL)
        strcat(use, use[0] ? ",ctl" : "ctl");
    if (c->flags & HN_CH_RESTRAINT)
        strcat(use, use[0] ? ",hr" : "hr");
    char f[16];
    printf("%-26s %-6s %-7s %-9s %s%s%s\n", name, c->unit, use,
           hn_channel_filter_text(c, f, sizeof f), c->convention,
           c->cfc_source[0] ? "; class: " : "", c->cfc_source);
}

int hn_cli_channels(int argc, char **argv)
{
    const char *model_path = NULL;
    const hn_option opts[] = {
        HN_OPT_OPERAND(&model_path, "MODEL.yaml", "the model whose joints to list"),
        HN_OPT_END(),
    };
    int rc = hn_opt_parse(&USAGE, opts, argc, argv);
    if (rc >= 0)
        return rc;
    hn_model *m = NULL;
    if (model_path && hn_model_load(model_path, &m) != HN_OK) {
        fprintf(stderr, "headneck channels: %s\n", hn_last_error());
        return 1;
    }
    printf("%-26s %-6s %-7s %-9s %s\n", "channel", "unit", "use", "filter",
           "frame, point and sign");
    for (int id = 0; id < HN_CH_COUNT; id++) {
        const hn_channel_info *c = hn_channel_get((hn_channel_id)id);
        char name[96];
        if (!(c->flags & HN_CH_PER_JOINT)) {
            row(c, c->name);
            continue;
        }
        int nj = m ? hn_model_joint_count(m) : 1;
        for (int j = nj - 1; j >= 0; j--) /* as the CSV: the top joint first */
            row(c, hn_channel_name_of(c->id, m ? hn_model_joint_name(m, j) : "<joint>", name,
                                      sizeof name));
    }
    hn_model_free(m);
    return 0;
}
