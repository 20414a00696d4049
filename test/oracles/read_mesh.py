# SPDX-License-Identifier: GPL-3.0-or-later
# Independent reader for the writer tests: loads a mesh file with meshio or with VTK's own
# readers and prints points, cells and data arrays as plain text for the C++ test to compare.
# Usage: read_mesh.py meshio|vtk|exodus FILE... (one launch for several files: imports are slow)
# "exodus" reads an Exodus II file three ways: meshio (points, blocks, node sets, variables),
# netCDF4 (the names and the raw side sets) and VTK's Exodus reader (each side set's faces as
# it reconstructs them from its own side numbering).
import sys

import numpy as np


def number(value):
    if isinstance(value, (np.integer, int)):
        return str(int(value))
    return repr(float(value))


def print_mesh(points, cells, point_data, cell_data, field_data, sets=(), end=True):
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
    # sets: (kind, name, rows of integers)
    for kind, name, rows in sets:
        out.append(f"set {kind} {name} {len(rows)}")
        out += [" ".join(str(int(i)) for i in np.atleast_1d(row)) for row in rows]
    if end:
        out.append("end")
    print("\n".join(out))


def read_with_meshio(path):
    import meshio

    mesh = meshio.read(path)
    cells = [(block.type, row) for block in mesh.cells for row in block.data]
    cell_data = {name: np.concatenate(blocks) for name, blocks in mesh.cell_data.items()}
    sets = [("points", name, [[i] for i in values]) for name, values in mesh.point_sets.items()]
    sets += [("cells", name, [[b, i] for b, block in enumerate(blocks) if block is not None for i in block])
             for name, blocks in mesh.cell_sets.items()]
    print_mesh(mesh.points, cells, mesh.point_data, cell_data, mesh.field_data, sets)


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

    print_mesh(points, cells, arrays(grid.GetPointData()), arrays(grid.GetCellData()), arrays(grid.GetFieldData()))


def read_exodus(path):
    import meshio
    import netCDF4
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    mesh = meshio.read(path)
    cells = [(block.type, row) for block in mesh.cells for row in block.data]
    cell_data = {name: np.concatenate(blocks) for name, blocks in mesh.cell_data.items()}
    sets = [("nodeset", name, [[i] for i in values]) for name, values in mesh.point_sets.items()]

    with netCDF4.Dataset(path) as nc:
        def names(variable):
            if variable not in nc.variables:
                return []
            value = nc.variables[variable]
            value.set_auto_mask(False)
            return [b"".join(row).decode("ascii") for row in value[:]]

        for kind, variable in (("blocks", "eb_names"), ("sidesets", "ss_names"), ("nodesets", "ns_names")):
            sets.append(("names_" + kind, ",".join(names(variable)) or "-", []))
        for k, name in enumerate(names("ss_names")):
            if f"elem_ss{k + 1}" not in nc.variables:  # an empty side set has no lists
                sets.append(("sides", name, []))
                continue
            elements = nc.variables[f"elem_ss{k + 1}"][:]
            sides = nc.variables[f"side_ss{k + 1}"][:]
            sets.append(("sides", name, [[e, s] for e, s in zip(elements, sides)]))
        if "elem_num_map" in nc.variables:
            sets.append(("element_map", "-", [[i] for i in nc.variables["elem_num_map"][:]]))

    # VTK's reader turns each side set into cells over 1-based GlobalNodeId numbers.
    reader = vtk.vtkExodusIIReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    for kind in (reader.ELEM_BLOCK, reader.SIDE_SET):
        for i in range(reader.GetNumberOfObjects(kind)):
            reader.SetObjectStatus(kind, i, 1)
    reader.GenerateGlobalNodeIdArrayOn()
    reader.Update()
    side_sets = reader.GetOutput().GetBlock(4)
    for j in range(side_sets.GetNumberOfBlocks()):
        name = side_sets.GetMetaData(j).Get(vtk.vtkCompositeDataSet.NAME())
        grid = side_sets.GetBlock(j)
        rows = []
        if grid is not None and grid.GetNumberOfCells() > 0:
            ids = vtk_to_numpy(grid.GetPointData().GetArray("GlobalNodeId"))
            for c in range(grid.GetNumberOfCells()):
                cell = grid.GetCell(c)
                rows.append([ids[cell.GetPointId(k)] - 1 for k in range(cell.GetNumberOfPoints())])
        sets.append(("vtk_faces", name, rows))
    print_mesh(mesh.points, cells, mesh.point_data, cell_data, {}, sets)


if __name__ == "__main__":
    readers = {"meshio": read_with_meshio, "vtk": read_with_vtk, "exodus": read_exodus}
    if len(sys.argv) < 3 or sys.argv[1] not in readers:
        sys.exit("usage: read_mesh.py meshio|vtk|exodus FILE...")
    for path in sys.argv[2:]:
        readers[sys.argv[1]](path)
