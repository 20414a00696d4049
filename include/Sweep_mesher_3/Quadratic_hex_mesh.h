// SPDX-License-Identifier: GPL-3.0-or-later
// The quadratic hexahedral mesh sweep_quadratic() produces: 20-node (serendipity) or 27-node
// (triquadratic) hexes in VTK's node order, with the node tables that define that order, the
// faces' quadratic nodes, per-hex layers and volumes, names and boundary groups.
#ifndef SWEEP_MESHER_3_QUADRATIC_HEX_MESH_H
#define SWEEP_MESHER_3_QUADRATIC_HEX_MESH_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/internal/Bulk_allocator.h>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Meshes
/// How many nodes a quadratic hexahedron has.
enum class Quadratic_hex {
  /// 20 nodes: corners and edge midpoints (VTK_QUADRATIC_HEXAHEDRON, Abaqus C3D20, Gmsh 17,
  /// Exodus HEX20)
  serendipity_20 = 20,
  /// 27 nodes: also the face centres and the cell centre (VTK_TRIQUADRATIC_HEXAHEDRON, Gmsh 12,
  /// Exodus HEX27)
  triquadratic_27 = 27
};

/// \ingroup PkgSweepMesher3Meshes
/// The parametric position in [-1,1]^3 of each node of a quadratic hex in VTK's order (VTK's
/// vtkTriQuadraticHexahedron::GetParametricCoords, mapped from [0,1] to [-1,1]): corners 0-7
/// as a linear hex's, then the midpoints of edges 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7, 7-4, 0-4,
/// 1-5, 2-6, 3-7 (nodes 8-19), then the centres of faces x = -1, x = 1, y = -1, y = 1, z = -1,
/// z = 1 (20-25) and the cell's centre (26). The 20-node hex is the first 20.
inline constexpr int quadratic_hex_node_position[27][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1},
    {0, -1, -1},  {1, 0, -1},  {0, 1, -1}, {-1, 0, -1}, {0, -1, 1},  {1, 0, 1},  {0, 1, 1}, {-1, 0, 1},
    {-1, -1, 0},  {1, -1, 0},  {1, 1, 0},  {-1, 1, 0},  {-1, 0, 0},  {1, 0, 0},  {0, -1, 0}, {0, 1, 0},
    {0, 0, -1},   {0, 0, 1},   {0, 0, 0}};

namespace internal {

// The node of a quadratic hex (VTK order) at parametric position (a, b, c) in {-1, 0, 1}^3.
constexpr int quadratic_hex_node_at(int a, int b, int c) {
  for (int i = 0; i < 27; ++i)
    if (quadratic_hex_node_position[i][0] == a && quadratic_hex_node_position[i][1] == b &&
        quadratic_hex_node_position[i][2] == c)
      return i;
  return -1;
}

// The node midway between nodes i and j (corners, or a corner and a node on a face).
constexpr int quadratic_hex_node_between(int i, int j) {
  return quadratic_hex_node_at((quadratic_hex_node_position[i][0] + quadratic_hex_node_position[j][0]) / 2,
                               (quadratic_hex_node_position[i][1] + quadratic_hex_node_position[j][1]) / 2,
                               (quadratic_hex_node_position[i][2] + quadratic_hex_node_position[j][2]) / 2);
}

constexpr std::array<std::array<int, 9>, 6> make_quadratic_hex_faces() {
  std::array<std::array<int, 9>, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 4; ++k) {
      faces[f][k] = outward_hex_faces[f][k];
      faces[f][4 + k] = quadratic_hex_node_between(outward_hex_faces[f][k], outward_hex_faces[f][(k + 1) % 4]);
    }
    faces[f][8] = quadratic_hex_node_between(outward_hex_faces[f][0], outward_hex_faces[f][2]);
  }
  return faces;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Meshes
/// The nodes of face f of a quadratic hex (f a row of outward_hex_faces), in the order of a
/// quadratic quad (VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD): its four corners as
/// outward_hex_faces[f] gives them (counter-clockwise seen from outside), the midpoints of its
/// edges from corner k to corner k + 1, then (27-node hexes) its centre.
inline constexpr std::array<std::array<int, 9>, 6> quadratic_hex_faces = internal::make_quadratic_hex_faces();

/// \ingroup PkgSweepMesher3Meshes
/// The quadratic hexahedral mesh sweep_quadratic() produces: `nodes_per_hex` node indices per
/// hex in VTK's order, the per-node half level and the per-hex layer and volume that the
/// writers carry as data, the volumes' names and the named boundary groups (faces of its hexes,
/// whose nodes quadratic_hex_faces gives). The per-node and per-hex arrays are either empty or
/// of full size.
/// \tparam Point_3_ the point type, `Kernel::Point_3`
template <class Point_3_>
struct Quadratic_hex_mesh {
  /// The point type.
  using Point_3 = Point_3_;
  /// A node index.
  using Index = std::uint32_t;

  /// 20 or 27.
  int nodes_per_hex = 20;
  /// The nodes.
  Bulk_vector<Point_3> points;
  /// nodes_per_hex node indices per hex, in VTK's order (quadratic_hex_node_position).
  std::vector<Index> connectivity;
  /// Per point: its position along the sweep in half levels, 2k on level k and 2k + 1 halfway
  /// between levels k and k + 1 (the sweep's levels 0..r give 0..2r).
  Bulk_vector<std::int32_t> node_half_level;
  /// Per hex: k for the hexes between levels k and k + 1.
  Bulk_vector<std::int32_t> hex_layer;
  /// Per hex: the sweep volume (0 alone).
  Bulk_vector<std::int32_t> hex_volume;
  /// Faces given by hex and row of outward_hex_faces; their nodes are quadratic_hex_faces'.
  std::vector<Boundary_group> boundary_groups;
  /// Per value of hex_volume; empty: "volume_<i>".
  std::vector<std::string> volume_names;

  /// The number of nodes.
  std::size_t number_of_points() const { return points.size(); }
  /// The number of hexes.
  std::size_t number_of_hexes() const { return nodes_per_hex > 0 ? connectivity.size() / std::size_t(nodes_per_hex) : 0; }
  /// The node indices of hex h.
  const Index* hex(std::size_t h) const { return connectivity.data() + h * std::size_t(nodes_per_hex); }
};

} // namespace Sweep_mesher_3

#endif
