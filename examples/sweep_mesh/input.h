// SPDX-License-Identifier: GPL-3.0-or-later
// What sweep_mesh meshes, from whichever description its options give (a built-in case, a
// case file, two triangle-mesh caps, an assembly), and that mesh with its report.
#ifndef SWEEP_MESH_INPUT_H
#define SWEEP_MESH_INPUT_H

#include "options.h"

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Quadratic_hex_mesh.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/stream_sweep.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace Sweep_mesher_3 {
namespace tool {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Progress = std::function<void(const std::string& step, double fraction)>;

// What was meshed: a single sweep volume, or an assembly; with --order 2, the quadratic hexes
// and, in `mesh`, the refined linear sweep whose nodes they regroup.
struct Meshed {
  std::string name, about;
  std::size_t paper_hexes = 0;
  Hex_mesh<Kernel::Point_3> mesh;
  std::optional<Quadratic_hex_mesh<Kernel::Point_3>> quadratic;
  Quality_report report;  // the quadratic hexes' with --order 2
  Boundary_check boundary;
  Sweep_statistics statistics;  // an assembly's: its volumes' counts and times summed
  double seconds_cap = 0;       // a single volume's source cap
  std::string details;          // JSON the report adds as "solids": a CAD file's per solid
  // A single volume's: the hexes' volume (trilinear) and the description's (NaN: not known).
  double mesh_volume = std::numeric_limits<double>::quiet_NaN();
  double exact_volume = std::numeric_limits<double>::quiet_NaN();
  // Streamed (--stream, or a mesh too large for memory): the file written but not committed,
  // and its hexes' scaled Jacobians; `mesh` stays empty.
  std::optional<Streamed_sweep> streamed;
  std::size_t streamed_hexes_per_layer = 0;

  // The layer of hex h of what is written: the quadratic hexes' with --order 2.
  std::int32_t layer_of(std::size_t h) const {
    if (streamed) return std::int32_t(h / streamed_hexes_per_layer);
    return quadratic ? quadratic->hex_layer[h] : mesh.hex_layer[h];
  }
  const std::vector<Boundary_group>& boundary_groups() const {
    return streamed ? streamed->boundary_groups : quadratic ? quadratic->boundary_groups : mesh.boundary_groups;
  }
};

// Reads the description (each file once), meshes it and reports on it: report.seconds is the
// time from the start of reading to the mesh, without writing.
Meshed mesh_input(const Options& options, const Progress& progress);

// The same for a CAD file (cad_input.cpp, built with the CAD component only).
Meshed mesh_cad_input(const Options& options, const Progress& progress);
// The same for a solid given as a closed triangle mesh (triangle_input.cpp).
Meshed mesh_triangle_solid_input(const Options& options, const Progress& progress);

} // namespace tool
} // namespace Sweep_mesher_3

#endif
