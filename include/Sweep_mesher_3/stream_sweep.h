// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep of one volume written to its file level by level as the levels are made (binary
// .msh or .vtu), with only a window of levels in memory; the quality report, the boundary test
// and the scaled Jacobians come from the same pass. The file, the same bytes sweep() and
// write_hex_mesh() give, appears at its path only when the caller commits it.
#ifndef SWEEP_MESHER_3_STREAM_SWEEP_H
#define SWEEP_MESHER_3_STREAM_SWEEP_H

#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/IO/write_msh.h>
#include <Sweep_mesher_3/IO/write_vtu.h>
#include <Sweep_mesher_3/sweep.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace Sweep_mesher_3 {

class Streamed_sweep;

namespace internal {

template <class Kernel, class SolverTraits>
Streamed_sweep run_stream_sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                                const std::string& path, const Sweep_settings& settings, const Kernel& traits,
                                const SolverTraits& solver);

// A streamed sweep's hexes without their array: hex h = k F + f of layer k over cap quad f,
// node c of level k numbered k n + c, as Volume_sweep::make_hexes() stores them.
struct Swept_hexes {
  const std::vector<std::array<std::uint32_t, 4>>* quads;
  std::size_t nodes_per_level;
  std::size_t layers;

  std::size_t size() const { return layers * quads->size(); }
  std::array<std::uint32_t, 8> operator[](std::size_t h) const {
    const std::size_t F = quads->size(), k = h / F;
    const auto& q = (*quads)[h - k * F];
    const auto below = std::uint32_t(k * nodes_per_level), above = std::uint32_t((k + 1) * nodes_per_level);
    return {below + q[0], below + q[1], below + q[2], below + q[3], above + q[0], above + q[1], above + q[2], above + q[3]};
  }
};

// The coordinates of the nodes the boundary faces use, all that a streamed sweep keeps of
// the nodes besides its window.
class Boundary_nodes {
public:
  template <class Node_point>
  Boundary_nodes(const Face_groups& groups, const Node_point& point) {
    for (const auto& quad : groups.quads) nodes_.insert(nodes_.end(), quad.begin(), quad.end());
    std::sort(nodes_.begin(), nodes_.end());
    nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
    xyz_.reserve(3 * nodes_.size());
    for (std::uint32_t v : nodes_) {
      const auto p = point(v);
      xyz_.insert(xyz_.end(), {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
  }
  const double* operator()(std::uint32_t node) const {
    return &xyz_[3 * std::size_t(std::lower_bound(nodes_.begin(), nodes_.end(), node) - nodes_.begin())];
  }

private:
  std::vector<std::uint32_t> nodes_;
  std::vector<double> xyz_;
};

// A file a streamed sweep fills: its prelude at construction, then the levels' nodes in
// order, then the cells and data, then (by the caller) commit.
class Streamed_file {
public:
  virtual ~Streamed_file() = default;
  virtual void level(const double* xyz, std::size_t n) = 0;
  virtual void finish(const std::vector<double>& scaled_jacobian) = 0;
  virtual void commit() = 0;
};

// What the two formats share: the sweep's structure and the groups' faces.
struct Streamed_layout {
  Swept_hexes hexes;
  std::size_t number_of_points;
  std::string volume_name;
  const Face_groups* groups;
  const Boundary_nodes* boundary;

  std::int32_t level(std::size_t node) const { return std::int32_t(node / hexes.nodes_per_level); }
  std::int32_t layer(std::size_t hex) const { return std::int32_t(hex / hexes.quads->size()); }
};

class Streamed_msh : public Streamed_file {
public:
  Streamed_msh(const std::string& path, const Streamed_layout& layout)
    : layout_(layout), file_(path), msh_(file_, true) {
    const Face_groups& groups = *layout.groups;
    cells_ = layout.hexes.size();
    if (cells_ + groups.number_of_faces() > std::size_t(std::numeric_limits<std::int32_t>::max()))
      throw Sweep_error(Error_code::invalid_argument,
                        "cannot write '" + path + "': too many cells for MSH data views (2^31 at most)");
    first_group_tag_ = msh_first_group_tag(1, 0);
    // The volume's box is known once every node went by: a finite placeholder until then.
    box_at_ = msh_.prelude(3, {0}, {layout.volume_name}, groups.names, first_group_tag_, {finite_msh_box(box_)},
                           msh_group_boxes(groups, *layout.boundary))
                  .front();
    msh_.begin_nodes(layout.number_of_points, 3, 1);
  }

  void level(const double* xyz, std::size_t n) override {
    for (std::size_t i = 0; i < n; ++i) {
      msh_.node(xyz + 3 * i);
      extend_msh_box(box_, xyz + 3 * i);
    }
  }

  void finish(const std::vector<double>& scaled_jacobian) override {
    msh_.end_nodes();
    const Face_groups& groups = *layout_.groups;
    const std::size_t elements = cells_ + groups.number_of_faces();
    msh_.begin_elements((cells_ > 0 ? 1 : 0) + non_empty_groups(groups), elements);
    if (cells_ > 0) msh_.element_block(3, 1, gmsh_element_type(3, 8), cells_);
    for (std::size_t h = 0; h < cells_; ++h) msh_.element(h + 1, layout_.hexes[h], 8, gmsh_hex_node);
    write_msh_group_faces(msh_, groups, first_group_tag_, cells_);
    msh_.end_elements();
    const auto hex_at = [&](std::size_t position) {
      return position < cells_ ? position : std::size_t(groups.hex[position - cells_]);
    };
    msh_.view("NodeData", "level", layout_.number_of_points, [&](std::size_t i) { return layout_.level(i); });
    msh_.view("ElementData", "layer", elements, [&](std::size_t p) { return layout_.layer(hex_at(p)); });
    msh_.view("ElementData", "volume", elements, [](std::size_t) { return 0; });
    msh_.view("ElementData", "scaled_jacobian", elements, [&](std::size_t p) { return scaled_jacobian[hex_at(p)]; });
    const Msh_box box = finite_msh_box(box_);
    file_.overwrite(box_at_, box.data(), sizeof box);
  }

  void commit() override { file_.commit(); }

private:
  Streamed_layout layout_;
  Atomic_file file_;
  Msh_parts msh_;
  std::size_t cells_ = 0, first_group_tag_ = 0;
  Msh_box box_ = empty_msh_box;
  std::uint64_t box_at_ = 0;
};

class Streamed_vtu : public Streamed_file {
public:
  Streamed_vtu(const std::string& path, const Streamed_layout& layout)
    : layout_(layout), file_(path) {
    if (layout.groups->size() > 0) boundary_file_ = std::make_unique<Atomic_file>(boundary_file_path(path));
    const std::uint64_t n = layout.number_of_points;
    write_vtu_header(file_, n, layout.hexes.size(), 8, {"level"}, {"layer", "volume"}, {"scaled_jacobian"}, {});
    file_.write_native(std::uint64_t(24 * n));
  }

  void level(const double* xyz, std::size_t n) override { file_.write(xyz, 24 * n); }

  void finish(const std::vector<double>& scaled_jacobian) override {
    const std::uint64_t n = layout_.number_of_points, c = layout_.hexes.size();
    file_.write_native(std::uint64_t(64 * c));
    for (std::size_t h = 0; h < c; ++h)
      for (std::uint32_t v : layout_.hexes[h]) file_.write_native(std::int64_t(v));
    write_vtu_offsets_and_types(file_, c, 8, 12);
    file_.write_native(std::uint64_t(4 * n));
    for (std::uint64_t i = 0; i < n; ++i) file_.write_native(layout_.level(i));
    file_.write_native(std::uint64_t(4 * c));
    for (std::uint64_t h = 0; h < c; ++h) file_.write_native(layout_.layer(h));
    file_.write_native(std::uint64_t(4 * c));
    for (std::uint64_t h = 0; h < c; ++h) file_.write_native(std::int32_t(0));
    file_.write_native(std::uint64_t(8 * c));
    file_.write(scaled_jacobian.data(), 8 * c);
    write_vtu_end(file_);
    if (boundary_file_) {
      const Boundary_surface surface(*layout_.groups, *layout_.boundary);
      fill_vtu(*boundary_file_, surface.arrays());
    }
  }

  void commit() override {
    file_.commit();
    if (boundary_file_) boundary_file_->commit();
  }

private:
  Streamed_layout layout_;
  Atomic_file file_;
  std::unique_ptr<Atomic_file> boundary_file_;
};

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// What stream_sweep() returns: the file, written but not yet at its path, and what sweep()
/// would report of the mesh in it. The file appears at `path()` on commit() and is removed if
/// the object goes without one: a caller's quality gate decides.
class Streamed_sweep {
public:
  /// The hexes' quality, as quality_report() gives it of the same mesh.
  Quality_report report;
  /// Whether the mesh's boundary intersects itself, as check_boundary() gives it.
  Boundary_check boundary;
  /// What each step did and its time.
  Sweep_statistics statistics;
  /// Per hex, in the file's order: its scaled Jacobian (the file's "scaled_jacobian").
  std::vector<double> scaled_jacobian;
  /// The mesh's boundary groups, as sweep() names them.
  std::vector<Boundary_group> boundary_groups;
  /// The mesh's sizes.
  std::size_t number_of_points = 0, number_of_hexes = 0;
  /// The most levels of nodes held in memory at once.
  std::size_t levels_in_memory = 0;

  /// The file's path (a .vtu's boundary groups go beside it, to boundary_file_path()).
  const std::string& path() const { return path_; }
  /// Whether commit() ran.
  bool committed() const { return file_ == nullptr; }
  /// Moves the file onto its path, replacing what was there.
  /// \throws Sweep_error (`Error_code::io_error`) when it cannot.
  void commit() {
    if (!file_) return;
    file_->commit();
    file_.reset();
  }

private:
  template <class Kernel, class SolverTraits>
  friend Streamed_sweep internal::run_stream_sweep(const Sweep_volume_3<Kernel>&, const Quad_mesh<Kernel>&,
                                                   const std::string&, const internal::Sweep_settings&, const Kernel&,
                                                   const SolverTraits&);
  std::string path_;
  std::unique_ptr<internal::Streamed_file> file_;
};

namespace internal {

template <class Kernel, class SolverTraits>
Streamed_sweep run_stream_sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                                const std::string& path, const Sweep_settings& settings, const Kernel& traits,
                                const SolverTraits& solver) {
  using Point_3 = typename Kernel::Point_3;
  const std::string extension = lower_case_extension(path);
  const bool msh = extension == ".msh", vtu = extension == ".vtu";
  if (!msh && !vtu)
    throw Sweep_error(Error_code::invalid_argument,
                      "stream_sweep: '" + path + "': a streamed mesh is written as binary .msh or as .vtu");
  Volume_sweep<Kernel, SolverTraits> pipeline(volume, source_mesh, settings, traits, solver);
  if (std::size_t(pipeline.layers() + 1) * pipeline.number_of_nodes() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw Sweep_error(Error_code::invalid_argument, "stream_sweep: '" + path + "': too many points for the mesh formats (2^31 at most)");
  pipeline.project_target_cap();
  if (pipeline.closed()) refuse_closed_sweep("stream_sweep");
  pipeline.mesh_linking_sides();
  settings.tell("layers");
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = pipeline.number_of_nodes();
  const int r = pipeline.layers();
  // The window: enough levels for every thread to fit one at a time.
  const unsigned threads = settings.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : settings.threads;
  const int batch = std::max(1, std::min(r, int(2 * threads)));
  std::vector<Point_3> window(std::size_t(batch + 1) * n);
  std::copy(pipeline.source_nodes().begin(), pipeline.source_nodes().end(), window.begin());
  // Levels first..last - 1 into window slots 1.., the target cap as level r.
  const auto make = [&](int first, int last) {
    pipeline.make_levels(first, std::min(last, r), window.data() + n);
    if (last > r)
      std::copy(pipeline.target_nodes().begin(), pipeline.target_nodes().end(),
                window.begin() + std::ptrdiff_t(std::size_t(r - first + 1) * n));
  };
  make(1, 1 + batch);
  pipeline.orient_quads(window);
  const auto& quads = pipeline.quads();
  const std::size_t F = quads.size();

  Streamed_sweep result;
  result.path_ = path;
  result.boundary_groups = pipeline.boundary_groups();
  result.number_of_points = std::size_t(r + 1) * n;
  result.number_of_hexes = std::size_t(r) * F;
  result.levels_in_memory = std::size_t(batch + 1);
  const Swept_hexes hexes{&quads, n, std::size_t(r)};
  const auto names = checked_mesh_names({}, 1, result.boundary_groups);
  const Face_groups groups = face_groups(result.boundary_groups, hexes);
  const auto& X = pipeline.level_loops().points;
  const Boundary_nodes boundary(groups, [&](std::uint32_t node) -> const Point_3& {
    const std::size_t k = node / n, c = node % n;
    if (k == 0) return pipeline.source_nodes()[c];
    if (k == std::size_t(r)) return pipeline.target_nodes()[c];
    return X[k][pipeline.loop_slot()[c]];
  });
  const Streamed_layout layout{hexes, result.number_of_points, names.front(), &groups, &boundary};
  if (msh)
    result.file_ = std::make_unique<Streamed_msh>(path, layout);
  else
    result.file_ = std::make_unique<Streamed_vtu>(path, layout);

  // Each level in turn: its nodes to the file, and the hexes below it measured.
  Quality_accumulator<Kernel> quality(traits, 10);
  result.scaled_jacobian.resize(result.number_of_hexes);
  std::vector<double> xyz(3 * n), below_xyz(3 * n), radius(n, 0.0), below_radius(n, 0.0);
  int slot = 0;  // level k's slot in the window
  Vec3 p[8];
  double pr[8];
  const Point_3* exact[8];
  for (int k = 0; k <= r; ++k, ++slot) {
    if (slot > batch) {  // the window is used up: its last level moves to slot 0
      std::copy(window.begin() + std::ptrdiff_t(std::size_t(batch) * n), window.end(), window.begin());
      make(k, k + batch);
      slot = 1;
    }
    const Point_3* level = window.data() + std::size_t(slot) * n;
    for (std::size_t c = 0; c < n; ++c) {
      const Vec3 v = double_point(level[c], radius[c]);
      xyz[3 * c] = v.x;
      xyz[3 * c + 1] = v.y;
      xyz[3 * c + 2] = v.z;
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw Sweep_error(Error_code::invalid_argument,
                          "stream_sweep: point " + std::to_string(std::size_t(k) * n + c) + " has a non-finite coordinate");
    }
    result.file_->level(xyz.data(), n);
    if (k > 0) {
      const Point_3* below = level - n;
      const std::int32_t layer = k - 1;
      for (std::size_t f = 0; f < F; ++f) {
        const auto& q = quads[f];
        for (int i = 0; i < 4; ++i) {
          const std::size_t c = q[std::size_t(i)];
          p[i] = {below_xyz[3 * c], below_xyz[3 * c + 1], below_xyz[3 * c + 2]};
          p[i + 4] = {xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2]};
          pr[i] = below_radius[c];
          pr[i + 4] = radius[c];
          exact[i] = below + c;
          exact[i + 4] = level + c;
        }
        const std::size_t h = std::size_t(layer) * F + f;
        result.scaled_jacobian[h] = quality.add(h, p, pr, exact, &layer, 0);
      }
    }
    std::swap(xyz, below_xyz);
    std::swap(radius, below_radius);
  }
  auto& stats = pipeline.statistics();
  stats.seconds_layers = seconds_since(start);
  result.report = quality.report(result.number_of_points);
  if (settings.corrected() &&
      (result.report.inverted > 0 || result.report.min_scaled_jacobian < settings.hex_smoothing_threshold))
    throw Sweep_error(Error_code::inverted_output,
                      "stream_sweep: " + std::to_string(result.report.inverted) + " hexes are inverted and the worst " +
                          "scaled Jacobian is " + std::to_string(result.report.min_scaled_jacobian) +
                          " (below the hex smoothing threshold " + std::to_string(settings.hex_smoothing_threshold) +
                          "): the hexes need smoothing, which needs the whole mesh in memory; sweep() does it");
  std::vector<Hex_face> faces;
  for (const auto& group : result.boundary_groups) faces.insert(faces.end(), group.faces.begin(), group.faces.end());
  result.boundary = check_boundary_faces(faces, [&](std::size_t i, std::array<std::uint32_t, 4>& q,
                                                    std::array<CGAL::Epick::Point_3, 4>& corner) {
    for (int k = 0; k < 4; ++k) {
      q[std::size_t(k)] = groups.quads[i][std::size_t(k)];
      const double* x = boundary(q[std::size_t(k)]);
      corner[std::size_t(k)] = CGAL::Epick::Point_3(x[0], x[1], x[2]);
    }
  });
  result.file_->finish(result.scaled_jacobian);
  pipeline.measure_linking_sides();
  pipeline.measure_cap_deviation();
  stats.seconds_hexes = seconds_since(start) - stats.seconds_layers;
  result.statistics = stats;
  result.report.seconds = stats.seconds_meshing();
  return result;
}

} // namespace internal

/// \ingroup PkgSweepMesher3Sweep
/// Sweeps `source_mesh` through `volume` as sweep() does, writing the mesh to `path` (binary
/// Gmsh MSH 4.1 for ".msh", VTK XML for ".vtu", with its boundary groups beside it) level by
/// level as the levels are made, so that only a window of levels (`levels_in_memory`, twice
/// the threads plus one) is in memory besides the boundary nodes and one scaled Jacobian per
/// hex. The file is the one sweep() and write_hex_mesh() with the "scaled_jacobian" cell data
/// give, byte for byte; it stays a temporary until the result's commit(). Takes sweep()'s named
/// parameters (`compute_quality` is always true).
/// \tparam Kernel a model of `SweepTraits_3`
/// \throws Sweep_error as sweep() does; `Error_code::invalid_argument` for a path that is
/// neither .msh nor .vtu; `Error_code::inverted_output` when the corrected method would smooth
/// the hexes (an inverted hex, or one below `hex_smoothing_threshold`), which needs the whole
/// mesh in memory: sweep() then. Nothing is left on disk when it throws.
template <class Kernel, class NamedParameters = No_parameters>
Streamed_sweep stream_sweep(const Sweep_volume_3<Kernel>& volume, const Quad_mesh<Kernel>& source_mesh,
                            const std::string& path, const NamedParameters& np = {}) {
  using Solver = typename internal::Parameter_type<internal_np::sparse_linear_solver_t, NamedParameters,
                                                   Default_sparse_solver>::type;
  if constexpr (!check_sweep_traits_3<Kernel>()) return {};
  else
    return internal::run_stream_sweep<Kernel, Solver>(
        volume, source_mesh, path, internal::sweep_settings(np),
        internal::get_parameter<internal_np::geom_traits_t>(np, Kernel()),
        internal::get_parameter<internal_np::sparse_linear_solver_t>(np, Solver()));
}

} // namespace Sweep_mesher_3

#endif
