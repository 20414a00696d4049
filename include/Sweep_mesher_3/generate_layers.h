// SPDX-License-Identifier: GPL-3.0-or-later
// Step 4 of the sweep, Section 4: the inner levels of nodes. For level k, the least-squares
// affine maps from level 0 and from level r onto the loops X_k, eq. (24) and (25), blended by
// eq. (26); boundary nodes are the loop nodes X_k themselves. Levels are independent, so they
// are computed in parallel when the kernel allows it, with results identical to a serial run.
#ifndef SWEEP_MESHER_3_GENERATE_LAYERS_H
#define SWEEP_MESHER_3_GENERATE_LAYERS_H

#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <Sweep_mesher_3/internal/Bulk_allocator.h>
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace Sweep_mesher_3 {

struct Layer_statistics {
  std::size_t normal_constrained_fits = 0;  // maps where Knupp's N of (23) was (nearly) singular
};

inline constexpr std::size_t not_on_a_loop = std::numeric_limits<std::size_t>::max();

// Fills `points` with the r+1 levels of the n cap nodes, level-major (node v of level k at
// k n + v). `source_nodes[v]` and `target_nodes[v]` are node v on the two caps (the target node
// is psi~0 of the source node, eq. (15)); `loop_slot[v]` is its index in the concatenated loops
// of `loops`, or not_on_a_loop for an interior node. `threads` = 0 uses every core.
template <class Kernel>
Layer_statistics generate_layers(const Level_loops<Kernel>& loops,
                                 const std::vector<typename Kernel::Point_3>& source_nodes,
                                 const std::vector<typename Kernel::Point_3>& target_nodes,
                                 const std::vector<std::size_t>& loop_slot, Layer_fit fit,
                                 Blend_weight weight, unsigned threads,
                                 Bulk_vector<typename Kernel::Point_3>& points,
                                 const std::function<void(const std::string&, double)>& progress = {})
{
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  const std::size_t n = source_nodes.size();
  const int r = int(loops.points.size()) - 1;
  points.resize(std::size_t(r + 1) * n);
  std::copy(source_nodes.begin(), source_nodes.end(), points.begin());
  std::copy(target_nodes.begin(), target_nodes.end(), points.begin() + std::size_t(r) * n);

  std::atomic<std::size_t> fallbacks{0};
  std::mutex progress_mutex;
  int levels_done = 0;
  const auto level = [&](int k) {
    const auto& Xk = loops.points[k];
    const auto from_source = fit_affine_map_3<Kernel>(loops.points[0], Xk, loops.loop_sizes, fit);
    const auto from_target = fit_affine_map_3<Kernel>(loops.points[r], Xk, loops.loop_sizes, fit);
    fallbacks += std::size_t(from_source.used_normal_constrained_fit) + std::size_t(from_target.used_normal_constrained_fit);
    // (26): (1 - w) phi_k^0(p) + w phi_k^r(psi~0(p)).
    const FT w = weight == Blend_weight::level_ratio ? FT(k) / FT(r) : FT(loops.arc_length_fraction[k]);
    const FT w0 = FT(1) - w;
    Point_3* out = points.data() + std::size_t(k) * n;
    for (std::size_t v = 0; v < n; ++v) {
      if (loop_slot[v] != not_on_a_loop) {
        out[v] = Xk[loop_slot[v]];
        continue;
      }
      const Point_3 a = from_source.map(source_nodes[v]);
      const Point_3 b = from_target.map(target_nodes[v]);
      out[v] = Point_3(w0 * a.x() + w * b.x(), w0 * a.y() + w * b.y(), w0 * a.z() + w * b.z());
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress("layers", double(++levels_done) / double(r - 1));
    }
  };

  // Lazy exact numbers share reference-counted DAGs: compute them on one thread.
  unsigned workers = Sweep_traits_3<Kernel>::is_exact ? 1u : (threads == 0 ? std::thread::hardware_concurrency() : threads);
  workers = std::max(1u, std::min<unsigned>(workers, unsigned(std::max(r - 1, 1))));
  if (workers == 1 || std::size_t(r) * n < 20000) {
    for (int k = 1; k < r; ++k) level(k);
  } else {
    std::atomic<int> next{1};
    std::exception_ptr error;
    std::mutex error_mutex;
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < workers; ++t)
      pool.emplace_back([&] {
        for (int k = next++; k < r; k = next++) {
          try { level(k); }
          catch (...) { std::lock_guard<std::mutex> lock(error_mutex); if (!error) error = std::current_exception(); }
        }
      });
    for (auto& thread : pool) thread.join();
    if (error) std::rethrow_exception(error);
  }
  Layer_statistics statistics;
  statistics.normal_constrained_fits = fallbacks;
  return statistics;
}

} // namespace Sweep_mesher_3

#endif
