// SPDX-License-Identifier: GPL-3.0-or-later
// The regularized distortion energy of Garanzha et al. 2021 (after Escobar et al. 2003) over
// simplex-like elements whose Jacobians are linear in the nodes, in d = 2 or 3 dimensions, and
// the block Gauss-Seidel relaxation that moves one node at a time by a damped Newton step.
#ifndef SWEEP_MESHER_3_INTERNAL_SMOOTHING_ENERGY_H
#define SWEEP_MESHER_3_INTERNAL_SMOOTHING_ENERGY_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

template <int d>
using Smoothing_vector = std::array<double, d>;
template <int d>
using Smoothing_matrix = std::array<std::array<double, d>, d>;  // rows

template <int d>
double determinant(const Smoothing_matrix<d>& M) {
  if constexpr (d == 2)
    return M[0][0] * M[1][1] - M[0][1] * M[1][0];
  else
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
}

// The cofactor matrix: d det(M) / dM.
template <int d>
Smoothing_matrix<d> cofactor(const Smoothing_matrix<d>& M) {
  if constexpr (d == 2) {
    return {{{M[1][1], -M[1][0]}, {-M[0][1], M[0][0]}}};
  } else {
    Smoothing_matrix<3> C;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        C[i][j] = M[i1][j1] * M[i2][j2] - M[i1][j2] * M[i2][j1];
      }
    return C;
  }
}

// Energy parameters: eps > 0 regularizes det <= 0 (untangling); eps = 0 is a barrier.
struct Energy_parameters {
  double eps = 0;
  double size_weight = 0.1;  // lambda of the volume term (det^2 + 1) / (2 chi)
};

// chi(D) = (D + sqrt(D^2 + eps^2)) / 2 and its first two derivatives.
struct Chi {
  double value, first, second;
};
inline Chi chi(double D, double eps) {
  if (eps == 0) return {D, 1, 0};
  const double r = std::sqrt(D * D + eps * eps);
  // (D + r)/2 loses digits for D << 0: eps^2 / (2 (r - D)) is the same number.
  const double value = D >= 0 ? (D + r) / 2 : eps * eps / (2 * (r - D));
  return {value, value / r, eps * eps / (2 * r * r * r)};
}

// Below this normalized determinant an element counts as inverted for the barrier.
inline constexpr double barrier_floor = 1e-12;

// f(M) = |M|^2 / (d chi^(2/d)) + lambda (D^2 + 1) / (2 chi): 1 + lambda at M = I, scale
// invariant in its first term, infinite for D <= 0 when eps = 0.
template <int d>
double element_energy(const Smoothing_matrix<d>& M, const Energy_parameters& p) {
  const double D = determinant<d>(M);
  if (p.eps == 0 && !(D > barrier_floor)) return std::numeric_limits<double>::infinity();
  double F = 0;
  for (const auto& row : M)
    for (double m : row) F += m * m;
  const double c = chi(D, p.eps).value;
  const double shape = d == 2 ? F / (2 * c) : F / (3 * std::cbrt(c * c));
  return shape + p.size_weight * (D * D + 1) / (2 * c);
}

// Verdict's scaled Jacobian of the element: det over the product of its column lengths.
template <int d>
double element_quality(const Smoothing_matrix<d>& M) {
  double product = 1;
  for (int c = 0; c < d; ++c) {
    double s = 0;
    for (int r = 0; r < d; ++r) s += M[r][c] * M[r][c];
    product *= s;
  }
  return product > 0 ? determinant<d>(M) / std::sqrt(product) : -1.0;
}

// Elements with Jacobian M_e = sum_j P_e x_j h_j^T over their nodes j (P_e: a per-element
// metric factor, the identity when `P` is empty), and per node the entries that name it.
template <int d>
struct Smoothing_problem {
  using Vec = Smoothing_vector<d>;
  using Mat = Smoothing_matrix<d>;

  std::vector<Vec> x;
  std::vector<bool> is_free;
  std::vector<std::size_t> element_begin{0};
  std::vector<std::uint32_t> entry_node;
  std::vector<Vec> entry_h;
  std::vector<Mat> P;
  std::vector<std::size_t> node_begin;          // per node: its entries in node_entry
  std::vector<std::uint32_t> node_entry;        // entry indices
  std::vector<std::uint32_t> entry_element;

  std::size_t elements() const { return element_begin.size() - 1; }

  void add_entry(std::uint32_t node, const Vec& h) {
    entry_node.push_back(node);
    entry_h.push_back(h);
  }
  void close_element() { element_begin.push_back(entry_node.size()); }

  // Builds the node-to-entry incidence once all elements are in.
  void index_nodes() {
    entry_element.resize(entry_node.size());
    for (std::size_t e = 0; e < elements(); ++e)
      for (std::size_t k = element_begin[e]; k < element_begin[e + 1]; ++k) entry_element[k] = std::uint32_t(e);
    node_begin.assign(x.size() + 1, 0);
    for (auto v : entry_node) ++node_begin[v + 1];
    for (std::size_t v = 0; v < x.size(); ++v) node_begin[v + 1] += node_begin[v];
    node_entry.resize(entry_node.size());
    std::vector<std::size_t> fill(node_begin.begin(), node_begin.end() - 1);
    for (std::size_t k = 0; k < entry_node.size(); ++k) node_entry[fill[entry_node[k]]++] = std::uint32_t(k);
  }

  Vec metric(std::size_t e, const Vec& v) const {
    if (P.empty()) return v;
    Vec r{};
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) r[i] += P[e][i][j] * v[j];
    return r;
  }

  Mat jacobian(std::size_t e) const {
    Mat M{};
    for (std::size_t k = element_begin[e]; k < element_begin[e + 1]; ++k) {
      const Vec y = metric(e, x[entry_node[k]]);
      for (int i = 0; i < d; ++i)
        for (int j = 0; j < d; ++j) M[i][j] += y[i] * entry_h[k][j];
    }
    return M;
  }

  double min_determinant() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < elements(); ++e) m = std::min(m, determinant<d>(jacobian(e)));
    return m;
  }

  // The elements whose determinant is not above barrier_floor.
  std::size_t inverted_elements() const {
    std::size_t count = 0;
    for (std::size_t e = 0; e < elements(); ++e) count += determinant<d>(jacobian(e)) > barrier_floor ? 0 : 1;
    return count;
  }

  double energy(const Energy_parameters& p) const {
    double E = 0;
    for (std::size_t e = 0; e < elements(); ++e) E += element_energy<d>(jacobian(e), p);
    return E;
  }
};

// Scratch space of relax_node, kept between calls to spare allocations.
template <int d>
struct Relax_workspace {
  std::vector<Smoothing_matrix<d>> M;
};

// One damped Newton step of node v on the part of the energy that depends on it, by
// backtracking until the energy decreases (Armijo). With `guard` >= 0, a step is also refused
// when it lowers the worst element quality around v below min(its old value, guard).
// Returns the length of the step taken (0 when refused).
template <int d>
double relax_node(Smoothing_problem<d>& problem, std::uint32_t v, const Energy_parameters& p,
                  double guard, Relax_workspace<d>& work)
{
  using Vec = Smoothing_vector<d>;
  using Mat = Smoothing_matrix<d>;
  const std::size_t first = problem.node_begin[v], last = problem.node_begin[v + 1];
  if (first == last) return 0;
  work.M.resize(last - first);
  double E0 = 0, q0 = std::numeric_limits<double>::infinity();
  Vec g{};
  Mat H{};
  for (std::size_t slot = first; slot < last; ++slot) {
    const std::uint32_t k = problem.node_entry[slot];
    const std::uint32_t e = problem.entry_element[k];
    const Mat M = problem.jacobian(e);
    work.M[slot - first] = M;
    const double D = determinant<d>(M);
    if (p.eps == 0 && !(D > barrier_floor)) return 0;  // the barrier is infinite: nothing to descend
    if (guard >= 0) q0 = std::min(q0, element_quality<d>(M));
    const Vec& h = problem.entry_h[k];
    double F = 0, hh = 0;
    for (const auto& row : M)
      for (double m : row) F += m * m;
    for (double c : h) hh += c * c;
    Vec a{}, b{};  // dF/dy = 2 a, dD/dy = b, with y = P x
    const Mat C = cofactor<d>(M);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) {
        a[i] += M[i][j] * h[j];
        b[i] += C[i][j] * h[j];
      }
    const Chi c = chi(D, p.eps);
    // shape = F s(chi), s = chi^(-2/d) / d; size = lambda (D^2 + 1) / (2 chi).
    const double s = d == 2 ? 1 / (2 * c.value) : 1 / (3 * std::cbrt(c.value * c.value));
    const double s1 = -(2.0 / d) * s / c.value * c.first;
    const double s2 = (2.0 / d) * (2.0 / d + 1) * s / (c.value * c.value) * c.first * c.first -
                      (2.0 / d) * s / c.value * c.second;
    const double N = D * D + 1;
    const double q1 = D / c.value - N * c.first / (2 * c.value * c.value);
    const double q2 = 1 / c.value - 2 * D * c.first / (c.value * c.value) -
                      N * c.second / (2 * c.value * c.value) +
                      N * c.first * c.first / (c.value * c.value * c.value);
    E0 += F * s + p.size_weight * N / (2 * c.value);
    const double gb = F * s1 + p.size_weight * q1;
    const double bb = F * s2 + p.size_weight * q2;
    Vec gy;
    Mat Hy;
    for (int i = 0; i < d; ++i) {
      gy[i] = 2 * s * a[i] + gb * b[i];
      for (int j = 0; j < d; ++j)
        Hy[i][j] = (i == j ? 2 * s * hh : 0) + 2 * s1 * (a[i] * b[j] + b[i] * a[j]) + bb * b[i] * b[j];
    }
    // Back to x: g += P^T gy, H += P^T Hy P.
    if (problem.P.empty()) {
      for (int i = 0; i < d; ++i) {
        g[i] += gy[i];
        for (int j = 0; j < d; ++j) H[i][j] += Hy[i][j];
      }
    } else {
      const Mat& Pe = problem.P[e];
      Mat HP{};
      for (int i = 0; i < d; ++i)
        for (int j = 0; j < d; ++j)
          for (int l = 0; l < d; ++l) HP[i][j] += Hy[i][l] * Pe[l][j];
      for (int i = 0; i < d; ++i) {
        for (int l = 0; l < d; ++l) g[i] += Pe[l][i] * gy[l];
        for (int j = 0; j < d; ++j)
          for (int l = 0; l < d; ++l) H[i][j] += Pe[l][i] * HP[l][j];
      }
    }
  }
  if (!std::isfinite(E0)) return 0;

  // Newton direction with H + mu I positive definite (Cholesky), mu raised as needed.
  double scale = 0;
  for (const auto& row : H)
    for (double h : row) scale = std::max(scale, std::abs(h));
  if (!(scale > 0) || !std::isfinite(scale)) return 0;
  Vec delta{};
  for (double mu = 0;; mu = mu == 0 ? 1e-10 * scale : 10 * mu) {
    if (mu > 1e12 * scale) return 0;
    Mat L{};
    bool ok = true;
    for (int i = 0; i < d && ok; ++i)
      for (int j = 0; j <= i; ++j) {
        double sum = H[i][j] + (i == j ? mu : 0);
        for (int l = 0; l < j; ++l) sum -= L[i][l] * L[j][l];
        if (i == j) {
          if (!(sum > 1e-14 * scale)) { ok = false; break; }
          L[i][i] = std::sqrt(sum);
        } else {
          L[i][j] = sum / L[j][j];
        }
      }
    if (!ok) continue;
    Vec y{};
    for (int i = 0; i < d; ++i) {
      double sum = -g[i];
      for (int l = 0; l < i; ++l) sum -= L[i][l] * y[l];
      y[i] = sum / L[i][i];
    }
    for (int i = d - 1; i >= 0; --i) {
      double sum = y[i];
      for (int l = i + 1; l < d; ++l) sum -= L[l][i] * delta[l];
      delta[i] = sum / L[i][i];
    }
    break;
  }
  double slope = 0, length2 = 0;
  for (int i = 0; i < d; ++i) {
    slope += g[i] * delta[i];
    length2 += delta[i] * delta[i];
  }
  if (!(slope < 0)) return 0;

  for (double t = 1; t > 1.0 / 1024; t *= 0.5) {
    double E = 0, q = std::numeric_limits<double>::infinity();
    for (std::size_t slot = first; slot < last && std::isfinite(E); ++slot) {
      const std::uint32_t k = problem.node_entry[slot];
      const std::uint32_t e = problem.entry_element[k];
      Vec step;
      for (int i = 0; i < d; ++i) step[i] = t * delta[i];
      const Vec y = problem.metric(e, step);
      Mat M = work.M[slot - first];
      for (int i = 0; i < d; ++i)
        for (int j = 0; j < d; ++j) M[i][j] += y[i] * problem.entry_h[k][j];
      E += element_energy<d>(M, p);
      if (guard >= 0) q = std::min(q, element_quality<d>(M));
    }
    if (!(E <= E0 + 1e-4 * t * slope)) continue;
    if (guard >= 0 && q < std::min(q0, guard)) continue;
    for (int i = 0; i < d; ++i) problem.x[v][i] += t * delta[i];
    return t * std::sqrt(length2);
  }
  return 0;
}

// Garanzha et al.'s update of eps after a sweep that took the energy from E_prev to E, with
// the smallest determinant `min_det` now: eps shrinks as fast as the descent allows.
inline double next_eps(double eps, double E_prev, double E, double min_det) {
  const double sigma = std::max(1 - E / E_prev, 0.1);
  const double mu = (1 - sigma) * chi(min_det, eps).value;
  return min_det < mu ? 2 * std::sqrt(mu * (mu - min_det)) : 1e-10;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
