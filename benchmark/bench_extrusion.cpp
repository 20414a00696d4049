// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep end to end on straight extrusions: extrusion_1m from its description to a Hex_mesh
// in memory and to a binary .msh file (time per step, peak RSS, bytes per hex), the cost per
// hex of n x n x n blocks from 10^4 to 10^6 (10^7 with --large), and the layer step on one
// thread against all cores, with the two meshes' points compared bit for bit.
//
// Usage: bench_extrusion [--large]
// Every measurement runs in a fresh child process (the program re-executed with --child), so
// that each peak RSS (VmHWM) belongs to that measurement alone.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <malloc.h>
#include <fstream>
#include <string>
#include <thread>
#include <sys/resource.h>
#include <unistd.h>

namespace {

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Clock = std::chrono::steady_clock;

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// The square [0,1]^2 meshed n x n, straight by 1 along z in n layers: extrusion_1m for n = 100.
Sweep_volume_3<K> extruded_square(std::size_t n) {
  using P2 = Path_kernel::Point_2;
  Profile_sweep_3 s;
  s.path = Sweep_path::segment(Path_kernel::Point_3(0, 0, 0), Path_kernel::Point_3(0, 0, 1));
  s.source = Profile(Profile_loop::polygon({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}, Node_distribution::uniform(n)));
  s.initial_normal = Path_kernel::Vector_3(1, 0, 0);
  s.levels = Level_distribution::uniform(int(n));
  return make_sweep_volume<K>(s);
}

// What one child measures.
struct Measure {
  std::size_t hexes = 0, points = 0;
  double volume = 0, cap = 0, target = 0, sides = 0, layers = 0, hex_step = 0, write = 0;  // wall [s]
  double wall = 0, cpu = 0;  // description to Hex_mesh (and file, when written)
  long baseline_kb = 0, peak_kb = 0;
  double mesh_bytes = 0;  // the Hex_mesh arrays alone
};

// n = 0: the built-in extrusion_1m.
int child_sweep(std::size_t n, bool write, unsigned threads) {
  Measure m;
  m.baseline_kb = peak_rss_kb();
  const auto start = Clock::now();
  const double cpu_start = cpu_seconds();
  auto t = Clock::now();
  const Sweep_volume_3<K> volume = n == 0 ? builtin_case<K>("extrusion_1m").volume : extruded_square(n);
  const std::size_t side = n == 0 ? 100 : n;
  m.volume = seconds_since(t);
  t = Clock::now();
  const auto source = mesh_cap_structured<K>(volume.source.surface, volume.source.loops[0], {0, side, 2 * side, 3 * side});
  m.cap = seconds_since(t);
  const auto result = sweep<K>(volume, source, parameters::threads(threads).compute_quality(false));
  const auto& s = result.statistics;
  m.target = s.seconds_target;
  m.sides = s.seconds_sides;
  m.layers = s.seconds_layers;
  m.hex_step = s.seconds_hexes;
  if (write) {
    char dir[] = "/tmp/bench_extrusion_XXXXXX";
    if (!mkdtemp(dir)) return 1;
    const std::string path = std::string(dir) + "/extrusion.msh";
    t = Clock::now();
    write_hex_mesh(path, result.mesh, {}, Msh_encoding::binary);
    m.write = seconds_since(t);
    std::filesystem::remove_all(dir);
  }
  m.wall = seconds_since(start);
  m.cpu = cpu_seconds() - cpu_start;
  m.peak_kb = peak_rss_kb();
  const auto& mesh = result.mesh;
  m.hexes = mesh.number_of_hexes();
  m.points = mesh.number_of_points();
  m.mesh_bytes = double(mesh.points.size() * sizeof(mesh.points[0]) + mesh.hexes.size() * sizeof(mesh.hexes[0]) +
                        (mesh.node_level.size() + mesh.hex_layer.size() + mesh.hex_volume.size()) * sizeof(std::int32_t));
  std::printf("%zu %zu %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %ld %ld %.0f\n", m.hexes, m.points, m.volume, m.cap,
              m.target, m.sides, m.layers, m.hex_step, m.write, m.wall, m.cpu, m.baseline_kb, m.peak_kb, m.mesh_bytes);
  return 0;
}

using Points = decltype(Hex_mesh<K::Point_3>::points);

bool bit_identical(const Points& a, const Points& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double x = a[i][c], y = b[i][c];
      if (std::memcmp(&x, &y, sizeof x) != 0) return false;
    }
  return true;
}

// The layer step of extrusion_1m, best of 3 alternating runs on 1 thread and on all cores, in
// one process. malloc keeps freed memory (else it returns the big arrays to the system and
// the next run pays the page faults again): this times the computation, not first touches.
int child_threads() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const auto c = builtin_case<K>("extrusion_1m");
  const auto source = mesh_source_cap(c);
  double best[2] = {1e300, 1e300};
  Points points[2];
  for (int run = 0; run < 3; ++run)
    for (int i = 0; i < 2; ++i) {
      auto result = sweep<K>(c.volume, source, parameters::threads(i == 0 ? 1u : 0u).compute_quality(false));
      best[i] = std::min(best[i], result.statistics.seconds_layers);
      if (run == 0) points[i] = std::move(result.mesh.points);
    }
  std::printf("%.6f %.6f %d %u\n", best[0], best[1],
              int(bit_identical(points[0], points[1])), std::thread::hardware_concurrency());
  return 0;
}

std::string self_path() {
  char buffer[4096];
  const ssize_t len = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if (len <= 0) return {};
  return std::string(buffer, std::size_t(len));
}

std::string run_child(const std::string& arguments) {
  const std::string command = "'" + self_path() + "' --child " + arguments;
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (pclose(pipe) != 0) out.clear();
  }
  return out;
}

bool parse(const std::string& line, Measure& m) {
  return std::sscanf(line.c_str(), "%zu %zu %lf %lf %lf %lf %lf %lf %lf %lf %lf %ld %ld %lf", &m.hexes, &m.points,
                     &m.volume, &m.cap, &m.target, &m.sides, &m.layers, &m.hex_step, &m.write, &m.wall, &m.cpu,
                     &m.baseline_kb, &m.peak_kb, &m.mesh_bytes) == 14;
}

// Best of `runs` children by wall time, each step's time taken as its own minimum over them.
bool measure(std::size_t n, bool write, int runs, Measure& best, unsigned threads = 0) {
  for (int r = 0; r < runs; ++r) {
    Measure m;
    if (!parse(run_child("sweep " + std::to_string(n) + " " + std::to_string(int(write)) + " " + std::to_string(threads)), m))
      return false;
    if (r == 0) {
      best = m;
      continue;
    }
    for (auto field : {&Measure::volume, &Measure::cap, &Measure::target, &Measure::sides, &Measure::layers,
                       &Measure::hex_step, &Measure::write})
      best.*field = std::min(best.*field, m.*field);
    if (m.wall < best.wall) {
      best.wall = m.wall;
      best.cpu = m.cpu;
    }
    best.peak_kb = std::max(best.peak_kb, m.peak_kb);
  }
  return true;
}

double bytes_per_hex(const Measure& m) { return 1024.0 * double(m.peak_kb - m.baseline_kb) / double(m.hexes); }

} // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--child") == 0) {
    try {
      if (argc == 6 && std::strcmp(argv[2], "sweep") == 0)
        return child_sweep(std::size_t(std::atol(argv[3])), std::atoi(argv[4]) != 0, unsigned(std::atoi(argv[5])));
      if (argc == 3 && std::strcmp(argv[2], "threads") == 0) return child_threads();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_extrusion: %s\n", e.what());
    }
    return 1;
  }
  const bool large = argc == 2 && std::strcmp(argv[1], "--large") == 0;
  if (argc > 2 || (argc == 2 && !large)) {
    std::fprintf(stderr, "usage: bench_extrusion [--large]   (--large adds the 10^7-hex block)\n");
    return 1;
  }
  std::printf("bench_extrusion (Epick), load average at start: %s\n", load_average().c_str());

  Measure memory, file;
  if (!measure(0, false, 3, memory) || !measure(0, true, 3, file)) {
    std::fprintf(stderr, "bench_extrusion: a child process failed\n");
    return 1;
  }
  std::printf("\nextrusion_1m: %zu hexes, %zu points; best of 3 fresh processes\n", memory.hexes, memory.points);
  std::printf("%-34s %10s %10s\n", "step", "in memory", "to .msh");
  const auto step = [&](const char* name, double Measure::*field) {
    std::printf("%-34s %10.3f %10.3f\n", name, memory.*field, file.*field);
  };
  step("description (make_sweep_volume) [s]", &Measure::volume);
  step("source cap (TFI) [s]", &Measure::cap);
  step("target cap (eq. 15) [s]", &Measure::target);
  step("linking sides [s]", &Measure::sides);
  step("inner layers [s]", &Measure::layers);
  step("hexahedra [s]", &Measure::hex_step);
  step("write binary .msh [s]", &Measure::write);
  step("total wall [s]", &Measure::wall);
  step("total CPU [s]", &Measure::cpu);
  std::printf("%-34s %10.1f %10.1f\n", "peak RSS [MB]", memory.peak_kb / 1024.0, file.peak_kb / 1024.0);
  std::printf("%-34s %10.1f %10.1f\n", "peak RSS above start, bytes/hex", bytes_per_hex(memory), bytes_per_hex(file));
  std::printf("%-34s %10.1f\n", "Hex_mesh arrays, bytes/hex", memory.mesh_bytes / double(memory.hexes));
  std::printf("ratio to .msh / in memory: wall %.2f, CPU %.2f, peak RSS %.2f\n", file.wall / memory.wall,
              file.cpu / memory.cpu, double(file.peak_kb) / double(memory.peak_kb));

  std::printf("\ncost per hex, n x n x n straight extrusions (in memory, best of 3 processes, 1 for 10^7)\n");
  std::printf("%5s %10s %10s %10s %12s %12s %10s %10s\n", "n", "hexes", "wall [s]", "CPU [s]", "wall us/hex",
              "CPU us/hex", "peak [MB]", "bytes/hex");
  std::vector<std::size_t> sizes{22, 46, 100};
  if (large) sizes.push_back(215);
  double reference = 0;
  for (std::size_t n : sizes) {
    Measure m;
    if (!measure(n, false, n > 100 ? 1 : 3, m)) {
      std::fprintf(stderr, "bench_extrusion: the child for n = %zu failed\n", n);
      return 1;
    }
    const double per_hex = 1e6 * m.cpu / double(m.hexes);
    if (n == 100) reference = per_hex;
    std::printf("%5zu %10zu %10.3f %10.3f %12.3f %12.3f %10.1f %10.1f\n", n, m.hexes, m.wall, m.cpu,
                1e6 * m.wall / double(m.hexes), per_hex, m.peak_kb / 1024.0, bytes_per_hex(m));
  }
  if (reference > 0) std::printf("(CPU us/hex of n = 100: %.3f; flat cost per hex means equal rows)\n", reference);

  double one = 0, all = 0;
  int identical = 0;
  unsigned cores = 0;
  const std::string t = run_child("threads");
  if (std::sscanf(t.c_str(), "%lf %lf %d %u", &one, &all, &identical, &cores) != 4) {
    std::fprintf(stderr, "bench_extrusion: the threads child failed\n");
    return 1;
  }
  Measure cold_one, cold_all;
  if (!measure(0, false, 3, cold_one, 1) || !measure(0, false, 3, cold_all, 0)) {
    std::fprintf(stderr, "bench_extrusion: a threads child failed\n");
    return 1;
  }
  std::printf("\nlayer step of extrusion_1m, threads=1 against threads=0 (%u cores), best of 3:\n", cores);
  std::printf("  fresh processes (first touch of the points' pages included): %.4f s and %.4f s, speed-up %.2f\n",
              cold_one.layers, cold_all.layers, cold_one.layers / cold_all.layers);
  std::printf("  one process, memory reused: %.4f s and %.4f s, speed-up %.2f\n", one, all, one / all);
  std::printf("  Hex_mesh points of threads=1 and threads=0 bit-identical: %s\n", identical ? "yes" : "NO");
  std::printf("load average at end: %s\n", load_average().c_str());
  return identical ? 0 : 1;
}
