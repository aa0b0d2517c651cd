#!/usr/bin/env bash
# Builds the FMUs of fmus/manifest (profile dist: release with LTO) and packs them into one folder:
#   ./build_fmu.sh [OUTPUT_DIR]      (default: target/fmu)
# Each .fmu holds modelDescription.xml (from modelDescription/),
# binaries/x86_64-linux/<modelIdentifier>.so and documentation/index.html;
# beside them HalfCarRoad.ssp and HalfCarTrack.ssp (scripts/make_ssp.py).
set -euo pipefail
top=$(cd "$(dirname "$0")" && pwd)
out=${1:-$top/target/fmu}
die() { echo "build_fmu.sh: $*" >&2; exit 1; }

command -v cargo >/dev/null || die "cargo is not installed"
command -v python3 >/dev/null || die "python3 is needed to zip the FMUs"
[ "$(uname -sm)" = "Linux x86_64" ] || die "only x86_64-linux binaries are built here (this is $(uname -sm))"

cd "$top"
# The FMUs: fmus/manifest, one "modelIdentifier folder library" per line.
mapfile -t fmus < <(grep -v '^#' fmus/manifest | awk 'NF == 3')
[ ${#fmus[@]} -gt 0 ] || die "fmus/manifest lists no FMU"
packages=()
for line in "${fmus[@]}"; do
  read -r _ folder _ <<< "$line"
  packages+=(-p "fmu-$folder")
done
cargo build --profile dist --quiet "${packages[@]}" || die "cargo build failed"

mkdir -p "$out"
for line in "${fmus[@]}"; do
  read -r id _ lib <<< "$line"
  so=target/dist/lib$lib.so
  xml=modelDescription/$id.xml
  [ -f "$so" ] || die "$so was not built"
  [ -f "$xml" ] || die "$xml is missing"
  stage=$(mktemp -d)
  mkdir -p "$stage/binaries/x86_64-linux" "$stage/documentation"
  cp "$so" "$stage/binaries/x86_64-linux/$id.so"
  cp "$xml" "$stage/modelDescription.xml"
  # Generated from the variable table and the README (fmu-checks: a test fails if it drifts).
  doc=documentation/$id.html
  [ -f "$doc" ] || die "$doc is missing (UPDATE_MODEL_DESCRIPTION=1 cargo test writes it)"
  cp "$doc" "$stage/documentation/index.html"
  python3 - "$stage" "$out/$id.fmu" <<'PY' || die "zipping $id failed"
import os, sys, zipfile
stage, target = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk(stage):
        for f in sorted(files):
            p = os.path.join(root, f)
            z.write(p, os.path.relpath(p, stage))
PY
  rm -rf "$stage"
done
# The paper's systems around them, for SSP importers (Ecos).
python3 scripts/make_ssp.py "$out" || die "writing the SSPs failed"
echo "$out"
