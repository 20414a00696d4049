// SPDX-License-Identifier: GPL-3.0-or-later
// Adapts a user's function object (u, v) -> Point_3 into a ParametricSurface_3. Without
// derivative functions, du and dv are central differences (inexact kernels only).
#ifndef SWEEP_MESHER_3_FUNCTION_SURFACE_3_H
#define SWEEP_MESHER_3_FUNCTION_SURFACE_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <cmath>
#include <functional>
#include <utility>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A user's function object (u, v) -> Point_3 as a `ParametricSurface_3`, with optional
/// derivative functions; without them, du and dv are central differences (inexact: an exact FT
/// gains nothing). The one surface type of a Sweep_volume_3, which holds every model through
/// make_any_surface().
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Function_surface_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space
  using Point_function = std::function<Point_3(const FT&, const FT&)>;  ///< (u, v) -> phi(u, v)
  using Vector_function = std::function<Vector_3(const FT&, const FT&)>;  ///< (u, v) -> a derivative

  /// An empty surface, to be assigned.
  Function_surface_3() = default;  // empty until assigned; calling it throws std::bad_function_call
  /// The surface `phi` on `domain`, with the derivatives `du` and `dv` when given. Without them,
  /// `phi` is evaluated a little beyond the domain at its edges (by the difference step).
  Function_surface_3(Point_function phi, const Parameter_domain<FT>& domain,
                     Vector_function du = {}, Vector_function dv = {})
    : phi_(std::move(phi)), du_(std::move(du)), dv_(std::move(dv)), domain_(domain) {}

  Point_3 operator()(const FT& u, const FT& v) const { return phi_(u, v); }  ///< phi(u, v)
  /// d phi / du: the function given, or a central difference with a step of 6e-6 of the u range.
  Vector_3 du(const FT& u, const FT& v) const {
    if (du_) return du_(u, v);
    const FT h = step(domain_.u_max - domain_.u_min);
    return (phi_(u + h, v) - phi_(u - h, v)) / (FT(2) * h);
  }
  /// d phi / dv: the function given, or a central difference with a step of 6e-6 of the v range.
  Vector_3 dv(const FT& u, const FT& v) const {
    if (dv_) return dv_(u, v);
    const FT h = step(domain_.v_max - domain_.v_min);
    return (phi_(u, v + h) - phi_(u, v - h)) / (FT(2) * h);
  }
  const Parameter_domain<FT>& domain() const { return domain_; }  ///< the domain given

private:
  // Central differences: the step that balances truncation and rounding, cbrt(eps) of the range.
  static FT step(const FT& range) { return FT(6e-6 * std::abs(CGAL::to_double(range)) + 1e-12); }

  Point_function phi_;
  Vector_function du_, dv_;
  Parameter_domain<FT> domain_{FT(0), FT(1), FT(0), FT(1)};
};

/// \ingroup PkgSweepMesher3Surfaces
/// Wraps any `ParametricSurface_3` model (including a Function_surface_3) behind one type, so
/// that a sweep volume can hold caps and sides of different models. The model is copied; its
/// own derivatives are kept.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
template <class Kernel, class Surface>
Function_surface_3<Kernel> make_any_surface(const Surface& s) {
  using FT = typename Kernel::FT;
  return Function_surface_3<Kernel>(
      [s](const FT& u, const FT& v) { return s(u, v); }, s.domain(),
      [s](const FT& u, const FT& v) { return s.du(u, v); },
      [s](const FT& u, const FT& v) { return s.dv(u, v); });
}

} // namespace Sweep_mesher_3

#endif
