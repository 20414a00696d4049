// SPDX-License-Identifier: GPL-3.0-or-later
// One level of nodes of a swept hex mesh as a quad surface, the view the paper judges its
// inner layers by (Figs. 4c, 6b-c, 7b, 8b): the bottom faces of the hexes of layer k, or the
// top faces of the last layer for the target level, with their nodes renumbered and each
// node's number in the hex mesh kept (node_id, point data for the writers).
#ifndef SWEEP_MESHER_3_LEVEL_SURFACE_H
#define SWEEP_MESHER_3_LEVEL_SURFACE_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Meshes
/// A quad surface cut out of a hex mesh, with each node's index in the hex mesh; what
/// level_surface() returns and write_quad_surface() writes.
template <class Point_3>
struct Quad_surface {
  std::vector<Point_3> points;  ///< the surface's nodes
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< indices into `points`, counter-clockwise seen along the sweep
  std::vector<std::int32_t> node_id;                 ///< per point: its index in the hex mesh
};

/// \ingroup PkgSweepMesher3Meshes
/// The number of levels of `mesh`, one more than its largest `node_level` (0 without levels).
template <class Point_3>
int number_of_levels(const Hex_mesh<Point_3>& mesh) {
  if (mesh.node_level.empty()) return 0;
  return *std::max_element(mesh.node_level.begin(), mesh.node_level.end()) + 1;
}

/// \ingroup PkgSweepMesher3Meshes
/// Level `level` of `mesh` as a quad surface, the view the paper judges its inner layers by
/// (Figs. 4c, 6b-c, 7b, 8b; the tool's `--layer`): the bottom faces of the hexes of layer
/// `level`, or, for a volume's last level, the top faces of its last layer, with their nodes
/// renumbered in order of first use. In an assembly, every volume that has that level
/// contributes.
/// \throws Sweep_error (`Error_code::invalid_argument`) when the mesh carries no levels and
/// layers, the level does not exist, or the mesh has more than 2^31 - 1 nodes.
template <class Point_3>
Quad_surface<Point_3> level_surface(const Hex_mesh<Point_3>& mesh, int level) {
  if (mesh.hex_layer.size() != mesh.hexes.size() || mesh.node_level.size() != mesh.points.size())
    throw Sweep_error(Error_code::invalid_argument, "level surface: the mesh carries no layers and levels");
  const int levels = number_of_levels(mesh);
  if (level < 0 || level >= levels)
    throw Sweep_error(Error_code::invalid_argument,
                      "level " + std::to_string(level) + " does not exist: the mesh has levels 0 to " +
                          std::to_string(levels - 1));
  if (mesh.points.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument, "level surface: more than 2^31 - 1 nodes");
  Quad_surface<Point_3> surface;
  std::vector<std::uint32_t> renumber(mesh.points.size(), std::numeric_limits<std::uint32_t>::max());
  const auto node = [&](std::uint32_t i) {
    if (renumber[i] == std::numeric_limits<std::uint32_t>::max()) {
      renumber[i] = std::uint32_t(surface.points.size());
      surface.points.push_back(mesh.points[i]);
      surface.node_id.push_back(std::int32_t(i));
    }
    return renumber[i];
  };
  // The last layer of each sweep volume of an assembly.
  const auto volume_of = [&](std::size_t h) { return mesh.hex_volume.empty() ? 0 : mesh.hex_volume[h]; };
  std::vector<int> last_layer;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const std::size_t v = std::size_t(volume_of(h));
    if (last_layer.size() <= v) last_layer.resize(v + 1, -1);
    last_layer[v] = std::max(last_layer[v], mesh.hex_layer[h]);
  }
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const auto& hex = mesh.hexes[h];
    // Bottom faces of layer `level`; a volume's top level has no layer above: its last layer's tops.
    int first;
    if (mesh.hex_layer[h] == level) first = 0;
    else if (mesh.hex_layer[h] == level - 1 && level - 1 == last_layer[std::size_t(volume_of(h))]) first = 4;
    else continue;
    surface.quads.push_back({node(hex[first]), node(hex[first + 1]), node(hex[first + 2]), node(hex[first + 3])});
  }
  return surface;
}

} // namespace Sweep_mesher_3

#endif
