#!/usr/bin/env bash
# The main job: the female model's validation on the bundled data.
#  1. the five cases against the SYNTHETIC JARI-like corridors (virtual population),
#  2. the passive neck (no reflex) against the real Stemper et al. (2004) PMHS corridors,
#  3. the passive neck, estimated and calibrated (models/female35_passive_calibrated.yaml,
#     fitted to Stemper), against Stemper and the female Humm et al. (2021) set it never saw,
#     and against both sets scaled to female35's size (docs/corridors.md: the bundled set's
#     own scaling is unknown, so two labelled variants), their ratings printed side by side,
#  4. which estimates matter: Morris elementary effects of the passive neck (tornado charts),
#  5. the embedding hosts (docs/model.md §14): the neck inside MuJoCo's humanoid, two-way,
#     beside the same neck under prescribed T1 motion; the Simbody host's
#     monolithic attachment beside co-simulation through the C ABI,
#  6. the validation report (PDF + PNGs) of all of it,
#  7. the comparison of female35 with male50 and male50 scaled to 160 cm / 50 kg on both
#     load cases: a second PDF (+ PNGs) beside the report, its reading from the measured numbers.
# Installs what it needs and builds first (scripts/setup.sh). Output: ./out/
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup.sh"
cd "$here"
hn=build/headneck
out=${HN_OUT:-out}
mkdir -p "$out"
start=$(date +%s.%N)
set -o pipefail

stemper=models/loadcases/stemper2004_passive.yaml
humm=models/loadcases/humm2021_female_passive.yaml
calibrated=models/female35_passive_calibrated.yaml
# the estimated (E) parameters of the passive neck and their physical ranges: those the
# calibration fitted (its file's header records the command), here for the sensitivity study
estimates=(--param 'damping_functions[2].c0_Nms_per_rad=0.05:3'
           --param 'stiffness.table_deg_Nm[][1]=1:2.5'
           --param stiffness.rom_extension_deg=-12:-5 --param stiffness.rom_flexion_deg=4:10
           --param stiffness.stop_torque_Nm=0.5:40 --param stiffness.stop_exponent=1.5:6
           --param stiffness.stop_dissipation_s_per_rad=0:3
           --param head.pitch_inertia_kgm2=0.012:0.020
           --param 'head.cg_from_oc_mm[0]=6:18' --param 'head.cg_from_oc_mm[1]=25:40'
           --param 't1.c7t1_joint_mm[0]=-35:-15' --param 't1.c7t1_joint_mm[1]=10:30')

echo "== 1/7: five cases vs the SYNTHETIC JARI-like corridors" >&2
$hn validate models/female35.yaml --all --out "$out/jari_synthetic" | tee "$out/jari_synthetic_scores.txt"

echo "== 2/7: passive neck vs the Stemper et al. (2004) corridors" >&2
$hn validate models/female35.yaml --case 3 --loadcase models/loadcases/stemper2004_passive.yaml \
    --out "$out/stemper2004_passive" | tee "$out/stemper2004_passive.txt"

echo "== 3/7: passive neck, estimated and calibrated, vs Stemper (fit) and Humm (female, held out)" >&2
$hn validate models/female35.yaml --case 3 --loadcase $humm \
    --out "$out/humm2021_female_passive" | tee "$out/humm2021_female_passive.txt"
$hn validate $calibrated --case 3 --loadcase $stemper \
    --out "$out/calibrated_stemper2004_passive" | tee "$out/calibrated_stemper2004_passive.txt"
$hn validate $calibrated --case 3 --loadcase $humm \
    --out "$out/calibrated_humm2021_female_passive" | tee "$out/calibrated_humm2021_female_passive.txt"

# the same sets scaled to female35's 160 cm and 50 kg (scripts/scaled_corridors.sh made them):
# from the specimens' own size (the bundled set taken as published) and from a 50th-percentile
# male (taken as scaled to one); the ISO/TS 18571 R of both models on every set, side by side
scaled=(stemper2004_passive_female35 humm2021_female_passive_female35
        stemper2004_passive_female35_from_male50 humm2021_female_passive_female35_from_male50)
for lc in "${scaled[@]}"; do
  $hn validate models/female35.yaml --case 3 --loadcase "models/loadcases/$lc.yaml" \
      --out "$out/$lc" --quiet > "$out/$lc.txt"
  $hn validate $calibrated --case 3 --loadcase "models/loadcases/$lc.yaml" \
      --out "$out/calibrated_$lc" --quiet > "$out/calibrated_$lc.txt"
done
# channel and R of each rating in DIR/scores.json; the window T
iso_R() { sed -n 's/^ *"\([a-z0-9_]*\)": {"Z".*"R": \([^,]*\), "grade".*/\1 \2/p' "$1/scores.json"; }
window() { sed -n 's/^ *"T_ms": \([0-9.]*\),*$/\1/p' "$1/scores.json" | head -1; }
side_by_side() { # TITLE DIR... : one column per folder, one row per channel, then the mean
  local title=$1; shift
  printf '\n%s\n%-18s %12s %17s %13s\n' "$title" "channel" "bundled" "specimens->F35" "50M->F35"
  local files=()
  for d in "$@"; do iso_R "$d" > "$d/.iso_R"; files+=("$d/.iso_R"); done
  awk 'FNR == 1 { k++ } { R[$1, k] = $2; if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 } }
       END { for (i = 1; i <= n; i++) { printf "%-18s", order[i]
               for (j = 1; j <= k; j++) { v = R[order[i], j]; printf " %14s", v == "" ? "-" : v == "null" ? "null" : sprintf("%.3f", v)
                 if (v != "" && v != "null") { s[j] += v; c[j]++ } }
               printf "\n" }
             printf "%-18s", "mean"; for (j = 1; j <= k; j++) printf " %14s", c[j] ? sprintf("%.3f", s[j] / c[j]) : "-"
             printf "\n" }' "${files[@]}"
  printf '%-18s' "window T (ms)"; for d in "$@"; do printf ' %14s' "$(window "$d")"; done; printf '\n'
  for d in "$@"; do rm -f "$d/.iso_R"; done
}
{
  echo "ISO/TS 18571 R of case 3 against the bundled Stemper and Humm sets and against the same"
  echo "scaled to female35 (160 cm, 50 kg): specimens->F35 from the specimens' own size (the set"
  echo "taken as published), 50M->F35 from a 50th-percentile male (taken as scaled to one, as"
  echo "SAFER HBM's notebook says). The bundled set's own scaling is unknown (docs/corridors.md)."
  for m in "" calibrated_; do
    who=$([ -n "$m" ] && echo "$calibrated (calibrated to the bundled Stemper set)" || echo "models/female35.yaml (estimated)")
    side_by_side "Stemper et al. 2004 · $who" "$out/${m}stemper2004_passive" \
        "$out/${m}stemper2004_passive_female35" "$out/${m}stemper2004_passive_female35_from_male50"
    side_by_side "Humm et al. 2021 (female) · $who" "$out/${m}humm2021_female_passive" \
        "$out/${m}humm2021_female_passive_female35" "$out/${m}humm2021_female_passive_female35_from_male50"
  done
} | tee "$out/corridor_sets.txt"

# the per-level passive neck (docs/model.md §4.6; models/female35_passive_perlevel.yaml,
# calibrated to Stemper 2.6 m/s: docs/calibration.md) on Stemper and Humm, its joint bounds
# (§4.7: the stops' share, the extension bound, the segment peaks) and its ratings beside
# the uniform calibrated neck's and SAFER HBM v11's, cell by cell (new files only)
echo "== 3b/7: the per-level passive neck vs Stemper (fit) and Humm (same laboratory and pulse)" >&2
perlevel=models/female35_passive_perlevel.yaml
$hn validate $perlevel --case 3 --loadcase $stemper \
    --out "$out/perlevel_stemper2004_passive" | tee "$out/perlevel_stemper2004_passive.txt"
$hn validate $perlevel --case 3 --loadcase $humm \
    --out "$out/perlevel_humm2021_female_passive" | tee "$out/perlevel_humm2021_female_passive.txt"
$hn joint-bounds $perlevel --case 3 --loadcase $stemper --quiet --out "$out/perlevel_joint_bounds.txt"
beside_safer() { # TITLE LOADCASE BEFORE_DIR AFTER_DIR: R before, after, SAFER v11, after - SAFER
  local title=$1 lc=$2
  iso_R "$3" > "$3/.iso_R"; iso_R "$4" > "$4/.iso_R"
  printf '\n%s\n%-18s %14s %14s %10s %9s\n' "$title" "channel" "uniform (C)" "per-level (C)" \
      "SAFER v11" "lead/gap"
  awk -F, -v lc="$lc" 'FNR == 1 { k++ }
       k == 1 { if ($1 == lc) S[$2] = $3; next }
       k == 2 { B[$1] = $2; next }
       { A[$1] = $2; order[++n] = $1 }
       END { for (i = 1; i <= n; i++) { c = order[i]; if (!(c in S)) continue
               d = A[c] - S[c]; ahead += d > 0; cells++
               printf "%-18s %14.3f %14.3f %10.3f %+9.3f %s\n", c, B[c], A[c], S[c], d,
                      (d > 0 ? "ahead" : "BEHIND") }
             printf "ahead of SAFER HBM v11 on %d of %d cells\n", ahead, cells }' \
      models/stemper2004/safer_v11_iso18571.csv FS=' ' "$3/.iso_R" "$4/.iso_R"
  rm -f "$3/.iso_R" "$4/.iso_R"
}
{
  echo "ISO/TS 18571 R of case 3 on the bundled sets: the uniform calibrated neck"
  echo "($calibrated), the per-level calibrated neck ($perlevel) and the SAFER HBM v11"
  echo "published ratings (models/stemper2004/safer_v11_iso18571.csv: a 50th-percentile male FE"
  echo "model on the same files); lead/gap = per-level - SAFER. Both necks were fitted to Stemper"
  echo "2.6 m/s only; Humm shares its laboratory and pulse: scored, but FIT more than validation."
  beside_safer "Stemper et al. 2004, 2.6 m/s (the fit set)" stemper2004_passive \
      "$out/calibrated_stemper2004_passive" "$out/perlevel_stemper2004_passive"
  beside_safer "Humm et al. 2021, female (fit-not-validation: Stemper's laboratory and pulse)" \
      humm2021_female_passive "$out/calibrated_humm2021_female_passive" \
      "$out/perlevel_humm2021_female_passive"
  echo "What limits the cells still BEHIND, and the objective's two named terms beyond the"
  echo "corridors (the stop share and the extension bound, docs/model.md §4.7): docs/calibration.md,"
  echo "\"The per-level passive neck\"."
  echo
  cat "$out/perlevel_joint_bounds.txt"
} | tee "$out/perlevel_vs_safer.txt"

echo "== 4/7: which estimates matter: Morris elementary effects of the passive neck" >&2
mkdir -p "$out/report"
$hn sensitivity models/female35.yaml --loadcase $stemper "${estimates[@]}" --method morris \
    --samples 10 --threads 2 --out "$out/sensitivity_morris.csv" \
    --report "$out/report/headneck_sensitivity.pdf" --png-dir "$out/report/sensitivity_png" \
    | tee "$out/sensitivity_morris.txt"

echo "== 5/7: the embedding hosts (plugin/hosts)" >&2
# The report's host pages compare the hosts with the paper's model: female35.yaml
# given explicitly (the hosts' default neck is female35_active.yaml); then one run
# of each host with its default, the active neck, its summary in hosts_active/.
mkdir -p "$out/hosts" "$out/hosts_active"
if [ -x build/headneck_mujoco_host ] && [ -r /usr/share/mujoco/model/humanoid/humanoid.xml ]; then
  build/headneck_mujoco_host --model "$PWD/models/female35.yaml" --case 3 \
      --out "$out/hosts/mujoco_host.csv" | tee "$out/hosts/mujoco_host.txt"
  $hn cosim models/female35.yaml --case 3 --step-ms 0.1 --quiet --out "$out/hosts/mujoco_prescribed.csv"
  build/headneck_mujoco_host --case 3 | tee "$out/hosts_active/mujoco_host.txt"
else
  echo "   the MuJoCo host is not built (Debian libmujoco-dev, libmujoco-samples): its page is left out" >&2
fi
build/headneck_simbody_host --model models/female35.yaml --case 3 --steps-ms 0.1,0.2,0.5,1,2 \
    --out-dir "$out/hosts" | tee "$out/hosts/simbody_host.txt"
build/headneck_simbody_host --case 3 --steps-ms 0.1,1 --out-dir "$out/hosts_active" \
    | tee "$out/hosts_active/simbody_host.txt"

echo "== 6/7: the validation report (PDF + one PNG per page)" >&2
$hn report models/female35.yaml --from "$out/jari_synthetic" \
    --passive $stemper --from-passive "$out/stemper2004_passive" \
    --calibrated $calibrated --calibration-log models/female35_passive_calibrated.log.csv \
    --compare-loadcase $stemper --compare-loadcase $humm \
    --compare-loadcase models/loadcases/stemper2004_passive_female35.yaml \
    --compare-loadcase models/loadcases/humm2021_female_passive_female35.yaml \
    --published models/stemper2004/safer_v11_iso18571.csv \
    --hosts "$out/hosts" \
    --out "$out/report/headneck_validation.pdf" --png-dir "$out/report/png" \
    | tee "$out/report.txt"

echo "== 6b: the active neck's own report (female35_active: at rest for 5 s, its five cases with the model's control, Stemper and Humm with control none, each joint's curve)" >&2
$hn report models/female35_active.yaml --passive $stemper --passive $humm \
    --at-rest models/loadcases/at_rest.yaml \
    --out "$out/report/headneck_active.pdf" --png-dir "$out/report/active_png" \
    | tee "$out/report_active.txt"

echo "== 7/7: female35 against male50 and male50 scaled to 160 cm / 50 kg (a second PDF)" >&2
mkdir -p "$out/compare"
$hn scale models/male50.yaml --stature-cm 160 --mass-kg 50 \
    --target-source "female35's stature and body mass (the paper: 160 cm, 50 kg)" \
    --out "$out/compare/male50_to_160cm_50kg.yaml"
$hn compare models/female35.yaml "$out/compare/male50_to_160cm_50kg.yaml" models/male50.yaml --case 3 \
    --loadcase models/loadcases/jari_synthetic.yaml --corridors models/corridors/jari_synthetic_corridors.csv \
    --loadcase models/loadcases/stemper2004_passive.yaml --corridors models/stemper2004/corridors.csv \
    --out "$out/report/headneck_comparison.pdf" --png-dir "$out/report/compare_png" \
    --json "$out/compare/compare.json" | tee "$out/compare.txt"

echo "== seat tests (docs/model.md §19): the medium pulse in the generic seat at three backsets, the volunteer scenario" >&2
if [ -x build/headneck_seat_host ]; then
  : > "$out/seat_tests.txt"
  # posture+reflex for every neck with a control block (female35_active and the males,
  # docs/model.md §17.7); the paper's female35 has none and runs passive beside them
  for b in 20 60 100; do
    $hn seat-test models/female35_active.yaml --seat models/seats/generic.yaml --pulse medium \
        --backset-mm $b --compare models/female35.yaml --compare models/male50_to_female35.yaml \
        --compare models/male50.yaml --control posture+reflex \
        --out "$out/seat_test/medium_backset_${b}mm" >> "$out/seat_tests.txt"
  done
  # the volunteers were near the 50th-percentile female: female35_active (160 cm, 50 kg) is run as built
  for d in 10 15; do
    $hn seat-test models/female35_active.yaml --seat models/seats/volunteer2021.yaml \
        --pulse volunteer2021 --backset-mm ${d}0 --published models/volunteer2021/published_hr$d.csv \
        --out "$out/seat_test/volunteer2021_hr$d" >> "$out/seat_tests.txt"
  done
else
  echo "   the seat test is not built (Debian libmujoco-dev): its pages are left out" >&2
fi

end=$(date +%s.%N)
printf '\nmain job done in %.1f s; results in %s/:\n' \
    "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$out" >&2
printf '  %s\n' "report   $out/report/headneck_validation.pdf" \
    "PNGs     $out/report/png/ (index.txt lists page, file and title)" \
    "active   $out/report/headneck_active.pdf (female35_active: per-level neck, control; at rest, Stemper and Humm passive), PNGs in $out/report/active_png/" \
    "compare  $out/report/headneck_comparison.pdf, PNGs in $out/report/compare_png/, numbers in $out/compare/compare.json" \
    "sensitivity $out/report/headneck_sensitivity.pdf (tornado charts; $out/sensitivity_morris.csv)" \
    "runs     $out/jari_synthetic/, $out/stemper2004_passive/, $out/humm2021_female_passive/," \
    "         $out/calibrated_stemper2004_passive/, $out/calibrated_humm2021_female_passive/," \
    "         and (calibrated_)<set>_female35[_from_male50]/: the sets scaled to female35" \
    "scaled   $out/corridor_sets.txt: ISO R on the bundled and the female-scaled sets side by side" \
    "perlevel $out/perlevel_vs_safer.txt: the per-level neck beside SAFER HBM v11, cell by cell," \
    "         and its joint bounds; runs in $out/perlevel_stemper2004_passive/, ..._humm2021_female_passive/" \
    "         (case<N>.csv, case<N>_errors.csv, scores.json)" \
    "hosts    $out/hosts/ (the MuJoCo and Simbody hosts' runs and summaries)" \
    "seat     $out/seat_test/*/ (report.pdf, criteria.json, time histories), $out/seat_tests.txt" \
    "tables   $out/*.txt" >&2
