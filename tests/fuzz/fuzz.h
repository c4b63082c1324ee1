/*
 * fuzz.h - the readers' fuzz harnesses (tests/fuzz/fuzz_*.c). Each reader
 * takes a file, so a harness writes the input to a file of its own and
 * reads it back; it must never crash, leak or read out of bounds, whatever
 * the bytes. Built as libFuzzer programs with -DHN_FUZZ=ON (clang;
 * scripts/fuzz.sh), and replayed over the committed corpus by the normal
 * suite (tests/test_fuzz_corpus.c) with any compiler.
 */
#ifndef HN_FUZZ_H
#define HN_FUZZ_H

#include <stddef.h>
#include <stdint.h>

/* Each returns 0 (libFuzzer's convention). */
int hn_fuzz_model(const uint8_t *data, size_t size);
int hn_fuzz_loadcase(const uint8_t *data, size_t size);
int hn_fuzz_input(const uint8_t *data, size_t size);
int hn_fuzz_corridor(const uint8_t *data, size_t size);
int hn_fuzz_lsdyna(const uint8_t *data, size_t size);
int hn_fuzz_table(const uint8_t *data, size_t size);
int hn_fuzz_digitised(const uint8_t *data, size_t size);
int hn_fuzz_isomme(const uint8_t *data, size_t size);
int hn_fuzz_seat(const uint8_t *data, size_t size);
int hn_fuzz_pulse(const uint8_t *data, size_t size);

/* Write data to this process's scratch file named `name` (under $TMPDIR or
 * /tmp) and return its path (static storage), or NULL. */
const char *hn_fuzz_file(const char *name, const uint8_t *data, size_t size);

#endif
