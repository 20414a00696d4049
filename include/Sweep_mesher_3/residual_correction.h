// SPDX-License-Identifier: GPL-3.0-or-later
// Residual correction of the affine projections: the misfit of a least-squares map at the loop
// nodes, carried into the interior by a discrete harmonic extension with mean-value weights in
// the source cap's (u,v) (linear precision: affine misfits extend to the same affine field),
// factored once and reused for the target cap (eq. (15)) and for every level (eq. (26)).
#ifndef SWEEP_MESHER_3_RESIDUAL_CORRECTION_H
#define SWEEP_MESHER_3_RESIDUAL_CORRECTION_H

#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Steps
/// A node that lies on no boundary loop (the `loop_slot` of an interior node).
inline constexpr std::size_t not_on_a_loop = std::numeric_limits<std::size_t>::max();

/// \ingroup PkgSweepMesher3Steps
/// The default sparse solver of the harmonic extension (`parameters::sparse_linear_solver()`): Eigen's supernodal LU with COLAMD
/// ordering (the system is not symmetric: mean-value weights are not).
using Default_sparse_solver =
    CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::COLAMDOrdering<int>>>;

/// \ingroup PkgSweepMesher3Steps
/// The harmonic extension of values at the loop nodes of a source cap mesh to all its nodes:
/// the residual correction of Sweep_method::corrected, which carries the misfit of psi0
/// (eq. (14)) at the target loop nodes and of the blend (eq. (26)) at each level's loop nodes
/// into the interior. Mean-value weights (Floater) in the source cap's (u,v) give linear
/// precision: an affine misfit extends to the same affine field, so affine volumes are
/// untouched. Nodes are numbered by their position among `source_mesh.vertices()`; loop slots
/// by the concatenation of `loops`. The object keeps what it needs of the mesh, not the mesh.
/// The system is factored by `factor()`, once, which a caller runs only when a residual needs
/// extending (affine volumes never pay for it); every extension reuses the factorization.
/// \tparam Kernel a model of `SweepTraits_3`
/// \tparam SolverTraits a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d`
template <class Kernel, class SolverTraits = Default_sparse_solver>
class Residual_correction {
public:
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;  ///< a vertex of the source mesh

  /// `loops`: the boundary loops of `source_mesh` as vertices, as match_boundary_loops returns them.
  /// \throws Sweep_error when the mesh is not all quads or has no "v:uv", a loop vertex is not
  /// in the mesh or on two slots, or a border vertex is on no loop.
  Residual_correction(const Quad_mesh<Kernel>& source_mesh, const std::vector<std::vector<Vertex>>& loops,
                      const SolverTraits& solver = SolverTraits())
    : solver_(solver)
  {
    check_all_quads<Kernel>(source_mesh, "the source cap mesh");
    const auto uv = uv_map<Kernel>(source_mesh);
    std::vector<std::size_t> index(vertex_index_bound<Kernel>(source_mesh), 0);
    std::size_t n = 0;
    for (Vertex v : source_mesh.vertices()) {
      index[std::size_t(v)] = n++;
      uv_.push_back({CGAL::to_double(uv[v].x()), CGAL::to_double(uv[v].y())});
    }
    loop_slot_.assign(n, not_on_a_loop);
    for (const auto& loop : loops)
      for (Vertex v : loop) {
        if (std::size_t(v) >= index.size() || !source_mesh.is_valid(v) || source_mesh.is_removed(v))
          throw Sweep_error(Error_code::invalid_argument, "Residual_correction: a loop vertex is not in the mesh");
        if (loop_slot_[index[std::size_t(v)]] != not_on_a_loop)
          throw Sweep_error(Error_code::invalid_argument, "Residual_correction: vertex " +
                                                              std::to_string(std::size_t(v)) + " is on two loop slots");
        loop_slot_[index[std::size_t(v)]] = slots_++;
      }
    interior_.assign(n, not_on_a_loop);
    for (std::size_t i = 0; i < n; ++i)
      if (loop_slot_[i] == not_on_a_loop) {
        interior_[i] = interior_count_++;
        interior_nodes_.push_back(i);
      }

    // Each interior node's ring: the fan triangles (i, a, b), (i, b, c) of every quad (i, a, b, c).
    ring_begin_.assign(1, 0);
    for (Vertex v : source_mesh.vertices()) {
      const std::size_t i = index[std::size_t(v)];
      if (loop_slot_[i] != not_on_a_loop) continue;
      if (source_mesh.is_border(v))
        throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: border vertex " +
                                                        std::to_string(std::size_t(v)) + " is on no loop");
      for (auto h : CGAL::halfedges_around_target(source_mesh.halfedge(v), source_mesh)) {
        if (source_mesh.is_border(h)) continue;
        const Vertex a = source_mesh.target(source_mesh.next(h));
        const Vertex b = source_mesh.target(source_mesh.next(source_mesh.next(h)));
        const Vertex c = source_mesh.source(h);
        ring_.push_back({index[std::size_t(a)], index[std::size_t(b)]});
        ring_.push_back({index[std::size_t(b)], index[std::size_t(c)]});
      }
      ring_begin_.push_back(ring_.size());
      ring_vertex_.push_back(std::size_t(v));
    }
    double area = 0;
    for (auto f : source_mesh.faces())
      for (auto h : CGAL::halfedges_around_face(source_mesh.halfedge(f), source_mesh)) {
        const auto& a = uv_[index[std::size_t(source_mesh.source(h))]];
        const auto& b = uv_[index[std::size_t(source_mesh.target(h))]];
        area += a[0] * b[1] - a[1] * b[0];
      }
    orientation_ = area < 0 ? -1 : 1;  // so that mean-value weights come out positive
  }

  /// Not copyable: the solver keeps a pointer to the matrix it factored.
  Residual_correction(const Residual_correction&) = delete;
  /// Not assignable, for the same reason.
  Residual_correction& operator=(const Residual_correction&) = delete;

  std::size_t number_of_nodes() const { return loop_slot_.size(); }  ///< the mesh's vertices
  std::size_t number_of_loop_nodes() const { return slots_; }  ///< the loop slots
  /// Per node: its loop slot, or not_on_a_loop.
  const std::vector<std::size_t>& loop_slot() const { return loop_slot_; }
  /// Whether extend() can run without factoring (true too when there are no interior nodes).
  bool is_factored() const { return factored_ || interior_count_ == 0; }

  /// Builds and factors the mean-value system of the interior nodes, once.
  /// \throws Sweep_error (`Error_code::invalid_mesh`) when the source mesh is degenerate or
  /// folded in (u,v) around a vertex, or the solver cannot factor the system.
  void factor() {
    if (is_factored()) return;
    // Row i: sum_j w_ij (r_j - r_i) = 0, w_ij the mean-value weights of Floater; the tangent of
    // half the angle at i of a fan triangle counts once for each of its sides.
    // The square constructor: CGAL 5.5's rectangular one reads its symmetry flag unset (UBSan).
    matrix_ = Matrix(interior_count_);
    boundary_weights_.assign(interior_count_, {});
    std::vector<std::pair<std::size_t, double>> w;
    for (std::size_t row = 0; row < interior_count_; ++row) {
      const std::size_t i = interior_nodes_[row];
      const double x = uv_[i][0], y = uv_[i][1];
      w.clear();
      for (std::size_t e = ring_begin_[row]; e < ring_begin_[row + 1]; ++e) {
        const auto [p, q] = ring_[e];
        const double ax = uv_[p][0] - x, ay = uv_[p][1] - y, bx = uv_[q][0] - x, by = uv_[q][1] - y;
        const double ra = std::hypot(ax, ay), rb = std::hypot(bx, by);
        const double cross = orientation_ * (ax * by - ay * bx), dot = ax * bx + ay * by;
        if (!(ra > 0) || !(rb > 0) || !(ra * rb + dot > 0))
          throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the source mesh is degenerate "
                                                      "or folded in (u,v) around vertex " +
                                                          std::to_string(ring_vertex_[row]));
        const double t = cross / (ra * rb + dot);  // tan of half the signed angle
        w.push_back({p, t / ra});
        w.push_back({q, t / rb});
      }
      double sum = 0;
      for (const auto& [j, wj] : w) sum += wj;
      if (!(sum > 0))
        throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the ring of vertex " +
                                                        std::to_string(ring_vertex_[row]) + " has no positive weight");
      matrix_.add_coef(row, row, 1.0);
      for (const auto& [j, wj] : w) {
        if (loop_slot_[j] != not_on_a_loop)
          boundary_weights_[row].push_back({loop_slot_[j], wj / sum});
        else
          matrix_.add_coef(row, interior_[j], -wj / sum);
      }
    }
    matrix_.assemble_matrix();
    double D = 1;
    if (!solver_.factor(matrix_, D))
      throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the harmonic extension is singular on "
                                                  "this source mesh");
    factored_ = true;
  }

  /// The harmonic extension of per-slot values (D co-ordinates each) to every node, in node
  /// order; loop nodes keep theirs exactly. Factors the system first when needed.
  /// \throws Sweep_error when `loop_values` does not have one value per slot, or the solver fails.
  template <std::size_t D>
  std::vector<std::array<double, D>> extend(const std::vector<std::array<double, D>>& loop_values) {
    if (loop_values.size() != slots_)
      throw Sweep_error(Error_code::invalid_argument, "Residual_correction::extend: " + std::to_string(loop_values.size()) +
                                                          " values for " + std::to_string(slots_) + " loop nodes");
    std::vector<std::array<double, D>> out(loop_slot_.size());
    if (interior_count_ > 0) {
      factor();
      using Vector = typename SolverTraits::Vector;
      Vector rhs(static_cast<Eigen::Index>(interior_count_)), x(static_cast<Eigen::Index>(interior_count_));
      for (std::size_t c = 0; c < D; ++c) {
        for (std::size_t row = 0; row < interior_count_; ++row) {
          double sum = 0;
          for (const auto& [slot, w] : boundary_weights_[row]) sum += w * loop_values[slot][c];
          rhs[Eigen::Index(row)] = sum;
        }
        if (!solver_.linear_solver(rhs, x))
          throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the sparse solver failed");
        for (std::size_t i = 0; i < loop_slot_.size(); ++i)
          if (interior_[i] != not_on_a_loop) out[i][c] = x[Eigen::Index(interior_[i])];
      }
    }
    for (std::size_t i = 0; i < loop_slot_.size(); ++i)
      if (loop_slot_[i] != not_on_a_loop) out[i] = loop_values[loop_slot_[i]];
    return out;
  }

private:
  using Matrix = typename SolverTraits::Matrix;
  SolverTraits solver_;
  std::vector<std::array<double, 2>> uv_;  // per node
  std::vector<std::size_t> loop_slot_, interior_;
  std::vector<std::size_t> interior_nodes_;  // per row: its node
  std::size_t slots_ = 0, interior_count_ = 0;
  std::vector<std::pair<std::size_t, std::size_t>> ring_;  // fan triangle sides, per interior row
  std::vector<std::size_t> ring_begin_, ring_vertex_;
  double orientation_ = 1;
  bool factored_ = false;
  Matrix matrix_;
  std::vector<std::vector<std::pair<std::size_t, double>>> boundary_weights_;  // per interior row
};

namespace internal {

/// A residual that is rounding, not misfit: zero for exact numbers, below 1e-12 of the extent
/// of `points` (per co-ordinate) otherwise.
template <class Kernel, class Points>
bool negligible_residual(double residual, const Points& points) {
  if (residual == 0) return true;
  if (is_exact<Kernel>) return false;
  double extent = 0;
  for (const auto& p : points)
    for (int c = 0; c < p.dimension(); ++c) extent = std::max(extent, std::abs(CGAL::to_double(p[c])));
  return residual <= 1e-12 * extent;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
