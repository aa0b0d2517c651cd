"""Drive-by infrastructure monitoring, the core as a Python module.

The functions run the same code as the ``driveby`` command line (compiled
Rust, the GIL released while they compute):

- :func:`estimate`: the profile of a recorded pass (``driveby estimate``);
- :func:`estimate_file`: the same on a pass CSV, read by the CLI's reader;
- :func:`condition`: the condition report of a profile (``driveby condition``);
- :func:`simulate_pass`: a pass made by the ``field`` case's truth and sensors.

Bad input raises :class:`DrivebyError` (a ``ValueError``) with the CLI's message.

>>> import driveby
>>> p = driveby.simulate_pass(length=60.0)
>>> e = driveby.estimate(p["time"], p["acc_s"], p["pitch_rate"], position=p["position"])
>>> sorted(k for k in e if k != "summary")
['x', 'y', 'y_1', 'y_2', 'y_hp', 'y_std']
"""
import numpy as _np

from . import _driveby
from ._driveby import DrivebyError, estimate_file, simulate_pass

__all__ = ["DrivebyError", "condition", "estimate", "estimate_file", "simulate_pass"]


def _floats(a):
    """Any array-like as the contiguous float64 array the core reads (None stays None)."""
    return None if a is None else _np.ascontiguousarray(a, dtype=_np.float64)


def estimate(time, acc_s, pitch_rate, speed=None, vehicle="road", method="kalman",
             noise_acc=None, noise_pitch_rate=None, vehicle_params=None, *, position=None,
             x_start=0.0, grid=None, moving_start=False, start=None, sensor_offset=0.0,
             with_std=True, per_wheel=False, name="pass"):
    """The profile of a recorded pass, as ``driveby estimate`` gives it: see the stubs."""
    return _driveby.estimate(
        _floats(time), _floats(acc_s), _floats(pitch_rate), _floats(speed), vehicle, method,
        noise_acc, noise_pitch_rate, vehicle_params, position=_floats(position),
        x_start=x_start, grid=grid, moving_start=moving_start, start=start,
        sensor_offset=sensor_offset, with_std=with_std, per_wheel=per_wheel, name=name)


def condition(x, y, kind="road", section=None, *, alert_sd_d1=None, alert_max_d1=None):
    """The condition report of a profile, as ``driveby condition`` gives it: see the stubs."""
    return _driveby.condition(_floats(x), _floats(y), kind, section,
                              alert_sd_d1=alert_sd_d1, alert_max_d1=alert_max_d1)


estimate.__doc__ = _driveby.estimate.__doc__
condition.__doc__ = _driveby.condition.__doc__
