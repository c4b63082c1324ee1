/* testutil.h - small helpers shared by the cmocka test programs. */
#ifndef HN_TESTUTIL_H
#define HN_TESTUTIL_H

#include <stddef.h>
#include <stdarg.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "headneck.h"

/* Run a shell command (stdout and stderr captured together into out);
 * returns its exit status (or -1 if it could not run or was killed). */
int hn_test_run(char *out, size_t outlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* A fresh temporary directory (removed by hn_test_rmdir). */
void hn_test_mkdtemp(char *dir, size_t len);
void hn_test_rmdir(const char *dir);
/* Write text to a file; fails the test on error. */
void hn_test_write(const char *path, const char *text);
/* Write file from to file to with the first find replaced by repl; fails
 * the test if from has no find. */
void hn_test_write_edited(const char *from, const char *to, const char *find, const char *repl);
/* The scratch folder of a test program: made by hn_test_dir_setup and
 * removed by hn_test_dir_teardown, the cmocka fixtures (group or per test). */
extern char hn_test_dir[256];
int hn_test_dir_setup(void **state);
int hn_test_dir_teardown(void **state);
/* The page count poppler's pdfinfo reports; fails the test if pdfinfo
 * cannot read the file. */
int hn_test_pdf_pages(const char *pdf);
/* A whole file as a malloc'ed, NUL-terminated string; fails the test if it
 * cannot be read. */
char *hn_test_slurp(const char *path);
/* Like hn_test_slurp but NULL (no failure) if the file cannot be read. */
char *hn_test_read_text(const char *path);
/* The pages' text (pdftotext into PDF.txt), whitespace runs collapsed to one
 * blank, trailing empty pages dropped; *n pages (at most 512), each malloc'ed.
 * Fails the test if pdftotext fails. hn_test_free_texts frees them. */
char **hn_test_pdf_page_texts(const char *pdf, int *n);
void hn_test_free_texts(char **page, int n);
/* Width and height from a PNG's IHDR chunk; fails the test on a missing or
 * non-PNG file. */
void hn_test_png_size(const char *path, int *w, int *h);
/* The page number of the PNG NAME.png in the text of a report's index.txt
 * (lines "PAGE\tNAME.png\t..."), or 0 if it is not listed. */
int hn_test_page_of(const char *index, const char *name);
/* A model file loaded for a test fixture; NULL (the library's error printed)
 * if it does not load. */
hn_model *hn_test_load_model(const char *path);
/* A model file, its default load case and that load case's input, for a
 * fixture; 0, or -1 with the library's error printed (hn_test_free_case
 * frees whatever was loaded). */
int hn_test_load_default_case(const char *model_path, hn_model **model, hn_loadcase **loadcase,
                              hn_input **input);
void hn_test_free_case(hn_model *model, hn_loadcase *loadcase, hn_input *input);
/* A hand-built model of one body (the "head", mass kg, pitch inertia Icg
 * kg·m² about its CG) hanging from a pin at T1's origin, CG L m below it, on
 * a linear spring k_lin N·m/rad without stops; gravity 9.81 m/s², one case
 * (number 1, 0.1 rad flexion at the start, constant damping c_const
 * N·m·s/rad). The caller's m needs model/internal.h; hn_test_one_body_free
 * frees its curves. */
void hn_test_one_body_model(hn_model *m, double mass, double L, double Icg, double k_lin,
                            double c_const);
void hn_test_one_body_free(hn_model *m);
/* 1 if the path exists. */
int hn_test_exists(const char *path);
/* Number of entries in a directory (0 if none or missing). */
int hn_test_dir_count(const char *dir);
/* Every entry under dir, hidden ones too, one line each in name order: its
 * relative name and, for a file, the MD5 of its bytes; malloc'ed. Two equal
 * listings are the same folder byte for byte. Fails the test if it cannot
 * list. */
char *hn_test_tree(const char *dir);

#define assert_near(a, b, tol)                                                                     \
    assert_true(fabs((double)(a) - (double)(b)) <= (tol) ||                                        \
                (print_message("  |%.12g - %.12g| = %.3g > %.3g\n", (double)(a), (double)(b),      \
                               fabs((double)(a) - (double)(b)), (double)(tol)),                    \
                 0))

#endif
