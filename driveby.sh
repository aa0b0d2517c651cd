#!/usr/bin/env bash
# The main job on any machine: installs what is missing, builds the FMUs if
# they are not there, then runs `driveby` (default: all three cases of the
# paper). Arguments go to driveby, e.g. ./driveby.sh damage --damage-loss 0.3
set -euo pipefail
cd "$(dirname "$0")"
. scripts/system-packages.sh
fmu_dir=target/fmu
for f in HalfCar Track Road ProfileEstimator; do
  [ -f "$fmu_dir/$f.fmu" ] || { ./build_fmu.sh "$fmu_dir" >/dev/null; break; }
done
cargo build --release --quiet -p driveby
exec target/release/driveby --fmu-dir "$fmu_dir" "$@"
