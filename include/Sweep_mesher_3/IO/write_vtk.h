// SPDX-License-Identifier: GPL-3.0-or-later
// Legacy VTK (.vtk) writer, DataFile Version 4.2, binary big-endian: the version every VTK
// (ParaView 5.x, VTK 9) and meshio read. Points as double, cells as int, data as SCALARS.
#ifndef SWEEP_MESHER_3_IO_WRITE_VTK_H
#define SWEEP_MESHER_3_IO_WRITE_VTK_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <cstdint>
#include <limits>
#include <string>

namespace Sweep_mesher_3 {
namespace internal {

inline void fill_vtk(Atomic_file& file, const Mesh_arrays& m) {
  const std::size_t n = m.number_of_points, c = m.number_of_cells;
  const std::size_t cell_list_size = c * std::size_t(m.corners + 1);
  auto scalars = [&](const std::string& name, const char* type) {
    file.write("SCALARS ");
    file.write(name);
    file.write(type);
    file.write(" 1\nLOOKUP_TABLE default\n");
  };
  file.write("# vtk DataFile Version 4.2\n");
  file.write(m.dim == 3 ? "Sweep_mesher_3 hexahedral mesh\n" : "Sweep_mesher_3 quadrilateral surface\n");
  file.write("BINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS ");
  file.put_number(n);
  file.write(" double\n");
  for (double x : m.xyz) file.write_big_endian(x);
  file.write("\nCELLS ");
  file.put_number(c);
  file.put(' ');
  file.put_number(cell_list_size);
  file.put('\n');
  const std::int32_t corners = m.corners;
  for (std::size_t i = 0; i < c; ++i) {
    file.write_big_endian(corners);
    for (int k = 0; k < m.corners; ++k)
      file.write_big_endian(std::int32_t(m.connectivity[i * std::size_t(m.corners) + std::size_t(k)]));
  }
  file.write("\nCELL_TYPES ");
  file.put_number(c);
  file.put('\n');
  const std::int32_t type = vtk_cell_type(m);
  for (std::size_t i = 0; i < c; ++i) file.write_big_endian(type);
  file.put('\n');
  // Here rather than after DATASET: meshio files FIELD there as the dataset's own.
  if (!m.field_ints.empty()) {
    file.write("FIELD FieldData ");
    file.put_number(m.field_ints.size());
    file.put('\n');
    for (const auto& [name, value] : m.field_ints) {
      file.write(name);
      file.write(" 1 1 int\n");
      file.write_big_endian(value);
      file.put('\n');
    }
  }
  if (!m.cell_ints.empty() || !m.cell_doubles.empty()) {
    file.write("CELL_DATA ");
    file.put_number(c);
    file.put('\n');
    for (const auto& a : m.cell_ints) {
      scalars(a.name, " int");
      for (std::size_t i = 0; i < c; ++i) file.write_big_endian(a.values[i]);
      file.put('\n');
    }
    for (const auto& a : m.cell_doubles) {
      scalars(a.name, " double");
      for (std::size_t i = 0; i < c; ++i) file.write_big_endian(a.values[i]);
      file.put('\n');
    }
  }
  if (!m.point_ints.empty()) {
    file.write("POINT_DATA ");
    file.put_number(n);
    file.put('\n');
    for (const auto& a : m.point_ints) {
      scalars(a.name, " int");
      for (std::size_t i = 0; i < n; ++i) file.write_big_endian(a.values[i]);
      file.put('\n');
    }
  }
}

inline void write_vtk_arrays(const std::string& path, const Mesh_arrays& m) {
  // Version 4.2 counts the cell list in 32-bit ints (the boundary's list is shorter).
  if (m.number_of_cells * std::size_t(m.corners + 1) > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': too many cells for legacy VTK, write .vtu instead");
  write_with_boundary_file(path, boundary_file_path(path), m, fill_vtk);
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as legacy binary .vtk (DataFile Version 4.2, big-endian), with the
/// same data as write_vtu(), and its boundary groups, if any, to boundary_file_path(path)
/// (mesh.vtk -> mesh_boundary.vtk).
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`: a
/// non-finite point, a data array of the wrong size or name, a volume or group name that is not
/// valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then. A mesh too
/// large for the format's 32-bit cell list is refused (`invalid_argument`): write .vtu instead.
template <class Point>
void write_vtk(const std::string& path, const Hex_mesh<Point>& mesh, const Cell_data& cell_data = {}) {
  internal::write_vtk_arrays(path, internal::hex_mesh_arrays(mesh, cell_data));
}

} // namespace Sweep_mesher_3

#endif
