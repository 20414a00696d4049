// SPDX-License-Identifier: GPL-3.0-or-later
// Planar profiles of profile sweeps, in the local co-ordinates (p, q) and double precision: an
// outer loop and hole loops, each a closed chain of pieces P(s), s in [0,1] (segments, arcs,
// circles, ellipses, polar curves r(phi), any curve), and the node distribution of each piece.
#ifndef SWEEP_MESHER_3_PATHS_SWEEP_PROFILE_H
#define SWEEP_MESHER_3_PATHS_SWEEP_PROFILE_H

#include <Sweep_mesher_3/paths/Sweep_path.h>
#include <functional>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// How a piece's nodes are spread: equal steps of arc length, or of the piece's parameter s;
/// `as_source` (target pieces of a blend only): at the s of the corresponding source nodes.
enum class Node_spacing { arc_length, parameter, as_source };

/// \ingroup PkgSweepMesher3Surfaces
/// The nodes of one profile piece: how many segments, graded how, spaced by what.
struct Node_distribution {
  std::size_t segments = 0;  ///< 0: from the sweep's element size
  double ratio = 1.0;        ///< each segment `ratio` times the one before it, from s = 0
  Node_spacing spacing = Node_spacing::arc_length;  ///< by arc length or by s

  /// `segments` equal steps of arc length (0: from the sweep's element size).
  static Node_distribution uniform(std::size_t segments = 0) { return {segments, 1.0, Node_spacing::arc_length}; }
  /// Geometric in arc length: ratio > 1 refines towards s = 0, ratio < 1 towards s = 1.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when `ratio` is not a positive finite
  /// number.
  static Node_distribution graded(std::size_t segments, double ratio) {
    if (!(ratio > 0) || !std::isfinite(ratio))
      throw Sweep_error(Error_code::invalid_argument, "graded node distribution: the ratio must be a positive number");
    return {segments, ratio, Node_spacing::arc_length};
  }
  /// `segments` equal steps of the piece's parameter s.
  static Node_distribution by_parameter(std::size_t segments = 0) { return {segments, 1.0, Node_spacing::parameter}; }
  /// For a blend target's piece: the s of the corresponding source nodes.
  static Node_distribution as_source() { return {0, 1.0, Node_spacing::as_source}; }
};

/// \ingroup PkgSweepMesher3Surfaces
/// A piece of a profile loop: a planar curve P(s), s in [0,1], in the profile's (p, q) and in
/// double precision, with its node distribution. Arc length comes from a table of 2048 chords.
class Profile_piece {
public:
  using Point_2 = Path_kernel::Point_2;  ///< a point in (p, q)
  using Curve = std::function<Point_2(double)>;  ///< s -> P(s)

  /// The piece `curve`. `constant_speed`: s is proportional to arc length (segments, circular
  /// arcs), which spares the chord table's inverse.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on an empty function, a NaN point or
  /// zero length.
  explicit Profile_piece(Curve curve, Node_distribution nodes = {}, bool constant_speed = false)
    : nodes(nodes), curve_(std::move(curve)), constant_speed_(constant_speed)
  {
    if (!curve_) throw Sweep_error(Error_code::invalid_argument, "profile piece: empty curve function");
    cumulative_.assign(table_size + 1, 0.0);
    Point_2 previous = curve_(0.0);
    check_finite(previous, 0.0);
    start_ = previous;
    for (std::size_t j = 1; j <= table_size; ++j) {
      const double s = double(j) / double(table_size);
      const Point_2 p = curve_(s);
      check_finite(p, s);
      cumulative_[j] = cumulative_[j - 1] + std::sqrt(CGAL::squared_distance(previous, p));
      previous = p;
    }
    end_ = previous;
    if (!(cumulative_.back() > 0)) throw Sweep_error(Error_code::invalid_argument, "profile piece: zero length");
  }

  /// The segment from `from` to `to`.
  static Profile_piece segment(const Point_2& from, const Point_2& to, Node_distribution nodes = {}) {
    return Profile_piece([from, to](double s) {
      return Point_2((1 - s) * from.x() + s * to.x(), (1 - s) * from.y() + s * to.y());
    }, nodes, true);
  }
  /// The arc of the circle (centre, radius) from angle `from` to angle `to` (radians; to > from
  /// runs counter-clockwise).
  static Profile_piece arc(const Point_2& centre, double radius, double from, double to, Node_distribution nodes = {}) {
    return Profile_piece([=](double s) {
      const double a = from + (to - from) * s;
      return Point_2(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
    }, nodes, true);
  }
  /// The whole circle, a closed piece, counter-clockwise from angle `start` (radians).
  static Profile_piece circle(const Point_2& centre, double radius, Node_distribution nodes = {}, double start = 0) {
    return arc(centre, radius, start, start + two_pi(), nodes);
  }
  /// The whole ellipse, a closed piece, counter-clockwise: semi-axes a along the direction
  /// `rotation` (radians), b across; s proportional to the angle phi of (a cos phi, b sin phi),
  /// from phi = `start`.
  static Profile_piece ellipse(const Point_2& centre, double a, double b, Node_distribution nodes = {},
                               double rotation = 0, double start = 0) {
    const double c = std::cos(rotation), sn = std::sin(rotation);
    return Profile_piece([=](double s) {
      const double phi = start + two_pi() * s, x = a * std::cos(phi), y = b * std::sin(phi);
      return Point_2(centre.x() + c * x - sn * y, centre.y() + sn * x + c * y);
    }, nodes);
  }
  /// The closed polar curve centre + r(phi) (cos phi, sin phi), phi = start + 2 pi s (radians).
  /// \throws Sweep_error (`Error_code::invalid_argument`) on an empty radius function.
  static Profile_piece polar(const Point_2& centre, std::function<double(double)> r, Node_distribution nodes = {},
                             double start = 0) {
    if (!r) throw Sweep_error(Error_code::invalid_argument, "polar profile piece: empty radius function");
    return Profile_piece([=](double s) {
      const double phi = start + two_pi() * s, rho = r(phi);
      return Point_2(centre.x() + rho * std::cos(phi), centre.y() + rho * std::sin(phi));
    }, nodes);
  }

  /// P(s); exactly start() at s = 0 and end() at s = 1, so that joined pieces meet exactly.
  Point_2 operator()(double s) const {
    if (s == 0) return start_;
    if (s == 1) return end_;
    return curve_(s);
  }
  const Point_2& start() const { return start_; }  ///< P(0)
  const Point_2& end() const { return end_; }  ///< P(1)
  double length() const { return cumulative_.back(); }  ///< the arc length (of the chord table)

  /// The same curve run backwards, its grading mirrored.
  Profile_piece reversed() const {
    const Curve c = curve_;
    Node_distribution n = nodes;
    n.ratio = 1.0 / n.ratio;
    Profile_piece r([c](double s) { return c(1 - s); }, n, constant_speed_);
    r.start_ = end_;
    r.end_ = start_;
    return r;
  }

  /// The s of the `segments` + 1 nodes, from 0 to 1, spread as `nodes` says.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on 0 segments or Node_spacing::as_source.
  std::vector<double> node_parameters(std::size_t segments) const {
    if (segments == 0) throw Sweep_error(Error_code::invalid_argument, "profile piece: zero segments");
    if (nodes.spacing == Node_spacing::as_source)
      throw Sweep_error(Error_code::invalid_argument,
                        "profile piece: Node_spacing::as_source is only for the target pieces of a blend");
    std::vector<double> s(segments + 1);
    const double r = nodes.ratio;
    for (std::size_t k = 0; k <= segments; ++k) {
      const double f = r == 1.0 ? double(k) / double(segments)
                                : (std::pow(r, double(k)) - 1) / (std::pow(r, double(segments)) - 1);
      s[k] = (constant_speed_ || nodes.spacing == Node_spacing::parameter) ? f : parameter_at_fraction(f);
    }
    s.front() = 0;
    s.back() = 1;
    return s;
  }

  /// The s at which the arc length from s = 0 is the fraction `f` of the length, f in [0,1]
  /// (exactly 0 at f = 0); the inverse of length_fraction().
  double parameter_at_length_fraction(double f) const {
    return constant_speed_ ? f : parameter_at_fraction(f);
  }
  /// The arc length from s = 0 to `s` as a fraction of the length (the chord table's, linear
  /// within a chord).
  double length_fraction(double s) const {
    if (constant_speed_) return s;
    const double x = std::min(std::max(s, 0.0), 1.0) * double(table_size);
    const std::size_t j = std::min(std::size_t(x), table_size - 1);
    return (cumulative_[j] + (x - double(j)) * (cumulative_[j + 1] - cumulative_[j])) / cumulative_.back();
  }

  Node_distribution nodes;  ///< the piece's node distribution

private:
  friend class Profile_loop;
  static constexpr std::size_t table_size = 2048;
  static double two_pi() { return 2 * std::acos(-1.0); }

  static void check_finite(const Point_2& p, double s) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw Sweep_error(Error_code::invalid_argument,
                        "profile piece: the curve gives a NaN or infinite point at s = " + std::to_string(s));
  }
  // The s at which the arc length from s = 0 is fraction f of the length (chord table).
  double parameter_at_fraction(double f) const {
    const double target = f * cumulative_.back();
    std::size_t j = std::size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) - cumulative_.begin());
    j = std::min(std::max<std::size_t>(j, 1), table_size) - 1;
    const double span = cumulative_[j + 1] - cumulative_[j];
    const double local = span > 0 ? (target - cumulative_[j]) / span : 0.0;
    return (double(j) + local) / double(table_size);
  }

  Curve curve_;
  bool constant_speed_;
  Point_2 start_, end_;
  std::vector<double> cumulative_;  // arc length of the chords up to s = j / table_size
};

/// \ingroup PkgSweepMesher3Surfaces
/// A closed chain of profile pieces: each starts where the one before ends (the last, where the
/// first starts), within `tolerance` times the loop's length; the joints are then made exact.
/// Each piece becomes one linking side of the sweep.
class Profile_loop {
public:
  using Point_2 = Path_kernel::Point_2;  ///< a point in (p, q)

  /// The loop of `pieces`.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on no pieces or a gap between two.
  explicit Profile_loop(std::vector<Profile_piece> pieces, double tolerance = 1e-9) : pieces_(std::move(pieces)) {
    if (pieces_.empty()) throw Sweep_error(Error_code::invalid_argument, "profile loop: no pieces");
    double length = 0;
    for (const auto& p : pieces_) length += p.length();
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      Profile_piece& next = pieces_[(i + 1) % pieces_.size()];
      const double gap = std::sqrt(CGAL::squared_distance(pieces_[i].end_, next.start_));
      if (gap > tolerance * length)
        throw Sweep_error(Error_code::invalid_argument,
                          "profile loop: piece " + std::to_string(i) + " ends at " + to_string(pieces_[i].end_) +
                              " but piece " + std::to_string((i + 1) % pieces_.size()) + " starts at " +
                              to_string(next.start_) + "; the loop is not closed");
      pieces_[i].end_ = next.start_;
    }
  }

  /// One segment per edge, from vertices[i] to vertices[i+1] (the last edge back to the first),
  /// each with the node distribution `nodes`.
  /// \throws Sweep_error (`Error_code::invalid_argument`) on fewer than 3 vertices, a NaN
  /// vertex, or two consecutive vertices that coincide.
  static Profile_loop polygon(const std::vector<Point_2>& vertices, Node_distribution nodes = {}) {
    return polygon(vertices, std::vector<Node_distribution>(vertices.size(), nodes));
  }
  /// One segment per edge as above, edge i with the node distribution `edge_nodes[i]`.
  /// \throws Sweep_error (`Error_code::invalid_argument`) as above, or when `edge_nodes` does
  /// not have one distribution per edge.
  static Profile_loop polygon(const std::vector<Point_2>& vertices, const std::vector<Node_distribution>& edge_nodes) {
    if (vertices.size() < 3)
      throw Sweep_error(Error_code::invalid_argument,
                        "profile polygon: needs at least 3 vertices, got " + std::to_string(vertices.size()));
    if (edge_nodes.size() != vertices.size())
      throw Sweep_error(Error_code::invalid_argument,
                        "profile polygon: " + std::to_string(vertices.size()) + " edges but " +
                            std::to_string(edge_nodes.size()) + " node distributions");
    std::vector<Profile_piece> pieces;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Point_2& a = vertices[i];
      const Point_2& b = vertices[(i + 1) % vertices.size()];
      if (!std::isfinite(a.x()) || !std::isfinite(a.y()))
        throw Sweep_error(Error_code::invalid_argument, "profile polygon: vertex " + std::to_string(i) + " is NaN or infinite");
      if (a == b)
        throw Sweep_error(Error_code::invalid_argument,
                          "profile polygon: vertices " + std::to_string(i) + " and " +
                              std::to_string((i + 1) % vertices.size()) + " coincide");
      pieces.push_back(Profile_piece::segment(a, b, edge_nodes[i]));
    }
    return Profile_loop(std::move(pieces));
  }

  const std::vector<Profile_piece>& pieces() const { return pieces_; }  ///< the pieces, in order
  std::size_t size() const { return pieces_.size(); }  ///< the number of pieces

  /// The loop run backwards from the same first point: pieces in reverse order, each reversed.
  Profile_loop reversed() const {
    std::vector<Profile_piece> r;
    for (std::size_t i = pieces_.size(); i-- > 0;) r.push_back(pieces_[i].reversed());
    return Profile_loop(std::move(r));
  }

  /// Signed area of a fine polygon through the loop (256 points a piece): positive when
  /// counter-clockwise.
  double signed_area() const {
    std::vector<Point_2> ring;
    for (const auto& piece : pieces_)
      for (int k = 0; k < 256; ++k) ring.push_back(piece(k / 256.0));
    double twice = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point_2& a = ring[i];
      const Point_2& b = ring[(i + 1) % ring.size()];
      twice += a.x() * b.y() - b.x() * a.y();
    }
    return twice / 2;
  }

private:
  static std::string to_string(const Point_2& p) {
    return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
  }
  std::vector<Profile_piece> pieces_;
};

/// \ingroup PkgSweepMesher3Surfaces
/// A planar profile: loops[0] the outer loop, then the holes; in either direction (the sweep
/// orients them).
struct Profile {
  std::vector<Profile_loop> loops;  ///< the outer loop, then the holes
  /// No loop.
  Profile() = default;
  /// The profile of `outer` with `holes`.
  explicit Profile(Profile_loop outer, std::vector<Profile_loop> holes = {}) {
    loops.push_back(std::move(outer));
    for (auto& h : holes) loops.push_back(std::move(h));
  }
};

} // namespace Sweep_mesher_3

#endif
