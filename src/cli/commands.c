/* commands.c - the table of subcommands (one line per command). */
#include "cli.h"

#include <stddef.h>

const hn_cli_command hn_cli_commands[] = {
    {"simulate", hn_cli_simulate},
    {"synth-input", hn_cli_synth_input},
    {"import-curve", hn_cli_import_curve},
    {"synth-corridors", hn_cli_synth_corridors},
    {NULL, NULL},
};
