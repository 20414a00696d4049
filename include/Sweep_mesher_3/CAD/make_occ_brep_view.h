// SPDX-License-Identifier: GPL-3.0-or-later
// The Brep_view of an OpenCASCADE shape: its vertices, edges, faces and solids numbered in the
// order TopExp::MapShapes lists them, each face with its wires walked in (u,v) (pcurves) and
// the interior angle at each corner from the pcurves' tangents in the surface's metric.
#ifndef SWEEP_MESHER_3_CAD_MAKE_OCC_BREP_VIEW_H
#define SWEEP_MESHER_3_CAD_MAKE_OCC_BREP_VIEW_H

#include <Sweep_mesher_3/CAD/internal/before_opencascade.h>
#include <Sweep_mesher_3/Brep_view.h>
#include <Sweep_mesher_3/CAD/Occ_face_surface_3.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

// The shape, its numbered sub-shapes and their view. faces[f] is face f oriented FORWARD (its
// loops are walked as the surface's normal sees them); coedges[f][l][i] is coedge i of loop l
// of face f as the oriented edge whose pcurve it follows (a seam's two coedges differ).
struct Occ_brep_model {
  TopoDS_Shape shape;
  std::vector<TopoDS_Vertex> vertices;
  std::vector<TopoDS_Edge> edges;  // FORWARD
  std::vector<TopoDS_Face> faces;  // FORWARD
  std::vector<TopoDS_Shape> solids;
  std::vector<std::vector<std::vector<TopoDS_Edge>>> coedges;
  Brep_view view;
};

namespace internal {

inline Brep_view::Point occ_point(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

// The coedge's (u,v) tangent in its walking direction at its start (at_end false) or end.
inline gp_Vec2d coedge_uv_tangent(const TopoDS_Edge& coedge, const TopoDS_Face& face, bool at_end, gp_Pnt2d& uv) {
  double first, last;
  const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(coedge, face, first, last);
  if (pcurve.IsNull()) throw Sweep_error(Error_code::invalid_surface, "an edge has no pcurve on its face");
  const bool forward = coedge.Orientation() != TopAbs_REVERSED;
  const double w = (forward != at_end) ? first : last;
  gp_Vec2d d;
  pcurve->D1(w, uv, d);
  return forward ? d : -d;
}

// The interior angle at the vertex where `incoming` ends and `outgoing` starts, in the face's
// tangent plane: pi minus the turn from one tangent to the other about du x dv. At a pole
// (du x dv = 0) the angle of the (u,v) tangents stands in.
inline double interior_angle(const TopoDS_Edge& incoming, const TopoDS_Edge& outgoing, const TopoDS_Face& face,
                             const BRepAdaptor_Surface& surface) {
  gp_Pnt2d uv_in, uv_out;
  const gp_Vec2d a = coedge_uv_tangent(incoming, face, true, uv_in);
  const gp_Vec2d b = coedge_uv_tangent(outgoing, face, false, uv_out);
  gp_Pnt p;
  gp_Vec su, sv;
  surface.D1(uv_out.X(), uv_out.Y(), p, su, sv);
  const gp_Vec n = su.Crossed(sv);
  const double pi = std::acos(-1.0);
  double turn;
  const gp_Vec a3 = su * a.X() + sv * a.Y(), b3 = su * b.X() + sv * b.Y();
  if (n.Magnitude() > 1e-12 * su.Magnitude() * sv.Magnitude() && a3.Magnitude() > 0 && b3.Magnitude() > 0)
    turn = std::atan2(a3.Crossed(b3).Dot(n) / n.Magnitude(), a3.Dot(b3));
  else
    turn = std::atan2(a.Crossed(b), a.Dot(b));
  const double angle = pi - turn;
  // Walking straight back is a slit's end, not a zero angle.
  return angle < 1e-9 ? 2 * pi : angle;
}

inline double loop_uv_area(const std::vector<TopoDS_Edge>& coedges, const TopoDS_Face& face) {
  double area = 0;
  for (const TopoDS_Edge& c : coedges) {
    double first, last;
    const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(c, face, first, last);
    const bool forward = c.Orientation() != TopAbs_REVERSED;
    const int n = 32;
    for (int k = 0; k < n; ++k) {
      double w0 = first + (last - first) * k / n, w1 = first + (last - first) * (k + 1) / n;
      if (!forward) { w0 = last - (last - first) * k / n; w1 = last - (last - first) * (k + 1) / n; }
      const gp_Pnt2d p = pcurve->Value(w0), q = pcurve->Value(w1);
      area += p.X() * q.Y() - q.X() * p.Y();
    }
  }
  return area / 2;
}

} // namespace internal

namespace internal {

inline Occ_brep_model make_occ_brep_view_unguarded(const TopoDS_Shape& shape) {
  Occ_brep_model model;
  model.shape = shape;
  TopTools_IndexedMapOfShape vertex_map, edge_map, face_map, solid_map;
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertex_map);
  TopExp::MapShapes(shape, TopAbs_EDGE, edge_map);
  TopExp::MapShapes(shape, TopAbs_FACE, face_map);
  TopExp::MapShapes(shape, TopAbs_SOLID, solid_map);
  Brep_view& view = model.view;
  const auto fail = [](const std::string& m) { throw Sweep_error(Error_code::invalid_surface, m); };

  for (int i = 1; i <= vertex_map.Extent(); ++i) {
    model.vertices.push_back(TopoDS::Vertex(vertex_map(i)));
    view.vertices.push_back({internal::occ_point(BRep_Tool::Pnt(model.vertices.back()))});
  }
  for (int i = 1; i <= edge_map.Extent(); ++i) {
    const TopoDS_Edge edge = TopoDS::Edge(edge_map(i).Oriented(TopAbs_FORWARD));
    model.edges.push_back(edge);
    Brep_view::Edge e;
    TopoDS_Vertex v0, v1;
    TopExp::Vertices(edge, v0, v1);
    if (v0.IsNull() || v1.IsNull()) fail("edge " + std::to_string(i - 1) + " has no end vertices");
    e.source = std::size_t(vertex_map.FindIndex(v0) - 1);
    e.target = std::size_t(vertex_map.FindIndex(v1) - 1);
    e.degenerate = BRep_Tool::Degenerated(edge);
    if (e.degenerate) {
      e.samples = {view.vertices[e.source].point, view.vertices[e.source].point};
    } else {
      const BRepAdaptor_Curve curve(edge);
      e.length = GCPnts_AbscissaPoint::Length(curve);
      const int n = 16;
      for (int k = 0; k <= n; ++k)
        e.samples.push_back(internal::occ_point(curve.Value(curve.FirstParameter() +
                                                            (curve.LastParameter() - curve.FirstParameter()) * k / n)));
    }
    view.edges.push_back(std::move(e));
  }
  for (int i = 1; i <= face_map.Extent(); ++i) {
    const std::size_t f = std::size_t(i - 1);
    const TopoDS_Face face = TopoDS::Face(face_map(i).Oriented(TopAbs_FORWARD));
    model.faces.push_back(face);
    const BRepAdaptor_Surface surface(face, true);
    Brep_view::Face out;
    out.surface_type = surface_type_name(surface.GetType());
    out.planar = surface.GetType() == GeomAbs_Plane;
    GProp_GProps props;
    BRepGProp::SurfaceProperties(face, props);
    out.area = props.Mass();
    out.centroid = internal::occ_point(props.CentreOfMass());
    out.id = f;
    const std::string name = "face " + std::to_string(f) + " (" + out.surface_type + ")";

    std::vector<TopoDS_Wire> wires;
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    if (outer.IsNull()) fail(name + " has no outer wire");
    wires.push_back(outer);
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next())
      if (!w.Current().IsSame(outer)) wires.push_back(TopoDS::Wire(w.Current()));
    model.coedges.emplace_back();
    for (std::size_t l = 0; l < wires.size(); ++l) {
      std::vector<TopoDS_Edge> coedges;
      for (BRepTools_WireExplorer we(wires[l], face); we.More(); we.Next()) {
        const TopoDS_Edge& c = we.Current();
        if (c.Orientation() != TopAbs_FORWARD && c.Orientation() != TopAbs_REVERSED)
          fail(name + " has an internal or external edge, edge " + std::to_string(edge_map.FindIndex(c) - 1));
        double first, last;
        if (BRep_Tool::CurveOnSurface(c, face, first, last).IsNull())
          fail(name + ": edge " + std::to_string(edge_map.FindIndex(c) - 1) + " has no pcurve on the face");
        if (!BRep_Tool::Degenerated(c) && !BRep_Tool::SameParameter(c))
          fail("edge " + std::to_string(edge_map.FindIndex(c) - 1) +
               " is not same-parameter: its pcurves and its curve in space disagree on the parameter");
        coedges.push_back(c);
      }
      if (coedges.empty()) fail(name + ", wire " + std::to_string(l) + " has no edge");
      const double area = internal::loop_uv_area(coedges, face);
      if (l == 0 && !(area > 0)) fail(name + ": its outer wire does not run counter-clockwise in (u,v)");
      if (l > 0 && !(area < 0)) fail(name + ": its inner wire " + std::to_string(l) + " does not run clockwise in (u,v)");
      Brep_view::Loop loop;
      for (std::size_t k = 0; k < coedges.size(); ++k) {
        Brep_view::Coedge c;
        c.edge = std::size_t(edge_map.FindIndex(coedges[k]) - 1);
        c.reversed = coedges[k].Orientation() == TopAbs_REVERSED;
        c.angle = internal::interior_angle(coedges[(k + coedges.size() - 1) % coedges.size()], coedges[k], face, surface);
        loop.coedges.push_back(c);
      }
      out.loops.push_back(std::move(loop));
      model.coedges.back().push_back(std::move(coedges));
    }
    view.faces.push_back(std::move(out));
  }
  for (int i = 1; i <= solid_map.Extent(); ++i) {
    model.solids.push_back(solid_map(i));
    Brep_view::Solid solid;
    solid.id = std::size_t(i - 1);
    std::set<std::size_t> seen;
    for (TopExp_Explorer x(solid_map(i), TopAbs_FACE); x.More(); x.Next()) {
      const std::size_t f = std::size_t(face_map.FindIndex(x.Current()) - 1);
      if (seen.insert(f).second) solid.faces.push_back(f);
    }
    view.solids.push_back(std::move(solid));
  }
  check_brep_view(view);
  return model;
}

} // namespace internal

// Throws Sweep_error naming the face or edge when the shape has a construct the view cannot
// hold: an edge without a pcurve, an internal or external edge, a loop walked clockwise; or
// saying what OpenCASCADE failed at.
inline Occ_brep_model make_occ_brep_view(const TopoDS_Shape& shape) {
  try {
    return internal::make_occ_brep_view_unguarded(shape);
  } catch (const Standard_Failure& e) {
    throw Sweep_error(Error_code::invalid_surface,
                      std::string("OpenCASCADE failed while walking the shape's faces: ") + e.GetMessageString());
  }
}

} // namespace Sweep_mesher_3

#endif
