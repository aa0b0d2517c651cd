"""Terminals and icons (FMI 3 terminalsAndIcons/): valid against the FMI 3
schema that fmpy ships, every member naming a variable of its FMU, and
terminals of one kind joining outputs to inputs member by member, so a tool
that connects them couples a vehicle to a track or road (and the estimator
to the vehicle) in one step."""
import itertools
import os
import subprocess
import zipfile
import xml.etree.ElementTree as ET

import fmpy
import pytest
from lxml import etree

from conftest import NAMES, TOP, fmu_path

SCHEMA = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi3", "fmi3TerminalsAndIcons.xsd")


def contents(name):
    with zipfile.ZipFile(fmu_path(name)) as z:
        md = ET.fromstring(z.read("modelDescription.xml"))
        terminals = z.read("terminalsAndIcons/terminalsAndIcons.xml")
        icons = {ext: z.read(f"terminalsAndIcons/icon.{ext}") for ext in ("png", "svg")}
    causality = {v.get("name"): v.get("causality") for v in md.find("ModelVariables")}
    return causality, terminals, icons


def members(terminals):
    root = ET.fromstring(terminals)
    return {
        (t.get("terminalKind"), t.get("name")): {
            m.get("memberName"): m.get("variableName") for m in t.findall("TerminalMemberVariable")
        }
        for t in root.find("Terminals")
    }


@pytest.mark.parametrize("name", NAMES)
def test_terminals_are_valid_and_name_the_fmus_variables(name):
    causality, terminals, icons = contents(name)
    schema = etree.XMLSchema(etree.parse(SCHEMA))
    schema.assertValid(etree.fromstring(terminals))
    for (kind, terminal), m in members(terminals).items():
        assert kind.startswith("org.driveby."), kind
        for member, variable in m.items():
            assert causality.get(variable) in ("input", "output"), (terminal, member, variable)
    assert icons["png"].startswith(b"\x89PNG\r\n\x1a\n")
    assert b"<svg" in icons["svg"]


def test_terminals_of_a_kind_join_outputs_to_inputs():
    found = {name: (contents(name)[0], members(contents(name)[1])) for name in NAMES}
    joined = {}
    # A vehicle is the hub: surfaces and the estimator connect to it (two
    # vehicles do not connect to each other).
    vehicles = {"HalfCar", "Coach"}
    for (a, (ca, ta)), (b, (cb, tb)) in itertools.combinations(found.items(), 2):
        if len(vehicles & {a, b}) != 1:
            continue
        for key in set(ta) & set(tb):
            common = set(ta[key]) & set(tb[key])
            for member in common:
                pair = {ca[ta[key][member]], cb[tb[key][member]]}
                assert pair == {"input", "output"}, (a, b, key, member, pair)
            joined.setdefault(key[0], set()).add((a, b, len(common)))
    # HalfCar meets Track and Bridge (9 members per contact) and Road (2),
    # the estimator meets HalfCar on sensors, and every other FMU meets it
    # on travel.
    contact = joined["org.driveby.wheel-contact"]
    assert ("HalfCar", "Track", 9) in contact and ("HalfCar", "Road", 2) in contact, contact
    assert ("HalfCar", "Bridge", 9) in contact, contact
    assert ("HalfCar", "ProfileEstimator", 2) in joined["org.driveby.body-sensors"]
    # The coach meets Track, Road and Bridge on position, force and surface
    # where each has them (its one-exchange map is 4×4, theirs 2×2).
    assert ("Track", "Coach", 3) in contact and ("Road", "Coach", 2) in contact, contact
    others = len(NAMES) - len(vehicles)
    assert len(joined["org.driveby.travel"]) == len(vehicles) * others


def test_fmutool_lists_the_terminals(tmp_path):
    tool = os.path.join(TOP, ".venv", "bin", "fmutool")
    r = subprocess.run([tool, "-input", fmu_path("HalfCar"), "-summary"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "contact_1" in out and "contact_2" in out, out
