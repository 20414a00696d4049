// SPDX-License-Identifier: GPL-3.0-or-later
// One-to-one sweep detection on a Brep_view: vertices classified by the face's interior angle
// (end, side, corner, reversal, as in the submapping literature), four-sided faces and their
// logical sides, then the source and target caps and the columns of linking faces stacked
// between them; a solid that no one-to-one sweep meshes is refused with the reason.
#ifndef SWEEP_MESHER_3_SWEEP_DETECTION_H
#define SWEEP_MESHER_3_SWEEP_DETECTION_H

#include <Sweep_mesher_3/Brep_view.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

// The interior angle theta rounded to the nearest multiple of pi/2: end (pi/2, or sharper),
// side (pi), corner (3 pi/2), reversal (2 pi).
enum class Vertex_kind { end, side, corner, reversal };

inline Vertex_kind classify_vertex(double interior_angle) {
  const double quarter = std::acos(-1.0) / 2;
  const long k = std::lround(interior_angle / quarter);
  if (k <= 1) return Vertex_kind::end;
  if (k == 2) return Vertex_kind::side;
  if (k == 3) return Vertex_kind::corner;
  return Vertex_kind::reversal;
}

inline const char* to_string(Vertex_kind kind) {
  switch (kind) {
    case Vertex_kind::end: return "end";
    case Vertex_kind::side: return "side";
    case Vertex_kind::corner: return "corner";
    default: return "reversal";
  }
}

enum class Sweep_kind { translation, rotation, general };

inline const char* to_string(Sweep_kind kind) {
  return kind == Sweep_kind::translation ? "translation" : kind == Sweep_kind::rotation ? "rotation" : "general";
}

// A piece of a logical side: coedge `coedge` of one loop of a face, walked along the coedge or,
// when `backward`, against it.
struct Side_piece {
  std::size_t coedge = 0;
  bool backward = false;
  bool operator==(const Side_piece& o) const { return coedge == o.coedge && backward == o.backward; }
};
using Logical_side = std::vector<Side_piece>;

// A four-sided face: the positions, increasing, of the four coedges of its outer loop that start
// at its end vertices; logical side k runs from corner k to corner k+1.
struct Four_sided_face {
  bool four_sided = false;
  std::array<std::size_t, 4> corners{};
  std::string problem;  // why not, when not: "has 2 loops (a linking face has one)"
  std::string reason;   // the same with the face named: "face 4 (plane) has 2 loops ..."
};

// Whether `f` is four-sided: one loop, no pole, and four end vertices with neither corner nor
// reversal vertices; a loop of exactly four coedges counts as four-sided whatever its angles.
inline Four_sided_face four_sided_corners(const Brep_view& view, std::size_t f) {
  Four_sided_face result;
  const auto& face = view.faces.at(f);
  const auto refuse = [&](const std::string& problem) {
    result.problem = problem;
    result.reason = view.face_name(f) + " " + problem;
    return result;
  };
  if (face.loops.size() != 1) return refuse("has " + std::to_string(face.loops.size()) + " loops (a linking face has one)");
  const auto& loop = face.loops[0].coedges;
  std::vector<std::size_t> ends;
  std::size_t corners = 0, reversals = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    if (view.edges[loop[i].edge].degenerate)
      return refuse("has a degenerate edge (a pole), edge " + std::to_string(loop[i].edge));
    const Vertex_kind kind = classify_vertex(loop[i].angle);
    if (kind == Vertex_kind::end) ends.push_back(i);
    if (kind == Vertex_kind::corner) ++corners;
    if (kind == Vertex_kind::reversal) ++reversals;
  }
  if (corners == 0 && reversals == 0 && ends.size() != 4 && loop.size() == 4) ends = {0, 1, 2, 3};
  if (ends.size() == 4 && corners == 0 && reversals == 0) {
    result.four_sided = true;
    std::copy(ends.begin(), ends.end(), result.corners.begin());
    return result;
  }
  std::ostringstream why;
  why << "has " << ends.size() << " corners (vertices with an interior angle near 90 degrees)";
  if (corners > 0) why << " and " << corners << " re-entrant corners (near 270 degrees)";
  if (reversals > 0) why << " and " << reversals << " reversals (near 360 degrees)";
  why << " where a four-sided face has 4 corners and no re-entrant one";
  return refuse(why.str());
}

// The logical sides of a four-sided face, in its loop's order, walked along its coedges.
inline std::array<Logical_side, 4> logical_sides(const Brep_view& view, std::size_t f, const Four_sided_face& q) {
  const std::size_t n = view.faces.at(f).loops.at(0).coedges.size();
  std::array<Logical_side, 4> sides;
  for (int k = 0; k < 4; ++k) {
    const std::size_t begin = q.corners[k], end = k == 3 ? q.corners[0] + n : q.corners[k + 1];
    for (std::size_t i = begin; i < end; ++i) sides[k].push_back({i % n, false});
  }
  return sides;
}

// A linking face in its column: its four logical sides, bottom and top walked from the
// column's left to its right, left and right from the source towards the target.
struct Column_face {
  std::size_t face = 0;
  Logical_side bottom, top, left, right;
};

// A chain of the source loop (coedges source_first .. source_first + source_count - 1 of
// Sweep_detection::source_loops[l]), the chain of the target loop it sweeps onto (pieces of
// target_loops[l]) and the column of linking faces between them, from the source up.
struct Sweep_chain {
  std::size_t source_first = 0, source_count = 0;
  std::size_t target_first = 0, target_count = 0;
  std::vector<Column_face> column;
};

// A one-to-one sweep of solid `solid`. source_loops[l] walks loop l of the source face along
// its coedges from the first chain's start; target_loops[l] walks loop target_loop[l] of the
// target face in the corresponding order, from the image of that start.
struct Sweep_detection {
  std::size_t solid = 0, source = 0, target = 0;
  std::vector<std::size_t> target_loop;
  std::vector<Logical_side> source_loops, target_loops;
  std::vector<std::vector<Sweep_chain>> chains;
  Sweep_kind kind = Sweep_kind::general;
  // A four-sided source face with one loop: source_loops[0]'s pieces that start at its ends.
  bool source_four_sided = false;
  std::array<std::size_t, 4> source_corners{};

  std::size_t stacked_faces() const {
    std::size_t n = 0;
    for (const auto& loop : chains)
      for (const auto& chain : loop) n += chain.column.size() - 1;
    return n;
  }
};

// Fixes the choice: a source face, a source and a target face, or a direction the sweep runs
// along (from source to target, within 45 degrees of it).
struct Sweep_detection_options {
  std::optional<std::size_t> source_face, target_face;
  std::optional<std::array<double, 3>> direction;
};

// Every one-to-one sweep of the solid that the options allow, best first; `refusal` says why
// there is none. Preferred: fewer stacked faces, a source that is not four-sided when the
// target is, translation over rotation over a general sweep, planar caps, lower face numbers.
struct Sweep_candidates {
  std::vector<Sweep_detection> sweeps;
  std::string refusal;
};

namespace internal {

struct Edge_use {
  std::size_t face, loop, coedge;
};

inline Brep_view::Point sub(const Brep_view::Point& a, const Brep_view::Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const Brep_view::Point& a, const Brep_view::Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Brep_view::Point cross(const Brep_view::Point& a, const Brep_view::Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Brep_view::Point& a) { return std::sqrt(dot(a, a)); }

// Whether a piece walks its edge from the edge's target to its source.
inline bool walks_reversed(const Brep_view& view, std::size_t face, std::size_t loop, const Side_piece& p) {
  return view.faces[face].loops[loop].coedges[p.coedge].reversed != p.backward;
}

inline Logical_side reversed_side(const Logical_side& side) {
  Logical_side r(side.rbegin(), side.rend());
  for (auto& p : r) p.backward = !p.backward;
  return r;
}

// The points of a chain of pieces of loop `loop` of `face`, in the walking order.
inline std::vector<Brep_view::Point> side_points(const Brep_view& view, std::size_t face, const Logical_side& side) {
  std::vector<Brep_view::Point> points;
  for (const Side_piece& p : side) {
    const auto& samples = view.edges[view.faces[face].loops[0].coedges[p.coedge].edge].samples;
    const bool reversed = walks_reversed(view, face, 0, p);
    for (std::size_t i = points.empty() ? 0 : 1; i < samples.size(); ++i)
      points.push_back(samples[reversed ? samples.size() - 1 - i : i]);
  }
  return points;
}

class Sweep_finder {
public:
  Sweep_finder(const Brep_view& view, std::size_t solid) : view_(view), solid_(solid) {
    const auto& faces = view.solids.at(solid).faces;
    uses_.assign(view.edges.size(), {});
    for (std::size_t f : faces) {
      quad_.emplace(f, four_sided_corners(view, f));
      for (std::size_t l = 0; l < view.faces[f].loops.size(); ++l)
        for (std::size_t i = 0; i < view.faces[f].loops[l].coedges.size(); ++i)
          uses_[view.faces[f].loops[l].coedges[i].edge].push_back({f, l, i});
    }
    // A pole bounds its face once; every other edge of a closed solid twice.
    for (std::size_t e = 0; e < uses_.size(); ++e)
      if (!uses_[e].empty() && uses_[e].size() != (view.edges[e].degenerate ? 1u : 2u))
        throw Sweep_error(Error_code::not_sweepable,
                          view.solid_name(solid) + ": edge " + std::to_string(e) +
                              (uses_[e].size() < 2 ? " bounds only one face side: the solid is not closed"
                                                   : " bounds " + std::to_string(uses_[e].size()) +
                                                         " face sides: the solid is not manifold there"));
  }

  const Four_sided_face& quad(std::size_t f) const { return quad_.at(f); }

  // The sweep from `source` to `target`, or nothing with `reason` and `progress` (the faces
  // placed before it failed) set.
  std::optional<Sweep_detection> walk(std::size_t source, std::size_t target, std::string& reason, std::size_t& progress) const {
    progress = 0;
    const auto fail = [&](const std::string& why) { reason = why; return std::optional<Sweep_detection>(); };
    const std::string S = view_.face_name(source), T = view_.face_name(target);
    if (source == target) return fail("the source and the target are the same face");
    const auto& sf = view_.faces[source];
    const auto& tf = view_.faces[target];
    if (sf.loops.size() != tf.loops.size())
      return fail("the source " + S + " has " + std::to_string(sf.loops.size()) + " loops and the target " + T + " " +
                  std::to_string(tf.loops.size()) + (sf.loops.size() < tf.loops.size() ? ": a one-to-many sweep" : ": a many-to-one sweep") +
                  " (not supported)");
    for (std::size_t cap : {source, target}) {
      const std::string name = view_.face_name(cap);
      for (const auto& loop : view_.faces[cap].loops)
        for (const auto& c : loop.coedges) {
          if (view_.edges[c.edge].degenerate)
            return fail(name + " has a degenerate edge (a pole), edge " + std::to_string(c.edge) + "; a cap's boundary cannot pass through one");
          const auto& u = uses_[c.edge];
          if (u[0].face == cap && u[1].face == cap)
            return fail(name + " is closed: its seam, edge " + std::to_string(c.edge) + ", bounds it twice; a cap must be a disk with holes");
        }
    }
    for (const auto& loop : sf.loops)
      for (const auto& c : loop.coedges) {
        const auto& u = uses_[c.edge];
        if (u[0].face == target || u[1].face == target)
          return fail("the source " + S + " and the target " + T + " share edge " + std::to_string(c.edge));
      }

    Sweep_detection d;
    d.solid = solid_;
    d.source = source;
    d.target = target;
    std::set<std::size_t> used{source, target};
    std::vector<bool> target_loop_used(tf.loops.size(), false);
    for (std::size_t l = 0; l < sf.loops.size(); ++l) {
      const auto& loop = sf.loops[l].coedges;
      const std::size_t n = loop.size();
      const std::string loop_name = l == 0 ? "the outer loop" : "hole loop " + std::to_string(l);
      std::vector<std::size_t> neighbour(n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& u = uses_[loop[i].edge];
        neighbour[i] = u[0].face == source ? u[1].face : u[0].face;
      }
      // Runs of consecutive coedges along one neighbouring face; a run may wrap around.
      std::size_t start = 0;
      while (start < n && neighbour[start] == neighbour[(start + n - 1) % n]) ++start;
      if (start == n) start = 0;  // one face all around the loop
      struct Run { std::size_t first, count; };
      std::vector<Run> runs;
      for (std::size_t k = 0; k < n;) {
        std::size_t m = 1;
        while (k + m < n && neighbour[(start + k + m) % n] == neighbour[(start + k) % n]) ++m;
        runs.push_back({(start + k) % n, m});
        k += m;
      }
      struct Built { std::size_t first, count; Sweep_chain chain; };
      std::vector<Built> built;
      for (const Run& run : runs) {
        const std::size_t g = neighbour[run.first];
        const std::string G = view_.face_name(g);
        if (used.count(g))
          return fail(G + " meets the source " + S + " along two separate stretches of its boundary, or belongs to two columns; "
                      "a linking face touches the source along one side");
        const Four_sided_face& q = quad(g);
        if (!q.four_sided) return fail(q.reason + "; as a linking face over the source " + S + " it must be four-sided");
        std::multiset<std::size_t> run_edges;
        for (std::size_t k = 0; k < run.count; ++k) run_edges.insert(loop[(run.first + k) % n].edge);
        const auto sides = logical_sides(view_, g, q);
        int bottom = -1;
        for (int k = 0; k < 4; ++k) {
          std::multiset<std::size_t> e;
          for (const auto& p : sides[k]) e.insert(view_.faces[g].loops[0].coedges[p.coedge].edge);
          if (e == run_edges) bottom = k;
        }
        if (bottom < 0)
          return fail(G + " meets the source " + S + " along " + std::to_string(run.count) +
                      " edge(s) that are not one of its four logical sides");
        // The source walks its coedges from left to right: g is aligned when it walks them alike.
        const auto& first_source = loop[run.first];
        bool aligned = false;
        for (const auto& p : sides[bottom]) {
          const auto& c = view_.faces[g].loops[0].coedges[p.coedge];
          if (c.edge == first_source.edge) aligned = c.reversed == first_source.reversed;
        }
        Sweep_chain chain;
        chain.column.push_back(canonical(g, sides, bottom, aligned));
        used.insert(g);
        ++progress;
        // The chain starts where the face's bottom starts: rotate a run that wraps the loop.
        std::size_t first = run.first;
        if (run.count == n) {
          const std::size_t e0 = view_.faces[g].loops[0].coedges[chain.column[0].bottom[0].coedge].edge;
          while (loop[first].edge != e0) first = (first + 1) % n;
        }
        for (std::size_t k = 0; k < run.count; ++k)
          if (loop[(first + k) % n].edge != view_.faces[g].loops[0].coedges[chain.column[0].bottom[k].coedge].edge)
            return fail(G + " runs along the source " + S + " in a different order of edges than the source's loop");
        // Climb the column.
        while (true) {
          const Column_face& top_face = chain.column.back();
          const std::size_t h = top_face.face;
          std::size_t next = h;
          for (const auto& p : top_face.top) {
            const std::size_t e = view_.faces[h].loops[0].coedges[p.coedge].edge;
            const auto& u = uses_[e];
            const std::size_t other = u[0].face == h && u[0].coedge == p.coedge ? u[1].face : u[0].face;
            if (other == h)
              return fail(view_.face_name(h) + " wraps around onto itself across edge " + std::to_string(e) +
                          " of its side opposite the source");
            if (next != h && other != next)
              return fail("the side of " + view_.face_name(h) + " opposite the source meets both " +
                          view_.face_name(next) + " and " + view_.face_name(other) +
                          "; a column continues into one face or ends on the target");
            next = other;
          }
          if (next == target) break;
          const std::string N = view_.face_name(next);
          if (next == source) return fail("the column over " + G + " returns to the source " + S);
          if (used.count(next))
            return fail(N + " lies on two columns of linking faces, or one column reaches it twice");
          const Four_sided_face& qn = quad(next);
          if (!qn.four_sided)
            return fail("the column over " + G + " reaches " + N + ", which is neither the target " + T +
                        " nor a linking face: " + qn.reason);
          const auto nsides = logical_sides(view_, next, qn);
          std::multiset<std::size_t> top_edges;
          for (const auto& p : top_face.top) top_edges.insert(view_.faces[h].loops[0].coedges[p.coedge].edge);
          int nb = -1;
          for (int k = 0; k < 4; ++k) {
            std::multiset<std::size_t> e;
            for (const auto& p : nsides[k]) e.insert(view_.faces[next].loops[0].coedges[p.coedge].edge);
            if (e == top_edges) nb = k;
          }
          if (nb < 0)
            return fail(N + " meets " + view_.face_name(h) + " along edges that are not one of its four logical sides; "
                        "stacked linking faces must meet side to side");
          const Side_piece& p0 = top_face.top[0];
          const std::size_t e0 = view_.faces[h].loops[0].coedges[p0.coedge].edge;
          const bool walks = walks_reversed(view_, h, 0, p0);
          bool aligned_next = false;
          for (const auto& p : nsides[nb]) {
            const auto& c = view_.faces[next].loops[0].coedges[p.coedge];
            if (c.edge == e0) aligned_next = c.reversed == walks;
          }
          chain.column.push_back(canonical(next, nsides, nb, aligned_next));
          used.insert(next);
          ++progress;
        }
        built.push_back({first, run.count, std::move(chain)});
      }
      // Chains in the loop's order from the first run's start; the target chains they reach.
      Logical_side source_loop;
      const std::size_t origin = built[0].first;
      for (std::size_t k = 0; k < n; ++k) source_loop.push_back({(origin + k) % n, false});
      Logical_side target_loop;
      std::size_t target_l = tf.loops.size();
      for (auto& b : built) {
        b.chain.source_first = (b.first + n - origin) % n;
        b.chain.source_count = b.count;
        b.chain.target_first = target_loop.size();
        const Column_face& last = b.chain.column.back();
        for (const auto& p : last.top) {
          const std::size_t e = view_.faces[last.face].loops[0].coedges[p.coedge].edge;
          const bool walks = walks_reversed(view_, last.face, 0, p);
          const auto& u = uses_[e];
          const Edge_use& t = u[0].face == target ? u[0] : u[1];
          if (target_l == tf.loops.size()) target_l = t.loop;
          if (t.loop != target_l)
            return fail(loop_name + " of the source " + S + " sweeps onto two loops of the target " + T);
          target_loop.push_back({t.coedge, tf.loops[t.loop].coedges[t.coedge].reversed != walks});
        }
        b.chain.target_count = target_loop.size() - b.chain.target_first;
      }
      if (target_loop_used[target_l])
        return fail("two loops of the source " + S + " sweep onto loop " + std::to_string(target_l) + " of the target " + T);
      target_loop_used[target_l] = true;
      if (target_loop.size() != tf.loops[target_l].coedges.size())
        return fail(loop_name + " of the source " + S + " sweeps onto part of loop " + std::to_string(target_l) +
                    " of the target " + T);
      for (std::size_t k = 0; k < target_loop.size(); ++k) {
        const auto& a = tf.loops[target_l].coedges[target_loop[k].coedge];
        const auto& b = tf.loops[target_l].coedges[target_loop[(k + 1) % target_loop.size()].coedge];
        const std::size_t a_end = target_loop[k].backward ? view_.first_vertex(a) : view_.last_vertex(a);
        const std::size_t b_start = target_loop[(k + 1) % target_loop.size()].backward ? view_.last_vertex(b) : view_.first_vertex(b);
        if (a_end != b_start)
          return fail("the columns over " + loop_name + " of the source " + S + " reach loop " + std::to_string(target_l) +
                      " of the target " + T + " out of order; the target is twisted against the source");
      }
      d.target_loop.push_back(target_l);
      d.source_loops.push_back(std::move(source_loop));
      d.target_loops.push_back(std::move(target_loop));
      d.chains.emplace_back();
      for (auto& b : built) d.chains.back().push_back(std::move(b.chain));
    }
    for (std::size_t f : view_.solids[solid_].faces)
      if (!used.count(f))
        return fail(view_.face_name(f) + " is reached by no column of linking faces from the source " + S + " to the target " + T);
    // The source's corners, for a structured cap.
    const Four_sided_face& qs = quad(source);
    if (qs.four_sided) {
      d.source_four_sided = true;
      const std::size_t n = sf.loops[0].coedges.size();
      const std::size_t origin = d.source_loops[0][0].coedge;
      for (int k = 0; k < 4; ++k) d.source_corners[k] = (qs.corners[k] + n - origin) % n;
      std::sort(d.source_corners.begin(), d.source_corners.end());
    }
    d.kind = sweep_kind(d);
    return d;
  }

private:
  // g's sides with `bottom` its side on the column's lower end, walked as Column_face says.
  Column_face canonical(std::size_t g, const std::array<Logical_side, 4>& sides, int bottom, bool aligned) const {
    Column_face c;
    c.face = g;
    const auto side = [&](int k) -> const Logical_side& { return sides[(bottom + k) % 4]; };
    if (aligned) {
      c.bottom = side(0);
      c.right = side(1);
      c.top = reversed_side(side(2));
      c.left = reversed_side(side(3));
    } else {
      c.bottom = reversed_side(side(0));
      c.left = side(1);
      c.top = side(2);
      c.right = reversed_side(side(3));
    }
    return c;
  }

  // From the columns' edges along the sweep: straight and equal (translation), arcs of one
  // rotation about one axis (rotation), or neither.
  Sweep_kind sweep_kind(const Sweep_detection& d) const {
    std::vector<std::vector<Brep_view::Point>> paths;
    double extent = 0;
    for (const auto& loop : d.chains)
      for (const auto& chain : loop) {
        std::vector<Brep_view::Point> path;
        for (const auto& face : chain.column) {
          const auto points = side_points(view_, face.face, face.left);
          path.insert(path.end(), points.begin() + (path.empty() ? 0 : 1), points.end());
        }
        for (const auto& p : path) extent = std::max({extent, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
        paths.push_back(std::move(path));
      }
    const double tol = 1e-6 * std::max(extent, 1e-300);
    bool translation = true;
    const Brep_view::Point shift = sub(paths[0].back(), paths[0].front());
    for (const auto& path : paths) {
      const Brep_view::Point chord = sub(path.back(), path.front());
      if (norm(sub(chord, shift)) > tol) { translation = false; break; }
      const double length = norm(chord);
      for (const auto& p : path) {
        const Brep_view::Point a = sub(p, path.front());
        if (norm(cross(a, chord)) > tol * length) { translation = false; break; }
      }
    }
    if (translation) return Sweep_kind::translation;
    // The circle through the first path's ends and middle.
    const auto& first = paths[0];
    const Brep_view::Point a = first.front(), b = first[first.size() / 2], c = first.back();
    const Brep_view::Point ab = sub(b, a), ac = sub(c, a);
    Brep_view::Point axis = cross(ab, ac);
    const double twice_area = norm(axis);
    if (!(twice_area > tol * norm(ab))) return Sweep_kind::general;
    axis = {axis[0] / twice_area, axis[1] / twice_area, axis[2] / twice_area};
    // Circumcentre: a + (|ac|^2 (ab x ac) x ab + |ab|^2 ac x (ab x ac)) / (2 |ab x ac|^2).
    const Brep_view::Point n = cross(ab, ac);
    const Brep_view::Point t1 = cross(n, ab), t2 = cross(ac, n);
    const double s1 = dot(ac, ac), s2 = dot(ab, ab), den = 2 * dot(n, n);
    const Brep_view::Point centre = {a[0] + (s1 * t1[0] + s2 * t2[0]) / den, a[1] + (s1 * t1[1] + s2 * t2[1]) / den,
                                     a[2] + (s1 * t1[2] + s2 * t2[2]) / den};
    const auto angle_of = [&](const std::vector<Brep_view::Point>& path) {
      // The signed angle about the axis, accumulated along the path.
      double total = 0;
      for (std::size_t i = 1; i < path.size(); ++i) {
        const Brep_view::Point p = sub(path[i - 1], centre), q = sub(path[i], centre);
        total += std::atan2(dot(cross(p, q), axis), dot(p, q) - dot(p, axis) * dot(q, axis));
      }
      return total;
    };
    const double angle = angle_of(first);
    for (const auto& path : paths) {
      const Brep_view::Point r0 = sub(path.front(), centre);
      const double h0 = dot(r0, axis), radius0 = norm(cross(r0, axis));
      if (!(radius0 > tol)) return Sweep_kind::general;
      for (const auto& p : path) {
        const Brep_view::Point r = sub(p, centre);
        if (std::abs(dot(r, axis) - h0) > tol || std::abs(norm(cross(r, axis)) - radius0) > tol) return Sweep_kind::general;
      }
      if (std::abs(angle_of(path) - angle) > 1e-6) return Sweep_kind::general;
    }
    return Sweep_kind::rotation;
  }

  const Brep_view& view_;
  std::size_t solid_;
  std::vector<std::vector<Edge_use>> uses_;
  std::map<std::size_t, Four_sided_face> quad_;
};

} // namespace internal

inline Sweep_candidates find_sweeps(const Brep_view& view, std::size_t solid, const Sweep_detection_options& options = {}) {
  Sweep_candidates result;
  if (solid >= view.solids.size())
    throw Sweep_error(Error_code::invalid_argument, "sweep detection: there is no solid " + std::to_string(solid));
  check_brep_view(view);
  const auto& faces = view.solids[solid].faces;
  const std::string name = view.solid_name(solid);
  for (auto f : {options.source_face, options.target_face})
    if (f && std::find(faces.begin(), faces.end(), *f) == faces.end())
      throw Sweep_error(Error_code::invalid_argument,
                        name + " has no face " + std::to_string(*f) + " (its faces are " +
                            [&] { std::string s; for (auto g : faces) s += (s.empty() ? "" : ", ") + std::to_string(g); return s; }() + ")");
  if (faces.size() < 3) {
    result.refusal = name + " has " + std::to_string(faces.size()) +
                     " face(s); a sweep needs a source, a target and at least one linking face";
    return result;
  }
  const internal::Sweep_finder finder(view, solid);
  std::vector<std::size_t> not_four;
  for (std::size_t f : faces)
    if (!finder.quad(f).four_sided) not_four.push_back(f);
  const bool chosen = options.source_face || options.target_face;
  if (not_four.size() > 2 && !chosen) {
    // The faces grouped by what keeps them from being linking faces.
    std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
    for (std::size_t f : not_four) {
      const std::string& problem = finder.quad(f).problem;
      auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == problem; });
      if (it == groups.end()) groups.push_back({problem, {f}});
      else it->second.push_back(f);
    }
    std::string list;
    for (std::size_t g = 0; g < groups.size() && g < 4; ++g) {
      const auto& faces_g = groups[g].second;
      std::string names;
      for (std::size_t k = 0; k < faces_g.size() && k < 6; ++k)
        names += (k == 0 ? "" : k + 1 == faces_g.size() ? " and " : ", ") + view.face_name(faces_g[k]);
      if (faces_g.size() > 6) names += " and " + std::to_string(faces_g.size() - 6) + " more";
      std::string problem = groups[g].first;
      if (faces_g.size() > 1 && problem.compare(0, 4, "has ") == 0) problem = "have " + problem.substr(4);
      list += (g ? "; " : "") + names + " " + problem;
    }
    if (groups.size() > 4) list += "; ...";
    result.refusal = name + " is not one-to-one sweepable: " + std::to_string(not_four.size()) +
                     " faces cannot be linking faces, but only the source and the target may be other than four-sided: " +
                     list + ". Meshing it needs several sources or targets (a many-to-one sweep, not supported) "
                     "or cutting it into sweepable solids";
    return result;
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const auto allowed = [&](std::size_t s, std::size_t t) {
    return (!options.source_face || *options.source_face == s) && (!options.target_face || *options.target_face == t);
  };
  if (chosen) {
    // Every pair the choice allows, so that a refused choice is told why.
    for (std::size_t s : faces)
      for (std::size_t t : faces)
        if (s != t && allowed(s, t)) pairs.push_back({s, t});
  } else if (not_four.size() == 2) {
    for (auto p : {std::make_pair(not_four[0], not_four[1]), std::make_pair(not_four[1], not_four[0])})
      if (allowed(p.first, p.second)) pairs.push_back(p);
  } else {
    for (std::size_t s : faces)
      for (std::size_t t : faces)
        if (s != t && allowed(s, t) && view.faces[s].loops.size() == view.faces[t].loops.size() &&
            (not_four.empty() || s == not_four[0] || t == not_four[0]))
          pairs.push_back({s, t});
  }
  std::string best_reason;
  std::size_t best_progress = 0;
  bool any_reason = false;
  for (const auto& [s, t] : pairs) {
    std::string reason;
    std::size_t progress = 0;
    auto d = finder.walk(s, t, reason, progress);
    if (d) result.sweeps.push_back(std::move(*d));
    else if (!any_reason || progress > best_progress) {
      best_reason = "with source " + view.face_name(s) + " and target " + view.face_name(t) + ": " + reason;
      best_progress = progress;
      any_reason = true;
    }
  }
  if (options.direction) {
    const auto& d = *options.direction;
    const double dn = internal::norm(d);
    if (!(dn > 0) || !std::isfinite(dn))
      throw Sweep_error(Error_code::invalid_argument, "sweep detection: the sweep direction must be a non-zero vector");
    std::vector<std::pair<double, std::size_t>> aligned;
    double best = -2;
    for (std::size_t k = 0; k < result.sweeps.size(); ++k) {
      const auto& sw = result.sweeps[k];
      const auto chord = internal::sub(view.faces[sw.target].centroid, view.faces[sw.source].centroid);
      const double c = internal::dot(chord, d) / (dn * std::max(internal::norm(chord), 1e-300));
      best = std::max(best, c);
      if (c > std::cos(std::acos(-1.0) / 4)) aligned.push_back({-c, k});
    }
    if (aligned.empty() && !result.sweeps.empty()) {
      std::ostringstream why;
      why << name << ": no sweep runs within 45 degrees of the given direction; the closest is "
          << std::lround(std::acos(std::clamp(best, -1.0, 1.0)) * 180 / std::acos(-1.0)) << " degrees away";
      result.refusal = why.str();
      result.sweeps.clear();
      return result;
    }
    std::stable_sort(aligned.begin(), aligned.end());
    std::vector<Sweep_detection> kept;
    for (const auto& a : aligned) kept.push_back(std::move(result.sweeps[a.second]));
    result.sweeps = std::move(kept);
  } else {
    const auto key = [&](const Sweep_detection& d) {
      const bool four_onto_other = finder.quad(d.source).four_sided && !finder.quad(d.target).four_sided;
      const int planar = int(!view.faces[d.source].planar) + int(!view.faces[d.target].planar);
      return std::make_tuple(d.stacked_faces(), int(four_onto_other), int(d.kind), planar, d.source, d.target);
    };
    std::stable_sort(result.sweeps.begin(), result.sweeps.end(),
                     [&](const Sweep_detection& a, const Sweep_detection& b) { return key(a) < key(b); });
  }
  if (result.sweeps.empty())
    result.refusal = !pairs.empty() ? name + " is not one-to-one sweepable " + best_reason
                     : not_four.size() == 1
                         ? name + " is not one-to-one sweepable: " + finder.quad(not_four[0]).reason +
                               ", so it must be the source or the target, but no other face has " +
                               std::to_string(view.faces[not_four[0]].loops.size()) +
                               " loops (sweeping it onto several faces, many-to-one, is not supported)"
                         : name + ": no pair of faces with the same number of loops can be the source and the target";
  return result;
}

// The best sweep of the solid; Sweep_error(not_sweepable) with the reason when there is none.
inline Sweep_detection detect_sweep(const Brep_view& view, std::size_t solid, const Sweep_detection_options& options = {}) {
  auto c = find_sweeps(view, solid, options);
  if (c.sweeps.empty()) throw Sweep_error(Error_code::not_sweepable, c.refusal);
  return std::move(c.sweeps.front());
}

} // namespace Sweep_mesher_3

#endif
