// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme but legitimate inputs: a thousand layers, a loop of two thousand nodes, a volume a
// millionth thick, a gap thinner than the element size, a twist of 720 degrees. Each gives a
// valid mesh or a clear error, never a crash or an inverted mesh reported as good. (Ten
// million hexes: benchmark/bench_extrusion --large, since tests never measure memory or time.)
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/quadratic_sweep.h>
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/read_case_file.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "test_support.h"

#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <string>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

Sweep_case<K> parse(const std::string& text) { return parse_case<K>(nlohmann::json::parse(text), "extreme.json"); }

const char* const unit_square = R"("outer": {"polygon": {"vertices": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]], "segments": )";

Sweep_case<K> square_sweep(int segments, const std::string& length, const std::string& rest) {
  return parse(std::string(R"({"path": {"segment": {"from": [0, 0, 0], "to": [0, 0, )") + length + R"(]}}, "profile": {)" +
               unit_square + std::to_string(segments) + R"(}}}, "mesher": {"structured": {}}, )" + rest + "}");
}

void expect_valid(const Sweep_result<K>& r) {
  EXPECT_EQ(r.report.inverted, 0u);
  EXPECT_GT(r.report.min_scaled_jacobian, 0);
  EXPECT_EQ(r.boundary.intersecting_pairs, 0u);
}

} // namespace

TEST(Extreme, ThousandLayers) {
  const auto c = square_sweep(2, "1", R"("twist": {"degrees": 90}, "layers": 1000)");
  const auto result = sweep<K>(c.volume, mesh_source_cap(c));
  const auto& mesh = result.mesh;
  ASSERT_EQ(mesh.hexes.size(), 4000u);
  expect_valid(result);
  EXPECT_EQ(result.boundary.faces, 2u * 4 + 1000u * 8);
  // Every node sits on its level's plane z = k / 1000.
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    ASSERT_NEAR(mesh.points[i].z(), mesh.node_level[i] / 1000.0, 1e-12) << "node " << i;
  // A layer is 0.001 high and turns by 0.09 degrees: the corners move 0.0011 sideways, so
  // the hexes shear by about 48 degrees, and every layer alike.
  EXPECT_NEAR(result.report.min_scaled_jacobian, result.report.mean_scaled_jacobian, 1e-9);
  EXPECT_GT(result.report.min_scaled_jacobian, 0.6);
}

TEST(Extreme, TwoThousandNodeLoop) {
  // A circle of 2000 boundary nodes (spacing 0.0031) around an interior meshed at 0.1.
  const auto c = parse(R"({"path": {"segment": {"from": [0, 0, 0], "to": [0, 0, 1]}},
    "profile": {"outer": {"circle": {"radius": 1, "segments": 2000}}},
    "layers": 5, "mesher": {"unstructured": {"element_size": 0.1}}})");
  ASSERT_EQ(c.volume.source.loops[0].size(), 2000u);
  const auto source = mesh_source_cap(c);
  const auto result = sweep<K>(c.volume, source);
  expect_valid(result);
  EXPECT_GT(result.report.min_scaled_jacobian, 0.3);
  // The loop is kept: 2000 side faces per layer.
  EXPECT_EQ(result.boundary.faces, 2 * source.number_of_faces() + 5u * 2000);
}

TEST(Extreme, MillionthThick) {
  const auto c = square_sweep(10, "1e-6", R"("layers": 1)");
  const auto result = sweep<K>(c.volume, mesh_source_cap(c));
  expect_valid(result);
  // Boxes 0.1 x 0.1 x 1e-6: the scaled Jacobian does not see the aspect ratio.
  EXPECT_NEAR(result.report.min_scaled_jacobian, 1, 1e-9);
}

TEST(Extreme, GapThinnerThanTheElementSize) {
  // An annulus 0.001 wide meshed at 0.1: a valid mesh or the cap mesher's error, never an
  // inverted mesh.
  const auto c = parse(R"({"path": {"segment": {"from": [0, 0, 0], "to": [0, 0, 1]}},
    "profile": {"outer": {"circle": {"radius": 1, "segments": 64}},
                "holes": [{"circle": {"radius": 0.999, "segments": 64}}]},
    "layers": 4, "mesher": {"unstructured": {"element_size": 0.1}}})");
  try {
    const auto result = sweep<K>(c.volume, mesh_source_cap(c));
    expect_valid(result);
  } catch (const Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_cap_unstructured"), std::string::npos) << e.what();
  }
}

TEST(Extreme, SevenHundredTwentyDegreeTwist) {
  // 180 degrees per layer: the straight hex edges would pass through the axis (a turn of 180
  // or -180 alike), so the layer is refused; a hundred layers give a valid mesh.
  const auto coarse = square_sweep(6, "1", R"("twist": {"degrees": 720}, "layers": 4)");
  try {
    sweep<K>(coarse.volume, mesh_source_cap(coarse));
    ADD_FAILURE() << "720 degrees in 4 layers was meshed";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("turns by 180 degrees"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5 layers or more"), std::string::npos) << e.what();
  }

  const auto fine = square_sweep(6, "1", R"("twist": {"degrees": 720}, "layers": 100)");
  const auto result = sweep<K>(fine.volume, mesh_source_cap(fine));
  expect_valid(result);
  EXPECT_EQ(result.mesh.hexes.size(), 3600u);
}

namespace {

constexpr double pi = 3.14159265358979323846;

// The angle (degrees, in (-180, 180]) that turns (x, y) onto (x2, y2) about the z-axis.
double turn_about_z(double x, double y, double x2, double y2) {
  return std::atan2(x * y2 - y * x2, x * x2 + y * y2) * 180 / pi;
}

} // namespace

TEST(Extreme, EveryTwistPerLayerMeshesThatTwistOrIsRefused) {
  // The square [-0.5,0.5]^2 swept by 1 along z and twisted uniformly. The level loops' nodes
  // alone cannot tell a turn of 270 degrees from one of -90: the mesh must be of the twist
  // asked for (every node at its level's twisted position, each layer turning by the twist per
  // layer) or refused with the turn and a number of layers that meshes it.
  for (int layers : {1, 2, 3})
    for (int per_layer = 0; per_layer <= 720; per_layer += 30) {
      SCOPED_TRACE(std::to_string(per_layer) + " degrees per layer, " + std::to_string(layers) + " layers");
      const int total = per_layer * layers;
      const auto c = square_sweep(4, "1", R"("twist": {"degrees": )" + std::to_string(total) + R"(}, "layers": )" +
                                              std::to_string(layers));
      const auto source = mesh_source_cap(c);
      if (per_layer >= 180) {
        const int needed = total / 180 + 1;
        try {
          sweep<K>(c.volume, source);
          ADD_FAILURE() << "meshed";
        } catch (const Sweep_error& e) {
          const std::string message = e.what();
          EXPECT_EQ(e.code(), Error_code::invalid_argument);
          EXPECT_NE(message.find("turns by " + std::to_string(per_layer) + " degrees"), std::string::npos) << message;
          EXPECT_NE(message.find("less than 180"), std::string::npos) << message;
          EXPECT_NE(message.find(std::to_string(needed) + " layers or more"), std::string::npos) << message;
        }
        // The number of layers the message gives is enough.
        if (layers == 1) {
          const auto enough = square_sweep(4, "1", R"("twist": {"degrees": )" + std::to_string(total) +
                                                       R"(}, "layers": )" + std::to_string(needed));
          const auto result = sweep<K>(enough.volume, mesh_source_cap(enough));
          EXPECT_LT(result.statistics.max_layer_turn_degrees(), 180);
        }
        continue;
      }
      const auto result = sweep<K>(c.volume, source);
      const auto& mesh = result.mesh;
      const std::size_t n = source.number_of_vertices();
      ASSERT_EQ(mesh.points.size(), n * std::size_t(layers + 1));
      ASSERT_EQ(result.statistics.layer_turn_degrees.size(), std::size_t(layers));
      for (int k = 0; k <= layers; ++k) {
        const double theta = total * pi / 180 * k / layers;
        for (std::size_t v = 0; v < n; ++v) {
          // Node v of level k is node v of the source cap turned by the twist at z = k / r.
          const auto& p = mesh.points[std::size_t(k) * n + v];
          const auto& q = mesh.points[v];
          ASSERT_NEAR(p.z(), double(k) / layers, 1e-12);
          ASSERT_NEAR(p.x(), std::cos(theta) * q.x() - std::sin(theta) * q.y(), 1e-9) << "level " << k << ", node " << v;
          ASSERT_NEAR(p.y(), std::sin(theta) * q.x() + std::cos(theta) * q.y(), 1e-9) << "level " << k << ", node " << v;
          // The mesh's own turn from level k - 1: the twist per layer, not its image mod 360.
          if (k > 0 && std::hypot(q.x(), q.y()) > 1e-9) {
            const auto& b = mesh.points[std::size_t(k - 1) * n + v];
            ASSERT_NEAR(turn_about_z(b.x(), b.y(), p.x(), p.y()), per_layer, 1e-7) << "level " << k << ", node " << v;
          }
        }
        if (k < layers) EXPECT_NEAR(result.statistics.layer_turn_degrees[std::size_t(k)], per_layer, 1e-6);
      }
      // The side faces' distance from the true twisted sides: a face of side c has its centre,
      // turned back by the twist at its height, that far (in its plane) from its strip of side
      // c of the square, a bound on its distance to its patch of the twisted side; sizes are
      // the loop edges'.
      double bound = 0;
      for (const auto& group : mesh.boundary_groups) {
        if (group.kind != Boundary_group::Kind::linking_side) continue;
        const int c = group.name.back() - '0';
        for (const auto& f : group.faces) {
          std::array<K::Point_3, 4> corner;
          double x = 0, y = 0, z = 0;
          for (int i = 0; i < 4; ++i) {
            corner[std::size_t(i)] = mesh.points[mesh.hexes[f.hex][std::size_t(outward_hex_faces[f.face][i])]];
            x += corner[std::size_t(i)].x() / 4, y += corner[std::size_t(i)].y() / 4, z += corner[std::size_t(i)].z() / 4;
          }
          const double size = (std::sqrt(CGAL::squared_distance(corner[0], corner[1])) +
                               std::sqrt(CGAL::squared_distance(corner[2], corner[3]))) / 2;
          // A point turned back by the twist at its height, then side c of [-0.5,0.5]^2
          // (counter-clockwise from y = -0.5) turned onto y = -0.5.
          const auto untwisted = [&](double px, double py, double pz) {
            const double theta = -total * pi / 180 * pz;
            double u = std::cos(theta) * px - std::sin(theta) * py, w = std::sin(theta) * px + std::cos(theta) * py;
            for (int q = 0; q < c; ++q) u = std::exchange(w, -u);
            return std::make_pair(u, w);
          };
          const auto [u, w] = untwisted(x, y, z);
          // The face's own strip of the side: between its corners' positions along it.
          const double a = untwisted(corner[0].x(), corner[0].y(), corner[0].z()).first;
          const double b = untwisted(corner[1].x(), corner[1].y(), corner[1].z()).first;
          const double along = std::min(std::max(u, std::min(a, b)), std::max(a, b));
          bound = std::max(bound, std::hypot(u - along, w + 0.5) / size);
        }
      }
      EXPECT_LE(result.statistics.max_side_deviation, 1.05 * bound + 1e-9);
      if (per_layer == 0) EXPECT_LT(result.statistics.max_side_deviation, 1e-12);
      // A turn of 150 degrees in a layer leaves the faces far inside the twisted sides.
      if (per_layer == 150) EXPECT_GT(result.statistics.max_side_deviation, 0.5);
      if (per_layer > 0 && per_layer <= 30) EXPECT_LT(result.statistics.max_side_deviation, 0.5);
    }
}

// ---- Closed sweeps: a revolve by 360 degrees and a closed path give one ring.

namespace {

const char* const square_with_hole = R"("profile": {"outer": {"polygon": {"vertices": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]], "segments": 4}},
  "holes": [{"circle": {"radius": 0.2, "segments": 16}}]}, "mesher": {"unstructured": {"element_size": 0.15}})";

// The square with a hole revolved about the z-axis at radius 2 by `degrees`, in `layers`.
Sweep_case<K> revolve(double degrees, int layers, const std::string& rest = "") {
  return parse(R"({"path": {"arc": {"centre": [0, 0, 0], "start": [2, 0, 0], "axis": [0, 0, 1], "angle_degrees": )" +
               std::to_string(degrees) + R"(}}, "initial_normal": [0, 0, 1], )" + square_with_hole +
               R"(, "layers": )" + std::to_string(layers) + rest + "}");
}

// The volume of a hex by six tetrahedra about its diagonal 0-6.
double hex_volume(const Hex_mesh<K::Point_3>& mesh, std::size_t h) {
  const auto p = [&](int i) { return mesh.points[mesh.hexes[h][std::size_t(i)]]; };
  const int around[7] = {1, 2, 3, 7, 4, 5, 1};
  double v = 0;
  for (int i = 0; i < 6; ++i) v += CGAL::volume(p(0), p(around[i]), p(around[i + 1]), p(6));
  return v;
}

// A closed ring: r levels of n nodes, layer r - 1 ending on level 0, every face in one hex
// (boundary: linking sides only) or two (opposite), no cap group, valid hexes.
void expect_ring(const Sweep_result<K>& result, std::size_t n, int r) {
  const auto& mesh = result.mesh;
  EXPECT_TRUE(result.statistics.closed);
  ASSERT_EQ(mesh.points.size(), n * std::size_t(r));
  const std::size_t F = mesh.hexes.size() / std::size_t(r);
  ASSERT_EQ(mesh.hexes.size(), F * std::size_t(r));
  for (std::size_t f = 0; f < F; ++f)
    for (int i = 0; i < 4; ++i) ASSERT_EQ(mesh.hexes[std::size_t(r - 1) * F + f][std::size_t(4 + i)], mesh.hexes[f][std::size_t(i)]);
  std::size_t boundary = 0;
  for (const auto& [key, uses] : test_support::faces_of(mesh)) {
    ASSERT_LE(uses.size(), 2u);
    if (uses.size() == 2) ASSERT_TRUE(test_support::opposite(uses[0].nodes, uses[1].nodes));
    else ++boundary;
  }
  std::size_t grouped = 0;
  for (const auto& group : mesh.boundary_groups) {
    EXPECT_EQ(group.kind, Boundary_group::Kind::linking_side) << group.name;
    grouped += group.faces.size();
  }
  EXPECT_EQ(boundary, grouped);
  expect_valid(result);
}

} // namespace

TEST(ClosedSweep, FullRevolveIsOneRingWithEveryNodeOnItsTurn) {
  const int r = 48;
  const auto c = revolve(360, r);
  const auto source = mesh_source_cap(c);
  const auto result = sweep<K>(c.volume, source);
  const std::size_t n = source.number_of_vertices();
  expect_ring(result, n, r);
  // Node v of level k is node v of level 0 turned by 2 pi k / r about z.
  const auto& mesh = result.mesh;
  for (int k = 1; k < r; ++k) {
    const double theta = 2 * pi * k / r;
    for (std::size_t v = 0; v < n; ++v) {
      const auto& p = mesh.points[std::size_t(k) * n + v];
      const auto& q = mesh.points[v];
      ASSERT_NEAR(p.x(), std::cos(theta) * q.x() - std::sin(theta) * q.y(), 1e-9) << "level " << k << ", node " << v;
      ASSERT_NEAR(p.y(), std::sin(theta) * q.x() + std::cos(theta) * q.y(), 1e-9) << "level " << k << ", node " << v;
      ASSERT_NEAR(p.z(), q.z(), 1e-9);
    }
  }
  // Straight edges between sections turned by theta enclose r sin(theta) times the section's
  // area times its centroid's radius (2): the section is the square less the hole's 16-gon.
  // The true ring (Pappus) has 2 pi instead of r sin(theta) and the hole's circle.
  double volume = 0;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) volume += hex_volume(mesh, h);
  const double section = 1 - 8 * 0.04 * std::sin(2 * pi / 16), chords = r * std::sin(2 * pi / r) * section * 2;
  EXPECT_NEAR(volume / chords, 1, 1e-3);
  EXPECT_NEAR(volume / (2 * pi * 2 * (1 - pi * 0.04)), 1, 5e-3);
}

TEST(ClosedSweep, QuadraticRingSharesItsFirstLevel) {
  // 27-node hexes of a 12-layer revolve: 12 r' levels of refined nodes, none duplicated, the
  // last hexes' top nodes those of the first hexes' bottom.
  const auto c = revolve(360, 12);
  const auto source = mesh_source_cap(c);
  const auto q = sweep_quadratic<K>(c.volume, source, Quadratic_hex::triquadratic_27);
  EXPECT_TRUE(q.refined.statistics.closed);
  EXPECT_EQ(q.report.inverted, 0u);
  EXPECT_GT(q.report.min_scaled_jacobian, 0);
  const auto& mesh = q.mesh;
  const std::size_t F = source.number_of_faces(), hexes = mesh.connectivity.size() / 27;
  ASSERT_EQ(hexes, 12 * F);
  EXPECT_EQ(mesh.points.size(), q.refined.mesh.points.size());  // every refined node, once
  // Quadratic_hex_mesh's node order: the corners 0-7, so the top face 4-7 of the last layer is
  // the bottom 0-3 of the first.
  for (std::size_t f = 0; f < F; ++f)
    for (int i = 0; i < 4; ++i)
      ASSERT_EQ(mesh.connectivity[(11 * F + f) * 27 + std::size_t(4 + i)], mesh.connectivity[f * 27 + std::size_t(i)]);
  for (const auto& group : mesh.boundary_groups) EXPECT_EQ(group.kind, Boundary_group::Kind::linking_side) << group.name;
}

TEST(ClosedSweep, TwistedRingAndClosedSplinePathCloseTheirFrame) {
  // A whole turn of twist round the revolve: still a ring.
  const auto twisted = revolve(360, 60, R"(, "twist": {"degrees": 360})");
  expect_ring(sweep<K>(twisted.volume, mesh_source_cap(twisted)), mesh_source_cap(twisted).number_of_vertices(), 60);

  // A trefoil knot as a closed spline: its rotation-minimising frame comes back turned
  // (holonomy), which the sweep turns back so that the ends meet.
  const auto trefoil = [](int k) {
    const double phi = 2 * pi * k / 36, rho = 4 + 1.5 * std::cos(3 * phi);
    return std::array<double, 3>{rho * std::cos(2 * phi), rho * std::sin(2 * phi), 1.5 * std::sin(3 * phi)};
  };
  std::string points;
  for (int k = 0; k < 36; ++k) {
    const auto p = trefoil(k);
    points += std::string(k ? ", " : "") + "[" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + "]";
  }
  const auto c = parse(R"({"path": {"spline": {"closed": true, "points": [)" + points +
                       R"(]}}, "profile": {"outer": {"circle": {"radius": 0.3, "segments": 16}}},
                           "mesher": {"unstructured": {"element_size": 0.08}}, "layers": 120})");
  std::vector<Path_kernel::Point_3> ring;
  for (int k = 0; k < 36; ++k) {
    const auto p = trefoil(k);
    ring.emplace_back(std::stod(std::to_string(p[0])), std::stod(std::to_string(p[1])), std::stod(std::to_string(p[2])));
  }
  Profile_sweep_3 description;
  description.path = Sweep_path::closed_spline(ring);
  description.source.loops = {Profile_loop({Profile_piece::circle({0, 0}, 0.3, Node_distribution::uniform(16))})};
  const Profile_sweep_map map(description);
  EXPECT_TRUE(map.closed());
  EXPECT_GT(std::abs(map.frame_holonomy()), 1e-3);
  const auto f0 = map.frame(0), f1 = map.frame(1);
  EXPECT_LT(std::sqrt((f1.N - f0.N).squared_length()), 1e-9);
  EXPECT_LT(std::sqrt((f1.B - f0.B).squared_length()), 1e-9);
  const auto source = mesh_source_cap(c);
  expect_ring(sweep<K>(c.volume, source), source.number_of_vertices(), 120);
}

TEST(ClosedSweep, ClosedSplineIsPeriodicThroughItsPoints) {
  const std::vector<Path_kernel::Point_3> points{{1, 0, 0}, {0, 2, 0.5}, {-1, 0, 0}, {0, -1, -0.3}, {1, 0, 0}};
  const Sweep_path path = Sweep_path::closed_spline(points);
  EXPECT_TRUE(path.closed());
  EXPECT_LT(std::sqrt((path.point(1) - path.point(0)).squared_length()), 1e-12);
  // Through every point; tangent and curvature continuous across the closure.
  for (const auto& p : points) {
    double nearest = HUGE_VAL;
    for (int i = 0; i <= 20000; ++i) nearest = std::min(nearest, std::sqrt((path.point(i / 20000.0) - p).squared_length()));
    EXPECT_LT(nearest, 1e-3);
  }
  // C1 everywhere: the second derivatives that a wrong cyclic solve gives leave tangent jumps at
  // the knots, and the closure is a knot like the others.
  EXPECT_LT(std::sqrt((path.tangent(1 - 1e-9) - path.tangent(1e-9)).squared_length()), 1e-6);
  double jump = 0;
  for (int i = 0; i <= 100000; ++i) {
    const double t = i / 100000.0;
    jump = std::max(jump, std::sqrt((path.tangent(t + 1e-7) - path.tangent(t - 1e-7)).squared_length()));
  }
  EXPECT_LT(jump, 1e-4);
  EXPECT_FALSE(Sweep_path::spline(points).closed());  // natural: the tangent jumps at the ends
  test_support::expect_error([&] { Sweep_path::closed_spline({{0, 0, 0}, {1, 0, 0}}); }, Error_code::invalid_argument, "needs at least 3 points, got 2");
  test_support::expect_error([&] { Sweep_path::closed_spline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}}); }, Error_code::invalid_argument,
                             "points 2 and 3 coincide");
}

TEST(ClosedSweep, WhatCannotCloseIsRefusedWithTheReason) {
  // The case-file reader reports the profile sweep's errors as parse errors of the file.
  const auto refused = [](const std::function<void()>& f, const std::string& part) {
    test_support::expect_error(f, Error_code::parse_error, part);
  };
  test_support::expect_error([] { const auto c = revolve(360, 2); sweep<K>(c.volume, mesh_source_cap(c)); }, Error_code::invalid_argument,
          "a closed sweep (the target cap lies on the source cap) needs at least 3 layers, it has 2");
  refused([] { revolve(360, 12, R"(, "scale": [1, 0.5])"); }, "the path is closed, but the section at t = 1 lies up to");
  refused([] { revolve(360, 12, R"(, "twist": {"degrees": 90})"); },
          "the twist must be a whole number of turns for the ends to meet; it turns by 90 degrees");
  refused([] { revolve(400, 12); }, "arc path: it turns by 400.000000 degrees, more than a full turn");
  refused([] {
    parse(R"({"path": {"composite": [{"segment": {"from": [0, 0, 0], "to": [4, 0, 0]}}, {"segment": {"to": [4, 4, 0]}},
             {"segment": {"to": [0, 4, 0]}}, {"segment": {"to": [0, 0, 0]}}]}, "initial_normal": [0, 0, 1], )" +
          std::string(square_with_hole) + R"(, "layers": 12})");
  }, "the path ends where it starts but its tangent turns there by 90 degrees");
}

// ---- Fidelity of the caps and of the volume (issue 15, item 1).

TEST(Fidelity, DescriptionVolumeIsExactWhereKnown) {
  const auto volume_of = [](const std::string& text) {
    const auto j = nlohmann::json::parse(text);
    Profile_sweep_3 d;
    d.path = Sweep_path::arc({0, 0, 0}, {2, 0, 0}, {0, 0, 1}, 2 * pi);
    d.initial_normal = Path_kernel::Vector_3(0, 0, 1);
    d.source = Profile(Profile_loop::polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, Node_distribution::uniform(4)),
                       {Profile_loop({Profile_piece::circle({0, 0}, 0.2, Node_distribution::uniform(16))})});
    if (j.contains("straight")) {
      d.path = Sweep_path::segment({0, 0, 0}, {0, 0, 3});
      d.initial_normal = Path_kernel::Vector_3(1, 0, 0);
    }
    if (j.contains("scale")) d.scale = linear_law(1, 0.5);
    if (j.contains("twist")) d.twist = linear_law(0, pi / 2);
    if (j.contains("offset")) d.source = Profile(Profile_loop({Profile_piece::circle({0.3, 0}, 0.5, Node_distribution::uniform(24))}));
    if (j.contains("height")) d.source_height = [](double p, double q) { return 0.1 * p * q; };
    return profile_sweep_volume(Profile_sweep_map(d));
  };
  const double section = 1 - pi * 0.04;
  // Pappus for the ring; a straight prism; a taper (the area goes as the scale squared: 7/12);
  // a twist changes nothing; a disc off the path along N (the ring's axis here), so its
  // centroid still runs at radius 2.
  EXPECT_NEAR(volume_of("{}") / (2 * pi * 2 * section), 1, 1e-6);
  EXPECT_NEAR(volume_of(R"({"straight": 1})") / (3 * section), 1, 1e-6);
  EXPECT_NEAR(volume_of(R"({"straight": 1, "scale": 1})") / (3 * section * 7 / 12), 1, 1e-6);
  EXPECT_NEAR(volume_of(R"({"straight": 1, "scale": 1, "twist": 1})") / (3 * section * 7 / 12), 1, 1e-6);
  EXPECT_NEAR(volume_of(R"({"offset": 1})") / (2 * pi * 2 * pi * 0.25), 1, 1e-6);
  EXPECT_TRUE(std::isnan(volume_of(R"({"straight": 1, "height": 1})")));
}

TEST(Fidelity, CapFacesAreMeasuredAgainstTheTrueCaps) {
  // Planar caps: the faces lie on them. A dome over a coarse cap: the faces' centres sit below
  // it (the cap mesh is bilinear).
  const auto planar = square_sweep(6, "1", R"("layers": 2)");
  const auto flat = sweep<K>(planar.volume, mesh_source_cap(planar));
  EXPECT_LT(flat.statistics.max_cap_deviation, 1e-12);
  const auto domed = parse(R"({"path": {"segment": {"from": [0, 0, 0], "to": [0, 0, 2]}}, "profile": {)" +
                           std::string(unit_square) + R"js(4}}}, "caps": {"target_height": "2*(0.5 - p*p - q*q)"},
                           "mesher": {"structured": {}}, "layers": 4})js");
  const auto result = sweep<K>(domed.volume, mesh_source_cap(domed));
  // A face of width 1/4 on the dome h = 1 - 2 (p^2 + q^2): its centre is below the surface by
  // 2 (1/8)^2 * 2 = 1/16 at most (the bilinear interpolant's error), 1/4 of its size.
  EXPECT_GT(result.statistics.max_cap_deviation, 0.1);
  EXPECT_LT(result.statistics.max_cap_deviation, 0.26);
}
