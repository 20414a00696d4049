// SPDX-License-Identifier: GPL-3.0-or-later
// The one rule for a folded quadrilateral in a parameter plane, used by the sweep (the target
// cap in (u,v)), the cap smoother and the linking sides (in (s,t)): a quad is folded when one
// of its corners does not turn the way the mesh does. The way the mesh turns is that of its
// boundary loops (the sign of its total signed area), so clockwise (u,v) meshes count alike.
#ifndef SWEEP_MESHER_3_INTERNAL_FOLDED_QUADS_H
#define SWEEP_MESHER_3_INTERNAL_FOLDED_QUADS_H

#include <CGAL/enum.h>
#include <array>

namespace Sweep_mesher_3 {
namespace internal {

// `orientation(a, b, c)`: a CGAL::Orientation of three points of the plane; `expected`:
// CGAL::LEFT_TURN or CGAL::RIGHT_TURN, how the mesh turns.
template <class Point, class Orientation_2>
bool is_folded_quad(const std::array<Point, 4>& q, CGAL::Orientation expected, const Orientation_2& orientation) {
  for (int k = 0; k < 4; ++k)
    if (orientation(q[(k + 3) % 4], q[k], q[(k + 1) % 4]) != expected) return true;
  return false;
}

// The orientation of doubles in the plane, for the smoothers' working copies.
struct Double_orientation_2 {
  template <class Vec>
  CGAL::Orientation operator()(const Vec& a, const Vec& b, const Vec& c) const {
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return area > 0 ? CGAL::LEFT_TURN : (area < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
  }
};

} // namespace internal
} // namespace Sweep_mesher_3

#endif
