# female35_perlevel.yaml - female35.yaml with each joint its own torque-angle
# curve and range of motion (docs/model.md §4.6: stiffness.levels), C0-C1 and
# C1-C2 distinct from the subaxial levels; every other number as in
# female35.yaml, the paper's uniform model, which stays the model of record
# for its five cases. The start of the per-level passive calibration
# (models/female35_passive_perlevel.yaml, docs/calibration.md).
#
# Units are in the key names. Every physical number carries a provenance tag
# in a trailing comment (the loader rejects a number without one):
#   P  stated in the paper's text (exact; do not change without cause)
#   D  derived from P values (the derivation follows the tag)
#   E  a literature estimate or placeholder (the paper shows it only in a
#      figure or table that is not available); reports mark these as estimates.
# Frames and signs (docs/model.md §1): model frame x forward, z up, flexion positive.
#
# Derived by the loader, not stored here (D):
#   segment masses = neck mass x h / sum h: 0.663 x 14.5 / 101.0 = 0.09518 kg
#     (C1, C2), 0.663 x 14.4 / 101.0 = 0.09453 kg (C3..C7);
#   segment pitch inertia m(3r^2 + h^2)/12 = 0.09518 x (3 x 49.2^2 + 14.5^2)
#     / 12 mm^2 = 5.93e-5 kg m^2 (C1, C2), 5.88e-5 kg m^2 (C3..C7);
#   arc angle sum h / R = 101.0 / 228.75 = 0.44153 rad = 25.30 deg (used),
#     slightly less than the 25.96 deg drawn in the paper (arc length 103.6 mm);
#   chord 2R sin(25.30 deg / 2) = 100.18 mm; OC on T1's z axis at
#     z = 20 + sqrt(100.18^2 - 25^2) = 117.01 mm in T1's frame.

model: female35_perlevel
description: "35th-percentile female head-neck model (160 cm, 50 kg), rear impact, each joint its own curve and range of motion (estimated, per-level literature)"

anthropometry:
  stature_cm: 160          # P paper: 160 cm stature
  body_mass_kg: 50         # P paper: 50 kg body mass (BMI 20)
  density_g_cm3: 0.91      # P paper: uniform density 0.91 g/cm3

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 3.47            # P paper: head mass 3.47 kg
  pitch_inertia_kgm2: 0.0157  # E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
  cg_from_oc_mm: [12, 33]  # E head CG relative to the occipital condyles, model frame (x, z)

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
  c7t1_joint_mm: [-25, 20]            # E C7/T1 joint in T1's anatomical frame (x, z)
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
  stop_torque_Nm: 5                 # E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
  stop_depth_deg: 3                 # E reference penetration (Stemper et al. 2004: lower segments 7-10 deg past a 7.5 deg RoM)
  stop_exponent: 3                  # E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
  stop_dissipation_s_per_rad: 0.2   # E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)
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
      table_deg_Nm:  # E as C6-C7: no per-level data for C7-T1 (Nightingale 2007 C6-C7 average, male); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.5]
        - [-6.51, -3]
        - [-6.02, -2.5]
        - [-5.31, -2]
        - [-4.52, -1.5]
        - [-3.55, -1]
        - [-2.22, -0.5]
        - [0.0, 0.0]
        - [2.61, 0.5]
        - [3.69, 1]
        - [4.55, 1.5]
        - [5.26, 2]
        - [5.82, 2.5]
        - [6.31, 3]
        - [6.79, 3.5]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c6c7
      table_deg_Nm:  # E Nightingale et al. 2007 C6-C7 osteoligamentous average, male (saferhbm/validation digitisation); (0, 0) P: M(0) = 0, monotone
        - [-7.05, -3.5]
        - [-6.51, -3]
        - [-6.02, -2.5]
        - [-5.31, -2]
        - [-4.52, -1.5]
        - [-3.55, -1]
        - [-2.22, -0.5]
        - [0.0, 0.0]
        - [2.61, 0.5]
        - [3.69, 1]
        - [4.55, 1.5]
        - [5.26, 2]
        - [5.82, 2.5]
        - [6.31, 3]
        - [6.79, 3.5]
      rom_flexion_deg: 6.79     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.05  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c5c6
      table_deg_Nm:  # E Nightingale et al. 2007 C4-C5 average, male, angles x 0.9229 (flexion) / 0.8528 (extension): the C5-C6/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-7.31, -3.5]
        - [-6.84, -3]
        - [-6.30, -2.5]
        - [-5.64, -2]
        - [-4.87, -1.5]
        - [-3.86, -1]
        - [-2.52, -0.5]
        - [0.0, 0.0]
        - [3.64, 0.5]
        - [5.20, 1]
        - [5.97, 1.5]
        - [6.69, 2]
        - [7.22, 2.5]
        - [7.62, 3]
        - [8.07, 3.5]
      rom_flexion_deg: 8.07     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -7.31  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c4c5
      table_deg_Nm:  # E Nightingale et al. 2007 C4-C5 osteoligamentous average, male (the reference curve's source); (0, 0) P: M(0) = 0, monotone
        - [-8.57, -3.5]
        - [-8.02, -3]
        - [-7.39, -2.5]
        - [-6.61, -2]
        - [-5.71, -1.5]
        - [-4.53, -1]
        - [-2.96, -0.5]
        - [0.0, 0.0]
        - [3.95, 0.5]
        - [5.63, 1]
        - [6.47, 1.5]
        - [7.25, 2]
        - [7.82, 2.5]
        - [8.26, 3]
        - [8.75, 3.5]
      rom_flexion_deg: 8.75     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -8.57  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c3c4
      table_deg_Nm:  # E Nightingale et al. 2007 C4-C5 average, male, angles x 0.8057 (flexion) / 0.6009 (extension): the C3-C4/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-5.15, -3.5]
        - [-4.82, -3]
        - [-4.44, -2.5]
        - [-3.97, -2]
        - [-3.43, -1.5]
        - [-2.72, -1]
        - [-1.78, -0.5]
        - [0.0, 0.0]
        - [3.18, 0.5]
        - [4.54, 1]
        - [5.21, 1.5]
        - [5.84, 2]
        - [6.30, 2.5]
        - [6.65, 3]
        - [7.05, 3.5]
      rom_flexion_deg: 7.05     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -5.15  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c2c3
      table_deg_Nm:  # E Nightingale et al. 2007 C4-C5 average, male, angles x 0.5561 (flexion) / 0.5223 (extension): the C2-C3/C4-C5 rotation ratios at 1 N m of Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-4.48, -3.5]
        - [-4.19, -3]
        - [-3.86, -2.5]
        - [-3.45, -2]
        - [-2.98, -1.5]
        - [-2.36, -1]
        - [-1.55, -0.5]
        - [0.0, 0.0]
        - [2.20, 0.5]
        - [3.13, 1]
        - [3.60, 1.5]
        - [4.03, 2]
        - [4.35, 2.5]
        - [4.59, 3]
        - [4.86, 3.5]
      rom_flexion_deg: 4.86     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -4.48  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c1c2
      table_deg_Nm:  # E Nightingale et al. 2007 O-C2 average, male, angles x 0.6399 (flexion) / 0.3794 (extension): C1-C2's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-9.13, -3.5]
        - [-8.88, -3]
        - [-8.64, -2.5]
        - [-8.39, -2]
        - [-7.82, -1.5]
        - [-7.12, -1]
        - [-6.13, -0.5]
        - [0.0, 0.0]
        - [8.38, 0.5]
        - [11.03, 1]
        - [12.97, 1.5]
        - [14.21, 2]
        - [15.17, 2.5]
        - [15.91, 3]
        - [16.71, 3.5]
      rom_flexion_deg: 16.71     # E the curve's rotation at +3.5 N m (Nightingale et al. 2007 test range; see above)
      rom_extension_deg: -9.13  # E the curve's rotation at -3.5 N m (see above)
      damping_factor: 1.0     # E one damper coefficient at every joint (the paper's model); docs/model.md §4.8
    - joint: c0c1
      table_deg_Nm:  # E Nightingale et al. 2007 O-C2 average, male, angles x 0.3601 (flexion) / 0.6206 (extension): C0-C1's share of O-C2 at 1 N m, Panjabi et al. 2001 (D); (0, 0) P: M(0) = 0, monotone
        - [-14.94, -3.5]
        - [-14.54, -3]
        - [-14.13, -2.5]
        - [-13.73, -2]
        - [-12.79, -1.5]
        - [-11.65, -1]
        - [-10.03, -0.5]
        - [0.0, 0.0]
        - [4.71, 0.5]
        - [6.21, 1]
        - [7.30, 1.5]
        - [7.99, 2]
        - [8.54, 2.5]
        - [8.95, 3]
        - [9.40, 3.5]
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
    c0_Nms_per_rad: 0.3      # E placeholder baseline (docs/model.md §4)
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
