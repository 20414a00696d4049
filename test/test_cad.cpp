// SPDX-License-Identifier: GPL-3.0-or-later
// CAD solids through OpenCASCADE: faces as parametric surfaces, the B-rep view, sweep
// detection and its refusals, and hex meshes of solids built with OpenCASCADE's modelling API,
// written to STEP and read back, checked against the solids (nodes on their faces, volume,
// conformity).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <Sweep_mesher_3/sweep_detection.h>
#include <Sweep_mesher_3/sweep_intervals.h>
#include <Sweep_mesher_3/CAD/Occ_face_surface_3.h>
#include <Sweep_mesher_3/CAD/make_occ_brep_view.h>
#include <Sweep_mesher_3/CAD/mesh_cad_file.h>
#include <Sweep_mesher_3/CAD/read_cad_file.h>

#include "../benchmark/cad_solids.h"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

using namespace Sweep_mesher_3;
using namespace cad_solids;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "sweep_mesher_3_test_cad";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// The shape written as STEP and read back, as every test's solid is.
TopoDS_Shape through_step(const TopoDS_Shape& shape, const std::string& name) {
  const std::string path = scratch(name + ".step");
  write_cad_file(shape, path);
  return read_cad_file(path).shape;
}

// Throws Sweep_error with `code` and a message containing `part`.
template <class F>
void expect_error(F f, Error_code code, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no Sweep_error, expected one mentioning \"" << part << "\"";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

double distance(const K::Point_3& p, const gp_Pnt& q) {
  return std::sqrt(CGAL::squared_distance(p, K::Point_3(q.X(), q.Y(), q.Z())));
}


// ---------------------------------------------------------------------------------------------
// What every mesh of a solid must be.

using Mesh = Hex_mesh<K::Point_3>;

// Every hex face is in at most two hexes, and a face in two runs opposite ways in them (both
// positively oriented); the faces in one hex, the boundary, are returned.
std::vector<std::array<std::uint32_t, 4>> expect_conforming(const Mesh& mesh) {
  std::map<std::array<std::uint32_t, 4>, std::vector<std::array<std::uint32_t, 4>>> faces;
  for (const auto& h : mesh.hexes)
    for (const auto& f : outward_hex_faces) {
      std::array<std::uint32_t, 4> q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]}, key = q;
      std::sort(key.begin(), key.end());
      faces[key].push_back(q);
    }
  std::vector<std::array<std::uint32_t, 4>> boundary;
  std::size_t bad = 0;
  for (const auto& [key, qs] : faces) {
    if (qs.size() == 1) { boundary.push_back(qs[0]); continue; }
    if (qs.size() > 2) { ++bad; continue; }
    // Opposite: the second is the first walked backwards from some node.
    bool opposite = false;
    for (int shift = 0; shift < 4; ++shift) {
      bool all = true;
      for (int i = 0; i < 4; ++i) all = all && qs[1][i] == qs[0][(shift - i + 8) % 4];
      opposite = opposite || all;
    }
    bad += !opposite;
  }
  EXPECT_EQ(bad, 0u) << "faces shared by more than two hexes or in the same orientation";
  return boundary;
}

// The largest distance of a boundary node of `mesh` from the boundary of `shape`.
double largest_boundary_distance(const Mesh& mesh, const std::vector<std::array<std::uint32_t, 4>>& boundary,
                                 const TopoDS_Shape& shape) {
  std::vector<bool> on(mesh.points.size(), false);
  for (const auto& q : boundary)
    for (auto v : q) on[v] = true;
  std::vector<TopoDS_Face> faces;
  std::vector<Bnd_Box> boxes;
  for (TopExp_Explorer x(shape, TopAbs_FACE); x.More(); x.Next()) {
    faces.push_back(TopoDS::Face(x.Current()));
    boxes.emplace_back();
    BRepBndLib::Add(faces.back(), boxes.back(), false);
  }
  double worst = 0;
  for (std::size_t v = 0; v < on.size(); ++v) {
    if (!on[v]) continue;
    const gp_Pnt p(mesh.points[v].x(), mesh.points[v].y(), mesh.points[v].z());
    Bnd_Box at;
    at.Add(p);
    // Nearest boxes first: the face holding the node is usually the first tried.
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t f = 0; f < faces.size(); ++f) order.push_back({boxes[f].Distance(at), f});
    std::sort(order.begin(), order.end());
    const TopoDS_Vertex vertex = BRepBuilderAPI_MakeVertex(p).Vertex();
    double d = 1e300;
    for (const auto& [box_distance, f] : order) {
      if (box_distance > d) break;
      BRepExtrema_DistShapeShape dist(vertex, faces[f]);
      if (dist.IsDone()) d = std::min(d, dist.Value());
      if (d < 1e-9) break;
    }
    worst = std::max(worst, d);
  }
  return worst;
}

// The area of the solid's curved faces.
double curved_area(const TopoDS_Shape& shape) {
  double area = 0;
  const auto model = make_occ_brep_view(shape);
  for (const auto& f : model.view.faces)
    if (!f.planar) area += f.area;
  return area;
}

// The mesh's groups: one per B-rep face, "face_<index in the file>", each face once; those
// outside tile the boundary, and each group's nodes lie on its face's surface.
void expect_groups_on_their_faces(const Cad_mesh_result& r, const TopoDS_Shape& shape, std::size_t boundary_faces,
                                  double h) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  std::size_t outside = 0;
  std::set<std::pair<std::uint32_t, int>> seen;
  for (const auto& g : r.mesh.boundary_groups) {
    ASSERT_EQ(g.name.rfind("face_", 0), 0u) << g.name;
    const int id = std::stoi(g.name.substr(5));
    ASSERT_LT(id, faces.Extent()) << g.name;
    if (g.kind == Boundary_group::Kind::brep_face) outside += g.faces.size();
    else EXPECT_EQ(g.kind, Boundary_group::Kind::interface) << g.name;
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(TopoDS::Face(faces(id + 1)));
    double worst = 0;
    for (const Hex_face& f : g.faces) {
      EXPECT_TRUE(seen.insert({f.hex, f.face}).second) << g.name << ": hex " << f.hex << " face " << int(f.face) << " twice";
      for (int i : outward_hex_faces[f.face]) {
        const auto& p = r.mesh.points[r.mesh.hexes[f.hex][std::size_t(i)]];
        GeomAPI_ProjectPointOnSurf projection(gp_Pnt(p.x(), p.y(), p.z()), surface);
        worst = std::max(worst, projection.NbPoints() > 0 ? projection.LowerDistance() : 1e300);
      }
    }
    EXPECT_LT(worst, 1e-6 * h) << g.name << " is not on face " << id;
  }
  EXPECT_EQ(outside, boundary_faces);
}

// A valid mesh of every solid of `shape` at element size h: no inverted hex, conforming, boundary
// nodes on the boundary (within 1e-6 h), and each solid's volume within the chordal error of
// faces curved no tighter than `radius` (area h'^2 / (8 radius), h' = 1.5 h the longest edge).
void expect_valid_mesh(const Cad_mesh_result& r, const TopoDS_Shape& shape, double h, double radius) {
  ASSERT_EQ(r.meshed(), r.solids.size());
  EXPECT_EQ(r.quality.inverted, 0u);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.2);
  std::size_t hexes = 0;
  double volume = 0;
  for (const auto& s : r.solids) {
    EXPECT_EQ(s.quality.inverted, 0u) << "solid " << s.solid;
    EXPECT_LT(s.max_boundary_distance, 1e-6 * h) << "solid " << s.solid;
    hexes += s.hexes;
    volume += s.solid_volume;
  }
  EXPECT_EQ(hexes, r.mesh.hexes.size());
  const double bound = curved_area(shape) * 2.25 * h * h / (8 * radius) + 1e-9 * volume;
  double mesh_volume = 0;
  for (const auto& s : r.solids) {
    EXPECT_NEAR(s.mesh_volume, s.solid_volume, bound) << "solid " << s.solid;
    mesh_volume += s.mesh_volume;
  }
  // The report's volume is the hexes' own.
  double direct = 0;
  for (const auto& hx : r.mesh.hexes) {
    std::array<K::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = r.mesh.points[hx[i]];
    direct += internal::trilinear_hex_volume(p);
  }
  EXPECT_NEAR(direct, mesh_volume, 1e-9 * volume);
  const auto boundary = expect_conforming(r.mesh);
  EXPECT_EQ(boundary.size(), r.boundary.faces);
  EXPECT_EQ(r.boundary.intersecting_pairs, 0u);
  EXPECT_LT(largest_boundary_distance(r.mesh, boundary, shape), 1e-6 * h);
  expect_groups_on_their_faces(r, shape, boundary.size(), h);
}

// The shape through STEP, meshed at h.
struct Meshed {
  TopoDS_Shape shape;
  Cad_mesh_result result;
};
Meshed mesh_through_step(const TopoDS_Shape& shape, const std::string& name, double h, Cad_mesh_options options = {}) {
  const std::string path = scratch(name + ".step");
  write_cad_file(shape, path);
  options.element_size = h;
  Meshed m{read_cad_file(path).shape, mesh_cad_file(path, options)};
  return m;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Faces as ParametricSurface_3.

TEST(CadFaceSurface, CylinderPointsAndDerivativesAreTheAnalyticOnes) {
  const TopoDS_Shape cylinder = through_step(BRepPrimAPI_MakeCylinder(2.0, 3.0).Shape(), "cylinder_surface");
  bool found = false;
  for (TopExp_Explorer x(cylinder, TopAbs_FACE); x.More(); x.Next()) {
    const TopoDS_Face face = TopoDS::Face(x.Current());
    const Occ_face_surface_3<K> s(face);
    if (s.type() != GeomAbs_Cylinder) continue;
    found = true;
    EXPECT_NEAR(CGAL::to_double(s.domain().u_min), 0, 1e-12);
    EXPECT_NEAR(CGAL::to_double(s.domain().u_max), 2 * pi, 1e-12);
    EXPECT_NEAR(CGAL::to_double(s.domain().v_max - s.domain().v_min), 3, 1e-12);
    for (double u : {0.0, 1.0, 2.5, 6.0})
      for (double v : {0.0, 1.5, 3.0}) {
        const K::Point_3 p = s(u, v);
        EXPECT_NEAR(p.x(), 2 * std::cos(u), 1e-12);
        EXPECT_NEAR(p.y(), 2 * std::sin(u), 1e-12);
        EXPECT_NEAR(p.z(), v, 1e-12);
        const K::Vector_3 du = s.du(u, v), dv = s.dv(u, v);
        EXPECT_NEAR(du.x(), -2 * std::sin(u), 1e-12);
        EXPECT_NEAR(du.y(), 2 * std::cos(u), 1e-12);
        EXPECT_NEAR(du.z(), 0, 1e-12);
        EXPECT_NEAR(dv.z(), 1, 1e-12);
      }
  }
  EXPECT_TRUE(found);
}

TEST(CadFaceSurface, BsplineDerivativesMatchDifferencesAndTheMirrorFlipsU) {
  const TopoDS_Face face = bspline_face(0);
  const Occ_face_surface_3<K> s(face), m(face, true);
  EXPECT_EQ(s.type(), GeomAbs_BSplineSurface);
  EXPECT_EQ(m.domain().u_min, -s.domain().u_max);
  EXPECT_EQ(m.domain().u_max, -s.domain().u_min);
  const double h = 1e-6;
  for (double a : {0.2, 0.5, 0.8})
    for (double b : {0.1, 0.6}) {
      const double u = CGAL::to_double(s.domain().u_min + a * (s.domain().u_max - s.domain().u_min));
      const double v = CGAL::to_double(s.domain().v_min + b * (s.domain().v_max - s.domain().v_min));
      const K::Vector_3 fd_u = (s(u + h, v) - s(u - h, v)) / (2 * h), fd_v = (s(u, v + h) - s(u, v - h)) / (2 * h);
      EXPECT_LT(std::sqrt((s.du(u, v) - fd_u).squared_length()), 1e-6 * std::sqrt(fd_u.squared_length()));
      EXPECT_LT(std::sqrt((s.dv(u, v) - fd_v).squared_length()), 1e-6 * std::sqrt(fd_v.squared_length()));
      EXPECT_EQ(m(-u, v), s(u, v));
      EXPECT_EQ(m.du(-u, v), -s.du(u, v));
      EXPECT_EQ(m.dv(-u, v), s.dv(u, v));
    }
}

// du x dv is the surface's normal: OpenCASCADE reverses the face in the solid where that
// normal points inwards, and the model does not flip it back.
TEST(CadFaceSurface, ReversedFacesKeepTheSurfaceNormal) {
  const TopoDS_Shape box = through_step(BRepPrimAPI_MakeBox(gp_Pnt(1, 2, 3), 2, 3, 4).Shape(), "box_normals");
  const K::Point_3 centre(2, 3.5, 5);
  int reversed = 0;
  for (TopExp_Explorer x(box, TopAbs_FACE); x.More(); x.Next()) {
    const TopoDS_Face face = TopoDS::Face(x.Current());
    const Occ_face_surface_3<K> s(face);
    const double u = CGAL::to_double((s.domain().u_min + s.domain().u_max) / 2);
    const double v = CGAL::to_double((s.domain().v_min + s.domain().v_max) / 2);
    const K::Vector_3 n = CGAL::cross_product(s.du(u, v), s.dv(u, v));
    const bool outwards = n * (s(u, v) - centre) > 0;
    EXPECT_EQ(outwards, face.Orientation() == TopAbs_FORWARD);
    reversed += face.Orientation() == TopAbs_REVERSED;
  }
  EXPECT_EQ(reversed, 3);
}

// ---------------------------------------------------------------------------------------------
// The B-rep view of OpenCASCADE shapes.

TEST(CadBrepView, BoxHasRightAnglesAndEveryEdgeOnTwoFaces) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeBox(2, 3, 4).Shape(), "box_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.vertices.size(), 8u);
  ASSERT_EQ(v.edges.size(), 12u);
  ASSERT_EQ(v.faces.size(), 6u);
  ASSERT_EQ(v.solids.size(), 1u);
  EXPECT_EQ(v.solids[0].faces.size(), 6u);
  std::vector<int> uses(12, 0);
  for (const auto& f : v.faces) {
    EXPECT_EQ(f.surface_type, "plane");
    EXPECT_TRUE(f.planar);
    ASSERT_EQ(f.loops.size(), 1u);
    ASSERT_EQ(f.loops[0].coedges.size(), 4u);
    for (const auto& c : f.loops[0].coedges) {
      EXPECT_NEAR(c.angle, pi / 2, 1e-9);
      ++uses[c.edge];
    }
  }
  for (std::size_t e = 0; e < 12; ++e) {
    EXPECT_EQ(uses[e], 2) << "edge " << e;
    EXPECT_NEAR(v.edges[e].length, std::sqrt(std::pow(v.edges[e].samples.back()[0] - v.edges[e].samples.front()[0], 2) +
                                              std::pow(v.edges[e].samples.back()[1] - v.edges[e].samples.front()[1], 2) +
                                              std::pow(v.edges[e].samples.back()[2] - v.edges[e].samples.front()[2], 2)), 1e-12);
  }
  double area = 0;
  for (const auto& f : v.faces) area += f.area;
  EXPECT_NEAR(area, 2 * (6 + 8 + 12), 1e-9);
}

TEST(CadBrepView, CylinderSideWalksItsSeamBothWays) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), "cylinder_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.faces.size(), 3u);
  int sides = 0;
  for (const auto& f : v.faces) {
    ASSERT_EQ(f.loops.size(), 1u);
    const auto& loop = f.loops[0].coedges;
    if (f.surface_type == "cylinder") {
      ++sides;
      ASSERT_EQ(loop.size(), 4u);
      int seam = -1;
      for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(loop[i].angle, pi / 2, 1e-9);
        for (std::size_t j = i + 1; j < 4; ++j)
          if (loop[i].edge == loop[j].edge) {
            seam = int(loop[i].edge);
            EXPECT_NE(loop[i].reversed, loop[j].reversed);
            EXPECT_EQ(j, i + 2);
          }
      }
      EXPECT_GE(seam, 0);
      const auto q = four_sided_corners(v, std::size_t(&f - v.faces.data()));
      EXPECT_TRUE(q.four_sided) << q.reason;
    } else {
      EXPECT_EQ(f.surface_type, "plane");
      ASSERT_EQ(loop.size(), 1u);
      EXPECT_NEAR(loop[0].angle, pi, 1e-9);
      EXPECT_NEAR(v.edges[loop[0].edge].length, 2 * pi, 1e-9);
      EXPECT_EQ(v.edges[loop[0].edge].source, v.edges[loop[0].edge].target);
    }
  }
  EXPECT_EQ(sides, 1);
}

TEST(CadBrepView, SphereHasTwoPolesAndASeam) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeSphere(1.5).Shape(), "sphere_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.faces.size(), 1u);
  EXPECT_EQ(v.faces[0].surface_type, "sphere");
  int poles = 0;
  for (const auto& c : v.faces[0].loops.at(0).coedges) poles += v.edges[c.edge].degenerate;
  EXPECT_EQ(poles, 2);
  const auto q = four_sided_corners(v, 0);
  EXPECT_FALSE(q.four_sided);
  EXPECT_NE(q.reason.find("pole"), std::string::npos) << q.reason;
}

// ---------------------------------------------------------------------------------------------
// Files.

TEST(CadFile, BadFilesGetClearErrors) {
  expect_error([] { read_cad_file(scratch("missing.step")); }, Error_code::io_error, "cannot open");
  {
    std::ofstream(scratch("empty.step"));
  }
  expect_error([] { read_cad_file(scratch("empty.step")); }, Error_code::parse_error, "empty");
  {
    std::ofstream(scratch("garbage.step")) << "this is not ISO-10303-21\n";
  }
  expect_error([] { read_cad_file(scratch("garbage.step")); }, Error_code::parse_error, "not a readable STEP file");
  {
    std::ofstream(scratch("garbage.brep")) << "nonsense\n";
  }
  expect_error([] { read_cad_file(scratch("garbage.brep")); }, Error_code::parse_error, "not a readable BREP file");
  expect_error([] { read_cad_file(scratch("part.iges")); }, Error_code::invalid_argument, "unknown CAD file extension");
  // A STEP file cut in the middle.
  write_cad_file(BRepPrimAPI_MakeBox(2, 3, 4).Shape(), scratch("whole.step"));
  {
    std::ifstream in(scratch("whole.step"), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(scratch("truncated.step"), std::ios::binary) << text.substr(0, text.size() / 2);
  }
  try {
    read_cad_file(scratch("truncated.step"));
    ADD_FAILURE() << "a truncated STEP file was read";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::parse_error) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated.step"), std::string::npos) << e.what();
  }
  // A lone face is no solid.
  write_cad_file(bspline_face(0), scratch("face.step"));
  expect_error([] { read_cad_file(scratch("face.step")); }, Error_code::parse_error, "holds no solid");
}

TEST(CadFile, StepLengthUnitsAreKept) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(1, 0, 0), 2, 3, 4).Shape();
  for (const auto& [unit, name] : {std::pair<std::string, std::string>{"MM", "millimetre"}, {"M", "metre"}, {"INCH", "inch"}}) {
    write_cad_file(box, scratch("unit_" + unit + ".step"), unit);
    const Cad_file f = read_cad_file(scratch("unit_" + unit + ".step"));
    EXPECT_EQ(f.length_unit, name);
    EXPECT_EQ(f.format, "STEP");
    const auto model = make_occ_brep_view(f.shape);
    double xmax = -1e300;
    for (const auto& vertex : model.view.vertices) xmax = std::max(xmax, vertex.point[0]);
    EXPECT_NEAR(xmax, 3.0, 1e-9) << unit;
  }
  write_cad_file(box, scratch("box.brep"));
  const Cad_file b = read_cad_file(scratch("box.brep"));
  EXPECT_EQ(b.format, "BREP");
  EXPECT_EQ(b.length_unit, "");
}

// ---------------------------------------------------------------------------------------------
// Detection.

TEST(CadDetection, VerticesAreClassifiedByTheirInteriorAngle) {
  EXPECT_EQ(classify_vertex(pi / 3), Vertex_kind::end);
  EXPECT_EQ(classify_vertex(pi / 2), Vertex_kind::end);
  EXPECT_EQ(classify_vertex(0.9 * pi), Vertex_kind::side);
  EXPECT_EQ(classify_vertex(pi), Vertex_kind::side);
  EXPECT_EQ(classify_vertex(1.5 * pi), Vertex_kind::corner);
  EXPECT_EQ(classify_vertex(2 * pi), Vertex_kind::reversal);
}

TEST(CadDetection, AFaceWithFiveEdgesTwoOfWhichMeetTangentiallyIsFourSided) {
  const auto model = make_occ_brep_view(through_step(tangent_vertex(), "tangent_view"));
  int five = 0;
  for (std::size_t f = 0; f < model.view.faces.size(); ++f) {
    const auto q = four_sided_corners(model.view, f);
    EXPECT_TRUE(q.four_sided) << q.reason;
    if (model.view.faces[f].loops[0].coedges.size() == 5) {
      ++five;
      const auto sides = logical_sides(model.view, f, q);
      std::vector<std::size_t> lengths;
      for (const auto& side : sides) lengths.push_back(side.size());
      std::sort(lengths.begin(), lengths.end());
      EXPECT_EQ(lengths, (std::vector<std::size_t>{1, 1, 1, 2}));
    }
  }
  EXPECT_EQ(five, 2);
}

TEST(CadDetection, FindsCapsColumnsAndTheSweepKind) {
  struct Case {
    std::string name;
    TopoDS_Shape shape;
    std::string cap;
    Sweep_kind kind;
    std::size_t loops, stacked;
  };
  const std::vector<Case> cases = {{"box", box(), "plane", Sweep_kind::translation, 1, 0},
                                   {"cylinder", cylinder(), "plane", Sweep_kind::translation, 1, 0},
                                   {"plate", plate_with_holes(), "plane", Sweep_kind::translation, 4, 0},
                                   {"revolve", revolve_270(), "plane", Sweep_kind::rotation, 1, 0},
                                   {"pipe", pipe(), "plane", Sweep_kind::general, 2, 0},
                                   {"loft", loft(), "plane", Sweep_kind::general, 1, 0},
                                   {"shaft", shaft(), "plane", Sweep_kind::general, 1, 2},
                                   {"bspline", bspline_caps(), "B-spline surface", Sweep_kind::translation, 1, 0}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto model = make_occ_brep_view(through_step(c.shape, "detect_" + c.name));
    const Sweep_detection d = detect_sweep(model.view, 0);
    EXPECT_EQ(model.view.faces[d.source].surface_type, c.cap);
    EXPECT_EQ(model.view.faces[d.target].surface_type, c.cap);
    EXPECT_EQ(d.kind, c.kind);
    EXPECT_EQ(d.source_loops.size(), c.loops);
    EXPECT_EQ(d.stacked_faces(), c.stacked);
    // Every face is a cap or in exactly one column; corresponding loops have the same chains.
    std::map<std::size_t, int> seen{{d.source, 1}, {d.target, 1}};
    for (std::size_t l = 0; l < d.chains.size(); ++l) {
      EXPECT_EQ(d.target_loops[l].size(), model.view.faces[d.target].loops[d.target_loop[l]].coedges.size());
      // The chains tile both loops in order, from their first coedges.
      std::size_t source_next = 0, target_next = 0;
      for (const auto& chain : d.chains[l]) {
        EXPECT_EQ(chain.source_first, source_next);
        EXPECT_EQ(chain.target_first, target_next);
        EXPECT_EQ(chain.column.front().bottom.size(), chain.source_count);
        EXPECT_EQ(chain.column.back().top.size(), chain.target_count);
        source_next += chain.source_count;
        target_next += chain.target_count;
        for (const auto& f : chain.column) ++seen[f.face];
      }
      EXPECT_EQ(source_next, d.source_loops[l].size());
      EXPECT_EQ(target_next, d.target_loops[l].size());
    }
    EXPECT_EQ(seen.size(), model.view.faces.size());
    for (const auto& [f, n] : seen) EXPECT_EQ(n, 1) << model.view.face_name(f);
  }
}

TEST(CadDetection, TheShaftIsOneColumnOfACylinderAConeAndACylinder) {
  const auto model = make_occ_brep_view(through_step(shaft(), "shaft_column"));
  const Sweep_detection d = detect_sweep(model.view, 0);
  ASSERT_EQ(d.chains.size(), 1u);
  ASSERT_EQ(d.chains[0].size(), 1u);
  std::vector<std::string> types;
  for (const auto& f : d.chains[0][0].column) types.push_back(model.view.faces[f.face].surface_type);
  const bool upwards = model.view.faces[d.source].centroid[2] < model.view.faces[d.target].centroid[2];
  if (!upwards) std::reverse(types.begin(), types.end());
  EXPECT_EQ(types, (std::vector<std::string>{"cylinder", "cone", "cylinder"}));
}

TEST(CadDetection, NonSweepableSolidsAreRefusedWithTheReason) {
  const auto refusal = [](const TopoDS_Shape& shape, const std::string& name) {
    const auto model = make_occ_brep_view(through_step(shape, name));
    const auto c = find_sweeps(model.view, 0);
    EXPECT_TRUE(c.sweeps.empty()) << name;
    expect_error([&] { detect_sweep(model.view, 0); }, Error_code::not_sweepable, c.refusal);
    return c.refusal;
  };
  const std::string tetra = refusal(tetrahedron(), "tetrahedron");
  EXPECT_NE(tetra.find("4 faces cannot be linking faces"), std::string::npos) << tetra;
  EXPECT_NE(tetra.find("face 0 (plane), face 1 (plane), face 2 (plane) and face 3 (plane) have 3 corners"), std::string::npos) << tetra;
  const std::string sphere = refusal(BRepPrimAPI_MakeSphere(6).Shape(), "sphere");
  EXPECT_NE(sphere.find("has 1 face(s); a sweep needs a source, a target and at least one linking face"), std::string::npos) << sphere;
  const std::string holes = refusal(cube_with_crossing_holes(), "crossing_holes");
  EXPECT_NE(holes.find("have 2 loops (a linking face has one)"), std::string::npos) << holes;
  const std::string stepped = refusal(stepped_cylinder(), "stepped");
  EXPECT_NE(stepped.find("3 faces cannot be linking faces"), std::string::npos) << stepped;
  EXPECT_NE(stepped.find("has 2 loops"), std::string::npos) << stepped;
  EXPECT_NE(stepped.find("many-to-one"), std::string::npos) << stepped;
}

TEST(CadDetection, ChosenFacesAreKeptOrRefusedWithTheReason) {
  const auto model = make_occ_brep_view(through_step(box(), "box_choice"));
  const Brep_view& v = model.view;
  // Opposite faces: the face whose centroid is farthest from face 0's.
  std::size_t opposite = 1;
  const auto dist = [&](std::size_t a, std::size_t b) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::pow(v.faces[a].centroid[k] - v.faces[b].centroid[k], 2);
    return d;
  };
  for (std::size_t f = 1; f < 6; ++f)
    if (dist(0, f) > dist(0, opposite)) opposite = f;
  Sweep_detection_options o;
  o.source_face = opposite;
  o.target_face = 0;
  const auto d = detect_sweep(v, 0, o);
  EXPECT_EQ(d.source, opposite);
  EXPECT_EQ(d.target, 0u);
  const std::size_t adjacent = opposite == 1 ? 2 : 1;
  o.source_face = 0;
  o.target_face = adjacent;
  expect_error([&] { detect_sweep(v, 0, o); }, Error_code::not_sweepable,
               "the source face 0 (plane) and the target face " + std::to_string(adjacent) + " (plane) share edge");
  // A direction picks the pair across the box's 12 side.
  Sweep_detection_options along;
  along.direction = std::array<double, 3>{0, -1, 0.1};
  const auto y = detect_sweep(v, 0, along);
  EXPECT_LT(v.faces[y.target].centroid[1], v.faces[y.source].centroid[1]);
  EXPECT_NEAR(std::abs(v.faces[y.target].centroid[1] - v.faces[y.source].centroid[1]), 12, 1e-9);
  // A cylinder's side is closed by its seam: no cap.
  const auto cyl = make_occ_brep_view(through_step(cylinder(), "cylinder_choice"));
  Sweep_detection_options side;
  for (std::size_t f = 0; f < 3; ++f)
    if (cyl.view.faces[f].surface_type == "cylinder") side.source_face = f;
  expect_error([&] { detect_sweep(cyl.view, 0, side); }, Error_code::not_sweepable, "is closed: its seam");
}

// ---------------------------------------------------------------------------------------------
// Interval assignment.

TEST(CadIntervals, SumsOfSidesAgreeAndLoopsAreEven) {
  // Edges 0 and 1 (lengths 7, 9) make one side, edge 2 (16) the side opposite; edges 3, 4 the
  // other pair; loop {0, 1, 3, 2, 4} must be even.
  Interval_assignment a({7, 9, 16, 10, 10.4}, {1, 1, 1, 1, 1});
  a.equal({0, 1}, {2}, "face A (bottom and top)");
  a.equal({3}, {4}, "face A (left and right)");
  a.even({0, 1, 3, 2, 4}, "the loop");
  const auto n = a.solve(1.5);
  EXPECT_EQ(n[0] + n[1], n[2]);
  EXPECT_EQ(n[3], n[4]);
  EXPECT_EQ((n[0] + n[1] + n[2] + n[3] + n[4]) % 2, 0u);
  EXPECT_NEAR(double(n[2]), 16 / 1.5, 1.5);
  // A fixed total is split by length.
  Interval_assignment b({10, 30}, {1, 1});
  b.total({0, 1}, 8, "the column");
  const auto m = b.solve(1);
  EXPECT_EQ(m[0], 2u);
  EXPECT_EQ(m[1], 6u);
  // Sides that cannot agree: a = a + b.
  Interval_assignment c({5, 5}, {1, 1});
  c.equal({0}, {0, 1}, "face B");
  expect_error([&] { c.solve(1); }, Error_code::not_sweepable, "face B");
}

// ---------------------------------------------------------------------------------------------
// Meshes of solids through STEP.

TEST(CadMesh, Box) {
  const auto m = mesh_through_step(box(), "mesh_box", 2);
  expect_valid_mesh(m.result, m.shape, 2, 1);
  const auto& s = m.result.solids.at(0);
  EXPECT_EQ(s.kind, Sweep_kind::translation);
  EXPECT_TRUE(s.structured_source);
  EXPECT_EQ(s.hexes, 10u * 6 * 4);  // 20 x 12 x 8 at 2, whichever direction
  EXPECT_NEAR(m.result.quality.min_scaled_jacobian, 1, 1e-12);
  EXPECT_EQ(m.result.length_unit, "millimetre");
}

TEST(CadMesh, CylinderWithItsSeam) {
  const auto m = mesh_through_step(cylinder(), "mesh_cylinder", 1.5);
  expect_valid_mesh(m.result, m.shape, 1.5, 5);
  const auto& s = m.result.solids.at(0);
  EXPECT_EQ(s.source_surface, "plane");
  EXPECT_EQ(s.layers, 8);  // 12 / 1.5
  EXPECT_FALSE(s.structured_source);
}

TEST(CadMesh, PlateWithThreeHoles) {
  const auto m = mesh_through_step(plate_with_holes(), "mesh_plate", 2);
  expect_valid_mesh(m.result, m.shape, 2, 2);
  EXPECT_EQ(m.result.solids.at(0).layers, 3);  // 5 / 2, rounded
}

TEST(CadMesh, Revolve270WithToroidalAndSphericalSides) {
  const auto m = mesh_through_step(revolve_270(), "mesh_revolve", 1);
  expect_valid_mesh(m.result, m.shape, 1, 1.5);
  EXPECT_EQ(m.result.solids.at(0).kind, Sweep_kind::rotation);
}

TEST(CadMesh, PipeAlongABspline) {
  const auto m = mesh_through_step(pipe(), "mesh_pipe", 1.5);
  expect_valid_mesh(m.result, m.shape, 1.5, 1.5);
  EXPECT_EQ(m.result.solids.at(0).kind, Sweep_kind::general);
}

TEST(CadMesh, LoftBetweenASquareAndACircle) {
  const auto m = mesh_through_step(loft(), "mesh_loft", 1.5);
  expect_valid_mesh(m.result, m.shape, 1.5, 4);
  // The circle is the source: it is not four-sided, the square is.
  EXPECT_FALSE(m.result.solids.at(0).structured_source);
}

TEST(CadMesh, StackedTurnedShaft) {
  const auto m = mesh_through_step(shaft(), "mesh_shaft", 2);
  expect_valid_mesh(m.result, m.shape, 2, 6);
  EXPECT_EQ(m.result.solids.at(0).layers, 10 + 5 + 10);  // 20, 10.77 and 20 long at 2
}

TEST(CadMesh, BsplineCaps) {
  const auto m = mesh_through_step(bspline_caps(), "mesh_bspline", 1);
  expect_valid_mesh(m.result, m.shape, 1, 2);
  EXPECT_EQ(m.result.solids.at(0).source_surface, "B-spline surface");
}

TEST(CadMesh, TangentExtraVertexOnCapsAndOnLinkingFaces) {
  // Along y the caps have five edges; along x a linking face does, and the bottom is a column
  // of two faces.
  const auto y = mesh_through_step(tangent_vertex(), "mesh_tangent_y", 1.5);
  expect_valid_mesh(y.result, y.shape, 1.5, 1);
  EXPECT_TRUE(y.result.solids.at(0).structured_source);
  Cad_mesh_options o;
  o.direction = std::array<double, 3>{1, 0, 0};
  o.layers = 9;
  const auto x = mesh_through_step(tangent_vertex(), "mesh_tangent_x", 1.5, o);
  expect_valid_mesh(x.result, x.shape, 1.5, 1);
  EXPECT_EQ(x.result.solids.at(0).layers, 9);
}

// Swept along the bar, each flat side is one linking face whose sides along the sweep are three
// edges (straight, arc, straight) of different lengths inside and outside the bend: matched
// edge by edge, the rows of the faces beside it stay level and the hexes square.
TEST(CadMesh, BentBarKeepsItsRowsLevelAcrossItsFlatSides) {
  Cad_mesh_options o;
  o.direction = std::array<double, 3>{1, 0, 1};
  const auto m = mesh_through_step(bent_bar(), "mesh_bent_bar", 0.5, o);
  expect_valid_mesh(m.result, m.shape, 0.5, 1);
  EXPECT_GT(m.result.quality.min_scaled_jacobian, 0.95);
  const auto model = make_occ_brep_view(m.shape);
  Sweep_detection_options along;
  along.direction = o.direction;
  const auto d = detect_sweep(model.view, 0, along);
  std::size_t three = 0;
  for (const auto& chain : d.chains[0])
    for (const auto& f : chain.column) three += f.left.size() == 3 && f.right.size() == 3;
  EXPECT_EQ(three, 2u);
}

// The middle cylinder takes both caps from its neighbours' meshes (one of them a target mesh,
// its (u,v) mirrored back when the neighbour's target was mirrored).
TEST(CadMesh, SolidsSharingCapsConform) {
  const auto m = mesh_through_step(stacked_cylinders(), "mesh_stacked_cylinders", 1.5);
  ASSERT_EQ(m.result.solids.size(), 3u);
  EXPECT_TRUE(m.result.glued);
  expect_valid_mesh(m.result, m.shape, 1.5, 5);
  // The shared disks are inside: no boundary face lies in z = 6 or z = 15.
  const auto boundary = expect_conforming(m.result.mesh);
  std::size_t at_interface = 0;
  for (const auto& q : boundary)
    for (double z : {6.0, 15.0}) {
      bool all = true;
      for (auto v : q) all = all && std::abs(m.result.mesh.points[v].z() - z) < 1e-9;
      at_interface += all;
    }
  EXPECT_EQ(at_interface, 0u);
  EXPECT_GT(m.result.shared_nodes, 0u);
  for (std::size_t h = 0; h < m.result.mesh.hexes.size(); ++h) {
    double z = 0;
    for (auto v : m.result.mesh.hexes[h]) z += m.result.mesh.points[v].z() / 8;
    EXPECT_EQ(m.result.mesh.hex_volume[h], z < 6 ? 0 : z < 15 ? 1 : 2);
  }
}

TEST(CadMesh, SolidsSharingALinkingFaceConform) {
  for (const bool along_z : {false, true}) {
    Cad_mesh_options o;
    if (along_z) o.direction = std::array<double, 3>{0, 0, 1};
    const auto m = mesh_through_step(two_boxes(), along_z ? "mesh_two_boxes_z" : "mesh_two_boxes", 1.5, o);
    ASSERT_EQ(m.result.solids.size(), 2u);
    expect_valid_mesh(m.result, m.shape, 1.5, 1);
    const auto boundary = expect_conforming(m.result.mesh);
    std::size_t at_interface = 0;
    for (const auto& q : boundary) {
      bool all = true;
      for (auto v : q) all = all && std::abs(m.result.mesh.points[v].x() - 10) < 1e-9;
      at_interface += all;
    }
    EXPECT_EQ(at_interface, 0u) << (along_z ? "swept along z" : "swept along x");
  }
}

// The half cylinder has two sweeps, the box six: the half cylinder chooses first, and the box
// takes the one that keeps their shared face a linking face.
TEST(CadMesh, TheMostConstrainedSolidChoosesFirst) {
  const auto m = mesh_through_step(box_and_half_cylinder(), "mesh_box_and_half_cylinder", 1);
  ASSERT_EQ(m.result.solids.size(), 2u);
  expect_valid_mesh(m.result, m.shape, 1, 3);
  const auto model = make_occ_brep_view(read_cad_file(scratch("mesh_box_and_half_cylinder.step")).shape);
  for (const auto& s : m.result.solids) {
    // Both sweep along y: the caps' centroids differ in y only.
    const auto& a = model.view.faces.at(s.source_face).centroid;
    const auto& b = model.view.faces.at(s.target_face).centroid;
    EXPECT_NEAR(std::abs(a[1] - b[1]), 8, 1e-9) << "solid " << s.solid;
  }
  const auto boundary = expect_conforming(m.result.mesh);
  std::size_t at_interface = 0;
  for (const auto& q : boundary) {
    bool all = true;
    for (auto v : q) all = all && std::abs(m.result.mesh.points[v].x() - 10) < 1e-9;
    at_interface += all;
  }
  EXPECT_EQ(at_interface, 0u);
}

TEST(CadMesh, UnsweepableSolidsFailTheRunOrAreSkipped) {
  const TopoDS_Shape both = glued({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 8, 6).Shape(),
                                   BRepPrimAPI_MakeSphere(gp_Pnt(30, 0, 0), 4).Shape()});
  const std::string path = scratch("box_and_sphere.step");
  write_cad_file(both, path);
  Cad_mesh_options o;
  o.element_size = 2;
  expect_error([&] { mesh_cad_file(path, o); }, Error_code::not_sweepable, "solid 1 has 1 face(s)");
  o.skip_unsweepable = true;
  const auto r = mesh_cad_file(path, o);
  ASSERT_EQ(r.solids.size(), 2u);
  EXPECT_TRUE(r.solids[0].meshed);
  EXPECT_FALSE(r.solids[1].meshed);
  EXPECT_NE(r.solids[1].refusal.find("a sweep needs a source"), std::string::npos);
  for (auto v : r.mesh.hex_volume) EXPECT_EQ(v, 0);
  // --solid picks one.
  o.skip_unsweepable = false;
  o.solid = 0;
  EXPECT_EQ(mesh_cad_file(path, o).solids.size(), 1u);
}

// One layer fits a box but not a shaft of three stacked faces: the shaft alone is refused.
TEST(CadMesh, IntervalsThatCannotAgreeRefuseThatSolidOnly) {
  TopoDS_Compound both;
  BRep_Builder b;
  b.MakeCompound(both);
  b.Add(both, BRepPrimAPI_MakeBox(gp_Pnt(100, 0, 0), 10, 8, 6).Shape());
  b.Add(both, shaft());
  const std::string path = scratch("box_and_shaft.step");
  write_cad_file(both, path);
  Cad_mesh_options o;
  o.element_size = 2;
  o.layers = 1;
  o.skip_unsweepable = true;
  const auto r = mesh_cad_file(path, o);
  ASSERT_EQ(r.solids.size(), 2u);
  EXPECT_TRUE(r.solids[0].meshed);
  EXPECT_EQ(r.solids[0].layers, 1);
  EXPECT_FALSE(r.solids[1].meshed);
  EXPECT_NE(r.solids[1].refusal.find("cannot take 1 intervals"), std::string::npos) << r.solids[1].refusal;
}

TEST(CadMesh, ReportNamesTheChoiceAndTheUnit) {
  const TopoDS_Shape c = cylinder();
  const std::string path = scratch("report_cylinder.step");
  write_cad_file(c, path, "M");
  Cad_mesh_options o;
  o.element_size = 1.5;
  const auto r = mesh_cad_file(path, o);
  EXPECT_EQ(r.length_unit, "metre");
  EXPECT_EQ(r.format, "STEP");
  const std::string text = to_text(r), json = to_json(r);
  EXPECT_NE(text.find("translation sweep from face"), std::string::npos) << text;
  EXPECT_NE(text.find("metre"), std::string::npos) << text;
  EXPECT_NE(json.find("\"sweep_kind\": \"translation\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"source_surface\": \"plane\""), std::string::npos) << json;
  EXPECT_NEAR(r.solids.at(0).solid_volume, pi * 25 * 12, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// The tool on CAD files.

namespace {

// Runs the tool in the scratch folder; returns its exit code, its output in `log` (and in
// <log_name>.log there: tests run side by side).
int run_tool(const std::string& log_name, const std::string& arguments, std::string& log) {
  const std::string out = scratch(log_name + ".log");
  const int status = std::system(("cd " + scratch("") + " && '" SWEEP_MESHER_3_TOOL "' " + arguments + " > '" + out + "' 2>&1").c_str());
  std::ifstream in(out);
  log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

// sweep_mesh part.step: the mesh in Gmsh's format with one physical group per B-rep face (read
// back by Gmsh's own reader when it is there), the report with the solids and the groups.
TEST(CadTool, MeshesAStepFileWithOneGroupPerFace) {
  write_cad_file(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 12, 8).Shape(), scratch("tool_box.step"));
  std::string log;
  ASSERT_EQ(run_tool("group_per_face", "tool_box.step --element-size 2 --msh-ascii -o tool_box.msh --report tool_box.json", log), 0) << log;
  EXPECT_NE(log.find("1 of 1 solid(s) meshed"), std::string::npos) << log;
  EXPECT_NE(log.find("240 hexahedra"), std::string::npos) << log;
  std::ifstream in(scratch("tool_box.json"));
  const auto report = nlohmann::json::parse(in);
  std::map<std::string, std::size_t> groups;
  for (const auto& g : report.at("boundary_groups")) groups[g.at("name").get<std::string>()] = g.at("faces").get<std::size_t>();
  // A 20 x 12 x 8 box at 2: faces x = 0, 20 hold 6 x 4 quads, y = 0, 12 hold 10 x 4, z = 0, 8 hold 10 x 6.
  std::map<std::size_t, std::size_t> by_size;
  for (const auto& [name, faces] : groups) ++by_size[faces];
  EXPECT_EQ(groups.size(), 6u);
  EXPECT_EQ(by_size, (std::map<std::size_t, std::size_t>{{24, 2}, {40, 2}, {60, 2}}));
  for (int f = 0; f < 6; ++f) EXPECT_EQ(groups.count("face_" + std::to_string(f)), 1u) << f;
  ASSERT_EQ(report.at("solids").size(), 1u);
  EXPECT_TRUE(report.at("solids")[0].at("meshed").get<bool>());
  EXPECT_EQ(report.at("inverted").get<std::size_t>(), 0u);
  const std::string msh = [&] {
    std::ifstream m(scratch("tool_box.msh"));
    return std::string(std::istreambuf_iterator<char>(m), std::istreambuf_iterator<char>());
  }();
  for (int f = 0; f < 6; ++f) EXPECT_NE(msh.find("\"face_" + std::to_string(f) + "\""), std::string::npos) << f;
}

TEST(CadTool, RefusalsAndMisusesAreClearErrors) {
  const TopoDS_Shape both = glued({BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 8, 6).Shape(),
                                   BRepPrimAPI_MakeSphere(gp_Pnt(30, 0, 0), 4).Shape()});
  write_cad_file(both, scratch("tool_box_and_sphere.step"));
  std::string log;
  EXPECT_EQ(run_tool("refusals", "tool_box_and_sphere.step -o refused.vtu", log), 2) << log;
  EXPECT_NE(log.find("solid 1 has 1 face(s)"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(scratch("refused.vtu")));
  EXPECT_EQ(run_tool("refusals", "tool_box_and_sphere.step --skip-unsweepable --element-size 2 -o kept.vtu", log), 0) << log;
  EXPECT_NE(log.find("1 of 2 solid(s) meshed"), std::string::npos) << log;
  EXPECT_NE(log.find("solid 1: not meshed"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::exists(scratch("kept.vtu")));
  EXPECT_EQ(run_tool("refusals", "tool_box_and_sphere.step --solid 7", log), 2) << log;
  EXPECT_NE(log.find("there is no solid 7; the file holds 2"), std::string::npos) << log;
  EXPECT_EQ(run_tool("refusals", "--case twisted_block --solid 0", log), 2) << log;
  EXPECT_NE(log.find("--solid, --source-face, --target-face and --skip-unsweepable go with a CAD file"), std::string::npos) << log;
  EXPECT_EQ(run_tool("refusals", "tool_box_and_sphere.step --method paper", log), 2) << log;
  EXPECT_NE(log.find("do not apply to a CAD file"), std::string::npos) << log;
  EXPECT_EQ(run_tool("refusals", "tool_box_and_sphere.step --order 2", log), 2) << log;
  EXPECT_NE(log.find("--order 2 does not apply to a CAD file"), std::string::npos) << log;
  EXPECT_EQ(run_tool("refusals", "missing.step", log), 2) << log;
  EXPECT_NE(log.find("missing.step"), std::string::npos) << log;
}
