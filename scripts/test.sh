#!/usr/bin/env bash
# The project's test command (README, "Test"): sets up what a fresh machine
# lacks, then runs every check. Safe to run again: finished steps are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '\n== %s\n' "$*"; }

say "System packages (scripts/system-packages.sh)"
. scripts/system-packages.sh

say "Python venv with the pinned fmpy, ecospy, libcosimpy, fmutool, maturin and dask (fmpy_tests/requirements.txt)"
# Re-made when a pinned package is missing (an older venv lacks the masters).
if ! .venv/bin/python -c "import fmpy, pytest, numpy, ecospy, libcosimpy, fmu_manipulation_toolbox, maturin, distributed" 2>/dev/null; then
  rm -rf .venv
  if ! python3 -m venv .venv 2>/dev/null; then
    # Debian's python3 needs its venv package; pyenv builds have it.
    apt-get update -qq && apt-get install -y -qq python3-venv
    python3 -m venv .venv
  fi
  .venv/bin/pip install -q --disable-pip-version-check -r fmpy_tests/requirements.txt
fi

# The tests record what they measure here; the pages' tables are checked
# against it at the end (scripts/tables.py).
export DRIVEBY_MEASURED="$PWD/target/measured"
rm -rf "$DRIVEBY_MEASURED"

say "Formatting and lints"
cargo fmt --all --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo clippy -p driveby-core --features baseline --all-targets --quiet -- -D warnings
# The committed icons are what scripts/make_icons.py draws.
python3 scripts/make_icons.py --check

say "Build the FMUs"
fmu_dir=$(./build_fmu.sh)
echo "FMUs in $fmu_dir"

say "The Python wheel of the core (python/: PyO3 + maturin) into .venv"
./scripts/build_wheel.sh

say "Rust tests (core physics, model descriptions, signatures, the fmi importer and driveby on the built FMUs)"
FMU_DIR="$fmu_dir" cargo test --workspace --release --quiet

say "The cross-entropy baseline (feature baseline: tests/baseline.rs)"
cargo test --release --quiet --features baseline --test baseline

say "valgrind memcheck over every FMU through its C API"
./scripts/valgrind.sh 10

say "fmpy tests, and every command of the README and docs/ as printed (fmpy_tests/test_manual.py)"
FMU_DIR="$fmu_dir" .venv/bin/python -m pytest fmpy_tests -q -rA -s

say "The result tables of the README and docs/ against what the tests measured (scripts/tables.py)"
.venv/bin/python scripts/tables.py "$DRIVEBY_MEASURED"
