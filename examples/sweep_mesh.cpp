// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh: meshes a built-in sweep volume with hexahedra, writes the mesh in the format its
// extension names and prints (and optionally writes as JSON) the quality report.
#include <Sweep_mesher_3/Builtin_cases.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/mesh_source_cap.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

const char* usage =
    "usage: sweep_mesh [--case NAME] [-o FILE] [options]\n"
    "Meshes a sweep volume with hexahedra (Roca, Sarrate and Huerta's projection method).\n"
    "\n"
    "  --case NAME          the built-in case to mesh (default: twisted_squares)\n"
    "  --list-cases         print the built-in case names, one a line\n"
    "  -o, --output FILE    write the hex mesh; the format follows the extension:\n"
    "                       .vtu (binary VTK XML), .vtk (legacy VTK), .msh (Gmsh 4.1), .mesh (Medit)\n"
    "  --msh-ascii          write .msh as ASCII instead of binary\n"
    "  --report FILE.json   write the quality report as JSON\n"
    "  --edge-nodes MODE    nodes on the linking sides' edges: follow (the edge mesher that follows\n"
    "                       the opposite edge, default), equidistant, parameter\n"
    "  --layer-fit FIT      knupp (the paper's eq. (18)-(24), default) or normal_constrained\n"
    "  --blend WEIGHT       weight of eq. (26): level_ratio (k/r, default) or arc_length\n"
    "  --projection METHOD  target cap: least_squares_uv (eq. (15), default) or closest_point\n"
    "  --threads N          threads for the layers (0: all cores, default)\n"
    "  --quiet              print nothing but errors\n"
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
  std::string output, report;
  bool msh_ascii = false, quiet = false, edge_nodes_given = false;
  Edge_nodes edge_nodes = Edge_nodes::follow;
  Layer_fit layer_fit = Layer_fit::knupp;
  Blend_weight blend = Blend_weight::level_ratio;
  Cap_projection projection = Cap_projection::least_squares_uv;
  unsigned threads = 0;
};

int run(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") { std::cout << usage; return 0; }
    else if (a == "--list-cases") { for (const auto& n : builtin_case_names()) std::cout << n << "\n"; return 0; }
    else if (a == "--case") o.case_name = value();
    else if (a == "-o" || a == "--output") o.output = value();
    else if (a == "--report") o.report = value();
    else if (a == "--msh-ascii") o.msh_ascii = true;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--edge-nodes") {
      o.edge_nodes = parse_choice<Edge_nodes>(a, value(), {{"follow", Edge_nodes::follow}, {"equidistant", Edge_nodes::equidistant}, {"parameter", Edge_nodes::parameter}});
      o.edge_nodes_given = true;
    } else if (a == "--layer-fit")
      o.layer_fit = parse_choice<Layer_fit>(a, value(), {{"knupp", Layer_fit::knupp}, {"normal_constrained", Layer_fit::normal_constrained}});
    else if (a == "--blend")
      o.blend = parse_choice<Blend_weight>(a, value(), {{"level_ratio", Blend_weight::level_ratio}, {"arc_length", Blend_weight::arc_length}});
    else if (a == "--projection")
      o.projection = parse_choice<Cap_projection>(a, value(), {{"least_squares_uv", Cap_projection::least_squares_uv}, {"closest_point", Cap_projection::closest_point}});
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
    if (extension != ".vtu" && extension != ".vtk" && extension != ".msh" && extension != ".mesh")
      internal::unknown_extension(o.output, ".vtu, .vtk, .msh, .mesh");
  }

  const auto c = builtin_case<K>(o.case_name);
  const Edge_nodes edge_nodes = o.edge_nodes_given ? o.edge_nodes : c.edge_nodes;
  const auto start = std::chrono::steady_clock::now();
  const auto source = mesh_source_cap(c);
  const double seconds_cap = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto result = sweep<K>(c.volume, source,
                         parameters::edge_nodes(edge_nodes).layer_fit(o.layer_fit).blend_weight(o.blend)
                             .cap_projection(o.projection).threads(o.threads));
  result.report.seconds += seconds_cap;

  if (!o.output.empty())
    write_hex_mesh(o.output, result.mesh, {{"scaled_jacobian", scaled_jacobians(result.mesh)}},
                   o.msh_ascii ? Msh_encoding::ascii : Msh_encoding::binary);
  if (!o.report.empty())
    internal::write_file_atomically(o.report, [&](internal::Atomic_file& file) { file.write(to_json(result.report) + "\n"); });
  if (!o.quiet) {
    const auto& s = result.statistics;
    std::cout << "case " << c.name << ": " << c.about << "\n"
              << to_text(result.report)
              << "linking sides: " << s.folded_side_quads << " folded quads, min scaled Jacobian "
              << s.min_side_quad_scaled_jacobian << "\n";
    if (c.paper_hexes > 0) std::cout << "paper: " << c.paper_hexes << " hexes\n";
    if (!o.output.empty()) std::cout << "wrote " << o.output << "\n";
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
