// SPDX-License-Identifier: GPL-3.0-or-later
// Step 1 for a described case: the source cap's quad mesh, structured by transfinite
// interpolation when the cap has four logical sides, unstructured otherwise.
#ifndef SWEEP_MESHER_3_MESH_SOURCE_CAP_H
#define SWEEP_MESHER_3_MESH_SOURCE_CAP_H

#include <Sweep_mesher_3/Builtin_cases.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>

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
  return mesh_cap_unstructured<Kernel>(source.surface, source.loops, c.element_size);
}

} // namespace Sweep_mesher_3

#endif
