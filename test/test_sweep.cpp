// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep from a volume description to hexes: exact positions for affine volumes, the
// well-posed fit where Knupp's normal equations are singular, conformity, orientation and
// the extrusion identity of the scaled Jacobian.
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/Assembly_3.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <functional>
#include <map>

using namespace Sweep_mesher_3;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

// The volume X(u, v, t) over the unit square (u, v) in [0,1]^2 and t in [0,1], its loop split
// into four chains of n segments, and its source cap mesh (n x n, by TFI).
template <class K>
struct Box_volume {
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  using Point_3 = typename K::Point_3;
  std::function<Point_3(const FT&, const FT&, const FT&)> X;
  Sweep_volume_3<K> volume;
  Quad_mesh<K> source_mesh;

  Box_volume(std::function<Point_3(const FT&, const FT&, const FT&)> x, int n, Level_distribution levels)
    : X(std::move(x))
  {
    std::vector<Point_2> loop;
    const auto corner = [](int c) { return std::array<int, 2>{{c == 1 || c == 2, c >= 2}}; };
    for (int c = 0; c < 4; ++c) {
      const auto a = corner(c), b = corner((c + 1) % 4);
      for (int i = 0; i < n; ++i) {
        const FT s = FT(i) / FT(n);
        loop.push_back(Point_2(FT(a[0]) + s * FT(b[0] - a[0]), FT(a[1]) + s * FT(b[1] - a[1])));
      }
    }
    const Parameter_domain<FT> domain{FT(-1), FT(2), FT(-1), FT(2)};
    const auto fx = X;
    volume.source.surface = Function_surface_3<K>([fx](const FT& u, const FT& v) { return fx(u, v, FT(0)); }, domain);
    volume.target.surface = Function_surface_3<K>([fx](const FT& u, const FT& v) { return fx(u, v, FT(1)); }, domain);
    volume.source.loops = volume.target.loops = {loop};
    volume.chain_starts = {{0, std::size_t(n), std::size_t(2 * n), std::size_t(3 * n)}};
    volume.sides.resize(1);
    std::vector<FT> s_values;
    for (int i = 0; i <= n; ++i) s_values.push_back(FT(i) / FT(n));
    for (int c = 0; c < 4; ++c) {
      const auto a = corner(c), b = corner((c + 1) % 4);
      Function_surface_3<K> side(
          [fx, a, b](const FT& s, const FT& t) {
            return fx(FT(a[0]) + s * FT(b[0] - a[0]), FT(a[1]) + s * FT(b[1] - a[1]), t);
          },
          {FT(0), FT(1), FT(0), FT(1)});
      volume.sides[0].push_back({side, s_values, s_values});
    }
    volume.levels = levels;
    source_mesh = mesh_cap_structured<K>(volume.source.surface, loop, {0, std::size_t(n), std::size_t(2 * n), std::size_t(3 * n)});
  }
};

// A volume whose every level is an affine image of the source: scaled by 1 + t, sheared,
// moved and lifted.
template <class K>
typename K::Point_3 affine_levels(const typename K::FT& u, const typename K::FT& v, const typename K::FT& t) {
  using FT = typename K::FT;
  const FT scale = FT(1) + t;
  return typename K::Point_3(scale * (u + FT(1) / FT(5) * v) + FT(1) / FT(2) * t, scale * v + FT(3) / FT(10) * t,
                             FT(2) * t + FT(1) / FT(10) * u);
}

// Every face shared by at most two hexes, shared faces listed in opposite directions; returns
// the number of boundary faces.
template <class P>
std::size_t check_conformity(const Hex_mesh<P>& mesh) {
  std::map<std::array<std::uint32_t, 4>, std::vector<std::array<std::uint32_t, 4>>> faces;
  for (const auto& h : mesh.hexes)
    for (const auto& f : test_support::hex_faces) {
      std::array<std::uint32_t, 4> face{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      auto key = face;
      std::sort(key.begin(), key.end());
      faces[key].push_back(face);
    }
  std::size_t boundary = 0;
  for (const auto& [key, list] : faces) {
    EXPECT_LE(list.size(), 2u);
    if (list.size() == 1) ++boundary;
    if (list.size() == 2) {
      // Opposite orientation: the second, read backwards, is a rotation of the first.
      auto reversed = list[1];
      std::reverse(reversed.begin(), reversed.end());
      bool rotation = false;
      for (int s = 0; s < 4; ++s) {
        std::rotate(reversed.begin(), reversed.begin() + 1, reversed.end());
        rotation = rotation || reversed == list[0];
      }
      EXPECT_TRUE(rotation);
    }
  }
  return boundary;
}

} // namespace

template <class K>
class Affine_sweep : public ::testing::Test {};
using Kernels = ::testing::Types<Epick, Epeck>;
TYPED_TEST_SUITE(Affine_sweep, Kernels);

// Planar loops: Knupp's system is regular when the level's centroid leaves the loops' plane;
// the centred fit, the default, is singular on planar loops, so every level map falls back to
// the normal-constrained fit. Both are exact for these affine levels.
TYPED_TEST(Affine_sweep, InnerNodesAreAtTheirAnalyticPositions) {
  for (const Layer_fit fit : {Layer_fit::centred, Layer_fit::knupp}) {
    SCOPED_TRACE(fit == Layer_fit::knupp ? "knupp" : "centred");
    using K = TypeParam;
    using FT = typename K::FT;
    const int n = 4, r = 5;
    Box_volume<K> box(affine_levels<K>, n, Level_distribution::uniform(r));
    const auto result = sweep<K>(box.volume, box.source_mesh, parameters::edge_nodes(Edge_nodes::parameter).layer_fit(fit));
    const auto& mesh = result.mesh;
    ASSERT_EQ(mesh.hexes.size(), std::size_t(n * n * r));
    ASSERT_EQ(mesh.points.size(), std::size_t((n + 1) * (n + 1) * (r + 1)));
    const auto uv = uv_map<K>(box.source_mesh);
    const std::size_t nodes = box.source_mesh.number_of_vertices();
    std::size_t v_index = 0;
    for (auto v : box.source_mesh.vertices()) {
      for (int k = 0; k <= r; ++k) {
        const auto expected = box.X(uv[v].x(), uv[v].y(), FT(k) / FT(r));
        const auto& actual = mesh.points[std::size_t(k) * nodes + v_index];
        if constexpr (internal::is_exact<K>) EXPECT_EQ(actual, expected) << "node " << v_index << " level " << k;
        else EXPECT_LT(std::sqrt(CGAL::squared_distance(actual, expected)), 1e-12) << "node " << v_index << " level " << k;
      }
      ++v_index;
    }
    EXPECT_EQ(result.report.inverted, 0u);
    EXPECT_EQ(result.statistics.folded_side_quads, 0u);
    EXPECT_EQ(result.statistics.normal_constrained_fits, fit == Layer_fit::knupp ? 0u : 2u * (r - 1));
    EXPECT_EQ(check_conformity(mesh), std::size_t(2 * n * n + 4 * n * r));
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) EXPECT_EQ(mesh.hex_layer[h], int(h / (n * n)));
  }
}

TYPED_TEST(Affine_sweep, HexesArePositiveWhicheverWayTheSourceFacesRun) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  // Mirrored in z: the source faces, counter-clockwise in (u,v), now run against the sweep.
  Box_volume<K> box([](const FT& u, const FT& v, const FT& t) { return Point_3(u, v, -t); }, 3,
                    Level_distribution::uniform(2));
  const auto result = sweep<K>(box.volume, box.source_mesh);
  EXPECT_TRUE(result.statistics.reversed_source_faces);
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_NEAR(result.report.min_scaled_jacobian, 1.0, 1e-12);
  for (const auto& h : result.mesh.hexes) {
    std::array<Point_3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = result.mesh.points[h[i]];
    EXPECT_FALSE(is_inverted<K>(p));
  }
}

// Planar loops whose centroids differ only within their plane make N of (23) singular: the
// fit must say so and fall back to the well-posed fit, which is exact on the plane.
TYPED_TEST(Affine_sweep, SingularKnuppSystemFallsBackToTheNormalConstrainedFit) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  std::vector<Point_3> from, to;
  const auto turn = [](const Point_3& p) {  // a quarter turn in the plane z = 0 and a shift in x
    return Point_3(-p.y() + FT(3), p.x(), p.z());
  };
  for (const auto& p : {Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(2, 1, 0), Point_3(0, 1, 0)}) {
    from.push_back(p);
    to.push_back(turn(p));
  }
  const auto fit = fit_affine_map_3<K>(from, to, {4}, Layer_fit::knupp);
  EXPECT_TRUE(fit.used_normal_constrained_fit);
  for (const auto& p : {Point_3(FT(1) / FT(3), FT(1) / FT(2), 0), Point_3(5, -2, 0)}) {
    if constexpr (internal::is_exact<K>) EXPECT_EQ(fit.map(p), turn(p));
    else EXPECT_LT(std::sqrt(CGAL::squared_distance(fit.map(p), turn(p))), 1e-12);
  }
  // The unit normal goes to the unit normal (both loops have the same size here).
  const Point_3 up = fit.map(Point_3(FT(1), FT(1) / FT(2), FT(1)));
  EXPECT_NEAR(CGAL::to_double(up.z()), 1.0, 1e-12);
}

// Non-planar loops (a square with its corners lifted alternately) under a rotation about an
// axis far from them, and under a general affine map: the centred fit reproduces both
// exactly (== with exact FT); Knupp's linear map in shifted co-ordinates only the affine map
// that fixes the shift direction, and the normal-constrained fit only the rotation.
TYPED_TEST(Affine_sweep, CentredFitIsExactForAffineImagesOfNonPlanarLoops) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  // A quarter turn about the z-axis through (10, 0, 0).
  const auto turn = [](const Point_3& p) -> Point_3 { return Point_3(FT(10) - p.y(), p.x() - FT(10), p.z()); };
  const auto affine = [](const Point_3& p) -> Point_3 {
    return Point_3(FT(2) * p.x() + p.y() + FT(1), FT(3) * p.y() - p.z(), p.x() + FT(1) / FT(2) * p.z() + FT(5));
  };
  std::vector<Point_3> from;
  for (const auto& p : {Point_3(0, 0, 1), Point_3(2, 0, -1), Point_3(2, 2, 1), Point_3(0, 2, -1), Point_3(1, 0, 0),
                        Point_3(2, 1, 0), Point_3(1, 2, 0), Point_3(0, 1, 0)})
    from.push_back(p);
  const Point_3 probe(FT(1) / FT(3), FT(5) / FT(7), FT(2));
  const auto error = [&](const Affine_fit_3_result<K>& fit, const Point_3& expected) {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(fit.map(probe), expected)));
  };
  for (const auto& image : {std::function<Point_3(const Point_3&)>(turn), std::function<Point_3(const Point_3&)>(affine)}) {
    std::vector<Point_3> to;
    for (const auto& p : from) to.push_back(image(p));
    const auto centred = fit_affine_map_3<K>(from, to, {8}, Layer_fit::centred);
    EXPECT_FALSE(centred.used_normal_constrained_fit);
    if constexpr (internal::is_exact<K>) EXPECT_EQ(centred.map(probe), image(probe));
    else EXPECT_LT(error(centred, image(probe)), 1e-12);
  }
  std::vector<Point_3> turned, mapped;
  for (const auto& p : from) { turned.push_back(turn(p)); mapped.push_back(affine(p)); }
  EXPECT_GT(error(fit_affine_map_3<K>(from, turned, {8}, Layer_fit::knupp), turn(probe)), 0.1);
  EXPECT_LT(error(fit_affine_map_3<K>(from, turned, {8}, Layer_fit::normal_constrained), turn(probe)), 1e-12);
  EXPECT_GT(error(fit_affine_map_3<K>(from, mapped, {8}, Layer_fit::normal_constrained), affine(probe)), 0.01);
}

// A first layer a millionth of the sweep's length makes (23) nearly singular in double: the
// sweep detects it, uses the well-posed fit and still puts every node where it belongs.
TEST(Sweep, NearlySingularFirstLayerIsDetectedAndStaysExactForAffineLevels) {
  using K = Epick;
  std::vector<double> levels{0.0, 1e-7, 1e-3, 0.2, 0.6, 1.0};
  Box_volume<K> box(affine_levels<K>, 4, Level_distribution::given(levels));
  const auto result = sweep<K>(box.volume, box.source_mesh, parameters::edge_nodes(Edge_nodes::parameter));
  EXPECT_GT(result.statistics.normal_constrained_fits, 0u);
  EXPECT_EQ(result.report.inverted, 0u);
  const auto uv = uv_map<K>(box.source_mesh);
  const std::size_t nodes = box.source_mesh.number_of_vertices();
  std::size_t i = 0;
  for (auto v : box.source_mesh.vertices()) {
    for (std::size_t k = 0; k < levels.size(); ++k)
      EXPECT_LT(std::sqrt(CGAL::squared_distance(result.mesh.points[k * nodes + i], box.X(uv[v].x(), uv[v].y(), levels[k]))), 1e-12);
    ++i;
  }
}

// A straight sweep of a planar quad mesh along a direction at angle alpha from its normal:
// each hex's corner scaled Jacobians are its quad's times cos(alpha) (quality_metrics.md). The
// hex measure also takes the centre, sin of the angle between the quad's mid-lines, times
// cos(alpha), which on a non-parallelogram quad can be the smaller of the two.
TEST(Sweep, ObliqueExtrusionScalesTheScaledJacobianByTheCosine) {
  using K = Epick;
  using Point_3 = K::Point_3;
  using Vector_3 = K::Vector_3;
  for (double alpha : {0.0, 0.3, 0.9}) {
    const auto X = [alpha](double u, double v, double t) {
      const double x = u + 0.4 * v + 0.3 * u * v, y = v - 0.2 * u;
      return Point_3(x + 1.5 * t * std::sin(alpha), y, 1.5 * t * std::cos(alpha));
    };
    Box_volume<K> box(X, 5, Level_distribution::uniform(3));
    // Levels at t = t_k stay parallel to the source; the edge mesher would tilt them
    // towards the sweep direction's normal.
    const auto result = sweep<K>(box.volume, box.source_mesh, parameters::edge_nodes(Edge_nodes::parameter));
    double min_quad = 1, min_expected = 1;
    for (auto f : box.source_mesh.faces()) {
      std::array<Point_3, 4> q;
      int i = 0;
      for (auto v : CGAL::vertices_around_face(box.source_mesh.halfedge(f), box.source_mesh)) q[i++] = box.source_mesh.point(v);
      const double corners = quad_quality(q).scaled_jacobian;
      const Vector_3 x1 = (q[1] - q[0]) + (q[2] - q[3]), x2 = (q[3] - q[0]) + (q[2] - q[1]);
      const double centre = std::sqrt(CGAL::cross_product(x1, x2).squared_length() / x1.squared_length() / x2.squared_length());
      min_quad = std::min(min_quad, corners);
      min_expected = std::min(min_expected, std::min(corners, centre) * std::cos(alpha));
    }
    EXPECT_LT(min_quad, 0.95);  // a real distortion
    EXPECT_NEAR(result.report.min_scaled_jacobian, min_expected, 1e-12) << "alpha " << alpha;
    EXPECT_NEAR(result.report.min_scaled_jacobian, min_quad * std::cos(alpha), 1e-5) << "alpha " << alpha;
  }
}

TEST(Sweep, BadVolumesGetErrorsThatNameTheProblem) {
  using K = Epick;
  Box_volume<K> box(affine_levels<K>, 3, Level_distribution::uniform(2));
  auto wrong_s = box.volume;
  wrong_s.sides[0][1].source_s.pop_back();
  try {
    sweep<K>(wrong_s, box.source_mesh);
    FAIL();
  } catch (const Sweep_error& e) {
    EXPECT_EQ(std::string(e.what()), "linking sides: loop 0, side 1: 4 s values expected at each end, got 3 and 4");
  }
  auto fewer_sides = box.volume;
  fewer_sides.sides[0].pop_back();
  EXPECT_THROW(sweep<K>(fewer_sides, box.source_mesh), Sweep_error);
  auto other_target = box.volume;
  other_target.target.loops[0].pop_back();
  try {
    sweep<K>(other_target, box.source_mesh);
    FAIL();
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::loop_mismatch);
  }
}

namespace {

// A square twisted by 90 degrees about its centre line while it rises: non-affine levels, so
// that the corrections of the default method run.
template <class K>
typename K::Point_3 twisted(const typename K::FT& u, const typename K::FT& v, const typename K::FT& t) {
  const double a = CGAL::to_double(t) * std::acos(0.0), x = CGAL::to_double(u) - 0.5, y = CGAL::to_double(v) - 0.5;
  return typename K::Point_3(0.5 + std::cos(a) * x - std::sin(a) * y, 0.5 + std::sin(a) * x + std::cos(a) * y,
                             2 * CGAL::to_double(t));
}

// The same volume and source mesh with u -> -u on both caps: the same 3D mesh, with (u,v)
// loops and faces that run clockwise.
template <class K>
void mirror_u(Sweep_volume_3<K>& volume, Quad_mesh<K>& source) {
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  for (auto* cap : {&volume.source, &volume.target}) {
    const Function_surface_3<K> surface = cap->surface;
    const auto& d = surface.domain();
    cap->surface = Function_surface_3<K>([surface](const FT& u, const FT& v) { return surface(-u, v); },
                                         {-d.u_max, -d.u_min, d.v_min, d.v_max},
                                         [surface](const FT& u, const FT& v) { return -surface.du(-u, v); },
                                         [surface](const FT& u, const FT& v) { return surface.dv(-u, v); });
    for (auto& loop : cap->loops)
      for (auto& p : loop) p = Point_2(-p.x(), p.y());
  }
  auto uv = uv_map<K>(source);
  for (auto v : source.vertices()) uv[v] = Point_2(-uv[v].x(), uv[v].y());
}

} // namespace

// A cap whose (u,v) runs clockwise is the same cap: the fold count, the corrections and the
// smoothing decisions do not depend on the way the loops turn.
TEST(Sweep, ClockwiseParametersGiveTheSameMesh) {
  using K = Epick;
  Box_volume<K> box(twisted<K>, 6, Level_distribution::uniform(8));
  auto volume = box.volume;
  auto source = box.source_mesh;
  mirror_u<K>(volume, source);
  ASSERT_EQ(uv_orientation<K>(source), CGAL::RIGHT_TURN);
  ASSERT_LT(twice_signed_area<K>(volume.target.loops[0]), 0);
  for (const Sweep_method method : {Sweep_method::corrected, Sweep_method::paper}) {
    SCOPED_TRACE(method == Sweep_method::paper ? "paper" : "corrected");
    const auto a = sweep<K>(box.volume, box.source_mesh, parameters::method(method));
    const auto b = sweep<K>(volume, source, parameters::method(method));
    EXPECT_EQ(b.statistics.folded_target_quads_before, 0u);
    EXPECT_EQ(b.statistics.folded_target_quads, 0u);
    EXPECT_FALSE(b.statistics.smoothed_target_cap);
    EXPECT_EQ(b.statistics.smoothed_hexes, a.statistics.smoothed_hexes);
    EXPECT_EQ(b.statistics.cap_residual, a.statistics.cap_residual);
    ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
    for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
      EXPECT_LT(std::sqrt(CGAL::squared_distance(a.mesh.points[i], b.mesh.points[i])), 1e-14) << "node " << i;
    EXPECT_TRUE(a.mesh.hexes == b.mesh.hexes);
    EXPECT_EQ(b.report.inverted, 0u);
    EXPECT_EQ(b.report.min_scaled_jacobian, a.report.min_scaled_jacobian);
  }
  // And through an assembly of that one volume, its target cap projected.
  Assembly_3<K> assembly;
  const std::size_t rim = assembly.add_loop("rim"), top = assembly.add_loop("top");
  const std::size_t bottom_cap = assembly.add_cap("bottom", source, volume.source.loops, {{rim}});
  const std::size_t top_cap = assembly.add_cap("top_cap", {{top}});
  assembly.add_volume("block", volume, bottom_cap, top_cap);
  const auto meshed = assembly.mesh();
  const auto single = sweep<K>(volume, source);
  ASSERT_EQ(meshed.mesh.hexes.size(), single.mesh.hexes.size());
  EXPECT_EQ(meshed.volumes[0].statistics.folded_target_quads_before, 0u);
  EXPECT_EQ(meshed.report.inverted, 0u);
  EXPECT_NEAR(meshed.report.min_scaled_jacobian, single.report.min_scaled_jacobian, 1e-12);
}

// The boundary comes as named groups: the caps, one side per chain of loop edges; together
// they are the mesh's boundary, each face once, and each face points out of the volume.
TEST(Sweep, BoundaryGroupsAreTheCapsAndTheLinkingSides) {
  using K = Epick;
  const int n = 4, r = 3;
  Box_volume<K> box(affine_levels<K>, n, Level_distribution::uniform(r));
  auto result = sweep<K>(box.volume, box.source_mesh);
  const auto& groups = result.mesh.boundary_groups;
  ASSERT_EQ(groups.size(), 6u);
  const std::vector<std::string> names{"source", "target", "side_0_0", "side_0_1", "side_0_2", "side_0_3"};
  std::vector<Hex_face> all;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    EXPECT_EQ(groups[g].name, names[g]);
    EXPECT_EQ(groups[g].faces.size(), g < 2 ? std::size_t(n * n) : std::size_t(n * r)) << names[g];
    all.insert(all.end(), groups[g].faces.begin(), groups[g].faces.end());
  }
  EXPECT_EQ(groups[0].kind, Boundary_group::Kind::source_cap);
  EXPECT_EQ(groups[1].kind, Boundary_group::Kind::target_cap);
  EXPECT_EQ(groups[4].kind, Boundary_group::Kind::linking_side);
  const auto by_hex_and_face = [](const Hex_face& a, const Hex_face& b) { return std::tie(a.hex, a.face) < std::tie(b.hex, b.face); };
  std::sort(all.begin(), all.end(), by_hex_and_face);
  EXPECT_TRUE(all == boundary_faces(result.mesh));
  // Outward: from the hex's centroid to the face's centroid along the face's normal.
  for (const auto& group : groups)
    for (const Hex_face& f : group.faces) {
      const auto& h = result.mesh.hexes[f.hex];
      K::Vector_3 centre(0, 0, 0), face(0, 0, 0);
      for (int i = 0; i < 8; ++i) centre = centre + (result.mesh.points[h[i]] - CGAL::ORIGIN) / 8;
      std::array<K::Point_3, 4> q;
      for (int i = 0; i < 4; ++i) {
        q[i] = result.mesh.points[h[outward_hex_faces[f.face][i]]];
        face = face + (q[i] - CGAL::ORIGIN) / 4;
      }
      const K::Vector_3 normal = CGAL::cross_product(q[2] - q[0], q[3] - q[1]);
      EXPECT_GT(normal * (face - centre), 0) << group.name << ": hex " << f.hex << " face " << int(f.face);
    }
  // The volume's names, when it gives them.
  box.volume.source_name = "inlet";
  box.volume.target_name = "outlet";
  box.volume.loop_names = {"wall"};
  const auto named = sweep<K>(box.volume, box.source_mesh);
  const auto& g = named.mesh.boundary_groups;
  EXPECT_EQ(g[0].name, "inlet");
  EXPECT_EQ(g[1].name, "outlet");
  EXPECT_EQ(g[2].name, "wall_0");
  EXPECT_EQ(g[5].name, "wall_3");
}
