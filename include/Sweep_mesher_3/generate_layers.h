// SPDX-License-Identifier: GPL-3.0-or-later
// Step 4 of the sweep, Section 4: the inner levels of nodes. For level k, the least-squares
// affine maps from level 0 and from level r onto the loops X_k, eq. (24) and (25), blended by
// eq. (26); boundary nodes are the loop nodes X_k themselves. Levels are independent, so they
// are computed in parallel when the kernel allows it, with results identical to a serial run.
// The pipeline (internal/Volume_sweep.h) runs this step; these are its parts.
#ifndef SWEEP_MESHER_3_GENERATE_LAYERS_H
#define SWEEP_MESHER_3_GENERATE_LAYERS_H

#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

/// The two maps of level k, eq. (24) and (25), and the weight w of eq. (26).
template <class Kernel>
struct Level_maps {
  Affine_map_3<Kernel> from_source, from_target;
  typename Kernel::FT w;
  std::size_t normal_constrained_fits = 0;  // of the two maps, those that fell back

  /// Eq. (26): (1 - w) phi_k^0(p) + w phi_k^r(psi~0(p)), `source_node` p on level 0 and
  /// `target_node` psi~0(p) on level r.
  typename Kernel::Point_3 blend(const typename Kernel::Point_3& source_node,
                                 const typename Kernel::Point_3& target_node) const {
    using FT = typename Kernel::FT;
    const auto a = from_source(source_node);
    const auto b = from_target(target_node);
    const FT w0 = FT(1) - w;
    return typename Kernel::Point_3(w0 * a.x() + w * b.x(), w0 * a.y() + w * b.y(), w0 * a.z() + w * b.z());
  }
};

/// The maps of level k of `loops` (0 < k < r), fitted once.
template <class Kernel>
Level_maps<Kernel> fit_level_maps(const Level_loops<Kernel>& loops, int k, Layer_fit fit, Blend_weight weight) {
  using FT = typename Kernel::FT;
  const int r = int(loops.points.size()) - 1;
  auto from_source = fit_affine_map_3<Kernel>(loops.points[0], loops.points[k], loops.loop_sizes, fit);
  auto from_target = fit_affine_map_3<Kernel>(loops.points[r], loops.points[k], loops.loop_sizes, fit);
  const FT w = weight == Blend_weight::level_ratio ? FT(k) / FT(r) : FT(loops.arc_length_fraction[k]);
  return {from_source.map, from_target.map, w,
          std::size_t(from_source.used_normal_constrained_fit) + std::size_t(from_target.used_normal_constrained_fit)};
}

/// Runs `level(k)` for k in [first, last) on `threads` threads (0: every core), or on one
/// thread for exact numbers (lazy exact numbers share reference-counted DAGs) and fewer than
/// 20000 nodes in all (n a level). The first exception a level throws is rethrown.
template <class F>
void for_each_level(int first, int last, std::size_t n, unsigned threads, bool exact, const F& level) {
  const int count = std::max(last - first, 0);
  unsigned workers = exact ? 1u : (threads == 0 ? std::thread::hardware_concurrency() : threads);
  workers = std::max(1u, std::min<unsigned>(workers, unsigned(std::max(count, 1))));
  if (workers == 1 || std::size_t(count) * n < 20000) {
    for (int k = first; k < last; ++k) level(k);
    return;
  }
  std::atomic<int> next{first};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < workers; ++t)
    pool.emplace_back([&] {
      for (int k = next++; k < last; k = next++) {
        try {
          level(k);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
