// SPDX-License-Identifier: GPL-3.0-or-later
// A tensor-product Bezier patch on [0,1]^2, evaluated by de Casteljau's algorithm: only sums
// and products of FT, so exact with an exact FT.
#ifndef SWEEP_MESHER_3_BEZIER_PATCH_3_H
#define SWEEP_MESHER_3_BEZIER_PATCH_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A tensor-product Bézier patch on [0,1]^2, evaluated by de Casteljau's algorithm: a model of
/// `ParametricSurface_3`, exact with an exact FT (only sums and products of FT).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Bezier_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The patch of the control net `control`: control[i][j], i along u (degree
  /// control.size()-1), j along v.
  /// \throws Sweep_error (`Error_code::invalid_surface`) on a net smaller than 2 x 2 or rows of
  /// different lengths.
  explicit Bezier_patch_3(std::vector<std::vector<Point_3>> control) : control_(std::move(control))
  {
    if (control_.size() < 2 || control_[0].size() < 2)
      throw Sweep_error(Error_code::invalid_surface,
                        "Bezier_patch_3: the control net needs at least 2 x 2 points");
    for (const auto& row : control_)
      if (row.size() != control_[0].size())
        throw Sweep_error(Error_code::invalid_surface,
                          "Bezier_patch_3: the rows of the control net differ in length");
  }

  /// phi(u, v).
  Point_3 operator()(const FT& u, const FT& v) const {
    std::vector<Point_3> column;
    column.reserve(control_.size());
    for (const auto& row : control_) column.push_back(de_casteljau(row, v));
    return de_casteljau(column, u);
  }

  /// d phi / du, from the curve of the differences.
  Vector_3 du(const FT& u, const FT& v) const {
    std::vector<Point_3> column;
    for (const auto& row : control_) column.push_back(de_casteljau(row, v));
    return derivative(column, u);
  }

  /// d phi / dv, from the curve of the differences.
  Vector_3 dv(const FT& u, const FT& v) const {
    const std::size_t m = control_[0].size();
    std::vector<Point_3> row(control_.size());
    std::vector<Point_3> line;
    for (std::size_t j = 0; j < m; ++j) {
      for (std::size_t i = 0; i < control_.size(); ++i) row[i] = control_[i][j];
      line.push_back(de_casteljau(row, u));
    }
    return derivative(line, v);
  }

  Parameter_domain<FT> domain() const { return {FT(0), FT(1), FT(0), FT(1)}; }  ///< [0,1]^2

private:
  static Point_3 de_casteljau(std::vector<Point_3> p, const FT& t) {
    for (std::size_t level = p.size() - 1; level > 0; --level)
      for (std::size_t i = 0; i < level; ++i) p[i] = p[i] + t * (p[i + 1] - p[i]);
    return p[0];
  }
  // d/dt of the Bezier curve with control points p: n times the curve of the differences.
  static Vector_3 derivative(const std::vector<Point_3>& p, const FT& t) {
    const std::size_t n = p.size() - 1;
    std::vector<Point_3> difference;
    const Point_3 origin = CGAL::ORIGIN;
    for (std::size_t i = 0; i < n; ++i) difference.push_back(origin + (p[i + 1] - p[i]));
    return FT(int(n)) * (de_casteljau(difference, t) - origin);
  }

  std::vector<std::vector<Point_3>> control_;
};

} // namespace Sweep_mesher_3

#endif
