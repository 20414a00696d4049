// SPDX-License-Identifier: GPL-3.0-or-later
// Quad meshes in OFF files that keep each vertex's (u,v): written as STOFF ("x y z u v" per
// vertex) when the mesh has a "v:uv" map, read from OFF or STOFF with an error for each way
// a file can be wrong. Only quadrilateral faces are accepted.
#ifndef SWEEP_MESHER_3_IO_QUAD_MESH_OFF_H
#define SWEEP_MESHER_3_IO_QUAD_MESH_OFF_H

#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/internal/atomic_file.h>
#include <Sweep_mesher_3/internal/off_soup.h>
#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as STOFF ("x y z u v" per vertex) when it has a "v:uv" map, else as
/// OFF; vertices numbered in the order of mesh.vertices(), co-ordinates as the shortest text
/// that reads back as the same double. read_quad_mesh_off() reads it back.
/// \throws Sweep_error (`Error_code::io_error`) on a NaN co-ordinate or a file that cannot be
/// written; nothing is left on disk then.
template <class Kernel>
void write_quad_mesh_off(const std::string& path, const Quad_mesh<Kernel>& mesh) {
  const auto uv = mesh.template property_map<typename Quad_mesh<Kernel>::Vertex_index, typename Kernel::Point_2>("v:uv");
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  std::size_t next = 0;
  for (auto v : mesh.vertices()) index[std::size_t(v)] = next++;
  internal::write_file_atomically(path, [&](internal::Atomic_file& file) {
    const auto number = [&](double x) {
      if (!std::isfinite(x))
        throw Sweep_error(Error_code::io_error, "cannot write '" + path + "': a co-ordinate is NaN or infinite");
      char buffer[32];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
      file.write(std::string_view(buffer, std::size_t(end - buffer)));
    };
    file.write(uv.second ? "STOFF\n" : "OFF\n");
    file.write(std::to_string(mesh.number_of_vertices()) + " " + std::to_string(mesh.number_of_faces()) + " 0\n");
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      number(CGAL::to_double(p.x())); file.write(" ");
      number(CGAL::to_double(p.y())); file.write(" ");
      number(CGAL::to_double(p.z()));
      if (uv.second) {
        file.write(" "); number(CGAL::to_double(uv.first[v].x()));
        file.write(" "); number(CGAL::to_double(uv.first[v].y()));
      }
      file.write("\n");
    }
    for (auto f : mesh.faces()) {
      file.write(std::to_string(mesh.degree(f)));
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) file.write(" " + std::to_string(index[std::size_t(v)]));
      file.write("\n");
    }
  });
}

/// \ingroup PkgSweepMesher3IO
/// Reads an OFF or STOFF quad mesh. With STOFF the (u,v) go to "v:uv"; with plain OFF the
/// mesh has no "v:uv" map (`*has_uv` tells, when given). read_source_mesh() gives a plain OFF
/// mesh its (u,v).
/// \throws Sweep_error `Error_code::io_error` when the file cannot be read, `parse_error`,
/// the message starting with the path, on a malformed file, a face that is not a quad or repeats
/// a vertex, a non-manifold or inconsistently oriented mesh, or an isolated vertex.
template <class Kernel>
Quad_mesh<Kernel> read_quad_mesh_off(const std::string& path, bool* has_uv = nullptr) {
  using FT = typename Kernel::FT;
  const auto fail = [&](const std::string& what) {
    throw Sweep_error(Error_code::parse_error, "'" + path + "': " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': " + std::strerror(errno));
  const internal::Off_soup soup = internal::read_off_soup(path, in);

  Quad_mesh<Kernel> mesh;
  auto uv = soup.has_uv ? uv_map<Kernel>(mesh)
                        : typename Quad_mesh<Kernel>::template Property_map<typename Quad_mesh<Kernel>::Vertex_index,
                                                                             typename Kernel::Point_2>();
  std::vector<typename Quad_mesh<Kernel>::Vertex_index> vertices;
  vertices.reserve(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const auto& p = soup.points[i];
    const auto v = mesh.add_vertex(typename Kernel::Point_3(FT(p[0]), FT(p[1]), FT(p[2])));
    if (soup.has_uv) uv[v] = typename Kernel::Point_2(FT(soup.uv[i][0]), FT(soup.uv[i][1]));
    vertices.push_back(v);
  }
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::string name = "face " + std::to_string(f);
    const auto& face = soup.faces[f];
    if (face.size() != 4)
      fail(name + " has " + std::to_string(face.size()) + " vertices; only quadrilaterals are accepted");
    std::array<typename Quad_mesh<Kernel>::Vertex_index, 4> corners;
    for (int c = 0; c < 4; ++c) corners[c] = vertices[face[c]];
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (corners[a] == corners[b]) fail(name + " repeats a vertex");
    if (mesh.add_face(corners[0], corners[1], corners[2], corners[3]) == Quad_mesh<Kernel>::null_face())
      fail(name + " makes the mesh non-manifold: an edge already has two faces, or it is oriented "
                  "against its neighbours");
  }
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) fail("vertex " + std::to_string(std::size_t(v)) + " belongs to no face");
  for (auto v : mesh.vertices()) {
    // A vertex where two fans of faces meet (a pinched boundary) has two border halfedges.
    int border = 0;
    for (auto h : CGAL::halfedges_around_target(v, mesh)) border += mesh.is_border(h) ? 1 : 0;
    if (border > 1) fail("vertex " + std::to_string(std::size_t(v)) + " is non-manifold: the faces around it do not form one fan");
  }
  if (has_uv) *has_uv = soup.has_uv;
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
