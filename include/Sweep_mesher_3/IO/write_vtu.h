// SPDX-License-Identifier: GPL-3.0-or-later
// VTK XML UnstructuredGrid (.vtu) writer: raw appended binary with UInt64 block headers,
// Float64 points, Int64 connectivity and offsets (vtkIdType: ParaView reads them unconverted),
// Int32 point/cell data and Float64 extra cell data.
#ifndef SWEEP_MESHER_3_IO_WRITE_VTU_H
#define SWEEP_MESHER_3_IO_WRITE_VTU_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

// The XML header of a .vtu whose appended block holds, in this order, the points, the
// connectivity, offsets and types, then the named point and cell arrays: fill_vtu() and the
// streamed sweep (stream_sweep.h) write the blocks after it, a UInt64 byte count each.
inline void write_vtu_header(Atomic_file& file, std::uint64_t n, std::uint64_t c, std::uint64_t corners,
                             const std::vector<std::string>& point_ints, const std::vector<std::string>& cell_ints,
                             const std::vector<std::string>& cell_doubles,
                             const std::vector<std::pair<std::string, std::int32_t>>& field_ints) {
  const std::uint64_t block = sizeof(std::uint64_t);
  const std::uint64_t points_at = 0, connectivity_at = points_at + block + 24 * n;
  const std::uint64_t offsets_at = connectivity_at + block + 8 * corners * c, types_at = offsets_at + block + 8 * c;
  std::uint64_t next = types_at + block + c;
  const auto declare = [&](const char* type, const std::string& name, int components, std::uint64_t offset) {
    file.write("        <DataArray type=\"");
    file.write(type);
    file.write("\" Name=\"");
    file.write(name);
    if (components != 1) {
      file.write("\" NumberOfComponents=\"");
      file.put_number(components);
    }
    file.write("\" format=\"appended\" offset=\"");
    file.put_number(offset);
    file.write("\"/>\n");
  };
  const auto declare_next = [&](const char* type, const std::string& name, std::uint64_t bytes) {
    declare(type, name, 1, next);
    next += block + bytes;
  };
  file.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"");
  file.write(host_is_little_endian() ? "LittleEndian" : "BigEndian");
  file.write("\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
  if (!field_ints.empty()) {
    file.write("    <FieldData>\n");
    for (const auto& [name, value] : field_ints) {
      file.write("      <DataArray type=\"Int32\" Name=\"");
      file.write(name);
      file.write("\" NumberOfTuples=\"1\" format=\"ascii\">");
      file.put_number(value);
      file.write("</DataArray>\n");
    }
    file.write("    </FieldData>\n");
  }
  file.write("    <Piece NumberOfPoints=\"");
  file.put_number(n);
  file.write("\" NumberOfCells=\"");
  file.put_number(c);
  file.write("\">\n      <PointData>\n");
  for (const auto& name : point_ints) declare_next("Int32", name, 4 * n);
  file.write("      </PointData>\n      <CellData>\n");
  for (const auto& name : cell_ints) declare_next("Int32", name, 4 * c);
  for (const auto& name : cell_doubles) declare_next("Float64", name, 8 * c);
  file.write("      </CellData>\n      <Points>\n");
  declare("Float64", "Points", 3, points_at);
  file.write("      </Points>\n      <Cells>\n");
  declare("Int64", "connectivity", 1, connectivity_at);
  declare("Int64", "offsets", 1, offsets_at);
  declare("UInt8", "types", 1, types_at);
  file.write("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
             "  <AppendedData encoding=\"raw\">\n   _");
}

// The offsets and types blocks of c cells of `corners` nodes and VTK type `type`.
inline void write_vtu_offsets_and_types(Atomic_file& file, std::uint64_t c, std::uint64_t corners, unsigned char type) {
  file.write_native(std::uint64_t(8 * c));
  for (std::uint64_t i = 1; i <= c; ++i) file.write_native(std::int64_t(corners * i));
  file.write_native(std::uint64_t(c));
  for (std::uint64_t i = 0; i < c; ++i) file.write(&type, 1);
}

// Readers (meshio) find the end of the raw block at the last newline before the tag.
inline void write_vtu_end(Atomic_file& file) { file.write("\n  </AppendedData>\n</VTKFile>\n"); }

template <class T>
std::vector<std::string> array_names(const std::vector<Named_array<T>>& arrays) {
  std::vector<std::string> names;
  for (const auto& a : arrays) names.push_back(a.name);
  return names;
}

inline void fill_vtu(Atomic_file& file, const Mesh_arrays& m) {
  const std::uint64_t n = m.number_of_points, c = m.number_of_cells;
  const std::uint64_t corners = std::uint64_t(m.corners);
  write_vtu_header(file, n, c, corners, array_names(m.point_ints), array_names(m.cell_ints),
                   array_names(m.cell_doubles), m.field_ints);
  file.write_native(std::uint64_t(24 * n));
  file.write(m.xyz.data(), 24 * n);
  file.write_native(std::uint64_t(8 * corners * c));
  for (std::uint64_t i = 0; i < corners * c; ++i) file.write_native(std::int64_t(m.connectivity[i]));
  write_vtu_offsets_and_types(file, c, corners, vtk_cell_type(m));
  for (const auto& a : m.point_ints) {
    file.write_native(std::uint64_t(4 * n));
    file.write(a.values, 4 * n);
  }
  for (const auto& a : m.cell_ints) {
    file.write_native(std::uint64_t(4 * c));
    file.write(a.values, 4 * c);
  }
  for (const auto& a : m.cell_doubles) {
    file.write_native(std::uint64_t(8 * c));
    file.write(a.values, 8 * c);
  }
  write_vtu_end(file);
}

// Writes `m` to `path` and its boundary groups, if any, to boundary_file_path(path).
inline void write_vtu_arrays(const std::string& path, const Mesh_arrays& m) {
  write_with_boundary_file(path, boundary_file_path(path), m, fill_vtu);
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as VTK XML (.vtu, raw appended binary), with point data "level" and
/// cell data "layer", "volume" (those present) and `cell_data`. When the mesh has boundary
/// groups, their faces go to a quad surface beside it, boundary_file_path(path) (mesh.vtu ->
/// mesh_boundary.vtu), with cell data "group" (the index in boundary_groups) and "hex", point
/// data "node_id" (the node's index in the hex mesh) and field data naming the groups (array
/// "<name>" = index). Both files appear only once both are complete.
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`:
/// a non-finite point, a data array of the wrong size or name, a volume or group name that is
/// not valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then.
template <class Point>
void write_vtu(const std::string& path, const Hex_mesh<Point>& mesh, const Cell_data& cell_data = {}) {
  internal::write_vtu_arrays(path, internal::hex_mesh_arrays(mesh, cell_data));
}

} // namespace Sweep_mesher_3

#endif
