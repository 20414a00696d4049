// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and meshing what sweep_mesh's options describe (input.h).
#include "input.h"

#include "Builtin_cases.h"
#include "Case_file_parser.h"
#include "read_assembly_file.h"
#include "read_case_file.h"

#include <Sweep_mesher_3/Brep_sweep_result.h>
#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/IO/read_source_mesh.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/quadratic_sweep.h>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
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
  int previous_line = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream words(line);
    double x, y, z;
    std::string rest;
    if (!(words >> x >> y >> z) || (words >> rest) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Sweep_error(Error_code::parse_error, "'" + path + "', line " + std::to_string(number) +
                                                     ": expected three finite numbers \"x y z\"");
    // A point equal to the one before gives the path no direction there.
    if (!points.empty() && points.back() == Path_kernel::Point_3(x, y, z))
      throw Sweep_error(Error_code::parse_error, "'" + path + "', line " + std::to_string(number) +
                                                     ": the point repeats the one on line " +
                                                     std::to_string(previous_line) + "; a path's points must differ");
    points.emplace_back(x, y, z);
    previous_line = number;
  }
  if (points.size() < 2) throw Sweep_error(Error_code::parse_error, "'" + path + "': a path needs at least 2 points");
  return points;
}

// About what the tool holds per hexahedron at its peak (mesh, quality, gate, writer): 150 bytes
// on extrusion_1m written to .vtu or .msh; streamed, the scaled Jacobians, the boundary and the
// window. The memory estimates of the size guard.
constexpr double bytes_per_hex = 160, streamed_bytes_per_hex = 12;

std::string count_text(double n) {
  char text[32];
  std::snprintf(text, sizeof text, n < 1e15 ? "%.0f" : "%.3g", n);
  return text;
}

std::string significant(double x, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

std::string gigabytes(double bytes) { return significant(bytes / 1e9, 3); }

double physical_memory() { return double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE)); }

// Whether a mesh of `hexes` is streamed: on --stream, or when it would take more than half of
// this machine's memory and its output can be streamed.
bool streams(const Options& o, double hexes) {
  return o.stream || (o.streamable_output() && hexes * bytes_per_hex > physical_memory() / 2);
}

// Refuses, before anything is allocated, a mesh of about `cap_quads` quads per layer in
// `layers` layers that exceeds --max-hexes or this machine's memory.
void check_size(const Options& o, double cap_quads, int layers, const std::string& what) {
  const double hexes = cap_quads * double(layers);
  const double bytes = hexes * (streams(o, hexes) ? streamed_bytes_per_hex : bytes_per_hex);
  const double memory = physical_memory();
  const std::string numbers = "about " + count_text(hexes) + " hexahedra (" + std::to_string(layers) + " layers of " +
                              count_text(cap_quads) + " " + what + ") needing about " + gigabytes(bytes) + " GB";
  if (hexes > o.max_hexes)
    throw Sweep_error(Error_code::invalid_argument, "the mesh would have " + numbers + ", more than --max-hexes " +
                                                        count_text(o.max_hexes) + " (raise it to mesh this)");
  if (memory > 0 && bytes > memory)
    throw Sweep_error(Error_code::invalid_argument, "the mesh would have " + numbers + ", more than this machine's " +
                                                        gigabytes(memory) + " GB of memory" +
                                                        (!streams(o, hexes) && hexes * streamed_bytes_per_hex <= memory
                                                             ? " (--stream to a binary .msh or a .vtu needs about " +
                                                                   gigabytes(hexes * streamed_bytes_per_hex) + " GB)"
                                                             : ""));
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
    // A cap is no larger than the disk of its outer boundary's length (in the plane).
    const double perimeter = source_surface.loop_length(0) / element_size;
    check_size(o, perimeter * perimeter / (4 * 3.14159265358979323846), o.layers, "cap quads, at most");
    auto v = make_cap_to_cap_volume<Kernel>(source_surface, target_surface, o.layers,
                                            parameters::element_size(element_size).path(path));
    // The caps' loops are resampled at the element size: say so, with the counts.
    std::string resampled;
    for (std::size_t l = 0; l < v.volume.source.loops.size(); ++l)
      resampled += std::string(l == 0 ? "the source cap's outer loop" : "; its hole loop " + std::to_string(l)) +
                   " resampled from " + std::to_string(source_surface.loop_vertices(l).size()) + " to " +
                   std::to_string(v.volume.source.loops[l].size()) + " nodes";
    Sweep_case<Kernel> c{"cap_to_cap", resampled + " (element size " + significant(element_size, 6) + "); " + v.note,
                         v.volume};
    c.element_size = v.element_size;
    auto mesh = o.source_mesh.empty() ? mesh_source_cap(v) : read_source_mesh<Kernel>(o.source_mesh, c.volume);
    check_size(o, double(mesh.number_of_faces()), o.layers, "cap quads");
    return {std::move(c), std::move(mesh)};
  }
  // A case is sized before its nodes are placed: a huge request is refused at once.
  const auto size_guard = [&o](double cap_quads, int layers) {
    if (o.source_mesh.empty()) check_size(o, cap_quads, layers, "cap quads, estimated from the loops");
  };
  auto c = file ? parse_case<Kernel>(*file, o.case_file, size_guard) : builtin_case<Kernel>(o.case_name, size_guard);
  const int layers = c.volume.levels.layers();
  const auto mesh_cap = [&] {
    try {
      return mesh_source_cap(c);
    } catch (const Sweep_error& e) {
      // The cap mesher knows the loops, not where they came from.
      const std::string where = file ? "'" + o.case_file + "'" : "built-in case " + o.case_name;
      throw Sweep_error(e.code(), where + ", /profile: the source cap: " + e.what());
    }
  };
  auto mesh = o.source_mesh.empty() ? mesh_cap() : read_source_mesh<Kernel>(o.source_mesh, c.volume);
  check_size(o, double(mesh.number_of_faces()), layers, "cap quads");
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
    if (o.stream) usage_error("--stream applies to one sweep volume, not to " + what);
    if (!o.source_mesh.empty()) usage_error("--source-mesh does not apply to " + what);
    if (o.order == 2) usage_error("--order 2 does not apply to " + what + ": quadratic hexes are swept one volume at a time");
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
      if (std::isfinite(s.max_side_deviation))
        total.max_side_deviation = std::isfinite(total.max_side_deviation) ? std::max(total.max_side_deviation, s.max_side_deviation)
                                                                           : s.max_side_deviation;
      if (std::isfinite(s.max_cap_deviation))
        total.max_cap_deviation = std::isfinite(total.max_cap_deviation) ? std::max(total.max_cap_deviation, s.max_cap_deviation)
                                                                         : s.max_cap_deviation;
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
  // A layer that turns too far is said where the layers are set.
  try {
    progress("source cap", 0);
    auto [c, source] = load_case(o, file);
    const double seconds_cap = seconds_since(start);
    const auto parameters = step_parameters(o.edge_nodes_given ? o.edge_nodes : c.edge_nodes);
    result.name = c.name;
    result.about = c.about;
    result.paper_hexes = c.paper_hexes;
    result.seconds_cap = seconds_cap;
    if (o.order == 2) {
      auto swept = sweep_quadratic<Kernel>(c.volume, source, Quadratic_hex(o.quadratic_nodes), parameters);
      result.quadratic = std::move(swept.mesh);
      result.mesh = std::move(swept.refined.mesh);
      result.report = std::move(swept.report);
      result.boundary = std::move(swept.refined.boundary);
      result.statistics = swept.refined.statistics;
      result.report.seconds = seconds_since(start);
      return result;
    }
    const int layers = c.volume.levels.layers();
    if (streams(o, double(source.number_of_faces()) * layers)) {
      if (!o.streamable_output())
        usage_error("this mesh is streamed (--stream, or too large for memory): -o must be a binary .msh or a .vtu");
      auto streamed = stream_sweep<Kernel>(c.volume, source, o.output, parameters);
      result.report = streamed.report;
      result.boundary = streamed.boundary;
      result.statistics = streamed.statistics;
      result.report.seconds += seconds_cap;
      result.streamed_hexes_per_layer = std::size_t(source.number_of_faces());
      result.streamed = std::move(streamed);
      return result;
    }
    auto swept = sweep<Kernel>(c.volume, source, parameters);
    result.exact_volume = c.exact_volume;
    result.mesh_volume = 0;
    for (const auto& h : swept.mesh.hexes) {
      std::array<Kernel::Point_3, 8> p;
      for (int i = 0; i < 8; ++i) p[std::size_t(i)] = swept.mesh.points[h[std::size_t(i)]];
      result.mesh_volume += internal::trilinear_hex_volume(p);
    }
    result.mesh = std::move(swept.mesh);
    result.report = std::move(swept.report);
    result.boundary = std::move(swept.boundary);
    result.report.seconds += seconds_cap;
    result.statistics = swept.statistics;
    return result;
  } catch (const Layer_turn_error& e) {
    const std::string where = o.caps() ? std::string("--layers")
                              : file   ? "'" + o.case_file + "', " + (file->contains("levels") ? "/levels" : "/layers")
                                       : "built-in case " + o.case_name + ", /layers";
    throw Layer_turn_error(where + ": " + e.what(), e.layers_needed());
  }
}

} // namespace tool
} // namespace Sweep_mesher_3
