/*
 * seat.h - the seat of the virtual seat test (docs/model.md §19): a seat
 * file (models/seats/NAME.yaml) and the seat's force laws as plain functions.
 *
 * Geometry, in the sled's sagittal plane with the host's axes (docs/model.md
 * §1's model frame M: x forward, z up, pitch about +y positive in flexion).
 * The seat's reference point is the bight B, where the cushion's surface
 * meets the seatback's, fixed to the sled at height bight_height above the
 * floor. The cushion's surface runs forward from B, rising at
 * cushion_angle; the seatback's runs up from B, leaning rearward by recline
 * from the vertical; the seatback turns about the recliner axis, a point
 * given relative to B, against a rotational spring-damper. Every number of a
 * seat file carries its tag (P, D or E with its source, docs/model.md §20).
 *
 * Force laws (docs/model.md §19.2):
 *  - foam, per contact point (a sphere of the body against a surface): the
 *    Hunt–Crossley law F = s·k·δⁿ·(1 + c·δ̇) for a penetration δ > 0, never
 *    pulling; k is the whole surface's: a rigid flat body pressing every one
 *    of the surface's N contact points equally deep feels k·δⁿ, so each point
 *    takes the share s = 1/N;
 *  - friction: a damped stick spring, -s·k_t·(e + τ·ė) (the whole
 *    surface's k_t shared the same way), whose anchor slides when its force
 *    exceeds μ·F;
 *  - the belt: a tension-only strap, T = max(0, T₀ + k·(L − L₀)), L₀ its
 *    length when the body was put in the seat.
 */
#ifndef HN_SEAT_H
#define HN_SEAT_H

/* The recliner's stiffness a seat file may give, N·m/deg (seat-study's
 * seatback_stiffness_scale keeps its product within them too). */
#define HN_SEAT_RECLINER_MIN_NM_PER_DEG 1.0
#define HN_SEAT_RECLINER_MAX_NM_PER_DEG 1e5

#include "base/base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A foam surface: the cushion or the seatback. */
typedef struct hn_seat_foam {
    double k;            /* N/mⁿ: the whole surface (see above) */
    double exponent;     /* n, 1 .. 3 */
    double damping_s_m;  /* c (s/m) */
    double friction;     /* μ */
    double stick_N_m;    /* k_t, N/m, the whole surface */
    double stick_time_s; /* τ: the stick spring's damping, F = -s·k_t·(e + τ·ė) */
    double length_m;     /* the surface's extent from the bight */
} hn_seat_foam;

typedef enum hn_belt_kind { HN_BELT_NONE = 0, HN_BELT_LAP = 1 } hn_belt_kind;

typedef struct hn_seat {
    char path[PATH_MAX];
    char name[HN_NAME_LEN];
    double bight_height_m;             /* B above the floor */
    double cushion_angle_rad;          /* the cushion's surface, rising forward */
    double recline_rad;                /* the seatback's surface from the vertical, rearward */
    double recliner_x_m, recliner_z_m; /* the recliner axis relative to B (sled axes) */
    hn_seat_foam cushion, back;
    double recliner_k_Nm_rad, recliner_c_Nms_rad;   /* k within the bounds below */
    double seatback_mass_kg, seatback_inertia_kgm2; /* about its centre of mass */
    double seatback_cg_m; /* the CG's distance from B up the seatback's surface line */
    hn_belt_kind belt;
    double belt_k_N_m;                       /* both sides together */
    double belt_pretension_N;                /* both sides together */
    double belt_anchor_x_m, belt_anchor_z_m; /* relative to B (sled axes) */
    int has_head_restraint; /* the file has a head_restraint: block (read elsewhere) */
    int head_restraint_line;
    int n_estimated; /* numbers tagged E */
} hn_seat;

/* Read a seat file. Unknown, duplicate or missing keys, wrong types, values
 * out of range and numbers without a P/D/E tag are HN_ERR_INVALID naming
 * file:line: field and what was expected. The head_restraint: block is
 * kept for its own reader (only its presence and line are recorded). */
hn_status hn_seat_load(const char *path, hn_seat *seat);

/* The foam's normal force on one contact point with share s (> 0) at
 * penetration delta (m) growing at delta_rate (m/s): 0 for delta <= 0. */
double hn_seat_foam_force(const hn_seat_foam *f, double share, double delta_m,
                          double delta_rate_mps);
/* The static penetration (m) at which a point of share s carries force_N. */
double hn_seat_foam_penetration(const hn_seat_foam *f, double share, double force_N);

/* Friction, one contact point: the stick spring's stretch *stretch_m (m,
 * along the surface's tangent), carried from the last step, moves with the
 * tangential sliding velocity vt (m/s) over dt (s); the force on the body
 * along the tangent is returned, bounded by μ·normal_N, and the anchor
 * slides so that the spring holds exactly that bound while it slips. */
double hn_seat_foam_friction(const hn_seat_foam *f, double share, double normal_N, double vt_mps,
                             double dt_s, double *stretch_m);

/* The belt's tension (N) at length L (m) for design length L0 (m). */
double hn_seat_belt_tension(const hn_seat *s, double length_m, double design_length_m);

#ifdef __cplusplus
}
#endif

#endif
