// SPDX-License-Identifier: GPL-3.0-or-later
// The one call that runs the sweep: the target cap mesh (step 2), the linking sides (step 3),
// the inner levels (step 4), the hexahedra, positively oriented in VTK order by exact
// orientation predicates, and their quality report (step 5).
#ifndef SWEEP_MESHER_3_SWEEP_H
#define SWEEP_MESHER_3_SWEEP_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/generate_layers.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/residual_correction.h>
#include <Sweep_mesher_3/smoothing.h>
#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <limits>
#include <utility>

namespace Sweep_mesher_3 {

struct Sweep_statistics {
  std::size_t folded_side_quads = 0;       // linking-side quads not positively oriented in (s,t)
  double min_side_quad_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();
  std::size_t normal_constrained_fits = 0;  // level maps that fell back from the chosen fit (planar loops)
  bool reversed_source_faces = false;       // the source faces ran against the sweep
  // Sweep_method::corrected: what the corrections did.
  double cap_residual = 0, level_residual = 0;  // largest misfit of the affine maps at the loops
  bool smoothed_target_cap = false, smoothed_hexes = false;
  std::size_t folded_target_quads_before = 0, folded_target_quads = 0;  // in (u,v), before/after smoothing
  std::size_t inverted_before_smoothing = 0;
  double min_scaled_jacobian_before_smoothing = std::numeric_limits<double>::quiet_NaN();
  double seconds_target = 0, seconds_sides = 0, seconds_layers = 0, seconds_hexes = 0, seconds_quality = 0;
  double seconds_hex_smoothing = 0;  // the cap's corrections count in seconds_target, the levels' in seconds_layers
  double seconds_meshing() const { return seconds_target + seconds_sides + seconds_layers + seconds_hexes + seconds_hex_smoothing; }
};

template <class Kernel>
struct Sweep_result {
  Hex_mesh<typename Kernel::Point_3> mesh;
  Quad_mesh<Kernel> target_mesh;
  Level_loops<Kernel> level_loops;
  Quality_report report;  // left empty with compute_quality(false)
  Sweep_statistics statistics;
};

// Sweeps `source_mesh` (a quad mesh of volume.source whose boundary runs through its loops)
// through `volume`. Named parameters: cap_projection (Cap_projection::least_squares_uv),
// edge_nodes (Edge_nodes::follow), layer_fit (Layer_fit::centred; knupp with the paper's method), blend_weight
// (Blend_weight::level_ratio), threads (0: all cores), compute_quality (true), progress (a
// std::function<void(const std::string& step, double fraction)> told of each step), method
// (Sweep_method::corrected), cap_smoothing_threshold (0.3: the target cap is smoothed when a
// quad folds in (u,v) or its scaled Jacobian is below this), hex_smoothing_threshold (0.2: the
// hexes are smoothed when one is inverted or below this).
template <class Kernel, class NamedParameters = No_parameters>
Sweep_result<Kernel> sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                           const NamedParameters& np = {})
{
  using Point_3 = typename Kernel::Point_3;
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  Sweep_result<Kernel> result;
  auto& stats = result.statistics;
  using Progress = std::function<void(const std::string&, double)>;
  const Progress progress = internal::get_parameter<internal_np::progress_t>(np, Progress());
  const auto tell = [&](const char* step) { if (progress) progress(step, 0.0); };
  tell("target cap");

  // Step 2.
  auto start = Clock::now();
  result.target_mesh = project_cap_mesh<Kernel>(
      source_mesh, volume.source.loops, volume.target.loops, volume.target.surface,
      parameters::cap_projection(internal::get_parameter<internal_np::cap_projection_t>(np, Cap_projection::least_squares_uv)));
  check_surface_does_not_fold<Kernel>(source_mesh, volume.source.surface, "source");
  const auto matched = match_boundary_loops<Kernel>(source_mesh, volume.source.loops);
  // Compact node numbers: v's position among the mesh's vertices.
  std::vector<std::size_t> index(source_mesh.number_of_vertices() + source_mesh.number_of_removed_vertices(), 0);
  std::vector<Point_3> source_nodes, target_nodes;
  for (Vertex v : source_mesh.vertices()) {
    index[std::size_t(v)] = source_nodes.size();
    source_nodes.push_back(source_mesh.point(v));
    target_nodes.push_back(result.target_mesh.point(v));
  }
  std::vector<std::size_t> loop_slot(source_nodes.size(), not_on_a_loop);
  std::vector<Point_3> source_loop_points, target_loop_points;
  for (const auto& loop : matched)
    for (Vertex v : loop) {
      loop_slot[index[std::size_t(v)]] = source_loop_points.size();
      source_loop_points.push_back(source_mesh.point(v));
      target_loop_points.push_back(result.target_mesh.point(v));
    }
  const Sweep_method method = internal::get_parameter<internal_np::method_t>(np, Sweep_method::corrected);
  const bool corrected = method == Sweep_method::corrected;
  // The published method fits in Knupp's co-ordinates; ours by the centred fit, exact for
  // every affine image of non-planar loops (a revolve's, for one).
  const Layer_fit layer_fit =
      internal::get_parameter<internal_np::layer_fit_t>(np, corrected ? Layer_fit::centred : Layer_fit::knupp);
  std::optional<Residual_correction<Kernel>> correction;
  if (corrected) {
    correction.emplace(source_mesh, matched);
    stats.cap_residual = correct_cap_uv<Kernel>(*correction, source_mesh, volume.source.loops, volume.target.loops,
                                                volume.target.surface, result.target_mesh);
  }
  // The target cap's folded quads in (u,v) and its worst quad, by either method.
  double worst_target_quad = 1;
  {
    const auto target_uv = uv_map<Kernel>(result.target_mesh);
    for (auto f : result.target_mesh.faces()) {
      std::array<Point_3, 4> q;
      std::array<typename Kernel::Point_2, 4> p;
      int i = 0;
      for (Vertex v : CGAL::vertices_around_face(result.target_mesh.halfedge(f), result.target_mesh)) {
        q[i] = result.target_mesh.point(v);
        p[i++] = target_uv[v];
      }
      bool folded = false;
      for (int a = 0; a < 4; ++a) folded = folded || CGAL::orientation(p[(a + 3) % 4], p[a], p[(a + 1) % 4]) != CGAL::LEFT_TURN;
      stats.folded_target_quads_before += folded ? 1 : 0;
      worst_target_quad = std::min(worst_target_quad, quad_quality(q).scaled_jacobian);
    }
    stats.folded_target_quads = stats.folded_target_quads_before;
  }
  if (corrected && (stats.folded_target_quads_before > 0 ||
                    worst_target_quad < internal::get_parameter<internal_np::cap_smoothing_threshold_t>(np, 0.3))) {
    // Smooth the folded or poor target cap in (u,v), its boundary fixed, towards the shapes of
    // the source quads under the loops' affine map.
    const auto smoothing = smooth_cap_mesh<Kernel>(
        result.target_mesh, volume.target.surface, border_vertices<Kernel>(result.target_mesh),
        Cap_smoothing_options(), affine_image_uv<Kernel>(source_mesh, volume.source.loops, volume.target.loops));
    stats.smoothed_target_cap = true;
    stats.folded_target_quads = smoothing.folded_after;
  }
  if (corrected)  // the corrections moved interior target nodes
    for (Vertex v : source_mesh.vertices()) target_nodes[index[std::size_t(v)]] = result.target_mesh.point(v);
  stats.seconds_target = seconds_since(start);

  // Step 3.
  tell("linking sides");
  start = Clock::now();
  result.level_loops = mesh_linking_sides<Kernel>(
      volume, source_loop_points, target_loop_points,
      internal::get_parameter<internal_np::edge_nodes_t>(np, Edge_nodes::follow));
  stats.folded_side_quads = result.level_loops.folded_side_quads;
  stats.seconds_sides = seconds_since(start);

  // Step 4.
  tell("layers");
  start = Clock::now();
  auto& mesh = result.mesh;
  const auto layer_statistics = generate_layers<Kernel>(
      result.level_loops, source_nodes, target_nodes, loop_slot,
      layer_fit,
      internal::get_parameter<internal_np::blend_weight_t>(np, Blend_weight::level_ratio),
      internal::get_parameter<internal_np::threads_t>(np, 0u), mesh.points, progress);
  stats.normal_constrained_fits = layer_statistics.normal_constrained_fits;
  if (corrected)
    stats.level_residual = correct_levels<Kernel>(
        *correction, result.level_loops, layer_fit,
        internal::get_parameter<internal_np::blend_weight_t>(np, Blend_weight::level_ratio), mesh.points);
  stats.seconds_layers = seconds_since(start);

  // Step 5: hexes between consecutive levels, the source face's orientation decided once for
  // all by the majority of exact orientation tests of the first layer's corner 0.
  tell("hexahedra");
  start = Clock::now();
  const int r = volume.levels.layers();
  const std::size_t n = source_nodes.size();
  std::vector<std::array<std::uint32_t, 4>> quads;
  quads.reserve(source_mesh.number_of_faces());
  for (auto f : source_mesh.faces()) {
    std::array<std::uint32_t, 4> q;
    int i = 0;
    for (Vertex v : CGAL::vertices_around_face(source_mesh.halfedge(f), source_mesh))
      q[i++] = std::uint32_t(index[std::size_t(v)]);
    quads.push_back(q);
  }
  long balance = 0;
  for (const auto& q : quads) {
    const auto o = CGAL::orientation(mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[3]], mesh.points[n + q[0]]);
    balance += o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
  }
  stats.reversed_source_faces = balance < 0;
  if (stats.reversed_source_faces)
    for (auto& q : quads) std::swap(q[1], q[3]);

  if (std::size_t(r + 1) * n > std::numeric_limits<std::uint32_t>::max())
    throw Sweep_error(Error_code::invalid_argument, "the sweep would have more than 2^32 nodes");
  mesh.node_level.resize(mesh.points.size());
  for (int k = 0; k <= r; ++k)
    std::fill(mesh.node_level.begin() + std::size_t(k) * n, mesh.node_level.begin() + std::size_t(k + 1) * n, k);
  mesh.hexes.resize(std::size_t(r) * quads.size());
  mesh.hex_layer.resize(mesh.hexes.size());
  mesh.hex_volume.assign(mesh.hexes.size(), 0);
  for (int k = 0; k < r; ++k) {
    const std::uint32_t below = std::uint32_t(std::size_t(k) * n), above = std::uint32_t(std::size_t(k + 1) * n);
    auto* out = mesh.hexes.data() + std::size_t(k) * quads.size();
    for (const auto& q : quads)
      *out++ = {below + q[0], below + q[1], below + q[2], below + q[3],
                above + q[0], above + q[1], above + q[2], above + q[3]};
    std::fill(mesh.hex_layer.begin() + std::size_t(k) * quads.size(),
              mesh.hex_layer.begin() + std::size_t(k + 1) * quads.size(), k);
  }
  stats.seconds_hexes = seconds_since(start);

  // The boundary: the source cap under layer 0, the target cap over layer r - 1 and, in every
  // layer, the sides over the cap's border edges (those in one quad).
  std::vector<Hex_face> boundary;
  {
    std::vector<std::pair<std::array<std::uint32_t, 2>, Hex_face>> edges;
    edges.reserve(4 * quads.size());
    for (std::size_t f = 0; f < quads.size(); ++f)
      for (std::uint8_t i = 0; i < 4; ++i) {
        const std::uint32_t a = quads[f][i], b = quads[f][(i + 1) % 4];
        edges.push_back({{std::min(a, b), std::max(a, b)}, {std::uint32_t(f), std::uint8_t(2 + i)}});
      }
    std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Hex_face> border;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i + 1;
      while (j < edges.size() && edges[j].first == edges[i].first) ++j;
      if (j == i + 1) border.push_back(edges[i].second);
      i = j;
    }
    const std::size_t faces = quads.size();
    boundary.reserve(2 * faces + std::size_t(r) * border.size());
    for (std::size_t f = 0; f < faces; ++f) boundary.push_back({std::uint32_t(f), 0});
    for (std::size_t f = 0; f < faces; ++f) boundary.push_back({std::uint32_t(std::size_t(r - 1) * faces + f), 1});
    for (int k = 0; k < r; ++k)
      for (const Hex_face& side : border) boundary.push_back({std::uint32_t(std::size_t(k) * faces + side.hex), side.face});
  }

  const bool compute_quality = internal::get_parameter<internal_np::compute_quality_t>(np, true);
  if (compute_quality) {
    tell("quality");
    const auto quality_start = Clock::now();
    result.report = quality_report<Kernel>(mesh, 10, &boundary);
    stats.seconds_quality = seconds_since(quality_start);
  }
  if (corrected) {
    // Untangle and smooth the hexes, boundary fixed, when one is inverted or poor.
    const auto corrections_start = Clock::now();
    const double hex_threshold = internal::get_parameter<internal_np::hex_smoothing_threshold_t>(np, 0.2);
    bool needed = compute_quality && (result.report.inverted > 0 || result.report.min_scaled_jacobian < hex_threshold);
    if (!compute_quality)
      for (const auto& h : mesh.hexes) {
        std::array<Point_3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = mesh.points[h[i]];
        // Below a positive bound: inverted hexes are among them.
        if (hex_scaled_jacobian(p) < hex_threshold) { needed = true; break; }
      }
    if (needed) {
      tell("hex smoothing");
      std::vector<bool> fixed(mesh.points.size(), false);
      for (const Hex_face& f : boundary)
        for (int i : outward_hex_faces[f.face]) fixed[mesh.hexes[f.hex][i]] = true;
      const auto smoothing = smooth_hex_mesh<Kernel>(mesh, fixed);
      stats.smoothed_hexes = true;
      stats.inverted_before_smoothing = smoothing.inverted_before;
      stats.min_scaled_jacobian_before_smoothing = smoothing.min_scaled_jacobian_before;
      if (compute_quality) {
        // The smoothing keeps the boundary nodes: the boundary test's result stands.
        const std::vector<Hex_face> unchecked_boundary;
        Quality_report after = quality_report<Kernel>(mesh, 10, &unchecked_boundary);
        after.boundary_faces = result.report.boundary_faces;
        after.boundary_intersections = result.report.boundary_intersections;
        after.intersecting_boundary_faces = std::move(result.report.intersecting_boundary_faces);
        result.report = std::move(after);
      }
    }
    stats.seconds_hex_smoothing = seconds_since(corrections_start);
  }

  if (compute_quality) {
    start = Clock::now();
    result.report.seconds = stats.seconds_meshing();
    double side_min = std::numeric_limits<double>::infinity();
    for (const auto& quad : result.level_loops.side_quads) {
      const std::array<Point_3, 4> corners{result.level_loops.node(quad[0]), result.level_loops.node(quad[1]),
                                           result.level_loops.node(quad[2]), result.level_loops.node(quad[3])};
      side_min = std::min(side_min, quad_quality(corners).scaled_jacobian);
    }
    if (!result.level_loops.side_quads.empty()) stats.min_side_quad_scaled_jacobian = side_min;
    stats.seconds_quality += seconds_since(start);
  }
  return result;
}

} // namespace Sweep_mesher_3

#endif
