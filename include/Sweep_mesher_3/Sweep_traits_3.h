// SPDX-License-Identifier: GPL-3.0-or-later
// The geometric traits of the package (the concept SweepTraits_3, which every CGAL kernel
// models), a compile-time check that names a missing member, and the number policy: whether
// FT is exact, and the small dense solver (Gaussian elimination with partial pivoting over FT)
// of the least-squares fits, eq. (13) and (23): exact for an exact FT, stable for double.
#ifndef SWEEP_MESHER_3_SWEEP_TRAITS_3_H
#define SWEEP_MESHER_3_SWEEP_TRAITS_3_H

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

namespace Sweep_mesher_3 {
namespace internal {

#define SWEEP_MESHER_3_DETECT_TYPE(member)                                                  \
  template <class T, class = void>                                                          \
  struct has_type_##member : std::false_type {};                                            \
  template <class T>                                                                        \
  struct has_type_##member<T, std::void_t<typename T::member>> : std::true_type {};
#define SWEEP_MESHER_3_DETECT_FUNCTION(member)                                              \
  template <class T, class = void>                                                          \
  struct has_function_##member : std::false_type {};                                        \
  template <class T>                                                                        \
  struct has_function_##member<T, std::void_t<decltype(std::declval<const T&>().member())>> \
    : std::true_type {};
SWEEP_MESHER_3_DETECT_TYPE(FT)
SWEEP_MESHER_3_DETECT_TYPE(Point_2)
SWEEP_MESHER_3_DETECT_TYPE(Point_3)
SWEEP_MESHER_3_DETECT_TYPE(Vector_2)
SWEEP_MESHER_3_DETECT_TYPE(Vector_3)
SWEEP_MESHER_3_DETECT_TYPE(Orientation_2)
SWEEP_MESHER_3_DETECT_TYPE(Orientation_3)
SWEEP_MESHER_3_DETECT_FUNCTION(orientation_2_object)
SWEEP_MESHER_3_DETECT_FUNCTION(orientation_3_object)
#undef SWEEP_MESHER_3_DETECT_TYPE
#undef SWEEP_MESHER_3_DETECT_FUNCTION

} // namespace internal

/// \ingroup PkgSweepMesher3Concepts
/// Whether `GeomTraits` has every type and function `SweepTraits_3` requires: `FT`, `Point_2`,
/// `Point_3`, `Vector_2`, `Vector_3`, `Orientation_2`, `Orientation_3`, `orientation_2_object()`
/// and `orientation_3_object()`. True for every CGAL kernel.
template <class GeomTraits>
inline constexpr bool is_sweep_traits_3 =
    internal::has_type_FT<GeomTraits>::value && internal::has_type_Point_2<GeomTraits>::value &&
    internal::has_type_Point_3<GeomTraits>::value && internal::has_type_Vector_2<GeomTraits>::value &&
    internal::has_type_Vector_3<GeomTraits>::value && internal::has_type_Orientation_2<GeomTraits>::value &&
    internal::has_type_Orientation_3<GeomTraits>::value &&
    internal::has_function_orientation_2_object<GeomTraits>::value &&
    internal::has_function_orientation_3_object<GeomTraits>::value;

namespace internal {
template <class T>
inline constexpr bool dependent_false = false;
}

/// \ingroup PkgSweepMesher3Concepts
/// Checks at compile time that `GeomTraits` models `SweepTraits_3`: the first missing member
/// stops the compilation with one static assertion that names it ("SweepTraits_3: the traits
/// class has no functor type Orientation_3"). Returns is_sweep_traits_3, so that an entry point
/// can skip its body (and the errors it would add) with `if constexpr`. sweep(),
/// Assembly_3::mesh(), project_cap_mesh(), mesh_linking_sides(), quality_report(), the
/// smoothers and make_cap_to_cap_volume() call it.
template <class GeomTraits>
constexpr bool check_sweep_traits_3() {
  using namespace internal;
  using T = GeomTraits;
  if constexpr (!has_type_FT<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no type FT");
  else if constexpr (!has_type_Point_2<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no type Point_2");
  else if constexpr (!has_type_Point_3<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no type Point_3");
  else if constexpr (!has_type_Vector_2<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no type Vector_2");
  else if constexpr (!has_type_Vector_3<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no type Vector_3");
  else if constexpr (!has_type_Orientation_2<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no functor type Orientation_2");
  else if constexpr (!has_type_Orientation_3<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no functor type Orientation_3");
  else if constexpr (!has_function_orientation_2_object<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no function orientation_2_object()");
  else if constexpr (!has_function_orientation_3_object<T>::value)
    static_assert(dependent_false<T>, "SweepTraits_3: the traits class has no function orientation_3_object()");
  return is_sweep_traits_3<T>;
}

namespace internal {

/// Whether the number type `FT` is exact (Epeck's, `CGAL::Exact_rational`).
template <class FT>
inline constexpr bool is_exact_number =
    std::is_same<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>::value;

/// Whether the traits' `FT` is exact.
template <class GeomTraits>
inline constexpr bool is_exact = is_exact_number<typename GeomTraits::FT>;

template <class FT, std::size_t N>
using Dense_matrix = std::array<std::array<FT, N>, N>;
template <class FT, std::size_t N>
using Dense_vector = std::array<FT, N>;

/// Solves A x = b by Gaussian elimination with partial pivoting over FT. Returns nothing when A
/// is singular: exactly singular for an exact FT; for an inexact FT, when a pivot falls below
/// `relative_tolerance` times the largest entry of A.
template <class FT, std::size_t N>
std::optional<Dense_vector<FT, N>> solve_dense(Dense_matrix<FT, N> A, Dense_vector<FT, N> b,
                                               double relative_tolerance = 1e-13)
{
  FT scale(0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j)
      if (CGAL::compare(CGAL::abs(A[i][j]), scale) == CGAL::LARGER) scale = CGAL::abs(A[i][j]);
  if (CGAL::is_zero(scale)) return std::nullopt;
  const double threshold = is_exact_number<FT> ? 0.0 : relative_tolerance * CGAL::to_double(scale);

  for (std::size_t col = 0; col < N; ++col) {
    std::size_t pivot = col;
    for (std::size_t row = col + 1; row < N; ++row)
      if (CGAL::compare(CGAL::abs(A[row][col]), CGAL::abs(A[pivot][col])) == CGAL::LARGER) pivot = row;
    if (CGAL::is_zero(A[pivot][col])) return std::nullopt;
    if (!is_exact_number<FT> && std::abs(CGAL::to_double(A[pivot][col])) <= threshold) return std::nullopt;
    std::swap(A[pivot], A[col]);
    std::swap(b[pivot], b[col]);
    for (std::size_t row = col + 1; row < N; ++row) {
      if (CGAL::is_zero(A[row][col])) continue;
      const FT factor = A[row][col] / A[col][col];
      for (std::size_t j = col; j < N; ++j) A[row][j] = A[row][j] - factor * A[col][j];
      b[row] = b[row] - factor * b[col];
    }
  }
  Dense_vector<FT, N> x;
  for (std::size_t i = N; i-- > 0;) {
    FT sum = b[i];
    for (std::size_t j = i + 1; j < N; ++j) sum = sum - A[i][j] * x[j];
    x[i] = sum / A[i][i];
  }
  return x;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
