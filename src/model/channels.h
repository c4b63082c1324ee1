/*
 * channels.h - the simulation's output channels (docs/model.md §8), in one table.
 *
 * Every column a simulation writes is a line of HN_CHANNELS: its name as in
 * the CSV header (the unit is the name's last part), the unit, labels for
 * reports, the frame and sign convention, and what uses it (corridors, the
 * paper's Eqs. 1-6). Simulation, corridors, metrics, the virtual population,
 * CSV writing and reports all read this table; adding a channel is one line
 * here plus the code in sim.c that computes it.
 *
 * A per-joint family ("%s_deg") is one line and expands to one channel per
 * joint, the top joint (c0c1) first, as the CSV lists them; its labels take
 * the joint's display name ("C2–C3").
 *
 * Frames (docs/model.md §1): the simulation works in the model frame M (x forward,
 * z up, flexion positive); every reported kinematic channel is in the sled
 * frame S (x forward, z down, rearward rotation = extension positive).
 * hn_frame_s_from_m is the one conversion between them.
 */
#ifndef HN_CHANNELS_H
#define HN_CHANNELS_H

#include "headneck.h"
#include "io/csv.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Which component of a planar quantity a value is: how M turns into S. */
typedef enum hn_axis {
    HN_AXIS_NONE = 0, /* a scalar, or given in a frame of its own: unchanged */
    HN_AXIS_X,        /* along x: x_S = x_M */
    HN_AXIS_Z,        /* along z: z_S = −z_M (S points down) */
    HN_AXIS_PITCH     /* about y: θ_S = −θ_M (S: extension positive; M: flexion) */
} hn_axis;

/* A model-frame value of component `axis` as the sled frame reports it
 * (docs/model.md §1). The map is its own inverse: it also takes S back to M. */
double hn_frame_s_from_m(hn_axis axis, double value);

/* What a channel is used for (flags). */
#define HN_CH_PER_JOINT 0x1u /* one channel per joint; name and labels hold "%s" */
#define HN_CH_CORRIDOR 0x2u  /* a corridor file may give a corridor for it */
#define HN_CH_T1_INPUT 0x4u  /* T1's own motion: prescribed by the input, not a model response */
#define HN_CH_COSIM 0x8u /* written by `headneck cosim` only (a simulate CSV has no such column) */
/* the optional upper-neck load-cell set: written only when a run names a
 * load cell (hn_sim_set_load_cell, the model file's injury.load_cell_offset_mm) */
#define HN_CH_LOAD_CELL 0x10u
/* the active neck's channels (docs/model.md §17): written only when a run's
 * control is not none (hn_sim_set_control, --control) */
#define HN_CH_CONTROL 0x20u
/* the head restraint's contact (docs/model.md §18): written only by a run
 * with a head restraint (a seat file's head_restraint block, --seat) */
#define HN_CH_RESTRAINT 0x40u

/* Conventions, as docs/formats.md ("Simulation output CSV") states them. */
#define HN_CONV_TIME "from the onset of the sled acceleration"
#define HN_CONV_SLED "sled frame S (x forward, z down), relative to the sled and to t = 0"
#define HN_CONV_ANGLE "about y of S, rearward (extension) positive, relative to t = 0"
#define HN_CONV_JOINT "extension positive, from the neutral posture"
#define HN_CONV_TORQUE "on the joint's upper body, extension positive"
/* The upper-neck load cell of SAE J211-1 (Appendix on sign convention) and
 * SAE J1733 (Table of recorded polarities): the load the neck exerts on the
 * head at the occipital condyles, in the head's anatomical frame with x
 * forward, y right, z down. Fx > 0: the neck pushes the head forward (the
 * head lags rearward, as early in a rear impact); Fz > 0: tension; My > 0:
 * flexion, i.e. the neck bent forward (its moment on the head is about +y
 * right, toward extension). The moment comes from M's flexion-positive y
 * (left) axis through the pitch map (M -> S). */
#define HN_CONV_NECK_LOAD                                                                          \
    "load of the neck on the head at the occipital condyles, head frame with SAE J211-1 axes "     \
    "(x forward, y right, z down): Fx > 0 forward on the head, Fz > 0 tension, My > 0 flexion"
/* The load the neck exerts on T1 (the plugin's output, docs/model.md §14): the C7/T1
 * joint's reaction on T1, spring and damper torque included, moved to T1's
 * anatomical centre; model frame M axes (x forward, z up), not S. */
#define HN_CONV_T1_LOAD                                                                            \
    "load the neck exerts on T1 at T1's anatomical centre, model frame M (x forward, z up, "       \
    "moment about y, flexion positive); at rest the weight of head and neck, Fz < 0"
#define HN_CONV_ACCEL "absolute acceleration along x of S (forward)"
#define HN_CONV_NONE "dimensionless criterion"
#define HN_CONV_ACTIVATION "muscle activation in [0, 1] (docs/model.md §17)"
#define HN_CONV_ACTIVE                                                                             \
    "the controller's torque on the joint's upper body, extension positive (docs/model.md §17)"
#define HN_CONV_HR_FORCE                                                                           \
    "the head restraint's load on the head (foam and friction), at the head CG, along the sled "   \
    "frame S"

/* Filter classes (SAE J211-1 channel frequency classes; docs/model.md §10.3): 0
 * "none" (the channel is written as computed), else the class the channel
 * was filtered with before it was written, with the class's source. */
#define HN_CFC_NONE 0
#define HN_CFC_SRC_NIC "UNECE GTR 7 / Euro NCAP NIC: head and T1 x accelerations at CFC 60"
#define HN_CFC_SRC_NECK_FORCE "SAE J211-1 class of neck forces (Euro NCAP upper-neck Fx, Fz)"
#define HN_CFC_SRC_NECK_MOMENT "SAE J211-1 class of neck moments (Euro NCAP upper-neck My)"
#define HN_CONV_ACCEL_BODY                                                                         \
    "kinematic acceleration (gravity not included, as the T1 input) along the body's own x "       \
    "axis (forward, turning with it)"
#define HN_CONV_LOAD_CELL                                                                          \
    "the upper-neck load moved from the occipital condyles to the load cell (offset from OC in "   \
    "the head frame, x forward, z up): forces as at OC, My_lc = My + dz Fx + dx Fz; SAE J211-1 "   \
    "/ J1733 upper-neck polarity (My > 0 flexion)"

/*
 * The table. Columns: id, name, unit (the name's suffix), unit as shown,
 * label, short label (category axes), axis (M -> S), place in the paper's
 * Eqs. (1)-(6) (0 head x, 1 head z, 2 head angle, 3 head angle rel. T1; -1
 * none: see assess/metrics.h), flags, filter class (HN_CFC_NONE or the CFC
 * class) and its source, convention. Rows in CSV column order.
 */
#define HN_CHANNELS(X)                                                                             \
    X(TIME, HN_TIME_COLUMN, "ms", "ms", "Time", "time", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",      \
      HN_CONV_TIME)                                                                                \
    X(T1_X, "t1_x_mm", "mm", "mm", "T1 x displacement", "T1 x", HN_AXIS_X, -1,                     \
      HN_CH_CORRIDOR | HN_CH_T1_INPUT, HN_CFC_NONE, "", HN_CONV_SLED ", T1 anatomical centre")     \
    X(T1_Z, "t1_z_mm", "mm", "mm", "T1 z displacement", "T1 z", HN_AXIS_Z, -1,                     \
      HN_CH_CORRIDOR | HN_CH_T1_INPUT, HN_CFC_NONE, "", HN_CONV_SLED ", T1 anatomical centre")     \
    X(T1_THETA, "t1_theta_deg", "deg", "°", "T1 angle", "T1 angle", HN_AXIS_PITCH, -1,             \
      HN_CH_CORRIDOR | HN_CH_T1_INPUT, HN_CFC_NONE, "", HN_CONV_ANGLE)                             \
    X(HEAD_X, "head_x_mm", "mm", "mm", "Head CG x displacement", "head x", HN_AXIS_X, 0,           \
      HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_SLED ", head CG")                                   \
    X(HEAD_Z, "head_z_mm", "mm", "mm", "Head CG z displacement", "head z", HN_AXIS_Z, 1,           \
      HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_SLED ", head CG")                                   \
    X(HEAD_THETA, "head_theta_deg", "deg", "°", "Head angle", "head angle", HN_AXIS_PITCH, 2,      \
      HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_ANGLE ", head anatomical frame")                    \
    X(HEAD_REL_T1, "head_rel_t1_deg", "deg", "°", "Head angle rel. T1", "head rel. T1",            \
      HN_AXIS_PITCH, 3, HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_ANGLE ", head minus T1")          \
    X(HEAD_X_REL_T1, "head_x_rel_t1_mm", "mm", "mm", "Head retraction rel. T1 (x)", "retraction",  \
      HN_AXIS_X, -1, HN_CH_CORRIDOR, HN_CFC_NONE, "", "head CG x minus T1 x, " HN_CONV_SLED)       \
    X(JOINT_ANGLE, "%s_deg", "deg", "°", "%s segmental angle", "%s", HN_AXIS_PITCH, -1,            \
      HN_CH_PER_JOINT | HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_JOINT)                            \
    X(JOINT_SPRING, "%s_spring_Nm", "Nm", "N·m", "%s spring torque", "%s spring", HN_AXIS_PITCH,   \
      -1, HN_CH_PER_JOINT | HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_TORQUE)                       \
    X(JOINT_DAMPER, "%s_damper_Nm", "Nm", "N·m", "%s damper torque", "%s damper", HN_AXIS_PITCH,   \
      -1, HN_CH_PER_JOINT | HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_TORQUE)                       \
    X(UPPER_NECK_FX, "upper_neck_fx_N", "N", "N", "Upper-neck shear force F<sub>x</sub>",          \
      "neck F<sub>x</sub>", HN_AXIS_NONE, -1, HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_NECK_LOAD)  \
    X(UPPER_NECK_FZ, "upper_neck_fz_N", "N", "N", "Upper-neck axial force F<sub>z</sub>",          \
      "neck F<sub>z</sub>", HN_AXIS_NONE, -1, HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_NECK_LOAD)  \
    X(UPPER_NECK_MY, "upper_neck_my_Nm", "Nm", "N·m", "Upper-neck moment M<sub>y</sub>",           \
      "neck M<sub>y</sub>", HN_AXIS_PITCH, -1, HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_NECK_LOAD) \
    X(HEAD_AX, "head_ax_mps2", "mps2", "m/s²", "Head CG x acceleration", "head a<sub>x</sub>",     \
      HN_AXIS_X, -1, HN_CH_CORRIDOR, HN_CFC_NONE, "", HN_CONV_ACCEL ", head CG")                   \
    X(OC_AX, "oc_ax_mps2", "mps2", "m/s²", "OC x acceleration", "OC a<sub>x</sub>", HN_AXIS_X, -1, \
      HN_CH_CORRIDOR, HN_CFC_NONE, "",                                                             \
      HN_CONV_ACCEL ", occipital condyles (the head acceleration of Boström's NIC)")               \
    X(T1_AX, HN_INPUT_T1_AX_COLUMN, "mps2", "m/s²", "T1 x acceleration", "T1 a<sub>x</sub>",       \
      HN_AXIS_X, -1, HN_CH_CORRIDOR | HN_CH_T1_INPUT, HN_CFC_NONE, "",                             \
      HN_CONV_ACCEL ", T1 accelerometer origin")                                                   \
    X(SLED_AX, HN_INPUT_SLED_AX_COLUMN, "mps2", "m/s²", "Sled acceleration", "sled a",             \
      HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",                                                        \
      "the sled's acceleration along its rails, positive forward (the input's; NIC's T0)")         \
    X(HEAD_AX_HEAD, "head_ax_head_mps2", "mps2", "m/s²", "Head CG x acceleration (head axes)",     \
      "head a<sub>x</sub> (head axes)", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",                      \
      HN_CONV_ACCEL_BODY ", head CG, head anatomical frame")                                       \
    X(T1_AX_T1, "t1_ax_t1_mps2", "mps2", "m/s²", "T1 x acceleration (T1 axes)",                    \
      "T1 a<sub>x</sub> (T1 axes)", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",                          \
      HN_CONV_ACCEL_BODY ", T1 accelerometer origin, T1 anatomical frame")                         \
    X(HEAD_AX_HEAD_CFC60, "head_ax_head_cfc60_mps2", "mps2", "m/s²",                               \
      "Head CG x acceleration (head axes, CFC 60)", "head a<sub>x</sub> CFC 60", HN_AXIS_NONE, -1, \
      0, 60, HN_CFC_SRC_NIC, HN_CONV_ACCEL_BODY ", head CG, head anatomical frame")                \
    X(T1_AX_T1_CFC60, "t1_ax_t1_cfc60_mps2", "mps2", "m/s²",                                       \
      "T1 x acceleration (T1 axes, CFC 60)", "T1 a<sub>x</sub> CFC 60", HN_AXIS_NONE, -1, 0, 60,   \
      HN_CFC_SRC_NIC, HN_CONV_ACCEL_BODY ", T1 accelerometer origin, T1 anatomical frame")         \
    X(UPPER_NECK_FX_CFC1000, "upper_neck_fx_cfc1000_N", "N", "N",                                  \
      "Upper-neck shear force F<sub>x</sub> (CFC 1000)", "neck F<sub>x</sub> CFC 1000",            \
      HN_AXIS_NONE, -1, 0, 1000, HN_CFC_SRC_NECK_FORCE, HN_CONV_NECK_LOAD)                         \
    X(UPPER_NECK_FZ_CFC1000, "upper_neck_fz_cfc1000_N", "N", "N",                                  \
      "Upper-neck axial force F<sub>z</sub> (CFC 1000)", "neck F<sub>z</sub> CFC 1000",            \
      HN_AXIS_NONE, -1, 0, 1000, HN_CFC_SRC_NECK_FORCE, HN_CONV_NECK_LOAD)                         \
    X(UPPER_NECK_MY_CFC600, "upper_neck_my_cfc600_Nm", "Nm", "N·m",                                \
      "Upper-neck moment M<sub>y</sub> (CFC 600)", "neck M<sub>y</sub> CFC 600", HN_AXIS_NONE, -1, \
      0, 600, HN_CFC_SRC_NECK_MOMENT, HN_CONV_NECK_LOAD)                                           \
    X(LC_FX_CFC1000, "upper_neck_lc_fx_cfc1000_N", "N", "N",                                       \
      "Load-cell shear force F<sub>x</sub> (CFC 1000)", "load cell F<sub>x</sub>", HN_AXIS_NONE,   \
      -1, HN_CH_LOAD_CELL, 1000, HN_CFC_SRC_NECK_FORCE, HN_CONV_LOAD_CELL)                         \
    X(LC_FZ_CFC1000, "upper_neck_lc_fz_cfc1000_N", "N", "N",                                       \
      "Load-cell axial force F<sub>z</sub> (CFC 1000)", "load cell F<sub>z</sub>", HN_AXIS_NONE,   \
      -1, HN_CH_LOAD_CELL, 1000, HN_CFC_SRC_NECK_FORCE, HN_CONV_LOAD_CELL)                         \
    X(LC_MY_CFC600, "upper_neck_lc_my_cfc600_Nm", "Nm", "N·m",                                     \
      "Load-cell moment M<sub>y</sub> (CFC 600)", "load cell M<sub>y</sub>", HN_AXIS_NONE, -1,     \
      HN_CH_LOAD_CELL, 600, HN_CFC_SRC_NECK_MOMENT, HN_CONV_LOAD_CELL)                             \
    X(NIC, "nic_m2ps2", "m2ps2", "m²/s²", "NIC", "NIC", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",      \
      "neck injury criterion as UNECE GTR 7 and Euro NCAP define it: T1 minus head CG x "          \
      "accelerations, each in its own axes at CFC 60 (docs/model.md §10.1)")                       \
    X(NIC_BOSTROM_OC, "nic_bostrom_oc_m2ps2", "m2ps2", "m²/s²", "NIC (Boström, OC)",               \
      "NIC Boström", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",                                         \
      "Boström et al. 1996's form: T1 origin minus OC x accelerations along x of S, each CFC 60 " \
      "(docs/model.md §10.2)")                                                                     \
    X(NKM, "nkm", "1", "", "Nkm", "Nkm", HN_AXIS_NONE, -1, 0, HN_CFC_NONE, "",                     \
      "Nkm (Schmitt et al. 2002) from the CFC 1000 shear force and CFC 600 moment, with the "      \
      "run's intercepts (docs/model.md §10.3)")                                                    \
    X(ACTIVATION, "activation", "1", "", "Reflex activation a", "activation", HN_AXIS_NONE, -1,    \
      HN_CH_CONTROL, HN_CFC_NONE, "",                                                              \
      HN_CONV_ACTIVATION ": the reflex's a_r, which drives the dampers (0 with control posture)")  \
    X(ACTIVATION_EXT, "activation_ext", "1", "", "Extensor activation (posture)", "a ext",         \
      HN_AXIS_NONE, -1, HN_CH_CONTROL, HN_CFC_NONE, "",                                            \
      HN_CONV_ACTIVATION ": the postural loop's extensors, a_e")                                   \
    X(ACTIVATION_FLEX, "activation_flex", "1", "", "Flexor activation (posture)", "a flex",        \
      HN_AXIS_NONE, -1, HN_CH_CONTROL, HN_CFC_NONE, "",                                            \
      HN_CONV_ACTIVATION ": the postural loop's flexors, a_f")                                     \
    X(JOINT_ACTIVE, "%s_active_Nm", "Nm", "N·m", "%s active torque", "%s active", HN_AXIS_PITCH,   \
      -1, HN_CH_PER_JOINT | HN_CH_CONTROL, HN_CFC_NONE, "", HN_CONV_ACTIVE)                        \
    X(HR_FX, "hr_fx_N", "N", "N", "Head-restraint force on the head F<sub>x</sub>",                \
      "HR F<sub>x</sub>", HN_AXIS_X, -1, HN_CH_RESTRAINT, HN_CFC_NONE, "",                         \
      HN_CONV_HR_FORCE ": x forward (> 0 pushes the head forward)")                                \
    X(HR_FZ, "hr_fz_N", "N", "N", "Head-restraint force on the head F<sub>z</sub>",                \
      "HR F<sub>z</sub>", HN_AXIS_Z, -1, HN_CH_RESTRAINT, HN_CFC_NONE, "",                         \
      HN_CONV_HR_FORCE ": z down (> 0 pushes the head down)")                                      \
    X(HR_NORMAL, "hr_normal_N", "N", "N", "Head-restraint foam force", "HR foam", HN_AXIS_NONE,    \
      -1, HN_CH_RESTRAINT, HN_CFC_NONE, "",                                                        \
      "the foam's normal force on the head (>= 0), along the pad's normal at the contact point")   \
    X(HR_DEFLECTION, "hr_deflection_mm", "mm", "mm", "Head-restraint foam deflection",             \
      "HR deflection", HN_AXIS_NONE, -1, HN_CH_RESTRAINT, HN_CFC_NONE, "",                         \
      "the foam's deflection (the head contour's overlap with the pad's face), >= 0")              \
    X(HR_CONTACT, "hr_contact", "1", "", "Head-restraint contact", "HR contact", HN_AXIS_NONE, -1, \
      HN_CH_RESTRAINT, HN_CFC_NONE, "",                                                            \
      "1 while the foam's force exceeds the restraint's contact threshold (T-HRC), else 0")        \
    X(T1_LOAD_FX, "t1_load_fx_N", "N", "N", "Load on T1 F<sub>x</sub>", "T1 F<sub>x</sub>",        \
      HN_AXIS_NONE, -1, HN_CH_COSIM, HN_CFC_NONE, "", HN_CONV_T1_LOAD)                             \
    X(T1_LOAD_FZ, "t1_load_fz_N", "N", "N", "Load on T1 F<sub>z</sub>", "T1 F<sub>z</sub>",        \
      HN_AXIS_NONE, -1, HN_CH_COSIM, HN_CFC_NONE, "", HN_CONV_T1_LOAD)                             \
    X(T1_LOAD_MY, "t1_load_my_Nm", "Nm", "N·m", "Load on T1 M<sub>y</sub>", "T1 M<sub>y</sub>",    \
      HN_AXIS_NONE, -1, HN_CH_COSIM, HN_CFC_NONE, "", HN_CONV_T1_LOAD)

typedef enum hn_channel_id {
#define HN_CHANNEL_ENUM(id, ...) HN_CH_##id,
    HN_CHANNELS(HN_CHANNEL_ENUM)
#undef HN_CHANNEL_ENUM
        HN_CH_COUNT
} hn_channel_id;

typedef struct hn_channel_info {
    hn_channel_id id;
    const char *name;        /* CSV name, e.g. "head_x_mm"; per joint: "%s_deg" */
    const char *unit;        /* the name's unit part: "mm", "deg", "N", "Nm", "mps2", "1" */
    const char *unit_label;  /* as shown (Pango markup): "mm", "°", "N·m", "m/s²", "" */
    const char *label;       /* titles (markup): "Head angle rel. T1", "%s segmental angle" */
    const char *short_label; /* category axes (markup): "head rel. T1", "%s" */
    hn_axis axis;            /* how the model-frame value turns into the reported one */
    int score_index;         /* its place in Eqs. (1)-(6), or -1 */
    unsigned flags;          /* HN_CH_* */
    int cfc;                 /* the filter class it was written with: HN_CFC_NONE or 60 .. 1000 */
    const char *cfc_source;  /* that class's source ("" for none) */
    const char *convention;  /* frame, point, sign (README) */
} hn_channel_info;

/* "CFC 1000" or "none": a channel's filter class as CSV headers and pages state it. */
const char *hn_channel_filter_text(const hn_channel_info *c, char *out, size_t len);

/* The table's row of a channel. */
const hn_channel_info *hn_channel_get(hn_channel_id id);
/* The name of a channel that is not per joint (NULL for a per-joint family). */
const char *hn_channel_name(hn_channel_id id);
/* The name of a channel for one joint ("c2c3" -> "c2c3_deg"); any channel
 * that is not per joint ignores joint. Returns out. */
const char *hn_channel_name_of(hn_channel_id id, const char *joint, char *out, size_t len);
/* The channel with the paper's score index k (0..3, assess/metrics.h), or NULL. */
const hn_channel_info *hn_channel_of_score(int k);

/* The row a name belongs to, or NULL; for a per-joint channel the joint
 * ("c2c3") goes to joint (may be NULL). */
const hn_channel_info *hn_channel_lookup(const char *name, char *joint, size_t joint_len);

/* A joint's display name: "c2c3" -> "C2–C3", "c7t1" -> "C7–T1"; 0 if the
 * text is not a joint name (c<k>c<k+1> or c<k>t1). */
int hn_joint_display_name(const char *joint, char *out, size_t len);

/* Check a channel name against the table: HN_OK if it is a simulator output
 * a corridor may name (flag HN_CH_CORRIDOR); else HN_ERR_INVALID with a
 * message saying the expected units, or that the channel is unknown. what
 * names the context (e.g. "file.csv: column 'x_lo'"). */
hn_status hn_channel_check(const char *name, const char *what);
/* HN_OK unless name is a known channel's quantity in other units
 * ("head_x_cm", "time_s"): then HN_ERR_INVALID saying the expected name.
 * Any other name passes (a file may carry columns of its own). */
hn_status hn_channel_check_unit(const char *name, const char *what);

/* Labels for reports (Pango markup): the channel's label with the joint's
 * display name filled in ("Head angle rel. T1", "C2–C3 segmental angle"),
 * its short label ("head rel. T1", "C2–C3"), its unit as shown ("°"), and its
 * stem, the name without the unit ("head_rel_t1", for file names). A name
 * that is not in the table gives itself (escaped by the caller if needed),
 * no unit and itself as stem; each returns 1 if the name is in the table. */
int hn_channel_label(const char *name, char *out, size_t len);
int hn_channel_short_label(const char *name, char *out, size_t len);
const char *hn_channel_unit_label(const char *name);
int hn_channel_stem(const char *name, char *out, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* HN_CHANNELS_H */
