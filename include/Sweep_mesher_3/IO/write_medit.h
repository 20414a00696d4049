// SPDX-License-Identifier: GPL-3.0-or-later
// Medit (.mesh) writer, ASCII MeshVersionFormatted 2 (double precision): vertices with
// reference = level, hexahedra with reference = volume + 1, the boundary groups' faces as
// quadrilaterals with reference = group + 1. Medit numbers a hexahedron's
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
  if (!m.linear())
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': the Medit writer takes linear hexahedra and quads only, not " +
                          std::to_string(m.corners) + "-node cells; write .vtu, .vtk, .msh, .inp or .exo");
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
    file.put('\n');
    if (m.dim == 3)
      for (std::size_t r = 0; r < m.region_names.size(); ++r) {
        file.write("# volume ");
        file.put_number(r + 1);
        file.write(": ");
        file.write(m.region_names[r]);
        file.put('\n');
      }
    file.write(m.dim == 3 ? "Hexahedra\n" : "Quadrilaterals\n");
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
    // The boundary groups as quads of reference g + 1; the format has no names, so comments
    // (which readers skip) say which is which.
    const Face_groups& groups = m.groups;
    if (groups.size() > 0) {
      file.write("\n");
      for (std::size_t g = 0; g < groups.size(); ++g) {
        file.write("# boundary group ");
        file.put_number(g + 1);
        file.write(": ");
        file.write(groups.names[g]);
        file.put('\n');
      }
      file.write("Quadrilaterals\n");
      file.put_number(groups.number_of_faces());
      file.put('\n');
      for (std::size_t g = 0; g < groups.size(); ++g)
        for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
          for (std::uint32_t v : groups.quads[f]) {
            file.put_number(std::uint64_t(v) + 1);
            file.put(' ');
          }
          file.put_number(g + 1);
          file.put('\n');
        }
    }
    file.write("\nEnd\n");
  });
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as Medit .mesh (ASCII, MeshVersionFormatted 2): vertices with
/// reference = level, hexahedra with reference = volume + 1, the boundary groups' faces as
/// quadrilaterals with reference = group + 1. The format has no slot for "layer", extra cell
/// data or names; those are dropped, the groups' and volumes' names kept in comments only.
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`:
/// a non-finite point, a data array of the wrong size or name, a volume or group name that is
/// not valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then.
template <class Point>
void write_medit(const std::string& path, const Hex_mesh<Point>& mesh) {
  internal::write_medit_arrays(path, internal::hex_mesh_arrays(mesh, {}));
}

} // namespace Sweep_mesher_3

#endif
