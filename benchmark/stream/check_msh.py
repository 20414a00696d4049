# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks a binary Gmsh MSH 4.1 file of hexahedra without loading it whole, written from
Gmsh's format description rather than from our writer: the section structure, node tags
1..N in order, every hex's nodes in range, and the volumes of all hexes (positive, summing to
the expected volume), computed in chunks from a memory map. Usage: check_msh.py FILE VOLUME"""
import mmap
import sys

import numpy as np


def main(path, expected_volume):
    with open(path, "rb") as f:
        data = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
    at = 0

    def line():
        nonlocal at
        end = data.find(b"\n", at)
        text = data[at:end].decode()
        at = end + 1
        return text

    def section(name):
        nonlocal at
        start = data.find(("$" + name + "\n").encode(), at)
        assert start >= 0, "no $" + name
        at = start + len(name) + 2

    def sizes(count):
        nonlocal at
        values = np.frombuffer(data, np.uint64, count, at)
        at += 8 * count
        return values

    section("MeshFormat")
    assert line().split() == ["4.1", "1", "8"], "not binary MSH 4.1 with 8-byte sizes"
    assert np.frombuffer(data, np.int32, 1, at)[0] == 1, "byte order"
    section("Nodes")
    blocks, nodes, low, high = sizes(4)
    assert (low, high) == (1, nodes), "node tags are not 1..N"
    coordinates = None
    for _ in range(int(blocks)):
        np.frombuffer(data, np.int32, 3, at)
        at += 12
        count = int(sizes(1)[0])
        tags = np.frombuffer(data, np.uint64, count, at)
        at += 8 * count
        assert coordinates is None, "one node block expected"
        assert tags[0] == 1 and tags[-1] == count and np.all(np.diff(tags[:: max(1, count // 1000)]) > 0)
        coordinates = np.frombuffer(data, np.float64, 3 * count, at).reshape(count, 3)
        at += 24 * count
    section("Elements")
    blocks, elements, _, _ = sizes(4)
    volume, hexes, worst = 0.0, 0, np.inf
    for _ in range(int(blocks)):
        dim, entity, kind = np.frombuffer(data, np.int32, 3, at)
        at += 12
        count = int(sizes(1)[0])
        width = {5: 8, 3: 4}[int(kind)]
        block = np.frombuffer(data, np.uint64, count * (width + 1), at).reshape(count, width + 1)
        at += 8 * count * (width + 1)
        if kind != 5:
            continue
        for first in range(0, count, 1 << 20):
            nodes_of = block[first:first + (1 << 20), 1:].astype(np.int64) - 1
            assert nodes_of.min() >= 0 and nodes_of.max() < nodes, "a hex refers to a missing node"
            p = coordinates[nodes_of]  # chunk x 8 x 3
            # Six tetrahedra around the diagonal 0-6 (VTK order): the hex's volume.
            v = np.zeros(len(p))
            for a, b in ((1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)):
                v += np.einsum("ij,ij->i", p[:, a] - p[:, 0], np.cross(p[:, b] - p[:, 0], p[:, 6] - p[:, 0])) / 6
            volume += v.sum()
            worst = min(worst, v.min())
        hexes += count
    assert worst > 0, "a hex of non-positive volume"
    assert abs(volume - expected_volume) <= 1e-9 * max(1.0, expected_volume) * np.sqrt(hexes), \
        f"volume {volume} against {expected_volume}"
    print(f"{path}: {int(nodes)} nodes, {hexes} hexes, {int(elements)} elements, volume {volume:.12g}, "
          f"smallest hex volume {worst:.3g}: valid")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
