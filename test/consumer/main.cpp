// SPDX-License-Identifier: GPL-3.0-or-later
// Fits the 2D least-squares map of a unit square onto a doubled one: exits 0 when the centre
// goes to the centre, as a user's program linked against the installed package would.
#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

int main() {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using P = K::Point_2;
  const std::vector<P> source{P(0, 0), P(1, 0), P(1, 1), P(0, 1)};
  const std::vector<P> target{P(0, 0), P(2, 0), P(2, 2), P(0, 2)};
  const auto map = Sweep_mesher_3::fit_affine_map_2<K>(source, target);
  return map(P(0.5, 0.5)) == P(1, 1) ? 0 : 1;
}
