// SPDX-License-Identifier: GPL-3.0-or-later
// Which boundary loop of a face is its outer one: the loop whose vector area points most along
// the face's direction (the holes' point against it when the loops nest seen along it), or the
// longest one when the face has no direction (a tube, whose loops' areas cancel). The triangle
// caps' surface and the triangle solids' faces choose alike.
#ifndef SWEEP_MESHER_3_INTERNAL_LOOP_AREA_H
#define SWEEP_MESHER_3_INTERNAL_LOOP_AREA_H

#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

// The component along `direction` of the vector area of the closed polygon `loop`: positive
// when it turns counter-clockwise seen from the tip of `direction`.
template <class Point>
double vector_area_along(const std::vector<Point>& loop, const std::array<double, 3>& direction) {
  double along = 0;
  const Point& o = loop.front();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto a = CGAL::cross_product(loop[i] - o, loop[(i + 1) % loop.size()] - o);
    along += CGAL::to_double(a.x()) * direction[0] + CGAL::to_double(a.y()) * direction[1] +
             CGAL::to_double(a.z()) * direction[2];
  }
  return along / 2;
}

// The index of the outer loop of `loops` (each a closed polygon, in the face's direction of
// travel): by vector area along `direction`, or by length when `direction` is null.
template <class Point>
std::size_t outer_loop(const std::vector<std::vector<Point>>& loops, const std::array<double, 3>* direction) {
  std::size_t outer = 0;
  double best = -HUGE_VAL;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    double score = 0;
    if (direction != nullptr) {
      score = vector_area_along(loops[l], *direction);
    } else {
      for (std::size_t i = 0; i < loops[l].size(); ++i)
        score += std::sqrt(CGAL::to_double((loops[l][(i + 1) % loops[l].size()] - loops[l][i]).squared_length()));
    }
    if (score > best) {
      best = score;
      outer = l;
    }
  }
  return outer;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
