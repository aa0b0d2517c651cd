"""`driveby calibrate` writes vehicle.toml in the Table 1 names: the HalfCar
FMU takes it as its parameters, as it is (tomllib + fmpy start values)."""
import os
import subprocess
import tomllib

import fmpy
import numpy as np

from conftest import TOP, fmu_path

DRIVEBY = os.path.join(TOP, "target", "release", "driveby")


def test_halfcar_takes_a_calibrated_vehicle_file(tmp_path):
    run = lambda *a: subprocess.run([DRIVEBY, *a, "--quiet"], capture_output=True, text=True)
    r = run("field", "--add-noise-acc", "0.01", "--add-noise-pitch-rate", "1e-4", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    p = np.genfromtxt(tmp_path / "field.pass.csv", delimiter=",", names=True)
    # The survey: the true profile under the front axle; the pass from where
    # the rear axle is on it.
    survey = tmp_path / "survey.csv"
    np.savetxt(survey, np.column_stack([p["position"], p["y_1_true"]]), delimiter=",",
               header="x,y", comments="")
    keep = p["position"] >= p["position"][0] + 4.75 + 0.1
    cut = tmp_path / "cut.csv"
    np.savetxt(cut, np.column_stack([p[n][keep] for n in ("time", "acc_s", "pitch_rate", "position")]),
               delimiter=",", header="time,acc_s,pitch_rate,position", comments="")
    r = run("calibrate", str(cut), "--known-profile", str(survey), "--out", str(tmp_path / "cal"))
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "cal" / "vehicle.toml", "rb") as f:
        vehicle = tomllib.load(f)
    assert len(vehicle) == 12
    md = fmpy.read_model_description(fmu_path("HalfCar"))
    parameters = {v.name for v in md.modelVariables if v.causality == "parameter"}
    assert set(vehicle) <= parameters, set(vehicle) - parameters
    # The field car is Table 1's: the calibration finds it (m_s held).
    assert abs(vehicle["K_t1"] / 1.75e6 - 1) < 0.01, vehicle
    result = fmpy.simulate_fmu(fmu_path("HalfCar"), start_values=vehicle, stop_time=0.01,
                               output_interval=1e-3, output=["acc_s"])
    assert len(result) == 11
