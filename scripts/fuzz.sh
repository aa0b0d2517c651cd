#!/usr/bin/env bash
# Fuzzes the exported C API of every FMU that fmus/manifest lists (random
# call sequences through the fmi3 and through the fmi2 entry points) and its
# fmi3DeserializeFMUState (random and edited bytes) with libFuzzer:
#   ./scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 60; three targets per FMU)
# The fuzz crate's Cargo.toml and its targets (api_<folder>, api2_<folder>,
# deserialize_<folder>) are written here from the manifest, so a new FMU is
# fuzzed without an edit; their bodies are fuzz/api.rs, fuzz/api2.rs and
# fuzz/deserialize.rs.
# Needs cargo-fuzz (cargo install cargo-fuzz); the machine's stable rustc is
# used with RUSTC_BOOTSTRAP=1 for the sanitizer flags. Crashes land in
# fuzz/artifacts/<target>/ and make this script exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${1:-60}
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked

# folder and library name of each FMU (columns 2 and 3 of the manifest).
fmus=$(grep -v '^#' ../fmus/manifest | awk 'NF {print $2 ":" $3}')
{
  cat <<'TOML'
# Written by scripts/fuzz.sh from fmus/manifest: edit that, not this.
[package]
name = "driveby-fuzz"
version = "0.0.0"
publish = false
edition = "2021"

[package.metadata]
cargo-fuzz = true

# Kept out of the main workspace: it needs libFuzzer and a nightly-only flag.
[workspace]
members = ["."]

[profile.release]
debug = 1

[dependencies]
libfuzzer-sys = "0.4"
fmu-export = { path = "../crates/fmu-export" }
TOML
  for f in $fmus; do
    echo "${f#*:} = { package = \"fmu-${f%%:*}\", path = \"../fmus/${f%%:*}\" }"
  done
  for f in $fmus; do
    for kind in api api2 deserialize; do
      printf '\n[[bin]]\nname = "%s_%s"\npath = "fuzz_targets/%s_%s.rs"\ntest = false\ndoc = false\nbench = false\n' \
        "$kind" "${f%%:*}" "$kind" "${f%%:*}"
    done
  done
} >Cargo.toml
rm -rf fuzz_targets && mkdir fuzz_targets
for f in $fmus; do
  for kind in api api2 deserialize; do
    # api2 drives the fmi2 exports; its logger is variadic (c_variadic).
    exports=fmi3_exports feature=""
    if [ "$kind" = api2 ]; then exports=fmi2_exports feature='#![feature(c_variadic)]\n'; fi
    printf '#![no_main]\n%b//! Written by scripts/fuzz.sh: %s of fuzz/%s.rs on the %s FMU.\nuse %s::%s as e;\ntype M = e::Model;\ninclude!("../%s.rs");\n' \
      "$feature" "$kind" "$kind" "${f%%:*}" "${f#*:}" "$exports" "$kind" >"fuzz_targets/${kind}_${f%%:*}.rs"
  done
done

export RUSTC_BOOTSTRAP=1
status=0
for f in $fmus; do
  for kind in api api2 deserialize; do
    t=${kind}_${f%%:*}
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
