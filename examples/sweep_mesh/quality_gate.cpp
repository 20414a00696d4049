// SPDX-License-Identifier: GPL-3.0-or-later
// The quality gate (quality_gate.h).
#include "quality_gate.h"

#include <Sweep_mesher_3/quadratic_quality.h>

#include <algorithm>

namespace Sweep_mesher_3 {
namespace tool {

Gate_result quality_gate(const Meshed& meshed, double min_scaled_jacobian) {
  const auto& mesh = meshed.mesh;
  Gate_result gate;
  gate.scaled_jacobian = meshed.quadratic ? quadratic_scaled_jacobians(*meshed.quadratic) : scaled_jacobians(mesh);
  std::vector<bool> fails(gate.scaled_jacobian.size(), false);
  for (std::size_t h : meshed.report.inverted_hexes) fails[h] = true;
  for (std::size_t h = 0; h < fails.size(); ++h)
    if (gate.scaled_jacobian[h] <= min_scaled_jacobian) fails[h] = true;
  for (std::size_t h = 0; h < fails.size(); ++h)
    if (fails[h]) gate.failing.push_back(h);
  // A volume that overlaps itself may consist of valid hexes only: its boundary shows it.
  gate.passes = gate.failing.empty() && meshed.report.inverted == 0 && meshed.boundary.intersecting_pairs == 0;
  return gate;
}

void print_gate_failure(std::ostream& out, const Meshed& meshed, const Gate_result& gate, double min_scaled_jacobian) {
  const auto& failing = gate.failing;
  if (!failing.empty()) {
    out << "sweep_mesh: " << failing.size() << " hexahedra fail the quality gate (scaled Jacobian <= "
        << min_scaled_jacobian << " or inverted):";
    for (std::size_t i = 0; i < std::min<std::size_t>(failing.size(), 10); ++i)
      out << " #" << failing[i] << " (layer " << meshed.hex_layer()[failing[i]] << ", "
          << gate.scaled_jacobian[failing[i]] << ")";
    out << (failing.size() > 10 ? " ..." : "") << "\n";
  }
  const auto& boundary = meshed.boundary;
  if (boundary.intersecting_pairs > 0) {
    out << "sweep_mesh: the mesh's boundary intersects itself (" << boundary.intersecting_pairs
        << " pairs of boundary faces cross), so the volume overlaps itself: a path that comes back on itself, "
           "or a cap or side surface that folds. Pairs (hex, hex):";
    const auto& pairs = boundary.intersections;
    for (std::size_t i = 0; i < std::min<std::size_t>(pairs.size(), 5); ++i)
      out << " (#" << pairs[i].first.hex << ", #" << pairs[i].second.hex << ")";
    out << (boundary.intersecting_pairs > 5 ? " ..." : "") << "\n";
  }
}

} // namespace tool
} // namespace Sweep_mesher_3
