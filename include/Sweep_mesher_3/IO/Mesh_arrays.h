// SPDX-License-Identifier: GPL-3.0-or-later
// The named data arrays the mesh writers take, and the checked flat form (coordinates as
// doubles, connectivity, data) that every format encodes. All checks run before a file is
// opened, so bad input never leaves a file behind.
#ifndef SWEEP_MESHER_3_IO_MESH_ARRAYS_H
#define SWEEP_MESHER_3_IO_MESH_ARRAYS_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Quadratic_hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

namespace internal {

// Where the extension of the file name in `path` starts (its dot), or path.size() without one.
inline std::size_t extension_start(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return has_extension ? dot : path.size();
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Where the VTK writers put the boundary groups of a mesh written to `path`: beside it, named
/// after it, mesh.vtu -> mesh_boundary.vtu (VTK files hold one kind of cell).
inline std::string boundary_file_path(const std::string& path) {
  const std::size_t dot = internal::extension_start(path);
  return path.substr(0, dot) + "_boundary" + path.substr(dot);
}

/// \ingroup PkgSweepMesher3IO
/// Extra per-cell values written next to the mesh, e.g. {"scaled_jacobian", values}: one finite
/// value per hex, names of letters, digits, '_', '-' and '.', distinct.
using Cell_data = std::vector<std::pair<std::string, std::vector<double>>>;
/// \ingroup PkgSweepMesher3IO
/// Per-point integer values of a surface, e.g. {"level", values}: one value per point.
using Point_data = std::vector<std::pair<std::string, std::vector<std::int32_t>>>;

namespace internal {

// The path's extension in lower case, with its dot: what picks a format.
inline std::string lower_case_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  return extension;
}

template <class T>
struct Named_array {
  std::string name;
  const T* values;
};

// The boundary groups in flat form: group g holds faces [start[g], start[g + 1]), each a quad
// of node indices counter-clockwise seen from outside its hex (outward_hex_faces); faces of
// quadratic hexes also have their edge midpoints and (27-node hexes) centre, in the order of
// quadratic_hex_faces, face_nodes - 4 of them a face in `mid_nodes`.
struct Face_groups {
  std::vector<std::string> names;
  std::vector<std::size_t> start{0};
  std::vector<std::array<std::uint32_t, 4>> quads;
  int face_nodes = 4;                     // 4, 8 or 9
  std::vector<std::uint32_t> mid_nodes;   // face_nodes - 4 per face
  std::vector<std::uint32_t> hex;  // per face: the hex it bounds
  std::vector<std::uint8_t> face;  // per face: its row of outward_hex_faces
  std::size_t size() const { return names.size(); }
  std::size_t number_of_faces() const { return quads.size(); }
  // All the nodes of face f, corners first.
  std::vector<std::uint32_t> nodes(std::size_t f) const {
    std::vector<std::uint32_t> all(quads[f].begin(), quads[f].end());
    const std::size_t extra = std::size_t(face_nodes - 4);
    all.insert(all.end(), mid_nodes.begin() + std::ptrdiff_t(f * extra), mid_nodes.begin() + std::ptrdiff_t((f + 1) * extra));
    return all;
  }
};

struct Mesh_arrays {
  std::vector<double> xyz;                  // 3 per point
  std::size_t number_of_points = 0;
  const std::uint32_t* connectivity = nullptr;  // `corners` per cell, VTK order
  std::size_t number_of_cells = 0;
  int corners = 8;                          // nodes per cell: 8, 20, 27 (hexahedra), 4, 8, 9 (quads)
  int dim = 3;                              // 3: hexahedra, 2: quadrilaterals
  std::vector<Named_array<std::int32_t>> point_ints;
  std::vector<Named_array<std::int32_t>> cell_ints;
  std::vector<Named_array<double>> cell_doubles;
  const std::int32_t* region = nullptr;     // per cell: Gmsh entity, Medit reference
  const std::int32_t* point_ref = nullptr;  // per point: Medit reference
  std::vector<std::string> region_names;    // per region value that occurs (others empty)
  Face_groups groups;                       // hexahedral meshes only
  std::vector<std::pair<std::string, std::int32_t>> field_ints;  // one-value arrays (VTK field data)
  int dimension() const { return dim; }
  bool linear() const { return corners == (dim == 3 ? 8 : 4); }
  const char* region_prefix() const { return dim == 3 ? "volume_" : "surface_"; }
  std::string region_name(std::int32_t r) const {
    if (std::size_t(r) < region_names.size() && !region_names[std::size_t(r)].empty())
      return region_names[std::size_t(r)];
    return region_prefix() + std::to_string(r);
  }
};

// VTK's cell type of the cells: VTK_HEXAHEDRON, VTK_QUADRATIC_HEXAHEDRON,
// VTK_TRIQUADRATIC_HEXAHEDRON, VTK_QUAD, VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD.
inline unsigned char vtk_cell_type(const Mesh_arrays& m) {
  if (m.dim == 3) return m.corners == 27 ? 29 : (m.corners == 20 ? 25 : 12);
  return m.corners == 9 ? 28 : (m.corners == 8 ? 23 : 9);
}

// Names go unquoted into legacy VTK and XML attributes: keep them to a safe alphabet.
inline void check_array_name(const std::string& name, const std::vector<std::string>& taken) {
  if (name.empty()) throw Sweep_error(Error_code::invalid_argument, "a data array has an empty name");
  for (char c : name) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    if (!safe)
      throw Sweep_error(Error_code::invalid_argument,
                        "data array name '" + name + "' may hold only letters, digits, '_', '-' and '.'");
  }
  for (const std::string& other : taken)
    if (other == name)
      throw Sweep_error(Error_code::invalid_argument, "two data arrays are named '" + name + "'");
}

inline void check_array_size(const std::string& name, std::size_t size, std::size_t expected,
                             const char* what) {
  if (size != expected)
    throw Sweep_error(Error_code::invalid_argument,
                      "data array '" + name + "' has " + std::to_string(size) + " values for " +
                          std::to_string(expected) + " " + what);
}

template <class Points>
std::vector<double> finite_coordinates(const Points& points) {
  std::vector<double> xyz(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    xyz[3 * i] = CGAL::to_double(points[i].x());
    xyz[3 * i + 1] = CGAL::to_double(points[i].y());
    xyz[3 * i + 2] = CGAL::to_double(points[i].z());
    if (!std::isfinite(xyz[3 * i]) || !std::isfinite(xyz[3 * i + 1]) || !std::isfinite(xyz[3 * i + 2]))
      throw Sweep_error(Error_code::invalid_argument,
                        "point " + std::to_string(i) + " has a non-finite coordinate");
  }
  return xyz;
}

template <std::size_t N, class Allocator>
const std::uint32_t* flat_connectivity(const std::vector<std::array<std::uint32_t, N>, Allocator>& cells,
                                       std::size_t number_of_points, const char* what) {
  static_assert(sizeof(std::array<std::uint32_t, N>) == N * sizeof(std::uint32_t),
                "cells must be tightly packed");
  if (number_of_points > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument, "too many points for the mesh formats (2^31 at most)");
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::uint32_t v : cells[c])
      if (v >= number_of_points)
        throw Sweep_error(Error_code::invalid_mesh,
                          std::string(what) + " " + std::to_string(c) + " refers to point " +
                              std::to_string(v) + " of " + std::to_string(number_of_points));
  return cells.empty() ? nullptr : cells.front().data();
}

inline void add_cell_doubles(Mesh_arrays& arrays, const Cell_data& cell_data,
                             std::vector<std::string>& taken) {
  for (const auto& [name, values] : cell_data) {
    check_array_name(name, taken);
    check_array_size(name, values.size(), arrays.number_of_cells, "cells");
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw Sweep_error(Error_code::invalid_argument,
                          "data array '" + name + "' has a non-finite value at cell " + std::to_string(i));
    taken.push_back(name);
    arrays.cell_doubles.push_back({name, values.data()});
  }
}

// Volume and group names become Gmsh physical names, OpenFOAM patches, Exodus block and set
// names and Abaqus/CalculiX set and surface names: a letter, then letters, digits, '_' or
// '-', at most max_name_length characters (CalculiX reads up to 80, with a suffix of its own).
inline constexpr std::size_t max_name_length = 64;

inline void check_mesh_name(const std::string& name, const std::string& what) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  bool valid = !name.empty() && name.size() <= max_name_length && letter(name[0]);
  for (char c : name) valid = valid && (letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-');
  if (!valid)
    throw Sweep_error(Error_code::invalid_argument,
                      what + " '" + name + "' is not a valid name: it must begin with a letter, hold only letters, " +
                          "digits, '_' and '-', and have at most " + std::to_string(max_name_length) + " characters");
}

inline std::string upper_case(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  return s;
}

// The names of volumes 0..volumes-1 (`given`, else "volume_<i>") after checking them and the
// groups' names: valid, and all distinct ignoring case (Abaqus and CalculiX fold names to
// upper case, and a group may not share a volume's name: both become node sets there).
inline std::vector<std::string> checked_mesh_names(const std::vector<std::string>& given, std::size_t volumes,
                                                   const std::vector<Boundary_group>& groups) {
  if (!given.empty() && given.size() < volumes)
    throw Sweep_error(Error_code::invalid_argument,
                      "the mesh names " + std::to_string(given.size()) + " volumes but its hexahedra lie in " +
                          std::to_string(volumes));
  std::vector<std::string> names(std::max(volumes, given.size()));
  std::vector<std::pair<std::string, std::string>> taken;  // upper-case name, what it names
  const auto take = [&](const std::string& name, const std::string& what) {
    check_mesh_name(name, what);
    const std::string key = upper_case(name);
    for (const auto& [other, other_what] : taken)
      if (other == key)
        throw Sweep_error(Error_code::invalid_argument,
                          what + " and " + other_what + " have the same name '" + name +
                              "' (names are compared ignoring case)");
    taken.emplace_back(key, what);
  };
  for (std::size_t v = 0; v < names.size(); ++v) {
    names[v] = given.empty() ? "volume_" + std::to_string(v) : given[v];
    take(names[v], "volume " + std::to_string(v));
  }
  for (std::size_t g = 0; g < groups.size(); ++g) take(groups[g].name, "boundary group " + std::to_string(g));
  return names;
}

// The groups' faces as quads, after checking that each names a face of a hex of the mesh,
// once per group.
template <class Hexes>
Face_groups face_groups(const std::vector<Boundary_group>& groups, const Hexes& hexes) {
  Face_groups flat;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Boundary_group& group = groups[g];
    std::vector<std::uint64_t> keys;
    keys.reserve(group.faces.size());
    for (std::size_t i = 0; i < group.faces.size(); ++i) {
      const Hex_face& f = group.faces[i];
      if (f.hex >= hexes.size() || f.face >= 6)
        throw Sweep_error(Error_code::invalid_argument,
                          "boundary group '" + group.name + "': its face " + std::to_string(i) + " (face " +
                              std::to_string(int(f.face)) + " of hex " + std::to_string(f.hex) +
                              ") is not in the mesh, which has " + std::to_string(hexes.size()) +
                              " hexahedra of 6 faces (0 to 5)");
      keys.push_back(std::uint64_t(f.hex) * 6 + f.face);
      std::array<std::uint32_t, 4> quad;
      for (int k = 0; k < 4; ++k) quad[std::size_t(k)] = hexes[f.hex][std::size_t(outward_hex_faces[f.face][k])];
      flat.quads.push_back(quad);
      flat.hex.push_back(f.hex);
      flat.face.push_back(f.face);
    }
    std::sort(keys.begin(), keys.end());
    const auto twice = std::adjacent_find(keys.begin(), keys.end());
    if (twice != keys.end())
      throw Sweep_error(Error_code::invalid_argument,
                        "boundary group '" + group.name + "' holds face " + std::to_string(int(*twice % 6)) +
                            " of hex " + std::to_string(*twice / 6) + " twice");
    flat.names.push_back(group.name);
    flat.start.push_back(flat.quads.size());
  }
  return flat;
}

// The flat form of a hexahedral mesh; the result points into `mesh` and `cell_data`.
template <class Point>
Mesh_arrays hex_mesh_arrays(const Hex_mesh<Point>& mesh, const Cell_data& cell_data) {
  Mesh_arrays arrays;
  arrays.xyz = finite_coordinates(mesh.points);
  arrays.number_of_points = mesh.points.size();
  arrays.connectivity = flat_connectivity(mesh.hexes, mesh.points.size(), "hexahedron");
  arrays.number_of_cells = mesh.hexes.size();
  arrays.corners = 8;
  if (!mesh.node_level.empty()) {
    check_array_size("level", mesh.node_level.size(), mesh.points.size(), "points");
    arrays.point_ints.push_back({"level", mesh.node_level.data()});
    arrays.point_ref = mesh.node_level.data();
  }
  std::vector<std::string> taken;
  if (!mesh.hex_layer.empty()) {
    check_array_size("layer", mesh.hex_layer.size(), mesh.hexes.size(), "hexahedra");
    arrays.cell_ints.push_back({"layer", mesh.hex_layer.data()});
    taken.push_back("layer");
  }
  if (!mesh.hex_volume.empty()) {
    check_array_size("volume", mesh.hex_volume.size(), mesh.hexes.size(), "hexahedra");
    for (std::size_t h = 0; h < mesh.hex_volume.size(); ++h)
      if (mesh.hex_volume[h] < 0 || mesh.hex_volume[h] == std::numeric_limits<std::int32_t>::max())
        throw Sweep_error(Error_code::invalid_argument,
                          "hexahedron " + std::to_string(h) + " has volume " +
                              std::to_string(mesh.hex_volume[h]) + "; volumes are numbered from 0");
    arrays.cell_ints.push_back({"volume", mesh.hex_volume.data()});
    arrays.region = mesh.hex_volume.data();
    taken.push_back("volume");
  }
  add_cell_doubles(arrays, cell_data, taken);
  std::size_t volumes = mesh.hexes.empty() ? 0 : 1;
  for (std::int32_t v : mesh.hex_volume) volumes = std::max(volumes, std::size_t(v) + 1);
  arrays.region_names = checked_mesh_names(mesh.volume_names, volumes, mesh.boundary_groups);
  arrays.groups = face_groups(mesh.boundary_groups, mesh.hexes);
  return arrays;
}

// The flat form of a quadratic hexahedral mesh (20 or 27 nodes a cell, VTK order), with
// point data "half_level" and its groups' faces as quadratic quads; it points into `mesh`.
template <class Point>
Mesh_arrays quadratic_hex_mesh_arrays(const Quadratic_hex_mesh<Point>& mesh, const Cell_data& cell_data) {
  const int nodes = mesh.nodes_per_hex;
  if (nodes != 20 && nodes != 27)
    throw Sweep_error(Error_code::invalid_mesh, "quadratic hex mesh: nodes_per_hex is " + std::to_string(nodes) +
                                                    ", expected 20 or 27");
  if (mesh.connectivity.size() % std::size_t(nodes) != 0)
    throw Sweep_error(Error_code::invalid_mesh, "quadratic hex mesh: " + std::to_string(mesh.connectivity.size()) +
                                                    " node indices, not a multiple of " + std::to_string(nodes));
  if (mesh.points.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument, "too many points for the mesh formats (2^31 at most)");
  Mesh_arrays arrays;
  arrays.xyz = finite_coordinates(mesh.points);
  arrays.number_of_points = mesh.points.size();
  arrays.number_of_cells = mesh.number_of_hexes();
  for (std::size_t i = 0; i < mesh.connectivity.size(); ++i)
    if (mesh.connectivity[i] >= mesh.points.size())
      throw Sweep_error(Error_code::invalid_mesh, "quadratic hexahedron " + std::to_string(i / std::size_t(nodes)) +
                                                      " refers to point " + std::to_string(mesh.connectivity[i]) + " of " +
                                                      std::to_string(mesh.points.size()));
  arrays.connectivity = mesh.connectivity.empty() ? nullptr : mesh.connectivity.data();
  arrays.corners = nodes;
  arrays.dim = 3;
  if (!mesh.node_half_level.empty()) {
    check_array_size("half_level", mesh.node_half_level.size(), mesh.points.size(), "points");
    arrays.point_ints.push_back({"half_level", mesh.node_half_level.data()});
  }
  std::vector<std::string> taken;
  if (!mesh.hex_layer.empty()) {
    check_array_size("layer", mesh.hex_layer.size(), arrays.number_of_cells, "hexahedra");
    arrays.cell_ints.push_back({"layer", mesh.hex_layer.data()});
    taken.push_back("layer");
  }
  std::size_t volumes = arrays.number_of_cells == 0 ? 0 : 1;
  if (!mesh.hex_volume.empty()) {
    check_array_size("volume", mesh.hex_volume.size(), arrays.number_of_cells, "hexahedra");
    for (std::size_t h = 0; h < mesh.hex_volume.size(); ++h) {
      if (mesh.hex_volume[h] < 0 || mesh.hex_volume[h] == std::numeric_limits<std::int32_t>::max())
        throw Sweep_error(Error_code::invalid_argument, "hexahedron " + std::to_string(h) + " has volume " +
                                                            std::to_string(mesh.hex_volume[h]) + "; volumes are numbered from 0");
      volumes = std::max(volumes, std::size_t(mesh.hex_volume[h]) + 1);
    }
    arrays.cell_ints.push_back({"volume", mesh.hex_volume.data()});
    arrays.region = mesh.hex_volume.data();
    taken.push_back("volume");
  }
  add_cell_doubles(arrays, cell_data, taken);
  arrays.region_names = checked_mesh_names(mesh.volume_names, volumes, mesh.boundary_groups);
  // The corners' quads as face_groups() makes them, then the faces' other nodes.
  std::vector<std::array<std::uint32_t, 8>> corners(arrays.number_of_cells);
  for (std::size_t h = 0; h < corners.size(); ++h)
    for (int k = 0; k < 8; ++k) corners[h][std::size_t(k)] = mesh.hex(h)[k];
  arrays.groups = face_groups(mesh.boundary_groups, corners);
  arrays.groups.face_nodes = nodes == 27 ? 9 : 8;
  for (const Boundary_group& group : mesh.boundary_groups)
    for (const Hex_face& f : group.faces)
      for (int k = 4; k < arrays.groups.face_nodes; ++k)
        arrays.groups.mid_nodes.push_back(mesh.hex(f.hex)[quadratic_hex_faces[f.face][std::size_t(k)]]);
  return arrays;
}

// The boundary groups' faces as a quad surface of their own, for the formats that hold one
// cell type a file (VTK): the nodes the faces use, in increasing index, with point data
// "node_id" (the node's index in the hex mesh) and cell data "group" (its index in
// boundary_groups) and "hex" (the hex it bounds), group after group; and one field array a
// group, named after it, holding its index.
class Boundary_surface {
public:
  explicit Boundary_surface(const Mesh_arrays& volume)
    : Boundary_surface(volume.groups, [&](std::uint32_t v) { return &volume.xyz[3 * std::size_t(v)]; }) {}

  // The surface of `groups`, whose nodes' coordinates `xyz(node)` gives: a streamed sweep
  // knows those of its boundary nodes only.
  template <class Coordinates>
  Boundary_surface(const Face_groups& groups, const Coordinates& xyz) {
    std::vector<std::uint32_t> used;
    for (const auto& quad : groups.quads) used.insert(used.end(), quad.begin(), quad.end());
    used.insert(used.end(), groups.mid_nodes.begin(), groups.mid_nodes.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::uint32_t v : used) {
      node_id_.push_back(std::int32_t(v));
      const double* p = xyz(v);
      arrays_.xyz.insert(arrays_.xyz.end(), p, p + 3);
    }
    const auto number = [&](std::uint32_t v) {
      return std::uint32_t(std::lower_bound(used.begin(), used.end(), v) - used.begin());
    };
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
        for (std::uint32_t v : groups.nodes(f)) cells_.push_back(number(v));
        group_.push_back(std::int32_t(g));
        hex_.push_back(std::int32_t(groups.hex[f]));
      }
    arrays_.number_of_points = node_id_.size();
    arrays_.connectivity = cells_.empty() ? nullptr : cells_.data();
    arrays_.number_of_cells = group_.size();
    arrays_.corners = groups.face_nodes;
    arrays_.dim = 2;
    arrays_.point_ints.push_back({"node_id", node_id_.data()});
    arrays_.cell_ints.push_back({"group", group_.data()});
    arrays_.cell_ints.push_back({"hex", hex_.data()});
    for (std::size_t g = 0; g < groups.size(); ++g) arrays_.field_ints.emplace_back(groups.names[g], std::int32_t(g));
  }
  Boundary_surface(const Boundary_surface&) = delete;
  Boundary_surface& operator=(const Boundary_surface&) = delete;
  const Mesh_arrays& arrays() const { return arrays_; }

private:
  std::vector<std::int32_t> node_id_, group_, hex_;
  std::vector<std::uint32_t> cells_;
  Mesh_arrays arrays_;  // points into the vectors above
};

// Writes `m` with `fill(file, arrays)` and, when it has boundary groups, its Boundary_surface
// to `boundary_path` the same way; both files appear only once both are complete.
template <class Fill>
void write_with_boundary_file(const std::string& path, const std::string& boundary_path, const Mesh_arrays& m,
                              Fill&& fill) {
  if (m.groups.size() == 0) {
    write_file_atomically(path, [&](Atomic_file& file) { fill(file, m); });
    return;
  }
  const Boundary_surface boundary(m);
  Atomic_file volume(path), surface(boundary_path);
  fill(volume, m);
  fill(surface, boundary.arrays());
  volume.commit();
  surface.commit();
}

// The flat form of a quadrilateral surface; the first point array is the Medit reference.
template <class Points>
Mesh_arrays quad_surface_arrays(const Points& points,
                                const std::vector<std::array<std::uint32_t, 4>>& quads,
                                const Point_data& point_data) {
  Mesh_arrays arrays;
  arrays.xyz = finite_coordinates(points);
  arrays.number_of_points = points.size();
  arrays.connectivity = flat_connectivity(quads, points.size(), "quadrilateral");
  arrays.number_of_cells = quads.size();
  arrays.corners = 4;
  arrays.dim = 2;
  std::vector<std::string> taken;
  for (const auto& [name, values] : point_data) {
    check_array_name(name, taken);
    check_array_size(name, values.size(), points.size(), "points");
    taken.push_back(name);
    arrays.point_ints.push_back({name, values.data()});
  }
  if (!arrays.point_ints.empty()) arrays.point_ref = arrays.point_ints.front().values;
  return arrays;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
