// SPDX-License-Identifier: GPL-3.0-or-later
// Quality-guarded smoothing of an all-quad cap mesh in its (u,v) plane, judged on the surface:
// smart Laplacian sweeps, then a pattern search that raises the worst Verdict scaled Jacobian
// (3D) around each poor node. A move that folds a quad in (u,v) is never kept.
#ifndef SWEEP_MESHER_3_INTERNAL_QUAD_SMOOTHING_H
#define SWEEP_MESHER_3_INTERNAL_QUAD_SMOOTHING_H

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

using Uv_2 = std::array<double, 2>;
using Xyz_3 = std::array<double, 3>;

// A quad mesh in double: (u,v) and surface point per node, quads counter-clockwise in (u,v).
struct Quad_cap_work_mesh {
  std::vector<Uv_2> uv;
  std::vector<Xyz_3> xyz;
  std::vector<bool> fixed;
  std::vector<std::array<int, 4>> quads;
};

inline Xyz_3 sub3(const Xyz_3& a, const Xyz_3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Xyz_3 add3(const Xyz_3& a, const Xyz_3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Xyz_3 cross3(const Xyz_3& a, const Xyz_3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot3(const Xyz_3& a, const Xyz_3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm3(const Xyz_3& a) { return std::sqrt(dot3(a, a)); }

// Verdict's quad scaled Jacobian, signed against the quad's own centre normal.
inline double quad_scaled_jacobian(const Xyz_3& p0, const Xyz_3& p1, const Xyz_3& p2,
                                   const Xyz_3& p3)
{
  const Xyz_3 L[4] = {sub3(p1, p0), sub3(p2, p1), sub3(p3, p2), sub3(p0, p3)};
  const Xyz_3 n = cross3(add3(L[0], sub3(p2, p3)), add3(L[1], sub3(p3, p0)));
  const double nn = norm3(n);
  double l[4];
  for (int k = 0; k < 4; ++k) l[k] = norm3(L[k]);
  if (!(nn > 0) || !(l[0] > 0) || !(l[1] > 0) || !(l[2] > 0) || !(l[3] > 0)) return -1;
  double worst = 1;
  for (int k = 0; k < 4; ++k) {
    const int prev = (k + 3) % 4;
    worst = std::min(worst, dot3(n, cross3(L[prev], L[k])) / (nn * l[prev] * l[k]));
  }
  return worst;
}

// The smallest sine of the four (u,v) corner angles, negative at a folded corner.
inline double uv_min_corner_sine(const Uv_2& p0, const Uv_2& p1, const Uv_2& p2, const Uv_2& p3)
{
  const Uv_2* p[4] = {&p0, &p1, &p2, &p3};
  double worst = 1;
  for (int k = 0; k < 4; ++k) {
    const Uv_2& c = *p[k];
    const Uv_2& a = *p[(k + 1) % 4];
    const Uv_2& b = *p[(k + 3) % 4];
    const double ax = a[0] - c[0], ay = a[1] - c[1], bx = b[0] - c[0], by = b[1] - c[1];
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    if (!(la > 0) || !(lb > 0)) return -1;
    worst = std::min(worst, (ax * by - ay * bx) / (la * lb));
  }
  return worst;
}

// True when every (u,v) corner of the quad has positive signed area.
inline bool uv_positive_corners(const Uv_2& p0, const Uv_2& p1, const Uv_2& p2, const Uv_2& p3)
{
  const Uv_2* p[4] = {&p0, &p1, &p2, &p3};
  for (int k = 0; k < 4; ++k) {
    const Uv_2& c = *p[k];
    const Uv_2& a = *p[(k + 1) % 4];
    const Uv_2& b = *p[(k + 3) % 4];
    if (!((a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]) > 0)) return false;
  }
  return true;
}

// The quality the smoother maximizes: the 3D scaled Jacobian of a quad valid in (u,v), and
// below -1 (ordered by how badly it folds) for one that is not, so untangling comes first.
inline double cap_quad_quality(const Quad_cap_work_mesh& m, const std::array<int, 4>& q)
{
  const Uv_2 &a = m.uv[q[0]], &b = m.uv[q[1]], &c = m.uv[q[2]], &d = m.uv[q[3]];
  if (!uv_positive_corners(a, b, c, d)) return -1.0 + std::min(0.0, uv_min_corner_sine(a, b, c, d)) - 1e-9;
  return quad_scaled_jacobian(m.xyz[q[0]], m.xyz[q[1]], m.xyz[q[2]], m.xyz[q[3]]);
}

template <class Evaluate>  // Evaluate: (u, v) -> Xyz_3 on the surface
class Quad_cap_smoother {
public:
  Quad_cap_smoother(Quad_cap_work_mesh& m, const Evaluate& evaluate)
    : m_(m), evaluate_(evaluate), incident_(m.uv.size())
  {
    for (std::size_t f = 0; f < m.quads.size(); ++f)
      for (int k = 0; k < 4; ++k) incident_[m.quads[f][k]].push_back({int(f), k});
  }

  // With min_edge > 0, no move makes an edge at the node shorter than min_edge in 3D (the
  // scaled Jacobian alone does not see an edge that collapses).
  void run(int laplacian_sweeps, int optimization_sweeps, double target_quality, double min_edge = 0)
  {
    min_edge_ = min_edge;
    for (int s = 0; s < laplacian_sweeps; ++s)
      for (std::size_t v = 0; v < m_.uv.size(); ++v)
        if (!m_.fixed[v]) laplacian_step(int(v));
    for (int s = 0; s < optimization_sweeps; ++s) {
      bool moved = false;
      for (std::size_t v = 0; v < m_.uv.size(); ++v)
        if (!m_.fixed[v] && local_min(int(v)) < target_quality) moved |= optimize(int(v));
      if (!moved) break;
    }
  }

private:
  double local_min(int v) const {
    double worst = 2;
    for (const auto& fc : incident_[v]) worst = std::min(worst, cap_quad_quality(m_, m_.quads[fc.first]));
    return worst;
  }

  // Local worst quality with node v at `uv` (evaluating the surface there), restoring v after.
  double trial(int v, const Uv_2& uv, Xyz_3& xyz) {
    const Uv_2 old_uv = m_.uv[v];
    const Xyz_3 old_xyz = m_.xyz[v];
    m_.uv[v] = uv;
    m_.xyz[v] = xyz = evaluate_(uv[0], uv[1]);
    double q = local_min(v);
    if (min_edge_ > 0)
      for (const auto& fc : incident_[v])
        for (int side : {1, 3})
          if (norm3(sub3(m_.xyz[m_.quads[fc.first][(fc.second + side) % 4]], xyz)) < min_edge_) q = -3;
    m_.uv[v] = old_uv;
    m_.xyz[v] = old_xyz;
    return q;
  }

  // Moves v towards the mean of its edge neighbours if that keeps the local worst quality
  // (or at least 0.5 of it): the mean is affine invariant, so (u,v) or scaled (u,v) agree.
  void laplacian_step(int v) {
    Uv_2 mean = {0, 0};
    int count = 0;
    for (const auto& fc : incident_[v]) {
      const auto& q = m_.quads[fc.first];
      for (int side : {1, 3}) {
        const Uv_2& p = m_.uv[q[(fc.second + side) % 4]];
        mean[0] += p[0]; mean[1] += p[1]; ++count;
      }
    }
    mean[0] /= count; mean[1] /= count;
    const double before = local_min(v);
    const double floor = std::min(before, 0.5);
    for (double t : {1.0, 0.5}) {
      const Uv_2 uv = {m_.uv[v][0] + t * (mean[0] - m_.uv[v][0]),
                       m_.uv[v][1] + t * (mean[1] - m_.uv[v][1])};
      Xyz_3 xyz;
      if (trial(v, uv, xyz) >= floor) {
        m_.uv[v] = uv;
        m_.xyz[v] = xyz;
        return;
      }
    }
  }

  // Pattern search along the edges to the neighbours (scale and affine invariant) that keeps
  // the best local worst quality; returns whether v moved.
  bool optimize(int v) {
    std::vector<Uv_2> directions;
    for (const auto& fc : incident_[v]) {
      const auto& q = m_.quads[fc.first];
      for (int side : {1, 2, 3}) {
        const Uv_2& p = m_.uv[q[(fc.second + side) % 4]];
        const Uv_2 d = {p[0] - m_.uv[v][0], p[1] - m_.uv[v][1]};
        directions.push_back(d);
        directions.push_back({-d[0], -d[1]});
      }
    }
    double best = local_min(v);
    bool moved = false;
    for (double t = 0.25; t > 0.01; t *= 0.5) {
      for (int round = 0; round < 4; ++round) {
        Uv_2 best_uv = m_.uv[v];
        Xyz_3 best_xyz = m_.xyz[v];
        bool improved = false;
        for (const Uv_2& d : directions) {
          const Uv_2 uv = {m_.uv[v][0] + t * d[0], m_.uv[v][1] + t * d[1]};
          Xyz_3 xyz;
          const double q = trial(v, uv, xyz);
          if (q > best + 1e-12) { best = q; best_uv = uv; best_xyz = xyz; improved = true; }
        }
        if (!improved) break;
        m_.uv[v] = best_uv;
        m_.xyz[v] = best_xyz;
        moved = true;
      }
    }
    return moved;
  }

  Quad_cap_work_mesh& m_;
  const Evaluate& evaluate_;
  std::vector<std::vector<std::pair<int, int>>> incident_;  // (quad, corner) per node
  double min_edge_ = 0;
};

template <class Evaluate>
void smooth_quad_cap(Quad_cap_work_mesh& m, const Evaluate& evaluate, int laplacian_sweeps = 5,
                     int optimization_sweeps = 6, double target_quality = 0.6, double min_edge = 0)
{
  Quad_cap_smoother<Evaluate>(m, evaluate).run(laplacian_sweeps, optimization_sweeps, target_quality, min_edge);
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
