// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed set of non-affine cap pairs of doc/non_affine.md: profile sweeps along a straight
// path whose profile is blended into a target profile with the same pieces, at a given element
// size. Shared by benchmark/study_non_affine.cpp (the table) and test/test_non_affine.cpp.
#ifndef SWEEP_MESHER_3_BENCHMARK_NON_AFFINE_CASES_H
#define SWEEP_MESHER_3_BENCHMARK_NON_AFFINE_CASES_H

#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <cmath>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace non_affine {

struct Cap_pair {
  std::string name, about;
  Profile_sweep_3 sweep;
  bool affine = false;  // the target loops are an affine image of the source loops (the control)
};

using P2 = Path_kernel::Point_2;
using P3 = Path_kernel::Point_3;
using V3 = Path_kernel::Vector_3;

inline double pi() { return std::acos(-1.0); }
inline double degrees(double d) { return d * pi() / 180; }

inline Profile_loop polygon(const std::vector<P2>& vertices) { return Profile_loop::polygon(vertices); }

// The circle (centre, r) as arcs between the given angles (radians, increasing, the last one
// less than the first plus 2 pi), so that each arc corresponds to one piece of another loop.
inline Profile_loop circle_arcs(const P2& centre, double r, const std::vector<double>& angles) {
  std::vector<Profile_piece> pieces;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double to = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * pi();
    pieces.push_back(Profile_piece::arc(centre, r, angles[i], to));
  }
  return Profile_loop(std::move(pieces));
}

// A C: the annular sector between radii r and R outside the opening |angle| < opening.
inline Profile_loop c_shape(double r, double R, double opening) {
  const double a = opening, b = 2 * pi() - opening;
  return Profile_loop({Profile_piece::arc(P2(0, 0), R, a, b),
                       Profile_piece::segment(P2(R * std::cos(b), R * std::sin(b)), P2(r * std::cos(b), r * std::sin(b))),
                       Profile_piece::arc(P2(0, 0), r, b, a),
                       Profile_piece::segment(P2(r * std::cos(a), r * std::sin(a)), P2(R * std::cos(a), R * std::sin(a)))});
}

// The sides of the axis-parallel rectangle [-a,a] x [-b,b] from (-a,-b) counter-clockwise,
// each split at its midpoint; `ratio` > 1 grades every half towards the rectangle's corner.
inline Profile_loop split_rectangle(double a, double b, double ratio) {
  const std::vector<P2> corners = {P2(-a, -b), P2(a, -b), P2(a, b), P2(-a, b)};
  std::vector<Profile_piece> pieces;
  for (std::size_t i = 0; i < 4; ++i) {
    const P2 &p = corners[i], &q = corners[(i + 1) % 4];
    const P2 m((p.x() + q.x()) / 2, (p.y() + q.y()) / 2);
    pieces.push_back(Profile_piece::segment(p, m, Node_distribution::graded(0, ratio)));
    pieces.push_back(Profile_piece::segment(m, q, Node_distribution::graded(0, 1 / ratio)));
  }
  return Profile_loop(std::move(pieces));
}

// The cap pairs at element size h: each a straight sweep of length 1.5 along z in layers of
// about h, source profile blended linearly into the target. Unstructured caps (even loops).
inline std::vector<Cap_pair> cap_pairs(double h) {
  std::vector<Cap_pair> pairs;
  const auto add = [&](std::string name, std::string about, Profile source, Profile target, bool affine = false) {
    Cap_pair c;
    c.name = std::move(name);
    c.about = std::move(about);
    c.affine = affine;
    c.sweep.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1.5));
    c.sweep.initial_normal = V3(1, 0, 0);
    c.sweep.source = std::move(source);
    c.sweep.target = std::move(target);
    c.sweep.element_size = h;
    c.sweep.even_loops = true;
    c.sweep.levels = Level_distribution::uniform(std::max(2, int(std::lround(1.5 / h))));
    pairs.push_back(std::move(c));
  };
  const double q = pi() / 4;
  {
    const double a = std::sqrt(pi()) / 2;  // the square of the unit circle's area
    add("circle_to_square", "circle r = 1 to the square of equal area, corners at the arcs' ends",
        Profile(circle_arcs(P2(0, 0), 1, {-q, q, 3 * q, 5 * q})),
        Profile(polygon({P2(a, -a), P2(a, a), P2(-a, a), P2(-a, -a)})));
  }
  add("convex_to_L", "convex hexagon (-1,-1) (1,-1) (1,0) (0.5,0.5) (0,1) (-1,1) to the L with its 5th vertex at (0,0)",
      Profile(polygon({P2(-1, -1), P2(1, -1), P2(1, 0), P2(0.5, 0.5), P2(0, 1), P2(-1, 1)})),
      Profile(polygon({P2(-1, -1), P2(1, -1), P2(1, 0), P2(0, 0), P2(0, 1), P2(-1, 1)})));
  {
    const auto outer = polygon({P2(-1.25, -0.75), P2(1.25, -0.75), P2(1.25, 0.75), P2(-1.25, 0.75)});
    add("moving_hole", "rectangle 2.5 x 1.5, hole r = 0.3 moving from (-0.6,-0.1) to (0.6,0.15)",
        Profile(outer, {Profile_loop({Profile_piece::circle(P2(-0.6, -0.1), 0.3)})}),
        Profile(outer, {Profile_loop({Profile_piece::circle(P2(0.6, 0.15), 0.3)})}));
  }
  add("lobes_5_to_6", "r = 1 + 0.15 cos 5phi to r = 1 + 0.15 cos 6phi",
      Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double phi) { return 1 + 0.15 * std::cos(5 * phi); })})),
      Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double phi) { return 1 + 0.15 * std::cos(6 * phi); })})));
  add("ellipse_1_to_4", "circle r = 1 to the ellipse 2 x 0.5 (aspect 4, same area), nodes by arc length at both ends",
      Profile(Profile_loop({Profile_piece::circle(P2(0, 0), 1)})),
      Profile(Profile_loop({Profile_piece::ellipse(P2(0, 0), 2, 0.5)})));
  add("square_to_thin_rectangle",
      "square 1.6 x 1.6 to the rectangle 4.8 x 0.53 (aspect 9, same area), its nodes graded towards the corners (ratio 1.2)",
      Profile(split_rectangle(0.8, 0.8, 1.0)), Profile(split_rectangle(2.4, 0.8 / 3, 1.2)));
  {
    std::vector<P2> star;
    std::vector<double> angles;
    for (int i = 0; i < 10; ++i) {
      const double phi = pi() / 2 + i * pi() / 5, r = i % 2 == 0 ? 1.2 : 0.55;
      star.push_back(P2(r * std::cos(phi), r * std::sin(phi)));
      angles.push_back(phi);
    }
    add("star_to_circle", "5-pointed star (radii 1.2 and 0.55) to the circle r = 0.9, star vertices at the arcs' ends",
        Profile(polygon(star)), Profile(circle_arcs(P2(0, 0), 0.9, angles)));
    add("circle_to_star", "the same pair the other way round",
        Profile(circle_arcs(P2(0, 0), 0.9, angles)), Profile(polygon(star)));
  }
  {
    const auto outer = polygon({P2(-1.6, -0.9), P2(1.6, -0.9), P2(1.6, 0.9), P2(-1.6, 0.9)});
    const auto hole = [](double x, double r) { return Profile_loop({Profile_piece::circle(P2(x, 0), r)}); };
    add("two_holes_swap", "rectangle 3.2 x 1.8 with holes r = 0.5 at (-0.8,0) and r = 0.2 at (0.8,0), radii swapped at the target",
        Profile(outer, {hole(-0.8, 0.5), hole(0.8, 0.2)}), Profile(outer, {hole(-0.8, 0.2), hole(0.8, 0.5)}));
  }
  {
    const auto trefoil = [](double phi) { return 1 + 0.2 * std::cos(3 * phi); };
    const double c = std::cos(degrees(40)), s = std::sin(degrees(40));
    const Profile_piece turned([=](double t) {
      const double phi = 2 * pi() * t, r = trefoil(phi), x = 1.6 * r * std::cos(phi), y = 0.6 * r * std::sin(phi);
      return P2(c * x - s * y, s * x + c * y);
    });
    add("rotated_scaled", "r = 1 + 0.2 cos 3phi to itself scaled by (1.6, 0.6) and turned 40 degrees, nodes by arc length at both ends",
        Profile(Profile_loop({Profile_piece::polar(P2(0, 0), trefoil)})), Profile(Profile_loop({turned})));
  }
  add("c_opens", "C between radii 0.5 and 1, its opening half-angle growing from 15 to 75 degrees",
      Profile(c_shape(0.5, 1, degrees(15))), Profile(c_shape(0.5, 1, degrees(75))));
  add("circle_to_peanut", "circle r = 1 to r = 1 - 0.45 cos 2phi (the concave_target pair, deeper)",
      Profile(Profile_loop({Profile_piece::circle(P2(0, 0), 1)})),
      Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double phi) { return 1 - 0.45 * std::cos(2 * phi); })})));
  add("square_to_rectangle", "control: square 1.6 x 1.6 to the rectangle 4.8 x 0.53, uniform nodes (an affine pair)",
      Profile(split_rectangle(0.8, 0.8, 1.0)), Profile(split_rectangle(2.4, 0.8 / 3, 1.0)), true);
  return pairs;
}

} // namespace non_affine
} // namespace Sweep_mesher_3

#endif
