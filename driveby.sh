#!/usr/bin/env bash
# The main job on any machine: installs what is missing, brings the FMUs up
# to date (cargo rebuilds only what changed), installs the `driveby` command
# where cargo puts commands (~/.cargo/bin, on the PATH of a rustup shell),
# then runs it with the given arguments (none: `driveby all`, the paper's
# road, track and damage cases, the field case and the bridge case -> out/):
#   ./driveby.sh
#   ./driveby.sh damage --damage-loss 0.3
#   ./driveby.sh --help
set -euo pipefail
cd "$(dirname "$0")"
. scripts/system-packages.sh
# Every case command reads its FMUs from here (its --fmu-dir still wins).
export DRIVEBY_FMU_DIR="$PWD/target/fmu"
# Always: FMUs left from an older checkout would run under the new master.
./build_fmu.sh "$DRIVEBY_FMU_DIR" >/dev/null
# The workspace's own target folder, so the build is cargo's usual
# incremental one; --locked: the versions Cargo.lock pins.
cargo install --quiet --locked --path driveby --target-dir target
bin="${CARGO_HOME:-$HOME/.cargo}/bin"
if [ "$(command -v driveby)" != "$bin/driveby" ]; then
  echo "driveby.sh: driveby is installed in $bin, which is not first on your PATH: add it (export PATH=\"$bin:\$PATH\") to type driveby in a new shell" >&2
fi
exec "$bin/driveby" "$@"
