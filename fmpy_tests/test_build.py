"""build_fmu.sh's platforms: the Rust triple → FMI platform folder map, the
refusal of a target this toolchain cannot build, and scripts/merge_fmus.py,
which puts several machines' binaries into one FMU."""
import os
import subprocess
import zipfile

import fmpy
import pytest

from conftest import NAMES, TOP, fmu_path

BUILD = os.path.join(TOP, "build_fmu.sh")
MERGE = os.path.join(TOP, "scripts", "merge_fmus.py")

PLATFORMS = {
    "x86_64-unknown-linux-gnu": "x86_64-linux",
    "aarch64-unknown-linux-gnu": "aarch64-linux",
    "i686-unknown-linux-gnu": "x86-linux",
    "x86_64-pc-windows-msvc": "x86_64-windows",
    "x86_64-pc-windows-gnu": "x86_64-windows",
    "i686-pc-windows-msvc": "x86-windows",
    "aarch64-pc-windows-msvc": "aarch64-windows",
    "x86_64-apple-darwin": "x86_64-darwin",
    "aarch64-apple-darwin": "aarch64-darwin",
}


def run(*args):
    return subprocess.run(args, capture_output=True, text=True)


@pytest.mark.parametrize("triple,platform", sorted(PLATFORMS.items()))
def test_triples_map_to_fmi_platforms(triple, platform):
    r = run(BUILD, "--platform", triple)
    assert r.returncode == 0 and r.stdout.strip() == platform, r.stderr


@pytest.mark.parametrize("args,expected", [
    (["--target", "sparc-sun-solaris"], "unknown target sparc-sun-solaris"),
    (["--target", "aarch64-apple-darwin"], "no standard library for aarch64-apple-darwin"),
    (["--frobnicate"], "unknown option --frobnicate"),
])
def test_bad_targets_are_one_line_and_exit_1(args, expected, tmp_path):
    r = run(BUILD, *args, str(tmp_path / "out"))
    assert r.returncode == 1, r
    assert len(r.stderr.strip().splitlines()) == 1 and expected in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


def with_platform(src, dst, platform):
    """A copy of FMU `src` whose binaries sit under `platform` (a stand-in
    for the same FMU built on another machine)."""
    with zipfile.ZipFile(src) as a, zipfile.ZipFile(dst, "w") as b:
        for name in a.namelist():
            new = name
            if name.startswith("binaries/"):
                parts = name.split("/")
                new = "/".join(["binaries", platform] + parts[2:])
            b.writestr(new, a.read(name))


def test_merge_puts_every_platform_into_one_fmu(tmp_path):
    road = fmu_path("Road")
    other = tmp_path / "Road-darwin.fmu"
    with_platform(road, other, "aarch64-darwin")
    out = tmp_path / "Road.fmu"
    r = run("python3", MERGE, str(out), road, str(other))
    assert r.returncode == 0, r.stderr
    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
    assert {"binaries/x86_64-linux/Road.so", "binaries/aarch64-darwin/Road.so",
            "modelDescription.xml", "documentation/index.html"} <= names
    # This machine's binary still runs from the merged FMU.
    result = fmpy.simulate_fmu(str(out), stop_time=0.01, output_interval=1e-3)
    assert len(result) == 11
    # The same platform twice, or another FMU: refused, nothing written.
    for inputs, expected in [([road, road], "platform x86_64-linux is in both"),
                             ([road, fmu_path("Track")], "differs")]:
        bad = tmp_path / "bad.fmu"
        r = run("python3", MERGE, str(bad), *inputs)
        assert r.returncode == 1 and expected in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
        assert not bad.exists()


@pytest.mark.parametrize("name", NAMES)
def test_each_archive_packs_the_committed_interface_files(name):
    """Every file of modelDescription/<name>/ is in the FMU byte for byte
    (FMI 3: all of them; FMI 2: its own model description and the page),
    and the archives hold no other model description."""
    folder = os.path.join(TOP, "modelDescription", name)
    committed = {}
    for root, _, files in os.walk(folder):
        for f in files:
            path = os.path.join(root, f)
            with open(path, "rb") as fh:
                committed[os.path.relpath(path, folder).replace(os.sep, "/")] = fh.read()
    fmi3 = {k: v for k, v in committed.items() if not k.startswith("fmi2/")}
    fmi2 = {"modelDescription.xml": committed["fmi2/modelDescription.xml"],
            "documentation/index.html": committed["documentation/index.html"]}
    assert {"modelDescription.xml", "documentation/index.html",
            "terminalsAndIcons/terminalsAndIcons.xml"} <= set(fmi3), sorted(committed)
    for version, expected in ((3, fmi3), (2, fmi2)):
        with zipfile.ZipFile(fmu_path(name, version)) as z:
            packed = {n: z.read(n) for n in z.namelist() if not n.startswith("binaries/")}
        assert packed == expected, (name, version, sorted(packed), sorted(expected))
