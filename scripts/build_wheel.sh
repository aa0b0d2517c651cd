#!/usr/bin/env bash
# Builds the driveby Python wheel (python/: PyO3 + maturin, release) into
# target/wheels and installs it into .venv (which must have maturin, from
# fmpy_tests/requirements.txt). The test command and scripts/bench.sh run it.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf target/wheels
.venv/bin/maturin build --release --quiet -m python/Cargo.toml -o target/wheels -i .venv/bin/python
.venv/bin/pip install --quiet --disable-pip-version-check --force-reinstall --no-deps target/wheels/driveby-*.whl
