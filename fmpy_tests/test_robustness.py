"""Rollback and FMU state (in memory, serialized, across
processes), one test per argument or call-sequence rule, and instances in
several threads. Every refused call must return fmi3Error with one log
line, and the next legal call must still work."""
import ctypes
import json
import math
import os
import subprocess
import sys
import threading

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import fmi3FMUState

from conftest import ROAD_PRESET, Unit, record

DT = 1e-3
HERE = os.path.dirname(os.path.abspath(__file__))


# Each FMU driven by its own deterministic inputs; `outputs` are what is compared.
def drive_halfcar(u, k):
    u.set(y_1=1e-3 * math.sin(0.013 * k), y_2=5e-4 * math.cos(0.007 * k))


def drive_track(u, k):
    x = 20.0 + 0.02 * k
    u.set(x_1=x, x_2=x - 8.26, F_1=86e3 + 500 * math.sin(0.02 * k), F_2=90e3)


def drive_estimator(u, k):
    u.set(acc_s=0.05 * math.sin(0.011 * k), pitch_rate=1e-3 * math.cos(0.017 * k))


def drive_road(u, k):
    u.set(x_1=10.0 + 0.02 * k, x_2=5.25 + 0.02 * k)


def drive_bridge(u, k):
    # The car's axles cross the 20 m span (first support at 40 m).
    x = 42.0 + 0.02 * k
    u.set(x_1=x, x_2=x - 4.75, F_1=86e3 + 500 * math.sin(0.02 * k), F_2=90e3,
          r_1=1e-3 * math.sin(0.01 * k))


def drive_coach(u, k):
    u.set(y_1=1e-3 * math.sin(0.013 * k), y_2=5e-4 * math.cos(0.007 * k),
          y_3=-4e-4 * math.sin(0.011 * k), y_4=2e-4 * math.cos(0.019 * k))


CASES = {
    "HalfCar": (drive_halfcar, ["acc_s", "pitch_rate", "u_s", "u_u1", "F_1", "F_2"]),
    "Coach": (drive_coach, ["acc_s", "pitch_rate", "acc_bogie_1", "pitch_rate_bogie_2",
                            "acc_axle_4", "F_1", "F_4"]),
    "Track": (drive_track, ["w_1", "w_2"]),
    "ProfileEstimator": (drive_estimator, ["y_1", "y_2", "u_s", "theta_s"]),
    # lag 0.05 s: the smoother's window fills, drops and regroups within 100 steps.
    "ProfileEstimator:kalman": (
        drive_estimator, ["y_1", "y_2", "u_s", "y_1_smooth", "y_2_smooth", "t_smooth"]),
    "Road": (drive_road, ["y_1", "y_2"]),
    "Bridge": (drive_bridge, ["w_1", "w_2", "w_mid", "a_mid", "R_1", "R_2"]),
}


def started(name, **kw):
    u = Unit(name, **kw)
    drive = CASES[name][0]
    u.init()
    drive(u, 0)
    u.fmu.exitInitializationMode()
    return u


def run(u, name, k0, n, shift=0):
    """n steps from point k0; returns the outputs at every new point. Its
    inputs are those of point k + `shift` (another instance's own)."""
    drive, outs = CASES[name]
    rows = []
    for k in range(k0 + 1, k0 + n + 1):
        u.fmu.doStep((k - 1) * DT, DT)
        drive(u, k + shift)
        rows.append(tuple(u.get(*outs)))
    return rows


@pytest.mark.parametrize("name", list(CASES))
def test_rollback_is_bit_identical(name):
    u = started(name)
    run(u, name, 0, 100)
    state = u.fmu.getFMUState()
    ahead = run(u, name, 100, 100)
    u.fmu.setFMUState(state)
    again = run(u, name, 100, 100)
    assert again == ahead
    # Restore once more into the same handle, then free it.
    u.fmu.setFMUState(state)
    assert run(u, name, 100, 100) == ahead
    u.fmu.freeFMUState(state)
    assert not state  # set to NULL
    u.free()
    record("state_cases", len(CASES))


@pytest.mark.parametrize("name", list(CASES))
def test_serialized_state_restores_in_a_fresh_instance(name):
    u = started(name)
    run(u, name, 0, 100)
    blob = u.fmu.serializeFMUState(u.fmu.getFMUState())
    assert blob[:8] == b"DRIVEBY\0"
    ahead = run(u, name, 100, 100)
    fresh = Unit(name, instance_name="fresh")
    state = fresh.fmu.deserializeFMUState(blob)
    fresh.fmu.setFMUState(state)
    assert run(fresh, name, 100, 100) == ahead


CHILD = r"""
import json, math, sys
sys.path.insert(0, sys.argv[1])
import test_robustness as t
from conftest import Unit
name, path, out = sys.argv[2], sys.argv[3], sys.argv[4]
u = Unit(name, instance_name="child")
u.fmu.setFMUState(u.fmu.deserializeFMUState(open(path, "rb").read()))
rows = t.run(u, name, 100, 100)
json.dump([[x.hex() for x in r] for r in rows], open(out, "w"))
"""


@pytest.mark.parametrize("name", ["HalfCar", "Track", "ProfileEstimator:kalman"])
def test_serialized_state_restores_in_another_process(name, tmp_path):
    u = started(name)
    run(u, name, 0, 100)
    blob = tmp_path / "state.bin"
    blob.write_bytes(u.fmu.serializeFMUState(u.fmu.getFMUState()))
    ahead = run(u, name, 100, 100)
    out = tmp_path / "rows.json"
    subprocess.run([sys.executable, "-c", CHILD, HERE, name, str(blob), str(out)],
                   check=True, env={**os.environ})
    rows = json.loads(out.read_text())
    assert rows == [[x.hex() for x in r] for r in ahead]
    record("state_process_cases", 3)


def expect_error(unit, call, contains=""):
    before = len(unit.messages)
    with pytest.raises(FMICallException):
        call()
    new = unit.messages[before:]
    assert len(new) == 1 and new[0][0] == 3 and new[0][1] == "logStatusError", new
    assert contains in new[0][2], new[0][2]
    return new[0][2]


def still_works(u, name="HalfCar", k=1):
    """The next legal call after a refused one still steps and gives numbers."""
    t = u.get("time")
    drive, outs = CASES[name]
    u.fmu.doStep(t, DT)
    drive(u, k)
    assert all(math.isfinite(x) for x in u.get(*outs))


@pytest.fixture
def car():
    u = started("HalfCar")
    yield u
    u.free()


def bad_blobs(good):
    truncated = good[:-9]
    corrupted = bytearray(good)
    corrupted[len(good) // 2] ^= 0xFF
    version = bytearray(good)
    version[8] = 9
    return {
        "truncated": (bytes(truncated), "corrupted"),
        "corrupted": (bytes(corrupted), "corrupted"),
        "other version": (bytes(version), "version 9"),
        "empty": (b"", "bad magic"),
        "random": (os.urandom(300), "bad magic"),
    }


def test_bad_serialized_states_are_refused(car):
    good = car.fmu.serializeFMUState(car.fmu.getFMUState())
    for what, (blob, contains) in bad_blobs(good).items():
        expect_error(car, lambda: car.fmu.deserializeFMUState(blob), contains)
    track = started("Track")
    foreign = track.fmu.serializeFMUState(track.fmu.getFMUState())
    expect_error(car, lambda: car.fmu.deserializeFMUState(foreign), "belongs to Track")
    still_works(car)


def test_set_fmu_state_refuses_null_and_foreign_handles(car):
    expect_error(car, lambda: car.fmu.fmi3SetFMUState(car.fmu.component, fmi3FMUState()), "NULL")
    track = started("Track")
    foreign = track.fmu.getFMUState()
    # A Track snapshot handed to HalfCar: each FMU's handles carry its own magic word.
    expect_error(car, lambda: car.fmu.fmi3SetFMUState(car.fmu.component, foreign), "not a state of this FMU")
    garbage = (ctypes.c_uint64 * 64)()
    expect_error(car, lambda: car.fmu.fmi3SetFMUState(car.fmu.component, ctypes.cast(garbage, fmi3FMUState)),
                 "not a state of this FMU")
    track.fmu.freeFMUState(foreign)
    still_works(car)


def test_an_instance_of_another_fmu_is_refused(car):
    track = started("Track")
    # Track's instance pointer given to HalfCar's function: refused, nothing read.
    with pytest.raises(FMICallException):
        car.fmu.fmi3DoStep(track.fmu.component, 0.0, DT, True, None, None, None, None)
    still_works(car)
    track.fmu.doStep(0.0, DT)


def test_unknown_value_references(car):
    expect_error(car, lambda: car.fmu.getFloat64([999]), "unknown value reference 999")
    expect_error(car, lambda: car.fmu.setFloat64([999], [1.0]), "unknown value reference 999")
    expect_error(car, lambda: car.fmu.getUInt64([1]), "not UInt64")
    still_works(car)


def test_value_count_mismatch(car):
    vrs = (ctypes.c_uint32 * 2)(car.vr["acc_s"], car.vr["u_s"])
    vals = (ctypes.c_double * 3)()
    expect_error(car, lambda: car.fmu.fmi3GetFloat64(car.fmu.component, vrs, 2, vals, 3), "nValues = 3")
    expect_error(car, lambda: car.fmu.fmi3SetFloat64(car.fmu.component, vrs, 2, vals, 1), "nValues = 1")
    still_works(car)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), float("-inf")])
def test_non_finite_inputs_and_parameters(value):
    u = Unit("HalfCar")
    expect_error(u, lambda: u.set(m_s=value), "m_s")
    u.init()
    u.fmu.exitInitializationMode()
    expect_error(u, lambda: u.set(y_1=value), "y_1")
    still_works(u)


def test_a_refused_set_changes_no_value():
    """Several values in one call: all or nothing, whether the bad one is a
    non-finite input, an unknown reference or an output."""
    u = started("HalfCar")
    u.fmu.doStep(0.0, DT)
    u.set(y_1=1e-3, y_2=2e-4)
    before = u.get("y_1", "y_2", "acc_s", "F_1")
    vr = u.vr
    for vrs, vals, contains in [
        ([vr["y_1"], vr["y_2"]], [5e-3, float("nan")], "y_2"),
        ([vr["y_1"], 999], [5e-3, 0.0], "unknown value reference 999"),
        ([vr["y_1"], vr["acc_s"]], [5e-3, 0.0], "output"),
        ([vr["y_2"], vr["m_s"]], [5e-3, 500.0], "Step Mode"),
    ]:
        expect_error(u, lambda: u.fmu.setFloat64(vrs, vals), contains)
        assert u.get("y_1", "y_2", "acc_s", "F_1") == before
    still_works(u)


@pytest.mark.parametrize("name, param, value, contains", [
    ("HalfCar", "m_s", -1.0, "m_s"),
    ("HalfCar", "C_s1", -1.0, "C_s1"),
    ("HalfCar", "gamma", 0.3, "gamma"),
    ("ProfileEstimator", "K_t1", 0.0, "K_t1"),
    ("Track", "damage_loss", 1.0, "damage_loss"),
    ("Track", "damage_loss", -0.1, "damage_loss"),
    ("Track", "EI", -5.0, "EI"),
    ("Road", "Gd_n0", -8e-6, "Gd_n0"),
])
def test_parameters_out_of_range(name, param, value, contains):
    u = Unit(name)
    expect_error(u, lambda: u.set(**{param: value}), contains)
    u.init()
    u.fmu.exitInitializationMode()


def test_damage_zone_outside_the_rail():
    u = Unit("Track")
    u.set(damage_loss=0.5)
    expect_error(u, lambda: u.set(damage_end=150.0), "damage_end")
    expect_error(u, lambda: u.set(damage_start=-1.0), "damage_start")


@pytest.mark.parametrize("h", [0.0, -DT, float("nan"), float("inf")])
def test_bad_step_sizes(car, h):
    expect_error(car, lambda: car.fmu.doStep(0.0, h), "communicationStepSize")
    still_works(car)


def test_communication_point_must_be_the_current_time(car):
    expect_error(car, lambda: car.fmu.doStep(0.1, DT), "currentCommunicationPoint")
    expect_error(car, lambda: car.fmu.doStep(float("nan"), DT), "currentCommunicationPoint")
    # Round-off in the master's time is fine (fmpy accumulates its own).
    car.fmu.doStep(1e-12, DT)


def test_no_step_past_the_stop_time():
    u = Unit("HalfCar")
    u.fmu.enterInitializationMode(startTime=0.0, stopTime=0.002)
    u.fmu.exitInitializationMode()
    u.fmu.doStep(0.0, DT)
    u.fmu.doStep(DT, DT)
    expect_error(u, lambda: u.fmu.doStep(2 * DT, DT), "stop time")


def test_variables_outside_their_modes():
    u = Unit("HalfCar")
    expect_error(u, lambda: u.get("acc_s"), "Instantiated")  # no getter before initialisation
    u.init()
    u.fmu.exitInitializationMode()
    expect_error(u, lambda: u.set(m_s=1e4), "Step Mode")
    expect_error(u, lambda: u.set(acc_s=1.0), "output")
    expect_error(u, lambda: u.set(time=1.0), "cannot be set")
    u.fmu.doStep(0.0, DT)
    u.fmu.terminate()
    expect_error(u, lambda: u.set(y_1=0.0), "Terminated")
    expect_error(u, lambda: u.fmu.doStep(DT, DT), "Terminated")
    # The standard allows getters in Terminated: the final values stay readable.
    assert math.isfinite(u.get("acc_s"))
    u.fmu.reset()
    u.init()
    u.fmu.exitInitializationMode()
    still_works(u)


def test_loads_off_the_rail_and_positions_off_the_road():
    track = started("Track")
    track.fmu.doStep(0.0, DT)
    expect_error(track, lambda: (track.set(x_1=141.0), track.get("w_1")), "outside the rail")
    expect_error(track, lambda: (track.set(x_2=-0.5), track.fmu.doStep(DT, DT)), "outside the rail")
    drive_track(track, 1)
    assert math.isfinite(track.get("w_1"))
    road = started("Road")
    expect_error(road, lambda: (road.set(x_1=111.0), road.get("y_1")), "outside the profile")
    drive_road(road, 1)
    assert math.isfinite(road.get("y_1"))


# Instances of each FMU at once, and the threads that drive them.
INSTANCES, THREADS = 24, 8


@pytest.mark.parametrize("version", [3, 2])
def test_dozens_of_instances_on_several_threads_match_one_thread(version):
    """FMI lets an importer run instances on several threads: 24 instances
    of every FMU (each with its own inputs), driven by 8 threads at once
    (ctypes releases the GIL inside each call, so the FMUs' code runs in
    parallel), give bit for bit what each gives alone on one thread."""
    from concurrent.futures import ThreadPoolExecutor

    def job(name, i):
        u = Unit(name, instance_name=f"{name}-{i}", version=version)
        drive = CASES[name][0]
        u.init()
        drive(u, 17 * i)
        u.fmu.exitInitializationMode()
        rows = run(u, name, 0, 200, shift=17 * i)
        u.free()
        return rows

    jobs = [(name, i) for name in CASES for i in range(INSTANCES)]
    alone = {j: job(*j) for j in jobs}
    # Each instance's inputs are its own: a mix-up would show.
    assert alone[("HalfCar", 0)] != alone[("HalfCar", 1)]
    with ThreadPoolExecutor(max_workers=THREADS) as pool:
        together = dict(zip(jobs, pool.map(lambda j: job(*j), jobs)))
    for j in jobs:
        assert together[j] == alone[j], j
    record(f"threads_fmi{version}", f"{len(CASES)} variants × {INSTANCES} instances on {THREADS} threads")


@pytest.mark.parametrize("name, inputs, output", [
    ("HalfCar", {"y_1": 1e306, "y_2": -1e306}, "F_1"),
    ("ProfileEstimator", {"acc_s": 1e300, "pitch_rate": 1e300}, "y_1"),
])
def test_inputs_that_overflow_are_refused(name, inputs, output):
    # Found by fuzzing: finite but absurd inputs gave NaN outputs with fmi3OK.
    u = started(name)
    u.fmu.doStep(0.0, DT)
    expect_error(u, lambda: (u.set(**inputs), u.get(output)), "physical range")
    CASES[name][0](u, 1)
    assert all(math.isfinite(x) for x in u.get(*CASES[name][1]))


@pytest.mark.parametrize("name", ["ProfileEstimator", "ProfileEstimator:kalman"])
def test_a_failed_step_leaves_no_outputs_behind(name):
    # Found by fuzzing: an initial profile of -1.7e308 m overflows the static
    # equilibrium; the getter refused it, but after fmi3Terminate (where
    # getters read the stored values) -inf came back with fmi3OK.
    u = Unit(name)
    u.set(y_1_start=-1.7e308)
    u.init()
    expect_error(u, lambda: u.get("u_u1"), "physical range")
    u.fmu.terminate()
    expect_error(u, lambda: u.get("u_u1"), "no outputs")
    # After a successful calculation the outputs are readable after Terminate.
    v = Unit(name)
    v.init()
    v.fmu.exitInitializationMode()
    v.fmu.doStep(0.0, DT)
    CASES["ProfileEstimator"][0](v, 1)
    before = v.get("y_1", "u_s")
    v.fmu.terminate()
    assert v.get("y_1", "u_s") == before
