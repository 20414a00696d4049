// SPDX-License-Identifier: GPL-3.0-or-later
// Step 2 at scale: an n x n structured cap on a gently curved Bezier patch projected onto a
// curved bicubic Bezier target whose (u,v) loops are an affine image of the source loops, by
// the least-squares (u,v) map, eq. (15), and by 3D fit + closest-point Newton; times and ratio.
//
// Usage: bench_projection [n]     (default n = 1000, i.e. 10^6 quads; n = 100 runs for reference)
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/surfaces/Bezier_patch_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sys/resource.h>

namespace {

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Surface = Bezier_patch_3<K>;

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall = 0, cpu = 0;
};

// Best of `runs` (wall and CPU time taken from the same, fastest run).
template <class F>
Timing best_of(int runs, F&& f) {
  Timing best{1e300, 1e300};
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    f();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall < best.wall) best = {wall, cpu_seconds() - cpu_start};
  }
  return best;
}

// Degree 2 x 2 on [0,1]^2 with heights up to 0.1: gently curved.
Surface source_surface() {
  const double z[3][3] = {{0, 0.05, 0}, {0.05, 0.1, 0.02}, {0, 0.03, 0.08}};
  std::vector<std::vector<Point_3>> net(3, std::vector<Point_3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) net[i][j] = Point_3(0.5 * i, 0.5 * j, z[i][j]);
  return Surface(net);
}

// Bicubic, a saddle-like bump over [0,2] x [0,1.5] lifted by 1: clearly curved.
Surface target_surface() {
  const double z[4][4] = {{0, 0.4, 0.4, 0}, {0.3, -0.2, 0.5, 0.2}, {0.2, 0.6, -0.3, 0.1}, {0, 0.1, 0.3, 0.5}};
  std::vector<std::vector<Point_3>> net(4, std::vector<Point_3>(4));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) net[i][j] = Point_3(2.0 * i / 3, 1.5 * j / 3 + 0.1 * i, 1 + z[i][j]);
  return Surface(net);
}

// The map from source to target (u,v): rotation, anisotropic scaling and shear, into [0,1]^2.
Point_2 affine(const Point_2& p) {
  const double u = CGAL::to_double(p.x()), v = CGAL::to_double(p.y());
  return Point_2(0.2 + 0.55 * u + 0.1 * v, 0.15 - 0.08 * u + 0.6 * v);
}

// The boundary of [0,1]^2 in (u,v), n segments a side, counter-clockwise from (0,0).
std::vector<Point_2> square_loop(int n) {
  std::vector<Point_2> loop;
  for (int i = 0; i < n; ++i) loop.emplace_back(double(i) / n, 0);
  for (int i = 0; i < n; ++i) loop.emplace_back(1, double(i) / n);
  for (int i = 0; i < n; ++i) loop.emplace_back(1 - double(i) / n, 1);
  for (int i = 0; i < n; ++i) loop.emplace_back(0, 1 - double(i) / n);
  return loop;
}

struct Row {
  int n = 0;
  std::size_t nodes = 0;
  Timing cap, least_squares, closest_point;
  double max_distance = 0, max_uv_distance = 0, max_affine_error = 0;
};

Row run(int n, int runs) {
  Row row;
  row.n = n;
  const Surface source = source_surface(), target = target_surface();
  const std::vector<std::vector<Point_2>> source_loops{square_loop(n)};
  std::vector<std::vector<Point_2>> target_loops{{}};
  for (const auto& p : source_loops[0]) target_loops[0].push_back(affine(p));
  const std::array<std::size_t, 4> corners{0, std::size_t(n), 2 * std::size_t(n), 3 * std::size_t(n)};

  Quad_mesh<K> source_mesh, by_uv, by_newton;
  row.cap = best_of(runs, [&] { source_mesh = mesh_cap_structured<K>(source, source_loops[0], corners); });
  row.nodes = source_mesh.number_of_vertices();
  row.least_squares = best_of(runs, [&] {
    by_uv = project_cap_mesh<K>(source_mesh, source_loops, target_loops, target,
                                parameters::cap_projection(Cap_projection::least_squares_uv));
  });
  row.closest_point = best_of(runs, [&] {
    by_newton = project_cap_mesh<K>(source_mesh, source_loops, target_loops, target,
                                    parameters::cap_projection(Cap_projection::closest_point));
  });

  // Same vertex indices in all three meshes.
  const auto source_uv = uv_map<K>(source_mesh), uv = uv_map<K>(by_uv), newton_uv = uv_map<K>(by_newton);
  for (auto v : source_mesh.vertices()) {
    row.max_distance = std::max(row.max_distance, std::sqrt(CGAL::to_double(CGAL::squared_distance(by_uv.point(v), by_newton.point(v)))));
    row.max_uv_distance = std::max(row.max_uv_distance, std::sqrt(CGAL::to_double(CGAL::squared_distance(uv[v], newton_uv[v]))));
    // The loops are an exact affine image, so eq. (14) must find that map.
    row.max_affine_error = std::max(row.max_affine_error, std::sqrt(CGAL::to_double(CGAL::squared_distance(uv[v], affine(source_uv[v])))));
  }
  return row;
}

} // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  if (argc > 2 || n < 2 || n > 4000) {
    std::fprintf(stderr, "usage: bench_projection [n from 2 to 4000] (default 1000)\n");
    return 1;
  }
  std::printf("bench_projection: n x n cap on a biquadratic Bezier source, projected onto a bicubic Bezier target,\n"
              "target (u,v) loops = affine image of the source loops (Epick; times: best of the runs)\n");
  std::printf("%6s %9s %5s | %21s | %21s | %21s | %13s %13s | %11s %11s %12s\n", "n", "nodes", "runs",
              "TFI cap wall/CPU [s]", "lsq uv wall/CPU [s]", "closest wall/CPU [s]", "closest/lsq", "CPU us/node",
              "max |dX|", "max |duv|", "lsq - affine");
  std::vector<int> sizes{100};
  if (n != 100) sizes.push_back(n);
  std::sort(sizes.begin(), sizes.end());
  for (int size : sizes) {
    const int runs = size <= 200 ? 5 : (size <= 1000 ? 3 : 1);
    const Row r = run(size, runs);
    std::printf("%6d %9zu %5d | %10.4f %10.4f | %10.4f %10.4f | %10.4f %10.4f | %6.1f %6.1f %6.3f %6.3f | %11.3e %11.3e %12.3e\n",
                r.n, r.nodes, runs, r.cap.wall, r.cap.cpu, r.least_squares.wall, r.least_squares.cpu,
                r.closest_point.wall, r.closest_point.cpu, r.closest_point.wall / r.least_squares.wall,
                r.closest_point.cpu / r.least_squares.cpu, 1e6 * r.least_squares.cpu / double(r.nodes),
                1e6 * r.closest_point.cpu / double(r.nodes), r.max_distance, r.max_uv_distance, r.max_affine_error);
  }
  std::printf("closest/lsq: wall and CPU time ratio; CPU us/node: lsq, closest; max |dX|, |duv|: largest distance between the two target meshes' nodes\n"
              "in 3D and in (u,v); lsq - affine: eq. (15)'s (u,v) against the exact affine image (should be rounding)\n");
  return 0;
}
