// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh: meshes a built-in sweep volume with hexahedra, writes the mesh in the format its
// extension names and prints (and optionally writes as JSON) the quality report.
#include "Builtin_cases.h"
#include "Case_file_parser.h"
#include "Sweep_case.h"
#include "read_assembly_file.h"
#include "read_case_file.h"

#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/IO/read_source_mesh.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/IO/write_quad_surface.h>
#include <Sweep_mesher_3/level_surface.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

const char* usage =
    "usage: sweep_mesh [--case NAME | CASE.json | --source-cap S.off --target-cap T.off --layers N]\n"
    "                  [-o FILE] [options]\n"
    "Meshes a sweep volume with hexahedra (Roca, Sarrate and Huerta's projection method).\n"
    "\n"
    "  --case NAME          the built-in case to mesh (default: twisted_squares)\n"
    "  --list-cases         print the built-in case names, one a line\n"
    "  CASE.json            a case file (doc/case_file.md): one sweep volume, or an assembly of\n"
    "                       volumes meshed conformally (\"volumes\"); the built-in cases are in cases/\n"
    "  --source-cap FILE    the source cap as a triangle mesh (.off, .stl, .ply, .obj), a disk\n"
    "                       with any holes; with --target-cap and --layers: the volume between\n"
    "                       the two caps, their loops joined by ruled sides\n"
    "  --target-cap FILE    the target cap as a triangle mesh\n"
    "  --layers N           the number of layers between the two caps\n"
    "  --path FILE          a polyline from cap to cap, one \"x y z\" a line: the sides follow it\n"
    "  --element-size H     the boundary spacing and cap element size for triangle-mesh caps\n"
    "                       (default: the source cap's mean boundary edge)\n"
    "  --source-mesh FILE   a quad mesh of the source cap (OFF or STOFF with (u,v)) instead of\n"
    "                       the generated one; its boundary must pass through the cap's loop nodes\n"
    "  -o, --output FILE    write the hex mesh; the format follows the extension:\n"
    "                       .vtu (binary VTK XML), .vtk (legacy VTK), .msh (Gmsh 4.1), .mesh (Medit)\n"
    "  --msh-ascii          write .msh as ASCII instead of binary\n"
    "  --layer K            write only the quads of level K (0: source cap, r: target cap) to -o\n"
    "  --level-surfaces     also write every level's quads, to FILE_level_K.EXT beside -o FILE\n"
    "  --report FILE.json   write the quality report as JSON\n"
    "  --min-scaled-jacobian X\n"
    "                       quality gate: fail (exit 1, no mesh written) when a hex has a scaled\n"
    "                       Jacobian <= X or is inverted (default 0), or when the mesh's boundary\n"
    "                       intersects itself (the volume overlaps itself)\n"
    "  --keep-invalid       write the mesh even when it fails the quality gate\n"
    "  --edge-nodes MODE    nodes on the linking sides' edges: follow (the edge mesher that follows\n"
    "                       the opposite edge, default), equidistant, parameter\n"
    "  --layer-fit FIT      the inner levels' maps: centred (default), knupp (the paper's eq.\n"
    "                       (18)-(24), default with --method paper) or normal_constrained\n"
    "  --blend WEIGHT       weight of eq. (26): level_ratio (k/r, default) or arc_length\n"
    "  --projection METHOD  target cap: least_squares_uv (eq. (15), default) or closest_point\n"
    "  --method METHOD      corrected (default: residual correction of the affine maps, smoothing of\n"
    "                       a folded target cap and of inverted hexes) or paper (the published\n"
    "                       method alone: eq. (14)-(15), (24)-(26), no correction, no smoothing)\n"
    "  --threads N          threads for the layers (0: all cores, default)\n"
    "  --quiet              print nothing but errors\n"
    "  --verbose            also print the time of each step and the per-layer quality\n"
    "  --help               this text\n";

[[noreturn]] void usage_error(const std::string& message) {
  throw Sweep_error(Error_code::invalid_argument, message + " (see sweep_mesh --help)");
}

template <class Enum>
Enum parse_choice(const std::string& option, const std::string& value, const std::map<std::string, Enum>& choices) {
  const auto it = choices.find(value);
  if (it != choices.end()) return it->second;
  std::string known;
  for (const auto& [name, e] : choices) known += (known.empty() ? "" : ", ") + name;
  usage_error(option + ": unknown value '" + value + "'; expected one of " + known);
}

struct Options {
  std::string case_name = builtin_case_names().front();
  std::string case_file, source_cap, target_cap, path, source_mesh;
  int layers = 0;
  double element_size = 0;
  std::string output, report;
  bool msh_ascii = false, quiet = false, verbose = false, edge_nodes_given = false;
  bool level_surfaces = false, keep_invalid = false;
  int layer = -1;
  double min_scaled_jacobian = 0;
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::optional<Layer_fit> layer_fit;  // default: centred, knupp with --method paper
  Blend_weight blend = Blend_weight::level_ratio;
  Cap_projection projection = Cap_projection::least_squares_uv;
  Sweep_method method = Sweep_method::corrected;
  unsigned threads = 0;
};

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

// The case to mesh and its source cap mesh, from whichever description the options give.
std::pair<Sweep_case<K>, Quad_mesh<K>> load_case(const Options& o) {
  const bool caps = !o.source_cap.empty() || !o.target_cap.empty();
  if (caps && !o.case_file.empty()) usage_error("give either a case file or --source-cap/--target-cap, not both");
  if (!caps && (o.layers > 0 || !o.path.empty() || o.element_size > 0))
    usage_error("--layers, --path and --element-size go with --source-cap and --target-cap");
  if (caps) {
    if (o.source_cap.empty() || o.target_cap.empty() || o.layers == 0)
      usage_error("a volume between two caps needs --source-cap, --target-cap and --layers");
    Cap_to_cap_options options;
    if (!o.path.empty()) options.path = read_path(o.path);
    const Triangle_mesh_surface_3<K> source_surface(read_triangle_mesh<K>(o.source_cap));
    const Triangle_mesh_surface_3<K> target_surface(read_triangle_mesh<K>(o.target_cap));
    // Without a size, the source cap's own mean boundary edge.
    options.element_size = o.element_size > 0 ? o.element_size
                                              : source_surface.loop_length(0) / double(source_surface.loop_vertices(0).size());
    auto v = make_cap_to_cap_volume<K>(source_surface, target_surface, o.layers, options);
    Sweep_case<K> c{"cap_to_cap", v.note, v.volume};
    c.element_size = v.element_size;
    auto mesh = o.source_mesh.empty() ? mesh_source_cap(v) : read_source_mesh<K>(o.source_mesh, c.volume);
    return {std::move(c), std::move(mesh)};
  }
  auto c = o.case_file.empty() ? builtin_case<K>(o.case_name) : read_case_file<K>(o.case_file);
  auto mesh = o.source_mesh.empty() ? mesh_source_cap(c) : read_source_mesh<K>(o.source_mesh, c.volume);
  return {std::move(c), std::move(mesh)};
}

int run(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") { std::cout << usage; return 0; }
    else if (a == "--list-cases") {
      for (const auto& n : builtin_case_names()) std::cout << n << "\n";
      return 0;
    }
    else if (a == "--case") o.case_name = value();
    else if (a == "--case-file") o.case_file = value();
    else if (a == "--source-cap") o.source_cap = value();
    else if (a == "--target-cap") o.target_cap = value();
    else if (a == "--path") o.path = value();
    else if (a == "--source-mesh") o.source_mesh = value();
    else if (a == "--layers") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 100000) usage_error("--layers: expected a count from 1 to 100000, got '" + v + "'");
      o.layers = int(n);
    } else if (a == "--element-size") {
      const std::string v = value();
      char* end = nullptr;
      o.element_size = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.element_size > 0) || !std::isfinite(o.element_size))
        usage_error("--element-size: expected a positive number, got '" + v + "'");
    } else if (a.size() > 5 && a.substr(a.size() - 5) == ".json" && a[0] != '-') o.case_file = a;
    else if (a == "-o" || a == "--output") o.output = value();
    else if (a == "--report") o.report = value();
    else if (a == "--msh-ascii") o.msh_ascii = true;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--verbose") o.verbose = true;
    else if (a == "--level-surfaces") o.level_surfaces = true;
    else if (a == "--keep-invalid") o.keep_invalid = true;
    else if (a == "--layer") {
      const std::string v = value();
      char* end = nullptr;
      const long k = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || k < 0) usage_error("--layer: expected a level number from 0, got '" + v + "'");
      o.layer = int(k);
    } else if (a == "--min-scaled-jacobian") {
      const std::string v = value();
      char* end = nullptr;
      o.min_scaled_jacobian = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.min_scaled_jacobian >= -1 && o.min_scaled_jacobian < 1))
        usage_error("--min-scaled-jacobian: expected a number in [-1, 1), got '" + v + "'");
    }
    else if (a == "--edge-nodes") {
      o.edge_nodes = parse_choice<Edge_nodes>(a, value(), {{"follow", Edge_nodes::follow}, {"equidistant", Edge_nodes::equidistant}, {"parameter", Edge_nodes::parameter}});
      o.edge_nodes_given = true;
    } else if (a == "--layer-fit")
      o.layer_fit = parse_choice<Layer_fit>(a, value(), {{"knupp", Layer_fit::knupp}, {"centred", Layer_fit::centred},
                                                        {"normal_constrained", Layer_fit::normal_constrained}});
    else if (a == "--blend")
      o.blend = parse_choice<Blend_weight>(a, value(), {{"level_ratio", Blend_weight::level_ratio}, {"arc_length", Blend_weight::arc_length}});
    else if (a == "--projection")
      o.projection = parse_choice<Cap_projection>(a, value(), {{"least_squares_uv", Cap_projection::least_squares_uv}, {"closest_point", Cap_projection::closest_point}});
    else if (a == "--method")
      o.method = parse_choice<Sweep_method>(a, value(), {{"corrected", Sweep_method::corrected}, {"paper", Sweep_method::paper}});
    else if (a == "--threads") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 0 || n > 1024) usage_error("--threads: expected a count from 0 to 1024, got '" + v + "'");
      o.threads = unsigned(n);
    } else usage_error("unknown argument '" + a + "'");
  }
  // Fail on an unknown format before meshing, not after.
  if (!o.output.empty()) {
    const std::string extension = internal::lower_case_extension(o.output);
    const bool surface = o.layer >= 0;
    if (extension != ".vtu" && extension != ".vtk" && extension != ".msh" && extension != ".mesh" &&
        !(surface && extension == ".off"))
      internal::unknown_extension(o.output, surface ? ".vtu, .vtk, .msh, .mesh, .off" : ".vtu, .vtk, .msh, .mesh");
  }
  if ((o.layer >= 0 || o.level_surfaces) && o.output.empty()) usage_error("--layer and --level-surfaces need -o FILE");

  // A progress line on a terminal only: logs and pipes get the report alone.
  const bool show_progress = !o.quiet && ::isatty(STDERR_FILENO);
  const auto progress = [&](const std::string& step, double fraction) {
    if (show_progress) std::fprintf(stderr, "\r%-14s %3.0f%%", step.c_str(), 100 * fraction), std::fflush(stderr);
  };

  // What was meshed: a single sweep volume, or an assembly.
  struct Meshed {
    std::string name, about;
    std::size_t paper_hexes = 0;
    Hex_mesh<K::Point_3> mesh;
    Quality_report report;
    Sweep_statistics statistics;
    double seconds_cap = 0;
  } result;
  const auto step_parameters = [&](Edge_nodes edge_nodes) {
    const Layer_fit fit = o.layer_fit.value_or(o.method == Sweep_method::paper ? Layer_fit::knupp : Layer_fit::centred);
    return parameters::edge_nodes(edge_nodes).layer_fit(fit).blend_weight(o.blend)
        .cap_projection(o.projection).threads(o.threads).method(o.method)
        .progress(std::function<void(const std::string&, double)>(progress));
  };
  const auto start = std::chrono::steady_clock::now();
  const bool caps = !o.source_cap.empty() || !o.target_cap.empty();
  // An assembly: a built-in one, or a case file with "volumes".
  std::optional<Assembly_case<K>> assembly_file;
  if (!o.case_file.empty() && !caps) {
    const auto j = internal::read_json_file(o.case_file);
    if (is_assembly(j)) assembly_file = parse_assembly<K>(j, o.case_file);
  }
  const bool builtin_assembly_case = o.case_file.empty() && !caps && is_builtin_assembly(o.case_name);
  if (builtin_assembly_case || assembly_file) {
    const std::string what = assembly_file ? "an assembly" : "the " + o.case_name + " assembly";
    if (!o.source_mesh.empty()) usage_error("--source-mesh does not apply to " + what);
    if (o.layers > 0 || !o.path.empty() || o.element_size > 0)
      usage_error("--layers, --path and --element-size go with --source-cap and --target-cap");
    progress("assembly", 0);
    if (!assembly_file) assembly_file = builtin_assembly<K>(o.case_name);
    const Edge_nodes edge_nodes = o.edge_nodes_given ? o.edge_nodes : assembly_file->edge_nodes;
    Assembly_result<K> assembly = mesh_assembly<K>(*assembly_file, step_parameters(edge_nodes));
    result.name = assembly_file->name;
    result.about = assembly_file->about;
    result.paper_hexes = assembly_file->paper_hexes;
    result.mesh = std::move(assembly.mesh);
    result.report = std::move(assembly.report);
    result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& v : assembly.volumes) {
      result.statistics.folded_side_quads += v.folded_side_quads;
      result.statistics.normal_constrained_fits += v.normal_constrained_fits;
    }
  } else {
    progress("source cap", 0);
    auto [c, source] = load_case(o);
    const double seconds_cap = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto swept = sweep<K>(c.volume, source, step_parameters(o.edge_nodes_given ? o.edge_nodes : c.edge_nodes));
    result.name = c.name;
    result.about = c.about;
    result.paper_hexes = c.paper_hexes;
    result.mesh = std::move(swept.mesh);
    result.report = std::move(swept.report);
    result.report.seconds += seconds_cap;
    result.statistics = swept.statistics;
    result.seconds_cap = seconds_cap;
  }
  if (show_progress) std::fprintf(stderr, "\r%-20s\r", "");
  const auto& mesh = result.mesh;
  const std::vector<double> scaled_jacobian = scaled_jacobians(mesh);

  // The quality gate: inverted hexes (by exact predicates) and those at or below the bound.
  std::vector<std::size_t> failing;
  {
    std::vector<bool> fails(mesh.hexes.size(), false);
    for (std::size_t h : result.report.inverted_hexes) fails[h] = true;
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
      if (scaled_jacobian[h] <= o.min_scaled_jacobian) fails[h] = true;
    for (std::size_t h = 0; h < fails.size(); ++h)
      if (fails[h]) failing.push_back(h);
  }
  // A volume that overlaps itself may consist of valid hexes only: its boundary shows it.
  const bool passes = failing.empty() && result.report.inverted == 0 && result.report.boundary_intersections == 0;

  if (!o.report.empty()) {
    // The library's report plus what the tool knows: the case and the linking sides.
    auto json = nlohmann::json::parse(to_json(result.report));
    json["case"] = result.name;
    json["paper_hexes"] = result.paper_hexes;
    json["folded_side_quads"] = result.statistics.folded_side_quads;
    json["min_side_quad_scaled_jacobian"] = result.statistics.min_side_quad_scaled_jacobian;
    json["normal_constrained_fits"] = result.statistics.normal_constrained_fits;
    json["passes_quality_gate"] = passes;
    json["method"] = o.method == Sweep_method::paper ? "paper" : "corrected";
    json["folded_target_quads_before_smoothing"] = result.statistics.folded_target_quads_before;
    json["folded_target_quads"] = result.statistics.folded_target_quads;
    json["smoothed_target_cap"] = result.statistics.smoothed_target_cap;
    json["smoothed_hexes"] = result.statistics.smoothed_hexes;
    json["inverted_before_smoothing"] = result.statistics.inverted_before_smoothing;
    internal::write_file_atomically(o.report, [&](internal::Atomic_file& file) { file.write(json.dump(2) + "\n"); });
  }
  if (!o.quiet) {
    const auto& s = result.statistics;
    std::cout << "case " << result.name << ": " << result.about << "\n"
              << to_text(result.report)
              << "linking sides: " << s.folded_side_quads << " folded quads";
    if (std::isfinite(s.min_side_quad_scaled_jacobian)) std::cout << ", min scaled Jacobian " << s.min_side_quad_scaled_jacobian;
    std::cout << "\n";
    if (s.folded_target_quads_before > 0 || s.smoothed_target_cap)
      std::cout << "target cap: " << s.folded_target_quads_before << " folded quads from the affine map"
                << (s.smoothed_target_cap ? ", " + std::to_string(s.folded_target_quads) + " after smoothing" : "") << "\n";
    if (s.smoothed_hexes)
      std::cout << "hex smoothing: " << s.inverted_before_smoothing << " inverted before, min scaled Jacobian "
                << s.min_scaled_jacobian_before_smoothing << " before\n";
    if (result.paper_hexes > 0) std::cout << "paper: " << result.paper_hexes << " hexes\n";
    if (o.verbose) {
      std::cout << "steps (s): source cap " << result.seconds_cap << ", target cap " << s.seconds_target << ", linking sides "
                << s.seconds_sides << ", layers " << s.seconds_layers << ", hexahedra " << s.seconds_hexes
                << ", quality " << s.seconds_quality << "\n"
                << "level maps by the normal-constrained fit: " << s.normal_constrained_fits << "\n";
      for (const auto& l : result.report.layers)
        std::cout << "layer " << l.layer << ": " << l.hexes << " hexes, scaled Jacobian min " << l.min_scaled_jacobian
                  << ", mean " << l.mean_scaled_jacobian << "\n";
    }
  }
  if (!passes) {
    if (!failing.empty()) {
      std::cerr << "sweep_mesh: " << failing.size() << " hexahedra fail the quality gate (scaled Jacobian <= "
                << o.min_scaled_jacobian << " or inverted):";
      for (std::size_t i = 0; i < std::min<std::size_t>(failing.size(), 10); ++i)
        std::cerr << " #" << failing[i] << " (layer " << mesh.hex_layer[failing[i]] << ", " << scaled_jacobian[failing[i]] << ")";
      std::cerr << (failing.size() > 10 ? " ..." : "") << "\n";
    }
    if (result.report.boundary_intersections > 0) {
      std::cerr << "sweep_mesh: the mesh's boundary intersects itself (" << result.report.boundary_intersections
                << " pairs of boundary faces cross), so the volume overlaps itself: a path that comes back on itself, "
                   "or a cap or side surface that folds. Pairs (hex, hex):";
      const auto& pairs = result.report.intersecting_boundary_faces;
      for (std::size_t i = 0; i < std::min<std::size_t>(pairs.size(), 5); ++i)
        std::cerr << " (#" << pairs[i].first.hex << ", #" << pairs[i].second.hex << ")";
      std::cerr << (result.report.boundary_intersections > 5 ? " ..." : "") << "\n";
    }
    if (!o.keep_invalid) {
      if (!o.output.empty()) std::cerr << "sweep_mesh: " << o.output << " not written (--keep-invalid writes it anyway)\n";
      return 1;
    }
  }
  if (!o.output.empty()) {
    if (o.layer >= 0) {
      const auto level = level_surface(mesh, o.layer);
      write_quad_surface(o.output, level.points, level.quads);
    } else {
      write_hex_mesh(o.output, mesh, {{"scaled_jacobian", scaled_jacobian}},
                     o.msh_ascii ? Msh_encoding::ascii : Msh_encoding::binary);
    }
    if (!o.quiet) std::cout << "wrote " << o.output << "\n";
    if (o.level_surfaces) {
      const std::filesystem::path path(o.output);
      const int levels = number_of_levels(mesh);
      for (int k = 0; k < levels; ++k) {
        const auto level = level_surface(mesh, k);
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, "_level_%03d", k);
        auto file = path;
        file.replace_filename(path.stem().string() + suffix + path.extension().string());
        write_quad_surface(file.string(), level.points, level.quads);
      }
      if (!o.quiet) std::cout << "wrote " << levels << " level surfaces beside " << o.output << "\n";
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Sweep_error& e) {
    std::cerr << "sweep_mesh: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sweep_mesh: internal error: " << e.what() << "\n";
    return 3;
  }
}
