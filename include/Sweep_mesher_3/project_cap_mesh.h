// SPDX-License-Identifier: GPL-3.0-or-later
// Step 2 of the sweep, Section 2: the target cap mesh with the source mesh's connectivity.
// Interior nodes are phi_T(psi0(u_S)), eq. (15), with psi0 the least-squares affine map of the
// (u,v) loops, eq. (14); boundary nodes are the target loop nodes. Beside it, the classic
// procedure: a 3D least-squares map of the loops, then closest-point projection by Newton.
#ifndef SWEEP_MESHER_3_PROJECT_CAP_MESH_H
#define SWEEP_MESHER_3_PROJECT_CAP_MESH_H

#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <array>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

namespace internal {

// Minimises |phi(u,v) - p|^2 by Gauss-Newton steps with step halving, from (u,v) = start.
template <class Kernel, class Surface>
typename Kernel::Point_2 closest_point_uv(const Surface& surface, const typename Kernel::Point_3& p,
                                          typename Kernel::Point_2 start, double tolerance,
                                          int max_iterations)
{
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  double u = CGAL::to_double(start.x()), v = CGAL::to_double(start.y());
  const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y()), pz = CGAL::to_double(p.z());
  const auto residual = [&](double uu, double vv, double r[3]) {
    const auto q = surface(FT(uu), FT(vv));
    r[0] = CGAL::to_double(q.x()) - px;
    r[1] = CGAL::to_double(q.y()) - py;
    r[2] = CGAL::to_double(q.z()) - pz;
    return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  };
  double r[3];
  double f = residual(u, v, r);
  for (int it = 0; it < max_iterations; ++it) {
    const auto su = surface.du(FT(u), FT(v));
    const auto sv = surface.dv(FT(u), FT(v));
    const double a[3] = {CGAL::to_double(su.x()), CGAL::to_double(su.y()), CGAL::to_double(su.z())};
    const double b[3] = {CGAL::to_double(sv.x()), CGAL::to_double(sv.y()), CGAL::to_double(sv.z())};
    const double aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    const double ga = a[0] * r[0] + a[1] * r[1] + a[2] * r[2];
    const double gb = b[0] * r[0] + b[1] * r[1] + b[2] * r[2];
    const double det = aa * bb - ab * ab;
    if (!(det > 0)) break;
    const double du = -(bb * ga - ab * gb) / det, dv = -(aa * gb - ab * ga) / det;
    double step = 1.0, r2[3], f2 = f;
    while (step > 1e-6) {
      f2 = residual(u + step * du, v + step * dv, r2);
      if (f2 <= f) break;
      step *= 0.5;
    }
    if (f2 > f) break;
    u += step * du;
    v += step * dv;
    f = f2;
    r[0] = r2[0]; r[1] = r2[1]; r[2] = r2[2];
    if (std::abs(step * du) + std::abs(step * dv) <= tolerance * (1 + std::abs(u) + std::abs(v))) break;
  }
  return Point_2(FT(u), FT(v));
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// Checks that `surface` does not fold over under `mesh` (phi one to one, the paper's
/// homeomorphism argument of Section 2). Across a fold du x dv passes through zero and
/// reverses; a steep but regular surface only turns it. So an edge whose end normals point in
/// opposite directions is bisected in (u,v), 6 times, down each half whose ends still disagree:
/// a fold keeps a reversal at every depth, a turn spreads over the halves. Unlike a test of the
/// quads' orientation, this looks at the surface alone, so a mesh that folds in (u,v) on a good
/// surface (the projection's failure, which smoothing mends) passes. Nodes where du x dv
/// vanishes (a patch's collapsed edge) are skipped.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
/// \throws Sweep_error (`Error_code::invalid_surface`) naming the (u,v) of the edge where it
/// folds and `cap`, the cap's name ("source", "target").
template <class Kernel, class Surface>
void check_surface_does_not_fold(const Quad_mesh<Kernel>& mesh, const Surface& surface, const std::string& cap) {
  using Point_2 = typename Kernel::Point_2;
  using Normal = std::array<double, 3>;
  const auto uv = uv_map<Kernel>(mesh);
  const auto normal_at = [&](const Point_2& p) -> Normal {
    const auto a = surface.du(p.x(), p.y());
    const auto b = surface.dv(p.x(), p.y());
    const double ax = CGAL::to_double(a.x()), ay = CGAL::to_double(a.y()), az = CGAL::to_double(a.z());
    const double bx = CGAL::to_double(b.x()), by = CGAL::to_double(b.y()), bz = CGAL::to_double(b.z());
    return {ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx};
  };
  const auto length = [](const Normal& n) { return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]); };
  const auto opposite = [](const Normal& m, const Normal& n) { return m[0] * n[0] + m[1] * n[1] + m[2] * n[2] < 0; };
  std::vector<Normal> normal(vertex_index_bound<Kernel>(mesh));
  double largest = 0;
  for (auto v : mesh.vertices()) {
    normal[std::size_t(v)] = normal_at(uv[v]);
    largest = std::max(largest, length(normal[std::size_t(v)]));
  }
  const double negligible = 1e-9 * largest;
  const std::function<bool(const Point_2&, const Normal&, const Point_2&, const Normal&, int)> folds =
      [&](const Point_2& p, const Normal& np, const Point_2& q, const Normal& nq, int depth) {
        if (!opposite(np, nq)) return false;
        if (depth == 0) return true;
        const Point_2 m = CGAL::midpoint(p, q);
        const Normal nm = normal_at(m);
        return folds(p, np, m, nm, depth - 1) || folds(m, nm, q, nq, depth - 1);
      };
  for (auto e : mesh.edges()) {
    const auto a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    const auto& na = normal[std::size_t(a)];
    const auto& nb = normal[std::size_t(b)];
    if (length(na) <= negligible || length(nb) <= negligible) continue;
    if (folds(uv[a], na, uv[b], nb, 6)) {
      std::ostringstream where;
      where << "(" << CGAL::to_double(uv[a].x()) << ", " << CGAL::to_double(uv[a].y()) << ") and ("
            << CGAL::to_double(uv[b].x()) << ", " << CGAL::to_double(uv[b].y()) << ")";
      throw Sweep_error(Error_code::invalid_surface,
                        "the " + cap + " cap's surface folds over between (u,v) = " + where.str() +
                            ": its normal du x dv reverses there, so the map from (u,v) to space is not one to one");
    }
  }
}

namespace internal {

/// The loops' (u,v) nodes concatenated, outer loop first: the points the 2D fit runs over.
template <class Kernel>
std::vector<typename Kernel::Point_2> concatenated(const std::vector<std::vector<typename Kernel::Point_2>>& loops) {
  std::vector<typename Kernel::Point_2> all;
  for (const auto& loop : loops) all.insert(all.end(), loop.begin(), loop.end());
  return all;
}

/// Step 2 with what the caller has computed once: `matched`, the source mesh's boundary
/// vertices loop by loop, and `psi0`, the least-squares affine map of the (u,v) loops, eq. (14).
template <class Kernel, class Surface>
Quad_mesh<Kernel> project_cap_mesh(const Quad_mesh<Kernel>& source_mesh,
                                   const std::vector<std::vector<typename Quad_mesh<Kernel>::Vertex_index>>& matched,
                                   const Affine_map_2<Kernel>& psi0,
                                   const std::vector<std::vector<typename Kernel::Point_2>>& target_loops,
                                   const Surface& target_surface, Cap_projection method, double newton_tolerance,
                                   int newton_max_iterations)
{
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  const auto source_uv = uv_map<Kernel>(source_mesh);
  Quad_mesh<Kernel> target = source_mesh;  // same connectivity and vertex indices
  auto target_uv = uv_map<Kernel>(target);
  std::vector<bool> on_boundary(vertex_index_bound<Kernel>(source_mesh), false);
  for (std::size_t l = 0; l < matched.size(); ++l)
    for (std::size_t i = 0; i < matched[l].size(); ++i) {
      const Vertex v = matched[l][i];
      on_boundary[std::size_t(v)] = true;
      target_uv[v] = target_loops[l][i];
      target.point(v) = target_surface(target_loops[l][i].x(), target_loops[l][i].y());
    }

  if (method == Cap_projection::least_squares_uv) {
    for (Vertex v : source_mesh.vertices()) {
      if (on_boundary[std::size_t(v)]) continue;
      const Point_2 uv = psi0(source_uv[v]);
      target_uv[v] = uv;
      target.point(v) = target_surface(uv.x(), uv.y());
    }
  } else {
    std::vector<Point_3> from, to;
    std::vector<std::size_t> sizes;
    std::vector<Point_2> target_nodes;
    for (std::size_t l = 0; l < matched.size(); ++l) {
      sizes.push_back(matched[l].size());
      for (std::size_t i = 0; i < matched[l].size(); ++i) {
        from.push_back(source_mesh.point(matched[l][i]));
        to.push_back(target.point(matched[l][i]));
        target_nodes.push_back(target_loops[l][i]);
      }
    }
    const auto map = fit_affine_map_3<Kernel>(from, to, sizes, Layer_fit::normal_constrained).map;
    const Point_2 start = centroid_of(target_nodes);
    for (Vertex v : source_mesh.vertices()) {
      if (on_boundary[std::size_t(v)]) continue;
      const Point_3 guess = map(source_mesh.point(v));
      const Point_2 uv = closest_point_uv<Kernel>(target_surface, guess, start, newton_tolerance, newton_max_iterations);
      target_uv[v] = uv;
      target.point(v) = target_surface(uv.x(), uv.y());
    }
  }
  check_surface_does_not_fold<Kernel>(target, target_surface, "target");
  return target;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// Step 2: the target cap mesh with the connectivity of `source_mesh` (whose boundary runs
/// through `source_loops`, matched node by node), its vertices in (u,v) (`"v:uv"`) and on
/// `target_surface`, which must not fold over under it (check_surface_does_not_fold). Interior
/// nodes are phi_T(psi0(u_S)), eq. (15), with psi0 fitted to the loops by eq. (14) (no root
/// finding); boundary nodes are the target loop nodes. This is the paper's step alone, without
/// the corrections sweep() adds by default. Exact for an exact FT and a polynomial surface.
///
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{cap_projection}
///     \cgalParamDescription{how the interior nodes are placed}
///     \cgalParamType{`Cap_projection`}
///     \cgalParamDefault{`Cap_projection::least_squares_uv`}
///   \cgalParamNEnd
///   \cgalParamNBegin{newton_tolerance}
///     \cgalParamDescription{`Cap_projection::closest_point`: the relative step at which the
///       Gauss-Newton search stops}
///     \cgalParamType{a number > 0}
///     \cgalParamDefault{`1e-12`}
///   \cgalParamNEnd
///   \cgalParamNBegin{newton_max_iterations}
///     \cgalParamDescription{`Cap_projection::closest_point`: the Gauss-Newton search's
///       iteration limit}
///     \cgalParamType{an integer >= 1}
///     \cgalParamDefault{`50`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Sweep_error on loops that do not correspond, a mesh that is not all quads or does
/// not run through the loops, collinear source loops, a folding target surface, or Newton
/// parameters out of range.
template <class Kernel, class Surface, class NamedParameters = No_parameters>
Quad_mesh<Kernel> project_cap_mesh(const Quad_mesh<Kernel>& source_mesh,
                                   const std::vector<std::vector<typename Kernel::Point_2>>& source_loops,
                                   const std::vector<std::vector<typename Kernel::Point_2>>& target_loops,
                                   const Surface& target_surface, const NamedParameters& np = {})
{
  check_sweep_traits_3<Kernel>();
  const auto method = internal::get_parameter<internal_np::cap_projection_t>(np, Cap_projection::least_squares_uv);
  const double tolerance = internal::get_parameter<internal_np::newton_tolerance_t>(np, 1e-12);
  const int iterations = internal::get_parameter<internal_np::newton_max_iterations_t>(np, 50);
  if (!(tolerance > 0) || iterations < 1)
    throw Sweep_error(Error_code::invalid_argument,
                      "project_cap_mesh: newton_tolerance must be > 0 and newton_max_iterations >= 1");
  check_loop_correspondence<Kernel>(source_loops, target_loops);
  check_all_quads<Kernel>(source_mesh, "the source cap mesh");
  const auto matched = match_boundary_loops<Kernel>(source_mesh, source_loops);
  const auto psi0 = fit_affine_map_2<Kernel>(internal::concatenated<Kernel>(source_loops),
                                             internal::concatenated<Kernel>(target_loops));
  return internal::project_cap_mesh<Kernel>(source_mesh, matched, psi0, target_loops, target_surface, method,
                                            tolerance, iterations);
}

} // namespace Sweep_mesher_3

#endif
