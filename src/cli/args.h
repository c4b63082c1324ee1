/* args.h - what the commands share besides their options (options.h): the
 * command line for file headers, and output folders checked before work. */
#ifndef HN_CLI_ARGS_H
#define HN_CLI_ARGS_H

#include "base/base.h"

#include <stdio.h>

/* 1 if path's name ends in suffix (".pdf", longer than it) or, with
 * stdout_ok, is "-"; else 0 with "headneck CMD: OPT PATH: expected a file
 * name ending in SUFFIX" printed. */
int hn_arg_suffix(const char *cmd, const char *opt, const char *path, const char *suffix,
                  int stdout_ok);

/* "headneck <argv...>" as one line, arguments with blanks or shell
 * characters single-quoted, for file headers; malloc'd (NULL: no memory). */
char *hn_arg_command_line(int argc, char **argv);

/* Create folder dir and its missing parents (like mkdir -p); on failure
 * print "headneck CMD: OPT DIR: cannot create the folder: <reason>" and
 * return 0. */
int hn_arg_make_dirs(const char *cmd, const char *opt, const char *dir);
/* a and b are one file: the same device and inode (through links and
 * relative paths), or, neither there yet, the same folder and name. */
int hn_arg_same_file(const char *a, const char *b);
/* Remove the folders hn_arg_make_dirs made that are still empty (a command
 * that failed leaves no new empty folder; main() calls it on a non-zero exit). */
void hn_arg_unmake_dirs(void);

/* Output checks before the work: make the folder of output file FILE
 * (option opt) if missing and check that it can be written in; else print
 * "headneck CMD: OPT FILE: cannot write in DIR: <reason>" (or
 * hn_arg_make_dirs' message) and return 0. */
int hn_arg_output_file(const char *cmd, const char *opt, const char *file);
/* The same for an output folder: "headneck CMD: OPT DIR: cannot write there: <reason>". */
int hn_arg_output_dir(const char *cmd, const char *opt, const char *dir);

/* What an output of hn_arg_check_files is. */
enum {
    HN_ARG_FILE = 0,      /* a file; its folder must exist */
    HN_ARG_FOLDER = 1,    /* a folder (made if missing); '-' is refused */
    HN_ARG_FILE_MKDIR = 2 /* a file whose folder is made if missing */
};

/* One file a command reads or writes, for hn_arg_check_files. */
typedef struct hn_arg_file {
    const char *opt;  /* what named it: "--out", "IN.csv", "the load case's input" */
    const char *path; /* NULL: not given (skipped) */
    int kind;         /* outputs: HN_ARG_FILE, HN_ARG_FOLDER or HN_ARG_FILE_MKDIR */
} hn_arg_file;

/* Every command's output check, before any work (docs/formats.md "How
 * outputs are written"). Refused, with "headneck CMD: OPT PATH: ..." on
 * stderr and exit code 2:
 *   - an output that cannot be one (base.h hn_out_resolve: a folder, a
 *     socket, a block device, a dangling link), '-' for a folder, or two
 *     outputs on standard output;
 *   - an output that is the same file as an input or as another output
 *     (the same device and inode, through links and relative paths; for a
 *     path not yet there, the same folder and name), the message naming
 *     both (devices such as /dev/null may take several outputs).
 * Then the folder of every file output must exist and be writable (made
 * first for HN_ARG_FILE_MKDIR; output folders are made): else "headneck
 * CMD: OPT FILE: cannot write in DIR: <reason>" and exit code 1. An output
 * on standard output
 * claims it: what else the command prints goes to stderr. Returns 0 if the
 * command may go on, else its exit code. */
int hn_arg_check_files(const char *cmd, const hn_arg_file *out, int nout, const hn_arg_file *in,
                       int nin);

/* hn_arg_check_files against every file the command line names (a word of
 * argv, or the value of --opt=value, that is an existing regular file and
 * not an output) and the extra files the command reads that it does not
 * name (a seated body, a named pulse, a swept load case's input). */
int hn_arg_check_with_argv(const char *cmd, int argc, char **argv, const hn_arg_file *out, int nout,
                           const hn_arg_file *extra, int nextra);

/* A document's outputs (report, compare): the PDF (--out), the JSON
 * (--json, or NULL) and the PNG folder (--png-dir, or NULL) checked as
 * hn_arg_check_files does against every file the command line names (a
 * word of argv, or the value of --opt=value, that is an existing regular
 * file and not one of the outputs), then their output set begun on the PNG
 * folder (its lock taken before the runs; the manifest's command line from
 * argv) with the JSON's staged name into json_staged (len). Returns 0 or
 * the exit code (message printed). */
int hn_arg_document_set(const char *cmd, int argc, char **argv, const char *pdf, const char *json,
                        const char *png_dir, hn_outset **set, char *json_staged, size_t len);

#endif
