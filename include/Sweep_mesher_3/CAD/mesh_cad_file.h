// SPDX-License-Identifier: GPL-3.0-or-later
// The CAD entry point: a STEP or BREP file (or an OpenCASCADE shape) meshed solid by solid by
// one-to-one sweeps found automatically, each solid its own volume group, the solids glued
// where they touch so that their meshes conform across shared faces; with a report per solid
// (source and target, sweep kind, quality, distance of boundary nodes from their faces, mesh
// volume against the solid's) and the reason for every solid that cannot be swept.
#ifndef SWEEP_MESHER_3_CAD_MESH_CAD_FILE_H
#define SWEEP_MESHER_3_CAD_MESH_CAD_FILE_H

#include <Sweep_mesher_3/CAD/internal/before_opencascade.h>
#include <Sweep_mesher_3/Brep_sweep_result.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/sweep_detection.h>
#include <Sweep_mesher_3/sweep_intervals.h>
#include <Sweep_mesher_3/CAD/make_occ_brep_view.h>
#include <Sweep_mesher_3/CAD/make_occ_sweep_volume.h>
#include <Sweep_mesher_3/CAD/read_cad_file.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace Sweep_mesher_3 {


namespace internal {

// The shape with coincident faces of different solids made one (OpenCASCADE's general fuse),
// and for every face and solid of it the index of the one it comes from in the input.
struct Glued_shape {
  TopoDS_Shape shape;
  std::vector<std::size_t> face_id, solid_id;
  bool glued = false;
};

inline Glued_shape glue_solids(const TopoDS_Shape& shape) {
  Glued_shape result;
  result.shape = shape;
  TopTools_IndexedMapOfShape faces, solids;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  const auto identity = [&](const TopoDS_Shape& s) {
    TopTools_IndexedMapOfShape f, v;
    TopExp::MapShapes(s, TopAbs_FACE, f);
    TopExp::MapShapes(s, TopAbs_SOLID, v);
    result.face_id.resize(std::size_t(f.Extent()));
    result.solid_id.resize(std::size_t(v.Extent()));
    for (std::size_t i = 0; i < result.face_id.size(); ++i) result.face_id[i] = i;
    for (std::size_t i = 0; i < result.solid_id.size(); ++i) result.solid_id[i] = i;
  };
  identity(shape);
  if (solids.Extent() < 2) return result;
  TopTools_ListOfShape arguments;
  for (int i = 1; i <= solids.Extent(); ++i) arguments.Append(solids(i));
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  BRepAlgoAPI_BuilderAlgo builder;
  builder.SetArguments(arguments);
  builder.SetRunParallel(false);
  builder.SetFuzzyValue(1e-9 * std::sqrt(box.SquareExtent()));
  try {
    builder.Build();
  } catch (const Standard_Failure&) {
    return result;  // unglued: the solids are meshed as they are
  }
  if (!builder.IsDone() || builder.HasErrors()) return result;
  TopTools_IndexedMapOfShape new_faces, new_solids;
  TopExp::MapShapes(builder.Shape(), TopAbs_FACE, new_faces);
  TopExp::MapShapes(builder.Shape(), TopAbs_SOLID, new_solids);
  if (new_solids.Extent() != solids.Extent()) return result;  // overlapping solids were split
  const auto origins = [&](const TopTools_IndexedMapOfShape& before, const TopTools_IndexedMapOfShape& after) {
    std::vector<std::size_t> id(std::size_t(after.Extent()), std::numeric_limits<std::size_t>::max());
    for (int i = 1; i <= before.Extent(); ++i) {
      const TopTools_ListOfShape& modified = builder.Modified(before(i));
      std::vector<int> images;
      if (modified.IsEmpty() && !builder.IsDeleted(before(i))) images.push_back(after.FindIndex(before(i)));
      for (auto it = modified.begin(); it != modified.end(); ++it) images.push_back(after.FindIndex(*it));
      for (int k : images)
        if (k > 0) id[std::size_t(k - 1)] = std::min(id[std::size_t(k - 1)], std::size_t(i - 1));
    }
    return id;
  };
  std::vector<std::size_t> face_id = origins(faces, new_faces), solid_id = origins(solids, new_solids);
  for (auto* ids : {&face_id, &solid_id})
    for (std::size_t i = 0; i < ids->size(); ++i)
      if ((*ids)[i] == std::numeric_limits<std::size_t>::max()) return result;  // no history: keep the input
  result.shape = builder.Shape();
  result.face_id = std::move(face_id);
  result.solid_id = std::move(solid_id);
  result.glued = new_faces.Extent() < faces.Extent();
  if (!result.glued) {  // nothing touched: the input, with its own numbering
    result.shape = shape;
    identity(shape);
  }
  return result;
}


// The distance of a point from a trimmed face: its projection on the face's surface (searched
// from the previous point's, as boundary nodes come in rows) when that falls inside the face,
// otherwise the exact distance to the face (BRepExtrema).
class Face_distance {
public:
  explicit Face_distance(const TopoDS_Face& face)
    : face_(face), surface_(BRep_Tool::Surface(face)), inside_(face, BRep_Tool::Tolerance(face)) {
    BRepTools::UVBounds(face, u0_, u1_, v0_, v1_);
  }
  double operator()(const gp_Pnt& p) {
    previous_ = started_ ? surface_.NextValueOfUV(previous_, p, 1e-12) : surface_.ValueOfUV(p, 1e-12);
    started_ = true;
    const double gap = surface_.Gap();
    // A periodic surface may answer a period away from the face's range.
    gp_Pnt2d uv = previous_;
    const Handle(Geom_Surface)& s = surface_.Surface();
    if (s->IsUPeriodic()) uv.SetX(into_range(uv.X(), u0_, u1_, s->UPeriod()));
    if (s->IsVPeriodic()) uv.SetY(into_range(uv.Y(), v0_, v1_, s->VPeriod()));
    const TopAbs_State state = inside_.Perform(uv);
    if (state == TopAbs_IN || state == TopAbs_ON) return gap;
    BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(p).Vertex(), face_);
    return d.IsDone() && d.NbSolution() > 0 ? d.Value() : std::numeric_limits<double>::infinity();
  }

private:
  static double into_range(double x, double lo, double hi, double period) {
    const double slack = 1e-9 * period;
    while (x < lo - slack) x += period;
    while (x > hi + slack) x -= period;
    return x;
  }
  TopoDS_Face face_;
  ShapeAnalysis_Surface surface_;
  BRepTopAdaptor_FClass2d inside_;
  double u0_ = 0, u1_ = 0, v0_ = 0, v1_ = 0;
  gp_Pnt2d previous_;
  bool started_ = false;
};

// A copy of a cap mesh in its face's own (u,v) with its quads counter-clockwise there: the
// mesh of a mirrored target is mirrored back and its quads turned.
template <class Kernel>
Quad_mesh<Kernel> cap_mesh_in_face_uv(const Quad_mesh<Kernel>& mesh, bool mirrored) {
  using Vertex = typename Quad_mesh<Kernel>::Vertex_index;
  const auto uv = uv_map<Kernel>(mesh);
  Quad_mesh<Kernel> out;
  auto out_uv = uv_map<Kernel>(out);
  std::vector<Vertex> map(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (Vertex v : mesh.vertices()) {
    map[std::size_t(v)] = out.add_vertex(mesh.point(v));
    const auto& p = uv[v];
    out_uv[map[std::size_t(v)]] = mirrored ? typename Kernel::Point_2(-p.x(), p.y()) : p;
  }
  for (auto f : mesh.faces()) {
    std::vector<Vertex> q;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) q.push_back(map[std::size_t(v)]);
    if (mirrored) std::reverse(q.begin(), q.end());
    out.add_face(q);
  }
  return out;
}


inline std::string join_ids(const std::vector<std::size_t>& ids) {
  std::string s;
  for (std::size_t i : ids) s += (s.empty() ? "" : ", ") + std::to_string(i);
  return s;
}

} // namespace internal

// Meshes every solid of `shape` (or options.solid) whose lengths are in `length_unit`.
inline Cad_mesh_result mesh_cad_shape(const TopoDS_Shape& input, const Cad_mesh_options& options = {},
                                      const std::string& length_unit = "") {
  using K = Cad_kernel;
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Cad_mesh_result result;
  result.length_unit = length_unit;

  const internal::Glued_shape glued = internal::glue_solids(input);
  result.glued = glued.glued;
  Occ_brep_model model = make_occ_brep_view(glued.shape);
  Brep_view& view = model.view;
  for (std::size_t f = 0; f < view.faces.size(); ++f) view.faces[f].id = glued.face_id[f];
  for (std::size_t s = 0; s < view.solids.size(); ++s) view.solids[s].id = glued.solid_id[s];
  const std::size_t solids = view.solids.size();
  if (solids == 0) throw Sweep_error(Error_code::invalid_argument, "the shape holds no solid");
  // Solids in the file's order: position p holds the view's solid by_file[p].
  std::vector<std::size_t> by_file(solids);
  for (std::size_t s = 0; s < solids; ++s) by_file[s] = s;
  std::sort(by_file.begin(), by_file.end(), [&](std::size_t a, std::size_t b) { return glued.solid_id[a] < glued.solid_id[b]; });
  if (options.solid && *options.solid >= solids)
    throw Sweep_error(Error_code::invalid_argument, "there is no solid " + std::to_string(*options.solid) + "; the file holds " +
                                                        std::to_string(solids));
  const auto view_face = [&](std::size_t id) {
    for (std::size_t f = 0; f < view.faces.size(); ++f)
      if (view.faces[f].id == id) return f;
    throw Sweep_error(Error_code::invalid_argument, "there is no face " + std::to_string(id) + "; the file holds " +
                                                        std::to_string(glued.face_id.empty() ? 0 : *std::max_element(glued.face_id.begin(), glued.face_id.end()) + 1));
  };
  std::optional<std::size_t> source_face, target_face;
  if (options.source_face) source_face = view_face(*options.source_face);
  if (options.target_face) target_face = view_face(*options.target_face);

  std::vector<std::size_t> wanted;  // view solids, in the file's order
  for (std::size_t p = 0; p < solids; ++p)
    if (!options.solid || *options.solid == p) wanted.push_back(by_file[p]);
  std::vector<Cad_solid_report> reports(solids);
  for (std::size_t s = 0; s < solids; ++s) reports[s].solid = glued.solid_id[s];
  for (std::size_t s : wanted) {
    GProp_GProps props;
    BRepGProp::VolumeProperties(model.solids[s], props);
    reports[s].solid_volume = std::abs(props.Mass());
  }

  // Element size from the meshed solids' extent.
  {
    Bnd_Box box;
    for (std::size_t s : wanted) BRepBndLib::Add(model.solids[s], box, false);
    result.element_size = options.element_size > 0 ? options.element_size : std::sqrt(box.SquareExtent()) / 20;
    if (!(result.element_size > 0) || !std::isfinite(result.element_size))
      throw Sweep_error(Error_code::invalid_argument, "the element size must be a positive number");
  }

  // Detection per solid. The choice of faces goes to options.solid, or else to the solids that
  // hold the source face (the target face without one); the direction to every solid.
  std::vector<Sweep_candidates> candidates(solids);
  for (std::size_t s : wanted) {
    const auto start = Clock::now();
    const auto& faces = view.solids[s].faces;
    const auto holds = [&](const std::optional<std::size_t>& f) { return f && std::count(faces.begin(), faces.end(), *f) > 0; };
    Sweep_detection_options o;
    if (options.solid || holds(source_face) || (!source_face && holds(target_face))) {
      o.source_face = source_face;
      o.target_face = target_face;
    }
    o.direction = options.direction;
    try {
      candidates[s] = find_sweeps(view, s, o);
    } catch (const Sweep_error& e) {
      candidates[s].refusal = e.what();
    }
    reports[s].seconds_detection = seconds_since(start);
  }

  // One sweep per solid, so that a face two solids share is a linking face of both or a cap
  // of both, and a shared cap is the source of the solid meshed second (it reuses the mesh).
  std::vector<std::vector<std::size_t>> solids_of_face(view.faces.size());
  for (std::size_t s : wanted)
    for (std::size_t f : view.solids[s].faces) solids_of_face[f].push_back(s);
  enum class Role { none, cap, linking };
  std::vector<Role> role(view.faces.size(), Role::none);
  std::vector<std::optional<Sweep_detection>> chosen(solids);
  // The order: through each group of touching solids, always the reached solid with the fewest
  // sweeps next, so that the most constrained ones choose first.
  std::vector<std::size_t> order, group(solids, 0);  // group: the solids that touch, by shared faces
  std::size_t groups = 0;
  {
    const auto fewer = [&](std::size_t a, std::size_t b) {
      return std::make_pair(candidates[a].sweeps.size(), a) > std::make_pair(candidates[b].sweeps.size(), b);
    };
    std::vector<std::size_t> seeds = wanted;
    std::sort(seeds.begin(), seeds.end(), [&](std::size_t a, std::size_t b) { return fewer(b, a); });
    std::vector<bool> queued(solids, false);
    for (std::size_t seed : seeds) {
      if (queued[seed]) continue;
      std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(fewer)> queue(fewer);
      queue.push(seed);
      queued[seed] = true;
      while (!queue.empty()) {
        const std::size_t s = queue.top();
        queue.pop();
        order.push_back(s);
        group[s] = groups;
        for (std::size_t f : view.solids[s].faces)
          for (std::size_t t : solids_of_face[f])
            if (!queued[t]) { queued[t] = true; queue.push(t); }
      }
      ++groups;
    }
  }
  for (std::size_t s : order) {
    auto& c = candidates[s];
    if (c.sweeps.empty()) {
      reports[s].refusal = c.refusal;
      continue;
    }
    for (auto& d : c.sweeps) {
      bool fits = true;
      for (std::size_t f : view.solids[s].faces) {
        if (role[f] == Role::none) continue;
        const bool cap = f == d.source || f == d.target;
        fits = fits && (role[f] == Role::cap) == cap && (!cap || f == d.source);
      }
      if (fits) { chosen[s] = d; break; }
    }
    if (!chosen[s]) {
      std::vector<std::size_t> shared;
      for (std::size_t f : view.solids[s].faces)
        if (role[f] != Role::none) shared.push_back(view.faces[f].id);
      reports[s].refusal = view.solid_name(s) + ": none of its sweeps agrees with the solids it touches on faces " +
                           internal::join_ids(shared) + " (a shared face must be a cap of both or a linking face of both, "
                           "and a solid cannot take both its caps from other solids)";
      continue;
    }
    for (std::size_t f : view.solids[s].faces)
      role[f] = (f == chosen[s]->source || f == chosen[s]->target) ? Role::cap : Role::linking;
  }

  // Intervals for all chosen sweeps together: shared edges get one count. When they cannot
  // agree, each group of touching solids on its own, so that one group's conflict refuses that
  // group only.
  std::vector<std::size_t> counts;
  {
    const auto start = Clock::now();
    const auto sweeps_of = [&](std::size_t g) {
      std::vector<Sweep_detection> sweeps;
      for (std::size_t s : order)
        if (chosen[s] && (g == groups || group[s] == g)) sweeps.push_back(*chosen[s]);
      return sweeps;
    };
    try {
      counts = assign_sweep_intervals(view, sweeps_of(groups), result.element_size, options.layers);
    } catch (const Sweep_error&) {
      counts.assign(view.edges.size(), 0);
      for (std::size_t g = 0; g < groups; ++g) {
        try {
          const auto c = assign_sweep_intervals(view, sweeps_of(g), result.element_size, options.layers);
          for (std::size_t e = 0; e < c.size(); ++e)
            if (c[e] > 0) counts[e] = c[e];
        } catch (const Sweep_error& e) {
          for (std::size_t s : order)
            if (chosen[s] && group[s] == g) {
              reports[s].refusal = e.what();
              chosen[s].reset();
            }
        }
      }
    }
    result.seconds_intervals = seconds_since(start);
  }
  std::vector<Occ_edge_nodes> nodes;
  if (!counts.empty()) try {
    nodes = make_occ_edge_nodes(model, counts);
  } catch (const Standard_Failure& e) {
    throw Sweep_error(Error_code::invalid_surface, std::string("OpenCASCADE failed on the edges' nodes: ") + e.GetMessageString());
  }

  // Meshing, in the order chosen; cap meshes kept in their faces' own (u,v) for reuse.
  std::map<std::size_t, Quad_mesh<K>> cap_meshes;
  std::vector<Hex_mesh<K::Point_3>> meshes(solids);
  // Per solid, each boundary face of its mesh with the B-rep face (view index) that holds it.
  std::vector<std::vector<std::pair<std::size_t, Hex_face>>> on_brep_face(solids);
  for (std::size_t s : order) {
    if (!chosen[s]) continue;
    const Sweep_detection& d = *chosen[s];
    Cad_solid_report& report = reports[s];
    const auto start = Clock::now();
    try {
      const Occ_sweep_volume<K> v = make_occ_sweep_volume<K>(model, d, nodes);
      Quad_mesh<K> source;
      const auto reused = cap_meshes.find(d.source);
      if (reused != cap_meshes.end()) source = reused->second;
      else try {
        if (v.structured_source)
          source = mesh_cap_structured<K>(v.volume.source.surface, v.volume.source.loops[0], v.source_corner_nodes);
        else
          source = mesh_cap_unstructured<K>(v.volume.source.surface, v.volume.source.loops, result.element_size);
      } catch (const Sweep_error& e) {
        std::ostringstream hint;
        hint << "the source " << view.face_name(d.source) << " cannot be meshed at element size " << result.element_size
             << " (a smaller one may help): " << e.what();
        throw Sweep_error(e.code(), hint.str());
      }
      auto swept = sweep<K>(v.volume, source, parameters::edge_nodes(Edge_nodes::parameter).threads(options.threads));
      cap_meshes.emplace(d.source, source);
      cap_meshes.emplace(d.target, internal::cap_mesh_in_face_uv<K>(swept.target_mesh, v.target_mirrored));
      report.seconds_meshing = seconds_since(start);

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
      // Boundary nodes on their faces: level 0 on the source, level r on the target, loop
      // nodes between on their column's faces.
      const auto matched = match_boundary_loops<K>(source, v.volume.source.loops);
      std::vector<std::size_t> index(source.number_of_vertices() + source.number_of_removed_vertices(), 0);
      std::size_t n = 0;
      for (auto vertex : source.vertices()) index[std::size_t(vertex)] = n++;
      std::map<std::size_t, std::unique_ptr<internal::Face_distance>> distance;
      const auto distance_to = [&](std::size_t face, const K::Point_3& p) {
        auto& d = distance[face];
        if (!d) d = std::make_unique<internal::Face_distance>(model.faces[face]);
        return (*d)(gp_Pnt(p.x(), p.y(), p.z()));
      };
      double worst = 0;
      const int r = v.layers;
      for (std::size_t c = 0; c < n; ++c) {
        worst = std::max(worst, distance_to(d.source, swept.mesh.points[c]));
        worst = std::max(worst, distance_to(d.target, swept.mesh.points[std::size_t(r) * n + c]));
      }
      for (std::size_t l = 0; l < matched.size(); ++l)
        for (std::size_t i = 0; i < matched[l].size(); ++i)
          for (int k = 1; k < r; ++k)
            worst = std::max(worst, distance_to(v.face_of(l, i, k), swept.mesh.points[std::size_t(k) * n + index[std::size_t(matched[l][i])]]));
      report.max_boundary_distance = worst;
      double volume = 0;
      for (const auto& h : swept.mesh.hexes) {
        std::array<K::Point_3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = swept.mesh.points[h[i]];
        volume += internal::trilinear_hex_volume(p);
      }
      report.mesh_volume = volume;
      report.seconds_checks = seconds_since(check_start);
      on_brep_face[s] = internal::boundary_faces_on_brep_faces(swept.mesh, v, d);
      meshes[s] = std::move(swept.mesh);
    } catch (const Sweep_error& e) {
      report.meshed = false;
      const std::string name = view.solid_name(s), what = e.what();
      report.refusal = what.compare(0, name.size(), name) == 0 ? what : name + ": " + what;
    } catch (const Standard_Failure& e) {
      report.meshed = false;
      report.refusal = view.solid_name(s) + ": OpenCASCADE failed while meshing it: " + e.GetMessageString();
    }
  }

  for (std::size_t p = 0; p < solids; ++p) {
    const std::size_t s = by_file[p];
    if (std::find(wanted.begin(), wanted.end(), s) != wanted.end()) result.solids.push_back(reports[s]);
  }
  if (!options.skip_unsweepable) {
    std::string refused;
    for (const auto& r : result.solids)
      if (!r.meshed) refused += (refused.empty() ? "" : "\n") + r.refusal;
    if (!refused.empty()) throw Sweep_error(Error_code::not_sweepable, refused);
  }

  // One mesh: nodes that two solids place at the same point (their shared faces) become one.
  // Only nodes in the boxes of shared faces are looked up, in a hash of cells of 2 tolerances.
  auto& mesh = result.mesh;
  double tolerance = 1e-6 * result.element_size;
  for (const auto& e : model.edges) tolerance = std::max(tolerance, 10 * BRep_Tool::Tolerance(e));
  struct Key {
    long long x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Key_hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = std::uint64_t(k.x) * 0x9E3779B97F4A7C15ULL;
      h ^= std::uint64_t(k.y) + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
      h ^= std::uint64_t(k.z) + 0x94D049BB133111EBULL + (h << 6) + (h >> 2);
      h ^= h >> 31;
      return std::size_t(h * 0xBF58476D1CE4E5B9ULL);
    }
  };
  std::unordered_map<Key, std::vector<std::pair<std::uint32_t, std::size_t>>, Key_hash> cells;  // node, solid
  const auto key_of = [&](const K::Point_3& p) {
    return Key{(long long)std::floor(p.x() / (2 * tolerance)), (long long)std::floor(p.y() / (2 * tolerance)),
               (long long)std::floor(p.z() / (2 * tolerance))};
  };
  std::map<std::size_t, std::vector<Hex_face>> faces_of_brep_face;
  std::map<std::size_t, std::size_t> first_solid_on;  // B-rep face -> the solid whose faces it keeps
  for (std::size_t p = 0; p < solids; ++p) {
    const std::size_t s = by_file[p];
    const auto& m = meshes[s];
    if (m.hexes.empty()) continue;
    std::vector<Bnd_Box> shared;
    for (std::size_t f : view.solids[s].faces)
      if (solids_of_face[f].size() > 1) {
        shared.emplace_back();
        BRepBndLib::Add(model.faces[f], shared.back(), false);
        shared.back().Enlarge(2 * tolerance);
      }
    std::vector<std::uint32_t> id(m.points.size());
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const K::Point_3& q = m.points[i];
      const gp_Pnt at(q.x(), q.y(), q.z());
      const bool candidate = std::any_of(shared.begin(), shared.end(), [&](const Bnd_Box& b) { return !b.IsOut(at); });
      std::optional<std::uint32_t> found;
      if (candidate) {
        const Key k = key_of(q);
        for (long long dx = -1; dx <= 1 && !found; ++dx)
          for (long long dy = -1; dy <= 1 && !found; ++dy)
            for (long long dz = -1; dz <= 1 && !found; ++dz) {
              const auto it = cells.find(Key{k.x + dx, k.y + dy, k.z + dz});
              if (it == cells.end()) continue;
              for (const auto& [node, owner] : it->second)
                if (owner != s && CGAL::squared_distance(mesh.points[node], q) <= tolerance * tolerance) {
                  found = node;
                  break;
                }
            }
      }
      if (found) {
        id[i] = *found;
        ++result.shared_nodes;
      } else {
        id[i] = std::uint32_t(mesh.points.size());
        mesh.points.push_back(q);
        mesh.node_level.push_back(m.node_level[i]);
        if (candidate) cells[key_of(q)].push_back({id[i], s});
      }
    }
    const std::uint32_t first_hex = std::uint32_t(mesh.hexes.size());
    for (const auto& [face, f] : on_brep_face[s])
      if (first_solid_on.emplace(face, s).first->second == s)
        faces_of_brep_face[face].push_back({first_hex + f.hex, f.face});
    for (std::size_t h = 0; h < m.hexes.size(); ++h) {
      auto hex = m.hexes[h];
      for (auto& v : hex) v = id[v];
      mesh.hexes.push_back(hex);
      mesh.hex_layer.push_back(m.hex_layer[h]);
      mesh.hex_volume.push_back(std::int32_t(reports[s].solid));
    }
  }
  // One group per B-rep face, by its id in the file; a face two solids share is an interface,
  // its faces taken from the first solid in the file's order.
  for (auto& [face, faces] : faces_of_brep_face) {
    const bool shared = solids_of_face[face].size() > 1;
    mesh.boundary_groups.push_back({"face_" + std::to_string(view.faces[face].id),
                                    shared ? Boundary_group::Kind::interface : Boundary_group::Kind::brep_face,
                                    std::move(faces)});
  }
  std::sort(mesh.boundary_groups.begin(), mesh.boundary_groups.end(), [](const auto& a, const auto& b) {
    return a.name.size() != b.name.size() ? a.name.size() < b.name.size() : a.name < b.name;
  });
  for (std::size_t p = 0; p < solids; ++p) mesh.volume_names.push_back("solid_" + std::to_string(p));
  if (!mesh.hexes.empty()) {
    result.quality = quality_report<K>(mesh);
    std::vector<Hex_face> outside;
    for (const auto& g : mesh.boundary_groups)
      if (g.kind == Boundary_group::Kind::brep_face) outside.insert(outside.end(), g.faces.begin(), g.faces.end());
    result.boundary = check_boundary(mesh, outside);
  }
  return result;
}

// Reads `path` (read_cad_file) and meshes it (mesh_cad_shape).
inline Cad_mesh_result mesh_cad_file(const std::string& path, const Cad_mesh_options& options = {}) {
  const Cad_file file = read_cad_file(path);
  Cad_mesh_result result = mesh_cad_shape(file.shape, options, file.length_unit);
  result.format = file.format;
  return result;
}


} // namespace Sweep_mesher_3

#endif
