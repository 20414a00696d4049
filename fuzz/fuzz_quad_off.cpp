// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: read_quad_mesh_off on arbitrary bytes written to a temporary file. Bad
// input must end in Sweep_error, never in a crash, a hang or another exception.
#include <Sweep_mesher_3/IO/Quad_mesh_OFF.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/fuzz_quad_off_" + std::to_string(::getpid()) + ".off";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    bool has_uv = false;
    const auto mesh = Sweep_mesher_3::read_quad_mesh_off<K>(path, &has_uv);
    // What was read must be usable by the next steps without crashing them.
    if (has_uv) (void)Sweep_mesher_3::boundary_loops<K>(mesh);
  } catch (const Sweep_mesher_3::Sweep_error&) {
  }
  return 0;
}
