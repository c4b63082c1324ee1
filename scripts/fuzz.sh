#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer for SECONDS each (default 60): builds only
# the harnesses (fuzz_<reader>) with clang, ASan and UBSan into ./build-fuzz
# (-DHN_FUZZ=ON; the Debian packages clang, libfuzzer-14-dev and
# libclang-rt-14-dev come with scripts/setup.sh), starts each from a copy of
# its committed corpus (tests/fuzz/corpus/<reader>), as many at once as there
# are cores, and prints per reader the executions, the coverage and any crash
# found. scripts/test.sh runs it for 5 s per reader (the smoke run that keeps
# the fuzzing build alive); long runs are for developers.
#
# Fails (exit 1) if the build fails, if a harness crashes, leaks, times out
# (10 s on one input) or runs out of memory (2 GB), or if it does not run at
# all. A crash's input is kept in build-fuzz/crashes/<reader>/ and its log in
# build-fuzz/fuzz_<reader>.log: fix the reader, then add the input to
# tests/fuzz/corpus/<reader>/ so that the normal suite keeps replaying it.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
case "$seconds" in ''|*[!0-9]*|0) echo "usage: scripts/fuzz.sh [SECONDS > 0]" >&2; exit 2;; esac
HN_SETUP_BUILD=0 bash "$here/scripts/setup.sh" >/dev/null
b="$here/build-fuzz"
mkdir -p "$b"
cmake -S "$here" -B "$b" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHN_FUZZ=ON >"$b/configure.log" 2>&1 ||
  { tail -30 "$b/configure.log" >&2; echo "fuzz: configuring build-fuzz failed" >&2; exit 1; }
readers=(model loadcase input corridor table lsdyna digitised isomme seat pulse)
cmake --build "$b" -j "$(nproc)" --target "${readers[@]/#/fuzz_}" >"$b/build.log" 2>&1 ||
  { grep -B2 -A6 -E 'error|undefined reference' "$b/build.log" | head -60 >&2
    echo "fuzz: building the harnesses failed (build-fuzz/build.log)" >&2; exit 1; }
if grep -q 'warning:' "$b/build.log"; then # clang's, not fatal here (the gate is ./build's)
  echo "fuzz: the build's warnings (build-fuzz/build.log):" >&2
  grep -A3 'warning:' "$b/build.log" >&2 || true
fi

# One reader's run: its log, its scratch corpus, its crashes; the exit code.
run_one() {
  local r=$1 work="$b/corpus/$1" crashes="$b/crashes/$1" tmp="$b/tmp/$1"
  rm -f "$b/fuzz_$r.rc"
  rm -rf "$work" "$crashes" "$tmp"; mkdir -p "$work" "$crashes" "$tmp"
  cp "$here/tests/fuzz/corpus/$r"/* "$work"/
  local rc=0
  # TMPDIR: the harnesses' scratch files (tests/fuzz/fuzz.h), which a crash leaves behind
  ( cd "$crashes" && TMPDIR="$tmp" ASAN_OPTIONS=detect_leaks=1 "$b/fuzz_$r" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$work" ) >"$b/fuzz_$r.log" 2>&1 || rc=$?
  echo "$rc" >"$b/fuzz_$r.rc"
}
jobs_max=$(nproc)
for r in "${readers[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  run_one "$r" &
done
wait

failed=0
printf '%-10s %12s %8s %8s %s\n' reader executions cov features crashes
for r in "${readers[@]}"; do
  log="$b/fuzz_$r.log"; rc=$(cat "$b/fuzz_$r.rc" 2>/dev/null || echo "none (it did not start)")
  [ -f "$log" ] || : >"$log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$last"); ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<<"$last")
  n=$(find "$b/crashes/$r" -type f 2>/dev/null | wc -l)
  printf '%-10s %12s %8s %8s %s\n' "$r" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$n"
  if [ "$rc" != 0 ] || [ "$n" -gt 0 ] || [ -z "$execs" ]; then
    failed=$((failed + 1))
    echo "--- fuzz_$r: exit $rc, $n crash input(s) in build-fuzz/crashes/$r/; from $log:" >&2
    if grep -q -E '^==[0-9]+==ERROR|deadly signal|ERROR: libFuzzer' "$log"; then
      { grep -A30 -E '^==[0-9]+==ERROR|deadly signal|ERROR: libFuzzer' "$log" || true; } |
        head -40 >&2 || true
    else
      tail -20 "$log" >&2 || true
    fi
  fi
done
if [ "$failed" -gt 0 ]; then
  echo "fuzz: $failed of ${#readers[@]} harnesses failed (logs: build-fuzz/fuzz_*.log)" >&2
  exit 1
fi
