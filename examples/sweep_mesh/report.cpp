// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's JSON and text reports (report.h).
#include "report.h"

#include <Sweep_mesher_3/internal/atomic_file.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace Sweep_mesher_3 {
namespace tool {

void write_json_report(const std::string& path, const Meshed& meshed, Sweep_method method, bool passes_quality_gate,
                       const std::string& not_written) {
  const auto& s = meshed.statistics;
  auto json = nlohmann::json::parse(to_json(meshed.report));
  json["case"] = meshed.name;
  json["boundary_faces"] = meshed.boundary.faces;
  json["boundary_intersections"] = meshed.boundary.intersecting_pairs;
  json["intersecting_boundary_faces"] = nlohmann::json::array();
  for (const auto& [a, b] : meshed.boundary.intersections)
    json["intersecting_boundary_faces"].push_back({{{"hex", a.hex}, {"face", int(a.face)}}, {{"hex", b.hex}, {"face", int(b.face)}}});
  json["boundary_groups"] = nlohmann::json::array();
  for (const auto& group : meshed.boundary_groups())
    json["boundary_groups"].push_back({{"name", group.name}, {"faces", group.faces.size()}});
  if (!meshed.details.empty()) json["solids"] = nlohmann::json::parse(meshed.details);
  json["paper_hexes"] = meshed.paper_hexes;
  json["folded_side_quads"] = s.folded_side_quads;
  json["min_side_quad_scaled_jacobian"] = s.min_side_quad_scaled_jacobian;
  json["normal_constrained_fits"] = s.normal_constrained_fits;
  json["max_side_deviation"] = s.max_side_deviation;
  json["max_cap_deviation"] = s.max_cap_deviation;
  json["side_deviation_per_layer"] = s.side_deviation;
  json["layer_turn_degrees"] = s.layer_turn_degrees;
  json["closed"] = s.closed;
  if (std::isfinite(meshed.mesh_volume)) json["mesh_volume"] = meshed.mesh_volume;
  if (std::isfinite(meshed.exact_volume)) {
    json["exact_volume"] = meshed.exact_volume;
    if (std::isfinite(meshed.mesh_volume)) json["volume_error"] = (meshed.mesh_volume - meshed.exact_volume) / meshed.exact_volume;
  }
  json["passes_quality_gate"] = passes_quality_gate;
  json["mesh_written"] = not_written.empty();
  if (!not_written.empty()) json["mesh_not_written_because"] = not_written;
  json["method"] = method == Sweep_method::paper ? "paper" : "corrected";
  json["order"] = meshed.quadratic ? 2 : 1;
  json["streamed"] = meshed.streamed.has_value();
  if (meshed.streamed) json["levels_in_memory"] = meshed.streamed->levels_in_memory;
  json["nodes_per_hex"] = meshed.quadratic ? meshed.quadratic->nodes_per_hex : 8;
  if (meshed.quadratic) json["refined_linear_hexes"] = meshed.mesh.hexes.size();
  json["folded_target_quads"] = s.folded_target_quads;
  // The published method smooths nothing: no smoothing fields.
  if (method == Sweep_method::corrected) {
    json["folded_target_quads_before_smoothing"] = s.folded_target_quads_before;
    json["smoothed_target_cap"] = s.smoothed_target_cap;
    json["smoothed_hexes"] = s.smoothed_hexes;
    if (s.smoothed_hexes) {
      json["inverted_before_smoothing"] = s.inverted_before_smoothing;
      json["min_scaled_jacobian_before_smoothing"] = s.min_scaled_jacobian_before_smoothing;
      json["smoothing_kept_iterate"] = s.smoothing_kept_iterate;
    }
  }
  internal::write_file_atomically(path, [&](internal::Atomic_file& file) { file.write(json.dump(2) + "\n"); });
}

void print_report(std::ostream& out, const Meshed& meshed, bool verbose) {
  const auto& s = meshed.statistics;
  out << "case " << meshed.name << ": " << meshed.about << "\n";
  if (meshed.quadratic)
    out << "quadratic " << meshed.quadratic->nodes_per_hex << "-node hexahedra from a refined sweep of "
        << meshed.mesh.hexes.size() << " linear ones; scaled Jacobian and inversion sampled at the corners and "
        << "the 2x2x2 and 3x3x3 Gauss points\n";
  out << to_text(meshed.report) << to_text(meshed.boundary) << "linking sides: " << s.folded_side_quads << " quads folded in their (s,t)";
  if (std::isfinite(s.min_side_quad_scaled_jacobian))
    out << ", worst quad scaled Jacobian in space " << s.min_side_quad_scaled_jacobian;
  out << "\n";
  if (s.closed) out << "closed sweep: one ring, its last layer ends on the first level (no cap groups)\n";
  if (std::isfinite(meshed.mesh_volume) && std::isfinite(meshed.exact_volume))
    out << "volume: " << meshed.mesh_volume << " against the description's " << meshed.exact_volume << " ("
        << 100 * (meshed.mesh_volume - meshed.exact_volume) / meshed.exact_volume << "%)\n";
  if (std::isfinite(s.max_side_deviation)) {
    out << "fidelity: linking-side faces within " << s.max_side_deviation << " of their size of the true sides";
    if (std::isfinite(s.max_cap_deviation)) out << ", cap faces within " << s.max_cap_deviation << " of the caps";
    if (!s.layer_turn_degrees.empty()) out << ", a layer turns by up to " << s.max_layer_turn_degrees() << " degrees";
    out << "\n";
  }
  if (s.folded_target_quads_before > 0 || s.smoothed_target_cap)
    out << "target cap: " << s.folded_target_quads_before << " folded quads from the affine map"
        << (s.smoothed_target_cap ? ", " + std::to_string(s.folded_target_quads) + " after smoothing" : "") << "\n";
  if (s.smoothed_hexes) {
    out << "hex smoothing: " << s.inverted_before_smoothing << " inverted before, " << meshed.report.inverted
        << " after; min scaled Jacobian " << s.min_scaled_jacobian_before_smoothing << " before, "
        << meshed.report.min_scaled_jacobian << " after";
    if (s.smoothing_kept_iterate == 0) out << " (smoothing made it no better: the unsmoothed mesh is kept)";
    out << "\n";
  }
  if (meshed.streamed)
    out << "streamed: written level by level, " << meshed.streamed->levels_in_memory << " levels in memory at a time\n";
  if (meshed.paper_hexes > 0) out << "paper: " << meshed.paper_hexes << " hexes\n";
  if (verbose) {
    out << "steps (s): source cap " << meshed.seconds_cap << ", target cap " << s.seconds_target << ", linking sides "
        << s.seconds_sides << ", layers " << s.seconds_layers << ", hexahedra " << s.seconds_hexes << ", quality "
        << s.seconds_quality << "\n"
        << "level maps by the normal-constrained fit: " << s.normal_constrained_fits << "\n";
    for (const auto& l : meshed.report.layers)
      out << "layer " << l.layer << ": " << l.hexes << " hexes, scaled Jacobian min " << l.min_scaled_jacobian
          << ", mean " << l.mean_scaled_jacobian << "\n";
  }
}

} // namespace tool
} // namespace Sweep_mesher_3
