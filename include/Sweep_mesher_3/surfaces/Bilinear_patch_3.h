// SPDX-License-Identifier: GPL-3.0-or-later
// The bilinear patch through four corners on [0,1]^2:
// phi(u,v) = (1-u)(1-v) p00 + u(1-v) p10 + (1-u)v p01 + uv p11. Exact with an exact FT.
#ifndef SWEEP_MESHER_3_BILINEAR_PATCH_3_H
#define SWEEP_MESHER_3_BILINEAR_PATCH_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// The bilinear patch through four corners on [0,1]^2,
/// phi(u,v) = (1-u)(1-v) p00 + u(1-v) p10 + (1-u)v p01 + uv p11: a model of
/// `ParametricSurface_3`, exact with an exact FT (a ruled linking side, a twisted quad cap).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Bilinear_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The patch with phi(0,0) = p00, phi(1,0) = p10, phi(0,1) = p01, phi(1,1) = p11.
  Bilinear_patch_3(const Point_3& p00, const Point_3& p10, const Point_3& p01, const Point_3& p11)
    : p00_(p00), a_(p10 - p00), b_(p01 - p00), c_((p11 - p10) - (p01 - p00)) {}

  /// phi(u, v).
  Point_3 operator()(const FT& u, const FT& v) const {
    const FT uv = u * v;
    return p00_ + u * a_ + v * b_ + uv * c_;
  }
  Vector_3 du(const FT&, const FT& v) const { return a_ + v * c_; }  ///< d phi / du
  Vector_3 dv(const FT& u, const FT&) const { return b_ + u * c_; }  ///< d phi / dv
  Parameter_domain<FT> domain() const { return {FT(0), FT(1), FT(0), FT(1)}; }  ///< [0,1]^2

private:
  Point_3 p00_;
  Vector_3 a_, b_, c_;
};

} // namespace Sweep_mesher_3

#endif
