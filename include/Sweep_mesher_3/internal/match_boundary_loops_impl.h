// SPDX-License-Identifier: GPL-3.0-or-later
// Matching a quad mesh's boundary loops to a cap's (u,v) loops (see Quad_mesh.h).
#ifndef SWEEP_MESHER_3_INTERNAL_MATCH_BOUNDARY_LOOPS_IMPL_H
#define SWEEP_MESHER_3_INTERNAL_MATCH_BOUNDARY_LOOPS_IMPL_H

#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <algorithm>
#include <cmath>

namespace Sweep_mesher_3 {
namespace internal {

template <class Kernel>
bool same_uv(const typename Kernel::Point_2& a, const typename Kernel::Point_2& b, double tol) {
  if (internal::is_exact<Kernel>) return a == b;
  return std::abs(CGAL::to_double(a.x()) - CGAL::to_double(b.x())) <= tol &&
         std::abs(CGAL::to_double(a.y()) - CGAL::to_double(b.y())) <= tol;
}

} // namespace internal

template <class Kernel>
std::vector<std::vector<typename Quad_mesh<Kernel>::Vertex_index>>
match_boundary_loops(const Quad_mesh<Kernel>& mesh,
                     const std::vector<std::vector<typename Kernel::Point_2>>& loops,
                     double tolerance)
{
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  const auto uv = uv_map<Kernel>(mesh);
  const auto mesh_loops = boundary_loops<Kernel>(mesh);

  double extent = 0;
  for (const auto& loop : loops)
    for (const auto& p : loop)
      extent = std::max({extent, std::abs(CGAL::to_double(p.x())), std::abs(CGAL::to_double(p.y()))});
  const double tol = tolerance * std::max(extent, 1.0);

  if (mesh_loops.size() != loops.size())
    throw Sweep_error(Error_code::loop_mismatch,
                      "the quad mesh has " + std::to_string(mesh_loops.size()) +
                          " boundary loops, the cap has " + std::to_string(loops.size()));
  std::vector<bool> used(mesh_loops.size(), false);
  std::vector<std::vector<Vertex>> result;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    if (loop.empty())
      throw Sweep_error(Error_code::loop_mismatch, "cap loop " + std::to_string(l) + " has no nodes");
    bool found = false;
    for (std::size_t ml = 0; ml < mesh_loops.size() && !found; ++ml) {
      if (used[ml]) continue;
      const auto& candidate = mesh_loops[ml];
      const auto start = std::find_if(candidate.begin(), candidate.end(), [&](Vertex v) {
        return internal::same_uv<Kernel>(uv[v], loop[0], tol);
      });
      if (start == candidate.end()) continue;
      if (candidate.size() != loop.size())
        throw Sweep_error(Error_code::loop_mismatch,
                          "cap loop " + std::to_string(l) + " has " + std::to_string(loop.size()) +
                              " nodes, the quad mesh's boundary loop through its first node has " +
                              std::to_string(candidate.size()));
      const std::size_t offset = std::size_t(start - candidate.begin());
      std::vector<Vertex> matched(loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        matched[i] = candidate[(offset + i) % candidate.size()];
        if (!internal::same_uv<Kernel>(uv[matched[i]], loop[i], tol))
          throw Sweep_error(Error_code::loop_mismatch,
                            "cap loop " + std::to_string(l) + ", node " + std::to_string(i) +
                                ": the quad mesh's boundary does not pass through it in order "
                                "(a loop of the wrong orientation, or a different discretization)");
      }
      used[ml] = true;
      found = true;
      result.push_back(std::move(matched));
    }
    if (!found)
      throw Sweep_error(Error_code::loop_mismatch,
                        "cap loop " + std::to_string(l) +
                            ": no boundary vertex of the quad mesh lies at its first node");
  }
  return result;
}

} // namespace Sweep_mesher_3

#endif
