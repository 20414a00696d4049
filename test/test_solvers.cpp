// SPDX-License-Identifier: GPL-3.0-or-later
// The written meshes in real solvers, with boundary conditions applied by group name only:
// OpenFOAM (gmshToFoam, checkMesh, laplacianFoam against the exact linear solution), CalculiX
// (a cantilever against Timoshenko's beam theory, the face label of every *SURFACE by the
// reaction to a pressure on it, a twisted beam) and an Exodus II file of a swept beam read back
// by VTK. The tools must be installed (scripts/install-dependencies): a missing one fails.
#include <Sweep_mesher_3/IO/write_abaqus.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = SM::Hex_mesh<K::Point_3>;
using P2 = SM::Path_kernel::Point_2;
using P3 = SM::Path_kernel::Point_3;
using V3 = SM::Path_kernel::Vector_3;

// A beam of b x h (x by y, centred on the z axis) along z from 0 to L, twisted by `twist`
// radians about its axis, meshed nb x nh x layers by the library's sweep; its boundary groups
// filled here as the sweep pipeline will: "source" (face 0 of the first layer's hexes),
// "target" (face 1 of the last layer's), and side_0_k for the side of the rectangle over its
// edge k (k = 0: y = -h/2, then counter-clockwise), found from the face's centroid untwisted.
struct Beam {
  double b, h, L, twist;
  Mesh mesh;
};

Beam make_beam(double b, double h, double L, std::size_t nb, std::size_t nh, int layers, double twist) {
  SM::Profile_sweep_3 description;
  description.path = SM::Sweep_path::segment(P3(0, 0, 0), P3(0, 0, L));
  description.initial_normal = V3(1, 0, 0);  // p along x, q along y
  const auto along = [](std::size_t n) { return SM::Node_distribution::uniform(n); };
  description.source = SM::Profile(SM::Profile_loop::polygon(
      {P2(-b / 2, -h / 2), P2(b / 2, -h / 2), P2(b / 2, h / 2), P2(-b / 2, h / 2)}, {along(nb), along(nh), along(nb), along(nh)}));
  if (twist != 0) description.twist = SM::linear_law(0, twist);
  description.levels = SM::Level_distribution::uniform(layers);
  const auto volume = SM::make_sweep_volume<K>(description);
  const auto source =
      SM::mesh_cap_structured<K>(volume.source.surface, volume.source.loops[0], {0, nb, nb + nh, 2 * nb + nh});
  Beam beam{b, h, L, twist, SM::sweep<K>(volume, source).mesh};
  Mesh& mesh = beam.mesh;
  EXPECT_EQ(mesh.hexes.size(), nb * nh * std::size_t(layers));

  // The sweep's own groups against the geometry: the caps are the first and last layers'
  // bottoms and tops, and side k holds the faces whose centre, in the twisted frame of its
  // height, reaches furthest across edge k of the rectangle.
  EXPECT_EQ(mesh.boundary_groups.size(), 6u);
  if (mesh.boundary_groups.size() != 6) return beam;
  const std::vector<std::string> names{"source", "target", "side_0_0", "side_0_1", "side_0_2", "side_0_3"};
  for (std::size_t g = 0; g < 6; ++g) EXPECT_EQ(mesh.boundary_groups[g].name, names[g]);
  const int last = *std::max_element(mesh.hex_layer.begin(), mesh.hex_layer.end());
  for (const SM::Hex_face& f : mesh.boundary_groups[0].faces) EXPECT_TRUE(f.face == 0 && mesh.hex_layer[f.hex] == 0);
  for (const SM::Hex_face& f : mesh.boundary_groups[1].faces) EXPECT_TRUE(f.face == 1 && mesh.hex_layer[f.hex] == last);
  for (std::size_t side = 0; side < 4; ++side)
    for (const SM::Hex_face& f : mesh.boundary_groups[2 + side].faces) {
      double x = 0, y = 0, z = 0;
      for (int k = 0; k < 4; ++k) {
        const auto& p = mesh.points[mesh.hexes[f.hex][std::size_t(SM::outward_hex_faces[f.face][k])]];
        x += p.x() / 4, y += p.y() / 4, z += p.z() / 4;
      }
      const double theta = twist * z / L, c = std::cos(theta), s = std::sin(theta);
      const double p = x * c + y * s, q = -x * s + y * c;
      const std::array<double, 4> reach = {-q / (h / 2), p / (b / 2), q / (h / 2), -p / (b / 2)};
      EXPECT_EQ(std::size_t(std::max_element(reach.begin(), reach.end()) - reach.begin()), side)
          << "hex " << f.hex << " face " << int(f.face);
    }
  // The groups cover the boundary once: the caps are boundary faces, and the faces count.
  const std::size_t boundary = SM::boundary_faces(mesh).size();
  EXPECT_EQ(boundary, 2 * nb * nh + 2 * (nb + nh) * std::size_t(layers));
  const std::array<std::size_t, 6> expected = {nb * nh, nb * nh, nb * std::size_t(layers), nh * std::size_t(layers),
                                               nb * std::size_t(layers), nh * std::size_t(layers)};
  for (std::size_t g = 0; g < 6; ++g)
    EXPECT_EQ(mesh.boundary_groups[g].faces.size(), expected[g]) << mesh.boundary_groups[g].name;
  for (const auto& f : mesh.boundary_groups[0].faces)
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(mesh.points[mesh.hexes[f.hex][std::size_t(SM::outward_hex_faces[f.face][k])]].z(), 0.0);
  mesh.volume_names = {"beam"};
  return beam;
}

const Beam& straight_beam() {
  static const Beam beam = make_beam(1, 2, 20, 4, 8, 80, 0);
  return beam;
}

const Beam& twisted_beam() {
  static const Beam beam = make_beam(1, 1, 10, 5, 5, 60, std::acos(-1.0) / 2);
  return beam;
}

using SM::test_support::ccx_table;
using SM::test_support::found;
using SM::test_support::read_file;
using SM::test_support::run;
using SM::test_support::shell_quote;

class Solvers : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = SM::test_support::fresh_test_directory("sweep_solvers");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);  // a failure leaves the case for inspection
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

// --- OpenFOAM ----------------------------------------------------------------------------

std::string openfoam_tool(const std::string& name) {
  return (fs::path(SWEEP_MESHER_3_GMSHTOFOAM).parent_path() / name).string();
}

// Runs an OpenFOAM tool on the case in `dir`, its log in dir/log.<tool>.
int run_openfoam(const std::string& dir, const std::string& tool, const std::string& arguments = "") {
  return run(dir, "WM_PROJECT_DIR=" + shell_quote(SWEEP_MESHER_3_OPENFOAM_DIR) + " " + shell_quote(openfoam_tool(tool)) +
                      " -case " + shell_quote(dir) + " " + arguments,
             dir + "/log." + tool);
}

void write_foam_file(const std::string& path, const std::string& object, const std::string& body,
                     const std::string& kind = "dictionary") {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << "FoamFile { version 2.0; format ascii; class " << kind << "; object " << object << "; }\n"
                      << body;
}

// The patches of constant/polyMesh/boundary: name -> nFaces.
std::map<std::string, std::size_t> foam_patches(const std::string& dir) {
  std::istringstream in(read_file(dir + "/constant/polyMesh/boundary"));
  std::map<std::string, std::size_t> patches;
  std::string word, previous, block;
  while (in >> word) {
    if (word == "{") block = previous;  // a dictionary is named by the word before its brace
    else if (word == "nFaces" && in >> word) patches[block] = std::stoul(word);
    previous = word;
  }
  return patches;
}

// The values of an internalField written as a nonuniform List<scalar>.
std::vector<double> foam_scalars(const std::string& path) {
  const std::string text = read_file(path);
  const std::size_t at = text.find("internalField");
  std::vector<double> values;
  if (at == std::string::npos) return values;
  std::istringstream in(text.substr(text.find('\n', at) + 1));
  std::size_t count;
  char paren;
  in >> count >> paren;
  values.resize(count);
  for (double& v : values) in >> v;
  return values;
}

// The system/ dictionaries of a steady laplacianFoam case.
void write_foam_case(const std::string& dir) {
  write_foam_file(dir + "/system/controlDict", "controlDict",
                  "application laplacianFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\n"
                  "deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\nwriteFormat ascii;\nwritePrecision 17;\n");
  write_foam_file(dir + "/system/fvSchemes", "fvSchemes",
                  "ddtSchemes { default steadyState; }\ngradSchemes { default Gauss linear; }\n"
                  "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                  "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n");
  write_foam_file(dir + "/system/fvSolution", "fvSolution",
                  "solvers { T { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; } }\n"
                  "SIMPLE { nNonOrthogonalCorrectors 0; }\n");
}

// gmshToFoam on an ASCII .msh (it reads no binary files) makes one patch per group with its
// faces' count and no defaultFaces; checkMesh passes it.
void expect_openfoam_mesh(const Beam& beam, const std::string& dir) {
  ASSERT_TRUE(found(SWEEP_MESHER_3_GMSHTOFOAM) && found(SWEEP_MESHER_3_OPENFOAM_DIR))
      << "OpenFOAM (gmshToFoam, etc/controlDict) is not installed: run scripts/install-dependencies";
  write_foam_case(dir);
  SM::write_hex_mesh(dir + "/beam.msh", beam.mesh, {}, SM::Msh_encoding::ascii);
  ASSERT_EQ(run_openfoam(dir, "gmshToFoam", shell_quote(dir + "/beam.msh")), 0) << read_file(dir + "/log.gmshToFoam");
  std::map<std::string, std::size_t> expected;
  for (const auto& g : beam.mesh.boundary_groups) expected[g.name] = g.faces.size();
  EXPECT_EQ(foam_patches(dir), expected) << read_file(dir + "/constant/polyMesh/boundary");
  EXPECT_EQ(run_openfoam(dir, "checkMesh"), 0);
  const std::string check = read_file(dir + "/log.checkMesh");
  EXPECT_NE(check.find("\nMesh OK."), std::string::npos) << check;
  EXPECT_NE(check.find("hexahedra:     " + std::to_string(beam.mesh.hexes.size())), std::string::npos) << check;
}

TEST_F(Solvers, openfoam_gets_a_patch_per_group_and_laplacianfoam_is_exact_on_a_straight_beam) {
  const Beam& beam = straight_beam();
  const std::string dir = file("foam");
  expect_openfoam_mesh(beam, dir);
  if (HasFatalFailure()) return;
  // T = 0 on the source cap and 1 on the target cap by patch name, zero gradient elsewhere:
  // the exact solution z / L is linear, which the orthogonal mesh reproduces to round-off.
  write_foam_file(dir + "/constant/transportProperties", "transportProperties", "DT 1;\n");
  write_foam_file(dir + "/0/T", "T",
                  "dimensions [0 0 0 1 0 0 0];\ninternalField uniform 0.5;\nboundaryField\n{\n"
                  "  source { type fixedValue; value uniform 0; }\n  target { type fixedValue; value uniform 1; }\n"
                  "  side_0_0 { type zeroGradient; }\n  side_0_1 { type zeroGradient; }\n"
                  "  side_0_2 { type zeroGradient; }\n  side_0_3 { type zeroGradient; }\n}\n",
                  "volScalarField");
  ASSERT_EQ(run_openfoam(dir, "laplacianFoam"), 0) << read_file(dir + "/log.laplacianFoam");
  ASSERT_EQ(run_openfoam(dir, "postProcess", "-func writeCellCentres -time 1"), 0) << read_file(dir + "/log.postProcess");
  const std::vector<double> T = foam_scalars(dir + "/1/T"), z = foam_scalars(dir + "/1/Cz");
  ASSERT_EQ(T.size(), beam.mesh.hexes.size());
  ASSERT_EQ(z.size(), T.size());
  double worst = 0;
  for (std::size_t c = 0; c < T.size(); ++c) worst = std::max(worst, std::abs(T[c] - z[c] / beam.L));
  EXPECT_LT(worst, 1e-9) << "laplacianFoam's T against z / L";
  std::printf("laplacianFoam on %zu hexes: max |T - z/L| = %.3g\n", T.size(), worst);
}

TEST_F(Solvers, openfoam_gets_a_patch_per_group_of_a_twisted_beam) {
  expect_openfoam_mesh(twisted_beam(), file("foam"));
}

// --- CalculiX ----------------------------------------------------------------------------

constexpr double young = 210000, poisson = 0.3;

// Runs ccx on dir/<job>.inp, which includes beam.inp; fails on an error message.
void run_ccx(const std::string& dir, const std::string& job, const std::string& deck) {
  ASSERT_TRUE(found(SWEEP_MESHER_3_CCX)) << "CalculiX (ccx) is not installed: run scripts/install-dependencies";
  std::ofstream(dir + "/" + job + ".inp") << "*INCLUDE, INPUT=beam.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n"
                                           << young << ", " << poisson
                                           << "\n*SOLID SECTION, ELSET=beam, MATERIAL=STEEL\n*STEP\n*STATIC\n"
                                           << deck << "*END STEP\n";
  SM::test_support::run_ccx_job(dir, job);
}

// The cantilever clamped on its source cap and loaded by P along y on its target cap:
// Timoshenko's tip deflection, bending plus shear, P L^3 / (3 E I) + P L / (kappa G A), with
// I = b h^3 / 12 about x, A = b h, G = E / (2 (1 + nu)) and Cowper's shear coefficient of a
// rectangle kappa = 10 (1 + nu) / (12 + 11 nu). Returns ccx's mean tip deflection over it.
double cantilever(const Beam& beam, const std::string& dir, double load, const std::string& element) {
  SM::write_abaqus(dir + "/beam.inp", beam.mesh, element);
  const std::size_t tip_nodes = [&] {
    std::set<std::uint32_t> nodes;
    for (const auto& f : beam.mesh.boundary_groups[1].faces)
      for (int k = 0; k < 4; ++k) nodes.insert(beam.mesh.hexes[f.hex][std::size_t(SM::outward_hex_faces[f.face][k])]);
    return nodes.size();
  }();
  std::ostringstream deck;
  deck.precision(17);
  deck << "*BOUNDARY\nsource, 1, 3\n*CLOAD\ntarget, 2, " << load / double(tip_nodes) << "\n*NODE PRINT, NSET=target\nU\n";
  run_ccx(dir, "cantilever", deck.str());
  const auto rows = ccx_table(dir, "cantilever", "displacements (vx,vy,vz) for set TARGET");
  EXPECT_EQ(rows.size(), tip_nodes);
  double sum = 0;
  for (const auto& row : rows) sum += row.at(2);
  return rows.empty() ? 0 : sum / double(rows.size());
}

double timoshenko_tip_deflection(const Beam& beam, double load) {
  const double I = beam.b * std::pow(beam.h, 3) / 12, A = beam.b * beam.h;
  const double shear_modulus = young / (2 * (1 + poisson)), kappa = 10 * (1 + poisson) / (12 + 11 * poisson);
  return load * std::pow(beam.L, 3) / (3 * young * I) + load * beam.L / (kappa * shear_modulus * A);
}

TEST_F(Solvers, calculix_cantilever_clamped_and_loaded_through_the_sets_bends_as_timoshenko_says) {
  const Beam& beam = straight_beam();
  const double load = 10;
  const double computed = cantilever(beam, dir_, load, "C3D8I"), theory = timoshenko_tip_deflection(beam, load);
  EXPECT_NEAR(computed / theory, 1.0, 0.01) << "C3D8I tip deflection " << computed << ", Timoshenko " << theory;
  std::printf("straight cantilever, C3D8I: tip deflection %.6g, Timoshenko %.6g, ratio %.5f\n", computed, theory,
              computed / theory);
}

TEST_F(Solvers, calculix_twisted_beam_solves_without_jacobian_errors_and_bends_like_its_square_section) {
  // A square section has the same second moment about every axis: twisted, it bends alike.
  const Beam& beam = twisted_beam();
  const double load = 1;
  const double computed = cantilever(beam, dir_, load, "C3D8I"), theory = timoshenko_tip_deflection(beam, load);
  EXPECT_NEAR(computed / theory, 1.0, 0.02) << "C3D8I tip deflection " << computed << ", Timoshenko " << theory;
  std::printf("twisted cantilever, C3D8I: tip deflection %.6g, Timoshenko %.6g, ratio %.5f\n", computed, theory,
              computed / theory);
}

// A pressure p on each group's *SURFACE, the opposite group clamped (they share no node): the
// reaction there balances the load, p times the sum of the faces' vector areas (half the cross
// product of a bilinear quad's diagonals). A wrong face label puts the load on another face
// of the element, whose area vector differs: this checks abaqus_face_label, all six labels.
TEST_F(Solvers, calculix_applies_a_pressure_on_every_face_of_every_surface_as_written) {
  const Beam beam = make_beam(1, 1.5, 4, 2, 3, 4, 0.3);  // twisted a little: no face is axis-aligned
  const Mesh& mesh = beam.mesh;
  SM::write_abaqus(dir_ + "/beam.inp", mesh, "C3D8");
  std::set<std::string> labels;
  const std::string text = read_file(dir_ + "/beam.inp");
  for (std::size_t at = text.find(", S"); at != std::string::npos; at = text.find(", S", at + 1))
    labels.insert(text.substr(at + 2, 2));
  EXPECT_EQ(labels, (std::set<std::string>{"S1", "S2", "S3", "S4", "S5", "S6"})) << "the test should see every label";
  const std::size_t opposite[6] = {1, 0, 4, 5, 2, 3};
  const double pressure = 3;
  for (std::size_t g = 0; g < 6; ++g) {
    const SM::Boundary_group& loaded = mesh.boundary_groups[g];
    const std::string& clamped = mesh.boundary_groups[opposite[g]].name;
    std::array<double, 3> area{0, 0, 0};
    for (const auto& f : loaded.faces) {
      std::array<std::array<double, 3>, 4> p;
      for (int k = 0; k < 4; ++k) {
        const auto& q = mesh.points[mesh.hexes[f.hex][std::size_t(SM::outward_hex_faces[f.face][k])]];
        p[std::size_t(k)] = {q.x(), q.y(), q.z()};
      }
      const std::array<double, 3> d1{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
      const std::array<double, 3> d2{p[3][0] - p[1][0], p[3][1] - p[1][1], p[3][2] - p[1][2]};
      area[0] += (d1[1] * d2[2] - d1[2] * d2[1]) / 2;
      area[1] += (d1[2] * d2[0] - d1[0] * d2[2]) / 2;
      area[2] += (d1[0] * d2[1] - d1[1] * d2[0]) / 2;
    }
    const std::string job = "pressure_" + loaded.name;
    run_ccx(dir_, job,
            "*BOUNDARY\n" + clamped + ", 1, 3\n*DSLOAD\n" + loaded.name + ", P, " + std::to_string(pressure) +
                "\n*NODE PRINT, NSET=" + clamped + ", TOTALS=ONLY\nRF\n");
    const auto rows = ccx_table(dir_, job, "total force (fx,fy,fz) for set");
    ASSERT_EQ(rows.size(), 1u) << job;
    ASSERT_EQ(rows[0].size(), 3u) << job;
    const double scale = pressure * std::hypot(area[0], area[1], area[2]);
    for (std::size_t d = 0; d < 3; ++d)
      EXPECT_NEAR(rows[0][d], pressure * area[d], 1e-5 * scale) << job << " reaction component " << d;
  }
}

// --- Exodus II -----------------------------------------------------------------------------

// The "set" blocks the oracle prints for an Exodus file: "kind name" -> rows.
std::map<std::string, std::vector<std::vector<long>>> exodus_sets(const std::string& path) {
  const std::string out = path + ".oracle";
  const std::string command = SM::test_support::python_oracle("read_mesh.py") + " exodus " + shell_quote(path);
  EXPECT_EQ(run(fs::path(path).parent_path().string(), command, out), 0) << read_file(out);
  std::istringstream in(read_file(out));
  std::map<std::string, std::vector<std::vector<long>>> sets;
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 4, "set ") != 0) continue;
    std::istringstream head(line.substr(4));
    std::string kind, name;
    std::size_t rows;
    head >> kind >> name >> rows;
    auto& set = sets[kind + " " + name];
    for (std::size_t r = 0; r < rows && std::getline(in, line); ++r) {
      std::istringstream row(line);
      set.emplace_back();
      for (long v; row >> v;) set.back().push_back(v);
    }
  }
  return sets;
}

TEST_F(Solvers, exodus_file_of_a_twisted_beam_has_its_block_and_named_side_sets_face_for_face) {
#ifndef SWEEP_MESHER_3_WITH_EXODUS
  FAIL() << "built without the Exodus II library (Debian: libexodusii-dev)";
#else
  const Mesh& mesh = twisted_beam().mesh;
  SM::write_hex_mesh(file("beam.exo"), mesh);
  const auto sets = exodus_sets(file("beam.exo"));
  EXPECT_EQ(sets.count("names_blocks beam"), 1u);
  EXPECT_EQ(sets.count("names_sidesets source,target,side_0_0,side_0_1,side_0_2,side_0_3"), 1u);
  for (const SM::Boundary_group& group : mesh.boundary_groups) {
    const auto found = sets.find("vtk_faces " + group.name);
    ASSERT_NE(found, sets.end()) << group.name;
    ASSERT_EQ(found->second.size(), group.faces.size()) << group.name;
    for (std::size_t i = 0; i < group.faces.size(); ++i) {
      std::vector<long> ours;
      for (int k = 0; k < 4; ++k)
        ours.push_back(long(mesh.hexes[group.faces[i].hex][std::size_t(SM::outward_hex_faces[group.faces[i].face][k])]));
      std::vector<long> theirs = found->second[i];
      ASSERT_EQ(theirs.size(), 4u);
      std::rotate(theirs.begin(), std::find(theirs.begin(), theirs.end(), ours[0]), theirs.end());
      EXPECT_EQ(theirs, ours) << group.name << " face " << i;
    }
  }
#endif
}

} // namespace

// --- The tool ------------------------------------------------------------------------------

// sweep_mesh writes the sweep's own groups in every solver format: gmshToFoam makes a patch per
// group of the ASCII .msh, CalculiX reads the .inp unchanged and solves with it, the Exodus file
// names a side set per group.
TEST_F(Solvers, the_tool_writes_the_sweeps_groups_for_every_solver) {
  const std::string tool = SWEEP_MESHER_3_TOOL;
  const std::string report = file("report.json");
  ASSERT_EQ(run(dir_, shell_quote(tool) + " --case twisted_block --msh-ascii -o beam.msh --report " + shell_quote(report),
                file("log.tool")),
            0)
      << read_file(file("log.tool"));
  std::map<std::string, std::size_t> groups;
  const auto written = nlohmann::json::parse(read_file(report));
  for (const auto& g : written.at("boundary_groups"))
    groups[g.at("name").get<std::string>()] = g.at("faces").get<std::size_t>();
  EXPECT_EQ(groups, (std::map<std::string, std::size_t>{{"source", 100}, {"target", 100}, {"side_0_0", 200},
                                                         {"side_0_1", 200}, {"side_0_2", 200}, {"side_0_3", 200}}));
  ASSERT_TRUE(found(SWEEP_MESHER_3_GMSHTOFOAM) && found(SWEEP_MESHER_3_OPENFOAM_DIR));
  write_foam_case(dir_);
  ASSERT_EQ(run_openfoam(dir_, "gmshToFoam", "beam.msh"), 0) << read_file(dir_ + "/log.gmshToFoam");
  EXPECT_EQ(foam_patches(dir_), groups) << read_file(dir_ + "/constant/polyMesh/boundary");
  ASSERT_EQ(run_openfoam(dir_, "checkMesh"), 0);
  EXPECT_NE(read_file(dir_ + "/log.checkMesh").find("\nMesh OK."), std::string::npos) << read_file(dir_ + "/log.checkMesh");

  // The .inp: a CalculiX static step clamped on the source set and pulled on the target set.
  ASSERT_EQ(run(dir_, shell_quote(tool) + " --case twisted_block --quiet -o beam.inp", file("log.tool")), 0)
      << read_file(file("log.tool"));
  const std::string inp = read_file(file("beam.inp"));
  for (const auto& [name, faces] : groups) {
    EXPECT_NE(inp.find("*NSET, NSET=" + name), std::string::npos) << name;
    EXPECT_NE(inp.find("*SURFACE, NAME=" + name), std::string::npos) << name;
  }
  ASSERT_TRUE(found(SWEEP_MESHER_3_CCX));
  std::ofstream(file("pull.inp")) << "*INCLUDE, INPUT=beam.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n210000., 0.3\n"
                                  << "*SOLID SECTION, ELSET=volume_0, MATERIAL=STEEL\n*STEP\n*STATIC\n"
                                  << "*BOUNDARY\nsource, 1, 3\n*CLOAD\ntarget, 3, 1.\n*NODE PRINT, NSET=target\nU\n*END STEP\n";
  ASSERT_EQ(run(dir_, shell_quote(SWEEP_MESHER_3_CCX) + " pull", file("log.ccx")), 0) << read_file(file("log.ccx"));
  EXPECT_EQ(read_file(file("log.ccx")).find("*ERROR"), std::string::npos) << read_file(file("log.ccx"));

#ifdef SWEEP_MESHER_3_WITH_EXODUS
  ASSERT_EQ(run(dir_, shell_quote(tool) + " --case twisted_block --quiet -o beam.exo", file("log.tool")), 0)
      << read_file(file("log.tool"));
  const auto sets = exodus_sets(file("beam.exo"));
  EXPECT_EQ(sets.count("names_sidesets source,target,side_0_0,side_0_1,side_0_2,side_0_3"), 1u);
#else
  ADD_FAILURE() << "built without the Exodus II library (Debian: libexodusii-dev)";
#endif
}
