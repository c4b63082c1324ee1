/* main.c - the headneck command-line program: dispatches to the commands
 * of the one table (commands.c). */
#include "args.h"
#include "cli.h"

#include "base/base.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* SIGINT, SIGTERM: remove this run's temporary and staged files (earlier
 * complete outputs stay as they were) and the output folders it made if
 * still empty, and exit 128 + the signal's number,
 * as a shell reports a process a signal ended (130, 143); while an output
 * set moves into place the signal waits until it is in (base.h). */
static void on_interrupt(int sig) { hn_tmp_on_signal(sig); }

int main(int argc, char **argv)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    hn_tmp_on_signal_also(hn_arg_unmake_dirs);
    if (argc < 2) {
        hn_cli_list(stderr);
        return 2;
    }
    const char *name = argv[1];
    if (!strcmp(name, "--help") || !strcmp(name, "-h"))
        name = "help";
    else if (!strcmp(name, "--version"))
        name = "version";
    const hn_cli_command *c = hn_cli_find(name);
    if (!c) {
        fprintf(stderr, "headneck: '%s': unknown command (expected one of 'headneck help')\n",
                name);
        return 2;
    }
    for (int i = 2; i < argc; i++) /* files' '#' lines and manifests record the arguments */
        if (strpbrk(argv[i], "\n\r")) {
            fprintf(stderr,
                    "headneck %s: argument %d contains a line break: the outputs record their "
                    "command line and file names on '#' header lines, which it would split "
                    "(and headneck could not read its own output back); rename the file\n",
                    c->name, i - 1);
            return 2;
        }
    argv[1] = (char *)c->name;
    int rc = c->run(argc - 1, argv + 1);
    hn_tmp_remove_all(); /* anything still staged belongs to no finished output */
    if (rc != 0)
        hn_arg_unmake_dirs(); /* the folders made for outputs, if still empty */
    return rc;
}
