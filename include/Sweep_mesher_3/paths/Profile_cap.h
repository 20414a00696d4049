// SPDX-License-Identifier: GPL-3.0-or-later
// Caps of a profile sweep given as surfaces over the profile plane, in the frame co-ordinates
// (p, q, h), as height fields h(p, q): a Bezier or NURBS control net (the h above (p, q), found
// by Newton's method on the net's (p, q)), or a triangulated cap, interpolated linearly.
#ifndef SWEEP_MESHER_3_PATHS_PROFILE_CAP_H
#define SWEEP_MESHER_3_PATHS_PROFILE_CAP_H

#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/surfaces/Bezier_patch_3.h>
#include <Sweep_mesher_3/surfaces/Nurbs_patch_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Volumes
/// A cap of a profile sweep as a height field: its lift h(p, q) along the path's tangent and
/// the part of the profile plane over which it is given. lift_cap() puts it into a sweep.
struct Profile_cap {
  Profile_sweep_3::Height height;  ///< h(p, q); extended continuously outside `extent`
  Profile_sweep_3::Extent extent;  ///< whether (p, q) lies under the cap
};

/// \ingroup PkgSweepMesher3Volumes
/// The cap at `end` of `sweep` lifted by `cap`: its height and extent.
inline void lift_cap(Profile_sweep_3& sweep, Sweep_end end, const Profile_cap& cap) {
  (end == Sweep_end::source ? sweep.source_height : sweep.target_height) = cap.height;
  (end == Sweep_end::source ? sweep.source_extent : sweep.target_extent) = cap.extent;
}

namespace internal {

// The surface S(u,v) = (p, q, h) of a patch seen as the graph of h over (p, q): the (u,v) under
// a profile point by Newton's method on (S_p, S_q)(u,v) = (p,q), started from the nearest of a
// grid of samples. The patch is checked to be a graph: its (p,q) Jacobian of one sign, not
// vanishing, on a grid over its domain.
template <class Patch>
class Patch_height {
public:
  using Point_3 = Path_kernel::Point_3;
  using Vector_3 = Path_kernel::Vector_3;

  Patch_height(Patch patch, const std::string& what) : patch_(std::move(patch)), domain_(patch_.domain()) {
    const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_surface, what + ": " + m); };
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    int sign = 0;
    double first_u = 0, first_v = 0;
    for (int i = 0; i <= check_grid; ++i)
      for (int j = 0; j <= check_grid; ++j) {
        const double u = at(domain_.u_min, domain_.u_max, i, check_grid);
        const double v = at(domain_.v_min, domain_.v_max, j, check_grid);
        const Point_3 s = patch_(u, v);
        if (!finite(s)) fail("the surface is NaN or infinite at (u, v) = " + uv_to_string(u, v));
        lo[0] = std::min(lo[0], s.x()), hi[0] = std::max(hi[0], s.x());
        lo[1] = std::min(lo[1], s.y()), hi[1] = std::max(hi[1], s.y());
        if (i % (check_grid / sample_grid) == 0 && j % (check_grid / sample_grid) == 0)
          samples_.push_back({u, v, s.x(), s.y()});
        // The sine of the angle between the projected derivatives: 0 where the surface is
        // vertical or singular, negative where it folds back.
        const Vector_3 a = patch_.du(u, v), b = patch_.dv(u, v);
        const double length = std::hypot(a.x(), a.y()) * std::hypot(b.x(), b.y());
        const double sine = length > 0 ? (a.x() * b.y() - a.y() * b.x()) / length : 0.0;
        if (!(std::abs(sine) > 1e-6))
          fail("the surface is vertical or singular over (p, q) at (u, v) = " + uv_to_string(u, v) +
               " (its (p, q) Jacobian vanishes); a cap must be a graph h(p, q)");
        const int s_sign = sine > 0 ? 1 : -1;
        if (sign == 0) sign = s_sign, first_u = u, first_v = v;
        else if (s_sign != sign)
          fail("the surface folds over (p, q): its (p, q) Jacobian has one sign at (u, v) = " +
               uv_to_string(first_u, first_v) + " and the other at " + uv_to_string(u, v) +
               "; a cap must be a graph h(p, q)");
      }
    size_ = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  }

  // The (u,v) under (p, q), and whether Newton's method converged there.
  bool parameters(double p, double q, double& u, double& v) const {
    const Sample* best = &samples_.front();
    for (const Sample& s : samples_)
      if (squared(s.p - p, s.q - q) < squared(best->p - p, best->q - q)) best = &s;
    u = best->u, v = best->v;
    Point_3 s = patch_(u, v);
    double residual = std::sqrt(squared(s.x() - p, s.y() - q));
    for (int iteration = 0; iteration < 60 && residual > 1e-15 * size_; ++iteration) {
      const Vector_3 a = patch_.du(u, v), b = patch_.dv(u, v);
      const double det = a.x() * b.y() - a.y() * b.x();
      if (!(det != 0)) break;
      const double fx = s.x() - p, fy = s.y() - q;
      const double du = (b.y() * fx - b.x() * fy) / det, dv = (a.x() * fy - a.y() * fx) / det;
      // Halve the step until the residual falls: the nearest sample may be far for a curved net.
      bool improved = false;
      for (double step = 1; step > 1e-6 && !improved; step /= 2) {
        const double nu = u - step * du, nv = v - step * dv;
        const Point_3 t = patch_(nu, nv);
        const double r = std::sqrt(squared(t.x() - p, t.y() - q));
        if (r < residual) u = nu, v = nv, s = t, residual = r, improved = true;
      }
      if (!improved) break;
    }
    return residual <= 1e-10 * size_;
  }

  double height(double p, double q) const {
    double u, v;
    if (!parameters(p, q, u, v)) return std::numeric_limits<double>::quiet_NaN();
    return patch_(u, v).z();
  }

  bool covers(double p, double q) const {
    double u, v;
    if (!parameters(p, q, u, v)) return false;
    const double eu = 1e-9 * (domain_.u_max - domain_.u_min), ev = 1e-9 * (domain_.v_max - domain_.v_min);
    return u >= domain_.u_min - eu && u <= domain_.u_max + eu && v >= domain_.v_min - ev && v <= domain_.v_max + ev;
  }

  const Patch& patch() const { return patch_; }

private:
  struct Sample {
    double u, v, p, q;
  };
  static constexpr int check_grid = 64, sample_grid = 16;
  static double at(double lo, double hi, int i, int n) { return i == n ? hi : lo + (hi - lo) * i / n; }
  static double squared(double x, double y) { return x * x + y * y; }

  Patch patch_;
  Parameter_domain<double> domain_;
  std::vector<Sample> samples_;
  double size_ = 0;
};

template <class Patch>
Profile_cap patch_cap(Patch patch, const std::string& what) {
  const auto h = std::make_shared<const Patch_height<Patch>>(std::move(patch), what);
  return {[h](double p, double q) { return h->height(p, q); }, [h](double p, double q) { return h->covers(p, q); }};
}

} // namespace internal

/// \ingroup PkgSweepMesher3Volumes
/// The cap of the Bézier net `control` (control[i][j], i along u, j along v) of points
/// (p, q, h) in the profile frame: the lift h(p, q) of a profile point is the h of the net's
/// point above it, found by Newton's method on the net's (p, q) (exact at once for a net whose
/// (p, q) form a uniform grid, which reproduces (p, q) linearly).
/// \throws Sweep_error (`Error_code::invalid_surface`), the message starting with `what`, on a
/// net smaller than 2 x 2, rows of different lengths, or a net that is not a graph over (p, q):
/// its (p, q) Jacobian vanishes (vertical, singular) or changes sign (folds) on a 65 x 65 grid
/// of (u, v).
inline Profile_cap bezier_cap(std::vector<std::vector<Path_kernel::Point_3>> control,
                              const std::string& what = "Bezier cap") {
  try {
    return internal::patch_cap(Bezier_patch_3<Path_kernel>(std::move(control)), what);
  } catch (const Sweep_error& e) {
    if (std::string(e.what()).rfind(what, 0) == 0) throw;
    throw Sweep_error(e.code(), what + ": " + e.what());
  }
}

/// \ingroup PkgSweepMesher3Volumes
/// The cap of a NURBS net of points (p, q, h), as bezier_cap() does for a Bézier net; the
/// arguments are Nurbs_patch_3's.
/// \throws Sweep_error (`Error_code::invalid_surface`), the message starting with `what`, on
/// what Nurbs_patch_3 rejects, or a net that is not a graph over (p, q) as bezier_cap() says.
inline Profile_cap nurbs_cap(int degree_u, int degree_v, std::vector<double> knots_u, std::vector<double> knots_v,
                             std::vector<std::vector<Path_kernel::Point_3>> control,
                             std::vector<std::vector<double>> weights, const std::string& what = "NURBS cap") {
  try {
    return internal::patch_cap(Nurbs_patch_3<Path_kernel>(degree_u, degree_v, std::move(knots_u), std::move(knots_v),
                                                          std::move(control), std::move(weights)),
                               what);
  } catch (const Sweep_error& e) {
    if (std::string(e.what()).rfind(what, 0) == 0) throw;
    throw Sweep_error(e.code(), what + ": " + e.what());
  }
}

/// \ingroup PkgSweepMesher3Volumes
/// A triangulated cap in the profile frame's co-ordinates (p, q, h), a graph over (p, q): its
/// boundary loops are a profile (polygons), its heights a piecewise-linear h(p, q), located
/// through a uniform grid of buckets over (p, q). A value type; copies share the data.
class Triangulated_cap {
public:
  using Point_2 = Path_kernel::Point_2;  ///< a point in (p, q)

  /// The cap of `mesh`, its points (p, q, h).
  /// \throws Sweep_error (`Error_code::invalid_mesh`), the message starting with `what`, when
  /// the mesh is not a triangulated disk with holes (check_triangle_disk_mesh()) or not a graph
  /// over (p, q): a face whose (p, q) projection has no area (vertical), faces whose
  /// projections run opposite ways (a fold), boundary edges that cross or touch in (p, q), or
  /// several loops enclosing the faces (a guard: the checks before should leave one).
  template <class Point_3>
  Triangulated_cap(const CGAL::Surface_mesh<Point_3>& mesh, const std::string& what)
    : d_(std::make_shared<Data>())
  {
    const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_mesh, what + ": " + m); };
    check_triangle_disk_mesh<typename CGAL::Kernel_traits<Point_3>::Kernel>(mesh, what);
    Data& d = *d_;
    std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for (auto v : mesh.vertices()) {
      index[std::size_t(v)] = std::uint32_t(d.pq.size());
      const Point_3& p = mesh.point(v);
      d.pq.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      d.h.push_back(CGAL::to_double(p.z()));
    }
    // Orientation in (p, q) by the exact predicate: every face the same way round.
    CGAL::Orientation first = CGAL::COLLINEAR;
    std::size_t f_number = 0;
    for (auto f : mesh.faces()) {
      std::array<std::uint32_t, 3> t;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = index[std::size_t(v)];
      const CGAL::Orientation o = CGAL::orientation(epick(t[0]), epick(t[1]), epick(t[2]));
      if (o == CGAL::COLLINEAR)
        fail("face " + std::to_string(f_number) + " is vertical: its (p, q) projection has no area; a cap mesh must be "
             "a graph h(p, q)");
      if (first == CGAL::COLLINEAR) first = o;
      else if (o != first)
        fail("face " + std::to_string(f_number) + " folds over (p, q): its projection runs the other way round from "
             "face 0's; a cap mesh must be a graph h(p, q)");
      if (o == CGAL::CLOCKWISE) std::swap(t[1], t[2]);
      d.triangles.push_back(t);
      ++f_number;
    }
    // Border halfedges run against the faces: with the faces counter-clockwise, the outer loop
    // runs clockwise and the holes counter-clockwise, unless the faces were clockwise.
    std::vector<bool> seen(mesh.number_of_halfedges() + mesh.number_of_removed_halfedges(), false);
    std::vector<std::vector<std::uint32_t>> loops;
    for (auto h : mesh.halfedges())
      if (mesh.is_border(h) && !seen[std::size_t(h)]) {
        loops.emplace_back();
        for (auto g : CGAL::halfedges_around_face(h, mesh)) {
          seen[std::size_t(g)] = true;
          loops.back().push_back(index[std::size_t(mesh.target(g))]);
        }
      }
    check_boundary_edges(loops, fail);
    // With simple loops that do not meet, one encloses the faces: the outer loop.
    const double outer_sign = first == CGAL::COUNTERCLOCKWISE ? -1 : 1;
    std::vector<std::size_t> outer;
    for (std::size_t l = 0; l < loops.size(); ++l)
      if (ring_area(loops[l]) * outer_sign > 0) outer.push_back(l);
    if (outer.size() != 1)
      fail(std::to_string(outer.size()) + " of its boundary loops enclose the faces from outside, so they overlap in "
           "(p, q); a cap mesh must be a graph h(p, q)");
    std::swap(loops[0], loops[outer[0]]);
    d.loops = loops;
    build_grid();
  }

  /// The cap in the triangle mesh file `path` (.off, .stl, .ply, .obj; read_triangle_mesh()).
  /// \throws Sweep_error as read_triangle_mesh() and the constructor do, naming the file.
  static Triangulated_cap read(const std::string& path) {
    return Triangulated_cap(read_triangle_mesh<CGAL::Epick>(path), "'" + path + "'");
  }

  /// The boundary loops as a profile, outer loop first: one polygon per loop through the
  /// boundary vertices, each with `nodes`; consecutive edges in line in (p, q, h) (to 1e-12 of
  /// their length, the rounding of decimal files) are joined into one piece, so a corner or a
  /// kink of the heights stays a piece's end, hence a node.
  Profile profile(Node_distribution nodes = {}) const {
    Profile profile;
    for (const auto& loop : d_->loops) {
      std::vector<Point_2> corners;
      const std::size_t n = loop.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (!between(loop[(i + n - 1) % n], loop[i], loop[(i + 1) % n])) corners.push_back(d_->pq[loop[i]]);
      }
      profile.loops.push_back(Profile_loop::polygon(corners, nodes));
    }
    return profile;
  }

  /// h at (p, q): linear in the face under (p, q); outside the cap, h at the nearest point of
  /// the boundary.
  double height(double p, double q) const {
    std::array<double, 3> w;
    if (const auto* t = locate(p, q, w)) return w[0] * d_->h[(*t)[0]] + w[1] * d_->h[(*t)[1]] + w[2] * d_->h[(*t)[2]];
    // The nearest boundary point.
    double best = HUGE_VAL, h = 0;
    for (const auto& loop : d_->loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        const Point_2 &pa = d_->pq[a], &pb = d_->pq[b];
        const double ex = pb.x() - pa.x(), ey = pb.y() - pa.y();
        const double s = std::clamp(((p - pa.x()) * ex + (q - pa.y()) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
        const double dx = pa.x() + s * ex - p, dy = pa.y() + s * ey - q, dd = dx * dx + dy * dy;
        if (dd < best) best = dd, h = (1 - s) * d_->h[a] + s * d_->h[b];
      }
    return h;
  }

  /// Whether (p, q) lies in a face (its barycentric co-ordinates above -1e-9).
  bool covers(double p, double q) const {
    std::array<double, 3> w;
    return locate(p, q, w) != nullptr;
  }

  /// The height and extent, sharing this cap's data.
  Profile_cap cap() const {
    const Triangulated_cap c = *this;
    return {[c](double p, double q) { return c.height(p, q); }, [c](double p, double q) { return c.covers(p, q); }};
  }

  std::size_t number_of_faces() const { return d_->triangles.size(); }  ///< the triangles

private:
  using Triangle = std::array<std::uint32_t, 3>;
  struct Data {
    std::vector<Point_2> pq;
    std::vector<double> h;
    std::vector<Triangle> triangles;  // counter-clockwise in (p, q)
    std::vector<std::vector<std::uint32_t>> loops;  // outer first
    double lo[2], cell[2];
    std::size_t n[2];
    std::vector<std::vector<std::uint32_t>> buckets;  // the triangles over each cell, row by row
  };

  CGAL::Epick::Point_2 epick(std::uint32_t v) const { return {d_->pq[v].x(), d_->pq[v].y()}; }
  // Whether b lies inside the segment ac in (p, q, h), to 1e-12 of its length.
  bool between(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Path_kernel::Vector_3 ab(d_->pq[b].x() - d_->pq[a].x(), d_->pq[b].y() - d_->pq[a].y(), d_->h[b] - d_->h[a]);
    const Path_kernel::Vector_3 ac(d_->pq[c].x() - d_->pq[a].x(), d_->pq[c].y() - d_->pq[a].y(), d_->h[c] - d_->h[a]);
    const double along = ab * ac, length2 = ac.squared_length();
    return along > 0 && along < length2 && CGAL::cross_product(ab, ac).squared_length() <= 1e-24 * length2 * length2;
  }

  double ring_area(const std::vector<std::uint32_t>& loop) const {
    double twice = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Point_2 &a = d_->pq[loop[i]], &b = d_->pq[loop[(i + 1) % loop.size()]];
      twice += a.x() * b.y() - b.x() * a.y();
    }
    return twice / 2;
  }

  // No two boundary edges meet in (p, q) but consecutive ones at their shared vertex: with
  // faces of one orientation the projection is then one to one. Edges sorted by their least p,
  // each compared with those that start before it ends.
  template <class Fail>
  void check_boundary_edges(const std::vector<std::vector<std::uint32_t>>& loops, const Fail& fail) const {
    using Segment = CGAL::Epick::Segment_2;
    std::vector<std::array<std::uint32_t, 2>> edges;
    for (const auto& loop : loops)
      for (std::size_t i = 0; i < loop.size(); ++i) edges.push_back({loop[i], loop[(i + 1) % loop.size()]});
    const auto low = [&](const std::array<std::uint32_t, 2>& e) { return std::min(d_->pq[e[0]].x(), d_->pq[e[1]].x()); };
    const auto high = [&](const std::array<std::uint32_t, 2>& e) { return std::max(d_->pq[e[0]].x(), d_->pq[e[1]].x()); };
    std::sort(edges.begin(), edges.end(), [&](const auto& a, const auto& b) { return low(a) < low(b); });
    const auto name = [&](const std::array<std::uint32_t, 2>& e) {
      return "(" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ")";
    };
    for (std::size_t i = 0; i < edges.size(); ++i)
      for (std::size_t j = i + 1; j < edges.size() && !(high(edges[i]) < low(edges[j])); ++j) {
        const auto &a = edges[i], &b = edges[j];
        const Segment sa(epick(a[0]), epick(a[1])), sb(epick(b[0]), epick(b[1]));
        // Consecutive edges share a vertex; one that turned back along the other would cross
        // the edge after it.
        if (a[0] == b[1] || a[1] == b[0]) continue;
        if (CGAL::do_intersect(sa, sb))
          fail("boundary edges " + name(a) + " and " + name(b) + " (vertex indices) meet in (p, q); a cap mesh must "
               "be a graph h(p, q)");
      }
  }

  void build_grid() {
    Data& d = *d_;
    double hi[2] = {-HUGE_VAL, -HUGE_VAL};
    d.lo[0] = d.lo[1] = HUGE_VAL;
    for (const auto& p : d.pq) {
      d.lo[0] = std::min(d.lo[0], p.x()), hi[0] = std::max(hi[0], p.x());
      d.lo[1] = std::min(d.lo[1], p.y()), hi[1] = std::max(hi[1], p.y());
    }
    // About one triangle a cell.
    const std::size_t side = std::max<std::size_t>(1, std::size_t(std::sqrt(double(d.triangles.size()))));
    for (int k = 0; k < 2; ++k) {
      d.n[k] = side;
      d.cell[k] = (hi[k] - d.lo[k]) / double(side);
    }
    d.buckets.assign(d.n[0] * d.n[1], {});
    for (std::uint32_t t = 0; t < d.triangles.size(); ++t) {
      double tlo[2] = {HUGE_VAL, HUGE_VAL}, thi[2] = {-HUGE_VAL, -HUGE_VAL};
      for (std::uint32_t v : d.triangles[t]) {
        tlo[0] = std::min(tlo[0], d.pq[v].x()), thi[0] = std::max(thi[0], d.pq[v].x());
        tlo[1] = std::min(tlo[1], d.pq[v].y()), thi[1] = std::max(thi[1], d.pq[v].y());
      }
      const std::size_t i0 = cell(0, tlo[0]), i1 = cell(0, thi[0]), j0 = cell(1, tlo[1]), j1 = cell(1, thi[1]);
      for (std::size_t j = j0; j <= j1; ++j)
        for (std::size_t i = i0; i <= i1; ++i) d.buckets[j * d.n[0] + i].push_back(t);
    }
  }

  // The cell of co-ordinate x along axis k, clamped to the grid.
  std::size_t cell(int k, double x) const {
    const double c = (x - d_->lo[k]) / d_->cell[k];
    if (!(c > 0)) return 0;
    return std::min(d_->n[k] - 1, std::size_t(c));
  }

  // The face under (p, q) with its barycentric co-ordinates: of the faces of (p, q)'s cell, the
  // one whose least co-ordinate is largest, if that is above -1e-9.
  const Triangle* locate(double p, double q, std::array<double, 3>& w) const {
    const Data& d = *d_;
    if (!std::isfinite(p) || !std::isfinite(q)) return nullptr;
    const Triangle* best = nullptr;
    double best_least = -1e-9;
    for (std::uint32_t t : d.buckets[cell(1, q) * d.n[0] + cell(0, p)]) {
      const Point_2 &a = d.pq[d.triangles[t][0]], &b = d.pq[d.triangles[t][1]], &c = d.pq[d.triangles[t][2]];
      const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      const double w1 = ((p - a.x()) * (c.y() - a.y()) - (q - a.y()) * (c.x() - a.x())) / area;
      const double w2 = ((b.x() - a.x()) * (q - a.y()) - (b.y() - a.y()) * (p - a.x())) / area;
      const double w0 = 1 - w1 - w2;
      const double least = std::min({w0, w1, w2});
      if (least > best_least) best_least = least, best = &d.triangles[t], w = {w0, w1, w2};
    }
    return best;
  }

  std::shared_ptr<Data> d_;
};

} // namespace Sweep_mesher_3

#endif
