# female35_passive_perlevel_stage1.yaml - female35_perlevel with 16 estimated parameters CALIBRATED (tag C, docs/model.md §16)
# against stemper2004_passive (stemper2004/corridors.csv, Stemper).
# A fit to a data set is not a validation of the model on it: the validation sets
# below were never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input).
# Only case 3 under the fit sets' load cases was fitted; the calibrated values are
# shared by every case of the model, whose other cases are therefore not calibrated.
#
# Written by: headneck calibrate models/female35_perlevel.yaml --loadcase models/loadcases/stemper2004_passive.yaml --validate-on models/loadcases/humm2021_female_passive.yaml --param damping_functions[2].c0_Nms_per_rad=0.05:3 --param stiffness.levels[0].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[1].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[2].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[3].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[4].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[5].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[6].table_deg_Nm[][1]=0.3:4 --param stiffness.levels[7].table_deg_Nm[][1]=0.3:4 --param stiffness.stop_torque_Nm=0.1:40 --param stiffness.stop_exponent=1.5:6 --param stiffness.stop_dissipation_s_per_rad=0:3 --param head.pitch_inertia_kgm2=0.012:0.020 --param head.cg_from_oc_mm[0]=6:18 --param head.cg_from_oc_mm[1]=25:40 --param t1.c7t1_joint_mm[0]=-35:-15 --weight head_rel_t1_deg=3 --weight c3c4_deg=2 --no-peak-limit --stop-share-limit 0.3 --extension-bound 1 --algorithm crs2+bobyqa --budget 3000 --seed 2 --name female35_passive_perlevel_stage1 --out models/female35_passive_perlevel_stage1.yaml --quiet
# Source: models/female35_perlevel.yaml (its header explains the P/D/E tags and derivations; every
#   number not listed below is as there).
# Run: started 2026-12-24 06:10:54 UTC, ended 2026-12-24 06:13:57 UTC; 2225 evaluations in 182.2 s wall (1 thread).
# Algorithm: crs2+bobyqa (NLopt 2.7.1; stage 1: 2000 evaluations, crs2: MAXEVAL_REACHED; stage 2: 224 evaluations, bobyqa: SUCCESS), budget 3000, seed 2, xtol_rel 0.0001 on the unit cube of the bounds.
# Objective iso (minimised):
#   J = 1 - sum_k w_k R_k / sum_k w_k over the fit sets' corridor channels (ISO/TS 18571 R, each against its reference: the set's mean curve where it gives one, else the corridor mean)
#   weights w: head_rel_t1_deg 3, c3c4_deg 2; others 1
#   no peak limit (--no-peak-limit)
#   + stop share: 1 x sum over fit sets and joints of max(0, share - 0.3), share the part of the joint's passive elastic torque (curve plus end stop) its stop carries at the head's peak extension rel. T1 (docs/model.md 4.7; the bound of issue 23 item 4: a peak set by the tissues, not by the stops)
#   + extension bound: 1 x sum over fit sets of max(0, E / bound - 1), E the head's peak extension rel. T1 from neutral over the whole run, bound the sum of the joints' extension limits (the model's ranges of motion) + 2 deg per joint (docs/model.md 4.7; issue 23 item 4), not a corridor value
#   start J = 3.2607 (penalty 2.9387); calibrated J = 0.1479 (penalty 0.0000), evaluation 2214.
# Fit sets:
#   stemper2004_passive (load case models/loadcases/stemper2004_passive.yaml; corridors models/stemper2004/corridors.csv, source Stemper; case 3; window 0-126 ms)
# Parameters (file value -> calibrated, bounds; tag and source before):
#   damping_functions[2].c0_Nms_per_rad 0.3 -> 0.560747 [0.05, 3]; was E placeholder baseline (docs/model.md §4)
#   stiffness.levels[0].table_deg_Nm[][1] (factor) 1 -> 1.08825 [0.3, 4]; was E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[1].table_deg_Nm[][1] (factor) 1 -> 1.04253 [0.3, 4]; was E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[2].table_deg_Nm[][1] (factor) 1 -> 1.19409 [0.3, 4]; was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[3].table_deg_Nm[][1] (factor) 1 -> 3.13626 [0.3, 4]; was E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[4].table_deg_Nm[][1] (factor) 1 -> 3.67678 [0.3, 4]; was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[5].table_deg_Nm[][1] (factor) 1 -> 3.99885 [0.3, 4]; was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[6].table_deg_Nm[][1] (factor) 1 -> 1.19162 [0.3, 4]; was E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.levels[7].table_deg_Nm[][1] (factor) 1 -> 3.62518 [0.3, 4]; was E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
#   stiffness.stop_torque_Nm 5 -> 0.10002 [0.1, 40]; was E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
#   stiffness.stop_exponent 3 -> 5.96679 [1.5, 6]; was E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
#   stiffness.stop_dissipation_s_per_rad 0.2 -> 2.99951 [0, 3]; was E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)
#   head.pitch_inertia_kgm2 0.0157 -> 0.0199968 [0.012, 0.02]; was E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
#   head.cg_from_oc_mm[0] 12 -> 17.9993 [6, 18]; was E head CG relative to the occipital condyles, model frame (x, z)
#   head.cg_from_oc_mm[1] 33 -> 25 [25, 40]; was E head CG relative to the occipital condyles, model frame (x, z)
#   t1.c7t1_joint_mm[0] -25 -> -34.9929 [-35, -15]; was E C7/T1 joint in T1's anatomical frame (x, z)
# ISO/TS 18571 R, before -> after:
#   stemper2004_passive (fit set):
#     c2c3_deg           0.425 -> 0.840
#     c3c4_deg           0.430 -> 0.669
#     c4c5_deg           0.830 -> 0.692
#     c5c6_deg           0.724 -> 0.923
#     c6c7_deg           0.760 -> 0.900
#     head_rel_t1_deg    0.768 -> 0.964
#     head_x_rel_t1_mm   0.876 -> 0.935
#     mean               0.688 -> 0.846
#   humm2021_female_passive (VALIDATION set, never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input)):
#     c2c3_deg           0.664 -> 0.645
#     c3c4_deg           0.446 -> 0.552
#     c4c5_deg           0.871 -> 0.689
#     c5c6_deg           0.840 -> 0.845
#     c6c7_deg           0.787 -> 0.824
#     mean               0.722 -> 0.711
# Peaks over the whole run, before -> after (limit):
#   stemper2004_passive c2c3_deg           7.968 -> 4.021 (no limit)
#   stemper2004_passive c3c4_deg           8.91 -> 5.073 (no limit)
#   stemper2004_passive c4c5_deg           12.67 -> 9.535 (no limit)
#   stemper2004_passive c5c6_deg           11.51 -> 12.05 (no limit)
#   stemper2004_passive c6c7_deg           11.38 -> 12.18 (no limit)
#   stemper2004_passive head_rel_t1_deg    94.13 -> 79.68 (no limit)
#   stemper2004_passive head_x_rel_t1_mm   -115.5 -> -107.5 (no limit)
# Log: models/female35_passive_perlevel_stage1.log.csv (every evaluation: objective, parameters, R and peaks).
# Tags: P paper, D derived, E estimate, C calibrated here (its comment names the
#   data, objective, algorithm, budget, final objective and the value before).

model: female35_passive_perlevel_stage1
description: "35th-percentile female head-neck model (160 cm, 50 kg), rear impact, each joint its own curve and range of motion (estimated, per-level literature), 16 estimated parameters CALIBRATED (C) against stemper2004_passive"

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
      table_deg_Nm:  # C calibrated: column 2 x 1.08825 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.808863981]
        - [-6.51, -3.264740555]
        - [-6.02, -2.720617129]
        - [-5.31, -2.176493703]
        - [-4.52, -1.632370277]
        - [-3.55, -1.088246852]
        - [-2.22, -0.5441234258]
        - [0.0, 0.0]
        - [2.61, 0.5441234258]
        - [3.69, 1.088246852]
        - [4.55, 1.632370277]
        - [5.26, 2.176493703]
        - [5.82, 2.720617129]
        - [6.31, 3.264740555]
        - [6.79, 3.808863981]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c6c7
      table_deg_Nm:  # C calibrated: column 2 x 1.04253 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.648870049]
        - [-6.51, -3.127602899]
        - [-6.02, -2.606335749]
        - [-5.31, -2.085068599]
        - [-4.52, -1.563801449]
        - [-3.55, -1.0425343]
        - [-2.22, -0.5212671498]
        - [0.0, 0.0]
        - [2.61, 0.5212671498]
        - [3.69, 1.0425343]
        - [4.55, 1.563801449]
        - [5.26, 2.085068599]
        - [5.82, 2.606335749]
        - [6.31, 3.127602899]
        - [6.79, 3.648870049]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c5c6
      table_deg_Nm:  # C calibrated: column 2 x 1.19409 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-7.31, -4.179318208]
        - [-6.84, -3.58227275]
        - [-6.30, -2.985227292]
        - [-5.64, -2.388181833]
        - [-4.87, -1.791136375]
        - [-3.86, -1.194090917]
        - [-2.52, -0.5970454583]
        - [0.0, 0.0]
        - [3.64, 0.5970454583]
        - [5.20, 1.194090917]
        - [5.97, 1.791136375]
        - [6.69, 2.388181833]
        - [7.22, 2.985227292]
        - [7.62, 3.58227275]
        - [8.07, 4.179318208]
      rom_flexion_deg: 8.07     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.31  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c4c5
      table_deg_Nm:  # C calibrated: column 2 x 3.13626 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
        - [-8.57, -10.97691001]
        - [-8.02, -9.408780012]
        - [-7.39, -7.84065001]
        - [-6.61, -6.272520008]
        - [-5.71, -4.704390006]
        - [-4.53, -3.136260004]
        - [-2.96, -1.568130002]
        - [0.0, 0.0]
        - [3.95, 1.568130002]
        - [5.63, 3.136260004]
        - [6.47, 4.704390006]
        - [7.25, 6.272520008]
        - [7.82, 7.84065001]
        - [8.26, 9.408780012]
        - [8.75, 10.97691001]
      rom_flexion_deg: 8.75     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -8.57  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c3c4
      table_deg_Nm:  # C calibrated: column 2 x 3.67678 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-5.15, -12.86873348]
        - [-4.82, -11.03034298]
        - [-4.44, -9.191952485]
        - [-3.97, -7.353561988]
        - [-3.43, -5.515171491]
        - [-2.72, -3.676780994]
        - [-1.78, -1.838390497]
        - [0.0, 0.0]
        - [3.18, 1.838390497]
        - [4.54, 3.676780994]
        - [5.21, 5.515171491]
        - [5.84, 7.353561988]
        - [6.30, 9.191952485]
        - [6.65, 11.03034298]
        - [7.05, 12.86873348]
      rom_flexion_deg: 7.05     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -5.15  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c2c3
      table_deg_Nm:  # C calibrated: column 2 x 3.99885 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-4.48, -13.99598572]
        - [-4.19, -11.99655919]
        - [-3.86, -9.997132656]
        - [-3.45, -7.997706125]
        - [-2.98, -5.998279593]
        - [-2.36, -3.998853062]
        - [-1.55, -1.999426531]
        - [0.0, 0.0]
        - [2.20, 1.999426531]
        - [3.13, 3.998853062]
        - [3.60, 5.998279593]
        - [4.03, 7.997706125]
        - [4.35, 9.997132656]
        - [4.59, 11.99655919]
        - [4.86, 13.99598572]
      rom_flexion_deg: 4.86     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -4.48  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c1c2
      table_deg_Nm:  # C calibrated: column 2 x 1.19162 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-9.13, -4.170662621]
        - [-8.88, -3.574853675]
        - [-8.64, -2.979044729]
        - [-8.39, -2.383235783]
        - [-7.82, -1.787426837]
        - [-7.12, -1.191617892]
        - [-6.13, -0.5958089458]
        - [0.0, 0.0]
        - [8.38, 0.5958089458]
        - [11.03, 1.191617892]
        - [12.97, 1.787426837]
        - [14.21, 2.383235783]
        - [15.17, 2.979044729]
        - [15.91, 3.574853675]
        - [16.71, 4.170662621]
      rom_flexion_deg: 16.71     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -9.13  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c0c1
      table_deg_Nm:  # C calibrated: column 2 x 3.62518 in [0.3, 4]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-14.94, -12.68813703]
        - [-14.54, -10.87554603]
        - [-14.13, -9.062955023]
        - [-13.73, -7.250364018]
        - [-12.79, -5.437773014]
        - [-11.65, -3.625182009]
        - [-10.03, -1.812591005]
        - [0.0, 0.0]
        - [4.71, 1.812591005]
        - [6.21, 3.625182009]
        - [7.30, 5.437773014]
        - [7.99, 7.250364018]
        - [8.54, 9.062955023]
        - [8.95, 10.87554603]
        - [9.40, 12.68813703]
      rom_flexion_deg: 9.40     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -14.94  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8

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
    c0_Nms_per_rad: 0.5607474768  # C calibrated: 0.3 -> 0.560747 in [0.05, 3]; iso J 0.1479 (start 3.2607); crs2+bobyqa, budget 3000, 2225 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E placeholder baseline (docs/model.md §4)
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
