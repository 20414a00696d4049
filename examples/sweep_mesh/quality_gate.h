// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's quality gate: a mesh passes when no hex is inverted (by exact predicates) or at
// or below the scaled-Jacobian bound, its boundary does not intersect itself, and its
// linking-side faces stay within a fraction of their size of the true side surfaces.
#ifndef SWEEP_MESH_QUALITY_GATE_H
#define SWEEP_MESH_QUALITY_GATE_H

#include "input.h"

#include <ostream>
#include <vector>

namespace Sweep_mesher_3 {
namespace tool {

struct Gate_result {
  std::vector<double> scaled_jacobian;  // per hex, also written with the mesh; a streamed mesh has its own
  std::vector<std::size_t> failing;     // the hexes that fail, in order
  bool strays = false;                  // a linking-side face beyond the deviation bound
  bool cap_strays = false;              // a cap face beyond the deviation bound
  bool passes = false;
};

Gate_result quality_gate(const Meshed& meshed, double min_scaled_jacobian, double max_deviation);

// The scaled Jacobian per hex of what is written: the gate's, or the streamed mesh's.
const std::vector<double>& scaled_jacobians_of(const Meshed& meshed, const Gate_result& gate);

// Names what failed: the first failing hexes with their layer and scaled Jacobian, and the
// boundary faces that cross, the layer whose side faces stray farthest.
void print_gate_failure(std::ostream& out, const Meshed& meshed, const Gate_result& gate, double min_scaled_jacobian,
                        double max_deviation);

} // namespace tool
} // namespace Sweep_mesher_3

#endif
