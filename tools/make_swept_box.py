#!/usr/bin/env python3
"""Writes nastran_samples/swept_box/swept_box.bdf: box_beam's box (normal section b x h =
200 x 100 mm, skins 2 mm, webs 3 mm, aluminium) swept 30 degrees aft, 2000 mm along its
axis, with its ribs and its root streamwise (in planes y = const, as a transport wing's
are), clamped at the root. The grid rows are streamwise too, every 50 mm of y, so the skins
are parallelograms. Units: N, mm, t, s.

The axis runs along e1 = (sin 30, cos 30, 0) through the box centre; a streamwise cut meets
the box in a 230.94 x 100 rectangle (b / cos 30 across), the spars are planes along e1."""
import math
import os

here = os.path.join(os.path.dirname(__file__), "..", "nastran_samples", "swept_box")
SWEEP = math.radians(30.0)
L, B, H = 2000.0, 200.0, 100.0          # length along the axis, normal-section box
SPAN = L * math.cos(SWEEP)              # 1732.05 mm of y
BS = B / math.cos(SWEEP)                # the box across a streamwise cut
NROW = 35                               # streamwise rows: 49.5 mm of y apart
NY, NZ = 8, 4                           # elements across the skins and the webs
RIB_EVERY = 5                           # rows between ribs (247 mm of y, 286 mm of axis)

# The streamwise perimeter (x across the chord, z), counter-clockwise from the front
# bottom corner: x from -BS/2 (leading edge side) to +BS/2.
perim = []
for j in range(NY + 1):
    perim.append((-BS / 2 + BS * j / NY, -H / 2))
for k in range(1, NZ + 1):
    perim.append((BS / 2, -H / 2 + H * k / NZ))
for j in range(1, NY + 1):
    perim.append((BS / 2 - BS * j / NY, H / 2))
for k in range(1, NZ):
    perim.append((-BS / 2, H / 2 - H * k / NZ))
NP = len(perim)


def gid(i, p):
    return 1 + i * 100 + (p % NP)


def lattice(i, jx, jz):
    if jz == 0:
        return gid(i, jx)
    if jx == NY:
        return gid(i, NY + jz)
    if jz == NZ:
        return gid(i, NY + NZ + (NY - jx))
    if jx == 0:
        return gid(i, 2 * NY + NZ + (NZ - jz))
    return 10000 + i * 100 + jx * (NZ + 1) + jz


def at(i, x, z):
    y = SPAN * i / NROW
    return (y * math.tan(SWEEP) + x, y, z)


lines = [
    "$ swept_box: box_beam's box swept 30 deg aft, ribs and root streamwise, clamped.",
    "$ Units: N, mm, t (tonne), s. Written by tools/make_swept_box.py.",
    "SOL 103",
    "CEND",
    "TITLE = Swept box",
    "SPC = 1",
    "METHOD = 1",
    "BEGIN BULK",
    "MAT1    1       7.0+4           .3      2.7-9",
    "PSHELL  1       1       2.0     1               1",
    "PSHELL  2       1       3.0     1               1",
    "PSHELL  3       1       2.0     1               1",
    "EIGRL   1                       8",
]
for i in range(NROW + 1):
    for p, (x, z) in enumerate(perim):
        X = at(i, x, z)
        lines.append(f"GRID,{gid(i, p)},,{X[0]:.4f},{X[1]:.4f},{X[2]:.4f}")
eid = 1
for i in range(NROW):
    for p in range(NP):
        z0, z1 = perim[p][1], perim[(p + 1) % NP][1]
        pid = 1 if abs(z0 - z1) < 1e-9 else 2
        lines.append(f"CQUAD4,{eid},{pid},{gid(i, p)},{gid(i + 1, p)},{gid(i + 1, p + 1)},{gid(i, p + 1)}")
        eid += 1
for i in range(0, NROW + 1, RIB_EVERY):
    for jx in range(1, NY):
        for jz in range(1, NZ):
            X = at(i, -BS / 2 + BS * jx / NY, -H / 2 + H * jz / NZ)
            lines.append(f"GRID,{lattice(i, jx, jz)},,{X[0]:.4f},{X[1]:.4f},{X[2]:.4f}")
    for jx in range(NY):
        for jz in range(NZ):
            g = [lattice(i, jx, jz), lattice(i, jx + 1, jz), lattice(i, jx + 1, jz + 1), lattice(i, jx, jz + 1)]
            lines.append(f"CQUAD4,{eid},3,{g[0]},{g[1]},{g[2]},{g[3]}")
            eid += 1
root = [gid(0, p) for p in range(NP)] + [lattice(0, jx, jz) for jx in range(1, NY) for jz in range(1, NZ)]
for g in root:
    lines.append(f"SPC1,1,123456,{g}")
lines.append("ENDDATA")
with open(os.path.join(here, "swept_box.bdf"), "w") as f:
    f.write("\n".join(lines) + "\n")
