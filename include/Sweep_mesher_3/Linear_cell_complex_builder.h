// SPDX-License-Identifier: GPL-3.0-or-later
// Builds a CGAL 3D Linear_cell_complex (combinatorial map) from a Hex_mesh in linear time: one
// 3-cell per hexahedron, one vertex attribute per point shared by all its darts, interior faces
// 3-sewn. Faces are paired through a hash map keyed by their sorted node indices.
#ifndef SWEEP_MESHER_3_LINEAR_CELL_COMPLEX_BUILDER_H
#define SWEEP_MESHER_3_LINEAR_CELL_COMPLEX_BUILDER_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>

#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Linear_cell_complex_traits.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Meshes
/// A linear cell complex a Hex_mesh over `Kernel` can be built into: a 3D combinatorial map in
/// 3D space with CGAL's default attributes (vertex attributes holding the points).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
using Hex_linear_cell_complex = CGAL::Linear_cell_complex_for_combinatorial_map<
    3, 3, CGAL::Linear_cell_complex_traits<3, Kernel>>;

namespace internal {

// The six faces of a VTK hexahedron as node cycles, in the orientation CGAL's make_hexahedron
// gives a positively oriented hexahedron (beta1 runs clockwise seen from outside). With CGAL's
// corners c0..c7, make_hexahedron(c0..c7) is this for c = (v0,v1,v2,v3,v7,v4,v5,v6).
constexpr int hex_face_nodes[6][4] = {
    {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}, {0, 1, 2, 3}, {4, 7, 6, 5}};

constexpr std::uint32_t no_face = std::numeric_limits<std::uint32_t>::max();

// Open-addressing hash map from a face's sorted node indices to the first face seen with
// them. Sized for every face of every hexahedron at load <= 3/4, so it never grows; one flat
// array instead of a node per face pairs faces about 3x faster than std::unordered_map.
class Face_table {
public:
  struct Slot {
    std::array<std::uint32_t, 4> key;
    std::uint32_t face;
  };

  explicit Face_table(std::size_t max_faces) {
    std::size_t capacity = 16;
    while (capacity < max_faces + max_faces / 3 + 1) capacity *= 2;
    slots_.assign(capacity, Slot{{empty, 0, 0, 0}, 0});
  }

  // The slot of `key`: a new one holding `face` (second = true), or the existing one.
  std::pair<Slot*, bool> insert(const std::array<std::uint32_t, 4>& key, std::uint32_t face) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.key[0] == empty) {
        s = Slot{key, face};
        return {&s, true};
      }
      if (s.key == key) return {&s, false};
    }
  }

private:
  // Node indices are below the number of points, itself at most 2^32 - 1.
  static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();

  static std::size_t hash(const std::array<std::uint32_t, 4>& k) {
    std::uint64_t h = ((std::uint64_t(k[0]) << 32) | k[1]) * 0x9E3779B97F4A7C15ull;
    h ^= ((std::uint64_t(k[2]) << 32) | k[3]) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h *= 0xC2B2AE3D27D4EB4Full;
    return std::size_t(h ^ (h >> 31));
  }

  std::vector<Slot> slots_;
};

template <class Hexahedron>
std::array<std::uint32_t, 4> face_cycle(const Hexahedron& hex, int f) {
  return {hex[hex_face_nodes[f][0]], hex[hex_face_nodes[f][1]], hex[hex_face_nodes[f][2]],
          hex[hex_face_nodes[f][3]]};
}

inline std::string face_name(const std::array<std::uint32_t, 4>& c) {
  return "(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) +
         "," + std::to_string(c[3]) + ")";
}

// Position in `other` where face cycle `c` must start so that other[j] follows c[k] backwards:
// two sewn faces run through their common nodes in opposite directions.
inline int opposite_start(const std::array<std::uint32_t, 4>& c,
                          const std::array<std::uint32_t, 4>& other) {
  for (int j = 0; j < 4; ++j)
    if (other[j] == c[0])
      return (other[(j + 1) % 4] == c[3] && other[(j + 2) % 4] == c[2] &&
              other[(j + 3) % 4] == c[1]) ? j : -1;
  return -1;
}

inline std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

template <class Point_3>
void check_hex_nodes(const Hex_mesh<Point_3>& mesh) {
  const std::size_t nh = mesh.hexes.size();
  const std::size_t np = mesh.points.size();
  if (nh > (std::numeric_limits<std::uint32_t>::max() - 1) / 8)
    throw Sweep_error(Error_code::invalid_argument,
                      "too many hexahedra for 32-bit face indices: " + std::to_string(nh));
  for (std::size_t h = 0; h < nh; ++h) {
    const auto& hex = mesh.hexes[h];
    for (int i = 0; i < 8; ++i) {
      if (hex[i] >= np)
        throw Sweep_error(Error_code::invalid_mesh,
                          "hexahedron " + std::to_string(h) + " has node index " +
                              std::to_string(hex[i]) + " but the mesh has " +
                              std::to_string(np) + " points");
      for (int j = 0; j < i; ++j)
        if (hex[i] == hex[j])
          throw Sweep_error(Error_code::invalid_mesh,
                            "hexahedron " + std::to_string(h) + " repeats node " +
                                std::to_string(hex[i]) + ": it is degenerate");
    }
  }
}

// partner[6*h+f] = 6*h'+f' for the face f' of hexahedron h' that face f of h is glued to,
// no_face on the boundary.
template <class Point_3>
std::vector<std::uint32_t> pair_hex_faces(const Hex_mesh<Point_3>& mesh) {
  const std::size_t nh = mesh.hexes.size();
  std::vector<std::uint32_t> partner(6 * nh, no_face);
  // A face found in the table is already paired if its partner[] is set.
  Face_table first_face(6 * nh);
  for (std::size_t h = 0; h < nh; ++h) {
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t id = std::uint32_t(6 * h + f);
      std::array<std::uint32_t, 4> key = face_cycle(mesh.hexes[h], f);
      std::sort(key.begin(), key.end());
      const auto [slot, inserted] = first_face.insert(key, id);
      if (inserted) continue;
      const std::uint32_t other = slot->face;
      const auto c = face_cycle(mesh.hexes[h], f);
      const auto oc = face_cycle(mesh.hexes[other / 6], int(other % 6));
      if (partner[other] != no_face)
        throw Sweep_error(Error_code::invalid_mesh,
                          "non-manifold mesh: face " + face_name(c) +
                              " is shared by more than two hexahedra (" +
                              std::to_string(other / 6) + ", " +
                              std::to_string(partner[other] / 6) + " and " +
                              std::to_string(h) + ")");
      if (opposite_start(c, oc) < 0)
        throw Sweep_error(Error_code::invalid_mesh,
                          "hexahedra " + std::to_string(other / 6) + " and " +
                              std::to_string(h) + " share the nodes of face " + face_name(c) +
                              " but not as opposite faces: the mesh is inconsistently "
                              "oriented or folded");
      partner[other] = id;
      partner[id] = other;
    }
  }
  return partner;
}

// A point's darts form one 0-cell only if its hex corners are connected through glued faces;
// otherwise is_valid() would find one attribute on several vertices. Union-find on corners.
template <class Point_3>
void check_manifold_vertices(const Hex_mesh<Point_3>& mesh,
                             const std::vector<std::uint32_t>& partner) {
  const std::size_t nh = mesh.hexes.size();
  std::vector<std::uint32_t> parent(8 * nh);
  for (std::uint32_t c = 0; c < parent.size(); ++c) parent[c] = c;
  for (std::size_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t other = partner[6 * h + f];
      if (other == no_face || other < 6 * h) continue;
      const auto& ohex = mesh.hexes[other / 6];
      for (int k = 0; k < 4; ++k) {
        const int corner = hex_face_nodes[f][k];
        const int ocorner = int(std::find(ohex.begin(), ohex.end(), mesh.hexes[h][corner]) -
                                ohex.begin());
        const std::uint32_t a = find_root(parent, std::uint32_t(8 * h + corner));
        const std::uint32_t b = find_root(parent, std::uint32_t(8 * (other / 6) + ocorner));
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  std::vector<std::uint32_t> point_root(mesh.points.size(), no_face);
  for (std::size_t h = 0; h < nh; ++h)
    for (int i = 0; i < 8; ++i) {
      const std::uint32_t p = mesh.hexes[h][i];
      const std::uint32_t r = find_root(parent, std::uint32_t(8 * h + i));
      if (point_root[p] == no_face)
        point_root[p] = r;
      else if (point_root[p] != r)
        throw Sweep_error(Error_code::invalid_mesh,
                          "non-manifold mesh: the hexahedra around point " +
                              std::to_string(p) +
                              " are not connected through faces (hexahedron " +
                              std::to_string(h) + " touches the others only at a vertex or "
                              "an edge there)");
    }
}

template <class Attribute>
constexpr bool is_enabled_attribute() {
  return !std::is_void<Attribute>::value && !std::is_same<Attribute, CGAL::Void>::value;
}

template <class Attribute>
constexpr bool has_integral_info() {
  if constexpr (is_enabled_attribute<Attribute>())
    return std::is_integral<typename Attribute::Info>::value;
  else
    return false;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Meshes
/// Appends the hexahedra of `mesh` to `lcc` (a 3D linear cell complex on a combinatorial map
/// whose points are `Point_3`): one 3-cell per hexahedron, with each interior face 3-sewn to
/// its neighbour's. A positively oriented hexahedron (VTK order) gives the 3-cell CGAL's
/// make_hexahedron(v0,v1,v2,v3,v7,v4,v5,v6) would; the geometry is not looked at. Every point
/// used by a hexahedron gets one vertex attribute, created in point order and shared by all
/// the darts of that vertex. If the complex's vertex attributes have an integral info, it
/// receives the point index; if it has 3-attributes, each 3-cell gets one, whose integral info
/// (if any) receives the hex index. Near-linear time (hashing, union-find), linear memory.
/// Throws Sweep_error(invalid_mesh) on an index out of range, a repeated node, a face shared
/// by three hexahedra, neighbours oriented inconsistently, or hexahedra meeting only at a
/// vertex or an edge; `lcc` is then unchanged.
template <class LCC, class Point_3>
void build_linear_cell_complex(const Hex_mesh<Point_3>& mesh, LCC& lcc) {
  static_assert(LCC::dimension == 3 && LCC::ambient_dimension == 3,
                "build_linear_cell_complex needs a 3D linear cell complex in 3D space");
  static_assert(std::is_same<typename LCC::Point, Point_3>::value,
                "the complex's points must have the mesh's point type");
  using Dart_handle = typename LCC::Dart_handle;
  using Vertex_attribute = typename LCC::template Attribute_type<0>::type;
  using Volume_attribute = typename LCC::template Attribute_type<3>::type;

  // Every check comes before the first change to lcc.
  internal::check_hex_nodes(mesh);
  const std::vector<std::uint32_t> partner = internal::pair_hex_faces(mesh);
  internal::check_manifold_vertices(mesh, partner);

  const std::size_t nh = mesh.hexes.size();
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& hex : mesh.hexes)
    for (std::uint32_t p : hex) used[p] = 1;
  std::vector<typename LCC::Vertex_attribute_handle> vertex(mesh.points.size());
  for (std::size_t p = 0; p < mesh.points.size(); ++p) {
    if (!used[p]) continue;
    if constexpr (internal::has_integral_info<Vertex_attribute>())
      vertex[p] = lcc.create_vertex_attribute(
          mesh.points[p], static_cast<typename Vertex_attribute::Info>(p));
    else
      vertex[p] = lcc.create_vertex_attribute(mesh.points[p]);
  }

  // Face f of a hexahedron, starting at node hex_face_nodes[f][0], from its dart of face 0.
  auto face_dart = [&lcc](Dart_handle d0, int f) -> Dart_handle {
    switch (f) {
      case 0: return d0;
      case 1: return lcc.beta(d0, 1, 1, 2);
      case 2: return lcc.beta(d0, 1, 1, 2, 1, 1, 2);
      case 3: return lcc.beta(d0, 1, 1, 2, 1, 1, 2, 1, 1, 2);
      case 4: return lcc.beta(d0, 0, 2);
      default: return lcc.beta(d0, 1, 1, 2, 1, 1, 2, 1, 1, 2, 1, 2);
    }
  };

  std::vector<Dart_handle> first_dart(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const auto& hex = mesh.hexes[h];
    std::array<Dart_handle, 6> face;
    for (int f = 0; f < 6; ++f) {
      const int* n = internal::hex_face_nodes[f];
      face[f] = lcc.make_quadrangle(vertex[hex[n[0]]], vertex[hex[n[1]]], vertex[hex[n[2]]],
                                    vertex[hex[n[3]]]);
    }
    first_dart[h] = lcc.make_combinatorial_hexahedron(face[0], face[1], face[2], face[3],
                                                      face[4], face[5]);
    if constexpr (internal::is_enabled_attribute<Volume_attribute>()) {
      if constexpr (internal::has_integral_info<Volume_attribute>())
        lcc.template set_attribute<3>(
            first_dart[h], lcc.template create_attribute<3>(
                               static_cast<typename Volume_attribute::Info>(h)));
      else
        lcc.template set_attribute<3>(first_dart[h], lcc.template create_attribute<3>());
    }

    // Sew to the neighbours built before; the attributes are already shared, so only the
    // beta3 links are missing.
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t other = partner[6 * h + f];
      if (other == internal::no_face || other / 6 >= h) continue;
      const auto c = internal::face_cycle(hex, f);
      const auto oc = internal::face_cycle(mesh.hexes[other / 6], int(other % 6));
      const int j0 = internal::opposite_start(c, oc);
      Dart_handle d = face[f];
      Dart_handle od = face_dart(first_dart[other / 6], int(other % 6));
      // The dart leaving c[k] pairs with the dart leaving c[k+1] = oc[j0-k-1].
      for (int j = 0; j < (j0 + 3) % 4; ++j) od = lcc.beta(od, 1);
      for (int k = 0; k < 4; ++k) {
        lcc.template basic_link_beta_for_involution<3>(d, od);
        d = lcc.beta(d, 1);
        od = lcc.beta(od, 0);
      }
    }
  }
}

} // namespace Sweep_mesher_3

#endif
