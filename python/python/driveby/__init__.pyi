"""Type stubs of the driveby module (the compiled driveby._driveby)."""
from os import PathLike
from typing import Any, Literal, Mapping, TypedDict

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

class DrivebyError(ValueError):
    """A pass, profile, option or vehicle the core refuses; the message is the CLI's."""

class Estimate(TypedDict):
    x: Array
    y: Array
    y_std: Array
    y_hp: Array
    y_1: Array
    y_2: Array
    summary: dict[str, Any]

def estimate(
    time: ArrayLike,
    acc_s: ArrayLike,
    pitch_rate: ArrayLike,
    speed: ArrayLike | None = None,
    vehicle: Literal["road", "track"] = "road",
    method: Literal["kalman", "direct", "damped"] = "kalman",
    noise_acc: float | None = None,
    noise_pitch_rate: float | None = None,
    vehicle_params: Mapping[str, float] | str | PathLike[str] | None = None,
    *,
    position: ArrayLike | None = None,
    x_start: float = 0.0,
    grid: float | None = None,
    moving_start: bool = False,
    start: Literal["rest", "moving", "stationary", "detect"] | None = None,
    sensor_offset: float = 0.0,
    with_std: bool = True,
    per_wheel: bool = False,
    name: str = "pass",
) -> Estimate:
    """The profile of a recorded pass on a uniform grid, as `driveby estimate` gives it.

    time (s), acc_s (m/s²), pitch_rate (rad/s) and speed (m/s, positions
    integrated from x_start) or position (the front axle's, m; wins when both
    are given), float64 arrays of one length, at least 8 uniform samples.
    Noise is estimated from the data when not given. Returns x, y, y_hp (y
    without its waves over 100 m and its vertical curve: what accelerations
    observe), y_std
    (NaN for the direct methods, and with with_std=False, which makes the
    joint road smoother 10-20x cheaper at constant speed), y_1 (= y), y_2
    (the rear axle's profile at the same x, NaN where it did not pass; on a
    road, and on a track by default, the one profile under both axles) and
    the CLI's JSON summary. On a track, per_wheel=True gives each wheel's own
    loaded profile (the per-axle smoother, `--per-wheel`): the better input
    to the stiffness separation on rough lines at constant speed; it does
    not hold through braking and stops. start is the Kalman smoothers'
    entry prior (`--start`): None gives "detect", right for passes from a
    standstill and cut out of rides alike (the per-wheel smoother takes it
    as "rest"); moving_start=True is start="moving".
    sensor_offset (m, `--sensor-offset`) is where the accelerometer sits,
    from the centre of gravity towards the front axle.
    """

def estimate_file(
    path: str | PathLike[str],
    vehicle: Literal["road", "track", "coach"] = "road",
    method: Literal["kalman", "direct", "damped"] = "kalman",
    noise_acc: float | None = None,
    noise_pitch_rate: float | None = None,
    vehicle_params: Mapping[str, float] | str | PathLike[str] | None = None,
    *,
    x_start: float = 0.0,
    grid: float | None = None,
    moving_start: bool = False,
    start: Literal["rest", "moving", "stationary", "detect"] | None = None,
    sensor_offset: float = 0.0,
    with_std: bool = True,
    per_wheel: bool = False,
) -> Estimate:
    """`driveby estimate PATH` without the files: the pass CSV read by the CLI's
    reader (same checks, messages by file and line), then estimate's dict.
    With vehicle="coach" the file's coach sensor columns are used
    (summary["vehicle"] says which), and vehicle_params is a vehicle file's
    path in place of the coach's preset."""

def condition(
    x: ArrayLike,
    y: ArrayLike,
    kind: Literal["road", "rail"] = "road",
    section: float | None = None,
    *,
    alert_sd_d1: float | None = None,
    alert_max_d1: float | None = None,
) -> dict[str, Any]:
    """The condition report of a profile per section, as `driveby condition` gives it.

    Road (default sections 100 m): start, end, iri (m/km), gd_n0 (m³) arrays
    and iso_class (list of "A".."H"). Rail (200 m): start, end, sd_d1, sd_d2,
    max_d1, x_max_d1 arrays (m) and alert_sd_d1, alert_max_d1 (lists of bool).
    """

class SimulatedPass(TypedDict):
    time: Array
    acc_s: Array
    pitch_rate: Array
    speed: Array
    position: Array
    y_1_true: Array
    y_2_true: Array

def simulate_pass(
    length: float = 100.0,
    speed: float = 20.0,
    dt: float = 1e-3,
    *,
    noise_acc: float = 0.01,
    noise_pitch_rate: float = 1e-4,
    bias_acc: float = 0.0,
    bias_pitch_rate: float = 0.0,
    gd_n0: float = 8e-6,
    seed: int = 1,
    truth_substeps: int = 20,
    vehicle_params: Mapping[str, float] | str | PathLike[str] | None = None,
    x_start: float | None = None,
) -> SimulatedPass:
    """A recorded pass made by the field case: the road half-car over an ISO 8608
    road (gd_n0, seed) at truth_substeps internal steps per sensor period dt, a
    constant speed, sensors with white noise and constant biases."""
