# generic.yaml - a production-like front seat for the virtual seat test
# (docs/model.md §19.2). ESTIMATED: no published seat was available as a whole;
# each number is tagged P (published, with its source), D (derived, with the
# derivation) or E (estimate, with its basis) at the end of its line. Sources:
#   [White2021] White S, Parenteau C, Burnett R, Seat performance in rear impacts:
#     seatback deflection and energy dissipation, SAE 2021 (abstract);
#   [FRED2019]  quasi-static rearward seat test with FRED II, SAE 2019-01-1032 (abstract);
#   [Seats4]    simulation study of four seat types (yielding 20 kN/m: "1970s"
#     3.4 deg/kN to 3 kN = 660 N·m, "high retention" 1.4 deg/kN to 10 kN = 2200 N·m;
#     stiff 40 kN/m: 1990s 1.8 deg/kN to 7.7 kN = 1700 N·m, ABTS 1.0 deg/kN to
#     20 kN = 4400 N·m; abstract), whose lever arm 660 / 3 = 0.22 m gives
#     rotational stiffnesses of 65, 157, 122 and 220 N·m/deg (D);
#   [J815]      automotive seat foam checked by the thickness under 4.5, 110 and
#     220 N on a 323 cm² indentor (SAE J815 as recorded in a standards index);
#     no N/mm value for seat foam was available: the foam numbers are estimates.
# The head restraint's block (head_restraint:, docs/model.md §18, at the end) is
# read by the restraint's own reader (src/model/restraint.c).
name: generic
description: "production-like front seat, every number an estimate or derived unless tagged P"
geometry:
  bight_height_mm: 270         # E typical H-point height of a car seat above the floor (~270-300 mm), less the ~95 mm seat depth below it; only drawn (the floor carries nothing)
  cushion_angle_deg: 14        # E typical seat-pan angle of a front seat (12-16 deg; recall, unverified)
  recline_deg: 25              # E the Euro NCAP whiplash set-up's 25 deg torso angle on the SAE J826 manikin (recall, unverified), taken as the seatback surface's recline
  recliner_x_mm: -60           # E recliner axis behind the bight (typical recliner bracket position)
  recliner_z_mm: 80            # E recliner axis above the bight
cushion:
  stiffness_N_per_m_pow_n: 20000   # E whole-cushion stiffness 10-25 kN/m (research estimate): 75 % of a 35F's weight (370 N) sinks it 18 mm
  exponent: 1.0                    # E linear foam (Hunt-Crossley n = 1.0-1.5)
  damping_s_per_m: 0.45            # D Hunt-Crossley c = 3(1 - e)/(2 v0) with restitution e = 0.4 (E, PU foam loses 20-40 %) at v0 = 2 m/s
  friction: 0.4                    # E body on seat fabric
  stick_stiffness_N_per_m: 20000   # E equal to the normal stiffness (the stick spring only holds the body at rest)
  stick_time_ms: 5.0               # E damping of the stick spring (critical for a few kg per contact)
  length_mm: 480                   # E seat-pan depth from the bight
seatback:
  stiffness_N_per_m_pow_n: 25000   # E whole-seatback stiffness 15-40 kN/m (research estimate)
  exponent: 1.0                    # E linear foam
  damping_s_per_m: 0.45            # D as the cushion's
  friction: 0.4                    # E body on seat fabric
  stick_stiffness_N_per_m: 25000   # E equal to the normal stiffness
  stick_time_ms: 5.0               # E as the cushion's
  length_mm: 620                   # E seatback surface from the bight to the head restraint's base
  mass_kg: 10.0                    # E seatback frame, foam and trim
  inertia_kgm2: 0.32               # D slender plate about its CG: 10 kg x 0.62^2 m^2 / 12
  cg_mm: 310                       # D half the seatback's length
recliner:
  stiffness_Nm_per_deg: 150        # D between the two middle seats of [Seats4]'s four (65, 122, 157, 220 N·m/deg), nearer the stiffer; gives ~10-14 deg under a medium pulse (research consistency check; [White2021]: ~4 deg plastic after 16 km/h)
  damping_Nms_per_rad: 44          # D 2 zeta sqrt(K I) with zeta = 0.15 (E) and I = 2.5 kg·m² (E, torso and seatback about the recliner): 2 x 0.15 x sqrt(8594 x 2.5)
belt:
  type: lap
  stiffness_N_per_m: 150000        # E both sides: 50-100 kN/m per side of ~0.5 m webbing (estimate)
  pretension_N: 60                 # E both sides: 20-50 N per side (dummy-positioning practice)
  anchor_x_mm: 60                  # E anchors beside the cushion, behind and below the hip joint
  anchor_z_mm: -40                 # E
head_restraint:
  # Placement, measured on the model's head at t = 0 in the restraint frame
  # (docs/model.md §18.2): not the HRMD backset of a seat's rating.
  backset_mm: 40              # E a production seat in the test position: Euro NCAP 2026 gives full points below 45 mm (P, the protocol as transcribed); production seats span 20-80 mm
  height_mm: 30               # E the restraint's top above the head's top: a restraint at Euro NCAP's 825 mm effective height is about 35 mm above a 35th-percentile female head (D, de Leva chain)
  moves_with: t1              # in prescribed-T1 runs the restraint turns with T1, as a seatback loaded by the torso
  pad_height_mm: 200          # E the pad face's height, a typical head restraint
  foam_k_N_per_m_n: 1.26e5    # D 500 N at 25 mm with n = 1.5: a 3.47 kg head at 15 g on a 20 N/mm equivalent pad (E); FMVSS 202a's energy test bounds a linear pad below 94 N/mm (D)
  foam_exponent: 1.5          # E Hunt and Crossley's exponent for a round body on a flat
  foam_damping_s_per_m: 0.2   # E Hunt-Crossley c = 3(1 - e)/(2 v0) with e about 0.7 at 2 m/s from the rate term alone
  foam_hysteresis: 0.3        # E polyurethane foam loses 20-40 % of a slow loop's work
  foam_hysteresis_speed_mps: 0.01  # E the loading/unloading turn's width, slow against a head's 1-3 m/s (a regularisation)
  friction: 0.4               # E hair and skin on seat fabric, 0.3-0.5
  friction_speed_mps: 0.01    # E the slip speed of full friction (a regularisation)
  contact_threshold_N: 5      # E the normal force that counts as contact for T-HRC, a contact sensor's small trigger
