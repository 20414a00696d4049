// SPDX-License-Identifier: GPL-3.0-or-later
// Assembly files (sweep_mesh/read_assembly_file.h): cases/power_chain.json meshes conformally,
// through the library and the tool, at any element size; counts given in a file propagate
// through shared loops and sides; bad files get messages that name the volume and the field.
#include <sweep_mesh/read_assembly_file.h>
#include <sweep_mesh/read_case_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using json = nlohmann::json;
namespace fs = std::filesystem;
using Mesh = Hex_mesh<K::Point_3>;

namespace {

using test_support::faces_of;
using test_support::opposite;
const std::string source_dir = SWEEP_MESHER_3_SOURCE_DIR;

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Conformity: no two equal points, every face in one or two hexes (two: opposite cycles), each
// boundary edge in two boundary faces once each way. Returns the faces between different
// volumes, per pair of tags.
std::map<std::pair<int, int>, std::size_t> check_conforming(const Mesh& mesh) {
  std::set<std::array<double, 3>> distinct;
  for (const auto& p : mesh.points) distinct.insert({p.x(), p.y(), p.z()});
  EXPECT_EQ(distinct.size(), mesh.points.size()) << "duplicated points";
  std::size_t crowded = 0, same_orientation = 0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::map<std::pair<int, int>, std::size_t> between;
  for (const auto& [key, uses] : faces_of(mesh)) {
    if (uses.size() > 2) ++crowded;
    if (uses.size() == 2) {
      same_orientation += !opposite(uses[0].nodes, uses[1].nodes);
      const int a = mesh.hex_volume[uses[0].hex], b = mesh.hex_volume[uses[1].hex];
      if (a != b) ++between[{std::min(a, b), std::max(a, b)}];
    }
    if (uses.size() == 1)
      for (int i = 0; i < 4; ++i) ++directed[{uses[0].nodes[i], uses[0].nodes[(i + 1) % 4]}];
  }
  EXPECT_EQ(crowded, 0u);
  EXPECT_EQ(same_orientation, 0u);
  std::size_t open = 0;
  for (const auto& [edge, n] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    open += n != 1 || back == directed.end() || back->second != 1;
  }
  EXPECT_EQ(open, 0u) << "boundary edges not in two boundary faces, once each way";
  return between;
}

std::size_t interval(const std::vector<std::pair<std::string, std::size_t>>& intervals, const std::string& name) {
  for (const auto& [n, c] : intervals)
    if (n == name) return c;
  ADD_FAILURE() << "no interval " << name;
  return 0;
}

// The power chain of the file at its element size: twelve volumes meshed conformally, no hex
// inverted, the plates alike and the pins alike, the counts the shared faces force.
Assembly_result<K> check_power_chain(const json& file) {
  const auto c = parse_assembly<K>(file, "power_chain.json");
  const auto a = mesh_assembly<K>(c);
  std::printf("element size %g: %zu hexes, %zu nodes, min SJ %.6f, mean %.6f\n",
              file["mesher"]["unstructured"]["element_size"].get<double>(), a.mesh.hexes.size(), a.mesh.points.size(),
              a.report.min_scaled_jacobian, a.report.mean_scaled_jacobian);
  EXPECT_EQ(a.report.inverted, 0u);
  EXPECT_GT(a.report.min_scaled_jacobian, 0.2);
  EXPECT_EQ(a.report.hexes, a.mesh.hexes.size());
  EXPECT_EQ(a.mesh.hex_volume.size(), a.mesh.hexes.size());
  EXPECT_EQ(std::set<int>(a.mesh.hex_volume.begin(), a.mesh.hex_volume.end()).size(), 12u);
  EXPECT_EQ(std::accumulate(a.volumes.begin(), a.volumes.end(), std::size_t(0),
                            [](std::size_t n, const auto& v) { return n + v.hexes; }),
            a.mesh.hexes.size());
  EXPECT_EQ(a.volumes.size(), 12u);
  if (a.volumes.size() != 12u) return a;
  for (const auto& v : a.volumes) EXPECT_EQ(v.hexes, v.cap_quads * std::size_t(v.layers)) << v.name;
  // The plates alike, the two pins alike segment by segment, one disk mesh for every pin volume.
  EXPECT_EQ(a.volumes[0].name, "plate 1");
  EXPECT_EQ(a.volumes[0].hexes, a.volumes[1].hexes);
  for (std::size_t s = 0; s < 5; ++s) {
    EXPECT_EQ(a.volumes[2 + s].name, "pin A segment " + std::to_string(s + 1));
    EXPECT_EQ(a.volumes[2 + s].hexes, a.volumes[7 + s].hexes);
    EXPECT_EQ(a.volumes[2 + s].cap_quads, a.volumes[2].cap_quads);
  }
  // Every hole and pin circle has the same length, so the same count (pin A's and pin B's are
  // chosen apart), an even one (the unstructured disk mesher's).
  const std::size_t rim = interval(a.intervals, "loop 'pin A circle at z=0'");
  EXPECT_EQ(rim % 2, 0u);
  for (const char* pin : {"A", "B"})
    for (const char* z : {"-0.25", "0", "0.25", "0.75", "1", "1.25"})
      EXPECT_EQ(interval(a.intervals, std::string("loop 'pin ") + pin + " circle at z=" + z + "'"), rim) << pin << z;
  EXPECT_EQ(interval(a.intervals, "loop 'plate 1 outline at z=0'"), interval(a.intervals, "loop 'plate 2 outline at z=1'"));
  // A plate and the pin segment in its hole share the hole's side, so its layers.
  EXPECT_EQ(interval(a.intervals, "layers of 'plate 1'"), interval(a.intervals, "layers of 'pin A segment 2'"));
  EXPECT_EQ(interval(a.intervals, "layers of 'plate 2'"), interval(a.intervals, "layers of 'pin B segment 4'"));

  const auto between = check_conforming(a.mesh);
  // A plate shares its hole's side with the pin segment in it; stacked segments a disk.
  EXPECT_EQ(between.at({0, 3}), rim * std::size_t(a.volumes[0].layers));
  EXPECT_EQ(between.at({1, 10}), rim * std::size_t(a.volumes[1].layers));
  EXPECT_EQ(between.at({2, 3}), a.volumes[2].cap_quads);
  EXPECT_EQ(between.size(), 12u);
  return a;
}

using test_support::run_tool;

fs::path scratch(const std::string& name) { return test_support::scratch_file("assembly_file_test", name); }

// A square plate with a round hole and the pin that fills it: the test case spoilt below.
json plate_and_pin() {
  return json::parse(R"({
    "name": "plate_and_pin",
    "mesher": { "unstructured": { "element_size": 0.2 } },
    "volumes": [
      {
        "name": "plate",
        "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 0.5] } },
        "initial_normal": [1, 0, 0],
        "profile": {
          "outer": { "polygon": { "vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]] } },
          "holes": [{ "circle": { "radius": 0.4 } }]
        },
        "source_cap": "plate bottom", "target_cap": "plate top",
        "source_loops": ["outer bottom", "rim bottom"], "target_loops": ["outer top", "rim top"]
      },
      {
        "name": "pin",
        "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 0.5] } },
        "initial_normal": [1, 0, 0],
        "profile": { "outer": { "circle": { "radius": 0.4 } } },
        "source_cap": "pin bottom", "target_cap": "pin top",
        "source_loops": ["rim bottom"], "target_loops": ["rim top"]
      }
    ]
  })");
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// The message of the error that reading and meshing `j` gives, after "bad.json: ".
std::string error_of(const json& j) {
  try {
    mesh_assembly<K>(parse_assembly<K>(j, "bad.json"), parameters::compute_quality(false));
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::parse_error) << e.what();
    const std::string m = e.what();
    EXPECT_EQ(m.substr(0, 10), "bad.json: ");
    return m.substr(std::min<std::size_t>(10, m.size()));
  }
  ADD_FAILURE() << "no error for " << j.dump(2);
  return "";
}

} // namespace

TEST(Assembly_file, power_chain_file_meshes_conformally_at_any_element_size) {
  const json file = read_json(source_dir + "/cases/power_chain.json");
  const auto c = parse_assembly<K>(file, "power_chain.json");
  EXPECT_EQ(c.name, "power_chain");
  EXPECT_EQ(c.about, "Fig. 9: power chain, two link plates and two pins cut into 12 sweep volumes, meshed conformally");
  EXPECT_EQ(c.paper_hexes, 33940u);
  ASSERT_EQ(c.volumes.size(), 12u);
  EXPECT_EQ(c.loops.size(), 4u + 12u);
  // Meshed: the plates' bottoms and each pin's lowest disk; the other caps projected.
  std::size_t meshed = 0;
  for (const auto& cap : c.caps) meshed += cap.meshed_by != Assembly_case<K>::npos;
  EXPECT_EQ(c.caps.size(), 4u + 12u);
  EXPECT_EQ(meshed, 4u);
  // The figures of the README's case table: test_cases.cpp.
  const auto fine = check_power_chain(file);
  // Another element size, where the matching chooses other counts.
  json coarse = file;
  coarse["mesher"]["unstructured"]["element_size"] = 0.12;
  const auto r = check_power_chain(coarse);
  EXPECT_LT(4 * r.mesh.hexes.size(), fine.mesh.hexes.size());
  EXPECT_LT(interval(r.intervals, "loop 'pin A circle at z=0'"), interval(fine.intervals, "loop 'pin A circle at z=0'"));
}

TEST(Assembly_file, tool_meshes_the_power_chain_file_as_the_builtin_case) {
  const auto mesh = scratch("chain.vtu"), from_file = scratch("file.json"), builtin = scratch("builtin.json");
  const auto r = run_tool(source_dir + "/cases/power_chain.json -o " + mesh.string() + " --report " + from_file.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("case power_chain: Fig. 9"), std::string::npos) << r.out;
  // The built-in case is the file, embedded: the same report and the same mesh, byte for byte.
  const auto builtin_mesh = scratch("builtin.vtu");
  ASSERT_EQ(run_tool("--case power_chain -o " + builtin_mesh.string() + " --report " + builtin.string()).status, 0);
  const json a = read_json(from_file.string()), b = read_json(builtin.string());
  for (const char* key : {"hexes", "nodes", "min_scaled_jacobian", "mean_scaled_jacobian", "max_condition", "case"})
    EXPECT_EQ(a.at(key), b.at(key)) << key;
  EXPECT_EQ(a.at("paper_hexes").get<int>(), 33940);
  const std::string vtu = test_support::read_file(mesh.string());
  EXPECT_EQ(vtu, test_support::read_file(builtin_mesh.string()));
  EXPECT_NE(vtu.find("Name=\"volume\""), std::string::npos);  // the per-volume tag
  // Options of single volumes do not apply.
  const auto bad = run_tool(source_dir + "/cases/power_chain.json --layers 3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--layers, --path and --element-size go with --source-cap"), std::string::npos) << bad.err;
}

TEST(Assembly_file, counts_given_in_one_volume_propagate_through_loops_and_sides) {
  json j = plate_and_pin();
  j["volumes"][1]["profile"]["outer"]["circle"]["segments"] = 16;  // the pin's rim
  j["volumes"][1]["layers"] = 3;
  const auto c = parse_assembly<K>(j, "plate_and_pin.json");
  EXPECT_EQ(interval(c.intervals, "loop 'rim bottom'"), 16u);
  EXPECT_EQ(interval(c.intervals, "loop 'rim top'"), 16u);
  EXPECT_EQ(interval(c.intervals, "loop 'outer bottom'"), 40u);  // 8 / 0.2
  EXPECT_EQ(interval(c.intervals, "layers of 'plate'"), 3u);     // through the side it shares
  EXPECT_EQ(c.volumes[0].sweep.volume.source.loops[1].size(), 16u);
  // The plate's hole runs clockwise, the pin's rim counter-clockwise: one of them reversed.
  EXPECT_NE(c.caps[0].uses[1].reversed, c.caps[2].uses[0].reversed);
  EXPECT_EQ(c.caps[0].uses[1].loop, c.caps[2].uses[0].loop);
  const auto r = mesh_assembly<K>(c);
  EXPECT_EQ(r.report.inverted, 0u);
  EXPECT_EQ(r.volumes[0].layers, 3);
  EXPECT_EQ(r.volumes[1].shared_sides, 1u);
  const auto between = check_conforming(r.mesh);
  EXPECT_EQ(between.at({0, 1}), 16u * 3u);
  // Nodes: 4 levels of the plate's cap and of the disk's inside, nothing twice; the pin's top
  // was projected and its rim is the plate's top hole.
  std::size_t disk_vertices = 0;
  for (const auto& p : r.mesh.points) disk_vertices += std::hypot(p.x(), p.y()) < 0.4 - 1e-9 && p.z() == 0;
  EXPECT_EQ(r.mesh.points.size(),
            4 * (r.volumes[0].cap_quads + (40 + 16) / 2 + disk_vertices));  // annulus: V = F + E_boundary / 2
  std::size_t top_rim = 0;
  for (const auto& p : r.mesh.points) top_rim += std::abs(std::hypot(p.x(), p.y()) - 0.4) < 1e-9 && p.z() == 0.5;
  EXPECT_EQ(top_rim, 16u);
}

TEST(Assembly_file, conflicting_counts_name_both_fields_and_the_chain) {
  json j = plate_and_pin();
  j["volumes"][0]["profile"]["holes"][0]["circle"]["segments"] = 16;
  j["volumes"][1]["profile"]["outer"]["circle"]["segments"] = 20;
  EXPECT_EQ(error_of(j), "interval matching: edge '/volumes/0/profile/holes/0 (volume 'plate')' is fixed to 16 "
                         "intervals and edge '/volumes/1/profile/outer (volume 'pin')' to 20, but they must agree: "
                         "'/volumes/0/profile/holes/0 (volume 'plate')' = '/volumes/1/profile/outer (volume 'pin')' "
                         "(both run along loop 'rim bottom')");

  j = plate_and_pin();
  j["volumes"][0]["layers"] = 4;
  j["volumes"][1]["levels"] = {{"geometric", {{"layers", 3}, {"ratio", 1.2}}}};
  EXPECT_EQ(error_of(j), "interval matching: edge '/volumes/0/layers (volume 'plate')' is fixed to 4 intervals and edge "
                         "'/volumes/1/levels (volume 'pin')' to 3, but they must agree: '/volumes/0/layers (volume "
                         "'plate')' = '/volumes/1/levels (volume 'pin')' (both sweep the side between loops 'rim "
                         "bottom' and 'rim top')");

  j = plate_and_pin();
  j["volumes"][1]["profile"]["outer"]["circle"]["segments"] = 15;
  EXPECT_EQ(error_of(j), "interval matching: edge '/volumes/1/profile/outer (volume 'pin')' is fixed to 15 intervals, "
                         "but edge '/volumes/0/profile/holes/0 (volume 'plate')' bounds an unstructured quad cap and "
                         "needs an even count: '/volumes/1/profile/outer (volume 'pin')' = '/volumes/0/profile/holes/0 "
                         "(volume 'plate')' (both run along loop 'rim bottom')");
}

TEST(Assembly_file, bad_files_name_the_volume_and_the_field) {
  json j = plate_and_pin();
  j["volumes"][1].erase("source_cap");
  EXPECT_EQ(error_of(j), "/volumes/1/source_cap (volume 'pin'): missing");

  j = plate_and_pin();
  j["volumes"][0]["source_loops"] = {"outer bottom"};
  EXPECT_EQ(error_of(j), "/volumes/0/source_loops (volume 'plate'): expected 2 names, one per profile loop (the outer "
                         "loop, then the holes), got 1");
  j["volumes"][0]["source_loops"] = {"outer bottom", "outer bottom"};
  EXPECT_EQ(error_of(j), "/volumes/0/source_loops/1 (volume 'plate'): loop 'outer bottom' is named twice; a cap's "
                         "loops are different loops");

  j = plate_and_pin();
  j["volumes"][1]["name"] = "plate";
  EXPECT_EQ(error_of(j), "/volumes/1/name: the name 'plate' is taken by /volumes/0; volume names must differ");

  j = plate_and_pin();
  j["volumes"][1]["target_cap"] = "pin bottom";
  EXPECT_EQ(error_of(j), "/volumes/1/target_cap (volume 'pin'): is source_cap too; a volume sweeps its source cap onto "
                         "another cap");

  // A second pin segment above the first: its source cap is the first one's target.
  j = plate_and_pin();
  json upper = j["volumes"][1];
  upper["name"] = "upper pin";
  upper["path"]["segment"] = {{"from", {0, 0, 0.5}}, {"to", {0, 0, 1}}};
  upper["source_cap"] = "pin top";
  upper["target_cap"] = "upper pin top";
  upper["source_loops"] = {"rim at z=0.5"};
  upper["target_loops"] = {"rim at z=1"};
  j["volumes"].push_back(upper);
  EXPECT_EQ(error_of(j), "/volumes/2/source_loops/0 (volume 'upper pin'): cap 'pin top' has loop 'rim top' here, as "
                         "volume 'pin' names it (/volumes/1/target_loops/0); a shared cap has the same loops in the "
                         "same order");
  j["volumes"][2].erase("source_loops");  // taken from the cap
  j["volumes"][2]["profile"]["outer"]["circle"]["radius"] = 0.41;
  EXPECT_PRED2(starts_with, error_of(j), "/volumes/2/source_cap (volume 'upper pin'): cap 'pin top', loop 'rim top': node 0 lies at");
  j["volumes"][2]["profile"]["outer"]["circle"]["radius"] = 0.4;
  EXPECT_NO_THROW(mesh_assembly<K>(parse_assembly<K>(j, "good.json"), parameters::compute_quality(false)));

  // The pin swept downwards: the side from 'rim top' to 'rim bottom' against the plate's.
  j = plate_and_pin();
  j["volumes"][1]["path"]["segment"] = {{"from", {0, 0, 0.5}}, {"to", {0, 0, 0}}};
  j["volumes"][1]["source_cap"] = "pin top";
  j["volumes"][1]["target_cap"] = "pin bottom";
  j["volumes"][1]["source_loops"] = {"rim top"};
  j["volumes"][1]["target_loops"] = {"rim bottom"};
  EXPECT_EQ(error_of(j), "/volumes/1/target_loops/0 (volume 'pin'): volume 'plate' sweeps the side between loops 'rim "
                         "bottom' and 'rim top' from 'rim bottom'; the volumes that share a side sweep it one way");

  j = plate_and_pin();
  j["volumes"][1]["target_loops"] = {"rim bottom"};
  EXPECT_EQ(error_of(j), "/volumes/1/target_loops/0 (volume 'pin'): loop 'rim bottom' is both source and target loop 0; "
                         "a linking side runs between two different loops");

  // Loops of one name start at one node.
  j = plate_and_pin();
  j["volumes"][1]["profile"]["outer"]["circle"]["start_degrees"] = 90;
  const std::string start = error_of(j);
  EXPECT_PRED2(starts_with, start, "/volumes/1/source_loops/0 (volume 'pin'): loop 'rim bottom' starts at (");
  EXPECT_NE(start.find("in cap 'plate bottom' of volume 'plate' (/volumes/0/source_loops/1); loops that share a name "
                       "must start at the same node"), std::string::npos) << start;

  // The single-volume vocabulary's own messages, with the volume named.
  j = plate_and_pin();
  j["volumes"][1]["profile"]["outer"]["circle"]["radius"] = -1;
  EXPECT_EQ(error_of(j), "/volumes/1/profile/outer/circle/radius (volume 'pin'): must be positive, got -1");
  j = plate_and_pin();
  j["volumes"][0]["edge_nodes"] = "follow";
  EXPECT_PRED2(starts_with, error_of(j), "/volumes/0 (volume 'plate'): unknown key 'edge_nodes'; expected one of name, path,");
  j = plate_and_pin();
  j["path"] = j["volumes"][0]["path"];
  EXPECT_EQ(error_of(j), "(top level): unknown key 'path'; expected one of $schema, name, about, paper_hexes, "
                         "element_size, mesher, edge_nodes, volumes");
  j = plate_and_pin();
  j["volumes"] = json::array();
  EXPECT_EQ(error_of(j), "/volumes: needs at least 1 volumes, got 0");
  j = plate_and_pin();
  j.erase("mesher");
  EXPECT_EQ(error_of(j), "/volumes/0/mesher (volume 'plate'): missing");

  // An assembly is not a single case, and the other way round.
  try {
    parse_case<K>(plate_and_pin(), "assembly.json");
    ADD_FAILURE() << "read_case_file took an assembly";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(std::string(e.what()), "assembly.json: /volumes: this file describes an assembly of sweep volumes; read it "
                                     "with read_assembly_file (sweep_mesh/read_assembly_file.h)");
  }
  EXPECT_EQ(error_of(json::parse(R"({"path": {}})")), "/volumes: missing; a single sweep volume is read by read_case_file");
}

TEST(Assembly_file, a_cap_meshed_before_its_volume_needs_the_mesh_of_that_volumes_source) {
  // A pin cut at z = 0.5, the upper segment listed first: it meshes the middle cap as its
  // source, which the lower segment then needs as its target.
  json j = json::parse(R"({
    "mesher": { "unstructured": { "element_size": 0.2 } },
    "volumes": [
      {
        "name": "upper",
        "path": { "segment": { "from": [0, 0, 0.5], "to": [0, 0, 1] } },
        "initial_normal": [1, 0, 0],
        "profile": { "outer": { "circle": { "radius": 0.4, "segments": 16 } } },
        "source_cap": "middle", "target_cap": "top"
      },
      {
        "name": "lower",
        "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 0.5] } },
        "initial_normal": [1, 0, 0],
        "profile": { "outer": { "circle": { "radius": 0.4 } } },
        "mesher": { "unstructured": { "element_size": 0.08 } },
        "source_cap": "bottom", "target_cap": "middle"
      }
    ]
  })");
  const std::string m = error_of(j);
  EXPECT_PRED2(starts_with, m, "/volumes/1/target_cap (volume 'lower'): cap 'middle' (meshed as the source of volume "
                               "'upper', ");
  EXPECT_NE(m.find("source cap 'bottom' (meshed as the source of volume 'lower', "), std::string::npos) << m;
  EXPECT_NE(m.find("have different meshes; a volume's target cap must carry its source cap's mesh"), std::string::npos) << m;
  // Meshed alike (the same (u,v) loops and element size), the two meet on the middle cap.
  j["volumes"][1].erase("mesher");
  const auto c = parse_assembly<K>(j, "two_segments.json");
  EXPECT_EQ(c.caps[0].meshed_by, 0u);
  EXPECT_EQ(c.caps[2].meshed_by, 1u);
  EXPECT_EQ(interval(c.intervals, "loop 'middle, loop 0'"), 16u);  // unnamed loops are named after their cap
  const auto r = mesh_assembly<K>(c);
  EXPECT_EQ(r.report.inverted, 0u);
  const auto between = check_conforming(r.mesh);
  EXPECT_EQ(between.at({0, 1}), r.volumes[0].cap_quads);
}

// Every ```json block of the manual that is an assembly reads and meshes.
TEST(Assembly_file, every_assembly_example_in_the_documentation_meshes) {
  std::ifstream in(source_dir + "/doc/case_file.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::regex block("```json\n([^`]*)```");
  int assemblies = 0;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
    const json j = json::parse(std::string((*it)[1]));
    if (!is_assembly(j)) continue;
    ++assemblies;
    SCOPED_TRACE(j.dump());
    const auto r = mesh_assembly<K>(parse_assembly<K>(j, "doc.json"));
    EXPECT_EQ(r.report.inverted, 0u);
    check_conforming(r.mesh);
  }
  EXPECT_GE(assemblies, 1);
}
