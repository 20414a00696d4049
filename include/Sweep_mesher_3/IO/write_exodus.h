// SPDX-License-Identifier: GPL-3.0-or-later
// Exodus II (.exo, .e) writer, the format of Cubit, MOOSE and Sierra, through the Exodus II
// library (exodusII.h; CMake target Sweep_mesher_3::Exodus): an element block per volume, a
// side set and a node set per boundary group, all named, and the data arrays as variables.
#ifndef SWEEP_MESHER_3_IO_WRITE_EXODUS_H
#define SWEEP_MESHER_3_IO_WRITE_EXODUS_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <exodusII.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// Exodus's side number of each row of outward_hex_faces (Exodus II element types, HEX: side 1:
/// 1-2-6-5, 2: 2-3-7-6, 3: 3-4-8-7, 4: 1-5-8-4, 5: 1-4-3-2, 6: 5-6-7-8, 1-based in VTK's
/// order): the bottom is side 5, the top side 6, the sides over edges 0-1 ... 3-0 sides 1 to 4.
inline constexpr int exodus_hex_side[6] = {5, 6, 1, 2, 3, 4};

/// \ingroup PkgSweepMesher3IO
/// Exodus's node order of HEX20 and HEX27 (after PATRAN's, as the Exodus element-type page
/// says) as VTK node numbers (quadratic_hex_node_position): Exodus's node k is VTK's node
/// exodus_hex_node[k]. Corners alike; then the bottom edges, the vertical edges 1-5 ... 4-8
/// and the top edges; then the centre, the faces z = -1, z = 1, x = -1, x = 1, y = -1, y = 1.
/// test_quadratic checks it through VTK's Exodus reader.
inline constexpr int exodus_hex_node[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 16, 17,
                                            18, 19, 12, 13, 14, 15, 26, 24, 25, 20, 21, 22, 23};

namespace internal {

// An open Exodus file that closes on leaving; calls that fail throw io_error naming the file.
class Exodus_file {
public:
  Exodus_file(const std::string& temporary, std::string target) : target_(std::move(target)) {
    int compute_word_size = sizeof(double), io_word_size = sizeof(double);
    id_ = ex_create(temporary.c_str(), EX_CLOBBER, &compute_word_size, &io_word_size);
    if (id_ < 0) fail(id_, "ex_create");
  }
  Exodus_file(const Exodus_file&) = delete;
  Exodus_file& operator=(const Exodus_file&) = delete;
  ~Exodus_file() {
    if (id_ >= 0) ex_close(id_);
  }
  int id() const { return id_; }
  void check(int status, const char* call) const {
    if (status < 0) fail(status, call);
  }
  void close() {
    const int id = id_;
    id_ = -1;
    check(ex_close(id), "ex_close");
  }

private:
  [[noreturn]] void fail(int status, const char* call) const {
    const char *message = nullptr, *function = nullptr;
    int code = 0;
    ex_get_err(&message, &function, &code);
    throw Sweep_error(Error_code::io_error,
                      "cannot write '" + target_ + "': " + call + " failed (status " + std::to_string(status) +
                          (message != nullptr && *message != '\0' ? std::string(": ") + message : std::string()) + ")");
  }
  std::string target_;
  int id_ = -1;
};

// Exodus takes arrays of mutable C strings, and copies some (variable names) at their full
// length: each is padded with zeros to max_name_length + 1.
class C_strings {
public:
  explicit C_strings(const std::vector<std::string>& strings) : storage_(strings) {
    for (std::string& s : storage_) {
      s.resize(max_name_length + 1, '\0');
      pointers_.push_back(s.data());
    }
  }
  char** data() { return pointers_.data(); }

private:
  std::vector<std::string> storage_;
  std::vector<char*> pointers_;
};

inline void write_exodus_arrays(const std::string& path, const Mesh_arrays& m) {
  const std::size_t n = m.number_of_points, c = m.number_of_cells, corners = std::size_t(m.corners);
  if (c > std::size_t(std::numeric_limits<int>::max()) || n > std::size_t(std::numeric_limits<int>::max()))
    throw Sweep_error(Error_code::invalid_argument, "cannot write '" + path + "': more than 2^31 - 1 elements or nodes");
  const Face_groups& groups = m.groups;
  const auto region_of = [&](std::size_t cell) { return m.region != nullptr ? m.region[cell] : 0; };
  std::vector<std::int32_t> regions;
  for (std::size_t i = 0; i < c; ++i) regions.push_back(region_of(i));
  std::sort(regions.begin(), regions.end());
  regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
  // Exodus numbers elements by their position, block after block: the hexes of volume r in
  // the mesh's order make block r + 1. position[h] is hex h's element number.
  std::vector<std::vector<int>> block_hexes(regions.size());
  for (std::size_t i = 0; i < c; ++i)
    block_hexes[std::size_t(std::lower_bound(regions.begin(), regions.end(), region_of(i)) - regions.begin())]
        .push_back(int(i));
  std::vector<int> position(c);
  int next_position = 0;
  for (const auto& hexes : block_hexes)
    for (int h : hexes) position[std::size_t(h)] = ++next_position;

  Atomic_file file(path);
  {
    Exodus_file exo(file.release_temporary(), path);
    const int id = exo.id();
    exo.check(ex_set_max_name_length(id, int(max_name_length)), "ex_set_max_name_length");
    exo.check(ex_put_init(id, "Sweep_mesher_3 hexahedral mesh", 3, std::int64_t(n), std::int64_t(c),
                          std::int64_t(regions.size()), std::int64_t(groups.size()), std::int64_t(groups.size())),
              "ex_put_init");
    std::vector<double> xyz[3];
    for (int d = 0; d < 3; ++d) {
      xyz[d].resize(n);
      for (std::size_t i = 0; i < n; ++i) xyz[d][i] = m.xyz[3 * i + std::size_t(d)];
    }
    exo.check(ex_put_coord(id, xyz[0].data(), xyz[1].data(), xyz[2].data()), "ex_put_coord");
    C_strings axes({"x", "y", "z"});
    exo.check(ex_put_coord_names(id, axes.data()), "ex_put_coord_names");

    std::vector<std::string> block_names;
    for (std::size_t b = 0; b < regions.size(); ++b) {
      const std::vector<int>& hexes = block_hexes[b];
      const ex_entity_id block = regions[b] + 1;
      exo.check(ex_put_block(id, EX_ELEM_BLOCK, block, corners == 27 ? "HEX27" : (corners == 20 ? "HEX20" : "HEX8"),
                             std::int64_t(hexes.size()),
                             std::int64_t(corners), 0, 0, 0),
                "ex_put_block");
      std::vector<int> connectivity;
      connectivity.reserve(hexes.size() * corners);
      for (int h : hexes)
        for (std::size_t k = 0; k < corners; ++k)
          connectivity.push_back(int(m.connectivity[std::size_t(h) * corners + std::size_t(exodus_hex_node[k])]) + 1);
      exo.check(ex_put_conn(id, EX_ELEM_BLOCK, block, connectivity.data(), nullptr, nullptr), "ex_put_conn");
      block_names.push_back(m.region_name(regions[b]));
    }
    if (!regions.empty()) {
      C_strings names(block_names);
      exo.check(ex_put_names(id, EX_ELEM_BLOCK, names.data()), "ex_put_names (blocks)");
    }
    // The element number map keeps the mesh's numbering: element at position p is hex map[p - 1] - 1.
    std::vector<int> hex_number;
    for (const auto& hexes : block_hexes)
      for (int h : hexes) hex_number.push_back(h + 1);
    exo.check(ex_put_id_map(id, EX_ELEM_MAP, hex_number.data()), "ex_put_id_map");

    for (std::size_t g = 0; g < groups.size(); ++g) {
      const ex_entity_id set = ex_entity_id(g) + 1;
      std::vector<int> elements, sides, nodes;
      for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
        elements.push_back(position[groups.hex[f]]);
        sides.push_back(exodus_hex_side[groups.face[f]]);
        for (std::uint32_t v : groups.nodes(f)) nodes.push_back(int(v) + 1);
      }
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      exo.check(ex_put_set_param(id, EX_SIDE_SET, set, std::int64_t(elements.size()), 0), "ex_put_set_param (side set)");
      exo.check(ex_put_set(id, EX_SIDE_SET, set, elements.data(), sides.data()), "ex_put_set (side set)");
      exo.check(ex_put_set_param(id, EX_NODE_SET, set, std::int64_t(nodes.size()), 0), "ex_put_set_param (node set)");
      exo.check(ex_put_set(id, EX_NODE_SET, set, nodes.data(), nullptr), "ex_put_set (node set)");
    }
    if (groups.size() > 0) {
      C_strings names(groups.names);
      exo.check(ex_put_names(id, EX_SIDE_SET, names.data()), "ex_put_names (side sets)");
      exo.check(ex_put_names(id, EX_NODE_SET, names.data()), "ex_put_names (node sets)");
    }

    // The data arrays as the variables of one time step, t = 0; the volume is the block. The
    // variables are declared before the time step is written (netCDF's define mode).
    std::vector<std::string> node_variables, element_variables;
    for (const auto& a : m.point_ints) node_variables.push_back(a.name);
    for (const auto& a : m.cell_ints)
      if (a.values != m.region) element_variables.push_back(a.name);
    for (const auto& a : m.cell_doubles) element_variables.push_back(a.name);
    if (regions.empty()) element_variables.clear();
    if (!node_variables.empty()) {
      exo.check(ex_put_variable_param(id, EX_NODAL, int(node_variables.size())), "ex_put_variable_param (nodal)");
      C_strings names(node_variables);
      exo.check(ex_put_variable_names(id, EX_NODAL, int(node_variables.size()), names.data()), "ex_put_variable_names");
    }
    if (!element_variables.empty()) {
      exo.check(ex_put_variable_param(id, EX_ELEM_BLOCK, int(element_variables.size())), "ex_put_variable_param (element)");
      C_strings names(element_variables);
      exo.check(ex_put_variable_names(id, EX_ELEM_BLOCK, int(element_variables.size()), names.data()),
                "ex_put_variable_names");
      std::vector<int> truth(regions.size() * element_variables.size(), 1);
      exo.check(ex_put_truth_table(id, EX_ELEM_BLOCK, int(regions.size()), int(element_variables.size()), truth.data()),
                "ex_put_truth_table");
    }
    if (!node_variables.empty() || !element_variables.empty()) {
      const double time = 0;
      exo.check(ex_put_time(id, 1, &time), "ex_put_time");
    }
    for (std::size_t a = 0; a < m.point_ints.size(); ++a) {
      const std::vector<double> values(m.point_ints[a].values, m.point_ints[a].values + n);
      exo.check(ex_put_var(id, 1, EX_NODAL, int(a) + 1, 1, std::int64_t(n), values.data()), "ex_put_var (nodal)");
    }
    if (!element_variables.empty()) {
      const auto put = [&](int variable, auto&& value) {
        for (std::size_t b = 0; b < regions.size(); ++b) {
          std::vector<double> values;
          for (int h : block_hexes[b]) values.push_back(double(value(std::size_t(h))));
          exo.check(ex_put_var(id, 1, EX_ELEM_BLOCK, variable, regions[b] + 1, std::int64_t(values.size()), values.data()),
                    "ex_put_var (element)");
        }
      };
      int variable = 0;
      for (const auto& a : m.cell_ints)
        if (a.values != m.region) put(++variable, [&](std::size_t h) { return a.values[h]; });
      for (const auto& a : m.cell_doubles) put(++variable, [&](std::size_t h) { return a.values[h]; });
    }
    exo.close();
  }
  file.commit();
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as Exodus II (64-bit offsets, coordinates as doubles), through the
/// Exodus II library (link the CMake target Sweep_mesher_3::Exodus): element block v + 1 (HEX8)
/// per volume v, named after it, holding its hexes in the mesh's order (the element number map
/// gives each element's hex index + 1); per boundary group g, side set and node set g + 1 of the
/// group's name (sides numbered by exodus_hex_side); "level" as a nodal variable and "layer" and
/// `cell_data` as element variables at one time step, t = 0.
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`: a
/// non-finite point, a data array of the wrong size or name, a volume or group name that is not
/// valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then. Exodus calls
/// that fail throw `io_error` naming the call.
template <class Point>
void write_exodus(const std::string& path, const Hex_mesh<Point>& mesh, const Cell_data& cell_data = {}) {
  internal::write_exodus_arrays(path, internal::hex_mesh_arrays(mesh, cell_data));
}

} // namespace Sweep_mesher_3

#endif
