// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of the boundary self-intersection test against the rest of the quality report: n*n*n
// blocks (finding the boundary by sorting faces, or given it as a sweep does), and the worst
// case, a slender twisted strip whose faces' boxes overlap many others. Best of 3, CPU time.
//
// Usage: bench_boundary [n...]      (default 22 46 100)
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/read_case_file.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
namespace SM = Sweep_mesher_3;

double best_cpu_seconds(const std::function<void()>& run) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const std::clock_t start = std::clock();
    run();
    best = std::min(best, double(std::clock() - start) / CLOCKS_PER_SEC);
  }
  return best;
}

SM::Hex_mesh<Point_3> block(int n) {
  SM::Hex_mesh<Point_3> mesh;
  const auto id = [n](int i, int j, int k) { return std::uint32_t((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) mesh.points.emplace_back(i, j, 0.5 * k);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                              id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return mesh;
}

void row(const char* name, const SM::Hex_mesh<Point_3>& mesh, const std::vector<SM::Hex_face>& faces) {
  const std::vector<SM::Hex_face> none;
  const double report = best_cpu_seconds([&] { SM::quality_report<Kernel>(mesh, 10, &none); });
  const double find = best_cpu_seconds([&] { SM::boundary_faces(mesh); });
  std::size_t pairs = 0;
  const double check = best_cpu_seconds([&] { pairs = SM::check_boundary(mesh, faces).intersecting_pairs; });
  std::printf("| %s | %zu | %zu | %.3f | %.3f (%.2f) | %.3f (%.2f) | %.2f | %zu |\n", name, mesh.hexes.size(),
              faces.size(), report, find, find / report, check, check / report, 1e6 * check / double(faces.size()),
              pairs);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {22, 46, 100};
  std::printf("| mesh | hexes | boundary faces | report without the test [s] | boundary_faces [s] (ratio) | "
              "check_boundary [s] (ratio) | us per face | pairs |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : sizes) {
    if (n < 1) {
      std::fprintf(stderr, "bench_boundary: sizes must be positive integers\n");
      return 2;
    }
    const auto mesh = block(n);
    const std::string name = std::to_string(n) + "^3 block";
    row(name.c_str(), mesh, SM::boundary_faces(mesh));
  }
  // 2000 x 2 quads of 0.005 on a 10 x 0.01 strip, turned 30 degrees over 3 layers: each side
  // face's box spans 0.87 across.
  const auto strip = SM::parse_case<Kernel>(nlohmann::json::parse(R"({
    "path": {"segment": {"from": [0, 0, 0], "to": [0, 0, 1]}},
    "profile": {"outer": {"polygon": {"vertices": [[-5, -0.005], [5, -0.005], [5, 0.005], [-5, 0.005]]}}},
    "element_size": 0.005, "twist": {"degrees": 30}, "layers": 3, "mesher": {"structured": {}}})"),
                                            "strip.json");
  const auto result = SM::sweep<Kernel>(strip.volume, SM::mesh_source_cap(strip),
                                        SM::parameters::compute_quality(false).method(SM::Sweep_method::paper));
  row("twisted 10 x 0.01 strip", result.mesh, SM::boundary_faces(result.mesh));
  return 0;
}
