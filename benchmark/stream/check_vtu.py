# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads a .vtu with VTK (an independent reader) and prints its counts, VTK's own smallest
hexahedron scaled Jacobian (vtkMeshQuality) and the total volume (vtkCellSizeFilter); exits 1
when a count differs from the expected ones or VTK finds a hex of non-positive scaled
Jacobian. Usage: check_vtu.py FILE POINTS HEXES MIN_SCALED_JACOBIAN"""
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main(path, points, hexes, min_scaled_jacobian):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    sj = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    size = vtk.vtkCellSizeFilter()
    size.SetInputData(grid)
    size.ComputeVolumeOn()
    size.Update()
    volume = vtk_to_numpy(size.GetOutput().GetCellData().GetArray("Volume")).sum()
    print(f"{path}: {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells, VTK's smallest scaled "
          f"Jacobian {sj.min():.9g} (the report's {min_scaled_jacobian:.9g}), volume {volume:.9g}")
    ok = grid.GetNumberOfPoints() == points and grid.GetNumberOfCells() == hexes and sj.min() > 0
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]))
