# SPDX-License-Identifier: GPL-3.0-or-later
# Independent reader for the writer tests: loads a mesh file with meshio or with VTK's own
# readers and prints points, cells and data arrays as plain text for the C++ test to compare.
# Usage: read_mesh.py meshio|vtk FILE... (one launch for several files: imports are slow)
import sys

import numpy as np


def number(value):
    if isinstance(value, (np.integer, int)):
        return str(int(value))
    return repr(float(value))


def print_mesh(points, cells, point_data, cell_data, field_data):
    out = [f"points {len(points)}"]
    out += [" ".join(number(x) for x in p) for p in points]
    out.append(f"cells {len(cells)}")
    out += [kind + " " + " ".join(str(int(i)) for i in nodes) for kind, nodes in cells]
    for where, arrays in (("point", point_data), ("cell", cell_data)):
        for name, values in arrays.items():
            values = np.asarray(values)
            components = 1 if values.ndim == 1 else values.shape[1]
            out.append(f"data {where} {name} {len(values)} {components} {values.dtype.name}")
            out += [" ".join(number(x) for x in np.atleast_1d(row)) for row in values]
    for name, values in field_data.items():
        out.append(f"field {name} " + " ".join(number(x) for x in np.atleast_1d(values)))
    out.append("end")
    print("\n".join(out))


def read_with_meshio(path):
    import meshio

    mesh = meshio.read(path)
    cells = [(block.type, row) for block in mesh.cells for row in block.data]
    cell_data = {name: np.concatenate(blocks) for name, blocks in mesh.cell_data.items()}
    print_mesh(mesh.points, cells, mesh.point_data, cell_data, mesh.field_data)


def read_with_vtk(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    if path.endswith(".vtu"):
        reader = vtk.vtkXMLUnstructuredGridReader()
    else:
        reader = vtk.vtkUnstructuredGridReader()
        reader.ReadAllScalarsOn()
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    if errors:
        sys.exit(f"VTK could not read {path}")
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData()) if grid.GetNumberOfPoints() else []
    names = {12: "hexahedron", 9: "quad"}
    cells = []
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        kind = names.get(grid.GetCellType(c), f"vtk{grid.GetCellType(c)}")
        cells.append((kind, [ids.GetId(k) for k in range(ids.GetNumberOfIds())]))

    def arrays(data):
        return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}

    print_mesh(points, cells, arrays(grid.GetPointData()), arrays(grid.GetCellData()), {})


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("meshio", "vtk"):
        sys.exit("usage: read_mesh.py meshio|vtk FILE...")
    for path in sys.argv[2:]:
        (read_with_meshio if sys.argv[1] == "meshio" else read_with_vtk)(path)
