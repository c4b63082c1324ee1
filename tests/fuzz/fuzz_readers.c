/*
 * fuzz_readers.c - one harness per reader (fuzz.h): model and load-case
 * files (YAML), inputs, corridors in all three forms, CSV tables, LS-DYNA
 * curves, digitised curves, ISO-MME tests, seat files with their head
 * restraint block, and pulses (YAML or a sled acceleration CSV).
 */
#include "fuzz.h"
#include "assess/corridor.h"
#include "headneck.h"
#include "io/csv.h"
#include "io/isomme.h"
#include "io/lsdyna_curve.h"
#include "io/digitised.h"
#include "model/pulse.h"
#include "model/restraint.h"
#include "model/seat.h"
#include "numerics/spline.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

int hn_fuzz_model(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("model.yaml", data, size);
    hn_model *m = NULL;
    if (p && hn_model_load(p, &m) == HN_OK) {
        /* a model that loads must answer its accessors */
        for (int i = 0; i < hn_model_case_count(m); i++)
            hn_force_damping(m, hn_model_case_number(m, i), 0, 1.0, 0.1);
        hn_force_spring_torque(m, 0.65, 0.2);
        hn_model_free(m);
    }
    return 0;
}

int hn_fuzz_loadcase(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("loadcase.yaml", data, size);
    hn_loadcase *lc = NULL;
    if (p && hn_loadcase_load(p, &lc) == HN_OK)
        hn_loadcase_free(lc);
    return 0;
}

int hn_fuzz_input(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("input.csv", data, size);
    hn_input *in = NULL;
    if (p && hn_input_load(p, &in) == HN_OK) {
        hn_input_sample s;
        for (size_t i = 0; i < hn_input_sample_count(in); i++)
            hn_input_sample_get(in, i, &s);
        hn_input_free(in);
    }
    return 0;
}

int hn_fuzz_corridor(const uint8_t *data, size_t size)
{
    /* the first byte picks a polygon file's source: none, Stemper or Humm */
    const char *source = size && data[0] % 3 == 1 ? "Stemper"
                       : size && data[0] % 3 == 2 ? "Humm"
                                                  : NULL;
    const char *p = hn_fuzz_file("corridors.csv", data + (size > 0), size - (size > 0));
    hn_corridor_set cs;
    if (p && hn_corridor_set_load(p, source, &cs) == HN_OK) {
        double lo[64], hi[64];
        for (int k = 0; k < cs.n; k++)
            hn_corridor_resample(&cs, &cs.c[k], 1.0, 64, lo, hi);
        hn_corridor_set_free(&cs);
    }
    return 0;
}

int hn_fuzz_table(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("table.csv", data, size);
    hn_table t;
    if (p && hn_table_read(p, &t) == HN_OK) {
        if (t.ncol > 0)
            hn_table_check_increasing(&t, t.names[0]);
        hn_table_free(&t);
    }
    return 0;
}

int hn_fuzz_lsdyna(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("curve.k", data, size);
    hn_lsdyna_curve c;
    if (p && hn_lsdyna_curve_read(p, 0, &c) == HN_OK) {
        const char *out = hn_fuzz_file("curve_input.csv", NULL, 0);
        if (out)
            hn_lsdyna_curve_write_input(&c, out, HN_CURVE_T1_AX, 1000.0, "fuzz", NULL);
        hn_lsdyna_curve_free(&c);
    }
    return 0;
}

int hn_fuzz_digitised(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("digitised.csv", data, size);
    hn_digitised d;
    if (p && hn_digitised_read(p, &d) == HN_OK) {
        double out[32];
        hn_points_resample(&(hn_points){d.path, d.x, d.y, d.n}, 0.5, 32, 2, 60, 1e-3, 1.0, out);
        hn_digitised_free(&d);
    }
    return 0;
}

/* A test that reads becomes an input as import-mme makes it: its one
 * channel as T1 x, and (by the channel's sample count) as the sled and T1
 * z channels and as T1's angular acceleration or velocity, or those absent,
 * with or without a body-fixed sensor. */
static void fuzz_import(const hn_mme_test *t)
{
    if (t->nchan < 1)
        return;
    const hn_mme_channel *c = &t->chan[0];
    unsigned pick = (unsigned)(c->n % 32);
    hn_mme_import o = {.g = HN_MME_G, .angle_deg = 10, .made_by = "fuzz"};
    o.chan[HN_MME_T1_AX] = c;
    o.chan[HN_MME_SLED] = pick & 1 ? c : NULL;
    o.chan[HN_MME_T1_AZ] = pick & 2 ? c : NULL;
    o.chan[HN_MME_T1_ANGULAR] = pick & 4 ? c : NULL;
    o.body_fixed = (pick & 8) != 0;
    o.angular_rate = (pick & 16) != 0;
    hn_mme_input in;
    if (hn_mme_input_make(&o, t->path, &in) == HN_OK) {
        const char *out = hn_fuzz_file("input.csv", NULL, 0);
        if (out)
            hn_mme_input_write(&in, t, &o, out);
        hn_mme_input_free(&in);
    }
}

/* An ISO-MME test: the bytes are the test file, a channel list and one
 * channel file, separated by the byte 0x1E (record separator). The test,
 * if it reads, is imported as an input (fuzz_import). */
int hn_fuzz_isomme(const uint8_t *data, size_t size)
{
    const uint8_t *part[3] = {data, NULL, NULL};
    size_t len[3] = {size, 0, 0};
    for (int k = 1; k < 3; k++) {
        const uint8_t *sep = memchr(part[k - 1], 0x1E, len[k - 1]);
        if (!sep)
            break;
        part[k] = sep + 1;
        len[k] = len[k - 1] - (size_t)(part[k] - part[k - 1]);
        len[k - 1] = (size_t)(sep - part[k - 1]);
    }
    static char mme[PATH_MAX]; /* hn_fuzz_file's path (as long), which its next call reuses */
    if (!hn_fuzz_file("Channel/T.chn", part[1], len[1]) ||
        !hn_fuzz_file("Channel/T.001", part[2], len[2]))
        return 0;
    const char *p = hn_fuzz_file("T.mme", part[0], len[0]);
    if (!p)
        return 0;
    snprintf(mme, sizeof mme, "%s", p);
    hn_mme_test *t = NULL;
    if (hn_mme_read(mme, &t) == HN_OK) {
        fuzz_import(t);
        hn_mme_free(t);
    }
    return 0;
}

int hn_fuzz_seat(const uint8_t *data, size_t size)
{
    const char *p = hn_fuzz_file("seat.yaml", data, size);
    hn_seat seat;
    if (p && hn_seat_load(p, &seat) == HN_OK) {
        /* a seat that loads must answer its force laws */
        hn_seat_foam_force(&seat.cushion, 1.0, 0.01, 0.1);
        hn_seat_foam_penetration(&seat.back, 0.5, 100.0);
        hn_head_restraint hr;
        if (seat.has_head_restraint && hn_head_restraint_load(p, &hr) == HN_OK)
            hn_head_restraint_backset_m(&hr);
    }
    return 0;
}

int hn_fuzz_pulse(const uint8_t *data, size_t size)
{
    /* the first byte picks the reader: even a pulse file (YAML), odd a
     * sled acceleration CSV */
    int csv = size && data[0] % 2;
    const char *p =
        hn_fuzz_file(csv ? "pulse.csv" : "pulse.yaml", data + (size > 0), size - (size > 0));
    hn_pulse pu;
    if (p && (csv ? hn_pulse_from_csv(p, &pu) : hn_pulse_load(p, &pu)) == HN_OK) {
        double end = hn_pulse_end(&pu), a, v, x;
        for (int k = 0; k <= 16; k++)
            hn_pulse_eval(&pu, end * k / 16.0, &a, &v, &x);
        hn_pulse_check(&pu, 0.3);
        hn_pulse_free(&pu);
    }
    return 0;
}
