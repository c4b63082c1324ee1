# female35_active.yaml - the 35th-percentile female head-neck model with the
# active neck (docs/model.md §17) on the per-level passive neck
# (docs/model.md §4.6): female35_passive_perlevel.yaml's joints (each its own
# curve and range of motion, 25 numbers CALIBRATED to Stemper 2.6 m/s on a first fit of 16 (tag C), each joint its own damper factor and a torque factor per direction)
# plus postural control that holds the run's initial posture against gravity
# and the reflex from the onset of T1's acceleration, and the back of the
# head for a head restraint (female35.yaml's head_contour). NOT the paper's
# model (that is female35.yaml: uniform joints, no control block).
# The default neck of the seat test and of the FMU's control parameter.
#
# The control block's numbers are literature values or estimates (tag E
# with source or basis); its gains were chosen on the uniform neck
# (docs/model.md §17.4) and checked on this one by tests/test_control.c
# (posture held 5 s at rest).
#
# What follows the control block's header is female35_passive_perlevel.yaml
# as calibrated (its own header, kept below, names the fit).
#
# female35_passive_perlevel.yaml - female35_passive_perlevel_stage1 with 25 estimated parameters CALIBRATED (tag C, docs/model.md §16)
# against stemper2004_passive (stemper2004/corridors.csv, Stemper).
# A fit to a data set is not a validation of the model on it: the validation sets
# below were never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input).
# Only case 3 under the fit sets' load cases was fitted; the calibrated values are
# shared by every case of the model, whose other cases are therefore not calibrated.
#
# Written by: headneck calibrate models/female35_passive_perlevel_stage1.yaml --loadcase models/loadcases/stemper2004_passive.yaml --validate-on models/loadcases/humm2021_female_passive.yaml --param stiffness.levels[0].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[0].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[0].damping_factor=0.2:5 --param stiffness.levels[1].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[1].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[1].damping_factor=0.2:5 --param stiffness.levels[2].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[2].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[2].damping_factor=0.2:5 --param stiffness.levels[3].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[3].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[3].damping_factor=0.2:5 --param stiffness.levels[4].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[4].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[4].damping_factor=0.2:5 --param stiffness.levels[5].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[5].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[5].damping_factor=0.2:5 --param stiffness.levels[6].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[6].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[6].damping_factor=0.2:5 --param stiffness.levels[7].table_deg_Nm[-][1]=0.25:4 --param stiffness.levels[7].table_deg_Nm[+][1]=0.25:4 --param stiffness.levels[7].damping_factor=0.2:5 --param damping_functions[2].c0_Nms_per_rad=0.05:3 --weight head_rel_t1_deg=5 --weight c3c4_deg=2 --weight c6c7_deg=3 --no-peak-limit --stop-share-limit 0.3 --extension-bound 1 --extension-margin 0.005 --algorithm bobyqa --budget 1500 --xtol 1e-6 --threads 2 --name female35_passive_perlevel --out models/female35_passive_perlevel.yaml --quiet
# Source: models/female35_passive_perlevel_stage1.yaml (its header explains the P/D/E tags and derivations; every
#   number not listed below is as there).
# Run: started 2026-12-24 06:27:25 UTC, ended 2026-12-24 06:27:56 UTC; 696 evaluations in 30.9 s wall (2 threads).
# Algorithm: bobyqa (NLopt 2.7.1; stage 1: 695 evaluations, bobyqa: SUCCESS), budget 1500, seed 1, xtol_rel 1e-06 on the unit cube of the bounds.
# Objective iso (minimised):
#   J = 1 - sum_k w_k R_k / sum_k w_k over the fit sets' corridor channels (ISO/TS 18571 R, each against its reference: the set's mean curve where it gives one, else the corridor mean)
#   weights w: head_rel_t1_deg 5, c3c4_deg 2, c6c7_deg 3; others 1
#   no peak limit (--no-peak-limit)
#   + stop share: 1 x sum over fit sets and joints of max(0, share - 0.3), share the part of the joint's passive elastic torque (curve plus end stop) its stop carries at the head's peak extension rel. T1 (docs/model.md 4.7; the bound of issue 23 item 4: a peak set by the tissues, not by the stops)
#   + extension bound: 1 x sum over fit sets of max(0, E / bound - 0.995), E the head's peak extension rel. T1 from neutral over the whole run, bound the sum of the joints' extension limits (the model's ranges of motion) + 2 deg per joint (docs/model.md 4.7; issue 23 item 4), not a corridor value (the margin below 1: integration noise cannot carry the calibrated head past the bound)
#   start J = 0.1299 (penalty 0.0050); calibrated J = 0.0679 (penalty 0.0000), evaluation 611.
# Fit sets:
#   stemper2004_passive (load case models/loadcases/stemper2004_passive.yaml; corridors models/stemper2004/corridors.csv, source Stemper; case 3; window 0-126 ms)
# Parameters (file value -> calibrated, bounds; tag and source before):
#   stiffness.levels[0].table_deg_Nm[-][1] (factor) 1 -> 0.962845 [0.25, 4]; was C calibrated: column 2 x 1.08825 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[0].table_deg_Nm[+][1] (factor) 1 -> 1.46676 [0.25, 4]; was C calibrated: column 2 x 1.08825 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[0].damping_factor 1 -> 0.432752 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[1].table_deg_Nm[-][1] (factor) 1 -> 0.932372 [0.25, 4]; was C calibrated: column 2 x 1.04253 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[1].table_deg_Nm[+][1] (factor) 1 -> 1.17241 [0.25, 4]; was C calibrated: column 2 x 1.04253 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[1].damping_factor 1 -> 0.792112 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[2].table_deg_Nm[-][1] (factor) 1 -> 1.19973 [0.25, 4]; was C calibrated: column 2 x 1.19409 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[2].table_deg_Nm[+][1] (factor) 1 -> 0.777163 [0.25, 4]; was C calibrated: column 2 x 1.19409 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[2].damping_factor 1 -> 0.665261 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[3].table_deg_Nm[-][1] (factor) 1 -> 0.710187 [0.25, 4]; was C calibrated: column 2 x 3.13626 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[3].table_deg_Nm[+][1] (factor) 1 -> 1.17429 [0.25, 4]; was C calibrated: column 2 x 3.13626 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[3].damping_factor 1 -> 0.20081 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[4].table_deg_Nm[-][1] (factor) 1 -> 0.854427 [0.25, 4]; was C calibrated: column 2 x 3.67678 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[4].table_deg_Nm[+][1] (factor) 1 -> 0.700216 [0.25, 4]; was C calibrated: column 2 x 3.67678 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[4].damping_factor 1 -> 1.22956 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[5].table_deg_Nm[-][1] (factor) 1 -> 0.826829 [0.25, 4]; was C calibrated: column 2 x 3.99885 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[5].table_deg_Nm[+][1] (factor) 1 -> 1.03237 [0.25, 4]; was C calibrated: column 2 x 3.99885 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[5].damping_factor 1 -> 1.19019 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[6].table_deg_Nm[-][1] (factor) 1 -> 0.996209 [0.25, 4]; was C calibrated: column 2 x 1.19162 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[6].table_deg_Nm[+][1] (factor) 1 -> 0.430094 [0.25, 4]; was C calibrated: column 2 x 1.19162 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[6].damping_factor 1 -> 1.19029 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   stiffness.levels[7].table_deg_Nm[-][1] (factor) 1 -> 1.00262 [0.25, 4]; was C calibrated: column 2 x 3.62518 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[7].table_deg_Nm[+][1] (factor) 1 -> 0.25 [0.25, 4]; was C calibrated: column 2 x 3.62518 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[7].damping_factor 1 -> 1.34642 [0.2, 5]; was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
#   damping_functions[2].c0_Nms_per_rad 0.560747 -> 0.574603 [0.05, 3]; was C calibrated: 0.3 -> 0.560747 in [0.05, 3]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E placeholder baseline (docs/model.md §4)
# ISO/TS 18571 R, before -> after:
#   stemper2004_passive (fit set):
#     c2c3_deg           0.840 -> 0.808
#     c3c4_deg           0.669 -> 0.873
#     c4c5_deg           0.692 -> 0.901
#     c5c6_deg           0.923 -> 0.946
#     c6c7_deg           0.900 -> 0.952
#     head_rel_t1_deg    0.964 -> 0.968
#     head_x_rel_t1_mm   0.935 -> 0.950
#     mean               0.846 -> 0.914
#   humm2021_female_passive (VALIDATION set, never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input)):
#     c2c3_deg           0.645 -> 0.684
#     c3c4_deg           0.552 -> 0.752
#     c4c5_deg           0.689 -> 0.901
#     c5c6_deg           0.845 -> 0.756
#     c6c7_deg           0.824 -> 0.798
#     mean               0.711 -> 0.778
# Peaks over the whole run, before -> after (limit):
#   stemper2004_passive c2c3_deg           4.021 -> 4.115 (no limit)
#   stemper2004_passive c3c4_deg           5.073 -> 5.062 (no limit)
#   stemper2004_passive c4c5_deg           9.535 -> 10.44 (no limit)
#   stemper2004_passive c5c6_deg           12.05 -> 11.26 (no limit)
#   stemper2004_passive c6c7_deg           12.18 -> 12.12 (no limit)
#   stemper2004_passive head_rel_t1_deg    79.68 -> 79.22 (no limit)
#   stemper2004_passive head_x_rel_t1_mm   -107.5 -> -107.1 (no limit)
# Log: models/female35_passive_perlevel.log.csv (every evaluation: objective, parameters, R and peaks).
# Tags: P paper, D derived, E estimate, C calibrated here (its comment names the
#   data, objective, algorithm, budget, final objective and the value before).

model: female35_active
description: "35th-percentile female head-neck model (160 cm, 50 kg), per-level passive neck (calibrated to Stemper 2.6 m/s) with postural control and reflex (docs/model.md 17), rear impact"

anthropometry:
  stature_cm: 160          # P paper: 160 cm stature
  body_mass_kg: 50         # P paper: 50 kg body mass (BMI 20)
  density_g_cm3: 0.91      # P paper: uniform density 0.91 g/cm3

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 3.47            # P paper: head mass 3.47 kg
  pitch_inertia_kgm2: 0.01999683919  # C calibrated: 0.0157 -> 0.0199968 in [0.012, 0.02]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
  cg_from_oc_mm: [17.99934744, 25]  # C calibrated: [0] 12 -> 17.9993 in [6, 18], [1] 33 -> 25 in [25, 40]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E head CG relative to the occipital condyles, model frame (x, z)

neck:
  arc_radius_mm: 228.75    # P paper: the cervical spine follows an arc of radius 228.75 mm
  arc_sector_deg: 25.96    # P paper: sector drawn between OC and C7's lower end plate; the model uses sum h / R = 25.30 deg (D)
  segment_radius_mm: 49.2  # P paper: neck circumference 30.91 cm / 2 pi = 49.19 mm
  mass_kg: 0.663           # P paper: neck mass 0.663 kg, shared in proportion to height (D)
  segments:                # bottom (C7) first; uniform discs halved by the arc
    - {name: C7, height_mm: 14.4}  # P paper: C3..C7 14.4 mm
    - {name: C6, height_mm: 14.4}  # P
    - {name: C5, height_mm: 14.4}  # P
    - {name: C4, height_mm: 14.4}  # P
    - {name: C3, height_mm: 14.4}  # P
    - {name: C2, height_mm: 14.5}  # P paper: C1, C2 14.5 mm
    - {name: C1, height_mm: 14.5}  # P

t1:
  c7t1_joint_mm: [-34.99286439, 20]   # C calibrated: -25 -> -34.9929 in [-35, -15]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E C7/T1 joint in T1's anatomical frame (x, z)
  accelerometer_origin_mm: [-60, 10]  # E skin over the T1 spinous process, T1's frame (x, z)

stiffness:
  # The reference curve (the paper's model: every joint's); here replaced at
  # each joint by its own under levels below, and scaled by each case's s.
  table_deg_Nm:  # E Nightingale et al. 2007, C4-C5 osteoligamentous average, male; (0, 0) P: M(0) = 0, monotone
    - [-8.6, -3.5]
    - [-8.0, -3.0]
    - [-7.4, -2.5]
    - [-6.6, -2.0]
    - [-5.7, -1.5]
    - [-4.5, -1.0]
    - [-3.0, -0.5]
    - [0.0, 0.0]
    - [3.9, 0.5]
    - [5.6, 1.0]
    - [6.5, 1.5]
    - [7.2, 2.0]
    - [7.8, 2.5]
    - [8.3, 3.0]
    - [8.7, 3.5]
  rom_flexion_deg: 7.0              # E per joint; 8 joints ~116 deg in all vs ~128 deg active female RoM (Sforza et al. 2009)
  rom_extension_deg: -7.5           # E per joint (see rom_flexion_deg)
  # End stop past either RoM limit (docs/model.md §4, revised 2026-12-16), the same at
  # every joint and not scaled by s. Elastic: P(d) = stop_torque_Nm x
  # (d / stop_depth_deg)^stop_exponent added to s M(theta) at a penetration d;
  # with an exponent > 1 the torque keeps the curve's value and slope at the
  # limit and stiffens progressively (cubic: C2 at the limit, smooth for the
  # BDF integrator, no event needed). Dissipative (Hunt & Crossley 1975, ASME
  # J. Appl. Mech. 42:440-445): damping 3/2 alpha P(d) on the joint rate, zero
  # at d = 0; a free body entering the stop at v rad/s leaves it at e v with
  # e = 1 - alpha v for small alpha v, whatever P (forces.c gives the exact e).
  # Magnitude: where Nightingale et al.'s table ends (3.5 N m, about 8.6 deg),
  # cervical segments loaded dynamically past it stiffen to 1.1-2.0 N m/deg
  # and carry 14-32 N m at 23-34 deg (Voo, Pintar, Yoganandan & Liu 1998, J.
  # Biomech. Eng. 120:693-696); in the Stemper et al. (2004) passive rear
  # impacts C4-C5 .. C6-C7 reach 14-17 deg of extension (corridor upper
  # bounds, models/stemper2004/corridors.csv), i.e. several degrees past a
  # 7.5 deg RoM. Chosen: 3 deg past the limit the stop adds 5 N m (female
  # joint at s = 0.65: 8.3 N m in all, tangent 5.5-5.8 N m/deg, a sharp rise
  # over the curve's 0.5 N m/deg at the limit but far from the former
  # 50 N m/deg wall); 5 deg past: 28 N m, the top of Voo's dynamic range.
  stop_torque_Nm: 0.1000198001      # C calibrated: 5 -> 0.10002 in [0.1, 40]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
  stop_depth_deg: 3                 # E reference penetration (Stemper et al. 2004: lower segments 7-10 deg past a 7.5 deg RoM)
  stop_exponent: 5.966785397        # C calibrated: 3 -> 5.96679 in [1.5, 6]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
  stop_dissipation_s_per_rad: 2.999509556  # C calibrated: 0.2 -> 2.99951 in [0, 3]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)
  # Each joint its own curve and range of motion (docs/model.md §4.6), C7/T1
  # first; the curve and range above are the reference law (what
  # hn_force_spring_torque and the report's curve page show), which these
  # replace joint by joint. Curves: the male osteoligamentous moment-rotation
  # averages of Nightingale et al. 2007 (J Biomech 40:535-542; O-C2, C4-C5,
  # C6-C7, pure moments to 3.5 N m, 16 male spines aged 51-74) as digitised
  # by the SAFER HBM validation project (github saferhbm/validation,
  # validation/Nightingale-2007-cervical-spine/data/experiment_data/test.csv,
  # Apache-2.0), with the levels Nightingale did not test and the split of
  # O-C2 into C0-C1 and C1-C2 taken from the per-level rotations at 1 N m of
  # Panjabi et al. 2001 (Spine 26:2692-2700; same project,
  # validation/Panjabi-2001-cervical-spine/.../flexion-extension.csv): one
  # constant angle ratio per level and direction (an assumption, E). Angles
  # rounded to 0.01 deg at the nominal moments 0.5 .. 3.5 N m. No female
  # per-level moment-rotation table was found; the cases' s = 0.65 makes them
  # female as the paper does for its one curve. Ranges of motion: each
  # curve's rotation at +-3.5 N m, the end of Nightingale's tests (10-15 %
  # of failure) - the in-vitro range of motion at that moment, beyond which
  # the curve is continued with its end slope and the stop begins; C0-C1
  # extension 14.9 and C1-C2 9.1 deg lie below Panjabi et al. 1988's
  # in-vitro ranges at 1.5 N m (21.0 and 10.9 deg), C0-C1 flexion 9.4 above
  # their 3.5 deg (the O-C2 split at 1 N m does not reproduce it).
  levels:
    - joint: c7t1
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.962845 in [0.25, 4], column 2 (flexion rows) x 1.46676 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 1.08825 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.667344485]
        - [-6.51, -3.14343813]
        - [-6.02, -2.619531775]
        - [-5.31, -2.095625419]
        - [-4.52, -1.571719064]
        - [-3.55, -1.04781271]
        - [-2.22, -0.5239063549]
        - [0.0, 0.0]
        - [2.61, 0.7980981611]
        - [3.69, 1.596196323]
        - [4.55, 2.394294483]
        - [5.26, 3.192392644]
        - [5.82, 3.990490805]
        - [6.31, 4.788588967]
        - [6.79, 5.586687128]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 0.4327518728  # C calibrated: 1 -> 0.432752 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c6c7
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.932372 in [0.25, 4], column 2 (flexion rows) x 1.17241 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 1.04253 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.402105752]
        - [-6.51, -2.916090644]
        - [-6.02, -2.430075537]
        - [-5.31, -1.944060429]
        - [-4.52, -1.458045322]
        - [-3.55, -0.972030215]
        - [-2.22, -0.4860151073]
        - [0.0, 0.0]
        - [2.61, 0.6111368364]
        - [3.69, 1.222273673]
        - [4.55, 1.833410509]
        - [5.26, 2.444547345]
        - [5.82, 3.055684182]
        - [6.31, 3.666821019]
        - [6.79, 4.277957855]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 0.7921122908  # C calibrated: 1 -> 0.792112 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c5c6
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 1.19973 in [0.25, 4], column 2 (flexion rows) x 0.777163 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 1.19409 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-7.31, -5.014057623]
        - [-6.84, -4.297763677]
        - [-6.30, -3.581469731]
        - [-5.64, -2.865175784]
        - [-4.87, -2.148881838]
        - [-3.86, -1.432587893]
        - [-2.52, -0.7162939461]
        - [0.0, 0.0]
        - [3.64, 0.4640015596]
        - [5.20, 0.9280031195]
        - [5.97, 1.392004679]
        - [6.69, 1.856006238]
        - [7.22, 2.320007798]
        - [7.62, 2.784009358]
        - [8.07, 3.248010917]
      rom_flexion_deg: 8.07     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.31  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 0.6652609296  # C calibrated: 1 -> 0.665261 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c4c5
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.710187 in [0.25, 4], column 2 (flexion rows) x 1.17429 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 3.13626 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
        - [-8.57, -7.795656303]
        - [-8.02, -6.681991119]
        - [-7.39, -5.568325932]
        - [-6.61, -4.454660746]
        - [-5.71, -3.340995559]
        - [-4.53, -2.227330373]
        - [-2.96, -1.113665186]
        - [0.0, 0.0]
        - [3.95, 1.841435005]
        - [5.63, 3.682870011]
        - [6.47, 5.524305016]
        - [7.25, 7.365740022]
        - [7.82, 9.207175027]
        - [8.26, 11.04861003]
        - [8.75, 12.89004503]
      rom_flexion_deg: 8.75     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -8.57  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 0.2008097419  # C calibrated: 1 -> 0.20081 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c3c4
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.854427 in [0.25, 4], column 2 (flexion rows) x 0.700216 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 3.67678 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-5.15, -10.99539334]
        - [-4.82, -9.42462286]
        - [-4.44, -7.853852385]
        - [-3.97, -6.283081908]
        - [-3.43, -4.712311431]
        - [-2.72, -3.141540954]
        - [-1.78, -1.570770477]
        - [0.0, 0.0]
        - [3.18, 1.287271033]
        - [4.54, 2.574542066]
        - [5.21, 3.861813099]
        - [5.84, 5.149084131]
        - [6.30, 6.436355164]
        - [6.65, 7.723626196]
        - [7.05, 9.010897231]
      rom_flexion_deg: 7.05     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -5.15  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.229556545  # C calibrated: 1 -> 1.22956 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c2c3
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.826829 in [0.25, 4], column 2 (flexion rows) x 1.03237 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 3.99885 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-4.48, -11.57228975]
        - [-4.19, -9.919105505]
        - [-3.86, -8.265921252]
        - [-3.45, -6.612737002]
        - [-2.98, -4.959552751]
        - [-2.36, -3.3063685]
        - [-1.55, -1.65318425]
        - [0.0, 0.0]
        - [2.20, 2.064155592]
        - [3.13, 4.128311183]
        - [3.60, 6.192466775]
        - [4.03, 8.256622367]
        - [4.35, 10.32077796]
        - [4.59, 12.38493355]
        - [4.86, 14.44908914]
      rom_flexion_deg: 4.86     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -4.48  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.190193146  # C calibrated: 1 -> 1.19019 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c1c2
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 0.996209 in [0.25, 4], column 2 (flexion rows) x 0.430094 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 1.19162 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-9.13, -4.154850562]
        - [-8.88, -3.561300482]
        - [-8.64, -2.967750401]
        - [-8.39, -2.374200321]
        - [-7.82, -1.78065024]
        - [-7.12, -1.187100161]
        - [-6.13, -0.5935500803]
        - [0.0, 0.0]
        - [8.38, 0.2562539267]
        - [11.03, 0.5125078535]
        - [12.97, 0.7687617798]
        - [14.21, 1.025015707]
        - [15.17, 1.281269633]
        - [15.91, 1.53752356]
        - [16.71, 1.793777487]
      rom_flexion_deg: 16.71     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -9.13  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.190288187  # C calibrated: 1 -> 1.19029 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c0c1
      table_deg_Nm:  # C calibrated: column 2 (extension rows) x 1.00262 in [0.25, 4], column 2 (flexion rows) x 0.25 in [0.25, 4]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: column 2 x 3.62518 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-14.94, -12.72141707]
        - [-14.54, -10.90407178]
        - [-14.13, -9.086726482]
        - [-13.73, -7.269381186]
        - [-12.79, -5.45203589]
        - [-11.65, -3.634690593]
        - [-10.03, -1.817345297]
        - [0.0, 0.0]
        - [4.71, 0.4531477513]
        - [6.21, 0.9062955022]
        - [7.30, 1.359443254]
        - [7.99, 1.812591004]
        - [8.54, 2.265738756]
        - [8.95, 2.718886508]
        - [9.40, 3.172034258]
      rom_flexion_deg: 9.40     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -14.94  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.346416253  # C calibrated: 1 -> 1.34642 in [0.2, 5]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E one damper coefficient at every joint (the paper's model); docs/model.md §4.8

# Damping c(t), the same at every joint (docs/model.md §4): c0 until onset (no active
# response), rising to c_max at peak, held to hold_end, falling to c_late at
# late, held afterwards. The shape and times are the paper's (P, EMG
# patterns); the levels are placeholders to be calibrated (E): the paper's
# five functions appear only in its Fig. 9.
damping_functions:
  - id: 1
    description: "case 1: moderate reflex"
    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.8   # E placeholder, 0.9 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.9  # E placeholder, c_max / 2
    onset_ms: 80             # P paper: no active response before 80 ms
    peak_ms: 120             # P paper: maximum at 120 ms
    hold_end_ms: 150         # P paper: held to 150 ms
    late_ms: 180             # P paper: falls until 180 ms
  - id: 2
    description: "case 2: weaker reflex"
    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.6   # E placeholder, 0.8 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.8  # E placeholder, c_max / 2
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 3
    description: "case 3: the placeholder levels of docs/model.md §4 (an early prototype turned the head ~65 deg rel. T1 at 250 ms on the synthetic input; this model about 80 deg, still rising: docs/model.md §4.5)"
    c0_Nms_per_rad: 0.5746025145  # C calibrated: 0.560747 -> 0.574603 in [0.05, 3]; iso J 0.0679 (start 0.1299); bobyqa, budget 1500, 696 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was C calibrated: 0.3 -> 0.560747 in [0.05, 3]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 2.0   # E placeholder (docs/model.md §4)
    c_late_Nms_per_rad: 1.0  # E placeholder (docs/model.md §4)
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 4
    description: "case 4: weakest reflex"
    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.4   # E placeholder, 0.7 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.7  # E placeholder, c_max / 2
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 5
    description: "case 5: stronger reflex for the softer neck (s = 0.40)"
    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 2.4   # E placeholder, 1.2 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 1.2  # E placeholder, c_max / 2
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P

# The five validation cases (docs/model.md §5; P structure, E damping values).
cases:
  - {number: 1, initial_flexion_deg: 16, stiffness_scale: 0.65, damping_function: 1}  # P paper: case 1
  - {number: 2, initial_flexion_deg: 16, stiffness_scale: 0.65, damping_function: 2}  # P paper: case 2
  - {number: 3, initial_flexion_deg: 8, stiffness_scale: 0.65, damping_function: 3}   # P paper: case 3
  - {number: 4, initial_flexion_deg: 16, stiffness_scale: 0.65, damping_function: 4}  # P paper: case 4
  - {number: 5, initial_flexion_deg: 8, stiffness_scale: 0.40, damping_function: 5}   # P paper: case 5

# Resolved relative to this file. Its input is SYNTHETIC (docs/model.md §7).
default_loadcase: loadcases/jari_synthetic.yaml
seated_body: hosts/female35_seated.xml  # the seat test's body (docs/model.md §19; written by scripts/seated_bodies.py)

# The injury criteria's numbers of this neck (docs/model.md §10).
# Nkm's intercepts (docs/model.md §10.3): no published
# female intercepts were found, so Schmitt et al.'s (2002) 50th-percentile
# male values are scaled to this neck as FMVSS 208 scales the Nij intercepts
# of the Hybrid III 5th female from the 50th male: force x lambda^2, moment
# x lambda^3 with one length ratio lambda, here the neck-circumference ratio
# lambda = 30.91 / 37.9 = 0.81557 (30.91 cm: the paper, quoting Gordon et al.
# for the 35th-percentile female, P; 37.9 cm: male50.yaml's circumference,
# recalled as the ANSUR 1988 male mean and not verified, E). Tagged E, as a
# value derived from an E one is. The ADSEAT project's suggestion of 40 % lower Nkm
# reference values for female occupants (adseat.eu, "Thresholds") gives
# 507 N, 52.9 and 28.5 N m: within 11 % of these.
injury:
  nkm_intercepts_source: "Schmitt et al. 2002, 50th-percentile male, scaled by the neck-circumference ratio 30.91/37.9 = 0.8156 (shear x lambda^2, moments x lambda^3; the male 37.9 cm unverified, E)"
  nkm_shear_intercept_N: 562        # E 845 N (Schmitt et al. 2002, 50th male) x 0.81557^2 = 562.05, E as derived from lambda's E 37.9 cm; lambda = neck circumference 30.91 cm (paper, P) / 37.9 cm (male50.yaml, E: unverified ANSUR 1988 mean)
  nkm_flexion_intercept_Nm: 47.8    # E 88.1 N m (Schmitt et al. 2002) x 0.81557^3 = 47.79; lambda as above (37.9 cm E)
  nkm_extension_intercept_Nm: 25.8  # E 47.5 N m (Schmitt et al. 2002) x 0.81557^3 = 25.77; lambda as above (37.9 cm E)

# The back of the head for head-restraint contact (docs/model.md §18.1): a
# circle in the head frame (origin the head CG, x forward, z up). The
# 35th-percentile female head is 184.8 mm long (glabella-opisthocranion) and
# 142.5 mm broad (P, the paper's ref. [37]); its height and the offset of the
# opisthocranion from the CG were not found, so the circle is estimated. Its
# top, 105 mm above the CG, stands for the vertex in the restraint's height.
head_contour:
  centre_mm: [-5, 15]  # E 5 mm behind and 15 mm above the CG, so that the rearmost point (opisthocranion) is 95 mm behind the CG: about half the head's length (92.4 mm, D) plus the CG's place a little forward of mid-length
  radius_mm: 90        # E a posterior arc of 85-95 mm radius, near half the head's length (92.4 mm, D)

# The active neck (docs/model.md §17). Sources: see the comments; none of
# these is the seed paper's.
control:
  mode: posture+reflex                 # what runs use unless the load case or --control says otherwise
  posture_kp_Nm_per_rad: 10            # E > 3.8 N m/rad needed (1-DOF pendulum of this head, 4.43 N m/rad of gravity); on the 8-joint chain with a 25 ms delay stable for 6-12 (docs/model.md 17.4)
  posture_kd_Nms_per_rad: 0.4          # E on the 8-joint chain with a 25 ms delay, K_p 10: stable and fastest decay for 0.2-0.5; unstable from 0.7 (the 1-DOF check's 0.9-1.6 excites the light vertebrae's modes through the delay; docs/model.md 17.4)
  posture_delay_ms: 25                 # E short-latency (vestibulocollic) loop: SCM response 22-25 ms to head free fall (Ito et al. 1995, J Physiol 489:911); 20.4-24.9 ms (Corna et al. 1996); 24.0 ms (Aoki et al. 2001)
  activation_time_ms: 10               # E OpenSim first-order activation default (after Thelen 2003, Winters 1995); 12-20 ms in Zajac & Gordon 1989
  deactivation_time_ms: 40             # E OpenSim first-order deactivation default (after Thelen 2003, Winters 1995); 24-200 ms in Zajac & Gordon 1989
  extensor_capacity_Nm: 30             # E female extension strength: Fice et al. 2014 male 51 N m x 0.80 (Vasavada et al. 2008: women 20 % weaker) = 41; 190.8 N at the head (Finnish women, 220 subjects) x 0.13-0.15 m = 25-29; range 20-41
  flexor_capacity_Nm: 18               # E female flexion strength: Fice et al. 2014 male 30 N m x 0.68 (Vasavada et al. 2008: 32 % weaker) = 20; 73.8 N x 0.13-0.15 m = 10-11; flexor/extensor ratio 0.6 (Garces et al. 2002, Jordan et al. 1999)
  onset_threshold_mps2: 2.0            # E the onset of T1's acceleration: 0.2 g, above the noise of a sled-test accelerometer and below every pulse's early rise; a definition, no source
  reflex_delay_ms: 50                  # E neck EMG onsets 65.6 ms (Magnusson et al. 1999) and 67-75 ms (Siegmund et al. 2003) after the sled's onset, less T1's ~20 ms lag behind the sled (docs/model.md 7, synthetic JARI input)
  reflex_excitation: 0.3               # E neck muscles up to 31 % MVC in volunteers' low-speed impacts (Kumar et al. 2005, most muscles; 61 % the largest)
  reflex_stiffness_Nm_per_rad: 30      # E the extensors' capacity (30 N m) reached 1 rad from the initial posture at full activation; no source
  reflex_c_max_Nms_per_rad: 2.0        # E docs/model.md 4's placeholder c_max (the paper's damping peak shown only in its Fig. 6); no per-joint literature value
