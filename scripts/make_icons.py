#!/usr/bin/env python3
"""Writes each FMU's icon, modelDescription/<modelIdentifier>/terminalsAndIcons/icon.svg and .png
(128 x 128), from the shapes its line of fmus/manifest declares; build_fmu.sh
packs them into the FMU as they lie. Standard library only: the PNG is
drawn pixel by pixel and written with zlib.

    scripts/make_icons.py            rewrite the icons
    scripts/make_icons.py --check    fail if a committed icon differs
"""
import math
import os
import struct
import sys
import zlib

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
N = 128
BACKGROUND = (245, 245, 240)

# The colours an icon's shapes may name.
COLOURS = {"body": (40, 90, 200), "wheel": (40, 40, 40), "rail": (120, 120, 130),
           "sleeper": (140, 90, 50), "road": (70, 70, 70), "profile": (30, 150, 60),
           "white": (250, 250, 250)}
# Each shape's numbers, in the icon's 0..128 frame.
ARITY = {"rect": 4, "disc": 3, "wave": 4}  # x0 y0 x1 y1; cx cy r; y amplitude wavelength half_width


def shapes_of(spec, where):
    """The shapes of a manifest's icon column: kind(numbers,...,colour) joined by ';'."""
    shapes = []
    for part in spec.split(";"):
        kind, _, rest = part.partition("(")
        args = rest.rstrip(")").split(",")
        if kind not in ARITY or len(args) != ARITY[kind] + 1 or args[-1] not in COLOURS:
            sys.exit(f"{where}: icon shape {part!r}: expected one of "
                     + ", ".join(f"{k}({ARITY[k]} numbers,colour)" for k in ARITY)
                     + f", colour one of {', '.join(COLOURS)}")
        shapes.append((kind, *(int(a) for a in args[:-1]), COLOURS[args[-1]]))
    return shapes


def icons():
    """(modelIdentifier, shapes) of every FMU the manifest lists."""
    out = []
    path = os.path.join(TOP, "fmus", "manifest")
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if not fields or fields[0].startswith("#"):
                continue
            if len(fields) != 4:
                sys.exit(f"fmus/manifest:{number}: expected modelIdentifier folder library icon")
            out.append((fields[0], shapes_of(fields[3], f"fmus/manifest:{number}")))
    return out


def inside(shape, x, y):
    kind = shape[0]
    if kind == "rect":
        _, x0, y0, x1, y1, _ = shape
        return x0 <= x < x1 and y0 <= y < y1
    if kind == "disc":
        _, cx, cy, r, _ = shape
        return (x - cx) ** 2 + (y - cy) ** 2 <= r * r
    _, y0, a, wavelength, half, _ = shape
    return abs(y - (y0 + a * math.sin(2 * math.pi * x / wavelength))) <= half


def png(shapes):
    rows = []
    for y in range(N):
        row = bytearray([0])
        for x in range(N):
            colour = BACKGROUND
            for s in shapes:
                if inside(s, x + 0.5, y + 0.5):
                    colour = s[-1]
            row += bytes(colour)
        rows.append(bytes(row))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", N, N, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))


def svg(shapes):
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{N}" height="{N}" viewBox="0 0 {N} {N}">',
           f'<rect width="{N}" height="{N}" fill="rgb{BACKGROUND}"/>']
    for s in shapes:
        colour = f"rgb{s[-1]}"
        if s[0] == "rect":
            _, x0, y0, x1, y1, _ = s
            out.append(f'<rect x="{x0}" y="{y0}" width="{x1 - x0}" height="{y1 - y0}" fill="{colour}"/>')
        elif s[0] == "disc":
            _, cx, cy, r, _ = s
            out.append(f'<circle cx="{cx}" cy="{cy}" r="{r}" fill="{colour}"/>')
        else:
            _, y0, a, wavelength, half, _ = s
            points = " ".join(f"{x},{y0 + a * math.sin(2 * math.pi * x / wavelength):.2f}" for x in range(0, N + 1, 2))
            out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="{2 * half}"/>')
    out.append("</svg>")
    return ("\n".join(out) + "\n").encode()


def main(argv):
    check = "--check" in argv
    stale = []
    for fmu, shapes in icons():
        folder = os.path.join(TOP, "modelDescription", fmu, "terminalsAndIcons")
        os.makedirs(folder, exist_ok=True)
        for ext, data in (("png", png(shapes)), ("svg", svg(shapes))):
            path = os.path.join(folder, f"icon.{ext}")
            if check:
                if not os.path.exists(path) or open(path, "rb").read() != data:
                    stale.append(path)
            else:
                with open(path, "wb") as f:
                    f.write(data)
    if stale:
        sys.exit("make_icons.py: " + ", ".join(stale) + " differ: run scripts/make_icons.py")


if __name__ == "__main__":
    main(sys.argv)
