// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a triangulated cap (a disk, possibly with holes) from OFF (own parser, an error for
// every way the file can be wrong) or STL / PLY / OBJ (CGAL's polygon soup readers) into a
// CGAL::Surface_mesh, then checks it as Triangle_mesh_surface_3 needs it.
#ifndef SWEEP_MESHER_3_IO_READ_TRIANGLE_MESH_H
#define SWEEP_MESHER_3_IO_READ_TRIANGLE_MESH_H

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

// OFF: "OFF", vertex, face and edge counts, x y z per vertex, then "n i_1 .. i_n" per face;
// '#' starts a comment.
inline void read_off_soup(const std::string& path, std::istream& in, std::vector<Soup_point>& points,
                          std::vector<std::vector<std::size_t>>& faces) {
  const auto fail = [&](const std::string& what) { throw Sweep_error(Error_code::parse_error, "'" + path + "': " + what); };
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string w;
    while (words >> w) tokens.push_back(w);
  }
  if (in.bad()) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': read error");
  if (tokens.empty()) fail("the file is empty");
  std::size_t at = 0;
  const std::string header = tokens[at++];
  if (header != "OFF") fail("not an OFF file: it starts with '" + header.substr(0, 40) + "', expected OFF");
  const auto integer = [&](const std::string& what) -> long {
    if (at >= tokens.size()) fail("the file ends before " + what + " (truncated?)");
    const std::string& t = tokens[at++];
    long value = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("expected an integer for " + what + ", found '" + t + "'");
    return value;
  };
  const auto real = [&](const std::string& what) -> double {
    if (at >= tokens.size()) fail("the file ends before " + what + " (truncated?)");
    const std::string& t = tokens[at++];
    char* end = nullptr;
    const double value = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size()) fail("expected a number for " + what + ", found '" + t + "'");
    if (!std::isfinite(value)) fail(what + " is NaN or infinite");
    return value;
  };
  const long nv = integer("the vertex count"), nf = integer("the face count");
  integer("the edge count");
  if (nv < 0 || nf < 0) fail("negative vertex or face count");
  for (long i = 0; i < nv; ++i) {
    const std::string name = "vertex " + std::to_string(i);
    if (at >= tokens.size()) fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated)");
    const double x = real(name + "'s x"), y = real(name + "'s y"), z = real(name + "'s z");
    points.emplace_back(x, y, z);
  }
  for (long f = 0; f < nf; ++f) {
    const std::string name = "face " + std::to_string(f);
    if (at >= tokens.size()) fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated)");
    const long degree = integer(name + "'s vertex count");
    if (degree < 1) fail(name + " has " + std::to_string(degree) + " vertices");
    faces.emplace_back();
    for (long c = 0; c < degree; ++c) {
      const long index = integer(name + "'s vertex " + std::to_string(c));
      if (index < 0 || index >= nv)
        fail(name + " refers to vertex " + std::to_string(index) + ", outside 0.." + std::to_string(nv - 1));
      faces.back().push_back(std::size_t(index));
    }
  }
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

// The triangle mesh of `points` and `faces` (indices into points), checked by
// check_triangle_disk_mesh; every error names `what` (e.g. the file) and the problem.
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

// Reads `path` (.off, .stl, .ply, .obj) as a triangulated disk with holes. Errors:
// Sweep_error with io_error (cannot open), parse_error (not the format, truncated, NaN) or
// invalid_mesh (not triangles, non-manifold, isolated vertices, closed, several pieces,
// handles), the message starting with the path.
template <class Kernel>
CGAL::Surface_mesh<typename Kernel::Point_3> read_triangle_mesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': " + std::strerror(errno));
  const std::string ext = internal::lower_extension(path);
  std::vector<internal::Soup_point> points;
  std::vector<std::vector<std::size_t>> faces;
  if (ext == "off") {
    internal::read_off_soup(path, in, points, faces);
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
  return triangle_mesh_from_soup<Kernel>(points, faces, "'" + path + "'");
}

} // namespace Sweep_mesher_3

#endif
