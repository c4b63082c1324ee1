/*
 * loadcase.c - loading a load case file (docs/model.md §6-§7): the input motion, the
 * sled's initial velocity along its rails, the rail angle, the posture and
 * damping rules. Same discipline as the model file: unknown keys, duplicate
 * keys, wrong types and out-of-range values are errors naming file:line:
 * field. Paths resolve relative to the load case file.
 *
 * corridor_scaling says how the corridors relate to the size of the
 * specimens they were measured on (docs/corridors.md): as published, scaled
 * (with the factors and both anthropometries) or unknown, always with the
 * evidence.
 */
#include "model/internal.h"
#include "io/yamltree.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static hn_status path_field(hn_yaml *y, const yaml_node_t *n, const char *field, const char *base,
                            char *out, size_t len)
{
    char rel[PATH_MAX];
    HN_TRY(hn_yaml_string(y, n, field, rel, sizeof rel));
    if (hn_path_resolve(out, len, base, rel) != 0)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: %s: the path resolved beside the load case is longer than %zu "
                        "bytes",
                        y->path, hn_yaml_line(n), field, len - 1);
    return HN_OK;
}

/* One of two words, e.g. posture: settle|neutral. */
static hn_status choice(hn_yaml *y, const yaml_node_t *n, const char *field, const char *a,
                        const char *b, int *v)
{
    char word[HN_NAME_LEN];
    HN_TRY(hn_yaml_string(y, n, field, word, sizeof word));
    if (strcmp(word, a) == 0)
        *v = 0;
    else if (strcmp(word, b) == 0)
        *v = 1;
    else
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: expected '%s' or '%s', got '%s'", y->path,
                        hn_yaml_line(n), field, a, b, word);
    return HN_OK;
}

/* A factor of corridor_scaling.factors: a finite number > 0. */
static hn_status scaling_factor(hn_yaml *y, const yaml_node_t *map, const char *key, int required,
                                double *v)
{
    char field[64];
    snprintf(field, sizeof field, "corridor_scaling.factors.%s", key);
    yaml_node_t *n = hn_yaml_get(y, map, key, NULL);
    if (!n) {
        if (required)
            return hn_error(HN_ERR_INVALID, "%s:%d: %s: missing (a scaled set names its factor)",
                            y->path, hn_yaml_line(map), field);
        return HN_OK;
    }
    HN_TRY(hn_yaml_number(y, n, field, v));
    if (!(*v > 0.0 && *v < 100.0))
        return hn_error(HN_ERR_INVALID, "%s:%d: %s: expected a factor in (0, 100), got %g", y->path,
                        hn_yaml_line(n), field, *v);
    return HN_OK;
}

/* corridor_scaling: {status, evidence, and for status scaled: factors {time, length
 * [, mass]}, from, to}. */
static hn_status scaling(hn_yaml *y, const yaml_node_t *n, hn_loadcase *lc)
{
    static const char *const keys[] = {"status", "evidence",     "factors", "from",
                                       "to",     "derived_from", NULL};
    static const char *const fkeys[] = {"time", "length", "mass", NULL};
    static const char *const status[] = {"as_published", "scaled", "unknown"};
    HN_TRY(hn_yaml_mapping(y, n, "corridor_scaling", keys));
    yaml_node_t *v;
    HN_TRY(hn_yaml_require(y, n, "corridor_scaling", "status", &v, NULL));
    HN_TRY(hn_yaml_string(y, v, "corridor_scaling.status", lc->scaling.status,
                          sizeof lc->scaling.status));
    int k = 0;
    while (k < 3 && strcmp(lc->scaling.status, status[k]))
        k++;
    if (k == 3)
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: corridor_scaling.status: expected 'as_published', 'scaled' or "
                        "'unknown', got '%s'",
                        y->path, hn_yaml_line(v), lc->scaling.status);
    HN_TRY(hn_yaml_require(y, n, "corridor_scaling", "evidence", &v, NULL));
    HN_TRY(hn_yaml_string(y, v, "corridor_scaling.evidence", lc->scaling.evidence,
                          sizeof lc->scaling.evidence));
    int scaled = k == 1;
    static const char *const only[] = {"factors", "from", "to", "derived_from"};
    for (int j = 0; j < 4; j++) {
        int line = 0;
        yaml_node_t *f = hn_yaml_get(y, n, only[j], &line);
        if (!scaled && f)
            return hn_error(HN_ERR_INVALID,
                            "%s:%d: corridor_scaling.%s: only a scaled set (status: scaled) has it",
                            y->path, line, only[j]);
        if (scaled && !f && j < 3) /* derived_from is optional */
            return hn_error(HN_ERR_INVALID,
                            "%s:%d: corridor_scaling.%s: missing (status scaled needs factors, "
                            "from and to)",
                            y->path, hn_yaml_line(n), only[j]);
    }
    if (!scaled)
        return HN_OK;
    HN_TRY(hn_yaml_string(y, hn_yaml_get(y, n, "from", NULL), "corridor_scaling.from",
                          lc->scaling.from, sizeof lc->scaling.from));
    HN_TRY(hn_yaml_string(y, hn_yaml_get(y, n, "to", NULL), "corridor_scaling.to", lc->scaling.to,
                          sizeof lc->scaling.to));
    yaml_node_t *d = hn_yaml_get(y, n, "derived_from", NULL);
    if (d)
        HN_TRY(hn_yaml_string(y, d, "corridor_scaling.derived_from", lc->scaling.derived_from,
                              sizeof lc->scaling.derived_from));
    yaml_node_t *f = hn_yaml_get(y, n, "factors", NULL);
    HN_TRY(hn_yaml_mapping(y, f, "corridor_scaling.factors", fkeys));
    HN_TRY(scaling_factor(y, f, "time", 1, &lc->scaling.time));
    HN_TRY(scaling_factor(y, f, "length", 1, &lc->scaling.length));
    return scaling_factor(y, f, "mass", 0, &lc->scaling.mass);
}

static hn_status load(hn_yaml *y, hn_loadcase *lc)
{
    static const char *const keys[] = {"name",
                                       "description",
                                       "input",
                                       "sled_initial_velocity_kmh",
                                       "rail_angle_deg",
                                       "posture",
                                       "damping",
                                       "corridors",
                                       "corridor_source",
                                       "synthetic",
                                       "corridor_scaling",
                                       "control",
                                       NULL};
    yaml_node_t *root = hn_yaml_root(y), *n;
    HN_TRY(hn_yaml_mapping(y, root, "", keys));

    HN_TRY(hn_yaml_require(y, root, "", "name", &n, NULL));
    HN_TRY(hn_yaml_string(y, n, "name", lc->name, sizeof lc->name));
    if ((n = hn_yaml_get(y, root, "description", NULL)))
        HN_TRY(hn_yaml_string(y, n, "description", lc->description, sizeof lc->description));

    HN_TRY(hn_yaml_require(y, root, "", "input", &n, NULL));
    HN_TRY(path_field(y, n, "input", lc->path, lc->input_path, sizeof lc->input_path));
    if ((n = hn_yaml_get(y, root, "corridors", NULL)))
        HN_TRY(
            path_field(y, n, "corridors", lc->path, lc->corridors_path, sizeof lc->corridors_path));
    if ((n = hn_yaml_get(y, root, "corridor_source", NULL))) {
        if (!lc->corridors_path[0])
            return hn_error(HN_ERR_INVALID, "%s:%d: corridor_source: needs a corridors file",
                            y->path, hn_yaml_line(n));
        HN_TRY(hn_yaml_string(y, n, "corridor_source", lc->corridor_source,
                              sizeof lc->corridor_source));
    }
    lc->scaling.time = lc->scaling.length = lc->scaling.mass = NAN;
    if ((n = hn_yaml_get(y, root, "corridor_scaling", NULL))) {
        if (!lc->corridors_path[0])
            return hn_error(HN_ERR_INVALID, "%s:%d: corridor_scaling: needs a corridors file",
                            y->path, hn_yaml_line(n));
        HN_TRY(scaling(y, n, lc));
    }

    double v;
    HN_TRY(hn_yaml_require(y, root, "", "sled_initial_velocity_kmh", &n, NULL));
    HN_TRY(hn_yaml_number(y, n, "sled_initial_velocity_kmh", &v));
    if (!(v >= 0.0 && v <= 100.0))
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: sled_initial_velocity_kmh: expected a speed in [0, 100] km/h "
                        "(rearward along the rails), got %g",
                        y->path, hn_yaml_line(n), v);
    lc->initial_speed_mps = v / 3.6;

    HN_TRY(hn_yaml_require(y, root, "", "rail_angle_deg", &n, NULL));
    HN_TRY(hn_yaml_number(y, n, "rail_angle_deg", &v));
    if (!(v >= 0.0 && v <= 45.0))
        return hn_error(HN_ERR_INVALID,
                        "%s:%d: rail_angle_deg: expected an angle in [0, 45] deg (the rails fall "
                        "toward the rear), got %g",
                        y->path, hn_yaml_line(n), v);
    lc->rail_angle_rad = v * HN_DEG;

    int w;
    HN_TRY(hn_yaml_require(y, root, "", "posture", &n, NULL));
    HN_TRY(choice(y, n, "posture", "settle", "neutral", &w));
    lc->posture = w ? HN_POSTURE_NEUTRAL : HN_POSTURE_SETTLE;
    HN_TRY(hn_yaml_require(y, root, "", "damping", &n, NULL));
    HN_TRY(choice(y, n, "damping", "case", "passive", &w));
    lc->damping = w ? HN_DAMPING_PASSIVE : HN_DAMPING_CASE;

    lc->control = HN_CONTROL_DEFAULT; /* docs/model.md §17: the model file's */
    if ((n = hn_yaml_get(y, root, "control", NULL))) {
        char word[HN_NAME_LEN];
        hn_control_mode mode;
        HN_TRY(hn_yaml_string(y, n, "control", word, sizeof word));
        if (hn_control_mode_parse(word, &mode) != HN_OK)
            return hn_error(HN_ERR_INVALID,
                            "%s:%d: control: unknown control mode '%s' (expected none, posture "
                            "or posture+reflex)",
                            y->path, hn_yaml_line(n), word);
        lc->control = mode;
    }
    lc->synthetic = 0;
    if ((n = hn_yaml_get(y, root, "synthetic", NULL)))
        HN_TRY(hn_yaml_bool(y, n, "synthetic", &lc->synthetic));
    return HN_OK;
}

hn_status hn_loadcase_load(const char *path, hn_loadcase **out)
{
    if (!out)
        return hn_error(HN_ERR_ARG, "hn_loadcase_load: out is NULL");
    *out = NULL;
    if (!path)
        return hn_error(HN_ERR_ARG, "hn_loadcase_load: path is NULL");
    hn_loadcase *lc = calloc(1, sizeof *lc);
    hn_yaml *y = calloc(1, sizeof *y);
    if (!lc || !y) {
        free(lc);
        free(y);
        return hn_error(HN_ERR_NOMEM, "%s: out of memory", path);
    }
    snprintf(lc->path, sizeof lc->path, "%s", path);
    hn_status st = hn_yaml_open(y, path);
    if (st == HN_OK)
        st = load(y, lc);
    hn_yaml_close(y);
    free(y);
    if (st != HN_OK) {
        free(lc);
        return st;
    }
    hn_error_clear();
    *out = lc;
    return HN_OK;
}

void hn_loadcase_free(hn_loadcase *lc) { free(lc); }

const char *hn_loadcase_name(const hn_loadcase *lc) { return lc ? lc->name : NULL; }
const char *hn_loadcase_input_path(const hn_loadcase *lc) { return lc ? lc->input_path : NULL; }

const char *hn_loadcase_corridors_path(const hn_loadcase *lc)
{
    return lc && lc->corridors_path[0] ? lc->corridors_path : NULL;
}

const char *hn_loadcase_corridor_source(const hn_loadcase *lc)
{
    return lc && lc->corridor_source[0] ? lc->corridor_source : NULL;
}

const char *hn_loadcase_path(const hn_loadcase *lc) { return lc ? lc->path : NULL; }
int hn_loadcase_is_synthetic(const hn_loadcase *lc) { return lc ? lc->synthetic : 0; }

const char *hn_loadcase_corridor_scaling(const hn_loadcase *lc)
{
    return lc && lc->scaling.status[0] ? lc->scaling.status : NULL;
}

const char *hn_loadcase_corridor_scaling_text(const hn_loadcase *lc, const char *field)
{
    if (!lc || !field || !lc->scaling.status[0])
        return NULL;
    const char *v = !strcmp(field, "evidence")     ? lc->scaling.evidence
                  : !strcmp(field, "from")         ? lc->scaling.from
                  : !strcmp(field, "to")           ? lc->scaling.to
                  : !strcmp(field, "derived_from") ? lc->scaling.derived_from
                                                   : NULL;
    return v && v[0] ? v : NULL;
}

double hn_loadcase_corridor_scaling_factor(const hn_loadcase *lc, const char *quantity)
{
    if (!lc || !quantity)
        return NAN;
    if (!strcmp(quantity, "time"))
        return lc->scaling.time;
    if (!strcmp(quantity, "length"))
        return lc->scaling.length;
    if (!strcmp(quantity, "mass"))
        return lc->scaling.mass;
    return NAN;
}

hn_control_mode hn_loadcase_control(const hn_loadcase *lc)
{
    return lc ? (hn_control_mode)lc->control : HN_CONTROL_DEFAULT;
}

int hn_loadcase_passive_damping(const hn_loadcase *lc)
{
    return lc && lc->damping == HN_DAMPING_PASSIVE;
}
