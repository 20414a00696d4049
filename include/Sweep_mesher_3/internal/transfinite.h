// SPDX-License-Identifier: GPL-3.0-or-later
// Transfinite interpolation (Coons patch) of four discretized sides, with the blending
// parameters of node (i, j) taken where the line joining bottom node i to top node i crosses
// the line joining left node j to right node j (in fractions along the sides). This reproduces
// the sides exactly and carries a graded boundary into the interior.
#ifndef SWEEP_MESHER_3_INTERNAL_TRANSFINITE_H
#define SWEEP_MESHER_3_INTERNAL_TRANSFINITE_H

#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

// The blending parameters (xi, eta) of node (i, j) from the side fractions: b, t in [0,1]
// along the bottom and top at column i, l, r along the left and right at row j.
template <class FT>
void transfinite_parameters(const FT& b, const FT& t, const FT& l, const FT& r, FT& xi, FT& eta) {
  // xi = b + eta (t - b), eta = l + xi (r - l).
  const FT ds = t - b, dt = r - l;
  xi = (b + l * ds) / (FT(1) - ds * dt);
  eta = l + xi * dt;
}

// Coons patch value at node (i, j) of a grid whose sides are bottom[i], top[i], left[j],
// right[j] (bottom[0] == left[0], bottom.back() == right[0], top[0] == left.back(), ...).
template <class FT, class Point>
Point coons_point(const std::vector<Point>& bottom, const std::vector<Point>& top,
                  const std::vector<Point>& left, const std::vector<Point>& right,
                  std::size_t i, std::size_t j, const FT& xi, const FT& eta) {
  const Point& p00 = bottom.front();
  const Point& p10 = bottom.back();
  const Point& p01 = top.front();
  const Point& p11 = top.back();
  const FT a = FT(1) - xi, c = FT(1) - eta;
  const FT w00 = a * c, w10 = xi * c, w01 = a * eta, w11 = xi * eta;
  // Each co-ordinate: side blend minus the bilinear corner term.
  auto coordinate = [&](auto get) -> FT {
    const FT sides = c * get(bottom[i]) + eta * get(top[i]) + a * get(left[j]) + xi * get(right[j]);
    const FT corners = w00 * get(p00) + w10 * get(p10) + w01 * get(p01) + w11 * get(p11);
    return sides - corners;
  };
  return Point(coordinate([](const Point& p) -> FT { return p.x(); }),
               coordinate([](const Point& p) -> FT { return p.y(); }));
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
