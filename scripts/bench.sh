#!/usr/bin/env bash
# Runs the criterion benches of the core and writes docs/benchmarks.md from
# criterion's own estimates (medians), with the machine they ran on.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench core --quiet >/dev/null
./build_fmu.sh >/dev/null
cargo build --release --quiet -p driveby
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
    "20 samples of a batch each); nothing here is typed by hand. This is a shared 2-core VM:",
    "repeated runs have moved these medians by up to about 30 %; compare within one report.",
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
import statistics, tempfile, time
walls = []
out = tempfile.mkdtemp(prefix="driveby-bench")
for _ in range(5):
    t0 = time.perf_counter()
    subprocess.run(["target/release/driveby", "all", "--quiet", "--out", out], check=True)
    walls.append(time.perf_counter() - t0)
track = json.load(open(os.path.join(out, "track.json")))
road = json.load(open(os.path.join(out, "road.json")))
lines += [
    "",
    f"A plain NumPy loop of the same direct method takes about 33 us per sample on this",
    f"machine (the figure given in issue 2; the NumPy benchmark itself is issue 6's work):",
    f"the Rust inverse is about {ratio:.0f}x faster.",
    "",
    "## End to end (`target/release/driveby all --quiet`, median of 5 runs)",
    "",
    "Road, healthy track, damaged track (three co-simulations through the FMUs, the monolithic",
    "reference checks, CSV, JSON and six figures):",
    "",
    f"- wall time: {statistics.median(walls):.2f} s (runs: {', '.join(f'{w:.2f}' for w in walls)})",
    f"- road case: {road['steps_per_second']:.0f} communication steps/s, real-time factor {road['real_time_factor']:.0f}",
    f"- track case (iterate, {track['coupling']['mean_passes']:.2f} passes per point): "
    f"{track['steps_per_second']:.0f} steps/s, real-time factor {track['real_time_factor']:.0f}",
    "",
]
open("docs/benchmarks.md", "w").write("\n".join(lines))
print("\n".join(lines))
PY
