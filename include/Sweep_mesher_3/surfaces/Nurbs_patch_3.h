// SPDX-License-Identifier: GPL-3.0-or-later
// A tensor-product NURBS patch: B-spline basis functions by the Cox-de Boor recursion in
// homogeneous coordinates, then one division. Rational in the data, so exact with an exact FT.
#ifndef SWEEP_MESHER_3_NURBS_PATCH_3_H
#define SWEEP_MESHER_3_NURBS_PATCH_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// A tensor-product NURBS patch: B-spline basis functions by the Cox-de Boor recursion in
/// homogeneous co-ordinates, then one division. A model of `ParametricSurface_3`, rational in
/// the data, so exact with an exact FT. Its domain is [knots_u[p], knots_u[n_u]] x
/// [knots_v[q], knots_v[n_v]].
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Nurbs_patch_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space

  /// The patch of degrees (`degree_u`, `degree_v`): control[i][j] with weight weights[i][j];
  /// knots_u has control.size() + degree_u + 1 entries, knots_v control[0].size() + degree_v + 1.
  /// \throws Sweep_error (`Error_code::invalid_surface`) on a degree below 1, an empty net,
  /// knot vectors of the wrong size or decreasing, nets of different shapes, or a weight that
  /// is not positive.
  Nurbs_patch_3(int degree_u, int degree_v, std::vector<FT> knots_u, std::vector<FT> knots_v,
                std::vector<std::vector<Point_3>> control, std::vector<std::vector<FT>> weights)
    : p_(degree_u), q_(degree_v), knots_u_(std::move(knots_u)), knots_v_(std::move(knots_v)),
      control_(std::move(control)), weights_(std::move(weights))
  {
    const auto fail = [](const std::string& what) {
      throw Sweep_error(Error_code::invalid_surface, "Nurbs_patch_3: " + what);
    };
    if (p_ < 1 || q_ < 1) fail("degrees must be at least 1");
    if (control_.empty() || control_[0].empty()) fail("empty control net");
    const std::size_t nu = control_.size(), nv = control_[0].size();
    if (knots_u_.size() != nu + p_ + 1)
      fail("knots_u has " + std::to_string(knots_u_.size()) + " entries, expected " +
           std::to_string(nu + p_ + 1));
    if (knots_v_.size() != nv + q_ + 1)
      fail("knots_v has " + std::to_string(knots_v_.size()) + " entries, expected " +
           std::to_string(nv + q_ + 1));
    if (weights_.size() != nu) fail("weights and control net differ in size");
    for (std::size_t i = 0; i < nu; ++i) {
      if (control_[i].size() != nv || weights_[i].size() != nv)
        fail("rows of the control net or of the weights differ in length");
      for (const FT& w : weights_[i])
        if (!(FT(0) < w)) fail("weights must be positive");
    }
    for (std::size_t i = 1; i < knots_u_.size(); ++i)
      if (knots_u_[i] < knots_u_[i - 1]) fail("knots_u decrease");
    for (std::size_t i = 1; i < knots_v_.size(); ++i)
      if (knots_v_[i] < knots_v_[i - 1]) fail("knots_v decrease");
  }

  /// phi(u, v).
  Point_3 operator()(const FT& u, const FT& v) const {
    FT x, y, z, w;
    homogeneous(u, v, 0, 0, x, y, z, w);
    return Point_3(x / w, y / w, z / w);
  }

  // Quotient rule: d(P/w) = (dP - P dw / w) / w.
  Vector_3 du(const FT& u, const FT& v) const { return derivative(u, v, 1, 0); }  ///< d phi / du
  Vector_3 dv(const FT& u, const FT& v) const { return derivative(u, v, 0, 1); }  ///< d phi / dv

  /// The knots' span that the basis covers fully.
  Parameter_domain<FT> domain() const {
    return {knots_u_[p_], knots_u_[control_.size()], knots_v_[q_], knots_v_[control_[0].size()]};
  }

private:
  Vector_3 derivative(const FT& u, const FT& v, int du, int dv) const {
    FT x, y, z, w, dx, dy, dz, dw;
    homogeneous(u, v, 0, 0, x, y, z, w);
    homogeneous(u, v, du, dv, dx, dy, dz, dw);
    const FT w2 = w * w;
    return Vector_3((dx * w - x * dw) / w2, (dy * w - y * dw) / w2, (dz * w - z * dw) / w2);
  }

  static std::size_t find_span(const std::vector<FT>& knots, int degree, std::size_t n, const FT& t) {
    // The last non-empty span holds the end of the domain.
    if (!(t < knots[n])) {
      std::size_t span = n - 1;
      while (span > std::size_t(degree) && !(knots[span] < knots[span + 1])) --span;
      return span;
    }
    std::size_t span = degree;
    while (span + 1 < n && !(t < knots[span + 1])) ++span;
    return span;
  }

  // Values (derivative 0) or first derivatives (1) of the degree+1 basis functions on `span`.
  static std::vector<FT> basis(const std::vector<FT>& knots, int degree, std::size_t span,
                               const FT& t, int derivative_order) {
    // Triangular table of the basis functions of degrees 0..degree.
    std::vector<std::vector<FT>> N(degree + 1, std::vector<FT>(degree + 1, FT(0)));
    N[0][0] = FT(1);
    for (int d = 1; d <= degree; ++d) {
      for (int r = 0; r <= d; ++r) {
        // N_{span-d+r, d} from N_{span-d+r, d-1} and N_{span-d+r+1, d-1}.
        const std::size_t i = span - d + r;
        FT value(0);
        if (r > 0) {
          const FT denom = knots[i + d] - knots[i];
          if (!CGAL::is_zero(denom)) value = value + (t - knots[i]) / denom * N[d - 1][r - 1];
        }
        if (r < d) {
          const FT denom = knots[i + d + 1] - knots[i + 1];
          if (!CGAL::is_zero(denom)) value = value + (knots[i + d + 1] - t) / denom * N[d - 1][r];
        }
        N[d][r] = value;
      }
    }
    if (derivative_order == 0) return N[degree];
    std::vector<FT> dN(degree + 1, FT(0));
    for (int r = 0; r <= degree; ++r) {
      const std::size_t i = span - degree + r;
      if (r > 0) {
        const FT denom = knots[i + degree] - knots[i];
        if (!CGAL::is_zero(denom)) dN[r] = dN[r] + FT(degree) / denom * N[degree - 1][r - 1];
      }
      if (r < degree) {
        const FT denom = knots[i + degree + 1] - knots[i + 1];
        if (!CGAL::is_zero(denom)) dN[r] = dN[r] - FT(degree) / denom * N[degree - 1][r];
      }
    }
    return dN;
  }

  void homogeneous(const FT& u, const FT& v, int du, int dv, FT& x, FT& y, FT& z, FT& w) const {
    const std::size_t su = find_span(knots_u_, p_, control_.size(), u);
    const std::size_t sv = find_span(knots_v_, q_, control_[0].size(), v);
    const std::vector<FT> Nu = basis(knots_u_, p_, su, u, du);
    const std::vector<FT> Nv = basis(knots_v_, q_, sv, v, dv);
    x = y = z = w = FT(0);
    for (int a = 0; a <= p_; ++a)
      for (int b = 0; b <= q_; ++b) {
        const std::size_t i = su - p_ + a, j = sv - q_ + b;
        const FT c = Nu[a] * Nv[b] * weights_[i][j];
        x = x + c * control_[i][j].x();
        y = y + c * control_[i][j].y();
        z = z + c * control_[i][j].z();
        w = w + c;
      }
  }

  int p_, q_;
  std::vector<FT> knots_u_, knots_v_;
  std::vector<std::vector<Point_3>> control_;
  std::vector<std::vector<FT>> weights_;
};

} // namespace Sweep_mesher_3

#endif
