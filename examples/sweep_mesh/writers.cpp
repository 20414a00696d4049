// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's output files (writers.h).
#include "writers.h"

#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/IO/write_pvtu.h>
#include <Sweep_mesher_3/IO/write_quad_surface.h>
#include <Sweep_mesher_3/level_surface.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace Sweep_mesher_3 {
namespace tool {

void write_outputs(const Options& o, Meshed& meshed, const std::vector<double>& scaled_jacobian) {
  if (o.output.empty()) return;
  if (meshed.streamed) {  // written already: it takes its place
    meshed.streamed->commit();
    if (!o.quiet) std::cout << "wrote " << o.output << " (streamed)\n";
    return;
  }
  const auto& mesh = meshed.mesh;
  const Msh_encoding encoding = o.msh_ascii ? Msh_encoding::ascii : Msh_encoding::binary;
  if (o.layer >= 0) {
    const auto level = level_surface(mesh, o.layer);
    write_quad_surface(o.output, level.points, level.quads, {{"node_id", level.node_id}}, encoding);
  } else if (o.parts > 0) {
    write_pvtu(o.output, mesh, o.parts, {{"scaled_jacobian", scaled_jacobian}});
  } else if (meshed.quadratic) {
    write_hex_mesh(o.output, *meshed.quadratic, {{"scaled_jacobian", scaled_jacobian}}, encoding);
  } else {
    write_hex_mesh(o.output, mesh, {{"scaled_jacobian", scaled_jacobian}}, encoding);
  }
  if (!o.quiet)
    std::cout << "wrote " << o.output << (o.parts > 0 ? " (" + std::to_string(o.parts) + " pieces)" : "")
              << (meshed.quadratic ? " (" + std::to_string(meshed.quadratic->nodes_per_hex) + "-node hexahedra)" : "") << "\n";
  if (o.level_surfaces) {
    const std::filesystem::path path(o.output);
    const int levels = number_of_levels(mesh);
    for (int k = 0; k < levels; ++k) {
      const auto level = level_surface(mesh, k);
      char suffix[32];
      std::snprintf(suffix, sizeof suffix, "_level_%03d", k);
      auto file = path;
      file.replace_filename(path.stem().string() + suffix + path.extension().string());
      write_quad_surface(file.string(), level.points, level.quads, {{"node_id", level.node_id}}, encoding);
    }
    if (!o.quiet) std::cout << "wrote " << levels << " level surfaces beside " << o.output << "\n";
  }
}

} // namespace tool
} // namespace Sweep_mesher_3
