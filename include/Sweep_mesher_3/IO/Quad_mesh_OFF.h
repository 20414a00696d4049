// SPDX-License-Identifier: GPL-3.0-or-later
// Quad meshes in OFF files that keep each vertex's (u,v): written as STOFF ("x y z u v" per
// vertex) when the mesh has a "v:uv" map, read from OFF or STOFF with an error for each way
// a file can be wrong. Only quadrilateral faces are accepted.
#ifndef SWEEP_MESHER_3_IO_QUAD_MESH_OFF_H
#define SWEEP_MESHER_3_IO_QUAD_MESH_OFF_H

#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/internal/atomic_file.h>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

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

// Reads an OFF or STOFF quad mesh. With STOFF the (u,v) go to "v:uv"; with plain OFF the
// mesh has no "v:uv" map (has_uv tells).
template <class Kernel>
Quad_mesh<Kernel> read_quad_mesh_off(const std::string& path, bool* has_uv = nullptr) {
  using FT = typename Kernel::FT;
  const auto fail = [&](const std::string& what) {
    throw Sweep_error(Error_code::parse_error, "'" + path + "': " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': " + std::strerror(errno));
  // Tokens with comments (# to the end of the line) removed.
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
  std::string header = tokens[at++];
  const bool st = header == "STOFF";
  if (header != "OFF" && !st)
    fail("not an OFF file: it starts with '" + header.substr(0, 40) + "', expected OFF or STOFF");
  const auto integer = [&](const std::string& what) -> long {
    if (at >= tokens.size()) fail("the file ends before " + what);
    const std::string& t = tokens[at++];
    long value = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("expected an integer for " + what + ", found '" + t + "'");
    return value;
  };
  const auto real = [&](const std::string& what) -> double {
    if (at >= tokens.size()) fail("the file ends before " + what);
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
  if (nv == 0 || nf == 0) fail("the mesh has no " + std::string(nv == 0 ? "vertices" : "faces"));

  Quad_mesh<Kernel> mesh;
  auto uv = st ? uv_map<Kernel>(mesh) : typename Quad_mesh<Kernel>::template Property_map<typename Quad_mesh<Kernel>::Vertex_index, typename Kernel::Point_2>();
  std::vector<typename Quad_mesh<Kernel>::Vertex_index> vertices;
  vertices.reserve(std::size_t(nv));
  for (long i = 0; i < nv; ++i) {
    const std::string name = "vertex " + std::to_string(i);
    if (at >= tokens.size()) fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    const double x = real(name + "'s x"), y = real(name + "'s y"), z = real(name + "'s z");
    const auto v = mesh.add_vertex(typename Kernel::Point_3(FT(x), FT(y), FT(z)));
    if (st) {
      const double u = real(name + "'s u"), w = real(name + "'s v");
      uv[v] = typename Kernel::Point_2(FT(u), FT(w));
    }
    vertices.push_back(v);
  }
  for (long f = 0; f < nf; ++f) {
    const std::string name = "face " + std::to_string(f);
    if (at >= tokens.size()) fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const long degree = integer(name + "'s vertex count");
    if (degree != 4)
      fail(name + " has " + std::to_string(degree) + " vertices; only quadrilaterals are accepted");
    std::array<typename Quad_mesh<Kernel>::Vertex_index, 4> corners;
    for (int c = 0; c < 4; ++c) {
      const long index = integer(name + "'s vertex " + std::to_string(c));
      if (index < 0 || index >= nv)
        fail(name + " refers to vertex " + std::to_string(index) + ", outside 0.." + std::to_string(nv - 1));
      corners[c] = vertices[std::size_t(index)];
    }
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
  if (has_uv) *has_uv = st;
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
