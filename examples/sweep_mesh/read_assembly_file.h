// SPDX-License-Identifier: GPL-3.0-or-later
// Assembly files (doc/case_file.md, "Assemblies"): several profile sweeps in the case-file
// vocabulary, with the names of the caps and loops they share, read into an Assembly_case whose
// node and layer counts an Interval_matching chose; mesh_assembly meshes it with Assembly_3.
#ifndef SWEEP_MESH_READ_ASSEMBLY_FILE_H
#define SWEEP_MESH_READ_ASSEMBLY_FILE_H

#include "Sweep_case.h"

#include <Sweep_mesher_3/Assembly_3.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

// An assembly read from a file: loops and caps by name, and the volumes in file order (the
// order Assembly_3 meshes them and numbers their hex tags).
template <class Kernel>
struct Assembly_case {
  using Loop_use = typename Assembly_3<Kernel>::Loop_use;
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  struct Cap {
    std::string name;
    std::vector<Loop_use> uses;  // per cap loop, outer first
    // The volume whose cap mesher meshes this cap as its source; npos: projected (step 2) by
    // `projected_by`, the first volume that has it as target.
    std::size_t meshed_by = npos, projected_by = npos;
  };
  struct Volume {
    Sweep_case<Kernel> sweep;  // sweep.name: the volume's name
    std::size_t source_cap = 0, target_cap = 0;
    std::string pointer;  // "/volumes/3", for messages
  };
  std::string source;  // the file name, which starts every message
  std::string name, about;
  std::size_t paper_hexes = 0;
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::vector<std::string> loops;
  std::vector<Cap> caps;
  std::vector<Volume> volumes;
  // What the interval matching chose: "loop 'NAME'" -> nodes, "layers of 'VOLUME'" -> layers.
  std::vector<std::pair<std::string, std::size_t>> intervals;
};

// Whether a case file's JSON describes an assembly (it has "volumes").
inline bool is_assembly(const nlohmann::json& j) { return j.is_object() && j.contains("volumes"); }

// The assembly described by the JSON value `j`; `source_name` (a file name) starts every
// error message: Sweep_error(parse_error) "<source>: <JSON pointer> (volume 'NAME'): <what>".
// The functions of this header but mesh_assembly are defined for CGAL::Epick
// (read_assembly_file.cpp).
template <class Kernel>
Assembly_case<Kernel> parse_assembly(const nlohmann::json& j, const std::string& source_name);

// The assembly in the JSON file `path` (errors as read_case_file and parse_assembly).
template <class Kernel>
Assembly_case<Kernel> read_assembly_file(const std::string& path);

namespace internal {

// The Assembly_3 of `a`: the caps that volumes mesh as their source meshed (mesh_source_cap),
// checked that a cap met as the target of several volumes gets one mesh from all of them.
template <class Kernel>
Assembly_3<Kernel> make_assembly(const Assembly_case<Kernel>& a);

} // namespace internal

// Meshes the caps and runs Assembly_3::mesh. Named parameters as for Assembly_3::mesh;
// edge_nodes defaults to the file's.
template <class Kernel, class NamedParameters = No_parameters>
Assembly_result<Kernel> mesh_assembly(const Assembly_case<Kernel>& a, const NamedParameters& np = {}) {
  const auto start = std::chrono::steady_clock::now();
  const Assembly_3<Kernel> assembly = internal::make_assembly(a);
  const double seconds_caps = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Assembly_result<Kernel> result;
  try {
    result = assembly.mesh(np.edge_nodes(internal::get_parameter<internal_np::edge_nodes_t>(np, a.edge_nodes)));
  } catch (const Sweep_error& e) {
    throw Sweep_error(e.code(), a.source + ": " + e.what());
  }
  result.seconds_cap_meshing = seconds_caps;
  result.report.seconds = seconds_caps + result.seconds_meshing;
  result.intervals = a.intervals;
  return result;
}

} // namespace Sweep_mesher_3

#endif
