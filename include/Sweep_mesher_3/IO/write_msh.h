// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh MSH 4.1 (.msh) writer, binary or ASCII: one volume entity and one named physical group
// (the volume's name, tag v+1) per distinct hex volume, one surface entity and physical group
// of quads per boundary group (tags after the volumes'), node tags index + 1, elements grouped
// by volume, and the data arrays as $NodeData / $ElementData views.
#ifndef SWEEP_MESHER_3_IO_WRITE_MSH_H
#define SWEEP_MESHER_3_IO_WRITE_MSH_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// How write_msh() encodes the file: native binary (data-size 8) or ASCII (gmshToFoam reads
/// ASCII only).
enum class Msh_encoding { binary, ascii };

/// \ingroup PkgSweepMesher3IO
/// Gmsh's node order of its 20-node (type 17) and 27-node (type 12) hexahedra as VTK node
/// numbers (quadratic_hex_node_position): Gmsh's node k is VTK's node gmsh_hex_node[k]. From
/// Gmsh's reference manual (node ordering) and its own element properties, whose parametric
/// node positions test_quadratic checks: corners alike, then the edges 0-1, 0-3, 0-4, 1-2,
/// 1-5, 2-3, 2-6, 3-7, 4-5, 4-7, 5-6, 6-7, then the faces z = -1, y = -1, x = -1, x = 1,
/// y = 1, z = 1 and the centre. Quadratic quads (16, 10) are in VTK's order.
inline constexpr int gmsh_hex_node[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 16, 9,  17, 10,
                                          18, 19, 12, 15, 13, 14, 24, 22, 20, 21, 23, 25, 26};

namespace internal {

// Gmsh's element type of a cell of dimension `dim` with `nodes` nodes.
inline std::int32_t gmsh_element_type(int dim, int nodes) {
  if (dim == 3) return nodes == 27 ? 12 : (nodes == 20 ? 17 : 5);
  return nodes == 9 ? 10 : (nodes == 8 ? 16 : 3);
}

// Writes MSH values either as native binary (data-size 8) or as space-separated text lines.
class Msh_writer {
public:
  Msh_writer(Atomic_file& file, bool binary) : file_(file), binary_(binary) {}
  void size(std::uint64_t v) { binary_ ? file_.write_native(v) : text(v); }
  void integer(std::int32_t v) { binary_ ? file_.write_native(v) : text(v); }
  void real(double v) { binary_ ? file_.write_native(v) : text(v); }
  void end_line() {
    if (!binary_) file_.put('\n');
    line_start_ = true;
  }
  // Binary blocks end with a newline so that the closing $End line stands on its own.
  void end_section(const char* closing) {
    if (binary_) file_.put('\n');
    file_.write(closing);
    line_start_ = true;
  }
  bool binary() const { return binary_; }

private:
  template <class T>
  void text(T v) {
    if (!line_start_) file_.put(' ');
    file_.put_number(v);
    line_start_ = false;
  }
  Atomic_file& file_;
  bool binary_;
  bool line_start_ = true;
};

inline void write_msh_arrays(const std::string& path, const Mesh_arrays& m, Msh_encoding encoding) {
  const std::size_t n = m.number_of_points, c = m.number_of_cells;
  const std::size_t corners = std::size_t(m.corners);
  const int dim = m.dimension();
  const std::int32_t element_type = gmsh_element_type(dim, m.corners);
  const Face_groups& groups = m.groups;
  const std::size_t faces = groups.number_of_faces(), elements = c + faces;
  if (elements > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': too many cells for MSH data views (2^31 at most)");
  auto region_of = [&](std::size_t cell) { return m.region != nullptr ? m.region[cell] : 0; };

  // One entity per region (tag region + 1), holding that region's cells as one block, in the
  // mesh's order within it. Element tags number the cells in file order, since meshio pairs data
  // views with cells by position: they equal index + 1 whenever the cells come sorted by region.
  std::vector<std::int32_t> regions;
  for (std::size_t i = 0; i < c; ++i)
    if (regions.empty() || regions.back() != region_of(i)) regions.push_back(region_of(i));
  std::sort(regions.begin(), regions.end());
  regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
  if (regions.empty()) regions.push_back(0);
  using Box = std::array<double, 6>;
  const double inf = std::numeric_limits<double>::infinity();
  const Box empty_box = {inf, inf, inf, -inf, -inf, -inf};
  const auto extend = [&](Box& box, std::uint32_t node) {
    const double* p = &m.xyz[3 * std::size_t(node)];
    for (std::size_t d = 0; d < 3; ++d) {
      box[d] = std::min(box[d], p[d]);
      box[d + 3] = std::max(box[d + 3], p[d]);
    }
  };
  std::vector<Box> boxes(regions.size(), empty_box);
  std::vector<std::size_t> block_start(regions.size() + 1, 0);
  std::vector<std::uint32_t> slot_of(c);
  std::size_t slot = 0;
  for (std::size_t i = 0; i < c; ++i) {
    const std::int32_t r = region_of(i);
    if (regions[slot] != r)
      slot = std::size_t(std::lower_bound(regions.begin(), regions.end(), r) - regions.begin());
    slot_of[i] = std::uint32_t(slot);
    ++block_start[slot + 1];
    for (std::size_t k = 0; k < corners; ++k) extend(boxes[slot], m.connectivity[i * corners + k]);
  }
  // Boundary group g: surface entity and physical group first_group_tag + g, of its name.
  // gmshToFoam keys physical names by tag alone, whatever their dimension: the groups' tags
  // follow the volumes'.
  const std::size_t first_group_tag = std::max<std::size_t>(m.region_names.size(), std::size_t(regions.back()) + 1) + 1;
  std::vector<Box> group_boxes(groups.size(), empty_box);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f)
      for (std::uint32_t node : groups.nodes(f)) extend(group_boxes[g], node);
  for (auto* all : {&boxes, &group_boxes})
    for (auto& box : *all)
      if (box[0] > box[3]) box = {0, 0, 0, 0, 0, 0};  // no cells: a finite empty box
  for (std::size_t s = 0; s < regions.size(); ++s) block_start[s + 1] += block_start[s];
  std::vector<std::size_t> order(c);  // cells in file order: a stable counting sort by region
  {
    std::vector<std::size_t> next(block_start.begin(), block_start.end() - 1);
    for (std::size_t i = 0; i < c; ++i) order[next[slot_of[i]]++] = i;
  }

  write_file_atomically(path, [&](Atomic_file& file) {
    Msh_writer out(file, encoding == Msh_encoding::binary);
    file.write(out.binary() ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
    if (out.binary()) file.write_native(std::int32_t(1));  // lets readers detect the byte order
    out.end_section("$EndMeshFormat\n");

    const auto physical_name = [&](int d, std::size_t tag, const std::string& name) {
      file.put_number(d);
      file.put(' ');
      file.put_number(tag);
      file.write(" \"");
      file.write(name);
      file.write("\"\n");
    };
    file.write("$PhysicalNames\n");
    file.put_number(regions.size() + groups.size());
    file.put('\n');
    for (std::size_t g = 0; g < groups.size(); ++g) physical_name(2, first_group_tag + g, groups.names[g]);
    for (std::int32_t r : regions) physical_name(dim, std::size_t(r) + 1, m.region_name(r));
    file.write("$EndPhysicalNames\n");

    const auto entity = [&](std::size_t tag, const Box& box) {
      out.integer(std::int32_t(tag));
      for (double b : box) out.real(b);
      out.size(1);
      out.integer(std::int32_t(tag));
      out.size(0);
      out.end_line();
    };
    file.write("$Entities\n");
    out.size(0);
    out.size(0);
    out.size(dim == 2 ? regions.size() : groups.size());
    out.size(dim == 3 ? regions.size() : 0);
    out.end_line();
    for (std::size_t g = 0; g < groups.size(); ++g) entity(first_group_tag + g, group_boxes[g]);
    for (std::size_t s = 0; s < regions.size(); ++s) entity(std::size_t(regions[s]) + 1, boxes[s]);
    out.end_section("$EndEntities\n");

    // All nodes in one block, on the first entity: tags stay index + 1 and in order.
    file.write("$Nodes\n");
    out.size(1);
    out.size(n);
    out.size(n == 0 ? 0 : 1);
    out.size(n);
    out.end_line();
    out.integer(dim);
    out.integer(regions.front() + 1);
    out.integer(0);
    out.size(n);
    out.end_line();
    for (std::size_t i = 0; i < n; ++i) {
      out.size(i + 1);
      out.end_line();
    }
    for (std::size_t i = 0; i < n; ++i) {
      out.real(m.xyz[3 * i]);
      out.real(m.xyz[3 * i + 1]);
      out.real(m.xyz[3 * i + 2]);
      out.end_line();
    }
    out.end_section("$EndNodes\n");

    // The cells first (tags 1..c), then the groups' quads (tags c + 1 ...), group by group.
    file.write("$Elements\n");
    std::size_t blocks = 0;
    for (std::size_t s = 0; s < regions.size(); ++s)
      if (block_start[s + 1] > block_start[s]) ++blocks;
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (groups.start[g + 1] > groups.start[g]) ++blocks;
    out.size(blocks);
    out.size(elements);
    out.size(elements == 0 ? 0 : 1);
    out.size(elements);
    out.end_line();
    for (std::size_t s = 0; s < regions.size(); ++s) {
      if (block_start[s + 1] == block_start[s]) continue;
      out.integer(dim);
      out.integer(regions[s] + 1);
      out.integer(element_type);
      out.size(block_start[s + 1] - block_start[s]);
      out.end_line();
      for (std::size_t position = block_start[s]; position < block_start[s + 1]; ++position) {
        const std::size_t i = order[position];
        out.size(position + 1);
        for (std::size_t k = 0; k < corners; ++k)
          out.size(std::uint64_t(m.connectivity[i * corners + std::size_t(dim == 3 ? gmsh_hex_node[k] : int(k))]) + 1);
        out.end_line();
      }
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (groups.start[g + 1] == groups.start[g]) continue;
      out.integer(2);
      out.integer(std::int32_t(first_group_tag + g));
      out.integer(gmsh_element_type(2, groups.face_nodes));
      out.size(groups.start[g + 1] - groups.start[g]);
      out.end_line();
      for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
        out.size(c + f + 1);
        for (std::uint32_t node : groups.nodes(f)) out.size(std::uint64_t(node) + 1);
        out.end_line();
      }
    }
    out.end_section("$EndElements\n");

    // A view: name, time 0, step 0, one component, then (tag, value) pairs. Element views
    // cover the groups' quads too, with the value of the hex each bounds, so that every
    // element has a value (meshio splits a view over the element blocks).
    auto view = [&](const char* section, const std::string& name, std::size_t count, auto&& value) {
      if (count == 0) return;
      file.write("$");
      file.write(section);
      file.write("\n1\n\"");
      file.write(name);
      file.write("\"\n1\n0\n3\n0\n1\n");
      file.put_number(count);
      file.put('\n');
      for (std::size_t i = 0; i < count; ++i) {
        out.integer(std::int32_t(i + 1));
        out.real(double(value(i)));
        out.end_line();
      }
      out.end_section(section[0] == 'N' ? "$EndNodeData\n" : "$EndElementData\n");
    };
    const auto cell_at = [&](std::size_t position) {
      return position < c ? order[position] : std::size_t(groups.hex[position - c]);
    };
    for (const auto& a : m.point_ints) view("NodeData", a.name, n, [&](std::size_t i) { return a.values[i]; });
    for (const auto& a : m.cell_ints)
      view("ElementData", a.name, elements, [&](std::size_t position) { return a.values[cell_at(position)]; });
    for (const auto& a : m.cell_doubles)
      view("ElementData", a.name, elements, [&](std::size_t position) { return a.values[cell_at(position)]; });
  });
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` as Gmsh MSH 4.1 (binary unless `encoding` says ASCII). Hexes are
/// elements of type 5 grouped into one volume entity and physical group per hex volume, named
/// after it, in increasing volume and, within one, in the mesh's order; element tags 1..M
/// follow that file order (hex index + 1 when hex_volume is sorted). Boundary group g is surface
/// entity and physical group V + 1 + g (V: the number of volumes, counting named ones), of the
/// group's name, holding its faces as quads (type 3, element tags after the hexes, counter-
/// clockwise seen from outside their hex): gmshToFoam makes one patch of each (it reads ASCII
/// files only) and one cellZone of each volume. "level", "layer", "volume" and `cell_data` become
/// views; a quad carries the value of its hex.
/// \throws Sweep_error before a file is opened on bad input (`Error_code::invalid_argument`:
/// a non-finite point, a data array of the wrong size or name, a volume or group name that is
/// not valid or clashes; `Error_code::invalid_mesh`: a hex that refers to a missing point), and
/// `Error_code::io_error` when a file cannot be written; nothing is left on disk then.
template <class Point>
void write_msh(const std::string& path, const Hex_mesh<Point>& mesh, const Cell_data& cell_data = {},
               Msh_encoding encoding = Msh_encoding::binary) {
  internal::write_msh_arrays(path, internal::hex_mesh_arrays(mesh, cell_data), encoding);
}

} // namespace Sweep_mesher_3

#endif
