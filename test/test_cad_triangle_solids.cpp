// SPDX-License-Identifier: GPL-3.0-or-later
// The CAD test solids tessellated by OpenCASCADE's BRepMesh at two resolutions and meshed as
// closed triangle meshes, against the same solids meshed through the CAD route: the same sweep
// (kind, cap surfaces, layers, hexes), volumes within the tessellation's error, nodes on the
// triangles; the unsweepable ones refused with the CAD route's reasons.
#include <Sweep_mesher_3/CAD/mesh_cad_file.h>
#include <Sweep_mesher_3/mesh_triangle_solid.h>
#include "../benchmark/cad_solids.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <string>

using namespace Sweep_mesher_3;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// BRepMesh's triangles of every face as one Surface_mesh, outward (a reversed face's
// triangles flipped); the faces' shared edge nodes are the same points, merged.
Triangle_solid_mesh tessellate(const TopoDS_Shape& shape, double deflection) {
  BRepMesh_IncrementalMesh(shape, deflection, false, 0.5, false);
  Triangle_solid_mesh mesh;
  std::map<std::array<double, 3>, Triangle_solid_mesh::Vertex_index> vertex;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face& face = TopoDS::Face(e.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(face, location);
    if (t.IsNull()) throw std::runtime_error("BRepMesh left a face without triangles");
    std::vector<Triangle_solid_mesh::Vertex_index> node(std::size_t(t->NbNodes()) + 1);
    for (int i = 1; i <= t->NbNodes(); ++i) {
      const gp_Pnt p = t->Node(i).Transformed(location.Transformation());
      const std::array<double, 3> key{p.X(), p.Y(), p.Z()};
      auto it = vertex.find(key);
      if (it == vertex.end()) it = vertex.emplace(key, mesh.add_vertex(Triangle_solid_kernel::Point_3(p.X(), p.Y(), p.Z()))).first;
      node[std::size_t(i)] = it->second;
    }
    for (int i = 1; i <= t->NbTriangles(); ++i) {
      int a, b, c;
      t->Triangle(i).Get(a, b, c);
      if (face.Orientation() == TopAbs_REVERSED) std::swap(b, c);
      if (mesh.add_face(node[std::size_t(a)], node[std::size_t(b)], node[std::size_t(c)]) == Triangle_solid_mesh::null_face())
        throw std::runtime_error("the tessellation is not a manifold mesh");
    }
  }
  return mesh;
}

double curved_area(const TopoDS_Shape& shape) {
  double area = 0;
  const auto model = make_occ_brep_view(shape);
  for (const auto& f : model.view.faces)
    if (!f.planar) area += f.area;
  return area;
}

// The length-weighted centroid of an edge's polyline: its midpoint when straight, the centre
// of a circle, wherever the edge starts.
std::array<double, 3> edge_centre(const Brep_view::Edge& e) {
  std::array<double, 3> c{0, 0, 0};
  double length = 0;
  for (std::size_t k = 1; k < e.samples.size(); ++k) {
    const auto &a = e.samples[k - 1], &b = e.samples[k];
    const double l = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    for (int i = 0; i < 3; ++i) c[i] += l * (a[i] + b[i]) / 2;
    length += l;
  }
  for (int i = 0; i < 3; ++i) c[i] /= length;
  return c;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The nearest of `candidates` to `p`, and how near.
template <class Items, class Where>
std::pair<std::size_t, double> nearest(const Items& candidates, const std::array<double, 3>& p, Where where) {
  std::pair<std::size_t, double> best{0, HUGE_VAL};
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double d = distance(where(candidates[i]), p);
    if (d < best.second) best = {i, d};
  }
  return best;
}

// The seams of a view (edges that bound one face twice), with their faces.
std::map<std::size_t, std::size_t> seam_edges(const Brep_view& view) {
  std::map<std::size_t, std::size_t> seams;
  for (std::size_t f = 0; f < view.faces.size(); ++f) {
    std::map<std::size_t, int> uses;
    for (const auto& loop : view.faces[f].loops)
      for (const auto& c : loop.coedges)
        if (++uses[c.edge] == 2) seams[c.edge] = f;
  }
  return seams;
}

std::map<std::string, std::size_t> group_sizes(const Cad_mesh_result& r) {
  std::map<std::string, std::size_t> sizes;
  for (const auto& g : r.mesh.boundary_groups) sizes[g.name] = g.faces.size();
  return sizes;
}

// The solid meshed both ways at element size h, the tessellation at two deflections. What
// agrees exactly: every edge's intervals, the layers, the hex faces on every linking face, and
// all hexes when the source is structured. An unstructured source's quads differ: its boundary
// nodes lie on the tessellation's chords, not the curves, and in the face's own frame, and
// the cap mesher's Delaunay refinement is not continuous in them (see doc/triangle_solids.md).
void compare(const TopoDS_Shape& shape, double h, bool structured) {
  Cad_mesh_options cad_options;
  cad_options.element_size = h;
  const Cad_mesh_result cad = mesh_cad_shape(shape, cad_options);
  ASSERT_EQ(cad.solids.size(), 1u);
  const Cad_solid_report& c = cad.solids[0];
  ASSERT_TRUE(c.meshed);
  const double curved = curved_area(shape);
  const Occ_brep_model occ = make_occ_brep_view(shape);
  const std::vector<std::size_t> cad_counts = assign_sweep_intervals(occ.view, {detect_sweep(occ.view, 0)}, h);
  const auto cad_groups = group_sizes(cad);
  double previous_error = HUGE_VAL;
  for (double deflection : {0.1 * h, 0.02 * h}) {
    const Triangle_solid_mesh mesh = tessellate(shape, deflection);
    Triangle_solid_options o;
    o.element_size = h;
    const Cad_mesh_result tri = mesh_triangle_mesh_solid(mesh, o);
    ASSERT_EQ(tri.solids.size(), 1u);
    const Cad_solid_report& t = tri.solids[0];
    ASSERT_TRUE(t.meshed) << deflection;
    EXPECT_EQ(t.kind, c.kind) << deflection;
    EXPECT_EQ(t.source_surface, c.source_surface) << deflection;
    EXPECT_EQ(t.target_surface, c.target_surface) << deflection;
    EXPECT_EQ(t.layers, c.layers) << deflection;
    EXPECT_EQ(t.structured_source, structured) << deflection;
    if (structured) EXPECT_EQ(t.hexes, c.hexes) << deflection;
    else EXPECT_NEAR(double(t.hexes), double(c.hexes), 0.15 * double(c.hexes)) << deflection;
    // Every edge as many intervals as its CAD edge (matched by its centre), and every face as
    // many hex faces when it links the caps (matched by its centroid).
    const Triangle_brep_model model = make_triangle_brep(mesh);
    const std::vector<std::size_t> counts = assign_sweep_intervals(model.view, {detect_sweep(model.view, 0)}, h);
    ASSERT_EQ(model.view.edges.size(), occ.view.edges.size()) << deflection;
    const auto seams = seam_edges(model.view), cad_seams = seam_edges(occ.view);
    ASSERT_EQ(seams.size(), cad_seams.size()) << deflection;
    for (std::size_t e = 0; e < counts.size(); ++e) {
      if (seams.count(e)) continue;  // a seam is cut where the route chooses: matched below
      const auto [match, gap] = nearest(occ.view.edges, edge_centre(model.view.edges[e]), edge_centre);
      EXPECT_LT(gap, 2 * deflection) << "edge " << e;
      EXPECT_EQ(counts[e], cad_counts[match]) << "edge " << e << " and CAD edge " << match << ", deflection " << deflection;
    }
    for (const auto& [e, face] : seams) {
      const auto [match, gap] = nearest(occ.view.faces, model.view.faces[face].centroid, [](const auto& f) { return f.centroid; });
      std::size_t cad_seam = occ.view.edges.size();
      for (const auto& [ce, cf] : cad_seams)
        if (cf == match) cad_seam = ce;
      ASSERT_LT(cad_seam, occ.view.edges.size()) << "face " << face << " has a seam, CAD face " << match << " none";
      EXPECT_EQ(counts[e], cad_counts[cad_seam]) << "seam " << e << ", deflection " << deflection;
    }
    const auto groups = group_sizes(tri);
    for (std::size_t f = 0; f < model.view.faces.size(); ++f) {
      const auto [match, gap] = nearest(occ.view.faces, model.view.faces[f].centroid, [](const auto& face) { return face.centroid; });
      EXPECT_LT(gap, 2 * deflection) << "face " << f;
      EXPECT_EQ(model.view.faces[f].planar, occ.view.faces[match].planar) << "face " << f;
      if (f == t.source_face || f == t.target_face) {
        EXPECT_TRUE(match == c.source_face || match == c.target_face) << "face " << f;
        continue;
      }
      EXPECT_EQ(groups.at("face_" + std::to_string(f)), cad_groups.at("face_" + std::to_string(match)))
          << "face " << f << " and CAD face " << match << ", deflection " << deflection;
    }
    EXPECT_EQ(tri.quality.inverted, 0u) << deflection;
    EXPECT_GT(tri.quality.min_scaled_jacobian, 0.2) << deflection;
    EXPECT_LT(t.max_boundary_distance, 1e-9 * h) << deflection;
    EXPECT_EQ(tri.boundary.intersecting_pairs, 0u) << deflection;
    EXPECT_EQ(tri.mesh.boundary_groups.size(), make_occ_brep_view(shape).view.faces.size()) << deflection;
    // The tessellation is within `deflection` of the curved faces: its volume is within their
    // area times it of the solid's, and the hexes' volume as close as the CAD route's chords.
    EXPECT_NEAR(t.solid_volume, PMP::volume(mesh), 1e-9 * c.solid_volume);
    const double error = std::abs(t.solid_volume - c.solid_volume);
    EXPECT_LE(error, curved * deflection + 1e-9 * c.solid_volume) << deflection;
    EXPECT_NEAR(t.mesh_volume, c.mesh_volume, std::abs(c.mesh_volume - c.solid_volume) + error + 1e-9 * c.solid_volume)
        << deflection;
    if (curved > 0) EXPECT_LT(error, previous_error) << deflection;
    std::cout << "deflection " << deflection << ": " << mesh.number_of_faces() << " triangles, " << t.hexes << " hexes (CAD "
              << c.hexes << "), volume " << t.mesh_volume << " (CAD " << c.mesh_volume << ", exact " << c.solid_volume << ")\n";
    previous_error = error;
  }
}

std::string refusal(const TopoDS_Shape& shape) {
  try {
    mesh_triangle_mesh_solid(tessellate(shape, 0.1));
  } catch (const Sweep_error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(CadTriangleSolids, BoxAsTheCadRoute) { compare(cad_solids::box(), 2, true); }

TEST(CadTriangleSolids, CylinderAsTheCadRoute) { compare(cad_solids::cylinder(), 1, false); }

TEST(CadTriangleSolids, PlateWithThreeHolesAsTheCadRoute) { compare(cad_solids::plate_with_holes(), 1.5, false); }

TEST(CadTriangleSolids, UnsweepableSolidsAreRefusedAsByTheCadRoute) {
  const std::string t = refusal(cad_solids::tetrahedron());
  EXPECT_NE(t.find("solid 0 is not one-to-one sweepable: 4 faces cannot be linking faces"), std::string::npos) << t;
}
