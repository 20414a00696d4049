// SPDX-License-Identifier: GPL-3.0-or-later
// Triangle-mesh caps: reading OFF/STL with an error for every bad file, the parameterized
// surface (exact at the vertices, on the triangles, loops oriented), cap-to-cap volumes swept
// into valid hex meshes (planar to spherical, with holes, different loop sizes, flipped, path).
#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Surface = Triangle_mesh_surface_3<K>;
namespace fs = std::filesystem;

namespace {

const double pi = std::acos(-1.0);

struct Soup {
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> faces;
};

// A triangulated disk (or annulus, inner > 0) of radius `outer` in concentric rings, ring k
// with about `per_ring * radius` vertices, starting at angle `phase`; each point then goes
// through `lift`. Consecutive rings are zipped by angle, faces counter-clockwise seen from +z.
Soup ring_disk(double outer, double inner, int rings, double per_ring, double phase,
               const std::function<Point_3(double, double)>& lift) {
  Soup soup;
  std::vector<std::vector<std::size_t>> ring;
  std::vector<std::vector<double>> angle;
  if (inner == 0) {
    soup.points.push_back(lift(0, 0));
    ring.push_back({0});
    angle.push_back({0});
  }
  for (int k = inner == 0 ? 1 : 0; k <= rings; ++k) {
    const double r = inner + (outer - inner) * k / rings;
    const int n = std::max(6, int(std::lround(per_ring * r)));
    ring.emplace_back();
    angle.emplace_back();
    for (int i = 0; i < n; ++i) {
      const double a = phase + 2 * pi * i / n + (k % 2) * pi / n;
      ring.back().push_back(soup.points.size());
      angle.back().push_back(a);
      soup.points.push_back(lift(r * std::cos(a), r * std::sin(a)));
    }
  }
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    const auto &in = ring[k], &out = ring[k + 1];
    if (in.size() == 1) {
      for (std::size_t i = 0; i < out.size(); ++i) soup.faces.push_back({in[0], out[i], out[(i + 1) % out.size()]});
      continue;
    }
    // Zip: advance on whichever ring's next vertex has the smaller angle.
    std::size_t i = 0, j = 0;
    const double a0 = angle[k][0];
    const auto unwrap = [&](double a) { while (a < a0) a += 2 * pi; return a; };
    while (i < in.size() || j < out.size()) {
      const double ai = i < in.size() ? unwrap(angle[k][(i + 1) % in.size()]) + (i + 1 == in.size() ? 2 * pi : 0) : HUGE_VAL;
      const double aj = j < out.size() ? unwrap(angle[k + 1][(j + 1) % out.size()]) + (j + 1 == out.size() ? 2 * pi : 0) : HUGE_VAL;
      const std::size_t vi = in[i % in.size()], vj = out[j % out.size()];
      if (ai < aj) { soup.faces.push_back({vi, vj, in[(i + 1) % in.size()]}); ++i; }
      else { soup.faces.push_back({vi, vj, out[(j + 1) % out.size()]}); ++j; }
    }
  }
  return soup;
}

// The soup as a checked Surface_mesh.
CGAL::Surface_mesh<Point_3> to_mesh(const Soup& soup) {
  std::vector<internal::Soup_point> points;
  for (const auto& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& f : soup.faces) faces.push_back({f[0], f[1], f[2]});
  return triangle_mesh_from_soup<K>(points, faces, "test mesh");
}

std::function<Point_3(double, double)> plane(double z) {
  return [z](double x, double y) { return Point_3(x, y, z); };
}
// The sphere of radius `rs` whose circle of radius `r` lies at height h, bulging up.
std::function<Point_3(double, double)> sphere(double rs, double r, double h) {
  return [=](double x, double y) {
    return Point_3(x, y, h + std::sqrt(rs * rs - x * x - y * y) - std::sqrt(rs * rs - r * r));
  };
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("triangle_caps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string write_off(const Soup& soup, const std::string& name) {
  const fs::path p = scratch(name);
  std::ofstream out(p);
  out.precision(17);
  out << "OFF\n" << soup.points.size() << " " << soup.faces.size() << " 0\n";
  for (const auto& q : soup.points) out << q.x() << " " << q.y() << " " << q.z() << "\n";
  for (const auto& f : soup.faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return p.string();
}

std::string data(const std::string& name) { return std::string(SWEEP_MESHER_3_TEST_DATA_DIR) + "/caps/" + name; }

// Reading `path` fails with `code` and a message holding the path and `words`.
void expect_read_error(const std::string& path, Error_code code, const std::string& words) {
  try {
    read_triangle_mesh<K>(path);
    ADD_FAILURE() << path << " was read without error";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    std::cout << "[error] " << e.what() << "\n";
  }
}

double min_quad_scaled_jacobian(const Quad_mesh<K>& mesh) {
  double worst = 1;
  for (auto f : mesh.faces()) {
    std::array<Point_3, 4> p;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[k++] = mesh.point(v);
    worst = std::min(worst, quad_quality(p).scaled_jacobian);
  }
  return worst;
}

struct Swept {
  Cap_to_cap_volume_3<K> volume;
  Sweep_result<K> result;
  double cap_min_sj;
};

template <class NamedParameters>
Swept sweep_caps(const Surface& a, const Surface& b, int layers, const NamedParameters& options,
                 const std::string& name) {
  auto v = make_cap_to_cap_volume<K>(a, b, layers, options);
  const auto cap = mesh_source_cap(v);
  auto result = sweep<K>(v.volume, cap);
  const double cap_sj = min_quad_scaled_jacobian(cap);
  std::cout << "[sweep] " << name << ": " << result.report.hexes << " hexes, min scaled Jacobian "
            << result.report.min_scaled_jacobian << ", mean " << result.report.mean_scaled_jacobian
            << ", source cap min quad scaled Jacobian " << cap_sj << ", target cap min "
            << min_quad_scaled_jacobian(result.target_mesh) << "\n  note: " << v.note << "\n";
  return {std::move(v), std::move(result), cap_sj};
}

} // namespace

TEST(Triangle_mesh_surface, VerticesHitExactlyAndLoopsAreOriented) {
  const Soup soup = ring_disk(1.0, 0.35, 5, 30, 0.1, sphere(1.3, 1.0, 0.0));
  const Surface s(to_mesh(soup));
  ASSERT_EQ(s.number_of_vertices(), soup.points.size());
  for (std::size_t i = 0; i < s.number_of_vertices(); ++i) {
    const Point_2 q = s.uv(i);
    EXPECT_TRUE(s(q.x(), q.y()) == soup.points[i]) << "vertex " << i;
  }
  ASSERT_EQ(s.number_of_loops(), 2u);
  const auto loops = s.boundary_loops();
  EXPECT_GT(twice_signed_area<K>(loops[0]), 0);
  EXPECT_LT(twice_signed_area<K>(loops[1]), 0);
  // Loop 0 is the outer circle (the longer), on the circle of centre (1/2,1/2), radius 1/2.
  EXPECT_GT(s.loop_length(0), s.loop_length(1));
  for (const auto& p : loops[0]) EXPECT_NEAR(std::hypot(p.x() - 0.5, p.y() - 0.5), 0.5, 1e-12);
  for (std::size_t i : s.loop_vertices(0)) EXPECT_NEAR(std::hypot(soup.points[i].x(), soup.points[i].y()), 1.0, 1e-12);
  // The mirror: the same points, u negated, outer loop still counter-clockwise but walked the
  // other way round on the mesh.
  const Surface m = s.mirrored();
  const auto mirrored_loops = m.boundary_loops();
  EXPECT_GT(twice_signed_area<K>(mirrored_loops[0]), 0);
  EXPECT_LT(twice_signed_area<K>(mirrored_loops[1]), 0);
  EXPECT_EQ(m.loop_vertices(0)[0], s.loop_vertices(0)[0]);
  EXPECT_EQ(m.loop_vertices(0)[1], s.loop_vertices(0).back());
  for (std::size_t i = 0; i < m.number_of_vertices(); i += 7) {
    EXPECT_TRUE(m.uv(i) == Point_2(-s.uv(i).x(), s.uv(i).y()));
    EXPECT_TRUE(m(m.uv(i).x(), m.uv(i).y()) == soup.points[i]);
  }
}

TEST(Triangle_mesh_surface, EvaluationLiesOnTheTrianglesWithTheirDerivatives) {
  const Soup soup = ring_disk(1.0, 0, 6, 25, 0.0, sphere(1.25, 1.0, 0.5));
  const Surface s(to_mesh(soup));
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& t = soup.faces[f];
    const double w[3] = {0.2, 0.3, 0.5};
    const Point_2 a = s.uv(t[0]), b = s.uv(t[1]), c = s.uv(t[2]);
    const Point_2 q(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y());
    const Point_3 expected(w[0] * soup.points[t[0]].x() + w[1] * soup.points[t[1]].x() + w[2] * soup.points[t[2]].x(),
                           w[0] * soup.points[t[0]].y() + w[1] * soup.points[t[1]].y() + w[2] * soup.points[t[2]].y(),
                           w[0] * soup.points[t[0]].z() + w[1] * soup.points[t[1]].z() + w[2] * soup.points[t[2]].z());
    EXPECT_LT(std::sqrt(CGAL::squared_distance(s(q.x(), q.y()), expected)), 1e-12) << "face " << f;
    // phi is affine on the triangle: a small step is exactly du and dv times the step.
    const double h = 1e-4 * std::sqrt(CGAL::squared_distance(a, b));
    const auto du = s.du(q.x(), q.y()), dv = s.dv(q.x(), q.y());
    const auto step_u = s(q.x() + h, q.y()) - s(q.x(), q.y()), step_v = s(q.x(), q.y() + h) - s(q.x(), q.y());
    EXPECT_LT(std::sqrt((step_u - h * du).squared_length()), 1e-9 * h * (1 + std::sqrt(du.squared_length())));
    EXPECT_LT(std::sqrt((step_v - h * dv).squared_length()), 1e-9 * h * (1 + std::sqrt(dv.squared_length())));
  }
  // The parameterization preserves the orientation: du x dv along the mesh normal (+z up here).
  const auto n = CGAL::cross_product(s.du(0.5, 0.5), s.dv(0.5, 0.5));
  EXPECT_GT(n.z(), 0);
}

TEST(Triangle_mesh_surface, WithAnExactKernelEvaluationIsTheExactBarycentricCombination) {
  using E = CGAL::Exact_predicates_exact_constructions_kernel;
  const Soup soup = ring_disk(1.0, 0, 3, 16, 0.0, sphere(1.4, 1.0, 0.0));
  std::vector<internal::Soup_point> points;
  for (const auto& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& f : soup.faces) faces.push_back({f[0], f[1], f[2]});
  const Triangle_mesh_surface_3<E> s(triangle_mesh_from_soup<E>(points, faces, "exact mesh"));
  for (std::size_t f = 0; f < soup.faces.size(); f += 5) {
    const auto& t = soup.faces[f];
    const E::Point_2 q = CGAL::centroid(s.uv(t[0]), s.uv(t[1]), s.uv(t[2]));
    EXPECT_TRUE(s(q.x(), q.y()) == CGAL::centroid(s.point(t[0]), s.point(t[1]), s.point(t[2]))) << "face " << f;
  }
  // Resampled boundary nodes: exactly on the boundary edges, in (u,v) and in 3D.
  const auto loop = s.loop_vertices(0);
  for (const auto& node : s.resample_loop(0, 10, 0.1)) {
    const E::Point_3 p = s(node.x(), node.y());
    bool on_an_edge = false;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const auto &a = s.point(loop[k]), &b = s.point(loop[(k + 1) % loop.size()]);
      on_an_edge = on_an_edge || (CGAL::collinear(a, b, p) && CGAL::collinear_are_ordered_along_line(a, p, b));
    }
    EXPECT_TRUE(on_an_edge);
  }
}

TEST(Triangle_mesh_surface, OutsideTheDomainOrInAHoleIsAnErrorNamingTheUv) {
  const Surface s(to_mesh(ring_disk(1.0, 0.4, 4, 30, 0.0, plane(0))));
  for (const auto& q : {Point_2(2.0, 0.25), Point_2(0.5, 0.5), Point_2(0.999, 0.999)}) {
    try {
      s(q.x(), q.y());
      ADD_FAILURE() << "no error at " << q;
    } catch (const Sweep_error& e) {
      EXPECT_EQ(e.code(), Error_code::invalid_surface);
      EXPECT_NE(std::string(e.what()).find("outside the parameter domain"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("(" + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ")"),
                std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(s.du(2.0, 2.0), Sweep_error);
}

TEST(Triangle_mesh_surface, ResamplesALoopEvenlyByArcLength) {
  const Surface s(to_mesh(ring_disk(1.0, 0, 4, 37, 0.3, sphere(2.0, 1.0, 0.0))));
  const auto nodes = s.resample_loop(0, 20, 0.05);
  ASSERT_EQ(nodes.size(), 20u);
  EXPECT_GT(twice_signed_area<K>(nodes), 0);
  const auto first_vertex = s.point(s.loop_vertices(0)[0]);
  const Point_3 first = s(nodes[0].x(), nodes[0].y());
  EXPECT_NEAR(std::sqrt(CGAL::squared_distance(first, first_vertex)), 0.05, 1e-3);
  // On the boundary circle, evenly spaced in angle (arc length of a fine polygon of a circle).
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Point_3 p = s(nodes[k].x(), nodes[k].y()), q = s(nodes[(k + 1) % 20].x(), nodes[(k + 1) % 20].y());
    EXPECT_NEAR(p.z(), 0, 1e-12);
    // On the 37-gon: between its inradius and the circle.
    EXPECT_LE(std::hypot(p.x(), p.y()), 1.0 + 1e-12);
    EXPECT_GE(std::hypot(p.x(), p.y()), std::cos(pi / 37) - 1e-12);
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(p, q)), 2 * std::sin(pi / 20), 8e-3);
  }
}

TEST(Read_triangle_mesh, ReadsOffAndStlToTheSameMesh) {
  const Soup soup = ring_disk(1.0, 0, 3, 20, 0.0, plane(0));
  const std::string off = write_off(soup, "disk.off");
  const auto mesh = read_triangle_mesh<K>(off);
  EXPECT_EQ(mesh.number_of_vertices(), soup.points.size());
  EXPECT_EQ(mesh.number_of_faces(), soup.faces.size());
  const fs::path stl = scratch("disk.stl");
  {
    std::ofstream out(stl);
    out.precision(17);
    out << "solid disk\n";
    for (const auto& f : soup.faces) {
      out << "facet normal 0 0 1\nouter loop\n";
      for (std::size_t i : f) out << "vertex " << soup.points[i].x() << " " << soup.points[i].y() << " " << soup.points[i].z() << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid disk\n";
  }
  const auto from_stl = read_triangle_mesh<K>(stl.string());
  EXPECT_EQ(from_stl.number_of_vertices(), soup.points.size());
  EXPECT_EQ(from_stl.number_of_faces(), soup.faces.size());
  EXPECT_EQ(Surface(from_stl).number_of_loops(), 1u);
}

TEST(Read_triangle_mesh, EveryBadFileGivesAClearError) {
  expect_read_error(data("missing.off"), Error_code::io_error, "No such file");
  expect_read_error(data("empty.off"), Error_code::parse_error, "the file is empty");
  expect_read_error(data("not_off.off"), Error_code::parse_error, "not an OFF file");
  expect_read_error(data("truncated.off"), Error_code::parse_error, "truncated");
  expect_read_error(data("nan.off"), Error_code::parse_error, "vertex 1's y is NaN");
  expect_read_error(data("quads.off"), Error_code::invalid_mesh, "face 0 has 4 vertices; only triangles");
  expect_read_error(data("nonmanifold_edge.off"), Error_code::invalid_mesh, "face 2 makes the mesh non-manifold");
  expect_read_error(data("pinched_vertex.off"), Error_code::invalid_mesh, "non-manifold");
  expect_read_error(data("closed_tetrahedron.off"), Error_code::invalid_mesh, "closed surface");
  expect_read_error(data("two_pieces.off"), Error_code::invalid_mesh, "2 connected components");
  expect_read_error(data("isolated_vertex.off"), Error_code::invalid_mesh, "vertex 3 belongs to no face");
  expect_read_error(data("degenerate_triangle.off"), Error_code::invalid_mesh, "face 1 is degenerate");
  const fs::path other = scratch("disk.xyz");
  std::ofstream(other) << "1 2 3\n";
  expect_read_error(other.string(), Error_code::invalid_argument, "unknown mesh format");
  const fs::path bad_stl = scratch("bad.stl");
  std::ofstream(bad_stl) << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n";
  expect_read_error(bad_stl.string(), Error_code::parse_error, "not a valid stl file");
}

TEST(Cap_to_cap, UnstructuredMesherOnACurvedTriangleCap) {
  const Surface cap(read_triangle_mesh<K>(write_off(ring_disk(1.0, 0, 10, 40, 0.0, sphere(1.2, 1.0, 0.0)), "dome.off")));
  const auto loops = std::vector<std::vector<Point_2>>{cap.resample_loop(0, 40)};
  const auto mesh = mesh_cap_unstructured<K>(cap, loops, 0.15);
  check_all_quads<K>(mesh);
  const auto uv = uv_map<K>(mesh);
  for (auto v : mesh.vertices()) EXPECT_TRUE(mesh.point(v) == cap(uv[v].x(), uv[v].y()));
  const double sj = min_quad_scaled_jacobian(mesh);
  std::cout << "[cap] dome (bulge 0.54 over radius 1): " << mesh.number_of_faces() << " quads, min scaled Jacobian " << sj << "\n";
  EXPECT_GE(sj, 0.3);
}

TEST(Cap_to_cap, PlanarDiskToSphericalCap) {
  const Surface disk(read_triangle_mesh<K>(write_off(ring_disk(1.0, 0, 8, 36, 0.0, plane(0)), "disk8.off")));
  const Surface dome(read_triangle_mesh<K>(write_off(ring_disk(1.0, 0, 8, 36, 0.0, sphere(1.5, 1.0, 1.5)), "dome8.off")));
  const auto s = sweep_caps(disk, dome, 10, parameters::element_size(0.15), "disk to spherical cap");
  EXPECT_FALSE(s.volume.target_mirrored);
  EXPECT_EQ(s.result.report.inverted, 0u);
  EXPECT_GT(s.result.report.min_scaled_jacobian, 0.4);
  EXPECT_EQ(s.result.statistics.folded_side_quads, 0u);
  EXPECT_GE(s.cap_min_sj, 0.3);
  // The top level is on the dome's triangles: within the chord sag of the sphere, below it.
  const Point_3 centre(0, 0, 1.5 - std::sqrt(1.5 * 1.5 - 1.0));
  for (auto v : s.result.target_mesh.vertices()) {
    const double r = std::sqrt(CGAL::squared_distance(s.result.target_mesh.point(v), centre));
    EXPECT_LE(r, 1.5 + 1e-12);
    EXPECT_GE(r, 1.5 - 1e-2);
  }
  // Corresponding boundary nodes straight above each other (the ruled sides are vertical).
  const auto& src = s.volume.volume.source.loops[0];
  const auto& tgt = s.volume.volume.target.loops[0];
  for (std::size_t k = 0; k < src.size(); ++k) {
    const Point_3 a = disk(src[k].x(), src[k].y()), b = dome(tgt[k].x(), tgt[k].y());
    EXPECT_NEAR(a.x(), b.x(), 1e-3);
    EXPECT_NEAR(a.y(), b.y(), 1e-3);
  }
}

TEST(Cap_to_cap, CapsWithHolesAndDifferentVertexCountsMatchByArcLength) {
  // Source: annulus at z = 0, 12 per unit radius, phase 0; target: a spherical annulus above,
  // 17 per unit radius (other vertex counts on both loops), turned by 0.3 rad.
  const Surface source(to_mesh(ring_disk(1.0, 0.4, 6, 48, 0.0, plane(0))));
  const Surface target(to_mesh(ring_disk(1.0, 0.4, 6, 61, 0.3, sphere(2.0, 1.0, 1.2))));
  ASSERT_NE(source.loop_vertices(0).size(), target.loop_vertices(0).size());
  ASSERT_NE(source.loop_vertices(1).size(), target.loop_vertices(1).size());
  const auto s = sweep_caps(source, target, 8, parameters::element_size(0.12), "annulus to spherical annulus");
  EXPECT_EQ(s.result.report.inverted, 0u);
  EXPECT_GT(s.result.report.min_scaled_jacobian, 0.3);
  EXPECT_EQ(s.volume.target_loop[1], 1u);
  for (std::size_t l = 0; l < 2; ++l) {
    const auto& a = s.volume.volume.source.loops[l];
    const auto& b = s.volume.volume.target.loops[l];
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.size() % 2, 0u);
    // Node k of both loops at the same angle about the z axis.
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Point_3 p = source(a[k].x(), a[k].y()), q = target(b[k].x(), b[k].y());
      double d = std::atan2(q.y(), q.x()) - std::atan2(p.y(), p.x());
      d = std::remainder(d, 2 * pi);
      EXPECT_LT(std::abs(d), 0.02) << "loop " << l << ", node " << k;
    }
  }
}

TEST(Cap_to_cap, GivenNodeCountsAndAFlippedTargetMesh) {
  Soup flipped = ring_disk(1.0, 0, 6, 30, 0.5, sphere(1.6, 1.0, 1.0));
  for (auto& f : flipped.faces) std::swap(f[1], f[2]);
  const Surface source(to_mesh(ring_disk(1.0, 0, 6, 30, 0.0, plane(0))));
  const Surface target(to_mesh(flipped));
  const auto s = sweep_caps(source, target, 6, parameters::loop_nodes(std::vector<std::size_t>{32}),
                            "disk to a downward-facing dome mesh");
  EXPECT_TRUE(s.volume.target_mirrored);
  EXPECT_EQ(s.volume.volume.source.loops[0].size(), 32u);
  // Walked the same way round about the sweep: node k of both loops at the same angle.
  for (std::size_t k = 0; k < 32; ++k) {
    const Point_2 a = s.volume.volume.source.loops[0][k], b = s.volume.volume.target.loops[0][k];
    const Point_3 p = source(a.x(), a.y()), q = target.mirrored()(b.x(), b.y());
    EXPECT_LT(std::abs(std::remainder(std::atan2(q.y(), q.x()) - std::atan2(p.y(), p.x()), 2 * pi)), 0.02) << "node " << k;
  }
  EXPECT_EQ(s.result.report.inverted, 0u);
  EXPECT_GT(s.result.report.min_scaled_jacobian, 0.3);
  EXPECT_THROW(make_cap_to_cap_volume<K>(source, target, 6, parameters::loop_nodes(std::vector<std::size_t>{31})),
               Sweep_error);
  EXPECT_THROW(make_cap_to_cap_volume<K>(source, target, 6), Sweep_error);  // no size, no counts
  const Surface holed(to_mesh(ring_disk(1.0, 0.4, 4, 30, 0.0, plane(2))));
  try {
    make_cap_to_cap_volume<K>(source, holed, 6, parameters::element_size(0.2));
    ADD_FAILURE() << "loops of different counts accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::loop_mismatch);
    EXPECT_NE(std::string(e.what()).find("1 boundary loop(s), the target cap 2"), std::string::npos) << e.what();
  }
}

TEST(Cap_to_cap, AlongACurvedPath) {
  // A quarter arc of radius 3 about the y axis from the disk at the origin (normal +z) to a
  // disk at (3, 0, 3) facing +x; the path carries the loop through its frames.
  const Surface source(to_mesh(ring_disk(0.8, 0, 5, 30, 0.0, plane(0))));
  Soup turned = ring_disk(0.8, 0, 5, 34, 0.2, [](double x, double y) { return Point_3(3, y, 3 - x); });
  // In the plane x = 3, counter-clockwise seen from +x (its normal along the path's end tangent).
  const Surface end_cap(to_mesh(turned));
  std::vector<Path_kernel::Point_3> path;
  for (int k = 0; k <= 8; ++k) {
    const double a = 0.5 * pi * k / 8;
    path.emplace_back(3 - 3 * std::cos(a), 0, 3 * std::sin(a));
  }
  const auto s = sweep_caps(source, end_cap, 20, parameters::element_size(0.12).path(path), "disk along a quarter arc");
  EXPECT_EQ(s.result.report.inverted, 0u);
  EXPECT_GT(s.result.report.min_scaled_jacobian, 0.3);
  EXPECT_EQ(s.result.statistics.folded_side_quads, 0u);
  // Mid-sweep level nodes lie on the torus of the swept circle: distance 0.8 from the arc.
  const auto& mid = s.result.level_loops.points[10];
  for (const auto& p : mid) {
    const double rho = std::hypot(p.x() - 3, p.z());
    EXPECT_NEAR(std::hypot(rho - 3, p.y()), 0.8, 0.01);
  }
}

// Triangle-mesh caps whose triangles run either way: Triangle_mesh_surface_3 parameterizes
// each with its outer loop counter-clockwise in (u,v) (mirroring where needed), so the sweep
// meets the same caps, and nothing folds.
TEST(Cap_to_cap, CapsMeshedEitherWayRoundGiveTheSameVolume) {
  const auto flipped = [](Soup soup) {
    for (auto& f : soup.faces) std::swap(f[1], f[2]);
    return soup;
  };
  const Soup source = ring_disk(1.0, 0.4, 6, 48, 0.0, plane(0));
  const Soup target = ring_disk(1.0, 0.4, 6, 48, 0.0, sphere(2.0, 1.0, 1.2));
  const auto plain = sweep_caps(Surface(to_mesh(source)), Surface(to_mesh(target)), 8, parameters::element_size(0.12),
                                "annulus to spherical annulus");
  const auto both = sweep_caps(Surface(to_mesh(flipped(source))), Surface(to_mesh(flipped(target))), 8,
                               parameters::element_size(0.12), "the same, both caps' triangles reversed");
  for (const auto* s : {&plain, &both}) {
    EXPECT_EQ(s->result.report.inverted, 0u);
    EXPECT_EQ(s->result.statistics.folded_target_quads_before, 0u);
    EXPECT_FALSE(s->result.statistics.smoothed_target_cap);
    EXPECT_GT(s->result.report.min_scaled_jacobian, 0.3);
    EXPECT_EQ(uv_orientation<K>(s->result.target_mesh), CGAL::LEFT_TURN);
  }
  // The same loops; the cap meshes differ (the mesher meets mirrored (u,v)), their quality
  // not by much.
  EXPECT_EQ(both.result.level_loops.points[0].size(), plain.result.level_loops.points[0].size());
  EXPECT_NEAR(both.result.report.mean_scaled_jacobian, plain.result.report.mean_scaled_jacobian, 0.02);
}
