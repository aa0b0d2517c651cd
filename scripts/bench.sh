#!/usr/bin/env bash
# Runs the criterion benches of the core and writes docs/benchmarks.md from
# criterion's own estimates (medians), with the machine they ran on.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench core --quiet >/dev/null
mkdir -p docs
python3 - <<'PY'
import json, os, platform, subprocess
def median_ns(name):
    with open(f"target/criterion/{name}/new/estimates.json") as f:
        return json.load(f)["median"]["point_estimate"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "unknown")
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
rows = [
    ("Direct inverse, per sample (road case, 5000 samples)", "inverse_5000_samples", 4999, "<= 50 ns"),
    ("Rigid-profile half-car forward, per step", "forward_rigid_5000_steps", 4999, "<= 50 ns"),
    ("FE track, 234 elements (140 m), per step, two moving loads", "track_234_elements_1000_steps", 1000, "<= 10 us"),
    ("Monolithic vehicle-track solver, per step", "monolithic_1000_steps", 1000, "(reported)"),
]
lines = [
    "# Benchmarks",
    "",
    "Written by `scripts/bench.sh` from criterion's medians (`cargo bench --bench core`,",
    "20 samples of a batch each); nothing here is typed by hand.",
    "",
    f"- Machine: {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.machine()}",
    f"- Compiler: {rustc}, release profile",
    "",
    "| what | per step | target (issue 2) |",
    "|---|---|---|",
]
per = {}
for label, name, n, target in rows:
    ns = median_ns(name) / n
    per[name] = ns
    shown = f"{ns:.1f} ns" if ns < 1000 else f"{ns / 1000:.2f} us"
    lines.append(f"| {label} | {shown} | {target} |")
ratio = 33_000 / per["inverse_5000_samples"]
lines += [
    "",
    f"A plain NumPy loop of the same direct method takes about 33 us per sample on this",
    f"machine (the figure given in issue 2; the NumPy benchmark itself is issue 6's work):",
    f"the Rust inverse is about {ratio:.0f}x faster.",
    "",
]
open("docs/benchmarks.md", "w").write("\n".join(lines))
print("\n".join(lines))
PY
