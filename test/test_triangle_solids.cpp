// SPDX-License-Identifier: GPL-3.0-or-later
// Solids given as closed triangle meshes: segmentation into a B-rep view (faces, corners,
// seams), the sweep found and meshed as for CAD solids (source, target, kind, counts from the
// element size, valid hexes, nodes on the triangles, volume against the enclosed one, one group
// per face), the refusals (open, self-intersecting, inconsistently oriented, not sweepable),
// and the tool on an STL file.
#include <Sweep_mesher_3/mesh_triangle_solid.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/wait.h>

using namespace Sweep_mesher_3;
using K = Triangle_solid_kernel;
using Mesh = Triangle_solid_mesh;
using Point_3 = K::Point_3;
namespace fs = std::filesystem;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const double pi = std::acos(-1.0);

// The extrusion of `polygon` (counter-clockwise in xy) to height h: each polygon edge cut into
// m segments, the height into nz rows, the caps triangulated; normals outward.
Mesh extrusion(const std::vector<std::array<double, 2>>& polygon, double h, int m, int nz) {
  std::vector<std::array<double, 2>> ring;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    for (int k = 0; k < m; ++k) ring.push_back({a[0] + (b[0] - a[0]) * k / m, a[1] + (b[1] - a[1]) * k / m});
  }
  const std::size_t n = ring.size();
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (int k = 0; k <= nz; ++k)
    for (const auto& p : ring) v.push_back(mesh.add_vertex(Point_3(p[0], p[1], h * k / nz)));
  const auto at = [&](int k, std::size_t i) { return v[std::size_t(k) * n + i % n]; };
  for (int k = 0; k < nz; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      mesh.add_face(at(k, i), at(k, i + 1), at(k + 1, i + 1));
      mesh.add_face(at(k, i), at(k + 1, i + 1), at(k + 1, i));
    }
  std::vector<Mesh::Vertex_index> bottom, top;
  for (std::size_t i = 0; i < n; ++i) {
    bottom.push_back(at(0, n - 1 - i));
    top.push_back(at(nz, i));
  }
  mesh.add_face(bottom);
  mesh.add_face(top);
  PMP::triangulate_faces(mesh);
  return mesh;
}

std::vector<std::array<double, 2>> regular_polygon(int n, double r) {
  std::vector<std::array<double, 2>> p;
  for (int k = 0; k < n; ++k) p.push_back({r * std::cos(2 * pi * k / n), r * std::sin(2 * pi * k / n)});
  return p;
}

// A tube about z between the radii inner(theta) and r1, its caps the rings z = dome(x, y) and
// z = h + dome(x, y): rings of n vertices around the cross-section (the caps nr rows, the
// sides nz), consecutive rings joined by strips of triangles; normals outward.
Mesh tube(const std::function<double(double)>& inner, double r1, double h, const std::function<double(double, double)>& dome,
          int n, int nr, int nz) {
  Mesh mesh;
  std::vector<std::vector<Mesh::Vertex_index>> rings;
  const auto ring = [&](double s, double z0) {  // s from 0 (inner) to 1 (outer)
    rings.emplace_back();
    for (int j = 0; j < n; ++j) {
      const double t = 2 * pi * j / n, r = inner(t) + s * (r1 - inner(t)), x = r * std::cos(t), y = r * std::sin(t);
      rings.back().push_back(mesh.add_vertex(Point_3(x, y, z0 + dome(x, y))));
    }
  };
  const auto side = [&](double s, double z) {
    rings.emplace_back();
    for (int j = 0; j < n; ++j) {
      const double t = 2 * pi * j / n, r = inner(t) + s * (r1 - inner(t)), x = r * std::cos(t), y = r * std::sin(t);
      rings.back().push_back(mesh.add_vertex(Point_3(x, y, (1 - z) * dome(x, y) + z * (h + dome(x, y)))));
    }
  };
  for (int i = 0; i < nr; ++i) ring(double(i) / nr, 0);       // bottom, inner to outer
  for (int k = 0; k < nz; ++k) side(1, double(k) / nz);       // outer side, up
  for (int i = nr; i > 0; --i) ring(double(i) / nr, h);       // top, outer to inner
  for (int k = nz; k > 0; --k) side(0, double(k) / nz);       // inner side, down
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const auto &a = rings[k], &b = rings[(k + 1) % rings.size()];
    for (int j = 0; j < n; ++j) {
      const int m = (j + 1) % n;
      mesh.add_face(a[j], a[m], b[m]);
      mesh.add_face(a[j], b[m], b[j]);
    }
  }
  if (PMP::volume(mesh) < 0) PMP::reverse_face_orientations(mesh);
  return mesh;
}
const auto flat = [](double, double) { return 0.0; };

const std::vector<std::array<double, 2>> rectangle{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
const std::vector<std::array<double, 2>> ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

// An icosahedron's faces split four times, pushed onto the unit sphere.
Mesh sphere() {
  std::vector<Point_3> p;
  std::vector<std::array<std::size_t, 3>> f;
  const double t = (1 + std::sqrt(5.0)) / 2;
  for (auto q : {Point_3(-1, t, 0), Point_3(1, t, 0), Point_3(-1, -t, 0), Point_3(1, -t, 0), Point_3(0, -1, t), Point_3(0, 1, t),
                 Point_3(0, -1, -t), Point_3(0, 1, -t), Point_3(t, 0, -1), Point_3(t, 0, 1), Point_3(-t, 0, -1), Point_3(-t, 0, 1)})
    p.push_back(q);
  f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
       {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int round = 0; round < 2; ++round) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    const auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      p.push_back(CGAL::midpoint(p[a], p[b]));
      return middle[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& t3 : f) {
      const std::size_t a = mid(t3[0], t3[1]), b = mid(t3[1], t3[2]), c = mid(t3[2], t3[0]);
      g.push_back({t3[0], a, c});
      g.push_back({t3[1], b, a});
      g.push_back({t3[2], c, b});
      g.push_back({a, b, c});
    }
    f = g;
  }
  Mesh mesh;
  for (const auto& q : p) {
    const auto d = q - CGAL::ORIGIN;
    mesh.add_vertex(CGAL::ORIGIN + d / std::sqrt(d.squared_length()));
  }
  for (const auto& t3 : f)
    mesh.add_face(Mesh::Vertex_index(std::uint32_t(t3[0])), Mesh::Vertex_index(std::uint32_t(t3[1])),
                  Mesh::Vertex_index(std::uint32_t(t3[2])));
  return mesh;
}

std::string refusal(const Mesh& mesh, const Triangle_solid_options& o = {}) {
  try {
    mesh_triangle_mesh_solid(mesh, o);
  } catch (const Sweep_error& e) {
    return e.what();
  }
  return "";
}

// Every check a user relies on, independent of the report where it can be: no inverted hex,
// every node of every boundary group on the input's triangles, the groups (one per face of the
// segmentation) tile the boundary with no two faces crossing, the volume near the enclosed one.
void check_solid(const Mesh& input, const Cad_mesh_result& r, double volume_tolerance) {
  ASSERT_EQ(r.solids.size(), 1u);
  const Cad_solid_report& s = r.solids[0];
  ASSERT_TRUE(s.meshed);
  EXPECT_EQ(r.quality.inverted, 0u);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.2);
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  const Tree tree(faces(input).first, faces(input).second, input);
  double worst = 0;
  std::size_t grouped = 0;
  std::set<std::string> names;
  for (const auto& g : r.mesh.boundary_groups) {
    EXPECT_EQ(g.kind, Boundary_group::Kind::brep_face);
    EXPECT_TRUE(names.insert(g.name).second) << g.name;
    grouped += g.faces.size();
    for (const Hex_face& f : g.faces)
      for (int c : outward_hex_faces[f.face])
        worst = std::max(worst, std::sqrt(tree.squared_distance(r.mesh.points[r.mesh.hexes[f.hex][std::size_t(c)]])));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(s.max_boundary_distance, 1e-9);
  EXPECT_EQ(grouped, boundary_faces(r.mesh).size());
  EXPECT_EQ(r.boundary.intersecting_pairs, 0u);
  EXPECT_NEAR(s.solid_volume, PMP::volume(input), 1e-12 * std::abs(s.solid_volume));
  EXPECT_NEAR(s.mesh_volume, s.solid_volume, volume_tolerance * s.solid_volume);
}

} // namespace

TEST(TriangleSolidSegmentation, BoxHasSixFourSidedFacesAndRightAngles) {
  for (int m : {1, 4}) {
    const Triangle_brep_model model = make_triangle_brep(extrusion(rectangle, 1.5, m, m));
    const Brep_view& view = model.view;
    ASSERT_EQ(view.faces.size(), 6u);
    EXPECT_EQ(view.edges.size(), 12u);
    EXPECT_EQ(view.vertices.size(), 8u);
    EXPECT_EQ(model.seams, 0u);
    double area = 0;
    for (std::size_t f = 0; f < 6; ++f) {
      EXPECT_TRUE(view.faces[f].planar);
      ASSERT_EQ(view.faces[f].loops.size(), 1u);
      ASSERT_EQ(view.faces[f].loops[0].coedges.size(), 4u);
      for (const auto& c : view.faces[f].loops[0].coedges) EXPECT_NEAR(c.angle, pi / 2, 1e-12);
      EXPECT_TRUE(four_sided_corners(view, f).four_sided);
      area += view.faces[f].area;
    }
    EXPECT_NEAR(area, 2 * (2 * 1 + 2 * 1.5 + 1 * 1.5), 1e-12);
    // Every edge bounds two faces, walked once each way.
    std::map<std::size_t, std::pair<int, int>> uses;
    for (const auto& face : view.faces)
      for (const auto& c : face.loops[0].coedges) (c.reversed ? uses[c.edge].second : uses[c.edge].first)++;
    for (const auto& [e, u] : uses) EXPECT_EQ(u, std::make_pair(1, 1)) << "edge " << e;
  }
}

TEST(TriangleSolidSegmentation, CylinderSideIsCutByASeam) {
  const Triangle_brep_model model = make_triangle_brep(extrusion(regular_polygon(32, 1), 2, 1, 3));
  const Brep_view& view = model.view;
  ASSERT_EQ(view.faces.size(), 3u);
  EXPECT_EQ(model.seams, 1u);
  std::size_t planar = 0;
  for (std::size_t f = 0; f < 3; ++f) {
    const auto& face = view.faces[f];
    ASSERT_EQ(face.loops.size(), 1u);
    if (face.planar) {
      ++planar;
      ASSERT_EQ(face.loops[0].coedges.size(), 1u);  // the circle, one closed edge
      EXPECT_NEAR(face.loops[0].coedges[0].angle, pi - 2 * pi / 32, 1e-9);  // the 32-gon's angle: a side vertex
      continue;
    }
    // The side: bottom circle, seam up, top circle, seam down; four right angles.
    const auto& loop = face.loops[0].coedges;
    ASSERT_EQ(loop.size(), 4u);
    EXPECT_EQ(loop[1].edge, loop[3].edge);
    EXPECT_NE(loop[1].reversed, loop[3].reversed);
    for (const auto& c : loop) EXPECT_NEAR(c.angle, pi / 2, 1e-9);
    EXPECT_TRUE(four_sided_corners(view, f).four_sided);
    EXPECT_NEAR(view.edges[loop[1].edge].length, 2, 1e-12);
  }
  EXPECT_EQ(planar, 2u);
}

TEST(TriangleSolid, BoxAtTwoResolutions) {
  for (int m : {1, 3}) {
    const Mesh mesh = extrusion(rectangle, 1.5, m, m);
    Triangle_solid_options o;
    o.element_size = 0.25;
    const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
    check_solid(mesh, r, 1e-9);
    const auto& s = r.solids[0];
    EXPECT_EQ(s.kind, Sweep_kind::translation);
    EXPECT_TRUE(s.structured_source);
    // 8 x 4 x 6 intervals of 0.25 whichever pair of opposite faces is swept.
    EXPECT_EQ(s.hexes, 8u * 4u * 6u);
    EXPECT_EQ(r.mesh.boundary_groups.size(), 6u);
  }
}

TEST(TriangleSolid, HexagonalPrismSweepsBetweenItsHexagons) {
  for (int m : {1, 3}) {
    const Mesh mesh = extrusion(regular_polygon(6, 1), 2, m, 2 * m);
    Triangle_solid_options o;
    o.element_size = 0.2;
    const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
    check_solid(mesh, r, 1e-9);
    const auto& s = r.solids[0];
    EXPECT_EQ(s.kind, Sweep_kind::translation);
    EXPECT_FALSE(s.structured_source);
    EXPECT_EQ(s.source_surface, "plane");
    EXPECT_EQ(s.layers, 10);  // height 2 at 0.2
    EXPECT_EQ(r.mesh.boundary_groups.size(), 8u);
  }
}

TEST(TriangleSolid, LShapedExtrusion) {
  for (int m : {1, 2}) {
    const Mesh mesh = extrusion(ell, 1, m, m);
    Triangle_solid_options o;
    o.element_size = 0.25;
    o.source_face = std::nullopt;
    const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
    check_solid(mesh, r, 1e-9);
    const auto& s = r.solids[0];
    EXPECT_EQ(s.kind, Sweep_kind::translation);
    EXPECT_EQ(s.layers, 4);
    // The L's caps are the only faces that are not four-sided: they are source and target.
    const Triangle_brep_model model = make_triangle_brep(mesh);
    EXPECT_FALSE(four_sided_corners(model.view, s.source_face).four_sided);
    EXPECT_FALSE(four_sided_corners(model.view, s.target_face).four_sided);
  }
}

TEST(TriangleSolid, CylinderAtTwoResolutions) {
  for (int n : {24, 64}) {
    const Mesh mesh = extrusion(regular_polygon(n, 1), 2, 1, n / 8);
    Triangle_solid_options o;
    o.element_size = 0.2;
    const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
    // The hexes' faces are chords of the triangles' polygon: a relative error of about h^2 / (4 R).
    check_solid(mesh, r, 0.02);
    const auto& s = r.solids[0];
    EXPECT_EQ(s.kind, Sweep_kind::translation);
    EXPECT_EQ(s.layers, 10);
    EXPECT_EQ(s.source_surface, "plane");
    EXPECT_EQ(s.target_surface, "plane");
  }
}

// Nodes of the ring `loop` of `face`: their distances from the z axis, least and greatest.
std::pair<double, double> loop_radii(const Brep_view& view, std::size_t face, std::size_t loop) {
  std::pair<double, double> r{HUGE_VAL, 0};
  for (const auto& c : view.faces[face].loops.at(loop).coedges)
    for (const auto& p : view.edges[c.edge].samples) {
      const double d = std::hypot(p[0], p[1]);
      r = {std::min(r.first, d), std::max(r.second, d)};
    }
  return r;
}

TEST(TriangleSolid, TubeSweepsBetweenItsRings) {
  // Planar rings: never cut, the two cylinders are (two seams); the ring is the source.
  const Mesh mesh = tube([](double) { return 0.5; }, 1, 1.2, flat, 48, 2, 3);
  const Triangle_brep_model model = make_triangle_brep(mesh);
  ASSERT_EQ(model.view.faces.size(), 4u);
  EXPECT_EQ(model.seams, 2u);
  EXPECT_TRUE(model.annular.empty());
  Triangle_solid_options o;
  o.element_size = 0.1;
  const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
  check_solid(mesh, r, 0.01);
  const auto& s = r.solids[0];
  EXPECT_EQ(s.kind, Sweep_kind::translation);
  EXPECT_EQ(s.source_surface, "plane");
  EXPECT_EQ(s.target_surface, "plane");
  EXPECT_EQ(s.layers, 12);
  ASSERT_EQ(model.view.faces[s.source_face].loops.size(), 2u);
  // Loop 0 is the outer circle, loop 1 the hole.
  EXPECT_NEAR(loop_radii(model.view, s.source_face, 0).first, 1, 1e-12);
  EXPECT_NEAR(loop_radii(model.view, s.source_face, 1).second, 0.5, 1e-12);
  EXPECT_EQ(r.mesh.boundary_groups.size(), 4u);
  // The enclosed volume: the ring between the two 48-gons times the height.
  EXPECT_NEAR(s.solid_volume, 1.2 * 48 / 2 * std::sin(2 * pi / 48) * (1 - 0.25), 1e-12);
}

TEST(TriangleSolid, DomedTubeSweepsBetweenItsCurvedRings) {
  // Rings on the paraboloid z = 0.15 (x^2 + y^2): curved faces with nested loops, which only
  // the sweep tells from linking faces; cut, every face is four-sided.
  const auto dome = [](double x, double y) { return 0.15 * (x * x + y * y); };
  const Mesh mesh = tube([](double) { return 0.5; }, 1, 1.2, dome, 48, 3, 3);
  const Triangle_brep_model cut = make_triangle_brep(mesh);
  ASSERT_EQ(cut.view.faces.size(), 4u);
  EXPECT_EQ(cut.seams, 4u);
  ASSERT_EQ(cut.annular.size(), 2u);
  Triangle_brep_options whole;
  whole.uncut_faces = cut.annular;
  const Triangle_brep_model rings = make_triangle_brep(mesh, whole);
  EXPECT_EQ(rings.seams, 2u);
  for (std::size_t f : cut.annular) {
    EXPECT_FALSE(rings.view.faces[f].planar);
    ASSERT_EQ(rings.view.faces[f].loops.size(), 2u);
    EXPECT_NEAR(loop_radii(rings.view, f, 0).first, 1, 1e-12);  // the outer loop first
    EXPECT_NEAR(loop_radii(rings.view, f, 1).second, 0.5, 1e-12);
  }
  // A cylinder cannot be left whole.
  std::size_t side = 0;
  while (std::find(cut.annular.begin(), cut.annular.end(), side) != cut.annular.end()) ++side;
  whole.uncut_faces = {side};
  const std::string not_ring = [&] {
    try {
      make_triangle_brep(mesh, whole);
    } catch (const Sweep_error& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(not_ring.find("face " + std::to_string(side) + " is not a curved face with two nested loops"), std::string::npos) << not_ring;

  Triangle_solid_options o;
  o.element_size = 0.1;
  const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
  check_solid(mesh, r, 0.01);
  const auto& s = r.solids[0];
  EXPECT_EQ(s.kind, Sweep_kind::translation);
  EXPECT_EQ(s.source_surface, "curved");
  EXPECT_EQ(s.target_surface, "curved");
  EXPECT_EQ(std::set<std::size_t>({s.source_face, s.target_face}), std::set<std::size_t>(cut.annular.begin(), cut.annular.end()));
  EXPECT_EQ(s.layers, 12);
  EXPECT_EQ(r.mesh.boundary_groups.size(), 4u);
  // A ring chosen as a cap stays whole, and the refusal says why it is no cap of that sweep.
  o.source_face = cut.annular[0];
  EXPECT_EQ(mesh_triangle_mesh_solid(mesh, o).solids[0].source_face, cut.annular[0]);
  o.target_face = side;
  const std::string onto_side = refusal(mesh, o);
  EXPECT_NE(onto_side.find("(curved) has 2 loops and the target face " + std::to_string(side) + " (curved) 1: a many-to-one sweep"),
            std::string::npos) << onto_side;
}

TEST(TriangleSolidSegmentation, OuterLoopByAreaNotLength) {
  // A ring whose hole, a twelve-lobed star, is longer than its outer circle: the outer loop is
  // the one the other lies inside, for the face (planar and domed) and for its surface.
  const auto star = [](double t) { return 0.6 + 0.125 * std::cos(12 * t); };  // 7.34 long, turning by 27 degrees at most
  for (bool domed : {false, true}) {
    const auto dome = [domed](double x, double y) { return domed ? 0.1 * (x * x + y * y) : 0.0; };
    const Mesh mesh = tube(star, 1, 1, dome, 480, 4, 2);
    Triangle_brep_options o;
    Triangle_brep_model model = make_triangle_brep(mesh, o);
    if (domed) {
      o.uncut_faces = model.annular;
      ASSERT_EQ(o.uncut_faces.size(), 2u);
      model = make_triangle_brep(mesh, o);
    }
    ASSERT_EQ(model.view.faces.size(), 4u) << domed;
    std::size_t rings = 0;
    for (std::size_t f = 0; f < 4; ++f) {
      const auto& face = model.view.faces[f];
      if (face.loops.size() != 2) continue;
      ++rings;
      EXPECT_EQ(face.planar, !domed);
      double length[2] = {0, 0};
      for (int l = 0; l < 2; ++l)
        for (const auto& c : face.loops[std::size_t(l)].coedges) length[l] += model.view.edges[c.edge].length;
      EXPECT_GT(length[1], length[0]) << "the star is the longer loop";
      EXPECT_NEAR(loop_radii(model.view, f, 0).first, 1, 1e-12) << domed;
      EXPECT_NEAR(loop_radii(model.view, f, 1).second, 0.725, 1e-12) << domed;
      // The surface's loop 0 is the circle too.
      const Triangle_mesh_surface_3<K> surface(model.faces[f].submesh);
      ASSERT_EQ(surface.number_of_loops(), 2u);
      for (std::size_t i : surface.loop_vertices(0)) EXPECT_NEAR(std::hypot(surface.point(i).x(), surface.point(i).y()), 1, 1e-12);
    }
    EXPECT_EQ(rings, 2u) << domed;
  }
}

TEST(TriangleSolid, SeveralSolidsInOneMesh) {
  // A box and a hexagonal prism beside it: each component its own solid, volume and faces.
  // Collected first, so that the joined mesh holds each one's vertices and triangles in order.
  const auto collected = [](Mesh m) {
    m.collect_garbage();
    return m;
  };
  Mesh two = collected(extrusion(rectangle, 1.5, 1, 1));
  Mesh prism = collected(extrusion(regular_polygon(6, 1), 2, 1, 2));
  for (auto v : prism.vertices()) prism.point(v) = prism.point(v) + K::Vector_3(5, 0, 0);
  two.join(prism);
  Triangle_solid_options o;
  o.element_size = 0.25;
  const Cad_mesh_result r = mesh_triangle_mesh_solid(two, o);
  ASSERT_EQ(r.solids.size(), 2u);
  const Cad_mesh_result box = mesh_triangle_mesh_solid(collected(extrusion(rectangle, 1.5, 1, 1)), o);
  const Cad_mesh_result hexagon = mesh_triangle_mesh_solid(prism, o);
  EXPECT_EQ(r.solids[0].hexes, box.solids[0].hexes);
  EXPECT_EQ(r.solids[1].hexes, hexagon.solids[0].hexes);
  EXPECT_EQ(r.mesh.hexes.size(), box.mesh.hexes.size() + hexagon.mesh.hexes.size());
  EXPECT_EQ(r.solids[0].solid, 0u);
  EXPECT_EQ(r.solids[1].solid, 1u);
  EXPECT_NEAR(r.solids[0].solid_volume, 3, 1e-12);
  EXPECT_NEAR(r.solids[1].solid_volume, 2 * 3 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_EQ(r.mesh.volume_names, (std::vector<std::string>{"solid_0", "solid_1"}));
  // Volume k holds solid k's hexes, inside its own bounding box (the prism beyond x = 3.9).
  std::size_t in[2] = {0, 0};
  for (std::size_t h = 0; h < r.mesh.hexes.size(); ++h) {
    const int v = r.mesh.hex_volume[h];
    ASSERT_TRUE(v == 0 || v == 1);
    ++in[v];
    for (auto i : r.mesh.hexes[h]) EXPECT_EQ(r.mesh.points[i].x() > 3.9, v == 1);
  }
  EXPECT_EQ(in[0], box.mesh.hexes.size());
  EXPECT_EQ(in[1], hexagon.mesh.hexes.size());
  // Faces numbered one solid after the other: the box's 0-5, the prism's 6-13.
  std::set<std::string> names;
  for (const auto& g : r.mesh.boundary_groups) {
    names.insert(g.name);
    const int v = r.mesh.hex_volume[g.faces.front().hex];
    const int n = std::stoi(g.name.substr(5));
    EXPECT_EQ(v, n < 6 ? 0 : 1) << g.name;
  }
  EXPECT_EQ(names.size(), 14u);
  check_solid(two, [&] {
    Cad_mesh_result one = r;  // check_solid wants one solid: the whole mesh's checks, solid 0's report
    one.solids.resize(1);
    one.solids[0].solid_volume = r.solids[0].solid_volume + r.solids[1].solid_volume;
    one.solids[0].mesh_volume = r.solids[0].mesh_volume + r.solids[1].mesh_volume;
    one.solids[0].max_boundary_distance = std::max(r.solids[0].max_boundary_distance, r.solids[1].max_boundary_distance);
    return one;
  }(), 1e-9);
  // Chosen faces name one solid's faces; the other is swept as found.
  o.source_face = 6 + hexagon.solids[0].target_face;
  const Cad_mesh_result chosen = mesh_triangle_mesh_solid(two, o);
  EXPECT_EQ(chosen.solids[1].source_face, 6 + hexagon.solids[0].target_face);
  EXPECT_EQ(chosen.solids[0].hexes, box.solids[0].hexes);
  o.target_face = 0;
  EXPECT_NE(refusal(two, o).find("belong to different solids (1 and 0)"), std::string::npos) << refusal(two, o);
  o.source_face = 14;
  EXPECT_NE(refusal(two, o).find("there is no face 14; the segmentation found 14"), std::string::npos) << refusal(two, o);

  // One solid inside another: a cavity, refused; an unsweepable component named.
  Mesh nested = collected(extrusion(rectangle, 1.5, 1, 1));
  Mesh small = collected(extrusion(rectangle, 1.5, 1, 1));
  for (auto v : small.vertices())
    small.point(v) = CGAL::ORIGIN + ((small.point(v) - CGAL::ORIGIN) * 0.25 + K::Vector_3(0.5, 0.25, 0.5));
  nested.join(small);
  EXPECT_NE(refusal(nested).find("component 1 of 2 (at (0.5, 0.25, 0.5)) lies inside component 0: a solid with a cavity is not sweepable"),
            std::string::npos) << refusal(nested);
  Mesh with_sphere = collected(extrusion(rectangle, 1.5, 1, 1));
  Mesh ball = sphere();
  for (auto v : ball.vertices()) ball.point(v) = ball.point(v) + K::Vector_3(5, 0, 0);
  with_sphere.join(ball);
  EXPECT_NE(refusal(with_sphere).find("solid 1 of 2 is one smooth face"), std::string::npos) << refusal(with_sphere);
}

TEST(TriangleSolid, ChosenFacesAndLayers) {
  const Mesh mesh = extrusion(rectangle, 1.5, 2, 2);
  const Triangle_brep_model model = make_triangle_brep(mesh);
  // The two faces normal to x.
  std::vector<std::size_t> ends;
  for (std::size_t f = 0; f < model.view.faces.size(); ++f)
    if (std::abs(model.view.faces[f].centroid[0] - 1) > 0.9) ends.push_back(f);
  ASSERT_EQ(ends.size(), 2u);
  Triangle_solid_options o;
  o.element_size = 0.25;
  o.source_face = ends[0];
  o.target_face = ends[1];
  o.layers = 5;
  const Cad_mesh_result r = mesh_triangle_mesh_solid(mesh, o);
  check_solid(mesh, r, 1e-9);
  EXPECT_EQ(r.solids[0].source_face, ends[0]);
  EXPECT_EQ(r.solids[0].target_face, ends[1]);
  EXPECT_EQ(r.solids[0].layers, 5);
  EXPECT_EQ(r.solids[0].hexes, 5u * 4u * 6u);
  o.source_face = 99;
  EXPECT_NE(refusal(mesh, o).find("there is no face 99; the segmentation found 6"), std::string::npos);
}

TEST(TriangleSolid, Refusals) {
  Mesh open = extrusion(rectangle, 1, 1, 1);
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);  // a hole: its edges become border
  open.collect_garbage();
  EXPECT_NE(refusal(open).find("the surface is open: the edge from vertex"), std::string::npos) << refusal(open);
  // A face removed from the structure alone (Surface_mesh::remove_face) leaves a broken mesh.
  Mesh broken = extrusion(rectangle, 1, 1, 1);
  broken.remove_face(*broken.faces().begin());
  EXPECT_NE(refusal(broken).find("the mesh is not a valid halfedge structure"), std::string::npos) << refusal(broken);

  // Two boxes in one mesh, the second through the first.
  Mesh crossing = extrusion(rectangle, 1, 1, 1);
  Mesh other = extrusion(rectangle, 1, 1, 1);
  for (auto v : other.vertices()) other.point(v) = other.point(v) + K::Vector_3(0.5, 0.3, 0.4);
  crossing.join(other);
  EXPECT_NE(refusal(crossing).find("the surface intersects itself: triangles"), std::string::npos) << refusal(crossing);

  const std::string round = refusal(sphere());
  EXPECT_NE(round.find("solid 0 is one smooth face (no edge is sharper than the feature angle of 40 degrees)"), std::string::npos) << round;

  // A tetrahedron: four three-sided faces, as the CAD route refuses it.
  Mesh tet;
  const auto a = tet.add_vertex(Point_3(0, 0, 0)), b = tet.add_vertex(Point_3(1, 0, 0)), c = tet.add_vertex(Point_3(0, 1, 0)),
             d = tet.add_vertex(Point_3(0, 0, 1));
  tet.add_face(a, c, b);
  tet.add_face(a, b, d);
  tet.add_face(b, c, d);
  tet.add_face(c, a, d);
  const std::string t = refusal(tet);
  EXPECT_NE(t.find("solid 0 is not one-to-one sweepable: 4 faces cannot be linking faces"), std::string::npos) << t;
}

// The points of a mesh, sorted: equal for two meshes of the same nodes in any order.
std::vector<std::array<double, 3>> sorted_points(const Hex_mesh<Point_3>& mesh) {
  std::vector<std::array<double, 3>> p;
  for (const auto& q : mesh.points) p.push_back({q.x(), q.y(), q.z()});
  std::sort(p.begin(), p.end());
  return p;
}

TEST(TriangleSolidFile, OffStlPlyAndObjMeshTheSame) {
  const fs::path dir = fs::temp_directory_path() / "sweep_mesher_3_triangle_solids";
  fs::create_directories(dir);
  // The L (unstructured caps) and the cylinder (a seam), written by CGAL::IO in every format.
  for (const Mesh& part : {extrusion(ell, 1, 2, 2), extrusion(regular_polygon(24, 1), 2, 1, 3)}) {
    Triangle_solid_options o;
    o.element_size = 0.25;
    const Cad_mesh_result direct = mesh_triangle_mesh_solid(part, o);
    for (const char* name : {"part.off", "part.stl", "part.ply", "part.obj"}) {
      // Binary STL (CGAL's default) stores floats and triangles, not vertices: the points come
      // back rounded to float, the vertices numbered as merged, so the seam may start elsewhere.
      const bool stl = std::string(name) == "part.stl";
      const std::string path = (dir / name).string();
      ASSERT_TRUE(CGAL::IO::write_polygon_mesh(path, part, CGAL::parameters::stream_precision(17))) << name;
      const Mesh back = read_triangle_solid(path);
      EXPECT_EQ(back.number_of_faces(), part.number_of_faces()) << name;
      ASSERT_EQ(back.number_of_vertices(), part.number_of_vertices()) << name;
      // Every point read back exactly (to a float's precision from STL).
      for (auto v : back.vertices()) {
        double nearest = HUGE_VAL;
        for (auto w : part.vertices()) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(back.point(v), part.point(w))));
        EXPECT_LE(nearest, stl ? 1e-7 : 0.0) << name << ": " << back.point(v);
      }
      const Cad_mesh_result r = mesh_triangle_mesh_solid(back, o);
      check_solid(back, r, 0.02);
      EXPECT_EQ(r.solids[0].hexes, direct.solids[0].hexes) << name;
      EXPECT_EQ(r.solids[0].layers, direct.solids[0].layers) << name;
      EXPECT_EQ(r.mesh.boundary_groups.size(), direct.mesh.boundary_groups.size()) << name;
      EXPECT_NEAR(r.solids[0].mesh_volume, direct.solids[0].mesh_volume, (stl ? 1e-6 : 1e-12) * direct.solids[0].mesh_volume) << name;
      if (!stl) EXPECT_EQ(sorted_points(r.mesh), sorted_points(direct.mesh)) << name;  // the same nodes
    }
  }
}

TEST(TriangleSolidFile, UnreadableFilesAndUnknownFormats) {
  const fs::path dir = fs::temp_directory_path() / "sweep_mesher_3_triangle_solids";
  fs::create_directories(dir);
  const auto refused = [&](const std::string& path, Error_code code) {
    try {
      read_triangle_solid(path);
    } catch (const Sweep_error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string missing = (dir / "missing.ply").string();
  fs::remove(missing);
  EXPECT_EQ(refused(missing, Error_code::io_error), "cannot read '" + missing + "': No such file or directory");
  const std::string unknown = (dir / "part.xyz").string();
  std::ofstream(unknown) << "0 0 0\n";
  EXPECT_EQ(refused(unknown, Error_code::invalid_argument),
            "'" + unknown + "': unknown mesh format 'xyz'; expected .off, .stl, .ply or .obj");
  for (const char* name : {"bad.ply", "bad.obj", "bad.stl"}) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0 0\n";
    EXPECT_EQ(refused(path, Error_code::parse_error), "'" + path + "': not a valid " + std::string(name).substr(4) +
                                                          " file (CGAL's reader rejected it or found no faces)") << name;
    std::ofstream(path, std::ios::trunc).flush();
    EXPECT_EQ(refused(path, Error_code::parse_error), "'" + path + "': the file is empty") << name;
  }
}

TEST(TriangleSolidFile, RefusesBadSoups) {
  const fs::path dir = fs::temp_directory_path() / "sweep_mesher_3_triangle_solids";
  fs::create_directories(dir);
  const auto refused = [&](const std::string& text) {
    const std::string path = (dir / "bad.off").string();
    std::ofstream(path) << text;
    try {
      read_triangle_solid(path);
    } catch (const Sweep_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string tet = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  EXPECT_EQ(refused(tet + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n"), "");  // a closed, consistent tetrahedron
  EXPECT_NE(refused(tet + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 2 3\n").find("not consistently oriented: two walk the edge from vertex 0"),
            std::string::npos);
  EXPECT_NE(refused("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n").find("the surface is open"),
            std::string::npos);
}

TEST(TriangleSolidTool, MeshesAnStlFile) {
  const fs::path dir = fs::temp_directory_path() / "sweep_mesher_3_triangle_solids_tool";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto run = [&](const std::string& arguments, std::string& output) {
    const std::string log = (dir / "log.txt").string();
    const std::string command = std::string(SWEEP_MESHER_3_TOOL) + " " + arguments + " > " + log + " 2>&1";
    const int status = std::system(command.c_str());
    std::stringstream out;
    out << std::ifstream(log).rdbuf();
    output = out.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const std::string stl = (dir / "part.stl").string(), msh = (dir / "part.msh").string(), json = (dir / "r.json").string();
  const Mesh part = extrusion(ell, 1, 2, 2);
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(stl, part, CGAL::parameters::stream_precision(17)));
  std::string out;
  ASSERT_EQ(run(stl + " --element-size 0.25 --feature-angle 30 -o " + msh + " --msh-ascii --report " + json, out), 0) << out;
  EXPECT_NE(out.find("translation sweep from face"), std::string::npos) << out;
  EXPECT_NE(out.find("4 layers"), std::string::npos) << out;

  // The report: the solid's sweep, its hexes as many as the mesh's, nodes on the triangles.
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(json));
  ASSERT_EQ(report.at("solids").size(), 1u);
  const auto& solid = report.at("solids")[0];
  EXPECT_EQ(solid.at("sweep_kind"), "translation");
  EXPECT_EQ(solid.at("layers"), 4);
  EXPECT_EQ(solid.at("inverted"), 0);
  EXPECT_EQ(solid.at("hexes"), report.at("hexes"));
  EXPECT_LT(solid.at("max_boundary_distance").get<double>(), 1e-9);
  EXPECT_NEAR(solid.at("solid_volume").get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(solid.at("mesh_volume").get<double>(), 3.0, 1e-9);

  // The mesh: one physical surface group face_<n> per face of the segmentation (the L: 8).
  std::ifstream in(msh);
  std::string line;
  while (std::getline(in, line) && line != "$PhysicalNames") {}
  std::size_t names = 0;
  ASSERT_TRUE(in >> names);
  std::set<std::string> groups;
  for (std::size_t k = 0; k < names; ++k) {
    int dim = 0, tag = 0;
    std::string name;
    ASSERT_TRUE(in >> dim >> tag >> name);
    if (dim == 2) groups.insert(name);
  }
  std::set<std::string> faces;
  for (int f = 0; f < 8; ++f) faces.insert("\"face_" + std::to_string(f) + "\"");
  EXPECT_EQ(groups, faces);

  // The same part as PLY and OBJ: the same mesh.
  for (const char* ext : {"ply", "obj"}) {
    const std::string file = (dir / ("part." + std::string(ext))).string(), mesh_file = (dir / ("part_" + std::string(ext) + ".msh")).string(),
                      report_file = (dir / ("r_" + std::string(ext) + ".json")).string();
    ASSERT_TRUE(CGAL::IO::write_polygon_mesh(file, part, CGAL::parameters::stream_precision(17)));
    std::string said;
    ASSERT_EQ(run(file + " --element-size 0.25 --feature-angle 30 -o " + mesh_file + " --msh-ascii --report " + report_file, said), 0) << said;
    const nlohmann::json other = nlohmann::json::parse(std::ifstream(report_file));
    EXPECT_EQ(other.at("hexes"), report.at("hexes")) << ext;
    EXPECT_EQ(other.at("solids")[0].at("layers"), 4) << ext;
    EXPECT_NEAR(other.at("solids")[0].at("mesh_volume").get<double>(), solid.at("mesh_volume").get<double>(), 1e-12) << ext;
    EXPECT_TRUE(fs::exists(mesh_file)) << ext;
  }
  // An unreadable file and an unknown format: status 2, the file named, nothing written.
  for (const auto& [file, reason] : {std::pair<std::string, std::string>{(dir / "missing.obj").string(), "cannot read '"},
                                     {(dir / "part.xyz").string(), "part.xyz': unknown input format '.xyz'"}}) {
    if (file.find("xyz") != std::string::npos) std::ofstream(file) << "0 0 0\n";
    std::string why;
    EXPECT_NE(run(file + " -o " + (dir / "none.msh").string(), why), 0) << why;
    EXPECT_NE(why.find(reason), std::string::npos) << why;
    EXPECT_FALSE(fs::exists(dir / "none.msh"));
  }

  // Refusals: the reason on stderr, status 2 (bad input), nothing written.
  const auto refused = [&](const std::string& name, const Mesh& mesh, const std::string& reason) {
    const std::string file = (dir / (name + ".stl")).string(), none = (dir / (name + ".msh")).string();
    ASSERT_TRUE(CGAL::IO::write_polygon_mesh(file, mesh, CGAL::parameters::stream_precision(17)));
    std::string why;
    EXPECT_EQ(run(file + " -o " + none, why), 2) << why;
    EXPECT_NE(why.find(reason), std::string::npos) << why;
    EXPECT_FALSE(fs::exists(none)) << name;
  };
  Mesh open = extrusion(rectangle, 1, 1, 1);
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);  // a hole: its edges become border
  open.collect_garbage();
  refused("open", open, "the surface is open");
  refused("sphere", sphere(), "sphere.stl': solid 0 is one smooth face");
  Mesh crossing = extrusion(rectangle, 1, 1, 1);
  Mesh other = extrusion(rectangle, 1, 1, 1);
  for (auto v : other.vertices()) other.point(v) = other.point(v) + K::Vector_3(0.5, 0.3, 0.4);
  crossing.join(other);
  refused("crossing", crossing, "crossing.stl': triangle solid: the surface intersects itself: triangles");
}
