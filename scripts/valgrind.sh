#!/usr/bin/env bash
# valgrind memcheck over a co-simulation of all four FMUs through their C
# API (no fmpy, no figures): the road case and the track case healthy and
# damaged, METRES of travel each (default 10).
#   ./scripts/valgrind.sh [METRES]
# Fails on any invalid read or write, use of uninitialised memory, or a
# definite or indirect leak. One "possibly lost" block of 48 bytes is the
# importer's (tempfile's thread-local RNG in the fmi crate), not the FMUs'.
set -euo pipefail
cd "$(dirname "$0")/.."
metres=${1:-10}
fmu_dir=$(./build_fmu.sh)
cargo build --release --quiet -p driveby --example cosim_all
valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 \
  target/release/examples/cosim_all "$fmu_dir" "$metres" 2>&1 \
  | grep -E "^(road|track)|ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|Invalid"
