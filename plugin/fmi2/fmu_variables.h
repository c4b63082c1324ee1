/*
 * fmu_variables.h - the variables of the neck's FMI 2.0 Co-Simulation FMU
 * (headneck_female35.fmu), in one table: the FMU's code
 * (headneck_fmu.c) and the generator of its modelDescription.xml
 * (fmu_model_description.c) both expand it, so the value references, names,
 * units, start values and limits cannot drift apart.
 *
 * Names carry their convention where it differs from the simulation's
 * channels (docs/model.md §14.1): "_host" marks a linear quantity in the
 * host frame, absolute (x forward, z up; the channels: sled frame S, z
 * down, relative to the sled and to t = 0); "_flexion" an angle, rate or
 * acceleration about +y, flexion positive (the channels: extension
 * positive). Names that are channels of the simulation come from the
 * channel table (model/channels.h) and keep its meaning: upper_neck_* as
 * SAE J211-1's upper-neck load cell, head_rel_t1_deg extension positive
 * from its value at the start, t1_load_* as `headneck cosim` writes them.
 *
 * Inputs and parameters outside [min, max] are refused by fmi2SetReal and
 * fmi2SetInteger with fmi2Error (plugin/fmi2/README.md); the limits are the
 * C ABI's (plugin/headneck_plugin.h), and modelDescription.xml states them.
 *
 * Columns: id, value reference, name (an expression giving a string), type
 * (Real, Integer, Boolean), causality, variability, initial ("" for none),
 * unit ("" for none), start ("" for none), min and max (HN_FMU_NO_LIMIT for
 * none), description.
 */
#ifndef HN_FMU_VARIABLES_H
#define HN_FMU_VARIABLES_H

#include "model/channels.h"
#include "plugin/headneck_plugin.h"

#include <math.h>

/* A macro's value as a string literal (the default case's start value). */
#define HN_FMU_STR_(x) #x
#define HN_FMU_STR(x) HN_FMU_STR_(x)

#define HN_FMU_NO_LIMIT NAN /* a min or max the variable does not have */
#define HN_FMU_CASE_MIN 1   /* female35's cases 1..5 */
#define HN_FMU_CASE_MAX 5

/* The bundled models the parameter `model` chooses (resources/models/NAME.yaml),
 * by its value; 0 (the start value) lets `control` choose, as the FMU
 * first did: female35 for control 0, female35_active for 1 and 2. */
#define HN_FMU_MODELS(X)                                                                           \
    X(1, "female35")                                                                               \
    X(2, "female35_perlevel")                                                                      \
    X(3, "female35_passive_perlevel")                                                              \
    X(4, "female35_passive_calibrated")                                                            \
    X(5, "female35_active")                                                                        \
    X(6, "male50")
#define HN_FMU_MODEL_MAX 6
#define HN_FMU_MODEL_PAPER 1  /* model 0 with control 0 */
#define HN_FMU_MODEL_ACTIVE 5 /* model 0 with control 1 or 2 */

/* clang-format off */
#define HN_FMU_VARIABLES(X) \
    X(CASE_NUMBER, 0, "case_number", Integer, "parameter", "fixed", "exact", "", HN_FMU_STR(HN_DEFAULT_CASE), \
      HN_FMU_CASE_MIN, HN_FMU_CASE_MAX, \
      "validation case of female35 (1..5): initial flexion, stiffness scale, damping function") \
    X(STIFFNESS_SCALE, 1, "stiffness_scale", Real, "parameter", "fixed", "exact", "1", "0", \
      0.0, HNP_MAX_STIFFNESS_SCALE, \
      "scale s of the torque-angle curve (docs/model.md §4); 0: the case's (0.65 cases 1-4, 0.40 case 5)") \
    X(DAMPING_FACTOR, 2, "damping_factor", Real, "parameter", "fixed", "exact", "1", "1", \
      0.0, HNP_MAX_DAMPING_FACTOR, \
      "factor on every damping coefficient (reflex and end stops)") \
    X(PASSIVE, 3, "passive", Boolean, "parameter", "fixed", "exact", "", "false", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "true: passive damping c = c(0) throughout; false: the case's reflex damping c(t)") \
    X(T1_X, 10, "t1_x_host_m", Real, "input", "continuous", "", "m", "0", \
      -HNP_MAX_T1_POSITION_M, HNP_MAX_T1_POSITION_M, \
      "T1 anatomical centre, x (forward), host frame, absolute") \
    X(T1_Z, 11, "t1_z_host_m", Real, "input", "continuous", "", "m", "0", \
      -HNP_MAX_T1_POSITION_M, HNP_MAX_T1_POSITION_M, \
      "T1 anatomical centre, z (up), host frame, absolute") \
    X(T1_THETA, 12, "t1_theta_flexion_rad", Real, "input", "continuous", "", "rad", "0", \
      -HNP_MAX_T1_PITCH_RAD, HNP_MAX_T1_PITCH_RAD, \
      "T1 pitch about +y, flexion positive, absolute (0: T1 upright, the neck's neutral posture)") \
    X(T1_VX, 13, "t1_vx_host_mps", Real, "input", "continuous", "", "m/s", "0", \
      -HNP_MAX_T1_SPEED_MPS, HNP_MAX_T1_SPEED_MPS, \
      "T1 anatomical centre velocity, x (forward), host frame, absolute") \
    X(T1_VZ, 14, "t1_vz_host_mps", Real, "input", "continuous", "", "m/s", "0", \
      -HNP_MAX_T1_SPEED_MPS, HNP_MAX_T1_SPEED_MPS, \
      "T1 anatomical centre velocity, z (up), host frame, absolute") \
    X(T1_OMEGA, 15, "t1_omega_flexion_radps", Real, "input", "continuous", "", "rad/s", "0", \
      -HNP_MAX_T1_RATE_RADPS, HNP_MAX_T1_RATE_RADPS, \
      "T1 angular velocity about +y, flexion positive") \
    X(T1_AX, 16, "t1_ax_host_mps2", Real, "input", "continuous", "", "m/s2", "0", \
      -HNP_MAX_T1_ACCEL_MPS2, HNP_MAX_T1_ACCEL_MPS2, \
      "T1 anatomical centre acceleration, x (forward), host frame, gravity excluded (not the " \
      "accelerometer origin of the input files' t1_ax_mps2)") \
    X(T1_AZ, 17, "t1_az_host_mps2", Real, "input", "continuous", "", "m/s2", "0", \
      -HNP_MAX_T1_ACCEL_MPS2, HNP_MAX_T1_ACCEL_MPS2, \
      "T1 anatomical centre acceleration, z (up), host frame, gravity excluded (the input " \
      "files' t1_az_mps2 points down)") \
    X(T1_ALPHA, 18, "t1_alpha_flexion_radps2", Real, "input", "continuous", "", "rad/s2", "0", \
      -HNP_MAX_T1_ALPHA_RADPS2, HNP_MAX_T1_ALPHA_RADPS2, \
      "T1 angular acceleration about +y, flexion positive (the input files' t1_alpha_radps2: " \
      "extension positive)") \
    X(GRAVITY_X, 19, "gravity_x_mps2", Real, "input", "continuous", "", "m/s2", "0", \
      -HNP_MAX_GRAVITY_MPS2, HNP_MAX_GRAVITY_MPS2, \
      "gravity, x component in the host frame") \
    X(GRAVITY_Z, 20, "gravity_z_mps2", Real, "input", "continuous", "", "m/s2", "-9.81", \
      -HNP_MAX_GRAVITY_MPS2, HNP_MAX_GRAVITY_MPS2, \
      "gravity, z component in the host frame (z up: -9.81 on Earth)") \
    X(T1_LOAD_FX, 30, hn_channel_name(HN_CH_T1_LOAD_FX), Real, "output", "continuous", \
      "calculated", "N", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "force the neck exerts on T1 at its anatomical centre, x, host frame: > 0 forward; " \
      "absolute (as the C ABI's and headneck cosim's)") \
    X(T1_LOAD_FZ, 31, hn_channel_name(HN_CH_T1_LOAD_FZ), Real, "output", "continuous", \
      "calculated", "N", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "force the neck exerts on T1 at its anatomical centre, z, host frame: > 0 up; at rest " \
      "-(3.47 + 0.663) kg g") \
    X(T1_LOAD_MY, 32, hn_channel_name(HN_CH_T1_LOAD_MY), Real, "output", "continuous", \
      "calculated", "N.m", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "moment the neck exerts on T1 about its anatomical centre, about +y: > 0 flexion") \
    X(HEAD_X, 33, "head_x_host_m", Real, "output", "continuous", "calculated", "m", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "head CG, x, host frame: > 0 forward; absolute (not head_x_mm's relative to the sled " \
      "and t = 0)") \
    X(HEAD_Z, 34, "head_z_host_m", Real, "output", "continuous", "calculated", "m", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "head CG, z, host frame: > 0 up; absolute (head_z_mm: down, relative to the sled and " \
      "t = 0)") \
    X(HEAD_THETA, 35, "head_theta_flexion_rad", Real, "output", "continuous", "calculated", \
      "rad", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "head anatomical frame pitch about +y: > 0 flexion; absolute, 0 with the Frankfort line " \
      "along x (head_theta_deg: extension positive, from t = 0)") \
    X(HEAD_REL_T1, 36, hn_channel_name(HN_CH_HEAD_REL_T1), Real, "output", "continuous", \
      "calculated", "deg", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "head angle relative to T1: > 0 extension; from its value at the start (0 then), as the " \
      "simulation's channel (the C ABI's head_rel_t1_flexion_rad: flexion +, from neutral)") \
    X(UPPER_NECK_FX, 37, hn_channel_name(HN_CH_UPPER_NECK_FX), Real, "output", "continuous", \
      "calculated", "N", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "upper-neck shear (SAE J211-1): the neck's load on the head at OC, head x: > 0 forward " \
      "on the head") \
    X(UPPER_NECK_FZ, 38, hn_channel_name(HN_CH_UPPER_NECK_FZ), Real, "output", "continuous", \
      "calculated", "N", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "upper-neck axial force (SAE J211-1), head z down: > 0 tension") \
    X(UPPER_NECK_MY, 39, hn_channel_name(HN_CH_UPPER_NECK_MY), Real, "output", "continuous", \
      "calculated", "N.m", "", HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "upper-neck moment (SAE J211-1): > 0 flexion") \
    X(CONTROL, 40, "control", Integer, "parameter", "fixed", "exact", "", "0", 0, 2, \
      "the active neck (docs/model.md 17; ABI 3): 0 none, the paper's passive neck " \
      "(female35.yaml); 1 posture, 2 posture+reflex (female35_active.yaml: the per-level passive " \
      "neck and its control block)") \
    X(MODEL, 57, "model", Integer, "parameter", "fixed", "exact", "", "0", 0, HN_FMU_MODEL_MAX, \
      "the bundled model (resources/models/): 1 female35 (the paper's), 2 female35_perlevel, " \
      "3 female35_passive_perlevel, 4 female35_passive_calibrated, 5 female35_active, 6 male50; " \
      "0: chosen by control (female35 for 0, female35_active for 1 and 2). control applies to " \
      "the chosen model (its control block; refused for a model without one)") \
    X(HEAD_RESTRAINT, 41, "head_restraint", Boolean, "parameter", "fixed", "exact", "", "false", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "ABI 3: true: a head restraint with the seat file block's defaults (docs/formats.md), " \
      "placed by backset_mm and hr_height_mm, its frame moved by the restraint_* inputs; " \
      "false: none (the paper's model)") \
    X(BACKSET_MM, 42, "backset_mm", Real, "parameter", "fixed", "exact", "mm", "40", \
      HNP_MIN_BACKSET_MM, HNP_MAX_BACKSET_MM, \
      "head-restraint backset at the start: from the head's rearmost point back to the pad " \
      "along the restraint frame's x (docs/model.md §18.2; not an HRMD backset)") \
    X(HR_HEIGHT_MM, 43, "hr_height_mm", Real, "parameter", "fixed", "exact", "mm", "30", \
      -HNP_MAX_HR_HEIGHT_MM, HNP_MAX_HR_HEIGHT_MM, \
      "the restraint's top above the head's top at the start, along the restraint frame's z") \
    X(RESTRAINT_X, 44, "restraint_x", Real, "input", "continuous", "", "m", "0", \
      -HNP_MAX_T1_POSITION_M, HNP_MAX_T1_POSITION_M, \
      "restraint frame origin, x (forward), host frame, absolute (with head_restraint)") \
    X(RESTRAINT_Z, 45, "restraint_z", Real, "input", "continuous", "", "m", "0", \
      -HNP_MAX_T1_POSITION_M, HNP_MAX_T1_POSITION_M, \
      "restraint frame origin, z (up), host frame, absolute") \
    X(RESTRAINT_PITCH, 46, "restraint_pitch", Real, "input", "continuous", "", "rad", "0", \
      -HNP_MAX_T1_PITCH_RAD, HNP_MAX_T1_PITCH_RAD, \
      "restraint frame pitch about +y, flexion positive") \
    X(RESTRAINT_VX, 47, "restraint_vx", Real, "input", "continuous", "", "m/s", "0", \
      -HNP_MAX_T1_SPEED_MPS, HNP_MAX_T1_SPEED_MPS, "restraint frame origin velocity, x") \
    X(RESTRAINT_VZ, 48, "restraint_vz", Real, "input", "continuous", "", "m/s", "0", \
      -HNP_MAX_T1_SPEED_MPS, HNP_MAX_T1_SPEED_MPS, "restraint frame origin velocity, z") \
    X(RESTRAINT_WY, 49, "restraint_wy", Real, "input", "continuous", "", "rad/s", "0", \
      -HNP_MAX_T1_RATE_RADPS, HNP_MAX_T1_RATE_RADPS, \
      "restraint frame angular velocity about +y, flexion positive") \
    X(HEAD_LOAD_FX, 50, "head_load_fx", Real, "input", "continuous", "", "N", "0", \
      -HNP_MAX_HEAD_FORCE_N, HNP_MAX_HEAD_FORCE_N, \
      "ABI 3: a host's external force on the head at its CG, x, host frame, held across the step") \
    X(HEAD_LOAD_FZ, 51, "head_load_fz", Real, "input", "continuous", "", "N", "0", \
      -HNP_MAX_HEAD_FORCE_N, HNP_MAX_HEAD_FORCE_N, "the external force on the head, z (up)") \
    X(HEAD_LOAD_MY, 52, "head_load_my", Real, "input", "continuous", "", "N.m", "0", \
      -HNP_MAX_HEAD_MOMENT_NM, HNP_MAX_HEAD_MOMENT_NM, \
      "the external moment on the head about +y, flexion positive") \
    X(CONTACT, 53, "contact", Boolean, "output", "discrete", "calculated", "", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "true while the head touches the restraint (foam force above its contact threshold)") \
    X(CONTACT_FX, 54, "contact_fx", Real, "output", "continuous", "calculated", "N", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "the restraint's force on the head at its CG, x, host frame (foam and friction)") \
    X(CONTACT_FZ, 55, "contact_fz", Real, "output", "continuous", "calculated", "N", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, "the restraint's force on the head, z (up), host frame") \
    X(CONTACT_MY, 56, "contact_my", Real, "output", "continuous", "calculated", "N.m", "", \
      HN_FMU_NO_LIMIT, HN_FMU_NO_LIMIT, \
      "the restraint's moment on the head about its CG, about +y, flexion positive")
/* clang-format on */

typedef enum hn_fmu_var {
#define HN_FMU_VAR_ENUM(id, vr, ...) HN_FMU_##id = vr,
    HN_FMU_VARIABLES(HN_FMU_VAR_ENUM)
#undef HN_FMU_VAR_ENUM
} hn_fmu_var;

#endif
