# volunteer2021.yaml - the simplified laboratory seat of the female-volunteer
# sled tests, "Dynamic Responses of Female Volunteers in Rear Impact Sled Tests
# at Two Head Restraint Distances", Front. Bioeng. Biotechnol. 2021, 9:684003
# (docs/model.md §19.2). ESTIMATED: of the seat, only the abstract was available
# ("simplified laboratory seat", 8 belted volunteers, head restraint at ~10 and
# ~15 cm); the paper's description of the seat (geometry, stiffness, padding)
# was not retrieved, so every number here is an estimate (E) of a rigid
# laboratory seat with thin padding, until someone enters the paper's values.
# The head restraint's block (head_restraint:, docs/model.md §18, at the end) is
# read by the restraint's own reader (src/model/restraint.c).
name: volunteer2021
description: "laboratory seat of Front. Bioeng. Biotechnol. 2021, 9:684003 as far as its abstract describes it: every number an estimate"
geometry:
  bight_height_mm: 400         # E laboratory seat on a sled; only drawn (paper's seat description not retrieved)
  cushion_angle_deg: 12        # E rigid seat pan at 10-15 deg (paper's seat description not retrieved)
  recline_deg: 22              # E seatback at 20-25 deg (paper's seat description not retrieved)
  recliner_x_mm: -40           # E (paper's seat description not retrieved)
  recliner_z_mm: 40            # E (paper's seat description not retrieved)
cushion:
  stiffness_N_per_m_pow_n: 80000   # E thin padding on a rigid pan: four times the ge