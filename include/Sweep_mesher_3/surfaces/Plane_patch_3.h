// SPDX-License-Identifier: GPL-3.0-or-later
// A plane parameterized affinely: phi(u,v) = origin + u e_u + v e_v. Exact with an exact FT.
#ifndef SWEEP_MESHER_3_PLANE_PATCH_3_H
#define SWEEP_MESHER_3_PLANE_PATCH_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Kernel/global_functions.h>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A plane parameterized affinely, phi(u,v) = origin + u e_u + v e_v: a model of
/// `ParametricSurface_3`, exact with an exact FT.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Plane_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The plane through `origin` spanned by `e_u` and `e_v`, on `domain` ([0,1]^2 by default).
  /// \throws Sweep_error (`Error_code::invalid_surface`) when `e_u` and `e_v` are parallel.
  Plane_patch_3(const Point_3& origin, const Vector_3& e_u, const Vector_3& e_v,
                const Parameter_domain<FT>& domain = {FT(0), FT(1), FT(0), FT(1)})
    : origin_(origin), e_u_(e_u), e_v_(e_v), domain_(domain)
  {
    if (CGAL::cross_product(e_u, e_v) == CGAL::NULL_VECTOR)
      throw Sweep_error(Error_code::invalid_surface,
                        "Plane_patch_3: the two direction vectors are parallel, the plane folds");
  }

  Point_3 operator()(const FT& u, const FT& v) const { return origin_ + u * e_u_ + v * e_v_; }  ///< phi(u, v)
  Vector_3 du(const FT&, const FT&) const { return e_u_; }  ///< e_u
  Vector_3 dv(const FT&, const FT&) const { return e_v_; }  ///< e_v
  const Parameter_domain<FT>& domain() const { return domain_; }  ///< the domain given

private:
  Point_3 origin_;
  Vector_3 e_u_, e_v_;
  Parameter_domain<FT> domain_;
};

} // namespace Sweep_mesher_3

#endif
