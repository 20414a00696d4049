// SPDX-License-Identifier: GPL-3.0-or-later
// CAD solids through STEP (benchmark/cad_solids.h) meshed by their detected sweeps against Gmsh
// meshing the same STEP files with tetrahedra at the same element size (-clmax = -clmin = H),
// in one run: per solid, our reading, detection, meshing, the report's checks and writing a
// binary .msh, against Gmsh's meshing (its "Done meshing" and "Done optimizing" lines) and its
// whole process; best of BENCH_RUNS (3) runs each.
//
// Usage: bench_cad [scale]   (scale > 1 refines every element size by that factor)
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/CAD/mesh_cad_file.h>

#include "cad_solids.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#ifndef SWEEP_MESHER_3_GMSH
#define SWEEP_MESHER_3_GMSH "gmsh"
#endif

namespace {

namespace SM = Sweep_mesher_3;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Ours {
  double read = 0, detection = 0, meshing = 0, checks = 0, write = 0, total = 0;
  std::size_t hexes = 0;
  double min_sj = 0;
  std::string sweep;
};

struct Theirs {
  double meshing = 0, total = 0;
  std::size_t tets = 0;
  bool ok = false;
};

Ours run_ours(const std::string& step, const std::string& msh, double h) {
  Ours o;
  const auto start = Clock::now();
  const SM::Cad_file file = SM::read_cad_file(step);
  o.read = seconds_since(start);
  SM::Cad_mesh_options options;
  options.element_size = h;
  options.threads = 1;  // Gmsh meshes on one thread too
  const SM::Cad_mesh_result r = SM::mesh_cad_shape(file.shape, options, file.length_unit);
  const auto written = Clock::now();
  SM::write_hex_mesh(msh, r.mesh);
  o.write = seconds_since(written);
  o.total = seconds_since(start);
  for (const auto& s : r.solids) {
    o.detection += s.seconds_detection;
    o.meshing += s.seconds_meshing;
    o.checks += s.seconds_checks;
    o.sweep = std::string(SM::to_string(s.kind)) + " " + std::to_string(s.layers) + " layers";
  }
  o.meshing += r.seconds_intervals;
  o.hexes = r.mesh.hexes.size();
  o.min_sj = r.quality.min_scaled_jacobian;
  return o;
}

Theirs run_gmsh(const std::string& step, const std::string& msh, const std::string& log, double h) {
  Theirs t;
  const std::string command = std::string(SWEEP_MESHER_3_GMSH) + " '" + step + "' -3 -clmax " + std::to_string(h) +
                              " -clmin " + std::to_string(h) + " -format msh41 -bin -o '" + msh + "' > '" + log + "' 2>&1";
  const auto start = Clock::now();
  t.ok = std::system(command.c_str()) == 0;
  t.total = seconds_since(start);
  std::ifstream in(log);
  std::string line;
  const std::regex done("Done (meshing [123]D|optimizing mesh) \\(Wall ([0-9.e+-]+)s");
  const std::regex histogram("< quality < [0-9.]+ : +([0-9]+) elements");
  std::vector<std::size_t> last;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, done)) t.meshing += std::stod(m[2]);
    if (std::regex_search(line, m, histogram)) {
      if (last.size() == 10) last.clear();
      last.push_back(std::stoul(m[1]));
    }
  }
  for (auto n : last) t.tets += n;  // the last quality histogram: every tetrahedron
  return t;
}

} // namespace

int main(int argc, char** argv) {
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  if (!(scale > 0)) {
    std::cerr << "usage: bench_cad [scale > 0]\n";
    return 2;
  }
  const int runs = std::getenv("BENCH_RUNS") ? std::max(1, std::atoi(std::getenv("BENCH_RUNS"))) : 3;
  const auto dir = std::filesystem::temp_directory_path() / "sweep_mesher_3_bench_cad";
  std::filesystem::create_directories(dir);
  struct Solid {
    std::string name;
    std::function<TopoDS_Shape()> make;
    double h;
  };
  const std::vector<Solid> solids = {{"plate_with_holes", cad_solids::plate_with_holes, 0.4},
                                     {"revolve_270", cad_solids::revolve_270, 0.25},
                                     {"pipe", cad_solids::pipe, 0.4},
                                     {"loft", cad_solids::loft, 0.3},
                                     {"shaft", cad_solids::shaft, 0.5},
                                     {"bspline_caps", cad_solids::bspline_caps, 0.2},
                                     {"two_boxes", cad_solids::two_boxes, 0.2}};
  std::printf("bench_cad: best of %d runs, element sizes scaled by 1/%g; times in seconds\n", runs, scale);
  std::printf("%-17s %6s %-22s %8s %7s %7s %7s %7s %7s %7s | %8s %7s %7s | %6s %6s\n", "solid", "H", "sweep", "hexes",
              "min SJ", "read", "detect", "mesh", "checks", "total", "tets", "mesh", "total", "mesh", "total");
  std::printf("%-17s %6s %-22s %8s %7s %7s %7s %7s %7s %7s | %8s %7s %7s | %6s %6s\n", "", "", "", "", "", "ours", "", "",
              "", "", "gmsh", "", "", "ratio", "gmsh/ours");
  for (const auto& s : solids) {
    const double h = s.h / scale;
    const std::string step = (dir / (s.name + ".step")).string();
    SM::write_cad_file(s.make(), step);
    Ours best;
    Theirs gbest;
    for (int k = 0; k < runs; ++k) {
      const Ours o = run_ours(step, (dir / (s.name + "_hex.msh")).string(), h);
      if (k == 0 || o.total < best.total) best = o;
      const Theirs t = run_gmsh(step, (dir / (s.name + "_tet.msh")).string(), (dir / (s.name + "_gmsh.log")).string(), h);
      if (!t.ok) {
        std::cerr << "bench_cad: gmsh failed on " << step << " (see " << (dir / (s.name + "_gmsh.log")).string() << ")\n";
        return 1;
      }
      if (k == 0 || t.total < gbest.total) gbest = t;
    }
    const double ours_mesh = best.detection + best.meshing;
    std::printf("%-17s %6.3g %-22s %8zu %7.3f %7.3f %7.4f %7.3f %7.3f %7.3f | %8zu %7.3f %7.3f | %6.1f %6.2f\n",
                s.name.c_str(), h, best.sweep.c_str(), best.hexes, best.min_sj, best.read, best.detection, best.meshing,
                best.checks, best.total, gbest.tets, gbest.meshing, gbest.total, gbest.meshing / ours_mesh,
                gbest.total / best.total);
  }
  std::printf("ours: read = STEP to shape; detect = sweep detection; mesh = intervals, volumes, source caps, sweeps;\n"
              "checks = the report's node-to-face distances and volumes; total = read to written .msh, in one process.\n"
              "gmsh: mesh = its Done meshing 1D/2D/3D and Done optimizing lines (wall); total = the gmsh process.\n"
              "ratio mesh = gmsh mesh / (detect + mesh); ratio total = gmsh total / our total.\n");
  return 0;
}
