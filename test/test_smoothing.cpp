// SPDX-License-Identifier: GPL-3.0-or-later
// Cap untangling and smoothing in (u,v) on curved surfaces, grading kept; the residual
// correction exact for affine data and on the loops; hex untangling and smoothing; and the
// cases that fold without them (concave_target, graded_box) brought to valid meshes.
#include <Sweep_mesher_3/residual_correction.h>
#include <Sweep_mesher_3/smoothing.h>
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/Sweep_case.h>
#include <sweep_mesh/read_case_file.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

using namespace Sweep_mesher_3;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The saddle z = (u^2 - v^2) / 2 over [-1,2]^2, with exact derivatives.
template <class K>
Function_surface_3<K> saddle() {
  using FT = typename K::FT;
  return Function_surface_3<K>(
      [](const FT& u, const FT& v) { return typename K::Point_3(u, v, (u * u - v * v) / FT(2)); },
      {FT(-1), FT(2), FT(-1), FT(2)},
      [](const FT& u, const FT&) { return typename K::Vector_3(FT(1), FT(0), u); },
      [](const FT&, const FT& v) { return typename K::Vector_3(FT(0), FT(1), -v); });
}

// The grid of (n+1)^2 nodes at (xs[i], xs[j]) on `surface`, quads counter-clockwise in (u,v).
template <class K, class Surface>
Quad_mesh<K> grid_mesh(const Surface& surface, const std::vector<double>& xs) {
  using FT = typename K::FT;
  Quad_mesh<K> mesh;
  auto uv = uv_map<K>(mesh);
  const std::size_t m = xs.size();
  std::vector<typename Quad_mesh<K>::Vertex_index> v;
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t i = 0; i < m; ++i) {
      v.push_back(mesh.add_vertex(surface(FT(xs[i]), FT(xs[j]))));
      uv[v.back()] = typename K::Point_2(FT(xs[i]), FT(xs[j]));
    }
  for (std::size_t j = 0; j + 1 < m; ++j)
    for (std::size_t i = 0; i + 1 < m; ++i)
      mesh.add_face(v[j * m + i], v[j * m + i + 1], v[(j + 1) * m + i + 1], v[(j + 1) * m + i]);
  return mesh;
}

// Smallest over largest quad area, measured in 3D by the two triangles of each quad.
template <class K>
double area_ratio(const Quad_mesh<K>& mesh) {
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (auto f : mesh.faces()) {
    std::vector<typename K::Point_3> p;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p.push_back(mesh.point(v));
    const double a = std::sqrt(CGAL::to_double(CGAL::squared_area(p[0], p[1], p[2]))) +
                     std::sqrt(CGAL::to_double(CGAL::squared_area(p[0], p[2], p[3])));
    smallest = std::min(smallest, a);
    largest = std::max(largest, a);
  }
  return smallest / largest;
}

} // namespace

using Kernels = ::testing::Types<Epick, Epeck>;

template <class K>
class Cap_smoothing_kernels : public ::testing::Test {};
TYPED_TEST_SUITE(Cap_smoothing_kernels, Kernels);

TYPED_TEST(Cap_smoothing_kernels, UntanglesADraggedNodeOnACurvedSurfaceWithTheBoundaryFixed) {
  using K = TypeParam;
  const auto surface = saddle<K>();
  auto mesh = grid_mesh<K>(surface, {0, 0.25, 0.5, 0.75, 1});
  auto uv = uv_map<K>(mesh);
  const auto fixed = border_vertices<K>(mesh);
  const auto before = mesh;
  // Node (1,1), whose ring spans [0,0.5]^2, dragged to (0.65, 0.6): outside its ring.
  const auto dragged = *std::next(mesh.vertices().begin(), 6);
  uv[dragged] = typename K::Point_2(0.65, 0.6);
  mesh.point(dragged) = surface(0.65, 0.6);

  const Cap_smoothing_result r = smooth_cap_mesh<K>(mesh, surface, fixed);
  EXPECT_GE(r.folded_before, 3u);
  EXPECT_EQ(r.folded_after, 0u);
  EXPECT_LT(r.min_scaled_jacobian_before, 0);
  EXPECT_GT(r.min_scaled_jacobian_after, 0.8);
  EXPECT_GT(r.untangle_sweeps, 0);
  const auto before_uv = uv_map<K>(static_cast<const Quad_mesh<K>&>(before));
  for (auto v : mesh.vertices()) {
    EXPECT_EQ(mesh.point(v), surface(uv[v].x(), uv[v].y())) << "vertex " << std::size_t(v) << " left the surface";
    if (fixed[std::size_t(v)]) EXPECT_EQ(uv[v], before_uv[v]) << "boundary vertex " << std::size_t(v) << " moved";
  }
  // Back inside the ring it left.
  EXPECT_LT(CGAL::to_double(uv[dragged].x()), 0.5);
  EXPECT_LT(CGAL::to_double(uv[dragged].y()), 0.5);
}

TEST(Cap_smoothing, KeepsTheGradingOfAGradedCap) {
  using K = Epick;
  const auto surface = saddle<K>();
  std::vector<double> xs;  // geometric, ratio 1.3, fine near 0
  const int n = 10;
  for (int i = 0; i <= n; ++i) xs.push_back((std::pow(1.3, i) - 1) / (std::pow(1.3, n) - 1));
  auto mesh = grid_mesh<K>(surface, xs);
  const double ratio_before = area_ratio<K>(mesh);
  const Cap_smoothing_result r = smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh));
  const double ratio_after = area_ratio<K>(mesh);
  std::printf("graded cap: area ratio %.4g -> %.4g, min scaled Jacobian %.4f -> %.4f, %d sweeps, %zu nodes moved\n",
              ratio_before, ratio_after, r.min_scaled_jacobian_before, r.min_scaled_jacobian_after,
              r.smoothing_sweeps, r.moved_nodes);
  EXPECT_EQ(r.folded_before, 0u);
  EXPECT_EQ(r.folded_after, 0u);
  EXPECT_EQ(r.untangle_sweeps, 0);
  EXPECT_GT(ratio_after, ratio_before / 2);
  EXPECT_LT(ratio_after, ratio_before * 2);
  EXPECT_GT(r.min_scaled_jacobian_after, 0.85);
}

// The (u,v) of every vertex, by vertex index.
template <class K>
std::vector<typename K::Point_2> uv_vector(const Quad_mesh<K>& mesh) {
  const auto uv = uv_map<K>(mesh);
  std::vector<typename K::Point_2> out(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) out[std::size_t(v)] = uv[v];
  return out;
}

TEST(Cap_smoothing, RejectsBadInput) {
  using K = Epick;
  const auto surface = saddle<K>();
  auto mesh = grid_mesh<K>(surface, {0, 0.5, 1});
  try {
    smooth_cap_mesh<K>(mesh, surface, std::vector<bool>(3, false));
    FAIL() << "a short `fixed` was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("`fixed` has 3 entries"), std::string::npos) << e.what();
  }
  EXPECT_THROW(smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh), parameters::size_weight(-1)), Sweep_error);
  try {
    smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh), parameters::max_min_sweeps(-1));
    FAIL() << "a negative sweep count was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_min_sweeps(-1)"), std::string::npos) << e.what();
  }
  // References: one per vertex index, and a valid mesh.
  auto reference = uv_vector<K>(mesh);
  try {
    smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh),
                       parameters::reference_uv(std::vector<K::Point_2>(reference.begin(), reference.begin() + 2)));
    FAIL() << "a short `reference_uv` was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("`reference_uv` has 2 entries"), std::string::npos) << e.what();
  }
  std::swap(reference[0], reference[1]);  // folds the corner quad
  try {
    smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh), parameters::reference_uv(reference));
    FAIL() << "a folded reference was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("reference folds"), std::string::npos) << e.what();
  }
}

// With references that are valid where the start is folded (the grid itself, before a node is
// dragged across its neighbours), the cap comes back unfolded and near the grid.
TEST(Cap_smoothing, TakesItsReferencesFromAValidMeshWithTheSameQuads) {
  using K = Epick;
  const auto surface = saddle<K>();
  std::vector<double> xs;
  for (int i = 0; i <= 8; ++i) xs.push_back(i / 8.0);
  auto mesh = grid_mesh<K>(surface, xs);
  const auto reference = uv_vector<K>(mesh);
  auto uv = uv_map<K>(mesh);
  // Shift a 2 x 2 block of interior nodes by 1.5 cells: the quads around it fold.
  for (auto v : mesh.vertices()) {
    const double u = CGAL::to_double(uv[v].x()), w = CGAL::to_double(uv[v].y());
    if (u > 0.3 && u < 0.6 && w > 0.3 && w < 0.6) {
      uv[v] = K::Point_2(u + 1.5 / 8, w);
      mesh.point(v) = surface(uv[v].x(), uv[v].y());
    }
  }
  const Cap_smoothing_result r =
      smooth_cap_mesh<K>(mesh, surface, border_vertices<K>(mesh), parameters::reference_uv(reference));
  EXPECT_GT(r.folded_before, 2u);
  EXPECT_EQ(r.folded_after, 0u);
  EXPECT_GT(r.min_scaled_jacobian_after, 0.5);
  for (auto v : mesh.vertices())
    EXPECT_LT(std::sqrt(CGAL::to_double(CGAL::squared_distance(uv[v], reference[std::size_t(v)]))), 0.1)
        << "vertex " << std::size_t(v);
}

namespace {

// A source cap with a hole (mill_head's), and target loops that are its loops' affine image.
template <class K>
struct Affine_caps {
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  Sweep_case<K> c = builtin_case<K>("mill_head");
  Quad_mesh<K> source = mesh_source_cap(c);
  std::vector<std::vector<Point_2>> target_loops;

  static Point_2 affine(const Point_2& p) {
    return Point_2(FT(3) / FT(2) * p.x() + FT(1) / FT(5) * p.y() + FT(1), FT(-1) / FT(4) * p.x() + FT(4) / FT(5) * p.y() - FT(2));
  }
  Affine_caps() {
    for (const auto& loop : c.volume.source.loops) {
      target_loops.emplace_back();
      for (const auto& p : loop) target_loops.back().push_back(affine(p));
    }
  }
};

} // namespace

TEST(Residual_correction, ExtendsAffineDataExactlyAndKeepsTheLoopValues) {
  using K = Epick;
  Affine_caps<K> caps;
  const auto loops = match_boundary_loops<K>(caps.source, caps.c.volume.source.loops);
  Residual_correction<K> correction(caps.source, loops);
  ASSERT_EQ(correction.number_of_nodes(), caps.source.number_of_vertices());
  ASSERT_EQ(correction.number_of_loop_nodes(), loops[0].size() + loops[1].size());
  // Loop values of an affine field f(u,v): the extension is f at every node (linear precision).
  const auto uv = uv_map<K>(caps.source);
  const auto f = [](const K::Point_2& p) {
    return std::array<double, 3>{0.3 * p.x() - 0.7 * p.y() + 0.1, 2 * p.y() - 1, -p.x()};
  };
  std::vector<std::array<double, 3>> values;
  for (const auto& loop : loops)
    for (auto v : loop) values.push_back(f(uv[v]));
  values[5][0] += 1e-3;  // a loop value that is not affine stays as it is on its node
  const auto extension = correction.extend<3>(values);
  std::size_t i = 0, interior = 0;
  for (auto v : caps.source.vertices()) {
    const std::size_t slot = correction.loop_slot()[i];
    if (slot != not_on_a_loop) {
      EXPECT_EQ(extension[i], values[slot]) << "loop node " << i;
    } else {
      ++interior;
      // The perturbed loop value reaches the interior by at most its size.
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(extension[i][c], f(uv[v])[c], c == 0 ? 1e-3 : 1e-12) << "node " << i;
    }
    ++i;
  }
  EXPECT_GT(interior, 50u);
  EXPECT_THROW(correction.extend<2>(std::vector<std::array<double, 2>>(3)), Sweep_error);
}

// With affine loops the least-squares map of eq. (15) is exact and the correction leaves the
// cap as it was: to rounding with Epick, exactly with Epeck; the loop nodes exactly.
template <class K>
class Residual_correction_kernels : public ::testing::Test {};
TYPED_TEST_SUITE(Residual_correction_kernels, Kernels);

TYPED_TEST(Residual_correction_kernels, LeavesAnAffineCapUnchanged) {
  using K = TypeParam;
  Affine_caps<K> caps;
  auto volume = caps.c.volume;
  volume.target.loops = caps.target_loops;
  internal::Sweep_settings paper, corrected;
  paper.method = Sweep_method::paper;
  corrected.cap_smoothing_threshold = -1;  // the correction alone: no smoothing of a cap that does not fold
  internal::Volume_sweep<K> plain(volume, caps.source, paper), with_correction(volume, caps.source, corrected);
  plain.project_target_cap();
  with_correction.project_target_cap();
  const double residual = with_correction.statistics().cap_residual;
  ASSERT_FALSE(with_correction.statistics().smoothed_target_cap);
  const auto& projected = plain.target_mesh();
  const auto& target = with_correction.target_mesh();
  const auto uv = uv_map<K>(target);
  const auto uv0 = uv_map<K>(projected);
  if constexpr (internal::is_exact<K>) EXPECT_EQ(residual, 0.0);
  else EXPECT_LT(residual, 1e-13);
  for (auto v : target.vertices()) {
    if (with_correction.loop_slot()[with_correction.node(v)] != not_on_a_loop || internal::is_exact<K>) {
      EXPECT_EQ(uv[v], uv0[v]);
      EXPECT_EQ(target.point(v), projected.point(v));
    } else {
      EXPECT_LT(CGAL::to_double(CGAL::squared_distance(uv[v], uv0[v])), 1e-26);
    }
  }
}

namespace {

// The grid of hexes over the nodes (xs[i], xs[j], xs[k]), in VTK order.
template <class K>
Hex_mesh<typename K::Point_3> hex_grid(const std::vector<double>& xs) {
  Hex_mesh<typename K::Point_3> mesh;
  const std::uint32_t m = std::uint32_t(xs.size());
  for (std::uint32_t k = 0; k < m; ++k)
    for (std::uint32_t j = 0; j < m; ++j)
      for (std::uint32_t i = 0; i < m; ++i) mesh.points.push_back(typename K::Point_3(xs[i], xs[j], xs[k]));
  const auto id = [m](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return (k * m + j) * m + i; };
  for (std::uint32_t k = 0; k + 1 < m; ++k)
    for (std::uint32_t j = 0; j + 1 < m; ++j)
      for (std::uint32_t i = 0; i + 1 < m; ++i)
        mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                              id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return mesh;
}

} // namespace

template <class K>
class Hex_smoothing_kernels : public ::testing::Test {};
TYPED_TEST_SUITE(Hex_smoothing_kernels, Kernels);

TYPED_TEST(Hex_smoothing_kernels, UntanglesADraggedNodeWithTheBoundaryFixed) {
  using K = TypeParam;
  auto mesh = hex_grid<K>({0, 0.25, 0.5, 0.75, 1});
  const auto fixed = boundary_nodes(mesh);
  std::size_t boundary = 0;
  for (bool b : fixed) boundary += b;
  EXPECT_EQ(boundary, 125u - 27u);
  const auto before = mesh.points;
  const std::uint32_t dragged = (1 * 5 + 1) * 5 + 1;  // node (1,1,1): its ring spans [0,0.5]^3
  mesh.points[dragged] = typename K::Point_3(0.6, 0.55, 0.62);

  // By default only the elements below 0.5 and their rings are smoothed: here, every node.
  const Quality_report start = quality_report<K>(mesh);
  const Hex_smoothing_result r = smooth_hex_mesh<K>(mesh, fixed, start, parameters::region_quality(2));
  EXPECT_GE(start.inverted, 4u);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_LT(start.min_scaled_jacobian, 0);
  EXPECT_GT(r.after.min_scaled_jacobian, 0.85);
  EXPECT_GT(r.untangle_sweeps, 0);
  for (const auto& hex : mesh.hexes) {
    std::array<typename K::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = mesh.points[hex[i]];
    EXPECT_FALSE(is_inverted<K>(p));  // exact predicates
  }
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (fixed[i]) EXPECT_EQ(mesh.points[i], before[i]) << "boundary node " << i << " moved";
  for (int c = 0; c < 3; ++c) EXPECT_LT(CGAL::to_double(mesh.points[dragged].cartesian(c)), 0.5);
}

TEST(Hex_smoothing, NeverLowersTheWorstScaledJacobianOfAValidMesh) {
  using K = Epick;
  std::vector<double> xs;  // graded, ratio 1.25
  for (int i = 0; i <= 8; ++i) xs.push_back((std::pow(1.25, i) - 1) / (std::pow(1.25, 8) - 1));
  auto mesh = hex_grid<K>(xs);
  const auto fixed = boundary_nodes(mesh);
  // Interior nodes shaken by up to a fifth of the local spacing, deterministically.
  unsigned seed = 12345;
  const auto next = [&seed] { seed = seed * 1103515245u + 12345u; return double((seed >> 8) & 0xffff) / 65535.0 - 0.5; };
  const auto spacing = [&xs](double x) {
    for (std::size_t i = 1; i < xs.size(); ++i)
      if (x <= xs[i]) return std::min(xs[i] - xs[i - 1], i + 1 < xs.size() ? xs[i + 1] - xs[i] : 1.0);
    return 1.0;
  };
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    if (fixed[i]) continue;
    const auto& p = mesh.points[i];
    mesh.points[i] = K::Point_3(p.x() + 0.4 * spacing(p.x()) * next(), p.y() + 0.4 * spacing(p.y()) * next(),
                                p.z() + 0.4 * spacing(p.z()) * next());
  }
  const Quality_report before = quality_report<K>(mesh);
  ASSERT_EQ(before.inverted, 0u);
  const Hex_smoothing_result r = smooth_hex_mesh<K>(mesh, fixed, before, parameters::region_quality(2));  // everywhere
  const Quality_report after = quality_report<K>(mesh);
  std::printf("shaken graded grid: min scaled Jacobian %.4f -> %.4f, mean %.4f -> %.4f, %d sweeps\n",
              before.min_scaled_jacobian, after.min_scaled_jacobian, before.mean_scaled_jacobian,
              after.mean_scaled_jacobian, r.smoothing_sweeps);
  EXPECT_EQ(r.untangle_sweeps, 0);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_EQ(r.after.min_scaled_jacobian, after.min_scaled_jacobian);
  EXPECT_GE(after.min_scaled_jacobian, before.min_scaled_jacobian);
  EXPECT_GT(after.mean_scaled_jacobian, before.mean_scaled_jacobian + 0.01);
  // The grading stays: the smallest interior cell is still the one at the origin, much smaller.
  const auto sj = scaled_jacobians(mesh);
  EXPECT_EQ(sj.size(), 512u);
  const auto volume_of = [&](std::size_t h) {
    const auto& q = mesh.hexes[h];
    return CGAL::to_double(CGAL::volume(mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[3]], mesh.points[q[4]]));
  };
  EXPECT_LT(volume_of(0) * 20, volume_of(mesh.hexes.size() - 1));

  EXPECT_THROW(smooth_hex_mesh<K>(mesh, std::vector<bool>(3, false), after), Sweep_error);
  EXPECT_THROW(smooth_hex_mesh<K>(mesh, fixed, Quality_report()), Sweep_error);  // another mesh's report
}

namespace {

// How the case is mended after steps 2-5 of the published method: `smooth`: the target cap
// smoothed, the levels rebuilt from it, the hexes smoothed; `correct`: the same after the
// pipeline's residual corrections of the cap and of the levels; `untangle_hexes`: the target
// cap smoothed and put in place, the inner levels left as the folded cap made them, for the
// hex untangler to mend.
enum class Mend { smooth, correct, untangle_hexes };

struct Case_numbers {
  std::size_t inverted_swept = 0, inverted_final = 0;
  double min_sj_swept = 0, min_sj_final = 0;
  Cap_smoothing_result cap;
  Quality_report hex_before, hex_after;
};

template <class K>
Case_numbers mend_case(const std::string& name, Mend mend) {
  const char* mode = mend == Mend::smooth ? "smooth" : mend == Mend::correct ? "correct" : "untangle hexes";
  const auto c = builtin_case<K>(name);
  const auto source = mesh_source_cap(c);
  internal::Sweep_settings settings;
  settings.method = mend == Mend::correct ? Sweep_method::corrected : Sweep_method::paper;
  settings.layer_fit = Layer_fit::knupp;
  // concave_target: not the edge mesher that follows the path, which puts the loop node at
  // angle 0 of levels 20 to 22 at one point (flat boundary hexes that no inner move mends).
  settings.edge_nodes = name == "concave_target" ? Edge_nodes::equidistant : c.edge_nodes;
  internal::Volume_sweep<K> pipeline(c.volume, source, settings);
  pipeline.project_target_cap();
  pipeline.mesh_linking_sides();
  Hex_mesh<typename K::Point_3> mesh;
  pipeline.generate_levels(mesh.points);
  pipeline.orient_quads(mesh.points);
  pipeline.make_hexes(mesh);
  const Quality_report swept = quality_report<K>(mesh);
  Case_numbers numbers;
  numbers.inverted_swept = swept.inverted;
  numbers.min_sj_swept = swept.min_scaled_jacobian;
  std::printf("%s (%s): swept %zu hexes, %zu inverted, min scaled Jacobian %.4f\n", name.c_str(), mode,
              mesh.hexes.size(), numbers.inverted_swept, numbers.min_sj_swept);

  auto start = Clock::now();
  auto target = pipeline.target_mesh();
  numbers.cap = smooth_cap_mesh<K>(target, c.volume.target.surface, border_vertices<K>(target));
  std::printf("  cap smoothing: folded quads %zu -> %zu, min quad scaled Jacobian %.4f -> %.4f, %d + %d sweeps, "
              "%.4f s\n", numbers.cap.folded_before, numbers.cap.folded_after, numbers.cap.min_scaled_jacobian_before,
              numbers.cap.min_scaled_jacobian_after, numbers.cap.untangle_sweeps, numbers.cap.smoothing_sweeps,
              seconds_since(start));

  start = Clock::now();
  const std::size_t n = pipeline.number_of_nodes();
  for (std::size_t node = 0; node < n; ++node) pipeline.target_nodes()[node] = target.point(pipeline.vertex(node));
  if (mend == Mend::untangle_hexes)
    std::copy(pipeline.target_nodes().begin(), pipeline.target_nodes().end(),
              mesh.points.begin() + std::size_t(pipeline.layers()) * n);
  else
    pipeline.generate_levels(mesh.points);
  std::printf("  levels%s: %.4f s\n", mend == Mend::smooth ? " rebuilt" : mend == Mend::correct ? " rebuilt and corrected" : " kept",
              seconds_since(start));

  start = Clock::now();
  numbers.hex_before = quality_report<K>(mesh);
  const auto hex = smooth_hex_mesh<K>(mesh, boundary_nodes(mesh), numbers.hex_before);
  numbers.hex_after = hex.after;
  std::printf("  hex smoothing: inverted %zu -> %zu, min scaled Jacobian %.4f -> %.4f, %d + %d sweeps, %zu nodes "
              "moved, %.4f s\n", numbers.hex_before.inverted, hex.after.inverted, numbers.hex_before.min_scaled_jacobian,
              hex.after.min_scaled_jacobian, hex.untangle_sweeps, hex.smoothing_sweeps, hex.moved_nodes, seconds_since(start));
  const Quality_report final_report = quality_report<K>(mesh);
  numbers.inverted_final = final_report.inverted;
  numbers.min_sj_final = final_report.min_scaled_jacobian;
  return numbers;
}

} // namespace

class Mended_case : public ::testing::TestWithParam<std::tuple<std::string, Mend>> {};

TEST_P(Mended_case, HasNoInvertedHexAndMinScaledJacobianAbove0_2) {
  const auto [name, mend] = GetParam();
  const Case_numbers n = mend_case<Epick>(name, mend);
  if (name == "concave_target") {
    // The corrected pipeline alone leaves nothing to mend; the published method folds.
    if (mend == Mend::correct) EXPECT_EQ(n.inverted_swept, 0u);
    else EXPECT_GT(n.inverted_swept, 100u);
    if (mend != Mend::correct) EXPECT_GT(n.cap.folded_before, 10u);
  }
  if (mend == Mend::untangle_hexes && name == "concave_target") EXPECT_GT(n.hex_before.inverted, 100u);
  EXPECT_EQ(n.cap.folded_after, 0u);
  EXPECT_EQ(n.hex_after.inverted, 0u);
  EXPECT_EQ(n.inverted_final, 0u);
  EXPECT_GE(n.min_sj_final, 0.2);
  if (n.hex_before.inverted == 0) EXPECT_GE(n.hex_after.min_scaled_jacobian, n.hex_before.min_scaled_jacobian);
}

INSTANTIATE_TEST_SUITE_P(Cases, Mended_case,
                         ::testing::Combine(::testing::Values("concave_target", "graded_box"),
                                            ::testing::Values(Mend::smooth, Mend::correct, Mend::untangle_hexes)));

TEST(Hex_smoothing, KeepsItsBestIterateByTheGatesMeasure) {
  // Ellipses twisted 540 degrees in 4 to 6 layers (135 to 90 degrees a layer), the poor
  // meshes the default method smooths: what the smoother leaves is never worse than its start
  // by the gate's measure (the worst scaled Jacobian, then the hexes below 0.2), and the start
  // itself when no iterate is better.
  using K = Epick;
  const auto measure = [](const Hex_mesh<K::Point_3>& mesh) {
    std::pair<double, std::size_t> m{2, 0};
    for (double sj : scaled_jacobians(mesh)) m.first = std::min(m.first, sj), m.second += sj < 0.2;
    return m;
  };
  for (int layers : {4, 5, 6})
    for (const char* size : {"0.141", "0.25"}) {
      SCOPED_TRACE(std::to_string(layers) + " layers, element size " + size);
      const auto c = parse_case<K>(nlohmann::json::parse(
          std::string(R"({"path": {"segment": {"from": [0,0,0], "to": [0,0,1]}},
            "profile": {"outer": {"ellipse": {"a": 1, "b": 0.5}}}, "twist": {"degrees": 540},
            "layers": )") + std::to_string(layers) + R"(, "mesher": {"unstructured": {"element_size": )" + size + "}}}"),
          "ellipse.json");
      // The unsmoothed mesh: a threshold below every scaled Jacobian.
      auto raw = sweep<K>(c.volume, mesh_source_cap(c), parameters::hex_smoothing_threshold(-2));
      ASSERT_FALSE(raw.statistics.smoothed_hexes);
      ASSERT_EQ(raw.report.inverted, 0u);
      ASSERT_LT(raw.report.min_scaled_jacobian, 0.2);  // premise: the default would smooth it
      auto mesh = raw.mesh;
      std::vector<bool> fixed(mesh.points.size(), false);
      for (const auto& group : mesh.boundary_groups)
        for (const auto& f : group.faces)
          for (int i : outward_hex_faces[f.face]) fixed[mesh.hexes[f.hex][std::size_t(i)]] = true;
      const auto before = measure(mesh);
      const auto r = smooth_hex_mesh<K>(mesh, fixed, raw.report);
      const auto after = measure(mesh);
      EXPECT_TRUE(after.first > before.first || (after.first == before.first && after.second <= before.second))
          << "min " << before.first << " -> " << after.first << ", below 0.2 " << before.second << " -> " << after.second;
      EXPECT_EQ(r.after.min_scaled_jacobian, after.first);
      ASSERT_GE(r.kept_iterate, 0);
      ASSERT_LE(r.kept_iterate, 2);
      if (r.kept_iterate == 0) {
        EXPECT_EQ(r.moved_nodes, 0u);
        EXPECT_TRUE(mesh.points == raw.mesh.points);
      }
      std::printf("ellipse, 540 degrees in %d layers at %s: min %.4f -> %.4f, below 0.2 %zu -> %zu, iterate %d kept\n",
                  layers, size, before.first, after.first, before.second, after.second, r.kept_iterate);
      // sweep() reports the iterate it kept and the quality before and after.
      const auto smoothed = sweep<K>(c.volume, mesh_source_cap(c));
      ASSERT_TRUE(smoothed.statistics.smoothed_hexes);
      EXPECT_EQ(smoothed.statistics.smoothing_kept_iterate, r.kept_iterate);
      EXPECT_EQ(smoothed.statistics.min_scaled_jacobian_before_smoothing, raw.report.min_scaled_jacobian);
      EXPECT_EQ(smoothed.report.min_scaled_jacobian, after.first);
    }
}
