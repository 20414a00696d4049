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

using Msh_box = std::array<double, 6>;  // x, y, z minima then maxima

// The parts of an MSH 4.1 file in their order. write_msh_arrays() and the streamed sweep
// (stream_sweep.h) both write through them, so a streamed file is the in-memory one, byte for byte.
struct Msh_parts {
  Atomic_file& file;
  Msh_writer out;

  Msh_parts(Atomic_file& f, bool binary) : file(f), out(f, binary) {}

  // $MeshFormat, $PhysicalNames and $Entities: the groups' surfaces (tags first_group_tag + g)
  // and the regions' entities (tags region + 1) with their boxes. Returns where each region's
  // box lies in the file, for a streamed writer to fill in once it has seen the nodes.
  std::vector<std::uint64_t> prelude(int dim, const std::vector<std::int32_t>& regions,
                                     const std::vector<std::string>& region_names,
                                     const std::vector<std::string>& group_names, std::size_t first_group_tag,
                                     const std::vector<Msh_box>& boxes, const std::vector<Msh_box>& group_boxes) {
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
    file.put_number(regions.size() + group_names.size());
    file.put('\n');
    for (std::size_t g = 0; g < group_names.size(); ++g) physical_name(2, first_group_tag + g, group_names[g]);
    for (std::size_t s = 0; s < regions.size(); ++s) physical_name(dim, std::size_t(regions[s]) + 1, region_names[s]);
    file.write("$EndPhysicalNames\n");

    std::vector<std::uint64_t> box_at;
    const auto entity = [&](std::size_t tag, const Msh_box& box) {
      out.integer(std::int32_t(tag));
      box_at.push_back(file.position());
      for (double b : box) out.real(b);
      out.size(1);
      out.integer(std::int32_t(tag));
      out.size(0);
      out.end_line();
    };
    file.write("$Entities\n");
    out.size(0);
    out.size(0);
    out.size(dim == 2 ? regions.size() : group_names.size());
    out.size(dim == 3 ? regions.size() : 0);
    out.end_line();
    for (std::size_t g = 0; g < group_names.size(); ++g) entity(first_group_tag + g, group_boxes[g]);
    box_at.clear();
    for (std::size_t s = 0; s < regions.size(); ++s) entity(std::size_t(regions[s]) + 1, boxes[s]);
    out.end_section("$EndEntities\n");
    return box_at;
  }

  // All n nodes in one block, on the entity `entity_tag` of dimension `dim`: tags 1..n in
  // order, then the coordinates, which node() writes one after another.
  void begin_nodes(std::size_t n, int dim, std::int32_t entity_tag) {
    file.write("$Nodes\n");
    out.size(1);
    out.size(n);
    out.size(n == 0 ? 0 : 1);
    out.size(n);
    out.end_line();
    out.integer(dim);
    out.integer(entity_tag);
    out.integer(0);
    out.size(n);
    out.end_line();
    for (std::size_t i = 0; i < n; ++i) {
      out.size(i + 1);
      out.end_line();
    }
  }
  void node(const double* xyz) {
    out.real(xyz[0]);
    out.real(xyz[1]);
    out.real(xyz[2]);
    out.end_line();
  }
  void end_nodes() { out.end_section("$EndNodes\n"); }

  void begin_elements(std::size_t blocks, std::size_t elements) {
    file.write("$Elements\n");
    out.size(blocks);
    out.size(elements);
    out.size(elements == 0 ? 0 : 1);
    out.size(elements);
    out.end_line();
  }
  void element_block(int dim, std::size_t entity_tag, std::int32_t type, std::size_t count) {
    out.integer(dim);
    out.integer(std::int32_t(entity_tag));
    out.integer(type);
    out.size(count);
    out.end_line();
  }
  // Element `tag` of the 0-based node indices nodes[order[k]] (order: the format's node order).
  template <class Nodes>
  void element(std::size_t tag, const Nodes& nodes, std::size_t count, const int* order = nullptr) {
    out.size(tag);
    for (std::size_t k = 0; k < count; ++k)
      out.size(std::uint64_t(nodes[order != nullptr ? std::size_t(order[k]) : k]) + 1);
    out.end_line();
  }
  void end_elements() { out.end_section("$EndElements\n"); }

  // A view: name, time 0, step 0, one component, then (tag, value) pairs for tags 1..count.
  template <class Value>
  void view(const char* section, const std::string& name, std::size_t count, const Value& value) {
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
  }
};

inline const Msh_box empty_msh_box = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

inline void extend_msh_box(Msh_box& box, const double* p) {
  for (std::size_t d = 0; d < 3; ++d) {
    box[d] = std::min(box[d], p[d]);
    box[d + 3] = std::max(box[d + 3], p[d]);
  }
}

// A box that holds no node is written as a finite empty box.
inline Msh_box finite_msh_box(const Msh_box& box) { return box[0] > box[3] ? Msh_box{0, 0, 0, 0, 0, 0} : box; }

// The tag after the regions' (tags region + 1): boundary group g is first_group_tag + g.
// gmshToFoam keys physical names by tag alone, whatever their dimension.
inline std::size_t msh_first_group_tag(std::size_t named_regions, std::int32_t last_region) {
  return std::max<std::size_t>(named_regions, std::size_t(last_region) + 1) + 1;
}

// The boxes of the boundary groups' faces, from their nodes' coordinates `xyz(node)`.
template <class Coordinates>
std::vector<Msh_box> msh_group_boxes(const Face_groups& groups, const Coordinates& xyz) {
  std::vector<Msh_box> boxes(groups.size(), empty_msh_box);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f)
      for (std::uint32_t node : groups.nodes(f)) extend_msh_box(boxes[g], xyz(node));
  for (auto& box : boxes) box = finite_msh_box(box);
  return boxes;
}

// The groups' quads after the cells (tags cells + 1 ...), one block per non-empty group.
inline void write_msh_group_faces(Msh_parts& msh, const Face_groups& groups, std::size_t first_group_tag,
                                  std::size_t cells) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups.start[g + 1] == groups.start[g]) continue;
    msh.element_block(2, first_group_tag + g, gmsh_element_type(2, groups.face_nodes), groups.start[g + 1] - groups.start[g]);
    for (std::size_t f = groups.start[g]; f < groups.start[g + 1]; ++f) {
      const auto nodes = groups.nodes(f);
      msh.element(cells + f + 1, nodes, nodes.size());
    }
  }
}

inline std::size_t non_empty_groups(const Face_groups& groups) {
  std::size_t blocks = 0;
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups.start[g + 1] > groups.start[g]) ++blocks;
  return blocks;
}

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
  const auto xyz = [&](std::uint32_t node) { return &m.xyz[3 * std::size_t(node)]; };
  std::vector<Msh_box> boxes(regions.size(), empty_msh_box);
  std::vector<std::size_t> block_start(regions.size() + 1, 0);
  std::vector<std::uint32_t> slot_of(c);
  std::size_t slot = 0;
  for (std::size_t i = 0; i < c; ++i) {
    const std::int32_t r = region_of(i);
    if (regions[slot] != r)
      slot = std::size_t(std::lower_bound(regions.begin(), regions.end(), r) - regions.begin());
    slot_of[i] = std::uint32_t(slot);
    ++block_start[slot + 1];
    for (std::size_t k = 0; k < corners; ++k) extend_msh_box(boxes[slot], xyz(m.connectivity[i * corners + k]));
  }
  for (auto& box : boxes) box = finite_msh_box(box);
  const std::size_t first_group_tag = msh_first_group_tag(m.region_names.size(), regions.back());
  const std::vector<Msh_box> group_boxes = msh_group_boxes(groups, xyz);
  std::vector<std::string> region_names;
  for (std::int32_t r : regions) region_names.push_back(m.region_name(r));
  for (std::size_t s = 0; s < regions.size(); ++s) block_start[s + 1] += block_start[s];
  std::vector<std::size_t> order(c);  // cells in file order: a stable counting sort by region
  {
    std::vector<std::size_t> next(block_start.begin(), block_start.end() - 1);
    for (std::size_t i = 0; i < c; ++i) order[next[slot_of[i]]++] = i;
  }

  write_file_atomically(path, [&](Atomic_file& file) {
    Msh_parts msh(file, encoding == Msh_encoding::binary);
    msh.prelude(dim, regions, region_names, groups.names, first_group_tag, boxes, group_boxes);
    // All nodes in one block, on the first entity: tags stay index + 1 and in order.
    msh.begin_nodes(n, dim, regions.front() + 1);
    for (std::size_t i = 0; i < n; ++i) msh.node(xyz(std::uint32_t(i)));
    msh.end_nodes();

    // The cells first (tags 1..c), then the groups' quads (tags c + 1 ...), group by group.
    std::size_t blocks = non_empty_groups(groups);
    for (std::size_t s = 0; s < regions.size(); ++s)
      if (block_start[s + 1] > block_start[s]) ++blocks;
    msh.begin_elements(blocks, elements);
    for (std::size_t s = 0; s < regions.size(); ++s) {
      if (block_start[s + 1] == block_start[s]) continue;
      msh.element_block(dim, std::size_t(regions[s]) + 1, element_type, block_start[s + 1] - block_start[s]);
      for (std::size_t position = block_start[s]; position < block_start[s + 1]; ++position)
        msh.element(position + 1, m.connectivity + order[position] * corners, corners, dim == 3 ? gmsh_hex_node : nullptr);
    }
    write_msh_group_faces(msh, groups, first_group_tag, c);
    msh.end_elements();

    // Element views cover the groups' quads too, with the value of the hex each bounds, so
    // that every element has a value (meshio splits a view over the element blocks).
    const auto cell_at = [&](std::size_t position) {
      return position < c ? order[position] : std::size_t(groups.hex[position - c]);
    };
    for (const auto& a : m.point_ints) msh.view("NodeData", a.name, n, [&](std::size_t i) { return a.values[i]; });
    for (const auto& a : m.cell_ints)
      msh.view("ElementData", a.name, elements, [&](std::size_t position) { return a.values[cell_at(position)]; });
    for (const auto& a : m.cell_doubles)
      msh.view("ElementData", a.name, elements, [&](std::size_t position) { return a.values[cell_at(position)]; });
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
