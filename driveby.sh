#!/usr/bin/env bash
# The main job on any machine: installs what is missing, brings the FMUs up
# to date (cargo rebuilds only what changed), then runs `driveby` (default:
# all three cases of the paper). Arguments go to driveby, e.g.
# ./driveby.sh damage --damage-loss 0.3
set -euo pipefail
cd "$(dirname "$0")"
. scripts/system-packages.sh
fmu_dir=target/fmu
# Always: FMUs left from an older checkout would run under the new master.
./build_fmu.sh "$fmu_dir" >/dev/null
cargo build --release --quiet -p driveby
exec target/release/driveby --fmu-dir "$fmu_dir" "$@"
