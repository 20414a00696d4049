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

template <class Kernel>
class Function_surface_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;
  using Point_function = std::function<Point_3(const FT&, const FT&)>;
  using Vector_function = std::function<Vector_3(const FT&, const FT&)>;

  Function_surface_3() = default;  // empty until assigned; calling it throws std::bad_function_call
  Function_surface_3(Point_function phi, const Parameter_domain<FT>& domain,
                     Vector_function du = {}, Vector_function dv = {})
    : phi_(std::move(phi)), du_(std::move(du)), dv_(std::move(dv)), domain_(domain) {}

  Point_3 operator()(const FT& u, const FT& v) const { return phi_(u, v); }
  Vector_3 du(const FT& u, const FT& v) const {
    if (du_) return du_(u, v);
    const FT h = step(domain_.u_max - domain_.u_min);
    return (phi_(u + h, v) - phi_(u - h, v)) / (FT(2) * h);
  }
  Vector_3 dv(const FT& u, const FT& v) const {
    if (dv_) return dv_(u, v);
    const FT h = step(domain_.v_max - domain_.v_min);
    return (phi_(u, v + h) - phi_(u, v - h)) / (FT(2) * h);
  }
  const Parameter_domain<FT>& domain() const { return domain_; }

private:
  // Central differences: the step that balances truncation and rounding, cbrt(eps) of the range.
  static FT step(const FT& range) { return FT(6e-6 * std::abs(CGAL::to_double(range)) + 1e-12); }

  Point_function phi_;
  Vector_function du_, dv_;
  Parameter_domain<FT> domain_{FT(0), FT(1), FT(0), FT(1)};
};

// Wraps any ParametricSurface_3 model (including a Function_surface_3) behind one type, so that
// a sweep volume can hold caps and sides of different models.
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
