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

#include <cmath>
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
  // 180 degrees per layer: every hex passes through the axis, and the quality gate's
  // boundary test sees the layers cross one another (the hexes themselves are flat, not
  // inverted). A hundred layers give a valid mesh.
  const auto coarse = square_sweep(6, "1", R"("twist": {"degrees": 720}, "layers": 4)");
  const auto folded = sweep<K>(coarse.volume, mesh_source_cap(coarse));
  EXPECT_GT(folded.boundary.intersecting_pairs, 0u);
  EXPECT_LT(folded.report.min_scaled_jacobian, 1e-6);

  const auto fine = square_sweep(6, "1", R"("twist": {"degrees": 720}, "layers": 100)");
  const auto result = sweep<K>(fine.volume, mesh_source_cap(fine));
  expect_valid(result);
  EXPECT_EQ(result.mesh.hexes.size(), 3600u);
}
