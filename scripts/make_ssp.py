#!/usr/bin/env python3
"""Writes the SSP 1.0 systems of the paper's cases around the built FMUs:

    make_ssp.py FMU_DIR      -> FMU_DIR/HalfCarRoad.ssp, HalfCarTrack.ssp, HalfCarBridge.ssp,
                                HalfCarRoadBridge.ssp, CoachTrack.ssp, CoachBridge.ssp

Each .ssp holds SystemStructure.ssd and the FMUs it uses (resources/).
The connections include the interface-Jacobian ones (dF_dy, y_ref from the
car; dw_dF, F_ref from the track) and the axle speed that lets Road and
Track predict positions, so a master that steps every FMU and then passes
outputs to inputs (Ecos) reproduces the monolithic solution. The case's
values are one parameter set, "paper", bound inline to each component.
"""
import os
import sys
import zipfile
from xml.sax.saxutils import quoteattr

NS = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
)
PARAMETER_SET = "paper"
ROAD_PRESET = {"I_s": 93457.0, "D_1": 2.375, "D_2": 2.375}
PAIRS = ["11", "12", "21", "22"]

# One case: components (name, FMU, {parameter or input: value}),
# connections (from, output, to, input) and the stop time.
ROAD = {
    "components": [
        ("car", "HalfCar", {**ROAD_PRESET, "speed": 20.0, "x_start": 5.75}),
        # The axles' positions at the start, so that the static equilibrium
        # of the first exchange is on the right profile.
        # length: `driveby road`'s, the front axle's end (5.75 + 100 m) + 1 m;
        # the random-phase road depends on it.
        ("road", "Road", {"x_1": 5.75, "x_2": 1.0, "speed": 20.0, "length": 106.75}),
    ],
    "connections": [("car", "x_1", "road", "x_1"), ("car", "x_2", "road", "x_2"),
                    ("car", "axle_speed", "road", "speed"),
                    ("road", "y_1", "car", "y_1"), ("road", "y_2", "car", "y_2")],
    "stop": 5.0,
}
TRACK = {
    "components": [
        ("car", "HalfCar", {"speed": 20.0, "x_start": 20.0}),
        ("track", "Track", {"length": 140.0, "x_1": 20.0, "x_2": 11.74, "speed": 20.0}),
    ],
    "connections": (
        [("car", f"x_{i}", "track", f"x_{i}") for i in (1, 2)]
        + [("car", f"F_{i}", "track", f"F_{i}") for i in (1, 2)]
        + [("car", "axle_speed", "track", "speed")]
        + [("car", f"dF_dy_{ij}", "track", f"dF_dy_{ij}") for ij in PAIRS]
        + [("car", f"y_{i}_ref", "track", f"y_{i}_ref") for i in (1, 2)]
        + [("track", f"w_{i}", "car", f"y_{i}") for i in (1, 2)]
        + [("track", f"dw_dF_{ij}", "car", f"dw_dF_{ij}") for ij in PAIRS]
        + [("track", f"F_{i}_ref", "car", f"F_{i}_ref") for i in (1, 2)]
    ),
    "stop": 4.5,
}
# The road car over the default bridge (a 20 m span from 20 m on) on flat
# rigid ground: the core's `examples/monolithic.rs bridge` ride.
BRIDGE = {
    "components": [
        ("car", "HalfCar", {**ROAD_PRESET, "speed": 20.0, "x_start": 5.75}),
        ("deck", "Bridge", {"x_1": 5.75, "x_2": 1.0, "speed": 20.0}),
    ],
    "connections": [(a if a != "track" else "deck", o, b if b != "track" else "deck", i)
                    for a, o, b, i in TRACK["connections"]],
    "stop": 2.5,
}
# `driveby bridge`'s pass: the road car at 20 m/s over the class A road
# (seed 1) with the bridge from 40 m on, the road on the deck and off it
# (the Road's heights onto the deck's r inputs). length: the front axle's
# end (the deck's end 60 m + the wheelbase 4.75 m + 10 m) + 1 m.
ROAD_BRIDGE = {
    "components": [
        ("car", "HalfCar", {**ROAD_PRESET, "speed": 20.0, "x_start": 5.75}),
        ("road", "Road", {"x_1": 5.75, "x_2": 1.0, "speed": 20.0, "length": 75.75}),
        ("deck", "Bridge", {"start": 40.0, "x_1": 5.75, "x_2": 1.0, "speed": 20.0}),
    ],
    # The road's first: a master that passes values in the listed order
    # (Ecos) then gives the deck its r before it reads the deck's w.
    "connections": (
        [("car", f"x_{i}", "road", f"x_{i}") for i in (1, 2)]
        + [("car", "axle_speed", "road", "speed")]
        + [("road", f"y_{i}", "deck", f"r_{i}") for i in (1, 2)]
        + BRIDGE["connections"]
    ),
    "stop": 3.45,
}
# `driveby train`'s damaged pass: the coach (each wheelset's force on each
# of two rails) at 20 m/s over the track's four loads, FRA class 6 geometry
# (seed 1) and a 50 % support loss at 60-65 m; every map wired both ways.
COACH_PAIRS = [f"{i}{j}" for i in range(1, 5) for j in range(1, 5)]
COACH_TRACK = {
    "components": [
        ("coach", "Coach", {"speed": 20.0, "x_start": 30.0}),
        ("track", "Track", {"length": 140.0, "loads": 4, "geometry_class": 6, "damage_loss": 0.5,
                            "x_1": 30.0, "x_2": 27.44, "x_3": 11.0, "x_4": 8.44, "speed": 20.0}),
    ],
    "connections": (
        [("coach", f"x_{i}", "track", f"x_{i}") for i in range(1, 5)]
        + [("coach", f"F_{i}", "track", f"F_{i}") for i in range(1, 5)]
        + [("coach", "axle_speed", "track", "speed")]
        + [("coach", f"dF_dy_{ij}", "track", f"dF_dy_{ij}") for ij in COACH_PAIRS]
        + [("coach", f"y_{i}_ref", "track", f"y_{i}_ref") for i in range(1, 5)]
        + [("track", f"w_{i}", "coach", f"y_{i}") for i in range(1, 5)]
        + [("track", f"dw_dF_{ij}", "coach", f"dw_dF_{ij}") for ij in COACH_PAIRS]
        + [("track", f"F_{i}_ref", "coach", f"F_{i}_ref") for i in range(1, 5)]
    ),
    "stop": 4.25,
}
# The coach over a 40 m deck from 20 m on (the deck carries both rails:
# rails = 1), the leading wheelset from 15 m at 20 m/s: every map wired.
COACH_BRIDGE = {
    "components": [
        ("coach", "Coach", {"speed": 20.0, "x_start": 15.0, "rails": 1}),
        ("deck", "Bridge", {"span_1": 40.0, "loads": 4, "x_1": 15.0, "x_2": 12.44, "x_3": -4.0,
                            "x_4": -6.56, "speed": 20.0}),
    ],
    "connections": [(a if a != "track" else "deck", o, b if b != "track" else "deck", i)
                    for a, o, b, i in COACH_TRACK["connections"]],
    "stop": 4.0,
}
# The first lines of every SystemStructure.ssd: why the parameter set must
# be applied.
NOTE = (f'<!-- This case\'s values are the parameter set "{PARAMETER_SET}", bound inline to '
        'each component. The FMUs\' start values are each FMU\'s own defaults, not this '
        'case\'s: HalfCar starts at x_start = 0, since one default cannot be both the road '
        'case\'s 5.75 m and the track case\'s 20 m. Apply the set (Ecos: '
        f'init(parameter_set="{PARAMETER_SET}"); a plain init() runs the start values). -->')
SYSTEMS = {"HalfCarRoad": ROAD, "HalfCarTrack": TRACK, "HalfCarBridge": BRIDGE,
           "HalfCarRoadBridge": ROAD_BRIDGE, "CoachTrack": COACH_TRACK, "CoachBridge": COACH_BRIDGE}


def ssd(name, case):
    kinds = {}
    for a, out, b, inp in case["connections"]:
        kinds.setdefault(a, {})[out] = "output"
        kinds.setdefault(b, {})[inp] = "input"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', NOTE,
             f'<ssd:SystemStructureDescription {NS} version="1.0" name={quoteattr(name)}>',
             f'  <ssd:System name={quoteattr(name)}>', "    <ssd:Elements>"]
    for comp, fmu, values in case["components"]:
        lines.append(f'      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" '
                     f'source="resources/{fmu}.fmu">')
        lines.append("        <ssd:Connectors>")
        for var, kind in kinds.get(comp, {}).items():
            lines.append(f'          <ssd:Connector name="{var}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        lines.append("        </ssd:Connectors>")
        lines += ["        <ssd:ParameterBindings>", "          <ssd:ParameterBinding>",
                  "            <ssd:ParameterValues>",
                  f'              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">',
                  "                <ssv:Parameters>"]
        for var, value in values.items():
            kind, text = ("Integer", str(value)) if isinstance(value, int) else ("Real", repr(float(value)))
            lines.append(f'                  <ssv:Parameter name="{var}"><ssv:{kind} value="{text}"/>'
                         "</ssv:Parameter>")
        lines += ["                </ssv:Parameters>", "              </ssv:ParameterSet>",
                  "            </ssd:ParameterValues>", "          </ssd:ParameterBinding>",
                  "        </ssd:ParameterBindings>", "      </ssd:Component>"]
    lines += ["    </ssd:Elements>", "    <ssd:Connections>"]
    for a, out, b, inp in case["connections"]:
        lines.append(f'      <ssd:Connection startElement="{a}" startConnector="{out}" '
                     f'endElement="{b}" endConnector="{inp}"/>')
    lines += ["    </ssd:Connections>", "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="0" stopTime="{case["stop"]!r}"/>',
              "</ssd:SystemStructureDescription>", ""]
    return "\n".join(lines)


def write(target, name, case, fmu_dir):
    """One .ssp: the system's SystemStructure.ssd and the FMUs it uses."""
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd(name, case))
        for fmu in sorted({f for _, f, _ in case["components"]}):
            z.write(os.path.join(fmu_dir, fmu + ".fmu"), f"resources/{fmu}.fmu")


def main(fmu_dir):
    for name, case in SYSTEMS.items():
        write(os.path.join(fmu_dir, name + ".ssp"), name, case, fmu_dir)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_ssp.py FMU_DIR")
    main(sys.argv[1])
