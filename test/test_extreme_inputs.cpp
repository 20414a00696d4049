// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme but legitimate inputs: a thousand layers, a loop of two thousand nodes, a volume a
// millionth thick, a gap thinner than the element size, a twist of 720 degrees. Each gives a
// valid mesh or a clear error, never a crash or an inverted mesh reported as good. (Ten
// million hexes: benchmark/bench_extrusion --large, since tests never measure memory or time.)
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/read_case_file.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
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
