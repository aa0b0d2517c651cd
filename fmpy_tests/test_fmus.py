"""The FMUs through fmpy: validation, each alone, the paper's round
trips and co-simulations, and bad calls that must fail cleanly."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import NAMES, ROAD_PRESET, Unit, fmu_path, record, sci

DT = 1e-3


@pytest.mark.parametrize("name", NAMES)
def test_validate_fmu_is_clean(name):
    assert validate_fmu(fmu_path(name)) == []


def test_halfcar_alone_rests_on_its_static_wheel_loads():
    r = simulate_fmu(fmu_path("HalfCar"), stop_time=0.5, output_interval=0.01)
    w1 = 9.81 * (16200 * 0.5 + 700)
    w2 = 9.81 * (16200 * 0.5 + 1100)
    assert np.max(np.abs(r["F_1"] - w1)) < 1e-9
    assert np.max(np.abs(r["F_2"] - w2)) < 1e-9
    assert np.allclose(r["x_1"], 20.0 * r["time"], atol=1e-12)
    assert np.allclose(r["x_2"], 20.0 * r["time"] - 8.26, atol=1e-12)


def test_track_alone_matches_winkler_under_a_static_load():
    r = simulate_fmu(
        fmu_path("Track"), stop_time=0.2, output_interval=0.01,
        start_values={"x_1": 70.2, "F_1": 86300.0, "x_2": 30.0, "F_2": 0.0},
    )
    kf = 7e7 / 0.6
    beta = (kf / (4 * 6.4155e6)) ** 0.25
    winkler = 86300.0 * beta / (2 * kf)
    assert np.max(np.abs(-r["w_1"] / winkler - 1)) < 0.03
    assert np.ptp(r["w_1"]) < 1e-12  # released in equilibrium, it stays there
    assert np.max(np.abs(r["w_2"])) < 1e-9  # 40 m away: nothing


def test_road_alone_is_reproducible_and_class_a():
    a = simulate_fmu(fmu_path("Road"), stop_time=0.1, output_interval=0.01, start_values={"x_1": 50.0, "x_2": 45.25})
    b = simulate_fmu(fmu_path("Road"), stop_time=0.1, output_interval=0.01, start_values={"x_1": 50.0, "x_2": 45.25})
    c = simulate_fmu(fmu_path("Road"), stop_time=0.1, output_interval=0.01,
                     start_values={"x_1": 50.0, "x_2": 45.25, "seed": 7})
    assert np.array_equal(a["y_1"], b["y_1"])
    assert a["y_1"][0] != c["y_1"][0]
    assert 0 < abs(a["y_1"][0]) < 0.03


def test_estimator_alone_holds_its_initial_profile():
    r = simulate_fmu(
        fmu_path("ProfileEstimator"), stop_time=0.2, output_interval=0.01,
        start_values={"y_1_start": 1e-3, "y_2_start": -2e-3},
    )
    assert np.max(np.abs(r["y_1"] - 1e-3)) < 1e-15
    assert np.max(np.abs(r["y_2"] + 2e-3)) < 1e-15


def road_round_trip(version=3, n=5000):
    """Road -> HalfCar -> ProfileEstimator at every communication point, through
    the FMI 3 or the FMI 2 variants; rows of x_1, the road under the axles and
    the estimate."""
    x0 = 4.75 + 1.0
    road, car, est = (Unit(n_, version=version) for n_ in ("Road", "HalfCar", "ProfileEstimator"))
    car.init(x_start=x0, **ROAD_PRESET)
    road.init()
    x1, x2 = car.get("x_1", "x_2")
    road.set(x_1=x1, x_2=x2)
    y = road.get("y_1", "y_2")
    car.set(y_1=y[0], y_2=y[1])
    est.init(x_start=x0, y_1_start=y[0], y_2_start=y[1], **ROAD_PRESET)
    for u in (road, car, est):
        u.fmu.exitInitializationMode()
    rows = []
    for k in range(1, n + 1):
        for u in (road, car, est):
            u.fmu.doStep((k - 1) * DT, DT)
        x1, x2 = car.get("x_1", "x_2")
        road.set(x_1=x1, x_2=x2)
        y = road.get("y_1", "y_2")
        car.set(y_1=y[0], y_2=y[1])
        acc, rate = car.get("acc_s", "pitch_rate")
        est.set(acc_s=acc, pitch_rate=rate)
        rows.append((x1, *y, *est.get("y_1", "y_2")))
    for u in (road, car, est):
        u.free()
    return np.array(rows)


def test_road_round_trip_halfcar_to_estimator():
    rows = road_round_trip()
    err = np.max(np.abs(rows[:, 3:5] - rows[:, 1:3]))
    assert math.isclose(rows[-1, 0], 4.75 + 1.0 + 100.0, abs_tol=1e-9)
    assert 1e-3 < math.sqrt(np.mean(rows[:, 1] ** 2)) < 1e-2
    print(f"road round trip through fmpy: max error {err:.3e} m")
    record("roundtrip_fmpy", sci(err))
    assert err <= 4e-10


def cosimulate_track(loss=0.0, coupling="iterate", estimate=True, steps=4500, geometry_class=0,
                     version=3):
    """HalfCar <-> Track at every communication point (FMI 3, or the FMI 2
    variants); returns arrays."""
    car, track = Unit("HalfCar", version=version), Unit("Track", version=version)
    car.init(x_start=20.0)
    if geometry_class:
        track.set_int32(geometry_class=geometry_class)
    track.init(damage_loss=loss)

    def couple():
        x1, x2 = car.get("x_1", "x_2")
        f = car.get("F_1", "F_2")
        w_old, passes = None, 0
        while True:
            track.set(x_1=x1, x_2=x2, F_1=f[0], F_2=f[1])
            w = track.get("w_1", "w_2")
            car.set(y_1=w[0], y_2=w[1])
            f = car.get("F_1", "F_2")
            passes += 1
            done = w_old is not None and max(abs(w[0] - w_old[0]), abs(w[1] - w_old[1])) <= 1e-16
            if coupling == "gauss-seidel" or done or passes == 50:
                return (x1, x2), w, passes
            w_old = w

    x, w, passes = couple()
    est = None
    if estimate:
        est = Unit("ProfileEstimator", version=version)
        est.init(x_start=20.0, y_1_start=w[0], y_2_start=w[1])
        est.fmu.exitInitializationMode()
    car.fmu.exitInitializationMode()
    track.fmu.exitInitializationMode()
    rows = [(*x, *w, *(w if estimate else (0, 0)), passes)]
    for k in range(1, steps + 1):
        units = (car, track) + ((est,) if est else ())
        for u in units:
            u.fmu.doStep((k - 1) * DT, DT)
        x, w, passes = couple()
        e = (0.0, 0.0)
        if est:
            est.set(acc_s=car.get("acc_s"), pitch_rate=car.get("pitch_rate"))
            e = est.get("y_1", "y_2")
        rows.append((*x, *w, *e, passes))
    for u in (car, track) + ((est,) if est else ()):
        u.free()
    return np.array(rows)  # x_1, x_2, w_1, w_2, y_1, y_2, passes


@pytest.fixture(scope="module")
def healthy():
    return cosimulate_track(0.0)


def test_iterated_cosimulation_matches_the_monolithic_solver(healthy, monolithic):
    ref = monolithic(0.0)
    err = max(np.max(np.abs(healthy[:, 2] - ref["w_1"])), np.max(np.abs(healthy[:, 3] - ref["w_2"])))
    print(f"iterated coupling vs monolithic: max |w| error {err:.3e} m, "
          f"passes per point: mean {healthy[:, 6].mean():.2f}, max {healthy[:, 6].max():.0f}")
    record("iterate_fmpy", sci(err))
    record("iterate_fmpy_passes", f"{healthy[:, 6].mean():.1f} passes per point (max {healthy[:, 6].max():.0f})")
    assert abs(ref["w_1"][0] + 0.54e-3) < 0.02e-3
    assert err <= 1e-15
    assert healthy[:, 6].max() < 50


def test_rail_geometry_through_the_fmus_matches_the_monolithic_solver(monolithic):
    # FRA class 6: the wheels ride the rail's geometry plus its deflection.
    run = cosimulate_track(0.0, geometry_class=6)
    ref = monolithic(0.0, 6)
    err = max(np.max(np.abs(run[:, 2] - ref["w_1"])), np.max(np.abs(run[:, 3] - ref["w_2"])))
    est = max(np.max(np.abs(run[:, 4] - run[:, 2])), np.max(np.abs(run[:, 5] - run[:, 3])))
    flat = monolithic(0.0)
    print(f"FRA class 6 geometry through the FMUs: rail top vs monolithic {err:.2e} m, "
          f"estimate vs rail top {est:.2e} m; the geometry moves the rail top by "
          f"{np.max(np.abs(ref['w_1'] - flat['w_1'])):.2e} m")
    record("geometry_fmpy", sci(err))
    record("geometry_fmpy_estimate", sci(est))
    assert np.max(np.abs(ref["w_1"] - flat["w_1"])) > 1e-3
    # Measured 1.4e-14 m and 3.1e-10 m (the inverse's round-off, which grows
    # with the profile's content, as on the road).
    assert err <= 3e-14
    assert est <= 6e-10


def test_a_measured_rail_geometry_from_a_csv_file(tmp_path):
    # The rail top is the free rail's deflection plus the file's geometry,
    # read by the same linear interpolation, whatever the loads.
    x = np.arange(0.0, 140.0 + 1e-9, 0.02)
    y = 1e-3 * np.sin(2 * np.pi * x / 9.7) + 4e-4 * np.cos(2 * np.pi * x / 3.1)
    path = tmp_path / "geometry.csv"
    np.savetxt(path, np.column_stack([x, y]), delimiter=",", header="x,y", comments="")
    runs = {}
    for name, file in (("measured", str(path)), ("flat", "")):
        t = Unit("Track", instance_name=name)
        t.fmu.setString([t.vr["geometry_file"]], [file])
        t.init()
        rows = []
        for k in range(200):
            x1 = 30.0 + 0.37 * k
            t.set(x_1=x1, x_2=x1 - 8.26, F_1=8.6e4, F_2=9.0e4)
            rows.append((x1, *t.get("w_1", "w_2", "r_1", "r_2")))
            if k == 0:
                t.fmu.exitInitializationMode()
            t.fmu.doStep(k * DT, DT)
        t.free()
        runs[name] = np.array(rows)
    m, f = runs["measured"], runs["flat"]
    read = np.max(np.abs(m[:, 3] - np.interp(m[:, 0], x, y)))
    added = np.max(np.abs((m[:, 1] - m[:, 3]) - f[:, 1]))
    print(f"geometry_file: r_1 vs the file {read:.2e} m; rail top less geometry vs the flat rail {added:.2e} m")
    record("geometry_file", sci(max(read, added)))
    assert np.max(np.abs(f[:, 3])) == 0.0
    # Measured 1.2e-17 m and 1.1e-19 m: round-off.
    assert read <= 3e-17
    assert added <= 3e-19

    messages = []
    bad = Unit("Track", instance_name="missing", messages=messages)
    bad.fmu.setString([bad.vr["geometry_file"]], [str(tmp_path / "nowhere.csv")])
    with pytest.raises(Exception):
        bad.init()
        bad.fmu.exitInitializationMode()
    errors = [m for m in messages if "geometry_file" in m[2]]
    assert len(errors) == 1, messages
    bad.fmu.freeInstance()


def test_estimator_recovers_the_loaded_track_profile(healthy):
    err = max(np.max(np.abs(healthy[:, 4] - healthy[:, 2])), np.max(np.abs(healthy[:, 5] - healthy[:, 3])))
    print(f"track: estimated vs rail displacement under the wheels: {err:.3e} m")
    record("estimator_track_fmpy", sci(err))
    assert err <= 4e-13


def test_gauss_seidel_error_is_reported(monolithic):
    gs = cosimulate_track(0.0, coupling="gauss-seidel", estimate=False)
    ref = monolithic(0.0)
    err = max(np.max(np.abs(gs[:, 2] - ref["w_1"])), np.max(np.abs(gs[:, 3] - ref["w_2"])))
    print(f"one-pass Gauss-Seidel vs monolithic: max |w| error {err:.3e} m")
    record("gauss_seidel_fmpy", sci(err))
    # One pass per point is a real approximation: visibly off, yet bounded.
    assert 1e-12 < err < 1e-5


def test_damage_zone_is_found_through_the_fmus(healthy):
    damaged = cosimulate_track(0.5)
    for axle in (0, 1):
        x = damaged[:, axle]
        diff = damaged[:, 4 + axle] - healthy[:, 4 + axle]
        peak = diff.min()
        inside = x[diff < 0.5 * peak]
        print(f"axle {axle + 1}: zone {inside.min():.2f}-{inside.max():.2f} m, peak {peak * 1e3:.3f} mm")
        record(f"damage_fmpy_zone_{axle + 1}", f"{inside.min():.2f}–{inside.max():.2f} m")
        record(f"damage_fmpy_peak_{axle + 1}", f"{peak * 1e3:.3f}")
        assert -0.45e-3 <= peak <= -0.3e-3
        assert 59.4 <= inside.min() <= 60.6 and 64.4 <= inside.max() <= 65.6


def expect_error(call, unit):
    before = len(unit.messages)
    with pytest.raises(FMICallException):
        call()
    new = unit.messages[before:]
    assert len(new) == 1 and new[0][0] == 3 and new[0][1] == "logStatusError", new
    return new[0][2]


def test_wrong_token_is_refused():
    messages = []
    with pytest.raises(Exception, match="Failed to instantiate"):
        Unit("HalfCar", token="{00000000-0000-0000-0000-000000000000}", messages=messages)
    assert any("instantiationToken" in m for _, _, m in messages)


def test_bad_calls_fail_cleanly_and_the_instance_lives_on():
    car = Unit("HalfCar")
    msg = expect_error(lambda: car.fmu.doStep(0.0, DT), car)
    assert "Instantiated" in msg
    car.init()
    car.fmu.exitInitializationMode()
    assert "communicationStepSize" in expect_error(lambda: car.fmu.doStep(0.0, -DT), car)
    assert "currentCommunicationPoint" in expect_error(lambda: car.fmu.doStep(0.5, DT), car)
    assert "unknown value reference" in expect_error(lambda: car.fmu.getFloat64([9999]), car)
    assert "Step Mode" in expect_error(lambda: car.set(m_s=1000.0), car)
    assert car.get("m_s") == 16200.0
    assert "not finite" in expect_error(lambda: car.set(y_1=float("nan")), car)
    assert "output" in expect_error(lambda: car.set(acc_s=1.0), car)
    # The next legal calls still work and give numbers.
    car.set(y_1=1e-3, y_2=0.0)
    car.fmu.doStep(0.0, DT)
    assert math.isfinite(car.get("acc_s"))
    car.free()


def test_bad_parameters_are_refused_at_the_setter():
    track = Unit("Track")
    assert "damage_loss" in expect_error(lambda: track.set(damage_loss=1.5), track)
    track.init()
    assert "outside the rail" in expect_error(lambda: (track.set(x_1=150.0), track.get("w_1")), track)
    track.set(x_1=10.0)
    assert track.get("w_1") == 0.0
    car = Unit("HalfCar")
    assert "m_s" in expect_error(lambda: car.set(m_s=-1.0), car)


def test_two_instances_do_not_disturb_each_other():
    def drive(unit, amplitude, steps=200):
        out = []
        for k in range(1, steps + 1):
            unit.fmu.doStep((k - 1) * DT, DT)
            unit.set(y_1=amplitude * math.sin(0.05 * k), y_2=0.0)
            out.append(unit.get("acc_s"))
        return out

    alone = Unit("HalfCar", "alone")
    alone.init()
    alone.fmu.exitInitializationMode()
    ref = drive(alone, 1e-3)
    a, b = Unit("HalfCar", "a"), Unit("HalfCar", "b")
    for u in (a, b):
        u.init()
        u.fmu.exitInitializationMode()
    got_a, got_b = [], []
    for k in range(1, 201):
        for u, amp, out in ((a, 1e-3, got_a), (b, 5e-3, got_b)):
            u.fmu.doStep((k - 1) * DT, DT)
            u.set(y_1=amp * math.sin(0.05 * k), y_2=0.0)
            out.append(u.get("acc_s"))
    assert got_a == ref
    assert np.allclose(np.array(got_b), 5 * np.array(ref), rtol=1e-9, atol=1e-15)
