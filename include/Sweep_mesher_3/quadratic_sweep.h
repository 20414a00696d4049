// SPDX-License-Identifier: GPL-3.0-or-later
// Quadratic hexahedra by sweeping: the linear sweep of the volume refined by two in every
// direction (loops, chains, levels and the source mesh), whose 2 x 2 x 2 blocks of hexes
// become one 27-node (or, without face and cell centres, 20-node) hex. The refined loops'
// new nodes are the linking sides' own points, so that every boundary node lies on the true
// caps and sides, and the inner ones are the level maps' images.
#ifndef SWEEP_MESHER_3_QUADRATIC_SWEEP_H
#define SWEEP_MESHER_3_QUADRATIC_SWEEP_H

#include <Sweep_mesher_3/Quadratic_hex_mesh.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/quadratic_quality.h>
#include <Sweep_mesher_3/sweep.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// What sweep_quadratic() returns.
template <class Kernel>
struct Quadratic_sweep_result {
  /// The quadratic hexes, positively oriented, with the refined sweep's boundary groups.
  Quadratic_hex_mesh<typename Kernel::Point_3> mesh;
  /// The quadratic hexes' quality (quadratic_quality_report); empty with `compute_quality(false)`.
  Quality_report report;
  /// The linear sweep of the refined volume whose nodes `mesh` regroups: its mesh (8 linear
  /// hexes per quadratic one), its own report and boundary test, its statistics.
  Sweep_result<Kernel> refined;
};

namespace internal {

/// The volume and source mesh refined by two, and per coarse face (in source_mesh.faces()
/// order) the 3 x 3 grid of its refined nodes, grid[a][b] with a along the face's first side
/// (corner 0 to 1 of its halfedge cycle) and b along its last (corner 0 to 3).
template <class Kernel>
struct Refined_sweep_input {
  Sweep_volume_3<Kernel> volume;
  Quad_mesh<Kernel> source_mesh;
  std::vector<std::array<std::array<std::uint32_t, 3>, 3>> grid;
};

// The loops of a cap with a node between each pair: the linking side's point at the chain's
// mid-parameter (t = 0 on the source, 1 on the target), in (u,v) by the closest point on the
// cap's surface, started at the (u,v) midpoint.
template <class Kernel>
std::vector<std::vector<typename Kernel::Point_2>> refined_loops(const Sweep_volume_3<Kernel>& volume, bool target,
                                                                 double tolerance, int max_iterations) {
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  const auto& cap = target ? volume.target : volume.source;
  if (volume.chain_starts.size() != cap.loops.size() || volume.sides.size() != cap.loops.size())
    throw Sweep_error(Error_code::invalid_argument, "sweep_quadratic: the volume has " +
                                                        std::to_string(cap.loops.size()) + " loops but chain starts or sides for " +
                                                        std::to_string(volume.chain_starts.size()));
  std::vector<std::vector<Point_2>> loops;
  for (std::size_t l = 0; l < cap.loops.size(); ++l) {
    const auto& loop = cap.loops[l];
    const auto& starts = volume.chain_starts[l];
    const std::size_t m = loop.size();
    if (starts.empty() || starts[0] != 0 || starts.size() != volume.sides[l].size())
      throw Sweep_error(Error_code::invalid_argument, "sweep_quadratic: loop " + std::to_string(l) +
                                                          " has chain starts that do not begin at 0 or do not match its sides");
    std::vector<Point_2> refined;
    refined.reserve(2 * m);
    for (std::size_t c = 0; c < starts.size(); ++c) {
      const std::size_t first = starts[c], end = c + 1 < starts.size() ? starts[c + 1] : m;
      const auto& side = volume.sides[l][c];
      const auto& s = target ? side.target_s : side.source_s;
      if (end <= first || end > m || s.size() != end - first + 1)
        throw Sweep_error(Error_code::invalid_argument,
                          "sweep_quadratic: loop " + std::to_string(l) + ", chain " + std::to_string(c) + ": " +
                              std::to_string(s.size()) + " side parameters for " + std::to_string(end - first) +
                              " edges");
      for (std::size_t i = first; i < end; ++i) {
        const Point_2& a = loop[i];
        const Point_2& b = loop[(i + 1) % m];
        const FT s_mid = (s[i - first] + s[i - first + 1]) / FT(2);
        const auto p = side.surface(s_mid, FT(target ? 1 : 0));
        refined.push_back(a);
        refined.push_back(closest_point_uv<Kernel>(cap.surface, p, Point_2((a.x() + b.x()) / FT(2), (a.y() + b.y()) / FT(2)),
                                                   tolerance, max_iterations));
      }
    }
    loops.push_back(std::move(refined));
  }
  return loops;
}

template <class FT>
std::vector<FT> with_midpoints(const std::vector<FT>& s) {
  std::vector<FT> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) out.push_back((s[i - 1] + s[i]) / FT(2));
    out.push_back(s[i]);
  }
  return out;
}

template <class Kernel>
Refined_sweep_input<Kernel> refine_for_quadratic(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& coarse,
                                                 double tolerance, int max_iterations) {
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Mesh = Quad_mesh<Kernel>;
  using Vertex = typename Mesh::Vertex_index;
  check_all_quads<Kernel>(coarse, "the source cap mesh");
  const auto matched = match_boundary_loops<Kernel>(coarse, volume.source.loops);

  Refined_sweep_input<Kernel> out;
  Sweep_volume_3<Kernel>& fine_volume = out.volume;
  fine_volume = volume;
  fine_volume.source.loops = refined_loops(volume, false, tolerance, max_iterations);
  fine_volume.target.loops = refined_loops(volume, true, tolerance, max_iterations);
  for (auto& starts : fine_volume.chain_starts)
    for (auto& s : starts) s *= 2;
  for (auto& loop_sides : fine_volume.sides)
    for (auto& side : loop_sides) {
      side.source_s = with_midpoints(side.source_s);
      side.target_s = with_midpoints(side.target_s);
    }
  const int r = volume.levels.layers();
  if (volume.levels.kind() == Level_distribution::Kind::uniform) {
    fine_volume.levels = Level_distribution::uniform(2 * r);
  } else {
    fine_volume.levels = Level_distribution::given(with_midpoints(volume.levels.template levels<double>()));
  }

  // The refined source mesh: the coarse vertices first (their node numbers stay), then a node
  // per edge, then one per face.
  Mesh& fine = out.source_mesh;
  auto fine_uv = uv_map<Kernel>(fine);
  const auto uv = uv_map<Kernel>(coarse);
  const auto& surface = volume.source.surface;
  std::vector<std::uint32_t> number(vertex_index_bound<Kernel>(coarse));
  const auto add = [&](const Point_2& p) {
    const Vertex v = fine.add_vertex(surface(p.x(), p.y()));
    fine_uv[v] = p;
    return std::uint32_t(v);
  };
  for (Vertex v : coarse.vertices()) number[std::size_t(v)] = add(uv[v]);
  // On the border, the refined source loop's node between the edge's ends.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> loop_position(vertex_index_bound<Kernel>(coarse), {~0u, 0});
  for (std::size_t l = 0; l < matched.size(); ++l)
    for (std::size_t i = 0; i < matched[l].size(); ++i) loop_position[std::size_t(matched[l][i])] = {std::uint32_t(l), std::uint32_t(i)};
  std::vector<std::uint32_t> edge_node(coarse.number_of_edges() + coarse.number_of_removed_edges());
  for (auto e : coarse.edges()) {
    const auto h = coarse.halfedge(e);
    const Vertex a = coarse.source(h), b = coarse.target(h);
    if (coarse.is_border(e)) {
      const auto [l, i] = loop_position[std::size_t(a)];
      const auto j = loop_position[std::size_t(b)].second;
      const std::size_t m = matched[l].size();
      const std::size_t first = (i + 1) % m == j ? i : j;
      edge_node[std::size_t(e)] = add(fine_volume.source.loops[l][2 * first + 1]);
    } else {
      edge_node[std::size_t(e)] = add(Point_2((uv[a].x() + uv[b].x()) / FT(2), (uv[a].y() + uv[b].y()) / FT(2)));
    }
  }
  const auto fine_point = [&](std::uint32_t v) { return fine_uv[Vertex(v)]; };
  for (auto f : coarse.faces()) {
    std::array<std::uint32_t, 4> c, m;
    auto h = coarse.halfedge(f);
    for (int k = 0; k < 4; ++k, h = coarse.next(h)) {
      c[std::size_t(k)] = number[std::size_t(coarse.target(h))];
      m[std::size_t(k)] = edge_node[std::size_t(coarse.edge(coarse.next(h)))];  // from corner k to k + 1
    }
    // The centre blends the (possibly curved) sides: the edge nodes' mean, twice, less the corners'.
    FT x(0), y(0);
    for (int k = 0; k < 4; ++k) {
      x = x + fine_point(m[std::size_t(k)]).x() / FT(2) - fine_point(c[std::size_t(k)]).x() / FT(4);
      y = y + fine_point(m[std::size_t(k)]).y() / FT(2) - fine_point(c[std::size_t(k)]).y() / FT(4);
    }
    const std::uint32_t z = add(Point_2(x, y));
    const std::array<std::array<std::uint32_t, 4>, 4> children = {
        {{c[0], m[0], z, m[3]}, {m[0], c[1], m[1], z}, {z, m[1], c[2], m[2]}, {m[3], z, m[2], c[3]}}};
    for (const auto& q : children)
      if (fine.add_face(Vertex(q[0]), Vertex(q[1]), Vertex(q[2]), Vertex(q[3])) == Mesh::null_face())
        throw Sweep_error(Error_code::invalid_mesh, "sweep_quadratic: the source cap mesh is not an oriented manifold at face " +
                                                        std::to_string(std::size_t(f)));
    out.grid.push_back({{{c[0], m[3], c[3]}, {m[0], z, m[2]}, {c[1], m[1], c[2]}}});
  }
  return out;
}

// The quadratic hexes of the refined sweep `fine`: coarse hex (face f, layer k) is the block
// of refined hexes over f's children between refined levels 2k and 2k + 2.
template <class Kernel>
Quadratic_hex_mesh<typename Kernel::Point_3> regroup_quadratic(const Refined_sweep_input<Kernel>& input,
                                                               const Sweep_result<Kernel>& fine, Quadratic_hex nodes) {
  const auto& refined = fine.mesh;
  const std::size_t n = input.source_mesh.number_of_vertices(), F = input.grid.size();
  const int r = input.volume.levels.layers() / 2;
  const bool reversed = fine.statistics.reversed_source_faces;
  const int count = int(nodes);
  Quadratic_hex_mesh<typename Kernel::Point_3> mesh;
  mesh.nodes_per_hex = count;
  std::vector<std::uint32_t> full;  // refined node numbers, 27 per hex
  full.reserve(std::size_t(r) * F * 27);
  for (int k = 0; k < r; ++k)
    for (std::size_t f = 0; f < F; ++f)
      for (int i = 0; i < 27; ++i) {
        const int* a = quadratic_hex_node_position[i];
        // The sweep turned every face around when the source faces point against the sweep:
        // then the hex's first axis runs along the face's last side.
        const std::size_t u = std::size_t(reversed ? a[1] + 1 : a[0] + 1), v = std::size_t(reversed ? a[0] + 1 : a[1] + 1);
        // A closed sweep's refined level 2r is its level 0.
        const std::size_t level = std::size_t(2 * k + 1 + a[2]) % std::size_t(fine.statistics.closed ? 2 * r : 2 * r + 1);
        full.push_back(std::uint32_t(level * n + input.grid[f][u][v]));
      }
  // Keep the nodes the hexes use (20-node hexes leave out face and cell centres), in order.
  std::vector<std::uint32_t> renumber(refined.points.size(), ~0u);
  for (std::size_t i = 0; i < full.size(); ++i)
    if (int(i % 27) < count) renumber[full[i]] = 0;
  for (std::size_t v = 0; v < renumber.size(); ++v)
    if (renumber[v] == 0) {
      renumber[v] = std::uint32_t(mesh.points.size());
      mesh.points.push_back(refined.points[v]);
      mesh.node_half_level.push_back(refined.node_level[v]);
    }
  mesh.connectivity.reserve(full.size() / 27 * std::size_t(count));
  for (std::size_t i = 0; i < full.size(); ++i)
    if (int(i % 27) < count) mesh.connectivity.push_back(renumber[full[i]]);
  for (int k = 0; k < r; ++k) mesh.hex_layer.insert(mesh.hex_layer.end(), F, k);
  mesh.hex_volume.assign(std::size_t(r) * F, 0);
  mesh.volume_names = refined.volume_names;

  // Refined face -> the coarse face whose nine nodes hold its four; each coarse face once.
  const std::size_t refined_faces_per_layer = 4 * F;
  for (const Boundary_group& group : refined.boundary_groups) {
    Boundary_group coarse{group.name, group.kind, {}};
    std::unordered_map<std::uint64_t, int> seen;
    for (const Hex_face& face : group.faces) {
      const std::size_t k2 = face.hex / refined_faces_per_layer, child = face.hex % refined_faces_per_layer;
      const std::size_t hex = (k2 / 2) * F + child / 4;
      const std::uint32_t* q = full.data() + hex * 27;
      int found = -1;
      for (int j = 0; j < 6 && found < 0; ++j) {
        bool inside = true;
        for (int c = 0; c < 4 && inside; ++c) {
          const std::uint32_t node = refined.hexes[face.hex][std::size_t(outward_hex_faces[face.face][c])];
          bool any = false;
          for (int i = 0; i < 9; ++i) any = any || q[quadratic_hex_faces[std::size_t(j)][std::size_t(i)]] == node;
          inside = any;
        }
        if (inside) found = j;
      }
      if (found < 0)
        throw Sweep_error(Error_code::invalid_mesh, "sweep_quadratic: boundary group '" + group.name +
                                                        "': a refined face lies on no face of its quadratic hex");
      if (++seen[std::uint64_t(hex) * 6 + std::uint64_t(found)] == 1)
        coarse.faces.push_back({std::uint32_t(hex), std::uint8_t(found)});
    }
    for (const auto& [key, refined_count] : seen)
      if (refined_count != 4)
        throw Sweep_error(Error_code::invalid_mesh, "sweep_quadratic: boundary group '" + group.name + "': face " +
                                                        std::to_string(key % 6) + " of hex " + std::to_string(key / 6) +
                                                        " holds " + std::to_string(refined_count) + " refined faces, not 4");
    mesh.boundary_groups.push_back(std::move(coarse));
  }
  return mesh;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Quadratic hexahedra over the mesh sweep() would make of `volume` from `source_mesh`: hex
/// (quad f, layer k) has the corners of that linear hex's place, and its edge, face and cell
/// nodes are nodes of the sweep of the volume refined by two (every loop edge, chain, level
/// interval and source quad split in two), run with `np` as sweep() takes it. So the nodes on
/// the caps lie on the cap surfaces, those on the linking sides on the sides' surfaces (the
/// loops' new nodes at the sides' mid-parameters), and the inner ones where the level maps put
/// them, smoothed as the linear sweep smooths. `nodes` chooses 20 or 27 nodes a hex.
/// The corners are nodes of the refined sweep, whose levels are the coarse levels with their
/// midpoints: they are not the linear sweep's nodes, whose maps are fitted on other loops.
/// \tparam Kernel a model of `SweepTraits_3` (any CGAL kernel)
/// \param nodes 20 (serendipity) or 27 (triquadratic) nodes a hex
/// \param np the named parameters of sweep(), which runs with them on the refined volume; its
/// `newton_tolerance` and `newton_max_iterations` also place the refined loops' new nodes in
/// the caps' (u,v), and `compute_quality(false)` leaves `report` empty
/// \throws Sweep_error as sweep() does, and (`Error_code::invalid_argument`) when the volume's
/// chains or side parameters do not fit its loops.
template <class Kernel, class NamedParameters = No_parameters>
Quadratic_sweep_result<Kernel> sweep_quadratic(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                                               Quadratic_hex nodes = Quadratic_hex::serendipity_20,
                                               const NamedParameters& np = {}) {
  const double tolerance = internal::get_parameter<internal_np::newton_tolerance_t>(np, 1e-12);
  const int max_iterations = internal::get_parameter<internal_np::newton_max_iterations_t>(np, 50);
  const internal::Refined_sweep_input<Kernel> input =
      internal::refine_for_quadratic<Kernel>(volume, source_mesh, tolerance, max_iterations);
  Quadratic_sweep_result<Kernel> result;
  result.refined = sweep<Kernel>(input.volume, input.source_mesh, np);
  // The refined ring has 2 r layers; the quadratic one needs 3 of its own.
  if (result.refined.statistics.closed && volume.levels.layers() < 3)
    throw Sweep_error(Error_code::invalid_argument,
                      "a closed sweep (the target cap lies on the source cap) needs at least 3 layers, it has " +
                          std::to_string(volume.levels.layers()));
  result.mesh = internal::regroup_quadratic<Kernel>(input, result.refined, nodes);
  if (internal::get_parameter<internal_np::compute_quality_t>(np, true)) {
    result.report = quadratic_quality_report(result.mesh, internal::get_parameter<internal_np::worst_count_t>(np, std::size_t(10)));
    result.report.seconds = result.refined.report.seconds;
  }
  return result;
}

} // namespace Sweep_mesher_3

#endif
