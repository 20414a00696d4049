// SPDX-License-Identifier: GPL-3.0-or-later
// Element quality after Verdict (doc/quality.md): hexahedron scaled Jacobian,
// Jacobian, condition, skew, taper, edge ratio; quadrilateral scaled Jacobian and aspect ratio;
// exact inversion tests; and a one-pass quality report of a Hex_mesh with JSON and text output.
#ifndef SWEEP_MESHER_3_QUALITY_H
#define SWEEP_MESHER_3_QUALITY_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Quality
/// The Verdict measures of a hexahedron (doc/quality.md gives the formulas), in double.
struct Hex_quality {
  /** @{ */
  /// The minimum over the 8 corners and the centre of alpha_i / (|a| |b| |c|), signed (1 for a
  /// box, negative at an inverted corner); the corner Jacobian min(alpha_0..alpha_7, alpha_8/64);
  /// the worst corner condition number (1 for a cube, +infinity at a corner with alpha <= 0);
  /// the skew (0 for a box); the taper; the longest over the shortest of the 12 edges.
  double scaled_jacobian, jacobian, condition, skew, taper, edge_ratio;
  /** @} */
};

/// \ingroup PkgSweepMesher3Quality
/// The Verdict measures of a quadrilateral, in double, signed against its own centre normal.
struct Quad_quality {
  /** @{ */
  /// The minimum corner scaled Jacobian (0 when the centre normal vanishes), and the aspect
  /// ratio L_max (|L_0| + ... + |L_3|) / (4 A) (+infinity when the area A is not positive).
  double scaled_jacobian, aspect_ratio;
  /** @} */
};

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian statistics of one layer of hexes (between levels k and k + 1).
struct Layer_quality {
  std::int32_t layer;  ///< k
  std::size_t hexes;  ///< the hexes of the layer (of every volume of an assembly)
  /** @{ */
  /// The worst and the mean scaled Jacobian of the layer's hexes.
  double min_scaled_jacobian, mean_scaled_jacobian;
  /** @} */
};

/// \ingroup PkgSweepMesher3Quality
/// One of the worst hexes of a quality report.
struct Worst_hex {
  std::size_t index;  ///< the hex's index in the mesh
  std::int32_t layer;   ///< mesh.hex_layer[index], -1 when the mesh carries no layers
  std::int32_t volume;  ///< mesh.hex_volume[index], 0 when the mesh carries no volumes
  std::array<double, 3> centroid;  ///< the mean of its 8 nodes
  double scaled_jacobian;  ///< its scaled Jacobian
};

/// \ingroup PkgSweepMesher3Quality
/// The quality of the hexes of a Hex_mesh, from quality_report(); to_json() and to_text() write
/// it. Undefined statistics (no hexes, no hex that is not inverted) are NaN; to_json writes null.
struct Quality_report {
  /// The most hexes `inverted_hexes` lists.
  static constexpr std::size_t max_listed_inverted = 1000;

  /** @{ */
  /// The counts of hexes and nodes, and of inverted hexes: those with a corner tetrahedron
  /// that is not positively oriented, decided exactly, or a scaled Jacobian that is not positive.
  std::size_t hexes = 0, nodes = 0, inverted = 0;
  /** @} */
  double min_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();  ///< over all hexes
  double mean_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();  ///< over all hexes
  double max_condition = std::numeric_limits<double>::quiet_NaN();  ///< over non-inverted hexes
  double fraction_below_0_2 = std::numeric_limits<double>::quiet_NaN();  ///< hexes of scaled Jacobian below 0.2
  /// Filled by the caller: sweep() and Assembly_3::mesh() put the meshing time there (seconds,
  /// without the quality report); quality_report() leaves 0.
  double seconds = 0;
  std::vector<Layer_quality> layers;        ///< ascending layer; empty without mesh.hex_layer
  std::vector<Worst_hex> worst;             ///< ascending scaled Jacobian, then index
  std::vector<std::size_t> inverted_hexes;  ///< the first max_listed_inverted, ascending
};

namespace internal {

struct Vec3 {
  double x, y, z;
};
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Corner i: {i, end of a, end of b, end of c}, the edges of the table in quality_metrics.md.
inline constexpr int hex_corners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                          {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
inline constexpr int hex_edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                         {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

template <class Point_3>
Vec3 to_vec3(const Point_3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

template <class Point_3, std::size_t N>
std::array<Vec3, N> to_vec3(const std::array<Point_3, N>& p) {
  std::array<Vec3, N> v;
  for (std::size_t i = 0; i < N; ++i) v[i] = to_vec3(p[i]);
  return v;
}

// The principal axes X1, X2, X3 of the trilinear map (centre of the hex).
inline std::array<Vec3, 3> hex_axes(const Vec3* p) {
  return {(p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]),
          (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]),
          (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3])};
}

// The corner measures are compared through their squares, which saves a square root per
// corner in hot loops. signed_square_jacobian is (alpha / (|a||b||c|))^2 with alpha's sign; a
// corner with a collapsed edge is degenerate (0), where Verdict would report the best value.
inline double signed_square_jacobian(double alpha, double la2, double lb2, double lc2) {
  const double d = la2 * lb2 * lc2;
  return d > 0 ? alpha * std::abs(alpha) / d : 0.0;
}
inline double from_signed_square(double s) { return std::copysign(std::sqrt(std::abs(s)), s); }

// 9 condition^2 of a corner: +infinity unless alpha > 0.
inline double nine_square_condition(const Vec3& a, const Vec3& b, const Vec3& c, double alpha,
                                    double la2, double lb2, double lc2) {
  if (!(alpha > 0)) return std::numeric_limits<double>::infinity();
  const Vec3 ab = cross(a, b), bc = cross(b, c), ca = cross(c, a);
  return (la2 + lb2 + lc2) * (dot(ab, ab) + dot(bc, bc) + dot(ca, ca)) / (alpha * alpha);
}

inline double centre_square_jacobian(const Vec3* p) {
  const std::array<Vec3, 3> X = hex_axes(p);
  return signed_square_jacobian(dot(X[0], cross(X[1], X[2])), dot(X[0], X[0]), dot(X[1], X[1]),
                                dot(X[2], X[2]));
}

inline double hex_scaled_jacobian(const Vec3* p) {
  double s = centre_square_jacobian(p);
  for (const auto& k : hex_corners) {
    const Vec3 a = p[k[1]] - p[k[0]], b = p[k[2]] - p[k[0]], c = p[k[3]] - p[k[0]];
    s = std::min(s, signed_square_jacobian(dot(a, cross(b, c)), dot(a, a), dot(b, b), dot(c, c)));
  }
  return from_signed_square(s);
}

// Whether the sign of alpha, computed in double from points within r_i (per coordinate) of
// the exact ones, is the sign of the exact alpha. Edge errors move a.(b x c) by at most what
// Hadamard's inequality gives; 4e-15 |a||b||c| covers the rounding of the triple product
// (about 8e-16 |a||b||c|); the last term keeps underflow on the safe side.
inline bool sign_certified(double alpha, double la2, double lb2, double lc2, double r0,
                           double ra, double rb, double rc) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2, tiny = 1e-290;
  if (r0 == 0 && ra == 0 && rb == 0 && rc == 0)  // double points: the bound is 5.1e-15 |a||b||c|
    return alpha * alpha > 1.44e-28 * (la2 * lb2 * lc2) && std::abs(alpha) > 2 * tiny;
  const double la = std::sqrt(la2), lb = std::sqrt(lb2), lc = std::sqrt(lc2);
  const double ea = 1.75 * (r0 + ra) + 3 * u * la;
  const double eb = 1.75 * (r0 + rb) + 3 * u * lb;
  const double ec = 1.75 * (r0 + rc) + 3 * u * lc;
  const double bound = 1.01 * (ea * (lb + eb) * (lc + ec) + la * eb * (lc + ec) + la * lb * ec) +
                       4e-15 * la * lb * lc + tiny;
  return std::abs(alpha) > bound;
}

// What the report needs of one hex, in one sweep over its corners. `radius[i]` bounds the
// distance from p[i] to the exact point per coordinate (0 when the points are doubles); a
// corner whose sign of alpha cannot be certified is flagged for an exact predicate.
struct Hex_scan {
  double scaled_jacobian, condition;
  unsigned negative, uncertain;  // bit i: corner i certainly negative / sign not certified
};

inline Hex_scan scan_hex(const Vec3* p, const double* radius) {
  double s = centre_square_jacobian(p), nine_c2 = 0;
  unsigned negative = 0, uncertain = 0;
  for (int i = 0; i < 8; ++i) {
    const int* k = hex_corners[i];
    const Vec3 a = p[k[1]] - p[k[0]], b = p[k[2]] - p[k[0]], c = p[k[3]] - p[k[0]];
    const double alpha = dot(a, cross(b, c));
    const double la2 = dot(a, a), lb2 = dot(b, b), lc2 = dot(c, c);
    s = std::min(s, signed_square_jacobian(alpha, la2, lb2, lc2));
    nine_c2 = std::max(nine_c2, nine_square_condition(a, b, c, alpha, la2, lb2, lc2));
    if (!sign_certified(alpha, la2, lb2, lc2, radius[k[0]], radius[k[1]], radius[k[2]],
                        radius[k[3]]))
      uncertain |= 1u << i;
    else if (alpha < 0)
      negative |= 1u << i;
  }
  return {from_signed_square(s), std::sqrt(nine_c2) / 3, negative, uncertain};
}

// The double point nearest `p` that quality and orientation filters use, the midpoint of
// to_interval, and how far per coordinate it may lie from the exact point: the interval's width.
template <class Point_3>
Vec3 double_point(const Point_3& p, double& radius) {
  const std::pair<double, double> I[3] = {CGAL::to_interval(p.x()), CGAL::to_interval(p.y()), CGAL::to_interval(p.z())};
  double c[3];
  radius = 0;
  for (int j = 0; j < 3; ++j) {
    c[j] = 0.5 * I[j].first + 0.5 * I[j].second;
    radius = std::max(radius, (I[j].second - I[j].first) * (1 + 1e-7));
  }
  return {c[0], c[1], c[2]};
}

// Double coordinates of the points, checked finite, and how far each may lie from the exact
// point. Double points are read in place; others are converted once (double_point).
template <class Point_3>
class Point_coordinates {
public:
  static constexpr bool in_place =
      std::is_same<std::decay_t<decltype(std::declval<const Point_3&>().x())>, double>::value;

  explicit Point_coordinates(const Bulk_vector<Point_3>& points) : points_(points) {
    if constexpr (!in_place) {
      xyz_.resize(points.size());
      radius_.resize(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) xyz_[i] = double_point(points[i], radius_[i]);
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3 v = (*this)[i];
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw Sweep_error(Error_code::invalid_argument,
                          "quality: point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }

  Vec3 operator[](std::size_t i) const {
    if constexpr (in_place)
      return {points_[i].x(), points_[i].y(), points_[i].z()};
    else
      return xyz_[i];
  }
  double radius(std::size_t i) const {
    if constexpr (in_place)
      return 0.0;
    else
      return radius_[i];
  }

private:
  const Bulk_vector<Point_3>& points_;
  std::vector<Vec3> xyz_;
  std::vector<double> radius_;
};

// The quality report's sums, a hex at a time in index order: quality_report() feeds it a
// mesh, a streamed sweep its hexes as it makes them. The same hexes in the same order give
// the same report, bit for bit.
template <class Kernel>
class Quality_accumulator {
public:
  Quality_accumulator(const Kernel& traits, std::size_t worst_count)
    : orientation_(traits.orientation_3_object()), worst_count_(worst_count) {
    worst_.reserve(worst_count + 1);
  }

  // Hex h of corners p (within r[i] of the exact points *exact[i]), of layer *layer (none:
  // nullptr) and volume `volume`; returns its scaled Jacobian.
  double add(std::size_t h, const Vec3* p, const double* r, const typename Kernel::Point_3* const* exact,
           const std::int32_t* layer, std::int32_t volume) {
    const Hex_scan s = scan_hex(p, r);
    // One rule with VTK's sign: a scaled Jacobian (centre included) that is not positive is an
    // inverted hex too, even when every corner tetrahedron is positive.
    bool inverted = s.negative != 0 || !(s.scaled_jacobian > 0);
    for (int i = 0; i < 8 && !inverted; ++i) {
      if (!(s.uncertain & (1u << i))) continue;
      const int* k = hex_corners[i];
      inverted = orientation_(*exact[k[0]], *exact[k[1]], *exact[k[2]], *exact[k[3]]) != CGAL::POSITIVE;
    }
    ++hexes_;
    if (inverted) {
      if (report_.inverted < Quality_report::max_listed_inverted) report_.inverted_hexes.push_back(h);
      ++report_.inverted;
    } else {
      max_condition_ = std::max(max_condition_, s.condition);
    }
    const double sj = s.scaled_jacobian;
    min_sj_ = std::min(min_sj_, sj);
    sum_sj_ += sj;
    if (sj < 0.2) ++below_;
    if (layer != nullptr) {
      if (current_layer_ == nullptr || *layer != current_layer_id_) {
        current_layer_id_ = *layer;
        current_layer_ = &layers_[current_layer_id_];
      }
      ++current_layer_->hexes;
      current_layer_->min = std::min(current_layer_->min, sj);
      current_layer_->sum += sj;
    }
    if (worst_count_ > 0 && (worst_.size() < worst_count_ || std::make_pair(sj, h) < worst_.front().first)) {
      Worst_hex w{h, layer != nullptr ? *layer : -1, volume, {0, 0, 0}, sj};
      for (int i = 0; i < 8; ++i) {
        w.centroid[0] += p[i].x / 8;
        w.centroid[1] += p[i].y / 8;
        w.centroid[2] += p[i].z / 8;
      }
      worst_.emplace_back(std::make_pair(sj, h), w);
      std::push_heap(worst_.begin(), worst_.end(), by_key);
      if (worst_.size() > worst_count_) {
        std::pop_heap(worst_.begin(), worst_.end(), by_key);
        worst_.pop_back();
      }
    }
    return sj;
  }

  // The report of the hexes added, in a mesh of `nodes` nodes.
  Quality_report report(std::size_t nodes) {
    Quality_report report = report_;
    report.hexes = hexes_;
    report.nodes = nodes;
    if (hexes_ > 0) {
      report.min_scaled_jacobian = min_sj_;
      report.mean_scaled_jacobian = sum_sj_ / double(hexes_);
      report.fraction_below_0_2 = double(below_) / double(hexes_);
    }
    if (max_condition_ >= 0) report.max_condition = max_condition_;
    for (const auto& [layer, sum] : layers_)
      report.layers.push_back({layer, sum.hexes, sum.min, sum.sum / double(sum.hexes)});
    auto worst = worst_;
    std::sort_heap(worst.begin(), worst.end(), by_key);
    for (const auto& entry : worst) report.worst.push_back(entry.second);
    return report;
  }

private:
  struct Layer_sum {
    std::size_t hexes = 0;
    double min = std::numeric_limits<double>::infinity(), sum = 0;
  };
  using Worst_entry = std::pair<std::pair<double, std::size_t>, Worst_hex>;  // max-heap of the lowest
  static bool by_key(const Worst_entry& a, const Worst_entry& b) { return a.first < b.first; }

  typename Kernel::Orientation_3 orientation_;
  std::size_t worst_count_;
  Quality_report report_;
  std::size_t hexes_ = 0, below_ = 0;
  double min_sj_ = std::numeric_limits<double>::infinity(), sum_sj_ = 0, max_condition_ = -1;
  std::map<std::int32_t, Layer_sum> layers_;
  Layer_sum* current_layer_ = nullptr;  // hexes come layer by layer: skip most map look-ups
  std::int32_t current_layer_id_ = 0;
  std::vector<Worst_entry> worst_;
};

template <class Point_3>
void check_hex_nodes(const Hex_mesh<Point_3>& mesh, std::size_t h) {
  for (auto v : mesh.hexes[h])
    if (v >= mesh.points.size())
      throw Sweep_error(Error_code::invalid_mesh,
                        "quality: hex " + std::to_string(h) + " refers to node " +
                            std::to_string(v) + " but the mesh has " +
                            std::to_string(mesh.points.size()) + " points");
}

template <class Point_3>
void check_hex_arrays(const Hex_mesh<Point_3>& mesh) {
  const auto check = [&](std::size_t n, const char* name) {
    if (n != 0 && n != mesh.hexes.size())
      throw Sweep_error(Error_code::invalid_mesh,
                        std::string("quality: mesh.") + name + " has " + std::to_string(n) +
                            " entries for " + std::to_string(mesh.hexes.size()) + " hexes");
  };
  check(mesh.hex_layer.size(), "hex_layer");
  check(mesh.hex_volume.size(), "hex_volume");
}

// Shortest text that reads back as the same double; null when not finite (JSON has no inf).
inline std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  for (int digits : {15, 16, 17}) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  return buffer;
}

inline std::string text_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Quality
/// The Verdict measures of the hex `points` in VTK order, in double (the points converted with
/// `CGAL::to_double`). Condition is +infinity when a corner has alpha <= 0 (Verdict returns
/// DBL_MAX); the edge ratio takes all 12 edges (Verdict 1.4.5 six).
template <class Point_3>
Hex_quality hex_quality(const std::array<Point_3, 8>& points) {
  using namespace internal;
  const std::array<Vec3, 8> p = to_vec3(points);
  const std::array<Vec3, 3> X = hex_axes(p.data());
  const double alpha8 = dot(X[0], cross(X[1], X[2]));

  Hex_quality q{};
  q.scaled_jacobian = internal::hex_scaled_jacobian(p.data());
  q.jacobian = alpha8 / 64;
  double nine_c2 = 0;
  for (const auto& k : hex_corners) {
    const Vec3 a = p[k[1]] - p[k[0]], b = p[k[2]] - p[k[0]], c = p[k[3]] - p[k[0]];
    const double alpha = dot(a, cross(b, c));
    q.jacobian = std::min(q.jacobian, alpha);
    nine_c2 = std::max(nine_c2,
                       nine_square_condition(a, b, c, alpha, dot(a, a), dot(b, b), dot(c, c)));
  }
  q.condition = std::sqrt(nine_c2) / 3;

  const double l1 = norm(X[0]), l2 = norm(X[1]), l3 = norm(X[2]);
  const auto cosine = [](const Vec3& u, double lu, const Vec3& v, double lv) {
    return (lu > 0 && lv > 0) ? std::abs(dot(u, v)) / (lu * lv) : 0.0;
  };
  q.skew = std::max({cosine(X[0], l1, X[1], l2), cosine(X[0], l1, X[2], l3),
                     cosine(X[1], l2, X[2], l3)});

  const Vec3 X12 = (p[0] - p[1]) + (p[2] - p[3]) + (p[4] - p[5]) + (p[6] - p[7]);
  const Vec3 X13 = (p[0] - p[1]) + (p[3] - p[2]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 X23 = (p[0] - p[2]) + (p[1] - p[3]) + (p[6] - p[4]) + (p[7] - p[5]);
  const auto ratio = [](double num, double den) {
    return den > 0 ? num / den : std::numeric_limits<double>::infinity();
  };
  q.taper = std::max({ratio(norm(X12), std::min(l1, l2)), ratio(norm(X13), std::min(l1, l3)),
                      ratio(norm(X23), std::min(l2, l3))});

  double shortest = std::numeric_limits<double>::infinity(), longest = 0;
  for (const auto& e : hex_edges) {
    const Vec3 d = p[e[1]] - p[e[0]];
    shortest = std::min(shortest, dot(d, d));
    longest = std::max(longest, dot(d, d));
  }
  q.edge_ratio = ratio(std::sqrt(longest), std::sqrt(shortest));
  return q;
}

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian of the hex `points` (VTK order) alone, for hot loops: as in hex_quality().
template <class Point_3>
double hex_scaled_jacobian(const std::array<Point_3, 8>& points) {
  const std::array<internal::Vec3, 8> p = internal::to_vec3(points);
  return internal::hex_scaled_jacobian(p.data());
}

/// \ingroup PkgSweepMesher3Quality
/// The Verdict measures of the quad `points`, signed against the quad's own centre normal (so a
/// planar quad listed clockwise still gives +1). A quad whose centre normal vanishes gets scaled
/// Jacobian 0 and aspect ratio +infinity.
template <class Point_3>
Quad_quality quad_quality(const std::array<Point_3, 4>& points) {
  using namespace internal;
  const std::array<Vec3, 4> p = to_vec3(points);
  const Vec3 L[4] = {p[1] - p[0], p[2] - p[1], p[3] - p[2], p[0] - p[3]};
  const Vec3 n = cross((p[1] - p[0]) + (p[2] - p[3]), (p[2] - p[1]) + (p[3] - p[0]));
  const double ln = norm(n);
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if (!(ln > 0)) return {0.0, infinity};

  double length[4], sj = infinity, area = 0;
  for (int k = 0; k < 4; ++k) length[k] = norm(L[k]);
  for (int k = 0; k < 4; ++k) {
    const int prev = (k + 3) % 4;
    const double alpha = dot(n, cross(L[prev], L[k])) / ln;
    area += alpha / 4;
    const double d = length[k] * length[prev];
    sj = std::min(sj, d > 0 ? alpha / d : 0.0);
  }
  const double perimeter = length[0] + length[1] + length[2] + length[3];
  const double longest = std::max({length[0], length[1], length[2], length[3]});
  return {sj, area > 0 ? longest * perimeter / (4 * area) : infinity};
}

/// \ingroup PkgSweepMesher3Quality
/// True unless all eight corner tetrahedra of the hex `p` (VTK order) are positively oriented by
/// `Kernel().orientation_3_object()` (exact with exact predicates, Epick and Epeck alike) and its
/// scaled Jacobian in double is positive: the package's one rule for inverted and degenerate
/// hexes, which counts every hex VTK's scaled Jacobian finds not positive (doc/quality.md).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
bool is_inverted(const std::array<typename Kernel::Point_3, 8>& p) {
  const auto orientation = Kernel().orientation_3_object();
  for (const auto& k : internal::hex_corners)
    if (orientation(p[k[0]], p[k[1]], p[k[2]], p[k[3]]) != CGAL::POSITIVE) return true;
  return !(hex_scaled_jacobian(p) > 0);
}

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian of every hex of `mesh`, in mesh order: the "scaled_jacobian" cell data
/// the tool writes.
/// \throws Sweep_error on a hex that refers to a missing node or a non-finite point.
template <class Point_3>
std::vector<double> scaled_jacobians(const Hex_mesh<Point_3>& mesh) {
  const internal::Point_coordinates<Point_3> xyz(mesh.points);
  std::vector<double> sj(mesh.hexes.size());
  internal::Vec3 p[8];
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    internal::check_hex_nodes(mesh, h);
    for (int i = 0; i < 8; ++i) p[i] = xyz[mesh.hexes[h][i]];
    sj[h] = internal::hex_scaled_jacobian(p);
  }
  return sj;
}

/// \ingroup PkgSweepMesher3Quality
/// The quality of the hexes of `mesh` in one pass (the Verdict measures of doc/quality.md):
/// counts, inverted hexes, scaled Jacobian statistics, the worst condition, per layer and the
/// worst hexes. A hex is inverted when a corner's orientation is not positive (a double filter
/// settles most corners and the kernel's exact orientation predicate decides the rest) or its
/// scaled Jacobian is not positive: a hex VTK finds inverted is counted inverted. The
/// boundary test is its own call, check_boundary (boundary_check.h).
///
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{worst_count}
///     \cgalParamDescription{how many of the worst hexes the report lists}
///     \cgalParamType{an integer}
///     \cgalParamDefault{`10`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits object, whose `Orientation_3` decides inversion}
///     \cgalParamType{`Kernel`, a model of `SweepTraits_3`}
///     \cgalParamDefault{`Kernel()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \tparam Kernel a model of `SweepTraits_3`
/// \throws Sweep_error on a hex that refers to a missing node, a non-finite point, or
/// `hex_layer` or `hex_volume` arrays whose size is neither 0 nor the number of hexes.
template <class Kernel, class NamedParameters = No_parameters>
Quality_report quality_report(const Hex_mesh<typename Kernel::Point_3>& mesh, const NamedParameters& np = {}) {
  if constexpr (!check_sweep_traits_3<Kernel>()) return {};
  else {
  const std::size_t worst_count = internal::get_parameter<internal_np::worst_count_t>(np, std::size_t(10));
  internal::check_hex_arrays(mesh);
  const internal::Point_coordinates<typename Kernel::Point_3> xyz(mesh.points);
  internal::Quality_accumulator<Kernel> sum(internal::get_parameter<internal_np::geom_traits_t>(np, Kernel()),
                                            worst_count);
  internal::Vec3 p[8];
  double r[8];
  const typename Kernel::Point_3* exact[8];
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const auto& hex = mesh.hexes[h];
    internal::check_hex_nodes(mesh, h);
    for (int i = 0; i < 8; ++i) {
      p[i] = xyz[hex[i]];
      r[i] = xyz.radius(hex[i]);
      exact[i] = &mesh.points[hex[i]];
    }
    sum.add(h, p, r, exact, mesh.hex_layer.empty() ? nullptr : &mesh.hex_layer[h],
            mesh.hex_volume.empty() ? 0 : mesh.hex_volume[h]);
  }
  return sum.report(mesh.points.size());
  }
}

/// \ingroup PkgSweepMesher3Quality
/// The report as a JSON object (the fields of Quality_report; numbers as the shortest text
/// that reads back as the same double, NaN as null).
inline std::string to_json(const Quality_report& r) {
  using internal::json_number;
  std::ostringstream o;
  o << "{\n  \"hexes\": " << r.hexes << ",\n  \"nodes\": " << r.nodes
    << ",\n  \"inverted\": " << r.inverted
    << ",\n  \"min_scaled_jacobian\": " << json_number(r.min_scaled_jacobian)
    << ",\n  \"mean_scaled_jacobian\": " << json_number(r.mean_scaled_jacobian)
    << ",\n  \"max_condition\": " << json_number(r.max_condition)
    << ",\n  \"fraction_below_0_2\": " << json_number(r.fraction_below_0_2)
    << ",\n  \"seconds\": " << json_number(r.seconds) << ",\n  \"layers\": [";
  for (std::size_t i = 0; i < r.layers.size(); ++i) {
    const Layer_quality& l = r.layers[i];
    o << (i ? ",\n    " : "\n    ") << "{\"layer\": " << l.layer << ", \"hexes\": " << l.hexes
      << ", \"min_scaled_jacobian\": " << json_number(l.min_scaled_jacobian)
      << ", \"mean_scaled_jacobian\": " << json_number(l.mean_scaled_jacobian) << "}";
  }
  o << (r.layers.empty() ? "" : "\n  ") << "],\n  \"worst\": [";
  for (std::size_t i = 0; i < r.worst.size(); ++i) {
    const Worst_hex& w = r.worst[i];
    o << (i ? ",\n    " : "\n    ") << "{\"index\": " << w.index << ", \"layer\": " << w.layer
      << ", \"volume\": " << w.volume << ", \"centroid\": [" << json_number(w.centroid[0])
      << ", " << json_number(w.centroid[1]) << ", " << json_number(w.centroid[2])
      << "], \"scaled_jacobian\": " << json_number(w.scaled_jacobian) << "}";
  }
  o << (r.worst.empty() ? "" : "\n  ") << "],\n  \"inverted_hexes\": [";
  for (std::size_t i = 0; i < r.inverted_hexes.size(); ++i)
    o << (i ? ", " : "") << r.inverted_hexes[i];
  o << "]\n}\n";
  return o.str();
}

/// \ingroup PkgSweepMesher3Quality
/// The report as the few lines the tool prints: counts, the first inverted hexes, the scaled
/// Jacobian statistics, the worst condition, the worst hex and the time.
inline std::string to_text(const Quality_report& r) {
  using internal::text_number;
  std::ostringstream o;
  o << r.hexes << " hexahedra, " << r.nodes << " nodes, " << r.inverted << " inverted";
  if (!r.inverted_hexes.empty()) {
    o << " (";
    for (std::size_t i = 0; i < r.inverted_hexes.size() && i < 5; ++i)
      o << (i ? ", " : "") << "#" << r.inverted_hexes[i];
    o << (r.inverted > 5 ? ", ...)" : ")");
  }
  o << "\nscaled Jacobian: min " << text_number(r.min_scaled_jacobian) << ", mean "
    << text_number(r.mean_scaled_jacobian) << ", " << text_number(100 * r.fraction_below_0_2)
    << "% below 0.2\nmax condition (non-inverted hexes): " << text_number(r.max_condition) << "\n";
  if (!r.worst.empty()) {
    const Worst_hex& w = r.worst.front();
    o << "worst hex #" << w.index << " (layer " << w.layer << ", volume " << w.volume
      << "): scaled Jacobian " << text_number(w.scaled_jacobian) << " at ("
      << text_number(w.centroid[0]) << ", " << text_number(w.centroid[1]) << ", "
      << text_number(w.centroid[2]) << ")\n";
  }
  o << "computed in " << text_number(r.seconds) << " s\n";
  return o.str();
}

} // namespace Sweep_mesher_3

#endif
