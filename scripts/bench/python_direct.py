"""What a Python user would write instead: the paper's direct method as a
plain NumPy loop, and fmpy driving the ProfileEstimator FMU, both on the
road case's 'measured' signals (a driveby road.csv). Prints one JSON line.

    python benchmarks/python_direct.py out/road.csv target/fmu/ProfileEstimator.fmu
"""
import json
import sys
import time

import numpy as np
from fmpy import read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy import extract

# Table 1, road column.
ms, Is, mu1, mu2 = 16200.0, 93457.0, 700.0, 1100.0
Ks1, Ks2, Cs1, Cs2, Kt1, Kt2, D1, D2 = 4e5, 1e6, 1e4, 2e4, 1.75e6, 3.5e6, 2.375, 2.375


def matrices():
    def pattern(s1, s2):
        c = D1 * s1 - D2 * s2
        return np.array([[s1 + s2, c, -s1, -s2], [c, D1**2 * s1 + D2**2 * s2, -D1 * s1, D2 * s2],
                         [-s1, -D1 * s1, s1, 0], [-s2, D2 * s2, 0, s2]])
    K = pattern(Ks1, Ks2)
    K[2, 2] += Kt1
    K[3, 3] += Kt2
    return np.diag([ms, Is, mu1, mu2]), pattern(Cs1, Cs2), K


def direct(acc, rate, dt, y0, gamma=0.5):
    """Eqs 9-23, one sample at a time, as in the paper (NumPy arrays)."""
    M, C, K = matrices()
    beta = 0.25 * (0.5 + gamma) ** 2
    a0, a1, a2 = 1 / (beta * dt**2), gamma / (beta * dt), 1 / (beta * dt)
    a3, a4, a5 = 1 / (2 * beta) - 1, gamma / beta - 1, dt / 2 * (gamma / beta - 2)
    a6, a7 = (1 - gamma) * dt, gamma * dt
    L = D1 + D2
    u = np.linalg.solve(K, np.array([0, 0, Kt1 * y0[0], Kt2 * y0[1]]))
    v, a = np.zeros(4), np.zeros(4)
    out = np.zeros((len(acc), 2))
    out[0] = y0
    for k in range(1, len(acc)):
        un, vn, an = u.copy(), v.copy(), a.copy()
        an[0] = acc[k]
        un[0] = (acc[k] + a2 * v[0] + a3 * a[0]) / a0 + u[0]
        vn[0] = v[0] + a6 * a[0] + a7 * acc[k]
        vn[1] = rate[k]
        un[1] = (rate[k] + a4 * v[1] + a5 * a[1]) / a1 + u[1]
        an[1] = a0 * (un[1] - u[1]) - a2 * v[1] - a3 * a[1]
        un[2] = (D2 * ms * an[0] + Is * an[1] + L * Cs1 * (vn[0] + D1 * vn[1]) + L * Ks1 * (un[0] + D1 * un[1])
                 + L * Cs1 * (a1 * u[2] + a4 * v[2] + a5 * a[2])) / (L * (Ks1 + a1 * Cs1))
        un[3] = (D1 * ms * an[0] - Is * an[1] + L * Cs2 * (vn[0] - D2 * vn[1]) + L * Ks2 * (un[0] - D2 * un[1])
                 + L * Cs2 * (a1 * u[3] + a4 * v[3] + a5 * a[3])) / (L * (Ks2 + a1 * Cs2))
        for i in (2, 3):
            an[i] = a0 * (un[i] - u[i]) - a2 * v[i] - a3 * a[i]
            vn[i] = v[i] + a6 * a[i] + a7 * an[i]
        f = M @ an + C @ vn + K @ un
        out[k] = (f[2] / Kt1, f[3] / Kt2)
        u, v, a = un, vn, an
    return out


def fmpy_estimator(fmu, acc, rate, dt, y0):
    md = read_model_description(fmu)
    slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="ProfileEstimator",
                      instanceName="est")
    slave.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    names = ["I_s", "D_1", "D_2", "y_1_start", "y_2_start"]
    slave.setFloat64([vr[n] for n in names], [Is, D1, D2, y0[0], y0[1]])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    ins, outs = [vr["acc_s"], vr["pitch_rate"]], [vr["y_1"], vr["y_2"]]
    out = np.zeros((len(acc), 2))
    out[0] = y0
    start = time.perf_counter()
    for k in range(1, len(acc)):
        slave.doStep((k - 1) * dt, dt)
        slave.setFloat64(ins, [acc[k], rate[k]])
        out[k] = slave.getFloat64(outs)
    wall = time.perf_counter() - start
    slave.terminate()
    slave.freeInstance()
    return out, wall


def main():
    csv, fmu = sys.argv[1], sys.argv[2]
    d = np.genfromtxt(csv, delimiter=",", names=True)
    t, acc, rate = d["t"], d["acc_s"], d["pitch_rate"]
    truth = np.column_stack([d["y_1_true"], d["y_2_true"]])
    dt = t[1] - t[0]
    start = time.perf_counter()
    est = direct(acc, rate, dt, truth[0])
    numpy_wall = time.perf_counter() - start
    est_fmu, fmpy_wall = fmpy_estimator(fmu, acc, rate, dt, truth[0])
    n = len(acc) - 1
    print(json.dumps({
        "samples": n,
        "numpy_loop": {"us_per_sample": numpy_wall / n * 1e6, "max_error_m": float(np.abs(est - truth).max())},
        "fmpy_estimator": {"us_per_sample": fmpy_wall / n * 1e6, "max_error_m": float(np.abs(est_fmu - truth).max())},
    }))


if __name__ == "__main__":
    main()
