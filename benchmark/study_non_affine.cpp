// SPDX-License-Identifier: GPL-3.0-or-later
// Two studies of sweeps whose caps are not affine images of each other (doc/non_affine.md):
// (a) the inner-layer failures of the plain fit (flattening, skewing, offset scaling, flipping)
// measured against the exact levels of revolved and sheared profile sweeps, for the paper's
// and the corrected method with either layer fit; (b) the quality of a fixed set of non-affine
// cap pairs, paper against corrected. Prints Markdown tables, or JSON with --json.
#include "non_affine_cases.h"
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/sweep.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = SM::Path_kernel::Point_2;
using P3 = SM::Path_kernel::Point_3;
using V3 = SM::Path_kernel::Vector_3;
using Json = nlohmann::json;

namespace {

const double nan_value = std::numeric_limits<double>::quiet_NaN();

struct Method {
  const char* name;
  SM::Sweep_method method;
  SM::Layer_fit fit;
};
const Method inner_methods[] = {{"paper, knupp", SM::Sweep_method::paper, SM::Layer_fit::knupp},
                                {"paper, centred", SM::Sweep_method::paper, SM::Layer_fit::centred},
                                {"paper, normal_constrained", SM::Sweep_method::paper, SM::Layer_fit::normal_constrained},
                                {"corrected, knupp", SM::Sweep_method::corrected, SM::Layer_fit::knupp},
                                {"corrected, centred (default)", SM::Sweep_method::corrected, SM::Layer_fit::centred}};

SM::Sweep_result<K> run(const SM::Sweep_volume_3<K>& volume, const SM::Quad_mesh<K>& cap, const Method& m,
                        SM::Edge_nodes edges) {
  return SM::sweep<K>(volume, cap, SM::parameters::method(m.method).layer_fit(m.fit).edge_nodes(edges));
}

V3 to_v(const K::Point_3& p) { return V3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }
double length(const V3& v) { return std::sqrt(v.squared_length()); }
double angle(const V3& a, const V3& b) { return std::atan2(length(CGAL::cross_product(a, b)), a * b); }

std::string fixed(double x, int digits = 3) {
  if (std::isnan(x)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}
std::string general(double x) {
  if (std::isnan(x)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// The source cap's shortest edge: a nearly collapsed edge makes degenerate hexes whatever the
// method, so the tables show it.
double shortest_edge(const SM::Quad_mesh<K>& cap) {
  double shortest = std::numeric_limits<double>::infinity();
  for (auto e : cap.edges())
    shortest = std::min(shortest, std::sqrt(CGAL::to_double(CGAL::squared_distance(cap.point(cap.vertex(e, 0)), cap.point(cap.vertex(e, 1))))));
  return shortest;
}

// ---------------------------------------------------------------------------------------------
// Study (a): inner levels against the exact sweep X(t_k, p, q) of a profile sweep.

struct Inner_case {
  std::string name, family;
  SM::Profile_sweep_3 sweep;
};

// The profile of both families: rectangle 2 x 1.2 with a rectangular hole 0.8 x 0.5.
SM::Profile holed_rectangle() {
  return SM::Profile(SM::Profile_loop::polygon({P2(-1, -0.6), P2(1, -0.6), P2(1, 0.6), P2(-1, 0.6)}),
                     {SM::Profile_loop::polygon({P2(-0.4, -0.25), P2(0.4, -0.25), P2(0.4, 0.25), P2(-0.4, 0.25)})});
}

const double inner_h = 0.15;

// Revolved by `degrees` about the y axis, 2.5 from the profile's centre (p radial, q along the
// axis); `domed`: both caps and every level lifted along the path by 0.4 (1 - p^2)(1 - (q/0.6)^2).
Inner_case revolve(int degrees, int layers, bool domed) {
  Inner_case c;
  c.family = domed ? "revolve, domed levels" : "revolve, planar levels";
  c.name = std::to_string(degrees) + " deg, " + std::to_string(layers) + " layers";
  c.sweep.path = SM::Sweep_path::arc(P3(0, 0, 0), P3(2.5, 0, 0), V3(0, -1, 0), SM::non_affine::degrees(degrees));
  c.sweep.initial_normal = V3(1, 0, 0);
  c.sweep.source = holed_rectangle();
  if (domed) {
    const auto dome = [](double p, double q) { return 0.4 * (1 - p * p) * (1 - q * q / 0.36); };
    c.sweep.source_height = dome;
    c.sweep.target_height = dome;
  }
  c.sweep.element_size = inner_h;
  c.sweep.even_loops = true;
  c.sweep.levels = SM::Level_distribution::uniform(layers);
  return c;
}

// Straight by 2 along z, the target lifted by h(p,q) = slope p (`bent` false: every level is a
// sheared, affine image of the source) or slope p^2 (bent: not affine); level t at t h(p,q).
Inner_case shear(double slope, int layers, bool bent) {
  Inner_case c;
  c.family = bent ? "shear, bent levels (not affine)" : "shear, tilted levels (affine)";
  c.name = (bent ? "z += t " + fixed(slope, 1) + " p^2" : "z += t " + fixed(slope, 1) + " p") + ", " +
           std::to_string(layers) + " layers";
  c.sweep.path = SM::Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 2));
  c.sweep.initial_normal = V3(1, 0, 0);
  c.sweep.source = holed_rectangle();
  if (bent) c.sweep.target_height = [slope](double p, double) { return slope * p * p; };
  else c.sweep.target_height = [slope](double p, double) { return slope * p; };
  c.sweep.element_size = inner_h;
  c.sweep.even_loops = true;
  c.sweep.levels = SM::Level_distribution::uniform(layers);
  return c;
}

std::vector<Inner_case> inner_cases() {
  std::vector<Inner_case> cases;
  for (bool domed : {false, true})
    for (int degrees : {90, 180, 270})
      for (int layers : {6, 36}) cases.push_back(revolve(degrees, layers, domed));
  for (double slope : {0.5, 1.5})
    for (int layers : {4, 24}) cases.push_back(shear(slope, layers, false));
  for (double slope : {0.5, 2.0})
    for (int layers : {4, 24}) cases.push_back(shear(slope, layers, true));
  return cases;
}

struct Inner_measures {
  double max_distance = 0, rms_distance = 0;  // interior nodes of the inner levels, over h
  double area_ratio = 1;                      // a level's area over the exact one's, farthest from 1
  double height_ratio = nan_value;            // heights along T regressed on the exact ones, farthest from 1
  double max_angle_deviation = 0;             // degrees, over the inner levels' quad corners
  std::size_t flipped_quads = 0;              // inner-level quads facing against the exact ones
  std::size_t fallbacks = 0, inverted = 0;
  double min_sj = nan_value, mean_sj = nan_value;
  bool smoothed_hexes = false;
};

Inner_measures measure_inner(const SM::Profile_sweep_map& map, const SM::Quad_mesh<K>& cap,
                             const SM::Sweep_result<K>& result) {
  using Vertex = SM::Quad_mesh<K>::Vertex_index;
  const auto uv = SM::uv_map<K>(cap);
  std::vector<std::size_t> index(cap.number_of_vertices() + cap.number_of_removed_vertices(), 0);
  std::vector<P2> pq;
  std::vector<bool> border;
  for (Vertex v : cap.vertices()) {
    index[std::size_t(v)] = pq.size();
    pq.emplace_back(CGAL::to_double(uv[v].x()), CGAL::to_double(uv[v].y()));
    border.push_back(cap.is_border(v));
  }
  std::vector<std::array<std::size_t, 4>> quads;
  for (auto f : cap.faces()) {
    std::array<std::size_t, 4> q;
    int i = 0;
    for (Vertex v : CGAL::vertices_around_face(cap.halfedge(f), cap)) q[i++] = index[std::size_t(v)];
    quads.push_back(q);
  }
  const std::size_t n = pq.size();
  const int r = map.description().levels.layers();
  const auto t = map.description().levels.levels<double>();
  Inner_measures m;
  double sum_squares = 0;
  std::size_t count = 0;
  for (int k = 1; k < r; ++k) {
    std::vector<V3> got(n), exact(n);
    for (std::size_t v = 0; v < n; ++v) {
      got[v] = to_v(result.mesh.points[std::size_t(k) * n + v]);
      const P3 x = map.point(t[k], pq[v].x(), pq[v].y(), map.height(t[k], pq[v].x(), pq[v].y()));
      exact[v] = x - CGAL::ORIGIN;
      if (border[v]) continue;
      const double d = length(got[v] - exact[v]) / inner_h;
      m.max_distance = std::max(m.max_distance, d);
      sum_squares += d * d;
      ++count;
    }
    // Heights along the path's tangent about each level's mean.
    const V3 T = map.frame(t[k]).T;
    V3 mean_got(0, 0, 0), mean_exact(0, 0, 0);
    for (std::size_t v = 0; v < n; ++v) mean_got = mean_got + got[v], mean_exact = mean_exact + exact[v];
    mean_got = mean_got / double(n), mean_exact = mean_exact / double(n);
    double cross = 0, spread = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const double a = (got[v] - mean_got) * T, b = (exact[v] - mean_exact) * T;
      cross += a * b, spread += b * b;
    }
    if (std::sqrt(spread / double(n)) > 1e-6 * inner_h) {
      const double ratio = cross / spread;
      if (std::isnan(m.height_ratio) || std::abs(ratio - 1) > std::abs(m.height_ratio - 1)) m.height_ratio = ratio;
    }
    double area_got = 0, area_exact = 0;
    for (const auto& q : quads) {
      const V3 a = CGAL::cross_product(got[q[2]] - got[q[0]], got[q[3]] - got[q[1]]);
      const V3 b = CGAL::cross_product(exact[q[2]] - exact[q[0]], exact[q[3]] - exact[q[1]]);
      area_got += 0.5 * length(a), area_exact += 0.5 * length(b);
      if (a * b <= 0) ++m.flipped_quads;
      for (int i = 0; i < 4; ++i) {
        const std::size_t p = q[(i + 3) % 4], c = q[i], s = q[(i + 1) % 4];
        const double deviation = std::abs(angle(got[p] - got[c], got[s] - got[c]) - angle(exact[p] - exact[c], exact[s] - exact[c]));
        m.max_angle_deviation = std::max(m.max_angle_deviation, deviation * 180 / SM::non_affine::pi());
      }
    }
    const double ratio = area_got / area_exact;
    if (std::abs(ratio - 1) > std::abs(m.area_ratio - 1)) m.area_ratio = ratio;
  }
  m.rms_distance = count ? std::sqrt(sum_squares / double(count)) : 0;
  m.fallbacks = result.statistics.normal_constrained_fits;
  m.inverted = result.report.inverted;
  m.min_sj = result.report.min_scaled_jacobian;
  m.mean_sj = result.report.mean_scaled_jacobian;
  m.smoothed_hexes = result.statistics.smoothed_hexes;
  return m;
}

void study_inner(bool json, Json& out) {
  std::string family;
  std::ostringstream table;
  const auto header = [&](const std::string& f) {
    table << "\n**" << f << "**\n\n"
          << "| sweep | method | fallback fits | max dist / h | RMS dist / h | area ratio | height ratio | worst angle "
             "change | flipped quads | inverted | min SJ | mean SJ |\n"
          << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  };
  for (const auto& c : inner_cases()) {
    const auto map = std::make_shared<const SM::Profile_sweep_map>(c.sweep);
    const auto volume = SM::make_sweep_volume<K>(map);
    const auto cap = SM::mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, inner_h);
    if (c.family != family) header(family = c.family);
    const double shortest = shortest_edge(cap) / inner_h;
    // Reference row: every node at X(t_k, p, q), the quality the exact levels would give.
    {
      auto exact = run(volume, cap, inner_methods[0], SM::Edge_nodes::parameter);
      const auto t = c.sweep.levels.levels<double>();
      const auto uv = SM::uv_map<K>(cap);
      const std::size_t n = cap.number_of_vertices();
      std::size_t v = 0;
      for (auto vertex : cap.vertices()) {
        const double p = CGAL::to_double(uv[vertex].x()), q = CGAL::to_double(uv[vertex].y());
        for (std::size_t k = 0; k < t.size(); ++k) {
          const P3 x = map->point(t[k], p, q, map->height(t[k], p, q));
          exact.mesh.points[k * n + v] = K::Point_3(x.x(), x.y(), x.z());
        }
        ++v;
      }
      const auto report = SM::quality_report<K>(exact.mesh);
      if (json)
        out["inner_layers"].push_back({{"family", c.family}, {"sweep", c.name}, {"method", "exact"},
                                       {"inverted", report.inverted}, {"min_scaled_jacobian", number(report.min_scaled_jacobian)},
                                       {"mean_scaled_jacobian", number(report.mean_scaled_jacobian)}});
      else
        table << "| " << c.name << " | *exact X(t_k, p, q)* | | | | | | | | " << report.inverted << " | "
              << fixed(report.min_scaled_jacobian) << " | " << fixed(report.mean_scaled_jacobian) << " |\n";
    }
    for (const auto& method : inner_methods) {
      const auto result = run(volume, cap, method, SM::Edge_nodes::parameter);
      const auto m = measure_inner(*map, cap, result);
      if (json) {
        out["inner_layers"].push_back({{"family", c.family}, {"sweep", c.name}, {"method", method.name},
                                       {"shortest_cap_edge_over_h", shortest},
                                       {"hexes", result.report.hexes}, {"fallback_fits", m.fallbacks},
                                       {"max_distance_over_h", m.max_distance}, {"rms_distance_over_h", m.rms_distance},
                                       {"area_ratio", m.area_ratio}, {"height_ratio", number(m.height_ratio)},
                                       {"max_angle_deviation_degrees", m.max_angle_deviation},
                                       {"flipped_quads", m.flipped_quads}, {"inverted", m.inverted},
                                       {"min_scaled_jacobian", number(m.min_sj)},
                                       {"mean_scaled_jacobian", number(m.mean_sj)},
                                       {"smoothed_hexes", m.smoothed_hexes}});
        continue;
      }
      if (shortest < 0.05) std::cerr << "study_non_affine: " << c.family << ", " << c.name << ": the source cap's shortest edge is " << shortest << " h\n";
      table << "| " << c.name << " | " << method.name << (m.smoothed_hexes ? " (hexes smoothed)" : "") << " | "
            << m.fallbacks << " | " << general(m.max_distance) << " | " << general(m.rms_distance) << " | "
            << fixed(m.area_ratio) << " | " << fixed(m.height_ratio) << " | " << fixed(m.max_angle_deviation, 1)
            << "° | " << m.flipped_quads << " | " << m.inverted << " | " << fixed(m.min_sj) << " | "
            << fixed(m.mean_sj) << " |\n";
    }
  }
  if (!json) std::cout << table.str().substr(1);
}

// ---------------------------------------------------------------------------------------------
// Study (b): the cap pairs, paper against corrected.

void study_pairs(double pair_h, bool json, Json& out) {
  std::ostringstream table;
  table << "| pair | shortest cap edge / h | method | hexes | inverted | folded target quads | min SJ | mean SJ | worst condition | seconds | "
           "corrections that ran |\n"
        << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  const Method methods[] = {{"paper", SM::Sweep_method::paper, SM::Layer_fit::knupp},
                            {"corrected", SM::Sweep_method::corrected, SM::Layer_fit::centred}};
  for (const auto& pair : SM::non_affine::cap_pairs(pair_h)) {
    const auto volume = SM::make_sweep_volume<K>(pair.sweep);
    const auto cap = SM::mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, pair_h);
    const double shortest = shortest_edge(cap) / pair_h;
    for (const auto& method : methods) {
      const auto result = run(volume, cap, method, SM::Edge_nodes::follow);
      const auto& s = result.statistics;
      const auto& q = result.report;
      std::string ran;
      if (method.method == SM::Sweep_method::corrected) {
        if (s.cap_residual > 0) ran += "cap residual";
        if (s.level_residual > 0) ran += std::string(ran.empty() ? "" : ", ") + "level residual";
        if (s.smoothed_target_cap) ran += std::string(ran.empty() ? "" : ", ") + "cap smoothing";
        if (s.smoothed_hexes)
          ran += std::string(ran.empty() ? "" : ", ") + "hex smoothing (from " + std::to_string(s.inverted_before_smoothing) +
                 " inverted, min SJ " + fixed(s.min_scaled_jacobian_before_smoothing) + ")";
      }
      const std::string folded = s.folded_target_quads_before == s.folded_target_quads
                                     ? std::to_string(s.folded_target_quads)
                                     : std::to_string(s.folded_target_quads_before) + " → " + std::to_string(s.folded_target_quads);
      if (json) {
        out["cap_pairs"].push_back({{"pair", pair.name}, {"about", pair.about}, {"affine", pair.affine},
                                    {"shortest_cap_edge_over_h", shortest},
                                    {"method", method.name}, {"hexes", q.hexes}, {"inverted", q.inverted},
                                    {"folded_target_quads_before", s.folded_target_quads_before},
                                    {"folded_target_quads", s.folded_target_quads},
                                    {"min_scaled_jacobian", number(q.min_scaled_jacobian)},
                                    {"mean_scaled_jacobian", number(q.mean_scaled_jacobian)},
                                    {"max_condition", number(q.max_condition)}, {"seconds", q.seconds},
                                    {"smoothed_target_cap", s.smoothed_target_cap}, {"smoothed_hexes", s.smoothed_hexes},
                                    {"inverted_before_smoothing", s.inverted_before_smoothing}});
        continue;
      }
      table << "| `" << pair.name << "` | " << general(shortest) << " | " << method.name << " | " << q.hexes << " | " << q.inverted << " | " << folded
            << " | " << fixed(q.min_scaled_jacobian) << " | " << fixed(q.mean_scaled_jacobian) << " | "
            << (q.max_condition < 1e4 ? fixed(q.max_condition, 2) : general(q.max_condition)) << " | " << fixed(q.seconds, 3) << " | " << ran << " |\n";
    }
  }
  if (json) return;
  std::cout << table.str() << "\n";
  std::cout << "| pair | what it is |\n|---|---|\n";
  for (const auto& pair : SM::non_affine::cap_pairs(pair_h)) std::cout << "| `" << pair.name << "` | " << pair.about << " |\n";
}

} // namespace

int main(int argc, char** argv) {
  bool json = false, inner = true, pairs = true;
  double pair_h = 0.08;  // the cap pairs' element size (doc/non_affine.md's tables)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a == "--inner-layers") pairs = false;
    else if (a == "--cap-pairs") inner = false;
    else if (a == "--element-size" && i + 1 < argc && std::atof(argv[i + 1]) > 0) pair_h = std::atof(argv[++i]);
    else {
      std::cerr << "usage: " << argv[0] << " [--json] [--inner-layers | --cap-pairs] [--element-size H (cap pairs, 0.08)]\n";
      return 2;
    }
  }
  try {
    Json out = Json::object();
    if (inner) study_inner(json, out);
    if (pairs) study_pairs(pair_h, json, out);
    if (json) std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "study_non_affine: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
