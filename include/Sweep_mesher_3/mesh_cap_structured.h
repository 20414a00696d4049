// SPDX-License-Identifier: GPL-3.0-or-later
// Structured quad meshes of caps with four logical sides: transfinite interpolation in (u,v)
// of the cap's outer loop, split at four corner nodes, lifted by the cap's parameterization.
#ifndef SWEEP_MESHER_3_MESH_CAP_STRUCTURED_H
#define SWEEP_MESHER_3_MESH_CAP_STRUCTURED_H

#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/internal/transfinite.h>
#include <CGAL/squared_distance_2.h>
#include <array>
#include <cmath>
#include <string>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Steps
/// Step 1 for a cap with four logical sides: the structured quad mesh of `surface` inside
/// `loop`, by transfinite interpolation (a Coons patch) in (u,v) with chord-length fractions
/// along each side, lifted by the surface. `loop`: the outer loop in (u,v), counter-clockwise,
/// whose nodes are the mesh's boundary nodes; `corners`: the indices of its four corner nodes
/// in increasing order. Opposite sides must have the same number of segments. Faces are
/// counter-clockwise in (u,v); vertex (i, j) of the (n1+1) x (n2+1) grid has index j (n1+1) + i.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
/// \throws Sweep_error (`Error_code::invalid_argument`) when the loop has fewer than 4 nodes,
/// the corners do not increase inside it, it runs clockwise, or opposite sides differ in segments.
template <class Kernel, class Surface>
Quad_mesh<Kernel> mesh_cap_structured(const Surface& surface,
                                      const std::vector<typename Kernel::Point_2>& loop,
                                      const std::array<std::size_t, 4>& corners)
{
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  const std::size_t m = loop.size();
  const auto fail = [](const std::string& what) {
    throw Sweep_error(Error_code::invalid_argument, "structured cap mesh: " + what);
  };
  if (m < 4) fail("the loop has fewer than 4 nodes");
  for (std::size_t c = 0; c < 4; ++c)
    if (corners[c] >= m || (c > 0 && corners[c] <= corners[c - 1]))
      fail("the corner indices must increase and lie inside the loop of " + std::to_string(m) + " nodes");
  if (!(FT(0) < twice_signed_area<Kernel>(loop))) fail("the loop must run counter-clockwise in (u,v)");
  const std::size_t n1 = corners[1] - corners[0], n2 = corners[2] - corners[1];
  const std::size_t n3 = corners[3] - corners[2], n4 = m - corners[3] + corners[0];
  if (n1 != n3 || n2 != n4)
    fail("opposite sides differ in segments (" + std::to_string(n1) + " and " + std::to_string(n3) +
         ", " + std::to_string(n2) + " and " + std::to_string(n4) + ")");

  const auto node = [&](std::size_t k) -> const Point_2& { return loop[(corners[0] + k) % m]; };
  // Sides oriented left to right and bottom to top, as the Coons patch wants them.
  std::vector<Point_2> bottom(n1 + 1), top(n1 + 1), left(n2 + 1), right(n2 + 1);
  for (std::size_t i = 0; i <= n1; ++i) {
    bottom[i] = node(i);
    top[i] = node(n1 + n2 + n1 - i);
  }
  for (std::size_t j = 0; j <= n2; ++j) {
    right[j] = node(n1 + j);
    left[j] = node((2 * n1 + 2 * n2 - j) % m);
  }
  // Fractions along each side by chord length.
  const auto fractions = [](const std::vector<Point_2>& side) {
    std::vector<FT> f(side.size(), FT(0));
    double total = 0;
    std::vector<double> acc(side.size(), 0.0);
    for (std::size_t i = 1; i < side.size(); ++i) {
      total += std::sqrt(CGAL::to_double(CGAL::squared_distance(side[i - 1], side[i])));
      acc[i] = total;
    }
    for (std::size_t i = 1; i + 1 < side.size(); ++i) f[i] = FT(acc[i] / total);
    f.back() = FT(1);
    return f;
  };
  const auto fb = fractions(bottom), ft = fractions(top), fl = fractions(left), fr = fractions(right);

  Quad_mesh<Kernel> mesh;
  auto uv = uv_map<Kernel>(mesh);
  std::vector<typename Quad_mesh<Kernel>::Vertex_index> grid((n1 + 1) * (n2 + 1));
  for (std::size_t j = 0; j <= n2; ++j)
    for (std::size_t i = 0; i <= n1; ++i) {
      Point_2 p;
      if (j == 0) p = bottom[i];
      else if (j == n2) p = top[i];
      else if (i == 0) p = left[j];
      else if (i == n1) p = right[j];
      else {
        FT xi, eta;
        internal::transfinite_parameters(fb[i], ft[i], fl[j], fr[j], xi, eta);
        p = internal::coons_point(bottom, top, left, right, i, j, xi, eta);
      }
      const auto v = mesh.add_vertex(surface(p.x(), p.y()));
      uv[v] = p;
      grid[j * (n1 + 1) + i] = v;
    }
  for (std::size_t j = 0; j < n2; ++j)
    for (std::size_t i = 0; i < n1; ++i)
      mesh.add_face(grid[j * (n1 + 1) + i], grid[j * (n1 + 1) + i + 1],
                    grid[(j + 1) * (n1 + 1) + i + 1], grid[(j + 1) * (n1 + 1) + i]);
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
