// SPDX-License-Identifier: GPL-3.0-or-later
// An orthonormal frame (axis, e1, e2) from an axis and a reference direction, by Gram-Schmidt
// in double: the trigonometric surfaces that use it are inexact anyway.
#ifndef SWEEP_MESHER_3_INTERNAL_ORTHONORMAL_FRAME_H
#define SWEEP_MESHER_3_INTERNAL_ORTHONORMAL_FRAME_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/number_utils.h>
#include <cmath>
#include <string>

namespace Sweep_mesher_3 {
namespace internal {

template <class Kernel>
void orthonormal_frame(const typename Kernel::Vector_3& axis, const typename Kernel::Vector_3& reference,
                       const std::string& who, typename Kernel::Vector_3& a,
                       typename Kernel::Vector_3& e1, typename Kernel::Vector_3& e2)
{
  using FT = typename Kernel::FT;
  using Vector_3 = typename Kernel::Vector_3;
  const double ax = CGAL::to_double(axis.x()), ay = CGAL::to_double(axis.y()), az = CGAL::to_double(axis.z());
  const double la = std::sqrt(ax * ax + ay * ay + az * az);
  if (!(la > 0))
    throw Sweep_error(Error_code::invalid_surface, who + ": the axis is the zero vector");
  const double ux = ax / la, uy = ay / la, uz = az / la;
  double rx = CGAL::to_double(reference.x()), ry = CGAL::to_double(reference.y()),
         rz = CGAL::to_double(reference.z());
  const double along = rx * ux + ry * uy + rz * uz;
  rx -= along * ux; ry -= along * uy; rz -= along * uz;
  const double lr = std::sqrt(rx * rx + ry * ry + rz * rz);
  if (!(lr > 1e-12 * std::sqrt(CGAL::to_double(reference.squared_length()))) || !(lr > 0))
    throw Sweep_error(Error_code::invalid_surface,
                      who + ": the reference direction is parallel to the axis");
  rx /= lr; ry /= lr; rz /= lr;
  a = Vector_3(FT(ux), FT(uy), FT(uz));
  e1 = Vector_3(FT(rx), FT(ry), FT(rz));
  e2 = Vector_3(FT(uy * rz - uz * ry), FT(uz * rx - ux * rz), FT(ux * ry - uy * rx));
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
