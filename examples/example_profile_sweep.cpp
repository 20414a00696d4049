// SPDX-License-Identifier: GPL-3.0-or-later
// A user's own profile sweep: a 40 x 20 rectangular duct with a round hole, bent through a
// quarter circle and twisted by 30 degrees, meshed with unstructured caps and written as .vtu.
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <cmath>
#include <iostream>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = SM::Path_kernel::Point_2;
using P3 = SM::Path_kernel::Point_3;
using V3 = SM::Path_kernel::Vector_3;

int main() {
  const double pi = std::acos(-1.0);
  SM::Profile_sweep_3 duct;
  // A quarter circle of radius 100 about the y axis, from (100, 0, 0) towards +z.
  duct.path = SM::Sweep_path::arc(P3(0, 0, 0), P3(100, 0, 0), V3(0, -1, 0), pi / 2);
  duct.initial_normal = V3(1, 0, 0);
  const auto outer = SM::Profile_loop::polygon({P2(-20, -10), P2(20, -10), P2(20, 10), P2(-20, 10)}, SM::Node_distribution{});
  const SM::Profile_loop hole({SM::Profile_piece::circle(P2(0, 0), 5)});
  duct.source = SM::Profile(outer, {hole});
  duct.twist = SM::linear_law(0, pi / 6);
  duct.element_size = 2.5;  // node counts of the loops, by arc length
  duct.even_loops = true;   // the unstructured cap mesher splits every coarse element
  duct.levels = SM::Level_distribution::uniform(40);

  const auto volume = SM::make_sweep_volume<K>(duct);
  const auto cap = SM::mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, 2.5);
  const auto result = SM::sweep<K>(volume, cap);
  std::cout << SM::to_text(result.report);
  SM::write_hex_mesh("duct.vtu", result.mesh, {{"scaled_jacobian", SM::scaled_jacobians(result.mesh)}});
  return result.report.inverted == 0 ? 0 : 1;
}
