// SPDX-License-Identifier: GPL-3.0-or-later
// Quad meshes of cap surfaces: a CGAL::Surface_mesh whose vertices carry their parametric
// co-ordinates in the property "v:uv" (the pre-images of eq. (15)), and its boundary loops.
#ifndef SWEEP_MESHER_3_QUAD_MESH_H
#define SWEEP_MESHER_3_QUAD_MESH_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/internal/folded_quads.h>
#include <CGAL/Surface_mesh.h>
#include <array>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Meshes
/// A quad mesh of a cap: a `CGAL::Surface_mesh` whose vertices carry their parametric
/// co-ordinates in the property "v:uv" (the pre-images of eq. (15)). Meshes made by the package
/// have quadrilateral faces only; the steps check it (check_all_quads()).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
using Quad_mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;

/// \ingroup PkgSweepMesher3Meshes
/// The property map "v:uv" of a Quad_mesh: the (u,v) of each vertex.
template <class Kernel>
using Uv_map = typename Quad_mesh<Kernel>::template Property_map<
    typename Quad_mesh<Kernel>::Vertex_index, typename Kernel::Point_2>;

/// \ingroup PkgSweepMesher3Meshes
/// The "v:uv" map of `mesh`, added (every vertex at the origin) if absent.
template <class Kernel>
Uv_map<Kernel> uv_map(Quad_mesh<Kernel>& mesh) {
  return mesh.template add_property_map<typename Quad_mesh<Kernel>::Vertex_index,
                                        typename Kernel::Point_2>("v:uv", CGAL::ORIGIN).first;
}

/// \ingroup PkgSweepMesher3Meshes
/// The "v:uv" map of `mesh`.
/// \throws Sweep_error (`Error_code::invalid_mesh`) when the mesh has none.
template <class Kernel>
Uv_map<Kernel> uv_map(const Quad_mesh<Kernel>& mesh) {
  auto found = mesh.template property_map<typename Quad_mesh<Kernel>::Vertex_index,
                                          typename Kernel::Point_2>("v:uv");
  if (!found.second)
    throw Sweep_error(Error_code::invalid_mesh, "the quad mesh has no (u,v) map \"v:uv\"");
  return found.first;
}

/// \ingroup PkgSweepMesher3Meshes
/// Checks that `mesh` has faces and that every one is a quadrilateral.
/// \throws Sweep_error (`Error_code::invalid_mesh`) naming the face, the message starting
/// with `what`.
template <class Kernel>
void check_all_quads(const Quad_mesh<Kernel>& mesh, const std::string& what = "the quad mesh") {
  if (mesh.number_of_faces() == 0)
    throw Sweep_error(Error_code::invalid_mesh, what + " has no faces");
  for (auto f : mesh.faces()) {
    const auto n = mesh.degree(f);
    if (n != 4)
      throw Sweep_error(Error_code::invalid_mesh,
                        what + ": face " + std::to_string(std::size_t(f)) + " has " +
                            std::to_string(n) + " vertices, a quadrilateral was expected");
  }
}

/// \ingroup PkgSweepMesher3Meshes
/// The boundary loops of `mesh`, each an ordered sequence of vertices that walks the boundary
/// with the mesh on its left (counter-clockwise for the outer loop of a mesh whose faces are
/// counter-clockwise in (u,v)), in no particular order of loops.
/// \throws Sweep_error (`Error_code::invalid_mesh`) on a non-manifold boundary.
template <class Kernel>
std::vector<std::vector<typename Quad_mesh<Kernel>::Vertex_index>>
boundary_loops(const Quad_mesh<Kernel>& mesh) {
  using Halfedge = typename Quad_mesh<Kernel>::Halfedge_index;
  std::vector<std::vector<typename Quad_mesh<Kernel>::Vertex_index>> loops;
  std::vector<bool> visited(mesh.number_of_halfedges(), false);
  for (Halfedge start : mesh.halfedges()) {
    if (!mesh.is_border(start) || visited[std::size_t(start)]) continue;
    std::vector<typename Quad_mesh<Kernel>::Vertex_index> loop;
    Halfedge h = start;
    do {
      visited[std::size_t(h)] = true;
      // A border halfedge has the face on the other side: walking opposite() keeps it on the left.
      loop.push_back(mesh.target(h));
      h = mesh.prev(h);
      if (loop.size() > mesh.number_of_vertices())
        throw Sweep_error(Error_code::invalid_mesh,
                          "the quad mesh has a non-manifold boundary (a vertex on two loops)");
    } while (h != start);
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// \ingroup PkgSweepMesher3Meshes
/// One past the largest vertex index of `mesh`: the size of a vector indexed by vertex index
/// (a Surface_mesh with removed vertices has indices beyond number_of_vertices()).
template <class Kernel>
std::size_t vertex_index_bound(const Quad_mesh<Kernel>& mesh) {
  return mesh.number_of_vertices() + mesh.number_of_removed_vertices();
}

/// \ingroup PkgSweepMesher3Meshes
/// The four (u,v) corners of the quad `f`, from its halfedge.
template <class Kernel>
std::array<typename Kernel::Point_2, 4> face_uv(const Quad_mesh<Kernel>& mesh, const Uv_map<Kernel>& uv,
                                                typename Quad_mesh<Kernel>::Face_index f) {
  std::array<typename Kernel::Point_2, 4> q;
  int i = 0;
  for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) q[std::size_t(i++ & 3)] = uv[v];
  return q;
}

/// \ingroup PkgSweepMesher3Meshes
/// How the faces of `mesh` turn in (u,v): CGAL::LEFT_TURN when their total signed area is
/// positive (counter-clockwise), CGAL::RIGHT_TURN when negative. The total is the area enclosed
/// by the boundary loops, so folds inside do not change it. Exact for an exact FT.
/// \throws Sweep_error (`Error_code::invalid_mesh`) when the total is zero or the mesh has no
/// "v:uv" map.
template <class Kernel>
CGAL::Orientation uv_orientation(const Quad_mesh<Kernel>& mesh) {
  const auto uv = uv_map<Kernel>(mesh);
  typename Kernel::FT area(0);
  for (auto f : mesh.faces())
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto& a = uv[mesh.source(h)];
      const auto& b = uv[mesh.target(h)];
      area = area + (a.x() * b.y() - a.y() * b.x());
    }
  const auto sign = CGAL::sign(area);
  if (sign == CGAL::ZERO) throw Sweep_error(Error_code::invalid_mesh, "the quad mesh encloses no area in (u,v)");
  return sign == CGAL::POSITIVE ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
}

/// \ingroup PkgSweepMesher3Meshes
/// The number of faces of `mesh` folded in (u,v): quads with a corner that does not turn as
/// `expected` (CGAL::LEFT_TURN or CGAL::RIGHT_TURN, the way a valid mesh of the same loops
/// turns: see uv_orientation()), decided by the traits' `Orientation_2`. The one fold rule of
/// the package, so clockwise (u,v) meshes count alike.
template <class Kernel>
std::size_t count_folded_quads_uv(const Quad_mesh<Kernel>& mesh, CGAL::Orientation expected,
                                  const Kernel& traits = Kernel()) {
  const auto uv = uv_map<Kernel>(mesh);
  const auto orientation = traits.orientation_2_object();
  std::size_t folded = 0;
  for (auto f : mesh.faces()) folded += internal::is_folded_quad(face_uv<Kernel>(mesh, uv, f), expected, orientation) ? 1 : 0;
  return folded;
}

/// \ingroup PkgSweepMesher3Meshes
/// For each loop of (u,v) nodes, the mesh vertices at those nodes in the same order (found by
/// equal (u,v), to `tolerance` times the loops' extent (at least 1) for inexact numbers,
/// exactly for exact ones): how a cap mesh's boundary is tied to its cap's loops.
/// \throws Sweep_error (`Error_code::loop_mismatch`), naming the loop and node, when a mesh
/// boundary loop does not pass through a cap loop's nodes in order, or the loop counts differ.
template <class Kernel>
std::vector<std::vector<typename Quad_mesh<Kernel>::Vertex_index>>
match_boundary_loops(const Quad_mesh<Kernel>& mesh,
                     const std::vector<std::vector<typename Kernel::Point_2>>& loops,
                     double tolerance = 1e-9);

} // namespace Sweep_mesher_3

#include <Sweep_mesher_3/internal/match_boundary_loops_impl.h>

#endif
