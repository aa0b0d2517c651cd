"""HalfCar <-> Bridge through fmpy, against the core's ride of the same car
over the same bridge with car and deck solved together each step
(examples/monolithic.rs bridge): iterated to a fixed point, and with the
interface Jacobians exchanged once per point. The road car at 20 m/s from
5.75 m, over the default 20 m span from 20 m on, 2.5 s; on flat ground,
and with a Road's heights on the deck's r inputs (set before w is read,
as the declared dependencies say)."""
import numpy as np
import pytest

from conftest import ROAD_PRESET, Unit, record, sci

DT = 1e-3
EPS = np.finfo(float).eps


def round_off(steps, scale, k=32):
    """k ulps a step over the run on values of size `scale` (as test_masters)."""
    return k * steps * EPS * scale


def ride(coupling, steps, on_road=False):
    car, deck = Unit("HalfCar"), Unit("Bridge")
    car.init(x_start=5.75, **ROAD_PRESET)
    deck.init()
    road = None
    if on_road:
        # As `monolithic bridge road`: the class A road of seed 1, 60 m.
        road = Unit("Road")
        road.init(length=60.0)

    def exchange():
        x = car.get("x_1", "x_2")
        if road is not None:
            road.set(x_1=x[0], x_2=x[1])
            r = road.get("y_1", "y_2")
            deck.set(r_1=r[0], r_2=r[1])
        f = car.get("F_1", "F_2")
        if coupling == "jacobian":
            jh = car.get("dF_dy_11", "dF_dy_12", "dF_dy_21", "dF_dy_22")
            y_ref = car.get("y_1_ref", "y_2_ref")
            deck.set(x_1=x[0], x_2=x[1], F_1=f[0], F_2=f[1], dF_dy_11=jh[0], dF_dy_12=jh[1],
                     dF_dy_21=jh[2], dF_dy_22=jh[3], y_1_ref=y_ref[0], y_2_ref=y_ref[1])
            w = deck.get("w_1", "w_2")
            jt = deck.get("dw_dF_11", "dw_dF_12", "dw_dF_21", "dw_dF_22")
            f_ref = deck.get("F_1_ref", "F_2_ref")
            car.set(y_1=w[0], y_2=w[1], dw_dF_11=jt[0], dw_dF_12=jt[1], dw_dF_21=jt[2],
                    dw_dF_22=jt[3], F_1_ref=f_ref[0], F_2_ref=f_ref[1])
            return w, 1
        w_old, passes = None, 0
        while True:
            deck.set(x_1=x[0], x_2=x[1], F_1=f[0], F_2=f[1])
            w = deck.get("w_1", "w_2")
            car.set(y_1=w[0], y_2=w[1])
            f = car.get("F_1", "F_2")
            passes += 1
            if w_old is not None and max(abs(w[0] - w_old[0]), abs(w[1] - w_old[1])) <= 1e-16:
                return w, passes
            w_old = w

    units = [u for u in (car, deck, road) if u is not None]
    w, passes = exchange()
    for u in units:
        u.fmu.exitInitializationMode()
    rows = [(*w, car.get("acc_s"), deck.get("w_mid"), passes)]
    for k in range(1, steps + 1):
        for u in units:
            u.fmu.doStep((k - 1) * DT, DT)
        w, passes = exchange()
        rows.append((*w, car.get("acc_s"), deck.get("w_mid"), passes))
    for u in units:
        u.free()
    return np.array(rows)


@pytest.mark.parametrize("coupling", ["iterate", "jacobian"])
def test_halfcar_on_the_bridge_is_the_cores_coupled_ride(coupling, monolithic):
    ref = monolithic("bridge")
    n = len(ref) - 1
    got = ride(coupling, n)
    wmax = max(np.max(np.abs(ref["w_1"])), np.max(np.abs(ref["w_2"])))
    err_w = max(np.max(np.abs(got[:, 0] - ref["w_1"])), np.max(np.abs(got[:, 1] - ref["w_2"])))
    amax = np.max(np.abs(ref["acc_s"]))
    err_acc = np.max(np.abs(got[:, 2] - ref["acc_s"])) / amax
    err_mid = np.max(np.abs(got[:, 3] - ref["w_mid"]))
    print(f"HalfCar <-> Bridge ({coupling}): w {err_w:.2e} m (of {wmax:.2e}), acc_s {err_acc:.2e} "
          f"of its max, midspan {err_mid:.2e} m; {got[:, 4].mean():.2f} passes a point")
    record(f"bridge_fmpy_{coupling}", f"w {sci(err_w)} m, acc_s {sci(err_acc)}")
    # Both solve the same linear steps: round-off, and with iteration its
    # stopping tolerance on w.
    tol = 1e-16 if coupling == "iterate" else 0.0
    assert err_w <= tol + round_off(n, wmax)
    assert err_mid <= tol + round_off(n, wmax)
    assert err_acc <= round_off(n, 1.0)
    if coupling == "jacobian":
        assert np.all(got[:, 4] == 1)


def test_halfcar_on_the_bridge_over_a_road_is_the_cores_coupled_ride(monolithic):
    """The Road's heights on the deck's r inputs: w is the road plus the
    deflection, and one Jacobian exchange is the core's ride on that road."""
    ref = monolithic("bridge road")
    n = len(ref) - 1
    got = ride("jacobian", n, on_road=True)
    wmax = max(np.max(np.abs(ref["w_1"])), np.max(np.abs(ref["w_2"])))
    err_w = max(np.max(np.abs(got[:, 0] - ref["w_1"])), np.max(np.abs(got[:, 1] - ref["w_2"])))
    err_acc = np.max(np.abs(got[:, 2] - ref["acc_s"])) / np.max(np.abs(ref["acc_s"]))
    print(f"Road -> Bridge <-> HalfCar (jacobian): w {err_w:.2e} m (of {wmax:.2e}), "
          f"acc_s {err_acc:.2e} of its max")
    record("bridge_fmpy_road", f"w {sci(err_w)} m, acc_s {sci(err_acc)}")
    # The road is millimetres where the deck deflects one: it shows.
    assert wmax > 2e-3
    assert err_w <= round_off(n, wmax)
    assert err_acc <= round_off(n, 1.0)
