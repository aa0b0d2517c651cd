#!/usr/bin/env bash
# Fuzzes the exported C API of every FMU (random call sequences) and
# fmi3DeserializeFMUState (random and edited bytes) with libFuzzer:
#   ./scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 60; 8 targets)
# Needs cargo-fuzz (cargo install cargo-fuzz); the machine's stable rustc is
# used with RUSTC_BOOTSTRAP=1 for the sanitizer flags. Crashes land in
# fuzz/artifacts/<target>/ and make this script exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${1:-60}
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
export RUSTC_BOOTSTRAP=1
status=0
for fmu in halfcar track road estimator; do
  for kind in api deserialize; do
    t=${kind}_$fmu
    printf '%-22s ' "$t"
    if cargo fuzz run -O "$t" -- -max_total_time="$secs" -print_final_stats=1 >"/tmp/fuzz-$t.log" 2>&1; then
      runs=$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "/tmp/fuzz-$t.log" | grep -o '[0-9]*$' || echo '?')
      cov=$(grep -o 'cov: [0-9]*' "/tmp/fuzz-$t.log" | tail -1 || true)
      echo "ok: $runs runs in ${secs} s, $cov"
    else
      echo "FAILED: see /tmp/fuzz-$t.log and fuzz/artifacts/$t/"
      status=1
    fi
  done
done
exit $status
