// SPDX-License-Identifier: GPL-3.0-or-later
// Medit (.mesh) writer, ASCII MeshVersionFormatted 2 (double precision): vertices with
// reference = level, hexahedra with reference = volume + 1. Medit numbers a hexahedron's
// corners as VTK does (bottom face 1-4, then the nodes above them; meshio and Gmsh both read
// it without reordering), so the connectivity is written as is, 1-based.
#ifndef SWEEP_MESHER_3_IO_WRITE_MEDIT_H
#define SWEEP_MESHER_3_IO_WRITE_MEDIT_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <cstdint>
#include <string>

namespace Sweep_mesher_3 {
namespace internal {

inline void write_medit_arrays(const std::string& path, const Mesh_arrays& m) {
  const std::size_t n = m.number_of_points, c = m.number_of_cells;
  const std::size_t corners = std::size_t(m.corners);
  write_file_atomically(path, [&](Atomic_file& file) {
    file.write("MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n");
    file.put_number(n);
    file.put('\n');
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) {
        file.put_number(m.xyz[3 * i + std::size_t(d)]);
        file.put(' ');
      }
      file.put_number(m.point_ref != nullptr ? m.point_ref[i] : 0);
      file.put('\n');
    }
    file.write(m.corners == 8 ? "\nHexahedra\n" : "\nQuadrilaterals\n");
    file.put_number(c);
    file.put('\n');
    for (std::size_t i = 0; i < c; ++i) {
      for (std::size_t k = 0; k < corners; ++k) {
        file.put_number(std::uint64_t(m.connectivity[i * corners + k]) + 1);
        file.put(' ');
      }
      file.put_number(std::int64_t(m.region != nullptr ? m.region[i] : 0) + 1);
      file.put('\n');
    }
    file.write("\nEnd\n");
  });
}

} // namespace internal

// Writes `mesh` to `path` as Medit .mesh. The format has no slot for "layer" or extra cell
// data; those are dropped.
template <class Point>
void write_medit(const std::string& path, const Hex_mesh<Point>& mesh) {
  internal::write_medit_arrays(path, internal::hex_mesh_arrays(mesh, {}));
}

} // namespace Sweep_mesher_3

#endif
