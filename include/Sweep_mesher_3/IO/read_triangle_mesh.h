// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a triangulated cap (a disk, possibly with holes) from OFF (own parser, an error for
// every way the file can be wrong) or STL / PLY / OBJ (CGAL's polygon soup readers) into a
// CGAL::Surface_mesh, then checks it as Triangle_mesh_surface_3 needs it.
#ifndef SWEEP_MESHER_3_IO_READ_TRIANGLE_MESH_H
#define SWEEP_MESHER_3_IO_READ_TRIANGLE_MESH_H

#include <Sweep_mesher_3/internal/off_soup.h>
#include <Sweep_mesher_3/surfaces/Triangle_mesh_surface_3.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

using Soup_point = CGAL::Simple_cartesian<double>::Point_3;

inline void read_off_soup(const std::string& path, std::istream& in, std::vector<Soup_point>& points,
                          std::vector<std::vector<std::size_t>>& faces) {
  Off_soup soup = read_off_soup(path, in);
  for (const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  faces = std::move(soup.faces);
}

inline std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// The triangle mesh of `points` and `faces` (indices into points), checked by
/// check_triangle_disk_mesh(): a cap for Triangle_mesh_surface_3.
/// \throws Sweep_error (`Error_code::invalid_mesh`), the message starting with `what` (e.g. the
/// file), on no vertices or faces, a NaN vertex, a face that is not a triangle, refers to a
/// missing vertex or repeats one, a non-manifold or inconsistently oriented mesh, an isolated
/// vertex, or a mesh that is not a disk with holes.
template <class Kernel>
CGAL::Surface_mesh<typename Kernel::Point_3>
triangle_mesh_from_soup(const std::vector<internal::Soup_point>& points,
                        const std::vector<std::vector<std::size_t>>& faces, const std::string& what) {
  using FT = typename Kernel::FT;
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_mesh, what + ": " + m); };
  if (points.empty()) fail("the mesh has no vertices");
  if (faces.empty()) fail("the mesh has no faces");
  Mesh mesh;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      fail("vertex " + std::to_string(i) + " has a NaN or infinite co-ordinate");
    mesh.add_vertex(typename Kernel::Point_3(FT(p.x()), FT(p.y()), FT(p.z())));
  }
  std::vector<bool> used(points.size(), false);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    const std::string name = "face " + std::to_string(f);
    if (face.size() != 3)
      fail(name + " has " + std::to_string(face.size()) +
           " vertices; only triangles are accepted (triangulate the mesh first)");
    for (std::size_t i : face) {
      if (i >= points.size()) fail(name + " refers to vertex " + std::to_string(i) + ", outside 0.." + std::to_string(points.size() - 1));
      used[i] = true;
    }
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) fail(name + " repeats a vertex");
    using V = typename Mesh::Vertex_index;
    if (mesh.add_face(V(std::uint32_t(face[0])), V(std::uint32_t(face[1])), V(std::uint32_t(face[2]))) == Mesh::null_face())
      fail(name + " makes the mesh non-manifold: one of its edges already has two faces, or it is oriented "
                  "against its neighbours");
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!used[i]) fail("vertex " + std::to_string(i) + " belongs to no face (an isolated vertex)");
  check_triangle_disk_mesh<Kernel>(mesh, what);
  return mesh;
}

namespace internal {

// The polygon soup of `path` (.off, .stl, .ply, .obj), with the errors read_triangle_mesh lists.
inline void read_triangle_soup(const std::string& path, std::vector<Soup_point>& points,
                               std::vector<std::vector<std::size_t>>& faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': " + std::strerror(errno));
  const std::string ext = lower_extension(path);
  if (ext == "off") {
    read_off_soup(path, in, points, faces);
  } else if (ext == "stl" || ext == "ply" || ext == "obj") {
    in.seekg(0, std::ios::end);
    if (in.tellg() == 0) throw Sweep_error(Error_code::parse_error, "'" + path + "': the file is empty");
    in.close();
    if (!CGAL::IO::read_polygon_soup(path, points, faces) || points.empty() || faces.empty())
      throw Sweep_error(Error_code::parse_error, "'" + path + "': not a valid " + ext +
                                                   " file (CGAL's reader rejected it or found no faces)");
  } else {
    throw Sweep_error(Error_code::invalid_argument, "'" + path + "': unknown mesh format '" + ext +
                                                       "'; expected .off, .stl, .ply or .obj");
  }
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Reads `path` (.off, .stl, .ply, .obj) as a triangulated disk with holes: OFF by the
/// package's own parser, an error for every way the file can be wrong; STL, PLY and OBJ by
/// CGAL's polygon soup readers.
/// \throws Sweep_error with `Error_code::io_error` (cannot open), `parse_error` (not the format,
/// truncated, NaN), `invalid_argument` (an unknown extension) or `invalid_mesh` (not triangles,
/// non-manifold, isolated vertices, closed, several pieces, handles), the message starting with
/// the path.
template <class Kernel>
CGAL::Surface_mesh<typename Kernel::Point_3> read_triangle_mesh(const std::string& path) {
  std::vector<internal::Soup_point> points;
  std::vector<std::vector<std::size_t>> faces;
  internal::read_triangle_soup(path, points, faces);
  return triangle_mesh_from_soup<Kernel>(points, faces, "'" + path + "'");
}

} // namespace Sweep_mesher_3

#endif
