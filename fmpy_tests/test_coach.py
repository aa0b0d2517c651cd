"""The Coach FMU through fmpy, FMI 3 and FMI 2, against a formulation of
its own written here: the coach's matrices from its bodies and springs by
hand, stepped by textbook total-displacement Newmark (average
acceleration), which shares no code with the FMU's incremental step on the
core's assembled matrices."""
import os
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMU_DIR, TOP, Unit, fmu_path, record, sci
from test_masters import run_ecos

DT = 1e-3
EPS = np.finfo(float).eps
# The Manchester Benchmark coach (Iwnicki 1998), both sides lumped.
M_BODY, I_BODY, M_BOGIE, I_BOGIE, M_WHEELSET = 32000.0, 1.97e6, 2615.0, 1476.0, 1813.0
K1, C1, K2, C2 = 2.4e6, 8e3, 8.6e5, 4e4
BOGIE_HALF, AXLE_HALF = 9.5, 1.28
SENSORS = ["acc_s", "pitch_rate", "acc_bogie_1", "pitch_rate_bogie_1", "acc_bogie_2",
           "pitch_rate_bogie_2", "acc_axle_1", "acc_axle_2", "acc_axle_3", "acc_axle_4"]


def coach(k_contact):
    """M, C, K, the wheels' input and the sensors' rows (on a and on v), in
    the DOFs z_b, θ_b, z_g1, θ_g1, z_g2, θ_g2, z_w1 … z_w4."""
    n = 10
    m = np.diag([M_BODY, I_BODY, M_BOGIE, I_BOGIE, M_BOGIE, I_BOGIE] + [M_WHEELSET] * 4)
    c, k = np.zeros((n, n)), np.zeros((n, n))

    def spring(row, stiffness, damping):
        k[:] += stiffness * np.outer(row, row)
        c[:] += damping * np.outer(row, row)

    for g, xb in enumerate([BOGIE_HALF, -BOGIE_HALF]):
        zg, tg = 2 + 2 * g, 3 + 2 * g
        # Secondary: the body's point over the bogie centre, against the bogie.
        row = np.zeros(n)
        row[0], row[1], row[zg] = 1.0, xb, -1.0
        spring(row, K2, C2)
        for a, offset in enumerate([AXLE_HALF, -AXLE_HALF]):
            w = 6 + 2 * g + a
            row = np.zeros(n)
            row[zg], row[tg], row[w] = 1.0, offset, -1.0
            spring(row, K1, C1)
            k[w, w] += k_contact
    kw = np.zeros((n, 4))
    for i in range(4):
        kw[6 + i, i] = k_contact
    acc_rows = {"acc_s": 0, "acc_bogie_1": 2, "acc_bogie_2": 4,
                "acc_axle_1": 6, "acc_axle_2": 7, "acc_axle_3": 8, "acc_axle_4": 9}
    rate_rows = {"pitch_rate": 1, "pitch_rate_bogie_1": 3, "pitch_rate_bogie_2": 5}
    return m, c, k, kw, acc_rows, rate_rows


def surface(x):
    """A rail of three waves (8, 21 and 47 m) and a dip, m."""
    return (1e-3 * np.sin(2 * np.pi * x / 21.0) + 4e-4 * np.sin(2 * np.pi * x / 8.0 + 0.3)
            + 2e-3 * np.sin(2 * np.pi * x / 47.0 + 1.1) - 1.5e-3 * np.exp(-((x - 300.0) / 3.0) ** 2))


def newmark(k_contact, positions):
    """The coach's readings at each row of `positions` (steps × 4 wheel
    positions), from static equilibrium on the first row's surface; the
    last state's displacements and the largest of any."""
    m, c, k, kw, acc_rows, rate_rows = coach(k_contact)
    gamma, beta = 0.5, 0.25
    u = np.linalg.solve(k, kw @ surface(positions[0]))
    v, a = np.zeros(10), np.zeros(10)
    lhs = np.linalg.inv(m + gamma * DT * c + beta * DT * DT * k)
    out = np.zeros((len(positions), len(SENSORS)))
    u_max = 0.0
    for step, x in enumerate(positions):
        if step > 0:
            up = u + DT * v + (0.5 - beta) * DT * DT * a
            vp = v + (1 - gamma) * DT * a
            a = lhs @ (kw @ surface(x) - c @ vp - k @ up)
            u, v = up + beta * DT * DT * a, vp + gamma * DT * a
        u_max = max(u_max, np.max(np.abs(u)))
        for j, name in enumerate(SENSORS):
            out[step, j] = a[acc_rows[name]] if name in acc_rows else v[rate_rows[name]]
    return out, u, u_max


def test_coach_alone_rests_on_its_static_wheel_loads():
    r = simulate_fmu(fmu_path("Coach"), stop_time=0.5, output_interval=0.01,
                     start_values={"x_start": 30.0, "speed": 25.0})
    # Each wheelset's static load, on each of its two rails (rails = 2).
    w = 9.81 * (M_BODY / 4 + M_BOGIE / 2 + M_WHEELSET) / 2
    for i, behind in enumerate([0.0, 2.56, 19.0, 21.56]):
        assert np.max(np.abs(r[f"F_{i + 1}"] / w - 1)) < 1e-12
        assert np.allclose(r[f"x_{i + 1}"], 30.0 + 25.0 * r["time"] - behind, atol=1e-12)
    for name in SENSORS:
        assert np.max(np.abs(r[name])) < 1e-12, name


@pytest.mark.parametrize("version", [3, 2])
def test_coach_through_fmpy_is_its_own_formulation_to_round_off(version):
    """500 m at 25 m/s (20 000 steps): the FMU stepped by fmpy, the inputs set
    after each step as fmpy's master sets them, against `newmark`."""
    speed, x0, steps = 25.0, 30.0, 20000
    behind = np.array([0.0, 2.56, 19.0, 21.56])
    car = Unit("Coach", version=version)
    car.set_int32(rails=1)  # the wheelset's whole force
    k_contact = next(float(v.start) for v in car.md.modelVariables if v.name == "K_contact")
    car.init(x_start=x0, speed=speed)
    positions = np.array([x0 + speed * DT * k - behind for k in range(steps + 1)])
    y = surface(positions)

    def drive(k):
        car.set(y_1=y[k, 0], y_2=y[k, 1], y_3=y[k, 2], y_4=y[k, 3])

    drive(0)
    car.fmu.exitInitializationMode()
    got = np.zeros((steps + 1, len(SENSORS)))
    x_err = 0.0
    got[0] = car.get(*SENSORS)
    for k in range(1, steps + 1):
        car.fmu.doStep((k - 1) * DT, DT)
        drive(k)
        got[k] = car.get(*SENSORS)
        if k % 1000 == 0:
            x_err = max(x_err, np.max(np.abs(np.array(car.get("x_1", "x_2", "x_3", "x_4")) - positions[k])))
    forces = np.array(car.get("F_1", "F_2", "F_3", "F_4"))
    car.free()
    ref, u, u_max = newmark(k_contact, positions)
    # Round-off of two step forms: each step's acceleration carries a few ε
    # of a0 |u| (a0 = 1/(β Δt²)), a rate of a1 |u| (a1 = γ/(β Δt)); the
    # damped modes keep them from adding up over the steps.
    a0, a1 = 4.0 / DT ** 2, 2.0 / DT
    worst, relative = 0.0, 0.0
    for j, name in enumerate(SENSORS):
        scale = (a1 if name.startswith("pitch_rate") else a0) * EPS * u_max
        err = np.max(np.abs(got[:, j] - ref[:, j]))
        worst = max(worst, err / scale)
        relative = max(relative, err / np.max(np.abs(ref[:, j])))
    # The wheels' forces at the end: W + k_c (y − z_w) against the reference's u.
    w = 9.81 * (M_BODY / 4 + M_BOGIE / 2 + M_WHEELSET)
    f_ref = w + k_contact * (y[-1] - u[6:10])
    f_err = np.max(np.abs(forces - f_ref)) / (k_contact * u_max)
    print(f"Coach FMI {version} through fmpy against its own Newmark, 500 m at 25 m/s: "
          f"sensors {relative:.2e} of their max ({worst:.1f} ε a0 max|u|), "
          f"forces {f_err / EPS:.1f} ε k_c max|u|, positions {x_err:.1e} m")
    record(f"coach_fmpy_fmi{version}", sci(relative))
    # Measured (FMI 3 and 2): 5.3 ε a0 max|u| (5.7e-12 of the sensors' max).
    assert worst <= 64, worst
    assert f_err <= 64 * EPS, f_err
    assert x_err <= 64 * EPS * positions[-1, 0]


WHEELS = range(1, 5)
MAP = [f"{i}{j}" for i in WHEELS for j in WHEELS]


def couple(car, track):
    """One exchange at a communication point: the positions to the track,
    then each unit's values and map to the other; both solve the same
    4-contact problem from them."""
    x = car.get(*[f"x_{i}" for i in WHEELS])
    track.set(**{f"x_{i}": x[i - 1] for i in WHEELS})
    tw = track.get(*[f"w_{i}" for i in WHEELS], *[f"dw_dF_{m}" for m in MAP],
                   *[f"F_{i}_ref" for i in WHEELS])
    cf = car.get(*[f"F_{i}" for i in WHEELS], *[f"dF_dy_{m}" for m in MAP],
                 *[f"y_{i}_ref" for i in WHEELS])
    car.set(**{f"y_{i}": tw[i - 1] for i in WHEELS}, **{f"dw_dF_{m}": tw[4 + k] for k, m in enumerate(MAP)},
            **{f"F_{i}_ref": tw[20 + i - 1] for i in WHEELS})
    track.set(**{f"F_{i}": cf[i - 1] for i in WHEELS}, **{f"dF_dy_{m}": cf[4 + k] for k, m in enumerate(MAP)},
              **{f"y_{i}_ref": cf[20 + i - 1] for i in WHEELS})
    return np.array(car.get(*SENSORS)), np.array(track.get(*[f"w_{i}" for i in WHEELS]))


@pytest.fixture(scope="module")
def train(tmp_path_factory):
    """`driveby train --in-process`'s damaged pass without noise: the core's
    monolithic vehicle-track solver (DescribedTrack), not the FMUs."""
    out = tmp_path_factory.mktemp("train")
    cli = os.path.join(TOP, "target", "release", "driveby")
    subprocess.run([cli, "train", "--in-process", "--quiet", "--noise-acc", "0",
                    "--noise-pitch-rate", "0", "--out", str(out)], check=True, capture_output=True)
    return np.genfromtxt(out / "train_damaged.pass.csv", delimiter=",", names=True)


@pytest.mark.parametrize("version", [3, 2])
def test_coach_on_the_track_in_one_exchange_is_the_clis_train(version, train):
    """Coach (rails = 2) and Track (loads = 4, FRA class 6, a 50 % support
    loss at 60-65 m) through fmpy with one exchange of both maps a step:
    the coach's ten sensors and the rail top under each wheelset against
    `driveby train`'s damaged pass without noise."""
    ref = train
    car, track = Unit("Coach", version=version), Unit("Track", version=version)
    car.init(x_start=ref["position"][0], speed=20.0)
    track.set_int32(loads=4, geometry_class=6)
    track.init(damage_loss=0.5)
    sensors, w = couple(car, track)
    car.fmu.exitInitializationMode()
    track.fmu.exitInitializationMode()
    got, rail = [sensors], [w]
    for k in range(1, len(ref)):
        for u in (car, track):
            u.fmu.doStep((k - 1) * DT, DT)
        sensors, w = couple(car, track)
        got.append(sensors)
        rail.append(w)
    for u in (car, track):
        u.free()
    got, rail = np.array(got), np.array(rail)
    rail_err = max(np.max(np.abs(rail[:, i - 1] - ref[f"y_true_{i}"])) for i in WHEELS)
    scale = max(np.max(np.abs(ref[f"y_true_{i}"])) for i in WHEELS)
    expected = np.column_stack([ref[name] for name in SENSORS])
    sensor_err = sensors_within_round_off(got, expected, len(ref), scale)
    print(f"Coach <-> Track (FMI {version}, one exchange) against driveby train: "
          f"sensors {sensor_err:.2e} of their max, rail top {rail_err:.2e} m of {scale:.2e} m")
    record(f"coach_track_fmi{version}", f"sensors {sci(sensor_err)}, rail top {sci(rail_err)} m")
    # The same contact problem solved by two formulations (the units' 4×4
    # exchange, the core's condensed solve), over 4250 steps: round-off
    # (measured 2.5e-11 and 1.4e-16 m).
    assert rail_err <= round_off(len(ref), scale), rail_err


def test_ecos_runs_coach_track_ssp_as_the_clis_train(train):
    """CoachTrack.ssp (every map wired both ways) in Ecos: Ecos reads every
    output before it sets any input, and each unit solves the same contact
    from what the other published, so the exchange is exact. The sensors
    after a step are the committed state's (t_outputs) until inputs arrive."""
    names = ["coach::t_outputs"] + [f"coach::{n}" for n in SENSORS] + [f"track::w_{i}" for i in WHEELS]
    rec = run_ecos(os.path.join(FMU_DIR, "CoachTrack.ssp"), len(train) - 1, names)
    k = np.rint(rec[:, 1] / DT).astype(int)
    assert np.allclose(train["time"][k], rec[:, 1], atol=1e-9)
    expected = np.column_stack([train[name][k] for name in SENSORS])
    now = np.rint(rec[:, 0] / DT).astype(int)
    rail_err = max(np.max(np.abs(rec[:, 12 + i - 1] - train[f"y_true_{i}"][now])) for i in WHEELS)
    scale = max(np.max(np.abs(train[f"y_true_{i}"])) for i in WHEELS)
    sensor_err = sensors_within_round_off(rec[:, 2:12], expected, len(train), scale)
    print(f"Ecos, CoachTrack.ssp against driveby train: sensors {sensor_err:.2e} of their max "
          f"(at t_outputs), rail top {rail_err:.2e} m")
    record("ecos_CoachTrack", f"sensors {sci(sensor_err)}, rail top {sci(rail_err)} m")
    assert rail_err <= round_off(len(train), scale), rail_err


def test_bridge_takes_four_loads_as_a_simply_supported_beam_does():
    """Bridge with loads = 4 in static equilibrium (initialization) under
    four given loads on a 40 m span: each load point's deflection is the
    sum of the four loads' through the beam's influence function, and the
    two reactions carry the loads."""
    deck = Unit("Bridge")
    deck.set_int32(loads=4)
    span, ei, start = 40.0, 2.55e10, 20.0
    x = [50.0, 47.44, 31.0, 28.44]
    f = [54.5e3, 56.0e3, 53.0e3, 55.5e3]
    deck.init(span_1=span, **{f"x_{i}": x[i - 1] for i in WHEELS}, **{f"F_{i}": f[i - 1] for i in WHEELS})
    w = deck.get(*[f"w_{i}" for i in WHEELS])
    r = deck.get("R_1", "R_2")
    deck.free()

    def influence(at, load):
        """Deflection at `at` under a unit load at `load`, up positive."""
        a, b = (load - start, span - (load - start))
        u = at - start
        if u > a:  # the mirror image
            u, a, b = span - u, b, a
        return -b * u * (span ** 2 - b ** 2 - u ** 2) / (6 * ei * span)

    beam = [sum(f[j] * influence(x[i], x[j]) for j in range(4)) for i in range(4)]
    err = max(abs(w[i] / beam[i] - 1) for i in range(4))
    statics = abs(sum(r) / sum(f) - 1)
    print(f"Bridge, four static loads on a 40 m span against the beam: deflections {err:.1e}, "
          f"reactions {statics:.1e}")
    record("bridge_four_loads", sci(err))
    # The Hermite elements are exact at their nodes; a load point inside an
    # element deflects as the element's cubic interpolates it (the beam's
    # own has a kink there): measured 2.1e-6.
    assert err < 5e-6, (w, beam)
    # The reactions are modal sums: round-off of 16 ε (ω_max/ω_1)², as
    # tests/bridge.rs bounds it, ω_max/ω_1 ≈ 1e4 for 40 elements a span;
    # measured 1.8e-10.
    assert statics < 16 * EPS * 1e8


def sensors_within_round_off(got, ref, steps, u_scale):
    """Each sensor's largest error against its round-off bar: a Newmark
    acceleration is a0 (Δu − …), a rate a1 (Δu − …), so their last bits
    are those of a0 |u| and a1 |u| (a0 = 1/(β Δt²), a1 = γ/(β Δt); |u| the
    largest displacement, `u_scale`), k ulps a step over the run as
    `round_off`. Returns the largest error relative to each sensor's own
    max, for the record, after asserting every sensor within its bar."""
    a0, a1 = 4.0 / DT ** 2, 2.0 / DT
    relative = 0.0
    for j, name in enumerate(SENSORS):
        err = np.max(np.abs(got[:, j] - ref[:, j]))
        bar = round_off(steps, (a1 if name.startswith("pitch_rate") else a0) * u_scale)
        assert err <= bar, (name, err, bar)
        relative = max(relative, err / np.max(np.abs(ref[:, j])))
    return relative


def round_off(steps, scale, k=32):
    """The bar of an exact exchange, as test_masters': k ulps a step over
    the run on values of size `scale` (the coupled and the reference
    solutions differ in the order of their sums)."""
    return k * steps * EPS * scale


def ride_over_the_bridge(coupling, steps=4000):
    """The coach (rails = 1: the deck carries both rails) over a 40 m span
    from 20 m on, the leading wheelset from 15 m at 20 m/s; each point closed
    by one exchange of the maps, or by Gauss-Seidel passes until the deck's
    deflections stop changing. Returns the sensors and the deck's w."""
    car, deck = Unit("Coach"), Unit("Bridge")
    car.set_int32(rails=1)
    car.init(x_start=15.0, speed=20.0)
    deck.set_int32(loads=4)
    deck.init(span_1=40.0, speed=20.0)

    def point():
        if coupling == "map":
            return couple(car, deck)
        x = car.get(*[f"x_{i}" for i in WHEELS])
        f = car.get(*[f"F_{i}" for i in WHEELS])
        w_old = None
        for _ in range(100):
            deck.set(**{f"x_{i}": x[i - 1] for i in WHEELS}, **{f"F_{i}": f[i - 1] for i in WHEELS})
            w = deck.get(*[f"w_{i}" for i in WHEELS])
            car.set(**{f"y_{i}": w[i - 1] for i in WHEELS})
            f = car.get(*[f"F_{i}" for i in WHEELS])
            if w_old is not None and max(abs(a - b) for a, b in zip(w, w_old)) <= 1e-17:
                return np.array(car.get(*SENSORS)), np.array(w)
            w_old = w
        raise AssertionError("Gauss-Seidel did not converge")

    got = [point()]
    car.fmu.exitInitializationMode()
    deck.fmu.exitInitializationMode()
    for k in range(1, steps + 1):
        for u in (car, deck):
            u.fmu.doStep((k - 1) * DT, DT)
        got.append(point())
    for u in (car, deck):
        u.free()
    return np.array([g[0] for g in got]), np.array([g[1] for g in got])


def test_coach_on_the_bridge_in_one_exchange_is_the_iterated_coupling():
    (s_map, w_map), (s_it, w_it) = ride_over_the_bridge("map"), ride_over_the_bridge("iterate")
    scale = np.max(np.abs(w_it))
    sensor_err = sensors_within_round_off(s_map, s_it, 4000, scale)
    w_err = np.max(np.abs(w_map - w_it))
    print(f"Coach over the bridge (four loads), one exchange against Gauss-Seidel to 1e-17 m: "
          f"sensors {sensor_err:.2e} of their max, deck {w_err:.2e} m of {scale:.2e} m")
    record("coach_bridge_fmpy", f"sensors {sci(sensor_err)}, deck {sci(w_err)} m")
    assert scale > 1e-3  # the deck deflects under the coach
    assert w_err <= round_off(4000, scale), w_err


def test_ecos_runs_coach_bridge_ssp_as_fmpy_does():
    """CoachBridge.ssp in Ecos against the same ride through fmpy (one
    exchange a step), the sensors at t_outputs."""
    sensors, w = ride_over_the_bridge("map")
    names = ["coach::t_outputs"] + [f"coach::{n}" for n in SENSORS] + [f"deck::w_{i}" for i in WHEELS]
    rec = run_ecos(os.path.join(FMU_DIR, "CoachBridge.ssp"), len(sensors) - 1, names)
    k = np.rint(rec[:, 1] / DT).astype(int)
    now = np.rint(rec[:, 0] / DT).astype(int)
    sensor_err = sensors_within_round_off(rec[:, 2:12], sensors[k], len(sensors), np.max(np.abs(w)))
    w_err = np.max(np.abs(rec[:, 12:16] - w[now]))
    print(f"Ecos, CoachBridge.ssp against fmpy: sensors {sensor_err:.2e} of their max, deck {w_err:.2e} m")
    record("ecos_CoachBridge", f"sensors {sci(sensor_err)}, deck {sci(w_err)} m")
    assert w_err <= round_off(len(sensors), np.max(np.abs(w))), w_err


def test_libcosim_runs_coach_track_ssp_as_the_clis_train(train):
    """The FMI 2 variants in libcosim (DNV's Open Simulation Platform) from
    fmi2/CoachTrack.ssp: its observer samples right after each step, where
    the coach's sensors belong to t_outputs (the committed state)."""
    from libcosimpy.CosimEnums import CosimExecutionState
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ssp = os.path.join(FMU_DIR, "fmi2", "CoachTrack.ssp")
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(DT * 1e9)))  # ns
    index, refs = {}, {}
    for slave in ex.slave_infos():
        name = slave.name.decode()
        index[name] = slave.index
        refs[name] = {v.name.decode(): v.reference for v in ex.slave_variables(slave.index)}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    want = [refs["coach"][n] for n in ["t_outputs", "x_1", *SENSORS]]
    rows = []
    for _ in range(len(train) - 1):
        assert ex.step()
        rows.append(observer.last_real_values(index["coach"], want))
    assert ex.status().state != CosimExecutionState.ERROR.value
    rec = np.array(rows)
    k = np.rint(rec[:, 0] / DT).astype(int)
    assert np.allclose(train["time"][k], rec[:, 0], atol=1e-9)
    expected = np.column_stack([train[name][k] for name in SENSORS])
    scale = max(np.max(np.abs(train[f"y_true_{i}"])) for i in WHEELS)
    sensor_err = sensors_within_round_off(rec[:, 2:], expected, len(train), scale)
    print(f"libcosim, CoachTrack.ssp (FMI 2) against driveby train: sensors {sensor_err:.2e} of "
          f"their max (at t_outputs), x_1 {rec[-1, 1]:.3f} m")
    record("libcosim_CoachTrack", f"sensors {sci(sensor_err)}")
    # The parameter set was applied: from 30 m at 20 m/s.
    assert abs(rec[-1, 1] - (30.0 + 20.0 * (len(train) - 1) * DT)) < 1e-9
