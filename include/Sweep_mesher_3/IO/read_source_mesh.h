// SPDX-License-Identifier: GPL-3.0-or-later
// A user's quad mesh of a volume's source cap, read from OFF, given the (u,v) the projection of
// eq. (15) needs. STOFF files carry them; for plain OFF, boundary vertices take the (u,v) of the
// cap loop node they sit on, and interior vertices the closest point of the cap surface, found
// by Gauss-Newton from a harmonic interpolation of the boundary's (u,v).
#ifndef SWEEP_MESHER_3_IO_READ_SOURCE_MESH_H
#define SWEEP_MESHER_3_IO_READ_SOURCE_MESH_H

#include <Sweep_mesher_3/IO/Quad_mesh_OFF.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <algorithm>
#include <cmath>
#include <string>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// A user's quad mesh of `volume`'s source cap, read from the OFF or STOFF file `path`, with
/// the (u,v) the projection of eq. (15) needs. STOFF files carry them, and the boundary must
/// match the cap's loops; for plain OFF, boundary vertices take the (u,v) of the cap loop node
/// they sit on (and that node's exact position), and interior vertices the closest point of the
/// cap surface, found by Gauss-Newton from a harmonic interpolation of the boundary's (u,v).
/// \throws Sweep_error as read_quad_mesh_off() does; `Error_code::loop_mismatch` when a
/// boundary vertex lies on no loop node or the boundary does not run through the loops in
/// order; `Error_code::invalid_mesh` when an interior vertex lies off the cap's surface.
template <class Kernel>
Quad_mesh<Kernel> read_source_mesh(const std::string& path, const Sweep_volume_3<Kernel>& volume) {
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  bool has_uv = false;
  Quad_mesh<Kernel> mesh = read_quad_mesh_off<Kernel>(path, &has_uv);
  const auto& cap = volume.source;
  if (has_uv) {
    match_boundary_loops<Kernel>(mesh, cap.loops);  // throws, naming the loop, when it does not fit
    return mesh;
  }
  auto uv = uv_map<Kernel>(mesh);
  const auto mesh_loops = boundary_loops<Kernel>(mesh);
  // The loops' nodes in 3D, and the distance below which a vertex sits on a node.
  std::vector<std::pair<typename Kernel::Point_3, Point_2>> nodes;
  double extent = 0;
  for (const auto& loop : cap.loops)
    for (const auto& p : loop) nodes.emplace_back(cap.surface(p.x(), p.y()), p);
  for (const auto& [q, p] : nodes)
    for (const auto& [r, s] : nodes) extent = std::max(extent, CGAL::to_double(CGAL::squared_distance(q, r)));
  const double tolerance2 = 1e-12 * extent;
  std::vector<bool> on_boundary(mesh.number_of_vertices(), false);
  for (const auto& loop : mesh_loops)
    for (Vertex v : loop) {
      const auto nearest = std::min_element(nodes.begin(), nodes.end(), [&](const auto& a, const auto& b) {
        return CGAL::squared_distance(a.first, mesh.point(v)) < CGAL::squared_distance(b.first, mesh.point(v));
      });
      if (CGAL::to_double(CGAL::squared_distance(nearest->first, mesh.point(v))) > tolerance2)
        throw Sweep_error(Error_code::loop_mismatch,
                          "'" + path + "': boundary vertex " + std::to_string(std::size_t(v)) +
                              " lies on no node of the source cap's loops; the mesh's boundary must pass through them");
      uv[v] = nearest->second;
      mesh.point(v) = nearest->first;  // exactly the loop node, so that the sides conform
      on_boundary[std::size_t(v)] = true;
    }
  match_boundary_loops<Kernel>(mesh, cap.loops);
  // Start values: Jacobi sweeps of the neighbour average, then the closest point on the cap.
  std::vector<std::array<double, 2>> guess(mesh.number_of_vertices(), {0.0, 0.0});
  std::array<double, 2> centre{0, 0};
  for (const auto& [q, p] : nodes) centre = {centre[0] + CGAL::to_double(p.x()) / nodes.size(), centre[1] + CGAL::to_double(p.y()) / nodes.size()};
  for (Vertex v : mesh.vertices())
    guess[std::size_t(v)] = on_boundary[std::size_t(v)] ? std::array<double, 2>{CGAL::to_double(uv[v].x()), CGAL::to_double(uv[v].y())} : centre;
  for (int sweep = 0; sweep < 200; ++sweep)
    for (Vertex v : mesh.vertices()) {
      if (on_boundary[std::size_t(v)]) continue;
      std::array<double, 2> sum{0, 0};
      int n = 0;
      for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
        sum[0] += guess[std::size_t(w)][0];
        sum[1] += guess[std::size_t(w)][1];
        ++n;
      }
      guess[std::size_t(v)] = {sum[0] / n, sum[1] / n};
    }
  for (Vertex v : mesh.vertices()) {
    if (on_boundary[std::size_t(v)]) continue;
    const Point_2 start{FT(guess[std::size_t(v)][0]), FT(guess[std::size_t(v)][1])};
    uv[v] = internal::closest_point_uv<Kernel>(cap.surface, mesh.point(v), start, 1e-13, 50);
    const double miss = std::sqrt(CGAL::to_double(CGAL::squared_distance(cap.surface(uv[v].x(), uv[v].y()), mesh.point(v))));
    if (miss > 1e-6 * std::sqrt(extent))
      throw Sweep_error(Error_code::invalid_mesh,
                        "'" + path + "': vertex " + std::to_string(std::size_t(v)) + " lies " + std::to_string(miss) +
                            " off the source cap's surface");
  }
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
