# Derived by `headneck scale-corridors` (docs/corridors.md, docs/model.md §15.3) from load case models/loadcases/stemper2004_passive.yaml: its corridors models/stemper2004/corridors.csv and its input models/inputs/stemper2004_t1.csv, every number dimensionally scaled; nothing else changed.
# Command: headneck scale-corridors models/loadcases/stemper2004_passive.yaml --from-stature-cm 170 --from-mass-kg 65 --from-source a --to-stature-cm 160 --to-mass-kg 50 --to-source b --out-corridors - --out-input /tmp/hn_test_4rwaJa/ref.csv --out-loadcase x.yaml
# Rule: dimensional analysis (Mertz 1984; Irwin & Mertz 1997): lambda_L = S / S0 (stature), lambda_M = M / M0 (body mass), equal tissue modulus lambda_E = 1, lambda_rho = lambda_M / lambda_L^3, lambda_T = lambda_L sqrt(lambda_rho / lambda_E).
# From (S0, M0): 170 cm, 65 kg: a
# To (S, M): 160 cm, 50 kg: b
# Factors: lambda_L = 0.941176, lambda_M = 0.769231, lambda_rho = 0.922664, lambda_T = 0.904051. Times x lambda_T; lengths x lambda_L; angles unchanged; velocities x lambda_L/lambda_T = 1.04107; accelerations x lambda_L/lambda_T^2 = 1.15156; angular accelerations x 1/lambda_T^2 = 1.22353; forces x lambda_M lambda_L/lambda_T^2; moments x lambda_M lambda_L^2/lambda_T^2.
# The source corridors' own relation to their specimens' size: scaling unknown (evidence: SAFER HBM's notebook for this test says the literature corridors are scaled to the 50th percentile male by dimensional scaling, but gives no factors or sizes, and its code draws and rates this file unchanged; the pulse integrates to 2.385 m/s over 0-110 ms (its title: 2.58 m/s; the paper: 2.6), which no dimensional factor from the specimens' stated sizes reproduces; the paper's own values could not be compared. See models/stemper2004/README.md and docs/corridors.md)
name: stemper2004_passive_to_160cm_50kg
description: "stemper2004_passive, corridors and pulse scaled from 170 cm, 65 kg to 160 cm, 50 kg (headneck scale-corridors)"
input: ../../tmp/hn_test_4rwaJa/ref.csv
sled_initial_velocity_kmh: 0   # x lambda_L / lambda_T
rail_angle_deg: 0
posture: neutral
damping: passive
control: none
corridors: /work/main/-
synthetic: false
corridor_scaling:
  status: scaled
  factors: {time: 0.904051, length: 0.941176, mass: 0.769231}
  from: "170 cm, 65 kg: a"
  to: "160 cm, 50 kg: b"
  evidence: "derived by headneck scale-corridors from stemper2004_passive, whose corridors are: scaling unknown; the rule and both anthropometries are stated in the header of /work/main/-"
  derived_from: stemper2004_passive
