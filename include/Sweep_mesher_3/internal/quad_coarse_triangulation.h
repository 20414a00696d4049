// SPDX-License-Identifier: GPL-3.0-or-later
// The coarse level of the unstructured cap mesher: a constrained Delaunay triangulation of the
// coarse loops in metric-scaled (u,v), refined to a size measured with the surface's first
// fundamental form and never splitting a boundary edge, then triangles paired into quads.
#ifndef SWEEP_MESHER_3_INTERNAL_QUAD_COARSE_TRIANGULATION_H
#define SWEEP_MESHER_3_INTERNAL_QUAD_COARSE_TRIANGULATION_H

#include <Sweep_mesher_3/internal/quad_smoothing.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <string>
#include <unordered_map>
#include <set>
#include <sstream>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

// The affine map x' = R x with R^T R the mean first fundamental form: in x' the Euclidean
// Delaunay triangulation is close to isotropic on the surface.
struct Metric_scaling {
  double r00 = 1, r01 = 0, r11 = 1;
  Uv_2 to_scaled(const Uv_2& p) const { return {r00 * p[0] + r01 * p[1], r11 * p[1]}; }
  Uv_2 to_uv(const Uv_2& q) const {
    const double v = q[1] / r11;
    return {(q[0] - r01 * v) / r00, v};
  }
};

// The first fundamental form (E, F, G) at (u,v).
using Cap_metric = std::function<std::array<double, 3>(double, double)>;

struct Cap_vertex_info {
  int fine = -1;  // index of the fine boundary node, -1 for a Steiner point
};

// The coarse mesh: triangles and quads counter-clockwise in (u,v).
struct Coarse_cap_mesh {
  std::vector<Uv_2> uv;                       // coarse vertices, true (u,v)
  std::vector<int> fine;                      // fine boundary node of each vertex, or -1
  std::vector<std::vector<int>> polygons;
  std::map<std::pair<int, int>, int> skipped; // boundary edge (a, b) in loop order -> fine node
};

// Delaunay refinement criteria: the size bound is on the longest edge measured on the surface
// (first fundamental form at the centroid), the shape bound the usual one in scaled (u,v).
template <class CDT>
class Surface_size_criteria_2 {
public:
  using Face_handle = typename CDT::Face_handle;
  using Quality = typename CGAL::Delaunay_mesh_size_criteria_2<CDT>::Quality;
  Surface_size_criteria_2(const Cap_metric& metric, const Metric_scaling& scaling, double size_bound,
                          double shape_bound = 0.125)
    : metric_(&metric), scaling_(scaling), squared_size_(size_bound * size_bound),
      shape_(shape_bound) {}

  class Is_bad {
  public:
    explicit Is_bad(const Surface_size_criteria_2* c) : c_(c) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < c_->shape_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const {
      Uv_2 p[3];
      for (int i = 0; i < 3; ++i) p[i] = {fh->vertex(i)->point().x(), fh->vertex(i)->point().y()};
      const Uv_2 centre = c_->scaling_.to_uv({(p[0][0] + p[1][0] + p[2][0]) / 3,
                                              (p[0][1] + p[1][1] + p[2][1]) / 3});
      const auto g = (*c_->metric_)(centre[0], centre[1]);
      double longest_3d = 0, sq[3];
      for (int i = 0; i < 3; ++i) {
        const Uv_2& a = p[(i + 1) % 3];
        const Uv_2& b = p[(i + 2) % 3];
        const Uv_2 e = c_->scaling_.to_uv({b[0] - a[0], b[1] - a[1]});  // linear map
        const double du = e[0], dv = e[1];
        longest_3d = std::max(longest_3d, g[0] * du * du + 2 * g[1] * du * dv + g[2] * dv * dv);
        sq[i] = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
      }
      q.second = longest_3d / c_->squared_size_;
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      std::sort(sq, sq + 3);
      const double area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                           (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
      q.first = area2 * area2 / (sq[2] * sq[1]);
      return operator()(q);
    }
  private:
    const Surface_size_criteria_2* c_;
  };

  Is_bad is_bad_object() const { return Is_bad(this); }

private:
  const Cap_metric* metric_;
  Metric_scaling scaling_;
  double squared_size_, shape_;
};

// Builds the coarse mesh. `coarse_loops` hold, per loop, the fine indices of the kept nodes in
// loop order, `skipped_after` the fine node between each kept node and the next; `fine_uv` all
// fine nodes. `xyz` evaluates the surface; pairs whose quad has a 3D scaled Jacobian below
// `min_pair_quality` stay triangles. `opposite_uv`, empty or one per fine node: the nodes at the
// sweep's other end, whose interior angles count too.
template <class Evaluate>
Coarse_cap_mesh coarse_cap_mesh(const std::vector<Uv_2>& fine_uv,
                                const std::vector<std::vector<int>>& coarse_loops,
                                const std::vector<std::vector<int>>& skipped_after,
                                const Metric_scaling& scaling,
                                const Cap_metric& metric,
                                double size_bound, const Evaluate& xyz, double min_pair_quality,
                                const std::vector<Uv_2>& opposite_uv = {})
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Cap_vertex_info, K>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  using Vertex_handle = typename CDT::Vertex_handle;
  using Face_handle = typename CDT::Face_handle;

  CDT cdt;
  std::unordered_map<int, std::size_t> loop_of;  // fine node -> its loop
  for (std::size_t l = 0; l < coarse_loops.size(); ++l)
    for (int f : coarse_loops[l]) loop_of[f] = l;
  const auto loop_name = [](std::size_t l) { return l == 0 ? std::string("the outer loop") : "hole loop " + std::to_string(l); };
  // Where the problem is, in the cap's (u,v): the scaling undone.
  const auto where = [&scaling](const K::Point_2& p) {
    const Uv_2 uv = scaling.to_uv({p.x(), p.y()});
    std::ostringstream text;
    text << "(u,v) = (" << uv[0] << ", " << uv[1] << ")";
    return text.str();
  };
  const auto crossing = [](const std::string& what) {
    throw Sweep_error(Error_code::invalid_argument,
                      "the boundary loops " + what + " (checked on every other node, the coarse "
                      "loops the mesher triangulates)");
  };
  std::vector<std::vector<Vertex_handle>> handles(coarse_loops.size());
  for (std::size_t l = 0; l < coarse_loops.size(); ++l) {
    for (int f : coarse_loops[l]) {
      const Uv_2 s = scaling.to_scaled(fine_uv[f]);
      const Vertex_handle vh = cdt.insert(K::Point_2(s[0], s[1]));
      if (vh->info().fine >= 0)
        crossing("repeat a node: " + loop_name(l) + " passes again through a node of " +
                 loop_name(loop_of.at(vh->info().fine)) + " at " + where(vh->point()));
      vh->info().fine = f;
      handles[l].push_back(vh);
    }
  }
  for (const auto& loop : handles)
    for (std::size_t k = 0; k < loop.size(); ++k) cdt.insert_constraint(loop[k], loop[(k + 1) % loop.size()]);
  // A crossing leaves a vertex of no loop where two constraints meet.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().fine >= 0) continue;
    std::set<std::size_t> loops;
    auto e = cdt.incident_edges(v), end = e;
    do {
      if (!cdt.is_infinite(*e) && cdt.is_constrained(*e)) {
        const Vertex_handle a = e->first->vertex(cdt.ccw(e->second)), b = e->first->vertex(cdt.cw(e->second));
        const Vertex_handle other = a == Vertex_handle(v) ? b : a;
        if (other->info().fine >= 0) loops.insert(loop_of.at(other->info().fine));
      }
    } while (++e != end);
    std::string which;
    for (std::size_t l : loops) which += (which.empty() ? "" : " and ") + loop_name(l);
    crossing(loops.size() == 1 ? "cross themselves: " + which + " crosses itself at " + where(v->point())
                               : "cross each other: " + which + " cross at " + where(v->point()));
  }

  // Nesting depth across constraints from the outside, region by region: odd depth is the cap.
  std::unordered_map<Face_handle, int> depth;
  std::queue<std::pair<Face_handle, int>> regions;
  regions.push({cdt.infinite_face(), 0});
  while (!regions.empty()) {
    const auto [seed, d] = regions.front();
    regions.pop();
    if (depth.count(seed)) continue;
    depth[seed] = d;
    std::queue<Face_handle> region;
    region.push(seed);
    while (!region.empty()) {
      const Face_handle f = region.front();
      region.pop();
      for (int i = 0; i < 3; ++i) {
        const Face_handle g = f->neighbor(i);
        if (depth.count(g)) continue;
        if (f->is_constrained(i)) {
          regions.push({g, d + 1});
        } else {
          depth[g] = d;
          region.push(g);
        }
      }
    }
  }
  for (auto fit = cdt.all_faces_begin(); fit != cdt.all_faces_end(); ++fit)
    fit->set_in_domain(depth[fit] % 2 == 1);

  // Each loop must have the cap on its left and the outside on its right.
  for (std::size_t l = 0; l < handles.size(); ++l) {
    const auto& loop = handles[l];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      Face_handle f;
      int i;
      if (!cdt.is_edge(loop[k], loop[(k + 1) % loop.size()], f, i))
        crossing("touch each other or themselves");
      if (f->vertex(f->ccw(i)) != loop[k]) {
        const Face_handle g = f->neighbor(i);
        i = g->index(f);
        f = g;
      }
      if (!f->is_in_domain() || f->neighbor(i)->is_in_domain())
        throw Sweep_error(Error_code::invalid_argument,
                          (l == 0 ? std::string("the outer loop") : "hole loop " + std::to_string(l)) +
                              " does not bound the cap from the side its orientation says (a hole "
                              "outside the outer loop, or nested holes)");
    }
  }

  using Criteria = Surface_size_criteria_2<CDT>;
  CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria> mesher(
      cdt, Criteria(metric, scaling, size_bound));
  mesher.init(true);
  mesher.refine_mesh();

  // A coarse boundary vertex becomes the corner of one fine quad per incident coarse polygon,
  // each taking a share of the fine interior angle there: ask for enough polygons that no share
  // exceeds 135 degrees (a straight side needs two, where an ear of the triangulation has one).
  // With the other end's nodes, the larger of the two angles: a corner here that is straight
  // there must not be the corner of one quad, which would be flat there.
  const auto interior_angle = [](const Uv_2& a, const Uv_2& b, const Uv_2& c) {
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    return CGAL_PI - std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  };
  std::vector<std::pair<Vertex_handle, int>> required;  // in loop order, for a repeatable result
  for (std::size_t l = 0; l < handles.size(); ++l) {
    const std::size_t n = handles[l].size();
    for (std::size_t k = 0; k < n; ++k) {
      const int a = skipped_after[l][(k + n - 1) % n], b = coarse_loops[l][k], c = skipped_after[l][k];
      double interior = interior_angle(scaling.to_scaled(fine_uv[a]), scaling.to_scaled(fine_uv[b]),
                                       scaling.to_scaled(fine_uv[c]));
      if (!opposite_uv.empty()) interior = std::max(interior, interior_angle(opposite_uv[a], opposite_uv[b], opposite_uv[c]));
      required.push_back({handles[l][k], std::max(1, int(std::ceil(interior / (0.75 * CGAL_PI) - 1e-9)))});
    }
  }
  const auto domain_faces_at = [&](Vertex_handle v) {
    int count = 0;
    auto f = cdt.incident_faces(v), end = f;
    do { count += (!cdt.is_infinite(f) && f->is_in_domain()) ? 1 : 0; } while (++f != end);
    return count;
  };
  for (int round = 0; round < 8; ++round) {
    std::vector<K::Point_2> splits;
    for (const auto& [v, need] : required) {
      if (domain_faces_at(v) >= need) continue;
      // Split the widest angle at v: the midpoint of the opposite edge, or the centroid when
      // that edge is on the boundary.
      Face_handle widest;
      double widest_cos = 2;
      auto f = cdt.incident_faces(v), end = f;
      do {
        if (cdt.is_infinite(f) || !f->is_in_domain()) continue;
        const int i = f->index(v);
        const K::Vector_2 a = f->vertex(f->ccw(i))->point() - v->point();
        const K::Vector_2 b = f->vertex(f->cw(i))->point() - v->point();
        const double c = a * b / std::sqrt(a.squared_length() * b.squared_length());
        if (c < widest_cos) { widest_cos = c; widest = f; }
      } while (++f != end);
      const int i = widest->index(v);
      const K::Point_2& p = widest->vertex(widest->ccw(i))->point();
      const K::Point_2& q = widest->vertex(widest->cw(i))->point();
      splits.push_back(widest->is_constrained(i) ? CGAL::centroid(p, q, v->point()) : CGAL::midpoint(p, q));
    }
    if (splits.empty()) break;
    for (const auto& p : splits) {
      const Vertex_handle vh = cdt.insert(p);
      auto f = cdt.incident_faces(vh), end = f;
      do { f->set_in_domain(true); } while (++f != end);
    }
  }

  Coarse_cap_mesh coarse;
  std::unordered_map<Vertex_handle, int> vertex_id;
  for (auto vit = cdt.finite_vertices_begin(); vit != cdt.finite_vertices_end(); ++vit) {
    vertex_id[vit] = int(coarse.uv.size());
    coarse.uv.push_back(vit->info().fine >= 0
                            ? fine_uv[vit->info().fine]
                            : scaling.to_uv({vit->point().x(), vit->point().y()}));
    coarse.fine.push_back(vit->info().fine);
  }
  for (std::size_t l = 0; l < handles.size(); ++l)
    for (std::size_t k = 0; k < handles[l].size(); ++k)
      coarse.skipped[{vertex_id[handles[l][k]], vertex_id[handles[l][(k + 1) % handles[l].size()]]}] =
          skipped_after[l][k];

  std::vector<Face_handle> faces;
  std::unordered_map<Face_handle, int> face_id;
  for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit)
    if (fit->is_in_domain()) {
      face_id[fit] = int(faces.size());
      faces.push_back(fit);
    }
  std::vector<Xyz_3> points(coarse.uv.size());
  for (std::size_t v = 0; v < points.size(); ++v) points[v] = xyz(coarse.uv[v][0], coarse.uv[v][1]);

  // Greedy matching by decreasing quality of the merged quad, then augmented (Boost's maximum
  // weighted matching is unreliable in 1.74; the split that follows covers any leftover).
  struct Pair { double quality; int f, g; std::array<int, 4> quad; };
  std::vector<Pair> pairs;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face_handle f = faces[fi];
    for (int i = 0; i < 3; ++i) {
      if (f->is_constrained(i)) continue;
      const Face_handle g = f->neighbor(i);
      const auto it = face_id.find(g);
      if (it == face_id.end() || it->second < int(fi)) continue;
      const std::array<int, 4> quad = {vertex_id[f->vertex(i)], vertex_id[f->vertex(f->ccw(i))],
                                       vertex_id[g->vertex(g->index(f))], vertex_id[f->vertex(f->cw(i))]};
      if (!uv_positive_corners(coarse.uv[quad[0]], coarse.uv[quad[1]], coarse.uv[quad[2]], coarse.uv[quad[3]]))
        continue;
      const double q = quad_scaled_jacobian(points[quad[0]], points[quad[1]], points[quad[2]], points[quad[3]]);
      if (q >= min_pair_quality) pairs.push_back({q, int(fi), it->second, quad});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.quality > b.quality; });
  // Polygons per vertex, kept at or above what each boundary vertex requires.
  std::vector<int> polygons_at(coarse.uv.size(), 0), needed(coarse.uv.size(), 1);
  for (const Face_handle f : faces)
    for (int i = 0; i < 3; ++i) ++polygons_at[vertex_id[f->vertex(i)]];
  for (const auto& [v, need] : required) needed[vertex_id[v]] = need;
  // Merging a pair takes one polygon from each end of its diagonal (quad[1], quad[3]).
  const auto shift = [&](const Pair& p, int by) {
    polygons_at[p.quad[1]] += by;
    polygons_at[p.quad[3]] += by;
  };
  const auto allowed = [&](const Pair& p) {
    return polygons_at[p.quad[1]] >= needed[p.quad[1]] && polygons_at[p.quad[3]] >= needed[p.quad[3]];
  };
  std::vector<int> mate(faces.size(), -1);  // the pair a face is merged in
  std::vector<std::vector<int>> pairs_of(faces.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    pairs_of[pairs[i].f].push_back(int(i));
    pairs_of[pairs[i].g].push_back(int(i));
  }
  const auto other = [&](int pair, int face) { return pairs[pair].f == face ? pairs[pair].g : pairs[pair].f; };
  const auto try_merge = [&](int pair) {
    shift(pairs[pair], -1);
    if (allowed(pairs[pair])) {
      mate[pairs[pair].f] = mate[pairs[pair].g] = pair;
      return true;
    }
    shift(pairs[pair], +1);
    return false;
  };
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (mate[pairs[i].f] < 0 && mate[pairs[i].g] < 0) try_merge(int(i));
  // Then augmenting paths of length three: a lone triangle t takes the partner a of a pair
  // (a, b) whose b has another lone neighbour; two triangles fewer each time.
  for (bool changed = true; changed;) {
    changed = false;
    for (int t = 0; t < int(faces.size()); ++t) {
      if (mate[t] >= 0) continue;
      for (int p1 : pairs_of[t]) {
        const int a = other(p1, t);
        if (mate[a] < 0) { if (try_merge(p1)) { changed = true; break; } continue; }
        const int old = mate[a], b = other(old, a);
        bool done = false;
        for (int p2 : pairs_of[b]) {
          const int t2 = other(p2, b);
          if (t2 == t || mate[t2] >= 0) continue;
          shift(pairs[old], +1);
          mate[a] = mate[b] = -1;
          if (try_merge(p1)) {
            if (try_merge(p2)) { done = true; break; }
            shift(pairs[p1], +1);
            mate[t] = mate[a] = -1;
          }
          shift(pairs[old], -1);
          mate[a] = mate[b] = old;
        }
        if (done) { changed = true; break; }
      }
    }
  }
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    if (mate[fi] < 0)
      coarse.polygons.push_back({vertex_id[faces[fi]->vertex(0)], vertex_id[faces[fi]->vertex(1)],
                                 vertex_id[faces[fi]->vertex(2)]});
    else if (pairs[mate[fi]].f == int(fi))
      coarse.polygons.push_back({pairs[mate[fi]].quad.begin(), pairs[mate[fi]].quad.end()});
  }
  return coarse;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
