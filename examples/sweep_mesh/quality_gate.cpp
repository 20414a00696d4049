// SPDX-License-Identifier: GPL-3.0-or-later
// The quality gate (quality_gate.h).
#include "quality_gate.h"

#include <Sweep_mesher_3/quadratic_quality.h>

#include <algorithm>
#include <cmath>

namespace Sweep_mesher_3 {
namespace tool {

const std::vector<double>& scaled_jacobians_of(const Meshed& meshed, const Gate_result& gate) {
  return meshed.streamed ? meshed.streamed->scaled_jacobian : gate.scaled_jacobian;
}

Gate_result quality_gate(const Meshed& meshed, double min_scaled_jacobian, double max_deviation) {
  const auto& mesh = meshed.mesh;
  Gate_result gate;
  if (!meshed.streamed)
    gate.scaled_jacobian = meshed.quadratic ? quadratic_scaled_jacobians(*meshed.quadratic) : scaled_jacobians(mesh);
  const std::vector<double>& scaled_jacobian = scaled_jacobians_of(meshed, gate);
  std::vector<bool> fails(scaled_jacobian.size(), false);
  for (std::size_t h : meshed.report.inverted_hexes) fails[h] = true;
  for (std::size_t h = 0; h < fails.size(); ++h)
    if (scaled_jacobian[h] <= min_scaled_jacobian) fails[h] = true;
  for (std::size_t h = 0; h < fails.size(); ++h)
    if (fails[h]) gate.failing.push_back(h);
  // A volume that overlaps itself may consist of valid hexes only: its boundary shows it.
  // A mesh of valid hexes may still miss the volume: faces far from the true sides.
  gate.strays = meshed.statistics.max_side_deviation > max_deviation;
  gate.cap_strays = meshed.statistics.max_cap_deviation > max_deviation;
  gate.passes = gate.failing.empty() && meshed.report.inverted == 0 && meshed.boundary.intersecting_pairs == 0 &&
                !gate.strays && !gate.cap_strays;
  return gate;
}

void print_gate_failure(std::ostream& out, const Meshed& meshed, const Gate_result& gate, double min_scaled_jacobian,
                        double max_deviation) {
  const auto& failing = gate.failing;
  if (!failing.empty()) {
    out << "sweep_mesh: " << failing.size() << " hexahedra fail the quality gate (scaled Jacobian <= "
        << min_scaled_jacobian << " or inverted):";
    for (std::size_t i = 0; i < std::min<std::size_t>(failing.size(), 10); ++i)
      out << " #" << failing[i] << " (layer " << meshed.layer_of(failing[i]) << ", "
          << scaled_jacobians_of(meshed, gate)[failing[i]] << ")";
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
  if (gate.strays) {
    const auto& s = meshed.statistics;
    const auto& deviation = s.side_deviation;
    out << "sweep_mesh: linking-side faces";
    if (!deviation.empty())
      out << " of layer " << std::max_element(deviation.begin(), deviation.end()) - deviation.begin();
    out << " lie " << s.max_side_deviation << " times their size from the true side surface (--max-deviation "
        << max_deviation << "): the mesh misses the volume.";
    if (!deviation.empty()) {
      // A chord's distance from its arc falls with the square of its length.
      const double estimate = std::ceil(double(deviation.size()) * std::sqrt(s.max_side_deviation / max_deviation));
      out << " When the turn or bend along the sweep causes it (a layer turns by up to " << s.max_layer_turn_degrees()
          << " degrees), about " << estimate << " layers would do; when the loops' curvature, a finer element size.";
    }
    out << "\n";
  }
  if (gate.cap_strays)
    out << "sweep_mesh: cap faces lie " << meshed.statistics.max_cap_deviation
        << " times their size from the true cap surface (--max-deviation " << max_deviation
        << "): the mesh misses the volume; a finer element size on the cap would follow it.\n";
}

} // namespace tool
} // namespace Sweep_mesher_3
