"""HalfCar + Track (the FMI 2 variants) in libcosim, DNV's Open Simulation
Platform engine, through libcosimpy and the SSP that build_fmu.sh writes
beside them (FMU_DIR/fmi2/HalfCarTrack.ssp): its fixed-step master steps
every FMU, then passes outputs to inputs, as Ecos does, so with the
interface-Jacobian wires it reproduces the core's monolithic solution.

libcosim's FMI Library logs "Start attribute is required ..." for `time`
(causality independent): a known parser bug (modelon-community/fmi-library
#21, fixed upstream in #129; libcosimpy #12). FMI 2.0 section 2.2.7 forbids
a start value there, and fmpy and fmutool accept the description as it is.
"""
import os

import numpy as np
import pytest

from conftest import FMU_DIR, record, sci
from test_masters import at, relative_error, shown

DT = 1e-3
STEPS = 4500


def run_libcosim(ssp, steps, surface="track"):
    from libcosimpy.CosimEnums import CosimExecutionState
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(DT * 1e9)))  # ns
    index = {}
    refs = {}
    for slave in ex.slave_infos():
        name = slave.name.decode()
        index[name] = slave.index
        refs[name] = {v.name.decode(): v.reference for v in ex.slave_variables(slave.index)}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    car, track = index["car"], index[surface]
    want_car = [refs["car"][n] for n in ("t_outputs", "acc_s", "x_1")]
    rows = []
    for _ in range(steps):
        assert ex.step()
        t_out, acc, x1 = observer.last_real_values(car, want_car)
        (w1,) = observer.last_real_values(track, [refs[surface]["w_1"]])
        rows.append((ex.status().current_time * 1e-9, t_out, acc, x1, w1))
    assert ex.status().state != CosimExecutionState.ERROR.value
    return np.array(rows)


def test_libcosim_runs_halfcar_and_track_from_the_ssp(monolithic):
    ssp = os.path.join(FMU_DIR, "fmi2", "HalfCarTrack.ssp")
    if not os.path.exists(ssp):
        pytest.fail(f"{ssp} is missing: run ./build_fmu.sh first")
    ref = monolithic(0.0)
    rec = run_libcosim(ssp, STEPS)
    # The car's body outputs belong to t_outputs (the committed state), the
    # track's deflection to the current time. libcosim's observer samples
    # right after the step, before it passes the car's new forces on, so
    # w_1 is the track's answer to its held inputs (positions moved on at
    # the axle speed, the last forces).
    acc = relative_error(ref, rec[:, 2], "acc_s", rec[:, 1])
    w = np.max(np.abs(rec[:, 4] - at(ref, "w_1", rec[:, 0])))
    latency = np.max(rec[:, 0] - rec[:, 1])
    print(f"libcosim, HalfCarTrack.ssp (FMI 2): acc_s {acc:.2e} of its max, w_1 {w:.2e} m, "
          f"latency {latency:.1e} s, x_1 {rec[-1, 3]:.3f} m")
    record("libcosim_HalfCarTrack", f"acc_s {shown(acc)}, w {sci(w)} m")
    # The SSP's parameter set was applied: the car starts at x_start = 20 m
    # and runs at 20 m/s.
    assert abs(rec[-1, 3] - (20.0 + 20.0 * STEPS * DT)) < 1e-9
    assert np.max(np.abs(ref["w_1"])) > 1e-4
    # Measured: acc_s 1.25e-11 of its max (round-off; Ecos 2.5e-13), w_1
    # 4.15e-9 m (held forces), latency one step.
    assert acc <= 2.5e-11
    assert w <= 8.3e-9
    assert abs(latency - DT) < 1e-12


def test_libcosim_runs_halfcar_over_the_bridge_from_the_ssp(monolithic):
    """FMI 2 HalfCar and Bridge from fmi2/HalfCarBridge.ssp against the
    core's coupled ride of the car over the default bridge (2.5 s)."""
    ssp = os.path.join(FMU_DIR, "fmi2", "HalfCarBridge.ssp")
    if not os.path.exists(ssp):
        pytest.fail(f"{ssp} is missing: run ./build_fmu.sh first")
    ref = monolithic("bridge")
    steps = len(ref) - 1
    rec = run_libcosim(ssp, steps, surface="deck")
    acc = relative_error(ref, rec[:, 2], "acc_s", rec[:, 1])
    # As with the track: w_1 is the deck's answer to its held inputs.
    w = np.max(np.abs(rec[:, 4] - at(ref, "w_1", rec[:, 0])))
    wmax = np.max(np.abs(ref["w_1"]))
    print(f"libcosim, HalfCarBridge.ssp (FMI 2): acc_s {acc:.2e} of its max, w_1 {w:.2e} m "
          f"of {wmax:.2e} m")
    record("libcosim_HalfCarBridge", f"acc_s {shown(acc)}, w {sci(w)} m")
    assert abs(rec[-1, 3] - (5.75 + 20.0 * steps * DT)) < 1e-9
    # Measured: acc_s 3.3e-13 of its max (round-off), w_1 5.8e-11 m behind
    # by the held forces (the track's 4.2e-9 m: its rail is softer).
    assert acc <= 2.5e-11
    assert w <= 1.2e-10
