"""ProfileEstimator in `method = kalman` through fmpy: noisy 'measurements'
of the road case, the fixed-lag outputs, and its parameter checks."""
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import ROAD_PRESET, Unit, record

DT = 1e-3
X0 = 4.75 + 1.0


def band(y, dx, lo=1.0, hi=30.0):
    """The 1-30 m band of a uniformly spaced series: the least-squares line
    removed, mirrored, ideal in the wavenumber domain (as driveby_core::band)."""
    n = len(y)
    i = np.arange(n)
    y = y - np.polyval(np.polyfit(i, y, 1), i)
    f = np.fft.fft(np.concatenate([y, y[::-1]]))
    k = np.arange(2 * n)
    nb = np.minimum(k, 2 * n - k) / (2 * n * dx)
    f[(nb < 1 / hi) | (nb > 1 / lo)] = 0
    return np.real(np.fft.ifft(f))[:n]


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def measured_road(steps, noise_acc, noise_rate, seed=1):
    """Road -> HalfCar over `steps` points; returns truth and noisy signals."""
    road, car = Unit("Road"), Unit("HalfCar")
    car.init(x_start=X0, **ROAD_PRESET)
    road.init(length=X0 + steps * DT * 20.0 + 1.0)
    rows = []
    for k in range(steps + 1):
        if k:
            for u in (road, car):
                u.fmu.doStep((k - 1) * DT, DT)
        x1, x2 = car.get("x_1", "x_2")
        road.set(x_1=x1, x_2=x2)
        y = road.get("y_1", "y_2")
        car.set(y_1=y[0], y_2=y[1])
        if k == 0:
            for u in (road, car):
                u.fmu.exitInitializationMode()
        rows.append((x1, x2, *y, *car.get("acc_s", "pitch_rate")))
    a = np.array(rows)
    rng = np.random.default_rng(seed)
    a[:, 4] += rng.normal(0.0, noise_acc, len(a))
    a[:, 5] += rng.normal(0.0, noise_rate, len(a))
    a[0, 4:] = 0.0  # the start is the known static rest
    return a  # x_1, x_2, y_1, y_2, acc_s, pitch_rate


def estimate(a, method, **params):
    est = Unit("ProfileEstimator")
    est.set_int64(method=method)
    est.init(x_start=X0, **ROAD_PRESET, **params)
    est.fmu.exitInitializationMode()
    out = [(*est.get("y_1", "y_2", "y_1_smooth", "y_2_smooth", "t_smooth"),)]
    for k in range(1, len(a)):
        est.fmu.doStep((k - 1) * DT, DT)
        est.set(acc_s=a[k, 4], pitch_rate=a[k, 5])
        out.append(est.get("y_1", "y_2", "y_1_smooth", "y_2_smooth", "t_smooth"))
    est.free()
    return np.array(out)


@pytest.fixture(scope="module")
def noisy():
    # 100 m evaluated, plus the 40 m that the 2 s lag needs after it.
    return measured_road(7000, 0.01, 1e-4)


def test_fixed_lag_kalman_recovers_a_noisy_road(noisy):
    a = noisy
    out = estimate(a, 2, noise_acc=0.01, noise_pitch_rate=1e-4, lag=2.0)
    t = np.arange(len(a)) * DT
    # t_smooth is the start until the lag has passed, then time - lag.
    assert np.all(out[:2001, 4] == 0.0)
    assert np.max(np.abs(out[2000:, 4] - (t[2000:] - 2.0))) < 1e-9
    # The smoothed value for point j arrives at j + 2000.
    smooth = out[2000:, 2:4][:5001]
    lagged, filtered = [], []
    for axle in (0, 1):
        truth = band(a[:5001, 2 + axle], 0.02)
        err = band(smooth[:, axle] - a[:5001, 2 + axle], 0.02)
        filt = band(out[:5001, axle] - a[:5001, 2 + axle], 0.02)
        ratio = rms(err) / rms(truth)
        print(f"axle {axle + 1}: fixed-lag band error {100 * ratio:.2f} %, "
              f"filter {100 * rms(filt) / rms(truth):.2f} %")
        lagged.append(100 * ratio)
        filtered.append(100 * rms(filt) / rms(truth))
        assert ratio <= 0.10
    record("fmpy_fixed_lag", f"{lagged[0]:.1f} / {lagged[1]:.1f} %")
    record("fmpy_filter", f"{filtered[0]:.0f} / {filtered[1]:.0f} %")


def fixed_lag_band_errors(a, out):
    """Band error of the 2 s fixed-lag outputs over the first 100 m, per axle, %."""
    smooth = out[2000:, 2:4][:5001]
    return [100 * rms(band(smooth[:, i] - a[:5001, 2 + i], 0.02)) / rms(band(a[:5001, 2 + i], 0.02))
            for i in (0, 1)]


def test_bias_states_absorb_a_sensor_bias(noisy):
    a = noisy.copy()
    a[1:, 4] += 0.05   # accelerometer bias, m/s2
    a[1:, 5] += 5e-4   # gyroscope bias, rad/s
    common = dict(noise_acc=0.01, noise_pitch_rate=1e-4, lag=2.0)
    plain = fixed_lag_band_errors(a, estimate(a, 2, **common))
    biased = fixed_lag_band_errors(
        a, estimate(a, 2, bias_acc_std=0.1, bias_pitch_rate_std=1e-3, **common))
    clean = fixed_lag_band_errors(noisy, estimate(noisy, 2, **common))
    print(f"fixed-lag band error with bias: no bias states {plain[0]:.1f} / {plain[1]:.1f} %, "
          f"with bias states {biased[0]:.2f} / {biased[1]:.2f} %, "
          f"unbiased data {clean[0]:.2f} / {clean[1]:.2f} %")
    # Measured 252 / 227 %, 6.6 / 3.6 %, 5.5 / 1.8 %: with the bias states
    # the stitched fixed lag is near its unbiased error (taken from each
    # newest smoother as it was: 36 / 32 %).
    record("fmpy_bias_plain", f"{plain[0]:.0f} / {plain[1]:.0f} %")
    record("fmpy_bias_states", f"{biased[0]:.0f} / {biased[1]:.0f} %")
    for i in (0, 1):
        assert plain[i] > 100
        assert biased[i] < 0.25 * plain[i] and biased[i] < (13, 7.2)[i]


def test_direct_method_fails_on_the_same_noise(noisy):
    a = noisy[:5001]
    out = estimate(a, 1, y_1_start=a[0, 2], y_2_start=a[0, 3])
    for axle in (0, 1):
        truth = band(a[:, 2 + axle], 0.02)
        err = band(out[:, axle] - a[:, 2 + axle], 0.02)
        print(f"axle {axle + 1}: direct band error {100 * rms(err) / rms(truth):.3g} %")
        assert rms(err) > 100 * rms(truth)
    # In direct mode the 'smoothed' outputs are the estimate itself, now.
    assert np.array_equal(out[:, 2:4], out[:, 0:2])
    assert np.allclose(out[:, 4], np.arange(len(a)) * DT, atol=1e-12)


def expect_error(unit, call, contains):
    before = len(unit.messages)
    with pytest.raises(FMICallException):
        call()
    new = unit.messages[before:]
    assert len(new) == 1 and new[0][1] == "logStatusError", new
    assert contains in new[0][2], new[0][2]


def test_method_and_kalman_parameters_are_checked():
    est = Unit("ProfileEstimator")
    expect_error(est, lambda: est.set_int64(method=3), "1 (direct), 2 (kalman)")
    expect_error(est, lambda: est.set(lag=-1.0), "lag")
    expect_error(est, lambda: est.set(noise_acc=0.0), "noise_acc")
    expect_error(est, lambda: est.set(prior_Gd_n0=float("inf")), "prior_Gd_n0")
    expect_error(est, lambda: est.fmu.setInt64([est.vr["lag"]], [2]), "Float64")
    est.set_int64(method=2)
    est.init()
    assert est.fmu.getInt64([est.vr["method"]]) == [2]
    est.fmu.exitInitializationMode()
    expect_error(est, lambda: est.set_int64(method=1), "Step Mode")
    est.fmu.doStep(0.0, DT)
    est.set(acc_s=0.01, pitch_rate=0.0)
    assert np.isfinite(est.get("y_1_smooth"))
    est.free()


def windowed_errors(truth, estimate, dx=0.02, window=50.0):
    """Band error (%) of `estimate` in each `window` m, a cubic removed from
    the error first (a constant sensor bias is a vertical curve)."""
    per = int(round(window / dx))
    out = []
    for w in range(len(truth) // per):
        r = slice(w * per, (w + 1) * per)
        i = np.arange(per)
        e = estimate[r] - truth[r]
        e = e - np.polyval(np.polyfit(i, e, 3), i)
        out.append(100 * rms(band(e, dx)) / rms(band(truth[r], dx)))
    return out


def test_fixed_lag_holds_along_a_kilometre():
    # 1 km evaluated (the 2 s lag's 40 m after it), noisy sensors, fed
    # sample by sample; then the same with a sensor bias and the bias states.
    a = measured_road(52000, 0.01, 1e-4, seed=3)
    n = 50001
    common = dict(noise_acc=0.01, noise_pitch_rate=1e-4, lag=2.0)
    out = estimate(a, 2, **common)
    plain = windowed_errors(a[:n, 2], out[2000:, 2][:n])
    b = a.copy()
    b[1:, 4] += 0.05
    b[1:, 5] += 5e-4
    out = estimate(b, 2, bias_acc_std=0.1, bias_pitch_rate_std=1e-3, **common)
    biased = windowed_errors(b[:n, 2], out[2000:, 2][:n])
    print("fixed lag along 1 km, axle 1, per 50 m:", [f"{w:.1f}" for w in plain])
    print("the same, biased, with the bias states:", [f"{w:.1f}" for w in biased])
    record("fmpy_stream_km", f"{min(plain):.1f}–{max(plain):.1f} %; with a bias and the bias "
                             f"states {min(biased):.1f}–{max(biased):.1f} %")
    # Every window within 2x the first.
    for w in (plain, biased):
        assert max(w) <= 2 * w[0], w


# Before the output was stitched (each point the previous one plus the rise
# in the newest smoother), y_1_smooth's band error on these 100 m passes was,
# per noise seed, 9.3 / 9.9 / 11.2 % at lag 1 s and 7.0 / 8.0 / 5.8 % at 2 s.
BEFORE_THE_STITCH = {1.0: (9.3, 9.9, 11.2), 2.0: (7.0, 8.0, 5.8)}


@pytest.mark.parametrize("lag", [1.0, 2.0])
def test_fixed_lag_on_short_passes_from_rest(lag):
    """100 m from rest (class A, 20 m/s, 0.01 m/s² and 1e-4 rad/s), three
    noise seeds: the stitched fixed-lag output is at least as good as the
    unstitched one was (the long pass: test_fixed_lag_holds_along_a_kilometre)."""
    errors = []
    for seed, before in zip((1, 2, 3), BEFORE_THE_STITCH[lag]):
        a = measured_road(5000 + int(lag * 1000) + 100, 0.01, 1e-4, seed=seed)
        out = estimate(a, 2, noise_acc=0.01, noise_pitch_rate=1e-4, lag=lag)
        # The smoothed value of point j arrives with point j + lag / DT.
        smooth = out[int(round(lag / DT)):, 2][:5001]
        error = 100 * rms(band(smooth - a[:5001, 2], 0.02)) / rms(band(a[:5001, 2], 0.02))
        errors.append(error)
        # Measured 3.9 / 4.2 / 4.5 % at lag 1 s, 4.9 / 5.2 / 5.5 % at 2 s.
        assert error <= min(before, 2 * {1.0: 4.5, 2.0: 5.5}[lag]), (seed, error, before)
    print(f"lag {lag} s, 100 m from rest, y_1_smooth band error per seed:",
          " / ".join(f"{e:.1f} %" for e in errors))
    record(f"fmpy_short_lag{int(lag)}", " / ".join(f"{e:.1f}" for e in errors) + " %")
