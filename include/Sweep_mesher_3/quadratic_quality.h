// SPDX-License-Identifier: GPL-3.0-or-later
// Quality of quadratic (20- and 27-node) hexahedra: the Jacobian of the element's own map at
// its corners and its 2x2x2 and 3x3x3 Gauss points, scaled as Verdict scales a linear hex's
// (det J over the product of the columns' lengths), its volume, and a Quality_report.
#ifndef SWEEP_MESHER_3_QUADRATIC_QUALITY_H
#define SWEEP_MESHER_3_QUADRATIC_QUALITY_H

#include <Sweep_mesher_3/Quadratic_hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/quality.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Quality
/// The measures of one quadratic hex over its sample points: its 8 corners, its 2x2x2 and its
/// 3x3x3 Gauss points.
struct Quadratic_hex_quality {
  /// min over the samples of det J / (|dx/dr| |dx/ds| |dx/dt|): Verdict's scaled Jacobian when
  /// the hex is linear (its corners and centre), 1 for a cube, <= 0 when inverted at a sample.
  double scaled_jacobian;
  /// min over the samples of det J, J = dx/d(r,s,t) on [-1,1]^3 (a cube of side 2a: a^3).
  double jacobian;
  /// max over the samples of |J|_F |J^-1|_F / 3 (Verdict's condition); +infinity when det J <= 0.
  double condition;
  /// Whether det J <= 0 at a sample.
  bool inverted;
};

namespace internal {

// Gradients of the shape functions at (r, s, t) in [-1,1]^3: serendipity for 20 nodes,
// the tensor product of 1D quadratic Lagrange polynomials on {-1, 0, 1} for 27.
inline void quadratic_hex_gradients(int nodes, double r, double s, double t, double (*gradient)[3]) {
  const double x[3] = {r, s, t};
  for (int i = 0; i < nodes; ++i) {
    const int* a = quadratic_hex_node_position[i];
    if (nodes == 27) {
      double value[3], slope[3];
      for (int d = 0; d < 3; ++d) {
        const double v = x[d];
        if (a[d] == 0) value[d] = 1 - v * v, slope[d] = -2 * v;
        else value[d] = v * (v + a[d]) / 2, slope[d] = v + a[d] / 2.0;
      }
      gradient[i][0] = slope[0] * value[1] * value[2];
      gradient[i][1] = value[0] * slope[1] * value[2];
      gradient[i][2] = value[0] * value[1] * slope[2];
    } else if (a[0] != 0 && a[1] != 0 && a[2] != 0) {
      // N = (1 + a r)(1 + b s)(1 + c t)(a r + b s + c t - 2) / 8
      const double f[3] = {1 + a[0] * r, 1 + a[1] * s, 1 + a[2] * t};
      const double sum = a[0] * r + a[1] * s + a[2] * t - 2;
      for (int d = 0; d < 3; ++d)
        gradient[i][d] = a[d] * f[(d + 1) % 3] * f[(d + 2) % 3] * (sum + f[d]) / 8;
    } else {
      // An edge node, a[z] = 0: N = (1 - x_z^2) (1 + a x)(1 + b y) / 4 over the other two.
      const int z = a[0] == 0 ? 0 : (a[1] == 0 ? 1 : 2);
      double f[3];
      for (int d = 0; d < 3; ++d) f[d] = d == z ? 1 - x[d] * x[d] : 1 + a[d] * x[d];
      for (int d = 0; d < 3; ++d) {
        const double slope = d == z ? -2 * x[d] : a[d];
        gradient[i][d] = slope * f[(d + 1) % 3] * f[(d + 2) % 3] / 4;
      }
    }
  }
}

struct Quadratic_samples {
  std::vector<std::array<double, 3>> points;
  std::vector<double> weights;  // the 3x3x3 Gauss weights; the other samples weigh 0
};

inline const Quadratic_samples& quadratic_hex_sample_points() {
  static const Quadratic_samples samples = [] {
    Quadratic_samples s;
    const double g2 = 1 / std::sqrt(3.0), g3 = std::sqrt(0.6);
    for (double c : {-1.0, 1.0})
      for (double b : {-1.0, 1.0})
        for (double a : {-1.0, 1.0}) {
          s.points.push_back({a, b, c});
          s.points.push_back({a * g2, b * g2, c * g2});
          s.weights.insert(s.weights.end(), {0.0, 0.0});
        }
    const double x[3] = {-g3, 0, g3}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          s.points.push_back({x[i], x[j], x[k]});
          s.weights.push_back(w[i] * w[j] * w[k]);
        }
    return s;
  }();
  return samples;
}

// The Jacobian's columns dx/dr, dx/ds, dx/dt at each sample point, for nodes p (VTK order).
inline void quadratic_hex_jacobians(int nodes, const Vec3* p, std::vector<std::array<Vec3, 3>>& columns) {
  // The gradients at the samples, computed once per node count.
  static const auto table = [](int count) {
    const auto& samples = quadratic_hex_sample_points();
    std::vector<std::array<std::array<double, 3>, 27>> g(samples.points.size());
    for (std::size_t k = 0; k < g.size(); ++k)
      quadratic_hex_gradients(count, samples.points[k][0], samples.points[k][1], samples.points[k][2],
                              reinterpret_cast<double(*)[3]>(g[k].data()));
    return g;
  };
  static const std::vector<std::array<std::array<double, 3>, 27>> g20 = table(20), g27 = table(27);
  const auto& g = nodes == 27 ? g27 : g20;
  columns.resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    std::array<Vec3, 3> c{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}};
    for (int i = 0; i < nodes; ++i)
      for (int d = 0; d < 3; ++d) {
        const double w = g[k][std::size_t(i)][std::size_t(d)];
        c[std::size_t(d)] = {c[d].x + w * p[i].x, c[d].y + w * p[i].y, c[d].z + w * p[i].z};
      }
    columns[k] = c;
  }
}

inline Quadratic_hex_quality quadratic_hex_quality(int nodes, const Vec3* p) {
  thread_local std::vector<std::array<Vec3, 3>> columns;
  quadratic_hex_jacobians(nodes, p, columns);
  Quadratic_hex_quality q{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0, false};
  double nine_c2 = 0;
  for (const auto& c : columns) {
    const double det = dot(c[0], cross(c[1], c[2]));
    const double la2 = dot(c[0], c[0]), lb2 = dot(c[1], c[1]), lc2 = dot(c[2], c[2]);
    const double lengths = std::sqrt(la2 * lb2 * lc2);
    q.scaled_jacobian = std::min(q.scaled_jacobian, lengths > 0 ? det / lengths : 0.0);
    q.jacobian = std::min(q.jacobian, det);
    nine_c2 = std::max(nine_c2, nine_square_condition(c[0], c[1], c[2], det, la2, lb2, lc2));
    q.inverted = q.inverted || !(det > 0);
  }
  q.condition = std::sqrt(nine_c2) / 3;
  return q;
}

template <class Point_3>
void check_quadratic_mesh(const Quadratic_hex_mesh<Point_3>& mesh) {
  if (mesh.nodes_per_hex != 20 && mesh.nodes_per_hex != 27)
    throw Sweep_error(Error_code::invalid_mesh, "quadratic hex mesh: nodes_per_hex is " +
                                                    std::to_string(mesh.nodes_per_hex) + ", expected 20 or 27");
  if (mesh.connectivity.size() % std::size_t(mesh.nodes_per_hex) != 0)
    throw Sweep_error(Error_code::invalid_mesh, "quadratic hex mesh: the connectivity holds " +
                                                    std::to_string(mesh.connectivity.size()) +
                                                    " indices, not a multiple of " +
                                                    std::to_string(mesh.nodes_per_hex));
  for (std::size_t i = 0; i < mesh.connectivity.size(); ++i)
    if (mesh.connectivity[i] >= mesh.points.size())
      throw Sweep_error(Error_code::invalid_mesh,
                        "quadratic hex mesh: hex " + std::to_string(i / std::size_t(mesh.nodes_per_hex)) +
                            " refers to node " + std::to_string(mesh.connectivity[i]) + " but the mesh has " +
                            std::to_string(mesh.points.size()) + " points");
  const std::size_t hexes = mesh.number_of_hexes();
  for (const auto* a : {&mesh.hex_layer, &mesh.hex_volume})
    if (!a->empty() && a->size() != hexes)
      throw Sweep_error(Error_code::invalid_mesh, "quadratic hex mesh: a per-hex array has " +
                                                      std::to_string(a->size()) + " entries for " +
                                                      std::to_string(hexes) + " hexes");
}

template <class Point_3>
std::array<Vec3, 27> quadratic_hex_points(const Quadratic_hex_mesh<Point_3>& mesh, std::size_t h) {
  std::array<Vec3, 27> p;
  const auto* nodes = mesh.hex(h);
  for (int i = 0; i < mesh.nodes_per_hex; ++i) p[std::size_t(i)] = to_vec3(mesh.points[nodes[i]]);
  return p;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Quality
/// The quality of a quadratic hex from its nodes in VTK order (20 or 27 of `p`, as `nodes`
/// says), sampled at its 8 corners and its 2x2x2 and 3x3x3 Gauss points.
template <class Point_3, std::size_t N>
Quadratic_hex_quality quadratic_hex_quality(const std::array<Point_3, N>& p) {
  static_assert(N == 20 || N == 27, "a quadratic hex has 20 or 27 nodes");
  std::array<internal::Vec3, N> v = internal::to_vec3(p);
  return internal::quadratic_hex_quality(int(N), v.data());
}

/// \ingroup PkgSweepMesher3Quality
/// The volume of a quadratic hex (nodes in VTK order), by 3x3x3 Gauss quadrature of det J:
/// exact for its polynomial map.
template <class Point_3, std::size_t N>
double quadratic_hex_volume(const std::array<Point_3, N>& p) {
  static_assert(N == 20 || N == 27, "a quadratic hex has 20 or 27 nodes");
  const std::array<internal::Vec3, N> v = internal::to_vec3(p);
  std::vector<std::array<internal::Vec3, 3>> columns;
  internal::quadratic_hex_jacobians(int(N), v.data(), columns);
  const auto& weights = internal::quadratic_hex_sample_points().weights;
  double volume = 0;
  for (std::size_t k = 0; k < columns.size(); ++k)
    volume += weights[k] * internal::dot(columns[k][0], internal::cross(columns[k][1], columns[k][2]));
  return volume;
}

/// \ingroup PkgSweepMesher3Quality
/// The scaled Jacobian (Quadratic_hex_quality::scaled_jacobian) of every hex, in mesh order.
/// \throws Sweep_error (`Error_code::invalid_mesh`) when a hex refers to a missing node or the
/// mesh's arrays do not fit its hexes.
template <class Point_3>
std::vector<double> quadratic_scaled_jacobians(const Quadratic_hex_mesh<Point_3>& mesh) {
  internal::check_quadratic_mesh(mesh);
  std::vector<double> sj(mesh.number_of_hexes());
  for (std::size_t h = 0; h < sj.size(); ++h)
    sj[h] = internal::quadratic_hex_quality(mesh.nodes_per_hex, internal::quadratic_hex_points(mesh, h).data()).scaled_jacobian;
  return sj;
}

/// \ingroup PkgSweepMesher3Quality
/// The Quality_report of a quadratic hex mesh, its measures those of Quadratic_hex_quality: a
/// hex is inverted when det J <= 0 at one of its samples (in double: the map is not linear, and
/// no exact predicate decides the sign of a polynomial over the cube); the scaled Jacobian, the
/// condition (over non-inverted hexes), per layer, and the worst hexes (centroid: the corners'
/// mean). `worst_count` hexes are listed.
/// \throws Sweep_error as quadratic_scaled_jacobians() does, and (`Error_code::invalid_argument`)
/// on a non-finite node.
template <class Point_3>
Quality_report quadratic_quality_report(const Quadratic_hex_mesh<Point_3>& mesh, std::size_t worst_count = 10) {
  internal::check_quadratic_mesh(mesh);
  Quality_report report;
  report.hexes = mesh.number_of_hexes();
  report.nodes = mesh.points.size();
  std::map<std::int32_t, std::array<double, 3>> layers;  // hexes, min, sum
  std::vector<std::pair<double, std::size_t>> all;
  double sum = 0, max_condition = -1;
  std::size_t below = 0;
  for (std::size_t h = 0; h < report.hexes; ++h) {
    const auto p = internal::quadratic_hex_points(mesh, h);
    for (int i = 0; i < mesh.nodes_per_hex; ++i)
      if (!(std::isfinite(p[i].x) && std::isfinite(p[i].y) && std::isfinite(p[i].z)))
        throw Sweep_error(Error_code::invalid_argument, "quality: hex " + std::to_string(h) + " has a non-finite node");
    const Quadratic_hex_quality q = internal::quadratic_hex_quality(mesh.nodes_per_hex, p.data());
    if (q.inverted) {
      if (report.inverted < Quality_report::max_listed_inverted) report.inverted_hexes.push_back(h);
      ++report.inverted;
    } else {
      max_condition = std::max(max_condition, q.condition);
    }
    sum += q.scaled_jacobian;
    below += q.scaled_jacobian < 0.2 ? 1 : 0;
    all.emplace_back(q.scaled_jacobian, h);
    if (!mesh.hex_layer.empty()) {
      auto [it, fresh] = layers.try_emplace(mesh.hex_layer[h], std::array<double, 3>{0, q.scaled_jacobian, 0});
      it->second[0] += 1;
      it->second[1] = std::min(it->second[1], q.scaled_jacobian);
      it->second[2] += q.scaled_jacobian;
    }
  }
  if (report.hexes > 0) {
    report.min_scaled_jacobian = std::min_element(all.begin(), all.end())->first;
    report.mean_scaled_jacobian = sum / double(report.hexes);
    report.fraction_below_0_2 = double(below) / double(report.hexes);
  }
  if (max_condition >= 0) report.max_condition = max_condition;
  for (const auto& [layer, s] : layers) report.layers.push_back({layer, std::size_t(s[0]), s[1], s[2] / s[0]});
  const std::size_t listed = std::min(worst_count, all.size());
  std::partial_sort(all.begin(), all.begin() + std::ptrdiff_t(listed), all.end());
  for (std::size_t i = 0; i < listed; ++i) {
    const std::size_t h = all[i].second;
    Worst_hex w{h, mesh.hex_layer.empty() ? -1 : mesh.hex_layer[h], mesh.hex_volume.empty() ? 0 : mesh.hex_volume[h],
                {0, 0, 0}, all[i].first};
    for (int k = 0; k < 8; ++k) {
      const internal::Vec3 c = internal::to_vec3(mesh.points[mesh.hex(h)[k]]);
      w.centroid[0] += c.x / 8, w.centroid[1] += c.y / 8, w.centroid[2] += c.z / 8;
    }
    report.worst.push_back(w);
  }
  return report;
}

} // namespace Sweep_mesher_3

#endif
