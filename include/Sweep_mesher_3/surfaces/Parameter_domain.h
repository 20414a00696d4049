// SPDX-License-Identifier: GPL-3.0-or-later
// The rectangle [u_min, u_max] x [v_min, v_max] on which a parametric surface is defined.
#ifndef SWEEP_MESHER_3_PARAMETER_DOMAIN_H
#define SWEEP_MESHER_3_PARAMETER_DOMAIN_H

#include <CGAL/number_utils.h>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// The rectangle [u_min, u_max] x [v_min, v_max] on which a parametric surface is defined: what
/// `ParametricSurface_3::domain()` returns.
template <class FT>
struct Parameter_domain {
  /** @{ */
  /// The bounds of u and of v.
  FT u_min, u_max, v_min, v_max;
  /** @} */

  /// Whether (u, v) lies in the closed rectangle.
  bool contains(const FT& u, const FT& v) const {
    return !(u < u_min) && !(u_max < u) && !(v < v_min) && !(v_max < v);
  }
};

} // namespace Sweep_mesher_3

#endif
