"""Standard masters around our FMUs: the paper's systems as an fmpy container
FMU (built here from fmpy.container_fmu) and the SSPs that build_fmu.sh writes."""
import os
import tempfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import CoSimulation, ModelDescription, ModelVariable

from conftest import FMU_DIR, ROAD_PRESET

PAIRS = ["11", "12", "21", "22"]

# The two systems: components, fixed values bound to each, the wires
# (from, output, to, input) and the variables the container exposes.
ROAD_SYSTEM = {
    "components": {"car": "HalfCar", "road": "Road"},
    "values": {"car": {**ROAD_PRESET, "x_start": 5.75}, "road": {"x_1": 5.75, "x_2": 1.0, "speed": 20.0}},
    "wires": [("car", "x_1", "road", "x_1"), ("car", "x_2", "road", "x_2"),
              ("car", "axle_speed", "road", "speed"),
              ("road", "y_1", "car", "y_1"), ("road", "y_2", "car", "y_2")],
    "outputs": [("car", "acc_s"), ("car", "t_outputs"), ("car", "x_1")],
}
TRACK_SYSTEM = {
    "components": {"car": "HalfCar", "track": "Track"},
    "values": {"car": {"x_start": 20.0}, "track": {"x_1": 20.0, "x_2": 11.74, "speed": 20.0}},
    "wires": (
        [("car", f"x_{i}", "track", f"x_{i}") for i in (1, 2)]
        + [("car", f"F_{i}", "track", f"F_{i}") for i in (1, 2)]
        + [("car", "axle_speed", "track", "speed")]
        + [("car", f"dF_dy_{ij}", "track", f"dF_dy_{ij}") for ij in PAIRS]
        + [("car", f"y_{i}_ref", "track", f"y_{i}_ref") for i in (1, 2)]
        + [("track", f"w_{i}", "car", f"y_{i}") for i in (1, 2)]
        + [("track", f"dw_dF_{ij}", "car", f"dw_dF_{ij}") for ij in PAIRS]
        + [("track", f"F_{i}_ref", "car", f"F_{i}_ref") for i in (1, 2)]
    ),
    "outputs": [("car", "acc_s"), ("car", "t_outputs"), ("track", "w_1"), ("track", "w_2")],
}


def plain(system):
    """The system with only the plain wires (what a user connects first)."""
    extra = ("dF_dy", "dw_dF", "_ref", "axle_speed")
    wires = [w for w in system["wires"] if not any(e in w[1] for e in extra)]
    return {**system, "wires": wires}


def container(system, path):
    """An fmpy container FMU of `system` at `path`; its variables are named
    `<component>.<variable>`, with the bound values as parameter starts."""
    comps, mds = {}, {}
    for name, fmu in system["components"].items():
        filename = Path(FMU_DIR) / f"{fmu}.fmu"
        mds[name] = read_model_description(str(filename))
        comps[name] = Component(name=name, filename=filename, modelDescription=mds[name])
    var = {name: {v.name: v for v in md.modelVariables} for name, md in mds.items()}
    md = ModelDescription()
    md.fmiVersion = "3.0"
    md.modelName = "Container"
    md.instantiationToken = "{b2a4c3d0-6f1e-4e2a-9c7b-2d5e8f0a1c34}"
    md.coSimulation = CoSimulation(modelIdentifier="container_fmu")
    md.coSimulation.fixedInternalStepSize = 1e-3
    mappings = {}

    def expose(comp, name, causality, start=None):
        v = ModelVariable(name=f"{comp}.{name}", type="Float64", causality=causality,
                          variability="fixed" if causality == "parameter" else "continuous")
        v.start = None if start is None else repr(float(start))
        if causality == "parameter":
            v.initial = "exact"
        md.modelVariables.append(v)
        mappings[v] = [(comps[comp], var[comp][name])]

    # The container numbers its variables from 0 and serves value reference
    # k from mapping k - 1: time comes first, without a mapping.
    md.modelVariables.append(
        ModelVariable(name="time", type="Float64", causality="independent", variability="continuous"))
    for comp, values in system["values"].items():
        for name, value in values.items():
            expose(comp, name, "parameter", value)
    for comp, name in system["outputs"]:
        expose(comp, name, "output")
    connections = [Connection(startElement=comps[a], startConnectors=[var[a][o]],
                              endElement=comps[b], endConnectors=[var[b][i]])
                   for a, o, b, i in system["wires"]]
    config = Configuration(parallelDoStep=False, modelDescription=md, components=list(comps.values()),
                           connections=connections, variableMappings=mappings)
    create_container_fmu(config, Path(tempfile.mkdtemp()), Path(path))
    return path
