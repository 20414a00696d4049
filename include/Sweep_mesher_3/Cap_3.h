// SPDX-License-Identifier: GPL-3.0-or-later
// A cap of a sweep volume: a trimmed parametric surface, i.e. a surface and its boundary loops
// of nodes in (u,v) (Section 2, Fig. 2a): loop 0 the outer boundary, the others the holes.
// Source and target loops must correspond one to one; check_loop_correspondence says where not.
#ifndef SWEEP_MESHER_3_CAP_3_H
#define SWEEP_MESHER_3_CAP_3_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <CGAL/number_utils.h>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Volumes
/// A cap of a sweep volume, a trimmed parametric surface (Section 2, Fig. 2a): the surface and
/// its boundary loops of nodes in (u,v), loop 0 the outer boundary, the others the holes, which
/// run the other way round. The loops' nodes are the cap mesh's boundary nodes.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
template <class Kernel, class Surface>
struct Cap_3 {
  using Point_2 = typename Kernel::Point_2;  ///< a point in (u,v)
  Surface surface;  ///< the surface phi(u,v)
  std::vector<std::vector<Point_2>> loops;  ///< loops[0]: outer boundary; then the holes
};

/// \ingroup PkgSweepMesher3Volumes
/// Twice the signed area of the closed polygon `loop` (shoelace formula): positive when it runs
/// counter-clockwise. Exact for an exact FT.
template <class Kernel>
typename Kernel::FT twice_signed_area(const std::vector<typename Kernel::Point_2>& loop) {
  using FT = typename Kernel::FT;
  FT sum(0);
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) {
    const auto& p = loop[i];
    const auto& q = loop[(i + 1) % n];
    sum = sum + (p.x() * q.y() - q.x() * p.y());
  }
  return sum;
}

/// \ingroup PkgSweepMesher3Volumes
/// Checks every property the projection of Section 2 relies on: the same number of loops, the
/// same node count per loop, at least three nodes, finite co-ordinates, no loop that encloses
/// no area, the same orientation of corresponding loops, and holes that run against the outer
/// loop. The outer loop may run either way in (u,v). Exact for an exact FT.
/// \throws Sweep_error (`Error_code::loop_mismatch`) naming the offending loop and cap.
template <class Kernel>
void check_loop_correspondence(const std::vector<std::vector<typename Kernel::Point_2>>& source,
                               const std::vector<std::vector<typename Kernel::Point_2>>& target)
{
  const auto fail = [](const std::string& m) { throw Sweep_error(Error_code::loop_mismatch, m); };
  if (source.empty()) fail("the source cap has no boundary loop");
  if (source.size() != target.size())
    fail("the source cap has " + std::to_string(source.size()) + " boundary loops, the target cap " +
         std::to_string(target.size()));
  for (std::size_t l = 0; l < source.size(); ++l) {
    const std::string name = l == 0 ? "outer loop" : "hole loop " + std::to_string(l);
    if (source[l].size() != target[l].size())
      fail(name + ": the source has " + std::to_string(source[l].size()) + " nodes, the target " +
           std::to_string(target[l].size()));
    if (source[l].size() < 3) fail(name + " has fewer than 3 nodes");
    for (const auto* loops : {&source, &target})
      for (const auto& p : (*loops)[l])
        if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
          fail(name + " of the " + (loops == &source ? "source" : "target") +
               " cap has a NaN or infinite co-ordinate");
    const auto s = CGAL::sign(twice_signed_area<Kernel>(source[l]));
    const auto t = CGAL::sign(twice_signed_area<Kernel>(target[l]));
    if (s == CGAL::ZERO || t == CGAL::ZERO)
      fail(name + " of the " + std::string(s == CGAL::ZERO ? "source" : "target") +
           " cap encloses no area in (u,v)");
    if (s != t)
      fail(name + ": the source and target loops run in opposite directions in (u,v); reverse "
                  "one of them, keeping its first node first");
    const auto outer = CGAL::sign(twice_signed_area<Kernel>(source[0]));
    if (l > 0 && s == outer)
      fail(name + " runs in the same direction as the outer loop; holes run the other way");
  }
}

} // namespace Sweep_mesher_3

#endif
