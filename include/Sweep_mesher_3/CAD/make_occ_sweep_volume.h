// SPDX-License-Identifier: GPL-3.0-or-later
// The Sweep_volume_3 of a detected sweep of an OpenCASCADE solid: every edge's nodes by arc
// length (shared by all faces that use the edge), the caps' loops from their faces' pcurves,
// and each column of linking faces as one linking side: on face j of the column, transfinite
// interpolation in the face's own (u,v) between its four sides' pcurves, then the face's
// surface, so that every node lies on its face; t maps piecewise onto the column's faces, and
// s and t count nodes along the sides, so that rows meet every edge at its nodes.
#ifndef SWEEP_MESHER_3_CAD_MAKE_OCC_SWEEP_VOLUME_H
#define SWEEP_MESHER_3_CAD_MAKE_OCC_SWEEP_VOLUME_H

#include <Sweep_mesher_3/CAD/internal/before_opencascade.h>
#include <Sweep_mesher_3/Brep_sweep_result.h>
#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/sweep_detection.h>
#include <Sweep_mesher_3/CAD/Occ_face_surface_3.h>
#include <Sweep_mesher_3/CAD/make_occ_brep_view.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

// The nodes of one edge: a dense table of the edge's parameter against arc length, and the
// parameters of its count + 1 nodes, equally spaced in arc length from its first vertex.
struct Occ_edge_nodes {
  std::size_t count = 0;
  double first = 0, last = 0, length = 0;
  std::vector<double> w, arc;  // the table
  std::vector<double> nodes;

  // The parameter at `fraction` of the arc length from the edge's first vertex; a degenerate
  // edge's parameter runs linearly.
  double parameter_at(double fraction) const {
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (!(length > 0)) return first + fraction * (last - first);
    const double s = fraction * length;
    const auto it = std::lower_bound(arc.begin(), arc.end(), s);
    if (it == arc.begin()) return w.front();
    if (it == arc.end()) return w.back();
    const std::size_t j = std::size_t(it - arc.begin());
    const double a = (s - arc[j - 1]) / (arc[j] - arc[j - 1]);
    return w[j - 1] + a * (w[j] - w[j - 1]);
  }
};

// The nodes of every edge whose count is positive (counts: assign_sweep_intervals).
inline std::vector<Occ_edge_nodes> make_occ_edge_nodes(const Occ_brep_model& model, const std::vector<std::size_t>& counts) {
  std::vector<Occ_edge_nodes> result(model.edges.size());
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    if (counts.at(e) == 0) continue;
    Occ_edge_nodes& n = result[e];
    n.count = counts[e];
    const TopoDS_Edge& edge = model.edges[e];
    BRep_Tool::Range(edge, n.first, n.last);
    if (!BRep_Tool::Degenerated(edge)) {
      const BRepAdaptor_Curve curve(edge);
      const int samples = 1024;
      n.w.resize(samples + 1);
      n.arc.assign(samples + 1, 0.0);
      gp_Pnt previous;
      for (int k = 0; k <= samples; ++k) {
        n.w[k] = n.first + (n.last - n.first) * k / samples;
        const gp_Pnt p = curve.Value(n.w[k]);
        if (k > 0) n.arc[k] = n.arc[k - 1] + p.Distance(previous);
        previous = p;
      }
      n.length = n.arc.back();
    }
    for (std::size_t i = 0; i <= n.count; ++i) n.nodes.push_back(n.parameter_at(double(i) / double(n.count)));
    n.nodes.front() = n.first;
    n.nodes.back() = n.last;
  }
  return result;
}

namespace internal {

// A logical side of a face as a curve in the face's (u,v). Its parameter counts nodes: node j
// of its N is at j / N, and between two nodes it runs by arc length in space. So every face
// that holds an edge meets the edge's nodes at the same parameters, whichever edges make up
// its side (a side of several edges, a neighbour's side split differently).
class Occ_uv_side {
public:
  Occ_uv_side(const Occ_brep_model& model, const std::vector<Occ_edge_nodes>& nodes, std::size_t face,
              std::size_t loop, const Logical_side& side) {
    for (const Side_piece& p : side) {
      const TopoDS_Edge& coedge = model.coedges[face][loop][p.coedge];
      Piece piece;
      double first, last;
      piece.pcurve = BRep_Tool::CurveOnSurface(coedge, model.faces[face], first, last);
      const std::size_t e = model.view.faces[face].loops[loop].coedges[p.coedge].edge;
      piece.edge = &nodes.at(e);
      if (piece.edge->count == 0)
        throw Sweep_error(Error_code::invalid_argument, "edge " + std::to_string(e) + " has no nodes");
      piece.forward = (coedge.Orientation() == TopAbs_REVERSED) == p.backward;
      piece.first_node = segments_;
      segments_ += piece.edge->count;
      pieces_.push_back(piece);
    }
  }

  std::size_t segments() const { return segments_; }

  gp_Pnt2d operator()(double sigma) const {
    const double x = std::clamp(sigma, 0.0, 1.0) * double(segments_);
    std::size_t k = 0;
    while (k + 1 < pieces_.size() && x > double(pieces_[k + 1].first_node)) ++k;
    const Piece& p = pieces_[k];
    const double local = std::clamp((x - double(p.first_node)) / double(p.edge->count), 0.0, 1.0);
    return p.pcurve->Value(p.edge->parameter_at(p.forward ? local : 1 - local));
  }

  // The (u,v) of its nodes but the last, at the edges' node parameters.
  std::vector<gp_Pnt2d> node_uv() const {
    std::vector<gp_Pnt2d> uv;
    for (const Piece& p : pieces_)
      for (std::size_t j = 0; j < p.edge->count; ++j)
        uv.push_back(p.pcurve->Value(p.edge->nodes[p.forward ? j : p.edge->count - j]));
    return uv;
  }
  gp_Pnt2d end_uv() const {
    const Piece& p = pieces_.back();
    return p.pcurve->Value(p.forward ? p.edge->nodes.back() : p.edge->nodes.front());
  }

private:
  struct Piece {
    Handle(Geom2d_Curve) pcurve;
    const Occ_edge_nodes* edge = nullptr;
    bool forward = true;
    std::size_t first_node = 0;
  };
  std::vector<Piece> pieces_;
  std::size_t segments_ = 0;
};

// One linking side over a column of faces: face j takes t in [t0, t1], the levels it spans, as
// its own parameter from 0 to 1 along its left and right sides; s is the node parameter along
// its bottom and top sides, so that rows fall on the nodes of every edge they meet.
class Occ_column_side {
public:
  struct Face {
    std::size_t face;
    std::shared_ptr<const BRepAdaptor_Surface> surface;
    std::shared_ptr<const Occ_uv_side> bottom, top, left, right;
    double t0 = 0, t1 = 1;
  };

  explicit Occ_column_side(std::vector<Face> faces) : faces_(std::move(faces)) {}

  // The face's (u,v) at the side's (s,t): transfinite interpolation (Coons) of its four sides.
  gp_Pnt2d uv(double s, double t, std::size_t& j) const {
    j = 0;
    while (j + 1 < faces_.size() && t >= faces_[j + 1].t0) ++j;
    const Face& f = faces_[j];
    const double tl = std::clamp((t - f.t0) / (f.t1 - f.t0), 0.0, 1.0);
    const double sl = std::clamp(s, 0.0, 1.0);
    const gp_Pnt2d b = (*f.bottom)(sl), tp = (*f.top)(sl), l = (*f.left)(tl), r = (*f.right)(tl);
    const gp_Pnt2d b0 = (*f.bottom)(0), b1 = (*f.bottom)(1), t0 = (*f.top)(0), t1 = (*f.top)(1);
    const double x = (1 - tl) * b.X() + tl * tp.X() + (1 - sl) * l.X() + sl * r.X() -
                     ((1 - sl) * (1 - tl) * b0.X() + sl * (1 - tl) * b1.X() + (1 - sl) * tl * t0.X() + sl * tl * t1.X());
    const double y = (1 - tl) * b.Y() + tl * tp.Y() + (1 - sl) * l.Y() + sl * r.Y() -
                     ((1 - sl) * (1 - tl) * b0.Y() + sl * (1 - tl) * b1.Y() + (1 - sl) * tl * t0.Y() + sl * tl * t1.Y());
    return gp_Pnt2d(x, y);
  }

  gp_Pnt operator()(double s, double t) const {
    std::size_t j;
    const gp_Pnt2d p = uv(s, t, j);
    return faces_[j].surface->Value(p.X(), p.Y());
  }

private:
  std::vector<Face> faces_;
};

inline double uv_extent(const TopoDS_Face& face) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  return std::max({u1 - u0, v1 - v0, 1e-300});
}

} // namespace internal

// What make_occ_sweep_volume builds besides the volume (Brep_sweep_result.h).
template <class Kernel>
using Occ_sweep_volume = Brep_sweep_volume<Kernel>;

// The sweep volume of detection `d` of `model` with the edges' nodes `nodes`. The source cap
// keeps its face's (u,v); the target's u is mirrored when its loops would run the other way.
template <class Kernel>
Occ_sweep_volume<Kernel> make_occ_sweep_volume(const Occ_brep_model& model, const Sweep_detection& d,
                                               const std::vector<Occ_edge_nodes>& nodes) {
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  const Brep_view& view = model.view;
  const std::string solid = view.solid_name(d.solid);
  const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_surface, solid + ": " + m); };
  Occ_sweep_volume<Kernel> result;
  auto& volume = result.volume;

  // The caps' loops in (u,v), checked to close: a pcurve off by a period would not.
  const auto cap_loop = [&](std::size_t face, std::size_t loop, const Logical_side& pieces) {
    const internal::Occ_uv_side side(model, nodes, face, loop, pieces);
    std::vector<gp_Pnt2d> uv = side.node_uv();
    const double gap = side.end_uv().Distance(uv.front());
    if (gap > 1e-6 * internal::uv_extent(model.faces[face]))
      fail(view.face_name(face) + ", loop " + std::to_string(loop) + " does not close in (u,v) (a gap of " +
           std::to_string(gap) + ")");
    return uv;
  };
  std::vector<std::vector<gp_Pnt2d>> source_uv, target_uv;
  for (std::size_t l = 0; l < d.source_loops.size(); ++l) {
    source_uv.push_back(cap_loop(d.source, l, d.source_loops[l]));
    target_uv.push_back(cap_loop(d.target, d.target_loop[l], d.target_loops[l]));
  }
  const auto area = [](const std::vector<gp_Pnt2d>& loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const gp_Pnt2d& p = loop[i];
      const gp_Pnt2d& q = loop[(i + 1) % loop.size()];
      a += p.X() * q.Y() - q.X() * p.Y();
    }
    return a;
  };
  if (!(area(source_uv[0]) > 0)) fail("the source " + view.face_name(d.source) + "'s outer loop is not counter-clockwise in (u,v)");
  result.target_mirrored = area(target_uv[0]) < 0;
  const auto to_points = [](const std::vector<gp_Pnt2d>& uv, bool mirror) {
    std::vector<Point_2> p;
    for (const auto& q : uv) p.emplace_back(FT(mirror ? -q.X() : q.X()), FT(q.Y()));
    return p;
  };
  volume.source.surface = make_any_surface<Kernel>(Occ_face_surface_3<Kernel>(model.faces[d.source]));
  volume.target.surface = make_any_surface<Kernel>(Occ_face_surface_3<Kernel>(model.faces[d.target], result.target_mirrored));
  for (std::size_t l = 0; l < source_uv.size(); ++l) {
    volume.source.loops.push_back(to_points(source_uv[l], false));
    volume.target.loops.push_back(to_points(target_uv[l], result.target_mirrored));
  }

  // The node index of every source piece's first node.
  std::vector<std::vector<std::size_t>> piece_node(d.source_loops.size());
  for (std::size_t l = 0; l < d.source_loops.size(); ++l) {
    std::size_t n = 0;
    for (const Side_piece& p : d.source_loops[l]) {
      piece_node[l].push_back(n);
      n += nodes.at(view.faces[d.source].loops[l].coedges[p.coedge].edge).count;
    }
  }
  if (d.source_four_sided && d.source_loops.size() == 1) {
    result.structured_source = true;
    for (int k = 0; k < 4; ++k) result.source_corner_nodes[k] = piece_node[0][d.source_corners[k]];
  }

  // The linking sides.
  int layers = -1;
  result.columns.resize(d.chains.size());
  for (std::size_t l = 0; l < d.chains.size(); ++l) {
    volume.chain_starts.emplace_back();
    volume.sides.emplace_back();
    for (const Sweep_chain& chain : d.chains[l]) {
      volume.chain_starts[l].push_back(piece_node[l][chain.source_first]);
      std::vector<internal::Occ_column_side::Face> faces;
      typename Occ_sweep_volume<Kernel>::Column column;
      int level = 0;
      for (const Column_face& cf : chain.column) {
        internal::Occ_column_side::Face f;
        f.face = cf.face;
        f.surface = std::make_shared<const BRepAdaptor_Surface>(model.faces[cf.face], true);
        f.bottom = std::make_shared<const internal::Occ_uv_side>(model, nodes, cf.face, 0, cf.bottom);
        f.top = std::make_shared<const internal::Occ_uv_side>(model, nodes, cf.face, 0, cf.top);
        f.left = std::make_shared<const internal::Occ_uv_side>(model, nodes, cf.face, 0, cf.left);
        f.right = std::make_shared<const internal::Occ_uv_side>(model, nodes, cf.face, 0, cf.right);
        const std::string name = view.face_name(cf.face);
        if (f.bottom->segments() != f.top->segments() || f.left->segments() != f.right->segments())
          fail(name + ": opposite sides have different node counts");
        // The four sides must meet at the face's corners in (u,v).
        const double tol = 1e-6 * internal::uv_extent(model.faces[cf.face]);
        if ((*f.bottom)(0).Distance((*f.left)(0)) > tol || (*f.bottom)(1).Distance((*f.right)(0)) > tol ||
            (*f.top)(0).Distance((*f.left)(1)) > tol || (*f.top)(1).Distance((*f.right)(1)) > tol)
          fail(name + ": its logical sides do not meet at its corners in (u,v)");
        column.faces.push_back(cf.face);
        column.first_level.push_back(level);
        level += int(f.left->segments());
        faces.push_back(std::move(f));
      }
      if (layers < 0) layers = level;
      if (level != layers)
        fail("the columns have " + std::to_string(layers) + " and " + std::to_string(level) + " layers");
      for (std::size_t j = 0; j < faces.size(); ++j) {
        faces[j].t0 = double(column.first_level[j]) / layers;
        faces[j].t1 = j + 1 < faces.size() ? double(column.first_level[j + 1]) / layers : 1.0;
      }
      const std::size_t segments = faces.front().bottom->segments();
      auto side = std::make_shared<const internal::Occ_column_side>(std::move(faces));
      Linking_side_3<Kernel> ls;
      ls.surface = Function_surface_3<Kernel>(
          [side](const FT& s, const FT& t) {
            const gp_Pnt p = (*side)(CGAL::to_double(s), CGAL::to_double(t));
            return Point_3(FT(p.X()), FT(p.Y()), FT(p.Z()));
          },
          Parameter_domain<FT>{FT(0), FT(1), FT(0), FT(1)});
      // Node i of the chain at s = i / n at both ends (the sides' node parameters).
      for (std::size_t i = 0; i <= segments; ++i) ls.source_s.push_back(FT(double(i)) / FT(double(segments)));
      ls.source_s.back() = FT(1);
      ls.target_s = ls.source_s;
      volume.sides[l].push_back(std::move(ls));
      result.columns[l].push_back(std::move(column));
    }
  }
  result.layers = layers;
  volume.levels = Level_distribution::uniform(layers);
  check_loop_correspondence<Kernel>(volume.source.loops, volume.target.loops);
  return result;
}

} // namespace Sweep_mesher_3

#endif
