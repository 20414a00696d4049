// SPDX-License-Identifier: GPL-3.0-or-later
// Must not compile: an integer where parameters::method() takes a Sweep_method.
#include <Sweep_mesher_3/sweep.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main() {
  Sweep_mesher_3::Sweep_volume_3<K> volume;
  Sweep_mesher_3::Quad_mesh<K> source;
  Sweep_mesher_3::sweep<K>(volume, source, Sweep_mesher_3::parameters::method(1));
}
