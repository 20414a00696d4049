# SPDX-License-Identifier: GPL-3.0-or-later
# Independent check of a partitioned mesh: reads the whole .vtu and the .pvtu's pieces with
# VTK's own readers, joins the pieces by their global node and hex numbers and compares them
# with the whole mesh node for node and hex for hex; checks that every hex lies in one piece,
# that pieces hold whole layers, and that "shared" and "owner_part" mark exactly the nodes
# several pieces hold. Prints "joined P pieces: N nodes, M hexes" or the first difference and
# exits 1. Usage: join_pvtu.py WHOLE.vtu PARTS.pvtu
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read(path, reader_type):
    reader = reader_type()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def arrays(grid):
    connectivity = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 8)
    data = lambda where, name: vtk_to_numpy(where.GetArray(name))
    return vtk_to_numpy(grid.GetPoints().GetData()), connectivity, data


def fail(message):
    print(message)
    sys.exit(1)


def main(whole_path, pvtu_path):
    whole = read(whole_path, vtk.vtkXMLUnstructuredGridReader)
    points, hexes, data = arrays(whole)
    level = data(whole.GetPointData(), "level")
    layer = data(whole.GetCellData(), "layer")
    sources = [p.get("Source") for p in ET.parse(pvtu_path).getroot().iter("Piece")]
    merged = read(pvtu_path, vtk.vtkXMLPUnstructuredGridReader)
    if merged.GetNumberOfCells() != len(hexes):
        fail(f"the .pvtu holds {merged.GetNumberOfCells()} cells, the whole mesh {len(hexes)}")
    seen_hex = np.zeros(len(hexes), int)
    pieces_of_node = [set() for _ in range(len(points))]
    marks = []  # per piece: its nodes' global numbers, "shared" and "owner_part"
    for part, source in enumerate(sources):
        grid = read(os.path.join(os.path.dirname(pvtu_path), source), vtk.vtkXMLUnstructuredGridReader)
        p, c, d = arrays(grid)
        node = d(grid.GetPointData(), "global_node_id")
        hex_id = d(grid.GetCellData(), "global_hex_id")
        if not np.array_equal(p, points[node]):
            fail(f"piece {part}: a node's position differs from the whole mesh's")
        if not np.array_equal(d(grid.GetPointData(), "level"), level[node]):
            fail(f"piece {part}: a node's level differs")
        if not np.array_equal(node[c], hexes[hex_id]):
            fail(f"piece {part}: a hex's nodes differ from the whole mesh's")
        if not np.array_equal(d(grid.GetCellData(), "layer"), layer[hex_id]):
            fail(f"piece {part}: a hex's layer differs")
        if set(np.nonzero(np.isin(layer, np.unique(layer[hex_id])))[0]) != set(hex_id):
            fail(f"piece {part}: holds part of a layer")
        seen_hex[hex_id] += 1
        for v in node:
            pieces_of_node[v].add(part)
        marks.append((node, d(grid.GetPointData(), "shared"), d(grid.GetPointData(), "owner_part")))
    if not np.all(seen_hex == 1):
        fail(f"{np.count_nonzero(seen_hex != 1)} hexes are in no piece or in several")
    if any(not holders for holders in pieces_of_node):
        fail("a node of the whole mesh is in no piece")
    for part, (node, shared, owner) in enumerate(marks):
        for v, s, o in zip(node, shared, owner):
            holders = pieces_of_node[v]
            if s != (len(holders) > 1) or o != min(holders):
                fail(f"piece {part}: node {v} is held by pieces {sorted(holders)} but marked shared {s}, owner {o}")
    print(f"joined {len(sources)} pieces: {len(points)} nodes, {len(hexes)} hexes")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
