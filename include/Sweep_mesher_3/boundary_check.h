// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary of a hex mesh (the faces in one hex only) and whether it intersects itself:
// a swept volume that overlaps itself (a path that comes back on itself, a profile too large
// for it) can consist of valid hexes only, so the inversion test alone does not see it.
#ifndef SWEEP_MESHER_3_BOUNDARY_CHECK_H
#define SWEEP_MESHER_3_BOUNDARY_CHECK_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Quality
/// What check_boundary() finds: the boundary faces and the pairs of them that intersect.
struct Boundary_check {
  static constexpr std::size_t max_listed = 100;  ///< the most pairs `intersections` lists
  std::size_t faces = 0;  ///< the boundary faces tested
  /// Pairs of boundary faces that share no node but intersect: the volume overlaps itself.
  std::size_t intersecting_pairs = 0;
  /// The first max_listed of those pairs, ascending.
  std::vector<std::pair<Hex_face, Hex_face>> intersections;
};

/// \ingroup PkgSweepMesher3Quality
/// The faces of `mesh` that lie in one hex only, ordered by hex and face. Faces are bucketed
/// by their smallest node (a counting sort, O(h) for h hexes), and compared within a bucket,
/// which holds a dozen faces or so.
/// \throws Sweep_error on a hex that refers to a missing node or more than 2^32 hexes.
template <class Point_3>
std::vector<Hex_face> boundary_faces(const Hex_mesh<Point_3>& mesh) {
  const std::size_t n = mesh.points.size();
  if (mesh.hexes.size() > std::numeric_limits<std::uint32_t>::max())
    throw Sweep_error(Error_code::invalid_argument, "boundary_faces: more than 2^32 hexes");
  const auto sorted_face = [&](std::size_t h, int f) {
    std::array<std::uint32_t, 4> k;
    for (int i = 0; i < 4; ++i) {
      k[i] = mesh.hexes[h][outward_hex_faces[f][i]];
      if (k[i] >= n)
        throw Sweep_error(Error_code::invalid_mesh, "boundary_faces: hex " + std::to_string(h) + " refers to node " +
                                                        std::to_string(k[i]) + " but the mesh has " + std::to_string(n) +
                                                        " points");
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) ++start[sorted_face(h, f)[0] + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  struct Entry {
    std::array<std::uint32_t, 3> rest;  // the other three nodes, ascending
    Hex_face face;
  };
  std::vector<Entry> entries(start[n]);
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (std::uint8_t f = 0; f < 6; ++f) {
      const auto k = sorted_face(h, f);
      entries[next[k[0]]++] = {{k[1], k[2], k[3]}, {std::uint32_t(h), f}};
    }
  std::vector<Hex_face> boundary;
  for (std::size_t v = 0; v < n; ++v) {
    const auto first = entries.begin() + start[v], last = entries.begin() + start[v + 1];
    std::sort(first, last, [](const Entry& a, const Entry& b) {
      return a.rest != b.rest ? a.rest < b.rest : a.face.hex < b.face.hex;
    });
    for (auto e = first; e != last;) {
      auto same = e + 1;
      while (same != last && same->rest == e->rest) ++same;
      if (same == e + 1) boundary.push_back(e->face);
      e = same;
    }
  }
  std::sort(boundary.begin(), boundary.end(),
            [](const Hex_face& a, const Hex_face& b) { return a.hex != b.hex ? a.hex < b.hex : a.face < b.face; });
  return boundary;
}

namespace internal {

// check_boundary() on faces given by `corners(i, nodes, points)`, which fills face i's four
// node numbers and double points: a mesh in memory, or a streamed sweep's boundary nodes.
template <class Corners>
Boundary_check check_boundary_faces(const std::vector<Hex_face>& faces, const Corners& corners) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  Boundary_check check;
  check.faces = faces.size();
  std::vector<std::array<std::uint32_t, 4>> nodes;
  std::vector<std::array<K::Triangle_3, 2>> triangles;
  std::vector<Box> boxes;
  nodes.reserve(faces.size());
  triangles.reserve(faces.size());
  boxes.reserve(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    std::array<std::uint32_t, 4> q;
    std::array<K::Point_3, 4> p;
    corners(i, q, p);
    boxes.emplace_back(p[0].bbox() + p[1].bbox() + p[2].bbox() + p[3].bbox(), nodes.size());
    nodes.push_back(q);
    triangles.push_back({K::Triangle_3(p[0], p[1], p[2]), K::Triangle_3(p[0], p[2], p[3])});
  }
  std::vector<std::pair<std::size_t, std::size_t>> hits;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const std::size_t i = x.info(), j = y.info();
    for (auto a : nodes[i])
      if (std::find(nodes[j].begin(), nodes[j].end(), a) != nodes[j].end()) return;
    for (const auto& s : triangles[i])
      for (const auto& t : triangles[j])
        if (!s.is_degenerate() && !t.is_degenerate() && CGAL::do_intersect(s, t)) {
          hits.emplace_back(std::min(i, j), std::max(i, j));
          return;
        }
  });
  std::sort(hits.begin(), hits.end());
  check.intersecting_pairs = hits.size();
  for (std::size_t k = 0; k < hits.size() && k < Boundary_check::max_listed; ++k)
    check.intersections.emplace_back(faces[hits[k].first], faces[hits[k].second]);
  return check;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Quality
/// Whether the boundary `faces` of `mesh` intersects itself away from where faces meet: a
/// swept volume that overlaps itself (a path that comes back on itself, a profile too large for
/// it) can consist of valid hexes only, so the inversion test alone does not see it. Pairs of
/// faces that share a node are left out, since a fold between neighbours inverts a hex, which
/// the quality report counts. Each face is split into two triangles along the diagonal from its
/// first node; candidate pairs come from a box intersection (O(n log n + pairs) for n faces; on
/// a smooth boundary a face's box meets only those of faces that share its nodes) and are
/// decided by exact predicates on the double co-ordinates. sweep() passes the faces of its
/// boundary groups.
/// \throws Sweep_error on a face or node that is not in the mesh.
template <class Point_3>
Boundary_check check_boundary(const Hex_mesh<Point_3>& mesh, const std::vector<Hex_face>& faces) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  return internal::check_boundary_faces(faces, [&](std::size_t i, std::array<std::uint32_t, 4>& q,
                                                   std::array<K::Point_3, 4>& p) {
    const Hex_face& f = faces[i];
    if (f.hex >= mesh.hexes.size() || f.face >= 6)
      throw Sweep_error(Error_code::invalid_argument, "check_boundary: face " + std::to_string(f.face) + " of hex " +
                                                          std::to_string(f.hex) + " is not in the mesh");
    for (int k = 0; k < 4; ++k) {
      q[k] = mesh.hexes[f.hex][outward_hex_faces[f.face][k]];
      if (q[k] >= mesh.points.size())
        throw Sweep_error(Error_code::invalid_mesh, "check_boundary: hex " + std::to_string(f.hex) + " refers to node " +
                                                        std::to_string(q[k]) + " but the mesh has " +
                                                        std::to_string(mesh.points.size()) + " points");
      const auto& m = mesh.points[q[k]];
      p[k] = K::Point_3(CGAL::to_double(m.x()), CGAL::to_double(m.y()), CGAL::to_double(m.z()));
    }
  });
}

template <class Point_3>
Boundary_check check_boundary(const Hex_mesh<Point_3>& mesh) {
  return check_boundary(mesh, boundary_faces(mesh));
}

/// \ingroup PkgSweepMesher3Quality
/// The boundary test's fields of the tool's JSON report, without the enclosing braces:
/// "boundary_faces", "boundary_intersections" and "intersecting_boundary_faces".
inline std::string to_json_fields(const Boundary_check& b) {
  std::string o = "\"boundary_faces\": " + std::to_string(b.faces) +
                  ",\n  \"boundary_intersections\": " + std::to_string(b.intersecting_pairs) +
                  ",\n  \"intersecting_boundary_faces\": [";
  for (std::size_t i = 0; i < b.intersections.size(); ++i) {
    const auto& [x, y] = b.intersections[i];
    o += std::string(i ? ", " : "") + "[{\"hex\": " + std::to_string(x.hex) + ", \"face\": " + std::to_string(int(x.face)) +
         "}, {\"hex\": " + std::to_string(y.hex) + ", \"face\": " + std::to_string(int(y.face)) + "}]";
  }
  return o + "]";
}

/// \ingroup PkgSweepMesher3Quality
/// One line: the boundary's faces and its intersecting pairs.
inline std::string to_text(const Boundary_check& b) {
  std::string o = "boundary: " + std::to_string(b.faces) + " faces, " + std::to_string(b.intersecting_pairs) +
                  " pairs intersecting";
  if (!b.intersections.empty()) {
    const auto& [x, y] = b.intersections.front();
    o += " (hex #" + std::to_string(x.hex) + " with hex #" + std::to_string(y.hex) +
         (b.intersecting_pairs > 1 ? ", ...)" : ")");
  }
  return o + "\n";
}

} // namespace Sweep_mesher_3

#endif
