"""Shared fixtures: the built FMUs and a small driver over fmpy's FMU3Slave
(or FMU2Slave, for the FMI 2 variants in FMU_DIR/fmi2)."""
import os
import shutil
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU_DIR = os.environ.get("FMU_DIR", os.path.join(TOP, "target", "fmu"))
# The FMUs, as fmus/manifest lists them.
with open(os.path.join(TOP, "fmus", "manifest")) as _manifest:
    NAMES = [line.split()[0] for line in _manifest if line.strip() and not line.startswith("#")]

# Named variants of an FMU: (FMU, Enumeration/Int64 values, Float64 values)
# set right after instantiation.
VARIANTS = {
    "ProfileEstimator:kalman": ("ProfileEstimator", {"method": 2}, {"lag": 0.05}),
}

# Table 1, road column, where it differs from the track column.
ROAD_PRESET = {"I_s": 93457.0, "D_1": 2.375, "D_2": 2.375}


def record(key, value):
    """What a test measured, for the generated tables of the README and docs/
    (scripts/tables.py); a no-op unless DRIVEBY_MEASURED names a directory."""
    folder = os.environ.get("DRIVEBY_MEASURED")
    if folder:
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, key), "w") as f:
            f.write(str(value))


def sci(x, digits=2):
    """x in scientific notation as the Rust side's measured::sci prints it (2.5e-9)."""
    mantissa, exponent = f"{x:.{digits - 1}e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def fmu_path(name, version=3):
    """The built FMU `name`: FMI 3, or (version 2) its FMI 2 variant."""
    folder = FMU_DIR if version == 3 else os.path.join(FMU_DIR, "fmi2")
    path = os.path.join(folder, name + ".fmu")
    if not os.path.exists(path):
        pytest.fail(f"{path} is missing: run ./build_fmu.sh first")
    return path


class Unit:
    """One FMU instance, addressed by variable names, through the FMI 3 API
    or (version=2) the FMI 2 variant through the FMI 2 API: the same calls
    either way, so a scenario runs unchanged on both."""

    _unzipped = {}

    def __init__(self, name, instance_name=None, token=None, messages=None, version=3):
        name, ints, floats = VARIANTS.get(name, (name, {}, {}))
        path = fmu_path(name, version)
        key = (name, version)
        if key not in Unit._unzipped:
            d = tempfile.mkdtemp(prefix=name)
            with zipfile.ZipFile(path) as z:
                z.extractall(d)
            Unit._unzipped[key] = d
        self.version = version
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = messages if messages is not None else []
        Slave = FMU3Slave if version == 3 else FMU2Slave
        self.fmu = Slave(
            guid=token or self.md.guid,
            unzipDirectory=Unit._unzipped[key],
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name or name,
        )
        if version == 3:
            self.fmu.instantiate(logMessage=self._log)
        else:
            # Kept on the instance: ctypes must not free the callback.
            self._callbacks = fmi2CallbackFunctions()
            self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log2)
            self.fmu.instantiate(callbacks=self._callbacks)
        if ints:
            self.set_int64(**ints)
        if floats:
            self.set(**floats)

    def _integers(self, values):
        names = list(values)
        vrs, ints = [self.vr[n] for n in names], [int(values[n]) for n in names]
        return vrs, ints

    def set_int32(self, **values):
        vrs, ints = self._integers(values)
        (self.fmu.setInt32 if self.version == 3 else self.fmu.setInteger)(vrs, ints)

    def set_int64(self, **values):
        """Int64 and Enumeration values (FMI 2: Integer and Enumeration)."""
        vrs, ints = self._integers(values)
        (self.fmu.setInt64 if self.version == 3 else self.fmu.setInteger)(vrs, ints)

    def _log(self, env, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def _log2(self, env, instance_name, status, category, message):
        self._log(env, status, category, message)

    def set(self, **values):
        names = list(values)
        vrs, floats = [self.vr[n] for n in names], [float(values[n]) for n in names]
        (self.fmu.setFloat64 if self.version == 3 else self.fmu.setReal)(vrs, floats)

    def get(self, *names):
        vrs = [self.vr[n] for n in names]
        out = (self.fmu.getFloat64 if self.version == 3 else self.fmu.getReal)(vrs)
        return out if len(names) > 1 else out[0]

    def init(self, start=0.0, **params):
        if params:
            self.set(**params)
        if self.version == 3:
            self.fmu.enterInitializationMode(startTime=start)
        else:
            self.fmu.setupExperiment(startTime=start)
            self.fmu.enterInitializationMode()

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(scope="session")
def monolithic():
    """The core's reference: the monolithic vehicle-track solution for a
    damage loss, or (loss = "road") the half-car on the default road, or
    (loss = "bridge") the half-car over the default bridge, or ("bridge
    road") the same over a 60 m class A road."""
    cache = {}

    def run(loss=0.0, geometry_class=0):
        key = (loss, geometry_class)
        if key not in cache:
            case = ({"road": ["road"], "bridge": ["bridge"], "bridge road": ["bridge", "road"]}
                    .get(loss) or ["track", str(loss), str(geometry_class)])
            out = subprocess.run(
                ["cargo", "run", "--release", "--quiet", "--example", "monolithic", "--", *case],
                cwd=TOP, check=True, capture_output=True, text=True,
            ).stdout
            cache[key] = np.genfromtxt(out.splitlines(), delimiter=",", names=True)
        return cache[key]

    return run
