// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's command line: the options, their usage text, and the parser that checks each
// value and the combinations that can be told wrong before meshing.
#ifndef SWEEP_MESH_OPTIONS_H
#define SWEEP_MESH_OPTIONS_H

#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Sweep_options.h>

#include <optional>
#include <string>

namespace Sweep_mesher_3 {
namespace tool {

extern const char* const usage;

// Sweep_error(invalid_argument) with `message` and a pointer to --help.
[[noreturn]] void usage_error(const std::string& message);

struct Options {
  std::string case_name;  // default: the first built-in case
  std::string case_file, source_cap, target_cap, path, source_mesh;
  std::string cad_file;  // a STEP or BREP file
  std::string solid_file;  // a closed triangle mesh (.off, .stl, .ply, .obj): a solid
  std::optional<double> feature_angle;  // degrees, for solid_file
  std::optional<std::size_t> solid, source_face, target_face;
  bool skip_unsweepable = false;
  int layers = 0;
  double element_size = 0;
  std::string output, report;
  bool msh_ascii = false, quiet = false, verbose = false, edge_nodes_given = false;
  bool level_surfaces = false, keep_invalid = false;
  bool stream = false;  // write the levels as they are made (stream_sweep)
  std::size_t parts = 0;  // > 0: a .pvtu of this many pieces (write_pvtu)
  int layer = -1;
  double min_scaled_jacobian = 0;
  double max_deviation = 0.5;
  // Meshes above this are refused before anything is allocated (a user raises it on purpose).
  double max_hexes = 50e6;  // linking-side faces from the true sides, in element sizes
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::optional<Layer_fit> layer_fit;  // default: centred, knupp with --method paper
  Blend_weight blend = Blend_weight::level_ratio;
  Cap_projection projection = Cap_projection::least_squares_uv;
  Sweep_method method = Sweep_method::corrected;
  unsigned threads = 0;
  int order = 1;            // 2: quadratic hexahedra (sweep_quadratic)
  int quadratic_nodes = 20;  // with order 2: 20 or 27 nodes a hex

  // Whether the volume is the one between two triangle-mesh caps.
  bool caps() const { return !source_cap.empty() || !target_cap.empty(); }
  // Whether the output can be streamed: binary .msh or .vtu of linear hexes, all levels.
  bool streamable_output() const;
};

enum class Request { mesh, help, list_cases };

// Reads argv into `options`. --help and --list-cases end the reading where they stand. Bad
// arguments, and an output format or level option that cannot apply: usage_error.
Request parse_command_line(int argc, char** argv, Options& options);

} // namespace tool
} // namespace Sweep_mesher_3

#endif
