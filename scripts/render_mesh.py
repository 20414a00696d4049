# SPDX-License-Identifier: GPL-3.0-or-later
# Renders a hex mesh written by sweep_mesh (.vtu with cell data scaled_jacobian, point data
# level) to PNG with VTK offscreen: the outer surface, a cut through the middle that shows the
# inner hexes, and one level surface (sweep_mesh --layer) inside the translucent volume.
import argparse
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

WIDTH, HEIGHT = 800, 600
# Above this many faces the mesh lines would be closer than about 3 pixels: drawn, they turn the
# picture dark and the PNG large, so the faces are drawn alone.
MAX_EDGED_FACES = 20000


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit(f"render_mesh: {path} has no cells")
    return grid


def sweep_frame(grid):
    """Centre, up (along the sweep) and cut normal from the centroids of the levels.

    A curved path lies close to a plane: the cut is that plane, so that it runs along the whole
    sweep. A straight path leaves the plane free: any plane through it will do."""
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    level_array = grid.GetPointData().GetArray("level")
    if level_array is None:
        sys.exit("render_mesh: the mesh has no point data 'level' (write it with sweep_mesh)")
    levels = vtk_to_numpy(level_array)
    centroids = np.array([points[levels == k].mean(axis=0) for k in np.unique(levels)])
    centre = centroids.mean(axis=0)
    _, sigma, axes = np.linalg.svd(centroids - centre, full_matrices=False)
    up = axes[0] if sigma[0] > 0 else np.array([0.0, 0.0, 1.0])
    if sigma[0] > 0 and sigma[1] > 1e-2 * sigma[0]:
        normal = axes[2]
    else:
        least = np.argmin(np.abs(up))
        normal = np.cross(up, np.eye(3)[least])
    if up @ (centroids[-1] - centroids[0]) < 0:
        up = -up
    return centre, up / np.linalg.norm(up), normal / np.linalg.norm(normal)


def lookup_table():
    """Scaled Jacobian from red (0) to blue (1); negative values (inverted corners) black."""
    table = vtk.vtkLookupTable()
    table.SetHueRange(0.0, 0.667)
    table.SetSaturationRange(0.85, 0.85)
    table.SetValueRange(1.0, 1.0)
    table.SetNumberOfTableValues(256)
    table.SetTableRange(0.0, 1.0)
    table.SetBelowRangeColor(0.05, 0.05, 0.05, 1.0)
    table.UseBelowRangeColorOn()
    table.Build()
    return table


def group_table(count):
    """One distinct colour per boundary group (index 0 .. count - 1)."""
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(max(count, 1))
    table.SetTableRange(-0.5, max(count, 1) - 0.5)
    colours = [(0.89, 0.10, 0.11), (0.22, 0.49, 0.72), (0.30, 0.69, 0.29), (0.60, 0.31, 0.64),
               (1.00, 0.50, 0.00), (0.90, 0.80, 0.20), (0.65, 0.34, 0.16), (0.97, 0.51, 0.75),
               (0.40, 0.76, 0.65), (0.55, 0.63, 0.80), (0.65, 0.85, 0.33), (0.60, 0.60, 0.60)]
    for i in range(max(count, 1)):
        table.SetTableValue(i, *colours[i % len(colours)], 1.0)
    table.Build()
    return table


def group_legend(names, table):
    legend = vtk.vtkLegendBoxActor()
    legend.SetNumberOfEntries(len(names))
    square = vtk.vtkCubeSource()
    square.Update()
    for i, name in enumerate(names):
        legend.SetEntry(i, square.GetOutput(), name, table.GetTableValue(i)[:3])
    legend.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    legend.GetPositionCoordinate().SetValue(0.78, 0.55)
    legend.GetPosition2Coordinate().SetCoordinateSystemToNormalizedViewport()
    legend.GetPosition2Coordinate().SetValue(0.2, 0.4)
    legend.UseBackgroundOff()
    legend.BorderOff()
    legend.GetEntryTextProperty().SetColor(0.1, 0.1, 0.1)
    return legend


def surface_actor(data, array, table, edges=True, opacity=1.0, cell_data=True):
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputData(data)
    surface.Update()
    edges = edges and surface.GetOutput().GetNumberOfCells() <= MAX_EDGED_FACES
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    if array is None:
        mapper.ScalarVisibilityOff()
    else:
        if cell_data:
            mapper.SetScalarModeToUseCellFieldData()
        else:
            mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(array)
        mapper.SetLookupTable(table)
        mapper.UseLookupTableScalarRangeOn()
        mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetOpacity(opacity)
    if edges:
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.15, 0.15, 0.15)
        prop.SetLineWidth(1.0)
    return actor


def scalar_bar(table, title):
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(6)
    bar.SetLabelFormat("%.1f")
    bar.SetPosition(0.88, 0.1)
    bar.SetWidth(0.08)
    bar.SetHeight(0.8)
    bar.SetDrawBelowRangeSwatch(True)
    bar.SetBelowRangeAnnotation("below 0")
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty(),
                 bar.GetAnnotationTextProperty()):
        text.SetColor(0.1, 0.1, 0.1)
        text.SetFontSize(14)
        text.ItalicOff()
        text.BoldOff()
        text.ShadowOff()
    return bar


def caption(text):
    actor = vtk.vtkTextActor()
    actor.SetInput(text)
    actor.SetPosition(12, HEIGHT - 32)
    prop = actor.GetTextProperty()
    prop.SetFontSize(18)
    prop.SetColor(0.1, 0.1, 0.1)
    return actor


def render(actors, overlays, centre, up, view, path):
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    for a in actors + overlays:
        renderer.AddActor(a)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre + view))
    camera.SetViewUp(*up)
    renderer.ResetCamera()
    # Coincident edges and faces: push the faces back so that the mesh lines stay visible.
    vtk.vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(WIDTH, HEIGHT)
    window.SetMultiSamples(4)
    window.AddRenderer(renderer)
    window.Render()

    image = vtk.vtkWindowToImageFilter()
    image.SetInput(window)
    image.ReadFrontBufferOff()
    image.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetCompressionLevel(9)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
    window.Finalize()


def view_direction(up, normal, azimuth, elevation):
    """A camera offset: from the cut normal, turned about the sweep axis, raised towards it."""
    side = np.cross(up, normal)
    a, e = np.radians(azimuth), np.radians(elevation)
    d = np.cos(e) * (np.cos(a) * normal + np.sin(a) * side) + np.sin(e) * up
    return d / np.linalg.norm(d)


def keep_half(grid, centre, normal):
    """The hexes entirely on the back side of the plane: whole hexes, as the paper shows them."""
    plane = vtk.vtkPlane()
    plane.SetOrigin(*centre)
    plane.SetNormal(*normal)
    extract = vtk.vtkExtractGeometry()
    extract.SetInputData(grid)
    extract.SetImplicitFunction(plane)
    extract.ExtractInsideOn()
    extract.ExtractBoundaryCellsOff()
    extract.Update()
    return extract.GetOutput()


def quad_quality(level):
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(level)
    quality.SetQuadQualityMeasureToScaledJacobian()
    quality.Update()
    out = quality.GetOutput()
    out.GetCellData().GetArray("Quality").SetName("quad_scaled_jacobian")
    return out


def main():
    parser = argparse.ArgumentParser(description="Renders a sweep_mesh .vtu to PNG offscreen.")
    parser.add_argument("mesh", help="hex mesh (.vtu) written by sweep_mesh")
    parser.add_argument("--title", default="", help="caption at the top left")
    parser.add_argument("--outer", metavar="PNG", help="the outer surface by scaled Jacobian")
    parser.add_argument("--cut", metavar="PNG", help="the hexes behind a plane through the middle")
    parser.add_argument("--level", nargs=2, metavar=("LEVEL.vtu", "PNG"),
                        help="a level surface (sweep_mesh --layer K) inside the volume")
    parser.add_argument("--level-title", help="caption of the level figure (default: --title)")
    parser.add_argument("--groups", metavar="PNG",
                        help="the boundary coloured by group, from MESH_boundary.vtu beside MESH")
    parser.add_argument("--azimuth", type=float, default=35.0, help="degrees about the sweep")
    parser.add_argument("--elevation", type=float, default=20.0, help="degrees towards it")
    args = parser.parse_args()

    grid = read_vtu(args.mesh)
    centre, up, normal = sweep_frame(grid)
    view = view_direction(up, normal, args.azimuth, args.elevation)
    table = lookup_table()
    bar = scalar_bar(table, "scaled\nJacobian")
    title = args.title

    if args.outer:
        render([surface_actor(grid, "scaled_jacobian", table)],
               [bar, caption(title)], centre, up, view, args.outer)
    if args.cut:
        half = keep_half(grid, centre, normal)
        if half.GetNumberOfCells() == 0:
            sys.exit("render_mesh: the cut keeps no hexahedron")
        ghost = surface_actor(grid, None, table, edges=False, opacity=0.12)
        ghost.GetProperty().SetColor(0.6, 0.6, 0.6)
        render([surface_actor(half, "scaled_jacobian", table), ghost],
               [bar, caption(title + " (cut)")], centre, up, view, args.cut)
    if args.groups:
        boundary = read_vtu(args.mesh[:-len(".vtu")] + "_boundary.vtu")
        fields = boundary.GetFieldData()
        named = [(int(fields.GetArray(i).GetTuple1(0)), fields.GetArray(i).GetName())
                 for i in range(fields.GetNumberOfArrays())]
        names = [name for _, name in sorted(named)]
        groups = group_table(len(names))
        render([surface_actor(boundary, "group", groups)],
               [group_legend(names, groups), caption(title + ": boundary groups")],
               centre, up, view, args.groups)
    if args.level:
        level = quad_quality(read_vtu(args.level[0]))
        ghost = surface_actor(grid, None, table, edges=False, opacity=0.15)
        ghost.GetProperty().SetColor(0.6, 0.6, 0.6)
        level_bar = scalar_bar(table, "quad\nscaled\nJacobian")
        # Look at the level from above its plane, tilted: the sweep axis is its normal.
        level_view = view_direction(up, normal, args.azimuth, 50.0)
        render([surface_actor(level, "quad_scaled_jacobian", table), ghost],
               [level_bar, caption(args.level_title or title)], centre, up, level_view, args.level[1])


if __name__ == "__main__":
    main()
