# Derived by `headneck scale-corridors` (docs/corridors.md, docs/model.md §15.3) from load case models/loadcases/humm2021_female_passive.yaml: its corridors models/stemper2004/corridors.csv and its input models/inputs/stemper2004_t1.csv, every number dimensionally scaled; nothing else changed.
# Command: headneck scale-corridors models/loadcases/humm2021_female_passive.yaml --source Humm --quiet --from-stature-cm 167.2 --from-mass-kg 54.6 --from-source 'the Stemper et al. female specimens'\'' mean (167.2 cm, 54.6 kg, n = 5, SAFER HBM'\''s notebook for this test)' --to-stature-cm 160 --to-mass-kg 50 --to-source 'female35 (models/female35.yaml: the paper'\''s 160 cm and 50 kg)' --assumption 'the bundled Humm curves are their specimens'\'' own responses as published, and those specimens have the Stemper et al. females'\'' mean size (the Humm study'\''s anthropometry is not known to the project: docs/corridors.md)' --name humm2021_female_passive_female35 --out-corridors models/stemper2004/female35/humm_corridors.csv --out-input models/stemper2004/female35/humm_t1.csv --out-loadcase models/loadcases/humm2021_female_passive_female35.yaml
# Rule: dimensional analysis (Mertz 1984; Irwin & Mertz 1997): lambda_L = S / S0 (stature), lambda_M = M / M0 (body mass), equal tissue modulus lambda_E = 1, lambda_rho = lambda_M / lambda_L^3, lambda_T = lambda_L sqrt(lambda_rho / lambda_E).
# From (S0, M0): 167.2 cm, 54.6 kg: the Stemper et al. female specimens' mean (167.2 cm, 54.6 kg, n = 5, SAFER HBM's notebook for this test)
# To (S, M): 160 cm, 50 kg: female35 (models/female35.yaml: the paper's 160 cm and 50 kg)
# Assumption: the bundled Humm curves are their specimens' own responses as published, and those specimens have the Stemper et al. females' mean size (the Humm study's anthropometry is not known to the project: docs/corridors.md)
# Factors: lambda_L = 0.956938, lambda_M = 0.915751, lambda_rho = 1.04502, lambda_T = 0.978243. Times x lambda_T; lengths x lambda_L; angles unchanged; velocities x lambda_L/lambda_T = 0.978221; accelerations x lambda_L/lambda_T^2 = 0.999977; angular accelerations x 1/lambda_T^2 = 1.04498; forces x lambda_M lambda_L/lambda_T^2; moments x lambda_M lambda_L^2/lambda_T^2.
# The source corridors' own relation to their specimens' size: scaling unknown (evidence: the same SAFER HBM file and notebook sentence as Stemper's set (scaled to the 50th percentile male, no factors given; the code applies none); the Humm study's reference and its specimens' sizes are not known to the project. See models/stemper2004/README.md and docs/corridors.md)
# Corridors: only the columns of source 'Humm' are kept.
name: humm2021_female_passive_female35
description: "humm2021_female_passive, corridors and pulse scaled from 167.2 cm, 54.6 kg to 160 cm, 50 kg (headneck scale-corridors)"
input: ../stemper2004/female35/humm_t1.csv
sled_initial_velocity_kmh: 0   # x lambda_L / lambda_T
rail_angle_deg: 0
posture: neutral
damping: passive
control: none
corridors: ../stemper2004/female35/humm_corridors.csv
corridor_source: Humm
synthetic: false
corridor_scaling:
  status: scaled
  factors: {time: 0.978243, length: 0.956938, mass: 0.915751}
  from: "167.2 cm, 54.6 kg: the Stemper et al. female specimens' mean (167.2 cm, 54.6 kg, n = 5, SAFER HBM's notebook for this test)"
  to: "160 cm, 50 kg: female35 (models/female35.yaml: the paper's 160 cm and 50 kg)"
  evidence: "derived by headneck scale-corridors from humm2021_female_passive, whose corridors are: scaling unknown; assumed: the bundled Humm curves are their specimens' own responses as published, and those specimens have the Stemper et al. females' mean size (the Humm study's anthropometry is not known to the project: docs/corridors.md); the rule and both anthropometries are stated in the header of ../stemper2004/female35/humm_corridors.csv"
  derived_from: humm2021_female_passive
