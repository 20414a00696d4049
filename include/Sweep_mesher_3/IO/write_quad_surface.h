// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of a quadrilateral surface (a cap mesh, one level of a sweep) in the formats of the
// hexahedral writers, plus plain OFF, chosen by extension: .vtu, .vtk, .msh (type 3), .mesh, .off.
#ifndef SWEEP_MESHER_3_IO_WRITE_QUAD_SURFACE_H
#define SWEEP_MESHER_3_IO_WRITE_QUAD_SURFACE_H

#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/IO/write_medit.h>
#include <Sweep_mesher_3/IO/write_msh.h>
#include <Sweep_mesher_3/IO/write_vtk.h>
#include <Sweep_mesher_3/IO/write_vtu.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

inline void write_off_arrays(const std::string& path, const Mesh_arrays& m) {
  const std::size_t corners = std::size_t(m.corners);
  write_file_atomically(path, [&](Atomic_file& file) {
    file.write("OFF\n");
    file.put_number(m.number_of_points);
    file.put(' ');
    file.put_number(m.number_of_cells);
    file.write(" 0\n");
    for (std::size_t i = 0; i < m.number_of_points; ++i) {
      file.put_number(m.xyz[3 * i]);
      file.put(' ');
      file.put_number(m.xyz[3 * i + 1]);
      file.put(' ');
      file.put_number(m.xyz[3 * i + 2]);
      file.put('\n');
    }
    for (std::size_t i = 0; i < m.number_of_cells; ++i) {
      file.put_number(corners);
      for (std::size_t k = 0; k < corners; ++k) {
        file.put(' ');
        file.put_number(m.connectivity[i * corners + k]);
      }
      file.put('\n');
    }
  });
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes the quad surface of `points` and `quads` (corner indices into `points`,
/// counter-clockwise seen from the side the normal points to; e.g. a level_surface()) with
/// integer `point_data` (e.g. {"level", ...}) in the format the extension names: .vtu, .vtk,
/// .msh (quads of type 3), .mesh or .off. Medit stores the first point array as the vertex
/// reference; OFF stores no data. MSH puts all quads in one surface entity and physical group
/// "surface_0".
/// \throws Sweep_error (`Error_code::invalid_argument`) on an unknown extension, a non-finite
/// point or a data array of the wrong size or name; `invalid_mesh` on a corner index out of
/// range; `io_error` when the file cannot be written.
template <class Points>
void write_quad_surface(const std::string& path, const Points& points,
                        const std::vector<std::array<std::uint32_t, 4>>& quads,
                        const Point_data& point_data = {},
                        Msh_encoding encoding = Msh_encoding::binary) {
  const std::string extension = internal::lower_case_extension(path);
  if (extension != ".vtu" && extension != ".vtk" && extension != ".msh" && extension != ".mesh" &&
      extension != ".off")
    internal::unknown_extension(path, ".vtu, .vtk, .msh, .mesh, .off");
  const internal::Mesh_arrays arrays = internal::quad_surface_arrays(points, quads, point_data);
  if (extension == ".vtu") internal::write_vtu_arrays(path, arrays);
  else if (extension == ".vtk") internal::write_vtk_arrays(path, arrays);
  else if (extension == ".msh") internal::write_msh_arrays(path, arrays, encoding);
  else if (extension == ".mesh") internal::write_medit_arrays(path, arrays);
  else internal::write_off_arrays(path, arrays);
}

/// \ingroup PkgSweepMesher3IO
/// Writes a quad CGAL::Surface_mesh (e.g. a Quad_mesh cap) through write_quad_surface(); the
/// point data is indexed in the order of mesh.vertices().
/// \throws Sweep_error (`Error_code::invalid_mesh`) on a face that is not a quad, and as
/// write_quad_surface() does.
template <class Point>
void write_quad_mesh(const std::string& path, const CGAL::Surface_mesh<Point>& mesh,
                     const Point_data& point_data = {},
                     Msh_encoding encoding = Msh_encoding::binary) {
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<Point> points;
  points.reserve(mesh.number_of_vertices());
  std::vector<std::uint32_t> number(mesh.num_vertices());  // indexed by Vertex_index, removed ones included
  for (typename Mesh::Vertex_index v : mesh.vertices()) {
    number[std::size_t(v)] = std::uint32_t(points.size());
    points.push_back(mesh.point(v));
  }
  std::vector<std::array<std::uint32_t, 4>> quads;
  quads.reserve(mesh.number_of_faces());
  for (typename Mesh::Face_index f : mesh.faces()) {
    if (mesh.degree(f) != 4)
      throw Sweep_error(Error_code::invalid_mesh,
                        "cannot write '" + path + "': face " + std::to_string(std::size_t(f)) +
                            " has " + std::to_string(mesh.degree(f)) + " vertices, not 4");
    std::array<std::uint32_t, 4> quad;
    std::size_t k = 0;
    for (typename Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      quad[k++] = number[std::size_t(v)];
    quads.push_back(quad);
  }
  write_quad_surface(path, points, quads, point_data, encoding);
}

} // namespace Sweep_mesher_3

#endif
