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

// The solid meshed both ways at element size h, the tessellation at two deflections.
void compare(const TopoDS_Shape& shape, double h, bool structured) {
  Cad_mesh_options cad_options;
  cad_options.element_size = h;
  const Cad_mesh_result cad = mesh_cad_shape(shape, cad_options);
  ASSERT_EQ(cad.solids.size(), 1u);
  const Cad_solid_report& c = cad.solids[0];
  ASSERT_TRUE(c.meshed);
  const double curved = curved_area(shape);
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
