// SPDX-License-Identifier: GPL-3.0-or-later
// The small boundary-representation view that sweep detection reads: vertices, edges (with a
// polyline along each), faces as loops of coedges with the face's interior angle at each
// corner, and solids as sets of faces. An OpenCASCADE solid (CAD/make_occ_brep_view.h) and a
// segmented triangle mesh are its two models; nothing here names either.
#ifndef SWEEP_MESHER_3_BREP_VIEW_H
#define SWEEP_MESHER_3_BREP_VIEW_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

// Conventions a model must keep:
// - a face's loops are closed chains of coedges, loops[0] its outer boundary; walking a loop,
//   the face lies on the left, seen against the direction the face's own normal points;
// - a face that wraps around (a cylinder's side) is cut by a seam edge, which its loop walks
//   twice, once each way; a pole is a degenerate edge (zero length, one vertex at both ends);
// - `angle` is the face's interior angle at the first vertex of the coedge, between the
//   previous coedge and this one, measured in the face's tangent plane: pi/2 at a box's
//   corner, pi where two edges meet tangentially, 3 pi/2 at a re-entrant corner;
// - an edge of a solid bounds two of its faces, or one face twice (a seam).
struct Brep_view {
  using Point = std::array<double, 3>;

  struct Vertex {
    Point point{};
  };
  struct Edge {
    std::size_t source = 0, target = 0;  // vertices, in the edge's own direction
    double length = 0;
    bool degenerate = false;             // a pole: one point in space
    std::vector<Point> samples;          // from source to target, at least two points
  };
  struct Coedge {
    std::size_t edge = 0;
    bool reversed = false;  // walks the edge from its target to its source
    double angle = 0;
  };
  struct Loop {
    std::vector<Coedge> coedges;
  };
  struct Face {
    std::vector<Loop> loops;
    std::string surface_type;  // "plane", "cylinder", ...: for messages and reports
    bool planar = false;
    double area = 0;
    Point centroid{};
    std::size_t id = 0;  // the number the user knows the face by (its index in the file)
  };
  struct Solid {
    std::vector<std::size_t> faces;
    std::size_t id = 0;  // the number the user knows the solid by (its index in the file)
  };

  std::vector<Vertex> vertices;
  std::vector<Edge> edges;
  std::vector<Face> faces;
  std::vector<Solid> solids;

  // The first and last vertex of a coedge as it walks.
  std::size_t first_vertex(const Coedge& c) const { return c.reversed ? edges[c.edge].target : edges[c.edge].source; }
  std::size_t last_vertex(const Coedge& c) const { return c.reversed ? edges[c.edge].source : edges[c.edge].target; }

  // "solid 1", as messages name a solid: by its id.
  std::string solid_name(std::size_t s) const { return "solid " + std::to_string(solids.at(s).id); }
  // "face 3 (cylinder)", as messages name a face: by its id.
  std::string face_name(std::size_t f) const {
    return "face " + std::to_string(faces.at(f).id) + (faces[f].surface_type.empty() ? "" : " (" + faces[f].surface_type + ")");
  }
};

// Throws Sweep_error (invalid_argument) naming the first broken convention that can be checked
// from the view alone: indices in range, loops that close, samples on every edge.
inline void check_brep_view(const Brep_view& view) {
  const auto fail = [](const std::string& m) { throw Sweep_error(Error_code::invalid_argument, "B-rep view: " + m); };
  for (std::size_t e = 0; e < view.edges.size(); ++e) {
    const auto& edge = view.edges[e];
    if (edge.source >= view.vertices.size() || edge.target >= view.vertices.size())
      fail("edge " + std::to_string(e) + " refers to a vertex that does not exist");
    if (edge.samples.size() < 2) fail("edge " + std::to_string(e) + " has fewer than two samples");
    if (!(edge.length >= 0) || !std::isfinite(edge.length)) fail("edge " + std::to_string(e) + " has no finite length");
  }
  for (std::size_t f = 0; f < view.faces.size(); ++f) {
    const auto& face = view.faces[f];
    if (face.loops.empty()) fail(view.face_name(f) + " has no loop");
    for (std::size_t l = 0; l < face.loops.size(); ++l) {
      const auto& loop = face.loops[l].coedges;
      if (loop.empty()) fail(view.face_name(f) + ", loop " + std::to_string(l) + " is empty");
      for (std::size_t i = 0; i < loop.size(); ++i) {
        if (loop[i].edge >= view.edges.size())
          fail(view.face_name(f) + ", loop " + std::to_string(l) + " refers to an edge that does not exist");
        const Brep_view::Coedge& next = loop[(i + 1) % loop.size()];
        if (next.edge < view.edges.size() && view.last_vertex(loop[i]) != view.first_vertex(next))
          fail(view.face_name(f) + ", loop " + std::to_string(l) + " does not close: coedge " + std::to_string(i) +
               " ends where coedge " + std::to_string((i + 1) % loop.size()) + " does not start");
        if (!(loop[i].angle > 0) || !(loop[i].angle <= 2 * 3.14159265358979323846 + 1e-9))
          fail(view.face_name(f) + ", loop " + std::to_string(l) + ", coedge " + std::to_string(i) +
               ": the interior angle must lie in (0, 2 pi]");
      }
    }
  }
  for (std::size_t s = 0; s < view.solids.size(); ++s)
    for (std::size_t f : view.solids[s].faces)
      if (f >= view.faces.size()) fail("solid " + std::to_string(s) + " refers to a face that does not exist");
}

} // namespace Sweep_mesher_3

#endif
