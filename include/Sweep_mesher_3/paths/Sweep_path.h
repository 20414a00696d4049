// SPDX-License-Identifier: GPL-3.0-or-later
// Path curves c(t), t in [0,1], for profile sweeps, in double precision and parameterized
// proportionally to arc length (|c'(t)| = length): segments, circular arcs, helices, natural
// cubic splines through points (re-parameterized by arc length), and composites of these.
#ifndef SWEEP_MESHER_3_PATHS_SWEEP_PATH_H
#define SWEEP_MESHER_3_PATHS_SWEEP_PATH_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Simple_cartesian.h>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// The double-precision kernel of paths, frames and profiles; sweep volumes convert to FT.
using Path_kernel = CGAL::Simple_cartesian<double>;

namespace internal {

using Path_point = Path_kernel::Point_3;
using Path_vector = Path_kernel::Vector_3;

inline bool finite(const Path_point& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}
inline bool finite(const Path_vector& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
inline double norm(const Path_vector& v) { return std::sqrt(v.squared_length()); }

inline std::string to_string(const Path_point& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
}

[[noreturn]] inline void path_error(const std::string& message) {
  throw Sweep_error(Error_code::invalid_argument, message);
}

// A piece of path: point(t) and derivative(t) for t in [0,1] (and a little beyond, smoothly,
// for the central differences of the surfaces built on it), |derivative| = length.
struct Path_impl {
  virtual ~Path_impl() = default;
  virtual Path_point point(double t) const = 0;
  virtual Path_vector derivative(double t) const = 0;
  virtual double length() const = 0;
  virtual std::vector<double> joints() const { return {}; }
};

struct Segment_path : Path_impl {
  Path_point a, b;
  double len;
  Segment_path(const Path_point& a_, const Path_point& b_) : a(a_), b(b_), len(norm(b_ - a_)) {}
  // (1-t) a + t b: exactly a at t = 0 and b at t = 1.
  Path_point point(double t) const override {
    return Path_point((1 - t) * a.x() + t * b.x(), (1 - t) * a.y() + t * b.y(), (1 - t) * a.z() + t * b.z());
  }
  Path_vector derivative(double) const override { return b - a; }
  double length() const override { return len; }
};

// base + R (cos(at) e1 + sin(at) e2) + rise t k: an arc when rise = 0, else a helix.
struct Helix_path : Path_impl {
  Path_point base;
  Path_vector e1, e2, k;
  double radius, angle, rise;
  Path_point point(double t) const override {
    const double c = radius * std::cos(angle * t), s = radius * std::sin(angle * t);
    return base + (c * e1 + s * e2 + (rise * t) * k);
  }
  Path_vector derivative(double t) const override {
    const double c = radius * angle * std::cos(angle * t), s = radius * angle * std::sin(angle * t);
    return -s * e1 + c * e2 + rise * k;
  }
  double length() const override { return std::hypot(radius * angle, rise); }
};

// Natural (or, closed, periodic) cubic spline through the points at chord-length knots, then
// re-parameterized by arc length: a table of cumulative lengths (Gauss-Legendre on
// sub-intervals) and Newton.
class Spline_path : public Path_impl {
public:
  Spline_path(const std::vector<Path_point>& points, bool closed) : p_(points) {
    if (closed) p_.push_back(p_.front());
    const std::size_t n = p_.size() - 1;
    knots_.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double h = norm(p_[i + 1] - p_[i]);
      if (!(h > 0))
        path_error(std::string(closed ? "closed " : "") + "spline path: points " + std::to_string(i) + " and " +
                   std::to_string(closed && i + 1 == n ? 0 : i + 1) + " coincide");
      knots_[i + 1] = knots_[i] + h;
    }
    // Second derivatives M_i, M_0 = M_n = 0: the tridiagonal system by the Thomas algorithm;
    // closed, M_0 = M_n and the system is cyclic.
    m_.assign(n + 1, CGAL::NULL_VECTOR);
    if (closed) solve_periodic();
    else if (n >= 2) {
      std::vector<double> diag(n + 1), upper(n + 1);
      std::vector<Path_vector> rhs(n + 1, CGAL::NULL_VECTOR);
      for (std::size_t i = 1; i < n; ++i) {
        const double h0 = knots_[i] - knots_[i - 1], h1 = knots_[i + 1] - knots_[i];
        diag[i] = 2 * (h0 + h1);
        upper[i] = h1;
        rhs[i] = 6.0 * ((p_[i + 1] - p_[i]) / h1 - (p_[i] - p_[i - 1]) / h0);
        if (i > 1) {  // eliminate the sub-diagonal entry h0
          const double f = h0 / diag[i - 1];
          diag[i] -= f * upper[i - 1];
          rhs[i] = rhs[i] - f * rhs[i - 1];
        }
      }
      for (std::size_t i = n - 1; i >= 1; --i) m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
    }
    // Cumulative arc length at the sub-interval ends.
    cumulative_.assign(1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < sub_; ++j) {
        const double a = knots_[i] + (knots_[i + 1] - knots_[i]) * j / sub_;
        const double b = knots_[i] + (knots_[i + 1] - knots_[i]) * (j + 1) / sub_;
        cumulative_.push_back(cumulative_.back() + speed_integral(i, a, b));
      }
    length_ = cumulative_.back();
  }

  Path_point point(double t) const override {
    const auto [i, u] = spline_parameter(t);
    return spline_point(i, u);
  }
  Path_vector derivative(double t) const override {
    const auto [i, u] = spline_parameter(t);
    const Path_vector d = spline_derivative(i, u);
    return d * (length_ / norm(d));
  }
  double length() const override { return length_; }

private:
  static constexpr int sub_ = 16;

  Path_point spline_point(std::size_t i, double u) const {
    const double h = knots_[i + 1] - knots_[i], a = (knots_[i + 1] - u) / h, b = (u - knots_[i]) / h;
    const Path_vector lin = a * (p_[i] - CGAL::ORIGIN) + b * (p_[i + 1] - CGAL::ORIGIN);
    const Path_vector cub = ((a * a * a - a) * h * h / 6.0) * m_[i] + ((b * b * b - b) * h * h / 6.0) * m_[i + 1];
    return CGAL::ORIGIN + (lin + cub);
  }
  Path_vector spline_derivative(std::size_t i, double u) const {
    const double h = knots_[i + 1] - knots_[i], a = (knots_[i + 1] - u) / h, b = (u - knots_[i]) / h;
    return (p_[i + 1] - p_[i]) / h + ((1 - 3 * a * a) * h / 6.0) * m_[i] + ((3 * b * b - 1) * h / 6.0) * m_[i + 1];
  }
  // Integral of |spline'| over [a, b] in interval i, 5-point Gauss-Legendre.
  double speed_integral(std::size_t i, double a, double b) const {
    static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
    static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0;
    for (int k = 0; k < 5; ++k) sum += w[k] * norm(spline_derivative(i, mid + half * x[k]));
    return sum * half;
  }
  // The spline interval and knot parameter u at arc length t * length (beyond the ends, the
  // end intervals' cubics continued).
  std::pair<std::size_t, double> spline_parameter(double t) const {
    const double target = t * length_;
    const std::size_t cells = cumulative_.size() - 1;
    std::size_t j = std::size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) - cumulative_.begin());
    j = std::min(std::max<std::size_t>(j, 1), cells) - 1;
    const std::size_t i = j / sub_;
    const double h = knots_[i + 1] - knots_[i];
    const double a = knots_[i] + h * double(j % sub_) / sub_, b = knots_[i] + h * double(j % sub_ + 1) / sub_;
    const double span = cumulative_[j + 1] - cumulative_[j];
    double u = a + (b - a) * (target - cumulative_[j]) / span;
    for (int it = 0; it < 20; ++it) {
      const double f = cumulative_[j] + speed_integral(i, a, u) - target;
      const double step = f / norm(spline_derivative(i, u));
      u -= step;
      if (std::abs(step) <= 1e-15 * (knots_.back() + 1)) break;
    }
    return {i, u};
  }

  // The cyclic system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = rhs_i, indices
  // mod n, by Sherman-Morrison: the tridiagonal matrix with corner terms removed (diagonal
  // ends adjusted by gamma), solved for the right-hand side and for the correction vector.
  void solve_periodic() {
    const std::size_t n = p_.size() - 1;
    const auto h = [&](std::size_t i) { return knots_[(i + n) % n + 1] - knots_[(i + n) % n]; };
    std::vector<double> sub(n), diag(n), super(n);
    std::vector<Path_vector> rhs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double h0 = h(i + n - 1), h1 = h(i);
      sub[i] = h0, diag[i] = 2 * (h0 + h1), super[i] = h1;
      rhs[i] = 6.0 * ((p_[i + 1] - p_[i]) / h1 - (p_[i] - p_[(i + n - 1) % n]) / h0);
    }
    const double alpha = super[n - 1], beta = sub[0], gamma = -diag[0];
    diag[0] -= gamma;
    diag[n - 1] -= alpha * beta / gamma;
    std::vector<double> u(n, 0.0);
    u[0] = gamma, u[n - 1] = alpha;
    // Forward elimination of both right-hand sides, then back substitution.
    for (std::size_t i = 1; i < n; ++i) {
      const double f = sub[i] / diag[i - 1];
      diag[i] -= f * super[i - 1];
      rhs[i] = rhs[i] - f * rhs[i - 1];
      u[i] -= f * u[i - 1];
    }
    std::vector<Path_vector> y(n);
    std::vector<double> z(n);
    y[n - 1] = rhs[n - 1] / diag[n - 1], z[n - 1] = u[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) {
      y[i] = (rhs[i] - super[i] * y[i + 1]) / diag[i];
      z[i] = (u[i] - super[i] * z[i + 1]) / diag[i];
    }
    const Path_vector factor = (y[0] + (beta / gamma) * y[n - 1]) / (1 + z[0] + beta * z[n - 1] / gamma);
    for (std::size_t i = 0; i < n; ++i) m_[i] = y[i] - z[i] * factor;
    m_[n] = m_[0];
  }

  std::vector<Path_point> p_;
  std::vector<double> knots_, cumulative_;
  std::vector<Path_vector> m_;
  double length_ = 0;
};

} // namespace internal

/// \ingroup PkgSweepMesher3Surfaces
/// A path curve c(t), t in [0,1], with |c'(t)| = length() for every t: equal steps in t are
/// equal steps in arc length. Segments, circular arcs, helices, natural cubic splines through
/// points, and composites of these, in double precision and in the user's units; angles in
/// radians. A value type; copies share the (immutable) curve. Every function but empty() throws
/// Sweep_error on an empty path.
class Sweep_path {
public:
  using Point_3 = Path_kernel::Point_3;  ///< a point of the path
  using Vector_3 = Path_kernel::Vector_3;  ///< a vector

  /// The empty path.
  Sweep_path() = default;

  bool empty() const { return !impl_; }  ///< whether the path is empty
  Point_3 point(double t) const { return impl().point(t); }  ///< c(t)
  /// The unit tangent c'(t) / |c'(t)|.
  Vector_3 tangent(double t) const {
    const Vector_3 d = impl().derivative(t);
    return d / internal::norm(d);
  }
  /// c'(t) itself, of length length().
  Vector_3 derivative(double t) const { return impl().derivative(t); }
  double length() const { return impl().length(); }  ///< the arc length
  /// The t of the joints between the pieces of a composite path (none for a single piece).
  std::vector<double> joints() const { return impl().joints(); }

  /// The segment from `from` to `to`: exactly `from` at t = 0 and `to` at t = 1.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on a NaN end or zero length.
  static Sweep_path segment(const Point_3& from, const Point_3& to) {
    if (!internal::finite(from) || !internal::finite(to)) internal::path_error("segment path: a NaN or infinite end point");
    auto s = std::make_shared<internal::Segment_path>(from, to);
    if (!(s->len > 0)) internal::path_error("segment path: zero length, both ends at " + internal::to_string(from));
    return Sweep_path(s);
  }

  /// The arc from `start` turning by `angle` (radians, counter-clockwise about `axis` by the
  /// right-hand rule) around `centre`; start - centre must be orthogonal to the axis.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on a NaN input, a zero axis or angle,
  /// a start on the axis, a start - centre that is not orthogonal to the axis, or an angle of
  /// more than a full turn (2 pi).
  static Sweep_path arc(const Point_3& centre, const Point_3& start, const Vector_3& axis, double angle) {
    auto h = helix_impl("arc path", centre, axis, start, angle);
    if (std::abs(angle) > 2 * std::acos(-1.0) * (1 + 1e-12))
      internal::path_error("arc path: it turns by " + std::to_string(std::abs(angle) * 180 / std::acos(-1.0)) +
                           " degrees, more than a full turn: the sweep would overlap itself");
    const Vector_3 d = start - centre;
    if (std::abs(d * h->k) > 1e-9 * internal::norm(d))
      internal::path_error("arc path: start - centre is not orthogonal to the axis");
    h->rise = 0;
    return Sweep_path(h);
  }

  /// The helix about the axis through `axis_point` along `axis`, starting at `start` (which
  /// fixes the radius), turning by `angle` (radians, right-hand rule about `axis`; 2 pi per
  /// turn) and rising along `axis` by `pitch` per turn.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on a NaN input, a zero axis or angle,
  /// or a start on the axis.
  static Sweep_path helix(const Point_3& axis_point, const Vector_3& axis, const Point_3& start,
                          double pitch, double angle) {
    auto h = helix_impl("helix path", axis_point, axis, start, angle);
    if (!std::isfinite(pitch)) internal::path_error("helix path: the pitch is NaN or infinite");
    h->rise = pitch * std::abs(angle) / (2 * std::acos(-1.0));
    return Sweep_path(h);
  }

  /// The natural cubic spline through `points` (at least 2, consecutive ones distinct) at
  /// chord-length knots, re-parameterized by arc length.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on fewer than 2 points, a NaN point,
  /// or two consecutive points that coincide.
  static Sweep_path spline(const std::vector<Point_3>& points) {
    if (points.size() < 2)
      internal::path_error("spline path: needs at least 2 points, got " + std::to_string(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!internal::finite(points[i])) internal::path_error("spline path: point " + std::to_string(i) + " is NaN or infinite");
    return Sweep_path(std::make_shared<internal::Spline_path>(points, false));
  }

  /// The closed (periodic) cubic spline through `points` (at least 3, consecutive ones
  /// distinct, the last one joined back to the first; a last point equal to the first is
  /// dropped) at chord-length knots, re-parameterized by arc length: it ends where it starts,
  /// with the same tangent and curvature.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on fewer than 3 points, a NaN point,
  /// or two consecutive points (the last and the first among them) that coincide.
  static Sweep_path closed_spline(const std::vector<Point_3>& points) {
    if (points.size() < 3)
      internal::path_error("closed spline path: needs at least 3 points, got " + std::to_string(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!internal::finite(points[i]))
        internal::path_error("closed spline path: point " + std::to_string(i) + " is NaN or infinite");
    // A last point repeating the first is the closure the user wrote out.
    std::vector<Point_3> ring = points;
    if (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    if (ring.size() < 3)
      internal::path_error("closed spline path: needs at least 3 distinct points, got " + std::to_string(ring.size()));
    return Sweep_path(std::make_shared<internal::Spline_path>(ring, true));
  }

  /// Whether the path ends where it starts (within 1e-9 of its length) with the same tangent
  /// (within 1e-6): a closed path, along which a profile sweep is a ring.
  bool closed() const {
    return internal::norm(point(1) - point(0)) <= 1e-9 * length() && internal::norm(tangent(1) - tangent(0)) <= 1e-6;
  }

  /// The pieces joined end to end: each must start where the one before ends, within
  /// `tolerance` times the total length. A tangent jump at a joint is allowed (see joints()).
  /// \throws Sweep_error (`Error_code::invalid_argument`) on no pieces, an empty piece, or a
  /// gap between pieces.
  static Sweep_path composite(const std::vector<Sweep_path>& pieces, double tolerance = 1e-9) {
    if (pieces.empty()) internal::path_error("composite path: no pieces");
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (pieces[i].empty()) internal::path_error("composite path: piece " + std::to_string(i) + " is an empty path");
    auto c = std::make_shared<Composite>();
    c->pieces = pieces;
    c->start.push_back(0);
    for (const auto& p : pieces) c->start.push_back(c->start.back() + p.length());
    const double total = c->start.back();
    for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
      const Point_3 end = pieces[i].point(1), next = pieces[i + 1].point(0);
      if (internal::norm(next - end) > tolerance * total)
        internal::path_error("composite path: piece " + std::to_string(i) + " ends at " + internal::to_string(end) +
                             " but piece " + std::to_string(i + 1) + " starts at " + internal::to_string(next));
    }
    return Sweep_path(c);
  }

private:
  struct Composite : internal::Path_impl {
    std::vector<Sweep_path> pieces;
    std::vector<double> start;  // arc length at the start of each piece, then the total
    std::pair<std::size_t, double> locate(double t) const {
      const double s = t * start.back();
      std::size_t i = std::size_t(std::upper_bound(start.begin(), start.end() - 1, s) - start.begin());
      i = std::min(std::max<std::size_t>(i, 1), pieces.size()) - 1;
      return {i, (s - start[i]) / (start[i + 1] - start[i])};
    }
    Point_3 point(double t) const override {
      const auto [i, u] = locate(t);
      return pieces[i].point(u);
    }
    Vector_3 derivative(double t) const override {
      const auto [i, u] = locate(t);
      return pieces[i].tangent(u) * start.back();
    }
    double length() const override { return start.back(); }
    std::vector<double> joints() const override {
      std::vector<double> j;
      for (std::size_t i = 1; i + 1 < start.size(); ++i) j.push_back(start[i] / start.back());
      return j;
    }
  };

  static std::shared_ptr<internal::Helix_path> helix_impl(const std::string& what, const Point_3& centre,
                                                          const Vector_3& axis, const Point_3& start, double angle) {
    if (!internal::finite(centre) || !internal::finite(start) || !internal::finite(axis) || !std::isfinite(angle))
      internal::path_error(what + ": a NaN or infinite input");
    if (!(internal::norm(axis) > 0)) internal::path_error(what + ": the axis is the zero vector");
    if (angle == 0) internal::path_error(what + ": zero angle, the path has zero length");
    auto h = std::make_shared<internal::Helix_path>();
    h->k = axis / internal::norm(axis);
    const Vector_3 d = start - centre;
    const Vector_3 radial = d - (d * h->k) * h->k;
    h->radius = internal::norm(radial);
    if (!(h->radius > 1e-12 * (internal::norm(d) + 1)))
      internal::path_error(what + ": the start point lies on the axis, the radius is zero");
    h->e1 = radial / h->radius;
    h->e2 = CGAL::cross_product(h->k, h->e1);
    h->base = centre + (d * h->k) * h->k;
    h->angle = angle;
    return h;
  }

  explicit Sweep_path(std::shared_ptr<const internal::Path_impl> impl) : impl_(std::move(impl)) {}
  const internal::Path_impl& impl() const {
    if (!impl_) internal::path_error("the sweep path is empty");
    return *impl_;
  }

  std::shared_ptr<const internal::Path_impl> impl_;
};

} // namespace Sweep_mesher_3

#endif
