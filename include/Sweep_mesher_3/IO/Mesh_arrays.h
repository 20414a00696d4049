// SPDX-License-Identifier: GPL-3.0-or-later
// The named data arrays the mesh writers take, and the checked flat form (coordinates as
// doubles, connectivity, data) that every format encodes. All checks run before a file is
// opened, so bad input never leaves a file behind.
#ifndef SWEEP_MESHER_3_IO_MESH_ARRAYS_H
#define SWEEP_MESHER_3_IO_MESH_ARRAYS_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

// Extra per-cell values written next to the mesh, e.g. {"scaled_jacobian", values}.
using Cell_data = std::vector<std::pair<std::string, std::vector<double>>>;
// Per-point integer values of a surface, e.g. {"level", values}.
using Point_data = std::vector<std::pair<std::string, std::vector<std::int32_t>>>;

namespace internal {

template <class T>
struct Named_array {
  std::string name;
  const T* values;
};

struct Mesh_arrays {
  std::vector<double> xyz;                  // 3 per point
  std::size_t number_of_points = 0;
  const std::uint32_t* connectivity = nullptr;  // `corners` per cell, VTK order
  std::size_t number_of_cells = 0;
  int corners = 8;                          // 8: hexahedra, 4: quadrilaterals
  std::vector<Named_array<std::int32_t>> point_ints;
  std::vector<Named_array<std::int32_t>> cell_ints;
  std::vector<Named_array<double>> cell_doubles;
  const std::int32_t* region = nullptr;     // per cell: Gmsh entity, Medit reference
  const std::int32_t* point_ref = nullptr;  // per point: Medit reference
  int dimension() const { return corners == 8 ? 3 : 2; }
  const char* region_prefix() const { return corners == 8 ? "volume_" : "surface_"; }
};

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
  return arrays;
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
