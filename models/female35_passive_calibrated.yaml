# female35_passive_calibrated.yaml - female35 with 12 estimated parameters CALIBRATED (tag C, docs/model.md §16)
# against stemper2004_passive (stemper2004/corridors.csv, Stemper).
# A fit to a data set is not a validation of the model on it: the validation sets
# below were never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input).
# Only case 3 under the fit sets' load cases was fitted; the calibrated values are
# shared by every case of the model, whose other cases are therefore not calibrated.
#
# Written by: headneck calibrate models/female35.yaml --loadcase models/loadcases/stemper2004_passive.yaml --validate-on models/loadcases/humm2021_female_passive.yaml --param damping_functions[2].c0_Nms_per_rad=0.05:3 --param stiffness.table_deg_Nm[][1]=1:2.5 --param stiffness.rom_extension_deg=-12:-5 --param stiffness.rom_flexion_deg=4:10 --param stiffness.stop_torque_Nm=0.5:40 --param stiffness.stop_exponent=1.5:6 --param stiffness.stop_dissipation_s_per_rad=0:3 --param head.pitch_inertia_kgm2=0.012:0.020 --param head.cg_from_oc_mm[0]=6:18 --param head.cg_from_oc_mm[1]=25:40 --param t1.c7t1_joint_mm[0]=-35:-15 --param t1.c7t1_joint_mm[1]=10:30 --weight head_rel_t1_deg=3 --no-worse 0.5 --peak-limit head_rel_t1_deg --peak-limit head_x_rel_t1_mm --algorithm crs2+bobyqa --budget 2000 --seed 1 --name female35_passive_calibrated --out models/female35_passive_calibrated.yaml
# Source: models/female35.yaml (its header explains the P/D/E tags and derivations; every
#   number not listed below is as there).
# Run: started 2026-12-16 16:38:40 UTC, ended 2026-12-16 16:41:25 UTC; 1515 evaluations in 165.4 s wall (1 thread).
# Algorithm: crs2+bobyqa (NLopt 2.7.1; stage 1: 1334 evaluations, crs2: MAXEVAL_REACHED; stage 2: 180 evaluations, bobyqa: SUCCESS), budget 2000, seed 1, xtol_rel 0.0001 on the unit cube of the bounds.
# Objective iso (minimised):
#   J = 1 - sum_k w_k R_k / sum_k w_k over the fit sets' corridor channels (ISO/TS 18571 R, each against its reference: the set's mean curve where it gives one, else the corridor mean)
#   weights w: head_rel_t1_deg 3; others 1
#   + peak limit: 1 x sum over head_rel_t1_deg, head_x_rel_t1_mm of max(0, |peak| / limit - 1), |peak| the largest |value| over the whole run (not only the window), limit = 1.1 x the corridor's largest |bound| over the window
#   + no channel worse: 0.5 x sum over weighted channels of max(0, R at the start - R)
#   start J = 0.7164 (penalty 0.4009); calibrated J = 0.2441 (penalty 0.0379), evaluation 1512.
# Fit sets:
#   stemper2004_passive (load case models/loadcases/stemper2004_passive.yaml; corridors models/stemper2004/corridors.csv, source Stemper; case 3; window 0-126 ms)
# Parameters (file value -> calibrated, bounds; tag and source before):
#   damping_functions[2].c0_Nms_per_rad 0.3 -> 0.742608 [0.05, 3]; was E placeholder baseline (docs/model.md §4)
#   stiffness.table_deg_Nm[][1] (factor) 1 -> 1.00001 [1, 2.5]; was E Nightingale et al. 2007, C4-C5 osteoligamentous average, male; (0, 0) P: M(0) = 0, monotone
#   stiffness.rom_extension_deg -7.5 -> -5.99031 [-12, -5]; was E per joint (see rom_flexion_deg)
#   stiffness.rom_flexion_deg 7 -> 9.87174 [4, 10]; was E per joint; 8 joints ~116 deg in all vs ~128 deg active female RoM (Sforza et al. 2009)
#   stiffness.stop_torque_Nm 5 -> 14.1036 [0.5, 40]; was E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
#   stiffness.stop_exponent 3 -> 5.99941 [1.5, 6]; was E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
#   stiffness.stop_dissipation_s_per_rad 0.2 -> 2.99957 [0, 3]; was E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)
#   head.pitch_inertia_kgm2 0.0157 -> 0.0199704 [0.012, 0.02]; was E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
#   head.cg_from_oc_mm[0] 12 -> 17.9859 [6, 18]; was E head CG relative to the occipital condyles, model frame (x, z)
#   head.cg_from_oc_mm[1] 33 -> 25.0004 [25, 40]; was E head CG relative to the occipital condyles, model frame (x, z)
#   t1.c7t1_joint_mm[0] -25 -> -34.9957 [-35, -15]; was E C7/T1 joint in T1's anatomical frame (x, z)
#   t1.c7t1_joint_mm[1] 20 -> 10.0202 [10, 30]; was E C7/T1 joint in T1's anatomical frame (x, z)
# ISO/TS 18571 R, before -> after:
#   stemper2004_passive (fit set):
#     c2c3_deg           0.291 -> 0.631
#     c3c4_deg           0.456 -> 0.488
#     c4c5_deg           0.850 -> 0.834
#     c5c6_deg           0.711 -> 0.786
#     c6c7_deg           0.746 -> 0.686
#     head_rel_t1_deg    0.743 -> 0.945
#     head_x_rel_t1_mm   0.879 -> 0.885
#     mean               0.668 -> 0.751
#   humm2021_female_passive (VALIDATION set, never seen by the objective (not independent: it shares Stemper's laboratory and pulse, the same corridor file and T1 input)):
#     c2c3_deg           0.481 -> 0.739
#     c3c4_deg           0.482 -> 0.500
#     c4c5_deg           0.893 -> 0.827
#     c5c6_deg           0.808 -> 0.860
#     c6c7_deg           0.796 -> 0.673
#     mean               0.692 -> 0.720
# Peaks over the whole run, before -> after (limit):
#   stemper2004_passive c2c3_deg           11.67 -> 8.554 (no limit)
#   stemper2004_passive c3c4_deg           11.87 -> 8.613 (no limit)
#   stemper2004_passive c4c5_deg           12.05 -> 8.657 (no limit)
#   stemper2004_passive c5c6_deg           12.18 -> 8.691 (no limit)
#   stemper2004_passive c6c7_deg           12.27 -> 8.714 (no limit)
#   stemper2004_passive head_rel_t1_deg    94.93 -> 68.79 (68.79)
#   stemper2004_passive head_x_rel_t1_mm   -119.6 -> -92.51 (117.1)
# Log: models/female35_passive_calibrated.log.csv (every evaluation: objective, parameters, R and peaks).
# Tags: P paper, D derived, E estimate, C calibrated here (its comment names the
#   data, objective, algorithm, budget, final objective and the value before).

model: female35_passive_calibrated
description: "35th-percentile female head-neck model (160 cm, 50 kg), rear impact, 12 estimated parameters CALIBRATED (C) against stemper2004_passive"

anthropometry:
  stature_cm: 160          # P paper: 160 cm stature
  body_mass_kg: 50         # P paper: 50 kg body mass (BMI 20)
  density_g_cm3: 0.91      # P paper: uniform density 0.91 g/cm3

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 3.47            # P paper: head mass 3.47 kg
  pitch_inertia_kgm2: 0.01997041967  # C calibrated: 0.0157 -> 0.0199704 in [0.012, 0.02]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
  cg_from_oc_mm: [17.9858934, 25.00040058]  # C calibrated: [0] 12 -> 17.9859 in [6, 18], [1] 33 -> 25.0004 in [25, 40]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E head CG relative to the occipital condyles, model frame (x, z)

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
  c7t1_joint_mm: [-34.99572064, 10.02016692]  # C calibrated: [0] -25 -> -34.9957 in [-35, -15], [1] 20 -> 10.0202 in [10, 30]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E C7/T1 joint in T1's anatomical frame (x, z)
  accelerometer_origin_mm: [-60, 10]  # E skin over the T1 spinous process, T1's frame (x, z)

stiffness:
  # The same curve at every joint, scaled by each case's s (docs/model.md §4).
  table_deg_Nm:  # C calibrated: column 2 x 1.00001 in [1, 2.5]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Nightingale et al. 2007, C4-C5 osteoligamentous average, male; (0, 0) P: M(0) = 0, monotone
    - [-8.6, -3.500032133]
    - [-8.0, -3.000027543]
    - [-7.4, -2.500022952]
    - [-6.6, -2.000018362]
    - [-5.7, -1.500013771]
    - [-4.5, -1.000009181]
    - [-3.0, -0.5000045904]
    - [0.0, 0.0]
    - [3.9, 0.5000045904]
    - [5.6, 1.000009181]
    - [6.5, 1.500013771]
    - [7.2, 2.000018362]
    - [7.8, 2.500022952]
    - [8.3, 3.000027543]
    - [8.7, 3.500032133]
  rom_flexion_deg: 9.871736047      # C calibrated: 7 -> 9.87174 in [4, 10]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E per joint; 8 joints ~116 deg in all vs ~128 deg active female RoM (Sforza et al. 2009)
  rom_extension_deg: -5.990306223   # C calibrated: -7.5 -> -5.99031 in [-12, -5]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E per joint (see rom_flexion_deg)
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
  stop_torque_Nm: 14.10361883       # C calibrated: 5 -> 14.1036 in [0.5, 40]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
  stop_depth_deg: 3                 # E reference penetration (Stemper et al. 2004: lower segments 7-10 deg past a 7.5 deg RoM)
  stop_exponent: 5.999409852        # C calibrated: 3 -> 5.99941 in [1.5, 6]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
  stop_dissipation_s_per_rad: 2.999565788  # C calibrated: 0.2 -> 2.99957 in [0, 3]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)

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
    c0_Nms_per_rad: 0.7426077812  # C calibrated: 0.3 -> 0.742608 in [0.05, 3]; iso J 0.2441 (start 0.7164); crs2+bobyqa, budget 2000, 1515 evaluations; fit to stemper2004_passive (stemper2004/corridors.csv, Stemper); was E placeholder baseline (docs/model.md §4)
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
injury:
  nkm_intercepts_source: "Schmitt et al. 2002, 50th-percentile male, scaled by the neck-circumference ratio 30.91/37.9 = 0.8156 (shear x lambda^2, moments x lambda^3; the male 37.9 cm unverified, E)"
  nkm_shear_intercept_N: 562        # E 845 N (Schmitt et al. 2002, 50th male) x 0.81557^2 = 562.05, E as derived from lambda's E 37.9 cm; lambda = neck circumference 30.91 cm (paper, P) / 37.9 cm (male50.yaml, E: unverified ANSUR 1988 mean)
  nkm_flexion_intercept_Nm: 47.8    # E 88.1 N m (Schmitt et al. 2002) x 0.81557^3 = 47.79; lambda as above (37.9 cm E)
  nkm_extension_intercept_Nm: 25.8  # E 47.5 N m (Schmitt et al. 2002) x 0.81557^3 = 25.77; lambda as above (37.9 cm E)
