#!/usr/bin/env python3
"""Write SHARPy's CASE.fem.h5 and CASE.aero.h5 from the JSON `fem2beam export --to sharpy`
writes (usage: python3 fem2beam_sharpy_h5.py CASE.json). Needs numpy and h5py.

Each dataset is the JSON field of the same name, under SHARPy's names and shapes; integer
fields are written as integers, `aero_node` as booleans, `m_distribution` as an ASCII byte
string and `airfoils` as a group of camber lines named "0", "1", ... Each file is written
beside the JSON under a temporary name and renamed when whole.
"""

import json
import os
import sys

import h5py
import numpy as np

INTEGERS = {
    "num_node_elem", "num_elem", "num_node", "connectivities", "elem_stiffness",
    "elem_mass", "boundary_conditions", "beam_number", "lumped_mass_nodes",
    "airfoil_distribution", "surface_distribution", "surface_m", "control_surface",
    "control_surface_type", "control_surface_chord",
}


def dataset(h5, name, value):
    if name == "airfoils":
        group = h5.create_group("airfoils")
        for i, line in enumerate(value):
            group.create_dataset(str(i), data=np.array(line, dtype=float))
    elif name == "m_distribution":
        h5.create_dataset(name, data=value.encode("ascii"))
    elif name == "aero_node":
        h5.create_dataset(name, data=np.array(value, dtype=bool))
    elif name in INTEGERS:
        h5.create_dataset(name, data=np.array(value, dtype=int))
    else:
        h5.create_dataset(name, data=np.array(value, dtype=float))


def write(path, fields):
    part = path + ".part"
    with h5py.File(part, "w") as h5:
        for name, value in fields.items():
            dataset(h5, name, value)
    os.replace(part, path)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: python3 fem2beam_sharpy_h5.py CASE.json")
    with open(sys.argv[1]) as f:
        case = json.load(f)
    if case.get("format") != "fem2beam-sharpy-case":
        sys.exit(sys.argv[1] + ": not a fem2beam SHARPy case")
    stem = os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])), case["case"])
    write(stem + ".fem.h5", case["fem"])
    print("wrote " + stem + ".fem.h5")
    if case.get("aero") is not None:
        write(stem + ".aero.h5", case["aero"])
        print("wrote " + stem + ".aero.h5")


if __name__ == "__main__":
    main()
