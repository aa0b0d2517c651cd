"""examples/fleet_dask.py, run small: a folder of passes (simulated by the
driveby wheel, one of them broken) on a dask.distributed LocalCluster of two
worker processes gives the serial run's files byte for byte, and the broken
pass is reported without stopping the others."""
import filecmp
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import TOP, record

sys.path.insert(0, os.path.join(TOP, "examples"))
import fleet_dask  # noqa: E402

import driveby  # noqa: E402


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("passes")
    for seed in range(1, 5):
        p = driveby.simulate_pass(length=15.0, seed=seed, bias_acc=0.02)
        with open(d / f"pass{seed}.csv", "w") as f:
            f.write("time,acc_s,pitch_rate,speed\n")
            for row in zip(p["time"], p["acc_s"], p["pitch_rate"], p["speed"]):
                f.write(",".join(repr(float(v)) for v in row) + "\n")
    (d / "broken.csv").write_text("time,acc_s,pitch_rate,speed\n0,1,2,20\n0.001,nan,2,20\n")
    return d


def test_dask_gives_the_serial_runs_files(folder, tmp_path):
    serial = fleet_dask.run(str(folder), str(tmp_path / "serial"), serial=True)
    dask = fleet_dask.run(str(folder), str(tmp_path / "dask"), workers=2)
    assert [r["pass"] for r in dask] == [r["pass"] for r in serial] == \
        ["broken", "pass1", "pass2", "pass3", "pass4"]
    broken = dask[0]
    assert broken == serial[0] and "line 3: column `acc_s`: NaN is not finite" in broken["error"]
    for a, b in zip(serial[1:], dask[1:]):
        assert "error" not in b
        assert filecmp.cmp(a["profile"], b["profile"], shallow=False), b["pass"]
        assert a["band_rms_m"] == b["band_rms_m"] and a["bias"] == b["bias"]
    y = np.genfromtxt(dask[1]["profile"], delimiter=",", names=True)["y"]
    assert len(y) > 500 and np.all(np.isfinite(y))
    record("fleet_dask_identical", f"{len(dask) - 1} of {len(dask) - 1}")


def test_the_script_reports_failures_and_exits_0_when_some_pass(folder, tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, os.path.join(TOP, "examples", "fleet_dask.py"),
                        str(folder), str(out), "--serial", "--vehicle", "track"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    report = json.loads((out / "fleet.json").read_text())
    assert report["passes"] == 5 and len(report["failed"]) == 1
    assert "4 of 5 passes" in r.stdout
