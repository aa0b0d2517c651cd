"""The importer matrix: our FMUs in standard masters, each against the core's
reference (examples/monolithic.rs).

- fmpy's simulate_fmu with input arrays (like fmusim --input-file): sets the
  inputs at t_k, steps, then records at t_k+h;
- fmpy's container FMU and Ecos with the SSPs of build_fmu.sh: every FMU is
  stepped, then outputs pass to inputs;
- the fmu-manipulation-toolbox checker on every FMU.

Outputs that depend on inputs carry the time they refer to (t_estimate,
t_outputs), so each comparison is made at that time; the latency is
asserted too.
"""
import os
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMU_DIR, NAMES, ROAD_PRESET, TOP, Unit, record, sci
from masters import ROAD_SYSTEM, TRACK_SYSTEM, container, plain

sys.path.insert(0, os.path.join(TOP, "scripts"))
import make_ssp  # noqa: E402

DT = 1e-3
EPS = np.finfo(float).eps


def round_off(steps, scale, k=32):
    """The bar of an exact exchange: round-off of k ulps a step, accumulated
    over `steps` steps on values of size `scale`. The coupled solutions agree
    with the monolithic one but for the order of their sums, which moves the
    last bits each step; a bar at twice the last run would break when any sum
    is reordered."""
    return k * steps * EPS * scale
CASES = {"road": "road", "track": 0.0, "damage": 0.5}


def profile_keys(case):
    return ("y_1", "y_2") if case == "road" else ("w_1", "w_2")


def at(ref, column, times):
    """The reference column at the given times (on its 1 ms grid)."""
    k = np.rint(np.asarray(times) / DT).astype(int)
    assert np.allclose(ref["t"][k], times, atol=1e-9)
    return ref[column][k]


def estimator_inputs(ref, case):
    y1, y2 = profile_keys(case)
    start = {"x_start": ref["x_1"][0], "y_1_start": ref[y1][0], "y_2_start": ref[y2][0]}
    if case == "road":
        start.update(ROAD_PRESET)
    signals = np.array(list(zip(ref["t"], ref["acc_s"], ref["pitch_rate"])),
                       dtype=[("time", float), ("acc_s", float), ("pitch_rate", float)])
    return start, signals


@pytest.mark.parametrize("case", list(CASES))
def test_simulate_fmu_with_inputs_gets_the_held_estimate(case, monolithic):
    ref = monolithic(CASES[case])
    start, signals = estimator_inputs(ref, case)
    res = simulate_fmu(os.path.join(FMU_DIR, "ProfileEstimator.fmu"), start_values=start,
                       input=signals, output=["y_1", "y_2", "t_estimate"], step_size=DT,
                       output_interval=DT, stop_time=ref["t"][-1])
    y1, y2 = profile_keys(case)
    err = max(np.max(np.abs(res["y_1"] - at(ref, y1, res["t_estimate"]))),
              np.max(np.abs(res["y_2"] - at(ref, y2, res["t_estimate"]))))
    latency = res["time"] - res["t_estimate"]
    # Read as if it belonged to the recording time, the estimate is off.
    stale = np.max(np.abs(res["y_1"] - at(ref, y1, res["time"])))
    print(f"simulate_fmu, {case}: |y - y_true(t_estimate)| max {err:.2e} m; "
          f"latency {latency.max() * 1e3:.3f} ms; against y_true(time) {stale:.2e} m")
    record(f"simulate_fmu_{case}", f"{sci(err)} m")
    # Measured: road 3.1e-10, track 7.2e-13, damage 5.4e-11 m (the core's own
    # round trip is 2.5e-9 m); with fmpy's jittered steps taken as they came,
    # the road was 1.2e-9 m.
    assert err <= {"road": 6.2e-10, "track": 1.5e-12, "damage": 1.1e-10}[case]
    assert np.allclose(latency[1:], DT, atol=1e-12) and latency[0] == 0.0
    assert stale > 1e-6


def test_simulate_fmu_kalman_is_the_set_then_read_estimate_one_sample_late(monolithic):
    ref = monolithic(0.0)
    start, signals = estimator_inputs(ref, "track")
    n = 600
    params = {"lag": 0.05, "noise_acc": 1e-3, "noise_pitch_rate": 1e-5}
    res = simulate_fmu(os.path.join(FMU_DIR, "ProfileEstimator.fmu"),
                       start_values={**start, **params, "method": 2}, input=signals,
                       output=["y_1", "y_2", "y_1_smooth", "t_estimate"], step_size=DT,
                       output_interval=DT, stop_time=n * DT)
    est = Unit("ProfileEstimator")
    est.set_int64(method=2)
    est.init(**start, **params)
    est.fmu.exitInitializationMode()
    ours = [est.get("y_1", "y_2", "y_1_smooth")]
    for k in range(1, n + 1):
        est.fmu.doStep((k - 1) * DT, DT)
        est.set(acc_s=ref["acc_s"][k], pitch_rate=ref["pitch_rate"][k])
        ours.append(est.get("y_1", "y_2", "y_1_smooth"))
    est.free()
    ours = np.array(ours)
    held = np.column_stack([res["y_1"], res["y_2"], res["y_1_smooth"]])
    # Row k + 1 of the recording holds the estimate of sample k.
    diff = np.max(np.abs(held[1:] - ours[:-1]))
    print(f"simulate_fmu, kalman: held estimate vs set-then-read one sample earlier: {diff:.1e} m")
    record("simulate_fmu_kalman", f"{sci(diff)} m")
    # Measured 5.3e-15 m (1.8e-14 m with fmpy's jittered steps taken as they
    # came): fmpy interpolates the inputs at t_k, to the last bits.
    assert diff <= 1.1e-14
    assert np.allclose(res["t_estimate"][1:], res["time"][:-1], atol=1e-12)


def shown(share):
    """A share of the largest value: in % when it is a real approximation."""
    return f"{100 * share:.1f} %" if share > 1e-3 else sci(share)


def relative_error(ref, rec, column, times):
    return np.max(np.abs(rec - at(ref, column, times))) / np.max(np.abs(ref[column]))


# Measured max |acc_s| error (share of its max) at t_outputs, and, for the
# track, |w| error in m: road 2.5e-13; track 1.3e-11, 3.4e-16 m. Both are
# round-off (the Jacobian wiring is exact): bars of round_off.


@pytest.mark.parametrize("system,wiring", [("road", "jacobian"), ("track", "jacobian"),
                                           ("track", "plain")])
def test_fmpy_container_fmu(system, wiring, monolithic, tmp_path):
    s = ROAD_SYSTEM if system == "road" else TRACK_SYSTEM
    s = s if wiring == "jacobian" else plain(s)
    ref = monolithic("road" if system == "road" else 0.0)
    outputs = ["car.acc_s", "car.t_outputs"] + (["track.w_1"] if system == "track" else [])
    res = simulate_fmu(container(s, str(tmp_path / "Container.fmu")), step_size=DT,
                       output_interval=DT, stop_time=ref["t"][-1], output=outputs)
    acc = relative_error(ref, res["car.acc_s"], "acc_s", res["car.t_outputs"])
    w = None
    if system == "track":
        w = np.max(np.abs(res["track.w_1"] - at(ref, "w_1", res["time"])))
    print(f"container FMU, {system} ({wiring} wiring): acc_s {acc:.2e} of its max"
          + (f", w_1 {w:.2e} m" if w is not None else ""))
    record(f"container_{system}_{wiring}", f"acc_s {shown(acc)}" + (f", w {sci(w)} m" if w is not None else ""))
    if wiring == "plain":
        # Without the Jacobian wires, one plain exchange: measured 1.4 %, 1.9e-6 m.
        assert 0.007 < acc < 0.028 and 1e-6 < w < 4e-6
    else:
        steps = len(res["time"])
        assert acc <= round_off(steps, 1.0)
        if w is not None:
            assert w <= round_off(steps, np.max(np.abs(ref["w_1"])))
    assert np.max(res["time"] - res["car.t_outputs"]) <= 1e-12


def write_ssp(name, wiring, tmp_path):
    if wiring == "jacobian":
        return os.path.join(FMU_DIR, name + ".ssp")
    case = dict(make_ssp.SYSTEMS[name])
    extra = ("dF_dy", "dw_dF", "_ref", "axle_speed")
    case["connections"] = [c for c in case["connections"] if not any(e in c[1] for e in extra)]
    path = str(tmp_path / f"{name}-plain.ssp")
    make_ssp.write(path, name, case, FMU_DIR)
    return path


def run_ecos(path, steps, names):
    from ecospy import EcosSimulation
    sim = EcosSimulation(step_size=DT, ssp_path=path)
    sim.init(parameter_set=make_ssp.PARAMETER_SET)
    rows = []
    for k in range(steps + 1):
        if k:
            sim.step()
        rows.append([sim.get_time()] + [sim.get_real(n) for n in names])
    sim.terminate()
    sim.free()
    return np.array(rows)


# Measured (acc_s share of its max, w in m) at t_outputs: road 6.9e-12;
# track 2.5e-13, 4.1e-17 m: round-off, bars of round_off. Ecos passes the
# car's positions to the road before it reads the road, so the plain road
# wiring is as exact as the full one.


@pytest.mark.parametrize("name,wiring", [("HalfCarRoad", "jacobian"), ("HalfCarTrack", "jacobian"),
                                         ("HalfCarRoad", "plain"), ("HalfCarTrack", "plain")])
def test_ecos_runs_the_ssp(name, wiring, monolithic, tmp_path):
    track = name == "HalfCarTrack"
    ref = monolithic(0.0 if track else "road")
    names = ["car::acc_s", "car::t_outputs"] + (["track::w_1"] if track else [])
    rec = run_ecos(write_ssp(name, wiring, tmp_path), len(ref) - 1, names)
    acc = relative_error(ref, rec[:, 1], "acc_s", rec[:, 2])
    w = np.max(np.abs(rec[:, 3] - at(ref, "w_1", rec[:, 0]))) if track else None
    print(f"Ecos, {name} ({wiring} wiring): acc_s {acc:.2e} of its max"
          + (f", w_1 {w:.2e} m" if track else "") + f"; latency {np.max(rec[:, 0] - rec[:, 2]):.1e} s")
    record(f"ecos_{name}_{wiring}", f"acc_s {shown(acc)}" + (f", w {sci(w)} m" if track else ""))
    if (name, wiring) == ("HalfCarTrack", "plain"):
        # One exchange without the Jacobian wires: measured 1.4 %, 1.9e-6 m.
        assert 0.007 < acc < 0.028 and 1e-6 < w < 4e-6
        return
    steps = len(rec)
    assert acc <= round_off(steps, 1.0)
    if track:
        assert w <= round_off(steps, np.max(np.abs(ref["w_1"])))


def test_ecos_runs_halfcar_over_the_bridge(monolithic):
    """HalfCarBridge.ssp (the interface Jacobians wired) in Ecos against the
    core's ride of the same car over the same bridge."""
    ref = monolithic("bridge")
    rec = run_ecos(os.path.join(FMU_DIR, "HalfCarBridge.ssp"), len(ref) - 1,
                   ["car::acc_s", "car::t_outputs", "deck::w_1", "deck::w_mid"])
    acc = relative_error(ref, rec[:, 1], "acc_s", rec[:, 2])
    w = np.max(np.abs(rec[:, 3] - at(ref, "w_1", rec[:, 0])))
    mid = np.max(np.abs(rec[:, 4] - at(ref, "w_mid", rec[:, 0])))
    print(f"Ecos, HalfCarBridge: acc_s {acc:.2e} of its max, w_1 {w:.2e} m, w_mid {mid:.2e} m")
    record("ecos_HalfCarBridge", f"acc_s {sci(acc)}, w {sci(w)} m")
    steps, wmax = len(rec), np.max(np.abs(ref["w_1"]))
    assert acc <= round_off(steps, 1.0)
    assert w <= round_off(steps, wmax) and mid <= round_off(steps, wmax)


@pytest.mark.parametrize("name,case", [("HalfCarRoad", "road"), ("HalfCarTrack", "track"),
                                       ("HalfCarRoadBridge", "bridge")])
def test_each_ssp_reproduces_the_clis_case(name, case, tmp_path):
    """The SSP's parameter set carries every value `driveby CASE` sets: Ecos
    running it gives the CLI's CSV."""
    import subprocess
    cli = os.path.join(TOP, "target", "release", "driveby")
    subprocess.run([cli, case, "--quiet", "--fmu-dir", FMU_DIR, "--out", str(tmp_path)],
                   check=True, capture_output=True)
    ref = np.genfromtxt(tmp_path / f"{case}.csv", delimiter=",", names=True)
    rec = run_ecos(os.path.join(FMU_DIR, name + ".ssp"), len(ref) - 1,
                   ["car::acc_s", "car::t_outputs", "car::x_1"])
    k = np.rint(rec[:, 2] / DT).astype(int)
    assert np.allclose(ref["t"][k], rec[:, 2], atol=1e-9)
    acc = np.max(np.abs(rec[:, 1] - ref["acc_s"][k])) / np.max(np.abs(ref["acc_s"]))
    x = np.max(np.abs(rec[:, 3] - ref["x_1"][k]))
    print(f"Ecos {name}.ssp against `driveby {case}`: acc_s {acc:.2e} of its max, x_1 {x:.1e} m")
    record(f"ssp_vs_cli_{case}", f"acc_s {sci(acc)}")
    # The same FMUs on the same values. The road: round-off. The track:
    # the CLI iterates the contact to 1e-14 m where the SSP exchanges the
    # Jacobians once; measured 3.1e-11. The road under the bridge: Ecos
    # reads every output before it sets any input, so the road's height
    # reaches the car through the deck's r one step late (the deck's w is
    # read with the last step's r); measured 3.6e-2 of max acc_s.
    # `driveby bridge`, which sets r before it reads w, meets the core's
    # coupled ride to 1.2e-16 m (driveby/tests/bridge.rs).
    assert x <= round_off(len(ref), ref["x_1"][-1])
    bar = {"track": 6.5e-11, "bridge": 7e-2}.get(case, round_off(len(ref), 1.0))
    assert acc <= bar


@pytest.mark.parametrize("name", NAMES)
def test_fmu_manipulation_toolbox_finds_the_fmus_compliant(name):
    import subprocess
    out = subprocess.run([os.path.join(os.path.dirname(sys.executable), "fmutool"), "-input",
                          os.path.join(FMU_DIR, name + ".fmu"), "-summary", "-check"],
                         capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "This FMU seems to be compliant with FMI-3.0." in text, text
    assert "No semantic error against the FMI-3 standard." in text, text
    record(f"fmutool_{name}", name)


def jacobian(unit, unknowns, knowns):
    """∂unknowns/∂knowns by fmi3GetDirectionalDerivative, column by column."""
    u = [unit.vr[n] for n in unknowns]
    k = [unit.vr[n] for n in knowns]
    cols = [unit.fmu.getDirectionalDerivative(u, k, list(np.eye(len(k))[j])) for j in range(len(k))]
    return np.array(cols).T


def test_a_master_using_directional_derivatives_couples_in_one_pass(monolithic):
    ref = monolithic(0.0)
    car, track = Unit("HalfCar"), Unit("Track")
    car.init(x_start=20.0)
    track.init()

    def couple(y_prev, f_prev):
        """One exchange: provisional outputs, their Jacobians, one 2x2 solve."""
        x = car.get("x_1", "x_2")
        track.set(x_1=x[0], x_2=x[1], F_1=f_prev[0], F_2=f_prev[1])
        car.set(y_1=y_prev[0], y_2=y_prev[1])
        f, w = np.array(car.get("F_1", "F_2")), np.array(track.get("w_1", "w_2"))
        jh = jacobian(car, ["F_1", "F_2"], ["y_1", "y_2"])
        jt = jacobian(track, ["w_1", "w_2"], ["F_1", "F_2"])
        y = np.linalg.solve(np.eye(2) - jt @ jh, w + jt @ (f - jh @ y_prev - f_prev))
        f = f + jh @ (y - y_prev)
        car.set(y_1=y[0], y_2=y[1])
        track.set(F_1=f[0], F_2=f[1])
        return y, f, jh, np.array(car.get("dF_dy_11", "dF_dy_12", "dF_dy_21", "dF_dy_22")).reshape(2, 2)

    y, f = np.zeros(2), np.array(car.get("F_1", "F_2"))
    for _ in range(2):  # the static equilibrium is affine too: twice is exact
        y, f, _, _ = couple(y, f)
    car.fmu.exitInitializationMode()
    track.fmu.exitInitializationMode()
    err_w, err_acc, err_jh = 0.0, 0.0, 0.0
    n = 1500
    for k in range(1, n + 1):
        for u in (car, track):
            u.fmu.doStep((k - 1) * DT, DT)
        y, f, jh, published = couple(y, f)
        w = np.array(track.get("w_1", "w_2"))
        err_w = max(err_w, np.max(np.abs(w - [ref["w_1"][k], ref["w_2"][k]])), np.max(np.abs(y - w)))
        err_acc = max(err_acc, abs(car.get("acc_s") - ref["acc_s"][k]))
        err_jh = max(err_jh, np.max(np.abs(jh - published)) / np.max(np.abs(published)))
    for u in (car, track):
        u.free()
    amax = np.max(np.abs(ref["acc_s"][: n + 1]))
    print(f"directional derivatives, one pass: w {err_w:.2e} m, acc_s {err_acc / amax:.2e} of its max; "
          f"dF/dy against the published dF_dy {err_jh:.1e}")
    record("directional", f"w {sci(err_w)} m, acc_s {sci(err_acc / amax)}")
    # Measured 5.6e-17 m, 2.1e-12 of max |acc_s|, 1.3e-16: round-off, over n
    # steps for the solution, of one evaluation for the Jacobian.
    wmax = max(np.max(np.abs(ref["w_1"][: n + 1])), np.max(np.abs(ref["w_2"][: n + 1])))
    assert err_w <= round_off(n, wmax) and err_acc <= round_off(n, amax)
    assert err_jh <= round_off(1, 1.0)


@pytest.mark.parametrize("code", [1, 2])
def test_ecos_selects_the_method_through_method_code(code, monolithic, tmp_path):
    # Ecos skips Enumeration variables, so `method` cannot be set there; the
    # Int32 parameter method_code can, from the SSP's parameter set. Ecos
    # reads the car before it sets the car's profile, so what reaches the
    # estimator is the car's held output of one step before: sample_delay.
    ref = monolithic("road")
    case = dict(make_ssp.SYSTEMS["HalfCarRoad"])
    est = {**ROAD_PRESET, "x_start": 5.75, "y_1_start": ref["y_1"][0], "y_2_start": ref["y_2"][0],
           "method_code": code, "lag": 0.5, "sample_delay": DT}
    case["components"] = case["components"] + [("est", "ProfileEstimator", est)]
    case["connections"] = case["connections"] + [("car", "acc_s", "est", "acc_s"),
                                                 ("car", "pitch_rate", "est", "pitch_rate")]
    path = str(tmp_path / "Estimator.ssp")
    make_ssp.write(path, "Estimator", case, FMU_DIR)
    n = 1000
    rec = run_ecos(path, n, ["est::y_1", "est::t_estimate", "est::t_smooth"])
    t, y, t_est, t_smooth = rec.T
    err = np.max(np.abs(y - at(ref, "y_1", t_est)))
    print(f"Ecos, HalfCar + Road -> estimator, method_code {code}: |y_1 - y_true(t_estimate)| "
          f"{err:.1e} m, latency {np.max(t - t_est):.1e} s")
    if code == 1:
        record("ecos_estimator", f"{sci(err)} m")
        # direct: the exact inverse, no smoothing lag.
        assert err <= 1e-9 and np.allclose(t_smooth, t_est, atol=1e-12)
        assert np.allclose(t[1:] - t_est[1:], DT, atol=1e-12)
    else:
        # kalman: its fixed-lag smoother is 0.5 s behind.
        assert np.allclose(t_smooth, np.maximum(t_est - 0.5, 0.0), atol=1e-9)


@pytest.mark.parametrize("name", list(make_ssp.SYSTEMS))
def test_the_ssps_validate_against_the_ssp_1_0_schema(name, tmp_path):
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(os.path.join(FMU_DIR, name + ".ssp"), validate=True)
    assert len(ssd.system.connections) == len(make_ssp.SYSTEMS[name]["connections"])
    # The check is real: a connector of an unknown kind is refused.
    import zipfile
    bad = tmp_path / "bad.ssp"
    text = make_ssp.ssd(name, make_ssp.SYSTEMS[name]).replace('kind="input"', 'kind="sideways"', 1)
    with zipfile.ZipFile(bad, "w") as z:
        z.writestr("SystemStructure.ssd", text)
    with pytest.raises(Exception, match="validate"):
        read_ssd(str(bad), validate=True)


def test_halfcar_held_outputs_are_the_committed_state_after_two_steps_without_inputs():
    # A master that steps twice without setting the profile: the held
    # outputs are the committed state of the second point, labelled so.
    def started():
        car = Unit("HalfCar")
        car.init(x_start=20.0)
        car.set(y_1=0.01, y_2=-0.005)
        car.fmu.exitInitializationMode()
        return car

    a, b = started(), started()
    a.fmu.doStep(0.0, DT)
    a.fmu.doStep(DT, DT)
    held = a.get("acc_s", "u_u1", "t_outputs")
    b.fmu.doStep(0.0, DT)
    b.set(y_1=0.01, y_2=-0.005)
    fresh = b.get("acc_s", "u_u1", "t_outputs")
    assert held[:2] == fresh[:2] and held[2] == fresh[2] == DT, (held, fresh)
    for u in (a, b):
        u.free()


def test_a_step_within_ulps_of_the_default_step_is_that_step():
    """fmusim, fmpy and fmi-sim pass h = (k + 1) Δ - k Δ, which varies in its
    last bits: within 8 ulps of the default step the model takes the default
    step, so such a run is the constant-step run bit for bit."""
    def run(jitter):
        car = Unit("HalfCar")
        car.init(x_start=20.0)
        car.fmu.exitInitializationMode()
        t, out = 0.0, []
        for k in range(1, 501):
            h = k * DT - (k - 1) * DT if jitter else DT
            car.fmu.doStep(t, h)
            t += h
            out.append(car.get("acc_s", "u_s", "F_1"))
        car.free()
        return np.array(out)
    steps = {(k * DT - (k - 1) * DT) for k in range(1, 501)}
    assert len(steps) > 1, "the jittered steps all equal the step"
    assert np.array_equal(run(True), run(False))
