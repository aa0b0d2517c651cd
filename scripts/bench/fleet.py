#!/usr/bin/env python3
"""Fleet throughput (scripts/bench.sh section 6), as JSON on stdout:

    fleet.py WORK_DIR

- the cost per sample of each estimator through the driveby wheel, on one
  100 m pass at 1 kHz (5000 samples);
- a folder of 8 passes of 30 m (the joint road smoother, ~3 s each)
  estimated by examples/fleet_dask.py serially, on a LocalCluster of 1 and
  of 2 worker processes, and by `driveby batch --jobs 1 / 2`.
"""
import json
import os
import subprocess
import sys
import time

import driveby

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(TOP, "examples"))
import fleet_dask  # noqa: E402


def write_pass(path, p):
    with open(path, "w") as f:
        f.write("time,acc_s,pitch_rate,speed\n")
        for row in zip(*(p[c].tolist() for c in ("time", "acc_s", "pitch_rate", "speed"))):
            f.write(",".join(repr(v) for v in row) + "\n")


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main(work):
    os.makedirs(work, exist_ok=True)
    one = driveby.simulate_pass(length=100.0)
    n = len(one["time"])
    per_sample = {}
    for vehicle, method, std, label in [
            ("road", "direct", True, "direct (road)"),
            ("track", "kalman", True, "per-axle Kalman smoother (track)"),
            ("road", "kalman", True, "joint rigid-road Kalman smoother (road)"),
            ("road", "kalman", False, "joint rigid-road Kalman smoother (road), with_std=False")]:
        wall = timed(lambda: driveby.estimate(one["time"], one["acc_s"], one["pitch_rate"],
                                              one["speed"], vehicle=vehicle, method=method,
                                              with_std=std))
        per_sample[label] = wall / n * 1e6
    folder = os.path.join(work, "passes")
    os.makedirs(folder, exist_ok=True)
    samples = 0
    for seed in range(1, 9):
        p = driveby.simulate_pass(length=30.0, seed=seed)
        samples += len(p["time"])
        write_pass(os.path.join(folder, f"pass{seed}.csv"), p)
    walls = {
        "serial (one process)": timed(lambda: fleet_dask.run(folder, os.path.join(work, "s"),
                                                             serial=True)),
        "Dask LocalCluster, 1 worker": timed(lambda: fleet_dask.run(
            folder, os.path.join(work, "d1"), workers=1)),
        "Dask LocalCluster, 2 workers": timed(lambda: fleet_dask.run(
            folder, os.path.join(work, "d2"), workers=2)),
    }
    cli = os.path.join(TOP, "target", "dist", "driveby")
    for jobs in (1, 2):
        walls[f"`driveby batch --jobs {jobs}`"] = timed(lambda: subprocess.run(
            [cli, "batch", folder, "--jobs", str(jobs), "--out", os.path.join(work, f"b{jobs}"),
             "--quiet"], check=True, capture_output=True))
    json.dump({"samples_one_pass": n, "per_sample_us": per_sample, "passes": 8,
               "samples": samples, "walls_s": walls, "cpus": os.cpu_count()}, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1])
