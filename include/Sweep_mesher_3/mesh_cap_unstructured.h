// SPDX-License-Identifier: GPL-3.0-or-later
// Unstructured all-quad mesh of a cap in its (u,v) space, the source mesh of step 1: coarse
// Delaunay triangles sized on the surface, paired into quads, split at edge midpoints, then
// quality-guarded smoothing that keeps edges from collapsing.
#ifndef SWEEP_MESHER_3_MESH_CAP_UNSTRUCTURED_H
#define SWEEP_MESHER_3_MESH_CAP_UNSTRUCTURED_H

#include <Sweep_mesher_3/internal/quad_coarse_triangulation.h>
#include <Sweep_mesher_3/internal/quad_smoothing.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/number_utils.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

inline std::string cap_loop_name(std::size_t l) {
  return l == 0 ? std::string("the outer loop") : "hole loop " + std::to_string(l);
}

// Which half of a loop's nodes (even or odd positions) to keep as coarse nodes: the half that
// carries the sharpest turns, so that corners stay vertices of the coarse triangulation.
inline int coarse_parity(const std::vector<Uv_2>& scaled_loop) {
  double cost[2] = {0, 0};
  const std::size_t n = scaled_loop.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Uv_2& a = scaled_loop[(k + n - 1) % n];
    const Uv_2& b = scaled_loop[k];
    const Uv_2& c = scaled_loop[(k + 1) % n];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    const double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    cost[1 - k % 2] += turn * turn;  // cost of keeping parity p: turns at the skipped nodes
  }
  return cost[0] <= cost[1] ? 0 : 1;
}

// The smoother's quality (quad_smoothing.h) capped by 1.5 times the quad's worst edge balance
// 2ab / (a^2 + b^2), a and b the two edges at a corner, in 3D. The scaled Jacobian alone does
// not see an edge collapse: a quad whose edge shrinks to a point keeps the corner sines of the
// triangle it becomes (up to 0.87), so the smoother may collapse one to raise a neighbour. The
// balance falls to 0 there, and binds below 0.6 only at an edge ratio under about 1:5.
inline double cap_quad_repair_quality(const Quad_cap_work_mesh& m, const std::array<int, 4>& q)
{
  double length[4], balance = 1;
  for (int k = 0; k < 4; ++k) length[k] = norm3(sub3(m.xyz[q[(k + 1) % 4]], m.xyz[q[k]]));
  for (int k = 0; k < 4; ++k) {
    const double a = length[(k + 3) % 4], b = length[k];
    balance = std::min(balance, a > 0 && b > 0 ? 2 * a * b / (a * a + b * b) : 0.0);
  }
  return std::min(cap_quad_quality(m, q), 1.5 * balance);
}

// Whether the edge balance, not the scaled Jacobian, makes some quad poorer than `target`.
inline bool has_collapsing_edge(const Quad_cap_work_mesh& m, double target)
{
  for (const auto& q : m.quads) {
    const double r = cap_quad_repair_quality(m, q);
    if (r < target && r < cap_quad_quality(m, q)) return true;
  }
  return false;
}

// The worst repair quality, then the worst scaled Jacobian: the order candidates are ranked in.
inline std::pair<double, double> worst_cap_qualities(const Quad_cap_work_mesh& m)
{
  std::pair<double, double> worst = {2, 2};
  for (const auto& q : m.quads) {
    worst.first = std::min(worst.first, cap_quad_repair_quality(m, q));
    worst.second = std::min(worst.second, cap_quad_quality(m, q));
  }
  return worst;
}

// A pattern search like the smoother's (steps along the edges to the neighbours) raising the
// worst repair quality around every free node where it is below `target`. A move must not take
// the scaled Jacobian around the node below min(what it was, target), so that pulling an edge
// apart does not cost the angles; nor can it fold a quad, whose quality is below -1.
template <class Evaluate>
void smooth_cap_against_collapse(Quad_cap_work_mesh& m, const Evaluate& evaluate, double target,
                                 int sweeps = 8)
{
  std::vector<std::vector<std::pair<int, int>>> incident(m.uv.size());  // (quad, corner)
  for (std::size_t f = 0; f < m.quads.size(); ++f)
    for (int k = 0; k < 4; ++k) incident[m.quads[f][k]].push_back({int(f), k});
  const auto local_min = [&](int v, double (*quality)(const Quad_cap_work_mesh&, const std::array<int, 4>&)) {
    double worst = 2;
    for (const auto& fc : incident[v]) worst = std::min(worst, quality(m, m.quads[fc.first]));
    return worst;
  };
  for (int s = 0; s < sweeps; ++s) {
    bool moved = false;
    for (int v = 0; v < int(m.uv.size()); ++v) {
      if (m.fixed[v]) continue;
      double best = local_min(v, cap_quad_repair_quality);
      if (!(best < target)) continue;
      std::vector<Uv_2> directions;
      for (const auto& fc : incident[v])
        for (int side : {1, 2, 3}) {
          const Uv_2& p = m.uv[m.quads[fc.first][(fc.second + side) % 4]];
          directions.push_back({p[0] - m.uv[v][0], p[1] - m.uv[v][1]});
          directions.push_back({m.uv[v][0] - p[0], m.uv[v][1] - p[1]});
        }
      for (double t = 0.25; t > 0.01; t *= 0.5)
        for (int round = 0; round < 4; ++round) {
          const Uv_2 start_uv = m.uv[v];
          const Xyz_3 start_xyz = m.xyz[v];
          const double floor = std::min(local_min(v, cap_quad_quality), target);
          Uv_2 best_uv = start_uv;
          Xyz_3 best_xyz = start_xyz;
          for (const Uv_2& d : directions) {
            m.uv[v] = {start_uv[0] + t * d[0], start_uv[1] + t * d[1]};
            m.xyz[v] = evaluate(m.uv[v][0], m.uv[v][1]);
            const double q = local_min(v, cap_quad_repair_quality);
            if (q > best + 1e-12 && local_min(v, cap_quad_quality) >= floor) {
              best = q;
              best_uv = m.uv[v];
              best_xyz = m.xyz[v];
            }
          }
          m.uv[v] = best_uv;
          m.xyz[v] = best_xyz;
          if (best_uv == start_uv) break;
          moved = true;
        }
    }
    if (!moved) break;
  }
}

// The smoother of quad_smoothing.h, and where it collapsed an edge, a repair: the search above
// run from the smoother's result and from its Laplacian stage (before the optimization that
// collapses), keeping the better. The higher target (0.75) wins back the angles.
template <class Evaluate>
void smooth_cap_quads(Quad_cap_work_mesh& m, const Evaluate& evaluate)
{
  smooth_quad_cap(m, evaluate, 5, 0);
  Quad_cap_work_mesh laplacian = m;
  smooth_quad_cap(m, evaluate, 0);
  if (!has_collapsing_edge(m, 0.6)) return;
  smooth_cap_against_collapse(m, evaluate, 0.75);
  smooth_cap_against_collapse(laplacian, evaluate, 0.75);
  if (worst_cap_qualities(laplacian) > worst_cap_qualities(m)) m = std::move(laplacian);
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// Step 1: an all-quad mesh of the cap bounded by `loops` (loop 0 counter-clockwise in (u,v),
/// holes clockwise, each with an even number of at least 4 nodes, 6 next to other loops) on
/// `surface`: coarse Delaunay triangles sized on the surface, paired into quads, split at edge
/// midpoints, then smoothing that guards the quality and keeps edges from collapsing. The mesh
/// boundary is exactly the loop nodes; quads are counter-clockwise in (u,v); edges are about
/// `element_size` long on the surface, in its units (0: the mean boundary edge length).
/// `opposite_loops`, empty or the loops at the sweep's other end (the target cap's (u,v) loops,
/// node for node): a boundary node then gets quads enough for the larger of its interior angles
/// at both ends, so that a corner here that is straight there (a pentagon blended into a
/// hexagon) is not the corner of one quad, which would be flat there.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
/// \throws Sweep_error naming the loop: no loop, an element size that is negative or not
/// finite, a loop with too few or an odd number of nodes, a NaN node, a loop in the wrong
/// direction, opposite loops of other sizes, a surface that is singular (du x dv = 0) at a node
/// (`Error_code::invalid_surface`), or quads that could not be untangled
/// (`Error_code::inverted_output`).
template <class Kernel, class Surface>
Quad_mesh<Kernel> mesh_cap_unstructured(const Surface& surface,
                                        const std::vector<std::vector<typename Kernel::Point_2>>& loops,
                                        double element_size = 0,
                                        const std::vector<std::vector<typename Kernel::Point_2>>& opposite_loops = {})
{
  using FT = typename Kernel::FT;
  using internal::Uv_2;
  using internal::Xyz_3;
  const auto fail = [](const std::string& m) { throw Sweep_error(Error_code::invalid_argument, m); };

  if (loops.empty()) fail("mesh_cap_unstructured: the cap has no boundary loop");
  if (!std::isfinite(element_size) || element_size < 0)
    fail("mesh_cap_unstructured: the element size must be finite and non-negative");

  std::vector<Uv_2> fine_uv;
  std::vector<std::size_t> first(loops.size() + 1, 0);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    const std::string name = internal::cap_loop_name(l);
    if (loop.size() < 4)
      fail(name + " has " + std::to_string(loop.size()) + " nodes; at least 4 are needed");
    if (loop.size() % 2 != 0)
      fail(name + " has an odd number of nodes (" + std::to_string(loop.size()) +
           "); an all-quad mesh needs an even number of boundary edges on every loop");
    double area2 = 0;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const double u = CGAL::to_double(loop[k].x()), v = CGAL::to_double(loop[k].y());
      if (!std::isfinite(u) || !std::isfinite(v))
        fail(name + ", node " + std::to_string(k) + ": a NaN or infinite (u,v) co-ordinate");
      fine_uv.push_back({u, v});
    }
    first[l + 1] = fine_uv.size();
    for (std::size_t k = first[l]; k < first[l + 1]; ++k) {
      const Uv_2& p = fine_uv[k];
      const Uv_2& q = fine_uv[k + 1 == first[l + 1] ? first[l] : k + 1];
      area2 += p[0] * q[1] - q[0] * p[1];
    }
    if (l == 0 && !(area2 > 0)) fail("the outer loop must run counter-clockwise in (u,v)");
    if (l > 0 && !(area2 < 0)) fail(name + " must run clockwise in (u,v), as holes do");
  }
  std::vector<Uv_2> opposite_uv;
  if (!opposite_loops.empty()) {
    if (opposite_loops.size() != loops.size())
      fail("mesh_cap_unstructured: " + std::to_string(opposite_loops.size()) + " opposite loops for " +
           std::to_string(loops.size()) + " loops");
    for (std::size_t l = 0; l < loops.size(); ++l) {
      if (opposite_loops[l].size() != loops[l].size())
        fail("mesh_cap_unstructured: the opposite of " + internal::cap_loop_name(l) + " has " +
             std::to_string(opposite_loops[l].size()) + " nodes, the loop " + std::to_string(loops[l].size()));
      for (const auto& p : opposite_loops[l]) opposite_uv.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
    }
  }

  const auto point_at = [&](double u, double v) -> Xyz_3 {
    const auto p = surface(FT(u), FT(v));
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  const internal::Cap_metric metric = [&](double u, double v) -> std::array<double, 3> {
    const auto a = surface.du(FT(u), FT(v));
    const auto b = surface.dv(FT(u), FT(v));
    const Xyz_3 su = {CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z())};
    const Xyz_3 sv = {CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z())};
    const double E = internal::dot3(su, su), F = internal::dot3(su, sv), G = internal::dot3(sv, sv);
    if (!(E * G - F * F > 1e-12 * E * G) || !std::isfinite(E * G))
      throw Sweep_error(Error_code::invalid_surface,
                        "mesh_cap_unstructured: the surface is singular (du x dv = 0) at (u,v) = (" +
                            std::to_string(u) + ", " + std::to_string(v) + ")");
    return {E, F, G};
  };

  // Mean metric at the boundary nodes -> the scaling, and the default size.
  internal::Metric_scaling scaling;
  {
    std::array<double, 3> mean = {0, 0, 0};
    for (const Uv_2& p : fine_uv) {
      const auto g = metric(p[0], p[1]);
      for (int i = 0; i < 3; ++i) mean[i] += g[i] / double(fine_uv.size());
    }
    scaling.r00 = std::sqrt(mean[0]);
    scaling.r01 = mean[1] / scaling.r00;
    scaling.r11 = std::sqrt(std::max(mean[2] - scaling.r01 * scaling.r01, 1e-12 * mean[2]));
  }
  std::vector<Xyz_3> fine_xyz(fine_uv.size());
  for (std::size_t k = 0; k < fine_uv.size(); ++k) fine_xyz[k] = point_at(fine_uv[k][0], fine_uv[k][1]);
  if (element_size == 0) {
    double length = 0;
    for (std::size_t l = 0; l < loops.size(); ++l)
      for (std::size_t k = first[l]; k < first[l + 1]; ++k)
        length += internal::norm3(internal::sub3(fine_xyz[k + 1 == first[l + 1] ? first[l] : k + 1], fine_xyz[k]));
    element_size = length / double(fine_uv.size());
    if (!(element_size > 0)) fail("mesh_cap_unstructured: the boundary loops have zero length on the surface");
  }

  internal::Quad_cap_work_mesh work;
  work.uv = fine_uv;
  work.xyz = fine_xyz;
  work.fixed.assign(fine_uv.size(), true);

  if (loops.size() == 1 && loops[0].size() == 4) {
    // A four-node outer loop is its own single quad.
    work.quads.push_back({0, 1, 2, 3});
    if (!internal::uv_positive_corners(fine_uv[0], fine_uv[1], fine_uv[2], fine_uv[3]))
      fail("the outer loop has 4 nodes but is not a convex quadrilateral in (u,v)");
  } else {
    std::vector<std::vector<int>> coarse_loops(loops.size()), skipped_after(loops.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const std::size_t n = first[l + 1] - first[l];
      if (n == 4)
        fail(internal::cap_loop_name(l) + " has 4 nodes; next to other loops a loop needs at "
             "least 6 (every other node forms the coarse boundary, which needs 3)");
      std::vector<Uv_2> scaled(n);
      for (std::size_t k = 0; k < n; ++k) scaled[k] = scaling.to_scaled(fine_uv[first[l] + k]);
      const int parity = internal::coarse_parity(scaled);
      double coarse_area2 = 0;
      for (std::size_t k = std::size_t(parity); k < n; k += 2) {
        coarse_loops[l].push_back(int(first[l] + k));
        skipped_after[l].push_back(int(first[l] + (k + 1) % n));
        const Uv_2& p = fine_uv[first[l] + k];
        const Uv_2& q = fine_uv[first[l] + (k + 2) % n];
        coarse_area2 += p[0] * q[1] - q[0] * p[1];
      }
      if (!(l == 0 ? coarse_area2 > 0 : coarse_area2 < 0))
        fail(internal::cap_loop_name(l) + ": every other node (the coarse boundary the mesher "
             "triangulates) encloses no area or runs the other way; give the loop more nodes");
    }
    // Coarse edges twice as long as the final ones; 1.3 turns CGAL's bound on the longest
    // edge into that mean length.
    const auto coarse = internal::coarse_cap_mesh(fine_uv, coarse_loops, skipped_after, scaling,
                                                  metric, 3.3 * element_size, point_at, 0.4, opposite_uv);

    std::vector<int> node_of_vertex(coarse.uv.size());
    for (std::size_t c = 0; c < coarse.uv.size(); ++c) {
      if (coarse.fine[c] >= 0) {
        node_of_vertex[c] = coarse.fine[c];
      } else {
        node_of_vertex[c] = int(work.uv.size());
        work.uv.push_back(coarse.uv[c]);
      }
    }
    std::map<std::pair<int, int>, int> midpoint;
    const auto edge_node = [&](int a, int b) {
      const auto s = coarse.skipped.find({a, b});
      if (s != coarse.skipped.end()) return s->second;
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      const int id = int(work.uv.size());
      work.uv.push_back({(coarse.uv[a][0] + coarse.uv[b][0]) / 2, (coarse.uv[a][1] + coarse.uv[b][1]) / 2});
      midpoint[key] = id;
      return id;
    };
    for (const auto& poly : coarse.polygons) {
      const std::size_t k = poly.size();
      Uv_2 centre = {0, 0};
      for (int c : poly) {
        centre[0] += coarse.uv[c][0] / double(k);
        centre[1] += coarse.uv[c][1] / double(k);
      }
      const int centre_id = int(work.uv.size());
      work.uv.push_back(centre);
      std::vector<int> mids(k);
      for (std::size_t i = 0; i < k; ++i) mids[i] = edge_node(poly[i], poly[(i + 1) % k]);
      for (std::size_t i = 0; i < k; ++i)
        work.quads.push_back({node_of_vertex[poly[i]], mids[i], centre_id, mids[(i + k - 1) % k]});
    }
    work.fixed.resize(work.uv.size(), false);
    work.xyz.resize(work.uv.size());
    for (std::size_t v = fine_uv.size(); v < work.uv.size(); ++v) work.xyz[v] = point_at(work.uv[v][0], work.uv[v][1]);
    internal::smooth_cap_quads(work, point_at);
  }

  for (std::size_t f = 0; f < work.quads.size(); ++f) {
    const auto& q = work.quads[f];
    if (!internal::uv_positive_corners(work.uv[q[0]], work.uv[q[1]], work.uv[q[2]], work.uv[q[3]]))
      throw Sweep_error(Error_code::inverted_output,
                        "mesh_cap_unstructured: could not untangle the quads near (u,v) = (" +
                            std::to_string(work.uv[q[0]][0]) + ", " + std::to_string(work.uv[q[0]][1]) +
                            "); the boundary nodes may be too coarse for the loop's curvature");
  }

  Quad_mesh<Kernel> mesh;
  auto uv = uv_map<Kernel>(mesh);
  std::vector<typename Quad_mesh<Kernel>::Vertex_index> vertex(work.uv.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t k = 0; k < loops[l].size(); ++k) {
      const auto& p = loops[l][k];
      vertex[first[l] + k] = mesh.add_vertex(surface(p.x(), p.y()));
      uv[vertex[first[l] + k]] = p;
    }
  for (std::size_t v = fine_uv.size(); v < work.uv.size(); ++v) {
    const FT u(work.uv[v][0]), w(work.uv[v][1]);
    vertex[v] = mesh.add_vertex(surface(u, w));
    uv[vertex[v]] = typename Kernel::Point_2(u, w);
  }
  for (const auto& q : work.quads)
    if (mesh.add_face(vertex[q[0]], vertex[q[1]], vertex[q[2]], vertex[q[3]]) ==
        Quad_mesh<Kernel>::null_face())
      throw Sweep_error(Error_code::invalid_mesh,
                        "mesh_cap_unstructured: the quads do not form a manifold mesh");
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
