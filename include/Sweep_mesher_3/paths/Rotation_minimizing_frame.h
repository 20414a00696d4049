// SPDX-License-Identifier: GPL-3.0-or-later
// The rotation-minimising frame (T, N, B) along a Sweep_path by the double-reflection method
// (Wang, Juttler, Zheng, Liu, ACM TOG 2008) on a fine uniform sampling in t; between samples,
// one more double-reflection step from the sample before, so the frame is continuous in t.
#ifndef SWEEP_MESHER_3_PATHS_ROTATION_MINIMIZING_FRAME_H
#define SWEEP_MESHER_3_PATHS_ROTATION_MINIMIZING_FRAME_H

#include <Sweep_mesher_3/paths/Sweep_path.h>
#include <optional>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Surfaces
/// The rotation-minimising frame (T, N, B) along a Sweep_path, the frame that turns least about
/// the tangent (no twist), by the double-reflection method (Wang, Juttler, Zheng, Liu, ACM TOG
/// 2008) on `samples` uniform steps in t; between samples, one more double-reflection step from
/// the sample before, so the frame is continuous in t. In double precision.
class Rotation_minimizing_frame {
public:
  using Point_3 = Path_kernel::Point_3;  ///< a point of the path
  using Vector_3 = Path_kernel::Vector_3;  ///< a vector of the frame
  /// The frame at one t.
  struct Frame {
    /** @{ */
    /// The unit tangent, normal and binormal: orthonormal, right-handed, B = T x N.
    Vector_3 T, N, B;  // orthonormal, right-handed: B = T x N
    /** @} */
  };

  /// The frame of `path`. `initial_normal`: N at t = 0, projected orthogonal to T(0); without
  /// it, the co-ordinate axis least aligned with T(0), projected. `samples` (at least 1): the
  /// uniform steps in t of the double reflection.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when the path is not finite or the
  /// initial normal is not finite or is parallel to T(0).
  explicit Rotation_minimizing_frame(Sweep_path path, std::optional<Vector_3> initial_normal = std::nullopt,
                                     std::size_t samples = 2048)
    : path_(std::move(path)), samples_(std::max<std::size_t>(samples, 1))
  {
    tiny_chord_ = 1e-6 * path_.length() / double(samples_);
    const Vector_3 t0 = path_.tangent(0);
    if (!internal::finite(t0)) internal::path_error("rotation-minimising frame: the path's tangent at t = 0 is not finite");
    Vector_3 n;
    if (initial_normal) {
      if (!internal::finite(*initial_normal))
        internal::path_error("rotation-minimising frame: the initial normal is NaN or infinite");
      n = *initial_normal - (*initial_normal * t0) * t0;
      if (!(internal::norm(n) > 1e-9 * internal::norm(*initial_normal)))
        internal::path_error("rotation-minimising frame: the initial normal is parallel to the path's tangent");
    } else {
      const Vector_3 axes[3] = {Vector_3(1, 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1)};
      int best = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(axes[i] * t0) < std::abs(axes[best] * t0)) best = i;
      n = axes[best] - (axes[best] * t0) * t0;
    }
    x_.resize(samples_ + 1);
    t_.resize(samples_ + 1);
    r_.resize(samples_ + 1);
    x_[0] = path_.point(0);
    t_[0] = t0;
    r_[0] = n / internal::norm(n);
    for (std::size_t i = 1; i <= samples_; ++i) {
      x_[i] = path_.point(double(i) / double(samples_));
      t_[i] = path_.tangent(double(i) / double(samples_));
      if (!internal::finite(x_[i]) || !internal::finite(t_[i]))
        internal::path_error("rotation-minimising frame: the path is not finite at t = " +
                             std::to_string(double(i) / double(samples_)));
      r_[i] = reflect(x_[i - 1], t_[i - 1], r_[i - 1], x_[i], t_[i]);
    }
  }

  /// The frame at t (beyond [0,1], continued from the end samples).
  Frame operator()(double t) const {
    const double scaled = t * double(samples_);
    const std::size_t i = scaled <= 0 ? 0 : std::min(std::size_t(scaled), samples_);
    const Vector_3 T = path_.tangent(t);
    const Vector_3 r = reflect(x_[i], t_[i], r_[i], path_.point(t), T);
    Vector_3 N = r - (r * T) * T;
    N = N / internal::norm(N);
    return Frame{T, N, CGAL::cross_product(T, N)};
  }

  const Sweep_path& path() const { return path_; }  ///< the path
  std::size_t samples() const { return samples_; }  ///< the uniform steps in t

private:
  // One double-reflection step: the reference vector r0 at (x0, t0) carried to (x1, t1).
  // A chord much shorter than the sampling step has a direction ruined by rounding: use its
  // limit, the mean tangent, instead.
  Vector_3 reflect(const Point_3& x0, const Vector_3& t0, const Vector_3& r0, const Point_3& x1,
                   const Vector_3& t1) const {
    Vector_3 v1 = x1 - x0;
    if (v1.squared_length() < tiny_chord_ * tiny_chord_) v1 = t0 + t1;
    const double c1 = v1.squared_length();
    if (c1 == 0) return r0;
    const Vector_3 rl = r0 - (2 * (v1 * r0) / c1) * v1;
    const Vector_3 tl = t0 - (2 * (v1 * t0) / c1) * v1;
    const Vector_3 v2 = t1 - tl;
    const double c2 = v2.squared_length();
    if (c2 <= 1e-30) return rl;
    return rl - (2 * (v2 * rl) / c2) * v2;
  }

  Sweep_path path_;
  std::size_t samples_;
  double tiny_chord_;
  std::vector<Point_3> x_;
  std::vector<Vector_3> t_, r_;
};

} // namespace Sweep_mesher_3

#endif
