// SPDX-License-Identifier: GPL-3.0-or-later
// The least-squares affine maps of the paper. In 2D, between the (u,v) loops of the caps,
// eq. (4)-(14). In 3D, between the boundary loops of two levels in Knupp's shifted
// co-ordinates, eq. (17)-(24), with a well-posed fit for loops that make (23) singular.
#ifndef SWEEP_MESHER_3_LEAST_SQUARES_AFFINE_MAP_H
#define SWEEP_MESHER_3_LEAST_SQUARES_AFFINE_MAP_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/squared_distance_3.h>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Steps
/// An affine map of the plane, x -> A (x - from) + to: the form of psi0 in eq. (14), with `from`
/// and `to` the centroids of the source and target loops.
template <class Kernel>
struct Affine_map_2 {
  using FT = typename Kernel::FT;  ///< the number type
  using Point_2 = typename Kernel::Point_2;  ///< a point in (u,v)
  std::array<std::array<FT, 2>, 2> A;  ///< the linear part, A[row][column]
  /** @{ */
  /// The point mapped to `to`, and its image.
  Point_2 from, to;
  /** @} */

  /// A (p - from) + to, exact for an exact FT.
  Point_2 operator()(const Point_2& p) const {
    const FT x = p.x() - from.x(), y = p.y() - from.y();
    return Point_2(A[0][0] * x + A[0][1] * y + to.x(), A[1][0] * x + A[1][1] * y + to.y());
  }
};

/// \ingroup PkgSweepMesher3Steps
/// An affine map of space, x -> A (x - from) + to: the form of the level maps of eq. (24) and
/// (25). With Knupp's fit `from` is 2 x_0^c - x_k^c and `to` x_0^c (the shifted co-ordinates of
/// eq. (18)); with the centred fits, the two loops' centroids.
template <class Kernel>
struct Affine_map_3 {
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  std::array<std::array<FT, 3>, 3> A;  ///< the linear part, A[row][column]
  /** @{ */
  /// The point mapped to `to`, and its image.
  Point_3 from, to;
  /** @} */

  /// A (p - from) + to, exact for an exact FT.
  Point_3 operator()(const Point_3& p) const {
    const FT x = p.x() - from.x(), y = p.y() - from.y(), z = p.z() - from.z();
    return Point_3(A[0][0] * x + A[0][1] * y + A[0][2] * z + to.x(),
                   A[1][0] * x + A[1][1] * y + A[1][2] * z + to.y(),
                   A[2][0] * x + A[2][1] * y + A[2][2] * z + to.z());
  }
};

/// \ingroup PkgSweepMesher3Steps
/// The centroid of `points`, 2D or 3D kernel points, in their kernel's FT (the u^c and x^c of
/// eq. (6) and (18)); exact for an exact FT.
template <class Point>
Point centroid_of(const std::vector<Point>& points) {
  using FT = typename CGAL::Kernel_traits<Point>::Kernel::FT;
  FT n(static_cast<int>(points.size()));
  if constexpr (Point::Ambient_dimension::value == 2) {
    FT x(0), y(0);
    for (const auto& p : points) { x = x + p.x(); y = y + p.y(); }
    return Point(x / n, y / n);
  } else {
    FT x(0), y(0), z(0);
    for (const auto& p : points) { x = x + p.x(); y = y + p.y(); z = z + p.z(); }
    return Point(x / n, y / n, z / n);
  }
}

/// \ingroup PkgSweepMesher3Steps
/// Eq. (5)-(14): psi0, the affine map that fits source[i] -> target[i] best in the
/// least-squares sense, A^0 (u - u_S^c) + u_T^c. N of (13) in the basis (11) is built and solved
/// as it stands, by Gaussian elimination over FT: exact for an exact FT.
/// \throws Sweep_error `Error_code::loop_mismatch` when the point counts differ,
/// `Error_code::degenerate_loops` when there are fewer than 3 points or N is singular (all
/// source points lie on one line).
template <class Kernel>
Affine_map_2<Kernel> fit_affine_map_2(const std::vector<typename Kernel::Point_2>& source,
                                      const std::vector<typename Kernel::Point_2>& target)
{
  using FT = typename Kernel::FT;
  if (source.size() != target.size())
    throw Sweep_error(Error_code::loop_mismatch,
                      "least-squares map: " + std::to_string(source.size()) + " source points but " +
                          std::to_string(target.size()) + " target points");
  if (source.size() < 3)
    throw Sweep_error(Error_code::degenerate_loops,
                      "least-squares map: at least 3 boundary points are needed");
  Affine_map_2<Kernel> map;
  map.from = centroid_of(source);
  map.to = centroid_of(target);

  // h_1..h_4 of (11) evaluated at a centred source point (x, y): rows of the 2x4 matrix H(x,y)
  // with H lambda = A u. Then N = sum H^T H and d = sum H^T u_T-bar.
  internal::Dense_matrix<FT, 4> N;
  internal::Dense_vector<FT, 4> d;
  for (auto& row : N) row.fill(FT(0));
  d.fill(FT(0));
  for (std::size_t k = 0; k < source.size(); ++k) {
    const FT x = source[k].x() - map.from.x(), y = source[k].y() - map.from.y();
    const FT tx = target[k].x() - map.to.x(), ty = target[k].y() - map.to.y();
    const FT xx = x * x, xy = x * y, yy = y * y;
    N[0][0] = N[0][0] + xx; N[0][1] = N[0][1] + xy; N[1][1] = N[1][1] + yy;
    N[2][2] = N[2][2] + xx; N[2][3] = N[2][3] + xy; N[3][3] = N[3][3] + yy;
    d[0] = d[0] + x * tx; d[1] = d[1] + y * tx; d[2] = d[2] + x * ty; d[3] = d[3] + y * ty;
  }
  N[1][0] = N[0][1];
  N[3][2] = N[2][3];
  const auto lambda = internal::solve_dense<FT, 4>(N, d);
  if (!lambda)
    throw Sweep_error(Error_code::degenerate_loops,
                      "least-squares map: the normal equations (13) are singular because all " +
                          std::to_string(source.size()) +
                          " source loop points lie on one line in (u,v)");
  map.A = {{{(*lambda)[0], (*lambda)[1]}, {(*lambda)[2], (*lambda)[3]}}};
  return map;
}


/// \ingroup PkgSweepMesher3Steps
/// What fit_affine_map_3() returns: the map and whether it fell back to the normal-constrained
/// fit.
template <class Kernel>
struct Affine_fit_3_result {
  Affine_map_3<Kernel> map;  ///< the fitted map
  bool used_normal_constrained_fit = false;  ///< true when the chosen fit's system was (nearly) singular
};

namespace internal {

// Newell's normal of each loop, summed: the area vector of the loops (holes run opposite to
// the outer loop, so theirs subtracts).
template <class Kernel>
std::array<double, 3> area_vector(const std::vector<typename Kernel::Point_3>& points,
                                  const std::vector<std::size_t>& loop_sizes)
{
  std::array<double, 3> n{0, 0, 0};
  std::size_t begin = 0;
  for (std::size_t size : loop_sizes) {
    for (std::size_t i = 0; i < size; ++i) {
      const auto& p = points[begin + i];
      const auto& q = points[begin + (i + 1) % size];
      const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y()), pz = CGAL::to_double(p.z());
      const double qx = CGAL::to_double(q.x()), qy = CGAL::to_double(q.y()), qz = CGAL::to_double(q.z());
      n[0] += (py - qy) * (pz + qz);
      n[1] += (pz - qz) * (px + qx);
      n[2] += (px - qx) * (py + qy);
    }
    begin += size;
  }
  return n;
}

// The centred fit x -> B (x - c0) + ck with the extra condition B nu0 = nuk, where nu is the
// unit area vector scaled to the loops' RMS radius, weighted like all m points together. For
// planar loops this fixes what the points leave free (the normal direction) and nothing else.
template <class Kernel>
Affine_map_3<Kernel> normal_constrained_fit(const std::vector<typename Kernel::Point_3>& from,
                                            const std::vector<typename Kernel::Point_3>& to,
                                            const std::vector<std::size_t>& loop_sizes)
{
  using FT = typename Kernel::FT;
  Affine_map_3<Kernel> map;
  map.from = centroid_of(from);
  map.to = centroid_of(to);
  const auto scaled_normal = [&](const std::vector<typename Kernel::Point_3>& pts,
                                 const typename Kernel::Point_3& c) {
    const auto n = area_vector<Kernel>(pts, loop_sizes);
    double spread = 0;
    for (const auto& p : pts) spread += CGAL::to_double(CGAL::squared_distance(p, c));
    const double rms = std::sqrt(spread / double(pts.size()));
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > 0) || !(rms > 0))
      throw Sweep_error(Error_code::degenerate_loops,
                        "3D least-squares map: the level's loops enclose no area");
    const double s = rms / length;
    return std::array<FT, 3>{FT(n[0] * s), FT(n[1] * s), FT(n[2] * s)};
  };
  const auto nu0 = scaled_normal(from, map.from);
  const auto nuk = scaled_normal(to, map.to);
  const FT weight(static_cast<int>(from.size()));

  // Row r of B solves G b_r = e_r with G = sum x x^T + w nu0 nu0^T (3x3, the block of N).
  internal::Dense_matrix<FT, 3> G;
  std::array<internal::Dense_vector<FT, 3>, 3> rhs;
  for (auto& row : G) row.fill(FT(0));
  for (auto& r : rhs) r.fill(FT(0));
  for (std::size_t k = 0; k < from.size(); ++k) {
    const std::array<FT, 3> x{from[k].x() - map.from.x(), from[k].y() - map.from.y(),
                              from[k].z() - map.from.z()};
    const std::array<FT, 3> y{to[k].x() - map.to.x(), to[k].y() - map.to.y(), to[k].z() - map.to.z()};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) G[i][j] = G[i][j] + x[i] * x[j];
      for (int r = 0; r < 3; ++r) rhs[r][i] = rhs[r][i] + y[r] * x[i];
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) G[i][j] = G[i][j] + weight * nu0[i] * nu0[j];
    for (int r = 0; r < 3; ++r) rhs[r][i] = rhs[r][i] + weight * nuk[r] * nu0[i];
  }
  for (int r = 0; r < 3; ++r) {
    const auto row = internal::solve_dense<FT, 3>(G, rhs[r]);
    if (!row)
      throw Sweep_error(Error_code::degenerate_loops,
                        "3D least-squares map: the level's boundary points lie on one line");
    map.A[r] = {(*row)[0], (*row)[1], (*row)[2]};
  }
  return map;
}

// Whether the 3x3 Gram matrix of the loop points is safe to solve: its condition number is
// at most 1e10 (inexact FT); with exact FT the exact solve decides.
template <class Kernel, class Matrix>
bool well_conditioned(const Matrix& G) {
  if constexpr (internal::is_exact<Kernel>) {
    return true;
  } else {
    Eigen::Matrix3d g;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) g(i, j) = CGAL::to_double(G[i][j]);
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(g, Eigen::EigenvaluesOnly).eigenvalues();
    return ev(0) > 1e-10 * ev(2);
  }
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// The least-squares affine map from the loops `from` (level 0 or r) to the loops `to`
/// (level k), both the concatenation of the same loops with sizes `loop_sizes` (the points
/// x_0^i -> x_k^i of eq. (16)). With Layer_fit::knupp, eq. (18)-(24) in the basis (22), N of (23)
/// solved as a 9x9 system; with Layer_fit::centred the centred 3x3 normal equations. When the
/// system is singular (exact FT) or its 3x3 block has a condition number above 1e10 (inexact
/// FT), or with Layer_fit::normal_constrained, the normal-constrained fit: the centred fit with
/// the loops' area vectors mapped onto each other as an extra condition.
/// \throws Sweep_error `Error_code::loop_mismatch` when the point counts differ or are below 3,
/// `Error_code::degenerate_loops` when the loops enclose no area or lie on one line.
template <class Kernel>
Affine_fit_3_result<Kernel> fit_affine_map_3(const std::vector<typename Kernel::Point_3>& from,
                                             const std::vector<typename Kernel::Point_3>& to,
                                             const std::vector<std::size_t>& loop_sizes,
                                             Layer_fit method = Layer_fit::knupp)
{
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  if (from.size() != to.size() || from.size() < 3)
    throw Sweep_error(Error_code::loop_mismatch,
                      "3D least-squares map: " + std::to_string(from.size()) + " source points and " +
                          std::to_string(to.size()) + " target points");
  Affine_fit_3_result<Kernel> result;
  if (method == Layer_fit::knupp) {
    const Point_3 c0 = centroid_of(from), ck = centroid_of(to);
    // (18): x0-bar = x0 - (2 c0 - ck), xk-bar = xk - c0.
    const FT sx = FT(2) * c0.x() - ck.x(), sy = FT(2) * c0.y() - ck.y(), sz = FT(2) * c0.z() - ck.z();
    internal::Dense_matrix<FT, 3> G;
    for (auto& row : G) row.fill(FT(0));
    internal::Dense_vector<FT, 9> d;
    d.fill(FT(0));
    for (std::size_t k = 0; k < from.size(); ++k) {
      const std::array<FT, 3> x{from[k].x() - sx, from[k].y() - sy, from[k].z() - sz};
      const std::array<FT, 3> y{to[k].x() - c0.x(), to[k].y() - c0.y(), to[k].z() - c0.z()};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) G[i][j] = G[i][j] + x[i] * x[j];
      // d_i = <h_i, Phi-bar>: h_{3r+j}(x) has x_j in row r.
      for (int r = 0; r < 3; ++r)
        for (int j = 0; j < 3; ++j) d[3 * r + j] = d[3 * r + j] + x[j] * y[r];
    }
    if (internal::well_conditioned<Kernel>(G)) {
      // N_{ij} = <h_i, h_j>: block diagonal with three copies of G in the ordering of (22).
      internal::Dense_matrix<FT, 9> N;
      for (auto& row : N) row.fill(FT(0));
      for (int r = 0; r < 3; ++r)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) N[3 * r + i][3 * r + j] = G[i][j];
      if (const auto lambda = internal::solve_dense<FT, 9>(N, d)) {
        for (int r = 0; r < 3; ++r)
          for (int j = 0; j < 3; ++j) result.map.A[r][j] = (*lambda)[3 * r + j];
        // (24): A (x0 - 2 c0 + ck) + c0.
        result.map.from = Point_3(sx, sy, sz);
        result.map.to = c0;
        return result;
      }
    }
    result.used_normal_constrained_fit = true;
  }
  if (method == Layer_fit::centred) {
    const Point_3 c0 = centroid_of(from), ck = centroid_of(to);
    internal::Dense_matrix<FT, 3> G;
    std::array<internal::Dense_vector<FT, 3>, 3> rhs;
    for (auto& row : G) row.fill(FT(0));
    for (auto& r : rhs) r.fill(FT(0));
    for (std::size_t k = 0; k < from.size(); ++k) {
      const std::array<FT, 3> x{from[k].x() - c0.x(), from[k].y() - c0.y(), from[k].z() - c0.z()};
      const std::array<FT, 3> y{to[k].x() - ck.x(), to[k].y() - ck.y(), to[k].z() - ck.z()};
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) G[i][j] = G[i][j] + x[i] * x[j];
        for (int r = 0; r < 3; ++r) rhs[r][i] = rhs[r][i] + y[r] * x[i];
      }
    }
    if (internal::well_conditioned<Kernel>(G)) {
      std::array<decltype(internal::solve_dense<FT, 3>(G, rhs[0])), 3> rows;
      for (int r = 0; r < 3; ++r) rows[r] = internal::solve_dense<FT, 3>(G, rhs[r]);
      if (rows[0] && rows[1] && rows[2]) {
        for (int r = 0; r < 3; ++r) result.map.A[r] = {(*rows[r])[0], (*rows[r])[1], (*rows[r])[2]};
        result.map.from = c0;
        result.map.to = ck;
        return result;
      }
    }
    result.used_normal_constrained_fit = true;
  }
  result.map = internal::normal_constrained_fit<Kernel>(from, to, loop_sizes);
  return result;
}

} // namespace Sweep_mesher_3

#endif
