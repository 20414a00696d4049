// SPDX-License-Identifier: GPL-3.0-or-later
// Abaqus input (.inp) writer, read unchanged by CalculiX (ccx) and Abaqus: *NODE, *ELEMENT per
// volume (ELSET and NSET of its name), and per boundary group an NSET and an element-face
// *SURFACE (face labels S1..S6) of its name and an ELSET <name>_elements, for a deck to *INCLUDE.
#ifndef SWEEP_MESHER_3_IO_WRITE_ABAQUS_H
#define SWEEP_MESHER_3_IO_WRITE_ABAQUS_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// Abaqus's face label of each row of outward_hex_faces, for C3D8 and C3D20 alike (the CalculiX
/// manual, *DLOAD: face 1: 1-2-3-4, 2: 5-8-7-6, 3: 1-5-6-2, 4: 2-6-7-3, 5: 3-7-8-4, 6: 4-8-5-1,
/// 1-based nodes in Abaqus's order, which is VTK's): the rows are in the same order.
inline constexpr int abaqus_face_label[6] = {1, 2, 3, 4, 5, 6};

namespace internal {

// CalculiX reads a real from the first 20 characters of its field (as f20.0): the shortest
// exact form when it fits, else the most significant digits that fit (14 at least).
inline constexpr int abaqus_real_width = 20;

inline void put_abaqus_real(Atomic_file& file, double value) {
  char text[48];
  std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
  for (int digits = 16; written.ptr - text > abaqus_real_width; --digits)
    written = std::to_chars(text, text + sizeof text, value, std::chars_format::general, digits);
  file.write(std::string_view(text, std::size_t(written.ptr - text)));
}

// Data lines of at most 8 numbers: CalculiX and Abaqus allow 16, but limit a line's length.
inline void put_abaqus_list(Atomic_file& file, const std::vector<std::uint64_t>& numbers) {
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    file.put_number(numbers[i]);
    file.write(i + 1 == numbers.size() || i % 8 == 7 ? "\n" : ", ");
  }
}

// Element types by node count: 8 corners (C3D8, C3D8R, C3D8I, ...) or, in Abaqus's order (the
// corners, the bottom, top and vertical edges' midpoints, as VTK_QUADRATIC_HEXAHEDRON), 20
// nodes (C3D20, C3D20R, ...).
inline std::string abaqus_element_type(const std::string& given, int nodes) {
  if (nodes != 8 && nodes != 20)
    throw Sweep_error(Error_code::invalid_argument,
                      "the Abaqus writer takes 8- and 20-node hexahedra (C3D8, C3D20), not " + std::to_string(nodes) +
                          "-node ones: CalculiX has no 27-node brick");
  const std::string family = nodes == 20 ? "C3D20" : "C3D8";
  if (given.empty()) return family;
  const std::string type = upper_case(given);
  bool valid = type.compare(0, family.size(), family) == 0 && type.size() <= family.size() + 3;
  for (std::size_t i = family.size(); i < type.size(); ++i) valid = valid && type[i] >= 'A' && type[i] <= 'Z';
  if (!valid)
    throw Sweep_error(Error_code::invalid_argument,
                      "Abaqus element type '" + given + "' does not fit " + std::to_string(nodes) +
                          "-node hexahedra: expected " + family + " or a variant of it (" + family + "R, " +
                          family + (nodes == 20 ? "H" : "I") + ", ...)");
  return type;
}

// A group's element set: CalculiX ignores a *DSLOAD on a surface that shares its name with an
// element set (no load, no message), so the element set takes a suffix.
inline std::string abaqus_group_elset(const std::string& group) { return group + "_elements"; }

inline void write_abaqus_arrays(const std::string& path, const Mesh_arrays& m, const std::string& element_type) {
  const std::size_t n = m.number_of_points, c = m.number_of_cells, corners = std::size_t(m.corners);
  const std::string type = abaqus_element_type(element_type, m.corners);
  {
    std::vector<std::string> elsets;  // distinct ignoring case, as CalculiX compares them
    for (const std::string& name : m.region_names) elsets.push_back(upper_case(name));
    for (const std::string& name : m.groups.names) elsets.push_back(upper_case(abaqus_group_elset(name)));
    std::sort(elsets.begin(), elsets.end());
    const auto twice = std::adjacent_find(elsets.begin(), elsets.end());
    if (twice != elsets.end())
      throw Sweep_error(Error_code::invalid_argument,
                        "cannot write '" + path + "': two element sets would be named '" + *twice +
                            "' (a volume's name, or a boundary group's name + '_elements')");
  }
  const auto region_of = [&](std::size_t cell) { return m.region != nullptr ? m.region[cell] : 0; };
  std::vector<std::int32_t> regions;
  for (std::size_t i = 0; i < c; ++i) regions.push_back(region_of(i));
  std::sort(regions.begin(), regions.end());
  regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
  const Face_groups& groups = m.groups;

  // The ascending, distinct 1-based numbers of `items` (node or element indices).
  const auto numbers = [](std::vector<std::uint64_t> items) {
    std::sort(items.begin(), items.end());
    items.erase(std::unique(items.begin(), items.end()), items.end());
    for (auto& v : items) ++v;
    return items;
  };
  write_file_atomically(path, [&](Atomic_file& file) {
    file.write("** Sweep_mesher_3 hexahedral mesh: ");
    file.put_number(n);
    file.write(" nodes, ");
    file.put_number(c);
    file.write(" elements ");
    file.write(type);
    file.write(", ");
    file.put_number(groups.size());
    file.write(" boundary groups.\n"
               "** For an input deck: *INCLUDE, INPUT=<this file>. Per volume an ELSET and an NSET of its\n"
               "** name; per boundary group an NSET and an element-face *SURFACE of its name and an ELSET\n"
               "** <name>_elements.\n"
               "*NODE\n");
    for (std::size_t i = 0; i < n; ++i) {
      file.put_number(i + 1);
      for (int d = 0; d < 3; ++d) {
        file.write(", ");
        put_abaqus_real(file, m.xyz[3 * i + std::size_t(d)]);
      }
      file.put('\n');
    }
    // Element numbers are hex index + 1, whatever the order of the volumes.
    for (std::int32_t r : regions) {
      file.write("*ELEMENT, TYPE=");
      file.write(type);
      file.write(", ELSET=");
      file.write(m.region_name(r));
      file.put('\n');
      for (std::size_t i = 0; i < c; ++i) {
        if (region_of(i) != r) continue;
        file.put_number(i + 1);
        for (std::size_t k = 0; k < corners; ++k) {
          // A data line holds 16 entries: the 20-node element continues on a second line.
          file.write(k == 15 ? ",\n" : ", ");
          file.put_number(std::uint64_t(m.connectivity[i * corners + k]) + 1);
        }
        file.put('\n');
      }
    }
    for (std::int32_t r : regions) {
      std::vector<std::uint64_t> nodes;
      for (std::size_t i = 0; i < c; ++i)
        if (region_of(i) == r) nodes.insert(nodes.end(), m.connectivity + i * corners, m.connectivity + (i + 1) * corners);
      file.write("*NSET, NSET=");
      file.write(m.region_name(r));
      file.put('\n');
      put_abaqus_list(file, numbers(std::move(nodes)));
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::vector<std::uint64_t> nodes, elements;
      for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
        const std::vector<std::uint32_t> face = groups.nodes(f);
        nodes.insert(nodes.end(), face.begin(), face.end());
        elements.push_back(groups.hex[f]);
      }
      file.write("*NSET, NSET=");
      file.write(groups.names[g]);
      file.put('\n');
      put_abaqus_list(file, numbers(std::move(nodes)));
      file.write("*ELSET, ELSET=");
      file.write(abaqus_group_elset(groups.names[g]));
      file.put('\n');
      put_abaqus_list(file, numbers(std::move(elements)));
      file.write("*SURFACE, NAME=");
      file.write(groups.names[g]);
      file.write(", TYPE=ELEMENT\n");
      for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
        file.put_number(std::uint64_t(groups.hex[f]) + 1);
        file.write(", S");
        file.put_number(abaqus_face_label[groups.face[f]]);
        file.put('\n');
      }
    }
  });
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as an Abaqus input file for CalculiX or Abaqus: nodes 1..N (index
/// + 1; coordinates exact where CalculiX's 20-character fields allow, else to 14 or more
/// significant digits), elements of `element_type` (empty: C3D8; C3D8I, C3D8R ... must fit the
/// hexes' node count) numbered hex index + 1, in one *ELEMENT block a volume with an ELSET of
/// the volume's name, an NSET per volume, and per boundary group an NSET (its faces' nodes) and
/// a *SURFACE (TYPE=ELEMENT, face labels abaqus_face_label) of its name and an ELSET (the hexes
/// it bounds) named `<name>_elements`. No material, section or step: the deck that includes the
/// file gives those.
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`: a
/// non-finite point, a data array of the wrong size or name, a volume or group name that is not
/// valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then. An element
/// type that does not fit 8-node hexahedra, or element sets whose names would clash ignoring case,
/// are refused (`invalid_argument`).
template <class Point>
void write_abaqus(const std::string& path, const Hex_mesh<Point>& mesh, const std::string& element_type = "") {
  internal::write_abaqus_arrays(path, internal::hex_mesh_arrays(mesh, {}), element_type);
}

} // namespace Sweep_mesher_3

#endif
