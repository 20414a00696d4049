// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and meshing what sweep_mesh's options describe (input.h).
#include "input.h"

#include "Builtin_cases.h"
#include "Case_file_parser.h"
#include "read_assembly_file.h"
#include "read_case_file.h"

#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/IO/read_source_mesh.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

namespace Sweep_mesher_3 {
namespace tool {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<Path_kernel::Point_3> read_path(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': " + std::strerror(errno));
  std::vector<Path_kernel::Point_3> points;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream words(line);
    double x, y, z;
    std::string rest;
    if (!(words >> x >> y >> z) || (words >> rest) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Sweep_error(Error_code::parse_error, "'" + path + "', line " + std::to_string(number) +
                                                     ": expected three finite numbers \"x y z\"");
    points.emplace_back(x, y, z);
  }
  if (points.size() < 2) throw Sweep_error(Error_code::parse_error, "'" + path + "': a path needs at least 2 points");
  return points;
}

// The single volume to mesh and its source cap mesh: between two caps, from the case file
// already read (`file`), or built in.
std::pair<Sweep_case<Kernel>, Quad_mesh<Kernel>> load_case(const Options& o, const std::optional<nlohmann::json>& file) {
  const bool caps = o.caps();
  if (caps && !o.case_file.empty()) usage_error("give either a case file or --source-cap/--target-cap, not both");
  if (!caps && (o.layers > 0 || !o.path.empty() || o.element_size > 0))
    usage_error("--layers, --path and --element-size go with --source-cap and --target-cap");
  if (caps) {
    if (o.source_cap.empty() || o.target_cap.empty() || o.layers == 0)
      usage_error("a volume between two caps needs --source-cap, --target-cap and --layers");
    const std::vector<Path_kernel::Point_3> path = o.path.empty() ? std::vector<Path_kernel::Point_3>() : read_path(o.path);
    const Triangle_mesh_surface_3<Kernel> source_surface(read_triangle_mesh<Kernel>(o.source_cap));
    const Triangle_mesh_surface_3<Kernel> target_surface(read_triangle_mesh<Kernel>(o.target_cap));
    // Without a size, the source cap's own mean boundary edge.
    const double element_size =
        o.element_size > 0 ? o.element_size : source_surface.loop_length(0) / double(source_surface.loop_vertices(0).size());
    auto v = make_cap_to_cap_volume<Kernel>(source_surface, target_surface, o.layers,
                                            parameters::element_size(element_size).path(path));
    Sweep_case<Kernel> c{"cap_to_cap", v.note, v.volume};
    c.element_size = v.element_size;
    auto mesh = o.source_mesh.empty() ? mesh_source_cap(v) : read_source_mesh<Kernel>(o.source_mesh, c.volume);
    return {std::move(c), std::move(mesh)};
  }
  auto c = file ? parse_case<Kernel>(*file, o.case_file) : builtin_case<Kernel>(o.case_name);
  auto mesh = o.source_mesh.empty() ? mesh_source_cap(c) : read_source_mesh<Kernel>(o.source_mesh, c.volume);
  return {std::move(c), std::move(mesh)};
}

} // namespace

Meshed mesh_input(const Options& o, const Progress& progress) {
  if (!o.solid_file.empty()) return mesh_triangle_solid_input(o, progress);
  if (!o.cad_file.empty()) {
#ifdef SWEEP_MESH_WITH_CAD
    return mesh_cad_input(o, progress);
#else
    usage_error("this sweep_mesh was built without the CAD component (Debian: libocct-*-dev and libtbb-dev): it "
                "cannot read '" + o.cad_file + "'");
#endif
  }
  Meshed result;
  const auto step_parameters = [&](Edge_nodes edge_nodes) {
    const Layer_fit fit = o.layer_fit.value_or(o.method == Sweep_method::paper ? Layer_fit::knupp : Layer_fit::centred);
    return parameters::edge_nodes(edge_nodes).layer_fit(fit).blend_weight(o.blend)
        .cap_projection(o.projection).threads(o.threads).method(o.method)
        .progress(std::function<void(const std::string&, double)>(progress));
  };
  const auto start = Clock::now();
  // A case file is read once; its JSON says whether it describes an assembly.
  std::optional<nlohmann::json> file;
  if (!o.case_file.empty() && !o.caps()) file = internal::read_json_file(o.case_file);
  std::optional<Assembly_case<Kernel>> assembly;
  if (file && is_assembly(*file)) assembly = parse_assembly<Kernel>(*file, o.case_file);
  const bool builtin_assembly_case = !file && !o.caps() && o.case_file.empty() && is_builtin_assembly(o.case_name);

  if (assembly || builtin_assembly_case) {
    const std::string what = assembly ? "an assembly" : "the " + o.case_name + " assembly";
    if (!o.source_mesh.empty()) usage_error("--source-mesh does not apply to " + what);
    if (o.layers > 0 || !o.path.empty() || o.element_size > 0)
      usage_error("--layers, --path and --element-size go with --source-cap and --target-cap");
    progress("assembly", 0);
    if (!assembly) assembly = builtin_assembly<Kernel>(o.case_name);
    const Edge_nodes edge_nodes = o.edge_nodes_given ? o.edge_nodes : assembly->edge_nodes;
    Assembly_result<Kernel> meshed = mesh_assembly<Kernel>(*assembly, step_parameters(edge_nodes));
    result.name = assembly->name;
    result.about = assembly->about;
    result.paper_hexes = assembly->paper_hexes;
    result.mesh = std::move(meshed.mesh);
    result.report = std::move(meshed.report);
    result.boundary = std::move(meshed.boundary);
    result.report.seconds = seconds_since(start);
    auto& total = result.statistics;
    for (const auto& v : meshed.volumes) {
      const Sweep_statistics& s = v.statistics;
      total.folded_side_quads += s.folded_side_quads;
      total.normal_constrained_fits += s.normal_constrained_fits;
      total.folded_target_quads_before += s.folded_target_quads_before;
      total.folded_target_quads += s.folded_target_quads;
      total.smoothed_target_cap = total.smoothed_target_cap || s.smoothed_target_cap;
      total.cap_residual = std::max(total.cap_residual, s.cap_residual);
      total.level_residual = std::max(total.level_residual, s.level_residual);
      if (std::isfinite(s.min_side_quad_scaled_jacobian))
        total.min_side_quad_scaled_jacobian = std::isfinite(total.min_side_quad_scaled_jacobian)
                                                  ? std::min(total.min_side_quad_scaled_jacobian, s.min_side_quad_scaled_jacobian)
                                                  : s.min_side_quad_scaled_jacobian;
      total.seconds_target += s.seconds_target;
      total.seconds_sides += s.seconds_sides;
      total.seconds_layers += s.seconds_layers;
      total.seconds_hexes += s.seconds_hexes;
    }
    total.smoothed_hexes = meshed.smoothed_hexes;
    total.inverted_before_smoothing = meshed.inverted_before_smoothing;
    total.min_scaled_jacobian_before_smoothing = meshed.min_scaled_jacobian_before_smoothing;
    return result;
  }
  progress("source cap", 0);
  auto [c, source] = load_case(o, file);
  const double seconds_cap = seconds_since(start);
  auto swept = sweep<Kernel>(c.volume, source, step_parameters(o.edge_nodes_given ? o.edge_nodes : c.edge_nodes));
  result.name = c.name;
  result.about = c.about;
  result.paper_hexes = c.paper_hexes;
  result.mesh = std::move(swept.mesh);
  result.report = std::move(swept.report);
  result.boundary = std::move(swept.boundary);
  result.report.seconds += seconds_cap;
  result.statistics = swept.statistics;
  result.seconds_cap = seconds_cap;
  return result;
}

} // namespace tool
} // namespace Sweep_mesher_3
