// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of quality.h: the Verdict reference values of quality_metrics.md, the sweep identity
// SJ_hex = SJ_quad cos(alpha), the exact inversion test, and the mesh report and its JSON.
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/quality.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <random>

namespace {

namespace S = Sweep_mesher_3;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <class K>
std::array<typename K::Point_3, 8> hex(const std::array<std::array<double, 3>, 8>& c) {
  std::array<typename K::Point_3, 8> p;
  for (int i = 0; i < 8; ++i) p[i] = typename K::Point_3(c[i][0], c[i][1], c[i][2]);
  return p;
}

template <class K>
std::array<typename K::Point_3, 4> quad(const std::array<std::array<double, 2>, 4>& c) {
  std::array<typename K::Point_3, 4> p;
  for (int i = 0; i < 4; ++i) p[i] = typename K::Point_3(c[i][0], c[i][1], 0);
  return p;
}

using Coordinates = std::array<std::array<double, 3>, 8>;
const Coordinates unit_cube = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

template <class K>
class Quality_kernel : public ::testing::Test {};
using Kernels = ::testing::Types<Epick, Epeck>;
TYPED_TEST_SUITE(Quality_kernel, Kernels);

const double tol = 1e-5;

TYPED_TEST(Quality_kernel, hex_reference_values) {
  using K = TypeParam;
  struct Case {
    const char* name;
    Coordinates c;
    double sj, condition, skew, taper;  // NaN: not in the table
  };
  const double na = std::nan("");
  const double h = std::sqrt(0.5);
  const Case cases[] = {
      {"unit cube", unit_cube, 1, 1, 0, 0},
      {"box 1x1x3",
       {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 3}, {1, 0, 3}, {1, 1, 3}, {0, 1, 3}}},
       1, 1.60631, 0, 0},
      {"top shifted",
       {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
         {0.5, 0, 1}, {1.5, 0, 1}, {1.5, 1, 1}, {0.5, 1, 1}}},
       0.894427, 1.08333, 0.447214, 0},
      {"top shrunk",
       {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
         {0.25, 0.25, 1}, {0.75, 0.25, 1}, {0.75, 0.75, 1}, {0.25, 0.75, 1}}},
       0.942809, 1.30969, 0, 0.333333},
      {"reversed",
       {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
       -1, na, na, na},
      {"P6 moved",
       {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
         {0, 0, 1}, {1, 0, 1}, {0.3, 0.3, 0.3}, {0, 1, 1}}},
       -0.993841, na, na, na},
      {"top turned 45 degrees",
       {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
         {0.5, 0.5 - h, 1}, {0.5 + h, 0.5, 1}, {0.5, 0.5 + h, 1}, {0.5 - h, 0.5, 1}}},
       0.879465, 1.097631, na, na},
      {"perturbed cube",
       {{{0, 0, 0}, {1.1, 0.05, 0}, {1, 0.9, 0.1}, {-0.1, 1, 0},
         {0.05, 0.1, 0.9}, {1, 0, 1.2}, {1.1, 1.1, 1}, {0, 0.95, 1.05}}},
       0.882709, 1.10583, 0.118761, 0.081041},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto p = hex<K>(c.c);
    const S::Hex_quality q = S::hex_quality(p);
    EXPECT_NEAR(q.scaled_jacobian, c.sj, tol);
    EXPECT_DOUBLE_EQ(S::hex_scaled_jacobian(p), q.scaled_jacobian);
    if (!std::isnan(c.condition)) EXPECT_NEAR(q.condition, c.condition, tol);
    if (!std::isnan(c.skew)) EXPECT_NEAR(q.skew, c.skew, tol);
    if (!std::isnan(c.taper)) EXPECT_NEAR(q.taper, c.taper, tol);
    EXPECT_EQ(S::is_inverted<K>(p), c.sj < 0);
    if (c.sj < 0) {
      EXPECT_EQ(q.condition, std::numeric_limits<double>::infinity());
      EXPECT_LT(q.jacobian, 0);
    }
  }
}

TYPED_TEST(Quality_kernel, jacobian_and_edge_ratio_over_twelve_edges) {
  using K = TypeParam;
  const auto box = hex<K>(
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 3}, {1, 0, 3}, {1, 1, 3}, {0, 1, 3}}});
  const S::Hex_quality q = S::hex_quality(box);
  EXPECT_NEAR(q.edge_ratio, 3, 1e-12);  // Verdict 1.4.5 / VTK 9.1 would say 1
  EXPECT_NEAR(q.jacobian, 3, 1e-12);
  EXPECT_NEAR(S::hex_quality(hex<K>(unit_cube)).edge_ratio, 1, 1e-12);
  // A box 2 x 0.5 x 1: longest 2 (an x edge), shortest 0.5 (a y edge).
  const auto box2 = hex<K>({{{0, 0, 0}, {2, 0, 0}, {2, 0.5, 0}, {0, 0.5, 0},
                             {0, 0, 1}, {2, 0, 1}, {2, 0.5, 1}, {0, 0.5, 1}}});
  EXPECT_NEAR(S::hex_quality(box2).edge_ratio, 4, 1e-12);
  EXPECT_NEAR(S::hex_quality(box2).jacobian, 1, 1e-12);
}

TYPED_TEST(Quality_kernel, quad_reference_values) {
  using K = TypeParam;
  const double s3 = std::sqrt(3.0) / 2;
  struct Case {
    const char* name;
    std::array<std::array<double, 2>, 4> c;
    double sj, aspect;
  };
  const Case cases[] = {
      {"unit square", {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 1, 1},
      {"unit square clockwise", {{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}, 1, 1},
      {"3x1 rectangle", {{{0, 0}, {3, 0}, {3, 1}, {0, 1}}}, 1, 2},
      {"60 degree rhombus", {{{0, 0}, {1, 0}, {1.5, s3}, {0.5, s3}}}, 0.866025, 1.154701},
      {"trapezoid", {{{0, 0}, {2, 0}, {1.5, 1}, {0.5, 1}}}, 0.894427, 1.745356},
      {"dart", {{{0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}}}, -0.8, std::nan("")},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const S::Quad_quality q = S::quad_quality(quad<K>(c.c));
    EXPECT_NEAR(q.scaled_jacobian, c.sj, tol);
    if (!std::isnan(c.aspect)) EXPECT_NEAR(q.aspect_ratio, c.aspect, tol);
  }
}

// Sweeping a planar counter-clockwise quad along d at angle a from its normal scales every
// corner's sine, and the centre's, by cos a.
TEST(Quality, straight_sweep_scales_quad_scaled_jacobian_by_cosine) {
  const std::array<std::array<double, 2>, 4> quads[] = {
      {{{0, 0}, {2, 0}, {1.5, 1}, {0.5, 1}}},
      {{{0, 0}, {1, 0}, {1.5, std::sqrt(3.0) / 2}, {0.5, std::sqrt(3.0) / 2}}},
      {{{0.2, -0.1}, {1.3, 0.2}, {1.1, 0.9}, {-0.2, 0.7}}}};
  for (const auto& qc : quads) {
    const auto base = quad<Epick>(qc);
    const double quad_sj = S::quad_quality(base).scaled_jacobian;
    for (double degrees : {0.0, 25.0, 50.0, 70.0}) {
      for (double phi : {0.0, 1.0, 2.5}) {
        const double a = degrees * M_PI / 180, height = 0.7;
        const Epick::Vector_3 d(height * std::sin(a) * std::cos(phi),
                                height * std::sin(a) * std::sin(phi), height * std::cos(a));
        std::array<Epick::Point_3, 8> p;
        for (int i = 0; i < 4; ++i) {
          p[i] = base[i];
          p[i + 4] = base[i] + d;
        }
        EXPECT_NEAR(S::hex_scaled_jacobian(p), quad_sj * std::cos(a), 1e-12)
            << "angle " << degrees << " azimuth " << phi;
      }
    }
  }
}

// 2x2x2 unit cubes: node 0 and node 26 (grid corners, each in one hex) moved, hex 5 listed
// top face first (reversed). Layer = z index, volume = x index.
template <class K>
S::Hex_mesh<typename K::Point_3> two_by_two_by_two() {
  S::Hex_mesh<typename K::Point_3> mesh;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) mesh.points.emplace_back(i, j, k);
  mesh.points[0] = typename K::Point_3(0.3, 0.2, 0.1);
  mesh.points[26] = typename K::Point_3(2.4, 2.6, 1.6);
  for (std::uint32_t c = 0; c < 2; ++c)
    for (std::uint32_t b = 0; b < 2; ++b)
      for (std::uint32_t a = 0; a < 2; ++a) {
        const auto n = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
          return (a + i) + 3 * (b + j) + 9 * (c + k);
        };
        typename S::Hex_mesh<typename K::Point_3>::Hexahedron h = {
            n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0),
            n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)};
        if (a == 1 && b == 0 && c == 1) std::rotate(h.begin(), h.begin() + 4, h.end());
        mesh.hexes.push_back(h);
        mesh.hex_layer.push_back(std::int32_t(c));
        mesh.hex_volume.push_back(std::int32_t(a));
      }
  return mesh;
}

template <class Point_3>
std::array<Point_3, 8> hex_points(const S::Hex_mesh<Point_3>& mesh, std::size_t h) {
  std::array<Point_3, 8> p;
  for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
  return p;
}

TYPED_TEST(Quality_kernel, report_of_small_mesh) {
  using K = TypeParam;
  const auto mesh = two_by_two_by_two<K>();
  const double sj0 = S::hex_scaled_jacobian(hex_points(mesh, 0));
  const double sj7 = S::hex_scaled_jacobian(hex_points(mesh, 7));
  // Premises: the moved corners give distinct, moderate values; the others are cubes.
  ASSERT_GT(sj0, 0.2);
  ASSERT_GT(sj7, 0.2);
  ASSERT_LT(sj0, 0.95);
  ASSERT_LT(sj7, sj0);
  for (std::size_t h : {1, 2, 3, 4, 6}) EXPECT_NEAR(S::hex_scaled_jacobian(hex_points(mesh, h)), 1, 1e-15);
  EXPECT_EQ(S::hex_scaled_jacobian(hex_points(mesh, 5)), -1);

  const S::Quality_report r = S::quality_report<K>(mesh, S::parameters::worst_count(3));
  EXPECT_EQ(r.hexes, 8u);
  EXPECT_EQ(r.nodes, 27u);
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_EQ(r.inverted_hexes, std::vector<std::size_t>{5});
  EXPECT_EQ(r.min_scaled_jacobian, -1);
  EXPECT_NEAR(r.mean_scaled_jacobian, (5 - 1 + sj0 + sj7) / 8, 1e-15);
  EXPECT_EQ(r.fraction_below_0_2, 1.0 / 8);
  const double c0 = S::hex_quality(hex_points(mesh, 0)).condition;
  const double c7 = S::hex_quality(hex_points(mesh, 7)).condition;
  EXPECT_GT(std::max(c0, c7), 1.01);
  EXPECT_DOUBLE_EQ(r.max_condition, std::max(c0, c7));  // hex 5's infinity is left out

  ASSERT_EQ(r.layers.size(), 2u);
  EXPECT_EQ(r.layers[0].layer, 0);
  EXPECT_EQ(r.layers[0].hexes, 4u);
  EXPECT_DOUBLE_EQ(r.layers[0].min_scaled_jacobian, sj0);
  EXPECT_NEAR(r.layers[0].mean_scaled_jacobian, (3 + sj0) / 4, 1e-15);
  EXPECT_EQ(r.layers[1].layer, 1);
  EXPECT_EQ(r.layers[1].hexes, 4u);
  EXPECT_EQ(r.layers[1].min_scaled_jacobian, -1);
  EXPECT_NEAR(r.layers[1].mean_scaled_jacobian, (1 - 1 + 1 + sj7) / 4, 1e-15);

  ASSERT_EQ(r.worst.size(), 3u);
  EXPECT_EQ(r.worst[0].index, 5u);
  EXPECT_EQ(r.worst[0].layer, 1);
  EXPECT_EQ(r.worst[0].volume, 1);
  EXPECT_EQ(r.worst[0].scaled_jacobian, -1);
  EXPECT_NEAR(r.worst[0].centroid[0], 1.5, 1e-15);
  EXPECT_NEAR(r.worst[0].centroid[1], 0.5, 1e-15);
  EXPECT_NEAR(r.worst[0].centroid[2], 1.5, 1e-15);
  EXPECT_EQ(r.worst[1].index, 7u);
  EXPECT_DOUBLE_EQ(r.worst[1].scaled_jacobian, sj7);
  EXPECT_EQ(r.worst[1].volume, 1);
  EXPECT_NEAR(r.worst[1].centroid[0], (1 + 2 + 2 + 1 + 1 + 2 + 2.4 + 1) / 8.0, 1e-15);
  EXPECT_EQ(r.worst[2].index, 0u);
  EXPECT_EQ(r.worst[2].layer, 0);
  EXPECT_EQ(r.worst[2].volume, 0);

  const std::vector<double> sj = S::scaled_jacobians(mesh);
  ASSERT_EQ(sj.size(), 8u);
  EXPECT_EQ(sj[5], -1);
  EXPECT_DOUBLE_EQ(sj[0], sj0);
  EXPECT_DOUBLE_EQ(sj[7], sj7);

  // Without layers: no per-layer lines, worst hexes report layer -1.
  auto plain = mesh;
  plain.hex_layer.clear();
  plain.hex_volume.clear();
  const S::Quality_report p = S::quality_report<K>(plain);
  EXPECT_TRUE(p.layers.empty());
  ASSERT_EQ(p.worst.size(), 8u);  // fewer hexes than the 10 asked for
  EXPECT_EQ(p.worst[0].layer, -1);
  EXPECT_EQ(p.worst[0].volume, 0);
  EXPECT_EQ(p.worst.back().scaled_jacobian, 1);
  EXPECT_TRUE(S::quality_report<K>(plain, S::parameters::worst_count(0)).worst.empty());
}

TEST(Quality, json_and_text) {
  const auto mesh = two_by_two_by_two<Epick>();
  S::Quality_report r = S::quality_report<Epick>(mesh, S::parameters::worst_count(2));
  r.seconds = 0.25;
  const nlohmann::json j = nlohmann::json::parse(S::to_json(r));
  EXPECT_EQ(j["hexes"], 8);
  EXPECT_EQ(j["nodes"], 27);
  EXPECT_EQ(j["inverted"], 1);
  EXPECT_EQ(j["min_scaled_jacobian"].get<double>(), -1);
  EXPECT_EQ(j["mean_scaled_jacobian"].get<double>(), r.mean_scaled_jacobian);  // round trip
  EXPECT_EQ(j["max_condition"].get<double>(), r.max_condition);
  EXPECT_EQ(j["fraction_below_0_2"].get<double>(), 0.125);
  EXPECT_EQ(j["seconds"].get<double>(), 0.25);
  ASSERT_EQ(j["layers"].size(), 2u);
  EXPECT_EQ(j["layers"][1]["layer"], 1);
  EXPECT_EQ(j["layers"][1]["hexes"], 4);
  EXPECT_EQ(j["layers"][1]["min_scaled_jacobian"].get<double>(), -1);
  ASSERT_EQ(j["worst"].size(), 2u);
  EXPECT_EQ(j["worst"][0]["index"], 5);
  EXPECT_EQ(j["worst"][0]["centroid"][2].get<double>(), 1.5);
  EXPECT_EQ(j["worst"][1]["scaled_jacobian"].get<double>(), r.worst[1].scaled_jacobian);
  EXPECT_EQ(j["inverted_hexes"], nlohmann::json::array({5}));

  const std::string text = S::to_text(r);
  EXPECT_NE(text.find("8 hexahedra, 27 nodes, 1 inverted (#5)"), std::string::npos) << text;
  EXPECT_NE(text.find("min -1, mean "), std::string::npos) << text;
  EXPECT_NE(text.find("12.5% below 0.2"), std::string::npos) << text;
  EXPECT_NE(text.find("worst hex #5 (layer 1, volume 1)"), std::string::npos) << text;

  // Undefined statistics are null, not NaN or inf: an empty mesh, and a mesh of one reversed
  // hex (no hex is left for max_condition).
  const nlohmann::json empty = nlohmann::json::parse(
      S::to_json(S::quality_report<Epick>(S::Hex_mesh<Epick::Point_3>())));
  EXPECT_EQ(empty["hexes"], 0);
  EXPECT_TRUE(empty["min_scaled_jacobian"].is_null());
  EXPECT_TRUE(empty["mean_scaled_jacobian"].is_null());
  EXPECT_TRUE(empty["fraction_below_0_2"].is_null());
  EXPECT_TRUE(empty["layers"].empty());
  S::Hex_mesh<Epick::Point_3> one;
  for (int i : {4, 5, 6, 7, 0, 1, 2, 3})
    one.points.emplace_back(unit_cube[i][0], unit_cube[i][1], unit_cube[i][2]);
  one.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  const nlohmann::json reversed = nlohmann::json::parse(S::to_json(S::quality_report<Epick>(one)));
  EXPECT_EQ(reversed["inverted"], 1);
  EXPECT_TRUE(reversed["max_condition"].is_null());
  EXPECT_EQ(reversed["min_scaled_jacobian"].get<double>(), -1);
}

TEST(Quality, bad_meshes_are_named) {
  auto mesh = two_by_two_by_two<Epick>();
  mesh.hexes[3][6] = 27;
  try {
    S::quality_report<Epick>(mesh);
    FAIL() << "no error";
  } catch (const S::Sweep_error& e) {
    EXPECT_EQ(e.code(), S::Error_code::invalid_mesh);
    EXPECT_NE(std::string(e.what()).find("hex 3 refers to node 27"), std::string::npos) << e.what();
  }
  EXPECT_THROW(S::scaled_jacobians(mesh), S::Sweep_error);

  mesh = two_by_two_by_two<Epick>();
  mesh.hex_layer.pop_back();
  try {
    S::quality_report<Epick>(mesh);
    FAIL() << "no error";
  } catch (const S::Sweep_error& e) {
    EXPECT_EQ(e.code(), S::Error_code::invalid_mesh);
    EXPECT_NE(std::string(e.what()).find("hex_layer has 7 entries for 8 hexes"), std::string::npos)
        << e.what();
  }

  mesh = two_by_two_by_two<Epick>();
  mesh.points[13] = Epick::Point_3(1, std::nan(""), 1);
  try {
    S::quality_report<Epick>(mesh);
    FAIL() << "no error";
  } catch (const S::Sweep_error& e) {
    EXPECT_EQ(e.code(), S::Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("point 13"), std::string::npos) << e.what();
  }
}

// Corner 0 of a hex positive by 1e-30 relative, in rational coordinates (thirds, sevenths) that
// doubles cannot hold: the exact predicate tells the two signs apart, but in doubles, as VTK
// measures it, the hex has no volume; by the one inversion rule (doc/quality.md) it is counted
// inverted either way, by is_inverted and the report alike.
TEST(Quality, epeck_corner_positive_by_a_tiny_margin) {
  using FT = Epeck::FT;
  const FT M[3][3] = {{FT(1), FT(1) / 3, FT(0)}, {FT(1) / 7, FT(1), FT(1) / 5}, {FT(0), FT(1) / 11, FT(1)}};
  const FT t[3] = {FT(1) / 3, FT(2) / 7, FT(5) / 13};
  for (int sign : {+1, -1}) {
    const FT eps = FT(sign) / FT(1e30);
    std::array<Epeck::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) {
      FT q[3] = {FT(unit_cube[i][0]), FT(unit_cube[i][1]), FT(unit_cube[i][2])};
      if (i == 4) q[2] = eps;  // P4 = P0 + eps * column 3 of M: corners 0 and 4 have alpha ~ eps
      FT c[3];
      for (int r = 0; r < 3; ++r) c[r] = t[r] + M[r][0] * q[0] + M[r][1] * q[1] + M[r][2] * q[2];
      p[i] = Epeck::Point_3(c[0], c[1], c[2]);
    }
    // The exact alpha of every corner, from the table, in exact arithmetic.
    bool exact_inverted = false;
    for (const auto& k : S::internal::hex_corners) {
      const Epeck::Vector_3 a = p[k[1]] - p[k[0]], b = p[k[2]] - p[k[0]], c = p[k[3]] - p[k[0]];
      if (CGAL::sign(a * CGAL::cross_product(b, c)) != CGAL::POSITIVE) exact_inverted = true;
    }
    EXPECT_EQ(exact_inverted, sign < 0);
    EXPECT_TRUE(S::is_inverted<Epeck>(p));
    // Premise: rounded to doubles, P4 and P0 coincide, so a double computation sees no volume.
    EXPECT_EQ(CGAL::to_double(p[4].x()), CGAL::to_double(p[0].x()));
    EXPECT_EQ(CGAL::to_double(p[4].z()), CGAL::to_double(p[0].z()));
    EXPECT_LE(S::hex_scaled_jacobian(p), 0.0);

    S::Hex_mesh<Epeck::Point_3> mesh;
    mesh.points.assign(p.begin(), p.end());
    mesh.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
    EXPECT_EQ(S::quality_report<Epeck>(mesh).inverted, 1u);
  }
}

// Hexes with corner 0 on the plane of P1, P3, P4 to a few ulps, rotated and moved: the report's
// double filter must hand every doubtful corner to the exact predicate.
TEST(Quality, epick_report_agrees_with_exact_predicate_near_flat_corners) {
  std::mt19937_64 rng(12345);
  const auto uniform = [&]() { return double(rng() >> 11) * 0x1.0p-53; };  // [0,1)
  S::Hex_mesh<Epick::Point_3> mesh;
  std::size_t exact_count = 0, naive_wrong = 0;
  for (std::uint32_t h = 0; h < 3000; ++h) {
    // A rotation from a random unit quaternion and an offset below 0.5.
    double w = uniform() - 0.5, x = uniform() - 0.5, y = uniform() - 0.5, z = uniform() - 0.5;
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    const double o[3] = {0.5 * uniform(), 0.5 * uniform(), 0.5 * uniform()};
    Coordinates c = unit_cube;
    c[0] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    std::array<Epick::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) {
      double v[3];
      for (int r = 0; r < 3; ++r)
        v[r] = o[r] + R[r][0] * c[i][0] + R[r][1] * c[i][1] + R[r][2] * c[i][2];
      if (i == 0)
        for (double& vr : v) vr += double(int(rng() % 17) - 8) * (std::nextafter(vr, 2 * vr) - vr);
      p[i] = Epick::Point_3(v[0], v[1], v[2]);
    }
    for (const auto& q : p) mesh.points.push_back(q);
    mesh.hexes.push_back({8 * h, 8 * h + 1, 8 * h + 2, 8 * h + 3, 8 * h + 4, 8 * h + 5, 8 * h + 6, 8 * h + 7});

    const bool exact = S::is_inverted<Epick>(p);
    exact_count += exact;
    const Epick::Vector_3 a = p[1] - p[0], b = p[3] - p[0], cc = p[4] - p[0];
    const bool naive = !(a * CGAL::cross_product(b, cc) > 0);
    naive_wrong += naive != exact;
  }
  // Premises: both outcomes occur and a plain double evaluation gets some of them wrong.
  EXPECT_GT(exact_count, 100u);
  EXPECT_LT(exact_count, 2900u);
  EXPECT_GT(naive_wrong, 0u);

  const S::Quality_report r = S::quality_report<Epick>(mesh);
  EXPECT_EQ(r.inverted, exact_count);
  std::vector<std::size_t> listed;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    if (listed.size() < S::Quality_report::max_listed_inverted &&
        S::is_inverted<Epick>(hex_points(mesh, h)))
      listed.push_back(h);
  EXPECT_TRUE(r.inverted_hexes == listed);
}

} // namespace

namespace {

// Unit cubes at the given offsets, each with its own 8 nodes.
S::Hex_mesh<Epick::Point_3> cubes(const std::vector<std::array<double, 3>>& offsets) {
  S::Hex_mesh<Epick::Point_3> mesh;
  for (const auto& o : offsets) {
    const auto first = std::uint32_t(mesh.points.size());
    for (const auto& c : unit_cube) mesh.points.emplace_back(c[0] + o[0], c[1] + o[1], c[2] + o[2]);
    mesh.hexes.push_back({first, first + 1, first + 2, first + 3, first + 4, first + 5, first + 6, first + 7});
  }
  return mesh;
}

} // namespace

TEST(Boundary, conforming_block_has_no_intersection) {
  // The 2x2x2 block: 24 boundary faces, each on a side of the block (its four nodes share a
  // grid co-ordinate, 0 or 2); neighbours meet in edges and nodes only.
  const auto mesh = two_by_two_by_two<Epick>();
  const auto faces = S::boundary_faces(mesh);
  EXPECT_EQ(faces.size(), 24u);
  for (const auto& f : faces) {
    bool on_a_side = false;
    for (std::uint32_t axis = 0, stride = 1; axis < 3; ++axis, stride *= 3) {
      const std::uint32_t first = mesh.hexes[f.hex][S::outward_hex_faces[f.face][0]] / stride % 3;
      bool same = first != 1;
      for (int i : S::outward_hex_faces[f.face]) same = same && mesh.hexes[f.hex][i] / stride % 3 == first;
      on_a_side = on_a_side || same;
    }
    EXPECT_TRUE(on_a_side) << "hex " << f.hex << " face " << int(f.face);
  }
  const auto check = S::check_boundary(mesh);
  EXPECT_EQ(check.faces, 24u);
  EXPECT_EQ(check.intersecting_pairs, 0u);
  EXPECT_TRUE(check.intersections.empty());
}

TEST(Boundary, overlapping_and_coincident_cubes_are_found) {
  EXPECT_EQ(S::check_boundary(cubes({{0, 0, 0}, {3, 0, 0}})).intersecting_pairs, 0u);
  const auto overlap = S::check_boundary(cubes({{0, 0, 0}, {0.5, 0.25, 0.125}}));
  EXPECT_EQ(overlap.faces, 12u);
  EXPECT_GT(overlap.intersecting_pairs, 0u);
  for (const auto& [a, b] : overlap.intersections) EXPECT_NE(a.hex, b.hex);
  // Side by side without shared nodes: the mesh is not conforming, the faces at x = 1 overlap.
  const auto coincident = S::check_boundary(cubes({{0, 0, 0}, {1, 0, 0}}));
  bool found = false;
  for (const auto& [a, b] : coincident.intersections)
    found = found || (a.hex == 0 && a.face == 3 && b.hex == 1 && b.face == 5);
  EXPECT_TRUE(found) << "face x = 1 of cube 0 against face x = 1 of cube 1";
  // A cube inside another crosses no face: that is for the inversion test to see, not this one.
  auto nested = cubes({{0, 0, 0}});
  for (const auto& c : unit_cube) nested.points.emplace_back(0.25 + 0.5 * c[0], 0.25 + 0.5 * c[1], 0.25 + 0.5 * c[2]);
  nested.hexes.push_back({8, 9, 10, 11, 12, 13, 14, 15});
  EXPECT_EQ(S::check_boundary(nested).intersecting_pairs, 0u);
}

TEST(Boundary, hex_folded_back_over_its_neighbour) {
  // A second hex on the face x = 1 of the unit cube whose far face lies at x = 0.5, inside
  // the cube: it is inverted, and its faces cross the cube's, sharing edges and nodes with them.
  auto mesh = cubes({{0, 0, 0}});
  const std::uint32_t a = 8;
  for (const auto& p : {std::array<double, 3>{0.5, 0, 0}, {0.5, 1, 0}, {0.5, 1, 1}, {0.5, 0, 1}})
    mesh.points.emplace_back(p[0], p[1], p[2]);
  mesh.hexes.push_back({1, a, a + 1, 2, 5, a + 3, a + 2, 6});
  const auto check = S::check_boundary(mesh);
  EXPECT_EQ(check.faces, 10u);
  EXPECT_GT(check.intersecting_pairs, 0u);
  EXPECT_EQ(S::quality_report<Epick>(mesh).inverted, 1u);
}

TEST(Boundary, bad_faces_are_named) {
  const auto mesh = cubes({{0, 0, 0}});
  try {
    S::check_boundary(mesh, {{3, 0}});
    ADD_FAILURE() << "no error";
  } catch (const S::Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("face 0 of hex 3 is not in the mesh"), std::string::npos) << e.what();
  }
}
