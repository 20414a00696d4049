// SPDX-License-Identifier: GPL-3.0-or-later
// Step 3 of the sweep, Section 3: structured meshes of the linking sides by transfinite
// interpolation in each side's (s,t), with the nodes of the edges along the sweep placed by
// the edge mesher that follows the opposite edge (or equidistant, or at t = t_k). The rows of
// these grids are the boundary loops X_k of the levels, k = 0..r (Fig. 2b).
#ifndef SWEEP_MESHER_3_MESH_LINKING_SIDES_H
#define SWEEP_MESHER_3_MESH_LINKING_SIDES_H

#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/internal/folded_quads.h>
#include <Sweep_mesher_3/internal/transfinite.h>
#include <CGAL/Kernel/global_functions.h>
#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Steps
/// What step 3 gives: the boundary loops X_0..X_r of the levels (Fig. 2b), rows of the linking
/// sides' structured meshes, and those meshes' quads. X_0 and X_r are the cap meshes' boundary
/// nodes exactly.
template <class Kernel>
struct Level_loops {
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  std::vector<std::size_t> loop_sizes;          ///< nodes per loop, loops concatenated below
  std::vector<std::vector<Point_3>> points;     ///< points[k][i]: node i of the loops of level k
  std::vector<std::vector<double>> edge_t;      ///< per edge along the sweep (a chain's first node): t_k
  std::vector<double> arc_length_fraction;      ///< per level: mean arc-length fraction along those edges
  std::size_t folded_side_quads = 0;            ///< grid quads not positively oriented in (s,t)
  /// The linking sides' quads, each as four (level, loop node) pairs, counter-clockwise seen from
  /// outside for the outer loop: side after side, row after row.
  std::vector<std::array<std::pair<int, std::size_t>, 4>> side_quads;

  /// The point of a (level, loop node) pair of `side_quads`.
  const Point_3& node(const std::pair<int, std::size_t>& n) const { return points[n.first][n.second]; }
};

namespace internal {

// An edge along the sweep sampled densely in double, with its cumulative arc length.
struct Sampled_curve {
  std::vector<double> t, x, y, z, length;

  template <class F>
  Sampled_curve(const F& point_at, std::size_t samples) {
    t.resize(samples + 1);
    x.resize(samples + 1); y.resize(samples + 1); z.resize(samples + 1);
    length.assign(samples + 1, 0.0);
    for (std::size_t j = 0; j <= samples; ++j) {
      t[j] = double(j) / double(samples);
      const auto p = point_at(t[j]);
      x[j] = CGAL::to_double(p.x()); y[j] = CGAL::to_double(p.y()); z[j] = CGAL::to_double(p.z());
      if (j > 0) length[j] = length[j - 1] + std::sqrt(sq(x[j] - x[j - 1]) + sq(y[j] - y[j - 1]) + sq(z[j] - z[j - 1]));
    }
  }
  static double sq(double a) { return a * a; }
  double total() const { return length.back(); }

  // The parameter at arc length `s` (linear between samples).
  double t_at_length(double s) const {
    if (s <= 0) return 0;
    if (s >= total()) return 1;
    const auto it = std::lower_bound(length.begin(), length.end(), s);
    const std::size_t j = std::size_t(it - length.begin());
    const double a = (s - length[j - 1]) / (length[j] - length[j - 1]);
    return t[j - 1] + a * (t[j] - t[j - 1]);
  }
  double length_at_t(double tt) const {
    const double pos = tt * double(t.size() - 1);
    const std::size_t j = std::min<std::size_t>(std::size_t(pos), t.size() - 2);
    const double a = pos - double(j);
    return length[j] + a * (length[j + 1] - length[j]);
  }
};

// The edge mesher of Section 3. Node k of `curve` is where it crosses the plane through node k
// of the followed edge normal to that edge's tangent (for parallel edges the nearest point
// across the surface, and unlike the nearest point never pushed off the end when the edges
// converge or diverge); searched forward from node k-1, so that joining segments cannot cross.
// Where the curve does not cross such a plane ahead (a cap tilted against the followed edge's
// normal plane), the whole edge takes its equidistant nodes, `fallback`: mixing the two would
// let the nodes run backwards.
template <class F>
std::vector<double> follow_nodes(const F& point_at, const Sampled_curve& curve,
                                 const std::vector<std::array<double, 3>>& followed,
                                 const std::vector<std::array<double, 3>>& tangents,
                                 const std::vector<double>& fallback)
{
  const std::size_t r = followed.size() - 1;
  std::vector<double> result(r + 1, 0.0);
  result[r] = 1.0;
  std::size_t previous = 0;
  const std::size_t last = curve.t.size() - 1;
  for (std::size_t k = 1; k < r; ++k) {
    const auto& d = followed[k];
    const auto& n = tangents[k];
    const auto offset = [&](double x, double y, double z) { return (x - d[0]) * n[0] + (y - d[1]) * n[1] + (z - d[2]) * n[2]; };
    const auto sample_offset = [&](std::size_t j) { return offset(curve.x[j], curve.y[j], curve.z[j]); };
    const auto offset_at = [&](double tt) {
      const auto p = point_at(tt);
      return offset(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    };
    double lo = -1, hi = -1;
    // The edge may run either way through the plane: a change of sign between two samples.
    for (std::size_t j = previous; j < last; ++j)
      if ((sample_offset(j) <= 0) != (sample_offset(j + 1) <= 0)) { lo = curve.t[j]; hi = curve.t[j + 1]; previous = j; break; }
    if (lo >= 0) {
      lo = std::max(lo, result[k - 1]);
      const bool below_at_lo = offset_at(lo) <= 0;
      for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((offset_at(mid) <= 0) == below_at_lo ? lo : hi) = mid;
      }
    } else {
      return fallback;
    }
    result[k] = std::min(std::max(0.5 * (lo + hi), result[k - 1]), 1.0);
  }
  return result;
}

} // namespace internal

namespace internal {

template <class Kernel>
Level_loops<Kernel> mesh_linking_sides_impl(const Sweep_volume_3<Kernel>& volume,
                                       const std::vector<typename Kernel::Point_3>& source_points,
                                       const std::vector<typename Kernel::Point_3>& target_points,
                                       Edge_nodes mode, const Kernel& traits)
{
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  const auto fail = [](const std::string& what) {
    throw Sweep_error(Error_code::invalid_argument, "linking sides: " + what);
  };
  const int r = volume.levels.layers();
  const std::vector<FT> levels = volume.levels.template levels<FT>();
  const auto& loops = volume.source.loops;
  if (volume.chain_starts.size() != loops.size() || volume.sides.size() != loops.size())
    fail("the volume has " + std::to_string(loops.size()) + " loops but chains for " +
         std::to_string(volume.chain_starts.size()) + " and sides for " + std::to_string(volume.sides.size()));

  const auto orientation = traits.orientation_2_object();
  Level_loops<Kernel> result;
  std::size_t total = 0;
  for (const auto& loop : loops) { result.loop_sizes.push_back(loop.size()); total += loop.size(); }
  if (source_points.size() != total || target_points.size() != total)
    fail("the cap meshes have " + std::to_string(source_points.size()) + " and " +
         std::to_string(target_points.size()) + " boundary nodes, the loops " + std::to_string(total));

  // Edges along the sweep: the first node of every chain, curve t -> side(0, t).
  struct Edge { std::size_t loop, chain; };
  std::vector<Edge> edges;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& starts = volume.chain_starts[l];
    if (starts.empty() || starts[0] != 0) fail("loop " + std::to_string(l) + ": the first chain must start at node 0");
    if (volume.sides[l].size() != starts.size())
      fail("loop " + std::to_string(l) + " has " + std::to_string(starts.size()) + " chains but " +
           std::to_string(volume.sides[l].size()) + " sides");
    for (std::size_t c = 0; c < starts.size(); ++c) {
      const std::size_t end = c + 1 < starts.size() ? starts[c + 1] : loops[l].size();
      if (end <= starts[c] || end > loops[l].size())
        fail("loop " + std::to_string(l) + ": chain starts must increase inside the loop");
      const auto& side = volume.sides[l][c];
      const std::size_t nodes = end - starts[c] + 1;
      if (side.source_s.size() != nodes || side.target_s.size() != nodes)
        fail("loop " + std::to_string(l) + ", side " + std::to_string(c) + ": " + std::to_string(nodes) +
             " s values expected at each end, got " + std::to_string(side.source_s.size()) + " and " +
             std::to_string(side.target_s.size()));
      for (const auto* s : {&side.source_s, &side.target_s}) {
        if (s->front() != FT(0) || s->back() != FT(1))
          fail("loop " + std::to_string(l) + ", side " + std::to_string(c) + ": s must run from 0 to 1");
        for (std::size_t i = 1; i < s->size(); ++i)
          if (!((*s)[i - 1] < (*s)[i]))
            fail("loop " + std::to_string(l) + ", side " + std::to_string(c) + ": s must increase");
      }
      edges.push_back({l, c});
    }
  }

  // t_k on every edge along the sweep.
  const std::size_t samples = std::max<std::size_t>(256, std::min<std::size_t>(16 * std::size_t(r), 20000));
  std::vector<std::vector<FT>> edge_t(edges.size(), levels);
  result.edge_t.assign(edges.size(), std::vector<double>(r + 1));
  result.arc_length_fraction.assign(r + 1, 0.0);
  std::vector<double> fractions(r + 1);
  for (int k = 0; k <= r; ++k) fractions[k] = CGAL::to_double(levels[k]);
  {
    std::vector<internal::Sampled_curve> curves;
    const auto edge_curve = [&](const Edge& e) {
      return [&volume, e](double t) { return volume.sides[e.loop][e.chain].surface(FT(0), FT(t)); };
    };
    for (const Edge& e : edges) curves.emplace_back(edge_curve(e), samples);

    std::vector<std::array<double, 3>> followed, tangents;
    if (mode == Edge_nodes::follow) {
      // The followed edge: the volume's spine if it has one, else the first edge; its nodes
      // lie by the level distribution over its arc length.
      std::vector<double> driver_t(r + 1);
      const std::function<Point_3(double)> driver =
          volume.spine ? volume.spine : std::function<Point_3(double)>(edge_curve(edges[0]));
      const internal::Sampled_curve driver_curve(driver, samples);
      for (int k = 0; k <= r; ++k) driver_t[k] = driver_curve.t_at_length(fractions[k] * driver_curve.total());
      const double h = 0.5 / double(samples);
      for (int k = 0; k <= r; ++k) {
        const Point_3 p = driver(driver_t[k]);
        const Point_3 a = driver(std::max(0.0, driver_t[k] - h)), b = driver(std::min(1.0, driver_t[k] + h));
        followed.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
        tangents.push_back({CGAL::to_double(b.x() - a.x()), CGAL::to_double(b.y() - a.y()), CGAL::to_double(b.z() - a.z())});
      }
    }
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto& curve = curves[e];
      if (!(curve.total() > 0))
        fail("the edge along the sweep at loop " + std::to_string(edges[e].loop) + ", side " +
             std::to_string(edges[e].chain) + " has zero length");
      std::vector<double> t(r + 1), equidistant(r + 1);
      for (int k = 0; k <= r; ++k) equidistant[k] = curve.t_at_length(fractions[k] * curve.total());
      if (mode == Edge_nodes::parameter) {
        for (int k = 0; k <= r; ++k) t[k] = fractions[k];
      } else if (mode == Edge_nodes::equidistant) {
        t = equidistant;
      } else {
        t = internal::follow_nodes(edge_curve(edges[e]), curve, followed, tangents, equidistant);
      }
      for (int k = 0; k <= r; ++k) {
        if (mode != Edge_nodes::parameter) edge_t[e][k] = FT(t[k]);
        result.edge_t[e][k] = t[k];
        result.arc_length_fraction[k] += curve.length_at_t(t[k]) / curve.total() / double(edges.size());
      }
      for (int k = 1; k <= r; ++k)
        if (!(edge_t[e][k - 1] < edge_t[e][k]))
          fail("the nodes on the edge along the sweep at loop " + std::to_string(edges[e].loop) + ", side " +
               std::to_string(edges[e].chain) + " do not advance at level " + std::to_string(k) +
               " (the edge it follows runs elsewhere)");
    }
    result.arc_length_fraction.front() = 0.0;
    result.arc_length_fraction.back() = 1.0;
  }

  // The grids: row k of side (l, c) from its two edges' t_k and its two ends' s values.
  result.points.assign(r + 1, std::vector<Point_3>(total));
  result.points[0] = source_points;
  result.points[r] = target_points;
  std::size_t offset = 0, edge_index = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& starts = volume.chain_starts[l];
    const std::size_t m = loops[l].size();
    for (std::size_t c = 0; c < starts.size(); ++c) {
      const auto& side = volume.sides[l][c];
      const auto& left = edge_t[edge_index + c];
      const auto& right = edge_t[edge_index + (c + 1) % starts.size()];
      const std::size_t nodes = side.source_s.size();
      std::vector<Point_2> previous_row, row(nodes);
      for (int k = 0; k <= r; ++k) {
        for (std::size_t i = 0; i < nodes; ++i) {
          FT s, t;
          internal::transfinite_parameters(side.source_s[i], side.target_s[i], left[k], right[k], s, t);
          if (k == 0) t = FT(0);
          if (k == r) t = FT(1);
          if (i == 0) { s = FT(0); t = left[k]; }
          if (i + 1 == nodes) { s = FT(1); t = right[k]; }
          row[i] = Point_2(s, t);
          // The chain's last node is the next chain's first: that side places it.
          if (0 < k && k < r && i + 1 < nodes) result.points[k][offset + (starts[c] + i) % m] = side.surface(s, t);
        }
        if (k > 0) {
          for (std::size_t i = 0; i + 1 < nodes; ++i) {
            // s grows along a row and t from row to row: a valid grid turns left in (s,t).
            const std::array<Point_2, 4> q{previous_row[i], previous_row[i + 1], row[i + 1], row[i]};
            if (internal::is_folded_quad(q, CGAL::LEFT_TURN, orientation)) ++result.folded_side_quads;
            const std::size_t g0 = offset + (starts[c] + i) % m, g1 = offset + (starts[c] + i + 1) % m;
            result.side_quads.push_back({{{k - 1, g0}, {k - 1, g1}, {k, g1}, {k, g0}}});
          }
        }
        previous_row = row;
      }
    }
    offset += m;
    edge_index += starts.size();
  }
  return result;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// Step 3: the level loops X_0..X_r of `volume`, rows of the structured meshes of its linking
/// sides (transfinite interpolation in each side's (s,t)). `source_points` and `target_points`
/// are the 3D nodes of the cap meshes' boundaries, loops concatenated in the order of the caps'
/// loops: levels 0 and r are these exactly, so that the hexes conform to the caps. The nodes of
/// the edges along the sweep (side(0, t) of each side) lie at the levels of `volume.levels`, as
/// `edge_nodes` says; the rows between them by transfinite interpolation of the sides' `source_s`
/// and `target_s`. Exact for an exact FT with `Edge_nodes::parameter` and polynomial sides.
///
/// \tparam Kernel a model of `SweepTraits_3`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{edge_nodes}
///     \cgalParamDescription{how the nodes of the edges along the sweep are placed}
///     \cgalParamType{`Edge_nodes`}
///     \cgalParamDefault{`Edge_nodes::follow`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits object}
///     \cgalParamType{`Kernel`, a model of `SweepTraits_3`}
///     \cgalParamDefault{`Kernel()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Sweep_error (`Error_code::invalid_argument`) when the volume's chains, sides and
/// loops disagree, an s sequence does not run from 0 to 1 increasing, an edge along the sweep
/// has zero length, or the nodes on it do not advance; the message names the loop and side.
template <class Kernel, class NamedParameters = No_parameters>
Level_loops<Kernel> mesh_linking_sides(const Sweep_volume_3<Kernel>& volume,
                                       const std::vector<typename Kernel::Point_3>& source_points,
                                       const std::vector<typename Kernel::Point_3>& target_points,
                                       const NamedParameters& np = {})
{
  check_sweep_traits_3<Kernel>();
  return internal::mesh_linking_sides_impl<Kernel>(
      volume, source_points, target_points, internal::get_parameter<internal_np::edge_nodes_t>(np, Edge_nodes::follow),
      internal::get_parameter<internal_np::geom_traits_t>(np, Kernel()));
}

} // namespace Sweep_mesher_3

#endif
