// SPDX-License-Identifier: GPL-3.0-or-later
// The built-in benchmark volumes (doc: shared cases.md), after the paper's Figures 3 to 8 and
// a straight-extrusion reference, each a profile sweep with its meshing choices.
#ifndef SWEEP_MESHER_3_BUILTIN_CASES_H
#define SWEEP_MESHER_3_BUILTIN_CASES_H

#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <array>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

template <class Kernel>
struct Sweep_case {
  std::string name, about;           // about: one line, from cases.md
  Sweep_volume_3<Kernel> volume;
  bool structured_cap = false;       // four-sided outer loop, no holes: mesh the cap by TFI
  std::array<std::size_t, 4> cap_corners{};  // loop-0 node indices of the 4 corners (counter-clockwise) when structured
  double element_size = 0;           // for the unstructured cap mesher otherwise
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::size_t paper_hexes = 0;       // the paper's element count (cases.md); 0: not a paper case
};

// twisted_squares first: the tool's default.
inline std::vector<std::string> builtin_case_names() {
  return {"twisted_squares", "twisted_block", "nonplanar_caps", "omega",   "omega_equidistant",
          "extrusion_1m",    "graded_box",    "mill_head",      "elliptic", "concave_target"};
}

namespace internal {

struct Builtin_case_data {
  std::string about;
  Profile_sweep_3 sweep;
  bool structured_cap = false;
  std::array<std::size_t, 4> cap_corners{};
  double element_size = 0;
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::size_t paper_hexes = 0;
};

using P2 = Path_kernel::Point_2;
using P3 = Path_kernel::Point_3;
using V3 = Path_kernel::Vector_3;

inline double pi() { return std::acos(-1.0); }

// The axis-parallel rectangle [x0,x1] x [y0,y1], counter-clockwise from (x0,y0).
inline Profile_loop rectangle(double x0, double y0, double x1, double y1, Node_distribution nodes) {
  return Profile_loop::polygon({P2(x0, y0), P2(x1, y0), P2(x1, y1), P2(x0, y1)}, nodes);
}

// A square profile of n x n quads on a straight path, meshed by TFI.
inline Builtin_case_data structured_square(double x0, double x1, std::size_t n, const P3& from, const P3& to,
                                           int layers) {
  Builtin_case_data d;
  d.sweep.path = Sweep_path::segment(from, to);
  d.sweep.source = Profile(rectangle(x0, x0, x1, x1, Node_distribution::uniform(n)));
  d.sweep.initial_normal = V3(1, 0, 0);
  d.sweep.levels = Level_distribution::uniform(layers);
  d.structured_cap = true;
  d.cap_corners = {0, n, 2 * n, 3 * n};
  return d;
}

// cases.md: Omega in the xz-plane, feet on z = 0, fillets of radius 0.4 at (-+a, 0.4), big
// arc of radius 1 at (0, 1.2), a = sqrt(1.32).
inline Sweep_path omega_path() {
  const double a = std::sqrt(1.32), phi = std::atan2(0.8, a);
  const V3 axis(0, -1, 0);  // counter-clockwise in (x, z)
  const Sweep_path left_foot = Sweep_path::segment(P3(-2.2, 0, 0), P3(-a, 0, 0));
  const Sweep_path left_fillet = Sweep_path::arc(P3(-a, 0, 0.4), P3(-a, 0, 0), axis, pi() / 2 + phi);
  const Sweep_path top = Sweep_path::arc(P3(0, 0, 1.2), left_fillet.point(1), axis, -(pi() + 2 * phi));
  const Sweep_path right_fillet = Sweep_path::arc(P3(a, 0, 0.4), top.point(1), axis, pi() / 2 + phi);
  const Sweep_path right_foot = Sweep_path::segment(P3(a, 0, 0), P3(2.2, 0, 0));
  return Sweep_path::composite({left_foot, left_fillet, top, right_fillet, right_foot});
}

inline Builtin_case_data builtin_case_data(const std::string& name) {
  Builtin_case_data d;
  if (name == "twisted_block") {
    // [0,1]^2 twisted about its centre line.
    d = structured_square(-0.5, 0.5, 10, P3(0.5, 0.5, 0), P3(0.5, 0.5, 2), 20);
    d.about = "square [0,1]^2 meshed 10x10, straight by 2 along z, twist 90 degrees, 20 layers";
    d.sweep.twist = linear_law(0, pi() / 2);
  } else if (name == "nonplanar_caps") {
    d = structured_square(-1, 1, 11, P3(0, 0, 0), P3(0, 0, 2), 6);
    d.about = "Fig. 4: square [-1,1]^2, source z = 0.25(x^2 - y^2), target z = 2 + 0.15(2 - x^2 - y^2), "
              "vertical sides, 11x11x6 hexes";
    d.sweep.source_height = [](double p, double q) { return 0.25 * (p * p - q * q); };
    d.sweep.target_height = [](double p, double q) { return 0.15 * (2 - p * p - q * q); };
    d.paper_hexes = 726;
  } else if (name == "omega" || name == "omega_equidistant") {
    d = structured_square(-0.15, 0.15, 8, P3(0, 0, 0), P3(1, 0, 0), 120);
    d.sweep.path = omega_path();
    d.sweep.initial_normal = V3(0, 0, 1);  // in the path's plane: the faces q = +-0.15 lie in y = -+0.15
    d.paper_hexes = 8 * 8 * 120;
    if (name == "omega") {
      d.about = "Fig. 3: square side 0.3 along a planar Omega path, 8x8 quads, 120 layers, edge nodes follow";
    } else {
      d.about = "Fig. 3(a): omega with equidistant nodes on the linking-side edges";
      d.edge_nodes = Edge_nodes::equidistant;
    }
  } else if (name == "extrusion_1m") {
    d = structured_square(0, 1, 100, P3(0, 0, 0), P3(0, 0, 1), 100);
    d.about = "reference: square [0,1]^2 meshed 100x100, straight by 1 in 100 layers, 1 000 000 hexes";
    d.paper_hexes = 1000000;
  } else if (name == "graded_box") {
    // Source edges graded geometrically towards (0,0), opposite edges alike, so that the TFI
    // mesh follows; target uniform with the same counts.
    const double r = 1.25;
    d.sweep.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1));
    d.sweep.initial_normal = V3(1, 0, 0);
    const std::vector<P2> corners = {P2(0, 0), P2(2, 0), P2(2, 1), P2(0, 1)};
    d.sweep.source = Profile(Profile_loop::polygon(corners, {Node_distribution::graded(20, r), Node_distribution::graded(10, r),
                                                             Node_distribution::graded(20, 1 / r), Node_distribution::graded(10, 1 / r)}));
    d.sweep.target = Profile(Profile_loop::polygon(corners, {Node_distribution::uniform(20), Node_distribution::uniform(10),
                                                             Node_distribution::uniform(20), Node_distribution::uniform(10)}));
    d.sweep.levels = Level_distribution::uniform(10);
    d.about = "Fig. 8: rectangle 2x1, straight by 1, source nodes graded towards (0,0) (ratio 1.25), target "
              "uniform, 20x10x10 hexes";
    d.structured_cap = true;
    d.cap_corners = {0, 20, 30, 50};
    d.paper_hexes = 2000;
  } else if (name == "mill_head") {
    d.sweep.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1.2));
    d.sweep.initial_normal = V3(1, 0, 0);
    d.sweep.source = Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double phi) { return 1 + 0.12 * std::cos(8 * phi); })}),
                             {Profile_loop({Profile_piece::circle(P2(0, 0), 0.3)})});
    d.sweep.twist = linear_law(0, pi() / 6);
    // Cap area 3.164 - 0.283 = 2.88: 147 quads of 0.14, 8 layers of 0.15.
    d.element_size = 0.14;
    d.sweep.levels = Level_distribution::uniform(8);
    d.about = "Fig. 5a: r = 1 + 0.12 cos 8phi with a hole r = 0.3, straight 1.2 along z, twist 30 degrees, unstructured";
    d.paper_hexes = 1170;
  } else if (name == "twisted_squares") {
    const double h = 0.2 * std::sqrt(2.0);
    d.sweep.path = Sweep_path::arc(P3(0, 0, 0), P3(2, 0, 0), V3(0, -1, 0), pi() / 2);  // (2,0,0) to (0,0,2)
    d.sweep.initial_normal = V3(1, 0, 0);
    d.sweep.source = Profile(rectangle(-0.5, -0.5, 0.5, 0.5, Node_distribution::uniform()),
                             {Profile_loop::polygon({P2(h, 0), P2(0, -h), P2(-h, 0), P2(0, h)})});
    d.sweep.twist = linear_law(0, pi() / 2);
    // Cap area 0.84: 128 quads of 0.081, 40 layers of 0.0785 along the arc of length pi.
    d.element_size = 0.081;
    d.sweep.levels = Level_distribution::uniform(40);
    d.about = "Fig. 5b: square side 1 with a hole square side 0.4 turned 45 degrees, arc radius 2 over 90 degrees, "
              "twist 90 degrees, unstructured";
    d.paper_hexes = 5104;
  } else if (name == "elliptic") {
    // Helix (2 cos(pi t/2), 2 sin(pi t/2), 3t): rise 3 over a quarter turn, pitch 12. Target
    // nodes at the source nodes' angles: the target loop is then an affine image of the source
    // loop, the case the paper's projection reproduces exactly (arc-length spacing at both ends
    // folds the projected target near the boundary).
    d.sweep.path = Sweep_path::helix(P3(0, 0, 0), V3(0, 0, 1), P3(2, 0, 0), 12, pi() / 2);
    d.sweep.initial_normal = V3(1, 0, 0);
    d.sweep.source = Profile(Profile_loop({Profile_piece::ellipse(P2(0, 0), 1, 0.5)}));
    d.sweep.target = Profile(Profile_loop({Profile_piece::ellipse(P2(0, 0), 0.5, 1, Node_distribution::as_source())}));
    d.sweep.twist = linear_law(0, pi() / 2);
    // Cap area pi/2: 79 quads of 0.141, 30 layers of 0.145 along the helix of length 4.34.
    d.element_size = 0.141;
    d.sweep.levels = Level_distribution::uniform(30);
    d.about = "Fig. 6: ellipse a = 1 - 0.5t, b = 0.5 + 0.5t along a quarter-turn helix, twist 90 degrees, unstructured";
    d.paper_hexes = 2373;
  } else if (name == "concave_target") {
    // Sides ruled between points of equal angle; nodes uniform in arc length at both ends (at
    // equal angles the target spacing would vary 1:1.85).
    d.sweep.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 1.5));
    d.sweep.initial_normal = V3(1, 0, 0);
    d.sweep.source = Profile(Profile_loop({Profile_piece::circle(P2(0, 0), 1)}));
    d.sweep.target = Profile(Profile_loop({Profile_piece::polar(P2(0, 0), [](double phi) { return 1 - 0.3 * std::cos(2 * phi); })}));
    // Cap area pi: 728 quads of 0.0657, 22 layers of 0.068.
    d.element_size = 0.0657;
    d.sweep.levels = Level_distribution::uniform(22);
    d.about = "Fig. 7: circle r = 1 blended into r = 1 - 0.3 cos 2phi over a straight 1.5, unstructured, target needs smoothing";
    d.paper_hexes = 16000;
  } else {
    std::string known;
    for (const auto& n : builtin_case_names()) known += (known.empty() ? "" : ", ") + n;
    throw Sweep_error(Error_code::invalid_argument, "unknown built-in case \"" + name + "\"; the known cases are " + known);
  }
  if (!d.structured_cap) {
    d.sweep.element_size = d.element_size;
    d.sweep.even_loops = true;
  }
  return d;
}

} // namespace internal

// The profile sweep of a built-in case (its laws, profiles and path), for inspection.
inline Profile_sweep_3 builtin_profile_sweep(const std::string& name) { return internal::builtin_case_data(name).sweep; }

// A case from its description and meshing choices (built in, or read from a case file).
template <class Kernel>
Sweep_case<Kernel> make_sweep_case(const std::string& name, const internal::Builtin_case_data& d,
                                   Sweep_volume_3<Kernel> volume) {
  Sweep_case<Kernel> c{name, d.about, std::move(volume)};
  c.structured_cap = d.structured_cap;
  c.cap_corners = d.cap_corners;
  c.element_size = d.element_size;
  c.edge_nodes = d.edge_nodes;
  c.paper_hexes = d.paper_hexes;
  return c;
}

// Unknown name: Sweep_error(invalid_argument) listing the known names.
template <class Kernel>
Sweep_case<Kernel> builtin_case(const std::string& name) {
  const internal::Builtin_case_data d = internal::builtin_case_data(name);
  return make_sweep_case<Kernel>(name, d, make_sweep_volume<Kernel>(d.sweep));
}

} // namespace Sweep_mesher_3

#endif
