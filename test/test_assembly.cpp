// SPDX-License-Identifier: GPL-3.0-or-later
// Assemblies of sweep volumes: the power chain of Fig. 9 (the built-in case) as one conforming
// hex mesh (no duplicated node, every interior face in two hexes of opposite orientation, a
// closed boundary, twelve connected volumes), the interval matching and its conflict messages,
// and the errors of the assembly layer.
#include <Sweep_mesher_3/Assembly_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>

#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/read_assembly_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <tuple>
#include <numeric>
#include <set>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = Hex_mesh<K::Point_3>;
using json = nlohmann::json;

namespace {

using test_support::Face_use;
using test_support::faces_of;
using test_support::opposite;

double tet_volume(const K::Point_3& a, const K::Point_3& b, const K::Point_3& c, const K::Point_3& d) {
  return CGAL::to_double(CGAL::volume(a, b, c, d));
}

// A hex's volume from the six tetrahedra around its 0-6 diagonal.
double hex_volume(const Mesh& mesh, std::size_t h) {
  const auto& x = mesh.hexes[h];
  const auto p = [&](int i) { return mesh.points[x[i]]; };
  return tet_volume(p(0), p(1), p(2), p(6)) + tet_volume(p(0), p(2), p(3), p(6)) + tet_volume(p(0), p(3), p(7), p(6)) +
         tet_volume(p(0), p(7), p(4), p(6)) + tet_volume(p(0), p(4), p(5), p(6)) + tet_volume(p(0), p(5), p(1), p(6));
}

struct Power_chain_fixture : ::testing::Test {
  static void SetUpTestSuite() {
    const auto start = std::chrono::steady_clock::now();
    chain = new Assembly_result<K>(mesh_assembly<K>(builtin_assembly<K>("power_chain")));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    faces = new std::map<std::array<std::uint32_t, 4>, std::vector<Face_use>>(faces_of(chain->mesh));
  }
  static void TearDownTestSuite() {
    delete faces;
    delete chain;
  }
  static std::size_t interval(const std::string& name) {
    for (const auto& [n, c] : chain->intervals)
      if (n == name) return c;
    ADD_FAILURE() << "no interval named " << name;
    return 0;
  }
  static Assembly_result<K>* chain;
  static std::map<std::array<std::uint32_t, 4>, std::vector<Face_use>>* faces;
  static double seconds;
};
Assembly_result<K>* Power_chain_fixture::chain = nullptr;
std::map<std::array<std::uint32_t, 4>, std::vector<Face_use>>* Power_chain_fixture::faces = nullptr;
double Power_chain_fixture::seconds = 0;

} // namespace

TEST_F(Power_chain_fixture, HasAboutThePapersHexCountAndNoInvertedHex) {
  const auto& r = chain->report;
  std::printf("power_chain: %zu hexes, %zu nodes, min scaled Jacobian %.4f, mean %.4f, worst condition %.3f, "
              "%.4f below 0.2; caps %.3f s, assembly %.3f s, all with quality %.3f s\n",
              r.hexes, r.nodes, r.min_scaled_jacobian, r.mean_scaled_jacobian, r.max_condition,
              r.fraction_below_0_2, chain->seconds_cap_meshing, chain->seconds_meshing, seconds);
  for (const auto& v : chain->volumes)
    std::printf("  %-16s %6zu hexes = %4zu quads x %2d layers, %zu shared sides\n", v.name.c_str(), v.hexes,
                v.cap_quads, v.layers, v.shared_sides);
  for (const auto& [name, count] : chain->intervals) std::printf("  interval %-26s %zu\n", name.c_str(), count);
  EXPECT_EQ(r.hexes, chain->mesh.hexes.size());
  EXPECT_GE(double(r.hexes), 0.75 * 33940);
  EXPECT_LE(double(r.hexes), 1.25 * 33940);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_GT(r.min_scaled_jacobian, 0.2);
  EXPECT_GT(r.mean_scaled_jacobian, 0.8);
}

TEST_F(Power_chain_fixture, NoTwoNodesCoincide) {
  const auto& points = chain->mesh.points;
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto key = [&](std::uint32_t i) { return std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()}; };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::size_t equal = 0;
  for (std::size_t i = 1; i < order.size(); ++i) equal += key(order[i - 1]) == key(order[i]);
  EXPECT_EQ(equal, 0u);
  // Nor nearly: the closest pair of nodes is far apart compared with the element size.
  double closest = HUGE_VAL;
  for (std::size_t i = 1; i < order.size(); ++i)
    for (std::size_t j = i; j-- > 0 && points[order[i]].x() - points[order[j]].x() < 0.01;)
      closest = std::min(closest, std::sqrt(CGAL::to_double(CGAL::squared_distance(points[order[i]], points[order[j]]))));
  EXPECT_GT(closest, 0.005);
  // Every node belongs to a hex.
  std::vector<bool> used(points.size(), false);
  for (const auto& h : chain->mesh.hexes)
    for (auto v : h) used[v] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

TEST_F(Power_chain_fixture, InteriorFacesAreSharedByTwoHexesInOppositeOrientation) {
  std::size_t interior = 0, boundary = 0, crowded = 0, same_orientation = 0;
  for (const auto& [key, uses] : *faces) {
    if (uses.size() == 1) ++boundary;
    else if (uses.size() == 2) {
      ++interior;
      same_orientation += !opposite(uses[0].nodes, uses[1].nodes);
    } else ++crowded;
  }
  EXPECT_EQ(crowded, 0u);
  EXPECT_EQ(same_orientation, 0u);
  EXPECT_EQ(6 * chain->mesh.hexes.size(), 2 * interior + boundary);
}

TEST_F(Power_chain_fixture, BoundaryFacesFormAClosedOrientedSurface) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& [key, uses] : *faces)
    if (uses.size() == 1)
      for (int i = 0; i < 4; ++i) ++directed[{uses[0].nodes[i], uses[0].nodes[(i + 1) % 4]}];
  std::size_t bad = 0;
  for (const auto& [edge, n] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    bad += n != 1 || back == directed.end() || back->second != 1;
  }
  EXPECT_EQ(bad, 0u);  // each boundary edge in exactly two boundary faces, once each way
  // The enclosed volume: plates (6 + pi) x 0.25 each, pins pi 0.45^2 over their length outside
  // the plates, less what the polygonal circles cut off.
  double volume = 0;
  for (std::size_t h = 0; h < chain->mesh.hexes.size(); ++h) volume += hex_volume(chain->mesh, h);
  const double pi = std::acos(-1.0), exact = 2 * 0.25 * (6 + pi) + 2 * pi * 0.45 * 0.45 * 1.0;
  EXPECT_NEAR(volume, exact, 0.01 * exact);
  EXPECT_LT(volume, exact);
}

TEST_F(Power_chain_fixture, TwelveVolumesEachConnectedAndInPlace) {
  const auto& mesh = chain->mesh;
  ASSERT_EQ(chain->volumes.size(), 12u);
  ASSERT_EQ(mesh.hex_volume.size(), mesh.hexes.size());
  std::set<std::int32_t> tags(mesh.hex_volume.begin(), mesh.hex_volume.end());
  EXPECT_EQ(tags.size(), 12u);
  EXPECT_EQ(*tags.begin(), 0);
  EXPECT_EQ(*tags.rbegin(), 11);

  // Connected: union of hexes across interior faces inside one volume.
  std::vector<std::size_t> parent(mesh.hexes.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const std::function<std::size_t(std::size_t)> root = [&](std::size_t x) {
    return parent[x] == x ? x : parent[x] = root(parent[x]);
  };
  for (const auto& [key, uses] : *faces)
    if (uses.size() == 2 && mesh.hex_volume[uses[0].hex] == mesh.hex_volume[uses[1].hex])
      parent[root(uses[0].hex)] = root(uses[1].hex);
  std::map<std::int32_t, std::set<std::size_t>> components;
  std::vector<std::size_t> hexes(12, 0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    components[mesh.hex_volume[h]].insert(root(h));
    ++hexes[std::size_t(mesh.hex_volume[h])];
  }
  for (const auto& [tag, roots] : components) EXPECT_EQ(roots.size(), 1u) << chain->volumes[std::size_t(tag)].name;

  // Per-volume counts: quads x layers, plates alike, pins alike; hexes inside their z range.
  const double cuts[6] = {-0.25, 0, 0.25, 0.75, 1, 1.25};
  for (std::size_t v = 0; v < 12; ++v) {
    const auto& s = chain->volumes[v];
    EXPECT_EQ(s.hexes, hexes[v]) << s.name;
    EXPECT_EQ(s.hexes, s.cap_quads * std::size_t(s.layers)) << s.name;
  }
  EXPECT_EQ(chain->volumes[0].name, "plate 1");
  EXPECT_EQ(chain->volumes[0].hexes, chain->volumes[1].hexes);
  for (std::size_t s = 0; s < 5; ++s) {
    EXPECT_EQ(chain->volumes[2 + s].hexes, chain->volumes[7 + s].hexes);
    EXPECT_EQ(chain->volumes[2 + s].cap_quads, chain->volumes[2].cap_quads);  // one disk mesh
  }
  // The pin segments in the holes take their sides from the plates.
  EXPECT_EQ(chain->volumes[3].shared_sides, 1u);
  EXPECT_EQ(chain->volumes[5].shared_sides, 1u);
  EXPECT_EQ(chain->volumes[2].shared_sides, 0u);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const int v = mesh.hex_volume[h];
    double lo, hi, x = 0, y = 0, z = 0;
    if (v < 2) { lo = v == 0 ? 0 : 0.75; hi = lo + 0.25; }
    else { lo = cuts[(v - 2) % 5]; hi = cuts[(v - 2) % 5 + 1]; }
    for (auto n : mesh.hexes[h]) {
      x += mesh.points[n].x() / 8;
      y += mesh.points[n].y() / 8;
      z += mesh.points[n].z() / 8;
    }
    ASSERT_TRUE(lo < z && z < hi) << chain->volumes[std::size_t(v)].name << " hex " << h << " at z = " << z;
    // Pin hexes inside their pin (A at x = -1.5), plate hexes outside both holes.
    const double from_axis = std::hypot(std::abs(x) - 1.5, y);
    if (v >= 2) ASSERT_TRUE(from_axis < 0.45 && (x < 0) == (v < 7)) << chain->volumes[std::size_t(v)].name;
    else ASSERT_GT(from_axis, 0.45) << "plate hex " << h;
  }
}

TEST_F(Power_chain_fixture, SharedFacesHaveTheMatchedCounts) {
  // Faces between two volumes: a plate and the pin segment in its hole share the hole's side
  // (rim nodes x plate layers); stacked pin segments share a whole disk; a plate and the pin
  // segments above and below it share nothing (they meet along a circle only).
  const auto& mesh = chain->mesh;
  std::map<std::pair<int, int>, std::size_t> between;
  const auto shared = [&](int a, int b) { return between[std::make_pair(a, b)]; };
  for (const auto& [key, uses] : *faces)
    if (uses.size() == 2) {
      const int a = mesh.hex_volume[uses[0].hex], b = mesh.hex_volume[uses[1].hex];
      if (a != b) ++between[{std::min(a, b), std::max(a, b)}];
    }
  EXPECT_EQ(between.size(), 4u + 8u);  // before shared() adds empty entries
  const std::size_t rim = interval("loop 'pin A circle at z=0'"), disk_quads = chain->volumes[2].cap_quads;
  EXPECT_EQ(shared(0, 3), rim * interval("layers of 'plate 1'"));
  EXPECT_EQ(shared(0, 8), rim * interval("layers of 'plate 1'"));
  EXPECT_EQ(shared(1, 5), rim * interval("layers of 'plate 2'"));
  EXPECT_EQ(shared(1, 10), rim * interval("layers of 'plate 2'"));
  for (int pin = 0; pin < 2; ++pin)
    for (int s = 0; s < 4; ++s) EXPECT_EQ(shared(2 + 5 * pin + s, 3 + 5 * pin + s), disk_quads);
  EXPECT_EQ(shared(0, 2), 0u);
  EXPECT_EQ(shared(0, 4), 0u);
  EXPECT_EQ(interval("loop 'pin A circle at z=0.75'"), rim);
  EXPECT_EQ(rim % 2, 0u);
  EXPECT_EQ(interval("layers of 'plate 1'"), interval("layers of 'pin B segment 2'"));
}

TEST(Interval_matching, GroupsTakeOneCountEvenWhereNeeded) {
  Interval_matching im;
  const auto a = im.add_edge("a", 1.0), b = im.add_edge("b", 1.24), c = im.add_edge("c", 0.3);
  const auto d = im.add_edge("d", 0.5);
  im.match(a, b, "a and b bound one face");
  im.require_even(b);
  auto n = im.solve(0.1);
  EXPECT_EQ(n[a], 12u);  // mean length 1.12 over 0.1 = 11.2: 11 is odd, 12 the nearest even
  EXPECT_EQ(n[b], 12u);
  EXPECT_EQ(n[c], 3u);
  EXPECT_EQ(n[d], 5u);
  im.match(c, d, "c and d are stacked");
  im.fix(c, 7);
  n = im.solve(0.1);
  EXPECT_EQ(n[d], 7u);
  im.fix(a, 9);
  try {
    im.solve(0.1);
    FAIL() << "an odd count in an even group was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("edge 'a' is fixed to 9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'b' bounds an unstructured quad cap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(im.edge("e"), Sweep_error);
  EXPECT_THROW(im.add_edge("a", 1.0), Sweep_error);
}

namespace {

// The built-in power chain's JSON with `change` applied to the volume named `name`.
json chain_with(const std::string& name, const std::function<void(json&)>& change) {
  json j = builtin_case_json("power_chain");
  for (auto& v : j["volumes"])
    if (v["name"] == name) change(v);
  return j;
}

std::string matching_error(const json& j) {
  try {
    mesh_assembly<K>(parse_assembly<K>(j, "chain.json"));
  } catch (const Sweep_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "conflicting counts were accepted";
  return "";
}

} // namespace

TEST(Power_chain, ConflictingFixedCountsNameTheEdgesAndWhyTheyMustAgree) {
  // Pin A's bottom and top segments: their circles are one chain of loops and stacked disks.
  json j = chain_with("pin A segment 1", [](json& v) { v["profile"]["outer"]["circle"]["segments"] = 40; });
  for (auto& v : j["volumes"])
    if (v["name"] == "pin A segment 5") v["profile"]["outer"]["circle"]["segments"] = 44;
  std::string m = matching_error(j);
  EXPECT_NE(m.find("'/volumes/2/profile/outer (volume 'pin A segment 1')' is fixed to 40"), std::string::npos) << m;
  EXPECT_NE(m.find("'/volumes/6/profile/outer (volume 'pin A segment 5')' to 44"), std::string::npos) << m;
  EXPECT_NE(m.find("both run along loop 'pin A circle at z=0'"), std::string::npos) << m;
  // A plate and the pin segment in its hole share the hole's side, so its layers.
  j = chain_with("plate 1", [](json& v) { v["layers"] = 4; });
  for (auto& v : j["volumes"])
    if (v["name"] == "pin B segment 2") v["layers"] = 6;
  m = matching_error(j);
  EXPECT_NE(m.find("'/volumes/0/layers (volume 'plate 1')' is fixed to 4"), std::string::npos) << m;
  EXPECT_NE(m.find("'/volumes/8/layers (volume 'pin B segment 2')' to 6"), std::string::npos) << m;
  EXPECT_NE(m.find("both sweep the side between loops 'pin B circle at z=0' and 'pin B circle at z=0.25'"),
            std::string::npos) << m;
}

TEST(Power_chain, IsTheBuiltinAssemblyAndTheOnlyOne) {
  std::vector<std::string> assemblies;
  for (const auto& name : builtin_case_names())
    if (is_builtin_assembly(name)) assemblies.push_back(name);
  EXPECT_EQ(assemblies, std::vector<std::string>{"power_chain"});
  try {
    builtin_assembly<K>("omega");
    ADD_FAILURE() << "a single volume was read as an assembly";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_EQ(std::string(e.what()), "built-in case \"omega\" is a single sweep volume; read it with builtin_case");
  }
}

TEST(Power_chain, FixedCountsPropagateThroughTheSharedFaces) {
  json j = chain_with("pin B segment 5", [](json& v) { v["profile"]["outer"]["circle"]["segments"] = 28; });
  j["mesher"]["unstructured"]["element_size"] = 0.12;
  for (auto& v : j["volumes"]) {
    if (v["name"] == "pin A segment 1") v["profile"]["outer"]["circle"]["segments"] = 28;
    if (v["name"] == "pin A segment 4") v["layers"] = 3;
  }
  const auto r = mesh_assembly<K>(parse_assembly<K>(j, "chain.json"), parameters::compute_quality(true));
  EXPECT_EQ(r.report.inverted, 0u);
  EXPECT_EQ(r.volumes[1].layers, 3);  // plate 2, through pin A segment 4's side
  EXPECT_EQ(r.volumes[10].layers, 3);
  for (const auto& [name, count] : r.intervals)
    if (name.find("circle") != std::string::npos) {
      EXPECT_EQ(count, 28u) << name;
    }
  // The rim of every hole: 28 nodes per plate face and circle, no more.
  std::size_t on_rim = 0;
  for (const auto& q : r.mesh.points)
    if (std::abs(std::hypot(std::abs(q.x()) - 1.5, q.y()) - 0.45) < 1e-9 && std::abs(q.z()) < 1e-12) ++on_rim;
  EXPECT_EQ(on_rim, 2u * 28u);
}

namespace {

// A square plate with one round hole and the pin that fills it, swept along z.
struct Plate_and_pin {
  Assembly_3<K> assembly;
  std::size_t plate_volume, pin_volume;
};

Sweep_volume_3<K> prism(const Profile& profile, double z0, double z1, int layers) {
  Profile_sweep_3 s;
  s.path = Sweep_path::segment(Path_kernel::Point_3(0, 0, z0), Path_kernel::Point_3(0, 0, z1));
  s.initial_normal = Path_kernel::Vector_3(1, 0, 0);
  s.source = profile;
  s.levels = Level_distribution::uniform(layers);
  return make_sweep_volume<K>(s);
}

Plate_and_pin plate_and_pin(int plate_layers, int pin_layers, bool hole_reversed = true) {
  using P2 = Path_kernel::Point_2;
  const auto circle = Profile_loop({Profile_piece::circle(P2(0, 0), 0.4, Node_distribution::uniform(16))});
  const auto square = Profile_loop::polygon({P2(-1, -1), P2(1, -1), P2(1, 1), P2(-1, 1)}, Node_distribution::uniform(6));
  Plate_and_pin out;
  auto& a = out.assembly;
  const auto plate = prism(Profile(square, {circle}), 0, 0.5, plate_layers);
  const auto pin = prism(Profile(circle), 0, 0.5, pin_layers);
  const auto outer0 = a.add_loop("outer bottom"), outer1 = a.add_loop("outer top");
  const auto rim0 = a.add_loop("rim bottom"), rim1 = a.add_loop("rim top");
  const auto plate_bottom = a.add_cap("plate bottom", mesh_cap_unstructured<K>(plate.source.surface, plate.source.loops, 0.2),
                                      plate.source.loops, {{outer0, false}, {rim0, hole_reversed}});
  const auto plate_top = a.add_cap("plate top", {{outer1, false}, {rim1, true}});
  const auto disk = mesh_cap_unstructured<K>(pin.source.surface, pin.source.loops, 0.2);
  const auto pin_bottom = a.add_cap("pin bottom", disk, pin.source.loops, {{rim0, false}});
  const auto pin_top = a.add_cap("pin top", {{rim1, false}});
  out.plate_volume = a.add_volume("plate", plate, plate_bottom, plate_top);
  out.pin_volume = a.add_volume("pin", pin, pin_bottom, pin_top);
  return out;
}

} // namespace

TEST(Assembly, PlateAndPinShareTheHoleSideAndItsRims) {
  const auto r = plate_and_pin(4, 4).assembly.mesh();
  EXPECT_EQ(r.report.inverted, 0u);
  ASSERT_EQ(r.volumes.size(), 2u);
  EXPECT_EQ(r.volumes[1].shared_sides, 1u);
  // Nodes: 5 levels of the plate's cap (F + 20 vertices: an annulus with 40 boundary edges)
  // and of the disk's interior (F + 9 vertices less its 16 rim nodes), nothing twice.
  EXPECT_EQ(r.mesh.points.size(), 5 * (r.volumes[0].cap_quads + 20 + r.volumes[1].cap_quads + 9 - 16));
  const auto faces = faces_of(r.mesh);
  std::size_t shared = 0, crowded = 0;
  for (const auto& [key, uses] : faces) {
    crowded += uses.size() > 2;
    shared += uses.size() == 2 && r.mesh.hex_volume[uses[0].hex] != r.mesh.hex_volume[uses[1].hex];
  }
  EXPECT_EQ(crowded, 0u);
  EXPECT_EQ(shared, 16u * 4u);
  // The pin's top cap was projected from its bottom; its rim is the plate's top hole.
  std::size_t top_rim = 0;
  for (const auto& p : r.mesh.points)
    top_rim += std::abs(std::hypot(p.x(), p.y()) - 0.4) < 1e-9 && std::abs(p.z() - 0.5) < 1e-12;
  EXPECT_EQ(top_rim, 16u);
}

TEST(Assembly, ASideSharedWithADifferentLayerCountIsNamed) {
  try {
    plate_and_pin(4, 3).assembly.mesh();
    FAIL() << "a shared side with two layer counts was accepted";
  } catch (const Sweep_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("volume 'pin' has 3 layers"), std::string::npos) << m;
    EXPECT_NE(m.find("loops 'rim bottom' and 'rim top'"), std::string::npos) << m;
    EXPECT_NE(m.find("volume 'plate' has 4"), std::string::npos) << m;
  }
}

TEST(Assembly, ALoopBoundInTheWrongDirectionIsNamed) {
  try {
    plate_and_pin(4, 4, false).assembly.mesh();
    FAIL() << "a hole bound to the rim in the wrong direction was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::loop_mismatch);
    EXPECT_NE(std::string(e.what()).find("cap 'pin bottom'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wrong loop, start or direction"), std::string::npos) << e.what();
  }
}

// An assembly with a non-affine volume (the circle blended into concave_target's two-lobed
// outline) on a plain extrusion of the circle: the default method corrects and smooths it
// inside the assembly, with the shared cap held fixed; the published method folds it.
TEST(Assembly, NonAffineVolumeIsValidByDefaultAndFoldsWithThePaperMethod) {
  const json j = json::parse(R"json({
    "name": "blend_on_extrusion",
    "mesher": { "unstructured": { "element_size": 0.0657 } },
    "volumes": [
      { "name": "extrusion",
        "path": { "segment": { "from": [0, 0, -1], "to": [0, 0, 0] } }, "initial_normal": [1, 0, 0],
        "profile": { "outer": { "circle": { "centre": [0, 0], "radius": 1 } } },
        "layers": 10,
        "source_cap": "bottom", "target_cap": "waist",
        "source_loops": ["rim at -1"], "target_loops": ["rim at 0"] },
      { "name": "blend",
        "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1.5] } }, "initial_normal": [1, 0, 0],
        "profile": { "outer": { "circle": { "centre": [0, 0], "radius": 1 } } },
        "target_profile": { "outer": { "polar": { "centre": [0, 0], "r": "1 - 0.3*cos(2*phi)" } } },
        "layers": 22,
        "source_cap": "waist", "target_cap": "top",
        "source_loops": ["rim at 0"], "target_loops": ["rim at 1.5"] } ] })json");
  const auto assembly = parse_assembly<K>(j, "blend_on_extrusion.json");
  const auto corrected = mesh_assembly<K>(assembly);
  const auto paper = mesh_assembly<K>(assembly, parameters::method(Sweep_method::paper));
  std::printf("blend on an extrusion: %zu hexes; corrected: %zu inverted, min scaled Jacobian %.3f; paper: %zu inverted\n",
              corrected.report.hexes, corrected.report.inverted, corrected.report.min_scaled_jacobian, paper.report.inverted);
  EXPECT_GT(paper.report.inverted, 100u);
  EXPECT_EQ(corrected.report.inverted, 0u);
  EXPECT_GT(corrected.report.min_scaled_jacobian, 0.2);
  EXPECT_EQ(corrected.boundary.intersecting_pairs, 0u);
  EXPECT_GT(corrected.volumes[1].statistics.cap_residual, 0.01);
  EXPECT_EQ(corrected.volumes[0].statistics.cap_residual, 0);  // the extrusion: affine
  // One conforming mesh: every interior face in two hexes, in opposite orientations.
  for (const auto& [key, uses] : faces_of(corrected.mesh)) {
    ASSERT_LE(uses.size(), 2u);
    if (uses.size() == 2) EXPECT_TRUE(opposite(uses[0].nodes, uses[1].nodes));
  }
  // The groups: the caps by name, the shared one an interface, the two sides by their loops.
  std::map<std::string, const Boundary_group*> groups;
  for (const auto& g : corrected.mesh.boundary_groups) groups[g.name] = &g;
  ASSERT_EQ(groups.size(), 5u);
  ASSERT_TRUE(groups.count("waist") && groups.count("bottom") && groups.count("top"));
  EXPECT_EQ(groups["waist"]->kind, Boundary_group::Kind::interface);
  EXPECT_EQ(groups["bottom"]->kind, Boundary_group::Kind::source_cap);
  EXPECT_EQ(groups["top"]->kind, Boundary_group::Kind::target_cap);
  ASSERT_TRUE(groups.count("side_rim_at_-1_rim_at_0") && groups.count("side_rim_at_0_rim_at_1_5"));
  EXPECT_EQ(groups["waist"]->faces.size(), groups["bottom"]->faces.size());
  std::vector<Hex_face> outside;
  for (const auto& g : corrected.mesh.boundary_groups)
    if (g.kind != Boundary_group::Kind::interface) outside.insert(outside.end(), g.faces.begin(), g.faces.end());
  std::sort(outside.begin(), outside.end(), [](const Hex_face& a, const Hex_face& b) { return std::tie(a.hex, a.face) < std::tie(b.hex, b.face); });
  EXPECT_TRUE(outside == boundary_faces(corrected.mesh));
  EXPECT_EQ(corrected.mesh.volume_names, (std::vector<std::string>{"extrusion", "blend"}));
}
