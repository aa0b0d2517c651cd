#!/usr/bin/env python3
"""Estimates every recorded pass of a folder on a Dask cluster through the
driveby wheel, one task per pass:

    python examples/fleet_dask.py PASSES OUT [--workers N | --scheduler ADDRESS]
                                  [--vehicle road|track] [--method kalman|direct|damped]
                                  [--no-std] [--serial]

PASSES holds pass CSVs (the format of `driveby estimate`: time, acc_s,
pitch_rate, speed or position). Each task reads one with the CLI's reader
(`driveby.estimate_file`), estimates it, writes OUT/<stem>.profile.csv (x,
y, y_std, as the CLI writes them) and returns a small summary; the client
keeps only those, so its memory does not grow with the passes' size. A pass
that fails is reported in OUT/fleet.json with its message and stops no
other. Without --scheduler the cluster is a LocalCluster of N worker
processes (one thread each: the core releases the GIL, but one process per
core keeps the workers independent); with --scheduler tcp://host:8786 the
same code runs on an existing cluster, whose workers need the driveby wheel
and must see PASSES and OUT at the same paths (a shared file system).
--no-std leaves y_std out (the column stays, empty): the joint road
smoother is then 10-20x cheaper at constant speed. --serial runs the
same tasks in this process, for comparison.
"""
import argparse
import json
import os
import sys
import time


def write_profile(path, e):
    """The profile as `driveby estimate` writes OUT/<stem>.profile.csv."""
    with open(path, "w") as f:
        f.write("x,y,y_std,y_hp\n")
        for x, y, s, h in zip(e["x"].tolist(), e["y"].tolist(), e["y_std"].tolist(),
                              e["y_hp"].tolist()):
            f.write(f"{x!r},{y!r},{'' if s != s else repr(s)},{h!r}\n")


def estimate_one(path, out, vehicle="road", method="kalman", with_std=True):
    """One task: estimate the pass at `path`, write its profile into `out`,
    return its summary (or its error)."""
    import driveby

    stem = os.path.splitext(os.path.basename(path))[0]
    started = time.perf_counter()
    try:
        e = driveby.estimate_file(path, vehicle=vehicle, method=method, with_std=with_std)
    except driveby.DrivebyError as err:
        return {"pass": stem, "error": str(err)}
    target = os.path.join(out, stem + ".profile.csv")
    write_profile(target, e)
    s = e["summary"]
    return {
        "pass": stem,
        "samples": s["samples"],
        "seconds": time.perf_counter() - started,
        "band_rms_m": s["band_rms_m"],
        "noise": [s["noise_acc"][0], s["noise_pitch_rate"][0]],
        "bias": s["bias_estimate"],
        "profile": target,
    }


def passes(folder):
    files = sorted(f for f in os.listdir(folder) if f.endswith(".csv"))
    return [os.path.join(folder, f) for f in files]


def run(folder, out, vehicle="road", method="kalman", workers=2, scheduler=None, serial=False,
        with_std=True):
    """Every pass of `folder`; returns the summaries in file order."""
    os.makedirs(out, exist_ok=True)
    paths = passes(folder)
    if serial:
        return [estimate_one(p, out, vehicle, method, with_std) for p in paths]
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
    client = Client(scheduler or cluster)
    try:
        futures = client.map(estimate_one, paths, out=out, vehicle=vehicle, method=method,
                             with_std=with_std, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(paths)
        for done, future in enumerate(as_completed(futures), 1):
            results[index[future.key]] = future.result()
            print(f"\r{done}/{len(paths)} passes", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
        return results
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("passes")
    ap.add_argument("out")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler")
    ap.add_argument("--vehicle", default="road", choices=["road", "track"])
    ap.add_argument("--method", default="kalman", choices=["kalman", "direct", "damped"])
    ap.add_argument("--no-std", action="store_true")
    ap.add_argument("--serial", action="store_true")
    a = ap.parse_args()
    if not os.path.isdir(a.passes):
        sys.exit(f"fleet_dask.py: {a.passes} is not a folder")
    started = time.perf_counter()
    results = run(a.passes, a.out, a.vehicle, a.method, a.workers, a.scheduler, a.serial,
                  not a.no_std)
    wall = time.perf_counter() - started
    failed = [r for r in results if "error" in r]
    samples = sum(r.get("samples", 0) for r in results)
    report = {"passes": len(results), "failed": failed, "samples": samples, "wall_s": wall,
              "results": results}
    with open(os.path.join(a.out, "fleet.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(f"{len(results) - len(failed)} of {len(results)} passes, {samples} samples in "
          f"{wall:.1f} s; {len(failed)} failed (see {os.path.join(a.out, 'fleet.json')})")
    sys.exit(1 if failed and len(failed) == len(results) else 0)


if __name__ == "__main__":
    main()
