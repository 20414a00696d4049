// SPDX-License-Identifier: GPL-3.0-or-later
// Solids given as a closed triangle mesh (one per connected component), meshed like CAD solids:
// segmented into a Brep_view (Triangle_mesh_brep.h), the sweep detected and the intervals
// assigned by the shared code, caps and linking faces parameterized on their own triangles
// (disk with holes; unit square with the four corners fixed), so that every node lies on the
// triangles; with the CAD report.
#ifndef SWEEP_MESHER_3_MESH_TRIANGLE_SOLID_H
#define SWEEP_MESHER_3_MESH_TRIANGLE_SOLID_H

#include <Sweep_mesher_3/Brep_sweep_result.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/Triangle_mesh_brep.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>
#include <Sweep_mesher_3/surfaces/Triangle_mesh_surface_3.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/sweep_intervals.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

struct Triangle_solid_options {
  double element_size = 0;  // 0: a twentieth of the bounding-box diagonal
  int layers = 0;           // 0: the layers follow the element size too
  double feature_angle = 40;  // degrees: sharper edges bound faces (Triangle_brep_options)
  std::optional<std::size_t> source_face, target_face;  // face numbers of the segmentation
  std::optional<std::array<double, 3>> direction;
  unsigned threads = 0;
};

namespace internal {

// A logical side of a face as a curve in the face's (u,v), its parameter counting nodes as the
// CAD sides do (node j of N at j / N, by arc length between nodes). A point at a fraction of an
// edge lies on one of the edge's segments, a triangle edge, so its (u,v) is that fraction
// between the segment's ends' (u,v), and its image the same point on every face holding it.
class Triangle_uv_side {
public:
  using Uv = std::array<double, 2>;
  using Arcs = std::shared_ptr<const std::vector<std::vector<double>>>;  // per edge, arc length at each sample
  using Surface = std::shared_ptr<const Triangle_mesh_surface_3<Triangle_solid_kernel>>;
  Triangle_uv_side(const Triangle_brep_model& model, Arcs arcs, const std::vector<std::size_t>& counts, Surface surface,
                   std::size_t face, std::size_t loop, const Logical_side& side)
    : surface_(std::move(surface)), arcs_(std::move(arcs)) {
    for (const Side_piece& p : side) {
      const Brep_view::Coedge& c = model.view.faces[face].loops[loop].coedges[p.coedge];
      Piece piece;
      piece.vertices = model.faces[face].coedge_vertices[loop][p.coedge];
      piece.edge = c.edge;
      piece.count = counts.at(c.edge);
      if (piece.count == 0) throw Sweep_error(Error_code::invalid_argument, "edge " + std::to_string(c.edge) + " has no nodes");
      piece.forward = c.reversed == p.backward;
      piece.first_node = segments_;
      segments_ += piece.count;
      pieces_.push_back(piece);
    }
  }
  std::size_t segments() const { return segments_; }

  Uv operator()(double sigma) const {
    const double x = std::clamp(sigma, 0.0, 1.0) * double(segments_);
    std::size_t k = 0;
    while (k + 1 < pieces_.size() && x > double(pieces_[k + 1].first_node)) ++k;
    const Piece& p = pieces_[k];
    const double local = std::clamp((x - double(p.first_node)) / double(p.count), 0.0, 1.0);
    return at(p, p.forward ? local : 1 - local);
  }
  // The (u,v) of its nodes but the last, and of the last.
  std::vector<Uv> node_uv() const {
    std::vector<Uv> uv;
    for (const Piece& p : pieces_)
      for (std::size_t j = 0; j < p.count; ++j) {
        const std::size_t i = p.forward ? j : p.count - j;
        uv.push_back(at(p, double(i) / double(p.count)));
      }
    return uv;
  }
  Uv end_uv() const { return at(pieces_.back(), pieces_.back().forward ? 1.0 : 0.0); }

private:
  struct Piece {
    std::vector<std::size_t> vertices;  // submesh vertices along the edge
    std::size_t edge = 0, count = 0, first_node = 0;
    bool forward = true;
  };
  Uv uv(std::size_t vertex) const {
    const auto p = surface_->uv(vertex);
    return {p.x(), p.y()};
  }
  // The point at `fraction` of the edge's arc length from its source.
  Uv at(const Piece& p, double fraction) const {
    const std::vector<double>& arc = (*arcs_)[p.edge];
    const double s = std::clamp(fraction, 0.0, 1.0) * arc.back();
    if (fraction <= 0) return uv(p.vertices.front());
    if (fraction >= 1) return uv(p.vertices.back());
    std::size_t k = std::size_t(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    k = std::min(std::max<std::size_t>(k, 1), arc.size() - 1) - 1;
    const double a = arc[k + 1] > arc[k] ? (s - arc[k]) / (arc[k + 1] - arc[k]) : 0;
    const Uv q = uv(p.vertices[k]), r = uv(p.vertices[k + 1]);
    if (a <= 0) return q;
    if (a >= 1) return r;
    return {q[0] + a * (r[0] - q[0]), q[1] + a * (r[1] - q[1])};
  }
  Surface surface_;
  Arcs arcs_;
  std::vector<Piece> pieces_;
  std::size_t segments_ = 0;
};

// One linking side over a column of faces, as the CAD one: on face j (levels t0 to t1),
// transfinite interpolation between its four sides in its (u,v), then its triangles.
class Triangle_column_side {
public:
  struct Face {
    std::shared_ptr<const Triangle_mesh_surface_3<Triangle_solid_kernel>> surface;
    std::shared_ptr<const Triangle_uv_side> bottom, top, left, right;
    double t0 = 0, t1 = 1;
  };
  explicit Triangle_column_side(std::vector<Face> faces) : faces_(std::move(faces)) {}

  Triangle_solid_kernel::Point_3 operator()(double s, double t) const {
    std::size_t j = 0;
    while (j + 1 < faces_.size() && t >= faces_[j + 1].t0) ++j;
    const Face& f = faces_[j];
    const double tl = std::clamp((t - f.t0) / (f.t1 - f.t0), 0.0, 1.0), sl = std::clamp(s, 0.0, 1.0);
    const auto b = (*f.bottom)(sl), tp = (*f.top)(sl), l = (*f.left)(tl), r = (*f.right)(tl);
    const auto b0 = (*f.bottom)(0), b1 = (*f.bottom)(1), t0 = (*f.top)(0), t1 = (*f.top)(1);
    double uv[2];
    for (int i = 0; i < 2; ++i)
      uv[i] = (1 - tl) * b[i] + tl * tp[i] + (1 - sl) * l[i] + sl * r[i] -
              ((1 - sl) * (1 - tl) * b0[i] + sl * (1 - tl) * b1[i] + (1 - sl) * tl * t0[i] + sl * tl * t1[i]);
    return (*f.surface)(uv[0], uv[1]);
  }

private:
  std::vector<Face> faces_;
};

} // namespace internal

// The sweep volume of detection `d` of the segmented mesh `model` with node counts `counts`
// (assign_sweep_intervals): caps on their faces' disk parameterizations, the target's u
// mirrored when its loops would turn the other way, linking faces on the unit square.
inline Brep_sweep_volume<Triangle_solid_kernel> make_triangle_sweep_volume(const Triangle_brep_model& model, const Sweep_detection& d,
                                                                          const std::vector<std::size_t>& counts) {
  using K = Triangle_solid_kernel;
  using Surface = Triangle_mesh_surface_3<K>;
  using Uv_side = internal::Triangle_uv_side;
  const Brep_view& view = model.view;
  const std::string solid = view.solid_name(d.solid);
  const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_surface, solid + ": " + m); };
  Brep_sweep_volume<K> result;
  auto& volume = result.volume;
  std::vector<std::vector<double>> arc_lengths(view.edges.size());
  for (std::size_t e = 0; e < view.edges.size(); ++e) {
    const auto& s = view.edges[e].samples;
    arc_lengths[e].assign(s.size(), 0.0);
    for (std::size_t k = 1; k < s.size(); ++k) arc_lengths[e][k] = arc_lengths[e][k - 1] + internal::norm(internal::sub(s[k], s[k - 1]));
  }
  const auto arc = std::make_shared<const std::vector<std::vector<double>>>(std::move(arc_lengths));
  const auto wrap = [&](std::size_t face, const std::string& what, auto make) {
    try {
      return make();
    } catch (const Sweep_error& e) {
      throw Sweep_error(e.code(), solid + ": " + view.face_name(face) + " cannot be parameterized as " + what + ": " + e.what());
    }
  };
  // A planar cap in its own plane (undistorted, as a CAD plane), a curved one on a disk.
  const auto cap_surface = [&](std::size_t face) {
    const Triangle_solid_mesh& m = model.faces[face].submesh;
    if (!view.faces[face].planar) return std::make_shared<const Surface>(wrap(face, "a cap", [&] { return Surface(m); }));
    K::Vector_3 normal(0, 0, 0);
    for (auto f : m.faces()) {
      const auto h = m.halfedge(f);
      normal = normal + CGAL::cross_product(m.point(m.target(h)) - m.point(m.source(h)),
                                            m.point(m.target(m.next(h))) - m.point(m.source(h)));
    }
    normal = normal / std::sqrt(normal.squared_length());
    const K::Vector_3 helper = std::abs(normal.x()) < 0.6 ? K::Vector_3(1, 0, 0) : K::Vector_3(0, 1, 0);
    K::Vector_3 e1 = CGAL::cross_product(helper, normal);
    e1 = e1 / std::sqrt(e1.squared_length());
    const K::Vector_3 e2 = CGAL::cross_product(normal, e1);  // e1 x e2 = normal: the face counter-clockwise
    std::vector<K::Point_2> uv;
    for (auto vertex : m.vertices()) {
      const K::Vector_3 p = m.point(vertex) - CGAL::ORIGIN;
      uv.emplace_back(p * e1, p * e2);
    }
    return std::make_shared<const Surface>(wrap(face, "a cap", [&] { return Surface(m, uv); }));
  };
  const auto source_surface = cap_surface(d.source), target_surface = cap_surface(d.target);

  const auto cap_loop = [&](const std::shared_ptr<const Surface>& surface, std::size_t face, std::size_t loop, const Logical_side& pieces) {
    const Uv_side side(model, arc, counts, surface, face, loop, pieces);
    std::vector<Uv_side::Uv> uv = side.node_uv();
    const auto e = side.end_uv();
    if (std::hypot(e[0] - uv.front()[0], e[1] - uv.front()[1]) > 1e-9)
      fail(view.face_name(face) + ", loop " + std::to_string(loop) + " does not close in (u,v)");
    return uv;
  };
  std::vector<std::vector<Uv_side::Uv>> source_uv, target_uv;
  for (std::size_t l = 0; l < d.source_loops.size(); ++l) {
    source_uv.push_back(cap_loop(source_surface, d.source, l, d.source_loops[l]));
    target_uv.push_back(cap_loop(target_surface, d.target, d.target_loop[l], d.target_loops[l]));
  }
  const auto area = [](const std::vector<Uv_side::Uv>& loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto &p = loop[i], &q = loop[(i + 1) % loop.size()];
      a += p[0] * q[1] - q[0] * p[1];
    }
    return a;
  };
  if (!(area(source_uv[0]) > 0)) fail("the source " + view.face_name(d.source) + "'s outer loop is not counter-clockwise in (u,v)");
  result.target_mirrored = area(target_uv[0]) < 0;
  const auto to_points = [](const std::vector<Uv_side::Uv>& uv, bool mirror) {
    std::vector<K::Point_2> p;
    for (const auto& q : uv) p.emplace_back(mirror ? -q[0] : q[0], q[1]);
    return p;
  };
  volume.source.surface = make_any_surface<K>(*source_surface);
  volume.target.surface = make_any_surface<K>(result.target_mirrored ? target_surface->mirrored() : *target_surface);
  for (std::size_t l = 0; l < source_uv.size(); ++l) {
    volume.source.loops.push_back(to_points(source_uv[l], false));
    volume.target.loops.push_back(to_points(target_uv[l], result.target_mirrored));
  }

  std::vector<std::vector<std::size_t>> piece_node(d.source_loops.size());
  for (std::size_t l = 0; l < d.source_loops.size(); ++l) {
    std::size_t n = 0;
    for (const Side_piece& p : d.source_loops[l]) {
      piece_node[l].push_back(n);
      n += counts.at(view.faces[d.source].loops[l].coedges[p.coedge].edge);
    }
  }
  if (d.source_four_sided && d.source_loops.size() == 1) {
    result.structured_source = true;
    for (int k = 0; k < 4; ++k) result.source_corner_nodes[k] = piece_node[0][d.source_corners[k]];
  }

  // Linking faces on the unit square, corners at their four end vertices.
  std::map<std::size_t, std::shared_ptr<const Surface>> square;
  const auto square_surface = [&](std::size_t face) {
    auto& s = square[face];
    if (!s) {
      const Four_sided_face q = four_sided_corners(view, face);
      if (!q.four_sided) fail(q.reason);
      std::array<std::size_t, 4> corners;
      for (int k = 0; k < 4; ++k) {
        const auto& c = view.faces[face].loops[0].coedges[q.corners[k]];
        const auto& vertices = model.faces[face].coedge_vertices[0][q.corners[k]];
        corners[k] = c.reversed ? vertices.back() : vertices.front();
      }
      s = std::make_shared<const Surface>(wrap(face, "a linking face", [&] { return Surface(model.faces[face].submesh, corners); }));
    }
    return s;
  };
  int layers = -1;
  result.columns.resize(d.chains.size());
  for (std::size_t l = 0; l < d.chains.size(); ++l) {
    volume.chain_starts.emplace_back();
    volume.sides.emplace_back();
    for (const Sweep_chain& chain : d.chains[l]) {
      volume.chain_starts[l].push_back(piece_node[l][chain.source_first]);
      std::vector<internal::Triangle_column_side::Face> faces;
      Brep_sweep_volume<K>::Column column;
      int level = 0;
      for (const Column_face& cf : chain.column) {
        internal::Triangle_column_side::Face f;
        f.surface = square_surface(cf.face);
        f.bottom = std::make_shared<const Uv_side>(model, arc, counts, f.surface, cf.face, 0, cf.bottom);
        f.top = std::make_shared<const Uv_side>(model, arc, counts, f.surface, cf.face, 0, cf.top);
        f.left = std::make_shared<const Uv_side>(model, arc, counts, f.surface, cf.face, 0, cf.left);
        f.right = std::make_shared<const Uv_side>(model, arc, counts, f.surface, cf.face, 0, cf.right);
        if (f.bottom->segments() != f.top->segments() || f.left->segments() != f.right->segments())
          fail(view.face_name(cf.face) + ": opposite sides have different node counts");
        column.faces.push_back(cf.face);
        column.first_level.push_back(level);
        level += int(f.left->segments());
        faces.push_back(std::move(f));
      }
      if (layers < 0) layers = level;
      if (level != layers) fail("the columns have " + std::to_string(layers) + " and " + std::to_string(level) + " layers");
      for (std::size_t j = 0; j < faces.size(); ++j) {
        faces[j].t0 = double(column.first_level[j]) / layers;
        faces[j].t1 = j + 1 < faces.size() ? double(column.first_level[j + 1]) / layers : 1.0;
      }
      const std::size_t segments = faces.front().bottom->segments();
      auto side = std::make_shared<const internal::Triangle_column_side>(std::move(faces));
      Linking_side_3<K> ls;
      ls.surface = Function_surface_3<K>([side](double s, double t) { return (*side)(s, t); },
                                         Parameter_domain<double>{0, 1, 0, 1});
      for (std::size_t i = 0; i <= segments; ++i) ls.source_s.push_back(double(i) / double(segments));
      ls.source_s.back() = 1;
      ls.target_s = ls.source_s;
      volume.sides[l].push_back(std::move(ls));
      result.columns[l].push_back(std::move(column));
    }
  }
  result.layers = layers;
  volume.levels = Level_distribution::uniform(layers);
  check_loop_correspondence<K>(volume.source.loops, volume.target.loops);
  return result;
}

namespace internal {

// One solid's sweep, found on the view where its curved rings (Triangle_brep_model::annular)
// are cut by seams, as linking faces, or on one where one or two of them stay whole, as caps.
// A ring that is a cap in some sweep is one: a whole ring is not four-sided, so only a sweep
// between it and a face with as many loops uses it, and a linking ring would be cut. A ring
// named as source or target stays whole, and its refusal is the whole view's.
struct Triangle_solid_sweep {
  Triangle_brep_model model;
  Sweep_detection detection;
};

inline Triangle_solid_sweep find_triangle_solid_sweep(Triangle_brep_model cut, const Triangle_solid_mesh& mesh,
                                                      const Triangle_brep_options& brep, const Sweep_detection_options& o) {
  const std::vector<std::size_t>& rings = cut.annular;
  std::vector<std::size_t> chosen;  // rings named as source or target: left whole in every try
  for (std::size_t f : rings)
    if (o.source_face == f || o.target_face == f) chosen.push_back(f);
  std::vector<std::vector<std::size_t>> whole;  // the faces to leave whole, tried in turn
  const auto consider = [&](std::vector<std::size_t> faces) {
    for (std::size_t f : chosen)
      if (std::find(faces.begin(), faces.end(), f) == faces.end()) return;
    whole.push_back(std::move(faces));
  };
  if (rings.size() <= 6) {
    for (std::size_t a = 0; a < rings.size(); ++a)
      for (std::size_t b = a + 1; b < rings.size(); ++b) consider({rings[a], rings[b]});
    for (std::size_t f : rings) consider({f});
  } else if (!chosen.empty()) {
    whole.push_back(chosen);
  }
  std::string refusal;  // of the first try, when a chosen ring is no cap
  for (const auto& faces : whole) {
    Triangle_brep_options b = brep;
    b.uncut_faces = faces;
    Triangle_brep_model m = make_triangle_brep(mesh, b);
    m.view.solids[0].id = cut.view.solids[0].id;  // the same faces: the segmentation does not depend on the seams
    for (std::size_t f = 0; f < m.view.faces.size(); ++f) m.view.faces[f].id = cut.view.faces[f].id;
    Sweep_candidates c = find_sweeps(m.view, 0, o);
    if (!c.sweeps.empty()) return {std::move(m), std::move(c.sweeps.front())};
    if (refusal.empty()) refusal = c.refusal;
  }
  if (!chosen.empty()) throw Sweep_error(Error_code::not_sweepable, refusal);
  Sweep_detection d = detect_sweep(cut.view, 0, o);
  return {std::move(cut), std::move(d)};
}

// The hexes, report and face groups of one closed component, whose view `cut` numbers its
// solid and faces as the whole mesh does (its faces from `first_face` on).
inline Cad_mesh_result mesh_triangle_component(const Triangle_brep_model& cut, const Triangle_solid_mesh& mesh,
                                               const Triangle_solid_options& options, double element_size,
                                               std::size_t first_face) {
  using K = Triangle_solid_kernel;
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Cad_mesh_result result;
  const auto start = Clock::now();
  Cad_solid_report report;
  report.solid = cut.view.solids[0].id;
  report.solid_volume = CGAL::Polygon_mesh_processing::volume(cut.mesh);
  const std::size_t faces = cut.view.faces.size();
  const auto local = [&](const std::optional<std::size_t>& f) {
    return f && *f >= first_face && *f < first_face + faces ? std::optional<std::size_t>(*f - first_face) : std::nullopt;
  };
  Sweep_detection_options o;
  o.source_face = local(options.source_face);
  o.target_face = local(options.target_face);
  o.direction = options.direction;
  const Triangle_solid_sweep found =
      find_triangle_solid_sweep(cut, mesh, Triangle_brep_options{options.feature_angle, {}}, o);
  const Triangle_brep_model& model = found.model;
  const Brep_view& view = model.view;
  const Sweep_detection& d = found.detection;
  report.seconds_detection = seconds_since(start);
  const auto interval_start = Clock::now();
  const std::vector<std::size_t> counts = assign_sweep_intervals(view, {d}, element_size, options.layers);
  result.seconds_intervals = seconds_since(interval_start);

  const auto meshing_start = Clock::now();
  const Brep_sweep_volume<K> v = make_triangle_sweep_volume(model, d, counts);
  Quad_mesh<K> source;
  try {
    if (v.structured_source)
      source = mesh_cap_structured<K>(v.volume.source.surface, v.volume.source.loops[0], v.source_corner_nodes);
    else
      source = mesh_cap_unstructured<K>(v.volume.source.surface, v.volume.source.loops, element_size);
  } catch (const Sweep_error& e) {
    std::ostringstream hint;
    hint << "the source " << view.face_name(d.source) << " cannot be meshed at element size " << element_size
         << " (a smaller one may help): " << e.what();
    throw Sweep_error(e.code(), hint.str());
  }
  auto swept = sweep<K>(v.volume, source, parameters::edge_nodes(Edge_nodes::parameter).threads(options.threads));
  report.seconds_meshing = seconds_since(meshing_start);

  const auto check_start = Clock::now();
  report.meshed = true;
  report.source_face = view.faces[d.source].id;
  report.target_face = view.faces[d.target].id;
  report.source_surface = view.faces[d.source].surface_type;
  report.target_surface = view.faces[d.target].surface_type;
  report.kind = d.kind;
  report.structured_source = v.structured_source;
  report.layers = v.layers;
  report.hexes = swept.mesh.hexes.size();
  report.quality = swept.report;
  // Boundary nodes against the triangles of the face that holds them.
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Triangle_solid_mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  std::map<std::size_t, std::unique_ptr<Tree>> trees;
  const auto distance_to = [&](std::size_t face, const K::Point_3& p) {
    auto& t = trees[face];
    if (!t) {
      const auto& m = model.faces[face].submesh;
      t = std::make_unique<Tree>(CGAL::faces(m).first, CGAL::faces(m).second, m);
    }
    return std::sqrt(t->squared_distance(p));
  };
  const auto on_face = internal::boundary_faces_on_brep_faces(swept.mesh, v, d);
  double worst = 0;
  for (const auto& [face, f] : on_face)
    for (int corner : outward_hex_faces[f.face])
      worst = std::max(worst, distance_to(face, swept.mesh.points[swept.mesh.hexes[f.hex][std::size_t(corner)]]));
  report.max_boundary_distance = worst;
  double volume = 0;
  for (const auto& h : swept.mesh.hexes) {
    std::array<K::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = swept.mesh.points[h[i]];
    volume += internal::trilinear_hex_volume(p);
  }
  report.mesh_volume = volume;
  report.seconds_checks = seconds_since(check_start);

  // One group per face of the segmentation, as for a CAD solid.
  auto& out = result.mesh;
  out = std::move(swept.mesh);
  out.boundary_groups.clear();
  std::map<std::size_t, std::vector<Hex_face>> by_face;
  for (const auto& [face, f] : on_face) by_face[face].push_back(f);
  for (auto& [face, fs] : by_face)
    out.boundary_groups.push_back(
        {"face_" + std::to_string(view.faces[face].id), Boundary_group::Kind::brep_face, std::move(fs)});
  result.solids.push_back(report);
  return result;
}

} // namespace internal

// Meshes the solids that the closed triangle mesh `mesh` bounds, one per connected component
// (disjoint solids in one file; one inside another, a cavity, is refused): segmentation,
// detection, intervals, caps, sweep(). The report is the CAD one, one solid per component in
// the order of their first triangles, their faces numbered by the segmentation one solid after
// the other (options.source_face and target_face name faces of one solid): boundary nodes'
// distance to the face's triangles, the hexes' volume against the enclosed volume; volume
// `solid_<k>` and groups `face_<n>` in the mesh. Throws Sweep_error: invalid_mesh for a mesh
// that bounds no solid, not_sweepable with the detection's reason.
inline Cad_mesh_result mesh_triangle_mesh_solid(const Triangle_solid_mesh& input, const Triangle_solid_options& options = {}) {
  using K = Triangle_solid_kernel;
  using Mesh = Triangle_solid_mesh;
  Cad_mesh_result result;
  result.format = "triangle mesh";
  Mesh mesh = input;
  mesh.collect_garbage();
  internal::check_closed_triangle_mesh(mesh);
  {
    const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    result.element_size = options.element_size > 0 ? options.element_size : diagonal / 20;
    if (!(result.element_size > 0) || !std::isfinite(result.element_size))
      throw Sweep_error(Error_code::invalid_argument, "the element size must be a positive number");
  }

  // The components as meshes of their own, in the order of their first triangles, their
  // vertices and triangles in the input's order (one component is the input itself).
  const auto [component, count] = internal::triangle_mesh_components(mesh);
  std::vector<Mesh> parts(count);
  {
    std::vector<Mesh::Vertex_index> vertex(mesh.number_of_vertices());
    for (auto v : mesh.vertices())
      vertex[std::size_t(v)] = parts[component[std::size_t(mesh.face(mesh.halfedge(v)))]].add_vertex(mesh.point(v));
    for (auto f : mesh.faces()) {
      std::array<Mesh::Vertex_index, 3> t;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = vertex[std::size_t(v)];
      parts[component[std::size_t(f)]].add_face(t[0], t[1], t[2]);
    }
  }
  // A component inside another bounds a cavity: the solid between them has two shells.
  if (count > 1)
    for (std::size_t a = 0; a < count; ++a) {
      const CGAL::Side_of_triangle_mesh<Mesh, K> inside(parts[a]);
      for (std::size_t b = 0; b < count; ++b)
        if (b != a && inside(parts[b].point(*parts[b].vertices().begin())) == CGAL::ON_BOUNDED_SIDE)
          throw Sweep_error(Error_code::invalid_mesh,
                            "triangle solid: component " + std::to_string(b) + " of " + std::to_string(count) + " (at " +
                                internal::point_to_string(parts[b].point(*parts[b].vertices().begin())) +
                                ") lies inside component " + std::to_string(a) +
                                ": a solid with a cavity is not sweepable (disjoint solids are meshed one by one)");
    }
  // A message about component c, which names it "solid <c>" or, segmented alone, "solid 0".
  const auto in_solid = [n = count](std::size_t c, const std::string& what) {
    const std::string name = "solid " + std::to_string(c) + " of " + std::to_string(n);
    for (const std::string& own : {"solid " + std::to_string(c), std::string("solid 0")})
      if (what.compare(0, own.size(), own) == 0) return name + what.substr(own.size());
    return name + ": " + what;
  };
  std::vector<Triangle_brep_model> models;
  std::vector<std::size_t> first_face{0};
  for (std::size_t c = 0; c < count; ++c) {
    try {
      models.push_back(make_triangle_brep(parts[c], Triangle_brep_options{options.feature_angle, {}}));
    } catch (const Sweep_error& e) {
      if (count == 1) throw;
      throw Sweep_error(e.code(), in_solid(c, e.what()));
    }
    Brep_view& view = models.back().view;
    view.solids[0].id = c;
    for (std::size_t f = 0; f < view.faces.size(); ++f) view.faces[f].id = first_face.back() + f;
    first_face.push_back(first_face.back() + view.faces.size());
  }
  const std::size_t faces = first_face.back();
  const auto solid_of = [&](std::size_t f) {
    return std::size_t(std::upper_bound(first_face.begin(), first_face.end(), f) - first_face.begin()) - 1;
  };
  for (const auto& face : {options.source_face, options.target_face})
    if (face && *face >= faces)
      throw Sweep_error(Error_code::invalid_argument, "there is no face " + std::to_string(*face) + "; the segmentation found " +
                                                          std::to_string(faces));
  if (options.source_face && options.target_face && solid_of(*options.source_face) != solid_of(*options.target_face))
    throw Sweep_error(Error_code::invalid_argument, "faces " + std::to_string(*options.source_face) + " and " +
                                                        std::to_string(*options.target_face) + " belong to different solids (" +
                                                        std::to_string(solid_of(*options.source_face)) + " and " +
                                                        std::to_string(solid_of(*options.target_face)) + ")");

  auto& out = result.mesh;
  for (std::size_t c = 0; c < count; ++c) {
    Cad_mesh_result part;
    try {
      part = internal::mesh_triangle_component(models[c], parts[c], options, result.element_size, first_face[c]);
    } catch (const Sweep_error& e) {
      if (count == 1) throw;
      throw Sweep_error(e.code(), in_solid(c, e.what()));
    }
    const auto node0 = std::uint32_t(out.points.size()), hex0 = std::uint32_t(out.hexes.size());
    out.points.insert(out.points.end(), part.mesh.points.begin(), part.mesh.points.end());
    out.node_level.insert(out.node_level.end(), part.mesh.node_level.begin(), part.mesh.node_level.end());
    for (auto h : part.mesh.hexes) {
      for (auto& i : h) i += node0;
      out.hexes.push_back(h);
    }
    out.hex_layer.insert(out.hex_layer.end(), part.mesh.hex_layer.begin(), part.mesh.hex_layer.end());
    out.hex_volume.insert(out.hex_volume.end(), part.mesh.hexes.size(), std::int32_t(c));
    for (auto& g : part.mesh.boundary_groups) {
      for (auto& f : g.faces) f.hex += hex0;
      out.boundary_groups.push_back(std::move(g));
    }
    out.volume_names.push_back("solid_" + std::to_string(c));
    result.solids.push_back(part.solids[0]);
    result.seconds_intervals += part.seconds_intervals;
  }
  result.quality = quality_report<K>(out);
  std::vector<Hex_face> outside;
  for (const auto& g : out.boundary_groups) outside.insert(outside.end(), g.faces.begin(), g.faces.end());
  result.boundary = check_boundary(out, outside);
  return result;
}

// Reads a closed triangle mesh from an OFF, STL, PLY or OBJ file (by extension). Coincident
// points are merged (STL repeats them per triangle); an edge that one triangle bounds, that
// more than two share, or that two walk the same way (inconsistent orientation) is refused
// with its vertices' positions: no repair.
inline Triangle_solid_mesh read_triangle_solid(const std::string& path) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = Triangle_solid_kernel::Point_3;
  std::vector<internal::Soup_point> soup_points;
  std::vector<std::vector<std::size_t>> polygons;
  internal::read_triangle_soup(path, soup_points, polygons);
  std::vector<Point> points;
  for (std::size_t i = 0; i < soup_points.size(); ++i) {
    const auto& p = soup_points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Sweep_error(Error_code::invalid_mesh, "'" + path + "': vertex " + std::to_string(i) + " has a NaN or infinite co-ordinate");
    points.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto& polygon : polygons)
    for (std::size_t i : polygon)
      if (i >= points.size())
        throw Sweep_error(Error_code::invalid_mesh, "'" + path + "': a face refers to vertex " + std::to_string(i) + ", which does not exist");
  PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  const auto where = [&](std::size_t a, std::size_t b) {
    return "the edge from vertex " + std::to_string(a) + " " + internal::point_to_string(points[a]) + " to vertex " +
           std::to_string(b) + " " + internal::point_to_string(points[b]);
  };
  const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_mesh, "'" + path + "': " + m); };
  std::map<std::pair<std::size_t, std::size_t>, std::array<int, 2>> uses;  // (min, max) -> walked min->max, max->min
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    if (p.size() != 3) fail("polygon " + std::to_string(f) + " has " + std::to_string(p.size()) + " vertices; only triangles are accepted");
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = p[k], b = p[(k + 1) % 3];
      if (a == b) fail("triangle " + std::to_string(f) + " at " + internal::point_to_string(points[a]) + " has two equal corners");
      ++uses[{std::min(a, b), std::max(a, b)}][a < b ? 0 : 1];
    }
  }
  for (const auto& [e, n] : uses) {
    if (n[0] + n[1] == 1) fail("the surface is open: " + where(e.first, e.second) + " bounds one triangle only");
    if (n[0] + n[1] > 2) fail("the surface is non-manifold: " + where(e.first, e.second) + " bounds " + std::to_string(n[0] + n[1]) + " triangles");
    if (n[0] != 1) fail("the triangles are not consistently oriented: two walk " + where(e.first, e.second) + " the same way");
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    fail("the surface is non-manifold at a vertex (the triangles around it form several fans)");
  Triangle_solid_mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

} // namespace Sweep_mesher_3

#endif
