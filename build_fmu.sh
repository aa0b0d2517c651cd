#!/usr/bin/env bash
# Builds the FMUs of fmus/manifest (profile dist: release with LTO) and packs them into one folder:
#   ./build_fmu.sh [--target TRIPLE]... [OUTPUT_DIR]      (default: this machine's triple; target/fmu)
# Each .fmu (FMI 3) holds what modelDescription/<modelIdentifier>/ keeps in the archive's layout
# (modelDescription.xml, documentation/index.html, terminalsAndIcons/ with terminalsAndIcons.xml,
# icon.png, icon.svg) and binaries/<platform>/<modelIdentifier>.<so|dll|dylib> for every
# --target: several --target give one FMU with several platforms' binaries.
# In OUTPUT_DIR/fmi2/ the FMI 2.0 FMU of each, same file name: the same binary (it exports
# the fmi2* functions too), modelDescription/<modelIdentifier>/fmi2/modelDescription.xml,
# documentation/index.html, and
# the SSPs around the FMI 2 FMUs.
# Beside them HalfCarRoad.ssp, HalfCarTrack.ssp, HalfCarBridge.ssp and HalfCarRoadBridge.ssp
# (scripts/make_ssp.py).
#   ./build_fmu.sh --platform TRIPLE      prints the FMI platform folder of a Rust triple
#   ./build_fmu.sh --help                 prints this
set -euo pipefail
top=$(cd "$(dirname "$0")" && pwd)
die() { echo "build_fmu.sh: $*" >&2; exit 1; }

# The Rust target triples we map to FMI 3 platform tuples (FMI 3.0 section 2.5.1.4:
# <arch>-<sys>, with the library extension of that system).
platform_of() {
  case "$1" in
    x86_64-unknown-linux-gnu|x86_64-unknown-linux-musl) echo "x86_64-linux so" ;;
    aarch64-unknown-linux-gnu|aarch64-unknown-linux-musl) echo "aarch64-linux so" ;;
    i686-unknown-linux-gnu) echo "x86-linux so" ;;
    x86_64-pc-windows-msvc|x86_64-pc-windows-gnu) echo "x86_64-windows dll" ;;
    i686-pc-windows-msvc|i686-pc-windows-gnu) echo "x86-windows dll" ;;
    aarch64-pc-windows-msvc) echo "aarch64-windows dll" ;;
    x86_64-apple-darwin) echo "x86_64-darwin dylib" ;;
    aarch64-apple-darwin) echo "aarch64-darwin dylib" ;;
    *) return 1 ;;
  esac
}
# FMI 2.0 section 2.1 names only five platform folders; FMI 2 has none for
# aarch64, so an FMI 2 FMU carries the other targets' binaries only.
fmi2_platform_of() {
  case "$1" in
    x86_64-linux) echo linux64 ;;
    x86-linux) echo linux32 ;;
    x86_64-windows) echo win64 ;;
    x86-windows) echo win32 ;;
    x86_64-darwin) echo darwin64 ;;
    *) return 1 ;;
  esac
}
known="x86_64/aarch64-unknown-linux-gnu|musl, i686-unknown-linux-gnu, x86_64/i686-pc-windows-msvc|gnu, aarch64-pc-windows-msvc, x86_64/aarch64-apple-darwin"

targets=()
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --target)
      [ $# -ge 2 ] || die "--target needs a Rust target triple ($known)"
      platform_of "$2" >/dev/null || die "unknown target $2: expected one of $known"
      targets+=("$2"); shift 2 ;;
    --platform)
      [ $# -ge 2 ] || die "--platform needs a Rust target triple"
      p=$(platform_of "$2") || die "unknown target $2: expected one of $known"
      echo "${p% *}"; exit 0 ;;
    -h|--help)
      # The header comment is the manual.
      sed -n '2,/^set -euo pipefail/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option $1 (options: --target TRIPLE, --platform TRIPLE, --help)" ;;
    *) [ -z "$out" ] || die "one output folder only (got $out and $1)"; out=$1; shift ;;
  esac
done
out=${out:-$top/target/fmu}

command -v cargo >/dev/null || die "cargo is not installed"
command -v python3 >/dev/null || die "python3 is needed to zip the FMUs"
host=$(rustc -vV | sed -n 's/^host: //p')
[ ${#targets[@]} -gt 0 ] || targets=("$host")
for t in "${targets[@]}"; do
  # A cross build needs the target's standard library (rustup target add) and a linker for it.
  libdir=$(rustc --print target-libdir --target "$t" 2>/dev/null || true)
  if [ "$t" != "$host" ] && ! ls "$libdir"/libstd-*.rlib >/dev/null 2>&1; then
    die "this toolchain has no standard library for $t: run 'rustup target add $t' (and install its linker), or build on a $t machine and merge the binaries/ folders"
  fi
done

cd "$top"
# The FMUs: fmus/manifest, one "modelIdentifier folder library icon" per line.
mapfile -t fmus < <(grep -v '^#' fmus/manifest | awk 'NF >= 3 {print $1, $2, $3}')
[ ${#fmus[@]} -gt 0 ] || die "fmus/manifest lists no FMU"
packages=()
for line in "${fmus[@]}"; do
  read -r _ folder _ <<< "$line"
  packages+=(-p "fmu-$folder")
done
for t in "${targets[@]}"; do
  # The host's build stays in target/dist, where the tests and benchmarks find it.
  if [ "$t" = "$host" ]; then
    cargo build --profile dist --quiet "${packages[@]}" || die "cargo build failed"
  else
    cargo build --profile dist --quiet --target "$t" "${packages[@]}" || die "cargo build --target $t failed"
  fi
done

# The library cargo writes for `lib` on target `t`, and its platform folder and extension.
library() {
  local t=$1 lib=$2 dir=target/dist
  [ "$t" = "$host" ] || dir=target/$t/dist
  read -r platform ext <<< "$(platform_of "$t")"
  case "$ext" in
    dll) echo "$dir/$lib.dll $platform $ext" ;;
    *) echo "$dir/lib$lib.$ext $platform $ext" ;;
  esac
}

zip_folder() {
  python3 - "$1" "$2" <<'PY'
import os, sys, zipfile
stage, target = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk(stage):
        for f in sorted(files):
            p = os.path.join(root, f)
            z.write(p, os.path.relpath(p, stage))
PY
}

mkdir -p "$out/fmi2"
for line in "${fmus[@]}"; do
  read -r id _ lib <<< "$line"
  # The generated interface files (fmu-checks writes them from the crate's table).
  dir=modelDescription/$id
  xml=$dir/modelDescription.xml
  xml2=$dir/fmi2/modelDescription.xml
  [ -f "$xml" ] || die "$xml is missing"
  [ -f "$xml2" ] || die "$xml2 is missing (UPDATE_MODEL_DESCRIPTION=1 cargo test writes it)"
  # Generated from the variable table and docs/fmus.md (fmu-checks: a test fails if it drifts).
  doc=$dir/documentation/index.html
  [ -f "$doc" ] || die "$doc is missing (UPDATE_MODEL_DESCRIPTION=1 cargo test writes it)"
  stage=$(mktemp -d)
  stage2=$(mktemp -d)
  mkdir -p "$stage/documentation" "$stage2/documentation"
  for t in "${targets[@]}"; do
    read -r built platform ext <<< "$(library "$t" "$lib")"
    [ -f "$built" ] || die "$built was not built"
    mkdir -p "$stage/binaries/$platform"
    cp "$built" "$stage/binaries/$platform/$id.$ext"
    if platform2=$(fmi2_platform_of "$platform"); then
      mkdir -p "$stage2/binaries/$platform2"
      cp "$built" "$stage2/binaries/$platform2/$id.$ext"
    fi
  done
  cp "$xml" "$stage/modelDescription.xml"
  cp "$xml2" "$stage2/modelDescription.xml"
  cp "$doc" "$stage/documentation/index.html"
  cp "$doc" "$stage2/documentation/index.html"
  # Terminals from the FMU's table (fmu-checks), icons from scripts/make_icons.py (FMI 3 only).
  terminals=$dir/terminalsAndIcons/terminalsAndIcons.xml
  if [ -f "$terminals" ]; then
    mkdir -p "$stage/terminalsAndIcons"
    cp "$terminals" "$stage/terminalsAndIcons/terminalsAndIcons.xml"
    for ext in png svg; do
      icon=$dir/terminalsAndIcons/icon.$ext
      [ -f "$icon" ] || die "$icon is missing (scripts/make_icons.py writes it)"
      cp "$icon" "$stage/terminalsAndIcons/icon.$ext"
    done
  fi
  zip_folder "$stage" "$out/$id.fmu" || die "zipping $id failed"
  if [ -d "$stage2/binaries" ]; then
    zip_folder "$stage2" "$out/fmi2/$id.fmu" || die "zipping the FMI 2 $id failed"
  else
    echo "build_fmu.sh: no FMI 2 platform for ${targets[*]}: no FMI 2 $id.fmu" >&2
  fi
  rm -rf "$stage" "$stage2"
done
# The paper's systems around them, for SSP importers (Ecos; libcosim with the FMI 2 ones).
python3 scripts/make_ssp.py "$out" || die "writing the SSPs failed"
if [ -f "$out/fmi2/HalfCar.fmu" ]; then
  python3 scripts/make_ssp.py "$out/fmi2" || die "writing the FMI 2 SSPs failed"
fi
echo "$out"
