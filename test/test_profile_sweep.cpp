// SPDX-License-Identifier: GPL-3.0-or-later
// Profile sweeps: arc-length paths, the rotation-minimising frame, twist, profile laws and node
// distributions, the consistency of the Sweep_volume_3 they build, and the built-in cases.
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/paths/Profile_cap.h>

#include <sweep_mesh/Builtin_cases.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <algorithm>
#include <cmath>

using namespace Sweep_mesher_3;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using P2 = Path_kernel::Point_2;
using P3 = Path_kernel::Point_3;
using V3 = Path_kernel::Vector_3;

namespace {

const double pi = std::acos(-1.0);

double norm(const V3& v) { return std::sqrt(v.squared_length()); }
double dist(const P3& a, const P3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }
template <class P>
double dist3(const P& a, const P& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }

using test_support::expect_error;

// |c'(t)| by central differences equals the length everywhere; tangent() is its direction.
void expect_arc_length_parameterized(const Sweep_path& c, double tolerance) {
  const double h = 1e-6, L = c.length();
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.001 + 0.998 * k / 50.0;
    const V3 d = (c.point(t + h) - c.point(t - h)) / (2 * h);
    EXPECT_NEAR(norm(d) / L, 1.0, tolerance) << "t = " << t;
    EXPECT_NEAR(d * c.tangent(t) / norm(d), 1.0, 1e-9) << "t = " << t;
    EXPECT_NEAR(norm(c.tangent(t)), 1.0, 1e-14);
  }
  double chords = 0;
  for (int k = 0; k < 4000; ++k) chords += dist(c.point(k / 4000.0), c.point((k + 1) / 4000.0));
  EXPECT_NEAR(chords / L, 1.0, 1e-6);
}

void expect_orthonormal(const Rotation_minimizing_frame::Frame& f, const std::string& where) {
  EXPECT_NEAR(norm(f.T), 1, 1e-12) << where;
  EXPECT_NEAR(norm(f.N), 1, 1e-12) << where;
  EXPECT_NEAR(f.T * f.N, 0, 1e-12) << where;
  EXPECT_LT(norm(f.B - CGAL::cross_product(f.T, f.N)), 1e-12) << where;
}

// Every property a mesher relies on: cap nodes are the sides' ends, neighbouring sides share
// their edges along the sweep, loops correspond, holes run the other way.
template <class Kernel>
void expect_consistent_volume(const Sweep_volume_3<Kernel>& v, const std::string& name) {
  using FT = typename Kernel::FT;
  SCOPED_TRACE(name);
  ASSERT_NO_THROW(check_loop_correspondence<Kernel>(v.source.loops, v.target.loops));
  ASSERT_EQ(v.sides.size(), v.source.loops.size());
  ASSERT_EQ(v.chain_starts.size(), v.source.loops.size());
  for (std::size_t l = 0; l < v.sides.size(); ++l) {
    const auto& loop_s = v.source.loops[l];
    const auto& loop_t = v.target.loops[l];
    const std::size_t chains = v.sides[l].size();
    ASSERT_EQ(v.chain_starts[l].size(), chains);
    EXPECT_EQ(v.chain_starts[l][0], 0u);
    const double area = CGAL::to_double(twice_signed_area<Kernel>(loop_s));
    EXPECT_TRUE(l == 0 ? area > 0 : area < 0) << "loop " << l << " area " << area;
    for (std::size_t c = 0; c < chains; ++c) {
      const auto& side = v.sides[l][c];
      const std::size_t first = v.chain_starts[l][c];
      const std::size_t next = c + 1 < chains ? v.chain_starts[l][c + 1] : loop_s.size();
      ASSERT_EQ(side.source_s.size(), next - first + 1);
      ASSERT_EQ(side.target_s.size(), next - first + 1);
      EXPECT_TRUE(side.source_s.front() == FT(0) && side.source_s.back() == FT(1));
      EXPECT_TRUE(side.target_s.front() == FT(0) && side.target_s.back() == FT(1));
      for (std::size_t k = 0; k < side.source_s.size(); ++k) {
        if (k > 0) {
          EXPECT_TRUE(side.source_s[k - 1] < side.source_s[k]);
          EXPECT_TRUE(side.target_s[k - 1] < side.target_s[k]);
        }
        const std::size_t node = (first + k) % loop_s.size();
        const auto& uv_s = loop_s[node];
        const auto& uv_t = loop_t[node];
        EXPECT_LT(dist3(side.surface(side.source_s[k], FT(0)), v.source.surface(uv_s.x(), uv_s.y())), 1e-12)
            << "loop " << l << " chain " << c << " node " << k;
        EXPECT_LT(dist3(side.surface(side.target_s[k], FT(1)), v.target.surface(uv_t.x(), uv_t.y())), 1e-12)
            << "loop " << l << " chain " << c << " node " << k;
        EXPECT_TRUE(v.source.surface.domain().contains(uv_s.x(), uv_s.y()));
        EXPECT_TRUE(v.target.surface.domain().contains(uv_t.x(), uv_t.y()));
      }
      const auto& following = v.sides[l][(c + 1) % chains];
      for (double t : {0.0, 0.13, 0.5, 0.77, 1.0})
        EXPECT_LT(dist3(side.surface(FT(1), FT(t)), following.surface(FT(0), FT(t))), 1e-12)
            << "loop " << l << " chain " << c << " t " << t;
    }
  }
  const auto p0 = v.sides[0][0].surface(FT(0), FT(0));
  EXPECT_TRUE(std::isfinite(CGAL::to_double(p0.x())));
}

Profile_sweep_3 straight_square(std::size_t n, double length) {
  Profile_sweep_3 s;
  s.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, length));
  s.source = Profile(Profile_loop::polygon({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}, Node_distribution::uniform(n)));
  s.initial_normal = V3(1, 0, 0);
  return s;
}

// The regular n-gon of circumradius r, its first vertex at 90 degrees, counter-clockwise.
std::vector<P2> regular_polygon(int n, double r) {
  std::vector<P2> v;
  for (int k = 0; k < n; ++k) {
    const double a = pi / 2 + 2 * pi * k / n;
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return v;
}

// The point of the polygon `v` (closed) at the fraction s of its perimeter from v[0].
P2 polygon_point(const std::vector<P2>& v, double s) {
  double perimeter = 0;
  for (std::size_t i = 0; i < v.size(); ++i) perimeter += std::sqrt(CGAL::squared_distance(v[i], v[(i + 1) % v.size()]));
  double left = s * perimeter;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P2& a = v[i];
    const P2& b = v[(i + 1) % v.size()];
    const double edge = std::sqrt(CGAL::squared_distance(a, b));
    if (left <= edge || i + 1 == v.size()) {
      const double f = std::min(left / edge, 1.0);
      return P2((1 - f) * a.x() + f * b.x(), (1 - f) * a.y() + f * b.y());
    }
    left -= edge;
  }
  return v[0];
}

// A pentagon of circumradius 1 into a hexagon of circumradius 0.8 along a straight path of
// length 2, the pentagon's edges `segments` each, the hexagon's without counts.
Profile_sweep_3 pentagon_to_hexagon(std::size_t segments) {
  Profile_sweep_3 s;
  s.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 2));
  s.initial_normal = V3(1, 0, 0);
  s.source = Profile(Profile_loop::polygon(regular_polygon(5, 1), Node_distribution::uniform(segments)));
  s.target = Profile(Profile_loop::polygon(regular_polygon(6, 0.8)));
  return s;
}

// Every node of loop 0 at `end` on the polygon `v`, at the fraction of its edge that the
// edge's `per_edge[i]` uniform segments put it, each vertex exactly a node.
void expect_nodes_on_polygon(const Profile_sweep_map& map, Sweep_end end, const std::vector<P2>& v,
                             const std::vector<std::size_t>& per_edge) {
  const auto nodes = map.loop_nodes(0, end);
  const auto& starts = map.piece_start_nodes(0, end);
  ASSERT_EQ(starts.size(), v.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_EQ(starts[i], k) << "edge " << i;
    EXPECT_EQ(nodes.at(k), v[i]) << "vertex " << i;  // exactly
    const P2& a = v[i];
    const P2& b = v[(i + 1) % v.size()];
    for (std::size_t j = 0; j < per_edge[i]; ++j, ++k) {
      const double f = double(j) / double(per_edge[i]);
      EXPECT_LT(std::sqrt(CGAL::squared_distance(nodes.at(k), P2((1 - f) * a.x() + f * b.x(), (1 - f) * a.y() + f * b.y()))), 1e-14)
          << "edge " << i << " node " << j;
    }
  }
  EXPECT_EQ(k, nodes.size());
}

} // namespace

TEST(Sweep_path, every_kind_is_parameterized_by_arc_length) {
  const Sweep_path seg = Sweep_path::segment(P3(1, 2, 3), P3(4, 6, 3));
  EXPECT_DOUBLE_EQ(seg.length(), 5);
  EXPECT_EQ(seg.point(0), P3(1, 2, 3));
  EXPECT_EQ(seg.point(1), P3(4, 6, 3));
  expect_arc_length_parameterized(seg, 1e-9);

  const Sweep_path arc = Sweep_path::arc(P3(0, 0, 0), P3(2, 0, 0), V3(0, 0, 1), pi / 2);
  EXPECT_NEAR(arc.length(), pi, 1e-14);
  EXPECT_LT(dist(arc.point(1), P3(0, 2, 0)), 1e-15);
  EXPECT_LT(dist(arc.point(0.5), P3(std::sqrt(2.0), std::sqrt(2.0), 0)), 1e-15);
  expect_arc_length_parameterized(arc, 1e-8);

  // (2 cos(pi t/2), 2 sin(pi t/2), 3t), the elliptic case's helix.
  const Sweep_path helix = Sweep_path::helix(P3(0, 0, 0), V3(0, 0, 1), P3(2, 0, 0), 12, pi / 2);
  EXPECT_NEAR(helix.length(), std::sqrt(pi * pi + 9), 1e-13);
  for (double t : {0.0, 0.3, 1.0})
    EXPECT_LT(dist(helix.point(t), P3(2 * std::cos(pi * t / 2), 2 * std::sin(pi * t / 2), 3 * t)), 1e-14);
  expect_arc_length_parameterized(helix, 1e-8);

  // A natural spline through 9 points of a quarter circle of radius 1: passes through them,
  // its length close to pi/2, constant speed after the re-parameterization.
  std::vector<P3> points;
  for (int k = 0; k <= 8; ++k) points.emplace_back(std::cos(pi / 2 * k / 8), std::sin(pi / 2 * k / 8), 0.1 * k);
  const Sweep_path spline = Sweep_path::spline(points);
  EXPECT_LT(dist(spline.point(0), points.front()), 1e-14);
  EXPECT_LT(dist(spline.point(1), points.back()), 1e-12);
  for (const P3& p : points) {
    double best = 1e9;
    for (int k = 0; k <= 20000; ++k) best = std::min(best, dist(spline.point(k / 20000.0), p));
    EXPECT_LT(best, 1e-4);
  }
  EXPECT_NEAR(spline.length(), std::sqrt(pi * pi / 4 + 0.64), 2e-3);
  expect_arc_length_parameterized(spline, 1e-7);

  // Two points: the straight segment.
  const Sweep_path two = Sweep_path::spline({P3(0, 0, 0), P3(2, 0, 0)});
  EXPECT_NEAR(two.length(), 2, 1e-13);
  EXPECT_LT(dist(two.point(0.25), P3(0.5, 0, 0)), 1e-13);
}

TEST(Sweep_path, omega_matches_cases_md) {
  const Sweep_path omega = builtin_profile_sweep("omega").path;  // cases/omega.json
  const double a = std::sqrt(1.32), phi = std::atan2(0.8, a);
  EXPECT_NEAR(omega.length(), 2 * (2.2 - a) + 2 * 0.4 * (pi / 2 + phi) + (pi + 2 * phi), 1e-12);
  EXPECT_LT(dist(omega.point(0), P3(-2.2, 0, 0)), 1e-15);
  EXPECT_LT(dist(omega.point(1), P3(2.2, 0, 0)), 1e-12);
  EXPECT_LT(dist(omega.point(0.5), P3(0, 0, 2.2)), 1e-12);  // the top, by symmetry
  double top = -1, y = 0;
  for (int k = 0; k <= 10000; ++k) {
    const P3 p = omega.point(k / 10000.0);
    top = std::max(top, p.z());
    y = std::max(y, std::abs(p.y()));
  }
  EXPECT_NEAR(top, 2.2, 1e-7);
  EXPECT_EQ(y, 0);
  const auto joints = omega.joints();
  ASSERT_EQ(joints.size(), 4u);
  const P3 expected[4] = {P3(-a, 0, 0), P3(-0.821, 0, 0.629), P3(0.821, 0, 0.629), P3(a, 0, 0)};
  for (int j = 0; j < 4; ++j) {
    EXPECT_LT(dist(omega.point(joints[j]), expected[j]), 1e-3) << "joint " << j;
    // Tangent continuity: the tangents either side of each joint agree.
    EXPECT_LT(norm(omega.tangent(joints[j] - 1e-12) - omega.tangent(joints[j] + 1e-12)), 1e-9) << "joint " << j;
  }
  EXPECT_NEAR(dist(omega.point(joints[1]), P3(-a, 0, 0.4)), 0.4, 1e-12);
  EXPECT_NEAR(dist(omega.point(joints[1]), P3(0, 0, 1.2)), 1.0, 1e-12);
  expect_arc_length_parameterized(omega, 1e-8);
}

TEST(Rotation_minimizing_frame, orthonormal_and_constant_binormal_on_a_planar_path) {
  const Rotation_minimizing_frame rmf(builtin_profile_sweep("omega").path, V3(0, 0, 1), 1024);
  for (int k = 0; k <= 997; ++k) {
    const double t = k / 997.0;
    const auto f = rmf(t);
    expect_orthonormal(f, "t = " + std::to_string(t));
    EXPECT_LT(norm(f.B - V3(0, -1, 0)), 1e-12) << "t = " << t;
  }
}

TEST(Rotation_minimizing_frame, rotates_against_the_torsion_on_a_helix) {
  // Radius r, rise c per radian: torsion c / (r^2 + c^2). Relative to the Frenet frame, an
  // RMF turns by -torsion * arc length.
  const double r = 2, pitch = 12, c = pitch / (2 * pi), turn = 1.5 * pi;
  const Sweep_path helix = Sweep_path::helix(P3(0, 0, 0), V3(0, 0, 1), P3(r, 0, 0), pitch, turn);
  const Rotation_minimizing_frame rmf(helix, V3(0, 1, 1), 512);
  const double torsion = c / (r * r + c * c);
  double first = 0;
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 300.0, phi = turn * t;
    const auto f = rmf(t);
    expect_orthonormal(f, "t = " + std::to_string(t));
    const V3 normal(-std::cos(phi), -std::sin(phi), 0);
    const V3 binormal = CGAL::cross_product(f.T, normal);
    const double angle = std::atan2(f.N * binormal, f.N * normal);
    if (k == 0) first = angle;
    double turned = angle - first;
    turned -= 2 * pi * std::round((turned + torsion * helix.length() * t) / (2 * pi));
    EXPECT_NEAR(turned, -torsion * helix.length() * t, 1e-8) << "t = " << t;
  }
  // Between samples too: dN/dt has no component along B (no rotation about T).
  for (double t : {0.1234, 0.5001, 0.87654}) {
    const double h = 1e-5;
    const V3 dn = (rmf(t + h).N - rmf(t - h).N) / (2 * h);
    EXPECT_NEAR(dn * rmf(t).B, 0, 1e-7) << "t = " << t;
  }
}

TEST(Rotation_minimizing_frame, initial_normal_is_projected_and_frame_is_continuous) {
  std::vector<P3> pts = {P3(0, 0, 0), P3(1, 0.2, 0.1), P3(2, 1, 0.5), P3(2.5, 2, 1.5), P3(2, 3, 2)};
  const Rotation_minimizing_frame rmf(Sweep_path::spline(pts), V3(0.3, 0, 1), 256);
  const auto f0 = rmf(0);
  const V3 n = V3(0.3, 0, 1) - (V3(0.3, 0, 1) * f0.T) * f0.T;
  EXPECT_LT(norm(f0.N - n / norm(n)), 1e-12);
  // Across a sample (t = 100/256) and between samples, no jump.
  for (double t : {100.0 / 256, 0.5, 0.37}) {
    EXPECT_LT(norm(rmf(t - 1e-10).N - rmf(t + 1e-10).N), 1e-8) << "t = " << t;
    expect_orthonormal(rmf(t), "spline");
  }
  // A chosen normal when none is given.
  expect_orthonormal(Rotation_minimizing_frame(Sweep_path::spline(pts))(0.3), "chosen");
}

TEST(Profile_sweep, twist_at_one_equals_the_angle) {
  const Profile_sweep_map map(builtin_profile_sweep("elliptic"));
  const auto rmf = map.rotation_minimizing_frame()(1.0);
  const auto f = map.frame(1.0);
  EXPECT_NEAR(std::atan2(f.N * rmf.B, f.N * rmf.N), pi / 2, 1e-14);
  EXPECT_NEAR(norm(f.T - rmf.T), 0, 1e-15);
  const auto f0 = map.frame(0.0), r0 = map.rotation_minimizing_frame()(0.0);
  EXPECT_LT(norm(f0.N - r0.N), 1e-15);
  // A user twist function, quadratic.
  Profile_sweep_3 s = straight_square(2, 1);
  s.twist = [](double t) { return 0.7 * t * t; };
  const Profile_sweep_map m(s);
  EXPECT_NEAR(std::atan2(m.frame(0.5).N.y(), m.frame(0.5).N.x()), 0.7 * 0.25, 1e-14);
  EXPECT_LT(dist(m.point(1, 1, 0), P3(std::cos(0.7), std::sin(0.7), 1)), 1e-14);
}

TEST(Profile_sweep, elliptic_profile_is_a_circle_half_way) {
  const Profile_sweep_map map(builtin_profile_sweep("elliptic"));
  for (int k = 0; k < 50; ++k) {
    const double s = k / 50.0;
    const P2 p = map.profile_point(0, 0, s, 0.5);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.75, 1e-14) << "s = " << s;
    // In 3D: 0.75 from c(0.5), orthogonal to T.
    const P3 x = map.side_point(0, 0, s, 0.5);
    const P3 c = map.path().point(0.5);
    EXPECT_NEAR(dist(x, c), 0.75, 1e-13);
    EXPECT_NEAR((x - c) * map.frame(0.5).T, 0, 1e-13);
  }
  // The ends are the source and target ellipses, the target the source turned 90 degrees.
  EXPECT_LT(CGAL::squared_distance(map.profile_point(0, 0, 0, 0), P2(1, 0)), 1e-28);
  EXPECT_LT(CGAL::squared_distance(map.profile_point(0, 0, 0.25, 0), P2(0, 0.5)), 1e-28);
  EXPECT_LT(CGAL::squared_distance(map.profile_point(0, 0, 0.25, 1), P2(0, 1)), 1e-28);
  // The source nodes are uniform in arc length; the target's sit at the same s
  // (Node_spacing::as_source), so the target loop is the affine image of the source loop.
  {
    const auto nodes = map.loop_nodes(0, Sweep_end::source);
    double lo = 1e9, hi = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double d = std::sqrt(CGAL::squared_distance(nodes[i], nodes[(i + 1) % nodes.size()]));
      lo = std::min(lo, d), hi = std::max(hi, d);
    }
    EXPECT_LT(hi / lo, 1.02);
  }
  const Profile_sweep_map& same = map;
  EXPECT_EQ(same.node_parameters(0, 0, Sweep_end::source), same.node_parameters(0, 0, Sweep_end::target));
  const auto s0 = same.loop_nodes(0, Sweep_end::source), s1 = same.loop_nodes(0, Sweep_end::target);
  for (std::size_t i = 0; i < s0.size(); ++i) {
    EXPECT_NEAR(s1[i].x(), 0.5 * s0[i].x(), 1e-15);
    EXPECT_NEAR(s1[i].y(), 2 * s0[i].y(), 1e-15);
  }
}

TEST(Profile_sweep, nonplanar_caps_heights_and_vertical_sides) {
  const auto c = builtin_case<Epick>("nonplanar_caps");
  const auto& v = c.volume;
  for (double u : {-1.0, -0.3, 0.0, 0.55, 1.0})
    for (double w : {-1.0, 0.2, 1.0}) {
      const auto ps = v.source.surface(u, w);
      EXPECT_NEAR(ps.x(), u, 1e-15);
      EXPECT_NEAR(ps.y(), w, 1e-15);
      EXPECT_NEAR(ps.z(), 0.25 * (u * u - w * w), 1e-15);
      const auto pt = v.target.surface(u, w);
      EXPECT_NEAR(pt.x(), u, 1e-15);
      EXPECT_NEAR(pt.y(), w, 1e-15);
      EXPECT_NEAR(pt.z(), 2 + 0.15 * (2 - u * u - w * w), 1e-15);
    }
  // The target cap's derivative (central differences) matches the height's gradient.
  const auto du = v.target.surface.du(0.4, -0.2);
  EXPECT_NEAR(du.z(), -0.3 * 0.4, 1e-8);
  for (const auto& side : v.sides[0])
    for (double s : {0.0, 0.3, 0.9}) {
      const auto a = side.surface(s, 0), b = side.surface(s, 0.6), d = side.surface(s, 1);
      EXPECT_NEAR(a.x(), b.x(), 1e-15);
      EXPECT_NEAR(a.y(), d.y(), 1e-15);
      EXPECT_LT(a.z(), b.z());
    }
  EXPECT_EQ(v.source.loops[0].size(), 44u);
  EXPECT_EQ(v.levels.layers(), 6);
}

TEST(Profile_sweep, graded_box_source_grades_and_target_is_uniform) {
  const auto c = builtin_case<Epick>("graded_box");
  const auto& s = c.volume.source.loops[0];
  const auto& t = c.volume.target.loops[0];
  ASSERT_EQ(s.size(), 60u);
  ASSERT_EQ(t.size(), 60u);
  EXPECT_EQ(s[0], Epick::Point_2(0, 0));
  for (int k = 0; k < 4; ++k) EXPECT_EQ(s[c.cap_corners[k]], t[c.cap_corners[k]]);
  EXPECT_EQ(s[c.cap_corners[1]], Epick::Point_2(2, 0));
  EXPECT_EQ(s[c.cap_corners[2]], Epick::Point_2(2, 1));
  EXPECT_EQ(s[c.cap_corners[3]], Epick::Point_2(0, 1));
  const auto seg = [](const std::vector<Epick::Point_2>& loop, std::size_t i) {
    return std::sqrt(CGAL::squared_distance(loop[i], loop[(i + 1) % loop.size()]));
  };
  // Edges leaving (0,0) grow by 1.25 per segment, edges arriving shrink by 1.25.
  for (std::size_t i = 0; i + 1 < 60; ++i) {
    const bool edge_end = i == 19 || i == 29 || i == 49;
    if (edge_end) continue;
    const double ratio = seg(s, i + 1) / seg(s, i);
    EXPECT_NEAR(ratio, i < 30 ? 1.25 : 0.8, 1e-9) << "segment " << i;
    EXPECT_NEAR(seg(t, i), 0.1, 1e-12) << "segment " << i;
  }
  EXPECT_NEAR(seg(s, 0), 2 * 0.25 / (std::pow(1.25, 20) - 1), 1e-12);
  // Opposite edges carry the same grading: the TFI mesh lines are straight.
  for (std::size_t k = 0; k <= 20; ++k) EXPECT_NEAR(s[k].x(), s[(50 - k) % 60].x(), 1e-12);
  for (std::size_t k = 0; k <= 10; ++k) EXPECT_NEAR(s[20 + k].y(), s[(60 - k) % 60].y(), 1e-12);
  EXPECT_TRUE(c.structured_cap);
}

TEST(Profile_sweep, loops_are_oriented_and_keep_their_first_node) {
  // Outer clockwise and hole counter-clockwise as given: both reversed.
  Profile_sweep_3 s;
  s.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1));
  s.initial_normal = V3(1, 0, 0);
  // The first edge refined towards (-1,-1): it stays so when run backwards.
  s.source = Profile(Profile_loop::polygon({P2(-1, -1), P2(-1, 1), P2(1, 1), P2(1, -1)},
                                           {Node_distribution::graded(3, 2), Node_distribution::uniform(3),
                                            Node_distribution::uniform(3), Node_distribution::uniform(3)}),
                     {Profile_loop({Profile_piece::circle(P2(0, 0), 0.4, Node_distribution::uniform(8))})});
  const Profile_sweep_map map(s);
  EXPECT_TRUE(map.reversed(0));
  EXPECT_TRUE(map.reversed(1));
  const auto outer = map.loop_nodes(0, Sweep_end::source);
  ASSERT_EQ(outer.size(), 12u);
  EXPECT_EQ(outer[0], P2(-1, -1));
  EXPECT_EQ(outer[3], P2(1, -1));  // now counter-clockwise
  EXPECT_EQ(outer[9], P2(-1, 1));
  EXPECT_NEAR(outer[10].y(), -1.0 / 7, 1e-15);
  EXPECT_NEAR(outer[11].y(), -5.0 / 7, 1e-15);
  const auto hole = map.loop_nodes(1, Sweep_end::source);
  EXPECT_EQ(hole[0], P2(0.4, 0));
  EXPECT_LT(hole[2].y(), 0);  // clockwise: from (0.4, 0) down first
  const auto v = make_sweep_volume<Epick>(s);
  expect_consistent_volume(v, "reversed");
  EXPECT_GT(CGAL::to_double(twice_signed_area<Epick>(v.source.loops[0])), 0);
  EXPECT_LT(CGAL::to_double(twice_signed_area<Epick>(v.source.loops[1])), 0);
}

TEST(Profile_sweep, element_size_and_even_loops) {
  Profile_sweep_3 s = straight_square(0, 1);
  s.source = Profile(Profile_loop::polygon({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)},
                                           {Node_distribution::uniform(), Node_distribution::uniform(3),
                                            Node_distribution::uniform(), Node_distribution::uniform(4)}));
  s.element_size = 0.2;
  Profile_sweep_map odd(s);
  EXPECT_EQ(odd.loop_nodes(0, Sweep_end::source).size(), 17u);
  s.even_loops = true;
  Profile_sweep_map even(s);
  EXPECT_EQ(even.loop_nodes(0, Sweep_end::source).size(), 18u);
  EXPECT_EQ(even.node_parameters(0, 1, Sweep_end::source).size(), 4u);  // given counts kept
  EXPECT_EQ(even.node_parameters(0, 3, Sweep_end::source).size(), 5u);
  s.element_size = 0;
  expect_error([&] { Profile_sweep_map m(s); }, Error_code::invalid_argument, "no node count");
  // Polar piece spread by arc length: equal chords (to the table's accuracy).
  Profile_sweep_3 p = straight_square(1, 1);
  p.source = Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double f) { return 1 + 0.3 * std::cos(3 * f); },
                                                        Node_distribution::uniform(60))}));
  const auto nodes = Profile_sweep_map(p).loop_nodes(0, Sweep_end::source);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double d = std::sqrt(CGAL::squared_distance(nodes[i], nodes[(i + 1) % nodes.size()]));
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_LT(hi / lo, 1.01);
}

TEST(Profile_sweep, scale_and_blend_laws) {
  Profile_sweep_3 s = straight_square(4, 2);
  s.scale = linear_law(1, 0.5);
  s.target = Profile(Profile_loop::polygon({P2(0, 0), P2(2, 0), P2(2, 2), P2(0, 2)}, Node_distribution::uniform(4)));
  s.blend = [](double t) { return t * t; };
  const Profile_sweep_map map(s);
  // At t = 0.5: scale 0.75, w = 0.25, so corner (1,1) -> 0.75 * 1.25 (1,1).
  const P2 p = map.profile_point(0, 1, 1.0, 0.5);
  EXPECT_NEAR(p.x(), 0.9375, 1e-15);
  EXPECT_NEAR(p.y(), 0.9375, 1e-15);
  // The target cap's loop is the target profile scaled by scale(1).
  const auto target = map.loop_nodes(0, Sweep_end::target);
  EXPECT_EQ(target[8], P2(1, 1));
  expect_consistent_volume(make_sweep_volume<Epick>(s), "scaled blend");
}

// A pentagon into a hexagon, the refusal of issue 15: one linking side, parameterised by arc
// length at both ends; each end's corners are nodes; the sides are the blend at equal arc length.
TEST(Profile_sweep, a_pentagon_blends_into_a_hexagon_by_arc_length) {
  const Profile_sweep_3 s = pentagon_to_hexagon(6);
  const Profile_sweep_map map(s);
  ASSERT_TRUE(map.blended_by_arc_length(0));
  EXPECT_EQ(map.number_of_pieces(0), 1u);
  EXPECT_EQ(map.chain_starts(0), std::vector<std::size_t>{0});
  EXPECT_EQ(map.user_loop(0, Sweep_end::source).size(), 5u);
  EXPECT_EQ(map.user_loop(0, Sweep_end::target).size(), 6u);
  // 30 segments given on the source; the hexagon's equal edges take 5 each.
  expect_nodes_on_polygon(map, Sweep_end::source, regular_polygon(5, 1), std::vector<std::size_t>(5, 6));
  expect_nodes_on_polygon(map, Sweep_end::target, regular_polygon(6, 0.8), std::vector<std::size_t>(6, 5));
  // Equal edges at both ends (to rounding: the vertices come from cos and sin): node k at
  // s = k/30 at both.
  const auto& ss = map.node_parameters(0, 0, Sweep_end::source);
  const auto& ts = map.node_parameters(0, 0, Sweep_end::target);
  ASSERT_EQ(ss.size(), 31u);
  for (std::size_t k = 0; k <= 30; ++k) {
    EXPECT_NEAR(ss[k], k / 30.0, 1e-13);
    EXPECT_NEAR(ts[k], k / 30.0, 1e-13);
  }
  // P_t(s) = (1 - t) pentagon(s) + t hexagon(s), by arc length, and the side over it (to the
  // rounding of the perimeters, summed here and in the map in other orders).
  for (double t : {0.0, 0.3, 0.5, 1.0})
    for (int m = 0; m <= 60; ++m) {
      const double u = m / 60.0 + (m % 7) * 1e-3;
      const P2 a = polygon_point(regular_polygon(5, 1), std::min(u, 1.0)), b = polygon_point(regular_polygon(6, 0.8), std::min(u, 1.0));
      const P2 expected((1 - t) * a.x() + t * b.x(), (1 - t) * a.y() + t * b.y());
      EXPECT_LT(std::sqrt(CGAL::squared_distance(map.profile_point(0, 0, std::min(u, 1.0), t), expected)), 1e-13)
          << "t " << t << " s " << u;
      EXPECT_LT(dist(map.side_point(0, 0, std::min(u, 1.0), t), P3(expected.x(), expected.y(), 2 * t)), 1e-13);
    }
  expect_consistent_volume(make_sweep_volume<Epick>(s), "pentagon into hexagon");
  expect_consistent_volume(make_sweep_volume<Epeck>(s), "pentagon into hexagon, Epeck");
}

// Unequal edges, counts from the element size: each end spreads the loop's count over its own
// edges in proportion to their lengths (within one segment), at least one each, corners exact.
TEST(Profile_sweep, each_end_spreads_the_loop_count_over_its_own_pieces) {
  const std::vector<P2> source{P2(-1, -0.5), P2(1.5, -0.5), P2(1.2, 0.4), P2(0, 1), P2(-1.1, 0.5)};
  const std::vector<P2> target{P2(-0.8, -0.8), P2(0.2, -0.9), P2(0.9, -0.7), P2(1, 0.6), P2(0.1, 0.7), P2(-0.7, 0.2)};
  Profile_sweep_3 s = pentagon_to_hexagon(0);
  s.source = Profile(Profile_loop::polygon(source));
  s.target = Profile(Profile_loop::polygon(target));
  s.element_size = 0.13;
  s.even_loops = true;
  const Profile_sweep_map map(s);
  ASSERT_TRUE(map.blended_by_arc_length(0));
  const auto perimeter = [](const std::vector<P2>& v) {
    double p = 0;
    for (std::size_t i = 0; i < v.size(); ++i) p += std::sqrt(CGAL::squared_distance(v[i], v[(i + 1) % v.size()]));
    return p;
  };
  const std::size_t n = map.loop_nodes(0, Sweep_end::source).size();
  EXPECT_EQ(n % 2, 0u);
  EXPECT_NEAR(double(n), 0.5 * (perimeter(source) + perimeter(target)) / 0.13, 1.5);  // rounded, then made even
  for (const auto end : {Sweep_end::source, Sweep_end::target}) {
    const auto& v = end == Sweep_end::source ? source : target;
    const auto& starts = map.piece_start_nodes(0, end);
    ASSERT_EQ(starts.size(), v.size());
    std::vector<std::size_t> per_edge;
    for (std::size_t i = 0; i < v.size(); ++i) {
      per_edge.push_back((i + 1 < v.size() ? starts[i + 1] : n) - starts[i]);
      const double edge = std::sqrt(CGAL::squared_distance(v[i], v[(i + 1) % v.size()]));
      EXPECT_GE(per_edge.back(), 1u);
      EXPECT_LT(std::abs(double(per_edge.back()) - double(n) * edge / perimeter(v)), 1.0) << "edge " << i;
    }
    expect_nodes_on_polygon(map, end, v, per_edge);
  }
  expect_consistent_volume(make_sweep_volume<Epick>(s), "unequal edges");
  // Given in full at the target instead (7 + 1 + 1 + 1 + 1 + 1 = 12): the source splits 12.
  s.target = Profile(Profile_loop::polygon(target, {Node_distribution::uniform(7), Node_distribution::uniform(1),
                                                    Node_distribution::uniform(1), Node_distribution::uniform(1),
                                                    Node_distribution::uniform(1), Node_distribution::uniform(1)}));
  const Profile_sweep_map given(s);
  EXPECT_EQ(given.loop_nodes(0, Sweep_end::source).size(), 12u);
  EXPECT_EQ(given.piece_start_nodes(0, Sweep_end::target), (std::vector<std::size_t>{0, 7, 8, 9, 10, 11}));
}

// Blend_by::arc_length on loops of as many pieces, and a loop given clockwise at both ends:
// oriented, its first vertex kept, the user's pieces reversed.
TEST(Profile_sweep, arc_length_on_request_and_clockwise_loops) {
  Profile_sweep_3 s = straight_square(4, 1);
  s.target = Profile(Profile_loop::polygon({P2(0, 0), P2(3, 0), P2(3, 1), P2(0, 1)}));
  s.blend_by = Blend_by::arc_length;
  const Profile_sweep_map map(s);
  ASSERT_TRUE(map.blended_by_arc_length(0));
  // 16 segments: the rectangle's perimeter 8 takes 6, 2, 6, 2.
  expect_nodes_on_polygon(map, Sweep_end::target, {P2(0, 0), P2(3, 0), P2(3, 1), P2(0, 1)}, {6, 2, 6, 2});
  // By piece (the default for as many pieces), the rectangle's edges take 4 each.
  s.blend_by = Blend_by::automatic;
  EXPECT_FALSE(Profile_sweep_map(s).blended_by_arc_length(0));

  Profile_sweep_3 cw = pentagon_to_hexagon(6);
  auto pentagon = regular_polygon(5, 1), hexagon = regular_polygon(6, 0.8);
  std::reverse(pentagon.begin() + 1, pentagon.end());
  std::reverse(hexagon.begin() + 1, hexagon.end());
  cw.source = Profile(Profile_loop::polygon(pentagon, Node_distribution::uniform(6)));
  cw.target = Profile(Profile_loop::polygon(hexagon));
  const Profile_sweep_map oriented(cw);
  EXPECT_TRUE(oriented.reversed(0));
  expect_nodes_on_polygon(oriented, Sweep_end::source, regular_polygon(5, 1), std::vector<std::size_t>(5, 6));
  expect_nodes_on_polygon(oriented, Sweep_end::target, regular_polygon(6, 0.8), std::vector<std::size_t>(6, 5));
}

TEST(Builtin_cases, every_case_constructs_consistently_and_near_the_paper_count) {
  const auto names = builtin_case_names();
  EXPECT_EQ(names.front(), "twisted_squares");
  EXPECT_EQ(names.size(), 12u);
  for (const auto& name : names) {
    if (name == "power_chain") {  // the assembly: test_assembly.cpp
      EXPECT_TRUE(is_builtin_assembly(name));
      continue;
    }
    EXPECT_FALSE(is_builtin_assembly(name)) << name;
    const auto c = builtin_case<Epick>(name);
    EXPECT_EQ(c.name, name);
    EXPECT_FALSE(c.about.empty());
    expect_consistent_volume(c.volume, name);
    const auto& loops = c.volume.source.loops;
    const int layers = c.volume.levels.layers();
    if (c.structured_cap) {
      ASSERT_EQ(loops.size(), 1u);
      const std::size_t n = loops[0].size();
      const auto& k = c.cap_corners;
      EXPECT_TRUE(k[0] < k[1] && k[1] < k[2] && k[2] < k[3] && k[3] < n) << name;
      EXPECT_EQ(k[2] - k[1], n - k[3] + k[0]) << name;  // opposite sides: the same counts
      EXPECT_EQ(k[1] - k[0], k[3] - k[2]) << name;
      const std::size_t hexes = (k[1] - k[0]) * (k[2] - k[1]) * std::size_t(layers);
      if (c.paper_hexes) {
        EXPECT_EQ(hexes, c.paper_hexes) << name;
      }
      // The loop turns left at the four corners and nowhere else.
      for (std::size_t i = 0; i < n; ++i) {
        const auto& a = loops[0][(i + n - 1) % n];
        const auto& b = loops[0][i];
        const auto& d = loops[0][(i + 1) % n];
        const double turn = CGAL::to_double((b.x() - a.x()) * (d.y() - b.y()) - (b.y() - a.y()) * (d.x() - b.x()));
        const bool corner = std::find(k.begin(), k.end(), i) != k.end();
        if (corner) EXPECT_GT(turn, 1e-8) << name << " node " << i;
        else EXPECT_NEAR(turn, 0, 1e-14) << name << " node " << i;
      }
    } else {
      EXPECT_GT(c.element_size, 0) << name;
      for (const auto& loop : loops) EXPECT_EQ(loop.size() % 2, 0u) << name;
      double area = 0;
      for (const auto& loop : loops) area += 0.5 * twice_signed_area<Epick>(loop);
      const double estimate = area / (c.element_size * c.element_size) * layers;
      if (c.paper_hexes) {
        EXPECT_NEAR(estimate / double(c.paper_hexes), 1.0, 0.1) << name << ": about " << estimate << " hexes";
      }
      // Boundary spacing close to the element size.
      const double perimeter_nodes = double(loops[0].size());
      double perimeter = 0;
      for (std::size_t i = 0; i < loops[0].size(); ++i)
        perimeter += std::sqrt(CGAL::squared_distance(loops[0][i], loops[0][(i + 1) % loops[0].size()]));
      EXPECT_NEAR(perimeter / perimeter_nodes / c.element_size, 1.0, 0.1) << name;
    }
    // The spine is the path through the caps' (u,v) origins (lifted by h_T(0,0) = 0.3 in
    // nonplanar_caps).
    const auto& v = c.volume;
    EXPECT_LT(dist3(v.spine(0), v.source.surface(0, 0)), 1e-12) << name;
    EXPECT_NEAR(dist3(v.spine(1), v.target.surface(0, 0)), name == "nonplanar_caps" ? 0.3 : 0.0, 1e-12) << name;
  }
  EXPECT_EQ(builtin_case<Epick>("omega_equidistant").edge_nodes, Edge_nodes::equidistant);
  EXPECT_EQ(builtin_case<Epick>("omega").edge_nodes, Edge_nodes::follow);
  // twisted_block: the square [0,1]^2 at z = 0, turned a quarter about its centre at z = 2.
  const auto block = builtin_case<Epick>("twisted_block");
  const auto& uv = block.volume.source.loops[0][block.cap_corners[1]];
  const auto corner = block.volume.source.surface(uv.x(), uv.y());
  EXPECT_LT(dist3(corner, Epick::Point_3(1, 0, 0)), 1e-15);
  const auto top = block.volume.target.surface(uv.x(), uv.y());
  EXPECT_LT(dist3(top, Epick::Point_3(1, 1, 2)), 1e-12);
}

TEST(Builtin_cases, exact_kernel_straight_extrusion_is_exact) {
  Profile_sweep_3 s = straight_square(4, 1);
  s.levels = Level_distribution::uniform(4);
  const auto v = make_sweep_volume<Epeck>(s);
  expect_consistent_volume(v, "Epeck extrusion");
  using FT = Epeck::FT;
  const auto& side = v.sides[0][0];
  EXPECT_TRUE(side.surface(FT(0.25), FT(0.5)) == Epeck::Point_3(FT(0.25), FT(0), FT(0.5)));
  const auto& uv = v.source.loops[0][5];
  EXPECT_TRUE(v.source.surface(uv.x(), uv.y()) == v.sides[0][1].surface(v.sides[0][1].source_s[1], FT(0)));
  EXPECT_TRUE(v.source.surface.du(FT(0.3), FT(0.2)) == Epeck::Vector_3(1, 0, 0));
  EXPECT_TRUE(v.source.surface.dv(FT(0.3), FT(0.2)) == Epeck::Vector_3(0, 1, 0));
  expect_consistent_volume(builtin_case<Epeck>("twisted_squares").volume, "Epeck twisted_squares");
}

TEST(Errors, bad_paths_profiles_and_names_are_reported) {
  const double nan = std::nan("");
  expect_error([] { builtin_case<Epick>("no_such_case"); }, Error_code::invalid_argument, "no_such_case");
  expect_error([] { builtin_case<Epick>("no_such_case"); }, Error_code::invalid_argument, "concave_target");
  expect_error([] { builtin_case<Epick>("no_such_case"); }, Error_code::invalid_argument, "power_chain");
  expect_error([] { builtin_case<Epick>("power_chain"); }, Error_code::invalid_argument, "read it with builtin_assembly");
  EXPECT_FALSE(is_builtin_assembly("no_such_case"));
  expect_error([&] { Sweep_path::segment(P3(0, 0, 0), P3(nan, 0, 1)); }, Error_code::invalid_argument, "NaN");
  expect_error([] { Sweep_path::segment(P3(1, 1, 1), P3(1, 1, 1)); }, Error_code::invalid_argument, "zero length");
  expect_error([] { Sweep_path::spline({P3(1, 1, 1)}); }, Error_code::invalid_argument, "at least 2 points");
  expect_error([] { Sweep_path::spline({P3(0, 0, 0), P3(1, 0, 0), P3(1, 0, 0)}); }, Error_code::invalid_argument,
               "coincide");
  expect_error([&] { Sweep_path::spline({P3(0, 0, 0), P3(1, nan, 0)}); }, Error_code::invalid_argument, "point 1");
  expect_error([] {
    Sweep_path::composite({Sweep_path::segment(P3(0, 0, 0), P3(1, 0, 0)), Sweep_path::segment(P3(1, 0.1, 0), P3(2, 0, 0))});
  }, Error_code::invalid_argument, "piece 0 ends at");
  expect_error([] { Sweep_path::arc(P3(0, 0, 0), P3(1, 0, 1), V3(0, 0, 1), 1); }, Error_code::invalid_argument,
               "not orthogonal");
  expect_error([] { Sweep_path::arc(P3(0, 0, 0), P3(1, 0, 0), V3(0, 0, 1), 0); }, Error_code::invalid_argument,
               "zero angle");
  expect_error([] { Sweep_path::helix(P3(0, 0, 0), V3(0, 0, 1), P3(0, 0, 3), 1, 1); }, Error_code::invalid_argument,
               "radius is zero");
  expect_error([] { Rotation_minimizing_frame(Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1)), V3(0, 0, 2)); },
               Error_code::invalid_argument, "parallel");
  expect_error([] {
    Profile_sweep_3 s = straight_square(2, 1);
    s.path = Sweep_path();
    Profile_sweep_map m(s);
  }, Error_code::invalid_argument, "no path");
  // Profiles.
  expect_error([] { Profile_loop({Profile_piece::segment(P2(0, 0), P2(1, 0)), Profile_piece::segment(P2(1, 0), P2(0, 1))}); },
               Error_code::invalid_argument, "not closed");
  expect_error([&] { Profile_loop::polygon({P2(0, 0), P2(1, nan), P2(0, 1)}); }, Error_code::invalid_argument, "NaN");
  expect_error([] { Profile_piece::circle(P2(0, 0), 0); }, Error_code::invalid_argument, "zero length");
  expect_error([] { Profile_piece::polar(P2(0, 0), [](double) { return std::nan(""); }); }, Error_code::invalid_argument,
               "NaN");
  expect_error([] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.target = Profile(Profile_loop({Profile_piece::circle(P2(0.5, 0.5), 0.5, Node_distribution::uniform(16))}));
    s.blend_by = Blend_by::piece;
    Profile_sweep_map m(s);
  }, Error_code::loop_mismatch, "the outer loop of the blend target has 1 pieces, the source's 4; a blend by piece");
  // By arc length: the totals given at both ends differ; an end with more pieces than the
  // loop's segments; the source's node parameters on some target pieces only; no count.
  expect_error([] {
    Profile_sweep_3 s = pentagon_to_hexagon(6);
    s.target = Profile(Profile_loop::polygon(regular_polygon(6, 0.8), Node_distribution::uniform(6)));
    Profile_sweep_map m(s);
  }, Error_code::loop_mismatch,
     "the outer loop: the source's pieces have 30 segments in all, the blend target's 36; blended by arc length, the "
     "loop has one count");
  expect_error([] { Profile_sweep_map m(pentagon_to_hexagon(1)); }, Error_code::invalid_argument,
               "the outer loop of the blend target has 6 pieces but the loop 5 segments");
  expect_error([] {
    Profile_sweep_3 s = pentagon_to_hexagon(6);
    std::vector<Node_distribution> nodes(6, Node_distribution::as_source());
    nodes[2] = Node_distribution::uniform(5);
    s.target = Profile(Profile_loop::polygon(regular_polygon(6, 0.8), nodes));
    Profile_sweep_map m(s);
  }, Error_code::invalid_argument, "5 of the blend target's 6 pieces take the source's node parameters");
  expect_error([] { Profile_sweep_map m(pentagon_to_hexagon(0)); }, Error_code::invalid_argument,
               "the outer loop has no node count and the sweep no element size");
  expect_error([] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.target = Profile(Profile_loop::polygon({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}, Node_distribution::uniform(5)));
    Profile_sweep_map m(s);
  }, Error_code::loop_mismatch, "the same count");
  expect_error([] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.target = Profile(Profile_loop::polygon({P2(0, 0), P2(0, 1), P2(1, 1), P2(1, 0)}, Node_distribution::uniform(4)));
    Profile_sweep_map m(s);
  }, Error_code::loop_mismatch, "other way round");
  expect_error([] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.target = Profile(Profile_loop::polygon({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}), {Profile_loop::polygon({P2(0.2, 0.2), P2(0.3, 0.2), P2(0.3, 0.3)})});
    Profile_sweep_map m(s);
  }, Error_code::loop_mismatch, "2 loops");
  expect_error([&] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.twist = [nan](double) { return nan; };
    Profile_sweep_map m(s);
  }, Error_code::invalid_argument, "twist");
  expect_error([] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.scale = linear_law(1, -1);
    Profile_sweep_map m(s);
  }, Error_code::invalid_argument, "scale law must be positive");
  expect_error([&] {
    Profile_sweep_3 s = straight_square(4, 1);
    s.target_height = [nan](double, double) { return nan; };
    Profile_sweep_map m(s);
  }, Error_code::invalid_argument, "cap height");
  expect_error([] { Node_distribution::graded(4, -2); }, Error_code::invalid_argument, "ratio");
}

namespace {

using Cap_mesh = CGAL::Surface_mesh<Epick::Point_3>;

// A mesh of triangles (i, j, k) over `points`.
Cap_mesh cap_mesh(const std::vector<Epick::Point_3>& points, const std::vector<std::array<int, 3>>& faces) {
  Cap_mesh m;
  for (const auto& p : points) m.add_vertex(p);
  for (const auto& f : faces)
    m.add_face(Cap_mesh::Vertex_index(f[0]), Cap_mesh::Vertex_index(f[1]), Cap_mesh::Vertex_index(f[2]));
  return m;
}

// B_i^n(u).
double bernstein(int n, int i, double u) {
  double c = 1;
  for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
  return c * std::pow(u, i) * std::pow(1 - u, n - i);
}

} // namespace

// A Bezier net whose (p, q) are a uniform grid reproduces (p, q): its lift at (p, q) is the
// Bernstein sum at the (u, v) of the grid, to rounding; the sweep's cap and sides carry it.
TEST(Profile_cap, a_uniform_bezier_net_lifts_each_point_by_its_bernstein_sum) {
  const double h[3][4] = {{0, 0.1, 0.2, 0}, {0.1, 0.5, 0.3, 0.1}, {0, 0.2, 0.1, 0}};
  std::vector<std::vector<P3>> net(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) net[i].push_back(P3(-1 + i, -2 + 4.0 * j / 3, h[i][j]));
  const Profile_cap cap = bezier_cap(net);
  const auto expected = [&](double p, double q) {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) sum += bernstein(2, i, (p + 1) / 2) * bernstein(3, j, (q + 2) / 4) * h[i][j];
    return sum;
  };
  for (double p : {-1.0, -0.3, 0.0, 0.71, 1.0})
    for (double q : {-2.0, -0.5, 0.25, 1.9}) {
      EXPECT_NEAR(cap.height(p, q), expected(p, q), 1e-15) << p << " " << q;
      EXPECT_TRUE(cap.extent(p, q));
    }
  EXPECT_FALSE(cap.extent(1.01, 0));
  EXPECT_FALSE(cap.extent(0, -2.01));

  Profile_sweep_3 s;
  s.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 3));
  s.initial_normal = V3(1, 0, 0);
  s.source = Profile(Profile_loop::polygon({P2(-1, -2), P2(1, -2), P2(1, 2), P2(-1, 2)}, Node_distribution::uniform(4)));
  lift_cap(s, Sweep_end::target, cap);
  const Profile_sweep_map map(s);
  EXPECT_NEAR(dist(map.cap_point(Sweep_end::target, 0.4, -0.6), P3(0.4, -0.6, 3 + expected(0.4, -0.6))), 0, 1e-15);
  EXPECT_NEAR(dist(map.side_point(0, 1, 0.25, 0.5), P3(1, -1, 1.5 + 0.5 * expected(1, -1))), 0, 1e-15);

  // The profile must lie under the net.
  s.scale = linear_law(1, 1.1);
  expect_error([&] { Profile_sweep_map m(s); }, Error_code::invalid_surface,
               "profile sweep: the target cap does not reach over the outer loop, piece 0, at (p, q) = (-1.1, -2.2); a "
               "cap given by a surface or a mesh must lie over the whole profile");
}

// The library's own checks of a net, by bezier_cap and nurbs_cap.
TEST(Profile_cap, nets_that_are_not_graphs_over_the_profile_plane_are_refused) {
  expect_error([] { bezier_cap({{P3(0, 0, 0), P3(0, 1, 0)}}, "cap"); }, Error_code::invalid_surface,
               "cap: Bezier_patch_3: the control net needs at least 2 x 2 points");
  // Swapped rows: the Jacobian is negative everywhere, which is fine (a graph seen the other way).
  EXPECT_NO_THROW(bezier_cap({{P3(1, 0, 0), P3(1, 1, 0)}, {P3(0, 0, 0), P3(0, 1, 0)}}));
  // A net standing up: (p, q) of one row equal to the next's.
  expect_error([] { bezier_cap({{P3(0, 0, 0), P3(0, 1, 0)}, {P3(0, 0, 1), P3(0, 1, 1)}}, "cap"); },
               Error_code::invalid_surface, "cap: the surface is vertical or singular over (p, q) at (u, v) = (0.000000, 0.000000)");
  expect_error([] { bezier_cap({{P3(0, 0, 0), P3(0, 1, 0)}, {P3(1, 0, NAN), P3(1, 1, 0)}}, "cap"); },
               Error_code::invalid_surface, "cap: the surface is NaN or infinite at (u, v) = (0.000000, 0.000000)");
  expect_error([] { nurbs_cap(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, {{P3(0, 0, 0), P3(0, 1, 0)}, {P3(1, 0, 0), P3(1, 1, 0)}},
                              {{1, 1}, {1, -1}}, "cap"); },
               Error_code::invalid_surface, "cap: Nurbs_patch_3: weights must be positive");
}

// A triangulated roof: its boundary the profile (collinear edges joined unless the heights kink
// there), its heights interpolated linearly, continued outside by the nearest boundary point.
TEST(Profile_cap, a_triangulated_cap_is_its_boundary_and_its_linear_heights) {
  // The square [0,2] x [0,1], ridge along p = 1 at h = 0.5; vertices along q = 0 and q = 1.
  const std::vector<Epick::Point_3> points = {{0, 0, 0}, {1, 0, 0.5}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {2, 1, 0},
                                              {0.5, 0, 0.25}};
  const Triangulated_cap cap(cap_mesh(points, {{0, 6, 3}, {6, 1, 4}, {6, 4, 3}, {1, 2, 5}, {1, 5, 4}}), "roof");
  EXPECT_EQ(cap.number_of_faces(), 5u);
  const Profile profile = cap.profile();
  ASSERT_EQ(profile.loops.size(), 1u);
  EXPECT_EQ(profile.loops[0].size(), 6u);  // 7 boundary edges; (0.5, 0) lies on a straight line in (p, q, h)
  for (double p : {0.0, 0.3, 1.0, 1.6, 2.0})
    for (double q : {0.0, 0.4, 1.0}) {
      EXPECT_NEAR(cap.height(p, q), 0.5 * (1 - std::abs(p - 1)), 1e-15);
      EXPECT_TRUE(cap.covers(p, q));
    }
  EXPECT_FALSE(cap.covers(2.001, 0.5));
  EXPECT_NEAR(cap.height(2.5, 0.5), 0.0, 1e-15);
  EXPECT_NEAR(cap.height(1, -3), 0.5, 1e-15);
}

TEST(Profile_cap, triangulated_caps_that_are_not_graphs_are_refused) {
  // Not a disk: the closed surface of a tetrahedron.
  expect_error([] { Triangulated_cap(cap_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                              {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}), "cap"); },
               Error_code::invalid_mesh, "cap: the mesh is a closed surface (it has no boundary)");
  // Vertical: a face standing on the line q = 0.
  expect_error([] { Triangulated_cap(cap_mesh({{0, 0, 0}, {1, 0, 0}, {0.5, 0, 1}, {0.5, -1, 0}}, {{0, 1, 2}, {1, 0, 3}}), "cap"); },
               Error_code::invalid_mesh, "cap: face 0 is vertical: its (p, q) projection has no area");
  // A ramp wound 400 degrees round the axis: every face counter-clockwise, the boundary crosses itself.
  std::vector<Epick::Point_3> ramp;
  std::vector<std::array<int, 3>> faces;
  const int n = 40;
  for (int k = 0; k <= n; ++k) {
    const double a = k * (400.0 / n) * pi / 180;
    ramp.push_back({std::cos(a), std::sin(a), 0.1 * k});
    ramp.push_back({2 * std::cos(a), 2 * std::sin(a), 0.1 * k});
  }
  for (int k = 0; k < n; ++k) {
    faces.push_back({2 * k, 2 * k + 1, 2 * k + 3});
    faces.push_back({2 * k, 2 * k + 3, 2 * k + 2});
  }
  expect_error([&] { Triangulated_cap(cap_mesh(ramp, faces), "ramp"); }, Error_code::invalid_mesh,
               "ramp: boundary edges (");
  expect_error([&] { Triangulated_cap(cap_mesh(ramp, faces), "ramp"); }, Error_code::invalid_mesh,
               " meet in (p, q); a cap mesh must be a graph h(p, q)");
}
