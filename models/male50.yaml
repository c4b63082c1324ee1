# male50.yaml - an average (50th-percentile) male head-neck model for
# rear-impact simulation, in the structure of female35.yaml (docs/model.md §2-§5,
# §15): the reference the paper scaled its female stiffness from (Himmetoglu
# et al., the paper's refs. [3] and [26]).
#
# Units are in the key names. Every physical number carries a provenance tag
# in a trailing comment (the loader rejects a number without one). In THIS
# file the tags mean:
#   P  stated in the cited published source for the 50th-percentile male
#      (the source is named after the tag);
#   D  derived from other values in this file (the derivation follows);
#   E  an estimate: not published for the 50th male in a source at hand, or
#      not verified against its source here; the reasoning follows. A value
#      derived from an E value is E too. Reports mark these as estimates.
# Himmetoglu's own numbers (head, neck geometry, torque-angle curve, damping)
# could not be found, so none is tagged P from them; published 50th-male
# values stand in where found, estimates otherwise. Searched (2026-12): only
# the abstracts of the two papers are at hand, in the Loughborough University
# repository: Himmetoglu, Acar, Bouazza-Marouf, Taylor, "A multi-body
# head-and-neck model for simulation of rear impact in cars" (the 50th-male
# head-neck model, validated against the JARI volunteer sled tests;
# https://repository.lboro.ac.uk/articles/A_multi-body_head-and-neck_model_for_simulation_of_rear_impact_in_cars/9564980)
# and "A multi-body human model for rear-impact simulation" (the whole body,
# seven JARI volunteers at 8 km/h, rigid seat, no head restraint;
# https://repository.lboro.ac.uk/articles/A_multi-body_human_model_for_rear-impact_simulation/9575684).
# Neither abstract gives a mass, a dimension, a torque-angle point or a
# damping value; the full texts were not available.
#
# What differs from female35.yaml (the same keys; `--case N` is the same
# scenario for both models):
#   - body, head and neck sizes are the male's (below);
#   - stiffness: the male curve is used at scale 1.0. The paper multiplied the
#     male torque by 0.65 (cases 1-4) or 0.40 (case 5) for the female, so the
#     male cases use 0.65 / 0.65 = 1.0 and 0.40 / 0.65 = 0.615: the same
#     relative softening in case 5;
#   - damping: female35's placeholder levels divided by 0.65, so that every
#     case keeps the female's ratio of damping to stiffness; the EMG timing
#     (80, 120, 150, 180 ms) is the same (reflex timing is physiological);
#   - initial flexions (16, 16, 8, 16, 8 deg) and damping function ids are
#     the paper's female cases, kept so that case N is the same scenario.
#
# Derived by the loader, not stored here (D):
#   segment masses = neck mass x h / sum h: 1.15 x 15.86 / 110.47 = 0.1651 kg
#     (C1, C2), 1.15 x 15.75 / 110.47 = 0.1640 kg (C3..C7);
#   segment pitch inertia m(3r^2 + h^2)/12 = 0.1651 x (3 x 60.32^2 + 15.86^2)
#     / 12 mm^2 = 1.536e-4 kg m^2 (C1, C2), 1.525e-4 kg m^2 (C3..C7);
#   arc angle sum h / R = 110.47 / 250.2 = 0.44152 rad = 25.30 deg (used);
#   chord 2R sin(25.30 deg / 2) = 109.57 mm; OC on T1's z axis at
#     z = 21.88 + sqrt(109.57^2 - 27.34^2) = 127.98 mm in T1's frame.

model: male50
description: "50th-percentile male head-neck model (175 cm, 78 kg), rear impact"

anthropometry:
  stature_cm: 175          # P Hybrid III 50th male (NHTSA): 5 ft 9 in = 175 cm; Schneider et al. 1983 mid-size target 175.3 cm (VIVA+ 50M documentation)
  body_mass_kg: 78         # P Hybrid III 50th male (NHTSA): about 78 kg (172 lb)
  density_g_cm3: 0.91      # E female35's uniform density (paper, EvaRID [22]); no male value for this approximation found; used for the neck mass below

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 4.42            # P Yoganandan et al. 2009 (data of Plaga et al. 2005), 50th male head, as tabulated by the VIVA+ 50M model documentation
  pitch_inertia_kgm2: 0.023323 # P Yoganandan et al. 2009 / Plaga et al. 2005, 50th male Iyy 23323 kg mm2 about the CG (VIVA+ 50M documentation)
  cg_from_oc_mm: [13.0, 35.8]  # E female35's (12, 33) x head size ratio (4.42 / 3.47)^(1/3) = 1.084; published CGs are relative to tragion (VIVA+ 50M: 1.3, 26.4 mm) or the ear canal (Beier et al. 1979: 8 mm anterior, 31 mm above the Frankfort plane), not OC

neck:
  arc_radius_mm: 250.2     # E female35's 228.75 mm x 175 / 160 = 250.20 (geometric similarity with the neck length; no male arc found)
  arc_sector_deg: 25.96    # E female35's drawn sector (paper), unchanged by similarity; the model uses sum h / R = 25.30 deg (D)
  segment_radius_mm: 60.32 # E neck circumference 37.9 cm / 2 pi = 60.32 mm; 37.9 cm recalled as the ANSUR 1988 male mean (Gordon et al. 1989), not verified here
  mass_kg: 1.15            # E uniform density x disc volume: 0.91 g/cm3 x pi x 6.032^2 cm2 x 11.047 cm = 1.149 kg (female35's 0.663 kg is EvaRID data)
  segments:                # bottom (C7) first; uniform discs halved by the arc
    - {name: C7, height_mm: 15.75}  # E female35's 14.4 mm x 175 / 160 (cervical length proportional to stature; no male segment heights found)
    - {name: C6, height_mm: 15.75}  # E
    - {name: C5, height_mm: 15.75}  # E
    - {name: C4, height_mm: 15.75}  # E
    - {name: C3, height_mm: 15.75}  # E
    - {name: C2, height_mm: 15.86}  # E female35's 14.5 mm x 175 / 160
    - {name: C1, height_mm: 15.86}  # E

t1:
  c7t1_joint_mm: [-27.34, 21.88]           # E female35's (-25, 20) x 175 / 160
  accelerometer_origin_mm: [-65.62, 10.94] # E female35's (-60, 10) x 175 / 160; skin over the T1 spinous process

stiffness:
  # The same curve at every joint, scaled by each case's s (docs/model.md §4); for
  # this model s = 1.0 is the male curve itself.
  table_deg_Nm:  # E Nightingale et al. 2007, C4-C5 osteoligamentous average, male, as tabulated in docs/model.md §4 (not verified against the paper here); (0, 0): M(0) = 0, monotone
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
  rom_flexion_deg: 6.7              # E female35's 7.0 deg x 130 / 136 (Sforza et al. 2002: active flexion-extension 130 deg in young men, 136 deg in women)
  rom_extension_deg: -7.2           # E female35's -7.5 deg x 130 / 136 (see rom_flexion_deg)
  # End stop past either RoM limit (the law of female35.yaml, docs/model.md §4 revised
  # 2026-12-16): P(d) = stop_torque_Nm (d / stop_depth_deg)^stop_exponent,
  # Hunt-Crossley damping 3/2 alpha P(d). The male torque is female35's 5 N m
  # times the male-to-female rotational stiffness ratio (175/160)^3 = 1.308
  # (dimensional analysis, docs/model.md §15), alpha female35's 0.2 s/rad times the
  # time ratio 1/0.8373 = 1.194.
  stop_torque_Nm: 6.54              # E female35's 5 N m x (175/160)^3 (see above; Voo et al. 1998 dynamic segment moments)
  stop_depth_deg: 3                 # E as female35 (angles are not scaled)
  stop_exponent: 3                  # E as female35: progressive, C2 at the limit
  stop_dissipation_s_per_rad: 0.239 # E female35's 0.2 s/rad x 1.194 (time ratio; see above)

# Damping c(t), the same at every joint (docs/model.md §4), EMG-shaped as in
# female35.yaml. The levels are female35's placeholders divided by 0.65 (the
# paper's female-to-male stiffness factor), so that c / k per case is the
# female's; the times are female35's (the paper's EMG timing for its female
# volunteers; the paper says Himmetoglu's male models used the same approach
# [3, 4, 26] but we have not their values).
damping_functions:
  - id: 1
    description: "case 1: moderate reflex"
    c0_Nms_per_rad: 0.4615   # E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 2.769 # E female35's 1.8 / 0.65
    c_late_Nms_per_rad: 1.385 # E female35's 0.9 / 0.65
    onset_ms: 80             # E female35's (paper: no active response before 80 ms)
    peak_ms: 120             # E female35's (paper: maximum at 120 ms)
    hold_end_ms: 150         # E female35's (paper: held to 150 ms)
    late_ms: 180             # E female35's (paper: falls until 180 ms)
  - id: 2
    description: "case 2: weaker reflex"
    c0_Nms_per_rad: 0.4615   # E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 2.462 # E female35's 1.6 / 0.65
    c_late_Nms_per_rad: 1.231 # E female35's 0.8 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 3
    description: "case 3: female35's case-3 levels over 0.65"
    c0_Nms_per_rad: 0.4615   # E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 3.077 # E female35's 2.0 / 0.65
    c_late_Nms_per_rad: 1.538 # E female35's 1.0 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 4
    description: "case 4: weakest reflex"
    c0_Nms_per_rad: 0.4615   # E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 2.154 # E female35's 1.4 / 0.65
    c_late_Nms_per_rad: 1.077 # E female35's 0.7 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 5
    description: "case 5: stronger reflex for the softer neck"
    c0_Nms_per_rad: 0.4615   # E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 3.692 # E female35's 2.4 / 0.65
    c_late_Nms_per_rad: 1.846 # E female35's 1.2 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's

# The five cases mirror female35's (docs/model.md §5): the same initial flexions and
# damping ids; the stiffness scales are the female's over 0.65 (see the header).
cases:
  - {number: 1, initial_flexion_deg: 16, stiffness_scale: 1.0, damping_function: 1}    # E the paper's female case 1 (16 deg, P there); scale D 0.65 / 0.65
  - {number: 2, initial_flexion_deg: 16, stiffness_scale: 1.0, damping_function: 2}    # E the paper's female case 2 (16 deg, P there); scale D 0.65 / 0.65
  - {number: 3, initial_flexion_deg: 8, stiffness_scale: 1.0, damping_function: 3}     # E the paper's female case 3 (8 deg, P there); scale D 0.65 / 0.65
  - {number: 4, initial_flexion_deg: 16, stiffness_scale: 1.0, damping_function: 4}    # E the paper's female case 4 (16 deg, P there); scale D 0.65 / 0.65
  - {number: 5, initial_flexion_deg: 8, stiffness_scale: 0.6154, damping_function: 5}  # E the paper's female case 5 (8 deg, P there); scale D 0.40 / 0.65

# Resolved relative to this file. Its input is SYNTHETIC (docs/model.md §7).
default_loadcase: loadcases/jari_synthetic.yaml
seated_body: hosts/male50_seated.xml  # the seat test's body (docs/model.md §19; written by scripts/seated_bodies.py)

# The injury criteria's numbers of this neck (docs/model.md §10).
injury:
  nkm_intercepts_source: "Schmitt et al. 2002, 50th-percentile male (Traffic Injury Prevention 3:117-126), as Euro NCAP CP 005 applies them to BioRID II"
  nkm_shear_intercept_N: 845        # P Schmitt et al. 2002 (Nkm), anterior and posterior shear, 50th male; as Euro NCAP CP 005 v1.4.1 §3.2.7 quotes it (read in the crashmetrics package's transcription, github.com/vsk1729/crashmetrics; the paper itself not at hand)
  nkm_flexion_intercept_Nm: 88.1    # P Schmitt et al. 2002, flexion, 50th male (as above)
  nkm_extension_intercept_Nm: 47.5  # P Schmitt et al. 2002, extension, 50th male (as above)

# The back of the head for head-restraint contact (docs/model.md §18.1): a
# circle in the head frame (origin the head CG, x forward, z up). No male
# head contour was found: female35's estimated circle (radius 90 mm, centre
# 5 mm behind and 15 mm above the CG) scaled by the head-length ratio
# 197 / 184.8 = 1.066 (197 mm: a 50th-percentile male head length, recalled,
# not verified; 184.8 mm: the 35th-percentile female's, the paper's ref. [37]).
head_contour:
  centre_mm: [-5.3, 16.0]  # E female35's (-5, 15) mm x 1.066 (the male head length 197 mm recalled, E)
  radius_mm: 96            # E female35's 90 mm x 1.066 (as above)

# The active neck (docs/model.md §17, §17.7): female35_active.yaml's control
# block scaled to this body by docs/model.md §15.1, as `headneck scale
# models/female35_active.yaml --stature-cm 175 --mass-kg 78
# --neck-circumference-cm 37.9` writes it: lambda_L = 175 / 160 = 1.09375,
# lambda_M = 78 / 50 = 1.56, lambda_T = 1.194271; gains that are torques
# per angle x lambda_K = lambda_L^3 = 1.308441, per angular rate x lambda_D
# = lambda_L^3 lambda_T = 1.562635, muscle moments x lambda_r^3 = (60.32 /
# 49.2)^3 = 1.842819 (the neck-circumference ratio, as Nkm's intercepts).
# Delays and activation times are physiological (nerve conduction and
# muscle chemistry, not body size): unchanged, as the scaling rules keep
# reflex timing (x lambda_T would lengthen them by 19 %). mode none: runs
# without --control (or a load case's control) stay the passive model of
# this file; the seat test runs posture+reflex (scripts/validate.sh).
control:
  mode: none                             # what runs use unless the load case or --control says otherwise: the passive model (docs/model.md §17.7)
  posture_kp_Nm_per_rad: 13.08441162     # D scaled from female35_active.yaml (10 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.308441162; source: E > 3.8 N m/rad needed for the female head (4.43 N m/rad of gravity); stable 6-12 on her chain with a 25 ms delay (docs/model.md 17.4); this head's gravity stiffness 4.42 kg x 9.81 x ~0.15 m = 6.5 N m/rad
  posture_kd_Nms_per_rad: 0.6250538803   # D scaled from female35_active.yaml (0.4 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.562634701; source: E on the female chain with a 25 ms delay, K_p 10: stable and fastest decay for 0.2-0.5 (docs/model.md 17.4); held at rest here by tests/test_male_control.c
  posture_delay_ms: 25                   # E as female35_active (not scaled: a neural latency); short-latency (vestibulocollic) loop: SCM response 22-25 ms to head free fall (Ito et al. 1995, J Physiol 489:911), measured in men and women
  activation_time_ms: 10                 # E as female35_active (not scaled: muscle activation dynamics); OpenSim first-order activation default (after Thelen 2003, Winters 1995)
  deactivation_time_ms: 40               # E as female35_active (not scaled); OpenSim first-order deactivation default (after Thelen 2003, Winters 1995)
  extensor_capacity_Nm: 55.28457448      # D scaled from female35_active.yaml (30 N m) by lambda_r^3 (the neck-circumference ratio 60.32 / 49.2) = 1.842819149; source: E female extension strength 20-41 N m; cf. Fice et al. 2014 male 51 N m (E, not used: the block is scaled)
  flexor_capacity_Nm: 33.17074469        # D scaled from female35_active.yaml (18 N m) by lambda_r^3 = 1.842819149 (as above); source: E female flexion strength 10-20 N m; cf. Fice et al. 2014 male 30 N m (E, not used)
  onset_threshold_mps2: 2.0              # E as female35_active: the onset of T1's acceleration at 0.2 g, a definition, not a body property
  reflex_delay_ms: 50                    # E as female35_active (not scaled: a neural latency); neck EMG onsets 65.6 ms (Magnusson et al. 1999) and 67-75 ms (Siegmund et al. 2003, men and women) after the sled's onset, less T1's ~20 ms lag
  reflex_excitation: 0.3                 # E as female35_active (a level, not scaled); neck muscles up to 31 % MVC in volunteers' low-speed impacts (Kumar et al. 2005)
  reflex_stiffness_Nm_per_rad: 39.25323486  # D scaled from female35_active.yaml (30 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.308441162; source: E the female extensors' capacity reached 1 rad from the initial posture at full activation; no source
  reflex_c_max_Nms_per_rad: 3.125269401  # D scaled from female35_active.yaml (2.0 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.562634701; source: E docs/model.md 4's placeholder c_max; no per-joint literature value
