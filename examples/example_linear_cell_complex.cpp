// SPDX-License-Identifier: GPL-3.0-or-later
// The hexahedral mesh of a built-in case as a CGAL Linear_cell_complex: one 3-cell per hex,
// shared vertices, every interior face 3-sewn.
#include <Sweep_mesher_3/Linear_cell_complex_builder.h>
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <iostream>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main() {
  const auto c = SM::builtin_case<K>("twisted_block");
  const auto result = SM::sweep<K>(c.volume, SM::mesh_source_cap(c));
  SM::Hex_linear_cell_complex<K> lcc;
  SM::build_linear_cell_complex(result.mesh, lcc);
  std::cout << lcc.template one_dart_per_cell<3>().size() << " volumes, " << lcc.number_of_vertex_attributes()
            << " vertices, valid: " << std::boolalpha << lcc.is_valid() << "\n";
  return lcc.is_valid() && lcc.template one_dart_per_cell<3>().size() == result.mesh.hexes.size() ? 0 : 1;
}
