# SPDX-License-Identifier: GPL-3.0-or-later
# Independent reader for the quadratic writers' node orders: loads a mesh with VTK's readers
# (.vtu, .vtk, and Exodus II through vtkExodusIIReader, its side sets too) or with Gmsh (.msh)
# and prints, for every cell, each node's coordinates with the parametric position that the
# reader's own element definition gives that node (VTK's GetParametricCoords, Gmsh's element
# properties), mapped to [-1,1]. The C++ test checks that the point is the known map of that
# position. For Exodus, also the size of each node set (netCDF4).
# Usage: quadratic_nodes.py vtk|gmsh|exodus FILE
# Output: "cell TYPE NODES" then NODES lines "x y z r s t" (t = 0 for surface cells);
# Exodus: then "nodeset NAME SIZE" lines.
import sys


def print_cell(kind, rows):
    lines = [f"cell {kind} {len(rows)}"]
    lines += [" ".join(repr(float(v)) for v in row) for row in rows]
    print("\n".join(lines))


def print_vtk_grid(grid):
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        pc = cell.GetParametricCoords()
        rows = []
        for k in range(cell.GetNumberOfPoints()):
            x = grid.GetPoint(cell.GetPointId(k))
            r = [2 * pc[3 * k + d] - 1 for d in range(3)]
            if cell.GetCellDimension() == 2:
                r[2] = 0.0
            rows.append(list(x) + r)
        print_cell(f"vtk{grid.GetCellType(c)}", rows)


def read_vtk(path):
    import vtk

    if path.endswith(".vtu"):
        reader = vtk.vtkXMLUnstructuredGridReader()
    else:
        reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    print_vtk_grid(reader.GetOutput())


def read_exodus(path):
    import netCDF4
    import vtk

    reader = vtk.vtkExodusIIReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    for kind in (reader.ELEM_BLOCK, reader.SIDE_SET):
        for i in range(reader.GetNumberOfObjects(kind)):
            reader.SetObjectStatus(kind, i, 1)
    reader.Update()
    # The element blocks, then each side set's faces as VTK makes them from its side numbers.
    for group in (0, 4):
        blocks = reader.GetOutput().GetBlock(group)
        for j in range(blocks.GetNumberOfBlocks()):
            print_vtk_grid(blocks.GetBlock(j))
    # The node sets' sizes, from the file itself.
    with netCDF4.Dataset(path) as nc:
        names = nc.variables["ns_names"]
        names.set_auto_mask(False)
        for k, row in enumerate(names[:]):
            print(f"nodeset {b''.join(row).decode('ascii')} {nc.variables[f'node_ns{k + 1}'].shape[0]}")


def read_gmsh(path):
    import gmsh

    gmsh.initialize(["gmsh", "-v", "0"])
    gmsh.open(path)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = {int(t): coords[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    for dim in (3, 2):
        types, _, nodes = gmsh.model.mesh.getElements(dim)
        for kind, block in zip(types, nodes):
            _, _, _, count, local, _ = gmsh.model.mesh.getElementProperties(kind)
            for e in range(len(block) // count):
                rows = []
                for k in range(count):
                    r = [float(local[dim * k + d]) for d in range(dim)] + [0.0] * (3 - dim)
                    rows.append(list(xyz[int(block[e * count + k])]) + r)
                print_cell(f"gmsh{kind}", rows)
    gmsh.finalize()


if __name__ == "__main__":
    readers = {"vtk": read_vtk, "gmsh": read_gmsh, "exodus": read_exodus}
    if len(sys.argv) != 3 or sys.argv[1] not in readers:
        sys.exit("usage: quadratic_nodes.py vtk|gmsh|exodus FILE")
    readers[sys.argv[1]](sys.argv[2])
