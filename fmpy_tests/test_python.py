"""The `driveby` Python module (python/: PyO3 + maturin, installed into
.venv by the test command) against the `driveby` command line on the same
data: estimate and condition give the CLI's numbers, bad input raises
DrivebyError with the CLI's message, and the GIL is released while the
core computes."""
import importlib.resources
import os
import subprocess
import threading

import numpy as np
import pytest

from conftest import TOP, record, sci

try:
    import driveby
except ImportError as e:  # not skipped: the test command always installs it
    raise ImportError("the driveby wheel is not installed in .venv: scripts/test.sh builds it") from e
CLI = os.path.join(TOP, "target", "release", "driveby")


def cli(*args):
    if not os.path.exists(CLI):
        pytest.fail(f"{CLI} is missing: cargo build --release -p driveby")
    return subprocess.run([CLI, *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def simulated():
    # 40 m of the field case at the sensors' 0.01 m/s², 1e-4 rad/s, with biases.
    return driveby.simulate_pass(length=40.0, bias_acc=0.05, bias_pitch_rate=5e-4, seed=3)


def write_pass(path, p, columns=("time", "acc_s", "pitch_rate", "speed")):
    rows = zip(*(p[c] for c in columns))
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for row in rows:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


@pytest.mark.parametrize("vehicle,method,per_wheel", [
    ("road", "kalman", False), ("track", "kalman", False), ("road", "direct", False),
    ("track", "kalman", True)])
def test_estimate_gives_the_clis_numbers(simulated, tmp_path, vehicle, method, per_wheel):
    p = simulated
    write_pass(tmp_path / "pass.csv", p)
    r = cli("estimate", str(tmp_path / "pass.csv"), "--vehicle", vehicle, "--method", method,
            *(["--per-wheel"] if per_wheel else []), "--out", str(tmp_path), "--quiet")
    assert r.returncode == 0, r.stderr
    ref = read_csv(tmp_path / "pass.profile.csv")
    e = driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], p["speed"], vehicle=vehicle,
                         method=method, per_wheel=per_wheel)
    assert np.array_equal(e["x"], ref["x"])
    diff = max(np.max(np.abs(e["y"] - ref["y"])), np.max(np.abs(e["y_hp"] - ref["y_hp"])))
    if method == "kalman":
        diff = max(diff, np.max(np.abs(e["y_std"] - ref["y_std"])))
    else:
        assert np.all(np.isnan(e["y_std"]))
    if "y_2" in ref.dtype.names:
        both = ~np.isnan(ref["y_2"])
        assert np.array_equal(np.isnan(e["y_2"]), ~both)
        diff = max(diff, np.max(np.abs(e["y_2"][both] - ref["y_2"][both])))
    else:
        assert np.array_equal(e["y_2"], e["y"])  # one profile under both axles
    assert np.array_equal(e["y_1"], e["y"])
    name = f"{vehicle}_{'per_wheel' if per_wheel else method}"
    print(f"driveby.estimate vs the CLI, {name}: {diff:.1e} m")
    record(f"python_vs_cli_{name}", sci(diff) if diff else "0")
    assert diff <= 1e-12
    assert e["summary"]["samples"] == len(p["time"])


def test_the_sensor_offset_and_the_entry_are_the_clis(simulated, tmp_path):
    """sensor_offset= and start= give what --sensor-offset and --start give."""
    p = simulated
    write_pass(tmp_path / "pass.csv", p)
    r = cli("estimate", str(tmp_path / "pass.csv"), "--sensor-offset", "0.5", "--start",
            "stationary", "--out", str(tmp_path), "--quiet")
    assert r.returncode == 0, r.stderr
    ref = read_csv(tmp_path / "pass.profile.csv")
    e = driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], p["speed"],
                         sensor_offset=0.5, start="stationary")
    assert np.max(np.abs(e["y"] - ref["y"])) <= 1e-12
    assert e["summary"]["entry"] == "stationary"
    assert e["summary"]["options"]["sensor_offset"] == 0.5
    with pytest.raises(driveby.DrivebyError, match="start"):
        driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], p["speed"], start="parked")


def test_estimate_recovers_the_simulated_road(simulated):
    """The simulated truth rides along: the estimate of the field pass in
    the 1–30 m band (an FFT band-pass here, the core's is the same ideal one)."""
    p = simulated
    e = driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], position=p["position"])
    truth = np.interp(e["x"], p["position"], p["y_1_true"])

    def band(y, dx=0.02):
        f = np.fft.rfftfreq(len(y), dx)
        s = np.fft.rfft(y - y.mean())
        s[(f < 1 / 30) | (f > 1)] = 0
        return np.fft.irfft(s, len(y))

    err = np.sqrt(np.mean(band(e["y"] - truth) ** 2)) / np.sqrt(np.mean(band(truth) ** 2))
    print(f"simulate_pass -> estimate: band error {100 * err:.2f} % of the truth's band RMS")
    record("python_field_band_error", f"{100 * err:.1f} %")
    # Measured 4.9 % on this 40 m pass.
    assert err < 0.10
    bias = e["summary"]["bias_estimate"]
    assert abs(bias[0] - 0.05) < 0.01 and abs(bias[1] - 5e-4) < 1e-4
    # The wheel's summary carries each bias's standard deviation, as the CLI's JSON.
    u = e["summary"]["bias_uncertainty"]
    for sensor, truth in (("acc", 0.05), ("pitch_rate", 5e-4)):
        assert u[sensor]["value"] == pytest.approx(bias[0 if sensor == "acc" else 1], abs=0)
        assert 0 < u[sensor]["std"] and abs(u[sensor]["value"] - truth) < 3 * u[sensor]["std"], u
        assert isinstance(u[sensor]["separable"], bool)


def test_estimate_without_std_gives_the_same_profile(simulated):
    """with_std=False skips the variance's O(n²) pass: the same profile bit
    for bit (the same filter and adjoint), y_std NaN, on the covariance
    filter of the default line (a point every 8 cm, not every sample's)."""
    p = simulated
    args = (p["time"], p["acc_s"], p["pitch_rate"], p["speed"])
    full = driveby.estimate(*args)
    lean = driveby.estimate(*args, with_std=False)
    assert np.array_equal(full["y"], lean["y"])
    assert np.all(np.isnan(lean["y_std"])) and np.all(np.isfinite(full["y_std"]))
    assert full["summary"]["joint_filter"] == "covariance"
    assert lean["summary"]["options"]["with_std"] is False


def test_condition_gives_the_clis_numbers(simulated, tmp_path):
    e = driveby.estimate(simulated["time"], simulated["acc_s"], simulated["pitch_rate"],
                         simulated["speed"])
    path = tmp_path / "profile.csv"
    np.savetxt(path, np.column_stack([e["x"], e["y"]]), delimiter=",", header="x,y",
               comments="", fmt="%.17g")
    for kind, section in (("road", "10"), ("rail", "20")):
        r = cli("condition", str(path), "--kind", kind, "--section", section, "--out",
                str(tmp_path / kind), "--quiet")
        assert r.returncode == 0, r.stderr
        ref = read_csv(tmp_path / kind / "profile.condition.csv")
        c = driveby.condition(e["x"], e["y"], kind, float(section))
        columns = ("start", "end", "iri", "gd_n0") if kind == "road" else (
            "start", "end", "sd_d1", "sd_d2", "max_d1")
        for col in columns:
            np.testing.assert_allclose(c[col], ref[col], rtol=1e-12, atol=0, err_msg=col)
        if kind == "road":
            classes = np.genfromtxt(tmp_path / kind / "profile.condition.csv", delimiter=",",
                                    names=True, dtype=None, encoding="utf-8")["iso_class"]
            assert list(c["iso_class"]) == [str(x) for x in classes]


def test_bad_input_raises_the_clis_message(simulated, tmp_path):
    p = {k: v.copy() for k, v in simulated.items()}
    p["acc_s"][5] = np.nan
    write_pass(tmp_path / "bad.csv", p)
    r = cli("estimate", str(tmp_path / "bad.csv"), "--out", str(tmp_path), "--quiet")
    assert r.returncode == 1
    cli_message = r.stderr.strip().splitlines()[-1]
    with pytest.raises(driveby.DrivebyError) as err:
        driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], p["speed"])
    # The same rule in the same words; the CLI says where by file and line
    # (the header is line 1, sample k line k + 2).
    assert str(err.value) == "pass: sample 5: column `acc_s`: NaN is not finite"
    assert cli_message.endswith(": line 7: column `acc_s`: NaN is not finite"), cli_message
    assert isinstance(err.value, ValueError)
    cases = [
        (dict(speed=None), "neither speed nor position"),
        (dict(vehicle="boat"), 'vehicle must be "road", "track" or "coach"'),
        (dict(method="guess"), 'method must be "kalman"'),
        (dict(vehicle_params={"m_s": -1.0}), "vehicle_params: "),
        (dict(vehicle_params={"wings": 2.0}), "unknown vehicle parameter wings"),
        (dict(grid=-1.0), "grid must be > 0"),
        (dict(noise_acc=-1.0), "noise_acc must be finite and > 0"),
        (dict(vehicle="road", per_wheel=True), "per_wheel is for a track"),
    ]
    q = simulated
    for kwargs, expected in cases:
        args = dict(speed=q["speed"])
        args.update(kwargs)
        with pytest.raises(driveby.DrivebyError) as err:
            driveby.estimate(q["time"], q["acc_s"], q["pitch_rate"], **args)
        assert expected in str(err.value), (kwargs, str(err.value))
        # The wheel's words: its keywords, never the CLI's flags.
        assert "--" not in str(err.value), (kwargs, str(err.value))
    short = slice(0, 5)
    with pytest.raises(driveby.DrivebyError, match="a pass needs at least 8"):
        driveby.estimate(q["time"][short], q["acc_s"][short], q["pitch_rate"][short],
                         q["speed"][short])
    with pytest.raises(driveby.DrivebyError, match="kind must be"):
        driveby.condition([0.0, 1.0], [0.0, 0.0], "canal")
    with pytest.raises(driveby.DrivebyError, match="profile: "):
        driveby.condition(np.arange(10.0), np.zeros(10), "road")


def test_the_gil_is_released_while_the_core_computes(simulated):
    """A Python thread keeps running while another is inside estimate: with
    the GIL held it could not take a single step until the call returned."""
    p = simulated
    ticks, inside, done = [0], threading.Event(), threading.Event()

    def count():
        inside.wait()
        while not done.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    inside.set()
    before = ticks[0]
    driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], p["speed"])
    during = ticks[0] - before
    done.set()
    counter.join()
    print(f"a Python thread counted to {during} while estimate ran")
    assert during > 1000

    # And two passes in two threads give what each gives alone.
    alone = [driveby.estimate(p["time"], p["acc_s"] + s, p["pitch_rate"], p["speed"])["y"]
             for s in (0.0, 1e-3)]
    results = [None, None]

    def run(i, s):
        results[i] = driveby.estimate(p["time"], p["acc_s"] + s, p["pitch_rate"], p["speed"])["y"]

    threads = [threading.Thread(target=run, args=(i, s)) for i, s in enumerate((0.0, 1e-3))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, b) for a, b in zip(alone, results))


def test_the_package_ships_stubs_and_docstrings():
    files = importlib.resources.files("driveby")
    assert (files / "__init__.pyi").is_file() and (files / "py.typed").is_file()
    stubs = (files / "__init__.pyi").read_text()
    for name in ("def estimate", "def condition", "def simulate_pass", "class DrivebyError"):
        assert name in stubs
    for f in (driveby.estimate, driveby.condition, driveby.simulate_pass):
        assert f.__doc__ and len(f.__doc__) > 100


@pytest.fixture(scope="module")
def coach_pass(tmp_path_factory):
    """`driveby train --in-process`'s damaged pass: the coach's ten sensors."""
    out = tmp_path_factory.mktemp("coach")
    r = cli("train", "--in-process", "--quiet", "--out", str(out))
    assert r.returncode == 0, r.stderr
    return out / "train_damaged.pass.csv"


def test_estimate_file_of_a_coach_pass_gives_the_clis_numbers(coach_pass, tmp_path):
    r = cli("estimate", str(coach_pass), "--vehicle", "coach", "--out", str(tmp_path), "--quiet")
    assert r.returncode == 0, r.stderr
    ref = read_csv(tmp_path / "train_damaged.pass.profile.csv")
    e = driveby.estimate_file(coach_pass, vehicle="coach")
    assert np.array_equal(e["x"], ref["x"])
    diff = max(np.max(np.abs(e["y"] - ref["y"])), np.max(np.abs(e["y_hp"] - ref["y_hp"])))
    used = sorted(s["name"] for s in e["summary"]["vehicle"]["sensors"])
    assert len(used) == 10 and "acc_bogie_1" in used and "acc_axle_4" in used, used
    print(f"driveby.estimate_file vs the CLI, coach: {diff:.1e} m")
    record("python_vs_cli_coach", sci(diff) if diff else "0")
    assert diff <= 1e-12
    with pytest.raises(driveby.DrivebyError, match="vehicle file's path"):
        driveby.estimate_file(coach_pass, vehicle="coach", vehicle_params={"m_body": 1.0})
