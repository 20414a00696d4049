// SPDX-License-Identifier: GPL-3.0-or-later
// The CAD test solids, built with OpenCASCADE's modelling API: the sweepable ones of the CAD
// issue (box, cylinder, plate with holes, 270-degree revolve, pipe, loft, turned shaft, B-spline
// caps, tangent extra vertex, a bent bar, solids sharing faces) and the ones no one-to-one sweep meshes.
// Shared by test/test_cad.cpp and benchmark/bench_cad.cpp.
#ifndef SWEEP_MESHER_3_BENCHMARK_CAD_SOLIDS_H
#define SWEEP_MESHER_3_BENCHMARK_CAD_SOLIDS_H

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GeomAPI_PointsToBSpline.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <gp_Circ.hxx>
#include <array>
#include <cmath>
#include <vector>

namespace cad_solids {

inline const double pi = std::acos(-1.0);

// A B-spline face through a bumpy grid over [0,10] x [0,8].
inline TopoDS_Face bspline_face(double z0) {
  TColgp_Array2OfPnt grid(1, 5, 1, 4);
  for (int i = 1; i <= 5; ++i)
    for (int j = 1; j <= 4; ++j)
      grid(i, j) = gp_Pnt(2.5 * (i - 1), 8.0 * (j - 1) / 3, z0 + 0.6 * std::sin(i * 1.3) * std::cos(j * 0.9));
  const Handle(Geom_BSplineSurface) s = GeomAPI_PointsToBSplineSurface(grid).Surface();
  return BRepBuilderAPI_MakeFace(s, 1e-7).Face();
}

inline TopoDS_Shape box() { return BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 12, 8).Shape(); }
inline TopoDS_Shape cylinder() { return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 5, 12).Shape(); }
inline TopoDS_Shape plate_with_holes() {
  TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 40, 24, 5).Shape();
  for (const auto& h : {std::array<double, 3>{10, 8, 3}, {28, 14, 4}, {12, 17, 2}})
    plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h[0], h[1], -1), gp_Dir(0, 0, 1)), h[2], 10).Shape()).Shape();
  return plate;
}
// A ring profile revolved by 270 degrees about z, its top cut by a sphere about the origin
// and its outside grooved by a torus: planes, cylinders, a sphere and a torus link the caps.
inline TopoDS_Shape revolve_270() {
  const TopoDS_Wire profile =
      BRepBuilderAPI_MakePolygon(gp_Pnt(4, 0, 0), gp_Pnt(8, 0, 0), gp_Pnt(8, 0, 12), gp_Pnt(4, 0, 12), true).Wire();
  TopoDS_Shape ring = BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeFace(profile).Face(), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)),
                                            1.5 * pi).Shape();
  ring = BRepAlgoAPI_Common(ring, BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 10).Shape()).Shape();
  return BRepAlgoAPI_Cut(ring, BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 3), gp_Dir(0, 0, 1)), 8, 1.5).Shape()).Shape();
}
// A square profile with a round hole swept along a B-spline.
inline TopoDS_Shape pipe() {
  TColgp_Array1OfPnt points(1, 4);
  points(1) = gp_Pnt(0, 0, 0);
  points(2) = gp_Pnt(0, 6, 20);
  points(3) = gp_Pnt(12, 10, 40);
  points(4) = gp_Pnt(25, 10, 50);
  const Handle(Geom_BSplineCurve) spline = GeomAPI_PointsToBSpline(points).Curve();
  const TopoDS_Wire spine = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(spline).Edge()).Wire();
  const TopoDS_Wire square =
      BRepBuilderAPI_MakePolygon(gp_Pnt(-4, -4, 0), gp_Pnt(4, -4, 0), gp_Pnt(4, 4, 0), gp_Pnt(-4, 4, 0), true).Wire();
  BRepBuilderAPI_MakeFace face(square);
  const gp_Circ circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1.5);
  face.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(circle).Edge()).Wire().Reversed()));
  BRepOffsetAPI_MakePipe pipe(spine, face.Face());
  pipe.Build();
  return pipe.Shape();
}
// A loft from a square to an off-centre circle: caps that no affine map takes to each other.
inline TopoDS_Shape loft() {
  const TopoDS_Wire square =
      BRepBuilderAPI_MakePolygon(gp_Pnt(-6, -6, 0), gp_Pnt(6, -6, 0), gp_Pnt(6, 6, 0), gp_Pnt(-6, 6, 0), true).Wire();
  const TopoDS_Wire circle =
      BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(1, 0, 15), gp_Dir(0, 0, 1)), 4)).Edge()).Wire();
  BRepOffsetAPI_ThruSections loft(true, true);
  loft.AddWire(square);
  loft.AddWire(circle);
  loft.Build();
  return loft.Shape();
}
// A turned shaft: a cylinder, a cone and a thinner cylinder between two disks.
inline TopoDS_Shape shaft() {
  BRepBuilderAPI_MakePolygon p;
  for (const auto& xz : {std::array<double, 2>{0, 0}, {10, 0}, {10, 20}, {6, 30}, {6, 50}, {0, 50}}) p.Add(gp_Pnt(xz[0], 0, xz[1]));
  p.Close();
  return BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeFace(p.Wire()).Face(), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2 * pi).Shape();
}
// A bumpy B-spline face extruded along z: B-spline caps, sides that are surfaces of extrusion.
inline TopoDS_Shape bspline_caps() { return BRepPrimAPI_MakePrism(bspline_face(0), gp_Vec(0, 0, 6)).Shape(); }
// A prism over a rectangle whose bottom side is two collinear edges: its caps have five edges,
// two of which meet tangentially.
inline TopoDS_Shape tangent_vertex() {
  BRepBuilderAPI_MakePolygon p;
  for (const auto& xz : {std::array<double, 2>{0, 0}, {7, 0}, {16, 0}, {16, 10}, {0, 10}}) p.Add(gp_Pnt(xz[0], 0, xz[1]));
  p.Close();
  return BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(p.Wire()).Face(), gp_Vec(0, 12, 0)).Shape();
}
inline TopoDS_Shape tetrahedron() {
  const gp_Pnt p[4] = {gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0), gp_Pnt(0, 10, 0), gp_Pnt(0, 0, 10)};
  BRepBuilderAPI_Sewing sewing;
  for (const auto& t : {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})
    sewing.Add(BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakePolygon(p[t[0]], p[t[1]], p[t[2]], true).Wire()).Face());
  sewing.Perform();
  return BRepBuilderAPI_MakeSolid(TopoDS::Shell(sewing.SewedShape())).Solid();
}
inline TopoDS_Shape cube_with_crossing_holes() {
  TopoDS_Shape cube = BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, -10), 20, 20, 20).Shape();
  for (const gp_Dir& d : {gp_Dir(1, 0, 0), gp_Dir(0, 1, 0), gp_Dir(0, 0, 1)})
    cube = BRepAlgoAPI_Cut(cube, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0).Translated(gp_Vec(d) * -12), d), 4, 24).Shape()).Shape();
  return cube;
}
inline TopoDS_Shape stepped_cylinder() {
  return BRepAlgoAPI_Fuse(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 8, 10).Shape(),
                          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 10), gp_Dir(0, 0, 1)), 5, 10).Shape()).Shape();
}
// A rectangular bar bent through a quarter circle, its coplanar faces unified: each flat side
// is one face running past the straight, bent and straight faces of the inner and outer sides.
inline TopoDS_Shape bent_bar() {
  BRepBuilderAPI_MakeWire spine;
  spine.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(0, 0, 8)).Edge());
  spine.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(gp_Pnt(0, 0, 8), gp_Vec(0, 0, 1), gp_Pnt(3, 0, 11)).Value()).Edge());
  spine.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(3, 0, 11), gp_Pnt(11, 0, 11)).Edge());
  const TopoDS_Wire profile =
      BRepBuilderAPI_MakePolygon(gp_Pnt(-2, -1.5, 0), gp_Pnt(2, -1.5, 0), gp_Pnt(2, 1.5, 0), gp_Pnt(-2, 1.5, 0), true).Wire();
  BRepOffsetAPI_MakePipe pipe(spine.Wire(), BRepBuilderAPI_MakeFace(profile).Face());
  pipe.Build();
  ShapeUpgrade_UnifySameDomain unify(pipe.Shape(), true, true, false);
  unify.Build();
  return unify.Shape();
}

// Solids that share faces (OpenCASCADE's general fuse makes them share them).
inline TopoDS_Shape glued(const std::vector<TopoDS_Shape>& solids) {
  TopTools_ListOfShape arguments;
  for (const auto& s : solids) arguments.Append(s);
  BRepAlgoAPI_BuilderAlgo builder;
  builder.SetArguments(arguments);
  builder.Build();
  return builder.Shape();
}
inline TopoDS_Shape two_boxes() {
  return glued({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 8, 6).Shape(), BRepPrimAPI_MakeBox(gp_Pnt(10, 0, 0), 7, 8, 6).Shape()});
}
// A box and a half cylinder on its +x face: the half cylinder sweeps only along y, between its
// half disks, so the face they share must link in the box too.
inline TopoDS_Shape box_and_half_cylinder() {
  return glued({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 8, 6).Shape(),
                BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 0, 3), gp_Dir(0, 1, 0), gp_Dir(0, 0, 1)), 3, 8, pi).Shape()});
}

// Three cylinders stacked along z (0 to 6, 6 to 15, 15 to 20): the middle one shares both caps.
inline TopoDS_Shape stacked_cylinders() {
  return glued({BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 5, 6).Shape(),
                BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 6), gp_Dir(0, 0, 1)), 5, 9).Shape(),
                BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 15), gp_Dir(0, 0, 1)), 5, 5).Shape()});
}

} // namespace cad_solids

#endif
