"""The FMI 2.0 variants (FMU_DIR/fmi2): valid by fmpy and by fmutool, the
same interface as the FMI 3 FMUs, and the same numbers bit for bit through
fmpy's FMI 2 API: the road round trip, HalfCar <-> Track iterated, rollback
and serialized state (which also moves between the two versions). Bad
calls return fmi2Error with one log line."""
import ctypes
import os
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.validation import validate_fmu

import test_robustness as robustness
from conftest import NAMES, TOP, Unit, fmu_path, record
from test_fmus import cosimulate_track, road_round_trip

DT = 1e-3


@pytest.mark.parametrize("name", NAMES)
def test_fmi2_variant_validates_clean(name):
    assert validate_fmu(fmu_path(name, 2)) == []
    md = read_model_description(fmu_path(name, 2))
    assert md.fmiVersion == "2.0"
    cs = md.coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canHandleVariableCommunicationStepSize
    with zipfile.ZipFile(fmu_path(name, 2)) as z:
        names = set(z.namelist())
    assert {"modelDescription.xml", f"binaries/linux64/{name}.so", "documentation/index.html"} <= names


@pytest.mark.parametrize("name", NAMES)
def test_fmutool_finds_the_fmi2_variant_compliant(name):
    tool = os.path.join(TOP, ".venv", "bin", "fmutool")
    r = subprocess.run([tool, "-input", fmu_path(name, 2), "-summary", "-check"],
                       capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error against the FMI-2 standard" in out, out
    record(f"fmutool2_{name}", name)


@pytest.mark.parametrize("name", NAMES)
def test_both_versions_declare_the_same_interface(name):
    """One table writes both: every variable has the same name, value
    reference, causality, variability and start in FMI 2 as in FMI 3."""
    def rows(version):
        md = read_model_description(fmu_path(name, version))
        return [(v.name, v.valueReference, v.causality, v.variability,
                 None if v.start is None else str(v.start),
                 v.unit or (v.declaredType.unit if v.declaredType else None))
                for v in md.modelVariables]
    v2, v3 = rows(2), rows(3)
    assert [r[:4] for r in v2] == [r[:4] for r in v3]
    assert [r[5] for r in v2] == [r[5] for r in v3]
    assert sum(r[5] is not None for r in v2) >= len(v2) // 2
    # Start values are the same numbers (fmpy keeps them as the XML's text).
    for a, b in zip(v2, v3):
        if a[4] is not None and b[4] is not None:
            try:
                assert float(a[4]) == float(b[4]), (a, b)
            except ValueError:
                assert a[4] == b[4], (a, b)
    md2 = read_model_description(fmu_path(name, 2))
    outputs = [v.valueReference for v in md2.modelVariables if v.causality == "output"]
    assert [u.variable.valueReference for u in md2.outputs] == outputs
    assert [u.variable.valueReference for u in md2.initialUnknowns] == outputs


def test_road_round_trip_is_bit_identical_through_fmi2():
    v3, v2 = road_round_trip(3, n=2000), road_round_trip(2, n=2000)
    assert v2.shape == v3.shape == (2000, 5)
    differ = int(np.count_nonzero(v2 != v3))
    print(f"road round trip, FMI 2 vs FMI 3: {differ} of {v2.size} numbers differ")
    record("fmi2_roundtrip_differ", differ)
    assert differ == 0
    # And it is the round trip, not two equal failures.
    assert 0 < np.max(np.abs(v2[:, 3:5] - v2[:, 1:3])) < 4e-10


def test_iterated_track_coupling_is_bit_identical_through_fmi2():
    v3 = cosimulate_track(0.2, steps=1500)
    v2 = cosimulate_track(0.2, steps=1500, version=2)
    differ = int(np.count_nonzero(v2 != v3))
    print(f"HalfCar <-> Track iterated, FMI 2 vs FMI 3: {differ} of {v2.size} numbers differ; "
          f"max |w_1| {np.max(np.abs(v2[:, 2])):.3e} m, up to {int(np.max(v2[:, 6]))} passes")
    record("fmi2_track_differ", differ)
    assert differ == 0
    assert np.max(np.abs(v2[:, 2])) > 1e-4  # the rail deflects under the car


@pytest.mark.parametrize("name", list(robustness.CASES))
def test_fmi2_rollback_reproduces_fmi3(name):
    runs = {}
    for version in (3, 2):
        u = robustness.started(name, version=version)
        robustness.run(u, name, 0, 100)
        if version == 3:
            state = u.fmu.getFMUState()
            ahead = robustness.run(u, name, 100, 100)
            u.fmu.setFMUState(state)
            again = robustness.run(u, name, 100, 100)
            u.fmu.freeFMUState(state)
        else:
            state = u.fmu.getFMUstate()
            ahead = robustness.run(u, name, 100, 100)
            u.fmu.setFMUstate(state)
            again = robustness.run(u, name, 100, 100)
            u.fmu.freeFMUstate(state)
        assert again == ahead
        runs[version] = ahead
        u.free()
    assert runs[2] == runs[3]


@pytest.mark.parametrize("name", ["HalfCar", "Track", "ProfileEstimator:kalman", "Road"])
def test_serialized_state_moves_between_fmi2_and_fmi3(name):
    """The byte format is the layer's, not the API's: a state serialized
    through FMI 2 restores in an FMI 3 instance, and back."""
    u2 = robustness.started(name, version=2)
    robustness.run(u2, name, 0, 100)
    blob = u2.fmu.serializeFMUstate(u2.fmu.getFMUstate())
    assert blob[:8] == b"DRIVEBY\0"
    ahead = robustness.run(u2, name, 100, 100)
    u3 = Unit(name, instance_name="from-fmi2")
    u3.fmu.setFMUState(u3.fmu.deserializeFMUState(blob))
    assert robustness.run(u3, name, 100, 100) == ahead
    back = u3.fmu.serializeFMUState(u3.fmu.getFMUState())
    fresh = Unit(name, instance_name="from-fmi3", version=2)
    fresh.fmu.setFMUstate(fresh.fmu.deSerializeFMUstate(back))
    assert robustness.run(fresh, name, 200, 50) == robustness.run(u3, name, 200, 50)


def test_enumeration_and_integers_through_fmi2():
    # method is an FMI 2 Enumeration (read and written as Integer), like
    # method_code and Road's UInt64 seed.
    est = Unit("ProfileEstimator", version=2)
    est.set_int64(method=2)
    est.init()
    assert est.fmu.getInteger([est.vr["method"], est.vr["method_code"]]) == [2, 0]
    assert "not one of its items" in expect_error(lambda: est.set_int64(method=7), est)
    est.free()
    a = simulate_fmu(fmu_path("Road", 2), stop_time=0.01, start_values={"x_1": 50.0, "seed": 7})
    b = simulate_fmu(fmu_path("Road"), stop_time=0.01, start_values={"x_1": 50.0, "seed": 7})
    assert np.array_equal(a["y_1"], b["y_1"])


def expect_error(call, unit):
    before = len(unit.messages)
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == 3  # fmi2Error
    new = unit.messages[before:]
    assert len(new) == 1 and new[0][0] == 3, new
    return new[0][2]


def raw(unit, function, argtypes, *args):
    """An fmi2 function fmpy's FMU2Slave does not wrap, called directly."""
    f = getattr(unit.fmu.dll, function)
    f.argtypes, f.restype = [ctypes.c_void_p, *argtypes], ctypes.c_int
    return f(unit.fmu.component, *args)


def expect_raw_error(unit, function, argtypes, *args):
    before = len(unit.messages)
    assert raw(unit, function, argtypes, *args) == 3
    new = unit.messages[before:]
    assert len(new) == 1 and new[0][0] == 3 and new[0][2].startswith(function), new
    return new[0][2]


def test_bad_fmi2_calls_fail_cleanly_and_the_instance_lives_on():
    car = Unit("HalfCar", version=2)
    # Model Exchange calls: refused, one line each.
    assert "Co-Simulation only" in expect_raw_error(car, "fmi2SetTime", [ctypes.c_double], 0.0)
    assert "Co-Simulation only" in expect_raw_error(car, "fmi2EnterEventMode", [])
    assert "not an Integer" in expect_error(lambda: car.fmu.setInteger([car.vr["m_s"]], [1]), car)
    assert "unknown value reference" in expect_error(lambda: car.fmu.setReal([999], [1.0]), car)
    car.fmu.setupExperiment(startTime=0.5, stopTime=0.6)
    car.fmu.enterInitializationMode()
    assert "not allowed" in expect_error(lambda: car.fmu.setupExperiment(startTime=0.0), car)
    assert "not finite" in expect_error(lambda: car.set(y_1=float("nan")), car)
    car.fmu.exitInitializationMode()
    assert "fixed parameter" in expect_error(lambda: car.set(m_s=1.0), car)
    assert "currentCommunicationPoint" in expect_error(lambda: car.fmu.doStep(0.0, DT), car)
    assert "stop time" in expect_error(lambda: car.fmu.doStep(0.5, 0.2), car)
    car.fmu.doStep(0.5, DT)
    t = ctypes.c_double()
    assert raw(car, "fmi2GetRealStatus", [ctypes.c_int, ctypes.POINTER(ctypes.c_double)],
               2, ctypes.byref(t)) == 0
    assert t.value == 0.5 + DT
    assert "no pending step" in expect_raw_error(car, "fmi2CancelStep", [])
    # After all that, the instance steps on.
    car.fmu.doStep(0.5 + DT, DT)
    assert car.get("F_1") > 0
    car.free()

    road = Unit("Road", version=2)
    assert "negative" in expect_error(lambda: road.fmu.setInteger([road.vr["seed"]], [-1]), road)
    road.fmu.freeInstance()


def logger_into(messages):
    def log(env, name, status, category, message):
        messages.append((name.decode(), status, message.decode()))
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    return callbacks


def test_wrong_guid_and_model_exchange_are_refused_with_one_line(tmp_path):
    md = read_model_description(fmu_path("HalfCar", 2))
    d = tmp_path / "car"
    with zipfile.ZipFile(fmu_path("HalfCar", 2)) as z:
        z.extractall(d)
    for guid, kind, expected in [("{00000000-0000-0000-0000-000000000000}", 1, "not this FMU's"),
                                 (md.guid, 0, "Co-Simulation only")]:
        messages = []
        fmu = FMU2Slave(guid=guid, unzipDirectory=str(d), modelIdentifier="HalfCar",
                        instanceName="bad")
        callbacks = logger_into(messages)
        component = fmu.fmi2Instantiate(b"bad", kind, guid.encode(), b"", ctypes.byref(callbacks), 0, 0)
        assert component is None
        assert len(messages) == 1 and messages[0][0] == "bad" and expected in messages[0][2], messages
        fmu.freeLibrary()


def test_a_profile_in_the_resources_of_a_folder_with_spaces(tmp_path):
    """fmuResourceLocation is a percent-encoded file URI: Road finds
    profile_file in the resources of an FMU unzipped under 'a b%c'."""
    d = tmp_path / "a b%c"
    with zipfile.ZipFile(fmu_path("Road", 2)) as z:
        z.extractall(d)
    (d / "resources").mkdir()
    x = np.arange(0.0, 120.0 + 1e-9, 0.05)
    y = 2e-3 * np.sin(2 * np.pi * x / 6.3)
    np.savetxt(d / "resources" / "profile.csv", np.column_stack([x, y]), delimiter=",",
               header="x,y", comments="")
    md = read_model_description(fmu_path("Road", 2))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(d), modelIdentifier="Road", instanceName="r")
    fmu.instantiate(callbacks=logger_into([]))
    fmu.setString([vr["profile_file"]], ["profile.csv"])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["x_1"], vr["x_2"]], [50.0, 45.25])
    y1, y2 = fmu.getReal([vr["y_1"], vr["y_2"]])
    fmu.terminate()
    fmu.freeInstance()
    # The profile as read (the tyre-patch average of the file's sine).
    assert abs(y1 - np.interp(50.0, x, y)) < 2e-5 and abs(y1) > 1e-4
    assert abs(y2 - np.interp(45.25, x, y)) < 2e-5
