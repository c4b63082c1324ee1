/* cmd_simulate.c - `headneck simulate` (work in progress: being written). */
#include "cli.h"
#include <stdio.h>
int hn_cli_simulate(int argc, char **argv)
{
    (void)argc; (void)argv;
    fprintf(stderr, "headneck simulate: not implemented yet\n");
    return 1;
}
