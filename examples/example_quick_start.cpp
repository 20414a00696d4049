// SPDX-License-Identifier: GPL-3.0-or-later
// The README's library example, word for word (test readme_example_is_compiled checks it).
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/sweep.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <cmath>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace SM = Sweep_mesher_3;
using P2 = SM::Path_kernel::Point_2;
using P3 = SM::Path_kernel::Point_3;

int main() {
  // A 2 x 1 rectangle (units are the user's) swept along z by 5 and twisted by 90 degrees.
  SM::Profile_sweep_3 bar;
  bar.path = SM::Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 5));
  bar.source = SM::Profile(SM::Profile_loop::polygon({P2(-1, -0.5), P2(1, -0.5), P2(1, 0.5), P2(-1, 0.5)}, SM::Node_distribution{}));
  bar.twist = SM::linear_law(0, std::acos(0.0));  // radians
  bar.element_size = 0.1;
  bar.even_loops = true;
  bar.levels = SM::Level_distribution::uniform(50);
  const SM::Sweep_volume_3<K> volume = SM::make_sweep_volume<K>(bar);

  // Step 1: a quad mesh of the source cap; steps 2-5: the sweep, with its quality report.
  const auto cap = SM::mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, 0.1);
  const auto result = SM::sweep<K>(volume, cap, SM::parameters::edge_nodes(SM::Edge_nodes::follow));
  std::cout << SM::to_text(result.report) << SM::to_text(result.boundary);
  SM::write_hex_mesh("bar.vtu", result.mesh);  // named boundary groups go beside it, bar_boundary.vtu
  return result.report.inverted == 0 ? 0 : 1;
}
