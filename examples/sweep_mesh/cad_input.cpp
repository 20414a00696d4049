// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh on a CAD file (STEP or BREP): its solids swept with the faces the detection
// chooses (or the options name), in one conforming mesh grouped by B-rep face.
#include "input.h"

#include <Sweep_mesher_3/CAD/mesh_cad_file.h>

#include <nlohmann/json.hpp>

#include <chrono>

namespace Sweep_mesher_3 {
namespace tool {

Meshed mesh_cad_input(const Options& o, const Progress& progress) {
  if (o.caps() || !o.case_file.empty() || !o.source_mesh.empty() || !o.path.empty())
    usage_error("a CAD file goes alone: no case, case file, caps, --source-mesh or --path with it");
  if (o.edge_nodes_given || o.layer_fit || o.method != Sweep_method::corrected)
    usage_error("--edge-nodes, --layer-fit and --method do not apply to a CAD file: its edges' nodes come from the "
                "B-rep and its volumes use the corrected method");
  if (o.order == 2) usage_error("--order 2 does not apply to a CAD file yet: quadratic hexes are swept from a case's volume");
  const auto start = std::chrono::steady_clock::now();
  progress("CAD solids", 0);
  Cad_mesh_options options;
  options.element_size = o.element_size;
  options.layers = o.layers;
  options.solid = o.solid;
  options.source_face = o.source_face;
  options.target_face = o.target_face;
  options.skip_unsweepable = o.skip_unsweepable;
  options.threads = o.threads;
  Cad_mesh_result cad = mesh_cad_file(o.cad_file, options);
  if (cad.mesh.hexes.empty())
    throw Sweep_error(Error_code::not_sweepable, "'" + o.cad_file + "': no solid could be meshed:\n" + to_text(cad));
  Meshed result;
  result.name = o.cad_file;
  std::string about = to_text(cad);
  if (!about.empty() && about.back() == '\n') about.pop_back();
  result.about = about;
  result.mesh = std::move(cad.mesh);
  result.report = std::move(cad.quality);
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.boundary = std::move(cad.boundary);
  result.details = nlohmann::json::parse(to_json(cad)).at("solids").dump();
  return result;
}

} // namespace tool
} // namespace Sweep_mesher_3
