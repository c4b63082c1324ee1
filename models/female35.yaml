# female35.yaml - the 35th-percentile female head-neck model (docs/model.md §2-§5)
# for rear-impact (whiplash) simulation, after seed/000_305754dc41b8d323.txt.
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

model: female35
description: "35th-percentile female head-neck model (160 cm, 50 kg), rear impact"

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
  # The same curve at every joint, scaled by each case's s (docs/model.md §4).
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
