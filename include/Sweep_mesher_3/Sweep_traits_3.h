// SPDX-License-Identifier: GPL-3.0-or-later
// The kernel and number policy of the package: the geometric types, whether FT is exact, and
// the small dense solver (Gaussian elimination with partial pivoting over FT) used by the
// least-squares fits of eq. (13) and (23): exact for an exact FT, stable for double.
#ifndef SWEEP_MESHER_3_SWEEP_TRAITS_3_H
#define SWEEP_MESHER_3_SWEEP_TRAITS_3_H

#include <CGAL/number_utils.h>
#include <CGAL/Algebraic_structure_traits.h>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

namespace Sweep_mesher_3 {

template <class Kernel_>
struct Sweep_traits_3 {
  using Kernel = Kernel_;
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  using Vector_2 = typename Kernel::Vector_2;
  using Vector_3 = typename Kernel::Vector_3;

  static constexpr bool is_exact =
      std::is_same<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>::value;

  template <std::size_t N>
  using Matrix = std::array<std::array<FT, N>, N>;
  template <std::size_t N>
  using Vector = std::array<FT, N>;

  // Solves A x = b. Returns nothing when A is singular: exactly singular for an exact FT; for
  // an inexact FT, when a pivot falls below `relative_tolerance` times the largest entry of A.
  template <std::size_t N>
  static std::optional<Vector<N>> solve(Matrix<N> A, Vector<N> b,
                                        double relative_tolerance = 1e-13)
  {
    FT scale(0);
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j)
        if (CGAL::compare(CGAL::abs(A[i][j]), scale) == CGAL::LARGER) scale = CGAL::abs(A[i][j]);
    if (CGAL::is_zero(scale)) return std::nullopt;
    const double threshold = is_exact ? 0.0 : relative_tolerance * CGAL::to_double(scale);

    for (std::size_t col = 0; col < N; ++col) {
      std::size_t pivot = col;
      for (std::size_t row = col + 1; row < N; ++row)
        if (CGAL::compare(CGAL::abs(A[row][col]), CGAL::abs(A[pivot][col])) == CGAL::LARGER)
          pivot = row;
      if (CGAL::is_zero(A[pivot][col])) return std::nullopt;
      if (!is_exact && std::abs(CGAL::to_double(A[pivot][col])) <= threshold) return std::nullopt;
      std::swap(A[pivot], A[col]);
      std::swap(b[pivot], b[col]);
      for (std::size_t row = col + 1; row < N; ++row) {
        if (CGAL::is_zero(A[row][col])) continue;
        const FT factor = A[row][col] / A[col][col];
        for (std::size_t j = col; j < N; ++j) A[row][j] = A[row][j] - factor * A[col][j];
        b[row] = b[row] - factor * b[col];
      }
    }
    Vector<N> x;
    for (std::size_t i = N; i-- > 0;) {
      FT sum = b[i];
      for (std::size_t j = i + 1; j < N; ++j) sum = sum - A[i][j] * x[j];
      x[i] = sum / A[i][i];
    }
    return x;
  }
};

} // namespace Sweep_mesher_3

#endif
