// SPDX-License-Identifier: GPL-3.0-or-later
// The named-parameter mechanism: the caller's type is kept, a value is read with its default,
// counts and numbers are checked when read, through the real entry points too. Values of the
// wrong type do not compile: test/compile_errors/ checks the message.
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

TEST(Named_parameters, KeepTheCallersTypeAndChain) {
  const auto np = parameters::threads(2).edge_nodes(Edge_nodes::equidistant).cap_smoothing_threshold(0.25f);
  static_assert(std::is_same<decltype(np.value), float>::value, "the last value, as given");
  static_assert(std::is_same<decltype(np.base.value), Edge_nodes>::value, "an enumeration, as given");
  static_assert(std::is_same<decltype(np.base.base.value), int>::value, "an int stays an int");
  EXPECT_EQ(internal::get_parameter<internal_np::threads_t>(np, 0u), 2u);
  EXPECT_EQ(internal::get_parameter<internal_np::edge_nodes_t>(np, Edge_nodes::follow), Edge_nodes::equidistant);
  EXPECT_EQ(internal::get_parameter<internal_np::cap_smoothing_threshold_t>(np, 0.3), 0.25);
  // Parameters not given take the default.
  EXPECT_EQ(internal::get_parameter<internal_np::method_t>(np, Sweep_method::paper), Sweep_method::paper);
  EXPECT_EQ(internal::get_parameter<internal_np::threads_t>(parameters::default_values(), 7u), 7u);
  static_assert(internal::Has_parameter<internal_np::threads_t, std::decay_t<decltype(np)>>::value, "");
  static_assert(!internal::Has_parameter<internal_np::method_t, std::decay_t<decltype(np)>>::value, "");
  static_assert(std::is_same<internal::Parameter_type<internal_np::sparse_linear_solver_t, std::decay_t<decltype(np)>,
                                                      Default_sparse_solver>::type,
                             Default_sparse_solver>::value,
                "the default solver type when none is given");
}

TEST(Named_parameters, RefuseValuesOutOfRangeWhenRead) {
  const auto message = [](auto read) {
    try {
      read();
    } catch (const Sweep_error& e) {
      EXPECT_EQ(e.code(), Error_code::invalid_argument);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { internal::get_parameter<internal_np::threads_t>(parameters::threads(-1), 0u); }),
            "named parameter threads(-1): expected a count from 0 to 4294967295");
  EXPECT_EQ(message([] { internal::get_parameter<internal_np::worst_count_t>(parameters::worst_count(-3), std::size_t(10)); }),
            "named parameter worst_count(-3): expected a count from 0 to 18446744073709551615");
  EXPECT_EQ(message([] { internal::get_parameter<internal_np::hex_smoothing_threshold_t>(
                             parameters::hex_smoothing_threshold(std::nan("")), 0.2); }),
            "named parameter hex_smoothing_threshold: expected a finite number");
  // A count given as a wider type than the function's is read when it fits.
  EXPECT_EQ(internal::get_parameter<internal_np::threads_t>(parameters::threads(3LL), 0u), 3u);
}

namespace {

// The unit square swept straight up by 1 in 2 layers, with its 2 x 2 cap mesh.
struct Unit_box {
  Sweep_volume_3<K> volume;
  Quad_mesh<K> source;
  Unit_box() {
    const std::vector<K::Point_2> loop{{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}};
    const Parameter_domain<double> domain{-1, 2, -1, 2};
    volume.source.surface = Function_surface_3<K>([](double u, double v) { return K::Point_3(u, v, 0); }, domain);
    volume.target.surface = Function_surface_3<K>([](double u, double v) { return K::Point_3(u, v, 1); }, domain);
    volume.source.loops = volume.target.loops = {loop};
    volume.chain_starts = {{0, 2, 4, 6}};
    const std::array<K::Point_2, 4> corner{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    volume.sides.resize(1);
    for (int c = 0; c < 4; ++c) {
      const K::Point_2 a = corner[c], b = corner[(c + 1) % 4];
      volume.sides[0].push_back({Function_surface_3<K>(
                                     [a, b](double s, double t) {
                                       return K::Point_3(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()), t);
                                     },
                                     {0, 1, 0, 1}),
                                 {0, 0.5, 1},
                                 {0, 0.5, 1}});
    }
    volume.levels = Level_distribution::uniform(2);
    source = mesh_cap_structured<K>(volume.source.surface, loop, {0, 2, 4, 6});
  }
};

} // namespace

TEST(Named_parameters, ReachTheEntryPoints) {
  const Unit_box box;
  try {
    sweep<K>(box.volume, box.source, parameters::threads(-1));
    FAIL() << "threads(-1) was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_STREQ(e.what(), "named parameter threads(-1): expected a count from 0 to 4294967295");
  }
  // The traits object and a solver object of the default type are taken.
  const auto result =
      sweep<K>(box.volume, box.source, parameters::geom_traits(K()).sparse_linear_solver(Default_sparse_solver()).threads(1));
  EXPECT_EQ(result.report.hexes, 8u);
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_EQ(result.report.min_scaled_jacobian, 1.0);
  EXPECT_EQ(quality_report<K>(result.mesh, parameters::worst_count(1u)).worst.size(), 1u);
}
