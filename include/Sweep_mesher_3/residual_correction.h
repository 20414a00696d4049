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
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/generate_layers.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

template <class Kernel>
class Residual_correction {
public:
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;

  // `loops`: the boundary loops of `source_mesh` as vertices, as match_boundary_loops returns
  // them; their concatenation numbers the loop slots. Nodes are numbered by their position
  // among source_mesh.vertices(), as in sweep().
  Residual_correction(const Quad_mesh<Kernel>& source_mesh, const std::vector<std::vector<Vertex>>& loops) {
    check_all_quads<Kernel>(source_mesh, "the source cap mesh");
    const auto uv = uv_map<Kernel>(source_mesh);
    std::size_t max_index = 0;
    for (Vertex v : source_mesh.vertices()) max_index = std::max(max_index, std::size_t(v));
    std::vector<std::size_t> index(max_index + 1, 0);
    std::size_t n = 0;
    for (Vertex v : source_mesh.vertices()) index[std::size_t(v)] = n++;
    loop_slot_.assign(n, not_on_a_loop);
    std::size_t slots = 0;
    for (const auto& loop : loops)
      for (Vertex v : loop) {
        if (std::size_t(v) > max_index || !source_mesh.is_valid(v))
          throw Sweep_error(Error_code::invalid_argument, "Residual_correction: a loop vertex is not in the mesh");
        if (loop_slot_[index[std::size_t(v)]] != not_on_a_loop)
          throw Sweep_error(Error_code::invalid_argument, "Residual_correction: vertex " +
                                                              std::to_string(std::size_t(v)) + " is on two loop slots");
        loop_slot_[index[std::size_t(v)]] = slots++;
      }
    slots_ = slots;
    interior_.assign(n, not_on_a_loop);
    for (std::size_t i = 0; i < n; ++i)
      if (loop_slot_[i] == not_on_a_loop) interior_[i] = interior_count_++;

    mesh_ = &source_mesh;
  }

  std::size_t number_of_nodes() const { return loop_slot_.size(); }
  std::size_t number_of_loop_nodes() const { return slots_; }
  // Per node: its loop slot, or not_on_a_loop; the loop_slot argument of generate_layers.
  const std::vector<std::size_t>& loop_slot() const { return loop_slot_; }

  // The harmonic extension of per-slot values to every node (loop nodes keep theirs exactly).
  template <std::size_t D>
  std::vector<std::array<double, D>> extend(const std::vector<std::array<double, D>>& loop_values) const {
    if (loop_values.size() != slots_)
      throw Sweep_error(Error_code::invalid_argument, "Residual_correction::extend: " + std::to_string(loop_values.size()) +
                                                          " values for " + std::to_string(slots_) + " loop nodes");
    std::vector<std::array<double, D>> out(loop_slot_.size());
    if (interior_count_ > 0) {
      if (!built_) build();
      if (!solver_) {
        solver_ = std::make_shared<Solver>();
        solver_->compute(matrix_);
        if (solver_->info() != Eigen::Success)
          throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the harmonic extension is singular on "
                                                      "this source mesh");
      }
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(interior_count_), Eigen::Index(D));
      for (std::size_t row = 0; row < interior_count_; ++row)
        for (const auto& [slot, w] : boundary_weights_[row])
          for (std::size_t c = 0; c < D; ++c) rhs(Eigen::Index(row), Eigen::Index(c)) += w * loop_values[slot][c];
      const Eigen::MatrixXd solution = solver_->solve(rhs);
      for (std::size_t i = 0; i < loop_slot_.size(); ++i)
        if (interior_[i] != not_on_a_loop)
          for (std::size_t c = 0; c < D; ++c) out[i][c] = solution(Eigen::Index(interior_[i]), Eigen::Index(c));
    }
    for (std::size_t i = 0; i < loop_slot_.size(); ++i)
      if (loop_slot_[i] != not_on_a_loop) out[i] = loop_values[loop_slot_[i]];
    return out;
  }

private:
  // The mean-value system of the interior nodes; built on first use, so that affine volumes,
  // whose residuals vanish, never pay for it.
  void build() const {
    const Quad_mesh<Kernel>& source_mesh = *mesh_;
    const auto uv = uv_map<Kernel>(source_mesh);
    std::vector<std::size_t> index(source_mesh.number_of_vertices() + source_mesh.number_of_removed_vertices(), 0);
    std::size_t n = 0;
    for (Vertex v : source_mesh.vertices()) index[std::size_t(v)] = n++;
    // The orientation of the faces in (u,v), so that mean-value weights come out positive.
    double area = 0;
    for (auto f : source_mesh.faces())
      for (auto h : CGAL::halfedges_around_face(source_mesh.halfedge(f), source_mesh)) {
        const auto& a = uv[source_mesh.source(h)];
        const auto& b = uv[source_mesh.target(h)];
        area += CGAL::to_double(a.x()) * CGAL::to_double(b.y()) - CGAL::to_double(a.y()) * CGAL::to_double(b.x());
      }
    const double orientation = area < 0 ? -1 : 1;

    // Row i: sum_j w_ij (r_j - r_i) = 0, w_ij the mean-value weights of Floater over the ring
    // of the quads around i: each quad (i, a, b, c) gives the fan triangles (i,a,b), (i,b,c),
    // and the tangent of half the angle at i of a triangle counts once for each of its sides.
    std::vector<Eigen::Triplet<double>> A;
    boundary_weights_.resize(interior_count_);
    for (Vertex v : source_mesh.vertices()) {
      const std::size_t i = index[std::size_t(v)];
      if (loop_slot_[i] != not_on_a_loop) continue;
      if (source_mesh.is_border(v))
        throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: border vertex " +
                                                        std::to_string(std::size_t(v)) + " is on no loop");
      const double x = CGAL::to_double(uv[v].x()), y = CGAL::to_double(uv[v].y());
      std::vector<std::pair<std::size_t, double>> w;
      const auto add = [&](Vertex p, Vertex q) {
        const double ax = CGAL::to_double(uv[p].x()) - x, ay = CGAL::to_double(uv[p].y()) - y;
        const double bx = CGAL::to_double(uv[q].x()) - x, by = CGAL::to_double(uv[q].y()) - y;
        const double ra = std::hypot(ax, ay), rb = std::hypot(bx, by);
        const double cross = orientation * (ax * by - ay * bx), dot = ax * bx + ay * by;
        if (!(ra > 0) || !(rb > 0) || !(ra * rb + dot > 0))
          throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the source mesh is degenerate "
                                                      "or folded in (u,v) around vertex " + std::to_string(std::size_t(v)));
        const double t = cross / (ra * rb + dot);  // tan of half the signed angle
        w.push_back({index[std::size_t(p)], t / ra});
        w.push_back({index[std::size_t(q)], t / rb});
      };
      for (auto h : CGAL::halfedges_around_target(source_mesh.halfedge(v), source_mesh)) {
        if (source_mesh.is_border(h)) continue;
        const Vertex a = source_mesh.target(source_mesh.next(h));
        const Vertex b = source_mesh.target(source_mesh.next(source_mesh.next(h)));
        const Vertex c = source_mesh.source(h);
        add(a, b);
        add(b, c);
      }
      double sum = 0;
      for (const auto& [j, wj] : w) sum += wj;
      if (!(sum > 0))
        throw Sweep_error(Error_code::invalid_mesh, "Residual_correction: the ring of vertex " +
                                                        std::to_string(std::size_t(v)) + " has no positive weight");
      const std::size_t row = interior_[i];
      A.emplace_back(int(row), int(row), 1.0);
      for (const auto& [j, wj] : w) {
        if (loop_slot_[j] != not_on_a_loop)
          boundary_weights_[row].push_back({loop_slot_[j], wj / sum});
        else
          A.emplace_back(int(row), int(interior_[j]), -wj / sum);
      }
    }
    if (interior_count_ > 0) {
      matrix_ = Eigen::SparseMatrix<double>(Eigen::Index(interior_count_), Eigen::Index(interior_count_));
      matrix_.setFromTriplets(A.begin(), A.end());
      matrix_.makeCompressed();
    }
    built_ = true;
  }

  using Solver = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;
  std::vector<std::size_t> loop_slot_, interior_;
  std::size_t slots_ = 0, interior_count_ = 0;
  const Quad_mesh<Kernel>* mesh_ = nullptr;  // the source mesh, which must outlive this object
  mutable bool built_ = false;
  mutable std::vector<std::vector<std::pair<std::size_t, double>>> boundary_weights_;  // per interior row
  mutable Eigen::SparseMatrix<double> matrix_;
  mutable std::shared_ptr<Solver> solver_;  // shared by copies; extend() is not for concurrent first calls
};

// The target cap of eq. (15) with the residual of psi0 at the target loop nodes carried into
// the interior: u_T = psi0(u_S) + E(u_T^loop - psi0(u_S^loop)), lifted by `target_surface`.
// `target_mesh` has the vertices of `source_mesh` (as project_cap_mesh makes it); its loop
// nodes are left as they are. Returns the largest residual length in (u,v).
template <class Kernel, class Surface>
double correct_cap_uv(const Residual_correction<Kernel>& correction, const Quad_mesh<Kernel>& source_mesh,
                      const std::vector<std::vector<typename Kernel::Point_2>>& source_loops,
                      const std::vector<std::vector<typename Kernel::Point_2>>& target_loops,
                      const Surface& target_surface, Quad_mesh<Kernel>& target_mesh)
{
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Vector_2 = typename Kernel::Vector_2;
  check_loop_correspondence<Kernel>(source_loops, target_loops);
  std::vector<Point_2> from, to;
  for (std::size_t l = 0; l < source_loops.size(); ++l) {
    from.insert(from.end(), source_loops[l].begin(), source_loops[l].end());
    to.insert(to.end(), target_loops[l].begin(), target_loops[l].end());
  }
  if (from.size() != correction.number_of_loop_nodes() || source_mesh.number_of_vertices() != correction.number_of_nodes() ||
      target_mesh.number_of_vertices() != source_mesh.number_of_vertices())
    throw Sweep_error(Error_code::invalid_argument,
                      "correct_cap_uv: the correction, the loops and the meshes do not have the same nodes");
  const auto psi0 = fit_affine_map_2<Kernel>(from, to);
  std::vector<std::array<double, 2>> residual(from.size());
  double largest = 0;
  for (std::size_t s = 0; s < from.size(); ++s) {
    const Vector_2 r = to[s] - psi0(from[s]);
    residual[s] = {CGAL::to_double(r.x()), CGAL::to_double(r.y())};
    largest = std::max(largest, std::hypot(residual[s][0], residual[s][1]));
  }
  if (largest == 0) return 0;  // affine loops: eq. (15) is exact already
  if (!Sweep_traits_3<Kernel>::is_exact) {
    double extent = 0;
    for (const auto& p : to) extent = std::max({extent, std::abs(CGAL::to_double(p.x())), std::abs(CGAL::to_double(p.y()))});
    if (largest <= 1e-12 * extent) return largest;  // rounding, not misfit
  }
  const auto extension = correction.template extend<2>(residual);
  const auto source_uv = uv_map<Kernel>(source_mesh);
  auto target_uv = uv_map<Kernel>(target_mesh);
  std::size_t i = 0;
  for (auto v : source_mesh.vertices()) {
    if (correction.loop_slot()[i] == not_on_a_loop) {
      if (!target_mesh.is_valid(v))
        throw Sweep_error(Error_code::invalid_argument, "correct_cap_uv: the target mesh lacks a source vertex");
      const Point_2 uv = psi0(source_uv[v]) + Vector_2(FT(extension[i][0]), FT(extension[i][1]));
      target_uv[v] = uv;
      target_mesh.point(v) = target_surface(uv.x(), uv.y());
    }
    ++i;
  }
  return largest;
}

// The source cap's (u,v) mapped by psi0, the least-squares affine map of the loops, at every
// vertex (indexed by vertex index, as smooth_cap_mesh's `reference_uv`): a mesh that folds
// nowhere when psi0 keeps or reverses every orientation, whose shapes the target cap should have.
template <class Kernel>
std::vector<typename Kernel::Point_2> affine_image_uv(const Quad_mesh<Kernel>& source_mesh,
                                                      const std::vector<std::vector<typename Kernel::Point_2>>& source_loops,
                                                      const std::vector<std::vector<typename Kernel::Point_2>>& target_loops)
{
  check_loop_correspondence<Kernel>(source_loops, target_loops);
  std::vector<typename Kernel::Point_2> from, to;
  for (std::size_t l = 0; l < source_loops.size(); ++l) {
    from.insert(from.end(), source_loops[l].begin(), source_loops[l].end());
    to.insert(to.end(), target_loops[l].begin(), target_loops[l].end());
  }
  const auto psi0 = fit_affine_map_2<Kernel>(from, to);
  const auto source_uv = uv_map<Kernel>(source_mesh);
  std::vector<typename Kernel::Point_2> image(source_mesh.number_of_vertices() + source_mesh.number_of_removed_vertices());
  for (auto v : source_mesh.vertices()) image[std::size_t(v)] = psi0(source_uv[v]);
  return image;
}

namespace internal {

// A residual that is rounding, not misfit: zero for exact numbers, below 1e-12 of the loops'
// extent otherwise.
template <class Kernel>
bool negligible(double residual, const std::vector<typename Kernel::Point_3>& loop_points) {
  if (residual == 0) return true;
  if (Sweep_traits_3<Kernel>::is_exact) return false;
  double extent = 0;
  for (const auto& p : loop_points)
    extent = std::max({extent, std::abs(CGAL::to_double(p.x())), std::abs(CGAL::to_double(p.y())), std::abs(CGAL::to_double(p.z()))});
  return residual <= 1e-12 * extent;
}

} // namespace internal

// The inner levels of generate_layers with the residual of the blended map (26) at the level's
// loop nodes carried into the interior: for 0 < k < r, interior node v moves by
// E(X_k - blend(X_0, X_r))(v). `points` is generate_layers' output for the same arguments.
// Returns the largest residual length over the levels. `Points`: a vector of Point_3 (Hex_mesh's).
template <class Kernel, class Points>
double correct_levels(const Residual_correction<Kernel>& correction, const Level_loops<Kernel>& loops,
                      Layer_fit fit, Blend_weight weight, Points& points)
{
  using FT = typename Kernel::FT;
  using Vector_3 = typename Kernel::Vector_3;
  const std::size_t n = correction.number_of_nodes();
  const int r = int(loops.points.size()) - 1;
  if (r < 1 || points.size() != std::size_t(r + 1) * n || loops.points[0].size() != correction.number_of_loop_nodes())
    throw Sweep_error(Error_code::invalid_argument,
                      "correct_levels: the levels, the points and the correction do not have the same nodes");
  double largest = 0;
  std::vector<std::array<double, 3>> residual(correction.number_of_loop_nodes());
  for (int k = 1; k < r; ++k) {
    const auto& Xk = loops.points[k];
    const auto from_source = fit_affine_map_3<Kernel>(loops.points[0], Xk, loops.loop_sizes, fit).map;
    const auto from_target = fit_affine_map_3<Kernel>(loops.points[r], Xk, loops.loop_sizes, fit).map;
    const FT w = weight == Blend_weight::level_ratio ? FT(k) / FT(r) : FT(loops.arc_length_fraction[k]);
    const FT w0 = FT(1) - w;
    double level_largest = 0;
    for (std::size_t s = 0; s < residual.size(); ++s) {
      const auto a = from_source(loops.points[0][s]);
      const auto b = from_target(loops.points[r][s]);
      const Vector_3 e(Xk[s].x() - (w0 * a.x() + w * b.x()), Xk[s].y() - (w0 * a.y() + w * b.y()),
                       Xk[s].z() - (w0 * a.z() + w * b.z()));
      residual[s] = {CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z())};
      level_largest = std::max(level_largest, std::sqrt(residual[s][0] * residual[s][0] +
                                                        residual[s][1] * residual[s][1] + residual[s][2] * residual[s][2]));
    }
    largest = std::max(largest, level_largest);
    if (internal::negligible<Kernel>(level_largest, loops.points[0])) continue;
    const auto extension = correction.template extend<3>(residual);
    auto* level = points.data() + std::size_t(k) * n;
    for (std::size_t v = 0; v < n; ++v)
      if (correction.loop_slot()[v] == not_on_a_loop)
        level[v] = level[v] + Vector_3(FT(extension[v][0]), FT(extension[v][1]), FT(extension[v][2]));
  }
  return largest;
}

} // namespace Sweep_mesher_3

#endif
