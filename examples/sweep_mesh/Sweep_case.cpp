// SPDX-License-Identifier: GPL-3.0-or-later
// Step 1 for a case, compiled once for the kernels the tool and its tests use.
#include "Sweep_case.h"

#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace Sweep_mesher_3 {

template <class Kernel>
Quad_mesh<Kernel> mesh_source_cap(const Sweep_case<Kernel>& c) {
  const auto& source = c.volume.source;
  if (c.structured_cap) {
    if (source.loops.size() != 1)
      throw Sweep_error(Error_code::invalid_argument,
                        "case " + c.name + ": a structured cap cannot have holes");
    return mesh_cap_structured<Kernel>(source.surface, source.loops[0], c.cap_corners);
  }
  // The target's loops too: a source corner where the target is straight gets two quads.
  return mesh_cap_unstructured<Kernel>(source.surface, source.loops, c.element_size, c.volume.target.loops);
}

template Quad_mesh<CGAL::Epick> mesh_source_cap(const Sweep_case<CGAL::Epick>&);
template Quad_mesh<CGAL::Epeck> mesh_source_cap(const Sweep_case<CGAL::Epeck>&);

} // namespace Sweep_mesher_3
