/*
 * options.h - options as data (after git's parse-options.h): a command
 * declares its options as an array of records, built with one small macro
 * per kind; hn_opt_parse() fills the values from argv, refuses what the
 * array does not allow with one message format, and prints the usage (the
 * command's --help, and its section of docs/cli.md) from the same array.
 *
 * A record says where its value goes (a typed pointer: the macros refuse,
 * at compile time, a pointer of another type), its bounds or choices, the
 * placeholder of its value in the help ("N", "FILE.csv") and one help line.
 * The default is what the value holds when hn_opt_parse() starts: the
 * command sets its defaults first, as it did before; .default_text
 * replaces it in the help where the value alone would mislead ("0": what
 * the corridors cover).
 *
 * Messages (stderr, exit code 2), one format:
 *   headneck CMD: --OPT 'VALUE': expected WHAT     a value the record refuses,
 *                                                  or a second one for a
 *                                                  non-repeatable option
 *   headneck CMD: --OPT: expected WHAT             no value, a flag given one,
 *                                                  an unknown option
 *   headneck CMD: 'WORD': expected WHAT            an argument too many
 *   headneck CMD: no --OPT ARG given               a required option left out
 *   headneck CMD: no ARG given                     a required argument left out
 */
#ifndef HN_CLI_OPTIONS_H
#define HN_CLI_OPTIONS_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

typedef enum hn_opt_kind {
    HN_OPT_K_END,         /* the end of the array */
    HN_OPT_K_GROUP,       /* a heading of the help (help: its title) */
    HN_OPT_K_FLAG,        /* no value: int = .set */
    HN_OPT_K_FLAG_DOUBLE, /* no value: double = .set_double */
    HN_OPT_K_STRING,      /* const char * (argv's own string) */
    HN_OPT_K_INT,         /* int within [lo, hi] */
    HN_OPT_K_ULONG,       /* unsigned long within [lo, hi] */
    HN_OPT_K_DOUBLE,      /* double within the bounds */
    HN_OPT_K_CHOICE,      /* int: choice_values[k] (or k) of the name choices[k] */
    HN_OPT_K_STRINGS,     /* repeatable: const char *value[*count], at most max */
    HN_OPT_K_INTS,        /* repeatable: int value[*count] within [lo, hi], at most max */
    HN_OPT_K_DOUBLE_LIST, /* one value "a,b,c": double value[*count], each within the bounds */
    HN_OPT_K_INT_LIST,    /* one value "a,b,c": int value[*count], each within [lo, hi] */
    HN_OPT_K_CALLBACK,    /* .parse(value, .value, ...) says; repeatable if .repeatable */
    HN_OPT_K_OPERAND,     /* an argument that is not an option: const char * */
    HN_OPT_K_OPERANDS,    /* arguments: const char *value[*count], min..max of them */
} hn_opt_kind;

/* Flags (.flags) a record may add. */
enum {
    HN_OPT_REQUIRED = 1, /* the command cannot run without it */
    HN_OPT_HIDDEN = 2,   /* accepted, not listed in the help */
};

/* A callback's reading of value into dst: 1 if good; 0 if not, with
 * what it expected in why (len bytes) or why left empty (the record's
 * .expect is then said). */
typedef int (*hn_opt_parse_fn)(const char *value, void *dst, char *why, size_t len);

typedef struct hn_option {
    hn_opt_kind kind;
    const char *name; /* "--out"; NULL for operands */
    const char *arg;  /* the value's placeholder in the help: "N", "FILE.csv" */
    const char *help; /* one line */
    void *value;      /* where the value goes; its type is the kind's */
    int *count;       /* repeatable and list kinds, operands: the values so far */
    int max;          /* repeatable and list kinds, operands: at most this many */
    int min;          /* operands: at least this many */
    double lo, hi;    /* number kinds: the bounds, both included unless lo_open */
    int lo_open;      /* lo itself is refused (a number > lo) */
    int set;          /* HN_OPT_K_FLAG: the value it stores */
    double set_double;
    const char *const *choices; /* HN_OPT_K_CHOICE: the names, NULL-terminated */
    const int *choice_values;   /* their values (NULL: 0, 1, ...) */
    hn_opt_parse_fn parse;      /* HN_OPT_K_CALLBACK */
    const char *expect;         /* HN_OPT_K_CALLBACK: what a good value is */
    int repeatable;             /* HN_OPT_K_CALLBACK: may be given again */
    /* set by the command (after the macro's arguments, as .field = ...): */
    unsigned flags;           /* HN_OPT_REQUIRED, HN_OPT_HIDDEN */
    const char *default_text; /* the default as the help says it (NULL: the value's own) */
    int *given;               /* set to 1 when the option is given */
} hn_option;

/* What the help says besides the options: after "usage: headneck CMD ",
 * synopsis (NULL: the arguments, the required options and "[options]");
 * then about (or what about_fn prints); then the options; then example. */
typedef struct hn_opt_command {
    const char *synopsis;
    const char *about;
    void (*about_fn)(FILE *fp);
    const char *example;
} hn_opt_command;

/* Parse argv[1..argc-1] (argv[0]: the command's name, for messages)
 * against opts, ending with HN_OPT_END(). Returns -1 to go on, 0 after
 * --help or -h (the usage printed on stdout), 2 after a bad argument (one
 * message on stderr). A word after "--" is an argument even if it starts
 * with '-'; "--name=value" is "--name value". */
int hn_opt_parse(const hn_opt_command *c, const hn_option *opts, int argc, char **argv);

/* The usage of command cmd: plain text, or with markdown != 0 its section
 * of docs/cli.md (without the heading). */
void hn_opt_usage(FILE *fp, const char *cmd, const hn_opt_command *c, const hn_option *opts,
                  int markdown);
/* From now on --help prints markdown (headneck help --markdown). */
void hn_opt_set_markdown(int markdown);
/* The usage on stdout, as --help prints it (text, or markdown as set). */
void hn_opt_help(const char *cmd, const hn_opt_command *c, const hn_option *opts);
/* What a record is: a flag (no value), an argument, repeatable. */
int hn_opt_is_flag(const hn_option *o);
int hn_opt_is_operand(const hn_option *o);
int hn_opt_is_repeatable(const hn_option *o);

/* A message in the format above, for what a command checks after parsing:
 * "headneck CMD: OPT 'VALUE': expected ..." (value NULL: without it). */
void hn_opt_error(const char *cmd, const char *opt, const char *value, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* s as a whole finite decimal number (1; hexadecimal is not one), or 0. */
int hn_opt_number(const char *s, double *out);
/* A callback for a window in whole ms (double dst), 1 .. HN_OPT_MAX_WINDOW_MS:
 * the scores are read on the 1 ms rows, so a fraction would be dropped. */
#define HN_OPT_MAX_WINDOW_MS 1e6
int hn_opt_whole_ms(const char *value, void *dst, char *why, size_t len);
/* A callback for a text that must not be empty (const char *dst). */
int hn_opt_nonempty(const char *value, void *dst, char *why, size_t len);

/* ---- one macro per kind -------------------------------------------------------
 * A command may add fields after the arguments: .flags = HN_OPT_REQUIRED,
 * .default_text = "...", .given = &flag. */

/* p as a pointer to type, or a compile error (a pointer type mismatch). */
#define HN_OPT_PTR(type, p) ((void *)(1 ? (p) : (type *)0))

#define HN_OPT_END()                                                                               \
    {                                                                                              \
        .kind = HN_OPT_K_END                                                                       \
    }
#define HN_OPT_GROUP(title)                                                                        \
    {                                                                                              \
        .kind = HN_OPT_K_GROUP, .help = (title)                                                    \
    }
/* --name: *p = 1 */
#define HN_OPT_FLAG(n, p, h, ...)                                                                  \
    {                                                                                              \
        .kind = HN_OPT_K_FLAG, .name = (n), .value = HN_OPT_PTR(int, p), .set = 1, .help = (h),    \
        __VA_ARGS__                                                                                \
    }
/* --name: *p = v (e.g. --all clearing a list's count) */
#define HN_OPT_SET_INT(n, p, v, h, ...)                                                            \
    {                                                                                              \
        .kind = HN_OPT_K_FLAG, .name = (n), .value = HN_OPT_PTR(int, p), .set = (v), .help = (h),  \
        __VA_ARGS__                                                                                \
    }
#define HN_OPT_SET_DOUBLE(n, p, v, h, ...)                                                         \
    {                                                                                              \
        .kind = HN_OPT_K_FLAG_DOUBLE, .name = (n), .value = HN_OPT_PTR(double, p),                 \
        .set_double = (v), .help = (h), __VA_ARGS__                                                \
    }
#define HN_OPT_STRING(n, p, a, h, ...)                                                             \
    {                                                                                              \
        .kind = HN_OPT_K_STRING, .name = (n), .value = HN_OPT_PTR(const char *, p), .arg = (a),    \
        .help = (h), __VA_ARGS__                                                                   \
    }
/* a whole number in [lo, hi] */
#define HN_OPT_INT(n, p, a, l, u, h, ...)                                                          \
    {                                                                                              \
        .kind = HN_OPT_K_INT, .name = (n), .value = HN_OPT_PTR(int, p), .arg = (a), .lo = (l),     \
        .hi = (u), .help = (h), __VA_ARGS__                                                        \
    }
#define HN_OPT_ULONG(n, p, a, l, u, h, ...)                                                        \
    {                                                                                              \
        .kind = HN_OPT_K_ULONG, .name = (n), .value = HN_OPT_PTR(unsigned long, p), .arg = (a),    \
        .lo = (l), .hi = (u), .help = (h), __VA_ARGS__                                             \
    }
/* a number: any, in [lo, hi], > 0 or >= 0 */
#define HN_OPT_DOUBLE(n, p, a, h, ...)                                                             \
    {                                                                                              \
        .kind = HN_OPT_K_DOUBLE, .name = (n), .value = HN_OPT_PTR(double, p), .arg = (a),          \
        .lo = -INFINITY, .hi = INFINITY, .help = (h), __VA_ARGS__                                  \
    }
#define HN_OPT_DOUBLE_IN(n, p, a, l, u, h, ...)                                                    \
    {                                                                                              \
        .kind = HN_OPT_K_DOUBLE, .name = (n), .value = HN_OPT_PTR(double, p), .arg = (a),          \
        .lo = (l), .hi = (u), .help = (h), __VA_ARGS__                                             \
    }
#define HN_OPT_POSITIVE(n, p, a, h, ...)                                                           \
    {                                                                                              \
        .kind = HN_OPT_K_DOUBLE, .name = (n), .value = HN_OPT_PTR(double, p), .arg = (a), .lo = 0, \
        .lo_open = 1, .hi = INFINITY, .help = (h), __VA_ARGS__                                     \
    }
#define HN_OPT_NONNEGATIVE(n, p, a, h, ...)                                                        \
    {                                                                                              \
        .kind = HN_OPT_K_DOUBLE, .name = (n), .value = HN_OPT_PTR(double, p), .arg = (a), .lo = 0, \
        .hi = INFINITY, .help = (h), __VA_ARGS__                                                   \
    }
/* one of the NULL-terminated names c; *p = v[k] (v NULL: k). A name whose
 * value an earlier name has is an alias: accepted, not listed. */
#define HN_OPT_CHOICE(n, p, a, c, v, h, ...)                                                       \
    {                                                                                              \
        .kind = HN_OPT_K_CHOICE, .name = (n), .value = HN_OPT_PTR(int, p), .arg = (a),             \
        .choices = (c), .choice_values = (v), .help = (h), __VA_ARGS__                             \
    }
/* repeatable: list[(*cnt)++] = value, at most m */
#define HN_OPT_STRINGS(n, list, cnt, m, a, h, ...)                                                 \
    {                                                                                              \
        .kind = HN_OPT_K_STRINGS, .name = (n), .value = HN_OPT_PTR(const char *, list),            \
        .count = (cnt), .max = (m), .arg = (a), .help = (h), __VA_ARGS__                           \
    }
#define HN_OPT_INTS(n, list, cnt, m, a, l, u, h, ...)                                              \
    {                                                                                              \
        .kind = HN_OPT_K_INTS, .name = (n), .value = HN_OPT_PTR(int, list), .count = (cnt),        \
        .max = (m), .arg = (a), .lo = (l), .hi = (u), .help = (h), __VA_ARGS__                     \
    }
/* one value, a comma-separated list of 1..m numbers */
#define HN_OPT_DOUBLE_LIST(n, list, cnt, m, a, l, lopen, u, h, ...)                                \
    {                                                                                              \
        .kind = HN_OPT_K_DOUBLE_LIST, .name = (n), .value = HN_OPT_PTR(double, list),              \
        .count = (cnt), .max = (m), .arg = (a), .lo = (l), .lo_open = (lopen), .hi = (u),          \
        .help = (h), __VA_ARGS__                                                                   \
    }
#define HN_OPT_INT_LIST(n, list, cnt, m, a, l, u, h, ...)                                          \
    {                                                                                              \
        .kind = HN_OPT_K_INT_LIST, .name = (n), .value = HN_OPT_PTR(int, list), .count = (cnt),    \
        .max = (m), .arg = (a), .lo = (l), .hi = (u), .help = (h), __VA_ARGS__                     \
    }
/* the value read by fn into dst (any type: fn knows it); e: what is expected */
#define HN_OPT_CALLBACK(n, dst, fn, a, e, h, ...)                                                  \
    {                                                                                              \
        .kind = HN_OPT_K_CALLBACK, .name = (n), .value = (dst), .parse = (fn), .arg = (a),         \
        .expect = (e), .help = (h), __VA_ARGS__                                                    \
    }
#define HN_OPT_CALLBACK_REPEAT(n, dst, fn, a, e, h, ...)                                           \
    {                                                                                              \
        .kind = HN_OPT_K_CALLBACK, .name = (n), .value = (dst), .parse = (fn), .arg = (a),         \
        .expect = (e), .repeatable = 1, .help = (h), __VA_ARGS__                                   \
    }
/* arguments, in order: one (a placeholder such as "MODEL.yaml"), or min..max */
#define HN_OPT_OPERAND(p, a, h, ...)                                                               \
    {                                                                                              \
        .kind = HN_OPT_K_OPERAND, .value = HN_OPT_PTR(const char *, p), .arg = (a), .help = (h),   \
        __VA_ARGS__                                                                                \
    }
#define HN_OPT_OPERANDS(list, cnt, mn, mx, a, h, ...)                                              \
    {                                                                                              \
        .kind = HN_OPT_K_OPERANDS, .value = HN_OPT_PTR(const char *, list), .count = (cnt),        \
        .min = (mn), .max = (mx), .arg = (a), .help = (h), __VA_ARGS__                             \
    }

#endif
