# female05_from_female35.yaml - female35 scaled to 150.1 cm, 49 kg by dimensional analysis
# (docs/model.md §15; Mertz 1984; Irwin & Mertz 1997; van Ratingen et al. 1997).
#
# Written by: headneck scale models/female35.yaml --stature-cm 150.1 --mass-kg 49 --name female05_from_female35 --target-source 'Hybrid III 5th-percentile female, NHTSA Hybrid III family table: stature 59.1 in = 150.1 cm, weight 108.0 lb = 49.0 kg' --out models/female05_from_female35.yaml
# Source: models/female35.yaml (model female35: 160 cm, 50 kg, head 3.47 kg, disc radius 49.2 mm).
#   Its own header explains its tags and derives its unscaled values; the
#   loader derives segment masses and inertias from the numbers below.
# New model: female05_from_female35.
# Target: 150.1 cm, 49 kg; source: Hybrid III 5th-percentile female, NHTSA Hybrid III family table: stature 59.1 in = 150.1 cm, weight 108.0 lb = 49.0 kg.
#
# Factors (new value = source value x factor):
#   lambda_L   = S / S0 = 150.1 / 160 = 0.938125 (lengths)
#   lambda_M   = M / M0 = 49 / 50 = 0.98 (masses)
#   lambda_E   = 1 (equal tissue modulus, assumed)
#   lambda_rho = lambda_M / lambda_L^3 = 1.186981491 (density)
#   lambda_T   = lambda_L sqrt(lambda_rho / lambda_E) = 1.022074806 (time)
#   lambda_I   = lambda_M lambda_L^2 = 0.8624769453 (pitch inertia)
#   lambda_K   = lambda_E lambda_L^3 = 0.8256236575 (rotational stiffness: torque at a
#                given angle, and torque per angle)
#   lambda_D   = lambda_E lambda_L^3 lambda_T = 0.8438491394 (rotational damping)
#   lambda_r   = 0.938125 (the neck-size ratio, = lambda_L): Nkm's intercepts scale
#                as a neck's tolerance, shear x lambda_r^2 = 0.8800785156, moments x
#                lambda_r^3 = 0.8256236575 (FMVSS 208's practice for Nij; docs/model.md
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

model: female05_from_female35
description: "female35 scaled to 150.1 cm, 49 kg by dimensional analysis (from female35.yaml)"

anthropometry:
  stature_cm: 150.1        # D scaled from female35.yaml (160 cm) by lambda_L = 0.938125; source: P paper: 160 cm stature
  body_mass_kg: 49         # D scaled from female35.yaml (50 kg) by lambda_M = 0.98; source: P paper: 50 kg body mass (BMI 20)
  density_g_cm3: 1.080153157  # D scaled from female35.yaml (0.91 g/cm3) by lambda_rho = lambda_M / lambda_L^3 = 1.186981491; source: P paper: uniform density 0.91 g/cm3

gravity_mps2: 9.81         # E standard gravity, rounded

head:
  mass_kg: 3.4006          # D scaled from female35.yaml (3.47 kg) by lambda_M = 0.98; source: P paper: head mass 3.47 kg
  pitch_inertia_kgm2: 0.01354088804  # D scaled from female35.yaml (0.0157 kg m2) by lambda_M lambda_L^2 = 0.8624769453; source: E VIVA+ 50F 0.01839 kg m2 at 3.82 kg scaled by (3.47/3.82)^(5/3) = 0.852 -> 0.01567
  cg_from_oc_mm: [11.2575, 30.958125]  # D scaled from female35.yaml (12, 33 mm) by lambda_L = 0.938125; source: E head CG relative to the occipital condyles, model frame (x, z)

neck:
  arc_radius_mm: 214.5960937  # D scaled from female35.yaml (228.75 mm) by lambda_L = 0.938125; source: P paper: the cervical spine follows an arc of radius 228.75 mm
  arc_sector_deg: 25.96    # P paper: sector drawn between OC and C7's lower end plate; the model uses sum h / R = 25.30 deg (D)
  segment_radius_mm: 46.15575  # D scaled from female35.yaml (49.2 mm) by lambda_L = 0.938125; source: P paper: neck circumference 30.91 cm / 2 pi = 49.19 mm
  mass_kg: 0.64974         # D scaled from female35.yaml (0.663 kg) by lambda_M = 0.98; source: P paper: neck mass 0.663 kg, shared in proportion to height (D)
  segments:                # bottom (C7) first; uniform discs halved by the arc
    - {name: C7, height_mm: 13.509}  # D scaled from female35.yaml (14.4 mm) by lambda_L = 0.938125; source: P paper: C3..C7 14.4 mm
    - {name: C6, height_mm: 13.509}  # D scaled from female35.yaml (14.4 mm) by lambda_L = 0.938125; source: P
    - {name: C5, height_mm: 13.509}  # D scaled from female35.yaml (14.4 mm) by lambda_L = 0.938125; source: P
    - {name: C4, height_mm: 13.509}  # D scaled from female35.yaml (14.4 mm) by lambda_L = 0.938125; source: P
    - {name: C3, height_mm: 13.509}  # D scaled from female35.yaml (14.4 mm) by lambda_L = 0.938125; source: P
    - {name: C2, height_mm: 13.6028125}  # D scaled from female35.yaml (14.5 mm) by lambda_L = 0.938125; source: P paper: C1, C2 14.5 mm
    - {name: C1, height_mm: 13.6028125}  # D scaled from female35.yaml (14.5 mm) by lambda_L = 0.938125; source: P

t1:
  c7t1_joint_mm: [-23.453125, 18.7625]  # D scaled from female35.yaml (-25, 20 mm) by lambda_L = 0.938125; source: E C7/T1 joint in T1's anatomical frame (x, z)
  accelerometer_origin_mm: [-56.2875, 9.38125]  # D scaled from female35.yaml (-60, 10 mm) by lambda_L = 0.938125; source: E skin over the T1 spinous process, T1's frame (x, z)

stiffness:
  # The same curve at every joint, scaled by each case's s (docs/model.md §4).
  table_deg_Nm:  # D column 2 (N m) scaled from female35.yaml by lambda_K = lambda_E lambda_L^3 = 0.8256236575; column 1 (deg) unchanged; source: E Nightingale et al. 2007, C4-C5 osteoligamentous average, male; (0, 0) P: M(0) = 0, monotone
    - [-8.6, -2.889682801]
    - [-8.0, -2.476870972]
    - [-7.4, -2.064059144]
    - [-6.6, -1.651247315]
    - [-5.7, -1.238435486]
    - [-4.5, -0.8256236575]
    - [-3.0, -0.4128118287]
    - [0.0, 0]
    - [3.9, 0.4128118287]
    - [5.6, 0.8256236575]
    - [6.5, 1.238435486]
    - [7.2, 1.651247315]
    - [7.8, 2.064059144]
    - [8.3, 2.476870972]
    - [8.7, 2.889682801]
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
  stop_torque_Nm: 4.128118287       # D scaled from female35.yaml (5 N m) by lambda_K = lambda_E lambda_L^3 = 0.8256236575; source: E stop torque at stop_depth_deg past the RoM (Voo et al. 1998 dynamic segment moments; see above)
  stop_depth_deg: 3                 # E reference penetration (Stemper et al. 2004: lower segments 7-10 deg past a 7.5 deg RoM)
  stop_exponent: 3                  # E cubic: progressive, C2 at the limit (no kink, no jump in stiffness)
  stop_dissipation_s_per_rad: 0.2044149612  # D scaled from female35.yaml (0.2 s/rad) by lambda_T = lambda_L sqrt(lambda_rho / lambda_E) = 1.022074806; source: E Hunt-Crossley alpha: restitution 0.83 at 1 rad/s, 0.49 at 5 rad/s (end-range tissue is strongly hysteretic)

# Damping c(t), the same at every joint (docs/model.md §4): c0 until onset (no active
# response), rising to c_max at peak, held to hold_end, falling to c_late at
# late, held afterwards. The shape and times are the paper's (P, EMG
# patterns); the levels are placeholders to be calibrated (E): the paper's
# five functions appear only in its Fig. 9.
damping_functions:
  - id: 1
    description: "case 1: moderate reflex"
    c0_Nms_per_rad: 0.2531547418  # D scaled from female35.yaml (0.3 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.518928451  # D scaled from female35.yaml (1.8 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, 0.9 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.7594642255  # D scaled from female35.yaml (0.9 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, c_max / 2
    onset_ms: 80             # P paper: no active response before 80 ms
    peak_ms: 120             # P paper: maximum at 120 ms
    hold_end_ms: 150         # P paper: held to 150 ms
    late_ms: 180             # P paper: falls until 180 ms
  - id: 2
    description: "case 2: weaker reflex"
    c0_Nms_per_rad: 0.2531547418  # D scaled from female35.yaml (0.3 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.350158623  # D scaled from female35.yaml (1.6 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, 0.8 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.6750793115  # D scaled from female35.yaml (0.8 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, c_max / 2
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 3
    description: "case 3: the placeholder levels of docs/model.md §4 (an early prototype turned the head ~65 deg rel. T1 at 250 ms on the synthetic input; this model about 80 deg, still rising: docs/model.md §4.5)"
    c0_Nms_per_rad: 0.2531547418  # D scaled from female35.yaml (0.3 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.687698279  # D scaled from female35.yaml (2.0 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder (docs/model.md §4)
    c_late_Nms_per_rad: 0.8438491394  # D scaled from female35.yaml (1.0 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder (docs/model.md §4)
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 4
    description: "case 4: weakest reflex"
    c0_Nms_per_rad: 0.2531547418  # D scaled from female35.yaml (0.3 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 1.181388795  # D scaled from female35.yaml (1.4 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, 0.7 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 0.5906943976  # D scaled from female35.yaml (0.7 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, c_max / 2
    onset_ms: 80             # P
    peak_ms: 120             # P
    hold_end_ms: 150         # P
    late_ms: 180             # P
  - id: 5
    description: "case 5: stronger reflex for the softer neck (s = 0.40)"
    c0_Nms_per_rad: 0.2531547418  # D scaled from female35.yaml (0.3 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder baseline (docs/model.md §4)
    c_max_Nms_per_rad: 2.025237935  # D scaled from female35.yaml (2.4 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, 1.2 x the placeholder c_max 2.0 of docs/model.md §4
    c_late_Nms_per_rad: 1.012618967  # D scaled from female35.yaml (1.2 N m s/rad) by lambda_D = lambda_E lambda_L^3 lambda_T = 0.8438491394; source: E placeholder, c_max / 2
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
  nkm_intercepts_source: "Schmitt et al. 2002, 50th-percentile male, scaled by the neck-circumference ratio 30.91/37.9 = 0.8156 (shear x lambda^2, moments x lambda^3; the male 37.9 cm unverified, E); then to female05_from_female35 by lambda_r = 0.9381 (shear x lambda_r^2, moments x lambda_r^3; = lambda_L, no neck size given)"
  nkm_shear_intercept_N: 494.6041258  # D scaled from female35.yaml (562 N) by lambda_r^2 = lambda_L^2 (no neck size given) = 0.8800785156; source: E 845 N (Schmitt et al. 2002, 50th male) x 0.81557^2 = 562.05, E as derived from lambda's E 37.9 cm; lambda = neck circumference 30.91 cm (paper, P) / 37.9 cm (male50.yaml, E: unverified ANSUR 1988 mean)
  nkm_flexion_intercept_Nm: 39.46481083  # D scaled from female35.yaml (47.8 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 0.8256236575; source: E 88.1 N m (Schmitt et al. 2002) x 0.81557^3 = 47.79; lambda as above (37.9 cm E)
  nkm_extension_intercept_Nm: 21.30109036  # D scaled from female35.yaml (25.8 N m) by lambda_r^3 = lambda_L^3 (no neck size given) = 0.8256236575; source: E 47.5 N m (Schmitt et al. 2002) x 0.81557^3 = 25.77; lambda as above (37.9 cm E)

# The back of the head for head-restraint contact (docs/model.md §18.1): a
# circle in the head frame (origin the head CG, x forward, z up). The
# 35th-percentile female head is 184.8 mm long (glabella-opisthocranion) and
# 142.5 mm broad (P, the paper's ref. [37]); its height and the offset of the
# opisthocranion from the CG were not found, so the circle is estimated. Its
# top, 105 mm above the CG, stands for the vertex in the restraint's height.
head_contour:
  centre_mm: [-4.690625, 14.071875]  # D scaled from female35.yaml (-5, 15 mm) by lambda_L = 0.938125; source: E 5 mm behind and 15 mm above the CG, so that the rearmost point (opisthocranion) is 95 mm behind the CG: about half the head's length (92.4 mm, D) plus the CG's place a little forward of mid-length
  radius_mm: 84.43125  # D scaled from female35.yaml (90 mm) by lambda_L = 0.938125; source: E a posterior arc of 85-95 mm radius, near half the head's length (92.4 mm, D)
