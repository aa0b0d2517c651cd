"""Standard masters around our FMUs: the paper's systems as an fmpy container
FMU (built here from fmpy.container_fmu) and the SSPs that build_fmu.sh writes."""
import os
import sys
import tempfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import CoSimulation, ModelDescription, ModelVariable

from conftest import FMU_DIR, TOP

sys.path.insert(0, os.path.join(TOP, "scripts"))
import make_ssp  # noqa: E402



def from_ssp(name, outputs):
    """The container version of one of make_ssp's systems: the same
    components, bound values and wires, and the variables it exposes."""
    case = make_ssp.SYSTEMS[name]
    return {
        "components": {comp: fmu for comp, fmu, _ in case["components"]},
        "values": {comp: values for comp, _, values in case["components"]},
        "wires": case["connections"],
        "outputs": outputs,
    }


ROAD_SYSTEM = from_ssp("HalfCarRoad", [("car", "acc_s"), ("car", "t_outputs"), ("car", "x_1")])
TRACK_SYSTEM = from_ssp(
    "HalfCarTrack", [("car", "acc_s"), ("car", "t_outputs"), ("track", "w_1"), ("track", "w_2")]
)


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
