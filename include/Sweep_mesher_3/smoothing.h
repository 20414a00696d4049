// SPDX-License-Identifier: GPL-3.0-or-later
// Untangling and smoothing of the target cap mesh in (u,v) under the surface's first
// fundamental form, and of a hex mesh in 3D: the regularized energy of Garanzha et al. 2021
// with eps decreasing until no element folds, then the barrier energy, one node at a time.
#ifndef SWEEP_MESHER_3_SMOOTHING_H
#define SWEEP_MESHER_3_SMOOTHING_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/internal/quad_smoothing.h>
#include <Sweep_mesher_3/internal/smoothing_energy.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/internal/folded_quads.h>
#include <CGAL/number_utils.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Steps
/// What smooth_cap_mesh() did.
struct Cap_smoothing_result {
  /** @{ */
  /// Quads folded in (u,v) before and after, by count_folded_quads_uv()'s rule.
  std::size_t folded_before = 0, folded_after = 0;
  /** @} */
  /// The worst quad's scaled Jacobian in 3D before.
  double min_scaled_jacobian_before = std::numeric_limits<double>::quiet_NaN();
  /// The worst quad's scaled Jacobian in 3D after.
  double min_scaled_jacobian_after = std::numeric_limits<double>::quiet_NaN();
  /** @{ */
  /// The sweeps of untangling and of smoothing that ran.
  int untangle_sweeps = 0, smoothing_sweeps = 0;
  /** @} */
  std::size_t moved_nodes = 0;  ///< the vertices whose (u,v) changed
};

/// \ingroup PkgSweepMesher3Steps
/// What smooth_hex_mesh() did: `after` is the quality report of the mesh it leaves, the best
/// iterate by the gate's measure, never worse than the start (the caller gave the report before).
struct Hex_smoothing_result {
  Quality_report after;  ///< quality_report() of the smoothed mesh, with the caller's named parameters
  /** @{ */
  /// The sweeps of untangling and of smoothing that ran.
  int untangle_sweeps = 0, smoothing_sweeps = 0;
  /** @} */
  std::size_t moved_nodes = 0;  ///< the nodes that moved
  /// Which iterate was kept, the best by the quality gate's measure (the higher minimum scaled
  /// Jacobian, then the fewer hexes below 0.2): 0 the start (smoothing would have made the mesh
  /// worse, nothing moved), 1 the untangled mesh, 2 the smoothed mesh.
  int kept_iterate = 2;
};

namespace internal {

struct Smoothing_options {
  bool untangle = true;          // first remove folds with the regularized energy
  int max_untangle_sweeps = 300;
  int iterations = 30;           // Gauss-Seidel sweeps of the barrier energy (0: untangle only)
  // Weight of the volume term against the shape term: larger keeps element sizes closer to
  // the references (the initial mesh's own element sizes), which is what keeps a grading.
  double size_weight = 0.1;
  // A smoothing step may lower the worst quality (scaled Jacobian) around a node only down to
  // min(its old value, max(quality_guard, the mesh's worst at the start)): the worst element
  // never gets worse, and good elements may give up some quality down to quality_guard.
  double quality_guard = 0.5;
  double tolerance = 1e-3;      // a node rests once it moves less than this times its edges
  // Smoothing moves the nodes within region_rings element rings of the elements whose scaled
  // Jacobian is below region_quality (above 1: every free node); untangling, those within
  // region_rings rings of the inverted elements.
  double region_quality = 0.5;
  int region_rings = 2;
  bool use_surface_metric = true;  // caps: measure in the first fundamental form, not in (u,v)
  // Caps, once nothing folds and while the worst quad's scaled Jacobian is below target_quality:
  // smoothing passes against the present sizes, then sweeps of a pattern search that raises the
  // worst quality around each poor node.
  int refinement_passes = 0;
  int max_min_sweeps = 0;
  double target_quality = 0.3;
};

// The cap's defaults: untangling and smoothing reach every free node, smoothing to convergence
// (a cap has few nodes, and a large misfit needs nodes far from the folds to make room).
inline Smoothing_options cap_smoothing_defaults() {
  Smoothing_options o;
  o.region_quality = 2;
  o.region_rings = std::numeric_limits<int>::max();
  o.iterations = 100;
  o.refinement_passes = 3;
  o.max_min_sweeps = 20;
  return o;
}

// The options `np` gives, over `defaults`.
template <class NamedParameters>
Smoothing_options smoothing_options(const NamedParameters& np, Smoothing_options o) {
  o.untangle = get_parameter<internal_np::untangle_t>(np, o.untangle);
  o.max_untangle_sweeps = get_parameter<internal_np::max_untangle_sweeps_t>(np, o.max_untangle_sweeps);
  o.iterations = get_parameter<internal_np::number_of_iterations_t>(np, o.iterations);
  o.size_weight = get_parameter<internal_np::size_weight_t>(np, o.size_weight);
  o.quality_guard = get_parameter<internal_np::quality_guard_t>(np, o.quality_guard);
  o.tolerance = get_parameter<internal_np::tolerance_t>(np, o.tolerance);
  o.region_quality = get_parameter<internal_np::region_quality_t>(np, o.region_quality);
  o.region_rings = get_parameter<internal_np::region_rings_t>(np, o.region_rings);
  o.use_surface_metric = get_parameter<internal_np::use_surface_metric_t>(np, o.use_surface_metric);
  o.refinement_passes = get_parameter<internal_np::refinement_passes_t>(np, o.refinement_passes);
  o.max_min_sweeps = get_parameter<internal_np::max_min_sweeps_t>(np, o.max_min_sweeps);
  o.target_quality = get_parameter<internal_np::target_quality_t>(np, o.target_quality);
  return o;
}


// Sweeps of relax_node over the nodes with movable[v]: a node is visited while it or a node
// it shares an element with moved by more than tolerance times its length scale in the
// previous sweep. `before_sweep(sweep)` may update the problem (metric, eps, movable) and
// returns false to stop.
template <int d, class Before_sweep>
int relax_sweeps(Smoothing_problem<d>& problem, const std::vector<double>& scale, const std::vector<char>& movable,
                 const Energy_parameters& parameters, double guard, int max_sweeps,
                 double tolerance, Before_sweep before_sweep, bool every_node_each_sweep)
{
  const std::size_t n = problem.x.size();
  std::vector<char> active(movable), next(n);
  Relax_workspace<d> work;
  int sweep = 0;
  for (; sweep < max_sweeps; ++sweep) {
    if (!before_sweep(sweep)) break;
    if (every_node_each_sweep) active = movable;
    std::fill(next.begin(), next.end(), 0);
    bool any = false;
    for (std::uint32_t v = 0; v < n; ++v) {
      if (!active[v] || !movable[v]) continue;
      const double step = relax_node<d>(problem, v, parameters, guard, work);
      if (!(step > tolerance * scale[v])) continue;
      any = true;
      for (std::size_t s = problem.node_begin[v]; s < problem.node_begin[v + 1]; ++s) {
        const auto e = problem.entry_element[problem.node_entry[s]];
        for (std::size_t k = problem.element_begin[e]; k < problem.element_begin[e + 1]; ++k)
          next[problem.entry_node[k]] = 1;
      }
    }
    active.swap(next);
    if (!any) { ++sweep; break; }
  }
  return sweep;
}

// Adds to `region` the free nodes within `rings` element rings of the elements whose Jacobian
// `seed` selects (ring 0: the elements' own nodes).
template <int d, class Seed>
void grow_region(const Smoothing_problem<d>& problem, Seed seed, int rings, std::vector<char>& region) {
  const std::size_t n = problem.x.size();
  std::vector<char> reached(n, 0);
  std::vector<std::uint32_t> frontier, next;
  for (std::size_t e = 0; e < problem.elements(); ++e) {
    if (!seed(problem.jacobian(e))) continue;
    for (std::size_t k = problem.element_begin[e]; k < problem.element_begin[e + 1]; ++k)
      if (!reached[problem.entry_node[k]]) {
        reached[problem.entry_node[k]] = 1;
        frontier.push_back(problem.entry_node[k]);
      }
  }
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    next.clear();
    for (auto v : frontier)
      for (std::size_t s = problem.node_begin[v]; s < problem.node_begin[v + 1]; ++s) {
        const auto e = problem.entry_element[problem.node_entry[s]];
        for (std::size_t k = problem.element_begin[e]; k < problem.element_begin[e + 1]; ++k)
          if (!reached[problem.entry_node[k]]) {
            reached[problem.entry_node[k]] = 1;
            next.push_back(problem.entry_node[k]);
          }
      }
    frontier.swap(next);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (reached[v] && problem.is_free[v]) region[v] = 1;
}

// Untangling with eps decreasing by Garanzha et al.'s rule, until the smallest determinant is
// positive, over the nodes near inverted elements (the region grows with them). `update()`
// refreshes what depends on the positions. Unless every element ends positive, the positions
// end as the first iterate with the fewest inverted elements: never worse than the start.
// Returns the sweeps run.
template <int d, class Update>
int untangle(Smoothing_problem<d>& problem, const std::vector<double>& scale,
             const Smoothing_options& options, Update update)
{
  Energy_parameters p;
  p.size_weight = options.size_weight;
  update();
  double min_det = problem.min_determinant();
  if (min_det > barrier_floor) return 0;
  const auto inverted = [](const Smoothing_matrix<d>& M) { return !(determinant<d>(M) > barrier_floor); };
  std::vector<char> region(problem.x.size(), 0);
  grow_region<d>(problem, inverted, options.region_rings, region);
  std::vector<Smoothing_vector<d>> best_x = problem.x;
  std::size_t best_inverted = problem.inverted_elements();
  // A start where every element is well inside the regularized zone.
  p.eps = std::max(1e-3, 2 * std::sqrt(0.1 * (0.1 - std::min(min_det, 0.0))));
  double E_prev = problem.energy(p);
  const auto before = [&](int sweep) {
    if (sweep == 0) return true;
    update();
    min_det = problem.min_determinant();
    if (min_det > barrier_floor) return false;
    const std::size_t now_inverted = problem.inverted_elements();
    if (now_inverted < best_inverted) {
      best_x = problem.x;
      best_inverted = now_inverted;
    }
    grow_region<d>(problem, inverted, options.region_rings, region);
    const double E = problem.energy(p);
    p.eps = next_eps(p.eps, E_prev, E, min_det);
    E_prev = problem.energy(p);
    return true;
  };
  const int sweeps = relax_sweeps<d>(problem, scale, region, p, -1, options.max_untangle_sweeps, 0.0, before, true);
  update();
  if (!(problem.min_determinant() > barrier_floor) && problem.inverted_elements() >= best_inverted) {
    problem.x = best_x;
    update();
  }
  return sweeps;
}

// The barrier energy over the nodes near elements of quality below options.region_quality;
// no element ends below min(its quality, max(quality_guard, the worst quality at the start)).
template <int d, class Update>
int smooth_barrier(Smoothing_problem<d>& problem, const std::vector<double>& scale,
                   const Smoothing_options& options, Update update)
{
  Energy_parameters p;
  p.size_weight = options.size_weight;
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < problem.elements(); ++e) worst = std::min(worst, element_quality<d>(problem.jacobian(e)));
  std::vector<char> region(problem.x.size(), 0);
  const double threshold = options.region_quality;
  grow_region<d>(problem, [threshold](const Smoothing_matrix<d>& M) { return element_quality<d>(M) < threshold; },
                 options.region_rings, region);
  const auto before = [&](int sweep) {
    if (sweep > 0) update();
    return true;
  };
  const int sweeps = relax_sweeps<d>(problem, scale, region, p, std::max(options.quality_guard, worst),
                                     options.iterations, options.tolerance, before, false);
  update();
  return sweeps;
}

inline void check_smoothing_options(const Smoothing_options& o) {
  if (o.max_untangle_sweeps < 0 || o.iterations < 0 || o.region_rings < 0 || o.refinement_passes < 0 ||
      o.max_min_sweeps < 0)
    throw Sweep_error(Error_code::invalid_argument, "smoothing: negative number of sweeps");
  if (!(o.size_weight >= 0) || !std::isfinite(o.size_weight))
    throw Sweep_error(Error_code::invalid_argument, "smoothing: size_weight must be finite and >= 0");
  if (!(o.tolerance >= 0) || !(o.quality_guard <= 1))
    throw Sweep_error(Error_code::invalid_argument, "smoothing: tolerance must be >= 0 and quality_guard <= 1");
}

// Which of the three axes of the hex (0: P0P1, 1: P0P3, 2: P0P4) the edge i-j runs along.
inline int hex_edge_axis(int i, int j) {
  if (i % 4 == j % 4) return 2;
  const int a = std::min(i % 4, j % 4), b = std::max(i % 4, j % 4);
  return (a == 0 && b == 1) || (a == 2 && b == 3) ? 0 : 1;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Steps
/// Per point of `mesh`: whether it lies on the boundary, on a face that belongs to one hex only
/// (boundary_faces()): the `fixed` nodes smooth_hex_mesh() typically keeps.
/// \throws Sweep_error (`Error_code::invalid_mesh`) on a hex that refers to a missing node.
template <class Point_3>
std::vector<bool> boundary_nodes(const Hex_mesh<Point_3>& mesh) {
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) internal::check_hex_nodes(mesh, h);
  std::vector<bool> on_boundary(mesh.points.size(), false);
  for (const Hex_face& f : boundary_faces(mesh))
    for (int i : outward_hex_faces[f.face]) on_boundary[mesh.hexes[f.hex][i]] = true;
  return on_boundary;
}

/// \ingroup PkgSweepMesher3Steps
/// Per vertex index of `mesh` (removed vertices included): whether the vertex is on the mesh's
/// border; the `fixed` vertices smooth_cap_mesh() typically keeps.
template <class Kernel>
std::vector<bool> border_vertices(const Quad_mesh<Kernel>& mesh) {
  std::vector<bool> border(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), false);
  for (auto v : mesh.vertices()) border[std::size_t(v)] = mesh.is_border(v);
  return border;
}

/// \ingroup PkgSweepMesher3Steps
/// Untangles, then smooths, the quad mesh `mesh` of `surface` by moving its free vertices in
/// (u,v) ("v:uv"), each then lifted by `surface`: nodes never leave the surface. `fixed[i]` is
/// true for the vertex of index i that must stay (the boundary, typically: border_vertices()).
/// The energy is the regularized one of Garanzha et al. 2021 with eps decreasing until no quad
/// folds, then the barrier energy, one node at a time (Gauss-Seidel). Distortion is measured in
/// the surface's first fundamental form at each quad's centre, against references: by default
/// each quad's initial size along its two directions; with `reference_uv`, each corner's shape
/// there, which a folded start cannot spoil. Then, while the worst quad is below
/// `target_quality`, refinement passes and a pattern search on the worst quads. The result never
/// has more folded quads than the start. Only moved vertices are rewritten (as FT(double)).
/// sweep() runs it on a folded or poor target cap with the corrected method, with
/// `reference_uv` the source cap's (u,v) under psi0, eq. (14).
///
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam Surface a model of `ParametricSurface_3`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{untangle}
///     \cgalParamDescription{whether to remove folds first with the regularized energy}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_untangle_sweeps}
///     \cgalParamDescription{the most sweeps of untangling}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`300`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the most Gauss-Seidel sweeps of the barrier energy (0: untangle only)}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`100`}
///   \cgalParamNEnd
///   \cgalParamNBegin{size_weight}
///     \cgalParamDescription{the weight of the area term against the shape term: larger keeps
///       the quads' sizes closer to the references}
///     \cgalParamType{a finite number >= 0}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_guard}
///     \cgalParamDescription{a step may lower the worst scaled Jacobian around a node only down
///       to min(its old value, max(quality_guard, the mesh's worst at the start))}
///     \cgalParamType{a number <= 1}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{a node rests once it moves less than this times its quads' (u,v)
///       size}
///     \cgalParamType{a number >= 0}
///     \cgalParamDefault{`1e-3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_quality}
///     \cgalParamDescription{smoothing moves the nodes within `region_rings` rings of the quads
///       whose scaled Jacobian is below this (above 1: every free node)}
///     \cgalParamType{a number}
///     \cgalParamDefault{`2`: every free node}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_rings}
///     \cgalParamDescription{how many element rings around the poor (smoothing) or folded
///       (untangling) quads move}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`std::numeric_limits<int>::max()`: every ring}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_surface_metric}
///     \cgalParamDescription{measure in the surface's first fundamental form, not in (u,v)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_passes}
///     \cgalParamDescription{once nothing folds and while the worst quad is below
///       `target_quality`: smoothing passes against the present sizes, each kept only if the
///       worst quad improves}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_min_sweeps}
///     \cgalParamDescription{then sweeps of a pattern search that raises the worst quality
///       around each poor node}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`20`}
///   \cgalParamNEnd
///   \cgalParamNBegin{target_quality}
///     \cgalParamDescription{the worst quad's scaled Jacobian the refinement aims at}
///     \cgalParamType{a number}
///     \cgalParamDefault{`0.3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{reference_uv}
///     \cgalParamDescription{per vertex index, the (u,v) of a valid mesh with the same quads
///       (such as the source cap mapped by the loops' affine map), whose corner shapes are the
///       references; a mirrored reference has the same shapes}
///     \cgalParamType{`std::vector<Kernel::Point_2>`, at least one past the largest vertex index}
///     \cgalParamDefault{empty: each quad's initial sizes}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Sweep_error on options out of range, a mesh that is not all quads or has no "v:uv",
/// a `fixed` or `reference_uv` too short, a non-finite (u,v), a mesh that encloses no area in
/// (u,v), a quad collapsed to a point, or a reference that folds.
template <class Kernel, class Surface, class NamedParameters = No_parameters>
Cap_smoothing_result smooth_cap_mesh(Quad_mesh<Kernel>& mesh, const Surface& surface,
                                     const std::vector<bool>& fixed, const NamedParameters& np = {})
{
  check_sweep_traits_3<Kernel>();
  const internal::Smoothing_options options = internal::smoothing_options(np, internal::cap_smoothing_defaults());
  const std::vector<typename Kernel::Point_2> reference_uv =
      internal::get_parameter<internal_np::reference_uv_t>(np, std::vector<typename Kernel::Point_2>());
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  using Vec = internal::Smoothing_vector<2>;
  internal::check_smoothing_options(options);
  check_all_quads<Kernel>(mesh, "the cap mesh to smooth");
  auto uv = uv_map<Kernel>(static_cast<const Quad_mesh<Kernel>&>(mesh));
  std::size_t max_index = 0;
  for (Vertex v : mesh.vertices()) max_index = std::max(max_index, std::size_t(v));
  if (fixed.size() <= max_index)
    throw Sweep_error(Error_code::invalid_argument,
                      "smooth_cap_mesh: `fixed` has " + std::to_string(fixed.size()) +
                          " entries, vertex index " + std::to_string(max_index) + " needs more");

  // Compact numbering, quads in (u,v) orientation order.
  std::vector<Vertex> vertex_of;
  std::vector<std::uint32_t> index(max_index + 1, 0);
  internal::Smoothing_problem<2> problem;
  for (Vertex v : mesh.vertices()) {
    index[std::size_t(v)] = std::uint32_t(vertex_of.size());
    vertex_of.push_back(v);
    const Vec p{CGAL::to_double(uv[v].x()), CGAL::to_double(uv[v].y())};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw Sweep_error(Error_code::invalid_mesh, "smooth_cap_mesh: vertex " + std::to_string(std::size_t(v)) +
                                                      " has a non-finite (u,v)");
    problem.x.push_back(p);
    problem.is_free.push_back(!fixed[std::size_t(v)]);
  }
  const std::vector<Vec> initial = problem.x;
  std::vector<std::array<std::uint32_t, 4>> quads;
  double total_area = 0;
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 4> q;
    int i = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) q[i++] = index[std::size_t(v)];
    for (int k = 0; k < 4; ++k) {
      const Vec& a = problem.x[q[k]];
      const Vec& b = problem.x[q[(k + 1) % 4]];
      total_area += a[0] * b[1] - a[1] * b[0];
    }
    quads.push_back(q);
  }
  if (!(std::abs(total_area) > 0))
    throw Sweep_error(Error_code::invalid_mesh, "smooth_cap_mesh: the mesh encloses no area in (u,v)");
  if (total_area < 0)
    for (auto& q : quads) std::swap(q[1], q[3]);
  std::vector<Vec> reference;
  if (!reference_uv.empty()) {
    if (reference_uv.size() <= max_index)
      throw Sweep_error(Error_code::invalid_argument,
                        "smooth_cap_mesh: `reference_uv` has " + std::to_string(reference_uv.size()) +
                            " entries, vertex index " + std::to_string(max_index) + " needs more");
    for (Vertex v : vertex_of) reference.push_back({CGAL::to_double(reference_uv[std::size_t(v)].x()),
                                                    CGAL::to_double(reference_uv[std::size_t(v)].y())});
    double reference_area = 0;
    for (const auto& q : quads)
      for (int k = 0; k < 4; ++k) {
        const Vec& a = reference[q[k]];
        const Vec& b = reference[q[(k + 1) % 4]];
        reference_area += a[0] * b[1] - a[1] * b[0];
      }
    // A mirrored reference has the same shapes.
    if (reference_area < 0)
      for (Vec& r : reference) r[1] = -r[1];
  }

  // The quads turn left once reoriented above.
  const auto folded_quads = [&] {
    std::size_t folded = 0;
    for (const auto& q : quads)
      folded += internal::is_folded_quad(std::array<Vec, 4>{problem.x[q[0]], problem.x[q[1]], problem.x[q[2]], problem.x[q[3]]},
                                         CGAL::LEFT_TURN, internal::Double_orientation_2()) ? 1 : 0;
    return folded;
  };
  const auto min_quad_sj = [&] {
    double m = std::numeric_limits<double>::infinity();
    for (auto f : mesh.faces()) {
      std::array<Point_3, 4> p;
      int i = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[i++] = mesh.point(v);
      m = std::min(m, quad_quality(p).scaled_jacobian);
    }
    return m;
  };
  Cap_smoothing_result result;
  result.folded_before = folded_quads();
  result.min_scaled_jacobian_before = min_quad_sj();

  // The metric factor at the quad centres: P with P^T P the first fundamental form.
  const auto& domain = surface.domain();
  const double u_min = CGAL::to_double(domain.u_min), u_max = CGAL::to_double(domain.u_max);
  const double v_min = CGAL::to_double(domain.v_min), v_max = CGAL::to_double(domain.v_max);
  std::vector<internal::Smoothing_matrix<2>> quad_P(quads.size(), {{{1, 0}, {0, 1}}});
  const auto update_metric = [&] {
    if (!options.use_surface_metric) return;
    for (std::size_t f = 0; f < quads.size(); ++f) {
      double cu = 0, cv = 0;
      for (auto v : quads[f]) { cu += problem.x[v][0] / 4; cv += problem.x[v][1] / 4; }
      cu = std::clamp(cu, u_min, u_max);
      cv = std::clamp(cv, v_min, v_max);
      const auto su = surface.du(FT(cu), FT(cv));
      const auto sv = surface.dv(FT(cu), FT(cv));
      const double a[3] = {CGAL::to_double(su.x()), CGAL::to_double(su.y()), CGAL::to_double(su.z())};
      const double b[3] = {CGAL::to_double(sv.x()), CGAL::to_double(sv.y()), CGAL::to_double(sv.z())};
      const double E = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
      const double F = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      const double G = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
      const double rest = G - F * F / E;
      // A singular point (a pole) keeps the factor of the last regular evaluation.
      if (!(E > 0) || !(rest > 1e-12 * G) || !std::isfinite(rest)) continue;
      const double e = std::sqrt(E);
      quad_P[f] = {{{e, F / e}, {0, std::sqrt(rest)}}};
    }
    for (std::size_t f = 0; f < quads.size(); ++f)
      for (int k = 0; k < 4; ++k) problem.P[4 * f + k] = quad_P[f];
  };

  // The elements of the energy: per quad corner, against the corner of `reference` or, without
  // one, a rectangle of the quad's present mid-edge lengths in the metric.
  std::vector<double> scale;
  const auto build = [&](const std::vector<Vec>* reference) {
    problem.element_begin.assign(1, 0);
    problem.entry_node.clear();
    problem.entry_h.clear();
    if (options.use_surface_metric) problem.P.resize(4 * quads.size());
    update_metric();
    scale.assign(problem.x.size(), std::numeric_limits<double>::infinity());
    for (std::size_t f = 0; f < quads.size(); ++f) {
      const auto& q = quads[f];
      const auto& P = quad_P[f];
      const auto length = [&](const Vec& w) {
        const double y0 = P[0][0] * w[0] + P[0][1] * w[1], y1 = P[1][1] * w[1];
        return std::sqrt(y0 * y0 + y1 * y1);
      };
      const auto mid_edge = [&](int a, int b, int c, int e) {
        const Vec &pa = problem.x[q[a]], &pb = problem.x[q[b]], &pc = problem.x[q[c]], &pe = problem.x[q[e]];
        return length({(pb[0] - pa[0] + pc[0] - pe[0]) / 2, (pb[1] - pa[1] + pc[1] - pe[1]) / 2});
      };
      if (reference) {
        for (int k = 0; k < 4; ++k) {
          // Corner k: M = P J S^-1, J = [x_{k+1} - x_k, x_{k-1} - x_k], S = P0 R with R the same
          // corner of the reference and P0 the metric factor at the start: h_j = S^-T e_j.
          const Vec &c = (*reference)[q[k]], &a = (*reference)[q[(k + 1) % 4]], &b = (*reference)[q[(k + 3) % 4]];
          const double R[2][2] = {{a[0] - c[0], b[0] - c[0]}, {a[1] - c[1], b[1] - c[1]}};
          double S[2][2];  // P0 R
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) S[i][j] = P[i][0] * R[0][j] + P[i][1] * R[1][j];
          const double det = S[0][0] * S[1][1] - S[0][1] * S[1][0];
          const double size = std::hypot(R[0][0], R[1][0]) * std::hypot(R[0][1], R[1][1]);
          if (!(det > 1e-12 * size * std::abs(P[0][0] * P[1][1])) || !std::isfinite(det))
            throw Sweep_error(Error_code::invalid_argument, "smooth_cap_mesh: the reference folds or collapses at quad " +
                                                                std::to_string(f) + ", corner " + std::to_string(k));
          // h_{k+1}, h_{k-1}: the rows of S^-1.
          const Vec h1{S[1][1] / det, -S[0][1] / det}, h2{-S[1][0] / det, S[0][0] / det};
          problem.add_entry(q[k], {-h1[0] - h2[0], -h1[1] - h2[1]});
          problem.add_entry(q[(k + 1) % 4], h1);
          problem.add_entry(q[(k + 3) % 4], h2);
          problem.close_element();
        }
      } else {
        double ell[2] = {mid_edge(0, 1, 2, 3), mid_edge(0, 3, 2, 1)};
        const double larger = std::max(ell[0], ell[1]);
        if (!(larger > 0) || !std::isfinite(larger))
          throw Sweep_error(Error_code::invalid_mesh, "smooth_cap_mesh: a quad has collapsed to a point");
        for (double& l : ell) l = std::max(l, 1e-3 * larger);
        for (int k = 0; k < 4; ++k) {
          // Corner k: J = [x_{k+1} - x_k, x_{k-1} - x_k]; edge k,k+1 runs along direction k % 2.
          const double la = ell[k % 2], lb = ell[(k + 1) % 2];
          problem.add_entry(q[k], {-1 / la, -1 / lb});
          problem.add_entry(q[(k + 1) % 4], {1 / la, 0});
          problem.add_entry(q[(k + 3) % 4], {0, 1 / lb});
          problem.close_element();
        }
      }
      // The tolerance compares (u,v) steps with the quad's (u,v) size.
      const Vec d1{problem.x[q[1]][0] - problem.x[q[0]][0] + problem.x[q[2]][0] - problem.x[q[3]][0],
                   problem.x[q[1]][1] - problem.x[q[0]][1] + problem.x[q[2]][1] - problem.x[q[3]][1]};
      const Vec d2{problem.x[q[3]][0] - problem.x[q[0]][0] + problem.x[q[2]][0] - problem.x[q[1]][0],
                   problem.x[q[3]][1] - problem.x[q[0]][1] + problem.x[q[2]][1] - problem.x[q[1]][1]};
      const double size = std::min(std::hypot(d1[0], d1[1]), std::hypot(d2[0], d2[1])) / 2;
      for (auto v : q) scale[v] = std::min(scale[v], size);
    }
    problem.index_nodes();
  };

  const auto relax = [&](const std::vector<Vec>* reference, bool untangle) {
    build(reference);
    if (untangle && options.untangle)
      result.untangle_sweeps += internal::untangle<2>(problem, scale, options, update_metric);
    if (options.iterations > 0)
      result.smoothing_sweeps += internal::smooth_barrier<2>(problem, scale, options, update_metric);
  };
  relax(reference.empty() ? nullptr : &reference, true);
  if (folded_quads() > result.folded_before) problem.x = initial;

  // Still poor: the energy matches the references on average, so a sliver may stay where the
  // references cannot all be met. Passes against the present sizes let quads keep the stretch
  // they were given and straighten their corners; each is kept only if the worst quad improves.
  // Then the worst quads themselves, by pattern search.
  const auto worst_quad = [&] {
    std::vector<Point_3> lifted(problem.x.size());
    for (std::size_t i = 0; i < lifted.size(); ++i) lifted[i] = surface(FT(problem.x[i][0]), FT(problem.x[i][1]));
    double m = std::numeric_limits<double>::infinity();
    for (const auto& q : quads)
      m = std::min(m, quad_quality(std::array<Point_3, 4>{lifted[q[0]], lifted[q[1]], lifted[q[2]], lifted[q[3]]}).scaled_jacobian);
    return m;
  };
  // Edges may shorten to half the shortest one after the untangling, no further: the scaled
  // Jacobian does not see an edge collapse.
  const auto shortest_edge = [&] {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& q : quads)
      for (int k = 0; k < 4; ++k) {
        const Point_3 a = surface(FT(problem.x[q[k]][0]), FT(problem.x[q[k]][1]));
        const Point_3 b = surface(FT(problem.x[q[(k + 1) % 4]][0]), FT(problem.x[q[(k + 1) % 4]][1]));
        m = std::min(m, std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))));
      }
    return m;
  };
  if (folded_quads() == 0 && (options.refinement_passes > 0 || options.max_min_sweeps > 0)) {
    double worst = worst_quad();
    const double min_edge = worst < options.target_quality ? shortest_edge() / 2 : 0;
    for (int pass = 0; pass < options.refinement_passes && worst < options.target_quality; ++pass) {
      const std::vector<Vec> kept = problem.x;
      relax(nullptr, false);
      const double now = worst_quad();
      if (!(now > worst) || shortest_edge() < min_edge) {
        problem.x = kept;
        break;
      }
      worst = now;
    }
    if (options.max_min_sweeps > 0 && worst < options.target_quality) {
      internal::Quad_cap_work_mesh work;
      const auto lift = [&](double u, double v) {
        const Point_3 p = surface(FT(u), FT(v));
        return internal::Xyz_3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      };
      for (std::size_t i = 0; i < problem.x.size(); ++i) {
        work.uv.push_back(problem.x[i]);
        work.xyz.push_back(lift(problem.x[i][0], problem.x[i][1]));
        work.fixed.push_back(!problem.is_free[i]);
      }
      for (const auto& q : quads) work.quads.push_back({int(q[0]), int(q[1]), int(q[2]), int(q[3])});
      internal::smooth_quad_cap(work, lift, 0, options.max_min_sweeps, options.target_quality, min_edge);
      for (std::size_t i = 0; i < problem.x.size(); ++i) problem.x[i] = work.uv[i];
    }
  }

  for (std::size_t i = 0; i < vertex_of.size(); ++i) {
    if (problem.x[i] == initial[i]) continue;
    const FT u(problem.x[i][0]), v(problem.x[i][1]);
    uv[vertex_of[i]] = Point_2(u, v);
    mesh.point(vertex_of[i]) = surface(u, v);
    ++result.moved_nodes;
  }
  result.folded_after = folded_quads();
  result.min_scaled_jacobian_after = min_quad_sj();
  return result;
}

/// \ingroup PkgSweepMesher3Steps
/// Untangles, then smooths, the hexes of `mesh` in 3D by moving the nodes i with !fixed[i]
/// (fixed: the boundary, typically, from boundary_nodes(mesh); nodes do not slide on it). The
/// elements are the 8 corners and the centre of each hex, measured against a box with the
/// hex's initial edge lengths, by the energies of smooth_cap_mesh() (Garanzha et al. 2021).
/// Once no hex is inverted, the smallest scaled Jacobian never decreases. Only moved nodes are
/// rewritten (as FT(double)). `before` is the caller's quality_report() of `mesh`, so that no
/// pass runs twice; the result holds the report after. sweep() and Assembly_3::mesh() run it,
/// boundary fixed, with the corrected method when a hex is inverted or poor.
///
/// \tparam Kernel a model of `SweepTraits_3`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{untangle}
///     \cgalParamDescription{whether to remove inversions first with the regularized energy}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_untangle_sweeps}
///     \cgalParamDescription{the most sweeps of untangling}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`300`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the most Gauss-Seidel sweeps of the barrier energy (0: untangle only)}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`30`}
///   \cgalParamNEnd
///   \cgalParamNBegin{size_weight}
///     \cgalParamDescription{the weight of the volume term against the shape term: larger keeps
///       element sizes closer to the initial ones, which is what keeps a grading}
///     \cgalParamType{a finite number >= 0}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_guard}
///     \cgalParamDescription{a step may lower the worst scaled Jacobian around a node only down
///       to min(its old value, max(quality_guard, the mesh's worst at the start)): the worst
///       element never gets worse}
///     \cgalParamType{a number <= 1}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{a node rests once it moves less than this times the smallest
///       mean edge length (per axis) of its hexes}
///     \cgalParamType{a number >= 0}
///     \cgalParamDefault{`1e-3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_quality}
///     \cgalParamDescription{smoothing moves the nodes within `region_rings` element rings of the
///       elements whose scaled Jacobian is below this (above 1: every free node)}
///     \cgalParamType{a number}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_rings}
///     \cgalParamDescription{how many element rings around the poor (smoothing) or inverted
///       (untangling) elements move}
///     \cgalParamType{an integer >= 0}
///     \cgalParamDefault{`2`}
///   \cgalParamNEnd
///   \cgalParamNBegin{worst_count}
///     \cgalParamDescription{passed on to the quality report after}
///     \cgalParamType{an integer}
///     \cgalParamDefault{`10`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits object of the quality report after}
///     \cgalParamType{`Kernel`}
///     \cgalParamDefault{`Kernel()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// The cap smoother's `use_surface_metric`, `refinement_passes`, `max_min_sweeps` and
/// `target_quality` are checked as there (type, range) but change nothing for hexes.
/// \throws Sweep_error on options out of range, a `fixed` whose size is not the number of
/// points, a `before` that is not this mesh's (other counts), a hex collapsed to a point, or a
/// non-finite point.
template <class Kernel, class NamedParameters = No_parameters>
Hex_smoothing_result smooth_hex_mesh(Hex_mesh<typename Kernel::Point_3>& mesh, const std::vector<bool>& fixed,
                                     const Quality_report& before, const NamedParameters& np = {})
{
  check_sweep_traits_3<Kernel>();
  const internal::Smoothing_options options = internal::smoothing_options(np, internal::Smoothing_options());
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vec = internal::Smoothing_vector<3>;
  internal::check_smoothing_options(options);
  if (fixed.size() != mesh.points.size())
    throw Sweep_error(Error_code::invalid_argument,
                      "smooth_hex_mesh: `fixed` has " + std::to_string(fixed.size()) + " entries for " +
                          std::to_string(mesh.points.size()) + " points");
  if (before.hexes != mesh.hexes.size() || before.nodes != mesh.points.size())
    throw Sweep_error(Error_code::invalid_argument, "smooth_hex_mesh: the report given is not this mesh's");
  Hex_smoothing_result result;

  internal::Smoothing_problem<3> problem;
  const internal::Point_coordinates<Point_3> xyz(mesh.points);
  problem.x.resize(mesh.points.size());
  problem.is_free.resize(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const internal::Vec3 p = xyz[i];
    problem.x[i] = {p.x, p.y, p.z};
    problem.is_free[i] = !fixed[i];
  }
  const std::vector<Vec> initial = problem.x;
  std::vector<double> scale(mesh.points.size(), std::numeric_limits<double>::infinity());
  static constexpr double centre_sign[3][8] = {{-1, 1, 1, -1, -1, 1, 1, -1},
                                               {-1, -1, 1, 1, -1, -1, 1, 1},
                                               {-1, -1, -1, -1, 1, 1, 1, 1}};
  problem.entry_node.reserve(mesh.hexes.size() * 40);
  problem.entry_h.reserve(mesh.hexes.size() * 40);
  for (const auto& hex : mesh.hexes) {
    internal::Vec3 p[8];
    for (int i = 0; i < 8; ++i) p[i] = xyz[hex[i]];
    const auto X = internal::hex_axes(p);
    double ell[3];
    for (int a = 0; a < 3; ++a) ell[a] = internal::norm(X[a]) / 4;
    const double larger = std::max({ell[0], ell[1], ell[2]});
    if (!(larger > 0))
      throw Sweep_error(Error_code::invalid_mesh, "smooth_hex_mesh: a hex has collapsed to a point");
    for (double& l : ell) l = std::max(l, 1e-3 * larger);
    for (const auto& k : internal::hex_corners) {
      double l[3];
      for (int c = 0; c < 3; ++c) l[c] = ell[internal::hex_edge_axis(k[0], k[c + 1])];
      problem.add_entry(hex[k[0]], {-1 / l[0], -1 / l[1], -1 / l[2]});
      problem.add_entry(hex[k[1]], {1 / l[0], 0, 0});
      problem.add_entry(hex[k[2]], {0, 1 / l[1], 0});
      problem.add_entry(hex[k[3]], {0, 0, 1 / l[2]});
      problem.close_element();
    }
    for (int i = 0; i < 8; ++i)
      problem.add_entry(hex[i], {centre_sign[0][i] / (4 * ell[0]), centre_sign[1][i] / (4 * ell[1]),
                                 centre_sign[2][i] / (4 * ell[2])});
    problem.close_element();
    const double smallest = std::min({ell[0], ell[1], ell[2]});
    for (auto v : hex) scale[v] = std::min(scale[v], smallest);
  }
  problem.index_nodes();

  // The gate's measure of an iterate: its worst scaled Jacobian, then its hexes below 0.2.
  const auto measure = [&mesh](const std::vector<Vec>& x) {
    std::pair<double, std::size_t> m{std::numeric_limits<double>::infinity(), 0};
    for (const auto& hex : mesh.hexes) {
      internal::Vec3 p[8];
      for (int i = 0; i < 8; ++i) p[i] = {x[hex[i]][0], x[hex[i]][1], x[hex[i]][2]};
      const double sj = internal::hex_scaled_jacobian(p);
      m.first = std::min(m.first, sj);
      m.second += sj < 0.2;
    }
    return m;
  };
  const auto better = [](const std::pair<double, std::size_t>& a, const std::pair<double, std::size_t>& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  };
  auto best_measure = measure(initial);
  std::vector<Vec> best = initial;
  result.kept_iterate = 0;
  const auto consider = [&](int iterate) {
    const auto m = measure(problem.x);
    if (!better(m, best_measure)) return;
    best_measure = m;
    best = problem.x;
    result.kept_iterate = iterate;
  };
  const auto nothing = [] {};
  if (options.untangle) {
    result.untangle_sweeps = internal::untangle<3>(problem, scale, options, nothing);
    consider(1);
  }
  if (options.iterations > 0) {
    // Smoothing starts from the untangled mesh even when untangling alone did not help.
    result.smoothing_sweeps = internal::smooth_barrier<3>(problem, scale, options, nothing);
    consider(2);
  }
  problem.x = std::move(best);

  for (std::size_t i = 0; i < problem.x.size(); ++i) {
    if (problem.x[i] == initial[i]) continue;
    mesh.points[i] = Point_3(FT(problem.x[i][0]), FT(problem.x[i][1]), FT(problem.x[i][2]));
    ++result.moved_nodes;
  }
  result.after = quality_report<Kernel>(mesh, np);
  return result;
}

} // namespace Sweep_mesher_3

#endif
