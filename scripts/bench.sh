#!/usr/bin/env bash
# Runs every benchmark and writes docs/benchmarks.md from what they print
# (criterion medians, JSON lines); nothing in the report is typed by hand
# except the flop counts per step, which are derived from the kernels
# (see FLOPS below). Takes about eight minutes (two of them the CE baseline over 100 m).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/system-packages.sh
fmu_dir=$(./build_fmu.sh)
[ -x .venv/bin/python ] || { python3 -m venv .venv && .venv/bin/pip install -q -r fmpy_tests/requirements.txt; }
./scripts/build_wheel.sh
cargo bench --bench core --quiet >/dev/null 2>&1
FMU_DIR="$fmu_dir" cargo bench -p driveby --bench fmi_overhead --quiet >/dev/null 2>&1
cargo build --profile dist --quiet -p driveby
cargo build --profile dist --quiet --features baseline --example baseline
cargo build --profile dist --quiet --example long_line
cargo build --profile dist --quiet -p fmu-halfcar --example prof_api
cargo build --profile dist --quiet --example bus_ride
cargo build --profile dist --quiet --example coach_ride
work=$(mktemp -d)
target/dist/examples/baseline 5 plain > "$work/baseline_plain.json"
target/dist/examples/baseline 100 > "$work/baseline.json"
target/dist/examples/long_line 10 9950 30 > "$work/long_line.jsonl"
target/dist/examples/prof_api > "$work/prof_api.json"
target/dist/driveby road --quiet --fmu-dir "$fmu_dir" --out "$work/road"
.venv/bin/python scripts/bench/python_direct.py "$work/road/road.csv" "$fmu_dir/ProfileEstimator.fmu" > "$work/python.json"
for m in direct damped kalman; do
  for n in "0.01 1e-4" "0.001 1e-5"; do
    set -- $n
    target/dist/driveby road --quiet --fmu-dir "$fmu_dir" --out "$work/noisy-$m-$1" \
      --method "$m" --add-noise-acc "$1" --add-noise-pitch-rate "$2"
  done
done
target/dist/driveby track --quiet --fmu-dir "$fmu_dir" --out "$work/long" \
  --track-length 10000 --x-start 20 --x-end 9970 --window 30
.venv/bin/python scripts/bench/fleet.py "$work/fleet" > "$work/fleet.json" 2>/dev/null
# Real rides: a bus's 0.5 km, 5 km and 50 km at 1 kHz (a stop every kilometre, the
# recorder started in motion) through `driveby estimate`, user CPU and
# peak memory of each run (one Python parent per run: its children's rusage).
for km in 0.5 5 50; do
  target/dist/examples/bus_ride "$km" "$work/ride$km.csv" > "$work/ride$km.json"
  for std in no-std std; do
    flag=$([ "$std" = no-std ] && echo --no-std || true)
    python3 -c 'import json,resource,subprocess,sys; subprocess.run(sys.argv[1:],check=True); r=resource.getrusage(resource.RUSAGE_CHILDREN); print(json.dumps({"user_s": r.ru_utime, "max_rss_kb": r.ru_maxrss}))' \
      target/dist/driveby estimate "$work/ride$km.csv" --quiet $flag --out "$work/ride$km-$std" > "$work/ride$km-$std.run.json"
  done
done
# The coach's fleet cost: the bogie coach (body and bogie sensors) and the track
# half-car over the same 5 km of an FRA class 6 line at 30 m/s, `estimate --no-std`.
for v in coach halfcar; do
  target/dist/examples/coach_ride 5 "$work/$v-ride.csv" "$v" > "$work/$v-ride.json"
  vehicle=$([ "$v" = coach ] && echo coach || echo track)
  python3 -c 'import json,resource,subprocess,sys; subprocess.run(sys.argv[1:],check=True); r=resource.getrusage(resource.RUSAGE_CHILDREN); print(json.dumps({"user_s": r.ru_utime, "max_rss_kb": r.ru_maxrss}))' \
    target/dist/driveby estimate "$work/$v-ride.csv" --vehicle "$vehicle" --no-std --quiet --out "$work/$v-ride" > "$work/$v-ride.run.json"
done
for i in 1 2 3 4 5; do
  /usr/bin/env python3 -c 'import time,subprocess,sys; t=time.perf_counter(); subprocess.run(sys.argv[1:],check=True); print(time.perf_counter()-t)' \
    target/dist/driveby all --quiet --fmu-dir "$fmu_dir" --out "$work/all" >> "$work/walls.txt"
done
mkdir -p docs
WORK="$work" python3 - <<'PY'
import json, os, statistics, subprocess
work = os.environ["WORK"]
def med(name):
    with open(f"target/criterion/{name}/new/estimates.json") as f:
        return json.load(f)["median"]["point_estimate"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "unknown")
mhz = max(float(l.split(":")[1]) for l in open("/proc/cpuinfo") if l.startswith("cpu MHz"))
mem_gib = next(int(l.split()[1]) for l in open("/proc/meminfo") if l.startswith("MemTotal")) / 2**20
flags = next((l for l in open("/proc/cpuinfo") if l.startswith("flags")), "")
# Peak of one core: two 256-bit FMA pipes (AVX2 + FMA) = 16 double flops a cycle.
peak = mhz * 1e6 * (16 if " fma" in flags and " avx2" in flags else 4)
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
ns = lambda x: f"{x:.1f} ns" if x < 1e3 else (f"{x / 1e3:.2f} us" if x < 1e6 else f"{x / 1e6:.2f} ms")
# FLOPS per step, counted from the kernels: the inverse's eqs 9-23 with the
# 4x4 force rows (~150); the forward car's K̄⁻¹ history products (~130);
# the rail per DOF: fused K/M band pass 56, forward and backward solves
# 16, history 4, Newmark update 8 (~84 per DOF, 2 DOF per element).
dofs = lambda elements: 2 * (elements + 1)
rows = [
    ("Direct inverse, per sample", med("inverse_5000_samples") / 4999, 150, "<= 50 ns"),
    ("Rigid-profile half-car forward, per step", med("forward_rigid_5000_steps") / 4999, 130, "<= 50 ns"),
    # Kalman, 10 states: predict A P Aᵀ 2000, Joseph update 2200, gain and
    # S 300, smoother gain (10x10 Cholesky and 10 solves) 2300, map 200:
    # about 7000 multiply-adds, 14000 flops; the fixed lag adds about three
    # 10x10 compositions (6000 flops) amortised per step.
    ("Kalman filter (lag 0), per sample", med("kalman_lag_0s_5000_samples") / 4999, 14000, ""),
    ("Kalman filter + fixed-lag smoother (2 s), per sample", med("kalman_lag_2s_5000_samples") / 4999, 20000, ""),
    ("Kalman filter + offline RTS smoother, per sample", med("kalman_offline_smoother_5000_samples") / 4999, 14200, ""),
    # The delay-line smoother, n = 257 states (247 line points). Covariance
    # filter: predict 2 n (8·13 + n), two scalar Joseph updates about 4 n²
    # each, the backward pass about 6 n. Invariant filter of rank a: per
    # column of Y 10 n (P Hᵀ, front row, L Y) and 208 (A's vehicle rows);
    # gain 6 n, mean 4 n + 208, backward 7 n: 17 n + 10 n a + 208 (a + 1).
    ("Joint rigid-road smoother, covariance filter (n = 257), per sample", med("kalman_rigid_road_covariance_5000_samples") / 4999, 2 * 257 * (104 + 257) + 8 * 257 * 257 + 6 * 257, ""),
    ("Joint rigid-road smoother, invariant filter (rank 4, no biases), per sample", med("kalman_rigid_road_5000_samples") / 4999, 17 * 257 + 10 * 257 * 4 + 208 * 5, "<= 20 us"),
    ("Joint rigid-road smoother, invariant filter (rank 6, biases), per sample", med("kalman_rigid_road_biased_5000_samples") / 4999, 17 * 257 + 10 * 257 * 6 + 208 * 7, "<= 20 us"),
    # The default line: a point every 8 cm, n = 8 + 62 + 2 (the covariance
    # filter's predict 2n(8·13) + n², its two downdates 2·3n², the backward pass 6n).
    ("Joint rigid-road smoother, default line (8 cm, n = 72, biases), covariance filter, per sample", med("kalman_rigid_road_default_line_5000_samples") / 4999, 2 * 72 * 104 + 72 * 72 + 6 * 72 * 72 + 6 * 72, "<= 20 us"),
    ("Joint rigid-road smoother with y_std, default line (8 cm, n = 72, biases), per sample", med("kalman_rigid_road_default_line_std_5000_samples") / 4999, 2 * 72 * 104 + 72 * 72 + 6 * 72 * 72 + 6 * 72 + 6 * 72 * 72 + 208 * 72, ""),
    # With y_std, the backward pass's Λ (n × n) per sample: one pass of
    # three dot products a row (Λ K, Λ L r) 6 n², X = Λ V 2 n · 104; the
    # line's shift is a copy. The covariance filter's two scalar updates
    # and the quadratic form cost the same 6 n².
    ("Joint rigid-road smoother with y_std, invariant filter (rank 6, biases), per sample", med("kalman_rigid_road_biased_std_5000_samples") / 4999, 17 * 257 + 10 * 257 * 6 + 208 * 7 + 6 * 257 * 257 + 208 * 257, ""),
    ("Joint rigid-road smoother with y_std, covariance filter (biases), per sample", med("kalman_rigid_road_covariance_std_5000_samples") / 4999, 2 * 257 * (104 + 257) + 8 * 257 * 257 + 6 * 257 + 6 * 257 * 257 + 208 * 257, ""),
    ("FE track 140 m (234 elements), per step", med("track_234_elements_1000_steps") / 1000, 84 * dofs(234), "<= 10 us"),
    ("FE track 1 km (1667 elements), whole line", med("track_1km_whole_100_steps") / 100, 84 * dofs(1667), ""),
    ("FE track 10 km (16667 elements), whole line", med("track_10km_whole_10_steps") / 10, 84 * dofs(16667), ""),
    ("Monolithic car + track 140 m, per step", med("monolithic_1000_steps") / 1000, 84 * dofs(234) + 400, ""),
    ("Monolithic car + 10 km track in a 30 m window", med("monolithic_10km_window_1000_steps") / 1000, 84 * dofs(115) + 400, ""),
]
b = json.load(open(f"{work}/baseline.json"))
bp = json.load(open(f"{work}/baseline_plain.json"))
py = json.load(open(f"{work}/python.json"))
pa = json.load(open(f"{work}/prof_api.json"))
longs = [json.loads(l) for l in open(f"{work}/long_line.jsonl")]
lt = json.load(open(f"{work}/long/track.json"))
walls = [float(x) for x in open(f"{work}/walls.txt")]
track = json.load(open(f"{work}/all/track.json"))
L = [
    "# Benchmarks",
    "",
    "How fast the FMUs, the estimators and the CLI run, and how much memory a long ride takes: what a fleet's day costs.",
    "",
    "Written by `scripts/bench.sh`: criterion medians (20 samples of a batch each) and the JSON the",
    "examples and `driveby` print; nothing is typed by hand but the flop counts per step, which the",
    "script derives from the kernels. On the machine below (its cores shared with other work),",
    "repeated runs have moved the medians by up to about 30 %; compare within one report.",
    "",
    f"- Machine: {cpu}, {os.cpu_count()} cores, {mem_gib:.0f} GiB, {mhz:.0f} MHz; peak of one core taken as {peak / 1e9:.0f} GFLOP/s (2 × 256-bit FMA)",
    f"- Compiler: {rustc}, profile dist (release, fat LTO, one codegen unit; criterion benches alike)",
    "",
    "## 1. Direct method against the optimisation it replaces (`examples/baseline.rs`, road case)",
    "",
    "CE over segments of 10 unknown elevations per axle (one per time point), the first 5 kept,",
    f"{b['cross_entropy']['trials']} trials and an elite of {b['cross_entropy']['elite']} per iteration, a full-covariance Gaussian;",
    "each trial runs the forward half-car over the segment and is scored by its misfit to the",
    "measured bounce acceleration and pitch rate. Band: the 1-30 m wavelengths, % of the true",
    "profile's band RMS, axle 1 / axle 2.",
    "",
    "| method | length | wall time | RMS error | max error | band error | forward simulations |",
    "|---|---|---|---|---|---|---|",
    f"| direct (the paper) | {b['metres']:.0f} m | {b['direct']['wall_s'] * 1e3:.3f} ms | {b['direct']['rms_error_m']:.1e} m | "
    f"{b['direct']['max_error_m']:.1e} m | {b['direct']['band_error_percent'][0]:.1e} / {b['direct']['band_error_percent'][1]:.1e} % | - |",
    f"| CE with the smoothness prior | {b['metres']:.0f} m | {b['cross_entropy']['wall_s']:.1f} s | {b['cross_entropy']['rms_error_m']:.1e} m | "
    f"{b['cross_entropy']['max_error_m']:.1e} m | {b['cross_entropy']['band_error_percent'][0]:.2f} / {b['cross_entropy']['band_error_percent'][1]:.2f} % | "
    f"{b['cross_entropy']['forward_simulations']:.2e} |",
    f"| CE, plain misfit | {bp['metres']:.0f} m | {bp['cross_entropy']['wall_s']:.1f} s | {bp['cross_entropy']['rms_error_m']:.1e} m | "
    f"{bp['cross_entropy']['max_error_m']:.1e} m | - | {bp['cross_entropy']['forward_simulations']:.2e} |",
    "",
    f"Ratio of wall times on the 100 m pass: {b['speed_ratio']:.1e}. The profile's RMS is {b['profile_rms_m']:.1e} m over 100 m",
    f"and {bp['profile_rms_m']:.1e} m over the first 5 m.",
    "",
    f"The smoothness prior is {b['cross_entropy']['prior'][1]:.1e} m per time point (the ISO 8608 random-walk prior of",
    "the Kalman estimator), the measurements trusted to 1e-4 of their RMS; the plain run is the same",
    f"optimisation without it, over the first {bp['metres']:.0f} m. Why plain CE diverges: docs/validation.md, section",
    "\"What the tests show\".",
    "",
    "## 2. Core costs",
    "",
    "| what | per step | flops per step | GFLOP/s | of one core's peak | target |",
    "|---|---|---|---|---|---|",
]
for label, t, f, target in rows:
    L.append(f"| {label} | {ns(t)} | {f:,} | {f / t:.2f} | {100 * f / t * 1e9 / peak:.1f} % | {target} |")
L += [
    "",
    f"A plain NumPy loop of the same direct method (`scripts/bench/python_direct.py`) takes {py['numpy_loop']['us_per_sample']:.1f} us per",
    f"sample here: the Rust inverse is about {py['numpy_loop']['us_per_sample'] * 1e3 / rows[0][1]:.0f}x faster.",
    "",
    "## 3. Through the C API (`driveby/benches/fmi_overhead.rs`: set inputs, doStep, get outputs, via the `fmi` crate)",
    "",
    "| FMU | per communication step | the core's own step | ratio | target |",
    "|---|---|---|---|---|",
]
for name, target in [("HalfCar", "<= 2x"), ("ProfileEstimator", "<= 2x"), ("ProfileEstimator-kalman", ""), ("Track", ""), ("Road", "")]:
    f, c = med(f"fmi_step/{name}"), med(f"core_step/{name}")
    L.append(f"| {name} | {ns(f)} | {ns(c)} | {f / c:.2f} | {target} |")
L += [
    "",
    "The cores' steps compute the same outputs as the FMUs (HalfCar: the step and the wheel forces).",
    "",
    "Where the HalfCar step goes, in-process (the C API called directly, no loaded library, no `fmi`",
    f"crate; `fmus/halfcar/examples/prof_api.rs`, medians of 5 rounds): a step takes {pa['step_ns']:.1f} ns, of which",
    f"the model's calculate + commit {pa['model_ns']:.1f} ns (the core with the same outputs: {pa['core_ns']:.1f} ns),",
    f"fmi3GetFloat64 {pa['get_ns']:.1f} ns, fmi3SetFloat64 {pa['set_ns']:.1f} ns and fmi3DoStep {pa['do_step_without_model_ns']:.1f} ns besides the model.",
    f"The remaining {med('fmi_step/HalfCar') - pa['step_ns']:.0f} ns of the bench's step are the `fmi` crate and the calls into the",
    "loaded library. The calls' checks (instance, state, NULL, counts, value references, types and",
    "causality, finite inputs and outputs) and the held-input bookkeeping are in those. The 2x target gives them and the",
    f"`fmi` crate the core's own step: {med('core_step/HalfCar'):.0f} ns for HalfCar, against "
    f"{med('fmi_step/HalfCar') - med('core_step/HalfCar'):.0f} ns spent in this run.",
    "",
    f"From Python: fmpy driving the ProfileEstimator FMU (FMU3Slave, set + doStep + get) costs",
    f"{py['fmpy_estimator']['us_per_sample']:.1f} us per sample.",
    "",
    "## 4. End to end",
    "",
    f"- `driveby all --quiet` (road, healthy and damaged track, references, CSV, JSON, six figures): "
    f"median {statistics.median(walls):.2f} s over 5 runs ({', '.join(f'{w:.2f}' for w in walls)})",
    f"- track case of the paper through the FMUs: {track['steps_per_second']:.0f} steps/s, real-time factor {track['real_time_factor']:.0f}",
    f"- a 10 km line at 20 m/s, dt = 1 ms, 30 m window, through the FMUs (`driveby track --track-length 10000 --window 30`): "
    f"{lt['steps']} steps, real-time factor {lt['real_time_factor']:.0f} (target >= 50); estimate vs rail {max(lt['max_profile_error_m']):.1e} m",
]
for l in longs:
    L.append(f"- core monolithic solver, 10 km line, {l['model'].replace('_', ' ')}: {ns(l['ns_per_step'])} per step, real-time factor {l['real_time_factor']:.1f}")
L += [
    "",
    "## 5. Noisy sensors: accuracy and cost of each method (road case, `driveby road --method M --add-noise-acc A --add-noise-pitch-rate R`)",
    "",
    "Error in the 1-30 m wavelength band, % of the true profile's band RMS, axle 1 / axle 2. The wall",
    "time is the co-simulation loop of the 0.001 m/s2 run (three FMUs; with kalman the estimator FMU",
    "runs its filter and 2 s fixed-lag smoother); the offline smoother's cost is in section 2.",
    "",
    "| method | noise 0.01 m/s2, 1e-4 rad/s | noise 0.001 m/s2, 1e-5 rad/s | loop wall time |",
    "|---|---|---|---|",
]
for m in ["direct", "damped", "kalman"]:
    cells = []
    for a in ["0.01", "0.001"]:
        r = json.load(open(f"{work}/noisy-{m}-{a}/road.json"))
        e = r["estimation"]["band_error_percent"]
        cells.append(f"{e[0]:.3g} / {e[1]:.3g} %")
    L.append(f"| {m} | {cells[0]} | {cells[1]} | {r['wall_time_s'] * 1e3:.0f} ms |")
k = json.load(open(f"{work}/noisy-kalman-0.01/road.json"))["estimation"]
L += [
    "",
    f"kalman at 0.01 m/s2 is the joint rigid-road smoother (one profile under both axles); the per-axle smoother reaches "
    f"{k['per_axle_band_error_percent'][0]:.2f} / {k['per_axle_band_error_percent'][1]:.2f} %, and the FMU's 2 s fixed-lag outputs differ from it by "
    f"{k['fixed_lag_vs_offline_percent'][0]:.2f} / {k['fixed_lag_vs_offline_percent'][1]:.2f} % of the band RMS.",
]
fl = json.load(open(f"{work}/fleet.json"))
L += [
    "",
    "## 6. Fleet throughput (`scripts/bench/fleet.py`: the driveby wheel, `examples/fleet_dask.py`, `driveby batch`)",
    "",
    f"Cost per sample of each estimator through the wheel, one 100 m pass at 1 kHz ({fl['samples_one_pass']} samples), one core:",
    "",
    "| estimator | per sample | CPU-hours for 3e10 samples (1000 vehicles x 8 h x 1 kHz) |",
    "|---|---|---|",
]
for label, us in fl["per_sample_us"].items():
    L.append(f"| {label} | {us:.1f} us | {us * 1e-6 * 3e10 / 3600:.0f} |")
L += [
    "",
    f"{fl['passes']} passes of 30 m ({fl['samples']} samples; the joint road smoother) on this machine ({fl['cpus']} cores);",
    "the Dask walls include starting and closing the LocalCluster's worker processes:",
    "",
    "| run | wall | passes/s | samples/s |",
    "|---|---|---|---|",
]
for label, wall in fl["walls_s"].items():
    L.append(f"| {label} | {wall:.1f} s | {fl['passes'] / wall:.2f} | {fl['samples'] / wall:.0f} |")
L += [
    "",
    "## 7. Real rides through `driveby estimate` (`examples/bus_ride.rs`)",
    "",
    "A bus's ride as fleets record it: the road half-car at 1 kHz over an ISO 8608 class A road, 20 m/s,",
    "a stop every kilometre (braking at 5 m/s², 8 s standing, pulling away at 3 m/s²), the recorder",
    "started in motion, noisy biased sensors; the default options (the joint smoother, the stationary",
    "entry detected, the line a point every 8 cm). User CPU of the whole run (reading, estimating, writing",
    "the CSV, the JSON and the figures), one core, and its peak memory. A ride of more than",
    "28 672 samples is estimated in sections of that many (`driveby_app::ride`), its files written as",
    "they finish, so the peak is a section's whatever the length:",
    "",
    "| ride | samples | stops | options | user CPU | per sample | CPU-hours for 3e10 samples | peak memory |",
    "|---|---|---|---|---|---|---|---|",
]
os.makedirs("docs/bench-records", exist_ok=True)
peaks = {}
for km in ("0.5", "5", "50"):
    ride = json.load(open(f"{work}/ride{km}.json"))
    for std, label in (("no-std", "`--no-std`"), ("std", "default (with `y_std`)")):
        run = json.load(open(f"{work}/ride{km}-{std}.run.json"))
        est = json.load(open(f"{work}/ride{km}-{std}/ride{km}.json"))
        us = run["user_s"] / ride["samples"] * 1e6
        hours = us * 1e-6 * 3e10 / 3600
        mb = run["max_rss_kb"] / 1024
        peaks[(km, std)] = mb
        L.append(f"| {ride['km']:.1f} km | {ride['samples']} | {len(est['stops'])} | {label} | {run['user_s']:.1f} s | {us:.1f} us | {hours:.0f} | {mb:.0f} MB |")
        # The fleet figures of the README and docs/, from here (scripts/tables.py reads them).
        for key, v in ((f"bench_ride{km}_{std}_us", f"{us:.1f} us"), (f"bench_ride{km}_{std}_hours", f"{hours:.0f}"),
                       (f"bench_ride{km}_{std}_mb", f"{mb:.0f} MB")):
            open(f"docs/bench-records/{key}", "w").write(v + "\n")
for std, label in (("no-std", "`--no-std`"), ("std", "with `y_std`")):
    r5, r50 = (peaks[(km, std)] / peaks[("0.5", std)] for km in ("5", "50"))
    L.append("")
    L.append(f"Peak memory over the 0.5 km ride's, {label}: {r5:.2f}x at 5 km, {r50:.2f}x at 50 km.")
    open(f"docs/bench-records/bench_ride_peak_ratio_{std}", "w").write(f"{r5:.2f}x at 5 km, {r50:.2f}x at 50 km\n")
L += [
    "",
    "## 8. The coach's fleet cost (`examples/coach_ride.rs`)",
    "",
    "The Manchester Benchmark coach (its car body's and bogie frames' six sensors, `--vehicle coach`)",
    "and the paper's track half-car (`--vehicle track`) over the same 5 km of an FRA class 6 line at",
    "30 m/s, 1 kHz, field noise; `driveby estimate --no-std`, user CPU of the whole run and its peak",
    "memory. The coach's smoother is each wheel's own surface and each sensor's bias (30 states, six",
    "scalar updates a sample, the filter run twice for its blocks), its pass read whole; the",
    "half-car's the joint line (its delay line and two bias states), in sections:",
    "",
    "| vehicle | sensors | samples | user CPU | per sample | peak memory |",
    "|---|---|---|---|---|---|",
]
per = {}
for v, label in (("coach", "coach"), ("halfcar", "track half-car")):
    ride = json.load(open(f"{work}/{v}-ride.json"))
    run = json.load(open(f"{work}/{v}-ride.run.json"))
    us = run["user_s"] / ride["samples"] * 1e6
    per[v] = us
    L.append(f"| {label} | {ride['sensors']} | {ride['samples']} | {run['user_s']:.1f} s | {us:.1f} us | {run['max_rss_kb'] / 1024:.0f} MB |")
    open(f"docs/bench-records/bench_{v}_us", "w").write(f"{us:.1f} us\n")
ratio = per["coach"] / per["halfcar"]
L += ["", f"The coach costs {ratio:.2f}x the half-car a sample."]
open("docs/bench-records/bench_coach_ratio", "w").write(f"{ratio:.2f}x\n")
L.append("")
open("docs/benchmarks.md", "w").write("\n".join(L))
print("\n".join(L))
PY
