// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh on a solid given as a closed triangle mesh (OFF, STL, PLY, OBJ): cut into faces
// at its sharp edges and swept like a CAD solid, with the CAD report and one group per face.
#include "input.h"

#include <Sweep_mesher_3/mesh_triangle_solid.h>

#include <nlohmann/json.hpp>

#include <chrono>

namespace Sweep_mesher_3 {
namespace tool {

Meshed mesh_triangle_solid_input(const Options& o, const Progress& progress) {
  if (o.caps() || !o.case_file.empty() || !o.cad_file.empty() || !o.source_mesh.empty() || !o.path.empty())
    usage_error("a triangle-mesh solid goes alone: no case, case file, CAD file, caps, --source-mesh or --path with it");
  if (o.edge_nodes_given || o.layer_fit || o.method != Sweep_method::corrected)
    usage_error("--edge-nodes, --layer-fit and --method do not apply to a triangle-mesh solid: its edges' nodes come from "
                "its feature curves and its volume uses the corrected method");
  const auto start = std::chrono::steady_clock::now();
  progress("triangle-mesh solid", 0);
  Triangle_solid_options options;
  options.element_size = o.element_size;
  options.layers = o.layers;
  if (o.feature_angle) options.feature_angle = *o.feature_angle;
  options.source_face = o.source_face;
  options.target_face = o.target_face;
  options.threads = o.threads;
  const Triangle_solid_mesh surface = read_triangle_solid(o.solid_file);  // its errors name the file already
  Cad_mesh_result solid;
  try {
    solid = mesh_triangle_mesh_solid(surface, options);
  } catch (const Sweep_error& e) {
    throw Sweep_error(e.code(), "'" + o.solid_file + "': " + e.what());
  }
  solid.format = internal::lower_extension(o.solid_file);
  Meshed result;
  result.name = o.solid_file;
  std::string about = to_text(solid);
  if (!about.empty() && about.back() == '\n') about.pop_back();
  result.about = about;
  result.mesh = std::move(solid.mesh);
  result.report = std::move(solid.quality);
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.boundary = std::move(solid.boundary);
  result.details = nlohmann::json::parse(to_json(solid)).at("solids").dump();
  return result;
}

} // namespace tool
} // namespace Sweep_mesher_3
