#!/usr/bin/env python3
"""Merges the binaries of one FMU built on several machines into one FMU.

    scripts/merge_fmus.py OUT.fmu IN.fmu [IN.fmu ...]

Each input is the same FMU (the same modelDescription.xml, byte for byte)
built by build_fmu.sh on another platform; the output holds every input's
binaries/<platform>/ folder, and the rest of the first input. A platform
that two inputs both carry, or model descriptions that differ, are errors:
one line on stderr, exit code 1, no output written.
"""
import os
import sys
import tempfile
import zipfile


def fail(message):
    print(f"merge_fmus.py: {message}", file=sys.stderr)
    sys.exit(1)


def main(argv):
    if len(argv) < 3:
        fail("usage: merge_fmus.py OUT.fmu IN.fmu [IN.fmu ...]")
    out, inputs = argv[1], argv[2:]
    entries = {}
    owner = {}
    description = None
    for i, path in enumerate(inputs):
        try:
            z = zipfile.ZipFile(path)
        except (OSError, zipfile.BadZipFile) as e:
            fail(f"{path}: {e}")
        with z:
            names = z.namelist()
            if "modelDescription.xml" not in names:
                fail(f"{path} has no modelDescription.xml")
            md = z.read("modelDescription.xml")
            if description is None:
                description = md
            elif md != description:
                fail(f"{path}: its modelDescription.xml differs from {inputs[0]}'s: not the same FMU")
            for name in names:
                if name.startswith("binaries/"):
                    platform = name.split("/")[1]
                    if owner.setdefault(platform, i) != i:
                        fail(f"platform {platform} is in both {inputs[owner[platform]]} and {path}")
                    entries[name] = z.read(name)
                elif i == 0:
                    entries[name] = z.read(name)
    folder = os.path.dirname(os.path.abspath(out))
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".fmu.tmp")
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            for name in sorted(entries):
                z.writestr(name, entries[name])
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(out)


if __name__ == "__main__":
    main(sys.argv)
