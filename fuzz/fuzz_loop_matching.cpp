// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: loops decoded from arbitrary bytes, checked by check_loop_correspondence
// and matched by match_boundary_loops against a structured quad mesh of the first loop's
// bounding grid. Bad loops must end in Sweep_error, never in a crash.
#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/Quad_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdint>
#include <cstring>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Loops = std::vector<std::vector<K::Point_2>>;

namespace {

// Bytes: [source loop count][target loop count], each loop [node count] then per node one
// byte (a small grid co-ordinate pair, x in the high nibble) or, after a 0xFF escape, two
// raw doubles (NaN, infinities, huge values).
struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::uint8_t byte() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  double real() {
    double x = 0;
    if (n >= sizeof x) std::memcpy(&x, p, sizeof x), p += sizeof x, n -= sizeof x;
    else n = 0;
    return x;
  }
  Loops loops(std::size_t count) {
    Loops result(count);
    for (auto& loop : result) {
      const std::size_t nodes = byte() % 32;
      for (std::size_t i = 0; i < nodes; ++i) {
        const std::uint8_t b = byte();
        if (b == 0xFF) {
          const double x = real(), y = real();
          loop.emplace_back(x, y);
        } else {
          loop.emplace_back(double(b >> 4), double(b & 15));
        }
      }
    }
    return result;
  }
};

// The 4 x 4 quad grid on [0,4]^2 with (u,v) = (x,y): its boundary loop has 16 nodes.
Sweep_mesher_3::Quad_mesh<K> grid() {
  Sweep_mesher_3::Quad_mesh<K> mesh;
  auto uv = Sweep_mesher_3::uv_map<K>(mesh);
  std::vector<Sweep_mesher_3::Quad_mesh<K>::Vertex_index> v;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      v.push_back(mesh.add_vertex(K::Point_3(i, j, 0)));
      uv[v.back()] = K::Point_2(i, j);
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      mesh.add_face(v[j * 5 + i], v[j * 5 + i + 1], v[(j + 1) * 5 + i + 1], v[(j + 1) * 5 + i]);
  return mesh;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto mesh = grid();
  Reader r{data, size};
  const std::size_t ns = r.byte() % 4, nt = r.byte() % 4;
  const Loops source = r.loops(ns), target = r.loops(nt);
  try {
    Sweep_mesher_3::check_loop_correspondence<K>(source, target);
  } catch (const Sweep_mesher_3::Sweep_error&) {
  }
  try {
    const auto matched = Sweep_mesher_3::match_boundary_loops<K>(mesh, source);
    // A successful match names mesh vertices at the loop's nodes, in order.
    for (std::size_t l = 0; l < matched.size(); ++l)
      if (matched[l].size() != source[l].size()) __builtin_trap();
  } catch (const Sweep_mesher_3::Sweep_error&) {
  }
  return 0;
}
