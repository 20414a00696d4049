// SPDX-License-Identifier: GPL-3.0-or-later
// The non-affine cap pairs of doc/non_affine.md (benchmark/non_affine_cases.h): the paper's
// plain map folds on every non-affine pair, and the corrected default leaves no inverted hex on
// any of them, at the table's size and a coarse one (moving_hole, the hardest, also between).
#include "../benchmark/non_affine_cases.h"
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/sweep.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <algorithm>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

// The table's element size (benchmark/study_non_affine.cpp) and a coarse one.
const double table_size = 0.08, coarse_size = 0.15;

struct Outcome {
  std::string name;
  bool affine;
  Sweep_result<K> paper, corrected;
};

std::vector<Outcome> mesh_pairs(double h) {
  std::vector<Outcome> outcomes;
  for (const auto& pair : non_affine::cap_pairs(h)) {
    const auto volume = make_sweep_volume<K>(pair.sweep);
    const auto cap = mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, h);
    outcomes.push_back({pair.name, pair.affine, sweep<K>(volume, cap, parameters::method(Sweep_method::paper)),
                        sweep<K>(volume, cap)});
  }
  return outcomes;
}

// Every pair in the set: at least ten non-affine ones and the affine control.
void expect_the_set(const std::vector<Outcome>& outcomes) {
  const auto non_affine = std::count_if(outcomes.begin(), outcomes.end(), [](const Outcome& o) { return !o.affine; });
  EXPECT_GE(non_affine, 10);
  EXPECT_EQ(outcomes.size() - std::size_t(non_affine), 1u);
}

void expect_plain_map_folds_exactly_the_non_affine_pairs(const std::vector<Outcome>& outcomes) {
  for (const auto& o : outcomes) {
    const auto& r = o.paper.report;
    if (o.affine) {
      EXPECT_EQ(r.inverted, 0u) << o.name;
      EXPECT_EQ(o.paper.statistics.folded_target_quads, 0u) << o.name;
    } else {
      EXPECT_GT(r.inverted, 0u) << o.name << ": the table says the paper's map folds here";
      EXPECT_LT(r.min_scaled_jacobian, 0) << o.name;
      EXPECT_GT(o.paper.statistics.folded_target_quads, 0u) << o.name;
    }
  }
}

void expect_valid(const Outcome& o) {
  const auto& r = o.corrected.report;
  EXPECT_EQ(r.inverted, 0u) << o.name;
  EXPECT_GT(r.min_scaled_jacobian, 0) << o.name;
  EXPECT_EQ(o.corrected.statistics.folded_target_quads, 0u) << o.name;
  EXPECT_EQ(r.hexes, o.paper.report.hexes) << o.name;
}

TEST(NonAffine, CoarsePairsPlainFoldsCorrectedIsValidEverywhere) {
  const auto outcomes = mesh_pairs(coarse_size);
  expect_the_set(outcomes);
  expect_plain_map_folds_exactly_the_non_affine_pairs(outcomes);
  for (const auto& o : outcomes) expect_valid(o);
}

TEST(NonAffine, TablePairsPlainFoldsCorrectedIsValidEverywhere) {
  const auto outcomes = mesh_pairs(table_size);
  expect_the_set(outcomes);
  expect_plain_map_folds_exactly_the_non_affine_pairs(outcomes);
  for (const auto& o : outcomes) expect_valid(o);
}

// The hole moves by 1.2 in a box 2.5 wide: the harmonic extension folds 66 target quads, and
// the cap untangler, against the source quads' shapes, must leave none and a usable mesh.
TEST(NonAffine, MovingHoleIsValidAtEverySize) {
  for (const double h : {table_size, 0.12}) {
    for (const auto& pair : non_affine::cap_pairs(h)) {
      if (pair.name != "moving_hole") continue;
      const auto volume = make_sweep_volume<K>(pair.sweep);
      const auto result = sweep<K>(volume, mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, h));
      EXPECT_GT(result.statistics.folded_target_quads_before, 10u) << h;
      EXPECT_TRUE(result.statistics.smoothed_target_cap) << h;
      EXPECT_EQ(result.statistics.folded_target_quads, 0u) << h;
      EXPECT_EQ(result.report.inverted, 0u) << h;
      EXPECT_GT(result.report.min_scaled_jacobian, 0.15) << h;
    }
  }
}

} // namespace
