// SPDX-License-Identifier: GPL-3.0-or-later
// The hexahedral mesh a sweep produces: flat arrays of points and of 8 node indices per hex in
// VTK order (P0..P3 the bottom face counter-clockwise seen from above, P4..P7 above them),
// with the per-node level and per-hex layer and volume that the writers carry as data, the
// volumes' names and the named boundary groups (caps, sides, interfaces) solvers apply conditions on.
#ifndef SWEEP_MESHER_3_HEX_MESH_H
#define SWEEP_MESHER_3_HEX_MESH_H

#include <Sweep_mesher_3/internal/Bulk_allocator.h>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Meshes
/// The faces of a hex as node positions in it, each counter-clockwise seen from outside a
/// positively oriented hex: bottom, top, then the sides over bottom edges 0-1, 1-2, 2-3, 3-0.
/// `Hex_face::face` is a row of this table.
inline constexpr int outward_hex_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// \ingroup PkgSweepMesher3Meshes
/// Face `face` (a row of outward_hex_faces) of hex `hex`.
struct Hex_face {
  std::uint32_t hex = 0;  ///< the hex's index in Hex_mesh::hexes
  std::uint8_t face = 0;  ///< 0 to 5, a row of outward_hex_faces
  /// The same face of the same hex.
  friend bool operator==(const Hex_face& a, const Hex_face& b) { return a.hex == b.hex && a.face == b.face; }
};

/// \ingroup PkgSweepMesher3Meshes
/// A named set of boundary (or interface) faces: a cap, a linking side, a B-rep face, an
/// interface between two volumes. Each face is given by a hex and one of its outward faces.
/// The writers make one Gmsh physical group, OpenFOAM patch, Exodus side set or Abaqus surface
/// of each.
struct Boundary_group {
  /// What the group is: the source or target cap of a volume, a linking side (one chain of one
  /// loop), an interface (a cap or side shared by two volumes of an assembly), a face of a
  /// boundary representation, or anything else.
  enum class Kind { source_cap, target_cap, linking_side, interface, brep_face, other };
  std::string name;  ///< unique in the mesh, as solver_name() makes it
  Kind kind = Kind::other;  ///< what the group is
  std::vector<Hex_face> faces;  ///< the faces, each once
};

/// \ingroup PkgSweepMesher3Meshes
/// `name` as every writer and solver takes it (Gmsh physical names, OpenFOAM patches, Exodus
/// and Abaqus names): each character other than a letter, a digit, '_' or '-' becomes '_', a
/// name that does not begin with a letter gets "g_" before it, and at most 64 characters stay.
/// The sweep names its groups and volumes this way, so "plate 1" becomes "plate_1".
inline std::string solver_name(const std::string& name) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  std::string out;
  for (char c : name) out += letter(c) || (c >= '0' && c <= '9') || c == '-' ? c : '_';
  if (out.empty() || !letter(out[0])) out = "g_" + out;
  return out.substr(0, 64);
}

/// \ingroup PkgSweepMesher3Meshes
/// The hexahedral mesh a sweep produces: flat arrays of points and of 8 node indices per hex
/// in VTK order (P0..P3 the bottom face counter-clockwise seen from above, P4..P7 above them;
/// positively oriented when sweep() made it), the per-node level and the per-hex layer and
/// volume that the writers carry as data, the volumes' names and the named boundary groups.
/// The arrays are `Bulk_vector`s: `std::vector`s whose large blocks sit on huge pages. The
/// per-node and per-hex arrays are either empty or of full size.
/// \tparam Point_3_ the point type, `Kernel::Point_3`
template <class Point_3_>
struct Hex_mesh {
  using Point_3 = Point_3_;  ///< the point type
  using Index = std::uint32_t;  ///< a node index: at most 2^32 - 1 nodes
  using Hexahedron = std::array<Index, 8>;  ///< 8 node indices in VTK order

  // Bulk_vector: a std::vector whose large blocks sit on huge pages (internal/Bulk_allocator.h).
  Bulk_vector<Point_3> points;  ///< the nodes, in the user's units
  Bulk_vector<Hexahedron> hexes;  ///< the hexahedra
  Bulk_vector<std::int32_t> node_level;  ///< per point: 0 on the source cap, r on the target cap (a ring: 0 to r - 1)
  Bulk_vector<std::int32_t> hex_layer;   ///< per hex: k for the hexes between levels k and k+1
  Bulk_vector<std::int32_t> hex_volume;  ///< per hex: the sweep volume of an assembly (0 alone)
  /// The named boundary groups: names unique in the mesh, ignoring case (the writers check).
  std::vector<Boundary_group> boundary_groups;
  std::vector<std::string> volume_names;  ///< per value of hex_volume; empty: "volume_<i>"

  std::size_t number_of_points() const { return points.size(); }  ///< `points.size()`
  std::size_t number_of_hexes() const { return hexes.size(); }  ///< `hexes.size()`
};

} // namespace Sweep_mesher_3

#endif
