// SPDX-License-Identifier: GPL-3.0-or-later
// Must not compile: a traits class that lacks Orientation_3, given to quality_report.
#include <Sweep_mesher_3/quality.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Traits_without_orientation_3 {
  using FT = K::FT;
  using Point_2 = K::Point_2;
  using Point_3 = K::Point_3;
  using Vector_2 = K::Vector_2;
  using Vector_3 = K::Vector_3;
  using Orientation_2 = K::Orientation_2;
  Orientation_2 orientation_2_object() const { return {}; }
};

int main() {
  Sweep_mesher_3::Hex_mesh<K::Point_3> mesh;
  Sweep_mesher_3::quality_report<Traits_without_orientation_3>(mesh);
}
