// SPDX-License-Identifier: GPL-3.0-or-later
// A patch of a sphere: u the longitude about the polar axis, v the latitude (radians, 0 on the
// equator). Injective for |v| < pi/2 and a longitude range below 2 pi. For inexact kernels.
#ifndef SWEEP_MESHER_3_SPHERE_PATCH_3_H
#define SWEEP_MESHER_3_SPHERE_PATCH_3_H

#include <Sweep_mesher_3/surfaces/internal/orthonormal_frame.h>
#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <cmath>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A patch of a sphere, phi(u,v) = center + radius (cos v (cos u e1 + sin u e2) + sin v pole):
/// u the longitude about the polar axis from the reference direction, v the latitude (radians,
/// 0 on the equator). Injective for |v| < pi/2 and a longitude range below 2 pi. A model of
/// `ParametricSurface_3`; sin and cos are computed in double, so for inexact kernels.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Sphere_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The sphere of `radius` about `center`, with the poles along `polar_axis` and longitude 0
  /// towards `reference`, on `domain`.
  /// \throws Sweep_error (`Error_code::invalid_surface`) on a zero axis, a reference parallel to
  /// it, a radius that is not positive, or a latitude range that reaches a pole.
  Sphere_patch_3(const Point_3& center, const FT& radius, const Vector_3& polar_axis,
                 const Vector_3& reference, const Parameter_domain<FT>& domain)
    : center_(center), radius_(radius), domain_(domain)
  {
    internal::orthonormal_frame<Kernel>(polar_axis, reference, "Sphere_patch_3", pole_, e1_, e2_);
    if (!(FT(0) < radius))
      throw Sweep_error(Error_code::invalid_surface, "Sphere_patch_3: the radius must be positive");
    const double half_pi = std::acos(0.0);
    if (!(std::abs(CGAL::to_double(domain.v_min)) < half_pi) ||
        !(std::abs(CGAL::to_double(domain.v_max)) < half_pi))
      throw Sweep_error(Error_code::invalid_surface,
                        "Sphere_patch_3: the latitude range must stay inside (-pi/2, pi/2), "
                        "the parameterization folds at the poles");
  }

  Point_3 operator()(const FT& u, const FT& v) const { return center_ + radius_ * direction(u, v); }  ///< phi(u, v)
  /// d phi / du.
  Vector_3 du(const FT& u, const FT& v) const {
    const double cu = std::cos(CGAL::to_double(u)), su = std::sin(CGAL::to_double(u));
    const double cv = std::cos(CGAL::to_double(v));
    return radius_ * FT(cv) * (FT(-su) * e1_ + FT(cu) * e2_);
  }
  /// d phi / dv.
  Vector_3 dv(const FT& u, const FT& v) const {
    const double cu = std::cos(CGAL::to_double(u)), su = std::sin(CGAL::to_double(u));
    const double cv = std::cos(CGAL::to_double(v)), sv = std::sin(CGAL::to_double(v));
    return radius_ * (FT(-sv) * (FT(cu) * e1_ + FT(su) * e2_) + FT(cv) * pole_);
  }
  const Parameter_domain<FT>& domain() const { return domain_; }  ///< the domain given

private:
  Vector_3 direction(const FT& u, const FT& v) const {
    const double cu = std::cos(CGAL::to_double(u)), su = std::sin(CGAL::to_double(u));
    const double cv = std::cos(CGAL::to_double(v)), sv = std::sin(CGAL::to_double(v));
    return FT(cv) * (FT(cu) * e1_ + FT(su) * e2_) + FT(sv) * pole_;
  }

  Point_3 center_;
  FT radius_;
  Vector_3 pole_, e1_, e2_;
  Parameter_domain<FT> domain_;
};

} // namespace Sweep_mesher_3

#endif
