// SPDX-License-Identifier: GPL-3.0-or-later
// Time and peak memory of turning an n*n*n straight-extruded block into a 3-sewn
// Linear_cell_complex: build_linear_cell_complex against make_hexahedron per hex with fresh
// points followed by CGAL's sew3_same_facets(). Each variant runs in its own process.
//
// Usage: bench_lcc [n]            (default n = 100, i.e. 1M hexahedra)
#include <Sweep_mesher_3/Linear_cell_complex_builder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using LCC = Sweep_mesher_3::Hex_linear_cell_complex<Kernel>;

Sweep_mesher_3::Hex_mesh<Point_3> extruded_block(int n) {
  Sweep_mesher_3::Hex_mesh<Point_3> mesh;
  auto id = [n](int i, int j, int k) { return std::uint32_t((k * (n + 1) + j) * (n + 1) + i); };
  mesh.points.reserve(std::size_t(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) mesh.points.emplace_back(i, j, 0.5 * k);
  mesh.hexes.reserve(std::size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                              id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                              id(i, j + 1, k + 1)});
  return mesh;
}

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return -1;
}

// Runs one variant and prints: wall and CPU seconds, peak RSS in MB, darts, vertex attributes, 3-free
// faces, validity.
int run_child(const std::string& variant, int n) {
  const auto mesh = extruded_block(n);
  LCC lcc;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  if (variant == "builder") {
    Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
  } else if (variant == "plain") {
    const auto& p = mesh.points;
    for (const auto& h : mesh.hexes)
      lcc.make_hexahedron(p[h[0]], p[h[1]], p[h[2]], p[h[3]], p[h[7]], p[h[4]], p[h[5]],
                          p[h[6]]);
    lcc.sew3_same_facets();
  } else if (variant != "mesh") {
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpu_seconds() - cpu_start;
  const double peak = peak_rss_mb();
  std::size_t free_faces = 0;
  for (auto d = lcc.darts().begin(); d != lcc.darts().end(); ++d)
    free_faces += lcc.is_free<3>(d);
  const bool valid = variant == "mesh" || lcc.is_valid();
  std::printf("%.3f %.3f %.1f %zu %zu %zu %d\n", seconds, cpu, peak, lcc.number_of_darts(),
              lcc.number_of_vertex_attributes(), free_faces / 4, int(valid));
  return 0;
}

struct Result {
  double seconds = -1, cpu_seconds = -1, peak_mb = -1;
  std::size_t darts = 0, vertices = 0, free_faces = 0;
  int valid = 0;
};

Result run_in_child_process(const char* self, const std::string& variant, int n) {
  const std::string command =
      std::string("'") + self + "' --child " + variant + " " + std::to_string(n);
  Result r;
  if (FILE* out = popen(command.c_str(), "r")) {
    if (std::fscanf(out, "%lf %lf %lf %zu %zu %zu %d", &r.seconds, &r.cpu_seconds, &r.peak_mb,
                    &r.darts, &r.vertices, &r.free_faces, &r.valid) != 7)
      r.seconds = -1;
    pclose(out);
  }
  return r;
}

} // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--child") == 0)
    return run_child(argv[2], std::atoi(argv[3]));
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  if (n < 1) {
    std::cerr << "usage: bench_lcc [n >= 1]\n";
    return 1;
  }
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (len <= 0) return 1;
  self[len] = '\0';

  std::printf("block %dx%dx%d: %zu hexahedra, %zu points (Epick)\n", n, n, n,
              std::size_t(n) * n * n, std::size_t(n + 1) * (n + 1) * (n + 1));
  const Result mesh = run_in_child_process(self, "mesh", n);
  const Result builder = run_in_child_process(self, "builder", n);
  const Result plain = run_in_child_process(self, "plain", n);
  std::printf("%-36s %9s %8s %14s %10s %11s %12s %6s\n", "variant", "wall [s]", "CPU [s]",
              "peak RSS [MB]", "darts", "vertex attr", "3-free faces", "valid");
  auto row = [](const char* name, const Result& r) {
    std::printf("%-36s %9.3f %8.3f %14.1f %10zu %11zu %12zu %6s\n", name, r.seconds,
                r.cpu_seconds, r.peak_mb, r.darts, r.vertices, r.free_faces,
                r.valid ? "yes" : "no");
  };
  row("Hex_mesh only (baseline)", mesh);
  row("build_linear_cell_complex", builder);
  row("make_hexahedron + sew3_same_facets", plain);
  if (builder.seconds <= 0 || plain.seconds <= 0) {
    std::printf("a variant failed\n");
    return 1;
  }
  std::printf("ratio plain / builder: wall time %.2f, CPU time %.2f, peak RSS %.2f (%.2f above "
              "the baseline)\n",
              plain.seconds / builder.seconds, plain.cpu_seconds / builder.cpu_seconds,
              plain.peak_mb / builder.peak_mb,
              (plain.peak_mb - mesh.peak_mb) / (builder.peak_mb - mesh.peak_mb));
  return 0;
}
