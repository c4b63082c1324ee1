# male95_from_male50.yaml - male50 scaled to 188 cm, 101 kg by dimensional analysis
# (docs/model.md §15; Mertz 1984; Irwin & Mertz 1997; van Ratingen et al. 1997).
#
# Written by: headneck scale models/male50.yaml --stature-cm 188 --mass-kg 101 --name male95_from_male50 --target-source 'Hybrid III 95th-percentile male: 6 ft 2 in = 188 cm, 223 lb = 101 kg (Wikipedia, Hybrid III, after Humanetics)' --out models/male95_from_male50.yaml
# Source: models/male50.yaml (model male50: 175 cm, 78 kg, head 4.42 kg, disc radius 60.32 mm).
#   Its own header explains its tags and derives its unscaled values; the
#   loader derives segment masses and inertias from the numbers below.
# New model: male95_from_male50.
# Target: 188 cm, 101 kg; source: Hybrid III 95th-percentile male: 6 ft 2 in = 188 cm, 223 lb = 101 kg (Wikipedia, Hybrid III, after Humanetics).
#
# Factors (new value = source value x factor):
#   lambda_L   = S / S0 = 188 / 175 = 1.074285714 (lengths)
#   lambda_M   = M / M0 = 101 / 78 = 1.294871795 (masses)
#   lambda_E   = 1 (equal tissue modulus, assumed)
#   lambda_rho = lambda_M / lambda_L^3 = 1.044401217 (density)
#   lambda_T   = lambda_L sqrt(lambda_rho / lambda_E) = 1.09787649 (time)
#   lambda_I   = lambda_M lambda_L^2 = 1.494398325 (pitch inertia)
#   lambda_K   = lambda_E lambda_L^3 = 1.239822181 (rotational stiffness: torque at a
#                given angle, and torque per angle)
#   lambda_D   = lambda_E lambda_L^3 lambda_T = 1.361171624 (rotational damping)
#   lambda_r   = 1.074285714 (the neck-size ratio, = lambda_L): Nkm's intercepts scale
#                as a neck's tolerance, shear x lambda_r^2 = 1.154089796, moments x
#                lambda_r^3 = 1.239822181 (FMVSS 208's practice for Nij; docs/model.md
#                §10.3)
#   angles (joint angles, ranges of motion, initial flexions, the arc's sector),
#   the stiffness scales s and gravity are unchanged.
#   reflex timing (damping onset, peak, hold, late) is physiological and
#   NOT scaled (give --scale-reflex-timing to scale it by lambda_T).
# Overrides: none.
# Assumptions: geometric similarity (one length factor for every length),
#   uniform density changes by lambda_rho, equal tissue modulus; a scaled
#   curve keeps its shape, angles and monotonicity.
# Tags: every scaled number is tagged D, its comment names the factor, the
#   source value and the source's own tag; other numbers keep their tags.

model: male95_from_male50
description: "male50 scaled to 188 cm, 101 kg by dimensional analysis (from male50.yaml)"

anthropometry:
  stature_cm: 188          # D scaled from male50.yaml (175 cm) by lambda_L = 1.074285714; source: P Hybrid III 50th male (NHTSA): 5 ft 9 in = 175 cm; Schneider et al. 1983 mid-size target 175.3 cm (VIVA+ 50M documentation)
  body_mass_kg: 101        # D scaled from male50.yaml (78 kg) by lambda_M = 1.294871795; source: P Hybrid III 50th male (NHTSA): about 78 kg (172 lb)
  density_g_cm3: 0.9504051078  # D scaled from male50.yaml (0.91 g/cm3) by lambda_rho = lambda_M / lambda_L^3 = 1.044401217; source: E female35's uniform density (paper, EvaRID [22]); no male value for this approximation found; used for the neck mass below

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 5.723333333     # D scaled from male50.yaml (4.42 kg) by lambda_M = 1.294871795; source: P Yoganandan et al. 2009 (data of Plaga et al. 2005), 50th male head, as tabulated by the VIVA+ 50M model documentation
  pitch_inertia_kgm2: 0.03485385215  # D scaled from male50.yaml (0.023323 kg m2) by lambda_M lambda_L^2 = 1.494398325; source: P Yoganandan et al. 2009 / Plaga et al. 2005, 50th male Iyy 23323 kg mm2 about the CG (VIVA+ 50M documentation)
  cg_from_oc_mm: [13.96571429, 38.45942857]  # D scaled from male50.yaml (13.0, 35.8 mm) by lambda_L = 1.074285714; source: E female35's (12, 33) x head size ratio (4.42 / 3.47)^(1/3) = 1.084; published CGs are relative to tragion (VIVA+ 50M: 1.3, 26.4 mm) or the ear canal (Beier et al. 1979: 8 mm anterior, 31 mm above the Frankfort plane), not OC

neck:
  arc_radius_mm: 268.7862857  # D scaled from male50.yaml (250.2 mm) by lambda_L = 1.074285714; source: E female35's 228.75 mm x 175 / 160 = 250.20 (geometric similarity with the neck length; no male arc found)
  arc_sector_deg: 25.96    # E female35's drawn sector (paper), unchanged by similarity; the model uses sum h / R = 25.30 deg (D)
  segment_radius_mm: 64.80091429  # D scaled from male50.yaml (60.32 mm) by lambda_L = 1.074285714; source: E neck circumference 37.9 cm / 2 pi = 60.32 mm; 37.9 cm recalled as the ANSUR 1988 male mean (Gordon et al. 1989), not verified here
  mass_kg: 1.489102564     # D scaled from male50.yaml (1.15 kg) by lambda_M = 1.294871795; source: E uniform density x disc volume: 0.91 g/cm3 x pi x 6.032^2 cm2 x 11.047 cm = 1.149 kg (female35's 0.663 kg is EvaRID data)
  segments:                # bottom (C7) first; uniform discs halved by the arc
    - {name: C7, height_mm: 16.92}  # D scaled from male50.yaml (15.75 mm) by lambda_L = 1.074285714; source: E female35's 14.4 mm x 175 / 160 (cervical length proportional to stature; no male segment heights found)
    - {name: C6, height_mm: 16.92}  # D scaled from male50.yaml (15.75 mm) by lambda_L = 1.074285714; source: E
    - {name: C5, height_mm: 16.92}  # D scaled from male50.yaml (15.75 mm) by lambda_L = 1.074285714; source: E
    - {name: C4, height_mm: 16.92}  # D scaled from male50.yaml (15.75 mm) by lambda_L = 1.074285714; source: E
    - {name: C3, height_mm: 16.92}  # D scaled from male50.yaml (15.75 mm) by lambda_L = 1.074285714; source: E
    - {name: C2, height_mm: 17.03817143}  # D scaled from male50.yaml (15.86 mm) by lambda_L = 1.074285714; source: E female35's 14.5 mm x 175 / 160
    - {name: C1, height_mm: 17.03817143}  # D scaled from male50.yaml (15.86 mm) by lambda_L = 1.074285714; source: E

t1:
  c7t1_joint_mm: [-29.37097143, 23.50537143]  # D scaled from male50.yaml (-27.34, 21.88 mm) by lambda_L = 1.074285714; source: E female35's (-25, 20) x 175 / 160
  accelerometer_origin_mm: [-70.49462857, 11.75268571]  # D scaled from male50.yaml (-65.62, 10.94 mm) by lambda_L = 1.074285714; source: E female35's (-60, 10) x 175 / 160; skin over the T1 spinous process

stiffness:
  # The same curve at every joint, scaled by each case's s (docs/model.md §4); for
  # this model s = 1.0 is the male curve itself.
  table_deg_Nm:  # D column 2 (N m) scaled from male50.yaml by lambda_K = lambda_E lambda_L^3 = 1.239822181; column 1 (deg) unchanged; source: E Nightingale et al. 2007, C4-C5 osteoligamentous average, male, as tabulated in docs/model.md §4 (not verified against the paper here); (0, 0): M(0) = 0, monotone
    - [-8.6, -4.339377633]
    - [-8.0, -3.719466542]
    - [-7.4, -3.099555452]
    - [-6.6, -2.479644362]
    - [-5.7, -1.859733271]
    - [-4.5, -1.239822181]
    - [-3.0, -0.6199110904]
    - [0.0, 0]
    - [3.9, 0.6199110904]
    - [5.6, 1.239822181]
    - [6.5, 1.859733271]
    - [7.2, 2.479644362]
    - [7.8, 3.099555452]
    - [8.3, 3.719466542]
    - [8.7, 4.339377633]
  rom_flexion_deg: 6.7              # E female35's 7.0 deg x 130 / 136 (Sforza et al. 2002: active flexion-extension 130 deg in young men, 136 deg in women)
  rom_extension_deg: -7.2           # E female35's -7.5 deg x 130 / 136 (see rom_flexion_deg)
  # End stop past either RoM limit (the law of female35.yaml, docs/model.md §4 revised
  # 2026-12-16): P(d) = stop_torque_Nm (d / stop_depth_deg)^stop_exponent,
  # Hunt-Crossley damping 3/2 alpha P(d). The male torque is female35's 5 N m
  # times the male-to-female rotational stiffness ratio (175/160)^3 = 1.308
  # (dimensional analysis, docs/model.md §15), alpha female35's 0.2 s/rad times the
  # time ratio 1/0.8373 = 1.194.
  stop_torque_Nm: 8.108437062       # D scaled from male50.yaml (6.54 N m) by lambda_K = lambda_E lambda_L^3 = 1.239822181; source: E female35's 5 N m x (175/160)^3 (see above; Voo et al. 1998 dynamic segment moments)
  stop_depth_deg: 3                 # E as female35 (angles are not scaled)
  stop_exponent: 3                  # E as female35: progressive, C2 at the limit
  stop_dissipation_s_per_rad: 0.2623924812  # D scaled from male50.yaml (0.239 s/rad) by lambda_T = lambda_L sqrt(lambda_rho / lambda_E) = 1.09787649; source: E female35's 0.2 s/rad x 1.194 (time ratio; see above)

# Damping c(t), the same at every joint (docs/model.md §4), EMG-shaped as in
# female35.yaml. The levels are female35's placeholders divided by 0.65 (the
# paper's female-to-male stiffness factor), so that c / k per case is the
# female's; the times are female35's (the paper's EMG timing for its female
# volunteers; the paper says Himmetoglu's male models used the same approach
# [3, 4, 26] but we have not their values).
damping_functions:
  - id: 1
    description: "case 1: moderate reflex"
    c0_Nms_per_rad: 0.6281807046  # D scaled from male50.yaml (0.4615 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 3.769084228  # D scaled from male50.yaml (2.769 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 1.8 / 0.65
    c_late_Nms_per_rad: 1.8852227  # D scaled from male50.yaml (1.385 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.9 / 0.65
    onset_ms: 80             # E female35's (paper: no active response before 80 ms)
    peak_ms: 120             # E female35's (paper: maximum at 120 ms)
    hold_end_ms: 150         # E female35's (paper: held to 150 ms)
    late_ms: 180             # E female35's (paper: falls until 180 ms)
  - id: 2
    description: "case 2: weaker reflex"
    c0_Nms_per_rad: 0.6281807046  # D scaled from male50.yaml (0.4615 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 3.351204539  # D scaled from male50.yaml (2.462 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 1.6 / 0.65
    c_late_Nms_per_rad: 1.67560227  # D scaled from male50.yaml (1.231 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.8 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 3
    description: "case 3: female35's case-3 levels over 0.65"
    c0_Nms_per_rad: 0.6281807046  # D scaled from male50.yaml (0.4615 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 4.188325088  # D scaled from male50.yaml (3.077 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 2.0 / 0.65
    c_late_Nms_per_rad: 2.093481958  # D scaled from male50.yaml (1.538 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 1.0 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 4
    description: "case 4: weakest reflex"
    c0_Nms_per_rad: 0.6281807046  # D scaled from male50.yaml (0.4615 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 2.931963679  # D scaled from male50.yaml (2.154 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 1.4 / 0.65
    c_late_Nms_per_rad: 1.465981839  # D scaled from male50.yaml (1.077 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.7 / 0.65
    onset_ms: 80             # E female35's
    peak_ms: 120             # E female35's
    hold_end_ms: 150         # E female35's
    late_ms: 180             # E female35's
  - id: 5
    description: "case 5: stronger reflex for the softer neck"
    c0_Nms_per_rad: 0.6281807046  # D scaled from male50.yaml (0.4615 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 0.3 / 0.65
    c_max_Nms_per_rad: 5.025445637  # D scaled from male50.yaml (3.692 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 2.4 / 0.65
    c_late_Nms_per_rad: 2.512722818  # D scaled from male50.yaml (1.846 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: E female35's 1.2 / 0.65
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

# The injury criteria's numbers of this neck (docs/model.md §10).
injury:
  nkm_intercepts_source: "Schmitt et al. 2002, 50th-percentile male (Traffic Injury Prevention 3:117-126), as Euro NCAP CP 005 applies them to BioRID II; then to male95_from_male50 by lambda_r = 1.0743 (shear x lambda_r^2, moments x lambda_r^3; = lambda_L, no neck size given)"
  nkm_shear_intercept_N: 975.2058776  # D scaled from male50.yaml (845 N) by lambda_r^2 = lambda_L^2 (no neck size given) = 1.154089796; source: P Schmitt et al. 2002 (Nkm), anterior and posterior shear, 50th male; as Euro NCAP CP 005 v1.4.1 §3.2.7 quotes it (read in the crashmetrics package's transcription, github.com/vsk1729/crashmetrics; the paper itself not at hand)
  nkm_flexion_intercept_Nm: 109.2283341  # D scaled from male50.yaml (88.1 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 1.239822181; source: P Schmitt et al. 2002, flexion, 50th male (as above)
  nkm_extension_intercept_Nm: 58.89155359  # D scaled from male50.yaml (47.5 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 1.239822181; source: P Schmitt et al. 2002, extension, 50th male (as above)

# The back of the head for head-restraint contact (docs/model.md §18.1): a
# circle in the head frame (origin the head CG, x forward, z up). No male
# head contour was found: female35's estimated circle (radius 90 mm, centre
# 5 mm behind and 15 mm above the CG) scaled by the head-length ratio
# 197 / 184.8 = 1.066 (197 mm: a 50th-percentile male head length, recalled,
# not verified; 184.8 mm: the 35th-percentile female's, the paper's ref. [37]).
head_contour:
  centre_mm: [-5.693714286, 17.18857143]  # D scaled from male50.yaml (-5.3, 16.0 mm) by lambda_L = 1.074285714; source: E female35's (-5, 15) mm x 1.066 (the male head length 197 mm recalled, E)
  radius_mm: 103.1314286   # D scaled from male50.yaml (96 mm) by lambda_L = 1.074285714; source: E female35's 90 mm x 1.066 (as above)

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
  posture_kp_Nm_per_rad: 16.22234375     # D scaled from male50.yaml (13.08441162 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.239822181; source: D scaled from female35_active.yaml (10 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.308441162; source: E > 3.8 N m/rad needed for the female head (4.43 N m/rad of gravity); stable 6-12 on her chain with a 25 ms delay (docs/model.md 17.4); this head's gravity stiffness 4.42 kg x 9.81 x ~0.15 m = 6.5 N m/rad
  posture_kd_Nms_per_rad: 0.8508056055   # D scaled from male50.yaml (0.6250538803 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: D scaled from female35_active.yaml (0.4 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.562634701; source: E on the female chain with a 25 ms delay, K_p 10: stable and fastest decay for 0.2-0.5 (docs/model.md 17.4); held at rest here by tests/test_male_control.c
  posture_delay_ms: 25                   # E as female35_active (not scaled: a neural latency); short-latency (vestibulocollic) loop: SCM response 22-25 ms to head free fall (Ito et al. 1995, J Physiol 489:911), measured in men and women
  activation_time_ms: 10                 # E as female35_active (not scaled: muscle activation dynamics); OpenSim first-order activation default (after Thelen 2003, Winters 1995)
  deactivation_time_ms: 40               # E as female35_active (not scaled); OpenSim first-order deactivation default (after Thelen 2003, Winters 1995)
  extensor_capacity_Nm: 68.54304169      # D scaled from male50.yaml (55.28457448 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 1.239822181; source: D scaled from female35_active.yaml (30 N m) by lambda_r^3 (the neck-circumference ratio 60.32 / 49.2) = 1.842819149; source: E female extension strength 20-41 N m; cf. Fice et al. 2014 male 51 N m (E, not used: the block is scaled)
  flexor_capacity_Nm: 41.12582502        # D scaled from male50.yaml (33.17074469 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 1.239822181; source: D scaled from female35_active.yaml (18 N m) by lambda_r^3 = 1.842819149 (as above); source: E female flexion strength 10-20 N m; cf. Fice et al. 2014 male 30 N m (E, not used)
  onset_threshold_mps2: 2.0              # E as female35_active: the onset of T1's acceleration at 0.2 g, a definition, not a body property
  reflex_delay_ms: 50                    # E as female35_active (not scaled: a neural latency); neck EMG onsets 65.6 ms (Magnusson et al. 1999) and 67-75 ms (Siegmund et al. 2003, men and women) after the sled's onset, less T1's ~20 ms lag
  reflex_excitation: 0.3                 # E as female35_active (a level, not scaled); neck muscles up to 31 % MVC in volunteers' low-speed impacts (Kumar et al. 2005)
  reflex_stiffness_Nm_per_rad: 48.66703125  # D scaled from male50.yaml (39.25323486 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.239822181; source: D scaled from female35_active.yaml (30 N m/rad) by lambda_K = lambda_E lambda_L^3 = 1.308441162; source: E the female extensors' capacity reached 1 rad from the initial posture at full activation; no source
  reflex_c_max_Nms_per_rad: 4.254028027  # D scaled from male50.yaml (3.125269401 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.361171624; source: D scaled from female35_active.yaml (2.0 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 1.562634701; source: E docs/model.md 4's placeholder c_max; no per-joint literature value
