// SPDX-License-Identifier: GPL-3.0-or-later
// A patch of a circular cylinder: u is the angle (radians) about the axis from the reference
// direction, v the height along the axis. Uses sin/cos, so for inexact kernels.
#ifndef SWEEP_MESHER_3_CYLINDER_PATCH_3_H
#define SWEEP_MESHER_3_CYLINDER_PATCH_3_H

#include <Sweep_mesher_3/surfaces/internal/orthonormal_frame.h>
#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <cmath>

namespace Sweep_mesher_3 {

template <class Kernel>
class Cylinder_patch_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;

  Cylinder_patch_3(const Point_3& base, const Vector_3& axis, const Vector_3& reference,
                   const FT& radius, const Parameter_domain<FT>& domain)
    : base_(base), radius_(radius), domain_(domain)
  {
    internal::orthonormal_frame<Kernel>(axis, reference, "Cylinder_patch_3", a_, e1_, e2_);
    if (!(FT(0) < radius))
      throw Sweep_error(Error_code::invalid_surface, "Cylinder_patch_3: the radius must be positive");
  }

  Point_3 operator()(const FT& u, const FT& v) const {
    const double c = std::cos(CGAL::to_double(u)), s = std::sin(CGAL::to_double(u));
    return base_ + radius_ * (FT(c) * e1_ + FT(s) * e2_) + v * a_;
  }
  Vector_3 du(const FT& u, const FT&) const {
    const double c = std::cos(CGAL::to_double(u)), s = std::sin(CGAL::to_double(u));
    return radius_ * (FT(-s) * e1_ + FT(c) * e2_);
  }
  Vector_3 dv(const FT&, const FT&) const { return a_; }
  const Parameter_domain<FT>& domain() const { return domain_; }

private:
  Point_3 base_;
  FT radius_;
  Vector_3 a_, e1_, e2_;
  Parameter_domain<FT> domain_;
};

} // namespace Sweep_mesher_3

#endif
