// SPDX-License-Identifier: GPL-3.0-or-later
// The one call that runs the sweep of a volume: the target cap mesh (step 2), the linking
// sides (step 3), the inner levels (step 4), the hexahedra, positively oriented in VTK order
// by exact orientation predicates, and their quality report (step 5).
#ifndef SWEEP_MESHER_3_SWEEP_H
#define SWEEP_MESHER_3_SWEEP_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_statistics.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/internal/Volume_sweep.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/smoothing.h>
#include <chrono>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// What sweep() returns: the hex mesh with its boundary groups, the intermediate results of
/// steps 2 and 3, the quality report, the boundary test and what each step did.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
struct Sweep_result {
  /// The hexahedra in VTK order, positively oriented, with per-node levels and per-hex layers,
  /// and the boundary groups: the two caps, then each linking side (Sweep_volume_3's names).
  Hex_mesh<typename Kernel::Point_3> mesh;
  /// The target cap mesh (step 2), with the source mesh's connectivity and `"v:uv"`.
  Quad_mesh<Kernel> target_mesh;
  /// The level loops X_0..X_r (step 3).
  Level_loops<Kernel> level_loops;
  /// The hexes' quality, after smoothing when the hexes were smoothed; empty with
  /// `compute_quality(false)`.
  Quality_report report;
  /// Whether the mesh's boundary intersects itself (the volume overlaps itself); not computed
  /// with `compute_quality(false)`.
  Boundary_check boundary;
  /// What each step did and its time.
  Sweep_statistics statistics;
};

namespace internal {

/// sweep() with its options read: what a compiled library instantiates once per kernel.
template <class Kernel, class SolverTraits>
Sweep_result<Kernel> run_sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                               const Sweep_settings& settings, const Kernel& traits, const SolverTraits& solver);

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Sweeps `source_mesh`, a quad mesh of `volume.source` whose boundary runs through the
/// source loops' nodes (from mesh_cap_unstructured(), mesh_cap_structured() or the user), through
/// `volume`: steps 2 to 5 of the paper, with the corrections of Sweep_method::corrected unless
/// `method(Sweep_method::paper)` is given. Step 2 places the target cap by eq. (14)-(15), step 3
/// meshes the linking sides (Section 3), step 4 the inner levels by eq. (24)-(26), step 5 makes
/// the hexes, positively oriented by exact orientation predicates, and measures them. Lengths are
/// in the volume's units.
///
/// \tparam Kernel a model of `SweepTraits_3` (any CGAL kernel)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{method}
///     \cgalParamDescription{the published method alone, or with our corrections}
///     \cgalParamType{`Sweep_method`}
///     \cgalParamDefault{`Sweep_method::corrected`}
///   \cgalParamNEnd
///   \cgalParamNBegin{cap_projection}
///     \cgalParamDescription{step 2: how the target cap's interior nodes are placed}
///     \cgalParamType{`Cap_projection`}
///     \cgalParamDefault{`Cap_projection::least_squares_uv`}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_nodes}
///     \cgalParamDescription{step 3: the nodes of the linking sides' edges along the sweep}
///     \cgalParamType{`Edge_nodes`}
///     \cgalParamDefault{`Edge_nodes::follow`}
///   \cgalParamNEnd
///   \cgalParamNBegin{layer_fit}
///     \cgalParamDescription{step 4: the levels' least-squares fit}
///     \cgalParamType{`Layer_fit`}
///     \cgalParamDefault{`Layer_fit::centred`; `Layer_fit::knupp` with `Sweep_method::paper`}
///   \cgalParamNEnd
///   \cgalParamNBegin{blend_weight}
///     \cgalParamDescription{step 4: the weight of eq. (26)}
///     \cgalParamType{`Blend_weight`}
///     \cgalParamDefault{`Blend_weight::level_ratio`}
///   \cgalParamNEnd
///   \cgalParamNBegin{threads}
///     \cgalParamDescription{threads for the levels (exact kernels use one)}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`0`: every core}
///   \cgalParamNEnd
///   \cgalParamNBegin{compute_quality}
///     \cgalParamDescription{whether to compute the quality report and the boundary test}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress}
///     \cgalParamDescription{told the name of each step as it starts, and the levels' progress}
///     \cgalParamType{a callable `void(const std::string& step, double fraction)`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{cap_smoothing_threshold}
///     \cgalParamDescription{corrected method: the target cap is smoothed when a quad folds in
///       (u,v) or its scaled Jacobian is below this}
///     \cgalParamType{a number}
///     \cgalParamDefault{`0.3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{hex_smoothing_threshold}
///     \cgalParamDescription{corrected method: the hexes are smoothed, boundary fixed, when one
///       is inverted or its scaled Jacobian is below this}
///     \cgalParamType{a number}
///     \cgalParamDefault{`0.2`}
///   \cgalParamNEnd
///   \cgalParamNBegin{newton_tolerance}
///     \cgalParamDescription{`Cap_projection::closest_point`: the relative step at which the
///       search stops}
///     \cgalParamType{a number > 0}
///     \cgalParamDefault{`1e-12`}
///   \cgalParamNEnd
///   \cgalParamNBegin{newton_max_iterations}
///     \cgalParamDescription{`Cap_projection::closest_point`: the iteration limit}
///     \cgalParamType{an integer >= 1}
///     \cgalParamDefault{`50`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDescription{the sparse solver of the residual correction's harmonic extension}
///     \cgalParamType{a model of `SparseLinearAlgebraWithFactorTraits_d`}
///     \cgalParamDefault{`Default_sparse_solver`, `CGAL::Eigen_solver_traits` over Eigen's
///       `SparseLU` with COLAMD ordering}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits object}
///     \cgalParamType{`Kernel`}
///     \cgalParamDefault{`Kernel()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Sweep_error naming the problem: loops that do not correspond, a source mesh that is
/// not all quads or does not run through the loops, a cap surface that folds, linking sides that
/// do not fit the loops, an edge mesher that cannot advance, a layer whose cross-section turns
/// by 180 degrees or more about the sweep (its straight hex edges would mesh another twist; a
/// Layer_turn_error, whose message gives the turn and the layers that would do), more than 2^32 nodes, a named
/// parameter out of range.
template <class Kernel, class NamedParameters = No_parameters>
Sweep_result<Kernel> sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                           const NamedParameters& np = {})
{
  using Solver = typename internal::Parameter_type<internal_np::sparse_linear_solver_t, NamedParameters,
                                                   Default_sparse_solver>::type;
  if constexpr (!check_sweep_traits_3<Kernel>()) return {};
  else
    return internal::run_sweep<Kernel, Solver>(volume, source_mesh, internal::sweep_settings(np),
                                               internal::get_parameter<internal_np::geom_traits_t>(np, Kernel()),
                                               internal::get_parameter<internal_np::sparse_linear_solver_t>(np, Solver()));
}

namespace internal {

template <class Kernel, class SolverTraits>
Sweep_result<Kernel> run_sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                               const Sweep_settings& settings, const Kernel& traits, const SolverTraits& solver)
{
  Volume_sweep<Kernel, SolverTraits> pipeline(volume, source_mesh, settings, traits, solver);
  Sweep_result<Kernel> result;
  auto& mesh = result.mesh;
  pipeline.project_target_cap();
  pipeline.mesh_linking_sides();
  pipeline.generate_levels(mesh.points);
  const auto start = std::chrono::steady_clock::now();
  pipeline.orient_quads(mesh.points);
  pipeline.make_hexes(mesh);
  auto& stats = pipeline.statistics();
  stats.seconds_hexes = seconds_since(start);
  mesh.boundary_groups = pipeline.boundary_groups();
  std::vector<Hex_face> boundary;
  for (const auto& group : mesh.boundary_groups) boundary.insert(boundary.end(), group.faces.begin(), group.faces.end());

  if (settings.compute_quality) {
    settings.tell("quality");
    const auto quality_start = std::chrono::steady_clock::now();
    result.report = quality_report<Kernel>(mesh, parameters::geom_traits(traits));
    result.boundary = check_boundary(mesh, boundary);
    stats.seconds_quality = seconds_since(quality_start);
  }
  if (settings.corrected()) {
    // Untangle and smooth the hexes, boundary fixed, when one is inverted or poor. Without a
    // report, a scan for one below the (positive) threshold finds the inverted ones too.
    const auto smoothing_start = std::chrono::steady_clock::now();
    bool needed = false;
    if (settings.compute_quality) {
      needed = result.report.inverted > 0 || result.report.min_scaled_jacobian < settings.hex_smoothing_threshold;
    } else {
      for (const auto& h : mesh.hexes) {
        std::array<typename Kernel::Point_3, 8> p;
        for (int i = 0; i < 8; ++i) p[std::size_t(i)] = mesh.points[h[std::size_t(i)]];
        if (Sweep_mesher_3::hex_scaled_jacobian(p) < settings.hex_smoothing_threshold) { needed = true; break; }
      }
    }
    if (needed) {
      settings.tell("hex smoothing");
      std::vector<bool> fixed(mesh.points.size(), false);
      for (const Hex_face& f : boundary)
        for (int i : outward_hex_faces[f.face]) fixed[mesh.hexes[f.hex][std::size_t(i)]] = true;
      const Quality_report before =
          settings.compute_quality ? result.report : quality_report<Kernel>(mesh, parameters::geom_traits(traits));
      auto smoothing = smooth_hex_mesh<Kernel>(mesh, fixed, before, parameters::geom_traits(traits));
      stats.smoothed_hexes = true;
      stats.inverted_before_smoothing = before.inverted;
      stats.min_scaled_jacobian_before_smoothing = before.min_scaled_jacobian;
      stats.smoothing_kept_iterate = smoothing.kept_iterate;
      // The boundary nodes stay, so the boundary test's result stands.
      if (settings.compute_quality) result.report = std::move(smoothing.after);
    }
    stats.seconds_hex_smoothing = seconds_since(smoothing_start);
  }
  if (settings.compute_quality) {
    const auto quality_start = std::chrono::steady_clock::now();
    pipeline.measure_linking_sides();
    pipeline.measure_cap_deviation();
    stats.seconds_quality += seconds_since(quality_start);
    result.report.seconds = stats.seconds_meshing();
  }
  result.target_mesh = pipeline.target_mesh();
  result.level_loops = std::move(pipeline.level_loops());
  result.statistics = stats;
  return result;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
