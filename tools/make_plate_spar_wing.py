#!/usr/bin/env python3
"""Writes nastran_samples/plate_spar_wing/plate_spar_wing.bdf: a wing of the kind aeroelastic
workshops build and test (a flat aluminium plate spar in the chord plane carrying ribs that
hold the aerofoil shape), meshed the way such public decks are:

- the plate spar: CQUAD4, 60 x 2.25 mm, from 14 to 74 mm of a 100 mm chord, along +Y for
  550 mm, 10 mm elements;
- ribs of CQUAD4 normal to the span every 50 mm (NACA 0018 outline, three rows of grids:
  lower contour, chord line, upper contour), sharing the plate's grids on the chord line;
- spanwise CBEAM edge members along the leading edge (on the chord line) and the trailing
  edge (its upper corner, 0.19 mm above the chord line), one element per plate element:
  between the ribs a section cuts only the plate and the two edge members, grids nearly on
  a line;
- a slanted tip rod of CBEAMs reaching past the tip, with a CONM2 at each end, and a rigid
  tip: one RBE2 (123456) from the rod's middle grid to the tip rib's grids and to three
  grids of no element (the marker points a test rig reads);
- the root (plate and root rib) clamped by SPC1;
- the deck's own reference axis: one RBE3 per rib, its reference grid on the 44% chord line,
  reading the rib's grids (ids 9000 + rib).

Units: N, mm, t, s. SOL 103, EIGRL 8 modes."""
import math
import os

here = os.path.join(os.path.dirname(__file__), "..", "nastran_samples", "plate_spar_wing")
SPAN, CHORD = 550.0, 100.0
DY = 10.0                      # plate element length along the span
NY = int(SPAN / DY)            # 55 plate elements spanwise
RIB_EVERY = 5                  # a rib every 5 plate elements (50 mm)
PLATE_X = [14.0 + 10.0 * k for k in range(7)]   # the plate's chordwise grid lines
RIB_X = [0.0, 6.0] + PLATE_X + [84.0, 92.0, 100.0]  # rib stations along the chord
LE, TE = 0, len(RIB_X) - 1
AXIS_X = 44.0                  # the deck's reference axis: 44% chord


def half_thickness(x):
    """NACA 0018 half thickness at x (mm) on the 100 mm chord."""
    xi = x / CHORD
    return 5 * 0.18 * CHORD * (0.2969 * math.sqrt(xi) - 0.1260 * xi - 0.3516 * xi**2
                               + 0.2843 * xi**3 - 0.1015 * xi**4)


def plate_gid(j, k):
    """Grid on the chord line at spanwise row j and chordwise rib station k."""
    return 1 + j * 100 + k


def rib_gid(j, k, side):
    """A rib's contour grid: side -1 lower, +1 upper (the chord line is plate_gid)."""
    return 100000 + j * 100 + k + (0 if side < 0 else 50)


def fmt_grid(g, x, y, z):
    return f"GRID,{g},,{x:.6f},{y:.6f},{z:.6f}"


lines = [
    "$ plate_spar_wing: a plate-spar-and-rib wing (the kind aeroelastic workshops test).",
    "$ Units: N, mm, t (tonne), s. Written by tools/make_plate_spar_wing.py.",
    "SOL 103",
    "CEND",
    "TITLE = Plate spar and rib wing",
    "SPC = 1",
    "METHOD = 1",
    "BEGIN BULK",
    "$ Aluminium 7075 (plate, edge members, tip rod) and a nylon-like rib material.",
    "MAT1,1,71.7+3,,.33,2.81-9",
    "MAT1,2,1.7+3,,.35,1.15-9",
    "PSHELL,1,1,2.25,1,,1",
    "PSHELL,2,2,3.0,2,,2",
    "$ Edge members: 3 mm aluminium rods; tip rod: 6 mm.",
    "PBEAML,3,1,,ROD",
    ",1.5",
    "PBEAML,4,1,,ROD",
    ",3.0",
    "EIGRL,1,,,8",
]
rib_rows = [j for j in range(NY + 1) if j % RIB_EVERY == 0]
# Chord-line grids: every plate station on every row; the rib-only chord stations (the
# leading and trailing regions) only on rib rows; the leading edge on every row (the edge
# member's grids).
for j in range(NY + 1):
    y = DY * j
    for k, x in enumerate(RIB_X):
        on_plate = x in PLATE_X
        if on_plate or j in rib_rows or k == LE:
            lines.append(fmt_grid(plate_gid(j, k), x, y, 0.0))
    # The trailing-edge member runs on the upper trailing-edge corner.
    if j not in rib_rows:
        lines.append(fmt_grid(rib_gid(j, TE, +1), CHORD, y, half_thickness(CHORD)))
for j in rib_rows:
    y = DY * j
    for k, x in enumerate(RIB_X):
        t = half_thickness(x)
        if k == LE:
            continue  # the nose closes on the chord-line grid
        lines.append(fmt_grid(rib_gid(j, k, -1), x, y, -t))
        lines.append(fmt_grid(rib_gid(j, k, +1), x, y, t))

eid = 1
plate_k = [k for k, x in enumerate(RIB_X) if x in PLATE_X]
for j in range(NY):
    for a, b in zip(plate_k[:-1], plate_k[1:]):
        lines.append(f"CQUAD4,{eid},1,{plate_gid(j, a)},{plate_gid(j, b)},"
                     f"{plate_gid(j + 1, b)},{plate_gid(j + 1, a)}")
        eid += 1
# Ribs: quads between the chord line and each contour; the nose as two triangles.
eid = 10001
for j in rib_rows:
    for side in (-1, +1):
        for k in range(len(RIB_X) - 1):
            if k == LE:
                lines.append(f"CTRIA3,{eid},2,{plate_gid(j, 0)},{plate_gid(j, 1)},"
                             f"{rib_gid(j, 1, side)}")
            else:
                lines.append(f"CQUAD4,{eid},2,{plate_gid(j, k)},{plate_gid(j, k + 1)},"
                             f"{rib_gid(j, k + 1, side)},{rib_gid(j, k, side)}")
            eid += 1
# Edge members, one CBEAM per plate element, orientation vector up.
eid = 20001
for j in range(NY):
    lines.append(f"CBEAM,{eid},3,{plate_gid(j, LE)},{plate_gid(j + 1, LE)},0.,0.,1.")
    lines.append(f"CBEAM,{eid + 1},3,{rib_gid(j, TE, +1)},{rib_gid(j + 1, TE, +1)},0.,0.,1.")
    eid += 2

# The tip rod: slanted, from 50 mm ahead of the leading edge at y = 545 to 50 mm behind the
# trailing edge at y = 555, six CBEAMs; a 10 g CONM2 at each end.
rod = []
for r in range(7):
    t = r / 6
    rod.append((200001 + r, -50.0 + 200.0 * t, 545.0 + 10.0 * t, 0.0))
for g, x, y, z in rod:
    lines.append(fmt_grid(g, x, y, z))
eid = 30001
for (ga, *_), (gb, *_) in zip(rod[:-1], rod[1:]):
    lines.append(f"CBEAM,{eid},4,{ga},{gb},0.,0.,1.")
    eid += 1
lines.append(f"CONM2,30101,{rod[0][0]},,1.0-5")
lines.append(f"CONM2,30102,{rod[-1][0]},,1.0-5")
# Marker grids of no element, tied to the tip.
markers = [(210001, 0.0, SPAN, 0.0), (210002, CHORD, SPAN, 0.0), (210003, AXIS_X, SPAN, 20.0)]
for g, x, y, z in markers:
    lines.append(fmt_grid(g, x, y, z))
tip_row = NY
tip_rib = [plate_gid(tip_row, k) for k in range(len(RIB_X))]
tip_rib += [rib_gid(tip_row, k, s) for k in range(1, len(RIB_X)) for s in (-1, +1)]
dependents = tip_rib + [m[0] for m in markers]
# The rod's middle grid (at y = 550) is the independent grid: the rod's arms stay elastic.
fields = ["RBE2", "40001", str(rod[3][0]), "123456"] + [str(g) for g in dependents]
first, rest = fields[:9], fields[9:]
lines.append(",".join(first))
while rest:
    lines.append("," + ",".join(rest[:8]))
    rest = rest[8:]

# The deck's reference axis: an RBE3 per rib, reading its grids' translations.
for n, j in enumerate(rib_rows):
    y = DY * j
    ref = 9001 + n
    lines.append(fmt_grid(ref, AXIS_X, y, 0.0))
    grids = [plate_gid(j, k) for k in range(len(RIB_X))]
    grids += [rib_gid(j, k, s) for k in range(1, len(RIB_X)) for s in (-1, +1)]
    fields = ["RBE3", str(9001 + n), "", str(ref), "123456", "1.0", "123"] + [str(g) for g in grids]
    first, rest = fields[:9], fields[9:]
    lines.append(",".join(first))
    while rest:
        lines.append("," + ",".join(rest[:8]))
        rest = rest[8:]

# The root: the plate's root row, the root rib and the edge members' root grids.
root = [plate_gid(0, k) for k in range(len(RIB_X))]
root += [rib_gid(0, k, s) for k in range(1, len(RIB_X)) for s in (-1, +1)]
fields = ["SPC1", "1", "123456"] + [str(g) for g in root]
first, rest = fields[:9], fields[9:]
lines.append(",".join(first))
while rest:
    lines.append("," + ",".join(rest[:8]))
    rest = rest[8:]
lines.append("ENDDATA")

os.makedirs(here, exist_ok=True)
with open(os.path.join(here, "plate_spar_wing.bdf"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"wrote {os.path.join(here, 'plate_spar_wing.bdf')}")
