// SPDX-License-Identifier: GPL-3.0-or-later
// A patch of a circular cylinder: u is the angle (radians) about the axis from the reference
// direction, v the height along the axis. Uses sin/cos, so for inexact kernels.
#ifndef SWEEP_MESHER_3_CYLINDER_PATCH_3_H
#define SWEEP_MESHER_3_CYLINDER_PATCH_3_H

#include <Sweep_mesher_3/surfaces/internal/orthonormal_frame.h>
#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <cmath>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A patch of a circular cylinder, phi(u,v) = base + radius (cos u e1 + sin u e2) + v a: u the
/// angle (radians) about the axis from the reference direction, v the height along the axis
/// (the user's units). A model of `ParametricSurface_3`; sin and cos are computed in double, so
/// for inexact kernels.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Cylinder_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The cylinder of `radius` about the axis through `base` along `axis`, u measured from
  /// `reference` (projected orthogonal to the axis), on `domain`.
  /// \throws Sweep_error (`Error_code::invalid_surface`) on a zero axis, a reference parallel to
  /// it, or a radius that is not positive.
  Cylinder_patch_3(const Point_3& base, const Vector_3& axis, const Vector_3& reference,
                   const FT& radius, const Parameter_domain<FT>& domain)
    : base_(base), radius_(radius), domain_(domain)
  {
    internal::orthonormal_frame<Kernel>(axis, reference, "Cylinder_patch_3", a_, e1_, e2_);
    if (!(FT(0) < radius))
      throw Sweep_error(Error_code::invalid_surface, "Cylinder_patch_3: the radius must be positive");
  }

  /// phi(u, v).
  Point_3 operator()(const FT& u, const FT& v) const {
    const double c = std::cos(CGAL::to_double(u)), s = std::sin(CGAL::to_double(u));
    return base_ + radius_ * (FT(c) * e1_ + FT(s) * e2_) + v * a_;
  }
  /// d phi / du.
  Vector_3 du(const FT& u, const FT&) const {
    const double c = std::cos(CGAL::to_double(u)), s = std::sin(CGAL::to_double(u));
    return radius_ * (FT(-s) * e1_ + FT(c) * e2_);
  }
  Vector_3 dv(const FT&, const FT&) const { return a_; }  ///< the unit axis
  const Parameter_domain<FT>& domain() const { return domain_; }  ///< the domain given

private:
  Point_3 base_;
  FT radius_;
  Vector_3 a_, e1_, e2_;
  Parameter_domain<FT> domain_;
};

} // namespace Sweep_mesher_3

#endif
