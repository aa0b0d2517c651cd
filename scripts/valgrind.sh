#!/usr/bin/env bash
# valgrind memcheck over a co-simulation of all six FMUs through their C
# API (no fmpy, no figures): the road case, the track case healthy and
# damaged (iterated and with the one-exchange Jacobian coupling), the
# bridge case on the road over a damaged deck (both couplings) and the
# coach on the track's four loads, METRES of travel each (default 10);
# then over the error, rollback and serialization
# paths: the export layer's own tests (every refused argument, snapshots,
# a failed calculation, a refused commit, a poisoned instance) and the
# FMU-state tests through the importer on the built HalfCar.
#   ./scripts/valgrind.sh [METRES]
# Fails on any invalid read or write, use of uninitialised memory, or a
# definite or indirect leak. One "possibly lost" block of 48 bytes is the
# importer's (tempfile's thread-local RNG in the fmi crate), not the FMUs'.
set -euo pipefail
cd "$(dirname "$0")/.."
metres=${1:-10}
fmu_dir=$(./build_fmu.sh)
cargo build --release --quiet -p driveby --example cosim_all
log=$(mktemp)
trap 'rm -f "$log"' EXIT
memcheck() {
  valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 "$@" 2>&1 \
    | tee -a "$log" | grep -E "^(road|track|bridge|coach)|^test result|ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|Invalid|Conditional|uninitialised| at 0x| by 0x"
}
memcheck target/release/examples/cosim_all "$fmu_dir" "$metres"
# The test binaries, by the paths cargo reports for them.
binary() { cargo test --release --no-run "$@" 2>&1 | grep -o 'target/release/deps/[A-Za-z0-9_-]*' | tail -1; }
layer=$(binary -p fmu-export --test layer)
state=$(binary -p importer-tests --test fmu_state)
[ -n "$layer" ] && [ -n "$state" ] || { echo "valgrind.sh: test binaries not found" >&2; exit 1; }
memcheck "$layer" --test-threads=1
FMU_DIR="$fmu_dir" memcheck "$state" --test-threads=1
# For the validation table (scripts/tables.py): what the three programs' summaries say.
if [ -n "${DRIVEBY_MEASURED:-}" ]; then
  mkdir -p "$DRIVEBY_MEASURED"
  errors=$(grep -o 'ERROR SUMMARY: [0-9]*' "$log" | awk '{s += $3} END {print s}')
  lost=$(grep -Eo '(definitely|indirectly) lost: [0-9,]* bytes' "$log" | awk '{gsub(",", "", $3); s += $3} END {print s + 0}')
  tests=$(grep -Eo '^test result: ok. [0-9]+ passed' "$log" | awk '{s += $4} END {print s}')
  echo "$errors errors, $lost bytes definitely or indirectly lost; $tests layer and FMU-state tests under it" >"$DRIVEBY_MEASURED/valgrind"
fi
