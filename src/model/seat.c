/*
 * seat.c - the seat file and the seat's force laws (seat.h, docs/model.md
 * §19). The reader follows the model file's discipline: unknown, duplicate
 * and missing keys, wrong types, values out of range and numbers without a
 * provenance tag are errors naming file:line: field.
 */
#include "model/seat.h"
#include "io/yamltree.h"
#include "model/contact.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* One number of the file: section.key, its SI factor, its bounds (in the
 * file's unit) and where it goes. */
typedef struct seat_field {
    const char *section, *key;
    double si, lo, hi;
    size_t offset;
} seat_field;

#define F(sec, key, si, lo, hi, member)                                                            \
    {                                                                                              \
        sec, key, si, lo, hi, offsetof(hn_seat, member)                                            \
    }
#define FOAM(sec, surf)                                                                            \
    F(sec, "stiffness_N_per_m_pow_n", 1.0, 1.0, 1e9, surf.k),                                      \
        F(sec, "exponent", 1.0, 1.0, 3.0, surf.exponent),                                          \
        F(sec, "damping_s_per_m", 1.0, 0.0, 10.0, surf.damping_s_m),                               \
        F(sec, "friction", 1.0, 0.0, 2.0, surf.friction),                                          \
        F(sec, "stick_stiffness_N_per_m", 1.0, 1.0, 1e8, surf.stick_N_m),                          \
        F(sec, "stick_time_ms", 1e-3, 0.0, 100.0, surf.stick_time_s),                              \
        F(sec, "length_mm", 1e-3, 50.0, 1500.0, surf.length_m)

static const seat_field fields[] = {
    F("geometry", "bight_height_mm", 1e-3, 0.0, 1500.0, bight_height_m),
    F("geometry", "cushion_angle_deg", HN_DEG, -10.0, 40.0, cushion_angle_rad),
    F("geometry", "recline_deg", HN_DEG, -10.0, 60.0, recline_rad),
    F("geometry", "recliner_x_mm", 1e-3, -500.0, 500.0, recliner_x_m),
    F("geometry", "recliner_z_mm", 1e-3, -500.0, 500.0, recliner_z_m),
    FOAM("cushion", cushion),
    FOAM("seatback", back),
    F("seatback", "mass_kg", 1.0, 0.1, 100.0, seatback_mass_kg),
    F("seatback", "inertia_kgm2", 1.0, 1e-3, 100.0, seatback_inertia_kgm2),
    F("seatback", "cg_mm", 1e-3, 0.0, 1500.0, seatback_cg_m),
    F("recliner", "stiffness_Nm_per_deg", 1.0 / HN_DEG, HN_SEAT_RECLINER_MIN_NM_PER_DEG,
      HN_SEAT_RECLINER_MAX_NM_PER_DEG, recliner_k_Nm_rad),
    F("recliner", "damping_Nms_per_rad", 1.0, 0.0, 1e5, recliner_c_Nms_rad),
    F("belt", "stiffness_N_per_m", 1.0, 1.0, 1e7, belt_k_N_m),
    F("belt", "pretension_N", 1.0, 0.0, 1000.0, belt_pretension_N),
    F("belt", "anchor_x_mm", 1e-3, -1000.0, 1000.0, belt_anchor_x_m),
    F("belt", "anchor_z_mm", 1e-3, -1000.0, 1000.0, belt_anchor_z_m),
};
#define NFIELDS (sizeof fields / sizeof fields[0])

/* The keys a section allows: its fields' and, for the belt, its type. */
static int section_keys(const char *section, const char **keys, int max)
{
    int n = 0;
    if (strcmp(section, "belt") == 0 && n < max - 1)
        keys[n++] = "type";
    for (size_t i = 0; i < NFIELDS && n < max - 1; i++)
        if (strcmp(fields[i].section, section) == 0)
            keys[n++] = fields[i].key;
    keys[n] = NULL;
    return n;
}

/* One number: typed, in range, tagged; stored in SI. */
static hn_status read_field(hn_yaml *y, const yaml_node_t *map, const seat_field *f, hn_seat *s)
{
    char field[96], tag, source[200];
    snprintf(field, sizeof field, "%s.%s", f->section, f->key);
    yaml_node_t *n;
    int key_line;
    HN_TRY(hn_yaml_require(y, map, f->section, f->key, &n, &key_line));
    double v;
    HN_TRY(hn_yaml_number(y, n, field, &v));
    if (!(v >= f->lo && v <= f->hi))
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: expected a value in [%g, %g], got %g", y->path,
                        hn_yaml_line(n), field, f->lo, f->hi, v);
    if (!hn_yaml_tag(y, hn_yaml_line(n), &tag, source, sizeof source) || tag == 'C')
        return hn_error(
            HN_ERR_INVALID,
            "%s:%d: %s: expected a '# P', '# D' or '# E' provenance comment (published, "
            "derived, estimate, with its source) at the end of the line",
            y->path, hn_yaml_line(n), field);
    if (tag == 'E')
        s->n_estimated++;
    *(double *)((char *)s + f->offset) = v * f->si;
    return HN_OK;
}

static hn_status read_belt_type(hn_yaml *y, const yaml_node_t *map, hn_seat *s)
{
    yaml_node_t *n;
    char word[HN_NAME_LEN];
    HN_TRY(hn_yaml_require(y, map, "belt", "type", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "belt.type", word, sizeof word));
    if (strcmp(word, "lap") == 0)
        s->belt = HN_BELT_LAP;
    else if (strcmp(word, "none") == 0)
        s->belt = HN_BELT_NONE;
    else
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: belt.type: expected 'lap' or 'none' (a three-point belt is not "
                        "built yet), got '%s'",
                        y->path, hn_yaml_line(n), word);
    return HN_OK;
}

static hn_status read_sections(hn_yaml *y, const yaml_node_t *root, hn_seat *s)
{
    static const char *const sections[] = {"geometry", "cushion", "seatback", "recliner", "belt"};
    for (size_t k = 0; k < sizeof sections / sizeof sections[0]; k++) {
        const char *keys[24];
        section_keys(sections[k], keys, 24);
        yaml_node_t *map;
        HN_TRY(hn_yaml_require(y, root, "", sections[k], &map, NULL));
        HN_TRY(hn_yaml_mapping(y, map, sections[k], keys));
        if (strcmp(sections[k], "belt") == 0)
            HN_TRY(read_belt_type(y, map, s));
        for (size_t i = 0; i < NFIELDS; i++)
            if (strcmp(fields[i].section, sections[k]) == 0)
                HN_TRY(read_field(y, map, &fields[i], s));
    }
    return HN_OK;
}

static hn_status read_seat(hn_yaml *y, hn_seat *s)
{
    static const char *const top[] = {"name",    "description",    "geometry",
                                      "cushion", "seatback",       "recliner",
                                      "belt",    "head_restraint", NULL};
    yaml_node_t *root = hn_yaml_root(y), *n;
    HN_TRY(hn_yaml_mapping(y, root, "", top));
    HN_TRY(hn_yaml_require(y, root, "", "name", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "name", s->name, sizeof s->name));
    if ((n = hn_yaml_get(y, root, "description", NULL))) {
        char text[1024];
        HN_TRY(hn_yaml_string(y, n, "description", text, sizeof text));
    }
    HN_TRY(read_sections(y, root, s));
    int line;
    if ((n = hn_yaml_get(y, root, "head_restraint", &line))) {
        if (n->type != YAML_MAPPING_NODE)
            return hn_error(HN_ERR_INVALID, "%s:%d: head_restraint: expected a mapping", y->path,
                            line);
        s->has_head_restraint = 1;
        s->head_restraint_line = line;
    }
    return HN_OK;
}

hn_status hn_seat_load(const char *path, hn_seat *s)
{
    memset(s, 0, sizeof *s);
    if (!path)
        return hn_error(HN_ERR_ARG, "seat file: no path given");
    snprintf(s->path, sizeof s->path, "%s", path);
    hn_yaml y;
    HN_TRY(hn_yaml_open(&y, path));
    hn_status st = read_seat(&y, s);
    hn_yaml_close(&y);
    return st;
}

/* ---- force laws ----------------------------------------------------------- */

double hn_seat_foam_force(const hn_seat_foam *f, double share, double delta_m,
                          double delta_rate_mps)
{
    /* the head restraint's law (contact.h) without its hysteresis: Hunt-Crossley */
    const hn_foam_law law = {share * f->k, f->exponent, f->damping_s_m, 0.0, 1.0};
    return hn_foam_force(&law, delta_m, delta_rate_mps);
}

double hn_seat_foam_penetration(const hn_seat_foam *f, double share, double force_N)
{
    if (!(force_N > 0.0))
        return 0.0;
    return pow(force_N / (share * f->k), 1.0 / f->exponent);
}

double hn_seat_foam_friction(const hn_seat_foam *f, double share, double normal_N, double vt_mps,
                             double dt_s, double *stretch_m)
{
    double kt = share * f->stick_N_m, limit = f->friction * normal_N;
    if (!(normal_N > 0.0)) {
        *stretch_m = 0.0;
        return 0.0;
    }
    double e = *stretch_m + vt_mps * dt_s;
    double force = -kt * (e + f->stick_time_s * vt_mps);
    if (fabs(force) > limit) { /* slipping: the anchor follows, the spring holds μ·F */
        force = force > 0.0 ? limit : -limit;
        e = -force / kt;
    }
    *stretch_m = e;
    return force;
}

double hn_seat_belt_tension(const hn_seat *s, double length_m, double design_length_m)
{
    if (s->belt == HN_BELT_NONE)
        return 0.0;
    double T = s->belt_pretension_N + s->belt_k_N_m * (length_m - design_length_m);
    return T > 0.0 ? T : 0.0;
}
