# Derived by `headneck scale-corridors` (docs/corridors.md, docs/model.md §15.3) from load case models/loadcases/stemper2004_passive.yaml: its corridors models/stemper2004/corridors.csv and its input models/inputs/stemper2004_t1.csv, every number dimensionally scaled; nothing else changed.
# Command: headneck scale-corridors models/loadcases/stemper2004_passive.yaml --source Stemper --quiet --from-stature-cm 175 --from-mass-kg 78 --from-source 'a 50th-percentile male of 175 cm and 78 kg (models/male50.yaml, the Hybrid III 50th male; SAFER HBM'\''s notebook names no size)' --to-stature-cm 160 --to-mass-kg 50 --to-source 'female35 (models/female35.yaml: the paper'\''s 160 cm and 50 kg)' --assumption 'the bundled corridors and pulse were scaled to a 50th-percentile male of this size, as SAFER HBM'\''s notebook says of the corridors without factors (docs/corridors.md)' --name stemper2004_passive_female35_from_male50 --out-corridors models/stemper2004/female35/stemper_from_male50_corridors.csv --out-input models/stemper2004/female35/stemper_from_male50_t1.csv --out-loadcase models/loadcases/stemper2004_passive_female35_from_male50.yaml
# Rule: dimensional analysis (Mertz 1984; Irwin & Mertz 1997): lambda_L = S / S0 (stature), lambda_M = M / M0 (body mass), equal tissue modulus lambda_E = 1, lambda_rho = lambda_M / lambda_L^3, lambda_T = lambda_L sqrt(lambda_rho / lambda_E).
# From (S0, M0): 175 cm, 78 kg: a 50th-percentile male of 175 cm and 78 kg (models/male50.yaml, the Hybrid III 50th male; SAFER HBM's notebook names no size)
# To (S, M): 160 cm, 50 kg: female35 (models/female35.yaml: the paper's 160 cm and 50 kg)
# Assumption: the bundled corridors and pulse were scaled to a 50th-percentile male of this size, as SAFER HBM's notebook says of the corridors without factors (docs/corridors.md)
# Factors: lambda_L = 0.914286, lambda_M = 0.641026, lambda_rho = 0.838744, lambda_T = 0.83733. Times x lambda_T; lengths x lambda_L; angles unchanged; velocities x lambda_L/lambda_T = 1.09191; accelerations x lambda_L/lambda_T^2 = 1.30403; angular accelerations x 1/lambda_T^2 = 1.42629; forces x lambda_M lambda_L/lambda_T^2; moments x lambda_M lambda_L^2/lambda_T^2.
# The source corridors' own relation to their specimens' size: scaling unknown (evidence: SAFER HBM's notebook for this test says the literature corridors are scaled to the 50th percentile male by dimensional scaling, but gives no factors or sizes, and its code draws and rates this file unchanged; the pulse integrates to 2.385 m/s over 0-110 ms (its title: 2.58 m/s; the paper: 2.6), which no dimensional factor from the specimens' stated sizes reproduces; the paper's own values could not be compared. See models/stemper2004/README.md and docs/corridors.md)
# Corridors: only the columns of source 'Stemper' are kept.
name: stemper2004_passive_female35_from_male50
description: "stemper2004_passive, corridors and pulse scaled from 175 cm, 78 kg to 160 cm, 50 kg (headneck scale-corridors)"
input: ../stemper2004/female35/stemper_from_male50_t1.csv
sled_initial_velocity_kmh: 0   # x lambda_L / lambda_T
rail_angle_deg: 0
posture: neutral
damping: passive
control: none
corridors: ../stemper2004/female35/stemper_from_male50_corridors.csv
corridor_source: Stemper
synthetic: false
corridor_scaling:
  status: scaled
  factors: {time: 0.83733, length: 0.914286, mass: 0.641026}
  from: "175 cm, 78 kg: a 50th-percentile male of 175 cm and 78 kg (models/male50.yaml, the Hybrid III 50th male; SAFER HBM's notebook names no size)"
  to: "160 cm, 50 kg: female35 (models/female35.yaml: the paper's 160 cm and 50 kg)"
  evidence: "derived by headneck scale-corridors from stemper2004_passive, whose corridors are: scaling unknown; assumed: the bundled corridors and pulse were scaled to a 50th-percentile male of this size, as SAFER HBM's notebook says of the corridors without factors (docs/corridors.md); the rule and both anthropometries are stated in the header of ../stemper2004/female35/stemper_from_male50_corridors.csv"
  derived_from: stemper2004_passive
